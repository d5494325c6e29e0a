//! Rotations and changes of axes of SH coefficients (`spharm::rotate`).
//!
//! Exports `spharm_rotate_*` (any proper rotation matrix, row-major, acting on column
//! vectors), `spharm_rotate_z_*` (about +z), `spharm_remap_axes_*` (signed axis
//! permutations, handedness changes included) and the named frames `spharm_z_up_to_y_up_*`
//! and `spharm_y_up_to_z_up_*`. The input and output each hold `len` elements; bands
//! 0..lmax in ACN order are read and written.

use super::raw::*;
use super::status::*;
use spharm::Real;

unsafe fn rotate_impl<T: Real>(
    lmax: u32,
    rot: *const T,
    input: *const T,
    out: *mut T,
    len: usize,
) -> Status {
    let rot = unsafe { in_array::<T, 9>(rot)? };
    let input = in_ptr(input, len)?;
    let out = out_ptr(out, len)?;
    let n = count(lmax)?;
    check_len(n, len)?;
    // In place (or any overlap) through a stack copy of the input, up to IN_PLACE_MAX.
    let span = out.span(n);
    let write = |input: &[T]| {
        if !input.iter().all(|v| v.is_finite()) {
            return Err(SPHARM_ERR_NON_FINITE);
        }
        to_status(spharm::rotate::check_matrix(&rot))?;
        to_status(spharm::internal::rotate_in_range(lmax as usize, input))?;
        // SAFETY: the pointer contract is the export's # Safety; input is disjoint from
        // out or a copy.
        let out = unsafe { out.zeroed(n)? };
        to_status(spharm::rotate::by_matrix(lmax as usize, &rot, input, out))
    };
    // SAFETY: the pointer contracts are the export's # Safety.
    unsafe { detached(input, n, span, write) }
}

unsafe fn rotate_z_impl<T: Real>(
    lmax: u32,
    angle: T,
    input: *const T,
    out: *mut T,
    len: usize,
) -> Status {
    let input = in_ptr(input, len)?;
    let out = out_ptr(out, len)?;
    let n = count(lmax)?;
    check_len(n, len)?;
    // Every check reads the input through a slice that ends before the first write; then
    // the input is moved into out (a memmove, so any overlap works) and each (m, -m) pair is
    // turned in place: the out-of-place result bit for bit, with no copy on the stack.
    {
        // SAFETY: the pointer contract is the export's # Safety; nothing writes yet.
        let input = unsafe { core::slice::from_raw_parts(input, n) };
        if !angle.is_finite() || !input.iter().all(|v| v.is_finite()) {
            return Err(SPHARM_ERR_NON_FINITE);
        }
        if angle.to_f64().abs() > spharm::ANGLE_MAX {
            return Err(SPHARM_ERR_DOMAIN);
        }
        to_status(spharm::internal::rotate_z_in_range(input))?;
    }
    // SAFETY: as above; no reference to the input is alive.
    let out = unsafe { out.moved_from(input, n)? };
    to_status(spharm::rotate::about_z_in_place(lmax as usize, angle, out))
}

unsafe fn remap_impl<T: Real>(
    lmax: u32,
    map: *const i32,
    input: *const T,
    out: *mut T,
    len: usize,
) -> Status {
    let map = unsafe { in_array::<i32, 3>(map)? };
    let input = in_ptr(input, len)?;
    let out = out_ptr(out, len)?;
    let n = count(lmax)?;
    check_len(n, len)?;
    let span = out.span(n);
    let write = |input: &[T]| {
        let mut m = [0i8; 3];
        for (d, &s) in m.iter_mut().zip(&map) {
            *d = i8::try_from(s).map_err(|_| SPHARM_ERR_DOMAIN)?;
        }
        let map = to_status(spharm::rotate::AxisMap::new(m))?;
        if !input.iter().all(|v| v.is_finite()) {
            return Err(SPHARM_ERR_NON_FINITE);
        }
        // A map is applied as a rotation (and a sign per band).
        to_status(spharm::internal::rotate_in_range(lmax as usize, input))?;
        // SAFETY: as in rotate_impl.
        let out = unsafe { out.zeroed(n)? };
        to_status(spharm::rotate::remap_axes(lmax as usize, map, input, out))
    };
    // SAFETY: the pointer contracts are the export's # Safety.
    unsafe { detached(input, n, span, write) }
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// Overlap: input and out may be the same buffer (in place) or overlap in any way, up to
/// lmax 15 (through a 2 KiB stack copy of input); above, SPHARM_ERR_OVERLAP. rot may
/// overlap out.
/// Rotates the SH coefficients input[0 .. (lmax+1)^2) by the proper rotation rot (row-major
/// 3x3, acting on column vectors d -> R d) into out: sum_k out[k] Y_k(R d) ==
/// sum_k input[k] Y_k(d) for all d, i.e. the function carried along by R. Any lmax (cost about
/// (lmax+1)^3/6 steps; l <= 2 in closed form), no scratch memory (but for the copy when in
/// place). Both hold len elements. Errors: SPHARM_ERR_BUFFER_TOO_SMALL when
/// len < (lmax+1)^2, SPHARM_ERR_NON_FINITE for NaN/Inf in rot or input,
/// SPHARM_ERR_NOT_ROTATION unless R R^T = I within 1e-12 (1e-5 for _f32) and det R > 0,
/// SPHARM_ERR_OVERFLOW when max |input| (2 lmax + 1) exceeds half the largest finite value
/// (about 9e307 / (2 lmax + 1), 1.7e38 / (2 lmax + 1) for _f32), beyond which the outputs
/// are not guaranteed to fit; out untouched on error.
///
/// # Safety
/// rot must point to 9 readable doubles, input to len readable doubles, out to len writable
/// doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_rotate_f64(
    lmax: u32,
    rot: *const f64,
    input: *const f64,
    out: *mut f64,
    len: usize,
) -> i32 {
    guard(|| unsafe { rotate_impl(lmax, rot, input, out, len) })
}

/// As spharm_rotate_f64, in single precision.
///
/// # Safety
/// rot must point to 9 readable floats, input to len readable floats, out to len writable
/// floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_rotate_f32(
    lmax: u32,
    rot: *const f32,
    input: *const f32,
    out: *mut f32,
    len: usize,
) -> i32 {
    guard(|| unsafe { rotate_impl(lmax, rot, input, out, len) })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way, at any
/// lmax (the input is moved into out, then turned in place; no copy).
/// Rotates SH coefficients about +z by angle radians (right-handed), as spharm_rotate_f64
/// with the matrix [[c, -s, 0], [s, c, 0], [0, 0, 1]], in O(lmax^2). Errors as
/// spharm_rotate_f64 (no SPHARM_ERR_NOT_ROTATION; SPHARM_ERR_DOMAIN when |angle| > 2^20 pi/2,
/// about 1.6e6: reduce it modulo 2 pi first; SPHARM_ERR_OVERFLOW when sqrt(2) max |input|
/// exceeds half the largest finite value); out untouched on error.
///
/// # Safety
/// input must point to len readable doubles, out to len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_rotate_z_f64(
    lmax: u32,
    angle: f64,
    input: *const f64,
    out: *mut f64,
    len: usize,
) -> i32 {
    guard(|| unsafe { rotate_z_impl(lmax, angle, input, out, len) })
}

/// As spharm_rotate_z_f64, in single precision.
///
/// # Safety
/// input must point to len readable floats, out to len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_rotate_z_f32(
    lmax: u32,
    angle: f32,
    input: *const f32,
    out: *mut f32,
    len: usize,
) -> i32 {
    guard(|| unsafe { rotate_z_impl(lmax, angle, input, out, len) })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way, up to
/// lmax 15 (through a 2 KiB stack copy of input); above, SPHARM_ERR_OVERLAP.
/// Re-expresses SH coefficients input[0 .. (lmax+1)^2) in another frame, any lmax: map[3]
/// gives new coordinate i as sign(map[i]) times old coordinate |map[i]| (1 = x, 2 = y,
/// 3 = z), e.g. {1, 3, -2} for right-handed z up to right-handed y up, {1, 3, 2} for z up
/// to left-handed y up; out satisfies sum_k out[k] Y_k(P d) = sum_k input[k] Y_k(d). A
/// rotation (as spharm_rotate_f64) or, for a change of handedness, a rotation and the sign
/// (-1)^l per band. Both hold len elements. Errors:
/// SPHARM_ERR_BUFFER_TOO_SMALL when len < (lmax+1)^2, SPHARM_ERR_DOMAIN unless |map| is a
/// permutation of 1, 2, 3, SPHARM_ERR_NON_FINITE, SPHARM_ERR_OVERFLOW as spharm_rotate_f64
/// (the map is applied as a rotation); out untouched on error.
///
/// # Safety
/// map must point to 3 readable int32_t, input to len readable doubles, out to len writable
/// doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_remap_axes_f64(
    lmax: u32,
    map: *const i32,
    input: *const f64,
    out: *mut f64,
    len: usize,
) -> i32 {
    guard(|| unsafe { remap_impl(lmax, map, input, out, len) })
}

/// As spharm_remap_axes_f64, in single precision.
///
/// # Safety
/// map must point to 3 readable int32_t, input to len readable floats, out to len writable
/// floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_remap_axes_f32(
    lmax: u32,
    map: *const i32,
    input: *const f32,
    out: *mut f32,
    len: usize,
) -> i32 {
    guard(|| unsafe { remap_impl(lmax, map, input, out, len) })
}

/// Overlap: in place as spharm_remap_axes_f64 (up to lmax 15).
/// Right-handed z up to right-handed y up (three.js, Filament, glTF, OpenGL):
/// spharm_remap_axes_f64 with map {1, 3, -2}, (x, y, z) -> (x, z, -y), any lmax. Errors
/// as spharm_remap_axes_f64.
///
/// # Safety
/// input must point to len readable doubles, out to len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_z_up_to_y_up_f64(
    lmax: u32,
    input: *const f64,
    out: *mut f64,
    len: usize,
) -> i32 {
    guard(|| unsafe { remap_impl(lmax, [1, 3, -2].as_ptr(), input, out, len) })
}

/// As spharm_z_up_to_y_up_f64, in single precision.
///
/// # Safety
/// input must point to len readable floats, out to len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_z_up_to_y_up_f32(
    lmax: u32,
    input: *const f32,
    out: *mut f32,
    len: usize,
) -> i32 {
    guard(|| unsafe { remap_impl(lmax, [1, 3, -2].as_ptr(), input, out, len) })
}

/// Overlap: in place as spharm_remap_axes_f64 (up to lmax 15).
/// Right-handed y up to right-handed z up, the inverse of spharm_z_up_to_y_up_f64:
/// spharm_remap_axes_f64 with map {1, -3, 2}, (x, y, z) -> (x, -z, y), any lmax. Errors
/// as spharm_remap_axes_f64.
///
/// # Safety
/// input must point to len readable doubles, out to len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_y_up_to_z_up_f64(
    lmax: u32,
    input: *const f64,
    out: *mut f64,
    len: usize,
) -> i32 {
    guard(|| unsafe { remap_impl(lmax, [1, -3, 2].as_ptr(), input, out, len) })
}

/// As spharm_y_up_to_z_up_f64, in single precision.
///
/// # Safety
/// input must point to len readable floats, out to len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_y_up_to_z_up_f32(
    lmax: u32,
    input: *const f32,
    out: *mut f32,
    len: usize,
) -> i32 {
    guard(|| unsafe { remap_impl(lmax, [1, -3, 2].as_ptr(), input, out, len) })
}
