//! Numerical stress suite: the basis and the functions around it pushed to the edges of
//! their domains and of the floating-point types, every check with a stated tolerance.
//!
//! - Unsold's identity `sum_m Y_{l,m}^2 = (2l+1)/(4 pi)` at every band up to l = 4096 in f64
//!   and l = 512 in f32, at directions clustered at the poles (`sin t` from 1e-300 to 1e-1
//!   in f64, 1e-45 to 1e-1 in f32), at and near the equator and at random directions; every
//!   value finite. Tolerances per l: [`unsold_tol_f64`], [`unsold_tol_f32`].
//! - The addition theorem at random (and nearly coincident, nearly antipodal, polar) pairs,
//!   every band up to l = 2048, against an independent Bonnet recurrence for `P_l`.
//! - Non-unit directions with subnormal, tiny (1e-300) and huge (1e300, `MAX`) components,
//!   through every entry point that normalizes.
//! - The f32 precision boundaries: for each f32 path, the largest error per range of l and
//!   the first l at which it passes 1e-6, 1e-5 and 1e-4 (the table in the README).
//!
//! Bounded in time (7 to 20 s on two cores with the test profile, opt-level 3), so it runs
//! in the README's `cargo test`. `cargo test --test stress -- --nocapture` prints every
//! measured maximum and the f32 table.
mod support;

use std::f64::consts::PI;
use support::{Rng, band_norm};

/// Neumaier's compensated sum: the reference side of each identity adds no error of its own.
fn csum(values: impl IntoIterator<Item = f64>) -> f64 {
    let (mut s, mut c) = (0.0f64, 0.0f64);
    for v in values {
        let t = s + v;
        if s.abs() >= v.abs() {
            c += (s - t) + v;
        } else {
            c += (v - t) + s;
        }
        s = t;
    }
    s + c
}

fn band<T>(y: &[T], l: usize) -> &[T] {
    &y[l * l..(l + 1) * (l + 1)]
}

/// The largest error seen per range of l (each range `prev < l <= edge`) and the largest
/// ratio of error to the tolerance at its l, with the context of the worst one.
struct Worst {
    name: &'static str,
    edges: &'static [usize],
    tol: fn(usize) -> f64,
    /// Per range: (max error, max error / tolerance, where that ratio occurred).
    max: Vec<(f64, f64, String)>,
}

impl Worst {
    fn new(name: &'static str, edges: &'static [usize], tol: fn(usize) -> f64) -> Self {
        let max = vec![(0.0, 0.0, String::new()); edges.len()];
        Worst {
            name,
            edges,
            tol,
            max,
        }
    }

    fn add(&mut self, l: usize, err: f64, ctx: impl FnOnce() -> String) {
        let i = self
            .edges
            .iter()
            .position(|&edge| l <= edge)
            .unwrap_or_else(|| panic!("{}: l = {l} beyond the last range", self.name));
        let ratio = err / (self.tol)(l);
        let slot = &mut self.max[i];
        slot.0 = slot.0.max(err);
        // NaN compares false: record it so that `check` fails on it.
        if ratio.is_nan() || ratio > slot.1 {
            *slot = (slot.0, ratio, ctx());
        }
    }

    /// Prints the maxima and fails on the first range with an error above its tolerance.
    fn check(&self) {
        println!("{}:", self.name);
        let mut lo = 0;
        for (edge, (err, ratio, ctx)) in self.edges.iter().zip(&self.max) {
            println!(
                "  {lo:>4} <= l <= {edge:>4}: max {err:.2e} (tolerance {:.1e} at l = {edge}), \
                 max error / tolerance {ratio:.2} at {ctx}",
                (self.tol)(*edge)
            );
            lo = edge + 1;
        }
        for (edge, (_, ratio, ctx)) in self.edges.iter().zip(&self.max) {
            assert!(
                *ratio <= 1.0,
                "{}: l <= {edge}: error {ratio:.2} times the tolerance at {ctx}",
                self.name
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Unsold's identity
// ---------------------------------------------------------------------------------------

/// The ranges of l over which the Unsold maxima are reported.
const UNSOLD_EDGES: &[usize] = &[8, 64, 512, 2048, 4096];

/// Tolerance on the relative Unsold error `|sum_m Y_{l,m}^2 / ((2l+1)/(4 pi)) - 1|` in f64
/// at band l: `1e-14 + 3 l eps`.
///
/// A normalized direction is unit only to rounding: `|u|^2 = 1 + delta`, `|delta|` up to
/// about 1.5 eps (each component within 1.5 ulp). The recurrence behaves as a polynomial
/// homogeneous of degree l in `u`, so band l's sum of squares carries the factor
/// `(1 + delta)^l`: a relative error of about `l delta` (measured `0.8 l delta` at a random
/// direction, 1.0e-12 at l = 4096, by computing `delta` exactly with fma). No algorithm
/// that starts from a rounded unit vector avoids it. The `1e-14` covers the rounding of
/// the recurrence itself (at most 4e-15 measured at the poles, where `delta` vanishes).
fn unsold_tol_f64(l: usize) -> f64 {
    1e-14 + 3.0 * l as f64 * f64::EPSILON
}

/// The same in f32 (the squares summed in f64, so only the f32 values' own errors count):
/// `2e-6 + 3 l eps_f32`, with the same reason for the term in l (9.3e-5 measured at l = 512
/// at a random direction, 1.5e-6 for l <= 8).
fn unsold_tol_f32(l: usize) -> f64 {
    2e-6 + 3.0 * l as f64 * f32::EPSILON as f64
}

/// `sin t = 10^-e` for these `e`: directions clustered at both poles, down to 1e-300.
const POLE_EXPONENTS_F64: &[i32] = &[
    1, 2, 3, 4, 6, 8, 11, 16, 24, 32, 50, 75, 100, 150, 200, 250, 300,
];

/// The same for f32, down to the subnormal 1e-45 (the smallest f32 is 1.4e-45).
const POLE_EXPONENTS_F32: &[i32] = &[1, 2, 3, 4, 5, 6, 8, 10, 15, 20, 25, 30, 35, 38, 40, 42, 45];

/// The unit direction with `sin t = s` and azimuth `phi`, at the north (`z_sign = 1`) or
/// south (`-1`) pole.
fn near_pole(s: f64, z_sign: f64, phi: f64) -> [f64; 3] {
    [
        s * phi.cos(),
        s * phi.sin(),
        z_sign * ((1.0 - s) * (1.0 + s)).sqrt(),
    ]
}

fn pole_directions(exponents: &[i32]) -> Vec<[f64; 3]> {
    let mut v = vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
    for (i, &e) in exponents.iter().enumerate() {
        let s = 10f64.powi(-e);
        let phi = 0.4 + 1.3 * i as f64;
        v.push(near_pole(s, 1.0, phi));
        v.push(near_pole(s, -1.0, -phi));
    }
    v
}

/// On the equator, and off it by 1e-300, 1e-17, 1e-8 and 1e-3 in z.
fn equator_directions() -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for (i, dz) in [0.0f64, 1e-300, -1e-17, 1e-8, -1e-3]
        .into_iter()
        .enumerate()
    {
        let phi = -2.9 + 1.7 * i as f64;
        let s = ((1.0 - dz) * (1.0 + dz)).sqrt();
        v.push([s * phi.cos(), s * phi.sin(), dz]);
    }
    v
}

/// Checks every band of one evaluation: all values finite, Unsold to the tolerances.
fn unsold_bands<T: Copy + Into<f64>>(y: &[T], lmax: usize, worst: &mut Worst, what: &str) {
    for l in 0..=lmax {
        let vals = band(y, l);
        let sum = csum(vals.iter().map(|&v| {
            let v: f64 = v.into();
            assert!(v.is_finite(), "{what}: Y_{l},m = {v}");
            v * v
        }));
        let want = band_norm(l).powi(2);
        worst.add(l, (sum / want - 1.0).abs(), || format!("l = {l}, {what}"));
    }
}

#[test]
fn unsold_f64_to_l_4096_at_the_poles() {
    let lmax = 4096;
    let mut y = vec![0.0f64; (lmax + 1) * (lmax + 1)];
    let mut worst = Worst::new(
        "Unsold f64, poles (sin t = 1e-300 .. 1e-1)",
        UNSOLD_EDGES,
        unsold_tol_f64,
    );
    for d in pole_directions(POLE_EXPONENTS_F64) {
        spharm::eval(lmax, d, &mut y).unwrap();
        unsold_bands(&y, lmax, &mut worst, &format!("dir {d:?}"));
    }
    worst.check();
}

#[test]
fn unsold_f64_to_l_4096_at_the_equator_and_random_directions() {
    let lmax = 4096;
    let mut y = vec![0.0f64; (lmax + 1) * (lmax + 1)];
    let mut rng = Rng::new(101);
    let mut dirs = equator_directions();
    dirs.extend((0..6).map(|_| rng.unit()));
    let mut worst = Worst::new(
        "Unsold f64, equator and random",
        UNSOLD_EDGES,
        unsold_tol_f64,
    );
    for d in dirs {
        spharm::eval(lmax, d, &mut y).unwrap();
        unsold_bands(&y, lmax, &mut worst, &format!("dir {d:?}"));
    }
    worst.check();
}

#[test]
fn unsold_f32_to_l_512() {
    let lmax = 512;
    let mut y = vec![0.0f32; (lmax + 1) * (lmax + 1)];
    let mut rng = Rng::new(102);
    let mut dirs = pole_directions(POLE_EXPONENTS_F32);
    dirs.extend(equator_directions());
    dirs.extend((0..20).map(|_| rng.unit()));
    let mut worst = Worst::new(
        "Unsold f32, poles (sin t = 1e-45 .. 1e-1), equator, random",
        &UNSOLD_EDGES[..3],
        unsold_tol_f32,
    );
    for d in dirs {
        let d32 = d.map(|c| c as f32);
        spharm::eval(lmax, d32, &mut y).unwrap();
        unsold_bands(&y, lmax, &mut worst, &format!("dir {d32:?}"));
    }
    worst.check();
}

// ---------------------------------------------------------------------------------------
// The addition theorem
// ---------------------------------------------------------------------------------------

/// `P_0(x) ..= P_lmax(x)` by Bonnet's recurrence `(l+1) P_{l+1} = (2l+1) x P_l - l P_{l-1}`
/// (forward, stable for |x| <= 1): independent of the library.
fn legendre_p(lmax: usize, x: f64) -> Vec<f64> {
    let mut p = vec![1.0, x];
    for l in 1..lmax {
        let next = ((2 * l + 1) as f64 * x * p[l] - l as f64 * p[l - 1]) / (l + 1) as f64;
        p.push(next);
    }
    p.truncate(lmax + 1);
    p
}

/// Tolerances on `|sum_m Y_{l,m}(a) Y_{l,m}(b) - (2l+1)/(4 pi) P_l(a . b)|` over
/// `(2l+1)/(4 pi)`, beyond the reference's own uncertainty (the change of `P_l` when `a . b`
/// moves by 4 ulp, subtracted per band): 1e-14 (l <= 64), 3e-14 (l <= 512), 6e-14
/// (l <= 2048). By Cauchy-Schwarz the error is at most twice the basis error times the
/// band norm: measured 1.1e-15, 5e-15 and 1.1e-14.
fn addition_tol(l: usize) -> f64 {
    match l {
        0..=64 => 1e-14,
        65..=512 => 3e-14,
        _ => 6e-14,
    }
}

fn rotate_about(axis: [f64; 3], angle: f64, v: [f64; 3]) -> [f64; 3] {
    // Rodrigues: v cos + (k x v) sin + k (k . v)(1 - cos), k = axis / |axis|.
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let k = axis.map(|c| c / n);
    let (s, c) = angle.sin_cos();
    let kxv = [
        k[1] * v[2] - k[2] * v[1],
        k[2] * v[0] - k[0] * v[2],
        k[0] * v[1] - k[1] * v[0],
    ];
    let kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    [0, 1, 2].map(|i| v[i] * c + kxv[i] * s + k[i] * kv * (1.0 - c))
}

#[test]
fn addition_theorem_to_l_2048() {
    let lmax = 2048;
    let mut rng = Rng::new(103);
    let mut pairs: Vec<([f64; 3], [f64; 3])> = (0..6).map(|_| (rng.unit(), rng.unit())).collect();
    for angle in [1e-3, 1e-7] {
        let a = rng.unit();
        pairs.push((a, rotate_about(rng.unit(), angle, a)));
        let b = rotate_about(rng.unit(), angle, a).map(|c| -c);
        pairs.push((a, b));
    }
    pairs.push((near_pole(1e-200, 1.0, 0.3), near_pole(1e-100, -1.0, 2.0)));
    pairs.push((near_pole(1e-30, 1.0, 0.3), rng.unit()));
    pairs.push((equator_directions()[0], near_pole(1e-8, 1.0, 1.0)));

    let n = (lmax + 1) * (lmax + 1);
    let (mut ya, mut yb) = (vec![0.0f64; n], vec![0.0f64; n]);
    let mut worst = Worst::new("addition theorem f64", &[64, 512, 2048], addition_tol);
    for (a, b) in pairs {
        spharm::eval(lmax, a, &mut ya).unwrap();
        spharm::eval(lmax, b, &mut yb).unwrap();
        let x = csum((0..3).map(|i| a[i] * b[i])).clamp(-1.0, 1.0);
        let delta = 4.0 * f64::EPSILON;
        let p = legendre_p(lmax, x);
        let (p_hi, p_lo) = (
            legendre_p(lmax, (x + delta).min(1.0)),
            legendre_p(lmax, (x - delta).max(-1.0)),
        );
        for l in 0..=lmax {
            let dot = csum(band(&ya, l).iter().zip(band(&yb, l)).map(|(p, q)| p * q));
            let scale = band_norm(l).powi(2);
            let conditioning = (p_hi[l] - p[l]).abs().max((p_lo[l] - p[l]).abs());
            let err = ((dot - scale * p[l]).abs() / scale - conditioning).max(0.0);
            worst.add(l, err, || format!("l = {l}, a . b = {x}"));
        }
    }
    worst.check();
}

// ---------------------------------------------------------------------------------------
// Non-unit directions: subnormal, tiny and huge components
// ---------------------------------------------------------------------------------------

/// `v / |v|` computed by an exact power-of-two rescale first (independent of the library's
/// `normalize`, which does the same; the test checks it agrees).
fn unit_by_rescale(v: [f64; 3]) -> [f64; 3] {
    let big = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let e = big.log2().floor() as i32;
    // Two steps, so that 2^-e itself never overflows or underflows.
    let s1 = 2f64.powi(-e / 2);
    let s2 = 2f64.powi(-e - (-e / 2));
    let w = v.map(|c| c * s1 * s2);
    let n = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
    w.map(|c| c / n)
}

/// Non-unit f64 inputs with extreme components and the unit direction each means.
fn extreme_cases_f64() -> Vec<([f64; 3], [f64; 3])> {
    let sub = 5e-324; // the smallest subnormal
    let r3 = 1.0 / 3f64.sqrt();
    let mut v = vec![
        ([sub, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, -sub, 0.0], [0.0, -1.0, 0.0]),
        ([0.0, 0.0, sub], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, -sub], [0.0, 0.0, -1.0]),
        ([sub, sub, sub], [r3, r3, r3]),
        ([-sub, sub, -sub], [-r3, r3, -r3]),
        ([f64::MAX, f64::MAX, f64::MAX], [r3, r3, r3]),
        ([f64::MAX, -f64::MAX, -f64::MAX], [r3, -r3, -r3]),
        ([f64::MAX, sub, 0.0], [1.0, 0.0, 0.0]),
        ([sub, 0.0, -f64::MAX], [0.0, 0.0, -1.0]),
        ([1e300, 1e-300, sub], [1.0, 0.0, 0.0]),
        ([1e-300, 0.0, -1e300], [0.0, 0.0, -1.0]),
    ];
    // Exact ratios at every scale: (3, -4, 12)/13 and (1, 2, -2)/3.
    for s in [
        1e-320, 1e-310, 1e-300, 1e-150, 1e-20, 1.0, 1e20, 1e150, 1e300, 1e305,
    ] {
        for (p, q) in [([3.0, -4.0, 12.0], 13.0), ([1.0, 2.0, -2.0], 3.0)] {
            let d: [f64; 3] = p.map(|c: f64| c * s);
            // Subnormal scales round the components: the meant direction is that of the
            // rounded vector.
            let want = if s < 1e-300 {
                unit_by_rescale(d)
            } else {
                p.map(|c| c / q)
            };
            v.push((d, want));
        }
    }
    // Mixed magnitudes: a huge or tiny component beside ordinary-ratio ones.
    for d in [
        [
            f64::MIN_POSITIVE,
            f64::MIN_POSITIVE / 2.0,
            -f64::MIN_POSITIVE / 4.0,
        ],
        [3e-310, -4e-310, 1.2e-309],
        [1e300, 2e299, -3e298],
        [1e-300, -2e-301, 3e-302],
        [f64::MAX, f64::MAX / 3.0, -f64::MAX / 7.0],
    ] {
        v.push((d, unit_by_rescale(d)));
    }
    v
}

#[test]
fn extreme_components_f64() {
    let lmax = 256;
    let n = (lmax + 1) * (lmax + 1);
    let (mut y, mut want) = (vec![0.0f64; n], vec![0.0f64; n]);
    let mut worst = 0.0f64;
    for (d, unit) in extreme_cases_f64() {
        spharm::eval(lmax, d, &mut y).unwrap();
        spharm::eval_unit(lmax, unit, &mut want).unwrap();
        let u = spharm::basis::normalize(d).unwrap();
        for i in 0..3 {
            assert_close!(u[i], unit[i], 4.0 * f64::EPSILON, "normalize({d:?})");
        }
        for l in 0..=lmax {
            // Both directions are within 2 ulp of each other, and Y_l moves by at most
            // about l times the band norm per radian.
            let tol = (2.0 + 4.0 * l as f64) * f64::EPSILON * band_norm(l);
            for (k, (a, b)) in band(&y, l).iter().zip(band(&want, l)).enumerate() {
                assert!(
                    a.is_finite(),
                    "{d:?}: Y_{l},{} = {a}",
                    k as isize - l as isize
                );
                assert_close!(*a, *b, tol, "{d:?}, l = {l}, k = {}", l * l + k);
                worst = worst.max((a - b).abs() / band_norm(l));
            }
        }
    }
    println!("extreme components f64, l <= {lmax}: max |error| / band norm {worst:.2e}");
}

// Scaling a direction by a power of two changes nothing: the rescale in `normalize` is
// exact, so the values are bit-for-bit those of the unscaled direction, over the whole
// exponent range where the components stay normal.
#[test]
fn power_of_two_scalings_are_exact() {
    let lmax = 40;
    let n = (lmax + 1) * (lmax + 1);
    let mut rng = Rng::new(104);
    let (mut y0, mut y) = (vec![0.0f64; n], vec![0.0f64; n]);
    let (mut z0, mut z) = (vec![0.0f32; n], vec![0.0f32; n]);
    for _ in 0..8 {
        // Components in [0.1, 1] in magnitude, so every scaling below keeps them normal.
        let d = rng.unit().map(|c| c.signum() * (0.1 + 0.9 * c.abs()));
        spharm::eval(lmax, d, &mut y0).unwrap();
        for e in [
            -1018, -1000, -600, -100, -30, -1, 1, 30, 100, 600, 1000, 1023,
        ] {
            let s = 2f64.powi(e);
            spharm::eval(lmax, d.map(|c| c * s), &mut y).unwrap();
            assert!(y == y0, "f64 {d:?} * 2^{e}");
        }
        let d32 = d.map(|c| c as f32);
        spharm::eval(lmax, d32, &mut z0).unwrap();
        for e in [-122, -100, -60, -10, -1, 1, 10, 60, 100, 127] {
            let s = 2f32.powi(e);
            spharm::eval(lmax, d32.map(|c| c * s), &mut z).unwrap();
            assert!(z == z0, "f32 {d32:?} * 2^{e}");
        }
    }
}

#[test]
fn extreme_components_f32() {
    let lmax = 64;
    let n = (lmax + 1) * (lmax + 1);
    let sub = f32::from_bits(1); // 1.4e-45
    let r3 = 1.0 / 3f64.sqrt();
    let mut cases: Vec<([f32; 3], [f64; 3])> = vec![
        ([sub, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, 0.0, -sub], [0.0, 0.0, -1.0]),
        ([sub, sub, sub], [r3, r3, r3]),
        ([f32::MAX, -f32::MAX, f32::MAX], [r3, -r3, r3]),
        ([f32::MAX, sub, 0.0], [1.0, 0.0, 0.0]),
        ([1e38, 1e-38, sub], [1.0, 0.0, 0.0]),
    ];
    for s in [1e-44f32, 1e-40, 1e-38, 1e-20, 1.0, 1e20, 1e37] {
        let d = [3.0f32 * s, -4.0 * s, 12.0 * s];
        // Subnormal scales round the components: the meant direction is the rounded one's.
        cases.push((d, unit_by_rescale(d.map(f64::from))));
    }
    let (mut y, mut want) = (vec![0.0f32; n], vec![0.0f64; n]);
    let mut worst = 0.0f64;
    for (d, unit) in cases {
        spharm::eval(lmax, d, &mut y).unwrap();
        spharm::eval_unit(lmax, unit, &mut want).unwrap();
        for l in 0..=lmax {
            // The f32 accuracy of the basis (1e-5 of the band norm to l = 64) plus the
            // direction's rounding to f32, which moves band l by about l ulp.
            let tol = (1e-5 + 2.0 * l as f64 * f32::EPSILON as f64) * band_norm(l);
            for (a, b) in band(&y, l).iter().zip(band(&want, l)) {
                assert!(a.is_finite(), "{d:?}: l = {l}: {a}");
                assert_close!(*a, *b, tol, "{d:?}, l = {l}");
                worst = worst.max((*a as f64 - b).abs() / band_norm(l));
            }
        }
    }
    println!("extreme components f32, l <= {lmax}: max |error| / band norm {worst:.2e}");
}

// Every other entry point that normalizes a direction gives, at an extreme non-unit
// input, what it gives at the unit direction meant.
#[test]
fn extreme_components_through_every_normalizing_entry_point() {
    let lmax = 12;
    let n = (lmax + 1) * (lmax + 1);
    let mut rng = Rng::new(105);
    let light: Vec<f64> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
    for (d, unit) in extreme_cases_f64() {
        let ctx = format!("{d:?}");
        let e = spharm::irradiance(lmax, &light, d).unwrap();
        let e_unit = spharm::irradiance(lmax, &light, unit).unwrap();
        assert_close!(e, e_unit, 1e-13, "irradiance at {ctx}");

        let mut out = [0.0f64; 2];
        spharm::irradiance::eval_batch(lmax, &light, &[d, unit], &mut out).unwrap();
        assert_close!(out[0], out[1], 1e-13, "irradiance_batch at {ctx}");

        let check_same = |f: &dyn Fn([f64; 3], &mut [f64]), what: &str| {
            let (mut a, mut b) = (vec![0.25f64; n], vec![0.25f64; n]);
            f(d, &mut a);
            f(unit, &mut b);
            for (k, (p, q)) in a.iter().zip(&b).enumerate() {
                assert!(p.is_finite(), "{what} at {ctx}: k = {k}: {p}");
                assert_close!(*p, *q, 1e-12, "{what} at {ctx}, k = {k}");
            }
        };
        check_same(
            &|v, c| spharm::light::directional(lmax, v, 2.0, c).unwrap(),
            "project_directional",
        );
        check_same(
            &|v, c| spharm::light::cone(lmax, v, 0.3, 1.5, c).unwrap(),
            "project_cone",
        );
        check_same(
            &|v, c| spharm::light::sphere(lmax, v, 1.0, 4.0, 2.0, c).unwrap(),
            "project_sphere_light",
        );
        check_same(
            &|v, c| spharm::light::hemisphere(lmax, v, 1.0, 0.2, c).unwrap(),
            "project_hemisphere",
        );
        check_same(
            &|v, c| {
                spharm::project::samples(lmax, &[v, [0.0, 1.0, 0.0]], &[1.5, 0.5], &[0.7, 0.2], c)
                    .unwrap()
            },
            "project_samples",
        );
        check_same(
            &|v, c| spharm::basis::eval_batch(lmax, &[v], c).unwrap(),
            "eval_batch",
        );
    }
}

// Legendre functions and the complex harmonics at the edges of their domains: x at and
// next to +-1 and 0 (subnormal), l up to 4096, polar angles down to 1e-300 and azimuths
// up to 1e300. Every value finite and within its bound: |N_l^m| <= sqrt(l + 1/2) and the
// complex Unsold identity sum_m |Y_l^m|^2 = (2l+1)/(4 pi).
#[test]
fn legendre_and_complex_at_the_edges() {
    let next_below_one = 1.0 - f64::EPSILON / 2.0;
    let xs = [
        1.0,
        -1.0,
        next_below_one,
        -next_below_one,
        1.0 - 1e-10,
        0.0,
        -0.0,
        5e-324,
        -1e-300,
        0.5,
    ];
    for l in [0usize, 1, 2, 3, 10, 100, 1000, 4095, 4096] {
        for &x in &xs {
            for m in [0, 1, l / 3, l / 2, l.saturating_sub(1), l]
                .into_iter()
                .filter(|&m| m <= l)
            {
                for m in [m as isize, -(m as isize)] {
                    let v = spharm::legendre::nlm(l, m, x).unwrap();
                    let bound = ((l as f64 + 0.5) * (1.0 + 1e-12)).sqrt();
                    assert!(v.is_finite() && v.abs() <= bound, "N_{l}^{m}({x}) = {v}");
                    // P_l^m is finite or an Overflow error, never NaN or infinite.
                    match spharm::legendre::plm(l, m, x) {
                        Ok(p) => assert!(p.is_finite(), "P_{l}^{m}({x}) = {p}"),
                        Err(e) => assert_eq!(e, spharm::Error::Overflow, "P_{l}^{m}({x})"),
                    }
                    let v32 = spharm::legendre::nlm(l, m, x as f32).unwrap();
                    assert!(v32.is_finite() && (v32 as f64).abs() <= bound * (1.0 + 1e-6));
                    match spharm::legendre::plm(l, m, x as f32) {
                        Ok(p) => assert!(p.is_finite(), "f32 P_{l}^{m}({x}) = {p}"),
                        Err(e) => assert_eq!(e, spharm::Error::Overflow, "f32 P_{l}^{m}({x})"),
                    }
                }
            }
        }
    }
    let thetas = [0.0, 1e-300, 1e-150, 1e-8, 0.5, PI / 2.0, PI - 1e-8, PI];
    let phis = [0.0, -1e-300, 1.0, -PI, 1.6e6, -spharm::ANGLE_MAX];
    for l in [0usize, 1, 5, 64, 512] {
        for &theta in &thetas {
            // Beyond ANGLE_MAX an azimuth is refused, never turned into NaN.
            for phi in [1e10, 1e300, -f64::MAX] {
                let r = spharm::legendre::ylm(l, l as isize, theta, phi);
                assert_eq!(
                    r.err(),
                    Some(spharm::Error::Domain),
                    "Y_{l}^{l}({theta}, {phi})"
                );
            }
            for &phi in &phis {
                let want = band_norm(l).powi(2);
                let sum = csum((-(l as isize)..=l as isize).map(|m| {
                    let y = spharm::legendre::ylm(l, m, theta, phi).unwrap();
                    assert!(
                        y.re.is_finite() && y.im.is_finite(),
                        "Y_{l}^{m}({theta}, {phi})"
                    );
                    y.re * y.re + y.im * y.im
                }));
                assert_close!(
                    sum,
                    want,
                    1e-13 * want,
                    "complex Unsold l = {l}, {theta}, {phi}"
                );
                // ANGLE_MAX rounds up in f32: the float just inside it.
                let phi32 = phi as f32;
                let phi32 = if (phi32 as f64).abs() > spharm::ANGLE_MAX {
                    phi32 * (1.0 - f32::EPSILON)
                } else {
                    phi32
                };
                let sum32 = csum((-(l as isize)..=l as isize).map(|m| {
                    let y = spharm::legendre::ylm(l, m, theta as f32, phi32).unwrap();
                    assert!(y.re.is_finite() && y.im.is_finite());
                    (y.re as f64).powi(2) + (y.im as f64).powi(2)
                }));
                assert_close!(
                    sum32,
                    want,
                    3e-5 * want,
                    "f32 complex Unsold l = {l}, {theta}, {phi}"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// The f32 precision boundaries
// ---------------------------------------------------------------------------------------
//
// Every f32 path against the same computation in f64 at the same inputs (each f32 input
// converted exactly to f64). The f64 reference is spharm's own f64 result: within 1e-13 of
// the band norm for l <= 64 and 3e-14 up to l = 2048 of mpmath's 50-digit values
// (tests/reference.rs), seven orders of magnitude below the f32 errors measured here, so it
// serves as exact.

/// Upper edges of the l ranges of the table.
const TABLE_EDGES: [usize; 7] = [2, 8, 16, 64, 128, 256, 512];
/// The thresholds whose first crossing the table reports.
const THRESHOLDS: [f64; 3] = [1e-6, 1e-5, 1e-4];

/// The error of one f32 path, per l (NaN where the path has no value at that l).
struct Profile {
    name: &'static str,
    scale: &'static str,
    err: Vec<f64>,
}

impl Profile {
    fn new(name: &'static str, scale: &'static str) -> Self {
        Profile {
            name,
            scale,
            err: vec![f64::NAN; TABLE_EDGES[TABLE_EDGES.len() - 1] + 1],
        }
    }

    fn add(&mut self, l: usize, e: f64) {
        assert!(e.is_finite(), "{}: l = {l}: error {e}", self.name);
        let slot = &mut self.err[l];
        if slot.is_nan() || e > *slot {
            *slot = e;
        }
    }

    /// The largest error in `lo..=hi`, or None where no l of the range was measured.
    fn max_in(&self, lo: usize, hi: usize) -> Option<f64> {
        self.err[lo..=hi]
            .iter()
            .filter(|e| !e.is_nan())
            .copied()
            .reduce(f64::max)
    }

    fn first_above(&self, t: f64) -> String {
        match self.err.iter().position(|&e| e > t) {
            Some(l) => format!("{l}"),
            None => {
                let last = self.err.iter().rposition(|e| !e.is_nan()).unwrap_or(0);
                format!("> {last}")
            }
        }
    }

    fn row(&self) -> String {
        let mut cells = vec![format!("`{}`", self.name), self.scale.to_string()];
        let mut lo = 0;
        for &hi in &TABLE_EDGES {
            cells.push(match self.max_in(lo, hi) {
                Some(e) => format!("{e:.1e}"),
                None => String::new(),
            });
            lo = hi + 1;
        }
        for t in THRESHOLDS {
            cells.push(self.first_above(t));
        }
        format!("| {} |", cells.join(" | "))
    }
}

fn f32_test_directions() -> Vec<[f32; 3]> {
    let mut rng = Rng::new(106);
    let mut v: Vec<[f32; 3]> = pole_directions(POLE_EXPONENTS_F32)
        .into_iter()
        .chain(equator_directions())
        .chain((0..24).map(|_| rng.unit()))
        .map(|d| d.map(|c| c as f32))
        .collect();
    v.extend([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.6, 0.8, 0.0]]);
    v
}

fn profile_eval(unit: bool) -> Profile {
    let lmax = 512;
    let n = (lmax + 1) * (lmax + 1);
    let mut p = if unit {
        Profile::new("eval_unit", "band norm")
    } else {
        Profile::new("eval", "band norm")
    };
    let (mut y32, mut y64) = (vec![0.0f32; n], vec![0.0f64; n]);
    for d in f32_test_directions() {
        if unit {
            // The f64 value at the same (not exactly unit) input: both evaluate the same
            // polynomials there.
            spharm::eval_unit(lmax, d, &mut y32).unwrap();
            spharm::eval_unit(lmax, d.map(f64::from), &mut y64).unwrap();
        } else {
            spharm::eval(lmax, d, &mut y32).unwrap();
            spharm::eval(lmax, d.map(f64::from), &mut y64).unwrap();
        }
        for l in 0..=lmax {
            let e = band(&y32, l)
                .iter()
                .zip(band(&y64, l))
                .map(|(&a, &b)| (a as f64 - b).abs())
                .fold(0.0, f64::max);
            p.add(l, e / band_norm(l));
        }
    }
    p
}

fn profile_eval_fixed() -> Profile {
    let mut p = Profile::new("eval_l2, eval_const", "band norm");
    for d in f32_test_directions() {
        let u = spharm::basis::normalize(d).unwrap();
        let (a, b) = (spharm::eval_l2(u), spharm::eval_l2(u.map(f64::from)));
        let c32: [f32; 289] = spharm::eval_const(d).unwrap();
        let c64: [f64; 289] = spharm::eval_const(d.map(f64::from)).unwrap();
        for l in 0..=16 {
            let mut e = band(&c32, l)
                .iter()
                .zip(band(&c64, l))
                .map(|(&x, &y)| (x as f64 - y).abs())
                .fold(0.0, f64::max);
            if l <= 2 {
                e = band(&a, l)
                    .iter()
                    .zip(band(&b, l))
                    .map(|(&x, &y)| (x as f64 - y).abs())
                    .fold(e, f64::max);
            }
            p.add(l, e / band_norm(l));
        }
    }
    p
}

/// x values for the Legendre rows: random, and clustered at +-1 and 0.
fn f32_test_xs() -> Vec<f32> {
    let mut rng = Rng::new(107);
    let mut v: Vec<f32> = (0..12).map(|_| rng.range(-1.0, 1.0) as f32).collect();
    for s in [1e-1f32, 1e-2, 1e-3, 1e-4, 1e-6, 6e-8] {
        v.extend([1.0 - s, s - 1.0, s, -s]);
    }
    v.extend([1.0, -1.0, 0.0]);
    v
}

/// The orders sampled at degree l: the ends, the middle and a few between.
fn sample_orders(l: usize) -> Vec<isize> {
    let mut ms: Vec<usize> = vec![
        0,
        1,
        2,
        l / 4,
        l / 2,
        3 * l / 4,
        l.saturating_sub(2),
        l.saturating_sub(1),
        l,
    ];
    ms.retain(|&m| m <= l);
    ms.sort_unstable();
    ms.dedup();
    ms.iter()
        .flat_map(|&m| [m as isize, -(m as isize)])
        .collect()
}

fn profile_legendre_norm() -> Profile {
    let mut p = Profile::new("legendre_norm", "sqrt(l + 1/2)");
    let xs = f32_test_xs();
    for l in (0..=512).filter(|&l| l <= 20 || l % 4 == 0) {
        for m in sample_orders(l) {
            for &x in &xs {
                let a = spharm::legendre::nlm(l, m, x).unwrap();
                let b = spharm::legendre::nlm(l, m, x as f64).unwrap();
                p.add(l, (a as f64 - b).abs() / (l as f64 + 0.5).sqrt());
            }
        }
    }
    p
}

fn profile_legendre() -> Profile {
    let mut p = Profile::new("legendre", "sqrt(l + 1/2) sqrt((l+m)!/(l-m)!)");
    let xs = f32_test_xs();
    for l in (0..=512usize).filter(|&l| l <= 40 || l % 4 == 0) {
        for m in sample_orders(l) {
            let ma = m.unsigned_abs();
            // (l+|m|)!/(l-|m|)!, in f64 (finite here: the f32 value overflows far sooner).
            let ratio: f64 = (l - ma + 1..=l + ma).map(|k| k as f64).product();
            let scale = (l as f64 + 0.5).sqrt()
                * if m >= 0 {
                    ratio.sqrt()
                } else {
                    1.0 / ratio.sqrt()
                };
            // Orders whose scale overflows f64, or whose values underflow f32's normal
            // range (P_l^-m for large m: gradual underflow, then 0), are not compared.
            if !(scale.is_finite() && scale >= f32::MIN_POSITIVE as f64 / f32::EPSILON as f64) {
                continue;
            }
            for &x in &xs {
                // f32 P_l^m overflows near l = 35: only the values it returns are compared.
                if let Ok(a) = spharm::legendre::plm(l, m, x) {
                    let b = spharm::legendre::plm(l, m, x as f64).unwrap();
                    p.add(l, (a as f64 - b).abs() / scale);
                }
            }
        }
    }
    p
}

fn profile_complex() -> Profile {
    let mut p = Profile::new("complex", "band norm");
    let mut rng = Rng::new(108);
    let mut angles: Vec<(f32, f32)> = (0..10)
        .map(|_| (rng.range(0.0, PI) as f32, rng.range(-PI, PI) as f32))
        .collect();
    angles.extend([
        (0.0, 0.3),
        (1e-30, 1.0),
        (1e-4, -2.0),
        (3.1415925, 0.5),
        (1.5707964, 3.0),
    ]);
    for l in (0..=512).filter(|&l| l <= 20 || l % 4 == 0) {
        for m in sample_orders(l) {
            for &(t, f) in &angles {
                let a = spharm::legendre::ylm(l, m, t, f).unwrap();
                let b = spharm::legendre::ylm(l, m, t as f64, f as f64).unwrap();
                let e = (a.re as f64 - b.re).hypot(a.im as f64 - b.im);
                p.add(l, e / band_norm(l));
            }
        }
    }
    p
}

/// The rotation nearest to `m` (a few steps of the polar iteration `R <- (R + R^-T)/2`).
fn orthogonalize(m: [f64; 9]) -> [f64; 9] {
    let mut r = m;
    for _ in 0..8 {
        let [a, b, c, d, e, f, g, h, i] = r;
        let det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
        // R^-T = cofactor matrix / det.
        let cof = [
            e * i - f * h,
            -(d * i - f * g),
            d * h - e * g,
            -(b * i - c * h),
            a * i - c * g,
            -(a * h - b * g),
            b * f - c * e,
            -(a * f - c * d),
            a * e - b * d,
        ];
        r = [0, 1, 2, 3, 4, 5, 6, 7, 8].map(|k| 0.5 * (r[k] + cof[k] / det));
    }
    r
}

fn profile_rotate() -> Profile {
    let lmax = 512;
    let n = (lmax + 1) * (lmax + 1);
    let mut p = Profile::new("rotate", "band coefficient norm");
    let mut rng = Rng::new(109);
    let a32: Vec<f32> = (0..n).map(|_| rng.range(-1.0, 1.0) as f32).collect();
    let a64: Vec<f64> = a32.iter().map(|&v| v.into()).collect();
    let (mut b32, mut b64) = (vec![0.0f32; n], vec![0.0f64; n]);
    for _ in 0..2 {
        let r32 = rng.rotation().map(|v| v as f32);
        // f64 cannot take the f32 matrix itself (it is orthogonal only to 1e-7, and the f64
        // check allows 1e-12): the reference rotates by the exact rotation nearest to it.
        let r64 = orthogonalize(r32.map(f64::from));
        spharm::rotate::by_matrix(lmax, &r32, &a32, &mut b32).unwrap();
        spharm::rotate::by_matrix(lmax, &r64, &a64, &mut b64).unwrap();
        for l in 0..=lmax {
            let norm = csum(band(&a64, l).iter().map(|v| v * v)).sqrt();
            let e = csum(
                band(&b32, l)
                    .iter()
                    .zip(band(&b64, l))
                    .map(|(&x, &y)| (x as f64 - y).powi(2)),
            )
            .sqrt();
            p.add(l, e / norm);
        }
    }
    p
}

fn profile_rotate_z() -> Profile {
    let lmax = 512;
    let n = (lmax + 1) * (lmax + 1);
    let mut p = Profile::new("rotate_z", "band coefficient norm");
    let mut rng = Rng::new(110);
    let a32: Vec<f32> = (0..n).map(|_| rng.range(-1.0, 1.0) as f32).collect();
    let a64: Vec<f64> = a32.iter().map(|&v| v.into()).collect();
    let (mut b32, mut b64) = (vec![0.0f32; n], vec![0.0f64; n]);
    for angle in [0.7f32, -2.9, 1e-3, 3.1415925] {
        spharm::rotate::about_z(lmax, angle, &a32, &mut b32).unwrap();
        spharm::rotate::about_z(lmax, angle as f64, &a64, &mut b64).unwrap();
        for l in 0..=lmax {
            let norm = csum(band(&a64, l).iter().map(|v| v * v)).sqrt();
            let e = csum(
                band(&b32, l)
                    .iter()
                    .zip(band(&b64, l))
                    .map(|(&x, &y)| (x as f64 - y).powi(2)),
            )
            .sqrt();
            p.add(l, e / norm);
        }
    }
    p
}

fn profile_irradiance() -> Profile {
    let mut p = Profile::new(
        "irradiance (lmax = l)",
        "sum over bands of A_l, band norm, norm of L_l",
    );
    let mut rng = Rng::new(111);
    let lmax_all = 512;
    let n = (lmax_all + 1) * (lmax_all + 1);
    let light32: Vec<f32> = (0..n).map(|_| rng.range(-1.0, 1.0) as f32).collect();
    let light64: Vec<f64> = light32.iter().map(|&v| v.into()).collect();
    let dirs = f32_test_directions();
    let mut scale = 0.0;
    for lmax in 0..=lmax_all {
        let norm = csum(band(&light64, lmax).iter().map(|v| v * v)).sqrt();
        scale += spharm::irradiance::lambert::<f64>(lmax).unwrap().abs() * norm * band_norm(lmax);
        if lmax > 16 && lmax % 16 != 0 {
            continue;
        }
        for &d in dirs.iter().step_by(3) {
            let a = spharm::irradiance(lmax, &light32, d).unwrap();
            let b = spharm::irradiance(lmax, &light64, d.map(f64::from)).unwrap();
            p.add(lmax, (a as f64 - b).abs() / scale);
        }
    }
    p
}

fn profile_zonal() -> Profile {
    let lmax = 512;
    let mut p = Profile::new(
        "zonal_coeffs (lmax = 512)",
        "2 pi band norm times integral of abs(k)",
    );
    let (mut k32, mut k64) = (vec![0.0f32; lmax + 1], vec![0.0f64; lmax + 1]);
    // A smooth kernel whose coefficients fall off, and one with a kink at x = 0.3, each
    // with the integral of its absolute value over [-1, 1].
    type Kernel = (fn(f64) -> f64, f64);
    let kernels: [Kernel; 2] = [
        (|x| x.exp(), 1f64.exp() - (-1f64).exp()),
        (|x| (x - 0.3).abs(), 0.5 * (1.3f64.powi(2) + 0.7f64.powi(2))),
    ];
    for (k, integral) in kernels {
        spharm::irradiance::zonal_coeffs(lmax, |x: f32| k(x as f64) as f32, &mut k32).unwrap();
        // The f64 reference integrates the same kernel in f64: the difference is what the
        // f32 path loses (nodes, weights, kernel values and sums all rounded to f32).
        spharm::irradiance::zonal_coeffs(lmax, |x: f64| k(x), &mut k64).unwrap();
        for l in 0..=lmax {
            let scale = 2.0 * PI * band_norm(l) * integral;
            p.add(l, (k32[l] as f64 - k64[l]).abs() / scale);
        }
    }
    p
}

// The table of the README: `cargo test --test stress f32_precision -- --nocapture`.
#[test]
fn f32_precision_boundaries() {
    let profiles = [
        profile_eval(false),
        profile_eval(true),
        profile_eval_fixed(),
        profile_legendre_norm(),
        profile_legendre(),
        profile_complex(),
        profile_rotate(),
        profile_rotate_z(),
        profile_irradiance(),
        profile_zonal(),
    ];
    let mut header = vec!["f32 path".to_string(), "error relative to".to_string()];
    let mut lo = 0;
    for hi in TABLE_EDGES {
        header.push(format!("l {lo}..{hi}"));
        lo = hi + 1;
    }
    for t in THRESHOLDS {
        header.push(format!("first l > {t:.0e}"));
    }
    println!("\nf32 precision boundaries: max |f32 - f64| per range of l");
    println!("| {} |", header.join(" | "));
    println!("|{}", " --- |".repeat(header.len()));
    for p in &profiles {
        println!("{}", p.row());
    }
    println!();

    // The documented f32 accuracy of the basis (README, lib.rs): 2e-6 of the band norm for
    // l <= 8, 1e-5 for l <= 64.
    let eval = &profiles[0];
    assert!(eval.max_in(0, 8).unwrap() <= 2e-6, "eval f32, l <= 8");
    assert!(eval.max_in(0, 64).unwrap() <= 1e-5, "eval f32, l <= 64");
    // Regression limits for the rest, at about 3x the measured maxima (printed above).
    let limits: [(usize, f64); 10] = [
        (512, 2e-4),
        (512, 2e-4),
        (16, 1e-5),
        (512, 2e-4),
        (512, 1e-5),
        (512, 2e-4),
        (512, 2e-4),
        (512, 2e-4),
        (512, 1e-5),
        (512, 2e-4),
    ];
    for (p, (hi, tol)) in profiles.iter().zip(limits) {
        let e = p.max_in(0, hi).unwrap();
        assert!(e <= tol, "{}: l <= {hi}: {e:e} > {tol:e}", p.name);
    }
}

// ---------------------------------------------------------------------------------------
// Regressions of bugs this suite found (fixed in 9ec15c4)
// ---------------------------------------------------------------------------------------

// `complex(l, m, theta, phi)` formed `|m| * phi`, which overflows for a finite azimuth with
// `|phi| > T::MAX / |m|`: the result was NaN + NaN i with `Ok` status (the same through
// `spharm_complex_*`). Azimuths up to `ANGLE_MAX` now give finite values, larger ones
// `Error::Domain`.
#[test]
fn regression_complex_finite_at_huge_finite_azimuths() {
    for (l, m, phi) in [(2, 2, f64::MAX), (5, -5, -f64::MAX), (512, 3, 1e308)] {
        let r = spharm::legendre::ylm(l, m, 0.5f64, phi);
        assert_eq!(
            r.err(),
            Some(spharm::Error::Domain),
            "f64 Y_{l}^{m}(0.5, {phi})"
        );
        let r = spharm::legendre::ylm(l, m, 0.5f32, (phi as f32).clamp(-f32::MAX, f32::MAX));
        assert_eq!(
            r.err(),
            Some(spharm::Error::Domain),
            "f32 Y_{l}^{m}(0.5, {phi})"
        );
    }
    let big = spharm::ANGLE_MAX;
    for (l, m, phi) in [(2, 2, big), (5, -5, -big), (512, 3, 1e6)] {
        let y = spharm::legendre::ylm(l, m, 0.5f64, phi).unwrap();
        assert!(
            y.re.is_finite() && y.im.is_finite(),
            "f64 Y_{l}^{m}(0.5, {phi}): {y:?}"
        );
        assert!(y.re.hypot(y.im) <= band_norm(l) * (1.0 + 1e-12));
    }
    for (l, m, phi) in [(2, 2, 1.6e6f32), (5, -5, -1.6e6), (512, 3, 1e6)] {
        let y = spharm::legendre::ylm(l, m, 0.5f32, phi).unwrap();
        assert!(
            y.re.is_finite() && y.im.is_finite(),
            "f32 Y_{l}^{m}(0.5, {phi}): {y:?}"
        );
        assert!((y.re as f64).hypot(y.im as f64) <= band_norm(l) * (1.0 + 1e-5));
    }
}

// `irradiance` called the O(l) Lambert factor once per coefficient, so one call cost
// O(lmax^3) instead of the documented "one basis evaluation plus (lmax+1)^2 multiply-adds"
// (87 ms at lmax = 512 against 2.7 ms for `project_directional`, which walks the same
// basis). The two now cost about the same; before the fix the ratio was about 30 at
// lmax = 512 and 60 at 1024. Timed as the best of 3, each against the other.
#[test]
fn regression_irradiance_costs_as_much_as_one_basis_walk() {
    let lmax = 1024;
    let n = (lmax + 1) * (lmax + 1);
    let light = vec![0.5f64; n];
    let mut coeffs = vec![0.0f64; n];
    let best = |f: &mut dyn FnMut()| {
        (0..3)
            .map(|_| {
                let t = std::time::Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min)
    };
    let irradiance = best(&mut || {
        std::hint::black_box(spharm::irradiance(lmax, &light, [0.3, 0.4, 0.5]).unwrap());
    });
    let walk = best(&mut || {
        spharm::light::directional(lmax, [0.3, 0.4, 0.5], 1.0, &mut coeffs).unwrap();
    });
    let ratio = irradiance / walk;
    println!("irradiance / project_directional at lmax = {lmax}: {ratio:.2}");
    assert!(
        ratio < 5.0,
        "irradiance costs {ratio:.1} basis walks at lmax = {lmax}"
    );
}
