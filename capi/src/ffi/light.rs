//! Analytic lights (`spharm::light`): each ADDS its exact projection into a coefficient
//! buffer the caller initialized (read and written), so lights accumulate.
//!
//! Exports `spharm_project_directional_*` (delta light), `spharm_project_cone_*`,
//! `spharm_project_sphere_light_*`, `spharm_project_hemisphere_*` and
//! `spharm_project_ambient_*`. Coefficients are ACN order, bands 0..lmax; directions are
//! normalized inside; nothing is written on error.

use super::raw::*;
use super::status::*;
use spharm::Real;

unsafe fn project_directional_impl<T: Real>(
    lmax: u32,
    dir: *const T,
    intensity: T,
    coeffs: *mut T,
    coeffs_len: usize,
) -> Status {
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let coeffs = out_ptr(coeffs, coeffs_len)?;
    let n = count(lmax)?;
    check_len(n, coeffs.len())?;
    if !intensity.is_finite() {
        return Err(SPHARM_ERR_NON_FINITE);
    }
    to_status(spharm::basis::normalize(dir))?;
    let coeffs = unsafe { coeffs.initialized(n)? };
    to_status(spharm::light::directional(
        lmax as usize,
        dir,
        intensity,
        coeffs,
    ))
}

unsafe fn project_cone_impl<T: Real>(
    lmax: u32,
    dir: *const T,
    angle: T,
    radiance: T,
    coeffs: *mut T,
    coeffs_len: usize,
) -> Status {
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let coeffs = unsafe { inout(coeffs, coeffs_len, lmax)? };
    to_status(spharm::light::cone(
        lmax as usize,
        dir,
        angle,
        radiance,
        coeffs,
    ))
}

#[allow(clippy::too_many_arguments)]
unsafe fn project_sphere_light_impl<T: Real>(
    lmax: u32,
    dir: *const T,
    radius: T,
    distance: T,
    radiance: T,
    coeffs: *mut T,
    coeffs_len: usize,
) -> Status {
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let coeffs = unsafe { inout(coeffs, coeffs_len, lmax)? };
    to_status(spharm::light::sphere(
        lmax as usize,
        dir,
        radius,
        distance,
        radiance,
        coeffs,
    ))
}

unsafe fn project_hemisphere_impl<T: Real>(
    lmax: u32,
    up: *const T,
    sky: T,
    ground: T,
    coeffs: *mut T,
    coeffs_len: usize,
) -> Status {
    let up = unsafe { in_array::<T, 3>(up)? };
    let coeffs = unsafe { inout(coeffs, coeffs_len, lmax)? };
    to_status(spharm::light::hemisphere(
        lmax as usize,
        up,
        sky,
        ground,
        coeffs,
    ))
}

unsafe fn project_ambient_impl<T: Real>(
    lmax: u32,
    radiance: T,
    coeffs: *mut T,
    coeffs_len: usize,
) -> Status {
    // SAFETY: the pointer contract is the export's # Safety.
    let coeffs = unsafe { inout(coeffs, coeffs_len, lmax)? };
    to_status(spharm::light::ambient(lmax as usize, radiance, coeffs))
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// ADDS a directional (delta) light of the given intensity arriving from dir (normalized
/// inside) into coeffs: coeffs[k] += intensity * Y_k(dir) for k < (lmax+1)^2.
/// coeffs is read and written; its contents are not checked. Errors:
/// SPHARM_ERR_BUFFER_TOO_SMALL when coeffs_len < (lmax+1)^2, SPHARM_ERR_NON_FINITE for NaN/Inf
/// dir or intensity, SPHARM_ERR_ZERO_VECTOR, SPHARM_ERR_OVERFLOW when a finite coefficient
/// plus the light does not fit the type; coeffs untouched on error.
/// Overlap: dir may overlap coeffs (dir is read before coeffs is written).
///
/// # Safety
/// dir must point to 3 readable doubles; coeffs to coeffs_len readable and writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_directional_f64(
    lmax: u32,
    dir: *const f64,
    intensity: f64,
    coeffs: *mut f64,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_directional_impl(lmax, dir, intensity, coeffs, coeffs_len) })
}

/// As spharm_project_directional_f64 (ADDS into coeffs), in single precision.
///
/// # Safety
/// dir must point to 3 readable floats; coeffs to coeffs_len readable and writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_directional_f32(
    lmax: u32,
    dir: *const f32,
    intensity: f32,
    coeffs: *mut f32,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_directional_impl(lmax, dir, intensity, coeffs, coeffs_len) })
}

/// ADDS a uniform cone (or distant disk) light into coeffs[0 .. (lmax+1)^2): radiance within
/// angular radius angle (radians, in (0, pi]) of dir (normalized inside), zero outside;
/// analytic zonal coefficients rotated to dir. coeffs is read and written. Errors:
/// SPHARM_ERR_DOMAIN for angle outside (0, pi], SPHARM_ERR_NON_FINITE, SPHARM_ERR_ZERO_VECTOR,
/// SPHARM_ERR_BUFFER_TOO_SMALL, SPHARM_ERR_OVERFLOW when a finite coefficient plus the
/// light does not fit the type; coeffs untouched on error.
/// Overlap: dir may overlap coeffs (dir is read before coeffs is written).
///
/// # Safety
/// dir must point to 3 readable doubles; coeffs to coeffs_len readable and writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_cone_f64(
    lmax: u32,
    dir: *const f64,
    angle: f64,
    radiance: f64,
    coeffs: *mut f64,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_cone_impl(lmax, dir, angle, radiance, coeffs, coeffs_len) })
}

/// As spharm_project_cone_f64 (ADDS into coeffs), in single precision.
///
/// # Safety
/// dir must point to 3 readable floats; coeffs to coeffs_len readable and writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_cone_f32(
    lmax: u32,
    dir: *const f32,
    angle: f32,
    radiance: f32,
    coeffs: *mut f32,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_cone_impl(lmax, dir, angle, radiance, coeffs, coeffs_len) })
}

/// ADDS a spherical light of uniform radiance, radius radius, centred at distance distance
/// along dir, into coeffs: the cone of half-angle asin(radius / distance) it subtends. Errors
/// as spharm_project_cone_f64, with SPHARM_ERR_DOMAIN unless 0 < radius < distance.
/// Overlap: dir may overlap coeffs (dir is read before coeffs is written).
///
/// # Safety
/// dir must point to 3 readable doubles; coeffs to coeffs_len readable and writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_sphere_light_f64(
    lmax: u32,
    dir: *const f64,
    radius: f64,
    distance: f64,
    radiance: f64,
    coeffs: *mut f64,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe {
        project_sphere_light_impl(lmax, dir, radius, distance, radiance, coeffs, coeffs_len)
    })
}

/// As spharm_project_sphere_light_f64 (ADDS into coeffs), in single precision.
///
/// # Safety
/// dir must point to 3 readable floats; coeffs to coeffs_len readable and writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_sphere_light_f32(
    lmax: u32,
    dir: *const f32,
    radius: f32,
    distance: f32,
    radiance: f32,
    coeffs: *mut f32,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe {
        project_sphere_light_impl(lmax, dir, radius, distance, radiance, coeffs, coeffs_len)
    })
}

/// ADDS a two-colour hemisphere environment into coeffs: radiance sky for directions w with
/// w . up > 0, ground below (up normalized inside). Errors: SPHARM_ERR_NON_FINITE,
/// SPHARM_ERR_ZERO_VECTOR, SPHARM_ERR_BUFFER_TOO_SMALL, SPHARM_ERR_OVERFLOW when a finite
/// coefficient plus the light does not fit the type; coeffs untouched on error.
/// Overlap: up may overlap coeffs (up is read before coeffs is written).
///
/// # Safety
/// up must point to 3 readable doubles; coeffs to coeffs_len readable and writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_hemisphere_f64(
    lmax: u32,
    up: *const f64,
    sky: f64,
    ground: f64,
    coeffs: *mut f64,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_hemisphere_impl(lmax, up, sky, ground, coeffs, coeffs_len) })
}

/// As spharm_project_hemisphere_f64 (ADDS into coeffs), in single precision.
///
/// # Safety
/// up must point to 3 readable floats; coeffs to coeffs_len readable and writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_hemisphere_f32(
    lmax: u32,
    up: *const f32,
    sky: f32,
    ground: f32,
    coeffs: *mut f32,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_hemisphere_impl(lmax, up, sky, ground, coeffs, coeffs_len) })
}

/// ADDS a constant (ambient) environment of the given radiance into coeffs: only coeffs[0]
/// changes, by radiance * sqrt(4 pi). Errors: SPHARM_ERR_NON_FINITE,
/// SPHARM_ERR_BUFFER_TOO_SMALL (coeffs_len < (lmax+1)^2), SPHARM_ERR_OVERFLOW when the new
/// coeffs[0] does not fit the type; coeffs untouched on error.
///
/// # Safety
/// coeffs must point to coeffs_len readable and writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_ambient_f64(
    lmax: u32,
    radiance: f64,
    coeffs: *mut f64,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_ambient_impl(lmax, radiance, coeffs, coeffs_len) })
}

/// As spharm_project_ambient_f64 (ADDS into coeffs), in single precision.
///
/// # Safety
/// coeffs must point to coeffs_len readable and writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_project_ambient_f32(
    lmax: u32,
    radiance: f32,
    coeffs: *mut f32,
    coeffs_len: usize,
) -> i32 {
    guard(|| unsafe { project_ambient_impl(lmax, radiance, coeffs, coeffs_len) })
}
