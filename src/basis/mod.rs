//! The real spherical-harmonic basis `Y_{l,m}` (MATH.md (6), (25)) at a direction, in ACN
//! order, for bands `0..=lmax`.
//!
//! Conventions: direction `(x, y, z) = (sin t cos p, sin t sin p, cos t)`; the real basis
//! has no Condon-Shortley phase (`Y_{1,-1} = +sqrt(3/(4 pi)) y`); coefficient `k = l^2 + l + m`.
//!
//! Three forms, one kernel:
//! - fixed order, closed form: [`eval_l1`], [`eval_l2`] (unit input, no checks);
//! - const-generic: [`eval_const`] / [`eval_const_unit`] return `[T; N]` with
//!   `N = (LMAX+1)^2` checked at compile time, and the compiler unrolls every loop;
//! - runtime `lmax`: [`eval`], [`eval_unit`], [`eval_batch`] write into a caller's slice.
//!
//! Input rules: functions without `_unit` normalize the direction, so any finite non-zero
//! vector works (components from the smallest subnormal to `f64::MAX`: the norm is taken after
//! an exact power-of-two rescaling, so it never over- or underflows); a zero vector gives
//! [`Error::ZeroVector`], a NaN or infinite component [`Error::NonFinite`]. `_unit`
//! functions trust the caller that `|dir| = 1` (results for other inputs are the
//! polynomials evaluated as given) and are faster by a square root and a division.
//! Angle forms ([`eval_angles`], [`eval_angles_const`]) take `t` in `[0, pi]`.
//!
//! Bands `l <= 2` use the closed forms (`fixed.rs`); higher bands the recurrence of
//! `recurrence.rs`, which is accurate to about `1e-14` of the band norm for l <= 64 and
//! `1e-12` for l <= 2048 in f64 (`tests/reference.rs` against mpmath), without NaN or
//! infinity for any band limit.

mod batch;
mod fixed;
pub(crate) mod gradient;
pub(crate) mod recurrence;

pub use batch::{eval_l2_batch, eval_l2_soa};
pub use fixed::{eval_l1, eval_l2};

pub use gradient::{
    eval_gradient, eval_gradient_const, eval_gradient_const_unit, eval_gradient_unit,
    eval_l2_gradient, solid_gradient, solid_gradient_const, solid_l2_gradient,
};

use crate::error::{Error, prefix_mut};
use crate::index::Order;
use crate::index::checked_count;
use crate::kernels::l2::{self, Slot};
use crate::kernels::lane::Simd;
use crate::kernels::tile::{self, Fallback, Form, TILE_LMAX, TILED, Tile};
use crate::real::Real;

/// `dir * 2^-e` with `2^e <= big < 2^(e+1)`: exact; out of line, as only extreme
/// magnitudes need it.
#[cold]
#[inline(never)]
fn rescale<T: Real>(dir: [T; 3], big: T) -> [T; 3] {
    let e = big.ilogb();
    dir.map(|c| c.scalbn(-e))
}

/// `dir / |dir|`, for any finite non-zero `dir`.
///
/// Components are first rescaled by a power of two (exact) when the largest is outside
/// `[2^-STEP, 2^STEP]`, so the squared norm neither overflows nor underflows; then one
/// square root, one division and three multiplications (each component within 1.5 ulp).
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite component, [`Error::ZeroVector`] for zero.
#[inline]
pub fn normalize<T: Real>(dir: [T; 3]) -> Result<[T; 3], Error> {
    // Fast path: an ordinary squared norm (the same test as the l <= 2 closed form's) is
    // finite, non-zero and lost nothing to over- or underflow, so the checks and the
    // rescaling in `normalize_checked` could not change the result.
    if let Some(r2) = l2::safe_norm2(dir) {
        let inv = T::ONE / r2.sqrt();
        return Ok(dir.map(|c| c * inv));
    }
    normalize_checked(dir)
}

/// [`normalize`] with every check: invalid input, and extreme magnitudes (rescaled first).
#[cold]
#[inline(never)]
fn normalize_checked<T: Real>(dir: [T; 3]) -> Result<[T; 3], Error> {
    let [x, y, z] = dir;
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return Err(Error::NonFinite);
    }
    let big = x.abs().max(y.abs()).max(z.abs());
    if big == T::ZERO {
        return Err(Error::ZeroVector);
    }
    let [x, y, z] = if big < T::SCALE_DOWN || big > T::SCALE_UP {
        rescale(dir, big)
    } else {
        dir
    };
    let inv = T::ONE / (x * x + y * y + z * z).sqrt();
    Ok([x * inv, y * inv, z * inv])
}

/// Writes the basis at a unit direction into `out` (exactly `count(lmax)` long; the C ABI
/// passes uninitialized slots), choosing
/// the route once, by `lmax`: the closed forms for `lmax <= 2`; on [`TILED`] targets the
/// lane kernel of `kernels::tile` with one lane (band by band, so that its values do not
/// wait on each other), which computes `real_basis_with`'s values bit for bit, for
/// `3 <= lmax <= 10` (unrolled per band limit) and in f32 up to `lmax` 64; otherwise, and
/// near the poles where that needs extended range, `real_basis_with` itself. (In f64 the column recurrence is the faster one
/// above the unrolled band limits: 1.3 against 1.6 us at `lmax` 32 on x86-64; in f32 the
/// tile is, 1.3 against 1.7 us, as its extended range renormalizes more often.)
#[doc(hidden)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn unit_into<T: Real, S: Slot<T>>(lmax: usize, dir: [T; 3], out: &mut [S]) {
    match lmax {
        0 => put(out, [T::Y00]),
        1 => put(out, fixed::eval_l1(dir)),
        2 => put(out, fixed::eval_l2(dir)),
        3..=tile::SMALL_LMAX if TILED => one_lane(lmax, dir, out),
        3..=TILE_LMAX if TILED && core::mem::size_of::<T>() == 4 => one_lane(lmax, dir, out),
        _ => recurrence_into(lmax, dir, out),
    }
}

/// `v` into the first `N` slots of `out` as one array store (nothing if `out` is shorter).
#[cfg_attr(not(debug_assertions), inline(always))]
fn put<T: Real, S: Slot<T>, const N: usize>(out: &mut [S], v: [T; N]) {
    if let Some(row) = out.first_chunk_mut::<N>() {
        S::set_row(row, v);
    }
}

/// `real_basis_with` into slots, out of line (the one-direction path of every route that
/// is not a kernel).
#[inline(never)]
fn recurrence_into<T: Real, S: Slot<T>>(lmax: usize, dir: [T; 3], out: &mut [S]) {
    recurrence::real_basis_with(lmax, dir, |_, k, v| {
        if let Some(s) = out.get_mut(k) {
            s.set(v);
        }
    });
}

/// [`unit_into`] for `3 <= lmax <= TILE_LMAX` through a one-lane tile: one tile size and
/// one unrolled kernel per band limit up to `SMALL_LMAX`, the full tile above.
#[cfg_attr(not(debug_assertions), inline(always))]
fn one_lane<T: Real, S: Slot<T>>(lmax: usize, dir: [T; 3], out: &mut [S]) {
    macro_rules! exact {
        ($($l:literal)*) => {
            match lmax {
                $($l => one_lane_in::<T, S, { ($l + 1) * ($l + 1) }, { 2 * ($l + 1) }>(
                    $l, dir, out,
                ),)*
                _ => one_lane_in::<T, S, { tile::TILE_CAP }, { tile::TILE_COLS }>(lmax, dir, out),
            }
        };
    }
    exact!(3 4 5 6 7 8 9 10);
}

/// [`one_lane`] in a tile of `CAP` values and `COLS` polar states. Called with a constant
/// `lmax`, the pole threshold is a constant and each form has its own straight-line code.
#[cfg_attr(not(debug_assertions), inline(always))]
fn one_lane_in<T: Real, S: Slot<T>, const CAP: usize, const COLS: usize>(
    lmax: usize,
    dir: [T; 3],
    out: &mut [S],
) {
    let [x, y, z] = dir;
    // The tiles' plain range is exact for unit directions away from the poles.
    let rho2 = x * x + y * y;
    let r2 = rho2 + z * z;
    if !(rho2 >= tile::pole_threshold::<T>(lmax) && r2 >= T::HALF && r2 <= T::ONE + T::ONE) {
        recurrence_into(lmax, dir, out);
        return;
    }
    let polar = z.abs() > T::POLE_X;
    let form = if polar { Form::Polar } else { Form::Standard };
    if !Tile::<Simd<T, 1>, CAP, COLS>::serves_form(lmax, form) {
        // Polar directions above the polar tiles' band limit.
        recurrence_into(lmax, dir, out);
        return;
    }
    let lanes = [Simd([x]), Simd([y]), Simd([z])];
    let mut rows: [&mut [S]; 1] = [out];
    let mut t = Tile::<Simd<T, 1>, CAP, COLS>::new(Simd([T::ZERO]));
    let n = (lmax + 1) * (lmax + 1);
    let mut sink = tile::Rows {
        rows: &mut rows,
        n,
        count: 1,
    };
    if polar {
        tile::tile_rows(lmax, Form::Polar, &lanes, &mut t, &mut sink);
    } else {
        tile::tile_rows(lmax, Form::Standard, &lanes, &mut t, &mut sink);
    }
}

/// The one-direction fallback of the batch kernels: [`normalize`] (if asked) and the
/// one-direction path of [`eval_unit`]. For the C ABI crate; not a stable API.
#[doc(hidden)]
pub struct OneDirection;

impl<T: Real, S: Slot<T>> Fallback<T, S> for OneDirection {
    #[inline(never)]
    fn row(&mut self, lmax: usize, dir: [T; 3], unit: bool, row: &mut [S]) {
        let dir = if unit {
            dir
        } else {
            match normalize(dir) {
                Ok(d) => d,
                Err(_) => return,
            }
        };
        unit_into(lmax, dir, row);
    }
}

/// The real basis `Y_{l,m}(dir / |dir|)` for `l = 0..=lmax`, written to `out[..(lmax+1)^2]`
/// in ACN order; the rest of `out` is untouched.
///
/// `dir` need not be unit: it is normalized (see the module docs for the input rules).
/// Cost: `(lmax+1)^2` multiply-adds plus two square roots and a division per coefficient
/// above band 64 (on x86-64 and aarch64; above band 32 elsewhere, where the coefficient
/// table is kept small); for `lmax <= 2`, the closed forms. There, on targets whose square
/// root is software rather than one instruction (without SSE2 or AArch64 NEON: Cortex-M,
/// RISC-V), `1/|dir|` is a reciprocal square root refined by Newton steps (within 2 ulp, a
/// few multiplications instead of libm's `sqrt` and a division), as in [`eval_batch`], whose
/// rows it then equals bit for bit.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] for `lmax > LMAX_LIMIT`,
/// [`Error::BufferTooSmall`] when `out.len() < (lmax+1)^2`, [`Error::NonFinite`] or
/// [`Error::ZeroVector`] for an invalid direction.
///
/// Accuracy (f64, `tests/reference.rs` against mpmath): within `1e-13 sqrt((2l+1)/(4 pi))`
/// for l <= 64 and `1e-11` times the same for l <= 2048; f32 within `2e-6` of the band norm
/// for l <= 8 and `1e-5` for l <= 64.
///
/// ```
/// let mut y = [0.0f64; 16];
/// spharm::eval(3, [0.0, 0.0, 2.0], &mut y).unwrap(); // +z, not unit
/// assert!((y[2] - 0.488_602_511_902_919_9).abs() < 1e-15); // Y_{1,0}(+z)
/// assert_eq!(y[1], 0.0); // Y_{1,-1}(+z)
/// ```
pub fn eval<T: Real>(lmax: usize, dir: [T; 3], out: &mut [T]) -> Result<(), Error> {
    let out = prefix_mut(out, checked_count(lmax)?)?;
    eval_normalizing(lmax, dir, out)
}

/// The basis at `dir / |dir|` into `out` (exactly `count(lmax)` long). Bands `<= 2` of an
/// ordinary direction take the closed form with the normalization folded in; everything
/// else goes through [`normalize`].
#[inline(always)]
pub(crate) fn eval_normalizing<T: Real, S: Slot<T>>(
    lmax: usize,
    dir: [T; 3],
    out: &mut [S],
) -> Result<(), Error> {
    if lmax <= 2 {
        if let Some(r2) = l2::safe_norm2(dir) {
            let y = l2::l2_normalized_r2(dir, r2);
            match lmax {
                0 => put(out, [y[0]]),
                1 => put(out, [y[0], y[1], y[2], y[3]]),
                _ => put(out, y),
            }
            return Ok(());
        }
    }
    let dir = normalize(dir)?;
    unit_into(lmax, dir, out);
    Ok(())
}

/// As [`eval`] at a unit `dir`, not normalized but checked finite (a `_unit` form).
///
/// # Errors
/// As [`eval`], except that a zero vector is not detected (its values are those of the
/// polynomials at zero). A NaN or infinite component is still an error.
///
/// ```
/// let mut y = [0.0f32; 9];
/// spharm::eval_unit(2, [1.0, 0.0, 0.0], &mut y).unwrap();
/// assert!((y[3] - 0.488_602_5).abs() < 1e-7); // Y_{1,1}(+x)
/// ```
pub fn eval_unit<T: Real>(lmax: usize, dir: [T; 3], out: &mut [T]) -> Result<(), Error> {
    let out = prefix_mut(out, checked_count(lmax)?)?;
    if !dir.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite);
    }
    unit_into(lmax, dir, out);
    Ok(())
}

/// [`eval`] for many directions: row `i` of `out` (`(lmax+1)^2` values, ACN order) holds the
/// basis at `dirs[i] / |dirs[i]|`.
///
/// Vectorized across directions (chunks of 8 in SIMD lanes) for `lmax <= 2` and
/// `3 <= lmax <= 64` (on x86-64 and aarch64) when every direction has an ordinary length
/// (squared norm within `2^+-32` in f32, `2^+-256` in f64); otherwise, and for the other
/// band limits, and for the directions closest to the poles, one direction at a time. At
/// `lmax <= 2` the square root is a vectorizable reciprocal square root (within 2 ulp), so rows differ from [`eval`] by at most 4 ulp of the band norm
/// (and the rows of `lmax = 1` are those of `lmax = 2` cut short, bit for bit);
/// for `3 <= lmax <= 64` they equal [`eval`]'s bit for bit (`tests/kernels.rs`).
///
/// # Errors
/// All directions are checked before anything is written: on any error `out` is untouched.
/// [`Error::BufferTooSmall`] when `out.len() < dirs.len() (lmax+1)^2` (or that product
/// overflows), otherwise as [`eval`] for the first invalid direction.
///
/// ```
/// let mut y = [0.0f64; 2 * 4];
/// spharm::basis::eval_batch(1, &[[1.0, 0.0, 0.0], [0.0, 3.0, 0.0]], &mut y).unwrap();
/// assert!(y[3] > 0.48 && y[4 + 1] > 0.48); // Y_{1,1}(+x), Y_{1,-1}(+y)
/// ```
pub fn eval_batch<T: Real>(lmax: usize, dirs: &[[T; 3]], out: &mut [T]) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    let needed = n.checked_mul(dirs.len()).ok_or(Error::LmaxTooLarge)?;
    let out = prefix_mut(out, needed)?;
    if lmax <= 2 && l2::all_ordinary(dirs) {
        // The common case: one branch-free validation pass, then the kernel vectorized
        // across directions.
        match lmax {
            0 => l2::l2_rows_normalized::<T, T, 1>(dirs, out),
            1 => l2::l2_rows_normalized::<T, T, 4>(dirs, out),
            _ => l2::l2_rows_normalized::<T, T, 9>(dirs, out),
        }
        return Ok(());
    }
    // Check every direction before writing: ordinary ones by their squared norm alone.
    for &d in dirs {
        if l2::safe_norm2(d).is_none() {
            normalize(d)?;
        }
    }
    if TILED && (3..=TILE_LMAX).contains(&lmax) {
        // Directions in lanes (eight f32 or four f64 per chunk), `eval`'s bits.
        if core::mem::size_of::<T>() == 4 {
            tile::eval_batch_rows::<T, Simd<T, 8>, T>(lmax, dirs, out, &mut OneDirection);
        } else {
            tile::eval_batch_rows::<T, Simd<T, 4>, T>(lmax, dirs, out, &mut OneDirection);
        }
        return Ok(());
    }
    for (&d, row) in dirs.iter().zip(out.chunks_exact_mut(n)) {
        // Cannot fail: every direction was checked above.
        let _ = eval_normalizing(lmax, d, row);
    }
    Ok(())
}

/// The real basis for `N = (LMAX+1)^2` coefficients at `dir / |dir|`, returned by value.
///
/// `LMAX` is derived from `N` at compile time ([`Order`]); an `N` that is not a square fails
/// the build. Every loop has a constant trip count, so the compiler unrolls them and the
/// recurrence coefficients become immediates.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::ZeroVector`] for an invalid direction.
///
/// ```
/// let y: [f32; 16] = spharm::eval_const([0.0, 0.0, -5.0]).unwrap(); // LMAX = 3
/// assert!((y[2] + 0.488_602_5).abs() < 1e-6); // Y_{1,0}(-z)
/// ```
///
/// ```compile_fail
/// let y: [f32; 10] = spharm::eval_const([0.0, 0.0, 1.0]).unwrap(); // 10 is not a square
/// ```
pub fn eval_const<T: Real, const N: usize>(dir: [T; 3]) -> Result<[T; N], Error> {
    // The same normalization as `eval`, so the two forms agree bit for bit.
    let mut out = [T::ZERO; N];
    eval_normalizing(Order::<N>::LMAX, dir, &mut out)?;
    Ok(out)
}

/// As [`eval_const`] at a unit `dir`, not normalized and not checked (a by-value
/// `_const_unit` form: no error; NaN in gives NaN out).
///
/// ```
/// let y: [f64; 9] = spharm::basis::eval_const_unit([0.0, 1.0, 0.0]);
/// assert_eq!(y, spharm::eval_l2([0.0, 1.0, 0.0]));
/// ```
#[must_use]
#[inline]
pub fn eval_const_unit<T: Real, const N: usize>(dir: [T; 3]) -> [T; N] {
    let mut out = [T::ZERO; N];
    unit_into(Order::<N>::LMAX, dir, &mut out);
    out
}

/// The unit direction `(sin t cos p, sin t sin p, cos t)` of polar angle `t` and azimuth `p`.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite angle, [`Error::Domain`] for `t` outside
/// `[0, pi]`.
///
/// ```
/// let d = spharm::basis::direction(0.0f64, 1.0).unwrap();
/// assert_eq!(d, [0.0, 0.0, 1.0]);
/// ```
pub fn direction<T: Real>(theta: T, phi: T) -> Result<[T; 3], Error> {
    if !theta.is_finite() || !phi.is_finite() {
        return Err(Error::NonFinite);
    }
    if !(theta >= T::ZERO && theta <= T::PI) {
        return Err(Error::Domain);
    }
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    Ok([st * cp, st * sp, ct])
}

/// The real basis at polar angle `theta` (from +z, in `[0, pi]`) and azimuth `phi`, bands
/// `0..=lmax`, into `out` (ACN order).
///
/// Cost: two `sincos` (libm) plus [`eval_unit`]. The direction is formed with `sin theta`
/// from `theta` itself, so it is accurate at the poles.
///
/// # Errors
/// As [`eval_unit`] and [`direction`]; nothing is written on error.
///
/// ```
/// let mut y = [0.0f64; 4];
/// spharm::basis::eval_angles(1, core::f64::consts::FRAC_PI_2, 0.0, &mut y).unwrap(); // +x
/// assert!((y[3] - 0.488_602_511_902_919_9).abs() < 1e-15);
/// ```
pub fn eval_angles<T: Real>(lmax: usize, theta: T, phi: T, out: &mut [T]) -> Result<(), Error> {
    prefix_mut(out, checked_count(lmax)?)?;
    eval_unit(lmax, direction(theta, phi)?, out)
}

/// [`eval_const_unit`] at polar angle `theta` in `[0, pi]` and azimuth `phi`.
///
/// # Errors
/// As [`direction`].
///
/// ```
/// let y: [f64; 4] = spharm::basis::eval_angles_const(0.0, 0.0).unwrap(); // +z
/// assert!((y[2] - 0.488_602_511_902_919_9).abs() < 1e-15);
/// ```
pub fn eval_angles_const<T: Real, const N: usize>(theta: T, phi: T) -> Result<[T; N], Error> {
    Ok(eval_const_unit(direction(theta, phi)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_handles_extreme_magnitudes() {
        let cases: [[f64; 3]; 5] = [
            [3e-300, -4e-300, 12e-300],
            [3e300, -4e300, 12e300],
            [f64::MAX, f64::MAX, f64::MAX],
            [5e-324, 0.0, 0.0],
            [3.0, -4.0, 12.0],
        ];
        for d in cases {
            let u = normalize(d).unwrap();
            let n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
            assert!((n2 - 1.0).abs() < 4.0 * f64::EPSILON, "{d:?} -> {u:?}");
        }
        let u = normalize([3e-30f32, -4e-30, 12e-30]).unwrap();
        assert!((u[2] - 12.0 / 13.0).abs() < 2e-7);
    }

    #[test]
    fn invalid_directions_are_errors_and_write_nothing() {
        let mut out = [7.0f64; 16];
        assert_eq!(eval(3, [0.0, 0.0, 0.0], &mut out), Err(Error::ZeroVector));
        assert_eq!(
            eval(3, [f64::NAN, 0.0, 1.0], &mut out),
            Err(Error::NonFinite)
        );
        assert_eq!(
            eval(3, [f64::INFINITY, 0.0, 1.0], &mut out),
            Err(Error::NonFinite)
        );
        assert_eq!(
            eval(3, [0.0, 0.0, 1.0], &mut out[..15]),
            Err(Error::BufferTooSmall {
                needed: 16,
                got: 15
            })
        );
        assert_eq!(
            eval_unit(2, [f64::NAN, 0.0, 1.0], &mut out),
            Err(Error::NonFinite)
        );
        assert_eq!(eval_angles(2, -0.5, 0.0, &mut out), Err(Error::Domain));
        assert_eq!(
            eval(crate::LMAX_LIMIT + 1, [0.0, 0.0, 1.0], &mut out),
            Err(Error::LmaxTooLarge)
        );
        assert!(out.iter().all(|&v| v == 7.0));
    }

    #[test]
    fn batch_checks_every_direction_first() {
        let mut out = [7.0f32; 3 * 9];
        let dirs = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]];
        assert_eq!(eval_batch(2, &dirs, &mut out), Err(Error::ZeroVector));
        assert!(out.iter().all(|&v| v == 7.0));
    }

    /// The one-lane tiles (`unit_into`'s route for `3 <= lmax <= TILE_LMAX`, taken here at
    /// every band limit in both precisions) against the recurrence
    /// they reproduce, bit for bit: directions in standard and polar form, near the pole
    /// threshold, and at the poles themselves.
    fn one_lane_equals_recurrence<T: Real>() {
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut got = [T::ZERO; (TILE_LMAX + 1) * (TILE_LMAX + 1)];
        let mut want = got;
        for lmax in 3..=TILE_LMAX {
            let n = (lmax + 1) * (lmax + 1);
            let thresh = tile::pole_threshold::<T>(lmax).to_f64();
            for i in 0..24 {
                // z spread over [-1, 1], a third of the directions with |z| > 0.9, and a
                // few with x^2 + y^2 just above and below the pole threshold.
                let z = match i % 3 {
                    0 => 2.0 * uniform() - 1.0,
                    1 => 0.9 + 0.1 * uniform(),
                    _ => -(1.0 - thresh * (0.25 + uniform())).sqrt(),
                };
                let p = core::f64::consts::TAU * uniform();
                let r = (1.0 - z * z).max(0.0).sqrt();
                let dir = [r * libm::cos(p), r * libm::sin(p), z].map(T::from_f64);
                let dir = normalize(dir).unwrap_or([T::ZERO, T::ZERO, T::ONE]);
                one_lane(lmax, dir, &mut got[..n]);
                recurrence_into(lmax, dir, &mut want[..n]);
                for k in 0..n {
                    assert_eq!(
                        got[k].to_f64().to_bits(),
                        want[k].to_f64().to_bits(),
                        "lmax {lmax} dir {:?} k {k}",
                        dir.map(T::to_f64)
                    );
                }
            }
        }
    }

    #[test]
    fn one_lane_tiles_equal_the_recurrence_bit_for_bit() {
        one_lane_equals_recurrence::<f32>();
        one_lane_equals_recurrence::<f64>();
    }

    #[test]
    fn eval_writes_exactly_count_values() {
        let mut out = [7.0f64; 20];
        eval(3, [1.0, 2.0, 3.0], &mut out).unwrap();
        assert!(out[16..].iter().all(|&v| v == 7.0));
        assert!(out[..16].iter().all(|&v| v != 7.0));
    }
}
