//! The lane-vector abstraction of the kernels: `W` values of one precision, one per
//! direction, with the arithmetic the kernels use and the few memory operations a target
//! can do better than a loop (de-interleaving directions, transposing a tile into rows).
//!
//! [`Simd`] implements it with plain arrays and loops, which the compiler vectorizes; the
//! C ABI crate implements it a second time with AVX2 registers and intrinsics. Every
//! arithmetic operation is the IEEE operation of `T` in each lane (no fused multiply-add, no
//! approximation), so the two give the same bits.

use core::ops::{Add, Div, Mul, Sub};

use crate::real::Real;

use super::l2::Slot;

/// `W` lanes of `T`, one direction per lane.
///
/// Implementations must compute every operation exactly as `T` does in each lane, and
/// [`inv_sqrt`](Lane::inv_sqrt) as a correctly rounded square root followed by a correctly
/// rounded division.
pub trait Lane<T: Real>:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// Number of lanes (at most [`MAX_W`]).
    const W: usize;
    /// Every lane `v`.
    fn splat(v: T) -> Self;
    /// Lanes `0..W` from `a[0..W]`; lanes past `a.len()` are `pad`.
    fn load(a: &[T], pad: T) -> Self;
    /// Lanes `0..min(W, a.len())` into `a`.
    fn store(self, a: &mut [T]);
    /// `1 / sqrt(v)` per lane: `T::ONE / v.sqrt()`.
    fn inv_sqrt(self) -> Self;
    /// `sqrt(v)` per lane, correctly rounded.
    fn sqrt(self) -> Self;
    /// The seed of [`rsqrt`](super::l2::rsqrt) per lane: `from_bits(MAGIC - to_bits(v) / 2)`
    /// with [`RSQRT_MAGIC_F32`](super::l2::RSQRT_MAGIC_F32) or
    /// [`RSQRT_MAGIC_F64`](super::l2::RSQRT_MAGIC_F64).
    fn rsqrt_seed(self) -> Self;
    /// [`rsqrt`](super::l2::rsqrt) per lane, bit for bit: the reciprocal square root of the
    /// l <= 2 batches (the seed, then the same Newton steps in lane arithmetic).
    #[inline(always)]
    fn rsqrt(self) -> Self {
        let (half, three_halves) = (Self::splat(T::HALF), Self::splat(T::from_f64(1.5)));
        super::l2::rsqrt_refine(self, self.rsqrt_seed(), half, three_halves, T::RSQRT_STEPS)
    }
    /// `|v|` per lane.
    fn abs(self) -> Self;
    /// The lanes where `self < o` (false for NaN), as bits: bit `i` for lane `i`.
    fn lt_mask(self, o: Self) -> u32;
    /// The components of directions `d[0..W]` as three lane vectors; lanes past `d.len()`
    /// hold `(0, 0, 1)`.
    fn deinterleave(d: &[[T; 3]]) -> [Self; 3];
    /// `rows[i][j] = lane i of tile[j]` for `j < tile.len()` and `i < W`. Writes nothing
    /// unless `rows.len() == W` and every row is exactly `tile.len()` long.
    fn transpose<S: Slot<T>>(tile: &[Self], rows: &mut [&mut [S]]);
    /// [`transpose`](Lane::transpose) into `W` consecutive rows of `block`: row `i` is
    /// `block[i n..(i + 1) n]` for `n = tile.len()`. Writes nothing unless `block` is exactly
    /// `W n` long.
    #[inline(always)]
    fn transpose_block<S: Slot<T>>(tile: &[Self], block: &mut [S]) {
        let n = tile.len();
        if n == 0 || block.len() != Self::W * n {
            return;
        }
        // Split off row by row: `chunks_exact_mut` would keep a panic path (its chunk size
        // is checked for zero) in the C ABI's exports.
        let mut rows: [&mut [S]; MAX_W] = Default::default();
        let mut rest = block;
        for r in rows.iter_mut().take(Self::W) {
            let Some((row, tail)) = rest.split_at_mut_checked(n) else {
                return;
            };
            (*r, rest) = (row, tail);
        }
        if let Some(rows) = rows.get_mut(..Self::W) {
            Self::transpose(tile, rows);
        }
    }
}

/// Upper bound of [`Lane::W`] (stack buffers of lane values are this long): 16 where the
/// tiled kernels run (the C ABI's AVX2 build pairs registers), 8 elsewhere.
pub const MAX_W: usize = if super::tile::TILED { 16 } else { 8 };

/// [`Lane`] as an array and loops.
#[derive(Clone, Copy, Debug)]
pub struct Simd<T, const W: usize>(pub [T; W]);

macro_rules! simd_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<T: Real, const W: usize> $tr for Simd<T, W> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                Simd(core::array::from_fn(|i| self.0[i] $op o.0[i]))
            }
        }
    };
}
simd_op!(Add, add, +);
simd_op!(Sub, sub, -);
simd_op!(Mul, mul, *);
simd_op!(Div, div, /);

impl<T: Real, const W: usize> Lane<T> for Simd<T, W> {
    const W: usize = W;

    #[inline(always)]
    fn splat(v: T) -> Self {
        Simd([v; W])
    }

    #[inline(always)]
    fn load(a: &[T], pad: T) -> Self {
        // A loop, not `array::from_fn`: called from many sites, `from_fn` is kept out of
        // line, and the C ABI's no-panic check then cannot see that the call never unwinds.
        let mut v = [pad; W];
        for (d, &s) in v.iter_mut().zip(a) {
            *d = s;
        }
        Simd(v)
    }

    #[inline(always)]
    fn store(self, a: &mut [T]) {
        for (d, s) in a.iter_mut().zip(self.0) {
            *d = s;
        }
    }

    #[inline(always)]
    fn inv_sqrt(self) -> Self {
        Simd(self.0.map(|v| T::ONE / v.sqrt()))
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        Simd(self.0.map(|v| v.sqrt()))
    }

    #[inline(always)]
    fn rsqrt_seed(self) -> Self {
        Simd(self.0.map(|v| v.rsqrt_seed()))
    }

    #[inline(always)]
    fn abs(self) -> Self {
        Simd(self.0.map(Real::abs))
    }

    #[inline(always)]
    fn lt_mask(self, o: Self) -> u32 {
        self.0
            .iter()
            .zip(&o.0)
            .enumerate()
            .fold(0, |m, (i, (x, y))| m | (u32::from(x < y) << i))
    }

    #[inline(always)]
    fn deinterleave(d: &[[T; 3]]) -> [Self; 3] {
        // Loops, as in `load`.
        let (mut x, mut y, mut z) = ([T::ZERO; W], [T::ZERO; W], [T::ONE; W]);
        for (((x, y), z), &[dx, dy, dz]) in x.iter_mut().zip(&mut y).zip(&mut z).zip(d) {
            (*x, *y, *z) = (dx, dy, dz);
        }
        [Simd(x), Simd(y), Simd(z)]
    }

    #[inline(always)]
    fn transpose<S: Slot<T>>(tile: &[Self], rows: &mut [&mut [S]]) {
        let n = tile.len();
        if rows.len() != W || rows.iter().any(|r| r.len() != n) {
            return;
        }
        if let Ok([r0, r1, r2, r3, r4, r5, r6, r7]) = <&mut [&mut [S]; 8]>::try_from(&mut *rows) {
            transpose8(tile, [r0, r1, r2, r3], [r4, r5, r6, r7]);
        } else if let Ok([r0, r1, r2, r3]) = <&mut [&mut [S]; 4]>::try_from(&mut *rows) {
            transpose4(tile, r0, r1, r2, r3);
        } else if let Ok([r0]) = <&mut [&mut [S]; 1]>::try_from(&mut *rows) {
            // One lane: a copy.
            for (d, t) in r0.iter_mut().zip(tile) {
                d.set(t.0[0]);
            }
        } else {
            for (j, t) in tile.iter().enumerate() {
                for (row, &v) in rows.iter_mut().zip(&t.0) {
                    if let Some(s) = row.get_mut(j) {
                        s.set(v);
                    }
                }
            }
        }
    }
}

// The transposes below are loops over the tile with each row a separate reference, so that
// the compiler knows the rows do not overlap (`noalias` survives inlining): it needs that to
// vectorize the stores, which it does with shuffles (interleaved loads).

#[inline(always)]
fn transpose8<T: Real, S: Slot<T>, const W: usize>(
    t: &[Simd<T, W>],
    lo: [&mut &mut [S]; 4],
    hi: [&mut &mut [S]; 4],
) {
    let [r0, r1, r2, r3] = lo;
    let [r4, r5, r6, r7] = hi;
    transpose8_rows(t, r0, r1, r2, r3, r4, r5, r6, r7);
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn transpose8_rows<T: Real, S: Slot<T>, const W: usize>(
    t: &[Simd<T, W>],
    r0: &mut [S],
    r1: &mut [S],
    r2: &mut [S],
    r3: &mut [S],
    r4: &mut [S],
    r5: &mut [S],
    r6: &mut [S],
    r7: &mut [S],
) {
    let n = t.len();
    let (Some(r0), Some(r1), Some(r2), Some(r3), Some(r4), Some(r5), Some(r6), Some(r7)) = (
        r0.get_mut(..n),
        r1.get_mut(..n),
        r2.get_mut(..n),
        r3.get_mut(..n),
        r4.get_mut(..n),
        r5.get_mut(..n),
        r6.get_mut(..n),
        r7.get_mut(..n),
    ) else {
        return;
    };
    for j in 0..n {
        // Called for W = 8 only (the caller checked the row count): the indices are in range.
        let v = &t[j].0;
        r0[j].set(v[0]);
        r1[j].set(v[1]);
        r2[j].set(v[2]);
        r3[j].set(v[3]);
        r4[j].set(v[4]);
        r5[j].set(v[5]);
        r6[j].set(v[6]);
        r7[j].set(v[7]);
    }
}

#[inline(always)]
fn transpose4<T: Real, S: Slot<T>, const W: usize>(
    t: &[Simd<T, W>],
    r0: &mut [S],
    r1: &mut [S],
    r2: &mut [S],
    r3: &mut [S],
) {
    let n = t.len();
    let (Some(r0), Some(r1), Some(r2), Some(r3)) = (
        r0.get_mut(..n),
        r1.get_mut(..n),
        r2.get_mut(..n),
        r3.get_mut(..n),
    ) else {
        return;
    };
    for j in 0..n {
        let v = &t[j].0;
        r0[j].set(v[0]);
        r1[j].set(v[1]);
        r2[j].set(v[2]);
        r3[j].set(v[3]);
    }
}
