//! Texturing (3.8): texture objects and images, formats and uploads, sampling, environments.
//! Being built; not yet wired into the pipeline.
//!
//! One file per stage, in the order data flows:
//! - [`format`](mod@format): internal formats, their base formats, the texel store and the expansion to
//!   RGBA.
//! - [`upload`]: client image data to the store (glTexImage's unpacking) and back
//!   (glGetTexImage's packing).
//! - [`s3tc`]: the S3TC/DXTn block formats: decoding blocks into the store, a simple
//!   encoder for uploads of uncompressed data.
//! - [`object`]: texture objects, their images and parameters, image checks, completeness,
//!   mipmap generation.
//! - [`sample`]: wrap modes, filters, level selection, cube faces, depth comparison.
//! - [`fast`]: the integer sampler for 2D RGBA8 textures with the common wrap modes, used by
//!   the fast fragment texture stage.
//! - [`env`](mod@env): the texture environment functions, COMBINE included.
//!
//! Nothing here touches raw pointers: the C boundary turns client pointers into slices of the
//! length [`upload::client_extent`] computes.

pub mod env;
pub mod fast;
pub mod format;
pub mod object;
pub mod paletted;
pub mod s3tc;
pub mod sample;
pub mod upload;
