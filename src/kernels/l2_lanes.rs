//! The l <= 2 closed forms of [`l2`](super::l2) in lane vectors: `V::W` directions per step,
//! de-interleaved by the lanes ([`Lane::deinterleave`]), `1 / |d|` from [`Lane::rsqrt`], the
//! values formed in lanes. Each kernel does the operations of its one-direction form in the
//! same order, so every output has the same bits as there, whatever the lane width and
//! wherever the direction sits in the batch (a last partial step pads its lanes and writes
//! only its own slots).
//!
//! Conventions as [`l2`](super::l2): ACN order, no Condon-Shortley phase, direction
//! `(x, y, z) = (sin t cos p, sin t sin p, cos t)` after normalization. Every squared norm
//! must lie in `[2^-STEP, 2^STEP]` ([`all_ordinary`](super::l2::all_ordinary)); otherwise the
//! values are garbage, never a panic.

use crate::real::Real;

use super::l2::{self, Slot};
use super::lane::{Lane, MAX_W};

/// `out[i]` = [`l2::first_poly`]`::<N>(c, normals[i], rsqrt(|normals[i]|^2))`, bit for bit:
/// one channel of the l <= 2 irradiance polynomial ([`l2::RgbPoly`]) at `n / |n|`, for
/// `min(normals.len(), out.len())` normals.
#[inline(always)]
pub fn poly_normalized<T: Real, V: Lane<T>, S: Slot<T>, const N: usize>(
    c: &[T; 9],
    normals: &[[T; 3]],
    out: &mut [S],
) {
    let c = c.map(V::splat);
    // Both cut to one length first, so that the last steps pair up.
    let count = normals.len().min(out.len());
    let (Some(normals), Some(out)) = (normals.get(..count), out.get_mut(..count)) else {
        return;
    };
    // Whole steps apart from the last, so that their copies have a constant length.
    let (mut nc, mut oc) = (normals.chunks_exact(V::W), out.chunks_exact_mut(V::W));
    for (n, o) in (&mut nc).zip(&mut oc) {
        poly_step::<T, V, S, N>(&c, n, o);
    }
    poly_step::<T, V, S, N>(&c, nc.remainder(), oc.into_remainder());
}

/// One step of [`poly_normalized`]: up to `V::W` normals into as many slots. A function, not
/// a closure, so that it inlines into the caller's target features (the C ABI's AVX2 build).
#[inline(always)]
fn poly_step<T: Real, V: Lane<T>, S: Slot<T>, const N: usize>(
    c: &[V; 9],
    n: &[[T; 3]],
    o: &mut [S],
) {
    let [x, y, z] = V::deinterleave(n);
    let e = l2::first_poly::<V, N>(c, [x, y, z], (x * x + y * y + z * z).rsqrt());
    let mut lanes = [T::ZERO; MAX_W];
    e.store(&mut lanes);
    for (o, &v) in o.iter_mut().zip(&lanes) {
        o.set(v);
    }
}

/// Row `i` of `out` (`out[N i..N i + N]`) = the first `N` values (1, 4 or 9: `lmax` 0, 1
/// or 2) of [`l2::l2_normalized_r2`]`(dirs[i], |dirs[i]|^2)` on a target with
/// [`HARDWARE_SQRT`](l2::HARDWARE_SQRT), bit for bit (a square root and a division, which
/// is `eval`'s form): `V::W` directions per step, de-interleaved and transposed into their
/// rows by the lanes ([`Lane::transpose_block`]). For `min(dirs.len(), out.len() / N)`
/// rows; the last partial step is padded and copied. Every squared norm must lie in
/// `[2^-STEP, 2^STEP]` ([`all_ordinary`]).
#[inline(always)]
pub fn rows_normalized<T: Real, V: Lane<T>, S: Slot<T>, const N: usize>(
    dirs: &[[T; 3]],
    out: &mut [S],
) {
    const {
        assert!(
            N == 1 || N == 4 || N == 9,
            "rows of bands 0..=lmax, lmax <= 2"
        )
    };
    let count = dirs.len().min(out.len() / N);
    let (Some(dirs), Some(out)) = (dirs.get(..count), out.get_mut(..N * count)) else {
        return;
    };
    let (mut dc, mut oc) = (dirs.chunks_exact(V::W), out.chunks_exact_mut(N * V::W));
    for (d, o) in (&mut dc).zip(&mut oc) {
        rows_step::<T, V, S, N>(d, o);
    }
    // The last partial step: padded lanes (`deinterleave` fills them), transposed into a
    // stack block, then copied, so those rows have the same bits as the others.
    let (d, o) = (dc.remainder(), oc.into_remainder());
    if !d.is_empty() {
        let mut block = [T::ZERO; 9 * MAX_W];
        if let Some(b) = block.get_mut(..N * V::W) {
            rows_step::<T, V, T, N>(d, b);
            for (o, &b) in o.iter_mut().zip(b.iter()) {
                o.set(b);
            }
        }
    }
}

/// One step of [`rows_normalized`]: up to `V::W` directions into `V::W` rows of `o`. A
/// function, not a closure, so that it inlines into the caller's target features.
#[inline(always)]
fn rows_step<T: Real, V: Lane<T>, S: Slot<T>, const N: usize>(d: &[[T; 3]], o: &mut [S]) {
    let [x, y, z] = V::deinterleave(d);
    let r2 = x * x + y * y + z * z;
    // `l2_normalized_r2`'s form: the square root and the division run in parallel.
    let inv_r2 = V::splat(T::ONE) / r2;
    let inv_r = r2.sqrt() * inv_r2;
    let v = l2::l2_scaled_in([x, y, z], inv_r, inv_r2, V::splat(T::Y00), |c| {
        V::splat(T::from_f64(c))
    });
    if let Some(v) = v.get(..N) {
        V::transpose_block(v, o);
    }
}

/// [`l2::all_ordinary`] in lanes, the same answer: `V::W` squared norms per step (rounded as
/// [`l2::safe_norm2`] rounds them), compared with the range's neighbours so that NaN fails,
/// an early exit every 16 steps, the remainder by the scalar test.
#[inline(always)]
pub fn all_ordinary<T: Real, V: Lane<T>>(dirs: &[[T; 3]]) -> bool {
    let (lo, hi) = l2::safe_norm2_range::<T>();
    // Both ends are powers of two, so these products are exact: the float just below `lo`
    // and the one just above `hi`. `r2 >= lo` is then `below < r2`, false for NaN.
    let below = V::splat(lo * (T::ONE - T::EPSILON * T::HALF));
    let above = V::splat(hi * (T::ONE + T::EPSILON));
    let full = u32::MAX >> (32 - V::W);
    let mut ok = full;
    let mut steps = dirs.chunks_exact(V::W);
    for (i, d) in (&mut steps).enumerate() {
        let [x, y, z] = V::deinterleave(d);
        let r2 = x * x + y * y + z * z;
        ok &= below.lt_mask(r2) & r2.lt_mask(above);
        if i % 16 == 15 && ok != full {
            return false;
        }
    }
    ok == full && l2::all_ordinary(steps.remainder())
}
