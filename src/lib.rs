//! softgl: OpenGL 1.x on a software rasterizer, exported as a C ABI with Mesa's OSMesa API
//! (and GLX, EGL and GLUT beside it).
//!
//! For Rust programs the public surface is three modules:
//! - [`api`]: the safe entry: a [`Context`](api::Context) that owns its buffer, images read
//!   back, safe forms of the calls that take pointers, GL objects dropped with their owner.
//! - [`capi`]: the C entry points (`glClear`, `OSMesaCreateContextExt`, ...), callable from
//!   Rust; those that read or keep a pointer are `unsafe fn`.
//! - [`gl`]: the GL types and enums.
//!
//! ```
//! use softgl::api::{Context, ContextOptions};
//! use softgl::{capi::*, gl::*};
//! let mut ctx = Context::new(32, 32, ContextOptions::default()).unwrap();
//! ctx.make_current().unwrap();
//! glClearColor(1.0, 0.0, 0.0, 1.0);
//! glClear(GL_COLOR_BUFFER_BIT);
//! glColor3f(0.0, 1.0, 0.0);
//! glBegin(GL_TRIANGLES);
//! glVertex2f(-1.0, -1.0);
//! glVertex2f(3.0, -1.0);
//! glVertex2f(-1.0, 3.0);
//! glEnd();
//! assert_eq!(ctx.read_image().get_pixel(16, 16).0, [0, 255, 0, 255]);
//! ```
//!
//! Everything else is internal (`pub(crate)`), one module per pipeline stage in the order
//! data flows (docs/ARCHITECTURE.md): `context` (GL state, errors, matrix stacks, queries) ->
//! `vertex` (batches, transform, lighting, assembly, homogeneous clipping) -> `raster`
//! (fixed-point setup, tile binning, coverage) -> `fragment` (the per-fragment stage list
//! chosen from the enabled state) -> `texture` and `framebuffer` (storage, clears, reads, the
//! copy to the caller's buffer) -> `pixel` (client pixel layout and transfer) -> `base`
//! (what every stage shares); `glx` and `egl` beside `capi`.
#![warn(unsafe_op_in_unsafe_fn)]
// `x.max(lo).min(hi)` is used on purpose instead of `clamp`: it maps NaN to a bound, so no NaN
// from degenerate input reaches the framebuffer.
#![allow(clippy::manual_clamp)]
// `!(x > 0.0)` is the NaN-rejecting form of a range check (GL must not accept NaN sizes).
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod api;
pub(crate) mod base;
pub mod capi;
pub(crate) mod context;
pub(crate) mod egl;
pub(crate) mod fragment;
pub(crate) mod framebuffer;
pub mod gl;
pub(crate) mod glx;
pub(crate) mod pixel;
pub(crate) mod raster;
#[cfg(test)]
mod test_rng;
pub(crate) mod texture;
pub(crate) mod vertex;
