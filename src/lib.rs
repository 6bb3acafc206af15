//! softgl: OpenGL 1.x on a software rasterizer, exported as a C ABI with Mesa's OSMesa API.
//!
//! The pipeline, in the order data flows (see docs/ARCHITECTURE.md):
//! - [`capi`]: the C entry points. Thin: convert arguments, check the errors that do not need
//!   state, call into the current [`context::Context`].
//! - [`context`]: GL state, errors, matrix stacks, queries.
//! - [`vertex`]: immediate-mode batches, transform, primitive assembly, homogeneous clipping.
//! - [`raster`]: triangle/line/point setup in fixed point, tile binning, coverage.
//! - [`fragment`]: the per-fragment stage list chosen from the enabled state.
//! - [`framebuffer`]: color/depth/stencil storage, clears, pixel reads, the copy to the
//!   caller's OSMesa buffer.
//! - [`pixel`]: client pixel layout (glPixelStore) and pixel transfer, below texture and
//!   framebuffer.
//! - [`api`]: a safe Rust entry for Rust programs.
//! - [`base`]: what every stage shares (pixel geometry, limits, CPU features), below them all.
#![warn(unsafe_op_in_unsafe_fn)]
// `x.max(lo).min(hi)` is used on purpose instead of `clamp`: it maps NaN to a bound, so no NaN
// from degenerate input reaches the framebuffer.
#![allow(clippy::manual_clamp)]
// `!(x > 0.0)` is the NaN-rejecting form of a range check (GL must not accept NaN sizes).
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod api;
pub mod base;
pub mod capi;
pub mod context;
pub mod egl;
pub mod fragment;
pub mod framebuffer;
pub mod gl;
pub mod glx;
pub mod pixel;
pub mod raster;
#[cfg(test)]
mod test_rng;
pub mod texture;
pub mod vertex;
