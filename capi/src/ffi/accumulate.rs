//! The streaming projection (`spharm::project`'s accumulator): samples added one at a
//! time to a state in a caller-provided double buffer, read out at any point.
//!
//! Exports `spharm_accumulator_len`, `spharm_accumulate_*`, `spharm_accumulate_finish_*`,
//! `spharm_accumulate_merge_f64` and the `SPHARM_NORMALIZE_*` constants. The state is
//! double for both precisions: N, W, then the sums S[c * (lmax+1)^2 + k].

use super::raw::*;
use super::status::*;
use spharm::Real;
use spharm::project::Normalization;

/// spharm_accumulate_finish_*: the sums S as accumulated (equal to
/// spharm_project_samples_* on the same samples).
pub const SPHARM_NORMALIZE_SUM: i32 = 0;
/// spharm_accumulate_finish_*: S / N, the Monte-Carlo estimate for weights 1 / pdf.
pub const SPHARM_NORMALIZE_PER_SAMPLE: i32 = 1;
/// spharm_accumulate_finish_*: 4 pi S / N, for uniform directions with unit weights.
pub const SPHARM_NORMALIZE_UNIFORM_SPHERE: i32 = 2;
/// spharm_accumulate_finish_*: 4 pi S / W, the weights rescaled to sum to 4 pi.
pub const SPHARM_NORMALIZE_TOTAL_WEIGHT: i32 = 3;

/// The state length, or the error for a bad shape.
fn state_len(lmax: u32, channels: usize) -> Result<usize, i32> {
    count(lmax)?;
    if channels == 0 {
        return Err(SPHARM_ERR_DOMAIN);
    }
    spharm::project::accumulator_len(lmax as usize, channels).ok_or(SPHARM_ERR_BAD_LENGTH)
}

#[allow(clippy::too_many_arguments)]
unsafe fn accumulate_impl<T: Real>(
    lmax: u32,
    dir: *const T,
    value: *const T,
    channels: usize,
    weight: T,
    acc: *mut f64,
    acc_len: usize,
) -> Status {
    // SAFETY (all unsafe calls below): the pointer contracts are the export's # Safety.
    let dir = unsafe { in_array::<T, 3>(dir)? };
    let value = unsafe { in_slice(value, channels)? };
    let acc = out_ptr(acc, acc_len)?;
    let len = state_len(lmax, channels)?;
    check_len(len, acc.len())?;
    disjoint(acc.span(len), &[Span::of(value)])?;
    to_status(spharm::basis::normalize(dir))?;
    if !weight.is_finite() || !value.iter().all(|v| v.is_finite()) {
        return Err(SPHARM_ERR_NON_FINITE);
    }
    let state = unsafe { acc.initialized(len)? };
    let mut a = to_status(spharm::project::Accumulator::resume(
        lmax as usize,
        channels,
        state,
    ))?;
    to_status(a.add(dir, value, weight))
}

unsafe fn finish_impl<T: Real>(
    lmax: u32,
    channels: usize,
    normalization: i32,
    acc: *const f64,
    acc_len: usize,
    out: *mut T,
    out_len: usize,
) -> Status {
    let acc = unsafe { in_slice(acc, acc_len)? };
    let out = out_ptr(out, out_len)?;
    let len = state_len(lmax, channels)?;
    check_len(len, acc.len())?;
    let needed = mul(channels, count(lmax)?)?;
    check_len(needed, out.len())?;
    disjoint(out.span(needed), &[Span::at(acc.as_ptr(), len)])?;
    let norm = match normalization {
        SPHARM_NORMALIZE_SUM => Normalization::Sum,
        SPHARM_NORMALIZE_PER_SAMPLE => Normalization::PerSample,
        SPHARM_NORMALIZE_UNIFORM_SPHERE => Normalization::UniformSphere,
        SPHARM_NORMALIZE_TOTAL_WEIGHT => Normalization::TotalWeight,
        _ => return Err(SPHARM_ERR_DOMAIN),
    };
    // The value checks (N, W, overflow) run first on an empty output, which they precede,
    // so a failure writes nothing; the probe then stops at its length.
    let mut probe: [T; 0] = [];
    match spharm::internal::accumulate_finish(lmax as usize, channels, acc, norm, &mut probe) {
        Err(spharm::Error::BufferTooSmall { .. }) | Ok(()) => {}
        Err(e) => return Err(code(e)),
    }
    let out = unsafe { out.zeroed(needed)? };
    to_status(spharm::internal::accumulate_finish(
        lmax as usize,
        channels,
        acc,
        norm,
        out,
    ))
}

unsafe fn accumulator_len_impl(lmax: u32, channels: usize, out_acc_len: *mut usize) -> Status {
    out_ptr(out_acc_len, 1)?;
    let len = state_len(lmax, channels)?;
    // SAFETY: checked non-null and aligned by out_ptr; one writable size_t by the contract.
    unsafe { core::ptr::write(out_acc_len, len) };
    Ok(())
}

unsafe fn merge_impl(
    lmax: u32,
    channels: usize,
    acc: *mut f64,
    acc_len: usize,
    other: *const f64,
    other_len: usize,
) -> Status {
    // SAFETY (all unsafe calls below): the pointer contracts are the export's # Safety.
    let other = in_ptr(other, other_len)?;
    let acc = out_ptr(acc, acc_len)?;
    let len = state_len(lmax, channels)?;
    check_len(len, acc.len())?;
    check_len(len, other_len)?;
    if acc.span(len).overlaps(Span::at(other, len)) {
        // The merge is the element-wise sum acc[i] += other[i] (Accumulator::merge_state),
        // checked first (shared views may overlap), then done in an order that reads every
        // element of other before it is overwritten.
        if !spharm::internal::add_fits(unsafe { acc.view(len)? }, unsafe { in_slice(other, len)? })
        {
            return Err(SPHARM_ERR_OVERFLOW);
        }
        return unsafe { zip_inout(acc, other, len, spharm::coeffs::add) };
    }
    let other = unsafe { in_slice(other, len)? };
    let state = unsafe { acc.initialized(len)? };
    let mut a = to_status(spharm::project::Accumulator::resume(
        lmax as usize,
        channels,
        state,
    ))?;
    to_status(a.merge_state(other))
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// The length in doubles of an accumulator state for channels channels of bands
/// 0..lmax: 2 + channels * (lmax+1)^2 (the sample count N, the total weight W, then the
/// sums S[c * (lmax+1)^2 + k], channel-major), written to *out_acc_len. A zero-filled buffer of
/// that length is an empty accumulator. Errors: SPHARM_ERR_DOMAIN for channels == 0,
/// SPHARM_ERR_LMAX_TOO_LARGE, SPHARM_ERR_BAD_LENGTH when the length overflows.
///
/// # Safety
/// out_acc_len must point to one writable size_t.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_accumulator_len(
    lmax: u32,
    channels: usize,
    out_acc_len: *mut usize,
) -> i32 {
    guard(|| unsafe { accumulator_len_impl(lmax, channels, out_acc_len) })
}

/// Overlap: acc must not overlap value (SPHARM_ERR_OVERLAP); dir may overlap acc (it is
/// read first).
/// Adds one weighted sample to the accumulator state acc (read and written; acc_len >=
/// spharm_accumulator_len(lmax, channels)): S[c * (lmax+1)^2 + k] += weight * value[c] *
/// Y_k(dir / |dir|) for c < channels, accumulated in double, N += 1, W += weight. dir need
/// not be unit. Errors: SPHARM_ERR_ZERO_VECTOR, SPHARM_ERR_NON_FINITE for a bad dir, value
/// or weight, SPHARM_ERR_DOMAIN for channels == 0, SPHARM_ERR_BUFFER_TOO_SMALL,
/// SPHARM_ERR_OVERFLOW when a sum of the state (or W) would leave the double range (only
/// for samples near 1e291 or more); acc untouched on error. After any number of samples,
/// spharm_accumulate_finish_f64 gives the coefficients.
///
/// # Safety
/// dir must point to 3 readable doubles, value to channels readable doubles, acc to acc_len
/// readable and writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_accumulate_f64(
    lmax: u32,
    dir: *const f64,
    value: *const f64,
    channels: usize,
    weight: f64,
    acc: *mut f64,
    acc_len: usize,
) -> i32 {
    guard(|| unsafe { accumulate_impl(lmax, dir, value, channels, weight, acc, acc_len) })
}

/// As spharm_accumulate_f64 with single-precision samples; the state is double either way.
///
/// # Safety
/// dir must point to 3 readable floats, value to channels readable floats, acc to acc_len
/// readable and writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_accumulate_f32(
    lmax: u32,
    dir: *const f32,
    value: *const f32,
    channels: usize,
    weight: f32,
    acc: *mut f64,
    acc_len: usize,
) -> i32 {
    guard(|| unsafe { accumulate_impl(lmax, dir, value, channels, weight, acc, acc_len) })
}

/// Overlap: out must not overlap acc (SPHARM_ERR_OVERLAP).
/// Writes the coefficients of an accumulator state (acc_len >= spharm_accumulator_len(lmax,
/// channels); only read, so more samples may follow) to out[c * (lmax+1)^2 + k]
/// (out_len >= channels * (lmax+1)^2), scaled by normalization: SPHARM_NORMALIZE_SUM (S,
/// equal to spharm_project_samples_f64 on the same samples), SPHARM_NORMALIZE_PER_SAMPLE
/// (S / N), SPHARM_NORMALIZE_UNIFORM_SPHERE (4 pi S / N) or SPHARM_NORMALIZE_TOTAL_WEIGHT
/// (4 pi S / W). Errors: SPHARM_ERR_DOMAIN for an unknown normalization, channels == 0, or
/// a normalization by N = 0 or by W = 0; SPHARM_ERR_OVERFLOW when a result does not fit;
/// SPHARM_ERR_BUFFER_TOO_SMALL; out untouched on error.
///
/// # Safety
/// acc must point to acc_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_accumulate_finish_f64(
    lmax: u32,
    channels: usize,
    normalization: i32,
    acc: *const f64,
    acc_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { finish_impl(lmax, channels, normalization, acc, acc_len, out, out_len) })
}

/// As spharm_accumulate_finish_f64, writing floats (from the same double state).
///
/// # Safety
/// acc must point to acc_len readable doubles, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_accumulate_finish_f32(
    lmax: u32,
    channels: usize,
    normalization: i32,
    acc: *const f64,
    acc_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { finish_impl(lmax, channels, normalization, acc, acc_len, out, out_len) })
}

/// Overlap: acc and other may overlap in any way, acc == other included, with the result of
/// separate buffers (the sum is element-wise).
/// Merges accumulator state other into acc (both of spharm_accumulator_len(lmax, channels)
/// doubles at least, from accumulators of the same lmax and channels): acc becomes the
/// state of both sample sets, element by element acc[i] += other[i]. The state is double
/// for both precisions, so there is no _f32 twin. Errors: SPHARM_ERR_DOMAIN for channels ==
/// 0, SPHARM_ERR_BUFFER_TOO_SMALL, SPHARM_ERR_OVERFLOW when a sum of finite values does not
/// fit a double; acc untouched on error.
///
/// # Safety
/// acc must point to acc_len readable and writable doubles, other to other_len readable
/// doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_accumulate_merge_f64(
    lmax: u32,
    channels: usize,
    acc: *mut f64,
    acc_len: usize,
    other: *const f64,
    other_len: usize,
) -> i32 {
    guard(|| unsafe { merge_impl(lmax, channels, acc, acc_len, other, other_len) })
}
