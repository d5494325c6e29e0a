/*
 * Every error path of every function of include/spharm.h (spharm_rotate_* aside, tested
 * with its addition): NULL for each pointer, misaligned pointers, short buffers, lengths
 * too large for any buffer, |m| > l, |x| > 1, theta outside [0, pi], NaN and infinite
 * inputs, zero directions, band limits above 65535, callbacks returning NaN or infinity,
 * bad image sizes, and that nothing is written on any error: every output pointer points
 * into one sentinel-filled arena per precision, and after each failing call the whole
 * arena is checked untouched (in/out buffers such as coeffs live there too). Then the
 * status constants (values as documented, distinct, negative) and spharm_status_str.
 *
 * Usage: test_errors [data directory, unused]
 *
 * Some calls pass lengths far larger than the buffers behind the pointers (count near
 * SIZE_MAX / 9): the header promises these are rejected from the lengths alone, before
 * anything is read or written.
 */
#include <float.h>
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "data.h"
#include "spharm.h"

#define SENTINEL 12345.0
#define ARENA 4096

/* All outputs point into these. */
static double od[ARENA];
static float of[ARENA];

static void arm(void)
{
    size_t i;
    for (i = 0; i < ARENA; i++) {
        od[i] = SENTINEL;
        of[i] = (float)SENTINEL;
    }
}

static int intact(void)
{
    size_t i;
    for (i = 0; i < ARENA; i++) {
        if (od[i] != SENTINEL || of[i] != (float)SENTINEL) {
            return 0;
        }
    }
    return 1;
}

/* The call returns want and leaves every output untouched. */
#define ERR(want, call)                                                          \
    do {                                                                         \
        arm();                                                                   \
        CHECK_INT(call, want);                                                   \
        CHECK_MSG(intact(), "an output was written by the failing call %s", #call); \
    } while (0)

/* Pointers 1 byte (and, for double, 4 bytes) past an aligned address. */
#define MIS_D(p) ((double *)((char *)(p) + 1))
#define MIS4_D(p) ((double *)((char *)(p) + 4))
#define MIS_F(p) ((float *)((char *)(p) + 1))
#define MIS2_F(p) ((float *)((char *)(p) + 2))
#define MIS_CD(p) ((const double *)((const char *)(p) + 1))
#define MIS4_CD(p) ((const double *)((const char *)(p) + 4))
#define MIS_CF(p) ((const float *)((const char *)(p) + 1))
#define MIS2_CF(p) ((const float *)((const char *)(p) + 2))

/* Valid inputs, with room for the misaligned views. */
static const double dir[4] = {0.0, 0.6, 0.8, 0.0};
static const float dirf[4] = {0.0f, 0.6f, 0.8f, 0.0f};
static const double light[28] = {1.0, 0.5, -0.25, 0.125, 0.1, 0.2, 0.3, 0.4, 0.5,
                                  1.0, 0.5, -0.25, 0.125, 0.1, 0.2, 0.3, 0.4, 0.5,
                                  1.0, 0.5, -0.25, 0.125, 0.1, 0.2, 0.3, 0.4, 0.5};
static const float lightf[28] = {1.0f, 0.5f, -0.25f, 0.125f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f,
                                 1.0f, 0.5f, -0.25f, 0.125f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f,
                                 1.0f, 0.5f, -0.25f, 0.125f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f};

/* Four directions (12 values, plus one for misaligned views), the last one replaceable. */
static double dirs4[13];
static float dirs4f[13];

static void reset_dirs(void)
{
    size_t i;
    for (i = 0; i < 13; i++) {
        dirs4[i] = (double)(i % 3) + 0.5;
        dirs4f[i] = (float)dirs4[i];
    }
}

/* Bad direction components. */
static const double bad_d[] = {NAN, INFINITY, -INFINITY};
static const float bad_f[] = {NAN, INFINITY, -INFINITY};

/* ---- spharm_eval, spharm_eval_batch -------------------------------------------------- */

static void eval_errors(void)
{
    size_t i, c;
    const size_t huge = SIZE_MAX / 9 + 1; /* huge * 9 overflows size_t */
    double d[4];
    float f[4];
    check_context("spharm_eval_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_f64(2, NULL, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_f64(2, dir, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f64(2, MIS_CD(dir), od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f64(2, MIS4_CD(dir), od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f64(2, dir, MIS_D(od), 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f64(2, dir, MIS4_D(od), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f64(2, dir, od, 8));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f64(0, dir, od, 0));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f64(40, dir, od, 41 * 41 - 1));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f64(65535, dir, od, ARENA)); /* allowed lmax */
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_f64(65536, dir, od, ARENA));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_f64(70000, dir, od, ARENA));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_f64(UINT32_MAX, dir, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_f64(2, dir, od, SIZE_MAX));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_f64(2, dir, od, (size_t)PTRDIFF_MAX / 8 + 1));
    for (c = 0; c < 3; c++) {
        for (i = 0; i < 3; i++) {
            memcpy(d, dir, sizeof d);
            d[c] = bad_d[i];
            check_context("spharm_eval_f64 with component %lu = %g", (unsigned long)c,
                          bad_d[i]);
            ERR(SPHARM_ERR_NON_FINITE, spharm_eval_f64(2, d, od, 9));
            ERR(SPHARM_ERR_NON_FINITE, spharm_eval_f64(8, d, od, 81));
        }
    }
    check_context("spharm_eval_f64 at zero directions");
    d[0] = d[1] = d[2] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_f64(2, d, od, 9));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_f64(10, d, od, 121));
    d[1] = -0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_f64(3, d, od, 16));

    check_context("spharm_eval_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_f32(2, NULL, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_f32(2, dirf, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f32(2, MIS_CF(dirf), of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f32(2, MIS2_CF(dirf), of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f32(2, dirf, MIS_F(of), 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_f32(2, dirf, MIS2_F(of), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f32(2, dirf, of, 8));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f32(0, dirf, of, 0));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f32(40, dirf, of, 41 * 41 - 1));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f32(65535, dirf, of, ARENA));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_f32(65536, dirf, of, ARENA));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_f32(70000, dirf, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_f32(2, dirf, of, SIZE_MAX));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_f32(2, dirf, of, (size_t)PTRDIFF_MAX / 4 + 1));
    for (c = 0; c < 3; c++) {
        for (i = 0; i < 3; i++) {
            memcpy(f, dirf, sizeof f);
            f[c] = bad_f[i];
            check_context("spharm_eval_f32 with component %lu = %g", (unsigned long)c,
                          (double)bad_f[i]);
            ERR(SPHARM_ERR_NON_FINITE, spharm_eval_f32(2, f, of, 9));
            ERR(SPHARM_ERR_NON_FINITE, spharm_eval_f32(8, f, of, 81));
        }
    }
    check_context("spharm_eval_f32 at zero directions");
    f[0] = f[1] = f[2] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_f32(2, f, of, 9));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_f32(10, f, of, 121));

    reset_dirs();
    check_context("spharm_eval_batch_f64, 4 directions");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_batch_f64(2, NULL, 4, od, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_batch_f64(2, dirs4, 4, NULL, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_batch_f64(2, MIS_CD(dirs4), 4, od, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_batch_f64(2, dirs4, 4, MIS_D(od), 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_batch_f64(2, dirs4, 4, MIS4_D(od), 36));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_batch_f64(2, dirs4, 4, od, 35));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_batch_f64(5, dirs4, 4, od, 4 * 36 - 1));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_batch_f64(0, dirs4, 1, od, 0));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_batch_f64(70000, dirs4, 4, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_batch_f64(2, dirs4, 4, od, SIZE_MAX));
    check_context("spharm_eval_batch_f64 with count*3 or count*(lmax+1)^2 overflowing");
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_batch_f64(2, dirs4, huge, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_batch_f64(2, dirs4, SIZE_MAX, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_batch_f64(0, dirs4, SIZE_MAX / 3 + 1, od, ARENA));
    /* count * 3 doubles is a valid length here; count * 2^32 overflows. */
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_eval_batch_f64(65535, dirs4, ((size_t)1 << 32) + 1, od, ARENA));
    for (i = 0; i < 3; i++) {
        check_context("spharm_eval_batch_f64 with the last direction's z = %g", bad_d[i]);
        reset_dirs();
        dirs4[11] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_eval_batch_f64(2, dirs4, 4, od, 36));
        ERR(SPHARM_ERR_NON_FINITE, spharm_eval_batch_f64(6, dirs4, 4, od, 4 * 49));
        dirs4[11] = 1.0;
        dirs4[0] = bad_d[i];
        check_context("spharm_eval_batch_f64 with the first direction's x = %g", bad_d[i]);
        ERR(SPHARM_ERR_NON_FINITE, spharm_eval_batch_f64(6, dirs4, 4, od, 4 * 49));
    }
    check_context("spharm_eval_batch_f64 with a zero last direction");
    reset_dirs();
    dirs4[9] = dirs4[10] = dirs4[11] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_batch_f64(2, dirs4, 4, od, 36));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_batch_f64(6, dirs4, 4, od, 4 * 49));
    /* The same batch without its last (zero) direction is fine. */
    CHECK_INT(spharm_eval_batch_f64(2, dirs4, 3, od, 27), SPHARM_OK);

    reset_dirs();
    check_context("spharm_eval_batch_f32, 4 directions");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_batch_f32(2, NULL, 4, of, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_batch_f32(2, dirs4f, 4, NULL, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_batch_f32(2, MIS_CF(dirs4f), 4, of, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_batch_f32(2, dirs4f, 4, MIS_F(of), 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_batch_f32(2, dirs4f, 4, MIS2_F(of), 36));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_batch_f32(2, dirs4f, 4, of, 35));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_batch_f32(5, dirs4f, 4, of, 4 * 36 - 1));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_batch_f32(70000, dirs4f, 4, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_batch_f32(2, dirs4f, 4, of, SIZE_MAX));
    check_context("spharm_eval_batch_f32 with count*3 or count*(lmax+1)^2 overflowing");
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_batch_f32(2, dirs4f, huge, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_batch_f32(2, dirs4f, SIZE_MAX, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_eval_batch_f32(65535, dirs4f, ((size_t)1 << 32) + 1, of, ARENA));
    for (i = 0; i < 3; i++) {
        check_context("spharm_eval_batch_f32 with the last direction's z = %g",
                      (double)bad_f[i]);
        reset_dirs();
        dirs4f[11] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_eval_batch_f32(2, dirs4f, 4, of, 36));
        ERR(SPHARM_ERR_NON_FINITE, spharm_eval_batch_f32(6, dirs4f, 4, of, 4 * 49));
    }
    check_context("spharm_eval_batch_f32 with a zero last direction");
    reset_dirs();
    dirs4f[9] = dirs4f[10] = dirs4f[11] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_batch_f32(2, dirs4f, 4, of, 36));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_eval_batch_f32(6, dirs4f, 4, of, 4 * 49));
    check_context(NULL);
}

/* ---- spharm_legendre, spharm_legendre_norm, spharm_complex, spharm_lambert ----------- */

static void scalar_errors(void)
{
    const double above_one = 1.0000000000000002; /* nextafter(1, 2) */
    const float above_onef = 1.00000012f;
    const double above_pi = 3.1415926535897936;  /* nextafter(pi, 4) */
    const float above_pif = 3.14159298f;         /* nextafterf((float)pi, 4) */
    size_t i;

    check_context("spharm_legendre_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_legendre_f64(3, 1, 0.5, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_f64(3, 1, 0.5, MIS_D(od)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_f64(3, 1, 0.5, MIS4_D(od)));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f64(2, 3, 0.5, od));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f64(2, -3, 0.5, od));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f64(0, 1, 0.5, od));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f64(5, INT32_MIN, 0.5, od));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f64(5, INT32_MAX, 0.5, od));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_f64(3, 1, above_one, od));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_f64(3, 1, -above_one, od));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_f64(3, 0, 2.0, od));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_f64(3, 0, -DBL_MAX, od));
    for (i = 0; i < 3; i++) {
        ERR(SPHARM_ERR_NON_FINITE, spharm_legendre_f64(3, 1, bad_d[i], od));
    }
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_f64(65536, 0, 0.5, od));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_f64(70000, 0, 0.5, od));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_f64(UINT32_MAX, 0, 0.5, od));
    ERR(SPHARM_ERR_OVERFLOW, spharm_legendre_f64(200, 150, 0.1, od));
    ERR(SPHARM_ERR_OVERFLOW, spharm_legendre_f64(151, 151, 0.0, od));
    ERR(SPHARM_ERR_OVERFLOW, spharm_legendre_f64(65535, 65535, 0.0, od));

    check_context("spharm_legendre_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_legendre_f32(3, 1, 0.5f, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_f32(3, 1, 0.5f, MIS_F(of)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_f32(3, 1, 0.5f, MIS2_F(of)));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f32(2, 3, 0.5f, of));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f32(2, -3, 0.5f, of));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_f32(5, INT32_MIN, 0.5f, of));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_f32(3, 1, above_onef, of));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_f32(3, 1, -above_onef, of));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_f32(3, 0, -FLT_MAX, of));
    for (i = 0; i < 3; i++) {
        ERR(SPHARM_ERR_NON_FINITE, spharm_legendre_f32(3, 1, bad_f[i], of));
    }
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_f32(65536, 0, 0.5f, of));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_f32(70000, 0, 0.5f, of));
    ERR(SPHARM_ERR_OVERFLOW, spharm_legendre_f32(40, 40, 0.0f, of));
    ERR(SPHARM_ERR_OVERFLOW, spharm_legendre_f32(200, 150, 0.1f, of));

    check_context("spharm_legendre_norm_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_legendre_norm_f64(3, 1, 0.5, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_norm_f64(3, 1, 0.5, MIS_D(od)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_norm_f64(3, 1, 0.5, MIS4_D(od)));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_norm_f64(2, 3, 0.5, od));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_norm_f64(2, -3, 0.5, od));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_norm_f64(5, INT32_MIN, 0.5, od));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_norm_f64(3, 1, above_one, od));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_norm_f64(3, 1, -1.5, od));
    for (i = 0; i < 3; i++) {
        ERR(SPHARM_ERR_NON_FINITE, spharm_legendre_norm_f64(3, 1, bad_d[i], od));
    }
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_norm_f64(65536, 0, 0.5, od));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_norm_f64(70000, 0, 0.5, od));

    check_context("spharm_legendre_norm_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_legendre_norm_f32(3, 1, 0.5f, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_norm_f32(3, 1, 0.5f, MIS_F(of)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_legendre_norm_f32(3, 1, 0.5f, MIS2_F(of)));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_norm_f32(2, 3, 0.5f, of));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_legendre_norm_f32(2, -3, 0.5f, of));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_norm_f32(3, 1, above_onef, of));
    ERR(SPHARM_ERR_DOMAIN, spharm_legendre_norm_f32(3, 1, -1.5f, of));
    for (i = 0; i < 3; i++) {
        ERR(SPHARM_ERR_NON_FINITE, spharm_legendre_norm_f32(3, 1, bad_f[i], of));
    }
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_legendre_norm_f32(70000, 0, 0.5f, of));

    check_context("spharm_complex_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_complex_f64(2, 1, 0.5, 0.5, NULL, od + 1));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_complex_f64(2, 1, 0.5, 0.5, od, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_complex_f64(2, 1, 0.5, 0.5, MIS_D(od), od + 2));
    ERR(SPHARM_ERR_MISALIGNED, spharm_complex_f64(2, 1, 0.5, 0.5, od, MIS_D(od + 2)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_complex_f64(2, 1, 0.5, 0.5, od, MIS4_D(od + 2)));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_complex_f64(2, 3, 0.5, 0.5, od, od + 1));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_complex_f64(2, -3, 0.5, 0.5, od, od + 1));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_complex_f64(0, INT32_MIN, 0.5, 0.5, od, od + 1));
    ERR(SPHARM_ERR_DOMAIN, spharm_complex_f64(2, 1, -0.1, 0.5, od, od + 1));
    ERR(SPHARM_ERR_DOMAIN, spharm_complex_f64(2, 1, -1e-300, 0.5, od, od + 1));
    ERR(SPHARM_ERR_DOMAIN, spharm_complex_f64(2, 1, above_pi, 0.5, od, od + 1));
    ERR(SPHARM_ERR_DOMAIN, spharm_complex_f64(2, 1, 4.0, 0.5, od, od + 1));
    for (i = 0; i < 3; i++) {
        ERR(SPHARM_ERR_NON_FINITE, spharm_complex_f64(2, 1, bad_d[i], 0.5, od, od + 1));
        ERR(SPHARM_ERR_NON_FINITE, spharm_complex_f64(2, 1, 0.5, bad_d[i], od, od + 1));
    }
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_complex_f64(65536, 0, 0.5, 0.5, od, od + 1));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_complex_f64(70000, 0, 0.5, 0.5, od, od + 1));

    check_context("spharm_complex_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_complex_f32(2, 1, 0.5f, 0.5f, NULL, of + 1));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_complex_f32(2, 1, 0.5f, 0.5f, of, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_complex_f32(2, 1, 0.5f, 0.5f, MIS_F(of), of + 2));
    ERR(SPHARM_ERR_MISALIGNED, spharm_complex_f32(2, 1, 0.5f, 0.5f, of, MIS2_F(of + 2)));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_complex_f32(2, 3, 0.5f, 0.5f, of, of + 1));
    ERR(SPHARM_ERR_BAD_ORDER, spharm_complex_f32(2, -3, 0.5f, 0.5f, of, of + 1));
    ERR(SPHARM_ERR_DOMAIN, spharm_complex_f32(2, 1, -0.1f, 0.5f, of, of + 1));
    ERR(SPHARM_ERR_DOMAIN, spharm_complex_f32(2, 1, above_pif, 0.5f, of, of + 1));
    for (i = 0; i < 3; i++) {
        ERR(SPHARM_ERR_NON_FINITE, spharm_complex_f32(2, 1, bad_f[i], 0.5f, of, of + 1));
        ERR(SPHARM_ERR_NON_FINITE, spharm_complex_f32(2, 1, 0.5f, bad_f[i], of, of + 1));
    }
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_complex_f32(70000, 0, 0.5f, 0.5f, of, of + 1));

    check_context("spharm_lambert_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lambert_f64(2, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lambert_f64(2, MIS_D(od)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lambert_f64(2, MIS4_D(od)));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_lambert_f64(65536, od));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_lambert_f64(70000, od));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_lambert_f64(UINT32_MAX, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lambert_f32(2, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lambert_f32(2, MIS_F(of)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lambert_f32(2, MIS2_F(of)));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_lambert_f32(65536, of));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_lambert_f32(70000, of));
    check_context(NULL);
}

/* ---- spharm_irradiance, spharm_project_directional ----------------------------------- */

static void irradiance_errors(void)
{
    double l9[10], n3[4];
    float l9f[10], n3f[4];
    size_t i, c;
    check_context("spharm_irradiance_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_f64(2, NULL, 9, dir, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_f64(2, light, 9, NULL, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_f64(2, light, 9, dir, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f64(2, MIS_CD(light), 9, dir, od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f64(2, light, 9, MIS_CD(dir), od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f64(2, light, 9, dir, MIS_D(od)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f64(2, light, 9, dir, MIS4_D(od)));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_f64(2, light, 8, dir, od));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_f64(0, light, 0, dir, od));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_f64(5, light, 27, dir, od));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_irradiance_f64(70000, light, 27, dir, od));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_irradiance_f64(2, light, SIZE_MAX, dir, od));
    for (i = 0; i < 3; i++) {
        check_context("spharm_irradiance_f64 with a %g coefficient or normal", bad_d[i]);
        memcpy(l9, light, sizeof l9);
        l9[8] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_f64(2, l9, 9, dir, od));
        l9[8] = 0.0;
        l9[0] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_f64(1, l9, 4, dir, od));
        for (c = 0; c < 3; c++) {
            memcpy(n3, dir, sizeof n3);
            n3[c] = bad_d[i];
            ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_f64(2, light, 9, n3, od));
            ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_f64(4, light, 25, n3, od));
        }
    }
    check_context("spharm_irradiance_f64 with a zero normal");
    n3[0] = n3[1] = n3[2] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_irradiance_f64(2, light, 9, n3, od));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_irradiance_f64(4, light, 27, n3, od));
    /* A NaN past (lmax+1)^2 is not read. */
    memcpy(l9, light, sizeof l9);
    l9[9] = NAN;
    CHECK_INT(spharm_irradiance_f64(2, l9, 10, dir, od), SPHARM_OK);

    check_context("spharm_irradiance_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_f32(2, NULL, 9, dirf, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_f32(2, lightf, 9, NULL, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_f32(2, lightf, 9, dirf, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f32(2, MIS_CF(lightf), 9, dirf, of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f32(2, lightf, 9, MIS_CF(dirf), of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f32(2, lightf, 9, dirf, MIS_F(of)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_f32(2, lightf, 9, dirf, MIS2_F(of)));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_f32(2, lightf, 8, dirf, of));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_f32(5, lightf, 27, dirf, of));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_irradiance_f32(70000, lightf, 27, dirf, of));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_irradiance_f32(2, lightf, SIZE_MAX, dirf, of));
    for (i = 0; i < 3; i++) {
        check_context("spharm_irradiance_f32 with a %g coefficient or normal",
                      (double)bad_f[i]);
        memcpy(l9f, lightf, sizeof l9f);
        l9f[4] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_f32(2, l9f, 9, dirf, of));
        for (c = 0; c < 3; c++) {
            memcpy(n3f, dirf, sizeof n3f);
            n3f[c] = bad_f[i];
            ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_f32(2, lightf, 9, n3f, of));
        }
    }
    check_context("spharm_irradiance_f32 with a zero normal");
    n3f[0] = n3f[1] = n3f[2] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_irradiance_f32(2, lightf, 9, n3f, of));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_irradiance_f32(4, lightf, 27, n3f, of));

    /* coeffs is read and written: the arena is its contents, checked unchanged. */
    check_context("spharm_project_directional_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_directional_f64(2, NULL, 1.0, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_directional_f64(2, dir, 1.0, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_directional_f64(2, MIS_CD(dir), 1.0, od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_directional_f64(2, dir, 1.0, MIS_D(od), 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_directional_f64(2, dir, 1.0, MIS4_D(od), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_directional_f64(2, dir, 1.0, od, 8));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_directional_f64(7, dir, 1.0, od, 63));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_directional_f64(70000, dir, 1.0, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_directional_f64(2, dir, 1.0, od, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_directional_f64 with intensity or dir %g", bad_d[i]);
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_directional_f64(2, dir, bad_d[i], od, 9));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_directional_f64(9, dir, bad_d[i], od, 100));
        for (c = 0; c < 3; c++) {
            memcpy(n3, dir, sizeof n3);
            n3[c] = bad_d[i];
            ERR(SPHARM_ERR_NON_FINITE, spharm_project_directional_f64(2, n3, 1.0, od, 9));
            ERR(SPHARM_ERR_NON_FINITE, spharm_project_directional_f64(9, n3, 1.0, od, 100));
        }
    }
    check_context("spharm_project_directional_f64 with a zero dir");
    n3[0] = n3[1] = n3[2] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_directional_f64(2, n3, 1.0, od, 9));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_directional_f64(9, n3, 1.0, od, 100));

    check_context("spharm_project_directional_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_directional_f32(2, NULL, 1.0f, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_directional_f32(2, dirf, 1.0f, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_directional_f32(2, MIS_CF(dirf), 1.0f, of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_directional_f32(2, dirf, 1.0f, MIS_F(of), 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_directional_f32(2, dirf, 1.0f, MIS2_F(of), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_directional_f32(2, dirf, 1.0f, of, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_project_directional_f32(70000, dirf, 1.0f, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_directional_f32(2, dirf, 1.0f, of, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_directional_f32 with intensity or dir %g",
                      (double)bad_f[i]);
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_directional_f32(2, dirf, bad_f[i], of, 9));
        for (c = 0; c < 3; c++) {
            memcpy(n3f, dirf, sizeof n3f);
            n3f[c] = bad_f[i];
            ERR(SPHARM_ERR_NON_FINITE, spharm_project_directional_f32(2, n3f, 1.0f, of, 9));
        }
    }
    check_context("spharm_project_directional_f32 with a zero dir");
    n3f[0] = n3f[1] = n3f[2] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_directional_f32(2, n3f, 1.0f, of, 9));
    check_context(NULL);
}

/* ---- spharm_zonal_coeffs, spharm_convolve ------------------------------------------- */

static unsigned long calls;

static double k_one(double x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return 1.0;
}
static double k_nan(double x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return NAN;
}
static double k_inf(double x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return INFINITY;
}
static double k_neg_inf(double x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return -INFINITY;
}
/* NaN only on part of the interval (some nodes). */
static double k_nan_above_half(double x, void *ctx)
{
    (void)ctx;
    calls++;
    return x > 0.5 ? NAN : x;
}
static float kf_one(float x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return 1.0f;
}
static float kf_nan(float x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return NAN;
}
static float kf_inf(float x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return INFINITY;
}
static float kf_neg_inf(float x, void *ctx)
{
    (void)x;
    (void)ctx;
    calls++;
    return -INFINITY;
}
static float kf_nan_above_half(float x, void *ctx)
{
    (void)ctx;
    calls++;
    return x > 0.5f ? NAN : x;
}

static void zonal_convolve_errors(void)
{
    double kern[12], kern_bad[12];
    float kernf[12], kern_badf[12];
    size_t i;
    for (i = 0; i < 12; i++) {
        kern[i] = 1.0 / (1.0 + (double)i);
        kernf[i] = (float)kern[i];
    }

    check_context("spharm_zonal_coeffs_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_zonal_coeffs_f64(4, NULL, NULL, od, 5));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_zonal_coeffs_f64(4, k_one, NULL, NULL, 5));
    ERR(SPHARM_ERR_MISALIGNED, spharm_zonal_coeffs_f64(4, k_one, NULL, MIS_D(od), 5));
    ERR(SPHARM_ERR_MISALIGNED, spharm_zonal_coeffs_f64(4, k_one, NULL, MIS4_D(od), 5));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_zonal_coeffs_f64(4, k_one, NULL, od, 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_zonal_coeffs_f64(0, k_one, NULL, od, 0));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_zonal_coeffs_f64(70000, k_one, NULL, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_zonal_coeffs_f64(4, k_one, NULL, od, SIZE_MAX));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f64(4, k_nan, NULL, od, 5));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f64(4, k_inf, NULL, od, 5));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f64(4, k_neg_inf, NULL, od, 5));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f64(4, k_nan_above_half, NULL, od, 5));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f64(100, k_nan_above_half, NULL, od, 101));
    /* No callback is made for an argument error. */
    calls = 0;
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_zonal_coeffs_f64(4, k_one, NULL, od, 4));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_zonal_coeffs_f64(70000, k_nan, NULL, od, ARENA));
    CHECK_INT(calls, 0);

    check_context("spharm_zonal_coeffs_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_zonal_coeffs_f32(4, NULL, NULL, of, 5));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_zonal_coeffs_f32(4, kf_one, NULL, NULL, 5));
    ERR(SPHARM_ERR_MISALIGNED, spharm_zonal_coeffs_f32(4, kf_one, NULL, MIS_F(of), 5));
    ERR(SPHARM_ERR_MISALIGNED, spharm_zonal_coeffs_f32(4, kf_one, NULL, MIS2_F(of), 5));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_zonal_coeffs_f32(4, kf_one, NULL, of, 4));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_zonal_coeffs_f32(70000, kf_one, NULL, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_zonal_coeffs_f32(4, kf_one, NULL, of, SIZE_MAX));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f32(4, kf_nan, NULL, of, 5));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f32(4, kf_inf, NULL, of, 5));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f32(4, kf_neg_inf, NULL, of, 5));
    ERR(SPHARM_ERR_CALLBACK, spharm_zonal_coeffs_f32(4, kf_nan_above_half, NULL, of, 5));
    calls = 0;
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_zonal_coeffs_f32(4, kf_one, NULL, of, 4));
    CHECK_INT(calls, 0);

    /* coeffs lives in the arena (read and written); the kernel is an input. */
    check_context("spharm_convolve_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_convolve_f64(3, NULL, 16, kern, 4));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_convolve_f64(3, od, 16, NULL, 4));
    ERR(SPHARM_ERR_MISALIGNED, spharm_convolve_f64(3, MIS_D(od), 16, kern, 4));
    ERR(SPHARM_ERR_MISALIGNED, spharm_convolve_f64(3, MIS4_D(od), 16, kern, 4));
    ERR(SPHARM_ERR_MISALIGNED, spharm_convolve_f64(3, od, 16, MIS_CD(kern), 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_convolve_f64(3, od, 15, kern, 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_convolve_f64(3, od, 16, kern, 3));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_convolve_f64(0, od, 0, kern, 1));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_convolve_f64(0, od, 1, kern, 0));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_convolve_f64(70000, od, ARENA, kern, 12));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_convolve_f64(3, od, SIZE_MAX, kern, 4));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_convolve_f64(3, od, 16, kern, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        check_context("spharm_convolve_f64 with kernel value %g", bad_d[i]);
        memcpy(kern_bad, kern, sizeof kern);
        kern_bad[3] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_convolve_f64(3, od, 16, kern_bad, 4));
        kern_bad[3] = 1.0;
        kern_bad[0] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_convolve_f64(10, od, 121, kern_bad, 12));
    }

    check_context("spharm_convolve_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_convolve_f32(3, NULL, 16, kernf, 4));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_convolve_f32(3, of, 16, NULL, 4));
    ERR(SPHARM_ERR_MISALIGNED, spharm_convolve_f32(3, MIS_F(of), 16, kernf, 4));
    ERR(SPHARM_ERR_MISALIGNED, spharm_convolve_f32(3, MIS2_F(of), 16, kernf, 4));
    ERR(SPHARM_ERR_MISALIGNED, spharm_convolve_f32(3, of, 16, MIS_CF(kernf), 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_convolve_f32(3, of, 15, kernf, 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_convolve_f32(3, of, 16, kernf, 3));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_convolve_f32(70000, of, ARENA, kernf, 12));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_convolve_f32(3, of, SIZE_MAX, kernf, 4));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_convolve_f32(3, of, 16, kernf, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        check_context("spharm_convolve_f32 with kernel value %g", (double)bad_f[i]);
        memcpy(kern_badf, kernf, sizeof kernf);
        kern_badf[3] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_convolve_f32(3, of, 16, kern_badf, 4));
    }
    check_context(NULL);
}

/* ---- spharm_project_equirect --------------------------------------------------------- */

static void equirect_errors(void)
{
    enum { W = 8, H = 4, C = 2 };
    double pix[W * H * C + 1];
    float pixf[W * H * C + 1];
    const uint32_t big = (uint32_t)1 << 31;
    size_t i;
    int st;
    for (i = 0; i < W * H * C + 1; i++) {
        pix[i] = 0.5 + (double)(i % 5);
        pixf[i] = (float)pix[i];
    }
    check_context("spharm_project_equirect_f64, 8 x 4 x 2 at lmax 2");
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f64(2, 0, H, pix, C, od, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f64(2, W, 0, pix, C, od, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f64(2, W, H, pix, 0, od, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f64(2, 0, 0, NULL, 0, NULL, 0));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f64(2, UINT32_MAX, UINT32_MAX, pix,
                                                          SIZE_MAX, od, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f64(2, big, big, pix, 4, od, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_equirect_f64(2, W, H, NULL, C, od, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_equirect_f64(2, W, H, pix, C, NULL, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_equirect_f64(2, W, H, MIS_CD(pix), C, od, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_equirect_f64(2, W, H, pix, C, MIS_D(od), 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_equirect_f64(2, W, H, pix, C, MIS4_D(od), 18));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_equirect_f64(2, W, H, pix, C, od, 17));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_equirect_f64(2, W, H, pix, C, od, 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_equirect_f64(20, W, H, pix, C, od, 882 - 1));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_equirect_f64(70000, W, H, pix, C, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_equirect_f64(2, W, H, pix, C, od, SIZE_MAX));
    /* 2^63 pixels fit size_t but not in bytes: BAD_LENGTH by the check of every pointer
     * (the BAD_IMAGE docs name only the size_t overflow; either says "too many"). */
    arm();
    st = spharm_project_equirect_f64(2, big, big, pix, 2, od, 18);
    CHECK_MSG(st == SPHARM_ERR_BAD_LENGTH || st == SPHARM_ERR_BAD_IMAGE, "got %d", (int)st);
    CHECK(intact());
    for (i = 0; i < 3; i++) {
        double keep;
        check_context("spharm_project_equirect_f64 with a %g pixel", bad_d[i]);
        keep = pix[W * H * C - 1];
        pix[W * H * C - 1] = bad_d[i]; /* the last value of the last pixel */
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_equirect_f64(2, W, H, pix, C, od, 18));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_equirect_f64(12, W, H, pix, C, od, 338));
        pix[W * H * C - 1] = keep;
        pix[0] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_equirect_f64(2, W, H, pix, C, od, 18));
        pix[0] = keep;
    }
    /* The image is otherwise valid. */
    CHECK_INT(spharm_project_equirect_f64(2, W, H, pix, C, od, 18), SPHARM_OK);

    check_context("spharm_project_equirect_f32, 8 x 4 x 2 at lmax 2");
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f32(2, 0, H, pixf, C, of, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f32(2, W, 0, pixf, C, of, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f32(2, W, H, pixf, 0, of, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f32(2, UINT32_MAX, UINT32_MAX, pixf,
                                                          SIZE_MAX, of, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_equirect_f32(2, big, big, pixf, 4, of, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_equirect_f32(2, W, H, NULL, C, of, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_equirect_f32(2, W, H, pixf, C, NULL, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_equirect_f32(2, W, H, MIS_CF(pixf), C, of, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_equirect_f32(2, W, H, pixf, C, MIS_F(of), 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_equirect_f32(2, W, H, pixf, C, MIS2_F(of), 18));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_equirect_f32(2, W, H, pixf, C, of, 17));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_project_equirect_f32(70000, W, H, pixf, C, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_equirect_f32(2, W, H, pixf, C, of, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        float keep;
        check_context("spharm_project_equirect_f32 with a %g pixel", (double)bad_f[i]);
        keep = pixf[W * H * C - 1];
        pixf[W * H * C - 1] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_equirect_f32(2, W, H, pixf, C, of, 18));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_equirect_f32(12, W, H, pixf, C, of, 338));
        pixf[W * H * C - 1] = keep;
    }
    CHECK_INT(spharm_project_equirect_f32(2, W, H, pixf, C, of, 18), SPHARM_OK);
    check_context(NULL);
}

/* ---- the l <= 2 fast paths ---------------------------------------------------------- */

static void fast_path_errors(void)
{
    const size_t huge9 = SIZE_MAX / 9 + 1; /* * 9 overflows */
    const size_t huge3 = SIZE_MAX / 3 + 1; /* * 3 overflows */
    static const double xs[5] = {0.0, 1.0, 0.0, 0.6, 0.0};
    static const double ys[5] = {0.0, 0.0, 1.0, 0.8, 0.0};
    static const double zs[5] = {1.0, 0.0, 0.0, 0.0, 0.0};
    static const float xsf[5] = {0.0f, 1.0f, 0.0f, 0.6f, 0.0f};
    static const float ysf[5] = {0.0f, 0.0f, 1.0f, 0.8f, 0.0f};
    static const float zsf[5] = {1.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    reset_dirs();

    check_context("spharm_eval_l2_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_f64(NULL, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_f64(dir, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f64(MIS_CD(dir), od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f64(MIS4_CD(dir), od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f64(dir, MIS_D(od)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f64(dir, MIS4_D(od)));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_f32(NULL, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_f32(dirf, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f32(MIS_CF(dirf), of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f32(MIS2_CF(dirf), of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f32(dirf, MIS_F(of)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_f32(dirf, MIS2_F(of)));

    check_context("spharm_eval_l2_batch_f64 / _f32, 4 directions");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_batch_f64(NULL, 4, od, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_batch_f64(dirs4, 4, NULL, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_batch_f64(MIS_CD(dirs4), 4, od, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_batch_f64(dirs4, 4, MIS_D(od), 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_batch_f64(dirs4, 4, MIS4_D(od), 36));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_l2_batch_f64(dirs4, 4, od, 35));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_l2_batch_f64(dirs4, 1, od, 0));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_batch_f64(dirs4, huge9, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_batch_f64(dirs4, SIZE_MAX, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_batch_f64(dirs4, 4, od, SIZE_MAX));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_batch_f32(NULL, 4, of, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_batch_f32(dirs4f, 4, NULL, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_batch_f32(MIS_CF(dirs4f), 4, of, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_batch_f32(dirs4f, 4, MIS_F(of), 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_batch_f32(dirs4f, 4, MIS2_F(of), 36));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_l2_batch_f32(dirs4f, 4, of, 35));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_batch_f32(dirs4f, huge9, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_batch_f32(dirs4f, SIZE_MAX, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_batch_f32(dirs4f, 4, of, SIZE_MAX));

    check_context("spharm_eval_l2_soa_f64 / _f32, 4 directions");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f64(NULL, ys, zs, 4, od, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f64(xs, NULL, zs, 4, od, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f64(xs, ys, NULL, 4, od, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f64(xs, ys, zs, 4, NULL, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f64(MIS_CD(xs), ys, zs, 4, od, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f64(xs, MIS_CD(ys), zs, 4, od, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f64(xs, ys, MIS4_CD(zs), 4, od, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f64(xs, ys, zs, 4, MIS_D(od), 36));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_l2_soa_f64(xs, ys, zs, 4, od, 35));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_l2_soa_f64(xs, ys, zs, 1, od, 8));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_soa_f64(xs, ys, zs, huge9, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_soa_f64(xs, ys, zs, SIZE_MAX, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_soa_f64(xs, ys, zs, 4, od, SIZE_MAX));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f32(NULL, ysf, zsf, 4, of, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f32(xsf, NULL, zsf, 4, of, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f32(xsf, ysf, NULL, 4, of, 36));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_eval_l2_soa_f32(xsf, ysf, zsf, 4, NULL, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f32(MIS_CF(xsf), ysf, zsf, 4, of, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f32(xsf, MIS2_CF(ysf), zsf, 4, of, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f32(xsf, ysf, MIS_CF(zsf), 4, of, 36));
    ERR(SPHARM_ERR_MISALIGNED, spharm_eval_l2_soa_f32(xsf, ysf, zsf, 4, MIS_F(of), 36));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_l2_soa_f32(xsf, ysf, zsf, 4, of, 35));
    /* huge9 floats are a valid length; huge9 * 9 is not. */
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_soa_f32(xsf, ysf, zsf, huge9, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_soa_f32(xsf, ysf, zsf, SIZE_MAX, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_eval_l2_soa_f32(xsf, ysf, zsf, 4, of, SIZE_MAX));

    check_context("spharm_irradiance_l2_rgb_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_f64(NULL, dir, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_f64(light, NULL, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_f64(light, dir, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f64(MIS_CD(light), dir, od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f64(light, MIS_CD(dir), od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f64(light, dir, MIS_D(od)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f64(light, dir, MIS4_D(od)));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_f32(NULL, dirf, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_f32(lightf, NULL, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_f32(lightf, dirf, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f32(MIS_CF(lightf), dirf, of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f32(lightf, MIS_CF(dirf), of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f32(lightf, dirf, MIS_F(of)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_l2_rgb_f32(lightf, dirf, MIS2_F(of)));

    check_context("spharm_irradiance_l2_rgb_batch_f64 / _f32, 4 normals");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_batch_f64(NULL, dirs4, 4, od, 12));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_batch_f64(light, NULL, 4, od, 12));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_l2_rgb_batch_f64(light, dirs4, 4, NULL, 12));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_l2_rgb_batch_f64(MIS_CD(light), dirs4, 4, od, 12));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_l2_rgb_batch_f64(light, MIS_CD(dirs4), 4, od, 12));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_l2_rgb_batch_f64(light, dirs4, 4, MIS_D(od), 12));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL,
        spharm_irradiance_l2_rgb_batch_f64(light, dirs4, 4, od, 11));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_l2_rgb_batch_f64(light, dirs4, 1, od, 2));
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_irradiance_l2_rgb_batch_f64(light, dirs4, huge3, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_irradiance_l2_rgb_batch_f64(light, dirs4, huge9, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_irradiance_l2_rgb_batch_f64(light, dirs4, 4, od, SIZE_MAX));
    ERR(SPHARM_ERR_NULL_POINTER,
        spharm_irradiance_l2_rgb_batch_f32(NULL, dirs4f, 4, of, 12));
    ERR(SPHARM_ERR_NULL_POINTER,
        spharm_irradiance_l2_rgb_batch_f32(lightf, NULL, 4, of, 12));
    ERR(SPHARM_ERR_NULL_POINTER,
        spharm_irradiance_l2_rgb_batch_f32(lightf, dirs4f, 4, NULL, 12));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_l2_rgb_batch_f32(MIS_CF(lightf), dirs4f, 4, of, 12));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_l2_rgb_batch_f32(lightf, MIS2_CF(dirs4f), 4, of, 12));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_l2_rgb_batch_f32(lightf, dirs4f, 4, MIS_F(of), 12));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL,
        spharm_irradiance_l2_rgb_batch_f32(lightf, dirs4f, 4, of, 11));
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_irradiance_l2_rgb_batch_f32(lightf, dirs4f, huge3, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_irradiance_l2_rgb_batch_f32(lightf, dirs4f, huge9, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH,
        spharm_irradiance_l2_rgb_batch_f32(lightf, dirs4f, 4, of, SIZE_MAX));
    check_context(NULL);
}

/* ---- analytic lights, callback and sample projections, cube maps --------------------- */

static unsigned long fcalls;

static double f_one(const double *d, void *ctx)
{
    (void)d;
    (void)ctx;
    fcalls++;
    return 1.0;
}
static double f_nan(const double *d, void *ctx)
{
    (void)d;
    (void)ctx;
    fcalls++;
    return NAN;
}
static double f_inf(const double *d, void *ctx)
{
    (void)d;
    (void)ctx;
    fcalls++;
    return INFINITY;
}
static double f_neg_inf_upper(const double *d, void *ctx)
{
    (void)ctx;
    fcalls++;
    return d[2] > 0.5 ? -INFINITY : d[2];
}
static float ff_one(const float *d, void *ctx)
{
    (void)d;
    (void)ctx;
    fcalls++;
    return 1.0f;
}
static float ff_nan(const float *d, void *ctx)
{
    (void)d;
    (void)ctx;
    fcalls++;
    return NAN;
}
static float ff_inf_upper(const float *d, void *ctx)
{
    (void)ctx;
    fcalls++;
    return d[2] > 0.5f ? INFINITY : d[2];
}

static void projection_errors(void)
{
    const double above_pi = 3.1415926535897936;
    double n3[4];
    float n3f[4];
    size_t i, c;

    check_context("spharm_project_cone_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cone_f64(2, NULL, 0.5, 1.0, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cone_f64(2, dir, 0.5, 1.0, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cone_f64(2, MIS_CD(dir), 0.5, 1.0, od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cone_f64(2, dir, 0.5, 1.0, MIS_D(od), 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cone_f64(2, dir, 0.5, 1.0, MIS4_D(od), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_cone_f64(2, dir, 0.5, 1.0, od, 8));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_cone_f64(6, dir, 0.5, 1.0, od, 48));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_cone_f64(70000, dir, 0.5, 1.0, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_cone_f64(2, dir, 0.5, 1.0, od, SIZE_MAX));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_cone_f64(2, dir, 0.0, 1.0, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_cone_f64(2, dir, -0.5, 1.0, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_cone_f64(2, dir, above_pi, 1.0, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_cone_f64(8, dir, 4.0, 1.0, od, 81));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_cone_f64 with angle, radiance or dir %g", bad_d[i]);
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cone_f64(2, dir, bad_d[i], 1.0, od, 9));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cone_f64(2, dir, 0.5, bad_d[i], od, 9));
        for (c = 0; c < 3; c++) {
            memcpy(n3, dir, sizeof n3);
            n3[c] = bad_d[i];
            ERR(SPHARM_ERR_NON_FINITE, spharm_project_cone_f64(2, n3, 0.5, 1.0, od, 9));
            ERR(SPHARM_ERR_NON_FINITE, spharm_project_cone_f64(8, n3, 0.5, 1.0, od, 81));
        }
    }
    check_context("spharm_project_cone_f64 with a zero dir");
    n3[0] = n3[1] = n3[2] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_cone_f64(2, n3, 0.5, 1.0, od, 9));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_cone_f64(8, n3, 0.5, 1.0, od, 81));

    check_context("spharm_project_cone_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cone_f32(2, NULL, 0.5f, 1.0f, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cone_f32(2, dirf, 0.5f, 1.0f, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cone_f32(2, MIS_CF(dirf), 0.5f, 1.0f, of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cone_f32(2, dirf, 0.5f, 1.0f, MIS2_F(of), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_cone_f32(2, dirf, 0.5f, 1.0f, of, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_cone_f32(70000, dirf, 0.5f, 1.0f, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_cone_f32(2, dirf, 0.5f, 1.0f, of, SIZE_MAX));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_cone_f32(2, dirf, 0.0f, 1.0f, of, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_cone_f32(2, dirf, 3.2f, 1.0f, of, 9));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_cone_f32 with angle, radiance or dir %g",
                      (double)bad_f[i]);
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cone_f32(2, dirf, bad_f[i], 1.0f, of, 9));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cone_f32(2, dirf, 0.5f, bad_f[i], of, 9));
        memcpy(n3f, dirf, sizeof n3f);
        n3f[1] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cone_f32(2, n3f, 0.5f, 1.0f, of, 9));
    }
    n3f[0] = n3f[1] = n3f[2] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_cone_f32(2, n3f, 0.5f, 1.0f, of, 9));

    check_context("spharm_project_sphere_light_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_sphere_light_f64(2, NULL, 1, 2, 1, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_sphere_light_f64(2, dir, 1, 2, 1, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_sphere_light_f64(2, MIS_CD(dir), 1, 2, 1, od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_sphere_light_f64(2, dir, 1, 2, 1, MIS_D(od), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_sphere_light_f64(2, dir, 1, 2, 1, od, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_project_sphere_light_f64(70000, dir, 1, 2, 1, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_sphere_light_f64(2, dir, 1, 2, 1, od, SIZE_MAX));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_sphere_light_f64(2, dir, 0.0, 2.0, 1.0, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_sphere_light_f64(2, dir, -1.0, 2.0, 1.0, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_sphere_light_f64(2, dir, 2.0, 2.0, 1.0, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_sphere_light_f64(2, dir, 3.0, 2.0, 1.0, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_sphere_light_f64(2, dir, 1.0, 0.0, 1.0, od, 9));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_sphere_light_f64 with an argument %g", bad_d[i]);
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_sphere_light_f64(2, dir, bad_d[i], 2.0, 1.0, od, 9));
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_sphere_light_f64(2, dir, 1.0, bad_d[i], 1.0, od, 9));
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_sphere_light_f64(2, dir, 1.0, 2.0, bad_d[i], od, 9));
        memcpy(n3, dir, sizeof n3);
        n3[0] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_sphere_light_f64(2, n3, 1.0, 2.0, 1.0, od, 9));
    }
    n3[0] = n3[1] = n3[2] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_sphere_light_f64(2, n3, 1.0, 2.0, 1.0, od, 9));

    check_context("spharm_project_sphere_light_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_sphere_light_f32(2, NULL, 1, 2, 1, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_sphere_light_f32(2, dirf, 1, 2, 1, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_project_sphere_light_f32(2, MIS_CF(dirf), 1, 2, 1, of, 9));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_project_sphere_light_f32(2, dirf, 1, 2, 1, MIS_F(of), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_sphere_light_f32(2, dirf, 1, 2, 1, of, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_project_sphere_light_f32(70000, dirf, 1, 2, 1, of, ARENA));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_sphere_light_f32(2, dirf, 2.0f, 2.0f, 1.0f, of, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_sphere_light_f32(2, dirf, 0.0f, 2.0f, 1.0f, of, 9));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_sphere_light_f32 with an argument %g",
                      (double)bad_f[i]);
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_sphere_light_f32(2, dirf, bad_f[i], 2.0f, 1.0f, of, 9));
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_sphere_light_f32(2, dirf, 1.0f, bad_f[i], 1.0f, of, 9));
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_sphere_light_f32(2, dirf, 1.0f, 2.0f, bad_f[i], of, 9));
    }
    n3f[0] = n3f[1] = n3f[2] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR,
        spharm_project_sphere_light_f32(2, n3f, 1.0f, 2.0f, 1.0f, of, 9));

    check_context("spharm_project_hemisphere_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_hemisphere_f64(2, NULL, 1.0, 0.5, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_hemisphere_f64(2, dir, 1.0, 0.5, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_hemisphere_f64(2, MIS_CD(dir), 1.0, 0.5, od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_hemisphere_f64(2, dir, 1.0, 0.5, MIS4_D(od), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_hemisphere_f64(2, dir, 1.0, 0.5, od, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_project_hemisphere_f64(70000, dir, 1.0, 0.5, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_hemisphere_f64(2, dir, 1.0, 0.5, od, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_hemisphere_f64 with sky, ground or up %g", bad_d[i]);
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_hemisphere_f64(2, dir, bad_d[i], 0.5, od, 9));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_hemisphere_f64(2, dir, 1.0, bad_d[i], od, 9));
        memcpy(n3, dir, sizeof n3);
        n3[2] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_hemisphere_f64(2, n3, 1.0, 0.5, od, 9));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_hemisphere_f64(7, n3, 1.0, 0.5, od, 64));
    }
    n3[0] = n3[1] = n3[2] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_hemisphere_f64(2, n3, 1.0, 0.5, od, 9));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_hemisphere_f64(7, n3, 1.0, 0.5, od, 64));

    check_context("spharm_project_hemisphere_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_hemisphere_f32(2, NULL, 1.0f, 0.5f, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_hemisphere_f32(2, dirf, 1.0f, 0.5f, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_project_hemisphere_f32(2, MIS2_CF(dirf), 1.0f, 0.5f, of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_hemisphere_f32(2, dirf, 1.0f, 0.5f, MIS_F(of), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_hemisphere_f32(2, dirf, 1.0f, 0.5f, of, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_project_hemisphere_f32(70000, dirf, 1.0f, 0.5f, of, ARENA));
    for (i = 0; i < 3; i++) {
        check_context("spharm_project_hemisphere_f32 with sky or ground %g", (double)bad_f[i]);
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_hemisphere_f32(2, dirf, bad_f[i], 0.5f, of, 9));
        ERR(SPHARM_ERR_NON_FINITE,
            spharm_project_hemisphere_f32(2, dirf, 1.0f, bad_f[i], of, 9));
    }
    n3f[0] = n3f[1] = n3f[2] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_hemisphere_f32(2, n3f, 1.0f, 0.5f, of, 9));

    check_context("spharm_project_fn_f64");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_fn_f64(2, 4, NULL, NULL, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_fn_f64(2, 4, f_one, NULL, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_fn_f64(2, 4, f_one, NULL, MIS_D(od), 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_fn_f64(2, 4, f_one, NULL, MIS4_D(od), 9));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_fn_f64(2, 4, f_one, NULL, od, SIZE_MAX));
    fcalls = 0;
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_fn_f64(2, 4, f_one, NULL, od, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_fn_f64(70000, 4, f_one, NULL, od, ARENA));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_fn_f64(2, 0, f_one, NULL, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_fn_f64(2, (1u << 24) + 1, f_one, NULL, od, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_fn_f64(2, UINT32_MAX, f_one, NULL, od, 9));
    CHECK_INT(fcalls, 0); /* no callback for an argument error */
    ERR(SPHARM_ERR_CALLBACK, spharm_project_fn_f64(2, 4, f_nan, NULL, od, 9));
    ERR(SPHARM_ERR_CALLBACK, spharm_project_fn_f64(2, 4, f_inf, NULL, od, 9));
    ERR(SPHARM_ERR_CALLBACK, spharm_project_fn_f64(2, 4, f_neg_inf_upper, NULL, od, 9));
    /* lmax 15: every value is checked before anything is written, so out is untouched. */
    ERR(SPHARM_ERR_CALLBACK, spharm_project_fn_f64(15, 9, f_neg_inf_upper, NULL, od, 256));

    check_context("spharm_project_fn_f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_fn_f32(2, 4, NULL, NULL, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_fn_f32(2, 4, ff_one, NULL, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_fn_f32(2, 4, ff_one, NULL, MIS_F(of), 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_fn_f32(2, 4, ff_one, NULL, MIS2_F(of), 9));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_fn_f32(2, 4, ff_one, NULL, of, SIZE_MAX));
    fcalls = 0;
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_fn_f32(2, 4, ff_one, NULL, of, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_fn_f32(70000, 4, ff_one, NULL, of, ARENA));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_fn_f32(2, 0, ff_one, NULL, of, 9));
    ERR(SPHARM_ERR_DOMAIN, spharm_project_fn_f32(2, (1u << 24) + 1, ff_one, NULL, of, 9));
    CHECK_INT(fcalls, 0);
    ERR(SPHARM_ERR_CALLBACK, spharm_project_fn_f32(2, 4, ff_nan, NULL, of, 9));
    ERR(SPHARM_ERR_CALLBACK, spharm_project_fn_f32(2, 4, ff_inf_upper, NULL, of, 9));
    ERR(SPHARM_ERR_CALLBACK, spharm_project_fn_f32(15, 9, ff_inf_upper, NULL, of, 256));
    check_context(NULL);
}

static void samples_cubemap_errors(void)
{
    double sd[13], sv[5], sw[5], faces[6 * 4 * 2 + 1];
    float sdf[13], svf[5], swf[5], facesf[6 * 4 * 2 + 1];
    const size_t huge = SIZE_MAX / 3 + 1;
    size_t i;
    for (i = 0; i < 13; i++) {
        sd[i] = (double)(i % 3) - 0.5;
        sdf[i] = (float)sd[i];
    }
    for (i = 0; i < 5; i++) {
        sv[i] = sw[i] = 1.0 + (double)i;
        svf[i] = swf[i] = (float)sv[i];
    }
    for (i = 0; i < 6 * 4 * 2 + 1; i++) {
        faces[i] = 0.25 * (double)i;
        facesf[i] = (float)faces[i];
    }

    check_context("spharm_project_samples_f64, 4 samples");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f64(2, NULL, sv, sw, 4, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f64(2, sd, NULL, sw, 4, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f64(2, sd, sv, NULL, 4, od, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f64(2, sd, sv, sw, 4, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f64(2, MIS_CD(sd), sv, sw, 4, od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f64(2, sd, MIS_CD(sv), sw, 4, od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f64(2, sd, sv, MIS4_CD(sw), 4, od, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f64(2, sd, sv, sw, 4, MIS_D(od), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_samples_f64(2, sd, sv, sw, 4, od, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_samples_f64(70000, sd, sv, sw, 4, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_samples_f64(2, sd, sv, sw, 4, od, SIZE_MAX));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_samples_f64(2, sd, sv, sw, huge, od, 9));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_samples_f64(2, sd, sv, sw, SIZE_MAX, od, 9));
    for (i = 0; i < 3; i++) {
        double keep;
        check_context("spharm_project_samples_f64 with a %g in the last sample", bad_d[i]);
        keep = sd[11];
        sd[11] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_samples_f64(2, sd, sv, sw, 4, od, 9));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_samples_f64(16, sd, sv, sw, 4, od, 289));
        sd[11] = keep;
        keep = sv[3];
        sv[3] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_samples_f64(2, sd, sv, sw, 4, od, 9));
        sv[3] = keep;
        keep = sw[3];
        sw[3] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_samples_f64(2, sd, sv, sw, 4, od, 9));
        sw[3] = keep;
    }
    check_context("spharm_project_samples_f64 with a zero last direction");
    sd[9] = sd[10] = sd[11] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_samples_f64(2, sd, sv, sw, 4, od, 9));
    CHECK_INT(spharm_project_samples_f64(2, sd, sv, sw, 3, od, 9), SPHARM_OK);

    check_context("spharm_project_samples_f32, 4 samples");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f32(2, NULL, svf, swf, 4, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f32(2, sdf, NULL, swf, 4, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f32(2, sdf, svf, NULL, 4, of, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_samples_f32(2, sdf, svf, swf, 4, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f32(2, MIS_CF(sdf), svf, swf, 4, of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f32(2, sdf, MIS_CF(svf), swf, 4, of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f32(2, sdf, svf, MIS2_CF(swf), 4, of, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_samples_f32(2, sdf, svf, swf, 4, MIS_F(of), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_samples_f32(2, sdf, svf, swf, 4, of, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_project_samples_f32(70000, sdf, svf, swf, 4, of, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_samples_f32(2, sdf, svf, swf, huge, of, 9));
    for (i = 0; i < 3; i++) {
        float keep;
        check_context("spharm_project_samples_f32 with a %g in the last sample",
                      (double)bad_f[i]);
        keep = sdf[11];
        sdf[11] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_samples_f32(2, sdf, svf, swf, 4, of, 9));
        sdf[11] = keep;
        keep = svf[3];
        svf[3] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_samples_f32(2, sdf, svf, swf, 4, of, 9));
        svf[3] = keep;
        keep = swf[3];
        swf[3] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_samples_f32(2, sdf, svf, swf, 4, of, 9));
        swf[3] = keep;
    }
    sdf[9] = sdf[10] = sdf[11] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_project_samples_f32(2, sdf, svf, swf, 4, of, 9));

    check_context("spharm_project_cubemap_f64, size 2, 2 channels");
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_cubemap_f64(2, 0, faces, 2, od, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_cubemap_f64(2, 2, faces, 0, od, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_cubemap_f64(2, 0, NULL, 0, NULL, 0));
    ERR(SPHARM_ERR_BAD_IMAGE,
        spharm_project_cubemap_f64(2, UINT32_MAX, faces, SIZE_MAX, od, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cubemap_f64(2, 2, NULL, 2, od, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cubemap_f64(2, 2, faces, 2, NULL, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cubemap_f64(2, 2, MIS_CD(faces), 2, od, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cubemap_f64(2, 2, faces, 2, MIS4_D(od), 18));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_cubemap_f64(2, 2, faces, 2, od, 17));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_cubemap_f64(2, 2, faces, 2, od, 9));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_cubemap_f64(70000, 2, faces, 2, od, ARENA));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_project_cubemap_f64(2, 2, faces, 2, od, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        double keep = faces[6 * 4 * 2 - 1];
        check_context("spharm_project_cubemap_f64 with a %g texel", bad_d[i]);
        faces[6 * 4 * 2 - 1] = bad_d[i]; /* -Z, last texel, last channel */
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cubemap_f64(2, 2, faces, 2, od, 18));
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cubemap_f64(12, 2, faces, 2, od, 338));
        faces[6 * 4 * 2 - 1] = keep;
    }
    CHECK_INT(spharm_project_cubemap_f64(2, 2, faces, 2, od, 18), SPHARM_OK);

    check_context("spharm_project_cubemap_f32, size 2, 2 channels");
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_cubemap_f32(2, 0, facesf, 2, of, 18));
    ERR(SPHARM_ERR_BAD_IMAGE, spharm_project_cubemap_f32(2, 2, facesf, 0, of, 18));
    ERR(SPHARM_ERR_BAD_IMAGE,
        spharm_project_cubemap_f32(2, UINT32_MAX, facesf, SIZE_MAX, of, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cubemap_f32(2, 2, NULL, 2, of, 18));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_project_cubemap_f32(2, 2, facesf, 2, NULL, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cubemap_f32(2, 2, MIS_CF(facesf), 2, of, 18));
    ERR(SPHARM_ERR_MISALIGNED, spharm_project_cubemap_f32(2, 2, facesf, 2, MIS2_F(of), 18));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_project_cubemap_f32(2, 2, facesf, 2, of, 17));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_project_cubemap_f32(70000, 2, facesf, 2, of, ARENA));
    for (i = 0; i < 3; i++) {
        float keep = facesf[0];
        check_context("spharm_project_cubemap_f32 with a %g texel", (double)bad_f[i]);
        facesf[0] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_project_cubemap_f32(2, 2, facesf, 2, of, 18));
        facesf[0] = keep;
    }
    check_context(NULL);
}

/* ---- irradiance batch, exit radiance, coefficient vectors, shader packing ------------ */

static void coeff_errors(void)
{
    double nb[13], lb[28], a[20], b[20];
    float nbf[13], lbf[28], af[20], bf[20];
    const size_t huge = SIZE_MAX / 3 + 1;
    size_t i;
    reset_dirs();
    for (i = 0; i < 20; i++) {
        a[i] = b[i] = 0.5 + (double)i;
        af[i] = bf[i] = (float)a[i];
    }

    check_context("spharm_irradiance_batch_f64, 4 normals");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_batch_f64(2, NULL, 9, dirs4, 4, od, 4));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_batch_f64(2, light, 9, NULL, 4, od, 4));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_batch_f64(2, light, 9, dirs4, 4, NULL, 4));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_batch_f64(2, MIS_CD(light), 9, dirs4, 4, od, 4));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_batch_f64(2, light, 9, MIS4_CD(dirs4), 4, od, 4));
    ERR(SPHARM_ERR_MISALIGNED, spharm_irradiance_batch_f64(2, light, 9, dirs4, 4, MIS_D(od), 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_batch_f64(2, light, 8, dirs4, 4, od, 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_irradiance_batch_f64(2, light, 9, dirs4, 4, od, 3));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_irradiance_batch_f64(70000, light, 27, dirs4, 4, od, 4));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_irradiance_batch_f64(2, light, 9, dirs4, huge, od, 4));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_irradiance_batch_f64(2, light, 9, dirs4, 4, od, SIZE_MAX));
    for (i = 0; i < 3; i++) {
        check_context("spharm_irradiance_batch_f64 with a %g coefficient or normal", bad_d[i]);
        memcpy(lb, light, sizeof lb);
        lb[8] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_batch_f64(2, lb, 9, dirs4, 4, od, 4));
        memcpy(nb, dirs4, sizeof nb);
        nb[11] = bad_d[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_batch_f64(2, light, 9, nb, 4, od, 4));
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_batch_f64(4, light, 25, nb, 4, od, 4));
    }
    check_context("spharm_irradiance_batch_f64 with a zero last normal");
    memcpy(nb, dirs4, sizeof nb);
    nb[9] = nb[10] = nb[11] = 0.0;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_irradiance_batch_f64(2, light, 9, nb, 4, od, 4));
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_irradiance_batch_f64(4, light, 25, nb, 4, od, 4));

    check_context("spharm_irradiance_batch_f32, 4 normals");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_batch_f32(2, NULL, 9, dirs4f, 4, of, 4));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_batch_f32(2, lightf, 9, NULL, 4, of, 4));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_irradiance_batch_f32(2, lightf, 9, dirs4f, 4, NULL, 4));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_batch_f32(2, MIS_CF(lightf), 9, dirs4f, 4, of, 4));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_batch_f32(2, lightf, 9, MIS_CF(dirs4f), 4, of, 4));
    ERR(SPHARM_ERR_MISALIGNED,
        spharm_irradiance_batch_f32(2, lightf, 9, dirs4f, 4, MIS2_F(of), 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL,
        spharm_irradiance_batch_f32(2, lightf, 8, dirs4f, 4, of, 4));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL,
        spharm_irradiance_batch_f32(2, lightf, 9, dirs4f, 4, of, 3));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE,
        spharm_irradiance_batch_f32(70000, lightf, 27, dirs4f, 4, of, 4));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_irradiance_batch_f32(2, lightf, 9, dirs4f, huge, of, 4));
    for (i = 0; i < 3; i++) {
        check_context("spharm_irradiance_batch_f32 with a %g coefficient or normal",
                      (double)bad_f[i]);
        memcpy(lbf, lightf, sizeof lbf);
        lbf[0] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_batch_f32(2, lbf, 9, dirs4f, 4, of, 4));
        memcpy(nbf, dirs4f, sizeof nbf);
        nbf[10] = bad_f[i];
        ERR(SPHARM_ERR_NON_FINITE, spharm_irradiance_batch_f32(2, lightf, 9, nbf, 4, of, 4));
    }
    memcpy(nbf, dirs4f, sizeof nbf);
    nbf[9] = nbf[10] = nbf[11] = 0.0f;
    ERR(SPHARM_ERR_ZERO_VECTOR, spharm_irradiance_batch_f32(2, lightf, 9, nbf, 4, of, 4));

    check_context("spharm_lambert_exit_radiance_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lambert_exit_radiance_f64(0.5, 1.0, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lambert_exit_radiance_f64(0.5, 1.0, MIS_D(od)));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lambert_exit_radiance_f64(0.5, 1.0, MIS4_D(od)));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lambert_exit_radiance_f32(0.5f, 1.0f, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lambert_exit_radiance_f32(0.5f, 1.0f, MIS_F(of)));
    for (i = 0; i < 3; i++) {
        ERR(SPHARM_ERR_NON_FINITE, spharm_lambert_exit_radiance_f64(bad_d[i], 1.0, od));
        ERR(SPHARM_ERR_NON_FINITE, spharm_lambert_exit_radiance_f64(0.5, bad_d[i], od));
        ERR(SPHARM_ERR_NON_FINITE, spharm_lambert_exit_radiance_f32(bad_f[i], 1.0f, of));
        ERR(SPHARM_ERR_NON_FINITE, spharm_lambert_exit_radiance_f32(0.5f, bad_f[i], of));
    }

    /* a lives in the arena where it is written (add, scale, lerp); b is an input. */
    check_context("spharm_dot_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_dot_f64(2, NULL, 9, b, 9, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_dot_f64(2, a, 9, NULL, 9, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_dot_f64(2, a, 9, b, 9, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_dot_f64(2, MIS_CD(a), 9, b, 9, od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_dot_f64(2, a, 9, MIS4_CD(b), 9, od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_dot_f64(2, a, 9, b, 9, MIS_D(od)));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_dot_f64(2, a, 8, b, 9, od));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_dot_f64(2, a, 9, b, 8, od));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_dot_f64(0, a, 0, b, 1, od));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_dot_f64(70000, a, 20, b, 20, od));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_dot_f64(2, a, SIZE_MAX, b, 9, od));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_dot_f64(2, a, 9, b, SIZE_MAX, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_dot_f32(2, NULL, 9, bf, 9, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_dot_f32(2, af, 9, NULL, 9, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_dot_f32(2, af, 9, bf, 9, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_dot_f32(2, MIS_CF(af), 9, bf, 9, of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_dot_f32(2, af, 9, MIS2_CF(bf), 9, of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_dot_f32(2, af, 9, bf, 9, MIS_F(of)));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_dot_f32(2, af, 8, bf, 9, of));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_dot_f32(2, af, 9, bf, 8, of));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_dot_f32(70000, af, 20, bf, 20, of));

    check_context("spharm_add_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_add_f64(2, NULL, 9, b, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_add_f64(2, od, 9, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_add_f64(2, MIS_D(od), 9, b, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_add_f64(2, od, 9, MIS_CD(b), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_add_f64(2, od, 8, b, 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_add_f64(2, od, 9, b, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_add_f64(70000, od, ARENA, b, 20));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_add_f64(2, od, SIZE_MAX, b, 9));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_add_f64(2, od, 9, b, SIZE_MAX));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_add_f32(2, NULL, 9, bf, 9));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_add_f32(2, of, 9, NULL, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_add_f32(2, MIS2_F(of), 9, bf, 9));
    ERR(SPHARM_ERR_MISALIGNED, spharm_add_f32(2, of, 9, MIS_CF(bf), 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_add_f32(2, of, 8, bf, 9));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_add_f32(2, of, 9, bf, 8));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_add_f32(70000, of, ARENA, bf, 20));

    check_context("spharm_scale_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_scale_f64(2, NULL, 9, 2.0));
    ERR(SPHARM_ERR_MISALIGNED, spharm_scale_f64(2, MIS_D(od), 9, 2.0));
    ERR(SPHARM_ERR_MISALIGNED, spharm_scale_f64(2, MIS4_D(od), 9, 2.0));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_scale_f64(2, od, 8, 2.0));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_scale_f64(70000, od, ARENA, 2.0));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_scale_f64(2, od, SIZE_MAX, 2.0));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_scale_f32(2, NULL, 9, 2.0f));
    ERR(SPHARM_ERR_MISALIGNED, spharm_scale_f32(2, MIS_F(of), 9, 2.0f));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_scale_f32(2, of, 8, 2.0f));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_scale_f32(70000, of, ARENA, 2.0f));
    for (i = 0; i < 3; i++) {
        check_context("spharm_scale / spharm_lerp with s or t = %g", bad_d[i]);
        ERR(SPHARM_ERR_NON_FINITE, spharm_scale_f64(2, od, 9, bad_d[i]));
        ERR(SPHARM_ERR_NON_FINITE, spharm_scale_f32(2, of, 9, bad_f[i]));
        ERR(SPHARM_ERR_NON_FINITE, spharm_lerp_f64(2, od, 9, b, 9, bad_d[i]));
        ERR(SPHARM_ERR_NON_FINITE, spharm_lerp_f32(2, of, 9, bf, 9, bad_f[i]));
    }

    check_context("spharm_lerp_f64 / _f32");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lerp_f64(2, NULL, 9, b, 9, 0.5));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lerp_f64(2, od, 9, NULL, 9, 0.5));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lerp_f64(2, MIS_D(od), 9, b, 9, 0.5));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lerp_f64(2, od, 9, MIS4_CD(b), 9, 0.5));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_lerp_f64(2, od, 8, b, 9, 0.5));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_lerp_f64(2, od, 9, b, 8, 0.5));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_lerp_f64(70000, od, ARENA, b, 20, 0.5));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_lerp_f64(2, od, SIZE_MAX, b, 9, 0.5));
    ERR(SPHARM_ERR_BAD_LENGTH, spharm_lerp_f64(2, od, 9, b, SIZE_MAX, 0.5));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lerp_f32(2, NULL, 9, bf, 9, 0.5f));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_lerp_f32(2, of, 9, NULL, 9, 0.5f));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lerp_f32(2, MIS_F(of), 9, bf, 9, 0.5f));
    ERR(SPHARM_ERR_MISALIGNED, spharm_lerp_f32(2, of, 9, MIS2_CF(bf), 9, 0.5f));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_lerp_f32(2, of, 8, bf, 9, 0.5f));
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_lerp_f32(2, of, 9, bf, 8, 0.5f));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_lerp_f32(70000, of, ARENA, bf, 20, 0.5f));

    check_context("spharm_pack_vec4x7 / spharm_pack_mat4x3");
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_vec4x7_f64(NULL, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_vec4x7_f64(light, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_vec4x7_f64(MIS_CD(light), od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_vec4x7_f64(light, MIS4_D(od)));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_vec4x7_f32(NULL, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_vec4x7_f32(lightf, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_vec4x7_f32(MIS_CF(lightf), of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_vec4x7_f32(lightf, MIS_F(of)));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_mat4x3_f64(NULL, od));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_mat4x3_f64(light, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_mat4x3_f64(MIS4_CD(light), od));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_mat4x3_f64(light, MIS_D(od)));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_mat4x3_f32(NULL, of));
    ERR(SPHARM_ERR_NULL_POINTER, spharm_pack_mat4x3_f32(lightf, NULL));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_mat4x3_f32(MIS2_CF(lightf), of));
    ERR(SPHARM_ERR_MISALIGNED, spharm_pack_mat4x3_f32(lightf, MIS2_F(of)));
    check_context(NULL);
}

/* ---- the status constants and spharm_status_str ------------------------------------- */

#if !defined(SPHARM_OK) || !defined(SPHARM_ERR_NULL_POINTER) ||                         \
    !defined(SPHARM_ERR_BUFFER_TOO_SMALL) || !defined(SPHARM_ERR_BAD_ORDER) ||          \
    !defined(SPHARM_ERR_DOMAIN) || !defined(SPHARM_ERR_NON_FINITE) ||                   \
    !defined(SPHARM_ERR_ZERO_VECTOR) || !defined(SPHARM_ERR_LMAX_TOO_LARGE) ||          \
    !defined(SPHARM_ERR_NOT_ROTATION) || !defined(SPHARM_ERR_BAD_IMAGE) ||              \
    !defined(SPHARM_ERR_MISALIGNED) || !defined(SPHARM_ERR_CALLBACK) ||                 \
    !defined(SPHARM_ERR_PANIC) || !defined(SPHARM_ERR_OVERFLOW) ||                      \
    !defined(SPHARM_ERR_BAD_LENGTH) || !defined(SPHARM_ERR_OVERLAP)
#error "spharm.h lacks a documented status constant"
#endif

typedef struct {
    const char *name;
    long value;      /* the header's */
    long published;  /* the documented (never renumbered) value */
} status_def;

static const status_def statuses[] = {
    {"SPHARM_OK", SPHARM_OK, 0},
    {"SPHARM_ERR_NULL_POINTER", SPHARM_ERR_NULL_POINTER, -1},
    {"SPHARM_ERR_BUFFER_TOO_SMALL", SPHARM_ERR_BUFFER_TOO_SMALL, -2},
    {"SPHARM_ERR_BAD_ORDER", SPHARM_ERR_BAD_ORDER, -3},
    {"SPHARM_ERR_DOMAIN", SPHARM_ERR_DOMAIN, -4},
    {"SPHARM_ERR_NON_FINITE", SPHARM_ERR_NON_FINITE, -5},
    {"SPHARM_ERR_ZERO_VECTOR", SPHARM_ERR_ZERO_VECTOR, -6},
    {"SPHARM_ERR_LMAX_TOO_LARGE", SPHARM_ERR_LMAX_TOO_LARGE, -7},
    {"SPHARM_ERR_NOT_ROTATION", SPHARM_ERR_NOT_ROTATION, -8},
    {"SPHARM_ERR_BAD_IMAGE", SPHARM_ERR_BAD_IMAGE, -9},
    {"SPHARM_ERR_MISALIGNED", SPHARM_ERR_MISALIGNED, -10},
    {"SPHARM_ERR_CALLBACK", SPHARM_ERR_CALLBACK, -11},
    {"SPHARM_ERR_PANIC", SPHARM_ERR_PANIC, -12},
    {"SPHARM_ERR_OVERFLOW", SPHARM_ERR_OVERFLOW, -13},
    {"SPHARM_ERR_BAD_LENGTH", SPHARM_ERR_BAD_LENGTH, -14},
    {"SPHARM_ERR_OVERLAP", SPHARM_ERR_OVERLAP, -15},
};
#define N_STATUS (sizeof statuses / sizeof statuses[0])

static void status_tests(void)
{
    const int32_t unknown[] = {12345, 1, 2, -16, -100, INT32_MIN, INT32_MAX};
    size_t i, j;
    for (i = 0; i < N_STATUS; i++) {
        const char *s = spharm_status_str((int32_t)statuses[i].value);
        check_context("%s", statuses[i].name);
        CHECK_INT(statuses[i].value, statuses[i].published);
        CHECK(i == 0 ? statuses[i].value == 0 : statuses[i].value < 0);
        if (CHECK(s != NULL)) {
            CHECK(s[0] != '\0');
            CHECK(strcmp(s, "unknown status") != 0);
            CHECK(s == spharm_status_str((int32_t)statuses[i].value)); /* static */
            for (j = 0; j < i; j++) {
                const char *t = spharm_status_str((int32_t)statuses[j].value);
                CHECK_MSG(statuses[i].value != statuses[j].value, "same value as %s",
                          statuses[j].name);
                CHECK_MSG(t != NULL && strcmp(s, t) != 0, "same message as %s: \"%s\"",
                          statuses[j].name, s);
            }
        }
    }
    check_context("spharm_status_str of unknown codes");
    for (i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
        const char *s = spharm_status_str(unknown[i]);
        CHECK_MSG(s != NULL && strcmp(s, "unknown status") == 0, "code %ld: \"%s\"",
                  (long)unknown[i], s ? s : "(null)");
    }
    /* Every error this program provoked has a message: spot-check two texts. */
    CHECK(strcmp(spharm_status_str(SPHARM_OK), "ok") == 0);
    CHECK(strstr(spharm_status_str(SPHARM_ERR_NULL_POINTER), "null") != NULL);
    check_context(NULL);
}

/* ---- the version, the band limit and SPHARM_COUNT ----------------------------------- */

#if !defined(SPHARM_VERSION_MAJOR) || !defined(SPHARM_VERSION_MINOR) ||                   \
    !defined(SPHARM_VERSION_PATCH) || !defined(SPHARM_LMAX_LIMIT) || !defined(SPHARM_COUNT)
#error "spharm.h lacks the version, SPHARM_LMAX_LIMIT or SPHARM_COUNT"
#endif

/* The header's constants are usable in #if (plain integer literals). */
#if SPHARM_LMAX_LIMIT != 65535
#error "SPHARM_LMAX_LIMIT is not 65535"
#endif

static void version_limit_tests(void)
{
    char want[64];
    const char *v = spharm_version();
    double y[SPHARM_COUNT(3) + 1];
    size_t k;
    check_context("spharm_version and SPHARM_VERSION_*");
    sprintf(want, "%d.%d.%d", (int)SPHARM_VERSION_MAJOR, (int)SPHARM_VERSION_MINOR,
            (int)SPHARM_VERSION_PATCH);
    if (CHECK(v != NULL)) {
        CHECK_MSG(strcmp(v, want) == 0, "\"%s\" vs \"%s\"", v, want);
        CHECK(v == spharm_version()); /* static */
    }
    check_context("SPHARM_COUNT and SPHARM_LMAX_LIMIT");
    CHECK(SPHARM_COUNT(0) == 1 && SPHARM_COUNT(2) == 9 && SPHARM_COUNT(3) == 16);
    CHECK(SPHARM_COUNT(1 + 1) == 9); /* the argument is parenthesized */
    CHECK(sizeof(SPHARM_COUNT(0)) == sizeof(size_t));
    /* No uint32_t wrap: 65536^2 = 2^32 (on 64-bit size_t). */
    if (sizeof(size_t) >= 8) {
        CHECK((uint64_t)SPHARM_COUNT(SPHARM_LMAX_LIMIT) == (uint64_t)1 << 32);
    }
    /* The limit is accepted (up to the buffer check), one more is not. */
    ERR(SPHARM_ERR_BUFFER_TOO_SMALL, spharm_eval_f64(SPHARM_LMAX_LIMIT, dir, od, 9));
    ERR(SPHARM_ERR_LMAX_TOO_LARGE, spharm_eval_f64(SPHARM_LMAX_LIMIT + 1, dir, od, 9));
    for (k = 0; k < SPHARM_COUNT(3) + 1; k++) {
        y[k] = 7.0;
    }
    CHECK_INT(spharm_eval_f64(3, dir, y, SPHARM_COUNT(3)), SPHARM_OK);
    CHECK(y[SPHARM_COUNT(3)] == 7.0 && y[SPHARM_COUNT(3) - 1] != 7.0);
}

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    eval_errors();
    scalar_errors();
    irradiance_errors();
    zonal_convolve_errors();
    equirect_errors();
    fast_path_errors();
    projection_errors();
    samples_cubemap_errors();
    coeff_errors();
    status_tests();
    version_limit_tests();
    return check_summary();
}
