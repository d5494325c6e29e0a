/*
 * C firmware test: a C main built with arm-none-eabi-gcc, linked against the thumbv7em
 * libspharm.a through include/spharm.h, run on QEMU's mps2-an386 (Cortex-M4F). Every
 * expected value is computed here independently of spharm (closed forms in double, the
 * Legendre three-term recurrence, rational rotation matrices), and compared with f32
 * tolerances. Prints one line per failure and a last line `N passed, M failed`; the
 * semihosting exit status is non-zero when M > 0.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "semihost.h"
#include "spharm.h"

#define PI 3.14159265358979323846

static int passed, failed;

/* One named check: max |got[i] - want[i]| over n values against tol. */
static void check_vec(const char *name, const float *got, const double *want, int n,
                      double tol)
{
    double worst = 0.0;
    int at = 0;
    for (int i = 0; i < n; i++) {
        double d = fabs((double)got[i] - want[i]);
        if (!(d <= worst)) { /* NaN counts as worst */
            worst = d;
            at = i;
        }
    }
    if (worst <= tol) {
        passed++;
    } else {
        failed++;
        printf("FAIL %s: [%d] got %.9g want %.9g (|diff| %.3g > %.3g)\n", name, at,
               (double)got[at], want[at], worst, tol);
    }
}

static void check_status(const char *name, int got, int want)
{
    if (got == want) {
        passed++;
    } else {
        failed++;
        printf("FAIL %s: status %d (%s), want %d\n", name, got, spharm_status_str(got), want);
    }
}

static void check_true(const char *name, int cond)
{
    if (cond) {
        passed++;
    } else {
        failed++;
        printf("FAIL %s\n", name);
    }
}

/* The l <= 2 closed forms, MATH.md (26), at a unit (x, y, z), in double. */
static void table_l2(const double d[3], double y[9])
{
    double x = d[0], yy = d[1], z = d[2];
    double c0 = 0.5 * sqrt(1.0 / PI), c1 = 0.5 * sqrt(3.0 / PI), c2 = 0.5 * sqrt(15.0 / PI);
    double c20 = 0.25 * sqrt(5.0 / PI), c22 = 0.25 * sqrt(15.0 / PI);
    y[0] = c0;
    y[1] = c1 * yy;
    y[2] = c1 * z;
    y[3] = c1 * x;
    y[4] = c2 * x * yy;
    y[5] = c2 * yy * z;
    y[6] = c20 * (3.0 * z * z - 1.0);
    y[7] = c2 * x * z;
    y[8] = c22 * (x * x - yy * yy);
}

/* Legendre polynomials P_0..P_lmax at t (Bonnet's recurrence). */
static void legendre_p(int lmax, double t, double *p)
{
    p[0] = 1.0;
    if (lmax > 0) p[1] = t;
    for (int l = 2; l <= lmax; l++) p[l] = ((2 * l - 1) * t * p[l - 1] - (l - 1) * p[l - 2]) / l;
}

static void unit(const double in[3], double out[3])
{
    double n = sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2]);
    for (int i = 0; i < 3; i++) out[i] = in[i] / n;
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void to_f32(const double *in, float *out, int n)
{
    for (int i = 0; i < n; i++) out[i] = (float)in[i];
}

/* The rotation of the unit quaternion (w, x, y, z) = (1, 2, 3, 4)/sqrt(30): rational. */
static void quat_rotation(double r[9])
{
    const double w = 1, x = 2, y = 3, z = 4, s = 2.0 / 30.0;
    r[0] = 1 - s * (y * y + z * z); r[1] = s * (x * y - w * z);     r[2] = s * (x * z + w * y);
    r[3] = s * (x * y + w * z);     r[4] = 1 - s * (x * x + z * z); r[5] = s * (y * z - w * x);
    r[6] = s * (x * z - w * y);     r[7] = s * (y * z + w * x);     r[8] = 1 - s * (x * x + y * y);
}

static const double DIRS[][3] = {
    {0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0},
    {0.48, -0.6, 0.64}, {-0.36, 0.48, -0.8}, {0.6, 0.0, 0.8}, {2.0, -3.0, 6.0},
};
#define NDIRS (int)(sizeof DIRS / sizeof DIRS[0])

static void test_eval_l2(void)
{
    for (int i = 0; i < NDIRS; i++) {
        double u[3], want[9];
        float uf[3], got[9];
        unit(DIRS[i], u);
        to_f32(u, uf, 3);
        table_l2(u, want);
        check_status("spharm_eval_l2_f32 status", spharm_eval_l2_f32(uf, got), SPHARM_OK);
        check_vec("spharm_eval_l2_f32 vs MATH.md (26)", got, want, 9, 1e-6);
        /* The normalizing runtime form at lmax 2, from the non-unit direction. */
        float df[3], gotn[9];
        to_f32(DIRS[i], df, 3);
        check_status("spharm_eval_f32(2) status", spharm_eval_f32(2, df, gotn, 9), SPHARM_OK);
        check_vec("spharm_eval_f32(2) vs MATH.md (26)", gotn, want, 9, 1e-6);
    }
}

/* The planar (SoA) l <= 2 batch: plane k holds Y_k of every direction. */
static void test_eval_l2_soa(void)
{
    float x[NDIRS], y[NDIRS], z[NDIRS], got[9 * NDIRS];
    double want[9 * NDIRS];
    for (int i = 0; i < NDIRS; i++) {
        double u[3], w[9];
        unit(DIRS[i], u);
        x[i] = (float)u[0];
        y[i] = (float)u[1];
        z[i] = (float)u[2];
        table_l2(u, w);
        for (int k = 0; k < 9; k++) want[k * NDIRS + i] = w[k];
    }
    check_status("spharm_eval_l2_soa_f32 status",
                 spharm_eval_l2_soa_f32(x, y, z, NDIRS, got, 9 * NDIRS), SPHARM_OK);
    check_vec("spharm_eval_l2_soa_f32 vs MATH.md (26)", got, want, 9 * NDIRS, 1e-6);
}

/* Runtime lmax 16: Unsold per band, Y_{l,0}(+z), and the addition theorem. */
static void test_eval_lmax16(void)
{
    enum { L = 16, N = (L + 1) * (L + 1) };
    static float ya[N + 1], yb[N];
    static const double a_raw[3] = {0.3, -1.2, 0.5}, b_raw[3] = {-2.0, 0.25, 1.5};
    double a[3], b[3], p[L + 1];
    float af[3], bf[3];
    unit(a_raw, a);
    unit(b_raw, b);
    to_f32(a_raw, af, 3); /* non-unit: normalized inside */
    to_f32(b_raw, bf, 3);
    ya[N] = 7.0f;
    check_status("spharm_eval_f32(16) a", spharm_eval_f32(L, af, ya, N + 1), SPHARM_OK);
    check_true("spharm_eval_f32(16) leaves out[N] untouched", ya[N] == 7.0f);
    check_status("spharm_eval_f32(16) b", spharm_eval_f32(L, bf, yb, N), SPHARM_OK);
    legendre_p(L, dot3(a, b), p);
    float unsold[L + 1], addition[L + 1];
    double unsold_want[L + 1], addition_want[L + 1];
    for (int l = 0; l <= L; l++) {
        double s = 0.0, t = 0.0;
        for (int m = -l; m <= l; m++) {
            int k = l * l + l + m;
            s += (double)ya[k] * ya[k];
            t += (double)ya[k] * yb[k];
        }
        unsold[l] = (float)s;
        addition[l] = (float)t;
        unsold_want[l] = (2 * l + 1) / (4 * PI);
        addition_want[l] = (2 * l + 1) / (4 * PI) * p[l];
    }
    check_vec("Unsold sum_m Y_lm^2 = (2l+1)/(4pi), l <= 16", unsold, unsold_want, L + 1, 2e-5);
    check_vec("addition theorem, l <= 16", addition, addition_want, L + 1, 2e-5);

    float z[3] = {0.0f, 0.0f, 3.0f}, yz[N];
    double yz_want[N];
    check_status("spharm_eval_f32(16) +z", spharm_eval_f32(L, z, yz, N), SPHARM_OK);
    for (int k = 0; k < N; k++) yz_want[k] = 0.0;
    for (int l = 0; l <= L; l++) yz_want[l * l + l] = sqrt((2 * l + 1) / (4 * PI));
    check_vec("Y_lm(+z) = delta_m0 sqrt((2l+1)/(4pi)), l <= 16", yz, yz_want, N, 4e-6);
}

/* A_hat_l and irradiance of three coloured delta lights. */
static void test_irradiance(void)
{
    static const double a_hat[9] = {PI, 2 * PI / 3, PI / 4, 0, -PI / 24, 0, PI / 64, 0, -PI / 128};
    float got_a[9];
    for (int l = 0; l <= 8; l++) check_status("spharm_lambert_f32", spharm_lambert_f32(l, &got_a[l]), SPHARM_OK);
    check_vec("A_hat_l = pi, 2pi/3, pi/4, 0, -pi/24, 0, pi/64, 0, -pi/128", got_a, a_hat, 9, 1e-6);

    static const double light_dir[3][3] = {{0.0, 0.0, 1.0}, {1.0, 2.0, 2.0}, {-0.6, 0.8, 0.0}};
    static const double color[3][3] = {{1.0, 0.5, 0.25}, {0.2, 1.5, 0.7}, {0.9, 0.1, 2.0}};
    enum { L8 = 8, N8 = 81 };
    float rgb[27] = {0};
    float chan8[3][N8];
    memset(chan8, 0, sizeof chan8);
    for (int j = 0; j < 3; j++) {
        float d[3];
        to_f32(light_dir[j], d, 3);
        for (int c = 0; c < 3; c++) {
            check_status("spharm_project_directional_f32(2)",
                         spharm_project_directional_f32(2, d, (float)color[j][c], &rgb[9 * c], 9),
                         SPHARM_OK);
            check_status("spharm_project_directional_f32(8)",
                         spharm_project_directional_f32(L8, d, (float)color[j][c], chan8[c], N8),
                         SPHARM_OK);
        }
    }
    static const double normals[][3] = {{0, 0, 1}, {0.48, -0.6, 0.64}, {-1, 0, 0}, {0.2, 0.9, -0.1}};
    for (unsigned i = 0; i < sizeof normals / sizeof normals[0]; i++) {
        double n[3];
        unit(normals[i], n);
        double want2[3] = {0}, want8[3] = {0};
        for (int j = 0; j < 3; j++) {
            double u[3], p[L8 + 1];
            unit(light_dir[j], u);
            legendre_p(L8, dot3(u, n), p);
            double e2 = 0.0, e8 = 0.0;
            for (int l = 0; l <= L8; l++) {
                double t = a_hat[l] * (2 * l + 1) / (4 * PI) * p[l];
                if (l <= 2) e2 += t;
                e8 += t;
            }
            for (int c = 0; c < 3; c++) {
                want2[c] += color[j][c] * e2;
                want8[c] += color[j][c] * e8;
            }
        }
        float nf[3], e_rgb[3], e2f[3], e8f[3];
        to_f32(n, nf, 3);
        check_status("spharm_irradiance_l2_rgb_f32", spharm_irradiance_l2_rgb_f32(rgb, nf, e_rgb), SPHARM_OK);
        check_vec("irradiance_l2_rgb of 3 delta lights vs I (1/4 + c/2 + 5/32 (3c^2 - 1))", e_rgb, want2, 3, 1e-5);
        for (int c = 0; c < 3; c++) {
            check_status("spharm_irradiance_f32(2)", spharm_irradiance_f32(2, &rgb[9 * c], 9, nf, &e2f[c]), SPHARM_OK);
            check_status("spharm_irradiance_f32(8)", spharm_irradiance_f32(L8, chan8[c], N8, nf, &e8f[c]), SPHARM_OK);
        }
        check_vec("spharm_irradiance_f32(2) of 3 delta lights", e2f, want2, 3, 1e-5);
        check_vec("spharm_irradiance_f32(8) vs sum A_l (2l+1)/(4pi) P_l", e8f, want8, 3, 2e-5);
    }
    /* A constant environment of radiance 1: L_00 = sqrt(4 pi), E = pi everywhere. */
    float uni[27] = {0}, n[3] = {0.6f, 0.0f, -0.8f}, e[3];
    uni[0] = uni[9] = uni[18] = (float)sqrt(4 * PI);
    spharm_irradiance_l2_rgb_f32(uni, n, e);
    const double pis[3] = {PI, PI, PI};
    check_vec("constant environment: E = pi", e, pis, 3, 1e-6);
}

/* A delta light rotated by R equals the delta light at R d. */
static void test_rotation(void)
{
    double r[9];
    float rf[9];
    quat_rotation(r);
    to_f32(r, rf, 9);
    static const double d_raw[3] = {0.48, -0.6, 0.64};
    double d[3], rd[3];
    unit(d_raw, d);
    for (int i = 0; i < 3; i++) rd[i] = r[3 * i] * d[0] + r[3 * i + 1] * d[1] + r[3 * i + 2] * d[2];
    /* l <= 2 against the closed-form table at R d. */
    double want[9];
    float in[9], out[9], df[3];
    to_f32(d, df, 3);
    spharm_eval_l2_f32(df, in);
    table_l2(rd, want);
    check_status("spharm_rotate_f32(2)", spharm_rotate_f32(2, rf, in, out, 9), SPHARM_OK);
    check_vec("rotate(2): delta light at d -> delta light at R d", out, want, 9, 2e-6);
    /* l <= 6 against spharm_eval_f32 at R d, whose l <= 16 values are checked above. */
    enum { N6 = 49 };
    float in6[N6], out6[N6], want6f[N6], rdf[3];
    double want6[N6];
    to_f32(rd, rdf, 3);
    spharm_eval_f32(6, df, in6, N6);
    spharm_eval_f32(6, rdf, want6f, N6);
    for (int k = 0; k < N6; k++) want6[k] = want6f[k];
    check_status("spharm_rotate_f32(6)", spharm_rotate_f32(6, rf, in6, out6, N6), SPHARM_OK);
    check_vec("rotate(6): delta light at d -> delta light at R d", out6, want6, N6, 1e-5);
    /* About +z by a quarter turn: band 1 (y, z, x) sends x to y. */
    float a[4] = {0, 0, 0, 1}, b[4];
    const double bw[4] = {0, 1, 0, 0};
    check_status("spharm_rotate_z_f32", spharm_rotate_z_f32(1, (float)(PI / 2), a, b, 4), SPHARM_OK);
    check_vec("rotate_z(pi/2) sends x to y", b, bw, 4, 1e-6);
}

/* The C ABI's error contract, on the target too. */
static void test_errors(void)
{
    float out[9], zero[3] = {0, 0, 0}, dir[3] = {0, 0, 1};
    for (int k = 0; k < 9; k++) out[k] = 7.0f;
    check_status("NULL dir", spharm_eval_f32(2, NULL, out, 9), SPHARM_ERR_NULL_POINTER);
    check_status("zero vector", spharm_eval_f32(2, zero, out, 9), SPHARM_ERR_ZERO_VECTOR);
    check_status("short buffer", spharm_eval_f32(2, dir, out, 8), SPHARM_ERR_BUFFER_TOO_SMALL);
    check_status("lmax too large", spharm_eval_f32(70000, dir, out, 9), SPHARM_ERR_LMAX_TOO_LARGE);
    float not_rot[9] = {1, 0, 0, 0, 1, 0, 0, 0, -1}, in[9] = {0};
    check_status("reflection is not a rotation", spharm_rotate_f32(2, not_rot, in, out, 9),
                 SPHARM_ERR_NOT_ROTATION);
    int untouched = 1;
    for (int k = 0; k < 9; k++) untouched &= out[k] == 7.0f;
    check_true("errors write nothing", untouched);
    check_true("spharm_status_str", spharm_status_str(SPHARM_ERR_ZERO_VECTOR) != NULL &&
                                        strlen(spharm_status_str(-999)) > 0);
}

int main(void)
{
    printf("spharm C firmware test (thumbv7em libspharm.a, mps2-an386)\n");
    test_eval_l2();
    test_eval_l2_soa();
    test_eval_lmax16();
    test_irradiance();
    test_rotation();
    test_errors();
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
