//! The engine formats (Unity, three.js, Filament), the axis remaps, the streaming
//! accumulator and the truncation-error exports, called from Rust as `super` does for the
//! rest: valid calls checked against closed forms (the prescale constants N_k A_hat_l / pi,
//! the signed-permutation action of an axis map on band 1, the Parseval sums of the
//! truncation errors), then every pointer NULL and misaligned, short and impossibly long
//! lengths, NaN, infinite and out-of-domain values, with every buffer bit-for-bit
//! unchanged on error. The accumulator's state is `double` for both precisions, so its
//! tests hold two kinds of buffers (`Arg<T>` and `Arg<f64>`); the `int32_t`, `uint32_t`
//! and `size_t` pointer arguments are checked by hand.

use super::super::accumulate::*;
use super::super::format::*;
use super::super::rotate::*;
use super::super::truncation::*;
use super::*;

include!("table/formats.rs");

use core::f64::consts::PI;

/// The prescale N_k A_hat_l / pi of Unity and Filament for l = 0 and band 1:
/// 1/(2 sqrt(pi)) and 1/sqrt(3 pi).
const S0: f64 = 0.282_094_791_773_878_14;
const S1: f64 = 0.325_735_007_935_279_95;

/// A misaligned pointer of a non-float type, inside `buf` (one byte past its start).
fn misaligned<U>(buf: &mut [u64; 2]) -> *mut U {
    buf.as_mut_ptr().cast::<u8>().wrapping_add(1).cast()
}

// ---------------------------------------------------------------------------------------
// Engine formats
// ---------------------------------------------------------------------------------------

type Convert<T> = unsafe fn(*const T, usize, *mut T, usize) -> i32;

/// The contract every fixed-size conversion shares: `m` values read, `n` written.
fn conversion_contract<T: FormatsFfi>(name: &str, f: Convert<T>, m: usize, n: usize) {
    let call = |a: &mut [Arg<T>]| {
        let [input, out] = a else { unreachable!() };
        unsafe { f(input.c(), input.len(), out.p(), out.len()) }
    };
    let v: Vec<f64> = (0..m).map(|i| 0.05 * i as f64 - 0.5).collect();
    let args = [Arg::input(&v), Arg::output(n + 1)];
    let a = check(&args, SPHARM_OK, name, &call);
    assert!(a[1].unchanged_from(n), "{name}: written past {n}");
    assert!(finite(&a[1].data()[..n]), "{name}");
    let v2 = uninit_out::<T>(n, |p, len| unsafe { f(args[0].clone().c(), m, p, len) });
    assert!(
        v2.iter()
            .zip(a[1].data())
            .all(|(x, y)| x.bits() == y.bits()),
        "{name}: uninitialized output differs"
    );
    pointers(&args, name, &call);
    too_long(&args, 0, name, &call);
    too_long(&args, 1, name, &call);
    let short_in = replaced(&args, 0, Arg::input(&v[..m - 1]));
    check(&short_in, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call);
    let short_out = replaced(&args, 1, Arg::output(n - 1));
    check(&short_out, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call);
    // Lengths before values.
    let nan_short = [Arg::input(&v).with(0, T::NAN), Arg::output(n - 1)];
    check(&nan_short, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call);
    for (i, bad) in [(0, T::NAN), (m - 2, T::INF), (m - 1, -T::INF)] {
        // SHC.w (the last of from_unity_shader's 28) is ignored.
        if name == "from_unity_shader" && i == m - 1 {
            continue;
        }
        let x = replaced(&args, 0, Arg::input(&v).with(i, bad));
        check(&x, SPHARM_ERR_NON_FINITE, name, &call);
    }
    // The largest value: converted to finite values, or SPHARM_ERR_OVERFLOW and nothing
    // written.
    for i in [0, 6, m - 2] {
        let mut a = [Arg::input(&v).with(i, T::MAX), Arg::output(n)];
        let st = call(&mut a);
        if st == SPHARM_OK {
            assert!(finite(a[1].data()), "{name}: MAX at {i}: {:?}", a[1].data());
        } else {
            assert_eq!(st, SPHARM_ERR_OVERFLOW, "{name}: MAX at {i}: {}", msg(st));
            assert!(
                a[0].untouched() && a[1].untouched(),
                "{name}: written on overflow"
            );
        }
    }
    // Only m values are read: a NaN past them is fine.
    let mut tail = v.clone();
    tail.push(f64::NAN);
    check(
        &replaced(&args, 0, Arg::input(&tail)),
        SPHARM_OK,
        name,
        &call,
    );
}

fn engine_formats<T: FormatsFfi>() {
    type Pair<T> = (&'static str, Convert<T>, Convert<T>, usize, usize);
    let all: [Pair<T>; 4] = [
        ("unity", T::c_to_unity, T::c_from_unity, 27, 27),
        (
            "unity_shader",
            T::c_to_unity_shader,
            T::c_from_unity_shader,
            27,
            28,
        ),
        ("threejs", T::c_to_threejs, T::c_from_threejs, 27, 27),
        ("filament", T::c_to_filament, T::c_from_filament, 27, 27),
    ];
    for (name, to, from, m, n) in all {
        conversion_contract(&format!("to_{name}"), to, m, n);
        conversion_contract(&format!("from_{name}"), from, n, m);
        // Round trip: from(to(v)) = v.
        let v: Vec<f64> = (0..27).map(|i| (0.37 * i as f64).sin()).collect();
        let mut a = [
            Arg::<T>::input(&v),
            Arg::<T>::output(n),
            Arg::<T>::output(27),
        ];
        let [input, mid, back] = &mut a;
        assert_eq!(unsafe { to(input.c(), 27, mid.p(), n) }, SPHARM_OK);
        assert_eq!(unsafe { from(mid.c(), n, back.p(), 27) }, SPHARM_OK);
        for (k, (x, y)) in back.data().iter().zip(&v).enumerate() {
            assert!(close(*x, *y, 8.0 * tol::<T>()), "{name} round trip {k}");
        }
    }

    // Closed forms: red L_00 = 1 and red L_{1,0} = 1 (the z lobe, which is y in every
    // engine's y-up frame, ACN k = 1).
    let mut light = [0.0; 27];
    light[0] = 1.0;
    light[2] = 1.0;
    let one = |f: Convert<T>, n: usize| {
        let mut a = [Arg::<T>::input(&light), Arg::<T>::output(n)];
        let [input, out] = &mut a;
        assert_eq!(unsafe { f(input.c(), 27, out.p(), n) }, SPHARM_OK);
        out.data().iter().map(|v| v.to_f64()).collect::<Vec<_>>()
    };
    let near = |got: &[f64], want: &[(usize, f64)], what: &str| {
        for (k, g) in got.iter().enumerate() {
            let w = want.iter().find(|p| p.0 == k).map_or(0.0, |p| p.1);
            assert!((g - w).abs() <= tol::<T>(), "{what}[{k}] = {g}, want {w}");
        }
    };
    // Unity: planar sh[rgb, k] at 9 rgb + k, prescaled.
    near(&one(T::c_to_unity, 27), &[(0, S0), (1, S1)], "to_unity");
    // three.js: interleaved coefficients[k].rgb at 3 k + rgb, not scaled.
    near(
        &one(T::c_to_threejs, 27),
        &[(0, 1.0), (3, 1.0)],
        "to_threejs",
    );
    // Filament: interleaved and prescaled.
    near(
        &one(T::c_to_filament, 27),
        &[(0, S0), (3, S1)],
        "to_filament",
    );
    // unity_SHAr = (sh3, sh1, sh2, sh0 - sh6); SHC.w = 1.
    near(
        &one(T::c_to_unity_shader, 28),
        &[(1, S1), (3, S0), (27, 1.0)],
        "to_unity_shader",
    );
}

// spharm_from_unity_* divided finite values by the prescale (down to 0.0788) into
// infinities and returned SPHARM_OK with them; spharm_from_unity_shader_* reported the same
// overflow as SPHARM_ERR_NON_FINITE for finite constants (f32: found by fuzz/formats).
// Both are SPHARM_ERR_OVERFLOW now, with nothing written.
fn formats_overflow<T: FormatsFfi>() {
    let v: Vec<f64> = (0..28).map(|i| 0.1 * i as f64).collect();
    // Red L_{2,0} of Unity (k = 6), and the 3 sh6 of SHBr.z (index 14).
    for (name, f, i, n) in [
        ("from_unity", T::c_from_unity as Convert<T>, 6, 27),
        ("from_filament", T::c_from_filament, 18, 27),
        ("from_unity_shader", T::c_from_unity_shader, 14, 28),
    ] {
        let args = [Arg::input(&v[..n]).with(i, T::MAX), Arg::output(27)];
        check(&args, SPHARM_ERR_OVERFLOW, name, &|a: &mut [Arg<T>]| {
            let [input, out] = a else { unreachable!() };
            unsafe { f(input.c(), input.len(), out.p(), out.len()) }
        });
    }
}

// ---------------------------------------------------------------------------------------
// Axis remaps
// ---------------------------------------------------------------------------------------

fn remap_axes<T: FormatsFfi>() {
    let call = |lmax: u32, map: [i32; 3]| {
        move |a: &mut [Arg<T>]| {
            let [input, out] = a else { unreachable!() };
            unsafe { T::c_remap_axes(lmax, map.as_ptr(), input.c(), out.p(), out.len()) }
        }
    };
    // Y_{1,0} = sqrt(3/4pi) z, and 7 past (lmax+1)^2.
    let z = [0.0, 0.0, 1.0, 0.0, 7.0];
    let args = [Arg::input(&z), Arg::output(5)];
    // (map, the band-1 coefficients y, z, x of z's image): new coordinate i is
    // sign(map[i]) old |map[i]|, so old z is new y for {1, 3, -2}, and so on.
    for (map, want) in [
        ([1, 3, -2], [1.0, 0.0, 0.0]),
        ([1, 3, 2], [1.0, 0.0, 0.0]),
        ([1, -3, 2], [-1.0, 0.0, 0.0]),
        ([1, 2, 3], [0.0, 1.0, 0.0]),
        ([-1, -2, -3], [0.0, -1.0, 0.0]),
        ([3, 1, 2], [0.0, 0.0, 1.0]),
        ([2, 1, -3], [0.0, -1.0, 0.0]),
    ] {
        let a = check(&args, SPHARM_OK, "remap_axes", &call(1, map));
        let d = a[1].data();
        assert!(close(d[0], 0.0, tol::<T>()), "{map:?}");
        for (k, w) in want.iter().enumerate() {
            assert!(close(d[k + 1], *w, tol::<T>()), "{map:?}: {:?}", &d[..4]);
        }
        assert!(a[1].unchanged_from(4), "{map:?}: written past (lmax+1)^2");
    }
    uninit_out::<T>(4, |p, n| unsafe {
        T::c_remap_axes(1, [1, 3, -2].as_ptr(), args[0].clone().c(), p, n)
    });
    pointers(&args, "remap_axes", &call(1, [1, 3, -2]));
    too_long(&args, 1, "remap_axes", &call(1, [1, 3, -2]));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "remap_axes short",
        &call(2, [1, 3, -2]),
    );
    for lmax in BIG_LMAX {
        check(
            &args,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "remap_axes lmax",
            &call(lmax, [1, 3, -2]),
        );
    }
    for map in [
        [1, 1, 2],
        [0, 2, 3],
        [1, 2, 4],
        [1, -1, 3],
        [257, 2, 3],
        [i32::MIN, 2, 3],
        [1, 2, i32::MAX],
    ] {
        check(&args, SPHARM_ERR_DOMAIN, "remap_axes map", &call(1, map));
        // Lengths before values.
        check(
            &args,
            SPHARM_ERR_BUFFER_TOO_SMALL,
            "remap_axes map, short",
            &call(2, map),
        );
    }
    let nan = replaced(&args, 0, Arg::input(&z).with(3, T::NAN));
    check(
        &nan,
        SPHARM_ERR_NON_FINITE,
        "remap_axes NaN",
        &call(1, [1, 3, -2]),
    );
    let inf = replaced(&args, 0, Arg::input(&z).with(0, T::INF));
    check(
        &inf,
        SPHARM_ERR_NON_FINITE,
        "remap_axes Inf",
        &call(1, [1, 3, -2]),
    );
    let tail = replaced(&args, 0, Arg::input(&z).with(4, T::NAN));
    check(
        &tail,
        SPHARM_OK,
        "remap_axes NaN tail",
        &call(1, [1, 3, -2]),
    );

    // The map pointer: NULL and misaligned, before every length and value.
    let mut a = args.to_vec();
    let [input, out] = &mut a[..] else {
        unreachable!()
    };
    let st = unsafe { T::c_remap_axes(1, core::ptr::null(), input.c(), out.p(), 5) };
    assert_eq!(
        st,
        SPHARM_ERR_NULL_POINTER,
        "remap_axes NULL map: {}",
        msg(st)
    );
    let mut buf = [0u64; 2];
    let p = misaligned::<i32>(&mut buf);
    let st = unsafe { T::c_remap_axes(65536, p, input.c(), out.p(), 2) };
    assert_eq!(
        st,
        SPHARM_ERR_MISALIGNED,
        "remap_axes misaligned map: {}",
        msg(st)
    );
    assert!(input.untouched() && out.untouched());
    assert_eq!(buf, [0; 2]);

    // The fixed remaps: z up to y up takes z to y; y up to z up takes y to z; each undoes
    // the other (lmax 3: every band, proper rotations both).
    type Fixed<T> = unsafe fn(u32, *const T, *mut T, usize) -> i32;
    let fixed: [(&str, Fixed<T>, usize); 2] = [
        ("z_up_to_y_up", T::c_z_up_to_y_up, 1),
        ("y_up_to_z_up", T::c_y_up_to_z_up, 2),
    ];
    for (name, f, to) in fixed {
        let call = |lmax: u32| {
            move |a: &mut [Arg<T>]| {
                let [input, out] = a else { unreachable!() };
                unsafe { f(lmax, input.c(), out.p(), out.len()) }
            }
        };
        let from = 3 - to;
        let mut x = [0.0; 5];
        x[from] = 1.0;
        x[4] = 7.0;
        let args = [Arg::input(&x), Arg::output(5)];
        let a = check(&args, SPHARM_OK, name, &call(1));
        for k in 0..4 {
            let want = if k == to { 1.0 } else { 0.0 };
            assert!(close(a[1].data()[k], want, tol::<T>()), "{name} {k}");
        }
        assert!(a[1].unchanged_from(4), "{name}: written past (lmax+1)^2");
        uninit_out::<T>(4, |p, n| unsafe { f(1, args[0].clone().c(), p, n) });
        pointers(&args, name, &call(1));
        too_long(&args, 1, name, &call(1));
        check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call(2));
        check(&args, SPHARM_ERR_LMAX_TOO_LARGE, name, &call(65536));
        let nan = replaced(&args, 0, Arg::input(&x).with(2, T::NAN));
        check(&nan, SPHARM_ERR_NON_FINITE, name, &call(1));
    }
    let v: Vec<f64> = (0..16).map(|i| (1.3 * i as f64).cos()).collect();
    let mut a = [
        Arg::<T>::input(&v),
        Arg::<T>::output(16),
        Arg::<T>::output(16),
    ];
    let [input, mid, back] = &mut a;
    assert_eq!(
        unsafe { T::c_z_up_to_y_up(3, input.c(), mid.p(), 16) },
        SPHARM_OK
    );
    assert_eq!(
        unsafe { T::c_y_up_to_z_up(3, mid.c(), back.p(), 16) },
        SPHARM_OK
    );
    for (k, (x, y)) in back.data().iter().zip(&v).enumerate() {
        assert!(close(*x, *y, 8.0 * tol::<T>()), "z up -> y up -> z up, {k}");
    }
}

// ---------------------------------------------------------------------------------------
// The streaming accumulator
// ---------------------------------------------------------------------------------------

/// Two argument lists, of `T` and of `f64` (the state): `check` for both.
type Call2<'a, T> = &'a dyn Fn(&mut [Arg<T>], &mut [Arg<f64>]) -> i32;

fn check2<T: Ffi>(
    t: &[Arg<T>],
    d: &[Arg<f64>],
    want: i32,
    what: &str,
    call: Call2<T>,
) -> (Vec<Arg<T>>, Vec<Arg<f64>>) {
    let (mut a, mut b) = (t.to_vec(), d.to_vec());
    let st = call(&mut a, &mut b);
    assert_eq!(
        st,
        want,
        "{what}: status {st} ({}), want {want} ({})",
        msg(st),
        msg(want)
    );
    if st != SPHARM_OK {
        for (i, x) in a.iter().enumerate() {
            assert!(x.untouched(), "{what}: buffer {i} written on error");
        }
        for (i, x) in b.iter().enumerate() {
            assert!(x.untouched(), "{what}: state buffer {i} written on error");
        }
    }
    (a, b)
}

/// `pointers` over both lists.
fn pointers2<T: Ffi>(t: &[Arg<T>], d: &[Arg<f64>], what: &str, call: Call2<T>) {
    for (mode, want) in [
        (Mode::Null, SPHARM_ERR_NULL_POINTER),
        (Mode::Misaligned, SPHARM_ERR_MISALIGNED),
    ] {
        for i in 0..t.len() {
            let mut a = t.to_vec();
            a[i].mode = mode;
            check2(&a, d, want, &format!("{what}, buffer {i} {mode:?}"), call);
        }
        for i in 0..d.len() {
            let mut b = d.to_vec();
            b[i].mode = mode;
            check2(t, &b, want, &format!("{what}, state {i} {mode:?}"), call);
        }
    }
}

/// `too_long` for a state buffer.
fn too_long2<T: Ffi>(t: &[Arg<T>], d: &[Arg<f64>], i: usize, what: &str, call: Call2<T>) {
    for len in [usize::MAX, f64::TOO_LONG] {
        let mut b = d.to_vec();
        b[i] = b[i].clone().declare(len);
        check2(
            t,
            &b,
            SPHARM_ERR_BAD_LENGTH,
            &format!("{what}, state of {len}"),
            call,
        );
    }
}

#[test]
fn accumulator_len() {
    let mut n = usize::MAX;
    for (lmax, channels, want) in [(0, 1, 3), (1, 2, 10), (3, 3, 50)] {
        assert_eq!(
            unsafe { spharm_accumulator_len(lmax, channels, &mut n) },
            SPHARM_OK
        );
        assert_eq!(n, want, "lmax {lmax}, {channels} channels");
    }
    let mut n = 12345;
    for (lmax, channels, want) in [
        (1, 0, SPHARM_ERR_DOMAIN),
        (65536, 1, SPHARM_ERR_LMAX_TOO_LARGE),
        (u32::MAX, 1, SPHARM_ERR_LMAX_TOO_LARGE),
        (1, usize::MAX, SPHARM_ERR_BAD_LENGTH),
        (1, usize::MAX / 2, SPHARM_ERR_BAD_LENGTH),
    ] {
        let st = unsafe { spharm_accumulator_len(lmax, channels, &mut n) };
        assert_eq!(st, want, "lmax {lmax}, {channels} channels: {}", msg(st));
        assert_eq!(n, 12345, "written on error");
    }
    let st = unsafe { spharm_accumulator_len(1, 0, core::ptr::null_mut()) };
    assert_eq!(st, SPHARM_ERR_NULL_POINTER, "{}", msg(st));
    let mut buf = [0u64; 2];
    let st = unsafe { spharm_accumulator_len(65536, 0, misaligned(&mut buf)) };
    assert_eq!(st, SPHARM_ERR_MISALIGNED, "{}", msg(st));
    assert_eq!(buf, [0; 2]);
}

fn accumulate<T: FormatsFfi>() {
    // lmax 1, two channels: the state is N, W, then 2 x 4 sums.
    let call = |lmax: u32, channels: usize, weight: T| {
        move |a: &mut [Arg<T>], s: &mut [Arg<f64>]| {
            let [dir, value] = a else { unreachable!() };
            let acc = &mut s[0];
            unsafe {
                T::c_accumulate(
                    lmax,
                    dir.c(),
                    value.c(),
                    channels,
                    weight,
                    acc.p(),
                    acc.len(),
                )
            }
        }
    };
    let half = T::HALF;
    let args = [Arg::input(&[0.0, 0.0, 2.0]), Arg::input(&[1.0, 2.0])];
    let state = [Arg::<f64>::input(&[0.0; 11])];
    let (_, s) = check2(&args, &state, SPHARM_OK, "accumulate", &call(1, 2, half));
    // S[c, k] = 0.5 value[c] Y_k(+z); the 11th element is past the state.
    let want = [
        1.0,
        0.5,
        0.5 * Y00,
        0.0,
        0.5 * Y1,
        0.0,
        Y00,
        0.0,
        Y1,
        0.0,
        0.0,
    ];
    for (k, (x, w)) in s[0].data().iter().zip(want).enumerate() {
        assert!(
            (x - w).abs() <= 1e-6 * w.abs().max(1.0),
            "state {k}: {x} vs {w}"
        );
    }
    assert!(s[0].unchanged_from(10), "written past the state");
    // A second sample adds to the first.
    let (_, s2) = check2(&args, &s, SPHARM_OK, "accumulate twice", &call(1, 2, half));
    assert_eq!(s2[0].data()[0], 2.0);
    assert_eq!(s2[0].data()[1], 1.0);
    assert!((s2[0].data()[8] - 2.0 * Y1).abs() < 1e-6);

    pointers2(&args, &state, "accumulate", &call(1, 2, half));
    too_long2(&args, &state, 0, "accumulate", &call(1, 2, half));
    // value holds `channels` elements: a count no buffer can have.
    for channels in [usize::MAX, T::TOO_LONG] {
        check2(
            &args,
            &state,
            SPHARM_ERR_BAD_LENGTH,
            "accumulate channels",
            &call(1, channels, half),
        );
    }
    check2(
        &args,
        &state,
        SPHARM_ERR_DOMAIN,
        "accumulate 0 channels",
        &call(1, 0, half),
    );
    check2(
        &args,
        &state,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "accumulate short state",
        &call(2, 2, half),
    );
    let short = [Arg::<f64>::input(&[0.0; 9])];
    check2(
        &args,
        &short,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "accumulate short",
        &call(1, 2, half),
    );
    for lmax in BIG_LMAX {
        check2(
            &args,
            &state,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "accumulate lmax",
            &call(lmax, 2, half),
        );
    }
    // Lengths before values.
    let zero = replaced(&args, 0, Arg::input(&[0.0; 3]));
    check2(
        &zero,
        &short,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "accumulate zero dir, short",
        &call(1, 2, half),
    );
    check2(
        &zero,
        &state,
        SPHARM_ERR_ZERO_VECTOR,
        "accumulate zero dir",
        &call(1, 2, half),
    );
    for (i, bad) in [(0, T::NAN), (2, T::INF)] {
        let d = replaced(&args, 0, Arg::input(&[0.0, 0.0, 1.0]).with(i, bad));
        check2(
            &d,
            &state,
            SPHARM_ERR_NON_FINITE,
            "accumulate bad dir",
            &call(1, 2, half),
        );
    }
    let v = replaced(&args, 1, Arg::input(&[1.0, 2.0]).with(1, T::INF));
    check2(
        &v,
        &state,
        SPHARM_ERR_NON_FINITE,
        "accumulate Inf value",
        &call(1, 2, half),
    );
    // Only `channels` values are read.
    check2(
        &v,
        &state,
        SPHARM_OK,
        "accumulate Inf value unread",
        &call(1, 1, half),
    );
    for w in [T::NAN, T::INF, -T::INF] {
        check2(
            &args,
            &state,
            SPHARM_ERR_NON_FINITE,
            "accumulate weight",
            &call(1, 2, w),
        );
    }
}

fn accumulate_finish<T: FormatsFfi>() {
    let call = |lmax: u32, channels: usize, norm: i32| {
        move |a: &mut [Arg<T>], s: &mut [Arg<f64>]| {
            let out = &mut a[0];
            let acc = &mut s[0];
            unsafe {
                T::c_accumulate_finish(lmax, channels, norm, acc.c(), acc.len(), out.p(), out.len())
            }
        }
    };
    // Two samples, total weight 0.5, two channels of lmax 1, and one element past it.
    let sums = [1.0, -2.0, 3.0, 0.25, 0.5, 0.0, -1.0, 8.0];
    let mut st = vec![2.0, 0.5];
    st.extend(sums);
    st.push(f64::NAN);
    let state = [Arg::<f64>::input(&st)];
    let args = [Arg::<T>::output(9)];
    for (norm, scale) in [
        (SPHARM_NORMALIZE_SUM, 1.0),
        (SPHARM_NORMALIZE_PER_SAMPLE, 0.5),
        (SPHARM_NORMALIZE_UNIFORM_SPHERE, 2.0 * PI),
        (SPHARM_NORMALIZE_TOTAL_WEIGHT, 8.0 * PI),
    ] {
        let (a, s) = check2(
            &args,
            &state,
            SPHARM_OK,
            "accumulate_finish",
            &call(1, 2, norm),
        );
        assert!(s[0].untouched(), "the state is only read");
        for (k, s) in sums.iter().enumerate() {
            let w = s * scale;
            assert!(
                close(a[0].data()[k], w, tol::<T>() * w.abs().max(1.0)),
                "normalization {norm}, {k}"
            );
        }
        assert!(a[0].unchanged_from(8), "written past channels (lmax+1)^2");
        uninit_out::<T>(8, |p, n| unsafe {
            T::c_accumulate_finish(1, 2, norm, state[0].data().as_ptr(), 11, p, n)
        });
    }
    let sum = SPHARM_NORMALIZE_SUM;
    pointers2(&args, &state, "accumulate_finish", &call(1, 2, sum));
    too_long(&args, 0, "accumulate_finish", &|a: &mut [Arg<T>]| {
        call(1, 2, sum)(a, &mut state.to_vec())
    });
    too_long2(&args, &state, 0, "accumulate_finish", &call(1, 2, sum));
    check2(
        &args,
        &state,
        SPHARM_ERR_DOMAIN,
        "finish 0 channels",
        &call(1, 0, sum),
    );
    for lmax in BIG_LMAX {
        check2(
            &args,
            &state,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "finish lmax",
            &call(lmax, 2, sum),
        );
    }
    // lmax 1, 3 channels needs a state of 14.
    check2(
        &args,
        &state,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "finish short state",
        &call(1, 3, sum),
    );
    let short = [Arg::<T>::output(7)];
    check2(
        &short,
        &state,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "finish short out",
        &call(1, 2, sum),
    );
    for norm in [-1, 4, i32::MIN, i32::MAX] {
        check2(
            &args,
            &state,
            SPHARM_ERR_DOMAIN,
            "finish normalization",
            &call(1, 2, norm),
        );
        // Lengths before values.
        check2(
            &short,
            &state,
            SPHARM_ERR_BUFFER_TOO_SMALL,
            "finish bad norm, short",
            &call(1, 2, norm),
        );
    }
    // No samples: the sums are fine, a division by N = 0 or W = 0 is not.
    let empty = [Arg::<f64>::input(&[0.0; 10])];
    let (a, _) = check2(
        &args,
        &empty,
        SPHARM_OK,
        "finish empty sum",
        &call(1, 2, sum),
    );
    assert!(a[0].data()[..8].iter().all(|v| v.to_f64() == 0.0));
    for norm in [
        SPHARM_NORMALIZE_PER_SAMPLE,
        SPHARM_NORMALIZE_UNIFORM_SPHERE,
        SPHARM_NORMALIZE_TOTAL_WEIGHT,
    ] {
        check2(
            &args,
            &empty,
            SPHARM_ERR_DOMAIN,
            "finish empty",
            &call(1, 2, norm),
        );
    }
    for w in [f64::INFINITY, f64::NAN] {
        let bad = [Arg::<f64>::input(&st).with(1, w)];
        check2(
            &args,
            &bad,
            SPHARM_ERR_DOMAIN,
            "finish W not finite",
            &call(1, 2, SPHARM_NORMALIZE_TOTAL_WEIGHT),
        );
    }
    // Results that do not fit, and a NaN or infinity in the state.
    let huge = if core::mem::size_of::<T>() == 8 {
        f64::MAX
    } else {
        1e300
    };
    for (v, norm) in [
        (
            huge,
            if core::mem::size_of::<T>() == 8 {
                SPHARM_NORMALIZE_UNIFORM_SPHERE
            } else {
                sum
            },
        ),
        (f64::NAN, sum),
        (f64::INFINITY, SPHARM_NORMALIZE_PER_SAMPLE),
    ] {
        let bad = [Arg::<f64>::input(&st).with(9, v)];
        check2(
            &args,
            &bad,
            SPHARM_ERR_OVERFLOW,
            "finish overflow",
            &call(1, 2, norm),
        );
    }
}

#[test]
fn accumulate_merge() {
    let call = |lmax: u32, channels: usize| {
        move |a: &mut [Arg<f64>]| {
            let [acc, other] = a else { unreachable!() };
            unsafe {
                spharm_accumulate_merge_f64(
                    lmax,
                    channels,
                    acc.p(),
                    acc.len(),
                    other.c(),
                    other.len(),
                )
            }
        }
    };
    let mine: Vec<f64> = (0..11).map(|i| i as f64).collect();
    let theirs: Vec<f64> = (0..11).map(|i| 0.5 * i as f64 + 100.0).collect();
    let args = [Arg::input(&mine), Arg::input(&theirs)];
    let a = check(&args, SPHARM_OK, "merge", &call(1, 2));
    for k in 0..10 {
        assert_eq!(a[0].data()[k], mine[k] + theirs[k], "{k}");
    }
    assert!(a[0].unchanged_from(10), "written past the state");
    assert!(a[1].untouched(), "other is only read");
    pointers(&args, "merge", &call(1, 2));
    too_long(&args, 0, "merge", &call(1, 2));
    too_long(&args, 1, "merge", &call(1, 2));
    check(&args, SPHARM_ERR_DOMAIN, "merge 0 channels", &call(1, 0));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "merge 3 channels",
        &call(1, 3),
    );
    for lmax in BIG_LMAX {
        check(
            &args,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "merge lmax",
            &call(lmax, 2),
        );
    }
    check(
        &args,
        SPHARM_ERR_BAD_LENGTH,
        "merge channels",
        &call(1, usize::MAX),
    );
    for i in 0..2 {
        let short = replaced(&args, i, Arg::input(&mine[..9]));
        check(
            &short,
            SPHARM_ERR_BUFFER_TOO_SMALL,
            "merge short",
            &call(1, 2),
        );
    }
    // accumulate twice into one state = accumulate once into each and merge.
    let (dir, value) = ([0.6, 0.0, 0.8], [1.5]);
    let mut one = [0.0; 6];
    let mut two = [0.0; 6];
    let mut other = [0.0; 6];
    unsafe {
        for s in [&mut one, &mut two, &mut other] {
            assert_eq!(
                spharm_accumulate_f64(1, dir.as_ptr(), value.as_ptr(), 1, 0.25, s.as_mut_ptr(), 6),
                0
            );
        }
        assert_eq!(
            spharm_accumulate_f64(
                1,
                dir.as_ptr(),
                value.as_ptr(),
                1,
                0.25,
                one.as_mut_ptr(),
                6
            ),
            0
        );
        assert_eq!(
            spharm_accumulate_merge_f64(1, 1, two.as_mut_ptr(), 6, other.as_ptr(), 6),
            0
        );
    }
    assert_eq!(one, two);
}

// ---------------------------------------------------------------------------------------
// Truncation error
// ---------------------------------------------------------------------------------------

fn truncation<T: FormatsFfi>() {
    // lmax 2: L_00 = 1, |L_1| = 2 (on Y_{1,0}), |L_2| = 1 (on Y_{2,0}), and 9 past it.
    let light = [1.0, 0.0, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 9.0];
    let (a1, a2) = (2.0 * PI / 3.0, PI / 4.0);
    let four_pi = 4.0 * PI;
    type Err<T> = unsafe fn(u32, *const T, usize, u32, *mut T) -> i32;
    let all: [(&str, Err<T>, [f64; 3]); 3] = [
        (
            "irradiance_rms_error",
            T::c_irradiance_rms_error,
            [
                ((a1 * a1 * 4.0 + a2 * a2) / four_pi).sqrt(),
                (a2 * a2 / four_pi).sqrt(),
                0.0,
            ],
        ),
        (
            "radiance_rms_error",
            T::c_radiance_rms_error,
            [(5.0 / four_pi).sqrt(), (1.0 / four_pi).sqrt(), 0.0],
        ),
        (
            "irradiance_error_bound",
            T::c_irradiance_error_bound,
            [
                a1 * (3.0 / four_pi).sqrt() * 2.0 + a2 * (5.0 / four_pi).sqrt(),
                a2 * (5.0 / four_pi).sqrt(),
                0.0,
            ],
        ),
    ];
    for (name, f, want) in all {
        let call = |lmax: u32, band_limit: u32| {
            move |a: &mut [Arg<T>]| {
                let [light, out] = a else { unreachable!() };
                unsafe { f(lmax, light.c(), light.len(), band_limit, out.p()) }
            }
        };
        let args = [Arg::input(&light), Arg::output(2)];
        for (l, w) in want.iter().enumerate() {
            let a = check(&args, SPHARM_OK, name, &call(2, l as u32));
            assert!(
                close(a[1].data()[0], *w, 2.0 * tol::<T>()),
                "{name} band limit {l}"
            );
            assert!(a[1].unchanged_from(1), "{name}: wrote past *out");
        }
        let a = check(&args, SPHARM_OK, name, &call(2, u32::MAX));
        assert_eq!(a[1].data()[0].to_f64(), 0.0, "{name}: band limit past lmax");
        let v = uninit_out::<T>(1, |p, _| unsafe { f(2, args[0].clone().c(), 10, 0, p) });
        assert!(close(v[0], want[0], 2.0 * tol::<T>()));
        pointers(&args, name, &call(2, 0));
        too_long(&args, 0, name, &call(2, 0));
        check(&args, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call(3, 0));
        for lmax in BIG_LMAX {
            check(&args, SPHARM_ERR_LMAX_TOO_LARGE, name, &call(lmax, 0));
        }
        // Every coefficient is checked, the ones below band_limit too.
        for (i, bad) in [(0, T::NAN), (8, T::INF)] {
            let x = replaced(&args, 0, Arg::input(&light).with(i, bad));
            check(&x, SPHARM_ERR_NON_FINITE, name, &call(2, 1));
            // Lengths before values.
            check(&x, SPHARM_ERR_BUFFER_TOO_SMALL, name, &call(3, 1));
        }
        let tail = replaced(&args, 0, Arg::input(&light).with(9, T::NAN));
        check(&tail, SPHARM_OK, name, &call(2, 0));
        // The largest coefficients: the result fits, or SPHARM_ERR_OVERFLOW and nothing
        // written.
        let big = [
            Arg::input(&[0.0, 1.0, 1.0, 1.0])
                .with(1, T::MAX)
                .with(2, T::MAX)
                .with(3, T::MAX),
            Arg::output(1),
        ];
        let mut a = big.to_vec();
        let st = call(1, 0)(&mut a);
        if name == "irradiance_error_bound" {
            // 2 pi/3 sqrt(3/4pi) sqrt(3) MAX = 1.77 MAX.
            assert_eq!(st, SPHARM_ERR_OVERFLOW, "{name}: {}", msg(st));
        }
        if st == SPHARM_OK {
            assert!(finite(a[1].data()), "{name}: {:?}", a[1].data());
        } else {
            assert_eq!(st, SPHARM_ERR_OVERFLOW, "{name}: {}", msg(st));
            assert!(
                a[0].untouched() && a[1].untouched(),
                "{name}: written on overflow"
            );
        }
    }
}

fn bands_for_tolerance<T: FormatsFfi>() {
    // Channel 0 as in `truncation`, channel 1 zero: the errors of channel 0 decide. The
    // RMS errors after bands 0 and 1 are 1.202 and sqrt(pi)/8 = 0.2216, the pointwise
    // bounds 2.542 and 0.4954; the mean irradiance is sqrt(pi)/2 = 0.8862.
    let mut light = vec![1.0, 0.0, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
    light.extend([0.0; 9]);
    light.push(f64::NAN);
    const SENT: u32 = 0xDEAD_BEEF;
    let run = |light: &mut Arg<T>, lmax: u32, channels: usize, tol: T, rel: u32, pw: u32| {
        let mut out = [SENT, SENT];
        let st = unsafe {
            T::c_irradiance_bands_for_tolerance(
                lmax,
                light.c(),
                light.len(),
                channels,
                tol,
                rel,
                pw,
                out.as_mut_ptr().wrapping_add(1),
            )
        };
        assert_eq!(out[0], SENT, "written before *out_band_limit");
        if st != SPHARM_OK {
            assert_eq!(out[1], SENT, "written on error {}", msg(st));
            assert!(light.untouched(), "light written on error");
        }
        (st, out[1])
    };
    let input = Arg::<T>::input(&light);
    for (tol, rel, pw, want) in [
        (2.0, 0, 0, 0),
        (1.0, 0, 0, 1),
        (0.1, 0, 0, 2),
        (0.0, 0, 0, 2),
        (3.0, 0, 1, 0),
        (1.0, 0, 1, 1),
        (0.4, 0, 1, 2),
        (1.5, 1, 0, 0),
        (1.0, 1, 0, 1),
        (0.2, 1, 0, 2),
        (1.0, 1, 1, 1),
        (0.2, 1, 1, 2),
    ] {
        let (st, l) = run(&mut input.clone(), 2, 2, T::from_f64(tol), rel, pw);
        assert_eq!(
            (st, l),
            (SPHARM_OK, want),
            "tolerance {tol}, relative {rel}, pointwise {pw}"
        );
    }
    let ok = |st: i32, what: &str, want: i32| {
        assert_eq!(st, want, "{what}: {} want {}", msg(st), msg(want));
    };
    let one = T::ONE;
    // Pointers.
    let mut null = input.clone();
    null.mode = Mode::Null;
    ok(
        run(&mut null, 2, 2, one, 0, 0).0,
        "NULL light",
        SPHARM_ERR_NULL_POINTER,
    );
    let mut mis = input.clone();
    mis.mode = Mode::Misaligned;
    ok(
        run(&mut mis, 2, 2, one, 0, 0).0,
        "misaligned light",
        SPHARM_ERR_MISALIGNED,
    );
    for len in [usize::MAX, T::TOO_LONG] {
        let mut long = input.clone().declare(len);
        ok(
            run(&mut long, 2, 2, one, 0, 0).0,
            "light too long",
            SPHARM_ERR_BAD_LENGTH,
        );
    }
    let mut i = input.clone();
    let st = unsafe {
        T::c_irradiance_bands_for_tolerance(
            65536,
            i.c(),
            19,
            0,
            T::NAN,
            5,
            5,
            core::ptr::null_mut(),
        )
    };
    ok(st, "NULL out", SPHARM_ERR_NULL_POINTER);
    let mut buf = [0u64; 2];
    let st = unsafe {
        T::c_irradiance_bands_for_tolerance(65536, i.c(), 19, 0, T::NAN, 5, 5, misaligned(&mut buf))
    };
    ok(st, "misaligned out", SPHARM_ERR_MISALIGNED);
    assert_eq!(buf, [0; 2]);
    assert!(i.untouched());
    // Lengths, then values; each length error also with bad values.
    for (rel, pw, tol) in [
        (0, 0, one),
        (2, 0, one),
        (0, 7, one),
        (0, 0, T::NAN),
        (0, 0, -one),
    ] {
        let mut i = input.clone();
        ok(
            run(&mut i, 2, 3, tol, rel, pw).0,
            "short light",
            SPHARM_ERR_BUFFER_TOO_SMALL,
        );
        let mut short = input.clone().declare(17);
        ok(
            run(&mut short, 2, 2, tol, rel, pw).0,
            "short light",
            SPHARM_ERR_BUFFER_TOO_SMALL,
        );
        for lmax in BIG_LMAX {
            ok(
                run(&mut i, lmax, 1, tol, rel, pw).0,
                "lmax",
                SPHARM_ERR_LMAX_TOO_LARGE,
            );
        }
        ok(
            run(&mut i, 2, 0, tol, rel, pw).0,
            "0 channels",
            SPHARM_ERR_DOMAIN,
        );
    }
    let mut i = input.clone();
    for (rel, pw) in [(2, 0), (0, 2), (u32::MAX, 1)] {
        ok(run(&mut i, 2, 2, one, rel, pw).0, "flag", SPHARM_ERR_DOMAIN);
    }
    for tol in [-one, -T::TINY, -T::INF] {
        let want = if tol.is_finite() {
            SPHARM_ERR_DOMAIN
        } else {
            SPHARM_ERR_NON_FINITE
        };
        ok(run(&mut i, 2, 2, tol, 0, 0).0, "negative tolerance", want);
    }
    for tol in [T::NAN, T::INF] {
        ok(
            run(&mut i, 2, 2, tol, 1, 0).0,
            "tolerance",
            SPHARM_ERR_NON_FINITE,
        );
    }
    for (k, bad) in [(0, T::NAN), (17, T::INF)] {
        let mut x = Arg::<T>::input(&light).with(k, bad);
        ok(
            run(&mut x, 2, 2, one, 0, 0).0,
            "light",
            SPHARM_ERR_NON_FINITE,
        );
    }
    // A relative tolerance times a huge mean irradiance overflows the type (it gave
    // SPHARM_ERR_NON_FINITE for finite arguments; found by fuzz/formats).
    let (huge, tol) = if core::mem::size_of::<T>() == 8 {
        (1e308, 65536.0)
    } else {
        (3e38, 1.5)
    };
    let mut x = Arg::<T>::input(&[huge, 0.0, 0.0, 0.0]);
    let st = run(&mut x, 1, 1, T::from_f64(tol), 1, 0).0;
    ok(st, "relative tolerance overflow", SPHARM_ERR_OVERFLOW);
    // The NaN at 18 is past channels (lmax+1)^2.
    let mut x = Arg::<T>::input(&light);
    ok(run(&mut x, 2, 2, one, 0, 1).0, "NaN tail", SPHARM_OK);
}

both!(
    engine_formats,
    formats_overflow,
    remap_axes,
    accumulate,
    accumulate_finish,
    truncation,
    bands_for_tolerance,
);
