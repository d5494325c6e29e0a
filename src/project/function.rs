//! Projection of a function given as a callback, by a product rule exact for the band
//! limit: Gauss-Legendre nodes in `z = cos t` times a uniform rule in `p`.

use super::ring::Ring;
use super::sink::{self, Block, Produce, Sink};
use crate::error::{Error, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;
use crate::trig;

/// Projects a function given as a callback of the unit direction onto bands `0..=lmax`,
/// by Gauss-Legendre quadrature in `z` (`nodes` points) times the uniform rule in the
/// azimuth (`2 nodes` points), accumulated in f64.
///
/// The rule integrates polynomials on the sphere of degree `2 nodes - 1` exactly, so the
/// projection is exact (to rounding) when `f` is band-limited to degree
/// `2 nodes - 1 - lmax`; choose `nodes >= (degree + lmax) / 2 + 1`.
///
/// Computed by rings (`project::ring`): each ring of constant `z` is reduced to its Fourier
/// sums for up to 32 orders at a time (`O(nodes lmax)` per ring, no trigonometry per point)
/// and one Legendre column per order then spreads them over the bands (`O(lmax^2)` per
/// ring), summed in `out` itself (f64 outputs; f32 outputs as pairs of f32, in a few passes).
/// Cost: `O(nodes^2 lmax + nodes lmax^2)`; `f` is called `2 nodes^2` times to check every
/// value before anything is written, then `2 nodes^2` times per sweep of 32 orders
/// (measured on a shared x86-64 machine under load, with a trivial callback: 7 ms in f64 and
/// 12 ms in f32 at `lmax = 64`, 130 nodes; 40 us at `lmax = 8`, 18 nodes).
///
/// # Errors
/// [`Error::Callback`] when `f` returns NaN or infinity (every value is checked before
/// anything is written; a non-deterministic `f` failing on a later call leaves `out` partly
/// written), [`Error::BufferTooSmall`], [`Error::LmaxTooLarge`], [`Error::Domain`] for
/// `nodes` of 0 or above 2^24, [`Error::Overflow`] when finite values of `f` give a
/// coefficient beyond the type's range, checked before anything is written: when the bound
/// `sum |w f| sqrt((2 lmax + 1)/(4 pi))` exceeds half the largest finite value, the rings
/// are swept once more per window of 64 outputs without writing (calling `f` again; it must
/// return the same values), and the error is returned when the terms of some output sum in
/// magnitude beyond half the largest finite value; also, in f64, when `4 nodes max |f|`
/// exceeds half the largest double (a ring's sums could overflow). An `f` that changes its
/// values after the check may leave `out` partly written, with this error.
///
/// ```
/// // f(w) = z is sqrt(4 pi / 3) Y_{1,0}.
/// let mut c = [0.0f64; 4];
/// spharm::project::function(1, 4, |d: [f64; 3]| d[2], &mut c).unwrap();
/// assert!((c[2] - (4.0 * core::f64::consts::PI / 3.0).sqrt()).abs() < 1e-14);
/// ```
pub fn function<T: Real>(
    lmax: usize,
    nodes: usize,
    f: impl FnMut([T; 3]) -> T,
    out: &mut [T],
) -> Result<(), Error> {
    prefix_mut(out, checked_count(lmax)?)?;
    function_into(lmax, nodes, f, |n| prefix_mut(out, n))
}

/// [`function`] with the output obtained only once every callback value has been checked:
/// `out((lmax+1)^2)` is called once. This is how the C ABI keeps a caller's buffer untouched
/// when the callback fails.
#[doc(hidden)]
pub fn function_into<'a, T: Real>(
    lmax: usize,
    nodes: usize,
    mut f: impl FnMut([T; 3]) -> T,
    out: impl FnOnce(usize) -> Result<&'a mut [T], Error>,
) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    if nodes == 0 || nodes > (1 << 24) {
        return Err(Error::Domain);
    }
    // Every value checked before anything is written; sum |w f| (which with max |Y| bounds
    // the terms of every output) and max |f| (which bounds the rings' sums) on the way.
    let mut bad = false;
    let (mut total, mut big) = (0.0f64, 0.0f64);
    let dphi = core::f64::consts::PI / nodes as f64;
    for i in 0..nodes {
        let Some((z, wz)) = crate::quadrature::gauss_legendre(nodes, i) else {
            continue;
        };
        let s = libm::sqrt((1.0 - z) * (1.0 + z));
        ring_points(nodes, z, s, |_, dirs| {
            for d in dirs.into_iter().flatten() {
                let v = f(d.map(T::from_f64));
                bad |= !v.is_finite();
                let a = v.to_f64().abs();
                total += wz * dphi * a;
                big = big.max(a);
            }
        });
        if bad {
            return Err(Error::Callback);
        }
    }
    let mut rings = Rings {
        f,
        nodes,
        bad: false,
    };
    // A ring's Fourier sums reach 2 nodes max |f|, its two halves' sum and difference twice.
    if !crate::range::fits::<f64>(4.0 * nodes as f64 * big) {
        return Err(Error::Overflow);
    }
    if !crate::range::fits::<T>(total * crate::range::basis_bound(lmax))
        && !sink::in_range::<T>(lmax, 1, &mut rings)
    {
        return Err(if rings.bad {
            Error::Callback
        } else {
            Error::Overflow
        });
    }
    // A callback that changed its values between the check and now.
    if rings.bad {
        return Err(Error::Callback);
    }
    let out = prefix_mut(out(n)?, n)?;
    sink::run(lmax, 1, out, &mut rings);
    // A callback that was finite at every point the first time but not the next (or grew).
    if rings.bad {
        return Err(Error::Callback);
    }
    if !out.iter().all(|v| v.is_finite()) {
        return Err(Error::Overflow);
    }
    Ok(())
}

/// The rings of the product rule as a producer: one ring at a time (the Gauss-Legendre
/// node and its weight), its orders in sweeps of [`ORDERS`].
struct Rings<F> {
    f: F,
    nodes: usize,
    /// A value was not finite (read as 0).
    bad: bool,
}

impl<T: Real, F: FnMut([T; 3]) -> T> Produce<T> for Rings<F> {
    fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
        let (a, b) = (block.a, block.b);
        let nodes = self.nodes;
        let dphi = core::f64::consts::PI / nodes as f64;
        for i in 0..nodes {
            let Some((z, wz)) = crate::quadrature::gauss_legendre(nodes, i) else {
                continue;
            };
            let s = libm::sqrt((1.0 - z) * (1.0 + z));
            let mut ring = Ring::new(z.abs(), s, wz * dphi);
            let sign = if z < 0.0 { -1.0 } else { 1.0 };
            sink.begin();
            let mut m0 = a;
            while m0 < b {
                let mb = ORDERS.min(b - m0);
                let sums = ring_sums(&mut self.f, nodes, z, s, m0, mb, &mut self.bad);
                for (mi, sm) in sums.iter().enumerate().take(mb) {
                    // A ring at -|z|: its odd bands change sign.
                    let even = [*sm];
                    let odd = [[sign * sm[0], sign * sm[1]]];
                    ring.add(lmax, m0 + mi, &even, &odd, 0, sink);
                }
                m0 += mb;
            }
        }
    }
}

/// Orders per sweep of a ring: one sweep calls `f` at each of its `2 nodes` points.
const ORDERS: usize = 32;

/// Columns between exact phases: the phase `e^(i m0 p_j)` is stepped by complex
/// multiplication in between (no error growth beyond `ANCHOR` steps).
const ANCHOR: usize = 32;

/// Calls `visit(e^(i p), [dir(p), dir(-p)])` for the `2 nodes` points `p_j = j pi / nodes`
/// of the ring at `z` (`s = sqrt(1 - z^2)`): `p = 0` and `p = pi` alone (the second
/// direction `None`), then the pairs `p_j`, `-p_j`. `e^(i p_j)` is exact (`sincos`) every
/// `ANCHOR` columns and stepped by complex multiplication in between, so the directions
/// here are the ones `f` is called with, each time.
fn ring_points(
    nodes: usize,
    z: f64,
    s: f64,
    mut visit: impl FnMut((f64, f64), [Option<[f64; 3]>; 2]),
) {
    let dir = |(c, sn): (f64, f64)| [s * c, s * sn, z];
    visit((1.0, 0.0), [Some(dir((1.0, 0.0))), None]);
    visit((-1.0, 0.0), [Some(dir((-1.0, 0.0))), None]);
    let dphi = core::f64::consts::PI / nodes as f64;
    let (s1, c1) = trig::sincos(dphi);
    let mut one = (1.0, 0.0);
    for j in 1..nodes {
        one = if (j - 1) % ANCHOR == 0 {
            let (sp, cp) = trig::sincos(dphi * j as f64);
            (cp, sp)
        } else {
            (one.0 * c1 - one.1 * s1, one.1 * c1 + one.0 * s1)
        };
        visit(one, [Some(dir(one)), Some(dir((one.0, -one.1)))]);
    }
}

/// The Fourier sums `sum_j f(p_j) (cos m p_j, sin m p_j)` of the ring at `z` for the orders
/// `m0..m0 + mb` (`mb <= ORDERS`), one call of `f` per point ([`ring_points`]). Points `p`
/// and `-p` are taken together: their sum meets the cosines and their difference the sines.
/// `e^(i m0 p)` is stepped along the ring like `e^(i p)` (exact at the same anchors).
fn ring_sums<T: Real>(
    f: &mut impl FnMut([T; 3]) -> T,
    nodes: usize,
    z: f64,
    s: f64,
    m0: usize,
    mb: usize,
    bad: &mut bool,
) -> [[f64; 2]; ORDERS] {
    // e^(i pi n / nodes), the turns reduced exactly in integers first.
    let turn = |n: u64| {
        let w = nodes as u64;
        // nodes >= 1; checked_rem keeps the division-by-zero panic path out of the C ABI.
        let n = n.checked_rem(2 * w).unwrap_or(0);
        trig::sincos(core::f64::consts::PI * n as f64 / w as f64)
    };
    let (sm0, cm0) = turn(m0 as u64);
    let mut sums = [[0.0f64; 2]; ORDERS];
    let mut first = (1.0, 0.0);
    let mut j = 0usize;
    ring_points(nodes, z, s, |one, dirs| {
        let mut v = [0.0f64; 2];
        for (vi, d) in v.iter_mut().zip(dirs) {
            if let Some(d) = d {
                let v = f(d.map(T::from_f64));
                if v.is_finite() {
                    *vi = v.to_f64();
                } else {
                    *bad = true;
                }
            }
        }
        // e^(i m0 p) for this point: 1 at p = 0, (-1)^m0 at p = pi, stepped after.
        first = match j {
            0 => (1.0, 0.0),
            1 => (if m0 % 2 == 0 { 1.0 } else { -1.0 }, 0.0),
            _ if (j - 2) % ANCHOR == 0 => {
                let (sq, cq) = turn(m0 as u64 * (j - 1) as u64);
                (cq, sq)
            }
            _ => (first.0 * cm0 - first.1 * sm0, first.1 * cm0 + first.0 * sm0),
        };
        j += 1;
        let (e, d) = (v[0] + v[1], v[0] - v[1]);
        let mut ph = first;
        for sm in sums.iter_mut().take(mb) {
            sm[0] += e * ph.0;
            sm[1] += d * ph.1;
            ph = (ph.0 * one.0 - ph.1 * one.1, ph.1 * one.0 + ph.0 * one.1);
        }
    });
    sums
}
