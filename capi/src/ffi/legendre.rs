//! Associated Legendre functions and the complex spherical harmonics (`spharm::legendre`).
//!
//! Exports `spharm_legendre_*` (P_l^m, with the Condon-Shortley phase),
//! `spharm_legendre_norm_*` (the fully normalized N_l^m) and `spharm_complex_*` (Y_l^m of
//! the polar angle and azimuth, Condon-Shortley phase). Each writes scalars, only on success.

use super::raw::*;
use super::status::*;
use spharm::Real;

unsafe fn complex_impl<T: Real>(
    l: u32,
    m: i32,
    theta: T,
    phi: T,
    re: *mut T,
    im: *mut T,
) -> Status {
    let (re, im) = (out_ptr(re, 1)?, out_ptr(im, 1)?);
    disjoint(re.span(1), &[im.span(1)])?;
    let y = to_status(spharm::legendre::ylm(l as usize, m as isize, theta, phi))?;
    unsafe {
        re.write(y.re);
        im.write(y.im);
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// Associated Legendre function P_l^m(x) with the Condon-Shortley phase
/// (P_1^1(x) = -sqrt(1 - x^2)); negative m by P_l^-m = (-1)^m (l-m)!/(l+m)! P_l^m.
/// Errors: SPHARM_ERR_BAD_ORDER for |m| > l, SPHARM_ERR_DOMAIN for |x| > 1,
/// SPHARM_ERR_NON_FINITE for NaN/Inf x, SPHARM_ERR_OVERFLOW when |P| exceeds DBL_MAX
/// (about l = 150 for m near l), SPHARM_ERR_LMAX_TOO_LARGE for l > 65535. *out is
/// written only on success.
///
/// # Safety
/// out must point to one writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_legendre_f64(l: u32, m: i32, x: f64, out: *mut f64) -> i32 {
    guard(|| unsafe { scalar_impl(out, || spharm::legendre::plm(l as usize, m as isize, x)) })
}

/// As spharm_legendre_f64, in single precision (overflow near l = 35).
///
/// # Safety
/// out must point to one writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_legendre_f32(l: u32, m: i32, x: f32, out: *mut f32) -> i32 {
    guard(|| unsafe { scalar_impl(out, || spharm::legendre::plm(l as usize, m as isize, x)) })
}

/// Fully normalized associated Legendre function N_l^m(x) (Matlab 'norm'):
/// N_l^m = (-1)^m sqrt((l + 1/2) (l-m)!/(l+m)!) P_l^m(x), for every m in -l..l
/// (so N_l^-m = (-1)^m N_l^m). Never overflows. Errors as spharm_legendre_f64, without
/// SPHARM_ERR_OVERFLOW.
///
/// # Safety
/// out must point to one writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_legendre_norm_f64(l: u32, m: i32, x: f64, out: *mut f64) -> i32 {
    guard(|| unsafe { scalar_impl(out, || spharm::legendre::nlm(l as usize, m as isize, x)) })
}

/// As spharm_legendre_norm_f64, in single precision.
///
/// # Safety
/// out must point to one writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_legendre_norm_f32(l: u32, m: i32, x: f32, out: *mut f32) -> i32 {
    guard(|| unsafe { scalar_impl(out, || spharm::legendre::nlm(l as usize, m as isize, x)) })
}

/// Overlap: re and im must not be the same double (SPHARM_ERR_OVERLAP).
/// Complex spherical harmonic Y_l^m(theta, phi) = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!)
/// P_l^m(cos theta) e^(i m phi) (Condon-Shortley phase), as *re + i *im. theta is the polar
/// angle from +z in [0, pi], phi the azimuth (|phi| <= 2^20 pi/2, about 1.6e6). Errors:
/// SPHARM_ERR_BAD_ORDER, SPHARM_ERR_DOMAIN (theta outside [0, pi], or |phi| above that bound:
/// reduce it modulo 2 pi first), SPHARM_ERR_NON_FINITE,
/// SPHARM_ERR_LMAX_TOO_LARGE; *re and *im are written only on success.
///
/// # Safety
/// re and im must each point to one writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_complex_f64(
    l: u32,
    m: i32,
    theta: f64,
    phi: f64,
    re: *mut f64,
    im: *mut f64,
) -> i32 {
    guard(|| unsafe { complex_impl(l, m, theta, phi, re, im) })
}

/// As spharm_complex_f64, in single precision.
///
/// # Safety
/// re and im must each point to one writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_complex_f32(
    l: u32,
    m: i32,
    theta: f32,
    phi: f32,
    re: *mut f32,
    im: *mut f32,
) -> i32 {
    guard(|| unsafe { complex_impl(l, m, theta, phi, re, im) })
}
