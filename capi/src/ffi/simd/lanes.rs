//! AVX2 + FMA lane vectors for the kernels of `spharm::kernels` (x86-64 only): eight `f32`
//! or four `f64` directions per register. Every operation is the IEEE operation of the lane
//! type (no FMA contraction; `vsqrtps`/`vsqrtpd` and `vdivps`/`vdivpd` are correctly
//! rounded), so the kernels give the same bits as with `spharm::internal::kernels::lane::Simd`.
//! Tiles are transposed into rows with the 8 x 8 (f32) and 4 x 4 (f64) unpack/shuffle/permute
//! networks, the last partial block with masked stores (nothing is written past a row).
//!
//! These types must only be used inside functions compiled with
//! `#[target_feature(enable = "avx2,fma")]` on a CPU that has both (the dispatcher checks).

use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Sub};
use spharm::internal::kernels::Slot;
use spharm::internal::kernels::lane::Lane;

/// Eight `f32` lanes.
#[derive(Clone, Copy)]
pub struct F32x8(__m256);
/// Four `f64` lanes.
#[derive(Clone, Copy)]
pub struct F64x4(__m256d);

macro_rules! ops {
    ($ty:ident, $add:ident, $sub:ident, $mul:ident, $div:ident) => {
        impl Add for $ty {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                // SAFETY: used only under `avx2,fma` (module docs).
                $ty(unsafe { $add(self.0, o.0) })
            }
        }
        impl Sub for $ty {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                // SAFETY: as above.
                $ty(unsafe { $sub(self.0, o.0) })
            }
        }
        impl Mul for $ty {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                // SAFETY: as above.
                $ty(unsafe { $mul(self.0, o.0) })
            }
        }
        impl Div for $ty {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                // SAFETY: as above.
                $ty(unsafe { $div(self.0, o.0) })
            }
        }
    };
}
ops!(
    F32x8,
    _mm256_add_ps,
    _mm256_sub_ps,
    _mm256_mul_ps,
    _mm256_div_ps
);
ops!(
    F64x4,
    _mm256_add_pd,
    _mm256_sub_pd,
    _mm256_mul_pd,
    _mm256_div_pd
);

/// `S` (sealed: `T` or `MaybeUninit<T>`, both laid out as `T`) as a pointer to `T`.
#[inline(always)]
fn ptr<T, S: Slot<T>>(row: &mut [S]) -> *mut T {
    row.as_mut_ptr().cast::<T>()
}

impl Lane<f32> for F32x8 {
    const W: usize = 8;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        // SAFETY: as above.
        F32x8(unsafe { _mm256_set1_ps(v) })
    }
    #[inline(always)]
    fn load(a: &[f32], pad: f32) -> Self {
        if let Some(a) = a.first_chunk::<8>() {
            // SAFETY: 8 readable floats.
            return F32x8(unsafe { _mm256_loadu_ps(a.as_ptr()) });
        }
        let mut b = [pad; 8];
        for (d, &s) in b.iter_mut().zip(a) {
            *d = s;
        }
        // SAFETY: 8 readable floats.
        F32x8(unsafe { _mm256_loadu_ps(b.as_ptr()) })
    }
    #[inline(always)]
    fn store(self, a: &mut [f32]) {
        if let Some(a) = a.first_chunk_mut::<8>() {
            // SAFETY: 8 writable floats.
            unsafe { _mm256_storeu_ps(a.as_mut_ptr(), self.0) };
            return;
        }
        let mut b = [0.0f32; 8];
        // SAFETY: 8 writable floats.
        unsafe { _mm256_storeu_ps(b.as_mut_ptr(), self.0) };
        for (d, &s) in a.iter_mut().zip(&b) {
            *d = s;
        }
    }
    #[inline(always)]
    fn inv_sqrt(self) -> Self {
        // SAFETY: as above.
        F32x8(unsafe { _mm256_div_ps(_mm256_set1_ps(1.0), _mm256_sqrt_ps(self.0)) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: as above.
        F32x8(unsafe { _mm256_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn rsqrt_seed(self) -> Self {
        // SAFETY: as above. The integer subtraction wraps, as the scalar seed's does.
        F32x8(unsafe {
            let magic = _mm256_set1_epi32(spharm::internal::kernels::RSQRT_MAGIC_F32 as i32);
            let half_bits = _mm256_srli_epi32::<1>(_mm256_castps_si256(self.0));
            _mm256_castsi256_ps(_mm256_sub_epi32(magic, half_bits))
        })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        // SAFETY: as above.
        F32x8(unsafe { _mm256_andnot_ps(_mm256_set1_ps(-0.0), self.0) })
    }
    #[inline(always)]
    fn lt_mask(self, o: Self) -> u32 {
        // SAFETY: as above.
        unsafe { _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(self.0, o.0)) as u32 }
    }
    #[inline(always)]
    fn deinterleave(d: &[[f32; 3]]) -> [Self; 3] {
        let mut pad = [[0.0f32, 0.0, 1.0]; 8];
        let d: &[[f32; 3]; 8] = match d.first_chunk::<8>() {
            Some(d) => d,
            None => {
                for (p, &v) in pad.iter_mut().zip(d) {
                    *p = v;
                }
                &pad
            }
        };
        let p = d.as_ptr().cast::<f32>();
        // SAFETY: `d` holds 24 contiguous floats; the loads read 4 at offsets 0, 4, ..., 20.
        unsafe {
            let l = |k: usize| _mm_loadu_ps(p.add(k));
            let m03 = _mm256_set_m128(l(12), l(0)); // x0 y0 z0 x1 | x4 y4 z4 x5
            let m14 = _mm256_set_m128(l(16), l(4)); // y1 z1 x2 y2 | y5 z5 x6 y6
            let m25 = _mm256_set_m128(l(20), l(8)); // z2 x3 y3 z3 | z6 x7 y7 z7
            let xy = _mm256_shuffle_ps::<0b10_01_11_10>(m14, m25); // x2 y2 x3 y3
            let yz = _mm256_shuffle_ps::<0b01_00_10_01>(m03, m14); // y0 z0 y1 z1
            [
                F32x8(_mm256_shuffle_ps::<0b10_00_11_00>(m03, xy)),
                F32x8(_mm256_shuffle_ps::<0b11_01_10_00>(yz, xy)),
                F32x8(_mm256_shuffle_ps::<0b11_00_11_01>(yz, m25)),
            ]
        }
    }
    #[inline(always)]
    fn transpose<S: Slot<f32>>(tile: &[Self], rows: &mut [&mut [S]]) {
        transpose_f32(tile.len(), |j| tile.get(j).map(|v| v.0), rows);
    }
    #[inline(always)]
    fn transpose_block<S: Slot<f32>>(tile: &[Self], block: &mut [S]) {
        transpose_block_f32(tile.len(), |j| tile.get(j).map(|v| v.0), block);
    }
}

/// `rows[i][j] = lane i of at(j)` for `j < n`, `i < 8` (`at(j)` is `Some` for `j < n`);
/// nothing unless there are 8 rows, each exactly `n` long.
#[inline(always)]
fn transpose_f32<S: Slot<f32>>(
    n: usize,
    at: impl Fn(usize) -> Option<__m256>,
    rows: &mut [&mut [S]],
) {
    let Ok(rows) = <&mut [&mut [S]; 8]>::try_from(rows) else {
        return;
    };
    if rows.iter().any(|r| r.len() != n) {
        return;
    }
    let p: [*mut f32; 8] = core::array::from_fn(|i| ptr(rows[i]));
    // SAFETY: each of the 8 rows holds exactly n floats.
    unsafe { store_f32(n, at, p) };
}

/// [`transpose_f32`] into the 8 consecutive rows of `block` (exactly `8 n` long, else
/// nothing is written).
#[inline(always)]
fn transpose_block_f32<S: Slot<f32>>(
    n: usize,
    at: impl Fn(usize) -> Option<__m256>,
    block: &mut [S],
) {
    if block.len() != 8 * n {
        return;
    }
    let base = ptr(block);
    // SAFETY: row i starts at i n < 8 n, inside the block.
    let p: [*mut f32; 8] = core::array::from_fn(|i| unsafe { base.add(i * n) });
    // SAFETY: each row has n floats, the rows do not overlap.
    unsafe { store_f32(n, at, p) };
}

/// The transposed values into the rows at `p`: row `i` gets lane `i` of `at(j)` at `j`.
///
/// # Safety
/// Each `p[i]` points to `n` writable floats, the 8 rows disjoint; AVX2 is available.
#[inline(always)]
unsafe fn store_f32(n: usize, at: impl Fn(usize) -> Option<__m256>, p: [*mut f32; 8]) {
    let mut j = 0;
    while j + 8 <= n {
        // SAFETY: each row has n >= j + 8 floats (the caller's contract).
        unsafe {
            let zero = _mm256_setzero_ps();
            let r = t8(core::array::from_fn(|t| at(j + t).unwrap_or(zero)));
            for i in 0..8 {
                _mm256_storeu_ps(p[i].add(j), r[i]);
            }
        }
        j += 8;
    }
    if j < n && n >= 8 {
        // The last block ends at n and overlaps the previous one (same values again):
        // no masked store, nothing past the row.
        let j = n - 8;
        // SAFETY: each row has n floats.
        unsafe {
            let zero = _mm256_setzero_ps();
            let r = t8(core::array::from_fn(|t| at(j + t).unwrap_or(zero)));
            for i in 0..8 {
                _mm256_storeu_ps(p[i].add(j), r[i]);
            }
        }
        return;
    }
    let rest = n - j;
    if rest > 0 {
        // SAFETY: the masked stores write rows[i][j..n] only.
        unsafe {
            let zero = _mm256_setzero_ps();
            let r = t8(core::array::from_fn(|t| at(j + t).unwrap_or(zero)));
            let idx = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
            let mask = _mm256_cmpgt_epi32(_mm256_set1_epi32(rest as i32), idx);
            for i in 0..8 {
                _mm256_maskstore_ps(p[i].add(j), mask, r[i]);
            }
        }
    }
}

/// The 8 x 8 transpose: `out[i]` lane `t` = `m[t]` lane `i`.
#[inline(always)]
unsafe fn t8(m: [__m256; 8]) -> [__m256; 8] {
    // SAFETY: the caller runs under avx2.
    unsafe {
        let t0 = _mm256_unpacklo_ps(m[0], m[1]);
        let t1 = _mm256_unpackhi_ps(m[0], m[1]);
        let t2 = _mm256_unpacklo_ps(m[2], m[3]);
        let t3 = _mm256_unpackhi_ps(m[2], m[3]);
        let t4 = _mm256_unpacklo_ps(m[4], m[5]);
        let t5 = _mm256_unpackhi_ps(m[4], m[5]);
        let t6 = _mm256_unpacklo_ps(m[6], m[7]);
        let t7 = _mm256_unpackhi_ps(m[6], m[7]);
        let s0 = _mm256_shuffle_ps::<0x44>(t0, t2);
        let s1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
        let s2 = _mm256_shuffle_ps::<0x44>(t1, t3);
        let s3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
        let s4 = _mm256_shuffle_ps::<0x44>(t4, t6);
        let s5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
        let s6 = _mm256_shuffle_ps::<0x44>(t5, t7);
        let s7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
        [
            _mm256_permute2f128_ps::<0x20>(s0, s4),
            _mm256_permute2f128_ps::<0x20>(s1, s5),
            _mm256_permute2f128_ps::<0x20>(s2, s6),
            _mm256_permute2f128_ps::<0x20>(s3, s7),
            _mm256_permute2f128_ps::<0x31>(s0, s4),
            _mm256_permute2f128_ps::<0x31>(s1, s5),
            _mm256_permute2f128_ps::<0x31>(s2, s6),
            _mm256_permute2f128_ps::<0x31>(s3, s7),
        ]
    }
}

impl Lane<f64> for F64x4 {
    const W: usize = 4;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        // SAFETY: as above.
        F64x4(unsafe { _mm256_set1_pd(v) })
    }
    #[inline(always)]
    fn load(a: &[f64], pad: f64) -> Self {
        if let Some(a) = a.first_chunk::<4>() {
            // SAFETY: 4 readable doubles.
            return F64x4(unsafe { _mm256_loadu_pd(a.as_ptr()) });
        }
        let mut b = [pad; 4];
        for (d, &s) in b.iter_mut().zip(a) {
            *d = s;
        }
        // SAFETY: 4 readable doubles.
        F64x4(unsafe { _mm256_loadu_pd(b.as_ptr()) })
    }
    #[inline(always)]
    fn store(self, a: &mut [f64]) {
        if let Some(a) = a.first_chunk_mut::<4>() {
            // SAFETY: 4 writable doubles.
            unsafe { _mm256_storeu_pd(a.as_mut_ptr(), self.0) };
            return;
        }
        let mut b = [0.0f64; 4];
        // SAFETY: 4 writable doubles.
        unsafe { _mm256_storeu_pd(b.as_mut_ptr(), self.0) };
        for (d, &s) in a.iter_mut().zip(&b) {
            *d = s;
        }
    }
    #[inline(always)]
    fn inv_sqrt(self) -> Self {
        // SAFETY: as above.
        F64x4(unsafe { _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(self.0)) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: as above.
        F64x4(unsafe { _mm256_sqrt_pd(self.0) })
    }
    #[inline(always)]
    fn rsqrt_seed(self) -> Self {
        // SAFETY: as above. The integer subtraction wraps, as the scalar seed's does.
        F64x4(unsafe {
            let magic = _mm256_set1_epi64x(spharm::internal::kernels::RSQRT_MAGIC_F64 as i64);
            let half_bits = _mm256_srli_epi64::<1>(_mm256_castpd_si256(self.0));
            _mm256_castsi256_pd(_mm256_sub_epi64(magic, half_bits))
        })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        // SAFETY: as above.
        F64x4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }
    #[inline(always)]
    fn lt_mask(self, o: Self) -> u32 {
        // SAFETY: as above.
        unsafe { _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(self.0, o.0)) as u32 }
    }
    #[inline(always)]
    fn deinterleave(d: &[[f64; 3]]) -> [Self; 3] {
        let mut pad = [[0.0f64, 0.0, 1.0]; 4];
        let d: &[[f64; 3]; 4] = match d.first_chunk::<4>() {
            Some(d) => d,
            None => {
                for (p, &v) in pad.iter_mut().zip(d) {
                    *p = v;
                }
                &pad
            }
        };
        let p = d.as_ptr().cast::<f64>();
        // SAFETY: `d` holds 12 contiguous doubles; the loads read 4 at offsets 0, 4, 8.
        unsafe {
            let m0 = _mm256_loadu_pd(p); // x0 y0 z0 x1
            let m1 = _mm256_loadu_pd(p.add(4)); // y1 z1 x2 y2
            let m2 = _mm256_loadu_pd(p.add(8)); // z2 x3 y3 z3
            let a = _mm256_permute2f128_pd::<0x30>(m0, m1); // x0 y0 x2 y2
            let b = _mm256_permute2f128_pd::<0x21>(m0, m2); // z0 x1 z2 x3
            let c = _mm256_permute2f128_pd::<0x30>(m1, m2); // y1 z1 y3 z3
            [
                F64x4(_mm256_shuffle_pd::<0b1010>(a, b)), // x0 x1 x2 x3
                F64x4(_mm256_shuffle_pd::<0b0101>(a, c)), // y0 y1 y2 y3
                F64x4(_mm256_shuffle_pd::<0b1010>(b, c)), // z0 z1 z2 z3
            ]
        }
    }
    #[inline(always)]
    fn transpose<S: Slot<f64>>(tile: &[Self], rows: &mut [&mut [S]]) {
        transpose_f64(tile.len(), |j| tile.get(j).map(|v| v.0), rows);
    }
    #[inline(always)]
    fn transpose_block<S: Slot<f64>>(tile: &[Self], block: &mut [S]) {
        transpose_block_f64(tile.len(), |j| tile.get(j).map(|v| v.0), block);
    }
}

/// `rows[i][j] = lane i of at(j)` for `j < n`, `i < 4` (`at(j)` is `Some` for `j < n`);
/// nothing unless there are 4 rows, each exactly `n` long.
#[inline(always)]
fn transpose_f64<S: Slot<f64>>(
    n: usize,
    at: impl Fn(usize) -> Option<__m256d>,
    rows: &mut [&mut [S]],
) {
    let Ok(rows) = <&mut [&mut [S]; 4]>::try_from(rows) else {
        return;
    };
    if rows.iter().any(|r| r.len() != n) {
        return;
    }
    let p: [*mut f64; 4] = core::array::from_fn(|i| ptr(rows[i]));
    // SAFETY: each of the 4 rows holds exactly n doubles.
    unsafe { store_f64(n, at, p) };
}

/// [`transpose_f64`] into the 4 consecutive rows of `block` (exactly `4 n` long, else
/// nothing is written).
#[inline(always)]
fn transpose_block_f64<S: Slot<f64>>(
    n: usize,
    at: impl Fn(usize) -> Option<__m256d>,
    block: &mut [S],
) {
    if block.len() != 4 * n {
        return;
    }
    let base = ptr(block);
    // SAFETY: row i starts at i n < 4 n, inside the block.
    let p: [*mut f64; 4] = core::array::from_fn(|i| unsafe { base.add(i * n) });
    // SAFETY: each row has n doubles, the rows do not overlap.
    unsafe { store_f64(n, at, p) };
}

/// The transposed values into the rows at `p`: row `i` gets lane `i` of `at(j)` at `j`.
///
/// # Safety
/// Each `p[i]` points to `n` writable doubles, the 4 rows disjoint; AVX2 is available.
#[inline(always)]
unsafe fn store_f64(n: usize, at: impl Fn(usize) -> Option<__m256d>, p: [*mut f64; 4]) {
    let mut j = 0;
    while j + 4 <= n {
        // SAFETY: each row has n >= j + 4 doubles (the caller's contract).
        unsafe {
            let zero = _mm256_setzero_pd();
            let r = t4(core::array::from_fn(|t| at(j + t).unwrap_or(zero)));
            for i in 0..4 {
                _mm256_storeu_pd(p[i].add(j), r[i]);
            }
        }
        j += 4;
    }
    if j < n && n >= 4 {
        // The last block ends at n and overlaps the previous one (same values again).
        let j = n - 4;
        // SAFETY: tile[j..n] exist; each row has n doubles.
        unsafe {
            let zero = _mm256_setzero_pd();
            let r = t4(core::array::from_fn(|t| at(j + t).unwrap_or(zero)));
            for i in 0..4 {
                _mm256_storeu_pd(p[i].add(j), r[i]);
            }
        }
        return;
    }
    let rest = n - j;
    if rest > 0 {
        // SAFETY: the masked stores write rows[i][j..n] only.
        unsafe {
            let zero = _mm256_setzero_pd();
            let r = t4(core::array::from_fn(|t| at(j + t).unwrap_or(zero)));
            let idx = _mm256_setr_epi64x(0, 1, 2, 3);
            let mask = _mm256_cmpgt_epi64(_mm256_set1_epi64x(rest as i64), idx);
            for i in 0..4 {
                _mm256_maskstore_pd(p[i].add(j), mask, r[i]);
            }
        }
    }
}

/// The 4 x 4 transpose: `out[i]` lane `t` = `m[t]` lane `i`.
#[inline(always)]
unsafe fn t4(m: [__m256d; 4]) -> [__m256d; 4] {
    // SAFETY: the caller runs under avx2.
    unsafe {
        let t0 = _mm256_unpacklo_pd(m[0], m[1]);
        let t1 = _mm256_unpackhi_pd(m[0], m[1]);
        let t2 = _mm256_unpacklo_pd(m[2], m[3]);
        let t3 = _mm256_unpackhi_pd(m[2], m[3]);
        [
            _mm256_permute2f128_pd::<0x20>(t0, t2),
            _mm256_permute2f128_pd::<0x20>(t1, t3),
            _mm256_permute2f128_pd::<0x31>(t0, t2),
            _mm256_permute2f128_pd::<0x31>(t1, t3),
        ]
    }
}

/// Two lane vectors as one of twice the width: two chunks of directions run through a
/// tile together, so that each band's operations have an independent twin to overlap with
/// (a tile of one register per value waits on the latency of the recurrence).
macro_rules! pair {
    ($ty:ident, $half:ident, $t:ty, $hw:literal, $transpose:ident, $block:ident) => {
        impl Add for $ty {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                $ty(self.0 + o.0, self.1 + o.1)
            }
        }
        impl Sub for $ty {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                $ty(self.0 - o.0, self.1 - o.1)
            }
        }
        impl Mul for $ty {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                $ty(self.0 * o.0, self.1 * o.1)
            }
        }
        impl Div for $ty {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                $ty(self.0 / o.0, self.1 / o.1)
            }
        }
        impl Lane<$t> for $ty {
            const W: usize = 2 * $hw;
            #[inline(always)]
            fn splat(v: $t) -> Self {
                let h = $half::splat(v);
                $ty(h, h)
            }
            #[inline(always)]
            fn load(a: &[$t], pad: $t) -> Self {
                $ty(
                    $half::load(a, pad),
                    $half::load(a.get($hw..).unwrap_or(&[]), pad),
                )
            }
            #[inline(always)]
            fn store(self, a: &mut [$t]) {
                self.0.store(a);
                if let Some(rest) = a.get_mut($hw..) {
                    self.1.store(rest);
                }
            }
            #[inline(always)]
            fn inv_sqrt(self) -> Self {
                $ty(self.0.inv_sqrt(), self.1.inv_sqrt())
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $ty(self.0.sqrt(), self.1.sqrt())
            }
            #[inline(always)]
            fn rsqrt_seed(self) -> Self {
                $ty(self.0.rsqrt_seed(), self.1.rsqrt_seed())
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $ty(self.0.abs(), self.1.abs())
            }
            #[inline(always)]
            fn lt_mask(self, o: Self) -> u32 {
                self.0.lt_mask(o.0) | (self.1.lt_mask(o.1) << $hw)
            }
            #[inline(always)]
            fn deinterleave(d: &[[$t; 3]]) -> [Self; 3] {
                let [x0, y0, z0] = $half::deinterleave(d);
                let [x1, y1, z1] = $half::deinterleave(d.get($hw..).unwrap_or(&[]));
                [$ty(x0, x1), $ty(y0, y1), $ty(z0, z1)]
            }
            #[inline(always)]
            fn transpose<S: Slot<$t>>(tile: &[Self], rows: &mut [&mut [S]]) {
                let n = tile.len();
                if rows.len() != 2 * $hw || rows.iter().any(|r| r.len() != n) {
                    return;
                }
                let Some((lo, hi)) = rows.split_at_mut_checked($hw) else {
                    return;
                };
                $transpose(n, |j| tile.get(j).map(|v| (v.0).0), lo);
                $transpose(n, |j| tile.get(j).map(|v| (v.1).0), hi);
            }
            #[inline(always)]
            fn transpose_block<S: Slot<$t>>(tile: &[Self], block: &mut [S]) {
                let n = tile.len();
                if let Some((lo, hi)) = block.split_at_mut_checked($hw * n) {
                    $block(n, |j| tile.get(j).map(|v| (v.0).0), lo);
                    $block(n, |j| tile.get(j).map(|v| (v.1).0), hi);
                }
            }
        }
    };
}

/// Sixteen `f32` lanes as two [`F32x8`].
#[derive(Clone, Copy)]
pub struct F32x16(F32x8, F32x8);
/// Eight `f64` lanes as two [`F64x4`].
#[derive(Clone, Copy)]
pub struct F64x8(F64x4, F64x4);

pair!(F32x16, F32x8, f32, 8, transpose_f32, transpose_block_f32);
pair!(F64x8, F64x4, f64, 4, transpose_f64, transpose_block_f64);
