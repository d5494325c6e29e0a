//! Projections: analytic lights, quadrature of callbacks, sample sets, cube maps.
mod support;

use std::f64::consts::PI;
use support::{Rng, band_norm, gauss_legendre};

fn eval_fn(c: &[f64], lmax: usize, d: [f64; 3]) -> f64 {
    let mut y = vec![0.0; c.len()];
    spharm::eval(lmax, d, &mut y).unwrap();
    c.iter().zip(&y).map(|(a, b)| a * b).sum()
}

fn random_coeffs(rng: &mut Rng, lmax: usize) -> Vec<f64> {
    (0..(lmax + 1) * (lmax + 1))
        .map(|_| rng.range(-1.0, 1.0))
        .collect()
}

// A callback projection of a band-limited function returns its coefficients to 1e-12.
#[test]
fn quadrature_projection_is_exact_for_band_limited_functions() {
    let mut rng = Rng::new(21);
    for lmax in [0, 2, 5, 16] {
        let c = random_coeffs(&mut rng, lmax);
        let mut out = vec![0.0; c.len()];
        spharm::project::function(lmax, lmax + 1, |d: [f64; 3]| eval_fn(&c, lmax, d), &mut out)
            .unwrap();
        for k in 0..c.len() {
            assert_close!(out[k], c[k], 1e-12, "lmax {lmax} k {k}");
        }
    }
}

// Weighted samples at the quadrature points reproduce the quadrature projection.
// Every value is checked once before the rings are summed, which calls the callback again.
// One whose values grow after the check gives Overflow, never infinities.
#[test]
fn quadrature_projection_callback_growing_after_the_check_is_an_overflow() {
    fn case<T: spharm::Real>(big: T) {
        let (lmax, nodes) = (16, 1);
        let per_pass = 2 * nodes * nodes;
        let mut calls = 0;
        let mut out = vec![T::ZERO; (lmax + 1) * (lmax + 1)];
        let r = spharm::project::function(
            lmax,
            nodes,
            |_d: [T; 3]| {
                calls += 1;
                if calls <= per_pass { T::ONE } else { big }
            },
            &mut out,
        );
        assert_eq!(r, Err(spharm::Error::Overflow));
        assert!(calls > per_pass, "{calls} calls");
    }
    case(f32::MAX);
    case(f64::MAX);
}

#[test]
fn sample_projection_matches_quadrature() {
    let mut rng = Rng::new(22);
    let lmax = 4;
    let c = random_coeffs(&mut rng, lmax);
    let (mut dirs, mut values, mut weights) = (vec![], vec![], vec![]);
    let nodes = 6;
    for (z, wz) in gauss_legendre(nodes) {
        let s = (1.0 - z * z).sqrt();
        for j in 0..2 * nodes {
            let p = PI * j as f64 / nodes as f64;
            let d = [s * p.cos(), s * p.sin(), z];
            dirs.push(d);
            values.push(eval_fn(&c, lmax, d));
            weights.push(wz * PI / nodes as f64);
        }
    }
    let mut out = vec![0.0; c.len()];
    spharm::project::samples(lmax, &dirs, &values, &weights, &mut out).unwrap();
    for k in 0..c.len() {
        assert_close!(out[k], c[k], 1e-12, "k {k}");
    }
    // an invalid sample is an error and nothing is written
    dirs[3] = [0.0, 0.0, 0.0];
    let mut untouched = vec![7.0; c.len()];
    assert!(spharm::project::samples(lmax, &dirs, &values, &weights, &mut untouched).is_err());
    assert!(untouched.iter().all(|&v| v == 7.0));
}

// Cube map of a band-limited function: coefficients back to 1e-4 (6 x 128^2 texels).
#[test]
fn cubemap_projection_recovers_band_limited_function() {
    let mut rng = Rng::new(23);
    let lmax = 4;
    let c = random_coeffs(&mut rng, lmax);
    let size = 128;
    let mut faces = vec![0.0f32; 6 * size * size];
    // Independent texel directions: written out per face from the OpenGL table.
    let dir = |face: usize, u: f64, v: f64| -> [f64; 3] {
        match face {
            0 => [1.0, -v, -u],
            1 => [-1.0, -v, u],
            2 => [u, 1.0, v],
            3 => [u, -1.0, -v],
            4 => [u, -v, 1.0],
            _ => [-u, -v, -1.0],
        }
    };
    for face in 0..6 {
        for j in 0..size {
            for i in 0..size {
                let u = 2.0 * (i as f64 + 0.5) / size as f64 - 1.0;
                let v = 2.0 * (j as f64 + 0.5) / size as f64 - 1.0;
                faces[(face * size + j) * size + i] = eval_fn(&c, lmax, dir(face, u, v)) as f32;
            }
        }
    }
    let mut out = vec![0.0f32; c.len()];
    spharm::project::cubemap(lmax, size, &faces, 1, &mut out).unwrap();
    let norm: f64 = c.iter().map(|v| v * v).sum::<f64>().sqrt();
    for k in 0..c.len() {
        assert_close!(out[k], c[k], 1e-4 * norm, "k {k}");
    }
}

// Texel solid angles sum to 4 pi: a constant cube map projects to L00 = sqrt(4 pi) exactly.
#[test]
fn cubemap_solid_angles_sum_to_four_pi() {
    for size in [1, 3, 16] {
        let faces = vec![1.0f64; 6 * size * size];
        let mut out = [0.0; 9];
        spharm::project::cubemap(2, size, &faces, 1, &mut out).unwrap();
        assert_close!(out[0], (4.0 * PI).sqrt(), 1e-13, "size {size}");
        for (k, &v) in out.iter().enumerate().skip(1) {
            assert_close!(v, 0.0, 1e-13, "size {size} k {k}");
        }
    }
}

// Hemisphere: L_00 = (sky + ground) 2 pi Y00, L_1 along up = (sky - ground) pi sqrt(3/(4 pi)).
#[test]
fn hemisphere_low_order_coefficients() {
    let mut c = vec![0.0; 9];
    spharm::light::hemisphere(2, [0.0, 0.0, 2.0], 3.0, 1.0, &mut c).unwrap();
    assert_close!(c[0], 4.0 * 2.0 * PI * band_norm(0), 1e-14, "L00");
    assert_close!(c[2], 2.0 * PI * band_norm(1), 1e-14, "L10");
    for k in [1, 3, 4, 5, 6, 7, 8] {
        assert_close!(c[k], 0.0, 1e-15, "k {k}"); // even bands >= 2 of a step vanish
    }
}

// A cone's L00 is its power times Y00; a narrow cone tends to a delta light of the same
// power; a cone of half-angle pi is ambient; a sphere light is the cone it subtends.
#[test]
fn cone_and_sphere_lights() {
    let d = [0.3, -0.5, 0.8];
    let lmax = 6;
    let n = (lmax + 1) * (lmax + 1);
    let alpha: f64 = 0.3;
    let mut cone = vec![0.0; n];
    spharm::light::cone(lmax, d, alpha, 2.0, &mut cone).unwrap();
    let power = 2.0 * 2.0 * PI * (1.0 - alpha.cos());
    assert_close!(cone[0], power * band_norm(0), 1e-14, "L00");

    let tiny = 1e-3;
    let mut narrow = vec![0.0; n];
    spharm::light::cone(lmax, d, tiny, 1.0, &mut narrow).unwrap();
    let mut delta = vec![0.0; n];
    spharm::light::directional(lmax, d, 2.0 * PI * (1.0 - tiny.cos()), &mut delta).unwrap();
    for k in 0..n {
        assert_close!(narrow[k], delta[k], 1e-8, "k {k}");
    }

    let mut sphere = vec![0.0; n];
    spharm::light::sphere(lmax, d, 10.0 * alpha.sin(), 10.0, 2.0, &mut sphere).unwrap();
    for k in 0..n {
        assert_close!(sphere[k], cone[k], 1e-13, "k {k}");
    }
    assert_eq!(
        spharm::light::sphere(lmax, d, 2.0, 1.0, 1.0, &mut sphere),
        Err(spharm::Error::Domain)
    );
    assert_eq!(
        spharm::light::cone(lmax, d, 0.0, 1.0, &mut sphere),
        Err(spharm::Error::Domain)
    );
}

// Cones against brute-force quadrature of the indicator function at many nodes (the kink
// makes it converge slowly, so the tolerance is loose).
#[test]
fn cone_against_quadrature_of_its_indicator() {
    let d = [0.0, 0.6, 0.8];
    let alpha: f64 = 0.7;
    let mut cone = vec![0.0; 16];
    spharm::light::cone(3, d, alpha, 1.0, &mut cone).unwrap();
    let mut quad = vec![0.0; 16];
    let inside = |w: [f64; 3]| {
        if w[0] * d[0] + w[1] * d[1] + w[2] * d[2] > alpha.cos() {
            1.0
        } else {
            0.0
        }
    };
    spharm::project::function(3, 400, inside, &mut quad).unwrap();
    for k in 0..16 {
        assert_close!(cone[k], quad[k], 2e-3, "k {k}");
    }
}

// ---------------------------------------------------------------------------------------
// Equirect projection: spharm computes it by rows (per-row Fourier sums, one basis
// evaluation per row). These tests hold it to the documented pixel-centre rule computed
// independently: by mpmath (tests/data/generate_equirect.py) and pixel by pixel here.

/// The equirect test images of tests/data/equirect.txt: pixels `f_c(i, j) = (((7 i + 13 j +
/// 5 c + 3) mod 17) - 8) / 8` (exact in f32), with their mpmath projections.
/// `((width, height, channels, lmax), projection)`.
type EquirectCase = ((usize, usize, usize, usize), Vec<f64>);

fn equirect_reference() -> Vec<EquirectCase> {
    let text = include_str!("data/equirect.txt");
    let mut images: Vec<EquirectCase> = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f[0] == "image" {
            let v: Vec<usize> = f[1..].iter().map(|s| s.parse().unwrap()).collect();
            images.push(((v[0], v[1], v[2], v[3]), Vec::new()));
        } else {
            let (q, v): (usize, f64) = (f[0].parse().unwrap(), f[1].parse().unwrap());
            let values = &mut images.last_mut().unwrap().1;
            assert_eq!(q, values.len());
            values.push(v);
        }
    }
    images
}

fn reference_pixels(w: usize, h: usize, ch: usize) -> Vec<f64> {
    let mut px = Vec::with_capacity(w * h * ch);
    for j in 0..h {
        for i in 0..w {
            for c in 0..ch {
                px.push((((7 * i + 13 * j + 5 * c + 3) % 17) as f64 - 8.0) / 8.0);
            }
        }
    }
    px
}

/// The size of a projection's rounding: sum of |pixel| * solid angle * the largest |Y_l|.
fn equirect_scale(px: &[f64], w: usize, h: usize, lmax: usize) -> f64 {
    4.0 * PI / (w * h) as f64 * px.iter().map(|v| v.abs()).sum::<f64>() * band_norm(lmax)
}

// The projection equals mpmath's 40-digit evaluation of the same pixel-centre rule with the
// exact pixel solid angles, for odd and even sizes, 1 x 1 images and 1 to 4 channels: to
// 1e-14 of the scale in f64, to f32 rounding in f32 (the sums are f64 either way).
#[test]
fn equirect_matches_mpmath_quadrature() {
    let images = equirect_reference();
    assert_eq!(images.len(), 8);
    let mut worst = 0.0f64;
    for ((w, h, ch, lmax), want) in images {
        let px = reference_pixels(w, h, ch);
        let scale = equirect_scale(&px, w, h, lmax);
        let mut got = vec![f64::NAN; want.len()];
        spharm::project::equirect(lmax, w, h, &px, ch, &mut got).unwrap();
        let px32: Vec<f32> = px.iter().map(|&v| v as f32).collect();
        let mut got32 = vec![f32::NAN; want.len()];
        spharm::project::equirect(lmax, w, h, &px32, ch, &mut got32).unwrap();
        for (q, ((&g, &g32), &v)) in got.iter().zip(&got32).zip(&want).enumerate() {
            worst = worst.max((g - v).abs() / scale);
            assert_close!(g, v, 1e-14 * scale, "{w}x{h}x{ch} lmax {lmax} q {q}");
            assert_close!(
                g32,
                v,
                6e-8 * v.abs() + 1e-14 * scale,
                "f32 {w}x{h}x{ch} q {q}"
            );
        }
    }
    eprintln!("equirect vs mpmath: max |diff| = {worst:e} of the scale");
}

// The row form against a pixel-by-pixel sum written out here (each pixel's direction from
// std's sin/cos, its basis from spharm::eval, its exact solid angle): equal to rounding at
// l = 2, 8 and 16 (16: several passes of accumulators), for odd and even sizes, 1 x 1, and
// 1 to 5 channels.
#[test]
fn equirect_matches_pixel_by_pixel_sum() {
    let mut rng = Rng::new(31);
    let mut worst = 0.0f64;
    for (lmax, w, h, ch) in [
        (2, 512, 4, 3),
        (2, 1, 1, 3),
        (2, 33, 17, 1),
        (2, 6, 5, 4),
        (8, 1, 1, 1),
        (8, 65, 9, 3),
        (8, 20, 7, 4),
        (8, 7, 3, 2),
        (16, 40, 11, 3),
        (16, 9, 5, 1),
        (16, 3, 2, 5),
    ] {
        let n = (lmax + 1) * (lmax + 1);
        let px: Vec<f64> = (0..w * h * ch).map(|_| rng.range(-1.0, 2.0)).collect();
        let mut want = vec![0.0f64; n * ch];
        let mut y = vec![0.0f64; n];
        let (dp, dt) = (2.0 * PI / w as f64, PI / h as f64);
        for j in 0..h {
            let t = dt * (j as f64 + 0.5);
            let weight = dp * 2.0 * t.sin() * (0.5 * dt).sin();
            for i in 0..w {
                let p = -PI + dp * (i as f64 + 0.5);
                spharm::eval(
                    lmax,
                    [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()],
                    &mut y,
                )
                .unwrap();
                for c in 0..ch {
                    let f = px[(j * w + i) * ch + c] * weight;
                    for (o, yk) in want[c * n..(c + 1) * n].iter_mut().zip(&y) {
                        *o += f * yk;
                    }
                }
            }
        }
        let mut got = vec![f64::NAN; n * ch];
        spharm::project::equirect(lmax, w, h, &px, ch, &mut got).unwrap();
        let scale = equirect_scale(&px, w, h, lmax);
        for (q, (&g, &v)) in got.iter().zip(&want).enumerate() {
            worst = worst.max((g - v).abs() / scale);
            assert_close!(g, v, 1e-14 * scale, "lmax {lmax} {w}x{h}x{ch} q {q}");
        }
    }
    eprintln!("equirect row form vs pixel by pixel: max |diff| = {worst:e} of the scale");
}

// A NaN or infinite pixel anywhere (left or right half, the middle column of an odd width,
// any channel, +inf and -inf in mirrored columns) is an error, and nothing is written; huge
// finite f64 pixels whose sums overflow are not.
#[test]
fn equirect_non_finite_pixels_are_errors_anywhere() {
    for (lmax, w, h, ch) in [
        (2, 7, 5, 3),
        (2, 8, 4, 1),
        (2, 1, 1, 1),
        (1, 9, 2, 4),
        (16, 5, 3, 3),
    ] {
        let n = (lmax + 1) * (lmax + 1) * ch;
        let px = reference_pixels(w, h, ch);
        for idx in 0..px.len() {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut p = px.clone();
                p[idx] = bad;
                let mut out = vec![7.0f64; n];
                assert_eq!(
                    spharm::project::equirect(lmax, w, h, &p, ch, &mut out),
                    Err(spharm::Error::NonFinite),
                    "{w}x{h}x{ch} pixel value {idx} = {bad}"
                );
                assert!(out.iter().all(|&v| v == 7.0));
                let p32: Vec<f32> = p.iter().map(|&v| v as f32).collect();
                let mut out32 = vec![7.0f32; n];
                assert_eq!(
                    spharm::project::equirect(lmax, w, h, &p32, ch, &mut out32),
                    Err(spharm::Error::NonFinite)
                );
                assert!(out32.iter().all(|&v| v == 7.0));
            }
        }
        // +inf and -inf in mirrored columns of the same row and channel.
        let mut p = px.clone();
        p[0] = f64::INFINITY;
        p[(w - 1) * ch] = f64::NEG_INFINITY;
        let mut out = vec![7.0f64; n];
        assert_eq!(
            spharm::project::equirect(lmax, w, h, &p, ch, &mut out),
            Err(spharm::Error::NonFinite)
        );
    }
    // Finite pixels whose sums overflow (L_00 = 1.5e308 sqrt(4 pi) does not fit) are not
    // non-finite pixels: Overflow, with nothing written.
    let huge = vec![1.5e308f64; 4 * 2];
    let mut out = [0.0f64; 9];
    assert_eq!(
        spharm::project::equirect(2, 4, 2, &huge, 1, &mut out),
        Err(spharm::Error::Overflow)
    );
    assert_eq!(out, [0.0; 9]);
}

// The cube map projection (texel geometry shared by the six faces) against a texel-by-texel
// sum written out here from the documented layout: OpenGL face directions, the exact texel
// solid angle F(u1,v1) - F(u0,v1) - F(u1,v0) + F(u0,v0), F = atan2(uv, sqrt(u^2+v^2+1)).
#[test]
fn cubemap_matches_texel_by_texel_sum() {
    let mut rng = Rng::new(37);
    let mut worst = 0.0f64;
    for (lmax, size, ch) in [(2, 5, 3), (2, 1, 1), (8, 4, 4), (16, 3, 2)] {
        let n = (lmax + 1) * (lmax + 1);
        let px: Vec<f64> = (0..6 * size * size * ch)
            .map(|_| rng.range(-1.0, 2.0))
            .collect();
        let f = |u: f64, v: f64| (u * v).atan2((u * u + v * v + 1.0).sqrt());
        let mut want = vec![0.0f64; n * ch];
        let mut y = vec![0.0f64; n];
        let h = 2.0 / size as f64;
        for face in 0..6 {
            for j in 0..size {
                for i in 0..size {
                    let (u0, v0) = (-1.0 + h * i as f64, -1.0 + h * j as f64);
                    let (u1, v1) = (u0 + h, v0 + h);
                    let (u, v) = (-1.0 + h * (i as f64 + 0.5), -1.0 + h * (j as f64 + 0.5));
                    let d = match face {
                        0 => [1.0, -v, -u],
                        1 => [-1.0, -v, u],
                        2 => [u, 1.0, v],
                        3 => [u, -1.0, -v],
                        4 => [u, -v, 1.0],
                        _ => [-u, -v, -1.0],
                    };
                    spharm::eval(lmax, d, &mut y).unwrap();
                    let sa = f(u1, v1) - f(u0, v1) - f(u1, v0) + f(u0, v0);
                    for c in 0..ch {
                        let w = px[((face * size + j) * size + i) * ch + c] * sa;
                        for (o, yk) in want[c * n..(c + 1) * n].iter_mut().zip(&y) {
                            *o += w * yk;
                        }
                    }
                }
            }
        }
        let mut got = vec![f64::NAN; n * ch];
        spharm::project::cubemap(lmax, size, &px, ch, &mut got).unwrap();
        let scale = 4.0 * PI / (6 * size * size) as f64
            * px.iter().map(|v| v.abs()).sum::<f64>()
            * band_norm(lmax);
        for (q, (&g, &v)) in got.iter().zip(&want).enumerate() {
            worst = worst.max((g - v).abs() / scale);
            assert_close!(
                g,
                v,
                1e-13 * scale,
                "cube lmax {lmax} size {size} x {ch} q {q}"
            );
        }
    }
    eprintln!("cubemap vs texel by texel: max |diff| = {worst:e} of the scale");
}
