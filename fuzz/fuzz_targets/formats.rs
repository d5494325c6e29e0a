//! Fuzzes the engine formats (spharm_to_/_from_ unity, unity_shader, threejs, filament),
//! the axis remaps (spharm_remap_axes, _z_up_to_y_up, _y_up_to_z_up), the streaming
//! accumulator (spharm_accumulator_len, _accumulate, _accumulate_finish,
//! _accumulate_merge_f64) and the truncation errors (spharm_irradiance_rms_error,
//! _radiance_rms_error, _irradiance_error_bound, _irradiance_bands_for_tolerance), f32 and
//! f64. The accumulator's state is double for both precisions; the int32_t map, the
//! uint32_t band limit and the size_t length are pointers of their own types, checked by
//! hand.
#![no_main]

mod common;

use common::*;
use libfuzzer_sys::fuzz_target;

const LMAX_SPECIALS: &[u32] = &[65535, 65536, 1 << 20, u32::MAX, 4096];
const HUGE_COUNTS: &[usize] = &[usize::MAX, usize::MAX / 2, usize::MAX / 3 + 1, 1 << 62];

/// This target's exports, as an extension of `F`.
macro_rules! ffi_ext {
    ($trait:ident { $( $name:ident ( $($arg:ident : $ty:ty),* $(,)? ) => $f64:ident, $f32:ident; )* }) => {
        trait $trait: F {
            $( #[allow(clippy::too_many_arguments)] unsafe fn $name($($arg: $ty),*) -> i32; )*
        }
        impl $trait for f64 {
            $( unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: forwarded; every caller passes buffers as the export's # Safety asks.
                unsafe { $f64($($arg),*) }
            } )*
        }
        impl $trait for f32 {
            $( unsafe fn $name($($arg: $ty),*) -> i32 {
                // SAFETY: as above.
                unsafe { $f32($($arg),*) }
            } )*
        }
    };
}

include!("../../capi/src/ffi/tests/table/formats.rs");

fuzz_target!(|data: &[u8]| {
    let mut r = Input::new(data);
    let op = r.u8();
    if r.bool() {
        run::<f64>(op, &mut r)
    } else {
        run::<f32>(op, &mut r)
    }
});

fn run<T: FormatsFfi>(op: u8, r: &mut Input) {
    match op % 18 {
        op @ 0..=7 => convert::<T>(op, r),
        8 => remap_axes::<T>(r),
        9 => fixed_remap::<T>(r, true),
        10 => fixed_remap::<T>(r, false),
        11 => accumulator_len::<T>(r),
        12 => accumulate::<T>(r),
        13 => finish::<T>(r),
        14 => merge(r),
        15 => error::<T>(r, 0),
        16 => error::<T>(r, 1),
        _ => bands::<T>(r),
    }
}

fn kind(r: &mut Input) -> Kind {
    match r.u8() % 16 {
        0 => Kind::Null,
        1 => Kind::Misaligned,
        _ => Kind::Valid,
    }
}

/// A pointer of kind `kind` to `store[1..]` (guards at both ends), for non-float arguments.
fn raw_ptr<U>(kind: Kind, store: &mut [U]) -> *mut U {
    match kind {
        Kind::Null => core::ptr::null_mut(),
        Kind::Valid => store[1..].as_mut_ptr(),
        Kind::Misaligned => store[1..].as_mut_ptr().cast::<u8>().wrapping_add(1).cast(),
    }
}

/// A stand-in of type `T` with the pointer errors of `b` (a double buffer, or a pointer of
/// another type when `b` is None), for `Expect::new`.
fn proxy<T: F>(kind: Kind, b: Option<&Buf<f64>>) -> Buf<T> {
    let declared = match b {
        None => Some(0),
        Some(b) => match b.declared {
            Some(n) if n.checked_mul(8).is_some_and(|x| x <= isize::MAX as usize) => Some(0),
            Some(_) => Some(usize::MAX),
            None => None,
        },
    };
    Buf::new(kind, Vec::new(), declared)
}

/// The state length as the C ABI computes it, or the error for the shape.
fn state_len(lmax: u32, channels: usize) -> Result<usize, i32> {
    let n = count(lmax).ok_or(SPHARM_ERR_LMAX_TOO_LARGE)?;
    if channels == 0 {
        return Err(SPHARM_ERR_DOMAIN);
    }
    channels
        .checked_mul(n)
        .and_then(|x| x.checked_add(2))
        .ok_or(SPHARM_ERR_BAD_LENGTH)
}

// ---------------------------------------------------------------------------------------
// Engine formats
// ---------------------------------------------------------------------------------------

type Convert<T> = unsafe fn(*const T, usize, *mut T, usize) -> i32;

fn convert<T: FormatsFfi>(op: u8, r: &mut Input) {
    let all: [(&str, Convert<T>, usize, usize); 8] = [
        ("to_unity", T::c_to_unity, 27, 27),
        ("from_unity", T::c_from_unity, 27, 27),
        ("to_unity_shader", T::c_to_unity_shader, 27, 28),
        ("from_unity_shader", T::c_from_unity_shader, 28, 27),
        ("to_threejs", T::c_to_threejs, 27, 27),
        ("from_threejs", T::c_from_threejs, 27, 27),
        ("to_filament", T::c_to_filament, 27, 27),
        ("from_filament", T::c_from_filament, 27, 27),
    ];
    let (name, f, m, n) = all[op as usize];
    let mut input = r.input::<T>(m);
    let mut out = r.output::<T>(n);
    let mut e = Expect::new(format!("{name}_{}", T::NAME), &[&input, &out]);
    e.length(
        input.dlen() < m || out.dlen() < n,
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    // SHC.w, the last of the 28 shader constants, is not read.
    let read = if name == "from_unity_shader" { 27 } else { m };
    if input.len >= m {
        let v = &input.initial()[..read];
        e.value(!finite(v), SPHARM_ERR_NON_FINITE);
        // Finite values whose conversion does not fit.
        if finite(v) && !moderate(v, 1e30) {
            e.value(true, SPHARM_ERR_OVERFLOW);
            e.also(SPHARM_OK, "large values that still fit");
        }
    }
    let st = unsafe { f(input.cptr(), input.dlen(), out.ptr(), out.dlen()) };
    if !e.check(st, &[&input], &[(&out, n)]) {
        return;
    }
    let v = &out.data()[..n];
    assert!(finite(v), "{name}: {v:?}");
    if moderate(&input.data()[..m], 1e6) {
        if name == "to_unity_shader" {
            assert_eq!(v[27], T::ONE, "to_unity_shader: SHC.w");
        }
        // The inverse gives the input back.
        let (back, inv): (Convert<T>, usize) = match name {
            "to_unity" => (T::c_from_unity, 27),
            "to_unity_shader" => (T::c_from_unity_shader, 27),
            "to_threejs" => (T::c_from_threejs, 27),
            "to_filament" => (T::c_from_filament, 27),
            _ => return,
        };
        let mut b = vec![T::ZERO; inv];
        assert_eq!(
            unsafe { back(v.as_ptr(), n, b.as_mut_ptr(), inv) },
            SPHARM_OK
        );
        let a = &input.data()[..m];
        let scale = a.iter().map(|x| x.to_f64().abs()).fold(1e-30, f64::max);
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(
                (x.to_f64() - y.to_f64()).abs() <= 8.0 * (T::SLACK - 1.0) * scale,
                "{name} round trip at {k}: {x:?} -> {y:?}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Axis remaps
// ---------------------------------------------------------------------------------------

/// Band energies are kept by a remap (a rotation, and a sign per band).
fn energies_kept<T: F>(lmax: u32, a: &[T], b: &[T], what: &str) {
    for l in 0..=lmax as usize {
        let energy = |v: &[T]| {
            v[l * l..(l + 1) * (l + 1)]
                .iter()
                .map(|x| x.to_f64().powi(2))
                .sum::<f64>()
        };
        let (ea, eb) = (energy(a), energy(b));
        let tol = if T::NAME == "f64" { 1e-9 } else { 2e-3 };
        assert!(
            (ea - eb).abs() <= tol * ea + 1e-60,
            "{what}: band {l} energy {ea:e} -> {eb:e}"
        );
    }
}

fn remap_axes<T: FormatsFfi>(r: &mut Input) {
    let lmax = r.lmax(12, LMAX_SPECIALS);
    let n = count(lmax);
    // A signed permutation, or arbitrary values.
    let map: [i32; 3] = if r.u8() % 4 == 0 {
        [r.u32() as i32, r.u32() as i32, r.u32() as i32].map(|v| if r.bool() { v % 5 } else { v })
    } else {
        let p = [
            [1, 2, 3],
            [1, 3, 2],
            [2, 1, 3],
            [2, 3, 1],
            [3, 1, 2],
            [3, 2, 1],
        ][r.u8() as usize % 6];
        let s = r.u8();
        core::array::from_fn(|i| if s >> i & 1 == 1 { -p[i] } else { p[i] })
    };
    let valid_map = {
        let mut a = map.map(|v| v.unsigned_abs());
        a.sort_unstable();
        a == [1, 2, 3]
    };
    let map_kind = kind(r);
    let mut map_store = [0i32, map[0], map[1], map[2], 0, 0];
    let map_init = map_store;
    let mut input = r.input::<T>(n.unwrap_or(4));
    let mut out = Buf::new(kind(r), vec![T::SENTINEL; input.len], input.declared);
    let mut e = Expect::new(
        format!("remap_axes_{} lmax {lmax} {map:?}", T::NAME),
        &[&proxy::<T>(map_kind, None), &input, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| input.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.value(!valid_map, SPHARM_ERR_DOMAIN);
    if let Some(n) = n.filter(|&n| n <= input.len) {
        e.value(!finite(&input.initial()[..n]), SPHARM_ERR_NON_FINITE);
    }
    let st = unsafe {
        T::c_remap_axes(
            lmax,
            raw_ptr(map_kind, &mut map_store),
            input.cptr(),
            out.ptr(),
            input.dlen(),
        )
    };
    assert_eq!(map_store, map_init, "remap_axes: map changed");
    let n = n.unwrap_or(0);
    if e.check(st, &[&input], &[(&out, n)]) && moderate(&input.data()[..n], 1e6) {
        assert!(
            finite(&out.data()[..n]),
            "remap_axes: {:?}",
            &out.data()[..n]
        );
        energies_kept(lmax, input.data(), out.data(), "remap_axes");
    }
}

fn fixed_remap<T: FormatsFfi>(r: &mut Input, z_to_y: bool) {
    let lmax = r.lmax(12, LMAX_SPECIALS);
    let n = count(lmax);
    let mut input = r.input::<T>(n.unwrap_or(4));
    let mut out = Buf::new(kind(r), vec![T::SENTINEL; input.len], input.declared);
    let name = if z_to_y {
        "z_up_to_y_up"
    } else {
        "y_up_to_z_up"
    };
    let mut e = Expect::new(format!("{name}_{} lmax {lmax}", T::NAME), &[&input, &out]);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| input.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if let Some(n) = n.filter(|&n| n <= input.len) {
        e.value(!finite(&input.initial()[..n]), SPHARM_ERR_NON_FINITE);
    }
    let (f, g): (
        unsafe fn(u32, *const T, *mut T, usize) -> i32,
        unsafe fn(u32, *const T, *mut T, usize) -> i32,
    ) = if z_to_y {
        (T::c_z_up_to_y_up, T::c_y_up_to_z_up)
    } else {
        (T::c_y_up_to_z_up, T::c_z_up_to_y_up)
    };
    let st = unsafe { f(lmax, input.cptr(), out.ptr(), input.dlen()) };
    let n = n.unwrap_or(0);
    if e.check(st, &[&input], &[(&out, n)]) && moderate(&input.data()[..n], 1e6) {
        assert!(finite(&out.data()[..n]), "{name}: {:?}", &out.data()[..n]);
        energies_kept(lmax, input.data(), out.data(), name);
        // The other one undoes it.
        let mut back = vec![T::ZERO; n];
        assert_eq!(
            unsafe { g(lmax, out.data().as_ptr(), back.as_mut_ptr(), n) },
            SPHARM_OK
        );
        let a = &input.data()[..n];
        let scale = a.iter().map(|x| x.to_f64().abs()).fold(1e-30, f64::max);
        let tol = if T::NAME == "f64" { 1e-11 } else { 1e-4 } * (1.0 + lmax as f64);
        for (k, (x, y)) in a.iter().zip(&back).enumerate() {
            assert!(
                (x.to_f64() - y.to_f64()).abs() <= tol * scale,
                "{name} and back, {k}: {x:?} -> {y:?}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// The streaming accumulator
// ---------------------------------------------------------------------------------------

fn accumulator_len<T: FormatsFfi>(r: &mut Input) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let channels = r.count(8, HUGE_COUNTS);
    let k = kind(r);
    const SENT: usize = 0xA5A5_5A5A;
    let mut store = [SENT; 4];
    let mut e = Expect::new(
        format!("accumulator_len lmax {lmax}, {channels} channels"),
        &[&proxy::<T>(k, None)],
    );
    let want = state_len(lmax, channels);
    if let Err(c) = want {
        e.length(true, c);
    }
    let st = unsafe { spharm_accumulator_len(lmax, channels, raw_ptr(k, &mut store)) };
    if e.check::<T>(st, &[], &[]) {
        assert_eq!(store[1], want.unwrap(), "accumulator_len");
        assert_eq!([store[0], store[2], store[3]], [SENT; 3]);
    } else {
        assert_eq!(store, [SENT; 4], "accumulator_len: written on error");
    }
}

fn accumulate<T: FormatsFfi>(r: &mut Input) {
    let lmax = r.lmax(8, LMAX_SPECIALS);
    let channels = r.count(4, HUGE_COUNTS);
    let len = state_len(lmax, channels);
    let mut dir = r.fixed_input::<T>(3);
    let mut value = r.derived::<T>(channels, 1, false);
    let weight: T = r.real();
    let mut acc = r.inout::<f64>(*len.as_ref().unwrap_or(&4));
    let mut e = Expect::new(
        format!("accumulate_{} lmax {lmax}, {channels} channels", T::NAME),
        &[&dir, &value, &proxy::<T>(acc.kind, Some(&acc))],
    )
    .scalars(&[weight]);
    match len {
        Err(c) => e.length(true, c),
        Ok(len) => e.length(acc.dlen() < len, SPHARM_ERR_BUFFER_TOO_SMALL),
    }
    if let Some(c) = dir_error(dir.initial()) {
        e.value(true, c);
    }
    e.value(!weight.is_finite(), SPHARM_ERR_NON_FINITE);
    if value.len == channels {
        e.value(!finite(value.initial()), SPHARM_ERR_NON_FINITE);
    }
    let st = unsafe {
        T::c_accumulate(
            lmax,
            dir.cptr(),
            value.cptr(),
            channels,
            weight,
            acc.ptr(),
            acc.dlen(),
        )
    };
    if e.check(st, &[&dir, &value], &[]) {
        let len = len.unwrap();
        assert!(
            acc.unchanged_from(len),
            "accumulate: written past the state"
        );
        // N += 1, W += weight.
        let (a, b) = (acc.initial(), acc.data());
        let n = a[0] + 1.0;
        assert!(same_result(b[0], n), "accumulate: N {n} {}", b[0]);
        let w = a[1] + weight.to_f64();
        assert!(same_result(b[1], w), "accumulate: W {w} {}", b[1]);
    } else {
        assert!(acc.unchanged(), "accumulate: state written on error {st}");
    }
}

fn finish<T: FormatsFfi>(r: &mut Input) {
    let lmax = r.lmax(8, LMAX_SPECIALS);
    let channels = r.count(3, HUGE_COUNTS);
    let norm = (r.u8() % 6) as i32 - 1;
    let norm = if r.u8() == 0 { r.u32() as i32 } else { norm };
    let len = state_len(lmax, channels);
    let mut acc = r.input::<f64>(*len.as_ref().unwrap_or(&4));
    // Mostly a plausible sample count and total weight.
    if acc.len >= 2 && r.bool() {
        let (c, w) = (r.u8() as f64, r.real::<f64>());
        acc = Buf::new(
            acc.kind,
            [&[c, w][..], &acc.data()[2..]].concat(),
            acc.declared,
        );
    }
    let total = len.ok().map(|l| l - 2);
    let mut out = r.output::<T>(total.unwrap_or(4).min(CAP));
    let mut e = Expect::new(
        format!(
            "accumulate_finish_{} lmax {lmax}, {channels} channels, {norm}",
            T::NAME
        ),
        &[&proxy::<T>(acc.kind, Some(&acc)), &out],
    );
    match len {
        Err(c) => e.length(true, c),
        Ok(len) => e.length(
            acc.dlen() < len || out.dlen() < len - 2,
            SPHARM_ERR_BUFFER_TOO_SMALL,
        ),
    }
    // The value checks, as documented.
    let s = acc.initial();
    if let Some(len) = len.ok().filter(|&l| s.len() >= l) {
        let (count, w) = (s[0], s[1]);
        let four_pi = 4.0 * core::f64::consts::PI;
        let factor = match norm {
            SPHARM_NORMALIZE_SUM => Some(1.0),
            // A NaN count passes this test, and then overflows (documented for NaN).
            SPHARM_NORMALIZE_PER_SAMPLE | SPHARM_NORMALIZE_UNIFORM_SPHERE if count <= 0.0 => None,
            SPHARM_NORMALIZE_PER_SAMPLE => Some(1.0 / count),
            SPHARM_NORMALIZE_UNIFORM_SPHERE => Some(four_pi / count),
            SPHARM_NORMALIZE_TOTAL_WEIGHT if w != 0.0 && w.is_finite() => Some(four_pi / w),
            _ => None,
        };
        match factor {
            None => e.value(true, SPHARM_ERR_DOMAIN),
            Some(f) => {
                let fits = s[2..len].iter().all(|&v| {
                    let x = if norm == SPHARM_NORMALIZE_SUM {
                        v
                    } else {
                        v * f
                    };
                    T::from_f64(x).is_finite()
                });
                e.value(!fits, SPHARM_ERR_OVERFLOW);
            }
        }
    } else if !(0..=3).contains(&norm) {
        e.value(true, SPHARM_ERR_DOMAIN);
    }
    let st = unsafe {
        T::c_accumulate_finish(
            lmax,
            channels,
            norm,
            acc.cptr(),
            acc.dlen(),
            out.ptr(),
            out.dlen(),
        )
    };
    assert!(acc.unchanged(), "accumulate_finish: state changed");
    let total = total.unwrap_or(0);
    if e.check(st, &[], &[(&out, total)]) {
        assert!(finite(&out.data()[..total]), "accumulate_finish");
        if norm == SPHARM_NORMALIZE_SUM {
            for (o, s) in out.data()[..total].iter().zip(&acc.data()[2..]) {
                assert_eq!(o.bits(), T::from_f64(*s).bits(), "accumulate_finish: sum");
            }
        }
    }
}

/// spharm_accumulate_merge_f64 (double only).
fn merge(r: &mut Input) {
    let lmax = r.lmax(8, LMAX_SPECIALS);
    let channels = r.count(3, HUGE_COUNTS);
    let len = state_len(lmax, channels);
    let mut acc = r.inout::<f64>(*len.as_ref().unwrap_or(&4));
    let mut other = r.input::<f64>(*len.as_ref().unwrap_or(&4));
    let mut e = Expect::new(
        format!("accumulate_merge lmax {lmax}, {channels} channels"),
        &[&other, &acc],
    );
    match len {
        Err(c) => e.length(true, c),
        Ok(len) => e.length(
            acc.dlen() < len || other.dlen() < len,
            SPHARM_ERR_BUFFER_TOO_SMALL,
        ),
    }
    let st = unsafe {
        spharm_accumulate_merge_f64(
            lmax,
            channels,
            acc.ptr(),
            acc.dlen(),
            other.cptr(),
            other.dlen(),
        )
    };
    let len = len.unwrap_or(0);
    if e.check(st, &[&other], &[(&acc, len)]) {
        for (k, (a, (b, c))) in acc
            .data()
            .iter()
            .zip(acc.initial().iter().zip(other.data()))
            .take(len)
            .enumerate()
        {
            assert!(same_result(*a, b + c), "merge at {k}: {b} + {c} gave {a}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// Truncation error
// ---------------------------------------------------------------------------------------

type ErrorFn<T> = unsafe fn(u32, *const T, usize, u32, *mut T) -> i32;

fn error<T: FormatsFfi>(r: &mut Input, which: u8) {
    let which = (which + 2 * (r.u8() & 1)) % 3;
    let (name, f): (&str, ErrorFn<T>) = match which {
        0 => ("irradiance_rms_error", T::c_irradiance_rms_error),
        1 => ("radiance_rms_error", T::c_radiance_rms_error),
        _ => ("irradiance_error_bound", T::c_irradiance_error_bound),
    };
    let lmax = r.lmax(24, LMAX_SPECIALS);
    let n = count(lmax);
    let band_limit = if r.u8() < 16 {
        u32::MAX
    } else {
        r.u8() as u32 % 26
    };
    let mut light = r.input::<T>(n.unwrap_or(4));
    let mut out = r.fixed_output::<T>(1);
    let mut e = Expect::new(
        format!("{name}_{} lmax {lmax}, band limit {band_limit}", T::NAME),
        &[&light, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| light.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if let Some(n) = n.filter(|&n| n <= light.len) {
        let v = &light.initial()[..n];
        e.value(!finite(v), SPHARM_ERR_NON_FINITE);
        // A finite result that does not fit: only for huge coefficients.
        if finite(v) && !moderate(v, 1e30) {
            e.value(true, SPHARM_ERR_OVERFLOW);
            e.also(SPHARM_OK, "large coefficients that still fit");
        }
    }
    let st = unsafe { f(lmax, light.cptr(), light.dlen(), band_limit, out.ptr()) };
    if e.check(st, &[&light], &[(&out, 1)]) {
        let v = out.data()[0];
        assert!(v.is_finite() && v >= T::ZERO, "{name}: {v:?}");
        if band_limit >= lmax {
            assert_eq!(v, T::ZERO, "{name}: band limit past lmax");
        }
        // The pointwise bound is at least the RMS error.
        if name == "irradiance_error_bound" {
            let mut rms = T::ZERO;
            let n = n.unwrap();
            let st = unsafe {
                T::c_irradiance_rms_error(lmax, light.data().as_ptr(), n, band_limit, &mut rms)
            };
            if st == SPHARM_OK {
                assert!(
                    rms.to_f64() <= v.to_f64() * T::SLACK + 1e-300,
                    "bound {v:?} < rms {rms:?}"
                );
            }
        }
    }
}

fn bands<T: FormatsFfi>(r: &mut Input) {
    let lmax = r.lmax(16, LMAX_SPECIALS);
    let channels = r.count(3, HUGE_COUNTS);
    let n = count(lmax);
    let total = n.and_then(|n| n.checked_mul(channels));
    let mut light = r.input::<T>(total.unwrap_or(4).min(CAP));
    let tol: T = if r.bool() {
        T::from_f64(r.u8() as f64 / 64.0)
    } else {
        r.real()
    };
    let flag = |r: &mut Input| {
        if r.u8() < 8 {
            r.u32()
        } else {
            r.u8() as u32 & 1
        }
    };
    let (rel, pw) = (flag(r), flag(r));
    let k = kind(r);
    const SENT: u32 = 0xDEAD_BEEF;
    let mut store = [SENT; 4];
    let mut e = Expect::new(
        format!(
            "bands_for_tolerance_{} lmax {lmax}, {channels} channels, tol {tol:?}, {rel} {pw}",
            T::NAME
        ),
        &[&light, &proxy::<T>(k, None)],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    if n.is_some() {
        e.length(channels == 0, SPHARM_ERR_DOMAIN);
        e.length(total.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
        e.length(
            total.is_some_and(|t| light.dlen() < t),
            SPHARM_ERR_BUFFER_TOO_SMALL,
        );
    }
    e.value(rel > 1 || pw > 1, SPHARM_ERR_DOMAIN);
    if let Some(t) = total.filter(|&t| t <= light.len) {
        e.value(!finite(&light.initial()[..t]), SPHARM_ERR_NON_FINITE);
    }
    e.value(!tol.is_finite(), SPHARM_ERR_NON_FINITE);
    e.value(tol < T::ZERO, SPHARM_ERR_DOMAIN);
    // A relative RMS tolerance in irradiance units, tol |L_00| sqrt(pi) / 2, that does not
    // fit the type.
    if let (1, 0, Some(n), Some(t)) = (rel, pw, n, total.filter(|&t| t <= light.len && t > 0)) {
        let too_big = light.initial()[..t].chunks_exact(n).any(|ch| {
            let mean = ch[0].to_f64() * core::f64::consts::PI.sqrt();
            !T::from_f64(tol.to_f64() * (0.5 * mean).abs()).is_finite()
        });
        e.value(tol.is_finite() && too_big, SPHARM_ERR_OVERFLOW);
    }
    let st = unsafe {
        T::c_irradiance_bands_for_tolerance(
            lmax,
            light.cptr(),
            light.dlen(),
            channels,
            tol,
            rel,
            pw,
            raw_ptr(k, &mut store),
        )
    };
    if !e.check(st, &[&light], &[]) {
        assert_eq!(store, [SENT; 4], "bands_for_tolerance: written on error");
        return;
    }
    let l = store[1];
    assert_eq!([store[0], store[2], store[3]], [SENT; 3]);
    assert!(
        l <= lmax && (l <= 2 || l % 2 == 0),
        "bands_for_tolerance: {l} for lmax {lmax}"
    );
    // One channel, an absolute tolerance: the error of band limit l meets it.
    let n = n.unwrap();
    if channels == 1 && rel == 0 && moderate(&light.data()[..n], 1e6) {
        let mut err = T::ZERO;
        let st = unsafe {
            if pw == 1 {
                T::c_irradiance_error_bound(lmax, light.data().as_ptr(), n, l, &mut err)
            } else {
                T::c_irradiance_rms_error(lmax, light.data().as_ptr(), n, l, &mut err)
            }
        };
        assert_eq!(st, SPHARM_OK);
        assert!(
            err.to_f64() <= tol.to_f64() * T::SLACK + 1e-30,
            "bands_for_tolerance: error {err:?} at band limit {l} over {tol:?}"
        );
    }
}
