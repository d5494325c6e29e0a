//! What both benchmark programs share: the C loops they time (`c/loops.c`, which call
//! `include/spharm.h` and sphericart's C API), the sphericart calculators, the clock and
//! CPU pinning, and the interleaved sampler.
//!
//! Method (bench/README.md): one thread pinned to one CPU (`sched_setaffinity`), timed by
//! its own CPU time (`clock_gettime(CLOCK_THREAD_CPUTIME_ID)`), so that time the scheduler
//! gives to other processes on a shared machine is not counted; a sample is K calls, K
//! calibrated so that a sample lasts at least the sample length; samples interleaved across
//! every implementation timed; the median reported.

use std::ffi::{c_int, c_void};

/// Input sets cycled over by the timed loops (call k reads set k % SETS).
pub const SETS: usize = 4;

/// (lmax + 1)^2.
pub fn ncoef(lmax: usize) -> usize {
    (lmax + 1) * (lmax + 1)
}

/// Lambert's A_l (Ramamoorthi and Hanrahan 2001, eq. 8): pi, 2 pi / 3, 0 for odd l > 1,
/// else 2 pi (-1)^(l/2 - 1) / ((l + 2)(l - 1)) l! / (2^l ((l/2)!)^2). The weights a user of
/// a basis library multiplies the lighting coefficients by to get irradiance.
pub fn lambert(l: usize) -> f64 {
    use std::f64::consts::PI;
    match l {
        0 => PI,
        1 => 2.0 * PI / 3.0,
        _ if l % 2 == 1 => 0.0,
        _ => {
            // l! / (2^l ((l/2)!)^2) = prod_{j=1}^{l/2} (2j - 1) / (2j)
            let h = l / 2;
            let c: f64 = (1..=h)
                .map(|j| (2 * j - 1) as f64 / (2 * j) as f64)
                .product();
            let sign = if h % 2 == 1 { 1.0 } else { -1.0 };
            2.0 * PI * sign / ((l + 2) as f64 * (l - 1) as f64) * c
        }
    }
}

// ------------------------------------------------------------------------------------------
// The C loops (c/loops.c)
// ------------------------------------------------------------------------------------------

/// The spharm entry points of a second build of the library (loaded with `dlopen`), as
/// `c/loops.c` calls them (`bench_native_*` loops).
#[repr(C)]
#[allow(missing_docs)]
pub struct NativeApi {
    pub eval_f32: Option<unsafe extern "C" fn(u32, *const f32, *mut f32, usize) -> i32>,
    pub eval_f64: Option<unsafe extern "C" fn(u32, *const f64, *mut f64, usize) -> i32>,
    pub eval_batch_f32:
        Option<unsafe extern "C" fn(u32, *const f32, usize, *mut f32, usize) -> i32>,
    pub eval_batch_f64:
        Option<unsafe extern "C" fn(u32, *const f64, usize, *mut f64, usize) -> i32>,
    pub irradiance_batch_f32: Option<
        unsafe extern "C" fn(u32, *const f32, usize, *const f32, usize, *mut f32, usize) -> i32,
    >,
    pub irradiance_batch_f64: Option<
        unsafe extern "C" fn(u32, *const f64, usize, *const f64, usize, *mut f64, usize) -> i32,
    >,
    pub eval_l2_f32: Option<unsafe extern "C" fn(*const f32, *mut f32) -> i32>,
    pub eval_l2_batch_f32: Option<unsafe extern "C" fn(*const f32, usize, *mut f32, usize) -> i32>,
    pub eval_l2_soa_f32: Option<
        unsafe extern "C" fn(*const f32, *const f32, *const f32, usize, *mut f32, usize) -> i32,
    >,
    pub irradiance_l2_rgb_batch_f32:
        Option<unsafe extern "C" fn(*const f32, *const f32, usize, *mut f32, usize) -> i32>,
}

/// The loops of `c/loops.c`. `sets` holds [`SETS`] sets of `count` directions; call k of a
/// loop reads set `(start + k) % SETS` and writes `out`, one row per direction.
#[allow(missing_docs)]
pub mod c {
    #[cfg(have_sphericart)]
    use std::ffi::c_void;
    macro_rules! loops {
        ($($name:ident($($a:ident: $t:ty),*) $(-> $r:ty)?;)*) => {
            unsafe extern "C" { $(pub fn $name($($a: $t),*) $(-> $r)?;)* }
        };
    }
    loops! {
        bench_c_eval_batch_f32(lmax: u32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_c_eval_batch_f64(lmax: u32, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize) -> i32;
        bench_native_eval_batch_f32(lmax: u32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_native_eval_batch_f64(lmax: u32, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize) -> i32;
        bench_c_eval_f32(lmax: u32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_c_eval_f64(lmax: u32, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize) -> i32;
        bench_native_eval_f32(lmax: u32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_native_eval_f64(lmax: u32, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize) -> i32;
        bench_c_irradiance_batch_f32(lmax: u32, light: *const f32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_c_irradiance_batch_f64(lmax: u32, light: *const f64, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize) -> i32;
        bench_native_irradiance_batch_f32(lmax: u32, light: *const f32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_native_irradiance_batch_f64(lmax: u32, light: *const f64, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize) -> i32;
        bench_c_eval_l2_batch_f32(sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_native_eval_l2_batch_f32(sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_c_eval_l2_soa_f32(sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_native_eval_l2_soa_f32(sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_c_eval_l2_f32(sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_native_eval_l2_f32(sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_c_irradiance_l2_rgb_batch_f32(light: *const f32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_native_irradiance_l2_rgb_batch_f32(light: *const f32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
        bench_store_f32(n: usize, count: usize, out: *mut f32, calls: usize);
        bench_store_f64(n: usize, count: usize, out: *mut f64, calls: usize);
        bench_dot_f32(n: usize, w: *const f32, y: *const f32, count: usize, out: *mut f32);
        bench_dot_f64(n: usize, w: *const f64, y: *const f64, count: usize, out: *mut f64);
        bench_rh_rgb_f32(light: *const f32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize);
        bench_rh_f32(light: *const f32, normals: *const f32, count: usize, out: *mut f32);
        bench_have_sphericart() -> i32;
    }
    #[cfg(have_sphericart)]
    loops! {
        bench_sc_new_f32(lmax: usize) -> *mut c_void;
        bench_sc_new_f64(lmax: usize) -> *mut c_void;
        bench_sc_delete_f32(c: *mut c_void);
        bench_sc_delete_f64(c: *mut c_void);
        bench_sc_threads_f32(c: *mut c_void) -> i32;
        bench_sc_threads_f64(c: *mut c_void) -> i32;
        bench_sc_array_f32(c: *mut c_void, lmax: usize, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize);
        bench_sc_array_f64(c: *mut c_void, lmax: usize, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize);
        bench_sc_sample_f32(c: *mut c_void, lmax: usize, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize);
        bench_sc_sample_f64(c: *mut c_void, lmax: usize, sets: *const f64, count: usize, out: *mut f64, start: usize, calls: usize);
        bench_sc_irradiance_f32(c: *mut c_void, lmax: usize, w: *const f32, sets: *const f32, count: usize, y: *mut f32, out: *mut f32, start: usize, calls: usize);
        bench_sc_irradiance_f64(c: *mut c_void, lmax: usize, w: *const f64, sets: *const f64, count: usize, y: *mut f64, out: *mut f64, start: usize, calls: usize);
    }
    #[cfg(have_directxmath)]
    loops! {
        bench_dxm_eval_f32(lmax: u32, sets: *const f32, count: usize, out: *mut f32, start: usize, calls: usize) -> i32;
    }
    unsafe extern "C" {
        /// The table the `bench_native_*` loops call through.
        pub static mut bench_native: super::NativeApi;
    }
}

/// Panics (the harness is broken) unless a spharm call returned SPHARM_OK.
pub fn ok(st: i32, what: &str) {
    if st != 0 {
        unsafe extern "C" {
            fn spharm_status_str(status: i32) -> *const std::ffi::c_char;
        }
        let msg = unsafe { std::ffi::CStr::from_ptr(spharm_status_str(st)) };
        panic!("{what}: spharm returned {st} ({})", msg.to_string_lossy());
    }
}

// ------------------------------------------------------------------------------------------
// sphericart (its C API, called from c/loops.c)
// ------------------------------------------------------------------------------------------

/// A sphericart spherical-harmonics calculator (normalizing: the real SH of xyz / |xyz|).
#[cfg_attr(not(have_sphericart), allow(dead_code))]
pub struct Sc {
    ptr: *mut c_void,
    /// Its band limit.
    pub lmax: usize,
    f64: bool,
}

/// Whether the bench was built with sphericart (bench/build.rs found its library).
pub fn have_sphericart() -> bool {
    unsafe { c::bench_have_sphericart() != 0 }
}

#[cfg(have_sphericart)]
impl Sc {
    /// A float (`f64 == false`) or double calculator, or None without sphericart.
    pub fn new(lmax: usize, f64: bool) -> Option<Sc> {
        let ptr = unsafe {
            if f64 {
                c::bench_sc_new_f64(lmax)
            } else {
                c::bench_sc_new_f32(lmax)
            }
        };
        (!ptr.is_null()).then_some(Sc { ptr, lmax, f64 })
    }
    /// Its OpenMP thread count (the bench needs 1: it times one thread's CPU time).
    pub fn threads(&self) -> i32 {
        unsafe {
            if self.f64 {
                c::bench_sc_threads_f64(self.ptr)
            } else {
                c::bench_sc_threads_f32(self.ptr)
            }
        }
    }
    /// The raw calculator, for the `bench_sc_*` loops.
    pub fn raw(&self) -> *mut c_void {
        self.ptr
    }
}

#[cfg(have_sphericart)]
impl Drop for Sc {
    fn drop(&mut self) {
        unsafe {
            if self.f64 {
                c::bench_sc_delete_f64(self.ptr)
            } else {
                c::bench_sc_delete_f32(self.ptr)
            }
        }
    }
}

#[cfg(not(have_sphericart))]
impl Sc {
    /// Without sphericart: None.
    pub fn new(_lmax: usize, _f64: bool) -> Option<Sc> {
        None
    }
    /// Unreachable (no calculator exists).
    pub fn threads(&self) -> i32 {
        0
    }
    /// Unreachable (no calculator exists).
    pub fn raw(&self) -> *mut c_void {
        self.ptr
    }
}

/// The sphericart loops, by precision, so that the row code is generic.
pub trait ScLoops: Sized {
    /// `compute_array[_f]` of count directions per call.
    ///
    /// # Safety
    /// As the C loop: sets holds SETS * 3 * count values, out count * ncoef(lmax).
    unsafe fn sc_array(
        sc: &Sc,
        sets: *const Self,
        count: usize,
        out: *mut Self,
        start: usize,
        calls: usize,
    );
    /// `compute_sample[_f]` once per direction.
    ///
    /// # Safety
    /// As [`ScLoops::sc_array`].
    unsafe fn sc_sample(
        sc: &Sc,
        sets: *const Self,
        count: usize,
        out: *mut Self,
        start: usize,
        calls: usize,
    );
    /// `compute_array[_f]`, then the C dot product with `w` per direction.
    ///
    /// # Safety
    /// As [`ScLoops::sc_array`], y is count * ncoef(lmax) long, out count, w ncoef(lmax).
    #[allow(clippy::too_many_arguments)]
    unsafe fn sc_irradiance(
        sc: &Sc,
        w: *const Self,
        sets: *const Self,
        count: usize,
        y: *mut Self,
        out: *mut Self,
        start: usize,
        calls: usize,
    );
}

macro_rules! sc_loops {
    ($t:ty, $array:ident, $sample:ident, $irr:ident) => {
        impl ScLoops for $t {
            unsafe fn sc_array(
                sc: &Sc,
                sets: *const $t,
                count: usize,
                out: *mut $t,
                start: usize,
                calls: usize,
            ) {
                #[cfg(have_sphericart)]
                unsafe {
                    c::$array(sc.raw(), sc.lmax, sets, count, out, start, calls)
                }
                #[cfg(not(have_sphericart))]
                let _ = (sc, sets, count, out, start, calls);
            }
            unsafe fn sc_sample(
                sc: &Sc,
                sets: *const $t,
                count: usize,
                out: *mut $t,
                start: usize,
                calls: usize,
            ) {
                #[cfg(have_sphericart)]
                unsafe {
                    c::$sample(sc.raw(), sc.lmax, sets, count, out, start, calls)
                }
                #[cfg(not(have_sphericart))]
                let _ = (sc, sets, count, out, start, calls);
            }
            unsafe fn sc_irradiance(
                sc: &Sc,
                w: *const $t,
                sets: *const $t,
                count: usize,
                y: *mut $t,
                out: *mut $t,
                start: usize,
                calls: usize,
            ) {
                #[cfg(have_sphericart)]
                unsafe {
                    c::$irr(sc.raw(), sc.lmax, w, sets, count, y, out, start, calls)
                }
                #[cfg(not(have_sphericart))]
                let _ = (sc, w, sets, count, y, out, start, calls);
            }
        }
    };
}
sc_loops!(
    f32,
    bench_sc_array_f32,
    bench_sc_sample_f32,
    bench_sc_irradiance_f32
);
sc_loops!(
    f64,
    bench_sc_array_f64,
    bench_sc_sample_f64,
    bench_sc_irradiance_f64
);

// ------------------------------------------------------------------------------------------
// DirectXMath (c/dxm.cpp, built when bench/build.rs finds a DirectXMath source tree)
// ------------------------------------------------------------------------------------------

/// The band limits `XMSHEvalDirection` evaluates (orders 2..6).
pub const DXM_LMAX: std::ops::RangeInclusive<usize> = 1..=5;

/// Whether the bench was built with DirectXMath's `XMSHEvalDirection`.
pub fn have_directxmath() -> bool {
    cfg!(have_directxmath)
}

/// The DirectXMath source tree the bench was built with, if any.
pub fn directxmath_dir() -> Option<&'static str> {
    option_env!("DIRECTXMATH_DIR_USED")
}

/// `XMSHEvalDirection(out + i (lmax+1)^2, lmax + 1, XMLoadFloat3(direction i))` for each of
/// the `count` directions of set `(start + k) % SETS`, `calls` times (c/dxm.cpp). Returns 0,
/// or 1 if a call returned NULL; without DirectXMath, 1 and nothing is written.
///
/// # Safety
/// As the C loops: `sets` holds SETS * 3 * count values, `out` count * ncoef(lmax).
pub unsafe fn dxm_eval_f32(
    lmax: usize,
    sets: *const f32,
    count: usize,
    out: *mut f32,
    start: usize,
    calls: usize,
) -> i32 {
    #[cfg(have_directxmath)]
    unsafe {
        c::bench_dxm_eval_f32(lmax as u32, sets, count, out, start, calls)
    }
    #[cfg(not(have_directxmath))]
    {
        let _ = (lmax, sets, count, out, start, calls);
        1
    }
}

/// DirectXMath's basis, converted to spharm's convention (for the agreement check only):
/// the same ACN order (index l^2 + l + m), but with the Condon-Shortley phase, so the
/// values of odd m (either sign) are negated. `a` is rows of (lmax+1)^2 values.
pub fn dxm_to_spharm(lmax: usize, a: &mut [f64]) {
    let n = ncoef(lmax);
    for row in a.chunks_exact_mut(n) {
        for (k, v) in row.iter_mut().enumerate() {
            let l = k.isqrt();
            let m = k as i64 - (l * l + l) as i64;
            if m.rem_euclid(2) == 1 {
                *v = -*v;
            }
        }
    }
}

// ------------------------------------------------------------------------------------------
// Clock, pinning
// ------------------------------------------------------------------------------------------

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}

unsafe extern "C" {
    fn clock_gettime(clk: c_int, tp: *mut Timespec) -> c_int;
    fn sched_setaffinity(pid: c_int, size: usize, mask: *const u64) -> c_int;
    fn sched_getaffinity(pid: c_int, size: usize, mask: *mut u64) -> c_int;
}

const CLOCK_THREAD_CPUTIME_ID: c_int = 3;

/// The calling thread's CPU time, ns.
#[inline]
pub fn thread_cpu_ns() -> f64 {
    let mut t = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    let r = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut t) };
    assert_eq!(r, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID)");
    t.tv_sec as f64 * 1e9 + t.tv_nsec as f64
}

/// Pins the calling thread to `cpu`, or to the highest CPU it may run on; returns the CPU.
pub fn pin(cpu: Option<usize>) -> Result<usize, String> {
    let mut mask = [0u64; 16];
    if unsafe { sched_getaffinity(0, std::mem::size_of_val(&mask), mask.as_mut_ptr()) } != 0 {
        return Err("sched_getaffinity failed".into());
    }
    let allowed = |c: usize| c < 1024 && mask[c / 64] >> (c % 64) & 1 == 1;
    let cpu = match cpu {
        Some(c) if allowed(c) => c,
        Some(c) => return Err(format!("CPU {c} is not in this thread's affinity mask")),
        None => (0..1024)
            .rev()
            .find(|&c| allowed(c))
            .ok_or("empty affinity mask")?,
    };
    let mut one = [0u64; 16];
    one[cpu / 64] = 1 << (cpu % 64);
    if unsafe { sched_setaffinity(0, std::mem::size_of_val(&one), one.as_ptr()) } != 0 {
        return Err(format!("sched_setaffinity to CPU {cpu} failed"));
    }
    Ok(cpu)
}

/// Load average (1, 5, 15 min), for the record.
pub fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

/// The CPU's model name.
pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

// ------------------------------------------------------------------------------------------
// Sampling
// ------------------------------------------------------------------------------------------

/// A timed job: `job(start, calls)` makes `calls` calls, call k on input set
/// `(start + k) % SETS`.
pub type Job<'a> = Box<dyn FnMut(usize, usize) + 'a>;

/// How to sample.
#[derive(Clone, Copy, Debug)]
pub struct Sampling {
    /// Samples per job.
    pub samples: usize,
    /// Minimum length of one sample, ns of thread CPU time.
    pub sample_ns: f64,
}

/// Median, quartiles and sample count of a job's times per unit.
#[derive(Clone, Debug)]
pub struct Stat {
    /// Median ns per unit.
    pub median: f64,
    /// 25th percentile.
    pub p25: f64,
    /// 75th percentile.
    pub p75: f64,
    /// Samples taken.
    pub n: usize,
    /// Calls per sample.
    pub calls: usize,
}

fn stat(mut v: Vec<f64>, calls: usize) -> Stat {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let q = |f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
    let median = if v.len() % 2 == 1 {
        v[v.len() / 2]
    } else {
        0.5 * (v[v.len() / 2 - 1] + v[v.len() / 2])
    };
    Stat {
        median,
        p25: q(0.25),
        p75: q(0.75),
        n: v.len(),
        calls,
    }
}

/// Calls per sample: doubled from 1 until `calls` calls last at least `sample_ns` (after
/// one warm-up call), then scaled up by a tenth for margin.
fn calibrate(job: &mut Job<'_>, sample_ns: f64) -> usize {
    job(0, 1);
    let mut calls = 1usize;
    loop {
        let t = thread_cpu_ns();
        job(0, calls);
        let e = thread_cpu_ns() - t;
        if e >= sample_ns || calls >= 1 << 30 {
            if e >= sample_ns * 1.1 || e <= 0.0 {
                return calls;
            }
            return ((calls as f64 * sample_ns * 1.1 / e).ceil() as usize).max(calls);
        }
        calls *= 2;
    }
}

/// Times every job of `jobs` (outer: groups that share a unit count), interleaved: sample s
/// runs each job once, in an order rotated by s, each sample preceded by one untimed call.
/// `units[g]` divides a call's time (directions per call). `progress` is told each pass.
pub fn measure(
    cfg: Sampling,
    jobs: &mut [Vec<Job<'_>>],
    units: &[f64],
    mut progress: impl FnMut(usize, usize),
) -> Vec<Vec<Stat>> {
    let calls: Vec<Vec<usize>> = jobs
        .iter_mut()
        .map(|g| g.iter_mut().map(|j| calibrate(j, cfg.sample_ns)).collect())
        .collect();
    let mut res: Vec<Vec<Vec<f64>>> = jobs
        .iter()
        .map(|g| vec![Vec::with_capacity(cfg.samples); g.len()])
        .collect();
    let flat: Vec<(usize, usize)> = jobs
        .iter()
        .enumerate()
        .flat_map(|(g, v)| (0..v.len()).map(move |i| (g, i)))
        .collect();
    let mut start = 0usize;
    for s in 0..cfg.samples {
        progress(s, cfg.samples);
        for r in 0..flat.len() {
            let (g, i) = flat[(r + s * 7) % flat.len()];
            let k = calls[g][i];
            let job = &mut jobs[g][i];
            job(start, 1);
            start += 1;
            let t = thread_cpu_ns();
            job(start, k);
            let e = thread_cpu_ns() - t;
            start += k;
            res[g][i].push(e / (k as f64 * units[g]));
        }
    }
    res.into_iter()
        .zip(calls)
        .map(|(g, c)| g.into_iter().zip(c).map(|(v, k)| stat(v, k)).collect())
        .collect()
}
