/*
 * spharm_rotate_* and spharm_rotate_z_*: a delta light rotated by R is the delta light at
 * R d (the defining identity sum_k out_k Y_k(R d) = sum_k in_k Y_k(d)), rotation about z
 * equals the general rotation by the z matrix, the identity is the identity, every error
 * leaves the output untouched, and in place (input == out, or overlapping) gives the bits of
 * the out-of-place call up to lmax 15 and SPHARM_ERR_OVERLAP above, with nothing written.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "check.h"
#include "spharm.h"

#define LMAX 8
#define N ((LMAX + 1) * (LMAX + 1))
#define SENTINEL 12345.0

static void axis_angle(const double a[3], double t, double r[9])
{
    double c = cos(t), s = sin(t), k = 1.0 - c;
    double x = a[0], y = a[1], z = a[2];
    double m[9] = {c + x * x * k,     x * y * k - z * s, x * z * k + y * s,
                   y * x * k + z * s, c + y * y * k,     y * z * k - x * s,
                   z * x * k - y * s, z * y * k + x * s, c + z * z * k};
    memcpy(r, m, sizeof m);
}

static void apply(const double r[9], const double d[3], double out[3])
{
    for (int i = 0; i < 3; i++) out[i] = r[3 * i] * d[0] + r[3 * i + 1] * d[1] + r[3 * i + 2] * d[2];
}

static void delta_light_follows_the_rotation(void)
{
    const double axis[3] = {0.48, -0.6, 0.64};
    const double d[3] = {0.1, 0.7, -0.3};
    for (int step = 0; step < 8; step++) {
        double r[9], rd[3], in[N], out[N], want[N];
        axis_angle(axis, 0.4 + 0.77 * step, r);
        apply(r, d, rd);
        CHECK_INT(spharm_eval_f64(LMAX, d, in, N), SPHARM_OK);
        CHECK_INT(spharm_eval_f64(LMAX, rd, want, N), SPHARM_OK);
        CHECK_INT(spharm_rotate_f64(LMAX, r, in, out, N), SPHARM_OK);
        for (int k = 0; k < N; k++) CHECK_CLOSE_MSG(out[k], want[k], 1e-13, "step %d k %d", step, k);

        float r32[9], d32[3], rd32[3], in32[N], out32[N], want32[N];
        for (int i = 0; i < 9; i++) r32[i] = (float)r[i];
        for (int i = 0; i < 3; i++) d32[i] = (float)d[i], rd32[i] = (float)rd[i];
        CHECK_INT(spharm_eval_f32(LMAX, d32, in32, N), SPHARM_OK);
        CHECK_INT(spharm_eval_f32(LMAX, rd32, want32, N), SPHARM_OK);
        CHECK_INT(spharm_rotate_f32(LMAX, r32, in32, out32, N), SPHARM_OK);
        for (int k = 0; k < N; k++)
            CHECK_CLOSE_MSG(out32[k], want32[k], 2e-5, "f32 step %d k %d", step, k);
    }
}

static void rotate_z_is_rotation_about_z(void)
{
    double in[N], a[N], b[N];
    const double d[3] = {0.3, -0.2, 0.9};
    CHECK_INT(spharm_eval_f64(LMAX, d, in, N), SPHARM_OK);
    const double t = 1.234;
    const double rz[9] = {cos(t), -sin(t), 0, sin(t), cos(t), 0, 0, 0, 1};
    CHECK_INT(spharm_rotate_f64(LMAX, rz, in, a, N), SPHARM_OK);
    CHECK_INT(spharm_rotate_z_f64(LMAX, t, in, b, N), SPHARM_OK);
    for (int k = 0; k < N; k++) CHECK_CLOSE_MSG(a[k], b[k], 1e-14, "k %d", k);

    float in32[N], b32[N];
    const float d32[3] = {0.3f, -0.2f, 0.9f};
    CHECK_INT(spharm_eval_f32(LMAX, d32, in32, N), SPHARM_OK);
    CHECK_INT(spharm_rotate_z_f32(LMAX, (float)t, in32, b32, N), SPHARM_OK);
    for (int k = 0; k < N; k++) CHECK_CLOSE_MSG(b32[k], b[k], 1e-5, "f32 k %d", k);

    const double id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    CHECK_INT(spharm_rotate_f64(LMAX, id, in, a, N), SPHARM_OK);
    for (int k = 0; k < N; k++) CHECK_CLOSE_MSG(a[k], in[k], 1e-15, "identity k %d", k);
}

static int untouched(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (v[i] != SENTINEL) return 0;
    return 1;
}

static void errors_write_nothing(void)
{
    double in[N], out[N + 1];
    const double id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double scaled[9] = {2, 0, 0, 0, 2, 0, 0, 0, 2};
    const double mirror[9] = {-1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double nan_rot[9] = {NAN, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int k = 0; k < N; k++) in[k] = 0.1 * k;
    for (int k = 0; k <= N; k++) out[k] = SENTINEL;

    CHECK_INT(spharm_rotate_f64(LMAX, NULL, in, out, N), SPHARM_ERR_NULL_POINTER);
    CHECK_INT(spharm_rotate_f64(LMAX, id, NULL, out, N), SPHARM_ERR_NULL_POINTER);
    CHECK_INT(spharm_rotate_f64(LMAX, id, in, NULL, N), SPHARM_ERR_NULL_POINTER);
    CHECK_INT(spharm_rotate_f64(LMAX, id, in, out, N - 1), SPHARM_ERR_BUFFER_TOO_SMALL);
    CHECK_INT(spharm_rotate_f64(LMAX, scaled, in, out, N), SPHARM_ERR_NOT_ROTATION);
    CHECK_INT(spharm_rotate_f64(LMAX, mirror, in, out, N), SPHARM_ERR_NOT_ROTATION);
    CHECK_INT(spharm_rotate_f64(LMAX, nan_rot, in, out, N), SPHARM_ERR_NON_FINITE);
    CHECK_INT(spharm_rotate_f64(70000, id, in, out, N), SPHARM_ERR_LMAX_TOO_LARGE);
    CHECK_INT(spharm_rotate_f64(LMAX, id, in, (double *)((char *)out + 1), N),
              SPHARM_ERR_MISALIGNED);
    in[5] = INFINITY;
    CHECK_INT(spharm_rotate_f64(LMAX, id, in, out, N), SPHARM_ERR_NON_FINITE);
    CHECK_INT(spharm_rotate_z_f64(LMAX, 0.5, in, out, N), SPHARM_ERR_NON_FINITE);
    in[5] = 0.5;
    CHECK_INT(spharm_rotate_z_f64(LMAX, NAN, in, out, N), SPHARM_ERR_NON_FINITE);
    CHECK_INT(spharm_rotate_z_f64(LMAX, 0.5, in, out, N - 1), SPHARM_ERR_BUFFER_TOO_SMALL);
    CHECK_INT(spharm_rotate_z_f64(LMAX, 0.5, NULL, out, N), SPHARM_ERR_NULL_POINTER);
    CHECK_MSG(untouched(out, N + 1), "out written on error");

    float in32[4] = {1, 2, 3, 4}, out32[4] = {7, 7, 7, 7};
    const float bad32[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1.1f};
    CHECK_INT(spharm_rotate_f32(1, bad32, in32, out32, 4), SPHARM_ERR_NOT_ROTATION);
    CHECK_INT(spharm_rotate_z_f32(1, INFINITY, in32, out32, 4), SPHARM_ERR_NON_FINITE);
    CHECK(out32[0] == 7 && out32[1] == 7 && out32[2] == 7 && out32[3] == 7);
}

static void in_place(void)
{
    const double axis[3] = {0.48, -0.6, 0.64};
    double r[9], in[N], want[N], buf[N + 3];
    axis_angle(axis, 0.9, r);
    for (int k = 0; k < N; k++) in[k] = sin(1.0 + k);
    CHECK_INT(spharm_rotate_f64(LMAX, r, in, want, N), SPHARM_OK);
    /* Exact overlap: the same buffer in and out. */
    memcpy(buf, in, sizeof in);
    CHECK_INT(spharm_rotate_f64(LMAX, r, buf, buf, N), SPHARM_OK);
    CHECK(memcmp(buf, want, sizeof want) == 0);
    /* Partial overlap, out three doubles past the input, and three before it. */
    memcpy(buf, in, sizeof in);
    CHECK_INT(spharm_rotate_f64(LMAX, r, buf, buf + 3, N), SPHARM_OK);
    CHECK(memcmp(buf + 3, want, sizeof want) == 0);
    memcpy(buf + 3, in, sizeof in);
    CHECK_INT(spharm_rotate_f64(LMAX, r, buf + 3, buf, N), SPHARM_OK);
    CHECK(memcmp(buf, want, sizeof want) == 0);

    /* rotate_z in place, in single precision. */
    float in32[N], want32[N], buf32[N];
    for (int k = 0; k < N; k++) in32[k] = (float)in[k];
    CHECK_INT(spharm_rotate_z_f32(LMAX, 0.75f, in32, want32, N), SPHARM_OK);
    memcpy(buf32, in32, sizeof in32);
    CHECK_INT(spharm_rotate_z_f32(LMAX, 0.75f, buf32, buf32, N), SPHARM_OK);
    CHECK(memcmp(buf32, want32, sizeof want32) == 0);

    /* Above lmax 15 the input does not fit the 2 KiB stack copy: rejected, untouched. */
    enum { BIG = 17 * 17 };
    static double big[BIG];
    for (int k = 0; k < BIG; k++) big[k] = SENTINEL;
    CHECK_INT(spharm_rotate_f64(16, r, big, big, BIG), SPHARM_ERR_OVERLAP);
    CHECK_MSG(untouched(big, BIG), "buffer written by a rejected in-place call");
    static double big_out[BIG];
    CHECK_INT(spharm_rotate_f64(16, r, big, big_out, BIG), SPHARM_OK); /* disjoint: fine */

    /* rotate_z turns each (m, -m) pair in place: any size works in place. */
    static double zin[BIG], zwant[BIG], zbuf[BIG];
    for (int k = 0; k < BIG; k++) zin[k] = 0.01 * (k % 13) - 0.05;
    CHECK_INT(spharm_rotate_z_f64(16, 0.5, zin, zwant, BIG), SPHARM_OK);
    memcpy(zbuf, zin, sizeof zin);
    CHECK_INT(spharm_rotate_z_f64(16, 0.5, zbuf, zbuf, BIG), SPHARM_OK);
    CHECK(memcmp(zbuf, zwant, sizeof zwant) == 0);
}

/* A batch reads its inputs while it writes: an output over them is refused, not garbled. */
static void overlap_rejected(void)
{
    double buf[4] = {0.0, 0.0, 1.0, SENTINEL};
    double keep[4];
    memcpy(keep, buf, sizeof buf);
    /* One direction and its (lmax 1) row of 4 in the same memory. */
    CHECK_INT(spharm_eval_batch_f64(1, buf, 1, buf, 4), SPHARM_ERR_OVERLAP);
    CHECK(memcmp(buf, keep, sizeof buf) == 0);
    double out[4];
    CHECK_INT(spharm_eval_batch_f64(1, buf, 1, out, 4), SPHARM_OK);
}

int main(void)
{
    delta_light_follows_the_rotation();
    rotate_z_is_rotation_about_z();
    errors_write_nothing();
    in_place();
    overlap_rejected();
    return check_summary();
}
