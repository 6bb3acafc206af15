//! Extension entry points that are not plain aliases of a GL 1.x command (the aliases are
//! generated into `ext_gen.rs`): EXT_texture_object's names whose gl.xml entries carry no
//! alias, EXT_vertex_array's pointer calls with their element count, EXT_polygon_offset's
//! bias in depth-range units, and EXT_compiled_vertex_array's lock.

use super::arrays::set_pointer;
use super::with_ctx_outside;
use crate::gl::*;
use std::ffi::c_void;

// ---- EXT_texture_object: the GL 1.1 commands under their EXT names (the extension became
// GL 1.1's texture objects unchanged; gl.xml just does not mark these as aliases).

#[no_mangle]
pub unsafe extern "C" fn glGenTexturesEXT(n: GLsizei, textures: *mut GLuint) {
    // SAFETY: the same contract as glGenTextures.
    unsafe { super::glGenTextures(n, textures) }
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteTexturesEXT(n: GLsizei, textures: *const GLuint) {
    // SAFETY: the same contract as glDeleteTextures.
    unsafe { super::glDeleteTextures(n, textures) }
}

#[no_mangle]
pub extern "C" fn glIsTextureEXT(texture: GLuint) -> GLboolean {
    super::glIsTexture(texture)
}

#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResidentEXT(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    // SAFETY: the same contract as glAreTexturesResident.
    unsafe { super::glAreTexturesResident(n, textures, residences) }
}

// ---- EXT_vertex_array: the GL 1.1 pointer calls with an extra `count`, the number of
// elements the application promises are there from the first; it is state (queried as
// GL_*_ARRAY_COUNT_EXT) and does not limit what a draw may read, as in GL 1.1.

fn pointer_ext(which: GLenum, size: i32, ty: GLenum, stride: i32, count: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| {
        if count < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if set_pointer(c, which, size, ty, stride, ptr) {
            if let Some(a) = c.arrays_mut().by_cap(which) {
                a.count = count;
            }
        }
    })
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glVertexPointerEXT(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    count: GLsizei,
    ptr: *const c_void,
) {
    pointer_ext(GL_VERTEX_ARRAY, size, ty, stride, count, ptr)
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glNormalPointerEXT(ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    pointer_ext(GL_NORMAL_ARRAY, 3, ty, stride, count, ptr)
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glColorPointerEXT(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    count: GLsizei,
    ptr: *const c_void,
) {
    pointer_ext(GL_COLOR_ARRAY, size, ty, stride, count, ptr)
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glIndexPointerEXT(ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    pointer_ext(GL_INDEX_ARRAY, 1, ty, stride, count, ptr)
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glTexCoordPointerEXT(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    count: GLsizei,
    ptr: *const c_void,
) {
    pointer_ext(GL_TEXTURE_COORD_ARRAY, size, ty, stride, count, ptr)
}

/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for
/// every draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagPointerEXT(stride: GLsizei, count: GLsizei, ptr: *const GLboolean) {
    pointer_ext(GL_EDGE_FLAG_ARRAY, 1, GL_UNSIGNED_BYTE, stride, count, ptr.cast())
}

// ---- EXT_polygon_offset: offset = factor * m + bias, with the bias in window z units
// ([0, 1] depth range) where GL 1.1's units count steps of the depth buffer. Stored as GL
// 1.1 units (bias * (2^n - 1), as Mesa), so GL_POLYGON_OFFSET_UNITS and _BIAS_EXT are two
// views of one value; GL_POLYGON_OFFSET_EXT is GL_POLYGON_OFFSET_FILL's value.

#[no_mangle]
pub extern "C" fn glPolygonOffsetEXT(factor: GLfloat, bias: GLfloat) {
    // No context: the scale is 0 and glPolygonOffset does nothing either.
    let scale = with_ctx_outside(|c| c.depth_max());
    super::glPolygonOffset(factor, (f64::from(bias) * scale) as f32)
}

/// The address of the exported entry point `name` (any gl*, glX* or OSMesa* function of
/// this library, extension aliases included), from the generated table rather than the
/// dynamic symbol table, so it also answers when softgl is linked into a program as a crate.
pub(crate) fn proc_address(name: &[u8]) -> Option<*const ()> {
    let i = super::ext_gen::PROCS.binary_search_by(|(n, _)| n.as_bytes().cmp(name)).ok()?;
    Some(super::ext_gen::PROCS[i].1 .0)
}

// ---- EXT_compiled_vertex_array: client state, executed immediately (not compiled into
// display lists), GL_INVALID_OPERATION between glBegin and glEnd.

#[no_mangle]
pub extern "C" fn glLockArraysEXT(first: GLint, count: GLsizei) {
    with_ctx_outside(|c| {
        if let Err(e) = c.arrays_mut().lock(first, count) {
            c.set_error(e)
        }
    })
}

#[no_mangle]
pub extern "C" fn glUnlockArraysEXT() {
    with_ctx_outside(|c| {
        if let Err(e) = c.arrays_mut().unlock() {
            c.set_error(e)
        }
    })
}
