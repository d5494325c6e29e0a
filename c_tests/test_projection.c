/*
 * Analytic and sampled projections through the C ABI: spharm_project_cone_f64/_f32,
 * spharm_project_sphere_light_f64/_f32, spharm_project_hemisphere_f64/_f32 (against the
 * zonal integrals of the indicator functions, rotated by the addition theorem),
 * spharm_project_fn_f64/_f32 (callback quadrature, ctx, exactness for band-limited
 * functions, call counts), spharm_project_samples_f64/_f32 (the weighted sum by
 * definition) and spharm_project_cubemap_f64/_f32 (the documented texel rule computed
 * here, constant and band-limited faces). Error paths are in test_errors.c.
 *
 * Usage: test_projection [data directory, unused]
 */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "data.h"
#include "spharm.h"

#define SENTINEL 12345.0
#define TAIL 4

static unsigned band_of(size_t k)
{
    unsigned l = 0;
    while ((size_t)(l + 1) * (l + 1) <= k) {
        l++;
    }
    return l;
}

static double legendre_poly(unsigned l, double x)
{
    double p0 = 1.0, p1 = x;
    unsigned n;
    if (l == 0) {
        return 1.0;
    }
    for (n = 1; n < l; n++) {
        double p2 = ((2.0 * n + 1.0) * x * p1 - n * p0) / (n + 1.0);
        p0 = p1;
        p1 = p2;
    }
    return p1;
}

/* integral_c^1 P_l(x) dx = 1 - c for l = 0 and (P_{l-1}(c) - P_{l+1}(c)) / (2l+1) for
 * l >= 1 (from (2l+1) P_l = (P_{l+1} - P_{l-1})' and P_l(1) = 1). */
static double tail_integral(unsigned l, double c)
{
    if (l == 0) {
        return 1.0 - c;
    }
    return (legendre_poly(l - 1, c) - legendre_poly(l + 1, c)) / (2.0 * l + 1.0);
}

/* The coefficients of radiance r on the cap {w : w . d >= cos a}: by the addition theorem
 * c_k = 2 pi r integral_{cos a}^1 P_l(x) dx * Y_k(d) (the sqrt((2l+1)/(4 pi)) factors of
 * the zonal coefficient and of the rotation cancel to 1). Added to want[0 .. n). */
static void cap_coeffs(unsigned lmax, const double d[3], double a, double r, double *want)
{
    size_t n = ncoeffs(lmax), k;
    double *y = (double *)malloc(n * sizeof(double));
    double ti[33];
    unsigned l;
    if (!CHECK(y != NULL && lmax <= 32)) {
        free(y);
        return;
    }
    for (l = 0; l <= lmax; l++) {
        ti[l] = tail_integral(l, cos(a));
    }
    CHECK_INT(spharm_eval_f64(lmax, d, y, n), SPHARM_OK);
    for (k = 0; k < n; k++) {
        want[k] += 2 * TEST_PI * r * ti[band_of(k)] * y[k];
    }
    free(y);
}

static const double dirs[][3] = {
    {0.0, 0.0, 1.0}, {0.0, 0.0, -3.0}, {1.0, 2.0, -0.5}, {-0.3, 0.1, 0.9}, {1e-30, 0.0, 0.0}};
#define N_DIRS (sizeof dirs / sizeof dirs[0])

/* ---- cone, sphere light, hemisphere -------------------------------------------------- */

static void analytic_lights(void)
{
    const unsigned lmaxes[] = {0, 2, 3, 8};
    const double angles[] = {0.1, 0.7, TEST_PI / 2, 2.5, TEST_PI};
    size_t a, b, d, k;
    for (a = 0; a < sizeof lmaxes / sizeof lmaxes[0]; a++) {
        unsigned lmax = lmaxes[a];
        size_t n = ncoeffs(lmax);
        for (d = 0; d < N_DIRS; d++) {
            float df[3];
            df[0] = (float)dirs[d][0];
            df[1] = (float)dirs[d][1];
            df[2] = (float)dirs[d][2];
            for (b = 0; b < sizeof angles / sizeof angles[0]; b++) {
                double c[81 + TAIL], want[81];
                float cf[81 + TAIL];
                const double r = 1.5;
                int f32;
                check_context("spharm_project_cone lmax %u, dir (%g, %g, %g), angle %g", lmax,
                              dirs[d][0], dirs[d][1], dirs[d][2], angles[b]);
                for (k = 0; k < n + TAIL; k++) {
                    c[k] = k < n ? 0.5 : SENTINEL; /* coeffs is added to */
                    cf[k] = (float)c[k];
                    if (k < n) {
                        want[k] = 0.5;
                    }
                }
                cap_coeffs(lmax, dirs[d], angles[b], r, want);
                CHECK_INT(spharm_project_cone_f64(lmax, dirs[d], angles[b], r, c, n + TAIL),
                          SPHARM_OK);
                /* (float)pi is above pi: the f32 full sphere is checked below. */
                f32 = angles[b] != TEST_PI;
                if (f32) {
                    CHECK_INT(spharm_project_cone_f32(lmax, df, (float)angles[b], (float)r, cf,
                                                      n + TAIL),
                              SPHARM_OK);
                }
                for (k = 0; k < n; k++) {
                    double scale = 0.5 + 2 * TEST_PI * r * band_norm(band_of(k));
                    CHECK_CLOSE_MSG(c[k], want[k], 1e-13 * scale, "k %lu", (unsigned long)k);
                    /* f32: the float angle alone moves the edge by up to 1e-7 rad. */
                    if (f32) {
                        CHECK_CLOSE_MSG(cf[k], want[k], 1e-6 * scale, "f32 k %lu",
                                        (unsigned long)k);
                    }
                }
                for (k = n; k < n + TAIL; k++) {
                    CHECK(c[k] == SENTINEL && cf[k] == (float)SENTINEL);
                }
            }
        }
    }

    /* The full sphere (angle pi) is ambient; its power is radiance * solid angle. */
    check_context("spharm_project_cone at angle pi and the cap's total power");
    {
        double c[9] = {0}, c2[9] = {0};
        const double up[3] = {0.0, 1.0, 0.0};
        CHECK_INT(spharm_project_cone_f64(2, up, TEST_PI, 1.0, c, 9), SPHARM_OK);
        CHECK_CLOSE(c[0], sqrt(4 * TEST_PI), 1e-14);
        for (k = 1; k < 9; k++) {
            CHECK_CLOSE(c[k], 0.0, 1e-14);
        }
        CHECK_INT(spharm_project_cone_f64(2, up, 0.3, 2.0, c2, 9), SPHARM_OK);
        /* integral over the sphere = c_00 / Y00 */
        CHECK_CLOSE(c2[0] * sqrt(4 * TEST_PI), 2.0 * 2 * TEST_PI * (1 - cos(0.3)), 1e-13);
        CHECK(c2[1] > 0.0); /* Y_{1,-1} ~ y: the cap is towards +y */
    }

    /* The whole sphere in f32. The float nearest pi, 3.14159274f, is above pi, and
     * spharm_project_cone_f32 compares the angle with pi in double, so it rejects
     * (float)M_PI with SPHARM_ERR_DOMAIN; spharm_complex_f32 accepts theta = (float)M_PI
     * (it compares with the float pi). A C caller writing the natural (float)M_PI should
     * get the full sphere here too. (Reported as a library inconsistency.) */
    check_context("spharm_project_cone_f32 at angle (float)pi, the float nearest pi");
    {
        float cf[9] = {0}, below[9] = {0};
        const float up[3] = {0.0f, 1.0f, 0.0f};
        if (CHECK_INT(spharm_project_cone_f32(2, up, (float)TEST_PI, 1.0f, cf, 9), SPHARM_OK)) {
            CHECK_CLOSE(cf[0], sqrt(4 * TEST_PI), 1e-6);
        }
        /* The largest float below pi is accepted: a cap missing 1e-13 sr of the sphere. */
        CHECK_INT(spharm_project_cone_f32(2, up, 3.14159250f, 1.0f, below, 9), SPHARM_OK);
        CHECK_CLOSE(below[0], sqrt(4 * TEST_PI), 1e-6);
    }

    /* A sphere of radius r at distance D is the cone of half-angle asin(r / D). */
    for (d = 0; d < N_DIRS; d++) {
        const double rd[][2] = {{1.0, 10.0}, {0.5, 0.6}, {3.0, 3.001}, {1e-3, 1.0}};
        for (b = 0; b < 4; b++) {
            double s[81], cone[81];
            float sf[81], conef[81], df[3];
            const unsigned lmax = 8;
            check_context("spharm_project_sphere_light radius %g, distance %g, dir %lu",
                          rd[b][0], rd[b][1], (unsigned long)d);
            df[0] = (float)dirs[d][0];
            df[1] = (float)dirs[d][1];
            df[2] = (float)dirs[d][2];
            memset(s, 0, sizeof s);
            memset(cone, 0, sizeof cone);
            memset(sf, 0, sizeof sf);
            memset(conef, 0, sizeof conef);
            CHECK_INT(spharm_project_sphere_light_f64(lmax, dirs[d], rd[b][0], rd[b][1], 0.75,
                                                      s, 81),
                      SPHARM_OK);
            CHECK_INT(spharm_project_cone_f64(lmax, dirs[d], asin(rd[b][0] / rd[b][1]), 0.75,
                                              cone, 81),
                      SPHARM_OK);
            CHECK_INT(spharm_project_sphere_light_f32(lmax, df, (float)rd[b][0],
                                                      (float)rd[b][1], 0.75f, sf, 81),
                      SPHARM_OK);
            CHECK_INT(spharm_project_cone_f32(lmax, df,
                                              (float)asin((double)(float)rd[b][0] /
                                                          (double)(float)rd[b][1]),
                                              0.75f, conef, 81),
                      SPHARM_OK);
            for (k = 0; k < 81; k++) {
                CHECK_CLOSE_MSG(s[k], cone[k], 1e-14 * (1 + fabs(cone[k])), "k %lu",
                                (unsigned long)k);
                CHECK_CLOSE_MSG(sf[k], conef[k], 1e-6 * (1 + fabs(conef[k])), "f32 k %lu",
                                (unsigned long)k);
            }
        }
    }

    /* Hemisphere: sky above the plane w . up = 0, ground below, is the cap of angle pi/2
     * about up (sky) plus the one about -up (ground). */
    for (d = 0; d < N_DIRS; d++) {
        const double sg[][2] = {{1.0, 1.0}, {1.0, 0.0}, {0.0, 1.0}, {2.5, -0.5}};
        for (b = 0; b < 4; b++) {
            const unsigned lmax = 8;
            double h[81 + TAIL], want[81], down[3];
            float hf[81 + TAIL], df[3];
            check_context("spharm_project_hemisphere sky %g, ground %g, up %lu", sg[b][0],
                          sg[b][1], (unsigned long)d);
            down[0] = -dirs[d][0];
            down[1] = -dirs[d][1];
            down[2] = -dirs[d][2];
            df[0] = (float)dirs[d][0];
            df[1] = (float)dirs[d][1];
            df[2] = (float)dirs[d][2];
            for (k = 0; k < 81 + TAIL; k++) {
                h[k] = k < 81 ? 0.0 : SENTINEL;
                hf[k] = (float)h[k];
                if (k < 81) {
                    want[k] = 0.0;
                }
            }
            cap_coeffs(lmax, dirs[d], TEST_PI / 2, sg[b][0], want);
            cap_coeffs(lmax, down, TEST_PI / 2, sg[b][1], want);
            CHECK_INT(spharm_project_hemisphere_f64(lmax, dirs[d], sg[b][0], sg[b][1], h,
                                                    81 + TAIL),
                      SPHARM_OK);
            CHECK_INT(spharm_project_hemisphere_f32(lmax, df, (float)sg[b][0], (float)sg[b][1],
                                                    hf, 81 + TAIL),
                      SPHARM_OK);
            for (k = 0; k < 81; k++) {
                double scale = 2 * TEST_PI * (fabs(sg[b][0]) + fabs(sg[b][1])) *
                               band_norm(band_of(k));
                CHECK_CLOSE_MSG(h[k], want[k], 1e-13 * scale, "k %lu", (unsigned long)k);
                CHECK_CLOSE_MSG(hf[k], want[k], 2e-6 * scale, "f32 k %lu", (unsigned long)k);
            }
            for (k = 81; k < 81 + TAIL; k++) {
                CHECK(h[k] == SENTINEL && hf[k] == (float)SENTINEL);
            }
        }
    }
    check_context(NULL);
}

/* ---- spharm_project_fn --------------------------------------------------------------- */

/* f(w) = sum_k c_k Y_k(w) for k < nc, evaluated with spharm_eval_f64 (another buffer, so
 * calling back into spharm is allowed), or z when nc == 0. */
typedef struct {
    const double *c;
    size_t nc;
    unsigned lc;
    unsigned long calls;
    unsigned long not_unit;
} fn_ctx;

static void *fn_expected;
static unsigned long fn_wrong_ctx;

static double fn_eval(fn_ctx *c, const double d[3], double unit_tol)
{
    double y[81], f = 0.0;
    size_t k;
    c->calls++;
    if (fabs(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - 1.0) > unit_tol) {
        c->not_unit++;
    }
    if (c->nc == 0) {
        return d[2];
    }
    if (spharm_eval_f64(c->lc, d, y, 81) != SPHARM_OK) {
        return NAN;
    }
    for (k = 0; k < c->nc; k++) {
        f += c->c[k] * y[k];
    }
    return f;
}

static double fn_f64(const double *d, void *ctx)
{
    if (ctx != fn_expected) {
        fn_wrong_ctx++;
        return 0.0;
    }
    return fn_eval((fn_ctx *)ctx, d, 1e-14);
}

static float fn_f32(const float *d, void *ctx)
{
    double dd[3];
    if (ctx != fn_expected) {
        fn_wrong_ctx++;
        return 0.0f;
    }
    dd[0] = d[0];
    dd[1] = d[1];
    dd[2] = d[2];
    return (float)fn_eval((fn_ctx *)ctx, dd, 1e-6);
}

static double fn_const(const double *d, void *ctx)
{
    (void)d;
    if (ctx != NULL) {
        fn_wrong_ctx++;
    }
    return 2.0;
}

static void project_fn_tests(void)
{
    rng g = {31};
    double coef[25], out[289 + TAIL];
    float outf[289 + TAIL];
    size_t k;
    fn_ctx ctx;
    for (k = 0; k < 25; k++) {
        coef[k] = rng_range(&g, -1.0, 1.0);
    }
    fn_wrong_ctx = 0;

    /* f = z = sqrt(4 pi/3) Y10. */
    check_context("spharm_project_fn f = z, lmax 2, 4 nodes");
    ctx.c = coef;
    ctx.nc = 0;
    ctx.lc = 0;
    ctx.calls = 0;
    ctx.not_unit = 0;
    fn_expected = &ctx;
    for (k = 0; k < 9 + TAIL; k++) {
        out[k] = SENTINEL;
    }
    CHECK_INT(spharm_project_fn_f64(2, 4, fn_f64, &ctx, out, 9 + TAIL), SPHARM_OK);
    /* 2 nodes^2 calls to check every value, then 2 nodes^2 for the one sweep of orders. */
    CHECK_INT(ctx.calls, 2 * (2 * 4 * 4));
    for (k = 0; k < 9; k++) {
        CHECK_CLOSE_MSG(out[k], k == 2 ? sqrt(4 * TEST_PI / 3) : 0.0, 1e-14, "k %lu",
                        (unsigned long)k);
    }
    for (k = 9; k < 9 + TAIL; k++) {
        CHECK(out[k] == SENTINEL);
    }

    /* A band-limited f (l <= 4): exact when 2 nodes - 1 - lmax >= 4. */
    ctx.nc = 25;
    ctx.lc = 4;
    {
        const unsigned cases[][2] = {{4, 5}, {6, 6}, {8, 8}, {16, 11}};
        size_t i;
        for (i = 0; i < 4; i++) {
            unsigned lmax = cases[i][0], nodes = cases[i][1];
            size_t n = ncoeffs(lmax);
            unsigned long per = 2UL * nodes * nodes, sweeps, bits = 0;
            check_context("spharm_project_fn band-limited f (l <= 4), lmax %u, %u nodes", lmax,
                          nodes);
            for (k = 0; k < n + TAIL; k++) {
                out[k] = SENTINEL;
                outf[k] = (float)SENTINEL;
            }
            ctx.calls = 0;
            CHECK_INT(spharm_project_fn_f64(lmax, nodes, fn_f64, &ctx, out, n + TAIL),
                      SPHARM_OK);
            /* The check, then one sweep (up to 32 orders per sweep): 2 nodes^2 calls each. */
            CHECK_INT(ctx.calls, 2 * per);
            ctx.calls = 0;
            CHECK_INT(spharm_project_fn_f32(lmax, nodes, fn_f32, &ctx, outf, n + TAIL),
                      SPHARM_OK);
            /* Floats: the check, then a few passes of the outputs (about 2 log2(lmax)). */
            while ((1UL << bits) < lmax + 1UL) {
                bits++;
            }
            sweeps = ctx.calls / per;
            CHECK(ctx.calls % per == 0 && sweeps >= 2 && sweeps <= 2 + 2 * bits);
            for (k = 0; k < n; k++) {
                double want = k < 25 ? coef[k] : 0.0;
                CHECK_CLOSE_MSG(out[k], want, 1e-13, "k %lu", (unsigned long)k);
                CHECK_CLOSE_MSG(outf[k], want, 2e-6, "f32 k %lu", (unsigned long)k);
            }
            for (k = n; k < n + TAIL; k++) {
                CHECK(out[k] == SENTINEL && outf[k] == (float)SENTINEL);
            }
        }
    }
    check_context("spharm_project_fn callbacks");
    CHECK_INT(ctx.not_unit, 0); /* directions are unit */
    CHECK_INT(fn_wrong_ctx, 0); /* ctx passed through */
    /* ctx may be NULL. */
    CHECK_INT(spharm_project_fn_f64(1, 3, fn_const, NULL, out, 4), SPHARM_OK);
    CHECK_CLOSE(out[0], 2.0 * sqrt(4 * TEST_PI), 1e-13);
    CHECK_CLOSE(out[1], 0.0, 1e-14);
    CHECK_INT(fn_wrong_ctx, 0);
    check_context(NULL);
}

/* ---- spharm_project_samples ---------------------------------------------------------- */

static void project_samples_tests(void)
{
    enum { COUNT = 200 };
    const unsigned lmaxes[] = {0, 2, 5, 16};
    rng g = {77};
    double *sd = (double *)malloc(3 * COUNT * sizeof(double));
    double *sv = (double *)malloc(COUNT * sizeof(double));
    double *sw = (double *)malloc(COUNT * sizeof(double));
    float *sdf = (float *)malloc(3 * COUNT * sizeof(float));
    float *svf = (float *)malloc(COUNT * sizeof(float));
    float *swf = (float *)malloc(COUNT * sizeof(float));
    double y[289], out[289 + TAIL], want[289], bound[289];
    float outf[289 + TAIL];
    size_t a, i, k;
    if (!CHECK(sd && sv && sw && sdf && svf && swf)) {
        goto done;
    }
    for (i = 0; i < COUNT; i++) {
        double u[3], len = rng_range(&g, 0.1, 10.0);
        rng_unit(&g, u);
        for (k = 0; k < 3; k++) {
            sd[3 * i + k] = (double)(float)(u[k] * len); /* not unit; float-exact */
            sdf[3 * i + k] = (float)sd[3 * i + k];
        }
        sv[i] = (double)(float)rng_range(&g, -1.0, 3.0);
        sw[i] = (double)(float)(4 * TEST_PI / COUNT * rng_range(&g, 0.5, 1.5));
        svf[i] = (float)sv[i];
        swf[i] = (float)sw[i];
    }
    for (a = 0; a < sizeof lmaxes / sizeof lmaxes[0]; a++) {
        unsigned lmax = lmaxes[a];
        size_t n = ncoeffs(lmax);
        check_context("spharm_project_samples lmax %u, %d samples", lmax, COUNT);
        for (k = 0; k < n; k++) {
            want[k] = 0.0;
            bound[k] = 0.0;
        }
        for (i = 0; i < COUNT; i++) {
            CHECK_INT(spharm_eval_f64(lmax, sd + 3 * i, y, n), SPHARM_OK);
            for (k = 0; k < n; k++) {
                want[k] += sw[i] * sv[i] * y[k];
                bound[k] += fabs(sw[i] * sv[i]) * band_norm(band_of(k));
            }
        }
        for (k = 0; k < n + TAIL; k++) {
            out[k] = SENTINEL;
            outf[k] = (float)SENTINEL;
        }
        CHECK_INT(spharm_project_samples_f64(lmax, sd, sv, sw, COUNT, out, n + TAIL), SPHARM_OK);
        CHECK_INT(spharm_project_samples_f32(lmax, sdf, svf, swf, COUNT, outf, n + TAIL),
                  SPHARM_OK);
        for (k = 0; k < n; k++) {
            CHECK_CLOSE_MSG(out[k], want[k], 1e-14 * bound[k], "k %lu", (unsigned long)k);
            /* f32: the sum is in double, the basis at the float direction; one rounding */
            CHECK_CLOSE_MSG(outf[k], want[k], 1e-6 * bound[k] + 1e-6 * fabs(want[k]),
                            "f32 k %lu", (unsigned long)k);
        }
        for (k = n; k < n + TAIL; k++) {
            CHECK(out[k] == SENTINEL && outf[k] == (float)SENTINEL);
        }
    }
    /* The header's example: two opposite samples cancel in the odd bands. */
    check_context("spharm_project_samples, +z and -z");
    {
        const double d2[6] = {0.0, 0.0, 1.0, 0.0, 0.0, -1.0}, ones[2] = {1.0, 1.0};
        double c[4];
        CHECK_INT(spharm_project_samples_f64(1, d2, ones, ones, 2, c, 4), SPHARM_OK);
        CHECK_CLOSE(c[0], 2 * 0.5 * sqrt(1.0 / TEST_PI), 1e-16);
        CHECK_CLOSE(c[2], 0.0, 1e-16);
        /* No samples: all zero. */
        c[0] = SENTINEL;
        CHECK_INT(spharm_project_samples_f64(1, d2, ones, ones, 0, c, 4), SPHARM_OK);
        CHECK(c[0] == 0.0 && c[3] == 0.0);
    }
done:
    free(sd);
    free(sv);
    free(sw);
    free(sdf);
    free(svf);
    free(swf);
    check_context(NULL);
}

/* ---- spharm_project_cubemap ---------------------------------------------------------- */

/* The texel direction of the header (OpenGL): u = 2s - 1, v = 2t - 1. */
static void cube_dir(int face, double u, double v, double d[3])
{
    switch (face) {
    case 0: d[0] = 1.0; d[1] = -v; d[2] = -u; break;  /* +X */
    case 1: d[0] = -1.0; d[1] = -v; d[2] = u; break;  /* -X */
    case 2: d[0] = u; d[1] = 1.0; d[2] = v; break;    /* +Y */
    case 3: d[0] = u; d[1] = -1.0; d[2] = -v; break;  /* -Y */
    case 4: d[0] = u; d[1] = -v; d[2] = 1.0; break;   /* +Z */
    default: d[0] = -u; d[1] = -v; d[2] = -1.0; break; /* -Z */
    }
}

/* The solid angle of [u0, u1] x [v0, v1] on a cube face at distance 1. */
static double texel_solid_angle(double u0, double u1, double v0, double v1)
{
#define F_(u, v) atan2((u) * (v), sqrt((u) * (u) + (v) * (v) + 1.0))
    return F_(u1, v1) - F_(u0, v1) - F_(u1, v0) + F_(u0, v0);
#undef F_
}

/* The documented rule: sum over texels of value * Y_k(centre direction) * solid angle. */
static void cubemap_rule(unsigned lmax, unsigned size, const double *faces, unsigned ch,
                         double *out, double *bound)
{
    size_t n = ncoeffs(lmax), k, c;
    double *y = (double *)malloc(n * sizeof(double));
    unsigned f, i, j;
    double h = 2.0 / size;
    for (k = 0; k < n * ch; k++) {
        out[k] = 0.0;
        bound[k] = 0.0;
    }
    if (!CHECK(y != NULL)) {
        return;
    }
    for (f = 0; f < 6; f++) {
        for (j = 0; j < size; j++) {
            for (i = 0; i < size; i++) {
                double u0 = -1.0 + h * i, u1 = -1.0 + h * (i + 1);
                double v0 = -1.0 + h * j, v1 = -1.0 + h * (j + 1);
                double d[3], w = texel_solid_angle(u0, u1, v0, v1);
                cube_dir((int)f, 0.5 * (u0 + u1), 0.5 * (v0 + v1), d);
                CHECK_INT(spharm_eval_f64(lmax, d, y, n), SPHARM_OK);
                for (c = 0; c < ch; c++) {
                    double v = faces[(((size_t)f * size + j) * size + i) * ch + c];
                    for (k = 0; k < n; k++) {
                        out[c * n + k] += v * y[k] * w;
                        bound[c * n + k] += fabs(v) * w * band_norm(band_of(k));
                    }
                }
            }
        }
    }
    free(y);
}

static void cubemap_tests(void)
{
    const unsigned size = 32;
    const size_t texels = 6 * 32 * 32;
    double *faces = (double *)malloc(texels * 3 * sizeof(double));
    float *facesf = (float *)malloc(texels * 3 * sizeof(float));
    double out[3 * 121 + TAIL], want[3 * 121], bound[3 * 121], coef[25], y[25];
    float outf[3 * 121 + TAIL];
    rng g = {5};
    size_t q, k;
    unsigned f, i, j;
    double cmax = 0.0;
    if (!CHECK(faces != NULL && facesf != NULL)) {
        free(faces);
        free(facesf);
        return;
    }

    /* Constant faces: c_0 = sqrt(4 pi) * value (the solid angles sum to 4 pi); the cube's
     * symmetry cancels l = 1, 2 and every odd band. */
    check_context("spharm_project_cubemap constant 2.5, size 32, lmax 4");
    for (q = 0; q < texels; q++) {
        faces[q] = 2.5;
        facesf[q] = 2.5f;
    }
    CHECK_INT(spharm_project_cubemap_f64(4, size, faces, 1, out, 25), SPHARM_OK);
    CHECK_INT(spharm_project_cubemap_f32(4, size, facesf, 1, outf, 25), SPHARM_OK);
    CHECK_CLOSE(out[0], sqrt(4 * TEST_PI) * 2.5, 1e-13 * sqrt(4 * TEST_PI) * 2.5);
    CHECK_CLOSE(outf[0], sqrt(4 * TEST_PI) * 2.5, 2 * FLT_EPSILON * sqrt(4 * TEST_PI) * 2.5);
    for (k = 1; k < 9; k++) {
        CHECK_CLOSE_MSG(out[k], 0.0, 1e-13, "k %lu", (unsigned long)k);
        CHECK_CLOSE_MSG(outf[k], 0.0, 1e-6, "f32 k %lu", (unsigned long)k);
    }

    /* A band-limited function at the texel centres projects back to its coefficients. */
    check_context("spharm_project_cubemap band-limited function, size 32, lmax 6");
    for (k = 0; k < 25; k++) {
        coef[k] = rng_range(&g, -1.0, 1.0);
        if (fabs(coef[k]) > cmax) {
            cmax = fabs(coef[k]);
        }
    }
    for (f = 0; f < 6; f++) {
        double h = 2.0 / size;
        for (j = 0; j < size; j++) {
            for (i = 0; i < size; i++) {
                double d[3], v = 0.0;
                cube_dir((int)f, -1.0 + h * (i + 0.5), -1.0 + h * (j + 0.5), d);
                CHECK_INT(spharm_eval_f64(4, d, y, 25), SPHARM_OK);
                for (k = 0; k < 25; k++) {
                    v += coef[k] * y[k];
                }
                faces[((size_t)f * size + j) * size + i] = v;
                facesf[((size_t)f * size + j) * size + i] = (float)v;
            }
        }
    }
    CHECK_INT(spharm_project_cubemap_f64(6, size, faces, 1, out, 49), SPHARM_OK);
    CHECK_INT(spharm_project_cubemap_f32(6, size, facesf, 1, outf, 49), SPHARM_OK);
    for (k = 0; k < 49; k++) {
        double w = k < 25 ? coef[k] : 0.0;
        CHECK_CLOSE_MSG(out[k], w, 2e-3 * cmax, "k %lu", (unsigned long)k);
        CHECK_CLOSE_MSG(outf[k], w, 2e-3 * cmax, "f32 k %lu", (unsigned long)k);
    }

    /* Random faces, 3 channels, against the documented rule: face order, orientation,
     * layout, weights; lmax 10 has 3 x 121 outputs (several passes for floats). */
    {
        const unsigned cases[][3] = {{2, 4, 1}, {3, 5, 3}, {10, 3, 3}, {1, 1, 2}};
        size_t c;
        for (q = 0; q < texels * 3; q++) {
            faces[q] = rng_range(&g, -1.0, 4.0);
        }
        for (c = 0; c < 4; c++) {
            unsigned lmax = cases[c][0], sz = cases[c][1], ch = cases[c][2];
            size_t n = ncoeffs(lmax), np = 6 * (size_t)sz * sz * ch;
            check_context("spharm_project_cubemap lmax %u, size %u, %u channels vs the rule",
                          lmax, sz, ch);
            for (q = 0; q < np; q++) {
                facesf[q] = (float)faces[q];
            }
            for (q = 0; q < n * ch + TAIL; q++) {
                out[q] = SENTINEL;
                outf[q] = (float)SENTINEL;
            }
            CHECK_INT(spharm_project_cubemap_f64(lmax, sz, faces, ch, out, n * ch + TAIL),
                      SPHARM_OK);
            CHECK_INT(spharm_project_cubemap_f32(lmax, sz, facesf, ch, outf, n * ch + TAIL),
                      SPHARM_OK);
            cubemap_rule(lmax, sz, faces, ch, want, bound);
            for (q = 0; q < n * ch; q++) {
                CHECK_CLOSE_MSG(out[q], want[q], 1e-12 * bound[q], "channel %lu, k %lu",
                                (unsigned long)(q / n), (unsigned long)(q % n));
                CHECK_CLOSE_MSG(outf[q], want[q], 2e-6 * bound[q], "f32 channel %lu, k %lu",
                                (unsigned long)(q / n), (unsigned long)(q % n));
            }
            for (q = n * ch; q < n * ch + TAIL; q++) {
                CHECK(out[q] == SENTINEL && outf[q] == (float)SENTINEL);
            }
        }
    }
    free(faces);
    free(facesf);
    check_context(NULL);
}

/* ---- write-only outputs -------------------------------------------------------------- */

/* The header calls these outputs write-only ("may be uninitialized"): each call below gets
 * a fresh malloc'd buffer, never initialized, and the values are then used. Under
 * valgrind (run.sh valgrind) a read of an output element before the library wrote it is
 * reported as a use of an uninitialised value, and the run fails. */
static int all_finite_d(const double *p, size_t n)
{
    size_t i;
    int ok = 1;
    for (i = 0; i < n; i++) {
        ok &= isfinite(p[i]) != 0;
    }
    return ok;
}

static int all_finite_f(const float *p, size_t n)
{
    size_t i;
    int ok = 1;
    for (i = 0; i < n; i++) {
        ok &= isfinite(p[i]) != 0;
    }
    return ok;
}

static double wo_fn(const double *d, void *ctx)
{
    (void)ctx;
    return d[0] + 2.0 * d[2] * d[2];
}

static float wo_fn_f(const float *d, void *ctx)
{
    (void)ctx;
    return d[1];
}

static void write_only_outputs(void)
{
    const double sd[6] = {0.0, 0.0, 1.0, 0.3, 0.4, -0.5}, sv[2] = {1.0, 2.0},
                 sw[2] = {0.5, 0.25};
    const float sdf[6] = {0.0f, 0.0f, 1.0f, 0.3f, 0.4f, -0.5f}, svf[2] = {1.0f, 2.0f},
                swf[2] = {0.5f, 0.25f};
    double faces[6 * 3 * 3 * 2];
    float facesf[6 * 3 * 3 * 2];
    double *o = (double *)malloc(2 * 289 * sizeof(double));
    float *of = (float *)malloc(3 * 2 * 289 * sizeof(float));
    size_t i;
    for (i = 0; i < 6 * 3 * 3 * 2; i++) {
        faces[i] = 0.5 + 0.01 * (double)i;
        facesf[i] = (float)faces[i];
    }
    check_context("write-only outputs of the projections (uninitialized buffers)");
    if (CHECK(of != NULL)) {
        CHECK(spharm_project_fn_f32(16, 12, wo_fn_f, NULL, of, 289) == SPHARM_OK &&
              all_finite_f(of, 289));
        CHECK(spharm_project_samples_f32(16, sdf, svf, swf, 2, of + 289, 289) == SPHARM_OK &&
              all_finite_f(of + 289, 289));
        CHECK(spharm_project_cubemap_f32(16, 3, facesf, 2, of + 578, 2 * 289) == SPHARM_OK &&
              all_finite_f(of + 578, 2 * 289));
    }
    free(of);
    if (CHECK(o != NULL)) {
        CHECK(spharm_project_fn_f64(16, 12, wo_fn, NULL, o, 289) == SPHARM_OK &&
              all_finite_d(o, 289));
        free(o);
        o = (double *)malloc(2 * 289 * sizeof(double));
    }
    if (CHECK(o != NULL)) {
        CHECK(spharm_project_samples_f64(16, sd, sv, sw, 2, o, 289) == SPHARM_OK &&
              all_finite_d(o, 289));
        free(o);
        o = (double *)malloc(2 * 289 * sizeof(double));
    }
    if (CHECK(o != NULL)) {
        CHECK(spharm_project_cubemap_f64(16, 3, faces, 2, o, 2 * 289) == SPHARM_OK &&
              all_finite_d(o, 2 * 289));
    }
    free(o);
    check_context(NULL);
}

/* Ambient: only L00 changes, and the irradiance is pi * radiance at every normal. */
static void ambient_tests(void)
{
    double c[9] = {0.5, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
    CHECK_INT(spharm_project_ambient_f64(2, 2.0, c, 9), SPHARM_OK);
    CHECK_CLOSE(c[0], 0.5 + 2.0 * sqrt(4.0 * TEST_PI), 1e-14);
    CHECK_CLOSE(c[8], 0.8, 0.0);
    double zero[9] = {0}, e = 0.0;
    const double n[3] = {0.3, -0.4, 0.5};
    CHECK_INT(spharm_project_ambient_f64(2, 1.5, zero, 9), SPHARM_OK);
    CHECK_INT(spharm_irradiance_f64(2, zero, 9, n, &e), SPHARM_OK);
    CHECK_CLOSE(e, 1.5 * TEST_PI, 1e-14);
    float f[4] = {0, 0, 0, 0};
    CHECK_INT(spharm_project_ambient_f32(1, 1.0f, f, 4), SPHARM_OK);
    CHECK_CLOSE(f[0], sqrt(4.0 * TEST_PI), 1e-6);
    CHECK_INT(spharm_project_ambient_f32(1, NAN, f, 4), SPHARM_ERR_NON_FINITE);
    CHECK_INT(spharm_project_ambient_f64(2, 1.0, c, 8), SPHARM_ERR_BUFFER_TOO_SMALL);
    CHECK_INT(spharm_project_ambient_f64(2, 1.0, NULL, 9), SPHARM_ERR_NULL_POINTER);
    CHECK_CLOSE(f[0], sqrt(4.0 * TEST_PI), 1e-6);
}

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    analytic_lights();
    project_fn_tests();
    project_samples_tests();
    cubemap_tests();
    write_only_outputs();
    ambient_tests();
    return check_summary();
}
