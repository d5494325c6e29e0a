//! Sampled projections onto the real basis, `f_{l,m} = integral f(w) Y_{l,m}(w) dw`
//! (MATH.md (10)). Every function here OVERWRITES its output with the projection (the
//! analytic lights in [`light`](crate::light) add instead):
//!
//! - [`function`]: a callback, by a quadrature exact for the band limit;
//! - [`samples`]: weighted samples;
//! - [`equirect`], [`cubemap`]: images, each texel weighted by its exact solid angle, sums
//!   in f64;
//! - [`Accumulator`]: one sample at a time, in a caller-owned f64 state (streaming,
//!   mergeable across threads).

pub(crate) mod accumulate;
mod cubemap;
pub(crate) mod equirect;
pub(crate) mod function;
pub(crate) mod ring;
mod rows;
mod samples;
mod sink;
mod texels;

pub use accumulate::{Accumulator, Normalization, accumulator_len};
pub use cubemap::cubemap;
pub use equirect::equirect;
pub use function::function;
pub use samples::samples;

#[cfg(test)]
#[cfg(test)]
mod tests {
    use super::equirect::EquirectTexels;
    use super::texels::accumulate_texels;
    use super::*;

    /// Pixels in [-1, 1) from a fixed LCG (no external RNG in unit tests).
    fn pixels(count: usize, seed: u64) -> [f64; 4096] {
        let mut s = seed;
        let mut px = [0.0; 4096];
        for p in px.iter_mut().take(count) {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            *p = (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0;
        }
        px
    }

    /// The row form (project_equirect) against the per-pixel form (every pixel's basis
    /// times its solid angle), f64 and f32 pixels: equal to rounding, for widths and
    /// heights odd and even, 1 x 1 images, 1 to 5 channels, l up to 16 (several passes).
    #[test]
    fn row_form_equals_per_pixel_form() {
        let mut worst = 0.0f64;
        for (lmax, w, h, ch) in [
            (2, 16, 8, 3),
            (2, 1, 1, 1),
            (2, 1, 1, 3),
            (8, 1, 1, 4),
            (2, 7, 5, 3),
            (2, 2, 1, 1),
            (2, 3, 2, 4),
            (8, 13, 9, 3),
            (8, 130, 7, 1),
            (8, 67, 5, 4),
            (16, 9, 11, 3),
            (16, 70, 3, 1),
            (2, 9, 4, 2),
            (3, 11, 4, 5),
            (0, 5, 3, 2),
            (1, 6, 6, 1),
            (5, 64, 16, 3),
            // Several tiles of row pairs (and, in f32, several passes).
            (16, 24, 40, 3),
            (9, 36, 33, 1),
            (12, 8, 120, 4),
        ] {
            let n = (lmax + 1) * (lmax + 1);
            let px = pixels(w * h * ch, (lmax * 1000 + w * 10 + h) as u64);
            let px = &px[..w * h * ch];
            let mut fast = [0.0f64; 17 * 17 * 5];
            let mut slow = [0.0f64; 17 * 17 * 5];
            let (fast, slow) = (&mut fast[..n * ch], &mut slow[..n * ch]);
            equirect(lmax, w, h, px, ch, fast).unwrap();
            let source = EquirectTexels {
                pixels: px,
                width: w,
                height: h,
                channels: ch,
            };
            accumulate_texels(lmax, ch, slow, &source);
            // The scale: sum of |pixel| times its solid angle times the largest |Y_l|.
            let scale = 4.0 * core::f64::consts::PI / (w * h) as f64
                * px.iter().map(|v| v.abs()).sum::<f64>()
                * libm::sqrt((2 * lmax + 1) as f64 / (4.0 * core::f64::consts::PI));
            for (q, (a, b)) in fast.iter().zip(slow.iter()).enumerate() {
                let rel = (a - b).abs() / scale;
                worst = worst.max(rel);
                assert!(
                    rel < 1e-14,
                    "lmax {lmax} {w}x{h}x{ch} q {q}: row {a:e} per-pixel {b:e} ({rel:e} of {scale:e})"
                );
            }
            // f32 pixels: the same f64 sums, rounded once.
            let mut px32 = [0.0f32; 4096];
            for (p, &v) in px32.iter_mut().zip(px) {
                *p = v as f32;
            }
            let px32 = &px32[..w * h * ch];
            let mut fast32 = [0.0f32; 17 * 17 * 5];
            let mut slow32 = [0.0f32; 17 * 17 * 5];
            let (fast32, slow32) = (&mut fast32[..n * ch], &mut slow32[..n * ch]);
            equirect(lmax, w, h, px32, ch, fast32).unwrap();
            let source = EquirectTexels {
                pixels: px32,
                width: w,
                height: h,
                channels: ch,
            };
            accumulate_texels(lmax, ch, slow32, &source);
            for (q, (a, b)) in fast32.iter().zip(slow32.iter()).enumerate() {
                let rel = (a - b).abs() as f64 / scale;
                assert!(
                    rel < 1e-7,
                    "f32 lmax {lmax} {w}x{h}x{ch} q {q}: {a:e} vs {b:e}"
                );
            }
        }
        extern crate std;
        std::println!("worst row/per-pixel difference: {worst:e} of the scale");
    }

    /// The orbit form of the cube map projection (one basis evaluation per orbit of the
    /// sixteen symmetries about z) against the per-texel form, f64 and f32, even and odd
    /// sizes, 1 to 5 channels, several f32 passes.
    #[test]
    fn cubemap_orbits_equal_per_texel_form() {
        use super::cubemap::CubeTexels;
        let mut worst = 0.0f64;
        for (lmax, size, ch) in [
            (0, 1, 1),
            (2, 1, 3),
            (2, 2, 1),
            (3, 3, 2),
            (4, 4, 3),
            (8, 5, 1),
            (9, 6, 4),
            (12, 7, 5),
            (16, 8, 3),
        ] {
            let n = (lmax + 1) * (lmax + 1);
            let px = pixels(6 * size * size * ch, (lmax * 100 + size) as u64);
            let px = &px[..6 * size * size * ch];
            let mut fast = [0.0f64; 17 * 17 * 5];
            let mut slow = [0.0f64; 17 * 17 * 5];
            let (fast, slow) = (&mut fast[..n * ch], &mut slow[..n * ch]);
            cubemap(lmax, size, px, ch, fast).unwrap();
            let source = CubeTexels {
                faces: px,
                size,
                channels: ch,
            };
            accumulate_texels(lmax, ch, slow, &source);
            let scale = 4.0 * core::f64::consts::PI / (6 * size * size) as f64
                * px.iter().map(|v| v.abs()).sum::<f64>()
                * libm::sqrt((2 * lmax + 1) as f64 / (4.0 * core::f64::consts::PI));
            for (q, (a, b)) in fast.iter().zip(slow.iter()).enumerate() {
                let rel = (a - b).abs() / scale;
                worst = worst.max(rel);
                assert!(
                    rel < 1e-14,
                    "lmax {lmax} size {size} ch {ch} q {q}: {a:e} vs {b:e}"
                );
            }
            let mut px32 = [0.0f32; 4096];
            for (p, &v) in px32.iter_mut().zip(px) {
                *p = v as f32;
            }
            let px32 = &px32[..px.len()];
            let mut fast32 = [0.0f32; 17 * 17 * 5];
            let mut slow32 = [0.0f32; 17 * 17 * 5];
            let (fast32, slow32) = (&mut fast32[..n * ch], &mut slow32[..n * ch]);
            cubemap(lmax, size, px32, ch, fast32).unwrap();
            let source = CubeTexels {
                faces: px32,
                size,
                channels: ch,
            };
            accumulate_texels(lmax, ch, slow32, &source);
            for (q, (a, b)) in fast32.iter().zip(slow32.iter()).enumerate() {
                let rel = (a - b).abs() as f64 / scale;
                assert!(
                    rel < 1e-7,
                    "f32 lmax {lmax} size {size} ch {ch} q {q}: {a:e} vs {b:e}"
                );
            }
        }
        extern crate std;
        std::println!("worst orbit/per-texel difference: {worst:e} of the scale");
    }
}
