//! The complex spherical harmonics `Y_l^m(theta, phi)` of MATH.md (4):
//! `Y_l^m = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) P_l^m(cos theta) e^(i m phi)`, with the
//! Condon-Shortley phase of `P_l^m`, orthonormal under MATH.md (7), and
//! `Y_l^-m = (-1)^m conj(Y_l^m)`.
//!
//! Computed as `(-1)^m Qn_l^m(cos theta) e^(i m phi)` from the normalized recurrence, with
//! `sin theta` taken from `theta` itself (so it stays accurate at the poles).

use crate::error::Error;
use crate::legendre::recurrence::qn;
use crate::real::Real;

/// A complex number `re + i im`, the value of [`ylm`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Complex<T> {
    /// Real part.
    pub re: T,
    /// Imaginary part.
    pub im: T,
}

/// The complex spherical harmonic `Y_l^m(theta, phi)` (MATH.md (4)), Condon-Shortley phase,
/// for `-l <= m <= l`, polar angle `theta` in `[0, pi]` (from +z) and azimuth `phi`
/// (radians, `|phi| <= ANGLE_MAX`, about `1.6e6`).
///
/// Cost: `O(l)` operations, one bounded `sincos` of `phi` and one of `theta` (see
/// [`ANGLE_MAX`]), and `O(log m)` multiplications for `e^(i m phi)`.
///
/// # Errors
/// [`Error::BadOrder`] for `|m| > l`, [`Error::NonFinite`] for a NaN or infinite angle,
/// [`Error::Domain`] for `theta` outside `[0, pi]` or `|phi| > ANGLE_MAX` (reduce `phi`
/// modulo `2 pi` first), [`Error::LmaxTooLarge`] for `l > LMAX_LIMIT`.
///
/// Accuracy: within `1e-13 sqrt((2l+1)/(4 pi))` of mpmath in f64 for the tested l <= 30
/// (`tests/reference.rs`). The phase is `e^(i phi)` raised to the power `m` (never the product
/// `m phi`), so it is as accurate as the sine and cosine of `phi` (2 ulp) plus `log2(m)`
/// roundings.
///
/// [`ANGLE_MAX`]: crate::ANGLE_MAX
///
/// ```
/// use spharm::legendre::ylm;
/// // Y_1^1 = -1/2 sqrt(3/(2 pi)) sin(theta) e^(i phi): negative real part at phi = 0
/// let y = ylm(1, 1, core::f64::consts::FRAC_PI_2, 0.0).unwrap();
/// assert!((y.re + 0.5 * (3.0 / (2.0 * core::f64::consts::PI)).sqrt()).abs() < 1e-15);
/// ```
pub fn ylm<T: Real>(l: usize, m: isize, theta: T, phi: T) -> Result<Complex<T>, Error> {
    if l > crate::LMAX_LIMIT {
        return Err(Error::LmaxTooLarge);
    }
    let mu = m.unsigned_abs();
    if mu > l {
        return Err(Error::BadOrder);
    }
    if !theta.is_finite() || !phi.is_finite() {
        return Err(Error::NonFinite);
    }
    if !(theta >= T::ZERO && theta <= T::PI) {
        return Err(Error::Domain);
    }
    let e1 = crate::trig::sincos_checked(phi)?;
    let (s, x) = crate::trig::sincos(theta.to_f64());
    let q = qn(l, mu, T::from_f64(x), T::from_f64(s.abs())).plain()[0];
    let (sin_m, cos_m) = phase(mu, e1);
    // Y_l^mu = (-1)^mu Qn e^(i mu phi); Y_l^-mu = (-1)^mu conj(Y_l^mu) = Qn e^(-i mu phi).
    Ok(if m >= 0 {
        let q = if mu % 2 == 1 { -q } else { q };
        Complex {
            re: q * cos_m,
            im: q * sin_m,
        }
    } else {
        Complex {
            re: q * cos_m,
            im: -(q * sin_m),
        }
    })
}

/// `(sin(mu phi), cos(mu phi))` from `(sin phi, cos phi)`, as `e^(i phi)` raised to the
/// power `mu` by repeated squaring: `mu phi` is never formed, and the error grows like
/// `log2(mu)` rounding steps beyond that of `(sin phi, cos phi)`.
fn phase<T: Real>(mu: usize, (s, c): (T, T)) -> (T, T) {
    let (mut base_c, mut base_s) = (c, s);
    let (mut acc_c, mut acc_s) = (T::ONE, T::ZERO);
    let mut e = mu;
    while e > 0 {
        if e & 1 == 1 {
            (acc_c, acc_s) = (
                acc_c * base_c - acc_s * base_s,
                acc_c * base_s + acc_s * base_c,
            );
        }
        (base_c, base_s) = (
            base_c * base_c - base_s * base_s,
            T::from_f64(2.0) * base_c * base_s,
        );
        e >>= 1;
    }
    (acc_s, acc_c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    // The table of complex Y_l^m for l <= 2, MATH.md (24).
    #[test]
    fn low_order_table() {
        for &(t, p) in &[
            (0.0f64, 0.0f64),
            (0.4, -2.0),
            (1.3, 0.7),
            (PI / 2.0, 3.0),
            (3.0, -0.1),
        ] {
            let (st, ct) = (libm::sin(t), libm::cos(t));
            let e = |m: f64| Complex {
                re: libm::cos(m * p),
                im: libm::sin(m * p),
            };
            let scale = |c: f64, z: Complex<f64>| Complex {
                re: c * z.re,
                im: c * z.im,
            };
            let k1 = 0.5 * libm::sqrt(3.0 / (2.0 * PI));
            let k2 = 0.5 * libm::sqrt(15.0 / (2.0 * PI));
            let k22 = 0.25 * libm::sqrt(15.0 / (2.0 * PI));
            let cases = [
                (0, 0, scale(0.5 * libm::sqrt(1.0 / PI), e(0.0))),
                (1, -1, scale(k1 * st, e(-1.0))),
                (1, 0, scale(0.5 * libm::sqrt(3.0 / PI) * ct, e(0.0))),
                (1, 1, scale(-k1 * st, e(1.0))),
                (2, -2, scale(k22 * st * st, e(-2.0))),
                (2, -1, scale(k2 * st * ct, e(-1.0))),
                (
                    2,
                    0,
                    scale(0.25 * libm::sqrt(5.0 / PI) * (3.0 * ct * ct - 1.0), e(0.0)),
                ),
                (2, 1, scale(-k2 * st * ct, e(1.0))),
                (2, 2, scale(k22 * st * st, e(2.0))),
            ];
            for (l, m, want) in cases {
                let got = ylm(l, m, t, p).unwrap();
                assert!(
                    (got.re - want.re).abs() < 1e-15 && (got.im - want.im).abs() < 1e-15,
                    "Y_{l}^{m}({t}, {p}): {got:?} vs {want:?}"
                );
            }
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(ylm(1, 2, 0.1f64, 0.0), Err(Error::BadOrder));
        assert_eq!(ylm(1, 0, -0.1f64, 0.0), Err(Error::Domain));
        assert_eq!(ylm(1, 0, 3.2f64, 0.0), Err(Error::Domain));
        assert_eq!(ylm(1, 0, 0.1f32, f32::NAN), Err(Error::NonFinite));
    }
}
