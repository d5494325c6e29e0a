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
pub(crate) mod cubemap;
pub(crate) mod equirect;
pub(crate) mod function;
pub(crate) mod ring;
mod rows;
pub(crate) mod samples;
mod sink;
mod texels;

pub use accumulate::{Accumulator, Normalization, accumulator_len};
pub use cubemap::cubemap;
pub use equirect::equirect;
pub use function::function;
pub use samples::samples;

#[cfg(test)]
mod tests {
    use super::equirect::EquirectTexels;
    use super::texels::accumulate_texels;
    use super::*;
    use crate::error::Error;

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
    /// sizes, 1 to 5 channels, several f32 passes, one and several blocks of orbits.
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
            // Several blocks of orbits, the last ones partial.
            (3, 17, 2),
            (2, 18, 2),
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

    /// Beyond the a-priori bound the projections check every output's terms without
    /// writing: one huge pixel (texel, sample, callback value) among moderate ones still
    /// projects, equal to the f64 projection of the same input rounded to f32; terms whose
    /// magnitudes sum beyond half of f32::MAX give Overflow with the output untouched, also
    /// when they cancel.
    #[test]
    fn huge_inputs_are_checked_before_writing() {
        let (lmax, w, h) = (8usize, 16usize, 8usize);
        let n = (lmax + 1) * (lmax + 1);
        let mut px = [0.5f32; 16 * 8];
        px[3 * w + 5] = 3e37;
        // The bound max |pixel| sqrt(4 pi (2 lmax + 1)) is beyond f32::MAX / 2.
        assert!(3e37 * libm::sqrt(4.0 * core::f64::consts::PI * 17.0) > 0.5 * f32::MAX as f64);
        let px64 = px.map(|v| v as f64);
        let mut got = [f32::NAN; 81];
        let mut want = [0.0f64; 81];
        equirect(lmax, w, h, &px, 1, &mut got).unwrap();
        equirect(lmax, w, h, &px64, 1, &mut want).unwrap();
        for (g, r) in got.iter().zip(&want) {
            assert!(((*g as f64) - r).abs() <= 1e-6 * 3e37, "{g} vs {r}");
        }
        // Cube map and samples alike.
        let mut faces = [0.25f32; 6 * 4 * 4];
        faces[2 * 16 + 7] = -3e37;
        let faces64 = faces.map(|v| v as f64);
        let mut want = [0.0f64; 81];
        cubemap(lmax, 4, &faces, 1, &mut got).unwrap();
        cubemap(lmax, 4, &faces64, 1, &mut want).unwrap();
        for (g, r) in got.iter().zip(&want) {
            assert!(((*g as f64) - r).abs() <= 1e-6 * 3e37, "{g} vs {r}");
        }
        let dirs = [
            [1.0f32, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, -1.0],
            [0.6, 0.0, 0.8],
        ];
        let values = [3e38f32, -3e38, 3e38, 2.0];
        let weights = [0.2f32, 0.2, 0.2, 1.0];
        let dirs64 = dirs.map(|d| d.map(|c| c as f64));
        let (values64, weights64) = (values.map(|v| v as f64), weights.map(|v| v as f64));
        // The bound fails, each output's terms (from the basis, not the projection) fit.
        let total: f64 = values64
            .iter()
            .zip(&weights64)
            .map(|(v, w)| (v * w).abs())
            .sum();
        assert!(total * libm::sqrt(17.0 / (4.0 * core::f64::consts::PI)) > 0.5 * f32::MAX as f64);
        let mut terms = [0.0f64; 81];
        for ((d, v), w) in dirs64.iter().zip(&values64).zip(&weights64) {
            let mut y = [0.0f64; 81];
            crate::basis::eval(lmax, *d, &mut y).unwrap();
            for (t, yk) in terms.iter_mut().zip(&y) {
                *t += (v * w * yk).abs();
            }
        }
        assert!(terms.iter().all(|&t| t <= 0.5 * f32::MAX as f64));
        samples(lmax, &dirs, &values, &weights, &mut got).unwrap();
        samples(lmax, &dirs64, &values64, &weights64, &mut want).unwrap();
        for (g, r) in got.iter().zip(&want) {
            assert!(((*g as f64) - r).abs() <= 1e-6 * 6e37, "{g} vs {r}");
        }
        // Too large: every output untouched.
        let big = [1e38f32; 16 * 8];
        let mut out = [7.0f32; 81];
        assert_eq!(
            equirect(lmax, w, h, &big, 1, &mut out),
            Err(Error::Overflow)
        );
        assert_eq!(out, [7.0; 81]);
        // Columns of alternating sign cancel in every order-0 output, but their terms do not
        // fit: Overflow too (documented).
        let mut alt = [0.0f32; 16 * 8];
        for (i, p) in alt.iter_mut().enumerate() {
            *p = if i % 2 == 0 { 1e38 } else { -1e38 };
        }
        assert_eq!(
            equirect(lmax, w, h, &alt, 1, &mut out),
            Err(Error::Overflow)
        );
        assert_eq!(out, [7.0; 81]);
        let faces = [-1e38f32; 6 * 4 * 4];
        assert_eq!(cubemap(lmax, 4, &faces, 1, &mut out), Err(Error::Overflow));
        assert_eq!(out, [7.0; 81]);
        let values = [3e38f32, 1.0, 1.0, 1.0];
        assert_eq!(
            samples(lmax, &dirs, &values, &[1.0; 4], &mut out),
            Err(Error::Overflow)
        );
        assert_eq!(out, [7.0; 81]);
        // A callback huge on the ring nearest +z only projects (f32 against f64; the bound
        // fails from lmax 22 on), huge everywhere does not.
        let (lf, nf) = (24usize, 625usize);
        let ring = |z: f32| z > 0.98;
        let pole = |d: [f32; 3]| if ring(d[2]) { 3e38f32 } else { d[0] };
        let pole64 = |d: [f64; 3]| {
            if ring(d[2] as f32) {
                3e38f64
            } else {
                d[0] as f32 as f64
            }
        };
        let mut got = [f32::NAN; 625];
        let mut want = [0.0f64; 625];
        function(lf, 12, pole, &mut got).unwrap();
        function(lf, 12, pole64, &mut want).unwrap();
        for (g, r) in got.iter().zip(&want) {
            assert!(((*g as f64) - r).abs() <= 1e-6 * 3e38, "{g} vs {r}");
        }
        let mut out = [7.0f32; 625];
        assert_eq!(
            function(lf, 12, |_: [f32; 3]| 1e38f32, &mut out[..nf]),
            Err(Error::Overflow)
        );
        assert_eq!(out, [7.0; 625]);
        let _ = n;
        // f64: a row's sums that could overflow are an error before anything is written.
        let mut out = [7.0f64; 81];
        let rows = [f64::MAX / 4.0; 16 * 8];
        assert_eq!(
            equirect(lmax, w, h, &rows, 1, &mut out),
            Err(Error::Overflow)
        );
        assert_eq!(out, [7.0; 81]);
    }
}
