//! Batch kernels for bands `l <= 2`: the basis (unit or normalizing, rows or planes) and RGB
//! irradiance at many directions, written so that the compiler vectorizes them across
//! directions (SIMD lanes hold directions, not coefficients).
//!
//! Conventions as [`fixed`](super::fixed): ACN order, no Condon-Shortley phase, direction
//! `(x, y, z) = (sin t cos p, sin t sin p, cos t)`.
//!
//! Everything here is branch-free straight-line arithmetic over `T` and `[T; W]`, marked
//! `#[inline(always)]`, with no call the vectorizer cannot see through: the one square root
//! of the normalizing form is [`rsqrt`], a bit-trick seed refined by Newton steps, instead
//! of libm's (inline assembly on x86-64, which blocks vectorization). The kernels are
//! instantiated by the Rust API ([`eval_batch`](crate::basis::eval_batch),
//! [`eval_l2_batch`](crate::basis::eval_l2_batch), [`eval_l2_soa`](crate::basis::eval_l2_soa),
//! [`irradiance_l2_rgb_batch`](crate::irradiance::l2_rgb_batch)) for the target the crate is
//! built for, and by the C ABI a second time under `#[target_feature(enable = "avx2,fma")]`,
//! chosen at run time. No kernel checks anything: the callers validate first.
//!
//! Accuracy: [`rsqrt`] is within 2 ulp of `1/sqrt(r2)` (f32 and f64), so the normalizing
//! basis differs from the scalar path's (a correctly rounded square root and a division)
//! by a few ulp of each value (`tests/simd.rs` bounds it by 4 ulp of the band norm).

use core::mem::MaybeUninit;
use core::ops::{Add, Mul, Sub};

use crate::real::Real;

/// 1/2 sqrt(1/pi)
pub const C00: f64 = 0.282_094_791_773_878_14;
/// 1/2 sqrt(3/pi)
pub const C1: f64 = 0.488_602_511_902_919_92;
/// 1/2 sqrt(15/pi)
pub const C2: f64 = 1.092_548_430_592_079_2;
/// 1/4 sqrt(5/pi)
pub const C20: f64 = 0.315_391_565_252_519_99;
/// 1/4 sqrt(15/pi)
pub const C22: f64 = 0.546_274_215_296_039_6;

/// `A_hat_l` for l = 0, 1, 2: `pi`, `2 pi / 3`, `pi / 4` (Ramamoorthi & Hanrahan 2001,
/// eq. 8), rounded as `irradiance::lambert` rounds them (a unit test holds them equal).
pub const LAMBERT_L2: [f64; 3] = [
    core::f64::consts::PI,
    2.0 * core::f64::consts::PI / 3.0,
    core::f64::consts::PI / 4.0,
];

/// The l <= 1 polynomials at `dir` as given (no normalization, no checks).
#[inline(always)]
pub fn l1<T: Real>(dir: [T; 3]) -> [T; 4] {
    let [x, y, z] = dir;
    let c1 = T::from_f64(C1);
    [T::from_f64(C00), c1 * y, c1 * z, c1 * x]
}

/// The l <= 2 polynomials at `dir` as given (no normalization, no checks).
#[inline(always)]
pub fn l2<T: Real>(dir: [T; 3]) -> [T; 9] {
    let [x, y, z] = dir;
    let c1 = T::from_f64(C1);
    let c2 = T::from_f64(C2);
    let c20 = T::from_f64(C20);
    let c22 = T::from_f64(C22);
    let three = T::from_f64(3.0);
    [
        T::from_f64(C00),
        c1 * y,
        c1 * z,
        c1 * x,
        c2 * (x * y),
        c2 * (y * z),
        c20 * (three * (z * z) - T::ONE),
        c2 * (x * z),
        c22 * ((x - y) * (x + y)),
    ]
}

/// `|dir|^2` when it lies in `[2^-STEP, 2^STEP]`, where squaring and the normalization in
/// [`l2_normalized_r2`] lose nothing; `None` otherwise (NaN, infinity, zero, or extreme
/// magnitudes), which sends the caller to the general `normalize`.
#[inline(always)]
pub fn safe_norm2<T: Real>(dir: [T; 3]) -> Option<T> {
    let [x, y, z] = dir;
    let r2 = x * x + y * y + z * z;
    // NaN fails both comparisons.
    (r2 >= T::SCALE_DOWN && r2 <= T::SCALE_UP).then_some(r2)
}

/// Whether libm's square root is one instruction on this target: SSE2 or AArch64 NEON, the
/// targets where libm itself takes the instruction. Elsewhere (Cortex-M, RISC-V, x86
/// without SSE2) it is a software routine that costs more than the whole l <= 2 basis.
pub const HARDWARE_SQRT: bool = cfg!(any(
    target_feature = "sse2",
    all(
        any(target_arch = "aarch64", target_arch = "arm64ec"),
        target_feature = "neon"
    )
));

/// [`eval_l2`](crate::eval_l2) at `dir / |dir|` for a direction whose squared norm `r2` passed
/// [`safe_norm2`]: band 1 scales by `1/r`, band 2 by `1/r^2`. Where the square root is an
/// instruction ([`HARDWARE_SQRT`]), `1/r = sqrt(r2) / r2` is formed from a square root and
/// a division that run in parallel (no `sqrt` then divide); elsewhere it is [`rsqrt`]
/// (within 2 ulp, a few multiplications), which makes this [`l2_normalized`] bit for bit.
#[inline(always)]
pub fn l2_normalized_r2<T: Real>(dir: [T; 3], r2: T) -> [T; 9] {
    if !HARDWARE_SQRT {
        return l2_scaled(dir, rsqrt(r2));
    }
    let inv_r2 = T::ONE / r2;
    l2_scaled_in(dir, r2.sqrt() * inv_r2, inv_r2, T::Y00, T::from_f64)
}

/// The range `[2^-SCALE_STEP, 2^SCALE_STEP]` of squared norms that [`safe_norm2`] accepts,
/// for kernels written outside this crate (the C ABI's intrinsic ones).
#[inline(always)]
pub fn safe_norm2_range<T: Real>() -> (T, T) {
    (T::SCALE_DOWN, T::SCALE_UP)
}

/// The l <= 2 basis constants `[C1, C2, C20, C22]` of [`l2_normalized`] (`Y_1m = C1 x`,
/// `Y_{2,-2} = C2 xy`, `Y_20 = C20 (3 z^2 - 1)`, `Y_22 = C22 (x^2 - y^2)`), for kernels
/// written outside this crate (the C ABI's intrinsic ones).
pub const L2_CONSTANTS: [f64; 4] = [C1, C2, C20, C22];

/// Directions per SIMD chunk of the lane kernels: 8 (one AVX register of `f32`, two SSE
/// registers; for `f64` two and four).
pub const LANES: usize = 8;

mod sealed {
    pub trait Sealed {}
    impl<T: crate::real::Real> Sealed for T {}
    impl<T: crate::real::Real> Sealed for core::mem::MaybeUninit<T> {}
}

/// An output element a kernel writes once: `T` itself (Rust callers), or `MaybeUninit<T>`
/// (the C ABI, whose output buffers may be uninitialized). Sealed.
pub trait Slot<T>: sealed::Sealed + Sized {
    /// Stores `v`.
    fn set(&mut self, v: T);
    /// Stores a whole row, as one assignment of the array (which the compiler turns into
    /// far better vector stores than element-by-element writes).
    fn set_row<const N: usize>(row: &mut [Self; N], v: [T; N]);
}

impl<T: Real> Slot<T> for T {
    #[inline(always)]
    fn set(&mut self, v: T) {
        *self = v;
    }
    #[inline(always)]
    fn set_row<const N: usize>(row: &mut [Self; N], v: [T; N]) {
        *row = v;
    }
}

impl<T: Real> Slot<T> for MaybeUninit<T> {
    #[inline(always)]
    fn set(&mut self, v: T) {
        self.write(v);
    }
    #[inline(always)]
    fn set_row<const N: usize>(row: &mut [Self; N], v: [T; N]) {
        *row = v.map(MaybeUninit::new);
    }
}

/// `1/sqrt(r2)` for a positive normal `r2`, within 2 ulp: the bit-trick `rsqrt_seed` (3.5%),
/// then Newton steps `y (3/2 - r2/2 y^2)` (each squares the relative error), the last one
/// written as a small correction `y + y (1/2 - r2/2 y^2)` so that it rounds once.
/// Pure arithmetic: vectorizes, unlike a square root that is a libm call or inline
/// assembly. Zero, subnormal, infinite or NaN input gives garbage (never a panic).
#[must_use]
#[inline(always)]
pub fn rsqrt<T: Real>(r2: T) -> T {
    const { assert!(T::RSQRT_STEPS >= 1 && T::RSQRT_STEPS <= 4) };
    rsqrt_refine(
        r2,
        r2.rsqrt_seed(),
        T::HALF,
        T::from_f64(1.5),
        T::RSQRT_STEPS,
    )
}

/// The seed of [`rsqrt`] in `f32`: `from_bits(RSQRT_MAGIC_F32 - to_bits(r2) / 2)` (Lomont,
/// "Fast inverse square root", 2003), for lane implementations that do the integer
/// arithmetic themselves.
pub const RSQRT_MAGIC_F32: u32 = crate::legendre::recurrence::RSQRT_MAGIC_F32;
/// The seed of [`rsqrt`] in `f64`, as [`RSQRT_MAGIC_F32`].
pub const RSQRT_MAGIC_F64: u64 = crate::legendre::recurrence::RSQRT_MAGIC_F64;

/// The Newton steps of [`rsqrt`] from its seed `y` (`steps` is `T`'s count, 1 to 4: all but
/// the last are `y (3/2 - r2/2 y^2)`, the last the correction), in any arithmetic: `T`, or
/// lane vectors (`half` and `three_halves` splat), the same operations in the same order.
#[must_use]
#[inline(always)]
pub fn rsqrt_refine<U>(r2: U, y: U, half: U, three_halves: U, steps: usize) -> U
where
    U: Copy + Add<Output = U> + Sub<Output = U> + Mul<Output = U>,
{
    let half_r2 = half * r2;
    // Written out rather than looped (and a function, not a closure, so that it inlines
    // into the caller's target features): at opt-level "s" the loop stays a loop, and its
    // counter costs a fifth of the Cortex-M's l <= 2 basis.
    let mut y = y;
    if steps >= 2 {
        y = newton_step(y, half_r2, three_halves);
    }
    if steps >= 3 {
        y = newton_step(y, half_r2, three_halves);
    }
    if steps >= 4 {
        y = newton_step(y, half_r2, three_halves);
    }
    y + y * (half - half_r2 * y * y)
}

/// `y (3/2 - r2/2 y^2)`.
#[inline(always)]
fn newton_step<U>(y: U, half_r2: U, three_halves: U) -> U
where
    U: Copy + Sub<Output = U> + Mul<Output = U>,
{
    y * (three_halves - half_r2 * y * y)
}

/// True when every direction is one the fast normalizing path takes as is: its squared
/// norm lies in `[2^-STEP, 2^STEP]` (`STEP` = 32 for f32, 256 for f64), so it is finite,
/// non-zero and far from over- and underflow. One branch-free pass (it vectorizes): the
/// callers' validation.
#[must_use]
#[inline(always)]
pub fn all_ordinary<T: Real>(dirs: &[[T; 3]]) -> bool {
    // Chunks with an early exit between them: a bad direction near the start costs little,
    // and each chunk is a branch-free reduction.
    dirs.chunks(64)
        .all(|c| c.iter().fold(true, |ok, &d| ok & safe_norm2(d).is_some()))
}

/// The l <= 2 basis at `dir / |dir|` with [`rsqrt`]: band 1 scaled by `1/r`, band 2 by
/// `1/r^2`. `|dir|^2` must lie in `[2^-STEP, 2^STEP]` (not checked; see [`all_ordinary`]).
#[must_use]
#[inline(always)]
pub fn l2_normalized<T: Real>(dir: [T; 3]) -> [T; 9] {
    let [x, y, z] = dir;
    l2_scaled(dir, rsqrt(x * x + y * y + z * z))
}

/// Row `i` of `out` (`out[N i..N i + N]`) = the first `N` values of
/// [`l2_normalized`]`(dirs[i])`: the basis of `lmax = 0, 1, 2` for `N = 1, 4, 9`, for
/// `min(dirs.len(), out.len() / N)` rows. Every squared norm must lie in
/// `[2^-STEP, 2^STEP]` (see [`all_ordinary`]); `N` must be at most 9 (the build fails
/// otherwise).
///
/// Chunks of [`LANES`] directions take their [`rsqrt`]s together (one SIMD computation
/// across the lanes), then each row is formed and stored; the tail goes one direction at a
/// time through the same arithmetic, so a row is the same function of its direction
/// wherever it sits in the batch. The values a row leaves out are never computed (the
/// kernel is inlined and they are dead), so `lmax = 1` costs less than `lmax = 2`.
#[inline(always)]
pub fn l2_rows_normalized<T: Real, S: Slot<T>, const N: usize>(dirs: &[[T; 3]], out: &mut [S]) {
    const { assert!(N <= 9, "at most the 9 values of bands 0..=2") };
    let first =
        |v: [T; 9]| -> [T; N] { core::array::from_fn(|k| v.get(k).copied().unwrap_or(T::ZERO)) };
    let mut dc = dirs.chunks_exact(LANES);
    let mut rc = out.chunks_exact_mut(N * LANES);
    for (d, r) in (&mut dc).zip(&mut rc) {
        let Ok(d) = <&[[T; 3]; LANES]>::try_from(d) else {
            return;
        };
        let mut inv = [T::ZERO; LANES];
        for i in 0..LANES {
            let [x, y, z] = d[i];
            inv[i] = rsqrt(x * x + y * y + z * z);
        }
        for i in 0..LANES {
            if let Some(Ok(row)) = r.get_mut(N * i..N * i + N).map(<&mut [S; N]>::try_from) {
                S::set_row(row, first(l2_scaled(d[i], inv[i])));
            }
        }
    }
    for (&d, row) in dc.remainder().iter().zip(rows::<S, N>(rc.into_remainder())) {
        store(row, first(l2_normalized(d)));
    }
}

/// `out` as consecutive rows of `N` (a trailing partial row is left out).
#[inline(always)]
fn rows<S, const N: usize>(out: &mut [S]) -> core::slice::ChunksExactMut<'_, S> {
    out.chunks_exact_mut(N)
}

#[inline(always)]
fn store<T: Real, S: Slot<T>, const N: usize>(row: &mut [S], v: [T; N]) {
    // Always `Ok` (rows are exact chunks of `N`): the compiler drops the test.
    if let Ok(row) = <&mut [S; N]>::try_from(row) {
        S::set_row(row, v);
    }
}

/// The l <= 2 basis at `dir / |dir|` given `inv_r = 1/|dir|`.
#[inline(always)]
fn l2_scaled<T: Real>(dir: [T; 3], inv_r: T) -> [T; 9] {
    l2_scaled_in(dir, inv_r, inv_r * inv_r, T::Y00, T::from_f64)
}

/// The l <= 2 basis at `dir / |dir|` given `inv_r = 1/|dir|` and `inv_r2 = 1/|dir|^2`, in
/// any arithmetic (`T`, or lane vectors holding one direction per lane: the same operations
/// in the same order, so the same bits), with `k(c)` the constant `c` rounded to `T` (and
/// splat) and `y00` = `Y_00`.
#[inline(always)]
pub fn l2_scaled_in<U>(dir: [U; 3], inv_r: U, inv_r2: U, y00: U, k: impl Fn(f64) -> U) -> [U; 9]
where
    U: Copy + Add<Output = U> + Sub<Output = U> + Mul<Output = U>,
{
    let [x, y, z] = dir;
    let c1 = k(C1) * inv_r;
    let c2 = k(C2) * inv_r2;
    let c20 = k(C20);
    let c22 = k(C22) * inv_r2;
    let three = k(3.0);
    [
        y00,
        c1 * y,
        c1 * z,
        c1 * x,
        c2 * (x * y),
        c2 * (y * z),
        c20 * (three * (z * z) * inv_r2 - k(1.0)),
        c2 * (x * z),
        c22 * ((x - y) * (x + y)),
    ]
}

/// Row `i` of `out` (`out[9 i..9 i + 9]`) = [`eval_l2`](crate::eval_l2)`(dirs[i])` (unit directions, as
/// given), for `min(dirs.len(), out.len() / 9)` rows.
#[inline(always)]
pub fn l2_rows<T: Real, S: Slot<T>>(dirs: &[[T; 3]], out: &mut [S]) {
    for (&d, row) in dirs.iter().zip(rows::<S, 9>(out)) {
        store(row, l2(d));
    }
}

/// [`eval_l2`](crate::eval_l2) at [`LANES`] directions given as coordinate lanes: `out[k][i] = Y_k(dir i)`.
#[inline(always)]
fn l2_lanes<T: Real>(x: &[T; LANES], y: &[T; LANES], z: &[T; LANES]) -> [[T; LANES]; 9] {
    let mut v = [[T::ZERO; LANES]; 9];
    for i in 0..LANES {
        let r = l2([x[i], y[i], z[i]]);
        for (plane, r) in v.iter_mut().zip(r) {
            plane[i] = r;
        }
    }
    v
}

/// The unit-input basis in planar layout: `out[k * n + i] = Y_k(x[i], y[i], z[i])` for
/// `n = x.len()`. Requires `y.len() == z.len() == n` and `out.len() >= 9 n`; otherwise
/// nothing is written (the callers check the lengths first).
#[inline(always)]
pub fn l2_planes<T: Real, S: Slot<T>>(x: &[T], y: &[T], z: &[T], out: &mut [S]) {
    let n = x.len();
    if y.len() != n || z.len() != n {
        return;
    }
    if !super::tile::TILED {
        let Some(mut planes) = split9(out, n) else {
            return;
        };
        // Microcontrollers: one direction at a time, no chunk of eight (0.6 KiB of soft-float
        // f64 values) and no nine plane iterators on a small stack.
        for (i, ((&xi, &yi), &zi)) in x.iter().zip(y).zip(z).enumerate() {
            for (plane, v) in planes.iter_mut().zip(l2([xi, yi, zi])) {
                if let Some(d) = plane.get_mut(i) {
                    d.set(v);
                }
            }
        }
        return;
    }
    // Whole steps of two chunks of LANES directions, each plane's slice found from one base
    // and the plane stride: nine plane iterators would not fit in registers, and their
    // state went through the stack at every chunk. Two chunks write a whole cache line of
    // each f32 plane at once: when `n` is a multiple of 1024 the nine planes and the three
    // inputs fall in one set of the L1 cache, and half-written lines were evicted and read
    // back.
    let Some(out) = out.get_mut(..9 * n) else {
        return;
    };
    let step = 2 * LANES;
    let pairs = n - n % step;
    for i in (0..pairs).step_by(step) {
        let j = i + LANES;
        let (Some(xa), Some(ya), Some(za)) = (chunk(x, i), chunk(y, i), chunk(z, i)) else {
            return;
        };
        let (Some(xb), Some(yb), Some(zb)) = (chunk(x, j), chunk(y, j), chunk(z, j)) else {
            return;
        };
        let (va, vb) = (l2_lanes::<T>(xa, ya, za), l2_lanes::<T>(xb, yb, zb));
        for (k, (a, b)) in va.into_iter().zip(vb).enumerate() {
            if let Some((da, rest)) = out
                .get_mut(k * n + i..)
                .and_then(|p| p.split_first_chunk_mut::<LANES>())
                && let Some(db) = rest.first_chunk_mut::<LANES>()
            {
                S::set_row(da, a);
                S::set_row(db, b);
            }
        }
    }
    let tail = n - n % LANES;
    for i in (pairs..tail).step_by(LANES) {
        let (Some(xc), Some(yc), Some(zc)) = (chunk(x, i), chunk(y, i), chunk(z, i)) else {
            return;
        };
        let v = l2_lanes::<T>(xc, yc, zc);
        for (k, vals) in v.into_iter().enumerate() {
            if let Some(dst) = out
                .get_mut(k * n + i..)
                .and_then(|p| p.first_chunk_mut::<LANES>())
            {
                S::set_row(dst, vals);
            }
        }
    }
    // The tail, one direction at a time.
    for i in tail..n {
        let (Some(&xi), Some(&yi), Some(&zi)) = (x.get(i), y.get(i), z.get(i)) else {
            return;
        };
        for (k, v) in l2([xi, yi, zi]).into_iter().enumerate() {
            if let Some(d) = out.get_mut(k * n + i) {
                d.set(v);
            }
        }
    }
}

/// `LANES` values of `a` from `i`, if there are that many.
#[inline(always)]
fn chunk<T>(a: &[T], i: usize) -> Option<&[T; LANES]> {
    a.get(i..)?.first_chunk::<LANES>()
}

/// `out[..9n]` as nine planes of `n`, or `None` when it is shorter.
#[inline(always)]
fn split9<S>(out: &mut [S], n: usize) -> Option<[&mut [S]; 9]> {
    let (p0, r) = out.split_at_mut_checked(n)?;
    let (p1, r) = r.split_at_mut_checked(n)?;
    let (p2, r) = r.split_at_mut_checked(n)?;
    let (p3, r) = r.split_at_mut_checked(n)?;
    let (p4, r) = r.split_at_mut_checked(n)?;
    let (p5, r) = r.split_at_mut_checked(n)?;
    let (p6, r) = r.split_at_mut_checked(n)?;
    let (p7, r) = r.split_at_mut_checked(n)?;
    let (p8, _) = r.split_at_mut_checked(n)?;
    Some([p0, p1, p2, p3, p4, p5, p6, p7, p8])
}

/// One channel of [`RgbPoly`] at `d inv`, where `inv = 1 / |d|`, in any arithmetic (`T`, or
/// lane vectors holding one normal per lane: the same operations in the same order, so the
/// same bits): the linear terms scaled by `inv` and the quadratic ones by `inv^2`, so the
/// normal is never formed. Only the terms of the first `N` coefficients (1, 4 or 9: `lmax`
/// 0, 1 or 2) are formed; the others must be zero.
#[must_use]
#[inline(always)]
pub fn first_poly<U, const N: usize>(c: &[U; 9], d: [U; 3], inv: U) -> U
where
    U: Copy + Add<Output = U> + Sub<Output = U> + Mul<Output = U>,
{
    let [x, y, z] = d;
    if N <= 1 {
        return c[0];
    }
    let lin = c[1] * y + c[2] * z + c[3] * x;
    if N <= 4 {
        return c[0] + inv * lin;
    }
    let quad = c[4] * (x * y)
        + c[5] * (y * z)
        + c[6] * (z * z)
        + c[7] * (x * z)
        + c[8] * ((x - y) * (x + y));
    c[0] + inv * (lin + inv * quad)
}

/// RGB irradiance as a quadratic polynomial per channel: the Lambert factors and the
/// basis constants folded into the 27 lighting coefficients once per batch, so each normal
/// costs the five monomials and 3 x 9 multiply-adds.
#[derive(Clone, Copy)]
pub struct RgbPoly<T> {
    /// Per channel: coefficients of `1, y, z, x, xy, yz, z^2, xz, x^2 - y^2`.
    c: [[T; 9]; 3],
}

impl<T: Real> RgbPoly<T> {
    /// Folds `A_hat_l` and the basis constants into planar `light` (`R[9] G[9] B[9]`).
    #[must_use]
    #[inline(always)]
    pub fn new(light: &[T; 27]) -> Self {
        // Each factor A_hat_l times its basis constant is one f64 constant, rounded once to
        // `T` at compile time (scalar conversions of constants fold even at opt-level "s";
        // an array `map` over them does not, and costs firmware a call and `__aeabi_d2f`).
        const L: [f64; 3] = LAMBERT_L2;
        const K0: f64 = L[0] * C00; // A_0 Y_00
        const K1: f64 = L[1] * C1;
        const K2: f64 = L[2] * C2;
        const K20: f64 = L[2] * C20;
        const K22: f64 = L[2] * C22;
        let (k0, k1, k2) = (T::from_f64(K0), T::from_f64(K1), T::from_f64(K2));
        let (k20, k22) = (T::from_f64(K20), T::from_f64(K22));
        let k = [k0, k1, k1, k1, k2, k2, k20, k2, k22];
        let mut c = [[T::ZERO; 9]; 3];
        for (cc, lc) in c.iter_mut().zip(light.chunks_exact(9)) {
            for ((o, &l), &kk) in cc.iter_mut().zip(lc).zip(&k) {
                *o = l * kk;
            }
            // Y_{2,0} = C20 (3 z^2 - 1): the constant moves to the 1 term, 3 to z^2.
            cc[0] -= cc[6];
            cc[6] = T::from_f64(3.0) * cc[6];
        }
        Self { c }
    }

    /// `[E_r, E_g, E_b]` at a unit normal.
    #[must_use]
    #[inline(always)]
    pub fn eval(&self, n: [T; 3]) -> [T; 3] {
        let [x, y, z] = n;
        let m = [y, z, x, x * y, y * z, z * z, x * z, (x - y) * (x + y)];
        let mut e = [T::ZERO; 3];
        for (ec, c) in e.iter_mut().zip(&self.c) {
            *ec = c[0];
            for (&ck, &mk) in c[1..].iter().zip(&m) {
                *ec += ck * mk;
            }
        }
        e
    }

    /// The first channel's coefficients, of `1, y, z, x, xy, yz, z^2, xz, x^2 - y^2`.
    #[must_use]
    #[inline(always)]
    pub fn first(&self) -> &[T; 9] {
        &self.c[0]
    }

    /// Row `i` of `out` (`out[3 i..3 i + 3]`) = [`eval`](Self::eval)`(normals[i])`, for
    /// `min(normals.len(), out.len() / 3)` rows.
    #[inline(always)]
    pub fn rows<S: Slot<T>>(&self, normals: &[[T; 3]], out: &mut [S]) {
        for (&n, row) in normals.iter().zip(rows::<S, 3>(out)) {
            store(row, self.eval(n));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one-direction closed form is the batch's `rsqrt` form, bit for bit, where the
    /// square root is software; where it is an instruction the two differ by a few ulp of
    /// the band norm (here: within 4 ulp of each band's `sqrt((2l+1)/(4 pi))`).
    #[test]
    fn normalized_r2_is_the_rsqrt_form_or_within_4_ulp() {
        fn case<T: Real>(d: [T; 3]) {
            let Some(r2) = safe_norm2(d) else {
                panic!("{:?} not ordinary", d.map(T::to_f64));
            };
            let (a, b) = (l2_normalized_r2(d, r2), l2_normalized(d));
            for k in 0..9 {
                let (a, b) = (a[k].to_f64(), b[k].to_f64());
                if HARDWARE_SQRT {
                    let band = [0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 2.0][k];
                    let norm = libm::sqrt((2.0 * band + 1.0) / (4.0 * core::f64::consts::PI));
                    let ulp = T::EPSILON.to_f64() * norm;
                    assert!((a - b).abs() <= 4.0 * ulp, "{k}: {a} {b}");
                } else {
                    assert_eq!(a.to_bits(), b.to_bits(), "{k}");
                }
            }
        }
        let mut s = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..2000 {
            let mut next = || {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            };
            // Lengths from 2^-12 to 2^12, both precisions.
            let scale = libm::exp2((12.0 * next()).round());
            let d = [next() * scale, next() * scale, next() * scale];
            case::<f64>(d);
            case::<f32>(d.map(|c| c as f32));
        }
    }

    /// Each constant is the f64 nearest its closed form: the reference digits are mpmath's
    /// at 30 significant digits, parsed with correct rounding.
    #[test]
    fn constants_are_correctly_rounded() {
        let cases: [(f64, &str, &str); 5] = [
            (C00, "0.282094791773878143474039725780", "1/2 sqrt(1/pi)"),
            (C1, "0.488602511902919921586384622838", "1/2 sqrt(3/pi)"),
            (C2, "1.09254843059207907054338570580", "1/2 sqrt(15/pi)"),
            (C20, "0.315391565252520006030893690296", "1/4 sqrt(5/pi)"),
            (C22, "0.546274215296039535271692852901", "1/4 sqrt(15/pi)"),
        ];
        for (got, digits, what) in cases {
            assert_eq!(got, digits.parse::<f64>().unwrap(), "{what}");
        }
    }

    /// The l <= 2 Lambert factors equal the general closed form.
    #[test]
    fn lambert_l2_is_a_hat() {
        for (l, &a) in LAMBERT_L2.iter().enumerate() {
            assert_eq!(a, crate::irradiance::lambert::<f64>(l).unwrap(), "l = {l}");
        }
    }
}
