//! Associated Legendre functions `P_l^m(x)` (MATH.md (1), (2)) and the fully normalized
//! `N_l^m(x)` (MATH.md (3)).
//!
//! Conventions (MATH.md §2): `P_l^m` carries the Condon-Shortley phase, so `P_1^1(x) =
//! -sqrt(1 - x^2)`; negative orders follow MATH.md (2), `P_l^-m = (-1)^m (l-m)!/(l+m)! P_l^m`;
//! `N_l^m = (-1)^m sqrt((l + 1/2) (l-m)!/(l+m)!) P_l^m` (Matlab's `'norm'`), applied as
//! written for negative `m` too, which gives `N_l^-m = (-1)^m N_l^m`.
//!
//! Both are computed from the normalized recurrence of `recurrence.rs` (no factorials, no
//! overflow); `P_l^m` then multiplies by `sqrt((l+m)!/(l-m)!)` in extended range and reports
//! [`Error::Overflow`] when the result does not fit the type (f64 near l = 150 for m ~ l).

mod complex;
pub(crate) mod polar;
pub(crate) mod recurrence;

pub use complex::{Complex, ylm};

use crate::error::Error;
use crate::real::Real;
use recurrence::{Ext, qn};

/// Checks `(l, m, x)` for the Legendre functions: `|m| <= l <= LMAX_LIMIT`, `x` finite and
/// in `[-1, 1]`. Returns `|m|` and `s = sqrt(1 - x^2)`, formed as `sqrt((1-x)(1+x))` so that
/// it keeps full relative accuracy near `|x| = 1`.
fn check<T: Real>(l: usize, m: isize, x: T) -> Result<(usize, T), Error> {
    if l > crate::LMAX_LIMIT {
        return Err(Error::LmaxTooLarge);
    }
    let mu = m.unsigned_abs();
    if mu > l {
        return Err(Error::BadOrder);
    }
    if !x.is_finite() {
        return Err(Error::NonFinite);
    }
    if x.abs() > T::ONE {
        return Err(Error::Domain);
    }
    Ok((mu, ((T::ONE - x) * (T::ONE + x)).sqrt()))
}

/// The fully normalized associated Legendre function `N_l^m(x)` (Matlab `legendre(l, x,
/// 'norm')`, MATH.md (3)), for `-l <= m <= l` and `-1 <= x <= 1`.
///
/// `N_l^m = (-1)^m sqrt((l + 1/2) (l-m)!/(l+m)!) P_l^m(x)`; for negative `m`,
/// `N_l^-m = (-1)^m N_l^m`. The values are bounded by about `sqrt(l + 1/2)`, never overflow,
/// and are computed without forming `P_l^m`. Cost: `O(l)` operations.
///
/// # Errors
/// [`Error::BadOrder`] for `|m| > l`, [`Error::NonFinite`] for a NaN or infinite `x`,
/// [`Error::Domain`] for `|x| > 1`, [`Error::LmaxTooLarge`] for `l > LMAX_LIMIT`.
///
/// Accuracy: within `1e-13 * sqrt(l + 1/2)` of mpmath for l <= 100 in f64
/// (`tests/reference.rs`).
///
/// ```
/// // N_1^0(x) = sqrt(3/2) x
/// let n = spharm::legendre::nlm(1, 0, 0.5f64).unwrap();
/// assert!((n - 1.5f64.sqrt() * 0.5).abs() < 1e-15);
/// ```
pub fn nlm<T: Real>(l: usize, m: isize, x: T) -> Result<T, Error> {
    let (mu, s) = check(l, m, x)?;
    // N_l^mu = sqrt(2 pi) Qn_l^mu for mu >= 0 (MATH.md (22)).
    let v = T::from_f64(SQRT_2PI) * qn(l, mu, x, s).plain()[0];
    Ok(if m < 0 && mu % 2 == 1 { -v } else { v })
}

/// The associated Legendre function `P_l^m(x)` with the Condon-Shortley phase (MATH.md (1)),
/// negative `m` by MATH.md (2), for `-l <= m <= l` and `-1 <= x <= 1`.
///
/// `P_l^m` grows like `(2l-1)!!` and is computed as `sqrt(4 pi/(2l+1))` times the
/// normalized `Qn_l^|m|` times `sqrt((l+|m|)!/(l-|m|)!)` (or its inverse for `m < 0`), in
/// extended range, so the only failure is a result that the type cannot hold.
/// Cost: `O(l)` operations.
///
/// # Errors
/// As [`nlm`], plus [`Error::Overflow`] when `|P_l^m(x)|` exceeds the largest
/// finite value of `T` (f64: e.g. `l = 200, m = 150`).
///
/// Accuracy: relative error about `(l + |m|)` ulp in f64, checked against mpmath for l <= 100
/// (`tests/reference.rs`).
///
/// ```
/// // P_1^1(x) = -sqrt(1 - x^2): the Condon-Shortley phase
/// let p = spharm::legendre::plm(1, 1, 0.6f64).unwrap();
/// assert!((p + 0.8).abs() < 1e-15);
/// ```
pub fn plm<T: Real>(l: usize, m: isize, x: T) -> Result<T, Error> {
    let (mu, s) = check(l, m, x)?;
    let q = qn(l, mu, x, s);
    // F = sqrt((l+mu)!/(l-mu)!) = sqrt(prod_{j = l-mu+1}^{l+mu} j), accumulated in
    // extended range (the product overflows long before its square root does).
    let mut prod = Ext::<T, 1> {
        mant: [T::ONE],
        exp: 0,
    };
    for j in (l - mu + 1)..=(l + mu) {
        prod.mant[0] *= T::from_u64(j as u64);
        let e = prod.mant[0].ilogb();
        prod.mant[0] = prod.mant[0].scalbn(-e);
        prod.exp += e;
    }
    // sqrt(mant 2^exp) = sqrt(mant 2^(exp mod 2)) 2^(exp div 2)
    let odd = prod.exp.rem_euclid(2);
    let half = prod.exp.div_euclid(2);
    let root = (prod.mant[0].scalbn(odd)).sqrt();
    let scale = (T::from_f64(4.0 * core::f64::consts::PI) / T::from_u64(2 * l as u64 + 1)).sqrt();
    let (mant, exp) = if m >= 0 {
        (q.mant[0] * scale * root, q.exp + half)
    } else {
        (q.mant[0] * scale / root, q.exp - half)
    };
    // Both factors are moderate, so only the final scalbn can overflow (to inf) or underflow.
    let v = mant.scalbn(exp);
    if !v.is_finite() {
        return Err(Error::Overflow);
    }
    Ok(if m > 0 && mu % 2 == 1 { -v } else { v })
}

/// sqrt(2 pi), 17 digits.
const SQRT_2PI: f64 = 2.506_628_274_631_000_7;

#[cfg(test)]
mod tests {
    use super::*;

    // The f64 nearest sqrt(2 pi) (mpmath's digits, parsed with correct rounding).
    #[test]
    fn sqrt_2pi_is_correctly_rounded() {
        assert_eq!(
            SQRT_2PI,
            "2.50662827463100050241576528481".parse::<f64>().unwrap()
        );
    }

    // The table of P_l^m for l <= 2, MATH.md (21), at several x.
    #[test]
    fn low_order_table() {
        for &x in &[-1.0f64, -0.7, -0.2, 0.0, 0.4, 0.9, 1.0] {
            let s = libm::sqrt(1.0 - x * x);
            let p11 = -s;
            let p21 = -3.0 * x * s;
            let p22 = 3.0 * (1.0 - x * x);
            let cases: [(usize, isize, f64); 9] = [
                (0, 0, 1.0),
                (1, -1, -0.5 * p11),
                (1, 0, x),
                (1, 1, p11),
                (2, -2, p22 / 24.0),
                (2, -1, -p21 / 6.0),
                (2, 0, 0.5 * (3.0 * x * x - 1.0)),
                (2, 1, p21),
                (2, 2, p22),
            ];
            for (l, m, want) in cases {
                let got = plm(l, m, x).unwrap();
                assert!(
                    (got - want).abs() < 4e-16 * (1.0 + want.abs()),
                    "P_{l}^{m}({x})"
                );
            }
        }
    }

    #[test]
    fn norm_is_eq3() {
        // N_l^m = (-1)^m sqrt((l + 1/2)(l-m)!/(l+m)!) P_l^m, checked for l = 2.
        let x = 0.35f64;
        let fact = [1.0, 1.0, 2.0, 6.0, 24.0];
        for m in -2isize..=2 {
            let (lm, lp) = ((2 - m) as usize, (2 + m) as usize);
            let sign = if m.rem_euclid(2) == 1 { -1.0 } else { 1.0 };
            let want = sign * libm::sqrt(2.5 * fact[lm] / fact[lp]) * plm(2, m, x).unwrap();
            let got = nlm(2, m, x).unwrap();
            assert!((got - want).abs() < 1e-15, "m = {m}: {got} vs {want}");
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(plm(2, 3, 0.0f64), Err(Error::BadOrder));
        assert_eq!(plm(2, -3, 0.0f64), Err(Error::BadOrder));
        assert_eq!(plm(2, 0, 1.0000001f64), Err(Error::Domain));
        assert_eq!(nlm(2, 0, f32::NAN), Err(Error::NonFinite));
        assert_eq!(plm(2, 0, f64::INFINITY), Err(Error::NonFinite));
        assert_eq!(plm(200, 150, 0.1f64), Err(Error::Overflow));
    }

    #[test]
    fn sqrt_2pi_constant() {
        let want = libm::sqrt(2.0 * core::f64::consts::PI);
        assert!((SQRT_2PI - want).abs() <= f64::EPSILON * want);
    }
}
