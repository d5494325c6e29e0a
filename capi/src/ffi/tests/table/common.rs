// The typed exports of include/spharm.h, one entry per pair of f64 and f32 functions: the
// method name, its arguments (`Self` is the element type) and the two symbols. Read by
// `include!` from the C ABI's unit tests (ffi/tests/mod.rs) and from the fuzz targets
// (fuzz_targets/common), each of which defines its own `ffi!` macro that turns the table
// into a trait implemented for `f64` and `f32`.
ffi! {
    c_eval(lmax: u32, dir: *const Self, out: *mut Self, out_len: usize)
        => spharm_eval_f64, spharm_eval_f32;
    c_eval_batch(lmax: u32, dirs: *const Self, count: usize, out: *mut Self, out_len: usize)
        => spharm_eval_batch_f64, spharm_eval_batch_f32;
    c_legendre(l: u32, m: i32, x: Self, out: *mut Self)
        => spharm_legendre_f64, spharm_legendre_f32;
    c_legendre_norm(l: u32, m: i32, x: Self, out: *mut Self)
        => spharm_legendre_norm_f64, spharm_legendre_norm_f32;
    c_complex(l: u32, m: i32, theta: Self, phi: Self, re: *mut Self, im: *mut Self)
        => spharm_complex_f64, spharm_complex_f32;
    c_lambert(l: u32, out: *mut Self) => spharm_lambert_f64, spharm_lambert_f32;
    c_irradiance(lmax: u32, light: *const Self, light_len: usize, normal: *const Self, out: *mut Self)
        => spharm_irradiance_f64, spharm_irradiance_f32;
    c_project_directional(lmax: u32, dir: *const Self, intensity: Self, coeffs: *mut Self, len: usize)
        => spharm_project_directional_f64, spharm_project_directional_f32;
    c_zonal_coeffs(lmax: u32, k: Kernel<Self>, ctx: *mut c_void, out: *mut Self, out_len: usize)
        => spharm_zonal_coeffs_f64, spharm_zonal_coeffs_f32;
    c_convolve(lmax: u32, coeffs: *mut Self, len: usize, kernel: *const Self, kernel_len: usize)
        => spharm_convolve_f64, spharm_convolve_f32;
    c_project_equirect(lmax: u32, width: u32, height: u32, pixels: *const Self, channels: usize,
        out: *mut Self, out_len: usize)
        => spharm_project_equirect_f64, spharm_project_equirect_f32;
    c_eval_l2(dir: *const Self, out: *mut Self) => spharm_eval_l2_f64, spharm_eval_l2_f32;
    c_eval_l2_batch(dirs: *const Self, count: usize, out: *mut Self, out_len: usize)
        => spharm_eval_l2_batch_f64, spharm_eval_l2_batch_f32;
    c_eval_l2_soa(x: *const Self, y: *const Self, z: *const Self, count: usize, out: *mut Self,
        out_len: usize)
        => spharm_eval_l2_soa_f64, spharm_eval_l2_soa_f32;
    c_irradiance_l2_rgb(light: *const Self, normal: *const Self, out_rgb: *mut Self)
        => spharm_irradiance_l2_rgb_f64, spharm_irradiance_l2_rgb_f32;
    c_irradiance_l2_rgb_batch(light: *const Self, normals: *const Self, count: usize,
        out: *mut Self, out_len: usize)
        => spharm_irradiance_l2_rgb_batch_f64, spharm_irradiance_l2_rgb_batch_f32;
    c_project_cone(lmax: u32, dir: *const Self, angle: Self, radiance: Self, coeffs: *mut Self,
        len: usize)
        => spharm_project_cone_f64, spharm_project_cone_f32;
    c_project_sphere_light(lmax: u32, dir: *const Self, radius: Self, distance: Self,
        radiance: Self, coeffs: *mut Self, len: usize)
        => spharm_project_sphere_light_f64, spharm_project_sphere_light_f32;
    c_project_ambient(lmax: u32, radiance: Self, coeffs: *mut Self, len: usize)
        => spharm_project_ambient_f64, spharm_project_ambient_f32;
    c_project_hemisphere(lmax: u32, up: *const Self, sky: Self, ground: Self, coeffs: *mut Self,
        len: usize)
        => spharm_project_hemisphere_f64, spharm_project_hemisphere_f32;
    c_project_fn(lmax: u32, nodes: u32, f: DirFn<Self>, ctx: *mut c_void, out: *mut Self,
        out_len: usize)
        => spharm_project_fn_f64, spharm_project_fn_f32;
    c_project_samples(lmax: u32, dirs: *const Self, values: *const Self, weights: *const Self,
        count: usize, out: *mut Self, out_len: usize)
        => spharm_project_samples_f64, spharm_project_samples_f32;
    c_project_cubemap(lmax: u32, size: u32, faces: *const Self, channels: usize, out: *mut Self,
        out_len: usize)
        => spharm_project_cubemap_f64, spharm_project_cubemap_f32;
    c_irradiance_batch(lmax: u32, light: *const Self, light_len: usize, normals: *const Self,
        count: usize, out: *mut Self, out_len: usize)
        => spharm_irradiance_batch_f64, spharm_irradiance_batch_f32;
    c_lambert_exit_radiance(albedo: Self, irradiance: Self, out: *mut Self)
        => spharm_lambert_exit_radiance_f64, spharm_lambert_exit_radiance_f32;
    c_dot(lmax: u32, a: *const Self, a_len: usize, b: *const Self, b_len: usize, out: *mut Self)
        => spharm_dot_f64, spharm_dot_f32;
    c_add(lmax: u32, a: *mut Self, a_len: usize, b: *const Self, b_len: usize)
        => spharm_add_f64, spharm_add_f32;
    c_scale(lmax: u32, a: *mut Self, a_len: usize, s: Self) => spharm_scale_f64, spharm_scale_f32;
    c_lerp(lmax: u32, a: *mut Self, a_len: usize, b: *const Self, b_len: usize, t: Self)
        => spharm_lerp_f64, spharm_lerp_f32;
    c_pack_vec4x7(light: *const Self, out: *mut Self)
        => spharm_pack_vec4x7_f64, spharm_pack_vec4x7_f32;
    c_pack_mat4x3(light: *const Self, out: *mut Self)
        => spharm_pack_mat4x3_f64, spharm_pack_mat4x3_f32;
    c_rotate(lmax: u32, rot: *const Self, input: *const Self, out: *mut Self, len: usize)
        => spharm_rotate_f64, spharm_rotate_f32;
    c_rotate_z(lmax: u32, angle: Self, input: *const Self, out: *mut Self, len: usize)
        => spharm_rotate_z_f64, spharm_rotate_z_f32;
    c_to_condon_shortley(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_to_condon_shortley_f64, spharm_to_condon_shortley_f32;
    c_from_condon_shortley(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_from_condon_shortley_f64, spharm_from_condon_shortley_f32;
    c_to_four_pi(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_to_four_pi_f64, spharm_to_four_pi_f32;
    c_from_four_pi(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_from_four_pi_f64, spharm_from_four_pi_f32;
    c_to_schmidt(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_to_schmidt_f64, spharm_to_schmidt_f32;
    c_from_schmidt(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_from_schmidt_f64, spharm_from_schmidt_f32;
    c_to_unnormalized(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_to_unnormalized_f64, spharm_to_unnormalized_f32;
    c_from_unnormalized(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_from_unnormalized_f64, spharm_from_unnormalized_f32;
    c_to_sn3d(lmax: u32, coeffs: *mut Self, len: usize) => spharm_to_sn3d_f64, spharm_to_sn3d_f32;
    c_from_sn3d(lmax: u32, coeffs: *mut Self, len: usize)
        => spharm_from_sn3d_f64, spharm_from_sn3d_f32;
    c_to_n3d(lmax: u32, coeffs: *mut Self, len: usize) => spharm_to_n3d_f64, spharm_to_n3d_f32;
    c_from_n3d(lmax: u32, coeffs: *mut Self, len: usize) => spharm_from_n3d_f64, spharm_from_n3d_f32;
    c_hann_window(lmax: u32, cutoff: u32, out: *mut Self, out_len: usize)
        => spharm_hann_window_f64, spharm_hann_window_f32;
    c_lanczos_window(lmax: u32, cutoff: u32, out: *mut Self, out_len: usize)
        => spharm_lanczos_window_f64, spharm_lanczos_window_f32;
    c_cesaro_window(lmax: u32, cutoff: u32, delta: Self, out: *mut Self, out_len: usize)
        => spharm_cesaro_window_f64, spharm_cesaro_window_f32;
    c_non_negative_delta_window(lmax: u32, out: *mut Self, out_len: usize)
        => spharm_non_negative_delta_window_f64, spharm_non_negative_delta_window_f32;
    c_apply_window(lmax: u32, coeffs: *mut Self, len: usize, window: *const Self, window_len: usize)
        => spharm_apply_window_f64, spharm_apply_window_f32;
    c_multiply(lmax_a: u32, a: *const Self, a_len: usize, lmax_b: u32, b: *const Self,
        b_len: usize, lmax_out: u32, out: *mut Self, out_len: usize)
        => spharm_multiply_f64, spharm_multiply_f32;
    c_multiply_l2(a: *const Self, a_len: usize, b: *const Self, b_len: usize, out: *mut Self,
        out_len: usize)
        => spharm_multiply_l2_f64, spharm_multiply_l2_f32;
    c_multiply_matrix(lmax: u32, lmax_b: u32, b: *const Self, b_len: usize, out: *mut Self,
        out_len: usize)
        => spharm_multiply_matrix_f64, spharm_multiply_matrix_f32;
}
