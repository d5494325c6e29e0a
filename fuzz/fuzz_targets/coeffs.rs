//! Fuzzes the coefficient-vector exports: spharm_dot, _add, _scale, _lerp, _rotate (with
//! rotations, near-rotations, reflections and arbitrary matrices), _rotate_z and the twelve
//! convention conversions (_to_/_from_ condon_shortley, four_pi, schmidt, unnormalized,
//! sn3d, n3d), the products spharm_multiply, _multiply_l2 and _multiply_matrix, f32 and
//! f64.
#![no_main]

mod common;

use common::*;
use libfuzzer_sys::fuzz_target;

const LMAX_SPECIALS: &[u32] = &[65535, 65536, 1 << 20, u32::MAX, 4096];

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
    // The products take the top of the selector byte, so the committed corpus keeps its
    // meaning below it.
    if op >= 240 {
        match op % 3 {
            0 => multiply::<T>(r),
            1 => multiply_l2::<T>(r),
            _ => multiply_matrix::<T>(r),
        }
        return;
    }
    match op % 7 {
        0 => dot::<T>(r),
        1 => add_or_lerp::<T>(r, false),
        2 => add_or_lerp::<T>(r, true),
        3 => scale::<T>(r),
        4 => rotate::<T>(r),
        5 => rotate_z::<T>(r),
        _ => convert::<T>(r),
    }
}

fn dot<T: F>(r: &mut Input) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let mut a = r.input::<T>(n.unwrap_or(4));
    let mut b = r.input::<T>(n.unwrap_or(4));
    let mut out = r.fixed_output::<T>(1);
    let mut e = Expect::new(format!("dot_{} lmax {lmax}", T::NAME), &[&a, &b, &out]);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| a.dlen() < n || b.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    let st = unsafe { T::c_dot(lmax, a.cptr(), a.dlen(), b.cptr(), b.dlen(), out.ptr()) };
    if e.check(st, &[&a, &b], &[(&out, 1)]) {
        let n = n.unwrap();
        if moderate(&a.data()[..n], 1e6) && moderate(&b.data()[..n], 1e6) {
            assert!(out.data()[0].is_finite());
        }
    }
}

fn add_or_lerp<T: F>(r: &mut Input, lerp: bool) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let mut a = r.inout::<T>(n.unwrap_or(4));
    let mut b = r.input::<T>(n.unwrap_or(4));
    let t: T = r.real();
    let name = if lerp { "lerp" } else { "add" };
    let mut e = Expect::new(format!("{name}_{} lmax {lmax}", T::NAME), &[&a, &b])
        .scalars(if lerp { core::slice::from_ref(&t) } else { &[] });
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(n.is_some_and(|n| a.dlen() < n), SPHARM_ERR_BUFFER_TOO_SMALL);
    e.length(n.is_some_and(|n| b.dlen() < n), SPHARM_ERR_BUFFER_TOO_SMALL);
    if lerp {
        e.value(!t.is_finite(), SPHARM_ERR_NON_FINITE);
    }
    let st = unsafe {
        if lerp {
            T::c_lerp(lmax, a.ptr(), a.dlen(), b.cptr(), b.dlen(), t)
        } else {
            T::c_add(lmax, a.ptr(), a.dlen(), b.cptr(), b.dlen())
        }
    };
    let n = n.unwrap_or(0);
    if e.check(st, &[&b], &[(&a, n)])
        && moderate(&a.initial()[..n], 1e6)
        && moderate(&b.data()[..n], 1e6)
        && moderate(&[t], 1e6)
    {
        assert!(finite(&a.data()[..n]), "{name}: {:?}", &a.data()[..n]);
    }
    // a and b overlapping in any way: element-wise, so always the bits of separate buffers
    // (the "output" of the model is a, its "input" b).
    if n > 0 && n <= 2048 && r.u8() % 4 == 0 {
        let shift = r.u32() as isize % n as isize * if r.bool() { 1 } else { -1 };
        let fill: Vec<T> = (0..n + shift.unsigned_abs()).map(|_| r.real()).collect();
        overlapping(
            &format!("{name}_{} lmax {lmax}", T::NAME),
            &fill,
            n,
            shift,
            false,
            |b, a| unsafe {
                if lerp {
                    T::c_lerp(lmax, a, n, b, n, t)
                } else {
                    T::c_add(lmax, a, n, b, n)
                }
            },
        );
    }
}

fn scale<T: F>(r: &mut Input) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let mut a = r.inout::<T>(n.unwrap_or(4));
    let s: T = r.real();
    let mut e = Expect::new(format!("scale_{} lmax {lmax} {s:?}", T::NAME), &[&a]);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(n.is_some_and(|n| a.dlen() < n), SPHARM_ERR_BUFFER_TOO_SMALL);
    e.value(!s.is_finite(), SPHARM_ERR_NON_FINITE);
    // A finite coefficient times a large s may leave the range whatever the others hold.
    if n.is_some_and(|n| {
        a.initial()
            .iter()
            .take(n)
            .any(|c| c.is_finite() && !(*c * s).is_finite())
    }) {
        e.also(
            SPHARM_ERR_OVERFLOW,
            "a finite coefficient times s overflows",
        );
    }
    let st = unsafe { T::c_scale(lmax, a.ptr(), a.dlen(), s) };
    let n = n.unwrap_or(0);
    e.check(st, &[], &[(&a, n)]);
}

/// Whether `m` passes the documented rotation check: finite, R R^T = I within 1e-12
/// (f64) or 1e-5 (f32) per entry, det R > 0. None where the test is too close to call.
fn is_rotation<T: F>(m: &[T]) -> Option<bool> {
    if !finite(m) {
        return Some(false);
    }
    let m: Vec<f64> = m.iter().map(|v| v.to_f64()).collect();
    let tol = if T::NAME == "f64" { 1e-12 } else { 1e-5 };
    let mut worst: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let d: f64 = (0..3).map(|k| m[3 * i + k] * m[3 * j + k]).sum();
            worst = worst.max((d - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    let det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
        + m[2] * (m[3] * m[7] - m[4] * m[6]);
    if !worst.is_finite() || (worst - tol).abs() < 0.25 * tol {
        return None;
    }
    Some(worst <= tol && det > 0.0)
}

fn rotate<T: F>(r: &mut Input) {
    let lmax = r.lmax(24, LMAX_SPECIALS);
    let n = count(lmax);
    let mut rot = r.matrix::<T>();
    // One length for both buffers (the export takes one).
    let mut input = r.input::<T>(n.unwrap_or(4));
    let mut out = Buf::new(r_kind(r), vec![T::SENTINEL; input.len], input.declared);
    let mut e = Expect::new(
        format!("rotate_{} lmax {lmax}", T::NAME),
        &[&rot, &input, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| input.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if let Some(n) = n.filter(|&n| n <= input.len) {
        e.value(!finite(&input.initial()[..n]), SPHARM_ERR_NON_FINITE);
    }
    let verdict = is_rotation(rot.initial());
    e.value(!finite(rot.initial()), SPHARM_ERR_NON_FINITE);
    match verdict {
        Some(false) if finite(rot.initial()) => e.value(true, SPHARM_ERR_NOT_ROTATION),
        None => e.also(SPHARM_ERR_NOT_ROTATION, "at the edge of the tolerance"),
        _ => {}
    }
    let st = unsafe { T::c_rotate(lmax, rot.cptr(), input.cptr(), out.ptr(), input.dlen()) };
    let n = n.unwrap_or(0);
    if e.check(st, &[&rot, &input], &[(&out, n)]) && moderate(&input.data()[..n], 1e6) {
        let b = out.data();
        assert!(finite(&b[..n]), "rotate: {:?}", &b[..n]);
        // Band energies are preserved (to the rotation check's tolerance and rounding).
        let a = input.data();
        let tol = if T::NAME == "f64" { 1e-9 } else { 2e-3 };
        for l in 0..=lmax as usize {
            let energy = |v: &[T]| {
                v[l * l..(l + 1) * (l + 1)]
                    .iter()
                    .map(|x| x.to_f64().powi(2))
                    .sum::<f64>()
            };
            let (ea, eb) = (energy(a), energy(b));
            assert!(
                (ea - eb).abs() <= tol * ea + 1e-60,
                "rotate: band {l} energy {ea:e} -> {eb:e}, matrix {:?}",
                rot.data()
            );
        }
    }
    // In place or overlapping: through a stack copy up to 256 coefficients, refused above.
    if n > 0 && n <= 2048 && r.u8() % 4 == 0 {
        let shift = r.u32() as isize % n as isize * if r.bool() { 1 } else { -1 };
        let fill: Vec<T> = (0..n + shift.unsigned_abs()).map(|_| r.real()).collect();
        let rot = rot.data().to_vec();
        overlapping(
            &format!("rotate_{} lmax {lmax}", T::NAME),
            &fill,
            n,
            shift,
            n > 256,
            |i, o| unsafe { T::c_rotate(lmax, rot.as_ptr(), i, o, n) },
        );
    }
}

fn r_kind(r: &mut Input) -> Kind {
    match r.u8() % 16 {
        0 => Kind::Null,
        1 => Kind::Misaligned,
        _ => Kind::Valid,
    }
}

fn rotate_z<T: F>(r: &mut Input) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let angle: T = r.real();
    let mut input = r.input::<T>(n.unwrap_or(4));
    let mut out = Buf::new(r_kind(r), vec![T::SENTINEL; input.len], input.declared);
    let mut e = Expect::new(
        format!("rotate_z_{} lmax {lmax} {angle:?}", T::NAME),
        &[&input, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| input.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.value(!angle.is_finite(), SPHARM_ERR_NON_FINITE);
    e.value(
        angle.is_finite() && angle.to_f64().abs() > spharm::ANGLE_MAX,
        SPHARM_ERR_DOMAIN,
    );
    if let Some(n) = n.filter(|&n| n <= input.len) {
        e.value(!finite(&input.initial()[..n]), SPHARM_ERR_NON_FINITE);
    }
    let st = unsafe { T::c_rotate_z(lmax, angle, input.cptr(), out.ptr(), input.dlen()) };
    let n = n.unwrap_or(0);
    if e.check(st, &[&input], &[(&out, n)]) && moderate(&input.data()[..n], 1e6) {
        assert!(finite(&out.data()[..n]), "rotate_z: {:?}", &out.data()[..n]);
    }
    if n > 0 && n <= 2048 && r.u8() % 4 == 0 {
        let shift = r.u32() as isize % n as isize * if r.bool() { 1 } else { -1 };
        let fill: Vec<T> = (0..n + shift.unsigned_abs()).map(|_| r.real()).collect();
        overlapping(
            &format!("rotate_z_{} lmax {lmax}", T::NAME),
            &fill,
            n,
            shift,
            false,
            |i, o| unsafe { T::c_rotate_z(lmax, angle, i, o, n) },
        );
    }
}

fn convert<T: F>(r: &mut Input) {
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
    let (name, f) = all[r.u8() as usize % 12];
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let mut c = r.inout::<T>(n.unwrap_or(4));
    let mut e = Expect::new(format!("{name}_{} lmax {lmax}", T::NAME), &[&c]);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(n.is_some_and(|n| c.dlen() < n), SPHARM_ERR_BUFFER_TOO_SMALL);
    if let Some(n) = n.filter(|&n| n <= c.len) {
        let v = &c.initial()[..n];
        e.value(!finite(v), SPHARM_ERR_NON_FINITE);
        // A finite result that does not fit: for large coefficients, and for the
        // unnormalized basis, whose factors reach 1e-38 by l = 29 (their inverses overflow
        // f32 from there, f64 from l = 151).
        if finite(v) && (!moderate(v, 1e30) || name.ends_with("unnormalized")) {
            e.value(true, SPHARM_ERR_OVERFLOW);
            e.also(SPHARM_OK, "large coefficients that still fit");
        }
    }
    let st = unsafe { f(lmax, c.ptr(), c.dlen()) };
    let n = n.unwrap_or(0);
    if e.check(st, &[], &[(&c, n)]) {
        assert!(finite(&c.data()[..n]), "{name}: {:?}", &c.data()[..n]);
    }
}

/// Input band limits up to 34 (the limit is 32); output band limits small, plus specials.
fn multiply<T: F>(r: &mut Input) {
    let la = r.lmax(34, &[33, 1 << 20, u32::MAX]);
    let lb = r.lmax(34, &[33, 1 << 20, u32::MAX]);
    let lc = r.lmax(12, LMAX_SPECIALS);
    let (na, nb, nc) = (count(la), count(lb), count(lc));
    let mut a = r.input::<T>(na.unwrap_or(4).min(1300));
    let mut b = r.input::<T>(nb.unwrap_or(4).min(1300));
    let mut out = r.output::<T>(nc.unwrap_or(4).min(1300));
    let mut e = Expect::new(
        format!("multiply_{} {la} x {lb} -> {lc}", T::NAME),
        &[&a, &b, &out],
    );
    let too_large = la > 32 || lb > 32 || nc.is_none();
    e.length(too_large, SPHARM_ERR_LMAX_TOO_LARGE);
    if let (false, Some(na), Some(nb), Some(nc)) = (too_large, na, nb, nc) {
        e.length(
            a.dlen() < na || b.dlen() < nb || out.dlen() < nc,
            SPHARM_ERR_BUFFER_TOO_SMALL,
        );
        e.value(
            a.data().len() >= na
                && b.data().len() >= nb
                && !(finite(&a.data()[..na]) && finite(&b.data()[..nb])),
            SPHARM_ERR_NON_FINITE,
        );
    }
    let st = unsafe {
        T::c_multiply(
            la,
            a.cptr(),
            a.dlen(),
            lb,
            b.cptr(),
            b.dlen(),
            lc,
            out.ptr(),
            out.dlen(),
        )
    };
    let written = nc.unwrap_or(0);
    if e.check(st, &[&a, &b], &[(&out, written)]) {
        let (na, nb) = (na.unwrap(), nb.unwrap());
        if moderate(&a.data()[..na], 1e6) && moderate(&b.data()[..nb], 1e6) {
            assert!(
                finite(&out.data()[..written]),
                "multiply: {:?}",
                &out.data()[..written]
            );
        }
    }
}

fn multiply_l2<T: F>(r: &mut Input) {
    let mut a = r.input::<T>(9);
    let mut b = r.input::<T>(9);
    let mut out = r.output::<T>(9);
    let mut e = Expect::new(format!("multiply_l2_{}", T::NAME), &[&a, &b, &out]);
    e.length(
        a.dlen() < 9 || b.dlen() < 9 || out.dlen() < 9,
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.value(
        a.data().len() >= 9
            && b.data().len() >= 9
            && !(finite(&a.data()[..9]) && finite(&b.data()[..9])),
        SPHARM_ERR_NON_FINITE,
    );
    let st = unsafe {
        T::c_multiply_l2(
            a.cptr(),
            a.dlen(),
            b.cptr(),
            b.dlen(),
            out.ptr(),
            out.dlen(),
        )
    };
    if e.check(st, &[&a, &b], &[(&out, 9)])
        && moderate(&a.data()[..9], 1e6)
        && moderate(&b.data()[..9], 1e6)
    {
        assert!(
            finite(&out.data()[..9]),
            "multiply_l2: {:?}",
            &out.data()[..9]
        );
    }
}

fn multiply_matrix<T: F>(r: &mut Input) {
    let l = r.lmax(6, &[33, u32::MAX]);
    let lb = r.lmax(8, &[33, u32::MAX]);
    let (n, nb) = (count(l), count(lb));
    let nn = n.map(|n| n * n);
    let mut b = r.input::<T>(nb.unwrap_or(4).min(1300));
    let mut out = r.output::<T>(nn.unwrap_or(4).min(2500));
    let mut e = Expect::new(format!("multiply_matrix_{} {l} {lb}", T::NAME), &[&b, &out]);
    let too_large = l > 32 || lb > 32;
    e.length(too_large, SPHARM_ERR_LMAX_TOO_LARGE);
    if let (false, Some(nn), Some(nb)) = (too_large, nn, nb) {
        e.length(
            b.dlen() < nb || out.dlen() < nn,
            SPHARM_ERR_BUFFER_TOO_SMALL,
        );
        e.value(
            b.data().len() >= nb && !finite(&b.data()[..nb]),
            SPHARM_ERR_NON_FINITE,
        );
    }
    let st = unsafe { T::c_multiply_matrix(l, lb, b.cptr(), b.dlen(), out.ptr(), out.dlen()) };
    let written = nn.unwrap_or(0);
    if e.check(st, &[&b], &[(&out, written)]) && moderate(&b.data()[..nb.unwrap()], 1e6) {
        assert!(finite(&out.data()[..written]), "multiply_matrix");
    }
}
