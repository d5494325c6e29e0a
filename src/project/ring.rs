//! The Legendre half of a projection by rings: pairs of rings of constant polar angle at
//! `z` and `-z` (image rows `j` and `H - 1 - j`, Gauss-Legendre nodes `+-z`), each ring
//! reduced to its Fourier sums `(C_m, S_m) = sum_i f_i (cos m p_i, sin m p_i)`.
//!
//! `Y_{l,+-m}(t, p) = Nbar_l^m(z) (cos m p, sin m p)` (`Nbar` the real basis at `p = 0`,
//! MATH.md (25)) and `Nbar_l^m(-z) = (-1)^(l+m) Nbar_l^m(z)`, so the pair adds
//!
//! ```text
//! f_{l,+m} += w Nbar_l^m(z) (C_m(z) +- C_m(-z)),   f_{l,-m} += w Nbar_l^m(z) (S_m(z) +- S_m(-z))
//! ```
//!
//! with `+` for `l + m` even: one Legendre column per order serves both rings. The column
//! is `legendre::recurrence`'s, seeded by the sectoral values
//! `Nbar_m^m = f_m s Nbar_{m-1}^{m-1}` (`f_m = sqrt((2m+1)/(2m))`, times `sqrt 2` at `m = 1`
//! for the real basis), carried in extended range so that rings near the poles stay finite
//! at any band limit.

use super::sink::Sink;
use crate::legendre::recurrence::{Ext, coefficients, column, prescale_exponent};
use crate::real::Real;

/// A ring pair at `+-z` (`z >= 0`) with its weight, and its sectoral value of order `m`.
#[derive(Clone, Copy)]
pub(crate) struct Ring {
    z: f64,
    /// `1 - z`, accurately (for the polar form of the column).
    u: f64,
    pub weight: f64,
    /// `sin t`, pre-scaled by `2^-k` when its powers would underflow.
    ps: f64,
    k: i32,
    m: usize,
    seed: Ext<f64, 1>,
}

impl Ring {
    /// The ring pair at `+-z` with `s = sqrt(1 - z^2)`, at order 0.
    pub(crate) fn new(z: f64, s: f64, weight: f64) -> Self {
        let k = prescale_exponent(s);
        Ring {
            z,
            u: s * s / (1.0 + z),
            weight,
            ps: if k == 0 { s } else { s.scalbn(-k) },
            k,
            m: 0,
            seed: Ext {
                mant: [f64::Y00],
                exp: 0,
            },
        }
    }

    /// Moves the sectoral value on to order `m` (no-op when already there or past).
    #[inline]
    pub(crate) fn advance_to(&mut self, m: usize) {
        while self.m < m {
            self.m += 1;
            let [f, _] = coefficients::<f64>(self.m, self.m);
            let f = if self.m == 1 {
                f * core::f64::consts::SQRT_2
            } else {
                f
            };
            self.seed.mant[0] *= f * self.ps;
            self.seed.exp += self.k;
            self.seed.renormalize();
        }
    }

    /// Calls `emit(l, Nbar_l^m(z))` for `l = m..=lmax` (`z >= 0`, the ring's own).
    #[inline(always)]
    pub(crate) fn column(&mut self, lmax: usize, m: usize, mut emit: impl FnMut(usize, f64)) {
        self.advance_to(m);
        column(lmax, m, self.z, self.u, self.seed, |l, v| {
            emit(l, v.plain()[0])
        });
    }

    /// Adds the pair's share for order `m` (the ring's current order) to the outputs of
    /// channels `c0..c0 + C`: `even[c]`, `odd[c]` are the `(cos, sin)` sums of the two rings
    /// added and subtracted. Calls the sink in the canonical order (`l`, `+m`, `-m`, channel).
    #[inline(always)]
    pub(super) fn add<const C: usize>(
        &mut self,
        lmax: usize,
        m: usize,
        even: &[[f64; 2]; C],
        odd: &[[f64; 2]; C],
        c0: usize,
        sink: &mut impl Sink,
    ) {
        self.advance_to(m);
        let n = (lmax + 1) * (lmax + 1);
        let w = self.weight;
        column(lmax, m, self.z, self.u, self.seed, |l, v| {
            let p = w * v.plain()[0];
            let h = if (l + m) % 2 == 0 { even } else { odd };
            let k = l * l + l;
            for (c, hc) in h.iter().enumerate() {
                sink.add((c0 + c) * n + k + m, p * hc[0]);
            }
            if m > 0 {
                for (c, hc) in h.iter().enumerate() {
                    sink.add((c0 + c) * n + k - m, p * hc[1]);
                }
            }
        });
    }
}
