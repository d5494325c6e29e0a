//! Axis changes of coefficient vectors: a signed permutation of the coordinate axes (z up
//! to y up, right- to left-handed), for any band limit.
//!
//! ## Convention
//! An [`AxisMap`] `map = [a, b, c]` sends a direction `d = (d_1, d_2, d_3)` of the old frame
//! to the same physical direction's coordinates in the new frame,
//! `d'_i = sign(map[i]) * d_{|map[i]|}` (axes numbered 1, 2, 3 so that the sign of the x
//! axis can be written). [`remap_axes`] returns the coefficients `b` of the same function
//! in the new frame: `sum_k b_k Y_k(P d) = sum_k a_k Y_k(d)` for every unit `d`, with `P`
//! the signed permutation matrix ([`AxisMap::matrix`]).
//!
//! A proper map (`det P = +1`) is a rotation, done by [`rotate`](crate::rotate::by_matrix). An
//! improper one (`det P = -1`, a change of handedness) is `P = -Q` with `Q` a rotation:
//! `f(P^T d') = f(-Q^T d')`, which is the rotation by `Q` followed by the parity
//! `Y_{l,m}(-d) = (-1)^l Y_{l,m}(d)` (MATH.md (33)), a sign per band.
//!
//! ## The frames of spharm and of the engines
//! spharm's own formulas make no claim about "up"; its angles put the pole on +z. The
//! named maps fix the usual correspondence of a right-handed z-up frame (Blender, spharm's
//! angles) with the y-up frames of real-time engines, as Blender's glTF exporter and FBX
//! importers do:
//!
//! | map | `(x, y, z)` becomes | for |
//! |---|---|---|
//! | [`AxisMap::Z_UP_TO_Y_UP`] | `(x, z, -y)` | right-handed y up: three.js, Filament, glTF, OpenGL |
//! | [`AxisMap::Y_UP_TO_Z_UP`] | `(x, -z, y)` | its inverse |
//! | [`AxisMap::Z_UP_TO_Y_UP_LEFT`] | `(x, z, y)` | left-handed y up: Unity, Direct3D's usual frame (its own inverse) |
//!
//! Both y-up maps keep +x and send +z (up) to +y; the right-handed one sends +y (forward)
//! to -z (OpenGL's forward), the left-handed one to +z (Unity's forward).

use crate::error::Error;
use crate::real::Real;

/// A signed permutation of the three coordinate axes: new coordinate `i` is
/// `sign(map[i])` times old coordinate `|map[i]|` (1 = x, 2 = y, 3 = z).
///
/// Six permutations times eight sign patterns: 48 maps, 24 of them rotations.
///
/// ```
/// use spharm::rotate::AxisMap;
/// let m = AxisMap::Z_UP_TO_Y_UP;
/// assert_eq!(m.apply([1.0f64, 2.0, 3.0]), [1.0, 3.0, -2.0]);
/// assert_eq!(m.inverse(), AxisMap::Y_UP_TO_Z_UP);
/// assert!(m.is_proper() && !AxisMap::Z_UP_TO_Y_UP_LEFT.is_proper());
/// assert_eq!(AxisMap::new([1, 1, 2]), Err(spharm::Error::Domain));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct AxisMap([i8; 3]);

impl AxisMap {
    /// The identity `(x, y, z) -> (x, y, z)`.
    pub const IDENTITY: AxisMap = AxisMap([1, 2, 3]);
    /// Right-handed z up to right-handed y up (three.js, Filament, glTF, OpenGL):
    /// `(x, y, z) -> (x, z, -y)`, a quarter turn about +x.
    pub const Z_UP_TO_Y_UP: AxisMap = AxisMap([1, 3, -2]);
    /// Right-handed y up to right-handed z up, the inverse of [`AxisMap::Z_UP_TO_Y_UP`]:
    /// `(x, y, z) -> (x, -z, y)`.
    pub const Y_UP_TO_Z_UP: AxisMap = AxisMap([1, -3, 2]);
    /// Right-handed z up to left-handed y up (Unity, Direct3D's usual frame) and back (the
    /// map is its own inverse): `(x, y, z) -> (x, z, y)`, a reflection.
    pub const Z_UP_TO_Y_UP_LEFT: AxisMap = AxisMap([1, 3, 2]);

    /// The map `new[i] = sign(map[i]) * old[|map[i]| - 1]`.
    ///
    /// # Errors
    /// [`Error::Domain`] unless `|map|` is a permutation of `1, 2, 3`.
    pub const fn new(map: [i8; 3]) -> Result<Self, Error> {
        let mut seen = [false; 3];
        let mut i = 0;
        while i < 3 {
            let a = map[i].unsigned_abs() as usize;
            if a < 1 || a > 3 || seen[a - 1] {
                return Err(Error::Domain);
            }
            seen[a - 1] = true;
            i += 1;
        }
        Ok(AxisMap(map))
    }

    /// The signed axis indices, as given to [`AxisMap::new`].
    #[must_use]
    pub const fn get(self) -> [i8; 3] {
        self.0
    }

    /// The inverse map (new coordinates back to old).
    #[must_use]
    pub const fn inverse(self) -> Self {
        let mut inv = [0i8; 3];
        let mut i = 0;
        while i < 3 {
            let a = self.0[i];
            let j = a.unsigned_abs() as usize - 1;
            // old j = sign * new i
            inv[j] = if a < 0 { -(i as i8 + 1) } else { i as i8 + 1 };
            i += 1;
        }
        AxisMap(inv)
    }

    /// `true` for a rotation (`det P = +1`), `false` for a map that changes handedness.
    #[must_use]
    pub const fn is_proper(self) -> bool {
        // The sign of a permutation of three: even iff it is cyclic.
        let p = [
            self.0[0].unsigned_abs(),
            self.0[1].unsigned_abs(),
            self.0[2].unsigned_abs(),
        ];
        let even = (p[0] % 3) + 1 == p[1];
        let negatives = (self.0[0] < 0) as u8 + (self.0[1] < 0) as u8 + (self.0[2] < 0) as u8;
        even == (negatives % 2 == 0)
    }

    /// The new-frame coordinates of old-frame direction `d`.
    #[must_use]
    pub fn apply<T: Real>(self, d: [T; 3]) -> [T; 3] {
        self.0.map(|a| {
            let v = match a.unsigned_abs() {
                1 => d[0],
                2 => d[1],
                _ => d[2],
            };
            if a < 0 { -v } else { v }
        })
    }

    /// The signed permutation matrix `P` (row-major, acting on column vectors): `P d` is
    /// [`AxisMap::apply`]`(d)`.
    #[must_use]
    pub fn matrix<T: Real>(self) -> [T; 9] {
        let mut m = [T::ZERO; 9];
        for (row, &a) in m.chunks_exact_mut(3).zip(&self.0) {
            let v = if a < 0 { -T::ONE } else { T::ONE };
            if let Some(e) = row.get_mut(a.unsigned_abs() as usize - 1) {
                *e = v;
            }
        }
        m
    }
}

/// Re-expresses the coefficients `input` of bands `0..=lmax` in the frame `map` leads to:
/// `sum_k out_k Y_k(P d) = sum_k input_k Y_k(d)` for every unit `d` (module docs), any
/// `lmax`.
///
/// A proper map is [`rotate`](crate::rotate::by_matrix) by `P`; an improper one is the rotation by
/// `-P` followed by `(-1)^l` on band `l`. Cost and accuracy are [`rotate`](crate::rotate::by_matrix)'s
/// (closed forms to `l = 2`, about `(lmax+1)^3 / 6` steps beyond): within a few ulp of the
/// coefficient norm, not bit-exact, since the rotation goes through its quaternion.
///
/// # Errors
/// Nothing is written to `out` on error. [`Error::LmaxTooLarge`] for `lmax > LMAX_LIMIT`;
/// [`Error::BufferTooSmall`] when `input` or `out` is shorter than `(lmax+1)^2`;
/// [`Error::NonFinite`] for a NaN or infinite entry of `input[..(lmax+1)^2]`;
/// [`Error::Overflow`] as [`by_matrix`](crate::rotate::by_matrix), through which the map is
/// applied (when `max |input| (2 lmax + 1)` exceeds half the largest finite value).
///
/// [`LMAX_LIMIT`]: crate::LMAX_LIMIT
///
/// ```
/// use spharm::rotate::AxisMap;
/// // A delta light from +z (up, in a z-up frame) comes from +y in a y-up frame.
/// let light: [f64; 16] = spharm::eval_const([0.0, 0.0, 1.0]).unwrap();
/// let mut out = [0.0; 16];
/// spharm::rotate::remap_axes(3, AxisMap::Z_UP_TO_Y_UP, &light, &mut out).unwrap();
/// let want: [f64; 16] = spharm::eval_const([0.0, 1.0, 0.0]).unwrap();
/// assert!(out.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn remap_axes<T: Real>(
    lmax: usize,
    map: AxisMap,
    input: &[T],
    out: &mut [T],
) -> Result<(), Error> {
    remap_with(lmax, map, input, out, crate::rotate::by_matrix)
}

/// [`remap_axes`] for `lmax <= 2` only, through [`super::by_matrix_l2`] (the l <= 2 engine
/// formats: no general rotation path in their call graph).
pub(crate) fn remap_axes_l2<T: Real>(
    lmax: usize,
    map: AxisMap,
    input: &[T],
    out: &mut [T],
) -> Result<(), Error> {
    remap_with(lmax, map, input, out, super::by_matrix_l2)
}

/// [`remap_axes`] with `rotate` as the rotation: the map's matrix, or for an improper map
/// minus it (a rotation) followed by a sign flip of the odd bands.
#[inline(always)]
fn remap_with<T: Real>(
    lmax: usize,
    map: AxisMap,
    input: &[T],
    out: &mut [T],
    rotate: impl FnOnce(usize, &[T; 9], &[T], &mut [T]) -> Result<(), Error>,
) -> Result<(), Error> {
    let (input, out) = super::in_out(lmax, input, out)?;
    if map.is_proper() {
        return rotate(lmax, &map.matrix(), input, out);
    }
    let q = map.matrix::<T>().map(|v| -v);
    rotate(lmax, &q, input, out)?;
    for l in (1..=lmax).step_by(2) {
        if let Some(band) = out.get_mut(l * l..(l + 1) * (l + 1)) {
            for c in band {
                *c = -*c;
            }
        }
    }
    Ok(())
}

/// Right-handed z up to right-handed y up (three.js, Filament, glTF, OpenGL): [`remap_axes`]
/// with [`AxisMap::Z_UP_TO_Y_UP`], `(x, y, z) -> (x, z, -y)`, any `lmax`.
///
/// # Errors
/// As [`remap_axes`].
///
/// ```
/// let light: [f32; 4] = spharm::eval_const([0.0, 0.6, 0.8]).unwrap();
/// let mut out = [0.0f32; 4];
/// spharm::rotate::z_up_to_y_up(1, &light, &mut out).unwrap();
/// let want: [f32; 4] = spharm::eval_const([0.0, 0.8, -0.6]).unwrap();
/// assert!(out.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-6));
/// ```
pub fn z_up_to_y_up<T: Real>(lmax: usize, input: &[T], out: &mut [T]) -> Result<(), Error> {
    remap_axes(lmax, AxisMap::Z_UP_TO_Y_UP, input, out)
}

/// Right-handed y up to right-handed z up, the inverse of [`z_up_to_y_up`]: [`remap_axes`]
/// with [`AxisMap::Y_UP_TO_Z_UP`], `(x, y, z) -> (x, -z, y)`, any `lmax`.
///
/// # Errors
/// As [`remap_axes`].
///
/// ```
/// let light: [f64; 9] = spharm::eval_const([0.0, 1.0, 0.0]).unwrap(); // y-up "up"
/// let mut out = [0.0; 9];
/// spharm::rotate::y_up_to_z_up(2, &light, &mut out).unwrap();
/// let want: [f64; 9] = spharm::eval_const([0.0, 0.0, 1.0]).unwrap();
/// assert!(out.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn y_up_to_z_up<T: Real>(lmax: usize, input: &[T], out: &mut [T]) -> Result<(), Error> {
    remap_axes(lmax, AxisMap::Y_UP_TO_Z_UP, input, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all_maps() -> impl Iterator<Item = AxisMap> {
        let perms = [
            [1, 2, 3],
            [1, 3, 2],
            [2, 1, 3],
            [2, 3, 1],
            [3, 1, 2],
            [3, 2, 1],
        ];
        perms.into_iter().flat_map(|p| {
            (0..8).map(move |s: i8| {
                let sign = |b: i8| if s >> b & 1 == 1 { -1 } else { 1 };
                AxisMap::new([sign(0) * p[0], sign(1) * p[1], sign(2) * p[2]]).unwrap()
            })
        })
    }

    fn det(m: [f64; 9]) -> f64 {
        m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
            + m[2] * (m[3] * m[7] - m[4] * m[6])
    }

    #[test]
    fn properness_is_the_determinant_and_inverse_undoes() {
        let d = [0.25f64, -0.5, 2.0];
        let mut proper = 0;
        for m in all_maps() {
            assert_eq!(m.is_proper(), det(m.matrix()) > 0.0, "{m:?}");
            proper += m.is_proper() as usize;
            assert_eq!(m.inverse().apply(m.apply(d)), d, "{m:?}");
            let p = m.matrix::<f64>();
            let pd: [f64; 3] = core::array::from_fn(|i| {
                p[3 * i] * d[0] + p[3 * i + 1] * d[1] + p[3 * i + 2] * d[2]
            });
            assert_eq!(pd, m.apply(d));
        }
        assert_eq!(proper, 24);
    }

    #[test]
    fn new_rejects_non_permutations() {
        for bad in [[0, 1, 2], [1, 2, 4], [1, -1, 3], [3, 3, 3], [-4, 1, 2]] {
            assert_eq!(AxisMap::new(bad), Err(Error::Domain), "{bad:?}");
        }
    }
}
