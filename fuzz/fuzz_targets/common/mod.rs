//! Shared by the fuzz targets: the typed exports as one trait (`f32` and `f64`), a decoder
//! that turns the fuzzer's bytes into arguments, guarded buffers, callbacks that return
//! garbage, and the invariants checked after every call.
//!
//! Every call is checked against the header's contract:
//! - the status is `SPHARM_OK` or one of the documented negative codes, never
//!   `SPHARM_ERR_PANIC`, and `spharm_status_str` names it;
//! - checks run in the documented order: a NULL, misaligned or impossibly long pointer
//!   argument gives exactly the error of the first such argument; otherwise a length or
//!   band-limit error (if any applies) comes before a value error (if any applies), and a
//!   call with none of them succeeds (each function states which apply);
//! - on error no buffer, input or output, changes (bit for bit, guard elements included);
//! - on success inputs are unchanged, nothing is written past the documented count or
//!   outside the buffer (a guard element on each side), and outputs are finite where the
//!   docs promise it (valid input to the basis; moderate inputs elsewhere);
//! - finite in, finite out: when every buffer read holds finite values (or some holds a
//!   finite value beyond `1e-6 sqrt(MAX)`: an overflowing finite part is reported even
//!   beside NaN entries), a call the model lets succeed may instead return
//!   `SPHARM_ERR_OVERFLOW` (nothing written), and one that
//!   succeeds writes only finite values, except for the documented unchecked fast paths
//!   ([`Expect::unchecked`]).
//!
//! Band limits are masked to small values (plus the limits themselves) so that every call
//! does bounded work.
#![allow(dead_code)]

use core::ffi::c_void;
pub use spharm::Real;
pub use spharm_capi::ffi::*;

/// The most elements any buffer gets: lengths beyond it are only ever declared, never
/// allocated (and then must be rejected).
pub const CAP: usize = 1 << 16;

pub type Kernel<T> = Option<unsafe extern "C" fn(T, *mut c_void) -> T>;
pub type DirFn<T> = Option<unsafe extern "C" fn(*const T, *mut c_void) -> T>;

macro_rules! ffi {
    ($( $name:ident ( $($arg:ident : $ty:ty),* $(,)? ) => $f64:ident, $f32:ident; )*) => {
        pub trait F: Real + core::fmt::Debug + 'static {
            const SENTINEL: Self;
            const NAME: &'static str;
            /// `1 + relative tolerance` of bounds on computed values.
            const SLACK: f64;
            /// The coefficient magnitude below which the unchecked fast paths promise finite
            /// results (at unit directions).
            const FAST_PATH_MAX: f64;
            fn bits(self) -> u64;
            fn from_bits64(b: u64) -> Self;
            fn special(i: u8) -> Self;
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32; )*
        }

        impl F for f64 {
            const SENTINEL: Self = f64::from_bits(0x7FF8_DEAD_BEEF_0001);
            const NAME: &'static str = "f64";
            const SLACK: f64 = 1.0 + 1e-10;
            const FAST_PATH_MAX: f64 = 1e300;
            fn bits(self) -> u64 {
                self.to_bits()
            }
            fn from_bits64(b: u64) -> Self {
                f64::from_bits(b)
            }
            fn special(i: u8) -> Self {
                const S: [f64; 20] = [
                    f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, f64::MAX, f64::MIN,
                    f64::MIN_POSITIVE, 5e-324, -5e-324, 1.0, -1.0, 0.5, 1e300, -1e-300,
                    core::f64::consts::PI, 1.0 + f64::EPSILON, -1.0 - f64::EPSILON, 1e30, 65536.0,
                ];
                S[i as usize % S.len()]
            }
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: forwarded; every caller passes buffers as the export's # Safety asks.
                unsafe { $f64($($arg),*) }
            } )*
        }

        impl F for f32 {
            const SENTINEL: Self = f32::from_bits(0x7FC0_BEEF);
            const NAME: &'static str = "f32";
            const SLACK: f64 = 1.0 + 1e-4;
            const FAST_PATH_MAX: f64 = 1e36;
            fn bits(self) -> u64 {
                self.to_bits() as u64
            }
            fn from_bits64(b: u64) -> Self {
                f32::from_bits(b as u32)
            }
            fn special(i: u8) -> Self {
                const S: [f32; 20] = [
                    f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.0, -0.0, f32::MAX, f32::MIN,
                    f32::MIN_POSITIVE, 1e-45, -1e-45, 1.0, -1.0, 0.5, 1e38, -1e-38,
                    core::f32::consts::PI, 1.0 + f32::EPSILON, -1.0 - f32::EPSILON, 1e30, 65536.0,
                ];
                S[i as usize % S.len()]
            }
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: as above.
                unsafe { $f32($($arg),*) }
            } )*
        }
    };
}

include!("../../../capi/src/ffi/tests/table/common.rs");

/// Every status code the header defines except SPHARM_ERR_PANIC, which no call may return.
pub const KNOWN: [i32; 15] = [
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
    SPHARM_ERR_OVERFLOW,
    SPHARM_ERR_BAD_LENGTH,
    SPHARM_ERR_OVERLAP,
];

/// The overlap contract of an export with one input and one output of `n` elements: the
/// input at `fill[i0..]` and the output at `fill[i0 + shift..]` (`|shift| < n`, so they
/// share memory; 0 is in place). Against the same call with separate copies of those
/// bytes: `refused`, SPHARM_ERR_OVERLAP and not one bit of `fill` changed; otherwise the
/// separate call's status and, on success, its output bits over the shared memory.
pub fn overlapping<T: F>(
    what: &str,
    fill: &[T],
    n: usize,
    shift: isize,
    refused: bool,
    call: impl Fn(*mut T, *mut T) -> i32,
) {
    let s = shift.unsigned_abs();
    assert!(s < n && fill.len() == n + s);
    let (i0, o0) = if shift >= 0 { (0, s) } else { (s, 0) };
    let mut input = fill[i0..i0 + n].to_vec();
    let mut out = fill[o0..o0 + n].to_vec();
    let st_sep = call(input.as_mut_ptr(), out.as_mut_ptr());
    let mut mem = fill.to_vec();
    let p = mem.as_mut_ptr();
    let st = call(p.wrapping_add(i0), p.wrapping_add(o0));
    let what = format!("{what}, overlapping by shift {shift}");
    if refused {
        assert_eq!(st, SPHARM_ERR_OVERLAP, "{what}: {}", status_name(st));
        assert!(same(&mem, fill), "{what}: written on refusal");
        return;
    }
    assert_eq!(
        st,
        st_sep,
        "{what}: {} vs {} apart",
        status_name(st),
        status_name(st_sep)
    );
    let mut want = fill.to_vec();
    if st == SPHARM_OK {
        want[o0..o0 + n].copy_from_slice(&out);
    }
    assert!(
        same(&mem, &want),
        "{what}: not the bits of separate buffers"
    );
}

pub fn status_name(st: i32) -> &'static str {
    // SAFETY: spharm_status_str returns a static NUL-terminated string, never NULL.
    let p = spharm_status_str(st);
    assert!(!p.is_null(), "spharm_status_str({st}) is NULL");
    unsafe { core::ffi::CStr::from_ptr(p) }.to_str().unwrap()
}

// ---------------------------------------------------------------------------------------
// Decoding
// ---------------------------------------------------------------------------------------

/// The fuzzer's bytes, read front to back; once they run out, a splitmix64 stream seeded
/// by them (so long buffers still get varied contents, deterministically).
pub struct Input<'a> {
    data: &'a [u8],
    pos: usize,
    state: u64,
}

impl<'a> Input<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        let seed = data.iter().fold(0x9E37_79B9_7F4A_7C15u64, |h, &b| {
            (h ^ b as u64).wrapping_mul(0x100_0000_01B3)
        });
        Input {
            data,
            pos: 0,
            state: seed,
        }
    }

    pub fn u8(&mut self) -> u8 {
        if let Some(&b) = self.data.get(self.pos) {
            self.pos += 1;
            return b;
        }
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) as u8
    }

    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }

    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    pub fn u64(&mut self) -> u64 {
        (self.u32() as u64) | ((self.u32() as u64) << 32)
    }

    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }

    /// A band limit: mostly `0..=cap`, sometimes one of `specials` (the limits and beyond).
    pub fn lmax(&mut self, cap: u32, specials: &[u32]) -> u32 {
        let b = self.u8();
        if b >= 240 && !specials.is_empty() {
            specials[(b - 240) as usize % specials.len()]
        } else {
            b as u32 % (cap + 1)
        }
    }

    /// A count of elements: mostly `0..=cap`, sometimes one whose buffer cannot exist.
    pub fn count(&mut self, cap: usize, huge: &[usize]) -> usize {
        let b = self.u8();
        if b >= 248 && !huge.is_empty() {
            huge[(b - 248) as usize % huge.len()]
        } else {
            b as usize % (cap + 1)
        }
    }

    /// A value: NaN, infinities, zeros, extremes and subnormals, raw bit patterns, wide and
    /// ordinary values.
    pub fn real<T: F>(&mut self) -> T {
        match self.u8() % 16 {
            0 | 1 => T::special(self.u8()),
            2 => T::from_bits64(self.u64()),
            3 => T::from_f64((self.u16() as f64 - 32768.0) * 64.0),
            _ => T::from_f64(self.u16() as f64 / 32768.0 - 1.0),
        }
    }

    /// An ordinary value in [-1, 1).
    pub fn moderate<T: F>(&mut self) -> T {
        T::from_f64(self.u16() as f64 / 32768.0 - 1.0)
    }

    /// `n` values: all ordinary, all arbitrary, or ordinary with one arbitrary among them.
    pub fn values<T: F>(&mut self, n: usize) -> Vec<T> {
        match self.u8() % 4 {
            0 | 1 => (0..n).map(|_| self.moderate()).collect(),
            2 => (0..n).map(|_| self.real()).collect(),
            _ => {
                let mut v: Vec<T> = (0..n).map(|_| self.moderate()).collect();
                if n > 0 {
                    let i = self.u16() as usize % n;
                    v[i] = self.real();
                }
                v
            }
        }
    }

    fn kind(&mut self) -> Kind {
        match self.u8() % 16 {
            0 => Kind::Null,
            1 => Kind::Misaligned,
            _ => Kind::Valid,
        }
    }

    /// An allocation length near `needed`: exact, short, long, or unrelated.
    pub fn length(&mut self, needed: usize) -> usize {
        let n = needed.min(CAP);
        let len = match self.u8() % 8 {
            0..=3 => n,
            4 => n.saturating_sub(1 + self.u8() as usize % 4),
            5 => n + self.u8() as usize % 4,
            6 => self.u8() as usize % 80,
            _ => 0,
        };
        len.min(CAP)
    }

    /// The length to declare for a buffer of `len` elements: mostly `len`, sometimes less,
    /// sometimes one no buffer can have.
    fn declared<T>(&mut self, len: usize) -> usize {
        match self.u8() % 32 {
            0 => usize::MAX,
            1 => too_long::<T>(),
            2 => len.saturating_sub(1),
            _ => len,
        }
    }

    /// An input buffer with a declared length, near `needed` elements.
    pub fn input<T: F>(&mut self, needed: usize) -> Buf<T> {
        let kind = self.kind();
        let len = self.length(needed);
        let declared = self.declared::<T>(len);
        let v = self.values(len);
        Buf::new(kind, v, Some(declared))
    }

    /// An output buffer of sentinels with a declared length, near `needed` elements.
    pub fn output<T: F>(&mut self, needed: usize) -> Buf<T> {
        let kind = self.kind();
        let len = self.length(needed);
        let declared = self.declared::<T>(len);
        Buf::new(kind, vec![T::SENTINEL; len], Some(declared))
    }

    /// An in/out buffer (read and written) with a declared length, near `needed` elements.
    pub fn inout<T: F>(&mut self, needed: usize) -> Buf<T> {
        self.input(needed)
    }

    /// A fixed-size input (`dir[3]`, `rot[9]`, `light[27]`): always `n` elements when valid.
    pub fn fixed_input<T: F>(&mut self, n: usize) -> Buf<T> {
        let kind = self.kind();
        let v = self.values(n);
        Buf::new(kind, v, Some(n))
    }

    pub fn fixed_output<T: F>(&mut self, n: usize) -> Buf<T> {
        let kind = self.kind();
        Buf::new(kind, vec![T::SENTINEL; n], Some(n))
    }

    /// A buffer of `count * per` elements whose length derives from a count (`dirs[3*count]`):
    /// allocated when that fits, else declared as the overflowing or too-long length.
    pub fn derived<T: F>(&mut self, count: usize, per: usize, output: bool) -> Buf<T> {
        let kind = self.kind();
        match count.checked_mul(per) {
            Some(n) if n <= CAP => {
                let v = if output {
                    vec![T::SENTINEL; n]
                } else {
                    self.values(n)
                };
                Buf::new(kind, v, Some(n))
            }
            // Only the decoder's impossible counts reach here, for which an earlier check
            // (this buffer's byte length, or a sibling's derived from the same count) must
            // refuse the call: nothing may be read, and ASan reports it if it is.
            Some(n) => Buf::new(kind, vec![T::SENTINEL; 4], Some(n)),
            None => Buf::new(kind, vec![T::SENTINEL; 4], None),
        }
    }

    /// A 3x3 matrix: a rotation, a nearly orthogonal one, a reflection or arbitrary values.
    pub fn matrix<T: F>(&mut self) -> Buf<T> {
        let kind = self.kind();
        let m: Vec<T> = match self.u8() % 4 {
            0 => (0..9).map(|_| self.real()).collect(),
            mode => {
                let (a, b, c) = (
                    self.u16() as f64 / 65536.0,
                    self.u16() as f64 / 65536.0,
                    self.u16() as f64 / 65536.0,
                );
                let mut r = rotation(a, b, c);
                if mode == 2 {
                    let e = (self.u8() as f64 - 128.0) * 1e-14;
                    r[self.u8() as usize % 9] += e;
                } else if mode == 3 && self.bool() {
                    r.iter_mut().for_each(|v| *v = -*v);
                }
                r.iter().map(|&v| T::from_f64(v)).collect()
            }
        };
        Buf::new(kind, m, Some(9))
    }
}

/// Elements at which the byte size of a buffer of `T` passes `isize::MAX`.
pub fn too_long<T>() -> usize {
    isize::MAX as usize / core::mem::size_of::<T>() + 1
}

/// The rotation of a unit quaternion from three uniforms (Shoemake).
fn rotation(u1: f64, u2: f64, u3: f64) -> [f64; 9] {
    let pi = core::f64::consts::PI;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (w, x, y, z) = (
        a * (2.0 * pi * u2).sin(),
        a * (2.0 * pi * u2).cos(),
        b * (2.0 * pi * u3).sin(),
        b * (2.0 * pi * u3).cos(),
    );
    [
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    ]
}

// ---------------------------------------------------------------------------------------
// Buffers
// ---------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Null,
    Valid,
    /// One byte past the start of the data: inside the allocation, misaligned.
    Misaligned,
}

/// A buffer argument: `len` elements between two guard elements, the pointer kind to pass,
/// and the length to declare (`None`: a derived length that overflows `size_t`).
#[derive(Debug)]
pub struct Buf<T> {
    store: Vec<T>,
    init: Vec<T>,
    pub kind: Kind,
    pub len: usize,
    pub declared: Option<usize>,
}

impl<T: F> Buf<T> {
    pub fn new(kind: Kind, values: Vec<T>, declared: Option<usize>) -> Self {
        let len = values.len();
        let mut store = Vec::with_capacity(len + 2);
        store.push(T::SENTINEL);
        store.extend(values);
        store.push(T::SENTINEL);
        Buf {
            init: store.clone(),
            store,
            kind,
            len,
            declared,
        }
    }

    pub fn ptr(&mut self) -> *mut T {
        match self.kind {
            Kind::Null => core::ptr::null_mut(),
            Kind::Valid => self.store[1..].as_mut_ptr(),
            Kind::Misaligned => self.store[1..]
                .as_mut_ptr()
                .cast::<u8>()
                .wrapping_add(1)
                .cast(),
        }
    }

    pub fn cptr(&mut self) -> *const T {
        self.ptr()
    }

    /// The declared length (for calls that take one; derived lengths pass the count).
    pub fn dlen(&self) -> usize {
        self.declared.unwrap_or(usize::MAX)
    }

    /// The errors the pointer checks of this buffer may give (empty when it passes):
    /// NULL, misaligned, or a length whose byte size passes `isize::MAX`. A derived length
    /// that overflows `size_t` is found before the pointer is looked at, so then
    /// BAD_LENGTH is allowed besides NULL or misaligned.
    pub fn pointer_errors(&self) -> Vec<i32> {
        let size = core::mem::size_of::<T>();
        let bytes_ok = self.declared.is_some_and(|n| {
            n.checked_mul(size)
                .is_some_and(|b| b <= isize::MAX as usize)
        });
        let mut v = match self.kind {
            Kind::Null => vec![SPHARM_ERR_NULL_POINTER],
            Kind::Misaligned => vec![SPHARM_ERR_MISALIGNED],
            Kind::Valid if !bytes_ok => vec![SPHARM_ERR_BAD_LENGTH],
            Kind::Valid => vec![],
        };
        if self.declared.is_none() && self.kind != Kind::Valid {
            v.push(SPHARM_ERR_BAD_LENGTH);
        }
        v
    }

    /// The values (between the guards) as the call left them.
    pub fn data(&self) -> &[T] {
        &self.store[1..=self.len]
    }

    pub fn initial(&self) -> &[T] {
        &self.init[1..=self.len]
    }

    pub fn unchanged(&self) -> bool {
        same(&self.store, &self.init)
    }

    /// Guards intact and every element from `k` on unchanged.
    pub fn unchanged_from(&self, k: usize) -> bool {
        let k = k.min(self.len);
        same(&self.store[..1], &self.init[..1]) && same(&self.store[1 + k..], &self.init[1 + k..])
    }
}

fn same<T: F>(a: &[T], b: &[T]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.bits() == y.bits())
}

/// The same result of an f64 operation: equal bits, or both NaN. Rust does not fix the
/// payload of a NaN result (an add of two NaNs may return either operand's), so a
/// sum computed here and one computed by the library may differ in NaN bits only.
pub fn same_result(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

pub fn finite<T: F>(v: &[T]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Every value finite and at most `bound` in magnitude (the bound given in f64).
pub fn moderate<T: F>(v: &[T], bound: f64) -> bool {
    v.iter().all(|x| x.is_finite() && x.to_f64().abs() <= bound)
}

pub fn band_norm(l: usize) -> f64 {
    ((2 * l + 1) as f64 / (4.0 * core::f64::consts::PI)).sqrt()
}

/// Why `dir` is not a valid direction, if it is not.
pub fn dir_error<T: F>(d: &[T]) -> Option<i32> {
    if !finite(d) {
        Some(SPHARM_ERR_NON_FINITE)
    } else if d.iter().all(|&c| c == T::ZERO) {
        Some(SPHARM_ERR_ZERO_VECTOR)
    } else {
        None
    }
}

/// `(lmax+1)^2` as the C ABI computes it: None beyond the limit.
pub fn count(lmax: u32) -> Option<usize> {
    if lmax as usize > 65535 {
        return None;
    }
    (lmax as usize + 1).checked_mul(lmax as usize + 1)
}

// ---------------------------------------------------------------------------------------
// The contract of one call
// ---------------------------------------------------------------------------------------

/// Magnitudes beyond which a finite value may overflow what is computed from it:
/// `1e-6 sqrt(MAX)`.
fn far<T: F>() -> f64 {
    let max = if T::NAME == "f32" {
        f32::MAX as f64
    } else {
        f64::MAX
    };
    max.sqrt() * 1e-6
}

/// What a call is allowed to return, and what it may write.
pub struct Expect {
    what: String,
    /// The pointer errors of the first bad buffer, in the order the export checks them.
    pointer: Vec<i32>,
    /// Length and band-limit errors that apply, and value errors that apply.
    lengths: Vec<i32>,
    values: Vec<i32>,
    /// Outcomes accepted besides the model's, with the reason (documented exceptions).
    also: Vec<(i32, &'static str)>,
    /// A documented unchecked fast path: finite inputs may give non-finite outputs.
    unchecked: bool,
    /// A scalar argument is finite and far out in the range (see [`Expect::scalars`]).
    huge_scalar: bool,
}

impl Expect {
    /// `bufs` in the order the export checks its pointers.
    pub fn new<T: F>(what: impl Into<String>, bufs: &[&Buf<T>]) -> Self {
        let first = bufs.iter().position(|b| !b.pointer_errors().is_empty());
        Expect {
            what: what.into(),
            pointer: first.map(|i| bufs[i].pointer_errors()).unwrap_or_default(),
            lengths: Vec::new(),
            values: Vec::new(),
            also: Vec::new(),
            unchecked: false,
            huge_scalar: false,
        }
    }

    /// The scalar arguments that scale what is written (an intensity, a radiance): a finite
    /// one far out in the range admits SPHARM_ERR_OVERFLOW as a far-out buffer value does,
    /// even beside NaN or infinite entries.
    pub fn scalars<T: F>(mut self, v: &[T]) -> Self {
        self.huge_scalar = v
            .iter()
            .any(|x| x.is_finite() && x.to_f64().abs() > far::<T>());
        self
    }

    /// Marks a documented unchecked fast path (`eval_l2*`, `irradiance_l2_rgb*`, `pack_*`),
    /// exempt from the finite-in, finite-out rule.
    pub fn unchecked(&mut self) {
        self.unchecked = true;
    }

    /// A NULL callback, checked before every buffer.
    pub fn callback_null(mut self, is_null: bool) -> Self {
        if is_null {
            self.pointer = vec![SPHARM_ERR_NULL_POINTER];
        }
        self
    }

    pub fn length(&mut self, cond: bool, code: i32) {
        if cond {
            self.lengths.push(code);
        }
    }

    pub fn value(&mut self, cond: bool, code: i32) {
        if cond {
            self.values.push(code);
        }
    }

    pub fn also(&mut self, code: i32, why: &'static str) {
        self.also.push((code, why));
    }

    /// The outcomes the contract allows.
    fn allowed(&self) -> Vec<i32> {
        let mut v = if !self.pointer.is_empty() {
            self.pointer.clone()
        } else if !self.lengths.is_empty() {
            self.lengths.clone()
        } else if !self.values.is_empty() {
            self.values.clone()
        } else {
            vec![SPHARM_OK]
        };
        v.extend(self.also.iter().map(|a| a.0));
        v
    }

    /// Checks the status and the buffers: on error all unchanged; on success inputs
    /// unchanged and outputs unchanged from `written` on. Returns whether it succeeded.
    pub fn check<T: F>(&self, st: i32, inputs: &[&Buf<T>], outputs: &[(&Buf<T>, usize)]) -> bool {
        assert!(
            KNOWN.contains(&st),
            "{}: status {st} is not a documented code",
            self.what
        );
        let name = status_name(st);
        assert!(
            name != "unknown status",
            "{}: status {st} has no message",
            self.what
        );
        // Finite in: every input, and every in/out buffer's initial values (an output of
        // sentinels only is write-only).
        let sentinels = |b: &Buf<T>| b.initial().iter().all(|x| x.bits() == T::SENTINEL.bits());
        let finite_in = !self.unchecked
            && inputs.iter().all(|b| finite(b.data()))
            && outputs
                .iter()
                .all(|(b, _)| sentinels(b) || finite(b.initial()));
        // An overflowing finite part is reported even beside NaN or infinite entries, so a
        // finite value far out in the range also admits SPHARM_ERR_OVERFLOW.
        let far = far::<T>();
        let huge = |v: &[T]| v.iter().any(|x| x.is_finite() && x.to_f64().abs() > far);
        let some_huge = self.huge_scalar
            || inputs.iter().any(|b| huge(b.data()))
            || outputs
                .iter()
                .any(|(b, _)| !sentinels(b) && huge(b.initial()));
        let mut allowed = self.allowed();
        if !self.unchecked && (finite_in || some_huge) && allowed.contains(&SPHARM_OK) {
            allowed.push(SPHARM_ERR_OVERFLOW);
        }
        assert!(
            allowed.contains(&st),
            "{}: status {st} ({name}), allowed {allowed:?} (pointer {:?}, lengths {:?}, values {:?})",
            self.what,
            self.pointer,
            self.lengths,
            self.values
        );
        for (i, b) in inputs.iter().enumerate() {
            assert!(b.unchanged(), "{}: input {i} changed ({name})", self.what);
        }
        let partial = self
            .also
            .iter()
            .any(|a| a.0 == st && a.1.starts_with("partial"));
        for (i, (b, written)) in outputs.iter().enumerate() {
            if st == SPHARM_OK {
                assert!(
                    b.unchanged_from(*written),
                    "{}: output {i} written past {written} elements",
                    self.what
                );
                let w = (*written).min(b.len);
                assert!(
                    !finite_in || finite(&b.data()[..w]),
                    "{}: finite inputs, SPHARM_OK, output {i} not finite",
                    self.what
                );
            } else if partial {
                assert!(
                    b.unchanged_from(b.len),
                    "{}: output {i} written outside the buffer",
                    self.what
                );
            } else {
                assert!(
                    b.unchanged(),
                    "{}: output {i} written on error {st} ({name})",
                    self.what
                );
            }
        }
        st == SPHARM_OK
    }
}

// ---------------------------------------------------------------------------------------
// Callbacks
// ---------------------------------------------------------------------------------------

/// The callbacks' context: the values they return in turn (garbage among them), what they
/// were called with, and a tag to check that ctx arrives untouched.
pub struct Ctx {
    pub tag: u64,
    pub values: Vec<f64>,
    /// A value returned at one call only (garbage that a periodic list cannot place in a
    /// later pass alone).
    pub once: Option<(usize, f64)>,
    pub calls: usize,
    /// The call numbers at which a non-finite value was returned.
    pub bad_calls: Vec<usize>,
    pub max_abs: f64,
    pub out_of_domain: bool,
}

pub const TAG: u64 = 0x5EED_F00D_CAFE_D00D;

impl Ctx {
    /// Decodes the callback's behaviour: the good function, a short periodic list of
    /// values (garbage among them), and maybe one value at one call out of `calls`.
    pub fn decode<T: F>(r: &mut Input, calls: usize) -> Self {
        let values: Vec<f64> = match r.u8() % 3 {
            0 => Vec::new(),
            _ => {
                let k = 1 + r.u8() as usize % 8;
                (0..k).map(|_| r.real::<T>().to_f64()).collect()
            }
        };
        let mut c = Ctx::new(values);
        if r.u8().is_multiple_of(3) {
            c.values.retain(|v| v.is_finite());
            c.once = Some((r.u16() as usize % calls.max(1), r.real::<T>().to_f64()));
        }
        c
    }

    pub fn new(values: Vec<f64>) -> Self {
        Ctx {
            tag: TAG,
            values,
            once: None,
            calls: 0,
            bad_calls: Vec::new(),
            max_abs: 0.0,
            out_of_domain: false,
        }
    }

    /// The next value: from the decoded list when it has one, else `good`.
    /// Whether some call after the first `per_pass` returned another value than the call
    /// `per_pass` before it, at the same node: the function changed between passes.
    pub fn varies_across(&self, per_pass: usize) -> bool {
        let at = |c: usize| match self.once {
            Some((k, v)) if k == c => Some(v.to_bits()),
            _ if self.values.is_empty() => None,
            _ => Some(self.values[c % self.values.len()].to_bits()),
        };
        per_pass > 0 && (per_pass..self.calls).any(|c| at(c) != at(c - per_pass))
    }

    fn next(&mut self, good: f64) -> f64 {
        let v = match self.once {
            Some((k, v)) if k == self.calls => v,
            _ if self.values.is_empty() => good,
            _ => self.values[self.calls % self.values.len()],
        };
        if !v.is_finite() {
            self.bad_calls.push(self.calls);
        } else {
            self.max_abs = self.max_abs.max(v.abs());
        }
        self.calls += 1;
        v
    }
}

pub unsafe extern "C" fn kernel<T: F>(x: T, ctx: *mut c_void) -> T {
    // SAFETY: the harness passes a live Ctx or NULL.
    let Some(c) = (unsafe { ctx.cast::<Ctx>().as_mut() }) else {
        return T::ONE;
    };
    assert_eq!(c.tag, TAG, "kernel: ctx not passed through");
    let x = x.to_f64();
    c.out_of_domain |= !(-1.0..=1.0).contains(&x);
    T::from_f64(c.next(x * x - 0.5 * x))
}

pub unsafe extern "C" fn dir_fn<T: F>(d: *const T, ctx: *mut c_void) -> T {
    assert!(!d.is_null(), "project_fn: NULL dir");
    // SAFETY: the library passes 3 readable values, valid during the call.
    let d = unsafe { [*d, *d.add(1), *d.add(2)] }.map(|c| c.to_f64());
    let Some(c) = (unsafe { ctx.cast::<Ctx>().as_mut() }) else {
        return T::ONE;
    };
    assert_eq!(c.tag, TAG, "project_fn: ctx not passed through");
    let n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    // Not unit, or NaN.
    c.out_of_domain |= (n2 - 1.0).abs() > 1e-5 || n2.is_nan();
    T::from_f64(c.next(d[2] + 0.25 * d[0] * d[1]))
}
