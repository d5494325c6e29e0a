//! Rotation of any band through Wigner's small-d matrix, generated on the fly.
//!
//! **Any band** (`lmax >= 3`): `R = Rz(alpha) Ry(beta) Rz(gamma)` (z-y-z Euler angles), so
//! `b = Z(alpha) E(beta) Z(gamma) a`, band by band, where
//! - `Z(t)` turns each pair `(a_{l,m}, a_{l,-m})` by the angle `m t`
//!   (`b_m = cos(m t) a_m - sin(m t) a_{-m}`, `b_{-m} = sin(m t) a_m + cos(m t) a_{-m}`),
//!   with `cos(m t) + i sin(m t)` from repeated complex multiplication by `e^{i t}`;
//! - `E(beta)`, the rotation about y, keeps the orders `m >= 0` and `m < 0` apart (it
//!   commutes with `y -> -y`). With `d^l_{m m'}(beta)` Wigner's small-d matrix of the
//!   complex harmonics with the Condon-Shortley phase (Edmonds 1957, sec. 4.1), and
//!   `A = (-1)^(m+m') d^l_{m,m'}`, `B = (-1)^m d^l_{m,-m'}` for `m, m' >= 0`:
//!   `E_{m,m'} = (A + B) w_m w_m'` (`w_0 = 1/sqrt(2)`, else 1), `E_{-m,-m'} = A - B` for
//!   `m, m' >= 1`, and `E_{m',m} = (-1)^(m+m') E_{m,m'}`. (From MATH.md (6), which
//!   writes the real basis as a unitary `U` times the complex one: the real matrix is
//!   `conj(U) d U^T`; the sign pattern is that of a real basis without the phase.)
//!
//! The Euler angles never appear as angles. With `c = cos(beta/2) = |(w, z)|` and
//! `s = sin(beta/2) = |(x, y)|`, `e^{i (alpha+gamma)/2} = (w + i z)/c` and
//! `e^{i (alpha-gamma)/2} = (y - i x)/s`; both half-angle functions are accurate to a few ulp
//! at every `beta`, and the gimbal cases need no branch of their own: at `beta = 0` (`s = 0`)
//! only `alpha + gamma` matters and the second phase is taken as 1, at `beta = pi` (`c = 0`)
//! only `alpha - gamma` matters and the first is taken as 1. Near them the error of the
//! poorly determined phase is multiplied by `s` or `c` in the result, so nothing degrades.
//!
//! **The d-matrix on the fly.** The entries are generated one pair of orders `p >= q >= 0`
//! at a time (which also gives the transposed pair `(q, p)`), each as a column in `l` from
//! `l = p` to `lmax`, and accumulated straight into `out`: no matrix is ever stored. With
//! `n = l - p`, `d^l_{m,m'} = sigma_l h_n`, where `h_n = P_n^(a,b)(x) / P_n^(a,b)(1)` is the
//! Jacobi polynomial in `x = cos(beta)` (`a = m - m'`, `b = m + m'`) normalized at the nearer
//! end of `[-1, 1]` (mirrored, `P_n^(a,b)(x) = (-1)^n P_n^(b,a)(-x)`, when `x < 0`), and
//! `sigma_l` collects the factorial ratio and the half-angle powers. `h` obeys the three-term
//! recurrence of DLMF 18.9.1-2 in difference form, `delta_n = B_n delta_{n-1} - A_n u h_{n-1}`,
//! `h_n = h_{n-1} + delta_n`, with `u = 1 - |x|` computed as `2 s^2` or `2 c^2`, exact to an
//! ulp however close `beta` is to 0 or pi (the form `legendre::recurrence` uses near the
//! poles). This runs the recurrence forward, where the wanted solution is the dominant one,
//! and removes the nearly cancelling terms of the standard form, whose errors grow like
//! `l^2` ulp near the poles; here they grow like `l` ulp at every `beta` (checked against
//! mpmath to l = 400 in development, and by the invariants of `tests/rotate.rs`). The seeds
//! at `l = p` are `A = S c^(p+q) s^(p-q)`, `B = (-1)^q S c^(p-q) s^(p+q)` with
//! `S = sqrt(binomial(2p, p+q))`: from `c^(2q)` and `(-1)^q s^(2q)` at `p = q` and the factor
//! `c s sqrt((2p+2)(2p+1) / ((p+1)^2 - q^2))` per step in `p`, products only, no factorials
//! and no division by `sin(beta)`.
//!
//! **Range.** Neither factor of `d = sigma h` is bounded by itself. The seeds underflow
//! long before the values they seed stop mattering (f64 from about l = 2000 at middle
//! angles, f32 from about l = 200; sooner near `beta = 0` or `pi`), and `h` grows past the
//! f32 range when the parameter at the far end is the larger (`h` near `10^59` for
//! `d^l_{200,200}` near `beta = pi/2`). Seeds are carried as a mantissa and a binary
//! exponent, in `legendre::recurrence`'s extended-range type (the seeds are at most 1, as
//! that type requires: `binomial(2p, p+q) c^(2(p+q)) s^(2(p-q)) <= (c^2 + s^2)^(2p) = 1`),
//! and a column moves the growth of either factor past `2^SCALE_STEP` into the exponent (or
//! into the other factor) by exact powers of two.

use super::{Phase, mul, polar, z_rotate};
use crate::legendre::recurrence::Ext;
use crate::real::Real;

/// One column `l = p, p+1, ...` of a fixed-order Wigner function in polar form:
/// `value() = sigma h 2^e`, where `h_n = P_n(x) / P_n(1)` is the Jacobi polynomial
/// normalized at the nearer end of `[-1, 1]` and `sigma` carries the rest, including the
/// sign `(-1)^n` when the nearer end is -1.
///
/// `h` runs in the difference form `delta_n = B_n delta_{n-1} - A_n u h_{n-1}`,
/// `h_n = h_{n-1} + delta_n`. Neither factor is bounded by itself: `sigma` starts as the
/// seed, which may be far below the underflow threshold, and grows along the column (every
/// ratio is at least 1), and `h` can reach `binomial(n+b, n) / binomial(n+a, n)` when the
/// parameter `b` at the far end is the larger (about `10^28` at `a = 0, b = 200, n = 60`).
/// Whenever either passes `2^SCALE_STEP` it is scaled down by that (exactly) and the
/// factor goes into `e` while `e < 0`, else into the other factor, which is then small
/// enough (their product, `d`, is at most 1). So all stay in range and the value is formed
/// with at most a few roundings.
pub(super) struct Column<T> {
    h: T,
    delta: T,
    sigma: T,
    e: i32,
    /// `2^e` (zero when it underflows: the value is then below the smallest subnormal).
    scale: T,
}

impl<T: Real> Column<T> {
    fn start(seed: Ext<T, 1>) -> Self {
        Column {
            h: T::ONE,
            delta: T::ZERO,
            sigma: seed.mant[0],
            e: seed.exp,
            scale: T::ONE.scalbn(seed.exp),
        }
    }

    #[inline(always)]
    fn value(&self) -> T {
        self.sigma * self.h * self.scale
    }

    #[inline(always)]
    fn step(&mut self, st: Step<T>) {
        self.delta = st.b * self.delta - st.a_u * self.h;
        self.h += self.delta;
        self.sigma *= st.rho;
        if self.sigma.abs() > T::SCALE_UP || self.h.abs() > T::SCALE_UP {
            self.renormalize();
        }
    }

    #[cold]
    fn renormalize(&mut self) {
        if self.sigma.abs() > T::SCALE_UP {
            self.sigma *= T::SCALE_DOWN;
            if self.e < 0 {
                self.raise();
            } else {
                self.h *= T::SCALE_UP;
                self.delta *= T::SCALE_UP;
            }
        }
        if self.h.abs() > T::SCALE_UP {
            self.h *= T::SCALE_DOWN;
            self.delta *= T::SCALE_DOWN;
            if self.e < 0 {
                self.raise();
            } else {
                self.sigma *= T::SCALE_UP;
            }
        }
    }

    /// `e += SCALE_STEP`, for a factor `2^-SCALE_STEP` just applied to `sigma` or `h`.
    fn raise(&mut self) {
        self.e += T::SCALE_STEP;
        self.scale = T::ONE.scalbn(self.e);
    }
}

/// The coefficients of one step of a [`Column`]: `A_n u`, `B_n` and the ratio
/// `sigma_n / sigma_{n-1}`.
#[derive(Clone, Copy)]
pub(super) struct Step<T> {
    a_u: T,
    b: T,
    rho: T,
}

/// `v` as a float (exact below 2^24 in f32 and 2^53 in f64; every use here is below 2^18).
#[inline(always)]
fn real<T: Real>(v: usize) -> T {
    T::from_u64(v as u64)
}

/// The integers one step of the pair `p >= q` to degree `l = p + n` needs, as floats
/// (exact: all are below 2^18), advanced by additions instead of conversions.
struct Degree<T> {
    l: T,
    n: T,
    l_plus_p: T,
    l_minus_q: T,
    l_plus_q: T,
    l_minus_1: T,
    two_l_minus_1: T,
    n_minus_1: T,
    l_plus_q_minus_1: T,
    l_minus_q_minus_1: T,
}

impl<T: Real> Degree<T> {
    /// The first step, to `l = p + 1`.
    fn first(p: usize, q: usize) -> Self {
        let f = real::<T>;
        Degree {
            l: f(p + 1),
            n: T::ONE,
            l_plus_p: f(2 * p + 1),
            l_minus_q: f(p + 1 - q),
            l_plus_q: f(p + 1 + q),
            l_minus_1: f(p),
            two_l_minus_1: f(2 * p + 1),
            n_minus_1: T::ZERO,
            l_plus_q_minus_1: f(p + q),
            l_minus_q_minus_1: f(p - q),
        }
    }

    #[inline(always)]
    fn advance(&mut self) {
        let one = T::ONE;
        self.l += one;
        self.n += one;
        self.l_plus_p += one;
        self.l_minus_q += one;
        self.l_plus_q += one;
        self.l_minus_1 += one;
        self.two_l_minus_1 += one + one;
        self.n_minus_1 += one;
        self.l_plus_q_minus_1 += one;
        self.l_minus_q_minus_1 += one;
    }

    /// The steps of the two columns of the pair: the one whose Jacobi parameter at the
    /// nearer end is `p - q` ("small") and the one where it is `p + q` ("large"). With `a`
    /// that parameter and `b` the other (`a + b = 2p`):
    ///
    /// ```text
    /// A_n = (2l-1) l / ((l+p)(n+a)),   B_n = (n+b-1)(n-1) l / ((l+p)(l-1)(n+a)),
    /// rho = sqrt((l+p) n / ((l+q)(l-q))) (n+a)/n   (negated when the nearer end is -1)
    /// ```
    ///
    /// (DLMF 18.9.1-2 for `P_n^(a,b)` divided by `P_n(1) = binomial(n+a, n)`, and the
    /// factorial ratio of `d^l` in `rho`): one division and one square root for both. At
    /// `p = q` the small ratio is exactly 1, so that rounding cannot make `sigma` drift along
    /// the column (at `beta = 0` the diagonal is then exactly 1).
    #[inline(always)]
    fn steps(&self, u: T, flip: bool, diagonal: bool) -> [Step<T>; 2] {
        // l - 1 vanishes only at l = 1 (p = 0), where B_1 has the factor n - 1 = 0 and A_1
        // has it in both numerator and denominator.
        let lm1 = self.l_minus_1.max(T::ONE);
        let (l, n, lp, lmq, lpq) = (self.l, self.n, self.l_plus_p, self.l_minus_q, self.l_plus_q);
        let r = T::ONE / (lp * lm1 * lmq * lpq * n);
        let common_a = self.two_l_minus_1 * l * lm1 * n * r * u;
        let common_b = self.n_minus_1 * l * n * r;
        let root = (lp * lmq * lpq * n).sqrt();
        let common_rho = root * lp * lm1 * r;
        let (common_rho, one) = if flip {
            (-common_rho, -T::ONE)
        } else {
            (common_rho, T::ONE)
        };
        [
            Step {
                a_u: common_a * lpq,
                b: common_b * self.l_plus_q_minus_1 * lpq,
                rho: if diagonal { one } else { common_rho * lmq },
            },
            Step {
                a_u: common_a * lmq,
                b: common_b * self.l_minus_q_minus_1 * lmq,
                rho: common_rho * lpq,
            },
        ]
    }
}

/// What one pair of orders `p >= q` needs besides the seeds.
struct Pair<T> {
    p: usize,
    q: usize,
    /// `e^{i p gamma}` and `e^{i q gamma}`.
    ep: Phase<T>,
    eq: Phase<T>,
    /// The distance of `cos(beta)` from the nearer of +-1: `2 s^2` or `2 c^2`.
    u: T,
    /// The nearer end is -1 (`cos(beta) < 0`).
    flip: bool,
}

/// Accumulates the entries `E_{+-p, +-q}` and `E_{+-q, +-p}` of bands `p..=lmax` into `out`:
/// `out_{l,p} += E_{p,q} x_{l,q}`, etc., with `x = Z(gamma) input` formed on the fly.
fn accumulate_pair<T: Real>(
    lmax: usize,
    pair: &Pair<T>,
    seeds: (Ext<T, 1>, Ext<T, 1>),
    input: &[T],
    out: &mut [T],
) {
    let Pair {
        p,
        q,
        ep,
        eq,
        u,
        flip,
    } = *pair;
    // A = (-1)^(p+q) d_{p,q} has Jacobi parameters (p-q, p+q) at (+1, -1), B = (-1)^p
    // d_{p,-q} the reverse; for q = 0 they coincide and only A runs.
    let mut col_a = Column::start(seeds.0);
    let mut col_b = Column::start(seeds.1);
    let sign = if (p + q) % 2 == 0 { T::ONE } else { -T::ONE };
    // w_p w_q (A + B): 1/2 (2A) at p = q = 0, sqrt(1/2) (2A) at q = 0 < p.
    let weight = if q > 0 {
        T::ONE
    } else if p == 0 {
        T::HALF
    } else {
        T::HALF * T::SQRT_2
    };
    let at = |k: usize| input.get(k).copied().unwrap_or(T::ZERO);
    let mut degree = Degree::first(p, q);
    for l in p..=lmax {
        let a = col_a.value();
        let b = if q > 0 { col_b.value() } else { a };
        let plus = (a + b) * weight;
        let minus = a - b;
        let k = l * l + l;

        // x_{l,+-q} and the contributions E_{+-p,+-q} x_{l,+-q}.
        let (xq, xmq) = if q > 0 {
            let (u, v) = (at(k + q), at(k - q));
            (eq[0] * u - eq[1] * v, eq[1] * u + eq[0] * v)
        } else {
            (at(k), T::ZERO)
        };
        if let Some(o) = out.get_mut(k + p) {
            *o += plus * xq;
        }
        if q > 0 {
            if let Some(o) = out.get_mut(k - p) {
                *o += minus * xmq;
            }
        }
        // The transposed pair: E_{+-q,+-p} = (-1)^(p+q) E_{+-p,+-q}.
        if p != q {
            let (u, v) = (at(k + p), at(k - p));
            let (xp, xmp) = (ep[0] * u - ep[1] * v, ep[1] * u + ep[0] * v);
            if let Some(o) = out.get_mut(k + q) {
                *o += sign * plus * xp;
            }
            if q > 0 {
                if let Some(o) = out.get_mut(k - q) {
                    *o += sign * minus * xmp;
                }
            }
        }

        if l == lmax {
            break;
        }
        let [small, large] = degree.steps(u, flip, p == q);
        degree.advance();
        let (step_a, step_b) = if flip { (large, small) } else { (small, large) };
        col_a.step(step_a);
        if q > 0 {
            col_b.step(step_b);
        }
    }
}

/// The general path: `out = Z(alpha) E(beta) Z(gamma) input` for the rotation of the unit
/// quaternion `quat`; `input` and `out` are exactly `(lmax+1)^2` long. Never inlined: its
/// frame and the closed form's are then alternatives on the stack, not a sum.
#[inline(never)]
pub(super) fn rotate_any<T: Real>(lmax: usize, quat: [T; 4], input: &[T], out: &mut [T]) {
    let [w, qx, qy, qz] = quat;
    let (c, half_sum) = polar(w, qz); // cos(beta/2), e^{i (alpha+gamma)/2}
    let (s, half_diff) = polar(qy, -qx); // sin(beta/2), e^{i (alpha-gamma)/2}
    // Every entry of band l is homogeneous of degree 2l in (c, s): a modulus off by an ulp
    // would scale band energies by about 4l ulp. Normalizing makes c = 1 exact when s = 0
    // (rotations about z) and s = 1 exact when c = 0 (half turns about horizontal axes).
    let norm = (c * c + s * s).sqrt();
    let (c, s) = (c / norm, s / norm);
    let e_alpha = mul(half_sum, half_diff);
    let e_gamma = mul(half_sum, [half_diff[0], -half_diff[1]]);
    // 1 - cos(beta) = 2 s^2 and 1 + cos(beta) = 2 c^2, both to full relative accuracy.
    let flip = s > c;
    let u = if flip { c * c + c * c } else { s * s + s * s };

    for o in out.iter_mut() {
        *o = T::ZERO;
    }
    let cs = Ext::new(c).mul(Ext::new(s));
    let c2 = Ext::new(c).mul(Ext::new(c));
    let minus_s2 = Ext::new(-s).mul(Ext::new(s));
    // c^(2q) and (-1)^q s^(2q): the seeds A and B at p = q.
    let (mut diag_a, mut diag_b) = (Ext::new(T::ONE), Ext::new(T::ONE));
    let mut eq = [T::ONE, T::ZERO];
    for q in 0..=lmax {
        let (mut seed_a, mut seed_b) = (diag_a, diag_b);
        let mut ep = eq;
        for p in q..=lmax {
            let pair = Pair {
                p,
                q,
                ep,
                eq,
                u,
                flip,
            };
            accumulate_pair(lmax, &pair, (seed_a, seed_b), input, out);
            if p < lmax {
                // S_{p+1} / S_p = sqrt((2p+2)(2p+1) / ((p+1+q)(p+1-q))), times c s.
                // (Products in floating point: they exceed 32 bits at large p.)
                let r = real::<T>;
                let ratio = (r(2 * p + 2) * r(2 * p + 1)) / (r(p + 1 + q) * r(p + 1 - q));
                let factor = cs.times(ratio.sqrt());
                seed_a = seed_a.mul(factor);
                seed_b = seed_b.mul(factor);
                ep = mul(ep, e_gamma);
            }
        }
        diag_a = diag_a.mul(c2);
        diag_b = diag_b.mul(minus_s2);
        eq = mul(eq, e_gamma);
    }
    z_rotate(lmax, e_alpha, out);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extended_seeds_regrow() {
        // A column seeded far below the underflow threshold must fold back to plain
        // arithmetic when its scale has grown back.
        let seed = Ext {
            mant: [1.0f64],
            exp: -1280,
        };
        let mut col = Column::start(seed);
        assert_eq!(col.value(), 0.0);
        let double = Step {
            a_u: 0.0,
            b: 0.0,
            rho: 2.0,
        };
        for _ in 0..1380 {
            col.step(double);
        }
        assert_eq!(col.e, 0);
        assert_eq!(col.value(), libm::scalbn(1.0, 100));
    }
}
