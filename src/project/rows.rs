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
//! Two more savings: the azimuths are symmetric, `p_{W-1-i} = -p_i`, and for widths
//! divisible by 4 half a turn on, `p + pi`, is a pixel too, so a row is folded into sums
//! and differences of four columns (two for other even widths), per parity of `m`, and only
//! the first quarter (half) of the columns is visited; and `cos(m p_i)`, `sin(m p_i)` come
//! from a table of `CHUNK` column offsets rotated to each chunk of columns, then by complex
//! multiplication from one order to the next (no trigonometry per pixel, no error growth
//! along the row beyond one rotation per chunk). Each chunk is folded onto the stack, then
//! each order's sums are dot products over it.
//!
//! Rows are taken in mirror pairs (`t` and `pi - t`, one Legendre column per order for both,
//! `project::ring`), in tiles of [`TILE`] pairs: a tile's rows are read once per sweep of
//! [`MB`] orders (from cache on hosts) and the azimuth tables are computed once per tile and
//! sweep. The sums go to a `project::sink` (the output buffer itself). Stack, whatever the
//! image size or `lmax`: the tile's rings, two order tables, one folded chunk and the sums
//! of two rows for `MB` orders and up to four channels.

use super::ring::Ring;
use super::sink::{Block, Produce, Sink};
use crate::real::Real;
use crate::trig;

/// Folded columns per chunk (and entries of the azimuth tables).
pub(super) const CHUNK: usize = 8;
/// Orders per sweep of the image: each sweep computes `MB` consecutive orders.
pub(super) const MB: usize = 4;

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
        // e^(2 pi i n / width), the turns reduced exactly in integers first.
        let w = width.max(1);
        let turn = |n: u64| {
            // checked_rem: 2 w wraps to 0 for no real width, but keeps the panic path out.
            let (n, w) = (n.checked_rem(2 * w as u64).unwrap_or(0), w as u64);
            trig::sincos(core::f64::consts::PI * n as f64 / w as f64)
        };
        let (mut cos, mut sin) = ([0.0; CHUNK], [0.0; CHUNK]);
        let used = CHUNK.min(width / 2 + 1);
        for (r, (c, s)) in cos.iter_mut().zip(&mut sin).enumerate().take(used) {
            (*s, *c) = turn(2 * m as u64 * r as u64);
        }
        let offset = [cos, sin];
        // m p_0 = m (-pi + dp/2): cos and sin of m dp/2 with the sign (-1)^m (exact).
        let (s, c) = turn(m as u64);
        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
        let (ss, cs) = turn(2 * (m * CHUNK) as u64);
        Order {
            offset,
            start: (sign * c, sign * s),
            step: (cs, ss),
        }
    }
}

/// The row sums of one sweep: `[cos, sin][order - m0][channel]`, lanes summed.
pub(super) type RowSums<const C: usize> = [[[f64; C]; MB]; 2];

/// The value of channel `c0 + c` of pixel `col` of a row (`S == 0`: runtime `stride`;
/// otherwise `S` channels per pixel and `c0 == 0`); zero past the end (never read).
#[inline(always)]
fn px<T: Real, const S: usize>(row: &[T], col: usize, c: usize, stride: usize, c0: usize) -> f64 {
    let i = if S == 0 {
        col * stride + c0 + c
    } else {
        col * S + c
    };
    row.get(i).map_or(0.0, |v| v.to_f64())
}

/// The folded Fourier sums of one row for orders `m0..m0 + MB` and `C` channels:
/// `[cos, sin][m - m0][c]`.
///
/// `row` holds `width` pixels of `stride` values (`S` instead when non-zero, reading
/// channels `0..C`); with `S == 0` channels `c0..c0 + C` are read. `one` is the table of
/// order 1 and `first` of order `m0` (unused when `m0 == 0`). Widths divisible by 4 use
/// the quarter fold (`Q`), others the half fold.
///
/// The columns are visited a chunk of [`CHUNK`] at a time: first the chunk is folded onto
/// the stack (`e`, `d` per parity of `m` and channel), then each order's sums are dot
/// products of the folded values with that order's `(cos, sin)` at the chunk's columns,
/// stepped from order to order by complex multiplication. The stack holds the chunk, not
/// the row, and the accumulators of one order at a time stay in registers.
// Explicit order and lane indices are the point: the loops vectorize.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn row_sums<T: Real, const C: usize, const S: usize, const Q: bool>(
    row: &[T],
    width: usize,
    stride: usize,
    c0: usize,
    (one, first, m0): (&Order, &Order, usize),
) -> RowSums<C> {
    let stride = if S == 0 { stride.max(1) } else { S };
    let (part, half) = if Q {
        (width / 4, width / 2)
    } else {
        (width / 2, 0)
    };
    let mut acc = [[[0.0f64; C]; MB]; 2];
    let (mut at1, mut atm) = (one.start, first.start);
    let mut g0 = 0;
    while g0 < part {
        let kn = CHUNK.min(part - g0);
        // [parity of m][channel][column of the chunk]; with the half fold only parity 0.
        let mut e = [[[0.0f64; CHUNK]; C]; 2];
        let mut d = [[[0.0f64; CHUNK]; C]; 2];
        for i in 0..kn {
            let col = g0 + i;
            for c in 0..C {
                let a = px::<T, S>(row, col, c, stride, c0);
                let b = px::<T, S>(row, width - 1 - col, c, stride, c0);
                if Q {
                    let h = px::<T, S>(row, half + col, c, stride, c0);
                    let hm = px::<T, S>(row, half - 1 - col, c, stride, c0);
                    let (ep, eh, dp, dh) = (a + b, h + hm, a - b, h - hm);
                    e[0][c][i] = ep + eh;
                    e[1][c][i] = ep - eh;
                    d[0][c][i] = dp + dh;
                    d[1][c][i] = dp - dh;
                } else {
                    e[0][c][i] = a + b;
                    d[0][c][i] = a - b;
                }
            }
        }
        // e^(i p) and e^(i m0 p) at the chunk's columns.
        let (mut tc, mut ts) = ([1.0f64; CHUNK], [0.0f64; CHUNK]);
        let (mut oc, mut os) = ([0.0f64; CHUNK], [0.0f64; CHUNK]);
        for i in 0..CHUNK {
            (oc[i], os[i]) = rot(at1, (one.offset[0][i], one.offset[1][i]));
            if m0 > 0 {
                (tc[i], ts[i]) = rot(atm, (first.offset[0][i], first.offset[1][i]));
            }
        }
        for mi in 0..MB {
            let par = if Q { (m0 + mi) % 2 } else { 0 };
            let (ep, dp) = (&e[par], &d[par]);
            for c in 0..C {
                // Four partial sums: short dependency chains, two SIMD registers each.
                let (mut sc, mut ss) = ([0.0f64; 4], [0.0f64; 4]);
                for i in 0..CHUNK {
                    sc[i % 4] += ep[c][i] * tc[i];
                    ss[i % 4] += dp[c][i] * ts[i];
                }
                acc[0][mi][c] += (sc[0] + sc[1]) + (sc[2] + sc[3]);
                acc[1][mi][c] += (ss[0] + ss[1]) + (ss[2] + ss[3]);
            }
            if mi + 1 < MB {
                for i in 0..CHUNK {
                    (tc[i], ts[i]) = rot((tc[i], ts[i]), (oc[i], os[i]));
                }
            }
        }
        at1 = rot(at1, one.step);
        atm = rot(atm, first.step);
        g0 += CHUNK;
    }
    // The middle column of an odd width is at p = 0: cos(m p) = 1, sin(m p) = 0.
    if width % 2 == 1 {
        for s in acc[0].iter_mut() {
            for (c, v) in s.iter_mut().enumerate() {
                *v += px::<T, S>(row, width / 2, c, stride, c0);
            }
        }
    }
    acc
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
pub(super) const TILE: usize = 8;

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
    let sin_half = trig::sin(0.5 * dtheta);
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
            let (st, ct) = trig::sincos(theta);
            // cos t_j - cos t_{j+1} = 2 sin(t_centre) sin(dt/2), without cancellation.
            *ring = Ring::new(ct, st, dphi * 2.0 * st * sin_half);
            ring.advance_to(a);
        }
        // The tile's rings start at the pass's first output.
        sink.begin();
        let mut m0 = a;
        while m0 < b {
            let first = Order::new(m0.max(1), width);
            let block = sink.mark();
            let mut next = block;
            for (r, ring) in rings.iter_mut().enumerate().take(end - start) {
                let (j, mirror) = (start + r, height - 1 - (start + r));
                let sums = |j: usize| {
                    let tables = (&one, &first, m0);
                    if width % 4 == 0 {
                        row_sums::<T, C, S, true>(row(j), width, channels, c0, tables)
                    } else {
                        row_sums::<T, C, S, false>(row(j), width, channels, c0, tables)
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
                // Up to four channels at a time (a pass of pairs has at most four; direct
                // sums do not depend on the order of the additions).
                let mut c = c0;
                while c < c1 {
                    let take = (c1 - c).min(4);
                    match take {
                        1 => sweep::<T, 1, 0>(lmax, image, c, orders, sink),
                        2 => sweep::<T, 2, 0>(lmax, image, c, orders, sink),
                        3 => sweep::<T, 3, 0>(lmax, image, c, orders, sink),
                        _ => sweep::<T, 4, 0>(lmax, image, c, orders, sink),
                    }
                    c += take;
                }
            }
        }
    }
}
