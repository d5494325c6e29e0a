//! `ShVec`, the runtime-band-limit coefficient vector: each method against the slice or
//! fixed-size function it wraps at the same band limit, against closed forms, and its
//! error cases, which must leave the vector unchanged.
#![cfg(feature = "heapless")]
mod support;

use spharm::{Coeffs, Error, ShVec};
use std::f64::consts::PI;
use support::Rng;

const CAP: usize = 81; // bands 0..=8

fn random_coeffs(rng: &mut Rng, n: usize) -> Vec<f64> {
    (0..n).map(|_| rng.range(-1.0, 1.0)).collect()
}

fn random_rotation(rng: &mut Rng) -> [f64; 9] {
    // The rotation of a random unit quaternion.
    let q: [f64; 4] = core::array::from_fn(|_| rng.range(-1.0, 1.0));
    let r = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|v| v / r);
    [
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    ]
}

#[test]
fn new_from_slice_lmax_and_capacity() {
    assert_eq!(ShVec::<f64, CAP>::MAX_LMAX, 8);
    let mut rng = Rng::new(11);
    let long = random_coeffs(&mut rng, 100);
    for lmax in 0..=8 {
        let n = (lmax + 1) * (lmax + 1);
        let z = ShVec::<f64, CAP>::new(lmax).unwrap();
        assert_eq!((z.lmax(), z.len()), (lmax, n));
        assert!(z.iter().all(|&c| c == 0.0));
        let v = ShVec::<f64, CAP>::from_slice(lmax, &long).unwrap();
        assert_eq!((v.lmax(), v.as_slice()), (lmax, &long[..n]));
        assert_eq!(&*v, &long[..n]);
        let exact = ShVec::<f64, CAP>::from_slice(lmax, &long[..n]).unwrap();
        assert_eq!(exact, v);
    }
    let too_big = Error::BufferTooSmall {
        needed: 100,
        got: CAP,
    };
    assert_eq!(ShVec::<f64, CAP>::new(9), Err(too_big));
    assert_eq!(ShVec::<f64, CAP>::from_slice(9, &long), Err(too_big));
    assert_eq!(
        ShVec::<f64, CAP>::from_slice(3, &long[..15]),
        Err(Error::BufferTooSmall {
            needed: 16,
            got: 15
        })
    );
    assert_eq!(
        ShVec::<f64, CAP>::from_slice(spharm::LMAX_LIMIT + 1, &long),
        Err(Error::LmaxTooLarge)
    );
}

#[test]
fn truncate_and_extend_keep_the_function() {
    let mut rng = Rng::new(12);
    let c = random_coeffs(&mut rng, 49);
    let full = ShVec::<f64, CAP>::from_slice(6, &c).unwrap();

    let mut v = full.clone();
    v.truncate_to(3);
    assert_eq!(v, ShVec::from_slice(3, &c).unwrap());
    for same in [3, 4, usize::MAX] {
        v.truncate_to(same);
        assert_eq!(v.lmax(), 3, "truncate_to({same}) above lmax is a no-op");
    }
    v.truncate_to(0);
    assert_eq!(v.as_slice(), &c[..1]);

    let mut v = ShVec::<f64, CAP>::from_slice(2, &c).unwrap();
    v.extend_to(5).unwrap();
    assert_eq!(v.lmax(), 5);
    assert_eq!(&v[..9], &c[..9]);
    assert!(v[9..].iter().all(|&x| x == 0.0));
    v.extend_to(1).unwrap(); // below: no-op
    assert_eq!(v.lmax(), 5);
    let d = [0.3, -0.5, 0.8];
    let f = ShVec::<f64, CAP>::from_slice(2, &c).unwrap();
    assert_eq!(f.eval(d).unwrap(), {
        let mut short = v.clone();
        short.truncate_to(2);
        short.eval(d).unwrap()
    });

    // Errors leave the vector as it was.
    let before = v.clone();
    assert_eq!(
        v.extend_to(9),
        Err(Error::BufferTooSmall {
            needed: 100,
            got: CAP
        })
    );
    assert_eq!(v.extend_to(usize::MAX), Err(Error::LmaxTooLarge));
    assert_eq!(v, before);
    v.extend_to(8).unwrap();
    assert_eq!(v.len(), CAP);
}

/// `sum_k c_k Y_k(dir)` from `spharm::eval` and a dot product in ACN order.
fn eval_by_slice(lmax: usize, c: &[f64], dir: [f64; 3]) -> f64 {
    let mut y = vec![0.0; (lmax + 1) * (lmax + 1)];
    spharm::eval(lmax, dir, &mut y).unwrap();
    spharm::coeffs::dot(c, &y)
}

#[test]
fn eval_is_the_basis_dot_the_coefficients() {
    let mut rng = Rng::new(13);
    let c = random_coeffs(&mut rng, CAP);
    let mut dirs = support::special_directions();
    dirs.extend((0..50).map(|_| rng.unit().map(|x| 3.0 * x)));
    for lmax in 0..=8 {
        let v = ShVec::<f64, CAP>::from_slice(lmax, &c).unwrap();
        for &d in &dirs {
            let got = v.eval(d).unwrap();
            assert_eq!(got, eval_by_slice(lmax, &c, d), "lmax {lmax} dir {d:?}");
        }
    }
    // The fixed-size type at the same band limits.
    let d = [0.2, 0.7, -0.4];
    let c9: [f64; 9] = c[..9].try_into().unwrap();
    let v9 = ShVec::<f64, CAP>::from(Coeffs(c9));
    assert_eq!(v9.eval(d).unwrap(), Coeffs(c9).eval(d).unwrap());
    let c25: [f64; 25] = c[..25].try_into().unwrap();
    let v25 = ShVec::<f64, CAP>::from(Coeffs(c25));
    assert_eq!(v25.eval(d).unwrap(), Coeffs(c25).eval(d).unwrap());
    // f32 as the same functions in f32.
    let c32: Vec<f32> = c.iter().map(|&x| x as f32).collect();
    let v32 = ShVec::<f32, CAP>::from_slice(6, &c32).unwrap();
    let d32 = d.map(|x| x as f32);
    let mut y = [0.0f32; 49];
    spharm::eval(6, d32, &mut y).unwrap();
    assert_eq!(v32.eval(d32).unwrap(), spharm::coeffs::dot(&c32, &y));

    let v = ShVec::<f64, CAP>::from_slice(5, &c).unwrap();
    assert_eq!(v.eval([0.0; 3]), Err(Error::ZeroVector));
    assert_eq!(v.eval([f64::NAN, 0.0, 1.0]), Err(Error::NonFinite));
    assert_eq!(v.eval([f64::INFINITY, 0.0, 1.0]), Err(Error::NonFinite));
}

// A delta light of intensity 1 from d has c_k = Y_k(d); at d its value is
// sum_l (2l+1)/(4 pi) = (lmax+1)^2 / (4 pi) (Unsold's theorem, MATH.md), and a constant
// radiance 1 (c_00 = sqrt(4 pi)) has irradiance pi at every normal.
#[test]
fn closed_forms() {
    let d = [0.48, -0.6, 0.64];
    for lmax in [0, 1, 2, 3, 5, 8] {
        let mut c = [0.0; CAP];
        spharm::light::directional(lmax, d, 1.0, &mut c).unwrap();
        let v = ShVec::<f64, CAP>::from_slice(lmax, &c).unwrap();
        let n = ((lmax + 1) * (lmax + 1)) as f64;
        assert_close!(v.eval(d).unwrap(), n / (4.0 * PI), 1e-13 * n, "lmax {lmax}");
        let mut sky = ShVec::<f64, CAP>::new(lmax).unwrap();
        sky[0] = (4.0 * PI).sqrt();
        assert_close!(sky.irradiance(d).unwrap(), PI, 1e-14, "lmax {lmax}");
    }
}

#[test]
fn irradiance_rotate_convolve_window_are_the_slice_functions() {
    let mut rng = Rng::new(14);
    let c = random_coeffs(&mut rng, CAP);
    let c32: Vec<f32> = c.iter().map(|&x| x as f32).collect();
    for lmax in 0..=8 {
        let n = (lmax + 1) * (lmax + 1);
        let v = ShVec::<f64, CAP>::from_slice(lmax, &c).unwrap();
        let normal = rng.unit();
        assert_eq!(
            v.irradiance(normal).unwrap(),
            spharm::irradiance(lmax, &c, normal).unwrap()
        );
        let v32 = ShVec::<f32, CAP>::from_slice(lmax, &c32).unwrap();
        let n32 = normal.map(|x| x as f32);
        assert_eq!(
            v32.irradiance(n32).unwrap(),
            spharm::irradiance(lmax, &c32, n32).unwrap()
        );

        let rot = random_rotation(&mut rng);
        let mut want = vec![0.0; n];
        spharm::rotate::by_matrix(lmax, &rot, &c, &mut want).unwrap();
        let r = v.rotate(&rot).unwrap();
        assert_eq!((r.lmax(), r.as_slice()), (lmax, &want[..]));

        let kernel: Vec<f64> = (0..=lmax).map(|l| 1.0 / (1.0 + l as f64)).collect();
        let mut want = c[..n].to_vec();
        spharm::irradiance::convolve(lmax, &mut want, &kernel).unwrap();
        let mut got = v.clone();
        got.convolve(&kernel).unwrap();
        assert_eq!(got.as_slice(), &want[..]);

        let mut w = vec![0.0; lmax + 1];
        spharm::window::hann(lmax, lmax + 1, &mut w).unwrap();
        let mut want = c[..n].to_vec();
        spharm::window::apply(lmax, &mut want, &w).unwrap();
        let mut got = v.clone();
        got.window(&w).unwrap();
        assert_eq!(got.as_slice(), &want[..]);
    }
}

#[test]
fn errors_change_nothing() {
    let mut rng = Rng::new(15);
    let mut c = random_coeffs(&mut rng, 25);
    c[20] = 2.0; // band 4
    let mut v = ShVec::<f64, CAP>::from_slice(4, &c).unwrap();
    let before = v.clone();

    let short = [1.0; 4];
    assert_eq!(
        v.convolve(&short),
        Err(Error::BufferTooSmall { needed: 5, got: 4 })
    );
    assert_eq!(
        v.window(&short),
        Err(Error::BufferTooSmall { needed: 5, got: 4 })
    );
    assert_eq!(
        v.convolve(&[1.0, 1.0, f64::NAN, 1.0, 1.0]),
        Err(Error::NonFinite)
    );
    assert_eq!(
        v.window(&[1.0, 1.0, 1.0, f64::INFINITY, 1.0]),
        Err(Error::NonFinite)
    );
    assert_eq!(
        v.window(&[1.0, 1.0, 1.0, 1.0, f64::MAX]),
        Err(Error::Overflow)
    );
    let reflection = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
    assert_eq!(v.rotate(&reflection), Err(Error::NotRotation));
    assert_eq!(v, before);

    v[7] = f64::NAN;
    assert_eq!(v.irradiance([0.0, 0.0, 1.0]), Err(Error::NonFinite));
    let nan = v.clone();
    let id = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    assert_eq!(v.rotate(&id), Err(Error::NonFinite));
    assert_eq!(v.window(&[1.0; 5]), Err(Error::NonFinite));
    assert_eq!(v.as_slice()[..7], nan.as_slice()[..7]);
    assert!(v[7].is_nan() && v[8..] == nan[8..]);
}

#[test]
fn get_band_and_the_fixed_size_type() {
    let mut rng = Rng::new(16);
    let c: [f64; 16] = random_coeffs(&mut rng, 16).try_into().unwrap();
    let fixed = Coeffs(c);
    let mut v = ShVec::<f64, CAP>::from(fixed);
    assert_eq!(v.lmax(), 3);
    for l in 0..=4usize {
        for m in -(l as isize) - 1..=l as isize + 1 {
            assert_eq!(v.get(l, m), fixed.get(l, m), "l {l} m {m}");
        }
        assert_eq!(v.band(l), fixed.band(l), "band {l}");
    }
    assert_eq!(v.get(2, -1), Some(c[5]));
    v.band_mut(2).unwrap()[0] = 9.0;
    assert_eq!(v.get(2, -2), Some(9.0));
    assert!(v.band_mut(4).is_none());
    v.as_mut_slice()[0] = -1.0;
    assert_eq!(v.as_slice()[0], -1.0);

    // to_coeffs: the same bands, truncated or zero-filled.
    let v = ShVec::<f64, CAP>::from(fixed);
    assert_eq!(v.to_coeffs::<16>(), fixed);
    assert_eq!(v.to_coeffs::<4>().0, c[..4]);
    let wide = v.to_coeffs::<25>();
    assert_eq!((&wide.0[..16], &wide.0[16..]), (&c[..], &[0.0; 9][..]));
    let back: [f64; 16] = wide.0[..16].try_into().unwrap();
    assert_eq!(
        ShVec::<f64, 16>::from(Coeffs(back)),
        ShVec::from_slice(3, &c).unwrap()
    );
}
