//! The range rule every fallible function keeps: finite inputs give finite outputs, or
//! [`Error::Overflow`] with nothing written. Two ways to keep it, cheapest first:
//!
//! - a **bound** on the inputs (in f64, from magnitudes already at hand) that proves no
//!   result and no partial sum can leave the type's range, so the computation writes its
//!   output directly; the basis bound `|Y_{l,m}| <= sqrt((2l+1)/(4 pi))` (from the addition
//!   theorem, MATH.md (8)) makes most of them one multiplication;
//! - a **check** of the computed values (all finite) before they are written, where they
//!   are computed into stack scratch or the output is a scalar.
//!
//! A bound that fails falls back to the check where the function can compute twice, and is
//! otherwise the error.

use crate::error::Error;
use crate::real::Real;

/// `1/(4 pi)`.
const INV_FOUR_PI: f64 = 0.079_577_471_545_947_668;

/// The largest finite `T`, as f64 (exact).
#[inline(always)]
pub(crate) fn max<T: Real>() -> f64 {
    if T::EPSILON.to_f64() == f64::EPSILON {
        f64::MAX
    } else {
        f32::MAX as f64
    }
}

/// Whether values whose magnitudes are at most `bound` (computed in f64) fit `T` with a
/// factor of 2 to spare, which covers the rounding of every sum the bound accounts for.
/// False for an infinite or NaN `bound`.
#[inline(always)]
pub(crate) fn fits<T: Real>(bound: f64) -> bool {
    bound <= 0.5 * max::<T>()
}

/// Whether adding an increment of magnitude at most `bound` to any finite `T` stays finite:
/// `bound` is below a quarter of the spacing of floats at the largest finite value, so even
/// `MAX + bound` rounds back to `MAX`. Lets functions that add into a caller's buffer skip
/// looking at the buffer.
#[inline(always)]
pub(crate) fn absorbed<T: Real>(bound: f64) -> bool {
    bound <= max::<T>() * T::EPSILON.to_f64() * 0.125
}

/// `sqrt((2 lmax + 1)/(4 pi))` (at most a few ulp above): no real basis function of a band
/// `l <= lmax` exceeds it in magnitude anywhere on the sphere (the addition theorem gives
/// `sum_m Y_{l,m}^2 = (2l+1)/(4 pi)`). Read from a table computed at build time up to
/// [`BOUND_TABLE_LMAX`]: on microcontrollers f64 is software, and libm's square root alone
/// costs more than the l <= 2 call it guards.
#[inline]
pub(crate) fn basis_bound(lmax: usize) -> f64 {
    match BASIS_BOUNDS.get(lmax) {
        Some(&b) => b,
        None => libm::sqrt((2.0 * lmax as f64 + 1.0) * INV_FOUR_PI),
    }
}

/// Band limit of the [`basis_bound`] table.
const BOUND_TABLE_LMAX: usize = 64;

/// [`basis_bound`] for `lmax <= BOUND_TABLE_LMAX`.
const BASIS_BOUNDS: [f64; BOUND_TABLE_LMAX + 1] = {
    let mut t = [0.0; BOUND_TABLE_LMAX + 1];
    let mut l = 0;
    while l <= BOUND_TABLE_LMAX {
        t[l] = sqrt_above((2.0 * l as f64 + 1.0) * INV_FOUR_PI);
        l += 1;
    }
    t
};

/// A value at or above `sqrt(v)` and within 8 ulp of it, for `v` in `[2^-4, 2^4]`, at
/// build time: Newton's iteration for the square root from 4 (above the root), which
/// converges from above, then a margin of 4 ulp for its last roundings.
const fn sqrt_above(v: f64) -> f64 {
    let mut x = 4.0;
    let mut i = 0;
    while i < 16 {
        x = 0.5 * (x + v / x);
        i += 1;
    }
    x * (1.0 + 4.0 * f64::EPSILON)
}

/// The largest magnitude in `v`, in f64 (0 for an empty slice; NaN entries are skipped, as
/// `f64::max` skips them): compared in `T` and converted once (f64 is software on
/// microcontrollers).
#[inline]
pub(crate) fn max_abs<T: Real>(v: &[T]) -> f64 {
    v.iter()
        .fold(T::ZERO, |m, &x| if x.abs() > m { x.abs() } else { m })
        .to_f64()
}

/// [`Error::Overflow`] unless every value is finite.
#[inline]
pub(crate) fn check<T: Real>(v: &[T]) -> Result<(), Error> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::Overflow)
    }
}

/// `v` if it is finite or some value of `inputs` is not (a NaN or infinite entry
/// propagates, as through [`add`](crate::coeffs::add)); [`Error::Overflow`] when finite
/// inputs gave a non-finite `v`.
#[inline]
pub(crate) fn finite_from<T: Real>(v: T, inputs: &[&[T]]) -> Result<T, Error> {
    if v.is_finite() || inputs.iter().any(|s| s.iter().any(|x| !x.is_finite())) {
        Ok(v)
    } else {
        Err(Error::Overflow)
    }
}

/// `v` unless it is NaN or infinite, then [`Error::Overflow`].
#[inline]
pub(crate) fn finite<T: Real>(v: T) -> Result<T, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::Overflow)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants() {
        assert_eq!(INV_FOUR_PI, 1.0 / (4.0 * core::f64::consts::PI));
        assert_eq!(max::<f64>(), f64::MAX);
        assert_eq!(max::<f32>(), f32::MAX as f64);
    }

    // MAX + bound rounds back to MAX, for both types and both signs.
    #[test]
    fn absorbed_increments_do_not_overflow() {
        let b64 = f64::MAX * f64::EPSILON * 0.125;
        assert!(absorbed::<f64>(b64) && !absorbed::<f64>(2.0 * b64));
        assert_eq!(f64::MAX + b64 * (1.0 + f64::EPSILON), f64::MAX);
        assert_eq!(-f64::MAX - b64, -f64::MAX);
        let b32 = (f32::MAX as f64 * f32::EPSILON as f64 * 0.125) as f32;
        assert!(absorbed::<f32>(b32 as f64));
        assert_eq!(f32::MAX + b32 * (1.0 + f32::EPSILON), f32::MAX);
        assert_eq!(-f32::MAX - b32, -f32::MAX);
    }

    // The table is an upper bound of the square root within 8 ulp, and the run-time form
    // continues it.
    #[test]
    fn basis_bound_table_is_the_square_root_rounded_up() {
        for l in 0..=BOUND_TABLE_LMAX + 1 {
            let want = libm::sqrt((2.0 * l as f64 + 1.0) * INV_FOUR_PI);
            let got = basis_bound(l);
            assert!(
                got >= want && got <= want * (1.0 + 8.0 * f64::EPSILON),
                "l {l}: {got} {want}"
            );
        }
    }

    #[test]
    fn max_abs_is_the_largest_magnitude() {
        assert_eq!(max_abs::<f32>(&[]), 0.0);
        assert_eq!(max_abs(&[1.5f32, -3.25, 2.0]), 3.25);
        assert_eq!(max_abs(&[-f64::MAX, 1.0]), f64::MAX);
        assert_eq!(max_abs(&[-0.0f64, 5e-324]), 5e-324);
        assert_eq!(max_abs(&[f32::NAN, -2.0, f32::NAN]), 2.0);
        assert_eq!(max_abs(&[1.0, f64::NEG_INFINITY]), f64::INFINITY);
    }

    // The basis bound holds at sample directions, for every band up to 40.
    #[test]
    fn basis_bound_bounds_the_basis() {
        let mut y = [0.0f64; 41 * 41];
        for d in [
            [0.0, 0.0, 1.0],
            [0.6, 0.0, 0.8],
            [0.3, -0.4, 0.866_025_403_784_438_6],
        ] {
            crate::basis::eval(40, d, &mut y).unwrap();
            for l in 0..=40 {
                for v in &y[l * l..(l + 1) * (l + 1)] {
                    assert!(v.abs() <= basis_bound(l) * (1.0 + 1e-14), "l {l}: {v}");
                }
            }
        }
    }
}
