//! glBegin/glEnd and the core of the attribute commands (the many typed variants are in
//! the generated `attrib_gen.rs` and call the functions here).

use super::{with_ctx, with_ctx_outside};
use crate::gl::*;

pub(crate) fn vertex(x: f32, y: f32, z: f32, w: f32) {
    with_ctx(|c| c.emit_vertex([x, y, z, w]))
}

pub(crate) fn color(r: f32, g: f32, b: f32, a: f32) {
    with_ctx(|c| {
        c.state.current_color = [r, g, b, a];
        if c.state.caps.get(GL_COLOR_MATERIAL) && c.begin_mode.is_none() {
            c.track_color_material();
        }
    })
}

pub(crate) fn normal(x: f32, y: f32, z: f32) {
    with_ctx(|c| c.state.current_normal = [x, y, z])
}

pub(crate) fn tex_coord(s: f32, t: f32, r: f32, q: f32) {
    with_ctx(|c| c.state.current_texcoord[0] = [s, t, r, q])
}

/// glMultiTexCoord: the current coordinates of unit `target - GL_TEXTURE0`.
pub(crate) fn multi_tex_coord(target: GLenum, s: f32, t: f32, r: f32, q: f32) {
    with_ctx(|c| match crate::context::texture::unit_index(target) {
        Some(u) => c.state.current_texcoord[u] = [s, t, r, q],
        None => c.set_error(GL_INVALID_ENUM),
    })
}

/// glSecondaryColor: the current secondary color (2.7). Its alpha is unused by the color
/// sum (3.9); it reads back as 1, as in Mesa.
pub(crate) fn secondary_color(r: f32, g: f32, b: f32) {
    with_ctx(|c| c.state.current_secondary_color = [r, g, b, 1.0])
}

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    with_ctx(|c| {
        if c.begin_mode.is_some() {
            return c.set_error(GL_INVALID_OPERATION);
        }
        if mode > GL_POLYGON {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.batch.clear();
        c.begin_capture();
        c.begin_mode = Some(mode);
    })
}

#[no_mangle]
pub extern "C" fn glEnd() {
    with_ctx(|c| match c.begin_mode.take() {
        None => c.set_error(GL_INVALID_OPERATION),
        Some(mode) => {
            c.end_primitive(mode);
            c.track_color_material();
        }
    })
}

/// glFlush and glFinish both complete rendering and update the caller's buffer: the
/// rasterizer runs synchronously, so there is nothing more for glFinish to wait for.
#[no_mangle]
pub extern "C" fn glFlush() {
    with_ctx_outside(|c| c.finish())
}

#[no_mangle]
pub extern "C" fn glFinish() {
    with_ctx_outside(|c| c.finish())
}
