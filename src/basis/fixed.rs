//! The real basis for l <= 1 and l <= 2 as the closed-form polynomials of MATH.md (26),
//! in ACN order, for a unit direction `(x, y, z)`:
//!
//! ```text
//! Y_{0,0}  = 1/2 sqrt(1/pi)
//! Y_{1,-1} = 1/2 sqrt(3/pi) y      Y_{1,0} = 1/2 sqrt(3/pi) z      Y_{1,1} = 1/2 sqrt(3/pi) x
//! Y_{2,-2} = 1/2 sqrt(15/pi) xy    Y_{2,-1} = 1/2 sqrt(15/pi) yz   Y_{2,0} = 1/4 sqrt(5/pi) (3z^2 - 1)
//! Y_{2,1}  = 1/2 sqrt(15/pi) xz    Y_{2,2}  = 1/4 sqrt(15/pi) (x^2 - y^2)
//! ```
//!
//! All signs are positive (no Condon-Shortley phase in the real basis). No normalization,
//! no checks, no branches: these are the building blocks of the fast paths, and
//! `tests/fast_path.rs` holds them equal to the general recurrence.

use crate::kernels::l2;
use crate::real::Real;

/// The real basis for bands 0 and 1 at a unit `dir`, not normalized and not checked (an
/// `l1` fast path): `[Y_{0,0}, Y_{1,-1}, Y_{1,0}, Y_{1,1}]`.
///
/// Assumes `|dir| = 1` and does not check: for other inputs the result is the table's
/// polynomials at `dir` as given (band 1 scales with `|dir|`), and NaN in gives NaN out.
/// Cost: 3 multiplications.
///
/// ```
/// let y = spharm::basis::eval_l1([0.0f32, 0.0, 1.0]);
/// assert!((y[2] - 0.488_602_5).abs() < 1e-7); // Y_{1,0} at +z
/// ```
#[must_use]
#[inline(always)]
pub fn eval_l1<T: Real>(dir: [T; 3]) -> [T; 4] {
    l2::l1(dir)
}

/// The real basis for bands 0..=2 at a unit `dir`, not normalized and not checked (an `l2`
/// fast path), ACN order:
/// `[Y_{0,0}, Y_{1,-1}, Y_{1,0}, Y_{1,1}, Y_{2,-2}, Y_{2,-1}, Y_{2,0}, Y_{2,1}, Y_{2,2}]`.
///
/// Assumes `|dir| = 1` and does not check: for other inputs the result is the table's
/// polynomials at `dir` as given (not the basis at `dir/|dir|`), and NaN in gives NaN out.
/// Components beyond about 1e154 (f64) or 1e19 (f32) overflow the quadratic terms to
/// infinity, and `x^2 - y^2` to NaN when both do. Use [`eval`](crate::eval) or
/// [`eval_const`](crate::eval_const) to normalize.
/// Cost: about 15 multiplications and additions, no division, no square root.
///
/// Accuracy: a few ulp of each value (it is the closed form); equal to the general
/// recurrence within 4 ulp of the band norm (`tests/fast_path.rs`).
///
/// ```
/// let y = spharm::eval_l2([1.0f64, 0.0, 0.0]);
/// assert!((y[8] - 0.546_274_215_296_039_6).abs() < 1e-15); // Y_{2,2} at +x
/// ```
#[must_use]
#[inline(always)]
pub fn eval_l2<T: Real>(dir: [T; 3]) -> [T; 9] {
    l2::l2(dir)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernels::l2::{C00, C1, C2, C20, C22};

    // Each constant against its closed form.
    #[test]
    fn constants_match_closed_forms() {
        let pi = core::f64::consts::PI;
        let cases = [
            (C00, 0.5 * libm::sqrt(1.0 / pi)),
            (C1, 0.5 * libm::sqrt(3.0 / pi)),
            (C2, 0.5 * libm::sqrt(15.0 / pi)),
            (C20, 0.25 * libm::sqrt(5.0 / pi)),
            (C22, 0.25 * libm::sqrt(15.0 / pi)),
        ];
        for (got, want) in cases {
            assert!((got - want).abs() <= f64::EPSILON * want, "{got} vs {want}");
        }
    }

    // MATH.md (26) at a generic unit point, entry by entry.
    #[test]
    fn seed_real_table() {
        let (x, y, z) = (0.48f64, -0.6, 0.64);
        let pi = core::f64::consts::PI;
        let want = [
            0.5 * libm::sqrt(1.0 / pi),
            0.5 * libm::sqrt(3.0 / pi) * y,
            0.5 * libm::sqrt(3.0 / pi) * z,
            0.5 * libm::sqrt(3.0 / pi) * x,
            0.5 * libm::sqrt(15.0 / pi) * x * y,
            0.5 * libm::sqrt(15.0 / pi) * y * z,
            0.25 * libm::sqrt(5.0 / pi) * (3.0 * z * z - 1.0),
            0.5 * libm::sqrt(15.0 / pi) * x * z,
            0.25 * libm::sqrt(15.0 / pi) * (x * x - y * y),
        ];
        let got = eval_l2([x, y, z]);
        for k in 0..9 {
            assert!((got[k] - want[k]).abs() < 1e-15, "k = {k}");
        }
        assert_eq!(&got[..4], &eval_l1([x, y, z])[..]);
    }
}
