//! Reconstructions from coefficients (`spharm::reconstruct`): extrema over the sphere,
//! non-negative l <= 1 curves, ZH3 and the dominant light.
//!
//! Exports `spharm_minimum_*` and `spharm_maximum_*` (value and direction),
//! `spharm_geomerics_irradiance_*` / `_radiance_*` (Hazel's curve from l <= 1 lighting),
//! `spharm_zh3_fit_*`, `spharm_zh3_fit_rgb_*`, `spharm_zh3_eval_*`, `spharm_zh3_irradiance_*`
//! and `spharm_dominant_light_*`. Coefficients in ACN order; every output is written only
//! on success.

use super::raw::*;
use super::status::*;
use spharm::Real;

unsafe fn extremum_impl<T: Real>(
    max: bool,
    lmax: u32,
    coeffs: *const T,
    coeffs_len: usize,
    out_value: *mut T,
    out_dir: *mut T,
) -> Status {
    let coeffs = unsafe { in_slice(coeffs, coeffs_len)? };
    let value = out_ptr(out_value, 1)?;
    let dir = out_ptr(out_dir, 3)?;
    disjoint(value.span(1), &[dir.span(3)])?;
    count(lmax)?;
    let m = if max {
        to_status(spharm::reconstruct::maximum(lmax as usize, coeffs))?
    } else {
        to_status(spharm::reconstruct::minimum(lmax as usize, coeffs))?
    };
    unsafe {
        dir.put(&m.dir)?;
        value.write(m.value);
    }
    Ok(())
}

unsafe fn geomerics_impl<T: Real>(
    radiance: bool,
    l1: *const T,
    dir: *const T,
    out: *mut T,
) -> Status {
    let l1 = unsafe { in_array::<T, 4>(l1)? };
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let out = out_ptr(out, 1)?;
    let v = if radiance {
        to_status(spharm::reconstruct::geomerics_radiance(&l1, dir))?
    } else {
        to_status(spharm::reconstruct::geomerics_irradiance(&l1, dir))?
    };
    unsafe { out.write(v) };
    Ok(())
}

unsafe fn zh3_fit_impl<T: Real>(
    light: *const T,
    out_l1: *mut T,
    out_zonal: *mut T,
    out_axis: *mut T,
) -> Status {
    let light = unsafe { in_array::<T, 9>(light)? };
    let (l1, zonal, axis) = (
        out_ptr(out_l1, 4)?,
        out_ptr(out_zonal, 1)?,
        out_ptr(out_axis, 3)?,
    );
    disjoint(l1.span(4), &[zonal.span(1), axis.span(3)])?;
    disjoint(zonal.span(1), &[axis.span(3)])?;
    let z = to_status(spharm::reconstruct::zh3_fit(&light))?;
    unsafe {
        l1.put(&z.l1)?;
        axis.put(&z.axis)?;
        zonal.write(z.zonal);
    }
    Ok(())
}

unsafe fn zh3_fit_rgb_impl<T: Real>(
    light: *const T,
    weights: *const T,
    out_l1: *mut T,
    out_zonal: *mut T,
    out_axis: *mut T,
) -> Status {
    let light = unsafe { in_array::<T, 27>(light)? };
    let weights = unsafe { in_array::<T, 3>(weights)? };
    let (l1, zonal, axis) = (
        out_ptr(out_l1, 12)?,
        out_ptr(out_zonal, 3)?,
        out_ptr(out_axis, 3)?,
    );
    disjoint(l1.span(12), &[zonal.span(3), axis.span(3)])?;
    disjoint(zonal.span(3), &[axis.span(3)])?;
    let z = to_status(spharm::reconstruct::zh3_fit_rgb(
        &light,
        Some(weights.map(|w| w.to_f64())),
    ))?;
    let mut c = [T::ZERO; 12];
    for (dst, ch) in c.chunks_exact_mut(4).zip(&z) {
        dst.copy_from_slice(&ch.l1);
    }
    let [r, g, b] = z;
    unsafe {
        l1.put(&c)?;
        zonal.put(&[r.zonal, g.zonal, b.zonal])?;
        axis.put(&r.axis)?;
    }
    Ok(())
}

unsafe fn zh3_eval_impl<T: Real>(
    irradiance: bool,
    l1: *const T,
    zonal: T,
    axis: *const T,
    dir: *const T,
    out: *mut T,
) -> Status {
    let l1 = unsafe { in_array::<T, 4>(l1)? };
    let axis = unsafe { in_array::<T, 3>(axis)? };
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let out = out_ptr(out, 1)?;
    let z = spharm::reconstruct::Zh3 { l1, zonal, axis };
    let v = if irradiance {
        to_status(z.irradiance(dir))?
    } else {
        to_status(z.eval(dir))?
    };
    unsafe { out.write(v) };
    Ok(())
}

unsafe fn dominant_impl<T: Real>(
    lmax: u32,
    light: *const T,
    light_len: usize,
    weights: *const T,
    out_dir: *mut T,
    out_rgb: *mut T,
) -> Status {
    let light = unsafe { in_slice(light, light_len)? };
    let weights = unsafe { in_array::<T, 3>(weights)? };
    let (dir, rgb) = (out_ptr(out_dir, 3)?, out_ptr(out_rgb, 3)?);
    disjoint(dir.span(3), &[rgb.span(3)])?;
    count(lmax)?;
    let d = to_status(spharm::reconstruct::dominant_light(
        lmax as usize,
        light,
        weights.map(|w| w.to_f64()),
    ))?;
    unsafe {
        dir.put(&d.dir)?;
        rgb.put(&d.color)?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// Overlap: out_value and out_dir must not overlap (SPHARM_ERR_OVERLAP); coeffs may overlap
/// either (it is read first).
/// The minimum over the unit sphere of f(n) = sum_k coeffs[k] Y_k(n), k < (lmax+1)^2 (ACN
/// order), to *out_value, and a unit direction where it is taken to out_dir[0..3).
///
/// lmax <= 2: exact and global (the quadratic c + b.n + n^T Q n on the sphere, solved by a
/// 3x3 eigen-decomposition and the secular equation of the trust-region subproblem).
/// 3 <= lmax <= 64: a search with a certificate: f on a grid of 2 (lmax+1) x 4 (lmax+1)
/// points (O(lmax^3)), Newton's method from the best points, and a lower bound on every grid
/// cell from Bernstein's inequality; cells whose bound is below the minimum found seed more
/// Newton runs (a second basin within two grid spacings of a refined one can be missed).
/// About 10 ms at lmax 64, 0.3 ms at lmax 8.
/// Returns SPHARM_ERR_LMAX_TOO_LARGE for lmax > 64, SPHARM_ERR_BUFFER_TOO_SMALL when
/// coeffs_len < (lmax+1)^2, SPHARM_ERR_NON_FINITE for a NaN/Inf coefficient,
/// SPHARM_ERR_OVERFLOW when the extremum does not fit the type (it can exceed the largest
/// coefficient by sum_l (2l+1)/sqrt(4 pi)), SPHARM_ERR_NULL_POINTER /
/// SPHARM_ERR_MISALIGNED for bad pointers. Nothing is written on error.
///
/// # Safety
/// coeffs must point to coeffs_len readable doubles, out_value to 1 and out_dir to 3
/// writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_minimum_f64(
    lmax: u32,
    coeffs: *const f64,
    coeffs_len: usize,
    out_value: *mut f64,
    out_dir: *mut f64,
) -> i32 {
    guard(|| unsafe { extremum_impl(false, lmax, coeffs, coeffs_len, out_value, out_dir) })
}

/// As spharm_minimum_f64, in single precision (computed in double inside).
///
/// # Safety
/// As spharm_minimum_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_minimum_f32(
    lmax: u32,
    coeffs: *const f32,
    coeffs_len: usize,
    out_value: *mut f32,
    out_dir: *mut f32,
) -> i32 {
    guard(|| unsafe { extremum_impl(false, lmax, coeffs, coeffs_len, out_value, out_dir) })
}

/// Overlap: out_value and out_dir must not overlap (SPHARM_ERR_OVERLAP); coeffs may overlap
/// either (it is read first).
/// The maximum over the unit sphere of sum_k coeffs[k] Y_k(n) and a direction where it is
/// taken: as spharm_minimum_f64 (same method, limits and errors).
///
/// # Safety
/// As spharm_minimum_f64.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_maximum_f64(
    lmax: u32,
    coeffs: *const f64,
    coeffs_len: usize,
    out_value: *mut f64,
    out_dir: *mut f64,
) -> i32 {
    guard(|| unsafe { extremum_impl(true, lmax, coeffs, coeffs_len, out_value, out_dir) })
}

/// As spharm_maximum_f64, in single precision.
///
/// # Safety
/// As spharm_minimum_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_maximum_f32(
    lmax: u32,
    coeffs: *const f32,
    coeffs_len: usize,
    out_value: *mut f32,
    out_dir: *mut f32,
) -> i32 {
    guard(|| unsafe { extremum_impl(true, lmax, coeffs, coeffs_len, out_value, out_dir) })
}

/// Overlap: l1, n and out may overlap in any way (*out is written last).
/// Geomerics' (Hazel's) non-negative irradiance from l <= 1 lighting l1[4] = L_00, L_1-1,
/// L_10, L_11 (orthonormal real basis) at normal n (normalized inside), to *out:
/// R0 (a + (1-a)(p+1) q^p) with R0 = pi Y_00 L_00 and 2 R1 = (2 pi/3) sqrt(3/(4 pi))
/// (L_11, L_1-1, L_10) the linear irradiance R0 + 2 R1.n, r = min(|R1|/R0, 1),
/// p = 1 + 2r, a = (1-r)/(1+r), q = (1 + n.R1/|R1|)/2. Never negative, same mean as the
/// linear irradiance; 0 when R0 <= 0. Returns SPHARM_ERR_NON_FINITE, SPHARM_ERR_ZERO_VECTOR
/// (n = 0), SPHARM_ERR_OVERFLOW when the result does not fit the type (float coefficients
/// near its largest value) or a pointer error; nothing is written on error.
///
/// # Safety
/// l1 must point to 4 readable doubles, n to 3, out to 1 writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_geomerics_irradiance_f64(
    l1: *const f64,
    n: *const f64,
    out: *mut f64,
) -> i32 {
    guard(|| unsafe { geomerics_impl(false, l1, n, out) })
}

/// As spharm_geomerics_irradiance_f64, in single precision.
///
/// # Safety
/// l1 must point to 4 readable floats, n to 3, out to 1 writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_geomerics_irradiance_f32(
    l1: *const f32,
    n: *const f32,
    out: *mut f32,
) -> i32 {
    guard(|| unsafe { geomerics_impl(false, l1, n, out) })
}

/// Overlap: l1, dir and out may overlap in any way (*out is written last).
/// The same curve applied to the radiance of l1[4] in direction dir: R0 = Y_00 L_00,
/// 2 R1 = sqrt(3/(4 pi)) (L_11, L_1-1, L_10). Never negative, the mean of the linear
/// radiance. Errors as spharm_geomerics_irradiance_f64.
///
/// # Safety
/// l1 must point to 4 readable doubles, dir to 3, out to 1 writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_geomerics_radiance_f64(
    l1: *const f64,
    dir: *const f64,
    out: *mut f64,
) -> i32 {
    guard(|| unsafe { geomerics_impl(true, l1, dir, out) })
}

/// As spharm_geomerics_radiance_f64, in single precision.
///
/// # Safety
/// l1 must point to 4 readable floats, dir to 3, out to 1 writable float.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_geomerics_radiance_f32(
    l1: *const f32,
    dir: *const f32,
    out: *mut f32,
) -> i32 {
    guard(|| unsafe { geomerics_impl(true, l1, dir, out) })
}

/// Overlap: out_l1, out_zonal and out_axis must not overlap each other
/// (SPHARM_ERR_OVERLAP); light may overlap them (it is read first).
/// ZH3 fit (Roughton et al. 2024) of one channel of l <= 2 coefficients light[9]: keeps
/// L_00..L_11 (out_l1[4]), takes the axis out_axis[3] = the unit band-1 direction
/// (L_11, L_1-1, L_10) (+z when band 1 is zero) and *out_zonal = sqrt(4 pi/5)
/// sum_m L_2m Y_2m(axis), the least-squares zonal band-2 coefficient about it. Exact for
/// lighting zonal about its band-1 direction (a delta light, a cone). Returns
/// SPHARM_ERR_NON_FINITE, SPHARM_ERR_OVERFLOW when the zonal coefficient does not fit the
/// type, or a pointer error; nothing is written on error.
///
/// # Safety
/// light must point to 9 readable doubles; out_l1 to 4, out_zonal to 1, out_axis to 3
/// writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_fit_f64(
    light: *const f64,
    out_l1: *mut f64,
    out_zonal: *mut f64,
    out_axis: *mut f64,
) -> i32 {
    guard(|| unsafe { zh3_fit_impl(light, out_l1, out_zonal, out_axis) })
}

/// As spharm_zh3_fit_f64, in single precision.
///
/// # Safety
/// As spharm_zh3_fit_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_fit_f32(
    light: *const f32,
    out_l1: *mut f32,
    out_zonal: *mut f32,
    out_axis: *mut f32,
) -> i32 {
    guard(|| unsafe { zh3_fit_impl(light, out_l1, out_zonal, out_axis) })
}

/// Overlap: out_l1, out_zonal and out_axis must not overlap each other
/// (SPHARM_ERR_OVERLAP); light and weights may overlap them (they are read first).
/// ZH3 fit of RGB l <= 2 lighting light[27] (planar R[9] G[9] B[9], as
/// spharm_irradiance_l2_rgb_f64) about ONE shared axis, the weights-weighted band-1
/// direction normalize(sum_c weights[c] (L_c11, L_c1-1, L_c10)) (+z when zero; Rec. 709
/// luminance weights 0.2126, 0.7152, 0.0722 are usual). Writes out_l1[12] (planar R[4] G[4]
/// B[4]), out_zonal[3] (R, G, B) and out_axis[3]. For a per-channel axis call
/// spharm_zh3_fit_f64 on each channel. Errors as spharm_zh3_fit_f64.
///
/// # Safety
/// light must point to 27 readable doubles, weights to 3; out_l1 to 12, out_zonal to 3,
/// out_axis to 3 writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_fit_rgb_f64(
    light: *const f64,
    weights: *const f64,
    out_l1: *mut f64,
    out_zonal: *mut f64,
    out_axis: *mut f64,
) -> i32 {
    guard(|| unsafe { zh3_fit_rgb_impl(light, weights, out_l1, out_zonal, out_axis) })
}

/// As spharm_zh3_fit_rgb_f64, in single precision.
///
/// # Safety
/// As spharm_zh3_fit_rgb_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_fit_rgb_f32(
    light: *const f32,
    weights: *const f32,
    out_l1: *mut f32,
    out_zonal: *mut f32,
    out_axis: *mut f32,
) -> i32 {
    guard(|| unsafe { zh3_fit_rgb_impl(light, weights, out_l1, out_zonal, out_axis) })
}

/// Overlap: l1, axis, dir and out may overlap in any way (*out is written last).
/// The ZH3 function l1[4] . Y(dir) + zonal Y_20(axis . dir) (Y_20(t) = sqrt(5/pi)/4
/// (3t^2 - 1); dir normalized inside, axis used as given) to *out: the radiance of ZH3
/// lighting. Returns SPHARM_ERR_NON_FINITE, SPHARM_ERR_ZERO_VECTOR (dir = 0),
/// SPHARM_ERR_OVERFLOW when the value (or a term of it) leaves the type's range (huge
/// coefficients, or an axis so far from unit length, beyond about 1e154, that
/// (axis . dir)^2 overflows, even for a zero zonal) or a pointer error; nothing is written
/// on error.
///
/// # Safety
/// l1 must point to 4 readable doubles, axis and dir to 3 each, out to 1 writable double.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_eval_f64(
    l1: *const f64,
    zonal: f64,
    axis: *const f64,
    dir: *const f64,
    out: *mut f64,
) -> i32 {
    guard(|| unsafe { zh3_eval_impl(false, l1, zonal, axis, dir, out) })
}

/// As spharm_zh3_eval_f64, in single precision.
///
/// # Safety
/// As spharm_zh3_eval_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_eval_f32(
    l1: *const f32,
    zonal: f32,
    axis: *const f32,
    dir: *const f32,
    out: *mut f32,
) -> i32 {
    guard(|| unsafe { zh3_eval_impl(false, l1, zonal, axis, dir, out) })
}

/// Overlap: l1, axis, n and out may overlap in any way (*out is written last).
/// The irradiance of ZH3 lighting at normal n (normalized inside), in spharm_irradiance's
/// convention: pi L_00 Y_00 + (2 pi/3) sum_m L_1m Y_1m(n) + (pi/4) zonal Y_20(axis . n).
/// Errors as spharm_zh3_eval_f64.
///
/// # Safety
/// As spharm_zh3_eval_f64 (n in place of dir).
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_irradiance_f64(
    l1: *const f64,
    zonal: f64,
    axis: *const f64,
    n: *const f64,
    out: *mut f64,
) -> i32 {
    guard(|| unsafe { zh3_eval_impl(true, l1, zonal, axis, n, out) })
}

/// As spharm_zh3_irradiance_f64, in single precision.
///
/// # Safety
/// As spharm_zh3_eval_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_zh3_irradiance_f32(
    l1: *const f32,
    zonal: f32,
    axis: *const f32,
    n: *const f32,
    out: *mut f32,
) -> i32 {
    guard(|| unsafe { zh3_eval_impl(true, l1, zonal, axis, n, out) })
}

/// Overlap: out_dir and out_rgb must not overlap (SPHARM_ERR_OVERLAP); light and weights
/// may overlap them (they are read first).
/// The dominant directional light (Sloan 2008) of RGB lighting light (planar: R's
/// (lmax+1)^2 coefficients, then G's, then B's; light_len >= 3 (lmax+1)^2): out_dir[3] is
/// normalize(sum_c weights[c] (L_c11, L_c1-1, L_c10)) and out_rgb[c] the intensity of the
/// delta light from out_dir that best fits channel c over bands 0..lmax in the least-squares
/// sense, L_c . Y(dir) / ((lmax+1)^2/(4 pi)). A single delta light gives back its direction
/// and colour; ambient a_c adds 4 pi a_c/(lmax+1)^2 to out_rgb[c]. Returns SPHARM_ERR_DOMAIN
/// for lmax = 0, SPHARM_ERR_ZERO_VECTOR when the weighted band 1 is zero,
/// SPHARM_ERR_BUFFER_TOO_SMALL, SPHARM_ERR_NON_FINITE, SPHARM_ERR_LMAX_TOO_LARGE,
/// SPHARM_ERR_OVERFLOW when the weighted band 1 or a colour does not fit the type, or a
/// pointer error; nothing is written on error.
///
/// # Safety
/// light must point to light_len readable doubles, weights to 3; out_dir and out_rgb to 3
/// writable doubles each.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_dominant_light_f64(
    lmax: u32,
    light: *const f64,
    light_len: usize,
    weights: *const f64,
    out_dir: *mut f64,
    out_rgb: *mut f64,
) -> i32 {
    guard(|| unsafe { dominant_impl(lmax, light, light_len, weights, out_dir, out_rgb) })
}

/// As spharm_dominant_light_f64, in single precision (computed in double inside).
///
/// # Safety
/// As spharm_dominant_light_f64, with floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_dominant_light_f32(
    lmax: u32,
    light: *const f32,
    light_len: usize,
    weights: *const f32,
    out_dir: *mut f32,
    out_rgb: *mut f32,
) -> i32 {
    guard(|| unsafe { dominant_impl(lmax, light, light_len, weights, out_dir, out_rgb) })
}
