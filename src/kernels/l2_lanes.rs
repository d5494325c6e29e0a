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
