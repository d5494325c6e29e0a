//! Equirectangular images in the C ABI's convention: pixels row-major with interleaved
//! channels; row 0 at `t = 0` (+z); pixel `(i, j)` covers `p` in
//! `[-pi + 2 pi i/W, -pi + 2 pi (i+1)/W]` and `t` in `[pi j/H, pi (j+1)/H]`. Each pixel is
//! sampled at its centre and weighted by its exact solid angle
//! `(2 pi / W) (cos t_j - cos t_{j+1})`, so the weights sum to `4 pi` exactly (up to
//! rounding) and a constant image projects exactly; sums are accumulated in f64.

use super::rows;
use super::sink;
#[cfg(test)]
use super::texels::{TexelSource, nonzero};
use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;

/// Projects an equirectangular image onto bands `0..=lmax`, one coefficient vector per
/// channel: `out[c * (lmax+1)^2 + k] = sum over pixels of pixel_c * Y_k(centre) * solid
/// angle` (the module docs give the pixel convention).
///
/// Computed by rows (the grid is separable): each row's Fourier sums
/// `sum_i pixel_c(i) (cos m p_i, sin m p_i)`, `m = 0..=lmax`, are the only per-pixel work
/// (about `lmax + 1` f64 multiply-adds per pixel and channel, four columns folded into one
/// by the symmetries `p -> -p` and `p -> p + pi` when the width is divisible by 4, two
/// otherwise), then one Legendre column per order and pair of mirror rows spreads them over
/// the bands. Sums are accumulated in f64 whatever `T` is, in `out` itself: f64 outputs in
/// their own slots in one sweep of the image (rows in tiles of 16, the orders 4 at a time),
/// f32 outputs as pairs of f32 (about 48 significant bits) in a few sweeps
/// (`project::sink`). Cost: `O(W H channels lmax + H channels lmax^2)` (measured on a shared
/// x86-64 machine under load, 1024 x 512 x 3: 9 ms at `lmax = 8`; at `lmax = 64` 55 ms in
/// f64 and 75 ms in f32). Every pixel is checked finite first. Accuracy: exact (to rounding)
/// for the pixel-centre rule, equal to the pixel-by-pixel sum to about 2e-15 of
/// `sum |pixel| * solid angle * max |Y_l|`; for a band-limited function the rule's error
/// falls like `1/H^2`.
///
/// # Errors
/// Nothing is written on error. [`Error::BadImage`] for a zero width, height or channel
/// count, or a pixel count that overflows; [`Error::BufferTooSmall`] when `pixels` holds
/// fewer than `width * height * channels` values or `out` fewer than
/// `channels * (lmax+1)^2`; [`Error::NonFinite`] for a NaN or infinite pixel;
/// [`Error::LmaxTooLarge`]; [`Error::Overflow`] when finite pixels give a coefficient beyond
/// the type's range: when `max |pixel| sqrt(4 pi (2 lmax + 1))` exceeds half the largest
/// finite value, the image is swept once more per window of 64 outputs without writing, and
/// the error is returned when the terms of some output sum in magnitude beyond half the
/// largest finite value (a coefficient that fits only by cancellation included); also, in
/// f64, when `2 width max |pixel|` exceeds half the largest double (a row's sums could
/// overflow).
///
/// ```
/// // A constant image of value 1: only L_00 = sqrt(4 pi) survives.
/// let pixels = [1.0f32; 8 * 4];
/// let mut out = [0.0f32; 4];
/// spharm::project::equirect(1, 8, 4, &pixels, 1, &mut out).unwrap();
/// assert!((out[0] - (4.0 * core::f32::consts::PI).sqrt()).abs() < 1e-5);
/// assert!(out[1..].iter().all(|v| v.abs() < 1e-6));
/// ```
pub fn equirect<T: Real>(
    lmax: usize,
    width: usize,
    height: usize,
    pixels: &[T],
    channels: usize,
    out: &mut [T],
) -> Result<(), Error> {
    // Every check project_equirect_into makes, in its order, before `out` is asked for.
    let (_, outputs) = equirect_geometry(lmax, width, height, pixels, channels)?;
    let got = out.len();
    if got < outputs {
        return Err(Error::BufferTooSmall {
            needed: outputs,
            got,
        });
    }
    equirect_into(lmax, width, height, pixels, channels, |k| {
        prefix_mut(out, k)
    })
}

/// The checks of [`equirect`] before the output's: the image's pixels, checked for
/// count (not yet for finiteness), and the output count.
fn equirect_geometry<T>(
    lmax: usize,
    width: usize,
    height: usize,
    pixels: &[T],
    channels: usize,
) -> Result<(&[T], usize), Error> {
    let n = checked_count(lmax)?;
    if width == 0 || height == 0 || channels == 0 {
        return Err(Error::BadImage);
    }
    let count = width
        .checked_mul(height)
        .and_then(|p| p.checked_mul(channels))
        .ok_or(Error::BadImage)?;
    let outputs = n.checked_mul(channels).ok_or(Error::LmaxTooLarge)?;
    Ok((prefix(pixels, count)?, outputs))
}

/// [`equirect`] with the output obtained only once the projection is known to
/// succeed: `out(channels * (lmax+1)^2)` is called once, after every pixel was checked
/// finite and every output known to stay in range, and its slice is written in full. This
/// is how the C ABI keeps a caller's buffer untouched on error.
///
/// # Errors
/// As [`equirect`], and whatever `out` returns.
#[doc(hidden)]
pub fn equirect_into<'a, T: Real>(
    lmax: usize,
    width: usize,
    height: usize,
    pixels: &[T],
    channels: usize,
    out: impl FnOnce(usize) -> Result<&'a mut [T], Error>,
) -> Result<(), Error> {
    let (pixels, outputs) = equirect_geometry(lmax, width, height, pixels, channels)?;
    if !pixels.iter().all(|p| p.is_finite()) {
        return Err(Error::NonFinite);
    }
    let mut image = rows::Image {
        pixels,
        width,
        height,
        channels,
    };
    // A row's Fourier sums reach width max |pixel|, a pair of rows' sum and difference
    // twice; the solid angles sum to 4 pi, so with max |Y| this bounds every output's terms.
    let big = crate::range::max_abs(pixels);
    if !crate::range::fits::<f64>(2.0 * width as f64 * big) {
        return Err(Error::Overflow);
    }
    let bound = big * 4.0 * core::f64::consts::PI * crate::range::basis_bound(lmax);
    if !crate::range::fits::<T>(bound) && !sink::in_range::<T>(lmax, channels, &mut image) {
        return Err(Error::Overflow);
    }
    let out = prefix_mut(out(outputs)?, outputs)?;
    sink::run(lmax, channels, out, &mut image);
    Ok(())
}

/// The pixels of an equirectangular image as texels (centre direction, exact solid angle):
/// the per-pixel form of the projection, which the row form must reproduce (tests).
#[cfg(test)]
pub(super) struct EquirectTexels<'a, T> {
    pub(super) pixels: &'a [T],
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) channels: usize,
}

#[cfg(test)]
impl<T: Real> TexelSource<T> for EquirectTexels<'_, T> {
    fn for_each_texel(&self, sink: &mut impl FnMut([f64; 3], f64, &[T])) {
        let pi = core::f64::consts::PI;
        let dphi = 2.0 * pi / self.width as f64;
        let dtheta = pi / self.height as f64;
        // e^(i dphi), to step the azimuth along a row without a sincos per pixel.
        let (step_s, step_c) = libm::sincos(dphi);
        let row_len = nonzero(self.width * self.channels);
        for (j, row) in self.pixels.chunks_exact(row_len).enumerate() {
            let theta = dtheta * (j as f64 + 0.5);
            let (st, ct) = libm::sincos(theta);
            // cos t_j - cos t_{j+1} = 2 sin(t_centre) sin(dt/2), without cancellation.
            let weight = dphi * 2.0 * st * libm::sin(0.5 * dtheta);
            let (mut sp, mut cp) = libm::sincos(-pi + 0.5 * dphi);
            for px in row.chunks_exact(nonzero(self.channels)) {
                sink([st * cp, st * sp, ct], weight, px);
                (sp, cp) = (sp * step_c + cp * step_s, cp * step_c - sp * step_s);
            }
        }
    }
}
