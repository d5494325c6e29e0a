//! The least-blurring Cesaro window that makes a given expansion non-negative (Sloan,
//! "Deringing Spherical Harmonics", SIGGRAPH Asia 2017 Technical Briefs).

use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;
use crate::reconstruct::minimum::{EXTREMUM_LMAX, min_l2};
use crate::reconstruct::search::{refine, search};

/// The largest Cesaro order tried before giving up.
const MAX_ORDER: f64 = 1.099_511_627_776e12; // 2^40

/// The Cesaro weights `w_l = prod_{j=1}^{l} (L-j+1)/(L-j+1+delta)`, `L = lmax`, `l <= lmax`.
fn weights(lmax: usize, delta: f64, out: &mut [f64]) {
    let mut w = 1.0;
    for (l, o) in out.iter_mut().enumerate().take(lmax + 1) {
        if l > 0 {
            let r = (lmax - l + 1) as f64;
            w *= r / (r + delta);
        }
        *o = w;
    }
}

/// Local minima of the windowed expansion followed from one order to the next.
const TRACK: usize = 4;

/// The windowed expansion's minimum over the sphere, exact (`lmax <= 2`) or searched
/// (`full`), or followed from the tracked local minima by Newton's method: then an upper
/// bound of the minimum, and an actual value of the windowed function (so a value below
/// the floor proves the order fails).
struct Minimum<'a, T> {
    lmax: usize,
    coeffs: &'a [T],
    tracked: [([f64; 3], f64); TRACK],
    count: usize,
}

impl<T: Real> Minimum<'_, T> {
    fn exact(&self, delta: f64) -> f64 {
        let mut w = [0.0f64; 3];
        weights(self.lmax, delta, &mut w);
        let mut k = [0.0f64; 9];
        for (i, (d, c)) in k.iter_mut().zip(self.coeffs).enumerate() {
            *d = w[i.isqrt().min(2)] * c.to_f64();
        }
        min_l2(&k).1
    }

    /// The minimum searched over the sphere; its local minima become the tracked ones.
    fn full(&mut self, delta: f64) -> f64 {
        if self.lmax <= 2 {
            return self.exact(delta);
        }
        let mut w = [0.0f64; EXTREMUM_LMAX + 1];
        weights(self.lmax, delta, &mut w);
        let coeffs = self.coeffs;
        let found = search(self.lmax, |l, k| {
            w.get(l).copied().unwrap_or(0.0) * coeffs.get(k).map_or(0.0, |c| c.to_f64())
        });
        // Keep the lowest TRACK of the old and new minima.
        for &(p, v) in found.pts.iter().take(found.count) {
            self.offer(p, v);
        }
        found.best.1
    }

    /// Tracks the local minimum `(p, v)` unless one of the same value is tracked already
    /// (the same basin, or its image under a symmetry of the function, such as the points
    /// of a ring of minima), replacing the highest when all slots are taken.
    fn offer(&mut self, p: [f64; 3], v: f64) {
        let tracked = self.tracked.get(..self.count).unwrap_or(&[]);
        if tracked
            .iter()
            .any(|t| (t.1 - v).abs() <= 1e-9 * (t.1.abs() + v.abs()))
        {
            return;
        }
        if self.count < TRACK {
            if let Some(t) = self.tracked.get_mut(self.count) {
                *t = (p, v);
            }
            self.count += 1;
            return;
        }
        if let Some(worst) = self.tracked.iter_mut().max_by(|a, b| a.1.total_cmp(&b.1)) {
            if v < worst.1 {
                *worst = (p, v);
            }
        }
    }

    /// The least of the tracked minima at `delta`, each followed by Newton's method;
    /// stops at the first below `floor` (the order then certainly fails).
    fn tracked(&mut self, delta: f64, floor: f64) -> f64 {
        if self.lmax <= 2 {
            return self.exact(delta);
        }
        let mut w = [0.0f64; EXTREMUM_LMAX + 1];
        weights(self.lmax, delta, &mut w);
        let (lmax, coeffs) = (self.lmax, self.coeffs);
        let c = |l: usize, k: usize| {
            w.get(l).copied().unwrap_or(0.0) * coeffs.get(k).map_or(0.0, |c| c.to_f64())
        };
        let mut least = f64::INFINITY;
        for t in self.tracked.iter_mut().take(self.count) {
            *t = refine(lmax, c, t.0);
            least = least.min(t.1);
            if least < floor {
                break;
            }
        }
        least
    }
}

/// The smallest Cesaro order `delta` whose window ([`cesaro`] with `cutoff = lmax`)
/// makes the expansion `sum_{l,m} w_l c_{l,m} Y_{l,m}(n)` at least `floor` in every
/// direction; the window `w_0..w_lmax` is written to `window[..=lmax]` and `delta` returned.
///
/// This is Sloan's automatic deringing ("Deringing Spherical Harmonics", 2017): of a
/// one-parameter window family, the least strength that removes the negative lobes. The
/// family is the Cesaro means at the full cutoff (`delta = 0` is no window, every `w_l`,
/// `l >= 1`, decreases as `delta` grows, so a larger order is more blur; see
/// [`cesaro`] and the table in the window module docs for why it blurs less than
/// Hann, Lanczos or the heat kernel for the same guarantee). The window is applied to the
/// coefficients as given: to make the *irradiance* non-negative, pass the convolved
/// coefficients (`A_hat_l L_{l,m}`, [`irradiance::convolve`](crate::irradiance::convolve)).
///
/// Method: `delta = 0` is returned when the expansion already is `>= floor`; otherwise
/// the order is bracketed by doubling from 1 and narrowed by regula falsi (Illinois) to
/// `hi - lo <= 1e-7 hi`, `lo` failing and `hi` passing, and `hi` is returned: a window
/// `1e-7` weaker in relative order fails. The minimum over the sphere is
/// [`reconstruct::minimum`](crate::reconstruct::minimum)'s (exact for `lmax <= 2`; for
/// `3 <= lmax <= 64` the certified grid search): searched in full at order 0 and at the
/// final `hi`, and in between followed from the local minima found (up to 4 of distinct
/// values) by Newton's method; a value below the floor proves an order fails, and when the
/// final search finds a basin the tracking missed it joins the tracked ones and the
/// narrowing resumes above `hi`. The windowed mean is `c_{0,0} Y_{0,0}` for every `delta`,
/// and the minimum never exceeds the mean, so a floor at or above the mean cannot be
/// reached unless the expansion is constant. The window leaves the windowed minimum a
/// little above `floor` (within about `5e-8` of the mean for the delta lights and studio
/// scenes of `tests/reconstruct.rs`); the window is then rounded once to `T`, which in f32
/// can move the minimum by about `1e-7` of the mean, so pass a small positive floor if f32
/// results must be `>= 0` strictly.
///
/// Cost: a few full searches and a few dozen Newton runs: microseconds for `lmax <= 2`;
/// on a shared x86-64 machine under load about 3 ms at `lmax = 8` and 50 ms at `lmax = 64`
/// for a delta light (whose rings of negative lobes take turns at being the lowest). No
/// allocation; the stack holds the search's (about 3 KiB) and 65 window factors. Computed
/// in f64.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] for `lmax > 64`,
/// [`Error::BufferTooSmall`] when `coeffs` is shorter than `(lmax+1)^2` or `window` than
/// `lmax + 1`, [`Error::NonFinite`] for a non-finite coefficient or floor,
/// [`Error::Domain`] when no order up to `2^40` reaches the floor (the mean
/// `c_{0,0} Y_{0,0}` is not above `floor`).
///
/// ```
/// // A delta light's l <= 2 radiance dips to -0.143 (on the ring cos t = -1/5 about it);
/// // the least Cesaro window that removes the dip (delta = 1.5):
/// let mut c = [0.0f64; 9];
/// spharm::light::directional(2, [0.0, 0.0, 1.0], 1.0, &mut c).unwrap();
/// let mut w = [0.0f64; 3];
/// let delta = spharm::window::non_negative(2, &c, 0.0, &mut w).unwrap();
/// assert!(delta > 1.0 && w[0] == 1.0 && w[2] < w[1]);
/// spharm::window::apply(2, &mut c, &w).unwrap();
/// assert!(spharm::reconstruct::minimum(2, &c).unwrap().value >= -1e-12);
/// ```
///
/// [`cesaro`]: crate::window::cesaro
/// [`irradiance::convolve`](crate::irradiance::convolve): crate::irradiance::convolve
/// [`reconstruct::minimum`](crate::reconstruct::minimum): crate::reconstruct::minimum
/// [`Error::LmaxTooLarge`]: crate::Error::LmaxTooLarge
/// [`Error::BufferTooSmall`]: crate::Error::BufferTooSmall
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::Domain`]: crate::Error::Domain
pub fn non_negative<T: Real>(
    lmax: usize,
    coeffs: &[T],
    floor: T,
    window: &mut [T],
) -> Result<T, Error> {
    if lmax > EXTREMUM_LMAX {
        return Err(Error::LmaxTooLarge);
    }
    let coeffs = prefix(coeffs, checked_count(lmax)?)?;
    let window = prefix_mut(window, lmax + 1)?;
    if !coeffs.iter().all(|c| c.is_finite()) || !floor.is_finite() {
        return Err(Error::NonFinite);
    }
    let floor = floor.to_f64();
    let mut min = Minimum {
        lmax,
        coeffs,
        tracked: [([0.0, 0.0, 1.0], f64::INFINITY); TRACK],
        count: 0,
    };
    let delta = if min.full(0.0) >= floor {
        0.0
    } else {
        let mean = coeffs.first().map_or(0.0, |c| c.to_f64()) * crate::kernels::l2::C00;
        // Both finite (checked above).
        if mean <= floor {
            return Err(Error::Domain);
        }
        order(&mut min, floor)?
    };
    let mut w = [0.0f64; EXTREMUM_LMAX + 1];
    weights(lmax, delta, &mut w);
    for (o, &v) in window.iter_mut().zip(&w) {
        *o = T::from_f64(v);
    }
    Ok(T::from_f64(delta))
}

/// The least order whose windowed minimum is `>= floor` to a relative `1e-7` (the window
/// of order 0 fails). The orders are bracketed by doubling, then narrowed by regula falsi
/// with the Illinois modification on the tracked minimum `g(delta) - floor`, keeping
/// `lo` failing (a tracked value below the floor is a witness) and `hi` passing; the final
/// `hi` is then searched in full, and if the search finds a lower basin it joins the
/// tracked ones and the narrowing resumes above `hi`.
fn order<T: Real>(min: &mut Minimum<'_, T>, floor: f64) -> Result<f64, Error> {
    let (mut lo, mut g_lo) = (0.0, f64::NEG_INFINITY);
    let mut hi = 1.0;
    for _ in 0..16 {
        let mut g_hi = min.tracked(hi, floor) - floor;
        while g_hi < 0.0 {
            (lo, g_lo) = (hi, g_hi);
            hi *= 2.0;
            if hi > MAX_ORDER {
                return Err(Error::Domain);
            }
            g_hi = min.tracked(hi, floor) - floor;
        }
        if !g_lo.is_finite() {
            g_lo = min.tracked(lo, floor) - floor;
        }
        let mut side = 0i8;
        for _ in 0..200 {
            if hi - lo <= 1e-7 * hi {
                break;
            }
            // The secant's root, kept inside the middle of the bracket.
            let mut x = hi - g_hi * (hi - lo) / (g_hi - g_lo);
            let (a, b) = (lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo));
            if x.is_nan() || x <= a {
                x = a;
            }
            if x >= b {
                x = b;
            }
            if hi - lo <= 4e-7 * hi {
                x = 0.5 * (lo + hi);
            }
            let g = min.tracked(x, floor) - floor;
            if g >= 0.0 {
                (hi, g_hi) = (x, g);
                if side == 1 {
                    g_lo *= 0.5;
                }
                side = 1;
            } else {
                (lo, g_lo) = (x, g);
                if side == -1 {
                    g_hi *= 0.5;
                }
                side = -1;
            }
        }
        if min.full(hi) >= floor {
            return Ok(hi);
        }
        // A basin the tracking missed: hi fails; look above it.
        (lo, g_lo) = (hi, f64::NEG_INFINITY);
        hi *= 1.0 + 1e-3;
    }
    // The tracking kept missing basins: bracket and bisect on full searches alone (`lo`
    // fails a full search; the mean is above the floor, so a high enough order passes).
    while min.full(hi) < floor {
        lo = hi;
        hi *= 2.0;
        if hi > MAX_ORDER {
            return Err(Error::Domain);
        }
    }
    while hi - lo > 1e-7 * hi {
        let x = 0.5 * (lo + hi);
        if min.full(x) >= floor {
            hi = x;
        } else {
            lo = x;
        }
    }
    Ok(hi)
}
