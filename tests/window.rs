//! Windows (deringing): shape of each window, apply_window, the non-negative delta-light
//! window, error handling, and the accuracy table of the `window` module docs.
mod support;

use spharm::Error;
use std::f64::consts::PI;
use support::Rng;

/// A_hat_l for l = 0..=n by the closed form MATH.md (35), as a running product (independent of the
/// library's table); checked against `spharm::irradiance::lambert` below.
fn lambert_list(n: usize) -> Vec<f64> {
    let mut a = vec![0.0; n + 1];
    let mut c = 1.0f64; // l! / (2^l ((l/2)!)^2)
    for (l, al) in a.iter_mut().enumerate() {
        *al = match l {
            0 => PI,
            1 => 2.0 * PI / 3.0,
            _ if l % 2 == 1 => 0.0,
            _ => {
                c *= (l - 1) as f64 / l as f64;
                let sign = if (l / 2) % 2 == 1 { 1.0 } else { -1.0 };
                sign * 2.0 * PI * c / ((l + 2) * (l - 1)) as f64
            }
        };
    }
    a
}

/// Irradiance of a unit directional light at cos t = x with band factors `w` (length
/// lmax+1): sum_l A_hat_l w_l (2l+1)/(4 pi) P_l(x).
fn delta_e(ahat: &[f64], w: &[f64], x: f64) -> f64 {
    let (mut p0, mut p1) = (1.0f64, x);
    let mut e = 0.0;
    for (l, &wl) in w.iter().enumerate() {
        let p = match l {
            0 => 1.0,
            1 => x,
            _ => {
                let p2 = ((2 * l - 1) as f64 * x * p1 - (l - 1) as f64 * p0) / l as f64;
                p0 = p1;
                p1 = p2;
                p2
            }
        };
        e += ahat[l] * wl * (2 * l + 1) as f64 / (4.0 * PI) * p;
    }
    e
}

/// min over t in [0, pi] of f(cos t): a dense grid, then golden-section refinement of every
/// grid-local minimum within 1e-3 of the lowest sample.
fn min_over_sphere(lmax: usize, f: impl Fn(f64) -> f64) -> f64 {
    let n = (64 * (lmax + 1)).max(4000);
    let h = PI / n as f64;
    let v: Vec<f64> = (0..=n)
        .map(|i| match i {
            0 => f(1.0),
            _ if i == n => f(-1.0),
            _ => f((i as f64 * h).cos()),
        })
        .collect();
    let lowest = v.iter().cloned().fold(f64::INFINITY, f64::min);
    let mut best = lowest;
    for i in 0..=n {
        let left = if i > 0 { v[i - 1] } else { v[1] };
        let right = if i < n { v[i + 1] } else { v[n - 1] };
        if v[i] <= left && v[i] <= right && v[i] <= lowest + 1e-3 {
            let (mut a, mut b) = ((i.max(1) - 1) as f64 * h, ((i + 1).min(n)) as f64 * h);
            let g = (5f64.sqrt() - 1.0) / 2.0;
            for _ in 0..80 {
                let c = b - g * (b - a);
                let d = a + g * (b - a);
                let (fc, fd) = (f(c.cos()), f(d.cos()));
                best = best.min(fc).min(fd);
                if fc < fd { b = d } else { a = c }
            }
        }
    }
    best
}

fn min_e(ahat: &[f64], w: &[f64]) -> f64 {
    min_over_sphere(w.len() - 1, |x| delta_e(ahat, w, x))
}

/// RMS over the sphere of E_w - max(cos t, 0), divided by the mean 1/4, by Parseval:
/// mean square = sum_l (1 - w_l)^2 A_hat_l^2 (2l+1)/(16 pi^2), w_l = 0 beyond lmax, summed
/// to l = 20000 (the remaining tail is below 1e-13 of the result).
fn relative_rms(ahat: &[f64], w: &[f64]) -> f64 {
    let ms: f64 = ahat
        .iter()
        .enumerate()
        .map(|(l, &a)| {
            let wl = w.get(l).copied().unwrap_or(0.0);
            (1.0 - wl) * (1.0 - wl) * a * a * (2 * l + 1) as f64 / (16.0 * PI * PI)
        })
        .sum();
    ms.sqrt() / 0.25
}

fn window64(f: impl Fn(&mut [f64]) -> Result<(), Error>, lmax: usize) -> Vec<f64> {
    let mut w = vec![f64::NAN; lmax + 1];
    f(&mut w).unwrap();
    w
}

fn nonneg(lmax: usize) -> Vec<f64> {
    window64(|w| spharm::window::non_negative_delta(lmax, w), lmax)
}

/// The (cutoff, order) of a Cesaro window: the last l with w_l > 0, and delta from
/// w_1 = cutoff/(cutoff+delta).
fn params_of(w: &[f64]) -> (usize, f64) {
    let cutoff = w.iter().rposition(|&v| v > 0.0).unwrap();
    let delta = if cutoff == 0 {
        0.0
    } else {
        cutoff as f64 * (1.0 / w[1] - 1.0)
    };
    (cutoff, delta)
}

/// The (cutoff, order) of the non-negative window `w` of `lmax`, asserting that it is a
/// Cesaro window with its cutoff in `lmax-3..=lmax`, as documented.
fn cesaro_params(lmax: usize, w: &[f64]) -> (usize, f64) {
    let (cutoff, delta) = params_of(w);
    assert!(
        cutoff + 3 >= lmax && cutoff <= lmax,
        "lmax {lmax}: cutoff {cutoff}"
    );
    let same = cesaro_c(lmax, cutoff, delta);
    for (l, (&x, &y)) in w.iter().zip(&same).enumerate() {
        assert_close!(x, y, 1e-13, "lmax {lmax} l {l}: Cesaro ({cutoff}, {delta})");
    }
    (cutoff, delta)
}

/// The Cesaro window (lmax + 1 values) of cutoff `cutoff` and order `delta`.
fn cesaro_c(lmax: usize, cutoff: usize, delta: f64) -> Vec<f64> {
    window64(|w| spharm::window::cesaro(lmax, cutoff, delta, w), lmax)
}

fn cesaro(lmax: usize, delta: f64) -> Vec<f64> {
    cesaro_c(lmax, lmax, delta)
}

/// The smallest Cesaro order of cutoff c with min E >= 2^-22 (the library's criterion),
/// by bisection with this file's own minimum search.
fn least_order(ahat: &[f64], c: usize) -> f64 {
    let ok = |d: f64| min_e(&ahat[..=c], &cesaro(c, d)) >= 2f64.powi(-22);
    if ok(0.0) {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0, 4.0);
    assert!(ok(hi));
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if ok(mid) { hi = mid } else { lo = mid }
    }
    hi
}

/// The smallest s of the heat kernel exp(-s l(l+1)) with min E >= 0 (bisection).
fn heat_kernel_s(ahat: &[f64], lmax: usize) -> f64 {
    let w = |s: f64| -> Vec<f64> {
        (0..=lmax)
            .map(|l| (-s * (l * (l + 1)) as f64).exp())
            .collect()
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if min_e(ahat, &w(mid)) >= 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    hi
}

#[test]
fn lambert_list_matches_library() {
    let a = lambert_list(200);
    for (l, &al) in a.iter().enumerate() {
        let lib: f64 = spharm::irradiance::lambert(l).unwrap();
        // Both are running products of l/2 rounded factors, in a different order.
        let tol = (4 + l) as f64 * f64::EPSILON * lib.abs();
        assert_close!(al, lib, tol, "l = {l}");
    }
}

// Parseval's sum against the closed form: the mean of max(cos t, 0)^2 over the sphere is
// 1/6, so the tail beyond lmax is 1/6 minus the bands kept.
#[test]
fn rms_tail_matches_closed_form() {
    let ahat = lambert_list(20_000);
    let total: f64 = ahat
        .iter()
        .enumerate()
        .map(|(l, &a)| a * a * (2 * l + 1) as f64 / (16.0 * PI * PI))
        .sum();
    assert_close!(total, 1.0 / 6.0, 1e-13, "sum over all bands");
    for lmax in [2usize, 4, 8] {
        let kept: f64 = (0..=lmax)
            .map(|l| ahat[l] * ahat[l] * (2 * l + 1) as f64 / (16.0 * PI * PI))
            .sum();
        let want = (1.0f64 / 6.0 - kept).sqrt() / 0.25;
        let got = relative_rms(&ahat, &vec![1.0; lmax + 1]);
        assert_close!(got, want, 1e-9 * want, "lmax {lmax}");
    }
}

fn check_shape<T: spharm::Real>(w: &[T], cutoff: usize, what: &str) {
    assert_eq!(w[0].to_f64(), 1.0, "{what}: w_0");
    for (l, pair) in w.windows(2).enumerate() {
        assert!(
            pair[1] <= pair[0],
            "{what}: not non-increasing at l = {}",
            l + 1
        );
    }
    for (l, v) in w.iter().enumerate() {
        let v = v.to_f64();
        assert!((0.0..=1.0).contains(&v), "{what}: w_{l} = {v}");
        if l > cutoff {
            assert_eq!(v, 0.0, "{what}: w_{l} beyond the cutoff");
        } else {
            assert!(v > 0.0, "{what}: w_{l} = 0 within the cutoff");
        }
    }
}

#[test]
fn windows_have_the_promised_shape() {
    for lmax in [0usize, 1, 2, 3, 8, 31, 200] {
        for cutoff in [0usize, 1, 2, lmax / 2, lmax, 2 * lmax + 3] {
            let ctx = |name: &str| format!("{name} lmax {lmax} cutoff {cutoff}");
            let mut w64 = vec![0.0f64; lmax + 1];
            let mut w32 = vec![0.0f32; lmax + 1];
            spharm::window::hann(lmax, cutoff, &mut w64).unwrap();
            spharm::window::hann(lmax, cutoff, &mut w32).unwrap();
            check_shape(&w64, cutoff, &ctx("hann"));
            check_shape(&w32, cutoff, &ctx("hann f32"));
            spharm::window::lanczos(lmax, cutoff, &mut w64).unwrap();
            spharm::window::lanczos(lmax, cutoff, &mut w32).unwrap();
            check_shape(&w64, cutoff, &ctx("lanczos"));
            check_shape(&w32, cutoff, &ctx("lanczos f32"));
            for delta in [0.0, 0.3, 1.0, 2.0, 7.5] {
                spharm::window::cesaro(lmax, cutoff, delta, &mut w64).unwrap();
                spharm::window::cesaro(lmax, cutoff, delta as f32, &mut w32).unwrap();
                check_shape(&w64, cutoff, &ctx(&format!("cesaro {delta}")));
                check_shape(&w32, cutoff, &ctx(&format!("cesaro f32 {delta}")));
            }
        }
    }
    for lmax in [0usize, 1, 2, 5, 16, 40] {
        let w = nonneg(lmax);
        let (cutoff, _) = params_of(&w);
        check_shape(&w, cutoff, "non-negative");
        let mut w32 = vec![0.0f32; lmax + 1];
        spharm::window::non_negative_delta(lmax, &mut w32).unwrap();
        check_shape(&w32, cutoff, "non-negative f32");
    }
}

// Exact values from the definitions.
#[test]
fn window_values() {
    let cases: [(usize, f64); 4] = [(0, 1.0), (1, 0.75), (2, 0.25), (3, 0.0)];
    let w = window64(|w| spharm::window::hann(3, 2, w), 3);
    for (l, want) in cases {
        assert_close!(w[l], want, 2e-16, "hann l {l}");
    }
    let w = window64(|w| spharm::window::lanczos(4, 3, w), 4);
    for (l, &got) in w.iter().enumerate().skip(1) {
        let x = PI * l as f64 / 4.0;
        let want = if l <= 3 { x.sin() / x } else { 0.0 };
        assert_close!(got, want, 2e-16, "lanczos l {l}");
    }
    let (lmax, c) = (6usize, 4usize);
    for (delta, want) in [
        (0.0, Box::new(|_l: usize| 1.0) as Box<dyn Fn(usize) -> f64>),
        (
            1.0,
            Box::new(move |l: usize| 1.0 - l as f64 / (c as f64 + 1.0)),
        ),
        (
            2.0,
            Box::new(move |l: usize| {
                ((c - l + 1) * (c - l + 2)) as f64 / ((c + 1) * (c + 2)) as f64
            }),
        ),
    ] {
        let w = window64(|w| spharm::window::cesaro(lmax, c, delta, w), lmax);
        for (l, &got) in w.iter().enumerate() {
            let want = if l <= c { want(l) } else { 0.0 };
            assert_close!(got, want, 4e-16, "cesaro {delta} l {l}");
        }
    }
}

#[test]
fn apply_window_scales_each_band() {
    let mut rng = Rng::new(41);
    let lmax = 12;
    let n = (lmax + 1) * (lmax + 1);
    let c: Vec<f64> = (0..n).map(|_| rng.range(-2.0, 2.0)).collect();
    let w: Vec<f64> = (0..=lmax).map(|_| rng.range(-1.5, 1.5)).collect();
    let mut got = c.clone();
    got.push(7.0); // beyond (lmax+1)^2: untouched
    spharm::window::apply(lmax, &mut got, &w).unwrap();
    for (k, (&g, &c)) in got.iter().zip(&c).enumerate() {
        let (l, _) = spharm::degree_order(k);
        assert_eq!(g, c * w[l], "k {k}");
    }
    assert_eq!(got[n], 7.0);
    let mut c32 = [1.0f32; 4];
    spharm::window::apply(1, &mut c32, &[1.0, 0.5, 9.0]).unwrap();
    assert_eq!(c32, [1.0, 0.5, 0.5, 0.5]);
}

#[test]
fn errors_leave_buffers_untouched() {
    let sentinel = 7.25f64;
    let mut out = vec![sentinel; 10];
    let all_sentinel = |v: &[f64]| v.iter().all(|&x| x.to_bits() == sentinel.to_bits());
    let short = Error::BufferTooSmall { needed: 10, got: 9 };
    assert_eq!(spharm::window::hann(9, 9, &mut out[..9]), Err(short));
    assert_eq!(spharm::window::lanczos(9, 9, &mut out[..9]), Err(short));
    assert_eq!(spharm::window::cesaro(9, 9, 1.0, &mut out[..9]), Err(short));
    assert_eq!(
        spharm::window::non_negative_delta(9, &mut out[..9]),
        Err(short)
    );
    assert_eq!(
        spharm::window::cesaro(9, 9, f64::NAN, &mut out),
        Err(Error::NonFinite)
    );
    assert_eq!(
        spharm::window::cesaro(9, 9, f64::INFINITY, &mut out),
        Err(Error::NonFinite)
    );
    assert_eq!(
        spharm::window::cesaro(9, 9, -0.5, &mut out),
        Err(Error::Domain)
    );
    let too_big = spharm::LMAX_LIMIT + 1;
    assert_eq!(
        spharm::window::hann(too_big, 3, &mut out),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        spharm::window::lanczos(too_big, 3, &mut out),
        Err(Error::LmaxTooLarge)
    );
    assert_eq!(
        spharm::window::non_negative_delta(257, &mut vec![0.0f64; 258]),
        Err(Error::LmaxTooLarge)
    );
    assert!(all_sentinel(&out));

    let mut c = vec![sentinel; 16];
    let w = [1.0, 0.5, 0.25, 0.125];
    assert_eq!(
        spharm::window::apply(3, &mut c[..15], &w),
        Err(Error::BufferTooSmall {
            needed: 16,
            got: 15
        })
    );
    assert_eq!(
        spharm::window::apply(3, &mut c, &w[..3]),
        Err(Error::BufferTooSmall { needed: 4, got: 3 })
    );
    assert_eq!(
        spharm::window::apply(3, &mut c, &[1.0, f64::NAN, 1.0, 1.0]),
        Err(Error::NonFinite)
    );
    assert_eq!(
        spharm::window::apply(too_big, &mut c, &w),
        Err(Error::LmaxTooLarge)
    );
    assert!(all_sentinel(&c));
    let mut c = vec![sentinel; 16];
    c[15] = f64::NAN;
    assert_eq!(spharm::window::apply(3, &mut c, &w), Err(Error::NonFinite));
    assert!(all_sentinel(&c[..15]) && c[15].is_nan());
    let mut c = vec![sentinel; 16];
    c[15] = f64::MAX;
    assert_eq!(
        spharm::window::apply(3, &mut c, &[1.0, 1.0, 1.0, 2.0]),
        Err(Error::Overflow)
    );
    assert!(all_sentinel(&c[..15]) && c[15] == f64::MAX);
}

// Without a window the irradiance of one delta light dips below zero for every lmax >= 1;
// the non-negative window keeps it >= 0 (at the 2^-22 margin, checked independently on a
// dense grid with refinement), in f64 and after rounding the window to f32.
#[test]
fn non_negative_window_removes_the_negative_lobes() {
    let ahat = lambert_list(64);
    let margin = 2f64.powi(-22);
    for lmax in (1..=24).chain([32, 48, 64]) {
        let a = &ahat[..=lmax];
        let unwindowed = min_e(a, &vec![1.0; lmax + 1]);
        assert!(
            unwindowed < -0.001,
            "lmax {lmax}: unwindowed min {unwindowed}"
        );
        let w = nonneg(lmax);
        let m = min_e(a, &w);
        assert!(
            m >= 0.0 && m >= margin * (1.0 - 1e-6),
            "lmax {lmax}: min E {m}"
        );
        assert!(m <= 2.0 * margin, "lmax {lmax}: min E {m} is not tight");
        let mut w32 = vec![0.0f32; lmax + 1];
        spharm::window::non_negative_delta(lmax, &mut w32).unwrap();
        let w32: Vec<f64> = w32.iter().map(|&v| v as f64).collect();
        let m32 = min_e(a, &w32);
        assert!(m32 >= 0.0, "lmax {lmax}: f32 window min E {m32}");
        // It is a Cesaro window, and no smaller order of its cutoff works: 1% less already
        // dips below zero, and so does every order on a scan below it.
        let (cutoff, delta) = cesaro_params(lmax, &w);
        let a = &ahat[..=cutoff];
        assert!(min_e(a, &cesaro(cutoff, 0.99 * delta)) < 0.0, "lmax {lmax}");
        for i in 0..40 {
            let d = delta * i as f64 / 40.0;
            assert!(
                min_e(a, &cesaro(cutoff, d)) < 0.0,
                "lmax {lmax}: order {d} works"
            );
        }
    }
    // lmax = 0: E = 1/4, nothing to remove.
    assert_eq!(nonneg(0), vec![1.0]);
}

// End to end through the library: project a delta light, window it, evaluate irradiance
// at random normals.
#[test]
fn windowed_delta_light_irradiance_is_non_negative() {
    let mut rng = Rng::new(43);
    for lmax in [2usize, 3, 4, 6, 8, 12] {
        let w = nonneg(lmax);
        let n = (lmax + 1) * (lmax + 1);
        for _ in 0..5 {
            let dir = rng.unit();
            let mut light = vec![0.0f64; n];
            spharm::light::directional(lmax, dir, 1.0, &mut light).unwrap();
            let raw = light.clone();
            spharm::window::apply(lmax, &mut light, &w).unwrap();
            let mut lowest_raw = f64::INFINITY;
            for _ in 0..2000 {
                let normal = rng.unit();
                let e = spharm::irradiance(lmax, &light, normal).unwrap();
                assert!(e >= 0.0, "lmax {lmax}: E = {e}");
                lowest_raw = lowest_raw.min(spharm::irradiance(lmax, &raw, normal).unwrap());
            }
            assert!(lowest_raw < 0.0, "lmax {lmax}: unwindowed E never negative");
        }
    }
}

// The cutoff search: for every cutoff c <= 40 find the least non-negative order
// independently; the library's window (which tries only lmax-3..=lmax) is never worse than
// the best of all cutoffs c <= lmax, and its error never grows with lmax.
#[test]
fn non_negative_window_is_best_over_all_cutoffs() {
    let ahat = lambert_list(20_000);
    let best_rms: Vec<f64> = (0..=40)
        .map(|c| relative_rms(&ahat, &cesaro(c, least_order(&ahat, c))))
        .collect();
    let mut previous = f64::INFINITY;
    for lmax in 0..=40usize {
        let got = relative_rms(&ahat, &nonneg(lmax));
        let best = best_rms[..=lmax]
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        assert!(
            got <= best * (1.0 + 1e-6),
            "lmax {lmax}: RMS {got} > best {best}"
        );
        assert!(
            got <= previous * (1.0 + 1e-9),
            "lmax {lmax}: RMS {got} > {previous}"
        );
        previous = got;
    }
}

// Kogbetliantz: the Cesaro kernel of order 2, sum_l (2l+1) w_l P_l(x), is >= 0, so order 2
// keeps every non-negative function non-negative; order 1.5 does not for some lmax.
#[test]
fn cesaro_order_two_kernel_is_non_negative() {
    let ones = vec![4.0 * PI; 65]; // so that ahat (2l+1)/(4 pi) = 2l+1
    let mut some_negative = false;
    for lmax in 1..=40 {
        let k = min_e(&ones, &cesaro(lmax, 2.0));
        assert!(k >= -1e-12, "lmax {lmax}: order-2 kernel min {k}");
        some_negative |= min_e(&ones, &cesaro(lmax, 1.5)) < -1e-6;
    }
    assert!(some_negative);
}

// Hann and Lanczos never remove the negative lobes of a delta light, except the trivial
// cutoffs (Hann: 0 and 1, Lanczos: 0).
#[test]
fn hann_and_lanczos_do_not_remove_delta_lobes() {
    let ahat = lambert_list(40);
    for lmax in 1..=16usize {
        let a = &ahat[..=lmax];
        for cutoff in 0..=3 * lmax {
            let h = window64(|w| spharm::window::hann(lmax, cutoff, w), lmax);
            let l = window64(|w| spharm::window::lanczos(lmax, cutoff, w), lmax);
            let (mh, ml) = (min_e(a, &h), min_e(a, &l));
            if cutoff <= 1 {
                assert!(mh >= -1e-16, "hann lmax {lmax} cutoff {cutoff}: {mh}");
            } else {
                assert!(mh < -1e-3, "hann lmax {lmax} cutoff {cutoff}: {mh}");
            }
            if cutoff == 0 {
                assert!(ml >= 0.0);
            } else {
                assert!(ml < -1e-3, "lanczos lmax {lmax} cutoff {cutoff}: {ml}");
            }
        }
    }
}

/// The module docs' table: (lmax, [none, Hann, Lanczos, non-negative] as (RMS %, min E),
/// non-negative cutoff and order, heat-kernel s, heat-kernel RMS %).
type Row = (usize, [(f64, f64); 4], usize, f64, f64, f64);
const DOC_TABLE: [Row; 4] = [
    (
        2,
        [
            (14.4, -0.0396),
            (52.9, -0.0469),
            (41.0, -0.0343),
            (31.8, 0.0),
        ],
        2,
        0.3763,
        0.0931,
        34.1,
    ),
    (
        4,
        [
            (7.22, -0.0312),
            (26.0, -0.0158),
            (19.6, -0.0130),
            (17.2, 0.0),
        ],
        4,
        0.3717,
        0.1132,
        38.5,
    ),
    (
        8,
        [
            (3.16, -0.0137),
            (10.9, -0.0069),
            (8.22, -0.0061),
            (8.10, 0.0),
        ],
        8,
        0.3347,
        0.0703,
        27.2,
    ),
    (
        16,
        [
            (1.26, -0.0064),
            (4.27, -0.0030),
            (3.22, -0.0027),
            (2.98, 0.0),
        ],
        14,
        0.1937,
        0.0405,
        17.7,
    ),
];

/// Equal when rounded to the number of digits `doc` is printed with (3 significant or 4
/// decimals, as in the table).
fn agrees(got: f64, doc: f64, abs_digits: bool) -> bool {
    if abs_digits {
        (got - doc).abs() <= 0.5e-4 + 1e-12
    } else {
        let scale = 10f64.powi(doc.abs().log10().floor() as i32 - 2);
        (got - doc).abs() <= 0.5 * scale + 1e-12
    }
}

#[test]
fn accuracy_table() {
    let ahat = lambert_list(20_000);
    println!(
        "lmax | none: RMS, min E | Hann | Lanczos | non-negative: RMS, min E (cutoff, delta) \
         | heat kernel: s, RMS"
    );
    let mut checks = Vec::new();
    for lmax in (1..=16).chain([24, 32]) {
        let a = &ahat[..=lmax];
        let none = vec![1.0; lmax + 1];
        let hann = window64(|w| spharm::window::hann(lmax, lmax, w), lmax);
        let lanczos = window64(|w| spharm::window::lanczos(lmax, lmax, w), lmax);
        let nn = nonneg(lmax);
        let (cutoff, delta) = params_of(&nn);
        let s = heat_kernel_s(a, lmax);
        let heat: Vec<f64> = (0..=lmax)
            .map(|l| (-s * (l * (l + 1)) as f64).exp())
            .collect();
        let cols: Vec<(f64, f64)> = [&none, &hann, &lanczos, &nn]
            .iter()
            .map(|w| (100.0 * relative_rms(&ahat, w), min_e(a, w)))
            .collect();
        let heat_rms = 100.0 * relative_rms(&ahat, &heat);
        println!(
            "{lmax:4} | {:.4}%, {:.4} | {:.4}%, {:.4} | {:.4}%, {:.4} | {:.4}%, {:.2e} ({cutoff}, {delta:.4}) | {s:.4}, {heat_rms:.4}%",
            cols[0].0, cols[0].1, cols[1].0, cols[1].1, cols[2].0, cols[2].1, cols[3].0, cols[3].1
        );
        checks.push((lmax, cols, cutoff, delta, s, heat_rms));
    }
    for (lmax, cols, cutoff, delta, s, heat_rms) in checks {
        let Some(row) = DOC_TABLE.iter().find(|r| r.0 == lmax) else {
            continue;
        };
        for (i, (&(rms, m), &(doc_rms, doc_m))) in cols.iter().zip(&row.1).enumerate() {
            assert!(
                agrees(rms, doc_rms, false),
                "lmax {lmax} col {i}: RMS {rms}"
            );
            // The non-negative column's minimum is the 2^-22 margin, printed as 0.
            let m = if m > 0.0 && m < 1e-6 { 0.0 } else { m };
            assert!(agrees(m, doc_m, true), "lmax {lmax} col {i}: min {m}");
        }
        assert_eq!(cutoff, row.2, "lmax {lmax}: cutoff");
        assert!(agrees(delta, row.3, true), "lmax {lmax}: delta {delta}");
        assert!(agrees(s, row.4, true), "lmax {lmax}: s {s}");
        assert!(
            agrees(heat_rms, row.5, false),
            "lmax {lmax}: heat RMS {heat_rms}"
        );
    }
}

// The top of the accepted range (lmax <= 256), beyond the dense checks above: still a
// Cesaro window of cutoff lmax-3..=lmax, decreasing from w_0 = 1, and the windowed
// irradiance of a delta light stays >= 0 (its speed is a benchmark's business, not a test's).
#[test]
fn non_negative_window_holds_up_to_its_limit() {
    let ahat = lambert_list(256);
    for lmax in [128usize, 255, 256] {
        let w = nonneg(lmax);
        assert_eq!(w[0], 1.0, "lmax {lmax}");
        assert!(
            w.windows(2).all(|p| p[1] <= p[0] && p[1] >= 0.0),
            "lmax {lmax}: not decreasing in [0, 1]"
        );
        cesaro_params(lmax, &w);
        let m = min_e(&ahat[..=lmax], &w);
        assert!(m >= 0.0, "lmax {lmax}: min E {m}");
    }
}

// A floor well below the mean is reachable: a narrow enough window leaves little more than
// the mean. (Found by fuzzing at lmax 4.)
#[test]
fn non_negative_window_reaches_a_floor_below_the_mean() {
    let c = [
        0.530975341796875,
        -0.986236572265625,
        -1.0,
        -1.0,
        -0.6470947265625,
        0.79571533203125,
        0.529388427734375,
        0.529388427734375,
        0.530975341796875,
        -0.887237548828125,
        -0.984405517578125,
        -1.0,
        -1.0,
        -0.4453125,
        -0.60205078125,
        -0.584228515625,
        0.582611083984375,
        -0.10137939453125,
        0.340972900390625,
        -0.291015625,
        0.726959228515625,
        0.0008544921875,
        -0.672760009765625,
        0.355072021484375,
        0.893524169921875f64,
    ];
    let floor = -0.652008056640625;
    let mut w = [0.0f64; 5];
    let r = spharm::window::non_negative(4, &c, floor, &mut w);
    assert!(r.is_ok(), "{r:?}");
    // The windowed expansion stays above the floor on a dense grid of directions, where
    // the unwindowed one goes below it.
    let mut cw = c;
    spharm::window::apply(4, &mut cw, &w).unwrap();
    let mut y = [0.0f64; 25];
    let (mut lowest, mut raw) = (f64::INFINITY, f64::INFINITY);
    for i in 0..=120 {
        for j in 0..240 {
            let (t, p) = (PI * i as f64 / 120.0, 2.0 * PI * j as f64 / 240.0);
            let d = [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()];
            spharm::eval(4, d, &mut y).unwrap();
            lowest = lowest.min(cw.iter().zip(&y).map(|(a, b)| a * b).sum());
            raw = raw.min(c.iter().zip(&y).map(|(a, b)| a * b).sum());
        }
    }
    assert!(raw < floor, "unwindowed minimum {raw} is not below {floor}");
    assert!(
        lowest >= floor - 1e-9,
        "windowed minimum {lowest} below {floor}"
    );
}
