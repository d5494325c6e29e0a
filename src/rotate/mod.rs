//! Rotation of real spherical-harmonic coefficient vectors, band by band, for any band
//! limit, with no allocation and no scratch memory that grows with `lmax`.
//!
//! ## Convention
//! `R` is a row-major 3x3 proper rotation acting on column vectors, `d -> R d`. Rotating the
//! function `f(d) = sum_k a_k Y_k(d)` by `R` gives `g(d) = f(R^T d)`, and [`by_matrix`] returns
//! the coefficients `b` of `g`: `sum_k b_k Y_k(R d) = sum_k a_k Y_k(d)` for every unit `d`.
//! The basis is spharm's real one (no Condon-Shortley phase, ACN order, orthonormal), so the
//! band-1 block is `R` itself with rows and columns permuted to `(y, z, x)`. Rotations
//! compose as matrices do: rotating by `R1` and then by `R2` is rotating by `R2 R1`.
//!
//! ## Algorithm
//! The matrix is first turned into a unit quaternion `(w, x, y, z)` by Shepperd's method
//! (J. Guidance and Control 1, 1978: the largest of `|w|, |x|, |y|, |z|` comes from a square
//! root of a diagonal combination that is at least 1, the other three from off-diagonal
//! sums and differences), which is accurate for every rotation and projects a nearly
//! orthonormal input onto one exact rotation that all bands share.
//!
//! **Bands 0..=2** (`lmax <= 2`): closed forms, no trigonometry. Band 1 is the permuted
//! matrix; band 2 is the action `Q -> R Q R^T` on the traceless symmetric `Q` with
//! `f(d) = 1/4 sqrt(15/pi) d^T Q d` on band 2 (MATH.md (26)), which is the 5x5 band-2
//! matrix with its entries, quadratic in those of `R`, left unexpanded. About 100 flops.
//!
//! **Any band** (`lmax >= 3`): z-y-z Euler factors with Wigner's small-d matrix generated on
//! the fly, in `wigner` (whose module docs give the recurrence and its range handling).
//!
//! **Cost.** `lmax <= 2`: about 150 flops and two square roots. Otherwise about
//! `(lmax+1)^3 / 6` column steps (one division, one square root and about 40 other flops
//! each) and `O(lmax^2)` more; no trigonometric call at all. Measured on x86-64 (f64; f32
//! alike): 30 ns for `lmax = 2`, 0.26 us for 3, 1.8 us for 8, 10 us for 16, 71 us for 32,
//! 1.9 ms for 100. Stack: a fixed set of scalars, no array that grows with `lmax`, no
//! allocation. The general path's frame is 712 bytes on x86-64 for f64 and 288 bytes on
//! thumbv7em for f32; with its callers, about 0.9 KiB and 0.5 KiB (f64 on thumbv7em, in
//! soft float, about 1.1 KiB).
//!
//! **Accuracy** (f64, `tests/rotate.rs`): the defining identity holds to `4e-15` of the
//! coefficient norm for l <= 16 (f32: `1.3e-6`), and the result equals re-projection by
//! exact quadrature to `1e-15`; band energies are preserved to `1.1e-14` relative at l = 32
//! and `3.3e-14` at l = 100, about `l` ulp (f32: `3e-5` at l = 400; f64 `5e-13` at
//! l = 1200 in a one-off run); a delta light's coefficients rotate to those of the rotated
//! direction within `1.4e-14` of the band norm at l = 100.

pub(crate) mod axes;
mod closed;
mod wigner;

pub use axes::{AxisMap, remap_axes, y_up_to_z_up, z_up_to_y_up};

use crate::error::{Error, prefix, prefix_mut};
use crate::index::Order;
use crate::index::checked_count;
use crate::real::Real;

/// The largest `|(R R^T - I)_ij|` accepted as a rotation: `1e-12` for f64, `1e-5` for f32.
#[inline]
fn tolerance<T: Real>() -> T {
    if T::EPSILON > T::from_f64(1e-10) {
        T::from_f64(1e-5)
    } else {
        T::from_f64(1e-12)
    }
}

/// Checks that a row-major 3x3 matrix is a proper rotation by the rule [`by_matrix`] applies:
/// every entry finite, every entry of `R R^T - I` within `1e-12` (f64) or `1e-5` (f32), and
/// `det R > 0`. Cost: about 40 flops.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite entry, [`Error::NotRotation`] otherwise.
///
/// ```
/// assert!(spharm::rotate::check_matrix(&[1.0f64, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_ok());
/// let mirror = [-1.0f64, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
/// assert_eq!(spharm::rotate::check_matrix(&mirror), Err(spharm::Error::NotRotation));
/// ```
pub fn check_matrix<T: Real>(rot: &[T; 9]) -> Result<(), Error> {
    if !rot.iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite);
    }
    let [r00, r01, r02, r10, r11, r12, r20, r21, r22] = *rot;
    let rows = [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]];
    let tol = tolerance::<T>();
    for (i, a) in rows.iter().enumerate() {
        for (j, b) in rows.iter().enumerate().skip(i) {
            let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
            let want = if i == j { T::ONE } else { T::ZERO };
            if (dot - want).abs() > tol {
                return Err(Error::NotRotation);
            }
        }
    }
    let det = r00 * (r11 * r22 - r12 * r21) - r01 * (r10 * r22 - r12 * r20)
        + r02 * (r10 * r21 - r11 * r20);
    if det > T::ZERO {
        Ok(())
    } else {
        Err(Error::NotRotation)
    }
}

/// `input` and `out` cut to the `(lmax+1)^2` coefficients of a rotation, and the input
/// checked finite: the checks every rotation starts with, in their order.
fn in_out<'a, 'b, T: Real>(
    lmax: usize,
    input: &'a [T],
    out: &'b mut [T],
) -> Result<(&'a [T], &'b mut [T]), Error> {
    let n = checked_count(lmax)?;
    let input = prefix(input, n)?;
    let out = prefix_mut(out, n)?;
    if !input.iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite);
    }
    Ok((input, out))
}

/// The unit quaternion `[w, x, y, z]` of a (validated) rotation matrix, by Shepperd's method.
///
/// The component of largest magnitude comes from a square root of a diagonal combination
/// that is at least 1 (the four `4 q_i^2` sum to 4), the other three from off-diagonal sums
/// or differences divided by it, so all four are accurate to a few ulp in absolute terms.
fn quaternion<T: Real>(rot: &[T; 9]) -> [T; 4] {
    let [r00, r01, r02, r10, r11, r12, r20, r21, r22] = *rot;
    let trace = r00 + r11 + r22;
    let half = T::HALF;
    let q = if trace >= r00 && trace >= r11 && trace >= r22 {
        let h = (T::ONE + trace).sqrt(); // 2 |w|
        let f = half / h; // 1 / (4 w)
        [half * h, (r21 - r12) * f, (r02 - r20) * f, (r10 - r01) * f]
    } else if r00 >= r11 && r00 >= r22 {
        let h = (T::ONE + r00 - r11 - r22).sqrt(); // 2 |x|
        let f = half / h;
        [(r21 - r12) * f, half * h, (r01 + r10) * f, (r02 + r20) * f]
    } else if r11 >= r22 {
        let h = (T::ONE - r00 + r11 - r22).sqrt(); // 2 |y|
        let f = half / h;
        [(r02 - r20) * f, (r01 + r10) * f, half * h, (r12 + r21) * f]
    } else {
        let h = (T::ONE - r00 - r11 + r22).sqrt(); // 2 |z|
        let f = half / h;
        [(r10 - r01) * f, (r02 + r20) * f, (r12 + r21) * f, half * h]
    };
    let [w, x, y, z] = q;
    let inv = T::ONE / (w * w + x * x + y * y + z * z).sqrt();
    [w * inv, x * inv, y * inv, z * inv]
}

/// The rotation matrix (row-major) of a unit quaternion.
fn matrix<T: Real>(q: [T; 4]) -> [T; 9] {
    let [w, x, y, z] = q;
    let two = T::ONE + T::ONE;
    let (xx, yy, zz) = (x * x, y * y, z * z);
    let (xy, xz, yz) = (x * y, x * z, y * z);
    let (wx, wy, wz) = (w * x, w * y, w * z);
    [
        T::ONE - two * (yy + zz),
        two * (xy - wz),
        two * (xz + wy),
        two * (xy + wz),
        T::ONE - two * (xx + zz),
        two * (yz - wx),
        two * (xz - wy),
        two * (yz + wx),
        T::ONE - two * (xx + yy),
    ]
}

/// A unit complex number `cos t + i sin t`, as `[cos, sin]`.
type Phase<T> = [T; 2];

/// The product of two unit complex numbers, renormalized to unit modulus by one Newton step
/// for `1/|z|` (`z (3 - |z|^2) / 2`), so that long chains of products keep `|z| = 1` to a
/// few ulp instead of drifting by an ulp per factor (which would scale band energies).
#[inline(always)]
fn mul<T: Real>(a: Phase<T>, b: Phase<T>) -> Phase<T> {
    let re = a[0] * b[0] - a[1] * b[1];
    let im = a[0] * b[1] + a[1] * b[0];
    let f = T::HALF * (T::from_f64(3.0) - (re * re + im * im));
    [re * f, im * f]
}

/// `|re + i im|` and the phase `(re + i im) / |re + i im|` (1 for zero), without overflow or
/// underflow in the squares.
fn polar<T: Real>(re: T, im: T) -> (T, Phase<T>) {
    let big = re.abs().max(im.abs());
    if big == T::ZERO {
        return (T::ZERO, [T::ONE, T::ZERO]);
    }
    let (u, v) = (re / big, im / big);
    let h = (u * u + v * v).sqrt();
    (big * h, [u / h, v / h])
}

/// `b = Z(t) b` in place for bands `0..=lmax` of `out` (exactly `(lmax+1)^2` long), where
/// `e1 = e^{i t}`: each pair `(b_{l,m}, b_{l,-m})` turns by `m t`.
///
/// `e^{i m t}` comes from `m` complex multiplications by `e1`; its error grows like `m`
/// ulp, which matches the conditioning of `cos(m t)` itself (`t` is only known to an ulp).
fn z_rotate<T: Real>(lmax: usize, e1: Phase<T>, out: &mut [T]) {
    let mut em = [T::ONE, T::ZERO];
    for m in 1..=lmax {
        em = mul(em, e1);
        let [c, s] = em;
        for l in m..=lmax {
            let k = l * l + l;
            let (Some(&u), Some(&v)) = (out.get(k + m), out.get(k - m)) else {
                continue;
            };
            if let Some(o) = out.get_mut(k + m) {
                *o = c * u - s * v;
            }
            if let Some(o) = out.get_mut(k - m) {
                *o = s * u + c * v;
            }
        }
    }
}

/// Rotates the real-SH coefficients `input` of bands `0..=lmax` by the rotation matrix
/// `rot`, writing `out`: `sum_k out_k Y_k(R d) = sum_k input_k Y_k(d)` for every unit `d`.
///
/// `rot` is row-major and acts on column vectors (`d -> R d`); the rotated function is
/// `g(d) = f(R^T d)`. Rotations compose like matrices: rotating by `R1`, then by `R2`, is
/// rotating by `R2 R1`. The real basis has no Condon-Shortley phase, so band 1
/// (`Y_{1,-1}, Y_{1,0}, Y_{1,1}` proportional to `y, z, x`) transforms by `R` with rows and
/// columns permuted to `(y, z, x)`. `input` and `out` hold at least `(lmax+1)^2` values in
/// ACN order; only the first `(lmax+1)^2` are read and written. `rot` is projected onto an
/// exact rotation (through its quaternion) so that every band sees the same rotation and
/// band energies are preserved even for a slightly non-orthonormal `rot`.
///
/// Cost: for `lmax <= 2`, closed forms without trigonometry (about 150 flops, 30 ns).
/// Otherwise `O(lmax^3)`: about `(lmax+1)^3 / 6` steps of a recurrence (a division, a
/// square root and about 40 flops each) plus `O(lmax^2)`, and no trigonometric call: on
/// x86-64, 0.26 us at `lmax = 3`, 10 us at 16, 71 us at 32, 1.9 ms at 100. No allocation and
/// no scratch growing with `lmax`: a fixed stack of about 0.9 KiB on x86-64 for f64 and
/// 0.5 KiB on thumbv7em for f32. The algorithm and its sources are in the module
/// documentation.
///
/// Accuracy (f64, `tests/rotate.rs`): the identity above holds to `4e-15` of the
/// coefficient norm for l <= 16, and the result equals re-projecting `f(R^T d)` by exact
/// quadrature to `1e-15`; band energies are preserved to `1.1e-14` relative at l = 32 and
/// `3.3e-14` at l = 100 (errors grow like `l` ulp). f32: the identity to `1.3e-6` of the
/// coefficient norm for l <= 16, band energies to `3e-5` at l = 400. Outputs are finite
/// for finite inputs short of the overflow threshold below: band norms are preserved, and
/// no partial sum exceeds `sqrt(2l+1)` times the band norm.
///
/// # Errors
/// Nothing is written to `out` on error. In order of checking:
/// [`Error::LmaxTooLarge`] for `lmax > LMAX_LIMIT`; [`Error::BufferTooSmall`] when `input`
/// or `out` is shorter than `(lmax+1)^2`; [`Error::NonFinite`] for a NaN or infinite entry
/// of `rot` or of `input[..(lmax+1)^2]`; [`Error::NotRotation`] when some entry of
/// `R R^T - I` exceeds `1e-12` (f64) or `1e-5` (f32) in magnitude, or `det R <= 0`;
/// [`Error::Overflow`] when `max |input| (2 lmax + 1)` exceeds half the largest finite value
/// (about `9e307 / (2 lmax + 1)` in f64, `1.7e38 / (2 lmax + 1)` in f32), beyond which the
/// bound above no longer keeps the outputs in range.
///
/// [`LMAX_LIMIT`]: crate::LMAX_LIMIT
///
/// ```
/// // A light from +z (band 1 only) rotated by 90 degrees about +x comes from -y.
/// let rot = [1.0f64, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]; // d -> R d sends z to -y
/// let light: [f64; 9] = spharm::eval_const([0.0, 0.0, 1.0]).unwrap();
/// let mut out = [0.0; 9];
/// spharm::rotate::by_matrix(2, &rot, &light, &mut out).unwrap();
/// let want: [f64; 9] = spharm::eval_const([0.0, -1.0, 0.0]).unwrap();
/// for k in 0..9 {
///     assert!((out[k] - want[k]).abs() < 1e-15);
/// }
/// ```
// Not inlined: its checks would be copied into every caller (firmware flash).
#[inline(never)]
pub fn by_matrix<T: Real>(
    lmax: usize,
    rot: &[T; 9],
    input: &[T],
    out: &mut [T],
) -> Result<(), Error> {
    rotate_with(lmax, rot, input, out, |quat, input, out| match lmax {
        0..=2 => closed::rotate_l2(lmax, &matrix(quat), input, out),
        _ => wigner::rotate_any(lmax, quat, input, out),
    })
}

/// [`by_matrix`] for `lmax <= 2` only ([`Error::LmaxTooLarge`] above, nothing written): the
/// closed form without the general path, so that the l <= 2 engine formats do not carry the
/// general path's frame on small targets' stacks.
pub(crate) fn by_matrix_l2<T: Real>(
    lmax: usize,
    rot: &[T; 9],
    input: &[T],
    out: &mut [T],
) -> Result<(), Error> {
    if lmax > 2 {
        return Err(Error::LmaxTooLarge);
    }
    rotate_with(lmax, rot, input, out, |quat, input, out| {
        closed::rotate_l2(lmax, &matrix(quat), input, out)
    })
}

/// [`by_matrix`]'s checks, then `rotate(quaternion, input, out)` on the checked prefixes.
#[inline(always)]
fn rotate_with<T: Real>(
    lmax: usize,
    rot: &[T; 9],
    input: &[T],
    out: &mut [T],
    rotate: impl FnOnce([T; 4], &[T], &mut [T]),
) -> Result<(), Error> {
    let (input, out) = in_out(lmax, input, out)?;
    if !rot.iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite);
    }
    check_matrix(rot)?;
    in_range(lmax, input)?;
    rotate(quaternion(rot), input, out);
    Ok(())
}

/// Rotates the coefficients of bands `0..=lmax` about the +z axis by `angle` radians
/// (right-handed: the matrix `[[c, -s, 0], [s, c, 0], [0, 0, 1]]`), writing `out`.
///
/// The same as [`by_matrix`] with that matrix: `b_{l,m} = cos(m t) a_{l,m} - sin(m t) a_{l,-m}`
/// and `b_{l,-m} = sin(m t) a_{l,m} + cos(m t) a_{l,-m}` for `m > 0`, `b_{l,0} = a_{l,0}`.
/// Cost: one `sincos` and `O(lmax^2)` multiplications; `cos(m t), sin(m t)` by repeated
/// complex multiplication (error growing like `m` ulp, the conditioning of `cos(m t)` for an
/// angle known to an ulp). No allocation, no scratch.
///
/// # Errors
/// Nothing is written to `out` on error. [`Error::LmaxTooLarge`] for `lmax > LMAX_LIMIT`;
/// [`Error::BufferTooSmall`] when `input` or `out` is shorter than `(lmax+1)^2`;
/// [`Error::NonFinite`] for a NaN or infinite `angle` or entry of `input[..(lmax+1)^2]`;
/// [`Error::Domain`] for `|angle| > 2^20 pi/2` (about `1.6e6`; reduce it modulo `2 pi`
/// first), which keeps the angle's reduction short and its stack small;
/// [`Error::Overflow`] when `sqrt(2) max |input|` exceeds half the largest finite value
/// (beyond which `cos(m t) a - sin(m t) b` may not fit).
///
/// [`LMAX_LIMIT`]: crate::LMAX_LIMIT
///
/// ```
/// // Band 1 is (y, z, x): a quarter turn about z sends x to y.
/// let a = [0.0f64, 0.0, 0.0, 1.0];
/// let mut b = [0.0; 4];
/// spharm::rotate::about_z(1, core::f64::consts::FRAC_PI_2, &a, &mut b).unwrap();
/// assert!((b[1] - 1.0).abs() < 1e-15 && b[3].abs() < 1e-15);
/// ```
pub fn about_z<T: Real>(lmax: usize, angle: T, input: &[T], out: &mut [T]) -> Result<(), Error> {
    let (input, out) = in_out(lmax, input, out)?;
    let (s, c) = crate::trig::sincos_checked(angle)?;
    z_in_range(input)?;
    out.copy_from_slice(input);
    z_rotate(lmax, [c, s], out);
    Ok(())
}

/// [`about_z`] in place: rotates `coeffs[..(lmax+1)^2]` about +z by `angle`. Each pair
/// `(a_{l,m}, a_{l,-m})` is turned from its own two values, so the result is [`about_z`]'s
/// bit for bit, with no copy.
///
/// # Errors
/// As [`about_z`], `coeffs` standing for both buffers; nothing is written on error.
///
/// ```
/// let mut c = [0.0f64, 0.0, 0.0, 1.0];
/// spharm::rotate::about_z_in_place(1, core::f64::consts::FRAC_PI_2, &mut c).unwrap();
/// assert!((c[1] - 1.0).abs() < 1e-15 && c[3].abs() < 1e-15);
/// ```
pub fn about_z_in_place<T: Real>(lmax: usize, angle: T, coeffs: &mut [T]) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    let coeffs = prefix_mut(coeffs, n)?;
    if !coeffs.iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite);
    }
    let (s, c) = crate::trig::sincos_checked(angle)?;
    z_in_range(coeffs)?;
    z_rotate(lmax, [c, s], coeffs);
    Ok(())
}

/// [`Error::Overflow`] unless `max |input| (2 lmax + 1)` is at most half the largest finite
/// value: the bound under which [`by_matrix`] keeps every output and partial sum in range
/// (band norms are preserved, a band's norm is at most `sqrt(2l+1) max |input|`, and no
/// partial sum exceeds `sqrt(2l+1)` times the band norm).
#[doc(hidden)]
pub fn in_range<T: Real>(lmax: usize, input: &[T]) -> Result<(), Error> {
    if crate::range::fits::<T>(crate::range::max_abs(input) * (2 * lmax + 1) as f64) {
        Ok(())
    } else {
        Err(Error::Overflow)
    }
}

/// [`Error::Overflow`] unless `sqrt(2) max |input|` is at most half the largest finite
/// value: [`about_z`]'s outputs `c u - s v`, `s u + c v` are then in range.
#[doc(hidden)]
pub fn z_in_range<T: Real>(input: &[T]) -> Result<(), Error> {
    if crate::range::fits::<T>(crate::range::max_abs(input) * core::f64::consts::SQRT_2) {
        Ok(())
    } else {
        Err(Error::Overflow)
    }
}

/// [`by_matrix`] for `N = (LMAX+1)^2` coefficients, returned by value.
///
/// `LMAX` is derived from `N` at compile time ([`Order`]); an `N` that is not a square fails
/// the build. Cost and accuracy as [`by_matrix`]; the result lives on the caller's stack.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite entry of `rot` or `input`,
/// [`Error::NotRotation`] and [`Error::Overflow`] as for [`by_matrix`].
///
/// ```
/// let half_turn_z = [-1.0f32, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0];
/// let a = [1.0f32, 2.0, 3.0, 4.0];
/// let b = spharm::rotate::by_matrix_const(&half_turn_z, &a).unwrap();
/// assert_eq!(b, [1.0, -2.0, 3.0, -4.0]); // x, y flip; z stays
/// ```
///
/// ```compile_fail
/// let a = [0.0f64; 10]; // 10 is not a square
/// let _ = spharm::rotate::by_matrix_const(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], &a);
/// ```
pub fn by_matrix_const<T: Real, const N: usize>(
    rot: &[T; 9],
    input: &[T; N],
) -> Result<[T; N], Error> {
    let lmax = Order::<N>::LMAX;
    let mut out = [T::ZERO; N];
    by_matrix(lmax, rot, input, &mut out)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotation about a unit axis by an angle, row-major.
    fn axis_angle(axis: [f64; 3], t: f64) -> [f64; 9] {
        let [x, y, z] = axis;
        let (s, c) = libm::sincos(t);
        let k = 1.0 - c;
        [
            c + x * x * k,
            x * y * k - z * s,
            x * z * k + y * s,
            y * x * k + z * s,
            c + y * y * k,
            y * z * k - x * s,
            z * x * k - y * s,
            z * y * k + x * s,
            c + z * z * k,
        ]
    }

    #[test]
    fn quaternion_round_trips() {
        let axes = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.48, -0.6, 0.64],
        ];
        for axis in axes {
            for t in [
                0.0,
                1e-9,
                0.3,
                1.5,
                3.0,
                core::f64::consts::PI - 1e-9,
                core::f64::consts::PI,
            ] {
                let r = axis_angle(axis, t);
                let back = matrix(quaternion(&r));
                for (a, b) in r.iter().zip(&back) {
                    assert!((a - b).abs() < 4.0 * f64::EPSILON, "{axis:?} {t}");
                }
            }
        }
    }

    // The general path against the closed forms for bands 0..=2, on the same quaternion.
    #[test]
    fn general_path_matches_closed_forms_at_low_bands() {
        let input = [0.3, -1.2, 0.7, 2.0, 0.1, -0.4, 1.1, 0.9, -0.8];
        for (axis, t) in [
            ([0.48, -0.6, 0.64], 2.1),
            ([0.0, 1.0, 0.0], 0.4),
            ([1.0, 0.0, 0.0], 3.0),
        ] {
            let q = quaternion(&axis_angle(axis, t));
            for lmax in 0..=2 {
                let n = (lmax + 1) * (lmax + 1);
                let (mut a, mut b) = ([0.0f64; 9], [0.0f64; 9]);
                closed::rotate_l2(lmax, &matrix(q), &input[..n], &mut a[..n]);
                wigner::rotate_any(lmax, q, &input[..n], &mut b[..n]);
                for k in 0..n {
                    assert!(
                        (a[k] - b[k]).abs() < 1e-14,
                        "lmax {lmax} k {k}: {} {}",
                        a[k],
                        b[k]
                    );
                }
            }
        }
    }

    #[test]
    fn tolerance_per_type() {
        assert_eq!(tolerance::<f64>(), 1e-12);
        assert_eq!(tolerance::<f32>(), 1e-5);
    }
}
