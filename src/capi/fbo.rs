//! Framebuffer and renderbuffer object entry points (EXT_framebuffer_object,
//! ARB_framebuffer_object's core names, EXT_framebuffer_blit): the commands gl.xml does not
//! make aliases of one another. The EXT names it does alias (glGenFramebuffersEXT for
//! glGenFramebuffers, ...) are generated into `ext_gen.rs`. None of these is compiled into
//! display lists except glBlitFramebuffer (as in Mesa).

use super::{with_ctx_list_outside, with_ctx_outside};
use crate::gl::*;

/// Read `n` names from `p` (NULL reads none).
///
/// # Safety
/// A non-null `p` points to `n` names.
unsafe fn read_names(n: GLsizei, p: *const GLuint) -> Vec<u32> {
    if p.is_null() {
        return Vec::new();
    }
    // SAFETY: the caller's contract.
    (0..n.max(0) as usize).map(|i| unsafe { std::ptr::read_unaligned(p.add(i)) }).collect()
}

/// Write `names` to `p` (NULL writes none).
///
/// # Safety
/// A non-null `p` has room for the names.
unsafe fn write_names(names: &[u32], p: *mut GLuint) {
    if p.is_null() {
        return;
    }
    for (i, &n) in names.iter().enumerate() {
        // SAFETY: the caller's contract.
        unsafe { std::ptr::write_unaligned(p.add(i), n) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGenFramebuffers(n: GLsizei, framebuffers: *mut GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if framebuffers.is_null() {
            return;
        }
        let names = c.gen_framebuffers(n as usize);
        // SAFETY: room for n names (glGenFramebuffers contract).
        unsafe { write_names(&names, framebuffers) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteFramebuffers(n: GLsizei, framebuffers: *const GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        // SAFETY: n names (glDeleteFramebuffers contract).
        let names = unsafe { read_names(n, framebuffers) };
        c.delete_framebuffers(&names)
    })
}

#[no_mangle]
pub extern "C" fn glIsFramebuffer(framebuffer: GLuint) -> GLboolean {
    with_ctx_outside(|c| c.is_framebuffer(framebuffer) as GLboolean)
}

#[no_mangle]
pub extern "C" fn glBindFramebuffer(target: GLenum, framebuffer: GLuint) {
    with_ctx_outside(|c| c.bind_framebuffer(target, framebuffer))
}

/// EXT_framebuffer_object's bind (not an alias in gl.xml: objects it creates are shared,
/// ARB's are not; Mesa shares both, and so does softgl).
#[no_mangle]
pub extern "C" fn glBindFramebufferEXT(target: GLenum, framebuffer: GLuint) {
    glBindFramebuffer(target, framebuffer)
}

#[no_mangle]
pub extern "C" fn glCheckFramebufferStatus(target: GLenum) -> GLenum {
    with_ctx_outside(|c| match c.check_framebuffer_status(target) {
        Ok(s) => s,
        Err(e) => {
            c.set_error(e);
            0
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGenRenderbuffers(n: GLsizei, renderbuffers: *mut GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if renderbuffers.is_null() {
            return;
        }
        let names = c.gen_renderbuffers(n as usize);
        // SAFETY: room for n names (glGenRenderbuffers contract).
        unsafe { write_names(&names, renderbuffers) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteRenderbuffers(n: GLsizei, renderbuffers: *const GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        // SAFETY: n names (glDeleteRenderbuffers contract).
        let names = unsafe { read_names(n, renderbuffers) };
        c.delete_renderbuffers(&names)
    })
}

#[no_mangle]
pub extern "C" fn glIsRenderbuffer(renderbuffer: GLuint) -> GLboolean {
    with_ctx_outside(|c| c.is_renderbuffer(renderbuffer) as GLboolean)
}

#[no_mangle]
pub extern "C" fn glBindRenderbuffer(target: GLenum, renderbuffer: GLuint) {
    with_ctx_outside(|c| c.bind_renderbuffer(target, renderbuffer))
}

/// EXT_framebuffer_object's bind (see glBindFramebufferEXT).
#[no_mangle]
pub extern "C" fn glBindRenderbufferEXT(target: GLenum, renderbuffer: GLuint) {
    glBindRenderbuffer(target, renderbuffer)
}

#[no_mangle]
pub extern "C" fn glRenderbufferStorage(target: GLenum, internalformat: GLenum, width: GLsizei, height: GLsizei) {
    with_ctx_outside(|c| c.renderbuffer_storage(target, None, internalformat, width, height))
}

/// With GL_MAX_SAMPLES 0, only `samples` 0 is accepted (the single-sample storage).
#[no_mangle]
pub extern "C" fn glRenderbufferStorageMultisample(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    with_ctx_outside(|c| c.renderbuffer_storage(target, Some(samples), internalformat, width, height))
}

#[no_mangle]
pub unsafe extern "C" fn glGetRenderbufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_ctx_outside(|c| match c.renderbuffer_parameter(target, pname) {
        Ok(v) if !params.is_null() => {
            // SAFETY: room for one value (glGetRenderbufferParameteriv contract).
            unsafe { std::ptr::write_unaligned(params, v) }
        }
        Ok(_) => {}
        Err(e) => c.set_error(e),
    })
}

#[no_mangle]
pub extern "C" fn glFramebufferRenderbuffer(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    with_ctx_outside(|c| c.framebuffer_renderbuffer(target, attachment, renderbuffertarget, renderbuffer))
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture1D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_ctx_outside(|c| c.framebuffer_texture(target, attachment, 1, textarget, texture, level, 0))
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture2D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_ctx_outside(|c| c.framebuffer_texture(target, attachment, 2, textarget, texture, level, 0))
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture3D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    zoffset: GLint,
) {
    with_ctx_outside(|c| c.framebuffer_texture(target, attachment, 3, textarget, texture, level, zoffset))
}

/// Layers of 3D textures (there are no array textures).
#[no_mangle]
pub extern "C" fn glFramebufferTextureLayer(
    target: GLenum,
    attachment: GLenum,
    texture: GLuint,
    level: GLint,
    layer: GLint,
) {
    with_ctx_outside(|c| {
        if texture != 0 && layer < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        c.framebuffer_texture(target, attachment, 0, GL_TEXTURE_3D, texture, level, layer)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameteriv(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    with_ctx_outside(|c| match c.framebuffer_attachment_parameter(target, attachment, pname) {
        Ok(v) if !params.is_null() => {
            // SAFETY: room for one value (glGetFramebufferAttachmentParameteriv contract).
            unsafe { std::ptr::write_unaligned(params, v) }
        }
        Ok(_) => {}
        Err(e) => c.set_error(e),
    })
}

#[no_mangle]
pub extern "C" fn glGenerateMipmap(target: GLenum) {
    with_ctx_outside(|c| c.generate_mipmap(target))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glBlitFramebuffer(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    with_ctx_list_outside(move |c| {
        c.blit_framebuffer([src_x0, src_y0, src_x1, src_y1], [dst_x0, dst_y0, dst_x1, dst_y1], mask, filter)
    })
}
