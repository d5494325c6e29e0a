//! The global minimum and maximum of a band-limited function on the unit sphere: exact for
//! l <= 2 (a trust-region subproblem on the sphere), a grid search with Newton refinement
//! and a Bernstein certificate for higher bands (`reconstruct::search`).

use super::search::search_min;
use crate::error::{Error, prefix};
use crate::index::checked_count;
use crate::kernels::l2::{C00, C1, C2, C20, C22};
use crate::real::Real;

/// The largest `lmax` [`minimum`] and [`maximum`] accept (bands above 2 are searched; the
/// search costs `O(lmax^3)`).
pub const EXTREMUM_LMAX: usize = 64;

/// A value of a function on the unit sphere and the unit direction where it is taken.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremum<T> {
    /// The function's value at `dir`.
    pub value: T,
    /// A unit direction `(x, y, z)` where the value is taken.
    pub dir: [T; 3],
}

/// `f(n) = c + b . n + n^T Q n` for unit `n`: the l <= 2 expansion `sum_k c_k Y_k(n)` with
/// `Y_{2,0} = C20 (3 z^2 - 1) = C20 (2 z^2 - x^2 - y^2)` on the sphere (so `Q` is traceless).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Quadric {
    pub(crate) c: f64,
    pub(crate) b: [f64; 3],
    pub(crate) q: [[f64; 3]; 3],
}

impl Quadric {
    /// From up to nine coefficients (missing ones are zero).
    pub(crate) fn from_coeffs(k: &[f64]) -> Self {
        let g = |i: usize| k.get(i).copied().unwrap_or(0.0);
        let (xy, yz, xz) = (0.5 * C2 * g(4), 0.5 * C2 * g(5), 0.5 * C2 * g(7));
        let (z0, x2) = (C20 * g(6), C22 * g(8));
        Quadric {
            c: C00 * g(0),
            b: [C1 * g(3), C1 * g(1), C1 * g(2)],
            q: [[x2 - z0, xy, xz], [xy, -x2 - z0, yz], [xz, yz, 2.0 * z0]],
        }
    }

    pub(crate) fn eval(&self, n: [f64; 3]) -> f64 {
        let mut s = self.c;
        for ((row, &b), &ni) in self.q.iter().zip(&self.b).zip(&n) {
            let qn = row[0] * n[0] + row[1] * n[1] + row[2] * n[2];
            s += ni * (b + qn);
        }
        s
    }
}

/// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: eigenvalues in
/// ascending order and the matching orthonormal eigenvectors as the columns of `v`.
///
/// Each rotation zeroes one off-diagonal entry with `t = tan(angle)` taken as the smaller
/// root of `t^2 + 2 theta t - 1 = 0` (`|angle| <= pi/4`), so the rotations stay close to the
/// identity and the method is backward stable; it converges quadratically, and 50 sweeps are
/// far more than the 5 or 6 a 3x3 matrix needs in f64.
pub(crate) fn sym_eigen3(m: [[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let diag = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off == 0.0 || off <= 1e-300 || off <= f64::EPSILON * 1e-3 * diag {
            break;
        }
        jacobi_rotate::<0, 1>(&mut a, &mut v);
        jacobi_rotate::<0, 2>(&mut a, &mut v);
        jacobi_rotate::<1, 2>(&mut a, &mut v);
    }
    // Sort the eigenpairs ascending (a three-element sorting network, columns with them).
    let mut eig = [a[0][0], a[1][1], a[2][2]];
    sort_pair::<0, 1>(&mut eig, &mut v);
    sort_pair::<1, 2>(&mut eig, &mut v);
    sort_pair::<0, 1>(&mut eig, &mut v);
    (eig, v)
}

/// One Jacobi rotation in the `(P, R)` plane zeroing `a[P][R]`: `a <- J^T a J`, `v <- v J`
/// (constant indices, so no bounds checks remain).
#[inline(always)]
fn jacobi_rotate<const P: usize, const R: usize>(a: &mut [[f64; 3]; 3], v: &mut [[f64; 3]; 3]) {
    let apq = a[P][R];
    if apq == 0.0 {
        return;
    }
    let theta = (a[R][R] - a[P][P]) / (2.0 * apq);
    let t = if theta.abs() > 1e150 {
        0.5 / theta
    } else {
        let s = if theta < 0.0 { -1.0 } else { 1.0 };
        s / (theta.abs() + (theta * theta + 1.0).sqrt())
    };
    let c = 1.0 / (t * t + 1.0).sqrt();
    let s = t * c;
    for row in a.iter_mut() {
        let (x, y) = (row[P], row[R]);
        row[P] = c * x - s * y;
        row[R] = s * x + c * y;
    }
    let (rp, rr) = (a[P], a[R]);
    for j in 0..3 {
        a[P][j] = c * rp[j] - s * rr[j];
        a[R][j] = s * rp[j] + c * rr[j];
    }
    a[P][R] = 0.0;
    a[R][P] = 0.0;
    for row in v.iter_mut() {
        let (x, y) = (row[P], row[R]);
        row[P] = c * x - s * y;
        row[R] = s * x + c * y;
    }
}

/// Puts eigenpairs `I < J` in ascending order.
#[inline(always)]
fn sort_pair<const I: usize, const J: usize>(e: &mut [f64; 3], v: &mut [[f64; 3]; 3]) {
    if e[J] < e[I] {
        e.swap(I, J);
        for row in v.iter_mut() {
            row.swap(I, J);
        }
    }
}

/// The global minimum of `f(n) = c + b . n + n^T Q n` over unit `n`.
///
/// A unit `n` is a global minimizer if and only if `(Q - lambda I) n = -b/2` for some
/// `lambda <= q_1`, the least eigenvalue of `Q` (the optimality condition of the
/// trust-region subproblem; Moré & Sorensen 1983, Hager 2001). In the eigenbasis
/// (`Q = V diag(q) V^T`, `beta = V^T b`, `s = q_1 - lambda >= 0`, `d_i = q_i - q_1`) this is
/// `n_i = -beta_i / (2 (d_i + s))` with `s` the root of the secular equation
/// `phi(s) = sum_i beta_i^2 / (4 (d_i + s)^2) = 1`, unique because `phi` decreases. It lies in
/// `[max(0, |beta|/2 - d_3), |beta|/2]` and is found by Newton's method on
/// `1/sqrt(phi(s)) - 1` (concave and increasing: from the right end the iterates approach the
/// root monotonically), safeguarded by bisection. The "hard case" (`beta_1 = 0` and
/// `r = phi(0) <= 1` without the first term) has `s = 0` and takes the rest of the unit
/// length along `v_1`. Near it (`beta_1` tiny, `r < 1`) the root is below
/// `|beta_1| / (2 sqrt(1 - r))`, possibly hundreds of binades under `|beta|/2`: the bracket
/// starts there and the bisection is geometric while the bracket is wide.
pub(crate) fn quadric_min(f: &Quadric) -> ([f64; 3], f64) {
    let (q, v) = sym_eigen3(f.q);
    let mut beta = [0.0; 3];
    for (i, bi) in beta.iter_mut().enumerate() {
        *bi = v[0][i] * f.b[0] + v[1][i] * f.b[1] + v[2][i] * f.b[2];
    }
    let d = [0.0, (q[1] - q[0]).max(0.0), (q[2] - q[0]).max(0.0)];
    // u_i = beta_i / (2 (d_i + s)): phi = sum u_i^2 and -phi'/2 = sum u_i^2 / (d_i + s), in
    // forms that neither underflow nor divide 0 by 0 when beta_i and s are tiny.
    let terms = |s: f64| -> (f64, f64) {
        let (mut p, mut dp) = (0.0, 0.0);
        for i in 0..3 {
            if beta[i] != 0.0 {
                let t = d[i] + s;
                let u = beta[i] / (2.0 * t);
                p += u * u;
                dp += u * u / t;
            }
        }
        (p, dp)
    };
    // phi at s = 0 without the first term (None where it is infinite).
    let rest0 = {
        let mut rest = Some(0.0);
        for i in 1..3 {
            if beta[i] != 0.0 {
                rest = match rest {
                    Some(r) if d[i] > 0.0 => {
                        let t = beta[i] / (2.0 * d[i]);
                        Some(r + t * t)
                    }
                    _ => None,
                };
            }
        }
        rest
    };
    let hard = beta[0] == 0.0 && rest0.is_some_and(|r| r <= 1.0);
    let s = if hard {
        0.0
    } else {
        // The bracket: phi(s) <= |beta|^2 / (4 s^2) gives hi = |beta| / 2, and each term <= 1
        // gives s >= |beta_i| / 2 - d_i. Near the hard case (phi(0) without the first term
        // is r < 1) the first term must supply at least 1 - r, so s <= |beta_1| /
        // (2 sqrt(1 - r)): far below |beta| / 2 when beta_1 is tiny.
        let norm = (beta[0] * beta[0] + beta[1] * beta[1] + beta[2] * beta[2]).sqrt();
        let mut hi = 0.5 * norm;
        let mut lo = (0.5 * norm - d[2]).max(0.0);
        for i in 0..3 {
            lo = lo.max(0.5 * beta[i].abs() - d[i]);
        }
        if let Some(r) = rest0.filter(|&r| r < 1.0) {
            hi = hi.min(0.5 * beta[0].abs() / (1.0 - r).sqrt());
        }
        hi = hi.max(lo);
        let mut s = hi;
        for _ in 0..200 {
            let (p, dp) = terms(s);
            if p == 1.0 {
                break;
            }
            if p < 1.0 {
                hi = s;
            } else {
                lo = s;
            }
            // Newton on h(s) = phi^-1/2 - 1: h'(s) = phi^-3/2 sum u_i^2 / (d_i + s).
            let r = 1.0 / p.sqrt();
            let mut next = s - (r - 1.0) / (r * r * r * dp);
            if !(next > lo && next < hi && next.is_finite()) {
                // Bisect, geometrically while the bracket spans more than a factor of 4 (it
                // can span hundreds of binades).
                next = if lo > 0.0 && hi > 4.0 * lo {
                    lo.sqrt() * hi.sqrt()
                } else {
                    0.5 * (lo + hi)
                };
            }
            if (next - s).abs() <= 4.0 * f64::EPSILON * s || hi - lo <= 4.0 * f64::EPSILON * hi {
                s = next;
                break;
            }
            s = next;
        }
        s
    };
    let mut y = [0.0; 3];
    for i in 0..3 {
        let t = d[i] + s;
        y[i] = if t > 0.0 { -beta[i] / (2.0 * t) } else { 0.0 };
    }
    // The component along v_1 from the unit length where that is the better conditioned
    // form (|y_1| not small) or the only one (the hard case).
    // So is a root s near the subnormal range, where -beta_1 / (2 s) keeps few bits.
    let rest = y[1] * y[1] + y[2] * y[2];
    if hard || y[0].abs() >= 0.5 || s < 1e-290 {
        let sign = if beta[0] > 0.0 { -1.0 } else { 1.0 };
        y[0] = sign * (1.0 - rest).max(0.0).sqrt();
    }
    let mut n = [0.0; 3];
    for (row, ni) in n.iter_mut().enumerate() {
        *ni = v[row][0] * y[0] + v[row][1] * y[1] + v[row][2] * y[2];
    }
    let r = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let n = if r > 0.0 {
        n.map(|c| c / r)
    } else {
        [v[0][0], v[1][0], v[2][0]]
    };
    (n, f.eval(n))
}

/// Global minimum of an l <= 2 expansion given as f64 coefficients (missing ones are zero).
/// Scaled by a power of two (exact) so that squares neither overflow nor underflow.
pub(crate) fn min_l2(k: &[f64]) -> ([f64; 3], f64) {
    let big = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if big == 0.0 {
        return ([0.0, 0.0, 1.0], 0.0);
    }
    let e = libm::ilogb(big);
    let mut scaled = [0.0; 9];
    for (d, &v) in scaled.iter_mut().zip(k) {
        *d = libm::scalbn(v, -e);
    }
    let (n, v) = quadric_min(&Quadric::from_coeffs(&scaled));
    (n, libm::scalbn(v, e))
}

fn checked<T: Real>(lmax: usize, coeffs: &[T]) -> Result<&[T], Error> {
    if lmax > EXTREMUM_LMAX {
        return Err(Error::LmaxTooLarge);
    }
    let coeffs = prefix(coeffs, checked_count(lmax)?)?;
    if !coeffs.iter().all(|c| c.is_finite()) {
        return Err(Error::NonFinite);
    }
    Ok(coeffs)
}

fn extremum<T: Real>(lmax: usize, coeffs: &[T], sign: f64) -> Result<Extremum<T>, Error> {
    let coeffs = checked(lmax, coeffs)?;
    // The extremum is homogeneous in the coefficients: very large ones (f64 beyond 2^256,
    // whose squares and sums could overflow inside the solvers) are scaled by a power of
    // two, exactly, and the value scaled back.
    let big = crate::range::max_abs(coeffs);
    let e = if big > SCALE_ABOVE {
        libm::ilogb(big)
    } else {
        0
    };
    let scale = libm::scalbn(sign, -e);
    let (n, v) = if lmax <= 2 {
        let mut k = [0.0; 9];
        for (d, c) in k.iter_mut().zip(coeffs) {
            *d = scale * c.to_f64();
        }
        min_l2(&k)
    } else {
        search_min(lmax, |_, k| {
            coeffs.get(k).map_or(0.0, |c| scale * c.to_f64())
        })
    };
    let value = T::from_f64(libm::scalbn(sign * v, e));
    let dir = n.map(T::from_f64);
    if !value.is_finite() || !dir.iter().all(|d| d.is_finite()) {
        return Err(Error::Overflow);
    }
    Ok(Extremum { value, dir })
}

/// Coefficients larger than this (2^256) are scaled down before the extremum is sought.
const SCALE_ABOVE: f64 = 1.157_920_892_373_161_9e77;

/// The minimum over the unit sphere of `f(n) = sum_{l <= lmax} sum_m c_{l,m} Y_{l,m}(n)`
/// (ACN order, `(lmax+1)^2` coefficients used) and a direction where it is taken.
///
/// For `lmax <= 2` the minimum is exact and global: on the sphere `f(n) = c + b . n +
/// n^T Q n`, and the minimum of that quadratic over unit `n` is a trust-region subproblem,
/// solved through the eigen-decomposition of the symmetric 3x3 `Q` (cyclic Jacobi) and the
/// secular equation `sum_i beta_i^2 / (4 (q_i - lambda)^2) = 1`, `lambda <= q_min` (Moré &
/// Sorensen, "Computing a trust region step", 1983), including the "hard case". The value is
/// within a few ulp of `sum_l ||c_l|| sqrt((2l+1)/(4 pi))`; the direction is exact to
/// rounding where the minimizer is unique (it is not, for example, for a zonal `Y_{2,0}`,
/// whose minimum is the whole equator: one point of it is returned).
///
/// For `3 <= lmax <= 64` it is a **search with a certificate** (`reconstruct::search`):
/// `f` on a grid of `2 (lmax+1)` rings by `4 (lmax+1)` azimuths (spacing
/// `pi / (2 (lmax+1))`) by separated sums, Newton's method on the sphere from the best 8
/// grid points at least two spacings apart, then for every grid cell the lower bound
/// `min(corners) - (G dt^2 + R dp^2)/8` from Bernstein's inequality (`G` bounds the second
/// derivative along great circles, `R` along the ring); the cells whose bound is below the
/// minimum found and that are more than two spacings from a refined minimum seed up to 8
/// more Newton runs. Where no cell fails, the minimum is global to about `1e-12` of
/// `sum_l sqrt((2l+1)/(4 pi)) |c_l|`; a second basin closer than two grid spacings to a
/// refined one, or more than 8 failing regions, can still hide a lower value. Cost:
/// `O(lmax^3)` for the grid and `O(lmax^2)` per Newton step (measured on a shared x86-64
/// machine under load: 9 to 12 ms at lmax = 64, about 0.3 ms at lmax = 8; a few microseconds
/// for lmax <= 2).
/// No allocation; the stack holds two rings of the grid (f32 lower bounds) and one ring's
/// Fourier coefficients, about 3 KiB. Computed in f64, rounded once to `T`.
///
/// # Errors
/// [`Error::LmaxTooLarge`] for `lmax > 64`, [`Error::BufferTooSmall`] when `coeffs` is
/// shorter than `(lmax+1)^2`, [`Error::NonFinite`] for a NaN or infinite coefficient,
/// [`Error::Overflow`] when the extremum does not fit `T` (it can exceed the largest
/// coefficient by the factor `sum_l (2l+1)/sqrt(4 pi)`).
///
/// ```
/// // A unit directional light from +x, projected to l <= 1: least at -x.
/// let mut c = [0.0f64; 4];
/// spharm::light::directional(1, [1.0, 0.0, 0.0], 1.0, &mut c).unwrap();
/// let m = spharm::reconstruct::minimum(1, &c).unwrap();
/// assert!((m.value - (1.0 - 3.0) / (4.0 * core::f64::consts::PI)).abs() < 1e-15);
/// assert!((m.dir[0] + 1.0).abs() < 1e-15);
/// ```
///
/// [`Error::LmaxTooLarge`]: crate::Error::LmaxTooLarge
/// [`Error::BufferTooSmall`]: crate::Error::BufferTooSmall
/// [`Error::NonFinite`]: crate::Error::NonFinite
/// [`Error::Overflow`]: crate::Error::Overflow
pub fn minimum<T: Real>(lmax: usize, coeffs: &[T]) -> Result<Extremum<T>, Error> {
    extremum(lmax, coeffs, 1.0)
}

/// The maximum over the unit sphere of `sum_{l <= lmax} sum_m c_{l,m} Y_{l,m}(n)` and a
/// direction where it is taken: [`minimum`] of `-f`, with the same method, accuracy, cost
/// and errors (exact for `lmax <= 2`, a certified search above).
///
/// ```
/// let mut c = [0.0f32; 9];
/// spharm::light::directional(2, [0.0, 1.0, 0.0], 1.0, &mut c).unwrap();
/// let m = spharm::reconstruct::maximum(2, &c).unwrap();
/// assert!((m.value - 9.0 / (4.0 * core::f32::consts::PI)).abs() < 1e-6); // sum_l (2l+1)/(4 pi)
/// assert!((m.dir[1] - 1.0).abs() < 1e-6);
/// ```
///
/// # Errors
/// As [`minimum`].
pub fn maximum<T: Real>(lmax: usize, coeffs: &[T]) -> Result<Extremum<T>, Error> {
    extremum(lmax, coeffs, -1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_reconstructs_matrix() {
        let m = [[2.0, -1.0, 0.5], [-1.0, 0.3, 0.25], [0.5, 0.25, -1.7]];
        let (e, v) = sym_eigen3(m);
        assert!(e[0] <= e[1] && e[1] <= e[2]);
        for i in 0..3 {
            for j in 0..3 {
                let mut s = 0.0;
                for k in 0..3 {
                    s += v[i][k] * e[k] * v[j][k];
                }
                assert!((s - m[i][j]).abs() < 1e-14, "{i} {j}");
            }
        }
    }

    fn unit(v: [f64; 3]) -> [f64; 3] {
        let r = libm::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        v.map(|c| c / r)
    }

    #[test]
    fn quadric_matches_basis() {
        let k = [0.3, -0.2, 0.7, 0.1, 0.4, -0.5, 0.6, 0.2, -0.3];
        let f = Quadric::from_coeffs(&k);
        let n = unit([0.3, -0.4, 0.8]);
        let y: [f64; 9] = crate::basis::eval_l2(n);
        let want: f64 = k.iter().zip(&y).map(|(a, b)| a * b).sum();
        assert!((f.eval(n) - want).abs() < 1e-15);
    }
}
