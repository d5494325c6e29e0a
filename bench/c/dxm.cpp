/* The DirectXMath peer's timed loop, in C++ (g++ -O2 -std=c++17, bench/build.rs), built
 * only when a DirectXMath source tree is found (bench/fetch-peers.sh explains where).
 *
 * DirectX::XMSHEvalDirection(result, order, dir) writes the order^2 = (lmax + 1)^2 real SH
 * values of a unit direction, for order 2..6 (lmax 1..5), in float. It is called once per
 * direction, as a user of it calls it: each x,y,z triple is loaded into an XMVECTOR
 * (XMLoadFloat3) and its values go to that direction's own row of `out`. The loop shape is
 * the one of c/loops.c: `calls` calls, call k on input set (start + k) % SETS of `count`
 * directions. Nothing else is done per direction: no sign or order conversion (that is
 * applied to a copy of the output, by the agreement check of the harness).
 *
 * Returns 0, or 1 when XMSHEvalDirection returned NULL (order out of range). */

// System headers first: DirectXMath's SAL macros may clash with libstdc++'s internals.
#include <cstddef>
#include <cstdint>

#include <DirectXMath.h>
#include <DirectXSH.h>

#define SETS 4

extern "C" int32_t bench_dxm_eval_f32(uint32_t lmax, const float *sets, size_t count,
                                      float *out, size_t start, size_t calls) {
    const size_t order = static_cast<size_t>(lmax) + 1;
    const size_t n = order * order;
    int32_t st = 0;
    for (size_t k = 0; k < calls; k++) {
        const float *d = sets + ((start + k) % SETS) * 3 * count;
        for (size_t i = 0; i < count; i++) {
            const DirectX::XMFLOAT3 f(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
            const DirectX::XMVECTOR v = DirectX::XMLoadFloat3(&f);
            if (DirectX::XMSHEvalDirection(out + n * i, order, v) == nullptr && st == 0)
                st = 1;
        }
    }
    return st;
}
