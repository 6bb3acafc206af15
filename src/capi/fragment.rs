//! Entry points for the per-fragment operations and the buffers behind them: scissor, alpha
//! test, stencil, blending, logic op, fog, hints, draw/read buffer, accumulation buffer.

use super::{read_params_f, read_params_i, with_ctx_list_outside};
use crate::context::{hint_index, Context};
use crate::framebuffer::ColorBuffer;
use crate::gl::*;

fn valid_func(f: GLenum) -> bool {
    (GL_NEVER..=GL_ALWAYS).contains(&f)
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_ctx_list_outside(move |c| {
        if width < 0 || height < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        *c.scissor_mut() = [x, y, width, height];
    })
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    with_ctx_list_outside(move |c| {
        if !valid_func(func) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.color_mut().alpha_func = func;
        c.color_mut().alpha_ref = if reference > 0.0 { reference.min(1.0) } else { 0.0 };
    })
}

#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) {
    with_ctx_list_outside(move |c| {
        if !valid_func(func) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.update_stencil(|f| {
            f.func = func;
            f.reference = reference;
            f.value_mask = mask;
        });
    })
}

fn valid_stencil_op(op: GLenum) -> bool {
    matches!(op, GL_KEEP | GL_ZERO | GL_REPLACE | GL_INCR | GL_DECR | GL_INVERT | GL_INCR_WRAP | GL_DECR_WRAP)
}

#[no_mangle]
pub extern "C" fn glStencilOp(sfail: GLenum, zfail: GLenum, zpass: GLenum) {
    with_ctx_list_outside(move |c| {
        if !(valid_stencil_op(sfail) && valid_stencil_op(zfail) && valid_stencil_op(zpass)) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.update_stencil(|f| {
            f.fail = sfail;
            f.zfail = zfail;
            f.zpass = zpass;
        });
    })
}

/// EXT_stencil_two_side: which face glStencilFunc/Op/Mask set and the GL_STENCIL_* queries
/// report (the enable, not this, picks what back-facing polygons use). Compiled into display
/// lists, as Mesa does.
#[no_mangle]
pub extern "C" fn glActiveStencilFaceEXT(face: GLenum) {
    with_ctx_list_outside(move |c| match face {
        GL_FRONT | GL_BACK => c.stencil_mut().active_face = face,
        _ => c.set_error(GL_INVALID_ENUM),
    })
}

/// ATI_separate_stencil: the front and back (ATI) faces' functions, one reference and mask.
#[no_mangle]
pub extern "C" fn glStencilFuncSeparateATI(frontfunc: GLenum, backfunc: GLenum, reference: GLint, mask: GLuint) {
    with_ctx_list_outside(move |c| {
        if !(valid_func(frontfunc) && valid_func(backfunc)) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.update_stencil_faces(true, false, |f| f.func = frontfunc);
        c.update_stencil_faces(false, true, |f| f.func = backfunc);
        c.update_stencil_faces(true, true, |f| {
            f.reference = reference;
            f.value_mask = mask;
        });
    })
}

/// ATI_separate_stencil: the operations of GL_FRONT, GL_BACK (the ATI back face) or both.
#[no_mangle]
pub extern "C" fn glStencilOpSeparateATI(face: GLenum, sfail: GLenum, zfail: GLenum, zpass: GLenum) {
    with_ctx_list_outside(move |c| {
        let (front, back) = match face {
            GL_FRONT => (true, false),
            GL_BACK => (false, true),
            GL_FRONT_AND_BACK => (true, true),
            _ => return c.set_error(GL_INVALID_ENUM),
        };
        if !(valid_stencil_op(sfail) && valid_stencil_op(zfail) && valid_stencil_op(zpass)) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.update_stencil_faces(front, back, |f| {
            f.fail = sfail;
            f.zfail = zfail;
            f.zpass = zpass;
        });
    })
}

fn valid_factor(f: GLenum, dst: bool) -> bool {
    match f {
        GL_ZERO
        | GL_ONE
        | GL_SRC_COLOR
        | GL_ONE_MINUS_SRC_COLOR
        | GL_DST_COLOR
        | GL_ONE_MINUS_DST_COLOR
        | GL_SRC_ALPHA
        | GL_ONE_MINUS_SRC_ALPHA
        | GL_DST_ALPHA
        | GL_ONE_MINUS_DST_ALPHA
        | GL_CONSTANT_COLOR
        | GL_ONE_MINUS_CONSTANT_COLOR
        | GL_CONSTANT_ALPHA
        | GL_ONE_MINUS_CONSTANT_ALPHA => true,
        // GL 1.5 allows SRC_ALPHA_SATURATE only as a source factor.
        GL_SRC_ALPHA_SATURATE => !dst,
        _ => false,
    }
}

fn blend_func(c: &mut Context, f: [GLenum; 4]) {
    if !(valid_factor(f[0], false) && valid_factor(f[1], true) && valid_factor(f[2], false) && valid_factor(f[3], true))
    {
        return c.set_error(GL_INVALID_ENUM);
    }
    c.color_mut().blend_func = f;
}

#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    with_ctx_list_outside(move |c| blend_func(c, [sfactor, dfactor, sfactor, dfactor]))
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_a: GLenum, dst_a: GLenum) {
    with_ctx_list_outside(move |c| blend_func(c, [src_rgb, dst_rgb, src_a, dst_a]))
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    with_ctx_list_outside(move |c| {
        // GL_LOGIC_OP: EXT_blend_logic_op (blending applies the logic op instead).
        if !matches!(mode, GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX | GL_LOGIC_OP) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.color_mut().blend_equation = [mode, mode];
    })
}

/// EXT_blend_equation_separate. Only the five arithmetic equations: GL_LOGIC_OP (which
/// EXT_blend_logic_op allows in glBlendEquation) is GL_INVALID_ENUM in either argument, as in
/// Mesa 22.3, so a logic-op blend always has both equations GL_LOGIC_OP.
fn blend_equation_separate(c: &mut Context, rgb: GLenum, alpha: GLenum) {
    let ok = |m| matches!(m, GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX);
    if !(ok(rgb) && ok(alpha)) {
        return c.set_error(GL_INVALID_ENUM);
    }
    c.color_mut().blend_equation = [rgb, alpha];
}

#[no_mangle]
pub extern "C" fn glBlendEquationSeparateEXT(mode_rgb: GLenum, mode_alpha: GLenum) {
    with_ctx_list_outside(move |c| blend_equation_separate(c, mode_rgb, mode_alpha))
}

/// ATI_blend_equation_separate: Mesa's name for the same command (not in gl.xml).
#[no_mangle]
pub extern "C" fn glBlendEquationSeparateATI(mode_rgb: GLenum, mode_alpha: GLenum) {
    glBlendEquationSeparateEXT(mode_rgb, mode_alpha)
}

#[no_mangle]
pub extern "C" fn glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    with_ctx_list_outside(move |c| {
        c.color_mut().blend_color = [r, g, b, a].map(|v| if v > 0.0 { v.min(1.0) } else { 0.0 });
    })
}

#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    with_ctx_list_outside(move |c| {
        if !(GL_CLEAR..=GL_SET).contains(&opcode) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.color_mut().logic_op = opcode;
    })
}

/// glFogf/glFogi with GL_FOG_COLOR take (param, 0, 0, 0), as Mesa does (3.10 allows only
/// the vector forms there; docs/COVERAGE.md, differences from the spec); glFogi's color
/// converts as glFogiv's.
#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    with_ctx_list_outside(move |c| c.fog(pname, &[param, 0.0, 0.0, 0.0]))
}

#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    let x = if pname == GL_FOG_COLOR { ((2.0 * param as f64 + 1.0) / 4294967295.0) as f32 } else { param as f32 };
    with_ctx_list_outside(move |c| c.fog(pname, &[x, 0.0, 0.0, 0.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: glFogfv reads 4 values for GL_FOG_COLOR and 1 otherwise (3.10).
    if let Some(v) = unsafe { read_params_f(params, if pname == GL_FOG_COLOR { 4 } else { 1 }) } {
        with_ctx_list_outside(move |c| c.fog(pname, &v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    let color = pname == GL_FOG_COLOR;
    // SAFETY: as for glFogfv.
    if let Some(v) = unsafe { read_params_i(params, if color { 4 } else { 1 }, color) } {
        with_ctx_list_outside(move |c| c.fog(pname, &v))
    }
}

#[no_mangle]
pub extern "C" fn glFogCoordf(coord: GLfloat) {
    super::immediate::fog_coord(coord)
}

#[no_mangle]
pub extern "C" fn glFogCoordd(coord: GLdouble) {
    super::immediate::fog_coord(coord as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glFogCoordfv(coord: *const GLfloat) {
    if !coord.is_null() {
        // SAFETY: one value at a non-null pointer.
        super::immediate::fog_coord(unsafe { std::ptr::read_unaligned(coord) })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glFogCoorddv(coord: *const GLdouble) {
    if !coord.is_null() {
        // SAFETY: one value at a non-null pointer.
        super::immediate::fog_coord(unsafe { std::ptr::read_unaligned(coord) } as f32)
    }
}

/// glHint: stored for every target. GL_FOG_HINT GL_FASTEST computes fog per vertex (other
/// values per fragment); GL_PHONG_HINT_WIN GL_FASTEST approximates Phong shading's
/// normalizations and powers (`base::light::Fast`); the other hints do not change rendering
/// yet.
#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    with_ctx_list_outside(move |c| {
        if c.api == crate::context::Api::Es1 && !crate::context::es1::HINTS.contains(&target) {
            return c.set_error(GL_INVALID_ENUM);
        }
        let Some(i) = hint_index(target) else { return c.set_error(GL_INVALID_ENUM) };
        if !matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.hints_mut()[i] = mode;
    })
}

/// Whether `mode` names color buffers that exist (4.2.1, 4.3.2): the left ones, front and
/// back. GL_BACK and GL_BACK_LEFT are accepted without a back buffer too, where they are the
/// front one, as Mesa (its OSMesa and single-buffered GLX contexts) accepts them; right and
/// aux buffers do not exist.
fn buffer_exists(mode: GLenum) -> Result<(), GLenum> {
    match mode {
        GL_FRONT | GL_LEFT | GL_FRONT_LEFT | GL_FRONT_AND_BACK | GL_BACK | GL_BACK_LEFT => Ok(()),
        GL_RIGHT | GL_FRONT_RIGHT | GL_BACK_RIGHT => Err(GL_INVALID_OPERATION),
        m if (GL_AUX0..GL_AUX0 + 4).contains(&m) => Err(GL_INVALID_OPERATION),
        _ => Err(GL_INVALID_ENUM),
    }
}

/// Whether a framebuffer object may take `mode` as its draw or read buffer: GL_NONE or a
/// color attachment point; the window's buffer names (and color attachments past
/// GL_MAX_COLOR_ATTACHMENTS) are GL_INVALID_OPERATION, other values GL_INVALID_ENUM.
fn fbo_buffer_ok(mode: GLenum) -> Result<(), GLenum> {
    if mode == GL_NONE || crate::context::fbo::color_index(mode).is_some() {
        return Ok(());
    }
    match buffer_exists(mode) {
        Err(GL_INVALID_ENUM) if !(GL_COLOR_ATTACHMENT0..=GL_COLOR_ATTACHMENT15).contains(&mode) => Err(GL_INVALID_ENUM),
        _ => Err(GL_INVALID_OPERATION),
    }
}

/// A color attachment point names no buffer of the window's framebuffer.
fn window_buffer_ok(mode: GLenum) -> Result<(), GLenum> {
    if (GL_COLOR_ATTACHMENT0..=GL_COLOR_ATTACHMENT15).contains(&mode) {
        return Err(GL_INVALID_OPERATION);
    }
    buffer_exists(mode)
}

#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    with_ctx_list_outside(move |c| {
        let ok = if c.fbo.draw != 0 {
            fbo_buffer_ok(mode)
        } else if mode != GL_NONE {
            window_buffer_ok(mode)
        } else {
            Ok(())
        };
        if let Err(e) = ok {
            return c.set_error(e);
        }
        c.color_mut().draw_buffer = mode;
        c.update_draw_target();
        if c.fbo.draw != 0 {
            c.fbo_buffers_changed();
        }
    })
}

#[no_mangle]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    with_ctx_list_outside(move |c| {
        if c.fbo.read != 0 {
            if let Err(e) = fbo_buffer_ok(mode) {
                return c.set_error(e);
            }
            *c.read_buffer_mut() = mode;
            return c.fbo_buffers_changed();
        }
        // 4.3.2 lists no GL_FRONT_AND_BACK (nor GL_NONE) for reading.
        if mode == GL_FRONT_AND_BACK {
            return c.set_error(GL_INVALID_ENUM);
        }
        if let Err(e) = window_buffer_ok(mode) {
            return c.set_error(e);
        }
        *c.read_buffer_mut() = mode;
    })
}

#[no_mangle]
pub extern "C" fn glClearAccum(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    with_ctx_list_outside(move |c| *c.clear_accum_mut() = [r, g, b, a].map(|v| v.max(-1.0).min(1.0)))
}

#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    with_ctx_list_outside(move |c| {
        if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
            return c.set_error(GL_INVALID_ENUM);
        }
        if !c.fbo_complete_or_error(false) {
            return;
        }
        let has_accum = c.renderer.as_ref().is_some_and(|r| r.fb().accum.is_some());
        if !has_accum {
            return c.set_error(GL_INVALID_OPERATION);
        }
        // Selection and feedback write no pixels (as Mesa: accumulation only in GL_RENDER).
        if c.render.mode != GL_RENDER {
            return;
        }
        let mask = if c.state().color.draw_buffer == GL_NONE { [false; 4] } else { c.state().color.mask };
        let r = c.renderer.as_mut().expect("checked");
        let rect = {
            let (w, h) = (r.fb().width, r.fb().height);
            c.scissor_rect(w, h)
        };
        // GL_ACCUM and GL_LOAD read the read buffer; GL_RETURN writes each draw buffer
        // (4.2.4). `pixels_of` rasterizes what is recorded first.
        let buffers: &[ColorBuffer] = match (op, c.draw_target()) {
            (GL_RETURN, Some(t)) => t.buffers(),
            (GL_RETURN, None) => &[],
            _ => &[c.read_color_buffer()],
        };
        let r = c.renderer.as_mut().expect("checked");
        for &b in buffers {
            crate::framebuffer::accum::accum(&mut r.pixels_of(b), op, value, rect, mask);
            if op == GL_RETURN {
                r.note_written(b);
            }
        }
    })
}
