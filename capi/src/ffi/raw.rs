//! Pointer checks, the helpers every family shares, and the panic guard: the only way C
//! pointers become Rust slices.
//!
//! Order of checks in every export: pointers (null, alignment, length * size <= isize::MAX,
//! length >= required, overlap), then values, then compute, then write. Output buffers may
//! be uninitialized in C, so they become `&mut [T]` only after all checks passed, by zeroing
//! them through the raw pointer first.
//!
//! Overlap: C may pass the same memory as an input and an output. A Rust `&[T]` and a
//! `&mut [T]` over the same bytes would be undefined behaviour, so every export either
//! proves the pair disjoint ([`disjoint`], `SPHARM_ERR_OVERLAP` otherwise) or reads the
//! input completely before the first write (copies of small inputs, [`detached`],
//! [`zip_inout`]), which gives the result of the out-of-place call bit for bit.

use super::status::*;
use core::mem::MaybeUninit;
use spharm::Real;

pub(crate) type Status = Result<(), i32>;

fn check_ptr<T>(p: *const T, len: usize) -> Result<(), i32> {
    if p.is_null() {
        return Err(SPHARM_ERR_NULL_POINTER);
    }
    if !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        return Err(SPHARM_ERR_MISALIGNED);
    }
    match len.checked_mul(core::mem::size_of::<T>()) {
        Some(bytes) if bytes <= isize::MAX as usize => Ok(()),
        _ => Err(SPHARM_ERR_BAD_LENGTH),
    }
}

/// `(lmax+1)^2`, or the error for a band limit above the library's limit.
pub(crate) fn count(lmax: u32) -> Result<usize, i32> {
    let l = lmax as usize;
    if l > spharm::LMAX_LIMIT {
        return Err(SPHARM_ERR_LMAX_TOO_LARGE);
    }
    spharm::count(l).ok_or(SPHARM_ERR_LMAX_TOO_LARGE)
}

/// `a * b`, or `SPHARM_ERR_BAD_LENGTH` when it overflows (no buffer can have that length).
pub(crate) fn mul(a: usize, b: usize) -> Result<usize, i32> {
    a.checked_mul(b).ok_or(SPHARM_ERR_BAD_LENGTH)
}

/// `[[T; A]; B]` as `[T; A * B]` (`A * B` spelled out by the caller as `N`).
pub(crate) fn flatten<T: Real, const A: usize, const B: usize, const N: usize>(
    v: [[T; A]; B],
) -> [T; N] {
    let mut out = [T::ZERO; N];
    for (o, x) in out.iter_mut().zip(v.iter().flatten()) {
        *o = *x;
    }
    out
}

/// The bytes `[start, end)` a buffer's used part occupies.
#[derive(Clone, Copy)]
pub(crate) struct Span {
    start: usize,
    end: usize,
}

impl Span {
    /// The first `n` elements at `p` (a checked pointer: `n * size_of::<T>()` fits `isize`).
    pub(crate) fn at<T>(p: *const T, n: usize) -> Span {
        let start = p as usize;
        let bytes = n.saturating_mul(core::mem::size_of::<T>());
        Span {
            start,
            end: start.saturating_add(bytes),
        }
    }

    /// The bytes of a slice.
    pub(crate) fn of<T>(s: &[T]) -> Span {
        Span::at(s.as_ptr(), s.len())
    }

    /// True when the two share a byte (empty spans share none).
    pub(crate) fn overlaps(self, other: Span) -> bool {
        self.start < self.end
            && other.start < other.end
            && self.start < other.end
            && other.start < self.end
    }
}

/// `SPHARM_ERR_OVERLAP` when `out` (the part of an output that will be written) shares a
/// byte with any of `others` (the parts read of the inputs, or other outputs).
pub(crate) fn disjoint(out: Span, others: &[Span]) -> Status {
    if others.iter().any(|o| out.overlaps(*o)) {
        Err(SPHARM_ERR_OVERLAP)
    } else {
        Ok(())
    }
}

/// The most elements an export copies to the stack to work in place ([`detached`]): bands
/// 0..=15, 2 KiB of doubles (1 KiB of floats).
pub(crate) const IN_PLACE_MAX: usize = 256;

/// Calls `f` with the `n` elements at `input`, or, when they share a byte with `out` (the
/// part that `f` will write), with a stack copy of them: the out-of-place result either way.
/// An overlapping input longer than [`IN_PLACE_MAX`] gives `SPHARM_ERR_OVERLAP` and `f` is
/// not called.
///
/// The input is a pointer, not a slice: a reference argument stays protected for the whole
/// call, and `f` writes over it.
///
/// # Safety
/// `input` must be a checked pointer valid for reads of `n` initialized elements, and no
/// one else may write them during the call.
pub(crate) unsafe fn detached<T: Real, R>(
    input: *const T,
    n: usize,
    out: Span,
    f: impl FnOnce(&[T]) -> Result<R, i32>,
) -> Result<R, i32> {
    if !Span::at(input, n).overlaps(out) {
        // SAFETY: the caller's contract; disjoint from what f writes.
        return f(unsafe { core::slice::from_raw_parts(input, n) });
    }
    // SAFETY: forwarded.
    unsafe { copied(input, n, f) }
}

/// [`detached`]'s copy, in its own frame so that the 2 KiB are on the stack only when used.
///
/// # Safety
/// As [`detached`].
#[inline(never)]
unsafe fn copied<T: Real, R>(
    input: *const T,
    n: usize,
    f: impl FnOnce(&[T]) -> Result<R, i32>,
) -> Result<R, i32> {
    let mut buf = [T::ZERO; IN_PLACE_MAX];
    let copy = buf.get_mut(..n).ok_or(SPHARM_ERR_OVERLAP)?;
    // SAFETY: n elements readable (the caller's contract); the stack copy is not the
    // caller's memory. No reference to the input exists while f writes over it.
    unsafe { core::ptr::copy_nonoverlapping(input, copy.as_mut_ptr(), n) };
    f(copy)
}

/// Elements per chunk of [`zip_inout`]'s stack copy.
const CHUNK: usize = 64;

/// `f(a, b)` over the first `n` elements of the in/out buffer `a` and the input `b`, which
/// may overlap in any way. Disjoint: one call over the whole buffers. Overlapping: chunk by
/// chunk, each chunk of `b` copied to the stack before the chunk of `a` is written, in the
/// order that reads every element of `b` before it is overwritten (ascending when `b`
/// starts at or after `a`, descending when before). For an `f` that is element-wise
/// (`a[i]` depends on `a[i]` and `b[i]` only) this is the out-of-place result bit for bit.
///
/// # Safety
/// `a` must be valid for reads and writes of `n` initialized elements and `b` for reads of
/// `n` (both checked pointers), and no one else may access either during the call.
pub(crate) unsafe fn zip_inout<T: Real>(
    a: Out<T>,
    b: *const T,
    n: usize,
    mut f: impl FnMut(&mut [T], &[T]),
) -> Status {
    check_len(n, a.len)?;
    if !Span::at(a.ptr, n).overlaps(Span::at(b, n)) {
        // SAFETY: the caller's contract; disjoint, so the two slices do not alias.
        let (a, b) = unsafe {
            (
                core::slice::from_raw_parts_mut(a.ptr, n),
                core::slice::from_raw_parts(b, n),
            )
        };
        f(a, b);
        return Ok(());
    }
    let ascending = b as usize >= a.ptr as usize;
    let chunks = n.div_ceil(CHUNK);
    let mut buf = [T::ZERO; CHUNK];
    for c in 0..chunks {
        let c = if ascending { c } else { chunks - 1 - c };
        let start = c * CHUNK;
        let len = CHUNK.min(n - start);
        let copy = buf.get_mut(..len).ok_or(SPHARM_ERR_OVERLAP)?;
        // SAFETY: start + len <= n elements of b are readable; the stack copy does not
        // overlap the caller's memory. No reference to b's memory exists.
        unsafe { core::ptr::copy_nonoverlapping(b.add(start), copy.as_mut_ptr(), len) };
        // SAFETY: start + len <= n elements of a are writable; the only live reference to
        // them is this one (b was read through its raw pointer).
        let chunk = unsafe { core::slice::from_raw_parts_mut(a.ptr.add(start), len) };
        f(chunk, copy);
    }
    Ok(())
}

/// Checks that `len >= needed`.
pub(crate) fn check_len(needed: usize, len: usize) -> Status {
    if len < needed {
        Err(SPHARM_ERR_BUFFER_TOO_SMALL)
    } else {
        Ok(())
    }
}

/// A read-only view of `len` elements at `p`.
///
/// # Safety
/// If `p` is non-null and aligned, it must be valid for reads of `len` initialized elements
/// for `'a`, and not written by anyone during `'a`.
pub(crate) unsafe fn in_slice<'a, T>(p: *const T, len: usize) -> Result<&'a [T], i32> {
    check_ptr(p, len)?;
    // SAFETY: non-null, aligned and of a valid byte length (checked above); validity for
    // reads is the caller's contract.
    Ok(unsafe { core::slice::from_raw_parts(p, len) })
}

/// Checks an input pointer without creating a slice (for inputs that may overlap an
/// output, read through the pointer itself).
pub(crate) fn in_ptr<T>(p: *const T, len: usize) -> Result<*const T, i32> {
    check_ptr(p, len)?;
    Ok(p)
}

/// A read-only view of the `N` elements at `p` as an array, without copying them (a copy
/// of 27 or 28 doubles is a frame of its own on small targets).
///
/// # Safety
/// As [`in_slice`] with `len = N`: the view must not be used after anything writes the
/// memory (an output over it may be written once the view's last use has passed).
pub(crate) unsafe fn in_ref<'a, T, const N: usize>(p: *const T) -> Result<&'a [T; N], i32> {
    check_ptr(p, N)?;
    // SAFETY: non-null, aligned, N elements of valid byte length (checked above); validity
    // for reads is the caller's contract. [T; N] has the layout of N consecutive T.
    Ok(unsafe { &*p.cast::<[T; N]>() })
}

/// Copies `N` elements at `p` (fixed-size C array arguments such as `dir[3]`).
///
/// # Safety
/// As [`in_slice`] with `len = N`.
pub(crate) unsafe fn in_array<T: Copy + Default, const N: usize>(
    p: *const T,
) -> Result<[T; N], i32> {
    // SAFETY: forwarded contract.
    let s = unsafe { in_slice(p, N)? };
    let mut a = [T::default(); N];
    a.copy_from_slice(s.get(..N).ok_or(SPHARM_ERR_BUFFER_TOO_SMALL)?);
    Ok(a)
}

/// A checked output pointer: non-null, aligned, `len` elements of valid byte length.
/// Nothing has been written through it yet.
pub(crate) struct Out<T> {
    ptr: *mut T,
    len: usize,
}

/// Checks an output pointer without writing through it.
pub(crate) fn out_ptr<T>(p: *mut T, len: usize) -> Result<Out<T>, i32> {
    check_ptr(p as *const T, len)?;
    Ok(Out { ptr: p, len })
}

impl<T: Real> Out<T> {
    /// The number of elements the caller declared.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// The bytes of the first `n` elements (the part an export will write).
    pub(crate) fn span(&self, n: usize) -> Span {
        Span::at(self.ptr, n)
    }

    /// The first `n` elements as a shared slice, to read an in/out buffer before writing it
    /// (other shared views may overlap it; no `&mut` view may exist while it lives).
    ///
    /// # Safety
    /// The pointer must be valid for reads of `n` initialized elements for `'a`, and not
    /// written during `'a`.
    pub(crate) unsafe fn view<'a>(&self, n: usize) -> Result<&'a [T], i32> {
        check_len(n, self.len)?;
        // SAFETY: n <= len elements, readable and initialized (caller's contract).
        Ok(unsafe { core::slice::from_raw_parts(self.ptr, n) })
    }

    /// The first `n` elements, zeroed, as a slice: call only once every check has passed.
    ///
    /// # Safety
    /// The pointer must be valid for writes of `len` elements for `'a` and not accessed by
    /// anyone else during `'a`.
    pub(crate) unsafe fn zeroed<'a>(self, n: usize) -> Result<&'a mut [T], i32> {
        check_len(n, self.len)?;
        // SAFETY: n <= len elements are valid for writes (caller's contract); zeroing makes
        // them initialized f32/f64 values (all-zero bits are +0.0) before a slice exists.
        unsafe {
            core::ptr::write_bytes(self.ptr, 0, n);
            Ok(core::slice::from_raw_parts_mut(self.ptr, n))
        }
    }

    /// The first `n` elements, set to the `n` elements at `input` by a `memmove` (any overlap
    /// of the two gives the input's values), as a slice: call only once every check has
    /// passed, and only when no reference to the input is alive.
    ///
    /// # Safety
    /// `input` must be a checked pointer valid for reads of `n` initialized elements; the
    /// output pointer must be valid for writes of `len` elements for `'a` and not accessed by
    /// anyone else during `'a`.
    pub(crate) unsafe fn moved_from<'a>(
        self,
        input: *const T,
        n: usize,
    ) -> Result<&'a mut [T], i32> {
        check_len(n, self.len)?;
        // SAFETY: n elements readable at input and writable at ptr (caller's contract);
        // ptr::copy is a memmove, correct for overlapping ranges, and leaves the n output
        // elements initialized before a slice exists.
        unsafe {
            core::ptr::copy(input, self.ptr, n);
            Ok(core::slice::from_raw_parts_mut(self.ptr, n))
        }
    }

    /// The first `n` elements as a slice, for in/out buffers the caller initialized.
    ///
    /// # Safety
    /// The pointer must be valid for reads and writes of `len` initialized elements for
    /// `'a` and not accessed by anyone else during `'a`.
    pub(crate) unsafe fn initialized<'a>(self, n: usize) -> Result<&'a mut [T], i32> {
        check_len(n, self.len)?;
        // SAFETY: caller's contract; n <= len.
        Ok(unsafe { core::slice::from_raw_parts_mut(self.ptr, n) })
    }

    /// The first `n` elements as possibly-uninitialized slots, written with
    /// `MaybeUninit::write` (no zeroing pass).
    ///
    /// # Safety
    /// The pointer must be valid for writes of `len` elements for `'a` and not accessed by
    /// anyone else during `'a`.
    pub(crate) unsafe fn uninit<'a>(self, n: usize) -> Result<&'a mut [MaybeUninit<T>], i32> {
        check_len(n, self.len)?;
        // SAFETY: n <= len elements are valid for writes; MaybeUninit<T> has T's layout and
        // no validity requirement, so a slice over uninitialized memory is sound.
        Ok(unsafe { core::slice::from_raw_parts_mut(self.ptr.cast::<MaybeUninit<T>>(), n) })
    }

    /// Writes `values` to the first `values.len()` elements (checked against the declared
    /// length first; nothing is written when it is shorter).
    ///
    /// # Safety
    /// The pointer must be valid for writes of `len` elements and not accessed by anyone
    /// else during the call.
    pub(crate) unsafe fn put(self, values: &[T]) -> Status {
        // SAFETY: forwarded contract.
        let dst = unsafe { self.uninit(values.len())? };
        for (d, &v) in dst.iter_mut().zip(values) {
            d.write(v);
        }
        Ok(())
    }

    /// Writes the first `n` values of `values` to the first `n` elements (checked against
    /// the declared length first; nothing is written when it is shorter).
    ///
    /// # Safety
    /// As [`Out::put`].
    pub(crate) unsafe fn put_iter<'v>(
        self,
        n: usize,
        values: impl IntoIterator<Item = &'v T>,
    ) -> Status
    where
        T: 'v,
    {
        // SAFETY: forwarded contract.
        let dst = unsafe { self.uninit(n)? };
        for (d, &v) in dst.iter_mut().zip(values) {
            d.write(v);
        }
        Ok(())
    }

    /// Writes one value (scalar outputs).
    ///
    /// # Safety
    /// The pointer must be valid for a write of one element.
    pub(crate) unsafe fn write(self, v: T) {
        // SAFETY: non-null and aligned (checked at construction); valid for writes by the
        // caller's contract.
        unsafe { self.ptr.write(v) }
    }
}

/// The first `(lmax+1)^2` elements of an in/out coefficient buffer the caller initialized.
///
/// # Safety
/// `p` must be valid for reads and writes of `len` initialized elements, unaliased.
pub(crate) unsafe fn inout<'a, T: Real>(
    p: *mut T,
    len: usize,
    lmax: u32,
) -> Result<&'a mut [T], i32> {
    let out = out_ptr(p, len)?;
    let n = count(lmax)?;
    // SAFETY: forwarded contract.
    unsafe { out.initialized(n) }
}

/// Computes one value with `f` and writes it to the scalar output `out` (checked first;
/// written only on success).
///
/// `f` may capture values only, never a slice of the caller's memory: as a part of an
/// argument it stays protected for the whole call, and `out` may overlap it. Exports whose
/// value depends on buffers compute it themselves and then write.
///
/// # Safety
/// `out`, if non-null and aligned, must be valid for a write of one element.
pub(crate) unsafe fn scalar_impl<T: Real>(
    out: *mut T,
    f: impl FnOnce() -> Result<T, spharm::Error>,
) -> Status {
    let out = out_ptr(out, 1)?;
    let v = to_status(f())?;
    // SAFETY: checked by out_ptr; the caller's contract.
    unsafe { out.write(v) };
    Ok(())
}

/// Writes `values` into an output of at least `values.len()` elements (checked).
///
/// # Safety
/// `out`, if non-null and aligned, must be valid for writes of `out_len` elements.
pub(crate) unsafe fn write_all<T: Real>(out: *mut T, out_len: usize, values: &[T]) -> Status {
    let out = out_ptr(out, out_len)?;
    // SAFETY: forwarded contract.
    unsafe { out.put(values) }
}

/// Runs an export's body and turns its result into a status code. On hosted targets a
/// panic (there is no panic path; CI checks this) is caught and reported as
/// `SPHARM_ERR_PANIC` instead of unwinding into C.
#[inline(always)]
pub(crate) fn guard(body: impl FnOnce() -> Status) -> i32 {
    #[cfg(all(not(target_os = "none"), not(feature = "no-panic-check")))]
    let result = match std::panic::catch_unwind(std::panic::AssertUnwindSafe(body)) {
        Ok(r) => r,
        Err(_) => Err(SPHARM_ERR_PANIC),
    };
    #[cfg(any(target_os = "none", feature = "no-panic-check"))]
    let result = body();
    match result {
        Ok(()) => SPHARM_OK,
        Err(c) => c,
    }
}
