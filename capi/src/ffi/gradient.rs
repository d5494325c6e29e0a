//! Gradients of the real basis and of the solid harmonics (`spharm::basis::gradient`).
//!
//! Exports `spharm_eval_gradient_*`, `spharm_eval_l2_gradient_*` and
//! `spharm_solid_gradient_*`: values in ACN order and gradients as three planes
//! grad[k], grad[n + k], grad[2n + k] (d/dx, d/dy, d/dz, n = (lmax+1)^2). Every pointer,
//! then every length, then the direction is checked before the first write.

use super::raw::*;
use super::status::*;
use spharm::Real;

/// The value count `(lmax+1)^2` and the gradient count `3 (lmax+1)^2`.
fn counts(lmax: u32) -> Result<(usize, usize), i32> {
    let n = count(lmax)?;
    Ok((n, n.checked_mul(3).ok_or(SPHARM_ERR_LMAX_TOO_LARGE)?))
}

/// Checks both outputs and their lengths for band limit `lmax`; nothing is written.
fn outputs<T: Real>(
    lmax: u32,
    out: *mut T,
    out_len: usize,
    grad: *mut T,
    grad_len: usize,
) -> Result<(Out<T>, Out<T>, usize, usize), i32> {
    let out = out_ptr(out, out_len)?;
    let grad = out_ptr(grad, grad_len)?;
    let (n, n3) = counts(lmax)?;
    check_len(n, out.len())?;
    check_len(n3, grad.len())?;
    disjoint(out.span(n), &[grad.span(n3)])?;
    Ok((out, grad, n, n3))
}

/// The shared body of the runtime forms: `check` validates the direction, `f` computes into
/// the zeroed outputs.
unsafe fn runtime_impl<T: Real>(
    lmax: u32,
    dir: *const T,
    (out, out_len): (*mut T, usize),
    (grad, grad_len): (*mut T, usize),
    check: impl FnOnce([T; 3]) -> Result<(), spharm::Error>,
    f: impl FnOnce(usize, [T; 3], &mut [T], &mut [T]) -> Result<(), spharm::Error>,
) -> Status {
    // SAFETY (all unsafe calls below): the pointer contracts are the export's # Safety.
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let (out, grad, n, n3) = outputs(lmax, out, out_len, grad, grad_len)?;
    to_status(check(dir))?;
    let out = unsafe { out.zeroed(n)? };
    let grad = unsafe { grad.zeroed(n3)? };
    to_status(f(lmax as usize, dir, out, grad))
}

unsafe fn eval_gradient_impl<T: Real>(
    lmax: u32,
    dir: *const T,
    out: *mut T,
    out_len: usize,
    grad: *mut T,
    grad_len: usize,
) -> Status {
    unsafe {
        runtime_impl(
            lmax,
            dir,
            (out, out_len),
            (grad, grad_len),
            // The gradient scales as 1/|dir|: a direction so short that it could leave the
            // type's range is an overflow, not infinities.
            |d| {
                spharm::basis::normalize(d)?;
                spharm::internal::gradient_in_range(lmax as usize, d)
            },
            spharm::basis::eval_gradient,
        )
    }
}

unsafe fn solid_gradient_impl<T: Real>(
    lmax: u32,
    dir: *const T,
    out: *mut T,
    out_len: usize,
    grad: *mut T,
    grad_len: usize,
) -> Status {
    unsafe {
        runtime_impl(
            lmax,
            dir,
            (out, out_len),
            (grad, grad_len),
            |d| {
                if d.iter().all(|c| c.is_finite()) {
                    spharm::internal::solid_in_range(lmax as usize, d)
                } else {
                    Err(spharm::Error::NonFinite)
                }
            },
            spharm::basis::solid_gradient,
        )
    }
}

unsafe fn eval_l2_gradient_impl<T: Real>(dir: *const T, out: *mut T, grad: *mut T) -> Status {
    // SAFETY (all unsafe calls below): the pointer contracts are the export's # Safety.
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let out = out_ptr(out, 9)?;
    let grad = out_ptr(grad, 27)?;
    disjoint(out.span(9), &[grad.span(27)])?;
    let (y, g) = spharm::basis::eval_l2_gradient(dir);
    let out = unsafe { out.uninit(9)? };
    let grad = unsafe { grad.uninit(27)? };
    for (o, v) in out.iter_mut().zip(y) {
        o.write(v);
    }
    // Planes: grad[9 i + k] = d/dx_i of coefficient k.
    let (planes, _) = grad.as_chunks_mut::<9>();
    for (i, plane) in planes.iter_mut().enumerate() {
        for (o, gk) in plane.iter_mut().zip(&g) {
            o.write(gk.get(i).copied().unwrap_or(T::ZERO));
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// Overlap: out and grad must not overlap (SPHARM_ERR_OVERLAP); dir may overlap either (it
/// is read first).
/// Real spherical harmonics Y_{l,m}(dir/|dir|), l = 0..lmax, and their gradients with respect
/// to dir. Values go to out[0 .. n) in ACN order (k = l*l + l + m, n = (lmax+1)^2), exactly as
/// spharm_eval_f64 writes them; gradients go to grad[0 .. 3n) as three planes:
/// grad[k] = dY_k/dx, grad[n + k] = dY_k/dy, grad[2n + k] = dY_k/dz (sphericart's layout).
/// Elements past those are not touched.
///
/// dir need not be unit (any finite non-zero vector). The gradient is tangential
/// (dir . grad = 0) and scales as 1/|dir|; it is exact and finite at the poles. Returns
/// SPHARM_ERR_ZERO_VECTOR for a zero dir, SPHARM_ERR_NON_FINITE for NaN/Inf components,
/// SPHARM_ERR_BUFFER_TOO_SMALL when out_len < n or grad_len < 3n, SPHARM_ERR_LMAX_TOO_LARGE
/// for lmax > 65535, SPHARM_ERR_OVERFLOW when dir is so short that a gradient could exceed
/// the type's range (16 sqrt(lmax(lmax+1)(2lmax+1)/(4 pi)) / max|dir_i| above half of
/// DBL_MAX or FLT_MAX: at lmax 9, max|dir_i| below about 2e-306 in double, 1e-36 in float),
/// SPHARM_ERR_NULL_POINTER /
/// SPHARM_ERR_MISALIGNED for bad pointers. On any error nothing is written. out and grad
/// are write-only (may be uninitialized).
/// Accuracy: 1e-14 of the gradient norm sqrt(l(l+1)(2l+1)/(4 pi)) / |dir| up to l = 64.
///
/// # Safety
/// dir must point to 3 readable doubles; out to out_len and grad to grad_len writable
/// doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_gradient_f64(
    lmax: u32,
    dir: *const f64,
    out: *mut f64,
    out_len: usize,
    grad: *mut f64,
    grad_len: usize,
) -> i32 {
    guard(|| unsafe { eval_gradient_impl(lmax, dir, out, out_len, grad, grad_len) })
}

/// As spharm_eval_gradient_f64, in single precision (float in place of double).
/// Accuracy: 1e-5 of the gradient norm up to l = 64.
///
/// # Safety
/// dir must point to 3 readable floats; out to out_len and grad to grad_len writable
/// floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_gradient_f32(
    lmax: u32,
    dir: *const f32,
    out: *mut f32,
    out_len: usize,
    grad: *mut f32,
    grad_len: usize,
) -> i32 {
    guard(|| unsafe { eval_gradient_impl(lmax, dir, out, out_len, grad, grad_len) })
}

/// The nine real SH values of bands 0..2 and their gradients at a UNIT dir, not normalized and
/// not checked (an l2 fast path; the values are spharm_eval_l2_f64's), closed form: out[0..9)
/// the values, grad[0..27) three planes of 9, grad[k] = dY_k/dx, grad[9 + k] = dY_k/dy,
/// grad[18 + k] = dY_k/dz (the layout of spharm_eval_gradient_f64 at lmax = 2). For a
/// non-unit dir the gradient is the tangential formula grad R_k(dir) - l Y_k dir at dir as
/// given, not the gradient of the basis; NaN/Inf give NaN/Inf outputs, and so do components
/// beyond about 1e102 (1e12 for _f32), whose cubes overflow; the status is still
/// SPHARM_OK. NULL or misaligned pointers are errors (nothing written).
/// Overlap: out and grad must not overlap (SPHARM_ERR_OVERLAP); dir may overlap either (it is
/// read first).
///
/// # Safety
/// dir must point to 3 readable doubles, out to 9 and grad to 27 writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_gradient_f64(
    dir: *const f64,
    out: *mut f64,
    grad: *mut f64,
) -> i32 {
    guard(|| unsafe { eval_l2_gradient_impl(dir, out, grad) })
}

/// As spharm_eval_l2_gradient_f64 (UNIT dir, not normalized and not checked), in single
/// precision.
///
/// # Safety
/// dir must point to 3 readable floats, out to 9 and grad to 27 writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_eval_l2_gradient_f32(
    dir: *const f32,
    out: *mut f32,
    grad: *mut f32,
) -> i32 {
    guard(|| unsafe { eval_l2_gradient_impl(dir, out, grad) })
}

/// Overlap: out and grad must not overlap (SPHARM_ERR_OVERLAP); dir may overlap either (it
/// is read first).
/// Solid harmonics R_{l,m}(dir) = |dir|^l Y_{l,m}(dir/|dir|), l = 0..lmax (the homogeneous
/// harmonic polynomials of the real basis; sphericart's normalized = false), and their
/// gradients: values to out[0 .. n), ACN order, gradients to grad[0 .. 3n) in the planes layout
/// of spharm_eval_gradient_f64 (grad[k], grad[n + k], grad[2n + k] = dR_k/dx, /dy, /dz),
/// n = (lmax+1)^2. Elements past those are not touched.
///
/// Any finite dir works, the zero vector included (R_00 = 1/sqrt(4 pi), the rest 0; only
/// band 1 has a non-zero gradient there). Values grow like |dir|^l: where band lmax could
/// leave the double range (lmax log2|dir| + 2 log2(lmax+1) + 4 >= 1024; 128 for float) the
/// call returns SPHARM_ERR_OVERFLOW instead; small values underflow
/// to 0. Never NaN for finite dir. dir . grad R = l R (Euler). Returns
/// SPHARM_ERR_NON_FINITE for NaN/Inf components, SPHARM_ERR_OVERFLOW as above, and
/// length, lmax and pointer errors as spharm_eval_gradient_f64; on any error nothing is
/// written. Accuracy: 1e-14 of |dir|^l sqrt((2l+1)/(4 pi)) (values) and of |dir|^(l-1) times
/// the gradient norm sqrt(l(l+1)(2l+1)/(4 pi)) (gradients) up to l = 64.
///
/// # Safety
/// dir must point to 3 readable doubles; out to out_len and grad to grad_len writable
/// doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_solid_gradient_f64(
    lmax: u32,
    dir: *const f64,
    out: *mut f64,
    out_len: usize,
    grad: *mut f64,
    grad_len: usize,
) -> i32 {
    guard(|| unsafe { solid_gradient_impl(lmax, dir, out, out_len, grad, grad_len) })
}

/// As spharm_solid_gradient_f64, in single precision (float in place of double).
///
/// # Safety
/// dir must point to 3 readable floats; out to out_len and grad to grad_len writable
/// floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_solid_gradient_f32(
    lmax: u32,
    dir: *const f32,
    out: *mut f32,
    out_len: usize,
    grad: *mut f32,
    grad_len: usize,
) -> i32 {
    guard(|| unsafe { solid_gradient_impl(lmax, dir, out, out_len, grad, grad_len) })
}
