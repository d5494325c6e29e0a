//! Streaming projection: one weighted sample at a time into a caller-owned f64 state, then
//! finalized to coefficients. For path tracers, sensors and firmware that never hold the
//! samples (or an image) in memory.
//!
//! ## Semantics
//! After samples `(d_i, v_i, w_i)` (direction, one value per channel, weight) the state
//! holds, in f64, the sample count `N`, the total weight `W = sum_i w_i` and, for channel
//! `c` and ACN index `k` of bands `0..=lmax`,
//! `S_{c,k} = sum_i w_i v_{i,c} Y_k(d_i / |d_i|)`: exactly the sums of
//! [`project_samples`](crate::project::samples) for f64 samples, formed with the same
//! operations in the same order, so [`Normalization::Sum`] reproduces it bit for bit
//! (`tests/accumulate.rs` checks l <= 20). For f32 output `project_samples` sums the same
//! terms to about 48 bits (pairs of f32, a few samples' terms added in f64 first) and
//! rounds once, as this state is rounded once: the same f32 values in the tests, at most an
//! ulp apart in general. The other normalizations are the
//! usual Monte-Carlo estimators of `integral f Y_k`:
//!
//! | [`Normalization`] | result | for samples with |
//! |---|---|---|
//! | `Sum` | `S` | weights that are already solid angles (`4 pi / N`, texel areas, ...) |
//! | `PerSample` | `S / N` | `w_i = 1 / pdf(d_i)` (importance sampling) |
//! | `UniformSphere` | `4 pi S / N` | uniform directions, `w_i = 1` |
//! | `TotalWeight` | `4 pi S / W` | any positive weights proportional to solid angle (normalized so they sum to `4 pi`) |
//!
//! ## State layout
//! `accumulator_len(lmax, channels) = 2 + channels (lmax+1)^2` f64 values:
//! `[N, W, S_{0,0}, .., S_{0,n-1}, S_{1,0}, ..]`, channel-major (`n = (lmax+1)^2`). A zeroed
//! buffer is an empty accumulator. Two states of the same shape merge by adding them
//! element by element ([`Accumulator::merge`]), so samples can be split over threads,
//! cores or frames. The state is plain numbers: it can be stored, sent and resumed
//! ([`Accumulator::resume`]).
//!
//! Cost per sample: one basis evaluation (`O(lmax^2)`, no trigonometry) and `channels`
//! multiply-adds per coefficient. No allocation, no scratch beyond a few scalars.

use crate::basis::{normalize, recurrence::real_basis_with};
use crate::error::{Error, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;

/// `4 pi`.
const FOUR_PI: f64 = 12.566_370_614_359_172;

/// How [`Accumulator::finish`] scales the sums `S` (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Normalization {
    /// `S` as accumulated: equal to [`project_samples`](crate::project::samples) on the same
    /// samples and weights.
    Sum,
    /// `S / N`: the Monte-Carlo estimate for weights `1 / pdf(d_i)`.
    PerSample,
    /// `4 pi S / N`: the Monte-Carlo estimate for uniform directions with unit weights.
    UniformSphere,
    /// `4 pi S / W`: the weights rescaled to sum to the sphere's solid angle.
    TotalWeight,
}

/// The length of an accumulator state for `channels` channels of bands `0..=lmax`:
/// `2 + channels (lmax+1)^2`, or `None` when that overflows or `lmax > LMAX_LIMIT`.
///
/// [`LMAX_LIMIT`]: crate::LMAX_LIMIT
///
/// ```
/// assert_eq!(spharm::project::accumulator_len(2, 3), Some(29));
/// assert_eq!(spharm::project::accumulator_len(0, 1), Some(3));
/// ```
#[must_use]
pub const fn accumulator_len(lmax: usize, channels: usize) -> Option<usize> {
    if lmax > crate::LMAX_LIMIT {
        return None;
    }
    let Some(n) = crate::index::count(lmax) else {
        return None;
    };
    let Some(s) = n.checked_mul(channels) else {
        return None;
    };
    s.checked_add(2)
}

/// A streaming projection of weighted samples onto bands `0..=lmax` of `channels`
/// channels, over a caller-provided f64 state (module docs give its layout).
///
/// ```
/// use spharm::project::{Accumulator, Normalization};
/// let mut state = [0.0f64; 2 + 4]; // lmax 1, one channel
/// let mut acc = Accumulator::new(1, 1, &mut state).unwrap();
/// acc.add([0.0f32, 0.0, 1.0], &[1.0], 1.0).unwrap();
/// acc.add([0.0f32, 0.0, -1.0], &[1.0], 1.0).unwrap();
/// let mut c = [0.0f32; 4];
/// acc.finish(Normalization::Sum, &mut c).unwrap();
/// assert!(c[2].abs() < 1e-7); // the two z terms cancel, as in project_samples
/// assert_eq!(acc.count(), 2);
/// ```
#[derive(Debug)]
pub struct Accumulator<'a> {
    lmax: usize,
    channels: usize,
    n: usize,
    state: &'a mut [f64],
}

impl<'a> Accumulator<'a> {
    /// An empty accumulator over the first [`accumulator_len`]`(lmax, channels)` elements
    /// of `state`, which are zeroed.
    ///
    /// # Errors
    /// Nothing is written on error. [`Error::Domain`] for `channels == 0`;
    /// [`Error::LmaxTooLarge`]; [`Error::BufferTooSmall`] when `state` is shorter than
    /// [`accumulator_len`].
    pub fn new(lmax: usize, channels: usize, state: &'a mut [f64]) -> Result<Self, Error> {
        let acc = Self::resume(lmax, channels, state)?;
        acc.state.fill(0.0);
        Ok(acc)
    }

    /// An accumulator continuing from the state in `state` (as left by earlier calls, a
    /// stored copy, or zeros for an empty one). The state is not checked beyond its length.
    ///
    /// # Errors
    /// As [`Accumulator::new`].
    pub fn resume(lmax: usize, channels: usize, state: &'a mut [f64]) -> Result<Self, Error> {
        if channels == 0 {
            return Err(Error::Domain);
        }
        let n = checked_count(lmax)?;
        let len = accumulator_len(lmax, channels).ok_or(Error::LmaxTooLarge)?;
        let state = prefix_mut(state, len)?;
        Ok(Accumulator {
            lmax,
            channels,
            n,
            state,
        })
    }

    /// The band limit.
    #[must_use]
    pub fn lmax(&self) -> usize {
        self.lmax
    }

    /// The number of channels.
    #[must_use]
    pub fn channels(&self) -> usize {
        self.channels
    }

    /// The number of samples added (merged ones included).
    #[must_use]
    pub fn count(&self) -> u64 {
        self.state.first().map_or(0, |&c| c as u64)
    }

    /// The sum of the weights of the samples added.
    #[must_use]
    pub fn total_weight(&self) -> f64 {
        self.state.get(1).copied().unwrap_or(0.0)
    }

    /// The state: `[N, W, S...]` (module docs).
    #[must_use]
    pub fn state(&self) -> &[f64] {
        self.state
    }

    /// Adds one sample: `S_{c,k} += weight * value[c] * Y_k(dir / |dir|)` in f64 for every
    /// channel `c` and `k`, `N += 1`, `W += weight`.
    ///
    /// # Errors
    /// Nothing changes on error. [`Error::BufferTooSmall`] when `value` has fewer than
    /// `channels` elements; [`Error::ZeroVector`] or [`Error::NonFinite`] for an invalid
    /// `dir`; [`Error::NonFinite`] for a NaN or infinite value or weight;
    /// [`Error::Overflow`] when a sum of the state (or `W`) would leave the f64 range
    /// (possible only for f64 samples near 1e291 or more, which are then checked in a
    /// first pass before anything changes).
    pub fn add<T: Real>(&mut self, dir: [T; 3], value: &[T], weight: T) -> Result<(), Error> {
        let value = crate::error::prefix(value, self.channels)?;
        normalize(dir)?;
        if !weight.is_finite() || !value.iter().all(|v| v.is_finite()) {
            return Err(Error::NonFinite);
        }
        let u = normalize(dir.map(|c| c.to_f64()))?;
        let w = weight.to_f64();
        let (lmax, n) = (self.lmax, self.n);
        let [count, total, sums @ ..] = &mut *self.state else {
            return Err(Error::BufferTooSmall {
                needed: 2,
                got: self.state.len(),
            });
        };
        let new_total = *total + w;
        if total.is_finite() && !new_total.is_finite() {
            return Err(Error::Overflow);
        }
        // |w v y| <= |w| max |v| sqrt((2 lmax + 1)/(4 pi)): small enough, no sum can overflow.
        let bound = w.abs() * crate::range::max_abs(value) * crate::range::basis_bound(lmax);
        if !crate::range::absorbed::<f64>(bound) && !add_pass(lmax, n, u, w, value, sums, false) {
            return Err(Error::Overflow);
        }
        *count += 1.0;
        *total = new_total;
        add_pass(lmax, n, u, w, value, sums, true);
        Ok(())
    }

    /// Adds the state of `other` (samples accumulated separately, same `lmax` and
    /// `channels`) to this one: the result is the accumulator of both sample sets, up to
    /// the order of the f64 additions.
    ///
    /// # Errors
    /// Nothing changes on error. [`Error::Domain`] when the band limits or channel counts
    /// differ; [`Error::Overflow`] as [`Accumulator::merge_state`].
    ///
    /// ```
    /// use spharm::project::{Accumulator, Normalization};
    /// let (mut a, mut b) = ([0.0; 6], [0.0; 6]);
    /// let mut left = Accumulator::new(1, 1, &mut a).unwrap();
    /// let mut right = Accumulator::new(1, 1, &mut b).unwrap();
    /// left.add([1.0f64, 0.0, 0.0], &[2.0], 0.5).unwrap();
    /// right.add([0.0f64, 1.0, 0.0], &[1.0], 0.5).unwrap();
    /// left.merge(&right).unwrap();
    /// assert_eq!((left.count(), left.total_weight()), (2, 1.0));
    /// ```
    pub fn merge(&mut self, other: &Accumulator<'_>) -> Result<(), Error> {
        if other.lmax != self.lmax || other.channels != self.channels {
            return Err(Error::Domain);
        }
        self.merge_state(other.state)
    }

    /// Adds a raw state of the same `lmax` and `channels` (from another thread, a file or
    /// the C API) to this one, as [`Accumulator::merge`] does.
    ///
    /// # Errors
    /// Nothing changes on error. [`Error::BufferTooSmall`] when `other` is shorter than
    /// [`accumulator_len`]; [`Error::Overflow`] when a sum of finite values does not fit
    /// f64.
    pub fn merge_state(&mut self, other: &[f64]) -> Result<(), Error> {
        let other = crate::error::prefix(other, self.state.len())?;
        if !crate::coeffs::add_fits(self.state, other) {
            return Err(Error::Overflow);
        }
        crate::coeffs::add(self.state, other);
        Ok(())
    }

    /// Writes the coefficients, channel-major `out[c (lmax+1)^2 + k]`, scaled as `norm`
    /// says (module docs). The state is unchanged, so more samples may follow.
    ///
    /// # Errors
    /// Nothing is written on error. [`Error::BufferTooSmall`] when `out` is shorter than
    /// `channels (lmax+1)^2`; [`Error::Domain`] for `PerSample` or `UniformSphere` with no
    /// samples, or `TotalWeight` with a total weight that is zero or not finite;
    /// [`Error::Overflow`] when a result does not fit `T` (or the state holds a NaN or
    /// infinity).
    ///
    /// Accuracy: `Sum` is the f64 sums rounded once to `T`; the others add one rounding of
    /// the f64 scale factor.
    pub fn finish<T: Real>(&self, norm: Normalization, out: &mut [T]) -> Result<(), Error> {
        finish_sums(self.channels * self.n, self.state, norm, out)
    }
}

/// One pass of [`Accumulator::add`] over the sums `S` (`channels` blocks of `n`): adds the
/// sample (`write`), or only checks that every sum stays finite (returned).
#[inline(always)]
fn add_pass<T: Real>(
    lmax: usize,
    n: usize,
    u: [f64; 3],
    w: f64,
    value: &[T],
    sums: &mut [f64],
    write: bool,
) -> bool {
    let mut fits = true;
    real_basis_with(lmax, u, |_, k, y| {
        for (c, &v) in value.iter().enumerate() {
            // The same product as project_samples: (w v) y.
            if let Some(s) = sums.get_mut(c * n + k) {
                let next = *s + w * v.to_f64() * y;
                if write {
                    *s = next;
                } else {
                    // A sum that is already NaN or infinite is not checked.
                    fits &= next.is_finite() || !s.is_finite();
                }
            }
        }
    });
    fits
}

/// Finalizes a raw accumulator state (`[N, W, S...]`, module docs) of `channels` channels
/// of bands `0..=lmax` without borrowing it mutably: [`Accumulator::finish`] for states
/// held read-only (the C API, a received copy).
///
/// # Errors
/// As [`Accumulator::finish`], plus [`Error::Domain`] for `channels == 0`,
/// [`Error::LmaxTooLarge`], and [`Error::BufferTooSmall`] when `state` is shorter than
/// [`accumulator_len`].
///
/// ```
/// use spharm::project::Normalization;
/// let state = [2.0, 8.0, 3.0]; // lmax 0, one channel: N = 2, W = 8, S_00 = 3
/// let mut out = [0.0f64];
/// spharm::internal::accumulate_finish(0, 1, &state, Normalization::TotalWeight, &mut out).unwrap();
/// assert!((out[0] - 3.0 * 4.0 * core::f64::consts::PI / 8.0).abs() < 1e-15);
/// ```
pub fn accumulate_finish<T: Real>(
    lmax: usize,
    channels: usize,
    state: &[f64],
    norm: Normalization,
    out: &mut [T],
) -> Result<(), Error> {
    if channels == 0 {
        return Err(Error::Domain);
    }
    let n = checked_count(lmax)?;
    let len = accumulator_len(lmax, channels).ok_or(Error::LmaxTooLarge)?;
    let state = crate::error::prefix(state, len)?;
    finish_sums(channels * n, state, norm, out)
}

/// The scaling and checked write of [`Accumulator::finish`]; `state` has `2 + total` values.
fn finish_sums<T: Real>(
    total: usize,
    state: &[f64],
    norm: Normalization,
    out: &mut [T],
) -> Result<(), Error> {
    // The value checks come before the length check of `out`, so a caller can probe them
    // with an empty `out` (the C API does, to leave its output untouched on error).
    let count = state.first().copied().unwrap_or(0.0);
    let factor = match norm {
        Normalization::Sum => 1.0,
        Normalization::PerSample | Normalization::UniformSphere if count <= 0.0 => {
            return Err(Error::Domain);
        }
        Normalization::PerSample => 1.0 / count,
        Normalization::UniformSphere => FOUR_PI / count,
        Normalization::TotalWeight => {
            let w = state.get(1).copied().unwrap_or(0.0);
            if w == 0.0 || !w.is_finite() {
                return Err(Error::Domain);
            }
            FOUR_PI / w
        }
    };
    let sums = state.get(2..).unwrap_or(&[]);
    let value = |s: f64| {
        T::from_f64(if norm == Normalization::Sum {
            s
        } else {
            s * factor
        })
    };
    if !sums.iter().all(|&s| value(s).is_finite()) {
        return Err(Error::Overflow);
    }
    let out = prefix_mut(out, total)?;
    for (o, &s) in out.iter_mut().zip(sums) {
        *o = value(s);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_pi_is_correctly_rounded() {
        assert_eq!(FOUR_PI, 4.0 * core::f64::consts::PI);
    }

    #[test]
    fn bad_shapes_are_errors() {
        let mut s = [1.0f64; 10];
        assert_eq!(
            Accumulator::new(1, 0, &mut s).map(|_| ()),
            Err(Error::Domain)
        );
        let r = Accumulator::new(2, 1, &mut s).map(|_| ());
        assert_eq!(
            r,
            Err(Error::BufferTooSmall {
                needed: 11,
                got: 10
            })
        );
        assert_eq!(s, [1.0; 10]);
        assert_eq!(accumulator_len(crate::LMAX_LIMIT + 1, 1), None);
        assert_eq!(accumulator_len(3, usize::MAX), None);
    }
}
