// The typed exports for the engine formats, the axis changes, the accumulator and the
// truncation-error bounds, in the form of table/common.rs. Read by `include!` from
// ffi/tests/formats.rs and from fuzz_targets/formats.rs, each with its own `ffi_ext!`.
ffi_ext!(FormatsFfi {
    c_to_unity(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_to_unity_f64, spharm_to_unity_f32;
    c_from_unity(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_from_unity_f64, spharm_from_unity_f32;
    c_to_unity_shader(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_to_unity_shader_f64, spharm_to_unity_shader_f32;
    c_from_unity_shader(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_from_unity_shader_f64, spharm_from_unity_shader_f32;
    c_to_threejs(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_to_threejs_f64, spharm_to_threejs_f32;
    c_from_threejs(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_from_threejs_f64, spharm_from_threejs_f32;
    c_to_filament(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_to_filament_f64, spharm_to_filament_f32;
    c_from_filament(input: *const Self, in_len: usize, out: *mut Self, out_len: usize)
        => spharm_from_filament_f64, spharm_from_filament_f32;
    c_remap_axes(lmax: u32, map: *const i32, input: *const Self, out: *mut Self, len: usize)
        => spharm_remap_axes_f64, spharm_remap_axes_f32;
    c_z_up_to_y_up(lmax: u32, input: *const Self, out: *mut Self, len: usize)
        => spharm_z_up_to_y_up_f64, spharm_z_up_to_y_up_f32;
    c_y_up_to_z_up(lmax: u32, input: *const Self, out: *mut Self, len: usize)
        => spharm_y_up_to_z_up_f64, spharm_y_up_to_z_up_f32;
    c_accumulate(lmax: u32, dir: *const Self, value: *const Self, channels: usize, weight: Self,
        acc: *mut f64, acc_len: usize)
        => spharm_accumulate_f64, spharm_accumulate_f32;
    c_accumulate_finish(lmax: u32, channels: usize, normalization: i32, acc: *const f64,
        acc_len: usize, out: *mut Self, out_len: usize)
        => spharm_accumulate_finish_f64, spharm_accumulate_finish_f32;
    c_irradiance_rms_error(lmax: u32, light: *const Self, light_len: usize, band_limit: u32,
        out: *mut Self)
        => spharm_irradiance_rms_error_f64, spharm_irradiance_rms_error_f32;
    c_radiance_rms_error(lmax: u32, coeffs: *const Self, len: usize, band_limit: u32,
        out: *mut Self)
        => spharm_radiance_rms_error_f64, spharm_radiance_rms_error_f32;
    c_irradiance_error_bound(lmax: u32, light: *const Self, light_len: usize, band_limit: u32,
        out: *mut Self)
        => spharm_irradiance_error_bound_f64, spharm_irradiance_error_bound_f32;
    c_irradiance_bands_for_tolerance(lmax: u32, light: *const Self, light_len: usize,
        channels: usize, tolerance: Self, relative: u32, pointwise: u32, out_band_limit: *mut u32)
        => spharm_irradiance_bands_for_tolerance_f64, spharm_irradiance_bands_for_tolerance_f32;
});
