//! Fuzzes the gradient and reconstruction exports: spharm_eval_gradient, _eval_l2_gradient,
//! _solid_gradient, _minimum, _maximum, _non_negative_window, _geomerics_irradiance,
//! _geomerics_radiance, _zh3_fit, _zh3_fit_rgb, _zh3_eval, _zh3_irradiance and
//! _dominant_light, f32 and f64.
//!
//! The extremum searches (lmax >= 3) cost about 40 (lmax+1)^4 multiply-adds, and the
//! non-negative window runs up to some 70 of them: band limits stay at 4 or below there
//! (lmax 64, legal, takes seconds), plus the band limits past each limit.
#![no_main]

mod common;

use common::*;
use libfuzzer_sys::fuzz_target;

/// These exports, as an extension of the common trait (so common/mod.rs stays as it is).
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

include!("../../capi/src/ffi/tests/table/reconstruct.rs");

const LMAX_SPECIALS: &[u32] = &[65535, 65536, 1 << 20, u32::MAX, 4096];
/// Past the extremum limit (64) but below the library's: refused before any search.
const SEARCH_SPECIALS: &[u32] = &[65, 66, 1000, 65535, 65536, u32::MAX];
const Y00: f64 = 0.282_094_791_773_878_1;
const Y1: f64 = 0.488_602_511_902_919_9;
const C20: f64 = 0.315_391_565_252_520_05;

fuzz_target!(|data: &[u8]| {
    let mut r = Input::new(data);
    let op = r.u8();
    if r.bool() {
        run::<f64>(op, &mut r)
    } else {
        run::<f32>(op, &mut r)
    }
});

fn run<T: Reconstruct>(op: u8, r: &mut Input) {
    match op % 13 {
        0 => gradient::<T>(r, false),
        1 => gradient::<T>(r, true),
        2 => l2_gradient::<T>(r),
        3 => extremum::<T>(r, false),
        4 => extremum::<T>(r, true),
        5 => window::<T>(r),
        6 => geomerics::<T>(r, false),
        7 => geomerics::<T>(r, true),
        8 => zh3_fit::<T>(r),
        9 => zh3_fit_rgb::<T>(r),
        10 => zh3_eval::<T>(r, false),
        11 => zh3_eval::<T>(r, true),
        _ => dominant::<T>(r),
    }
}

fn f64s<T: F>(v: &[T]) -> Vec<f64> {
    v.iter().map(|x| x.to_f64()).collect()
}

fn norm(v: &[f64]) -> f64 {
    // Scaled, so that tiny and huge entries neither underflow nor overflow when squared.
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * v.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}

/// A unit vector within the type's rounding.
fn is_unit<T: F>(v: &[T]) -> bool {
    (norm(&f64s(v)) - 1.0).abs() <= 8.0 * (T::SLACK - 1.0)
}

fn gradient<T: Reconstruct>(r: &mut Input, solid: bool) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let n3 = n.map(|n| 3 * n);
    let mut dir = r.fixed_input::<T>(3);
    let mut out = r.output::<T>(n.unwrap_or(4));
    let mut grad = r.output::<T>(n3.unwrap_or(4));
    let name = if solid {
        "solid_gradient"
    } else {
        "eval_gradient"
    };
    let mut e = Expect::new(
        format!("{name}_{} lmax {lmax}", T::NAME),
        &[&dir, &out, &grad],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| out.dlen() < n || grad.dlen() < 3 * n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    let d = dir.initial().to_vec();
    if solid {
        e.value(!finite(&d), SPHARM_ERR_NON_FINITE);
        let max_exp = if core::mem::size_of::<T>() == 4 {
            128
        } else {
            1024
        };
        match solid_overflows(lmax, &f64s(&d), max_exp) {
            Some(over) => e.value(n.is_some() && over, SPHARM_ERR_OVERFLOW),
            None => e.also(SPHARM_ERR_OVERFLOW, "at the documented overflow boundary"),
        }
    } else if let Some(c) = dir_error(&d) {
        e.value(true, c);
    }
    let st = unsafe {
        if solid {
            T::c_solid_gradient(
                lmax,
                dir.cptr(),
                out.ptr(),
                out.dlen(),
                grad.ptr(),
                grad.dlen(),
            )
        } else {
            T::c_eval_gradient(
                lmax,
                dir.cptr(),
                out.ptr(),
                out.dlen(),
                grad.ptr(),
                grad.dlen(),
            )
        }
    };
    let (n, n3) = (n.unwrap_or(0), n3.unwrap_or(0));
    if !e.check(st, &[&dir], &[(&out, n), (&grad, n3)]) {
        return;
    }
    let (y, g) = (&out.data()[..n], &grad.data()[..n3]);
    let d = f64s(&d);
    if !solid {
        // Values: |Y_{l,m}| <= sqrt((2l+1)/(4 pi)) (addition theorem), always finite.
        for l in 0..=lmax as usize {
            for k in l * l..(l + 1) * (l + 1) {
                let b = band_norm(l) * T::SLACK + 1e-30;
                assert!(y[k].to_f64().abs() <= b, "{name}: Y[{k}] = {:?}", y[k]);
            }
        }
        // Gradients scale as 1/|dir|: finite for |dir| not tiny; never NaN.
        if norm(&d) >= 1e-20 {
            assert!(finite(g), "{name}: dir {d:?}: {g:?}");
        }
        assert!(
            !g.iter().any(|v| v.to_f64().is_nan()),
            "{name}: NaN gradient at {d:?}"
        );
    } else if moderate(dir.initial(), 1.0) {
        assert!(finite(y) && finite(g), "{name}: dir {d:?}: {y:?} {g:?}");
    }
    // (spharm_solid_gradient promises "never NaN" for any finite dir, but gives NaN at some
    // huge ones, e.g. (MAX, MAX, 0): known, see capi/src/ffi/tests/reconstruct.rs.)
}

fn l2_gradient<T: Reconstruct>(r: &mut Input) {
    let mut dir = r.fixed_input::<T>(3);
    let mut out = r.fixed_output::<T>(9);
    let mut grad = r.fixed_output::<T>(27);
    let mut e = Expect::new(
        format!("eval_l2_gradient_{}", T::NAME),
        &[&dir, &out, &grad],
    );
    e.unchecked();
    let st = unsafe { T::c_eval_l2_gradient(dir.cptr(), out.ptr(), grad.ptr()) };
    if e.check(st, &[&dir], &[(&out, 9), (&grad, 27)]) && moderate(dir.initial(), 1e3) {
        assert!(
            finite(out.data()) && finite(grad.data()),
            "eval_l2_gradient"
        );
    }
}

/// `sum_k c_k Y_k(n)` by the Rust API's basis, in f64.
fn eval_at(lmax: u32, c: &[f64], n: [f64; 3]) -> f64 {
    let k = (lmax as usize + 1).pow(2);
    let mut y = vec![0.0; k];
    spharm::eval(lmax as usize, n, &mut y).unwrap();
    y.iter().zip(c).map(|(a, b)| a * b).sum()
}

/// `sum_l ||c_l|| sqrt((2l+1)/(4 pi))`, a bound on `|f|` over the sphere.
fn sup_bound(lmax: u32, c: &[f64]) -> f64 {
    (0..=lmax as usize)
        .map(|l| norm(&c[l * l..(l + 1) * (l + 1)]) * band_norm(l))
        .sum()
}

fn extremum<T: Reconstruct>(r: &mut Input, max: bool) {
    let lmax = r.lmax(4, SEARCH_SPECIALS);
    let n = count(lmax);
    let mut coeffs = r.input::<T>(n.unwrap_or(4));
    let mut value = r.fixed_output::<T>(1);
    let mut dir = r.fixed_output::<T>(3);
    let name = if max { "maximum" } else { "minimum" };
    let mut e = Expect::new(
        format!("{name}_{} lmax {lmax}", T::NAME),
        &[&coeffs, &value, &dir],
    );
    e.length(lmax > 64, SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| coeffs.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if let Some(n) = n.filter(|&n| n <= coeffs.len) {
        e.value(!finite(&coeffs.initial()[..n]), SPHARM_ERR_NON_FINITE);
    }
    let st = unsafe {
        if max {
            T::c_maximum(lmax, coeffs.cptr(), coeffs.dlen(), value.ptr(), dir.ptr())
        } else {
            T::c_minimum(lmax, coeffs.cptr(), coeffs.dlen(), value.ptr(), dir.ptr())
        }
    };
    let k = n.unwrap_or(0);
    if !e.check(st, &[&coeffs], &[(&value, 1), (&dir, 3)]) || !moderate(&coeffs.data()[..k], 1e6) {
        return;
    }
    let c = f64s(&coeffs.data()[..k]);
    let v = value.data()[0].to_f64();
    let d = f64s(dir.data());
    assert!(v.is_finite() && is_unit(dir.data()), "{name}: {v} at {d:?}");
    let scale = sup_bound(lmax, &c) + tiny::<T>();
    let tol = 64.0 * (T::SLACK - 1.0) * scale + tiny::<T>();
    assert!(
        v.abs() <= scale * T::SLACK + tiny::<T>(),
        "{name}: {v} beyond the bound {scale}"
    );
    // The value is f at the direction returned.
    let at = eval_at(lmax, &c, [d[0], d[1], d[2]]);
    assert!(
        (at - v).abs() <= tol,
        "{name}: {v} but f(dir) = {at}, c {c:?}"
    );
    // Exact for lmax <= 2: no direction is beyond it.
    if lmax <= 2 {
        for i in 0..8 {
            let p = [
                r.moderate::<f64>(),
                r.moderate::<f64>(),
                r.moderate::<f64>() + 0.01 * i as f64,
            ];
            let Ok(p) = spharm::basis::normalize(p) else {
                continue;
            };
            let f = eval_at(lmax, &c, p);
            let beyond = if max { f - v } else { v - f };
            assert!(beyond <= tol, "{name}: f({p:?}) = {f} beyond {v}, c {c:?}");
        }
    }
}

fn window<T: Reconstruct>(r: &mut Input) {
    // Mostly the exact path (lmax <= 2); a search costs some 70 extremum searches.
    let lmax = match r.u8() {
        0..=199 => r.u8() as u32 % 3,
        200..=239 => 3 + r.u8() as u32 % 2,
        _ => SEARCH_SPECIALS[r.u8() as usize % SEARCH_SPECIALS.len()],
    };
    let n = count(lmax);
    let mut coeffs = r.input::<T>(n.unwrap_or(4));
    let floor: T = if r.bool() { r.real() } else { r.moderate() };
    let mut w = r.output::<T>(lmax as usize + 1);
    let mut delta = r.fixed_output::<T>(1);
    let mut e = Expect::new(
        format!(
            "non_negative_window_{} lmax {lmax} floor {floor:?}",
            T::NAME
        ),
        &[&coeffs, &w, &delta],
    );
    e.length(lmax > 64, SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| coeffs.dlen() < n) || w.dlen() < lmax as usize + 1,
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    let k = n.unwrap_or(0).min(coeffs.len);
    let c = f64s(&coeffs.initial()[..k]);
    let nonfinite = !finite(&coeffs.initial()[..k]) || !floor.is_finite();
    e.value(nonfinite, SPHARM_ERR_NON_FINITE);
    let mean = c.first().copied().unwrap_or(0.0) * Y00;
    let fl = floor.to_f64();
    if !nonfinite {
        if mean <= fl {
            e.value(true, SPHARM_ERR_DOMAIN);
            e.also(SPHARM_OK, "no dip below a floor at the mean");
        } else if mean - fl <= 1e-6 * (mean.abs() + sup_bound(lmax.min(64), &c_pad(&c, lmax))) {
            e.also(SPHARM_ERR_DOMAIN, "a floor within rounding of the mean");
        }
    }
    let st = unsafe {
        T::c_non_negative_window(
            lmax,
            coeffs.cptr(),
            coeffs.dlen(),
            floor,
            w.ptr(),
            w.dlen(),
            delta.ptr(),
        )
    };
    let m = lmax as usize + 1;
    if !e.check(st, &[&coeffs], &[(&w, m), (&delta, 1)]) {
        return;
    }
    let ws = f64s(&w.data()[..m]);
    let dl = delta.data()[0].to_f64();
    assert!(
        dl.is_finite() && dl >= 0.0,
        "non_negative_window: delta {dl}"
    );
    assert!(
        ws[0] == 1.0 && ws.iter().all(|x| (0.0..=1.0).contains(x)),
        "window {ws:?}"
    );
    // Windowed, the function is not below the floor (exactly known for lmax <= 2).
    if lmax <= 2 && moderate(coeffs.initial(), 1e6) && fl.abs() <= 1e6 {
        let mut cw = c.clone();
        for l in 0..m {
            for x in &mut cw[l * l..(l + 1) * (l + 1)] {
                *x *= ws[l];
            }
        }
        let low = spharm::reconstruct::minimum(lmax as usize, &cw)
            .unwrap()
            .value;
        let tol = 1e3 * (T::SLACK - 1.0) * (sup_bound(lmax, &c) + fl.abs()) + tiny::<T>();
        assert!(
            low >= fl - tol,
            "windowed minimum {low} below the floor {fl}, c {c:?}"
        );
    }
}

/// `c` padded with zeros to `(lmax+1)^2` (bounded by lmax 64).
fn c_pad(c: &[f64], lmax: u32) -> Vec<f64> {
    let k = (lmax.min(64) as usize + 1).pow(2);
    let mut v = c.to_vec();
    v.resize(k.max(v.len()), 0.0);
    v
}

fn geomerics<T: Reconstruct>(r: &mut Input, radiance: bool) {
    let mut l1 = r.fixed_input::<T>(4);
    let mut dir = r.fixed_input::<T>(3);
    let mut out = r.fixed_output::<T>(1);
    let name = if radiance {
        "geomerics_radiance"
    } else {
        "geomerics_irradiance"
    };
    let mut e = Expect::new(format!("{name}_{}", T::NAME), &[&l1, &dir, &out]);
    e.value(!finite(l1.initial()), SPHARM_ERR_NON_FINITE);
    if let Some(c) = dir_error(dir.initial()) {
        e.value(true, c);
    }
    let st = unsafe {
        if radiance {
            T::c_geomerics_radiance(l1.cptr(), dir.cptr(), out.ptr())
        } else {
            T::c_geomerics_irradiance(l1.cptr(), dir.cptr(), out.ptr())
        }
    };
    if !e.check(st, &[&l1, &dir], &[(&out, 1)]) {
        return;
    }
    // Never negative, and at most 4 R0 (the curve's peak, a = 0, p = 3).
    let v = out.data()[0].to_f64();
    let r0 = Y00 * l1.initial()[0].to_f64() * if radiance { 1.0 } else { core::f64::consts::PI };
    assert!(v >= 0.0, "{name}: {v}, l1 {:?}", l1.initial());
    assert!(
        v <= 4.0 * r0.max(0.0) * T::SLACK + tiny::<T>(),
        "{name}: {v} above 4 R0 = {}",
        4.0 * r0
    );
}

fn zh3_fit<T: Reconstruct>(r: &mut Input) {
    let mut light = r.fixed_input::<T>(9);
    let mut l1 = r.fixed_output::<T>(4);
    let mut zonal = r.fixed_output::<T>(1);
    let mut axis = r.fixed_output::<T>(3);
    let mut e = Expect::new(
        format!("zh3_fit_{}", T::NAME),
        &[&light, &l1, &zonal, &axis],
    );
    e.value(!finite(light.initial()), SPHARM_ERR_NON_FINITE);
    let st = unsafe { T::c_zh3_fit(light.cptr(), l1.ptr(), zonal.ptr(), axis.ptr()) };
    if !e.check(st, &[&light], &[(&l1, 4), (&zonal, 1), (&axis, 3)]) {
        return;
    }
    let c = light.initial();
    assert!(
        l1.data().iter().zip(c).all(|(a, b)| a.bits() == b.bits()),
        "zh3_fit: l1"
    );
    assert!(is_unit(axis.data()), "zh3_fit: axis {:?}", axis.data());
    // |zonal| <= ||band 2|| (the projection onto a unit vector of band 2).
    let b2 = norm(&f64s(&c[4..9]));
    let z = zonal.data()[0].to_f64();
    if moderate(c, 1e30) {
        assert!(
            z.abs() <= b2 * T::SLACK + tiny::<T>(),
            "zh3_fit: zonal {z}, band 2 {b2}"
        );
    }
}

fn zh3_fit_rgb<T: Reconstruct>(r: &mut Input) {
    let mut light = r.fixed_input::<T>(27);
    let mut weights = r.fixed_input::<T>(3);
    let mut l1 = r.fixed_output::<T>(12);
    let mut zonal = r.fixed_output::<T>(3);
    let mut axis = r.fixed_output::<T>(3);
    let mut e = Expect::new(
        format!("zh3_fit_rgb_{}", T::NAME),
        &[&light, &weights, &l1, &zonal, &axis],
    );
    e.value(
        !finite(light.initial()) || !finite(weights.initial()),
        SPHARM_ERR_NON_FINITE,
    );
    let st = unsafe {
        T::c_zh3_fit_rgb(
            light.cptr(),
            weights.cptr(),
            l1.ptr(),
            zonal.ptr(),
            axis.ptr(),
        )
    };
    if !e.check(
        st,
        &[&light, &weights],
        &[(&l1, 12), (&zonal, 3), (&axis, 3)],
    ) {
        return;
    }
    let c = light.initial();
    assert!(is_unit(axis.data()), "zh3_fit_rgb: axis {:?}", axis.data());
    for ch in 0..3 {
        let src = &c[9 * ch..9 * ch + 4];
        let dst = &l1.data()[4 * ch..4 * ch + 4];
        assert!(
            src.iter().zip(dst).all(|(a, b)| a.bits() == b.bits()),
            "zh3_fit_rgb: l1 {ch}"
        );
        let b2 = norm(&f64s(&c[9 * ch + 4..9 * ch + 9]));
        let z = zonal.data()[ch].to_f64();
        if moderate(c, 1e30) {
            assert!(
                z.abs() <= b2 * T::SLACK + tiny::<T>(),
                "zh3_fit_rgb: zonal {z}, band 2 {b2}"
            );
        }
    }
}

fn zh3_eval<T: Reconstruct>(r: &mut Input, irradiance: bool) {
    let mut l1 = r.fixed_input::<T>(4);
    let zonal: T = if r.bool() { r.real() } else { r.moderate() };
    let mut axis = r.fixed_input::<T>(3);
    let mut dir = r.fixed_input::<T>(3);
    let mut out = r.fixed_output::<T>(1);
    let name = if irradiance {
        "zh3_irradiance"
    } else {
        "zh3_eval"
    };
    let mut e = Expect::new(
        format!("{name}_{} zonal {zonal:?}", T::NAME),
        &[&l1, &axis, &dir, &out],
    );
    e.value(
        !finite(l1.initial()) || !finite(axis.initial()) || !zonal.is_finite(),
        SPHARM_ERR_NON_FINITE,
    );
    if let Some(c) = dir_error(dir.initial()) {
        e.value(true, c);
    }
    let st = unsafe {
        if irradiance {
            T::c_zh3_irradiance(l1.cptr(), zonal, axis.cptr(), dir.cptr(), out.ptr())
        } else {
            T::c_zh3_eval(l1.cptr(), zonal, axis.cptr(), dir.cptr(), out.ptr())
        }
    };
    if !e.check(st, &[&l1, &axis, &dir], &[(&out, 1)]) {
        return;
    }
    if !(moderate(l1.initial(), 1e6)
        && moderate(axis.initial(), 2.0)
        && zonal.to_f64().abs() <= 1e6)
    {
        return;
    }
    // The formula of the header, at the normalized direction.
    let v = out.data()[0].to_f64();
    let Ok(n) = spharm::basis::normalize(f64s(dir.initial()).try_into().unwrap()) else {
        panic!("{name}: OK for a direction normalize refuses");
    };
    let c = f64s(l1.initial());
    let a = f64s(axis.initial());
    let t = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
    let band = [c[0] * Y00, Y1 * (c[1] * n[1] + c[2] * n[2] + c[3] * n[0])];
    let z = zonal.to_f64() * C20 * (3.0 * t * t - 1.0);
    let pi = core::f64::consts::PI;
    let want = if irradiance {
        pi * band[0] + 2.0 * pi / 3.0 * band[1] + 0.25 * pi * z
    } else {
        band[0] + band[1] + z
    };
    let scale =
        4.0 * (c.iter().map(|x| x.abs()).sum::<f64>() + zonal.to_f64().abs() * 12.0) + tiny::<T>();
    assert!(
        v.is_finite() && (v - want).abs() <= 16.0 * (T::SLACK - 1.0) * scale,
        "{name}: {v}, want {want}"
    );
}

fn dominant<T: Reconstruct>(r: &mut Input) {
    let lmax = r.lmax(8, LMAX_SPECIALS);
    let n = count(lmax);
    let mut light = r.input::<T>(n.map_or(4, |n| 3 * n));
    let mut weights = r.fixed_input::<T>(3);
    let mut dir = r.fixed_output::<T>(3);
    let mut rgb = r.fixed_output::<T>(3);
    let mut e = Expect::new(
        format!("dominant_light_{} lmax {lmax}", T::NAME),
        &[&light, &weights, &dir, &rgb],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| light.dlen() < 3 * n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    let k = n.unwrap_or(0);
    if lmax == 0 {
        // After the lengths, before the values.
        e.value(true, SPHARM_ERR_DOMAIN);
    } else if n.is_some() && 3 * k <= light.len {
        let c = &light.initial()[..3 * k];
        let w = weights.initial();
        if !finite(c) || !finite(w) {
            e.value(true, SPHARM_ERR_NON_FINITE);
        } else {
            // The weighted band 1, as the library sums it (f64, channel order).
            let mut v = [0.0f64; 3];
            for ch in 0..3 {
                let g = |i: usize| c[ch * k + i].to_f64();
                let wc = w[ch].to_f64();
                v[0] += wc * g(3);
                v[1] += wc * g(1);
                v[2] += wc * g(2);
            }
            if !v.iter().all(|x| x.is_finite()) {
                // Finite coefficients and weights whose weighted sum leaves the range.
                e.value(true, SPHARM_ERR_OVERFLOW);
            } else if let Some(code) = dir_error(&v) {
                e.value(true, code);
            }
        }
    }
    let st = unsafe {
        T::c_dominant_light(
            lmax,
            light.cptr(),
            light.dlen(),
            weights.cptr(),
            dir.ptr(),
            rgb.ptr(),
        )
    };
    if !e.check(st, &[&light, &weights], &[(&dir, 3), (&rgb, 3)]) {
        return;
    }
    assert!(is_unit(dir.data()), "dominant_light: dir {:?}", dir.data());
    if moderate(&light.initial()[..3 * k], 1e6) {
        assert!(finite(rgb.data()), "dominant_light: rgb {:?}", rgb.data());
    }
}

/// An absolute slack for results near the bottom of the type's range (rounding of
/// subnormal inputs and results).
fn tiny<T: F>() -> f64 {
    if T::NAME == "f64" { 1e-300 } else { 1e-37 }
}

/// spharm_solid_gradient's documented range: band lmax could overflow when
/// `lmax log2|d| + 2 log2(lmax + 1) + 4 >= MAX_EXP`. Within 1e-9 of the boundary either
/// answer is accepted (the library rounds its logarithms differently).
fn solid_overflows(lmax: u32, d: &[f64], max_exp: i32) -> Option<bool> {
    let big = d.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if lmax == 0 || big == 0.0 || !big.is_finite() {
        return Some(false);
    }
    let len = d.iter().map(|c| c / big).map(|v| v * v).sum::<f64>().sqrt();
    let log2_len = big.log2() + len.log2();
    if log2_len <= 0.0 {
        return Some(false);
    }
    let x = f64::from(lmax) * log2_len + 2.0 * (f64::from(lmax) + 1.0).log2() + 4.0
        - f64::from(max_exp);
    if x.abs() < 1e-9 * f64::from(max_exp) {
        None
    } else {
        Some(x >= 0.0)
    }
}
