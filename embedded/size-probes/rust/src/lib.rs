//! Size probes of spharm's Rust API on bare metal: each `probe_*` is linked alone by
//! embedded/size-report.sh, which reports the flash it pulls in.
//!
//! - `probe_page_lighting`, `probe_page_shade`: the two functions of docs/firmware.md.
//! - `probe_slices` / `probe_shvec`: a band limit picked by `bands_for_tolerance` (1% RMS)
//!   for a band-16 light, the bands kept in room for 81 coefficients, the irradiance at a
//!   normal: with a fixed buffer and the slice functions, and with `ShVec<f32, 81>`.
//! - `probe_slices_all` / `probe_shvec_all`: the same, then every operation `ShVec` wraps
//!   (eval, rotate, convolve, window, extend, truncate), each way.
#![no_std]

use spharm::irradiance::{ErrorMeasure, Tolerance};

/// The Rust code of docs/firmware.md, copied by build.rs.
mod page {
    include!(concat!(env!("OUT_DIR"), "/firmware_page.rs"));
}

const L: usize = 16;
const N: usize = (L + 1) * (L + 1);
const CAP: usize = 81;

fn pick(light: &[f32; N]) -> Option<usize> {
    spharm::irradiance::bands_for_tolerance(
        L,
        light,
        1,
        ErrorMeasure::Rms,
        Tolerance::Relative(0.01),
    )
    .ok()
}

/// docs/firmware.md's `lighting`; returns 0 or -1.
#[unsafe(no_mangle)]
pub extern "C" fn probe_page_lighting(
    sun_dir: &[f32; 3],
    sun: &[f32; 3],
    sky: f32,
    out: &mut [f32; 27],
) -> i32 {
    match page::lighting(*sun_dir, *sun, sky) {
        Ok(l) => {
            *out = l;
            0
        }
        Err(_) => -1,
    }
}

/// docs/firmware.md's `shade`.
#[unsafe(no_mangle)]
pub extern "C" fn probe_page_shade(light: &[f32; 27], n: &[f32; 3], out: &mut [f32; 3]) {
    *out = page::shade(light, *n);
}

/// The band limit, the bands kept in a buffer of 81, the irradiance: slice functions.
#[unsafe(no_mangle)]
pub extern "C" fn probe_slices(light: &[f32; N], n: &[f32; 3]) -> f32 {
    let Some((lmax, kept)) = keep(light) else {
        return f32::NAN;
    };
    spharm::irradiance(lmax, &kept, *n).unwrap_or(f32::NAN)
}

/// The bands `0..=pick(light)` of `light` in a buffer of `CAP`, or `None` if they do not fit.
fn keep(light: &[f32; N]) -> Option<(usize, [f32; CAP])> {
    let lmax = pick(light)?;
    let n = spharm::count(lmax).filter(|&n| n <= CAP)?;
    let mut kept = [0.0f32; CAP];
    for (k, &c) in kept.iter_mut().zip(light).take(n) {
        *k = c;
    }
    Some((lmax, kept))
}

/// As `probe_slices`, then eval, rotate, convolve and window at that band limit, and the
/// irradiance of bands 0..=2; returns the sum of the results.
#[unsafe(no_mangle)]
pub extern "C" fn probe_slices_all(
    light: &[f32; N],
    n: &[f32; 3],
    rot: &[f32; 9],
    kernel: &[f32; 9],
) -> f32 {
    let Some((lmax, mut kept)) = keep(light) else {
        return f32::NAN;
    };
    let count = (lmax + 1) * (lmax + 1);
    let mut y = [0.0f32; CAP];
    let mut s = spharm::irradiance(lmax, &kept, *n).unwrap_or(f32::NAN);
    if spharm::eval(lmax, *n, &mut y).is_ok() {
        s += spharm::coeffs::dot(&kept[..count.min(CAP)], &y);
    }
    let mut turned = [0.0f32; CAP];
    if spharm::rotate::by_matrix(lmax, rot, &kept, &mut turned).is_ok() {
        s += turned.first().copied().unwrap_or(0.0);
    }
    if spharm::irradiance::convolve(lmax, &mut kept, kernel).is_ok()
        && spharm::window::apply(lmax, &mut kept, kernel).is_ok()
    {
        s += kept.first().copied().unwrap_or(0.0);
    }
    // Extended to 8 (the buffer is zero past the kept bands), truncated to 2.
    s + spharm::irradiance(2, &kept, *n).unwrap_or(f32::NAN)
        + spharm::irradiance(8, &kept, *n).unwrap_or(f32::NAN)
}

/// The band limit, `ShVec<f32, 81>`, the irradiance.
#[cfg(feature = "shvec")]
#[unsafe(no_mangle)]
pub extern "C" fn probe_shvec(light: &[f32; N], n: &[f32; 3]) -> f32 {
    let Some(lmax) = pick(light) else {
        return f32::NAN;
    };
    match spharm::ShVec::<f32, CAP>::from_slice(lmax, light) {
        Ok(kept) => kept.irradiance(*n).unwrap_or(f32::NAN),
        Err(_) => f32::NAN,
    }
}

/// `probe_slices_all` with `ShVec<f32, 81>` and its methods.
#[cfg(feature = "shvec")]
#[unsafe(no_mangle)]
pub extern "C" fn probe_shvec_all(
    light: &[f32; N],
    n: &[f32; 3],
    rot: &[f32; 9],
    kernel: &[f32; 9],
) -> f32 {
    let Some(lmax) = pick(light) else {
        return f32::NAN;
    };
    let Ok(mut kept) = spharm::ShVec::<f32, CAP>::from_slice(lmax, light) else {
        return f32::NAN;
    };
    let mut s = kept.irradiance(*n).unwrap_or(f32::NAN);
    s += kept.eval(*n).unwrap_or(f32::NAN);
    if let Ok(turned) = kept.rotate(rot) {
        s += turned.first().copied().unwrap_or(0.0);
    }
    if kept.convolve(kernel).is_ok() && kept.window(kernel).is_ok() {
        s += kept.first().copied().unwrap_or(0.0);
    }
    if kept.extend_to(8).is_ok() {
        s += kept.irradiance(*n).unwrap_or(f32::NAN);
    }
    kept.truncate_to(2);
    s + kept.irradiance(*n).unwrap_or(f32::NAN)
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}
