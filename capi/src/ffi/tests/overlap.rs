//! Overlapping buffers, export by export: every export with an input and an output buffer
//! (or two outputs) is called with the two in the same memory, exactly (same start) and
//! partially (one starting an element inside the other, both ways round), against the
//! same call with separate buffers holding the same bytes. Each overlap is either
//! supported, and then the memory afterwards is bit for bit what the separate call leaves
//! (its output copied over the shared bytes), or rejected with SPHARM_ERR_OVERLAP, and then
//! no byte changed. Which one is the export's documented rule (its "Overlap:" line), stated
//! here per case. `cargo test -p spharm-capi overlap -- --nocapture` prints the counts.

use super::formats::FormatsFfi;
use super::reconstruct::Reconstruct;
use super::*;
use std::boxed::Box;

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

/// One buffer argument: its type, role and initial values (its length is theirs).
struct Buf {
    kind: Kind,
    role: Role,
    init: Vec<f64>,
}

fn input(kind: Kind, init: Vec<f64>) -> Buf {
    Buf {
        kind,
        role: Role::In,
        init,
    }
}

fn output(kind: Kind, len: usize) -> Buf {
    // Outputs start as values no export writes (their initial bytes must survive rejection).
    Buf {
        kind,
        role: Role::Out,
        init: (0..len).map(|k| -1234.5 - k as f64).collect(),
    }
}

fn inout(kind: Kind, init: Vec<f64>) -> Buf {
    Buf {
        kind,
        role: Role::InOut,
        init,
    }
}

/// Moderate, finite, positive values (so every triple is a valid direction).
fn vals(n: usize, seed: usize) -> Vec<f64> {
    (0..n)
        .map(|k| 0.1 + 0.07 * ((k * 7 + seed * 3) % 11) as f64)
        .collect()
}

type Call = Box<dyn Fn(&[*mut u8]) -> i32>;

/// An export and its buffers; `rejected` lists the pairs (indices into `bufs`) whose overlap
/// the export refuses; every other pair with a written buffer is supported.
struct Case {
    name: String,
    bufs: Vec<Buf>,
    rejected: Vec<(usize, usize)>,
    call: Call,
}

fn case(name: &str, bufs: Vec<Buf>, rejected: &[(usize, usize)], call: Call) -> Case {
    Case {
        name: name.into(),
        bufs,
        rejected: rejected.to_vec(),
        call,
    }
}

fn size<T: Ffi>(k: Kind) -> usize {
    match k {
        Kind::T => core::mem::size_of::<T>(),
        Kind::F64 => 8,
        Kind::U32 | Kind::I32 => 4,
    }
}

fn encode<T: Ffi>(k: Kind, v: &[f64]) -> Vec<u8> {
    let mut out = Vec::new();
    for &x in v {
        match (k, size::<T>(k)) {
            (Kind::T, 4) => out.extend_from_slice(&(x as f32).to_ne_bytes()),
            (Kind::T, _) | (Kind::F64, _) => out.extend_from_slice(&x.to_ne_bytes()),
            (Kind::U32, _) => out.extend_from_slice(&(x as u32).to_ne_bytes()),
            (Kind::I32, _) => out.extend_from_slice(&(x as i32).to_ne_bytes()),
        }
    }
    out
}

/// Byte storage aligned for every element type.
struct Mem(Vec<u64>);

impl Mem {
    fn new(bytes: usize) -> Mem {
        Mem(vec![0; bytes.div_ceil(8) + 1])
    }
    fn ptr(&mut self, off: usize) -> *mut u8 {
        self.0.as_mut_ptr().cast::<u8>().wrapping_add(off)
    }
    fn bytes(&self) -> &[u8] {
        // SAFETY: u64 storage viewed as its bytes.
        unsafe { core::slice::from_raw_parts(self.0.as_ptr().cast(), self.0.len() * 8) }
    }
    fn bytes_mut(&mut self) -> &mut [u8] {
        // SAFETY: as above.
        unsafe { core::slice::from_raw_parts_mut(self.0.as_mut_ptr().cast(), self.0.len() * 8) }
    }
}

#[derive(Default)]
struct Counts {
    checked: usize,
    supported: usize,
    rejected: usize,
}

/// Every pair of `c` with a written buffer, exactly and partially overlapping.
fn sweep<T: Ffi>(c: &Case, counts: &mut Counts) {
    let n = c.bufs.len();
    let bytes: Vec<usize> = c
        .bufs
        .iter()
        .map(|b| b.init.len() * size::<T>(b.kind))
        .collect();
    for i in 0..n {
        for j in i + 1..n {
            let (ri, rj) = (c.bufs[i].role, c.bufs[j].role);
            if ri == Role::In && rj == Role::In {
                continue;
            }
            let rejected = c.rejected.contains(&(i, j)) || c.rejected.contains(&(j, i));
            let unit = size::<T>(c.bufs[i].kind).max(size::<T>(c.bufs[j].kind));
            // (offset of i, offset of j): the same start, j one unit into i, i one into j.
            for (oi, oj, what) in [
                (0, 0, "exact"),
                (0, unit, "j after i"),
                (unit, 0, "i after j"),
            ] {
                // Only layouts in which the two share a byte.
                if !(oi < oj + bytes[j] && oj < oi + bytes[i]) || bytes[i] == 0 || bytes[j] == 0 {
                    continue;
                }
                check_pair::<T>(c, (i, oi), (j, oj), rejected, what, counts);
            }
        }
    }
}

fn check_pair<T: Ffi>(
    c: &Case,
    (i, oi): (usize, usize),
    (j, oj): (usize, usize),
    rejected: bool,
    what: &str,
    counts: &mut Counts,
) {
    let ctx = format!(
        "{}_{}: {} and {} overlapping, {what}",
        c.name,
        core::any::type_name::<T>(),
        i,
        j
    );
    let enc: Vec<Vec<u8>> = c
        .bufs
        .iter()
        .map(|b| encode::<T>(b.kind, &b.init))
        .collect();
    let len_bytes = |k: usize| enc[k].len();
    let shared_len = (oi + len_bytes(i)).max(oj + len_bytes(j));
    // The shared memory: written buffers first, inputs last (their values must be valid).
    let mut shared = Mem::new(shared_len);
    let rank = |r: Role| match r {
        Role::Out => 0,
        Role::InOut => 1,
        Role::In => 2,
    };
    let mut order = [(i, oi), (j, oj)];
    order.sort_by_key(|&(k, _)| rank(c.bufs[k].role));
    for (k, o) in order {
        shared.bytes_mut()[o..o + len_bytes(k)].copy_from_slice(&enc[k]);
    }
    let before = shared.bytes().to_vec();

    // The reference: every buffer separate, holding the bytes the shared layout gives it.
    let mut sep: Vec<Mem> = (0..c.bufs.len())
        .map(|k| {
            let mut m = Mem::new(len_bytes(k));
            let src = if k == i {
                &before[oi..oi + len_bytes(i)]
            } else if k == j {
                &before[oj..oj + len_bytes(j)]
            } else {
                &enc[k][..]
            };
            m.bytes_mut()[..len_bytes(k)].copy_from_slice(src);
            m
        })
        .collect();
    let ptrs: Vec<*mut u8> = sep.iter_mut().map(|m| m.ptr(0)).collect();
    let st_ref = (c.call)(&ptrs);
    assert_eq!(
        st_ref,
        SPHARM_OK,
        "{ctx}: separate buffers: {}",
        msg(st_ref)
    );

    // The overlapping call: i and j in `shared`, the others separate and fresh.
    let mut others: Vec<Mem> = (0..c.bufs.len())
        .map(|k| {
            let mut m = Mem::new(len_bytes(k));
            m.bytes_mut()[..len_bytes(k)].copy_from_slice(&enc[k]);
            m
        })
        .collect();
    let ptrs: Vec<*mut u8> = (0..c.bufs.len())
        .map(|k| {
            if k == i {
                shared.ptr(oi)
            } else if k == j {
                shared.ptr(oj)
            } else {
                others[k].ptr(0)
            }
        })
        .collect();
    let st = (c.call)(&ptrs);
    counts.checked += 1;
    let rest_same = |a: &[Mem], b: &[Mem]| {
        (0..c.bufs.len())
            .filter(|&k| k != i && k != j)
            .all(|k| a[k].bytes() == b[k].bytes())
    };
    if rejected {
        assert_eq!(st, SPHARM_ERR_OVERLAP, "{ctx}: {}", msg(st));
        assert!(shared.bytes() == &before[..], "{ctx}: written on rejection");
        let fresh: Vec<Mem> = (0..c.bufs.len())
            .map(|k| {
                let mut m = Mem::new(len_bytes(k));
                m.bytes_mut()[..len_bytes(k)].copy_from_slice(&enc[k]);
                m
            })
            .collect();
        assert!(rest_same(&others, &fresh), "{ctx}: another buffer written");
        counts.rejected += 1;
    } else {
        assert_eq!(st, SPHARM_OK, "{ctx}: {}", msg(st));
        // What the separate call leaves, its written buffer copied over the shared bytes.
        let mut want = before.clone();
        for (k, o) in [(i, oi), (j, oj)] {
            if c.bufs[k].role != Role::In {
                want[o..o + len_bytes(k)].copy_from_slice(&sep[k].bytes()[..len_bytes(k)]);
            }
        }
        assert!(
            shared.bytes() == &want[..],
            "{ctx}: not the bits of separate buffers"
        );
        assert!(rest_same(&others, &sep), "{ctx}: another output differs");
        counts.supported += 1;
    }
}

/// `p` as a typed pointer.
fn t<U>(p: *mut u8) -> *mut U {
    p.cast()
}

/// The cases for precision `T` (`heavy`: also those too slow for Miri).
fn cases<T: Ffi + FormatsFfi + Reconstruct>(heavy: bool) -> Vec<Case> {
    use Kind::{F64, I32, T as K, U32};
    let mut v = vec![
        // basis
        case(
            "eval",
            vec![input(K, vals(3, 1)), output(K, 16)],
            &[],
            Box::new(|p| unsafe { T::c_eval(3, t(p[0]), t(p[1]), 16) }),
        ),
        case(
            "eval_batch",
            vec![input(K, vals(9, 2)), output(K, 27)],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_eval_batch(2, t(p[0]), 3, t(p[1]), 27) }),
        ),
        case(
            "eval_batch lmax 3",
            vec![input(K, vals(6, 3)), output(K, 32)],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_eval_batch(3, t(p[0]), 2, t(p[1]), 32) }),
        ),
        case(
            "eval_l2",
            vec![input(K, vals(3, 4)), output(K, 9)],
            &[],
            Box::new(|p| unsafe { T::c_eval_l2(t(p[0]), t(p[1])) }),
        ),
        case(
            "eval_l2_batch",
            vec![input(K, vals(6, 5)), output(K, 18)],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_eval_l2_batch(t(p[0]), 2, t(p[1]), 18) }),
        ),
        case(
            "eval_l2_soa",
            vec![
                input(K, vals(2, 6)),
                input(K, vals(2, 7)),
                input(K, vals(2, 8)),
                output(K, 18),
            ],
            &[(0, 3), (1, 3), (2, 3)],
            Box::new(|p| unsafe { T::c_eval_l2_soa(t(p[0]), t(p[1]), t(p[2]), 2, t(p[3]), 18) }),
        ),
        // gradient
        case(
            "eval_gradient",
            vec![input(K, vals(3, 9)), output(K, 9), output(K, 27)],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_eval_gradient(2, t(p[0]), t(p[1]), 9, t(p[2]), 27) }),
        ),
        case(
            "eval_l2_gradient",
            vec![input(K, vals(3, 10)), output(K, 9), output(K, 27)],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_eval_l2_gradient(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "solid_gradient",
            vec![input(K, vals(3, 11)), output(K, 16), output(K, 48)],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_solid_gradient(3, t(p[0]), t(p[1]), 16, t(p[2]), 48) }),
        ),
        // legendre
        case(
            "complex",
            vec![output(K, 1), output(K, 1)],
            &[(0, 1)],
            Box::new(|p| unsafe {
                T::c_complex(2, 1, T::from_f64(1.0), T::from_f64(0.5), t(p[0]), t(p[1]))
            }),
        ),
        // coeffs
        case(
            "dot",
            vec![input(K, vals(9, 12)), input(K, vals(9, 13)), output(K, 1)],
            &[],
            Box::new(|p| unsafe { T::c_dot(2, t(p[0]), 9, t(p[1]), 9, t(p[2])) }),
        ),
        case(
            "add",
            vec![inout(K, vals(16, 14)), input(K, vals(16, 15))],
            &[],
            Box::new(|p| unsafe { T::c_add(3, t(p[0]), 16, t(p[1]), 16) }),
        ),
        case(
            "lerp",
            vec![inout(K, vals(16, 16)), input(K, vals(16, 17))],
            &[],
            Box::new(|p| unsafe { T::c_lerp(3, t(p[0]), 16, t(p[1]), 16, T::from_f64(0.25)) }),
        ),
        // light
        case(
            "project_directional",
            vec![input(K, vals(3, 18)), inout(K, vals(16, 19))],
            &[],
            Box::new(|p| unsafe {
                T::c_project_directional(3, t(p[0]), T::from_f64(2.0), t(p[1]), 16)
            }),
        ),
        case(
            "project_cone",
            vec![input(K, vals(3, 20)), inout(K, vals(16, 21))],
            &[],
            Box::new(|p| unsafe {
                T::c_project_cone(3, t(p[0]), T::from_f64(0.5), T::from_f64(2.0), t(p[1]), 16)
            }),
        ),
        case(
            "project_sphere_light",
            vec![input(K, vals(3, 22)), inout(K, vals(16, 23))],
            &[],
            Box::new(|p| unsafe {
                T::c_project_sphere_light(
                    3,
                    t(p[0]),
                    T::from_f64(0.5),
                    T::from_f64(2.0),
                    T::from_f64(3.0),
                    t(p[1]),
                    16,
                )
            }),
        ),
        case(
            "project_hemisphere",
            vec![input(K, vals(3, 24)), inout(K, vals(16, 25))],
            &[],
            Box::new(|p| unsafe {
                T::c_project_hemisphere(
                    3,
                    t(p[0]),
                    T::from_f64(1.0),
                    T::from_f64(0.25),
                    t(p[1]),
                    16,
                )
            }),
        ),
        // project
        case(
            "project_samples",
            vec![
                input(K, vals(6, 26)),
                input(K, vals(2, 27)),
                input(K, vals(2, 28)),
                output(K, 9),
            ],
            &[(0, 3), (1, 3), (2, 3)],
            Box::new(|p| unsafe {
                T::c_project_samples(2, t(p[0]), t(p[1]), t(p[2]), 2, t(p[3]), 9)
            }),
        ),
        case(
            "project_equirect",
            vec![input(K, vals(16, 29)), output(K, 18)],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_project_equirect(2, 4, 2, t(p[0]), 2, t(p[1]), 18) }),
        ),
        case(
            "project_cubemap",
            vec![input(K, vals(24, 30)), output(K, 9)],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_project_cubemap(2, 2, t(p[0]), 1, t(p[1]), 9) }),
        ),
        // accumulate (the state is double for both precisions)
        case(
            "accumulate",
            vec![
                input(K, vals(3, 31)),
                input(K, vals(2, 32)),
                inout(F64, vals(20, 33)),
            ],
            &[(1, 2)],
            Box::new(|p| unsafe {
                T::c_accumulate(2, t(p[0]), t(p[1]), 2, T::from_f64(0.5), t(p[2]), 20)
            }),
        ),
        case(
            "accumulate_finish",
            vec![input(F64, vals(20, 34)), output(K, 18)],
            &[(0, 1)],
            Box::new(|p| unsafe {
                T::c_accumulate_finish(2, 2, SPHARM_NORMALIZE_PER_SAMPLE, t(p[0]), 20, t(p[1]), 18)
            }),
        ),
        // irradiance
        case(
            "irradiance",
            vec![input(K, vals(16, 35)), input(K, vals(3, 36)), output(K, 1)],
            &[],
            Box::new(|p| unsafe { T::c_irradiance(3, t(p[0]), 16, t(p[1]), t(p[2])) }),
        ),
        case(
            "irradiance_batch",
            vec![input(K, vals(9, 37)), input(K, vals(9, 38)), output(K, 3)],
            &[(0, 2), (1, 2)],
            Box::new(|p| unsafe { T::c_irradiance_batch(2, t(p[0]), 9, t(p[1]), 3, t(p[2]), 3) }),
        ),
        case(
            "irradiance_l2_rgb",
            vec![input(K, vals(27, 39)), input(K, vals(3, 40)), output(K, 3)],
            &[],
            Box::new(|p| unsafe { T::c_irradiance_l2_rgb(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "irradiance_l2_rgb_batch",
            vec![input(K, vals(27, 41)), input(K, vals(6, 42)), output(K, 6)],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_irradiance_l2_rgb_batch(t(p[0]), t(p[1]), 2, t(p[2]), 6) }),
        ),
        case(
            "convolve",
            vec![inout(K, vals(16, 43)), input(K, vals(4, 44))],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_convolve(3, t(p[0]), 16, t(p[1]), 4) }),
        ),
        // truncation
        case(
            "irradiance_rms_error",
            vec![input(K, vals(16, 45)), output(K, 1)],
            &[],
            Box::new(|p| unsafe { T::c_irradiance_rms_error(3, t(p[0]), 16, 1, t(p[1])) }),
        ),
        case(
            "radiance_rms_error",
            vec![input(K, vals(16, 46)), output(K, 1)],
            &[],
            Box::new(|p| unsafe { T::c_radiance_rms_error(3, t(p[0]), 16, 1, t(p[1])) }),
        ),
        case(
            "irradiance_error_bound",
            vec![input(K, vals(16, 47)), output(K, 1)],
            &[],
            Box::new(|p| unsafe { T::c_irradiance_error_bound(3, t(p[0]), 16, 1, t(p[1])) }),
        ),
        case(
            "irradiance_bands_for_tolerance",
            vec![input(K, vals(16, 48)), output(U32, 1)],
            &[],
            Box::new(|p| unsafe {
                T::c_irradiance_bands_for_tolerance(
                    3,
                    t(p[0]),
                    16,
                    1,
                    T::from_f64(0.01),
                    SPHARM_TOLERANCE_RELATIVE,
                    SPHARM_MEASURE_RMS,
                    t(p[1]),
                )
            }),
        ),
        // rotate (a cyclic permutation of the axes: an exact rotation in both precisions)
        case(
            "rotate",
            vec![
                input(K, vec![0., 0., 1., 1., 0., 0., 0., 1., 0.]),
                input(K, vals(16, 49)),
                output(K, 16),
            ],
            &[],
            Box::new(|p| unsafe { T::c_rotate(3, t(p[0]), t(p[1]), t(p[2]), 16) }),
        ),
        case(
            "rotate_z",
            vec![input(K, vals(16, 50)), output(K, 16)],
            &[],
            Box::new(|p| unsafe { T::c_rotate_z(3, T::from_f64(0.7), t(p[0]), t(p[1]), 16) }),
        ),
        case(
            "remap_axes",
            vec![
                input(I32, vec![1., 3., -2.]),
                input(K, vals(16, 51)),
                output(K, 16),
            ],
            &[],
            Box::new(|p| unsafe { T::c_remap_axes(3, t(p[0]), t(p[1]), t(p[2]), 16) }),
        ),
        case(
            "z_up_to_y_up",
            vec![input(K, vals(16, 52)), output(K, 16)],
            &[],
            Box::new(|p| unsafe { T::c_z_up_to_y_up(3, t(p[0]), t(p[1]), 16) }),
        ),
        case(
            "y_up_to_z_up",
            vec![input(K, vals(16, 53)), output(K, 16)],
            &[],
            Box::new(|p| unsafe { T::c_y_up_to_z_up(3, t(p[0]), t(p[1]), 16) }),
        ),
        // window
        case(
            "apply_window",
            vec![inout(K, vals(16, 54)), input(K, vals(4, 55))],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_apply_window(3, t(p[0]), 16, t(p[1]), 4) }),
        ),
        case(
            "non_negative_window",
            vec![input(K, vals(9, 56)), output(K, 3), output(K, 1)],
            &[(1, 2)],
            Box::new(|p| unsafe {
                T::c_non_negative_window(2, t(p[0]), 9, T::from_f64(0.0), t(p[1]), 3, t(p[2]))
            }),
        ),
        // product
        case(
            "multiply",
            vec![input(K, vals(4, 57)), input(K, vals(4, 58)), output(K, 9)],
            &[(0, 2), (1, 2)],
            Box::new(|p| unsafe { T::c_multiply(1, t(p[0]), 4, 1, t(p[1]), 4, 2, t(p[2]), 9) }),
        ),
        case(
            "multiply_l2",
            vec![input(K, vals(9, 59)), input(K, vals(9, 60)), output(K, 9)],
            &[],
            Box::new(|p| unsafe { T::c_multiply_l2(t(p[0]), 9, t(p[1]), 9, t(p[2]), 9) }),
        ),
        case(
            "multiply_matrix",
            vec![input(K, vals(4, 61)), output(K, 16)],
            &[(0, 1)],
            Box::new(|p| unsafe { T::c_multiply_matrix(1, 1, t(p[0]), 4, t(p[1]), 16) }),
        ),
        // reconstruct
        case(
            "minimum",
            vec![input(K, vals(9, 62)), output(K, 1), output(K, 3)],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_minimum(2, t(p[0]), 9, t(p[1]), t(p[2])) }),
        ),
        case(
            "maximum",
            vec![input(K, vals(9, 63)), output(K, 1), output(K, 3)],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_maximum(2, t(p[0]), 9, t(p[1]), t(p[2])) }),
        ),
        case(
            "geomerics_irradiance",
            vec![input(K, vals(4, 64)), input(K, vals(3, 65)), output(K, 1)],
            &[],
            Box::new(|p| unsafe { T::c_geomerics_irradiance(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "geomerics_radiance",
            vec![input(K, vals(4, 66)), input(K, vals(3, 67)), output(K, 1)],
            &[],
            Box::new(|p| unsafe { T::c_geomerics_radiance(t(p[0]), t(p[1]), t(p[2])) }),
        ),
        case(
            "zh3_fit",
            vec![
                input(K, vals(9, 68)),
                output(K, 4),
                output(K, 1),
                output(K, 3),
            ],
            &[(1, 2), (1, 3), (2, 3)],
            Box::new(|p| unsafe { T::c_zh3_fit(t(p[0]), t(p[1]), t(p[2]), t(p[3])) }),
        ),
        case(
            "zh3_fit_rgb",
            vec![
                input(K, vals(27, 69)),
                input(K, vec![0.2126, 0.7152, 0.0722]),
                output(K, 12),
                output(K, 3),
                output(K, 3),
            ],
            &[(2, 3), (2, 4), (3, 4)],
            Box::new(|p| unsafe { T::c_zh3_fit_rgb(t(p[0]), t(p[1]), t(p[2]), t(p[3]), t(p[4])) }),
        ),
        case(
            "zh3_eval",
            vec![
                input(K, vals(4, 70)),
                input(K, vals(3, 71)),
                input(K, vals(3, 72)),
                output(K, 1),
            ],
            &[],
            Box::new(|p| unsafe {
                T::c_zh3_eval(t(p[0]), T::from_f64(0.5), t(p[1]), t(p[2]), t(p[3]))
            }),
        ),
        case(
            "zh3_irradiance",
            vec![
                input(K, vals(4, 73)),
                input(K, vals(3, 74)),
                input(K, vals(3, 75)),
                output(K, 1),
            ],
            &[],
            Box::new(|p| unsafe {
                T::c_zh3_irradiance(t(p[0]), T::from_f64(0.5), t(p[1]), t(p[2]), t(p[3]))
            }),
        ),
        case(
            "dominant_light",
            vec![
                input(K, vals(12, 76)),
                input(K, vec![0.2126, 0.7152, 0.0722]),
                output(K, 3),
                output(K, 3),
            ],
            &[(2, 3)],
            Box::new(|p| unsafe { T::c_dominant_light(1, t(p[0]), 12, t(p[1]), t(p[2]), t(p[3])) }),
        ),
    ];
    // The engine formats and shader packings: input 27 (28 for the shader constants).
    type Conv<T> = unsafe fn(*const T, usize, *mut T, usize) -> i32;
    let formats: [(&str, Conv<T>, usize, usize); 8] = [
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
            vec![input(K, vals(m, 80 + k)), output(K, n)],
            &[],
            Box::new(move |p| unsafe { f(t(p[0]), m, t(p[1]), n) }),
        ));
    }
    v.push(case(
        "pack_vec4x7",
        vec![input(K, vals(27, 90)), output(K, 28)],
        &[],
        Box::new(|p| unsafe { T::c_pack_vec4x7(t(p[0]), t(p[1])) }),
    ));
    v.push(case(
        "pack_mat4x3",
        vec![input(K, vals(27, 91)), output(K, 48)],
        &[],
        Box::new(|p| unsafe { T::c_pack_mat4x3(t(p[0]), t(p[1])) }),
    ));
    // add and lerp over three chunks of the ordered element-wise pass.
    v.push(case(
        "add lmax 12",
        vec![inout(K, vals(169, 96)), input(K, vals(169, 97))],
        &[],
        Box::new(|p| unsafe { T::c_add(12, t(p[0]), 169, t(p[1]), 169) }),
    ));
    v.push(case(
        "lerp lmax 12",
        vec![inout(K, vals(169, 98)), input(K, vals(169, 99))],
        &[],
        Box::new(|p| unsafe { T::c_lerp(12, t(p[0]), 169, t(p[1]), 169, T::from_f64(0.75)) }),
    ));
    if heavy {
        // In place above the 2 KiB stack copy: refused (and at its limit, done).
        v.push(case(
            "rotate lmax 16",
            vec![
                input(K, vec![0., 0., 1., 1., 0., 0., 0., 1., 0.]),
                input(K, vals(289, 92)),
                output(K, 289),
            ],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_rotate(16, t(p[0]), t(p[1]), t(p[2]), 289) }),
        ));
        // rotate_z moves its input into out and turns it there: in place at any size.
        v.push(case(
            "rotate_z lmax 16",
            vec![input(K, vals(289, 93)), output(K, 289)],
            &[],
            Box::new(|p| unsafe { T::c_rotate_z(16, T::from_f64(0.7), t(p[0]), t(p[1]), 289) }),
        ));
        v.push(case(
            "remap_axes lmax 16",
            vec![
                input(I32, vec![1., 3., -2.]),
                input(K, vals(289, 94)),
                output(K, 289),
            ],
            &[(1, 2)],
            Box::new(|p| unsafe { T::c_remap_axes(16, t(p[0]), t(p[1]), t(p[2]), 289) }),
        ));
        v.push(case(
            "rotate lmax 15",
            vec![
                input(K, vec![0., 0., 1., 1., 0., 0., 0., 1., 0.]),
                input(K, vals(256, 95)),
                output(K, 256),
            ],
            &[],
            Box::new(|p| unsafe { T::c_rotate(15, t(p[0]), t(p[1]), t(p[2]), 256) }),
        ));
    }
    v
}

/// The merge has no _f32 twin: its state is double.
fn merge_cases() -> Vec<Case> {
    let mut v = vec![case(
        "accumulate_merge",
        vec![
            inout(Kind::F64, vals(20, 100)),
            input(Kind::F64, vals(20, 101)),
        ],
        &[],
        Box::new(|p| unsafe { spharm_accumulate_merge_f64(2, 2, t(p[0]), 20, t(p[1]), 20) }),
    )];
    {
        v.push(case(
            "accumulate_merge 3 chunks",
            vec![
                inout(Kind::F64, vals(2 + 2 * 81, 102)),
                input(Kind::F64, vals(2 + 2 * 81, 103)),
            ],
            &[],
            Box::new(|p| unsafe { spharm_accumulate_merge_f64(8, 2, t(p[0]), 164, t(p[1]), 164) }),
        ));
    }
    v
}

fn run<T: Ffi + FormatsFfi + Reconstruct>(counts: &mut Counts) -> Vec<String> {
    let heavy = !cfg!(miri);
    let mut names = vec![];
    for c in cases::<T>(heavy) {
        sweep::<T>(&c, counts);
        names.push(c.name.split(' ').next().unwrap_or("").into());
    }
    names
}

#[test]
fn overlap_sweep() {
    let mut total = Counts::default();
    let mut names = vec![];
    for (name, counts) in [
        ("f64", {
            let mut c = Counts::default();
            names.extend(run::<f64>(&mut c).into_iter().map(|n| format!("{n}_f64")));
            for m in merge_cases() {
                sweep::<f64>(&m, &mut c);
            }
            names.push("accumulate_merge_f64".into());
            c
        }),
        ("f32", {
            let mut c = Counts::default();
            names.extend(run::<f32>(&mut c).into_iter().map(|n| format!("{n}_f32")));
            c
        }),
    ] {
        std::println!(
            "overlap sweep {name}: {} checked, {} supported (bit-identical to separate buffers), \
             {} rejected (SPHARM_ERR_OVERLAP, nothing written)",
            counts.checked,
            counts.supported,
            counts.rejected
        );
        total.checked += counts.checked;
        total.supported += counts.supported;
        total.rejected += counts.rejected;
    }
    std::println!(
        "overlap sweep total: {} checked, {} supported, {} rejected, over {} exports",
        total.checked,
        total.supported,
        total.rejected,
        {
            names.sort();
            names.dedup();
            names.len()
        }
    );
    assert_eq!(total.checked, total.supported + total.rejected);

    // Every export of the header with two or more buffers is in the sweep.
    #[cfg(not(miri))]
    {
        let header =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../include/spharm.h"))
                .unwrap();
        let mut missing = vec![];
        for decl in header.split("int32_t spharm_").skip(1) {
            let Some((name, rest)) = decl.split_once('(') else {
                continue;
            };
            let params = rest.split(");").next().unwrap_or("");
            // Buffers: pointer parameters other than callbacks and their ctx.
            let buffers = params
                .split(',')
                .filter(|p| p.contains('*') && !p.contains("(*") && !p.contains("void *"))
                .count();
            let callback = params.contains("(*");
            let name = format!("spharm_{name}");
            if buffers >= 2 && !callback && !names.iter().any(|n| name == format!("spharm_{n}")) {
                missing.push(name);
            }
        }
        assert!(
            missing.is_empty(),
            "exports not in the overlap sweep: {missing:?}"
        );
    }
}
