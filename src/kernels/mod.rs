//! Kernels vectorized across directions (SIMD lanes hold directions, not coefficients),
//! shared by [`basis`](crate::basis) and [`irradiance`](crate::irradiance): the bottom of
//! the module graph, above only the scalar type, the indexing and the recurrence tables.
//!
//! Every kernel is arithmetic over `T` and lane vectors, marked `#[inline(always)]`, and
//! checks nothing: the entry points validate first. The C ABI instantiates them a second
//! time under `#[target_feature(enable = "avx2,fma")]`, with its own AVX2 lane vectors.
//!
//! - [`l2`]: bands `l <= 2` (closed forms), rows, planes and RGB irradiance;
//! - [`l2_lanes`]: the same closed forms in lane vectors (the irradiance polynomial and the
//!   normalizing rows), equal to them bit for bit;
//! - [`lane`]: the lane-vector trait the kernels are written over, and its array form;
//! - [`tile`]: the recurrence for `3 <= lmax <= 64`, band by band over a stack tile of
//!   lanes, transposed into rows, with `eval`'s arithmetic (rows equal bit for bit);
//! - [`lanes`]: the column-by-column lane recurrence of the previous batch path.

pub mod l2;
pub mod l2_lanes;
pub mod lane;
pub mod lanes;
pub mod tile;
