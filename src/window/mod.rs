//! Windowing (deringing) of coefficient vectors: per-band factors `w_l`, applied as
//! `c_{l,m} *= w_l` ([`apply`]), that trade sharpness for less ringing (Gibbs
//! overshoot and negative lobes) in band-limited reconstructions.
//!
//! Every window here has `w_0 = 1` (the mean is kept), values in `[0, 1]`, non-increasing
//! in `l`, and `w_l = 0` for `l > cutoff`:
//! - [`hann`]: `w_l = (1 + cos(pi l/(cutoff+1)))/2 = cos^2(pi l/(2 (cutoff+1)))`;
//! - [`lanczos`]: the sigma factors `w_l = sinc(l/(cutoff+1)) =
//!   sin(pi l/(cutoff+1)) / (pi l/(cutoff+1))`;
//! - [`cesaro`]: the Cesaro means of order `delta`,
//!   `w_l = prod_{j=1}^{l} (cutoff-j+1)/(cutoff-j+1+delta)` (`delta = 1` is Fejer's
//!   `1 - l/(cutoff+1)`); for `delta >= 2` the windowed series of every non-negative function
//!   is non-negative (Kogbetliantz's theorem; `tests/window.rs` checks the kernel for
//!   lmax <= 40);
//! - [`non_negative_delta`]: the least-blurring Cesaro window (cutoff within 3 of
//!   `lmax`, smallest order) that makes the irradiance of a single directional (delta)
//!   light non-negative everywhere.
//!
//! Window the lighting or the irradiance coefficients, not both: the irradiance of windowed
//! lighting `L` is `sum_{l,m} A_hat_l w_l L_{l,m} Y_{l,m}(n)`.
//!
//! ## What the windows cost in accuracy
//! One unit directional light: `L_{l,m} = Y_{l,m}(w0)`, irradiance
//! `E(t) = sum_l A_hat_l w_l (2l+1)/(4 pi) P_l(cos t)` at angle `t` from the light; the exact
//! irradiance is `max(cos t, 0)`, with mean `1/4` over the sphere and peak 1. "RMS" is the
//! root mean square over the sphere of `E_window - max(cos t, 0)` divided by the mean
//! `1/4` (exact by Parseval, including the truncated bands `l > lmax`); "min E" is the most
//! negative irradiance (in units of the peak, 1). Hann and Lanczos use `cutoff = lmax`.
//! Computed by `cargo test --test window -- --nocapture` (`accuracy_table`), which also
//! checks these digits.
//!
//! | lmax | no window | Hann | Lanczos | non-negative (cutoff, `delta`) | heat kernel `exp(-s l(l+1))` (`s`) |
//! |---|---|---|---|---|---|
//! | 2 | 14.4%, -0.0396 | 52.9%, -0.0469 | 41.0%, -0.0343 | 31.8%, 0 (2, 0.3763) | 34.1%, 0 (0.0931) |
//! | 4 | 7.22%, -0.0312 | 26.0%, -0.0158 | 19.6%, -0.0130 | 17.2%, 0 (4, 0.3717) | 38.5%, 0 (0.1132) |
//! | 8 | 3.16%, -0.0137 | 10.9%, -0.0069 | 8.22%, -0.0061 | 8.10%, 0 (8, 0.3347) | 27.2%, 0 (0.0703) |
//! | 16 | 1.26%, -0.0064 | 4.27%, -0.0030 | 3.22%, -0.0027 | 2.98%, 0 (14, 0.1937) | 17.7%, 0 (0.0405) |
//!
//! Each cell is "RMS, min E". For a delta light, Hann and Lanczos at `cutoff = lmax` blur
//! more than the non-negative window and still leave negative lobes (at lmax = 2 Hann's is
//! deeper than none at all: it damps band 1 more than band 2). No Hann cutoff above 1 and
//! no Lanczos cutoff above 0 removes them (`tests/window.rs` checks every cutoff up to
//! `3 lmax` for lmax <= 16); Hann's `cutoff = 1` (`w = 1, 1/2, 0, ...`,
//! `E = (1 + cos t)/4`) is the cardioid, 82% RMS. The non-negative window is the Cesaro
//! family's; the heat kernel `exp(-s l(l+1))` with its smallest non-negative `s` (last
//! column) needs up to 6 times its error for the same guarantee (the gap grows with
//! lmax), which is why it is not offered. Non-negativity costs a factor 2.2 to 2.6 in RMS
//! over no window at these orders.
//!
//! Everything is computed in f64 and rounded once to `T`.

mod non_negative;

pub use non_negative::non_negative;

use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;
use core::f64::consts::PI;

/// The largest `lmax` [`non_negative_delta`] accepts: its cost grows as `lmax^2`.
const NON_NEGATIVE_LMAX: usize = 256;

/// The smallest irradiance the non-negative window guarantees, `2^-22` (about `1e-6` of the
/// mean `1/4`): enough that rounding the window to f32 keeps `E >= 0`.
const NON_NEGATIVE_MARGIN: f64 = 2.384_185_791_015_625e-7;

/// Checks `lmax` and takes `out[..=lmax]`, writing nothing.
fn window_out<T>(lmax: usize, out: &mut [T]) -> Result<&mut [T], Error> {
    checked_count(lmax)?;
    prefix_mut(out, lmax + 1)
}

/// Writes `w(l)` for `l = 0..=lmax`, rounded from f64.
fn fill<T: Real>(out: &mut [T], mut w: impl FnMut(usize) -> f64) {
    for (l, o) in out.iter_mut().enumerate() {
        *o = T::from_f64(w(l));
    }
}

/// The Hann (raised-cosine) window `w_l = (1 + cos(pi l/(cutoff+1)))/2` for `l <= cutoff`,
/// 0 beyond, written to `out[..=lmax]`.
///
/// Evaluated as `cos^2(pi l/(2 (cutoff+1)))` (no cancellation near the cutoff): `w_0 = 1`,
/// decreasing, `w_cutoff > 0`, and the next value would be 0. `cutoff = lmax` is the usual
/// choice for a series of bands `0..=lmax`. Cost: `lmax + 1` cosines (f64, libm).
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] for `lmax > LMAX_LIMIT`,
/// [`Error::BufferTooSmall`] when `out.len() < lmax + 1`.
///
/// ```
/// let mut w = [0.0f64; 4];
/// spharm::window::hann(3, 2, &mut w).unwrap();
/// assert_eq!(w[0], 1.0);
/// assert!((w[1] - 0.75).abs() < 1e-15 && (w[2] - 0.25).abs() < 1e-15);
/// assert_eq!(w[3], 0.0);
/// ```
///
/// [`Error::LmaxTooLarge`]: crate::Error::LmaxTooLarge
/// [`Error::BufferTooSmall`]: crate::Error::BufferTooSmall
pub fn hann<T: Real>(lmax: usize, cutoff: usize, out: &mut [T]) -> Result<(), Error> {
    let out = window_out(lmax, out)?;
    let width = 2.0 * (cutoff as f64 + 1.0);
    fill(out, |l| {
        if l > cutoff {
            0.0
        } else {
            // At most pi/2: no large-argument reduction.
            let c = crate::trig::cos(PI * l as f64 / width);
            c * c
        }
    });
    Ok(())
}

/// The Lanczos sigma factors `w_l = sin(pi l/(cutoff+1)) / (pi l/(cutoff+1))` (`w_0 = 1`)
/// for `l <= cutoff`, 0 beyond, written to `out[..=lmax]`.
///
/// Decreasing from 1 to `sinc(cutoff/(cutoff+1)) > 0`; the next value would be 0.
/// Cost: `lmax + 1` sines (f64, libm).
///
/// # Errors
/// As [`hann`]; nothing is written on error.
///
/// ```
/// let mut w = [0.0f32; 3];
/// spharm::window::lanczos(2, 2, &mut w).unwrap();
/// let x = core::f32::consts::PI / 3.0;
/// assert!((w[1] - x.sin() / x).abs() < 1e-6);
/// ```
pub fn lanczos<T: Real>(lmax: usize, cutoff: usize, out: &mut [T]) -> Result<(), Error> {
    let out = window_out(lmax, out)?;
    let width = cutoff as f64 + 1.0;
    fill(out, |l| {
        if l > cutoff {
            0.0
        } else if l == 0 {
            1.0
        } else {
            let x = PI * l as f64 / width;
            // At most pi: no large-argument reduction.
            (crate::trig::sin(x) / x).max(0.0)
        }
    });
    Ok(())
}

/// The Cesaro weights `w_l`, `l = 0, 1, 2, ...` (0 beyond `cutoff`), as a running product:
/// `w_0 = 1`, `w_l = w_{l-1} (cutoff-l+1)/(cutoff-l+1+delta)`.
#[derive(Clone, Copy)]
struct Cesaro {
    l: usize,
    cutoff: usize,
    delta: f64,
    w: f64,
}

impl Cesaro {
    fn new(cutoff: usize, delta: f64) -> Self {
        Cesaro {
            l: 0,
            cutoff,
            delta,
            w: 1.0,
        }
    }
}

impl Iterator for Cesaro {
    type Item = f64;

    #[inline(always)]
    fn next(&mut self) -> Option<f64> {
        let l = self.l;
        if l > self.cutoff {
            self.w = 0.0;
        } else if l > 0 {
            let r = (self.cutoff - l + 1) as f64;
            self.w *= r / (r + self.delta);
        }
        self.l = l.wrapping_add(1);
        Some(self.w)
    }
}

/// The Cesaro window of order `delta`: `w_l = prod_{j=1}^{l} (cutoff-j+1)/(cutoff-j+1+delta)`
/// for `l <= cutoff`, 0 beyond, written to `out[..=lmax]`.
///
/// Applied to the bands `0..=cutoff` of a series this gives its Cesaro `(C, delta)` mean
/// `sum_l w_l f_l`: `delta = 0` is no window, `delta = 1` Fejer's `w_l = 1 - l/(cutoff+1)`,
/// `delta = 2` `w_l = (cutoff-l+1)(cutoff-l+2)/((cutoff+1)(cutoff+2))`. For `delta >= 2` the
/// windowed series of every non-negative function on the sphere is non-negative
/// (Kogbetliantz's theorem); smaller orders blur less. A larger `delta` lowers every `w_l`,
/// `1 <= l <= cutoff`.
/// Cost: `lmax + 1` divisions.
///
/// # Errors
/// As [`hann`], plus [`Error::NonFinite`] for a NaN or infinite `delta` and
/// [`Error::Domain`] for a negative one; nothing is written on error.
///
/// ```
/// let mut w = [0.0f64; 3];
/// spharm::window::cesaro(2, 2, 1.0, &mut w).unwrap(); // Fejer
/// assert!((w[1] - 2.0 / 3.0).abs() < 1e-15 && (w[2] - 1.0 / 3.0).abs() < 1e-15);
/// ```
///
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::Domain`]: crate::Error::Domain
pub fn cesaro<T: Real>(lmax: usize, cutoff: usize, delta: T, out: &mut [T]) -> Result<(), Error> {
    let out = window_out(lmax, out)?;
    if !delta.is_finite() {
        return Err(Error::NonFinite);
    }
    if delta < T::ZERO {
        return Err(Error::Domain);
    }
    for (o, w) in out.iter_mut().zip(Cesaro::new(cutoff, delta.to_f64())) {
        *o = T::from_f64(w);
    }
    Ok(())
}

/// Multiplies band `l` of `coeffs` (bands `0..=lmax`, ACN order) by `window[l]`, in place:
/// `c_{l,m} *= w_l`.
///
/// Any finite factors are accepted (a window need not lie in `[0, 1]`). Cost: `(lmax+1)^2`
/// multiplications, after a pass that checks every input and product.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] for `lmax > LMAX_LIMIT`,
/// [`Error::BufferTooSmall`] when `coeffs` is shorter than `(lmax+1)^2` or `window` than
/// `lmax + 1`, [`Error::NonFinite`] for a NaN or infinite factor or coefficient,
/// [`Error::Overflow`] when a product exceeds the largest finite value.
///
/// ```
/// let mut c = [1.0f64; 9];
/// spharm::window::apply(2, &mut c, &[1.0, 0.5, 0.25]).unwrap();
/// assert_eq!(c, [1.0, 0.5, 0.5, 0.5, 0.25, 0.25, 0.25, 0.25, 0.25]);
/// ```
///
/// [`Error::LmaxTooLarge`]: crate::Error::LmaxTooLarge
/// [`Error::BufferTooSmall`]: crate::Error::BufferTooSmall
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::Overflow`]: crate::Error::Overflow
pub fn apply<T: Real>(lmax: usize, coeffs: &mut [T], window: &[T]) -> Result<(), Error> {
    let coeffs = prefix_mut(coeffs, checked_count(lmax)?)?;
    let window = prefix(window, lmax + 1)?;
    if !window.iter().chain(coeffs.iter()).all(|v| v.is_finite()) {
        return Err(Error::NonFinite);
    }
    let bands = || (0..=lmax).map(|l| l * l..(l + 1) * (l + 1)).zip(window);
    for (range, &w) in bands() {
        if let Some(band) = coeffs.get(range) {
            if !band.iter().all(|&c| (c * w).is_finite()) {
                return Err(Error::Overflow);
            }
        }
    }
    for (range, &w) in bands() {
        if let Some(band) = coeffs.get_mut(range) {
            for c in band {
                *c *= w;
            }
        }
    }
    Ok(())
}

/// The Legendre coefficients `a_l = A_hat_l (2l+1)/(4 pi)` of the clamped cosine,
/// `max(x, 0) = sum_l a_l P_l(x)`, for `l = 0, 1, 2, ...`.
///
/// `a_0 = 1/4`, `a_1 = 1/2`, 0 for odd `l >= 3`, and for even `l >= 2`
/// `a_l = (-1)^(l/2-1) c_l (2l+1) / (2 (l+2)(l-1))` with the central binomial factor
/// `c_l = l!/(2^l ((l/2)!)^2)` built as `c_l = c_{l-2} (l-1)/l` (MATH.md (36), (37)).
struct ClampedCosine {
    l: usize,
    c: f64,
}

impl ClampedCosine {
    fn new() -> Self {
        ClampedCosine { l: 0, c: 1.0 }
    }
}

impl Iterator for ClampedCosine {
    type Item = f64;

    #[inline(always)]
    fn next(&mut self) -> Option<f64> {
        let l = self.l;
        self.l = l.wrapping_add(1);
        Some(match l {
            0 => 0.25,
            1 => 0.5,
            _ if l % 2 == 1 => 0.0,
            _ => {
                self.c *= (l - 1) as f64 / l as f64;
                let a = self.c * (2 * l + 1) as f64 / (2 * (l + 2) * (l - 1)) as f64;
                if (l / 2) % 2 == 1 { a } else { -a }
            }
        })
    }
}

/// The irradiance of a unit directional light at `x = cos t` from it, with the Cesaro
/// window `(cutoff, delta)`: `E(x) = sum_{l <= cutoff} a_l w_l P_l(x)` ([`ClampedCosine`]).
/// `P_l` by Bonnet's recurrence `l P_l = (2l-1) x P_{l-1} - (l-1) P_{l-2}`, stable on
/// `[-1, 1]`. Cost: `O(cutoff)`.
fn delta_irradiance(cutoff: usize, delta: f64, x: f64) -> f64 {
    delta_irradiance_lanes(cutoff, delta, [x])[0]
}

/// [`delta_irradiance`] at `N` points at once, each lane bit for bit the one-point value
/// (the factors `a_l w_l`, with their divisions, are formed once for all lanes).
fn delta_irradiance_lanes<const N: usize>(cutoff: usize, delta: f64, x: [f64; N]) -> [f64; N] {
    let (mut p_prev, mut p) = ([0.0f64; N], [1.0f64; N]);
    let mut e = [0.0f64; N];
    for (l, (a, w)) in ClampedCosine::new()
        .zip(Cesaro::new(cutoff, delta))
        .enumerate()
        .take(cutoff + 1)
    {
        let aw = a * w;
        for j in 0..N {
            if l >= 1 {
                let next =
                    ((2 * l - 1) as f64 * x[j] * p[j] - (l - 1) as f64 * p_prev[j]) / l as f64;
                p_prev[j] = p[j];
                p[j] = next;
            }
            e[j] += aw * p[j];
        }
    }
    e
}

/// `sum_{l <= lmax} (1 - w_l)^2 a_l^2 / (2l+1)` for the Cesaro window `(cutoff, delta)`:
/// the part of the mean square error of the windowed delta-light irradiance that depends
/// on the window (Parseval; the bands above `lmax` add the same to every window).
fn window_error(lmax: usize, cutoff: usize, delta: f64) -> f64 {
    ClampedCosine::new()
        .zip(Cesaro::new(cutoff, delta))
        .enumerate()
        .take(lmax + 1)
        .map(|(l, (a, w))| (1.0 - w) * (1.0 - w) * a * a / (2 * l + 1) as f64)
        .sum()
}

/// Whether `E(x) >= floor` for every `x` in `[-1, 1]`, for the Cesaro window
/// `(cutoff, delta)` ([`delta_irradiance`]).
///
/// `E` is sampled at `8 (cutoff+1) + 1` polar angles `t_i = pi - pi i/n`, from `t = pi`
/// (where negative lobes appear first) to 0: eight samples per half-period of
/// `P_cutoff`. Any sample below `floor` decides. Each local minimum of the samples (the ends
/// count, `E` being even in `t` about 0 and pi) that could hide a value below `floor` is
/// refined by golden-section search on its two neighbouring intervals; "could" is judged by
/// the parabola bound (a minimum between samples lies at most a quarter of the rise to the
/// higher neighbour below the sample), with a factor 4 to spare.
fn at_least(cutoff: usize, delta: f64, floor: f64) -> bool {
    let n = 8 * (cutoff + 1);
    let h = PI / n as f64;
    let theta = |i: usize| PI - h * i as f64;
    let e_at = |t: f64| delta_irradiance(cutoff, delta, crate::trig::cos(t));
    let x_at = |i: usize| match i {
        0 => -1.0,
        _ if i == n => 1.0,
        _ => crate::trig::cos(theta(i)),
    };
    // The samples, LANES at a time from `base` (they are read in increasing order); one at
    // a time on microcontrollers, whose stacks are small and which have no vector lanes.
    const LANES: usize = if crate::kernels::tile::TILED { 8 } else { 1 };
    let (mut base, mut block) = (usize::MAX, [0.0f64; LANES]);
    let mut sample = |i: usize| {
        if base > i || i - base >= LANES {
            base = i;
            block = delta_irradiance_lanes(
                cutoff,
                delta,
                core::array::from_fn(|j| x_at((i + j).min(n))),
            );
        }
        block.get(i - base).copied().unwrap_or(f64::NAN)
    };
    let mut prev = delta_irradiance(cutoff, delta, x_at(1)); // the mirror image of sample -1
    let mut cur = sample(0);
    for i in 0..=n {
        if cur < floor {
            return false;
        }
        let next = if i == n { prev } else { sample(i + 1) };
        if cur <= prev && cur <= next && cur - floor <= prev.max(next) - cur {
            let lo = theta((i + 1).min(n)).max(0.0);
            let hi = if i == 0 { PI } else { theta(i - 1).min(PI) };
            if golden_min(e_at, lo, hi) < floor {
                return false;
            }
        }
        prev = cur;
        cur = next;
    }
    true
}

/// The smallest value golden-section search finds for `f` on `[lo, hi]` (50 steps: the
/// bracket shrinks by `0.618^50 ~ 4e-11`).
fn golden_min(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    const G: f64 = 0.618_033_988_749_894_85; // (sqrt 5 - 1)/2
    let mut a = hi - G * (hi - lo);
    let mut b = lo + G * (hi - lo);
    let (mut fa, mut fb) = (f(a), f(b));
    let mut best = fa.min(fb);
    for _ in 0..50 {
        if fa < fb {
            hi = b;
            b = a;
            fb = fa;
            a = hi - G * (hi - lo);
            fa = f(a);
            best = best.min(fa);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + G * (hi - lo);
            fb = f(b);
            best = best.min(fb);
        }
    }
    best
}

/// The smallest Cesaro order `delta` (to a relative `1e-9`, rounded up) for which the
/// windowed irradiance of one directional light, window cutoff `cutoff`, is at least
/// [`NON_NEGATIVE_MARGIN`] everywhere: doubling from 1 to bracket it, then bisection.
/// `None` as soon as `give_up(lo)` holds for an order `lo` known to fail (the answer is
/// above it).
fn non_negative_order(cutoff: usize, give_up: impl Fn(f64) -> bool) -> Option<f64> {
    let ok = |d: f64| at_least(cutoff, d, NON_NEGATIVE_MARGIN);
    if ok(0.0) {
        return Some(0.0);
    }
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..64 {
        if give_up(lo) {
            return None;
        }
        if ok(hi) {
            break;
        }
        lo = hi;
        hi *= 2.0;
    }
    for _ in 0..64 {
        if hi - lo <= 1e-9 * hi {
            break;
        }
        if give_up(lo) {
            return None;
        }
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(hi)
}

/// The window of [`non_negative_delta`]: `(cutoff, delta)`, the least error of the cutoffs
/// `lmax-3..=lmax` (ties to the larger cutoff).
///
/// The error of a cutoff grows with its order (every `w_l` falls), so a cutoff whose error at
/// an order known to fail already exceeds the best so far cannot win: its search stops
/// there. The likely winners (`lmax` and the largest `c = 2 mod 4`) go first, so the others
/// mostly stop early; the result is that of searching every cutoff to the end.
fn non_negative_window(lmax: usize) -> (usize, f64) {
    let first = lmax.saturating_sub(3);
    let likely = (first..=lmax).rev().find(|c| c % 4 == 2).unwrap_or(lmax);
    let mut best: Option<(usize, f64, f64)> = None;
    let order = [lmax, likely].into_iter().chain((first..lmax).rev());
    for (i, cutoff) in order.enumerate() {
        if i > 1 && cutoff == likely || i == 1 && likely == lmax {
            continue;
        }
        // 1e-12: the error is rounded, and only a margin far above that is exact pruning.
        let bound = best.map_or(f64::INFINITY, |b| b.2 * (1.0 + 1e-12));
        let Some(delta) = non_negative_order(cutoff, |lo| window_error(lmax, cutoff, lo) > bound)
        else {
            continue;
        };
        let err = window_error(lmax, cutoff, delta);
        let wins = best.is_none_or(|(c, _, e)| err < e || err == e && cutoff > c);
        if wins {
            best = Some((cutoff, delta, err));
        }
    }
    best.map_or((lmax, 0.0), |(c, d, _)| (c, d))
}

/// The least-blurring Cesaro window under which the irradiance of a single directional
/// (delta) light is non-negative in every direction, written to `out[..=lmax]`.
///
/// The irradiance of a unit delta light is zonal about it:
/// `E(t) = sum_{l <= lmax} A_hat_l w_l (2l+1)/(4 pi) P_l(cos t)`. Unwindowed (`w = 1`) it
/// dips below zero for every `lmax >= 1` (-0.25 at l = 1, -0.040 at l = 2, -0.031 at l = 4;
/// the peak is 1). The window is a [`cesaro`] `(cutoff, delta)`:
/// - for each `cutoff` in `lmax-3..=lmax` (from 0), `delta` is the smallest order (to a
///   relative `1e-9`, rounded up) with `min_t E >= 2^-22`, a margin of about `1e-6` of the
///   mean irradiance that keeps `E >= 0` after the window is rounded to f32; every `w_l`
///   decreases as `delta` grows, so this is the least blur of that cutoff;
/// - of those four, the one with the least RMS error against the exact irradiance
///   `max(cos t, 0)` is taken (ties to the larger cutoff). The last band matters little
///   (`A_hat_l = 0` for odd `l >= 3`, and the sign of the last even band decides where the
///   deepest lobe is), so a slightly lower cutoff often allows a much smaller order: the
///   best cutoff is `lmax` or the largest `c <= lmax` with `c = 2 mod 4`, and
///   `tests/window.rs` checks up to `lmax = 40` that no cutoff below `lmax - 3` does better
///   and that the error never grows with `lmax`.
///
/// The minimum over `t` comes from `8 (cutoff+1)` samples in `t` (eight at a time on
/// hosts), the low ones refined by golden-section search, inside a bisection on `delta`; a
/// cutoff's bisection stops once its error at an order known to fail exceeds the best
/// cutoff's (the error grows with the order, so it cannot win). Because `E` is linear in the
/// lighting, the same window keeps the irradiance of any set of directional lights of
/// positive intensity non-negative. The parameters can be read back from the window:
/// `cutoff` is the last `l` with `w_l > 0` and `delta = cutoff (1/w_1 - 1)`. What the window
/// costs in accuracy is in the module docs; for example `lmax = 2` gives `cutoff = 2`,
/// `delta = 0.3763` (`w = 1, 0.8417, 0.6115`), `lmax = 16` gives `cutoff = 14`,
/// `delta = 0.1937`.
///
/// Cost: at most about `1000 (lmax+1)^2` steps of a Legendre recurrence (four bisections of
/// about 35 steps, each sampling `8 (cutoff+1)` angles), usually one bisection and parts of
/// the others: on a shared x86-64 machine 0.1 ms at `lmax = 8`, 3.4 ms at 64 and 52 ms at the
/// largest accepted `lmax`, 256; nothing is cached, so compute it once.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] for `lmax > 256`,
/// [`Error::BufferTooSmall`] when `out.len() < lmax + 1`.
///
/// ```
/// let mut w = [0.0f64; 3];
/// spharm::window::non_negative_delta(2, &mut w).unwrap();
/// assert_eq!(w[0], 1.0);
/// assert!((w[1] - 0.8417).abs() < 1e-4 && (w[2] - 0.6115).abs() < 1e-4);
///
/// // The windowed irradiance of a light from +z is >= 0 everywhere, e.g. at t = 2.4:
/// let mut light = [0.0f64; 9];
/// spharm::light::directional(2, [0.0, 0.0, 1.0], 1.0, &mut light).unwrap();
/// spharm::window::apply(2, &mut light, &w).unwrap();
/// let e = spharm::irradiance(2, &light, [2.4f64.sin(), 0.0, 2.4f64.cos()]).unwrap();
/// assert!(e >= 0.0);
/// ```
///
/// [`Error::LmaxTooLarge`]: crate::Error::LmaxTooLarge
/// [`Error::BufferTooSmall`]: crate::Error::BufferTooSmall
pub fn non_negative_delta<T: Real>(lmax: usize, out: &mut [T]) -> Result<(), Error> {
    if lmax > NON_NEGATIVE_LMAX {
        return Err(Error::LmaxTooLarge);
    }
    let out = window_out(lmax, out)?;
    let (cutoff, delta) = non_negative_window(lmax);
    for (o, w) in out.iter_mut().zip(Cesaro::new(cutoff, delta)) {
        *o = T::from_f64(w);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margin_is_two_to_minus_22() {
        assert_eq!(NON_NEGATIVE_MARGIN, libm::scalbn(1.0, -22));
    }

    // delta_irradiance with delta = 0 is the truncated clamped-cosine series: compare with
    // the crate's Lambert factors and the closed form at l = 2.
    #[test]
    fn delta_irradiance_matches_lambert() {
        for &x in &[-1.0, -0.7, -0.2, 0.0, 0.3, 0.9, 1.0] {
            let want2 = 0.25 + 0.5 * x + 5.0 / 16.0 * (3.0 * x * x - 1.0) / 2.0;
            assert!((delta_irradiance(2, 0.0, x) - want2).abs() < 1e-15);
            let mut want = 0.0;
            let (mut p0, mut p1) = (1.0f64, x);
            for l in 0..=12usize {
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
                let a: f64 = crate::irradiance::lambert(l).unwrap();
                want += a * (2 * l + 1) as f64 / (4.0 * PI) * p;
            }
            assert!((delta_irradiance(12, 0.0, x) - want).abs() < 1e-14, "x {x}");
        }
    }

    // window_error against Parseval written out with the crate's Lambert factors: the mean
    // square error is sum_l (1 - w_l)^2 A_hat_l^2 (2l+1) / (16 pi^2).
    #[test]
    fn window_error_is_parseval() {
        let (lmax, cutoff, delta) = (12usize, 10usize, 0.3f64);
        let mut want = 0.0;
        for (l, w) in Cesaro::new(cutoff, delta).enumerate().take(lmax + 1) {
            let a: f64 = crate::irradiance::lambert(l).unwrap();
            want += (1.0 - w) * (1.0 - w) * a * a * (2 * l + 1) as f64 / (16.0 * PI * PI);
        }
        let got = window_error(lmax, cutoff, delta);
        assert!((got - want).abs() <= 1e-14 * want, "{got} vs {want}");
    }

    // The lanes are the one-point recurrence, lane for lane, bit for bit.
    #[test]
    fn delta_irradiance_lanes_are_the_one_point_values() {
        for (cutoff, delta) in [(0, 0.0), (2, 0.4), (9, 1.5), (40, 0.2), (256, 3.0)] {
            let x: [f64; 8] = core::array::from_fn(|j| -1.0 + 0.29 * j as f64);
            let lanes = delta_irradiance_lanes(cutoff, delta, x);
            for (e, &x) in lanes.iter().zip(&x) {
                let one = delta_irradiance_lanes(cutoff, delta, [x])[0];
                assert_eq!(e.to_bits(), one.to_bits(), "cutoff {cutoff} x {x}");
            }
        }
    }

    // Stopping a cutoff's search once its error bound exceeds the best gives the window
    // that searching every cutoff to the end and taking the least error gives.
    #[test]
    fn pruned_window_is_the_exhaustive_one() {
        for lmax in 0..=24usize {
            let mut want = (lmax, 0.0, f64::INFINITY);
            for cutoff in (lmax.saturating_sub(3)..=lmax).rev() {
                let delta = non_negative_order(cutoff, |_| false).unwrap();
                let err = window_error(lmax, cutoff, delta);
                if err < want.2 {
                    want = (cutoff, delta, err);
                }
            }
            let got = non_negative_window(lmax);
            assert_eq!(
                (got.0, got.1.to_bits()),
                (want.0, want.1.to_bits()),
                "lmax {lmax}"
            );
        }
    }

    #[test]
    fn golden_finds_parabola_minimum() {
        let m = golden_min(|t| (t - 0.3) * (t - 0.3) - 2.0, 0.0, 1.0);
        assert!((m + 2.0).abs() < 1e-15);
    }
}
