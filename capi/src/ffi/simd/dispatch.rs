//! Run-time choice of the batch kernels' instruction set: on x86-64, AVX2 + FMA when the
//! CPU and the OS (YMM state saved, `XGETBV`) support it, else the baseline (SSE2) build.
//!
//! The kernels are `spharm::internal::kernels`' `#[inline(always)]` functions, instantiated twice:
//! once for the target the library is built for, once inside a
//! `#[target_feature(enable = "avx2,fma")]` function. The CPU check (`CPUID` and `XGETBV`
//! for the YMM state, by the `cpufeatures` crate) runs once; its answer is cached in an
//! atomic. Both builds compute the same operations in the same order (Rust never contracts
//! `a * b + c` into an FMA), so they give identical bits: `tests` below holds them equal.
//!
//! The AVX2 build is used where it is faster on the machines measured (validation, planar
//! output, RGB irradiance). For row (AoS) output of the basis the compiler's 256-bit
//! shuffles lose to its 128-bit ones, so the generic row kernels run the baseline build;
//! with AVX2 + FMA the l <= 2 rows come instead from the hand-written intrinsic kernels of
//! `avx2` (`f32`) and from the lane kernel `l2_lanes::rows_normalized` over
//! [`super::lanes::F64x4`] (`f64`): explicit de-interleave and transpose, `spharm::eval`'s
//! square root and division, so `eval`'s bits (the baseline build's rows use the
//! multiply-only `rsqrt`, within 4 ulp of them).
//!
//! `SPHARM_SIMD=baseline` in the environment (read once, hosted builds only) forces the
//! baseline path, for benchmarks and tests; off x86-64 everything is the baseline build.

use core::mem::MaybeUninit;
use spharm::Real;
use spharm::internal::kernels as k;

#[cfg(target_arch = "x86_64")]
mod x86 {
    use core::sync::atomic::{AtomicU8, Ordering};

    const UNKNOWN: u8 = 0;
    const BASELINE: u8 = 1;
    const AVX2: u8 = 2;

    static LEVEL: AtomicU8 = AtomicU8::new(UNKNOWN);

    /// True when AVX2 and FMA may be used: checked once, then cached.
    #[inline]
    pub(crate) fn avx2() -> bool {
        match LEVEL.load(Ordering::Relaxed) {
            UNKNOWN => {
                let level = if !forced_baseline() && detect() {
                    AVX2
                } else {
                    BASELINE
                };
                LEVEL.store(level, Ordering::Relaxed);
                level == AVX2
            }
            level => level == AVX2,
        }
    }

    /// Forces the baseline path (`true`) or redoes the detection (`false`): for tests.
    #[cfg(test)]
    pub(crate) fn force_baseline(on: bool) {
        LEVEL.store(if on { BASELINE } else { UNKNOWN }, Ordering::Relaxed);
    }

    #[cfg(all(not(feature = "no-panic-check"), not(target_os = "none")))]
    fn forced_baseline() -> bool {
        std::env::var_os("SPHARM_SIMD").is_some_and(|v| v == "baseline")
    }

    #[cfg(any(feature = "no-panic-check", target_os = "none"))]
    fn forced_baseline() -> bool {
        false
    }

    // CPUID (AVX2, FMA and what Rust's `avx2` and `fma` features imply) and XGETBV (the OS
    // saves the YMM state), by the `cpufeatures` crate: no_std, no panic path, its own
    // answer cached in an atomic too.
    cpufeatures::new!(avx2_fma, "avx2", "fma");

    /// True when the CPU and the OS support AVX2 and FMA.
    #[cold]
    pub(crate) fn detect() -> bool {
        avx2_fma::get()
    }
}

/// Calls `$kernel($args)` in its AVX2 + FMA instantiation when the CPU has it, else in the
/// baseline one.
macro_rules! dispatch {
    ($avx2:ident, $kernel:expr, ($($arg:ident: $ty:ty),*) -> $ret:ty) => {{
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2,fma")]
            fn $avx2<T: Real>($($arg: $ty),*) -> $ret {
                $kernel($($arg),*)
            }
            if x86::avx2() {
                // SAFETY: the CPU and the OS support AVX2 and FMA (checked above).
                return unsafe { $avx2::<T>($($arg),*) };
            }
        }
        $kernel($($arg),*)
    }};
}

/// [`k::all_ordinary`]: every direction takes the fast normalizing path (with AVX2 + FMA,
/// the intrinsic `avx2::all_ordinary_f32` in `f32` and the lane form in `f64`: the same
/// answer).
pub(crate) fn all_ordinary<T: Real>(dirs: &[[T; 3]]) -> bool {
    #[cfg(target_arch = "x86_64")]
    if core::mem::size_of::<T>() == 4 && x86::avx2() {
        // SAFETY: `Real` is sealed (f32 and f64 only), so a 4-byte `T` is f32; AVX2 and FMA
        // are available (checked).
        unsafe {
            let d = core::slice::from_raw_parts(dirs.as_ptr().cast::<[f32; 3]>(), dirs.len());
            return super::avx2::all_ordinary_f32(d);
        }
    }
    #[cfg(target_arch = "x86_64")]
    if core::mem::size_of::<T>() == 8 && x86::avx2() {
        // SAFETY: as above, an 8-byte `T` is f64.
        unsafe {
            let d = core::slice::from_raw_parts(dirs.as_ptr().cast::<[f64; 3]>(), dirs.len());
            return all_ordinary_f64_avx2(d);
        }
    }
    dispatch!(avx2, k::all_ordinary::<T>, (dirs: &[[T; 3]]) -> bool)
}

/// [`k::all_ordinary`] in `f64`, four directions per step in AVX2 registers (the same
/// answer; the compiler's own vectorization of the scalar test spills its shuffles).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn all_ordinary_f64_avx2(dirs: &[[f64; 3]]) -> bool {
    k::l2_lanes::all_ordinary::<f64, super::lanes::F64x4>(dirs)
}

/// Directions and output rows in `U`.
#[cfg(target_arch = "x86_64")]
type Rows<'a, U> = (&'a [[U; 3]], &'a mut [MaybeUninit<U>]);

/// `dirs` and `out` as `U` when `T` is `U` and the CPU has AVX2 and FMA: the case of the
/// hand-written kernels (`f32`) and of the lane kernels over [`super::lanes`] (`f64`).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn avx2_as<'a, U: Real, T: Real>(
    dirs: &'a [[T; 3]],
    out: &'a mut [MaybeUninit<T>],
) -> Option<Rows<'a, U>> {
    if core::mem::size_of::<T>() != core::mem::size_of::<U>() || !x86::avx2() {
        return None;
    }
    // SAFETY: `Real` is sealed and implemented for f32 and f64 only, so `T` and `U` of one
    // size are one type: the casts keep type, length, lifetime and provenance.
    unsafe {
        Some((
            core::slice::from_raw_parts(dirs.as_ptr().cast::<[U; 3]>(), dirs.len()),
            core::slice::from_raw_parts_mut(out.as_mut_ptr().cast::<MaybeUninit<U>>(), out.len()),
        ))
    }
}

/// [`k::l2_rows_normalized`] with rows of `N` (1, 4 or 9: `lmax` 0, 1 or 2): for rows of 9
/// or 4 with AVX2 + FMA, the hand-written intrinsic kernels `avx2::l2_rows_normalized_f32`
/// and `avx2::l1_rows_normalized_f32` in `f32`, the lane kernel
/// [`l2_rows_normalized_f64_avx2`] in `f64` (`spharm::eval`'s operations: its bits);
/// otherwise the generic kernel, built for AVX2 + FMA where the CPU has them (the same
/// operations, so the same bits), else the baseline build (see the module docs).
pub(crate) fn l2_rows_normalized<T: Real, const N: usize>(
    dirs: &[[T; 3]],
    out: &mut [MaybeUninit<T>],
) {
    #[cfg(target_arch = "x86_64")]
    {
        if (N == 9 || N == 4)
            && let Some((d, o)) = avx2_as::<f32, T>(dirs, out)
        {
            // SAFETY: AVX2 and FMA are available (checked by `avx2_as`).
            unsafe {
                if N == 9 {
                    super::avx2::l2_rows_normalized_f32(d, o)
                } else {
                    super::avx2::l1_rows_normalized_f32(d, o)
                }
            };
            return;
        }
        if (N == 9 || N == 4)
            && let Some((d, o)) = avx2_as::<f64, T>(dirs, out)
        {
            // SAFETY: AVX2 and FMA are available (checked by `avx2_as`).
            unsafe { l2_rows_normalized_f64_avx2::<N>(d, o) };
            return;
        }
        #[target_feature(enable = "avx2,fma")]
        fn avx2<T: Real, const N: usize>(dirs: &[[T; 3]], out: &mut [MaybeUninit<T>]) {
            k::l2_rows_normalized::<T, MaybeUninit<T>, N>(dirs, out)
        }
        if x86::avx2() {
            // SAFETY: the CPU and the OS support AVX2 and FMA (checked above).
            return unsafe { avx2::<T, N>(dirs, out) };
        }
    }
    k::l2_rows_normalized::<T, MaybeUninit<T>, N>(dirs, out);
}

/// Rows of `N` (4 or 9) in `f64`, four directions per step in AVX2 registers,
/// de-interleaved and transposed by [`super::lanes::F64x4`], `1/r^2` and `1/r =
/// sqrt(r^2) / r^2` by `vdivpd` and `vsqrtpd` in parallel: `spharm::eval`'s operations, so
/// its bits. On the machine measured the divider is the bound, and still a third faster
/// than the generic kernel's multiply-only `rsqrt` (four Newton steps in f64).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn l2_rows_normalized_f64_avx2<const N: usize>(dirs: &[[f64; 3]], out: &mut [MaybeUninit<f64>]) {
    k::l2_lanes::rows_normalized::<f64, super::lanes::F64x4, MaybeUninit<f64>, N>(dirs, out);
}

/// [`k::l2_rows`]: for `f32` with AVX2 + FMA, the hand-written intrinsic kernel
/// `avx2::l2_rows_f32` (the same bits), else the baseline build (see the module docs).
pub(crate) fn l2_rows<T: Real>(dirs: &[[T; 3]], out: &mut [MaybeUninit<T>]) {
    #[cfg(target_arch = "x86_64")]
    if let Some((d, o)) = avx2_as::<f32, T>(dirs, out) {
        // SAFETY: AVX2 and FMA are available (checked by `avx2_as`).
        unsafe { super::avx2::l2_rows_f32(d, o) };
        return;
    }
    k::l2_rows(dirs, out);
}

/// The basis at `dirs[i] / |dirs[i]|` into row `i` of `out` for `3 <= lmax <= TILE_LMAX` (the
/// tiled kernels of `spharm::internal::kernels::tile`, `spharm::eval`'s bits): with AVX2 +
/// FMA in sixteen `f32` or eight `f64` lanes of [`super::lanes`] (two registers) up to
/// `SMALL_LMAX` and in eight or four above, else the baseline build's arrays. Every direction must be valid (the caller checked).
pub(crate) fn eval_rows<T: Real>(lmax: usize, dirs: &[[T; 3]], out: &mut [MaybeUninit<T>]) {
    #[cfg(target_arch = "x86_64")]
    if x86::avx2() {
        if core::mem::size_of::<T>() == 4 {
            // SAFETY: `Real` is sealed (f32 and f64 only), so a 4-byte `T` is f32: the casts
            // keep length, lifetime and provenance. AVX2 and FMA are available (checked).
            unsafe {
                let d = core::slice::from_raw_parts(dirs.as_ptr().cast::<[f32; 3]>(), dirs.len());
                let o = core::slice::from_raw_parts_mut(
                    out.as_mut_ptr().cast::<MaybeUninit<f32>>(),
                    out.len(),
                );
                eval_rows_f32_avx2(lmax, d, o);
            }
        } else {
            // SAFETY: as above, an 8-byte `T` is f64.
            unsafe {
                let d = core::slice::from_raw_parts(dirs.as_ptr().cast::<[f64; 3]>(), dirs.len());
                let o = core::slice::from_raw_parts_mut(
                    out.as_mut_ptr().cast::<MaybeUninit<f64>>(),
                    out.len(),
                );
                eval_rows_f64_avx2(lmax, d, o);
            }
        }
        return;
    }
    let fallback = &mut spharm::internal::OneDirection;
    if core::mem::size_of::<T>() == 4 {
        k::tile::eval_batch_rows::<T, k::lane::Simd<T, 8>, _>(lmax, dirs, out, fallback);
    } else {
        k::tile::eval_batch_rows::<T, k::lane::Simd<T, 4>, _>(lmax, dirs, out, fallback);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn eval_rows_f32_avx2(lmax: usize, dirs: &[[f32; 3]], out: &mut [MaybeUninit<f32>]) {
    let fallback = &mut spharm::internal::OneDirection;
    // Two chunks per tile where the bands are few (the recurrence's latency dominates).
    k::tile::eval_small_rows::<f32, super::lanes::F32x16, _>(lmax, dirs, out, fallback);
    k::tile::eval_large_rows::<f32, super::lanes::F32x8, _>(lmax, dirs, out, fallback);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn eval_rows_f64_avx2(lmax: usize, dirs: &[[f64; 3]], out: &mut [MaybeUninit<f64>]) {
    let fallback = &mut spharm::internal::OneDirection;
    k::tile::eval_small_rows::<f64, super::lanes::F64x8, _>(lmax, dirs, out, fallback);
    k::tile::eval_large_rows::<f64, super::lanes::F64x4, _>(lmax, dirs, out, fallback);
}

/// Irradiance at many normals (`spharm::internal::irradiance_batch_slots`: the basis
/// kernels summed against the coefficients times the Lambert factors): with
/// AVX2 and FMA in eight `f32` or four `f64` lanes of [`super::lanes`], else the baseline
/// build's arrays. The light must be checked and exactly `(lmax+1)^2` long, every normal
/// valid (`spharm::internal::irradiance_batch_with` passes only such calls on), and
/// `ordinary` = [`all_ordinary`]`(normals)`.
pub(crate) fn irradiance_rows<T: Real, S: k::Slot<T>>(
    lmax: usize,
    light: &[T],
    normals: &[[T; 3]],
    ordinary: bool,
    out: &mut [S],
) {
    #[cfg(target_arch = "x86_64")]
    if x86::avx2() {
        if core::mem::size_of::<T>() == 4 {
            // SAFETY: `Real` is sealed (f32 and f64 only), so a 4-byte `T` is f32, and `Slot`
            // is sealed (`T` or `MaybeUninit<T>`, laid out as `T`): the casts keep length,
            // lifetime and provenance. AVX2 and FMA are available (checked).
            unsafe {
                let l = core::slice::from_raw_parts(light.as_ptr().cast::<f32>(), light.len());
                let n =
                    core::slice::from_raw_parts(normals.as_ptr().cast::<[f32; 3]>(), normals.len());
                let o = core::slice::from_raw_parts_mut(
                    out.as_mut_ptr().cast::<MaybeUninit<f32>>(),
                    out.len(),
                );
                irradiance_f32_avx2(lmax, l, n, ordinary, o);
            }
        } else {
            // SAFETY: as above, an 8-byte `T` is f64.
            unsafe {
                let l = core::slice::from_raw_parts(light.as_ptr().cast::<f64>(), light.len());
                let n =
                    core::slice::from_raw_parts(normals.as_ptr().cast::<[f64; 3]>(), normals.len());
                let o = core::slice::from_raw_parts_mut(
                    out.as_mut_ptr().cast::<MaybeUninit<f64>>(),
                    out.len(),
                );
                irradiance_f64_avx2(lmax, l, n, ordinary, o);
            }
        }
        return;
    }
    if core::mem::size_of::<T>() == 4 {
        spharm::internal::irradiance_batch_slots::<T, k::lane::Simd<T, 8>, k::lane::Simd<T, 8>, S>(
            lmax, light, normals, ordinary, out,
        );
    } else {
        spharm::internal::irradiance_batch_slots::<T, k::lane::Simd<T, 4>, k::lane::Simd<T, 4>, S>(
            lmax, light, normals, ordinary, out,
        );
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn irradiance_f32_avx2(
    lmax: usize,
    light: &[f32],
    normals: &[[f32; 3]],
    ordinary: bool,
    out: &mut [MaybeUninit<f32>],
) {
    // Two chunks per tile up to SMALL_LMAX, as for the basis rows.
    spharm::internal::irradiance_batch_slots::<
        f32,
        super::lanes::F32x8,
        super::lanes::F32x16,
        MaybeUninit<f32>,
    >(lmax, light, normals, ordinary, out);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn irradiance_f64_avx2(
    lmax: usize,
    light: &[f64],
    normals: &[[f64; 3]],
    ordinary: bool,
    out: &mut [MaybeUninit<f64>],
) {
    spharm::internal::irradiance_batch_slots::<
        f64,
        super::lanes::F64x4,
        super::lanes::F64x8,
        MaybeUninit<f64>,
    >(lmax, light, normals, ordinary, out);
}

/// [`k::l2_planes`].
pub(crate) fn l2_planes<T: Real>(x: &[T], y: &[T], z: &[T], out: &mut [MaybeUninit<T>]) {
    dispatch!(
        avx2,
        k::l2_planes::<T, MaybeUninit<T>>,
        (x: &[T], y: &[T], z: &[T], out: &mut [MaybeUninit<T>]) -> ()
    )
}

/// [`k::RgbPoly::rows`].
pub(crate) fn rgb_rows<T: Real>(
    poly: &k::RgbPoly<T>,
    normals: &[[T; 3]],
    out: &mut [MaybeUninit<T>],
) {
    dispatch!(
        avx2,
        k::RgbPoly::<T>::rows::<MaybeUninit<T>>,
        (poly: &k::RgbPoly<T>, normals: &[[T; 3]], out: &mut [MaybeUninit<T>]) -> ()
    )
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use std::vec::Vec;

    /// Runs `f` once on each path (baseline forced, then detected) and returns both results.
    /// Tests run in parallel: one `both` at a time, so the forced path is the one run.
    static LEVEL_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

    fn both<R>(mut f: impl FnMut() -> R) -> (R, R) {
        let _serial = LEVEL_LOCK.lock().unwrap_or_else(|e| e.into_inner());
        x86::force_baseline(true);
        let base = f();
        x86::force_baseline(false);
        let detected = f();
        (base, detected)
    }

    fn dirs(n: usize) -> Vec<[f32; 3]> {
        let mut s = 0x9e37_79b9_u32;
        let mut r = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s >> 8) as f32 / (1u32 << 23) as f32 - 1.0
        };
        (0..n).map(|_| [r(), r(), r()]).collect()
    }

    fn bits<T: Real>(v: &[MaybeUninit<T>]) -> Vec<u64> {
        // SAFETY: the kernels wrote every element.
        v.iter()
            .map(|x| unsafe { x.assume_init() }.to_f64().to_bits())
            .collect()
    }

    #[test]
    fn both_paths_give_the_same_bits() {
        std::println!("avx2 + fma available: {}", x86::detect());
        for n in [0, 1, 7, 8, 9, 15, 16, 17, 100] {
            let d = dirs(n);
            let (a, b) = both(|| all_ordinary(&d));
            assert!(a && b);
            let (x, y, z): (Vec<f32>, Vec<f32>, Vec<f32>) = (
                d.iter().map(|v| v[0]).collect(),
                d.iter().map(|v| v[1]).collect(),
                d.iter().map(|v| v[2]).collect(),
            );
            let (a, b) = both(|| {
                let mut out = std::vec![MaybeUninit::new(7.0f32); 9 * n];
                l2_planes(&x, &y, &z, &mut out);
                bits(&out)
            });
            assert_eq!(a, b, "planes, n = {n}");
            let light: [f32; 27] = core::array::from_fn(|i| (i as f32 * 0.37).sin());
            let poly = k::RgbPoly::new(&light);
            let (a, b) = both(|| {
                let mut out = std::vec![MaybeUninit::new(7.0f32); 3 * n];
                rgb_rows(&poly, &d, &mut out);
                bits(&out)
            });
            assert_eq!(a, b, "rgb, n = {n}");
            let mut bad = d.clone();
            if let Some(v) = bad.last_mut() {
                *v = [0.0, 0.0, 0.0];
                let (a, b) = both(|| all_ordinary(&bad));
                assert!(!a && !b);
            }
        }
    }

    /// Directions whose squared norms span most of the fast path's range (2^-30 to 2^30), the
    /// axes, poles and near-poles, and directions with equal or opposite components.
    fn normalizing_dirs() -> Vec<[f32; 3]> {
        let mut v: Vec<[f32; 3]> = dirs(300)
            .into_iter()
            .enumerate()
            .map(|(i, d)| {
                let s = 2.0f32.powf((i % 57) as f32 * 0.5 - 14.0);
                d.map(|c| c * s)
            })
            .filter(|d| d.iter().any(|&c| c.abs() > 1e-5))
            .collect();
        for s in [1.0f32, -1.0, 3.5e-4, 2.0e4] {
            v.extend([
                [s, 0.0, 0.0],
                [0.0, s, 0.0],
                [0.0, 0.0, s],
                [1e-4 * s, -1e-4 * s, s],
                [s, s, s],
                [s, -s, 0.5 * s],
            ]);
        }
        v
    }

    /// Worst |row - eval(2, d)| over rows of `out`, in ulp (f32) of the band norm
    /// sqrt((2l+1)/(4 pi)): the measure of tests/simd.rs.
    fn worst_vs_eval(d: &[[f32; 3]], out: &[MaybeUninit<f32>]) -> f64 {
        let mut worst = 0.0f64;
        for (dir, row) in d.iter().zip(out.chunks_exact(9)) {
            let mut want = [0.0f32; 9];
            spharm::eval(2, *dir, &mut want).unwrap();
            for (k, (g, &w)) in row.iter().zip(&want).enumerate() {
                // SAFETY: the kernel wrote every element of the first 9 d.len().
                let g = unsafe { g.assume_init() };
                let l = [0, 1, 1, 1, 2, 2, 2, 2, 2][k] as f64;
                let norm = ((2.0 * l + 1.0) / (4.0 * core::f64::consts::PI)).sqrt();
                let e = (g as f64 - w as f64).abs() / (norm * f32::EPSILON as f64);
                assert!(e.is_finite(), "{dir:?} k {k}: {g} vs {w}");
                worst = worst.max(e);
            }
        }
        worst
    }

    #[test]
    fn normalizing_rows_match_eval_on_both_paths_within_4_ulp() {
        let pool = normalizing_dirs();
        assert!(all_ordinary(&pool));
        let mut worst = [0.0f64; 2];
        for n in (0..=2 * k::LANES + 1).chain([pool.len() - 3, pool.len()]) {
            let d = &pool[pool.len() - n..];
            let (a, b) = both(|| {
                let mut out = std::vec![MaybeUninit::new(7.0f32); 9 * n + 4];
                l2_rows_normalized::<f32, 9>(d, &mut out[..9 * n]);
                // Nothing past the 9 n elements given.
                assert!(
                    out[9 * n..]
                        .iter()
                        .all(|v| unsafe { v.assume_init() } == 7.0)
                );
                out
            });
            worst[0] = worst[0].max(worst_vs_eval(d, &a));
            worst[1] = worst[1].max(worst_vs_eval(d, &b));
        }
        std::println!(
            "l <= 2 normalizing rows vs eval: baseline {:.2}, detected {:.2} ulp of the band norm",
            worst[0],
            worst[1]
        );
        assert!(worst[0] <= 4.0 && worst[1] <= 4.0, "{worst:?}");
    }

    /// Normalizing rows of `N` for every direction of `d`.
    fn rows_of<T: Real, const N: usize>(d: &[[T; 3]]) -> Vec<u64> {
        let mut out = std::vec![MaybeUninit::new(T::ZERO); N * d.len()];
        l2_rows_normalized::<T, N>(d, &mut out);
        bits(&out)
    }

    // Rows of 1, 4 and 9 (lmax 0, 1, 2): where both paths run the generic kernel, the same
    // bits on both; on each path, the narrower rows are the rows of 9 cut short.
    #[test]
    fn generic_normalizing_rows_are_the_same_on_both_paths_and_cut_short() {
        let p32 = normalizing_dirs();
        let p64: Vec<[f64; 3]> = p32.iter().map(|d| d.map(f64::from)).collect();
        let cut = |long: &[u64], k: usize| -> Vec<u64> {
            long.chunks_exact(9).flat_map(|r| r[..k].to_vec()).collect()
        };
        // f64: the generic kernel's rows on the baseline path; with AVX2, rows of 9 and 4
        // come from the lane kernel (eval's form, below), rows of 1 from the generic one.
        let (a9, b9) = both(|| rows_of::<f64, 9>(&p64));
        let (a4, b4) = both(|| rows_of::<f64, 4>(&p64));
        let (a1, b1) = both(|| rows_of::<f64, 1>(&p64));
        assert_eq!(
            (cut(&a9, 4), cut(&a9, 1)),
            (a4, a1.clone()),
            "f64 baseline rows cut short"
        );
        assert_eq!(cut(&b9, 4), b4, "f64 detected rows of 4");
        assert_eq!(a1, b1, "f64 rows of 1");
        // f32: the generic kernel's rows on the baseline path; with AVX2, rows of 9 and 4
        // come from the intrinsic kernels, rows of 1 from the generic one.
        let (a9, b9) = both(|| rows_of::<f32, 9>(&p32));
        let (a4, b4) = both(|| rows_of::<f32, 4>(&p32));
        let (a1, b1) = both(|| rows_of::<f32, 1>(&p32));
        assert_eq!(
            (cut(&a9, 4), cut(&a9, 1)),
            (a4, a1.clone()),
            "f32 baseline rows cut short"
        );
        assert_eq!(cut(&b9, 4), b4, "f32 detected rows of 4");
        assert_eq!(a1, b1, "f32 rows of 1");
    }

    #[test]
    fn avx2_kernel_matches_eval_and_rows_do_not_depend_on_position() {
        if !x86::detect() {
            std::println!("no AVX2 + FMA here: the intrinsic kernel is not run");
            return;
        }
        let pool = normalizing_dirs();
        let run = |d: &[[f32; 3]]| {
            let mut out = std::vec![MaybeUninit::new(7.0f32); 9 * d.len()];
            // SAFETY: the CPU has AVX2 and FMA (checked above).
            unsafe { super::super::avx2::l2_rows_normalized_f32(d, &mut out) };
            out
        };
        let all = run(&pool);
        let worst = worst_vs_eval(&pool, &all);
        std::println!("avx2 kernel vs eval: {worst:.2} ulp of the band norm");
        // The scalar path's operations in its order: eval's bits.
        assert_eq!(worst, 0.0);
        // Every block length and offset: the tail computes the same function as a block.
        for n in 0..=2 * k::LANES + 1 {
            for start in [0, 3, 29] {
                let part = run(&pool[start..start + n]);
                assert_eq!(bits(&part), bits(&all[9 * start..9 * (start + n)]), "n {n}");
            }
        }
        // Rows of 4 (lmax 1): the rows of 9 cut short, at every block length and offset.
        let run4 = |d: &[[f32; 3]]| {
            let mut out = std::vec![MaybeUninit::new(7.0f32); 4 * d.len()];
            // SAFETY: as above.
            unsafe { super::super::avx2::l1_rows_normalized_f32(d, &mut out) };
            bits(&out)
        };
        let cut4 =
            |v: &[u64]| -> Vec<u64> { v.chunks_exact(9).flat_map(|r| r[..4].to_vec()).collect() };
        assert_eq!(run4(&pool), cut4(&bits(&all)));
        for n in 0..=2 * k::LANES + 1 {
            for start in [0, 3, 29] {
                let part = run4(&pool[start..start + n]);
                let want = cut4(&bits(&all[9 * start..9 * (start + n)]));
                assert_eq!(part, want, "rows of 4, n {n}");
            }
        }
        let mut short4 = std::vec![MaybeUninit::new(7.0f32); 4 * 10 + 3];
        // SAFETY: as above.
        unsafe { super::super::avx2::l1_rows_normalized_f32(&pool[..12], &mut short4) };
        assert_eq!(bits(&short4[..40]), cut4(&bits(&all[..90])));
        assert!(
            short4[40..]
                .iter()
                .all(|v| unsafe { v.assume_init() } == 7.0)
        );
        // An output shorter than 9 n: only whole rows that fit are written.
        let mut short = std::vec![MaybeUninit::new(7.0f32); 9 * 10 + 5];
        // SAFETY: as above.
        unsafe { super::super::avx2::l2_rows_normalized_f32(&pool[..12], &mut short) };
        assert_eq!(bits(&short[..90]), bits(&all[..90]));
        assert!(
            short[90..]
                .iter()
                .all(|v| unsafe { v.assume_init() } == 7.0)
        );
    }

    // The f64 lane kernel (AVX2): eval's bits, rows of 4 the rows of 9 cut short, each row
    // the same wherever it sits, and nothing written past the whole rows that fit.
    #[test]
    fn f64_avx2_rows_equal_eval_bit_for_bit_wherever_they_sit() {
        if !x86::detect() {
            std::println!("no AVX2 + FMA here: the lane kernel is not run");
            return;
        }
        let pool: Vec<[f64; 3]> = normalizing_dirs()
            .iter()
            .map(|d| d.map(f64::from))
            .collect();
        fn run<const N: usize>(d: &[[f64; 3]], len: usize) -> Vec<MaybeUninit<f64>> {
            let mut out = std::vec![MaybeUninit::new(7.0f64); len];
            // SAFETY: the CPU has AVX2 and FMA (checked by the caller).
            unsafe { l2_rows_normalized_f64_avx2::<N>(d, &mut out) };
            out
        }
        let eval_rows = |d: &[[f64; 3]], n: usize| -> Vec<u64> {
            let mut v = Vec::new();
            for &d in d {
                let mut y = [0.0f64; 9];
                spharm::eval(2, d, &mut y).unwrap();
                v.extend(y[..n].iter().map(|x| x.to_bits()));
            }
            v
        };
        assert_eq!(bits(&run::<9>(&pool, 9 * pool.len())), eval_rows(&pool, 9));
        assert_eq!(bits(&run::<4>(&pool, 4 * pool.len())), eval_rows(&pool, 4));
        for n in 0..=9 {
            for start in [0, 3, 29] {
                let d = &pool[start..start + n];
                assert_eq!(bits(&run::<9>(d, 9 * n)), eval_rows(d, 9), "9, n {n}");
                assert_eq!(bits(&run::<4>(d, 4 * n)), eval_rows(d, 4), "4, n {n}");
                // Room for n - 1 whole rows and part of one more: that part stays as it was.
                if n > 0 {
                    let short = run::<9>(d, 9 * n - 1);
                    assert_eq!(bits(&short[..9 * (n - 1)]), eval_rows(&d[..n - 1], 9));
                    assert!(
                        short[9 * (n - 1)..]
                            .iter()
                            .all(|v| unsafe { v.assume_init() } == 7.0)
                    );
                }
            }
        }
    }

    #[test]
    fn unit_rows_equal_eval_l2_bit_for_bit_on_both_paths() {
        let pool: Vec<[f32; 3]> = dirs(40)
            .into_iter()
            .map(|d| {
                let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-3);
                d.map(|c| c / r)
            })
            .chain([
                [0.0, 0.0, 1.0],
                [0.0, 0.0, -1.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
            ])
            .collect();
        for n in (0..=2 * k::LANES + 1).chain([pool.len()]) {
            let d = &pool[..n];
            let want: Vec<u64> = d
                .iter()
                .flat_map(|&v| spharm::eval_l2(v))
                .map(|v| (v as f64).to_bits())
                .collect();
            let (a, b) = both(|| {
                let mut out = std::vec![MaybeUninit::new(7.0f32); 9 * n + 4];
                l2_rows(d, &mut out[..9 * n]);
                assert!(
                    out[9 * n..]
                        .iter()
                        .all(|v| unsafe { v.assume_init() } == 7.0)
                );
                bits(&out[..9 * n])
            });
            assert_eq!(a, want, "baseline, n = {n}");
            assert_eq!(b, want, "detected, n = {n}");
            if x86::detect() {
                // The intrinsic kernel itself (the detected path may be forced to the
                // baseline by a test running in parallel).
                let mut out = std::vec![MaybeUninit::new(7.0f32); 9 * n];
                // SAFETY: the CPU has AVX2 and FMA.
                unsafe { super::super::avx2::l2_rows_f32(d, &mut out) };
                assert_eq!(bits(&out), want, "avx2, n = {n}");
            }
        }
    }

    #[test]
    fn avx2_validation_gives_the_generic_answer() {
        if !x86::detect() {
            return;
        }
        // Squared norms at, just inside and just outside [2^-STEP, 2^STEP], and values that
        // are never ordinary, at each place in batches around the lane widths.
        fn case<T: Real>(avx2: impl Fn(&[[T; 3]]) -> bool, step: i32, huge: f64, tiny: f64) {
            let good: Vec<[T; 3]> = dirs(150)
                .iter()
                .map(|d| d.map(|c| T::from_f64(f64::from(c))))
                .collect();
            let e = |s: f64| T::from_f64(2.0f64.powi(step / 2) * s);
            let edge = [
                T::ONE / e(1.0),
                T::ONE / e(1.0) * T::from_f64(0.999),
                e(1.0),
                e(1.0) * T::from_f64(1.001),
            ];
            let (z, one) = (T::ZERO, T::ONE);
            let bad = [
                [z, z, z],
                [T::from_f64(f64::NAN), z, one],
                [z, T::from_f64(f64::INFINITY), z],
                [z, z, T::from_f64(f64::NEG_INFINITY)],
                [T::from_f64(huge), z, z],
                [T::from_f64(tiny), z, z],
            ];
            for n in [1, 3, 4, 5, 7, 8, 9, 63, 64, 65, 150] {
                assert!(avx2(&good[..n]));
                for at in [0, n / 2, n - 1] {
                    for v in bad.iter().copied().chain(edge.map(|e| [z, e, z])) {
                        let mut d = good[..n].to_vec();
                        d[at] = v;
                        assert_eq!(avx2(&d), k::all_ordinary(&d), "n {n} at {at}");
                    }
                }
            }
            assert!(avx2(&[]));
        }
        // SAFETY (every call below): the CPU has AVX2 and FMA.
        case::<f32>(
            |d| unsafe { super::super::avx2::all_ordinary_f32(d) },
            32,
            1e20,
            1e-30,
        );
        case::<f64>(|d| unsafe { all_ordinary_f64_avx2(d) }, 256, 1e200, 1e-200);
    }

    /// The tiled rows (`3 <= lmax <= TILE_LMAX`; two chunks per tile up to `SMALL_LMAX` on
    /// the AVX2 path) equal `spharm::eval` bit for bit on both paths, at every count around
    /// the lane widths, for ordinary, polar, near-pole and extreme-length directions.
    #[test]
    fn tiled_rows_equal_eval_bit_for_bit_on_both_paths() {
        fn case<T: Real>(lmax: usize, dirs: &[[T; 3]]) {
            let n = (lmax + 1) * (lmax + 1);
            let (a, b) = both(|| {
                let mut out = std::vec![MaybeUninit::new(T::from_f64(7.0)); dirs.len() * n];
                eval_rows(lmax, dirs, &mut out);
                bits(&out)
            });
            for (i, &d) in dirs.iter().enumerate() {
                let mut want = std::vec![T::ZERO; n];
                spharm::eval(lmax, d, &mut want).unwrap();
                let want: Vec<u64> = want.iter().map(|v| v.to_f64().to_bits()).collect();
                let rows = i * n..(i + 1) * n;
                assert_eq!(
                    a[rows.clone()],
                    want[..],
                    "baseline lmax {lmax} dir {i} {d:?}"
                );
                assert_eq!(b[rows], want[..], "detected lmax {lmax} dir {i} {d:?}");
            }
        }
        let mut pool = normalizing_dirs();
        pool.extend([
            [0.01, -0.02, 1.0],
            [3e-3, 1e-3, -0.9],
            [1e-20, 0.0, 1.0],
            [0.0, 1e-30, -2.0],
            [1e30, -2e30, 5e29],
            [1e-30, 3e-31, -2e-30],
        ]);
        let p64: Vec<[f64; 3]> = pool.iter().map(|d| d.map(f64::from)).collect();
        for lmax in (3..=12).chain([16, 33]) {
            for len in [1, 3, 4, 7, 8, 9, 15, 16, 17, 31, 33, pool.len()] {
                case::<f32>(lmax, &pool[pool.len() - len..]);
                case::<f64>(lmax, &p64[p64.len() - len..]);
            }
        }
    }

    // E(n) = sum_{l,m} A_hat_l L_lm Y_lm(n): on both paths, at every band limit the kernels
    // serve and past them, the irradiance rows equal that sum formed in f64 from eval's
    // basis and the Lambert factors, within 1e-14 (f64) and 2e-6 (f32) of sum |terms|.
    #[test]
    fn irradiance_rows_are_the_lambert_weighted_basis_sum_on_both_paths_bit_for_bit() {
        fn case<T: Real>(lmax: usize, normals: &[[T; 3]], tol: f64) {
            let n = (lmax + 1) * (lmax + 1);
            let light: Vec<T> = (0..n)
                .map(|i| T::from_f64((i as f64 * 0.37 + 0.1).sin()))
                .collect();
            let (a, b) = both(|| {
                let mut out = std::vec![T::from_f64(7.0); normals.len()];
                irradiance_rows(lmax, &light, normals, all_ordinary(normals), &mut out);
                out
            });
            for (i, &d) in normals.iter().enumerate() {
                let mut y = std::vec![T::ZERO; n];
                spharm::eval(lmax, d, &mut y).unwrap();
                let (mut e, mut scale) = (0.0f64, 0.0f64);
                for l in 0..=lmax {
                    let w = spharm::irradiance::lambert::<f64>(l).unwrap();
                    for k in l * l..(l + 1) * (l + 1) {
                        let t = w * light[k].to_f64() * y[k].to_f64();
                        e += t;
                        scale += t.abs();
                    }
                }
                // The lanes of both builds do the same IEEE operations: the same bits.
                assert_eq!(
                    a[i].to_f64().to_bits(),
                    b[i].to_f64().to_bits(),
                    "lmax {lmax} normal {i} {d:?}"
                );
                for (path, got) in [("baseline", a[i]), ("detected", b[i])] {
                    let got = got.to_f64();
                    assert!(
                        (got - e).abs() <= tol * scale.max(1.0),
                        "lmax {lmax} {path} normal {i} {d:?}: {got} against {e}"
                    );
                }
            }
        }
        let mut pool = normalizing_dirs();
        // Beyond the polar switch, and closer to a pole than the tiles go.
        pool.extend([
            [0.01, -0.02, 1.0],
            [3e-3, 1e-3, -0.9],
            [1e-20, 0.0, 1.0],
            [0.0, 1e-30, -2.0],
        ]);
        let p64: Vec<[f64; 3]> = pool.iter().map(|d| d.map(f64::from)).collect();
        for lmax in (0..=12).chain([16, 31, 32, 33]) {
            for len in [1, 7, 9, pool.len()] {
                case::<f32>(lmax, &pool[pool.len() - len..], 2e-6);
                case::<f64>(lmax, &p64[p64.len() - len..], 1e-14);
            }
        }
    }
}
