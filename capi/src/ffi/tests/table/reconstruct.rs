// The typed exports for the gradients and the reconstructions, in the form of
// table/common.rs. Read by `include!` from ffi/tests/reconstruct.rs and from
// fuzz_targets/reconstruct.rs, each with its own `ffi_ext!`.
ffi_ext!(Reconstruct {
    c_eval_gradient(lmax: u32, dir: *const Self, out: *mut Self, out_len: usize,
        grad: *mut Self, grad_len: usize)
        => spharm_eval_gradient_f64, spharm_eval_gradient_f32;
    c_eval_l2_gradient(dir: *const Self, out: *mut Self, grad: *mut Self)
        => spharm_eval_l2_gradient_f64, spharm_eval_l2_gradient_f32;
    c_solid_gradient(lmax: u32, dir: *const Self, out: *mut Self, out_len: usize,
        grad: *mut Self, grad_len: usize)
        => spharm_solid_gradient_f64, spharm_solid_gradient_f32;
    c_minimum(lmax: u32, coeffs: *const Self, coeffs_len: usize, out_value: *mut Self,
        out_dir: *mut Self)
        => spharm_minimum_f64, spharm_minimum_f32;
    c_maximum(lmax: u32, coeffs: *const Self, coeffs_len: usize, out_value: *mut Self,
        out_dir: *mut Self)
        => spharm_maximum_f64, spharm_maximum_f32;
    c_non_negative_window(lmax: u32, coeffs: *const Self, coeffs_len: usize, floor: Self,
        window: *mut Self, window_len: usize, out_delta: *mut Self)
        => spharm_non_negative_window_f64, spharm_non_negative_window_f32;
    c_geomerics_irradiance(l1: *const Self, n: *const Self, out: *mut Self)
        => spharm_geomerics_irradiance_f64, spharm_geomerics_irradiance_f32;
    c_geomerics_radiance(l1: *const Self, dir: *const Self, out: *mut Self)
        => spharm_geomerics_radiance_f64, spharm_geomerics_radiance_f32;
    c_zh3_fit(light: *const Self, out_l1: *mut Self, out_zonal: *mut Self, out_axis: *mut Self)
        => spharm_zh3_fit_f64, spharm_zh3_fit_f32;
    c_zh3_fit_rgb(light: *const Self, weights: *const Self, out_l1: *mut Self,
        out_zonal: *mut Self, out_axis: *mut Self)
        => spharm_zh3_fit_rgb_f64, spharm_zh3_fit_rgb_f32;
    c_zh3_eval(l1: *const Self, zonal: Self, axis: *const Self, dir: *const Self, out: *mut Self)
        => spharm_zh3_eval_f64, spharm_zh3_eval_f32;
    c_zh3_irradiance(l1: *const Self, zonal: Self, axis: *const Self, n: *const Self,
        out: *mut Self)
        => spharm_zh3_irradiance_f64, spharm_zh3_irradiance_f32;
    c_dominant_light(lmax: u32, light: *const Self, light_len: usize, weights: *const Self,
        out_dir: *mut Self, out_rgb: *mut Self)
        => spharm_dominant_light_f64, spharm_dominant_light_f32;
});
