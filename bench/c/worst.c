/* The worst-case time of every export of include/spharm.h, called through the header from
 * C (bench/worst.sh builds it against target/release/libspharm.a):
 *
 *   everyday sizes: band limits up to 64 (products 32 x 32 -> 64, product matrices at 32),
 *   65536 directions or samples, callback nodes 2 (lmax + 1), an equirectangular map of
 *   1024 x 512 x 3 and a cube map of 6 x 256^2 x 3;
 *   and, where an export documents a maximum of its own that can be run here (the Legendre
 *   functions and lambert at l = 65535, the delta window at 256), that maximum.
 *
 * Goals: 10 ms per call; 50 ms for the image and sample projections and the batches of
 * 65536. Time is the thread's CPU time (CLOCK_THREAD_CPUTIME_ID): the median of 5 samples
 * of k back-to-back calls (k such that a sample lasts >= 3 ms), or a single call when one
 * call takes longer than 0.2 s. Every call's status is checked: a row whose call fails shows
 * the error code instead of a time.
 *
 * Usage: worst [--only TEXT]   (rows whose export name contains TEXT)
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "spharm.h"

#define MAXL 64
#define NCOEF(l) ((size_t)((l) + 1) * (size_t)((l) + 1))
#define NDIRS 65536
#define EQ_W 1024
#define EQ_H 512
#define CUBE 256

/* The first failing status of the row being timed (0 when every call succeeded). */
static int32_t failed;
static void check(int32_t status, const char *what) {
    if (status != SPHARM_OK && failed == 0) {
        fprintf(stderr, "worst: %s returned %d (%s)\n", what, status, spharm_status_str(status));
        failed = status;
    }
}

static void *xalloc(size_t bytes) {
    void *p = calloc(1, bytes);
    if (!p) {
        fprintf(stderr, "worst: out of memory (%zu bytes)\n", bytes);
        exit(1);
    }
    return p;
}

/* splitmix64, fixed seed: the same inputs every run. */
static uint64_t rng_state = 0x5eed5eedULL;
static double rnd(void) {
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double)(z >> 11) / 9007199254740992.0;
}
static void unit_dir(double d[3]) {
    double z = 2.0 * rnd() - 1.0, p = 6.283185307179586 * rnd(), r = sqrt(1.0 - z * z);
    d[0] = r * cos(p);
    d[1] = r * sin(p);
    d[2] = z;
}

/* A rotation by 1 rad about (2, 3, 6)/7 (Rodrigues), row-major. */
static double rot_d[9];
static void rotation_matrix(void) {
    double a[3] = {2.0 / 7, 3.0 / 7, 6.0 / 7}, c = cos(1.0), s = sin(1.0);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double v = (1 - c) * a[i] * a[j] + (i == j ? c : 0);
            int k = 3 - i - j;
            if (i != j) v += ((j == (i + 1) % 3) ? -1 : 1) * s * a[k];
            rot_d[3 * i + j] = v;
        }
}

/* The parameters of the row being timed. */
static uint32_t cur_lmax;
static size_t cur_count;
static uint32_t cur_nodes;
static double *acc_state;

#define T double
#define SFX f64
#include "worst_rows.h"
#undef T
#undef SFX
#define T float
#define SFX f32
#include "worst_rows.h"
#undef T
#undef SFX

static void body_accumulate_merge(void) {
    check(spharm_accumulate_merge_f64(cur_lmax, 3, acc_state + NCOEF(MAXL) * 4,
                                      2 + 3 * NCOEF(cur_lmax), acc_state,
                                      2 + 3 * NCOEF(cur_lmax)),
          "accumulate_merge");
}
static void body_accumulator_len(void) {
    size_t n;
    check(spharm_accumulator_len(cur_lmax, 3, &n), "accumulator_len");
}
static volatile const char *sink;
static void body_status_str(void) { sink = spharm_status_str(SPHARM_ERR_DOMAIN); }
static void body_version(void) { sink = spharm_version(); }

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Seconds per call (see the top of the file). */
static double measure(void (*f)(void)) {
    failed = 0;
    double t = now();
    f(); /* the first call: warms up and checks the status */
    double once = now() - t;
    if (failed) return -1;
    if (once > 0.2) return once;
    long k = (long)(0.003 / (once > 1e-8 ? once : 1e-8)) + 1;
    double s[5];
    for (int i = 0; i < 5; i++) {
        t = now();
        for (long j = 0; j < k; j++) f();
        s[i] = (now() - t) / (double)k;
    }
    qsort(s, 5, sizeof s[0], cmp);
    return s[2];
}

struct row {
    const char *name; /* export stem (spharm_<name>_f64 / _f32) */
    const char *size;
    uint32_t lmax;
    size_t count;
    uint32_t nodes;
    double goal_ms;
    void (*f64)(void), (*f32)(void);
};

#define R(name, size, lmax, count, nodes, goal)                                              \
    {#name, size, lmax, count, nodes, goal, body_##name##_f64, body_##name##_f32}
#define R1(name, size, lmax, goal) {#name, size, lmax, 0, 0, goal, body_##name, NULL}

static const struct row rows[] = {
    R1(status_str, "-", 0, 10),
    R1(version, "-", 0, 10),
    R(eval, "lmax 64", 64, 0, 0, 10),
    R(eval_batch, "65536 dirs, lmax 8", 8, NDIRS, 0, 50),
    R(eval_batch, "1024 dirs, lmax 64", 64, 1024, 0, 50),
    R(eval_l2, "-", 2, 0, 0, 10),
    R(eval_l2_batch, "65536 dirs", 2, NDIRS, 0, 50),
    R(eval_l2_soa, "65536 dirs", 2, NDIRS, 0, 50),
    R(eval_gradient, "lmax 64", 64, 0, 0, 10),
    R(eval_l2_gradient, "-", 2, 0, 0, 10),
    R(solid_gradient, "lmax 64", 64, 0, 0, 10),
    R(legendre, "l 64, m 1", 64, 0, 0, 10),
    R(legendre, "max: l 65535, m 1", 65535, 0, 0, 10),
    R(legendre_norm, "l 64, m 32", 64, 0, 0, 10),
    R(legendre_norm, "max: l 65535, m 32767", 65535, 0, 0, 10),
    R(complex, "l 64, m 32", 64, 0, 0, 10),
    R(complex, "max: l 65535, m 32767", 65535, 0, 0, 10),
    R(dot, "lmax 64", 64, 0, 0, 10),
    R(add, "lmax 64", 64, 0, 0, 10),
    R(scale, "lmax 64", 64, 0, 0, 10),
    R(lerp, "lmax 64", 64, 0, 0, 10),
    R(project_directional, "lmax 64", 64, 0, 0, 10),
    R(project_cone, "lmax 64", 64, 0, 0, 10),
    R(project_sphere_light, "lmax 64", 64, 0, 0, 10),
    R(project_hemisphere, "lmax 64", 64, 0, 0, 10),
    R(project_ambient, "lmax 64", 64, 0, 0, 10),
    R(project_fn, "lmax 8, 18 nodes", 8, 0, 18, 10),
    R(project_fn, "lmax 64, 130 nodes", 64, 0, 130, 10),
    R(project_samples, "65536 samples, lmax 8", 8, NDIRS, 0, 50),
    R(project_samples, "65536 samples, lmax 64", 64, NDIRS, 0, 50),
    R(project_equirect, "1024x512x3, lmax 8", 8, 0, 0, 50),
    R(project_equirect, "1024x512x3, lmax 64", 64, 0, 0, 50),
    R(project_cubemap, "6x256^2x3, lmax 8", 8, 0, 0, 50),
    R(project_cubemap, "6x256^2x3, lmax 64", 64, 0, 0, 50),
    R1(accumulator_len, "lmax 64, 3 channels", 64, 10),
    R(accumulate, "lmax 64, 3 channels", 64, 0, 0, 10),
    R(accumulate_finish, "lmax 64, 3 channels", 64, 0, 0, 10),
    R1(accumulate_merge, "lmax 64, 3 channels", 64, 10),
    R(lambert, "l 64", 64, 0, 0, 10),
    R(lambert, "max: l 65535", 65535, 0, 0, 10),
    R(irradiance, "lmax 64", 64, 0, 0, 10),
    R(irradiance_batch, "65536 normals, lmax 8", 8, NDIRS, 0, 50),
    R(irradiance_batch, "65536 normals, lmax 64", 64, NDIRS, 0, 50),
    R(irradiance_l2_rgb, "-", 2, 0, 0, 10),
    R(irradiance_l2_rgb_batch, "65536 normals", 2, NDIRS, 0, 50),
    R(zonal_coeffs, "lmax 64", 64, 0, 0, 10),
    R(convolve, "lmax 64", 64, 0, 0, 10),
    R(lambert_exit_radiance, "-", 0, 0, 0, 10),
    R(irradiance_rms_error, "lmax 64 -> 2", 64, 0, 0, 10),
    R(radiance_rms_error, "lmax 64 -> 2", 64, 0, 0, 10),
    R(irradiance_error_bound, "lmax 64 -> 2", 64, 0, 0, 10),
    R(irradiance_bands_for_tolerance, "lmax 64, 3 ch, pointwise", 64, 0, 0, 10),
    R(rotate, "lmax 64", 64, 0, 0, 10),
    R(rotate_z, "lmax 64", 64, 0, 0, 10),
    R(remap_axes, "lmax 64", 64, 0, 0, 10),
    R(z_up_to_y_up, "lmax 64", 64, 0, 0, 10),
    R(y_up_to_z_up, "lmax 64", 64, 0, 0, 10),
    R(condon_shortley, "lmax 64, to_ + from_", 64, 0, 0, 10),
    R(four_pi, "lmax 64, to_ + from_", 64, 0, 0, 10),
    R(schmidt, "lmax 64, to_ + from_", 64, 0, 0, 10),
    R(unnormalized, "lmax 64, to_ + from_", 64, 0, 0, 10),
    R(sn3d, "lmax 64, to_ + from_", 64, 0, 0, 10),
    R(n3d, "lmax 64, to_ + from_", 64, 0, 0, 10),
    R(to_unity, "27", 2, 0, 0, 10),
    R(from_unity, "27", 2, 0, 0, 10),
    R(to_unity_shader, "27", 2, 0, 0, 10),
    R(from_unity_shader, "28", 2, 0, 0, 10),
    R(to_threejs, "27", 2, 0, 0, 10),
    R(from_threejs, "27", 2, 0, 0, 10),
    R(to_filament, "27", 2, 0, 0, 10),
    R(from_filament, "27", 2, 0, 0, 10),
    R(pack_vec4x7, "27", 2, 0, 0, 10),
    R(pack_mat4x3, "27", 2, 0, 0, 10),
    R(hann_window, "lmax 64", 64, 0, 0, 10),
    R(lanczos_window, "lmax 64", 64, 0, 0, 10),
    R(cesaro_window, "lmax 64", 64, 0, 0, 10),
    R(non_negative_delta_window, "lmax 64", 64, 0, 0, 10),
    R(non_negative_delta_window, "max: lmax 256", 256, 0, 0, 10),
    R(apply_window, "lmax 64", 64, 0, 0, 10),
    R(non_negative_window, "lmax 64 (max), delta light", 64, 0, 0, 10),
    R(multiply, "32 x 32 -> 64 (max)", 64, 0, 0, 10),
    R(multiply_l2, "-", 2, 0, 0, 10),
    R(multiply_matrix, "lmax 32 (max), lmax_b 32", 32, 0, 0, 10),
    R(minimum, "lmax 64 (max)", 64, 0, 0, 10),
    R(maximum, "lmax 64 (max)", 64, 0, 0, 10),
    R(geomerics_irradiance, "-", 1, 0, 0, 10),
    R(geomerics_radiance, "-", 1, 0, 0, 10),
    R(zh3_fit, "-", 2, 0, 0, 10),
    R(zh3_fit_rgb, "-", 2, 0, 0, 10),
    R(zh3_eval, "-", 2, 0, 0, 10),
    R(zh3_irradiance, "-", 2, 0, 0, 10),
    R(dominant_light, "lmax 64", 64, 0, 0, 10),
};

static void print_time(double s) {
    if (s < 0)
        printf(" error %d |", failed);
    else if (s < 1e-6)
        printf(" %.0f ns |", s * 1e9);
    else if (s < 1e-3)
        printf(" %.1f us |", s * 1e6);
    else if (s < 1.0)
        printf(" %.2f ms |", s * 1e3);
    else
        printf(" %.2f s |", s);
}

int main(int argc, char **argv) {
    const char *only = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--only") && i + 1 < argc)
            only = argv[++i];
        else {
            fprintf(stderr, "usage: %s [--only TEXT]\n", argv[0]);
            return 2;
        }
    }
    rotation_matrix();
    acc_state = xalloc(8 * NCOEF(MAXL) * sizeof(double));
    setup_f64();
    setup_f32();
    for (int i = 0; i <= MAXL; i++) {
        win_f64[i] = 1.0 / (1.0 + i);
        win_f32[i] = (float)win_f64[i];
    }
    printf("| export | size | f64 | f32 | goal | |\n| --- | --- | ---: | ---: | ---: | --- |\n");
    int missed = 0, total = 0;
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++) {
        const struct row *w = &rows[r];
        if (only && !strstr(w->name, only)) continue;
        cur_lmax = w->lmax;
        cur_count = w->count;
        cur_nodes = w->nodes;
        printf("| `%s` | %s |", w->name, w->size);
        fflush(stdout);
        double worst = 0;
        double t64 = measure(w->f64);
        print_time(t64);
        int bad = t64 < 0;
        worst = t64;
        if (w->f32) {
            double t32 = measure(w->f32);
            print_time(t32);
            bad |= t32 < 0;
            if (t32 > worst) worst = t32;
        } else {
            printf(" |");
        }
        int ok = !bad && worst * 1e3 <= w->goal_ms;
        missed += !ok;
        total++;
        printf(" %.0f ms | %s |\n", w->goal_ms, ok ? "met" : "**not met**");
        fflush(stdout);
    }
    printf("\n%d of %d rows above their goal.\n", missed, total);
    return 0;
}
