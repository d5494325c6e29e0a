//! Fuzzes the projection exports: spharm_project_fn (a callback returning garbage, with
//! NULL or live ctx), _project_samples, _project_equirect and _project_cubemap, f32 and
//! f64, with image dimensions from zero to ones whose pixel count overflows.
#![no_main]

mod common;

use common::*;
use libfuzzer_sys::fuzz_target;

const LMAX_SPECIALS: &[u32] = &[65535, 65536, 1 << 20, u32::MAX];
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
    match op % 4 {
        0 => project_fn::<T>(r),
        1 => project_samples::<T>(r),
        2 => project_equirect::<T>(r),
        _ => project_cubemap::<T>(r),
    }
}

fn project_fn<T: F>(r: &mut Input) {
    // One checking pass over the nodes, then one per sweep of 32 orders.
    let lmax = r.lmax(20, LMAX_SPECIALS);
    let nodes = match r.u8() {
        250 => 0,
        251 => (1 << 24) + 1,
        252 => u32::MAX,
        b => 1 + b as u32 % 12,
    };
    let null_f = r.u8().is_multiple_of(16);
    let null_ctx = r.u8().is_multiple_of(16);
    let mut ctx = Ctx::decode::<T>(
        r,
        (4 * nodes as usize)
            .saturating_mul(nodes as usize)
            .min(1 << 16),
    );
    let ctx_ptr: *mut core::ffi::c_void = if null_ctx {
        core::ptr::null_mut()
    } else {
        (&mut ctx as *mut Ctx).cast()
    };
    let n = count(lmax);
    let mut out = r.output::<T>(n.unwrap_or(4));
    let f: DirFn<T> = if null_f { None } else { Some(dir_fn::<T>) };
    let mut e = Expect::new(
        format!("project_fn_{} lmax {lmax} nodes {nodes}", T::NAME),
        &[&out],
    )
    .callback_null(null_f);
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| out.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    e.value(nodes == 0 || nodes > 1 << 24, SPHARM_ERR_DOMAIN);
    let st = unsafe { T::c_project_fn(lmax, nodes, f, ctx_ptr, out.ptr(), out.dlen()) };
    let per_pass = (2 * nodes as usize).saturating_mul(nodes as usize);
    e.value(!ctx.bad_calls.is_empty(), SPHARM_ERR_CALLBACK);
    // Garbage after the checking pass may leave out partly written: documented.
    if ctx.bad_calls.first().is_some_and(|&c| c >= per_pass) {
        e.also(
            SPHARM_ERR_CALLBACK,
            "partial: the callback failed after the first pass",
        );
    }
    if ctx.varies_across(per_pass) {
        e.also(
            SPHARM_ERR_OVERFLOW,
            "partial: the callback's values changed after the first pass",
        );
    }
    assert!(
        !ctx.out_of_domain,
        "project_fn: callback got a direction that is not unit"
    );
    let n = n.unwrap_or(0);
    if e.check(st, &[], &[(&out, n)]) {
        assert_eq!(
            ctx.calls % per_pass.max(1),
            0,
            "project_fn: {} calls for {per_pass} per pass",
            ctx.calls
        );
        if ctx.max_abs <= 1e6 {
            assert!(
                finite(&out.data()[..n]),
                "project_fn: {:?}",
                &out.data()[..n]
            );
        }
    }
}

fn project_samples<T: F>(r: &mut Input) {
    let lmax = r.lmax(32, LMAX_SPECIALS);
    let count_samples = r.count(10, HUGE_COUNTS);
    let n = count(lmax);
    let mut dirs = r.derived::<T>(count_samples, 3, false);
    let mut values = r.derived::<T>(count_samples, 1, false);
    let mut weights = r.derived::<T>(count_samples, 1, false);
    let mut out = r.output::<T>(n.unwrap_or(4));
    let mut e = Expect::new(
        format!(
            "project_samples_{} lmax {lmax} count {count_samples}",
            T::NAME
        ),
        &[&dirs, &values, &weights, &out],
    );
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(
        n.is_some_and(|n| out.dlen() < n),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    for i in 0..count_samples
        .min(dirs.len / 3)
        .min(values.len)
        .min(weights.len)
    {
        let d = &dirs.initial()[3 * i..3 * i + 3];
        if let Some(c) = dir_error(d) {
            e.value(true, c);
        }
        e.value(
            !values.initial()[i].is_finite() || !weights.initial()[i].is_finite(),
            SPHARM_ERR_NON_FINITE,
        );
    }
    let st = unsafe {
        T::c_project_samples(
            lmax,
            dirs.cptr(),
            values.cptr(),
            weights.cptr(),
            count_samples,
            out.ptr(),
            out.dlen(),
        )
    };
    let n = n.unwrap_or(0);
    if e.check(st, &[&dirs, &values, &weights], &[(&out, n)])
        && moderate(values.data(), 1e6)
        && moderate(weights.data(), 1e6)
    {
        assert!(
            finite(&out.data()[..n]),
            "project_samples: {:?}",
            &out.data()[..n]
        );
    }
}

/// An image dimension: small, zero, or large enough that the pixel count overflows.
fn dim(r: &mut Input, cap: u32) -> u32 {
    match r.u8() {
        0..=7 => 0,
        8..=11 => u32::MAX,
        12 => 1 << 30,
        13 => 1 << 16,
        b => 1 + b as u32 % cap,
    }
}

/// The pixel buffer of an image with `texels` values (None: the count overflows size_t).
/// Counts that fit but are too large to allocate are only used when they are impossible
/// (their byte size passes isize::MAX); otherwise the input is skipped.
fn pixels<T: F>(r: &mut Input, texels: Option<usize>) -> Option<Buf<T>> {
    match texels {
        Some(k) if k <= CAP => Some(r.derived::<T>(k, 1, false)),
        Some(k) if k > too_long::<T>() - 1 => Some(r.derived::<T>(k, 1, false)),
        Some(_) => None,
        None => Some(Buf::new(Kind::Valid, vec![T::ZERO; 4], None)),
    }
}

fn project_equirect<T: F>(r: &mut Input) {
    let lmax = r.lmax(12, LMAX_SPECIALS);
    let (w, h, c) = (dim(r, 24), dim(r, 12), dim(r, 3));
    let texels = (w as usize)
        .checked_mul(h as usize)
        .and_then(|p| p.checked_mul(c as usize));
    let Some(mut px) = pixels::<T>(r, texels) else {
        return;
    };
    let n = count(lmax);
    let needed = n.and_then(|n| n.checked_mul(c as usize));
    let mut out = r.output::<T>(needed.unwrap_or(4));
    let what = format!("project_equirect_{} lmax {lmax} {w} x {h} x {c}", T::NAME);
    let bad_image = w == 0 || h == 0 || c == 0 || texels.is_none();
    let mut e = if bad_image {
        // Dimensions are checked before the pointers: the pixel count depends on them.
        let mut e = Expect::new(what, &[] as &[&Buf<T>]);
        e.length(true, SPHARM_ERR_BAD_IMAGE);
        e
    } else {
        Expect::new(what, &[&px, &out])
    };
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(n.is_some() && needed.is_none(), SPHARM_ERR_BAD_LENGTH);
    e.length(
        needed.is_some_and(|k| out.dlen() < k),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if !bad_image && texels.is_some_and(|k| k <= px.len) {
        e.value(!finite(px.initial()), SPHARM_ERR_NON_FINITE);
    }
    let st =
        unsafe { T::c_project_equirect(lmax, w, h, px.cptr(), c as usize, out.ptr(), out.dlen()) };
    let needed = needed.unwrap_or(0);
    if e.check(st, &[&px], &[(&out, needed)]) && moderate(px.data(), 1e6) {
        assert!(finite(&out.data()[..needed]), "{:?}", &out.data()[..needed]);
    }
}

fn project_cubemap<T: F>(r: &mut Input) {
    let lmax = r.lmax(12, LMAX_SPECIALS);
    let (s, c) = (dim(r, 6), dim(r, 3));
    let texels = (s as usize)
        .checked_mul(s as usize)
        .and_then(|p| p.checked_mul(6))
        .and_then(|p| p.checked_mul(c as usize));
    let Some(mut px) = pixels::<T>(r, texels) else {
        return;
    };
    let n = count(lmax);
    let needed = n.and_then(|n| n.checked_mul(c as usize));
    let mut out = r.output::<T>(needed.unwrap_or(4));
    let what = format!("project_cubemap_{} lmax {lmax} size {s} x {c}", T::NAME);
    let bad_image = s == 0 || c == 0 || texels.is_none();
    let mut e = if bad_image {
        let mut e = Expect::new(what, &[] as &[&Buf<T>]);
        e.length(true, SPHARM_ERR_BAD_IMAGE);
        e
    } else {
        Expect::new(what, &[&px, &out])
    };
    e.length(n.is_none(), SPHARM_ERR_LMAX_TOO_LARGE);
    e.length(n.is_some() && needed.is_none(), SPHARM_ERR_BAD_LENGTH);
    e.length(
        needed.is_some_and(|k| out.dlen() < k),
        SPHARM_ERR_BUFFER_TOO_SMALL,
    );
    if !bad_image && texels.is_some_and(|k| k <= px.len) {
        e.value(!finite(px.initial()), SPHARM_ERR_NON_FINITE);
    }
    let st = unsafe { T::c_project_cubemap(lmax, s, px.cptr(), c as usize, out.ptr(), out.dlen()) };
    let needed = needed.unwrap_or(0);
    if e.check(st, &[&px], &[(&out, needed)]) && moderate(px.data(), 1e6) {
        assert!(finite(&out.data()[..needed]), "{:?}", &out.data()[..needed]);
    }
}
