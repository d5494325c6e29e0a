//! The streaming accumulator against the batch projection: the same samples give
//! `project_samples`' coefficients bit for bit (one pass and several), per
//! channel; splitting the samples over two accumulators and merging gives the same as one;
//! the Monte-Carlo normalizations estimate known integrals; errors change nothing.
mod support;

use spharm::project::{Accumulator, Normalization, accumulator_len};
use std::f64::consts::PI;
use support::Rng;

struct Samples {
    dirs: Vec<[f64; 3]>,
    values: Vec<[f64; 3]>,
    weights: Vec<f64>,
}

/// `count` samples: non-unit directions, three channels of values, positive weights.
fn samples(rng: &mut Rng, count: usize) -> Samples {
    let mut s = Samples {
        dirs: vec![],
        values: vec![],
        weights: vec![],
    };
    for _ in 0..count {
        let u = rng.unit();
        let r = rng.range(0.5, 3.0);
        s.dirs.push(u.map(|c| c * r));
        s.values.push([
            rng.range(-1.0, 2.0),
            rng.range(0.0, 1.0),
            rng.range(-5.0, 5.0),
        ]);
        s.weights.push(rng.range(0.1, 1.0));
    }
    s
}

/// `project_samples` of one channel.
fn batch<T: spharm::Real>(lmax: usize, s: &Samples, c: usize, conv: fn(f64) -> T) -> Vec<T> {
    let n = (lmax + 1) * (lmax + 1);
    let dirs: Vec<[T; 3]> = s.dirs.iter().map(|d| d.map(conv)).collect();
    let values: Vec<T> = s.values.iter().map(|v| conv(v[c])).collect();
    let weights: Vec<T> = s.weights.iter().map(|&w| conv(w)).collect();
    let mut out = vec![T::ZERO; n];
    spharm::project::samples(lmax, &dirs, &values, &weights, &mut out).unwrap();
    out
}

fn stream<T: spharm::Real>(
    lmax: usize,
    s: &Samples,
    range: core::ops::Range<usize>,
    state: &mut [f64],
    conv: fn(f64) -> T,
) {
    let mut acc = Accumulator::resume(lmax, 3, state).unwrap();
    for i in range {
        let v = s.values[i].map(conv);
        acc.add(s.dirs[i].map(conv), &v, conv(s.weights[i]))
            .unwrap();
    }
}

#[test]
fn equals_project_samples_bit_for_bit_in_one_pass() {
    let mut rng = Rng::new(0xacc);
    for lmax in [0usize, 1, 2, 3, 8, 15] {
        let n = (lmax + 1) * (lmax + 1);
        let s = samples(&mut rng, 300);
        let mut state = vec![0.0; accumulator_len(lmax, 3).unwrap()];
        stream(lmax, &s, 0..300, &mut state, |v| v);
        let acc = Accumulator::resume(lmax, 3, &mut state).unwrap();
        assert_eq!(acc.count(), 300);
        let mut out = vec![0.0f64; 3 * n];
        acc.finish(Normalization::Sum, &mut out).unwrap();
        for c in 0..3 {
            assert_eq!(
                out[c * n..(c + 1) * n],
                batch(lmax, &s, c, |v| v)[..],
                "lmax {lmax} c {c}"
            );
        }
        // f32 samples: the same f64 sums, rounded once.
        let mut state = vec![0.0; accumulator_len(lmax, 3).unwrap()];
        stream(lmax, &s, 0..300, &mut state, |v| v as f32);
        let mut out32 = vec![0.0f32; 3 * n];
        Accumulator::resume(lmax, 3, &mut state)
            .unwrap()
            .finish(Normalization::Sum, &mut out32)
            .unwrap();
        for c in 0..3 {
            assert_eq!(
                out32[c * n..(c + 1) * n],
                batch(lmax, &s, c, |v| v as f32)[..],
                "f32 lmax {lmax}"
            );
        }
    }
}

#[test]
fn equals_project_samples_in_several_passes() {
    // lmax 20: 441 coefficients, two passes of project_samples.
    let lmax = 20;
    let n = (lmax + 1) * (lmax + 1);
    let mut rng = Rng::new(0xacc2);
    let s = samples(&mut rng, 200);
    let mut state = vec![0.0; accumulator_len(lmax, 3).unwrap()];
    stream(lmax, &s, 0..200, &mut state, |v| v);
    let mut out = vec![0.0f64; 3 * n];
    Accumulator::resume(lmax, 3, &mut state)
        .unwrap()
        .finish(Normalization::Sum, &mut out)
        .unwrap();
    for c in 0..3 {
        for (k, (a, b)) in out[c * n..]
            .iter()
            .zip(batch(lmax, &s, c, |v| v))
            .enumerate()
        {
            assert_eq!(*a, b, "c {c} k {k}");
        }
    }
}

#[test]
fn merging_two_accumulators_equals_one() {
    let lmax = 6;
    let n = (lmax + 1) * (lmax + 1);
    let len = accumulator_len(lmax, 3).unwrap();
    let mut rng = Rng::new(0x3e6);
    let s = samples(&mut rng, 500);
    let mut one = vec![0.0; len];
    stream(lmax, &s, 0..500, &mut one, |v| v);
    let (mut a, mut b) = (vec![0.0; len], vec![0.0; len]);
    stream(lmax, &s, 0..123, &mut a, |v| v);
    stream(lmax, &s, 123..500, &mut b, |v| v);
    let mut left = Accumulator::resume(lmax, 3, &mut a).unwrap();
    let right = Accumulator::resume(lmax, 3, &mut b).unwrap();
    left.merge(&right).unwrap();
    assert_eq!(left.count(), 500);
    let whole = Accumulator::resume(lmax, 3, &mut one).unwrap();
    assert_close!(left.total_weight(), whole.total_weight(), 1e-12, "W");
    let (mut x, mut y) = (vec![0.0f64; 3 * n], vec![0.0f64; 3 * n]);
    left.finish(Normalization::UniformSphere, &mut x).unwrap();
    whole.finish(Normalization::UniformSphere, &mut y).unwrap();
    for (k, (p, q)) in x.iter().zip(&y).enumerate() {
        assert_close!(*p, *q, 1e-12, "k {k}");
    }
    // Shapes must agree.
    let mut c = vec![0.0; accumulator_len(lmax, 1).unwrap()];
    let other = Accumulator::resume(lmax, 1, &mut c).unwrap();
    let before = left.state().to_vec();
    assert_eq!(left.merge(&other), Err(spharm::Error::Domain));
    assert_eq!(left.state(), &before[..]);
}

/// The product rule of the `nz`-node Gauss-Legendre rule in z and `nphi` equally spaced
/// azimuths: each direction with its share `q` of the sphere (the shares sum to 4 pi).
fn product_rule(nz: usize, nphi: usize) -> Vec<([f64; 3], f64)> {
    let mut rule = Vec::new();
    for (z, w) in support::gauss_legendre(nz) {
        let s = (1.0 - z * z).sqrt();
        for j in 0..nphi {
            let p = 2.0 * PI * (j as f64 + 0.5) / nphi as f64;
            rule.push(([s * p.cos(), s * p.sin(), z], w * 2.0 * PI / nphi as f64));
        }
    }
    rule
}

#[test]
fn normalizations_estimate_known_integrals() {
    // f(d) = 1 + z has coefficients L00 = sqrt(4 pi), L10 = sqrt(4 pi / 3), the rest 0.
    // The integrands (1 + z) Y_k, l <= 2, have degree <= 3 in z and azimuthal order <= 2,
    // so a product rule of >= 2 Gauss-Legendre nodes in z (exact to degree 2 nz - 1) and
    // 32 azimuths integrates them exactly: every estimate below is exact up to rounding.
    let lmax = 2;
    let want = [
        (4.0 * PI).sqrt(),
        0.0,
        (4.0 * PI / 3.0).sqrt(),
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ];
    // Rounding only: at most a few hundred terms of order 1.
    let check = |cases: &[(Normalization, &Accumulator<'_>)]| {
        for &(norm, a) in cases {
            let mut out = [0.0f64; 9];
            a.finish(norm, &mut out).unwrap();
            for k in 0..9 {
                assert_close!(out[k], want[k], 1e-13, "{norm:?} k {k}");
            }
        }
    };

    // The 2-node rule has equal weights (nodes +-1/sqrt(3), weights 1), so its points are
    // equally weighted samples: UniformSphere (unit weights), PerSample (w = 1/pdf = 4 pi)
    // and TotalWeight (either) are exact.
    let rule = product_rule(2, 32);
    let q = 4.0 * PI / rule.len() as f64;
    assert!(rule.iter().all(|&(_, w)| (w - q).abs() < 1e-15));
    let mut state = [0.0; 2 + 9];
    let mut st_pdf = [0.0; 2 + 9];
    let mut acc = Accumulator::new(lmax, 1, &mut state).unwrap();
    let mut acc_pdf = Accumulator::new(lmax, 1, &mut st_pdf).unwrap();
    for &(d, _) in &rule {
        acc.add(d, &[1.0 + d[2]], 1.0).unwrap();
        acc_pdf.add(d, &[1.0 + d[2]], 4.0 * PI).unwrap();
    }
    check(&[
        (Normalization::UniformSphere, &acc),
        (Normalization::TotalWeight, &acc),
        (Normalization::PerSample, &acc_pdf),
        (Normalization::TotalWeight, &acc_pdf),
    ]);

    // Unequal weights: the 6-node rule, each sample weighted by its share q, so that
    // TotalWeight (weights q) and PerSample (weights N q: S / N is the rule's sum) are exact.
    let rule = product_rule(6, 32);
    let n = rule.len() as f64;
    let mut st_q = [0.0; 2 + 9];
    let mut st_nq = [0.0; 2 + 9];
    let mut acc_q = Accumulator::new(lmax, 1, &mut st_q).unwrap();
    let mut acc_nq = Accumulator::new(lmax, 1, &mut st_nq).unwrap();
    for &(d, q) in &rule {
        acc_q.add(d, &[1.0 + d[2]], q).unwrap();
        acc_nq.add(d, &[1.0 + d[2]], n * q).unwrap();
    }
    check(&[
        (Normalization::TotalWeight, &acc_q),
        (Normalization::PerSample, &acc_nq),
    ]);
}

#[test]
fn errors_change_nothing() {
    let mut state = [0.0; 2 + 4];
    let mut acc = Accumulator::new(1, 2, &mut state).map(|_| ());
    assert!(matches!(
        acc,
        Err(spharm::Error::BufferTooSmall { needed: 10, .. })
    ));
    acc = Ok(());
    assert!(acc.is_ok());
    let mut acc = Accumulator::new(1, 1, &mut state).unwrap();
    acc.add([0.0f64, 0.0, 1.0], &[1.0], 2.0).unwrap();
    let before = acc.state().to_vec();
    let e = |r: Result<(), spharm::Error>| r.unwrap_err();
    assert_eq!(
        e(acc.add([0.0f64, 0.0, 0.0], &[1.0], 1.0)),
        spharm::Error::ZeroVector
    );
    assert_eq!(
        e(acc.add([f64::NAN, 0.0, 1.0], &[1.0], 1.0)),
        spharm::Error::NonFinite
    );
    assert_eq!(
        e(acc.add([0.0f64, 0.0, 1.0], &[f64::INFINITY], 1.0)),
        spharm::Error::NonFinite
    );
    assert_eq!(
        e(acc.add([0.0f64, 0.0, 1.0], &[1.0], f64::NAN)),
        spharm::Error::NonFinite
    );
    assert!(matches!(
        acc.add([0.0f64, 0.0, 1.0], &[], 1.0),
        Err(spharm::Error::BufferTooSmall { needed: 1, got: 0 })
    ));
    assert_eq!(acc.state(), &before[..]);
    let mut out = [9.0f32; 4];
    assert!(matches!(
        acc.finish(Normalization::Sum, &mut out[..3]),
        Err(spharm::Error::BufferTooSmall { .. })
    ));
    assert_eq!(out, [9.0; 4]);
    // A state too large for f32.
    let mut huge = [1.0, 1.0, 1e300, 0.0, 0.0, 0.0];
    let acc = Accumulator::resume(1, 1, &mut huge).unwrap();
    assert_eq!(
        acc.finish(Normalization::Sum, &mut out),
        Err(spharm::Error::Overflow)
    );
    assert_eq!(out, [9.0; 4]);
    // No samples: only the plain sum is defined.
    let mut empty = [0.0; 6];
    let acc = Accumulator::new(1, 1, &mut empty).unwrap();
    for norm in [
        Normalization::PerSample,
        Normalization::UniformSphere,
        Normalization::TotalWeight,
    ] {
        assert_eq!(
            acc.finish(norm, &mut out),
            Err(spharm::Error::Domain),
            "{norm:?}"
        );
    }
    acc.finish(Normalization::Sum, &mut out).unwrap();
    assert_eq!(out, [0.0; 4]);
}

#[test]
fn uniform_sphere_equals_project_samples_with_four_pi_over_n() {
    // One channel, unit weights streamed, against the batch form with w = 4 pi / N.
    let lmax = 4;
    let n = (lmax + 1) * (lmax + 1);
    let mut rng = Rng::new(0x4e1);
    let s = samples(&mut rng, 1000);
    let mut state = vec![0.0; accumulator_len(lmax, 1).unwrap()];
    let mut acc = Accumulator::new(lmax, 1, &mut state).unwrap();
    for (d, v) in s.dirs.iter().zip(&s.values) {
        acc.add(*d, &v[..1], 1.0).unwrap();
    }
    let mut got = vec![0.0f64; n];
    acc.finish(Normalization::UniformSphere, &mut got).unwrap();
    let w = vec![4.0 * PI / 1000.0; 1000];
    let values: Vec<f64> = s.values.iter().map(|v| v[0]).collect();
    let mut want = vec![0.0f64; n];
    spharm::project::samples(lmax, &s.dirs, &values, &w, &mut want).unwrap();
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_close!(*g, *w, 1e-12, "k {k}");
    }
}
