/*
 * The C quick start of README.md: the lines between the two marker comments are that
 * README's ```c block, character for character (c_tests/run.sh compiles and runs this file
 * and fails when the two differ).
 */
/* README.md quick start: begin */
#include <stdio.h>

#include "spharm.h"

int main(void) {
    double light[9] = {0}; /* lights add into the coefficients */
    const double sun[3] = {0.0, 0.6, 0.8};
    const double n[3] = {0.0, 0.0, 1.0};
    double e = 0.0;
    int32_t st = spharm_project_directional_f64(2, sun, 3.0, light, 9); /* delta light */
    if (st == SPHARM_OK) st = spharm_irradiance_f64(2, light, 9, n, &e); /* irradiance */
    if (st != SPHARM_OK) {
        fprintf(stderr, "spharm: %s\n", spharm_status_str(st));
        return 1;
    }
    printf("irradiance at +z: %.4f\n", e);
    return 0;
}
/* README.md quick start: end */
