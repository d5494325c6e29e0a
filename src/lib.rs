//! # spharm: real spherical harmonics and SH lighting
//!
//! `#![no_std]`, allocation-free, `f32` and `f64` from one generic source, with a C ABI in
//! the companion `spharm-capi` crate (`include/spharm.h`). The mathematics, with every
//! formula numbered and its published source, is in `docs/MATH.md`.
//!
//! ## Conventions
//! - Direction `(x, y, z) = (sin t cos p, sin t sin p, cos t)`: `t` is the polar angle from
//!   +z in `[0, pi]`, `p` the azimuth.
//! - `P_l^m` carries the Condon-Shortley phase (`P_1^1 = -sqrt(1 - x^2)`), and so do the
//!   complex `Y_l^m` (MATH.md (4)); the **real basis does not**:
//!   `Y_{1,-1} = +sqrt(3/(4 pi)) y`, `Y_{1,1} = +sqrt(3/(4 pi)) x` (MATH.md (6)).
//!   DirectX's and Sloan's tables carry the phase into the real basis
//!   ([`convention::to_condon_shortley`] converts).
//! - The real basis is orthonormal on the sphere. Coefficients are in ACN order,
//!   `k = l^2 + l + m` ([`acn`]); bands `0..=lmax` take `(lmax+1)^2` slots ([`count`]).
//! - **Input rule.** Functions with `l1` or `l2` in their name that take a direction are
//!   the closed-form fast paths: they take a *unit* direction (any direction for the solid
//!   harmonics of [`basis::solid_l2_gradient`]) and check nothing (a non-unit input gives
//!   the polynomials evaluated as given); so do the shader-packing evaluators
//!   [`format::eval_vec4x7`] and [`format::eval_mat4x3`], which mirror the shader code.
//!   Functions whose name ends in `_unit` also take a unit direction: those that return a
//!   `Result` check that it is finite, the by-value `_const_unit` forms check nothing.
//!   Every other function normalizes any finite non-zero direction, and returns
//!   [`Error::ZeroVector`] or [`Error::NonFinite`] instead of a NaN.
//! - Functions return `Result<_, Error>` and write nothing on error.
//!
//! ## Map
//! | module | what |
//! | --- | --- |
//! | [`basis`] | the real basis: l <= 2 closed forms, const-generic `LMAX`, runtime `lmax`, batches, angle forms, gradients |
//! | [`legendre`] | `P_l^m` ([`legendre::plm`]), fully normalized `N_l^m` ([`legendre::nlm`]), complex `Y_l^m` ([`legendre::ylm`]) |
//! | [`coeffs`] | coefficient vectors [`Coeffs`], [`Channels`], [`Rgb`], `ShVec` (runtime band limit, feature `heapless`), and slice arithmetic |
//! | [`light`] | analytic lights (delta, cone, sphere, hemisphere, ambient), which **add** into coefficients |
//! | [`project`] | sampled projections (callback, samples, equirect, cube map), which **overwrite**; the streaming [`project::Accumulator`] |
//! | [`irradiance`](mod@irradiance) | Lambert `A_hat_l`, irradiance, Funk-Hecke convolution, zonal kernels, truncation error and the band choice |
//! | [`rotate`] | rotation by a matrix or about z, axis changes (y-up / z-up, any signed permutation) |
//! | [`convention`] | conversions to and from other SH conventions (CS phase, 4pi, Schmidt, unnormalized, SN3D, N3D) |
//! | [`format`] | engine formats (Unity, three.js, Filament) and the shader packings (7 x vec4, 3 x mat4) |
//! | [`window`] | windows against ringing (Hann, Lanczos, Cesaro) and the non-negative ones |
//! | [`product`] | products of SH functions (triple product) |
//! | [`reconstruct`] | extrema, Geomerics, ZH3, the dominant light |
//! | [`quadrature`] | Gauss-Legendre nodes |
//!
//! The everyday items are also at the root: [`eval`], [`eval_unit`], [`eval_const`],
//! [`eval_l2`], [`irradiance()`](fn@irradiance), [`irradiance_l2_rgb`], [`Coeffs`], [`Rgb`],
//! `ShVec` (feature `heapless`), [`Error`], [`Real`], [`acn`], [`count`], [`LMAX_LIMIT`].
//!
//! ## Cargo features
//! - `heapless` (default): `coeffs::ShVec`, coefficients of a band limit chosen at run time
//!   up to a compile-time capacity, in a `heapless::Vec`. Without it
//!   (`default-features = false`) the only dependency is `libm`.
//!
//! ```
//! // The nine l <= 2 coefficients of a directional light from +z, intensity 1 (MATH.md (20)):
//! let light: [f32; 9] = spharm::eval_const([0.0, 0.0, 1.0]).unwrap();
//! assert!((light[6] - 0.630_783_1).abs() < 1e-6); // Y_{2,0}(+z) = 1/2 sqrt(5/pi)
//! // Its irradiance at the normal +z:
//! let e = spharm::irradiance(2, &light, [0.0, 0.0, 1.0]).unwrap();
//! assert!(e > 0.0);
//! ```
//!
//! ## Accuracy
//! Against mpmath reference values (`tests/data/`, generator committed beside them), f64
//! results are within `1e-13` of the band norm `sqrt((2l+1)/(4 pi))` for l <= 64 and `1e-11`
//! for l <= 2048, at the poles too; no NaN or infinity for any band limit up to
//! [`LMAX_LIMIT`]. f32 results are within `2e-6` of the band norm for l <= 8 and `1e-5` for
//! l <= 64.
#![no_std]
#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![warn(clippy::all)]
// Constants are written with 17 significant digits (exact for f64) and shared by f32.
#![allow(clippy::excessive_precision)]

mod error;
mod index;
mod kernels;
mod range;
mod real;
mod trig;

pub mod basis;
pub mod coeffs;
pub mod convention;
pub mod format;
pub mod irradiance;
pub mod legendre;
pub mod light;
pub mod product;
pub mod project;
pub mod quadrature;
pub mod reconstruct;
pub mod rotate;
pub mod window;

pub use basis::{eval, eval_const, eval_l2, eval_unit};
#[cfg(feature = "heapless")]
pub use coeffs::ShVec;
pub use coeffs::{Channels, Coeffs, Rgb};
pub use error::Error;
pub use index::{LMAX_LIMIT, Order, acn, count, degree_order};
pub use irradiance::{eval as irradiance, l2_rgb as irradiance_l2_rgb};
pub use real::Real;

/// The largest `|angle|` in radians that the functions taking an angle of any size accept
/// ([`rotate::about_z`], [`legendre::ylm`]): `2^20 pi/2`, about `1.6e6`. Beyond it they
/// return [`Error::Domain`]; reduce such an angle modulo `2 pi` first. Below it the sine
/// and cosine are reduced in a few steps (Cody and Waite), within 2 ulp, without the
/// large-argument reduction whose tables cost several hundred bytes of stack on
/// microcontrollers.
pub const ANGLE_MAX: f64 = trig::BOUND;

/// Pages for each kind of user, from `docs/`: their Rust code blocks are doctests.
pub mod guide {
    #[doc = include_str!("../docs/firmware.md")]
    pub mod firmware {}

    #[cfg(feature = "heapless")]
    #[doc = include_str!("../docs/rust-engine.md")]
    pub mod rust_engine {}
}

/// Items public only for the C ABI crate (`spharm-capi`), which checks its pointers before
/// it calls them, and instantiates the lane kernels a second time with AVX2 enabled. Not a
/// stable API.
#[doc(hidden)]
pub mod internal {
    pub use crate::basis::gradient::{gradient_in_range, solid_in_range};
    pub use crate::basis::{OneDirection, unit_into};
    pub use crate::coeffs::{add_fits, lerp_fits};
    pub use crate::irradiance::convolve::zonal_coeffs_into;
    pub use crate::irradiance::{
        batch_slots as irradiance_batch_slots, eval_batch_into as irradiance_batch_into,
        eval_batch_with as irradiance_batch_with,
    };
    pub use crate::product::in_range as multiply_in_range;
    pub use crate::project::accumulate::accumulate_finish;
    pub use crate::project::cubemap::cubemap_into as project_cubemap_into;
    pub use crate::project::equirect::equirect_into as project_equirect_into;
    pub use crate::project::function::function_into as project_fn_into;
    pub use crate::project::samples::samples_into as project_samples_into;
    pub use crate::rotate::{in_range as rotate_in_range, z_in_range as rotate_z_in_range};

    /// The lane kernels.
    pub mod kernels {
        pub use crate::kernels::l2::*;
        pub use crate::kernels::lanes::*;
        pub use crate::kernels::{lane, tile};

        /// The l <= 2 lane kernels the C ABI instantiates with its AVX2 lanes.
        pub mod l2_lanes {
            pub use crate::kernels::l2_lanes::{all_ordinary, rows_normalized};
        }
    }
}

/// The README's Rust code, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
