//! Selection and feedback entry points (5.2, 5.3). glRenderMode, glSelectBuffer and
//! glFeedbackBuffer execute immediately (5.4); the name-stack commands and glPassThrough are
//! compiled into display lists.

use super::{with_ctx, with_ctx_list_outside, with_ctx_outside};
use crate::gl::*;

/// # Safety
/// `buffer` must stay valid for `size` values until the mode changes back to GL_RENDER.
#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    with_ctx_outside(|c| c.select_buffer(size, buffer as usize))
}

/// # Safety
/// `buffer` must stay valid for `size` values until the mode changes back to GL_RENDER.
#[no_mangle]
pub unsafe extern "C" fn glFeedbackBuffer(size: GLsizei, ty: GLenum, buffer: *mut GLfloat) {
    with_ctx_outside(|c| c.feedback_buffer(size, ty, buffer as usize))
}

#[no_mangle]
pub unsafe extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    let (n, out) = with_ctx(|c| c.render_mode(mode));
    if let Some(out) = out {
        let dst = out.ptr as *mut u32;
        if !dst.is_null() {
            for (i, &w) in out.words.iter().enumerate() {
                // SAFETY: the array given to glSelectBuffer/glFeedbackBuffer holds the size
                // given there (caller contract); at most that many words were collected.
                // Feedback values are f32 stored by their bits.
                unsafe { std::ptr::write_unaligned(dst.add(i), w) };
            }
        }
    }
    n
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    with_ctx_list_outside(|c| c.init_names())
}

#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    with_ctx_list_outside(move |c| c.push_name(name))
}

#[no_mangle]
pub extern "C" fn glPopName() {
    with_ctx_list_outside(|c| c.pop_name())
}

#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    with_ctx_list_outside(move |c| c.load_name(name))
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    with_ctx_list_outside(move |c| c.pass_through(token))
}
