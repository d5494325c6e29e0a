//! Lambertian irradiance (MATH.md (15)-(18)), the Funk-Hecke convolution with zonal
//! kernels (MATH.md (11)-(14)), and what a band limit costs in accuracy: truncation error
//! and the band limit a tolerance needs.
//!
//! Conventions: for the clamped cosine `max(cos t, 0)` the convolution factor of band `l`
//! is the Lambert `A_hat_l` ([`lambert`]), and the irradiance of lighting `L` at normal `n`
//! is `E(n) = sum_{l,m} A_hat_l L_{l,m} Y_{l,m}(n)` (MATH.md (17)). `E` is irradiance
//! (W/m^2 for radiance in W/(m^2 sr)); the radiance leaving a Lambertian surface of albedo
//! `rho` is `rho / pi * E`, not `rho * E` ([`exit_radiance`]).

pub(crate) mod convolve;
mod truncation;

pub use convolve::{convolve, zonal_coeffs, zonal_nodes};
pub use truncation::{
    ErrorMeasure, Tolerance, bands_for_tolerance, error_bound, mean, radiance_rms_error, rms_error,
};

use crate::basis::normalize;
use crate::basis::recurrence::real_basis_with;
use crate::error::{Error, prefix, prefix_mut};
use crate::index::checked_count;
use crate::kernels::l2::{self, LAMBERT_L2, Slot};
use crate::kernels::l2_lanes;
use crate::kernels::lane::Simd;
use crate::kernels::tile::{self, Dot, Form, SmallTile, TILE_LMAX, TILED, Tile};
use crate::real::Real;

/// `A_hat_l` in f64 from the closed form MATH.md (35):
/// `pi, 2 pi/3`, 0 for odd `l >= 3`, and for even `l >= 2`
/// `2 pi (-1)^(l/2 - 1) / ((l+2)(l-1)) * l! / (2^l ((l/2)!)^2)`.
/// The central binomial factor `c_l = l!/(2^l ((l/2)!)^2)` is built as
/// `c_l = c_{l-2} (l-1)/l` (no factorials).
const fn lambert_f64(l: usize) -> f64 {
    let pi = core::f64::consts::PI;
    match l {
        0 => pi,
        1 => 2.0 * pi / 3.0,
        _ if l % 2 == 1 => 0.0,
        _ => {
            let mut c = 1.0;
            let mut j = 2;
            while j <= l {
                c = c * (j - 1) as f64 / j as f64;
                j += 2;
            }
            let sign = if (l / 2) % 2 == 1 { 1.0 } else { -1.0 };
            sign * 2.0 * pi * c / ((l + 2) * (l - 1)) as f64
        }
    }
}

/// `A_hat_l` is tabulated for `l <= 64` (520 bytes), the band limits the batches and the
/// sampled projections run at.
const LAMBERT_TABLE_LEN: usize = 65;
static LAMBERT_TABLE: [f64; LAMBERT_TABLE_LEN] = {
    let mut t = [0.0; LAMBERT_TABLE_LEN];
    let mut l = 0;
    while l < LAMBERT_TABLE_LEN {
        t[l] = lambert_f64(l);
        l += 1;
    }
    t
};

/// `A_hat_l` without checks: the table for `l <= 64`, the `O(l)` closed form beyond.
#[cfg_attr(not(debug_assertions), inline(always))]
fn lambert_unchecked<T: Real>(l: usize) -> T {
    T::from_f64(match LAMBERT_TABLE.get(l) {
        Some(&a) => a,
        None => lambert_f64(l),
    })
}

/// `A_hat_l Y_k(n)` for the nine l <= 2 coefficients at a unit normal: the closed-form
/// basis times constants of `T` (no table look-up, no conversion from f64 at run time).
#[cfg_attr(not(debug_assertions), inline(always))]
fn lambert_basis_l2<T: Real>(normal: [T; 3]) -> [T; 9] {
    const A0: f64 = LAMBERT_L2[0];
    const A1: f64 = LAMBERT_L2[1];
    const A2: f64 = LAMBERT_L2[2];
    let y = crate::basis::eval_l2(normal);
    let (a0, a1, a2) = (T::from_f64(A0), T::from_f64(A1), T::from_f64(A2));
    [
        a0 * y[0],
        a1 * y[1],
        a1 * y[2],
        a1 * y[3],
        a2 * y[4],
        a2 * y[5],
        a2 * y[6],
        a2 * y[7],
        a2 * y[8],
    ]
}

/// The Lambert factor `A_hat_l = sqrt(4 pi/(2l+1)) A_l` of the clamped cosine
/// `max(cos t, 0)` (MATH.md (16)-(18)): `pi, 2 pi/3, pi/4, 0, -pi/24, 0, pi/64, ...`, zero for
/// odd `l >= 3`.
///
/// Cost: a table read for `l <= 32`, `O(l)` operations beyond. Accuracy: within 2 ulp of
/// mpmath's numerical integral for l <= 64 (`tests/irradiance.rs`).
///
/// # Errors
/// [`Error::LmaxTooLarge`] for `l > LMAX_LIMIT`.
///
/// ```
/// let a2: f64 = spharm::irradiance::lambert(2).unwrap();
/// assert!((a2 - core::f64::consts::PI / 4.0).abs() < 1e-15);
/// ```
pub fn lambert<T: Real>(l: usize) -> Result<T, Error> {
    if l > crate::LMAX_LIMIT {
        return Err(Error::LmaxTooLarge);
    }
    Ok(lambert_unchecked(l))
}

pub(super) fn check_finite<T: Real>(v: &[T]) -> Result<(), Error> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

/// The irradiance `E(n) = sum_{l <= lmax} sum_m A_hat_l L_{l,m} Y_{l,m}(n / |n|)` of one
/// channel of lighting coefficients `light` (ACN, `(lmax+1)^2` used) at normal `n` (MATH.md (17)).
///
/// This is irradiance, not exit radiance: a Lambertian surface of albedo `rho` reflects
/// `rho / pi * E`. Odd bands `l >= 3` contribute nothing (`A_hat_l = 0`) and are skipped.
/// No buffer is needed: the basis is consumed as the recurrence produces it.
/// Cost: one basis evaluation of order `lmax` plus `(lmax+1)^2` multiply-adds.
///
/// In f32, close to a pole (`x^2 + y^2` of the unit normal below about `2^(-200/(lmax+2))`,
/// where the smallest basis values would leave f32's range), the sum is formed in f64 from
/// the f32 unit normal and rounded once; [`eval_batch`] does the same there.
///
/// # Errors
/// [`Error::LmaxTooLarge`], [`Error::BufferTooSmall`] when `light` is shorter than
/// `(lmax+1)^2`, [`Error::NonFinite`] for a non-finite coefficient or normal,
/// [`Error::ZeroVector`] for a zero normal, [`Error::Overflow`] when the irradiance (or a
/// partial sum) leaves the type's range.
///
/// ```
/// // A constant environment L(w) = 1 has L_00 = sqrt(4 pi); every normal receives E = pi.
/// let light = [(4.0 * core::f64::consts::PI).sqrt(), 0.0, 0.0, 0.0];
/// let e = spharm::irradiance(1, &light, [0.3, -0.2, 0.9]).unwrap();
/// assert!((e - core::f64::consts::PI).abs() < 1e-14);
/// ```
pub fn eval<T: Real>(lmax: usize, light: &[T], normal: [T; 3]) -> Result<T, Error> {
    let light = prefix(light, checked_count(lmax)?)?;
    check_finite(light)?;
    let normal = normalize(normal)?;
    // Evaluate only the bands that can contribute: none past the last non-zero band whose
    // Lambert factor is not zero.
    let Some(lmax) = contributing_lmax(lmax, light) else {
        return Ok(T::ZERO);
    };
    crate::range::finite(one_normal(lmax, light, normal))
}

/// The irradiance at a unit normal for `lmax = contributing_lmax(..)`: the closed form for
/// `lmax <= 2`, on [`TILED`] targets the one-lane tile of `kernels::tile` with the Lambert
/// factors applied as the bands arrive (`(A_hat_l L_k) Y_k`, odd `l >= 3` skipped), else,
/// and near the poles, the recurrence summed as it is produced. An f32 normal closer to a
/// pole than the f32 tiles go ([`tile::pole_threshold`]) takes a one-lane f64 tile at the
/// same unit direction, its sum rounded once (the batch's [`tile::irradiance_near`] gives
/// the same bits), where f64's threshold allows.
#[inline(never)]
fn one_normal<T: Real>(lmax: usize, light: &[T], normal: [T; 3]) -> T {
    if lmax <= 2 {
        let n = (lmax + 1) * (lmax + 1);
        let mut e = T::ZERO;
        for (&lk, &ay) in light.iter().zip(&lambert_basis_l2(normal)).take(n) {
            e += lk * ay;
        }
        return e;
    }
    if TILED && lmax <= TILE_LMAX {
        let [x, y, z] = normal;
        let rho2 = x * x + y * y;
        let form = if z.abs() > T::POLE_X {
            Form::Polar
        } else {
            Form::Standard
        };
        if rho2 >= tile::pole_threshold::<T>(lmax) && Tile::<Simd<T, 1>>::serves_form(lmax, form) {
            let lanes = [Simd([x]), Simd([y]), Simd([z])];
            let a = lambert_bands::<T>(lmax);
            macro_rules! exact {
                ($($l:literal)*) => {
                    match lmax {
                        $($l => {
                            let mut t = Tile::<Simd<T, 1>, { ($l + 1) * ($l + 1) }, { 2 * ($l + 1) }>::new(
                                Simd([T::ZERO]),
                            );
                            let mut dot = Dot::new(light, &a);
                            tile::tile_rows($l, form, &lanes, &mut t, &mut dot);
                            return dot.sum().0[0];
                        })*
                        _ => {
                            let mut t = Tile::<Simd<T, 1>>::new(Simd([T::ZERO]));
                            let mut dot = Dot::new(light, &a);
                            tile::tile_rows(lmax, form, &lanes, &mut t, &mut dot);
                            return dot.sum().0[0];
                        }
                    }
                };
            }
            exact!(3 4 5 6 7 8 9 10);
        }
        // f32 near a pole: the smallest values would leave f32's range, not f64's.
        if core::mem::size_of::<T>() == 4 && rho2 < tile::pole_threshold::<T>(lmax) {
            let w = normal.map(T::to_f64);
            let polar_tiles = Tile::<Simd<f64, 1>>::serves_form(lmax, Form::Polar);
            if let Some(form) = tile::wide_form(lmax, w, polar_tiles) {
                let a = lambert_bands::<f64>(lmax);
                let mut t = Tile::<Simd<f64, 1>>::new(Simd([0.0]));
                let mut dot = Dot::<f64, Simd<f64, 1>, T>::new(light, &a);
                tile::tile_rows(lmax, form, &w.map(|c| Simd([c])), &mut t, &mut dot);
                return T::from_f64(dot.sum().0[0]);
            }
        }
    }
    recurrence_sum(lmax, light, normal)
}

/// `A_hat_l` in `T` for the bands `0..=min(lmax, TILE_LMAX)`, the band factors of the
/// tiles' [`Dot`] (each weight `A_hat_l L_k` rounded once, as the summing recurrence forms
/// it).
#[cfg_attr(not(debug_assertions), inline(always))]
fn lambert_bands<T: Real>(lmax: usize) -> [T; TILE_LMAX + 1] {
    let mut a = [T::ZERO; TILE_LMAX + 1];
    for (l, a) in a.iter_mut().enumerate().take(lmax + 1) {
        *a = lambert_unchecked(l);
    }
    a
}

/// The irradiance at a unit normal from the recurrence, summed as it is produced (any
/// band limit, any direction: extended range near the poles).
#[inline(never)]
fn recurrence_sum<T: Real>(lmax: usize, light: &[T], normal: [T; 3]) -> T {
    // Four partial sums (by k mod 4), so that the additions do not wait on each other.
    let mut e = [T::ZERO; 4];
    let mut lambert = LambertCursor::default();
    real_basis_with(lmax, normal, |l, k, y| {
        if l < 3 || l % 2 == 0 {
            if let (Some(&lk), Some(e)) = (light.get(k), e.get_mut(k % 4)) {
                *e += T::from_f64(lambert.at(l)) * lk * y;
            }
        }
    });
    (e[0] + e[1]) + (e[2] + e[3])
}

/// An upper bound on `sum_l |A_hat_l| (2l+1) / sqrt(4 pi)` over all bands (about 5.31 at
/// the band limit) that is also above `pi`: with `|sum_m L_{l,m} Y_{l,m}| <=
/// max |L| (2l+1)/sqrt(4 pi)`, the irradiance, every partial sum of it and every product
/// `A_hat_l L_{l,m}` are at most `max |L|` times this.
const IRRADIANCE_BOUND: f64 = 8.0;

/// `A_hat_l` for the band sequence the recurrence visits (each column walks
/// `l = m, m+1, ..., lmax`): consecutive even bands follow
/// `A_hat_{l+2} = -A_hat_l (l-1)/(l+4)`, so a column costs `O(1)` per band after its first
/// even band (table or `O(l)` closed form). Irradiance stays `O(lmax^2)`.
#[derive(Default)]
struct LambertCursor {
    /// The last even band asked for (0 before the first) and its factor.
    even: Option<(usize, f64)>,
}

impl LambertCursor {
    fn at(&mut self, l: usize) -> f64 {
        if l % 2 == 1 {
            return lambert_f64(l.min(3));
        }
        // The table where it reaches: a lookup, not a division on the chain of the walk.
        if let Some(&a) = LAMBERT_TABLE.get(l) {
            return a;
        }
        let a = match self.even {
            Some((prev, a)) if prev == l => a,
            Some((prev, a)) if prev + 2 == l && prev >= 2 => {
                -a * (prev - 1) as f64 / (prev + 4) as f64
            }
            _ => lambert_f64(l),
        };
        self.even = Some((l, a));
        a
    }
}

/// The last band `l <= lmax` with a non-zero Lambert factor (`l <= 2` or even) and a
/// non-zero coefficient; `None` when no band contributes.
fn contributing_lmax<T: Real>(lmax: usize, light: &[T]) -> Option<usize> {
    (0..=lmax).rev().find(|&l| {
        (l <= 2 || l % 2 == 0)
            && light
                .get(l * l..(l + 1) * (l + 1))
                .is_some_and(|band| band.iter().any(|&c| c != T::ZERO))
    })
}

/// The smallest band limit `L <= lmax` whose irradiance stays within `rms_tolerance` of the
/// irradiance of all `lmax` bands, as an RMS over the sphere (Parseval, MATH.md (97)):
/// `sqrt(sum_{L < l <= lmax} A_hat_l^2 |L_l|^2 / (4 pi))`, with `|L_l|` the norm of band `l`.
///
/// This is how a scene skips the bands it does not need: a smooth sky stops at `L = 2`, a
/// sharp light asks for more. The bound is against the given coefficients, not the
/// unknown bands beyond `lmax`. Odd bands `l >= 3` never count (`A_hat_l = 0`).
/// Cost: `(lmax+1)^2` multiply-adds.
///
/// # Errors
/// [`Error::LmaxTooLarge`], [`Error::BufferTooSmall`], [`Error::NonFinite`] for a
/// non-finite coefficient or tolerance, [`Error::Domain`] for a negative tolerance.
pub(crate) fn bands_needed<T: Real>(
    lmax: usize,
    light: &[T],
    rms_tolerance: T,
) -> Result<usize, Error> {
    let light = prefix(light, checked_count(lmax)?)?;
    check_finite(light)?;
    if !rms_tolerance.is_finite() {
        return Err(Error::NonFinite);
    }
    if rms_tolerance < T::ZERO {
        return Err(Error::Domain);
    }
    let budget = rms_tolerance.to_f64() * rms_tolerance.to_f64() * 4.0 * core::f64::consts::PI;
    // Accumulate the tail from the top band down; stop at the first band that breaks it.
    let mut tail = 0.0f64;
    for l in (1..=lmax).rev() {
        let a = lambert_f64(l);
        let band: f64 = light
            .get(l * l..(l + 1) * (l + 1))
            .map_or(0.0, |b| b.iter().map(|c| c.to_f64() * c.to_f64()).sum());
        tail += a * a * band;
        if tail > budget {
            return Ok(l);
        }
    }
    Ok(0)
}

/// [`eval`] at many normals: `out[i] = E(normals[i] / |normals[i]|)`.
///
/// The basis is summed against the coefficients times the Lambert factors
/// (`A_hat_l L_{l,m}`) as it is formed, several normals at a time: for `lmax <= 2`
/// by the closed form of the basis batch, for `3 <= lmax <= 64` (on x86-64 and aarch64) by
/// its lane kernels, which skip the odd bands `l >= 3`. The sums run in another order than
/// [`eval`]'s, so the two agree to rounding, not bit for bit: within `1e-14` (f64) and
/// `2e-6` (f32) of `sum |A_hat_l L_{l,m} Y_{l,m}(n)|`. f32 normals close to a pole are
/// summed in f64 lanes, as [`eval`] sums them.
///
/// # Errors
/// As [`eval`], plus [`Error::BufferTooSmall`] when `out` is shorter than `normals`;
/// every normal is checked before anything is written, and so is every irradiance when
/// the coefficients are so large (above about 1e307 in f64, 2e37 in f32) that one could
/// leave the type's range.
///
/// ```
/// let light = [(4.0 * core::f64::consts::PI).sqrt(), 0.0, 0.0, 0.0];
/// let mut e = [0.0; 2];
/// spharm::irradiance::eval_batch(1, &light, &[[0.0, 0.0, 1.0], [1.0, 1.0, 0.0]], &mut e).unwrap();
/// assert!((e[1] - core::f64::consts::PI).abs() < 1e-14);
/// ```
pub fn eval_batch<T: Real>(
    lmax: usize,
    light: &[T],
    normals: &[[T; 3]],
    out: &mut [T],
) -> Result<(), Error> {
    let light = prefix(light, checked_count(lmax)?)?;
    prefix_mut(out, normals.len())?;
    eval_batch_into(lmax, light, normals, |k| prefix_mut(out, k))
}

/// [`eval_batch`] with the output obtained only once every check has passed:
/// `out(normals.len())` is called once, then written in full. This is how the C ABI keeps a
/// caller's buffer untouched on error.
///
/// # Errors
/// As [`eval_batch`], and whatever `out` returns.
#[doc(hidden)]
pub fn eval_batch_into<'a, T: Real>(
    lmax: usize,
    light: &[T],
    normals: &[[T; 3]],
    out: impl FnOnce(usize) -> Result<&'a mut [T], Error>,
) -> Result<(), Error> {
    let ordinary = l2::all_ordinary(normals);
    eval_batch_with(
        lmax,
        light,
        normals,
        ordinary,
        out,
        |lmax, light, normals, out| {
            if core::mem::size_of::<T>() == 4 {
                batch_slots::<T, Simd<T, 8>, Simd<T, 8>, T>(lmax, light, normals, ordinary, out);
            } else {
                batch_slots::<T, Simd<T, 4>, Simd<T, 4>, T>(lmax, light, normals, ordinary, out);
            }
        },
    )
}

/// [`eval_batch_into`] with the kernel supplied: once every check has passed,
/// `kernel(lmax, light, normals, out)` writes the irradiance (the C ABI passes
/// [`batch_slots`] built for its run-time selected lanes). Coefficients beyond the range
/// bound never reach the kernel: they go one normal at a time through [`eval`].
/// `ordinary` is [`l2::all_ordinary`]`(normals)`, which the caller computes with its own
/// lanes (and hands to the kernel too), so that the pass runs once. The slots may start
/// uninitialized (`MaybeUninit<T>`, as the C ABI passes them): on `Ok`, each of the first
/// `normals.len()` has been written, provided the kernel writes each of them too
/// ([`batch_slots`] does).
#[doc(hidden)]
pub fn eval_batch_with<'a, T: Real, S: Slot<T> + 'a>(
    lmax: usize,
    light: &[T],
    normals: &[[T; 3]],
    ordinary: bool,
    out: impl FnOnce(usize) -> Result<&'a mut [S], Error>,
    kernel: impl FnOnce(usize, &[T], &[[T; 3]], &mut [S]),
) -> Result<(), Error> {
    let light = prefix(light, checked_count(lmax)?)?;
    check_finite(light)?;
    // Ordinary normals are valid by their squared norm alone.
    if !ordinary {
        for &n in normals {
            normalize(n)?;
        }
    }
    // One pass over the coefficients bounds every irradiance; beyond the bound, each is
    // computed (and checked) once before anything is written.
    let big = !crate::range::fits::<T>(crate::range::max_abs(light) * IRRADIANCE_BOUND);
    if big {
        for &n in normals {
            eval(lmax, light, n)?;
        }
    }
    let out = prefix_mut(out(normals.len())?, normals.len())?;
    if big {
        // Written as checked, one normal at a time in eval's order of summation (another
        // order could round past the range where this one does not).
        // (Each was Ok in the pass above; the zero only keeps every slot written.)
        for (o, &n) in out.iter_mut().zip(normals) {
            o.set(eval(lmax, light, n).unwrap_or(T::ZERO));
        }
        return Ok(());
    }
    kernel(lmax, light, normals, out);
    Ok(())
}

/// [`eval_batch`] after its checks (`light` exactly `(lmax+1)^2` long and finite, every
/// normal valid, `ordinary` = [`l2::all_ordinary`]`(normals)`), into slots: the quadratic
/// form at `lmax <= 2` when `ordinary`, lanes `V` for `3 <= lmax <= TILE_LMAX` on [`TILED`]
/// targets (`lmax` the contributing band limit; lanes `V2` up to `tile::SMALL_LMAX`, where
/// wider lanes pay), one normal at a time otherwise. For the C ABI crate, which
/// instantiates it with its own lanes and output slots; not a stable API.
#[doc(hidden)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn batch_slots<
    T: Real,
    V: crate::kernels::lane::Lane<T>,
    V2: crate::kernels::lane::Lane<T>,
    S: Slot<T>,
>(
    lmax: usize,
    light: &[T],
    normals: &[[T; 3]],
    ordinary: bool,
    out: &mut [S],
) {
    let Some(lmax) = contributing_lmax(lmax, light) else {
        for o in out.iter_mut().take(normals.len()) {
            o.set(T::ZERO);
        }
        return;
    };
    if lmax <= 2 && ordinary {
        if TILED {
            batch_l2_lanes::<T, V, S>(lmax, light, normals, out);
        } else {
            // Microcontrollers have no vector float unit: one normal per step gives the
            // same bits in a fraction of the flash.
            batch_l2_lanes::<T, Simd<T, 1>, S>(lmax, light, normals, out);
        }
        return;
    }
    if TILED && (3..=TILE_LMAX).contains(&lmax) {
        batch_tiles::<T, V, V2, S>(lmax, light, normals, out);
        return;
    }
    // (Every normal is valid; the zero only keeps every slot written.)
    for (o, &n) in out.iter_mut().zip(normals) {
        o.set(normalize(n).map_or(T::ZERO, |u| one_normal(lmax, light, u)));
    }
}

/// [`batch_l2`] for `lmax <= 2` in lanes `V`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn batch_l2_lanes<T: Real, V: crate::kernels::lane::Lane<T>, S: Slot<T>>(
    lmax: usize,
    light: &[T],
    normals: &[[T; 3]],
    out: &mut [S],
) {
    match lmax {
        0 => batch_l2::<T, V, S, 1>(light, normals, out),
        1 => batch_l2::<T, V, S, 4>(light, normals, out),
        _ => batch_l2::<T, V, S, 9>(light, normals, out),
    }
}

/// [`eval_batch`] for the `N = (lmax+1)^2 <= 9` values of `lmax <= 2` (the contributing
/// band limit) at normals whose squared norms are ordinary (`l2::all_ordinary`): the
/// irradiance as the quadratic polynomial of Ramamoorthi and Hanrahan (2001, eq. 13) in the
/// components of `n / |n|` ([`l2::first_poly`]), the Lambert factors and basis constants
/// folded in once, with `1 / |n|` from the basis batch's `rsqrt` applied to its linear and
/// quadratic parts, `V::W` normals per step in lanes `V` ([`l2_lanes::poly_normalized`]).
#[cfg_attr(not(debug_assertions), inline(always))]
fn batch_l2<T: Real, V: crate::kernels::lane::Lane<T>, S: Slot<T>, const N: usize>(
    light: &[T],
    normals: &[[T; 3]],
    out: &mut [S],
) {
    let mut planar = [T::ZERO; 27];
    for (p, &l) in planar.iter_mut().zip(light).take(N) {
        *p = l;
    }
    let poly = l2::RgbPoly::new(&planar);
    l2_lanes::poly_normalized::<T, V, S, N>(poly.first(), normals, out);
}

/// [`eval_batch`] through the lane kernels for `3 <= lmax <= TILE_LMAX` (`lmax` the
/// contributing band limit, the light checked): the Lambert factors tabulated per band once,
/// then [`tile::irradiance`] with a tile per band limit (unrolled up to
/// [`tile::SMALL_LMAX`]), which applies them to the coefficients as the bands arrive. For
/// f32, the normals closer to a pole than its tiles go are then summed in f64 tiles
/// ([`tile::irradiance_near`]), as [`eval`] sums them; the two tiles' scopes do not
/// overlap, so their stack need not add up.
#[cfg_attr(not(debug_assertions), inline(always))]
fn batch_tiles<
    T: Real,
    V: crate::kernels::lane::Lane<T>,
    V2: crate::kernels::lane::Lane<T>,
    S: Slot<T>,
>(
    lmax: usize,
    light: &[T],
    normals: &[[T; 3]],
    out: &mut [S],
) {
    let a = lambert_bands::<T>(lmax);
    let mut one = |n: [T; 3], unit: bool| {
        let u = if unit {
            n
        } else {
            match normalize(n) {
                Ok(u) => u,
                Err(_) => return T::ZERO,
            }
        };
        recurrence_sum(lmax, light, u)
    };
    let wide = core::mem::size_of::<T>() == 4;
    macro_rules! small {
        ($($l:literal)*) => {
            match lmax {
                $($l => {
                    let mut t = SmallTile::<V2>::new(V2::splat(T::ZERO));
                    tile::irradiance::<T, V2, S, _, _>($l, light, &a, normals, out, &mut t, &mut one, wide)
                })*
                _ => {
                    let mut t = Tile::<V>::new(V::splat(T::ZERO));
                    tile::irradiance::<T, V, S, _, _>(lmax, light, &a, normals, out, &mut t, &mut one, wide)
                }
            }
        };
    }
    let deferred = small!(3 4 5 6 7 8 9 10);
    if deferred > 0 {
        let a = lambert_bands::<f64>(lmax);
        let mut t = Tile::<Simd<f64, 4>>::new(Simd([0.0; 4]));
        tile::irradiance_near::<T, V, Simd<f64, 4>, S, { tile::TILE_CAP }, { tile::TILE_COLS }>(
            lmax, light, &a, normals, out, &mut t, &mut one,
        );
    }
}

/// The radiance leaving a Lambertian surface of `albedo` under irradiance `irradiance`:
/// `albedo / pi * irradiance`. Irradiance from [`eval`] is not a colour to display
/// as is: it is `pi` times brighter than the surface it lights (the most common SH
/// lighting bug).
///
/// Plain IEEE arithmetic: a product beyond the type's range is infinite (the C API's
/// `spharm_lambert_exit_radiance_*` returns an error instead).
///
/// ```
/// // Uniform radiance 1 everywhere: E = pi, and a white Lambertian surface shows radiance 1.
/// let l = spharm::irradiance::exit_radiance(1.0f64, core::f64::consts::PI);
/// assert!((l - 1.0).abs() < 1e-15);
/// ```
#[must_use]
#[inline]
pub fn exit_radiance<T: Real>(albedo: T, irradiance: T) -> T {
    albedo / T::PI * irradiance
}

/// RGB irradiance at a unit `normal`, not normalized and not checked (an `l2` fast path),
/// from l <= 2 lighting in planar layout (`light = [R_0..R_8, G_0..G_8, B_0..B_8]`, ACN
/// order, lighting coefficients `L_{l,m}`, not pre-convolved):
/// `E_c = sum_k A_hat_l L_{c,k} Y_k(n)`, equal to [`eval`] at `lmax = 2` for each channel.
///
/// Assumes `|normal| = 1` and checks nothing (NaN in gives NaN out). A non-unit normal gives
/// the quadratic polynomial at the normal as given, so `|E|` grows like `|normal|^2`: beyond
/// about 1e154 (f64) or 1e19 (f32) the squares overflow and the result is infinite or NaN
/// (`x^2 - y^2` of two infinities), for a normal of 1e300 too. At a unit normal the result
/// is finite whenever every coefficient is at most 1e300 (f64) or 1e36 (f32) in magnitude;
/// larger coefficients may overflow to infinity. This is irradiance; a Lambertian surface
/// of albedo `rho` reflects `rho / pi * E`.
/// Cost: 30 multiplications to fold the Lambert factors into the coefficients, then five
/// monomials and 24 multiply-adds. Accuracy: within a few ulp of the sum of the terms'
/// magnitudes (`tests/simd.rs` against [`eval`]).
///
/// ```
/// let mut light = [0.0f32; 27];
/// light[0] = (4.0 * core::f32::consts::PI).sqrt(); // red: constant radiance 1
/// let e = spharm::irradiance_l2_rgb(&light, [0.0, 0.0, 1.0]);
/// assert!((e[0] - core::f32::consts::PI).abs() < 1e-6 && e[1] == 0.0);
/// ```
#[must_use]
#[inline]
pub fn l2_rgb<T: Real>(light: &[T; 27], normal: [T; 3]) -> [T; 3] {
    // The same arithmetic as the batch (`irradiance_l2_rgb_batch`), so the two agree bit
    // for bit: the Lambert factors and basis constants folded into the coefficients, then
    // one quadratic polynomial per channel.
    crate::kernels::l2::RgbPoly::new(light).eval(normal)
}

/// [`l2_rgb`] at many unit normals, not normalized and not checked (an `l2` fast path): row
/// `i` of `out` is `[E_r, E_g, E_b]` at `normals[i]` as given (non-unit normals and huge
/// coefficients give what [`l2_rgb`] documents).
///
/// Vectorized across normals: the Lambert factors and basis constants are folded into the
/// 27 coefficients once, and each normal costs one quadratic polynomial per channel. Equal
/// to [`l2_rgb`] at every normal, bit for bit.
///
/// # Errors
/// [`Error::BufferTooSmall`] when `out.len() < 3 normals.len()`; nothing is written then.
///
/// ```
/// let mut light = [0.0f32; 27];
/// light[9] = (4.0 * core::f32::consts::PI).sqrt(); // green: constant radiance 1
/// let mut e = [0.0f32; 2 * 3];
/// spharm::irradiance::l2_rgb_batch(&light, &[[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], &mut e).unwrap();
/// assert!((e[4] - core::f32::consts::PI).abs() < 1e-6 && e[3] == 0.0);
/// ```
pub fn l2_rgb_batch<T: Real>(
    light: &[T; 27],
    normals: &[[T; 3]],
    out: &mut [T],
) -> Result<(), Error> {
    let needed = normals.len().checked_mul(3).ok_or(Error::BufferTooSmall {
        needed: usize::MAX,
        got: out.len(),
    })?;
    let out = prefix_mut(out, needed)?;
    crate::kernels::l2::RgbPoly::new(light).rows(normals, out);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    // The l <= 2 batch is the one-normal polynomial (in `f64`) at `rsqrt`'s `1/|n|`, bit for
    // bit, for every lane width and band limit: in whole steps and in the padded last one,
    // whatever the two lengths (20 normals into 12 slots, 12 into 20: the slots past the
    // normals untouched). And it is R&H's polynomial at `n / |n|` (a division by libm's square
    // root) to 1e-14.
    #[test]
    fn l2_batch_is_the_polynomial_at_each_normal() {
        fn widths<const N: usize>() {
            let mut light = [0.0f64; 27];
            for (k, l) in light.iter_mut().enumerate().take(N) {
                *l = 0.1 * (k as f64 + 1.0) * if k % 2 == 0 { 1.0 } else { -1.0 };
            }
            let poly = l2::RgbPoly::new(&light);
            let normals: [[f64; 3]; 20] = core::array::from_fn(|i| {
                let t = 0.3 * i as f64 + 0.1;
                let r = 0.5 + 0.2 * i as f64;
                [
                    r * libm::cos(t),
                    r * libm::sin(t),
                    r * (0.5 - 0.04 * i as f64),
                ]
            });
            let one = |n: [f64; 3]| {
                let r2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
                l2::first_poly::<f64, N>(poly.first(), n, l2::rsqrt(r2))
            };
            let rh = |n: [f64; 3]| {
                let r = libm::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                poly.eval(n.map(|c| c / r))[0]
            };
            fn run<V: crate::kernels::lane::Lane<f64>, const N: usize>(
                light: &[f64],
                normals: &[[f64; 3]],
                out: &mut [f64],
            ) {
                batch_l2::<f64, V, f64, N>(light, normals, out);
            }
            type Run = fn(&[f64], &[[f64; 3]], &mut [f64]);
            let lanes: [Run; 3] = [
                run::<Simd<f64, 8>, N>,
                run::<Simd<f64, 4>, N>,
                run::<Simd<f64, 1>, N>,
            ];
            for (w, batch) in lanes.iter().enumerate() {
                for (count, slots) in [(20, 12), (12, 20), (20, 20), (3, 3)] {
                    let mut buf = [f64::NAN; 20];
                    batch(&light[..N], &normals[..count], &mut buf[..slots]);
                    for (i, &o) in buf.iter().enumerate() {
                        if i < count.min(slots) {
                            let n = normals[i];
                            assert_eq!(
                                o.to_bits(),
                                one(n).to_bits(),
                                "{N} {w} {count} {slots} {i}"
                            );
                            assert!((o - rh(n)).abs() < 1e-14, "{N} {w} {count} {slots} {i}");
                        } else {
                            assert!(o.is_nan(), "{N} {w}: slot {i} written");
                        }
                    }
                }
            }
        }
        widths::<1>();
        widths::<4>();
        widths::<9>();
    }

    // The list of A_hat_l in MATH.md (35).
    #[test]
    fn lambert_matches_math_md_list() {
        let want = [
            PI,
            2.0 * PI / 3.0,
            PI / 4.0,
            0.0,
            -PI / 24.0,
            0.0,
            PI / 64.0,
            0.0,
            -PI / 128.0,
            0.0,
            7.0 * PI / 1536.0,
        ];
        for (l, &w) in want.iter().enumerate() {
            let got: f64 = lambert(l).unwrap();
            assert!((got - w).abs() <= 2.0 * f64::EPSILON * w.abs(), "l = {l}");
        }
        for l in 0..80 {
            assert_eq!(lambert::<f64>(l).unwrap(), lambert_f64(l));
        }
    }

    // Ramamoorthi & Hanrahan's constants: c4 = A_hat_0 Y_00^2... written as pi Y00^2 etc.
    #[test]
    fn lambert_cursor_follows_the_closed_form() {
        let mut cursor = LambertCursor::default();
        // A column walk from m = 40, then a new column from m = 37, then a jump back.
        for l in (40..300).chain(37..120).chain([2, 4, 100, 1, 0]) {
            let (got, want) = (cursor.at(l), lambert_f64(l));
            assert!(
                (got - want).abs() <= 200.0 * f64::EPSILON * want.abs(),
                "l = {l}"
            );
        }
    }

    // The bound of eval_batch: sum_l |A_hat_l| (2l+1)/sqrt(4 pi) over every band, by the
    // recurrence A_hat_{l+2} = -A_hat_l (l-1)/(l+4) from A_hat_2 = pi/4.
    #[test]
    fn irradiance_bound_covers_every_band() {
        let mut sum = (PI * 1.0 + 2.0 * PI / 3.0 * 3.0) / libm::sqrt(4.0 * PI);
        let mut a = PI / 4.0;
        let mut l = 2;
        while l <= crate::LMAX_LIMIT {
            assert!(
                (l > 40) || (a - lambert_f64(l)).abs() <= 1e-15 * a.abs(),
                "l {l}"
            );
            sum += a.abs() * (2 * l + 1) as f64 / libm::sqrt(4.0 * PI);
            a = -a * (l - 1) as f64 / (l + 4) as f64;
            l += 2;
        }
        assert!(
            sum > 5.3 && sum < IRRADIANCE_BOUND && PI < IRRADIANCE_BOUND,
            "{sum}"
        );
    }

    #[test]
    fn ramamoorthi_hanrahan_constants() {
        let a = |l| lambert::<f64>(l).unwrap();
        // E = c1 L22 (x^2 - y^2) + c3 L20 z^2 + c4 L00 - c5 L20 + 2 c2 (L11 x + ...) + ...
        let c1 = a(2) * 0.25 * libm::sqrt(15.0 / PI);
        let c4 = a(0) * 0.5 * libm::sqrt(1.0 / PI);
        let c2 = a(1) * 0.25 * libm::sqrt(3.0 / PI);
        let c3 = a(2) * 0.75 * libm::sqrt(5.0 / PI);
        let c5 = a(2) * 0.25 * libm::sqrt(5.0 / PI);
        for (got, want) in [
            (c1, 0.429043),
            (c2, 0.511664),
            (c3, 0.743125),
            (c4, 0.886227),
            (c5, 0.247708),
        ] {
            // The paper prints 6 digits; its c3 = 0.743125 is 1.1e-6 above the exact
            // 3/4 sqrt(5/pi) pi/4 = 0.7431239, hence 2e-6.
            assert!((got - want).abs() < 2e-6, "{got} vs {want}");
        }
    }
}
