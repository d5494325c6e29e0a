//! Property tests (proptest) of the identities the library promises, over random band
//! limits, coefficients, directions and rotations, and of its error contract over
//! arbitrary inputs: every fallible function returns `Ok` or `Err` (never panics, with
//! the test profile's overflow checks and debug assertions on), writes nothing on `Err`,
//! and returns finite values where its docs promise them.
//!
//! - rotation preserves band energy; rotation composes (`R2 (R1 a) = (R2 R1) a`) and
//!   inverts; rotated coefficients describe the rotated function;
//! - Funk-Hecke convolution commutes with rotation;
//! - projecting an evaluated band-limited function (quadrature callback) returns its
//!   coefficients, and nothing in the bands above;
//! - every convention conversion round-trips within 1 ulp per coefficient, or refuses with
//!   `Overflow` and writes nothing;
//! - the error contract of every fallible entry point.
//!
//! Case counts are modest so that the file runs in a few seconds; `PROPTEST_CASES=N`
//! raises them all for a longer search. Failures are not persisted to files: a failure
//! found here becomes an explicit regression test below.
mod support;

use proptest::prelude::*;
use proptest::sample::select;
use spharm::{Error, LMAX_LIMIT};
use std::f64::consts::PI;
use support::{band_norm, rotation_from};

type Mat = [f64; 9];

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(cases),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn count(lmax: usize) -> usize {
    (lmax + 1) * (lmax + 1)
}

fn band<T>(y: &[T], l: usize) -> &[T] {
    &y[l * l..(l + 1) * (l + 1)]
}

fn energy(c: &[f64], l: usize) -> f64 {
    band(c, l).iter().map(|v| v * v).sum()
}

fn norm(c: &[f64]) -> f64 {
    c.iter().map(|v| v * v).sum::<f64>().sqrt()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn mat_mul(a: &Mat, b: &Mat) -> Mat {
    let mut c = [0.0; 9];
    for i in 0..3 {
        for j in 0..3 {
            c[3 * i + j] = (0..3).map(|k| a[3 * i + k] * b[3 * k + j]).sum();
        }
    }
    c
}

fn transpose(a: &Mat) -> Mat {
    [a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]]
}

fn apply(a: &Mat, d: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| a[3 * i] * d[0] + a[3 * i + 1] * d[1] + a[3 * i + 2] * d[2])
}

/// Random rotations, and the awkward ones: identity, half and quarter turns about the axes
/// (Euler beta = 0 and pi, the gimbal cases).
fn rotation() -> impl Strategy<Value = Mat> {
    let special: Vec<Mat> = vec![
        [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
        [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0],
        [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0],
    ];
    prop_oneof![
        6 => (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64).prop_map(|(a, b, c)| rotation_from(a, b, c)),
        1 => select(special),
    ]
}

fn coeffs(lmax: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(-1.0..1.0f64, count(lmax))
}

fn lmax_and_coeffs(max: usize) -> impl Strategy<Value = (usize, Vec<f64>)> {
    (0..=max).prop_flat_map(|l| (Just(l), coeffs(l)))
}

fn unit_dir() -> impl Strategy<Value = [f64; 3]> {
    (-1.0..=1.0f64, -PI..PI).prop_map(|(z, p)| {
        let s = ((1.0 - z) * (1.0 + z)).sqrt();
        [s * p.cos(), s * p.sin(), z]
    })
}

/// `sum_k c_k Y_k(d)`.
fn eval_fn(lmax: usize, c: &[f64], d: [f64; 3]) -> f64 {
    let mut y = vec![0.0; count(lmax)];
    spharm::eval(lmax, d, &mut y).unwrap();
    y.iter().zip(c).map(|(a, b)| a * b).sum()
}

fn rotated(lmax: usize, r: &Mat, a: &[f64]) -> Vec<f64> {
    let mut b = vec![0.0; a.len()];
    spharm::rotate::by_matrix(lmax, r, a, &mut b).unwrap();
    b
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn rotation_preserves_band_energy((lmax, a) in lmax_and_coeffs(16), r in rotation()) {
        let b = rotated(lmax, &r, &a);
        for l in 0..=lmax {
            let (ea, eb) = (energy(&a, l), energy(&b, l));
            // Band energies are preserved to about l ulp (rotate's docs: 1.1e-14 at l = 32).
            prop_assert!((ea - eb).abs() <= 1e-14 * (1.0 + l as f64) * ea.max(1e-300),
                "l = {l}: {ea:e} -> {eb:e}");
        }
    }

    #[test]
    fn rotation_preserves_band_energy_f32((lmax, a) in lmax_and_coeffs(12), r in rotation()) {
        let r32 = r.map(|v| v as f32);
        let a32: Vec<f32> = a.iter().map(|&v| v as f32).collect();
        let mut b32 = vec![0.0f32; a32.len()];
        spharm::rotate::by_matrix(lmax, &r32, &a32, &mut b32).unwrap();
        for l in 0..=lmax {
            let e = |c: &[f32]| band(c, l).iter().map(|&v| (v as f64).powi(2)).sum::<f64>();
            let (ea, eb) = (e(&a32), e(&b32));
            prop_assert!((ea - eb).abs() <= 2e-6 * (1.0 + l as f64) * ea.max(1e-30),
                "l = {l}: {ea:e} -> {eb:e}");
        }
    }

    #[test]
    fn rotation_composes_and_inverts(
        (lmax, a) in lmax_and_coeffs(12), r1 in rotation(), r2 in rotation(),
    ) {
        let two_steps = rotated(lmax, &r2, &rotated(lmax, &r1, &a));
        let one_step = rotated(lmax, &mat_mul(&r2, &r1), &a);
        let scale = norm(&a).max(1e-300);
        prop_assert!(max_diff(&two_steps, &one_step) <= 1e-13 * scale);
        let back = rotated(lmax, &transpose(&r1), &rotated(lmax, &r1, &a));
        prop_assert!(max_diff(&back, &a) <= 1e-13 * scale);
    }

    // The defining identity: sum_k b_k Y_k(R d) = sum_k a_k Y_k(d).
    #[test]
    fn rotated_coefficients_describe_the_rotated_function(
        (lmax, a) in lmax_and_coeffs(10), r in rotation(), d in unit_dir(),
    ) {
        let b = rotated(lmax, &r, &a);
        let (fa, fb) = (eval_fn(lmax, &a, d), eval_fn(lmax, &b, apply(&r, d)));
        prop_assert!((fa - fb).abs() <= 1e-13 * norm(&a) * band_norm(lmax).max(1.0) * 4.0,
            "{fa} vs {fb}");
    }

    // Funk-Hecke: a zonal kernel acts per band by a factor, and rotation mixes only within
    // a band, so the two commute.
    #[test]
    fn convolution_commutes_with_rotation(
        (lmax, a) in lmax_and_coeffs(12),
        kernel in prop::collection::vec(-2.0..2.0f64, 13),
        r in rotation(),
    ) {
        let kernel = &kernel[..=lmax];
        let mut conv_then_rot = a.clone();
        spharm::irradiance::convolve(lmax, &mut conv_then_rot, kernel).unwrap();
        let conv_then_rot = rotated(lmax, &r, &conv_then_rot);
        let mut rot_then_conv = rotated(lmax, &r, &a);
        spharm::irradiance::convolve(lmax, &mut rot_then_conv, kernel).unwrap();
        prop_assert!(max_diff(&conv_then_rot, &rot_then_conv) <= 1e-13 * norm(&a).max(1e-300) * 8.0);
    }

    // Projection by quadrature (Gauss-Legendre in z times a uniform rule in phi) is exact
    // for band-limited functions: projecting f = sum c_k Y_k onto lmax_out >= lmax bands
    // returns c, and zeros above, when 2 nodes - 1 - lmax_out >= lmax.
    #[test]
    fn projection_of_an_evaluated_function_returns_its_coefficients(
        (lmax, c) in lmax_and_coeffs(8), extra in 0usize..=3, more_nodes in 0usize..=3,
    ) {
        let lmax_out = lmax + extra;
        let nodes = (lmax + lmax_out + 2).div_ceil(2) + more_nodes;
        let mut out = vec![f64::NAN; count(lmax_out)];
        spharm::project::function(lmax_out, nodes, |d| eval_fn(lmax, &c, d), &mut out).unwrap();
        let scale = norm(&c).max(1e-300);
        for (k, &o) in out.iter().enumerate() {
            let want = c.get(k).copied().unwrap_or(0.0);
            prop_assert!((o - want).abs() <= 1e-13 * scale, "k = {k}: {o} vs {want}");
        }
    }

    // The same through samples: weighted samples at the quadrature points (weights from
    // spharm::quadrature::gauss_legendre) reproduce the coefficients.
    #[test]
    fn sample_projection_at_quadrature_points_returns_the_coefficients(
        (lmax, c) in lmax_and_coeffs(6),
    ) {
        let nodes = lmax + 1;
        let (mut dirs, mut values, mut weights) = (vec![], vec![], vec![]);
        for i in 0..nodes {
            let (z, wz) = spharm::quadrature::gauss_legendre(nodes, i).unwrap();
            let s = ((1.0 - z) * (1.0 + z)).sqrt();
            for j in 0..2 * nodes {
                let p = PI * j as f64 / nodes as f64;
                let d = [s * p.cos(), s * p.sin(), z];
                dirs.push(d);
                values.push(eval_fn(lmax, &c, d));
                weights.push(wz * PI / nodes as f64);
            }
        }
        let mut out = vec![f64::NAN; count(lmax)];
        spharm::project::samples(lmax, &dirs, &values, &weights, &mut out).unwrap();
        prop_assert!(max_diff(&out, &c) <= 1e-13 * norm(&c).max(1e-300));
    }
}

// ---------------------------------------------------------------------------------------
// Conversions between conventions
// ---------------------------------------------------------------------------------------

type Conv = fn(usize, &mut [f64]) -> Result<(), Error>;
type Conv32 = fn(usize, &mut [f32]) -> Result<(), Error>;

const CONVERSIONS: [(&str, Conv, Conv); 6] = [
    (
        "condon_shortley",
        spharm::convention::to_condon_shortley,
        spharm::convention::from_condon_shortley,
    ),
    (
        "four_pi",
        spharm::convention::to_four_pi,
        spharm::convention::from_four_pi,
    ),
    (
        "schmidt",
        spharm::convention::to_schmidt,
        spharm::convention::from_schmidt,
    ),
    (
        "unnormalized",
        spharm::convention::to_unnormalized,
        spharm::convention::from_unnormalized,
    ),
    (
        "sn3d",
        spharm::convention::to_sn3d,
        spharm::convention::from_sn3d,
    ),
    (
        "n3d",
        spharm::convention::to_n3d,
        spharm::convention::from_n3d,
    ),
];

const CONVERSIONS32: [(&str, Conv32, Conv32); 6] = [
    (
        "condon_shortley",
        spharm::convention::to_condon_shortley,
        spharm::convention::from_condon_shortley,
    ),
    (
        "four_pi",
        spharm::convention::to_four_pi,
        spharm::convention::from_four_pi,
    ),
    (
        "schmidt",
        spharm::convention::to_schmidt,
        spharm::convention::from_schmidt,
    ),
    (
        "unnormalized",
        spharm::convention::to_unnormalized,
        spharm::convention::from_unnormalized,
    ),
    (
        "sn3d",
        spharm::convention::to_sn3d,
        spharm::convention::from_sn3d,
    ),
    (
        "n3d",
        spharm::convention::to_n3d,
        spharm::convention::from_n3d,
    ),
];

/// Coefficients of every magnitude: ordinary, tiny, huge, subnormal, zero.
fn wide_coeffs(lmax: usize) -> impl Strategy<Value = Vec<f64>> {
    let value = prop_oneof![
        4 => -1.0..1.0f64,
        2 => (-300i32..=300, -1.0..1.0f64).prop_map(|(e, m)| m * 10f64.powi(e)),
        1 => select(vec![0.0, -0.0, f64::MAX, -f64::MAX, f64::MIN_POSITIVE, 5e-324, 1e308]),
    ];
    prop::collection::vec(value, count(lmax))
}

fn ulp64(x: f64) -> f64 {
    let a = x.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

fn ulp32(x: f32) -> f32 {
    let a = x.abs();
    f32::from_bits(a.to_bits() + 1) - a
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

fn same_bits32(a: &[f32], b: &[f32]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

proptest! {
    #![proptest_config(config(192))]

    // to then from returns every coefficient within 1 ulp whenever the intermediate is a
    // normal number (convert.rs: one multiplication and one division by the same rounded
    // factor); otherwise each step is Ok or an Overflow that leaves the slice untouched.
    #[test]
    fn conversions_round_trip((lmax, c) in (0usize..=24).prop_flat_map(|l| (Just(l), wide_coeffs(l)))) {
        for (name, to, from) in CONVERSIONS {
            let mut v = c.clone();
            match to(lmax, &mut v) {
                Err(e) => {
                    prop_assert_eq!(e, Error::Overflow, "{}", name);
                    prop_assert!(same_bits(&v, &c), "{}: written on error", name);
                    continue;
                }
                Ok(()) => prop_assert!(v.iter().all(|x| x.is_finite()), "{}", name),
            }
            // Round trips are promised where no intermediate is subnormal or flushed to 0.
            let normal = v.iter().zip(&c).all(|(&x, &a)| (x == 0.0 && a == 0.0) || x.abs() >= f64::MIN_POSITIVE);
            let mid = v.clone();
            match from(lmax, &mut v) {
                Err(e) => {
                    prop_assert_eq!(e, Error::Overflow, "{}: back", name);
                    prop_assert!(same_bits(&v, &mid), "{}: written on error", name);
                }
                Ok(()) if normal => {
                    for (k, (&b, &a)) in v.iter().zip(&c).enumerate() {
                        prop_assert!((b - a).abs() <= ulp64(a), "{}: k = {}: {:e} -> {:e} -> {:e}", name, k, a, mid[k], b);
                    }
                }
                Ok(()) => prop_assert!(v.iter().all(|x| x.is_finite())),
            }
        }
    }

    #[test]
    fn conversions_round_trip_f32((lmax, c) in (0usize..=12).prop_flat_map(|l| (Just(l), coeffs(l)))) {
        let c: Vec<f32> = c.iter().map(|&v| v as f32).collect();
        for (name, to, from) in CONVERSIONS32 {
            let mut v = c.clone();
            to(lmax, &mut v).unwrap();
            let normal = v.iter().zip(&c).all(|(&x, &a)| (x == 0.0 && a == 0.0) || x.abs() >= f32::MIN_POSITIVE);
            from(lmax, &mut v).unwrap();
            if normal {
                for (k, (&b, &a)) in v.iter().zip(&c).enumerate() {
                    prop_assert!((b - a).abs() <= ulp32(a), "{}: k = {}: {:e} -> {:e}", name, k, a, b);
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// The error contract over arbitrary inputs
// ---------------------------------------------------------------------------------------

/// Any f64: NaN, infinities, subnormals, zeros, the extremes and ordinary values.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => any::<f64>(),
        3 => -4.0..4.0f64,
        2 => select(vec![
            0.0, -0.0, 1.0, -1.0, 0.5, PI, -PI, f64::NAN, f64::INFINITY, f64::NEG_INFINITY,
            f64::MAX, f64::MIN, f64::MIN_POSITIVE, 5e-324, -5e-324, 1e300, -1e-300,
            1.0 + f64::EPSILON, -1.0 - f64::EPSILON,
        ]),
    ]
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => any::<f32>(),
        3 => -4.0..4.0f32,
        2 => select(vec![
            0.0f32, -0.0, 1.0, -1.0, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, f32::MAX,
            f32::MIN, f32::MIN_POSITIVE, 1e-45, 1.0 + f32::EPSILON,
        ]),
    ]
}

fn any_dir() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        3 => [any_f64(), any_f64(), any_f64()],
        1 => unit_dir(),
        1 => Just([0.0, 0.0, 0.0]),
    ]
}

/// Band limits: small ones that compute, and the ones at and beyond the limits.
fn any_lmax() -> impl Strategy<Value = usize> {
    prop_oneof![
        8 => 0usize..=12,
        1 => select(vec![
            LMAX_LIMIT - 1, LMAX_LIMIT, LMAX_LIMIT + 1, 1 << (usize::BITS / 2), usize::MAX / 2, usize::MAX,
        ]),
    ]
}

fn any_buf() -> impl Strategy<Value = Vec<f64>> {
    prop_oneof![
        2 => prop::collection::vec(any_f64(), 0..=200),
        1 => prop::collection::vec(-1.0..1.0f64, 0..=200),
    ]
}

/// The order of arguments: any isize, mostly near the valid range.
fn any_m() -> impl Strategy<Value = isize> {
    prop_oneof![4 => -14isize..=14, 1 => any::<isize>()]
}

/// Checks the contract of one call that may write `outs` (given before and after): on
/// `Err` nothing was written.
fn untouched_on_err<R>(r: &Result<R, Error>, before: &[&[f64]], after: &[&[f64]]) -> bool {
    r.is_ok() || before.iter().zip(after).all(|(b, a)| same_bits(b, a))
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn moderate(v: &[f64]) -> bool {
    v.iter().all(|x| x.abs() <= 1e100)
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn basis_entry_points_never_panic(
        lmax in any_lmax(), dir in any_dir(), out in any_buf(),
        theta in any_f64(), phi in any_f64(), dirs in prop::collection::vec(any_dir(), 0..=4),
    ) {
        if let Ok(u) = spharm::basis::normalize(dir) {
            prop_assert!(all_finite(&u));
            let n2: f64 = u.iter().map(|c| c * c).sum();
            prop_assert!((n2 - 1.0).abs() <= 8.0 * f64::EPSILON, "|u|^2 = {}", n2);
        }
        let mut o = out.clone();
        let r = spharm::eval(lmax, dir, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        if r.is_ok() {
            let n = count(lmax);
            prop_assert!(same_bits(&o[n..], &out[n..]), "tail written");
            for l in 0..=lmax {
                for &v in band(&o, l) {
                    prop_assert!(v.is_finite() && v.abs() <= band_norm(l) * (1.0 + 1e-12));
                }
            }
        }
        let mut o = out.clone();
        let r = spharm::eval_unit(lmax, dir, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        let mut o = out.clone();
        let r = spharm::basis::eval_batch(lmax, &dirs, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        if r.is_ok() {
            prop_assert!(all_finite(&o[..count(lmax) * dirs.len()]));
        }
        let mut o = out.clone();
        let r = spharm::basis::eval_angles(lmax, theta, phi, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        if r.is_ok() {
            prop_assert!(all_finite(&o[..count(lmax)]));
        }
        if let Ok(d) = spharm::basis::direction(theta, phi) {
            prop_assert!(all_finite(&d));
        }
        let r: Result<[f64; 16], Error> = spharm::eval_const(dir);
        if let Ok(y) = r {
            prop_assert!(all_finite(&y));
        }
        let r: Result<[f64; 25], Error> = spharm::basis::eval_angles_const(theta, phi);
        if let Ok(y) = r {
            prop_assert!(all_finite(&y));
        }
    }

    #[test]
    fn basis_entry_points_never_panic_f32(
        lmax in any_lmax(), dir in [any_f32(), any_f32(), any_f32()],
        out in prop::collection::vec(any_f32(), 0..=200),
    ) {
        let mut o = out.clone();
        let r = spharm::eval(lmax, dir, &mut o);
        prop_assert!(r.is_ok() || same_bits32(&o, &out));
        if r.is_ok() {
            for l in 0..=lmax {
                for &v in band(&o, l) {
                    prop_assert!(v.is_finite() && (v as f64).abs() <= band_norm(l) * (1.0 + 1e-5));
                }
            }
        }
        let mut o = out.clone();
        let r = spharm::basis::eval_batch(lmax, &[dir, [1.0, 0.0, 0.0]], &mut o);
        prop_assert!(r.is_ok() || same_bits32(&o, &out));
    }

    #[test]
    fn legendre_and_complex_never_panic(
        l in any_lmax(), m in any_m(), x in any_f64(), theta in any_f64(), phi in any_f64(),
    ) {
        if let Ok(v) = spharm::legendre::nlm(l, m, x) {
            prop_assert!(v.is_finite() && v.abs() <= (l as f64 + 0.5).sqrt() * (1.0 + 1e-12),
                "N_{}^{}({}) = {}", l, m, x, v);
        }
        if let Ok(v) = spharm::legendre::plm(l, m, x) {
            prop_assert!(v.is_finite(), "P_{}^{}({}) = {}", l, m, x, v);
        }
        if let Ok(v) = spharm::legendre::nlm(l, m, x as f32) {
            prop_assert!(v.is_finite());
        }
        if let Ok(v) = spharm::legendre::plm(l, m, x as f32) {
            prop_assert!(v.is_finite());
        }
        if let Ok(y) = spharm::legendre::ylm(l, m, theta, phi) {
            // Any finite azimuth (the product m phi used to overflow to NaN: stress.rs,
            // `regression_complex_finite_at_huge_finite_azimuths`).
            prop_assert!(y.re.is_finite() && y.im.is_finite(), "Y_{}^{}({}, {})", l, m, theta, phi);
            prop_assert!(y.re.hypot(y.im) <= band_norm(l) * (1.0 + 1e-12));
        }
        if let Ok(y) = spharm::legendre::ylm(l, m, theta as f32, phi as f32) {
            prop_assert!(y.re.is_finite() && y.im.is_finite(), "f32 Y_{}^{}({}, {})", l, m, theta, phi);
        }
        if let Ok(a) = spharm::irradiance::lambert::<f64>(l) {
            prop_assert!(a.is_finite() && a.abs() <= PI);
        }
        if let Ok(a) = spharm::irradiance::lambert::<f32>(l) {
            prop_assert!(a.is_finite());
        }
    }

    #[test]
    fn lighting_entry_points_never_panic(
        lmax in any_lmax(), dir in any_dir(), light in any_buf(), coeffs in any_buf(),
        a in any_f64(), b in any_f64(), c in any_f64(), out in any_buf(),
        normals in prop::collection::vec(any_dir(), 0..=4),
    ) {
        let r = spharm::irradiance(lmax, &light, dir);
        if let Ok(e) = r {
            if moderate(&light) {
                prop_assert!(e.is_finite());
            }
        }
        let mut o = out.clone();
        let r = spharm::irradiance::eval_batch(lmax, &light, &normals, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        if let Ok(n) = spharm::irradiance::bands_for_tolerance(
            lmax,
            &light,
            1,
            spharm::irradiance::ErrorMeasure::Rms,
            spharm::irradiance::Tolerance::Absolute(a),
        ) {
            prop_assert!(n <= lmax);
        }
        let mut k = coeffs.clone();
        let r = spharm::irradiance::convolve(lmax, &mut k, &light);
        prop_assert!(untouched_on_err(&r, &[&coeffs], &[&k]));
        type Project = fn(usize, [f64; 3], f64, f64, f64, &mut [f64]) -> Result<(), Error>;
        let projections: [(&str, Project); 5] = [
            ("project_ambient", |l, _, a, _, _, o| spharm::light::ambient(l, a, o)),
            ("project_directional", |l, d, a, _, _, o| spharm::light::directional(l, d, a, o)),
            ("project_cone", |l, d, a, b, _, o| spharm::light::cone(l, d, a, b, o)),
            ("project_sphere_light", |l, d, a, b, c, o| spharm::light::sphere(l, d, a, b, c, o)),
            ("project_hemisphere", |l, d, a, b, _, o| spharm::light::hemisphere(l, d, a, b, o)),
        ];
        for (name, f) in projections {
            let mut o = coeffs.clone();
            let r = f(lmax, dir, a, b, c, &mut o);
            prop_assert!(untouched_on_err(&r, &[&coeffs], &[&o]), "{}", name);
            if r.is_ok() && moderate(&coeffs) && moderate(&[a, b, c]) {
                prop_assert!(all_finite(&o[..count(lmax)]), "{}: {:?}", name, o);
            }
        }
        // Every band limit, up to usize::MAX (whose lmax + 1 used to overflow:
        // `regression_zonal_coeffs_at_usize_max`).
        let mut o = out.clone();
        let mut calls = 0usize;
        let r = spharm::irradiance::zonal_coeffs(lmax, |x| { calls += 1; a * x + b }, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        if r.is_err() {
            // Every error is found before the kernel runs, except the kernel's own and an
            // overflow of its (finite) values.
            prop_assert!(
                calls == 0 || r == Err(Error::Callback) || r == Err(Error::Overflow),
                "{:?} after {} calls", r, calls
            );
        }
        if lmax <= 12 && lmax < out.len() && a.abs() <= 1e300 && b.abs() <= 1e300 {
            // A finite kernel of a valid band limit into a long enough slice succeeds.
            prop_assert!(r.is_ok(), "{:?}", r);
        }
    }

    #[test]
    fn projection_entry_points_never_panic(
        lmax in any_lmax(), nodes in prop_oneof![4 => 0usize..=10, 1 => select(vec![(1 << 24) + 1, usize::MAX])],
        value in any_f64(), out in any_buf(), pixels in any_buf(),
        w in prop_oneof![3 => 0usize..=6, 1 => select(vec![usize::MAX, 1 << (usize::BITS * 5 / 8)])],
        h in prop_oneof![3 => 0usize..=6, 1 => select(vec![usize::MAX, 1 << (usize::BITS * 5 / 8)])],
        ch in prop_oneof![3 => 0usize..=3, 1 => select(vec![usize::MAX, 1 << (usize::BITS * 5 / 8)])],
        dirs in prop::collection::vec(any_dir(), 0..=4), weights in any_buf(),
    ) {
        let mut o = out.clone();
        // A callback that returns garbage in part of the sphere, the same at every call (one
        // that changes its answers between calls may leave out partly written, documented).
        let r = spharm::project::function(lmax, nodes, |d| {
            if d[0] > 0.3 { value } else { d[2] }
        }, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        if r.is_ok() && value.abs() <= 1e300 {
            prop_assert!(all_finite(&o[..count(lmax)]));
        }
        let mut o = out.clone();
        let r = spharm::project::samples(lmax, &dirs, &pixels, &weights, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        let mut o = out.clone();
        let r = spharm::project::equirect(lmax, w, h, &pixels, ch, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
        // Channel counts up to usize::MAX (6 * channels used to overflow:
        // `regression_project_cubemap_huge_channel_count`).
        let mut o = out.clone();
        let r = spharm::project::cubemap(lmax, w, &pixels, ch, &mut o);
        prop_assert!(untouched_on_err(&r, &[&out], &[&o]));
    }

    #[test]
    fn coefficient_and_rotation_entry_points_never_panic(
        lmax in any_lmax(), a in any_buf(), b in any_buf(), t in any_f64(),
        rot in prop_oneof![
            2 => [any_f64(), any_f64(), any_f64(), any_f64(), any_f64(), any_f64(), any_f64(), any_f64(), any_f64()],
            2 => rotation(),
            1 => (rotation(), -1e-11..1e-11f64).prop_map(|(mut r, e)| { r[4] += e; r }),
            1 => rotation().prop_map(|r| r.map(|v| -v)),
        ],
    ) {
        let _ = spharm::coeffs::dot_bands(lmax, &a, &b);
        let mut x = a.clone();
        let r = spharm::coeffs::add_bands(lmax, &mut x, &b);
        prop_assert!(untouched_on_err(&r, &[&a], &[&x]));
        let mut o = b.clone();
        let r = spharm::rotate::by_matrix(lmax, &rot, &a, &mut o);
        prop_assert!(untouched_on_err(&r, &[&b], &[&o]));
        // Ok exactly when every check passes, the documented range included
        // (max |a| (2 lmax + 1) at most half the largest finite value).
        let valid = spharm::count(lmax).filter(|_| lmax <= LMAX_LIMIT).is_some_and(|n| {
            a.len() >= n && b.len() >= n && all_finite(&a[..n]) && spharm::rotate::check_matrix(&rot).is_ok()
                && a[..n].iter().fold(0.0f64, |m, v| m.max(v.abs())) * (2 * lmax + 1) as f64
                    <= 0.5 * f64::MAX
        });
        prop_assert_eq!(r.is_ok(), valid, "{:?}", r);
        if r.is_ok() && moderate(&a) {
            let n = count(lmax);
            prop_assert!(all_finite(&o[..n]));
            for l in 0..=lmax {
                let (ea, eb) = (energy(&a, l), energy(&o, l));
                prop_assert!((ea - eb).abs() <= 1e-11 * ea + 1e-290, "l = {}: {} -> {}", l, ea, eb);
            }
        }
        let mut o = b.clone();
        let r = spharm::rotate::about_z(lmax, t, &a, &mut o);
        prop_assert!(untouched_on_err(&r, &[&b], &[&o]));
        if r.is_ok() && moderate(&a) {
            prop_assert!(all_finite(&o[..count(lmax)]));
        }
        let r: Result<[f64; 9], Error> = spharm::rotate::by_matrix_const(&rot, &[t; 9]);
        if let Ok(v) = r {
            if t.abs() <= 1e100 {
                prop_assert!(all_finite(&v));
            }
        }
    }

    #[test]
    fn conversion_and_window_entry_points_never_panic(
        lmax in any_lmax(), c in any_buf(), w in any_buf(), cutoff in prop_oneof![0usize..=20, Just(usize::MAX)],
        delta in any_f64(),
    ) {
        for (name, to, from) in CONVERSIONS {
            for f in [to, from] {
                let mut v = c.clone();
                let r = f(lmax, &mut v);
                prop_assert!(untouched_on_err(&r, &[&c], &[&v]), "{}", name);
                if r.is_ok() {
                    prop_assert!(all_finite(&v[..count(lmax)]), "{}", name);
                }
            }
        }
        type Window = fn(usize, usize, f64, &mut [f64]) -> Result<(), Error>;
        let windows: [(&str, Window); 4] = [
            ("hann_window", |l, c, _, o| spharm::window::hann(l, c, o)),
            ("lanczos_window", |l, c, _, o| spharm::window::lanczos(l, c, o)),
            ("cesaro_window", |l, c, d, o| spharm::window::cesaro(l, c, d, o)),
            ("non_negative_delta_window", |l, _, _, o| spharm::window::non_negative_delta(l, o)),
        ];
        for (name, f) in windows {
            let mut o = w.clone();
            let r = f(lmax, cutoff, delta, &mut o);
            prop_assert!(untouched_on_err(&r, &[&w], &[&o]), "{}", name);
            if r.is_ok() {
                // Every window is in [0, 1] with w_0 = 1.
                prop_assert!(o[..=lmax].iter().all(|&x| (0.0..=1.0).contains(&x)), "{}: {:?}", name, &o[..=lmax]);
                prop_assert_eq!(o[0], 1.0, "{}", name);
            }
        }
        let mut v = c.clone();
        let r = spharm::window::apply(lmax, &mut v, &w);
        prop_assert!(untouched_on_err(&r, &[&c], &[&v]));
    }
}

// ---------------------------------------------------------------------------------------
// Regressions of bugs found here (fixed in 7838c94 and 9a8f280)
// ---------------------------------------------------------------------------------------

// `project_cubemap` computed `6 * channels` unchecked: for `channels > usize::MAX / 6` it
// panicked ("attempt to multiply with overflow") with overflow checks on and wrapped
// without. Expected, and now given: `Err(Error::BadImage)`.
#[test]
fn regression_project_cubemap_huge_channel_count() {
    let r = std::panic::catch_unwind(|| {
        spharm::project::cubemap::<f64>(0, 1, &[], usize::MAX, &mut [])
    });
    assert_eq!(r.ok(), Some(Err(Error::BadImage)));
    let r = std::panic::catch_unwind(|| {
        spharm::project::cubemap::<f32>(2, 3, &[0.0; 64], usize::MAX / 6 + 1, &mut [0.0; 9])
    });
    assert_eq!(r.ok(), Some(Err(Error::BadImage)));
}

// `zonal_coeffs` ran its whole quadrature, calling the kernel at every node, before it
// looked at `out`: with `out.len() <= lmax` it returned `BufferTooSmall` only after
// O((lmax + 64)^2) work (minutes at lmax = 65535). Now the length comes first.
#[test]
fn regression_zonal_coeffs_checks_out_before_the_kernel() {
    let mut calls = 0usize;
    let mut out = [0.0f64; 1];
    let r = spharm::irradiance::zonal_coeffs(
        1000,
        |x| {
            calls += 1;
            x
        },
        &mut out,
    );
    assert!(matches!(r, Err(Error::BufferTooSmall { .. })), "{r:?}");
    assert_eq!(
        calls, 0,
        "the kernel was called {calls} times for a too-short out"
    );
}

// Found by `lighting_entry_points_never_panic` after 7838c94, fixed in 9a8f280: the new
// length check in `zonal_coeffs`, `prefix_mut(out, lmax + 1)`, overflowed for
// `lmax = usize::MAX` ("attempt to add with overflow" with overflow checks on).
#[test]
fn regression_zonal_coeffs_at_usize_max() {
    let r = std::panic::catch_unwind(|| {
        spharm::irradiance::zonal_coeffs(usize::MAX, |x: f64| x, &mut [0.0; 4])
    });
    assert_eq!(r.ok(), Some(Err(Error::LmaxTooLarge)));
}
