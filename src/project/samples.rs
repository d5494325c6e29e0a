//! Projection of weighted samples: `f_k = sum_i w_i f(w_i) Y_k(w_i)`, summed in f64.

use super::sink::{self, Block, Produce, Sink};
use super::texels::basis_orders;
use crate::basis::normalize;
use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;

/// Projects weighted samples: `out[k] = sum_i weights[i] values[i] Y_k(dirs[i] / |dirs[i]|)`,
/// accumulated in f64. For Monte-Carlo estimates with uniform directions pass
/// `weights[i] = 4 pi / count`; with importance sampling, `1 / (count pdf_i)`.
///
/// Cost: one basis evaluation per sample, `O(lmax^2)`, summed in `out` itself (f64); f32
/// outputs are summed as pairs of f32 (about 48 bits) in several passes over the samples,
/// each evaluating the basis for a range of orders only (module `sink`).
///
/// # Errors
/// Nothing is written on error. [`Error::BufferTooSmall`] when `values` or `weights` is
/// shorter than `dirs`, or `out` than `(lmax+1)^2`; [`Error::NonFinite`] or
/// [`Error::ZeroVector`] for an invalid sample.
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
    let out = prefix_mut(out, n)?;
    let values = prefix(values, dirs.len())?;
    let weights = prefix(weights, dirs.len())?;
    for ((&d, &v), &w) in dirs.iter().zip(values).zip(weights) {
        normalize(d)?;
        if !v.is_finite() || !w.is_finite() {
            return Err(Error::NonFinite);
        }
    }
    sink::run(
        lmax,
        1,
        out,
        &mut Samples {
            dirs,
            values,
            weights,
        },
    );
    Ok(())
}

/// Weighted samples as a producer (every sample checked by the caller).
struct Samples<'a, T> {
    dirs: &'a [[T; 3]],
    values: &'a [T],
    weights: &'a [T],
}

impl<T: Real> Produce<T> for Samples<'_, T> {
    fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
        for ((&d, &v), &w) in self.dirs.iter().zip(self.values).zip(self.weights) {
            let Ok(u) = normalize(d.map(|c| c.to_f64())) else {
                continue;
            };
            sink.begin();
            // The same product as the streaming accumulator: (w v) y.
            let wv = w.to_f64() * v.to_f64();
            basis_orders(lmax, (block.a, block.b), u, |_, k, y| sink.add(k, wv * y));
        }
    }
}
