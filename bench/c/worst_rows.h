/* The rows of bench/c/worst.c for one float type: included twice, with
 *   T = double, SFX = f64   and   T = float, SFX = f32.
 * Every export of include/spharm.h that has an _f32/_f64 pair has one body per size here;
 * each body makes one call on the prepared inputs and checks its status. */

#define CAT3(a, b, c) a##b##c
#define XCAT3(a, b, c) CAT3(a, b, c)
#define F(name) XCAT3(spharm_, name, XCAT3(_, SFX, ))
#define B(name) XCAT3(body_, name, XCAT3(_, SFX, ))
#define V(name) XCAT3(name, _, SFX)

/* Inputs and outputs of this type (allocated and filled by V(setup)). */
static T *V(dirs), *V(xs), *V(ys), *V(zs), *V(vals), *V(wts), *V(coef), *V(coef2), *V(out),
    *V(grad), *V(img), *V(cube), *V(rgb27), *V(win), *V(delta_light);
static T V(dir1)[3];

static T V(fn_cb)(const T *d, void *ctx) {
    (void)ctx;
    return (T)(1.0 + d[0] * d[1] + d[2] * d[2] * d[2]);
}
static T V(zonal_cb)(T x, void *ctx) {
    (void)ctx;
    return (T)(x > 0 ? x : 0);
}

static void V(setup)(void) {
    size_t nd = NDIRS, big = 6u * 1024u * 1024u; /* the largest output: eval_batch */
    V(dirs) = xalloc(3 * nd * sizeof(T));
    V(xs) = xalloc(nd * sizeof(T));
    V(ys) = xalloc(nd * sizeof(T));
    V(zs) = xalloc(nd * sizeof(T));
    V(vals) = xalloc(nd * sizeof(T));
    V(wts) = xalloc(nd * sizeof(T));
    V(coef) = xalloc(3 * NCOEF(MAXL) * sizeof(T));
    V(coef2) = xalloc(3 * NCOEF(MAXL) * sizeof(T));
    V(out) = xalloc(big * sizeof(T));
    V(grad) = xalloc(3 * NCOEF(MAXL) * sizeof(T));
    V(img) = xalloc((size_t)EQ_W * EQ_H * 3 * sizeof(T));
    V(cube) = xalloc((size_t)6 * CUBE * CUBE * 3 * sizeof(T));
    V(rgb27) = xalloc(27 * sizeof(T));
    V(win) = xalloc((MAXL + 1) * sizeof(T));
    V(delta_light) = xalloc(NCOEF(MAXL) * sizeof(T));
    for (size_t i = 0; i < nd; i++) {
        double d[3];
        unit_dir(d);
        for (int a = 0; a < 3; a++) V(dirs)[3 * i + a] = (T)d[a];
        V(xs)[i] = (T)d[0];
        V(ys)[i] = (T)d[1];
        V(zs)[i] = (T)d[2];
        V(vals)[i] = (T)(0.5 + rnd());
        V(wts)[i] = (T)(4.0 * 3.141592653589793 / (double)nd);
    }
    /* Lighting-like coefficients: a decaying spectrum with every band non-zero. */
    for (size_t c = 0; c < 3; c++)
        for (int l = 0; l <= MAXL; l++)
            for (int m = -l; m <= l; m++) {
                size_t k = (size_t)(l * l + l + m);
                V(coef)[c * NCOEF(MAXL) + k] = (T)((rnd() - 0.5) / (1.0 + l));
                V(coef2)[c * NCOEF(MAXL) + k] = (T)((rnd() - 0.5) / (1.0 + l));
            }
    V(coef)[0] = (T)3.0;
    for (size_t i = 0; i < (size_t)EQ_W * EQ_H * 3; i++) V(img)[i] = (T)(rnd() * 2.0);
    for (size_t i = 0; i < (size_t)6 * CUBE * CUBE * 3; i++) V(cube)[i] = (T)(rnd() * 2.0);
    for (int i = 0; i < 27; i++) V(rgb27)[i] = (T)(rnd() - 0.3);
    V(dir1)[0] = (T)0.48;
    V(dir1)[1] = (T)-0.6;
    V(dir1)[2] = (T)0.64;
    /* A delta light from +z at lmax 64: rings below zero (the non-negative window's case). */
    T z[3] = {0, 0, 1};
    memset(V(delta_light), 0, NCOEF(MAXL) * sizeof(T));
    check(F(project_directional)(MAXL, z, 1, V(delta_light), NCOEF(MAXL)), "setup");
}

/* The band limit of the current body (set by the row), and the output length. */
#define L_ (cur_lmax)
#define N_ (NCOEF(cur_lmax))
#define OUTN ((size_t)6u * 1024u * 1024u)

static void B(eval)(void) { check(F(eval)(L_, V(dir1), V(out), N_), "eval"); }
static void B(eval_batch)(void) {
    check(F(eval_batch)(L_, V(dirs), cur_count, V(out), OUTN), "eval_batch");
}
static void B(eval_l2)(void) { check(F(eval_l2)(V(dir1), V(out)), "eval_l2"); }
static void B(eval_l2_batch)(void) {
    check(F(eval_l2_batch)(V(dirs), cur_count, V(out), OUTN), "eval_l2_batch");
}
static void B(eval_l2_soa)(void) {
    check(F(eval_l2_soa)(V(xs), V(ys), V(zs), cur_count, V(out), OUTN), "eval_l2_soa");
}
static void B(eval_gradient)(void) {
    check(F(eval_gradient)(L_, V(dir1), V(out), N_, V(grad), 3 * N_), "eval_gradient");
}
static void B(eval_l2_gradient)(void) {
    check(F(eval_l2_gradient)(V(dir1), V(out), V(grad)), "eval_l2_gradient");
}
static void B(solid_gradient)(void) {
    check(F(solid_gradient)(L_, V(dir1), V(out), N_, V(grad), 3 * N_), "solid_gradient");
}
static void B(legendre)(void) {
    check(F(legendre)(L_, 1, (T)0.3, V(out)), "legendre");
}
static void B(legendre_norm)(void) {
    check(F(legendre_norm)(L_, (int32_t)(L_ / 2), (T)0.3, V(out)), "legendre_norm");
}
static void B(complex)(void) {
    check(F(complex)(L_, (int32_t)(L_ / 2), (T)1.1, (T)0.7, V(out), V(out) + 1), "complex");
}
static void B(dot)(void) { check(F(dot)(L_, V(coef), N_, V(coef2), N_, V(out)), "dot"); }
static void B(add)(void) { check(F(add)(L_, V(out), N_, V(coef2), N_), "add"); }
static void B(scale)(void) { check(F(scale)(L_, V(out), N_, (T)0.999), "scale"); }
static void B(lerp)(void) { check(F(lerp)(L_, V(out), N_, V(coef2), N_, (T)0.5), "lerp"); }
static void B(project_directional)(void) {
    check(F(project_directional)(L_, V(dir1), 1, V(out), N_), "project_directional");
}
static void B(project_cone)(void) {
    check(F(project_cone)(L_, V(dir1), (T)0.4, 1, V(out), N_), "project_cone");
}
static void B(project_sphere_light)(void) {
    check(F(project_sphere_light)(L_, V(dir1), (T)0.5, (T)2, 1, V(out), N_),
          "project_sphere_light");
}
static void B(project_hemisphere)(void) {
    check(F(project_hemisphere)(L_, V(dir1), 1, (T)0.2, V(out), N_), "project_hemisphere");
}
static void B(project_ambient)(void) {
    check(F(project_ambient)(L_, 1, V(out), N_), "project_ambient");
}
static void B(project_fn)(void) {
    check(F(project_fn)(L_, cur_nodes, V(fn_cb), NULL, V(out), N_), "project_fn");
}
static void B(project_samples)(void) {
    check(F(project_samples)(L_, V(dirs), V(vals), V(wts), cur_count, V(out), N_),
          "project_samples");
}
static void B(project_equirect)(void) {
    check(F(project_equirect)(L_, EQ_W, EQ_H, V(img), 3, V(out), 3 * N_), "project_equirect");
}
static void B(project_cubemap)(void) {
    check(F(project_cubemap)(L_, CUBE, V(cube), 3, V(out), 3 * N_), "project_cubemap");
}
static void B(accumulate)(void) {
    check(F(accumulate)(L_, V(dir1), V(rgb27), 3, (T)0.1, acc_state, 2 + 3 * N_),
          "accumulate");
}
static void B(accumulate_finish)(void) {
    check(F(accumulate_finish)(L_, 3, SPHARM_NORMALIZE_SUM, acc_state, 2 + 3 * N_,
                               V(out), 3 * N_),
          "accumulate_finish");
}
static void B(lambert)(void) { check(F(lambert)(L_, V(out)), "lambert"); }
static void B(irradiance)(void) {
    check(F(irradiance)(L_, V(coef), N_, V(dir1), V(out)), "irradiance");
}
static void B(irradiance_batch)(void) {
    check(F(irradiance_batch)(L_, V(coef), N_, V(dirs), cur_count, V(out), OUTN),
          "irradiance_batch");
}
static void B(irradiance_l2_rgb)(void) {
    check(F(irradiance_l2_rgb)(V(rgb27), V(dir1), V(out)), "irradiance_l2_rgb");
}
static void B(irradiance_l2_rgb_batch)(void) {
    check(F(irradiance_l2_rgb_batch)(V(rgb27), V(dirs), cur_count, V(out), OUTN),
          "irradiance_l2_rgb_batch");
}
static void B(zonal_coeffs)(void) {
    check(F(zonal_coeffs)(L_, V(zonal_cb), NULL, V(out), L_ + 1), "zonal_coeffs");
}
static void B(convolve)(void) {
    check(F(convolve)(L_, V(out), N_, V(win), L_ + 1), "convolve");
}
static void B(lambert_exit_radiance)(void) {
    check(F(lambert_exit_radiance)((T)0.5, (T)2, V(out)), "lambert_exit_radiance");
}
static void B(irradiance_rms_error)(void) {
    check(F(irradiance_rms_error)(L_, V(coef), N_, 2, V(out)), "irradiance_rms_error");
}
static void B(radiance_rms_error)(void) {
    check(F(radiance_rms_error)(L_, V(coef), N_, 2, V(out)), "radiance_rms_error");
}
static void B(irradiance_error_bound)(void) {
    check(F(irradiance_error_bound)(L_, V(coef), N_, 2, V(out)), "irradiance_error_bound");
}
static void B(irradiance_bands_for_tolerance)(void) {
    uint32_t band;
    check(F(irradiance_bands_for_tolerance)(L_, V(coef), 3 * N_, 3, (T)1e-4, 1, 1, &band),
          "irradiance_bands_for_tolerance");
}
static void B(rotate)(void) {
    T rot[9];
    for (int i = 0; i < 9; i++) rot[i] = (T)rot_d[i];
    check(F(rotate)(L_, rot, V(coef), V(out), N_), "rotate");
}
static void B(rotate_z)(void) { check(F(rotate_z)(L_, (T)0.7, V(coef), V(out), N_), "rotate_z"); }
static void B(remap_axes)(void) {
    static const int32_t map[3] = {2, 3, 1};
    check(F(remap_axes)(L_, map, V(coef), V(out), N_), "remap_axes");
}
static void B(z_up_to_y_up)(void) {
    check(F(z_up_to_y_up)(L_, V(coef), V(out), N_), "z_up_to_y_up");
}
static void B(y_up_to_z_up)(void) {
    check(F(y_up_to_z_up)(L_, V(coef), V(out), N_), "y_up_to_z_up");
}
/* The in-place conventions: to_X then from_X (two calls, the pair's time is halved). */
#define CONV(name)                                                                           \
    static void B(name)(void) {                                                              \
        check(F(XCAT3(to_, name, ))(L_, V(out), N_), "to_" #name);                           \
        check(F(XCAT3(from_, name, ))(L_, V(out), N_), "from_" #name);                       \
    }
CONV(condon_shortley)
CONV(four_pi)
CONV(schmidt)
CONV(unnormalized)
CONV(sn3d)
CONV(n3d)
#define FMT(name, n_out)                                                                     \
    static void B(XCAT3(to_, name, ))(void) {                                                \
        check(F(XCAT3(to_, name, ))(V(rgb27), 27, V(out), n_out), "to_" #name);              \
    }                                                                                        \
    static void B(XCAT3(from_, name, ))(void) {                                              \
        check(F(XCAT3(from_, name, ))(V(out) + 64, n_out, V(out), 27), "from_" #name);       \
    }
FMT(unity, 27)
FMT(unity_shader, 28)
FMT(threejs, 27)
FMT(filament, 27)
static void B(pack_vec4x7)(void) { check(F(pack_vec4x7)(V(rgb27), V(out)), "pack_vec4x7"); }
static void B(pack_mat4x3)(void) { check(F(pack_mat4x3)(V(rgb27), V(out)), "pack_mat4x3"); }
static void B(hann_window)(void) {
    check(F(hann_window)(L_, L_, V(win), L_ + 1), "hann_window");
}
static void B(lanczos_window)(void) {
    check(F(lanczos_window)(L_, L_, V(win), L_ + 1), "lanczos_window");
}
static void B(cesaro_window)(void) {
    check(F(cesaro_window)(L_, L_, (T)2, V(win), L_ + 1), "cesaro_window");
}
static void B(non_negative_delta_window)(void) {
    check(F(non_negative_delta_window)(L_, V(out), L_ + 1), "non_negative_delta_window");
}
static void B(apply_window)(void) {
    check(F(apply_window)(L_, V(out), N_, V(win), L_ + 1), "apply_window");
}
static void B(non_negative_window)(void) {
    T delta;
    check(F(non_negative_window)(L_, V(delta_light), N_, 0, V(out), L_ + 1, &delta),
          "non_negative_window");
}
static void B(multiply)(void) {
    check(F(multiply)(L_ / 2, V(coef), NCOEF(L_ / 2), L_ / 2, V(coef2), NCOEF(L_ / 2), L_,
                      V(out), N_),
          "multiply");
}
static void B(multiply_l2)(void) {
    check(F(multiply_l2)(V(coef), 9, V(coef2), 9, V(out), 9), "multiply_l2");
}
static void B(multiply_matrix)(void) {
    check(F(multiply_matrix)(L_, L_, V(coef2), N_, V(out), N_ * N_), "multiply_matrix");
}
static void B(minimum)(void) {
    check(F(minimum)(L_, V(coef), N_, V(out), V(out) + 1), "minimum");
}
static void B(maximum)(void) {
    check(F(maximum)(L_, V(coef), N_, V(out), V(out) + 1), "maximum");
}
static void B(geomerics_irradiance)(void) {
    check(F(geomerics_irradiance)(V(rgb27), V(dir1), V(out)), "geomerics_irradiance");
}
static void B(geomerics_radiance)(void) {
    check(F(geomerics_radiance)(V(rgb27), V(dir1), V(out)), "geomerics_radiance");
}
static void B(zh3_fit)(void) {
    check(F(zh3_fit)(V(rgb27), V(out), V(out) + 8, V(out) + 16), "zh3_fit");
}
static void B(zh3_fit_rgb)(void) {
    static const T w[3] = {(T)0.2126, (T)0.7152, (T)0.0722};
    check(F(zh3_fit_rgb)(V(rgb27), w, V(out), V(out) + 16, V(out) + 24), "zh3_fit_rgb");
}
static void B(zh3_eval)(void) {
    check(F(zh3_eval)(V(rgb27), (T)0.3, V(dir1), V(dir1), V(out)), "zh3_eval");
}
static void B(zh3_irradiance)(void) {
    check(F(zh3_irradiance)(V(rgb27), (T)0.3, V(dir1), V(dir1), V(out)), "zh3_irradiance");
}
static void B(dominant_light)(void) {
    static const T w[3] = {(T)0.2126, (T)0.7152, (T)0.0722};
    check(F(dominant_light)(L_, V(coef), 3 * N_, w, V(out), V(out) + 4), "dominant_light");
}

#undef F
#undef B
#undef V
#undef CAT3
#undef XCAT3
#undef CONV
#undef FMT
#undef L_
#undef N_
#undef OUTN
