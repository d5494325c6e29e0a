//! spharm benchmark harness: spharm through its C ABI (`include/spharm.h`, the default
//! x86-64 `libspharm.a` with its run-time AVX2 dispatch) against sphericart 2.0.4's C API,
//! DirectXMath's `XMSHEvalDirection` (when its source tree is found), sphrs 0.2.2 and plain
//! C loops, in one process (see bench/README.md for the method).
//!
//! The rows are the `ROWS` table: a label, a group and a function that makes the row's
//! implementations at one band limit. Every spharm C and peer column is a loop in
//! `c/loops.c` (compiled -O2) that calls the exported symbols as a C program does.
//!
//! Usage: spharm-bench [--quick] [--samples N] [--sample-ms MS] [--cpu N]
//!                     [--native-lib PATH] [--csv PATH] [--only TEXT]...

use std::cell::RefCell;
use std::f64::consts::PI;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::fmt::Write as _;
use std::hint::black_box;
use std::rc::Rc;

use spharm_bench::{
    DXM_LMAX, Job, SETS, Sampling, Sc, ScLoops, Stat, c, dxm_to_spharm, lambert, ncoef, ok,
};
use sphrs_shim::{Sphrs32, Sphrs64};

/// Directions per call.
const N: usize = 1024;
/// The band limits of the rows.
const LMAXES: &[usize] = &[1, 2, 4, 8, 16, 32];
/// spharm_eval_batch_f32 adds lmax 3 and 5, for DirectXMath (which stops at lmax 5).
const LMAXES_BATCH_F32: &[usize] = &[1, 2, 3, 4, 5, 8, 16, 32];
const L2: &[usize] = &[2];
const LMAX_TOP: usize = 32;

// ------------------------------------------------------------------------------------------
// Inputs
// ------------------------------------------------------------------------------------------

struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        // splitmix64
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> [f64; 3] {
        let z = 2.0 * self.uniform() - 1.0;
        let p = 2.0 * PI * self.uniform();
        let s = (1.0 - z * z).sqrt();
        [s * p.cos(), s * p.sin(), z]
    }
}

/// SETS sets of N random unit directions, and lighting coefficients.
struct Data {
    /// x,y,z triples, SETS * N of them (set s at 3 N s).
    dirs32: Vec<f32>,
    /// The same values, exactly, in f64.
    dirs64: Vec<f64>,
    aos32: Vec<[f32; 3]>,
    aos64: Vec<[f64; 3]>,
    /// Per set, the planes x[N], y[N], z[N].
    soa32: Vec<f32>,
    /// Lighting coefficients to LMAX_TOP (rows use a prefix), every band non-zero.
    light32: Vec<f32>,
    light64: Vec<f64>,
    /// l <= 2 RGB lighting, planar R[9] G[9] B[9].
    rgb32: [f32; 27],
}

fn make_data() -> Data {
    let mut rng = Rng(0x5348_4152_4d00_0002);
    let mut d = Data {
        dirs32: Vec::new(),
        dirs64: Vec::new(),
        aos32: Vec::new(),
        aos64: Vec::new(),
        soa32: vec![0.0; SETS * 3 * N],
        light32: Vec::new(),
        light64: Vec::new(),
        rgb32: [0.0; 27],
    };
    for s in 0..SETS {
        for i in 0..N {
            let u = rng.unit();
            let v = u.map(|c| c as f32);
            d.dirs32.extend_from_slice(&v);
            d.dirs64.extend(v.iter().map(|&c| c as f64));
            d.aos32.push(v);
            d.aos64.push(v.map(|c| c as f64));
            for (k, &c) in v.iter().enumerate() {
                d.soa32[(3 * s + k) * N + i] = c;
            }
        }
    }
    for k in 0..ncoef(LMAX_TOP) {
        let l = k.isqrt();
        let v = ((2.0 * rng.uniform() - 1.0) / (1.0 + l as f64)) as f32;
        d.light32.push(v);
        d.light64.push(v as f64);
    }
    for c in 0..3 {
        for k in 0..9 {
            d.rgb32[c * 9 + k] = if k == 0 {
                0.8 + 0.1 * c as f32
            } else {
                (0.4 * (rng.uniform() - 0.5)) as f32
            };
        }
    }
    d
}

// ------------------------------------------------------------------------------------------
// Precisions
// ------------------------------------------------------------------------------------------

/// sphrs at one point: direction in, row of (lmax+1)^2 values out.
type PointFn<'a, T> = Box<dyn Fn([T; 3], &mut [T]) + 'a>;

/// What a row needs of its precision: the inputs and the C loops of that type.
trait P: spharm::Real + ScLoops + Copy + Default + Into<f64> + 'static {
    const NAME: &'static str;
    fn dirs(d: &Data) -> &[Self];
    fn aos(d: &Data) -> &[[Self; 3]];
    fn light(d: &Data) -> &[Self];
    /// # Safety
    /// The pointers as the C loop requires (c/loops.c).
    unsafe fn c_eval_batch(
        native: bool,
        l: u32,
        s: *const Self,
        o: *mut Self,
        st: usize,
        k: usize,
    ) -> i32;
    /// # Safety
    /// As above.
    unsafe fn c_eval(
        native: bool,
        l: u32,
        s: *const Self,
        o: *mut Self,
        st: usize,
        k: usize,
    ) -> i32;
    /// # Safety
    /// As above.
    #[allow(clippy::too_many_arguments)]
    unsafe fn c_irr(
        native: bool,
        l: u32,
        w: *const Self,
        s: *const Self,
        o: *mut Self,
        st: usize,
        k: usize,
    ) -> i32;
    /// # Safety
    /// As above.
    unsafe fn store(n: usize, o: *mut Self, k: usize);
    fn sphrs(ctx: &Ctx, lmax: usize) -> Option<PointFn<'_, Self>>;
}

macro_rules! prec {
    ($t:ty, $name:literal, $dirs:ident, $aos:ident, $light:ident, $batch:ident, $nbatch:ident,
     $one:ident, $none:ident, $irr:ident, $nirr:ident, $store:ident, $sphrs:ident) => {
        impl P for $t {
            const NAME: &'static str = $name;
            fn dirs(d: &Data) -> &[$t] {
                &d.$dirs
            }
            fn aos(d: &Data) -> &[[$t; 3]] {
                &d.$aos
            }
            fn light(d: &Data) -> &[$t] {
                &d.$light
            }
            unsafe fn c_eval_batch(
                native: bool,
                l: u32,
                s: *const $t,
                o: *mut $t,
                st: usize,
                k: usize,
            ) -> i32 {
                unsafe {
                    if native {
                        c::$nbatch(l, s, N, o, st, k)
                    } else {
                        c::$batch(l, s, N, o, st, k)
                    }
                }
            }
            unsafe fn c_eval(
                native: bool,
                l: u32,
                s: *const $t,
                o: *mut $t,
                st: usize,
                k: usize,
            ) -> i32 {
                unsafe {
                    if native {
                        c::$none(l, s, N, o, st, k)
                    } else {
                        c::$one(l, s, N, o, st, k)
                    }
                }
            }
            unsafe fn c_irr(
                native: bool,
                l: u32,
                w: *const $t,
                s: *const $t,
                o: *mut $t,
                st: usize,
                k: usize,
            ) -> i32 {
                unsafe {
                    if native {
                        c::$nirr(l, w, s, N, o, st, k)
                    } else {
                        c::$irr(l, w, s, N, o, st, k)
                    }
                }
            }
            unsafe fn store(n: usize, o: *mut $t, k: usize) {
                unsafe { c::$store(n, N, o, k) }
            }
            fn sphrs(ctx: &Ctx, lmax: usize) -> Option<PointFn<'_, $t>> {
                let set = ctx.$sphrs.iter().find(|s| s.0 == lmax)?;
                Some(Box::new(move |d, row| set.1.point(d, row)))
            }
        }
    };
}
prec!(
    f32,
    "f32",
    dirs32,
    aos32,
    light32,
    bench_c_eval_batch_f32,
    bench_native_eval_batch_f32,
    bench_c_eval_f32,
    bench_native_eval_f32,
    bench_c_irradiance_batch_f32,
    bench_native_irradiance_batch_f32,
    bench_store_f32,
    sphrs32
);
prec!(
    f64,
    "f64",
    dirs64,
    aos64,
    light64,
    bench_c_eval_batch_f64,
    bench_native_eval_batch_f64,
    bench_c_eval_f64,
    bench_native_eval_f64,
    bench_c_irradiance_batch_f64,
    bench_native_irradiance_batch_f64,
    bench_store_f64,
    sphrs64
);

// ------------------------------------------------------------------------------------------
// Rows
// ------------------------------------------------------------------------------------------

/// Everything the row functions draw on.
struct Ctx {
    d: Data,
    native: bool,
    sc32: Vec<(usize, Sc)>,
    sc64: Vec<(usize, Sc)>,
    sphrs32: Vec<(usize, Sphrs32)>,
    sphrs64: Vec<(usize, Sphrs64)>,
}

impl Ctx {
    fn sc<T: P>(&self, lmax: usize) -> Option<&Sc> {
        let v = if T::NAME == "f32" {
            &self.sc32
        } else {
            &self.sc64
        };
        v.iter().find(|s| s.0 == lmax).map(|s| &s.1)
    }
}

/// One implementation of a row: its column, the timed job, and its output on set 0 in the
/// row's reference layout (None: nothing to compare, as for the store).
struct Imp<'a> {
    col: &'static str,
    job: Job<'a>,
    out: Option<Box<dyn Fn() -> Vec<f64> + 'a>>,
}

/// A job writing into a buffer of `len` values, and a view of that buffer as f64.
fn imp<'a, T: Copy + Default + Into<f64> + 'a>(
    col: &'static str,
    len: usize,
    mut run: impl FnMut(&mut [T], usize, usize) + 'a,
) -> Imp<'a> {
    let buf = Rc::new(RefCell::new(vec![T::default(); len]));
    let b2 = buf.clone();
    Imp {
        col,
        job: Box::new(move |start, calls| run(&mut buf.borrow_mut(), start, calls)),
        out: Some(Box::new(move || {
            b2.borrow().iter().map(|&v| v.into()).collect()
        })),
    }
}

/// How a row's outputs are compared with its reference.
#[derive(Clone, Copy, PartialEq)]
enum Measure {
    /// max |a - ref| / sqrt((2l+1)/(4 pi)) over rows of (lmax+1)^2 basis values.
    Basis,
    /// max |a - ref| / max |ref|.
    Relative,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Group {
    Batch,
    OneCall,
    Irradiance,
    L2,
}

/// A family of rows: one per band limit in `lmaxes`.
struct RowSpec {
    name: &'static str,
    group: Group,
    lmaxes: &'static [usize],
    /// What is compared, and what is timed.
    what: &'static str,
    measure: Measure,
    make: for<'a> fn(&'a Ctx, usize) -> Vec<Imp<'a>>,
    reference: fn(&Ctx, usize) -> Vec<f64>,
    tol: f64,
}

const ROWS: &[RowSpec] = &[
    RowSpec {
        name: "spharm_eval_batch_f32",
        group: Group::Batch,
        lmaxes: LMAXES_BATCH_F32,
        what: "normalizing batch of 1024 vs sphericart compute_array_f, DirectXMath XMSHEvalDirection per direction (lmax <= 5)",
        measure: Measure::Basis,
        make: eval_batch_row::<f32>,
        reference: ref_basis,
        tol: 2e-5,
    },
    RowSpec {
        name: "spharm_eval_batch_f64",
        group: Group::Batch,
        lmaxes: LMAXES,
        what: "normalizing batch of 1024 vs sphericart compute_array",
        measure: Measure::Basis,
        make: eval_batch_row::<f64>,
        reference: ref_basis,
        tol: 1e-12,
    },
    RowSpec {
        name: "spharm_eval_f32",
        group: Group::OneCall,
        lmaxes: LMAXES,
        what: "one call per direction vs sphericart compute_sample_f",
        measure: Measure::Basis,
        make: eval_one_row::<f32>,
        reference: ref_basis,
        tol: 2e-5,
    },
    RowSpec {
        name: "spharm_eval_f64",
        group: Group::OneCall,
        lmaxes: LMAXES,
        what: "one call per direction vs sphericart compute_sample",
        measure: Measure::Basis,
        make: eval_one_row::<f64>,
        reference: ref_basis,
        tol: 1e-12,
    },
    RowSpec {
        name: "spharm_irradiance_batch_f32",
        group: Group::Irradiance,
        lmaxes: LMAXES,
        what: "irradiance at 1024 normals vs spharm_eval_batch_f32 and sphericart + C dot",
        measure: Measure::Relative,
        make: irradiance_row::<f32>,
        reference: ref_irradiance,
        tol: 1e-4,
    },
    RowSpec {
        name: "spharm_irradiance_batch_f64",
        group: Group::Irradiance,
        lmaxes: LMAXES,
        what: "irradiance at 1024 normals vs spharm_eval_batch_f64 and sphericart + C dot",
        measure: Measure::Relative,
        make: irradiance_row::<f64>,
        reference: ref_irradiance,
        tol: 1e-11,
    },
    RowSpec {
        name: "spharm_eval_l2_batch_f32",
        group: Group::L2,
        lmaxes: L2,
        what: "unit-input batch vs sphericart compute_array_f (lmax 2)",
        measure: Measure::Basis,
        make: l2_batch_row,
        reference: ref_basis,
        tol: 2e-6,
    },
    RowSpec {
        name: "spharm_eval_l2_soa_f32",
        group: Group::L2,
        lmaxes: L2,
        what: "unit-input planes vs sphericart compute_array_f (lmax 2)",
        measure: Measure::Basis,
        make: l2_soa_row,
        reference: ref_basis,
        tol: 2e-6,
    },
    RowSpec {
        name: "spharm_eval_l2_f32",
        group: Group::L2,
        lmaxes: L2,
        what: "one call per unit direction vs sphericart compute_sample_f (lmax 2)",
        measure: Measure::Basis,
        make: l2_one_row,
        reference: ref_basis,
        tol: 2e-6,
    },
    RowSpec {
        name: "spharm_irradiance_l2_rgb_batch_f32",
        group: Group::L2,
        lmaxes: L2,
        what: "RGB irradiance at 1024 normals vs a C loop of Ramamoorthi-Hanrahan eq. 13",
        measure: Measure::Relative,
        make: rgb_row,
        reference: ref_rgb,
        tol: 1e-5,
    },
];

/// spharm_eval_batch_f64 at set 0 (the f32 values, exactly).
fn ref_basis(ctx: &Ctx, lmax: usize) -> Vec<f64> {
    let mut r = vec![0.0f64; N * ncoef(lmax)];
    ok(
        unsafe {
            c::bench_c_eval_batch_f64(lmax as u32, ctx.d.dirs64.as_ptr(), N, r.as_mut_ptr(), 0, 1)
        },
        "spharm_eval_batch_f64",
    );
    r
}

fn ref_irradiance(ctx: &Ctx, lmax: usize) -> Vec<f64> {
    let mut r = vec![0.0f64; N];
    ok(
        unsafe {
            c::bench_c_irradiance_batch_f64(
                lmax as u32,
                ctx.d.light64.as_ptr(),
                ctx.d.dirs64.as_ptr(),
                N,
                r.as_mut_ptr(),
                0,
                1,
            )
        },
        "spharm_irradiance_batch_f64",
    );
    r
}

fn ref_rgb(ctx: &Ctx, _: usize) -> Vec<f64> {
    unsafe extern "C" {
        fn spharm_irradiance_l2_rgb_batch_f64(
            light: *const f64,
            normals: *const f64,
            count: usize,
            out: *mut f64,
            out_len: usize,
        ) -> i32;
    }
    let light: Vec<f64> = ctx.d.rgb32.iter().map(|&v| v as f64).collect();
    let mut r = vec![0.0f64; 3 * N];
    ok(
        unsafe {
            spharm_irradiance_l2_rgb_batch_f64(
                light.as_ptr(),
                ctx.d.dirs64.as_ptr(),
                N,
                r.as_mut_ptr(),
                r.len(),
            )
        },
        "spharm_irradiance_l2_rgb_batch_f64",
    );
    r
}

/// The calls of a Rust job: f(set) for call k on set (start + k) % SETS of `sets`, whose
/// sets are `per` long.
fn each_set<T>(sets: &[T], per: usize, start: usize, calls: usize, mut f: impl FnMut(&[T])) {
    for k in 0..calls {
        let s = (start + k) % SETS;
        f(black_box(&sets[s * per..(s + 1) * per]));
    }
}

/// spharm_eval_batch_*: spharm C (and native), the Rust API, sphericart's compute_array,
/// sphrs per point, and the store of the same bytes.
fn eval_batch_row<T: P>(ctx: &Ctx, lmax: usize) -> Vec<Imp<'_>> {
    let n = ncoef(lmax);
    let len = N * n;
    let d = &ctx.d;
    let mut v = Vec::new();
    for native in [false, true] {
        if native && !ctx.native {
            continue;
        }
        let col = if native { "C native" } else { "spharm C" };
        v.push(imp(col, len, move |o: &mut [T], st, k| {
            ok(
                unsafe {
                    T::c_eval_batch(
                        native,
                        lmax as u32,
                        T::dirs(d).as_ptr(),
                        o.as_mut_ptr(),
                        st,
                        k,
                    )
                },
                col,
            )
        }));
    }
    v.push(imp("spharm Rust", len, move |o: &mut [T], st, k| {
        each_set(T::aos(d), N, st, k, |dirs| {
            spharm::basis::eval_batch(lmax, dirs, &mut *o).unwrap()
        });
    }));
    if let Some(sc) = ctx.sc::<T>(lmax) {
        v.push(imp("sphericart", len, move |o: &mut [T], st, k| unsafe {
            T::sc_array(sc, T::dirs(d).as_ptr(), N, o.as_mut_ptr(), st, k)
        }));
    }
    if let Some(point) = T::sphrs(ctx, lmax) {
        v.push(imp("sphrs", len, move |o: &mut [T], st, k| {
            each_set(T::aos(d), N, st, k, |dirs| {
                for (dd, row) in dirs.iter().zip(o.chunks_exact_mut(n)) {
                    point(*dd, row);
                }
            });
        }));
    }
    if T::NAME == "f32" && DXM_LMAX.contains(&lmax) && spharm_bench::have_directxmath() {
        v.push(dxm_imp(ctx, lmax));
    }
    let mut buf = vec![T::default(); len];
    v.push(Imp {
        col: "store floor",
        job: Box::new(move |_, k| unsafe { T::store(n, buf.as_mut_ptr(), k) }),
        out: None,
    });
    v
}

/// DirectXMath's `XMSHEvalDirection`, one call per direction (c/dxm.cpp). Its basis has
/// the Condon-Shortley phase: the values compared with the reference are converted to
/// spharm's convention (odd m negated) after the timed calls, never inside them.
fn dxm_imp(ctx: &Ctx, lmax: usize) -> Imp<'_> {
    let d = &ctx.d;
    let mut i = imp(DXM, N * ncoef(lmax), move |o: &mut [f32], st, k| {
        let r = unsafe {
            spharm_bench::dxm_eval_f32(lmax, d.dirs32.as_ptr(), N, o.as_mut_ptr(), st, k)
        };
        assert_eq!(
            r,
            0,
            "XMSHEvalDirection returned NULL at order {}",
            lmax + 1
        );
    });
    let view = i.out.take().unwrap();
    i.out = Some(Box::new(move || {
        let mut a = view();
        dxm_to_spharm(lmax, &mut a);
        a
    }));
    i
}

/// spharm_eval_*: one call per direction, each direction into its own row.
fn eval_one_row<T: P>(ctx: &Ctx, lmax: usize) -> Vec<Imp<'_>> {
    let n = ncoef(lmax);
    let len = N * n;
    let d = &ctx.d;
    let mut v = Vec::new();
    for native in [false, true] {
        if native && !ctx.native {
            continue;
        }
        let col = if native { "C native" } else { "spharm C" };
        v.push(imp(col, len, move |o: &mut [T], st, k| {
            ok(
                unsafe {
                    T::c_eval(
                        native,
                        lmax as u32,
                        T::dirs(d).as_ptr(),
                        o.as_mut_ptr(),
                        st,
                        k,
                    )
                },
                col,
            )
        }));
    }
    // A real (not inlined) call per direction, as through the C ABI.
    #[inline(never)]
    fn rust_eval<T: spharm::Real>(lmax: usize, d: [T; 3], out: &mut [T]) -> bool {
        spharm::eval(lmax, d, out).is_ok()
    }
    v.push(imp("spharm Rust", len, move |o: &mut [T], st, k| {
        each_set(T::aos(d), N, st, k, |dirs| {
            for (dd, row) in dirs.iter().zip(o.chunks_exact_mut(n)) {
                assert!(rust_eval(lmax, *dd, row));
            }
        });
    }));
    if let Some(sc) = ctx.sc::<T>(lmax) {
        v.push(imp("sphericart", len, move |o: &mut [T], st, k| unsafe {
            T::sc_sample(sc, T::dirs(d).as_ptr(), N, o.as_mut_ptr(), st, k)
        }));
    }
    if let Some(point) = T::sphrs(ctx, lmax) {
        v.push(imp("sphrs", len, move |o: &mut [T], st, k| {
            each_set(T::aos(d), N, st, k, |dirs| {
                for (dd, row) in dirs.iter().zip(o.chunks_exact_mut(n)) {
                    point(*dd, row);
                }
            });
        }));
    }
    v
}

/// spharm_irradiance_batch_*: per normal, against spharm's own basis batch per direction
/// (same lmax and precision), sphericart's basis plus a C dot product with the
/// Lambert-weighted coefficients, and sphericart's basis alone.
fn irradiance_row<T: P>(ctx: &Ctx, lmax: usize) -> Vec<Imp<'_>> {
    let n = ncoef(lmax);
    let d = &ctx.d;
    let light = &T::light(d)[..n];
    let mut v = Vec::new();
    for native in [false, true] {
        if native && !ctx.native {
            continue;
        }
        let col = if native { "C native" } else { "spharm C" };
        v.push(imp(col, N, move |o: &mut [T], st, k| {
            ok(
                unsafe {
                    T::c_irr(
                        native,
                        lmax as u32,
                        light.as_ptr(),
                        T::dirs(d).as_ptr(),
                        o.as_mut_ptr(),
                        st,
                        k,
                    )
                },
                col,
            )
        }));
    }
    v.push(imp("spharm Rust", N, move |o: &mut [T], st, k| {
        each_set(T::aos(d), N, st, k, |dirs| {
            spharm::irradiance::eval_batch(lmax, light, dirs, &mut *o).unwrap()
        });
    }));
    let mut basis = eval_batch_row::<T>(ctx, lmax).into_iter().next().unwrap();
    basis.col = "spharm eval_batch";
    basis.out = None;
    v.push(basis);
    if let Some(sc) = ctx.sc::<T>(lmax) {
        let w: Vec<T> = (0..n)
            .map(|k| T::from_f64(lambert(k.isqrt()) * light[k].into()))
            .collect();
        let mut y = vec![T::default(); N * n];
        v.push(imp(
            "sphericart + dot",
            N,
            move |o: &mut [T], st, k| unsafe {
                T::sc_irradiance(
                    sc,
                    w.as_ptr(),
                    T::dirs(d).as_ptr(),
                    N,
                    y.as_mut_ptr(),
                    o.as_mut_ptr(),
                    st,
                    k,
                )
            },
        ));
        let mut y2 = vec![T::default(); N * n];
        v.push(Imp {
            col: "sphericart basis",
            job: Box::new(move |st, k| unsafe {
                T::sc_array(sc, T::dirs(d).as_ptr(), N, y2.as_mut_ptr(), st, k)
            }),
            out: None,
        });
    }
    v
}

fn sc_l2_batch<'a>(ctx: &'a Ctx, v: &mut Vec<Imp<'a>>) {
    if let Some(sc) = ctx.sc::<f32>(2) {
        let d = &ctx.d;
        v.push(imp(
            "sphericart",
            9 * N,
            move |o: &mut [f32], st, k| unsafe {
                f32::sc_array(sc, d.dirs32.as_ptr(), N, o.as_mut_ptr(), st, k)
            },
        ));
    }
}

macro_rules! c_cols {
    ($ctx:expr, $v:expr, $len:expr, $c:ident, $nat:ident, |$o:ident, $st:ident, $k:ident| ($($arg:expr),*)) => {
        for native in [false, true] {
            if native && !$ctx.native {
                continue;
            }
            let col = if native { "C native" } else { "spharm C" };
            $v.push(imp(col, $len, move |$o: &mut [f32], $st, $k| {
                ok(unsafe { if native { c::$nat($($arg),*) } else { c::$c($($arg),*) } }, col)
            }));
        }
    };
}

fn l2_batch_row(ctx: &Ctx, _: usize) -> Vec<Imp<'_>> {
    let d = &ctx.d;
    let mut v = Vec::new();
    c_cols!(
        ctx,
        v,
        9 * N,
        bench_c_eval_l2_batch_f32,
        bench_native_eval_l2_batch_f32,
        |o, st, k| (d.dirs32.as_ptr(), N, o.as_mut_ptr(), st, k)
    );
    v.push(imp("spharm Rust", 9 * N, move |o: &mut [f32], st, k| {
        each_set(&d.aos32, N, st, k, |dirs| {
            spharm::basis::eval_l2_batch(dirs, &mut *o).unwrap()
        });
    }));
    sc_l2_batch(ctx, &mut v);
    v
}

/// The SoA rows' planes, transposed to rows of 9 for the comparison.
fn planes_to_rows(p: Vec<f64>) -> Vec<f64> {
    let mut r = vec![0.0; 9 * N];
    for i in 0..N {
        for k in 0..9 {
            r[9 * i + k] = p[k * N + i];
        }
    }
    r
}

fn l2_soa_row(ctx: &Ctx, _: usize) -> Vec<Imp<'_>> {
    let d = &ctx.d;
    let mut v = Vec::new();
    c_cols!(
        ctx,
        v,
        9 * N,
        bench_c_eval_l2_soa_f32,
        bench_native_eval_l2_soa_f32,
        |o, st, k| (d.soa32.as_ptr(), N, o.as_mut_ptr(), st, k)
    );
    v.push(imp("spharm Rust", 9 * N, move |o: &mut [f32], st, k| {
        each_set(&d.soa32, 3 * N, st, k, |p| {
            spharm::basis::eval_l2_soa(&p[..N], &p[N..2 * N], &p[2 * N..], &mut *o).unwrap()
        });
    }));
    for i in &mut v {
        let view = i.out.take().unwrap();
        i.out = Some(Box::new(move || planes_to_rows(view())));
    }
    sc_l2_batch(ctx, &mut v);
    v
}

fn l2_one_row(ctx: &Ctx, _: usize) -> Vec<Imp<'_>> {
    let d = &ctx.d;
    let mut v = Vec::new();
    c_cols!(
        ctx,
        v,
        9 * N,
        bench_c_eval_l2_f32,
        bench_native_eval_l2_f32,
        |o, st, k| (d.dirs32.as_ptr(), N, o.as_mut_ptr(), st, k)
    );
    #[inline(never)]
    fn rust_l2(d: [f32; 3], out: &mut [f32; 9]) {
        *out = spharm::eval_l2(d);
    }
    v.push(imp("spharm Rust", 9 * N, move |o: &mut [f32], st, k| {
        each_set(&d.aos32, N, st, k, |dirs| {
            for (dd, row) in dirs.iter().zip(o.as_chunks_mut::<9>().0) {
                rust_l2(*dd, row);
            }
        });
    }));
    if let Some(sc) = ctx.sc::<f32>(2) {
        v.push(imp(
            "sphericart",
            9 * N,
            move |o: &mut [f32], st, k| unsafe {
                f32::sc_sample(sc, d.dirs32.as_ptr(), N, o.as_mut_ptr(), st, k)
            },
        ));
    }
    v
}

fn rgb_row(ctx: &Ctx, _: usize) -> Vec<Imp<'_>> {
    let d = &ctx.d;
    let mut v = Vec::new();
    c_cols!(
        ctx,
        v,
        3 * N,
        bench_c_irradiance_l2_rgb_batch_f32,
        bench_native_irradiance_l2_rgb_batch_f32,
        |o, st, k| (
            d.rgb32.as_ptr(),
            d.dirs32.as_ptr(),
            N,
            o.as_mut_ptr(),
            st,
            k
        )
    );
    v.push(imp("spharm Rust", 3 * N, move |o: &mut [f32], st, k| {
        each_set(&d.aos32, N, st, k, |dirs| {
            spharm::irradiance::l2_rgb_batch(&d.rgb32, dirs, &mut *o).unwrap()
        });
    }));
    v.push(imp(
        "C R&H loop",
        3 * N,
        move |o: &mut [f32], st, k| unsafe {
            c::bench_rh_rgb_f32(
                d.rgb32.as_ptr(),
                d.dirs32.as_ptr(),
                N,
                o.as_mut_ptr(),
                st,
                k,
            )
        },
    ));
    v
}

// ------------------------------------------------------------------------------------------
// Agreement
// ------------------------------------------------------------------------------------------

fn basis_err(lmax: usize, a: &[f64], r: &[f64], cs: bool) -> f64 {
    let n = ncoef(lmax);
    let mut worst = 0.0f64;
    for (ra, rr) in a.chunks_exact(n).zip(r.chunks_exact(n)) {
        for k in 0..n {
            let l = k.isqrt();
            let m = k as i64 - (l * l + l) as i64;
            let s = if cs && m.rem_euclid(2) == 1 {
                -1.0
            } else {
                1.0
            };
            let e = (s * ra[k] - rr[k]).abs() / ((2 * l + 1) as f64 / (4.0 * PI)).sqrt();
            worst = worst.max(if e.is_nan() { f64::INFINITY } else { e });
        }
    }
    worst
}

fn rel_err(a: &[f64], r: &[f64]) -> f64 {
    let scale = r.iter().fold(0.0f64, |m, &v| m.max(v.abs())).max(1e-300);
    a.iter().zip(r).fold(0.0f64, |m, (&x, &y)| {
        let e = (x - y).abs() / scale;
        m.max(if e.is_nan() { f64::INFINITY } else { e })
    })
}

/// Non-finite outputs: how many, and the lowest band they are in.
fn nonfinite(lmax: usize, a: &[f64]) -> Option<String> {
    let n = ncoef(lmax);
    let bad: Vec<usize> = (0..a.len()).filter(|&i| !a[i].is_finite()).collect();
    let lmin = bad.iter().map(|&i| (i % n).isqrt()).min()?;
    Some(format!(
        "{} of {} values non-finite, bands >= {lmin}",
        bad.len(),
        a.len()
    ))
}

// ------------------------------------------------------------------------------------------
// Goals
// ------------------------------------------------------------------------------------------

/// A goal: ratio = time(a) / time(b) at each band limit, compared with a target.
struct Goal {
    what: &'static str,
    a: (&'static str, &'static str),
    b: (&'static str, &'static str),
    /// `true`: ratio >= target; `false`: ratio <= target.
    at_least: bool,
    /// (lmax, target).
    targets: &'static [(usize, f64)],
}

const fn every(t: f64) -> [(usize, f64); 6] {
    [(1, t), (2, t), (4, t), (8, t), (16, t), (32, t)]
}
const SC: &str = "sphericart";
const SP: &str = "spharm C";
const DXM: &str = "DirectXMath";

const GOALS: &[Goal] = &[
    Goal {
        what: "spharm_eval_batch_f32: sphericart compute_array_f / spharm",
        a: ("spharm_eval_batch_f32", SC),
        b: ("spharm_eval_batch_f32", SP),
        at_least: true,
        targets: &[(1, 4.0), (2, 5.0), (4, 5.0), (8, 5.0), (16, 3.0), (32, 3.0)],
    },
    Goal {
        what: "spharm_eval_batch_f32: DirectXMath XMSHEvalDirection / spharm",
        a: ("spharm_eval_batch_f32", DXM),
        b: ("spharm_eval_batch_f32", SP),
        at_least: true,
        targets: &[(1, 2.0), (2, 2.0), (3, 2.0), (4, 2.0), (5, 2.0)],
    },
    Goal {
        what: "spharm_eval_batch_f64: sphericart compute_array / spharm",
        a: ("spharm_eval_batch_f64", SC),
        b: ("spharm_eval_batch_f64", SP),
        at_least: true,
        targets: &[(1, 3.0), (2, 3.0), (4, 3.0), (8, 3.0), (16, 2.5), (32, 2.5)],
    },
    Goal {
        what: "spharm_eval_f32 one call: sphericart compute_sample_f / spharm",
        a: ("spharm_eval_f32", SC),
        b: ("spharm_eval_f32", SP),
        at_least: true,
        targets: &every(1.5),
    },
    Goal {
        what: "spharm_eval_f64 one call: sphericart compute_sample / spharm",
        a: ("spharm_eval_f64", SC),
        b: ("spharm_eval_f64", SP),
        at_least: true,
        targets: &every(1.5),
    },
    Goal {
        what: "spharm_eval_batch_f32 per direction / irradiance_batch_f32 per normal",
        a: ("spharm_irradiance_batch_f32", "spharm eval_batch"),
        b: ("spharm_irradiance_batch_f32", SP),
        at_least: true,
        targets: &every(1.0),
    },
    Goal {
        what: "spharm_eval_batch_f64 per direction / irradiance_batch_f64 per normal",
        a: ("spharm_irradiance_batch_f64", "spharm eval_batch"),
        b: ("spharm_irradiance_batch_f64", SP),
        at_least: true,
        targets: &every(1.0),
    },
    Goal {
        what: "spharm_irradiance_batch_f64 / _f32",
        a: ("spharm_irradiance_batch_f64", SP),
        b: ("spharm_irradiance_batch_f32", SP),
        at_least: true,
        targets: &every(1.0),
    },
    Goal {
        what: "spharm_eval_l2_batch_f32: sphericart compute_array_f / spharm",
        a: ("spharm_eval_l2_batch_f32", SC),
        b: ("spharm_eval_l2_batch_f32", SP),
        at_least: true,
        targets: &[(2, 7.0)],
    },
    Goal {
        what: "spharm_eval_l2_soa_f32: sphericart compute_array_f / spharm",
        a: ("spharm_eval_l2_soa_f32", SC),
        b: ("spharm_eval_l2_soa_f32", SP),
        at_least: true,
        targets: &[(2, 8.0)],
    },
    Goal {
        what: "spharm_eval_l2_f32 one call: sphericart compute_sample_f / spharm",
        a: ("spharm_eval_l2_f32", SC),
        b: ("spharm_eval_l2_f32", SP),
        at_least: true,
        targets: &[(2, 3.0)],
    },
    Goal {
        what: "spharm_irradiance_l2_rgb_batch_f32: C R&H loop / spharm",
        a: ("spharm_irradiance_l2_rgb_batch_f32", "C R&H loop"),
        b: ("spharm_irradiance_l2_rgb_batch_f32", SP),
        at_least: true,
        targets: &[(2, 7.0)],
    },
    Goal {
        what: "spharm_eval_batch_f32 / store floor (at most)",
        a: ("spharm_eval_batch_f32", SP),
        b: ("spharm_eval_batch_f32", "store floor"),
        at_least: false,
        targets: &[(2, 2.5)],
    },
];

// ------------------------------------------------------------------------------------------
// Results and report
// ------------------------------------------------------------------------------------------

struct RowResult {
    name: &'static str,
    group: Group,
    lmax: usize,
    cols: Vec<&'static str>,
    stats: Vec<Stat>,
    /// Per column: the agreement error, or None (nothing compared).
    errs: Vec<Option<f64>>,
    tol: f64,
    notes: Vec<String>,
}

impl RowResult {
    fn label(&self) -> String {
        format!("{} lmax {}", self.name, self.lmax)
    }
    fn get(&self, col: &str) -> Option<f64> {
        self.cols
            .iter()
            .position(|&c| c == col)
            .map(|i| self.stats[i].median)
    }
}

fn find<'a>(rows: &'a [RowResult], name: &str, lmax: usize) -> Option<&'a RowResult> {
    rows.iter().find(|r| r.name == name && r.lmax == lmax)
}

fn fmt_ns(v: f64) -> String {
    if v < 10.0 {
        format!("{v:.2}")
    } else if v < 100.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.0}")
    }
}

fn fmt_ratio(r: f64) -> String {
    if r < 10.0 {
        format!("{r:.2}x")
    } else {
        format!("{r:.0}x")
    }
}

fn print_group(s: &mut String, rows: &[RowResult], group: Group) {
    let rs: Vec<&RowResult> = rows.iter().filter(|r| r.group == group).collect();
    if rs.is_empty() {
        return;
    }
    let mut cols: Vec<&str> = Vec::new();
    for r in &rs {
        for c in &r.cols {
            if !cols.contains(c) {
                cols.push(c);
            }
        }
    }
    let floor = cols.contains(&"store floor");
    let w0 = rs.iter().map(|r| r.label().len()).max().unwrap_or(10);
    let wc: Vec<usize> = cols.iter().map(|c| c.len().max(15)).collect();
    let mut line = format!("{:<w0$}", "row");
    for (c, w) in cols.iter().zip(&wc) {
        let _ = write!(line, "  {c:>w$}");
    }
    if floor {
        line += "  spharm/floor";
    }
    let _ = writeln!(s, "{line}");
    let _ = writeln!(s, "{}", "-".repeat(line.len()));
    for r in rs {
        let sp = r.get(SP);
        let mut line = format!("{:<w0$}", r.label());
        for (c, w) in cols.iter().zip(&wc) {
            let cell = match r.cols.iter().position(|x| x == c) {
                None => "-".to_string(),
                Some(i) => {
                    let v = r.stats[i].median;
                    let bad = r.errs[i].is_some_and(|e| e.is_nan() || e > r.tol);
                    let mut t = fmt_ns(v);
                    if *c != SP
                        && let Some(sp) = sp
                    {
                        t += &format!(" ({})", fmt_ratio(v / sp));
                    }
                    if bad {
                        t += "!";
                    }
                    t
                }
            };
            let _ = write!(line, "  {cell:>w$}");
        }
        if floor {
            let f = match (sp, r.get("store floor")) {
                (Some(a), Some(b)) => fmt_ratio(a / b),
                _ => "-".into(),
            };
            let _ = write!(line, "  {f:>13}");
        }
        let _ = writeln!(s, "{line}");
    }
}

fn write_csv(path: &str, rows: &[RowResult]) -> std::io::Result<()> {
    let mut s = String::from(
        "row,function,lmax,impl,median_ns_per_dir,p25_ns,p75_ns,samples,calls_per_sample,ratio_impl_over_spharm_c,agreement_err\n",
    );
    for r in rows {
        let sp = r.get(SP);
        for (i, st) in r.stats.iter().enumerate() {
            let _ = writeln!(
                s,
                "\"{}\",{},{},{},{:.4},{:.4},{:.4},{},{},{},{}",
                r.label(),
                r.name,
                r.lmax,
                r.cols[i],
                st.median,
                st.p25,
                st.p75,
                st.n,
                st.calls,
                sp.map(|v| format!("{:.4}", st.median / v))
                    .unwrap_or_default(),
                r.errs[i].map(|e| format!("{e:.3e}")).unwrap_or_default(),
            );
        }
    }
    if let Some(dir) = std::path::Path::new(path).parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(path, s)
}

/// The goal table; returns (met, total) over the cells that could be evaluated.
fn print_goals(s: &mut String, rows: &[RowResult]) -> (usize, usize) {
    let (mut met, mut total) = (0, 0);
    let w0 = GOALS.iter().map(|g| g.what.len()).max().unwrap();
    // Every band limit some goal has a target at.
    let mut lmaxes: Vec<usize> = GOALS
        .iter()
        .flat_map(|g| g.targets.iter().map(|t| t.0))
        .collect();
    lmaxes.sort();
    lmaxes.dedup();
    let mut head = format!("{:<w0$}", "goal (ratio: measured vs target)");
    for l in &lmaxes {
        let _ = write!(head, "  {:>15}", format!("lmax {l}"));
    }
    let _ = writeln!(s, "{head}\n{}", "-".repeat(head.len()));
    for g in GOALS {
        let mut line = format!("{:<w0$}", g.what);
        for &l in &lmaxes {
            let cell = match g.targets.iter().find(|t| t.0 == l) {
                None => String::new(),
                Some(&(_, t)) => {
                    let a = find(rows, g.a.0, l).and_then(|r| r.get(g.a.1));
                    let b = find(rows, g.b.0, l).and_then(|r| r.get(g.b.1));
                    match (a, b) {
                        (Some(a), Some(b)) => {
                            let r = a / b;
                            let ok = if g.at_least { r >= t } else { r <= t };
                            total += 1;
                            met += ok as usize;
                            format!(
                                "{:.2}{}{} {}",
                                r,
                                if g.at_least { ">=" } else { "<=" },
                                t,
                                if ok { "ok" } else { "NO" }
                            )
                        }
                        _ => "n/a".into(),
                    }
                }
            };
            let _ = write!(line, "  {cell:>15}");
        }
        let _ = writeln!(s, "{line}");
    }
    (met, total)
}

/// "Cost rises with lmax": spharm C's ns per direction non-decreasing over the band limits.
fn rises(rows: &[RowResult], name: &str) -> Option<(String, bool)> {
    let v: Vec<(usize, f64)> = LMAXES
        .iter()
        .filter_map(|&l| find(rows, name, l).and_then(|r| r.get(SP)).map(|t| (l, t)))
        .collect();
    if v.len() < 2 {
        return None;
    }
    let chain = v
        .iter()
        .map(|(l, t)| format!("{} ({l})", fmt_ns(*t)))
        .collect::<Vec<_>>()
        .join(" <= ");
    let bad: Vec<String> = v
        .windows(2)
        .filter(|w| w[1].1 < w[0].1)
        .map(|w| format!("l={}", w[1].0))
        .collect();
    let ok = bad.is_empty();
    Some((
        format!(
            "cost rises with lmax, {name}: {chain}: {}",
            if ok {
                "ok".to_string()
            } else {
                format!("VIOLATED at {}", bad.join(", "))
            }
        ),
        ok,
    ))
}

// ------------------------------------------------------------------------------------------
// The native variant
// ------------------------------------------------------------------------------------------

#[link(name = "dl")]
unsafe extern "C" {
    fn dlopen(filename: *const c_char, flag: c_int) -> *mut c_void;
    fn dlsym(handle: *mut c_void, symbol: *const c_char) -> *mut c_void;
    fn dlerror() -> *const c_char;
}

/// Loads a libspharm.so (RTLD_LOCAL: its symbols never replace the static ones) into the
/// table the `bench_native_*` loops call through.
fn load_native(path: &str) -> Result<(), String> {
    let cpath = CString::new(path).map_err(|e| e.to_string())?;
    let h = unsafe { dlopen(cpath.as_ptr(), 2) };
    if h.is_null() {
        let e = unsafe { CStr::from_ptr(dlerror()) };
        return Err(format!("dlopen {path}: {}", e.to_string_lossy()));
    }
    let sym = |name: &str| -> Result<*mut c_void, String> {
        let cn = CString::new(name).unwrap();
        let p = unsafe { dlsym(h, cn.as_ptr()) };
        if p.is_null() {
            Err(format!("{path}: no symbol {name}"))
        } else {
            Ok(p)
        }
    };
    macro_rules! fill {
        ($($field:ident),*) => {
            // SAFETY: each symbol is the spharm export of that name, whose C signature is the
            // field's type (include/spharm.h), a non-null function pointer: Option<fn> has the
            // pointer's layout. The table is written before any loop runs.
            unsafe {
                let t = &raw mut c::bench_native;
                $(
                    let p = sym(concat!("spharm_", stringify!($field)))?;
                    (*t).$field = std::mem::transmute_copy(&p);
                )*
            }
        };
    }
    fill!(
        eval_f32,
        eval_f64,
        eval_batch_f32,
        eval_batch_f64,
        irradiance_batch_f32,
        irradiance_batch_f64,
        eval_l2_f32,
        eval_l2_batch_f32,
        eval_l2_soa_f32,
        irradiance_l2_rgb_batch_f32
    );
    Ok(())
}

// ------------------------------------------------------------------------------------------

fn main() {
    let mut quick = false;
    let mut samples: Option<usize> = None;
    let mut sample_ms: Option<f64> = None;
    let mut cpu: Option<usize> = None;
    let mut native_lib: Option<String> = None;
    let mut csv = concat!(env!("CARGO_MANIFEST_DIR"), "/../target/bench/results.csv").to_string();
    let mut only: Vec<String> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = |what: &str| args.next().unwrap_or_else(|| panic!("{a} needs {what}"));
        match a.as_str() {
            "--quick" => quick = true,
            "--samples" => samples = Some(val("N").parse().expect("--samples N")),
            "--sample-ms" => sample_ms = Some(val("MS").parse().expect("--sample-ms MS")),
            "--cpu" => cpu = Some(val("N").parse().expect("--cpu N")),
            "--native-lib" => native_lib = Some(val("PATH")),
            "--csv" => csv = val("PATH"),
            "--only" => only.push(val("TEXT")),
            "-h" | "--help" => {
                println!(
                    "spharm-bench [--quick] [--samples N] [--sample-ms MS] [--cpu N] \
                     [--native-lib PATH] [--csv PATH] [--only TEXT]..."
                );
                return;
            }
            other => panic!("unknown argument {other} (see --help)"),
        }
    }
    let cfg = Sampling {
        samples: samples.unwrap_or(if quick { 1 } else { 15 }),
        sample_ns: sample_ms.unwrap_or(if quick { 0.0 } else { 8.0 }) * 1e6,
    };
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(0);
    let pinned = spharm_bench::pin(cpu);
    let native = match native_lib.as_deref().map(load_native) {
        Some(Err(e)) => {
            eprintln!("native variant unavailable: {e}");
            false
        }
        Some(Ok(())) => true,
        None => false,
    };

    let selected = |name: &str, lmax: usize| {
        let label = format!("{name} lmax {lmax}");
        only.is_empty() || only.iter().any(|o| label.contains(o.as_str()))
    };
    let used = |p: &str| {
        let mut ls: Vec<usize> = ROWS
            .iter()
            .filter(|r| r.name.ends_with(p) || r.group == Group::L2)
            .flat_map(|r| r.lmaxes.iter().map(move |&l| (r.name, l)))
            .filter(|&(n, l)| selected(n, l))
            .map(|(_, l)| l)
            .collect();
        ls.sort();
        ls.dedup();
        ls
    };
    let (l32, l64) = (used("f32"), used("f64"));
    let ctx = Ctx {
        d: make_data(),
        native,
        sc32: l32
            .iter()
            .filter_map(|&l| Sc::new(l, false).map(|c| (l, c)))
            .collect(),
        sc64: l64
            .iter()
            .filter_map(|&l| Sc::new(l, true).map(|c| (l, c)))
            .collect(),
        sphrs32: l32
            .iter()
            .filter(|&&l| l <= sphrs_shim::MAX_DEGREE)
            .map(|&l| (l, Sphrs32::new(l)))
            .collect(),
        sphrs64: l64
            .iter()
            .filter(|&&l| l <= sphrs_shim::MAX_DEGREE)
            .map(|&l| (l, Sphrs64::new(l)))
            .collect(),
    };
    let threads: Vec<i32> = ctx
        .sc32
        .iter()
        .chain(&ctx.sc64)
        .map(|s| s.1.threads())
        .collect();

    println!("spharm benchmark: {N} random unit directions per call, cycled over {SETS} sets");
    println!(
        "  spharm C: include/spharm.h, libspharm.a (default build, run-time AVX2 dispatch), called from c/loops.c (cc -O2){}",
        if native {
            format!(
                "; C native: {} (dlopen)",
                native_lib.as_deref().unwrap_or("")
            )
        } else {
            String::new()
        }
    );
    println!(
        "  peers: sphericart 2.0.4 C API (PyPI wheel{}), sphrs 0.2.2 (crates.io), plain C loops (cc -O2)",
        if !spharm_bench::have_sphericart() {
            ": NOT AVAILABLE, run bench/fetch-peers.sh".to_string()
        } else {
            format!(
                ", OpenMP threads {:?}",
                threads.iter().max().copied().unwrap_or(0)
            )
        }
    );
    println!(
        "  peer: DirectXMath XMSHEvalDirection (float, lmax 1..5), one call per direction from c/dxm.cpp (c++ -O2){}",
        match spharm_bench::directxmath_dir() {
            Some(dir) => format!(", source tree {dir}"),
            None => ": NOT AVAILABLE (set DIRECTXMATH_DIR or put its tree in target/peers/DirectXMath, see bench/fetch-peers.sh)".into(),
        }
    );
    if threads.iter().any(|&t| t != 1) {
        println!(
            "  WARNING: sphericart uses more than one thread (set OMP_NUM_THREADS=1): thread CPU time undercounts it"
        );
    }
    println!(
        "  timing: {}; thread CPU time (CLOCK_THREAD_CPUTIME_ID); {} samples of >= {:.0} ms per implementation, interleaved across all; medians{}",
        match &pinned {
            Ok(c) => format!("pinned to CPU {c}"),
            Err(e) => format!("NOT pinned ({e})"),
        },
        cfg.samples,
        cfg.sample_ns / 1e6,
        if quick {
            " (--quick: smoke run, timings meaningless)"
        } else {
            ""
        }
    );
    println!(
        "  machine: {}, {} CPUs, load average {} (shared: same-run ratios are the figures to trust)",
        spharm_bench::cpu_model(),
        cores,
        spharm_bench::loadavg()
    );
    println!("Rows:");
    for r in ROWS {
        println!("  {:<36} {}", r.name, r.what);
    }
    println!();

    // Rows, their implementations and the agreement of each with the row's reference.
    struct Built<'a> {
        spec: &'static RowSpec,
        lmax: usize,
        imps: Vec<Imp<'a>>,
        errs: Vec<Option<f64>>,
        notes: Vec<String>,
    }
    let mut built: Vec<Built<'_>> = Vec::new();
    let mut agree_lines = Vec::new();
    let (mut n_checks, mut n_agree) = (0usize, 0usize);
    for spec in ROWS {
        for &lmax in spec.lmaxes {
            if !selected(spec.name, lmax) {
                continue;
            }
            let mut imps = (spec.make)(&ctx, lmax);
            let reference = (spec.reference)(&ctx, lmax);
            let mut errs = Vec::new();
            let mut notes = Vec::new();
            let mut line = format!("  {:<42}", format!("{} lmax {lmax}", spec.name));
            for i in &mut imps {
                let Some(view) = &i.out else {
                    errs.push(None);
                    continue;
                };
                (i.job)(0, 1);
                let got = view();
                let e = match spec.measure {
                    Measure::Basis => basis_err(lmax, &got, &reference, false),
                    Measure::Relative => rel_err(&got, &reference),
                };
                n_checks += 1;
                let good = e <= spec.tol;
                n_agree += good as usize;
                let _ = write!(
                    line,
                    "  {}: {e:.1e}{}",
                    i.col,
                    if good { "" } else { " DISAGREE" }
                );
                if !good && spec.measure == Measure::Basis {
                    let cs = basis_err(lmax, &got, &reference, true);
                    if cs <= spec.tol {
                        notes.push(format!(
                            "{}: agrees with the Condon-Shortley phase applied",
                            i.col
                        ));
                    }
                    if let Some(nf) = nonfinite(lmax, &got) {
                        notes.push(format!("{}: {nf}", i.col));
                    }
                }
                errs.push(Some(e));
            }
            for n in &notes {
                let _ = write!(line, "\n      {n}");
            }
            agree_lines.push(line);
            built.push(Built {
                spec,
                lmax,
                imps,
                errs,
                notes,
            });
        }
    }
    println!(
        "Agreement with spharm's f64 result at the same inputs (basis: max |a - ref| / sqrt((2l+1)/(4 pi)); \
         irradiance: relative to max |E|); ! in the tables marks a column that disagrees:"
    );
    for l in &agree_lines {
        println!("{l}");
    }
    println!();

    // Timing: every implementation of every row, interleaved.
    let mut jobs: Vec<Vec<Job<'_>>> = Vec::new();
    let mut meta = Vec::new();
    for b in built {
        let cols: Vec<&'static str> = b.imps.iter().map(|i| i.col).collect();
        jobs.push(b.imps.into_iter().map(|i| i.job).collect());
        meta.push((b.spec, b.lmax, cols, b.errs, b.notes));
    }
    let n_jobs: usize = jobs.iter().map(|g| g.len()).sum();
    eprintln!("timing {} rows, {n_jobs} implementations ...", jobs.len());
    let t0 = std::time::Instant::now();
    let units = vec![N as f64; jobs.len()];
    let stats = spharm_bench::measure(cfg, &mut jobs, &units, |s, n| {
        eprintln!(
            "  sample {}/{n} ({:.0} s)",
            s + 1,
            t0.elapsed().as_secs_f64()
        )
    });
    drop(jobs);
    let rows: Vec<RowResult> = meta
        .into_iter()
        .zip(stats)
        .map(|((spec, lmax, cols, errs, notes), stats)| RowResult {
            name: spec.name,
            group: spec.group,
            lmax,
            cols,
            stats,
            errs,
            tol: spec.tol,
            notes,
        })
        .collect();

    let mut s = String::new();
    let _ = writeln!(
        s,
        "Hot timings (median ns per direction, per normal for irradiance; in brackets: that column / spharm C, above 1: spharm faster):"
    );
    for (g, title) in [
        (Group::Batch, "Basis, batch of 1024 (normalizing)"),
        (
            Group::OneCall,
            "Basis, one call per direction (normalizing)",
        ),
        (
            Group::Irradiance,
            "Irradiance at 1024 normals (spharm eval_batch: the basis batch of the same directions)",
        ),
        (Group::L2, "l <= 2 fast paths, unit input"),
    ] {
        if rows.iter().any(|r| r.group == g) {
            let _ = writeln!(s, "\n{title}:");
            print_group(&mut s, &rows, g);
        }
    }
    let notes: Vec<String> = rows
        .iter()
        .flat_map(|r| r.notes.iter().map(move |n| format!("  {}: {n}", r.label())))
        .collect();
    if !notes.is_empty() {
        let _ = writeln!(s, "\nNotes:");
        for n in notes {
            let _ = writeln!(s, "{n}");
        }
    }
    let _ = writeln!(
        s,
        "\nSummary (spharm C, default build; targets from bench/README.md):"
    );
    let (mut met, mut total) = print_goals(&mut s, &rows);
    for name in ["spharm_eval_batch_f32", "spharm_eval_batch_f64"] {
        if let Some((line, ok)) = rises(&rows, name) {
            let _ = writeln!(s, "{line}");
            total += 1;
            met += ok as usize;
        }
    }
    for name in [
        "spharm_eval_f32",
        "spharm_eval_f64",
        "spharm_irradiance_batch_f32",
        "spharm_irradiance_batch_f64",
    ] {
        if let Some((line, _)) = rises(&rows, name) {
            let _ = writeln!(s, "{line} (report)");
        }
    }
    print!("{s}");
    println!();
    println!("Load average at the end: {}", spharm_bench::loadavg());
    println!("Goals met by the spharm C ABI (default build): {met} of {total}");
    println!("Agreement checks: {n_agree} of {n_checks} agree");
    match write_csv(&csv, &rows) {
        Ok(()) => println!("CSV: {csv}"),
        Err(e) => {
            eprintln!("writing {csv}: {e}");
            std::process::exit(1);
        }
    }
}
