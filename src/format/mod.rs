//! Coefficients in the forms real-time engines store and upload: Unity's
//! `SphericalHarmonicsL2` and its `unity_SH*` shader constants, three.js'
//! `SphericalHarmonics3`, the pre-scaled coefficients Filament's `cmgen` writes for its
//! shaders, and the Condon-Shortley basis of DirectX; plus the axis changes between their
//! frames ([`rotate::remap_axes`](crate::rotate::remap_axes), any band limit).
//!
//! ## spharm's side
//! Every conversion takes or returns l <= 2 RGB **lighting coefficients** `L_{l,m}` (the
//! radiance projected on spharm's real basis: no Condon-Shortley phase, ACN order),
//! planar as in [`irradiance_l2_rgb`](crate::irradiance_l2_rgb):
//! `[R_0..R_8, G_0..G_8, B_0..B_8]`, in a **right-handed frame with z up** (the pole of
//! spharm's angles). Each engine function maps that frame to the engine's (table below),
//! then changes basis and scale; the `from_*` function is its exact inverse up to
//! rounding. Coefficients already in an engine's axes (for example projected by
//! [`project_cubemap`](crate::project::cubemap) from the engine's own cube map, whose
//! directions are OpenGL's y-up ones) are first brought to z up with [`rotate::y_up_to_z_up`](crate::rotate::y_up_to_z_up) (or
//! [`rotate::remap_axes`](crate::rotate::remap_axes) with [`AxisMap::Z_UP_TO_Y_UP_LEFT`] for a left-handed engine).
//!
//! ## The formats
//! With `N_{l,m}` the constant of each basis polynomial (MATH.md (26): `1/2 sqrt(1/pi)`,
//! `1/2 sqrt(3/pi)`, `1/2 sqrt(15/pi)`, `1/4 sqrt(5/pi)` for `Y_{2,0} ~ 3z^2 - 1`,
//! `1/4 sqrt(15/pi)` for `Y_{2,2} ~ x^2 - y^2`) and `A_hat_l = (pi, 2 pi/3, pi/4)`
//! ([`lambert`](crate::irradiance::lambert)):
//!
//! | engine | frame (map from spharm's) | stored number per colour and `k` | layout | evaluates |
//! |---|---|---|---|---|
//! | Unity `SphericalHarmonicsL2` ([`to_unity`]) | left-handed y up ([`AxisMap::Z_UP_TO_Y_UP_LEFT`]) | `L_k N_k A_hat_l / pi` | `sh[rgb, k]`, planar | `E/pi` (`ShadeSH9`) |
//! | Unity `unity_SHAr..unity_SHC` ([`to_unity_shader`]) | the same | the polynomial's coefficients | 7 x `float4` | `E/pi` (`ShadeSH9`) |
//! | three.js `SphericalHarmonics3` ([`to_threejs`]) | right-handed y up ([`AxisMap::Z_UP_TO_Y_UP`]) | `L_k` (spharm's basis) | `coefficients[k].rgb`, interleaved | radiance (`getAt`), `E` (`getIrradianceAt`) |
//! | Filament `IndirectLight::irradiance`, `cmgen --sh-shader` ([`to_filament`]) | right-handed y up ([`AxisMap::Z_UP_TO_Y_UP`]) | `L_k N_k A_hat_l / pi` | `float3 sh[k]`, interleaved | `max(E/pi, 0)` |
//! | DirectX `XMSHEvalDirection`, D3DX, Sloan | the caller's (below) | `(-1)^m L_k` | ACN, one channel | radiance |
//!
//! `E` is the irradiance (MATH.md (17), [`irradiance_l2_rgb`](crate::irradiance_l2_rgb)); `E/pi`
//! is the exit radiance of a white Lambertian surface, which both Unity and Filament fold
//! into their coefficients.
//!
//! - **Unity.** `SphericalHarmonicsL2` holds 27 floats indexed `sh[rgb, k]` (k in ACN order
//!   with the basis polynomials `1, y, z, x, xy, yz, 3z^2 - 1, xz, x^2 - y^2`), each the
//!   coefficient of its *polynomial* in the irradiance over pi: Unity's SRP source undoes
//!   exactly this scaling (`SphericalHarmonicMath.UndoCosineRescaling`, constants
//!   `c0 = 1/2 sqrt(1/pi)`, `c1 = 1/3 sqrt(3/pi)`, `c2 = 1/8 sqrt(15/pi)`,
//!   `c3 = 1/16 sqrt(5/pi)`, `c4 = 1/16 sqrt(15/pi)`: `N_k A_hat_l / pi`, the signs in its
//!   table being those of its Condon-Shortley canonical form), and a uniform ambient colour
//!   `c` is `sh[rgb, 0] = c`. The shader constants are Unity's own packing of those numbers
//!   (SRP `SphericalHarmonicMath.PackCoefficients`, consumed by `ShadeSH9` in
//!   `UnityCG.cginc`): `SHA_c = (sh3, sh1, sh2, sh0 - sh6)`, `SHB_c = (sh4, sh5, 3 sh6, sh7)`,
//!   `SHC = (sh8_r, sh8_g, sh8_b, 1)`. That is exactly the layout of
//!   [`pack_vec4x7`] (`x, y, z, 1`; `xy, yz, z^2, zx`; `x^2 - y^2`),
//!   which returns `E` where `ShadeSH9` returns `E/pi`, and writes 0 where Unity writes 1
//!   in the unused `SHC.w`; [`to_unity_shader`] is `pack_vec4x7` of the lighting mapped to
//!   Unity's axes and divided by pi, with `SHC.w = 1`.
//! - **three.js.** `SphericalHarmonics3.getAt` evaluates `sum_k coefficients[k] N_k p_k(n)`
//!   with spharm's basis polynomials and signs (six-digit constants `0.282095`, `0.488603`,
//!   `1.092548`, `0.315392`, `0.546274`), and `LightProbeGenerator` fills the coefficients
//!   by projection, so they are radiance coefficients in spharm's basis; only the frame
//!   differs. `toArray()` / `fromArray()` order is interleaved `[k][rgb]`, which
//!   [`to_threejs`] writes.
//! - **Filament.** `cmgen --sh-shader` (and the array `IndirectLight::Builder::irradiance`
//!   expects) is `L^CS_k A^CS_k A_hat_l / pi` with Condon-Shortley coefficients `L^CS` and
//!   signed constants `A^CS` (`CubemapSH::preprocessSHForShader`); the two signs cancel,
//!   leaving the same numbers as Unity's, interleaved `float3 sh[9]`, evaluated by
//!   `Irradiance_SphericalHarmonics` in `light_indirect.fs` as `max(sum, 0)`. cmgen's plain
//!   `--sh` output (without `--sh-shader`) is the radiance `L^CS` in Filament's frame
//!   ([`to_condon_shortley`](crate::convention::to_condon_shortley) after [`rotate::z_up_to_y_up`](crate::rotate::z_up_to_y_up)), times
//!   `A_hat_l` with `--sh-irradiance`. The 2-band
//!   form is the first four entries.
//! - **DirectX.** `XMSHEvalDirection` (DirectXMath `SHMath/DirectXSH.cpp`,
//!   `sh_eval_basis_*`) and D3DX's `D3DXSHEvalDirection` evaluate the Condon-Shortley real
//!   basis in ACN order, polynomials in the direction's own `x, y, z` with z the pole, as
//!   spharm does; D3DX documents the angles as right-handed about z. So DirectX
//!   coefficients are spharm's through [`to_condon_shortley`](crate::convention::to_condon_shortley) /
//!   [`from_condon_shortley`](crate::convention::from_condon_shortley), any band limit, with no frame
//!   change; an application whose world is Direct3D's left-handed y up and whose spharm
//!   coefficients are z up maps first with [`rotate::remap_axes`](crate::rotate::remap_axes) and [`AxisMap::Z_UP_TO_Y_UP_LEFT`].
//!
//! ## Errors and accuracy
//! Every conversion checks its input first ([`Error::NonFinite`] for a NaN or infinite
//! entry; nothing is returned then), and returns [`Error::Overflow`] instead of an infinite
//! value when finite input converts to numbers beyond the type's range (the inverse
//! prescales reach 12.7, and the axis change, a rotation, refuses inputs above a tenth of
//! the largest finite value, as [`rotate::by_matrix`](crate::rotate::by_matrix) does at
//! lmax 2). The axis change is a rotation through
//! [`rotate`](crate::rotate::by_matrix)'s closed form for l <= 2 (a few ulp); each scale is one
//! multiplication by a correctly rounded constant. `tests/formats.rs` holds each engine's
//! own evaluation formula, re-implemented from its source, equal to spharm's at the mapped
//! directions, and every round trip equal to the identity to a few ulp.
//!
//! [`Error::NonFinite`]: crate::Error::NonFinite
//! [`Error::Overflow`]: crate::Error::Overflow

mod filament;
mod shader;
mod threejs;
mod unity;

pub use filament::{from_filament, to_filament};
pub use shader::{
    eval_mat4x3, eval_vec4x7, irradiance_matrices_rgb, irradiance_matrix, pack_mat4x3, pack_vec4x7,
};
pub use threejs::{from_threejs, to_threejs};
pub use unity::{from_unity, from_unity_shader, to_unity, to_unity_shader};

use crate::error::Error;
use crate::real::Real;
use crate::rotate::AxisMap;
use crate::rotate::axes::remap_axes_l2;

// The prescale `N_k A_hat_l / pi` of Unity's `SphericalHarmonicsL2` and Filament's shader
// coefficients, correctly rounded (17 digits; closed forms tested below and by mpmath in
// tests/data/generate_formats.py).
/// `1/2 sqrt(1/pi) * pi / pi = 1/(2 sqrt(pi))`: the basis constant itself.
const S0: f64 = crate::kernels::l2::C00;
/// `1/2 sqrt(3/pi) * (2/3) = 1/sqrt(3 pi)`
const S1: f64 = 0.325_735_007_935_279_95;
/// `1/2 sqrt(15/pi) * (1/4) = sqrt(15/pi)/8`
const S2: f64 = 0.273_137_107_648_019_77;
/// `1/4 sqrt(5/pi) * (1/4) = sqrt(5/pi)/16`
const S20: f64 = 0.078_847_891_313_130_002;
/// `1/4 sqrt(15/pi) * (1/4) = sqrt(15/pi)/16`
const S22: f64 = 0.136_568_553_824_009_90;

/// The prescale of ACN slot `k` (l <= 2).
const PRESCALE: [f64; 9] = [S0, S1, S1, S1, S2, S2, S20, S2, S22];

/// `1/pi`.
const FRAC_1_PI: f64 = core::f64::consts::FRAC_1_PI;

/// Checks that every coefficient is finite.
fn check_finite<T: Real>(v: &[T]) -> Result<(), Error> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

/// `v`, or [`Error::Overflow`] when a value is not finite (the inputs were).
fn in_range<T: Real, const N: usize>(v: [T; N]) -> Result<[T; N], Error> {
    crate::range::check(&v)?;
    Ok(v)
}

/// Applies an axis map to each channel of planar l <= 2 RGB lighting.
fn remap_rgb<T: Real>(map: AxisMap, light: &[T; 27]) -> Result<[T; 27], Error> {
    let mut out = [T::ZERO; 27];
    for (src, dst) in light.chunks_exact(9).zip(out.chunks_exact_mut(9)) {
        remap_axes_l2(2, map, src, dst)?;
    }
    Ok(out)
}

/// Planar `[c][k]` to interleaved `[k][c]`, scaling slot `k` by `scale[k]`.
fn interleave<T: Real>(planar: &[T; 27], scale: impl Fn(usize) -> T) -> [T; 27] {
    core::array::from_fn(|i| planar[9 * (i % 3) + i / 3] * scale(i / 3))
}

/// Interleaved `[k][c]` to planar `[c][k]`, dividing slot `k` by `scale[k]`.
fn deinterleave<T: Real>(interleaved: &[T; 27], scale: impl Fn(usize) -> T) -> [T; 27] {
    core::array::from_fn(|i| interleaved[3 * (i % 9) + i / 9] / scale(i % 9))
}

/// The prescale of slot `k` in `T`.
fn prescale<T: Real>(k: usize) -> T {
    T::from_f64(PRESCALE[k % 9])
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn prescale_matches_closed_forms() {
        let n = [
            0.5 * libm::sqrt(1.0 / PI),
            0.5 * libm::sqrt(3.0 / PI),
            0.5 * libm::sqrt(15.0 / PI),
            0.25 * libm::sqrt(5.0 / PI),
            0.25 * libm::sqrt(15.0 / PI),
        ];
        let a = |l| crate::irradiance::lambert::<f64>(l).unwrap() / PI;
        let want = [
            n[0] * a(0),
            n[1] * a(1),
            n[1] * a(1),
            n[1] * a(1),
            n[2] * a(2),
            n[2] * a(2),
            n[3] * a(2),
            n[2] * a(2),
            n[4] * a(2),
        ];
        for (k, (&got, want)) in PRESCALE.iter().zip(want).enumerate() {
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want,
                "k {k}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn prescale_is_correctly_rounded() {
        // mpmath's 50-digit values, rounded once (tests/data/generate_formats.py).
        let data = include_str!("../../tests/data/formats.txt");
        let mut seen = 0;
        for line in data.lines().filter(|l| l.starts_with("prescale ")) {
            let mut f = line.split_whitespace().skip(2);
            let k: usize = f.next().unwrap().parse().unwrap();
            let want: f64 = f.next().unwrap().parse().unwrap();
            assert_eq!(PRESCALE[k], want, "k {k}");
            seen += 1;
        }
        assert_eq!(seen, 9);
    }

    #[test]
    fn interleave_round_trips_exactly() {
        let planar: [f64; 27] = core::array::from_fn(|i| i as f64);
        let il = interleave(&planar, |_| 1.0);
        assert_eq!(il[0..6], [0.0, 9.0, 18.0, 1.0, 10.0, 19.0]);
        assert_eq!(deinterleave(&il, |_| 1.0), planar);
    }
}
