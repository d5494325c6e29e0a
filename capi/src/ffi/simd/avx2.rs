//! Hand-written AVX2 + FMA kernels (x86-64 only) for the l <= 2 basis in rows, `f32`,
//! normalizing and unit-input: the hot paths of `spharm_eval_batch_f32` at lmax 1 and 2
//! and of `spharm_eval_l2_batch_f32`. Chosen at run time by `dispatch` when the CPU has
//! AVX2 and FMA.
//!
//! Conventions as `spharm::internal::kernels::l2_normalized`: ACN order, no Condon-Shortley phase,
//! direction `(x, y, z) = (sin t cos p, sin t sin p, cos t)` after normalization.
//!
//! Eight directions at a time: the 24 input floats are loaded as six 128-bit pieces and
//! de-interleaved into `x`, `y`, `z` lanes with in-lane shuffles; `1/r^2` and
//! `1/r = sqrt(r2) / r^2` come from `vdivps` and `vsqrtps`, as the scalar path forms them;
//! the eight non-constant values of each row are transposed with in-lane unpacks and shuffles and stored as two 128-bit halves per row
//! (which the compiler may merge), the constant `Y_00` as an immediate. The unit-input
//! form skips `1/r` and does `eval_l2`'s operations in its order (no FMA), so it equals it
//! bit for bit. A tail of fewer than eight directions goes through the same arithmetic on
//! a padded copy, so a row is the same function of its direction wherever it sits in the
//! batch.
//!
//! Accuracy: both forms do the scalar paths' operations in their order without FMA, so the
//! normalizing one gives `spharm::eval`'s bits at lmax 2 and the unit one `eval_l2`'s; held
//! by the tests in `dispatch`.

use core::arch::x86_64::*;
use core::mem::MaybeUninit;

const C: [f64; 4] = spharm::internal::kernels::L2_CONSTANTS;
const Y00: f32 = <f32 as spharm::Real>::Y00;

/// Row `i` of `out` (`out[9 i..9 i + 9]`) = the l <= 2 basis at `dirs[i] / |dirs[i]|`, for
/// `min(dirs.len(), out.len() / 9)` rows. Every squared norm must lie in `[2^-32, 2^32]`
/// (`spharm::internal::kernels::all_ordinary`; otherwise the values are garbage, never UB).
#[target_feature(enable = "avx2,fma")]
pub(super) fn l2_rows_normalized_f32(dirs: &[[f32; 3]], out: &mut [MaybeUninit<f32>]) {
    rows::<false, 9>(dirs, out);
}

/// Row `i` of `out` (`out[4 i..4 i + 4]`) = the l <= 1 basis at `dirs[i] / |dirs[i]|`: the
/// first 4 values of [`l2_rows_normalized_f32`]'s rows, bit for bit, the others never
/// computed. For `min(dirs.len(), out.len() / 4)` rows, under the same condition.
#[target_feature(enable = "avx2,fma")]
pub(super) fn l1_rows_normalized_f32(dirs: &[[f32; 3]], out: &mut [MaybeUninit<f32>]) {
    rows::<false, 4>(dirs, out);
}

/// Row `i` of `out` (`out[9 i..9 i + 9]`) = `spharm::eval_l2(dirs[i])` bit for bit (unit
/// directions as given: the same operations in the same order, no FMA), for
/// `min(dirs.len(), out.len() / 9)` rows.
#[target_feature(enable = "avx2,fma")]
pub(super) fn l2_rows_f32(dirs: &[[f32; 3]], out: &mut [MaybeUninit<f32>]) {
    rows::<true, 9>(dirs, out);
}

/// Rows of `N` (4: l <= 1, or 9: l <= 2) for eight directions at a time, the tail on a
/// padded copy.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn rows<const UNIT: bool, const N: usize>(dirs: &[[f32; 3]], out: &mut [MaybeUninit<f32>]) {
    let mut done = 0;
    for (d, o) in dirs.chunks_exact(8).zip(out.chunks_exact_mut(8 * N)) {
        if let Ok(d) = <&[[f32; 3]; 8]>::try_from(d) {
            block::<UNIT, N>(d, o);
        }
        done += 8;
    }
    let rest = dirs.get(done..).unwrap_or(&[]);
    let Some(rest_out) = out.get_mut(N * done..) else {
        return;
    };
    let m = rest.len().min(rest_out.len() / N).min(8);
    if m == 0 {
        return;
    }
    // The tail: padded with a unit vector, computed by the same block, then copied.
    let mut pad = [[1.0f32, 0.0, 0.0]; 8];
    for (p, &d) in pad.iter_mut().zip(rest).take(m) {
        *p = d;
    }
    let mut tile = [MaybeUninit::<f32>::uninit(); 72];
    block::<UNIT, N>(&pad, &mut tile);
    for (o, &t) in rest_out.iter_mut().zip(&tile).take(N * m) {
        *o = t;
    }
}

/// True when every direction's squared norm `x*x + y*y + z*z` (rounded as
/// `spharm::internal::kernels::all_ordinary` rounds it, no FMA) lies in `[2^-32, 2^32]`: the same
/// answer as that function, eight directions per step with an early exit every 64.
#[target_feature(enable = "avx2,fma")]
pub(super) fn all_ordinary_f32(dirs: &[[f32; 3]]) -> bool {
    let (lo, hi) = spharm::internal::kernels::safe_norm2_range::<f32>();
    let (lo, hi) = (_mm256_set1_ps(lo), _mm256_set1_ps(hi));
    let mut blocks = dirs.chunks_exact(8);
    let mut ok = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
    for (i, d) in (&mut blocks).enumerate() {
        if let Ok(d) = <&[[f32; 3]; 8]>::try_from(d) {
            let [x, y, z] = load_xyz(d);
            let r2 = _mm256_add_ps(
                _mm256_add_ps(_mm256_mul_ps(x, x), _mm256_mul_ps(y, y)),
                _mm256_mul_ps(z, z),
            );
            let in_range = _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_GE_OQ>(r2, lo),
                _mm256_cmp_ps::<_CMP_LE_OQ>(r2, hi),
            );
            ok = _mm256_and_ps(ok, in_range);
        }
        if i % 8 == 7 && _mm256_movemask_ps(ok) != 0xff {
            return false;
        }
    }
    _mm256_movemask_ps(ok) == 0xff && spharm::internal::kernels::all_ordinary(blocks.remainder())
}

/// Eight directions de-interleaved into `x`, `y`, `z` lanes (lane `i` = direction `i`).
#[target_feature(enable = "avx2,fma")]
#[inline]
fn load_xyz(d: &[[f32; 3]; 8]) -> [__m256; 3] {
    let p = d.as_ptr().cast::<f32>();
    // SAFETY: `d` holds 24 contiguous floats; every load below reads 4 of them at offsets
    // 0, 4, ..., 20.
    let (m03, m14, m25) = unsafe {
        let l = |k: usize| _mm_loadu_ps(p.add(k));
        (
            _mm256_set_m128(l(12), l(0)), // x0 y0 z0 x1 | x4 y4 z4 x5
            _mm256_set_m128(l(16), l(4)), // y1 z1 x2 y2 | y5 z5 x6 y6
            _mm256_set_m128(l(20), l(8)), // z2 x3 y3 z3 | z6 x7 y7 z7
        )
    };
    let xy = _mm256_shuffle_ps::<0b10_01_11_10>(m14, m25); // x2 y2 x3 y3
    let yz = _mm256_shuffle_ps::<0b01_00_10_01>(m03, m14); // y0 z0 y1 z1
    [
        _mm256_shuffle_ps::<0b10_00_11_00>(m03, xy), // x0 x1 x2 x3
        _mm256_shuffle_ps::<0b11_01_10_00>(yz, xy),  // y0 y1 y2 y3
        _mm256_shuffle_ps::<0b11_00_11_01>(yz, m25), // z0 z1 z2 z3
    ]
}

/// Eight rows of `N` (4 or 9) from eight directions into `o[..8 N]` (nothing written when
/// `o` is shorter).
#[target_feature(enable = "avx2,fma")]
#[inline]
fn block<const UNIT: bool, const N: usize>(d: &[[f32; 3]; 8], o: &mut [MaybeUninit<f32>]) {
    const { assert!(N == 4 || N == 9, "rows of the l <= 1 or the l <= 2 basis") };
    if o.len() < 8 * N {
        return;
    }
    let [x, y, z] = load_xyz(d);
    let k = |c: f64| _mm256_set1_ps(c as f32);
    let three_zz = _mm256_mul_ps(_mm256_set1_ps(3.0), _mm256_mul_ps(z, z));
    let (c1, c2, c22, zz) = if UNIT {
        (k(C[0]), k(C[1]), k(C[3]), three_zz)
    } else {
        // `spharm::eval`'s operations in its order (no FMA): 1/r^2 by a division and
        // 1/r = sqrt(r2) / r2, the two in parallel. On the machines measured this is as fast
        // as vrsqrtps with Newton steps, and it gives `eval`'s bits.
        let r2 = _mm256_add_ps(
            _mm256_add_ps(_mm256_mul_ps(x, x), _mm256_mul_ps(y, y)),
            _mm256_mul_ps(z, z),
        );
        let inv2 = _mm256_div_ps(_mm256_set1_ps(1.0), r2);
        let inv = _mm256_mul_ps(_mm256_sqrt_ps(r2), inv2);
        (
            _mm256_mul_ps(k(C[0]), inv),
            _mm256_mul_ps(k(C[1]), inv2),
            _mm256_mul_ps(k(C[3]), inv2),
            _mm256_mul_ps(three_zz, inv2),
        )
    };
    let q = o.as_mut_ptr().cast::<f32>();
    if N == 4 {
        // Y_00 and the three values of band 1, transposed within each 128-bit half as below:
        // u[i] holds row i in its low half and row i + 4 in its high half.
        let (a, b, c, e) = (
            _mm256_set1_ps(Y00),
            _mm256_mul_ps(c1, y),
            _mm256_mul_ps(c1, z),
            _mm256_mul_ps(c1, x),
        );
        let t = [
            _mm256_unpacklo_ps(a, b),
            _mm256_unpackhi_ps(a, b),
            _mm256_unpacklo_ps(c, e),
            _mm256_unpackhi_ps(c, e),
        ];
        let u = [
            _mm256_shuffle_ps::<0b01_00_01_00>(t[0], t[2]),
            _mm256_shuffle_ps::<0b11_10_11_10>(t[0], t[2]),
            _mm256_shuffle_ps::<0b01_00_01_00>(t[1], t[3]),
            _mm256_shuffle_ps::<0b11_10_11_10>(t[1], t[3]),
        ];
        for (i, &r) in u.iter().enumerate() {
            // SAFETY: `o` holds at least 32 floats (checked above); rows i and i + 4 occupy
            // [4 i, 4 i + 4) and [4 i + 16, 4 i + 20), below 32 for i < 4.
            unsafe {
                _mm_storeu_ps(q.add(4 * i), _mm256_castps256_ps128(r));
                _mm_storeu_ps(q.add(4 * i + 16), _mm256_extractf128_ps::<1>(r));
            }
        }
        return;
    }
    // The eight non-constant values, as `eval_l2` (UNIT) or `l2_normalized` forms them.
    let v = [
        _mm256_mul_ps(c1, y),
        _mm256_mul_ps(c1, z),
        _mm256_mul_ps(c1, x),
        _mm256_mul_ps(c2, _mm256_mul_ps(x, y)),
        _mm256_mul_ps(c2, _mm256_mul_ps(y, z)),
        _mm256_mul_ps(k(C[2]), _mm256_sub_ps(zz, _mm256_set1_ps(1.0))),
        _mm256_mul_ps(c2, _mm256_mul_ps(x, z)),
        _mm256_mul_ps(c22, _mm256_mul_ps(_mm256_sub_ps(x, y), _mm256_add_ps(x, y))),
    ];

    // Transpose within each 128-bit half: s[i] holds values 1-4 (i < 4) or 5-8 (i >= 4)
    // of direction i % 4 in its low half and of direction i % 4 + 4 in its high half.
    let t = [
        _mm256_unpacklo_ps(v[0], v[1]),
        _mm256_unpackhi_ps(v[0], v[1]),
        _mm256_unpacklo_ps(v[2], v[3]),
        _mm256_unpackhi_ps(v[2], v[3]),
        _mm256_unpacklo_ps(v[4], v[5]),
        _mm256_unpackhi_ps(v[4], v[5]),
        _mm256_unpacklo_ps(v[6], v[7]),
        _mm256_unpackhi_ps(v[6], v[7]),
    ];
    let s = [
        _mm256_shuffle_ps::<0b01_00_01_00>(t[0], t[2]),
        _mm256_shuffle_ps::<0b11_10_11_10>(t[0], t[2]),
        _mm256_shuffle_ps::<0b01_00_01_00>(t[1], t[3]),
        _mm256_shuffle_ps::<0b11_10_11_10>(t[1], t[3]),
        _mm256_shuffle_ps::<0b01_00_01_00>(t[4], t[6]),
        _mm256_shuffle_ps::<0b11_10_11_10>(t[4], t[6]),
        _mm256_shuffle_ps::<0b01_00_01_00>(t[5], t[7]),
        _mm256_shuffle_ps::<0b11_10_11_10>(t[5], t[7]),
    ];
    for i in 0..4 {
        let (a, b) = (s[i], s[i + 4]);
        // SAFETY: `o` holds at least 72 floats (checked above); rows i and i + 4 occupy
        // [9 i, 9 i + 9) and [9 i + 36, 9 i + 45), all below 72 for i < 4.
        unsafe {
            let lo = q.add(9 * i);
            let hi = q.add(9 * i + 36);
            lo.write(Y00);
            _mm_storeu_ps(lo.add(1), _mm256_castps256_ps128(a));
            _mm_storeu_ps(lo.add(5), _mm256_castps256_ps128(b));
            hi.write(Y00);
            _mm_storeu_ps(hi.add(1), _mm256_extractf128_ps::<1>(a));
            _mm_storeu_ps(hi.add(5), _mm256_extractf128_ps::<1>(b));
        }
    }
}
