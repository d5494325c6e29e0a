//! Per-band windows against ringing (`spharm::window`): the Hann, Lanczos and Cesaro
//! windows, the least-blur window that keeps a delta light's irradiance non-negative, the
//! window that brings a given function above a floor, and applying a window.
//!
//! Exports `spharm_hann_window_*`, `spharm_lanczos_window_*`, `spharm_cesaro_window_*`,
//! `spharm_non_negative_delta_window_*`, `spharm_apply_window_*` and
//! `spharm_non_negative_window_*`. A window is lmax + 1 factors w_0..w_lmax, one per band;
//! applying it multiplies every coefficient of band l (ACN order) by w_l.

use super::raw::*;
use super::status::*;
use spharm::Real;

/// The shared body of the window generators: checks `out` and its length, then
/// `extra_check` (the values), then zeroes the lmax + 1 factors and computes them with `f`.
unsafe fn window_impl<T: Real>(
    lmax: u32,
    out: *mut T,
    out_len: usize,
    extra_check: impl FnOnce() -> Status,
    f: impl FnOnce(&mut [T]) -> Result<(), spharm::Error>,
) -> Status {
    let out = out_ptr(out, out_len)?;
    count(lmax)?;
    check_len(lmax as usize + 1, out.len())?;
    extra_check()?;
    // SAFETY: the pointer contract is the export's # Safety.
    let out = unsafe { out.zeroed(lmax as usize + 1)? };
    to_status(f(out))
}

unsafe fn hann_impl<T: Real>(lmax: u32, cutoff: u32, out: *mut T, out_len: usize) -> Status {
    let f = |o: &mut [T]| spharm::window::hann(lmax as usize, cutoff as usize, o);
    // SAFETY: forwarded contract.
    unsafe { window_impl(lmax, out, out_len, || Ok(()), f) }
}

unsafe fn lanczos_impl<T: Real>(lmax: u32, cutoff: u32, out: *mut T, out_len: usize) -> Status {
    let f = |o: &mut [T]| spharm::window::lanczos(lmax as usize, cutoff as usize, o);
    // SAFETY: forwarded contract.
    unsafe { window_impl(lmax, out, out_len, || Ok(()), f) }
}

unsafe fn cesaro_impl<T: Real>(
    lmax: u32,
    cutoff: u32,
    delta: T,
    out: *mut T,
    out_len: usize,
) -> Status {
    let check = || {
        if !delta.is_finite() {
            Err(SPHARM_ERR_NON_FINITE)
        } else if delta < T::ZERO {
            Err(SPHARM_ERR_DOMAIN)
        } else {
            Ok(())
        }
    };
    let f = |o: &mut [T]| spharm::window::cesaro(lmax as usize, cutoff as usize, delta, o);
    // SAFETY: forwarded contract.
    unsafe { window_impl(lmax, out, out_len, check, f) }
}

unsafe fn non_negative_delta_impl<T: Real>(lmax: u32, out: *mut T, out_len: usize) -> Status {
    // The search costs about 0.8 s at lmax 256; beyond, the call is refused.
    let check = || {
        if lmax > 256 {
            Err(SPHARM_ERR_LMAX_TOO_LARGE)
        } else {
            Ok(())
        }
    };
    let f = |o: &mut [T]| spharm::window::non_negative_delta(lmax as usize, o);
    // SAFETY: forwarded contract.
    unsafe { window_impl(lmax, out, out_len, check, f) }
}

unsafe fn apply_window_impl<T: Real>(
    lmax: u32,
    coeffs: *mut T,
    coeffs_len: usize,
    window: *const T,
    window_len: usize,
) -> Status {
    let coeffs = out_ptr(coeffs, coeffs_len)?;
    let window = unsafe { in_slice(window, window_len)? };
    let n = count(lmax)?;
    check_len(n, coeffs.len())?;
    let window = window
        .get(..lmax as usize + 1)
        .ok_or(SPHARM_ERR_BUFFER_TOO_SMALL)?;
    disjoint(coeffs.span(n), &[Span::of(window)])?;
    let coeffs = unsafe { coeffs.initialized(n)? };
    to_status(spharm::window::apply(lmax as usize, coeffs, window))
}

unsafe fn non_negative_window_impl<T: Real>(
    lmax: u32,
    coeffs: *const T,
    coeffs_len: usize,
    floor: T,
    window: *mut T,
    window_len: usize,
    out_delta: *mut T,
) -> Status {
    let coeffs = unsafe { in_slice(coeffs, coeffs_len)? };
    let window = out_ptr(window, window_len)?;
    let delta = out_ptr(out_delta, 1)?;
    count(lmax)?;
    let l = lmax as usize;
    if l > spharm::reconstruct::EXTREMUM_LMAX {
        return Err(SPHARM_ERR_LMAX_TOO_LARGE);
    }
    check_len(l + 1, window.len())?;
    disjoint(window.span(l + 1), &[delta.span(1)])?;
    let mut w = [T::ZERO; spharm::reconstruct::EXTREMUM_LMAX + 1];
    let d = to_status(spharm::window::non_negative(l, coeffs, floor, &mut w))?;
    unsafe {
        window.put(w.get(..l + 1).ok_or(SPHARM_ERR_BUFFER_TOO_SMALL)?)?;
        delta.write(d);
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// Hann window factors w_l = (1 + cos(pi l/(cutoff+1)))/2 for l <= cutoff, 0 beyond, into
/// out[0 .. lmax+1) (apply with spharm_apply_window_f64). Errors:
/// SPHARM_ERR_BUFFER_TOO_SMALL when out_len < lmax + 1; out untouched on error.
///
/// # Safety
/// out must point to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_hann_window_f64(
    lmax: u32,
    cutoff: u32,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { hann_impl(lmax, cutoff, out, out_len) })
}

/// As spharm_hann_window_f64, in single precision.
///
/// # Safety
/// out must point to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_hann_window_f32(
    lmax: u32,
    cutoff: u32,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { hann_impl(lmax, cutoff, out, out_len) })
}

/// Lanczos sigma factors w_l = sinc(l/(cutoff+1)) for l <= cutoff, 0 beyond, into
/// out[0 .. lmax+1). Errors as spharm_hann_window_f64.
///
/// # Safety
/// out must point to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_lanczos_window_f64(
    lmax: u32,
    cutoff: u32,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { lanczos_impl(lmax, cutoff, out, out_len) })
}

/// As spharm_lanczos_window_f64, in single precision.
///
/// # Safety
/// out must point to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_lanczos_window_f32(
    lmax: u32,
    cutoff: u32,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { lanczos_impl(lmax, cutoff, out, out_len) })
}

/// Cesaro window factors w_l = prod_{j=1..l} (cutoff-j+1)/(cutoff-j+1+delta) for
/// l <= cutoff, 0 beyond (delta = 1 is Fejer's), into out[0 .. lmax+1). Errors as
/// spharm_hann_window_f64, plus SPHARM_ERR_NON_FINITE / SPHARM_ERR_DOMAIN for a NaN/Inf or
/// negative delta.
///
/// # Safety
/// out must point to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_cesaro_window_f64(
    lmax: u32,
    cutoff: u32,
    delta: f64,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { cesaro_impl(lmax, cutoff, delta, out, out_len) })
}

/// As spharm_cesaro_window_f64, in single precision.
///
/// # Safety
/// out must point to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_cesaro_window_f32(
    lmax: u32,
    cutoff: u32,
    delta: f32,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { cesaro_impl(lmax, cutoff, delta, out, out_len) })
}

/// The least-blur window that makes the irradiance of a single delta light non-negative in
/// every direction at band limit lmax (a Cesaro window with its cutoff and exponent
/// searched), into out[0 .. lmax+1). Errors as spharm_hann_window_f64, plus
/// SPHARM_ERR_LMAX_TOO_LARGE for lmax > 256 (it costs about 0.8 s there).
///
/// # Safety
/// out must point to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_non_negative_delta_window_f64(
    lmax: u32,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { non_negative_delta_impl(lmax, out, out_len) })
}

/// As spharm_non_negative_delta_window_f64, in single precision.
///
/// # Safety
/// out must point to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_non_negative_delta_window_f32(
    lmax: u32,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { non_negative_delta_impl(lmax, out, out_len) })
}

/// Overlap: coeffs must not overlap window (SPHARM_ERR_OVERLAP).
/// Applies per-band window factors in place: coeffs_{l,m} *= window[l] for l <= lmax.
/// Errors: SPHARM_ERR_BUFFER_TOO_SMALL (coeffs_len < (lmax+1)^2 or window_len < lmax + 1),
/// SPHARM_ERR_NON_FINITE; coeffs untouched on error.
///
/// # Safety
/// coeffs must point to coeffs_len readable and writable doubles, window to window_len
/// readable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_apply_window_f64(
    lmax: u32,
    coeffs: *mut f64,
    coeffs_len: usize,
    window: *const f64,
    window_len: usize,
) -> i32 {
    guard(|| unsafe { apply_window_impl::<f64>(lmax, coeffs, coeffs_len, window, window_len) })
}

/// As spharm_apply_window_f64, in single precision.
///
/// # Safety
/// coeffs must point to coeffs_len readable and writable floats, window to window_len
/// readable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_apply_window_f32(
    lmax: u32,
    coeffs: *mut f32,
    coeffs_len: usize,
    window: *const f32,
    window_len: usize,
) -> i32 {
    guard(|| unsafe { apply_window_impl::<f32>(lmax, coeffs, coeffs_len, window, window_len) })
}

/// Overlap: window and out_delta must not overlap (SPHARM_ERR_OVERLAP); coeffs may overlap
/// either (it is read first).
/// Automatic deringing (Sloan 2017): the smallest Cesaro order delta (cutoff lmax, see
/// spharm_cesaro_window_f64) whose window w makes sum_{l,m} w_l coeffs[k] Y_k(n) >= floor
/// in every direction. Writes w_0..w_lmax to window[0..lmax] and delta to *out_delta
/// (0 when the coefficients already satisfy the floor; otherwise narrowed to a relative
/// 1e-7, so a 1e-7 weaker window fails). The minimum over the sphere is spharm_minimum_f64's
/// (exact for lmax <= 2, a certified search above), followed between searches from the
/// local minima found; about 3 ms at lmax 8 and 50 ms at lmax 64 for a delta light. Apply
/// the window with spharm_apply_window_f64.
/// To make irradiance non-negative pass convolved (irradiance) coefficients.
/// Returns SPHARM_ERR_DOMAIN when the floor cannot be reached (the mean coeffs[0] Y_00 is
/// not above it), SPHARM_ERR_LMAX_TOO_LARGE for lmax > 64, SPHARM_ERR_BUFFER_TOO_SMALL
/// when coeffs_len < (lmax+1)^2 or window_len < lmax+1, SPHARM_ERR_NON_FINITE for a NaN/Inf
/// coefficient or floor. Nothing is written on error.
///
/// # Safety
/// coeffs must point to coeffs_len readable doubles, window to window_len and out_delta to
/// 1 writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_non_negative_window_f64(
    lmax: u32,
    coeffs: *const f64,
    coeffs_len: usize,
    floor: f64,
    window: *mut f64,
    window_len: usize,
    out_delta: *mut f64,
) -> i32 {
    guard(|| unsafe {
        non_negative_window_impl(
            lmax, coeffs, coeffs_len, floor, window, window_len, out_delta,
        )
    })
}

/// As spharm_non_negative_window_f64, in single precision (computed in double inside).
///
/// # Safety
/// As spharm_non_negative_window_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_non_negative_window_f32(
    lmax: u32,
    coeffs: *const f32,
    coeffs_len: usize,
    floor: f32,
    window: *mut f32,
    window_len: usize,
    out_delta: *mut f32,
) -> i32 {
    guard(|| unsafe {
        non_negative_window_impl(
            lmax, coeffs, coeffs_len, floor, window, window_len, out_delta,
        )
    })
}
