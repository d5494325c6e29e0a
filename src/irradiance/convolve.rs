//! Funk-Hecke convolution with zonal kernels (MATH.md (11)-(14)): a kernel
//! `k(cos t) = sum_l k_l Y_{l,0}(t)` has `k_l = 2 pi integral_{-1}^{1} k(x) Y_{l,0}(x) dx`
//! (MATH.md (12)), and convolution multiplies band `l` of a coefficient vector by
//! `sqrt(4 pi/(2l+1)) k_l` (MATH.md (13), (14)).

use super::check_finite;
use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::legendre::recurrence::{Ext, column};
use crate::quadrature::gauss_legendre;
use crate::real::Real;

/// The zonal coefficients `k_l = 2 pi integral_{-1}^{1} k(x) Y_{l,0}(x) dx` (MATH.md (12)) of a
/// kernel given as a function of `x = cos t`, for `l = 0..=lmax`, into `out[..=lmax]`.
///
/// Quadrature: Gauss-Legendre with [`zonal_nodes`]`(lmax) = lmax + 64` nodes, exact when `k` is a polynomial of
/// degree up to `lmax + 127`; for other kernels it is the quadrature's value (a kink, like
/// the clamped cosine's, converges slowly: use [`lambert`](super::lambert) for that one). `k` is called
/// twice per node: once to check every value is finite before anything is written, once
/// to accumulate. Sums are accumulated in `T`.
/// Cost: `O((lmax + 64)^2)` for the nodes plus `O(lmax (lmax + 64))` for the sums.
///
/// # Errors
/// [`Error::LmaxTooLarge`], [`Error::BufferTooSmall`] when `out.len() <= lmax`,
/// [`Error::Callback`] when `k` returns NaN or infinity: `out` is untouched when that happens
/// on the checking pass, as it always does for a kernel that is a function; a kernel that
/// fails only on its second call leaves `out` partly accumulated. [`Error::Overflow`] when
/// finite kernel values give a coefficient (or a partial sum) beyond the type's range,
/// with `out` untouched unless the kernel returned larger values on its second call than on
/// its first (then `out` holds partial sums): when
/// `2 pi sum_i w_i |k(x_i)| max(1, sqrt((2 lmax + 1)/(4 pi)))` exceeds half the largest
/// finite value, the sums are run once more without writing (so
/// `k` is called a third time per node) to check them.
///
/// ```
/// // k(x) = 1: k_0 = 2 pi * 2 * Y_00 = 2 sqrt(pi), and every other k_l vanishes.
/// let mut k = [0.0f64; 3];
/// spharm::irradiance::zonal_coeffs(2, |_x| 1.0, &mut k).unwrap();
/// assert!((k[0] - 2.0 * core::f64::consts::PI / core::f64::consts::PI.sqrt()).abs() < 1e-13);
/// assert!(k[1].abs() < 1e-14 && k[2].abs() < 1e-14);
/// ```
pub fn zonal_coeffs<T: Real>(
    lmax: usize,
    k: impl FnMut(T) -> T,
    out: &mut [T],
) -> Result<(), Error> {
    // The band limit and the length first, so both are reported before any callback runs.
    checked_count(lmax)?;
    prefix_mut(out, lmax + 1)?;
    zonal_coeffs_into(lmax, k, |n| prefix_mut(out, n))
}

/// The number of Gauss-Legendre nodes [`zonal_coeffs`] uses for band limit `lmax`.
#[must_use]
pub const fn zonal_nodes(lmax: usize) -> usize {
    lmax + 64
}

/// [`zonal_coeffs`] with the output obtained only after every check has passed:
/// `out(lmax + 1)` is called once, after the kernel was found finite at every node. This is
/// how the C ABI keeps a caller's (possibly uninitialized) buffer untouched on error.
#[doc(hidden)]
pub fn zonal_coeffs_into<'a, T: Real>(
    lmax: usize,
    mut k: impl FnMut(T) -> T,
    out: impl FnOnce(usize) -> Result<&'a mut [T], Error>,
) -> Result<(), Error> {
    checked_count(lmax)?;
    let nodes = zonal_nodes(lmax);
    // sum_i w_i |k(x_i)|: with max(1, max |Y_{l,0}|) and 2 pi it bounds every weighted
    // kernel value, output and partial sum.
    let mut total = 0.0f64;
    for i in 0..nodes {
        if let Some((x, w)) = gauss_legendre(nodes, i) {
            let kv = k(T::from_f64(x));
            if !kv.is_finite() {
                return Err(Error::Callback);
            }
            total += w * kv.to_f64().abs();
        }
    }
    let bound = total * 2.0 * core::f64::consts::PI * crate::range::basis_bound(lmax).max(1.0);
    if !crate::range::fits::<T>(bound) {
        // Run the sums once without writing, WINDOW bands at a time on the stack (fewer on
        // microcontrollers, whose stacks are small: more passes over the nodes instead).
        const WINDOW: usize = if crate::kernels::tile::TILED { 256 } else { 32 };
        let mut l0 = 0;
        while l0 <= lmax {
            let mut acc = [T::ZERO; WINDOW];
            let acc = acc.get_mut(..WINDOW.min(lmax + 1 - l0)).unwrap_or(&mut []);
            zonal_sums(lmax, l0, &mut k, acc)?;
            crate::range::check(acc)?;
            l0 += WINDOW;
        }
    }
    let out = out(lmax + 1)?;
    let out = prefix_mut(out, lmax + 1)?;
    out.fill(T::ZERO);
    zonal_sums(lmax, 0, &mut k, out)?;
    // Only a kernel that changed its values since the checks can overflow here.
    crate::range::check(out)
}

/// The sums of [`zonal_coeffs`] for bands `l0..l0 + acc.len()` (`<= lmax + 1`), added to
/// `acc` in the same order whatever the window: one Gauss-Legendre node after the other.
fn zonal_sums<T: Real>(
    lmax: usize,
    l0: usize,
    k: &mut impl FnMut(T) -> T,
    acc: &mut [T],
) -> Result<(), Error> {
    let Some(l_top) = (l0 + acc.len()).checked_sub(1) else {
        return Ok(());
    };
    let nodes = zonal_nodes(lmax);
    let two_pi = T::from_f64(2.0 * core::f64::consts::PI);
    for i in 0..nodes {
        if let Some((x, w)) = gauss_legendre(nodes, i) {
            let xt = T::from_f64(x);
            let kv = k(xt);
            // A kernel that changes its mind between the passes is still reported.
            if !kv.is_finite() {
                return Err(Error::Callback);
            }
            let kw = kv * T::from_f64(w) * two_pi;
            // Y_{l,0}(x) for l = 0..=l_top: the m = 0 column of the normalized recurrence.
            let s = T::from_f64(libm::sqrt((1.0 - x) * (1.0 + x)));
            let u = s * s / (T::ONE + xt.abs());
            let seed = Ext {
                mant: [T::Y00],
                exp: 0,
            };
            column(l_top, 0, xt, u, seed, |l, v| {
                if let Some(o) = l.checked_sub(l0).and_then(|q| acc.get_mut(q)) {
                    *o += kw * v.plain()[0];
                }
            });
        }
    }
    Ok(())
}

/// Funk-Hecke convolution in place (MATH.md (13), (14)): `coeffs_{l,m} *= sqrt(4 pi/(2l+1)) k_l`
/// for bands `0..=lmax`, with `kernel[l] = k_l` as from [`zonal_coeffs`].
///
/// With `kernel[l] = sqrt((2l+1)/(4 pi)) A_hat_l` this turns lighting into irradiance
/// coefficients. Cost: `(lmax+1)^2` multiplications and `lmax + 1` square roots.
///
/// # Errors
/// [`Error::LmaxTooLarge`], [`Error::BufferTooSmall`] when `coeffs` is shorter than
/// `(lmax+1)^2` or `kernel` than `lmax + 1`, [`Error::NonFinite`] for a non-finite kernel
/// value, [`Error::Overflow`] when a product of finite values does not fit the type (then
/// `coeffs` is untouched).
///
/// ```
/// let mut c = [1.0f64; 4];
/// let k = [(4.0 * core::f64::consts::PI).sqrt(), 0.0];
/// spharm::irradiance::convolve(1, &mut c, &k).unwrap();
/// assert!((c[0] - 4.0 * core::f64::consts::PI).abs() < 1e-14);
/// assert_eq!(&c[1..], &[0.0, 0.0, 0.0]);
/// ```
pub fn convolve<T: Real>(lmax: usize, coeffs: &mut [T], kernel: &[T]) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    let coeffs = prefix_mut(coeffs, n)?;
    let kernel = prefix(kernel, lmax + 1)?;
    check_finite(kernel)?;
    let four_pi = T::from_f64(4.0 * core::f64::consts::PI);
    let factor = |l: usize, kl: T| (four_pi / T::from_u64(2 * l as u64 + 1)).sqrt() * kl;
    // Rounding is monotonic: a band fits when its largest magnitude times the factor does.
    for (l, &kl) in kernel.iter().enumerate() {
        if let Some(band) = coeffs.get(l * l..(l + 1) * (l + 1)) {
            let big = crate::coeffs::max_finite_abs(band);
            if !(big * factor(l, kl).abs()).is_finite() {
                return Err(Error::Overflow);
            }
        }
    }
    for (l, &kl) in kernel.iter().enumerate() {
        let f = factor(l, kl);
        if let Some(band) = coeffs.get_mut(l * l..(l + 1) * (l + 1)) {
            for c in band {
                *c *= f;
            }
        }
    }
    Ok(())
}
