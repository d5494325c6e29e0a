//! Filament's pre-scaled irradiance coefficients (`cmgen --sh-shader`, the array
//! `IndirectLight::Builder::irradiance` takes): `L'_k N_k A_hat_l / pi`, interleaved
//! `float3 sh[9]`, in Filament's right-handed y-up frame, reached from spharm's right-handed
//! z-up frame by [`AxisMap::Z_UP_TO_Y_UP`], `(x, y, z) -> (x, z, -y)`.

use super::{check_finite, deinterleave, in_range, interleave, prescale, remap_rgb};
use crate::error::Error;
use crate::real::Real;
use crate::rotate::AxisMap;

/// Converts planar l <= 2 RGB lighting (spharm's basis, right-handed z up) to the 27 floats
/// Filament's shaders evaluate (`cmgen --sh-shader`, `IndirectLight::Builder::irradiance(3,
/// sh)`): interleaved `sh[k].rgb` at `3 k + rgb`.
///
/// Filament stores `L^CS_k A^CS_k A_hat_l / pi` (Condon-Shortley coefficients times its
/// signed reconstruction factors, `CubemapSH::preprocessSHForShader`); the signs cancel, so
/// each value is `L'_k N_k A_hat_l / pi` with `L'` the lighting in Filament's axes
/// ([`AxisMap::Z_UP_TO_Y_UP`], `(x, y, z) -> (x, z, -y)`): the coefficient of basis
/// polynomial `k` (`1, y, z, x, yx, yz, 3z^2 - 1, zx, x^2 - y^2`) in the irradiance over
/// pi. `Irradiance_SphericalHarmonics(n')` (`light_indirect.fs`) returns `max(E/pi, 0)` at
/// the Filament direction `n'` of spharm's `n`. For 2 bands take the first 12 floats.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite coefficient, [`Error::Overflow`] for one above
/// a tenth of the largest finite value (the axis change's bound).
///
/// Accuracy: a rotation through [`rotate`](crate::rotate::by_matrix)'s closed form and one product per
/// value, a few ulp.
///
/// ```
/// // Uniform white radiance 1: the shader's constant term is 1 (E/pi = 1).
/// let mut light = [0.0f64; 27];
/// for c in 0..3 {
///     light[9 * c] = (4.0 * core::f64::consts::PI).sqrt();
/// }
/// let sh = spharm::format::to_filament(&light).unwrap();
/// assert!(sh[..3].iter().all(|v| (v - 1.0).abs() < 1e-15));
/// ```
pub fn to_filament<T: Real>(light: &[T; 27]) -> Result<[T; 27], Error> {
    check_finite(light)?;
    let mapped = remap_rgb(AxisMap::Z_UP_TO_Y_UP, light)?;
    Ok(interleave(&mapped, prescale::<T>))
}

/// Converts Filament's pre-scaled shader coefficients (27 floats, `sh[k].rgb` at
/// `3 k + rgb`, as `cmgen --sh-shader` writes them) back to planar l <= 2 RGB lighting in
/// spharm's basis and right-handed z-up frame: the inverse of [`to_filament`].
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite value, [`Error::Overflow`] when a value
/// divided by its prescale (up to 12.7 times larger) does not fit, or exceeds the axis
/// change's bound (a tenth of the largest finite value).
///
/// ```
/// let mut light = [0.0f64; 27];
/// light[9 + 7] = -0.3; // green L_21
/// let back = spharm::format::from_filament(&spharm::format::to_filament(&light).unwrap()).unwrap();
/// assert!(back.iter().zip(&light).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn from_filament<T: Real>(sh: &[T; 27]) -> Result<[T; 27], Error> {
    check_finite(sh)?;
    let planar = in_range(deinterleave(sh, prescale::<T>))?;
    remap_rgb(AxisMap::Y_UP_TO_Z_UP, &planar)
}
