//! Shader-ready packing of l <= 2 SH irradiance: Ramamoorthi & Hanrahan's 4x4 quadratic
//! form and the 7 x vec4 constant layout, with CPU evaluators that mirror the shader code
//! in `examples/shaders/` operation for operation.
//!
//! ## Conventions
//! - Input: lighting coefficients `L_{l,m}` (radiance projected on the real basis, MATH.md
//!   (10), (20); not pre-convolved), bands `l <= 2`, ACN order `k = l^2 + l + m`, in the real
//!   basis of MATH.md (26): no Condon-Shortley phase, all signs positive (`Y_{1,-1} = +1/2
//!   sqrt(3/pi) y`, `Y_{1,1} = +1/2 sqrt(3/pi) x`, ...). RGB lighting is planar like
//!   [`irradiance_l2_rgb`](crate::irradiance_l2_rgb): `[R_0..R_8, G_0..G_8, B_0..B_8]` as
//!   `&[T; 27]`; a `[[T; 9]; 3]` converts with `light.as_flattened().try_into().unwrap()`.
//!   Coefficients from a basis that carries the phase (D3DX, Sloan's tables) are spharm's
//!   times `(-1)^m`: negate ACN slots 1, 3, 5 and 7 before packing.
//! - Output: **irradiance** `E(n) = sum_l A_hat_l sum_m L_{l,m} Y_{l,m}(n)` (MATH.md (17)),
//!   with `A_hat = (pi, 2 pi/3, pi/4)` for `l = 0, 1, 2` ([`lambert`](crate::irradiance::lambert)). `E`
//!   is in the radiance's units times steradians (W/m^2 for W/(m^2 sr)). A Lambertian
//!   surface of albedo `rho` has exit radiance `rho / pi * E`, not `rho * E`
//!   ([`lambert_exit_radiance`](crate::irradiance::exit_radiance)). (Sloan's published
//!   constants for the same layout, as in the D3DX samples, are `A_hat_l / pi` times the
//!   normalizations, so those shaders return `E / pi`; spharm's never fold in the `1/pi`.)
//! - Normal `n = (x, y, z)` of unit length, as the shader must supply (normalize after
//!   interpolation). For other lengths every form here evaluates the same polynomial as
//!   [`irradiance_l2_rgb`](crate::irradiance_l2_rgb) at `n` as given, which is not the
//!   irradiance at `n / |n|`.
//!
//! ## Range
//! Nothing here checks its input: these are the forms a shader evaluates, kept as cheap as
//! its code. NaN or infinite inputs give NaN or infinite outputs, and so can finite
//! coefficients above 1e300 (f64) or 1e36 (f32) in magnitude, whose scaled sums may
//! overflow; the evaluation functions take a unit normal, and one far from unit length
//! (beyond about 1e154, or 1e19 in f32) overflows its quadratic terms to infinity or NaN.
//! Below those magnitudes every result is finite.
//!
//! ## Formulas (Ramamoorthi & Hanrahan 2001)
//! With R&H's constants, each an `A_hat_l` times a basis normalization,
//!
//! ```text
//!                                                     value        paper
//! c1 = A_hat_2   * 1/4 sqrt(15/pi) = sqrt(15 pi)/16  = 0.42904277   0.429043
//! c2 = A_hat_1/2 * 1/2 sqrt(3/pi)  = sqrt(3 pi)/6    = 0.51166335   0.511664
//! c3 = A_hat_2   * 3/4 sqrt(5/pi)  = 3 sqrt(5 pi)/16 = 0.74312387   0.743125 (1.1e-6 high)
//! c4 = A_hat_0   * 1/2 sqrt(1/pi)  = sqrt(pi)/2      = 0.88622693   0.886227
//! c5 = A_hat_2   * 1/4 sqrt(5/pi)  = sqrt(5 pi)/16   = 0.24770796   0.247708
//! ```
//!
//! expanding the sum term by term in the basis MATH.md (26) gives, for a unit normal,
//!
//! ```text
//! E(n) = c4 L00 - c5 L20                       (A_hat_0 Y00, and the -1 of Y20's 3z^2 - 1)
//!      + 2 c2 (L11 x + L1-1 y + L10 z)         (A_hat_1 * 1/2 sqrt(3/pi) = 2 c2)
//!      + 2 c1 (L2-2 xy + L2-1 yz + L21 xz)     (A_hat_2 * 1/2 sqrt(15/pi) = 2 c1)
//!      + c3 L20 z^2 + c1 L22 (x^2 - y^2)
//!      = n_h^T M n_h,  n_h = (x, y, z, 1),
//!
//!     | c1 L22   c1 L2-2  c1 L21   c2 L11          |
//! M = | c1 L2-2 -c1 L22   c1 L2-1  c2 L1-1         |   (R&H eq 12)
//!     | c1 L21   c1 L2-1  c3 L20   c2 L10          |
//!     | c2 L11   c2 L1-1  c2 L10   c4 L00 - c5 L20 |
//! ```
//!
//! Each cross term's coefficient is split equally between `M[i][j]` and `M[j][i]`, so `M`
//! is symmetric. R&H tabulate the same real basis as MATH.md (26) (same `(x, y, z)` from the
//! angles, `Y_{1,-1} ~ y`, `Y_{1,1} ~ x`, positive signs), so after this derivation the
//! matrix coincides entry for entry with their eq 12; `tests/shader.rs` holds
//! `n_h^T M n_h` equal to [`irradiance`](fn@crate::irradiance) at random unit normals.
//!
//! The 7 x vec4 layout ([`pack_vec4x7`]) stores the same polynomial's coefficients
//! directly: the linear-plus-constant terms per colour, the four quadratic monomials
//! `(xy, yz, z^2, zx)` per colour, and `x^2 - y^2` for the three colours. It is the
//! `cAr .. cC` layout of Sloan's shader constants (Sloan 2008, "Stupid Spherical Harmonics
//! (SH) Tricks", and ShaderX2, "Efficient Evaluation of Irradiance Environment Maps"),
//! with spharm's signs (no phase; Sloan's negate the odd-m slots) and without the `1/pi`
//! his constants carry.
//!
//! ## References
//! - R. Ramamoorthi, P. Hanrahan, "An Efficient Representation for Irradiance Environment
//!   Maps", SIGGRAPH 2001: the constants and eq 12.
//! - P.-P. Sloan, "Stupid Spherical Harmonics (SH) Tricks", GDC 2008: the 7 x vec4 layout.

use crate::real::Real;

// Ramamoorthi & Hanrahan's constants, correctly rounded to f64 (17 significant digits);
// closed forms from A_hat_l and the normalizations of MATH.md (26), tested below.
/// c1 = A_hat_2 * 1/4 sqrt(15/pi) = sqrt(15 pi)/16
const C1: f64 = 0.429_042_765_404_891_72;
/// c2 = A_hat_1/2 * 1/2 sqrt(3/pi) = sqrt(3 pi)/6
const C2: f64 = 0.511_663_353_973_244_24;
/// c3 = A_hat_2 * 3/4 sqrt(5/pi) = 3 sqrt(5 pi)/16
const C3: f64 = 0.743_123_868_301_127_07;
/// c4 = A_hat_0 * 1/2 sqrt(1/pi) = sqrt(pi)/2
const C4: f64 = 0.886_226_925_452_758_01;
/// c5 = A_hat_2 * 1/4 sqrt(5/pi) = sqrt(5 pi)/16
const C5: f64 = 0.247_707_956_100_375_69;

/// `a . b` over four components, summed left to right as written in the shaders.
#[inline(always)]
fn dot4<T: Real>(a: &[T; 4], b: &[T; 4]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// The three channels of planar RGB lighting.
#[inline(always)]
fn channels<T: Real>(light: &[T; 27]) -> [[T; 9]; 3] {
    core::array::from_fn(|c| core::array::from_fn(|k| light[9 * c + k]))
}

/// Ramamoorthi & Hanrahan's symmetric 4x4 irradiance matrix `M` (their eq 12, in spharm's
/// basis) of one channel of l <= 2 lighting, such that `E(n) = n_h^T M n_h` with
/// `n_h = (x, y, z, 1)` for a unit normal `n`.
///
/// `light` holds lighting coefficients `L_{l,m}` (not pre-convolved) in ACN order
/// `[L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22]`. The result, row-major `M[row][col]`:
///
/// ```text
/// [[c1 L22,  c1 L2-2, c1 L21,  c2 L11         ],
///  [c1 L2-2, -c1 L22, c1 L2-1, c2 L1-1        ],
///  [c1 L21,  c1 L2-1, c3 L20,  c2 L10         ],
///  [c2 L11,  c2 L1-1, c2 L10,  c4 L00 - c5 L20]]
/// ```
///
/// with Ramamoorthi & Hanrahan's constants, each `A_hat_l` times a basis normalization
/// (the paper prints 0.429043, 0.511664, 0.743125, 0.886227, 0.247708):
///
/// ```text
/// c1 = A_hat_2   * 1/4 sqrt(15/pi) = sqrt(15 pi)/16  = 0.42904277
/// c2 = A_hat_1/2 * 1/2 sqrt(3/pi)  = sqrt(3 pi)/6    = 0.51166335
/// c3 = A_hat_2   * 3/4 sqrt(5/pi)  = 3 sqrt(5 pi)/16 = 0.74312387
/// c4 = A_hat_0   * 1/2 sqrt(1/pi)  = sqrt(pi)/2      = 0.88622693
/// c5 = A_hat_2   * 1/4 sqrt(5/pi)  = sqrt(5 pi)/16   = 0.24770796
/// ```
///
/// Expanding `sum_l A_hat_l sum_m L_{l,m} Y_{l,m}(n)` in spharm's basis gives
///
/// ```text
/// E(n) = c4 L00 - c5 L20 + 2 c2 (L11 x + L1-1 y + L10 z)
///      + 2 c1 (L2-2 xy + L2-1 yz + L21 xz) + c3 L20 z^2 + c1 L22 (x^2 - y^2),
/// ```
///
/// and each cross or linear coefficient is split over two mirrored entries. The layout
/// coincides with R&H's eq 12, whose table of the basis has the same signs and ordering as
/// spharm's (no Condon-Shortley phase).
///
/// The quadratic form is irradiance: a Lambertian surface of albedo `rho` reflects
/// `rho / pi * E` ([`lambert_exit_radiance`](crate::irradiance::exit_radiance)).
/// Exactly symmetric (mirrored entries are the same product). No checks: NaN in gives NaN
/// out. Cost: 11 multiplications and one subtraction.
///
/// Accuracy: each entry is one product with a correctly rounded constant (the corner one
/// a product difference); `n_h^T M n_h` equals [`irradiance`](fn@crate::irradiance) at
/// `lmax = 2` within 1e-12 in f64 for coefficients of order 1 (`tests/shader.rs`).
///
/// ```
/// // Constant radiance 1: L00 = sqrt(4 pi), so M[3][3] = c4 sqrt(4 pi) = pi = E everywhere.
/// let mut light = [0.0f64; 9];
/// light[0] = (4.0 * core::f64::consts::PI).sqrt();
/// let m = spharm::format::irradiance_matrix(&light);
/// assert!((m[3][3] - core::f64::consts::PI).abs() < 1e-15);
/// assert_eq!(m[0][3], 0.0);
/// ```
#[must_use]
#[inline]
pub fn irradiance_matrix<T: Real>(light: &[T; 9]) -> [[T; 4]; 4] {
    let [l00, l1m1, l10, l11, l2m2, l2m1, l20, l21, l22] = *light;
    let c1 = T::from_f64(C1);
    let c2 = T::from_f64(C2);
    let c3 = T::from_f64(C3);
    let c4 = T::from_f64(C4);
    let c5 = T::from_f64(C5);
    // Derivation (module docs): the x^2, y^2 diagonal carry c1 L22 (x^2 - y^2), z^2 carries
    // c3 L20, the constant c4 L00 - c5 L20 (A_hat_0 Y00 and the -1 of Y20), and each cross
    // or linear term's coefficient (2 c1 L2m, 2 c2 L1m) is split over two mirrored entries.
    let (xy, yz, xz) = (c1 * l2m2, c1 * l2m1, c1 * l21);
    let (x, y, z) = (c2 * l11, c2 * l1m1, c2 * l10);
    let d = c1 * l22;
    [
        [d, xy, xz, x],
        [xy, -d, yz, y],
        [xz, yz, c3 * l20, z],
        [x, y, z, c4 * l00 - c5 * l20],
    ]
}

/// The three Ramamoorthi & Hanrahan irradiance matrices `[M_r, M_g, M_b]` (each as
/// [`irradiance_matrix`]) of planar RGB l <= 2 lighting `[R_0..R_8, G_0..G_8, B_0..B_8]`
/// (ACN, lighting coefficients `L_{l,m}`), such that `E_c(n) = n_h^T M_c n_h` is channel
/// `c` of [`irradiance_l2_rgb`](crate::irradiance_l2_rgb) at a unit normal.
///
/// This is irradiance (exit radiance of albedo `rho` is `rho / pi * E`). No checks.
/// Cost: 33 multiplications and 3 subtractions. Accuracy as [`irradiance_matrix`], which
/// each channel equals bit for bit.
///
/// ```
/// let channels = [[0.0f32; 9], [1.0; 9], [0.0; 9]]; // R, G, B
/// let light: &[f32; 27] = channels.as_flattened().try_into().unwrap();
/// let m = spharm::format::irradiance_matrices_rgb(light);
/// assert_eq!(m[1], spharm::format::irradiance_matrix(&channels[1]));
/// assert_eq!(m[0], [[0.0; 4]; 4]);
/// ```
#[must_use]
#[inline]
pub fn irradiance_matrices_rgb<T: Real>(light: &[T; 27]) -> [[[T; 4]; 4]; 3] {
    channels(light).map(|c| irradiance_matrix(&c))
}

/// Packs planar RGB l <= 2 lighting into the 7 x vec4 shader constants
/// `[cAr, cAg, cAb, cBr, cBg, cBb, cC]` whose evaluation ([`eval_vec4x7`], and the
/// `examples/shaders/` snippets) is the irradiance.
///
/// `light` is `[R_0..R_8, G_0..G_8, B_0..B_8]`: lighting coefficients `L_{l,m}` (not
/// pre-convolved), ACN order, spharm's basis (no Condon-Shortley phase). For colour `c`,
/// with R&H's `c1..c5` (listed on [`irradiance_matrix`]; `2 c2 = A_hat_1 * 1/2 sqrt(3/pi)`
/// is 1.0233267 and `2 c1 = A_hat_2 * 1/2 sqrt(15/pi)` is 0.8580855), the 28 numbers are
///
/// ```text
/// cA_c = ( 2 c2 L11,   2 c2 L1-1,  2 c2 L10,  c4 L00 - c5 L20 )   x, y, z, 1
/// cB_c = ( 2 c1 L2-2,  2 c1 L2-1,  c3 L20,    2 c1 L21        )   xy, yz, z^2, zx
/// cC   = ( c1 L22_r,   c1 L22_g,   c1 L22_b,  0               )   x^2 - y^2 per colour
/// ```
///
/// and the shader computes, for colour `c` = 0, 1, 2 (r, g, b),
///
/// ```text
/// E_c = dot(cA_c, (n, 1)) + dot(cB_c, (n.x n.y, n.y n.z, n.z n.z, n.z n.x))
///     + cC[c] (n.x n.x - n.y n.y).
/// ```
///
/// The `z^2` coefficient multiplies `n.z^2` alone (`A_hat_2 * 3/4 sqrt(5/pi) = c3`); the
/// `-1` of `Y_{2,0} ~ 3 z^2 - 1` is absorbed in the constant `cA_c.w` (`- c5 L20`), so no
/// `x^2 + y^2 + z^2 = 1` substitution is involved. The entries are the matrix's
/// ([`irradiance_matrix`]): `cA_c = (2 M03, 2 M13, 2 M23, M33)`,
/// `cB_c = (2 M01, 2 M12, M22, 2 M02)`, `cC[c] = M00`, bit for bit (doubling is exact).
///
/// In memory the result is 28 contiguous `T`, which is also the std140 / HLSL cbuffer
/// layout of seven `vec4`/`float4` (16-byte stride, no padding). This is irradiance: a
/// Lambertian surface of albedo `rho` reflects `rho / pi * E`. No checks: NaN in gives NaN
/// out, and coefficients above 1e300 (f64) or 1e36 (f32) may give infinities (module docs,
/// Range). Cost: 27 multiplications and 3 subtractions.
///
/// Accuracy: every entry is one product with a correctly rounded constant (`cA_c.w` a
/// product difference); evaluated by [`eval_vec4x7`] it equals
/// [`irradiance_l2_rgb`](crate::irradiance_l2_rgb) within 1e-12 in f64 and 1e-5 relative
/// in f32 (`tests/shader.rs`).
///
/// ```
/// // A white sun of intensity 1 from +z. At n = +z the l <= 2 irradiance is
/// // A_hat_0/(4 pi) + 3 A_hat_1/(4 pi) + 5 A_hat_2/(4 pi) = 1/4 + 1/2 + 5/16 = 17/16
/// // (the exact clamped-cosine value is 1; l <= 2 overshoots a point light a little).
/// let mut light = [0.0f64; 27];
/// for c in light.chunks_exact_mut(9) {
///     spharm::light::directional(2, [0.0, 0.0, 1.0], 1.0, c).unwrap();
/// }
/// let packed = spharm::format::pack_vec4x7(&light);
/// let e = spharm::format::eval_vec4x7(&packed, [0.0, 0.0, 1.0]);
/// assert!(e.iter().all(|&e| (e - 17.0 / 16.0).abs() < 1e-15));
/// assert_eq!(packed[6][3], 0.0);
/// ```
#[must_use]
#[inline]
pub fn pack_vec4x7<T: Real>(light: &[T; 27]) -> [[T; 4]; 7] {
    let [r, g, b] = channels(light);
    let c1 = T::from_f64(C1);
    let two_c1 = T::from_f64(2.0 * C1);
    let two_c2 = T::from_f64(2.0 * C2);
    let c3 = T::from_f64(C3);
    let c4 = T::from_f64(C4);
    let c5 = T::from_f64(C5);
    // (x, y, z, 1): A_hat_1 times Y_{1,1}, Y_{1,-1}, Y_{1,0}; the constant is A_hat_0 Y00
    // plus the -1 of A_hat_2 Y_{2,0} = c5 (3 z^2 - 1).
    let a = |l: &[T; 9]| {
        [
            two_c2 * l[3],
            two_c2 * l[1],
            two_c2 * l[2],
            c4 * l[0] - c5 * l[6],
        ]
    };
    // (xy, yz, z^2, zx): A_hat_2 Y_{2,-2}, Y_{2,-1}, the 3 z^2 of Y_{2,0}, Y_{2,1}.
    let q = |l: &[T; 9]| [two_c1 * l[4], two_c1 * l[5], c3 * l[6], two_c1 * l[7]];
    [
        a(&r),
        a(&g),
        a(&b),
        q(&r),
        q(&g),
        q(&b),
        // x^2 - y^2: A_hat_2 Y_{2,2} per colour.
        [c1 * r[8], c1 * g[8], c1 * b[8], T::ZERO],
    ]
}

/// Packs planar RGB l <= 2 lighting as three 4x4 matrices `[M_r, M_g, M_b]`, row-major
/// (`m[c][row][col]`), for the shader form `E_c = dot(n_h, M_c n_h)`, `n_h = (n, 1)`.
///
/// Identical to [`irradiance_matrices_rgb`] (R&H eq 12 per channel; entries listed on
/// [`irradiance_matrix`]); this is the name of the upload form, beside [`pack_vec4x7`].
/// The matrices are symmetric, so the same 48 numbers read as column-major (GLSL's default
/// `mat4`, HLSL's default `float4x4` packing) are the same matrices, and `M n_h` versus
/// `n_h^T M` makes no difference. In memory: 48 contiguous `T`, the std140 / cbuffer
/// layout of `mat4[3]` / `float4x4[3]`. This is irradiance (exit radiance `rho / pi * E`).
/// No checks (module docs, Range). Cost: 33 multiplications and 3 subtractions.
///
/// Accuracy: evaluated by [`eval_mat4x3`] it equals
/// [`irradiance_l2_rgb`](crate::irradiance_l2_rgb) within 1e-12 in f64 and 1e-5 relative
/// in f32 (`tests/shader.rs`).
///
/// ```
/// let mut light = [0.0f32; 27];
/// light[9] = (4.0 * core::f32::consts::PI).sqrt(); // green: constant radiance 1
/// let m = spharm::format::pack_mat4x3(&light);
/// let e = spharm::format::eval_mat4x3(&m, [0.6, 0.0, 0.8]);
/// assert!((e[1] - core::f32::consts::PI).abs() < 1e-6 && e[0] == 0.0 && e[2] == 0.0);
/// ```
#[must_use]
#[inline]
pub fn pack_mat4x3<T: Real>(light: &[T; 27]) -> [[[T; 4]; 4]; 3] {
    irradiance_matrices_rgb(light)
}

/// Evaluates the 7 x vec4 packing ([`pack_vec4x7`]) at a unit normal `n`, not normalized and
/// not checked (as the shader snippets, and as every `l2` fast path), exactly as the
/// snippets do: RGB irradiance
///
/// ```text
/// E_c = dot(cA_c, (x, y, z, 1)) + dot(cB_c, (x y, y z, z z, z x)) + cC[c] (x x - y y).
/// ```
///
/// The operations and their order match `sh9_irradiance_vec4x7` in
/// `examples/shaders/sh9_irradiance.glsl` / `.hlsl` line by line (a GPU may fuse
/// multiply-adds, so its last bits can differ). Assumes `|n| = 1` and checks nothing; for
/// other `n` it is the same polynomial as [`irradiance_l2_rgb`](crate::irradiance_l2_rgb)
/// at `n` as given. The result is irradiance: exit radiance of albedo `rho` is
/// `rho / pi * E` ([`lambert_exit_radiance`](crate::irradiance::exit_radiance)).
/// Cost: 6 products and a subtraction for the monomials, then 27 multiplications and 24
/// additions.
///
/// Accuracy: within 1e-12 of [`irradiance_l2_rgb`](crate::irradiance_l2_rgb) in f64 for
/// coefficients of order 1, 1e-5 relative to the size of the terms in f32
/// (`tests/shader.rs`).
///
/// ```
/// let mut light = [0.0f64; 27];
/// light[3] = 1.0; // red L11: E_r = A_hat_1 Y_{1,1}(n) = 2 c2 x
/// let e = spharm::format::eval_vec4x7(&spharm::format::pack_vec4x7(&light), [1.0, 0.0, 0.0]);
/// assert!((e[0] - 2.0 * 0.511_663_353_973_244_24).abs() < 1e-15);
/// ```
#[must_use]
#[inline]
pub fn eval_vec4x7<T: Real>(packed: &[[T; 4]; 7], n: [T; 3]) -> [T; 3] {
    let [ar, ag, ab, br, bg, bb, cc] = packed;
    let [x, y, z] = n;
    let nh = [x, y, z, T::ONE];
    let b = [x * y, y * z, z * z, z * x];
    let c = x * x - y * y;
    [
        dot4(ar, &nh) + dot4(br, &b) + cc[0] * c,
        dot4(ag, &nh) + dot4(bg, &b) + cc[1] * c,
        dot4(ab, &nh) + dot4(bb, &b) + cc[2] * c,
    ]
}

/// Evaluates the 3 x 4x4 matrix packing ([`pack_mat4x3`]) at a unit normal `n`, not
/// normalized and not checked (as the shader snippets, and as every `l2` fast path),
/// exactly as the snippets do: RGB irradiance `E_c = dot(n_h, M_c n_h)`, `n_h = (n, 1)`,
/// with `(M n_h)_i = dot(M[i], n_h)` over the rows of the row-major matrix.
///
/// The operations and their order match `sh9_irradiance_mat4x3` in
/// `examples/shaders/sh9_irradiance.glsl` / `.hlsl` line by line (the GPU reads columns
/// where this reads rows; `M` is symmetric, so they are the same numbers). Assumes
/// `|n| = 1` and checks nothing. The result is irradiance: exit radiance of albedo `rho`
/// is `rho / pi * E` ([`lambert_exit_radiance`](crate::irradiance::exit_radiance)).
/// Cost: 60 multiplications and 45 additions.
///
/// Accuracy: within 1e-12 of [`irradiance_l2_rgb`](crate::irradiance_l2_rgb) in f64 for
/// coefficients of order 1, 1e-5 relative to the size of the terms in f32
/// (`tests/shader.rs`).
///
/// ```
/// let mut light = [0.0f64; 27];
/// light[18 + 2] = 1.0; // blue L10: E_b = A_hat_1 Y_{1,0}(n) = 2 c2 z
/// let e = spharm::format::eval_mat4x3(&spharm::format::pack_mat4x3(&light), [0.0, 0.6, -0.8]);
/// assert!((e[2] + 0.8 * 2.0 * 0.511_663_353_973_244_24).abs() < 1e-15);
/// ```
#[must_use]
#[inline]
pub fn eval_mat4x3<T: Real>(m: &[[[T; 4]; 4]; 3], n: [T; 3]) -> [T; 3] {
    let [x, y, z] = n;
    let nh = [x, y, z, T::ONE];
    let form = |mc: &[[T; 4]; 4]| {
        let t = [
            dot4(&mc[0], &nh),
            dot4(&mc[1], &nh),
            dot4(&mc[2], &nh),
            dot4(&mc[3], &nh),
        ];
        dot4(&nh, &t)
    };
    [form(&m[0]), form(&m[1]), form(&m[2])]
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    // Each constant against its closed form, A_hat_l (crate::irradiance::lambert) times MATH.md's
    // normalization of MATH.md (26), and R&H's printed 6-digit values.
    #[test]
    fn constants_match_closed_forms() {
        let a = |l| crate::irradiance::lambert::<f64>(l).unwrap();
        let cases = [
            (
                C1,
                a(2) * 0.25 * libm::sqrt(15.0 / PI),
                libm::sqrt(15.0 * PI) / 16.0,
                0.429043,
            ),
            (
                C2,
                a(1) * 0.5 * 0.5 * libm::sqrt(3.0 / PI),
                libm::sqrt(3.0 * PI) / 6.0,
                0.511664,
            ),
            (
                C3,
                a(2) * 0.75 * libm::sqrt(5.0 / PI),
                3.0 * libm::sqrt(5.0 * PI) / 16.0,
                0.743125,
            ),
            (
                C4,
                a(0) * 0.5 * libm::sqrt(1.0 / PI),
                libm::sqrt(PI) / 2.0,
                0.886227,
            ),
            (
                C5,
                a(2) * 0.25 * libm::sqrt(5.0 / PI),
                libm::sqrt(5.0 * PI) / 16.0,
                0.247708,
            ),
        ];
        for (got, want, closed, paper) in cases {
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want,
                "{got} vs {want}"
            );
            assert!(
                (got - closed).abs() <= f64::EPSILON * want,
                "{got} vs {closed}"
            );
            // The paper's c3 is 1.1e-6 above the exact value.
            assert!((got - paper).abs() < 2e-6, "{got} vs {paper}");
        }
    }

    #[test]
    fn matrix_is_symmetric_and_equals_basis_form() {
        let light = [0.3f64, -1.2, 0.7, 0.25, -0.4, 0.9, 1.1, -0.6, 0.45];
        let m = irradiance_matrix(&light);
        let transpose: [[f64; 4]; 4] = core::array::from_fn(|i| core::array::from_fn(|j| m[j][i]));
        assert_eq!(m, transpose);
        let n = [0.48f64, -0.6, 0.64];
        let nh = [n[0], n[1], n[2], 1.0];
        let mut q = 0.0;
        for i in 0..4 {
            for j in 0..4 {
                q += nh[i] * m[i][j] * nh[j];
            }
        }
        let want = crate::irradiance(2, &light, n).unwrap();
        assert!((q - want).abs() < 1e-14, "{q} vs {want}");
    }
}
