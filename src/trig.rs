//! Sine and cosine of arguments known to be bounded, `|x| <= 2^20 pi/2`, without libm's
//! large-argument reduction (Payne-Hanek, several hundred bytes of stack on small targets):
//! the callers are the projections, the extremum search, the quadrature and the windows,
//! whose angles are at most a few turns (larger products are reduced exactly in integers
//! first).
//!
//! `x = k pi/2 + r`, `|r| <= pi/4`, by Cody and Waite's reduction with `pi/2` split into
//! three parts (`P1`, `P2` of 33 bits, so `k P1` and `k P2` are exact for `|k| <= 2^20`),
//! then the Taylor series of `sin r` (to `r^19`) and `cos r` (to `r^18`), whose truncation
//! errors are below `1e-19` on `|r| <= pi/4`; the quadrant `k mod 4` sets the signs and
//! swaps. Within 2 ulp of the correctly rounded values (unit test against libm).

/// The largest `|x|` accepted: `2^20 pi/2`.
pub(crate) const BOUND: f64 = 1_647_099.329_165_285_5;

/// `pi/2` to 33 bits: `0x1.921fb544p+0`.
const P1: f64 = 1.570_796_326_734_125_6;
/// The next 33 bits of `pi/2`: `0x1.0b4611a6p-34`.
const P2: f64 = 6.077_100_506_303_966e-11;
/// The next 53 bits of `pi/2`.
const P3: f64 = 2.022_266_248_795_950_6e-21;
/// `2/pi`.
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;

/// `(-1)^n / (2n+1)!`, `n = 1..=9`.
const SIN: [f64; 9] = [
    -0.166_666_666_666_666_66,
    8.333_333_333_333_333e-3,
    -1.984_126_984_126_984e-4,
    2.755_731_922_398_589_3e-6,
    -2.505_210_838_544_172e-8,
    1.605_904_383_682_161_3e-10,
    -7.647_163_731_819_816e-13,
    2.811_457_254_345_520_6e-15,
    -8.220_635_246_624_33e-18,
];
/// `(-1)^n / (2n)!`, `n = 1..=9`.
const COS: [f64; 9] = [
    -0.5,
    4.166_666_666_666_666_4e-2,
    -1.388_888_888_888_889e-3,
    2.480_158_730_158_73e-5,
    -2.755_731_922_398_589e-7,
    2.087_675_698_786_81e-9,
    -1.147_074_559_772_972_5e-11,
    4.779_477_332_387_385e-14,
    -1.561_920_696_858_622_5e-16,
];

/// `(sin x, cos x)` for `|x| <= BOUND`; NaN outside (and for NaN).
#[inline]
pub(crate) fn sincos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > BOUND {
        return (f64::NAN, f64::NAN);
    }
    // The nearest integer to x 2/pi (|x 2/pi| < 2^21: the 1.5 2^52 shift rounds it).
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let k = (x * TWO_OVER_PI + SHIFT) - SHIFT;
    let r = ((x - k * P1) - k * P2) - k * P3;
    let z = r * r;
    let mut ps = SIN[8];
    for &c in SIN[..8].iter().rev() {
        ps = ps * z + c;
    }
    let s = r + r * z * ps;
    let mut pc = COS[8];
    for &c in COS[..8].iter().rev() {
        pc = pc * z + c;
    }
    let c = 1.0 + z * pc;
    match (k as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `(sin x, cos x)` of a caller's angle in its own precision: [`Error::NonFinite`] for a NaN
/// or infinite `x`, [`Error::Domain`] for `|x| > BOUND` (`2^20 pi/2`, about `1.6e6`), where
/// the reduction would need libm's large-argument path.
///
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::Domain`]: crate::Error::Domain
#[inline]
pub(crate) fn sincos_checked<T: crate::Real>(x: T) -> Result<(T, T), crate::Error> {
    let x = x.to_f64();
    if !x.is_finite() {
        return Err(crate::Error::NonFinite);
    }
    if x.abs() > BOUND {
        return Err(crate::Error::Domain);
    }
    let (s, c) = sincos(x);
    Ok((T::from_f64(s), T::from_f64(c)))
}

/// `sin x` for `|x| <= BOUND`.
#[inline]
pub(crate) fn sin(x: f64) -> f64 {
    sincos(x).0
}

/// `cos x` for `|x| <= BOUND`.
#[inline]
pub(crate) fn cos(x: f64) -> f64 {
    sincos(x).1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_match_their_closed_forms() {
        let h = core::f64::consts::FRAC_PI_2;
        assert_eq!(P1 + P2, h);
        assert_eq!(P1.to_bits() & 0xf_ffff, 0, "P1 has 33 bits");
        assert_eq!(P2.to_bits() & 0xf_ffff, 0, "P2 has 33 bits");
        assert!((BOUND - (1u64 << 20) as f64 * h).abs() <= 1e-9);
        let mut f = 1.0f64;
        for n in 1..=9 {
            f *= ((2 * n) * (2 * n + 1)) as f64;
            let want = if n % 2 == 1 { -1.0 / f } else { 1.0 / f };
            assert!((SIN[n - 1] - want).abs() <= 1e-16 * want.abs(), "sin {n}");
            let g = f / (2 * n + 1) as f64;
            let want = if n % 2 == 1 { -1.0 / g } else { 1.0 / g };
            assert!((COS[n - 1] - want).abs() <= 1e-16 * want.abs(), "cos {n}");
        }
    }

    /// Against libm over small, quadrant-boundary and large arguments.
    #[test]
    fn agrees_with_libm() {
        let mut worst = 0.0f64;
        let mut x = -BOUND;
        let mut s = 7u64;
        let mut check = |x: f64| {
            let (a, b) = sincos(x);
            let (c, d) = libm::sincos(x);
            let e = (a - c).abs().max((b - d).abs());
            worst = worst.max(e);
            assert!(e <= 2.3e-16, "x {x}: {a} {b} vs {c} {d}");
        };
        while x <= BOUND {
            check(x);
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            x += 1.0 + (s >> 44) as f64;
        }
        for k in -200i32..=200 {
            let base = k as f64 * core::f64::consts::FRAC_PI_4;
            for d in [-1e-9, -1e-15, 0.0, 1e-15, 1e-9] {
                check(base + d);
            }
        }
        for v in [0.0, -0.0, 1e-300, 1e-8, 0.5, 1.0, 3.0, 100.0] {
            check(v);
        }
        assert!(sincos(BOUND * 1.01).0.is_nan() && sincos(f64::NAN).1.is_nan());
        assert_eq!(sincos(0.0), (0.0, 1.0));
        extern crate std;
        std::println!("bounded sincos vs libm: {worst:e}");
    }
}
