//! [`ShVec`]: the coefficients of one SH function whose band limit is chosen at run time,
//! up to a capacity fixed at compile time, stored inline in a [`heapless::Vec`].
//!
//! Where [`Coeffs`] fixes `LMAX` in the type, `ShVec<T, CAP>` holds bands `0..=lmax` for
//! any `lmax` with `(lmax+1)^2 <= CAP`, so a firmware or an engine can keep the band limit
//! that [`irradiance::bands_for_tolerance`](crate::irradiance::bands_for_tolerance) picks
//! without an allocator. Its length is always `(lmax+1)^2` (ACN order, at least one
//! coefficient), and every method is the slice function of the same name at that `lmax`.
//! Methods return `Result<_, Error>` and leave the vector unchanged on error.
//!
//! Needs the `heapless` cargo feature (on by default).

use heapless::Vec;

use super::{Coeffs, dot};
use crate::error::{Error, prefix};
use crate::index::{checked_count, count};
use crate::real::Real;

/// The coefficients of one SH function of bands `0..=lmax`, `lmax` chosen at run time,
/// `(lmax+1)^2 <= CAP`: `(lmax+1)^2` values in ACN order, stored inline (no allocation).
///
/// The vector dereferences to its coefficient slice, so the slice functions of the crate
/// take it as they are (`coeffs::dot(&a, &b)`, `format::...`); its length never changes
/// except through [`truncate_to`](Self::truncate_to) and [`extend_to`](Self::extend_to).
///
/// ```
/// use spharm::ShVec;
/// use spharm::irradiance::{ErrorMeasure, Tolerance};
/// // A sun projected to band 16, then kept to the band limit that 1% of the mean
/// // irradiance asks for, in a vector of at most 225 coefficients (bands 0..=14).
/// let mut sun = [0.0f32; 289];
/// spharm::light::directional(16, [0.0, 0.0, 1.0], 1.0, &mut sun).unwrap();
/// let lmax = spharm::irradiance::bands_for_tolerance(
///     16, &sun, 1, ErrorMeasure::Rms, Tolerance::Relative(0.01),
/// ).unwrap();
/// let kept = ShVec::<f32, 225>::from_slice(lmax, &sun).unwrap();
/// assert_eq!((kept.lmax(), kept.len()), (14, 225));
/// let e = kept.irradiance([0.0, 0.0, 1.0]).unwrap();
/// assert_eq!(e, spharm::irradiance(14, &sun, [0.0, 0.0, 1.0]).unwrap());
/// // Band 16 does not fit in 225 coefficients: an error, not a truncation.
/// assert!(ShVec::<f32, 225>::from_slice(16, &sun).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ShVec<T, const CAP: usize>(Vec<T, CAP>);

impl<T: Real, const CAP: usize> ShVec<T, CAP> {
    /// The largest band limit that fits: the largest `lmax` with `(lmax+1)^2 <= CAP`
    /// (never above [`LMAX_LIMIT`](crate::LMAX_LIMIT)). A `CAP` of 0 fails the build
    /// where this constant is used.
    pub const MAX_LMAX: usize = {
        assert!(
            CAP > 0,
            "ShVec capacity CAP must hold at least one coefficient"
        );
        let l = CAP.isqrt() - 1;
        if l < crate::LMAX_LIMIT {
            l
        } else {
            crate::LMAX_LIMIT
        }
    };

    /// The count `(lmax+1)^2`, checked against [`LMAX_LIMIT`](crate::LMAX_LIMIT) and `CAP`.
    fn fitting_count(lmax: usize) -> Result<usize, Error> {
        let needed = checked_count(lmax)?;
        if needed > CAP {
            return Err(Error::BufferTooSmall { needed, got: CAP });
        }
        Ok(needed)
    }

    /// The zero function of bands `0..=lmax`.
    ///
    /// # Errors
    /// [`Error::LmaxTooLarge`] above [`LMAX_LIMIT`](crate::LMAX_LIMIT),
    /// [`Error::BufferTooSmall`] (`needed: (lmax+1)^2, got: CAP`) when the bands do not fit.
    ///
    /// ```
    /// let z = spharm::ShVec::<f64, 16>::new(2).unwrap();
    /// assert_eq!((z.lmax(), z.len()), (2, 9));
    /// assert!(spharm::ShVec::<f64, 16>::new(4).is_err()); // 25 > 16
    /// ```
    pub fn new(lmax: usize) -> Result<Self, Error> {
        let n = Self::fitting_count(lmax)?;
        let mut v = Vec::new();
        v.resize(n, T::ZERO).map_err(|_| Error::BufferTooSmall {
            needed: n,
            got: CAP,
        })?;
        Ok(ShVec(v))
    }

    /// A copy of `coeffs[..(lmax+1)^2]`, the bands `0..=lmax` of a longer ACN vector
    /// (its band-limited prefix) or all of an exact one.
    ///
    /// # Errors
    /// As [`new`](Self::new), then [`Error::BufferTooSmall`] when `coeffs` is shorter than
    /// `(lmax+1)^2`.
    pub fn from_slice(lmax: usize, coeffs: &[T]) -> Result<Self, Error> {
        let n = Self::fitting_count(lmax)?;
        let coeffs = prefix(coeffs, n)?;
        Vec::from_slice(coeffs)
            .map(ShVec)
            .map_err(|_| Error::BufferTooSmall {
                needed: n,
                got: CAP,
            })
    }

    /// The band limit: the coefficients are those of bands `0..=lmax()`.
    #[must_use]
    pub fn lmax(&self) -> usize {
        // The length is (lmax+1)^2. A loop of lmax steps is a few bytes of code, where
        // `usize::isqrt` is about 280 bytes on a Cortex-M4F; every method costs more than
        // lmax operations anyway.
        let n = self.0.len();
        let mut l = 0;
        while (l + 2) * (l + 2) <= n {
            l += 1;
        }
        l
    }

    /// Drops the bands above `lmax` (the band-limited function); nothing changes when
    /// `lmax >= self.lmax()`.
    pub fn truncate_to(&mut self, lmax: usize) {
        if let Some(n) = count(lmax) {
            self.0.truncate(n);
        }
    }

    /// Appends zero bands up to `lmax` (the same function, more bands); nothing changes
    /// when `lmax <= self.lmax()`.
    ///
    /// # Errors
    /// As [`new`](Self::new); the vector is unchanged then.
    pub fn extend_to(&mut self, lmax: usize) -> Result<(), Error> {
        if lmax <= self.lmax() {
            return Ok(());
        }
        let n = Self::fitting_count(lmax)?;
        self.0
            .resize(n, T::ZERO)
            .map_err(|_| Error::BufferTooSmall {
                needed: n,
                got: CAP,
            })
    }

    /// The value `f(dir) = sum_k c_k Y_k(dir / |dir|)`: [`basis::eval`](crate::basis::eval)
    /// at `self.lmax()` dotted with the coefficients, as [`Coeffs::eval`].
    ///
    /// The basis goes to a scratch array of `CAP` values on the stack (`4 CAP` bytes in
    /// f32): summing it as the recurrence produces it would need no scratch, but a second
    /// copy of the recurrence's code, about 6 KiB of flash on a Cortex-M4F.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroVector`] for an invalid `dir`.
    pub fn eval(&self, dir: [T; 3]) -> Result<T, Error> {
        let mut y = [T::ZERO; CAP];
        crate::basis::eval(self.lmax(), dir, &mut y)?;
        Ok(dot(self, &y))
    }

    /// The irradiance `E(n)` at a surface of normal `n` (normalized), as
    /// [`irradiance`](fn@crate::irradiance)`(self.lmax(), self, n)` (MATH.md (17)).
    ///
    /// # Errors
    /// As [`irradiance`](fn@crate::irradiance): [`Error::NonFinite`] for a non-finite
    /// coefficient or normal, [`Error::ZeroVector`].
    pub fn irradiance(&self, normal: [T; 3]) -> Result<T, Error> {
        crate::irradiance::eval(self.lmax(), self, normal)
    }

    /// The function rotated by the 3x3 rotation `rot` (row-major, `d -> R d`), as
    /// [`rotate::by_matrix`](crate::rotate::by_matrix) at `self.lmax()`.
    ///
    /// # Errors
    /// As [`rotate::by_matrix`](crate::rotate::by_matrix): [`Error::NonFinite`],
    /// [`Error::NotRotation`].
    pub fn rotate(&self, rot: &[T; 9]) -> Result<Self, Error> {
        let mut out = self.clone();
        crate::rotate::by_matrix(self.lmax(), rot, self, &mut out)?;
        Ok(out)
    }

    /// The Funk-Hecke convolution with the zonal kernel `kernel[l]`, `l = 0..=lmax()`, in
    /// place, as [`irradiance::convolve`](crate::irradiance::convolve).
    ///
    /// # Errors
    /// As [`irradiance::convolve`](crate::irradiance::convolve): [`Error::BufferTooSmall`]
    /// when `kernel` has fewer than `lmax() + 1` values, [`Error::NonFinite`]; the vector
    /// is unchanged then.
    pub fn convolve(&mut self, kernel: &[T]) -> Result<(), Error> {
        crate::irradiance::convolve(self.lmax(), &mut self.0, kernel)
    }

    /// Band `l` multiplied by `window[l]`, `l = 0..=lmax()`, in place, as
    /// [`window::apply`](crate::window::apply).
    ///
    /// # Errors
    /// As [`window::apply`](crate::window::apply): [`Error::BufferTooSmall`] when
    /// `window` has fewer than `lmax() + 1` values, [`Error::NonFinite`],
    /// [`Error::Overflow`]; the vector is unchanged then.
    pub fn window(&mut self, window: &[T]) -> Result<(), Error> {
        crate::window::apply(self.lmax(), &mut self.0, window)
    }

    /// The coefficient of `Y_{l,m}`, or `None` when `l > lmax()` or `|m| > l`.
    #[must_use]
    pub fn get(&self, l: usize, m: isize) -> Option<T> {
        if l > self.lmax() || m.unsigned_abs() > l {
            return None;
        }
        self.0.get(crate::acn(l, m)).copied()
    }

    /// The `2l + 1` coefficients of band `l` (`m = -l..=l`), or `None` when `l > lmax()`.
    #[must_use]
    pub fn band(&self, l: usize) -> Option<&[T]> {
        if l > self.lmax() {
            return None;
        }
        self.0.get(l * l..(l + 1) * (l + 1))
    }

    /// Band `l`, mutable; `None` when `l > lmax()`.
    pub fn band_mut(&mut self, l: usize) -> Option<&mut [T]> {
        if l > self.lmax() {
            return None;
        }
        self.0.get_mut(l * l..(l + 1) * (l + 1))
    }

    /// The `(lmax+1)^2` coefficients in ACN order.
    #[must_use]
    pub fn as_slice(&self) -> &[T] {
        &self.0
    }

    /// The coefficients in ACN order, mutable (their number stays `(lmax+1)^2`).
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        &mut self.0
    }

    /// The function as a [`Coeffs`] of `N = (LMAX+1)^2`: bands above `LMAX` dropped,
    /// bands missing here zero.
    #[must_use]
    pub fn to_coeffs<const N: usize>(&self) -> Coeffs<T, N> {
        let mut out = Coeffs::<T, N>::zero();
        for (o, &c) in out.0.iter_mut().zip(self.as_slice()) {
            *o = c;
        }
        out
    }

    /// The `heapless::Vec` that holds the coefficients.
    #[must_use]
    pub fn into_inner(self) -> Vec<T, CAP> {
        self.0
    }
}

impl<T, const CAP: usize> core::ops::Deref for ShVec<T, CAP> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.0
    }
}

impl<T, const CAP: usize> core::ops::DerefMut for ShVec<T, CAP> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.0
    }
}

impl<T, const CAP: usize> AsRef<[T]> for ShVec<T, CAP> {
    fn as_ref(&self) -> &[T] {
        &self.0
    }
}

impl<T, const CAP: usize> AsMut<[T]> for ShVec<T, CAP> {
    fn as_mut(&mut self) -> &mut [T] {
        &mut self.0
    }
}

/// The same function, bands `0..=LMAX`; `N > CAP` fails the build.
///
/// ```
/// let c = spharm::Coeffs::<f32, 9>::ambient(1.0);
/// let v: spharm::ShVec<f32, 16> = c.into();
/// assert_eq!((v.lmax(), v.to_coeffs::<9>()), (2, c));
/// ```
///
/// ```compile_fail
/// let c = spharm::Coeffs::<f32, 25>::ambient(1.0);
/// let v: spharm::ShVec<f32, 16> = c.into(); // 25 coefficients do not fit in 16
/// ```
impl<T: Real, const N: usize, const CAP: usize> From<Coeffs<T, N>> for ShVec<T, CAP> {
    fn from(c: Coeffs<T, N>) -> Self {
        const {
            assert!(
                N <= CAP,
                "Coeffs<T, N> does not fit in ShVec<T, CAP>: N > CAP"
            )
        };
        let _ = Coeffs::<T, N>::LMAX;
        let mut v = Vec::new();
        // Cannot fail: N <= CAP is checked above, at compile time.
        let _ = v.extend_from_slice(&c.0);
        ShVec(v)
    }
}

impl<T: Real, const CAP: usize> TryFrom<Vec<T, CAP>> for ShVec<T, CAP> {
    type Error = Error;

    /// The vector as coefficients of bands `0..=lmax`.
    ///
    /// # Errors
    /// [`Error::BufferTooSmall`] (`needed` the next `(lmax+1)^2`) when its length is not a
    /// non-zero square.
    fn try_from(v: Vec<T, CAP>) -> Result<Self, Error> {
        let got = v.len();
        let l = got.isqrt();
        if got == 0 || l * l != got {
            return Err(Error::BufferTooSmall {
                needed: (l + 1) * (l + 1),
                got,
            });
        }
        Ok(ShVec(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capacity_bounds_the_band_limit() {
        assert_eq!(ShVec::<f32, 1>::MAX_LMAX, 0);
        assert_eq!(ShVec::<f32, 8>::MAX_LMAX, 1);
        assert_eq!(ShVec::<f32, 9>::MAX_LMAX, 2);
        assert_eq!(ShVec::<f64, 288>::MAX_LMAX, 15);
        assert_eq!(ShVec::<f64, 289>::MAX_LMAX, 16);
        assert!(ShVec::<f64, 289>::new(16).is_ok());
        assert_eq!(
            ShVec::<f64, 288>::new(16),
            Err(Error::BufferTooSmall {
                needed: 289,
                got: 288
            })
        );
        assert_eq!(
            ShVec::<f64, 0>::new(0).unwrap_err(),
            Error::BufferTooSmall { needed: 1, got: 0 }
        );
        assert_eq!(
            ShVec::<f64, 4>::new(crate::LMAX_LIMIT + 1),
            Err(Error::LmaxTooLarge)
        );
        assert_eq!(ShVec::<f64, 4>::new(usize::MAX), Err(Error::LmaxTooLarge));
    }

    #[test]
    fn from_a_vec_of_square_length_only() {
        let v: Vec<f64, 16> = Vec::from_slice(&[1.0; 9]).unwrap();
        assert_eq!(ShVec::try_from(v).unwrap().lmax(), 2);
        for (len, needed) in [(0, 1), (2, 4), (10, 16)] {
            let v: Vec<f64, 16> = Vec::from_slice(&[1.0; 16][..len]).unwrap();
            assert_eq!(
                ShVec::try_from(v),
                Err(Error::BufferTooSmall { needed, got: len })
            );
        }
        let s = ShVec::<f64, 16>::from_slice(1, &[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!(s.into_inner().as_slice(), &[1.0, 2.0, 3.0, 4.0]);
    }
}
