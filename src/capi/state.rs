//! Entry points for enables, clears, viewport/depth state, masks, face culling, shading,
//! errors, strings, pixel store and glReadPixels.

use super::{b, with_ctx, with_ctx_list, with_ctx_list_outside, with_ctx_list_outside_quiet, with_ctx_outside};
use crate::context::Context;
use crate::framebuffer::clear::ClearCmd;
use crate::framebuffer::read_pixels;
use crate::gl::*;
use std::ffi::c_void;

fn enable(c: &mut Context, cap: GLenum, on: bool) {
    // Mesa lets glEnable/glDisable switch the client arrays as glEnableClientState does, and
    // programs (piglit's among them) rely on it; 2.8 lists them only for EnableClientState
    // (docs/COVERAGE.md, differences from the spec).
    let es = c.api == crate::context::Api::Es1;
    if let Some(a) = c.arrays_mut().by_cap_api(cap, es) {
        a.enabled = on;
        return;
    }
    if es && !crate::context::es1::CAPS.contains(&cap) {
        return c.set_error(GL_INVALID_ENUM);
    }
    // Texture enables belong to the active texture unit.
    if let Some(b) = crate::context::texture::UNIT_CAPS.iter().position(|&x| x == cap) {
        if (c.texture_mut().unit_mut().enables & (1 << b) != 0) != on {
            c.state_command();
        }
        let u = c.texture_mut().unit_mut();
        if on {
            u.enables |= 1 << b;
        } else {
            u.enables &= !(1 << b);
        }
        return;
    }
    let before = c.state().caps;
    if before.get(cap) != on {
        c.state_command();
    }
    let mut caps = before;
    if !caps.set(cap, on) {
        return c.set_error(GL_INVALID_ENUM);
    }
    // Only a change marks the enable group: programs repeat glEnable at every draw.
    if caps != before {
        *c.caps_mut() = caps;
    }
    if cap == GL_COLOR_MATERIAL && on != before.get(GL_COLOR_MATERIAL) {
        // As Mesa: enabling copies the current color (but into what glMaterial just set, see
        // `lighting::MaterialTrack`); disabling synchronizes; repeating either does nothing.
        if on {
            c.color_material_enabled();
        } else {
            c.sync_material();
        }
    }
}

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    with_ctx_list_outside_quiet(move |c| enable(c, cap, true))
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    with_ctx_list_outside_quiet(move |c| enable(c, cap, false))
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_ctx_outside(|c| {
        let es = c.api == crate::context::Api::Es1;
        if let Some(a) = c.arrays_mut().by_cap_api(cap, es) {
            return a.enabled as GLboolean;
        }
        if es && !crate::context::es1::CAPS.contains(&cap) {
            c.set_error(GL_INVALID_ENUM);
            return GL_FALSE as GLboolean;
        }
        if crate::context::texture::UNIT_CAPS.contains(&cap) {
            return c.state().texture.unit().enabled(cap) as GLboolean;
        }
        if crate::context::caps::cap_bit(cap).is_none() {
            c.set_error(GL_INVALID_ENUM);
            return GL_FALSE as GLboolean;
        }
        c.state().caps.get(cap) as GLboolean
    })
}

#[no_mangle]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, bl: GLclampf, a: GLclampf) {
    // Clamped when specified (GL 1.5 ClearColor takes clampf).
    with_ctx_list_outside(move |c| {
        c.color_mut().clear_color = [r, g, bl, a].map(|v| if v > 0.0 { v.min(1.0) } else { 0.0 })
    })
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    with_ctx_list_outside(move |c| c.depth_mut().clear = if depth > 0.0 { depth.min(1.0) } else { 0.0 })
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    with_ctx_list_outside(move |c| c.stencil_mut().clear = s)
}

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    with_ctx_list_outside(move |c| {
        let allowed = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !allowed != 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        // Selection and feedback write no pixels (5.2, 5.3; Mesa clears only in GL_RENDER).
        if c.render.mode != GL_RENDER {
            return;
        }
        let Some((w, h)) = c.renderer.as_ref().map(|r| (r.fb().width, r.fb().height)) else {
            return c.no_framebuffer(false);
        };
        let rect = c.scissor_rect(w, h);
        let st = c.state().clone();
        // A framebuffer object's color image has only its format's components.
        let ch = c.draw_channels();
        let color_mask = [0, 1, 2, 3].map(|i| st.color.mask[i] && ch[i]);
        let Some(r) = c.renderer.as_mut() else { return };
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            crate::framebuffer::accum::clear(&mut r.pixels(), st.clear_accum, rect);
        }
        let color_on = st.color.draw_buffer != GL_NONE && color_mask.iter().any(|&m| m);
        // EXT_framebuffer_sRGB (GL 4.6 17.4.3: a clear takes the sRGB conversion): into an
        // sRGB image with FRAMEBUFFER_SRGB on, the clear color's R, G, B are encoded; k / 255
        // quantizes back to k exactly.
        let mut clear_color = st.color.clear_color;
        if st.caps.get(GL_FRAMEBUFFER_SRGB) && r.fb().srgb {
            for v in &mut clear_color[..3] {
                *v = crate::pixel::srgb::encode_u8(*v) as f32 / 255.0;
            }
        }
        let cmd = ClearCmd {
            rect,
            color: (mask & GL_COLOR_BUFFER_BIT != 0 && color_on).then_some((clear_color, color_mask)),
            // The buffers of the draw target, taken when the tile records it.
            color_bufs: 0,
            depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && st.depth.mask)
                .then(|| r.fb().depth.as_ref().map(|d| (st.depth.clear * d.max_value() as f64).round() as u32))
                .flatten(),
            stencil: (mask & GL_STENCIL_BUFFER_BIT != 0 && st.stencil.front.write_mask & 0xFF != 0)
                .then_some((st.stencil.clear as u8, st.stencil.front.write_mask as u8)),
        };
        if cmd.color.is_some() || cmd.depth.is_some() || cmd.stencil.is_some() {
            r.clear(cmd);
        }
    })
}

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    crate::glx::follow_resize();
    with_ctx_list_outside(move |c| {
        if width < 0 || height < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        // Clamped to GL_MAX_VIEWPORT_DIMS (2.11.1).
        let m = crate::context::MAX_SIZE;
        c.view_mut().rect = [x, y, width.min(m), height.min(m)];
    })
}

#[no_mangle]
pub extern "C" fn glDepthRange(n: GLclampd, f: GLclampd) {
    let cl = |v: f64| if v > 0.0 { v.min(1.0) } else { 0.0 };
    with_ctx_list_outside(move |c| c.view_mut().depth_range = [cl(n), cl(f)])
}

fn valid_func(f: GLenum) -> bool {
    (GL_NEVER..=GL_ALWAYS).contains(&f)
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    with_ctx_list_outside(move |c| {
        if !valid_func(func) {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.depth_mut().func = func;
    })
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    with_ctx_list_outside(move |c| {
        c.depth_mut().mask = b(flag);
    })
}

#[no_mangle]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, bl: GLboolean, a: GLboolean) {
    with_ctx_list_outside(move |c| {
        c.color_mut().mask = [b(r), b(g), b(bl), b(a)];
    })
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    with_ctx_list_outside(move |c| {
        c.update_stencil(|f| f.write_mask = mask);
    })
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    with_ctx_list_outside(move |c| match mode {
        GL_FRONT | GL_BACK | GL_FRONT_AND_BACK => c.polygon_mut().cull_face_mode = mode,
        _ => c.set_error(GL_INVALID_ENUM),
    })
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    with_ctx_list_outside(move |c| match mode {
        GL_CW | GL_CCW => c.polygon_mut().front_face = mode,
        _ => c.set_error(GL_INVALID_ENUM),
    })
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    with_ctx_list_outside(move |c| match mode {
        // GL_WIN_phong_shading: GL_PHONG_WIN lights per fragment (fragment/phong.rs).
        GL_FLAT | GL_SMOOTH | GL_PHONG_WIN => *c.shade_model_mut() = mode,
        _ => c.set_error(GL_INVALID_ENUM),
    })
}

/// glGetError: inside glBegin/glEnd it is itself an error and returns 0 (2.6.3).
#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    with_ctx(|c| {
        if c.begin_mode.is_some() {
            c.set_error(GL_INVALID_OPERATION);
            return GL_NO_ERROR;
        }
        c.take_error()
    })
}

pub(crate) const VENDOR: &[u8] = b"softgl\0";
pub(crate) const RENDERER: &[u8] = b"softgl software rasterizer\0";
const VERSION: &[u8] = concat!("1.5 softgl ", env!("CARGO_PKG_VERSION"), "\0").as_bytes();
use super::ext_gen::EXTENSIONS;
/// An OpenGL ES 1.1 context's GL_VERSION: "OpenGL ES-CM 1.1" and vendor text, the form of
/// the ES 1.1 spec's 6.1.5 (Mesa: "OpenGL ES-CM 1.1 Mesa <version>").
const ES1_VERSION: &[u8] = concat!("OpenGL ES-CM 1.1 softgl ", env!("CARGO_PKG_VERSION"), "\0").as_bytes();

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    with_ctx_outside(|c| {
        let s: &[u8] = match name {
            GL_VENDOR => VENDOR,
            GL_RENDERER => RENDERER,
            GL_VERSION if c.api == crate::context::Api::Es1 => ES1_VERSION,
            GL_EXTENSIONS if c.api == crate::context::Api::Es1 => super::gles1_gen::ES1_EXTENSIONS,
            GL_VERSION => VERSION,
            GL_EXTENSIONS => EXTENSIONS,
            _ => {
                c.set_error(GL_INVALID_ENUM);
                return std::ptr::null();
            }
        };
        s.as_ptr()
    })
}

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_ctx_outside(|c| c.pixel_store(pname, param))
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    // Integer parameters take the rounded value; booleans are true for non-zero (6.1.2).
    let v = if param.is_nan() { 0 } else { param.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32 };
    let v = if param != 0.0
        && v == 0
        && matches!(pname, GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_UNPACK_SWAP_BYTES | GL_UNPACK_LSB_FIRST)
    {
        1
    } else {
        v
    };
    with_ctx_outside(|c| c.pixel_store(pname, v))
}

#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *mut c_void,
) {
    with_ctx_outside(|c| {
        if c.api == crate::context::Api::Es1 {
            if let Err(e) = crate::context::es1::read_pixels(format, ty) {
                return c.set_error(e);
            }
        }
        if width < 0 || height < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        let pack = c.state().pack;
        let buf = c.read_color_buffer();
        let t = crate::pixel::transfer::Transfer::new(&c.state().pixel);
        let transfer = (!t.is_identity()).then_some(&t);
        if !c.fbo_complete_or_error(true) || !c.single_sample_read_or_error() {
            return;
        }
        let color = !matches!(format, GL_DEPTH_COMPONENT | GL_STENCIL_INDEX | GL_DEPTH_STENCIL);
        if color && !c.read_color_or_error() {
            return;
        }
        let stages = if color && format != GL_COLOR_INDEX {
            c.imaging_stages(crate::pixel::imaging::Dims::Two)
        } else {
            Default::default()
        };
        if stages.any() {
            // SAFETY: forwarded caller contract.
            return unsafe { read_pixels_imaging(c, [x, y, width, height], format, ty, pixels, &t, &stages) };
        }
        let Some(r) = crate::context::fbo::read_renderer_of(&mut c.fbo, &mut c.renderer) else { return };
        if format == GL_DEPTH_STENCIL || ty == GL_UNSIGNED_INT_24_8 {
            // EXT_packed_depth_stencil's groups: UNSIGNED_INT_24_8 with DEPTH_STENCIL only.
            if format != GL_DEPTH_STENCIL {
                return c.set_error(GL_INVALID_OPERATION);
            }
            if let Err(e) = crate::texture::upload::check_format_type(format, ty) {
                return c.set_error(e);
            }
            let img = crate::texture::upload::ClientImage { dims: 2, width, height, depth: 1, format, ty };
            let n = match crate::texture::upload::client_extent(&img, &pack) {
                Ok(n) => n,
                Err(e) => return c.set_error(e),
            };
            let dst = match super::pbo::pack_ptr(&mut c.buffers, &pack, pixels, n) {
                Ok(p) => p,
                Err(e) => return c.set_error(e),
            };
            if dst.is_null() || n == 0 {
                return;
            }
            // SAFETY: the pack state describes n bytes at `dst`, which the application
            // provides (glReadPixels contract) or `pack_ptr` checked in the pack buffer.
            let dst = unsafe { std::slice::from_raw_parts_mut(dst, n) };
            let pack = super::pbo::resolved(&pack);
            let res = crate::framebuffer::depth_stencil::read(&r.pixels(), (x, y, width, height), &pack, transfer, dst);
            if let Err(e) = res {
                c.set_error(e);
            }
            return;
        }
        let checked = {
            // Rasterizes what is recorded first.
            let fb = &r.resolved_of(buf);
            read_pixels::check(fb, format, ty).and_then(|_| {
                // ARB_pixel_buffer_object's checks come after the others, as in Mesa.
                let n = crate::texture::upload::rect::extent(width, height, format, ty, &pack)?;
                let dst = super::pbo::pack_ptr(&mut c.buffers, &pack, pixels, n)?;
                let pack = super::pbo::resolved(&pack);
                // SAFETY: the caller passes a buffer large enough for the read (glReadPixels
                // contract), or `pack_ptr` checked the n bytes in the pack buffer.
                unsafe { read_pixels::read(fb, x, y, width, height, format, ty, &pack, transfer, dst) };
                Ok(())
            })
        };
        if let Err(e) = checked {
            c.set_error(e);
        }
    })
}

/// glReadPixels of colors through the imaging stages (ARB_imaging): the rectangle is read
/// whole through scale, bias and maps, the stages run on it (a GL_REDUCE convolution packs a
/// smaller image; a sink writes nothing), and it is packed, clamped.
///
/// # Safety
/// As glReadPixels.
unsafe fn read_pixels_imaging(
    c: &mut crate::context::Context,
    [x, y, width, height]: [i32; 4],
    format: GLenum,
    ty: GLenum,
    pixels: *mut c_void,
    t: &crate::pixel::transfer::Transfer,
    stages: &crate::pixel::imaging::Stages,
) {
    let pack = c.state().pack;
    let buf = c.read_color_buffer();
    let Some(r) = crate::context::fbo::read_renderer_of(&mut c.fbo, &mut c.renderer) else { return };
    let read = {
        let fb = &r.resolved_of(buf);
        read_pixels::check(fb, format, ty).and_then(|_| read_pixels::read_rgba(fb, x, y, width, height, t))
    };
    let px = match read {
        Ok(px) => px,
        Err(e) => return c.set_error(e),
    };
    let dst = crate::texture::upload::rect::extent(width, height, format, ty, &pack)
        .and_then(|n| super::pbo::pack_ptr(&mut c.buffers, &pack, pixels, n));
    let dst = match dst {
        Ok(d) => d,
        Err(e) => return c.set_error(e),
    };
    let mut img = crate::pixel::imaging::Image { width: width as usize, height: height as usize, px };
    if !c.imaging_apply(stages, &mut img) {
        return;
    }
    let pack = super::pbo::resolved(&pack);
    // SAFETY: the caller passes a buffer large enough for the width x height read (the
    // glReadPixels contract), or `pack_ptr` checked it in the pack buffer; the image packed
    // is at most that large.
    unsafe { read_pixels::pack_rgba(&img.px, img.width, img.height, format, ty, &pack, dst) };
}

#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    with_ctx_list_outside(move |c| c.push_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    with_ctx_list_outside(move |c| c.pop_attrib())
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_ctx_outside(|c| {
        if c.client_attrib_stack.len() >= crate::context::attrib::MAX_ATTRIB_STACK_DEPTH {
            return c.set_error(GL_STACK_OVERFLOW);
        }
        let saved = Box::new(c.state().clone());
        c.client_attrib_stack.push((mask, saved));
    })
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    with_ctx_outside(|c| {
        let Some((mask, saved)) = c.client_attrib_stack.pop() else { return c.set_error(GL_STACK_UNDERFLOW) };
        c.restore_client(&saved, mask);
    })
}

// Color-index entry points: color-index mode is out of scope (docs/COVERAGE.md); an RGBA
// context keeps the values as state (queryable, no effect on rendering), as 2.14 allows.
macro_rules! index_fns {
    ($($name:ident, $namev:ident, $t:ty);*) => {$(
        #[no_mangle]
        pub extern "C" fn $name(c: $t) {
            with_ctx_list(move |ctx| ctx.current_mut().index = c as f32)
        }
        #[no_mangle]
        pub unsafe extern "C" fn $namev(c: *const $t) {
            if !c.is_null() {
                // SAFETY: one value at a non-null pointer.
                let v = unsafe { std::ptr::read_unaligned(c) };
                with_ctx_list(move |ctx| ctx.current_mut().index = v as f32)
            }
        }
    )*};
}

index_fns!(glIndexs, glIndexsv, GLshort; glIndexi, glIndexiv, GLint; glIndexf, glIndexfv, GLfloat; glIndexd, glIndexdv, GLdouble; glIndexub, glIndexubv, GLubyte);

#[no_mangle]
pub extern "C" fn glClearIndex(c: GLfloat) {
    with_ctx_list_outside(move |ctx| ctx.color_mut().clear_index = c)
}

#[no_mangle]
pub extern "C" fn glIndexMask(mask: GLuint) {
    with_ctx_list_outside(move |ctx| ctx.color_mut().index_mask = mask)
}

/// glSampleCoverage (3.2.1): stored, clamped to [0, 1]; it affects drawing into multisample
/// framebuffers only.
#[no_mangle]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    with_ctx_list_outside(move |c| {
        *c.sample_coverage_mut() = (if value > 0.0 { value.min(1.0) } else { 0.0 }, invert != 0)
    })
}
