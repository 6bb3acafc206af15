//! glBegin/glEnd and the core of the attribute commands (the many typed variants are in
//! the generated `attrib_gen.rs` and call the functions here).

use super::{with_ctx, with_ctx_list, with_ctx_outside};
use crate::context::list::{Attr, Op};
use crate::gl::*;

/// glVertex. The common path (this thread holds the fast slot, no list is being compiled)
/// makes no call before the vertex is stored, so its floats stay in registers; the other
/// paths are out of line and take the floats as arguments (kept live across the calls they
/// make, the entry points had spilled them to the stack at every call).
pub(crate) fn vertex(x: f32, y: f32, z: f32, w: f32) {
    let h = super::fast_handle();
    if h.is_null() {
        return vertex_elsewhere(x, y, z, w);
    }
    super::with_handle(h, |c| {
        if c.lists.compiling.is_some() {
            return compile_vertex(c, [x, y, z, w]);
        }
        if !c.push_vertex_fast([x, y, z, w]) {
            emit_vertex_slow(c, x, y, z, w)
        }
    })
}

/// glVertex between glBegin and glEnd when the fast push does not apply (other attributes
/// captured, storage to grow, a chunk to send on, or outside glBegin/glEnd): out of line,
/// so the common path is a leaf that saves no registers.
#[cold]
#[inline(never)]
fn emit_vertex_slow(c: &mut crate::context::Context, x: f32, y: f32, z: f32, w: f32) {
    c.emit_vertex([x, y, z, w])
}

/// glVertex through the thread-local slot.
#[cold]
#[inline(never)]
fn vertex_elsewhere(x: f32, y: f32, z: f32, w: f32) {
    with_ctx(|c| {
        if !c.record(|| Op::Vertex([x, y, z, w])) {
            c.emit_vertex([x, y, z, w])
        }
    })
}

/// glVertex while a display list is compiled.
#[cold]
#[inline(never)]
fn compile_vertex(c: &mut crate::context::Context, pos: [f32; 4]) {
    if !c.record(|| Op::Vertex(pos)) {
        c.emit_vertex(pos)
    }
}

/// A current-attribute command: recorded as data in a display list, so that glBegin/glEnd
/// blocks compile to vertex arrays. Inlined (with `set_attr`) into each entry point, so the
/// values reach the current attribute from registers (see `Context::emit_vertex`).
///
/// `make` builds the attribute: each command passes its own closure, so each gets its own
/// copy of this code with the attribute kind known (one shared copy dispatched on the kind
/// at run time and read the floats back whole from the four stores that built them).
#[inline(always)]
fn attr(make: impl Fn() -> Attr) {
    with_ctx(|c| {
        let a = make();
        if !c.record(|| Op::Attr(a)) {
            c.set_attr(a)
        }
    })
}

/// glColor, on the common path with no call before the color is stored (as [`vertex`]).
pub(crate) fn color(r: f32, g: f32, b: f32, a: f32) {
    let h = super::fast_handle();
    if h.is_null() {
        return color_elsewhere(r, g, b, a);
    }
    super::with_handle(h, |c| {
        if c.lists.compiling.is_some() {
            return compile_attr(c, Attr::Color([r, g, b, a]));
        }
        c.set_attr(Attr::Color([r, g, b, a]))
    })
}

/// glColor through the thread-local slot.
#[cold]
#[inline(never)]
fn color_elsewhere(r: f32, g: f32, b: f32, a: f32) {
    attr(|| Attr::Color([r, g, b, a]))
}

/// A current-attribute command while a display list is compiled.
#[cold]
#[inline(never)]
fn compile_attr(c: &mut crate::context::Context, a: Attr) {
    if !c.record(|| Op::Attr(a)) {
        c.set_attr(a)
    }
}

/// glNormal, on the common path with no call before the normal is stored (as [`vertex`]).
pub(crate) fn normal(x: f32, y: f32, z: f32) {
    let h = super::fast_handle();
    if h.is_null() {
        return normal_elsewhere(x, y, z);
    }
    super::with_handle(h, |c| {
        if c.lists.compiling.is_some() {
            return compile_attr(c, Attr::Normal([x, y, z]));
        }
        c.set_attr(Attr::Normal([x, y, z]))
    })
}

/// glNormal through the thread-local slot.
#[cold]
#[inline(never)]
fn normal_elsewhere(x: f32, y: f32, z: f32) {
    attr(|| Attr::Normal([x, y, z]))
}

pub(crate) fn tex_coord(s: f32, t: f32, r: f32, q: f32) {
    attr(|| Attr::TexCoord(0, [s, t, r, q]))
}

/// glMultiTexCoord: the current coordinates of unit `target - GL_TEXTURE0`.
pub(crate) fn multi_tex_coord(target: GLenum, s: f32, t: f32, r: f32, q: f32) {
    match crate::context::texture::unit_index(target) {
        Some(u) => attr(|| Attr::TexCoord(u as u8, [s, t, r, q])),
        None => with_ctx_list(|c| c.set_error(GL_INVALID_ENUM)),
    }
}

/// glSecondaryColor: the current secondary color (2.7). Its alpha is unused by the color
/// sum (3.9); it reads back as 1, as in Mesa.
pub(crate) fn secondary_color(r: f32, g: f32, b: f32) {
    attr(|| Attr::Secondary([r, g, b, 1.0]))
}

/// glFogCoord.
pub(crate) fn fog_coord(f: f32) {
    attr(|| Attr::FogCoord(f))
}

/// glEdgeFlag.
pub(crate) fn edge_flag(flag: bool) {
    attr(|| Attr::EdgeFlag(flag))
}

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    with_ctx(|c| {
        if !c.record(|| Op::Begin(mode)) {
            c.begin(mode)
        }
    })
}

#[no_mangle]
pub extern "C" fn glEnd() {
    with_ctx(|c| {
        if !c.record(|| Op::End) {
            c.end()
        }
    })
}

/// glFlush and glFinish both complete rendering and update the caller's buffer: the
/// rasterizer runs synchronously, so there is nothing more for glFinish to wait for.
#[no_mangle]
pub extern "C" fn glFlush() {
    with_ctx_outside(|c| {
        c.state_command();
        c.finish();
        crate::glx::after_flush()
    })
}

#[no_mangle]
pub extern "C" fn glFinish() {
    with_ctx_outside(|c| {
        c.state_command();
        c.finish();
        crate::glx::after_flush()
    });
    // SOFTGL_PROFILE's frames end here.
    if crate::raster::profile::enabled() {
        crate::raster::profile::frame_end();
    }
}
