//! The normalized Legendre recurrence that every degree-`l` result in spharm comes from.
//!
//! It works on the orthonormal functions without Condon-Shortley phase,
//! `Qn_l^m(x) = K_l^m Q_l^m(x)` with `K_l^m = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!)` and
//! `Q_l^m = (-1)^m P_l^m` (MATH.md (22)), `m >= 0`:
//!
//! ```text
//! sectoral:  Qn_0^0 = 1/sqrt(4 pi),   Qn_m^m = f_m s Qn_{m-1}^{m-1},  f_m = sqrt((2m+1)/(2m))
//! column:    Qn_l^m = a_lm x Qn_{l-1}^m - b_lm Qn_{l-2}^m,   l = m+1, m+2, ...
//!            a_lm = sqrt((4l^2 - 1)/(l^2 - m^2))
//!            b_lm = sqrt((2l+1)((l-1)^2 - m^2) / ((2l-3)(l^2 - m^2)))   (0 at l = m+1)
//! ```
//!
//! with `x = cos t` and `s = sin t`. This is the "forward column" method of geodesy
//! (Holmes & Featherstone 2002): no factorials are formed, the values stay within the band
//! norm `sqrt((2l+1)/(4 pi))`, nothing is divided by `s`, and the column recurrence is
//! stable in the forward direction. The real basis runs the same column recurrence on the
//! pair `(Y_{l,m}, Y_{l,-m})`, whose sectoral seed is `(x + i y)^m` times the same factors, so
//! it needs no trigonometry at all (see `basis::recurrence`).
//!
//! **Extended range.** The sectoral value `s^m` underflows (f64 near m ~ 1000 at mid
//! latitudes, much earlier near the poles) while the column values it seeds can grow back
//! to order one. Sectoral values are therefore carried as a mantissa and a binary exponent
//! ([`Ext`]); a column seeded by a scaled value runs on mantissas and renormalizes by
//! `2^SCALE_STEP` when they grow, until the exponent is back to zero (Fukushima 2012's
//! X-numbers; SHTOOLS uses a fixed 1e-280 scale for the same purpose). All scalings are by
//! powers of two, so they are exact.
//!
//! **Coefficients.** `a_lm`, `b_lm` and `f_m` for `l <= TABLE_LMAX` come from a table built
//! at compile time; beyond it they are computed (one division and two square roots each).

use crate::real::Real;
use crate::real::internals::Internals;

/// Degrees covered by the compile-time coefficient table: 64 on the hosts that run the lane
/// kernels ([`TILED`](crate::kernels::tile::TILED)), where its 51 KiB (both precisions) are
/// nothing and spare two square roots and a division per coefficient up to band 64; 32
/// elsewhere (microcontrollers), where flash is scarce.
pub(crate) const TABLE_LMAX: usize = if crate::kernels::tile::TILED { 64 } else { 32 };
/// Whether the polar form reads its scalars from `polar`'s table (on the same hosts).
const TABLE_POLAR: bool = crate::kernels::tile::TILED;
/// Entries of the triangular table: one per `(l, m)` with `0 <= m <= l <= TABLE_LMAX`.
pub(crate) const TABLE_LEN: usize = (TABLE_LMAX + 1) * (TABLE_LMAX + 2) / 2;

/// Square root in a const context: Newton's iteration from a bit-level first guess, run to
/// a fixed point (within one ulp of the correctly rounded root; a unit test checks the table
/// against the runtime `sqrt`).
pub(crate) const fn sqrt_const(v: f64) -> f64 {
    if v <= 0.0 {
        return 0.0;
    }
    // Halving the biased exponent gives a guess within a factor of 2.
    let mut y = f64::from_bits((v.to_bits() >> 1) + (1023u64 << 51));
    let mut i = 0;
    while i < 64 {
        let next = 0.5 * (y + v / y);
        if next == y {
            break;
        }
        y = next;
        i += 1;
    }
    y
}

/// `[a_lm, b_lm]` for `l > m`, and `[f_m, 0]` at `l == m` (f_0 = 1), in f64.
const fn coefficients_f64(l: u64, m: u64) -> [f64; 2] {
    if l == m {
        if m == 0 {
            return [1.0, 0.0];
        }
        return [sqrt_const((2 * m + 1) as f64 / (2 * m) as f64), 0.0];
    }
    let den = ((l - m) * (l + m)) as f64;
    let a = sqrt_const((4 * l * l - 1) as f64 / den);
    // (l-1)^2 - m^2 = (l-1-m)(l-1+m) vanishes at l = m + 1.
    let b = if l == m + 1 {
        0.0
    } else {
        sqrt_const(((2 * l + 1) * (l - 1 - m) * (l - 1 + m)) as f64 / ((2 * l - 3) as f64 * den))
    };
    [a, b]
}

const fn build_table_f64() -> [[f64; 2]; TABLE_LEN] {
    let mut t = [[0.0; 2]; TABLE_LEN];
    let mut l = 0;
    while l <= TABLE_LMAX {
        let mut m = 0;
        while m <= l {
            t[l * (l + 1) / 2 + m] = coefficients_f64(l as u64, m as u64);
            m += 1;
        }
        l += 1;
    }
    t
}

const fn build_table_f32() -> [[f32; 2]; TABLE_LEN] {
    let wide = build_table_f64();
    let mut t = [[0.0f32; 2]; TABLE_LEN];
    let mut i = 0;
    while i < TABLE_LEN {
        t[i] = [wide[i][0] as f32, wide[i][1] as f32];
        i += 1;
    }
    t
}

/// The f64 coefficient table, triangular index `l (l+1)/2 + m`.
pub(crate) static TABLE_F64: [[f64; 2]; TABLE_LEN] = build_table_f64();
/// The f32 coefficient table (the f64 one rounded).
pub(crate) static TABLE_F32: [[f32; 2]; TABLE_LEN] = build_table_f32();

/// The seed constant of `Internals::rsqrt_seed` in f64 (Robertson, "A brief history of
/// InvSqrt", 2012).
pub(crate) const RSQRT_MAGIC_F64: u64 = 0x5fe6_eb50_c7b5_37a9;
/// The seed constant of `Internals::rsqrt_seed` in f32 (Lomont, "Fast inverse square root",
/// 2003).
pub(crate) const RSQRT_MAGIC_F32: u32 = 0x5f37_5a86;

/// The internals of [`Real`] for one type, next to its table: `(type, bits type, exponent
/// bias, mantissa bits, smallest subnormal exponent, SCALE_STEP, POLE_X, rsqrt magic,
/// Newton steps, table, polar-form table)`.
macro_rules! impl_internals {
    ($t:ident, $bits:ty, $bias:expr, $mant_bits:expr, $min_sub:expr, $step:expr, $pole:expr,
     $magic:expr, $steps:expr, $table:path, $polar:path) => {
        impl Internals for $t {
            const SCALE_STEP: i32 = $step;
            const MAX_EXP: i32 = $t::MAX_EXP;
            const ZERO_BELOW_EXP: i32 = $min_sub - 2 * $step - 17;
            const POLE_X: Self = $pole;
            const SCALE_UP: Self = $t::from_bits((($bias + $step) as $bits) << $mant_bits);
            const SCALE_DOWN: Self = $t::from_bits((($bias - $step) as $bits) << $mant_bits);
            const RSQRT_STEPS: usize = $steps;

            #[inline(always)]
            fn rec_table() -> &'static [[Self; 2]] {
                &$table
            }

            #[inline(always)]
            fn polar_table() -> &'static [[Self; 3]] {
                &$polar
            }

            #[inline(always)]
            fn exp2i(e: i32) -> Option<Self> {
                // Biased exponents 1..=2 bias are the normal numbers.
                let biased = e + $bias;
                if (1..=2 * $bias).contains(&biased) {
                    Some($t::from_bits((biased as $bits) << $mant_bits))
                } else {
                    None
                }
            }

            #[inline(always)]
            fn rsqrt_seed(self) -> Self {
                $t::from_bits(($magic as $bits).wrapping_sub(self.to_bits() >> 1))
            }
        }
    };
}

impl_internals!(
    f64,
    u64,
    1023,
    52,
    -1074,
    256,
    0.99,
    RSQRT_MAGIC_F64,
    4,
    TABLE_F64,
    super::polar::POLAR_F64
);
impl_internals!(
    f32,
    u32,
    127,
    23,
    -149,
    32,
    0.9,
    RSQRT_MAGIC_F32,
    3,
    TABLE_F32,
    super::polar::POLAR_F32
);

// Renormalized mantissas stay within 2^(+-2 SCALE_STEP) and the recurrences grow them by
// at most 2^16 between checks: both types keep far from overflow and underflow.
#[allow(clippy::assertions_on_constants)] // the point: a build-time check
const _: () = {
    assert!(2 * f64::SCALE_STEP + 16 < f64::MAX_EXP);
    assert!(2 * f32::SCALE_STEP + 16 < f32::MAX_EXP);
    assert!(-2 * f64::SCALE_STEP - 16 > f64::MIN_EXP);
    assert!(-2 * f32::SCALE_STEP - 16 > f32::MIN_EXP);
};

/// `[a_lm, b_lm]` (or `[f_m, 0]` when `l == m`) computed at run time, for any `l >= m`.
#[inline]
fn coefficients_runtime<T: Real>(l: usize, m: usize) -> [T; 2] {
    let (l, m) = (l as u64, m as u64);
    if l == m {
        return [
            (T::from_u64(2 * m + 1) / T::from_u64(2 * m)).sqrt(),
            T::ZERO,
        ];
    }
    let inv_den = T::ONE / T::from_u64((l - m) * (l + m));
    let a = (T::from_u64(4 * l * l - 1) * inv_den).sqrt();
    if l == m + 1 {
        return [a, T::ZERO];
    }
    let num_b = T::from_u64((2 * l + 1) * (l - 1 - m) * (l - 1 + m)) / T::from_u64(2 * l - 3);
    [a, (num_b * inv_den).sqrt()]
}

/// `[a_lm, b_lm]` for `l > m >= 0`, or `[f_m, 0]` for `l == m >= 1`.
#[inline(always)]
pub(crate) fn coefficients<T: Real>(l: usize, m: usize) -> [T; 2] {
    if l <= TABLE_LMAX {
        // The index is below TABLE_LEN whenever m <= l <= TABLE_LMAX; `get` keeps the
        // function free of panics even if a caller broke that.
        if let Some(&ab) = T::rec_table().get(l * (l + 1) / 2 + m) {
            return ab;
        }
    }
    coefficients_runtime(l, m)
}

/// An extended-range value `mant * 2^exp` for one (`W = 1`) or two lanes sharing an exponent.
///
/// `exp <= 0` always, and `exp == 0` means the mantissas are the plain values: the values
/// carried stay far below `2^SCALE_STEP` (Legendre values below the band norm; the Wigner-d
/// seeds of `rotate::wigner`, which use this type too, at most 1, their step factors below
/// `sqrt(2 LMAX_LIMIT + 2)`), so [`renormalize`](Ext::renormalize) never needs to raise the
/// exponent above zero. The column recurrences rely on that to run on plain numbers once
/// `exp` is back to zero.
/// Values built by [`new`](Ext::new), [`mul`](Ext::mul) and [`times`](Ext::times) (the
/// Wigner seeds) also keep `exp` a multiple of `SCALE_STEP`, so that a column scaling up by
/// `2^SCALE_STEP` reaches zero exactly; the Legendre sectoral chain prescales by `ilogb`
/// instead and its columns shift by what is left (see [`column`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ext<T, const W: usize> {
    pub mant: [T; W],
    pub exp: i32,
}

impl<T: Real> Ext<T, 1> {
    /// A finite `v` with `|v| <= 1` as `mant 2^exp`, `exp` a multiple of `SCALE_STEP` and
    /// `|mant|` in `[1, 2^SCALE_STEP)` (zero as zero). Uses `ilogb` and `scalbn`: for the
    /// few setup values only.
    pub fn new(v: T) -> Self {
        if v == T::ZERO {
            return Ext {
                mant: [T::ZERO],
                exp: 0,
            };
        }
        let exp = v.ilogb().div_euclid(T::SCALE_STEP) * T::SCALE_STEP;
        Ext {
            mant: [v.scalbn(-exp)],
            exp,
        }
    }

    /// The product, brought back into range by one renormalization step (enough when both
    /// mantissas are within `[2^-SCALE_STEP, 2^SCALE_STEP]`).
    #[inline(always)]
    pub fn mul(self, o: Self) -> Self {
        let mut v = Ext {
            mant: [self.mant[0] * o.mant[0]],
            exp: self.exp.saturating_add(o.exp),
        };
        v.renormalize();
        v
    }

    /// Times a plain factor within `[2^-SCALE_STEP, 2^SCALE_STEP]`, renormalized by one step.
    #[inline(always)]
    pub fn times(self, f: T) -> Self {
        let mut v = Ext {
            mant: [self.mant[0] * f],
            exp: self.exp,
        };
        v.renormalize();
        v
    }
}

impl<T: Real, const W: usize> Ext<T, W> {
    /// Renormalizes a mantissa that left `[2^-STEP, 2^STEP]` (zero stays zero).
    #[inline(always)]
    pub fn renormalize(&mut self) {
        let mag = max_abs(&self.mant);
        if mag < T::SCALE_DOWN && mag != T::ZERO {
            self.scale(T::SCALE_UP);
            self.exp -= T::SCALE_STEP;
        } else if mag > T::SCALE_UP && self.exp < 0 {
            self.scale(T::SCALE_DOWN);
            self.exp += T::SCALE_STEP;
        }
    }

    /// The plain values `mant * 2^exp` (zero when they underflow).
    #[inline(always)]
    pub fn plain(&self) -> [T; W] {
        self.mant.map(|v| unscale(v, self.exp))
    }

    #[inline(always)]
    fn scale(&mut self, f: T) {
        for v in &mut self.mant {
            *v *= f;
        }
    }
}

#[inline(always)]
fn max_abs<T: Real, const W: usize>(v: &[T; W]) -> T {
    let mut m = T::ZERO;
    for &x in v {
        m = m.max(x.abs());
    }
    m
}

/// `v * 2^e`, skipping the work when the result must be zero. A product with a normal
/// `2^e` is rounded once, as `scalbn` rounds it (exact unless the result is subnormal);
/// `scalbn` itself (a call) serves the exponents beyond.
#[inline(always)]
pub(crate) fn unscale<T: Real>(v: T, e: i32) -> T {
    if e == 0 {
        v
    } else if e < T::ZERO_BELOW_EXP {
        T::ZERO
    } else if let Some(f) = T::exp2i(e) {
        v * f
    } else {
        v.scalbn(e)
    }
}

/// The binary exponent `k` to pre-scale a factor of magnitude `mag` by (`factor * 2^-k`)
/// before it is raised to high powers: `ilogb(mag)` when `mag` is so small that products of
/// it would underflow, 0 otherwise (zero included).
#[inline(always)]
pub(crate) fn prescale_exponent<T: Real>(mag: T) -> i32 {
    if mag != T::ZERO && mag < T::SCALE_DOWN {
        mag.ilogb()
    } else {
        0
    }
}

/// Runs the column recurrence for order `m` from `l = m` to `lmax`, seeded by the sectoral
/// value `seed` (all `W` lanes share the coefficients), calling `emit(l, value)` for every `l`
/// in `m..=lmax` with the extended-range value (`exp == 0`, a constant, in the common case
/// of an unscaled seed; [`Ext::plain`] gives the plain numbers).
///
/// `#[inline(always)]`: a caller with a constant `lmax` gets a fully unrolled column with
/// constant coefficients; a runtime caller gets one compact loop.
///
/// `u = 1 - |x|`, supplied accurately by the caller (as `s^2 / (1 + |x|)`), selects the
/// polar form [`column_polar`] when `|x| > POLE_X`.
#[inline(always)]
pub(crate) fn column<T: Real, const W: usize>(
    lmax: usize,
    m: usize,
    x: T,
    u: T,
    seed: Ext<T, W>,
    emit: impl FnMut(usize, Ext<T, W>),
) {
    if x.abs() > T::POLE_X {
        column_polar::<T, W, TABLE_POLAR>(lmax, m, x, u, seed, emit);
    } else {
        column_standard(lmax, m, x, seed, emit);
    }
}

/// The column recurrence in its standard form `p_l = a_lm x p_{l-1} - b_lm p_{l-2}`.
#[inline(always)]
fn column_standard<T: Real, const W: usize>(
    lmax: usize,
    m: usize,
    x: T,
    seed: Ext<T, W>,
    mut emit: impl FnMut(usize, Ext<T, W>),
) {
    let mut p1 = seed.mant;
    let mut p2 = [T::ZERO; W];
    if seed.exp == 0 {
        emit(m, Ext { mant: p1, exp: 0 });
        for_each_coefficient(m, lmax, |l, [a, b]: [T; 2]| {
            column_step(a * x, b, &mut p1, &mut p2);
            emit(l, Ext { mant: p1, exp: 0 });
        });
    } else {
        let mut e = seed.exp;
        emit(m, Ext { mant: p1, exp: e });
        for_each_coefficient(m, lmax, |l, [a, b]: [T; 2]| {
            column_step(a * x, b, &mut p1, &mut p2);
            // Each step grows the mantissas by at most a_lm + b_lm < 2^8, so checking the
            // newest value against 2^STEP keeps both far from overflow.
            if e < 0 && max_abs(&p1) > T::SCALE_UP {
                let shift = T::SCALE_STEP.min(-e);
                let f = T::ONE.scalbn(-shift);
                for i in 0..W {
                    p1[i] *= f;
                    p2[i] *= f;
                }
                e += shift;
            }
            emit(l, Ext { mant: p1, exp: e });
        });
    }
}

/// One step `p_l = a_lm x p_{l-1} - b_lm p_{l-2}` on every lane, given `ax = a_lm x`:
/// `(p1, p2)` becomes `(p_l, p_{l-1})`.
#[inline(always)]
fn column_step<T: Real, const W: usize>(ax: T, b: T, p1: &mut [T; W], p2: &mut [T; W]) {
    for i in 0..W {
        let p = ax * p1[i] - b * p2[i];
        p2[i] = p1[i];
        p1[i] = p;
    }
}

/// The column recurrence near a pole, in difference form.
///
/// Near `|x| = 1` the standard form loses accuracy like `l^2` ulp: there its two solutions
/// nearly coincide (at `x = 1` the characteristic roots are 1 and `1 - (2m+1)/l`), so a
/// rounding error made at step `j` is amplified about `j / (2m+1)` times. Writing the column
/// as `p_l = S_l g_l`, with `S_l` its value at `x = 1` up to a constant
/// (`S_l / S_{l-1} = sqrt((2l+1)(l+m) / ((2l-1)(l-m)))`), gives the rational recurrence
/// `g_l = alpha z g_{l-1} - beta g_{l-2}`, `alpha = (2l-1)/(l+m)`, `beta = (l-1-m)/(l+m)`,
/// with `alpha - beta = 1`. In the differences `d_l = g_l - g_{l-1}` it reads
///
/// ```text
/// d_l = beta d_{l-1} - alpha u g_{l-1},   g_l = g_{l-1} + d_l,   u = 1 - |x|
/// ```
///
/// where the large, nearly cancelling terms are gone: errors grow like `l` ulp again.
/// `S_l` and `(g, d)` are renormalized by powers of two into the shared exponent. For
/// `x < 0` the column runs at `|x|` and band `l` takes the parity sign `(-1)^(l-m)`.
///
/// `alpha`, `beta` and `S_l` (a division and a square root per step, in a chain through
/// `S`) are read from `polar`'s table up to its band limit on the hosts that run the lane
/// kernels (elsewhere the table stays out of flash), its `S_l` times the power of two the
/// renormalizations have applied (the same bits: see `polar`).
#[inline(always)]
fn column_polar<T: Real, const W: usize, const TABLE: bool>(
    lmax: usize,
    m: usize,
    x: T,
    u: T,
    seed: Ext<T, W>,
    mut emit: impl FnMut(usize, Ext<T, W>),
) {
    let flip = x < T::ZERO;
    let mut g = seed.mant;
    let mut d = [T::ZERO; W];
    let mut e = seed.exp;
    let mut s = T::ONE;
    // The power of two applied to `s` so far, for the table's unscaled entries.
    let mut s_scale = T::ONE;
    let table = T::polar_table();
    emit(m, seed);
    for l in m + 1..=lmax {
        let (l64, m64) = (l as u64, m as u64);
        let (alpha, beta) = match table.get(l * (l + 1) / 2 + m) {
            Some(&[alpha, beta, s_table]) if TABLE && l <= super::polar::POLAR_LMAX => {
                s = s_table * s_scale;
                (alpha, beta)
            }
            _ => {
                let inv = T::ONE / T::from_u64(l64 + m64);
                s *= (T::from_u64((2 * l64 + 1) * (l64 + m64))
                    / T::from_u64((2 * l64 - 1) * (l64 - m64)))
                .sqrt();
                (
                    T::from_u64(2 * l64 - 1) * inv,
                    T::from_u64(l64 - 1 - m64) * inv,
                )
            }
        };
        let alpha_u = alpha * u;
        for i in 0..W {
            d[i] = beta * d[i] - alpha_u * g[i];
            g[i] += d[i];
        }
        if s > T::SCALE_UP {
            s *= T::SCALE_DOWN;
            s_scale *= T::SCALE_DOWN;
            e += T::SCALE_STEP;
        }
        let mag = max_abs(&g).max(max_abs(&d));
        if mag > T::SCALE_UP {
            for i in 0..W {
                g[i] *= T::SCALE_DOWN;
                d[i] *= T::SCALE_DOWN;
            }
            e += T::SCALE_STEP;
        } else if mag < T::SCALE_DOWN && mag != T::ZERO {
            for i in 0..W {
                g[i] *= T::SCALE_UP;
                d[i] *= T::SCALE_UP;
            }
            e -= T::SCALE_STEP;
        }
        let sign = if flip && (l - m) % 2 == 1 { -s } else { s };
        emit(
            l,
            Ext {
                mant: g.map(|v| sign * v),
                exp: e,
            },
        );
    }
}

/// Calls `step(l, [a_lm, b_lm])` for `l = m+1..=lmax`: table entries first, then computed
/// ones, as two loops so that neither branches on `l`.
#[inline(always)]
fn for_each_coefficient<T: Real>(m: usize, lmax: usize, mut step: impl FnMut(usize, [T; 2])) {
    let table_end = lmax.min(TABLE_LMAX);
    for l in m + 1..=table_end {
        step(l, coefficients(l, m));
    }
    for l in (m + 1).max(TABLE_LMAX + 1)..=lmax {
        step(l, coefficients_runtime(l, m));
    }
}

/// The sectoral chain `Qn_m^m(s)` for one lane, up to order `mu`, in extended range:
/// `Qn_0^0 = 1/sqrt(4 pi)`, `Qn_m^m = f_m s Qn_{m-1}^{m-1}`.
#[inline]
pub(crate) fn sectoral<T: Real>(mu: usize, s: T) -> Ext<T, 1> {
    let k = prescale_exponent(s);
    let s = if k == 0 { s } else { s.scalbn(-k) };
    let mut v = Ext {
        mant: [T::Y00],
        exp: 0,
    };
    for m in 1..=mu {
        let [f, _] = coefficients::<T>(m, m);
        v.mant[0] *= f * s;
        v.exp += k;
        v.renormalize();
    }
    v
}

/// `Qn_l^mu(x)` for one `(l, mu)`, `0 <= mu <= l`, in extended range, with
/// `s = sqrt(1 - x^2)` given by the caller (who knows it more accurately than `x` does near
/// the poles).
pub(crate) fn qn<T: Real>(l: usize, mu: usize, x: T, s: T) -> Ext<T, 1> {
    let mut last = Ext {
        mant: [T::ZERO],
        exp: 0,
    };
    let u = s * s / (T::ONE + x.abs());
    column(l, mu, x, u, sectoral(mu, s), |_, v| last = v);
    last
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `unscale` multiplies by `2^e` where that power is normal: the same bits as `scalbn`,
    /// subnormal results included, for mantissas across the renormalized range.
    fn unscale_is_scalbn<T: Real>() {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        for i in 0..4000u32 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let frac = T::from_f64(1.0 + (s >> 11) as f64 / (1u64 << 53) as f64);
            let sign = if i % 2 == 0 { T::ONE } else { -T::ONE };
            let v = sign * frac.scalbn((i % 97) as i32 - 2 * T::SCALE_STEP);
            for e in T::ZERO_BELOW_EXP..T::MAX_EXP {
                let (got, want) = (unscale(v, e), v.scalbn(e));
                if want.is_finite() {
                    assert_eq!(got.to_f64().to_bits(), want.to_f64().to_bits(), "{e}");
                }
            }
        }
    }

    /// The polar column reading the table against the one computing every step, bit for
    /// bit (mantissas and exponents), across the table's band limit and the f32
    /// renormalizations of `S_l` (from band 33).
    fn polar_table_column_is_the_computed_one<T: Real>() {
        let lmax = super::super::polar::POLAR_LMAX + 8;
        for x in [0.9001, 0.93, 0.97, 0.995, 0.99999, -0.95, -0.9999] {
            let x = T::from_f64(x);
            let s2 = T::ONE - x * x;
            let u = s2 / (T::ONE + x.abs());
            for m in 0..=lmax {
                let seed = Ext {
                    mant: [T::from_f64(0.75), T::from_f64(-0.5)],
                    exp: -T::SCALE_STEP * (m as i32 / 8),
                };
                let mut a = [(0, [0u64; 2]); 80];
                let mut b = a;
                let fill = |out: &mut [(i32, [u64; 2]); 80], l: usize, v: Ext<T, 2>| {
                    out[l] = (v.exp, v.mant.map(|t| t.to_f64().to_bits()));
                };
                column_polar::<T, 2, true>(lmax, m, x, u, seed, |l, v| fill(&mut a, l, v));
                column_polar::<T, 2, false>(lmax, m, x, u, seed, |l, v| fill(&mut b, l, v));
                assert_eq!(a, b, "m {m} x {}", x.to_f64());
            }
        }
    }

    #[test]
    fn polar_column_reads_the_table_bit_for_bit() {
        polar_table_column_is_the_computed_one::<f32>();
        polar_table_column_is_the_computed_one::<f64>();
    }

    #[test]
    fn unscale_equals_scalbn() {
        unscale_is_scalbn::<f32>();
        unscale_is_scalbn::<f64>();
    }

    #[test]
    fn const_sqrt_is_within_one_ulp() {
        for i in 1..2000u64 {
            let v = i as f64 / 7.0;
            let (c, r) = (sqrt_const(v), libm::sqrt(v));
            assert!((c - r).abs() <= f64::EPSILON * r, "{v}: {c} vs {r}");
        }
    }

    #[test]
    fn table_matches_runtime_coefficients() {
        for l in 0..=TABLE_LMAX {
            for m in 0..=l {
                if l == 0 {
                    continue;
                }
                let t = TABLE_F64[l * (l + 1) / 2 + m];
                let r = coefficients_runtime::<f64>(l, m);
                for i in 0..2 {
                    assert!((t[i] - r[i]).abs() <= 4.0 * f64::EPSILON * r[i], "{l} {m}");
                }
            }
        }
    }

    #[test]
    fn first_column_step_is_sqrt_2m_plus_3() {
        for m in 0..40usize {
            let [a, b] = coefficients::<f64>(m + 1, m);
            assert!((a - libm::sqrt((2 * m + 3) as f64)).abs() < 1e-14 * a);
            assert_eq!(b, 0.0);
        }
    }

    #[test]
    fn legendre_p2_from_recurrence() {
        // Qn_2^0 = sqrt(5/(4 pi)) (3x^2 - 1)/2
        let x = 0.3f64;
        let want = libm::sqrt(5.0 / (4.0 * core::f64::consts::PI)) * (3.0 * x * x - 1.0) / 2.0;
        let got = qn(2, 0, x, libm::sqrt(1.0 - x * x)).plain()[0];
        assert!((got - want).abs() < 1e-15);
    }

    #[test]
    fn extended_range_sectoral_does_not_underflow() {
        // Qn_1000^1000 at s = 0.5 is about 2^-1000: below f64's normal range as a plain
        // value, but carried exactly as a mantissa and an exponent.
        let v = sectoral::<f64>(1000, 0.5);
        let got = libm::log2(v.mant[0]) + v.exp as f64;
        // log2 Qn_m^m(s) = log2(1/sqrt(4 pi)) + sum_j log2(sqrt((2j+1)/(2j))) + m log2(s)
        let mut want = libm::log2(1.0 / libm::sqrt(4.0 * core::f64::consts::PI)) - 1000.0;
        for j in 1..=1000 {
            want += 0.5 * libm::log2((2 * j + 1) as f64 / (2 * j) as f64);
        }
        assert!(v.exp < -512, "{v:?}");
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
}
