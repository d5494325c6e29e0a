//! Cube maps: six square faces, each texel weighted by its exact solid angle (the
//! closed form of the projected area of a texel on the unit cube), sums in f64.

use super::texels::{TexelSource, accumulate_texels};
use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::real::Real;

/// The OpenGL cube-map faces in storage order, as `(major axis, s axis, t axis)` signs:
/// the direction of face coordinates `(u, v)` in `[-1, 1]^2` is
/// `major + u * s_axis + v * t_axis` (OpenGL 4.6 table 8.19, `u = 2s - 1`, `v = 2t - 1`).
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
/// per texel and pass, `O(size^2 channels lmax^2)` (measured on a shared x86-64 machine under
/// load, 6 x 256^2 x 3: 0.16 s in f64 and 0.5 s in f32 at `lmax = 8`, 14 s at `lmax = 64`).
///
/// # Errors
/// As [`equirect`](super::equirect()): [`Error::BadImage`] for a zero size or channel count;
/// [`Error::BufferTooSmall`] for short `faces` (`6 size^2 channels`) or `out`;
/// [`Error::NonFinite`] for a NaN or infinite texel. Nothing is written on error.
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
    let faces = prefix(faces, count)?;
    let out = prefix_mut(out, outputs)?;
    if !faces.iter().all(|p| p.is_finite()) {
        return Err(Error::NonFinite);
    }
    let source = CubeTexels {
        faces,
        size,
        channels,
    };
    accumulate_texels(lmax, channels, out, &source);
    Ok(())
}

/// The texels of a cube map (see [`cubemap`] for the layout).
struct CubeTexels<'a, T> {
    faces: &'a [T],
    size: usize,
    channels: usize,
}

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
