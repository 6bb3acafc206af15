//! Vertex arrays (2.8): the array pointers, client-state enables, and the commands that
//! transfer array elements (glArrayElement, glDrawArrays, glDrawElements,
//! glDrawRangeElements, glMultiDraw*, glInterleavedArrays). Elements go through the same
//! path as immediate mode (2.8: "as if" the corresponding commands were issued).
//!
//! Client memory: the application guarantees that every element a draw references lies in
//! memory it owns (2.8); softgl reads those elements, and for glDrawElements with a dense
//! index set (max - min < 2 count + 64) every element from the smallest index to the
//! largest, as Mesa does. Reads from buffer objects are bounds-checked (GL_INVALID_OPERATION,
//! nothing drawn).

use super::{with_ctx, with_ctx_outside};
use crate::context::arrays::{ArrayState, ClientArray};
use crate::context::list::{Attr, Block, Op};
use crate::context::Context;
use crate::gl::*;
use std::ffi::c_void;
use std::sync::Arc;

/// Sets one array's pointer state (2.8); false (with the error set) when an argument is bad.
pub(super) fn set_pointer(
    c: &mut Context,
    which: GLenum,
    size: i32,
    ty: GLenum,
    stride: i32,
    ptr: *const c_void,
) -> bool {
    let (sizes, types): (&[i32], &[GLenum]) = if c.api == crate::context::Api::Es1 {
        // OpenGL ES 1.1 table 2.4 (as Mesa's ES1): GL_FIXED (s15.16, never normalized) and
        // GL_FLOAT everywhere, the integer types each array keeps, colors of 4 components.
        match which {
            GL_VERTEX_ARRAY | GL_TEXTURE_COORD_ARRAY => (&[2, 3, 4], &[GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT]),
            GL_NORMAL_ARRAY => (&[3], &[GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT]),
            GL_COLOR_ARRAY => (&[4], &[GL_UNSIGNED_BYTE, GL_FIXED, GL_FLOAT]),
            GL_POINT_SIZE_ARRAY_OES => (&[1], &[GL_FIXED, GL_FLOAT]),
            // Desktop-only arrays have no ES entry point; nothing reaches here for them.
            _ => (&[], &[]),
        }
    } else {
        set_pointer_gl_formats(which)
    };
    if !sizes.contains(&size) || stride < 0 {
        c.set_error(GL_INVALID_VALUE);
        return false;
    }
    if !types.contains(&ty) {
        c.set_error(GL_INVALID_ENUM);
        return false;
    }
    let buffer = c.state().arrays.array_buffer;
    let es = c.api == crate::context::Api::Es1;
    if let Some(a) = c.arrays_mut().by_cap_api(which, es) {
        // With an array buffer bound, the pointer is an offset into it (2.9).
        *a = ClientArray { enabled: a.enabled, size, ty, stride, ptr: ptr as usize, buffer, count: a.count };
    }
    true
}

/// The sizes and types OpenGL 1.5's pointer commands accept (2.8, table 2.4).
fn set_pointer_gl_formats(which: GLenum) -> (&'static [i32], &'static [GLenum]) {
    match which {
        GL_VERTEX_ARRAY => (&[2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        GL_NORMAL_ARRAY => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        GL_COLOR_ARRAY | GL_SECONDARY_COLOR_ARRAY => (
            if which == GL_COLOR_ARRAY { &[3, 4] } else { &[3] },
            &[GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE],
        ),
        GL_INDEX_ARRAY => (&[1], &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        GL_TEXTURE_COORD_ARRAY => (&[1, 2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        GL_EDGE_FLAG_ARRAY => (&[1], &[GL_UNSIGNED_BYTE]),
        _ => (&[1], &[GL_FLOAT, GL_DOUBLE]), // GL_FOG_COORDINATE_ARRAY
    }
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glVertexPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_VERTEX_ARRAY, size, ty, stride, ptr))
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_NORMAL_ARRAY, 3, ty, stride, ptr))
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_COLOR_ARRAY, size, ty, stride, ptr))
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glSecondaryColorPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_SECONDARY_COLOR_ARRAY, size, ty, stride, ptr))
}

/// Color-index arrays are state only (color-index mode is out of scope).
/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glIndexPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_INDEX_ARRAY, 1, ty, stride, ptr))
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glTexCoordPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_TEXTURE_COORD_ARRAY, size, ty, stride, ptr))
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_EDGE_FLAG_ARRAY, 1, GL_UNSIGNED_BYTE, stride, ptr))
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glFogCoordPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| _ = set_pointer(c, GL_FOG_COORDINATE_ARRAY, 1, ty, stride, ptr))
}

fn client_state(cap: GLenum, on: bool) {
    with_ctx_outside(|c| {
        let es = c.api == crate::context::Api::Es1;
        match c.arrays_mut().by_cap_api(cap, es) {
            Some(a) => a.enabled = on,
            None => c.set_error(GL_INVALID_ENUM),
        }
    })
}

#[no_mangle]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    client_state(cap, true)
}

#[no_mangle]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    client_state(cap, false)
}

/// Component k of element i as f32; `norm` maps integer types to [0,1] / [-1,1] (table 2.9).
///
/// # Safety
/// The element must lie in memory the application provides (2.8).
unsafe fn read(a: &ClientArray, i: usize, k: usize, norm: bool) -> f32 {
    let p = a.element(i) + k * ClientArray::type_size(a.ty);
    // SAFETY: per this function's contract.
    unsafe {
        match a.ty {
            GL_BYTE => {
                let v = std::ptr::read_unaligned(p as *const i8) as f32;
                if norm {
                    (2.0 * v + 1.0) / 255.0
                } else {
                    v
                }
            }
            GL_UNSIGNED_BYTE => {
                let v = std::ptr::read_unaligned(p as *const u8) as f32;
                if norm {
                    v / 255.0
                } else {
                    v
                }
            }
            GL_SHORT => {
                let v = std::ptr::read_unaligned(p as *const i16) as f32;
                if norm {
                    (2.0 * v + 1.0) / 65535.0
                } else {
                    v
                }
            }
            GL_UNSIGNED_SHORT => {
                let v = std::ptr::read_unaligned(p as *const u16) as f32;
                if norm {
                    v / 65535.0
                } else {
                    v
                }
            }
            GL_INT => {
                let v = std::ptr::read_unaligned(p as *const i32) as f64;
                if norm {
                    ((2.0 * v + 1.0) / 4294967295.0) as f32
                } else {
                    v as f32
                }
            }
            GL_UNSIGNED_INT => {
                let v = std::ptr::read_unaligned(p as *const u32) as f64;
                if norm {
                    (v / 4294967295.0) as f32
                } else {
                    v as f32
                }
            }
            GL_DOUBLE => std::ptr::read_unaligned(p as *const f64) as f32,
            // OpenGL ES's s15.16 fixed point (only ES contexts accept it): x / 65536, exact
            // in f64 and rounded once to f32; never normalized (ES 1.1 2.8).
            GL_FIXED => (std::ptr::read_unaligned(p as *const i32) as f64 / 65536.0) as f32,
            _ => std::ptr::read_unaligned(p as *const f32),
        }
    }
}

/// The first `out.len()` components of element i (at most the array's size), with one address
/// computation and one type dispatch for GL_FLOAT arrays (the common case of a draw's
/// per-element loop); other types go through [`read`].
///
/// # Safety
/// As [`read`].
#[inline]
unsafe fn read_into(a: &ClientArray, i: usize, out: &mut [f32], norm: bool) {
    let n = out.len().min(a.size.max(0) as usize);
    if a.ty == GL_FLOAT {
        let p = a.element(i) as *const f32;
        for (k, o) in out[..n].iter_mut().enumerate() {
            // SAFETY: per this function's contract (component k < size of element i).
            *o = unsafe { std::ptr::read_unaligned(p.add(k)) };
        }
    } else {
        for (k, o) in out[..n].iter_mut().enumerate() {
            // SAFETY: as above.
            *o = unsafe { read(a, i, k, norm) };
        }
    }
}

/// The arrays of a draw that reads elements 0..=max_index, with buffer-object offsets turned
/// into addresses. An enabled array in a buffer object must hold every element the draw
/// reads, and the buffer must not be mapped: otherwise GL_INVALID_OPERATION and no draw, so
/// softgl never reads outside a store it owns. Client-memory arrays are the application's
/// responsibility (2.8), as in every GL.
///
/// An enabled client array whose pointer is NULL is never read (no program can mean it, and
/// Mesa would fault), and with `used_only` (a draw executed now, in GL_RENDER or feedback
/// mode) neither is one the current state does not consume: a normal array with lighting off
/// and no texture generation from normals, texture coordinates of a disabled unit, the
/// secondary color with color sum off, fog coordinates with another fog source, edge flags
/// with both polygon modes GL_FILL, color indices. Array draws leave the current attributes
/// as they were, so those values could have no effect; display lists (replayed in any
/// state) and glArrayElement (which sets the current attributes) take every enabled array.
fn resolve(c: &Context, max_index: usize, used_only: bool) -> Result<ArrayState, GLenum> {
    let mut ar = c.state().arrays.clone();
    if used_only {
        let u = c.used_attributes();
        ar.normal.enabled &= u.normal;
        ar.edge_flag.enabled &= u.edge_flag;
        ar.secondary_color.enabled &= u.secondary;
        ar.fog_coord.enabled &= u.fog_coord;
        ar.index.enabled = false;
        for (t, used) in ar.texcoords.iter_mut().zip(u.texcoord) {
            t.enabled &= used;
        }
    }
    for a in ar.each_mut() {
        if a.enabled && a.buffer == 0 && a.ptr == 0 {
            a.enabled = false;
        }
        if !a.enabled || a.buffer == 0 {
            continue;
        }
        let b = c.buffers.get(a.buffer).filter(|b| !b.mapped).ok_or(GL_INVALID_OPERATION)?;
        let end = max_index
            .checked_mul(a.step())
            .and_then(|o| o.checked_add(a.ptr))
            .and_then(|o| o.checked_add(a.element_size()));
        if end.map_or(true, |e| e > b.data.len()) {
            return Err(GL_INVALID_OPERATION);
        }
        a.ptr += b.data.as_ptr() as usize;
    }
    Ok(ar)
}

/// Transfer element i of the enabled arrays `ar` (2.8, glArrayElement): the attribute
/// commands, then the vertex, each passed to `out` as the op a display list would hold.
///
/// # Safety
/// Element i of every enabled array of `ar` lies in readable memory (`resolve` checked the
/// buffer objects; the application provides client memory).
#[inline(always)]
unsafe fn element(ar: &ArrayState, i: usize, mut out: impl FnMut(Op)) {
    // SAFETY (all reads below): forwarded contract.
    unsafe {
        if ar.edge_flag.enabled {
            out(Op::Attr(Attr::EdgeFlag(edge_at(&ar.edge_flag, i))));
        }
        for (u, ta) in ar.texcoords.iter().enumerate() {
            if ta.enabled {
                out(Op::Attr(Attr::TexCoord(u as u8, texcoord_at(ta, i))));
            }
        }
        if ar.secondary_color.enabled {
            out(Op::Attr(Attr::Secondary(secondary_at(&ar.secondary_color, i))));
        }
        if ar.fog_coord.enabled {
            out(Op::Attr(Attr::FogCoord(fog_at(&ar.fog_coord, i))));
        }
        if ar.color.enabled {
            out(Op::Attr(Attr::Color(color_at(&ar.color, i))));
        }
        if ar.normal.enabled {
            out(Op::Attr(Attr::Normal(normal_at(&ar.normal, i))));
        }
        if ar.vertex.enabled {
            out(Op::Vertex(vertex_at(&ar.vertex, i)));
        }
    }
}

// Element i of each kind of array as an attribute value (2.8): the components an array lacks
// take the defaults, colors and normals of integer types are normalized, the secondary
// color reads three components. Used by `element` and `capture_range`.
//
// # Safety (each)
// Element i of `a` lies in readable memory (as for `element`).

unsafe fn vertex_at(a: &ClientArray, i: usize) -> [f32; 4] {
    let mut v = [0.0, 0.0, 0.0, 1.0];
    // SAFETY: the function's contract.
    unsafe { read_into(a, i, &mut v, false) };
    v
}

unsafe fn color_at(a: &ClientArray, i: usize) -> [f32; 4] {
    let mut v = [0.0, 0.0, 0.0, 1.0];
    // SAFETY: the function's contract.
    unsafe { read_into(a, i, &mut v, true) };
    v
}

unsafe fn normal_at(a: &ClientArray, i: usize) -> [f32; 3] {
    let mut v = [0.0; 3];
    // SAFETY: the function's contract.
    unsafe { read_into(a, i, &mut v, true) };
    v
}

unsafe fn texcoord_at(a: &ClientArray, i: usize) -> [f32; 4] {
    let mut v = [0.0, 0.0, 0.0, 1.0];
    // SAFETY: the function's contract.
    unsafe { read_into(a, i, &mut v, false) };
    v
}

unsafe fn secondary_at(a: &ClientArray, i: usize) -> [f32; 4] {
    let mut v = [0.0, 0.0, 0.0, 1.0];
    // SAFETY: the function's contract.
    unsafe { read_into(a, i, &mut v[..3], true) };
    v
}

unsafe fn fog_at(a: &ClientArray, i: usize) -> f32 {
    // SAFETY: the function's contract.
    unsafe { read(a, i, 0, false) }
}

unsafe fn edge_at(a: &ClientArray, i: usize) -> bool {
    // SAFETY: the function's contract.
    unsafe { read(a, i, 0, false) != 0.0 }
}

/// Apply an element's op to the context (immediate execution).
#[inline(always)]
fn apply(c: &mut Context, op: Op) {
    match op {
        Op::Attr(a) => c.set_attr(a),
        Op::Vertex(p) => c.emit_vertex(p),
        _ => {}
    }
}

#[no_mangle]
pub unsafe extern "C" fn glArrayElement(i: GLint) {
    with_ctx(|c| {
        if i >= 0 {
            match resolve(c, i as usize, false) {
                // SAFETY: the application guarantees element i of its client arrays exists
                // (2.8); buffer-object arrays were checked. In a list the element is
                // dereferenced now (5.4) and recorded as its attribute and vertex commands.
                Ok(ar) => unsafe {
                    element(&ar, i as usize, |op| {
                        if let Some(op) = c.record_or_keep(op) {
                            apply(c, op)
                        }
                    })
                },
                Err(e) => c.compiled_error(e),
            }
        }
    })
}

/// The current attributes an array draw sets through the elements it transfers (2.8).
/// "Current values corresponding to disabled arrays are not modified" and those of enabled
/// arrays are indeterminate after glDrawArrays/glDrawElements; softgl leaves them as they
/// were, as Mesa does and as piglit draw-vertices requires (a red color array, then white
/// expected from the current color). glArrayElement does set them, being the attribute
/// commands (2.8), and a draw compiled into a display list replays as those commands.
struct Current {
    color: [f32; 4],
    normal: [f32; 3],
    texcoord: [[f32; 4]; crate::context::MAX_TEXTURE_COORDS],
    secondary: [f32; 4],
    fog_coord: f32,
    edge: bool,
}

impl Current {
    fn save(c: &Context) -> Current {
        let st = &c.state();
        Current {
            color: st.current.color,
            normal: st.current.normal,
            texcoord: st.current.texcoord,
            secondary: st.current.secondary_color,
            fog_coord: st.current.fog_coord,
            edge: st.current.edge_flag,
        }
    }

    fn restore(self, c: &mut Context) {
        let cur = c.current_mut();
        cur.color = self.color;
        cur.normal = self.normal;
        cur.texcoord = self.texcoord;
        cur.secondary_color = self.secondary;
        cur.fog_coord = self.fog_coord;
        cur.edge_flag = self.edge;
    }
}

/// A primitive of the context's API (ES 1.1 has no quads or polygons).
fn valid_mode(c: &Context, mode: GLenum) -> bool {
    mode <= if c.api == crate::context::Api::Es1 { crate::context::es1::MAX_PRIMITIVE } else { GL_POLYGON }
}

/// glDrawElements' index types (ES 1.1: no GL_UNSIGNED_INT).
fn valid_index_type(c: &Context, ty: GLenum) -> bool {
    match c.api {
        crate::context::Api::Es1 => crate::context::es1::INDEX_TYPES.contains(&ty),
        crate::context::Api::Gl => matches!(ty, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT),
    }
}

/// The array draws (glDrawArrays, glDrawElements, glDrawRangeElements, glMultiDraw*): not
/// allowed between glBegin and glEnd (2.6.3), but compiled into a display list even inside a
/// glBegin block of the list (a GL_COMPILE_AND_EXECUTE list has that glBegin in effect), so
/// that the list raises the error whenever it runs (5.4).
fn with_ctx_draw(f: impl FnOnce(&mut Context)) {
    with_ctx(|c| {
        if c.begin_mode.is_some() && c.lists.compiling.is_none() {
            c.set_error(GL_INVALID_OPERATION)
        } else {
            f(c)
        }
    })
}

/// Run one primitive over the given element indices, all at most `max_index`. While a list
/// is compiled, the elements are dereferenced now and recorded as the block of one command
/// ([`Block::command`]), also inside a glBegin block of that list, where executing it is then
/// the error.
fn draw(c: &mut Context, mode: GLenum, max_index: usize, indices: impl Iterator<Item = usize> + Clone) {
    if mode == GL_POINTS && sized_points(c) {
        return draw_sized_points(c, indices);
    }
    let ar = match resolve(c, max_index, c.lists.compiling.is_none()) {
        Ok(ar) => ar,
        Err(e) => return c.compiled_error(e),
    };
    if c.lists.compiling.is_some() {
        let mut ops = Vec::new();
        for i in indices.clone() {
            // SAFETY: as below.
            unsafe { element(&ar, i, |op| ops.push(op)) };
        }
        let block = Block::command(mode, &ops).expect("elements are attributes and vertices");
        if c.record(|| Op::Block(Arc::new(block))) {
            return;
        }
    }
    if c.begin_mode.is_some() {
        return c.set_error(GL_INVALID_OPERATION);
    }
    let current = Current::save(c);
    c.begin(mode);
    for i in indices {
        // SAFETY: every index a draw references is an element the application provides;
        // buffer-object arrays were checked up to max_index.
        unsafe { element(&ar, i, |op| apply(c, op)) };
    }
    current.restore(c);
    c.end();
}

/// OES_point_size_array is enabled (OpenGL ES contexts only) with a pointer to read.
fn sized_points(c: &Context) -> bool {
    let a = &c.state().arrays.point_size;
    c.api == crate::context::Api::Es1 && a.enabled && (a.ptr != 0 || a.buffer != 0)
}

/// GL_POINTS with a point size array: each point drawn by itself with its size as
/// GL_POINT_SIZE (the size the point parameters then attenuate, as in Mesa), which is
/// restored afterwards. A size that is not positive (undefined in ES 1.1) draws at the
/// smallest size, 1. One draw per point: this path is only taken with the array enabled.
fn draw_sized_points(c: &mut Context, indices: impl Iterator<Item = usize>) {
    let saved = c.state().point.size;
    for i in indices {
        let ar = match resolve(c, i, true) {
            Ok(ar) => ar,
            Err(e) => {
                c.set_error(e);
                break;
            }
        };
        // SAFETY: element i of the enabled array: the buffer object's store was checked by
        // resolve; client memory is the application's (2.8).
        let s = unsafe { read(&ar.point_size, i, 0, false) };
        c.point_mut().size = if s > 0.0 { s } else { 1.0 };
        let a = c.state().arrays.point_size;
        c.arrays_mut().point_size.enabled = false;
        draw(c, GL_POINTS, i, std::iter::once(i));
        c.arrays_mut().point_size = a;
    }
    c.point_mut().size = saved;
}

#[no_mangle]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    with_ctx_draw(|c| {
        if !valid_mode(c, mode) {
            return c.compiled_error(GL_INVALID_ENUM);
        }
        if count < 0 || first < 0 {
            return c.compiled_error(GL_INVALID_VALUE);
        }
        if count > 0 {
            // In usize (both are non-negative i32): first + count - 1 can pass i32::MAX.
            let (first, count) = (first as usize, count as usize);
            draw(c, mode, first + count - 1, first..first + count);
        }
    })
}

/// The indices of a glDrawElements call.
///
/// # Safety
/// `indices` points to `count` values of `ty`.
unsafe fn read_indices(count: usize, ty: GLenum, indices: *const c_void) -> Result<Vec<usize>, GLenum> {
    let mut v = Vec::new();
    v.try_reserve_exact(count).map_err(|_| GL_OUT_OF_MEMORY)?;
    // SAFETY: per this function's contract.
    v.extend((0..count).map(|k| unsafe {
        match ty {
            GL_UNSIGNED_BYTE => std::ptr::read_unaligned((indices as *const u8).add(k)) as usize,
            GL_UNSIGNED_SHORT => std::ptr::read_unaligned((indices as *const u16).add(k)) as usize,
            _ => std::ptr::read_unaligned((indices as *const u32).add(k)) as usize,
        }
    }));
    Ok(v)
}

/// Indices a glDrawElements of independent primitives reads and draws at a time when it has
/// more: held as 8-byte values, 2^31 byte indices would take 16 GiB at once. A multiple of
/// 12, so no point, line, triangle or quad is split.
const STREAM_INDICES: usize = 12 << 20;

/// glDrawElements and its variants: the elements drawn as Mesa's indexed draws split quads
/// (`Context::drawing_elements`).
fn draw_elements(
    c: &mut Context,
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
    range: Option<(u32, u32)>,
) {
    let outer = std::mem::replace(&mut c.drawing_elements, true);
    draw_elements_as_indexed(c, mode, count, ty, indices, range);
    c.drawing_elements = outer;
}

fn draw_elements_as_indexed(
    c: &mut Context,
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
    range: Option<(u32, u32)>,
) {
    if !valid_mode(c, mode) || !valid_index_type(c, ty) {
        return c.compiled_error(GL_INVALID_ENUM);
    }
    if count < 0 || range.is_some_and(|(s, e)| e < s) {
        return c.compiled_error(GL_INVALID_VALUE);
    }
    if count == 0 {
        return;
    }
    let n = count as usize;
    let isz = ClientArray::type_size(ty);
    let vbo = c.state().arrays.element_buffer;
    if vbo != 0 {
        // 2.9.1: with an element array buffer bound, `indices` is an offset into it.
        let off = indices as usize;
        let Some(b) = c.buffers.get(vbo).filter(|b| !b.mapped) else {
            return c.compiled_error(GL_INVALID_OPERATION);
        };
        if n.checked_mul(isz).and_then(|l| l.checked_add(off)).map_or(true, |e| e > b.data.len()) {
            return c.compiled_error(GL_INVALID_OPERATION);
        }
    } else if indices.is_null() {
        return;
    }
    // Indices first..first + len, read from the buffer object's store (bounds checked above)
    // or the application's memory (glDrawElements contract).
    let read = |c: &Context, first: usize, len: usize| -> Result<Vec<usize>, GLenum> {
        if vbo != 0 {
            let b = c.buffers.get(vbo).expect("checked above");
            // SAFETY: bytes off + first * isz .. + len * isz lie inside the store.
            unsafe { read_indices(len, ty, b.data.as_ptr().add(indices as usize + first * isz) as *const c_void) }
        } else {
            // SAFETY: the application passes `count` indices of type `ty`.
            unsafe { read_indices(len, ty, (indices as *const u8).add(first * isz) as *const c_void) }
        }
    };
    let independent = matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS);
    if independent && n > STREAM_INDICES && c.lists.compiling.is_none() {
        for first in (0..n).step_by(STREAM_INDICES) {
            match read(c, first, STREAM_INDICES.min(n - first)) {
                Ok(part) => draw_index_set(c, mode, &part),
                Err(e) => return c.set_error(e),
            }
        }
        return;
    }
    let idx = match read(c, 0, n) {
        Ok(i) => i,
        Err(e) => return c.compiled_error(e),
    };
    // A deferred draw is set up by one thread: a big one of independent primitives goes as
    // pieces of whole EMIT_CHUNKs (the unit immediate mode and the indexed path assemble
    // in), so that the threads share it and the primitives are the same.
    if independent && n > 2 * PIECE && c.renderer.as_ref().is_some_and(|r| r.defers(n)) {
        for part in idx.chunks(PIECE) {
            draw_index_set(c, mode, part);
        }
        return;
    }
    draw_index_set(c, mode, &idx);
}

/// Elements per piece of a split glDrawElements (see `draw_elements`).
const PIECE: usize = 8 * crate::base::limits::EMIT_CHUNK;

/// Draw the elements `idx` (already read and validated).
fn draw_index_set(c: &mut Context, mode: GLenum, idx: &[usize]) {
    if mode == GL_POINTS && sized_points(c) {
        return draw_sized_points(c, idx.iter().copied());
    }
    // One pass for both ends (two max_by/min_by folds were 4% of bench_elements).
    let (mut min, mut max) = (usize::MAX, 0);
    for &i in idx {
        min = min.min(i);
        max = max.max(i);
    }
    if idx.is_empty() {
        min = 0;
    }
    // Dense index sets (meshes) take the indexed path; sparse ones, where fetching the
    // whole range would cost more than it saves, are sent element by element.
    if c.lists.compiling.is_none() && max - min < 2 * idx.len() + 64 && draw_indexed(c, mode, idx, min, max) {
        return;
    }
    draw(c, mode, max, idx.iter().copied());
}

/// Capture elements `min..=max` into the batch (inside glBegin) as transferring each with
/// [`element`] and capturing its vertex would, one array at a time: each batch attribute
/// gets its array's values, or the current value where its array is disabled, and each
/// enabled array leaves its last element's value current (the draw then restores the current
/// values, see [`Current`]). (Element by element, the
/// per-command dispatch cost 12 ns a vertex on bench_elements.)
///
/// # Safety
/// As [`element`], for every element of the range.
unsafe fn capture_range(c: &mut Context, ar: &ArrayState, min: usize, max: usize) {
    /// One attribute over the range: captured, the values of an enabled array (`read` one)
    /// or else `current` for each; the last value of an enabled array is left current,
    /// captured or not.
    fn capture<T: Copy>(
        captured: bool,
        dst: &mut Vec<T>,
        (a, current): (&ClientArray, &mut T),
        (min, max): (usize, usize),
        read: unsafe fn(&ClientArray, usize) -> T,
    ) {
        // SAFETY (the reads): capture_range's contract.
        let read = |i| unsafe { read(a, i) };
        if captured {
            if a.enabled {
                dst.extend((min..=max).map(read));
            } else {
                dst.extend(std::iter::repeat(*current).take(max - min + 1));
            }
        }
        if a.enabled {
            *current = read(max);
        }
    }
    /// [`capture`] of a float array into `[f32; N]` values (`default` filling the
    /// components it lacks), with the copies of its sizes written out: the per-element
    /// reads through `read_into` were most of glDrawElements' own time. Other types, and
    /// disabled or uncaptured arrays, go through `capture`.
    fn capture_floats<const N: usize>(
        captured: bool,
        dst: &mut Vec<[f32; N]>,
        (a, current): (&ClientArray, &mut [f32; N]),
        (min, max): (usize, usize),
        default: [f32; N],
        read: unsafe fn(&ClientArray, usize) -> [f32; N],
    ) {
        if !(captured && a.enabled && a.ty == GL_FLOAT && (1..=4).contains(&a.size)) {
            return capture(captured, dst, (a, current), (min, max), read);
        }
        fn copy<const K: usize, const N: usize>(
            dst: &mut Vec<[f32; N]>,
            a: &ClientArray,
            r: (usize, usize),
            d: [f32; N],
        ) {
            let (base, step) = (a.element(r.0), a.step());
            dst.extend((0..=r.1 - r.0).map(|i| {
                let p = base.wrapping_add(i.wrapping_mul(step)) as *const [f32; K];
                // SAFETY: capture_range's contract: element min + i holds `size` >= K floats.
                let v = unsafe { std::ptr::read_unaligned(p) };
                let mut out = d;
                out[..K.min(N)].copy_from_slice(&v[..K.min(N)]);
                out
            }));
        }
        match a.size {
            1 => copy::<1, N>(dst, a, (min, max), default),
            2 => copy::<2, N>(dst, a, (min, max), default),
            3 => copy::<3, N>(dst, a, (min, max), default),
            _ => copy::<4, N>(dst, a, (min, max), default),
        }
        *current = *dst.last().expect("min..=max is not empty");
    }
    let r = (min, max);
    // The current values are updated by the capture: copied out, then set as a whole.
    let mut cur = c.state().current;
    let bt = &mut c.batch;
    let mut pos = [0.0; 4];
    capture_floats(true, &mut bt.pos, (&ar.vertex, &mut pos), r, [0.0, 0.0, 0.0, 1.0], vertex_at);
    capture_floats(true, &mut bt.color, (&ar.color, &mut cur.color), r, [0.0, 0.0, 0.0, 1.0], color_at);
    capture(c.capture_fog_coord, &mut bt.fog_coord, (&ar.fog_coord, &mut cur.fog_coord), r, fog_at);
    capture_floats(c.capture_normal, &mut bt.normal, (&ar.normal, &mut cur.normal), r, [0.0; 3], normal_at);
    capture(c.capture_edge_flag, &mut bt.edge, (&ar.edge_flag, &mut cur.edge_flag), r, edge_at);
    for (u, ta) in ar.texcoords.iter().enumerate() {
        let t = (ta, &mut cur.texcoord[u]);
        capture_floats(c.capture_texcoord[u], &mut bt.texcoord[u], t, r, [0.0, 0.0, 0.0, 1.0], texcoord_at);
    }
    let sec = (&ar.secondary_color, &mut cur.secondary_color);
    capture(c.capture_secondary, &mut bt.secondary, sec, r, secondary_at);
    *c.current_mut() = cur;
}

/// glDrawElements with every vertex of `min..=max` fetched, transformed and lit once, and the
/// primitives assembled over the indices (2.8 allows any order of vertex processing; the
/// image equals sending the elements one by one, as immediate mode would). False, having
/// done nothing, when the vertex array is disabled.
fn draw_indexed(c: &mut Context, mode: GLenum, idx: &[usize], min: usize, max: usize) -> bool {
    // Antialiased quads and polygons are drawn whole from their vertices in sequence.
    let whole_polygons = c.state().caps.get(GL_POLYGON_SMOOTH) && matches!(mode, GL_QUADS | GL_QUAD_STRIP | GL_POLYGON);
    if !c.state().arrays.vertex.enabled || whole_polygons {
        return false;
    }
    let ar = match resolve(c, max, c.lists.compiling.is_none()) {
        Ok(ar) => ar,
        Err(e) => {
            c.set_error(e);
            return true;
        }
    };
    let current = Current::save(c);
    c.begin(mode);
    if c.state().arrays.color.enabled {
        c.material_track.varying = true;
    }
    // SAFETY: the application provides the elements its indices reference, and with a dense
    // index set the elements between them (Mesa reads the same range); buffer-object arrays
    // were checked up to max.
    unsafe { capture_range(c, &ar, min, max) };
    current.restore(c);
    let elements: Vec<u32> = idx.iter().map(|&i| (i - min) as u32).collect();
    c.begin_mode = None;
    c.draw_batch(mode, Some(elements));
    c.track_color_material();
    true
}

/// # Safety
/// Without a bound element buffer, `indices` must point at `count` indices of `ty`; the
/// enabled client arrays must be valid for every index.
#[no_mangle]
pub unsafe extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, ty: GLenum, indices: *const c_void) {
    with_ctx_draw(|c| draw_elements(c, mode, count, ty, indices, None))
}

#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    with_ctx_draw(|c| draw_elements(c, mode, count, ty, indices, Some((start, end))))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, n: GLsizei) {
    with_ctx_draw(|c| {
        if n < 0 {
            return c.compiled_error(GL_INVALID_VALUE);
        }
        if !valid_mode(c, mode) {
            return c.compiled_error(GL_INVALID_ENUM);
        }
        if first.is_null() || count.is_null() {
            return;
        }
        // SAFETY: n firsts and counts at non-null pointers (glMultiDrawArrays contract).
        let ranges: Vec<(i32, i32)> = (0..n as usize)
            .map(|k| unsafe { (std::ptr::read_unaligned(first.add(k)), std::ptr::read_unaligned(count.add(k))) })
            .collect();
        // Every primitive is checked before the first is drawn: a command that raises an error
        // has no effect (2.5), here the error of any of the DrawArrays it stands for (2.8).
        if ranges.iter().any(|&(f, cnt)| f < 0 || cnt < 0) {
            return c.compiled_error(GL_INVALID_VALUE);
        }
        let max = ranges.iter().filter(|r| r.1 > 0).map(|&(f, cnt)| f as usize + cnt as usize - 1).max();
        if let Some(max) = max {
            if let Err(e) = resolve(c, max, c.lists.compiling.is_none()) {
                return c.compiled_error(e);
            }
        }
        for (f, cnt) in ranges {
            if cnt > 0 {
                draw(c, mode, (f as usize) + cnt as usize - 1, f as usize..f as usize + cnt as usize);
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const c_void,
    n: GLsizei,
) {
    with_ctx_draw(|c| {
        if n < 0 {
            return c.compiled_error(GL_INVALID_VALUE);
        }
        if !valid_mode(c, mode) || !valid_index_type(c, ty) {
            return c.compiled_error(GL_INVALID_ENUM);
        }
        if count.is_null() || indices.is_null() {
            return;
        }
        // SAFETY: n counts and index pointers at non-null pointers.
        let prims: Vec<(GLsizei, *const c_void)> = (0..n as usize)
            .map(|k| unsafe { (std::ptr::read_unaligned(count.add(k)), std::ptr::read_unaligned(indices.add(k))) })
            .collect();
        // As glMultiDrawArrays: no primitive is drawn when any of them is in error, also when an
        // index range lies outside the element array buffer.
        if prims.iter().any(|p| p.0 < 0) {
            return c.compiled_error(GL_INVALID_VALUE);
        }
        if c.state().arrays.element_buffer != 0 {
            let isz = ClientArray::type_size(ty);
            let Some(b) = c.buffers.get(c.state().arrays.element_buffer).filter(|b| !b.mapped) else {
                return c.compiled_error(GL_INVALID_OPERATION);
            };
            let len = b.data.len();
            let outside = |&(cnt, ix): &(GLsizei, *const c_void)| {
                cnt > 0
                    && (cnt as usize)
                        .checked_mul(isz)
                        .and_then(|l| l.checked_add(ix as usize))
                        .map_or(true, |e| e > len)
            };
            if prims.iter().any(outside) {
                return c.compiled_error(GL_INVALID_OPERATION);
            }
        }
        for (cnt, ix) in prims {
            draw_elements(c, mode, cnt, ty, ix, None);
        }
    })
}

/// glInterleavedArrays (2.8, table 2.5): sets and enables the arrays of one of 14 layouts.
/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_ctx_outside(|c| {
        // (texcoord size, color size and type, normal, vertex size), offsets follow.
        let (t, col, n, v): (i32, Option<(i32, GLenum)>, bool, i32) = match format {
            GL_V2F => (0, None, false, 2),
            GL_V3F => (0, None, false, 3),
            GL_C4UB_V2F => (0, Some((4, GL_UNSIGNED_BYTE)), false, 2),
            GL_C4UB_V3F => (0, Some((4, GL_UNSIGNED_BYTE)), false, 3),
            GL_C3F_V3F => (0, Some((3, GL_FLOAT)), false, 3),
            GL_N3F_V3F => (0, None, true, 3),
            GL_C4F_N3F_V3F => (0, Some((4, GL_FLOAT)), true, 3),
            GL_T2F_V3F => (2, None, false, 3),
            GL_T4F_V4F => (4, None, false, 4),
            GL_T2F_C4UB_V3F => (2, Some((4, GL_UNSIGNED_BYTE)), false, 3),
            GL_T2F_C3F_V3F => (2, Some((3, GL_FLOAT)), false, 3),
            GL_T2F_N3F_V3F => (2, None, true, 3),
            GL_T2F_C4F_N3F_V3F => (2, Some((4, GL_FLOAT)), true, 3),
            GL_T4F_C4F_N3F_V4F => (4, Some((4, GL_FLOAT)), true, 4),
            _ => return c.set_error(GL_INVALID_ENUM),
        };
        if stride < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        let f = 4usize;
        let pc = t as usize * f;
        let csize = match col {
            Some((4, GL_UNSIGNED_BYTE)) => 4,
            Some((k, _)) => k as usize * f,
            None => 0,
        };
        let pn = pc + csize;
        let pv = pn + if n { 3 * f } else { 0 };
        let s = pv + v as usize * f;
        let stride = if stride == 0 { s as i32 } else { stride };
        let base = pointer as usize;
        let a = c.arrays_mut();
        let buffer = a.array_buffer;
        a.edge_flag.enabled = false;
        a.index.enabled = false;
        a.secondary_color.enabled = false;
        a.fog_coord.enabled = false;
        let cu = a.client_active;
        a.texcoords[cu] =
            ClientArray { enabled: t > 0, size: t.max(1), ty: GL_FLOAT, stride, ptr: base, buffer, count: 0 };
        a.color = match col {
            Some((k, ty)) => ClientArray { enabled: true, size: k, ty, stride, ptr: base + pc, buffer, count: 0 },
            None => ClientArray { enabled: false, ..a.color },
        };
        a.normal = ClientArray { enabled: n, size: 3, ty: GL_FLOAT, stride, ptr: base + pn, buffer, count: 0 };
        a.vertex = ClientArray { enabled: true, size: v, ty: GL_FLOAT, stride, ptr: base + pv, buffer, count: 0 };
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    let v = with_ctx_outside(|c| {
        let a = &c.state().arrays;
        Some(match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.ptr,
            GL_NORMAL_ARRAY_POINTER => a.normal.ptr,
            GL_COLOR_ARRAY_POINTER => a.color.ptr,
            GL_SECONDARY_COLOR_ARRAY_POINTER => a.secondary_color.ptr,
            GL_INDEX_ARRAY_POINTER => a.index.ptr,
            GL_TEXTURE_COORD_ARRAY_POINTER => a.texcoord().ptr,
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.ptr,
            GL_FOG_COORDINATE_ARRAY_POINTER => a.fog_coord.ptr,
            GL_POINT_SIZE_ARRAY_POINTER_OES if c.api == crate::context::Api::Es1 => a.point_size.ptr,
            GL_SELECTION_BUFFER_POINTER => c.render.select_ptr,
            GL_FEEDBACK_BUFFER_POINTER => c.render.feedback_ptr,
            _ => {
                c.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    });
    if let (Some(v), false) = (v, params.is_null()) {
        // SAFETY: room for one pointer (glGetPointerv contract), non-null.
        unsafe { std::ptr::write_unaligned(params, v as *mut c_void) };
    }
}
