//! The l <= 2 basis at many unit directions, in rows or planes: the Rust entry points of
//! the lane kernels in `kernels::l2` (vectorized across directions).
//!
//! Conventions as [`fixed`](super::fixed): ACN order, no Condon-Shortley phase. Like every
//! `l2` form, these take unit directions and check nothing but lengths.

use crate::error::{Error, prefix_mut};
use crate::kernels::l2::{l2_planes, l2_rows};
use crate::real::Real;

/// [`eval_l2`](crate::eval_l2) at many unit directions, not normalized and not checked (an
/// `l2` fast path): row `i` of `out` (9 values, ACN order) holds the l <= 2 basis at
/// `dirs[i]` as given (NaN in gives NaN out, and huge components overflow as
/// [`eval_l2`](crate::eval_l2) says). Vectorized across directions.
///
/// # Errors
/// [`Error::BufferTooSmall`] when `out.len() < 9 dirs.len()`; nothing is written then.
///
/// ```
/// let mut y = [0.0f32; 2 * 9];
/// spharm::basis::eval_l2_batch(&[[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], &mut y).unwrap();
/// assert_eq!(y[..9], spharm::eval_l2([0.0, 0.0, 1.0]));
/// assert_eq!(y[9..], spharm::eval_l2([1.0, 0.0, 0.0]));
/// ```
pub fn eval_l2_batch<T: Real>(dirs: &[[T; 3]], out: &mut [T]) -> Result<(), Error> {
    let needed = dirs.len().checked_mul(9).ok_or(Error::BufferTooSmall {
        needed: usize::MAX,
        got: out.len(),
    })?;
    let out = prefix_mut(out, needed)?;
    l2_rows(dirs, out);
    Ok(())
}

/// [`eval_l2`](crate::eval_l2) at many unit directions in planar (SoA) layout, not
/// normalized and not checked (an `l2` fast path): directions `(x[i], y[i], z[i])`, and
/// `out[k * n + i] = Y_k(dir i)` for `n = x.len()` (nine planes of `n` values). Vectorized
/// across directions, each plane written with unit stride (huge components overflow as
/// [`eval_l2`](crate::eval_l2) says).
///
/// # Errors
/// [`Error::BufferTooSmall`] when `y` or `z` is shorter than `x`, or `out.len() < 9 n`;
/// nothing is written then. Elements of `y` and `z` past `n` are ignored.
///
/// ```
/// let (x, y, z) = ([0.0f64, 1.0], [0.0, 0.0], [1.0, 0.0]);
/// let mut out = [0.0; 2 * 9];
/// spharm::basis::eval_l2_soa(&x, &y, &z, &mut out).unwrap();
/// assert_eq!(out[2 * 2], spharm::eval_l2([0.0, 0.0, 1.0])[2]); // Y_{1,0}, direction 0
/// assert_eq!(out[3 * 2 + 1], spharm::eval_l2([1.0, 0.0, 0.0])[3]); // Y_{1,1}, direction 1
/// ```
pub fn eval_l2_soa<T: Real>(x: &[T], y: &[T], z: &[T], out: &mut [T]) -> Result<(), Error> {
    let n = x.len();
    let too_small = |got| Error::BufferTooSmall { needed: n, got };
    let y = y.get(..n).ok_or(too_small(y.len()))?;
    let z = z.get(..n).ok_or(too_small(z.len()))?;
    let needed = n.checked_mul(9).ok_or(Error::BufferTooSmall {
        needed: usize::MAX,
        got: out.len(),
    })?;
    let out = prefix_mut(out, needed)?;
    l2_planes(x, y, z, out);
    Ok(())
}
