//! The OSMesa context API (Mesa's GL/osmesa.h): create/destroy contexts, bind a caller
//! buffer, query it, look up entry points.

use super::{current_handle, set_current_handle, with_ctx};
use crate::context::fbo::FboTable;
use crate::context::list::ListTable;
use crate::context::texture::TextureTable;
use crate::context::{Config, Context, MAX_SIZE};
use crate::framebuffer::copy_out::{Drawable, OSMESA_ARGB, OSMESA_BGR, OSMESA_BGRA, OSMESA_RGB_565};
use crate::framebuffer::DepthData;
use crate::gl::*;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: GLint = 0x30;
pub const OSMESA_STENCIL_BITS: GLint = 0x31;
pub const OSMESA_ACCUM_BITS: GLint = 0x32;
pub const OSMESA_PROFILE: GLint = 0x33;
pub const OSMESA_CORE_PROFILE: GLint = 0x34;
pub const OSMESA_COMPAT_PROFILE: GLint = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: GLint = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: GLint = 0x37;

/// What an `OSMesaContext` points to.
pub struct Handle {
    pub ctx: Context,
    /// The display-list namespace, also held by `ctx`: kept here so that a context created
    /// with this one as its sharelist can take it without touching `ctx`, which may be in
    /// use in another thread. Never reassigned. The texture objects are shared the same way.
    lists: Arc<Mutex<ListTable>>,
    /// The texture-object namespace, likewise.
    textures: Arc<Mutex<TextureTable>>,
    /// The framebuffer- and renderbuffer-object namespace, likewise (Mesa shares both
    /// kinds of object between contexts that share display lists).
    fbos: Arc<Mutex<FboTable>>,
    /// Current in some thread (a context may be current in only one).
    bound: AtomicBool,
    /// OSMesaDestroyContext was called while current elsewhere: free on release.
    destroy_pending: AtomicBool,
}

pub type OSMesaContext = *mut Handle;
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// Catch panics at the OSMesa boundary, returning `default` instead.
fn guard<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

/// Create a context; with a non-null `share`, display lists are shared with it.
fn create(format: GLenum, depth: GLint, stencil: GLint, accum: GLint, share: OSMesaContext) -> OSMesaContext {
    let ok_format = matches!(format, GL_RGBA | GL_RGB | OSMESA_BGRA | OSMESA_ARGB | OSMESA_BGR | OSMESA_RGB_565);
    if !ok_format || depth < 0 || stencil < 0 || accum < 0 {
        return std::ptr::null_mut();
    }
    let cfg = Config { format, depth_bits: depth, stencil_bits: stencil, accum_bits: accum };
    let mut ctx = Context::new(cfg);
    if !share.is_null() {
        // SAFETY: a non-null sharelist is a live context from OSMesaCreateContext* (Mesa's
        // contract); only its immutable `lists`, `textures` and `fbos` fields are read.
        let (lists, textures, fbos) =
            unsafe { (Arc::clone(&(*share).lists), Arc::clone(&(*share).textures), Arc::clone(&(*share).fbos)) };
        ctx.lists.table = lists;
        ctx.texture_mut().table = textures;
        ctx.fbo.table = fbos;
    }
    let lists = Arc::clone(&ctx.lists.table);
    let textures = Arc::clone(&ctx.state().texture.table);
    let fbos = Arc::clone(&ctx.fbo.table);
    Box::into_raw(Box::new(Handle {
        ctx,
        lists,
        textures,
        fbos,
        bound: AtomicBool::new(false),
        destroy_pending: AtomicBool::new(false),
    }))
}

/// OSMesaCreateContext: 24 depth bits, 8 stencil bits, no accumulation buffer, as Mesa's
/// Gallium OSMesa.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    guard(std::ptr::null_mut(), || create(format, 24, 8, 0, sharelist))
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(std::ptr::null_mut(), || create(format, depth_bits, stencil_bits, accum_bits, sharelist))
}

/// OSMesaCreateContextAttribs. Only the compatibility profile at GL version <= 1.5 exists.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attrib_list: *const GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(std::ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (GL_RGBA, 24, 8, 0);
        let (mut major, mut minor) = (1, 0);
        if !attrib_list.is_null() {
            let mut i = 0;
            loop {
                // SAFETY: the list is terminated by 0 (Mesa's contract); pairs are read up to it.
                let key = unsafe { *attrib_list.add(i) };
                if key == 0 {
                    break;
                }
                // SAFETY: as above; each key is followed by its value.
                let val = unsafe { *attrib_list.add(i + 1) };
                match key {
                    OSMESA_FORMAT => format = val as GLenum,
                    OSMESA_DEPTH_BITS => depth = val,
                    OSMESA_STENCIL_BITS => stencil = val,
                    OSMESA_ACCUM_BITS => accum = val,
                    OSMESA_PROFILE => {
                        if val != OSMESA_COMPAT_PROFILE {
                            return std::ptr::null_mut();
                        }
                    }
                    OSMESA_CONTEXT_MAJOR_VERSION => major = val,
                    OSMESA_CONTEXT_MINOR_VERSION => minor = val,
                    _ => return std::ptr::null_mut(),
                }
                i += 2;
            }
        }
        if major > 1 || (major == 1 && minor > 5) {
            return std::ptr::null_mut();
        }
        create(format, depth, stencil, accum, sharelist)
    })
}

/// Free a handle that no thread has current.
fn free(h: OSMesaContext) {
    // SAFETY: `h` came from Box::into_raw in `create` and is freed once: callers clear it from
    // every thread-local slot first.
    drop(unsafe { Box::from_raw(h) });
}

/// SOFTGL_OSMESA_OUTPUT=PATH (set by `softgl run` and `softgl compare`): when a context
/// bound to a buffer is destroyed, its color buffer is written to PATH as a PNG (top row
/// first); a `%d` in PATH takes a count of the images written, so each context gets its
/// own file. This is how the `softgl` command captures OSMesa programs, which write their
/// images themselves.
fn capture_on_destroy(h: &mut Handle) {
    static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let Some(pattern) = std::env::var_os("SOFTGL_OSMESA_OUTPUT") else { return };
    let Some((w, hgt)) = h.ctx.window_renderer().map(|r| (r.fb().width, r.fb().height)) else { return };
    if h.ctx.fbo.read != 0 || w <= 0 || hgt <= 0 {
        return;
    }
    h.ctx.finish();
    let px = h.ctx.read_colors(0, 0, w, hgt);
    let (wu, hu) = (w as usize, hgt as usize);
    let mut rgba = Vec::with_capacity(wu * hu * 4);
    for y in (0..hu).rev() {
        for p in &px[y * wu..(y + 1) * wu] {
            rgba.extend(p.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8));
        }
    }
    let n = COUNT.fetch_add(1, Ordering::Relaxed) + 1;
    let path = pattern.to_string_lossy().replace("%d", &n.to_string());
    if let Err(e) = image::save_buffer(&path, &rgba, w as u32, hgt as u32, image::ExtendedColorType::Rgba8) {
        eprintln!("softgl: SOFTGL_OSMESA_OUTPUT {path}: {e}");
    }
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard((), || {
        if ctx.is_null() {
            return;
        }
        if current_handle() == ctx {
            // SAFETY: current in this thread, so alive and not used elsewhere.
            capture_on_destroy(unsafe { &mut *ctx });
            set_current_handle(std::ptr::null_mut());
            // SAFETY: current in this thread, so alive and not used elsewhere.
            unsafe { (*ctx).bound.store(false, Ordering::Release) };
            free(ctx);
            return;
        }
        // SAFETY: the caller passes a context it created and has not destroyed.
        let h = unsafe { &*ctx };
        if h.bound.load(Ordering::Acquire) {
            h.destroy_pending.store(true, Ordering::Release);
        } else {
            // SAFETY: bound nowhere, so no other thread uses it.
            capture_on_destroy(unsafe { &mut *ctx });
            free(ctx);
        }
    })
}

/// Release the context current in this thread (before binding another or none).
fn release_current() {
    let cur = current_handle();
    if cur.is_null() {
        return;
    }
    // SAFETY: current in this thread, hence alive.
    let h = unsafe { &mut *cur };
    // A GLX context made with GLX_CONTEXT_RELEASE_BEHAVIOR_NONE_ARB keeps what it recorded
    // pending (KHR_context_flush_control); every other context is finished.
    if h.ctx.release_flush {
        let _ = catch_unwind(AssertUnwindSafe(|| h.ctx.finish()));
    }
    set_current_handle(std::ptr::null_mut());
    h.bound.store(false, Ordering::Release);
    if h.destroy_pending.load(Ordering::Acquire) {
        free(cur);
    }
}

/// Make `ctx` current in this thread drawing into `fb`, a handle on a shared framebuffer
/// (GLX): OSMesaMakeCurrent with the drawable's buffers in place of a caller buffer. False if
/// the context is current in another thread.
pub(crate) fn make_current_shared(ctx: OSMesaContext, fb: crate::framebuffer::Framebuffer) -> bool {
    guard(false, || {
        if ctx.is_null() {
            return false;
        }
        // SAFETY: the caller (glx) passes a live context.
        let h = unsafe { &mut *ctx };
        if current_handle() != ctx {
            if h.bound.swap(true, Ordering::AcqRel) {
                return false;
            }
            release_current();
        }
        h.ctx.attach_shared(fb);
        set_current_handle(ctx);
        true
    })
}

/// Make `ctx` current in this thread with no window framebuffer (EGL_KHR_surfaceless_context):
/// what was drawn into its old one is rasterized and the context lets go of it. False if
/// the context is current in another thread.
pub(crate) fn make_current_surfaceless(ctx: OSMesaContext) -> bool {
    guard(false, || {
        if ctx.is_null() {
            return false;
        }
        // SAFETY: the caller (glx) passes a live context.
        let h = unsafe { &mut *ctx };
        if current_handle() != ctx {
            if h.bound.swap(true, Ordering::AcqRel) {
                return false;
            }
            release_current();
        }
        h.ctx.detach_window();
        set_current_handle(ctx);
        true
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard(GL_FALSE as GLboolean, || {
        if ctx.is_null() {
            // Mesa: a NULL context with a NULL buffer releases the current one; with a buffer
            // it is a failed call that changes nothing.
            if !buffer.is_null() {
                return GL_FALSE as GLboolean;
            }
            release_current();
            return GL_TRUE as GLboolean;
        }
        if buffer.is_null() || width <= 0 || height <= 0 || width > MAX_SIZE || height > MAX_SIZE {
            return GL_FALSE as GLboolean;
        }
        // SAFETY: the caller passes a live context.
        let h = unsafe { &mut *ctx };
        let format = h.ctx.config.format;
        if !Drawable::valid_format(format, ty) {
            return GL_FALSE as GLboolean;
        }
        if current_handle() != ctx {
            if h.bound.swap(true, Ordering::AcqRel) {
                // Current in another thread.
                return GL_FALSE as GLboolean;
            }
            release_current();
        }
        let old = h.ctx.drawable;
        let d = Drawable {
            buffer: buffer as *mut u8,
            format,
            ty,
            width,
            height,
            row_length: old.map_or(0, |o| o.row_length),
            y_up: old.map_or(true, |o| o.y_up),
        };
        // Nothing is copied into the old buffer: as in Mesa, what was drawn since the last
        // glFinish/glFlush shows in the buffer bound at the next one (the framebuffer is kept
        // when the size stays), and a buffer the application has moved on from is not
        // written again.
        if !h.ctx.bind_drawable(d) {
            h.bound.store(false, Ordering::Release);
            return GL_FALSE as GLboolean;
        }
        set_current_handle(ctx);
        GL_TRUE as GLboolean
    })
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    current_handle()
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    with_ctx(|c| {
        let Some(d) = c.drawable.as_mut() else { return };
        match pname {
            OSMESA_ROW_LENGTH => {
                if value >= 0 {
                    d.row_length = value;
                } else {
                    c.set_error(GL_INVALID_VALUE);
                }
            }
            OSMESA_Y_UP => d.y_up = value != 0,
            _ => c.set_error(GL_INVALID_ENUM),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    let v = with_ctx(|c| {
        let d = c.drawable?;
        Some(match pname {
            OSMESA_WIDTH => d.width,
            OSMESA_HEIGHT => d.height,
            OSMESA_FORMAT => d.format as GLint,
            OSMESA_TYPE => d.ty as GLint,
            OSMESA_ROW_LENGTH => d.row_length,
            OSMESA_Y_UP => d.y_up as GLint,
            OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_SIZE,
            _ => {
                c.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    });
    if let Some(v) = v {
        // SAFETY: non-null pointer to one GLint, as the API requires.
        unsafe { *value = v };
    }
}

/// OSMesaGetDepthBuffer: the internal depth buffer, after completing pending rendering.
/// Rows are bottom-up; 16-bit buffers have 2 bytes per value, 24/32-bit ones 4.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE as GLboolean, || {
        if c.is_null() {
            return GL_FALSE as GLboolean;
        }
        // SAFETY: a live context passed by the caller; only this thread uses it now.
        let h = unsafe { &mut *c };
        let r = h.ctx.window_renderer_mut();
        // `pixels_exposed` rasterizes what is recorded first, and keeps the storage up to
        // date at later flushes (the application may keep the pointer).
        let (w, hh, bpv, ptr): (GLint, GLint, GLint, *mut c_void) = match r.and_then(|r| {
            let fb = r.pixels_exposed();
            let (w, hh) = (fb.width, fb.height);
            fb.depth.as_mut().map(|d| (w, hh, d))
        }) {
            Some((w, hh, DepthData::D16(b))) => (w, hh, 2, b.as_mut_ptr() as *mut c_void),
            Some((w, hh, DepthData::D24(b))) | Some((w, hh, DepthData::D32(b))) => {
                (w, hh, 4, b.as_mut_ptr() as *mut c_void)
            }
            None => (0, 0, 0, std::ptr::null_mut()),
        };
        // SAFETY: each out-pointer is written only when non-null.
        unsafe {
            if !width.is_null() {
                *width = w;
            }
            if !height.is_null() {
                *height = hh;
            }
            if !bytes_per_value.is_null() {
                *bytes_per_value = bpv;
            }
            if !buffer.is_null() {
                *buffer = ptr;
            }
        }
        if ptr.is_null() {
            GL_FALSE as GLboolean
        } else {
            GL_TRUE as GLboolean
        }
    })
}

/// OSMesaGetColorBuffer: the caller's buffer, brought up to date first.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE as GLboolean, || {
        if c.is_null() {
            return GL_FALSE as GLboolean;
        }
        // SAFETY: a live context passed by the caller.
        let h = unsafe { &mut *c };
        h.ctx.finish();
        let (w, hh, f, p) = match h.ctx.drawable {
            Some(d) => (d.width, d.height, d.format as GLint, d.buffer as *mut c_void),
            None => (0, 0, 0, std::ptr::null_mut()),
        };
        // SAFETY: each out-pointer is written only when non-null.
        unsafe {
            if !width.is_null() {
                *width = w;
            }
            if !height.is_null() {
                *height = hh;
            }
            if !format.is_null() {
                *format = f;
            }
            if !buffer.is_null() {
                *buffer = p;
            }
        }
        if p.is_null() {
            GL_FALSE as GLboolean
        } else {
            GL_TRUE as GLboolean
        }
    })
}

/// OSMesaColorClamp: whether fragment colors are clamped to \[0,1\] in float buffers.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    with_ctx(|c| c.set_clamp_color(enable != 0))
}

/// OSMesaGetProcAddress: any exported gl*/OSMesa* entry point of this library (extension
/// aliases included), NULL for other names.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> OSMESAproc {
    guard(None, || {
        if name.is_null() {
            return None;
        }
        // SAFETY: a NUL-terminated string from the caller.
        let bytes = unsafe { CStr::from_ptr(name) }.to_bytes();
        if !(bytes.starts_with(b"gl") && !bytes.starts_with(b"glX") || bytes.starts_with(b"OSMesa")) {
            return None;
        }
        let p = super::ext::proc_address(bytes)?;
        // SAFETY: the address of one of our extern "C" functions; the caller casts it to the
        // function's real type before calling.
        Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(p) })
    })
}
