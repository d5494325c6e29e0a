//! The real spherical harmonics Y_{l,m} at a direction (`spharm::basis`): any band limit,
//! batches of directions, and the closed l <= 2 forms.
//!
//! Exports `spharm_eval_*`, `spharm_eval_batch_*`, `spharm_eval_l2_*`,
//! `spharm_eval_l2_batch_*` (rows of 9) and `spharm_eval_l2_soa_*` (9 planes). Convention:
//! ACN order k = l*l + l + m, orthonormal real basis without the Condon-Shortley phase;
//! the general forms normalize the direction and check it, the l <= 2 forms take a unit
//! direction as given.

use super::raw::*;
use super::simd::dispatch;
use super::status::*;
use spharm::Real;
use spharm::internal::kernels as k;

unsafe fn eval_impl<T: Real>(lmax: u32, dir: *const T, out: *mut T, out_len: usize) -> Status {
    // SAFETY (all unsafe calls below): the pointer contracts are the export's # Safety.
    // The direction is read before anything is written (out may overlap it).
    let [x, y, z] = unsafe { in_array::<T, 3>(dir)? };
    let out = out_ptr(out, out_len)?;
    let n = count(lmax)?;
    check_len(n, out.len())?;
    if lmax <= 2
        && let Some(r2) = k::safe_norm2([x, y, z])
    {
        // The closed form of `spharm::eval` (its operations, so its bits), inlined: no
        // zeroing pass, and no copy of runtime length (which compiles to a `memcpy` call
        // costing more than the basis itself). Extreme and invalid directions go on.
        let y = k::l2_normalized_r2([x, y, z], r2);
        let dst = unsafe { out.uninit(n)? };
        match lmax {
            0 => put::<T, 1>(dst, &y),
            1 => put::<T, 4>(dst, &y),
            _ => put::<T, 9>(dst, &y),
        }
        return Ok(());
    }
    // SAFETY: as above.
    unsafe { eval_recurrence(lmax, x, y, z, out, n) }
}

/// [`eval_impl`] past its closed-form path (`lmax > 2`, or a direction of extreme or invalid
/// length), kept out of line so that the closed-form path stays a small function with
/// `dir` in registers: inlined, the recurrence's frame made it spill `dir` and reload it at
/// another width than it was stored, which stalls store forwarding (30 ns a call in f64).
/// The components are separate arguments for the same reason: an array of three is passed
/// in memory, stored as three scalars and loaded back in a wider piece (16 ns a call in
/// f32 at lmax 4).
///
/// # Safety
/// `out` holds at least `n` writable elements.
#[inline(never)]
unsafe fn eval_recurrence<T: Real>(lmax: u32, x: T, y: T, z: T, out: Out<T>, n: usize) -> Status {
    let unit = to_status(spharm::basis::normalize([x, y, z]))?;
    // `eval`'s one-direction path, writing each slot once (no zeroing pass).
    let out = unsafe { out.uninit(n)? };
    spharm::internal::unit_into(lmax as usize, unit, out);
    Ok(())
}

/// The first `N` values of `y` into the first `N` slots of `dst` as one array store (no-op
/// if `dst` is shorter, which the callers exclude).
#[inline(always)]
fn put<T: Real, const N: usize>(dst: &mut [core::mem::MaybeUninit<T>], y: &[T; 9]) {
    if let (Some(dst), Some(y)) = (dst.first_chunk_mut::<N>(), y.first_chunk::<N>()) {
        *dst = y.map(core::mem::MaybeUninit::new);
    }
}

unsafe fn eval_batch_impl<T: Real>(
    lmax: u32,
    dirs: *const T,
    count_dirs: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    let dirs = unsafe { in_slice(dirs, mul(count_dirs, 3)?)? };
    let out = out_ptr(out, out_len)?;
    let n = count(lmax)?;
    let needed = mul(n, count_dirs)?;
    check_len(needed, out.len())?;
    disjoint(out.span(needed), &[Span::of(dirs)])?;
    let (dirs, _) = dirs.as_chunks::<3>();
    // One branch-free validation pass (it reads only the input): ordinary directions, the
    // common case, need nothing else.
    let ordinary = dispatch::all_ordinary(dirs);
    if lmax <= 2 && ordinary {
        // Written once, in place, by the kernel vectorized across directions.
        let out = unsafe { out.uninit(needed)? };
        match lmax {
            0 => dispatch::l2_rows_normalized::<T, 1>(dirs, out),
            1 => dispatch::l2_rows_normalized::<T, 4>(dirs, out),
            _ => dispatch::l2_rows_normalized::<T, 9>(dirs, out),
        }
        return Ok(());
    }
    if !ordinary {
        // Find the error, if any, before anything is written.
        for &d in dirs {
            to_status(spharm::basis::normalize(d))?;
        }
    }
    let tiled = spharm::internal::kernels::tile::TILED;
    if tiled && (3..=spharm::internal::kernels::tile::TILE_LMAX).contains(&(lmax as usize)) {
        // Directions in SIMD lanes, `spharm::eval`'s bits, each slot written once.
        let out = unsafe { out.uninit(needed)? };
        dispatch::eval_rows(lmax as usize, dirs, out);
        return Ok(());
    }
    let out = unsafe { out.zeroed(needed)? };
    to_status(spharm::basis::eval_batch(lmax as usize, dirs, out))
}

unsafe fn eval_l2_impl<T: Real>(dir: *const T, out: *mut T) -> Status {
    let dir = unsafe { in_array::<T, 3>(dir)? };
    unsafe { write_all(out, 9, &spharm::eval_l2(dir)) }
}

unsafe fn eval_l2_batch_impl<T: Real>(
    dirs: *const T,
    count_dirs: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    let dirs = unsafe { in_slice(dirs, mul(count_dirs, 3)?)? };
    let out = out_ptr(out, out_len)?;
    let needed = mul(count_dirs, 9)?;
    check_len(needed, out.len())?;
    disjoint(out.span(needed), &[Span::of(dirs)])?;
    let out = unsafe { out.uninit(needed)? };
    let (dirs, _) = dirs.as_chunks::<3>();
    dispatch::l2_rows(dirs, out);
    Ok(())
}

unsafe fn eval_l2_soa_impl<T: Real>(
    x: *const T,
    y: *const T,
    z: *const T,
    count_dirs: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    let (x, y, z) = unsafe {
        (
            in_slice(x, count_dirs)?,
            in_slice(y, count_dirs)?,
            in_slice(z, count_dirs)?,
        )
    };
    let out = out_ptr(out, out_len)?;
    let needed = mul(count_dirs, 9)?;
    check_len(needed, out.len())?;
    disjoint(out.span(needed), &[Span::of(x), Span::of(y), Span::of(z)])?;
    let out = unsafe { out.uninit(needed)? };
    // Nine planes, each written with unit stride by the kernel vectorized across directions.
    dispatch::l2_planes(x, y, z, out);
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// Overlap: dir may overlap out (dir is read before out is written).
/// Real spherical harmonics Y_{l,m}(dir), l = 0..lmax, in ACN order (k = l*l + l + m),
/// written to out[0 .. (lmax+1)^2); elements past that are not touched.
///
/// dir need not be unit: it is normalized inside (any finite non-zero vector, from
/// subnormal to DBL_MAX components). Returns SPHARM_ERR_ZERO_VECTOR for a zero dir,
/// SPHARM_ERR_NON_FINITE for NaN/Inf components, SPHARM_ERR_BUFFER_TOO_SMALL when
/// out_len < (lmax+1)^2, SPHARM_ERR_LMAX_TOO_LARGE for lmax > 65535, SPHARM_ERR_NULL_POINTER
/// / SPHARM_ERR_MISALIGNED for bad pointers. On any error nothing is written.
/// out is write-only (may be uninitialized). Accuracy: 1e-13 of sqrt((2l+1)/(4 pi)) up to
/// l = 64, 1e-11 up to l = 2048.
///
/// # Safety
/// dir must point to 3 readable doubles; out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_f64(
    lmax: u32,
    dir: *const f64,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_impl(lmax, dir, out, out_len) })
}

/// As spharm_eval_f64, in single precision (float in place of double).
///
/// # Safety
/// dir must point to 3 readable floats; out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_f32(
    lmax: u32,
    dir: *const f32,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_impl(lmax, dir, out, out_len) })
}

/// Overlap: out must not overlap dirs (SPHARM_ERR_OVERLAP).
/// spharm_eval_f64 for count directions given as x,y,z triples in dirs[0 .. 3*count):
/// out holds count rows of (lmax+1)^2 values, row i for direction i (normalized inside).
/// Every direction is checked before anything is written: any zero or non-finite
/// direction gives its error and leaves out untouched. out_len must be at least
/// count * (lmax+1)^2.
/// Each row equals spharm_eval_f64 at its direction, bit for bit, wherever it sits in the
/// batch; at lmax 1 and 2 on a CPU without AVX2 and FMA (or with SPHARM_SIMD=baseline)
/// the rows take a reciprocal square root refined by Newton steps, within 4 ulp of the
/// band norm of spharm_eval_f64's values.
///
/// # Safety
/// dirs must point to 3*count readable doubles; out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_batch_f64(
    lmax: u32,
    dirs: *const f64,
    count: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_batch_impl(lmax, dirs, count, out, out_len) })
}

/// As spharm_eval_batch_f64, in single precision.
///
/// # Safety
/// dirs must point to 3*count readable floats; out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_batch_f32(
    lmax: u32,
    dirs: *const f32,
    count: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_batch_impl(lmax, dirs, count, out, out_len) })
}

/// The nine real SH values of bands 0..2 at a UNIT dir, not normalized and not checked (an l2
/// fast path), closed form, ACN order: Y00, Y1-1 (y), Y10 (z), Y11 (x), Y2-2 (xy), Y2-1 (yz),
/// Y20, Y21 (xz), Y22 (x^2-y^2). A non-unit dir gives the table's polynomials at dir as given
/// (not the values at dir/|dir|), a NaN/Inf component gives NaN/Inf outputs, and so do
/// components beyond about 1e154 (1e19 for _f32), whose squares overflow (x^2 - y^2 then
/// gives NaN); the status is still SPHARM_OK. NULL or misaligned pointers are errors
/// (nothing written).
/// Overlap: dir may overlap out (dir is read before out is written).
///
/// # Safety
/// dir must point to 3 readable doubles, out to 9 writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_f64(dir: *const f64, out: *mut f64) -> i32 {
    guard(|| unsafe { eval_l2_impl(dir, out) })
}

/// As spharm_eval_l2_f64 (UNIT dir, not normalized and not checked), in single precision.
///
/// # Safety
/// dir must point to 3 readable floats, out to 9 writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_f32(dir: *const f32, out: *mut f32) -> i32 {
    guard(|| unsafe { eval_l2_impl(dir, out) })
}

/// spharm_eval_l2_f64 at count UNIT directions, not normalized and not checked (an l2 fast
/// path): dirs holds x,y,z triples in dirs[0 .. 3*count), out holds count rows of 9 values
/// (out_len >= 9*count). SPHARM_ERR_BUFFER_TOO_SMALL for a short out and SPHARM_ERR_BAD_LENGTH
/// when 9*count overflows or exceeds PTRDIFF_MAX bytes; nothing is written on error.
/// Overlap: out must not overlap dirs (SPHARM_ERR_OVERLAP).
///
/// # Safety
/// dirs must point to 3*count readable doubles; out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_batch_f64(
    dirs: *const f64,
    count: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_l2_batch_impl(dirs, count, out, out_len) })
}

/// As spharm_eval_l2_batch_f64 (UNIT directions, not normalized and not checked), in single
/// precision.
///
/// # Safety
/// dirs must point to 3*count readable floats; out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_batch_f32(
    dirs: *const f32,
    count: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_l2_batch_impl(dirs, count, out, out_len) })
}

/// spharm_eval_l2_f64 at count UNIT directions, not normalized and not checked (an l2 fast
/// path), given as separate coordinate arrays x[i], y[i], z[i]; out holds 9 planes of count
/// values: out[k * count + i] = Y_k(dir i) (out_len >= 9*count). Length errors as
/// spharm_eval_l2_batch_f64.
/// Overlap: out must not overlap x, y or z (SPHARM_ERR_OVERLAP); x, y and z may overlap each
/// other.
///
/// # Safety
/// x, y and z must each point to count readable doubles; out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_soa_f64(
    x: *const f64,
    y: *const f64,
    z: *const f64,
    count: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_l2_soa_impl(x, y, z, count, out, out_len) })
}

/// As spharm_eval_l2_soa_f64 (UNIT directions, not normalized and not checked), in single
/// precision.
///
/// # Safety
/// x, y and z must each point to count readable floats; out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_soa_f32(
    x: *const f32,
    y: *const f32,
    z: *const f32,
    count: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { eval_l2_soa_impl(x, y, z, count, out, out_len) })
}
