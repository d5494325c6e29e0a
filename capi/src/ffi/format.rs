//! Engine formats and shader packings of l <= 2 RGB lighting (`spharm::format`).
//!
//! Exports `spharm_to_*` / `spharm_from_*` for `unity` (SphericalHarmonicsL2),
//! `unity_shader` (the seven unity_SH* constants), `threejs` (SphericalHarmonics3) and
//! `filament` (pre-scaled irradiance), and the shader packings `spharm_pack_vec4x7_*` and
//! `spharm_pack_mat4x3_*`. spharm's side is planar R[9] G[9] B[9] lighting coefficients in
//! its basis and right-handed z-up frame.

use super::raw::*;
use super::status::*;
use spharm::Real;

/// Reads `M` values from `input` (at least `M` of `input_len`), converts them with `f`, and
/// writes the `N` results to `out` (at least `N` of `out_len`). The result is complete before
/// the first write, so `input` and `out` may overlap.
unsafe fn convert_impl<T: Real, const M: usize, const N: usize>(
    input: *const T,
    input_len: usize,
    out: *mut T,
    out_len: usize,
    f: impl FnOnce(&[T; M]) -> Result<[T; N], spharm::Error>,
) -> Status {
    // SAFETY (all unsafe calls below): the pointer contracts are the export's # Safety.
    in_ptr(input, input_len)?;
    let out = out_ptr(out, out_len)?;
    check_len(M, input_len)?;
    check_len(N, out.len())?;
    // Finite inputs whose conversion does not fit are the core's Error::Overflow. The view
    // of the input ends here, before out is written.
    let v = to_status(f(unsafe { in_ref::<T, M>(input)? }))?;
    unsafe { out.put(&v) }
}

/// spharm::format::from_unity_shader of 28 shader constants (SHC.w, which may be anything,
/// is not read).
fn from_shader<T: Real>(p: &[T; 28]) -> Result<[T; 27], spharm::Error> {
    spharm::format::from_unity_shader(&vec4x7(p))
}

/// spharm::format::to_unity_shader as 28 consecutive values.
fn to_shader<T: Real>(l: &[T; 27]) -> Result<[T; 28], spharm::Error> {
    spharm::format::to_unity_shader(l).map(flatten::<_, 4, 7, 28>)
}

/// `[T; 28]` as seven `[T; 4]`.
fn vec4x7<T: Real>(p: &[T; 28]) -> [[T; 4]; 7] {
    core::array::from_fn(|i| core::array::from_fn(|j| p[4 * i + j]))
}

/// spharm::format::pack_vec4x7 of the 27 values at `light`, written as 28 consecutive
/// values (complete before the first write, so the two may overlap).
unsafe fn pack_vec4x7_impl<T: Real>(light: *const T, out: *mut T) -> Status {
    // SAFETY (both): the pointer contracts are the export's # Safety.
    let packed = spharm::format::pack_vec4x7(unsafe { in_ref::<T, 27>(light)? });
    unsafe { out_ptr(out, 28)?.put_iter(28, packed.iter().flatten()) }
}

/// spharm::format::pack_mat4x3 as 48 consecutive values (three row-major 4x4 matrices).
unsafe fn pack_mat4x3_impl<T: Real>(light: *const T, out: *mut T) -> Status {
    // SAFETY (both): the pointer contracts are the export's # Safety.
    let packed = spharm::format::pack_mat4x3(unsafe { in_ref::<T, 27>(light)? });
    unsafe { out_ptr(out, 48)?.put_iter(48, packed.iter().flatten().flatten()) }
}

// ---------------------------------------------------------------------------------------
// Exports. Docs below are for C readers: cbindgen copies them into include/spharm.h.
// ---------------------------------------------------------------------------------------

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts l <= 2 RGB lighting (planar R[9] G[9] B[9], spharm's basis, right-handed z
/// up; input_len >= 27) to the 27 floats of Unity's SphericalHarmonicsL2, sh[rgb, k] at
/// 9 rgb + k (out_len >= 27): the lighting in Unity's left-handed y-up axes
/// (x, y, z) -> (x, z, y), times N_k A_hat_l / pi (the basis polynomial constant and the
/// Lambert factor), so that Unity's ShadeSH9 returns irradiance / pi. Errors:
/// SPHARM_ERR_BUFFER_TOO_SMALL, SPHARM_ERR_NON_FINITE, SPHARM_ERR_OVERFLOW when finite
/// values convert to ones that do not fit (or exceed a tenth of the largest finite value,
/// the bound of the axis change, a rotation); out untouched on error.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_unity_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f64, 27, 27>(input, input_len, out, out_len, spharm::format::to_unity)
    })
}

/// As spharm_to_unity_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_unity_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f32, 27, 27>(input, input_len, out, out_len, spharm::format::to_unity)
    })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts Unity's SphericalHarmonicsL2 (27 values sh[rgb, k] at 9 rgb + k) back to
/// planar l <= 2 RGB lighting in spharm's basis and right-handed z-up frame: the inverse
/// of spharm_to_unity_f64. Errors as spharm_to_unity_f64.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_unity_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f64, 27, 27>(input, input_len, out, out_len, spharm::format::from_unity)
    })
}

/// As spharm_from_unity_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_unity_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f32, 27, 27>(input, input_len, out, out_len, spharm::format::from_unity)
    })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts l <= 2 RGB lighting (planar R[9] G[9] B[9], spharm's basis, right-handed z
/// up; input_len >= 27) to Unity's seven shader constants unity_SHAr, SHAg, SHAb, SHBr,
/// SHBg, SHBb, SHC (28 values, out_len >= 28) as ShadeSH9 consumes them:
/// SHA_c = (sh3, sh1, sh2, sh0 - sh6), SHB_c = (sh4, sh5, 3 sh6, sh7),
/// SHC = (sh8_r, sh8_g, sh8_b, 1) with sh = spharm_to_unity_f64's result; ShadeSH9 at a
/// unit normal in Unity's axes returns irradiance / pi. The layout of
/// spharm_pack_vec4x7_f64 (which returns irradiance and writes SHC.w = 0). Errors as
/// spharm_to_unity_f64.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_unity_shader_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { convert_impl::<f64, 27, 28>(input, input_len, out, out_len, to_shader) })
}

/// As spharm_to_unity_shader_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_unity_shader_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { convert_impl::<f32, 27, 28>(input, input_len, out, out_len, to_shader) })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts Unity's seven shader constants (28 values, as spharm_to_unity_shader_f64
/// writes them; SHC.w is ignored) back to planar l <= 2 RGB lighting in spharm's basis
/// and right-handed z-up frame (out_len >= 27). Errors as spharm_to_unity_f64.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_unity_shader_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { convert_impl::<f64, 28, 27>(input, input_len, out, out_len, from_shader) })
}

/// As spharm_from_unity_shader_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_unity_shader_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe { convert_impl::<f32, 28, 27>(input, input_len, out, out_len, from_shader) })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts l <= 2 RGB lighting (planar R[9] G[9] B[9], spharm's basis, right-handed z
/// up; input_len >= 27) to three.js' SphericalHarmonics3 in toArray() order (27 values,
/// coefficients[k].rgb at 3 k + rgb, interleaved): the lighting in three.js'
/// right-handed y-up axes (x, y, z) -> (x, z, -y), same basis; getAt returns radiance,
/// getIrradianceAt irradiance. Errors as spharm_to_unity_f64.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_threejs_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f64, 27, 27>(input, input_len, out, out_len, spharm::format::to_threejs)
    })
}

/// As spharm_to_threejs_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_threejs_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f32, 27, 27>(input, input_len, out, out_len, spharm::format::to_threejs)
    })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts three.js' SphericalHarmonics3 (27 values in toArray() order) back to planar
/// l <= 2 RGB lighting in spharm's basis and right-handed z-up frame: the inverse of
/// spharm_to_threejs_f64. Errors as spharm_to_unity_f64.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_threejs_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f64, 27, 27>(input, input_len, out, out_len, spharm::format::from_threejs)
    })
}

/// As spharm_from_threejs_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_threejs_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f32, 27, 27>(input, input_len, out, out_len, spharm::format::from_threejs)
    })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts l <= 2 RGB lighting (planar R[9] G[9] B[9], spharm's basis, right-handed z
/// up; input_len >= 27) to Filament's pre-scaled irradiance coefficients (cmgen
/// --sh-shader, IndirectLight::Builder::irradiance(3, sh); 27 values, sh[k].rgb at
/// 3 k + rgb): the lighting in Filament's right-handed y-up axes (x, y, z) -> (x, z, -y)
/// times N_k A_hat_l / pi, so that Filament's shader returns max(irradiance / pi, 0).
/// Errors as spharm_to_unity_f64.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_filament_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f64, 27, 27>(input, input_len, out, out_len, spharm::format::to_filament)
    })
}

/// As spharm_to_filament_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_to_filament_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f32, 27, 27>(input, input_len, out, out_len, spharm::format::to_filament)
    })
}

/// Overlap: input and out may be the same buffer (in place) or overlap in any way (input is
/// read first).
/// Converts Filament's pre-scaled irradiance coefficients (27 values, sh[k].rgb at
/// 3 k + rgb) back to planar l <= 2 RGB lighting in spharm's basis and right-handed z-up
/// frame: the inverse of spharm_to_filament_f64. Errors as spharm_to_unity_f64.
///
/// # Safety
/// input must point to input_len readable doubles, out to out_len writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_filament_f64(
    input: *const f64,
    input_len: usize,
    out: *mut f64,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f64, 27, 27>(
            input,
            input_len,
            out,
            out_len,
            spharm::format::from_filament,
        )
    })
}

/// As spharm_from_filament_f64, in single precision.
///
/// # Safety
/// input must point to input_len readable floats, out to out_len writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_from_filament_f32(
    input: *const f32,
    input_len: usize,
    out: *mut f32,
    out_len: usize,
) -> i32 {
    guard(|| unsafe {
        convert_impl::<f32, 27, 27>(
            input,
            input_len,
            out,
            out_len,
            spharm::format::from_filament,
        )
    })
}

/// Overlap: light and out may overlap in any way (light is read first).
/// Packs l <= 2 RGB lighting (planar R[9] G[9] B[9], lighting coefficients L_{l,m}) into
/// the 7 x vec4 shader constants cAr, cAg, cAb, cBr, cBg, cBb, cC (28 doubles, in that
/// order), with which a shader computes irradiance
/// E_c = dot(cA_c, (n, 1)) + dot(cB_c, (n.x n.y, n.y n.z, n.z n.z, n.z n.x)) + cC[c] (n.x^2 - n.y^2)
/// at a unit normal n (examples/shaders/sh9_irradiance.glsl and .hlsl). No value checks:
/// NaN/Inf in give NaN/Inf out, and so may coefficients above 1e300 (1e36 for _f32) in
/// magnitude, whose scaled sums can overflow to Inf; the status is still SPHARM_OK.
///
/// # Safety
/// light must point to 27 readable doubles, out to 28 writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_pack_vec4x7_f64(light: *const f64, out: *mut f64) -> i32 {
    guard(|| unsafe { pack_vec4x7_impl(light, out) })
}

/// As spharm_pack_vec4x7_f64, in single precision.
///
/// # Safety
/// light must point to 27 readable floats, out to 28 writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_pack_vec4x7_f32(light: *const f32, out: *mut f32) -> i32 {
    guard(|| unsafe { pack_vec4x7_impl(light, out) })
}

/// Overlap: light and out may overlap in any way (light is read first).
/// Packs l <= 2 RGB lighting (planar R[9] G[9] B[9]) into Ramamoorthi & Hanrahan's three
/// symmetric 4x4 matrices M_r, M_g, M_b (48 doubles, each row-major), with which
/// E_c = n_h^T M_c n_h for n_h = (x, y, z, 1) and a unit normal (the 3 x mat4 layout of
/// examples/shaders). No value checks: as spharm_pack_vec4x7_f64, NaN/Inf in give NaN/Inf
/// out, and so may coefficients above 1e300 (1e36 for _f32) in magnitude.
///
/// # Safety
/// light must point to 27 readable doubles, out to 48 writable doubles.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_pack_mat4x3_f64(light: *const f64, out: *mut f64) -> i32 {
    guard(|| unsafe { pack_mat4x3_impl(light, out) })
}

/// As spharm_pack_mat4x3_f64, in single precision.
///
/// # Safety
/// light must point to 27 readable floats, out to 48 writable floats.
#[unsafe(no_mangle)]
#[cfg_attr(feature = "no-panic-check", no_panic::no_panic)]
pub unsafe extern "C" fn spharm_pack_mat4x3_f32(light: *const f32, out: *mut f32) -> i32 {
    guard(|| unsafe { pack_mat4x3_impl(light, out) })
}
