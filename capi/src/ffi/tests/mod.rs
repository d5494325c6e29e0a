//! The C ABI called from Rust, export by export: valid calls, then every pointer argument
//! NULL and misaligned, short and impossibly long lengths, NaN, infinite, zero and
//! out-of-domain values, and callbacks that return garbage. Each call gets fresh buffers
//! filled with a sentinel (a NaN with a payload no computation produces); on any error
//! every buffer, input or output, must be bit-for-bit unchanged, and on success nothing past
//! the documented output length is written. Write-only outputs are also passed as
//! uninitialized memory, which Miri reports if the library reads it or leaves part of it
//! unwritten.
//!
//! This is the Miri subset of CI, `cargo +nightly miri test -p spharm-capi --lib`: band
//! limits stay at 3 or below and images tiny; the few larger cases are `cfg(not(miri))`.

use super::product::*;
use super::*;
use core::ffi::{CStr, c_void};
use core::mem::MaybeUninit;
use spharm::Real;
use std::format;
use std::string::String;
use std::vec;
use std::vec::Vec;

/// The typed exports as one trait, so every test runs for `f64` and `f32` alike.
macro_rules! ffi {
    ($( $name:ident ( $($arg:ident : $ty:ty),* $(,)? ) => $f64:ident, $f32:ident; )*) => {
        trait Ffi: Real + core::fmt::Debug {
            const SENTINEL: Self;
            const NAN: Self;
            const INF: Self;
            const MAX: Self;
            /// The smallest positive subnormal.
            const TINY: Self;
            /// Elements at which `len * size_of::<Self>()` passes `isize::MAX`.
            const TOO_LONG: usize = isize::MAX as usize / core::mem::size_of::<Self>() + 1;
            fn bits(self) -> u64;
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32; )*
        }

        impl Ffi for f64 {
            const SENTINEL: Self = f64::from_bits(0x7FF8_DEAD_BEEF_0001);
            const NAN: Self = f64::NAN;
            const INF: Self = f64::INFINITY;
            const MAX: Self = f64::MAX;
            const TINY: Self = f64::from_bits(1);
            fn bits(self) -> u64 {
                self.to_bits()
            }
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: forwarded; the tests pass what each export's # Safety asks.
                unsafe { $f64($($arg),*) }
            } )*
        }

        impl Ffi for f32 {
            const SENTINEL: Self = f32::from_bits(0x7FC0_BEEF);
            const NAN: Self = f32::NAN;
            const INF: Self = f32::INFINITY;
            const MAX: Self = f32::MAX;
            const TINY: Self = f32::from_bits(1);
            fn bits(self) -> u64 {
                self.to_bits() as u64
            }
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: as above.
                unsafe { $f32($($arg),*) }
            } )*
        }
    };
}

type Kernel<T> = Option<unsafe extern "C" fn(T, *mut c_void) -> T>;
type DirFn<T> = Option<unsafe extern "C" fn(*const T, *mut c_void) -> T>;

include!("table/common.rs");

fn products<T: Ffi>() {
    // Y_{1,0} times Y_{1,0}: Y00 on band 0, 1/sqrt(5 pi) on Y_{2,0}.
    let z = [0.0, 0.0, 1.0, 0.0];
    let call = |la: u32, lb: u32, lc: u32| {
        move |a: &mut [Arg<T>]| {
            let [x, y, out] = a else { unreachable!() };
            unsafe {
                T::c_multiply(
                    la,
                    x.c(),
                    x.len(),
                    lb,
                    y.c(),
                    y.len(),
                    lc,
                    out.p(),
                    out.len(),
                )
            }
        }
    };
    let args = [Arg::input(&z), Arg::input(&z), Arg::output(16)];
    for lc in [2, 3] {
        let a = check(&args, SPHARM_OK, "multiply", &call(1, 1, lc));
        let want = |k: usize| match k {
            0 => 0.282_094_791_773_878_14,
            6 => 0.252_313_252_202_016,
            _ => 0.0,
        };
        for k in 0..(lc as usize + 1).pow(2) {
            assert!(close(a[2].data()[k], want(k), tol::<T>()), "k {k}");
        }
        assert!(a[2].unchanged_from((lc as usize + 1).pow(2)));
    }
    pointers(&args, "multiply", &call(1, 1, 2));
    for i in 0..3 {
        too_long(&args, i, "multiply", &call(1, 1, 2));
    }
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "multiply lmax_a",
        &call(33, 1, 2),
    );
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "multiply lmax_b",
        &call(1, 33, 2),
    );
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "multiply lmax_out",
        &call(1, 1, 65536),
    );
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "multiply short a",
        &call(2, 1, 2),
    );
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "multiply short out",
        &call(1, 1, 4),
    );
    let nan = replaced(&args, 1, Arg::input(&z).with(3, T::NAN));
    check(&nan, SPHARM_ERR_NON_FINITE, "multiply NaN", &call(1, 1, 2));
    check(&nan, SPHARM_OK, "multiply NaN unread", &call(1, 0, 2));
    // The output overlapping an input.
    let same = |a: &mut [Arg<T>]| {
        let p = a[0].p();
        unsafe { T::c_multiply(1, p, 16, 0, a[1].c(), 1, 1, p.wrapping_add(3), 4) }
    };
    let a = [Arg::output(16), Arg::input(&[1.0])];
    check(&a, SPHARM_ERR_OVERLAP, "multiply overlapping", &same);

    let call = |a: &mut [Arg<T>]| {
        let [x, y, out] = a else { unreachable!() };
        unsafe { T::c_multiply_l2(x.c(), x.len(), y.c(), y.len(), out.p(), out.len()) }
    };
    let z9 = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let args = [Arg::input(&z9), Arg::input(&z9), Arg::output(9)];
    let a = check(&args, SPHARM_OK, "multiply_l2", &call);
    assert!(close(a[2].data()[6], 0.252_313_252_202_016, tol::<T>()));
    let v = uninit_out::<T>(9, |p, n| unsafe {
        T::c_multiply_l2(args[0].data().as_ptr(), 9, args[1].data().as_ptr(), 9, p, n)
    });
    assert!(close(v[0], 0.282_094_791_773_878_14, tol::<T>()));
    pointers(&args, "multiply_l2", &call);
    for i in 0..3 {
        too_long(&args, i, "multiply_l2", &call);
    }
    let short = replaced(&args, 2, Arg::output(8));
    check(
        &short,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "multiply_l2 short",
        &call,
    );
    let inf = replaced(&args, 0, Arg::input(&z9).with(8, T::INF));
    check(&inf, SPHARM_ERR_NON_FINITE, "multiply_l2 inf", &call);
    // In place.
    let in_place = |a: &mut [Arg<T>]| {
        let p = a[0].p();
        unsafe { T::c_multiply_l2(p, 9, p, 9, p, 9) }
    };
    let a = check(
        &[Arg::input(&z9)],
        SPHARM_OK,
        "multiply_l2 in place",
        &in_place,
    );
    assert!(close(a[0].data()[6], 0.252_313_252_202_016, tol::<T>()));

    // The product matrix of the constant 2: twice the identity.
    let two = [2.0 * (4.0 * core::f64::consts::PI).sqrt()];
    let call = |l: u32, lb: u32| {
        move |a: &mut [Arg<T>]| {
            let [b, out] = a else { unreachable!() };
            unsafe { T::c_multiply_matrix(l, lb, b.c(), b.len(), out.p(), out.len()) }
        }
    };
    let args = [Arg::input(&two), Arg::output(16)];
    let a = check(&args, SPHARM_OK, "multiply_matrix", &call(1, 0));
    for k in 0..16 {
        let want = if k % 5 == 0 { 2.0 } else { 0.0 };
        assert!(close(a[1].data()[k], want, tol::<T>()), "k {k}");
    }
    pointers(&args, "multiply_matrix", &call(1, 0));
    too_long(&args, 0, "multiply_matrix", &call(1, 0));
    too_long(&args, 1, "multiply_matrix", &call(1, 0));
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "multiply_matrix lmax",
        &call(33, 0),
    );
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "multiply_matrix short b",
        &call(1, 1),
    );
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "multiply_matrix short out",
        &call(2, 0),
    );
    let nan = replaced(&args, 0, Arg::input(&[0.0]).with(0, T::NAN));
    check(
        &nan,
        SPHARM_ERR_NON_FINITE,
        "multiply_matrix NaN",
        &call(1, 0),
    );
}

/// Instantiates a generic test for both types.
macro_rules! both {
    ($($name:ident),* $(,)?) => {
        mod f64_tests {
            $( #[test] fn $name() { super::$name::<f64>() } )*
        }
        mod f32_tests {
            $( #[test] fn $name() { super::$name::<f32>() } )*
        }
    };
}

// ---------------------------------------------------------------------------------------
// Buffers and the checks every test shares
// ---------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Valid,
    Null,
    /// One byte past an aligned address inside the buffer (so even a bad read stays in
    /// bounds, and Miri reports it as misaligned).
    Misaligned,
}

/// One buffer argument: its contents (after one leading element, the room that a
/// misaligned pointer needs), what to pass for it, and the length to declare.
#[derive(Clone, Debug)]
struct Arg<T> {
    init: Vec<T>,
    buf: Vec<T>,
    mode: Mode,
    declared: Option<usize>,
}

impl<T: Ffi> Arg<T> {
    fn input(values: &[f64]) -> Self {
        let mut buf = vec![T::SENTINEL];
        buf.extend(values.iter().map(|&v| T::from_f64(v)));
        Arg {
            init: buf.clone(),
            buf,
            mode: Mode::Valid,
            declared: None,
        }
    }

    /// An output (or in/out buffer) of `n` sentinels.
    fn output(n: usize) -> Self {
        let buf = vec![T::SENTINEL; n + 1];
        Arg {
            init: buf.clone(),
            buf,
            mode: Mode::Valid,
            declared: None,
        }
    }

    fn with(mut self, i: usize, v: T) -> Self {
        self.buf[i + 1] = v;
        self.init = self.buf.clone();
        self
    }

    fn declare(mut self, len: usize) -> Self {
        self.declared = Some(len);
        self
    }

    fn p(&mut self) -> *mut T {
        match self.mode {
            Mode::Valid => self.buf[1..].as_mut_ptr(),
            Mode::Null => core::ptr::null_mut(),
            Mode::Misaligned => self.buf.as_mut_ptr().cast::<u8>().wrapping_add(1).cast(),
        }
    }

    fn c(&mut self) -> *const T {
        self.p()
    }

    fn len(&self) -> usize {
        self.declared.unwrap_or(self.buf.len() - 1)
    }

    fn data(&self) -> &[T] {
        &self.buf[1..]
    }

    fn unchanged_from(&self, k: usize) -> bool {
        self.buf[k + 1..]
            .iter()
            .zip(&self.init[k + 1..])
            .all(|(a, b)| a.bits() == b.bits())
    }

    fn untouched(&self) -> bool {
        self.buf
            .iter()
            .zip(&self.init)
            .all(|(a, b)| a.bits() == b.bits())
    }

    /// The elements written (differing from the sentinel), by index.
    fn written(&self) -> Vec<usize> {
        (0..self.buf.len() - 1)
            .filter(|&i| self.buf[i + 1].bits() != self.init[i + 1].bits())
            .collect()
    }
}

fn msg(status: i32) -> String {
    let s = unsafe { CStr::from_ptr(spharm_status_str(status)) };
    String::from(s.to_str().unwrap())
}

type Call<'a, T> = &'a dyn Fn(&mut [Arg<T>]) -> i32;

/// Runs `call` on fresh copies of `args`; checks the status and, on error, that no buffer
/// changed. Returns the buffers after the call.
fn check<T: Ffi>(args: &[Arg<T>], want: i32, what: &str, call: Call<T>) -> Vec<Arg<T>> {
    let mut a = args.to_vec();
    let st = call(&mut a);
    assert_eq!(
        st,
        want,
        "{what}: status {st} ({}), want {want} ({})",
        msg(st),
        msg(want)
    );
    if st != SPHARM_OK {
        for (i, x) in a.iter().enumerate() {
            assert!(
                x.untouched(),
                "{what}: buffer {i} written on error: {:?}",
                x.written()
            );
        }
    }
    a
}

/// Every pointer argument in turn NULL, then misaligned: the matching error, nothing written.
fn pointers<T: Ffi>(args: &[Arg<T>], what: &str, call: Call<T>) {
    for i in 0..args.len() {
        for (mode, want) in [
            (Mode::Null, SPHARM_ERR_NULL_POINTER),
            (Mode::Misaligned, SPHARM_ERR_MISALIGNED),
        ] {
            let mut a = args.to_vec();
            a[i].mode = mode;
            check(&a, want, &format!("{what}, buffer {i} {mode:?}"), call);
        }
    }
}

/// The same call with buffer `i` replaced.
fn replaced<T: Ffi>(args: &[Arg<T>], i: usize, arg: Arg<T>) -> Vec<Arg<T>> {
    let mut a = args.to_vec();
    a[i] = arg;
    a
}

/// Buffer `i` declared with a length no buffer can have (usize::MAX, and the first length
/// whose byte size passes isize::MAX): SPHARM_ERR_BAD_LENGTH, nothing read or written.
fn too_long<T: Ffi>(args: &[Arg<T>], i: usize, what: &str, call: Call<T>) {
    for len in [usize::MAX, T::TOO_LONG] {
        let a = replaced(args, i, args[i].clone().declare(len));
        check(
            &a,
            SPHARM_ERR_BAD_LENGTH,
            &format!("{what}, buffer {i} of {len}"),
            call,
        );
    }
}

/// Calls an export whose output of `n` elements is write-only with uninitialized memory:
/// Miri reports any read of it. Returns the `n` values, all of which must be written.
fn uninit_out<T: Ffi>(n: usize, call: impl FnOnce(*mut T, usize) -> i32) -> Vec<T> {
    let mut v: Vec<MaybeUninit<T>> = Vec::with_capacity(n);
    let st = call(v.as_mut_ptr().cast(), n);
    assert_eq!(st, SPHARM_OK, "{}", msg(st));
    // SAFETY: the export returned OK, which promises every one of the n elements written.
    unsafe { v.set_len(n) };
    v.iter().map(|x| unsafe { x.assume_init() }).collect()
}

fn finite<T: Ffi>(v: &[T]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn close<T: Ffi>(a: T, b: f64, tol: f64) -> bool {
    (a.to_f64() - b).abs() <= tol
}

fn tol<T: Ffi>() -> f64 {
    if core::mem::size_of::<T>() == 8 {
        1e-13
    } else {
        2e-6
    }
}

/// sqrt(1/(4 pi)).
const Y00: f64 = 0.282_094_791_773_878_1;
/// sqrt(3/(4 pi)).
const Y1: f64 = 0.488_602_511_902_919_9;
const BIG_LMAX: [u32; 3] = [65536, 1 << 31, u32::MAX];

// ---------------------------------------------------------------------------------------
// Basis
// ---------------------------------------------------------------------------------------

// spharm_eval_* takes its own closed-form path for lmax <= 2 at ordinary lengths: it and
// the recurrence beyond give spharm::eval's bits, for short, unit, long and extreme
// directions alike.
fn eval_is_the_rust_eval_bit_for_bit<T: Ffi>() {
    let tiny = T::TINY.to_f64();
    let dirs: [[f64; 3]; 6] = [
        [0.0, 0.0, 1.0],
        [0.3, -0.4, 1.2],
        [-2e3, 5e2, 1e3],
        [1e-3, 2e-3, -3e-3],
        [tiny, 0.0, tiny],
        [1e30, -1e30, 3e29],
    ];
    for d in dirs {
        let d = d.map(T::from_f64);
        for lmax in 0..=4u32 {
            let n = ((lmax + 1) * (lmax + 1)) as usize;
            let mut c = vec![T::ZERO; n];
            let mut r = vec![T::ZERO; n];
            let st = unsafe { T::c_eval(lmax, d.as_ptr(), c.as_mut_ptr(), n) };
            assert_eq!(st, SPHARM_OK, "{d:?} lmax {lmax}");
            spharm::eval(lmax as usize, d, &mut r).unwrap();
            assert_eq!(
                c.iter().map(|v| v.bits()).collect::<Vec<_>>(),
                r.iter().map(|v| v.bits()).collect::<Vec<_>>(),
                "{d:?} lmax {lmax}"
            );
        }
    }
}

fn eval<T: Ffi>() {
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [dir, out] = a else { unreachable!() };
            unsafe { T::c_eval(lmax, dir.c(), out.p(), out.len()) }
        }
    };
    let args = [Arg::input(&[0.0, 0.0, 2.0]), Arg::output(17)];
    let a = check(&args, SPHARM_OK, "eval", &call(3));
    let y = a[1].data();
    assert!(
        close(y[0], Y00, tol::<T>()) && close(y[2], Y1, tol::<T>()),
        "{y:?}"
    );
    assert_eq!(
        a[1].written(),
        (0..16).collect::<Vec<_>>(),
        "only (lmax+1)^2 written"
    );
    let y = uninit_out::<T>(16, |p, n| unsafe {
        T::c_eval(3, args[0].clone().c(), p, n)
    });
    assert!(finite(&y));
    pointers(&args, "eval", &call(3));
    too_long(&args, 1, "eval", &call(3));
    check(
        &replaced(&args, 1, Arg::output(15)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "eval short",
        &call(3),
    );
    check(
        &replaced(&args, 1, Arg::output(0)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "eval empty",
        &call(0),
    );
    check(
        &replaced(&args, 1, Arg::output(1)),
        SPHARM_OK,
        "eval lmax 0",
        &call(0),
    );
    for lmax in BIG_LMAX {
        check(
            &args,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "eval big lmax",
            &call(lmax),
        );
    }
    for (d, want) in [
        ([f64::NAN, 0.0, 1.0], SPHARM_ERR_NON_FINITE),
        ([0.0, f64::INFINITY, 1.0], SPHARM_ERR_NON_FINITE),
        ([0.0, 0.0, f64::NEG_INFINITY], SPHARM_ERR_NON_FINITE),
        ([0.0, 0.0, 0.0], SPHARM_ERR_ZERO_VECTOR),
        ([-0.0, 0.0, -0.0], SPHARM_ERR_ZERO_VECTOR),
    ] {
        check(
            &replaced(&args, 0, Arg::input(&d)),
            want,
            "eval bad dir",
            &call(3),
        );
    }
    // Subnormal and huge components are valid directions.
    let tiny = Arg::input(&[0.0, 0.0, 0.0]).with(2, T::TINY);
    let a = check(
        &replaced(&args, 0, tiny),
        SPHARM_OK,
        "eval subnormal dir",
        &call(3),
    );
    assert!(close(a[1].data()[2], Y1, tol::<T>()));
    let huge = Arg::input(&[0.0, 0.0, 0.0]).with(0, T::MAX).with(1, T::MAX);
    let a = check(
        &replaced(&args, 0, huge),
        SPHARM_OK,
        "eval huge dir",
        &call(3),
    );
    assert!(finite(&a[1].data()[..16]));
    // Checks run in order: pointers, then lengths and lmax, then values.
    let bad = [Arg::input(&[f64::NAN, 0.0, 0.0]), Arg::output(1)];
    check(&bad, SPHARM_ERR_BUFFER_TOO_SMALL, "eval order", &call(3));
    check(
        &bad,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "eval order",
        &call(u32::MAX),
    );
    let mut bad = bad.to_vec();
    bad[1].mode = Mode::Null;
    check(&bad, SPHARM_ERR_NULL_POINTER, "eval order", &call(u32::MAX));
}

fn eval_batch<T: Ffi>() {
    let call = |lmax: u32, count: usize| {
        move |a: &mut [Arg<T>]| {
            let [dirs, out] = a else { unreachable!() };
            unsafe { T::c_eval_batch(lmax, dirs.c(), count, out.p(), out.len()) }
        }
    };
    let args = [Arg::input(&[0.0, 0.0, 1.0, 3.0, 0.0, 0.0]), Arg::output(9)];
    let a = check(&args, SPHARM_OK, "eval_batch", &call(1, 2));
    let y = a[1].data();
    assert!(
        close(y[2], Y1, tol::<T>()) && close(y[4 + 3], Y1, tol::<T>()),
        "{y:?}"
    );
    assert_eq!(a[1].written().len(), 8);
    uninit_out::<T>(8, |p, n| unsafe {
        T::c_eval_batch(1, args[0].clone().c(), 2, p, n)
    });
    pointers(&args, "eval_batch", &call(1, 2));
    too_long(&args, 1, "eval_batch", &call(1, 2));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "eval_batch short",
        &call(2, 2),
    );
    // 3 * count overflows, or its byte size passes isize::MAX.
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "eval_batch count",
        &call(1, usize::MAX / 2),
    );
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "eval_batch count",
        &call(1, T::TOO_LONG / 3 + 1),
    );
    check(&args, SPHARM_OK, "eval_batch none", &call(1, 0));
    for lmax in BIG_LMAX {
        check(
            &args,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "eval_batch big lmax",
            &call(lmax, 2),
        );
    }
    // The second direction is checked before anything is written.
    let bad = Arg::input(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    check(
        &replaced(&args, 0, bad),
        SPHARM_ERR_ZERO_VECTOR,
        "eval_batch zero",
        &call(1, 2),
    );
    let bad = Arg::input(&[0.0, 0.0, 1.0, 0.0, f64::NAN, 0.0]);
    check(
        &replaced(&args, 0, bad),
        SPHARM_ERR_NON_FINITE,
        "eval_batch NaN",
        &call(1, 2),
    );
}

fn eval_l2<T: Ffi>() {
    let call = |a: &mut [Arg<T>]| {
        let [dir, out] = a else { unreachable!() };
        unsafe { T::c_eval_l2(dir.c(), out.p()) }
    };
    let args = [Arg::input(&[0.0, 0.0, 1.0]), Arg::output(10)];
    let a = check(&args, SPHARM_OK, "eval_l2", &call);
    assert_eq!(a[1].written().len(), 9);
    assert!(close(a[1].data()[2], Y1, tol::<T>()));
    uninit_out::<T>(9, |p, _| unsafe { T::c_eval_l2(args[0].clone().c(), p) });
    pointers(&args, "eval_l2", &call);
    // No value checks: NaN in is NaN out, with OK.
    let a = check(
        &replaced(&args, 0, Arg::input(&[f64::NAN, 0.0, 1.0])),
        SPHARM_OK,
        "eval_l2 NaN",
        &call,
    );
    assert!(a[1].data()[3].to_f64().is_nan());

    let call = |count: usize| {
        move |a: &mut [Arg<T>]| {
            let [dirs, out] = a else { unreachable!() };
            unsafe { T::c_eval_l2_batch(dirs.c(), count, out.p(), out.len()) }
        }
    };
    let args = [Arg::input(&[0.0, 0.0, 1.0, 1.0, 0.0, 0.0]), Arg::output(19)];
    let a = check(&args, SPHARM_OK, "eval_l2_batch", &call(2));
    assert_eq!(a[1].written().len(), 18);
    assert!(close(a[1].data()[9 + 3], Y1, tol::<T>()));
    uninit_out::<T>(18, |p, n| unsafe {
        T::c_eval_l2_batch(args[0].clone().c(), 2, p, n)
    });
    pointers(&args, "eval_l2_batch", &call(2));
    too_long(&args, 1, "eval_l2_batch", &call(2));
    check(
        &replaced(&args, 1, Arg::output(17)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "eval_l2_batch short",
        &call(2),
    );
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "eval_l2_batch count",
        &call(usize::MAX / 3 + 1),
    );
    check(&args, SPHARM_OK, "eval_l2_batch none", &call(0));

    let call = |count: usize| {
        move |a: &mut [Arg<T>]| {
            let [x, y, z, out] = a else { unreachable!() };
            unsafe { T::c_eval_l2_soa(x.c(), y.c(), z.c(), count, out.p(), out.len()) }
        }
    };
    let args = [
        Arg::input(&[0.0, 1.0]),
        Arg::input(&[0.0, 0.0]),
        Arg::input(&[1.0, 0.0]),
        Arg::output(19),
    ];
    let a = check(&args, SPHARM_OK, "eval_l2_soa", &call(2));
    assert_eq!(a[3].written().len(), 18);
    // Planes: out[k * count + i].
    assert!(
        close(a[3].data()[2 * 2], Y1, tol::<T>()) && close(a[3].data()[3 * 2 + 1], Y1, tol::<T>())
    );
    pointers(&args, "eval_l2_soa", &call(2));
    too_long(&args, 3, "eval_l2_soa", &call(2));
    check(
        &replaced(&args, 3, Arg::output(17)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "eval_l2_soa short",
        &call(2),
    );
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "eval_l2_soa count",
        &call(T::TOO_LONG),
    );
}

fn legendre<T: Ffi>() {
    type F<T> = unsafe fn(u32, i32, T, *mut T) -> i32;
    let norm: F<T> = T::c_legendre_norm;
    let plain: F<T> = T::c_legendre;
    for (name, f) in [("legendre", plain), ("legendre_norm", norm)] {
        let call = |l: u32, m: i32, x: T| {
            move |a: &mut [Arg<T>]| {
                let [out] = a else { unreachable!() };
                unsafe { f(l, m, x, out.p()) }
            }
        };
        let args = [Arg::output(2)];
        let a = check(&args, SPHARM_OK, name, &call(2, 1, T::from_f64(0.5)));
        assert_eq!(a[0].written(), [0]);
        // P_2^1(0.5) = -3 x sqrt(1 - x^2); N_2^1 = -sqrt(5/2 / 6) P_2^1.
        let p = -1.5 * 0.75f64.sqrt();
        let want = if name == "legendre" {
            p
        } else {
            -(2.5f64 / 6.0).sqrt() * p
        };
        assert!(
            close(a[0].data()[0], want, 10.0 * tol::<T>()),
            "{name}: {:?}",
            a[0].data()
        );
        uninit_out::<T>(1, |p, _| unsafe { f(2, 1, T::from_f64(0.5), p) });
        pointers(&args, name, &call(2, 1, T::from_f64(0.5)));
        for (l, m, x, want) in [
            (2, 3, 0.5, SPHARM_ERR_BAD_ORDER),
            (2, -3, 0.5, SPHARM_ERR_BAD_ORDER),
            (0, i32::MIN, 0.5, SPHARM_ERR_BAD_ORDER),
            (2, 1, 1.5, SPHARM_ERR_DOMAIN),
            (2, 1, -1.0 - 1e-6, SPHARM_ERR_DOMAIN),
            (2, 1, f64::NAN, SPHARM_ERR_NON_FINITE),
            (2, 1, f64::NEG_INFINITY, SPHARM_ERR_NON_FINITE),
            (65536, 0, 0.5, SPHARM_ERR_LMAX_TOO_LARGE),
            (u32::MAX, 0, 0.5, SPHARM_ERR_LMAX_TOO_LARGE),
        ] {
            check(
                &args,
                want,
                &format!("{name}({l}, {m}, {x})"),
                &call(l, m, T::from_f64(x)),
            );
        }
        for x in [1.0, -1.0, 0.0, -0.0] {
            check(
                &args,
                SPHARM_OK,
                &format!("{name} at {x}"),
                &call(3, -2, T::from_f64(x)),
            );
        }
    }
    // P_l^l overflows the type where N_l^l does not.
    let out = [Arg::<T>::output(1)];
    let call = |a: &mut [Arg<T>]| unsafe { T::c_legendre(200, 200, T::from_f64(0.5), a[0].p()) };
    check(&out, SPHARM_ERR_OVERFLOW, "legendre overflow", &call);
    let call =
        |a: &mut [Arg<T>]| unsafe { T::c_legendre_norm(200, 200, T::from_f64(0.5), a[0].p()) };
    check(&out, SPHARM_OK, "legendre_norm at l = 200", &call);
}

fn complex<T: Ffi>() {
    let call = |l: u32, m: i32, theta: f64, phi: f64| {
        move |a: &mut [Arg<T>]| {
            let [re, im] = a else { unreachable!() };
            unsafe { T::c_complex(l, m, T::from_f64(theta), T::from_f64(phi), re.p(), im.p()) }
        }
    };
    let args = [Arg::output(1), Arg::output(1)];
    // Y_1^1(pi/2, 0) = -sqrt(3/(8 pi)).
    let a = check(
        &args,
        SPHARM_OK,
        "complex",
        &call(1, 1, core::f64::consts::FRAC_PI_2, 0.0),
    );
    assert!(close(
        a[0].data()[0],
        -(3.0 / (8.0 * core::f64::consts::PI)).sqrt(),
        tol::<T>()
    ));
    assert!(close(a[1].data()[0], 0.0, tol::<T>()));
    pointers(&args, "complex", &call(1, 1, 0.5, 0.5));
    for (l, m, theta, phi, want) in [
        (1, 2, 0.5, 0.0, SPHARM_ERR_BAD_ORDER),
        (1, 1, -0.1, 0.0, SPHARM_ERR_DOMAIN),
        (1, 1, 3.2, 0.0, SPHARM_ERR_DOMAIN),
        (1, 1, f64::NAN, 0.0, SPHARM_ERR_NON_FINITE),
        (1, 1, 0.5, f64::INFINITY, SPHARM_ERR_NON_FINITE),
        (65536, 0, 0.5, 0.0, SPHARM_ERR_LMAX_TOO_LARGE),
    ] {
        check(
            &args,
            want,
            &format!("complex({l}, {m}, {theta}, {phi})"),
            &call(l, m, theta, phi),
        );
    }
    // Azimuths up to 2^20 pi/2 give finite values of the right modulus; beyond, DOMAIN.
    let a = check(
        &args,
        SPHARM_OK,
        "complex large phi",
        &call(3, -3, 0.5, 1.6e6),
    );
    let b = check(&args, SPHARM_OK, "complex phi 0", &call(3, -3, 0.5, 0.0));
    let modulus = |a: &[Arg<T>]| a[0].data()[0].to_f64().hypot(a[1].data()[0].to_f64());
    assert!(finite(a[0].data()) && finite(a[1].data()));
    assert!((modulus(&a) - modulus(&b)).abs() <= tol::<T>());
    for phi in [-1.7e6, T::MAX.to_f64()] {
        check(
            &args,
            SPHARM_ERR_DOMAIN,
            "complex huge phi",
            &call(3, -3, 0.5, phi),
        );
    }
}

// ---------------------------------------------------------------------------------------
// Lighting
// ---------------------------------------------------------------------------------------

fn lambert<T: Ffi>() {
    let call = |l: u32| move |a: &mut [Arg<T>]| unsafe { T::c_lambert(l, a[0].p()) };
    let args = [Arg::output(1)];
    let a = check(&args, SPHARM_OK, "lambert", &call(0));
    assert!(close(a[0].data()[0], core::f64::consts::PI, tol::<T>()));
    pointers(&args, "lambert", &call(2));
    check(&args, SPHARM_ERR_LMAX_TOO_LARGE, "lambert", &call(65536));
    check(
        &args,
        SPHARM_OK,
        "lambert 65535",
        &call(if cfg!(miri) { 40 } else { 65535 }),
    );

    let call = |albedo: T, e: T| {
        move |a: &mut [Arg<T>]| unsafe { T::c_lambert_exit_radiance(albedo, e, a[0].p()) }
    };
    let one = T::from_f64(1.0);
    let a = check(
        &args,
        SPHARM_OK,
        "exit radiance",
        &call(one, T::from_f64(core::f64::consts::PI)),
    );
    assert!(close(a[0].data()[0], 1.0, tol::<T>()));
    pointers(&args, "exit radiance", &call(one, one));
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "exit radiance NaN",
        &call(T::NAN, one),
    );
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "exit radiance Inf",
        &call(one, T::INF),
    );
}

fn irradiance<T: Ffi>() {
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [light, normal, out] = a else {
                unreachable!()
            };
            unsafe { T::c_irradiance(lmax, light.c(), light.len(), normal.c(), out.p()) }
        }
    };
    let sky = (4.0 * core::f64::consts::PI).sqrt();
    let args = [
        Arg::input(&[sky, 0.0, 0.0, 0.0]),
        Arg::input(&[0.3, -0.2, 0.9]),
        Arg::output(1),
    ];
    let a = check(&args, SPHARM_OK, "irradiance", &call(1));
    assert!(close(
        a[2].data()[0],
        core::f64::consts::PI,
        10.0 * tol::<T>()
    ));
    pointers(&args, "irradiance", &call(1));
    too_long(&args, 0, "irradiance", &call(1));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "irradiance short",
        &call(2),
    );
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "irradiance lmax",
        &call(65536),
    );
    let nan_light = Arg::input(&[sky, 0.0, f64::NAN, 0.0]);
    check(
        &replaced(&args, 0, nan_light),
        SPHARM_ERR_NON_FINITE,
        "irradiance NaN light",
        &call(1),
    );
    check(
        &replaced(&args, 1, Arg::input(&[0.0; 3])),
        SPHARM_ERR_ZERO_VECTOR,
        "irradiance zero",
        &call(1),
    );
    check(
        &replaced(&args, 1, Arg::input(&[f64::INFINITY, 0.0, 0.0])),
        SPHARM_ERR_NON_FINITE,
        "irradiance Inf",
        &call(1),
    );

    let call = |lmax: u32, count: usize| {
        move |a: &mut [Arg<T>]| {
            let [light, normals, out] = a else {
                unreachable!()
            };
            unsafe {
                T::c_irradiance_batch(
                    lmax,
                    light.c(),
                    light.len(),
                    normals.c(),
                    count,
                    out.p(),
                    out.len(),
                )
            }
        }
    };
    let args = [
        Arg::input(&[sky, 0.0, 0.0, 0.0]),
        Arg::input(&[0.0, 0.0, 1.0, 1.0, 1.0, 0.0]),
        Arg::output(3),
    ];
    let a = check(&args, SPHARM_OK, "irradiance_batch", &call(1, 2));
    assert_eq!(a[2].written(), [0, 1]);
    assert!(close(
        a[2].data()[1],
        core::f64::consts::PI,
        10.0 * tol::<T>()
    ));
    uninit_out::<T>(2, |p, n| unsafe {
        let (mut l, mut d) = (args[0].clone(), args[1].clone());
        T::c_irradiance_batch(1, l.c(), 4, d.c(), 2, p, n)
    });
    pointers(&args, "irradiance_batch", &call(1, 2));
    too_long(&args, 0, "irradiance_batch", &call(1, 2));
    too_long(&args, 2, "irradiance_batch", &call(1, 2));
    check(
        &replaced(&args, 2, Arg::output(1)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "irradiance_batch out",
        &call(1, 2),
    );
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "irradiance_batch light",
        &call(2, 2),
    );
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "irradiance_batch count",
        &call(1, usize::MAX / 2),
    );
    let bad = Arg::input(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    check(
        &replaced(&args, 1, bad),
        SPHARM_ERR_ZERO_VECTOR,
        "irradiance_batch zero",
        &call(1, 2),
    );

    // The l <= 2 RGB fast paths: no value checks.
    let call = |a: &mut [Arg<T>]| {
        let [light, normal, out] = a else {
            unreachable!()
        };
        unsafe { T::c_irradiance_l2_rgb(light.c(), normal.c(), out.p()) }
    };
    let mut rgb = [0.0; 27];
    rgb[0] = sky;
    rgb[9] = 2.0 * sky;
    let args = [
        Arg::input(&rgb),
        Arg::input(&[0.0, 0.0, 1.0]),
        Arg::output(4),
    ];
    let a = check(&args, SPHARM_OK, "irradiance_l2_rgb", &call);
    assert_eq!(a[2].written(), [0, 1, 2]);
    assert!(close(
        a[2].data()[1],
        2.0 * core::f64::consts::PI,
        10.0 * tol::<T>()
    ));
    uninit_out::<T>(3, |p, _| unsafe {
        let (mut l, mut n) = (args[0].clone(), args[1].clone());
        T::c_irradiance_l2_rgb(l.c(), n.c(), p)
    });
    pointers(&args, "irradiance_l2_rgb", &call);

    let call = |count: usize| {
        move |a: &mut [Arg<T>]| {
            let [light, normals, out] = a else {
                unreachable!()
            };
            unsafe {
                T::c_irradiance_l2_rgb_batch(light.c(), normals.c(), count, out.p(), out.len())
            }
        }
    };
    let args = [
        Arg::input(&rgb),
        Arg::input(&[0.0, 0.0, 1.0, 0.0, 1.0, 0.0]),
        Arg::output(7),
    ];
    let a = check(&args, SPHARM_OK, "irradiance_l2_rgb_batch", &call(2));
    assert_eq!(a[2].written().len(), 6);
    pointers(&args, "irradiance_l2_rgb_batch", &call(2));
    too_long(&args, 2, "irradiance_l2_rgb_batch", &call(2));
    check(
        &replaced(&args, 2, Arg::output(5)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "irradiance_l2_rgb_batch short",
        &call(2),
    );
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "irradiance_l2_rgb_batch count",
        &call(usize::MAX / 3 + 1),
    );
}

fn project_lights<T: Ffi>() {
    // (name, the call with its two or three value parameters, valid values, invalid ones)
    type Light<T> = fn(u32, *const T, [T; 3], *mut T, usize) -> i32;
    type Bad = &'static [([f64; 3], i32)];
    let lights: [(&str, Light<T>, [f64; 3], Bad); 4] = [
        (
            "project_directional",
            |l, d, v, c, n| unsafe { T::c_project_directional(l, d, v[0], c, n) },
            [2.0, 0.0, 0.0],
            &[
                ([f64::NAN, 0.0, 0.0], SPHARM_ERR_NON_FINITE),
                ([f64::INFINITY, 0.0, 0.0], SPHARM_ERR_NON_FINITE),
            ],
        ),
        (
            "project_cone",
            |l, d, v, c, n| unsafe { T::c_project_cone(l, d, v[0], v[1], c, n) },
            [0.3, 1.5, 0.0],
            &[
                ([0.0, 1.0, 0.0], SPHARM_ERR_DOMAIN),
                ([-0.1, 1.0, 0.0], SPHARM_ERR_DOMAIN),
                ([3.2, 1.0, 0.0], SPHARM_ERR_DOMAIN),
                ([f64::NAN, 1.0, 0.0], SPHARM_ERR_NON_FINITE),
                ([0.3, f64::INFINITY, 0.0], SPHARM_ERR_NON_FINITE),
            ],
        ),
        (
            "project_sphere_light",
            |l, d, v, c, n| unsafe { T::c_project_sphere_light(l, d, v[0], v[1], v[2], c, n) },
            [1.0, 4.0, 2.0],
            &[
                ([4.0, 4.0, 1.0], SPHARM_ERR_DOMAIN),
                ([0.0, 4.0, 1.0], SPHARM_ERR_DOMAIN),
                ([-1.0, 4.0, 1.0], SPHARM_ERR_DOMAIN),
                ([1.0, f64::NAN, 1.0], SPHARM_ERR_NON_FINITE),
                ([1.0, 4.0, f64::NEG_INFINITY], SPHARM_ERR_NON_FINITE),
            ],
        ),
        (
            "project_hemisphere",
            |l, d, v, c, n| unsafe { T::c_project_hemisphere(l, d, v[0], v[1], c, n) },
            [1.0, 0.2, 0.0],
            &[
                ([f64::NAN, 0.2, 0.0], SPHARM_ERR_NON_FINITE),
                ([1.0, f64::INFINITY, 0.0], SPHARM_ERR_NON_FINITE),
            ],
        ),
    ];
    for (name, f, good, bad) in lights {
        let call = |lmax: u32, v: [f64; 3]| {
            move |a: &mut [Arg<T>]| {
                let [dir, coeffs] = a else { unreachable!() };
                f(lmax, dir.c(), v.map(T::from_f64), coeffs.p(), coeffs.len())
            }
        };
        // coeffs is read and written: start from values, not sentinels.
        let coeffs = Arg::input(&[0.5; 17]);
        let args = [Arg::input(&[0.0, 0.0, 3.0]), coeffs];
        let a = check(&args, SPHARM_OK, name, &call(3, good));
        assert!(finite(a[1].data()), "{name}: {:?}", a[1].data());
        assert_eq!(
            a[1].data()[16].to_f64(),
            0.5,
            "{name}: wrote past (lmax+1)^2"
        );
        assert!(a[1].data()[0].to_f64() != 0.5, "{name}: band 0 unchanged");
        pointers(&args, name, &call(3, good));
        too_long(&args, 1, name, &call(3, good));
        check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call(4, good));
        check(&args, SPHARM_ERR_LMAX_TOO_LARGE, name, &call(65536, good));
        for &(v, want) in bad {
            check(&args, want, &format!("{name} {v:?}"), &call(3, v));
        }
        check(
            &replaced(&args, 0, Arg::input(&[0.0; 3])),
            SPHARM_ERR_ZERO_VECTOR,
            name,
            &call(3, good),
        );
        check(
            &replaced(&args, 0, Arg::input(&[0.0, f64::NAN, 1.0])),
            SPHARM_ERR_NON_FINITE,
            name,
            &call(3, good),
        );
    }
}

fn project_ambient<T: Ffi>() {
    let call = |lmax: u32, r: T| {
        move |a: &mut [Arg<T>]| unsafe { T::c_project_ambient(lmax, r, a[0].p(), a[0].len()) }
    };
    let args = [Arg::input(&[0.5; 10])];
    let a = check(
        &args,
        SPHARM_OK,
        "project_ambient",
        &call(2, T::from_f64(2.0)),
    );
    let want = 0.5 + 2.0 * (4.0 * core::f64::consts::PI).sqrt();
    assert!(
        close(a[0].data()[0], want, 10.0 * tol::<T>()),
        "{:?}",
        a[0].data()
    );
    assert_eq!(a[0].written(), [0], "only L_00 changes");
    pointers(&args, "project_ambient", &call(2, T::ONE));
    too_long(&args, 0, "project_ambient", &call(2, T::ONE));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "project_ambient short",
        &call(3, T::ONE),
    );
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "project_ambient lmax",
        &call(65536, T::ONE),
    );
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "project_ambient NaN",
        &call(2, T::NAN),
    );
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "project_ambient Inf",
        &call(2, T::INF),
    );
}

/// The callbacks' context: what they return, and what they saw.
struct Ctx {
    /// Returned by call number `bad_at` (counting from 0), `good` otherwise.
    bad: f64,
    bad_at: usize,
    calls: usize,
    /// Set when a callback saw a non-unit direction or an x outside [-1, 1].
    out_of_domain: bool,
}

impl Ctx {
    fn new(bad: f64, bad_at: usize) -> Self {
        Ctx {
            bad,
            bad_at,
            calls: 0,
            out_of_domain: false,
        }
    }
    fn value(&mut self, good: f64) -> f64 {
        let v = if self.calls == self.bad_at {
            self.bad
        } else {
            good
        };
        self.calls += 1;
        v
    }
}

unsafe extern "C" fn kernel<T: Ffi>(x: T, ctx: *mut c_void) -> T {
    // SAFETY: every test passes a live Ctx (or NULL, answered with a constant).
    let Some(ctx) = (unsafe { ctx.cast::<Ctx>().as_mut() }) else {
        return T::ONE;
    };
    let x = x.to_f64();
    ctx.out_of_domain |= !(-1.0..=1.0).contains(&x);
    T::from_f64(ctx.value(x * x))
}

unsafe extern "C" fn dir_fn<T: Ffi>(d: *const T, ctx: *mut c_void) -> T {
    // SAFETY: the library passes 3 readable values; ctx as in `kernel`.
    let d = unsafe { [*d, *d.add(1), *d.add(2)] }.map(|c| c.to_f64());
    let Some(ctx) = (unsafe { ctx.cast::<Ctx>().as_mut() }) else {
        return T::ONE;
    };
    let n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    ctx.out_of_domain |= (n2 - 1.0).abs() > 1e-5;
    T::from_f64(ctx.value(d[2]))
}

fn zonal_coeffs<T: Ffi>() {
    let call = |lmax: u32, k: Kernel<T>, ctx: *mut Ctx| {
        move |a: &mut [Arg<T>]| unsafe {
            T::c_zonal_coeffs(lmax, k, ctx.cast(), a[0].p(), a[0].len())
        }
    };
    let args = [Arg::output(4)];
    let mut ctx = Ctx::new(0.0, usize::MAX);
    let a = check(
        &args,
        SPHARM_OK,
        "zonal_coeffs",
        &call(2, Some(kernel::<T>), &mut ctx),
    );
    assert_eq!(a[0].written(), [0, 1, 2]);
    assert!(!ctx.out_of_domain && ctx.calls > 0);
    // k(x) = x^2 = P_0/3 + 2 P_2/3: k_0 = 2 pi (2/3) Y_00... k_1 = 0.
    assert!(close(a[0].data()[1], 0.0, tol::<T>()));
    uninit_out::<T>(3, |p, n| unsafe {
        T::c_zonal_coeffs(2, Some(kernel::<T>), core::ptr::null_mut(), p, n)
    });
    pointers(
        &args,
        "zonal_coeffs",
        &call(2, Some(kernel::<T>), core::ptr::null_mut()),
    );
    too_long(
        &args,
        0,
        "zonal_coeffs",
        &call(2, Some(kernel::<T>), core::ptr::null_mut()),
    );
    check(
        &args,
        SPHARM_ERR_NULL_POINTER,
        "zonal_coeffs NULL k",
        &call(2, None, core::ptr::null_mut()),
    );
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "zonal_coeffs short",
        &call(4, Some(kernel::<T>), core::ptr::null_mut()),
    );
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "zonal_coeffs lmax",
        &call(65536, Some(kernel::<T>), core::ptr::null_mut()),
    );
    // Garbage from the callback, at the first, a middle and the last call of the check pass.
    // (Each case computes the 66-node quadrature: under Miri, three cases only.)
    let cases: &[(f64, usize)] = if cfg!(miri) {
        &[(f64::NAN, 0), (f64::INFINITY, 7), (f64::NEG_INFINITY, 65)]
    } else {
        &[
            (f64::NAN, 0),
            (f64::NAN, 7),
            (f64::NAN, 65),
            (f64::INFINITY, 0),
            (f64::INFINITY, 65),
            (f64::NEG_INFINITY, 7),
            (f64::NEG_INFINITY, 65),
        ]
    };
    for &(bad, bad_at) in cases {
        let mut ctx = Ctx::new(bad, bad_at);
        check(
            &args,
            SPHARM_ERR_CALLBACK,
            "zonal_coeffs garbage",
            &call(2, Some(kernel::<T>), &mut ctx),
        );
    }
    // Finite garbage is a valid kernel value.
    let mut ctx = Ctx::new(1e30, 3);
    let a = check(
        &args,
        SPHARM_OK,
        "zonal_coeffs huge",
        &call(2, Some(kernel::<T>), &mut ctx),
    );
    assert!(finite(&a[0].data()[..3]));
}

fn project_fn<T: Ffi>() {
    let call = |lmax: u32, nodes: u32, f: DirFn<T>, ctx: *mut Ctx| {
        move |a: &mut [Arg<T>]| unsafe {
            T::c_project_fn(lmax, nodes, f, ctx.cast(), a[0].p(), a[0].len())
        }
    };
    let args = [Arg::output(5)];
    let mut ctx = Ctx::new(0.0, usize::MAX);
    // f = z = sqrt(4 pi/3) Y_{1,0}.
    let a = check(
        &args,
        SPHARM_OK,
        "project_fn",
        &call(1, 3, Some(dir_fn::<T>), &mut ctx),
    );
    assert_eq!(a[0].written().len(), 4);
    assert!(close(
        a[0].data()[2],
        (4.0 * core::f64::consts::PI / 3.0).sqrt(),
        10.0 * tol::<T>()
    ));
    assert!(!ctx.out_of_domain);
    // 2 nodes^2 calls to check every value, then 2 nodes^2 for the one sweep of orders.
    assert_eq!(ctx.calls, 2 * (2 * 3 * 3));
    uninit_out::<T>(4, |p, n| unsafe {
        T::c_project_fn(1, 2, Some(dir_fn::<T>), core::ptr::null_mut(), p, n)
    });
    pointers(
        &args,
        "project_fn",
        &call(1, 2, Some(dir_fn::<T>), core::ptr::null_mut()),
    );
    too_long(
        &args,
        0,
        "project_fn",
        &call(1, 2, Some(dir_fn::<T>), core::ptr::null_mut()),
    );
    check(
        &args,
        SPHARM_ERR_NULL_POINTER,
        "project_fn NULL f",
        &call(1, 2, None, core::ptr::null_mut()),
    );
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "project_fn short",
        &call(2, 2, Some(dir_fn::<T>), core::ptr::null_mut()),
    );
    for nodes in [0, (1 << 24) + 1, u32::MAX] {
        check(
            &args,
            SPHARM_ERR_DOMAIN,
            "project_fn nodes",
            &call(1, nodes, Some(dir_fn::<T>), core::ptr::null_mut()),
        );
    }
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "project_fn lmax",
        &call(65536, 2, Some(dir_fn::<T>), core::ptr::null_mut()),
    );
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for bad_at in [0, 5, 2 * 2 * 2 - 1] {
            let mut ctx = Ctx::new(bad, bad_at);
            check(
                &args,
                SPHARM_ERR_CALLBACK,
                "project_fn garbage",
                &call(1, 2, Some(dir_fn::<T>), &mut ctx),
            );
        }
    }
}

// Every value is checked before anything is written (2 nodes^2 calls), then each sweep of
// orders calls f again at every point: garbage while checking leaves out untouched, garbage
// later (a callback that changes its answer) may leave it partly written (documented), with
// the error.
#[cfg(not(miri))]
fn project_fn_passes<T: Ffi>() {
    let n = 17 * 17;
    let args = [Arg::output(n)];
    let call = |ctx: *mut Ctx| {
        move |a: &mut [Arg<T>]| unsafe {
            T::c_project_fn(16, 9, Some(dir_fn::<T>), ctx.cast(), a[0].p(), a[0].len())
        }
    };
    let per_pass = 2 * 9 * 9;
    let mut ctx = Ctx::new(f64::NAN, per_pass - 1);
    check(
        &args,
        SPHARM_ERR_CALLBACK,
        "project_fn first pass",
        &call(&mut ctx),
    );
    let mut ctx = Ctx::new(f64::NAN, per_pass + 3);
    let mut a = args.to_vec();
    assert_eq!(call(&mut ctx)(&mut a), SPHARM_ERR_CALLBACK);
    let mut ctx = Ctx::new(0.0, usize::MAX);
    let a = check(&args, SPHARM_OK, "project_fn two passes", &call(&mut ctx));
    // The check, then one sweep per pass of the outputs: one for doubles (17 orders fit one
    // sweep), a few for floats.
    if core::mem::size_of::<T>() == 8 {
        assert_eq!(ctx.calls, 2 * per_pass);
    } else {
        assert!(ctx.calls.is_multiple_of(per_pass) && ctx.calls > 2 * per_pass);
    }
    assert!(finite(a[0].data()));
}

fn convolve_and_windows<T: Ffi>() {
    type Apply<T> = unsafe fn(u32, *mut T, usize, *const T, usize) -> i32;
    let conv: Apply<T> = T::c_convolve;
    let window: Apply<T> = T::c_apply_window;
    for (name, f) in [("convolve", conv), ("apply_window", window)] {
        let call = |lmax: u32| {
            move |a: &mut [Arg<T>]| {
                let [coeffs, k] = a else { unreachable!() };
                unsafe { f(lmax, coeffs.p(), coeffs.len(), k.c(), k.len()) }
            }
        };
        let args = [Arg::input(&[1.0; 5]), Arg::input(&[1.0, 0.5, 0.25])];
        let a = check(&args, SPHARM_OK, name, &call(1));
        assert_eq!(
            a[0].data()[4].to_f64(),
            1.0,
            "{name}: wrote past (lmax+1)^2"
        );
        pointers(&args, name, &call(1));
        too_long(&args, 0, name, &call(1));
        too_long(&args, 1, name, &call(1));
        check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call(2));
        check(
            &replaced(&args, 1, Arg::input(&[1.0])),
            SPHARM_ERR_BUFFER_TOO_SMALL,
            name,
            &call(1),
        );
        check(&args, SPHARM_ERR_LMAX_TOO_LARGE, name, &call(65536));
        check(
            &replaced(&args, 1, Arg::input(&[1.0, f64::NAN])),
            SPHARM_ERR_NON_FINITE,
            name,
            &call(1),
        );
    }
    // apply_window also refuses non-finite coefficients.
    let call = |a: &mut [Arg<T>]| {
        let [coeffs, k] = a else { unreachable!() };
        unsafe { T::c_apply_window(1, coeffs.p(), coeffs.len(), k.c(), k.len()) }
    };
    let args = [
        Arg::input(&[1.0, 1.0, f64::INFINITY, 1.0]),
        Arg::input(&[1.0, 0.5]),
    ];
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "apply_window Inf coefficient",
        &call,
    );

    type Window<T> = fn(u32, u32, T, *mut T, usize) -> i32;
    let windows: [(&str, Window<T>); 4] = [
        ("hann_window", |l, c, _, o, n| unsafe {
            T::c_hann_window(l, c, o, n)
        }),
        ("lanczos_window", |l, c, _, o, n| unsafe {
            T::c_lanczos_window(l, c, o, n)
        }),
        ("cesaro_window", |l, c, d, o, n| unsafe {
            T::c_cesaro_window(l, c, d, o, n)
        }),
        ("non_negative_delta_window", |l, _, _, o, n| unsafe {
            T::c_non_negative_delta_window(l, o, n)
        }),
    ];
    for (name, f) in windows {
        let call = |lmax: u32, cutoff: u32, delta: f64| {
            move |a: &mut [Arg<T>]| f(lmax, cutoff, T::from_f64(delta), a[0].p(), a[0].len())
        };
        let args = [Arg::output(4)];
        let a = check(&args, SPHARM_OK, name, &call(2, 2, 2.0));
        assert_eq!(a[0].written(), [0, 1, 2], "{name}");
        assert_eq!(a[0].data()[0].to_f64(), 1.0, "{name}: w_0");
        assert!(
            a[0].data()[..3]
                .iter()
                .all(|w| (0.0..=1.0).contains(&w.to_f64())),
            "{name}"
        );
        uninit_out::<T>(3, |p, n| f(2, 2, T::from_f64(2.0), p, n));
        pointers(&args, name, &call(2, 2, 2.0));
        too_long(&args, 0, name, &call(2, 2, 2.0));
        check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call(4, 2, 2.0));
        check(&args, SPHARM_ERR_LMAX_TOO_LARGE, name, &call(65536, 2, 2.0));
        // (The non-negative window ignores the cutoff and costs a search: not under Miri.)
        if !(cfg!(miri) && name == "non_negative_delta_window") {
            check(
                &args,
                SPHARM_OK,
                &format!("{name} cutoff 0"),
                &call(2, 0, 2.0),
            );
            check(
                &args,
                SPHARM_OK,
                &format!("{name} cutoff max"),
                &call(2, u32::MAX, 2.0),
            );
        }
    }
    let call = |delta: f64| {
        move |a: &mut [Arg<T>]| unsafe {
            T::c_cesaro_window(2, 2, T::from_f64(delta), a[0].p(), a[0].len())
        }
    };
    let args = [Arg::output(3)];
    check(&args, SPHARM_ERR_NON_FINITE, "cesaro NaN", &call(f64::NAN));
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "cesaro Inf",
        &call(f64::INFINITY),
    );
    check(&args, SPHARM_ERR_DOMAIN, "cesaro negative", &call(-0.5));
    let call =
        |a: &mut [Arg<T>]| unsafe { T::c_non_negative_delta_window(257, a[0].p(), a[0].len()) };
    check(
        &[Arg::output(300)],
        SPHARM_ERR_LMAX_TOO_LARGE,
        "non_negative_delta_window 257",
        &call,
    );
}

// ---------------------------------------------------------------------------------------
// Projection of images and samples
// ---------------------------------------------------------------------------------------

fn project_images<T: Ffi>() {
    let call = |lmax: u32, w: u32, h: u32, c: usize| {
        move |a: &mut [Arg<T>]| {
            let [pixels, out] = a else { unreachable!() };
            unsafe { T::c_project_equirect(lmax, w, h, pixels.c(), c, out.p(), out.len()) }
        }
    };
    let args = [Arg::input(&[1.0; 4 * 2 * 2]), Arg::output(9)];
    let a = check(&args, SPHARM_OK, "equirect", &call(1, 4, 2, 2));
    assert_eq!(a[1].written().len(), 8);
    assert!(close(
        a[1].data()[0],
        (4.0 * core::f64::consts::PI).sqrt(),
        1e-5
    ));
    uninit_out::<T>(8, |p, n| unsafe {
        T::c_project_equirect(1, 4, 2, args[0].clone().c(), 2, p, n)
    });
    pointers(&args, "equirect", &call(1, 4, 2, 2));
    too_long(&args, 1, "equirect", &call(1, 4, 2, 2));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "equirect out",
        &call(2, 4, 2, 2),
    );
    for (w, h, c) in [
        (0, 2, 1),
        (4, 0, 1),
        (4, 2, 0),
        (u32::MAX, u32::MAX, usize::MAX),
    ] {
        check(
            &args,
            SPHARM_ERR_BAD_IMAGE,
            "equirect dims",
            &call(1, w, h, c),
        );
    }
    // A pixel count that fits size_t but no buffer (with a 32-bit size_t, (2^32-1)^2
    // already overflows, so a smaller image there).
    let (w, h) = if cfg!(target_pointer_width = "64") {
        (u32::MAX, u32::MAX)
    } else {
        (65535, 16384)
    };
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "equirect huge",
        &call(1, w, h, 1),
    );
    check(
        &args,
        SPHARM_ERR_BAD_IMAGE,
        "equirect overflow",
        &call(1, u32::MAX, u32::MAX, 2),
    );
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "equirect lmax",
        &call(65536, 4, 2, 2),
    );
    let bad = Arg::input(&[1.0; 16]).with(9, T::NAN);
    check(
        &replaced(&args, 0, bad),
        SPHARM_ERR_NON_FINITE,
        "equirect NaN",
        &call(1, 4, 2, 2),
    );

    let call = |lmax: u32, size: u32, c: usize| {
        move |a: &mut [Arg<T>]| {
            let [faces, out] = a else { unreachable!() };
            unsafe { T::c_project_cubemap(lmax, size, faces.c(), c, out.p(), out.len()) }
        }
    };
    let args = [Arg::input(&[2.0; 6 * 2 * 2]), Arg::output(5)];
    let a = check(&args, SPHARM_OK, "cubemap", &call(1, 2, 1));
    assert_eq!(a[1].written().len(), 4);
    assert!(close(
        a[1].data()[0],
        2.0 * (4.0 * core::f64::consts::PI).sqrt(),
        1e-5
    ));
    pointers(&args, "cubemap", &call(1, 2, 1));
    too_long(&args, 1, "cubemap", &call(1, 2, 1));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "cubemap out",
        &call(2, 2, 1),
    );
    for (s, c) in [(0, 1), (2, 0), (u32::MAX, usize::MAX)] {
        check(&args, SPHARM_ERR_BAD_IMAGE, "cubemap dims", &call(1, s, c));
    }
    // 6 size^2 texels fit size_t but no buffer.
    let size = if cfg!(target_pointer_width = "64") {
        1 << 30
    } else {
        1 << 14
    };
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "cubemap huge",
        &call(1, size, 1),
    );
    let bad = Arg::input(&[2.0; 24]).with(23, T::INF);
    check(
        &replaced(&args, 0, bad),
        SPHARM_ERR_NON_FINITE,
        "cubemap Inf",
        &call(1, 2, 1),
    );

    let call = |lmax: u32, count: usize| {
        move |a: &mut [Arg<T>]| {
            let [dirs, values, weights, out] = a else {
                unreachable!()
            };
            unsafe {
                T::c_project_samples(
                    lmax,
                    dirs.c(),
                    values.c(),
                    weights.c(),
                    count,
                    out.p(),
                    out.len(),
                )
            }
        }
    };
    let args = [
        Arg::input(&[0.0, 0.0, 2.0, 0.0, 1.0, 0.0]),
        Arg::input(&[1.0, 2.0]),
        Arg::input(&[0.5, 0.25]),
        Arg::output(5),
    ];
    let a = check(&args, SPHARM_OK, "samples", &call(1, 2));
    assert_eq!(a[3].written().len(), 4);
    // out_k = 0.5 Y_k(+z) + 0.5 Y_k(+y).
    assert!(
        close(a[3].data()[2], 0.5 * Y1, tol::<T>()) && close(a[3].data()[1], 0.5 * Y1, tol::<T>())
    );
    pointers(&args, "samples", &call(1, 2));
    too_long(&args, 3, "samples", &call(1, 2));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "samples out",
        &call(2, 2),
    );
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "samples count",
        &call(1, usize::MAX / 2),
    );
    check(
        &replaced(&args, 2, Arg::input(&[0.5, f64::NAN])),
        SPHARM_ERR_NON_FINITE,
        "samples NaN weight",
        &call(1, 2),
    );
    check(
        &replaced(&args, 1, Arg::input(&[f64::INFINITY, 1.0])),
        SPHARM_ERR_NON_FINITE,
        "samples Inf value",
        &call(1, 2),
    );
    check(
        &replaced(&args, 0, Arg::input(&[0.0, 0.0, 2.0, 0.0, 0.0, 0.0])),
        SPHARM_ERR_ZERO_VECTOR,
        "samples zero dir",
        &call(1, 2),
    );
}

// ---------------------------------------------------------------------------------------
// Coefficient vectors, rotation, packing, conversions
// ---------------------------------------------------------------------------------------

fn coefficient_ops<T: Ffi>() {
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [x, y, out] = a else { unreachable!() };
            unsafe { T::c_dot(lmax, x.c(), x.len(), y.c(), y.len(), out.p()) }
        }
    };
    let args = [
        Arg::input(&[1.0, 2.0, 3.0, 4.0, 9.0]),
        Arg::input(&[1.0; 4]),
        Arg::output(1),
    ];
    let a = check(&args, SPHARM_OK, "dot", &call(1));
    assert_eq!(a[2].data()[0].to_f64(), 10.0);
    pointers(&args, "dot", &call(1));
    too_long(&args, 0, "dot", &call(1));
    too_long(&args, 1, "dot", &call(1));
    check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, "dot short", &call(2));
    check(&args, SPHARM_ERR_LMAX_TOO_LARGE, "dot lmax", &call(65536));

    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [x, y] = a else { unreachable!() };
            unsafe { T::c_add(lmax, x.p(), x.len(), y.c(), y.len()) }
        }
    };
    let args = [
        Arg::input(&[1.0, 2.0, 3.0, 4.0, 9.0]),
        Arg::input(&[1.0; 4]),
    ];
    let a = check(&args, SPHARM_OK, "add", &call(1));
    assert_eq!(
        a[0].data().iter().map(|v| v.to_f64()).collect::<Vec<_>>(),
        [2.0, 3.0, 4.0, 5.0, 9.0]
    );
    pointers(&args, "add", &call(1));
    too_long(&args, 0, "add", &call(1));
    too_long(&args, 1, "add", &call(1));
    check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, "add short", &call(2));

    let call = |lmax: u32, s: T| {
        move |a: &mut [Arg<T>]| unsafe { T::c_scale(lmax, a[0].p(), a[0].len(), s) }
    };
    let args = [Arg::input(&[1.0, 2.0, 3.0, 4.0, 9.0])];
    let a = check(&args, SPHARM_OK, "scale", &call(1, T::from_f64(2.0)));
    assert_eq!(a[0].data()[3].to_f64(), 8.0);
    assert_eq!(a[0].data()[4].to_f64(), 9.0);
    pointers(&args, "scale", &call(1, T::ONE));
    too_long(&args, 0, "scale", &call(1, T::ONE));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "scale short",
        &call(2, T::ONE),
    );
    check(&args, SPHARM_ERR_NON_FINITE, "scale NaN", &call(1, T::NAN));
    check(&args, SPHARM_ERR_NON_FINITE, "scale Inf", &call(1, T::INF));

    let call = |lmax: u32, t: T| {
        move |a: &mut [Arg<T>]| {
            let [x, y] = a else { unreachable!() };
            unsafe { T::c_lerp(lmax, x.p(), x.len(), y.c(), y.len(), t) }
        }
    };
    let args = [
        Arg::input(&[0.0, 2.0, 4.0, 6.0, 9.0]),
        Arg::input(&[2.0; 4]),
    ];
    let a = check(&args, SPHARM_OK, "lerp", &call(1, T::from_f64(0.5)));
    assert_eq!(
        a[0].data().iter().map(|v| v.to_f64()).collect::<Vec<_>>(),
        [1.0, 2.0, 3.0, 4.0, 9.0]
    );
    pointers(&args, "lerp", &call(1, T::HALF));
    too_long(&args, 0, "lerp", &call(1, T::HALF));
    too_long(&args, 1, "lerp", &call(1, T::HALF));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "lerp short",
        &call(2, T::HALF),
    );
    check(&args, SPHARM_ERR_NON_FINITE, "lerp NaN", &call(1, T::NAN));
}

fn packing<T: Ffi>() {
    type Pack<T> = unsafe fn(*const T, *mut T) -> i32;
    let vec4x7: Pack<T> = T::c_pack_vec4x7;
    let mat4x3: Pack<T> = T::c_pack_mat4x3;
    let light: Vec<f64> = (0..27).map(|i| 0.1 * i as f64 - 1.0).collect();
    for (name, f, n) in [("pack_vec4x7", vec4x7, 28), ("pack_mat4x3", mat4x3, 48)] {
        let call = |a: &mut [Arg<T>]| {
            let [light, out] = a else { unreachable!() };
            unsafe { f(light.c(), out.p()) }
        };
        let args = [Arg::input(&light), Arg::output(n + 1)];
        let a = check(&args, SPHARM_OK, name, &call);
        assert_eq!(a[1].written().len(), n, "{name}");
        assert!(finite(&a[1].data()[..n]));
        uninit_out::<T>(n, |p, _| unsafe { f(args[0].clone().c(), p) });
        pointers(&args, name, &call);
    }
}

fn rotation<T: Ffi>() {
    // 90 degrees about x: z -> -y (row-major, acting on column vectors).
    let rot = [1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0];
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [r, input, out] = a else { unreachable!() };
            unsafe { T::c_rotate(lmax, r.c(), input.c(), out.p(), out.len()) }
        }
    };
    let args = [
        Arg::input(&rot),
        Arg::input(&[0.0, 0.0, 1.0, 0.0, 7.0]),
        Arg::output(5),
    ];
    let a = check(&args, SPHARM_OK, "rotate", &call(1));
    assert!(close(a[2].data()[1], -1.0, tol::<T>()) && close(a[2].data()[2], 0.0, tol::<T>()));
    assert_eq!(a[2].written().len(), 4, "only (lmax+1)^2 written");
    uninit_out::<T>(4, |p, n| unsafe {
        let (mut r, mut i) = (args[0].clone(), args[1].clone());
        T::c_rotate(1, r.c(), i.c(), p, n)
    });
    pointers(&args, "rotate", &call(1));
    too_long(&args, 2, "rotate", &call(1));
    check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, "rotate short", &call(2));
    check(
        &args,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "rotate lmax",
        &call(65536),
    );
    for r in [
        [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0], // a reflection
        [2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        [0.0; 9],
        [1.0, 1e-3, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
    ] {
        check(
            &replaced(&args, 0, Arg::input(&r)),
            SPHARM_ERR_NOT_ROTATION,
            "rotate not a rotation",
            &call(1),
        );
    }
    let bad = Arg::input(&rot).with(4, T::NAN);
    check(
        &replaced(&args, 0, bad),
        SPHARM_ERR_NON_FINITE,
        "rotate NaN matrix",
        &call(1),
    );
    let bad = Arg::input(&[0.0, f64::INFINITY, 1.0, 0.0, 7.0]);
    check(
        &replaced(&args, 1, bad),
        SPHARM_ERR_NON_FINITE,
        "rotate Inf input",
        &call(1),
    );
    // Only the first (lmax+1)^2 inputs are read: a NaN past them is fine.
    let tail = Arg::input(&[0.0, 0.0, 1.0, 0.0, f64::NAN]);
    check(
        &replaced(&args, 1, tail),
        SPHARM_OK,
        "rotate NaN tail",
        &call(1),
    );

    let call = |lmax: u32, angle: T| {
        move |a: &mut [Arg<T>]| {
            let [input, out] = a else { unreachable!() };
            unsafe { T::c_rotate_z(lmax, angle, input.c(), out.p(), out.len()) }
        }
    };
    let args = [Arg::input(&[0.0, 0.0, 0.0, 1.0, 7.0]), Arg::output(5)];
    let a = check(
        &args,
        SPHARM_OK,
        "rotate_z",
        &call(1, T::from_f64(core::f64::consts::FRAC_PI_2)),
    );
    assert!(close(a[1].data()[1], 1.0, tol::<T>()));
    assert_eq!(a[1].written().len(), 4);
    pointers(&args, "rotate_z", &call(1, T::ONE));
    too_long(&args, 1, "rotate_z", &call(1, T::ONE));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "rotate_z short",
        &call(2, T::ONE),
    );
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "rotate_z NaN",
        &call(1, T::NAN),
    );
    check(
        &args,
        SPHARM_ERR_NON_FINITE,
        "rotate_z Inf",
        &call(1, T::INF),
    );
    let a = check(
        &args,
        SPHARM_OK,
        "rotate_z large angle",
        &call(1, T::from_f64(1.6e6)),
    );
    assert!(finite(&a[1].data()[..4]));
    for angle in [T::from_f64(-1.7e6), T::MAX] {
        check(
            &args,
            SPHARM_ERR_DOMAIN,
            "rotate_z huge angle",
            &call(1, angle),
        );
    }
}

fn conversions<T: Ffi>() {
    type Conv<T> = unsafe fn(u32, *mut T, usize) -> i32;
    let all: [(&str, Conv<T>); 12] = [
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
    for pair in all.chunks_exact(2) {
        let [(to_name, to), (_, from)] = pair else {
            unreachable!()
        };
        let c = [0.5, -1.0, 2.0, 0.25, 3.0];
        let args = [Arg::input(&c)];
        let a = check(&args, SPHARM_OK, to_name, &|a: &mut [Arg<T>]| unsafe {
            to(1, a[0].p(), a[0].len())
        });
        assert_eq!(
            a[0].data()[4].to_f64(),
            3.0,
            "{to_name}: wrote past (lmax+1)^2"
        );
        let b = check(&a, SPHARM_OK, to_name, &|a: &mut [Arg<T>]| unsafe {
            from(1, a[0].p(), a[0].len())
        });
        for (x, y) in b[0].data().iter().zip(c) {
            assert!(
                close(*x, y, 4.0 * tol::<T>() * y.abs()),
                "{to_name} round trip: {x:?} vs {y}"
            );
        }
    }
    for (name, f) in all {
        let call = |lmax: u32| move |a: &mut [Arg<T>]| unsafe { f(lmax, a[0].p(), a[0].len()) };
        let args = [Arg::input(&[0.5, -1.0, 2.0, 0.25, 3.0])];
        pointers(&args, name, &call(1));
        too_long(&args, 0, name, &call(1));
        check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call(2));
        check(&args, SPHARM_ERR_LMAX_TOO_LARGE, name, &call(65536));
        let bad = Arg::input(&[0.5, f64::NAN, 2.0, 0.25]);
        check(
            &replaced(&args, 0, bad),
            SPHARM_ERR_NON_FINITE,
            name,
            &call(1),
        );
        // The largest value: converted, or refused as an overflow with nothing written.
        let big = Arg::input(&[0.5, 1.0, 2.0, 0.0]).with(3, T::MAX);
        let mut a = [big];
        let st = call(1)(&mut a);
        assert!(
            st == SPHARM_OK || st == SPHARM_ERR_OVERFLOW,
            "{name}: {}",
            msg(st)
        );
        if st == SPHARM_OK {
            assert!(finite(a[0].data()), "{name}: {:?}", a[0].data());
        } else {
            assert!(a[0].untouched(), "{name}: written on overflow");
        }
    }
    // 4 pi and N3D scale up by sqrt(4 pi): MAX does not fit.
    let big = [Arg::input(&[0.0]).with(0, T::MAX)];
    for (name, f) in [("from_four_pi", all[3].1), ("to_n3d", all[10].1)] {
        check(
            &big,
            SPHARM_ERR_OVERFLOW,
            name,
            &|a: &mut [Arg<T>]| unsafe { f(0, a[0].p(), a[0].len()) },
        );
    }
}

// ---------------------------------------------------------------------------------------
// Status strings
// ---------------------------------------------------------------------------------------

#[test]
fn status_strings() {
    let codes = [
        SPHARM_OK,
        SPHARM_ERR_NULL_POINTER,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        SPHARM_ERR_BAD_ORDER,
        SPHARM_ERR_DOMAIN,
        SPHARM_ERR_NON_FINITE,
        SPHARM_ERR_ZERO_VECTOR,
        SPHARM_ERR_LMAX_TOO_LARGE,
        SPHARM_ERR_NOT_ROTATION,
        SPHARM_ERR_BAD_IMAGE,
        SPHARM_ERR_MISALIGNED,
        SPHARM_ERR_CALLBACK,
        SPHARM_ERR_PANIC,
        SPHARM_ERR_OVERFLOW,
        SPHARM_ERR_BAD_LENGTH,
        SPHARM_ERR_OVERLAP,
    ];
    let mut seen: Vec<String> = Vec::new();
    for (i, &c) in codes.iter().enumerate() {
        assert_eq!(c, -(i as i32), "codes are 0, -1, -2, ... in order");
        let m = msg(c);
        assert!(!m.is_empty() && m != "unknown status", "{c}: {m}");
        assert!(!seen.contains(&m), "{c}: duplicate message {m}");
        seen.push(m);
    }
    for c in [1, -16, -17, 100, i32::MIN, i32::MAX] {
        assert!(!spharm_status_str(c).is_null());
        assert_eq!(msg(c), "unknown status", "{c}");
    }
}

#[test]
fn version_string() {
    let v = spharm_version();
    assert!(!v.is_null());
    assert_eq!(v, spharm_version(), "a static string");
    // SAFETY: a static NUL-terminated string.
    let v = unsafe { CStr::from_ptr(v) }.to_str().unwrap();
    let want = format!("{SPHARM_VERSION_MAJOR}.{SPHARM_VERSION_MINOR}.{SPHARM_VERSION_PATCH}");
    assert_eq!(v, want);
    assert!(SPHARM_LMAX_LIMIT as usize == spharm::LMAX_LIMIT);
}

both!(
    eval,
    eval_is_the_rust_eval_bit_for_bit,
    eval_batch,
    eval_l2,
    legendre,
    complex,
    lambert,
    irradiance,
    project_lights,
    project_ambient,
    zonal_coeffs,
    project_fn,
    convolve_and_windows,
    project_images,
    coefficient_ops,
    packing,
    rotation,
    conversions,
    products,
);

#[cfg(not(miri))]
mod larger {
    #[test]
    fn project_fn_passes_f64() {
        super::project_fn_passes::<f64>()
    }
    #[test]
    fn project_fn_passes_f32() {
        super::project_fn_passes::<f32>()
    }
}

// ---------------------------------------------------------------------------------------
// Regressions of bugs found by these tests and the fuzzer (fixed in 7838c94)
// ---------------------------------------------------------------------------------------

// spharm_zonal_coeffs_* call the kernel twice per node (a checking pass, then the
// accumulating one) and checked only the first: a kernel returning NaN on its second call
// of a node (lmax 2, 66 nodes, NaN on call 70) gave SPHARM_OK with out = [NaN, NaN, NaN].
// Now SPHARM_ERR_CALLBACK, with out partly accumulated (documented).
fn zonal_callback_garbage_on_the_second_pass<T: Ffi>() {
    let mut ctx = Ctx::new(f64::NAN, 66 + 3);
    let mut a = [Arg::<T>::output(3)];
    let st = unsafe {
        T::c_zonal_coeffs(
            2,
            Some(kernel::<T>),
            (&mut ctx as *mut Ctx).cast(),
            a[0].p(),
            a[0].len(),
        )
    };
    assert_eq!(
        st,
        SPHARM_ERR_CALLBACK,
        "status {st} ({}), out {:?}",
        msg(st),
        a[0].data()
    );
    assert_eq!(
        ctx.calls,
        66 + 4,
        "the kernel is not called after it failed"
    );
    assert!(a[0].unchanged_from(3), "written past lmax + 1");
}

// spharm_project_sphere_light_* refused 0 < radius < distance with SPHARM_ERR_DOMAIN when
// the cone angle asin(radius / distance) rounded to 0 (f64: 1e-300 / 1e300, 5e-324 / 2;
// f32: 1e-45 / 23816, found by fuzz/lighting). A vanishing light is accepted now.
fn sphere_light_with_a_vanishing_angle<T: Ffi>() {
    let cases: &[(f64, f64)] = if core::mem::size_of::<T>() == 8 {
        &[(1e-300, 1e300), (5e-324, 2.0)]
    } else {
        &[(1e-45, 23816.0), (1e-40, 1e30)]
    };
    for &(radius, distance) in cases {
        let (radius, distance) = (T::from_f64(radius), T::from_f64(distance));
        assert!(radius > T::ZERO && radius < distance);
        let mut a = [
            Arg::<T>::input(&[0.0, 0.0, 1.0]),
            Arg::<T>::input(&[0.0; 4]),
        ];
        let [dir, coeffs] = &mut a;
        let st = unsafe {
            T::c_project_sphere_light(1, dir.c(), radius, distance, T::ONE, coeffs.p(), 4)
        };
        assert_eq!(
            st,
            SPHARM_OK,
            "radius {radius:?}, distance {distance:?}: {}",
            msg(st)
        );
        assert!(finite(coeffs.data()), "{:?}", coeffs.data());
    }
}

mod regressions {
    #[test]
    fn sphere_light_with_a_vanishing_angle_f64() {
        super::sphere_light_with_a_vanishing_angle::<f64>()
    }
    #[test]
    fn sphere_light_with_a_vanishing_angle_f32() {
        super::sphere_light_with_a_vanishing_angle::<f32>()
    }
    #[test]
    fn zonal_callback_garbage_on_the_second_pass_f64() {
        super::zonal_callback_garbage_on_the_second_pass::<f64>()
    }
    #[test]
    fn zonal_callback_garbage_on_the_second_pass_f32() {
        super::zonal_callback_garbage_on_the_second_pass::<f32>()
    }
}

// ---------------------------------------------------------------------------------------
// The order of checks (fixed in 9a8f280)
// ---------------------------------------------------------------------------------------

// The README promises "pointers: NULL, alignment, byte length; then lengths; then
// values", but the exports that take an in/out buffer first (spharm_add_*, _lerp_*,
// _convolve_*, _apply_window_*) checked its band count before the second pointer:
// spharm_add_f64(1, a, 3, NULL, 4) returned SPHARM_ERR_BUFFER_TOO_SMALL and
// spharm_convolve_f64(65536, c, 3, NULL, 2) SPHARM_ERR_LMAX_TOO_LARGE.
fn pointers_before_lengths<T: Ffi>() {
    let mut a = Arg::<T>::input(&[1.0; 3]);
    let st = unsafe { T::c_add(1, a.p(), 3, core::ptr::null(), 4) };
    assert_eq!(st, SPHARM_ERR_NULL_POINTER, "add: {}", msg(st));
    let st = unsafe { T::c_lerp(1, a.p(), 3, core::ptr::null(), 4, T::HALF) };
    assert_eq!(st, SPHARM_ERR_NULL_POINTER, "lerp: {}", msg(st));
    let st = unsafe { T::c_convolve(65536, a.p(), 3, core::ptr::null(), 2) };
    assert_eq!(st, SPHARM_ERR_NULL_POINTER, "convolve: {}", msg(st));
    let st = unsafe { T::c_apply_window(1, a.p(), 3, core::ptr::null(), 2) };
    assert_eq!(st, SPHARM_ERR_NULL_POINTER, "apply_window: {}", msg(st));
}

mod check_order {
    #[test]
    fn pointers_before_lengths_f64() {
        super::pointers_before_lengths::<f64>()
    }
    #[test]
    fn pointers_before_lengths_f32() {
        super::pointers_before_lengths::<f32>()
    }
}

// ---------------------------------------------------------------------------------------
// Per-feature test modules (one file each under tests/)
// ---------------------------------------------------------------------------------------

/// More typed exports, as an extension trait of [`Ffi`] defined by a feature's own test
/// module, so each module lists its exports without touching the list above.
#[allow(unused_macros)]
macro_rules! ffi_ext {
    ($trait:ident { $( $name:ident ( $($arg:ident : $ty:ty),* $(,)? ) => $f64:ident, $f32:ident; )* }) => {
        pub(super) trait $trait: Ffi {
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32; )*
        }

        impl $trait for f64 {
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: forwarded; the tests pass what each export's # Safety asks.
                unsafe { $f64($($arg),*) }
            } )*
        }

        impl $trait for f32 {
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: as above.
                unsafe { $f32($($arg),*) }
            } )*
        }
    };
}
mod finite;
mod formats;
mod overlap;
mod reconstruct;
