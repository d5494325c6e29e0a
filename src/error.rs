//! The error type of every fallible entry point. `core` only: no allocation, no `std`.

use core::fmt;

/// Why a spharm function refused its input. Nothing was written to any output.
///
/// `#[non_exhaustive]`: new causes may be added; match with a wildcard arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Error {
    /// An output (or input) slice is shorter than the order requires.
    BufferTooSmall {
        /// Elements required.
        needed: usize,
        /// Elements given.
        got: usize,
    },
    /// The order `m` is outside `-l..=l`.
    BadOrder,
    /// An argument is outside the function's domain (for example `|x| > 1` for a Legendre
    /// function, or a polar angle outside `[0, pi]`).
    Domain,
    /// An input is NaN or infinite.
    NonFinite,
    /// A direction is the zero vector (after all components are read), so it has no direction.
    ZeroVector,
    /// The band limit is too large: `(lmax+1)^2` would overflow, or it exceeds [`LMAX_LIMIT`].
    ///
    /// [`LMAX_LIMIT`]: crate::LMAX_LIMIT
    LmaxTooLarge,
    /// A result does not fit the floating-point type, or could not be computed without
    /// leaving its range (for example `P_l^m(x)` beyond about l = 150 in f64, or
    /// coefficients near the largest finite value). Finite inputs never give an infinite or
    /// NaN output from a fallible function: they give this error, with nothing written.
    Overflow,
    /// A user callback returned NaN or infinity.
    Callback,
    /// An image has a zero dimension, zero channels, or more pixels than memory can hold.
    BadImage,
    /// A matrix is not a proper rotation: some entry of `R R^T - I` exceeds `1e-12` (f64) or
    /// `1e-5` (f32) in magnitude, or `det R <= 0` (a reflection).
    NotRotation,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::BufferTooSmall { needed, got } => {
                write!(f, "buffer too small: {needed} elements needed, {got} given")
            }
            Error::BadOrder => f.write_str("order m outside -l..=l"),
            Error::Domain => f.write_str("argument outside the function's domain"),
            Error::NonFinite => f.write_str("input is NaN or infinite"),
            Error::ZeroVector => f.write_str("direction is the zero vector"),
            Error::LmaxTooLarge => f.write_str("band limit lmax too large"),
            Error::Overflow => f.write_str("result overflows the floating-point type"),
            Error::Callback => f.write_str("callback returned NaN or infinity"),
            Error::BadImage => f.write_str("image has a zero dimension or too many pixels"),
            Error::NotRotation => f.write_str("matrix is not a proper rotation"),
        }
    }
}

impl core::error::Error for Error {}

/// The first `needed` elements of `s`, or [`Error::BufferTooSmall`].
#[inline]
pub(crate) fn prefix<T>(s: &[T], needed: usize) -> Result<&[T], Error> {
    let got = s.len();
    s.get(..needed).ok_or(Error::BufferTooSmall { needed, got })
}

/// The first `needed` elements of `s`, mutably, or [`Error::BufferTooSmall`]. Nothing is
/// written: callers take the prefix first and write only after every other check.
#[inline]
pub(crate) fn prefix_mut<T>(s: &mut [T], needed: usize) -> Result<&mut [T], Error> {
    let got = s.len();
    s.get_mut(..needed)
        .ok_or(Error::BufferTooSmall { needed, got })
}
