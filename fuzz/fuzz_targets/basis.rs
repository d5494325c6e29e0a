//! Fuzzes the basis exports: spharm_eval, _eval_batch, _eval_l2, _eval_l2_batch,
//! _eval_l2_soa, _legendre, _legendre_norm, _complex, _lambert, _lambert_exit_radiance
//! (f32 and f64), spharm_status_str and spharm_version. The invariants are in common/mod.rs.
#![no_main]

mod common;

use common::*;
use libfuzzer_sys::fuzz_target;

const LMAX_SPECIALS: &[u32] = &[65535, 65536, 1 << 20, u32::MAX, 4096, 1 << 31];
const HUGE_COUNTS: &[usize] = &[usize::MAX, usize::MAX / 2, usize::MAX / 3 + 1, 1 << 62];

fuzz_target!(|data: &[u8]| {
    let mut r = Input::new(data);
    let op = r.u8();
    if r.bool() {
        run::<f64>(op, &mut r)
    } else {
        run::<f32>(op, &mut r)
    }
});

fn run<T: F>(op: u8, r: &mut Input) {
    match op % 11 {
        0 => eval::<T>(r),
        1 => eval_batch::<T>(r),
        2 => eval_l2::<T>(r),
        3 => eval_l2_batch::<T>(r),
        4 => eval_l2_soa::<T>(r),
        5 => legendre::<T>(r, false),
        6 => legendre::<T>(r, true),
        7 => complex::<T>(r),
        8 => lambert::<T>(r),
        9 => exit_radiance::<T>(r),
        _ => status_str(r),
    }
}

/// Every value of every band finite and within the band norm (Unsold's bound).
fn check_basis<T: F>(y: &[T], lmax: usize, what: &str) {
    for l in 0..=lmax {
        for &v in &y[l * l..(l + 1) * (l + 1)] {
            let v = v.to_f64();
            assert!(
                v.is_finite() && v.abs() <= band_norm(l) * T::SLACK,
                "{what}: Y_{l} = {v} beyond the band norm {}",
                band_norm(l)
            );
        }
    }
}

fn eval<T: F>(r: &mut Input) {
    let lmax = r.lmax(64, LMAX_SPECIALS);
    let n = count(lmax);
    let mut dir = r.fixed_input::<T>(3);
    let mut out = r.output::<T>(n.unwrap_or(4));
    let mut e = Expect::new(format!("eval_{} lmax {lmax}", T::NAME), &[&dir, &out]);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| out.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if let Some(c) = dir_error(dir.initial()) {
        e.value(true, c);
    }
    let st = unsafe { T::c_eval(lmax, dir.cptr(), out.ptr(), out.dlen()) };
    let n = n.unwrap_or(0);
    if e.check(st, &[&dir], &[(&out, n)]) {
        check_basis(&out.data()[..n], lmax as usize, "eval");
    }
}

fn eval_batch<T: F>(r: &mut Input) {
    let lmax = r.lmax(24, LMAX_SPECIALS);
    let count_dirs = r.count(6, HUGE_COUNTS);
    let n = count(lmax);
    let mut dirs = r.derived::<T>(count_dirs, 3, false);
    let needed = n.and_then(|n| n.checked_mul(count_dirs));
    let mut out = r.output::<T>(needed.unwrap_or(4));
    let mut e = Expect::new(
        format!("eval_batch_{} lmax {lmax} count {count_dirs}", T::NAME),
        &[&dirs, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(n.is_some() && needed.is_none(), SPHARM_ERR_BAD_LENGTH);
    e.length(
        needed.is_some_and(|k| out.dlen() < k),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if let Some(c) = dirs.initial().chunks_exact(3).find_map(dir_error) {
        e.value(true, c);
    }
    let st = unsafe { T::c_eval_batch(lmax, dirs.cptr(), count_dirs, out.ptr(), out.dlen()) };
    let needed = needed.unwrap_or(0);
    if e.check(st, &[&dirs], &[(&out, needed)]) {
        let n = n.unwrap_or(1).max(1);
        for row in out.data()[..needed].chunks_exact(n) {
            check_basis(row, lmax as usize, "eval_batch");
        }
    }
}

fn eval_l2<T: F>(r: &mut Input) {
    let mut dir = r.fixed_input::<T>(3);
    let mut out = r.fixed_output::<T>(9);
    let mut e = Expect::new(format!("eval_l2_{}", T::NAME), &[&dir, &out]);
    e.unchecked();
    let st = unsafe { T::c_eval_l2(dir.cptr(), out.ptr()) };
    if e.check(st, &[&dir], &[(&out, 9)]) && moderate(dir.data(), 1e6) {
        assert!(
            finite(out.data()),
            "eval_l2: {:?} at {:?}",
            out.data(),
            dir.data()
        );
    }
}

fn eval_l2_batch<T: F>(r: &mut Input) {
    let count_dirs = r.count(8, HUGE_COUNTS);
    let mut dirs = r.derived::<T>(count_dirs, 3, false);
    let needed = count_dirs.checked_mul(9);
    let mut out = r.output::<T>(needed.unwrap_or(4));
    let mut e = Expect::new(
        format!("eval_l2_batch_{} count {count_dirs}", T::NAME),
        &[&dirs, &out],
    );
    e.length(needed.is_none(), SPHARM_ERR_BAD_LENGTH);
    e.length(
        needed.is_some_and(|k| out.dlen() < k),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.unchecked();
    let st = unsafe { T::c_eval_l2_batch(dirs.cptr(), count_dirs, out.ptr(), out.dlen()) };
    let needed = needed.unwrap_or(0);
    if e.check(st, &[&dirs], &[(&out, needed)]) && moderate(dirs.data(), 1e6) {
        assert!(finite(&out.data()[..needed]));
    }
}

fn eval_l2_soa<T: F>(r: &mut Input) {
    let count_dirs = r.count(8, HUGE_COUNTS);
    let mut x = r.derived::<T>(count_dirs, 1, false);
    let mut y = r.derived::<T>(count_dirs, 1, false);
    let mut z = r.derived::<T>(count_dirs, 1, false);
    let needed = count_dirs.checked_mul(9);
    let mut out = r.output::<T>(needed.unwrap_or(4));
    let mut e = Expect::new(
        format!("eval_l2_soa_{} count {count_dirs}", T::NAME),
        &[&x, &y, &z, &out],
    );
    e.length(needed.is_none(), SPHARM_ERR_BAD_LENGTH);
    e.length(
        needed.is_some_and(|k| out.dlen() < k),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.unchecked();
    let st = unsafe {
        T::c_eval_l2_soa(
            x.cptr(),
            y.cptr(),
            z.cptr(),
            count_dirs,
            out.ptr(),
            out.dlen(),
        )
    };
    let needed = needed.unwrap_or(0);
    e.check(st, &[&x, &y, &z], &[(&out, needed)]);
}

fn legendre<T: F>(r: &mut Input, normalized: bool) {
    let l = r.lmax(300, LMAX_SPECIALS);
    let m = match r.u8() % 8 {
        0 => r.u32() as i32,
        1 => l as i32,
        2 => (l as i32).wrapping_neg(),
        _ => (r.u16() as i32 % (2 * l.min(300) as i32 + 3)) - l.min(300) as i32 - 1,
    };
    let x: T = match r.u8() % 4 {
        0 => r.real(),
        _ => r.moderate(),
    };
    let mut out = r.fixed_output::<T>(1);
    let name = if normalized {
        "legendre_norm"
    } else {
        "legendre"
    };
    let mut e = Expect::new(format!("{name}_{} l {l} m {m} x {x:?}", T::NAME), &[&out]);
    // Value errors: band limit, order, NaN or infinite x, |x| > 1 (in whatever order).
    e.value(l as usize > 65535, SPHARM_ERR_LMAX_TOO_LARGE);
    e.value(m.unsigned_abs() > l, SPHARM_ERR_BAD_ORDER);
    e.value(!x.is_finite(), SPHARM_ERR_NON_FINITE);
    e.value(x.is_finite() && x.abs() > T::ONE, SPHARM_ERR_DOMAIN);
    if !normalized {
        // P_l^m beyond the type's range: only when nothing else is wrong.
        e.also(SPHARM_ERR_OVERFLOW, "P_l^m overflows");
    }
    let st = unsafe {
        if normalized {
            T::c_legendre_norm(l, m, x, out.ptr())
        } else {
            T::c_legendre(l, m, x, out.ptr())
        }
    };
    if e.check(st, &[], &[(&out, 1)]) {
        let v = out.data()[0].to_f64();
        assert!(v.is_finite(), "{name}({l}, {m}, {x:?}) = {v}");
        if normalized {
            let bound = (l as f64 + 0.5).sqrt() * T::SLACK;
            assert!(
                v.abs() <= bound,
                "N_{l}^{m}({x:?}) = {v} beyond sqrt(l + 1/2)"
            );
        }
    }
}

fn complex<T: F>(r: &mut Input) {
    let l = r.lmax(300, LMAX_SPECIALS);
    let m = match r.u8() % 4 {
        0 => r.u32() as i32,
        _ => (r.u16() as i32 % (2 * l.min(300) as i32 + 3)) - l.min(300) as i32 - 1,
    };
    let theta: T = match r.u8() % 3 {
        0 => r.real(),
        _ => T::from_f64((r.u16() as f64 / 65535.0) * core::f64::consts::PI),
    };
    let phi: T = r.real();
    let mut re = r.fixed_output::<T>(1);
    let mut im = r.fixed_output::<T>(1);
    let mut e = Expect::new(
        format!("complex_{} l {l} m {m} {theta:?} {phi:?}", T::NAME),
        &[&re, &im],
    );
    e.value(l as usize > 65535, SPHARM_ERR_LMAX_TOO_LARGE);
    e.value(m.unsigned_abs() > l, SPHARM_ERR_BAD_ORDER);
    e.value(
        !theta.is_finite() || !phi.is_finite(),
        SPHARM_ERR_NON_FINITE,
    );
    e.value(
        theta.is_finite() && !(theta >= T::ZERO && theta <= T::PI),
        SPHARM_ERR_DOMAIN,
    );
    e.value(
        phi.is_finite() && phi.to_f64().abs() > spharm::ANGLE_MAX,
        SPHARM_ERR_DOMAIN,
    );
    let st = unsafe { T::c_complex(l, m, theta, phi, re.ptr(), im.ptr()) };
    if e.check(st, &[], &[(&re, 1), (&im, 1)]) {
        let (a, b) = (re.data()[0].to_f64(), im.data()[0].to_f64());
        assert!(
            a.is_finite() && b.is_finite(),
            "Y_{l}^{m}({theta:?}, {phi:?}) = {a} + {b} i"
        );
        assert!(
            a.hypot(b) <= band_norm(l as usize) * T::SLACK,
            "|Y_{l}^{m}| beyond the band norm"
        );
    }
}

fn lambert<T: F>(r: &mut Input) {
    let l = r.lmax(255, LMAX_SPECIALS);
    let mut out = r.fixed_output::<T>(1);
    let mut e = Expect::new(format!("lambert_{} l {l}", T::NAME), &[&out]);
    e.value(l as usize > 65535, SPHARM_ERR_LMAX_TOO_LARGE);
    let st = unsafe { T::c_lambert(l, out.ptr()) };
    if e.check(st, &[], &[(&out, 1)]) {
        let v = out.data()[0].to_f64();
        assert!(
            v.is_finite() && v.abs() <= core::f64::consts::PI * T::SLACK,
            "A_{l} = {v}"
        );
    }
}

fn exit_radiance<T: F>(r: &mut Input) {
    let (albedo, e_in): (T, T) = (r.real(), r.real());
    let mut out = r.fixed_output::<T>(1);
    let mut e = Expect::new(
        format!("exit_radiance_{} {albedo:?} {e_in:?}", T::NAME),
        &[&out],
    );
    e.value(
        !albedo.is_finite() || !e_in.is_finite(),
        SPHARM_ERR_NON_FINITE,
    );
    let st = unsafe { T::c_lambert_exit_radiance(albedo, e_in, out.ptr()) };
    if e.check(st, &[], &[(&out, 1)]) && moderate(&[albedo, e_in], 1e6) {
        assert!(out.data()[0].is_finite());
    }
}

fn status_str(r: &mut Input) {
    let code = match r.u8() % 4 {
        0 => r.u32() as i32,
        _ => -(r.u8() as i32 % 20) + 2,
    };
    let name = status_name(code);
    assert!(
        !name.is_empty() && name.len() < 64,
        "status_str({code}) = {name:?}"
    );
    let known = (-15..=0).contains(&code);
    assert_eq!(
        name == "unknown status",
        !known,
        "status_str({code}) = {name:?}"
    );
    // The version string: static, and the header's numbers.
    let v = spharm_version();
    assert!(!v.is_null() && v == spharm_version());
    // SAFETY: a static NUL-terminated string.
    let v = unsafe { core::ffi::CStr::from_ptr(v) }.to_str().unwrap();
    let want = format!("{SPHARM_VERSION_MAJOR}.{SPHARM_VERSION_MINOR}.{SPHARM_VERSION_PATCH}");
    assert_eq!(v, want);
}
