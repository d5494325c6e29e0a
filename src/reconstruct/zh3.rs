//! ZH3: l <= 1 coefficients plus one zonal l = 2 coefficient about an axis (Roughton,
//! Sloan, Silvennoinen, Iwanicki & Shirley, "ZH3: Quadratic Zonal Harmonics", i3D 2024 / PACMCGIT).

use crate::basis::{eval_l1, eval_l2};
use crate::error::Error;
use crate::kernels::l2::C20;
use crate::real::Real;

/// `sqrt(4 pi / 5)`: the zonal harmonic `Y_{2,0}` rotated to axis `a` has the band-2
/// coefficients `sqrt(4 pi/5) Y_{2,m}(a)` (addition theorem), a unit vector.
const SQRT_4PI_5: f64 = 1.585_330_919_042_404_4;

/// One channel in ZH3 form: `f(n) = sum_{k < 4} l1_k Y_k(n) + zonal Y_{2,0}(axis . n)` with
/// `Y_{2,0}(t) = 1/4 sqrt(5/pi) (3 t^2 - 1)`: four l <= 1 coefficients (orthonormal real
/// basis, ACN order) and one zonal l = 2 coefficient about the unit `axis`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zh3<T> {
    /// `L_{0,0}, L_{1,-1}, L_{1,0}, L_{1,1}`, as in the l <= 2 input.
    pub l1: [T; 4],
    /// The coefficient of `Y_{2,0}` about `axis`.
    pub zonal: T,
    /// Unit axis of the zonal band.
    pub axis: [T; 3],
}

fn finite<T: Real>(v: &[T]) -> Result<(), Error> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

/// The band-1 direction `(L_{1,1}, L_{1,-1}, L_{1,0})` as f64 (x, y, z).
fn l1_vector<T: Real>(c: &[T]) -> [f64; 3] {
    let g = |i: usize| c.get(i).map_or(0.0, |v| v.to_f64());
    [g(3), g(1), g(2)]
}

/// `v` normalized, or `+z` for a zero vector.
fn axis_or_z(v: [f64; 3]) -> [f64; 3] {
    crate::basis::normalize(v).unwrap_or([0.0, 0.0, 1.0])
}

fn fit_f64<T: Real>(light: &[T], axis: [f64; 3]) -> Result<Zh3<T>, Error> {
    let y = eval_l2(axis);
    let mut z = 0.0;
    for (c, yk) in light.iter().zip(&y).skip(4) {
        z += c.to_f64() * yk;
    }
    let mut l1 = [T::ZERO; 4];
    for (o, c) in l1.iter_mut().zip(light) {
        *o = *c;
    }
    Ok(Zh3 {
        l1,
        zonal: crate::range::finite(T::from_f64(SQRT_4PI_5 * z))?,
        axis: axis.map(T::from_f64),
    })
}

/// Fits ZH3 to l <= 2 coefficients about a given axis: the l <= 1 coefficients are kept and
/// band 2 is replaced by its orthogonal projection onto the zonal harmonic about `axis`,
/// `zonal = sqrt(4 pi/5) sum_m L_{2,m} Y_{2,m}(axis)`, the least-squares best band-2 fit
/// that is zonal about `axis` (Roughton et al. 2024, eq. for the "ZH3" coefficient).
///
/// Exact (to rounding) when band 2 is zonal about the axis, for example a single
/// directional light's l <= 2 projection about the light's direction. Computed in f64.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite input, [`Error::ZeroVector`] for a zero axis,
/// [`Error::Overflow`] when the zonal coefficient does not fit `T`.
///
/// ```
/// let mut c = [0.0f64; 9];
/// spharm::light::directional(2, [0.6, 0.0, 0.8], 1.0, &mut c).unwrap();
/// let z = spharm::reconstruct::zh3_fit_axis(&c, [0.6, 0.0, 0.8]).unwrap();
/// assert!((z.zonal - 0.630_783_130_505_040_1).abs() < 1e-15); // Y_{2,0}(+z) = sqrt(5/(4 pi))
/// ```
///
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::ZeroVector`]: crate::Error::ZeroVector
pub fn zh3_fit_axis<T: Real>(light: &[T; 9], axis: [T; 3]) -> Result<Zh3<T>, Error> {
    finite(light)?;
    let axis = crate::basis::normalize(axis.map(|c| c.to_f64()))?;
    fit_f64(light, axis)
}

/// Fits ZH3 to one channel of l <= 2 coefficients about the channel's own band-1
/// direction `normalize(L_{1,1}, L_{1,-1}, L_{1,0})` (`+z` when band 1 is zero), as
/// [`zh3_fit_axis`].
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite coefficient, [`Error::Overflow`] when the zonal
/// coefficient does not fit `T`.
///
/// ```
/// let mut c = [0.0f32; 9];
/// spharm::light::directional(2, [0.0, 0.0, -1.0], 2.0, &mut c).unwrap();
/// let z = spharm::reconstruct::zh3_fit(&c).unwrap();
/// assert_eq!(z.axis, [0.0, 0.0, -1.0]);
/// let want = 2.0 * 0.630_783_1; // 2 Y_{2,0}(+z)
/// assert!((z.zonal - want).abs() < 1e-6);
/// ```
pub fn zh3_fit<T: Real>(light: &[T; 9]) -> Result<Zh3<T>, Error> {
    finite(light)?;
    fit_f64(light, axis_or_z(l1_vector(light)))
}

/// Fits ZH3 to RGB l <= 2 lighting (planar `[R_0..R_8, G_0..G_8, B_0..B_8]`, as
/// [`irradiance_l2_rgb`]).
///
/// With `Some(weights)` the three channels share one axis, the luminance-weighted band-1
/// direction `normalize(sum_c w_c (L_{c;1,1}, L_{c;1,-1}, L_{c;1,0}))` (the paper's shared
/// "luminance axis"; [`REC709_LUMA`] is the usual choice), so a shader stores one axis and
/// three zonal coefficients. With `None` each channel takes its own band-1 direction
/// ([`zh3_fit`]). A zero (weighted) band 1 gives the axis `+z`.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite coefficient or weight, [`Error::Overflow`] when a
/// zonal coefficient does not fit `T`.
///
/// ```
/// let mut c = [0.0f64; 27];
/// for ch in 0..3 {
///     spharm::light::directional(2, [1.0, 0.0, 0.0], 1.0, &mut c[9 * ch..9 * ch + 9]).unwrap();
/// }
/// let z = spharm::reconstruct::zh3_fit_rgb(&c, Some(spharm::reconstruct::REC709_LUMA)).unwrap();
/// assert!((z[2].axis[0] - 1.0).abs() < 1e-15);
/// ```
///
/// [`irradiance_l2_rgb`]: crate::irradiance_l2_rgb
/// [`REC709_LUMA`]: crate::reconstruct::REC709_LUMA
pub fn zh3_fit_rgb<T: Real>(
    light: &[T; 27],
    weights: Option<[f64; 3]>,
) -> Result<[Zh3<T>; 3], Error> {
    finite(light)?;
    let mut ch = [[T::ZERO; 9]; 3];
    for (dst, src) in ch.iter_mut().zip(light.chunks_exact(9)) {
        dst.copy_from_slice(src);
    }
    let shared = match weights {
        Some(w) => {
            if !w.iter().all(|c| c.is_finite()) {
                return Err(Error::NonFinite);
            }
            let mut v = [0.0; 3];
            for (c, wc) in ch.iter().zip(w) {
                let l = l1_vector(c);
                for (vi, li) in v.iter_mut().zip(l) {
                    *vi += wc * li;
                }
            }
            Some(axis_or_z(v))
        }
        None => None,
    };
    let fit = |c: &[T; 9]| fit_f64(c, shared.unwrap_or_else(|| axis_or_z(l1_vector(c))));
    let mut out = [Zh3 {
        l1: [T::ZERO; 4],
        zonal: T::ZERO,
        axis: [T::ZERO, T::ZERO, T::ONE],
    }; 3];
    for (o, c) in out.iter_mut().zip(ch) {
        *o = fit(&c)?;
    }
    Ok(out)
}

impl<T: Real> Zh3<T> {
    /// `(l1 . Y(n), zonal Y_{2,0}(axis . n))` in f64 at a unit `n`.
    fn parts(&self, n: [f64; 3]) -> ([f64; 4], f64) {
        let y = eval_l1(n);
        let mut l = [0.0; 4];
        for ((o, c), yk) in l.iter_mut().zip(&self.l1).zip(y) {
            *o = c.to_f64() * yk;
        }
        let a = self.axis.map(|c| c.to_f64());
        let t = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
        (l, self.zonal.to_f64() * C20 * (3.0 * t * t - 1.0))
    }

    fn checked_dir(&self, n: [T; 3]) -> Result<[f64; 3], Error> {
        finite(&self.l1)?;
        finite(&self.axis)?;
        finite(&[self.zonal])?;
        crate::basis::normalize(n.map(|c| c.to_f64()))
    }

    /// The ZH3 function (radiance, when the coefficients are lighting) in direction `n`
    /// (normalized inside): `sum_{k<4} l1_k Y_k(n) + zonal Y_{2,0}(axis . n)`. Equal to the
    /// l <= 2 evaluation of [`Zh3::to_l2`]. The axis is used as stored (fitted axes are
    /// unit). Computed in f64.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite field or `n`, [`Error::ZeroVector`] for `n = 0`,
    /// [`Error::Overflow`] when the value (or a term of it) leaves the range: with huge
    /// coefficients, or an axis so far from unit length (beyond about 1e154) that
    /// `(axis . n)^2` overflows, even for a zero `zonal`.
    ///
    /// ```
    /// let z = spharm::reconstruct::Zh3 { l1: [0.0f64; 4], zonal: 1.0, axis: [0.0, 0.0, 1.0] };
    /// assert!((z.eval([0.0, 0.0, 1.0]).unwrap() - 0.630_783_130_505_040_1).abs() < 1e-15);
    /// ```
    ///
    /// [`Error::NonFinite`]: crate::Error::NonFinite
    /// [`Error::ZeroVector`]: crate::Error::ZeroVector
    pub fn eval(&self, n: [T; 3]) -> Result<T, Error> {
        let (l, z) = self.parts(self.checked_dir(n)?);
        crate::range::finite(T::from_f64(l.iter().sum::<f64>() + z))
    }

    /// The irradiance of ZH3 lighting at normal `n` (normalized inside), in the convention of
    /// [`irradiance`](fn@crate::irradiance): `pi L_0 Y_0 + 2pi/3 sum_m L_{1,m} Y_{1,m}(n) +
    /// pi/4 zonal Y_{2,0}(axis . n)` (Funk-Hecke: the zonal band is scaled like any band 2).
    /// Computed in f64.
    ///
    /// # Errors
    /// As [`Zh3::eval`].
    ///
    /// ```
    /// let z = spharm::reconstruct::Zh3 { l1: [(4.0 * core::f64::consts::PI).sqrt(), 0.0, 0.0, 0.0], zonal: 0.0,
    ///                       axis: [0.0, 0.0, 1.0] };
    /// assert!((z.irradiance([0.3, 0.4, 0.5]).unwrap() - core::f64::consts::PI).abs() < 1e-14);
    /// ```
    pub fn irradiance(&self, n: [T; 3]) -> Result<T, Error> {
        let (l, z) = self.parts(self.checked_dir(n)?);
        let pi = core::f64::consts::PI;
        let e = pi * l[0] + 2.0 * pi / 3.0 * (l[1] + l[2] + l[3]) + 0.25 * pi * z;
        crate::range::finite(T::from_f64(e))
    }

    /// The nine l <= 2 coefficients of the ZH3 function: `l1` and band 2
    /// `zonal sqrt(4 pi/5) Y_{2,m}(axis)` (computed in f64; the axis is used as stored).
    /// A value beyond the range of `T` (a `zonal` near the largest finite value) is
    /// infinite: there is no error.
    ///
    /// ```
    /// let z = spharm::reconstruct::Zh3 { l1: [1.0f64, 0.0, 0.0, 0.0], zonal: 2.0, axis: [0.0, 0.0, 1.0] };
    /// let c = z.to_l2();
    /// assert!((c[6] - 2.0).abs() < 1e-15 && c[4] == 0.0);
    /// ```
    #[must_use]
    pub fn to_l2(&self) -> [T; 9] {
        let y = eval_l2(self.axis.map(|c| c.to_f64()));
        let z = self.zonal.to_f64() * SQRT_4PI_5;
        let mut out = [T::ZERO; 9];
        for (o, c) in out.iter_mut().zip(&self.l1) {
            *o = *c;
        }
        for (o, yk) in out.iter_mut().zip(&y).skip(4) {
            *o = T::from_f64(z * yk);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqrt_4pi_5() {
        assert!((SQRT_4PI_5 - libm::sqrt(4.0 * core::f64::consts::PI / 5.0)).abs() < 1e-16);
    }
}
