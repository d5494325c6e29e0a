//! Reconstructions that never go negative, or fit in fewer floats (MATH.md §17, §18).
//!
//! Conventions as everywhere in spharm (MATH.md §1): coefficients `c_{l,m}` in the orthonormal
//! real basis without Condon-Shortley phase, ACN order `k = l^2 + l + m`, direction
//! `(x, y, z) = (sin t cos p, sin t sin p, cos t)`, so band 1 is `sqrt(3/(4 pi))
//! (c_{1,1} x + c_{1,-1} y + c_{1,0} z)`. Irradiance is that of [`irradiance`]:
//! `E(n) = sum A_hat_l L_{l,m} Y_{l,m}(n)` (`A_hat = pi, 2 pi/3, pi/4, ...`). RGB lighting
//! is planar (`[R_0.., G_0.., B_0..]`), as [`irradiance_l2_rgb`].
//!
//! - [`minimum`], [`maximum`]: the extrema of an expansion over the sphere. Exact for
//!   `lmax <= 2`, where `f(n) = c + b . n + n^T Q n` on the sphere and the extremum is a
//!   trust-region subproblem (symmetric 3x3 eigen-decomposition and a secular equation;
//!   Moré & Sorensen 1983). A documented grid-and-refine search for `3 <= lmax <= 64`.
//! - [`window::non_negative`](crate::window::non_negative): the least-blurring Cesaro window that makes an expansion
//!   non-negative (or at least a floor) everywhere: Sloan, "Deringing Spherical Harmonics",
//!   SIGGRAPH Asia 2017 Technical Briefs.
//! - [`geomerics_irradiance`], [`geomerics_radiance`]: Hazel's non-linear, never-negative
//!   reconstruction from l <= 1 coefficients (Geomerics / Enlighten; G. Hazel,
//!   "Reconstructing diffuse lighting from spherical harmonic data", 2017).
//! - [`Zh3`], [`zh3_fit`], [`zh3_fit_axis`], [`zh3_fit_rgb`]: l <= 1 plus one zonal l = 2
//!   coefficient about an axis, 5 floats per channel (plus a shared axis) instead of 9
//!   (Roughton, Sloan, Silvennoinen, Iwanicki & Shirley, "ZH3: Quadratic Zonal Harmonics",
//!   i3D 2024 / PACMCGIT 7(1)).
//! - [`dominant_light`]: direction and colour of the directional light that best explains
//!   the coefficients (Sloan, "Stupid Spherical Harmonics (SH) Tricks", GDC 2008).
//!
//! Everything is computed in f64 and rounded once to `T`; nothing allocates, and the stack
//! holds at most a few hundred bytes.
//!
//! [`irradiance`]: fn@crate::irradiance
//! [`irradiance_l2_rgb`]: crate::irradiance_l2_rgb

mod dominant;
mod geomerics;
pub(crate) mod minimum;
pub(crate) mod search;
mod zh3;

pub use dominant::{DominantLight, REC709_LUMA, dominant_light};
pub use geomerics::{geomerics_irradiance, geomerics_radiance};
pub use minimum::{EXTREMUM_LMAX, Extremum, maximum, minimum};
pub use zh3::{Zh3, zh3_fit, zh3_fit_axis, zh3_fit_rgb};
