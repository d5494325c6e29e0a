//! Fuzzes the lighting exports: spharm_irradiance, _irradiance_batch, _irradiance_l2_rgb,
//! _irradiance_l2_rgb_batch, _project_directional, _project_cone, _project_sphere_light,
//! _project_hemisphere, _project_ambient, _zonal_coeffs (a callback returning garbage), _convolve, the
//! windows (_hann_window, _lanczos_window, _cesaro_window, _non_negative_delta_window,
//! _apply_window) and the shader packings (_pack_vec4x7, _pack_mat4x3), f32 and f64.
#![no_main]

mod common;

use common::*;
use libfuzzer_sys::fuzz_target;

const LMAX_SPECIALS: &[u32] = &[65535, 65536, 1 << 20, u32::MAX, 4096];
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
    let op = op % 15;
    match op {
        0 => irradiance::<T>(r),
        1 => irradiance_batch::<T>(r),
        2 => irradiance_l2_rgb::<T>(r),
        3 => irradiance_l2_rgb_batch::<T>(r),
        4..=7 => project_light::<T>(op - 4, r),
        8 => zonal_coeffs::<T>(r),
        9 => convolve_or_apply::<T>(r, true),
        10 => convolve_or_apply::<T>(r, false),
        11 => window::<T>(r),
        12 => non_negative_window::<T>(r),
        13 => project_ambient::<T>(r),
        _ => pack::<T>(r),
    }
}

fn irradiance<T: F>(r: &mut Input) {
    let lmax = r.lmax(48, LMAX_SPECIALS);
    let n = count(lmax);
    let mut light = r.input::<T>(n.unwrap_or(4));
    let mut normal = r.fixed_input::<T>(3);
    let mut out = r.fixed_output::<T>(1);
    let mut e = Expect::new(
        format!("irradiance_{} lmax {lmax}", T::NAME),
        &[&light, &normal, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| light.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if let Some(n) = n.filter(|&n| n <= light.len) {
        e.value(!finite(&light.initial()[..n]), SPHARM_ERR_NON_FINITE);
    }
    if let Some(c) = dir_error(normal.initial()) {
        e.value(true, c);
    }
    let st = unsafe { T::c_irradiance(lmax, light.cptr(), light.dlen(), normal.cptr(), out.ptr()) };
    if e.check(st, &[&light, &normal], &[(&out, 1)]) && moderate(&light.data()[..n.unwrap()], 1e6) {
        assert!(out.data()[0].is_finite(), "irradiance: {:?}", out.data());
    }
}

fn irradiance_batch<T: F>(r: &mut Input) {
    let lmax = r.lmax(24, LMAX_SPECIALS);
    let n = count(lmax);
    let count_normals = r.count(6, HUGE_COUNTS);
    let mut light = r.input::<T>(n.unwrap_or(4));
    let mut normals = r.derived::<T>(count_normals, 3, false);
    let mut out = r.output::<T>(count_normals.min(64));
    let mut e = Expect::new(
        format!(
            "irradiance_batch_{} lmax {lmax} count {count_normals}",
            T::NAME
        ),
        &[&light, &normals, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| light.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.length(out.dlen() < count_normals, SPHARM_ERR_BUFFER_TOO_SMALL);
    if let Some(n) = n.filter(|&n| n <= light.len) {
        e.value(!finite(&light.initial()[..n]), SPHARM_ERR_NON_FINITE);
    }
    if let Some(c) = normals.initial().chunks_exact(3).find_map(dir_error) {
        e.value(true, c);
    }
    let st = unsafe {
        T::c_irradiance_batch(
            lmax,
            light.cptr(),
            light.dlen(),
            normals.cptr(),
            count_normals,
            out.ptr(),
            out.dlen(),
        )
    };
    if e.check(st, &[&light, &normals], &[(&out, count_normals)])
        && moderate(&light.data()[..n.unwrap()], 1e6)
    {
        assert!(
            finite(&out.data()[..count_normals]),
            "irradiance_batch: {:?}",
            out.data()
        );
    }
}

fn irradiance_l2_rgb<T: F>(r: &mut Input) {
    let mut light = r.fixed_input::<T>(27);
    let mut normal = r.fixed_input::<T>(3);
    let mut out = r.fixed_output::<T>(3);
    let mut e = Expect::new(
        format!("irradiance_l2_rgb_{}", T::NAME),
        &[&light, &normal, &out],
    );
    e.unchecked();
    let st = unsafe { T::c_irradiance_l2_rgb(light.cptr(), normal.cptr(), out.ptr()) };
    if e.check(st, &[&light, &normal], &[(&out, 3)])
        && ((moderate(light.data(), 1e6) && moderate(normal.data(), 1e3))
            || (moderate(light.data(), T::FAST_PATH_MAX) && moderate(normal.data(), 1.0)))
    {
        // The documented range: unit-size normals and coefficients up to 1e300 (1e36).
        assert!(finite(out.data()), "irradiance_l2_rgb: {:?}", out.data());
    }
}

fn irradiance_l2_rgb_batch<T: F>(r: &mut Input) {
    let count_normals = r.count(8, HUGE_COUNTS);
    let mut light = r.fixed_input::<T>(27);
    let mut normals = r.derived::<T>(count_normals, 3, false);
    let needed = count_normals.checked_mul(3);
    let mut out = r.output::<T>(needed.unwrap_or(4));
    let mut e = Expect::new(
        format!("irradiance_l2_rgb_batch_{} count {count_normals}", T::NAME),
        &[&light, &normals, &out],
    );
    e.length(
        needed.is_some_and(|k| out.dlen() < k),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.unchecked();
    let st = unsafe {
        T::c_irradiance_l2_rgb_batch(
            light.cptr(),
            normals.cptr(),
            count_normals,
            out.ptr(),
            out.dlen(),
        )
    };
    e.check(st, &[&light, &normals], &[(&out, needed.unwrap_or(0))]);
}

/// project_directional (0), _cone (1), _sphere_light (2), _hemisphere (3): a direction, up
/// to three values, and an in/out coefficient buffer.
fn project_light<T: F>(which: u8, r: &mut Input) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let mut dir = r.fixed_input::<T>(3);
    let v: [T; 3] = match which {
        // angle in (0, pi] mostly, radius < distance mostly
        1 => [
            match r.u8() % 3 {
                0 => r.real(),
                _ => T::from_f64((r.u16() as f64 + 1.0) / 65536.0 * core::f64::consts::PI),
            },
            r.real(),
            r.real(),
        ],
        2 => {
            let d = T::from_f64(1.0 + r.u16() as f64);
            let rad = match r.u8() % 3 {
                0 => r.real(),
                _ => T::from_f64((r.u16() as f64 + 1.0) / 65537.0) * d,
            };
            match r.u8() % 4 {
                0 => [rad, r.real(), r.real()],
                _ => [rad, d, r.moderate()],
            }
        }
        _ => [r.real(), r.real(), r.real()],
    };
    let mut coeffs = r.inout::<T>(n.unwrap_or(4));
    let names = [
        "project_directional",
        "project_cone",
        "project_sphere_light",
        "project_hemisphere",
    ];
    let name = names[which as usize];
    let mut e = Expect::new(
        format!("{name}_{} lmax {lmax} {v:?}", T::NAME),
        &[&dir, &coeffs],
    )
    .scalars(&v);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| coeffs.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    let nf = |xs: &[T]| !xs.iter().all(|x| x.is_finite());
    match which {
        0 => e.value(nf(&v[..1]), SPHARM_ERR_NON_FINITE),
        1 => {
            e.value(nf(&v[..2]), SPHARM_ERR_NON_FINITE);
            let a = v[0].to_f64();
            e.value(
                a.is_finite() && !(a > 0.0 && v[0] <= T::PI),
                SPHARM_ERR_DOMAIN,
            );
        }
        2 => {
            e.value(nf(&v), SPHARM_ERR_NON_FINITE);
            e.value(
                !(v[0] > T::ZERO && v[0] < v[1]) && !nf(&v[..2]),
                SPHARM_ERR_DOMAIN,
            );
        }
        _ => e.value(nf(&v[..2]), SPHARM_ERR_NON_FINITE),
    }
    if let Some(c) = dir_error(dir.initial()) {
        e.value(true, c);
    }
    let st = unsafe {
        match which {
            0 => T::c_project_directional(lmax, dir.cptr(), v[0], coeffs.ptr(), coeffs.dlen()),
            1 => T::c_project_cone(lmax, dir.cptr(), v[0], v[1], coeffs.ptr(), coeffs.dlen()),
            2 => T::c_project_sphere_light(
                lmax,
                dir.cptr(),
                v[0],
                v[1],
                v[2],
                coeffs.ptr(),
                coeffs.dlen(),
            ),
            _ => T::c_project_hemisphere(lmax, dir.cptr(), v[0], v[1], coeffs.ptr(), coeffs.dlen()),
        }
    };
    let n = n.unwrap_or(0);
    if e.check(st, &[&dir], &[(&coeffs, n)])
        && moderate(&coeffs.initial()[..n], 1e6)
        && moderate(&v, 1e6)
    {
        assert!(
            finite(&coeffs.data()[..n]),
            "{name}: {:?}",
            &coeffs.data()[..n]
        );
    }
}

fn zonal_coeffs<T: F>(r: &mut Input) {
    // Its quadrature costs about (lmax + 64)^2: no large valid band limits.
    let lmax = r.lmax(32, &[65536, 1 << 20, u32::MAX]);
    let null_k = r.u8().is_multiple_of(16);
    let null_ctx = r.u8().is_multiple_of(16);
    let mut ctx = Ctx::decode::<T>(r, 2 * (lmax as usize + 64));
    let ctx_ptr: *mut core::ffi::c_void = if null_ctx {
        core::ptr::null_mut()
    } else {
        (&mut ctx as *mut Ctx).cast()
    };
    let mut out = r.output::<T>(lmax as usize + 1);
    let k: Kernel<T> = if null_k { None } else { Some(kernel::<T>) };
    let mut e =
        Expect::new(format!("zonal_coeffs_{} lmax {lmax}", T::NAME), &[&out]).callback_null(null_k);
    e.length(count(lmax).is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(out.dlen() <= lmax as usize, SPHARM_ERR_BUFFER_TOO_SMALL);
    // The kernel is called once per node to check (lmax + 64 nodes), then once more per
    // node to accumulate.
    let nodes = lmax as usize + 64;
    let st = unsafe { T::c_zonal_coeffs(lmax, k, ctx_ptr, out.ptr(), out.dlen()) };
    let bad_first = ctx.bad_calls.iter().any(|&c| c < nodes);
    let bad_second = ctx.bad_calls.iter().any(|&c| c >= nodes);
    e.value(bad_first || bad_second, SPHARM_ERR_CALLBACK);
    if bad_second && !bad_first {
        // Documented: a kernel that fails only on its second call leaves out partly
        // accumulated (the regression test zonal_callback_garbage_on_the_second_pass).
        e.also(
            SPHARM_ERR_CALLBACK,
            "partial: the kernel failed on the accumulating pass",
        );
    }
    if ctx.varies_across(nodes) {
        e.also(
            SPHARM_ERR_OVERFLOW,
            "partial: the kernel's values changed after the checking pass",
        );
    }
    assert!(
        !ctx.out_of_domain,
        "zonal_coeffs: kernel called outside [-1, 1]"
    );
    if e.check(st, &[], &[(&out, lmax as usize + 1)]) {
        // Twice per node, plus a non-writing pass per 256 bands when the kernel is large.
        let checking = (lmax as usize + 1).div_ceil(256);
        assert!(
            ctx.calls == 0 || ctx.calls == 2 * nodes || ctx.calls == (2 + checking) * nodes,
            "zonal_coeffs: {} kernel calls",
            ctx.calls
        );
        if ctx.max_abs <= 1e6 {
            assert!(
                finite(&out.data()[..=lmax as usize]),
                "zonal_coeffs: {:?}",
                out.data()
            );
        }
    }
}

fn convolve_or_apply<T: F>(r: &mut Input, convolve: bool) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let mut coeffs = r.inout::<T>(n.unwrap_or(4));
    let mut kernel = r.input::<T>(lmax as usize + 1);
    let name = if convolve { "convolve" } else { "apply_window" };
    let mut e = Expect::new(
        format!("{name}_{} lmax {lmax}", T::NAME),
        &[&coeffs, &kernel],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| coeffs.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.length(kernel.dlen() <= lmax as usize, SPHARM_ERR_BUFFER_TOO_SMALL);
    if kernel.len > lmax as usize {
        e.value(
            !finite(&kernel.initial()[..=lmax as usize]),
            SPHARM_ERR_NON_FINITE,
        );
    }
    if !convolve && let Some(n) = n.filter(|&n| n <= coeffs.len) {
        let c = &coeffs.initial()[..n];
        e.value(!finite(c), SPHARM_ERR_NON_FINITE);
        // Documented: SPHARM_ERR_OVERFLOW when a product c w_l is not finite.
        if kernel.len > lmax as usize && finite(c) && finite(&kernel.initial()[..=lmax as usize]) {
            let w = kernel.initial();
            let overflow = (0..n).any(|k| !(c[k] * w[k.isqrt()]).is_finite());
            e.value(overflow, SPHARM_ERR_OVERFLOW);
        }
    }
    let st = unsafe {
        if convolve {
            T::c_convolve(
                lmax,
                coeffs.ptr(),
                coeffs.dlen(),
                kernel.cptr(),
                kernel.dlen(),
            )
        } else {
            T::c_apply_window(
                lmax,
                coeffs.ptr(),
                coeffs.dlen(),
                kernel.cptr(),
                kernel.dlen(),
            )
        }
    };
    let n = n.unwrap_or(0);
    if e.check(st, &[&kernel], &[(&coeffs, n)])
        && moderate(&coeffs.initial()[..n], 1e6)
        && moderate(&kernel.data()[..=lmax as usize], 1e6)
    {
        assert!(
            finite(&coeffs.data()[..n]),
            "{name}: {:?}",
            &coeffs.data()[..n]
        );
    }
}

fn check_window<T: F>(w: &[T], what: &str) {
    assert_eq!(w[0].to_f64(), 1.0, "{what}: w_0 = {:?}", w[0]);
    for (l, x) in w.iter().enumerate() {
        let x = x.to_f64();
        assert!((0.0..=1.0).contains(&x), "{what}: w_{l} = {x}");
    }
}

fn window<T: F>(r: &mut Input) {
    let which = r.u8() % 3;
    let lmax = r.lmax(64, LMAX_SPECIALS);
    let cutoff = match r.u8() % 4 {
        0 => r.u32(),
        _ => r.u8() as u32 % 80,
    };
    let delta: T = match r.u8() % 3 {
        0 => r.real(),
        _ => T::from_f64(r.u16() as f64 / 4096.0),
    };
    let mut out = r.output::<T>(lmax as usize + 1);
    let name = ["hann_window", "lanczos_window", "cesaro_window"][which as usize];
    let mut e = Expect::new(
        format!("{name}_{} lmax {lmax} cutoff {cutoff} {delta:?}", T::NAME),
        &[&out],
    );
    e.length(count(lmax).is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(out.dlen() <= lmax as usize, SPHARM_ERR_BUFFER_TOO_SMALL);
    if which == 2 {
        e.value(!delta.is_finite(), SPHARM_ERR_NON_FINITE);
        e.value(delta < T::ZERO, SPHARM_ERR_DOMAIN);
    }
    let st = unsafe {
        match which {
            0 => T::c_hann_window(lmax, cutoff, out.ptr(), out.dlen()),
            1 => T::c_lanczos_window(lmax, cutoff, out.ptr(), out.dlen()),
            _ => T::c_cesaro_window(lmax, cutoff, delta, out.ptr(), out.dlen()),
        }
    };
    if e.check(st, &[], &[(&out, lmax as usize + 1)]) {
        check_window(&out.data()[..=lmax as usize], name);
    }
}

fn non_negative_window<T: F>(r: &mut Input) {
    // Its search costs about lmax^2: small band limits, and those past its limit of 256.
    let lmax = r.lmax(12, &[257, 1000, 65536, u32::MAX]);
    let mut out = r.output::<T>(lmax as usize + 1);
    let mut e = Expect::new(
        format!("non_negative_delta_window_{} lmax {lmax}", T::NAME),
        &[&out],
    );
    e.length(lmax > 256, SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(out.dlen() <= lmax as usize, SPHARM_ERR_BUFFER_TOO_SMALL);
    let st = unsafe { T::c_non_negative_delta_window(lmax, out.ptr(), out.dlen()) };
    if e.check(st, &[], &[(&out, lmax as usize + 1)]) {
        check_window(&out.data()[..=lmax as usize], "non_negative_delta_window");
    }
}

fn pack<T: F>(r: &mut Input) {
    let mat = r.bool();
    let n = if mat { 48 } else { 28 };
    let mut light = r.fixed_input::<T>(27);
    let mut out = r.fixed_output::<T>(n);
    let mut e = Expect::new(
        format!("pack_{}_{}", if mat { "mat4x3" } else { "vec4x7" }, T::NAME),
        &[&light, &out],
    );
    e.unchecked();
    let st = unsafe {
        if mat {
            T::c_pack_mat4x3(light.cptr(), out.ptr())
        } else {
            T::c_pack_vec4x7(light.cptr(), out.ptr())
        }
    };
    // Finite below the documented magnitude, 1e300 (1e36 for f32).
    if e.check(st, &[&light], &[(&out, n)]) && moderate(light.data(), T::FAST_PATH_MAX) {
        assert!(finite(out.data()), "pack: {:?}", out.data());
    }
}

fn project_ambient<T: F>(r: &mut Input) {
    let lmax = r.lmax(40, LMAX_SPECIALS);
    let n = count(lmax);
    let radiance: T = r.real();
    let mut coeffs = r.inout::<T>(n.unwrap_or(4));
    let mut e = Expect::new(
        format!("project_ambient_{} lmax {lmax} {radiance:?}", T::NAME),
        &[&coeffs],
    )
    .scalars(&[radiance]);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| coeffs.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.value(!radiance.is_finite(), SPHARM_ERR_NON_FINITE);
    let st = unsafe { T::c_project_ambient(lmax, radiance, coeffs.ptr(), coeffs.dlen()) };
    // Only L_00 may change.
    if e.check(st, &[], &[(&coeffs, 1)])
        && moderate(&coeffs.initial()[..1], 1e6)
        && moderate(&[radiance], 1e6)
    {
        assert!(
            coeffs.data()[0].is_finite(),
            "project_ambient: {:?}",
            coeffs.data()[0]
        );
    }
}
