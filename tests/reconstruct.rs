//! Reconstructions (src/reconstruct/): extrema on the sphere against mpmath and against an
//! independent dense search; the automatic non-negative window on delta lights and a studio
//! scene; Geomerics' l <= 1 reconstruction (positivity, mean, first moment, delta-light
//! error against mpmath's figures); ZH3 (exact for zonal lighting, error on the studio
//! scene); the dominant light (Sloan 2008).
//!
//! `cargo test --test reconstruct -- --nocapture` prints the measured figures.
#![allow(clippy::needless_range_loop)] // indices name the axes and channels
mod support;

use spharm::Error;
use std::f64::consts::PI;
use support::Rng;

fn records(name: &str) -> Vec<Vec<f64>> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
        })
        .map(|v| v.iter().filter_map(|s| s.parse().ok()).collect())
        .collect()
}

/// The l <= 2 real basis written out from MATH.md (26) (independent of the library).
fn y2(n: [f64; 3]) -> [f64; 9] {
    let [x, y, z] = n;
    let c1 = (3.0 / (4.0 * PI)).sqrt();
    let c2 = 0.5 * (15.0 / PI).sqrt();
    [
        0.5 / PI.sqrt(),
        c1 * y,
        c1 * z,
        c1 * x,
        c2 * x * y,
        c2 * y * z,
        0.25 * (5.0 / PI).sqrt() * (3.0 * z * z - 1.0),
        c2 * x * z,
        0.5 * c2 * (x * x - y * y),
    ]
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn dir(t: f64, p: f64) -> [f64; 3] {
    [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()]
}

/// `sum c_k Y_k(n)` for any lmax through the library's basis (tested elsewhere), not through
/// the code under test.
fn eval(lmax: usize, c: &[f64], n: [f64; 3]) -> f64 {
    let mut y = vec![0.0; (lmax + 1) * (lmax + 1)];
    spharm::eval(lmax, n, &mut y).unwrap();
    dot(c, &y)
}

/// An independent minimum search: an (nt+1) x 2nt grid in (t, p), then the best 6 grid
/// points refined by zooming 9 x 9 angle grids (each round a quarter of the last) down to
/// 1e-11 radians. Always an upper bound on the true minimum.
fn dense_min(nt: usize, f: impl Fn([f64; 3]) -> f64) -> f64 {
    let np = 2 * nt;
    let mut pts: Vec<(f64, f64, f64)> = Vec::new();
    for i in 0..=nt {
        let t = PI * i as f64 / nt as f64;
        for j in 0..np {
            let p = 2.0 * PI * j as f64 / np as f64;
            pts.push((f(dir(t, p)), t, p));
        }
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best = f64::INFINITY;
    for &(v0, t0, p0) in pts.iter().take(6) {
        let (mut v, mut t, mut p) = (v0, t0, p0);
        let mut h = PI / nt as f64;
        while h > 1e-11 {
            let (tc, pc) = (t, p);
            for a in -4..=4 {
                for b in -4..=4 {
                    let (tt, pp) = (tc + h * a as f64 / 4.0, pc + 2.0 * h * b as f64 / 4.0);
                    let fv = f(dir(tt, pp));
                    if fv < v {
                        (v, t, p) = (fv, tt, pp);
                    }
                }
            }
            h /= 4.0;
        }
        best = best.min(v);
    }
    best
}

fn coeff_scale(c: &[f64]) -> f64 {
    c.iter().map(|v| v * v).sum::<f64>().sqrt()
}

// ---------------------------------------------------------------------------------------
// 1. Extrema
// ---------------------------------------------------------------------------------------

#[test]
fn minimum_l2_matches_mpmath() {
    let rows = records("reconstruct_min.txt");
    assert!(rows.len() >= 12);
    let mut worst = (0.0f64, 0.0f64);
    for row in &rows {
        let c: Vec<f64> = row[..9].to_vec();
        let (want, wdir, unique) = (row[9], [row[10], row[11], row[12]], row[13] == 1.0);
        let tol = 4e-16 * coeff_scale(&c).max(1.0);
        let m = spharm::reconstruct::minimum(2, &c).unwrap();
        assert_close!(m.value, want, tol, "min of {c:?}");
        // The direction is unit and attains the value (by the independent basis).
        let r = dot(&m.dir, &m.dir).sqrt();
        assert_close!(r, 1.0, 4e-16, "|dir| for {c:?}");
        assert_close!(dot(&c, &y2(m.dir)), want, tol, "f(dir) for {c:?}");
        if unique {
            // Without band 1, f is even: -dir is a minimizer as well.
            let sign = if c[1..4].iter().all(|&v| v == 0.0) && dot(&m.dir, &wdir) < 0.0 {
                -1.0
            } else {
                1.0
            };
            let d = (0..3)
                .map(|i| (sign * m.dir[i] - wdir[i]).abs())
                .fold(0.0, f64::max);
            assert!(d < 1e-7, "dir {:?} vs {wdir:?} for {c:?}", m.dir);
            worst.1 = worst.1.max(d);
        }
        worst.0 = worst.0.max((m.value - want).abs() / coeff_scale(&c));
        // f32: within a few f32 ulp of the scale.
        let c32: Vec<f32> = c.iter().map(|&v| v as f32).collect();
        let m32 = spharm::reconstruct::minimum(2, &c32).unwrap();
        let c32d: Vec<f64> = c32.iter().map(|&v| v as f64).collect();
        let want32 = spharm::reconstruct::minimum(2, &c32d).unwrap().value;
        assert_close!(
            m32.value,
            want32,
            1e-6 * coeff_scale(&c).max(1.0),
            "f32 {c:?}"
        );
    }
    eprintln!(
        "minimum l<=2 vs mpmath: max |value error| / |c| = {:.2e}, max dir error {:.2e}",
        worst.0, worst.1
    );
}

#[test]
fn minimum_and_maximum_l2_match_dense_search() {
    let mut rng = Rng::new(81);
    let mut worst = 0.0f64;
    for case in 0..12 {
        let lmax = case % 3;
        let n = (lmax + 1) * (lmax + 1);
        let c: Vec<f64> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
        let want = dense_min(60, |d| dot(&c, &y2(d)[..n]));
        let got = spharm::reconstruct::minimum(lmax, &c).unwrap().value;
        assert_close!(got, want, 1e-13, "min lmax {lmax} {c:?}");
        let want_max = -dense_min(60, |d| -dot(&c, &y2(d)[..n]));
        let got_max = spharm::reconstruct::maximum(lmax, &c).unwrap();
        assert_close!(got_max.value, want_max, 1e-13, "max lmax {lmax} {c:?}");
        assert_close!(dot(&c, &y2(got_max.dir)[..n]), want_max, 1e-13, "f(argmax)");
        worst = worst
            .max((got - want).abs())
            .max((got_max.value - want_max).abs());
    }
    eprintln!("minimum/maximum l<=2 vs dense search: max |diff| {worst:.2e}");
}

#[test]
fn minimum_hard_cases() {
    // Band 1 along the top eigenvector of Q and zero: the "hard case" of the subproblem.
    let c20 = 0.25 * (5.0 / PI).sqrt();
    let c = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
    let m = spharm::reconstruct::minimum(2, &c).unwrap();
    assert_close!(m.value, -c20, 1e-16, "Y20 minimum");
    assert_close!(m.dir[2], 0.0, 1e-15, "on the equator");
    // A constant: min = max = c0 Y00.
    let m =
        spharm::reconstruct::minimum(2, &[2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
    assert_close!(m.value, 1.0 / PI.sqrt(), 1e-15, "constant");
    // Zero and tiny coefficients.
    assert_eq!(
        spharm::reconstruct::minimum(2, &[0.0f64; 9]).unwrap().value,
        0.0
    );
    let tiny: [f64; 9] = [0.0, 1e-300, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1e-300];
    let m = spharm::reconstruct::minimum(2, &tiny).unwrap();
    assert!(m.value <= 0.0 && m.value.is_finite() && m.dir.iter().all(|v| v.is_finite()));
    // Huge coefficients do not overflow.
    let huge: [f64; 9] = [1e300, -1e300, 2e300, 0.0, 1e300, 0.0, -1e300, 0.0, 1e300];
    let m = spharm::reconstruct::minimum(2, &huge).unwrap();
    assert!(m.value.is_finite());
    let want = dense_min(60, |d| dot(&huge.map(|v| v * 1e-300), &y2(d)));
    assert_close!(m.value * 1e-300, want, 1e-13, "scaled huge");
}

// Near the hard case: band 1 almost orthogonal to the least eigenvector of Q. The secular
// root is then about |beta_1| / 2, which can sit hundreds of binades below the bracket's
// upper end |beta| / 2.
#[test]
fn minimum_near_the_hard_case_matches_dense_search() {
    let mut cases: Vec<[f64; 9]> = vec![[
        5e-324,
        0.1796875,
        1.4000434975194958e-67,
        2.4579090534706906e-203,
        0.0,
        7.441957066979478e-68,
        -0.795623779296875,
        -0.795654296875,
        0.76190185546875,
    ]];
    for tiny in [1e-8, 1e-30, 1e-67, 1e-150, 1e-250, 1e-300, 1e-310, 5e-324] {
        // -Y20 alone has its minimum at the poles; a tiny z part and a band-1 y part short
        // of moving it off the poles leave the root s near |beta_1| / 2.
        cases.push([0.0, 0.3, tiny, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0]);
        cases.push([0.1, 0.2, -tiny, tiny, 0.0, tiny, -0.8, -0.8, 0.76]);
    }
    for c in cases {
        let want = dense_min(60, |d| dot(&c, &y2(d)));
        let got = spharm::reconstruct::minimum(2, &c).unwrap();
        assert_close!(got.value, want, 1e-13, "min {c:?}");
        assert_close!(dot(&c, &y2(got.dir)), got.value, 1e-14, "f(argmin) {c:?}");
        let neg = c.map(|v| -v);
        let got_max = spharm::reconstruct::maximum(2, &neg).unwrap();
        assert_close!(got_max.value, -want, 1e-13, "max {c:?}");
    }
}

#[test]
fn minimum_search_matches_dense_search() {
    let mut rng = Rng::new(82);
    for lmax in [3usize, 4, 6, 8] {
        let n = (lmax + 1) * (lmax + 1);
        let c: Vec<f64> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
        let want = dense_min(16 * lmax, |d| eval(lmax, &c, d));
        let got = spharm::reconstruct::minimum(lmax, &c).unwrap();
        assert_close!(got.value, want, 1e-10, "search lmax {lmax}");
        assert_close!(
            eval(lmax, &c, got.dir),
            got.value,
            1e-13,
            "f(dir) lmax {lmax}"
        );
        let want_max = -dense_min(16 * lmax, |d| -eval(lmax, &c, d));
        let got_max = spharm::reconstruct::maximum(lmax, &c).unwrap().value;
        assert_close!(got_max, want_max, 1e-10, "search max lmax {lmax}");
    }
}

// The exact l <= 2 path and the search agree: the same function given with a zero band 3.
#[test]
fn minimum_exact_path_equals_search() {
    let mut rng = Rng::new(87);
    for _ in 0..6 {
        let c: Vec<f64> = (0..9).map(|_| rng.range(-1.0, 1.0)).collect();
        let mut c3 = c.clone();
        c3.resize(16, 0.0);
        let exact = spharm::reconstruct::minimum(2, &c).unwrap().value;
        let search = spharm::reconstruct::minimum(3, &c3).unwrap().value;
        assert_close!(search, exact, 1e-12, "{c:?}");
        let exact = spharm::reconstruct::maximum(2, &c).unwrap().value;
        let search = spharm::reconstruct::maximum(3, &c3).unwrap().value;
        assert_close!(search, exact, 1e-12, "max {c:?}");
    }
}

#[test]
fn minimum_errors() {
    let c = [0.0f64; 9];
    assert_eq!(
        spharm::reconstruct::minimum(2, &c[..8]),
        Err(Error::BufferTooSmall { needed: 9, got: 8 })
    );
    assert_eq!(
        spharm::reconstruct::minimum(65, &c),
        Err(Error::LmaxTooLarge)
    );
    let mut bad = c;
    bad[3] = f64::NAN;
    assert_eq!(spharm::reconstruct::maximum(2, &bad), Err(Error::NonFinite));
}

// ---------------------------------------------------------------------------------------
// 2. The automatic non-negative window
// ---------------------------------------------------------------------------------------

/// One small bright key light, a fill, a rim (sphere lights) and a soft cone from above.
fn studio(lmax: usize) -> Vec<f64> {
    let mut c = vec![0.0; (lmax + 1) * (lmax + 1)];
    spharm::light::sphere(lmax, [0.6, -0.3, 0.74], 0.1, 2.0, 40.0, &mut c).unwrap();
    spharm::light::sphere(lmax, [-0.7, 0.2, 0.2], 0.2, 3.0, 8.0, &mut c).unwrap();
    spharm::light::sphere(lmax, [0.0, 0.9, -0.4], 0.05, 1.0, 60.0, &mut c).unwrap();
    spharm::light::cone(lmax, [0.0, 0.0, 1.0], 0.2, 3.0, &mut c).unwrap();
    c
}

fn delta(lmax: usize) -> Vec<f64> {
    let mut c = vec![0.0; (lmax + 1) * (lmax + 1)];
    spharm::light::directional(lmax, [0.3, -0.5, 0.812], 1.0, &mut c).unwrap();
    c
}

fn windowed(lmax: usize, c: &[f64], delta: f64) -> Vec<f64> {
    let mut w = vec![0.0; lmax + 1];
    spharm::window::cesaro(lmax, lmax, delta, &mut w).unwrap();
    let mut out = c.to_vec();
    spharm::window::apply(lmax, &mut out, &w).unwrap();
    out
}

#[test]
fn non_negative_window_is_least_blur() {
    for (name, scene) in [
        ("delta", delta as fn(usize) -> Vec<f64>),
        ("studio", studio),
    ] {
        for lmax in [2usize, 4, 8] {
            let c = scene(lmax);
            let scale = c[0] * 0.5 / PI.sqrt(); // the mean
            let before = dense_min(12 * lmax, |d| eval(lmax, &c, d));
            assert!(before < 0.0, "{name} {lmax} rings: {before}");
            let mut w = vec![0.0; lmax + 1];
            let delta = spharm::window::non_negative(lmax, &c, 0.0, &mut w).unwrap();
            // The window written is the Cesaro window of the returned order.
            let mut want_w = vec![0.0; lmax + 1];
            spharm::window::cesaro(lmax, lmax, delta, &mut want_w).unwrap();
            assert_eq!(w, want_w, "{name} {lmax}");
            let after = dense_min(12 * lmax, |d| eval(lmax, &windowed(lmax, &c, delta), d));
            let weaker = delta * (1.0 - 1e-3);
            let less = dense_min(12 * lmax, |d| eval(lmax, &windowed(lmax, &c, weaker), d));
            eprintln!(
                "{name:6} lmax {lmax}: min {before:.3e} -> delta {delta:.6} (w1 {:.4}), \
                 windowed min {after:.2e}, at 0.999 delta {less:.2e} (mean {scale:.3e})",
                w[1]
            );
            assert!(after >= -1e-12 * scale, "{name} {lmax}: {after}");
            assert!(
                less < 0.0,
                "{name} {lmax}: a weaker window is non-negative too"
            );
        }
    }
}

#[test]
fn non_negative_window_floor_and_errors() {
    let c = delta(2);
    let mut w = [0.0f64; 3];
    let mean = c[0] * 0.5 / PI.sqrt();
    let floor = 0.5 * mean;
    let d = spharm::window::non_negative(2, &c, floor, &mut w).unwrap();
    let m = dense_min(60, |n| dot(&windowed(2, &c, d), &y2(n)));
    assert!(
        m >= floor - 1e-14 && m < floor + 1e-6 * mean,
        "{m} vs floor {floor}"
    );
    // Already non-negative: no window.
    let amb = [1.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert_eq!(spharm::window::non_negative(2, &amb, 0.0, &mut w), Ok(0.0));
    assert_eq!(w, [1.0, 1.0, 1.0]);
    // A floor at the mean is unreachable.
    let mut w2 = [7.0f64; 3];
    assert_eq!(
        spharm::window::non_negative(2, &c, mean, &mut w2),
        Err(Error::Domain)
    );
    assert_eq!(w2, [7.0; 3], "untouched on error");
    assert_eq!(
        spharm::window::non_negative(2, &c, f64::NAN, &mut w2),
        Err(Error::NonFinite)
    );
    assert_eq!(
        spharm::window::non_negative(2, &c, 0.0, &mut w2[..2]),
        Err(Error::BufferTooSmall { needed: 3, got: 2 })
    );
    // f32: the same order to f32 rounding.
    let c32: Vec<f32> = c.iter().map(|&v| v as f32).collect();
    let mut w32 = [0.0f32; 3];
    let d32 = spharm::window::non_negative(2, &c32, 0.0, &mut w32).unwrap();
    let d64 = spharm::window::non_negative(2, &c, 0.0, &mut w).unwrap();
    assert_close!(d32, d64, 1e-5 * d64, "f32 order");
}

// ---------------------------------------------------------------------------------------
// 3. Geomerics
// ---------------------------------------------------------------------------------------

/// Gauss-Legendre in cos t (split at 0 for the clamped cosine's kink) times a uniform rule
/// in p: integral over the sphere of f.
fn sphere_quad(f: impl Fn([f64; 3]) -> f64) -> f64 {
    let gl = support::gauss_legendre(48);
    let np = 96;
    let mut s = 0.0;
    for half in [-1.0, 1.0] {
        for &(x, w) in &gl {
            let z = 0.5 * (x + half); // [-1, 0] or [0, 1]
            let r = (1.0 - z * z).sqrt();
            for j in 0..np {
                let p = 2.0 * PI * (j as f64 + 0.5) / np as f64;
                s += 0.5 * w * (2.0 * PI / np as f64) * f([r * p.cos(), r * p.sin(), z]);
            }
        }
    }
    s
}

fn l1_of(c: &[f64]) -> [f64; 4] {
    [c[0], c[1], c[2], c[3]]
}

#[test]
fn geomerics_is_non_negative_and_keeps_the_mean() {
    let mut rng = Rng::new(83);
    for case in 0..20 {
        // Non-negative lighting: 1 to 4 delta lights and some ambient.
        let mut c = vec![0.0; 4];
        for _ in 0..1 + case % 4 {
            spharm::light::directional(1, rng.unit(), rng.range(0.1, 3.0), &mut c).unwrap();
        }
        spharm::light::ambient(1, rng.range(0.0, 0.3), &mut c).unwrap();
        let l = l1_of(&c);
        let e = |n: [f64; 3]| spharm::reconstruct::geomerics_irradiance(&l, n).unwrap();
        let lin = |n: [f64; 3]| spharm::irradiance(1, &c, n).unwrap();
        let min = dense_min(24, e);
        assert!(min >= 0.0, "case {case}: {min}");
        let mean = sphere_quad(e) / (4.0 * PI);
        let mean_lin = sphere_quad(lin) / (4.0 * PI);
        // q^p is not smooth at the antipode of R1 (p is not an integer): the product rule,
        // split at z = 0 only, converges to about 1e-10 there.
        assert_close!(mean, mean_lin, 1e-9 * mean_lin, "case {case} mean");
        // First moment: along the linear one's, magnitude R0 (1-a) p/(p+2).
        let m: Vec<f64> = (0..3)
            .map(|i| sphere_quad(|n| e(n) * n[i]) / (4.0 * PI))
            .collect();
        let ml: Vec<f64> = (0..3)
            .map(|i| sphere_quad(|n| lin(n) * n[i]) / (4.0 * PI))
            .collect();
        let (nm, nl) = (dot(&m, &m).sqrt(), dot(&ml, &ml).sqrt());
        let r = (3.0 * nl / 2.0) / mean_lin; // |E1|/(2 E0), E1 = 3 * first moment
        let (p, a) = (1.0 + 2.0 * r, (1.0 - r) / (1.0 + r));
        assert_close!(
            nm,
            mean_lin * (1.0 - a) * p / (p + 2.0),
            1e-9 * nm,
            "case {case} |m1|"
        );
        assert_close!(
            dot(&m, &ml) / (nm * nl),
            1.0,
            1e-12,
            "case {case} direction"
        );
        // Radiance form: non-negative, mean of the linear radiance.
        let rad = |n: [f64; 3]| spharm::reconstruct::geomerics_radiance(&l, n).unwrap();
        assert!(dense_min(24, rad) >= 0.0);
        let rmean = sphere_quad(rad) / (4.0 * PI);
        let want = c[0] * 0.5 / PI.sqrt();
        assert_close!(rmean, want, 1e-9 * want, "case {case} radiance mean");
    }
}

#[test]
fn geomerics_isotropic_equals_linear() {
    let l = [1.3f64, 0.0, 0.0, 0.0];
    let mut rng = Rng::new(84);
    for _ in 0..20 {
        let n = rng.unit();
        let lin = spharm::irradiance(1, &l, n).unwrap();
        assert_close!(
            spharm::reconstruct::geomerics_irradiance(&l, n).unwrap(),
            lin,
            4e-16 * lin,
            "E"
        );
        let rl = eval(1, &l, n);
        assert_close!(
            spharm::reconstruct::geomerics_radiance(&l, n).unwrap(),
            rl,
            4e-16 * rl,
            "L"
        );
    }
    // Near-isotropic: equal to first order in |L1|.
    let l = [1.0f64, 1e-7, -2e-7, 3e-7];
    let n = [0.0, 0.6, 0.8];
    let lin = spharm::irradiance(1, &l, n).unwrap();
    assert_close!(
        spharm::reconstruct::geomerics_irradiance(&l, n).unwrap(),
        lin,
        1e-12,
        "small r"
    );
}

#[test]
fn geomerics_delta_light_beats_linear() {
    let refs = records("reconstruct_geomerics.txt");
    let (lin_rms, lin_max, geo_rms, geo_max) = (refs[0][0], refs[0][1], refs[1][0], refs[1][1]);
    let w = [0.48, -0.6, 0.64];
    let mut c = vec![0.0; 4];
    spharm::light::directional(1, w, 1.0, &mut c).unwrap();
    let l = l1_of(&c);
    let exact = |n: [f64; 3]| dot(&n, &w).max(0.0);
    let geo = |n: [f64; 3]| spharm::reconstruct::geomerics_irradiance(&l, n).unwrap();
    let lin = |n: [f64; 3]| spharm::irradiance(1, &c, n).unwrap();
    let rms = |f: &dyn Fn([f64; 3]) -> f64| {
        (sphere_quad(|n| (f(n) - exact(n)).powi(2)) / (4.0 * PI)).sqrt()
    };
    // The quadrature is split at z = 0, not at the light's horizon: accurate to ~1e-5 here.
    let (rg, rl) = (rms(&geo), rms(&lin));
    eprintln!(
        "delta light irradiance RMS: geomerics {rg:.5} (mpmath {geo_rms:.5}), linear {rl:.5} (mpmath {lin_rms:.5}); max error geomerics {geo_max}, linear {lin_max}"
    );
    assert_close!(rg, geo_rms, 2e-3, "geomerics rms");
    assert_close!(rl, lin_rms, 2e-3, "linear rms");
    assert!(rg < 0.5 * rl);
    // Exactly ((1 + cos t)/2)^3 (a delta light has r = 1), checked along a meridian.
    for k in 0..=40 {
        let t = PI * k as f64 / 40.0;
        let n = rot_from_z(w, t);
        let q = 0.5 * (1.0 + t.cos());
        assert_close!(geo(n), q * q * q, 1e-14, "t {t}");
        let err = (geo(n) - exact(n)).abs();
        assert!(err <= geo_max + 1e-12);
    }
}

/// A unit direction at angle t from unit w.
fn rot_from_z(w: [f64; 3], t: f64) -> [f64; 3] {
    let a = if w[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let d = dot(&a, &w);
    let mut u = [a[0] - d * w[0], a[1] - d * w[1], a[2] - d * w[2]];
    let r = dot(&u, &u).sqrt();
    u = u.map(|v| v / r);
    [0, 1, 2].map(|i| t.cos() * w[i] + t.sin() * u[i])
}

// ---------------------------------------------------------------------------------------
// 4. ZH3
// ---------------------------------------------------------------------------------------

#[test]
fn zh3_is_exact_for_zonal_lighting() {
    let mut rng = Rng::new(85);
    for case in 0..10 {
        let w = rng.unit();
        let mut c = [0.0f64; 9];
        if case % 2 == 0 {
            spharm::light::directional(2, w, 2.5, &mut c).unwrap();
        } else {
            spharm::light::cone(2, w, 0.7, 1.5, &mut c).unwrap();
        }
        let z = spharm::reconstruct::zh3_fit(&c).unwrap();
        for i in 0..3 {
            assert_close!(z.axis[i], w[i], 1e-15, "axis {case}");
        }
        let back = z.to_l2();
        for k in 0..9 {
            assert_close!(back[k], c[k], 1e-15, "case {case} coefficient {k}");
        }
        for _ in 0..10 {
            let n = rng.unit();
            assert_close!(
                z.eval(n).unwrap(),
                dot(&c, &y2(n)),
                2e-15,
                "radiance {case}"
            );
            let e = spharm::irradiance(2, &c, n).unwrap();
            assert_close!(z.irradiance(n).unwrap(), e, 2e-15, "irradiance {case}");
        }
    }
}

#[test]
fn zh3_error_on_studio_scene() {
    let full = studio(2);
    let mut rgb = [0.0f64; 27];
    // Three channels of different colour balance of the studio lights.
    for ch in 0..3 {
        let mut c = vec![0.0; 9];
        let k = [1.0, 0.7, 0.4][ch];
        spharm::light::sphere(2, [0.6, -0.3, 0.74], 0.1, 2.0, 40.0 * k, &mut c).unwrap();
        spharm::light::sphere(2, [-0.7, 0.2, 0.2], 0.2, 3.0, 8.0 / k, &mut c).unwrap();
        spharm::light::cone(2, [0.0, 0.0, 1.0], 0.2, 3.0, &mut c).unwrap();
        rgb[9 * ch..9 * ch + 9].copy_from_slice(&c);
    }
    let c: [f64; 9] = full[..9].try_into().unwrap();
    let z = spharm::reconstruct::zh3_fit(&c).unwrap();
    // RMS over the sphere (by quadrature) of radiance and irradiance against full l <= 2,
    // and of plain l <= 1 for comparison; relative to the mean.
    let mean = c[0] * 0.5 / PI.sqrt();
    let l1: Vec<f64> = c[..4].iter().copied().chain([0.0; 5]).collect();
    let rms = |f: &dyn Fn([f64; 3]) -> f64| (sphere_quad(|n| f(n).powi(2)) / (4.0 * PI)).sqrt();
    let zr = rms(&|n| z.eval(n).unwrap() - dot(&c, &y2(n))) / mean;
    let l1r = rms(&|n| dot(&l1, &y2(n)) - dot(&c, &y2(n))) / mean;
    let ze =
        rms(&|n| z.irradiance(n).unwrap() - spharm::irradiance(2, &c, n).unwrap()) / (PI * mean);
    let l1e =
        rms(&|n| spharm::irradiance(1, &c, n).unwrap() - spharm::irradiance(2, &c, n).unwrap())
            / (PI * mean);
    eprintln!(
        "studio scene, RMS / mean against full l<=2: radiance ZH3 {zr:.4}, l<=1 {l1r:.4}; \
         irradiance ZH3 {ze:.5}, l<=1 {l1e:.5}"
    );
    // The zonal fit is the projection onto one band-2 function: never worse than dropping
    // band 2.
    assert!(zr <= l1r && ze <= l1e);
    // By Parseval the radiance error is the norm of the band-2 residual.
    let back = z.to_l2();
    let resid: f64 = (4..9).map(|k| (back[k] - c[k]).powi(2)).sum::<f64>().sqrt();
    assert_close!(zr * mean, resid / (4.0 * PI).sqrt(), 1e-9, "Parseval");

    // RGB: the shared axis is the luminance-weighted band-1 direction, and each channel is
    // its fit about that axis; per-channel axes are each channel's own fit.
    let w = spharm::reconstruct::REC709_LUMA;
    let shared = spharm::reconstruct::zh3_fit_rgb(&rgb, Some(w)).unwrap();
    let mut v = [0.0; 3];
    for ch in 0..3 {
        let s = &rgb[9 * ch..];
        for (i, k) in [3usize, 1, 2].into_iter().enumerate() {
            v[i] += w[ch] * s[k];
        }
    }
    let r = dot(&v, &v).sqrt();
    for ch in 0..3 {
        let s: [f64; 9] = rgb[9 * ch..9 * ch + 9].try_into().unwrap();
        for i in 0..3 {
            assert_close!(shared[ch].axis[i], v[i] / r, 1e-15, "shared axis");
        }
        assert_eq!(
            shared[ch],
            spharm::reconstruct::zh3_fit_axis(&s, v).unwrap()
        );
        let own = spharm::reconstruct::zh3_fit_rgb(&rgb, None).unwrap();
        assert_eq!(own[ch], spharm::reconstruct::zh3_fit(&s).unwrap());
        let own_err: f64 = (4..9).map(|k| (own[ch].to_l2()[k] - s[k]).powi(2)).sum();
        let sh_err: f64 = (4..9).map(|k| (shared[ch].to_l2()[k] - s[k]).powi(2)).sum();
        eprintln!(
            "channel {ch}: band-2 residual per-channel axis {:.4e}, shared axis {:.4e}",
            own_err.sqrt(),
            sh_err.sqrt()
        );
    }
    // f32 agrees with f64.
    let c32 = c.map(|v| v as f32);
    let z32 = spharm::reconstruct::zh3_fit(&c32).unwrap();
    assert_close!(z32.zonal, z.zonal, 1e-5 * z.zonal.abs(), "f32 zonal");
}

#[test]
fn zh3_errors_and_zero_band1() {
    let mut c = [0.0f64; 9];
    c[6] = 1.0;
    let z = spharm::reconstruct::zh3_fit(&c).unwrap();
    assert_eq!(z.axis, [0.0, 0.0, 1.0]);
    assert_close!(z.zonal, 1.0, 1e-15, "Y20 about +z");
    assert_eq!(
        spharm::reconstruct::zh3_fit_axis(&c, [0.0; 3]),
        Err(Error::ZeroVector)
    );
    c[0] = f64::INFINITY;
    assert_eq!(spharm::reconstruct::zh3_fit(&c), Err(Error::NonFinite));
    let z = spharm::reconstruct::Zh3 {
        l1: [1.0f64, 0.0, 0.0, 0.0],
        zonal: 0.0,
        axis: [0.0, 0.0, 1.0],
    };
    assert_eq!(z.eval([0.0; 3]), Err(Error::ZeroVector));
}

// ---------------------------------------------------------------------------------------
// 5. Dominant light
// ---------------------------------------------------------------------------------------

#[test]
fn dominant_light_of_a_delta_light() {
    let mut rng = Rng::new(86);
    for lmax in [1usize, 2, 4, 8] {
        let n = (lmax + 1) * (lmax + 1);
        for _ in 0..5 {
            let w = rng.unit();
            let rgb = [
                rng.range(0.1, 2.0),
                rng.range(0.1, 2.0),
                rng.range(0.1, 2.0),
            ];
            let mut c = vec![0.0; 3 * n];
            for ch in 0..3 {
                spharm::light::directional(lmax, w, rgb[ch], &mut c[ch * n..(ch + 1) * n]).unwrap();
            }
            let d = spharm::reconstruct::dominant_light(lmax, &c, spharm::reconstruct::REC709_LUMA)
                .unwrap();
            for i in 0..3 {
                assert_close!(d.dir[i], w[i], 2e-15, "dir lmax {lmax}");
                assert_close!(d.color[i], rgb[i], 4e-15 * rgb[i], "colour lmax {lmax}");
            }
            // Plus ambient a_c: the same direction, colour + 4 pi a_c / (lmax+1)^2.
            let amb = [0.3, 0.2, 0.1];
            for ch in 0..3 {
                spharm::light::ambient(lmax, amb[ch], &mut c[ch * n..(ch + 1) * n]).unwrap();
            }
            let d = spharm::reconstruct::dominant_light(lmax, &c, spharm::reconstruct::REC709_LUMA)
                .unwrap();
            for i in 0..3 {
                assert_close!(d.dir[i], w[i], 2e-15, "dir with ambient");
                let want = rgb[i] + 4.0 * PI * amb[i] / n as f64;
                assert_close!(d.color[i], want, 4e-15 * want, "colour with ambient");
            }
        }
    }
    let c = vec![0.0f64; 27];
    assert_eq!(
        spharm::reconstruct::dominant_light(2, &c, spharm::reconstruct::REC709_LUMA),
        Err(Error::ZeroVector)
    );
    assert_eq!(
        spharm::reconstruct::dominant_light(0, &c, spharm::reconstruct::REC709_LUMA),
        Err(Error::Domain)
    );
    assert_eq!(
        spharm::reconstruct::dominant_light(2, &c[..26], spharm::reconstruct::REC709_LUMA),
        Err(Error::BufferTooSmall {
            needed: 27,
            got: 26
        })
    );
}
