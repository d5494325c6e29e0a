//! The scalars of the polar (difference) form of the column recurrence,
//! `legendre::recurrence::column_polar`, tabulated at compile time for `l <= POLAR_LMAX`
//! (the coefficient table's band limit).
//!
//! For `0 <= m < l` that form needs, per step,
//!
//! ```text
//! alpha_lm = (2l - 1) * (1 / (l + m)),    beta_lm = (l - 1 - m) * (1 / (l + m)),
//! s_lm     = s_{l-1,m} * sqrt((2l + 1)(l + m) / ((2l - 1)(l - m))),   s_mm = 1,
//! ```
//!
//! each operation rounded in the working precision, in this order. The table holds exactly
//! those values: every product, quotient and square root below is the IEEE operation the
//! run-time code performs (const evaluation of `+ - * /` is IEEE-exact in Rust, and the
//! square roots are correctly rounded by [`sqrt_f32`] and [`sqrt_f64`], as libm's are), so a
//! column read from the table and one computed step by step agree bit for bit. The column
//! recurrence and the lane kernels read it, so that polar directions cost no square root or
//! division per step.
//!
//! The table holds `s_lm` unscaled. The column renormalizes its `s` by `2^-SCALE_STEP` when
//! it passes `2^SCALE_STEP` (f32 from band 33); a power-of-two scaling of a normal number
//! commutes with rounding, so the renormalized `s` is the table's entry times the same
//! power of two, and the column applies that scale to the entries it reads. `s_lm` stays
//! below `2^64` for `l <= 64` (checked at compile time), far inside both types.

use crate::legendre::recurrence::sqrt_const;

/// Degrees of the table: those of the coefficient table (`recurrence::TABLE_LMAX`).
pub(crate) const POLAR_LMAX: usize = super::recurrence::TABLE_LMAX;
/// Entries of the triangular table, one per `(l, m)` with `0 <= m <= l <= POLAR_LMAX`.
const POLAR_LEN: usize = (POLAR_LMAX + 1) * (POLAR_LMAX + 2) / 2;

/// A correctly rounded square root of a positive normal `f32`, in a const context: the
/// f64 root (within one f64 ulp) rounded to f32. That rounding is correct because the exact
/// root of an f32 is at least `2^-49` (relative) away from every f32 rounding midpoint (a
/// midpoint squared has about 50 significant bits, so it is never an f32), far more than
/// the f64 root's error of `2^-52`.
pub(crate) const fn sqrt_f32(v: f32) -> f32 {
    sqrt_const(v as f64) as f32
}

/// A correctly rounded square root of a positive normal `f64`, in a const context, from the
/// integer square root of the scaled mantissa (round to nearest, ties to even, with the
/// remainder as the sticky bit). Returns 0 for anything that is not positive and normal.
pub(crate) const fn sqrt_f64(v: f64) -> f64 {
    if v.is_nan() || v <= 0.0 || v.is_infinite() || v.is_subnormal() {
        return 0.0;
    }
    let bits = v.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i64;
    let mut mant = ((bits & ((1u64 << 52) - 1)) | (1u64 << 52)) as u128;
    // v = mant * 2^q, with q made even.
    let mut q = biased - 1023 - 52;
    if q % 2 != 0 {
        mant <<= 1;
        q -= 1;
    }
    // sqrt(mant * 2^56) has 55 or 56 bits: two or three more than a mantissa.
    const K: i64 = 28;
    let n = mant << (2 * K);
    let root = n.isqrt();
    let sticky_rem = n != root * root;
    let nbits = 128 - root.leading_zeros() as i64;
    let shift = nbits - 53;
    let mut m = root >> shift;
    let round = (root >> (shift - 1)) & 1 == 1;
    let sticky = sticky_rem || root & ((1u128 << (shift - 1)) - 1) != 0;
    let mut e = q / 2 - K + shift;
    if round && (sticky || m & 1 == 1) {
        m += 1;
        if m == 1u128 << 53 {
            m >>= 1;
            e += 1;
        }
    }
    // value = m * 2^e with 2^52 <= m < 2^53.
    let field = e + 52 + 1023;
    f64::from_bits(((field as u64) << 52) | (m as u64 & ((1u64 << 52) - 1)))
}

macro_rules! build {
    ($name:ident, $t:ty, $sqrt:path) => {
        const fn $name() -> [[$t; 3]; POLAR_LEN] {
            let mut t = [[0.0 as $t; 3]; POLAR_LEN];
            let mut m = 0;
            while m < POLAR_LMAX {
                let mut s: $t = 1.0;
                let mut l = m + 1;
                while l <= POLAR_LMAX {
                    let (l64, m64) = (l as u64, m as u64);
                    let inv = 1.0 as $t / ((l64 + m64) as $t);
                    let alpha = ((2 * l64 - 1) as $t) * inv;
                    let beta = ((l64 - 1 - m64) as $t) * inv;
                    let ratio =
                        ((2 * l64 + 1) * (l64 + m64)) as $t / ((2 * l64 - 1) * (l64 - m64)) as $t;
                    s *= $sqrt(ratio);
                    // Unscaled (module docs), and far from the type's range.
                    assert!(s <= 18_446_744_073_709_551_616.0);
                    t[l * (l + 1) / 2 + m] = [alpha, beta, s];
                    l += 1;
                }
                m += 1;
            }
            t
        }
    };
}
build!(build_f32, f32, sqrt_f32);
build!(build_f64, f64, sqrt_f64);

/// `[alpha_lm, beta_lm, s_lm]` in f32, triangular index `l (l+1)/2 + m`, `m < l`.
pub(crate) static POLAR_F32: [[f32; 3]; POLAR_LEN] = build_f32();
/// `[alpha_lm, beta_lm, s_lm]` in f64, triangular index `l (l+1)/2 + m`, `m < l`.
pub(crate) static POLAR_F64: [[f64; 3]; POLAR_LEN] = build_f64();

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::Real;

    #[test]
    fn const_square_roots_are_correctly_rounded() {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for i in 0..200_000u64 {
            // Random bit patterns of positive normals, and small integers and ratios.
            let v64 = if i < 5000 {
                (i + 1) as f64 / (i % 97 + 1) as f64
            } else {
                f64::from_bits((next() >> 2) % (0x7fe0_0000_0000_0000 - (1 << 52)) + (1 << 52))
            };
            assert_eq!(
                sqrt_f64(v64).to_bits(),
                libm::sqrt(v64).to_bits(),
                "{v64:e}"
            );
            let v32 = if i < 5000 {
                (i + 1) as f32 / (i % 97 + 1) as f32
            } else {
                f32::from_bits((next() >> 34) as u32 % (0x7f00_0000 - (1 << 23)) + (1 << 23))
            };
            assert_eq!(
                sqrt_f32(v32).to_bits(),
                libm::sqrtf(v32).to_bits(),
                "{v32:e}"
            );
        }
        // The last bit of the root decides: a root just below and just above a midpoint.
        for v in [
            2.0f64,
            3.0,
            0.5,
            1.0 + f64::EPSILON,
            4.0 - 2.0 * f64::EPSILON,
        ] {
            assert_eq!(sqrt_f64(v).to_bits(), libm::sqrt(v).to_bits(), "{v:e}");
        }
    }

    /// The table against the run-time sequence of `column_polar`, step by step.
    fn check<T: Real>(table: &[[T; 3]]) {
        for m in 0..POLAR_LMAX {
            let mut s = T::ONE;
            for l in m + 1..=POLAR_LMAX {
                let (l64, m64) = (l as u64, m as u64);
                let inv = T::ONE / T::from_u64(l64 + m64);
                let alpha = T::from_u64(2 * l64 - 1) * inv;
                let beta = T::from_u64(l64 - 1 - m64) * inv;
                s *= (T::from_u64((2 * l64 + 1) * (l64 + m64))
                    / T::from_u64((2 * l64 - 1) * (l64 - m64)))
                .sqrt();
                let got = table[l * (l + 1) / 2 + m];
                assert_eq!(
                    [got[0].to_f64(), got[1].to_f64(), got[2].to_f64()].map(f64::to_bits),
                    [alpha.to_f64(), beta.to_f64(), s.to_f64()].map(f64::to_bits),
                    "l {l} m {m}"
                );
            }
        }
    }

    #[test]
    fn tables_equal_the_run_time_sequence() {
        check::<f32>(&POLAR_F32);
        check::<f64>(&POLAR_F64);
    }
}
