//! The product of two SH functions, projected back onto a band limit (the triple product,
//! "SH multiplication", as DirectX's `XMSHMultiply`), for any band limits.
//!
//! ## What is computed
//! For `f = sum_i a_i Y_i` (bands `0..=La`) and `g = sum_j b_j Y_j` (bands `0..=Lb`) in
//! spharm's real basis (ACN order, orthonormal, no Condon-Shortley phase), the coefficients
//! of the pointwise product `f g` on bands `0..=Lc`:
//!
//! ```text
//! c_k = integral over the sphere of f g Y_k = sum_{i,j} a_i b_j G(i, j, k),
//! G(i, j, k) = integral Y_i Y_j Y_k        (the real Gaunt coefficients)
//! ```
//!
//! `f g` has bands `0..=La+Lb`, so with `Lc >= La + Lb` the result is the exact product;
//! with a smaller `Lc` it is the best approximation on those bands (the orthogonal
//! projection, not a product of truncated inputs). Bands above `La + Lb` are exactly zero.
//! The product is commutative; multiplying by the constant function `v` (`b_0 = v sqrt(4 pi)`,
//! [`Coeffs::ambient`]) scales by `v`.
//!
//! ## Algorithm: exact quadrature, separated
//! With `z = cos t`, each real basis function separates as `Y_{l,m} = Pbar_l^|m|(z) t_m(p)`,
//! `t_m = cos(m p)`, `1`, `sin(|m| p)` for `m > 0`, `0`, `< 0` (`Pbar` the normalized
//! associated Legendre function with the `sqrt 2` of the real basis). So:
//! 1. **in `p`, exactly, by Fourier convolution**: at a fixed `z`, `f` is the trigonometric
//!    polynomial `sum_m F_m(z) t_m(p)` with `F_{+-m}(z) = sum_l a_{l,+-m} Pbar_l^m(z)`;
//!    the product of two such is their convolution in complex form (`O(Lc min(La, Lb))`),
//!    and the integral against `t_m` picks its order-`m` term;
//! 2. **in `z`, exactly, by Gauss-Legendre**: for every triple the `z` integrand
//!    `Pbar_l1^m1 Pbar_l2^m2 Pbar_l3^m3` is a polynomial of degree `l1 + l2 + l3` (the orders
//!    that survive the `p` integral have `|m1| + |m2| + |m3|` even), so the
//!    `n = (La + Lb + Lc)/2 + 1`-point rule integrates it exactly. The
//!    nodes come in pairs `+-z`; parity (`Pbar_l^m(-z) = (-1)^(l+m) Pbar_l^m(z)`) gives both
//!    from one Legendre column.
//!
//! The Legendre values come from the normalized forward column recurrence of
//! `legendre::recurrence` (no factorials, values within the band norm, coefficients from its
//! compile-time table for `l <= 32`), generated on the fly three times per node pair
//! (synthesis of `f`, of `g`, projection onto the output), so nothing of size `(L+1)^2` is
//! stored. The Gaunt coefficients themselves are never formed.
//!
//! **Cost**, with `n ~ (La + Lb + Lc)/2` nodes in `n/2` pairs: per pair, three Legendre
//! sweeps of `(L+1)^2/2` steps each and the convolution, `(Lc+1)(2 min(La, Lb)+1)`
//! complex multiply-adds at each node; about `35 L^3` flops for `La = Lb = Lc = L` (the
//! convolution two thirds of it), plus `O(n^2)` for the nodes (Newton's method in f64).
//! That is `O(L^3)`, against `O(L^5)` for the sparse Gaunt sum. Measured times: see
//! [`multiply`].
//!
//! **Stack**: the Fourier coefficients of both inputs at the two nodes of a pair,
//! `4 (La + Lb + 2)` values; the runtime form keeps them in fixed arrays sized for
//! [`LMAX_LIMIT`] (`4 * 66` values: 2112 bytes in f64, 1056 in f32) plus a fixed
//! set of scalars, and no allocation. The const-generic form uses the same arrays up to band
//! 32 and, above it, arrays of `2 (NA + NB)` values (twice the size of the inputs).
//!
//! **l <= 2** ([`multiply_l2`]): 9 x 9 -> 9 in closed form, the 52 non-zero Gaunt
//! coefficients `G(i, j, k)`, `i <= j`, unrolled (as `XMSHMultiply9`, in spharm's sign
//! convention), about 200 flops.
//!
//! [`multiply_matrix`] builds the matrix of "multiply by a fixed `g`" on a band limit.
//!
//! **Accuracy** (`tests/product.rs`, errors relative to `|a| |b|`, the product of the
//! coefficient norms): against the exact products of `tests/data/product.txt` (real Gaunt
//! coefficients from Racah's 3j formula in exact arithmetic, l <= 8), f64 `2.0e-16` and f32
//! `9.5e-8` at most; against projection of the pointwise product by an independent
//! quadrature (l <= 16), f64 `3.9e-16`, f32 `8.2e-8`. The tests hold f64 to `1e-15`
//! (`2e-15` for the quadrature) and f32 to `5e-7`.

use crate::coeffs::Coeffs;
use crate::error::{Error, prefix, prefix_mut};
use crate::index::Order;
use crate::index::checked_count;
use crate::legendre::recurrence::coefficients;
use crate::real::Real;

/// The largest input band limit (`La`, `Lb`) the runtime-`lmax` [`multiply`] accepts: 32.
///
/// It bounds the fixed scratch arrays on the stack (see the module docs); the output band
/// limit is bounded only by [`LMAX_LIMIT`](crate::LMAX_LIMIT) (bands above `La + Lb` are
/// zero). The const-generic [`multiply_const`] has no limit.
pub const LMAX_LIMIT: usize = 32;

/// A complex number `[re, im]`.
type Cplx<T> = [T; 2];

/// Scratch complex values per input: `L + 1` Fourier orders at each node of a pair.
const SCRATCH: usize = 2 * (LMAX_LIMIT + 1);

/// Node pairs of [`matrix_by_nodes`]'s rule at most: `((2 L + L) / 2 + 1) / 2` rounded up.
const NODES_MAX: usize = (3 * LMAX_LIMIT / 2 + 1).div_ceil(2);

/// Calls `emit(l, Pbar_l^m(x))` for `l = m..=lmax`, from the sectoral `Pbar_m^m(x) = seed`,
/// by the normalized column recurrence `Pbar_l = a_lm x Pbar_{l-1} - b_lm Pbar_{l-2}`.
#[inline(always)]
fn column<T: Real>(m: usize, lmax: usize, x: T, seed: T, mut emit: impl FnMut(usize, T)) {
    let (mut p2, mut p1) = (T::ZERO, seed);
    emit(m, seed);
    for l in m + 1..=lmax {
        let [a, b] = coefficients::<T>(l, m);
        let p = a * x * p1 - b * p2;
        emit(l, p);
        p2 = p1;
        p1 = p;
    }
}

/// The sectoral values `Pbar_m^m(x)` (with the real basis' `sqrt 2` for `m >= 1`) in turn:
/// `Y00`, then `f_m s` times the previous one (`f_m = sqrt((2m+1)/(2m))`, `s = sin t`).
struct Sectoral<T> {
    value: T,
    s: T,
}

impl<T: Real> Sectoral<T> {
    fn new(s: T) -> Self {
        Sectoral { value: T::Y00, s }
    }

    /// `Pbar_m^m`, for `m = 0, 1, 2, ...` on successive calls.
    #[inline(always)]
    fn next(&mut self, m: usize) -> T {
        if m > 0 {
            let [f, _] = coefficients::<T>(m, m);
            let scale = if m == 1 { T::SQRT_2 } else { T::ONE };
            self.value = self.value * f * self.s * scale;
        }
        self.value
    }
}

/// The Fourier coefficients in `p` of `f = sum_k a(k) Y_k` (bands `0..=lmax`) at the nodes `+x` and `-x`: `plus[m] = [C_m, S_m]` with
/// `f(+x, p) = C_0 + sum_{m>0} C_m cos(m p) + S_m sin(m p)`, except `plus[0] = [2 C_0, 0]`
/// (the scaling the convolution wants); `minus` likewise at `-x`.
fn synthesize<T: Real>(
    lmax: usize,
    a: impl Fn(usize) -> T,
    x: T,
    s: T,
    plus: &mut [Cplx<T>],
    minus: &mut [Cplx<T>],
) {
    let two = T::ONE + T::ONE;
    let mut sec = Sectoral::new(s);
    for (m, (p, q)) in plus
        .iter_mut()
        .zip(minus.iter_mut())
        .enumerate()
        .take(lmax + 1)
    {
        let seed = sec.next(m);
        // Even and odd (l + m) parts of the cosine and sine sums.
        let mut even = [T::ZERO; 2];
        let mut odd = [T::ZERO; 2];
        column(m, lmax, x, seed, |l, v| {
            let k = l * l + l;
            let c = a(k + m);
            let sn = if m == 0 { T::ZERO } else { a(k - m) };
            let acc = if (l + m) % 2 == 0 {
                &mut even
            } else {
                &mut odd
            };
            acc[0] += c * v;
            acc[1] += sn * v;
        });
        *p = [even[0] + odd[0], even[1] + odd[1]];
        *q = [even[0] - odd[0], even[1] - odd[1]];
        if m == 0 {
            p[0] *= two;
            q[0] *= two;
        }
    }
}

/// `conj(h_m)` times 4 for the product `h = f g` of two trigonometric polynomials given by
/// [`synthesize`] (`y`, `w`; `y_{-j} = conj(y_j)` implied): the complex convolution
/// `sum_j y_j w_{m-j}` over `j` in `-Ly..=Ly` with `|m - j| <= Lw`.
#[inline(always)]
fn convolve_order<T: Real>(m: usize, y: &[Cplx<T>], w: &[Cplx<T>]) -> Cplx<T> {
    let (mut re, mut im) = (T::ZERO, T::ZERO);
    // j = -t < 0: conj(y_t) w_{m+t}.
    for (p, q) in y.iter().skip(1).zip(w.iter().skip(m + 1)) {
        re += p[0] * q[0] + p[1] * q[1];
        im += p[0] * q[1] - p[1] * q[0];
    }
    // 0 <= j <= m: y_j w_{m-j}.
    let lo = m.saturating_sub(w.len().saturating_sub(1));
    let hi = m.min(y.len().saturating_sub(1));
    if lo <= hi {
        let ys = y.get(lo..=hi).unwrap_or(&[]);
        let ws = w.get(m - hi..=m - lo).unwrap_or(&[]);
        for (p, q) in ys.iter().zip(ws.iter().rev()) {
            re += p[0] * q[0] - p[1] * q[1];
            im += p[0] * q[1] + p[1] * q[0];
        }
    }
    // j > m: y_j conj(w_{j-m}).
    for (p, q) in y.iter().skip(m + 1).zip(w.iter().skip(1)) {
        re += p[0] * q[0] + p[1] * q[1];
        im += p[1] * q[0] - p[0] * q[1];
    }
    [re, im]
}

/// The general kernel: `out` (exactly `(lc+1)^2` long) = bands `0..=lc` of `f g`, with
/// the coefficients `a(k)`, `b(k)` of bands `0..=la`, `0..=lb` and scratch `(sa, sb)` of at least
/// `2 (la+1)` and `2 (lb+1)` values.
fn kernel<T: Real>(
    la: usize,
    a: impl Fn(usize) -> T + Copy,
    lb: usize,
    b: impl Fn(usize) -> T + Copy,
    lc: usize,
    out: &mut [T],
    (sa, sb): (&mut [Cplx<T>], &mut [Cplx<T>]),
) {
    for o in out.iter_mut() {
        *o = T::ZERO;
    }
    let lp = lc.min(la + lb);
    let (ap, rest) = sa.split_at_mut((la + 1).min(sa.len()));
    let am = rest.get_mut(..la + 1).unwrap_or(&mut []);
    let (bp, rest) = sb.split_at_mut((lb + 1).min(sb.len()));
    let bm = rest.get_mut(..lb + 1).unwrap_or(&mut []);
    // Convolve over the input with fewer orders.
    let swap = la > lb;
    let n = (la + lb + lp) / 2 + 1;
    for i in 0..n.div_ceil(2) {
        // The non-negative half of the rule (descending); i < n, so always a node.
        let Some((x, w)) = crate::quadrature::gauss_legendre(n, i) else {
            continue;
        };
        // The middle node of an odd rule (x = 0) counts once: half its weight at "each" of
        // +-x. The 2 pi of the p integral and the 1/4 of the scaled Fourier coefficients
        // (see `synthesize`) go into the weight.
        let w = if 2 * i + 1 == n { 0.5 * w } else { w };
        let w = T::from_f64(w * core::f64::consts::FRAC_PI_2);
        let s = T::from_f64(libm::sqrt((1.0 - x) * (1.0 + x)));
        let x = T::from_f64(x);
        synthesize(la, a, x, s, ap, am);
        synthesize(lb, b, x, s, bp, bm);
        let mut sec = Sectoral::new(s);
        for m in 0..=lp {
            let seed = sec.next(m);
            let (hp, hm) = if swap {
                (convolve_order(m, bp, ap), convolve_order(m, bm, am))
            } else {
                (convolve_order(m, ap, bp), convolve_order(m, am, bm))
            };
            let even = [w * (hp[0] + hm[0]), w * (hp[1] + hm[1])];
            let odd = [w * (hp[0] - hm[0]), w * (hp[1] - hm[1])];
            column(m, lp, x, seed, |l, v| {
                let k = l * l + l;
                let h = if (l + m) % 2 == 0 { &even } else { &odd };
                if let Some(o) = out.get_mut(k + m) {
                    *o += v * h[0];
                }
                if m > 0 {
                    if let Some(o) = out.get_mut(k - m) {
                        *o += v * h[1];
                    }
                }
            });
        }
    }
}

// The distinct non-zero real Gaunt coefficients of bands 0..=2 (closed forms from the
// exact values in tests/data/generate_product.py; a unit test checks them).
/// `1/sqrt(20 pi)`.
const G1: f64 = 0.126_156_626_101_008_00;
/// `sqrt(3/(20 pi))`.
const G2: f64 = 0.218_509_686_118_415_81;
/// `1/sqrt(5 pi)`.
const G3: f64 = 0.252_313_252_202_016_00;
/// `sqrt(5)/(7 sqrt(pi))`.
const G4: f64 = 0.180_223_751_572_868_57;
/// `sqrt(15)/(14 sqrt(pi))`.
const G5: f64 = 0.156_078_347_227_439_87;
/// `sqrt(5)/(14 sqrt(pi))`.
const G6: f64 = 0.090_111_875_786_434_287;

/// The product of two functions of bands `0..=2` projected onto bands `0..=2`, in closed
/// form: `c_k = sum_{i,j} G(i, j, k) a_i b_j` with the 52 non-zero coefficients
/// `G(i, j, k)`, `i <= j` (seven distinct values, all `integral Y_i Y_j Y_k` of spharm's
/// real basis), unrolled. The sparse pattern of DirectX's `XMSHMultiply9`, in spharm's sign
/// convention (no Condon-Shortley phase): about 200 flops (5 ns on x86-64), no branch, no
/// check (NaN in, NaN out; a product beyond the type's range is infinite, and NaN where two
/// infinities cancel, as plain IEEE arithmetic gives: [`multiply`] returns
/// [`Error::Overflow`] instead).
///
/// Equal to [`multiply_const`] (and so to [`multiply`]) with nine coefficients each, to a
/// few ulp (`tests/product.rs`).
///
/// ```
/// // Y_{1,1} Y_{1,-1} = 3/(4 pi) x y, which is Y_{2,-2} times sqrt(3/(20 pi)).
/// let (mut x, mut y) = ([0.0f32; 9], [0.0f32; 9]);
/// x[3] = 1.0;
/// y[1] = 1.0;
/// let xy = spharm::product::multiply_l2(&x, &y);
/// assert!((xy[4] - 0.218_509_69).abs() < 1e-7);
/// ```
#[must_use]
#[inline]
pub fn multiply_l2<T: Real>(a: &[T; 9], b: &[T; 9]) -> [T; 9] {
    let y00 = T::Y00;
    let [g1, g2, g3, g4, g5, g6] = [G1, G2, G3, G4, G5, G6].map(T::from_f64);
    // a_i b_j + a_j b_i, and a_i b_i.
    let p = |i: usize, j: usize| a[i] * b[j] + a[j] * b[i];
    let q = |i: usize| a[i] * b[i];
    [
        y00 * (q(0) + q(1) + q(2) + q(3) + q(4) + q(5) + q(6) + q(7) + q(8)),
        y00 * p(0, 1) - g1 * p(1, 6) - g2 * p(1, 8) + g2 * (p(2, 5) + p(3, 4)),
        y00 * p(0, 2) + g2 * (p(1, 5) + p(3, 7)) + g3 * p(2, 6),
        y00 * p(0, 3) + g2 * (p(1, 4) + p(2, 7) + p(3, 8)) - g1 * p(3, 6),
        y00 * p(0, 4) + g2 * p(1, 3) - g4 * p(4, 6) + g5 * p(5, 7),
        y00 * p(0, 5) + g2 * p(1, 2) + g5 * (p(4, 7) - p(5, 8)) + g6 * p(5, 6),
        y00 * p(0, 6) - g1 * (q(1) + q(3))
            + g3 * q(2)
            + g4 * (q(6) - q(4) - q(8))
            + g6 * (q(5) + q(7)),
        y00 * p(0, 7) + g2 * p(2, 3) + g5 * (p(4, 5) + p(7, 8)) + g6 * p(6, 7),
        y00 * p(0, 8) + g2 * (q(3) - q(1)) + g5 * (q(7) - q(5)) - g4 * p(6, 8),
    ]
}

/// [`kernel`] on two slices, with stack scratch of `SA` and `SB` complex values (at least
/// `2 (la+1)` and `2 (lb+1)`).
#[inline(always)]
fn kernel_scratch<T: Real, const SA: usize, const SB: usize>(
    la: usize,
    a: &[T],
    lb: usize,
    b: &[T],
    lc: usize,
    out: &mut [T],
) {
    let mut sa = [[T::ZERO; 2]; SA];
    let mut sb = [[T::ZERO; 2]; SB];
    kernel(
        la,
        slice_coeffs(a),
        lb,
        slice_coeffs(b),
        lc,
        out,
        (&mut sa, &mut sb),
    );
}

/// [`kernel`] with the fixed scratch arrays of the runtime form (`la, lb <= 32`).
#[inline(never)]
fn kernel_fixed<T: Real>(la: usize, a: &[T], lb: usize, b: &[T], lc: usize, out: &mut [T]) {
    kernel_scratch::<T, SCRATCH, SCRATCH>(la, a, lb, b, lc, out);
}

/// [`Error::Overflow`] unless `256 sum |a| sum |b| Y_a Y_b Y_c`, with `Y_x = sqrt((2 l_x +
/// 1)/(4 pi))` the basis bound of each band limit, is at most half the largest finite value.
///
/// The bound of every value the kernel forms: a synthesized Fourier sum of `a` is at most
/// `2 Y_a sum |a|` per order (so `4 Y_a sum |a|` over all orders), a convolved order at most
/// `4` times the product of two such totals, and the quadrature weights sum to `pi/2`
/// before the last basis factor `Y_c`; the closed form for l <= 2 stays below it too.
#[doc(hidden)]
pub fn in_range<T: Real>(la: usize, a: &[T], lb: usize, b: &[T], lc: usize) -> Result<(), Error> {
    use crate::range::basis_bound;
    let sum = |v: &[T]| v.iter().map(|x| x.to_f64().abs()).sum::<f64>();
    let bound = 256.0 * sum(a) * sum(b) * basis_bound(la) * basis_bound(lb) * basis_bound(lc);
    if crate::range::fits::<T>(bound) {
        Ok(())
    } else {
        Err(Error::Overflow)
    }
}

/// The coefficient accessor of a slice (zero past its end).
#[inline(always)]
fn slice_coeffs<T: Real>(a: &[T]) -> impl Fn(usize) -> T + Copy + '_ {
    move |k| a.get(k).copied().unwrap_or(T::ZERO)
}

/// Bands `0..=lc` (`lc <= 2`) of the product of inputs with `la, lb <= 2`, through the
/// closed form: the inputs zero-padded to nine coefficients.
fn via_l2<T: Real>(a: &[T], b: &[T], out: &mut [T]) {
    let mut pa = [T::ZERO; 9];
    let mut pb = [T::ZERO; 9];
    for (p, &v) in pa.iter_mut().zip(a) {
        *p = v;
    }
    for (p, &v) in pb.iter_mut().zip(b) {
        *p = v;
    }
    let c = multiply_l2(&pa, &pb);
    for (o, &v) in out.iter_mut().zip(&c) {
        *o = v;
    }
}

/// The product of two SH functions, projected onto bands `0..=lmax_out`:
/// `out[k] = integral (sum_i a_i Y_i) (sum_j b_j Y_j) Y_k` for `k < (lmax_out+1)^2`
/// (see the module docs). `a` holds bands `0..=lmax_a`, `b` bands `0..=lmax_b`; only their
/// first `(lmax+1)^2` entries are read, and only `out[..(lmax_out+1)^2]` is written. The
/// result is exact (to rounding) for every `lmax_out`: with `lmax_out >= lmax_a + lmax_b`
/// it is the whole product, and bands above `lmax_a + lmax_b` are written as zeros.
///
/// Cost: `O(L^3)` (module docs); all band limits `<= 2` take the closed form of
/// [`multiply_l2`]. Measured on x86-64 (release, a shared and loaded machine, so upper
/// bounds; f32 alike): 0.1 us for all band limits `<= 2`, 1.3 us for 2 x 2 -> 3, 4 us for
/// 4 x 4 -> 4, 14 us for 8 x 8 -> 8, 26 us for 8 x 8 -> 16, 70 us for 16 x 16 -> 16 and
/// 0.42 ms for 32 x 32 -> 32. Stack: fixed arrays of `4 (LMAX_LIMIT + 1)` complex
/// values (2112 bytes in f64, 1056 in f32) whatever the band limits, no allocation.
///
/// Accuracy (`tests/product.rs`): f64 within `4e-16 |a| |b|` of the exact product (exact
/// Gaunt coefficients, l <= 8; an independent quadrature, l <= 16), f32 within
/// `1e-7 |a| |b|`.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] when `lmax_a` or `lmax_b` exceeds
/// [`LMAX_LIMIT`] or `lmax_out` exceeds [`LMAX_LIMIT`](crate::LMAX_LIMIT);
/// [`Error::BufferTooSmall`] when `a`, `b` or `out` is shorter than its band limit needs;
/// [`Error::NonFinite`] for a NaN or infinite entry of `a` or `b` (in the part read);
/// [`Error::Overflow`] when `256 sum |a| sum |b| Y_a Y_b Y_out` (`Y_x = sqrt((2 l_x + 1)/(4
/// pi))`) exceeds half the largest finite value, the bound that keeps every value of the
/// computation in range (for coefficients of a few units it is reached only past 1e150 in
/// f64 and 1e17 in f32).
///
/// ```
/// // A directional light from +z (l <= 2) times a constant 0.5: half the light.
/// let light: [f64; 9] = spharm::eval_const([0.0, 0.0, 1.0]).unwrap();
/// let half = [0.5 * (4.0 * core::f64::consts::PI).sqrt()]; // bands 0..=0: the constant 0.5
/// let mut out = [0.0; 9];
/// spharm::product::multiply(2, &light, 0, &half, 2, &mut out).unwrap();
/// for k in 0..9 {
///     assert!((out[k] - 0.5 * light[k]).abs() < 1e-15);
/// }
/// // Y_{1,0} = sqrt(3/(4 pi)) z squared is 3/(4 pi) z^2: bands 0 and 2 only.
/// let z = [0.0, 0.0, 1.0, 0.0];
/// let mut sq = [0.0; 9];
/// spharm::product::multiply(1, &z, 1, &z, 2, &mut sq).unwrap();
/// assert!((sq[0] - 1.0 / (4.0 * core::f64::consts::PI).sqrt()).abs() < 1e-15);
/// assert!(sq[1..6].iter().chain(&sq[7..]).all(|v| v.abs() < 1e-16));
/// ```
pub fn multiply<T: Real>(
    lmax_a: usize,
    a: &[T],
    lmax_b: usize,
    b: &[T],
    lmax_out: usize,
    out: &mut [T],
) -> Result<(), Error> {
    if lmax_a > LMAX_LIMIT || lmax_b > LMAX_LIMIT {
        return Err(Error::LmaxTooLarge);
    }
    let nc = checked_count(lmax_out)?;
    let a = prefix(a, (lmax_a + 1) * (lmax_a + 1))?;
    let b = prefix(b, (lmax_b + 1) * (lmax_b + 1))?;
    let out = prefix_mut(out, nc)?;
    if !a.iter().chain(b).all(|v| v.is_finite()) {
        return Err(Error::NonFinite);
    }
    in_range(lmax_a, a, lmax_b, b, lmax_out)?;
    if lmax_a <= 2 && lmax_b <= 2 && lmax_out <= 2 {
        via_l2(a, b, out);
    } else {
        kernel_fixed(lmax_a, a, lmax_b, b, lmax_out, out);
    }
    Ok(())
}

/// The product matrix of `g = sum_j b_j Y_j` on bands `0..=lmax`: the `n x n` matrix `M`,
/// `n = (lmax+1)^2`, with `M[k][j] = integral Y_k Y_j g` (row-major in `out[..n^2]`), so that
/// for every `a` of bands `0..=lmax`, `M a` is [`multiply`]`(lmax, a, lmax_b, b, lmax, _)`:
/// the linear map "multiply by `g`, project back onto bands `0..=lmax`" (a transfer matrix,
/// for example visibility or a BRDF slice), to apply many times. `M` is symmetric.
///
/// Cost: for `lmax >= 3`, by quadrature entry by entry (`matrix_by_nodes`): the Legendre
/// values and the Fourier coefficients of `g` at the `(2 lmax + lmax_b)/2 + 1` Gauss-Legendre
/// nodes are kept in the matrix's own lower triangle, each upper entry is a dot product over
/// the node pairs, and the lower triangle is mirrored last: `O(n^2 lmax)` for the `n^2`
/// entries (measured on a shared x86-64 machine under load: 12 to 16 ms at `lmax = lmax_b =
/// 32`, where the 1089 x 1089 matrix alone is 9.5 MB); for `lmax <= 2`, one product per
/// row. Stack as [`multiply`]; no allocation.
///
/// # Errors
/// Nothing is written on error. [`Error::LmaxTooLarge`] when `lmax` or `lmax_b` exceeds
/// [`LMAX_LIMIT`]; [`Error::BufferTooSmall`] when `b` is shorter than
/// `(lmax_b+1)^2` or `out` than `(lmax+1)^4`; [`Error::NonFinite`] for a NaN or infinite
/// entry of `b` (in the part read); [`Error::Overflow`] as [`multiply`] with a unit `a`
/// (when `256 sum |b| Y_lmax^2 Y_b` exceeds half the largest finite value).
///
/// ```
/// // Multiplying by the constant 2 is twice the identity.
/// let two = [2.0 * (4.0 * core::f64::consts::PI).sqrt()];
/// let mut m = [0.0f64; 16 * 16];
/// spharm::product::multiply_matrix(3, 0, &two, &mut m).unwrap();
/// for k in 0..16 {
///     for j in 0..16 {
///         let want = if j == k { 2.0 } else { 0.0 };
///         assert!((m[16 * k + j] - want).abs() < 1e-14);
///     }
/// }
/// ```
pub fn multiply_matrix<T: Real>(
    lmax: usize,
    lmax_b: usize,
    b: &[T],
    out: &mut [T],
) -> Result<(), Error> {
    if lmax > LMAX_LIMIT || lmax_b > LMAX_LIMIT {
        return Err(Error::LmaxTooLarge);
    }
    let n = (lmax + 1) * (lmax + 1);
    let b = prefix(b, (lmax_b + 1) * (lmax_b + 1))?;
    let out = prefix_mut(out, n * n)?;
    if !b.iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite);
    }
    // Each row is a product with a unit coefficient vector.
    in_range(lmax, &[T::ONE], lmax_b, b, lmax)?;
    if !matrix_by_nodes(lmax, lmax_b, b, out) {
        matrix_by_rows(lmax, lmax_b, b, out);
    }
    Ok(())
}

/// [`multiply_matrix`] one product per row (row `j` is the product of `Y_j` with `g`):
/// `O(lmax^2 L^3)`, for the small band limits whose matrix is too small to hold the
/// scratch of [`matrix_by_nodes`].
#[inline(never)]
fn matrix_by_rows<T: Real>(lmax: usize, lmax_b: usize, b: &[T], out: &mut [T]) {
    let n = (lmax + 1) * (lmax + 1);
    let mut sa = [[T::ZERO; 2]; SCRATCH];
    let mut sb = [[T::ZERO; 2]; SCRATCH];
    for (j, row) in out.chunks_exact_mut(n.max(1)).enumerate() {
        let unit = move |k: usize| if k == j { T::ONE } else { T::ZERO };
        let lj = j.isqrt();
        kernel(
            lj,
            unit,
            lmax_b,
            slice_coeffs(b),
            lmax,
            row,
            (&mut sa, &mut sb),
        );
    }
}

/// The node values of [`matrix_by_nodes`] into its vectors: the rule's weights (halved for
/// the middle node of an odd rule, which stands for both `+-z`), the Fourier coefficients of
/// `g` and the Legendre values at every non-negative node. Not inlined: its scratch is not
/// live during the sums.
#[inline(never)]
fn matrix_nodes<T: Real>(
    lmax: usize,
    lmax_b: usize,
    b: &[T],
    out: &mut [T],
    lower: &Lower,
    (nodes, fourier): (usize, usize),
    weights: &mut [f64; NODES_MAX],
) {
    let tri = |l: usize, m: usize| l * (l + 1) / 2 + m;
    let (mut gp, mut gm) = (
        [[T::ZERO; 2]; LMAX_LIMIT + 1],
        [[T::ZERO; 2]; LMAX_LIMIT + 1],
    );
    for (i, slot) in weights.iter_mut().enumerate().take(lower.q) {
        let Some((x, w)) = crate::quadrature::gauss_legendre(nodes, i) else {
            continue;
        };
        *slot = if 2 * i + 1 == nodes { 0.5 * w } else { w };
        let s = libm::sqrt((1.0 - x) * (1.0 + x));
        let (xt, st) = (T::from_f64(x), T::from_f64(s));
        synthesize(lmax_b, slice_coeffs(b), xt, st, &mut gp, &mut gm);
        for m in 0..=lmax_b {
            let (Some(p), Some(mm)) = (gp.get(m).copied(), gm.get(m).copied()) else {
                continue;
            };
            for (c, v) in [p[0], mm[0], p[1], mm[1]].into_iter().enumerate() {
                if let Some(o) = lower
                    .at(fourier + 4 * m + c)
                    .and_then(|a| out.get_mut(a + i))
                {
                    *o = v;
                }
            }
        }
        let mut sec = Sectoral::new(st);
        for m in 0..=lmax {
            let seed = sec.next(m);
            column(m, lmax, xt, seed, |l, v| {
                if let Some(o) = lower.at(tri(l, m)).and_then(|a| out.get_mut(a + i)) {
                    *o = v;
                }
            });
        }
    }
}

/// Where [`matrix_by_nodes`] keeps its vectors of `q` node values: vector `v` is
/// `out[row * n + col ..][..q]` in the strictly lower triangle of the matrix, filled from the
/// last row up (row `r` holds `r / q` of them), which the upper triangle never touches and
/// the final mirroring overwrites.
struct Lower {
    n: usize,
    q: usize,
}

impl Lower {
    /// The start of vector `v`, or `None` when the lower triangle is too small.
    fn at(&self, v: usize) -> Option<usize> {
        let (n, q) = (self.n, self.q.max(1));
        let mut v = v;
        let mut row = n.checked_sub(1)?;
        loop {
            let per = row / q;
            if v < per {
                return Some(row * n + v * q);
            }
            v -= per;
            row = row.checked_sub(1)?;
            if row == 0 {
                return None;
            }
        }
    }
}

/// [`multiply_matrix`] by quadrature, entry by entry:
///
/// ```text
/// M[(l1,m1)][(l2,m2)] = sum over node pairs +-z of w P_l1^|m1|(z) P_l2^|m2|(z)
///                       (I(z) + (-1)^(l1+|m1|+l2+|m2|) I(-z)),
/// I(z) = integral over p of t_m1(p) t_m2(p) g(z, p)
/// ```
///
/// with the `n = (2 lmax + lmax_b)/2 + 1`-point Gauss-Legendre rule (exact: the `z`
/// integrand has degree `l1 + l2 + l_g`), `t_m` the azimuthal factors (`cos`, 1, `sin`) and
/// `I` from the Fourier coefficients of `g` at `z` by the product formulas of `cos` and
/// `sin` (orders `|m1| + |m2|` and `||m1| - |m2||`). The Legendre values and Fourier
/// coefficients at every node are computed once and kept in the matrix's own lower triangle
/// ([`Lower`]); each upper entry is then a dot product over the nodes, written once, and the
/// lower triangle is mirrored last. `O(n^2 lmax)` multiply-adds for `n^2` entries.
/// Returns false (nothing written) when the lower triangle cannot hold the vectors.
#[inline(never)]
fn matrix_by_nodes<T: Real>(lmax: usize, lmax_b: usize, b: &[T], out: &mut [T]) -> bool {
    let n = (lmax + 1) * (lmax + 1);
    let nodes = (2 * lmax + lmax_b) / 2 + 1;
    let q = nodes.div_ceil(2);
    let legendre = (lmax + 1) * (lmax + 2) / 2;
    // Vectors: P_l^m for (l, m) (triangular index), then [C+, C-, S+, S-] for each order.
    let fourier = legendre;
    let total = fourier + 4 * (lmax_b + 1);
    let lower = Lower { n, q };
    let fits = total
        .checked_sub(1)
        .and_then(|last| lower.at(last))
        .is_some_and(|start| start + q <= n * n);
    if !fits || lmax < 3 {
        return false;
    }
    let tri = |l: usize, m: usize| l * (l + 1) / 2 + m;
    let mut weights = [0.0f64; NODES_MAX];
    matrix_nodes(lmax, lmax_b, b, out, &lower, (nodes, fourier), &mut weights);
    let half_pi = core::f64::consts::FRAC_PI_2;
    // For each pair of signed orders (m1, m2): the node factors w (I(z) +- I(-z)), then the
    // entries of those orders.
    for m1 in -(lmax as isize)..=lmax as isize {
        for m2 in m1..=lmax as isize {
            let (u, v) = (m1.unsigned_abs(), m2.unsigned_abs());
            let (sum, dif) = (u + v, u.abs_diff(v));
            let sgn = if u >= v { 1.0 } else { -1.0 };
            // I / (pi / 2) from the product formulas of cos and sin (t_0 = 1 = cos 0 p):
            // terms (vector kind, order, sign) of C'_m (C'_0 = 2 C_0 as synthesized) and
            // S_m; kind 0 is C, 2 is S (+1 for the values at -z).
            let terms = match (m1 >= 0, m2 >= 0) {
                (true, true) => [(0, dif, 1.0), (0, sum, 1.0)],
                (false, false) => [(0, dif, 1.0), (0, sum, -1.0)],
                // cos(u p) sin(v p) = (sin(sum p) - sign(u - v) sin(dif p)) / 2.
                (true, false) => [(2, sum, 1.0), (2, dif, -sgn)],
                (false, true) => [(2, sum, 1.0), (2, dif, sgn)],
            };
            let mut even = [0.0f64; NODES_MAX];
            let mut odd = [0.0f64; NODES_MAX];
            for (kind, m, sign) in terms {
                if m > lmax_b || (kind == 2 && m == 0) {
                    continue;
                }
                for t in 0..2 {
                    let v = fourier + 4 * m + kind + t;
                    let Some(src) = lower.at(v).and_then(|a| out.get(a..a + q)) else {
                        continue;
                    };
                    // +z adds to both parities, -z with the parity's sign.
                    let so = if t == 0 { sign } else { -sign };
                    for (i, x) in src.iter().enumerate().take(NODES_MAX) {
                        let wx = weights[i] * half_pi * x.to_f64();
                        even[i] += sign * wx;
                        odd[i] += so * wx;
                    }
                }
            }
            // Where the vectors P_l2^v start.
            let mut starts = [usize::MAX; LMAX_LIMIT + 1];
            for (l2, st) in starts.iter_mut().enumerate().skip(v).take(lmax + 1 - v) {
                *st = lower.at(tri(l2, v)).unwrap_or(usize::MAX);
            }
            for l1 in u..=lmax {
                let k = ((l1 * l1 + l1) as isize + m1) as usize;
                let mut pe = [0.0f64; NODES_MAX];
                let mut po = [0.0f64; NODES_MAX];
                if let Some(p1) = lower.at(tri(l1, u)).and_then(|a| out.get(a..a + q)) {
                    for (i, x) in p1.iter().enumerate().take(NODES_MAX) {
                        pe[i] = x.to_f64() * even[i];
                        po[i] = x.to_f64() * odd[i];
                    }
                }
                for l2 in v..=lmax {
                    let j = ((l2 * l2 + l2) as isize + m2) as usize;
                    if m1 == m2 && j < k {
                        continue;
                    }
                    let f = if (l1 + u + l2 + v) % 2 == 0 { &pe } else { &po };
                    let f = f.get(..q).unwrap_or(&[]);
                    // Four partial sums: short dependency chains.
                    let mut acc = [0.0f64; 4];
                    let a = starts.get(l2).copied().unwrap_or(usize::MAX);
                    if let Some(p2) = out.get(a..a.saturating_add(q)) {
                        let (fc, pc) = (f.chunks_exact(4), p2.chunks_exact(4));
                        let (fr, pr) = (fc.remainder(), pc.remainder());
                        for (fv, pv) in fc.zip(pc) {
                            for t in 0..4 {
                                acc[t] += fv[t] * pv[t].to_f64();
                            }
                        }
                        for (t, (fi, x)) in fr.iter().zip(pr).enumerate() {
                            acc[t] += fi * x.to_f64();
                        }
                    }
                    let acc = (acc[0] + acc[1]) + (acc[2] + acc[3]);
                    let (r, c) = if k <= j { (k, j) } else { (j, k) };
                    if let Some(o) = out.get_mut(r * n + c) {
                        *o = T::from_f64(acc);
                    }
                }
            }
        }
    }
    // The lower triangle from the upper, in tiles (a transpose that stays in cache).
    const TILE: usize = 32;
    for r0 in (0..n).step_by(TILE) {
        for c0 in (0..=r0).step_by(TILE) {
            for r in r0..(r0 + TILE).min(n) {
                for c in c0..(c0 + TILE).min(r) {
                    if let Some(v) = out.get(c * n + r).copied() {
                        if let Some(o) = out.get_mut(r * n + c) {
                            *o = v;
                        }
                    }
                }
            }
        }
    }
    true
}

/// [`kernel`] with scratch the size of the inputs, for the const form above band 32.
#[inline(never)]
fn kernel_sized<T: Real, const NA: usize, const NB: usize>(
    a: &[T; NA],
    b: &[T; NB],
    lc: usize,
    out: &mut [T],
) {
    let (la, lb) = (Order::<NA>::LMAX, Order::<NB>::LMAX);
    // (L+1)^2 complex values hold the 2 (L+1) needed.
    kernel_scratch::<T, NA, NB>(la, a, lb, b, lc, out);
}

/// The product of two SH functions of any band limits as fixed arrays,
/// `N = (LMAX+1)^2` each (checked at compile time), projected onto the output's bands:
/// as [`multiply`], with no limit on the band limits.
///
/// NaN or infinite inputs give NaN or infinite outputs, and so do finite inputs whose
/// product leaves the type's range (there is no error; [`multiply`] checks). Stack: as
/// [`multiply`] while `NA`, `NB` are at most `33^2`; above, `2 (NA + NB)` values of scratch.
/// `[T; 9] x [T; 9] -> [T; 9]` is [`multiply_l2`].
///
/// ```
/// // (Y_{1,-1})^2 = 3/(4 pi) y^2, projected on bands 0..=2.
/// let y = [0.0f64, 1.0, 0.0, 0.0];
/// let sq: [f64; 9] = spharm::product::multiply_const(&y, &y);
/// let pi = core::f64::consts::PI;
/// assert!((sq[0] - 1.0 / (4.0 * pi).sqrt()).abs() < 1e-15); // mean of 3 y^2/(4 pi)
/// assert!((sq[8] + (3.0 / (20.0 * pi)).sqrt()).abs() < 1e-15); // the -(x^2 - y^2) part
/// ```
#[must_use]
pub fn multiply_const<T: Real, const NA: usize, const NB: usize, const NC: usize>(
    a: &[T; NA],
    b: &[T; NB],
) -> [T; NC] {
    let (la, lb, lc) = (Order::<NA>::LMAX, Order::<NB>::LMAX, Order::<NC>::LMAX);
    let mut out = [T::ZERO; NC];
    if la <= 2 && lb <= 2 && lc <= 2 {
        via_l2(a, b, &mut out);
    } else if la <= LMAX_LIMIT && lb <= LMAX_LIMIT {
        kernel_fixed(la, a, lb, b, lc, &mut out);
    } else {
        kernel_sized(a, b, lc, &mut out);
    }
    out
}

impl<T: Real, const N: usize> Coeffs<T, N> {
    /// The product `f g` of two functions of the same band limit, projected onto it
    /// ([`multiply_const`]).
    ///
    /// ```
    /// use spharm::Coeffs;
    /// let sun = Coeffs::<f64, 9>::directional([0.0, 0.0, 1.0], 1.0).unwrap();
    /// let dimmed = sun.multiply(&Coeffs::ambient(0.25)); // times the constant 0.25
    /// assert!((dimmed.0[2] - 0.25 * sun.0[2]).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn multiply(&self, other: &Self) -> Self {
        Coeffs(multiply_const(&self.0, &other.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn l2_constants_match_their_closed_forms() {
        let pi = core::f64::consts::PI;
        let sp = pi.sqrt();
        let want = [
            1.0 / (20.0 * pi).sqrt(),
            (3.0 / (20.0 * pi)).sqrt(),
            1.0 / (5.0 * pi).sqrt(),
            5f64.sqrt() / (7.0 * sp),
            15f64.sqrt() / (14.0 * sp),
            5f64.sqrt() / (14.0 * sp),
        ];
        for (got, want) in [G1, G2, G3, G4, G5, G6].iter().zip(want) {
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want,
                "{got} vs {want}"
            );
        }
    }
}
