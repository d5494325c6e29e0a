//! The basis of one direction for a range of orders, in the order the sinks of `sink` take
//! it (the weighted samples and the cube map's orbits), and, for the tests, the per-item
//! projection the image projections must reproduce.

#[cfg(test)]
use super::sink::{self, Block, Produce, Sink};
use crate::basis::recurrence::real_basis_with;
use crate::legendre::recurrence::{Ext, coefficients, column, prescale_exponent};
use crate::real::Real;
use crate::real::internals::Internals;

/// `n`, or 1 for 0: chunk sizes and divisors the callers have already checked to be
/// positive, written so that the compiler sees it too (no panic path in the C ABI).
#[cfg(test)]
#[inline(always)]
pub(super) fn nonzero(n: usize) -> usize {
    n.max(1)
}

/// Directions taken together by [`basis_lanes`] where the sums go item by item.
pub(super) const LANES: usize = 4;

/// Whether [`basis_lanes`] reproduces [`basis_orders`] at the unit direction `d` for bands
/// `0..=lmax`: away from the poles (where the column takes its polar form) and with sectoral
/// values that never leave the range where the recurrence renormalizes. Never on targets
/// without the lane kernels ([`TILED`](crate::kernels::tile::TILED) false: microcontrollers,
/// where f64 is software and the lanes' unrolled code would only take flash).
#[inline(always)]
pub(super) fn lane_ready(lmax: usize, d: [f64; 3]) -> bool {
    if !crate::kernels::tile::TILED {
        return false;
    }
    let rho2 = d[0] * d[0] + d[1] * d[1];
    // |Y_m^m| >= 0.39 rho^m; renormalization starts below 2^-256 (2 lmax log2 rho >= -500).
    d[2].abs() <= f64::POLE_X && (lmax <= 89 || lmax as f64 * libm::log2(rho2) >= -500.0)
}

/// [`basis_orders`] at `N` directions at once, each [`lane_ready`]: `emit(l, k, y)` with
/// `y[g]` the value at direction `g`, bit for bit the scalar recurrence's (the same
/// operations in the same order), the coefficients computed once for all lanes.
// Explicit lane indices: the lane loops vectorize.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
pub(super) fn basis_lanes<const N: usize>(
    lmax: usize,
    (a, b): (usize, usize),
    dirs: &[[f64; 3]; N],
    mut emit: impl FnMut(usize, usize, [f64; N]),
) {
    let z = dirs.map(|d| d[2]);
    if a == 0 {
        let (mut p1, mut p2) = ([f64::Y00; N], [0.0; N]);
        emit(0, 0, p1);
        for l in 1..=lmax {
            let [ca, cb] = coefficients::<f64>(l, 0);
            for g in 0..N {
                let ax = ca * z[g];
                let p = ax * p1[g] - cb * p2[g];
                p2[g] = p1[g];
                p1[g] = p;
            }
            emit(l, l * l + l, p1);
        }
    }
    let mut sc = [core::f64::consts::SQRT_2 * f64::Y00; N];
    let mut ss = [0.0; N];
    for m in 1..b.min(lmax + 1) {
        let [f, _] = coefficients::<f64>(m, m);
        for g in 0..N {
            let ([x, y, _], c, s) = (dirs[g], sc[g], ss[g]);
            sc[g] = f * (c * x - s * y);
            ss[g] = f * (c * y + s * x);
        }
        if m < a {
            continue;
        }
        let (mut pc, mut ps) = (sc, ss);
        let (mut qc, mut qs) = ([0.0; N], [0.0; N]);
        emit(m, m * m + 2 * m, pc);
        emit(m, m * m, ps);
        for l in m + 1..=lmax {
            let [ca, cb] = coefficients::<f64>(l, m);
            for g in 0..N {
                let ax = ca * z[g];
                let nc = ax * pc[g] - cb * qc[g];
                let ns = ax * ps[g] - cb * qs[g];
                qc[g] = pc[g];
                qs[g] = ps[g];
                pc[g] = nc;
                ps[g] = ns;
            }
            let k = l * l + l;
            emit(l, k + m, pc);
            emit(l, k - m, ps);
        }
    }
}

/// Calls `emit(l, m, Y_{l,m}(dir), Y_{l,-m}(dir))` (`0` for the second when `m == 0`) for
/// orders `a <= m < b` of bands `0..=lmax` in the canonical order of `sink`; `dir` unit.
/// Each `Y_{l,-m}` follows its `Y_{l,m}` in [`basis_orders`], whose values these are.
#[inline(always)]
pub(super) fn basis_pairs(
    lmax: usize,
    orders: (usize, usize),
    dir: [f64; 3],
    emit: impl FnMut(usize, usize, f64, f64),
) {
    basis_orders(lmax, orders, dir, pairs(0.0, emit));
}

/// The walk `emit(l, k, y)` of [`basis_orders`] or [`basis_lanes`] (`(l, +m)` then
/// `(l, -m)` for `m > 0`, `(l, 0)` alone) as `emit(l, m, Y_{l,m}, Y_{l,-m})`, `zero` for the
/// second when `m == 0`.
#[inline(always)]
pub(super) fn pairs<V: Copy>(
    zero: V,
    mut emit: impl FnMut(usize, usize, V, V),
) -> impl FnMut(usize, usize, V) {
    let mut held = zero;
    move |l, k, y| {
        let base = l * l + l;
        if k == base {
            emit(l, 0, y, zero);
        } else if k > base {
            held = y;
        } else {
            emit(l, base - k, held, y);
        }
    }
}

#[cfg(test)]
/// Items with a unit direction, a weight and `channels` values each.
pub(super) trait TexelSource<T> {
    fn for_each_texel(&self, sink: &mut impl FnMut([f64; 3], f64, &[T]));
}

/// Calls `emit(l, k, Y_k(dir))` for the ACN indices `k` (band `l`) of orders `a <= |m| < b` of bands
/// `0..=lmax`, in the canonical order of `sink` (`m`, then `l`, then `+m` before `-m`);
/// `dir` must be unit. The whole range is `basis::recurrence`'s `real_basis_with`, value for
/// value; a partial range runs the same sectoral recurrence up to `a` without columns.
#[inline(always)]
pub(super) fn basis_orders(
    lmax: usize,
    (a, b): (usize, usize),
    dir: [f64; 3],
    mut emit: impl FnMut(usize, usize, f64),
) {
    if a == 0 && b > lmax {
        // The order real_basis_with emits in: the m = 0 column, then (l, +m), (l, -m).
        real_basis_with(lmax, dir, &mut emit);
        return;
    }
    let [x, y, z] = dir;
    let u = (x * x + y * y) / (1.0 + z.abs());
    if a == 0 {
        let zonal = Ext {
            mant: [f64::Y00],
            exp: 0,
        };
        column(lmax, 0, z, u, zonal, |l, v| {
            emit(l, l * l + l, v.plain()[0])
        });
    }
    let k = prescale_exponent(x.abs().max(y.abs()));
    let (px, py) = if k == 0 {
        (x, y)
    } else {
        (x.scalbn(-k), y.scalbn(-k))
    };
    let mut sectoral = Ext {
        mant: [core::f64::consts::SQRT_2 * f64::Y00, 0.0],
        exp: 0,
    };
    for m in 1..b.min(lmax + 1) {
        let [f, _] = coefficients::<f64>(m, m);
        let [c, s] = sectoral.mant;
        sectoral.mant = [f * (c * px - s * py), f * (c * py + s * px)];
        sectoral.exp += k;
        sectoral.renormalize();
        if m >= a {
            column(lmax, m, z, u, sectoral, |l, v| {
                let [c, s] = v.plain();
                emit(l, l * l + l + m, c);
                emit(l, l * l + l - m, s);
            });
        }
    }
}

#[cfg(test)]
/// The items of a [`TexelSource`] as a producer of the outputs of `channels` channels.
struct Texels<'a, S> {
    source: &'a S,
}

#[cfg(test)]
impl<T: Real, Src: TexelSource<T>> Produce<T> for Texels<'_, Src> {
    fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
        let n = (lmax + 1) * (lmax + 1);
        self.source.for_each_texel(&mut |dir, weight, px: &[T]| {
            sink.begin();
            let px = px.get(block.c0..block.c1).unwrap_or(&[]);
            basis_orders(lmax, (block.a, block.b), dir, |_, k, y| {
                let wy = weight * y;
                for (c, p) in px.iter().enumerate() {
                    sink.add((block.c0 + c) * n + k, wy * p.to_f64());
                }
            });
        });
    }
}

#[cfg(test)]
/// Sets `out[c (lmax+1)^2 + k] = sum over items of weight * value_c * Y_k(dir)` for the
/// `channels` channels of every item (`out` holds `channels (lmax+1)^2` values), summed
/// as `sink` does for `T`.
pub(super) fn accumulate_texels<T: Real>(
    lmax: usize,
    channels: usize,
    out: &mut [T],
    texels: &impl TexelSource<T>,
) {
    sink::run(lmax, channels, out, &mut Texels { source: texels });
}
