//! Run time against error: for each scene, each band limit and precision, the irradiance
//! error of spharm's SH lighting against a brute-force reference, next to the time to build
//! the coefficients and the time per evaluated normal (see bench/README.md, bench/error.sh).
//!
//! Usage: error [--quick] [--probes DIR] [--three DIR] [--cpu N] [--out DIR] [--plot-copy PATH]
//!
//! spharm is timed through its C ABI (`spharm_irradiance_batch_*` of libspharm.a, called
//! from c/loops.c), next to the peers on the same normals: sphericart 2.0.4's basis
//! (`compute_array[_f]`) plus a C dot product with the Lambert-weighted coefficients, and,
//! at l <= 2, three.js's `SphericalHarmonics3.getIrradianceAt` (its values from three.js
//! itself, run by node when `--three DIR` names its npm package; its time is that of the
//! same formula as a C loop, c/loops.c `bench_rh_f32`: JavaScript timings are not comparable),
//! and, in f32 at l <= 4 when the bench was built with it, DirectXMath's `XMSHEvalDirection`
//! per normal (c/dxm.cpp) plus the same C dot product.
//!
//! Errors are taken at 512 test normals (a Fibonacci sphere) and are relative to the
//! scene's mean irradiance `(1/4) integral L(w) dw` (the mean of E over the sphere):
//! mean and max of |E_SH - E| / mean, RMS of (E_SH - E) / mean, and the minimum of E_SH /
//! mean (negative where the truncated series rings below zero).
use spharm::Real;
use spharm::irradiance::{ErrorMeasure, Tolerance};
use spharm_bench::{DXM_LMAX, Job, SETS, Sampling, Sc, ScLoops, c, lambert, ok};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

const LMAXES: [usize; 8] = [1, 2, 3, 4, 6, 8, 12, 16];
const LMAX_TOP: usize = 16;
const NORMALS: usize = 512;
/// The variant of DirectXMath's rows (XMSHEvalDirection plus the C dot product).
const DXM_VARIANT: &str = "DirectXMath+dot";
/// The tolerance of the band selection rows: 1% of the scene's mean irradiance, RMS.
const PICK_TOLERANCE: f64 = 0.01;

type V3 = [f64; 3];

fn unit(v: V3) -> V3 {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// An orthonormal frame (t, b, axis) around a unit axis.
fn frame(axis: V3) -> (V3, V3) {
    let h = if axis[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let t = unit([
        h[1] * axis[2] - h[2] * axis[1],
        h[2] * axis[0] - h[0] * axis[2],
        h[0] * axis[1] - h[1] * axis[0],
    ]);
    let b = [
        axis[1] * t[2] - axis[2] * t[1],
        axis[2] * t[0] - axis[0] * t[2],
        axis[0] * t[1] - axis[1] * t[0],
    ];
    (t, b)
}

/// Gauss-Legendre nodes and weights on [a, b] (Newton on P_n, f64).
fn gauss(n: usize, a: f64, b: f64) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-15 {
                    break;
                }
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            (a + (b - a) * (x + 1.0) / 2.0, w * (b - a) / 2.0)
        })
        .collect()
}

/// The rule of a cap `w . axis >= cos_a` in the axis frame: Gauss-Legendre in `w . axis`
/// times `nphi` azimuths: (direction, solid angle weight).
fn cap_rule(axis: V3, cos_a: f64, nu: usize, nphi: usize) -> Vec<(V3, f64)> {
    let (t, b) = frame(axis);
    let mut v = Vec::with_capacity(nu * nphi);
    for (u, wu) in gauss(nu, cos_a, 1.0) {
        let s = (1.0 - u * u).max(0.0).sqrt();
        for j in 0..nphi {
            let p = 2.0 * PI * (j as f64 + 0.5) / nphi as f64;
            let (sp, cp) = p.sin_cos();
            let d = [
                s * cp * t[0] + s * sp * b[0] + u * axis[0],
                s * cp * t[1] + s * sp * b[1] + u * axis[1],
                s * cp * t[2] + s * sp * b[2] + u * axis[2],
            ];
            v.push((d, wu * 2.0 * PI / nphi as f64));
        }
    }
    v
}

fn fibonacci_normals(n: usize) -> Vec<V3> {
    let golden = PI * (3.0 - 5.0f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - (2.0 * i as f64 + 1.0) / n as f64;
            let s = (1.0 - z * z).sqrt();
            let p = golden * i as f64;
            [s * p.cos(), s * p.sin(), z]
        })
        .collect()
}

/// splitmix64 for the random light sets.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> V3 {
        let z = 2.0 * self.uniform() - 1.0;
        let p = 2.0 * PI * self.uniform();
        let s = (1.0 - z * z).sqrt();
        [s * p.cos(), s * p.sin(), z]
    }
}

/// A uniform spherical cap light: seen from the origin, radiance within half-angle of dir.
#[derive(Clone, Copy)]
struct Cap {
    dir: V3,
    /// Sphere light: Some((radius, distance)); disc/cone light: None (angle given).
    sphere: Option<(f64, f64)>,
    angle: f64,
    radiance: f64,
}

/// The smooth procedural sky: a vertical gradient and a broad glow around the sun.
const SKY_SUN: V3 = [0.48, 0.36, 0.8];
fn sky(w: V3) -> f64 {
    0.6 + 0.4 * w[2] + 2.0 * (8.0 * (dot(w, SKY_SUN) - 1.0)).exp()
}

struct Probe {
    width: usize,
    height: usize,
    pixels64: Vec<f64>,
    pixels32: Vec<f32>,
}

enum Source {
    Lights(Vec<(V3, f64)>),
    Sky,
    Studio { caps: Vec<Cap>, ambient: f64 },
    Probe(Probe),
}

struct Scene {
    name: String,
    kind: &'static str,
    source: Source,
    /// E at the test normals, brute force.
    truth: Vec<f64>,
    /// Mean irradiance over the sphere, (1/4) integral L.
    mean: f64,
    /// How the truth was obtained, and its estimated relative accuracy.
    truth_note: String,
}

/// The precisions the rows are run in.
trait Prec: Real + ScLoops + Copy + Default + std::fmt::Debug + 'static {
    const NAME: &'static str;
    fn pixels(p: &Probe) -> &[Self];
    /// spharm_irradiance_batch_* (c/loops.c) on `count` normals of set 0 of `sets`, `calls` times.
    ///
    /// # Safety
    /// light holds (lmax+1)^2 values, sets SETS * 3 * count, out count.
    unsafe fn c_irr(
        lmax: usize,
        light: *const Self,
        sets: *const Self,
        count: usize,
        out: *mut Self,
        calls: usize,
    ) -> i32;
}
impl Prec for f32 {
    const NAME: &'static str = "f32";
    fn pixels(p: &Probe) -> &[f32] {
        &p.pixels32
    }
    unsafe fn c_irr(
        lmax: usize,
        light: *const f32,
        sets: *const f32,
        count: usize,
        out: *mut f32,
        calls: usize,
    ) -> i32 {
        unsafe { c::bench_c_irradiance_batch_f32(lmax as u32, light, sets, count, out, 0, calls) }
    }
}
impl Prec for f64 {
    const NAME: &'static str = "f64";
    fn pixels(p: &Probe) -> &[f64] {
        &p.pixels64
    }
    unsafe fn c_irr(
        lmax: usize,
        light: *const f64,
        sets: *const f64,
        count: usize,
        out: *mut f64,
        calls: usize,
    ) -> i32 {
        unsafe { c::bench_c_irradiance_batch_f64(lmax as u32, light, sets, count, out, 0, calls) }
    }
}

fn t3<T: Prec>(v: V3) -> [T; 3] {
    v.map(T::from_f64)
}

/// Builds the lighting coefficients of bands 0..=lmax into out[..(lmax+1)^2] with spharm's
/// projections.
fn build<T: Prec>(scene: &Scene, lmax: usize, out: &mut [T]) {
    let n = (lmax + 1) * (lmax + 1);
    let out = &mut out[..n];
    match &scene.source {
        Source::Lights(lights) => {
            out.fill(T::ZERO);
            for &(d, i) in lights {
                spharm::light::directional(lmax, t3(d), T::from_f64(i), out).unwrap();
            }
        }
        Source::Sky => {
            spharm::project::function(
                lmax,
                lmax + 24,
                |w: [T; 3]| T::from_f64(sky(w.map(|c| c.to_f64()))),
                out,
            )
            .unwrap();
        }
        Source::Studio { caps, ambient } => {
            out.fill(T::ZERO);
            for c in caps {
                match c.sphere {
                    Some((r, d)) => spharm::light::sphere(
                        lmax,
                        t3(c.dir),
                        T::from_f64(r),
                        T::from_f64(d),
                        T::from_f64(c.radiance),
                        out,
                    ),
                    None => spharm::light::cone(
                        lmax,
                        t3(c.dir),
                        T::from_f64(c.angle),
                        T::from_f64(c.radiance),
                        out,
                    ),
                }
                .unwrap();
            }
            spharm::light::ambient(lmax, T::from_f64(*ambient), out).unwrap();
        }
        Source::Probe(p) => {
            spharm::project::equirect(lmax, p.width, p.height, T::pixels(p), 1, out).unwrap();
        }
    }
}

/// Median times of one call of each job, in seconds: `spharm_bench::measure` (thread CPU
/// time of the pinned thread, samples interleaved across the jobs, each at least
/// `sample_ms` long, `samples` of them); a single call each in --quick.
fn time_many(quick: bool, samples: usize, sample_ms: f64, jobs: Vec<Job<'_>>) -> Vec<f64> {
    let cfg = if quick {
        Sampling {
            samples: 1,
            sample_ns: 0.0,
        }
    } else {
        Sampling {
            samples,
            sample_ns: sample_ms * 1e6,
        }
    };
    let mut g = vec![jobs];
    spharm_bench::measure(cfg, &mut g, &[1.0], |_, _| {})
        .remove(0)
        .into_iter()
        .map(|s| s.median * 1e-9)
        .collect()
}

/// Samples of the evaluation timings (ns per normal, compared with the peers).
const EVAL_SAMPLES: usize = 15;
const EVAL_SAMPLE_MS: f64 = 8.0;
/// Samples of the coefficient builds (us per build, spharm only).
const BUILD_SAMPLES: usize = 7;
const BUILD_SAMPLE_MS: f64 = 2.0;

/// A job calling `f` once per call.
fn job<'a>(mut f: impl FnMut() + 'a) -> Job<'a> {
    Box::new(move |_, calls| {
        for _ in 0..calls {
            f()
        }
    })
}

#[derive(Clone)]
struct Row {
    scene: String,
    kind: &'static str,
    precision: &'static str,
    variant: String,
    lmax: usize,
    build_us: f64,
    ns_per_normal: f64,
    mean_rel: f64,
    max_rel: f64,
    rms_rel: f64,
    min_rel: f64,
}

fn errors(scene: &Scene, got: &[f64]) -> (f64, f64, f64, f64) {
    let (mut sum, mut max, mut sq, mut min) = (0.0f64, 0.0f64, 0.0f64, f64::INFINITY);
    for (&g, &t) in got.iter().zip(&scene.truth) {
        let d = (g - t).abs();
        sum += d;
        max = max.max(d);
        sq += d * d;
        min = min.min(g);
    }
    let n = got.len() as f64;
    let m = scene.mean;
    (sum / n / m, max / m, (sq / n).sqrt() / m, min / m)
}

/// DirectXMath's irradiance as its user computes it: `XMSHEvalDirection` of each of the
/// `count` normals into the table `y` (c/dxm.cpp), then the C dot product of each row with
/// `w` (c/loops.c `bench_dot_f32`).
///
/// # Safety
/// `normals` holds at least 3 `count` values, `y` count (lmax+1)^2, `out` count, `w`
/// (lmax+1)^2.
unsafe fn dxm_irradiance(
    lmax: usize,
    w: &[f32],
    normals: &[f32],
    count: usize,
    y: &mut [f32],
    out: &mut [f32],
) {
    let r =
        unsafe { spharm_bench::dxm_eval_f32(lmax, normals.as_ptr(), count, y.as_mut_ptr(), 0, 1) };
    assert_eq!(r, 0, "XMSHEvalDirection at lmax {lmax}");
    unsafe {
        c::bench_dot_f32(
            (lmax + 1) * (lmax + 1),
            w.as_ptr(),
            y.as_ptr(),
            count,
            out.as_mut_ptr(),
        )
    };
}

fn eval_rows<T: Prec>(
    scene: &Scene,
    normals: &[V3],
    quick: bool,
    sc: &[(usize, Sc)],
    rows: &mut Vec<Row>,
    picks: &mut Vec<String>,
) {
    let nt: Vec<[T; 3]> = normals.iter().map(|&n| t3(n)).collect();
    let variants = ["plain", "hann", "nonneg"];
    // Coefficients: per lmax, plain and the two windowed variants, and the windows.
    let mut sets: Vec<(usize, &str, Vec<T>)> = Vec::new();
    let mut windows: Vec<(usize, Vec<T>)> = Vec::new();
    for &lmax in &LMAXES {
        let mut c = vec![T::ZERO; (lmax + 1) * (lmax + 1)];
        build::<T>(scene, lmax, &mut c);
        let mut hann = vec![T::ZERO; lmax + 1];
        spharm::window::hann(lmax, lmax, &mut hann).unwrap();
        let mut nonneg = vec![T::ZERO; lmax + 1];
        spharm::window::non_negative_delta(lmax, &mut nonneg).unwrap();
        for (name, w) in [("hann", hann), ("nonneg", nonneg)] {
            let mut cw = c.clone();
            spharm::window::apply(lmax, &mut cw, &w).unwrap();
            sets.push((lmax, name, cw));
            windows.push((lmax, w));
        }
        sets.push((lmax, "plain", c));
    }
    // Band selection: the smallest L whose RMS truncation error, against the 16 bands
    // built, is within 1% of the mean; evaluated with those bands only.
    let top = sets
        .iter()
        .find(|s| s.0 == LMAX_TOP && s.1 == "plain")
        .unwrap()
        .2
        .clone();
    let choose = |measure| {
        spharm::irradiance::bands_for_tolerance(
            LMAX_TOP,
            &top,
            1,
            measure,
            Tolerance::Relative(T::from_f64(PICK_TOLERANCE)),
        )
        .unwrap()
    };
    let pick = choose(ErrorMeasure::Rms);
    let pointwise = choose(ErrorMeasure::Pointwise);
    let predicted: T = spharm::irradiance::rms_error(LMAX_TOP, &top, pick).unwrap();
    sets.push((pick, "pick1%", top[..(pick + 1) * (pick + 1)].to_vec()));

    // Build times: the projection per lmax, apply_window per window, the band choice.
    let mut bufs: Vec<Vec<T>> = LMAXES
        .iter()
        .map(|&l| vec![T::ZERO; (l + 1) * (l + 1)])
        .collect();
    let mut wbufs: Vec<Vec<T>> = windows
        .iter()
        .map(|(l, _)| vec![T::ZERO; (l + 1) * (l + 1)])
        .collect();
    let build_s = {
        let mut jobs: Vec<Job<'_>> = Vec::new();
        for (&lmax, buf) in LMAXES.iter().zip(bufs.iter_mut()) {
            jobs.push(job(move || build::<T>(scene, lmax, black_box(buf))));
        }
        time_many(quick, BUILD_SAMPLES, BUILD_SAMPLE_MS, jobs)
    };
    let window_s = {
        let mut jobs: Vec<Job<'_>> = Vec::new();
        for ((lmax, w), buf) in windows.iter().zip(wbufs.iter_mut()) {
            jobs.push(job(move || {
                buf.fill(T::ONE);
                spharm::window::apply(*lmax, black_box(buf), w).unwrap();
            }));
        }
        time_many(quick, BUILD_SAMPLES, BUILD_SAMPLE_MS, jobs)
    };
    let pick_s = {
        let jobs: Vec<Job<'_>> = vec![job(|| {
            black_box(
                spharm::irradiance::bands_for_tolerance(
                    LMAX_TOP,
                    black_box(&top),
                    1,
                    ErrorMeasure::Rms,
                    Tolerance::Relative(T::from_f64(PICK_TOLERANCE)),
                )
                .unwrap(),
            );
        })];
        time_many(quick, BUILD_SAMPLES, BUILD_SAMPLE_MS, jobs)[0]
    };
    // Evaluation times, interleaved: spharm_irradiance_batch_* of every set (C ABI), then the
    // peers: sphericart's basis plus the C dot product with A_l-weighted coefficients at
    // each lmax, and (f32) the Ramamoorthi-Hanrahan form of three.js as a C loop at l <= 2.
    // The normals are repeated SETS times (the C loops cycle over SETS input sets).
    let nt4: Vec<T> = (0..SETS)
        .flat_map(|_| nt.iter().flatten().copied())
        .collect();
    let count = nt.len();
    let mut outs: Vec<Vec<T>> = sets.iter().map(|_| vec![T::ZERO; count]).collect();
    let plain_of = |lmax: usize| {
        &sets
            .iter()
            .find(|s| s.0 == lmax && s.1 == "plain")
            .unwrap()
            .2
    };
    let peers: Vec<(usize, &Sc, Vec<T>)> = LMAXES
        .iter()
        .filter_map(|&l| sc.iter().find(|s| s.0 == l).map(|s| (l, &s.1)))
        .map(|(l, c)| {
            let w = plain_of(l)
                .iter()
                .enumerate()
                .map(|(k, v)| T::from_f64(lambert(k.isqrt()) * v.to_f64()))
                .collect();
            (l, c, w)
        })
        .collect();
    let mut peer_outs: Vec<Vec<T>> = peers.iter().map(|_| vec![T::ZERO; count]).collect();
    // DirectXMath (f32, its band limits): XMSHEvalDirection of each normal into a table,
    // then the C dot product with the Lambert-weighted coefficients, converted once (not
    // timed) to DirectXMath's basis, which has the Condon-Shortley phase: odd m negated.
    let dxm: Vec<(usize, Vec<f32>)> = if T::NAME == "f32" && spharm_bench::have_directxmath() {
        LMAXES
            .iter()
            .filter(|l| DXM_LMAX.contains(l))
            .map(|&l| {
                let mut w: Vec<f64> = plain_of(l)
                    .iter()
                    .enumerate()
                    .map(|(k, v)| lambert(k.isqrt()) * v.to_f64())
                    .collect();
                // Negating odd m is its own inverse: spharm's basis to DirectXMath's too.
                spharm_bench::dxm_to_spharm(l, &mut w);
                (l, w.iter().map(|&v| v as f32).collect())
            })
            .collect()
    } else {
        Vec::new()
    };
    let mut dxm_outs: Vec<Vec<f32>> = dxm.iter().map(|_| vec![0.0; count]).collect();
    let mut dxm_y: Vec<Vec<f32>> = dxm
        .iter()
        .map(|p| vec![0.0; count * (p.0 + 1) * (p.0 + 1)])
        .collect();
    let mut peer_y: Vec<Vec<T>> = peers
        .iter()
        .map(|p| vec![T::ZERO; count * (p.0 + 1) * (p.0 + 1)])
        .collect();
    let rh_light: [f32; 9] = std::array::from_fn(|k| plain_of(2)[k].to_f64() as f32);
    let nt32: Vec<f32> = nt.iter().flatten().map(|v| v.to_f64() as f32).collect();
    let mut rh_out = vec![0.0f32; count];
    let eval_s = {
        let mut jobs: Vec<Job<'_>> = Vec::new();
        for ((lmax, _, c), out) in sets.iter().zip(outs.iter_mut()) {
            let nt4 = &nt4;
            jobs.push(Box::new(move |_, calls| {
                ok(
                    unsafe {
                        T::c_irr(
                            *lmax,
                            c.as_ptr(),
                            nt4.as_ptr(),
                            count,
                            out.as_mut_ptr(),
                            calls,
                        )
                    },
                    "spharm_irradiance_batch",
                )
            }));
        }
        for (((_, c, w), y), out) in peers
            .iter()
            .zip(peer_y.iter_mut())
            .zip(peer_outs.iter_mut())
        {
            let nt4 = &nt4;
            jobs.push(Box::new(move |_, calls| unsafe {
                T::sc_irradiance(
                    c,
                    w.as_ptr(),
                    nt4.as_ptr(),
                    count,
                    y.as_mut_ptr(),
                    out.as_mut_ptr(),
                    0,
                    calls,
                )
            }));
        }
        for (((l, w), y), out) in dxm.iter().zip(dxm_y.iter_mut()).zip(dxm_outs.iter_mut()) {
            let nt32 = &nt32;
            jobs.push(job(move || unsafe {
                dxm_irradiance(*l, w, nt32, count, y, out);
            }));
        }
        if T::NAME == "f32" {
            let (l, n, o) = (&rh_light, &nt32, &mut rh_out);
            jobs.push(job(move || unsafe {
                c::bench_rh_f32(l.as_ptr(), n.as_ptr(), count, o.as_mut_ptr())
            }));
        }
        time_many(quick, EVAL_SAMPLES, EVAL_SAMPLE_MS, jobs)
    };
    let build_of = |lmax: usize| build_s[LMAXES.iter().position(|&l| l == lmax).unwrap()];
    let mut window_of = windows.iter().zip(&window_s);
    let mut push =
        |variant: &str, precision: &'static str, lmax: usize, build: f64, t: f64, got: &[f64]| {
            let (mean_rel, max_rel, rms_rel, min_rel) = errors(scene, got);
            rows.push(Row {
                scene: scene.name.clone(),
                kind: scene.kind,
                precision,
                variant: variant.to_string(),
                lmax,
                build_us: build * 1e6,
                ns_per_normal: t * 1e9 / count as f64,
                mean_rel,
                max_rel,
                rms_rel,
                min_rel,
            });
        };
    for (((lmax, variant, c), out), t) in sets.iter().zip(&mut outs).zip(&eval_s) {
        ok(
            unsafe { T::c_irr(*lmax, c.as_ptr(), nt4.as_ptr(), count, out.as_mut_ptr(), 1) },
            "spharm_irradiance_batch",
        );
        let got: Vec<f64> = out.iter().map(|v| v.to_f64()).collect();
        let build = match *variant {
            "plain" => build_of(*lmax),
            "pick1%" => build_of(LMAX_TOP) + pick_s,
            _ => build_of(*lmax) + window_of.next().unwrap().1,
        };
        push(variant, T::NAME, *lmax, build, *t, &got);
    }
    let n_sets = sets.len();
    for (((l, _, _), out), t) in peers.iter().zip(&peer_outs).zip(&eval_s[n_sets..]) {
        let got: Vec<f64> = out.iter().map(|v| v.to_f64()).collect();
        push("sphericart+dot", T::NAME, *l, build_of(*l), *t, &got);
    }
    let n_peers = n_sets + peers.len();
    for ((((l, w), y), out), t) in dxm
        .iter()
        .zip(&mut dxm_y)
        .zip(&mut dxm_outs)
        .zip(&eval_s[n_peers..])
    {
        unsafe { dxm_irradiance(*l, w, &nt32, count, y, out) };
        let got: Vec<f64> = out.iter().map(|&v| v as f64).collect();
        push("DirectXMath+dot", T::NAME, *l, build_of(*l), *t, &got);
    }
    if T::NAME == "f32" {
        // The values come later, from three.js (`three_js`); NaN until then.
        let t = *eval_s.last().unwrap();
        push("three.js", "js", 2, build_of(2), t, &vec![f64::NAN; count]);
    }
    // Sort this scene's rows: by variant, then lmax.
    let start = rows.len() - n_peers - dxm.len() - (T::NAME == "f32") as usize;
    rows[start..].sort_by_key(|r| {
        (
            variants.iter().position(|&v| v == r.variant).unwrap_or(3),
            r.variant.clone(),
            r.lmax,
        )
    });
    let at = |v: &str, l| find(rows, &scene.name, T::NAME, v, l).unwrap();
    let (p, t16) = (at("pick1%", pick), at("plain", LMAX_TOP));
    picks.push(format!(
        "| {} | {} | {} | {} | {:.3}% | {:.3}% | {:.3}% | {:.1} | {:.1} | {:.0}% |",
        scene.name,
        T::NAME,
        pick,
        pointwise,
        predicted.to_f64() / scene.mean * 100.0,
        p.rms_rel * 100.0,
        t16.rms_rel * 100.0,
        p.ns_per_normal,
        t16.ns_per_normal,
        (1.0 - p.ns_per_normal / t16.ns_per_normal) * 100.0
    ));
}

// ---------------------------------------------------------------- scenes and their truth

fn lights_scene(name: &str, lights: Vec<(V3, f64)>, normals: &[V3]) -> Scene {
    let truth = normals
        .iter()
        .map(|&n| lights.iter().map(|&(w, i)| i * dot(n, w).max(0.0)).sum())
        .collect();
    let mean = lights.iter().map(|l| l.1).sum::<f64>() / 4.0;
    Scene {
        name: name.into(),
        kind: "directional",
        source: Source::Lights(lights),
        truth,
        mean,
        truth_note: "exact: sum_i I_i max(0, n . w_i)".into(),
    }
}

/// integral f(w) max(0, n . w) dw over the hemisphere around n, by the cap rule there.
fn hemisphere_integral(n: V3, nu: usize, f: impl Fn(V3) -> f64) -> f64 {
    cap_rule(n, 0.0, nu, 2 * nu)
        .iter()
        .map(|&(w, wt)| wt * dot(n, w) * f(w))
        .sum()
}

fn sky_scene(normals: &[V3]) -> Scene {
    let truth: Vec<f64> = normals
        .iter()
        .map(|&n| hemisphere_integral(n, 48, sky))
        .collect();
    let check: Vec<f64> = normals
        .iter()
        .map(|&n| hemisphere_integral(n, 64, sky))
        .collect();
    // Mean: (1/4) integral sky over the sphere.
    let total: f64 = cap_rule([0.0, 0.0, 1.0], -1.0, 96, 192)
        .iter()
        .map(|&(w, wt)| wt * sky(w))
        .sum();
    let mean = total / 4.0;
    let acc = truth
        .iter()
        .zip(&check)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / mean;
    Scene {
        name: "sky".into(),
        kind: "procedural",
        source: Source::Sky,
        truth,
        mean,
        truth_note: format!(
            "Gauss-Legendre x uniform rule on the hemisphere of each normal (48 x 96); \
             differs from 64 x 128 by {acc:.1e} of the mean"
        ),
    }
}

/// Irradiance at n of a uniform cap: exact when the cap is wholly above or below the
/// horizon of n (pi L sin^2 a cos t, or 0), else a 96 x 384 rule over the cap.
fn cap_irradiance(n: V3, c: &Cap, nu: usize) -> f64 {
    let cos_a = c.angle.cos();
    let ct = dot(n, c.dir).clamp(-1.0, 1.0);
    let t = ct.acos();
    if t + c.angle <= PI / 2.0 {
        PI * c.radiance * c.angle.sin().powi(2) * ct
    } else if t - c.angle >= PI / 2.0 {
        0.0
    } else {
        cap_rule(c.dir, cos_a, nu, 4 * nu)
            .iter()
            .map(|&(w, wt)| wt * c.radiance * dot(n, w).max(0.0))
            .sum()
    }
}

fn studio_scene(normals: &[V3]) -> Scene {
    let sphere = |dir: V3, r: f64, d: f64, radiance: f64| Cap {
        dir: unit(dir),
        sphere: Some((r, d)),
        angle: (r / d).asin(),
        radiance,
    };
    let cone = |dir: V3, deg: f64, radiance: f64| Cap {
        dir: unit(dir),
        sphere: None,
        angle: deg.to_radians(),
        radiance,
    };
    let caps = vec![
        sphere([1.0, 0.8, 0.9], 0.15, 1.5, 120.0), // key: a small bright bulb
        sphere([-1.0, 0.5, 0.3], 0.4, 2.5, 15.0),  // fill
        cone([-0.2, -1.0, 0.5], 3.0, 400.0),       // rim: a distant disc
        cone([0.0, 0.1, 1.0], 18.0, 4.0),          // overhead softbox
    ];
    let ambient = 0.03;
    let e = |n: V3, nu| caps.iter().map(|c| cap_irradiance(n, c, nu)).sum::<f64>() + PI * ambient;
    let truth: Vec<f64> = normals.iter().map(|&n| e(n, 96)).collect();
    let check: Vec<f64> = normals.iter().map(|&n| e(n, 48)).collect();
    let power: f64 = caps
        .iter()
        .map(|c| c.radiance * 4.0 * PI * (0.5 * c.angle).sin().powi(2))
        .sum::<f64>()
        + 4.0 * PI * ambient;
    let mean = power / 4.0;
    let acc = truth
        .iter()
        .zip(&check)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / mean;
    Scene {
        name: "studio".into(),
        kind: "area lights",
        source: Source::Studio { caps, ambient },
        truth,
        mean,
        truth_note: format!(
            "exact for caps wholly above or below the horizon, else a 96 x 384 rule over the \
             cap; differs from 48 x 192 by {acc:.1e} of the mean"
        ),
    }
}

/// An equirect probe (spharm's pixel convention: row 0 at +z, column i at azimuth
/// -pi + 2 pi (i + 1/2)/W) as luminance; truth by brute force over every texel.
fn probe_scene(name: &str, width: usize, height: usize, lum: Vec<f64>, normals: &[V3]) -> Scene {
    let dphi = 2.0 * PI / width as f64;
    let dt = PI / height as f64;
    // L * solid angle * direction, per texel.
    let mut tex: Vec<[f64; 3]> = Vec::with_capacity(width * height);
    let mut power = 0.0;
    for j in 0..height {
        let t = dt * (j as f64 + 0.5);
        let (st, ct) = t.sin_cos();
        let omega = dphi * ((dt * j as f64).cos() - (dt * (j + 1) as f64).cos());
        for i in 0..width {
            let p = -PI + dphi * (i as f64 + 0.5);
            let (sp, cp) = p.sin_cos();
            let l = lum[j * width + i];
            power += l * omega;
            let s = l * omega;
            tex.push([s * st * cp, s * st * sp, s * ct]);
        }
    }
    let truth = normals
        .iter()
        .map(|&n| tex.iter().map(|w| dot(n, *w).max(0.0)).sum())
        .collect();
    Scene {
        name: name.into(),
        kind: "HDR probe",
        source: Source::Probe(Probe {
            width,
            height,
            pixels32: lum.iter().map(|&v| v as f32).collect(),
            pixels64: lum,
        }),
        truth,
        mean: power / 4.0,
        truth_note: format!(
            "brute force over all {width} x {height} texels (centre direction, exact solid angle)"
        ),
    }
}

/// Luminance (Rec. 709) of an EXR's first RGB layer, width, height.
fn read_probe(path: &Path) -> Result<(usize, usize, Vec<f64>), String> {
    use exr::prelude::*;
    let image = read_first_rgba_layer_from_file(
        path,
        |res, _| (res.width(), vec![0.0f64; res.width() * res.height()]),
        |(w, px), pos, (r, g, b, _a): (f32, f32, f32, f32)| {
            px[pos.y() * *w + pos.x()] = 0.2126 * r as f64 + 0.7152 * g as f64 + 0.0722 * b as f64;
        },
    )
    .map_err(|e| format!("{}: {e}", path.display()))?;
    let size = image.layer_data.size;
    let (_, px) = image.layer_data.channel_data.pixels;
    Ok((size.width(), size.height(), px))
}

// ---------------------------------------------------------------- output

fn write_csv(path: &Path, rows: &[Row]) {
    let mut s = String::from(
        "scene,kind,precision,variant,lmax,build_us,ns_per_normal,mean_rel,max_rel,rms_rel,min_rel\n",
    );
    for r in rows {
        writeln!(
            s,
            "{},{},{},{},{},{:.3},{:.3},{:.6e},{:.6e},{:.6e},{:.6e}",
            r.scene,
            r.kind,
            r.precision,
            r.variant,
            r.lmax,
            r.build_us,
            r.ns_per_normal,
            r.mean_rel,
            r.max_rel,
            r.rms_rel,
            r.min_rel
        )
        .unwrap();
    }
    std::fs::write(path, s).unwrap();
}

fn pct(v: f64) -> String {
    let p = v * 100.0;
    if p >= 10.0 {
        format!("{p:.0}")
    } else if p >= 1.0 {
        format!("{p:.1}")
    } else if p >= 0.01 {
        format!("{p:.2}")
    } else {
        format!("{p:.0e}")
    }
}

fn find<'a>(
    rows: &'a [Row],
    scene: &str,
    prec: &str,
    variant: &str,
    lmax: usize,
) -> Option<&'a Row> {
    rows.iter()
        .find(|r| r.scene == scene && r.precision == prec && r.variant == variant && r.lmax == lmax)
}

fn write_md(path: &Path, rows: &[Row], scenes: &[Scene], picks: &[String], env: &str) {
    let mut s = String::new();
    writeln!(s, "# spharm: run time against error\n\n{env}\n").unwrap();
    writeln!(
        s,
        "Irradiance error against a brute-force reference at {NORMALS} normals, in % of the \
         scene's mean irradiance: RMS / max (f32; the f64 rows are in the CSV: they agree \
         except where f32 rounding sets the floor, as for the sky from l = 12 on).\n"
    )
    .unwrap();
    let mut head = String::from("| scene |");
    let mut sep = String::from("| --- |");
    for l in LMAXES {
        write!(head, " l <= {l} |").unwrap();
        sep.push_str(" --- |");
    }
    writeln!(s, "{head}\n{sep}").unwrap();
    for sc in scenes {
        let mut line = format!("| {} |", sc.name);
        for l in LMAXES {
            let r = find(rows, &sc.name, "f32", "plain", l).unwrap();
            write!(line, " {} / {} |", pct(r.rms_rel), pct(r.max_rel)).unwrap();
        }
        writeln!(s, "{line}").unwrap();
    }
    writeln!(s, "\nTime per evaluated normal (`irradiance_batch`, a batch of {NORMALS}, ns; the median over the scenes) and to build the coefficients (us):\n").unwrap();
    let mut head = String::from("| | ");
    let mut sep = String::from("| --- |");
    for l in LMAXES {
        write!(head, " l <= {l} |").unwrap();
        sep.push_str(" --- |");
    }
    writeln!(s, "{head}\n{sep}").unwrap();
    for prec in ["f32", "f64"] {
        let mut line = format!("| ns/normal {prec} |");
        for l in LMAXES {
            let mut v: Vec<f64> = scenes
                .iter()
                .filter_map(|sc| find(rows, &sc.name, prec, "plain", l))
                .map(|r| r.ns_per_normal)
                .collect();
            v.sort_by(|a, b| a.partial_cmp(b).unwrap());
            write!(line, " {:.1} |", v[v.len() / 2]).unwrap();
        }
        writeln!(s, "{line}").unwrap();
    }
    let mut kinds: Vec<(&str, &str)> = Vec::new();
    for sc in scenes {
        let label = match sc.kind {
            "directional" => sc.name.as_str(),
            k => k,
        };
        if !kinds.iter().any(|k| k.0 == label) {
            kinds.push((label, &sc.name));
        }
    }
    for (label, name) in kinds {
        let mut line = format!("| build {label} f32 |");
        for l in LMAXES {
            let r = find(rows, name, "f32", "plain", l).unwrap();
            write!(line, " {:.1} |", r.build_us).unwrap();
        }
        writeln!(s, "{line}").unwrap();
    }
    writeln!(
        s,
        "\nWindowed (deringed) irradiance, f32: RMS / max error and the minimum of E over \
         the mean (negative: the series rings below zero), plain | Hann (cutoff lmax) | \
         non-negative delta window:\n"
    )
    .unwrap();
    writeln!(
        s,
        "| scene | lmax | plain | hann | nonneg |\n| --- | --- | --- | --- | --- |"
    )
    .unwrap();
    for sc in scenes {
        for l in [2usize, 4, 8, 16] {
            let cell = |v: &str| {
                let r = find(rows, &sc.name, "f32", v, l).unwrap();
                format!(
                    "{} / {}, min {:.2}",
                    pct(r.rms_rel),
                    pct(r.max_rel),
                    r.min_rel
                )
            };
            writeln!(
                s,
                "| {} | {l} | {} | {} | {} |",
                sc.name,
                cell("plain"),
                cell("hann"),
                cell("nonneg")
            )
            .unwrap();
        }
    }
    writeln!(
        s,
        "\nBand selection (`irradiance_bands_for_tolerance`, RMS, `Tolerance::Relative({PICK_TOLERANCE})`) \
         from the 16 bands built: the chosen L (and the pointwise measure's), the predicted RMS \
         truncation error at L (Parseval, against the 16 bands), the RMS error at L against the \
         brute-force truth, the same for all 16 bands, and the time per normal at L and at 16:\n"
    )
    .unwrap();
    writeln!(
        s,
        "| scene | prec | L (RMS) | L (pointwise) | predicted % | true RMS % at L | true RMS % at 16 | ns at L | ns at 16 | time saved |\n\
         | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    )
    .unwrap();
    for p in picks {
        writeln!(s, "{p}").unwrap();
    }
    write_peers_md(&mut s, rows, scenes);
    writeln!(s, "\nReferences:\n").unwrap();
    for sc in scenes {
        writeln!(s, "- {} ({}): {}", sc.name, sc.kind, sc.truth_note).unwrap();
    }
    std::fs::write(path, s).unwrap();
}

/// The median over the scenes of the ns per normal of (variant, precision) at lmax.
fn median_ns(rows: &[Row], variant: &str, prec: &str, lmax: usize) -> Option<f64> {
    let mut v: Vec<f64> = rows
        .iter()
        .filter(|r| r.variant == variant && r.precision == prec && r.lmax == lmax)
        .map(|r| r.ns_per_normal)
        .collect();
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (!v.is_empty()).then(|| v[v.len() / 2])
}

/// The peers against spharm: time per normal, and how far their errors are from spharm's.
fn write_peers_md(s: &mut String, rows: &[Row], scenes: &[Scene]) {
    if !rows.iter().any(|r| {
        r.variant == "sphericart+dot" || r.variant == "three.js" || r.variant == DXM_VARIANT
    }) {
        return;
    }
    writeln!(
        s,
        "\nPeers, same normals, same run: ns per normal (median over the scenes) of spharm's \
         `spharm_irradiance_batch_*` (C ABI), of sphericart 2.0.4's `compute_array[_f]` plus a C \
         dot product with the Lambert-weighted coefficients (`sc+dot`), their ratio, and at \
         l <= 2 the Ramamoorthi-Hanrahan form of three.js's `getIrradianceAt` as a C loop \
         (`R&H C`; three.js's own values give its error, its JavaScript time is not comparable), \
         and in f32 at l <= 4 DirectXMath's `XMSHEvalDirection` per normal plus the same C dot \
         product (`dxm+dot`):\n"
    )
    .unwrap();
    let mut head = String::from("| |");
    let mut sep = String::from("| --- |");
    for l in LMAXES {
        write!(head, " l <= {l} |").unwrap();
        sep.push_str(" --- |");
    }
    writeln!(s, "{head}\n{sep}").unwrap();
    for prec in ["f32", "f64"] {
        let mut a = format!("| spharm {prec} |");
        let mut b = format!("| sc+dot {prec} |");
        let mut r = format!("| sc+dot / spharm {prec} |");
        for l in LMAXES {
            let sp = median_ns(rows, "plain", prec, l);
            let pe = median_ns(rows, "sphericart+dot", prec, l);
            let f = |v: Option<f64>| v.map(|v| format!("{v:.1}")).unwrap_or("-".into());
            write!(a, " {} |", f(sp)).unwrap();
            write!(b, " {} |", f(pe)).unwrap();
            match (sp, pe) {
                (Some(x), Some(y)) => write!(r, " {:.2}x |", y / x).unwrap(),
                _ => r.push_str(" - |"),
            }
        }
        writeln!(s, "{a}\n{b}\n{r}").unwrap();
        if prec == "f32" && rows.iter().any(|r| r.variant == DXM_VARIANT) {
            let mut a = String::from("| dxm+dot f32 |");
            let mut r = String::from("| dxm+dot / spharm f32 |");
            for l in LMAXES {
                let sp = median_ns(rows, "plain", prec, l);
                let pe = median_ns(rows, DXM_VARIANT, prec, l);
                a += &pe.map(|v| format!(" {v:.1} |")).unwrap_or(" - |".into());
                match (sp, pe) {
                    (Some(x), Some(y)) => write!(r, " {:.2}x |", y / x).unwrap(),
                    _ => r.push_str(" - |"),
                }
            }
            writeln!(s, "{a}\n{r}").unwrap();
        }
    }
    if let Some(t) = median_ns(rows, "three.js", "js", 2) {
        let mut line = String::from("| R&H C (three.js formula) f32 |");
        for l in LMAXES {
            if l == 2 {
                write!(line, " {t:.1} |").unwrap();
            } else {
                line.push_str(" |");
            }
        }
        writeln!(s, "{line}").unwrap();
    }
    // Errors: the largest difference of RMS error from spharm's at the same lmax, any scene.
    let mut worst_sc = 0.0f64;
    let mut worst_js = 0.0f64;
    let mut worst_dxm: Option<f64> = None;
    for sc in scenes {
        for l in LMAXES {
            if let (Some(a), Some(b)) = (
                find(rows, &sc.name, "f32", "plain", l),
                find(rows, &sc.name, "f32", "sphericart+dot", l),
            ) {
                worst_sc = worst_sc.max((a.rms_rel - b.rms_rel).abs());
            }
            if let (Some(a), Some(b)) = (
                find(rows, &sc.name, "f32", "plain", l),
                find(rows, &sc.name, "f32", DXM_VARIANT, l),
            ) {
                let d = (a.rms_rel - b.rms_rel).abs();
                worst_dxm = Some(worst_dxm.map_or(d, |w: f64| w.max(d)));
            }
        }
        if let (Some(a), Some(b)) = (
            find(rows, &sc.name, "f64", "plain", 2),
            find(rows, &sc.name, "js", "three.js", 2),
        ) {
            worst_js = worst_js.max((a.rms_rel - b.rms_rel).abs());
        }
    }
    writeln!(
        s,
        "\nErrors: the RMS error of sphericart + dot differs from spharm's at the same lmax by at \
         most {:.1e} of the mean (f32, any scene){}: the same truncated series, so the peers' \
         points lie on spharm's errors, shifted in time.",
        worst_sc,
        if rows.iter().any(|r| r.variant == "three.js") {
            format!(
                "; the RMS error of three.js's l <= 2 values (6-digit constants, JavaScript \
                 doubles) differs from spharm's f64 l <= 2 one by at most {worst_js:.1e}"
            )
        } else {
            String::new()
        } + &worst_dxm
            .map(|w| format!("; that of DirectXMath + dot by at most {w:.1e} (f32)"))
            .unwrap_or_default()
    )
    .unwrap();
}

fn plot(path: &Path, rows: &[Row], scenes: &[Scene]) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let pts = |name: &str, variant: &str, prec: &str| -> Vec<(f64, f64)> {
        LMAXES
            .iter()
            .filter_map(|&l| find(rows, name, prec, variant, l))
            .map(|r| (r.ns_per_normal, r.rms_rel.max(1e-9)))
            .collect()
    };
    let curves = |s: &Scene| {
        [
            pts(&s.name, "plain", "f32"),
            pts(&s.name, "sphericart+dot", "f32"),
            pts(&s.name, "three.js", "js"),
            pts(&s.name, DXM_VARIANT, "f32"),
        ]
    };
    let all: Vec<(f64, f64)> = scenes.iter().flat_map(|s| curves(s).concat()).collect();
    let (x0, x1) = all
        .iter()
        .fold((f64::MAX, 0.0f64), |a, p| (a.0.min(p.0), a.1.max(p.0)));
    let (y0, y1) = all
        .iter()
        .fold((f64::MAX, 0.0f64), |a, p| (a.0.min(p.1), a.1.max(p.1)));
    let root = SVGBackend::new(path, (1180, 680)).into_drawing_area();
    root.fill(&WHITE)?;
    // The legend gets a panel of its own, right of the chart, so it hides no curve.
    let (left, right) = root.split_horizontally(860);
    let mut chart = ChartBuilder::on(&left)
        .caption(
            "Irradiance, f32, lmax 1..16: time per normal against RMS error",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (x0 * 0.8..x1 * 1.25).log_scale(),
            (y0 * 0.5..y1 * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("ns per normal (thread CPU time, batch of 512 normals)")
        .y_desc("RMS error / mean irradiance")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()?;
    for (i, sc) in scenes.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        let [sp, pe, js, dx] = curves(sc);
        chart.draw_series(LineSeries::new(sp.clone(), color.stroke_width(2)))?;
        chart.draw_series(
            sp.iter()
                .map(|&(x, y)| Circle::new((x, y), 3, color.filled())),
        )?;
        chart.draw_series(DashedLineSeries::new(
            pe.clone(),
            5,
            4,
            color.stroke_width(1),
        ))?;
        chart.draw_series(
            pe.iter()
                .map(|&(x, y)| TriangleMarker::new((x, y), 4, color)),
        )?;
        chart.draw_series(
            js.iter()
                .map(|&(x, y)| Cross::new((x, y), 5, color.stroke_width(2))),
        )?;
        chart.draw_series(DashedLineSeries::new(
            dx.clone(),
            2,
            3,
            color.stroke_width(1),
        ))?;
        chart.draw_series(dx.iter().map(|&(x, y)| {
            EmptyElement::at((x, y)) + Rectangle::new([(-3, -3), (3, 3)], color.stroke_width(1))
        }))?;
    }
    let text = ("sans-serif", 14).into_font();
    let mut y = 50;
    for (i, sc) in scenes.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        right.draw(&PathElement::new(
            vec![(10, y), (40, y)],
            color.stroke_width(2),
        ))?;
        right.draw(&Text::new(sc.name.clone(), (50, y - 7), text.clone()))?;
        y += 20;
    }
    y += 15;
    let grey = BLACK.mix(0.7);
    let mut kinds: Vec<(&str, &str)> = vec![
        ("solid, dots: spharm", "spharm_irradiance_batch_f32 (C ABI)"),
        (
            "dashed, triangles: sphericart 2.0.4",
            "compute_array_f + C dot (A_l L_lm)",
        ),
        (
            "x: three.js getIrradianceAt, l <= 2",
            "its values; time: the same formula in C",
        ),
    ];
    if rows.iter().any(|r| r.variant == DXM_VARIANT) {
        kinds.push((
            "dotted, squares: DirectXMath, l <= 4",
            "XMSHEvalDirection per normal + C dot",
        ));
    }
    for (k, (a, b)) in kinds.iter().enumerate() {
        match k {
            0 => {
                right.draw(&PathElement::new(
                    vec![(10, y), (40, y)],
                    grey.stroke_width(2),
                ))?;
                right.draw(&Circle::new((25, y), 3, grey.filled()))?;
            }
            1 => {
                right.draw(&PathElement::new(
                    vec![(10, y), (18, y)],
                    grey.stroke_width(1),
                ))?;
                right.draw(&PathElement::new(
                    vec![(32, y), (40, y)],
                    grey.stroke_width(1),
                ))?;
                right.draw(&TriangleMarker::new((25, y), 4, grey))?;
            }
            2 => right.draw(&Cross::new((25, y), 5, grey.stroke_width(2)))?,
            _ => {
                right.draw(&PathElement::new(
                    vec![(10, y), (14, y)],
                    grey.stroke_width(1),
                ))?;
                right.draw(&PathElement::new(
                    vec![(36, y), (40, y)],
                    grey.stroke_width(1),
                ))?;
                right.draw(&Rectangle::new(
                    [(22, y - 3), (28, y + 3)],
                    grey.stroke_width(1),
                ))?;
            }
        }
        right.draw(&Text::new(a.to_string(), (50, y - 7), text.clone()))?;
        right.draw(&Text::new(b.to_string(), (50, y + 9), text.clone()))?;
        y += 42;
    }
    root.present()?;
    Ok(())
}

/// three.js's `getIrradianceAt` at the test normals, for each scene's l <= 2 coefficients
/// (spharm's f64 projection), by three.js itself under node (bench/three-irradiance.mjs);
/// fills in the errors of the "three.js" rows. Returns three.js's revision.
fn three_js(
    dir: &Path,
    out_dir: &Path,
    scenes: &[Scene],
    normals: &[V3],
    rows: &mut [Row],
) -> Result<String, String> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("three-irradiance.mjs");
    let mut input = String::from("{\"normals\":[");
    for (i, n) in normals.iter().enumerate() {
        write!(
            input,
            "{}[{:e},{:e},{:e}]",
            if i > 0 { "," } else { "" },
            n[0],
            n[1],
            n[2]
        )
        .unwrap();
    }
    input.push_str("],\"sets\":[");
    for (i, sc) in scenes.iter().enumerate() {
        let mut c = [0.0f64; 9];
        build::<f64>(sc, 2, &mut c);
        let list: Vec<String> = c.iter().map(|v| format!("{v:e}")).collect();
        write!(
            input,
            "{}[{}]",
            if i > 0 { "," } else { "" },
            list.join(",")
        )
        .unwrap();
    }
    input.push_str("]}");
    let (inp, outp) = (
        out_dir.join("three-in.json"),
        out_dir.join("three-out.json"),
    );
    std::fs::write(&inp, input).map_err(|e| e.to_string())?;
    let st = std::process::Command::new("node")
        .arg(&script)
        .arg(dir)
        .arg(&inp)
        .arg(&outp)
        .status()
        .map_err(|e| format!("node: {e}"))?;
    if !st.success() {
        return Err(format!("node {} failed", script.display()));
    }
    let text = std::fs::read_to_string(&outp).map_err(|e| e.to_string())?;
    // {"revision":"R","values":[[..],[..]]}: the only nesting is the value lists.
    let rev = text
        .split("\"revision\":\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .unwrap_or("?")
        .to_string();
    let body = text
        .split("\"values\":")
        .nth(1)
        .ok_or("no values in three.js output")?;
    let lists: Vec<Vec<f64>> = body
        .split('[')
        .skip(2)
        .map(|l| {
            l.split(']')
                .next()
                .unwrap_or("")
                .split(',')
                .filter_map(|v| v.trim().parse().ok())
                .collect()
        })
        .collect();
    if lists.len() != scenes.len() || lists.iter().any(|l| l.len() != normals.len()) {
        return Err("three.js output has the wrong shape".into());
    }
    for (sc, got) in scenes.iter().zip(&lists) {
        let (mean_rel, max_rel, rms_rel, min_rel) = errors(sc, got);
        let r = rows
            .iter_mut()
            .find(|r| r.scene == sc.name && r.variant == "three.js")
            .ok_or("no three.js row")?;
        (r.mean_rel, r.max_rel, r.rms_rel, r.min_rel) = (mean_rel, max_rel, rms_rel, min_rel);
    }
    Ok(rev)
}

fn main() {
    let mut quick = false;
    let mut probes_dir: Option<PathBuf> = None;
    let mut out_dir = PathBuf::from("target/bench");
    let mut plot_copy: Option<PathBuf> = None;
    let mut three_dir: Option<PathBuf> = None;
    let mut cpu: Option<usize> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--probes" => probes_dir = args.next().map(PathBuf::from),
            "--out" => out_dir = PathBuf::from(args.next().expect("--out DIR")),
            "--plot-copy" => plot_copy = args.next().map(PathBuf::from),
            "--three" => three_dir = args.next().map(PathBuf::from),
            "--cpu" => cpu = args.next().and_then(|v| v.parse().ok()),
            _ => panic!(
                "unknown argument {a}; usage: error [--quick] [--probes DIR] [--three DIR] [--cpu N] [--out DIR] [--plot-copy PATH]"
            ),
        }
    }
    std::fs::create_dir_all(&out_dir).unwrap();
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    match spharm_bench::pin(cpu) {
        Ok(c) => println!("pinned to CPU {c}; thread CPU time"),
        Err(e) => println!("NOT pinned: {e}"),
    }
    let sc32: Vec<(usize, Sc)> = LMAXES
        .iter()
        .filter_map(|&l| Sc::new(l, false).map(|c| (l, c)))
        .collect();
    let sc64: Vec<(usize, Sc)> = LMAXES
        .iter()
        .filter_map(|&l| Sc::new(l, true).map(|c| (l, c)))
        .collect();
    if sc32.is_empty() {
        println!("sphericart not available (bench/fetch-peers.sh): its rows are skipped");
    } else if sc32.iter().chain(&sc64).any(|s| s.1.threads() != 1) {
        println!("WARNING: sphericart runs more than one OpenMP thread (set OMP_NUM_THREADS=1)");
    }
    let normals = fibonacci_normals(NORMALS);
    let t0 = Instant::now();

    let mut scenes = Vec::new();
    scenes.push(lights_scene(
        "sun",
        vec![(unit([0.3, -0.5, 0.81]), 1.0)],
        &normals,
    ));
    let mut rng = Rng(7);
    for count in [3usize, 20] {
        let lights = (0..count)
            .map(|_| (rng.unit(), 0.2 + rng.uniform()))
            .collect();
        scenes.push(lights_scene(&format!("{count} lights"), lights, &normals));
    }
    scenes.push(sky_scene(&normals));
    scenes.push(studio_scene(&normals));
    match &probes_dir {
        Some(dir) => {
            let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
                .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
                .unwrap_or_default();
            files.retain(|p| p.extension().is_some_and(|e| e == "exr"));
            files.sort();
            if quick {
                files.truncate(1);
            }
            if files.is_empty() {
                println!("no .exr probes in {}: HDR scenes skipped", dir.display());
            }
            for f in files {
                match read_probe(&f) {
                    Ok((w, h, lum)) => {
                        let name = format!("hdr {}", f.file_stem().unwrap().to_string_lossy());
                        scenes.push(probe_scene(&name, w, h, lum, &normals));
                    }
                    Err(e) => println!("skipping probe: {e}"),
                }
            }
        }
        None => println!("no --probes DIR: HDR scenes skipped"),
    }
    println!(
        "{} scenes, references in {:.1} s",
        scenes.len(),
        t0.elapsed().as_secs_f64()
    );
    for sc in &scenes {
        println!(
            "  {:<10} mean E {:>9.4}  {}",
            sc.name, sc.mean, sc.truth_note
        );
    }

    let mut rows = Vec::new();
    let mut picks = Vec::new();
    for sc in &scenes {
        let t = Instant::now();
        eval_rows::<f32>(sc, &normals, quick, &sc32, &mut rows, &mut picks);
        eval_rows::<f64>(sc, &normals, quick, &sc64, &mut rows, &mut picks);
        println!(
            "  {:<10} rows done in {:.1} s",
            sc.name,
            t.elapsed().as_secs_f64()
        );
    }
    let three_note = match &three_dir {
        Some(dir) => match three_js(dir, &out_dir, &scenes, &normals, &mut rows) {
            Ok(rev) => format!("three.js r{rev} (npm package `three`, run by node)"),
            Err(e) => {
                println!("three.js rows skipped: {e}");
                rows.retain(|r| r.variant != "three.js");
                format!("three.js not run ({e})")
            }
        },
        None => {
            rows.retain(|r| r.variant != "three.js");
            "three.js not run (no --three DIR)".to_string()
        }
    };
    println!("{three_note}");
    let env = format!(
        "Measured by `bash bench/error.sh`{} on {} ({} cores), load average {}.",
        if quick {
            " --quick (timings meaningless)"
        } else {
            ""
        },
        std::fs::read_to_string("/proc/cpuinfo")
            .ok()
            .and_then(
                |c| c.lines().find(|l| l.starts_with("model name")).map(|l| l
                    .split(':')
                    .nth(1)
                    .unwrap_or("")
                    .trim()
                    .to_string())
            )
            .unwrap_or_else(|| "unknown CPU".into()),
        cores,
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .split(' ')
            .take(3)
            .collect::<Vec<_>>()
            .join(" ")
    );
    write_csv(&out_dir.join("error.csv"), &rows);
    write_md(
        &out_dir.join("error.md"),
        &rows,
        &scenes,
        &picks,
        &format!("{env} {three_note}."),
    );
    let svg = out_dir.join("error.svg");
    if let Err(e) = plot(&svg, &rows, &scenes) {
        println!("plot failed: {e}");
    } else if let Some(copy) = plot_copy {
        std::fs::copy(&svg, &copy).unwrap();
        println!("plot copied to {}", copy.display());
    }
    println!(
        "{}",
        std::fs::read_to_string(out_dir.join("error.md")).unwrap()
    );
    println!(
        "wrote {}, {}, {} ({} rows) in {:.0} s",
        out_dir.join("error.csv").display(),
        out_dir.join("error.md").display(),
        svg.display(),
        rows.len(),
        t0.elapsed().as_secs_f64()
    );
}
