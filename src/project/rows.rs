//! Equirectangular projection by rows: the pixel grid is separable.
//!
//! Every pixel of row `j` sits at the same polar angle `t_j` with the same exact solid angle
//! `w_j = (2 pi / W) (cos t_j - cos t_{j+1})`, and `Y_{l,+-m}(t, p) = Nbar_l^m(cos t)
//! (cos m p, sin m p)` (`Nbar_l^m` the real basis at `p = 0`, MATH.md (25)), so
//!
//! ```text
//! f_{l,+m} = sum_j w_j Nbar_l^m(cos t_j) C_{j,m},   C_{j,m} = sum_i f(i, j) cos(m p_i)
//! f_{l,-m} = sum_j w_j Nbar_l^m(cos t_j) S_{j,m},   S_{j,m} = sum_i f(i, j) sin(m p_i)
//! ```
//!
//! The per-pixel work is the row's Fourier sums `C_{j,m}`, `S_{j,m}` for `m = 0..=lmax`:
//! `O(lmax)` multiply-adds per pixel and channel instead of a basis evaluation (`O(lmax^2)`).
//! The basis enters once per row. This is the same pixel-centre rule with the same weights
//! as the per-pixel sum, regrouped, so both agree to rounding.
//!
//! Two more savings: the azimuths are symmetric, `p_{W-1-i} = -p_i`, so a row is folded
//! into `e_i = f(i) + f(W-1-i)` (for the cosines) and `d_i = f(i) - f(W-1-i)` (for the
//! sines) and only the left half of the columns is visited; and `cos(m p_i)`, `sin(m p_i)`
//! come from a table of `CHUNK` column offsets rotated to each chunk of columns, then by
//! complex multiplication from one order to the next (no trigonometry per pixel, no error
//! growth along the row beyond one rotation per chunk). Sums run in f64 lanes of
//! [`LANES`] columns, which the compiler maps to SIMD registers at baseline SSE2.
//!
//! Stack, whatever the image size or `lmax`: two order tables of `2 CHUNK + 4` f64 (576
//! bytes), the lane sums of one sweep (`2 MB C LANES` f64, at most 384 bytes) and the
//! kernel's spills: under 2 KiB for the sweep's frame on x86-64 (measured), besides the
//! caller's 2 KiB of output accumulators.

use super::ring::Ring;
use super::sink::{Block, Produce, Sink};
use crate::real::Real;

/// Columns per chunk of the azimuth table.
pub(super) const CHUNK: usize = 16;
/// f64 lanes per column sum: columns processed together (two f64 fill an SSE2 register).
const LANES: usize = 2;
/// Orders per sweep of the image: each sweep computes `MB` consecutive orders.
const MB: usize = 3;

/// `(cos, sin)` pairs in lanes.
type Lanes = [f64; LANES];

/// `(a + i b)(c + i d)`, on pairs `(cos, sin)`.
#[inline(always)]
fn rot(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.1 * b.0 + a.0 * b.1)
}

/// The azimuth tables of one order `m`: `cos, sin(m r dp)` for the `CHUNK` offsets `r`,
/// `cos, sin(m p_0)` at the first column and the step `m CHUNK dp` from chunk to chunk.
struct Order {
    offset: [[f64; CHUNK]; 2],
    start: (f64, f64),
    step: (f64, f64),
}

impl Order {
    /// The tables of order `m` for `width` columns of `dp = 2 pi / width`.
    fn new(m: usize, width: usize) -> Self {
        let dp = 2.0 * core::f64::consts::PI / width as f64;
        let (mut cos, mut sin) = ([0.0; CHUNK], [0.0; CHUNK]);
        let used = CHUNK.min(width / 2 + 1);
        for (r, (c, s)) in cos.iter_mut().zip(&mut sin).enumerate().take(used) {
            (*s, *c) = libm::sincos((m * r) as f64 * dp);
        }
        let offset = [cos, sin];
        // m p_0 = m (-pi + dp/2): cos and sin of m dp/2 with the sign (-1)^m (exact).
        let (s, c) = libm::sincos(m as f64 * 0.5 * dp);
        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
        let (ss, cs) = libm::sincos((m * CHUNK) as f64 * dp);
        Order {
            offset,
            start: (sign * c, sign * s),
            step: (cs, ss),
        }
    }
}

/// The row sums of one sweep: `[cos, sin][order - m0][channel]`, lanes summed.
pub(super) type RowSums<const C: usize> = [[[f64; C]; MB]; 2];

/// The pixel value of column `k` of a group, channel `c` (`S == 0`: runtime `stride`,
/// channel offset `c0`; otherwise `S` channels per pixel from channel 0).
#[inline(always)]
fn load<T: Real, const S: usize>(group: &[T], k: usize, c: usize, stride: usize, c0: usize) -> f64 {
    let i = if S == 0 {
        k * stride + c0 + c
    } else {
        k * S + c
    };
    group.get(i).map_or(0.0, |v| v.to_f64())
}

/// Adds one group of up to `LANES` column pairs to the lane sums: `lp` holds the left
/// columns (ascending), `rp` their mirrors (`n` columns in memory order, so lane `k` pairs
/// with `rp`'s column `n - 1 - k`); `at` is the phase of the chunk start for order 1 and
/// order `m0`, `off` the offsets of these columns (`[cos 1, sin 1, cos m0, sin m0]`).
/// Missing lanes (a short group) read as zero and add nothing.
// Explicit lane indices are the point: the compiler turns each lane loop into SIMD.
#[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
#[inline(always)]
fn add_group<T: Real, const C: usize, const S: usize, const Z: bool>(
    lp: &[T],
    rp: &[T],
    n: usize,
    stride: usize,
    c0: usize,
    at: [(f64, f64); 2],
    off: [&[f64]; 4],
    acc: &mut [[[Lanes; C]; MB]; 2],
) {
    let mut e = [[0.0f64; LANES]; C];
    let mut d = [[0.0f64; LANES]; C];
    let mut c1 = [0.0f64; LANES];
    let mut s1 = [0.0f64; LANES];
    let mut cm = [1.0f64; LANES];
    let mut sm = [0.0f64; LANES];
    let g = |t: &[f64], k: usize| t.get(k).copied().unwrap_or(0.0);
    for k in 0..LANES {
        for c in 0..C {
            let a = load::<T, S>(lp, k, c, stride, c0);
            let b = if k < n {
                load::<T, S>(rp, n - 1 - k, c, stride, c0)
            } else {
                0.0
            };
            e[c][k] = a + b;
            d[c][k] = a - b;
        }
        (c1[k], s1[k]) = rot(at[0], (g(off[0], k), g(off[1], k)));
        if !Z {
            (cm[k], sm[k]) = rot(at[1], (g(off[2], k), g(off[3], k)));
        }
    }
    for mi in 0..MB {
        let zero = Z && mi == 0;
        for c in 0..C {
            for k in 0..LANES {
                if zero {
                    acc[0][mi][c][k] += e[c][k];
                } else {
                    acc[0][mi][c][k] += e[c][k] * cm[k];
                    acc[1][mi][c][k] += d[c][k] * sm[k];
                }
            }
        }
        if mi + 1 < MB {
            for k in 0..LANES {
                (cm[k], sm[k]) = if zero {
                    (c1[k], s1[k])
                } else {
                    rot((cm[k], sm[k]), (c1[k], s1[k]))
                };
            }
        }
    }
}

/// The folded Fourier sums of one row for orders `m0..m0 + MB` and `C` channels:
/// `[cos, sin][m - m0][c]`.
///
/// `row` holds `width` pixels of `stride` values (`S` instead when non-zero, reading
/// channels `0..C`); with `S == 0` channels `c0..c0 + C` are read. `Z` says `m0 == 0`
/// (order 0 needs no trigonometry and has no sine; `first` is then unused); `one` is the
/// table of order 1, `first` of order `m0`.
#[inline(always)]
fn row_sums<T: Real, const C: usize, const S: usize, const Z: bool>(
    row: &[T],
    width: usize,
    stride: usize,
    c0: usize,
    one: &Order,
    first: &Order,
) -> RowSums<C> {
    let stride = if S == 0 { stride.max(1) } else { S };
    let half = width / 2;
    let left = row.get(..half * stride).unwrap_or(&[]);
    let right = row
        .get((width - half) * stride..width * stride)
        .unwrap_or(&[]);
    let mut acc = [[[[0.0f64; LANES]; C]; MB]; 2];
    let (mut at1, mut atm) = (one.start, first.start);
    let tables = [
        &one.offset[0],
        &one.offset[1],
        &first.offset[0],
        &first.offset[1],
    ];
    // Sizes that cannot be zero, in a form the optimizer sees (no panic path).
    let (chunk, group) = ((CHUNK * stride).max(1), (LANES * stride).max(1));
    for (lc, rc) in left.chunks(chunk).zip(right.rchunks(chunk)) {
        let at = [at1, atm];
        let lg = lc.chunks_exact(group);
        let rg = rc.rchunks_exact(group);
        let (lrem, rrem) = (lg.remainder(), rg.remainder());
        let mut offs = tables.map(|t| t.chunks_exact(LANES));
        let mut r = 0;
        for (lp, rp) in lg.zip(rg) {
            let off = [0, 1, 2, 3].map(|i| offs[i].next().unwrap_or(&[]));
            add_group::<T, C, S, Z>(lp, rp, LANES, stride, c0, at, off, &mut acc);
            r += LANES;
        }
        // The chunk's last columns, one at a time (their mirrors lead `rrem`, reversed).
        for (lp, rp) in lrem.chunks_exact(stride).zip(rrem.rchunks_exact(stride)) {
            let off = tables.map(|t| t.get(r..r + 1).unwrap_or(&[]));
            add_group::<T, C, S, Z>(lp, rp, 1, stride, c0, at, off, &mut acc);
            r += 1;
        }
        at1 = rot(at1, one.step);
        atm = rot(atm, first.step);
    }
    let mut sums = [[[0.0f64; C]; MB]; 2];
    for (s, a) in sums.iter_mut().flatten().zip(acc.iter().flatten()) {
        for (sc, ac) in s.iter_mut().zip(a) {
            *sc = ac.iter().sum();
        }
    }
    // The middle column of an odd width is at p = 0: cos(m p) = 1, sin(m p) = 0.
    if width % 2 == 1 {
        let mid = row.get(half * stride..).unwrap_or(&[]);
        for s in sums[0].iter_mut() {
            for (c, v) in s.iter_mut().enumerate() {
                *v += load::<T, S>(mid, 0, c, stride, c0);
            }
        }
    }
    sums
}

/// The image geometry one projection sweeps: pixels row-major, `stride` values a pixel.
#[derive(Clone, Copy)]
pub(super) struct Image<'a, T> {
    pub pixels: &'a [T],
    pub width: usize,
    pub height: usize,
    pub channels: usize,
}

/// Row pairs per tile: the tile's rows are read once per sweep of orders (from cache on
/// hosts), and the azimuth tables are computed once per tile and sweep.
const TILE: usize = 8;

/// Adds the projection of `image` for orders `a..b` and `C` channels from `c0` (stride `S`,
/// or the image's channel count when `S == 0`) to `sink`, in the canonical order.
// Not inlined: one instantiation's frame is live at a time (bounded stack).
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn sweep<T: Real, const C: usize, const S: usize>(
    lmax: usize,
    image: Image<'_, T>,
    c0: usize,
    (a, b): (usize, usize),
    sink: &mut impl Sink,
) {
    let Image {
        pixels,
        width,
        height,
        channels,
    } = image;
    let pi = core::f64::consts::PI;
    let dphi = 2.0 * pi / width as f64;
    let dtheta = pi / height as f64;
    let sin_half = libm::sin(0.5 * dtheta);
    let row_len = (width * channels).max(1);
    let row = |j: usize| pixels.get(j * row_len..(j + 1) * row_len).unwrap_or(&[]);
    let one = Order::new(1, width);
    let pairs = height.div_ceil(2);
    let mut start = 0;
    while start < pairs {
        let end = (start + TILE).min(pairs);
        let mut rings = [Ring::new(0.0, 1.0, 0.0); TILE];
        for (r, ring) in rings.iter_mut().enumerate().take(end - start) {
            let theta = dtheta * ((start + r) as f64 + 0.5);
            let (st, ct) = libm::sincos(theta);
            // cos t_j - cos t_{j+1} = 2 sin(t_centre) sin(dt/2), without cancellation.
            *ring = Ring::new(ct, st, dphi * 2.0 * st * sin_half);
            ring.advance_to(a);
        }
        let mut m0 = a;
        while m0 < b {
            let first = Order::new(m0.max(1), width);
            let block = sink.mark();
            let mut next = block;
            for (r, ring) in rings.iter_mut().enumerate().take(end - start) {
                let (j, mirror) = (start + r, height - 1 - (start + r));
                let sums = |j: usize| {
                    if m0 == 0 {
                        row_sums::<T, C, S, true>(row(j), width, channels, c0, &one, &one)
                    } else {
                        row_sums::<T, C, S, false>(row(j), width, channels, c0, &one, &first)
                    }
                };
                let top = sums(j);
                // The middle row of an odd height (z = 0) has no mirror: it is its own
                // even part (its odd bands vanish there).
                let bottom = if mirror != j {
                    sums(mirror)
                } else {
                    [[[0.0; C]; MB]; 2]
                };
                sink.seek(block);
                for mi in 0..MB.min(b - m0) {
                    let mut even = [[0.0; 2]; C];
                    let mut odd = [[0.0; 2]; C];
                    for c in 0..C {
                        for t in 0..2 {
                            even[c][t] = top[t][mi][c] + bottom[t][mi][c];
                            odd[c][t] = top[t][mi][c] - bottom[t][mi][c];
                        }
                    }
                    ring.add(lmax, m0 + mi, &even, &odd, c0, sink);
                }
                next = sink.mark();
            }
            sink.seek(next);
            m0 += MB;
        }
        start = end;
    }
}

impl<T: Real> Produce<T> for Image<'_, T> {
    /// The projection of the image (every pixel finite, checked by the caller).
    fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
        let image = *self;
        let Block { c0, c1, a, b } = block;
        let whole = c0 == 0 && c1 == image.channels;
        let orders = (a, b);
        match (whole, image.channels) {
            (true, 1) => sweep::<T, 1, 1>(lmax, image, 0, orders, sink),
            (true, 3) => sweep::<T, 3, 3>(lmax, image, 0, orders, sink),
            (true, 4) => sweep::<T, 4, 4>(lmax, image, 0, orders, sink),
            _ => {
                // One channel at a time (a pass of pairs has one channel; direct sums do
                // not depend on the order of the additions).
                for c in c0..c1 {
                    sweep::<T, 1, 0>(lmax, image, c, orders, sink);
                }
            }
        }
    }
}
