//! Projection of weighted samples: `f_k = sum_i w_i f(w_i) Y_k(w_i)`, summed in f64.

use super::sink::{self, Block, Produce, Sink};
use super::texels::{LANES, basis_lanes, basis_orders, lane_ready};
use crate::basis::normalize;
use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;

/// Projects weighted samples: `out[k] = sum_i weights[i] values[i] Y_k(dirs[i] / |dirs[i]|)`,
/// accumulated in f64. For Monte-Carlo estimates with uniform directions pass
/// `weights[i] = 4 pi / count`; with importance sampling, `1 / (count pdf_i)`.
///
/// Cost: one basis evaluation per sample, `O(count lmax^2)`, four samples at a time sharing
/// the recurrence's coefficients, summed in `out` itself (f64, sample by sample: the
/// streaming accumulator's sums bit for bit); f32 outputs are summed as pairs of f32 (about
/// 48 bits) in a few passes over the samples, each evaluating the basis for a range of
/// orders only (module `sink`), on hosts sixteen samples per update of a pair. Measured on
/// a shared x86-64 machine, 65536 samples: 4.7 ms (f64) and 5.6 ms (f32) at `lmax = 8`;
/// 0.13 s and 0.28 s at `lmax = 64`.
///
/// # Errors
/// Nothing is written on error. [`Error::BufferTooSmall`] when `values` or `weights` is
/// shorter than `dirs`, or `out` than `(lmax+1)^2`; [`Error::NonFinite`] or
/// [`Error::ZeroVector`] for an invalid sample; [`Error::Overflow`] when finite samples give
/// a coefficient beyond the type's range: when `sum |w_i v_i| sqrt((2 lmax + 1)/(4 pi))`
/// exceeds half the largest finite value, the samples are visited once more per window of
/// 64 outputs without writing, and the error is returned when the terms
/// `|w_i v_i Y_k(dirs[i])|` of some output sum beyond half the largest finite value (a
/// coefficient that fits only by cancellation of such terms included).
///
/// ```
/// let dirs = [[0.0f64, 0.0, 1.0], [0.0, 0.0, -1.0]];
/// let mut c = [0.0; 4];
/// spharm::project::samples(1, &dirs, &[1.0, 1.0], &[1.0, 1.0], &mut c).unwrap();
/// assert!(c[2].abs() < 1e-16); // the two z terms cancel
/// ```
pub fn samples<T: Real>(
    lmax: usize,
    dirs: &[[T; 3]],
    values: &[T],
    weights: &[T],
    out: &mut [T],
) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    prefix_mut(out, n)?;
    samples_into(lmax, dirs, values, weights, |k| prefix_mut(out, k))
}

/// [`samples`] with the output obtained only once every check has passed:
/// `out((lmax+1)^2)` is called once, then written in full. This is how the C ABI keeps a
/// caller's buffer untouched on error.
///
/// # Errors
/// As [`samples`], and whatever `out` returns.
#[doc(hidden)]
pub fn samples_into<'a, T: Real>(
    lmax: usize,
    dirs: &[[T; 3]],
    values: &[T],
    weights: &[T],
    out: impl FnOnce(usize) -> Result<&'a mut [T], Error>,
) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    let values = prefix(values, dirs.len())?;
    let weights = prefix(weights, dirs.len())?;
    // sum_i |w_i v_i|, which with max |Y| bounds every term sum of every output.
    let mut total = 0.0f64;
    for ((&d, &v), &w) in dirs.iter().zip(values).zip(weights) {
        normalize(d)?;
        if !v.is_finite() || !w.is_finite() {
            return Err(Error::NonFinite);
        }
        total += (w.to_f64() * v.to_f64()).abs();
    }
    let mut samples = Samples {
        dirs,
        values,
        weights,
    };
    if !crate::range::fits::<T>(total * crate::range::basis_bound(lmax))
        && !sink::in_range::<T>(lmax, 1, &mut samples)
    {
        return Err(Error::Overflow);
    }
    let out = prefix_mut(out(n)?, n)?;
    sink::run(lmax, 1, out, &mut samples);
    Ok(())
}

/// Weighted samples as a producer (every sample checked by the caller).
struct Samples<'a, T> {
    dirs: &'a [[T; 3]],
    values: &'a [T],
    weights: &'a [T],
}

/// Samples taken together where the sink may add their terms in f64 first (the f32
/// pairs): the more, the fewer updates of the pairs, which cost more than a term.
const WIDE: usize = 16;

impl<T: Real> Produce<T> for Samples<'_, T> {
    /// Samples [`LANES`] at a time where [`lane_ready`] for sinks that sum item by item (f64
    /// outputs: each lane added to each output in sample order, so the sums are those of one
    /// sample at a time), [`WIDE`] at a time for the others (f32 outputs: the lanes' terms
    /// summed in f64 first), the same basis values either way; one at a time elsewhere.
    fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
        // Microcontrollers have no lanes (`lane_ready` is false): no wide group on their stack.
        if S::IN_ORDER || !crate::kernels::tile::TILED {
            self.produce_by::<LANES, S>(lmax, block, sink);
        } else {
            self.produce_by::<WIDE, S>(lmax, block, sink);
        }
    }
}

impl<T: Real> Samples<'_, T> {
    /// [`Produce::produce`] with `N` lane-ready samples at a time.
    fn produce_by<const N: usize, S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
        let orders = (block.a, block.b);
        let mut group = [([0.0f64; 3], 0.0f64); N];
        let mut held = 0;
        let one = |sink: &mut S, u: [f64; 3], wv: f64| {
            sink.begin();
            basis_orders(lmax, orders, u, |_, k, y| sink.add(k, wv * y));
        };
        for ((&d, &v), &w) in self.dirs.iter().zip(self.values).zip(self.weights) {
            let Ok(u) = normalize(d.map(|c| c.to_f64())) else {
                continue;
            };
            // The same product as the streaming accumulator: (w v) y.
            let wv = w.to_f64() * v.to_f64();
            if !lane_ready(lmax, u) {
                for &(gu, gw) in group.iter().take(held) {
                    one(sink, gu, gw);
                }
                held = 0;
                one(sink, u, wv);
                continue;
            }
            if let Some(slot) = group.get_mut(held) {
                *slot = (u, wv);
            }
            held += 1;
            if held == N {
                held = 0;
                let dirs = group.map(|(u, _)| u);
                let wv = group.map(|(_, w)| w);
                // One output at a time, its lanes in sample order (the output's place in
                // the pass's sequence is the same for every lane).
                sink.begin();
                basis_lanes(lmax, orders, &dirs, |_, k, y| {
                    if S::IN_ORDER {
                        let at = sink.mark();
                        for g in 0..N {
                            sink.seek(at);
                            sink.add(k, wv[g] * y[g]);
                        }
                    } else {
                        let mut t = 0.0;
                        for g in 0..N {
                            t += wv[g] * y[g];
                        }
                        sink.add(k, t);
                    }
                });
            }
        }
        for &(gu, gw) in group.iter().take(held) {
            one(sink, gu, gw);
        }
    }
}
