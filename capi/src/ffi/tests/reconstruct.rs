//! The gradient exports (`spharm_eval_gradient_*`, `_eval_l2_gradient_*`,
//! `_solid_gradient_*`) and the reconstructions (`spharm_minimum_*`, `_maximum_*`,
//! `_non_negative_window_*`, `_geomerics_irradiance_*`, `_geomerics_radiance_*`, `_zh3_fit_*`,
//! `_zh3_fit_rgb_*`, `_zh3_eval_*`, `_zh3_irradiance_*`, `_dominant_light_*`), under the
//! contract of the parent module: valid calls checked against closed forms (or the Rust API
//! the export wraps), every pointer NULL and misaligned, short and impossibly long lengths,
//! band limits past each limit, NaN, infinite and zero values; nothing written on error,
//! nothing past the documented count on success, write-only outputs also passed
//! uninitialized.
//!
//! Miri subset: band limits <= 3, and <= 2 for the extrema and the window (the exact path:
//! a band-3 search is too slow under Miri); the searches are `cfg(not(miri))`.

use super::super::gradient::*;
use super::super::reconstruct::*;
use super::*;

include!("table/reconstruct.rs");

const PI: f64 = core::f64::consts::PI;
/// sqrt(5/(4 pi)) = Y_{2,0}(+z).
const Y20: f64 = 0.630_783_130_505_040_1;
/// sqrt(7/(4 pi)) = Y_{3,0}(+z).
const Y30: f64 = 0.746_352_665_180_230_8;
/// 1/2 sqrt(15/pi), the constant of Y_{2,-2} = c x y.
const C2: f64 = 1.092_548_430_592_079_2;

/// Calls an export with `K` write-only outputs of the given sizes, all uninitialized (Miri
/// reports a read of any of them); returns their values, all of which must be written.
fn uninit_outs<T: Ffi, const K: usize>(
    sizes: [usize; K],
    call: impl FnOnce([*mut T; K]) -> i32,
) -> [Vec<T>; K] {
    let mut bufs: [Vec<MaybeUninit<T>>; K] = sizes.map(Vec::with_capacity);
    let ptrs: [*mut T; K] = core::array::from_fn(|i| bufs[i].as_mut_ptr().cast());
    let st = call(ptrs);
    assert_eq!(st, SPHARM_OK, "{}", msg(st));
    core::array::from_fn(|i| {
        // SAFETY: the export returned OK, which promises every element of every output.
        unsafe { bufs[i].set_len(sizes[i]) };
        bufs[i].iter().map(|x| unsafe { x.assume_init() }).collect()
    })
}

/// The l <= lmax coefficients of a unit delta light from `dir`: `Y(dir)` (the Rust API).
fn delta_light(lmax: usize, dir: [f64; 3]) -> Vec<f64> {
    let mut c = vec![0.0; (lmax + 1) * (lmax + 1)];
    spharm::eval(lmax, dir, &mut c).unwrap();
    c
}

fn near<T: Ffi>(v: &[T], want: &[f64], tol: f64) -> bool {
    v.len() == want.len() && v.iter().zip(want).all(|(&a, &b)| close(a, b, tol))
}

// ---------------------------------------------------------------------------------------
// Gradients
// ---------------------------------------------------------------------------------------

/// The shared checks of spharm_eval_gradient_* and spharm_solid_gradient_* (same argument
/// list and length rules).
fn gradient_common<T: Reconstruct>(
    name: &str,
    f: unsafe fn(u32, *const T, *mut T, usize, *mut T, usize) -> i32,
) {
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [dir, out, grad] = a else { unreachable!() };
            unsafe { f(lmax, dir.c(), out.p(), out.len(), grad.p(), grad.len()) }
        }
    };
    let args = [
        Arg::input(&[0.3, -0.4, 1.2]),
        Arg::output(17),
        Arg::output(49),
    ];
    let a = check(&args, SPHARM_OK, name, &call(3));
    assert_eq!(a[1].written(), (0..16).collect::<Vec<_>>(), "{name}: out");
    assert!(a[2].unchanged_from(48), "{name}: grad written past 3n");
    assert!(finite(&a[2].data()[..48]), "{name}");
    let [y, g] = uninit_outs::<T, 2>([16, 48], |[o, g]| unsafe {
        f(3, args[0].clone().c(), o, 16, g, 48)
    });
    assert!(finite(&y) && finite(&g), "{name}");
    for (k, (u, v)) in y.iter().zip(a[1].data()).enumerate() {
        assert_eq!(u.bits(), v.bits(), "{name}: uninit out[{k}]");
    }
    pointers(&args, name, &call(3));
    too_long(&args, 1, name, &call(3));
    too_long(&args, 2, name, &call(3));
    check(
        &replaced(&args, 1, Arg::output(15)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        &format!("{name} short out"),
        &call(3),
    );
    check(
        &replaced(&args, 2, Arg::output(47)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        &format!("{name} short grad"),
        &call(3),
    );
    // lmax 0: one value, three gradient components.
    let small = [args[0].clone(), Arg::output(1), Arg::output(3)];
    let a = check(&small, SPHARM_OK, &format!("{name} lmax 0"), &call(0));
    assert!(close(a[1].data()[0], Y00, tol::<T>()));
    assert!(a[2].data().iter().all(|g| g.to_f64() == 0.0), "{name}");
    for lmax in BIG_LMAX {
        check(
            &args,
            SPHARM_ERR_LMAX_TOO_LARGE,
            &format!("{name} lmax {lmax}"),
            &call(lmax),
        );
    }
    for d in [[f64::NAN, 0.0, 1.0], [0.0, f64::NEG_INFINITY, 1.0]] {
        check(
            &replaced(&args, 0, Arg::input(&d)),
            SPHARM_ERR_NON_FINITE,
            &format!("{name} {d:?}"),
            &call(3),
        );
    }
    // Order: pointers, then lengths and lmax, then the direction.
    let bad = [
        Arg::input(&[f64::NAN, 0.0, 0.0]),
        Arg::output(16),
        Arg::output(47),
    ];
    check(
        &bad,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        &format!("{name} order"),
        &call(3),
    );
    check(
        &bad,
        SPHARM_ERR_LMAX_TOO_LARGE,
        &format!("{name} order"),
        &call(65536),
    );
    let mut bad = bad.to_vec();
    bad[2].mode = Mode::Misaligned;
    check(
        &bad,
        SPHARM_ERR_MISALIGNED,
        &format!("{name} order"),
        &call(65536),
    );
}

fn eval_gradient<T: Reconstruct>() {
    gradient_common::<T>("eval_gradient", T::c_eval_gradient);
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [dir, out, grad] = a else { unreachable!() };
            unsafe { T::c_eval_gradient(lmax, dir.c(), out.p(), out.len(), grad.p(), grad.len()) }
        }
    };
    // At +z with |dir| = 2: d/dx Y_{1,1} = d/dy Y_{1,-1} = sqrt(3/(4 pi)) / 2, and the
    // radial d/dz of every value is 0.
    let n = 4;
    let args = [
        Arg::input(&[0.0, 0.0, 2.0]),
        Arg::output(n),
        Arg::output(3 * n),
    ];
    let a = check(&args, SPHARM_OK, "eval_gradient pole", &call(1));
    assert!(near(a[1].data(), &[Y00, 0.0, Y1, 0.0], tol::<T>()));
    let mut want = [0.0; 12];
    want[3] = Y1 / 2.0;
    want[n + 1] = Y1 / 2.0;
    assert!(near(a[2].data(), &want, tol::<T>()), "{:?}", a[2].data());
    // lmax 3 at a generic direction: the Rust API's values, bit for bit (the same code).
    let d = [0.3, -0.4, 1.2];
    let (mut y, mut g) = ([T::ZERO; 16], [T::ZERO; 48]);
    spharm::basis::eval_gradient(3, d.map(T::from_f64), &mut y, &mut g).unwrap();
    let a = check(
        &[Arg::input(&d), Arg::output(16), Arg::output(48)],
        SPHARM_OK,
        "eval_gradient lmax 3",
        &call(3),
    );
    assert!(
        a[1].data()
            .iter()
            .zip(&y)
            .all(|(u, v)| u.bits() == v.bits())
    );
    assert!(
        a[2].data()
            .iter()
            .zip(&g)
            .all(|(u, v)| u.bits() == v.bits())
    );
    // Tangential: dir . grad Y_k = 0 for every k.
    for k in 0..16 {
        let dot: f64 = (0..3).map(|i| d[i] * g[16 * i + k].to_f64()).sum();
        assert!(dot.abs() < 10.0 * tol::<T>(), "k {k}: dir . grad = {dot}");
    }
    // The zero vector is no direction; subnormal and huge ones are.
    check(
        &replaced(&args, 0, Arg::input(&[0.0, -0.0, 0.0])),
        SPHARM_ERR_ZERO_VECTOR,
        "eval_gradient zero",
        &call(1),
    );
    // The gradient scales as 1/|dir|: beyond the type's range at a subnormal length (an
    // overflow, nothing written), finite at a short normal one.
    let tiny = Arg::input(&[0.0; 3]).with(2, T::TINY);
    check(
        &replaced(&args, 0, tiny),
        SPHARM_ERR_OVERFLOW,
        "eval_gradient subnormal",
        &call(1),
    );
    let short = T::from_f64(if core::mem::size_of::<T>() == 4 {
        1e-30
    } else {
        1e-300
    });
    let a = check(
        &replaced(&args, 0, Arg::input(&[0.0; 3]).with(2, short)),
        SPHARM_OK,
        "eval_gradient short",
        &call(1),
    );
    assert!(finite(a[2].data()), "{:?}", a[2].data());
    let b = check(
        &[
            Arg::input(&[0.0; 3]).with(2, short),
            Arg::output(100),
            Arg::output(300),
        ],
        SPHARM_OK,
        "eval_gradient short, lmax 9",
        &call(9),
    );
    assert!(finite(b[2].data()));
    let huge = Arg::input(&[0.0; 3]).with(0, T::MAX).with(2, T::MAX);
    let a = check(
        &replaced(&args, 0, huge),
        SPHARM_OK,
        "eval_gradient huge",
        &call(1),
    );
    assert!(finite(a[1].data()) && finite(a[2].data()));
}

fn eval_l2_gradient<T: Reconstruct>() {
    let call = |a: &mut [Arg<T>]| {
        let [dir, out, grad] = a else { unreachable!() };
        unsafe { T::c_eval_l2_gradient(dir.c(), out.p(), grad.p()) }
    };
    let d = [0.48, -0.6, 0.64];
    let args = [Arg::input(&d), Arg::output(10), Arg::output(28)];
    let a = check(&args, SPHARM_OK, "eval_l2_gradient", &call);
    assert_eq!(a[1].written().len(), 9);
    assert!(a[1].unchanged_from(9) && a[2].unchanged_from(27));
    // At a unit direction: spharm_eval_gradient at lmax 2 (the same planes layout).
    let mut b = [Arg::input(&d), Arg::output(9), Arg::output(27)];
    let [dir, out, grad] = &mut b;
    let st = unsafe { T::c_eval_gradient(2, dir.c(), out.p(), 9, grad.p(), 27) };
    assert_eq!(st, SPHARM_OK);
    for (u, v) in a[1].data()[..9].iter().zip(out.data()) {
        assert!(close(*u, v.to_f64(), tol::<T>()), "values {u:?} {v:?}");
    }
    for (u, v) in a[2].data()[..27].iter().zip(grad.data()) {
        assert!(close(*u, v.to_f64(), 10.0 * tol::<T>()), "grad {u:?} {v:?}");
    }
    // d/dy Y_{2,-2} = c x (1 - 2 y^2) (c x y, less its radial part 2 Y dir).
    assert!(close(
        a[2].data()[9 + 4],
        C2 * 0.48 * (1.0 - 2.0 * 0.36),
        10.0 * tol::<T>()
    ));
    let [y, g] = uninit_outs::<T, 2>([9, 27], |[o, g]| unsafe {
        T::c_eval_l2_gradient(args[0].clone().c(), o, g)
    });
    assert!(finite(&y) && finite(&g));
    pointers(&args, "eval_l2_gradient", &call);
    // No value checks: NaN in is NaN out, with OK.
    let a = check(
        &replaced(&args, 0, Arg::input(&[f64::NAN, 0.0, 1.0])),
        SPHARM_OK,
        "eval_l2_gradient NaN",
        &call,
    );
    assert!(a[1].data()[3].to_f64().is_nan());
}

fn solid_gradient<T: Reconstruct>() {
    gradient_common::<T>("solid_gradient", T::c_solid_gradient);
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [dir, out, grad] = a else { unreachable!() };
            unsafe { T::c_solid_gradient(lmax, dir.c(), out.p(), out.len(), grad.p(), grad.len()) }
        }
    };
    // dir = (1, 2, 2): R_{2,-2} = c x y = 2c, its d/dy = c x = c, d/dx = c y = 2c.
    let args = [
        Arg::input(&[1.0, 2.0, 2.0]),
        Arg::output(9),
        Arg::output(27),
    ];
    let a = check(&args, SPHARM_OK, "solid_gradient", &call(2));
    let tol = 20.0 * tol::<T>();
    assert!(close(a[1].data()[4], 2.0 * C2, tol));
    assert!(close(a[2].data()[4], 2.0 * C2, tol) && close(a[2].data()[9 + 4], C2, tol));
    // R_{1,0} = sqrt(3/(4 pi)) z: 2 Y1, gradient Y1 e_z.
    assert!(close(a[1].data()[2], 2.0 * Y1, tol) && close(a[2].data()[18 + 2], Y1, tol));
    // Euler: dir . grad R = l R.
    for (k, l) in [(0, 0.0), (1, 1.0), (2, 1.0), (3, 1.0), (5, 2.0), (8, 2.0)] {
        let g = a[2].data();
        let dot = g[k].to_f64() + 2.0 * g[9 + k].to_f64() + 2.0 * g[18 + k].to_f64();
        assert!(
            close(a[1].data()[k], dot / l.max(1.0), tol) || l == 0.0,
            "k {k}"
        );
    }
    // The zero vector is valid: R_00 = Y00, the rest 0; only band 1 has a gradient.
    let a = check(
        &replaced(&args, 0, Arg::input(&[0.0, -0.0, 0.0])),
        SPHARM_OK,
        "solid_gradient zero",
        &call(2),
    );
    assert!(near(
        a[1].data(),
        &[Y00, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        tol
    ));
    assert!(a[1].data()[1..].iter().all(|v| v.to_f64() == 0.0));
    let mut want = [0.0; 27];
    want[3] = Y1; // d/dx R_{1,1}
    want[9 + 1] = Y1; // d/dy R_{1,-1}
    want[18 + 2] = Y1; // d/dz R_{1,0}
    assert!(near(a[2].data(), &want, tol), "{:?}", a[2].data());
    // Huge: where band lmax could overflow the call errs (nothing written) instead of letting
    // an overflowing polynomial cancel into NaN (x^2 - y^2 at x = y = MAX); just inside the
    // range everything is finite.
    for (d, lmax) in [
        ([1.0, 0.0, 0.0], 2u32),
        ([1.0, 1.0, 0.0], 2),
        ([1.0, 0.0, 0.0], 3),
        ([1.0, 1.0, 0.0], 3),
    ] {
        let huge = Arg::input(&[0.0; 3])
            .with(0, T::from_f64(d[0]) * T::MAX)
            .with(1, T::from_f64(d[1]) * T::MAX);
        let args = [huge, Arg::output(16), Arg::output(48)];
        check(
            &args,
            SPHARM_ERR_OVERFLOW,
            &format!("solid_gradient huge, lmax {lmax}"),
            &call(lmax),
        );
        // 2^e with lmax (e + 1/2) + 2 log2(lmax + 1) + 4 below the type's MAX_EXP.
        let margin = 2.0 * ((lmax + 1) as f64).log2() + 4.0;
        let e = ((f64::from(if core::mem::size_of::<T>() == 4 {
            f32::MAX_EXP
        } else {
            f64::MAX_EXP
        }) - margin)
            / f64::from(lmax)
            - 0.5)
            .floor() as i32
            - 1;
        let big = T::ONE.scalbn(e);
        let ok = Arg::input(&[0.0; 3])
            .with(0, T::from_f64(d[0]) * big)
            .with(1, T::from_f64(d[1]) * big);
        let args = [ok, Arg::output(16), Arg::output(48)];
        let a = check(
            &args,
            SPHARM_OK,
            &format!("solid_gradient large, lmax {lmax}"),
            &call(lmax),
        );
        let n = (lmax as usize + 1).pow(2);
        assert!(
            a[1].data()[..n]
                .iter()
                .chain(&a[2].data()[..3 * n])
                .all(|v| v.is_finite()),
            "{:?} {:?}",
            a[1].data(),
            a[2].data()
        );
    }
}

// ---------------------------------------------------------------------------------------
// Extrema and the non-negative window
// ---------------------------------------------------------------------------------------

fn extrema<T: Reconstruct>() {
    type Ext<T> = unsafe fn(u32, *const T, usize, *mut T, *mut T) -> i32;
    let min: Ext<T> = T::c_minimum;
    let max: Ext<T> = T::c_maximum;
    for (name, f) in [("minimum", min), ("maximum", max)] {
        let call = |lmax: u32| {
            move |a: &mut [Arg<T>]| {
                let [c, v, d] = a else { unreachable!() };
                unsafe { f(lmax, c.c(), c.len(), v.p(), d.p()) }
            }
        };
        // A unit delta light from +x, l <= 1: f = 1/(4 pi) + 3/(4 pi) n_x, least at -x
        // (-2/(4 pi)), greatest at +x (4/(4 pi)).
        let mut c = delta_light(1, [1.0, 0.0, 0.0]);
        c.push(7.0);
        let args = [Arg::input(&c), Arg::output(2), Arg::output(4)];
        let a = check(&args, SPHARM_OK, name, &call(1));
        let (value, x) = if name == "minimum" {
            (-2.0, -1.0)
        } else {
            (4.0, 1.0)
        };
        assert!(
            close(a[1].data()[0], value / (4.0 * PI), tol::<T>()),
            "{name}: {:?}",
            a[1].data()
        );
        assert!(near(&a[2].data()[..3], &[x, 0.0, 0.0], 1e-6), "{name}");
        assert_eq!(a[1].written(), [0]);
        assert_eq!(a[2].written().len(), 3, "{name}: dir[3] only");
        assert!(a[2].unchanged_from(3));
        // Y_{2,0} alone: greatest sqrt(5/(4 pi)) at a pole, least -1/2 of it on the equator.
        let mut y20 = vec![0.0; 9];
        y20[6] = 1.0;
        let [v, d] = uninit_outs::<T, 2>([1, 3], |[v, d]| unsafe {
            f(2, Arg::<T>::input(&y20).c(), 9, v, d)
        });
        let dir = d.iter().map(|c| c.to_f64()).collect::<Vec<_>>();
        if name == "minimum" {
            assert!(close(v[0], -Y20 / 2.0, tol::<T>()), "{v:?}");
            assert!(dir[2].abs() < 1e-6, "{dir:?}");
        } else {
            assert!(close(v[0], Y20, tol::<T>()), "{v:?}");
            assert!((dir[2].abs() - 1.0).abs() < 1e-6, "{dir:?}");
        }
        let norm: f64 = dir.iter().map(|c| c * c).sum();
        assert!((norm - 1.0).abs() < 1e-6, "{name}: |dir|^2 = {norm}");
        // lmax 0: the constant c_0 Y00.
        let a = check(
            &[Arg::input(&[2.0]), Arg::output(1), Arg::output(3)],
            SPHARM_OK,
            name,
            &call(0),
        );
        assert!(close(a[1].data()[0], 2.0 * Y00, tol::<T>()));

        pointers(&args, name, &call(1));
        too_long(&args, 0, name, &call(1));
        check(
            &args,
            SPHARM_ERR_BUFFER_TOO_SMALL,
            &format!("{name} short"),
            &call(2),
        );
        for lmax in [65, 66, 65535, 65536, u32::MAX] {
            check(
                &args,
                SPHARM_ERR_LMAX_TOO_LARGE,
                &format!("{name} lmax {lmax}"),
                &call(lmax),
            );
        }
        for (i, bad) in [(0, f64::NAN), (3, f64::INFINITY), (2, f64::NEG_INFINITY)] {
            let nan = replaced(&args, 0, Arg::input(&c).with(i, T::from_f64(bad)));
            check(
                &nan,
                SPHARM_ERR_NON_FINITE,
                &format!("{name} {bad} at {i}"),
                &call(1),
            );
        }
        // Only (lmax+1)^2 coefficients are read: a NaN past them is fine.
        let tail = replaced(&args, 0, Arg::input(&c).with(4, T::NAN));
        check(&tail, SPHARM_OK, &format!("{name} NaN tail"), &call(1));
        // Order: lengths and lmax before values, pointers before both.
        let nan = replaced(&args, 0, Arg::input(&c).with(0, T::NAN));
        check(
            &nan,
            SPHARM_ERR_BUFFER_TOO_SMALL,
            &format!("{name} order"),
            &call(2),
        );
        check(
            &nan,
            SPHARM_ERR_LMAX_TOO_LARGE,
            &format!("{name} order"),
            &call(65),
        );
        let mut nan = nan.to_vec();
        nan[2].mode = Mode::Null;
        check(
            &nan,
            SPHARM_ERR_NULL_POINTER,
            &format!("{name} order"),
            &call(65),
        );
        // The smallest search: Y_{3,0}, greatest sqrt(7/(4 pi)) at +z; least, its negative
        // at -z. Not under Miri: one band-3 search is some 10^4 basis evaluations, which
        // Miri did not finish in 10 minutes.
        if cfg!(miri) {
            continue;
        }
        let mut y30 = vec![0.0; 16];
        y30[12] = 1.0;
        let a = check(
            &[Arg::input(&y30), Arg::output(1), Arg::output(3)],
            SPHARM_OK,
            &format!("{name} lmax 3"),
            &call(3),
        );
        let (want, z) = if name == "minimum" {
            (-Y30, -1.0)
        } else {
            (Y30, 1.0)
        };
        assert!(close(a[1].data()[0], want, 1e-9 + tol::<T>()), "{name}");
        assert!(close(a[2].data()[2], z, 1e-6), "{name}: {:?}", a[2].data());
    }
}

/// Larger searches (lmax 4 and 8; the limit, 64, takes seconds): the Rust API's result, to
/// the bit.
#[cfg(not(miri))]
fn extrema_search<T: Reconstruct>() {
    for lmax in [4u32, 8] {
        let n = (lmax as usize + 1).pow(2);
        let c: Vec<f64> = (0..n).map(|k| ((k * 37 % 11) as f64 - 5.0) / 7.0).collect();
        let ct: Vec<T> = c.iter().map(|&v| T::from_f64(v)).collect();
        let want = spharm::reconstruct::minimum(lmax as usize, &ct).unwrap();
        let a = check(
            &[Arg::input(&c), Arg::output(1), Arg::output(3)],
            SPHARM_OK,
            "minimum search",
            &|a: &mut [Arg<T>]| {
                let [c, v, d] = a else { unreachable!() };
                unsafe { T::c_minimum(lmax, c.c(), c.len(), v.p(), d.p()) }
            },
        );
        assert_eq!(a[1].data()[0].bits(), want.value.bits(), "lmax {lmax}");
        for (u, v) in a[2].data().iter().zip(want.dir) {
            assert_eq!(u.bits(), v.bits(), "lmax {lmax}");
        }
    }
}

fn non_negative_window<T: Reconstruct>() {
    let call = |lmax: u32, floor: f64| {
        move |a: &mut [Arg<T>]| {
            let [c, w, d] = a else { unreachable!() };
            unsafe {
                T::c_non_negative_window(
                    lmax,
                    c.c(),
                    c.len(),
                    T::from_f64(floor),
                    w.p(),
                    w.len(),
                    d.p(),
                )
            }
        }
    };
    // A delta light's l <= 2 radiance dips below 0; the window removes the dip.
    let c = delta_light(2, [0.0, 0.0, 1.0]);
    let args = [Arg::input(&c), Arg::output(4), Arg::output(2)];
    let a = check(&args, SPHARM_OK, "non_negative_window", &call(2, 0.0));
    assert_eq!(a[1].written(), [0, 1, 2], "window[lmax+1] only");
    assert_eq!(a[2].written(), [0]);
    let (w, delta) = (&a[1].data()[..3], a[2].data()[0]);
    assert!(delta.to_f64() > 1.0, "delta {delta:?}");
    assert!(w[0].to_f64() == 1.0 && w[2] < w[1] && w[1] < w[0], "{w:?}");
    // The Rust API's window, to the bit.
    let ct: Vec<T> = c.iter().map(|&v| T::from_f64(v)).collect();
    let mut rw = [T::ZERO; 3];
    let rd = spharm::window::non_negative(2, &ct, T::ZERO, &mut rw).unwrap();
    assert_eq!(rd.bits(), delta.bits());
    assert!(w.iter().zip(&rw).all(|(u, v)| u.bits() == v.bits()));
    // Windowed, the minimum (through the C ABI) is at the floor, not below (f32 rounding
    // of the window aside).
    let mut windowed = ct.clone();
    spharm::window::apply(2, &mut windowed, w).unwrap();
    let windowed: Vec<f64> = windowed.iter().map(|v| v.to_f64()).collect();
    let [m, _] = uninit_outs::<T, 2>([1, 3], |[v, d]| unsafe {
        T::c_minimum(2, Arg::<T>::input(&windowed).c(), 9, v, d)
    });
    assert!(m[0].to_f64() >= -10.0 * tol::<T>(), "minimum {m:?}");
    let [w2, d2] = uninit_outs::<T, 2>([3, 1], |[w, d]| unsafe {
        T::c_non_negative_window(2, args[0].clone().c(), 9, T::ZERO, w, 3, d)
    });
    assert_eq!(d2[0].bits(), delta.bits());
    assert!(w2.iter().zip(w).all(|(u, v)| u.bits() == v.bits()));
    // Already above the floor: delta 0, the window all ones.
    let a = check(
        &replaced(
            &args,
            0,
            Arg::input(&[1.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
        ),
        SPHARM_OK,
        "non_negative_window no dip",
        &call(2, 0.0),
    );
    assert_eq!(a[2].data()[0].to_f64(), 0.0);
    assert!(a[1].data()[..3].iter().all(|w| w.to_f64() == 1.0));
    // lmax 0: one weight, 1, for a constant above the floor.
    let a = check(
        &[Arg::input(&[1.0]), Arg::output(1), Arg::output(1)],
        SPHARM_OK,
        "non_negative_window lmax 0",
        &call(0, 0.0),
    );
    assert_eq!(a[1].data()[0].to_f64(), 1.0);

    pointers(&args, "non_negative_window", &call(2, 0.0));
    too_long(&args, 0, "non_negative_window", &call(2, 0.0));
    too_long(&args, 1, "non_negative_window", &call(2, 0.0));
    check(
        &replaced(&args, 1, Arg::output(2)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "non_negative_window short window",
        &call(2, 0.0),
    );
    check(
        &replaced(&args, 0, Arg::input(&c[..8])),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "non_negative_window short coeffs",
        &call(2, 0.0),
    );
    for lmax in [65, 65536, u32::MAX] {
        check(
            &args,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "non_negative_window lmax",
            &call(lmax, 0.0),
        );
    }
    for floor in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        check(
            &args,
            SPHARM_ERR_NON_FINITE,
            &format!("non_negative_window floor {floor}"),
            &call(2, floor),
        );
    }
    let nan = replaced(&args, 0, Arg::input(&c).with(7, T::NAN));
    check(
        &nan,
        SPHARM_ERR_NON_FINITE,
        "non_negative_window NaN",
        &call(2, 0.0),
    );
    // A floor above the mean cannot be reached: Domain (the mean is Y00^2 here).
    for floor in [1.001 * Y00 * Y00, 1.0, 1e30] {
        check(
            &args,
            SPHARM_ERR_DOMAIN,
            &format!("non_negative_window floor {floor}"),
            &call(2, floor),
        );
    }
    // Order: lengths before values.
    check(
        &replaced(&nan, 1, Arg::output(2)),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "non_negative_window order",
        &call(2, f64::NAN),
    );
    check(
        &nan,
        SPHARM_ERR_LMAX_TOO_LARGE,
        "non_negative_window order",
        &call(65, f64::NAN),
    );
}

// ---------------------------------------------------------------------------------------
// Geomerics, ZH3, the dominant light
// ---------------------------------------------------------------------------------------

fn geomerics<T: Reconstruct>() {
    type Geo<T> = unsafe fn(*const T, *const T, *mut T) -> i32;
    let irr: Geo<T> = T::c_geomerics_irradiance;
    let rad: Geo<T> = T::c_geomerics_radiance;
    // A unit delta light from +z at l <= 1: |R1| >= R0, so r = 1, p = 3, a = 0 and the
    // curve is 4 R0 q^3 with q = (1 + n_z)/2; R0 = 1/(4 pi) (radiance), 1/4 (irradiance).
    let l1 = delta_light(1, [0.0, 0.0, 1.0]);
    for (name, f, r0) in [
        ("geomerics_irradiance", irr, 0.25),
        ("geomerics_radiance", rad, 0.25 / PI),
    ] {
        let call = |a: &mut [Arg<T>]| {
            let [l, n, out] = a else { unreachable!() };
            unsafe { f(l.c(), n.c(), out.p()) }
        };
        let args = [
            Arg::input(&l1),
            Arg::input(&[0.0, 0.0, 3.0]),
            Arg::output(2),
        ];
        let a = check(&args, SPHARM_OK, name, &call);
        assert_eq!(a[2].written(), [0]);
        assert!(
            close(a[2].data()[0], 4.0 * r0, 10.0 * tol::<T>()),
            "{name}: {:?}",
            a[2].data()
        );
        for (n, q) in [
            ([1.0, 0.0, 0.0], 0.5),
            ([0.0, 0.0, -1.0], 0.0),
            ([0.0, 0.6, 0.8], 0.9),
        ] {
            let a = check(&replaced(&args, 1, Arg::input(&n)), SPHARM_OK, name, &call);
            let want = 4.0 * r0 * q * q * q;
            assert!(
                close(a[2].data()[0], want, 10.0 * tol::<T>()),
                "{name} at {n:?}"
            );
        }
        // Constant radiance 1: R1 = 0, the value R0 (pi for irradiance, 1 for radiance).
        let sky = [(4.0 * PI).sqrt(), 0.0, 0.0, 0.0];
        let a = check(
            &replaced(&args, 0, Arg::input(&sky)),
            SPHARM_OK,
            name,
            &call,
        );
        let want = if name == "geomerics_irradiance" {
            PI
        } else {
            1.0
        };
        assert!(close(a[2].data()[0], want, 10.0 * tol::<T>()), "{name}");
        // R0 <= 0: 0.
        let dark = [-1.0, 0.5, 0.5, 0.5];
        let a = check(
            &replaced(&args, 0, Arg::input(&dark)),
            SPHARM_OK,
            name,
            &call,
        );
        assert_eq!(a[2].data()[0].to_f64(), 0.0, "{name}");
        // Extreme finite coefficients: never negative, never NaN. At this normal the
        // irradiance curve is about 2.3 R0 = 2 MAX, which does not fit (an error, nothing
        // written); the radiance, 0.7 MAX, does; a quarter of them fits both.
        let huge = |s: f64| {
            Arg::input(&[0.0; 4])
                .with(0, T::from_f64(s * T::MAX.to_f64()))
                .with(2, T::from_f64(s * T::MAX.to_f64()))
                .with(3, T::from_f64(-s * T::MAX.to_f64()))
        };
        let want = if name == "geomerics_irradiance" {
            SPHARM_ERR_OVERFLOW
        } else {
            SPHARM_OK
        };
        for (s, want) in [(1.0, want), (0.25, SPHARM_OK)] {
            let a = check(&replaced(&args, 0, huge(s)), want, name, &call);
            if want == SPHARM_OK {
                let v = a[2].data()[0].to_f64();
                assert!(v.is_finite() && v >= 0.0, "{name}: {v}");
            }
        }
        let v = uninit_outs::<T, 1>([1], |[o]| unsafe {
            f(args[0].clone().c(), args[1].clone().c(), o)
        });
        assert!(close(v[0][0], 4.0 * r0, 10.0 * tol::<T>()));

        pointers(&args, name, &call);
        for (i, bad) in [(0, f64::NAN), (3, f64::INFINITY)] {
            let a = replaced(&args, 0, Arg::input(&l1).with(i, T::from_f64(bad)));
            check(
                &a,
                SPHARM_ERR_NON_FINITE,
                &format!("{name} l1 {bad}"),
                &call,
            );
        }
        check(
            &replaced(&args, 1, Arg::input(&[0.0, 0.0, 0.0])),
            SPHARM_ERR_ZERO_VECTOR,
            name,
            &call,
        );
        check(
            &replaced(&args, 1, Arg::input(&[0.0, f64::NAN, 1.0])),
            SPHARM_ERR_NON_FINITE,
            name,
            &call,
        );
    }
}

fn zh3_fit<T: Reconstruct>() {
    let call = |a: &mut [Arg<T>]| {
        let [light, l1, zonal, axis] = a else {
            unreachable!()
        };
        unsafe { T::c_zh3_fit(light.c(), l1.p(), zonal.p(), axis.p()) }
    };
    // A delta light from (0.6, 0, 0.8): the axis is the light's direction, the zonal
    // coefficient Y_{2,0}(+z) = sqrt(5/(4 pi)), and l1 the first four coefficients.
    let d = [0.6, 0.0, 0.8];
    let c = delta_light(2, d);
    let args = [
        Arg::input(&c),
        Arg::output(5),
        Arg::output(2),
        Arg::output(4),
    ];
    let a = check(&args, SPHARM_OK, "zh3_fit", &call);
    assert_eq!(a[1].written().len(), 4);
    assert!(a[1].unchanged_from(4) && a[2].unchanged_from(1) && a[3].unchanged_from(3));
    assert!(near(&a[1].data()[..4], &c[..4], tol::<T>()));
    assert!(
        close(a[2].data()[0], Y20, 10.0 * tol::<T>()),
        "{:?}",
        a[2].data()
    );
    assert!(
        near(&a[3].data()[..3], &d, 10.0 * tol::<T>()),
        "{:?}",
        a[3].data()
    );
    let [l1, z, axis] = uninit_outs::<T, 3>([4, 1, 3], |[l, z, x]| unsafe {
        T::c_zh3_fit(args[0].clone().c(), l, z, x)
    });
    assert!(finite(&l1) && close(z[0], Y20, 10.0 * tol::<T>()) && finite(&axis));
    // No band 1: the axis +z, and the zonal coefficient L_20 itself (L_22 is 0 at +z).
    let b2 = [0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 2.0, 0.0, -3.0];
    let a = check(
        &replaced(&args, 0, Arg::input(&b2)),
        SPHARM_OK,
        "zh3_fit no band 1",
        &call,
    );
    assert!(
        close(a[2].data()[0], 2.0, 10.0 * tol::<T>()),
        "{:?}",
        a[2].data()
    );
    assert!(near(&a[3].data()[..3], &[0.0, 0.0, 1.0], 0.0));
    pointers(&args, "zh3_fit", &call);
    for i in [0, 3, 6, 8] {
        let bad = replaced(&args, 0, Arg::input(&c).with(i, T::NAN));
        check(
            &bad,
            SPHARM_ERR_NON_FINITE,
            &format!("zh3_fit NaN at {i}"),
            &call,
        );
    }
    let bad = replaced(&args, 0, Arg::input(&c).with(5, T::INF));
    check(&bad, SPHARM_ERR_NON_FINITE, "zh3_fit Inf", &call);
}

fn zh3_fit_rgb<T: Reconstruct>() {
    let call = |a: &mut [Arg<T>]| {
        let [light, w, l1, zonal, axis] = a else {
            unreachable!()
        };
        unsafe { T::c_zh3_fit_rgb(light.c(), w.c(), l1.p(), zonal.p(), axis.p()) }
    };
    // Colour (1, 0.5, 0.25) from +x: the shared axis +x, zonal colour * Y_{2,0}(+z).
    let y = delta_light(2, [1.0, 0.0, 0.0]);
    let colour = [1.0, 0.5, 0.25];
    let light: Vec<f64> = colour
        .iter()
        .flat_map(|&s| y.iter().map(move |v| s * v))
        .collect();
    let luma = spharm::reconstruct::REC709_LUMA;
    let args = [
        Arg::input(&light),
        Arg::input(&luma),
        Arg::output(13),
        Arg::output(4),
        Arg::output(4),
    ];
    let a = check(&args, SPHARM_OK, "zh3_fit_rgb", &call);
    assert_eq!(a[2].written().len(), 12, "l1[12]");
    assert!(a[2].unchanged_from(12) && a[3].unchanged_from(3) && a[4].unchanged_from(3));
    let l1: Vec<f64> = (0..3)
        .flat_map(|ch| light[9 * ch..9 * ch + 4].to_vec())
        .collect();
    assert!(near(&a[2].data()[..12], &l1, tol::<T>()));
    let zonal = colour.map(|s| s * Y20);
    assert!(
        near(&a[3].data()[..3], &zonal, 10.0 * tol::<T>()),
        "{:?}",
        a[3].data()
    );
    assert!(near(&a[4].data()[..3], &[1.0, 0.0, 0.0], 10.0 * tol::<T>()));
    uninit_outs::<T, 3>([12, 3, 3], |[l, z, x]| unsafe {
        T::c_zh3_fit_rgb(args[0].clone().c(), args[1].clone().c(), l, z, x)
    });
    // Zero weights: the axis +z, so zonal = L_20 = colour * Y_{2,0}(+x) = -colour/2 Y20.
    let zero = replaced(&args, 1, Arg::input(&[0.0, 0.0, 0.0]));
    let a = check(&zero, SPHARM_OK, "zh3_fit_rgb zero weights", &call);
    assert!(near(&a[4].data()[..3], &[0.0, 0.0, 1.0], 0.0));
    let zonal = colour.map(|s| -0.5 * s * Y20);
    assert!(
        near(&a[3].data()[..3], &zonal, 10.0 * tol::<T>()),
        "{:?}",
        a[3].data()
    );
    pointers(&args, "zh3_fit_rgb", &call);
    for i in [0, 13, 26] {
        let bad = replaced(&args, 0, Arg::input(&light).with(i, T::NAN));
        check(
            &bad,
            SPHARM_ERR_NON_FINITE,
            &format!("zh3_fit_rgb NaN at {i}"),
            &call,
        );
    }
    for i in 0..3 {
        let bad = replaced(&args, 1, Arg::input(&luma).with(i, T::INF));
        check(&bad, SPHARM_ERR_NON_FINITE, "zh3_fit_rgb Inf weight", &call);
    }
}

fn zh3_eval<T: Reconstruct>() {
    type Eval<T> = unsafe fn(*const T, T, *const T, *const T, *mut T) -> i32;
    let eval: Eval<T> = T::c_zh3_eval;
    let irr: Eval<T> = T::c_zh3_irradiance;
    for (name, f, scale) in [("zh3_eval", eval, 1.0), ("zh3_irradiance", irr, PI / 4.0)] {
        let call = |zonal: f64| {
            move |a: &mut [Arg<T>]| {
                let [l1, axis, dir, out] = a else {
                    unreachable!()
                };
                unsafe { f(l1.c(), T::from_f64(zonal), axis.c(), dir.c(), out.p()) }
            }
        };
        // The zonal band alone about +z, at +z (dir not unit): Y20, times pi/4 for the
        // irradiance; on the equator -Y20/2.
        let args = [
            Arg::input(&[0.0; 4]),
            Arg::input(&[0.0, 0.0, 1.0]),
            Arg::input(&[0.0, 0.0, 3.0]),
            Arg::output(2),
        ];
        let a = check(&args, SPHARM_OK, name, &call(1.0));
        assert_eq!(a[3].written(), [0]);
        assert!(
            close(a[3].data()[0], scale * Y20, 10.0 * tol::<T>()),
            "{name}: {:?}",
            a[3].data()
        );
        let eq = replaced(&args, 2, Arg::input(&[0.0, -2.0, 0.0]));
        let a = check(&eq, SPHARM_OK, name, &call(2.0));
        assert!(
            close(a[3].data()[0], -scale * Y20, 10.0 * tol::<T>()),
            "{name}"
        );
        // Constant radiance 1 (l1 = [sqrt(4 pi), 0, 0, 0]): 1, and irradiance pi.
        let sky = replaced(&args, 0, Arg::input(&[(4.0 * PI).sqrt(), 0.0, 0.0, 0.0]));
        let a = check(&sky, SPHARM_OK, name, &call(0.0));
        let want = if name == "zh3_eval" { 1.0 } else { PI };
        assert!(close(a[3].data()[0], want, 10.0 * tol::<T>()), "{name}");
        // Band 1 alone, l1 = Y_{1,0} about the pole: Y1 n_z, and 2 pi/3 of that.
        let band1 = replaced(&args, 0, Arg::input(&[0.0, 0.0, 1.0, 0.0]));
        let a = check(
            &replaced(&band1, 2, Arg::input(&[0.0, 0.6, 0.8])),
            SPHARM_OK,
            name,
            &call(0.0),
        );
        let s1 = if name == "zh3_eval" {
            1.0
        } else {
            2.0 * PI / 3.0
        };
        assert!(
            close(a[3].data()[0], s1 * Y1 * 0.8, 10.0 * tol::<T>()),
            "{name}"
        );
        // The axis is used as given: a zero axis is valid (Y_{2,0} of t = 0).
        let a = check(
            &replaced(&args, 1, Arg::input(&[0.0; 3])),
            SPHARM_OK,
            name,
            &call(1.0),
        );
        assert!(
            close(a[3].data()[0], -scale * Y20 / 2.0, 10.0 * tol::<T>()),
            "{name}"
        );
        let v = uninit_outs::<T, 1>([1], |[o]| unsafe {
            let (mut l, mut x, mut d) = (args[0].clone(), args[1].clone(), args[2].clone());
            f(l.c(), T::ONE, x.c(), d.c(), o)
        });
        assert!(close(v[0][0], scale * Y20, 10.0 * tol::<T>()));

        pointers(&args, name, &call(1.0));
        for z in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            check(
                &args,
                SPHARM_ERR_NON_FINITE,
                &format!("{name} zonal {z}"),
                &call(z),
            );
        }
        for (i, v) in [
            (0, Arg::input(&[0.0, f64::NAN, 0.0, 0.0])),
            (1, Arg::input(&[f64::INFINITY, 0.0, 1.0])),
        ] {
            check(
                &replaced(&args, i, v),
                SPHARM_ERR_NON_FINITE,
                &format!("{name} buffer {i}"),
                &call(1.0),
            );
        }
        check(
            &replaced(&args, 2, Arg::input(&[0.0; 3])),
            SPHARM_ERR_ZERO_VECTOR,
            name,
            &call(1.0),
        );
        check(
            &replaced(&args, 2, Arg::input(&[0.0, 0.0, f64::NAN])),
            SPHARM_ERR_NON_FINITE,
            name,
            &call(1.0),
        );
    }
}

fn dominant_light<T: Reconstruct>() {
    let call = |lmax: u32| {
        move |a: &mut [Arg<T>]| {
            let [light, w, dir, rgb] = a else {
                unreachable!()
            };
            unsafe { T::c_dominant_light(lmax, light.c(), light.len(), w.c(), dir.p(), rgb.p()) }
        }
    };
    let colour = [1.0, 0.5, 0.25];
    let planar = |lmax: usize, d: [f64; 3]| -> Vec<f64> {
        let y = delta_light(lmax, d);
        colour
            .iter()
            .flat_map(|&s| y.iter().map(move |v| s * v).collect::<Vec<_>>())
            .collect()
    };
    let luma = spharm::reconstruct::REC709_LUMA;
    for lmax in [1u32, 2, 3] {
        // A single delta light: its direction and colour.
        let d = [0.0, 0.6, -0.8];
        let mut light = planar(lmax as usize, d);
        light.push(5.0);
        let args = [
            Arg::input(&light),
            Arg::input(&luma),
            Arg::output(4),
            Arg::output(4),
        ];
        let a = check(&args, SPHARM_OK, "dominant_light", &call(lmax));
        assert_eq!(a[2].written().len(), 3);
        assert!(a[2].unchanged_from(3) && a[3].unchanged_from(3));
        assert!(
            near(&a[2].data()[..3], &d, 10.0 * tol::<T>()),
            "{:?}",
            a[2].data()
        );
        assert!(
            near(&a[3].data()[..3], &colour, 10.0 * tol::<T>()),
            "{:?}",
            a[3].data()
        );
        // Ambient a = 1 on the red channel adds 4 pi / (lmax+1)^2 to its intensity.
        let mut amb = light.clone();
        amb[0] += (4.0 * PI).sqrt();
        let a = check(
            &replaced(&args, 0, Arg::input(&amb)),
            SPHARM_OK,
            "dominant ambient",
            &call(lmax),
        );
        let grow = 4.0 * PI / ((lmax + 1) * (lmax + 1)) as f64;
        assert!(
            close(a[3].data()[0], 1.0 + grow, 10.0 * tol::<T>()),
            "{:?}",
            a[3].data()
        );
        assert!(near(&a[2].data()[..3], &d, 10.0 * tol::<T>()));
    }
    let light = planar(2, [1.0, 0.0, 0.0]);
    let args = [
        Arg::input(&light),
        Arg::input(&luma),
        Arg::output(3),
        Arg::output(3),
    ];
    let [d, c] = uninit_outs::<T, 2>([3, 3], |[d, c]| unsafe {
        T::c_dominant_light(2, args[0].clone().c(), 27, args[1].clone().c(), d, c)
    });
    assert!(near(&d, &[1.0, 0.0, 0.0], 10.0 * tol::<T>()) && near(&c, &colour, 10.0 * tol::<T>()));
    pointers(&args, "dominant_light", &call(2));
    too_long(&args, 0, "dominant_light", &call(2));
    check(&args, SPHARM_ERR_DOMAIN, "dominant_light lmax 0", &call(0));
    check(
        &args,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "dominant_light short",
        &call(3),
    );
    check(
        &replaced(&args, 0, Arg::input(&light[..26])),
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "dominant_light short",
        &call(2),
    );
    for lmax in BIG_LMAX {
        check(
            &args,
            SPHARM_ERR_LMAX_TOO_LARGE,
            "dominant_light lmax",
            &call(lmax),
        );
    }
    // No weighted band 1: no direction.
    check(
        &replaced(&args, 1, Arg::input(&[0.0, 0.0, 0.0])),
        SPHARM_ERR_ZERO_VECTOR,
        "dominant_light zero weights",
        &call(2),
    );
    let mut ambient = vec![0.0; 27];
    ambient[0] = 1.0;
    check(
        &replaced(&args, 0, Arg::input(&ambient)),
        SPHARM_ERR_ZERO_VECTOR,
        "dominant_light no band 1",
        &call(2),
    );
    for i in [0, 12, 26] {
        let bad = replaced(&args, 0, Arg::input(&light).with(i, T::NAN));
        check(
            &bad,
            SPHARM_ERR_NON_FINITE,
            &format!("dominant_light NaN at {i}"),
            &call(2),
        );
    }
    let bad = replaced(&args, 1, Arg::input(&luma).with(1, T::INF));
    check(
        &bad,
        SPHARM_ERR_NON_FINITE,
        "dominant_light Inf weight",
        &call(2),
    );
    // Order: the length, then lmax = 0 (Domain), then values.
    let nan = replaced(&args, 0, Arg::input(&light[..26]).with(0, T::NAN));
    check(
        &nan,
        SPHARM_ERR_BUFFER_TOO_SMALL,
        "dominant_light order",
        &call(2),
    );
    check(&nan, SPHARM_ERR_DOMAIN, "dominant_light order", &call(0));
    let mut nan = nan.to_vec();
    nan[3].mode = Mode::Misaligned;
    check(
        &nan,
        SPHARM_ERR_MISALIGNED,
        "dominant_light order",
        &call(65536),
    );
}

both!(
    eval_gradient,
    eval_l2_gradient,
    solid_gradient,
    extrema,
    non_negative_window,
    geomerics,
    zh3_fit,
    zh3_fit_rgb,
    zh3_eval,
    dominant_light,
);

#[cfg(not(miri))]
mod larger {
    #[test]
    fn extrema_search_f64() {
        super::extrema_search::<f64>()
    }
    #[test]
    fn extrema_search_f32() {
        super::extrema_search::<f32>()
    }
}
