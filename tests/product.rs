//! The product of SH functions (`multiply`, `multiply_const`, `multiply_l2`) against exact
//! products (real Gaunt coefficients from Racah's 3j formula, `tests/data/product.txt`,
//! generator `tests/data/generate_product.py`), against projection of the pointwise
//! product by an independent quadrature, and by the identities a product satisfies.
//!
//! `cargo test --release --test product -- --nocapture` prints the measured errors.
mod support;

use spharm::product::{multiply, multiply_const, multiply_l2, multiply_matrix};
use spharm::{Coeffs, Error};
use std::f64::consts::PI;
use support::{Rng, gauss_legendre};

fn count(l: usize) -> usize {
    (l + 1) * (l + 1)
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn random(rng: &mut Rng, l: usize) -> Vec<f64> {
    (0..count(l)).map(|_| rng.range(-1.0, 1.0)).collect()
}

fn product(la: usize, a: &[f64], lb: usize, b: &[f64], lc: usize) -> Vec<f64> {
    let mut c = vec![0.0; count(lc)];
    multiply(la, a, lb, b, lc, &mut c).unwrap();
    c
}

fn product_f32(la: usize, a: &[f64], lb: usize, b: &[f64], lc: usize) -> Vec<f64> {
    let a: Vec<f32> = a.iter().map(|&v| v as f32).collect();
    let b: Vec<f32> = b.iter().map(|&v| v as f32).collect();
    let mut c = vec![0.0f32; count(lc)];
    multiply(la, &a, lb, &b, lc, &mut c).unwrap();
    c.into_iter().map(f64::from).collect()
}

/// max_k |got_k - want_k|.
fn max_diff(got: &[f64], want: &[f64]) -> f64 {
    assert_eq!(got.len(), want.len());
    got.iter()
        .zip(want)
        .map(|(g, w)| (g - w).abs())
        .fold(0.0, f64::max)
}

struct Case {
    la: usize,
    a: Vec<f64>,
    lb: usize,
    b: Vec<f64>,
    lc: usize,
    c: Vec<f64>,
}

fn reference_cases() -> Vec<Case> {
    let path = format!("{}/tests/data/product.txt", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let rows: Vec<(usize, Vec<f64>)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let mut it = l.split_whitespace().skip(1);
            let lmax: usize = it.next().unwrap().parse().unwrap();
            let v: Vec<f64> = it.map(|x| x.parse().unwrap()).collect();
            assert_eq!(v.len(), count(lmax), "{l}");
            (lmax, v)
        })
        .collect();
    assert_eq!(rows.len() % 3, 0);
    rows.chunks(3)
        .map(|r| Case {
            la: r[0].0,
            a: r[0].1.clone(),
            lb: r[1].0,
            b: r[1].1.clone(),
            lc: r[2].0,
            c: r[2].1.clone(),
        })
        .collect()
}

#[test]
fn exact_products_from_gaunt_coefficients() {
    let cases = reference_cases();
    assert!(cases.len() >= 20);
    let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
    for (n, case) in cases.iter().enumerate() {
        let scale = norm(&case.a) * norm(&case.b);
        let got = product(case.la, &case.a, case.lb, &case.b, case.lc);
        let e64 = max_diff(&got, &case.c) / scale;
        let got32 = product_f32(case.la, &case.a, case.lb, &case.b, case.lc);
        let e32 = max_diff(&got32, &case.c) / scale;
        let ctx = format!("case {n}: {} x {} -> {}", case.la, case.lb, case.lc);
        assert!(e64 <= 1e-15, "{ctx}: f64 error {e64:e} of |a| |b|");
        assert!(e32 <= 5e-7, "{ctx}: f32 error {e32:e} of |a| |b|");
        worst64 = worst64.max(e64);
        worst32 = worst32.max(e32);
    }
    println!(
        "exact products (l <= 8): max error / (|a| |b|): f64 {worst64:.2e}, f32 {worst32:.2e}"
    );
}

/// The pointwise product evaluated with `spharm::eval` at the nodes of an independent rule
/// (Gauss-Legendre in z from tests/support times a uniform rule in the azimuth) and
/// projected onto bands `0..=lc`: exact when the rule integrates degree `la + lb + lc`.
fn projected_by_quadrature(la: usize, a: &[f64], lb: usize, b: &[f64], lc: usize) -> Vec<f64> {
    let deg = la + lb + lc;
    let nz = deg / 2 + 2;
    let np = deg + 3;
    let lmax = la.max(lb).max(lc);
    let mut y = vec![0.0; count(lmax)];
    let mut c = vec![0.0; count(lc)];
    for (z, w) in gauss_legendre(nz) {
        let s = (1.0 - z * z).sqrt();
        for j in 0..np {
            let p = 2.0 * PI * (j as f64 + 0.25) / np as f64;
            spharm::eval(lmax, [s * p.cos(), s * p.sin(), z], &mut y).unwrap();
            let f: f64 = a.iter().zip(&y).map(|(u, v)| u * v).sum();
            let g: f64 = b.iter().zip(&y).map(|(u, v)| u * v).sum();
            let wt = w * 2.0 * PI / np as f64 * f * g;
            for (ck, yk) in c.iter_mut().zip(&y) {
                *ck += wt * yk;
            }
        }
    }
    c
}

#[test]
fn equals_projection_of_the_pointwise_product() {
    let mut rng = Rng::new(8_202_612);
    let (mut worst, mut worst32) = (0.0f64, 0.0f64);
    for (la, lb, lc) in [
        (16, 16, 16),
        (16, 16, 32),
        (3, 16, 10),
        (12, 5, 20),
        (0, 9, 9),
        (16, 1, 17),
        (7, 7, 2),
    ] {
        let a = random(&mut rng, la);
        let b = random(&mut rng, lb);
        let want = projected_by_quadrature(la, &a, lb, &b, lc);
        let got = product(la, &a, lb, &b, lc);
        let err = max_diff(&got, &want) / (norm(&a) * norm(&b));
        assert!(err <= 2e-15, "{la} x {lb} -> {lc}: {err:e}");
        worst = worst.max(err);
        let err32 = max_diff(&product_f32(la, &a, lb, &b, lc), &want) / (norm(&a) * norm(&b));
        assert!(err32 <= 5e-7, "f32 {la} x {lb} -> {lc}: {err32:e}");
        worst32 = worst32.max(err32);
    }
    println!(
        "against quadrature (l <= 16): max error / (|a| |b|): f64 {worst:.2e}, f32 {worst32:.2e}"
    );
}

#[test]
fn largest_runtime_band_limit_agrees_with_quadrature() {
    let mut rng = Rng::new(32);
    let (la, lb, lc) = (spharm::product::LMAX_LIMIT, spharm::product::LMAX_LIMIT, 6);
    let a = random(&mut rng, la);
    let b = random(&mut rng, lb);
    let want = projected_by_quadrature(la, &a, lb, &b, lc);
    let got = product(la, &a, lb, &b, lc);
    let err = max_diff(&got, &want) / (norm(&a) * norm(&b));
    assert!(err <= 2e-15, "{err:e}");
}

#[test]
fn multiplying_by_a_constant_scales() {
    let mut rng = Rng::new(5);
    for l in [0usize, 1, 2, 3, 8, 16] {
        let a = random(&mut rng, l);
        let v = rng.range(-2.0, 2.0);
        let constant = [v * (4.0 * PI).sqrt()];
        for (got, lc) in [
            (product(l, &a, 0, &constant, l), l),
            (product(0, &constant, l, &a, l), l),
        ] {
            for k in 0..count(lc) {
                assert_close!(got[k], v * a[k], 1e-15 * norm(&a), "l {l} k {k}");
            }
        }
    }
}

#[test]
fn product_commutes() {
    let mut rng = Rng::new(6);
    for (la, lb, lc) in [(2, 2, 2), (4, 2, 6), (9, 3, 5), (16, 12, 16)] {
        let a = random(&mut rng, la);
        let b = random(&mut rng, lb);
        let ab = product(la, &a, lb, &b, lc);
        let ba = product(lb, &b, la, &a, lc);
        assert!(
            max_diff(&ab, &ba) <= 1e-15 * norm(&a) * norm(&b),
            "{la} x {lb}"
        );
    }
}

/// The full product (lc = la + lb) is the function f g itself: its value anywhere is
/// f(w) g(w), its truncations are the lower-lc products, and its squared norm is the
/// integral of (f g)^2 (Parseval), which a rule exact for degree 2 (la + lb) computes.
#[test]
fn full_product_is_exact() {
    let mut rng = Rng::new(7);
    for (la, lb) in [(1, 1), (2, 2), (3, 5), (8, 8), (16, 4)] {
        let (a, b) = (random(&mut rng, la), random(&mut rng, lb));
        let full = product(la, &a, lb, &b, la + lb);
        let scale = norm(&a) * norm(&b);
        // Bands above la + lb are zero.
        let more = product(la, &a, lb, &b, la + lb + 3);
        assert!(max_diff(&more[..full.len()], &full) <= 1e-15 * scale);
        assert!(more[full.len()..].iter().all(|&v| v == 0.0));
        // Truncation consistency.
        for lc in 0..la + lb {
            let part = product(la, &a, lb, &b, lc);
            assert!(
                max_diff(&part, &full[..count(lc)]) <= 1e-15 * scale,
                "{la} x {lb} -> {lc}"
            );
        }
        // Pointwise.
        let lmax = la + lb;
        let mut y = vec![0.0; count(lmax)];
        for _ in 0..20 {
            spharm::eval(lmax, rng.unit(), &mut y).unwrap();
            let f: f64 = a.iter().zip(&y).map(|(u, v)| u * v).sum();
            let g: f64 = b.iter().zip(&y).map(|(u, v)| u * v).sum();
            let h: f64 = full.iter().zip(&y).map(|(u, v)| u * v).sum();
            assert_close!(h, f * g, 1e-14 * scale, "{la} x {lb} pointwise");
        }
        // Parseval: sum c_k^2 = integral (f g)^2.
        let deg = 2 * (la + lb);
        let (nz, np) = (deg / 2 + 1, deg + 2);
        let mut integral = 0.0;
        for (z, w) in gauss_legendre(nz) {
            let s = (1.0 - z * z).sqrt();
            for j in 0..np {
                let p = 2.0 * PI * j as f64 / np as f64;
                spharm::eval(lmax, [s * p.cos(), s * p.sin(), z], &mut y).unwrap();
                let f: f64 = a.iter().zip(&y).map(|(u, v)| u * v).sum();
                let g: f64 = b.iter().zip(&y).map(|(u, v)| u * v).sum();
                integral += w * 2.0 * PI / np as f64 * (f * g) * (f * g);
            }
        }
        let energy: f64 = full.iter().map(|c| c * c).sum();
        assert_close!(energy, integral, 1e-13 * integral, "{la} x {lb} Parseval");
    }
}

#[test]
fn full_products_associate() {
    let mut rng = Rng::new(8);
    let (a, b, c) = (
        random(&mut rng, 3),
        random(&mut rng, 2),
        random(&mut rng, 4),
    );
    let ab_c = product(5, &product(3, &a, 2, &b, 5), 4, &c, 9);
    let a_bc = product(3, &a, 6, &product(2, &b, 4, &c, 6), 9);
    assert!(max_diff(&ab_c, &a_bc) <= 1e-14 * norm(&a) * norm(&b) * norm(&c));
}

/// The hand-written l <= 2 path against the general kernel, which `multiply` uses as soon
/// as the output has band 3 (its bands 0..=2 are then the same projection).
#[test]
fn l2_fast_path_equals_general_kernel() {
    let mut rng = Rng::new(9);
    for _ in 0..200 {
        let a: [f64; 9] = std::array::from_fn(|_| rng.range(-1.0, 1.0));
        let b: [f64; 9] = std::array::from_fn(|_| rng.range(-1.0, 1.0));
        let fast = multiply_l2(&a, &b);
        let general: [f64; 16] = multiply_const(&a, &b);
        let scale = norm(&a) * norm(&b);
        for k in 0..9 {
            assert_close!(fast[k], general[k], 4.0 * f64::EPSILON * scale, "k {k}");
        }
        let via_runtime = product(2, &a, 2, &b, 2);
        assert_eq!(&via_runtime[..], &fast[..]);
        assert_eq!(multiply_const::<f64, 9, 9, 9>(&a, &b), fast);
        assert_eq!(Coeffs(a).multiply(&Coeffs(b)).0, fast);
        // Smaller band limits go through the fast path zero-padded.
        let b4: [f64; 4] = b[..4].try_into().unwrap();
        let small: [f64; 4] = multiply_const(&a, &b4);
        let padded = multiply_l2(&a, &std::array::from_fn(|k| if k < 4 { b[k] } else { 0.0 }));
        assert_eq!(&small[..], &padded[..4]);

        let a32 = a.map(|v| v as f32);
        let b32 = b.map(|v| v as f32);
        let fast32 = multiply_l2(&a32, &b32);
        let general32: [f32; 16] = multiply_const(&a32, &b32);
        for k in 0..9 {
            assert_close!(
                fast32[k],
                general32[k],
                4.0 * f32::EPSILON as f64 * scale,
                "f32 k {k}"
            );
            assert_close!(
                fast32[k],
                fast[k],
                4.0 * f32::EPSILON as f64 * scale,
                "f32 vs f64 k {k}"
            );
        }
    }
}

#[test]
fn const_form_above_the_runtime_limit() {
    // Band limit 33 (1156 coefficients) as a const generic: the input-sized scratch. Only
    // bands 0..=10 are non-zero, so the runtime form computes the same product.
    let mut rng = Rng::new(10);
    let mut a = [0.0f64; 34 * 34];
    for v in a.iter_mut().take(count(10)) {
        *v = rng.range(-1.0, 1.0);
    }
    let b: [f64; 16] = std::array::from_fn(|_| rng.range(-1.0, 1.0));
    let got: [f64; 196] = multiply_const(&a, &b);
    let want = product(10, &a[..count(10)], 3, &b, 13);
    assert!(max_diff(&got, &want) <= 1e-15 * norm(&a) * norm(&b));
}

#[test]
fn product_matrix_applies_the_product() {
    let mut rng = Rng::new(11);
    for (l, lb) in [(0, 3), (2, 2), (3, 1), (4, 6), (8, 3), (12, 12), (16, 5)] {
        let b = random(&mut rng, lb);
        let n = count(l);
        let mut m = vec![0.0; n * n];
        multiply_matrix(l, lb, &b, &mut m).unwrap();
        for k in 0..n {
            for j in 0..k {
                assert_close!(
                    m[k * n + j],
                    m[j * n + k],
                    1e-15 * norm(&b),
                    "symmetric {k} {j}"
                );
            }
        }
        for _ in 0..3 {
            let a = random(&mut rng, l);
            let want = product(l, &a, lb, &b, l);
            for k in 0..n {
                let got: f64 = (0..n).map(|j| m[k * n + j] * a[j]).sum();
                assert_close!(
                    got,
                    want[k],
                    1e-14 * norm(&a) * norm(&b),
                    "l {l} lb {lb} k {k}"
                );
            }
        }
        let b32: Vec<f32> = b.iter().map(|&v| v as f32).collect();
        let mut m32 = vec![0.0f32; n * n];
        multiply_matrix(l, lb, &b32, &mut m32).unwrap();
        for (x, y) in m32.iter().zip(&m) {
            assert_close!(*x, *y, 1e-6 * norm(&b), "f32 l {l} lb {lb}");
        }
    }
    let mut m = [5.0f64; 81];
    assert_eq!(
        multiply_matrix(2, 2, &[1.0; 8], &mut m),
        Err(Error::BufferTooSmall { needed: 9, got: 8 })
    );
    assert_eq!(
        multiply_matrix(2, 2, &[1.0; 9], &mut m[..80]),
        Err(Error::BufferTooSmall {
            needed: 81,
            got: 80
        })
    );
    assert_eq!(
        multiply_matrix(33, 2, &[1.0; 9], &mut m),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        multiply_matrix(2, 33, &[1.0; 9], &mut m),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        multiply_matrix(2, 0, &[f64::NAN], &mut m),
        Err(Error::NonFinite)
    );
    assert!(m.iter().all(|&v| v == 5.0));
}

#[test]
fn errors_leave_the_output_untouched() {
    let a = [1.0f64; 16];
    let mut out = [7.0f64; 25];
    let limit = spharm::product::LMAX_LIMIT;
    let big = vec![0.0; count(limit + 1)];
    assert_eq!(
        multiply(limit + 1, &big, 3, &a, 4, &mut out),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        multiply(3, &a, limit + 1, &big, 4, &mut out),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        multiply(3, &a, 3, &a, 70000, &mut out),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        multiply(4, &a, 3, &a, 4, &mut out),
        Err(Error::BufferTooSmall {
            needed: 25,
            got: 16
        })
    );
    assert_eq!(
        multiply(3, &a, 3, &a, 5, &mut out),
        Err(Error::BufferTooSmall {
            needed: 36,
            got: 25
        })
    );
    let mut nan = a;
    nan[15] = f64::NAN;
    assert_eq!(multiply(3, &a, 3, &nan, 4, &mut out), Err(Error::NonFinite));
    nan[15] = f64::INFINITY;
    assert_eq!(multiply(3, &nan, 1, &a, 4, &mut out), Err(Error::NonFinite));
    assert!(out.iter().all(|&v| v == 7.0));
    // Entries past the band limit are not read: a NaN there is no error.
    assert_eq!(multiply(2, &nan, 2, &a, 4, &mut out), Ok(()));
}
