/*
 * The C code of docs/c-renderer.md, which run.sh extracts from the page and links with
 * this file: build_lighting and shade against closed forms, and the packed constants
 * evaluated with the shader's formula (examples/shaders/sh9_irradiance.glsl).
 *
 * Closed forms at bands 0..=2 (Ramamoorthi and Hanrahan 2001, A_hat = pi, 2 pi/3, pi/4):
 * a sun of intensity I from the unit d gives E(n) = I (1/4 + c/2 + 5/32 (3c^2 - 1)),
 * c = d . n (the addition theorem); a sky s over a ground g about up has radiance
 * (s + g)/2 + (s - g)/2 sign(up . w), whose Legendre series starts 3/2 P_1 for sign, so
 * E(n) = pi (s + g)/2 + pi/2 (s - g) (up . n) at bands 0..=2.
 */
#include <math.h>

#include "check.h"
#include "spharm.h"

/* The page's functions. */
int32_t build_lighting(const float sun_dir[3], const float sun[3], const float sky[3],
                       float light[27]);
void shade(const float light[27], const float n[3], const float albedo[3], float out[3]);

static const double PI = 3.14159265358979323846;

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The shader's sh9_irradiance_vec4x7, line by line, in double. */
static void shader_vec4x7(const float p[28], const double n[3], double e[3])
{
    const double nh[4] = {n[0], n[1], n[2], 1.0};
    const double b[4] = {n[0] * n[1], n[1] * n[2], n[2] * n[2], n[2] * n[0]};
    const double cc = n[0] * n[0] - n[1] * n[1];
    for (int c = 0; c < 3; c++) {
        double v = 0.0;
        for (int i = 0; i < 4; i++) {
            v += p[4 * c + i] * nh[i] + p[12 + 4 * c + i] * b[i];
        }
        e[c] = v + p[24 + c] * cc;
    }
}

int main(void)
{
    const float sun_dir[3] = {0.0f, 1.2f, 1.6f}; /* not unit: |d| = 2 */
    const double d[3] = {0.0, 0.6, 0.8};
    const float sun[3] = {3.0f, 2.7f, 2.2f};
    const float sky[3] = {0.4f, 0.5f, 0.7f};
    const float albedo[3] = {0.8f, 0.5f, 0.25f};
    const double normals[5][3] = {{0.0, 0.0, 1.0},
                                  {0.0, 0.6, 0.8},
                                  {1.0, 0.0, 0.0},
                                  {0.48, -0.6, -0.64},
                                  {0.0, 0.0, -1.0}};
    float light[27];
    float packed[28];

    CHECK_INT(build_lighting(sun_dir, sun, sky, light), SPHARM_OK);
    CHECK_INT(spharm_pack_vec4x7_f32(light, packed), SPHARM_OK);
    for (int i = 0; i < 5; i++) {
        const double *n = normals[i];
        const float nf[3] = {(float)n[0], (float)n[1], (float)n[2]};
        const double c = dot3(d, n), z = n[2];
        float out[3];
        double gpu[3];
        shade(light, nf, albedo, out);
        shader_vec4x7(packed, n, gpu);
        check_context("normal %d (%g, %g, %g)", i, n[0], n[1], n[2]);
        for (int k = 0; k < 3; k++) {
            const double s = sky[k], g = sky[k] / 3.0;
            const double e = sun[k] * (0.25 + c / 2.0 + 5.0 / 32.0 * (3.0 * c * c - 1.0)) +
                             PI * (s + g) / 2.0 + PI / 2.0 * (s - g) * z;
            CHECK_CLOSE_MSG(out[k], albedo[k] / PI * e, 2e-6, "shade, colour %d", k);
            CHECK_CLOSE_MSG(gpu[k], e, 5e-6, "shader formula over the packed block, colour %d",
                            k);
        }
    }
    check_context(NULL);

    /* A zero sun direction is an error, reported as the page's code reports it. */
    const float zero[3] = {0.0f, 0.0f, 0.0f};
    CHECK_INT(build_lighting(zero, sun, sky, light), SPHARM_ERR_ZERO_VECTOR);
    return check_summary();
}
