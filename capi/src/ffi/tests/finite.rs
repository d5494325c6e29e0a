//! Finite in, finite out: every export that takes a floating-point input, with huge finite
//! values (the type's MAX, -MAX, MAX/2 with alternating signs, MAX next to the smallest
//! subnormal, one MAX among moderate values, and 2 sqrt(MAX), whose squares overflow) put
//! in each floating input in turn (buffers, scalars and callback returns), then in all of
//! them at once, at band limits 0, 1, 2, 8 and 32 (under Miri: two of the patterns, at band
//! limit 1). Each call must return SPHARM_OK with
//! every output finite, or an error with every buffer bit-for-bit unchanged (outputs start
//! as a sentinel NaN). Inputs are never written. The unit-input fast paths (`eval_l2*`,
//! `irradiance_l2_rgb*`, `pack_*`), documented as unchecked, are swept with unit
//! directions: their huge coefficients must still give finite values or an error.
//! `cargo test -p spharm-capi finite -- --nocapture` prints the counts.

use super::super::accumulate::*;
use super::super::truncation::*;
use super::formats::FormatsFfi;
use super::reconstruct::Reconstruct;
use super::*;
use core::cell::Cell;
use std::boxed::Box;
use std::collections::BTreeMap;

/// An argument's element type.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Kind {
    /// The precision under test.
    T,
    F64,
    U32,
    I32,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Role {
    In,
    Out,
    InOut,
}

/// What an input holds, which decides the patterns it gets.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Use {
    /// Any finite value is valid: every pattern.
    Any,
    /// A direction read by an unchecked unit-input fast path: unit vectors only.
    Unit,
    /// Coefficients read by an unchecked fast path: the patterns scaled to at most MAX/64,
    /// the magnitude below which their docs promise finite results.
    Bounded,
    /// Not a floating input (integers, outputs).
    Fixed,
}

/// One argument passed by pointer (scalars are one-element inputs the call reads).
struct Buf {
    kind: Kind,
    role: Role,
    what: Use,
    init: Vec<f64>,
}

fn floating(k: Kind) -> bool {
    matches!(k, Kind::T | Kind::F64)
}

/// Moderate, finite, positive values (so every triple is a valid direction).
fn vals(n: usize, seed: usize) -> Vec<f64> {
    (0..n)
        .map(|k| 0.1 + 0.07 * ((k * 7 + seed * 3) % 11) as f64)
        .collect()
}

fn inp(n: usize, seed: usize) -> Buf {
    Buf {
        kind: Kind::T,
        role: Role::In,
        what: Use::Any,
        init: vals(n, seed),
    }
}

/// An input holding the given values.
fn given(init: Vec<f64>) -> Buf {
    Buf {
        kind: Kind::T,
        role: Role::In,
        what: Use::Any,
        init,
    }
}

/// A scalar input.
fn sc(v: f64) -> Buf {
    given(vec![v])
}

/// Coefficients for an unchecked fast path.
fn bounded(n: usize, seed: usize) -> Buf {
    Buf {
        what: Use::Bounded,
        ..inp(n, seed)
    }
}

/// Unit directions for an unchecked fast path (`n` triples).
fn unit(n: usize) -> Buf {
    let d = [0.6, 0.0, 0.8];
    Buf {
        kind: Kind::T,
        role: Role::In,
        what: Use::Unit,
        init: (0..3 * n).map(|i| d[i % 3]).collect(),
    }
}

fn out(n: usize) -> Buf {
    Buf {
        kind: Kind::T,
        role: Role::Out,
        what: Use::Fixed,
        init: vec![0.0; n],
    }
}

fn io(n: usize, seed: usize) -> Buf {
    Buf {
        kind: Kind::T,
        role: Role::InOut,
        what: Use::Any,
        init: vals(n, seed),
    }
}

impl Buf {
    fn kind(mut self, k: Kind) -> Buf {
        self.kind = k;
        if !floating(k) {
            self.what = Use::Fixed;
        }
        self
    }
}

type Call = Box<dyn Fn(&[*mut u8]) -> i32>;

/// An export (its name without the precision suffix), its arguments, and the call.
struct Case {
    name: &'static str,
    lmax: u32,
    bufs: Vec<Buf>,
    call: Call,
}

fn case(name: &'static str, lmax: u32, bufs: Vec<Buf>, call: Call) -> Case {
    Case {
        name,
        lmax,
        bufs,
        call,
    }
}

/// Aligned storage for one argument, with the sentinel in every output element.
struct Mem {
    words: Vec<u64>,
}

fn size<T: Ffi>(k: Kind) -> usize {
    match k {
        Kind::T => core::mem::size_of::<T>(),
        Kind::F64 => 8,
        Kind::U32 | Kind::I32 => 4,
    }
}

fn encode<T: Ffi>(b: &Buf, values: &[f64]) -> Mem {
    let bytes = values.len() * size::<T>(b.kind);
    let mut m = Mem {
        words: vec![0; bytes.div_ceil(8) + 1],
    };
    // SAFETY: u64 storage viewed as its bytes.
    let raw = unsafe {
        core::slice::from_raw_parts_mut(m.words.as_mut_ptr().cast::<u8>(), m.words.len() * 8)
    };
    let mut at = 0;
    for &x in values {
        let v: Vec<u8> = match (b.role, b.kind, size::<T>(b.kind)) {
            (Role::Out, Kind::T, 4) => f32::SENTINEL.to_ne_bytes().to_vec(),
            (Role::Out, Kind::T, _) | (Role::Out, Kind::F64, _) => {
                f64::SENTINEL.to_ne_bytes().to_vec()
            }
            (Role::Out, _, _) => 0xDEAD_BEEFu32.to_ne_bytes().to_vec(),
            (_, Kind::T, 4) => (x as f32).to_ne_bytes().to_vec(),
            (_, Kind::T, _) | (_, Kind::F64, _) => x.to_ne_bytes().to_vec(),
            (_, Kind::U32, _) => (x as u32).to_ne_bytes().to_vec(),
            (_, Kind::I32, _) => (x as i32).to_ne_bytes().to_vec(),
        };
        raw[at..at + v.len()].copy_from_slice(&v);
        at += v.len();
    }
    m
}

impl Mem {
    fn ptr(&mut self) -> *mut u8 {
        self.words.as_mut_ptr().cast()
    }
    /// The values as f64 (floating kinds only).
    fn floats<T: Ffi>(&self, b: &Buf) -> Vec<f64> {
        let n = b.init.len();
        (0..n)
            .map(|i| {
                let p = self.words.as_ptr().cast::<u8>();
                // SAFETY: i < n elements of the kind's size lie inside the storage.
                unsafe {
                    match size::<T>(b.kind) {
                        4 => f64::from(p.cast::<f32>().add(i).read()),
                        _ => p.cast::<f64>().add(i).read(),
                    }
                }
            })
            .collect()
    }
}

/// The largest finite value and the smallest positive subnormal of a buffer's type.
fn range<T: Ffi>(k: Kind) -> (f64, f64) {
    match (k, size::<T>(k)) {
        (Kind::T, 4) => (f64::from(f32::MAX), f64::from(f32::from_bits(1))),
        _ => (f64::MAX, f64::from_bits(1)),
    }
}

/// The huge patterns for an input of `n` values whose moderate values are `base`.
fn patterns<T: Ffi>(k: Kind, base: &[f64]) -> Vec<(&'static str, Vec<f64>)> {
    let (max, tiny) = range::<T>(k);
    let n = base.len();
    let alt = |a: f64, i: usize| if i.is_multiple_of(2) { a } else { -a };
    let mut v = vec![
        ("MAX", vec![max; n]),
        ("-MAX", vec![-max; n]),
        (
            "MAX/2 alternating",
            (0..n).map(|i| alt(max / 2.0, i)).collect(),
        ),
        (
            "MAX and tiny",
            (0..n)
                .map(|i| match i % 4 {
                    0 => max,
                    1 => tiny,
                    2 => -max,
                    _ => -tiny,
                })
                .collect(),
        ),
        (
            "2 sqrt(MAX) alternating",
            (0..n).map(|i| alt(2.0 * max.sqrt(), i)).collect(),
        ),
    ];
    if n > 1 {
        let mut one = base.to_vec();
        one[n - 1] = max;
        v.push(("one MAX", one));
    }
    // Below the thresholds of the bounds: these must give finite results or an error too.
    v.push((
        "MAX/16 alternating",
        (0..n).map(|i| alt(max / 16.0, i)).collect(),
    ));
    v.push((
        "MAX/256 alternating",
        (0..n).map(|i| alt(max / 256.0, i)).collect(),
    ));
    // Under Miri, which checks the memory contract (the same whatever the values), two
    // patterns are enough: one that most exports refuse and one that most accept.
    if cfg!(miri) {
        v.retain(|(name, _)| matches!(*name, "MAX and tiny" | "MAX/256 alternating"));
    }
    v
}

/// Unit-direction patterns for the fast paths' directions: axis-aligned and diagonal.
fn unit_patterns(n: usize) -> Vec<(&'static str, Vec<f64>)> {
    let s = 1.0 / 3.0f64.sqrt();
    [
        ("unit +x", [1.0, 0.0, 0.0]),
        ("unit -z", [0.0, 0.0, -1.0]),
        ("unit diagonal", [s, -s, s]),
    ]
    .into_iter()
    .map(|(name, d)| (name, (0..n).map(|i| d[i % 3]).collect()))
    .collect()
}

#[derive(Default)]
struct Counts {
    calls: usize,
    ok: usize,
    errors: BTreeMap<i32, usize>,
    /// Contract violations by export: how many, and the first.
    broken: BTreeMap<String, (usize, String)>,
    /// Seconds per case.
    time: BTreeMap<String, f64>,
}

/// A callback's values: the pattern of its input buffer, returned in turn.
struct Cycle {
    vals: *const u8,
    len: usize,
    next: Cell<usize>,
}

impl Cycle {
    fn new(p: *mut u8, len: usize) -> Cycle {
        Cycle {
            vals: p,
            len,
            next: Cell::new(0),
        }
    }
    fn ctx(&self) -> *mut c_void {
        (self as *const Cycle).cast_mut().cast()
    }
    unsafe fn take<T: Ffi>(ctx: *mut c_void) -> T {
        // SAFETY: ctx is a live Cycle over len values of T (the call below builds it).
        unsafe {
            let c = &*ctx.cast::<Cycle>();
            let i = c.next.get();
            c.next.set(i + 1);
            c.vals.cast::<T>().add(i % c.len).read()
        }
    }
}

unsafe extern "C" fn dir_cycle<T: Ffi>(_dir: *const T, ctx: *mut c_void) -> T {
    // SAFETY: as Cycle::take.
    unsafe { Cycle::take(ctx) }
}

unsafe extern "C" fn x_cycle<T: Ffi>(_x: T, ctx: *mut c_void) -> T {
    // SAFETY: as Cycle::take.
    unsafe { Cycle::take(ctx) }
}

/// One call with the given values in each buffer; checks the contract and counts it.
fn run_one<T: Ffi>(c: &Case, values: &[Vec<f64>], what: &str, counts: &mut Counts) {
    let mut mems: Vec<Mem> = c
        .bufs
        .iter()
        .zip(values)
        .map(|(b, v)| encode::<T>(b, v))
        .collect();
    let before: Vec<Vec<u64>> = mems.iter().map(|m| m.words.clone()).collect();
    let ptrs: Vec<*mut u8> = mems.iter_mut().map(|m| m.ptr()).collect();
    let st = (c.call)(&ptrs);
    counts.calls += 1;
    let ctx = format!(
        "{}_{} lmax {}, {what}",
        c.name,
        core::any::type_name::<T>(),
        c.lmax
    );
    let mut broken = None;
    for (k, (b, m)) in c.bufs.iter().zip(&mems).enumerate() {
        if b.role == Role::In || st != SPHARM_OK {
            if m.words != before[k] {
                broken = Some(format!(
                    "{ctx}: buffer {k} ({:?}) written (status {st}, {})",
                    b.role,
                    msg(st)
                ));
            }
        } else if floating(b.kind) {
            let v = m.floats::<T>(b);
            if !v.iter().all(|x| x.is_finite()) {
                broken = Some(format!(
                    "{ctx}: SPHARM_OK with a non-finite output in buffer {k}: {:?}",
                    &v[..v.len().min(6)]
                ));
            }
        }
    }
    if st == SPHARM_ERR_PANIC {
        broken = Some(format!("{ctx}: panic"));
    }
    if let Some(b) = broken {
        let key = format!("{}_{}", c.name, core::any::type_name::<T>());
        let e = counts.broken.entry(key).or_insert((0, b));
        e.0 += 1;
    }
    if st == SPHARM_OK {
        counts.ok += 1;
    } else {
        *counts.errors.entry(st).or_default() += 1;
    }
}

/// The moderate call (which must succeed), then each pattern in each floating input, then
/// the patterns in every input at once.
fn sweep<T: Ffi>(c: &Case, counts: &mut Counts) {
    let base: Vec<Vec<f64>> = c.bufs.iter().map(|b| b.init.clone()).collect();
    {
        let mut mems: Vec<Mem> = c
            .bufs
            .iter()
            .zip(&base)
            .map(|(b, v)| encode::<T>(b, v))
            .collect();
        let ptrs: Vec<*mut u8> = mems.iter_mut().map(|m| m.ptr()).collect();
        let st = (c.call)(&ptrs);
        // Moderate values must succeed, but for a true overflow (from_unnormalized at high
        // orders in float).
        if st != SPHARM_OK && st != SPHARM_ERR_OVERFLOW {
            let key = format!("{}_{}", c.name, core::any::type_name::<T>());
            let what = format!("lmax {}: the moderate call: {}", c.lmax, msg(st));
            counts.broken.entry(key).or_insert((0, what)).0 += 1;
            return;
        }
    }
    run_one::<T>(c, &base, "moderate", counts);
    let inputs: Vec<usize> = (0..c.bufs.len())
        .filter(|&k| c.bufs[k].role != Role::Out && c.bufs[k].what != Use::Fixed)
        .collect();
    let pats = |k: usize| match c.bufs[k].what {
        Use::Unit => unit_patterns(base[k].len()),
        Use::Bounded => patterns::<T>(c.bufs[k].kind, &base[k])
            .into_iter()
            .map(|(name, p)| (name, p.into_iter().map(|x| x / 64.0).collect()))
            .collect(),
        _ => patterns::<T>(c.bufs[k].kind, &base[k]),
    };
    for &k in &inputs {
        for (name, p) in pats(k) {
            let mut v = base.clone();
            v[k] = p;
            run_one::<T>(c, &v, &format!("buffer {k} {name}"), counts);
        }
    }
    // Every input at once: with the same pattern, and with signs alternating by input.
    if inputs.len() > 1 {
        let n = pats(inputs[0]).len();
        for i in 0..n {
            for opposed in [false, true] {
                let mut v = base.clone();
                let mut name = "";
                for (j, &k) in inputs.iter().enumerate() {
                    let p = pats(k);
                    let (nm, pv) = &p[i.min(p.len() - 1)];
                    name = nm;
                    let flip = opposed && j % 2 == 1 && c.bufs[k].what != Use::Unit;
                    v[k] = pv.iter().map(|&x| if flip { -x } else { x }).collect();
                }
                let how = if opposed { "opposed" } else { "all inputs" };
                run_one::<T>(c, &v, &format!("{how} {name}"), counts);
            }
        }
    }
}

/// `p` as a typed pointer.
fn t<U>(p: *mut u8) -> *mut U {
    p.cast()
}

/// The scalar at `p`.
fn s<T: Ffi>(p: *mut u8) -> T {
    // SAFETY: a one-element buffer of T.
    unsafe { p.cast::<T>().read() }
}

/// A cyclic permutation of the axes: a rotation exact in both precisions.
fn rotation() -> Buf {
    given(vec![0., 0., 1., 1., 0., 0., 0., 1., 0.])
}

/// Luminance weights.
fn weights() -> Buf {
    given(vec![0.2126, 0.7152, 0.0722])
}

/// The cases at band limit `lmax` for the exports that take one.
fn banded<T: Ffi + FormatsFfi + Reconstruct>(l: u32) -> Vec<Case> {
    use Kind::{F64, I32, U32};
    let n = ((l + 1) * (l + 1)) as usize;
    let b = l as usize + 1;
    let mut v = vec![
        // basis
        case(
            "eval",
            l,
            vec![inp(3, 1), out(n)],
            Box::new(move |p| unsafe { T::c_eval(l, t(p[0]), t(p[1]), n) }),
        ),
        case(
            "eval_batch",
            l,
            vec![inp(6, 2), out(2 * n)],
            Box::new(move |p| unsafe { T::c_eval_batch(l, t(p[0]), 2, t(p[1]), 2 * n) }),
        ),
        case(
            "eval_gradient",
            l,
            vec![inp(3, 3), out(n), out(3 * n)],
            Box::new(move |p| unsafe {
                T::c_eval_gradient(l, t(p[0]), t(p[1]), n, t(p[2]), 3 * n)
            }),
        ),
        case(
            "solid_gradient",
            l,
            vec![inp(3, 4), out(n), out(3 * n)],
            Box::new(move |p| unsafe {
                T::c_solid_gradient(l, t(p[0]), t(p[1]), n, t(p[2]), 3 * n)
            }),
        ),
        // legendre
        case(
            "legendre",
            l,
            vec![sc(0.3), out(1)],
            Box::new(move |p| unsafe { T::c_legendre(l, (l / 2) as i32, s(p[0]), t(p[1])) }),
        ),
        case(
            "legendre_norm",
            l,
            vec![sc(-0.6), out(1)],
            Box::new(move |p| unsafe {
                T::c_legendre_norm(l, -((l / 2) as i32), s(p[0]), t(p[1]))
            }),
        ),
        case(
            "complex",
            l,
            vec![sc(1.0), sc(0.5), out(1), out(1)],
            Box::new(move |p| unsafe {
                T::c_complex(l, (l / 3) as i32, s(p[0]), s(p[1]), t(p[2]), t(p[3]))
            }),
        ),
        // coeffs
        case(
            "dot",
            l,
            vec![inp(n, 5), inp(n, 6), out(1)],
            Box::new(move |p| unsafe { T::c_dot(l, t(p[0]), n, t(p[1]), n, t(p[2])) }),
        ),
        case(
            "add",
            l,
            vec![io(n, 7), inp(n, 8)],
            Box::new(move |p| unsafe { T::c_add(l, t(p[0]), n, t(p[1]), n) }),
        ),
        case(
            "scale",
            l,
            vec![io(n, 9), sc(1.5)],
            Box::new(move |p| unsafe { T::c_scale(l, t(p[0]), n, s(p[1])) }),
        ),
        case(
            "lerp",
            l,
            vec![io(n, 10), inp(n, 11), sc(0.25)],
            Box::new(move |p| unsafe { T::c_lerp(l, t(p[0]), n, t(p[1]), n, s(p[2])) }),
        ),
        // light
        case(
            "project_directional",
            l,
            vec![inp(3, 12), sc(2.0), io(n, 13)],
            Box::new(move |p| unsafe { T::c_project_directional(l, t(p[0]), s(p[1]), t(p[2]), n) }),
        ),
        case(
            "project_cone",
            l,
            vec![inp(3, 14), sc(0.5), sc(2.0), io(n, 15)],
            Box::new(move |p| unsafe {
                T::c_project_cone(l, t(p[0]), s(p[1]), s(p[2]), t(p[3]), n)
            }),
        ),
        case(
            "project_sphere_light",
            l,
            vec![inp(3, 16), sc(0.5), sc(2.0), sc(3.0), io(n, 17)],
            Box::new(move |p| unsafe {
                T::c_project_sphere_light(l, t(p[0]), s(p[1]), s(p[2]), s(p[3]), t(p[4]), n)
            }),
        ),
        case(
            "project_hemisphere",
            l,
            vec![inp(3, 18), sc(1.0), sc(0.25), io(n, 19)],
            Box::new(move |p| unsafe {
                T::c_project_hemisphere(l, t(p[0]), s(p[1]), s(p[2]), t(p[3]), n)
            }),
        ),
        case(
            "project_ambient",
            l,
            vec![sc(0.7), io(n, 20)],
            Box::new(move |p| unsafe { T::c_project_ambient(l, s(p[0]), t(p[1]), n) }),
        ),
        // project
        case(
            "project_fn",
            l,
            vec![inp(7, 21), out(n)],
            Box::new(move |p| {
                let cyc = Cycle::new(p[0], 7);
                unsafe { T::c_project_fn(l, l + 2, Some(dir_cycle::<T>), cyc.ctx(), t(p[1]), n) }
            }),
        ),
        case(
            "project_samples",
            l,
            vec![inp(6, 22), inp(2, 23), inp(2, 24), out(n)],
            Box::new(move |p| unsafe {
                T::c_project_samples(l, t(p[0]), t(p[1]), t(p[2]), 2, t(p[3]), n)
            }),
        ),
        case(
            "project_equirect",
            l,
            vec![inp(32, 25), out(n)],
            Box::new(move |p| unsafe { T::c_project_equirect(l, 8, 4, t(p[0]), 1, t(p[1]), n) }),
        ),
        case(
            "project_cubemap",
            l,
            vec![inp(24, 26), out(n)],
            Box::new(move |p| unsafe { T::c_project_cubemap(l, 2, t(p[0]), 1, t(p[1]), n) }),
        ),
        // accumulate (the state is double for both precisions)
        case(
            "accumulate",
            l,
            vec![inp(3, 27), inp(2, 28), sc(0.5), io(2 + 2 * n, 29).kind(F64)],
            Box::new(move |p| unsafe {
                T::c_accumulate(l, t(p[0]), t(p[1]), 2, s(p[2]), t(p[3]), 2 + 2 * n)
            }),
        ),
        // irradiance
        case(
            "irradiance",
            l,
            vec![inp(n, 30), inp(3, 31), out(1)],
            Box::new(move |p| unsafe { T::c_irradiance(l, t(p[0]), n, t(p[1]), t(p[2])) }),
        ),
        case(
            "irradiance_batch",
            l,
            vec![inp(n, 32), inp(6, 33), out(2)],
            Box::new(move |p| unsafe {
                T::c_irradiance_batch(l, t(p[0]), n, t(p[1]), 2, t(p[2]), 2)
            }),
        ),
        case(
            "zonal_coeffs",
            l,
            vec![inp(5, 34), out(b)],
            Box::new(move |p| {
                let cyc = Cycle::new(p[0], 5);
                unsafe { T::c_zonal_coeffs(l, Some(x_cycle::<T>), cyc.ctx(), t(p[1]), b) }
            }),
        ),
        case(
            "convolve",
            l,
            vec![io(n, 35), inp(b, 36)],
            Box::new(move |p| unsafe { T::c_convolve(l, t(p[0]), n, t(p[1]), b) }),
        ),
        // truncation
        case(
            "irradiance_rms_error",
            l,
            vec![inp(n, 37), out(1)],
            Box::new(move |p| unsafe { T::c_irradiance_rms_error(l, t(p[0]), n, l / 2, t(p[1])) }),
        ),
        case(
            "radiance_rms_error",
            l,
            vec![inp(n, 38), out(1)],
            Box::new(move |p| unsafe { T::c_radiance_rms_error(l, t(p[0]), n, l / 2, t(p[1])) }),
        ),
        case(
            "irradiance_error_bound",
            l,
            vec![inp(n, 39), out(1)],
            Box::new(move |p| unsafe {
                T::c_irradiance_error_bound(l, t(p[0]), n, l / 2, t(p[1]))
            }),
        ),
        case(
            "irradiance_bands_for_tolerance",
            l,
            vec![inp(2 * n, 40), sc(0.01), out(1).kind(U32)],
            Box::new(move |p| unsafe {
                T::c_irradiance_bands_for_tolerance(
                    l,
                    t(p[0]),
                    2 * n,
                    2,
                    s(p[1]),
                    SPHARM_TOLERANCE_RELATIVE,
                    SPHARM_MEASURE_RMS,
                    t(p[2]),
                )
            }),
        ),
        case(
            "irradiance_bands_for_tolerance",
            l,
            vec![inp(n, 41), sc(0.5), out(1).kind(U32)],
            Box::new(move |p| unsafe {
                T::c_irradiance_bands_for_tolerance(
                    l,
                    t(p[0]),
                    n,
                    1,
                    s(p[1]),
                    SPHARM_TOLERANCE_ABSOLUTE,
                    SPHARM_MEASURE_POINTWISE,
                    t(p[2]),
                )
            }),
        ),
        // rotate
        case(
            "rotate",
            l,
            vec![rotation(), inp(n, 42), out(n)],
            Box::new(move |p| unsafe { T::c_rotate(l, t(p[0]), t(p[1]), t(p[2]), n) }),
        ),
        case(
            "rotate_z",
            l,
            vec![sc(0.7), inp(n, 43), out(n)],
            Box::new(move |p| unsafe { T::c_rotate_z(l, s(p[0]), t(p[1]), t(p[2]), n) }),
        ),
        case(
            "remap_axes",
            l,
            vec![given(vec![1., 3., -2.]).kind(I32), inp(n, 44), out(n)],
            Box::new(move |p| unsafe { T::c_remap_axes(l, t(p[0]), t(p[1]), t(p[2]), n) }),
        ),
        case(
            "z_up_to_y_up",
            l,
            vec![inp(n, 45), out(n)],
            Box::new(move |p| unsafe { T::c_z_up_to_y_up(l, t(p[0]), t(p[1]), n) }),
        ),
        case(
            "y_up_to_z_up",
            l,
            vec![inp(n, 46), out(n)],
            Box::new(move |p| unsafe { T::c_y_up_to_z_up(l, t(p[0]), t(p[1]), n) }),
        ),
        // window
        case(
            "cesaro_window",
            l,
            vec![sc(1.0), out(b)],
            Box::new(move |p| unsafe { T::c_cesaro_window(l, l, s(p[0]), t(p[1]), b) }),
        ),
        case(
            "apply_window",
            l,
            vec![io(n, 47), inp(b, 48)],
            Box::new(move |p| unsafe { T::c_apply_window(l, t(p[0]), n, t(p[1]), b) }),
        ),
        // (lmax 32 is left out below: a bisection of band-32 searches takes minutes.)
        case(
            "non_negative_window",
            l,
            vec![inp(n, 49), sc(0.0), out(b), out(1)],
            Box::new(move |p| unsafe {
                T::c_non_negative_window(l, t(p[0]), n, s(p[1]), t(p[2]), b, t(p[3]))
            }),
        ),
        // product (band limits above 8 only for the cheap forms)
        case(
            "multiply",
            l,
            vec![inp(n, 50), inp(n, 51), out(n)],
            Box::new(move |p| unsafe {
                T::c_multiply(l, t(p[0]), n, l, t(p[1]), n, l, t(p[2]), n)
            }),
        ),
        // reconstruct
        case(
            "minimum",
            l,
            vec![inp(n, 52), out(1), out(3)],
            Box::new(move |p| unsafe { T::c_minimum(l, t(p[0]), n, t(p[1]), t(p[2])) }),
        ),
        case(
            "maximum",
            l,
            vec![inp(n, 53), out(1), out(3)],
            Box::new(move |p| unsafe { T::c_maximum(l, t(p[0]), n, t(p[1]), t(p[2])) }),
        ),
    ];
    // The accumulator's finish under each normalization, and the matrix product.
    for norm in [
        SPHARM_NORMALIZE_SUM,
        SPHARM_NORMALIZE_PER_SAMPLE,
        SPHARM_NORMALIZE_UNIFORM_SPHERE,
        SPHARM_NORMALIZE_TOTAL_WEIGHT,
    ] {
        v.push(case(
            "accumulate_finish",
            l,
            vec![inp(2 + 2 * n, 54 + norm as usize).kind(F64), out(2 * n)],
            Box::new(move |p| unsafe {
                T::c_accumulate_finish(l, 2, norm, t(p[0]), 2 + 2 * n, t(p[1]), 2 * n)
            }),
        ));
    }
    let lb = l.min(8);
    let nb = ((lb + 1) * (lb + 1)) as usize;
    let lm = l.min(8);
    let nm = ((lm + 1) * (lm + 1)) as usize;
    v.push(case(
        "multiply_matrix",
        lm,
        vec![inp(nb, 58), out(nm * nm)],
        Box::new(move |p| unsafe { T::c_multiply_matrix(lm, lb, t(p[0]), nb, t(p[1]), nm * nm) }),
    ));
    if l >= 1 {
        v.push(case(
            "dominant_light",
            l,
            vec![inp(3 * n, 59), weights(), out(3), out(3)],
            Box::new(move |p| unsafe {
                T::c_dominant_light(l, t(p[0]), 3 * n, t(p[1]), t(p[2]), t(p[3]))
            }),
        ));
    }
    if l > 8 {
        v.retain(|c| c.name != "non_negative_window");
    }
    type Conv<T> = unsafe fn(u32, *mut T, usize) -> i32;
    let conventions: [(&'static str, Conv<T>); 12] = [
        ("to_condon_shortley", T::c_to_condon_shortley),
        ("from_condon_shortley", T::c_from_condon_shortley),
        ("to_four_pi", T::c_to_four_pi),
        ("from_four_pi", T::c_from_four_pi),
        ("to_schmidt", T::c_to_schmidt),
        ("from_schmidt", T::c_from_schmidt),
        ("to_unnormalized", T::c_to_unnormalized),
        ("from_unnormalized", T::c_from_unnormalized),
        ("to_sn3d", T::c_to_sn3d),
        ("from_sn3d", T::c_from_sn3d),
        ("to_n3d", T::c_to_n3d),
        ("from_n3d", T::c_from_n3d),
    ];
    for (k, (name, f)) in conventions.into_iter().enumerate() {
        v.push(case(
            name,
            l,
            vec![io(n, 60 + k)],
            Box::new(move |p| unsafe { f(l, t(p[0]), n) }),
        ));
    }
    v
}

/// The exports without a band limit (l <= 2 closed forms, engine formats, ZH3, Geomerics).
fn fixed<T: Ffi + FormatsFfi + Reconstruct>() -> Vec<Case> {
    let mut v = vec![
        case(
            "eval_l2",
            2,
            vec![unit(1), out(9)],
            Box::new(|p| unsafe { T::c_eval_l2(t(p[0]), t(p[1])) }),
        ),
        case(
            "eval_l2_batch",
            2,
            vec![unit(2), out(18)],
            Box::new(|p| unsafe { T::c_eval_l2_batch(t(p[0]), 2, t(p[1]), 18) }),
        ),
        case(
            "eval_l2_soa",
            2,
            vec![
                given(vec![0.6, 0.0]),
                given(vec![0.0, 0.6]),
                given(vec![0.8, 0.8]),
                out(18),
            ]
            .into_iter()
            .map(|mut b| {
                if b.role == Role::In {
                    b.what = Use::Fixed;
                }
                b
            })
            .collect(),
            Box::new(|p| unsafe { T::c_eval_l2_soa(t(p[0]), t(p[1]), t(p[2]), 2, t(p[3]), 18) }),
        ),
        case(
            "eval_l2_gradient",
            2,
            vec![unit(1), out(9), out(27)],
            Box::new(|p| unsafe { T::c_eval_l2_gradient(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "irradiance_l2_rgb",
            2,
            vec![bounded(27, 70), unit(1), out(3)],
            Box::new(|p| unsafe { T::c_irradiance_l2_rgb(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "irradiance_l2_rgb_batch",
            2,
            vec![bounded(27, 71), unit(2), out(6)],
            Box::new(|p| unsafe { T::c_irradiance_l2_rgb_batch(t(p[0]), t(p[1]), 2, t(p[2]), 6) }),
        ),
        case(
            "pack_vec4x7",
            2,
            vec![bounded(27, 72), out(28)],
            Box::new(|p| unsafe { T::c_pack_vec4x7(t(p[0]), t(p[1])) }),
        ),
        case(
            "pack_mat4x3",
            2,
            vec![bounded(27, 73), out(48)],
            Box::new(|p| unsafe { T::c_pack_mat4x3(t(p[0]), t(p[1])) }),
        ),
        case(
            "lambert_exit_radiance",
            0,
            vec![sc(0.5), sc(2.0), out(1)],
            Box::new(|p| unsafe { T::c_lambert_exit_radiance(s(p[0]), s(p[1]), t(p[2])) }),
        ),
        case(
            "multiply_l2",
            2,
            vec![inp(9, 74), inp(9, 75), out(9)],
            Box::new(|p| unsafe { T::c_multiply_l2(t(p[0]), 9, t(p[1]), 9, t(p[2]), 9) }),
        ),
        case(
            "geomerics_irradiance",
            1,
            vec![inp(4, 76), inp(3, 77), out(1)],
            Box::new(|p| unsafe { T::c_geomerics_irradiance(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "geomerics_radiance",
            1,
            vec![inp(4, 78), inp(3, 79), out(1)],
            Box::new(|p| unsafe { T::c_geomerics_radiance(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "zh3_fit",
            2,
            vec![inp(9, 80), out(4), out(1), out(3)],
            Box::new(|p| unsafe { T::c_zh3_fit(t(p[0]), t(p[1]), t(p[2]), t(p[3])) }),
        ),
        case(
            "zh3_fit_rgb",
            2,
            vec![inp(27, 81), weights(), out(12), out(3), out(3)],
            Box::new(|p| unsafe { T::c_zh3_fit_rgb(t(p[0]), t(p[1]), t(p[2]), t(p[3]), t(p[4])) }),
        ),
        case(
            "zh3_eval",
            2,
            vec![inp(4, 82), sc(0.5), inp(3, 83), inp(3, 84), out(1)],
            Box::new(|p| unsafe { T::c_zh3_eval(t(p[0]), s(p[1]), t(p[2]), t(p[3]), t(p[4])) }),
        ),
        case(
            "zh3_irradiance",
            2,
            vec![inp(4, 85), sc(0.5), inp(3, 86), inp(3, 87), out(1)],
            Box::new(|p| unsafe {
                T::c_zh3_irradiance(t(p[0]), s(p[1]), t(p[2]), t(p[3]), t(p[4]))
            }),
        ),
    ];
    type Fmt<T> = unsafe fn(*const T, usize, *mut T, usize) -> i32;
    let formats: [(&'static str, Fmt<T>, usize, usize); 8] = [
        ("to_unity", T::c_to_unity, 27, 27),
        ("from_unity", T::c_from_unity, 27, 27),
        ("to_unity_shader", T::c_to_unity_shader, 27, 28),
        ("from_unity_shader", T::c_from_unity_shader, 28, 27),
        ("to_threejs", T::c_to_threejs, 27, 27),
        ("from_threejs", T::c_from_threejs, 27, 27),
        ("to_filament", T::c_to_filament, 27, 27),
        ("from_filament", T::c_from_filament, 27, 27),
    ];
    for (k, (name, f, m, n)) in formats.into_iter().enumerate() {
        v.push(case(
            name,
            2,
            vec![inp(m, 90 + k), out(n)],
            Box::new(move |p| unsafe { f(t(p[0]), m, t(p[1]), n) }),
        ));
    }
    v
}

/// The merge has no _f32 twin: its state is double.
fn merge_cases(l: u32) -> Vec<Case> {
    let n = 2 + 2 * ((l + 1) * (l + 1)) as usize;
    vec![case(
        "accumulate_merge",
        l,
        vec![io(n, 100).kind(Kind::F64), inp(n, 101).kind(Kind::F64)],
        Box::new(move |p| unsafe { spharm_accumulate_merge_f64(l, 2, t(p[0]), n, t(p[1]), n) }),
    )]
}

const LMAXES: [u32; 5] = [0, 1, 2, 8, 32];

fn all<T: Ffi + FormatsFfi + Reconstruct>(counts: &mut Counts, names: &mut Vec<String>) {
    let suffix = if core::mem::size_of::<T>() == 8 {
        "f64"
    } else {
        "f32"
    };
    let lmaxes: &[u32] = if cfg!(miri) { &[1] } else { &LMAXES };
    let mut cases = fixed::<T>();
    for &l in lmaxes {
        cases.extend(banded::<T>(l));
    }
    for c in &cases {
        let t0 = std::time::Instant::now();
        sweep::<T>(c, counts);
        *counts
            .time
            .entry(format!("{}_{suffix} lmax {}", c.name, c.lmax))
            .or_default() += t0.elapsed().as_secs_f64();
        names.push(format!("spharm_{}_{suffix}", c.name));
    }
    if suffix == "f64" {
        for &l in lmaxes {
            for c in merge_cases(l) {
                sweep::<f64>(&c, counts);
                names.push(format!("spharm_{}_f64", c.name));
            }
        }
    }
}

#[test]
fn finite_sweep() {
    let mut counts = Counts::default();
    let mut names = vec![];
    all::<f64>(&mut counts, &mut names);
    all::<f32>(&mut counts, &mut names);
    names.sort();
    names.dedup();
    let errors: usize = counts.errors.values().sum();
    std::println!(
        "finite sweep: {} exports swept, {} calls: {} SPHARM_OK with finite outputs, {} errors \
         with every buffer untouched",
        names.len(),
        counts.calls,
        counts.ok,
        errors
    );
    for (code, k) in &counts.errors {
        std::println!("  {k:6} {} ({code})", msg(*code));
    }
    assert_eq!(counts.calls, counts.ok + errors);
    let mut slow: Vec<(&String, &f64)> = counts.time.iter().collect();
    slow.sort_by(|a, b| b.1.total_cmp(a.1));
    for (name, t) in slow.iter().take(8) {
        std::println!("  slowest: {name}: {t:.2} s");
    }
    for (name, (k, first)) in &counts.broken {
        std::println!("BROKEN {name}: {k} calls; first: {first}");
    }
    assert!(
        counts.broken.is_empty(),
        "{} exports break the contract",
        counts.broken.len()
    );

    // Every export of the header with a floating-point input is in the sweep: those with a
    // float or double parameter, less the ones whose only such parameters are outputs.
    #[cfg(not(miri))]
    {
        let outputs_only = [
            "spharm_lambert_f64",
            "spharm_lambert_f32",
            "spharm_hann_window_f64",
            "spharm_hann_window_f32",
            "spharm_lanczos_window_f64",
            "spharm_lanczos_window_f32",
            "spharm_non_negative_delta_window_f64",
            "spharm_non_negative_delta_window_f32",
        ];
        let header =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../include/spharm.h"))
                .unwrap();
        let mut missing = vec![];
        for decl in header.split("int32_t spharm_").skip(1) {
            let Some((name, rest)) = decl.split_once('(') else {
                continue;
            };
            let params = rest.split(");").next().unwrap_or("");
            let name = format!("spharm_{name}");
            let floats = params.contains("double") || params.contains("float");
            if floats && !outputs_only.contains(&name.as_str()) && !names.contains(&name) {
                missing.push(name);
            }
        }
        assert!(
            missing.is_empty(),
            "exports not in the finite sweep: {missing:?}"
        );
    }
}
