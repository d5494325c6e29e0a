//! Unity's `SphericalHarmonicsL2` (27 floats) and its seven `unity_SH*` shader constants.
//!
//! Unity's frame is left-handed with y up, reached from spharm's right-handed z-up frame by
//! [`AxisMap::Z_UP_TO_Y_UP_LEFT`], `(x, y, z) -> (x, z, y)`. `SphericalHarmonicsL2` stores
//! `sh[rgb, k] = L'_k N_k A_hat_l / pi`, with `L'` the lighting in Unity's axes: the
//! coefficients of the basis polynomials `1, y, z, x, xy, yz, 3z^2 - 1, xz, x^2 - y^2` in
//! the irradiance over pi, which `ShadeSH9` evaluates (module docs of `formats`).

use super::{FRAC_1_PI, check_finite, in_range, prescale, remap_rgb};
use crate::error::Error;
use crate::real::Real;
use crate::rotate::AxisMap;

/// Converts planar l <= 2 RGB lighting (spharm's basis, right-handed z up) to the 27 floats
/// of Unity's `SphericalHarmonicsL2`, `sh[rgb, k]` at index `9 rgb + k` (Unity's own
/// storage order, planar like spharm's).
///
/// Each value is `L'_k N_k A_hat_l / pi`: `L'` is the lighting in Unity's left-handed y-up
/// axes ([`AxisMap::Z_UP_TO_Y_UP_LEFT`], `(x, y, z) -> (x, z, y)`), `N_k` the constant of
/// basis polynomial `k` and `A_hat_l = (pi, 2 pi/3, pi/4)`, so `ShadeSH9` (and Unity's
/// packing, [`to_unity_shader`]) returns the irradiance over pi, the diffuse colour of a
/// white Lambertian surface. A uniform radiance `c` becomes `sh[rgb, 0] = c`.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite coefficient, [`Error::Overflow`] for one above
/// a tenth of the largest finite value (the axis change's bound).
///
/// Accuracy: a rotation through [`rotate`](crate::rotate::by_matrix)'s closed form and one product per
/// value, a few ulp; the inverse is [`from_unity`] (`tests/formats.rs`).
///
/// ```
/// // Uniform radiance 0.5 in every colour: L_00 = 0.5 sqrt(4 pi).
/// let mut light = [0.0f64; 27];
/// for c in 0..3 {
///     light[9 * c] = 0.5 * (4.0 * core::f64::consts::PI).sqrt();
/// }
/// let sh = spharm::format::to_unity(&light).unwrap();
/// assert!((sh[0] - 0.5).abs() < 1e-15 && (sh[9] - 0.5).abs() < 1e-15);
/// assert!(sh[1..9].iter().all(|v| v.abs() < 1e-15));
/// ```
pub fn to_unity<T: Real>(light: &[T; 27]) -> Result<[T; 27], Error> {
    check_finite(light)?;
    let mapped = remap_rgb(AxisMap::Z_UP_TO_Y_UP_LEFT, light)?;
    Ok(core::array::from_fn(|i| mapped[i] * prescale::<T>(i)))
}

/// Converts Unity's `SphericalHarmonicsL2` (27 floats, `sh[rgb, k]` at `9 rgb + k`) back to
/// planar l <= 2 RGB lighting in spharm's basis and right-handed z-up frame: the inverse of
/// [`to_unity`].
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite value, [`Error::Overflow`] when a value
/// divided by its prescale (up to 12.7 times larger) does not fit, or exceeds the axis
/// change's bound (a tenth of the largest finite value).
///
/// ```
/// let mut light = [0.0f32; 27];
/// light[9 + 3] = 1.0; // green L_11
/// let back = spharm::format::from_unity(&spharm::format::to_unity(&light).unwrap()).unwrap();
/// assert!(back.iter().zip(&light).all(|(a, b)| (a - b).abs() < 1e-6));
/// ```
pub fn from_unity<T: Real>(sh: &[T; 27]) -> Result<[T; 27], Error> {
    check_finite(sh)?;
    let unscaled = in_range(core::array::from_fn(|i| sh[i] / prescale::<T>(i)))?;
    remap_rgb(AxisMap::Z_UP_TO_Y_UP_LEFT.inverse(), &unscaled)
}

/// Converts planar l <= 2 RGB lighting (spharm's basis, right-handed z up) to Unity's seven
/// shader constants `[unity_SHAr, unity_SHAg, unity_SHAb, unity_SHBr, unity_SHBg,
/// unity_SHBb, unity_SHC]` as `ShadeSH9` (`UnityCG.cginc`) consumes them.
///
/// With `sh` = [`to_unity`]`(light)` these are Unity's own packing (SRP's
/// `SphericalHarmonicMath.PackCoefficients`): `SHA_c = (sh3, sh1, sh2, sh0 - sh6)`,
/// `SHB_c = (sh4, sh5, 3 sh6, sh7)`, `SHC = (sh8_r, sh8_g, sh8_b, 1)`, and `ShadeSH9` at a
/// unit world normal `n'` (Unity's axes) computes
/// `dot(SHA_c, (n', 1)) + dot(SHB_c, n'.xyzz * n'.yzzx) + SHC[c] (n'.x^2 - n'.y^2)`, the
/// irradiance over pi. This is [`pack_vec4x7`](crate::format::pack_vec4x7) (the same layout, which
/// returns `E`) of the lighting in Unity's axes divided by pi, with `SHC.w = 1` as Unity
/// writes it (`ShadeSH9` never reads it). In memory: 28 contiguous `T`.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite coefficient, [`Error::Overflow`] as
/// [`to_unity`] or when a packed constant does not fit.
///
/// ```
/// // A white sky of radiance 1: ShadeSH9 returns 1 (E = pi) at every normal.
/// let mut light = [0.0f64; 27];
/// for c in 0..3 {
///     light[9 * c] = (4.0 * core::f64::consts::PI).sqrt();
/// }
/// let consts = spharm::format::to_unity_shader(&light).unwrap();
/// assert!((consts[0][3] - 1.0).abs() < 1e-15 && consts[6][3] == 1.0);
/// ```
pub fn to_unity_shader<T: Real>(light: &[T; 27]) -> Result<[[T; 4]; 7], Error> {
    check_finite(light)?;
    let inv_pi = T::from_f64(FRAC_1_PI);
    let mapped = remap_rgb(AxisMap::Z_UP_TO_Y_UP_LEFT, light)?.map(|v| v * inv_pi);
    let mut packed = super::shader::pack_vec4x7(&mapped);
    packed[6][3] = T::ONE;
    crate::range::check(packed.as_flattened())?;
    Ok(packed)
}

/// Converts Unity's seven shader constants (`unity_SHAr .. unity_SHC`, as
/// [`to_unity_shader`] writes them) back to planar l <= 2 RGB lighting in spharm's basis
/// and right-handed z-up frame. `SHC.w` is ignored, as `ShadeSH9` ignores it.
///
/// Unpacks Unity's `SphericalHarmonicsL2` (`sh6 = SHB.z / 3`, `sh0 = SHA.w + sh6`, the
/// rest copied) and applies [`from_unity`].
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite value among the 27 that are read,
/// [`Error::Overflow`] when the unpacked coefficients (`SHA.w + SHB.z / 3`) or their
/// conversion ([`from_unity`]) do not fit.
///
/// ```
/// let mut light = [0.0f64; 27];
/// light[18 + 6] = 2.0; // blue L_20
/// let back = spharm::format::from_unity_shader(&spharm::format::to_unity_shader(&light).unwrap()).unwrap();
/// assert!(back.iter().zip(&light).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn from_unity_shader<T: Real>(packed: &[[T; 4]; 7]) -> Result<[T; 27], Error> {
    let [_, _, _, _, _, _, c] = packed;
    if !packed[..6]
        .iter()
        .flatten()
        .chain(&c[..3])
        .all(|v| v.is_finite())
    {
        return Err(Error::NonFinite);
    }
    let three = T::from_f64(3.0);
    let mut sh = [T::ZERO; 27];
    for (ch, s) in sh.chunks_exact_mut(9).enumerate() {
        let a = packed[ch];
        let b = packed[3 + ch];
        let s6 = b[2] / three;
        s.copy_from_slice(&[a[3] + s6, a[1], a[2], a[0], b[0], b[1], s6, b[3], c[ch]]);
    }
    from_unity(&in_range(sh)?)
}
