//! The three forms of the real basis agree: the l <= 2 closed forms, the const-generic
//! recurrence and the runtime recurrence (and f32 with f64).
mod support;

use support::{Rng, band_norm, special_directions};

fn dirs() -> Vec<[f64; 3]> {
    let mut rng = Rng::new(5);
    let mut v = special_directions();
    v.extend((0..200).map(|_| rng.unit()));
    v
}

// The closed forms against the general recurrence, which computes bands 0..=2 itself
// when asked for lmax >= 3. Bound: 4 ulp of the band norm.
#[test]
fn closed_forms_equal_recurrence() {
    for d in dirs() {
        let mut rec = [0.0f64; 16];
        spharm::eval_unit(3, d, &mut rec).unwrap();
        let fixed = spharm::eval_l2(d);
        for k in 0..9usize {
            let l = k.isqrt();
            assert_close!(
                fixed[k],
                rec[k],
                4.0 * f64::EPSILON * band_norm(l),
                "k {k} {d:?}"
            );
        }
        assert_eq!(spharm::basis::eval_l1(d)[..], fixed[..4]);

        let d32 = d.map(|c| c as f32);
        let mut rec32 = [0.0f32; 16];
        spharm::eval_unit(3, d32, &mut rec32).unwrap();
        let fixed32 = spharm::eval_l2(d32);
        for k in 0..9usize {
            let l = k.isqrt();
            assert_close!(
                fixed32[k],
                rec32[k],
                4.0 * f32::EPSILON as f64 * band_norm(l),
                "k {k}"
            );
        }
    }
}

// The const-generic form is the same kernel unrolled: bit-for-bit equal to the runtime form.
#[test]
fn const_generic_equals_runtime() {
    fn check<const N: usize>(d: [f64; 3]) {
        let lmax = N.isqrt() - 1;
        let c: [f64; N] = spharm::eval_const(d).unwrap();
        let mut r = vec![0.0; N];
        spharm::eval(lmax, d, &mut r).unwrap();
        for k in 0..N {
            assert_eq!(c[k].to_bits(), r[k].to_bits(), "N {N} k {k} {d:?}");
        }
        let c32: [f32; N] = spharm::eval_const(d.map(|v| v as f32)).unwrap();
        let mut r32 = vec![0.0f32; N];
        spharm::eval(lmax, d.map(|v| v as f32), &mut r32).unwrap();
        for k in 0..N {
            assert_eq!(c32[k].to_bits(), r32[k].to_bits(), "N {N} k {k} {d:?}");
        }
    }
    for d in dirs() {
        check::<1>(d);
        check::<4>(d);
        check::<9>(d);
        check::<16>(d);
        check::<25>(d);
        check::<81>(d);
        check::<289>(d);
        check::<1156>(d); // LMAX 33: crosses the coefficient table's end
    }
}

// Angle and Cartesian forms agree.
#[test]
fn angles_equal_cartesian() {
    let mut rng = Rng::new(6);
    for _ in 0..100 {
        let t = rng.range(0.0, std::f64::consts::PI);
        let p = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
        let mut a = [0.0; 64];
        let mut c = [0.0; 64];
        spharm::basis::eval_angles(7, t, p, &mut a).unwrap();
        spharm::eval(7, [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()], &mut c).unwrap();
        for k in 0..64 {
            assert_close!(a[k], c[k], 1e-14, "k {k}");
        }
        let ac: [f64; 64] = spharm::basis::eval_angles_const(t, p).unwrap();
        assert_eq!(ac, a);
    }
}

// The real basis from the complex one by MATH.md (6).
#[test]
fn real_from_complex_eq6() {
    let mut rng = Rng::new(7);
    for _ in 0..30 {
        let t = rng.range(0.0, std::f64::consts::PI);
        let p = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
        let mut y = [0.0; 121];
        spharm::basis::eval_angles(10, t, p, &mut y).unwrap();
        for l in 0..=10usize {
            for m in -(l as isize)..=(l as isize) {
                let pos = spharm::legendre::ylm(l, m.abs(), t, p).unwrap();
                let neg = spharm::legendre::ylm(l, -m.abs(), t, p).unwrap();
                let sign = if m.abs() % 2 == 1 { -1.0 } else { 1.0 };
                let s2 = std::f64::consts::FRAC_1_SQRT_2;
                // m > 0: (Y^-m + (-1)^m Y^m)/sqrt2 (real); m < 0: i (Y^m - (-1)^m Y^-m)/sqrt2
                // with Y^m here meaning Y^{-|m|}: i (Y^{-|m|} - (-1)^m Y^{|m|})/sqrt2.
                let want = match m.signum() {
                    0 => pos.re,
                    1 => s2 * (neg.re + sign * pos.re),
                    _ => -s2 * (neg.im - sign * pos.im),
                };
                assert_close!(y[spharm::acn(l, m)], want, 1e-14, "l {l} m {m}");
            }
        }
    }
}
