//! Irradiance from lighting coefficients (`spharm::irradiance`): the Lambert factors, the
//! irradiance at normals, zonal kernels and their convolution, and exit radiance.
//!
//! Exports `spharm_lambert_*` (A_hat_l), `spharm_irradiance_*`, `spharm_irradiance_batch_*`,
//! `spharm_irradiance_l2_rgb_*` and its batch (closed l <= 2 RGB forms at unit normals),
//! `spharm_zonal_coeffs_*` (a kernel callback to zonal coefficients), `spharm_convolve_*`
//! (Funk-Hecke, in place) and `spharm_lambert_exit_radiance_*`. Results are irradiance E,
//! not radiance: a Lambertian surface of albedo rho reflects rho / pi * E.

use super::raw::*;
use super::simd::dispatch;
use super::status::*;
use core::ffi::c_void;
use spharm::Real;

unsafe fn irradiance_impl<T: Real>(
    lmax: u32,
    light: *const T,
    light_len: usize,
    normal: *const T,
    out: *mut T,
) -> Status {
    let light = unsafe { in_slice(light, light_len)? };
    let normal = unsafe { in_array::<T, 3>(normal)? };
    let out = out_ptr(out, 1)?;
    // Computed here, not in a closure handed to a writer: *out may overlap light.
    let v = to_status(spharm::irradiance(lmax as usize, light, normal))?;
    // SAFETY: the pointer contract is the export's # Safety; light is read.
    unsafe { out.write(v) };
    Ok(())
}

unsafe fn irradiance_batch_impl<T: Real>(
    lmax: u32,
    light: *const T,
    light_len: usize,
    normals: *const T,
    count_normals: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    let light = unsafe { in_slice(light, light_len)? };
    let normals = unsafe { in_slice(normals, mul(count_normals, 3)?)? };
    let out = out_ptr(out, out_len)?;
    let n = count(lmax)?;
    check_len(n, light.len())?;
    check_len(count_normals, out.len())?;
    let light = light.get(..n).ok_or(SPHARM_ERR_BUFFER_TOO_SMALL)?;
    disjoint(
        out.span(count_normals),
        &[Span::of(light), Span::of(normals)],
    )?;
    if !light.iter().all(|v| v.is_finite()) {
        return Err(SPHARM_ERR_NON_FINITE);
    }
    let (normals, _) = normals.as_chunks::<3>();
    // One validation pass, in the run-time selected lanes; the kernel reuses its answer.
    let ordinary = super::simd::dispatch::all_ordinary(normals);
    // `out` is handed over (as uninitialized slots, every one of which the kernels write)
    // only once every check (the range included) passed.
    to_status(spharm::internal::irradiance_batch_with(
        lmax as usize,
        light,
        normals,
        ordinary,
        |k| {
            // SAFETY: out holds out_len >= count_normals = k elements (checked above).
            unsafe { out.uninit(k) }
                .map_err(|_| spharm::Error::BufferTooSmall { needed: k, got: 0 })
        },
        |lmax, light, normals, out| {
            super::simd::dispatch::irradiance_rows(lmax, light, normals, ordinary, out);
        },
    ))
}

unsafe fn irradiance_l2_rgb_impl<T: Real>(
    light: *const T,
    normal: *const T,
    out: *mut T,
) -> Status {
    // Borrowed in place: a copy of the 27 coefficients costs a memcpy call.
    let light: &[T; 27] = unsafe { in_slice(light, 27)? }
        .try_into()
        .map_err(|_| SPHARM_ERR_BUFFER_TOO_SMALL)?;
    let normal = unsafe { in_array::<T, 3>(normal)? };
    unsafe { write_all(out, 3, &spharm::irradiance_l2_rgb(light, normal)) }
}

unsafe fn irradiance_l2_rgb_batch_impl<T: Real>(
    light: *const T,
    normals: *const T,
    count_normals: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    let light = unsafe { in_ref::<T, 27>(light)? };
    let normals = unsafe { in_slice(normals, mul(count_normals, 3)?)? };
    let out = out_ptr(out, out_len)?;
    let needed = mul(count_normals, 3)?;
    check_len(needed, out.len())?;
    disjoint(out.span(needed), &[Span::of(normals)])?;
    // The Lambert factors folded into the coefficients once (light is read here, before out
    // is written: the two may overlap); then one quadratic per channel and normal,
    // vectorized across normals (as spharm::irradiance::l2_rgb_batch).
    let poly = spharm::internal::kernels::RgbPoly::new(light);
    let out = unsafe { out.uninit(needed)? };
    let (normals, _) = normals.as_chunks::<3>();
    dispatch::rgb_rows(&poly, normals, out);
    Ok(())
}

unsafe fn zonal_coeffs_impl<T: Real>(
    lmax: u32,
    k: Option<unsafe extern "C" fn(T, *mut c_void) -> T>,
    ctx: *mut c_void,
    out: *mut T,
    out_len: usize,
) -> Status {
    let k = k.ok_or(SPHARM_ERR_NULL_POINTER)?;
    let out = out_ptr(out, out_len)?;
    count(lmax)?;
    check_len(lmax as usize + 1, out.len())?;
    // SAFETY: the callback and ctx are the caller's; ctx passes through untouched.
    let kernel = |x: T| unsafe { k(x, ctx) };
    // The output is zeroed only after the kernel was checked finite at every node.
    to_status(spharm::internal::zonal_coeffs_into(
        lmax as usize,
        kernel,
        |n| {
            // SAFETY: out holds out_len >= n elements (checked above).
            unsafe { out.zeroed(n) }
                .map_err(|_| spharm::Error::BufferTooSmall { needed: n, got: 0 })
        },
    ))
}

unsafe fn convolve_impl<T: Real>(
    lmax: u32,
    coeffs: *mut T,
    coeffs_len: usize,
    kernel: *const T,
    kernel_len: usize,
) -> Status {
    // Every pointer before any length (the documented order of checks).
    let coeffs = out_ptr(coeffs, coeffs_len)?;
    let kernel = unsafe { in_slice(kernel, kernel_len)? };
    let n = count(lmax)?;
    check_len(n, coeffs.len())?;
    let kernel = kernel
        .get(..lmax as usize + 1)
        .ok_or(SPHARM_ERR_BUFFER_TOO_SMALL)?;
    disjoint(coeffs.span(n), &[Span::of(kernel)])?;
    let coeffs = unsafe { coeffs.initialized(n)? };
    to_status(spharm::irradiance::convolve(lmax as usize, coeffs, kernel))
}

unsafe fn exit_radiance_impl<T: Real>(albedo: T, irradiance: T, out: *mut T) -> Status {
    let f = || {
        if !albedo.is_finite() || !irradiance.is_finite() {
            return Err(spharm::Error::NonFinite);
        }
        let v = spharm::irradiance::exit_radiance(albedo, irradiance);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(spharm::Error::Overflow)
        }
    };
    // SAFETY: the pointer contract is the export's # Safety.
    unsafe { scalar_impl(out, f) }
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// The Lambert factor A_hat_l = sqrt(4 pi/(2l+1)) A_l of the clamped cosine max(cos t, 0):
/// pi, 2pi/3, pi/4, 0, -pi/24, 0, pi/64, ... (zero for odd l >= 3).
/// SPHARM_ERR_LMAX_TOO_LARGE for l > 65535; *out written only on success.
///
/// # Safety
/// out must point to one writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_lambert_f64(l: u32, out: *mut f64) -> i32 {
    guard(|| unsafe { scalar_impl(out, || spharm::irradiance::lambert(l as usize)) })
}

/// As spharm_lambert_f64, in single precision.
///
/// # Safety
/// out must point to one writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_lambert_f32(l: u32, out: *mut f32) -> i32 {
    guard(|| unsafe { scalar_impl(out, || spharm::irradiance::lambert(l as usize)) })
}

/// Overlap: light, normal and out may overlap in any way (*out is written last).
/// Irradiance E(n) = sum_{l <= lmax} sum_m A_hat_l L_{l,m} Y_{l,m}(n) of one channel of
/// lighting coefficients light[0 .. (lmax+1)^2) (ACN) at normal n (normalized inside).
/// This is irradiance, not exit radiance: a Lambertian surface of albedo rho reflects
/// rho / pi * E. Errors: SPHARM_ERR_BUFFER_TOO_SMALL when light_len < (lmax+1)^2,
/// SPHARM_ERR_NON_FINITE for a NaN/Inf coefficient or normal, SPHARM_ERR_ZERO_VECTOR,
/// SPHARM_ERR_OVERFLOW when the irradiance (or a partial sum) does not fit the type;
/// *out written only on success.
///
/// # Safety
/// light must point to light_len readable doubles, normal to 3, out to one writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_f64(
    lmax: u32,
    light: *const f64,
    light_len: usize,
    normal: *const f64,
    out: *mut f64,
) -> i32 {
    guard(|| unsafe { irradiance_impl(lmax, light, light_len, normal, out) })
}

/// As spharm_irradiance_f64, in single precision.
///
/// # Safety
/// light must point to light_len readable floats, normal to 3, out to one writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_f32(
    lmax: u32,
    light: *const f32,
    light_len: usize,
    normal: *const f32,
    out: *mut f32,
) -> i32 {
    guard(|| unsafe { irradiance_impl(lmax, light, light_len, normal, out) })
}

/// Overlap: out must not overlap light or normals (SPHARM_ERR_OVERLAP).
/// spharm_irradiance_f64 at count normals (x,y,z triples, normalized inside):
/// out[i] = E(normal i), out_len >= count. Errors as spharm_irradiance_f64; every normal
/// and coefficient is checked before anything is written, and so is every irradiance when
/// the coefficients are so large (above about 1e307, or 2e37 for _f32) that one could
/// overflow.
///
/// # Safety
/// light must point to light_len readable doubles, normals to 3*count; out to out_len
/// writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_batch_f64(
    lmax: u32,
    light: *const f64,
    light_len: usize,
    normals: *const f64,
    count: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { irradiance_batch_impl(lmax, light, light_len, normals, count, out, out_len) })
}

/// As spharm_irradiance_batch_f64, in single precision.
///
/// # Safety
/// light must point to light_len readable floats, normals to 3*count; out to out_len
/// writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_batch_f32(
    lmax: u32,
    light: *const f32,
    light_len: usize,
    normals: *const f32,
    count: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { irradiance_batch_impl(lmax, light, light_len, normals, count, out, out_len) })
}

/// RGB irradiance at a UNIT normal, not normalized and not checked (an l2 fast path, as
/// spharm_eval_l2_f64), from l <= 2 lighting: light holds the lighting coefficients L_{l,m}
/// (not pre-convolved) as planar R[9] G[9] B[9] in ACN order; out_rgb[c] = E_c(n) =
/// sum_k A_hat_l L_{c,k} Y_k(n), equal to spharm_irradiance_f64 at lmax 2 per channel.
/// Irradiance, not exit radiance (multiply by albedo / pi for that). A non-unit normal gives
/// the quadratic at the normal as given, which overflows to Inf or NaN beyond about 1e154
/// (1e19 for _f32; a normal of 1e300 gives NaN) with SPHARM_OK. At a unit normal the result
/// is finite whenever every coefficient is at most 1e300 (1e36 for _f32) in magnitude.
/// Overlap: light, normal and out_rgb may overlap in any way (out_rgb is written last).
///
/// # Safety
/// light must point to 27 readable doubles, normal to 3, out_rgb to 3 writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_l2_rgb_f64(
    light: *const f64,
    normal: *const f64,
    out_rgb: *mut f64,
) -> i32 {
    guard(|| unsafe { irradiance_l2_rgb_impl(light, normal, out_rgb) })
}

/// As spharm_irradiance_l2_rgb_f64 (UNIT normal, not normalized and not checked), in single
/// precision.
///
/// # Safety
/// light must point to 27 readable floats, normal to 3, out_rgb to 3 writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_l2_rgb_f32(
    light: *const f32,
    normal: *const f32,
    out_rgb: *mut f32,
) -> i32 {
    guard(|| unsafe { irradiance_l2_rgb_impl(light, normal, out_rgb) })
}

/// spharm_irradiance_l2_rgb_f64 at count UNIT normals, not normalized and not checked (an l2
/// fast path): normals holds x,y,z triples, out holds count rows of R, G, B
/// (out_len >= 3*count). The rule of spharm_irradiance_l2_rgb_f64 for non-unit normals and
/// huge coefficients holds row by row.
/// Overlap: out must not overlap normals (SPHARM_ERR_OVERLAP); light may overlap out (it is
/// read first).
///
/// # Safety
/// light must point to 27 readable doubles, normals to 3*count, out to out_len writable
/// doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_l2_rgb_batch_f64(
    light: *const f64,
    normals: *const f64,
    count: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { irradiance_l2_rgb_batch_impl(light, normals, count, out, out_len) })
}

/// As spharm_irradiance_l2_rgb_batch_f64 (UNIT normals, not normalized and not checked), in
/// single precision.
///
/// # Safety
/// light must point to 27 readable floats, normals to 3*count, out to out_len writable
/// floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_irradiance_l2_rgb_batch_f32(
    light: *const f32,
    normals: *const f32,
    count: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { irradiance_l2_rgb_batch_impl(light, normals, count, out, out_len) })
}

/// Zonal coefficients k_l = 2 pi * integral_{-1}^{1} k(x) Y_{l,0}(x) dx for l = 0..lmax
/// into out[0 .. lmax+1), for a kernel given as a callback of x = cos(theta). Quadrature:
/// Gauss-Legendre with lmax + 64 nodes, exact when k is a polynomial of degree up to
/// lmax + 127. k is called twice per node (a checking pass, then the sums), and once more
/// per 256 bands when its values are large enough that a sum could overflow (the sums run
/// first without writing), with ctx passed through untouched; it must not call back into
/// spharm with out. Errors:
/// SPHARM_ERR_NULL_POINTER for a NULL k (ctx may be NULL), SPHARM_ERR_BUFFER_TOO_SMALL when
/// out_len < lmax + 1, SPHARM_ERR_CALLBACK when k returns NaN or Inf, SPHARM_ERR_OVERFLOW
/// when finite kernel values give a coefficient (or a partial sum) beyond the type's range;
/// out untouched on error, unless k returns other values on its second call at a node than
/// on its first (then out may hold partial sums).
///
/// # Safety
/// k must be safe to call with ctx from this thread; out must point to out_len writable
/// doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zonal_coeffs_f64(
    lmax: u32,
    k: Option<unsafe extern "C" fn(x: f64, ctx: *mut c_void) -> f64>,
    ctx: *mut c_void,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { zonal_coeffs_impl(lmax, k, ctx, out, out_len) })
}

/// As spharm_zonal_coeffs_f64, in single precision (the callback takes and returns float).
///
/// # Safety
/// k must be safe to call with ctx from this thread; out must point to out_len writable
/// floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zonal_coeffs_f32(
    lmax: u32,
    k: Option<unsafe extern "C" fn(x: f32, ctx: *mut c_void) -> f32>,
    ctx: *mut c_void,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { zonal_coeffs_impl(lmax, k, ctx, out, out_len) })
}

/// Overlap: coeffs must not overlap kernel (SPHARM_ERR_OVERLAP).
/// Funk-Hecke convolution in place: coeffs_{l,m} *= sqrt(4 pi/(2l+1)) * kernel[l] for
/// bands 0..lmax (kernel[l] = k_l as from spharm_zonal_coeffs_f64). coeffs is read and
/// written. Errors: SPHARM_ERR_BUFFER_TOO_SMALL when coeffs_len < (lmax+1)^2 or
/// kernel_len < lmax + 1, SPHARM_ERR_NON_FINITE for a NaN/Inf kernel value,
/// SPHARM_ERR_OVERFLOW when a product of finite values does not fit the type; coeffs
/// untouched on error.
///
/// # Safety
/// coeffs must point to coeffs_len readable and writable doubles; kernel to kernel_len
/// readable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_convolve_f64(
    lmax: u32,
    coeffs: *mut f64,
    coeffs_len: usize,
    kernel: *const f64,
    kernel_len: usize,
) -> i32 {
    guard(|| unsafe { convolve_impl(lmax, coeffs, coeffs_len, kernel, kernel_len) })
}

/// As spharm_convolve_f64, in single precision.
///
/// # Safety
/// coeffs must point to coeffs_len readable and writable floats; kernel to kernel_len
/// readable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_convolve_f32(
    lmax: u32,
    coeffs: *mut f32,
    coeffs_len: usize,
    kernel: *const f32,
    kernel_len: usize,
) -> i32 {
    guard(|| unsafe { convolve_impl(lmax, coeffs, coeffs_len, kernel, kernel_len) })
}

/// The radiance leaving a Lambertian surface: *out = albedo / pi * irradiance. Irradiance
/// from spharm_irradiance_* is pi times brighter than the surface it lights; this names the
/// conversion. SPHARM_ERR_NON_FINITE for NaN/Inf inputs, SPHARM_ERR_OVERFLOW when the
/// product does not fit the type; *out written only on success.
///
/// # Safety
/// out must point to one writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_lambert_exit_radiance_f64(
    albedo: f64,
    irradiance: f64,
    out: *mut f64,
) -> i32 {
    guard(|| unsafe { exit_radiance_impl(albedo, irradiance, out) })
}

/// As spharm_lambert_exit_radiance_f64, in single precision.
///
/// # Safety
/// out must point to one writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_lambert_exit_radiance_f32(
    albedo: f32,
    irradiance: f32,
    out: *mut f32,
) -> i32 {
    guard(|| unsafe { exit_radiance_impl(albedo, irradiance, out) })
}
