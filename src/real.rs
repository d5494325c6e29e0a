//! The scalar abstraction: one sealed trait, [`Real`], implemented for `f32` and `f64`.
//!
//! Every algorithm in spharm is written once, generic over `T: Real`, and instantiated for
//! both precisions. All transcendental functions go through this trait, so results are the
//! same with and without `std` linked. Square roots go to libm, which uses the hardware
//! instruction where it knows one (`sqrtsd`/`sqrtss` on x86-64, aarch64) and a correctly
//! rounded software routine elsewhere; trigonometry is libm's and kept off the hot paths.
//!
//! The trait is sealed: it exists to share code between the two IEEE binary formats, not as
//! an extension point.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// What the algorithms need of a float type beyond its arithmetic: range constants of the
/// extended-range recurrences, the recurrence tables, the bit-trick reciprocal square root.
/// Unnameable outside the crate, which keeps [`Real`] sealed; implemented for `f32` and
/// `f64` in `legendre::recurrence`, next to the tables.
pub(crate) mod internals {
    /// See the module docs.
    pub trait Internals: Sized + 'static {
        /// Binary exponent step of the extended-range arithmetic in the Legendre
        /// recurrences: mantissas are renormalized by `2^SCALE_STEP` when they leave
        /// `[2^-SCALE_STEP, 2^SCALE_STEP]`. Far from both overflow and underflow of the type.
        const SCALE_STEP: i32;
        /// One more than the largest binary exponent (1024 for f64, 128 for f32).
        const MAX_EXP: i32;
        /// Beyond this `|cos t|` the Legendre columns switch to their polar (difference) form.
        const POLE_X: Self;
        /// `2^SCALE_STEP`.
        const SCALE_UP: Self;
        /// `2^-SCALE_STEP`.
        const SCALE_DOWN: Self;
        /// A scaled mantissa (at most `2^(2 SCALE_STEP + 16)`) times `2^e` is below the
        /// smallest subnormal for every `e` below this.
        const ZERO_BELOW_EXP: i32;
        /// Newton steps that take [`rsqrt_seed`](Internals::rsqrt_seed) to full precision.
        const RSQRT_STEPS: usize;
        /// The compile-time Legendre recurrence coefficients in this precision.
        fn rec_table() -> &'static [[Self; 2]];
        /// The compile-time scalars of the polar form of the column recurrence
        /// (`legendre::polar`).
        fn polar_table() -> &'static [[Self; 3]];
        /// `2^e` for the `e` whose power is a normal number (`None` for the others).
        fn exp2i(e: i32) -> Option<Self>;
        /// A first guess at `1/sqrt(self)` for a positive normal `self`, within 3.5% (the
        /// integer bit trick: a shift and a subtraction on the bit pattern, which vectorizes).
        fn rsqrt_seed(self) -> Self;
    }
}

/// An IEEE binary floating-point type spharm computes in: `f32` or `f64`.
///
/// Sealed; its methods are thin wrappers over libm or the hardware, documented on each.
pub trait Real:
    internals::Internals
    + Copy
    + Debug
    + Display
    + Default
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 1/2.
    const HALF: Self;
    /// pi.
    const PI: Self;
    /// sqrt(2).
    const SQRT_2: Self;
    /// 1/sqrt(4 pi) = Y_{0,0}: 0.28209479177387814 in f64.
    const Y00: Self;
    /// Machine epsilon (2^-52 for f64, 2^-23 for f32).
    const EPSILON: Self;

    /// Converts from `f64`, rounding to nearest.
    fn from_f64(v: f64) -> Self;
    /// Converts to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Converts an integer (rounding to nearest when it has more bits than the mantissa).
    fn from_u64(v: u64) -> Self;
    /// Square root, correctly rounded (IEEE `sqrt`, libm): one instruction on x86-64.
    fn sqrt(self) -> Self;
    /// Sine (libm).
    fn sin(self) -> Self;
    /// Cosine (libm).
    fn cos(self) -> Self;
    /// Sine and cosine together (libm `sincos`).
    fn sin_cos(self) -> (Self, Self);
    /// Absolute value (clears the sign bit).
    fn abs(self) -> Self;
    /// True unless the value is NaN or infinite.
    fn is_finite(self) -> bool;
    /// `self * 2^e`, exact unless the result over- or underflows (libm `scalbn`).
    fn scalbn(self, e: i32) -> Self;
    /// The binary exponent `e` with `2^e <= |self| < 2^(e+1)` for finite non-zero values,
    /// subnormals included (libm `ilogb`).
    fn ilogb(self) -> i32;
    /// The larger of two values; NaN if either is NaN is not promised (callers check finiteness).
    fn max(self, other: Self) -> Self;
}

macro_rules! impl_real {
    ($t:ident, $sqrt:expr, $sin:path, $cos:path, $sincos:path, $scalbn:path, $ilogb:path) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const HALF: Self = 0.5;
            const PI: Self = core::$t::consts::PI;
            const SQRT_2: Self = core::$t::consts::SQRT_2;
            // 1/sqrt(4 pi) = 1/(2 sqrt(pi))
            const Y00: Self = 0.282_094_791_773_878_14;
            const EPSILON: Self = $t::EPSILON;

            #[inline(always)]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn from_u64(v: u64) -> Self {
                v as $t
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                $sin(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                $cos(self)
            }
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                $sincos(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $t::from_bits(self.to_bits() & !(1 << ($t::BITS_MINUS_ONE)))
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline(always)]
            fn scalbn(self, e: i32) -> Self {
                $scalbn(self, e)
            }
            #[inline(always)]
            fn ilogb(self) -> i32 {
                $ilogb(self)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                if self >= other { self } else { other }
            }
        }
    };
}

/// Bit index of the sign, per type (the `abs` implementation needs it in a const context).
trait SignBit {
    const BITS_MINUS_ONE: u32;
}
impl SignBit for f32 {
    const BITS_MINUS_ONE: u32 = 31;
}
impl SignBit for f64 {
    const BITS_MINUS_ONE: u32 = 63;
}

impl_real!(
    f64,
    libm::sqrt,
    libm::sin,
    libm::cos,
    libm::sincos,
    libm::scalbn,
    libm::ilogb
);
impl_real!(
    f32,
    libm::sqrtf,
    libm::sinf,
    libm::cosf,
    libm::sincosf,
    libm::scalbnf,
    libm::ilogbf
);

#[cfg(test)]
mod tests {
    use super::Real;
    use super::internals::Internals;

    #[test]
    fn y00_is_one_over_sqrt_four_pi() {
        let want = 1.0 / libm::sqrt(4.0 * core::f64::consts::PI);
        assert!((f64::Y00 - want).abs() <= f64::EPSILON * want);
        assert_eq!(f32::Y00, want as f32);
    }

    #[test]
    fn scale_constants_are_powers_of_two() {
        assert_eq!(f64::SCALE_UP, libm::scalbn(1.0, f64::SCALE_STEP));
        assert_eq!(f64::SCALE_DOWN, libm::scalbn(1.0, -f64::SCALE_STEP));
        assert_eq!(f32::SCALE_UP, libm::scalbnf(1.0, f32::SCALE_STEP));
        assert_eq!(f32::SCALE_DOWN, libm::scalbnf(1.0, -f32::SCALE_STEP));
    }

    #[test]
    fn abs_clears_only_the_sign() {
        assert_eq!(Real::abs(-2.5f64), 2.5);
        assert_eq!(Real::abs(-0.0f32).to_bits(), 0);
        assert_eq!(Real::abs(f64::NEG_INFINITY), f64::INFINITY);
    }
}
