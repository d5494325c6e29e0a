//! The product of two SH functions projected onto a band limit, and the matrix of
//! multiplication by a fixed function (`spharm::product`).
//!
//! Exports `spharm_multiply_*`, `spharm_multiply_l2_*` and `spharm_multiply_matrix_*`,
//! coefficients in ACN order of spharm's real basis.
//!
//! Overlap: the general product reads its inputs at every quadrature node while it
//! accumulates the output, so an output overlapping an input is rejected
//! (`SPHARM_ERR_OVERLAP`) before anything is written (the matrix form likewise); the l <= 2
//! form copies its 2 x 9 inputs first and so accepts any overlap.

use super::raw::*;
use super::status::*;
use spharm::Real;

#[allow(clippy::too_many_arguments)]
unsafe fn multiply_impl<T: Real>(
    lmax_a: u32,
    a: *const T,
    a_len: usize,
    lmax_b: u32,
    b: *const T,
    b_len: usize,
    lmax_out: u32,
    out: *mut T,
    out_len: usize,
) -> Status {
    // SAFETY (all unsafe calls below): the pointer contracts are the export's # Safety;
    // no slice of `a` or `b` is created before out is known not to overlap them.
    unsafe { in_slice(a, a_len)? };
    unsafe { in_slice(b, b_len)? };
    let out_checked = out_ptr(out, out_len)?;
    let limit = spharm::product::LMAX_LIMIT;
    if lmax_a as usize > limit || lmax_b as usize > limit {
        return Err(SPHARM_ERR_LMAX_TOO_LARGE);
    }
    let (na, nb, nc) = (count(lmax_a)?, count(lmax_b)?, count(lmax_out)?);
    check_len(na, a_len)?;
    check_len(nb, b_len)?;
    check_len(nc, out_len)?;
    disjoint(Span::at(out, nc), &[Span::at(a, na), Span::at(b, nb)])?;
    let a = unsafe { in_slice(a, na)? };
    let b = unsafe { in_slice(b, nb)? };
    if !a.iter().chain(b).all(|v| v.is_finite()) {
        return Err(SPHARM_ERR_NON_FINITE);
    }
    to_status(spharm::internal::multiply_in_range(
        lmax_a as usize,
        a,
        lmax_b as usize,
        b,
        lmax_out as usize,
    ))?;
    let out = unsafe { out_checked.zeroed(nc)? };
    to_status(spharm::product::multiply(
        lmax_a as usize,
        a,
        lmax_b as usize,
        b,
        lmax_out as usize,
        out,
    ))
}

unsafe fn multiply_matrix_impl<T: Real>(
    lmax: u32,
    lmax_b: u32,
    b: *const T,
    b_len: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    // SAFETY (all unsafe calls below): the export's # Safety; the slice of b is created
    // only once out is known not to overlap it.
    unsafe { in_slice(b, b_len)? };
    let out_checked = out_ptr(out, out_len)?;
    let limit = spharm::product::LMAX_LIMIT;
    if lmax as usize > limit || lmax_b as usize > limit {
        return Err(SPHARM_ERR_LMAX_TOO_LARGE);
    }
    let (n, nb) = (count(lmax)?, count(lmax_b)?);
    let nn = n.checked_mul(n).ok_or(SPHARM_ERR_LMAX_TOO_LARGE)?;
    check_len(nb, b_len)?;
    check_len(nn, out_len)?;
    disjoint(Span::at(out, nn), &[Span::at(b, nb)])?;
    let b = unsafe { in_slice(b, nb)? };
    if !b.iter().all(|v| v.is_finite()) {
        return Err(SPHARM_ERR_NON_FINITE);
    }
    // As spharm::product::multiply_matrix: each row is a product with a unit vector.
    to_status(spharm::internal::multiply_in_range(
        lmax as usize,
        &[T::ONE],
        lmax_b as usize,
        b,
        lmax as usize,
    ))?;
    let out = unsafe { out_checked.zeroed(nn)? };
    to_status(spharm::product::multiply_matrix(
        lmax as usize,
        lmax_b as usize,
        b,
        out,
    ))
}

/// Nine coefficients from a checked buffer of `len >= 9` elements (copied, so that the slice
/// does not outlive this call).
///
/// # Safety
/// As `in_slice`.
unsafe fn read9<T: Real>(p: *const T, len: usize) -> Result<[T; 9], i32> {
    // SAFETY: forwarded contract.
    let s = unsafe { in_slice(p, len)? };
    let mut v = [T::ZERO; 9];
    for (d, &x) in v.iter_mut().zip(s) {
        *d = x;
    }
    Ok(v)
}

unsafe fn multiply_l2_impl<T: Real>(
    a: *const T,
    a_len: usize,
    b: *const T,
    b_len: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    // SAFETY: the export's # Safety. Pointers first, then lengths; the inputs are copied
    // before out is written, so any overlap is harmless.
    unsafe { in_slice(a, a_len)? };
    unsafe { in_slice(b, b_len)? };
    let out = out_ptr(out, out_len)?;
    check_len(9, a_len)?;
    check_len(9, b_len)?;
    check_len(9, out.len())?;
    let a = unsafe { read9(a, 9)? };
    let b = unsafe { read9(b, 9)? };
    if !a.iter().chain(&b).all(|v| v.is_finite()) {
        return Err(SPHARM_ERR_NON_FINITE);
    }
    let c = spharm::product::multiply_l2(&a, &b);
    if !c.iter().all(|v| v.is_finite()) {
        return Err(SPHARM_ERR_OVERFLOW);
    }
    let dst = unsafe { out.uninit(9)? };
    for (d, &v) in dst.iter_mut().zip(&c) {
        d.write(v);
    }
    Ok(())
}

/// Overlap: out must not overlap the parts of a and b read (SPHARM_ERR_OVERLAP).
/// The product of two SH functions projected onto bands 0..=lmax_out:
/// out[k] = integral over the sphere of (sum_i a[i] Y_i)(sum_j b[j] Y_j) Y_k for
/// k < (lmax_out+1)^2 (ACN order, spharm's real basis). a holds bands 0..=lmax_a,
/// b bands 0..=lmax_b; exact for any lmax_out (bands above lmax_a + lmax_b are written as
/// zeros). Exact quadrature, cost O(L^3), a fixed 2 KiB of stack (1 KiB for _f32), no
/// allocation; all band limits <= 2 take the closed form of spharm_multiply_l2_f64.
///
/// Only a[0 .. (lmax_a+1)^2), b[0 .. (lmax_b+1)^2) are read and out[0 .. (lmax_out+1)^2)
/// written. Errors, in order of checking: SPHARM_ERR_NULL_POINTER, SPHARM_ERR_MISALIGNED,
/// SPHARM_ERR_BAD_LENGTH for a bad pointer or length; SPHARM_ERR_LMAX_TOO_LARGE when
/// lmax_a or lmax_b exceeds 32 (PRODUCT_LMAX_LIMIT) or lmax_out 65535;
/// SPHARM_ERR_BUFFER_TOO_SMALL when a_len, b_len or out_len is short; SPHARM_ERR_OVERLAP when
/// the written part of out overlaps the read part of a or b (in-place products are not
/// supported: use a separate output buffer; earlier builds returned SPHARM_ERR_DOMAIN
/// here); SPHARM_ERR_NON_FINITE for NaN or infinity in the read part of a or b;
/// SPHARM_ERR_OVERFLOW when 256 sum |a| sum |b| Y_a Y_b Y_out (Y_x = sqrt((2 l_x + 1)/(4 pi)))
/// exceeds half the largest finite value, the bound that keeps every value of the
/// computation in range (past about 1e150 in double, 1e17 in float, for coefficients of a
/// few units). out is
/// untouched on error.
///
/// # Safety
/// a must point to a_len readable doubles, b to b_len readable doubles, out to out_len
/// writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_multiply_f64(
    lmax_a: u32,
    a: *const f64,
    a_len: usize,
    lmax_b: u32,
    b: *const f64,
    b_len: usize,
    lmax_out: u32,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { multiply_impl(lmax_a, a, a_len, lmax_b, b, b_len, lmax_out, out, out_len) })
}

/// As spharm_multiply_f64, in single precision.
///
/// # Safety
/// a must point to a_len readable floats, b to b_len readable floats, out to out_len
/// writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_multiply_f32(
    lmax_a: u32,
    a: *const f32,
    a_len: usize,
    lmax_b: u32,
    b: *const f32,
    b_len: usize,
    lmax_out: u32,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { multiply_impl(lmax_a, a, a_len, lmax_b, b, b_len, lmax_out, out, out_len) })
}

/// Overlap: a, b and out may overlap in any way, in place included (the inputs are read
/// first).
/// The product of two functions of bands 0..=2 (nine coefficients each) projected onto
/// bands 0..=2, in closed form (the sparse 9 x 9 -> 9 triple product, as DirectX's
/// XMSHMultiply9 in spharm's sign convention; about 190 flops). Equal to
/// spharm_multiply_f64(2, a, 9, 2, b, 9, 2, out, 9) to a few ulp.
///
/// Reads a[0..9) and b[0..9), writes out[0..9). The inputs are copied first, so out may be
/// the same buffer as a or b (in-place products work). Errors: SPHARM_ERR_NULL_POINTER,
/// SPHARM_ERR_MISALIGNED, SPHARM_ERR_BAD_LENGTH; SPHARM_ERR_BUFFER_TOO_SMALL when a length
/// is below 9; SPHARM_ERR_NON_FINITE for NaN or infinity in a or b; SPHARM_ERR_OVERFLOW
/// when a product of finite values does not fit the type; out untouched on error.
///
/// # Safety
/// a must point to a_len readable doubles, b to b_len readable doubles, out to out_len
/// writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_multiply_l2_f64(
    a: *const f64,
    a_len: usize,
    b: *const f64,
    b_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { multiply_l2_impl(a, a_len, b, b_len, out, out_len) })
}

/// As spharm_multiply_l2_f64, in single precision.
///
/// # Safety
/// a must point to a_len readable floats, b to b_len readable floats, out to out_len
/// writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_multiply_l2_f32(
    a: *const f32,
    a_len: usize,
    b: *const f32,
    b_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { multiply_l2_impl(a, a_len, b, b_len, out, out_len) })
}

/// Overlap: out must not overlap the part of b read (SPHARM_ERR_OVERLAP).
/// The product matrix of g = sum_j b[j] Y_j on bands 0..=lmax: out[k * n + j] =
/// integral Y_k Y_j g, n = (lmax+1)^2 (row-major, symmetric), so that for every a of bands
/// 0..=lmax the matrix-vector product out * a equals spharm_multiply_f64(lmax, a, n,
/// lmax_b, b, b_len, lmax, result, n): "multiply by g, project onto bands 0..=lmax", to
/// apply many times. By quadrature entry by entry, O(n^2 lmax) (about 15 ms at lmax 32 on
/// x86-64; the matrix itself is 9.5 MB there); stack as spharm_multiply_f64.
///
/// Reads b[0 .. (lmax_b+1)^2), writes out[0 .. n*n). Errors, in order of checking:
/// SPHARM_ERR_NULL_POINTER, SPHARM_ERR_MISALIGNED, SPHARM_ERR_BAD_LENGTH for a bad pointer
/// or length; SPHARM_ERR_LMAX_TOO_LARGE when lmax or lmax_b exceeds 32;
/// SPHARM_ERR_BUFFER_TOO_SMALL when b_len < (lmax_b+1)^2 or out_len < n*n;
/// SPHARM_ERR_OVERLAP when the written part of out overlaps the read part of b;
/// SPHARM_ERR_NON_FINITE for NaN or infinity in b; SPHARM_ERR_OVERFLOW as
/// spharm_multiply_f64 with a unit a. out is untouched on error.
///
/// # Safety
/// b must point to b_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_multiply_matrix_f64(
    lmax: u32,
    lmax_b: u32,
    b: *const f64,
    b_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { multiply_matrix_impl(lmax, lmax_b, b, b_len, out, out_len) })
}

/// As spharm_multiply_matrix_f64, in single precision.
///
/// # Safety
/// b must point to b_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_multiply_matrix_f32(
    lmax: u32,
    lmax_b: u32,
    b: *const f32,
    b_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { multiply_matrix_impl(lmax, lmax_b, b, b_len, out, out_len) })
}
