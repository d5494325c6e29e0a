//! Rotation of coefficient vectors (`spharm::rotate::by_matrix`, `rotate_z`, `rotate_const`): the
//! defining identity `sum_k b_k Y_k(R d) = sum_k a_k Y_k(d)`, agreement with re-projection by
//! exact quadrature, band energy, composition, the gimbal cases, the closed-form path, and
//! the error contract (nothing written on error).
//!
//! Every test prints its worst error (run with `--nocapture` to see them).
mod support;

use std::f64::consts::PI;
use support::{Rng, band_norm, gauss_legendre};

type Mat = [f64; 9];

const IDENTITY: Mat = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];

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

/// Rodrigues: the rotation by `t` about the unit `axis`, right-handed.
fn axis_angle(axis: [f64; 3], t: f64) -> Mat {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let [x, y, z] = axis.map(|c| c / n);
    let (s, c) = t.sin_cos();
    let k = 1.0 - c;
    [
        c + x * x * k,
        x * y * k - z * s,
        x * z * k + y * s,
        y * x * k + z * s,
        c + y * y * k,
        y * z * k - x * s,
        z * x * k - y * s,
        z * y * k + x * s,
        c + z * z * k,
    ]
}

fn rot_z(t: f64) -> Mat {
    axis_angle([0.0, 0.0, 1.0], t)
}

fn rot_y(t: f64) -> Mat {
    axis_angle([0.0, 1.0, 0.0], t)
}

fn random_coeffs(rng: &mut Rng, lmax: usize) -> Vec<f64> {
    (0..(lmax + 1) * (lmax + 1))
        .map(|_| rng.range(-1.0, 1.0))
        .collect()
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

/// `sum_k c_k Y_k(d)` for bands `0..=lmax`.
fn eval_fn(lmax: usize, c: &[f64], d: [f64; 3]) -> f64 {
    let mut y = vec![0.0; (lmax + 1) * (lmax + 1)];
    spharm::eval(lmax, d, &mut y).unwrap();
    y.iter().zip(c).map(|(a, b)| a * b).sum()
}

fn rotated(lmax: usize, rot: &Mat, a: &[f64]) -> Vec<f64> {
    let mut b = vec![0.0; a.len()];
    spharm::rotate::by_matrix(lmax, rot, a, &mut b).unwrap();
    b
}

/// The largest `|sum_k b_k Y_k(R d) - sum_k a_k Y_k(d)|` over `dirs`, over `|a|`.
fn identity_error(lmax: usize, rot: &Mat, a: &[f64], b: &[f64], dirs: &[[f64; 3]]) -> f64 {
    dirs.iter()
        .map(|&d| (eval_fn(lmax, b, apply(rot, d)) - eval_fn(lmax, a, d)).abs())
        .fold(0.0, f64::max)
        / norm(a)
}

/// The largest `|x_k - y_k|`.
fn max_diff(x: &[f64], y: &[f64]) -> f64 {
    x.iter()
        .zip(y)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

fn random_dirs(rng: &mut Rng, n: usize) -> Vec<[f64; 3]> {
    (0..n).map(|_| rng.unit()).collect()
}

// The defining identity at random directions, for random rotations and coefficients.
#[test]
fn defining_identity_f64() {
    let mut rng = Rng::new(11);
    let dirs = random_dirs(&mut rng, 40);
    let mut worst = 0.0f64;
    for lmax in [0, 1, 2, 3, 4, 5, 8, 12, 16] {
        for _ in 0..6 {
            let rot = rng.rotation();
            let a = random_coeffs(&mut rng, lmax);
            let b = rotated(lmax, &rot, &a);
            let err = identity_error(lmax, &rot, &a, &b, &dirs);
            assert!(err < 1e-12, "lmax {lmax}: {err:e}");
            worst = worst.max(err);
        }
    }
    eprintln!("defining identity f64, l <= 16: worst {worst:e} of |a|");
}

// The same in f32: the rotation and coefficients rounded to f32, the identity checked in
// f64 with the f32 matrix (so only the rotation's own error is measured).
#[test]
fn defining_identity_f32() {
    let mut rng = Rng::new(12);
    let dirs = random_dirs(&mut rng, 40);
    let mut worst = 0.0f64;
    for lmax in [1, 2, 3, 6, 10, 16] {
        for _ in 0..6 {
            let rot32 = rng.rotation().map(|v| v as f32);
            let a32: Vec<f32> = random_coeffs(&mut rng, lmax)
                .iter()
                .map(|&v| v as f32)
                .collect();
            let mut b32 = vec![0.0f32; a32.len()];
            spharm::rotate::by_matrix(lmax, &rot32, &a32, &mut b32).unwrap();
            let rot = rot32.map(f64::from);
            let a: Vec<f64> = a32.iter().map(|&v| v.into()).collect();
            let b: Vec<f64> = b32.iter().map(|&v| v.into()).collect();
            let err = identity_error(lmax, &rot, &a, &b, &dirs);
            assert!(err < 2e-5, "lmax {lmax}: {err:e}");
            worst = worst.max(err);
        }
    }
    eprintln!("defining identity f32, l <= 16: worst {worst:e} of |a|");
}

// Rotation against re-projection: b_k = integral f(R^T d) Y_k(d) by Gauss-Legendre in z
// (lmax + 1 nodes) times 2 lmax + 1 uniform azimuths, exact for the degree 2 lmax integrand.
#[test]
fn equals_reprojection() {
    let mut rng = Rng::new(13);
    let mut worst = 0.0f64;
    for lmax in [1, 2, 3, 7, 16] {
        let rot = rng.rotation();
        let rt = transpose(&rot);
        let a = random_coeffs(&mut rng, lmax);
        let n = a.len();
        let nphi = 2 * lmax + 1;
        let mut proj = vec![0.0; n];
        let mut y = vec![0.0; n];
        for (z, wz) in gauss_legendre(lmax + 1) {
            let st = (1.0 - z * z).sqrt();
            for j in 0..nphi {
                let p = 2.0 * PI * j as f64 / nphi as f64;
                let d = [st * p.cos(), st * p.sin(), z];
                let f = eval_fn(lmax, &a, apply(&rt, d));
                spharm::eval(lmax, d, &mut y).unwrap();
                let w = wz * 2.0 * PI / nphi as f64;
                for (acc, yk) in proj.iter_mut().zip(&y) {
                    *acc += w * f * yk;
                }
            }
        }
        let b = rotated(lmax, &rot, &a);
        let diff = max_diff(&b, &proj) / norm(&a);
        assert!(diff < 1e-12, "lmax {lmax}: {diff:e}");
        worst = worst.max(diff);
    }
    eprintln!("re-projection, l <= 16: worst {worst:e} of |a|");
}

/// The largest relative change of a band's energy `sum_m c_{l,m}^2`.
fn energy_error(lmax: usize, a: &[f64], b: &[f64]) -> f64 {
    (0..=lmax)
        .map(|l| {
            let band = l * l..(l + 1) * (l + 1);
            let ea: f64 = a[band.clone()].iter().map(|c| c * c).sum();
            let eb: f64 = b[band].iter().map(|c| c * c).sum();
            (ea - eb).abs() / ea
        })
        .fold(0.0, f64::max)
}

// Band energies are invariant, for random rotations and the awkward ones.
#[test]
fn band_energy_preserved() {
    let mut rng = Rng::new(14);
    let mut rots = vec![
        rot_y(1e-9),
        rot_y(PI - 1e-9),
        rot_y(PI),
        axis_angle([1.0, 0.0, 0.0], PI),
    ];
    rots.extend((0..4).map(|_| rng.rotation()));
    for lmax in [32, 100] {
        let mut worst = 0.0f64;
        for rot in &rots {
            let a = random_coeffs(&mut rng, lmax);
            let b = rotated(lmax, rot, &a);
            assert!(b.iter().all(|v| v.is_finite()));
            let err = energy_error(lmax, &a, &b);
            assert!(err < 1e-12, "lmax {lmax}: {err:e}");
            worst = worst.max(err);
        }
        eprintln!("band energy f64, lmax {lmax}: worst {worst:e} relative");
    }
}

// f32 far beyond where the Wigner seeds underflow f32 and where the Jacobi factor of the
// columns passes the f32 range (the scaling of both at work). At beta = 0.5 the seed
// c^(p-q) s^(p+q) of d^l_{32,-32} is 1e-39, yet d^200_{32,-32} is about 0.05; near
// beta = pi/2 the normalized Jacobi polynomial of d^l_{200,200} reaches 1e59. Bound: about
// 2 l ulp.
#[test]
fn band_energy_preserved_f32_high_degree() {
    let mut rng = Rng::new(15);
    let lmax = 400;
    let mut worst = 0.0f64;
    let euler = mat_mul(&rot_z(0.3), &mat_mul(&rot_y(2.9), &rot_z(-1.1)));
    for rot in [rot_y(0.5), rot_y(PI / 2.0 - 1e-3), euler] {
        let rot32 = rot.map(|v| v as f32);
        let a32: Vec<f32> = random_coeffs(&mut rng, lmax)
            .iter()
            .map(|&v| v as f32)
            .collect();
        let mut b32 = vec![0.0f32; a32.len()];
        spharm::rotate::by_matrix(lmax, &rot32, &a32, &mut b32).unwrap();
        assert!(b32.iter().all(|v| v.is_finite()));
        let a: Vec<f64> = a32.iter().map(|&v| v.into()).collect();
        let b: Vec<f64> = b32.iter().map(|&v| v.into()).collect();
        let err = energy_error(lmax, &a, &b);
        assert!(err < 1e-4, "{err:e}");
        worst = worst.max(err);
    }
    eprintln!("band energy f32, lmax {lmax}: worst {worst:e} relative");
}

// A delta light's coefficients Y_k(u) rotate to Y_k(R u) (the addition theorem is
// invariant), a check at high degree against the independent basis evaluation.
#[test]
fn delta_light_follows_rotation() {
    let mut rng = Rng::new(16);
    for lmax in [5, 32, 100] {
        let mut worst = 0.0f64;
        for _ in 0..3 {
            let rot = rng.rotation();
            let u = rng.unit();
            let mut a = vec![0.0; (lmax + 1) * (lmax + 1)];
            spharm::eval(lmax, u, &mut a).unwrap();
            let b = rotated(lmax, &rot, &a);
            let mut want = vec![0.0; a.len()];
            spharm::eval(lmax, apply(&rot, u), &mut want).unwrap();
            for l in 0..=lmax {
                for k in l * l..(l + 1) * (l + 1) {
                    let err = (b[k] - want[k]).abs() / band_norm(l);
                    assert!(err < 1e-12, "lmax {lmax} k {k}: {err:e}");
                    worst = worst.max(err);
                }
            }
        }
        eprintln!("delta light, lmax {lmax}: worst {worst:e} of the band norm");
    }
}

// Rotating by R1 and then by R2 is rotating by R2 R1.
#[test]
fn composition() {
    let mut rng = Rng::new(17);
    let mut worst = 0.0f64;
    for lmax in [2, 3, 10, 32] {
        for _ in 0..3 {
            let (r1, r2) = (rng.rotation(), rng.rotation());
            let a = random_coeffs(&mut rng, lmax);
            let two_steps = rotated(lmax, &r2, &rotated(lmax, &r1, &a));
            let one_step = rotated(lmax, &mat_mul(&r2, &r1), &a);
            let err = max_diff(&one_step, &two_steps) / norm(&a);
            assert!(err < 1e-12, "lmax {lmax}: {err:e}");
            worst = worst.max(err);
        }
    }
    eprintln!("composition, l <= 32: worst {worst:e} of |a|");
}

// The identity leaves every coefficient unchanged.
#[test]
fn identity_rotation() {
    let mut rng = Rng::new(18);
    for lmax in [0, 1, 2, 3, 20] {
        let a = random_coeffs(&mut rng, lmax);
        let b = rotated(lmax, &IDENTITY, &a);
        let err = max_diff(&a, &b) / norm(&a);
        assert!(err < 1e-15, "lmax {lmax}: {err:e}");
    }
}

// Half turns have exact answers. About x: (x, y, z) -> (x, -y, -z), which is beta = pi, so
// b_{l,m} = (-1)^(l+m) a_{l,m} for m >= 0 and -(-1)^(l+m) a_{l,m} for m < 0. About z: the
// signs (-1)^m. About y: (-x, y, -z), b_{l,m} = (-1)^l a_{l,m} for m >= 0, -(-1)^l for m < 0.
#[test]
fn half_turns() {
    let mut rng = Rng::new(19);
    let lmax = 12;
    let a = random_coeffs(&mut rng, lmax);
    type Sign = fn(usize, isize) -> f64;
    let cases: [(Mat, Sign); 3] = [
        (axis_angle([1.0, 0.0, 0.0], PI), |l, m| {
            let s = if (l as isize + m).rem_euclid(2) == 0 {
                1.0
            } else {
                -1.0
            };
            if m >= 0 { s } else { -s }
        }),
        (
            rot_z(PI),
            |_, m| if m.rem_euclid(2) == 0 { 1.0 } else { -1.0 },
        ),
        (rot_y(PI), |l, m| {
            let s = if l % 2 == 0 { 1.0 } else { -1.0 };
            if m >= 0 { s } else { -s }
        }),
    ];
    for (rot, sign) in cases {
        let b = rotated(lmax, &rot, &a);
        for (k, (&bk, &ak)) in b.iter().zip(&a).enumerate() {
            let (l, m) = spharm::degree_order(k);
            assert_close!(bk, sign(l, m) * ak, 1e-14, "k {k}");
        }
    }
}

// Quarter turns about each axis, with the exact band-1 answer and the identity elsewhere.
#[test]
fn quarter_turns_about_axes() {
    let mut rng = Rng::new(20);
    let dirs = random_dirs(&mut rng, 30);
    for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
        for t in [PI / 2.0, -PI / 2.0] {
            let rot = axis_angle(axis, t);
            for lmax in [1, 2, 3, 9] {
                let a = random_coeffs(&mut rng, lmax);
                let b = rotated(lmax, &rot, &a);
                // Band 1 is R on (x, y, z) = (a3, a1, a2).
                let v = apply(&rot, [a[3], a[1], a[2]]);
                assert_close!(b[3], v[0], 1e-15, "{axis:?} {t}");
                assert_close!(b[1], v[1], 1e-15, "{axis:?} {t}");
                assert_close!(b[2], v[2], 1e-15, "{axis:?} {t}");
                let err = identity_error(lmax, &rot, &a, &b, &dirs);
                assert!(err < 1e-12, "{axis:?} {t} lmax {lmax}: {err:e}");
            }
        }
    }
}

// The gimbal cases: beta = 0 with and without z turns, beta tiny, beta = pi and near it,
// built from Euler angles and tilted so that the matrix is not axis-aligned.
#[test]
fn gimbal_cases() {
    let mut rng = Rng::new(21);
    let dirs = random_dirs(&mut rng, 30);
    let mut worst = 0.0f64;
    for beta in [
        0.0,
        1e-300,
        1e-12,
        1e-9,
        1e-6,
        PI - 1e-6,
        PI - 1e-9,
        PI - 1e-12,
        PI,
    ] {
        for (alpha, gamma) in [(0.0, 0.0), (0.7, -2.2), (1.9, 1.9), (-3.0, 0.4)] {
            let rot = mat_mul(&rot_z(alpha), &mat_mul(&rot_y(beta), &rot_z(gamma)));
            for lmax in [2, 3, 16] {
                let a = random_coeffs(&mut rng, lmax);
                let b = rotated(lmax, &rot, &a);
                let err = identity_error(lmax, &rot, &a, &b, &dirs);
                assert!(
                    err < 1e-12,
                    "beta {beta} a {alpha} g {gamma} lmax {lmax}: {err:e}"
                );
                worst = worst.max(err);
            }
        }
    }
    // Beta tiny: nearly the z rotation by alpha + gamma.
    let lmax = 16;
    let a = random_coeffs(&mut rng, lmax);
    let near = rotated(
        lmax,
        &mat_mul(&rot_z(0.7), &mat_mul(&rot_y(1e-9), &rot_z(0.5))),
        &a,
    );
    let mut z = vec![0.0; a.len()];
    spharm::rotate::about_z(lmax, 1.2, &a, &mut z).unwrap();
    let diff = max_diff(&near, &z) / norm(&a);
    assert!(diff < 1e-7, "{diff:e}"); // the beta = 1e-9 tilt itself, times up to l
    eprintln!("gimbal cases, l <= 16: worst {worst:e} of |a|");
}

// rotate_z is rotate with the z matrix.
#[test]
fn rotate_z_equals_rotate() {
    let mut rng = Rng::new(22);
    let mut worst = 0.0f64;
    for lmax in [0, 1, 2, 3, 16, 40] {
        for _ in 0..4 {
            let t = rng.range(-7.0, 7.0);
            let a = random_coeffs(&mut rng, lmax);
            let mut z = vec![0.0; a.len()];
            spharm::rotate::about_z(lmax, t, &a, &mut z).unwrap();
            let b = rotated(lmax, &rot_z(t), &a);
            let diff = max_diff(&z, &b) / norm(&a);
            assert!(diff < 1e-13, "lmax {lmax} t {t}: {diff:e}");
            worst = worst.max(diff);
        }
    }
    // In place: the same bits.
    for lmax in [0, 1, 5, 40] {
        let a = random_coeffs(&mut rng, lmax);
        let mut z = vec![0.0; a.len()];
        spharm::rotate::about_z(lmax, 2.5, &a, &mut z).unwrap();
        let mut c = a.clone();
        spharm::rotate::about_z_in_place(lmax, 2.5, &mut c).unwrap();
        assert!(z.iter().zip(&c).all(|(x, y)| x.to_bits() == y.to_bits()));
    }
    // And in f32.
    let a: Vec<f32> = (0..16).map(|k| k as f32 * 0.1 - 0.7).collect();
    let mut z = [0.0f32; 16];
    let mut b = [0.0f32; 16];
    spharm::rotate::about_z(3, 0.8f32, &a, &mut z).unwrap();
    spharm::rotate::by_matrix(3, &rot_z(0.8).map(|v| v as f32), &a, &mut b).unwrap();
    for k in 0..16 {
        assert_close!(z[k], b[k], 2e-6, "k {k}");
    }
    eprintln!("rotate_z vs rotate, l <= 40: worst {worst:e} of |a|");
}

// The closed forms (lmax <= 2) against the general path, which computes bands 0..=2 itself
// when lmax >= 3.
#[test]
fn closed_forms_equal_general_path() {
    let mut rng = Rng::new(23);
    let mut worst = 0.0f64;
    let mut rots: Vec<Mat> = (0..50).map(|_| rng.rotation()).collect();
    rots.extend([
        IDENTITY,
        rot_y(PI),
        axis_angle([1.0, 1.0, 0.0], PI),
        rot_y(1e-9),
    ]);
    for rot in &rots {
        let a = random_coeffs(&mut rng, 3);
        let general = rotated(3, rot, &a);
        for lmax in 0..=2 {
            let n = (lmax + 1) * (lmax + 1);
            let fast = rotated(lmax, rot, &a[..n]);
            for k in 0..n {
                let err = (fast[k] - general[k]).abs() / norm(&a[..n]);
                assert!(err < 10.0 * f64::EPSILON, "lmax {lmax} k {k}: {err:e}");
                worst = worst.max(err);
            }
        }
        // f32 likewise.
        let r32 = rot.map(|v| v as f32);
        let a32: Vec<f32> = a.iter().map(|&v| v as f32).collect();
        let (mut g32, mut f32_) = ([0.0f32; 16], [0.0f32; 9]);
        spharm::rotate::by_matrix(3, &r32, &a32, &mut g32).unwrap();
        spharm::rotate::by_matrix(2, &r32, &a32[..9], &mut f32_).unwrap();
        for k in 0..9 {
            assert_close!(f32_[k], g32[k], 8.0 * f32::EPSILON as f64 * 3.0, "k {k}");
        }
    }
    eprintln!(
        "closed forms vs general path: worst {worst:e} of |a| ({:.1} ulp)",
        worst / f64::EPSILON
    );
}

// The const-generic form is rotate with LMAX from the array length.
#[test]
fn const_form_equals_rotate() {
    let mut rng = Rng::new(24);
    let rot = rng.rotation();
    let a: [f64; 25] = core::array::from_fn(|_| rng.range(-1.0, 1.0));
    let b = spharm::rotate::by_matrix_const(&rot, &a).unwrap();
    assert_eq!(b.to_vec(), rotated(4, &rot, &a));
    let a9: [f32; 9] = core::array::from_fn(|k| k as f32);
    let b9 = spharm::rotate::by_matrix_const(&rot.map(|v| v as f32), &a9).unwrap();
    let mut want = [0.0f32; 9];
    spharm::rotate::by_matrix(2, &rot.map(|v| v as f32), &a9, &mut want).unwrap();
    assert_eq!(b9, want);
    assert_eq!(
        spharm::rotate::by_matrix_const(&[2.0f64; 9], &a),
        Err(spharm::Error::NotRotation)
    );
}

// Invalid input: an error, and `out` bit-for-bit untouched.
#[test]
fn errors_leave_out_untouched() {
    use spharm::Error;
    let a = [0.5f64; 16];
    let mut out = [7.0f64; 16];
    let mut scaled = IDENTITY;
    scaled.iter_mut().for_each(|v| *v *= 1.001);
    let reflection = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
    let shear = [1.0, 1e-6, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let mut nan = IDENTITY;
    nan[4] = f64::NAN;
    let mut inf = IDENTITY;
    inf[8] = f64::INFINITY;
    let minus_identity = IDENTITY.map(|v| -v);
    let zero = [0.0; 9];
    for lmax in [1, 3] {
        for (rot, want) in [
            (&scaled, Error::NotRotation),
            (&reflection, Error::NotRotation),
            (&minus_identity, Error::NotRotation),
            (&shear, Error::NotRotation),
            (&zero, Error::NotRotation),
            (&nan, Error::NonFinite),
            (&inf, Error::NonFinite),
        ] {
            assert_eq!(
                spharm::rotate::by_matrix(lmax, rot, &a, &mut out),
                Err(want),
                "{rot:?}"
            );
        }
        let mut bad = a;
        bad[3] = f64::NAN;
        assert_eq!(
            spharm::rotate::by_matrix(lmax, &IDENTITY, &bad, &mut out),
            Err(Error::NonFinite)
        );
        assert_eq!(
            spharm::rotate::about_z(lmax, 0.3, &bad, &mut out),
            Err(Error::NonFinite)
        );
    }
    assert_eq!(
        spharm::rotate::by_matrix(3, &IDENTITY, &a[..15], &mut out),
        Err(Error::BufferTooSmall {
            needed: 16,
            got: 15
        })
    );
    assert_eq!(
        spharm::rotate::by_matrix(3, &IDENTITY, &a, &mut out[..10]),
        Err(Error::BufferTooSmall {
            needed: 16,
            got: 10
        })
    );
    assert_eq!(
        spharm::rotate::about_z(3, 0.1, &a, &mut out[..15]),
        Err(Error::BufferTooSmall {
            needed: 16,
            got: 15
        })
    );
    assert_eq!(
        spharm::rotate::about_z(1, f64::NAN, &a, &mut out),
        Err(Error::NonFinite)
    );
    // Angles beyond ANGLE_MAX are refused; at it they are reduced like any other.
    let keep = out;
    for t in [spharm::ANGLE_MAX * 1.000_001, -2e6, f64::MAX] {
        assert_eq!(
            spharm::rotate::about_z(3, t, &a, &mut out),
            Err(Error::Domain)
        );
        let mut c = a;
        assert_eq!(
            spharm::rotate::about_z_in_place(3, t, &mut c),
            Err(Error::Domain)
        );
        assert_eq!(c, a);
    }
    assert_eq!(out, keep);
    // 2^20 turns of a quarter turn: (2^20 pi/2) mod 2 pi = 0, so ANGLE_MAX is the identity
    // up to the rounding of ANGLE_MAX itself (about 1e-10 rad).
    let mut turned = [0.0; 16];
    spharm::rotate::about_z(3, spharm::ANGLE_MAX, &a, &mut turned).unwrap();
    assert!(max_diff(&turned, &a) < 1e-9 * norm(&a));
    assert_eq!(
        spharm::rotate::by_matrix(spharm::LMAX_LIMIT + 1, &IDENTITY, &a, &mut out),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        spharm::rotate::about_z(usize::MAX, 0.0, &a, &mut out),
        Err(Error::LmaxTooLarge)
    );
    // A short buffer is reported before a bad matrix.
    assert_eq!(
        spharm::rotate::by_matrix(3, &reflection, &a[..4], &mut out),
        Err(Error::BufferTooSmall { needed: 16, got: 4 })
    );
    // Non-finite is reported before not-a-rotation.
    let mut both = scaled;
    both[0] = f64::NAN;
    assert_eq!(
        spharm::rotate::by_matrix(2, &both, &a, &mut out),
        Err(Error::NonFinite)
    );
    assert!(out.iter().all(|&v| v == 7.0));

    // f32: the same contract.
    let a32 = [0.5f32; 9];
    let mut out32 = [7.0f32; 9];
    let r32 = [1.0f32, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0];
    assert_eq!(
        spharm::rotate::by_matrix(2, &r32, &a32, &mut out32),
        Err(Error::NotRotation)
    );
    assert!(out32.iter().all(|&v| v == 7.0));
}

// The tolerance: 1e-12 (f64) and 1e-5 (f32) on the entries of R R^T - I.
#[test]
fn tolerance_of_the_rotation_check() {
    let rot = axis_angle([0.3, -0.5, 0.8], 1.1);
    let a = [1.0f64; 9];
    let mut out = [0.0f64; 9];
    for (eps, ok) in [(2e-13, true), (1e-11, false)] {
        let mut r = rot;
        r[0] += eps;
        assert_eq!(
            spharm::rotate::by_matrix(2, &r, &a, &mut out).is_ok(),
            ok,
            "{eps}"
        );
    }
    let a32 = [1.0f32; 9];
    let mut out32 = [0.0f32; 9];
    for (eps, ok) in [(2e-6, true), (1e-4, false)] {
        let mut r = rot.map(|v| v as f32);
        r[0] += eps;
        assert_eq!(
            spharm::rotate::by_matrix(2, &r, &a32, &mut out32).is_ok(),
            ok,
            "{eps}"
        );
    }
    // Accepted, slightly off matrices still give norm-preserving results (the rotation is
    // projected through its quaternion).
    let mut r = rot;
    r[0] += 2e-13;
    let a: Vec<f64> = (0..16).map(|k| (k as f64 * 0.37).sin()).collect();
    let b = rotated(3, &r, &a);
    assert!(energy_error(3, &a, &b) < 1e-14);
}

// Huge but finite coefficients stay finite (the band norm is preserved and no partial sum
// exceeds sqrt(2l+1) times it).
#[test]
fn huge_coefficients_stay_finite() {
    let mut rng = Rng::new(26);
    let lmax = 8;
    let a: Vec<f64> = random_coeffs(&mut rng, lmax)
        .iter()
        .map(|v| v * 1e300)
        .collect();
    let b = rotated(lmax, &rng.rotation(), &a);
    assert!(b.iter().all(|v| v.is_finite()));
    assert!(energy_error(lmax, &a, &b) < 1e-13);
}

// Longer slices: only the first (lmax+1)^2 values are read and written.
#[test]
fn only_the_first_count_values_are_touched() {
    let mut rng = Rng::new(25);
    let rot = rng.rotation();
    for lmax in [2, 4] {
        let n = (lmax + 1) * (lmax + 1);
        let mut a = random_coeffs(&mut rng, lmax);
        a.extend([f64::NAN, 3.0]);
        let mut out = vec![7.0; n + 5];
        spharm::rotate::by_matrix(lmax, &rot, &a, &mut out).unwrap();
        assert!(out[n..].iter().all(|&v| v == 7.0));
        assert_eq!(out[..n], rotated(lmax, &rot, &a[..n])[..]);
        let mut out = vec![7.0; n + 5];
        spharm::rotate::about_z(lmax, 0.4, &a, &mut out).unwrap();
        assert!(out[n..].iter().all(|&v| v == 7.0));
    }
}
