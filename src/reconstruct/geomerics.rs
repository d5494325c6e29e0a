//! Non-negative reconstruction from l <= 1 coefficients (Hazel, "Reconstructing diffuse
//! lighting from spherical harmonic data", Geomerics / Enlighten).

use crate::error::Error;
use crate::kernels::l2::{C00, C1};
use crate::real::Real;

/// Hazel's curve from the mean `r0` and the linear vector `r1` of a linear reconstruction
/// `r0 + 2 r1 . n`: `r0 (a + (1 - a)(p + 1) q^p)` with `q = (1 + n . r1/|r1|)/2`,
/// `r = min(|r1|/r0, 1)`, `p = 1 + 2r`, `a = (1 - r)/(1 + r)`; 0 for `r0 <= 0`, `r0` for
/// `r1 = 0`.
fn hazel(r0: f64, r1: [f64; 3], n: [f64; 3]) -> f64 {
    // r0 is finite (the inputs are checked).
    if r0 <= 0.0 {
        return 0.0;
    }
    // Components beyond 1e150 would overflow the squares: scaled to the largest first.
    let big = r1[0].abs().max(r1[1].abs()).max(r1[2].abs());
    let r1 = if big > 1e150 { r1.map(|c| c / big) } else { r1 };
    let unit = libm::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
    if unit == 0.0 {
        return r0;
    }
    let len = if big > 1e150 { big * unit } else { unit };
    let cos = (r1[0] * n[0] + r1[1] * n[1] + r1[2] * n[2]) / unit;
    let q = (0.5 * (1.0 + cos)).clamp(0.0, 1.0);
    let r = (len / r0).min(1.0);
    let p = 1.0 + 2.0 * r;
    let a = (1.0 - r) / (1.0 + r);
    r0 * (a + (1.0 - a) * (p + 1.0) * libm::pow(q, p))
}

fn prepare<T: Real>(l1: &[T; 4], n: [T; 3]) -> Result<([f64; 4], [f64; 3]), Error> {
    if !l1.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite);
    }
    let n = crate::basis::normalize(n.map(|c| c.to_f64()))?;
    Ok((l1.map(|c| c.to_f64()), n))
}

/// Geomerics' non-negative irradiance from l <= 1 lighting `l1 = [L_{0,0}, L_{1,-1},
/// L_{1,0}, L_{1,1}]` (spharm's orthonormal real basis) at normal `n` (normalized inside).
///
/// The linear l <= 1 irradiance ([`irradiance`](fn@crate::irradiance) at lmax = 1) is
/// `E_lin(n) = R0 + 2 R1 . n` with `R0 = pi Y_{0,0} L_{0,0} = sqrt(pi)/2 L_{0,0}` and
/// `R1 = (pi/3) sqrt(3/(4 pi)) (L_{1,1}, L_{1,-1}, L_{1,0})`; for non-negative lighting
/// `|R1| <= R0` (equality for a single directional light). Hazel replaces it by
/// `E(n) = R0 (a + (1 - a)(p + 1) q^p)`, `q = (1 + n . R1/|R1|)/2`, `r = |R1|/R0`,
/// `p = 1 + 2r`, `a = (1 - r)/(1 + r)`. What it guarantees (checked in
/// `tests/reconstruct.rs` by quadrature):
/// - `E >= 0` everywhere (`r` is clamped to 1 for lighting that is not non-negative; the
///   result is 0 when `R0 <= 0`);
/// - the same mean as `E_lin` over the sphere, `R0` (so the same `L_{0,0}` and total
///   energy): `q` is uniform on `[0, 1]` over the sphere and `(p + 1) q^p` has mean 1;
/// - the first moment points along `R1`, with magnitude `R0 (1 - a) p/(p + 2)` against
///   `E_lin`'s `2 r R0 / 3`: equal to first order in `r`, 10% low at `r = 1`;
/// - for an isotropic environment (`R1 = 0`) `E = R0 = E_lin`;
/// - for one directional light of intensity `I` (`r = 1`): `E = I ((1 + cos t)/2)^3`,
///   whose RMS error over the sphere against the exact `max(cos t, 0)` is 0.0572 I against
///   the linear l <= 1 reconstruction's 0.1443 I, the largest error 0.125 I against 0.25 I
///   (`tests/reconstruct.rs`, mpmath in `tests/data/generate_reconstruct.py`).
///
/// Computed in f64 (libm `pow`), rounded once to `T`.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite input, [`Error::ZeroVector`] for `n = 0`,
/// [`Error::Overflow`] when the result does not fit `T` (f32 coefficients near its largest
/// value).
///
/// ```
/// // A directional light from +z: E = ((1 + cos t)/2)^3, which is 0 only at -z.
/// let mut l = [0.0f64; 4];
/// spharm::light::directional(1, [0.0, 0.0, 1.0], 1.0, &mut l).unwrap();
/// let e = spharm::reconstruct::geomerics_irradiance(&l, [1.0, 0.0, 0.0]).unwrap();
/// assert!((e - 0.125).abs() < 1e-14);
/// ```
///
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::ZeroVector`]: crate::Error::ZeroVector
pub fn geomerics_irradiance<T: Real>(l1: &[T; 4], n: [T; 3]) -> Result<T, Error> {
    let (c, n) = prepare(l1, n)?;
    let pi = core::f64::consts::PI;
    let k = pi / 3.0 * C1;
    let r0 = pi * C00 * c[0];
    crate::range::finite(T::from_f64(hazel(r0, [k * c[3], k * c[1], k * c[2]], n)))
}

/// The same curve applied to the radiance itself: `L_lin(n) = R0 + 2 R1 . n` with
/// `R0 = Y_{0,0} L_{0,0}` and `R1 = sqrt(3/(4 pi))/2 (L_{1,1}, L_{1,-1}, L_{1,0})`, replaced
/// by `R0 (a + (1 - a)(p + 1) q^p)` as in [`geomerics_irradiance`] (how Enlighten-style
/// probes are commonly shaded). Non-negative with the mean of `L_lin`. A non-negative
/// radiance can have `|R1|` up to `1.5 R0` (a delta light): `r` is clamped to 1 then, so
/// the reconstruction keeps the mean and direction but is broader than the light.
///
/// # Errors
/// As [`geomerics_irradiance`].
///
/// ```
/// let l = [(4.0 * core::f32::consts::PI).sqrt(), 0.0, 0.0, 0.0]; // radiance 1 everywhere
/// assert!((spharm::reconstruct::geomerics_radiance(&l, [0.0, 1.0, 0.0]).unwrap() - 1.0).abs() < 1e-6);
/// ```
pub fn geomerics_radiance<T: Real>(l1: &[T; 4], n: [T; 3]) -> Result<T, Error> {
    let (c, n) = prepare(l1, n)?;
    let k = 0.5 * C1;
    crate::range::finite(T::from_f64(hazel(
        C00 * c[0],
        [k * c[3], k * c[1], k * c[2]],
        n,
    )))
}
