//! Cartesian gradients of the real basis with respect to the direction, and the solid
//! harmonics `R_{l,m}(d) = |d|^l Y_{l,m}(d / |d|)` with their gradients.
//!
//! Conventions as for the basis (MATH.md §1): direction `(x, y, z) = (sin t cos p, sin t sin p,
//! cos t)`, real basis without Condon-Shortley phase, ACN index `k = l^2 + l + m`.
//!
//! **What is differentiated.** For a direction `d` (any finite non-zero vector) the
//! spherical form gives `Y_{l,m}(d / |d|)` and its gradient with respect to `d`,
//! `grad_d Y_{l,m}(d / |d|)`: tangential (`d . grad = 0`) and scaling as `1 / |d|`. The
//! solid form gives the homogeneous polynomials `R_{l,m}(d) = |d|^l Y_{l,m}(d / |d|)` (sphericart's
//! `normalized = false`) and `grad R_{l,m}(d)`, with `d . grad R = l R` (Euler).
//!
//! **Layout.** The runtime forms write the values to `out[..(lmax+1)^2]` and the gradient to
//! `grad[..3 (lmax+1)^2]` as three planes, sphericart's per-direction layout:
//! `grad[k]` is `d/dx` of coefficient `k`, `grad[n + k]` its `d/dy` and `grad[2n + k]` its
//! `d/dz`, with `n = (lmax+1)^2` (not `grad.len() / 3`). The const and fixed forms return
//! `[[T; 3]; N]`, entry `k` being `[d/dx, d/dy, d/dz]` of coefficient `k`.
//!
//! **The recurrence.** With `S_l^m = R_{l,m} + i R_{l,-m}` for `m >= 1` and `S_l^0 = sqrt(2)
//! R_{l,0}`, the Cartesian derivatives of the solid harmonics are the classical ladder
//! relations onto band `l - 1` (Hobson), here for the orthonormal basis without
//! Condon-Shortley phase, `c_l = sqrt((2l+1)/(2l-1))`:
//!
//! ```text
//! d/dz R_{l,+-m}          = c_l sqrt((l+m)(l-m)) R_{l-1,+-m}
//! (d/dx + i d/dy) R_{l,0} = -c_l sqrt(l(l-1)/2) S_{l-1}^1
//! d/dx S_l^m              = c_l/2 (sqrt((l+m)(l+m-1)) S_{l-1}^{m-1} - sqrt((l-m)(l-m-1)) S_{l-1}^{m+1})
//! d/dy S_l^m              = i c_l/2 (sqrt((l+m)(l+m-1)) S_{l-1}^{m-1} + sqrt((l-m)(l-m-1)) S_{l-1}^{m+1})
//! ```
//!
//! (`m >= 1`; the real and imaginary parts give `R_{l,m}` and `R_{l,-m}`). Every coefficient is
//! a square root of a small integer product, of size at most `2l`: no factorials, no
//! division by `sin t`, so the gradient is accurate and finite at the poles, and its error is
//! that of the band `l - 1` values times `l`. The band `l - 1` values come from the basis's own
//! normalized recurrence ([`recurrence`](super::recurrence)), extended range included, so this
//! holds to any band limit. The spherical gradient at a unit `u` is the tangential part,
//! `grad R(u) - l Y(u) u` (the radial part of `grad R` is `l R u` by Euler's relation), divided
//! by `|d|` for a non-unit input.
//!
//! **Scale of the errors.** `sum_m |grad Y_{l,m}|^2 = l(l+1)(2l+1)/(4 pi)` on the unit sphere
//! (Unsold's theorem under the Laplacian), so errors are stated relative to the gradient norm
//! `sqrt(l(l+1)) sqrt((2l+1)/(4 pi))` of band `l`, times `1 / |d|` for a non-unit input.

use super::{fixed, recurrence};
use crate::error::{Error, prefix_mut};
use crate::index::Order;
use crate::index::checked_count;
use crate::kernels::l2;
use crate::legendre::recurrence::{TABLE_LMAX, sqrt_const, unscale};
use crate::real::Real;

// ---------------------------------------------------------------------------------------
// Coefficients
// ---------------------------------------------------------------------------------------

/// Integers whose square roots are tabulated: every `l + m <= 2 TABLE_LMAX + 1`.
const SQRT_LEN: usize = 2 * TABLE_LMAX + 2;

const fn build_sqrt_table() -> [f64; SQRT_LEN] {
    let mut t = [0.0; SQRT_LEN];
    let mut n = 0;
    while n < SQRT_LEN {
        t[n] = sqrt_const(n as f64);
        n += 1;
    }
    t
}

const fn build_band_table() -> [f64; TABLE_LMAX + 1] {
    let mut t = [0.0; TABLE_LMAX + 1];
    let mut l = 1;
    while l <= TABLE_LMAX {
        t[l] = sqrt_const((2 * l + 1) as f64 / (2 * l - 1) as f64);
        l += 1;
    }
    t
}

/// `sqrt(n)`, `n < SQRT_LEN` (one test checks it against the runtime `sqrt`).
static SQRT_TABLE: [f64; SQRT_LEN] = build_sqrt_table();
/// `c_l = sqrt((2l+1)/(2l-1))` for `1 <= l <= TABLE_LMAX` (entry 0 unused).
static BAND_TABLE: [f64; TABLE_LMAX + 1] = build_band_table();

/// `sqrt(n)` in `T`: tabulated (the f64 root rounded to `T`) or computed.
#[inline(always)]
fn sqrt_int<T: Real>(n: usize) -> T {
    match SQRT_TABLE.get(n) {
        Some(&v) => T::from_f64(v),
        None => T::from_u64(n as u64).sqrt(),
    }
}

/// `c_l = sqrt((2l+1)/(2l-1))`, `l >= 1`.
#[inline(always)]
fn band_factor<T: Real>(l: usize) -> T {
    match BAND_TABLE.get(l) {
        Some(&v) if l >= 1 => T::from_f64(v),
        _ => {
            let l = l as u64;
            (T::from_u64(2 * l + 1) / T::from_u64(2 * l - 1)).sqrt()
        }
    }
}

// ---------------------------------------------------------------------------------------
// The ladder kernel
// ---------------------------------------------------------------------------------------

/// Calls `emit(l, k, grad R_k)` for every `k` of bands `1..=lmax` (band 0 is constant: its
/// gradient is zero and is not emitted), where `r` holds the solid harmonics `R_{l,m}(d)` of
/// bands `0..lmax` (at least; ACN order) at the point `d` to differentiate at. At a unit
/// `d` these are the basis values `Y_{l,m}(d)`.
///
/// The ladder relations of the module docs, band by band. For band `l` the values of band
/// `l - 1` are read as complex pairs `S_{l-1}^j = (R_{l-1,j}, R_{l-1,-j})`, `j >= 1`, with
/// `S_{l-1}^0 = (sqrt(2) R_{l-1,0}, 0)` and `S_{l-1}^j = 0` for `j >= l`, so the
/// `m = 1` and `m = l - 1, l` edges need no special case; the integer square roots are
/// carried from one `m` to the next (two per `m`).
///
/// `#[inline(always)]`: a constant `lmax` unrolls every loop (the const form); runtime callers
/// go through an `#[inline(never)]` wrapper so the loops exist once.
#[inline(always)]
fn ladder<T: Real>(lmax: usize, r: &[T], mut emit: impl FnMut(usize, usize, [T; 3])) {
    for l in 1..=lmax {
        let Some(prev) = r.get((l - 1) * (l - 1)..l * l) else {
            return;
        };
        // prev[l - 1 + j] = R_{l-1,j}, |j| <= l - 1.
        // (R_{l-1,j}, R_{l-1,-j}) for 1 <= j <= l - 1, zero for j >= l.
        let pair = |j: usize| -> [T; 2] {
            match (
                prev.get(l - 1 + j),
                (l - 1).checked_sub(j).and_then(|i| prev.get(i)),
            ) {
                (Some(&c), Some(&s)) => [c, s],
                _ => [T::ZERO, T::ZERO],
            }
        };
        let c = band_factor::<T>(l);
        let half = T::HALF * c;
        let base = l * l + l;
        let lf = T::from_u64(l as u64);

        // m = 0: (d/dx + i d/dy) R_{l,0} = -c sqrt(l (l-1) / 2) S_{l-1}^1, d/dz = c l R_{l-1,0}.
        let zonal = prev.get(l - 1).copied().unwrap_or(T::ZERO);
        let mut lo = [T::SQRT_2 * zonal, T::ZERO];
        let mut mid = pair(1);
        let f = half * T::SQRT_2 * sqrt_int::<T>(l) * sqrt_int::<T>(l - 1);
        emit(l, base, [-f * mid[0], -f * mid[1], c * lf * zonal]);

        // sqrt(l + m - 1) and sqrt(l - m), carried.
        let mut s_plus_prev = sqrt_int::<T>(l);
        let mut s_minus = sqrt_int::<T>(l - 1);
        for m in 1..=l {
            let hi = pair(m + 1);
            let s_plus = sqrt_int::<T>(l + m);
            let s_minus_next = sqrt_int::<T>((l - m).saturating_sub(1));
            let a = s_minus * s_minus_next; // sqrt((l-m)(l-m-1)): 0 for m >= l - 1
            let b = s_plus * s_plus_prev; // sqrt((l+m)(l+m-1))
            let cz = c * (s_plus * s_minus); // c sqrt((l+m)(l-m)): 0 at m = l
            let (ha, hb) = (half * a, half * b);
            emit(
                l,
                base + m,
                [
                    hb * lo[0] - ha * hi[0],
                    -(ha * hi[1] + hb * lo[1]),
                    cz * mid[0],
                ],
            );
            emit(
                l,
                base - m,
                [
                    hb * lo[1] - ha * hi[1],
                    ha * hi[0] + hb * lo[0],
                    cz * mid[1],
                ],
            );
            lo = mid;
            mid = hi;
            s_plus_prev = s_plus;
            s_minus = s_minus_next;
        }
    }
}

/// [`ladder`] for a runtime `lmax`: the loops once, not unrolled.
#[inline(never)]
fn ladder_dyn<T: Real>(lmax: usize, r: &[T], emit: impl FnMut(usize, usize, [T; 3])) {
    ladder(lmax, r, emit);
}

// ---------------------------------------------------------------------------------------
// Scaling and normalization
// ---------------------------------------------------------------------------------------

/// A factor `mant * 2^exp` (`exp == 0` in the common case, where applying it is one
/// multiplication), so that `1 / |d|` and `|d|^l` of extreme inputs neither overflow nor turn
/// a zero into NaN before the final, correctly rounding `scalbn`.
#[derive(Clone, Copy, Debug)]
struct Scale<T> {
    mant: T,
    exp: i32,
}

impl<T: Real> Scale<T> {
    const ONE: Self = Scale {
        mant: T::ONE,
        exp: 0,
    };

    #[inline(always)]
    fn apply(self, v: T) -> T {
        unscale(v * self.mant, self.exp)
    }

    /// `self * f` for `f` in `[2^-STEP/2, 2^STEP]`, keeping the mantissa in
    /// `[2^-STEP, 2^STEP]` (zero stays zero).
    #[inline(always)]
    fn times(self, f: T) -> Self {
        let mut s = Scale {
            mant: self.mant * f,
            exp: self.exp,
        };
        if s.mant > T::SCALE_UP {
            s.mant *= T::SCALE_DOWN;
            s.exp += T::SCALE_STEP;
        } else if s.mant < T::SCALE_DOWN && s.mant != T::ZERO {
            s.mant *= T::SCALE_UP;
            s.exp -= T::SCALE_STEP;
        }
        s
    }
}

/// A direction split into its unit vector and its length `norm * 2^exp`.
#[derive(Clone, Copy, Debug)]
struct Polar<T> {
    unit: [T; 3],
    /// `|d| 2^-exp`: in `[2^-STEP/2, 2^STEP/2]` (exp 0) or `[1, 4)` (rescaled).
    norm: T,
    exp: i32,
}

impl<T: Real> Polar<T> {
    /// `1 / |d|` as a [`Scale`].
    #[inline(always)]
    fn inverse(&self) -> Scale<T> {
        Scale {
            mant: T::ONE / self.norm,
            exp: -self.exp,
        }
    }
}

/// `d / |d|` and `|d|`, with the unit vector bit for bit that of [`normalize`](super::normalize)
/// (the same fast path for ordinary magnitudes, the same power-of-two rescaling otherwise).
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite component, [`Error::ZeroVector`] for zero.
#[inline]
fn polar<T: Real>(dir: [T; 3]) -> Result<Polar<T>, Error> {
    if let Some(r2) = l2::safe_norm2(dir) {
        let r = r2.sqrt();
        let inv = T::ONE / r;
        return Ok(Polar {
            unit: dir.map(|c| c * inv),
            norm: r,
            exp: 0,
        });
    }
    polar_checked(dir)
}

#[cold]
#[inline(never)]
fn polar_checked<T: Real>(dir: [T; 3]) -> Result<Polar<T>, Error> {
    if !dir.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite);
    }
    let big = dir[0].abs().max(dir[1].abs()).max(dir[2].abs());
    if big == T::ZERO {
        return Err(Error::ZeroVector);
    }
    let exp = if big < T::SCALE_DOWN || big > T::SCALE_UP {
        big.ilogb()
    } else {
        0
    };
    let d = if exp == 0 {
        dir
    } else {
        dir.map(|c| c.scalbn(-exp))
    };
    let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    let inv = T::ONE / r;
    Ok(Polar {
        unit: d.map(|c| c * inv),
        norm: r,
        exp,
    })
}

// ---------------------------------------------------------------------------------------
// l <= 2: closed forms
// ---------------------------------------------------------------------------------------

/// The gradients of the l <= 2 solid harmonics (MATH.md (26) read as homogeneous
/// polynomials, `R_{2,0} = 1/4 sqrt(5/pi) (2z^2 - x^2 - y^2)`) at `p`, ACN order.
#[inline(always)]
fn l2_solid_grad<T: Real>(p: [T; 3]) -> [[T; 3]; 9] {
    let [x, y, z] = p;
    let o = T::ZERO;
    let c1 = T::from_f64(l2::C1);
    let c2 = T::from_f64(l2::C2);
    let c20 = T::from_f64(l2::C20);
    let two = T::from_f64(2.0);
    let c20x2 = two * c20;
    [
        [o, o, o],
        [o, c1, o],
        [o, o, c1],
        [c1, o, o],
        [c2 * y, c2 * x, o],
        [o, c2 * z, c2 * y],
        [-(c20x2 * x), -(c20x2 * y), two * (c20x2 * z)],
        [c2 * z, o, c2 * x],
        // d/dx 1/4 sqrt(15/pi) (x^2 - y^2) = 1/2 sqrt(15/pi) x
        [c2 * x, -(c2 * y), o],
    ]
}

/// The tangential gradient `grad R_k(u) - l Y_k u` for the l <= 2 values `y` at the unit `u`,
/// times `s`.
#[inline(always)]
fn l2_tangential<T: Real>(u: [T; 3], y: &[T; 9], s: Scale<T>) -> [[T; 3]; 9] {
    let mut g = l2_solid_grad(u);
    for (k, (gk, &yk)) in g.iter_mut().zip(y).enumerate() {
        // k = 0: l = 0; k = 1..=3: l = 1; k = 4..=8: l = 2.
        let l = T::from_u64(if k == 0 {
            0
        } else if k < 4 {
            1
        } else {
            2
        });
        let ly = l * yk;
        for (gi, &ui) in gk.iter_mut().zip(&u) {
            *gi = s.apply(*gi - ly * ui);
        }
    }
    g
}

/// The real basis for bands 0..=2 and its gradient at a unit `dir`, not normalized and not
/// checked (an `l2` fast path): `(Y, grad)` with `Y` equal to [`eval_l2`](crate::eval_l2)
/// and `grad[k] = [d/dx, d/dy, d/dz]` of `Y_k(d / |d|)` at `d = dir`.
///
/// Assumes `|dir| = 1` and does not check (the fast path; NaN in gives NaN out). For other
/// inputs the values are [`eval_l2`](crate::eval_l2)'s polynomials at `dir` as given and the
/// gradient is `grad R_k(dir) - l Y_k dir`, the tangential formula at `dir`, which is the
/// gradient of neither the basis nor the polynomials there (off by about `l | |dir| - 1 |` of the
/// gradient norm); components beyond about 1e102 (f64) or 1e12 (f32) overflow its cubic
/// terms to infinity or NaN. Use [`eval_gradient`] or [`eval_gradient_const`] to normalize.
/// Cost: about 60 multiplications and additions, no division, no square root.
///
/// Accuracy: a few ulp of the gradient norm `sqrt(l(l+1)(2l+1)/(4 pi))` (the closed form);
/// equal to the general recurrence within 8 ulp of it (`tests/gradient.rs`).
///
/// ```
/// let (y, g) = spharm::basis::eval_l2_gradient([0.0f64, 0.0, 1.0]);
/// // grad Y_{1,0} = sqrt(3/(4 pi)) (e_z - z d): zero at the pole
/// assert_eq!(g[2], [0.0, 0.0, 0.0]);
/// // grad Y_{1,1} = sqrt(3/(4 pi)) (e_x - x d) = sqrt(3/(4 pi)) e_x at the pole
/// assert!((g[3][0] - 0.488_602_511_902_919_9).abs() < 1e-15);
/// assert_eq!(y, spharm::eval_l2([0.0, 0.0, 1.0]));
/// ```
#[must_use]
#[inline(always)]
pub fn eval_l2_gradient<T: Real>(dir: [T; 3]) -> ([T; 9], [[T; 3]; 9]) {
    let y = fixed::eval_l2(dir);
    let g = l2_tangential(dir, &y, Scale::ONE);
    (y, g)
}

/// The solid harmonics `R_{l,m}(dir) = |dir|^l Y_{l,m}(dir / |dir|)` of bands 0..=2 and their
/// gradients at any `dir` (zero included), not checked (an `l2` fast path, which needs no
/// unit input here): `(R, grad)` with `grad[k] = [d/dx, d/dy, d/dz] R_k(dir)`, ACN order,
/// as the closed-form polynomials.
///
/// `R` is MATH.md (26) read as homogeneous polynomials: `R_{1,1} = sqrt(3/(4 pi)) x`,
/// `R_{2,0} = 1/4 sqrt(5/pi) (2z^2 - x^2 - y^2)`, `R_{2,2} = 1/4 sqrt(15/pi) (x^2 - y^2)`, ...
/// It equals [`eval_l2`](crate::eval_l2) at unit inputs. NaN in gives NaN out; near overflow
/// (`|dir|` above about `2^509` in f64, `2^61` in f32) terms overflow and may cancel into NaN
/// (`x^2 - y^2` at `x = y`): [`solid_gradient`] checks that range and errs instead.
///
/// Accuracy: a few ulp of `|dir|^l` times the band norm (values) and of `|dir|^(l-1)` times the
/// gradient norm (gradients); equal to [`solid_gradient`] within 8 ulp of those.
///
/// ```
/// let (r, g) = spharm::basis::solid_l2_gradient([0.0f64, 0.0, 2.0]);
/// assert!((r[2] - 2.0 * 0.488_602_511_902_919_9).abs() < 1e-15); // R_{1,0} = sqrt(3/(4 pi)) z
/// assert!((g[2][2] - 0.488_602_511_902_919_9).abs() < 1e-15); // its d/dz
/// ```
#[must_use]
#[inline(always)]
pub fn solid_l2_gradient<T: Real>(dir: [T; 3]) -> ([T; 9], [[T; 3]; 9]) {
    let [x, y, z] = dir;
    let c1 = T::from_f64(l2::C1);
    let c2 = T::from_f64(l2::C2);
    let c20 = T::from_f64(l2::C20);
    let c22 = T::from_f64(l2::C22);
    let two = T::from_f64(2.0);
    let r = [
        T::from_f64(l2::C00),
        c1 * y,
        c1 * z,
        c1 * x,
        c2 * (x * y),
        c2 * (y * z),
        c20 * (two * (z * z) - (x * x + y * y)),
        c2 * (x * z),
        c22 * ((x - y) * (x + y)),
    ];
    (r, l2_solid_grad(dir))
}

// ---------------------------------------------------------------------------------------
// Shared drivers
// ---------------------------------------------------------------------------------------

/// The `emit` of [`ladder`] for the spherical form: turns `grad R_k(u)` into the tangential
/// gradient `(grad R_k(u) - l Y_k u) s` and hands it to `put(k, [gx, gy, gz])`, `y` being the
/// basis values at the unit `u`. Writes band 0's zero gradient first.
#[inline(always)]
fn tangential<'a, T: Real>(
    u: [T; 3],
    y: &'a [T],
    s: Scale<T>,
    mut put: impl FnMut(usize, [T; 3]) + 'a,
) -> impl FnMut(usize, usize, [T; 3]) + 'a {
    put(0, [T::ZERO; 3]);
    move |l, k, g| {
        let ly = T::from_u64(l as u64) * y.get(k).copied().unwrap_or(T::ZERO);
        put(
            k,
            [
                s.apply(g[0] - ly * u[0]),
                s.apply(g[1] - ly * u[1]),
                s.apply(g[2] - ly * u[2]),
            ],
        );
    }
}

/// Turns the basis values at `p / |p|` in `out` (exactly `(lmax+1)^2` long) into the solid
/// harmonics at `p`, `|p| = norm 2^exp`: band `l` times `|p|^l`, the power carried as a
/// mantissa and an exponent so that it neither overflows nor turns a zero into NaN before the
/// final `scalbn`.
#[inline(always)]
fn scale_to_solid<T: Real>(lmax: usize, norm: T, exp: i32, out: &mut [T]) {
    let mut pow = Scale::<T>::ONE;
    for l in 1..=lmax {
        pow = pow.times(norm);
        let scale = Scale {
            mant: pow.mant,
            exp: pow.exp.saturating_add(exp.saturating_mul(l as i32)),
        };
        if let Some(band) = out.get_mut(l * l..(l + 1) * (l + 1)) {
            for v in band {
                *v = scale.apply(*v);
            }
        }
    }
}

/// Splits `grad` (already exactly `3 n` long) into its three planes.
#[inline(always)]
fn planes<T>(grad: &mut [T], n: usize) -> Option<(&mut [T], &mut [T], &mut [T])> {
    let (gx, rest) = grad.split_at_mut_checked(n)?;
    let (gy, gz) = rest.split_at_mut_checked(n)?;
    Some((gx, gy, gz))
}

/// A `put` that writes coefficient `k`'s gradient into the three planes.
#[inline(always)]
fn put_planes<'a, T: Copy>(
    gx: &'a mut [T],
    gy: &'a mut [T],
    gz: &'a mut [T],
) -> impl FnMut(usize, [T; 3]) + 'a {
    move |k, g| {
        if let (Some(a), Some(b), Some(c)) = (gx.get_mut(k), gy.get_mut(k), gz.get_mut(k)) {
            *a = g[0];
            *b = g[1];
            *c = g[2];
        }
    }
}

/// `out` and `grad` cut to the `n = (lmax+1)^2` values and `3 n` gradient entries of bands
/// `0..=lmax` (lengths checked), and `n`.
#[inline]
fn outputs<'a, 'b, T>(
    lmax: usize,
    out: &'a mut [T],
    grad: &'b mut [T],
) -> Result<(usize, &'a mut [T], &'b mut [T]), Error> {
    let n = checked_count(lmax)?;
    let n3 = n.checked_mul(3).ok_or(Error::LmaxTooLarge)?;
    Ok((n, prefix_mut(out, n)?, prefix_mut(grad, n3)?))
}

#[inline(always)]
fn copy_fixed<T: Real>(n: usize, y: &[T; 9], g: &[[T; 3]; 9], out: &mut [T], grad: &mut [T]) {
    for (o, &v) in out.iter_mut().zip(y) {
        *o = v;
    }
    if let Some((gx, gy, gz)) = planes(grad, n) {
        let mut put = put_planes(gx, gy, gz);
        for (k, &gk) in g.iter().enumerate().take(n) {
            put(k, gk);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Public: the spherical form
// ---------------------------------------------------------------------------------------

/// The real basis `Y_{l,m}(dir / |dir|)` for `l = 0..=lmax` and its gradient with respect to
/// `dir`: values into `out[..n]` (ACN order, as [`eval`](crate::eval), bit for bit), the
/// gradient into `grad[..3n]` as three planes, `n = (lmax+1)^2`: `grad[k]` is `d/dx` of
/// coefficient `k`, `grad[n + k]` its `d/dy`, `grad[2n + k]` its `d/dz` (sphericart's layout).
/// The rest of both slices is untouched.
///
/// `dir` need not be unit: any finite non-zero vector (the input rules of [`eval`](crate::eval)).
/// The gradient is tangential (`dir . grad = 0`) and scales as `1 / |dir|`; where that
/// exceeds the type (`|dir|` below about `1e-308` in f64) it is infinite, never NaN.
/// Cost: the basis plus a second pass of about 20 multiplications and additions per
/// coefficient (and, above band 32, one square root per coefficient), in all about 3 to 4
/// times [`eval`](crate::eval); for `lmax <= 2`, the closed forms.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] for `lmax > LMAX_LIMIT`,
/// [`Error::BufferTooSmall`] when `out.len() < n` or `grad.len() < 3n`, [`Error::NonFinite`]
/// or [`Error::ZeroVector`] for an invalid direction.
///
/// Accuracy (f64, `tests/gradient.rs` against mpmath, times `1 / |dir|`): within `1e-14` of
/// the gradient norm `sqrt(l(l+1)(2l+1)/(4 pi))` for l <= 64, poles included; finite and
/// within `1e-12` of it at l = 512 (identities); f32 within `1e-5` of it for l <= 64.
///
/// ```
/// let n = 16; // lmax = 3
/// let (mut y, mut g) = ([0.0f64; 16], [0.0f64; 48]);
/// spharm::basis::eval_gradient(3, [0.0, 0.0, 2.0], &mut y, &mut g).unwrap(); // +z, |dir| = 2
/// // d/dx Y_{1,1} = sqrt(3/(4 pi)) (1 - x^2) / |dir| at the pole
/// assert!((g[3] - 0.488_602_511_902_919_9 / 2.0).abs() < 1e-15);
/// assert_eq!(g[2 * n + 2], 0.0); // d/dz Y_{1,0}: radial, so zero
/// ```
pub fn eval_gradient<T: Real>(
    lmax: usize,
    dir: [T; 3],
    out: &mut [T],
    grad: &mut [T],
) -> Result<(), Error> {
    let (n, out, grad) = outputs(lmax, out, grad)?;
    let p = polar(dir)?;
    if lmax <= 2 {
        let y = match l2::safe_norm2(dir) {
            // The same closed form as `eval`, so the values agree bit for bit.
            Some(r2) => l2::l2_normalized_r2(dir, r2),
            None => fixed::eval_l2(p.unit),
        };
        let g = l2_tangential(p.unit, &y, p.inverse());
        copy_fixed(n, &y, &g, out, grad);
        return Ok(());
    }
    recurrence::real_basis_dyn(lmax, p.unit, out);
    spherical_dyn(lmax, p.unit, out, p.inverse(), grad);
    Ok(())
}

/// The tangential gradient into the planes of `grad`, from the values `y` at `u`.
#[inline(never)]
fn spherical_dyn<T: Real>(lmax: usize, u: [T; 3], y: &[T], s: Scale<T>, grad: &mut [T]) {
    let Some((gx, gy, gz)) = planes(grad, y.len()) else {
        return;
    };
    ladder_dyn(lmax, y, tangential(u, y, s, put_planes(gx, gy, gz)));
}

/// As [`eval_gradient`] at a unit `dir`, not normalized but checked finite (a `_unit`
/// form); the values are [`eval_unit`](crate::eval_unit)'s, bit for bit.
///
/// The promise `|dir| = 1` is not checked. For other inputs the results are the formulas
/// at `dir` as given: the values are the recurrence run at `dir`, the gradient is
/// `grad R(dir) - l Y dir`, which is the gradient of nothing in particular (errors of about
/// `l | |dir| - 1 |` of the gradient norm, growing quickly with `l`). A zero vector is not
/// detected.
///
/// # Errors
/// As [`eval_gradient`], except that only a NaN or infinite component is a direction error.
///
/// ```
/// let (mut y, mut g) = ([0.0f32; 9], [0.0f32; 27]);
/// spharm::basis::eval_gradient_unit(2, [1.0, 0.0, 0.0], &mut y, &mut g).unwrap();
/// assert!((g[9 + 1] - 0.488_602_5).abs() < 1e-7); // d/dy Y_{1,-1} at +x
/// ```
pub fn eval_gradient_unit<T: Real>(
    lmax: usize,
    dir: [T; 3],
    out: &mut [T],
    grad: &mut [T],
) -> Result<(), Error> {
    let (n, out, grad) = outputs(lmax, out, grad)?;
    if !dir.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite);
    }
    if lmax <= 2 {
        let (y, g) = eval_l2_gradient(dir);
        copy_fixed(n, &y, &g, out, grad);
        return Ok(());
    }
    recurrence::real_basis_dyn(lmax, dir, out);
    spherical_dyn(lmax, dir, out, Scale::ONE, grad);
    Ok(())
}

/// The real basis and its gradient for `N = (LMAX+1)^2` coefficients at `dir / |dir|`,
/// returned by value: `(Y, grad)`, `grad[k] = [d/dx, d/dy, d/dz]` of `Y_k(dir / |dir|)`.
///
/// `LMAX` comes from `N` at compile time ([`Order`]); every loop has a constant trip count and
/// unrolls. The same kernel as [`eval_gradient`] on the same inputs, so the same values and
/// gradients bit for bit (`tests/gradient.rs`).
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::ZeroVector`] for an invalid direction.
///
/// ```
/// let (y, g): ([f64; 16], [[f64; 3]; 16]) = spharm::basis::eval_gradient_const([3.0, 0.0, 0.0]).unwrap();
/// assert!((y[3] - 0.488_602_511_902_919_9).abs() < 1e-15); // Y_{1,1}(+x)
/// assert!((g[1][1] - 0.488_602_511_902_919_9 / 3.0).abs() < 1e-15); // d/dy Y_{1,-1}
/// ```
pub fn eval_gradient_const<T: Real, const N: usize>(
    dir: [T; 3],
) -> Result<([T; N], [[T; 3]; N]), Error> {
    let p = polar(dir)?;
    if Order::<N>::LMAX <= 2 {
        let y = match l2::safe_norm2(dir) {
            Some(r2) => l2::l2_normalized_r2(dir, r2),
            None => fixed::eval_l2(p.unit),
        };
        let g = l2_tangential(p.unit, &y, p.inverse());
        return Ok(fixed_to_const(&y, &g));
    }
    Ok(spherical_const(p.unit, p.inverse()))
}

/// As [`eval_gradient_const`] at a unit `dir`, not normalized and not checked (a by-value
/// `_const_unit` form: no error); the promise and its failure as for [`eval_gradient_unit`].
///
/// ```
/// let (y, g): ([f32; 9], [[f32; 3]; 9]) = spharm::basis::eval_gradient_const_unit([0.0, 1.0, 0.0]);
/// assert_eq!((y, g), spharm::basis::eval_l2_gradient([0.0, 1.0, 0.0]));
/// ```
#[must_use]
#[inline]
pub fn eval_gradient_const_unit<T: Real, const N: usize>(dir: [T; 3]) -> ([T; N], [[T; 3]; N]) {
    if Order::<N>::LMAX <= 2 {
        let (y, g) = eval_l2_gradient(dir);
        return fixed_to_const(&y, &g);
    }
    spherical_const(dir, Scale::ONE)
}

#[inline(always)]
fn fixed_to_const<T: Real, const N: usize>(y: &[T; 9], g: &[[T; 3]; 9]) -> ([T; N], [[T; 3]; N]) {
    let mut yo = [T::ZERO; N];
    let mut go = [[T::ZERO; 3]; N];
    for (o, &v) in yo.iter_mut().zip(y) {
        *o = v;
    }
    for (o, &v) in go.iter_mut().zip(g) {
        *o = v;
    }
    (yo, go)
}

#[inline(always)]
fn spherical_const<T: Real, const N: usize>(u: [T; 3], s: Scale<T>) -> ([T; N], [[T; 3]; N]) {
    let lmax = Order::<N>::LMAX;
    let mut y = [T::ZERO; N];
    recurrence::real_basis(lmax, u, &mut y);
    let mut g = [[T::ZERO; 3]; N];
    let put = |k: usize, v: [T; 3]| {
        if let Some(slot) = g.get_mut(k) {
            *slot = v;
        }
    };
    ladder(lmax, &y, tangential(u, &y, s, put));
    (y, g)
}

/// [`Error::Overflow`] unless every gradient component of [`eval_gradient`] at `dir` (finite,
/// non-zero) is surely finite. Each is at most `sqrt(l(l+1)(2l+1)/(4 pi)) / |dir|` up to
/// rounding, and `|dir| >= max |dir_i|`, so `16 sqrt(L(L+1)(2L+1)/(4 pi)) / max |dir_i|`
/// within half the type's range is enough (`L = lmax`). The C ABI's rule (finite in, finite
/// out or an error); [`eval_gradient`] itself returns the infinities.
#[doc(hidden)]
pub fn gradient_in_range<T: Real>(lmax: usize, dir: [T; 3]) -> Result<(), Error> {
    let big = dir[0].abs().max(dir[1].abs()).max(dir[2].abs()).to_f64();
    let l = lmax as f64;
    let g = libm::sqrt(l * (l + 1.0) * (2.0 * l + 1.0) / (4.0 * core::f64::consts::PI));
    if big > 0.0 && crate::range::fits::<T>(16.0 * g / big) {
        Ok(())
    } else {
        Err(Error::Overflow)
    }
}

// ---------------------------------------------------------------------------------------
// Public: the solid form
// ---------------------------------------------------------------------------------------

/// [`Error::Overflow`] unless every solid harmonic of bands `0..=lmax` at `dir`, every
/// gradient component and every intermediate term is surely finite. `|R_{l,m}| <=
/// |dir|^l sqrt((2l+1)/(4 pi))`, the gradient is below `l sqrt(l+1) |dir|^(l-1)` and the
/// polynomial terms and ladder sums exceed neither by more than a few bits, so band `lmax`
/// is safe when `lmax log2|dir| + 2 log2(lmax+1) + 4 < MAX_EXP`. Rejecting the rest up front
/// is what keeps an overflowing term from cancelling into NaN (`x^2 - y^2` at `x = y`).
#[doc(hidden)]
pub fn solid_in_range<T: Real>(lmax: usize, dir: [T; 3]) -> Result<(), Error> {
    let big = dir[0].abs().max(dir[1].abs()).max(dir[2].abs());
    if lmax == 0 || big == T::ZERO {
        return Ok(());
    }
    // log2 |dir| in f64, scaled so the sum of squares cannot overflow or underflow.
    let e = big.ilogb();
    let norm2: f64 = dir
        .iter()
        .map(|c| libm::scalbn(c.to_f64(), -e))
        .map(|v| v * v)
        .sum();
    let log2_len = f64::from(e) + 0.5 * libm::log2(norm2);
    let margin = 2.0 * libm::log2((lmax + 1) as f64) + 4.0;
    if log2_len > 0.0 && lmax as f64 * log2_len + margin >= f64::from(T::MAX_EXP) {
        return Err(Error::Overflow);
    }
    Ok(())
}

/// The solid harmonics at a finite `dir` (zero allowed) into `out` (exactly `(lmax+1)^2`
/// long); `basis` is the recurrence to run at the unit vector.
#[inline(always)]
fn solid_into<T: Real>(
    lmax: usize,
    dir: [T; 3],
    out: &mut [T],
    basis: impl FnOnce(usize, [T; 3], &mut [T]),
) {
    // |dir|^l Y(dir / |dir|): the basis at the unit vector, then band l times |dir|^l. The
    // zero vector has R_{0,0} = Y_{0,0} and R_{l,m} = 0 above (any unit vector, length 0).
    let (unit, norm, exp) = match polar(dir) {
        Ok(p) => (p.unit, p.norm, p.exp),
        Err(_) => ([T::ZERO, T::ZERO, T::ONE], T::ZERO, 0),
    };
    basis(lmax, unit, out);
    if !(exp == 0 && norm == T::ONE) {
        scale_to_solid(lmax, norm, exp, out);
    }
}

/// The solid harmonics `R_{l,m}(dir) = |dir|^l Y_{l,m}(dir / |dir|)` for `l = 0..=lmax` (the
/// homogeneous harmonic polynomials of the real basis, sphericart's `normalized = false`) and
/// their gradients: values into `out[..n]`, gradients into `grad[..3n]` in the planes layout of
/// [`eval_gradient`] (`grad[k]`, `grad[n + k]`, `grad[2n + k]` = `d/dx`, `d/dy`, `d/dz` of `R_k`),
/// `n = (lmax+1)^2`. The rest of both slices is untouched.
///
/// Any finite `dir` works, the zero vector included (`R_{0,0} = 1/sqrt(4 pi)`, every higher value
/// zero, and only band 1 has a non-zero gradient there). The values grow like `|dir|^l`: where
/// band `lmax` could leave the type's range the call is [`Error::Overflow`] (checked before
/// anything is written, with a margin of `2 log2(lmax+1) + 4` bits below the type's largest
/// exponent); small values underflow to zero as the polynomials do. The
/// gradient is the ladder relation applied to the band `l - 1` values, so
/// `dir . grad R_{l,m} = l R_{l,m}` holds to rounding.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`], [`Error::BufferTooSmall`] as for
/// [`eval_gradient`], [`Error::NonFinite`] for a NaN or infinite component,
/// [`Error::Overflow`] where band `lmax` could overflow:
/// `lmax log2|dir| + 2 log2(lmax+1) + 4 >= 1024` for `f64`, `>= 128` for `f32`.
///
/// Accuracy (f64, `tests/gradient.rs` against mpmath): values within `1e-14 |dir|^l` of the band
/// norm and gradients within `1e-14 |dir|^(l-1)` of the gradient norm
/// `sqrt(l(l+1)(2l+1)/(4 pi))` for l <= 64.
///
/// ```
/// let (mut r, mut g) = ([0.0f64; 9], [0.0f64; 27]);
/// spharm::basis::solid_gradient(2, [1.0, 2.0, 2.0], &mut r, &mut g).unwrap(); // |dir| = 3
/// let c2 = 1.092_548_430_592_079_2; // 1/2 sqrt(15/pi)
/// assert!((r[4] - c2 * 2.0).abs() < 1e-14); // R_{2,-2} = c2 x y
/// assert!((g[9 + 4] - c2 * 1.0).abs() < 1e-14); // its d/dy = c2 x
/// ```
pub fn solid_gradient<T: Real>(
    lmax: usize,
    dir: [T; 3],
    out: &mut [T],
    grad: &mut [T],
) -> Result<(), Error> {
    let (n, out, grad) = outputs(lmax, out, grad)?;
    if !dir.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite);
    }
    solid_in_range(lmax, dir)?;
    if lmax <= 2 {
        let (r, g) = solid_l2_gradient(dir);
        copy_fixed(n, &r, &g, out, grad);
        return Ok(());
    }
    solid_into(lmax, dir, out, recurrence::real_basis_dyn);
    solid_grad_dyn(lmax, out, grad);
    Ok(())
}

#[inline(never)]
fn solid_grad_dyn<T: Real>(lmax: usize, r: &[T], grad: &mut [T]) {
    let Some((gx, gy, gz)) = planes(grad, r.len()) else {
        return;
    };
    let mut put = put_planes(gx, gy, gz);
    put(0, [T::ZERO; 3]);
    ladder_dyn(lmax, r, |_, k, g| put(k, g));
}

/// [`solid_gradient`] for `N = (LMAX+1)^2` coefficients, by value: `(R, grad)` with `grad[k] =
/// [d/dx, d/dy, d/dz] R_k(dir)`. Loops unroll (constant `LMAX`); the results are
/// [`solid_gradient`]'s bit for bit.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinite component.
///
/// ```
/// let (r, g): ([f64; 16], [[f64; 3]; 16]) = spharm::basis::solid_gradient_const([0.0, 0.0, 0.0]).unwrap();
/// assert_eq!(r[1..], [0.0; 15]); // only R_{0,0} is non-zero at the origin
/// assert!((g[3][0] - 0.488_602_511_902_919_9).abs() < 1e-15); // grad R_{1,1} = sqrt(3/(4 pi)) e_x
/// ```
pub fn solid_gradient_const<T: Real, const N: usize>(
    dir: [T; 3],
) -> Result<([T; N], [[T; 3]; N]), Error> {
    if !dir.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite);
    }
    let lmax = Order::<N>::LMAX;
    solid_in_range(lmax, dir)?;
    if lmax <= 2 {
        let (r, g) = solid_l2_gradient(dir);
        return Ok(fixed_to_const(&r, &g));
    }
    let mut r = [T::ZERO; N];
    solid_into(lmax, dir, &mut r, recurrence::real_basis);
    let mut g = [[T::ZERO; 3]; N];
    ladder(lmax, &r, |_, k, v| {
        if let Some(slot) = g.get_mut(k) {
            *slot = v;
        }
    });
    Ok((r, g))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_match_runtime_roots() {
        for (n, &v) in SQRT_TABLE.iter().enumerate() {
            let want = libm::sqrt(n as f64);
            assert!((v - want).abs() <= f64::EPSILON * want, "sqrt({n})");
        }
        for (l, &c) in BAND_TABLE.iter().enumerate().skip(1) {
            let want = libm::sqrt((2 * l + 1) as f64 / (2 * l - 1) as f64);
            assert!((c - want).abs() <= f64::EPSILON * want, "c_{l}");
            assert_eq!(band_factor::<f64>(l), c);
        }
        let l = TABLE_LMAX as u64 + 1;
        let want = libm::sqrt((2 * l + 1) as f64 / (2 * l - 1) as f64);
        assert!((band_factor::<f64>(l as usize) - want).abs() <= f64::EPSILON * want);
        assert_eq!(sqrt_int::<f64>(SQRT_LEN), libm::sqrt(SQRT_LEN as f64));
    }

    #[test]
    fn polar_matches_normalize() {
        let cases: [[f64; 3]; 5] = [
            [3e-300, -4e-300, 12e-300],
            [3e300, -4e300, 12e300],
            [f64::MAX, f64::MAX, f64::MAX],
            [5e-324, 0.0, 0.0],
            [3.0, -4.0, 12.0],
        ];
        for d in cases {
            let p = polar(d).unwrap();
            assert_eq!(p.unit, super::super::normalize(d).unwrap(), "{d:?}");
            let len = libm::scalbn(p.norm, p.exp);
            let want = libm::hypot(libm::hypot(d[0], d[1]), d[2]);
            if want.is_finite() {
                assert!((len - want).abs() <= 2.0 * f64::EPSILON * want, "{d:?}");
            }
        }
        assert_eq!(polar([0.0f32; 3]).unwrap_err(), Error::ZeroVector);
        assert_eq!(polar([f32::NAN, 0.0, 1.0]).unwrap_err(), Error::NonFinite);
    }

    #[test]
    fn scale_never_makes_nan() {
        // 1 / |d| overflows for the smallest subnormal; zero gradients must stay zero.
        let p = polar([5e-324f64, 0.0, 0.0]).unwrap();
        let s = p.inverse();
        assert_eq!(s.apply(0.0), 0.0);
        assert_eq!(s.apply(1.0), f64::INFINITY);
    }
}
