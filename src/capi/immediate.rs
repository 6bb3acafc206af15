//! glBegin/glEnd and the core of the attribute commands (the many typed variants are in
//! the generated `attrib_gen.rs` and call the functions here).

use super::{with_ctx, with_ctx_outside};
use crate::gl::*;

/// Vertices collected before independent primitives are sent on without waiting for glEnd
/// (divisible by 1, 2, 3 and 4, so no primitive is split); keeps the batch in cache.
const CHUNK: usize = 1020;

pub(crate) fn vertex(x: f32, y: f32, z: f32, w: f32) {
    with_ctx(|c| {
        let Some(mode) = c.begin_mode else { return };
        c.batch.pos.push([x, y, z, w]);
        c.batch.color.push(c.state.current_color);
        if c.capture_fog_coord {
            c.batch.fog_coord.push(c.state.current_fog_coord);
        }
        if c.capture_normal {
            c.batch.normal.push(c.state.current_normal);
        }
        if c.capture_edge_flag {
            c.batch.edge.push(c.state.current_edge_flag);
        }
        if c.capture_texcoord {
            c.batch.texcoord.push(c.state.current_texcoord[0]);
        }
        if c.batch.len() >= CHUNK && matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS) {
            c.end_primitive(mode);
        }
    })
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
        // State cannot change inside glBegin/glEnd, so which attributes the draw needs is
        // known now.
        c.capture_fog_coord = c.state.caps.get(GL_FOG) && c.state.fog_coord_src == GL_FOG_COORDINATE;
        c.capture_normal = c.state.caps.get(GL_LIGHTING);
        c.capture_edge_flag = c.state.polygon_mode != [GL_FILL, GL_FILL];
        c.capture_texcoord = crate::capi::texture::enabled_target(c).is_some();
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
