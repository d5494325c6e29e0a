//! Cube maps: six square faces, each texel weighted by its exact solid angle (the
//! closed form of the projected area of a texel on the unit cube), sums in f64.

use super::sink::{self, Block, Produce, Sink};
#[cfg(test)]
use super::texels::TexelSource;
use super::texels::{LANES, basis_lanes, basis_pairs, lane_ready, pairs};
use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;

/// The OpenGL cube-map faces in storage order, as `(major axis, s axis, t axis)` signs:
/// the direction of face coordinates `(u, v)` in `[-1, 1]^2` is
/// `major + u * s_axis + v * t_axis` (OpenGL 4.6 table 8.19, `u = 2s - 1`, `v = 2t - 1`).
#[cfg(test)]
const CUBE_FACES: [[[f64; 3]; 3]; 6] = [
    [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]], // +X: (1, -v, -u)
    [[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]], // -X: (-1, -v, u)
    [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],   // +Y: (u, 1, v)
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]], // -Y: (u, -1, -v)
    [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]],  // +Z: (u, -v, 1)
    [[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]], // -Z: (-u, -v, -1)
];

/// The solid angle of the face rectangle `[u0, u1] x [v0, v1]` on a unit cube face:
/// `F(u1, v1) - F(u0, v1) - F(u1, v0) + F(u0, v0)` with `F(u, v) = atan2(u v, sqrt(u^2 + v^2 + 1))`.
fn texel_solid_angle(u0: f64, u1: f64, v0: f64, v1: f64) -> f64 {
    let f = |u: f64, v: f64| libm::atan2(u * v, libm::sqrt(u * u + v * v + 1.0));
    f(u1, v1) - f(u0, v1) - f(u1, v0) + f(u0, v0)
}

/// Projects a cube map onto bands `0..=lmax`, one coefficient vector per channel:
/// `out[c * (lmax+1)^2 + k] = sum over texels of texel_c * Y_k(centre) * solid angle`.
///
/// Layout: six square faces of `size x size` texels in the OpenGL order +X, -X, +Y, -Y,
/// +Z, -Z, one after another; each face row-major with row `j` at `t = (j + 1/2)/size` and
/// column `i` at `s = (i + 1/2)/size`, channels interleaved:
/// `faces[((face * size + j) * size + i) * channels + c]`. The direction of `(s, t)` is
/// OpenGL's (`u = 2s - 1`, `v = 2t - 1`): +X `(1, -v, -u)`, -X `(-1, -v, u)`, +Y `(u, 1, v)`,
/// -Y `(u, -1, -v)`, +Z `(u, -v, 1)`, -Z `(-u, -v, -1)`, normalized. Each texel is weighted by
/// its exact solid angle (they sum to `4 pi`); sums accumulate in f64 in `out` itself (f32
/// outputs as pairs of f32, in a few passes; `project::sink`). Cost: one basis evaluation
/// per orbit of up to sixteen texels under the cube's symmetries about z (`Orbits`) and
/// pass, on hosts four orbits at a time away from the poles,
/// `O(size^2 channels lmax^2 / 16)` (measured on a shared x86-64 machine, 6 x 256^2 x 3:
/// 10 to 16 ms in f64 and 28 to 42 ms in f32 at `lmax = 8`; 0.2 to 0.26 s and 0.47 to 0.6 s
/// at `lmax = 64`, as the load varies).
///
/// # Errors
/// As [`equirect`](super::equirect()): [`Error::BadImage`] for a zero size or channel count;
/// [`Error::BufferTooSmall`] for short `faces` (`6 size^2 channels`) or `out`;
/// [`Error::NonFinite`] for a NaN or infinite texel; [`Error::Overflow`] when finite texels
/// give a coefficient beyond the type's range: when `max |texel| sqrt(4 pi (2 lmax + 1))`
/// exceeds half the largest finite value (about 1e307 in f64 and 2e37 in f32 at lmax 2),
/// the texels are swept once more per window of 64 outputs without writing, and the error
/// is returned when the terms of some output sum in magnitude beyond half the largest finite
/// value (a coefficient that fits only by cancellation included); also, in f64, when
/// `32 max |texel| sqrt((2 lmax + 1)/(4 pi))` exceeds half the largest double (an orbit's
/// folded sums could overflow). Nothing is written on error.
///
/// ```
/// let faces = [2.0f32; 6 * 4 * 4];
/// let mut out = [0.0f32; 4];
/// spharm::project::cubemap(1, 4, &faces, 1, &mut out).unwrap();
/// assert!((out[0] - 2.0 * (4.0 * core::f32::consts::PI).sqrt()).abs() < 1e-5);
/// ```
pub fn cubemap<T: Real>(
    lmax: usize,
    size: usize,
    faces: &[T],
    channels: usize,
    out: &mut [T],
) -> Result<(), Error> {
    let (_, outputs) = cubemap_geometry(lmax, size, faces, channels)?;
    prefix_mut(out, outputs)?;
    cubemap_into(lmax, size, faces, channels, |k| prefix_mut(out, k))
}

/// The checks of [`cubemap`] before the output's: the faces (checked for count, not yet
/// for finiteness) and the output count.
fn cubemap_geometry<T>(
    lmax: usize,
    size: usize,
    faces: &[T],
    channels: usize,
) -> Result<(&[T], usize), Error> {
    let n = checked_count(lmax)?;
    if size == 0 || channels == 0 {
        return Err(Error::BadImage);
    }
    let count = size
        .checked_mul(size)
        .and_then(|p| p.checked_mul(6))
        .and_then(|p| p.checked_mul(channels))
        .ok_or(Error::BadImage)?;
    let outputs = n.checked_mul(channels).ok_or(Error::LmaxTooLarge)?;
    Ok((prefix(faces, count)?, outputs))
}

/// [`cubemap`] with the output obtained only once the projection is known to succeed:
/// `out(channels * (lmax+1)^2)` is called once, after every texel was checked finite and
/// every output known to stay in range, and its slice is written in full. This is how the
/// C ABI keeps a caller's buffer untouched on error.
///
/// # Errors
/// As [`cubemap`], and whatever `out` returns.
#[doc(hidden)]
pub fn cubemap_into<'a, T: Real>(
    lmax: usize,
    size: usize,
    faces: &[T],
    channels: usize,
    out: impl FnOnce(usize) -> Result<&'a mut [T], Error>,
) -> Result<(), Error> {
    let (faces, outputs) = cubemap_geometry(lmax, size, faces, channels)?;
    if !faces.iter().all(|p| p.is_finite()) {
        return Err(Error::NonFinite);
    }
    let mut orbits = Orbits {
        faces,
        size,
        channels,
    };
    // An orbit's folded sums reach 16 max |texel|, times a pair of basis values; the solid
    // angles sum to 4 pi, so with max |Y| this bounds every output's terms.
    let big = crate::range::max_abs(faces);
    let y = crate::range::basis_bound(lmax);
    if !crate::range::fits::<f64>(32.0 * big * y) {
        return Err(Error::Overflow);
    }
    let bound = big * 4.0 * core::f64::consts::PI * y;
    if !crate::range::fits::<T>(bound) && !sink::in_range::<T>(lmax, channels, &mut orbits) {
        return Err(Error::Overflow);
    }
    let out = prefix_mut(out(outputs)?, outputs)?;
    sink::run(lmax, channels, out, &mut orbits);
    Ok(())
}

/// The sixteen symmetries of a cube that keep the z axis (up to sign): `(x, y, z) ->
/// (sx X, sy Y, sz z)` with `(X, Y) = (x, y)` or `(y, x)`. Each maps the texel centres of a
/// cube map onto texel centres, and texel solid angles onto equal ones.
#[derive(Clone, Copy)]
struct Symmetry {
    swap: bool,
    sx: i64,
    sy: i64,
    sz: i64,
}

impl Symmetry {
    fn all() -> [Symmetry; 16] {
        core::array::from_fn(|i| Symmetry {
            swap: i & 1 == 1,
            sx: if i & 2 == 0 { 1 } else { -1 },
            sy: if i & 4 == 0 { 1 } else { -1 },
            sz: if i & 8 == 0 { 1 } else { -1 },
        })
    }

    fn apply(self, d: [i64; 3]) -> [i64; 3] {
        let (x, y) = if self.swap {
            (d[1], d[0])
        } else {
            (d[0], d[1])
        };
        [self.sx * x, self.sy * y, self.sz * d[2]]
    }

    /// The azimuth of the image, `p' = sigma p + beta`: `(sigma, beta / (pi/2) mod 4)`.
    fn azimuth(self) -> (i64, i64) {
        let (mut sigma, mut beta): (i64, i64) = if self.swap { (-1, 1) } else { (1, 0) };
        if self.sx < 0 {
            // x -> -x: p -> pi - p.
            (sigma, beta) = (-sigma, 2 - beta);
        }
        if self.sy < 0 {
            // y -> -y: p -> -p.
            (sigma, beta) = (-sigma, -beta);
        }
        (sigma, beta.rem_euclid(4))
    }
}

/// The texel with integer centre `d` (`S` times the point on the cube: one coordinate is
/// `+-S`, the others `2 i + 1 - S`): `(face, i, j)`.
fn texel_of(d: [i64; 3], s: i64) -> Option<(usize, usize, usize)> {
    let [x, y, z] = d;
    let (face, u, v) = if x == s {
        (0, -z, -y)
    } else if x == -s {
        (1, z, -y)
    } else if y == s {
        (2, x, z)
    } else if y == -s {
        (3, x, -z)
    } else if z == s {
        (4, x, -y)
    } else if z == -s {
        (5, -x, -y)
    } else {
        return None;
    };
    let idx = |w: i64| usize::try_from((w + s - 1) / 2).ok();
    Some((face, idx(u)?, idx(v)?))
}

/// The texels of a cube map by orbits of [`Symmetry`]: one basis evaluation per orbit of
/// (up to) sixteen texels, at a representative texel (a fundamental domain: on +Z the
/// texels with `u >= v >= 0`, on +X those with `u, v >= 0`).
///
/// For `m >= 0` the image of `(Y_{l,m}, Y_{l,-m})` under a symmetry is
/// `sz^(l+m) R (Y_{l,m}, Y_{l,-m})` with `R` the rotation or reflection of `(cos m p,
/// sin m p)` by the azimuth map `p -> sigma p + beta` (`beta` a multiple of `pi/2`, so
/// `R` has entries 0 and +-1 set by `m mod 4`). The sixteen texel values of an orbit are
/// therefore folded once into a 2 x 2 matrix per parity of `l + m` and `m mod 4` and
/// channel, and each band of the representative's basis adds `M (Y_{l,m}, Y_{l,-m})`.
struct Orbits<'a, T> {
    faces: &'a [T],
    size: usize,
    channels: usize,
}

/// Channels folded at a time (the folded matrices stay on the stack).
const CHANNELS: usize = 4;

impl<T: Real> Orbits<'_, T> {
    /// Calls `visit(d, [texel index of each symmetry's image])` for every orbit.
    fn for_each_orbit(&self, mut visit: impl FnMut([i64; 3], [usize; 16])) {
        let s = self.size as i64;
        let syms = Symmetry::all();
        // Offsets 2 i + 1 - S from the centre, non-negative: `off(i)` for `i < count`.
        let first = s.rem_euclid(2) ^ 1;
        let count = (s - first + 1) / 2;
        let off = |i: i64| first + 2 * i;
        // The representatives: region 0 on +Z, region 1 on +X.
        let rep = |region: usize, iu: i64, iv: i64| -> [i64; 3] {
            if region == 0 {
                [off(iu), -off(iv), s]
            } else {
                [s, -off(iv), -off(iu)]
            }
        };
        // Over each region of representatives every image stays on one face, so its texel
        // index is affine in (iu, iv): the index at (0, 0) and the steps of iu and iv.
        let images = |d: [i64; 3]| -> [i64; 16] {
            core::array::from_fn(|g| {
                let (f, i, j) = texel_of(syms[g].apply(d), s).unwrap_or((0, 0, 0));
                ((f * self.size + j) * self.size + i) as i64
            })
        };
        for region in 0..2 {
            let d = |iu, iv| rep(region, iu, iv);
            let origin = images(d(0, 0));
            let step = |e: [i64; 3]| {
                let image = images(e);
                core::array::from_fn(|g| if count > 1 { image[g] - origin[g] } else { 0 })
            };
            let (du, dv): ([i64; 16], [i64; 16]) = (step(d(1, 0)), step(d(0, 1)));
            // +Z: u >= v >= 0, a triangle; +X: u, v >= 0.
            let v_end = |iu: i64| if region == 0 { iu + 1 } else { count };
            // In blocks of BLOCK x BLOCK offsets: each of the sixteen images of a block is
            // a block of texels, so the texels of consecutive orbits share cache lines and
            // pages (row by row they lie a face row apart for half the symmetries).
            let mut bu = 0;
            while bu < count {
                let ue = (bu + BLOCK).min(count);
                let mut bv = 0;
                while bv < v_end(ue - 1) {
                    for iu in bu..ue {
                        for iv in bv..(bv + BLOCK).min(v_end(iu)) {
                            let at = core::array::from_fn(|g| {
                                (origin[g] + du[g] * iu + dv[g] * iv) as usize
                            });
                            visit(d(iu, iv), at);
                        }
                    }
                    bv += BLOCK;
                }
                bu += BLOCK;
            }
        }
    }
}

/// Offsets per side of the blocks [`Orbits::for_each_orbit`] visits orbits by.
const BLOCK: i64 = 8;

/// An orbit's texel values folded for one group of channels: `[parity of l + m][m mod 4]
/// [channel]` is a 2 x 2 matrix, row-major, times the orbit's weight (see [`Orbits`]).
type Fold = [[[[f64; 4]; CHANNELS]; 4]; 2];

/// The azimuth map of each of the first eight symmetries: `(sigma < 0, beta)`.
fn azimuth_maps() -> [(bool, usize); 8] {
    core::array::from_fn(|i| {
        let (sigma, beta) = Symmetry::all()[i].azimuth();
        (sigma < 0, beta as usize)
    })
}

impl<T: Real> Orbits<'_, T> {
    /// The unit direction of representative `d` and the orbit's weight: the texel's solid
    /// angle over the size of the stabilizer (the group sum visits each texel of the orbit
    /// that many times; symmetry 0 is the identity).
    fn geometry(&self, d: [i64; 3], at: &[usize; 16]) -> ([f64; 3], f64) {
        let fixed = at.iter().filter(|&&t| t == at[0]).count();
        let p = d.map(|c| c as f64);
        let r = libm::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        // The representative's face coordinates (u, v) give its solid angle.
        let (u, v) = if d[2] == self.size as i64 {
            (d[0], -d[1])
        } else {
            (-d[2], -d[1])
        };
        let (sf, h) = (self.size as f64, 2.0 / self.size as f64);
        let (u0, v0) = ((u as f64 - 1.0) / sf, (v as f64 - 1.0) / sf);
        let weight = texel_solid_angle(u0, u0 + h, v0, v0 + h) / fixed.max(1) as f64;
        (p.map(|c| c / r), weight)
    }

    /// The folded texel values of the orbit `at` for channels `c0..c0 + cn`: the even and
    /// odd parts under z -> -z (symmetries i and i + 8) summed by azimuth shift beta, plain
    /// (`a`) and signed by sigma (`d`); the eight maps (sigma, beta) of the first eight
    /// symmetries are distinct. Entry by entry, the matrix of order m sums them with cos and
    /// sin of m beta pi/2, a four-point DFT in beta: `[cos, -sigma sin; sin, sigma cos]`.
    /// Each matrix goes to `put(parity, m mod 4, channel - c0, matrix)`.
    fn fold(
        &self,
        maps: &[(bool, usize); 8],
        (at, weight): (&[usize; 16], f64),
        (c0, cn): (usize, usize),
        mut put: impl FnMut(usize, usize, usize, [f64; 4]),
    ) {
        for c in 0..cn {
            let value = |t: usize| {
                self.faces
                    .get(t * self.channels + c0 + c)
                    .map_or(0.0, |v| v.to_f64())
            };
            let (mut a, mut d) = ([[0.0f64; 4]; 2], [[0.0f64; 4]; 2]);
            for (i, &(negative, beta)) in maps.iter().enumerate() {
                let (Some(&ta), Some(&tb)) = (at.get(i), at.get(i + 8)) else {
                    continue;
                };
                let (va, vb) = (value(ta), value(tb));
                for (p, pv) in [va + vb, va - vb].into_iter().enumerate() {
                    if let (Some(ab), Some(db)) = (a[p].get_mut(beta), d[p].get_mut(beta)) {
                        *ab += pv;
                        *db += if negative { -pv } else { pv };
                    }
                }
            }
            for (p, (a, d)) in a.iter().zip(&d).enumerate() {
                let w = weight;
                let (a02, a13) = (a[0] - a[2], a[1] - a[3]);
                let (d02, d13) = (d[0] - d[2], d[1] - d[3]);
                let (a_even, a_odd) = (a[0] + a[2], a[1] + a[3]);
                let (d_even, d_odd) = (d[0] + d[2], d[1] + d[3]);
                let rows = [
                    [w * (a_even + a_odd), 0.0, 0.0, w * (d_even + d_odd)],
                    [w * a02, -w * d13, w * a13, w * d02],
                    [w * (a_even - a_odd), 0.0, 0.0, w * (d_even - d_odd)],
                    [w * a02, w * d13, -w * a13, w * d02],
                ];
                for (r, row) in rows.into_iter().enumerate() {
                    put(p, r, c, row);
                }
            }
        }
    }

    /// Adds the outputs of `block` of one orbit (unit representative `unit`) to `sink`.
    fn one<S: Sink>(
        &self,
        lmax: usize,
        block: Block,
        sink: &mut S,
        scratch: &mut Scratch,
        (unit, at, weight): &Item,
    ) {
        let Scratch { maps, fold, .. } = scratch;
        let n = (lmax + 1) * (lmax + 1);
        let mut c0 = block.c0;
        while c0 < block.c1 {
            let cn = CHANNELS.min(block.c1 - c0);
            self.fold(maps, (at, *weight), (c0, cn), |p, r, c, row| {
                if let Some(f) = fold[p][r].get_mut(c) {
                    *f = row;
                }
            });
            sink.begin();
            basis_pairs(lmax, (block.a, block.b), *unit, |l, m, yc, ys| {
                let f = &fold[(l + m) % 2][m % 4];
                let q = c0 * n + l * l + l;
                for (c, f) in f.iter().enumerate().take(cn) {
                    sink.add(q + c * n + m, f[0] * yc + f[1] * ys);
                }
                if m > 0 {
                    for (c, f) in f.iter().enumerate().take(cn) {
                        sink.add(q + c * n - m, f[2] * yc + f[3] * ys);
                    }
                }
            });
            c0 += cn;
        }
    }

    /// [`one`](Self::one) for [`LANES`] orbits at once, each [`lane_ready`]: the basis of
    /// all of them from one recurrence, and one sum of their terms per output.
    // Explicit lane indices: the lane loops vectorize.
    #[allow(clippy::needless_range_loop)]
    fn lanes<S: Sink>(
        &self,
        lmax: usize,
        block: Block,
        sink: &mut S,
        (maps, fold): (&[(bool, usize); 8], &mut LaneFold),
        group: &[Item; LANES],
    ) {
        let n = (lmax + 1) * (lmax + 1);
        let dirs = group.map(|(unit, _, _)| unit);
        let mut c0 = block.c0;
        while c0 < block.c1 {
            let cn = CHANNELS.min(block.c1 - c0);
            for (g, (_, at, weight)) in group.iter().enumerate() {
                self.fold(maps, (at, *weight), (c0, cn), |p, r, c, row| {
                    if let Some(f) = fold[p][r].get_mut(c) {
                        for (fe, e) in f.iter_mut().zip(row) {
                            fe[g] = e;
                        }
                    }
                });
            }
            sink.begin();
            basis_lanes(
                lmax,
                (block.a, block.b),
                &dirs,
                pairs(
                    [0.0f64; LANES],
                    |l, m, yc: [f64; LANES], ys: [f64; LANES]| {
                        let f = &fold[(l + m) % 2][m % 4];
                        let q = c0 * n + l * l + l;
                        for (c, f) in f.iter().enumerate().take(cn) {
                            let mut t = 0.0;
                            for g in 0..LANES {
                                t += f[0][g] * yc[g] + f[1][g] * ys[g];
                            }
                            sink.add(q + c * n + m, t);
                        }
                        if m > 0 {
                            for (c, f) in f.iter().enumerate().take(cn) {
                                let mut t = 0.0;
                                for g in 0..LANES {
                                    t += f[2][g] * yc[g] + f[3][g] * ys[g];
                                }
                                sink.add(q + c * n - m, t);
                            }
                        }
                    },
                ),
            );
            c0 += cn;
        }
    }
}

/// What [`Orbits::one`] keeps between calls: the azimuth maps and the folded values of an
/// orbit (entries of channels a call does not use are left as they were).
struct Scratch {
    maps: [(bool, usize); 8],
    fold: Fold,
}

/// The folded values of [`LANES`] orbits for [`Orbits::lanes`]: `[parity][m mod 4]
/// [channel][entry][lane]`.
type LaneFold = [[[[[f64; LANES]; 4]; CHANNELS]; 4]; 2];

/// An orbit as the producer takes it: its unit representative, the texel index of each
/// symmetry's image, and its weight.
type Item = ([f64; 3], [usize; 16], f64);

impl<T: Real> Orbits<'_, T> {
    /// [`Produce::produce`] with [`LANES`] orbits at a time where [`lane_ready`], one at a
    /// time elsewhere (only where [`TILED`](crate::kernels::tile::TILED): the lanes' fold
    /// takes 4 KiB of stack).
    fn produce_lanes<S: Sink>(
        &self,
        lmax: usize,
        block: Block,
        sink: &mut S,
        scratch: &mut Scratch,
    ) {
        let mut fold: LaneFold = [[[[[0.0; LANES]; 4]; CHANNELS]; 4]; 2];
        let mut group = [([0.0f64; 3], [0usize; 16], 0.0f64); LANES];
        let mut held = 0;
        self.for_each_orbit(|d, at| {
            let (unit, weight) = self.geometry(d, &at);
            if !lane_ready(lmax, unit) {
                self.one(lmax, block, sink, scratch, &(unit, at, weight));
                return;
            }
            if let Some(slot) = group.get_mut(held) {
                *slot = (unit, at, weight);
            }
            held += 1;
            if held == LANES {
                held = 0;
                self.lanes(lmax, block, sink, (&scratch.maps, &mut fold), &group);
            }
        });
        for item in group.iter().take(held) {
            self.one(lmax, block, sink, scratch, item);
        }
    }
}

impl<T: Real> Produce<T> for Orbits<'_, T> {
    /// The sums are not formed item by item even for f64 outputs (`IN_ORDER`): nothing
    /// promises the cube map the bits of another projection.
    fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
        let scratch = &mut Scratch {
            maps: azimuth_maps(),
            fold: [[[[0.0; 4]; CHANNELS]; 4]; 2],
        };
        if crate::kernels::tile::TILED {
            self.produce_lanes(lmax, block, sink, scratch);
            return;
        }
        self.for_each_orbit(|d, at| {
            let (unit, weight) = self.geometry(d, &at);
            self.one(lmax, block, sink, scratch, &(unit, at, weight));
        });
    }
}

/// The texels of a cube map one by one (see [`cubemap`] for the layout): the per-texel form
/// of the projection, which the orbit form must reproduce (tests).
#[cfg(test)]
pub(super) struct CubeTexels<'a, T> {
    pub(super) faces: &'a [T],
    pub(super) size: usize,
    pub(super) channels: usize,
}

#[cfg(test)]
impl<T: Real> TexelSource<T> for CubeTexels<'_, T> {
    fn for_each_texel(&self, sink: &mut impl FnMut([f64; 3], f64, &[T])) {
        let (size, channels) = (self.size, self.channels);
        let h = 2.0 / size as f64;
        let face_len = size * size * channels;
        // Texel (i, j) has the same face coordinates, normalization and solid angle on all
        // six faces: computed once (four atan2), then visited on each face.
        for j in 0..size {
            let (v0, v1) = (-1.0 + h * j as f64, -1.0 + h * (j + 1) as f64);
            let v = 0.5 * (v0 + v1);
            for i in 0..size {
                let (u0, u1) = (-1.0 + h * i as f64, -1.0 + h * (i + 1) as f64);
                let u = 0.5 * (u0 + u1);
                let inv = 1.0 / libm::sqrt(1.0 + u * u + v * v);
                let solid_angle = texel_solid_angle(u0, u1, v0, v1);
                let at = (j * size + i) * channels;
                for (f, [major, s_axis, t_axis]) in CUBE_FACES.iter().enumerate() {
                    let start = f * face_len + at;
                    let Some(px) = self.faces.get(start..start + channels) else {
                        continue;
                    };
                    let d = [0, 1, 2].map(|a| major[a] + u * s_axis[a] + v * t_axis[a]);
                    sink(d.map(|c| c * inv), solid_angle, px);
                }
            }
        }
    }
}
