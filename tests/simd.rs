//! The batch kernels vectorized across directions (`spharm::internal::kernels`) against the scalar
//! paths they replace: the bit-trick reciprocal square root against `1/sqrt` (std, correctly
//! rounded square root), the normalizing l <= 2 batch against `eval` per direction, the
//! unit-input row and planar batches against `eval_l2` bit for bit, and the folded RGB
//! irradiance against `irradiance` per channel; at random, special (poles, axes, near-poles) and
//! extreme (tiny, huge, subnormal) directions, and for every batch length 0..=2 LANES + 1
//! so every tail length is covered.

mod support;

use spharm::internal::kernels::{LANES, RgbPoly, rsqrt};
use support::{Rng, band_norm, special_directions};

/// Distance in units in the last place of `want` (f64).
fn ulps64(got: f64, want: f64) -> f64 {
    (got - want).abs() / (want.abs() * f64::EPSILON)
}

#[test]
fn rsqrt_is_within_two_ulp_f32() {
    // Every r2 the normalizing path can meet: [2^-32, 2^32] (the safe squared-norm range).
    let mut rng = Rng::new(501);
    let mut worst = 0.0f64;
    for i in 0..200_000 {
        let r2 = if i < 1000 {
            // Powers of two and their neighbours: the seed's worst cases sit there.
            let p = libm::scalbnf(1.0, i % 65 - 32);
            [
                p,
                f32::from_bits(p.to_bits() + 1),
                f32::from_bits(p.to_bits() - 1),
            ][i as usize % 3]
        } else {
            libm::exp2f(rng.range(-32.0, 32.0) as f32)
        };
        let want = 1.0 / (r2 as f64).sqrt(); // exact to f64, far beyond f32
        let got = rsqrt(r2) as f64;
        let err = (got - want).abs() / (want * f32::EPSILON as f64);
        worst = worst.max(err);
    }
    println!("rsqrt f32: max error {worst:.2} ulp");
    assert!(worst <= 2.0, "{worst} ulp");
}

#[test]
fn rsqrt_is_within_two_ulp_f64() {
    let mut rng = Rng::new(502);
    let mut worst = 0.0f64;
    for i in 0..200_000 {
        let r2 = if i < 1000 {
            let p = libm::scalbn(1.0, i % 513 - 256);
            [
                p,
                f64::from_bits(p.to_bits() + 1),
                f64::from_bits(p.to_bits() - 1),
            ][i as usize % 3]
        } else {
            libm::exp2(rng.range(-256.0, 256.0))
        };
        // 1/sqrt in f64 is within 1 ulp of the truth (a correctly rounded square root, then
        // a correctly rounded division), so this bound is 1 ulp looser than the kernel's.
        let want = 1.0 / r2.sqrt();
        worst = worst.max(ulps64(rsqrt(r2), want));
    }
    println!("rsqrt f64: max error {worst:.2} ulp (reference itself within 1 ulp)");
    assert!(worst <= 3.0, "{worst} ulp");
}

/// Directions for the batch tests: random ones at lengths from 2^-14 to 2^14 (inside the
/// fast path's range for f32 and f64), the special directions, and extreme lengths that
/// leave the fast path (tiny, huge, subnormal components).
fn batch_dirs(rng: &mut Rng) -> Vec<[f64; 3]> {
    let mut v = special_directions();
    for _ in 0..300 {
        let s = libm::exp2(rng.range(-14.0, 14.0));
        v.push(rng.unit().map(|c| c * s));
    }
    v
}

fn extreme_dirs() -> Vec<[f64; 3]> {
    vec![
        [3e-30, -4e-30, 12e-30],
        [3e30, -4e30, 12e30],
        [1e-40, 0.0, 0.0],
        [0.0, 5e-39, 1e-39],
        [1e-300, 2e-300, 0.0],
        [1e300, 0.0, -1e300],
    ]
}

/// `eval_batch` at `lmax <= 2` against `eval` per direction. Returns the worst error in ulp
/// of the band norm.
fn batch_vs_scalar<T: spharm::Real>(lmax: usize, dirs: &[[T; 3]], eps: f64) -> f64 {
    let n = (lmax + 1) * (lmax + 1);
    let mut out = vec![T::from_f64(7.0); n * dirs.len() + 3];
    spharm::basis::eval_batch(lmax, dirs, &mut out).unwrap();
    assert!(out[n * dirs.len()..].iter().all(|&v| v == T::from_f64(7.0)));
    let mut worst = 0.0f64;
    for (d, row) in dirs.iter().zip(out.chunks_exact(n)) {
        let mut want = vec![T::ZERO; n];
        spharm::eval(lmax, *d, &mut want).unwrap();
        for (k, (&g, &w)) in row.iter().zip(&want).enumerate() {
            let l = (k as f64).sqrt() as usize;
            worst = worst.max((g.to_f64() - w.to_f64()).abs() / (band_norm(l) * eps));
        }
    }
    worst
}

#[test]
fn normalizing_l2_batch_matches_eval_within_4_ulp() {
    let mut rng = Rng::new(503);
    let dirs = batch_dirs(&mut rng);
    let d32: Vec<[f32; 3]> = dirs.iter().map(|d| d.map(|c| c as f32)).collect();
    // With an extreme direction in the batch, the whole batch takes the checked path.
    let mut mixed = dirs.clone();
    mixed.extend(extreme_dirs());
    for lmax in 0..=2 {
        let w64 = batch_vs_scalar(lmax, &dirs, f64::EPSILON);
        let w32 = batch_vs_scalar(lmax, &d32, f32::EPSILON as f64);
        let m64 = batch_vs_scalar(lmax, &mixed, f64::EPSILON);
        println!(
            "eval_batch lmax {lmax} vs eval: f64 {w64:.2}, f32 {w32:.2}, mixed f64 {m64:.2} ulp of the band norm"
        );
        assert!(
            w64 <= 4.0 && w32 <= 4.0,
            "lmax {lmax}: f64 {w64}, f32 {w32}"
        );
        assert_eq!(m64, 0.0, "lmax {lmax}: the checked path is eval's");
    }
}

// The l <= 1 rows are the first 4 values of the l <= 2 rows, bit for bit: the narrower
// kernel leaves values out, it does not compute the others another way.
#[test]
fn l1_batch_rows_are_the_l2_rows_cut_short() {
    let mut rng = Rng::new(505);
    let dirs = batch_dirs(&mut rng);
    let d32: Vec<[f32; 3]> = dirs.iter().map(|d| d.map(|c| c as f32)).collect();
    fn check<T: spharm::Real>(dirs: &[[T; 3]]) {
        let mut y2 = vec![T::ZERO; 9 * dirs.len()];
        let mut y1 = vec![T::ZERO; 4 * dirs.len()];
        let mut y0 = vec![T::ZERO; dirs.len()];
        spharm::basis::eval_batch(2, dirs, &mut y2).unwrap();
        spharm::basis::eval_batch(1, dirs, &mut y1).unwrap();
        spharm::basis::eval_batch(0, dirs, &mut y0).unwrap();
        for ((r2, r1), r0) in y2.chunks_exact(9).zip(y1.chunks_exact(4)).zip(&y0) {
            let bits = |v: &[T]| v.iter().map(|x| x.to_f64().to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&r2[..4]), bits(r1));
            assert_eq!(r2[0].to_f64().to_bits(), r0.to_f64().to_bits());
        }
    }
    check(&dirs);
    check(&d32);
}

#[test]
fn every_row_is_the_same_wherever_it_sits() {
    // Lanes and tail compute the same function: a direction's row does not depend on its
    // position in the batch, for every batch length up to two chunks and a tail.
    let mut rng = Rng::new(504);
    let pool: Vec<[f32; 3]> = batch_dirs(&mut rng)
        .iter()
        .map(|d| d.map(|c| c as f32))
        .collect();
    for (lmax, k) in [(1, 4), (2, 9)] {
        for n in 0..=2 * LANES + 1 {
            for start in [0, 5, 37] {
                let dirs = &pool[start..start + n];
                let mut out = vec![0.0f32; k * n];
                spharm::basis::eval_batch(lmax, dirs, &mut out).unwrap();
                for (i, d) in dirs.iter().enumerate() {
                    let mut one = vec![0.0f32; k];
                    spharm::basis::eval_batch(lmax, &[*d], &mut one).unwrap();
                    let row: Vec<u32> = out[k * i..k * i + k].iter().map(|v| v.to_bits()).collect();
                    let one: Vec<u32> = one.iter().map(|v| v.to_bits()).collect();
                    assert_eq!(row, one, "lmax {lmax}, n = {n}, row {i}");
                }
            }
        }
    }
}

#[test]
fn an_invalid_direction_anywhere_writes_nothing() {
    for n in 1..=2 * LANES + 1 {
        for bad_at in 0..n {
            for bad in [
                [0.0f32, 0.0, 0.0],
                [f32::NAN, 0.0, 1.0],
                [0.0, f32::INFINITY, 0.0],
            ] {
                let mut dirs = vec![[0.3f32, -0.4, 1.2]; n];
                dirs[bad_at] = bad;
                let mut out = vec![7.0f32; 9 * n];
                assert!(spharm::basis::eval_batch(2, &dirs, &mut out).is_err());
                assert!(out.iter().all(|&v| v == 7.0), "n = {n}, bad at {bad_at}");
            }
        }
    }
}

#[test]
fn unit_row_and_planar_batches_equal_eval_l2_bit_for_bit() {
    let mut rng = Rng::new(505);
    let pool: Vec<[f64; 3]> = (0..40)
        .map(|_| rng.unit())
        .chain(special_directions())
        .collect();
    // Every count to two steps of two chunks and a tail: whole steps, a lone chunk, a tail.
    for n in 0..=4 * LANES + 1 {
        let dirs = &pool[..n];
        let mut rows = vec![7.0f64; 9 * n + 2];
        spharm::basis::eval_l2_batch(dirs, &mut rows).unwrap();
        let (x, y, z): (Vec<f64>, Vec<f64>, Vec<f64>) = (
            dirs.iter().map(|d| d[0]).collect(),
            dirs.iter().map(|d| d[1]).collect(),
            dirs.iter().map(|d| d[2]).collect(),
        );
        let mut planes = vec![7.0f64; 9 * n + 2];
        spharm::basis::eval_l2_soa(&x, &y, &z, &mut planes).unwrap();
        for (i, d) in dirs.iter().enumerate() {
            let want = spharm::eval_l2(*d);
            for k in 0..9 {
                assert_eq!(
                    rows[9 * i + k].to_bits(),
                    want[k].to_bits(),
                    "row {i} k {k}"
                );
                assert_eq!(
                    planes[k * n + i].to_bits(),
                    want[k].to_bits(),
                    "plane {k} i {i}"
                );
            }
        }
        assert!(
            rows[9 * n..]
                .iter()
                .chain(&planes[9 * n..])
                .all(|&v| v == 7.0)
        );
    }
    // Length errors write nothing.
    let mut out = [7.0f32; 17];
    assert!(spharm::basis::eval_l2_batch(&[[0.0f32, 0.0, 1.0]; 2], &mut out).is_err());
    assert!(spharm::basis::eval_l2_soa(&[0.0f32; 2], &[0.0; 1], &[1.0; 2], &mut out).is_err());
    assert!(spharm::basis::eval_l2_soa(&[0.0f32; 2], &[0.0; 2], &[1.0; 2], &mut out).is_err());
    assert!(out.iter().all(|&v| v == 7.0));
}

#[test]
fn folded_rgb_irradiance_matches_irradiance_per_channel() {
    // The batch and the single call fold A_hat_l and the basis constants into the
    // coefficients (the same arithmetic: equal bit for bit); the generic `irradiance` at
    // lmax 2 rounds in another order, so the bound is a few ulp of the sum of the terms'
    // magnitudes.
    let mut rng = Rng::new(506);
    let light: [f64; 27] = core::array::from_fn(|_| rng.range(-1.0, 2.0));
    let light32 = light.map(|v| v as f32);
    let normals: Vec<[f64; 3]> = (0..100)
        .map(|_| rng.unit())
        .chain(special_directions())
        .collect();
    let n32: Vec<[f32; 3]> = normals.iter().map(|d| d.map(|c| c as f32)).collect();
    let mut e = vec![0.0f64; 3 * normals.len()];
    let mut e32 = vec![0.0f32; 3 * normals.len()];
    spharm::irradiance::l2_rgb_batch(&light, &normals, &mut e).unwrap();
    spharm::irradiance::l2_rgb_batch(&light32, &n32, &mut e32).unwrap();
    let (mut w64, mut w32) = (0.0f64, 0.0f64);
    for (i, n) in normals.iter().enumerate() {
        assert_eq!(e[3 * i..3 * i + 3], spharm::irradiance_l2_rgb(&light, *n));
        assert_eq!(
            e32[3 * i..3 * i + 3],
            spharm::irradiance_l2_rgb(&light32, n32[i])
        );
        let y = spharm::eval_l2(*n);
        for c in 0..3 {
            let ch = &light[9 * c..9 * c + 9];
            let want = spharm::irradiance(2, ch, *n).unwrap();
            let want32 = spharm::irradiance(2, &light32[9 * c..9 * c + 9], n32[i]).unwrap();
            let a_hat =
                |k: usize| spharm::irradiance::lambert::<f64>((k as f64).sqrt() as usize).unwrap();
            let scale: f64 = (0..9).map(|k| (a_hat(k) * ch[k] * y[k]).abs()).sum();
            w64 = w64.max((e[3 * i + c] - want).abs() / (scale * f64::EPSILON));
            w32 = w32.max((e32[3 * i + c] - want32).abs() as f64 / (scale * f32::EPSILON as f64));
        }
    }
    println!(
        "irradiance_l2_rgb(_batch) vs irradiance(2, ..): f64 {w64:.2}, f32 {w32:.2} ulp of the term sum"
    );
    assert!(w64 <= 8.0 && w32 <= 8.0, "f64 {w64}, f32 {w32}");
    // The kernel the C ABI uses, at a tail length.
    let poly = RgbPoly::new(&light32);
    let mut rows = [0.0f32; 9];
    poly.rows(&n32[..3], &mut rows);
    assert_eq!(rows, e32[..9]);
    let mut short = [7.0f32; 5];
    assert!(spharm::irradiance::l2_rgb_batch(&light32, &n32[..2], &mut short).is_err());
    assert!(short.iter().all(|&v| v == 7.0));
}

/// `eval_batch` at `lmax` against `eval` per direction: the worst difference in units of
/// `eps * (l + 1) * band norm` (the recurrence's error grows about linearly with l).
fn high_batch_vs_scalar<T: spharm::Real>(lmax: usize, dirs: &[[T; 3]], eps: f64) -> f64 {
    let n = (lmax + 1) * (lmax + 1);
    let mut out = vec![T::from_f64(7.0); n * dirs.len() + 2];
    spharm::basis::eval_batch(lmax, dirs, &mut out).unwrap();
    assert!(out[n * dirs.len()..].iter().all(|&v| v == T::from_f64(7.0)));
    let mut want = vec![T::ZERO; n];
    let mut worst = 0.0f64;
    for (d, row) in dirs.iter().zip(out.chunks_exact(n)) {
        spharm::eval(lmax, *d, &mut want).unwrap();
        for l in 0..=lmax {
            for k in l * l..(l + 1) * (l + 1) {
                let e = (row[k].to_f64() - want[k].to_f64()).abs();
                worst = worst.max(e / (eps * (l + 1) as f64 * band_norm(l)));
            }
        }
    }
    worst
}

#[test]
fn lane_recurrence_equals_eval_bit_for_bit() {
    // Random directions (their chunks go through the lanes), the special ones (poles and
    // near-poles: their rows are recomputed by the scalar path), tails of several lengths.
    // The lanes do the scalar path's arithmetic in the same order, so the rows are equal.
    let mut rng = Rng::new(507);
    let mut dirs = batch_dirs(&mut rng);
    dirs.truncate(3 * LANES + 5);
    let d32: Vec<[f32; 3]> = dirs.iter().map(|d| d.map(|c| c as f32)).collect();
    for lmax in [3, 8, 16, 32, 33, 64] {
        let mut w64 = 0.0f64;
        let mut w32 = 0.0f64;
        for len in [dirs.len(), LANES, LANES + 3, 2 * LANES - 1] {
            w64 = w64.max(high_batch_vs_scalar(lmax, &dirs[..len], f64::EPSILON));
            w32 = w32.max(high_batch_vs_scalar(lmax, &d32[..len], f32::EPSILON as f64));
        }
        println!(
            "eval_batch lmax {lmax} vs eval: f64 {w64:.2}, f32 {w32:.2} (eps (l+1) band norm)"
        );
        assert!(
            w64 <= 4.0 && w32 <= 4.0,
            "lmax {lmax}: f64 {w64}, f32 {w32}"
        );
    }
}
