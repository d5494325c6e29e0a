//! Coefficient indexing in ACN order (Ambisonic Channel Number): degree `l` and order `m`
//! with `-l <= m <= l` map to `k = l^2 + l + m`, so bands `0..=lmax` fill `(lmax+1)^2`
//! consecutive slots: `Y_{0,0}, Y_{1,-1}, Y_{1,0}, Y_{1,1}, Y_{2,-2}, ...`.

use crate::error::Error;

/// The ACN index `l^2 + l + m` of `Y_{l,m}`.
///
/// Requires `|m| <= l` (checked in debug builds only: the index is then meaningless, never
/// unsafe). Cost: two integer operations.
///
/// ```
/// assert_eq!(spharm::acn(0, 0), 0);
/// assert_eq!(spharm::acn(1, -1), 1);
/// assert_eq!(spharm::acn(2, 2), 8);
/// ```
#[must_use]
#[inline(always)]
pub const fn acn(l: usize, m: isize) -> usize {
    debug_assert!(m.unsigned_abs() <= l);
    (l * l + l).wrapping_add_signed(m)
}

/// The number of coefficients of bands `0..=lmax`: `(lmax+1)^2`.
///
/// Returns `None` above [`LMAX_LIMIT`], the largest band limit any entry point accepts, and
/// when the count does not fit in `usize` (lmax 65535 on 16- and 32-bit targets, where no
/// buffer of `2^32` values can exist anyway).
///
/// ```
/// assert_eq!(spharm::count(2), Some(9));
/// ```
#[must_use]
#[inline]
pub const fn count(lmax: usize) -> Option<usize> {
    if lmax > LMAX_LIMIT {
        return None;
    }
    (lmax + 1).checked_mul(lmax + 1)
}

/// [`count`] as a `Result`: [`Error::LmaxTooLarge`] above [`LMAX_LIMIT`].
#[inline]
pub(crate) fn checked_count(lmax: usize) -> Result<usize, Error> {
    count(lmax).ok_or(Error::LmaxTooLarge)
}

/// The largest band limit any entry point accepts: 65535, so that `(lmax+1)^2 <= 2^32`
/// (on 32-bit targets the entry points stop one band earlier: see [`count`]). Accuracy is
/// verified up to l = 2048 and finiteness up to l = 4096.
pub const LMAX_LIMIT: usize = 65535;

/// The degree and order `(l, m)` of ACN index `k`: the inverse of [`acn`].
///
/// ```
/// assert_eq!(spharm::degree_order(0), (0, 0));
/// assert_eq!(spharm::degree_order(6), (2, 0));
/// assert_eq!(spharm::degree_order(8), (2, 2));
/// ```
#[must_use]
pub const fn degree_order(k: usize) -> (usize, isize) {
    let l = k.isqrt();
    (l, (k - l * l) as isize - l as isize)
}

/// The band limit `LMAX` of a coefficient array of `N = (LMAX+1)^2` entries, computed at
/// compile time; `N` that is zero or not a perfect square fails the build.
///
/// `Order::<N>::LMAX` is how the const-generic entry points derive their order from their
/// array length, so `[T; 9]` is band limit 2 and `[T; 10]` does not compile.
///
/// ```
/// assert_eq!(spharm::Order::<16>::LMAX, 3);
/// ```
///
/// ```compile_fail
/// let _ = spharm::Order::<10>::LMAX; // 10 is not a square: a compile error
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Order<const N: usize>;

impl<const N: usize> Order<N> {
    /// `isqrt(N) - 1`, asserted at compile time to satisfy `(LMAX+1)^2 == N`.
    pub const LMAX: usize = {
        let n = N.isqrt();
        assert!(
            n > 0 && n * n == N,
            "coefficient count N must be (LMAX+1)^2: 1, 4, 9, 16, ..."
        );
        n - 1
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn acn_and_degree_order_are_inverse() {
        let mut k = 0;
        for l in 0..40usize {
            for m in -(l as isize)..=(l as isize) {
                assert_eq!(acn(l, m), k);
                assert_eq!(degree_order(k), (l, m));
                k += 1;
            }
            assert_eq!(count(l), Some(k));
        }
    }

    #[test]
    fn count_reports_overflow() {
        assert_eq!(count(usize::MAX), None);
        assert_eq!(count(1 << (usize::BITS / 2)), None);
    }

    #[test]
    fn order_derives_lmax() {
        assert_eq!(Order::<1>::LMAX, 0);
        assert_eq!(Order::<4>::LMAX, 1);
        assert_eq!(Order::<9>::LMAX, 2);
        assert_eq!(Order::<1089>::LMAX, 32);
    }
}
