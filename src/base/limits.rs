//! Implementation limits and batch sizes that more than one stage builds on.

/// GL_MAX_TEXTURE_UNITS.
pub const MAX_UNITS: usize = 4;

/// Largest aliased line width and point size (GL_ALIASED_LINE_WIDTH_RANGE and
/// GL_ALIASED_POINT_SIZE_RANGE upper ends; sizes above are clamped).
pub const MAX_LINE_WIDTH: i32 = 255;
pub const MAX_POINT_SIZE: i32 = 255;

/// Independent primitives go to the vertex stage every this many vertices (divisible by 1, 2,
/// 3 and 4, so no primitive is split), which keeps the batch in cache.
pub const EMIT_CHUNK: usize = 1020;
