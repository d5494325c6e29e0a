//! three.js' `SphericalHarmonics3`: nine RGB radiance coefficients in spharm's basis, in
//! three.js' right-handed y-up frame, reached from spharm's right-handed z-up frame by
//! [`AxisMap::Z_UP_TO_Y_UP`], `(x, y, z) -> (x, z, -y)`.

use super::{check_finite, deinterleave, interleave, remap_rgb};
use crate::error::Error;
use crate::real::Real;
use crate::rotate::AxisMap;

/// Converts planar l <= 2 RGB lighting (spharm's basis, right-handed z up) to three.js'
/// `SphericalHarmonics3` in `toArray()` / `fromArray()` order: interleaved, 27 floats
/// `coefficients[k].{x, y, z}` (= r, g, b) at `3 k + rgb`.
///
/// three.js' `getAt` evaluates `sum_k coefficients[k] N_k p_k(n')` with spharm's
/// polynomials and signs (`1, y, z, x, xy, yz, 3z^2 - 1, xz, x^2 - y^2`), so only the frame
/// changes: the coefficients are the lighting in three.js' axes
/// ([`AxisMap::Z_UP_TO_Y_UP`], `(x, y, z) -> (x, z, -y)`). `getAt(n')` then returns the
/// radiance and `getIrradianceAt(n')` the irradiance `E` (not `E/pi`) at the three.js
/// direction `n'` of spharm's `n`, to three.js' six-digit constants.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite coefficient, [`Error::Overflow`] for one above
/// a tenth of the largest finite value (the axis change's bound).
///
/// Accuracy: a rotation through [`rotate`](crate::rotate::by_matrix)'s closed form, a few ulp.
///
/// ```
/// // A red delta light from spharm's +z (up) is a light from three.js' +y.
/// let mut light = [0.0f64; 27];
/// spharm::light::directional(2, [0.0, 0.0, 1.0], 1.0, &mut light[..9]).unwrap();
/// let three = spharm::format::to_threejs(&light).unwrap();
/// let up: [f64; 9] = spharm::eval_const([0.0, 1.0, 0.0]).unwrap();
/// for k in 0..9 {
///     assert!((three[3 * k] - up[k]).abs() < 1e-15 && three[3 * k + 1] == 0.0);
/// }
/// ```
pub fn to_threejs<T: Real>(light: &[T; 27]) -> Result<[T; 27], Error> {
    check_finite(light)?;
    let mapped = remap_rgb(AxisMap::Z_UP_TO_Y_UP, light)?;
    Ok(interleave(&mapped, |_| T::ONE))
}

/// Converts three.js' `SphericalHarmonics3` (27 floats in `toArray()` order,
/// `coefficients[k].rgb` at `3 k + rgb`) back to planar l <= 2 RGB lighting in spharm's
/// basis and right-handed z-up frame: the inverse of [`to_threejs`].
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite value, [`Error::Overflow`] for one above a
/// tenth of the largest finite value (the axis change's bound).
///
/// ```
/// let mut light = [0.0f32; 27];
/// light[4] = 0.7; // red L_2-2
/// let back = spharm::format::from_threejs(&spharm::format::to_threejs(&light).unwrap()).unwrap();
/// assert!(back.iter().zip(&light).all(|(a, b)| (a - b).abs() < 1e-6));
/// ```
pub fn from_threejs<T: Real>(coefficients: &[T; 27]) -> Result<[T; 27], Error> {
    check_finite(coefficients)?;
    let planar = deinterleave(coefficients, |_| T::ONE);
    remap_rgb(AxisMap::Y_UP_TO_Z_UP, &planar)
}
