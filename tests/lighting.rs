//! Irradiance, Lambert factors, zonal kernels, Funk-Hecke convolution, projection.
mod support;

use std::f64::consts::PI;
use support::{Rng, band_norm};

fn records(name: &str) -> Vec<Vec<f64>> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect()
}

// A_hat_l against mpmath's numerical integral of the clamped cosine.
#[test]
fn lambert_against_mpmath() {
    for r in records("lambert.txt") {
        let (l, want) = (r[0] as usize, r[1]);
        let got: f64 = spharm::irradiance::lambert(l).unwrap();
        assert_close!(
            got,
            want,
            2.0 * f64::EPSILON * want.abs().max(1e-300),
            "l = {l}"
        );
        let got32: f32 = spharm::irradiance::lambert(l).unwrap();
        assert_close!(got32, want, 1.2e-7 * want.abs(), "f32 l = {l}");
    }
}

/// Exact irradiance of directional lights: E(n) = sum_i I_i max(n . w_i, 0).
fn exact_irradiance(lights: &[([f64; 3], f64)], n: [f64; 3]) -> f64 {
    lights
        .iter()
        .map(|(w, i)| i * (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]).max(0.0))
        .sum()
}

fn random_lights(rng: &mut Rng, count: usize) -> Vec<([f64; 3], f64)> {
    (0..count)
        .map(|_| (rng.unit(), rng.range(0.1, 2.0)))
        .collect()
}

// At lmax = 2, irradiance equals the closed form sum A_hat_l L_lm Y_lm(n) to 1e-12, for 1, 3
// and 20 lights, and converges to the exact clamped-cosine irradiance as lmax grows.
#[test]
fn directional_lights_irradiance() {
    let mut rng = Rng::new(11);
    for count in [1, 3, 20] {
        let lights = random_lights(&mut rng, count);
        let mut coeffs = vec![0.0f64; 33 * 33];
        for (w, i) in &lights {
            spharm::light::directional(32, *w, *i, &mut coeffs).unwrap();
        }
        for _ in 0..50 {
            let n = rng.unit();
            // closed form at lmax = 2 from MATH.md (26)
            let y = spharm::eval_l2(n);
            let a = [PI, 2.0 * PI / 3.0, PI / 4.0];
            let closed: f64 = (0..9usize).map(|k| a[k.isqrt()] * coeffs[k] * y[k]).sum();
            let e2 = spharm::irradiance(2, &coeffs, n).unwrap();
            assert_close!(e2, closed, 1e-12, "{count} lights");
            // the error against the exact irradiance shrinks with lmax
            let exact = exact_irradiance(&lights, n);
            let err = |l| (spharm::irradiance(l, &coeffs, n).unwrap() - exact).abs();
            let total: f64 = lights.iter().map(|l| l.1).sum();
            assert!(
                err(2) < 0.2 * total && err(32) < 0.01 * total,
                "{count} lights"
            );
        }
    }
}

// Funk-Hecke: convolving lighting with the clamped-cosine kernel k_l = sqrt((2l+1)/(4pi))
// A_hat_l gives irradiance coefficients, whose evaluation equals `irradiance`.
#[test]
fn convolve_with_lambert_kernel_gives_irradiance() {
    let mut rng = Rng::new(12);
    let lmax = 8;
    let mut light = vec![0.0; 81];
    for (w, i) in random_lights(&mut rng, 5) {
        spharm::light::directional(lmax, w, i, &mut light).unwrap();
    }
    let kernel: Vec<f64> = (0..=lmax)
        .map(|l| band_norm(l) * spharm::irradiance::lambert::<f64>(l).unwrap())
        .collect();
    let mut e = light.clone();
    spharm::irradiance::convolve(lmax, &mut e, &kernel).unwrap();
    for _ in 0..20 {
        let n = rng.unit();
        let mut y = [0.0; 81];
        spharm::eval(lmax, n, &mut y).unwrap();
        let direct: f64 = e.iter().zip(&y).map(|(a, b)| a * b).sum();
        assert_close!(
            direct,
            spharm::irradiance(lmax, &light, n).unwrap(),
            1e-12,
            "{n:?}"
        );
    }
}

// zonal_coeffs is exact for polynomial kernels: k(x) = x^2 = (1/3) P_0 + (2/3) P_2.
#[test]
fn zonal_coeffs_of_a_polynomial() {
    let mut k = [0.0f64; 5];
    spharm::irradiance::zonal_coeffs(4, |x| x * x, &mut k).unwrap();
    // k_l = 2 pi integral x^2 Y_l0 = 2 pi sqrt((2l+1)/(4pi)) * (2/(2l+1)) * c_l, c = (1/3, 2/3)
    let want = [
        2.0 * PI * band_norm(0) * 2.0 * (1.0 / 3.0),
        0.0,
        2.0 * PI * band_norm(2) * (2.0 / 5.0) * (2.0 / 3.0),
        0.0,
        0.0,
    ];
    for l in 0..5 {
        assert_close!(k[l], want[l], 1e-14, "l = {l}");
    }
    let mut k32 = [0.0f32; 3];
    spharm::irradiance::zonal_coeffs(2, |x: f32| x * x, &mut k32).unwrap();
    assert_close!(k32[2], want[2], 1e-6, "f32");
}

#[test]
fn zonal_coeffs_rejects_non_finite_callback_and_writes_nothing() {
    let mut k = [7.0f64; 4];
    let r = spharm::irradiance::zonal_coeffs(3, |x| if x > 0.5 { f64::NAN } else { x }, &mut k);
    assert_eq!(r, Err(spharm::Error::Callback));
    assert_eq!(k, [7.0; 4]);
}

// A kernel that returns larger values on its second call at a node than on its first
// (the checking pass) is still kept from writing infinities: Overflow.
#[test]
fn zonal_coeffs_kernel_growing_after_its_check_is_an_overflow() {
    fn case<T: spharm::Real>(big: T) {
        let mut calls = 0;
        let mut k = [T::ZERO; 3];
        let r = spharm::irradiance::zonal_coeffs(
            2,
            |_x: T| {
                calls += 1;
                if calls <= spharm::irradiance::zonal_nodes(2) {
                    T::ONE
                } else {
                    big
                }
            },
            &mut k,
        );
        assert_eq!(r, Err(spharm::Error::Overflow), "{k:?}");
    }
    case(f32::MAX);
    case(f64::MAX);
}

/// A band-limited test function from random coefficients.
fn eval_fn(c: &[f64], lmax: usize, d: [f64; 3]) -> f64 {
    let mut y = vec![0.0; c.len()];
    spharm::eval(lmax, d, &mut y).unwrap();
    c.iter().zip(&y).map(|(a, b)| a * b).sum()
}

// Equirect projection of a band-limited function sampled at 512 x 256 returns its
// coefficients to 1e-4 (relative to the coefficient norm).
#[test]
fn equirect_projection_recovers_band_limited_function() {
    let mut rng = Rng::new(13);
    let lmax = 4;
    let c: Vec<f64> = (0..25).map(|_| rng.range(-1.0, 1.0)).collect();
    let (w, h) = (512, 256);
    let mut img = vec![0.0f32; w * h * 2];
    for j in 0..h {
        let t = PI * (j as f64 + 0.5) / h as f64;
        for i in 0..w {
            let p = -PI + 2.0 * PI * (i as f64 + 0.5) / w as f64;
            let d = [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()];
            let v = eval_fn(&c, lmax, d);
            img[(j * w + i) * 2] = v as f32;
            img[(j * w + i) * 2 + 1] = (2.0 * v) as f32;
        }
    }
    let mut out = vec![0.0f32; 2 * 25];
    spharm::project::equirect(lmax, w, h, &img, 2, &mut out).unwrap();
    let norm: f64 = c.iter().map(|v| v * v).sum::<f64>().sqrt();
    for k in 0..25 {
        assert_close!(out[k], c[k], 1e-4 * norm, "k = {k}");
        assert_close!(out[25 + k], 2.0 * c[k], 2e-4 * norm, "channel 1, k = {k}");
    }
    // More outputs than one pass of accumulators holds: same answer.
    let mut big = vec![0.0f32; 2 * 17 * 17];
    spharm::project::equirect(16, w, h, &img, 2, &mut big).unwrap();
    for k in 0..25 {
        assert_close!(big[k], out[k], 1e-6, "k = {k}");
        assert_close!(big[289 + k], out[25 + k], 1e-6, "k = {k}");
    }
}

#[test]
fn equirect_rejects_bad_images() {
    let px = [1.0f32; 12];
    let mut out = [7.0f32; 8];
    assert_eq!(
        spharm::project::equirect(1, 0, 2, &px, 1, &mut out),
        Err(spharm::Error::BadImage)
    );
    assert_eq!(
        spharm::project::equirect(1, 4, 2, &px, 0, &mut out),
        Err(spharm::Error::BadImage)
    );
    assert!(matches!(
        spharm::project::equirect(1, 4, 4, &px, 1, &mut out),
        Err(spharm::Error::BufferTooSmall { .. })
    ));
    let mut nan = px;
    nan[5] = f32::NAN;
    assert_eq!(
        spharm::project::equirect(1, 4, 3, &nan, 1, &mut out),
        Err(spharm::Error::NonFinite)
    );
    assert_eq!(out, [7.0; 8]);
}

// The exact clamped-cosine irradiance is approached as lmax grows. Prints a table
// (`cargo test --test lighting -- --nocapture`): max and RMS error over 2000 random
// normals, relative to the total intensity.
#[test]
fn truncation_error_falls_with_lmax() {
    let mut rng = Rng::new(14);
    println!("lights  lmax   max |E - E_exact| / sum I   rms / sum I");
    for count in [1, 3, 20] {
        let lights = random_lights(&mut rng, count);
        let total: f64 = lights.iter().map(|l| l.1).sum();
        let mut coeffs = vec![0.0f64; 81];
        for (w, i) in &lights {
            spharm::light::directional(8, *w, *i, &mut coeffs).unwrap();
        }
        let normals: Vec<[f64; 3]> = (0..2000).map(|_| rng.unit()).collect();
        let mut previous_rms = f64::INFINITY;
        for lmax in [1, 2, 4, 8] {
            let (mut max, mut sum2) = (0.0f64, 0.0);
            for &n in &normals {
                let e = spharm::irradiance(lmax, &coeffs, n).unwrap();
                let d = (e - exact_irradiance(&lights, n)).abs() / total;
                max = max.max(d);
                sum2 += d * d;
            }
            let rms = (sum2 / normals.len() as f64).sqrt();
            println!("{count:>6}  {lmax:>4}   {max:>24.3e}   {rms:>11.3e}");
            // lmax 1 -> 2 and 2 -> 4 each cut the RMS error; odd bands add nothing.
            assert!(rms < previous_rms, "{count} lights, lmax {lmax}");
            previous_rms = rms;
        }
    }
}

/// RMS over the sphere of E_a - E_b, by Gauss-Legendre x uniform quadrature (exact for the
/// band-limited difference squared).
fn rms_difference(light: &[f64], la: usize, lb: usize) -> f64 {
    let nodes = support::gauss_legendre(20);
    let mut sum = 0.0;
    for (z, w) in nodes {
        let s = (1.0 - z * z).sqrt();
        for j in 0..40 {
            let p = PI * j as f64 / 20.0;
            let n = [s * p.cos(), s * p.sin(), z];
            let d = spharm::irradiance(la, light, n).unwrap()
                - spharm::irradiance(lb, light, n).unwrap();
            sum += w * (PI / 20.0) * d * d;
        }
    }
    (sum / (4.0 * PI)).sqrt()
}

// The band count chosen for a tolerance meets it, and one contributing band fewer does not.
#[test]
fn bands_needed_meets_its_tolerance() {
    let mut rng = Rng::new(15);
    let lmax = 8;
    let mut light = vec![0.0f64; 81];
    for (w, i) in random_lights(&mut rng, 3) {
        spharm::light::directional(lmax, w, i, &mut light).unwrap();
    }
    for tol in [1e-1, 3e-2, 1e-2, 3e-3, 1e-3] {
        let l = spharm::irradiance::bands_for_tolerance(
            lmax,
            &light,
            1,
            spharm::irradiance::ErrorMeasure::Rms,
            spharm::irradiance::Tolerance::Absolute(tol),
        )
        .unwrap();
        assert!(
            rms_difference(&light, lmax, l) <= tol * (1.0 + 1e-9),
            "tol {tol}: L = {l}"
        );
        if l > 0 {
            let fewer = if l > 2 { l - 2 } else { l - 1 };
            assert!(
                rms_difference(&light, lmax, fewer) > tol,
                "tol {tol}: L = {l} not minimal"
            );
        }
    }
    // Zero bands are skipped without changing the result.
    let mut sparse = vec![0.0f64; 81];
    sparse[..9].copy_from_slice(&light[..9]);
    let n = [0.2, 0.3, 0.9];
    assert_close!(
        spharm::irradiance(8, &sparse, n).unwrap(),
        spharm::irradiance(2, &light, n).unwrap(),
        1e-15,
        "sparse"
    );
}

// A 4096 x 2048 f32 map loses no more than 1e-6 (relative to the coefficient norm) against
// the f64 projection of the same pixels: sums are accumulated in f64 either way.
#[test]
fn large_f32_equirect_matches_f64() {
    let (w, h) = (4096, 2048);
    let mut px32 = vec![0.0f32; w * h];
    for j in 0..h {
        let t = PI * (j as f64 + 0.5) / h as f64;
        let (st, ct) = t.sin_cos();
        for i in 0..w {
            let p = -PI + 2.0 * PI * (i as f64 + 0.5) / w as f64;
            let (x, y) = (st * p.cos(), st * p.sin());
            // a smooth sky plus a small bright spot
            let spot = if (x - 0.6).powi(2) + (y - 0.3).powi(2) + (ct - 0.74).powi(2) < 1e-3 {
                50.0
            } else {
                0.0
            };
            px32[j * w + i] = (1.0 + 0.5 * ct + 0.25 * x * y + spot) as f32;
        }
    }
    let px64: Vec<f64> = px32.iter().map(|&v| v as f64).collect();
    let lmax = 4;
    let (mut a32, mut a64) = (vec![0.0f32; 25], vec![0.0f64; 25]);
    spharm::project::equirect(lmax, w, h, &px32, 1, &mut a32).unwrap();
    spharm::project::equirect(lmax, w, h, &px64, 1, &mut a64).unwrap();
    let norm: f64 = a64.iter().map(|v| v * v).sum::<f64>().sqrt();
    for k in 0..25 {
        assert_close!(a32[k], a64[k], 1e-6 * norm, "k = {k}");
    }
}

// Irradiance is E(n) = sum_{l,m} A_hat_l L_lm Y_lm(n). At many normals, and at one, it
// equals that sum formed in f64 from `eval`'s basis and `lambert`'s factors, at every band
// limit the lane kernels serve and past it: normals of every length, at and near the poles,
// beyond the polar switch, in batches whose length is no multiple of the lanes.
#[test]
fn irradiance_batch_is_the_lambert_weighted_basis_sum() {
    fn case<T: spharm::Real + Into<f64>>(rng: &mut Rng, lmax: usize, tol: f64) {
        let n = (lmax + 1) * (lmax + 1);
        let light: Vec<T> = (0..n).map(|_| T::from_f64(rng.range(-1.0, 1.0))).collect();
        let mut normals: Vec<[T; 3]> = support::special_directions()
            .into_iter()
            .map(|d| d.map(T::from_f64))
            .collect();
        for i in 0..37 {
            let u = rng.unit();
            // Lengths from 1e-30 to 1e30, some beyond the polar switch (|z| near 1).
            let s = [1.0, 1e-30, 3.5, 1e30, 0.25][i % 5];
            let d = if i % 3 == 0 {
                [u[0] * 0.05, u[1] * 0.05, u[2].signum()]
            } else {
                u
            };
            normals.push(d.map(|c| T::from_f64(c * s)));
        }
        for count in [normals.len(), 1, 5, 9] {
            let normals = &normals[..count];
            let mut out = vec![T::ZERO; count];
            spharm::irradiance::eval_batch(lmax, &light, normals, &mut out).unwrap();
            for (i, &d) in normals.iter().enumerate() {
                let mut y = vec![T::ZERO; n];
                spharm::eval(lmax, d, &mut y).unwrap();
                let (mut e, mut scale) = (0.0f64, 0.0f64);
                for l in 0..=lmax {
                    let a = spharm::irradiance::lambert::<f64>(l).unwrap();
                    for k in l * l..(l + 1) * (l + 1) {
                        let term = a * light[k].into() * y[k].into();
                        e += term;
                        scale += term.abs();
                    }
                }
                let one = spharm::irradiance(lmax, &light, d).unwrap();
                for (what, got) in [("batch", out[i]), ("one", one)] {
                    let got: f64 = got.into();
                    assert!(
                        (got - e).abs() <= tol * scale.max(1.0),
                        "{} lmax {lmax} {what} normal {i} {:?}: {got} against {e}",
                        core::any::type_name::<T>(),
                        d.map(|c| c.into())
                    );
                }
            }
        }
    }
    let mut rng = Rng::new(71);
    for lmax in (0..=12).chain([15, 16, 20, 31, 32, 33, 40, 48, 63, 64]) {
        case::<f64>(&mut rng, lmax, 1e-14);
        case::<f32>(&mut rng, lmax, 2e-6);
    }
}

// Near a pole an f32 normal's smallest basis values would leave f32's range: the batch
// sums those normals in f64 lanes, and one normal in a one-lane f64 tile, so the two give
// the same bits there, as everywhere else the tiles serve.
#[test]
fn f32_irradiance_near_the_poles_is_the_same_in_a_batch_and_alone() {
    use spharm::internal::kernels::tile::pole_threshold;
    let mut rng = Rng::new(72);
    for lmax in [8, 11, 19, 20, 33, 64] {
        let n = (lmax + 1) * (lmax + 1);
        let light: Vec<f32> = (0..n).map(|_| rng.range(-1.0, 1.0) as f32).collect();
        // Unit normals with x^2 + y^2 from 1e-18 to 0.2, either hemisphere, and a few
        // ordinary ones between them (a chunk of lanes mixes both).
        let normals: Vec<[f32; 3]> = (0..203)
            .map(|i| {
                let u = rng.unit();
                let rho = if i % 4 == 3 {
                    0.9
                } else {
                    10f64.powf(rng.range(-9.0, -0.35))
                };
                let r = (u[0] * u[0] + u[1] * u[1]).sqrt().max(1e-300);
                let z = (1.0 - rho * rho).sqrt() * if i % 2 == 0 { 1.0 } else { -1.0 };
                [(u[0] / r * rho) as f32, (u[1] / r * rho) as f32, z as f32]
            })
            .collect();
        let mut out = vec![0.0f32; normals.len()];
        spharm::irradiance::eval_batch(lmax, &light, &normals, &mut out).unwrap();
        let mut tested = 0;
        for (i, &d) in normals.iter().enumerate() {
            let near = d[0] * d[0] + d[1] * d[1] < pole_threshold::<f32>(lmax);
            if !near {
                continue;
            }
            tested += 1;
            let one = spharm::irradiance(lmax, &light, d).unwrap();
            assert_eq!(
                out[i].to_bits(),
                one.to_bits(),
                "lmax {lmax} normal {i} {d:?}: batch {} alone {one}",
                out[i]
            );
        }
        assert!(tested > 20, "lmax {lmax}: {tested} normals near a pole");
    }
}
