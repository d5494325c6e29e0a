//! The dominant directional light of an environment (Sloan, "Stupid Spherical Harmonics
//! (SH) Tricks", GDC 2008, section "Extracting a dominant light").

use crate::basis::recurrence::real_basis_with;
use crate::error::{Error, prefix};
use crate::index::checked_count;
use crate::real::Real;

/// Rec. 709 / sRGB luminance weights `(0.2126, 0.7152, 0.0722)` for the RGB channels, the
/// usual choice for the luminance-weighted direction of [`dominant_light`] and
/// [`zh3_fit_rgb`](crate::reconstruct::zh3_fit_rgb).
pub const REC709_LUMA: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// A directional light: unit direction (towards the light) and intensity per channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DominantLight<T> {
    /// Unit direction towards the light.
    pub dir: [T; 3],
    /// Intensity per channel (R, G, B) of a delta light from `dir`, in the units of the
    /// coefficients (a delta light of intensity `I` has `L_{l,m} = I Y_{l,m}(dir)`).
    pub color: [T; 3],
}

/// The dominant directional light of RGB lighting `light` (planar: R's `(lmax+1)^2`
/// coefficients, then G's, then B's, ACN order, as [`irradiance_l2_rgb`] for lmax = 2).
///
/// - **Direction** (Sloan 2008): the band-1 coefficients weighted by `weights` (for example
///   [`REC709_LUMA`]): `d = normalize(sum_c w_c (L_{c;1,1}, L_{c;1,-1}, L_{c;1,0}))` (x, y, z:
///   spharm's real basis has no Condon-Shortley phase, so no sign flips).
/// - **Colour**: per channel, the intensity `I_c` of the delta light from `d` that best fits
///   the coefficients of bands `0..=lmax` in the least-squares sense,
///   `min ||L_c - I_c Y(d)||^2`, so `I_c = L_c . Y(d) / (Y(d) . Y(d))` with
///   `Y(d) . Y(d) = (lmax+1)^2 / (4 pi)` (Unsold). By Parseval this is also the best fit of
///   the band-limited radiance over the sphere.
///
/// For a single delta light of colour `(r, g, b)` from `w` it returns `w` and `(r, g, b)` to
/// rounding. Ambient light (constant radiance `a` per channel, `L_{0,0} = a sqrt(4 pi)`)
/// does not move the direction but leaks into the colour: `I_c` grows by
/// `4 pi a_c / (lmax+1)^2` (`4 pi a / 9` at lmax = 2); subtract an ambient estimate first
/// if that is unwanted. Cost: one basis evaluation of order `lmax` and `3 (lmax+1)^2`
/// multiply-adds; computed in f64.
///
/// # Errors
/// [`Error::Domain`] for `lmax = 0` (no band 1), [`Error::LmaxTooLarge`],
/// [`Error::BufferTooSmall`] when `light` is shorter than `3 (lmax+1)^2`,
/// [`Error::NonFinite`] for a non-finite coefficient or weight, [`Error::ZeroVector`] when
/// the weighted band 1 is zero (no direction), [`Error::Overflow`] when the weighted band 1
/// or a colour does not fit the type.
///
/// ```
/// // A light of colour (1, 0.5, 0.25) from +y:
/// let mut light = [0.0f64; 27];
/// for (c, i) in [1.0, 0.5, 0.25].into_iter().enumerate() {
///     spharm::light::directional(2, [0.0, 1.0, 0.0], i, &mut light[9 * c..9 * c + 9]).unwrap();
/// }
/// let d = spharm::reconstruct::dominant_light(2, &light, spharm::reconstruct::REC709_LUMA).unwrap();
/// assert!((d.dir[1] - 1.0).abs() < 1e-15 && (d.color[1] - 0.5).abs() < 1e-15);
/// ```
///
/// [`irradiance_l2_rgb`]: crate::irradiance_l2_rgb
/// [`Error::Domain`]: crate::Error::Domain
/// [`Error::LmaxTooLarge`]: crate::Error::LmaxTooLarge
/// [`Error::BufferTooSmall`]: crate::Error::BufferTooSmall
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::ZeroVector`]: crate::Error::ZeroVector
pub fn dominant_light<T: Real>(
    lmax: usize,
    light: &[T],
    weights: [f64; 3],
) -> Result<DominantLight<T>, Error> {
    let n = checked_count(lmax)?;
    let needed = n.checked_mul(3).ok_or(Error::LmaxTooLarge)?;
    let light = prefix(light, needed)?;
    if lmax == 0 {
        return Err(Error::Domain);
    }
    if !light.iter().all(|c| c.is_finite()) || !weights.iter().all(|w| w.is_finite()) {
        return Err(Error::NonFinite);
    }
    let mut v = [0.0f64; 3];
    for (ch, &w) in light.chunks_exact(n.max(1)).zip(&weights) {
        let g = |k: usize| ch.get(k).map_or(0.0, |c| c.to_f64());
        v[0] += w * g(3);
        v[1] += w * g(1);
        v[2] += w * g(2);
    }
    // Finite inputs whose weighted sum overflows f64 have no direction in range.
    crate::range::check(&v)?;
    let dir = crate::basis::normalize(v)?;
    let mut dots = [0.0f64; 3];
    real_basis_with(lmax, dir, |_, k, y| {
        for (d, ch) in dots.iter_mut().zip(light.chunks_exact(n.max(1))) {
            if let Some(c) = ch.get(k) {
                *d += c.to_f64() * y;
            }
        }
    });
    let norm2 = ((lmax + 1) * (lmax + 1)) as f64 / (4.0 * core::f64::consts::PI);
    let color = dots.map(|d| T::from_f64(d / norm2));
    crate::range::check(&color)?;
    Ok(DominantLight {
        dir: dir.map(T::from_f64),
        color,
    })
}
