//! Analytic lights projected onto the real basis. Every function here ADDS its light into
//! the coefficient buffer (`coeffs[k] += ...`), so a scene is built by calling several in
//! turn on one buffer; the sampled projections in [`project`](crate::project) overwrite.
//!
//! - A delta (directional) light of intensity `I` from `w0` (MATH.md (20)) projects to
//!   `L_{l,m} = I Y_{l,m}(w0)` ([`directional`]).
//! - Cones, spheres and hemispheres are zonal about their axis: their zonal coefficients
//!   have closed forms, rotated onto the axis by the addition theorem
//!   (`sum_m Y_{l,m}(a) Y_{l,m}(w) = (2l+1)/(4 pi) P_l(a . w)`).
//! - [`ambient`] adds a constant radiance (band 0 only).

use crate::basis::normalize;
use crate::basis::recurrence::real_basis_with;
use crate::error::{Error, prefix_mut};
use crate::index::checked_count;
use crate::range::{absorbed, basis_bound};
use crate::real::Real;

/// Adds a delta light (MATH.md (20)): `coeffs[k] += intensity * Y_k(dir / |dir|)` for the
/// `(lmax+1)^2` coefficients of bands `0..=lmax`.
///
/// Cost: one basis evaluation through the recurrence's sink (no buffer) plus `(lmax+1)^2`
/// additions; a second evaluation, to check before writing, only when
/// `|intensity| sqrt((2 lmax + 1)/(4 pi))` is so large (above about 1e291 in f64, 5e30 in
/// f32) that a sum could overflow. The contents of `coeffs` are not checked (NaN in stays
/// NaN).
///
/// # Errors
/// [`Error::LmaxTooLarge`], [`Error::BufferTooSmall`], [`Error::NonFinite`] for a
/// non-finite `dir` or `intensity`, [`Error::ZeroVector`], [`Error::Overflow`] when a
/// finite coefficient plus the light does not fit the type; `coeffs` is untouched then.
///
/// ```
/// let mut light = [0.0f32; 9];
/// spharm::light::directional(2, [0.0, 0.0, 1.0], 2.0, &mut light).unwrap();
/// assert!((light[2] - 2.0 * 0.488_602_5).abs() < 1e-6); // 2 Y_{1,0}(+z)
/// ```
pub fn directional<T: Real>(
    lmax: usize,
    dir: [T; 3],
    intensity: T,
    coeffs: &mut [T],
) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    let coeffs = prefix_mut(coeffs, n)?;
    if !intensity.is_finite() {
        return Err(Error::NonFinite);
    }
    let dir = normalize(dir)?;
    let bound = intensity.to_f64().abs() * basis_bound(lmax);
    if !absorbed::<T>(bound) && !directional_pass(lmax, dir, intensity, coeffs, false) {
        return Err(Error::Overflow);
    }
    directional_pass(lmax, dir, intensity, coeffs, true);
    Ok(())
}

/// One pass of [`directional`] over `coeffs` (exactly `(lmax+1)^2` long): adds the light
/// (`write`), or only checks that every sum is finite (returned).
#[inline(always)]
fn directional_pass<T: Real>(
    lmax: usize,
    dir: [T; 3],
    intensity: T,
    coeffs: &mut [T],
    write: bool,
) -> bool {
    let mut fits = true;
    match lmax {
        0..=2 => {
            let y = crate::basis::eval_l2(dir);
            for (c, &yk) in coeffs.iter_mut().zip(&y) {
                add_one(c, intensity * yk, write, &mut fits);
            }
        }
        _ => real_basis_with(lmax, dir, |_, k, y| {
            if let Some(c) = coeffs.get_mut(k) {
                add_one(c, intensity * y, write, &mut fits);
            }
        }),
    }
    fits
}

/// `*c += inc` (`write`), or `fits &= (*c + inc)` is finite: the two passes of an addition
/// that must write all or nothing. A pass is instantiated with a constant `write`. A
/// coefficient that is already NaN or infinite is not checked (it stays what it is).
#[inline(always)]
fn add_one<T: Real>(c: &mut T, inc: T, write: bool, fits: &mut bool) {
    if write {
        *c += inc;
    } else {
        *fits &= (*c + inc).is_finite() || !c.is_finite();
    }
}

/// Adds a zonal function rotated to axis `dir`: for `g(w) = h(dir . w)` with zonal
/// coefficients `z_l` (so that `h(cos t) = sum_l z_l Y_{l,0}(t)`), the coefficients are
/// `sqrt(4 pi/(2l+1)) z_l Y_{l,m}(dir)` (addition theorem), added to `coeffs`.
///
/// `zonal(l)` gives `z_l`; `bound` is at least every `|z_l|`, so at least every increment
/// (`|Y_{l,m}| <= sqrt((2l+1)/(4 pi))`). When the bound cannot rule out an overflowing sum,
/// a first pass checks every sum before anything is written. Every analytic light below
/// is this with its own `z_l`.
fn add_zonal<T: Real>(
    lmax: usize,
    dir: [T; 3],
    coeffs: &mut [T],
    bound: f64,
    mut zonal: impl FnMut(usize) -> f64,
) -> Result<(), Error> {
    let n = checked_count(lmax)?;
    let coeffs = prefix_mut(coeffs, n)?;
    let dir = normalize(dir)?;
    if !absorbed::<T>(bound) && !zonal_pass(lmax, dir, coeffs, &mut zonal, false) {
        return Err(Error::Overflow);
    }
    zonal_pass(lmax, dir, coeffs, &mut zonal, true);
    Ok(())
}

/// One pass of [`add_zonal`] over `coeffs` (exactly `(lmax+1)^2` long), as
/// [`directional_pass`]. `zonal` gives the same `z_l` however often it is asked.
#[inline(always)]
fn zonal_pass<T: Real>(
    lmax: usize,
    dir: [T; 3],
    coeffs: &mut [T],
    zonal: &mut impl FnMut(usize) -> f64,
    write: bool,
) -> bool {
    let four_pi = 4.0 * core::f64::consts::PI;
    // sqrt(4 pi/(2l+1)) z_l for each band, computed once per band as the basis visits it.
    let mut band_factor = |l: usize| T::from_f64((four_pi / (2 * l + 1) as f64).sqrt() * zonal(l));
    let mut fits = true;
    match lmax {
        0..=2 => {
            let mut factors = [T::ZERO; 3];
            for (l, f) in factors.iter_mut().enumerate() {
                *f = band_factor(l);
            }
            let y = crate::basis::eval_l2(dir);
            for (k, (c, &yk)) in coeffs.iter_mut().zip(&y).enumerate() {
                add_one(c, factors[k.isqrt().min(2)] * yk, write, &mut fits);
            }
        }
        _ => {
            // The recurrence emits column by column, so remember the factor of the band last
            // asked for instead of storing one per band.
            let mut cached = (usize::MAX, T::ZERO);
            real_basis_with(lmax, dir, |l, k, y| {
                if cached.0 != l {
                    cached = (l, band_factor(l));
                }
                if let Some(c) = coeffs.get_mut(k) {
                    add_one(c, cached.1 * y, write, &mut fits);
                }
            });
        }
    }
    fits
}

/// The cap integrals `I_l = integral_{1-u}^{1} P_l(x) dx` for the band sequence the
/// zonal sum visits (each column walks `l = m, m+1, ...`), from `u = 1 - cos(angle)` given
/// accurately by the caller.
///
/// `I_0 = u` and `I_l = (P_{l-1} - P_{l+1}) / (2l+1)` for `l >= 1`. Both differences come
/// from the difference form of the Legendre recurrence at `x = 1 - u`:
/// `d_l = P_l - P_{l-1} = ((l-1)/l) d_{l-1} - ((2l-1)/l) u P_{l-1}`, `d_1 = -u`, which keeps
/// full relative accuracy for tiny caps (where `cos(angle)` rounds to 1). Stepping forward
/// costs `O(1)` per band; a new column restarts it, so a whole projection is `O(lmax^2)`.
struct CapCursor {
    u: f64,
    /// The recurrence stands at band `n`: `p = P_n`, `d = d_n`, `d_prev = d_{n-1}`.
    n: usize,
    p: f64,
    d: f64,
    d_prev: f64,
}

impl CapCursor {
    fn new(u: f64) -> Self {
        CapCursor {
            u,
            n: 1,
            p: 1.0 - u,
            d: -u,
            d_prev: 0.0,
        }
    }

    fn integral(&mut self, l: usize) -> f64 {
        if l == 0 {
            return self.u;
        }
        if self.n > l + 1 {
            *self = CapCursor::new(self.u);
        }
        while self.n < l + 1 {
            let k = self.n as f64;
            let next = (k / (k + 1.0)) * self.d - ((2.0 * k + 1.0) / (k + 1.0)) * self.u * self.p;
            self.d_prev = self.d;
            self.d = next;
            self.p += next;
            self.n += 1;
        }
        -(self.d_prev + self.d) / (2 * l + 1) as f64
    }
}

/// Adds a uniform cap: radiance `r` within the cone `w . dir > 1 - u`, zero outside, with
/// zonal coefficients `z_l = 2 pi r sqrt((2l+1)/(4 pi)) I_l` rotated to `dir`.
fn add_cap<T: Real>(
    lmax: usize,
    dir: [T; 3],
    u: f64,
    r: f64,
    coeffs: &mut [T],
) -> Result<(), Error> {
    let mut cap = CapCursor::new(u);
    // |I_l| <= u, since |P_l| <= 1.
    let bound = 2.0 * core::f64::consts::PI * r.abs() * u * basis_bound(lmax);
    add_zonal(lmax, dir, coeffs, bound, |l| {
        2.0 * core::f64::consts::PI
            * r
            * libm::sqrt((2 * l + 1) as f64 / (4.0 * core::f64::consts::PI))
            * cap.integral(l)
    })
}

/// Adds a uniform cone (or distant disk) light: radiance `radiance` within angular radius
/// `angle` (radians, in `(0, pi]`) of `dir`, zero outside.
///
/// Zonal coefficients `z_l = 2 pi radiance sqrt((2l+1)/(4 pi)) integral_{cos angle}^{1}
/// P_l(x) dx`, in closed form, rotated to `dir`. Its total power is
/// `radiance * 2 pi (1 - cos angle)` (the solid angle). Cost: `O(lmax^2)`; accurate for
/// arbitrarily small cones (the integrals are formed from `1 - cos angle = 2 sin^2(angle/2)`
/// by a difference recurrence, never from `cos angle`).
///
/// # Errors
/// [`Error::Domain`] for `angle` outside `(0, pi]`, [`Error::NonFinite`] for non-finite
/// inputs, [`Error::ZeroVector`], [`Error::BufferTooSmall`], [`Error::Overflow`] when a
/// finite coefficient plus the light does not fit the type; nothing is written then.
///
/// ```
/// // A cone of half-angle pi is the whole sphere: ambient.
/// let mut c = [0.0f64; 4];
/// spharm::light::cone(1, [0.0, 0.0, 1.0], core::f64::consts::PI, 1.0, &mut c).unwrap();
/// assert!((c[0] - (4.0 * core::f64::consts::PI).sqrt()).abs() < 1e-14 && c[2].abs() < 1e-15);
/// ```
pub fn cone<T: Real>(
    lmax: usize,
    dir: [T; 3],
    angle: T,
    radiance: T,
    coeffs: &mut [T],
) -> Result<(), Error> {
    let (a, r) = (angle.to_f64(), radiance.to_f64());
    if !a.is_finite() || !r.is_finite() {
        return Err(Error::NonFinite);
    }
    // Compared with pi in the caller's precision: f32's nearest pi is above the real one.
    if !(angle > T::ZERO && angle <= T::PI) {
        return Err(Error::Domain);
    }
    // 1 - cos(a) = 2 sin^2(a/2), without cancellation for small cones.
    let half = crate::trig::sin(0.5 * a);
    add_cap(lmax, dir, 2.0 * half * half, r, coeffs)
}

/// Adds a spherical light of uniform `radiance`, radius `radius`, centre at distance
/// `distance` along `dir`: seen from the origin it is a cone of half-angle
/// `asin(radius / distance)` ([`cone`]), computed from `radius / distance` directly so
/// that arbitrarily small (distant) lights stay accurate.
///
/// # Errors
/// [`Error::Domain`] unless `0 < radius < distance`; otherwise as [`cone`].
///
/// ```
/// let mut c = [0.0f32; 9];
/// spharm::light::sphere(2, [0.0, 1.0, 0.0], 1.0, 10.0, 5.0, &mut c).unwrap();
/// assert!(c[1] > 0.0); // Y_{1,-1} ~ y: the light is towards +y
/// ```
pub fn sphere<T: Real>(
    lmax: usize,
    dir: [T; 3],
    radius: T,
    distance: T,
    radiance: T,
    coeffs: &mut [T],
) -> Result<(), Error> {
    let (r, d) = (radius.to_f64(), distance.to_f64());
    if !r.is_finite() || !d.is_finite() {
        return Err(Error::NonFinite);
    }
    if !(r > 0.0 && r < d) {
        return Err(Error::Domain);
    }
    let rad = radiance.to_f64();
    if !rad.is_finite() {
        return Err(Error::NonFinite);
    }
    // 1 - cos(asin s) = s^2 / (1 + sqrt(1 - s^2)): accurate however small the light looks
    // (an underflowing s^2 adds nothing, which is the light's contribution to rounding).
    let s = r / d;
    add_cap(
        lmax,
        dir,
        s * s / (1.0 + libm::sqrt((1.0 - s) * (1.0 + s))),
        rad,
        coeffs,
    )
}

/// Adds a constant (ambient) environment of radiance `radiance` in every direction: only
/// `L_{0,0}` changes, by `radiance * sqrt(4 pi)`. Its irradiance is `pi * radiance` at every
/// normal.
///
/// # Errors
/// [`Error::NonFinite`], [`Error::BufferTooSmall`], [`Error::LmaxTooLarge`],
/// [`Error::Overflow`] when `L_{0,0}` plus the light does not fit the type; nothing is
/// written then.
///
/// ```
/// let mut c = [0.0f64; 9];
/// spharm::light::ambient(2, 0.5, &mut c).unwrap();
/// assert!((spharm::irradiance(2, &c, [0.0, 1.0, 0.0]).unwrap() - 0.5 * core::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn ambient<T: Real>(lmax: usize, radiance: T, coeffs: &mut [T]) -> Result<(), Error> {
    let coeffs = prefix_mut(coeffs, checked_count(lmax)?)?;
    if !radiance.is_finite() {
        return Err(Error::NonFinite);
    }
    if let Some(c) = coeffs.first_mut() {
        let next = *c + radiance * T::from_f64(libm::sqrt(4.0 * core::f64::consts::PI));
        if c.is_finite() && !next.is_finite() {
            return Err(Error::Overflow);
        }
        *c = next;
    }
    Ok(())
}

/// Adds a two-colour hemisphere environment: radiance `sky` for directions with
/// `w . up > 0` and `ground` below (a common ambient model).
///
/// Zonal about `up` with `z_l = 2 pi sqrt((2l+1)/(4 pi)) (sky + (-1)^l ground) integral_0^1
/// P_l(x) dx`, in closed form. Cost: `O(lmax^2)`.
///
/// # Errors
/// [`Error::NonFinite`], [`Error::ZeroVector`] for `up`, [`Error::BufferTooSmall`],
/// [`Error::Overflow`] when a finite coefficient plus the light does not fit the type;
/// nothing is written then.
///
/// ```
/// let mut c = [0.0f64; 4];
/// spharm::light::hemisphere(1, [0.0, 0.0, 1.0], 1.0, 1.0, &mut c).unwrap(); // uniform
/// assert!((c[0] - (4.0 * core::f64::consts::PI).sqrt()).abs() < 1e-14 && c[2].abs() < 1e-15);
/// ```
pub fn hemisphere<T: Real>(
    lmax: usize,
    up: [T; 3],
    sky: T,
    ground: T,
    coeffs: &mut [T],
) -> Result<(), Error> {
    let (s, g) = (sky.to_f64(), ground.to_f64());
    if !s.is_finite() || !g.is_finite() {
        return Err(Error::NonFinite);
    }
    let mut cap = CapCursor::new(1.0);
    let bound = 2.0 * core::f64::consts::PI * (s.abs() + g.abs()) * basis_bound(lmax);
    add_zonal(lmax, up, coeffs, bound, |l| {
        let sign = if l % 2 == 0 { 1.0 } else { -1.0 };
        2.0 * core::f64::consts::PI
            * libm::sqrt((2 * l + 1) as f64 / (4.0 * core::f64::consts::PI))
            * (s + sign * g)
            * cap.integral(l)
    })
}
