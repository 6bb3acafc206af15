//! Display-list entry points (5.4): glNewList, glEndList, glCallList(s), glGenLists,
//! glDeleteLists, glIsList, glListBase. glCallList, glCallLists and glListBase are themselves
//! compiled into lists; the others execute immediately.

use super::{with_ctx, with_ctx_list, with_ctx_list_outside, with_ctx_outside};
use crate::context::list::Op;
use crate::gl::*;
use std::ffi::c_void;

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_ctx(|c| c.new_list(list, mode))
}

#[no_mangle]
pub extern "C" fn glEndList() {
    with_ctx(|c| c.end_list())
}

#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    with_ctx(|c| {
        if !c.record(|| Op::CallList(list)) {
            // Called from C, so no list is executing (replay calls the context directly).
            c.lists.depth = 0;
            c.call_list(list)
        }
    })
}

/// The offsets glCallLists names (5.4), read as `ty`.
///
/// # Safety
/// `lists` points to `n` values of `ty` (glCallLists contract).
unsafe fn read_offsets(n: usize, ty: GLenum, lists: *const c_void) -> Result<Vec<GLuint>, GLenum> {
    let width = match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return Err(GL_INVALID_ENUM),
    };
    if lists.is_null() || n == 0 {
        return Ok(Vec::new());
    }
    // SAFETY: n values of `width` bytes each at `lists` (caller contract).
    let bytes = unsafe { std::slice::from_raw_parts(lists as *const u8, n * width) };
    Ok(bytes
        .chunks_exact(width)
        .map(|b| match ty {
            GL_BYTE => b[0] as i8 as i32 as GLuint,
            GL_UNSIGNED_BYTE => b[0] as GLuint,
            GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as GLuint,
            GL_UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as GLuint,
            GL_INT | GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            // Float offsets are converted to integers (Mesa truncates toward zero).
            GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64 as GLuint,
            // 2_BYTES, 3_BYTES, 4_BYTES: big-endian unsigned bytes (5.4).
            _ => b.iter().fold(0u32, |acc, &x| (acc << 8) | x as u32),
        })
        .collect())
}

#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, ty: GLenum, lists: *const c_void) {
    if n < 0 {
        return with_ctx_list(|c| c.set_error(GL_INVALID_VALUE));
    }
    // SAFETY: forwarded caller contract.
    match unsafe { read_offsets(n as usize, ty, lists) } {
        Err(e) => with_ctx_list(move |c| c.set_error(e)),
        Ok(offsets) => with_ctx(|c| {
            if c.lists.compiling.is_some() && c.record(|| Op::CallLists(offsets.clone())) {
                return;
            }
            c.lists.depth = 0;
            for &o in &offsets {
                c.call_list(c.state().list_base.wrapping_add(o));
            }
        }),
    }
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    with_ctx_list_outside(move |c| *c.list_base_mut() = base)
}

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_ctx_outside(|c| {
        if range < 0 {
            c.set_error(GL_INVALID_VALUE);
            return 0;
        }
        if range == 0 {
            return 0;
        }
        c.lists.table().gen(range as u32)
    })
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_ctx_outside(|c| {
        if range < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if range > 0 {
            c.lists.table().delete(list, range as u32);
        }
    })
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_ctx_outside(|c| c.lists.table().is_list(list) as GLboolean)
}
