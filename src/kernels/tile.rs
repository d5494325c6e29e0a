//! The real basis for `3 <= lmax <= TILE_LMAX` at many directions, vectorized across
//! directions: one direction per lane of a [`Lane`] vector, the recurrence of
//! `basis::recurrence` run band by band over the lanes into a stack tile, which is then
//! transposed into the caller's rows.
//!
//! **Arithmetic.** Each value is computed with exactly the operations, in exactly the order,
//! of the one-direction path ([`eval`](crate::eval)): the same normalization
//! (`1 / sqrt(|d|^2)`, then a product per component), the same sectoral products
//! `f_m (c x - s y, c y + s x)`, the same column steps `(a_lm z) p_{l-1} - b_lm p_{l-2}` in
//! their standard form for `|z| <= POLE_X` and in their polar (difference) form beyond, with
//! the polar form's scalars read from tables equal bit for bit to the values the column
//! computes step by step (`legendre::polar`). Only the order in which the values are
//! produced differs (band by band instead of column by column), which changes none of them:
//! rows equal `eval`'s bit for bit. Values are carried in plain range, without `eval`'s
//! extended-range exponent; that is exact (all its scalings are by powers of two) as long
//! as nothing comes near the subnormal range, which [`pole_threshold`] guarantees.
//!
//! **Routes.** Each chunk of `W` consecutive directions runs through a standard-form tile.
//! Then the rows of its directions that need another route are written again: directions
//! with `|z| > POLE_X` through polar-form tiles of their own (queued across chunks, so a
//! tile's lanes need not be neighbours: each lane writes its own row) up to
//! [`POLAR_LMAX`], directions closer to a pole than [`pole_threshold`], of extreme length,
//! or with `|z| > POLE_X` above `POLAR_LMAX` through the one-direction path (extended range
//! included), which the caller supplies ([`Fallback`]); f32 irradiance sums the directions
//! near a pole in f64 tiles instead ([`irradiance_near`]). Ordinary directions pay for the
//! standard tile and one test per chunk.
//!
//! **Tile.** Bands are computed into a stack tile of [`TILE_CAP`] lane vectors. When every
//! band fits (`(lmax+1)^2 <= TILE_CAP`, `lmax <= 18`), they lie in ACN order and are written
//! out once. Beyond, the tile is a ring of three band slots: band `l` goes to slot `l mod 3`,
//! where it overwrites band `l - 3`, and is written out as soon as it is complete, so no band
//! is ever moved (the recurrence reads bands `l - 1` and `l - 2` where they are). Writing
//! out is [`Lane::transpose`].
//!
//! Stack: one [`Tile`], `TILE_CAP + 4 (POLAR_LMAX + 1)` = 647 lane vectors (20.2 KiB for
//! eight `f32` or four `f64` lanes), held by the caller across tiles; a [`SmallTile`] holds
//! 165 (10.3 KiB for the sixteen `f32` or eight `f64` lanes, two registers each, that the C
//! ABI's AVX2 build runs up to [`SMALL_LMAX`]: two chunks per tile give each band's
//! operations an independent twin, and wider chunks halve the per-chunk cost).
//!
//! **Output.** A whole chunk of a tile that holds every band is transposed straight into
//! its block of `W` consecutive rows ([`Block`]); partial chunks, the ring and the polar
//! queue (whose rows are scattered) go through a table of rows ([`Rows`]).
//!
//! **Debug builds.** The kernels are forced inline only when debug assertions are off: an
//! unoptimized build keeps a stack slot for every temporary of every inlined band, and the
//! fully inlined batch then needs a frame of over 10 MiB (more than a main thread's stack).
//! Called out of line the frames stay small, and the values are the same.

use crate::legendre::recurrence::coefficients;
use crate::real::Real;

use super::l2::Slot;

use super::lane::{Lane, MAX_W};

/// Whether this target runs the lane kernels of `kernels::tile` (hosts with SIMD units and
/// ample stack: a batch holds a 20.2 KiB tile, one direction up to 8 KiB). Elsewhere
/// (microcontrollers) every band limit above 2 takes the compact recurrence, which needs
/// neither the stack nor the code of the unrolled kernels.
pub const TILED: bool = cfg!(any(target_arch = "x86_64", target_arch = "aarch64"));

/// Largest band limit of the tiled kernels: the coefficient table's, which they read (64 on
/// [`TILED`] targets, 32 elsewhere, where nothing runs them).
pub const TILE_LMAX: usize = if TILED { 64 } else { 32 };

/// Largest band limit of the polar-form tiles: that of the table of their scalars
/// (`legendre::polar`). Above it, directions with `|z| > POLE_X` take the one-direction
/// path.
pub const POLAR_LMAX: usize = crate::legendre::polar::POLAR_LMAX;

/// Polar column states in a full [`Tile`]: two per column `m <= POLAR_LMAX`.
pub const TILE_COLS: usize = 2 * (POLAR_LMAX + 1);

// The ring holds three bands of the largest band limit.
const _: () = assert!(TILE_CAP >= 3 * SLOT && SLOT > 2 * TILE_LMAX);

// The standard form reads its coefficients from the table only.
const _: () = assert!(
    TILE_LMAX <= crate::legendre::recurrence::TABLE_LMAX,
    "the tiles read the coefficient table"
);

/// Lane vectors in a band slot of the ring: the `2 l + 1` values of any band `l <= TILE_LMAX`.
const SLOT: usize = 2 * TILE_LMAX + 1;

/// Lane vectors in a tile: three band slots, the ring of the band limits whose bands do not
/// all fit.
pub const TILE_CAP: usize = 3 * SLOT;

/// Band limits up to which a tile's bands are written out one by one in the source, so that
/// a constant `lmax` unrolls completely (the compiler does not unroll a loop body this
/// large by itself).
const UNROLL_LMAX: usize = SMALL_LMAX;

/// The stack scratch of the tiled kernels: `CAP` lane vectors of band values, and the state
/// of `COLS / 2` columns of the polar form. The default sizes serve every band limit up
/// to [`TILE_LMAX`] in standard form and up to [`POLAR_LMAX`] in polar form; a smaller tile
/// serves the band limits `lmax` with `(lmax + 1)^2 <= CAP` and `2 (lmax + 1) <= COLS`
/// (nothing is written for others).
pub struct Tile<V, const CAP: usize = TILE_CAP, const COLS: usize = TILE_COLS> {
    v: [V; CAP],
    /// Polar form: `g` and `d` of column `m` at `2m` (the `+m` value) and `2m + 1` (`-m`).
    g: [V; COLS],
    d: [V; COLS],
}

impl<V: Copy, const CAP: usize, const COLS: usize> Tile<V, CAP, COLS> {
    /// A tile with every vector `zero`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn new(zero: V) -> Self {
        Self {
            v: [zero; CAP],
            g: [zero; COLS],
            d: [zero; COLS],
        }
    }

    /// Whether this tile serves band limit `lmax` in standard form.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn serves(lmax: usize) -> bool {
        lmax <= TILE_LMAX && ((lmax + 1) * (lmax + 1) <= CAP || CAP >= TILE_CAP)
    }

    /// Whether this tile serves band limit `lmax` in `form`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn serves_form(lmax: usize, form: Form) -> bool {
        Self::serves(lmax)
            && (form == Form::Standard || (lmax <= POLAR_LMAX && 2 * (lmax + 1) <= COLS))
    }
}

/// The tile for the band limits up to [`SMALL_LMAX`], a fifth of the large one.
pub type SmallTile<V> = Tile<V, { (SMALL_LMAX + 1) * (SMALL_LMAX + 1) }, { 2 * (SMALL_LMAX + 1) }>;

/// Band limits the [`SmallTile`] serves (and the kernels unroll completely for a constant
/// `lmax`).
pub const SMALL_LMAX: usize = 10;

/// Which form of the column recurrence a tile runs.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Form {
    /// `|z| <= POLE_X`: `(a z) p_{l-1} - b p_{l-2}`.
    Standard,
    /// `|z| > POLE_X`: the difference form.
    Polar,
}

/// Where a tile stands: `ring` whether bands go to the ring's slots (else they lie in ACN
/// order from `v[0]`), `(c, s)` the last sectoral pair, `u` and `flip` the polar form's
/// `1 - |z|` and parity signs.
struct State<V> {
    ring: bool,
    c: V,
    s: V,
    u: V,
    flip: V,
}

/// Where a tile's values go, a run of whole bands at a time.
pub trait Sink<T: Real, V: Lane<T>> {
    /// The values for `k` in `ks` (`tile[j]` is `k = ks.start + j`), in every lane.
    fn take(&mut self, tile: &[V], ks: core::ops::Range<usize>);
}

/// A [`Sink`] writing lane `i` to `rows[i]` for the lanes `i < count`; each of those rows
/// must be exactly `n` long (else nothing is written to it).
pub struct Rows<'r, 's, S> {
    /// One row per lane.
    pub rows: &'r mut [&'s mut [S]],
    /// Row length, `(lmax+1)^2`.
    pub n: usize,
    /// Lanes whose rows are written.
    pub count: usize,
}

impl<T: Real, V: Lane<T>, S: Slot<T>> Sink<T, V> for Rows<'_, '_, S> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn take(&mut self, tile: &[V], ks: core::ops::Range<usize>) {
        flush::<T, V, S>(Some(tile), self.rows, ks, self.n, self.count);
    }
}

/// A [`Sink`] writing lane `i` to row `i` of `block` (`W` consecutive rows of `n`, `n` the
/// row length `(lmax+1)^2`), for tiles that hold every band and write them out once (else
/// nothing is written): one transpose into the block, no row table.
pub struct Block<'b, S> {
    /// `W` rows of `n`.
    pub block: &'b mut [S],
    /// Row length, `(lmax+1)^2`.
    pub n: usize,
}

impl<T: Real, V: Lane<T>, S: Slot<T>> Sink<T, V> for Block<'_, S> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn take(&mut self, tile: &[V], ks: core::ops::Range<usize>) {
        if ks.start == 0 && ks.end == self.n {
            V::transpose_block(tile, self.block);
        }
    }
}

/// A [`Sink`] summing `(a_l c_k) Y_k` in every lane (each weight rounded once), over the
/// bands `l <= 2` and the even bands (irradiance: `c` the light, `a_l = A_hat_l`, which is
/// zero for odd `l >= 3`, so those bands are not visited), in four partial sums (`k mod 4`)
/// so that the additions do not wait on each other. The weights are formed as the bands
/// arrive: a folded copy of `c` would take `(lmax+1)^2` values of stack. `c` and `a` must
/// cover every `k` and `l` handed over (missing ones count as zero). The coefficients may
/// be of a narrower type `C` than the sums (f32 light summed in f64), each converted
/// exactly.
pub struct Dot<'w, T, V, C = T> {
    /// The coefficients `c_k`, ACN order.
    pub c: &'w [C],
    /// The factor `a_l` of each band.
    pub a: &'w [T],
    /// The partial sums.
    pub acc: [V; 4],
}

impl<'w, T: Real, V: Lane<T>, C: Real> Dot<'w, T, V, C> {
    /// Zero sums over the coefficients `c` and band factors `a`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn new(c: &'w [C], a: &'w [T]) -> Self {
        Self {
            c,
            a,
            acc: [V::splat(T::ZERO); 4],
        }
    }

    /// The total, `((a0 + a1) + (a2 + a3))`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn sum(&self) -> V {
        let [a0, a1, a2, a3] = self.acc;
        (a0 + a1) + (a2 + a3)
    }
}

impl<T: Real, V: Lane<T>, C: Real> Sink<T, V> for Dot<'_, T, V, C> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn take(&mut self, tile: &[V], ks: core::ops::Range<usize>) {
        // Band by band (`ks` is a run of whole bands).
        let mut l = ks.start.isqrt();
        while (l + 1) * (l + 1) <= ks.end {
            let band = l * l..(l + 1) * (l + 1);
            if l <= 2 || l % 2 == 0 {
                let (t, w, a) = (
                    tile.get(band.start - ks.start..band.end - ks.start),
                    self.c.get(band.clone()),
                    self.a.get(l),
                );
                if let (Some(t), Some(w), Some(&a)) = (t, w, a) {
                    let [a0, a1, a2, a3] = &mut self.acc;
                    // Arrays of 4 split off the front, not `chunks_exact`: its length is a
                    // division that an out-of-line iterator keeps, with a panic path into
                    // the C ABI.
                    let (mut t, mut w) = (t, w);
                    while let (Some((&[t0, t1, t2, t3], tr)), Some((&[w0, w1, w2, w3], wr))) =
                        (t.split_first_chunk::<4>(), w.split_first_chunk::<4>())
                    {
                        *a0 = *a0 + V::splat(a * exact::<C, T>(w0)) * t0;
                        *a1 = *a1 + V::splat(a * exact::<C, T>(w1)) * t1;
                        *a2 = *a2 + V::splat(a * exact::<C, T>(w2)) * t2;
                        *a3 = *a3 + V::splat(a * exact::<C, T>(w3)) * t3;
                        (t, w) = (tr, wr);
                    }
                    for (s, (&t, &w)) in [a0, a1, a2].into_iter().zip(t.iter().zip(w)) {
                        *s = *s + V::splat(a * exact::<C, T>(w)) * t;
                    }
                }
            }
            l += 1;
        }
    }
}

/// `c` in `T`: exact when `T` is at least as wide as `C` (the identity when they are one
/// type, which the compiler folds away), else rounded once.
#[cfg_attr(not(debug_assertions), inline(always))]
fn exact<C: Real, T: Real>(c: C) -> T {
    T::from_f64(c.to_f64())
}

/// The basis for bands `0..=lmax` (`1 <= lmax <= TILE_LMAX`) at the unit directions
/// `[x, y, z]` (all of one [`Form`]), handed to `sink` band run by band run, in order.
///
/// Inlined (without debug assertions): called with a constant `lmax`, every loop unrolls and every
/// coefficient becomes a constant.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn tile_rows<T: Real, V: Lane<T>, K: Sink<T, V>, const CAP: usize, const COLS: usize>(
    lmax: usize,
    form: Form,
    dir: &[V; 3],
    tile: &mut Tile<V, CAP, COLS>,
    sink: &mut K,
) {
    let n = (lmax + 1) * (lmax + 1);
    if lmax == 0 || !Tile::<V, CAP, COLS>::serves_form(lmax, form) {
        return;
    }
    let [x, y, z] = *dir;
    let mut st = State {
        // Every tile that serves `lmax` either holds all its bands or has the ring's slots.
        ring: n > CAP,
        c: V::splat(T::SQRT_2 * T::Y00),
        s: V::splat(T::ZERO),
        u: V::splat(T::ZERO),
        flip: V::splat(T::ONE),
    };
    if form == Form::Polar {
        // `real_basis_with`'s u = 1 - |z|, and -1 where z < 0 (band l of column m takes the
        // sign (-1)^(l-m) there).
        st.u = (x * x + y * y) / (V::splat(T::ONE) + z.abs());
        let mut zs = [T::ZERO; MAX_W];
        z.store(&mut zs);
        let mut f = [T::ONE; MAX_W];
        for (f, &z) in f.iter_mut().zip(&zs) {
            if z < T::ZERO {
                *f = -T::ONE;
            }
        }
        st.flip = V::load(&f, T::ONE);
    }
    // Band 0, band 1 and its sectoral pair.
    let y00 = V::splat(T::Y00);
    (st.c, st.s) = sectoral_step::<T, V>(1, st.c, st.s, x, y);
    let zonal1 = match form {
        Form::Standard => {
            let [a, _] = coefficients::<T>(1, 0);
            V::splat(a) * z * y00
        }
        Form::Polar => {
            let (g, d) = (&mut tile.g, &mut tile.d);
            g[0] = y00;
            d[0] = V::splat(T::ZERO);
            let (g0, d0) = (&mut g[0], &mut d[0]);
            polar_step(polar_coefficients::<T>(1, 0), true, st.u, st.flip, g0, d0)
        }
    };
    if st.ring {
        // Band 0 in slot 0 and band 1 in slot 1, each written out at once.
        if let Some([t0]) = tile.v.first_chunk_mut::<1>() {
            *t0 = y00;
            sink.take(&[y00], 0..1);
        }
        if let Some([t1, t2, t3]) = tile
            .v
            .get_mut(SLOT..)
            .and_then(|v| v.first_chunk_mut::<3>())
        {
            (*t1, *t2, *t3) = (st.s, zonal1, st.c);
            sink.take(&[st.s, zonal1, st.c], 1..4);
        }
    } else if let Some([t0, t1, t2, t3]) = tile.v.first_chunk_mut::<4>() {
        *t0 = y00;
        *t1 = st.s;
        *t2 = zonal1;
        *t3 = st.c;
    }
    if form == Form::Polar {
        seed_column(tile, 1, st.c, st.s);
    }
    if lmax <= UNROLL_LMAX {
        macro_rules! bands {
            ($($l:literal)*) => {$(
                if $l <= lmax {
                    band::<T, V, K, CAP, COLS>($l, form, dir, tile, &mut st, sink);
                }
            )*};
        }
        bands!(2 3 4 5 6 7 8 9 10);
    } else {
        for l in 2..=lmax {
            band::<T, V, K, CAP, COLS>(l, form, dir, tile, &mut st, sink);
        }
    }
    if !st.ring {
        if let Some(t) = tile.v.get(..n) {
            sink.take(t, 0..n);
        }
    }
}

/// The polar state of column `m` at its seed: `g` = the sectoral pair, `d` = 0.
#[cfg_attr(not(debug_assertions), inline(always))]
fn seed_column<T: Real, V: Lane<T>, const CAP: usize, const COLS: usize>(
    tile: &mut Tile<V, CAP, COLS>,
    m: usize,
    c: V,
    s: V,
) {
    if let (Some(g), Some(d)) = (
        tile.g.get_mut(2 * m..2 * m + 2),
        tile.d.get_mut(2 * m..2 * m + 2),
    ) {
        g[0] = c;
        g[1] = s;
        d[0] = V::splat(T::ZERO);
        d[1] = V::splat(T::ZERO);
    }
}

/// Band `l >= 2` of a tile: the band, then its sectoral pair (and, in polar form, the new
/// column's state); in the ring, the band is then written out.
#[cfg_attr(not(debug_assertions), inline(always))]
fn band<T: Real, V: Lane<T>, K: Sink<T, V>, const CAP: usize, const COLS: usize>(
    l: usize,
    form: Form,
    dir: &[V; 3],
    tile: &mut Tile<V, CAP, COLS>,
    st: &mut State<V>,
    sink: &mut K,
) {
    let start = l * l;
    // Checked forms throughout: the C ABI's exports must not contain a panic path.
    let Some((hi, b1, b2)) = (if st.ring {
        ring_slots(&mut tile.v, l)
    } else {
        // Bands l - 2 and l - 1 lie just below band l.
        tile.v.split_at_mut_checked(start).and_then(|(lo, hi)| {
            let (lo, b1) = lo.split_at_checked((l - 1) * (l - 1))?;
            Some((hi, b1, lo.get((l - 2) * (l - 2)..)?))
        })
    }) else {
        return;
    };
    let Some(hi) = hi.get_mut(..2 * l + 1) else {
        return;
    };
    let [x, y, z] = *dir;
    match form {
        Form::Standard => band_standard(l, b1, b2, hi, z),
        Form::Polar => band_polar(l, hi, st.u, st.flip, &mut tile.g, &mut tile.d),
    }
    let (c, s) = sectoral_step::<T, V>(l, st.c, st.s, x, y);
    (st.c, st.s) = (c, s);
    if let Some(h) = hi.get_mut(2 * l) {
        *h = c;
    }
    if let Some(h) = hi.first_mut() {
        *h = s;
    }
    if st.ring {
        sink.take(hi, start..start + 2 * l + 1);
    }
    if form == Form::Polar {
        seed_column(tile, l, c, s);
    }
}

/// The ring's slots for band `l >= 2`: its own (`l mod 3`, to be written) and those of bands
/// `l - 1` and `l - 2` (read), each [`SLOT`] long; `None` when the tile has no ring.
#[cfg_attr(not(debug_assertions), inline(always))]
fn ring_slots<V>(v: &mut [V], l: usize) -> Option<(&mut [V], &[V], &[V])> {
    let (s0, rest) = v.split_at_mut_checked(SLOT)?;
    let (s1, rest) = rest.split_at_mut_checked(SLOT)?;
    let s2 = rest.get_mut(..SLOT)?;
    Some(match l % 3 {
        0 => (s0, s2, s1),
        1 => (s1, s0, s2),
        _ => (s2, s1, s0),
    })
}

/// `(Y_{l,l}, Y_{l,-l})` from `(Y_{l-1,l-1}, Y_{l-1,-(l-1)})` as `real_basis_with` forms it.
#[cfg_attr(not(debug_assertions), inline(always))]
fn sectoral_step<T: Real, V: Lane<T>>(l: usize, c: V, s: V, x: V, y: V) -> (V, V) {
    let f = V::splat(coefficients::<T>(l, l)[0]);
    (f * (c * x - s * y), f * (c * y + s * x))
}

/// Band `l >= 2` in standard form into `hi` (`2l + 1` values, `hi[l + m] = Y_{l,m}`),
/// except the sectoral pair at both ends, from bands `l - 1` and `l - 2` at the fronts of
/// `b1` and `b2`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn band_standard<T: Real, V: Lane<T>>(l: usize, b1: &[V], b2: &[V], hi: &mut [V], z: V) {
    // Band l - 1 as a1[l - 1 + m], band l - 2 as a2[l - 2 + m].
    let (Some(a1), Some(a2)) = (b1.get(..2 * l - 1), b2.get(..2 * l - 3)) else {
        return;
    };
    let Some((hs, hc)) = hi.split_at_mut_checked(l) else {
        return;
    };
    // The coefficients [a_lm, b_lm] of band l, m = 0..=l-1.
    let row = l * (l + 1) / 2;
    let table = T::rec_table().get(row..row + l);
    // m = 0.
    let [a, b] = coefficients::<T>(l, 0);
    if let (Some(h), Some(&q1), Some(&q2)) = (hc.first_mut(), a1.get(l - 1), a2.get(l - 2)) {
        *h = V::splat(a) * z * q1 - V::splat(b) * q2;
    }
    // The pairs 1 <= m <= l - 2, sharing a z: +m upwards from the centres, -m downwards.
    if let (Some(table), Some(hc), Some(hs), Some(c1), Some(s1), Some(c2), Some(s2)) = (
        table.and_then(|t| t.get(1..l - 1)),
        hc.get_mut(1..l - 1),
        hs.get_mut(2..l),
        a1.get(l..2 * l - 2),
        a1.get(1..l - 1),
        a2.get(l - 1..2 * l - 3),
        a2.get(..l - 2),
    ) {
        let c = hc.iter_mut().zip(c1).zip(c2);
        let s = hs
            .iter_mut()
            .rev()
            .zip(s1.iter().rev())
            .zip(s2.iter().rev());
        for ((&[a, b], ((hc, &c1), &c2)), ((hs, &s1), &s2)) in table.iter().zip(c).zip(s) {
            let (az, b) = (V::splat(a) * z, V::splat(b));
            *hc = az * c1 - b * c2;
            *hs = az * s1 - b * s2;
        }
    }
    // m = l - 1: b = 0, and the column's p_{l-2} is zero (`eval` subtracts b * 0 = +0, which
    // changes no value).
    let az = V::splat(coefficients::<T>(l, l - 1)[0]) * z;
    if let (Some(h), Some(&q)) = (hc.get_mut(l - 1), a1.get(2 * l - 2)) {
        *h = az * q;
    }
    if let (Some(h), Some(&q)) = (hs.get_mut(1), a1.first()) {
        *h = az * q;
    }
}

/// One step of the polar form on the state `(g, d)` of a column (`column_polar`'s
/// arithmetic in its order); returns `sign * g`, the sign applied after the product
/// (`(-s) g` and `-(s g)` are the same number).
#[cfg_attr(not(debug_assertions), inline(always))]
fn polar_step<T: Real, V: Lane<T>>(
    [alpha, beta, s]: [T; 3],
    odd: bool,
    u: V,
    flip: V,
    g: &mut V,
    d: &mut V,
) -> V {
    let alpha_u = V::splat(alpha) * u;
    polar_step_u(beta, s, odd, alpha_u, flip, g, d)
}

#[cfg_attr(not(debug_assertions), inline(always))]
fn polar_step_u<T: Real, V: Lane<T>>(
    beta: T,
    s: T,
    odd: bool,
    alpha_u: V,
    flip: V,
    g: &mut V,
    d: &mut V,
) -> V {
    *d = V::splat(beta) * *d - alpha_u * *g;
    *g = *g + *d;
    let v = V::splat(s) * *g;
    if odd { v * flip } else { v }
}

#[cfg_attr(not(debug_assertions), inline(always))]
fn polar_coefficients<T: Real>(l: usize, m: usize) -> [T; 3] {
    T::polar_table()
        .get(l * (l + 1) / 2 + m)
        .copied()
        .unwrap_or([T::ZERO; 3])
}

/// Band `l >= 2` in polar form into `hi`, except the sectoral pair: every column `m <= l - 1`
/// steps its state once.
#[cfg_attr(not(debug_assertions), inline(always))]
fn band_polar<T: Real, V: Lane<T>>(
    l: usize,
    hi: &mut [V],
    u: V,
    flip: V,
    g: &mut [V],
    d: &mut [V],
) {
    let Some((hs, hc)) = hi.split_at_mut_checked(l) else {
        return;
    };
    if let (Some(h), Some(g0), Some(d0)) = (hc.first_mut(), g.first_mut(), d.first_mut()) {
        *h = polar_step(polar_coefficients::<T>(l, 0), l % 2 == 1, u, flip, g0, d0);
    }
    for m in 1..l {
        let [alpha, beta, s] = polar_coefficients::<T>(l, m);
        let alpha_u = V::splat(alpha) * u;
        let odd = (l - m) % 2 == 1;
        let (Some([gc, gs]), Some([dc, ds])) = (
            g.get_mut(2 * m..2 * m + 2)
                .and_then(|p| <&mut [V; 2]>::try_from(p).ok()),
            d.get_mut(2 * m..2 * m + 2)
                .and_then(|p| <&mut [V; 2]>::try_from(p).ok()),
        ) else {
            return;
        };
        let vc = polar_step_u(beta, s, odd, alpha_u, flip, gc, dc);
        let vs = polar_step_u(beta, s, odd, alpha_u, flip, gs, ds);
        if let Some(h) = hc.get_mut(m) {
            *h = vc;
        }
        if let Some(h) = hs.get_mut(l - m) {
            *h = vs;
        }
    }
}

/// Writes `tile` (the values for `ks`) into `rows[i][ks]` for the lanes `i < count`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn flush<T: Real, V: Lane<T>, S: Slot<T>>(
    tile: Option<&[V]>,
    rows: &mut [&mut [S]],
    ks: core::ops::Range<usize>,
    n: usize,
    count: usize,
) {
    let Some(tile) = tile else {
        return;
    };
    if count >= V::W && ks.start == 0 && ks.end == n {
        // The whole rows (a tile written once): no sub-slicing.
        V::transpose(tile, rows);
    } else if count >= V::W {
        let mut part: [&mut [S]; MAX_W] = Default::default();
        for (p, r) in part.iter_mut().zip(rows.iter_mut()) {
            if let Some(r) = r.get_mut(ks.clone()) {
                *p = r;
            }
        }
        if let Some(part) = part.get_mut(..V::W) {
            V::transpose(tile, part);
        }
    } else {
        let mut buf = [T::ZERO; MAX_W];
        for (j, t) in tile.iter().enumerate() {
            t.store(&mut buf);
            for (row, &v) in rows.iter_mut().zip(&buf).take(count) {
                if let Some(s) = row.get_mut(ks.start + j) {
                    s.set(v);
                }
            }
        }
    }
}

/// Smallest `x^2 + y^2` of a direction the tiles take at band limit `lmax`:
/// `2^(-2E/(lmax+2))` rounded up to a power of two, `E` = 100 (f32) or 900 (f64). Above it,
/// the smallest numbers the recurrence forms (`sin^m t` for `m <= lmax`, times
/// `1 - |z| ~ sin^2 t / 2` in the polar form) stay above `2^-E`, far from the subnormal
/// range, so plain range gives what `eval`'s extended range gives. Closer to a pole the
/// batch takes the one-direction path, extended range included.
#[must_use]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn pole_threshold<T: Real>(lmax: usize) -> T {
    let e: i32 = if core::mem::size_of::<T>() == 4 {
        100
    } else {
        900
    };
    // A normal power of two (the exponent lies in -(2E)/5 ..= 0), built from its bits so
    // that a constant `lmax` folds it to a constant.
    let k = -(2 * e) / (lmax as i32 + 2);
    T::exp2i(k).unwrap_or_else(|| T::ONE.scalbn(k))
}

/// Directions queued for a polar-form tile, with where each lane's result goes.
struct Queue<T, D> {
    x: [T; MAX_W],
    y: [T; MAX_W],
    z: [T; MAX_W],
    dest: [D; MAX_W],
    len: usize,
}

impl<T: Real, D: Default> Queue<T, D> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn new() -> Self {
        Self {
            x: [T::ZERO; MAX_W],
            y: [T::ZERO; MAX_W],
            z: [T::ONE; MAX_W],
            dest: Default::default(),
            len: 0,
        }
    }

    /// Adds a direction; true when `w` are queued.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn push(&mut self, d: [T; 3], dest: D, w: usize) -> bool {
        let i = self.len;
        if let (Some(x), Some(y), Some(z), Some(r)) = (
            self.x.get_mut(i),
            self.y.get_mut(i),
            self.z.get_mut(i),
            self.dest.get_mut(i),
        ) {
            (*x, *y, *z) = (d[0], d[1], d[2]);
            *r = dest;
            self.len += 1;
        }
        self.len >= w
    }

    /// The queued directions as lanes (unused lanes repeat lane 0, a valid direction of
    /// the queue's form), their destinations and their count; empties the queue.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn take<V: Lane<T>>(&mut self) -> ([V; 3], [D; MAX_W], usize) {
        let count = self.len;
        let (x0, y0, z0) = (self.x[0], self.y[0], self.z[0]);
        let dir = [
            V::load(self.x.get(..count).unwrap_or(&[]), x0),
            V::load(self.y.get(..count).unwrap_or(&[]), y0),
            V::load(self.z.get(..count).unwrap_or(&[]), z0),
        ];
        self.len = 0;
        (dir, core::mem::take(&mut self.dest), count)
    }
}

/// Runs the polar queue of row destinations through a tile.
#[cfg_attr(not(debug_assertions), inline(always))]
fn run_rows<T: Real, V: Lane<T>, S: Slot<T>, const CAP: usize, const COLS: usize>(
    q: &mut Queue<T, &mut [S]>,
    lmax: usize,
    tile: &mut Tile<V, CAP, COLS>,
) {
    if q.len == 0 {
        return;
    }
    let (dir, mut rows, count) = q.take::<V>();
    let n = (lmax + 1) * (lmax + 1);
    if let Some(rows) = rows.get_mut(..V::W) {
        let mut sink = Rows { rows, n, count };
        tile_rows::<T, V, _, CAP, COLS>(lmax, Form::Polar, &dir, tile, &mut sink);
    }
}

/// The lanes of a chunk of directions normalized as `eval` normalizes, and which of them
/// (bit `i` for lane `i`, lanes of the chunk only) need another route than the standard
/// tile.
struct Chunk<T, V> {
    unit: [V; 3],
    /// Extreme length: `r2` outside `[SCALE_DOWN, SCALE_UP]`.
    raw: u32,
    /// Closer to a pole than the threshold.
    near: u32,
    /// `|z| > POLE_X`.
    polar: u32,
    _t: core::marker::PhantomData<T>,
}

impl<T: Real, V: Lane<T>> Chunk<T, V> {
    /// Whether some lane needs another route.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn other(&self) -> bool {
        (self.raw | self.near | self.polar) != 0
    }

    /// The lanes that need another route, in lane order, with their routes; `polar`:
    /// whether the polar-form tiles serve the band limit (else their directions take the
    /// one-direction path). Masks, not a test per lane: most chunks hold one such lane.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn routes(&self, polar: bool) -> Routes<T> {
        let mut u = [[T::ZERO; MAX_W]; 3];
        for (u, v) in u.iter_mut().zip(self.unit) {
            v.store(u);
        }
        let raw = self.raw;
        let near = self.near & !raw;
        let unit = (if polar { 0 } else { self.polar }) & !raw & !near;
        Routes {
            bits: raw | near | unit | self.polar,
            raw,
            near,
            unit,
            u,
        }
    }
}

#[cfg_attr(not(debug_assertions), inline(always))]
fn normalize_chunk<T: Real, V: Lane<T>>(chunk: &[[T; 3]], thresh: T) -> Chunk<T, V> {
    let [x, y, z] = V::deinterleave(chunk);
    let r2 = x * x + y * y + z * z;
    let inv = r2.inv_sqrt();
    let unit = [x * inv, y * inv, z * inv];
    let rho2 = unit[0] * unit[0] + unit[1] * unit[1];
    // The padding lanes past the chunk count for nothing.
    let lanes = 1u32
        .checked_shl(chunk.len().min(MAX_W) as u32)
        .map_or(u32::MAX, |b| b.wrapping_sub(1));
    Chunk {
        unit,
        raw: (r2.lt_mask(V::splat(T::SCALE_DOWN)) | V::splat(T::SCALE_UP).lt_mask(r2)) & lanes,
        near: rho2.lt_mask(V::splat(thresh)) & lanes,
        polar: V::splat(T::POLE_X).lt_mask(unit[2].abs()) & lanes,
        _t: core::marker::PhantomData,
    }
}

/// How one lane of a chunk that needs another route goes: the one-direction path at the
/// direction as given (extreme length), at the unit direction closer to a pole than the
/// threshold (`Near`) or beyond `POLE_X` when no polar tile serves (`Unit`), or the polar
/// tile.
enum Route<T> {
    Raw,
    Near([T; 3]),
    Unit([T; 3]),
    Polar([T; 3]),
}

/// The lanes of a chunk that need another route ([`Chunk::routes`]): `(lane, route)`.
struct Routes<T> {
    bits: u32,
    raw: u32,
    near: u32,
    unit: u32,
    /// The unit directions' components, lane by lane.
    u: [[T; MAX_W]; 3],
}

impl<T: Real> Iterator for Routes<T> {
    type Item = (usize, Route<T>);

    #[cfg_attr(not(debug_assertions), inline(always))]
    fn next(&mut self) -> Option<(usize, Route<T>)> {
        if self.bits == 0 {
            return None;
        }
        let i = self.bits.trailing_zeros() as usize;
        let bit = self.bits & self.bits.wrapping_neg();
        self.bits &= !bit;
        let [x, y, z] = &self.u;
        let u = [
            x.get(i).copied().unwrap_or(T::ZERO),
            y.get(i).copied().unwrap_or(T::ZERO),
            z.get(i).copied().unwrap_or(T::ONE),
        ];
        let route = if self.raw & bit != 0 {
            Route::Raw
        } else if self.near & bit != 0 {
            Route::Near(u)
        } else if self.unit & bit != 0 {
            Route::Unit(u)
        } else {
            Route::Polar(u)
        };
        Some((i, route))
    }
}

/// The basis at `dirs[i] / |dirs[i]|` into row `i` of `out` (`(lmax+1)^2` values each), for
/// `3 <= lmax <= TILE_LMAX` served by `tile` (other band limits: nothing is written), equal
/// to [`eval`](crate::eval)'s rows bit for bit. Every direction must be valid (finite and
/// non-zero: the callers check); rows past `min(dirs.len(), out.len() / (lmax+1)^2)` are not
/// written.
///
/// Inlined (without debug assertions), so that a caller matching on `lmax` gets one
/// unrolled kernel per band limit.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn eval_rows<T: Real, V: Lane<T>, S: Slot<T>, const CAP: usize, const COLS: usize>(
    lmax: usize,
    dirs: &[[T; 3]],
    out: &mut [S],
    tile: &mut Tile<V, CAP, COLS>,
    fallback: &mut impl Fallback<T, S>,
) {
    if !(3..=TILE_LMAX).contains(&lmax) || V::W > MAX_W || !Tile::<V, CAP, COLS>::serves(lmax) {
        return;
    }
    let n = (lmax + 1) * (lmax + 1);
    let thresh = pole_threshold::<T>(lmax);
    let polar_tiles = Tile::<V, CAP, COLS>::serves_form(lmax, Form::Polar);
    let mut polar = Queue::<T, &mut [S]>::new();
    let count = dirs.len().min(out.len().checked_div(n).unwrap_or(0));
    let (Some(dirs), Some(out)) = (dirs.get(..count), out.get_mut(..count * n)) else {
        return;
    };
    let mut blocks = out.chunks_mut((n * V::W).max(1));
    for chunk in dirs.chunks(V::W) {
        let Some(block) = blocks.next() else {
            return;
        };
        let c = normalize_chunk::<T, V>(chunk, thresh);
        let count = chunk.len();
        let whole = count == V::W && n <= CAP;
        if whole {
            // A whole chunk whose bands the tile holds: written out once, into the block.
            let mut sink = Block {
                block: &mut *block,
                n,
            };
            tile_rows::<T, V, _, CAP, COLS>(lmax, Form::Standard, &c.unit, tile, &mut sink);
            if !c.other() {
                continue;
            }
        }
        let mut rows: [&mut [S]; MAX_W] = Default::default();
        for (r, b) in rows.iter_mut().zip(block.chunks_exact_mut(n.max(1))) {
            *r = b;
        }
        if !whole && let Some(rows) = rows.get_mut(..V::W) {
            let mut sink = Rows { rows, n, count };
            tile_rows::<T, V, _, CAP, COLS>(lmax, Form::Standard, &c.unit, tile, &mut sink);
        }
        if !c.other() {
            continue;
        }
        for (i, route) in c.routes(polar_tiles) {
            let (Some(row), Some(d)) = (rows.get_mut(i), chunk.get(i)) else {
                continue;
            };
            let row = core::mem::take(row);
            match route {
                // Extreme length: the one-direction path, with its rescaling.
                Route::Raw => fallback.row(lmax, *d, false, row),
                Route::Near(u) | Route::Unit(u) => fallback.row(lmax, u, true, row),
                Route::Polar(u) => {
                    if polar.push(u, row, V::W) {
                        run_rows(&mut polar, lmax, tile);
                    }
                }
            }
        }
    }
    run_rows(&mut polar, lmax, tile);
}

/// Irradiance at many normals: `out[i] = sum_k (a_l c_k) Y_k(normals[i] / |normals[i]|)`
/// over the bands `l <= 2` and the even bands of `0..=lmax` (`c = light`, `a_l =
/// A_hat_l`; see [`Dot`]), for `1 <= lmax <= TILE_LMAX` served by `tile` (else nothing is
/// written), with the routes of [`eval_rows`]; `one(n, unit)` is the one-direction path
/// for the normals no tile takes (`n` as given, or its unit direction). Every normal must
/// be valid. The basis values are `eval`'s; the sums run in four partial sums per lane.
///
/// With `defer_near`, the normals closer to a pole than [`pole_threshold`] are not written
/// (that is left to [`irradiance_near`]); returns how many there were.
#[allow(clippy::too_many_arguments)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn irradiance<T: Real, V: Lane<T>, S: Slot<T>, const CAP: usize, const COLS: usize>(
    lmax: usize,
    light: &[T],
    a: &[T],
    normals: &[[T; 3]],
    out: &mut [S],
    tile: &mut Tile<V, CAP, COLS>,
    one: &mut impl FnMut([T; 3], bool) -> T,
    defer_near: bool,
) -> usize {
    let mut deferred = 0;
    if !(1..=TILE_LMAX).contains(&lmax) || V::W > MAX_W || !Tile::<V, CAP, COLS>::serves(lmax) {
        return deferred;
    }
    let thresh = pole_threshold::<T>(lmax);
    let polar_tiles = Tile::<V, CAP, COLS>::serves_form(lmax, Form::Polar);
    let mut polar = Queue::<T, Option<&mut S>>::new();
    // The output's chunks taken one by one as in `eval_rows`, not zipped: see `Dot::take`.
    let mut dsts = out.chunks_mut(V::W.max(1));
    for chunk in normals.chunks(V::W.max(1)) {
        let Some(dst) = dsts.next() else {
            return deferred;
        };
        let c = normalize_chunk::<T, V>(chunk, thresh);
        let mut dot = Dot::<T, V>::new(light, a);
        tile_rows::<T, V, _, CAP, COLS>(lmax, Form::Standard, &c.unit, tile, &mut dot);
        let mut e = [T::ZERO; MAX_W];
        dot.sum().store(&mut e);
        for (d, &e) in dst.iter_mut().zip(&e) {
            d.set(e);
        }
        if !c.other() {
            continue;
        }
        // The standard sums are written; the other lanes are written again.
        let mut cells: [Option<&mut S>; MAX_W] = Default::default();
        for (c, d) in cells.iter_mut().zip(dst.iter_mut()) {
            *c = Some(d);
        }
        for (i, route) in c.routes(polar_tiles) {
            let (Some(d), Some(n)) = (cells.get_mut(i).and_then(Option::take), chunk.get(i)) else {
                continue;
            };
            match route {
                Route::Raw => d.set(one(*n, false)),
                Route::Near(_) if defer_near => deferred += 1,
                Route::Near(u) | Route::Unit(u) => d.set(one(u, true)),
                Route::Polar(u) => {
                    if polar.push(u, Some(d), V::W) {
                        run_dot(&mut polar, Form::Polar, lmax, light, a, tile);
                    }
                }
            }
        }
    }
    run_dot(&mut polar, Form::Polar, lmax, light, a, tile);
    deferred
}

/// The normals [`irradiance`] defers (closer to a pole than [`pole_threshold`] in `T`,
/// chunked and normalized as there, in lanes `V`), summed in f64 tiles of lanes `W` from
/// their unit directions in `T` and rounded once to `T`: their smallest values would leave
/// `T`'s range, not f64's (f32 normals). `one` takes those closer to a pole than the f64
/// threshold too. Band factors `a` in f64; arguments otherwise as for [`irradiance`]. The
/// sums are those of a one-lane f64 tile at the same unit direction, bit for bit.
#[allow(clippy::too_many_arguments)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn irradiance_near<
    T: Real,
    V: Lane<T>,
    W: Lane<f64>,
    S: Slot<T>,
    const CAP: usize,
    const COLS: usize,
>(
    lmax: usize,
    light: &[T],
    a: &[f64],
    normals: &[[T; 3]],
    out: &mut [S],
    tile: &mut Tile<W, CAP, COLS>,
    one: &mut impl FnMut([T; 3], bool) -> T,
) {
    if !(1..=TILE_LMAX).contains(&lmax)
        || V::W > MAX_W
        || W::W > MAX_W
        || !Tile::<W, CAP, COLS>::serves(lmax)
    {
        return;
    }
    let thresh = pole_threshold::<T>(lmax);
    let polar_tiles = Tile::<W, CAP, COLS>::serves_form(lmax, Form::Polar);
    // Standard and polar form.
    let mut queues = [
        Queue::<f64, Option<&mut S>>::new(),
        Queue::<f64, Option<&mut S>>::new(),
    ];
    let mut dsts = out.chunks_mut(V::W.max(1));
    for chunk in normals.chunks(V::W.max(1)) {
        let Some(dst) = dsts.next() else {
            break;
        };
        let c = normalize_chunk::<T, V>(chunk, thresh);
        if c.near & !c.raw == 0 {
            continue;
        }
        let mut cells: [Option<&mut S>; MAX_W] = Default::default();
        for (c, d) in cells.iter_mut().zip(dst.iter_mut()) {
            *c = Some(d);
        }
        for (i, route) in c.routes(polar_tiles) {
            let (Route::Near(u), Some(d)) = (route, cells.get_mut(i).and_then(Option::take)) else {
                continue;
            };
            let w = u.map(T::to_f64);
            match wide_form(lmax, w, polar_tiles) {
                None => d.set(one(u, true)),
                Some(form) => {
                    let q = &mut queues[(form == Form::Polar) as usize];
                    if q.push(w, Some(d), W::W) {
                        run_dot(q, form, lmax, light, a, tile);
                    }
                }
            }
        }
    }
    let [standard, polar] = &mut queues;
    run_dot(standard, Form::Standard, lmax, light, a, tile);
    run_dot(polar, Form::Polar, lmax, light, a, tile);
}

/// The form of the f64 tile that takes the unit direction `w` at band limit `lmax`, or
/// `None` when none does (closer to a pole than the f64 threshold, or beyond `POLE_X` with
/// no polar tiles).
#[must_use]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn wide_form(lmax: usize, w: [f64; 3], polar_tiles: bool) -> Option<Form> {
    let form = if w[2].abs() > <f64 as crate::real::internals::Internals>::POLE_X {
        Form::Polar
    } else {
        Form::Standard
    };
    let near = w[0] * w[0] + w[1] * w[1] < pole_threshold::<f64>(lmax);
    (!near && (form == Form::Standard || polar_tiles)).then_some(form)
}

/// Runs a queue of irradiance destinations through a tile of `form`, the sums (in `T`)
/// rounded to the destinations' type `U`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn run_dot<
    T: Real,
    V: Lane<T>,
    U: Real,
    S: Slot<U>,
    C: Real,
    const CAP: usize,
    const COLS: usize,
>(
    q: &mut Queue<T, Option<&mut S>>,
    form: Form,
    lmax: usize,
    c: &[C],
    a: &[T],
    tile: &mut Tile<V, CAP, COLS>,
) {
    if q.len == 0 {
        return;
    }
    let (dir, dests, count) = q.take::<V>();
    let mut dot = Dot::<T, V, C>::new(c, a);
    tile_rows::<T, V, _, CAP, COLS>(lmax, form, &dir, tile, &mut dot);
    let mut e = [T::ZERO; MAX_W];
    dot.sum().store(&mut e);
    for (d, &e) in dests.into_iter().zip(&e).take(count) {
        if let Some(d) = d {
            d.set(exact::<T, U>(e));
        }
    }
}

/// The one-direction path for the rows a tile does not serve, supplied by the caller
/// (the kernels sit below the basis).
pub trait Fallback<T, S> {
    /// Writes the basis for bands `0..=lmax` at `dir` into `row`: `dir` as given when
    /// `unit`, else `dir / |dir|` (any valid direction, extreme lengths included).
    fn row(&mut self, lmax: usize, dir: [T; 3], unit: bool, row: &mut [S]);
}

/// [`eval_rows`] with the dispatch on `lmax` done once: [`eval_small_rows`] up to
/// [`SMALL_LMAX`], [`eval_large_rows`] above.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn eval_batch_rows<T: Real, V: Lane<T>, S: Slot<T>>(
    lmax: usize,
    dirs: &[[T; 3]],
    out: &mut [S],
    fallback: &mut impl Fallback<T, S>,
) {
    if lmax <= SMALL_LMAX {
        eval_small_rows::<T, V, S>(lmax, dirs, out, fallback);
    } else {
        eval_large_rows::<T, V, S>(lmax, dirs, out, fallback);
    }
}

/// [`eval_rows`] for `3 <= lmax <= SMALL_LMAX`: each band limit gets its own unrolled
/// kernel and a [`SmallTile`]. Nothing is written for other band limits.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn eval_small_rows<T: Real, V: Lane<T>, S: Slot<T>>(
    lmax: usize,
    dirs: &[[T; 3]],
    out: &mut [S],
    fallback: &mut impl Fallback<T, S>,
) {
    macro_rules! small {
        ($($l:literal)*) => {
            match lmax {
                $($l => {
                    let mut tile = SmallTile::<V>::new(V::splat(T::ZERO));
                    eval_rows::<T, V, S, _, _>($l, dirs, out, &mut tile, fallback);
                })*
                _ => {}
            }
        };
    }
    small!(3 4 5 6 7 8 9 10);
}

/// [`eval_rows`] for `SMALL_LMAX < lmax <= TILE_LMAX`, in the loop form and a full
/// [`Tile`]. Nothing is written for other band limits.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn eval_large_rows<T: Real, V: Lane<T>, S: Slot<T>>(
    lmax: usize,
    dirs: &[[T; 3]],
    out: &mut [S],
    fallback: &mut impl Fallback<T, S>,
) {
    if lmax > SMALL_LMAX {
        let mut tile = Tile::<V>::new(V::splat(T::ZERO));
        eval_rows::<T, V, S, TILE_CAP, TILE_COLS>(lmax, dirs, out, &mut tile, fallback);
    }
}
