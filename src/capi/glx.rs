//! The GLX 1.4 entry points (GL/glx.h) and GLX_ARB_create_context. Each checks its
//! arguments and calls into `crate::glx`; errors the spec gives as X errors (BadMatch,
//! BadValue, GLXBadContext, ...) go to the application's X error handler
//! (`glx::error::send`) and the call returns False/NULL/0. Every call runs under
//! `catch_unwind`.

use crate::glx::config::{
    self, FbConfig, Request, GLX_BAD_ATTRIBUTE, GLX_BAD_SCREEN, GLX_BAD_VISUAL, GLX_NO_EXTENSION,
};
use crate::glx::error::{self, op, report, Failure, BAD_MATCH, BAD_VALUE};
use crate::glx::error::{GLX_BAD_CONTEXT, GLX_BAD_DRAWABLE, GLX_BAD_FBCONFIG, GLX_BAD_PROFILE_ARB};
use crate::glx::xlib::{xlib, Display, XVisualInfo, Xid};
use crate::glx::{self as g, GLXContext, Kind};
use std::ffi::{c_char, c_int, c_uint, c_ulong, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type Bool = c_int;
pub type GLXFBConfig = *const FbConfig;
pub type GLXextFuncPtr = Option<unsafe extern "C" fn()>;

const TRUE: Bool = 1;
const FALSE: Bool = 0;
const SUCCESS: c_int = 0;
/// glXQueryContext's return value for a bad context (glx.h).
const RET_BAD_CONTEXT: c_int = 5;

const GLX_VENDOR: c_int = 1;
const GLX_VERSION: c_int = 2;
const GLX_EXTENSIONS: c_int = 3;
const GLX_PRESERVED_CONTENTS: c_int = 0x801B;
const GLX_LARGEST_PBUFFER: c_int = 0x801C;
const GLX_WIDTH: c_int = 0x801D;
const GLX_HEIGHT: c_int = 0x801E;
const GLX_EVENT_MASK: c_int = 0x801F;
const GLX_PBUFFER_HEIGHT: c_int = 0x8040;
const GLX_PBUFFER_WIDTH: c_int = 0x8041;
const GLX_CONTEXT_MAJOR_VERSION_ARB: c_int = 0x2091;
const GLX_CONTEXT_MINOR_VERSION_ARB: c_int = 0x2092;
const GLX_CONTEXT_FLAGS_ARB: c_int = 0x2094;
const GLX_CONTEXT_PROFILE_MASK_ARB: c_int = 0x9126;
const GLX_CONTEXT_RELEASE_BEHAVIOR_ARB: c_int = 0x2097;
const GLX_CONTEXT_RELEASE_BEHAVIOR_NONE_ARB: c_int = 0;
const GLX_CONTEXT_RELEASE_BEHAVIOR_FLUSH_ARB: c_int = 0x2098;
const GLX_CONTEXT_DEBUG_BIT_ARB: c_int = 1;
const GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB: c_int = 2;
const GLX_CONTEXT_CORE_PROFILE_BIT_ARB: c_int = 1;
const GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB: c_int = 2;
const GLX_COLOR_INDEX_TYPE: c_int = 0x8015;

const VENDOR: &CStr = c"softgl";
const VERSION: &CStr = c"1.4 softgl";
/// GLX_EXTENSIONS, generated with the GL list (tools/gen_gl.py).
const EXTENSIONS: &CStr = match CStr::from_bytes_with_nul(super::ext_gen::GLX_EXTENSIONS) {
    Ok(s) => s,
    Err(_) => panic!("GLX_EXTENSIONS is one NUL-terminated string"),
};

fn guard<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

/// Xlib is loaded and `dpy` is not null.
pub(crate) fn ok(dpy: *mut Display) -> bool {
    !dpy.is_null() && xlib().is_some()
}

/// Read a None-terminated list of (attribute, value) pairs.
unsafe fn pairs(list: *const c_int) -> Vec<(c_int, c_int)> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    let mut i = 0;
    loop {
        // SAFETY: the list is terminated by None (0), each attribute followed by its value
        // (the GLX contract); we read up to the terminator.
        let a = unsafe { *list.add(i) };
        if a == 0 || v.len() > 4096 {
            return v;
        }
        // SAFETY: as above.
        v.push((a, unsafe { *list.add(i + 1) }));
        i += 2;
    }
}

// ---- Versions and strings ----

#[no_mangle]
pub unsafe extern "C" fn glXQueryExtension(dpy: *mut Display, error_base: *mut c_int, event_base: *mut c_int) -> Bool {
    guard(FALSE, || {
        if !ok(dpy) {
            return FALSE;
        }
        let x = xlib().expect("checked");
        let (mut op, mut ev, mut er) = (0, 0, 0);
        // SAFETY: a live Display and out-pointers to locals.
        if unsafe { (x.query_extension)(dpy, c"GLX".as_ptr(), &mut op, &mut ev, &mut er) } == 0 {
            (ev, er) = (0, 0);
        }
        // SAFETY: each out-pointer is written only when non-null.
        unsafe {
            if !error_base.is_null() {
                *error_base = er;
            }
            if !event_base.is_null() {
                *event_base = ev;
            }
        }
        TRUE
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryVersion(dpy: *mut Display, major: *mut c_int, minor: *mut c_int) -> Bool {
    guard(FALSE, || {
        if !ok(dpy) {
            return FALSE;
        }
        // SAFETY: each out-pointer is written only when non-null.
        unsafe {
            if !major.is_null() {
                *major = 1;
            }
            if !minor.is_null() {
                *minor = 4;
            }
        }
        TRUE
    })
}

fn string(name: c_int) -> *const c_char {
    match name {
        GLX_VENDOR => VENDOR.as_ptr(),
        GLX_VERSION => VERSION.as_ptr(),
        GLX_EXTENSIONS => EXTENSIONS.as_ptr(),
        _ => std::ptr::null(),
    }
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXQueryExtensionsString(dpy: *mut Display, _screen: c_int) -> *const c_char {
    if ok(dpy) {
        EXTENSIONS.as_ptr()
    } else {
        std::ptr::null()
    }
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXQueryServerString(dpy: *mut Display, _screen: c_int, name: c_int) -> *const c_char {
    if ok(dpy) {
        string(name)
    } else {
        std::ptr::null()
    }
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXGetClientString(_dpy: *mut Display, name: c_int) -> *const c_char {
    string(name)
}

// ---- Visuals and FBConfigs ----

#[no_mangle]
pub unsafe extern "C" fn glXChooseVisual(dpy: *mut Display, screen: c_int, attribs: *mut c_int) -> *mut XVisualInfo {
    guard(std::ptr::null_mut(), || {
        if !ok(dpy) {
            return std::ptr::null_mut();
        }
        let mut req = Request::new();
        req.set(config::GLX_DOUBLEBUFFER, 0);
        let mut rgba = false;
        if !attribs.is_null() {
            let mut i = 0;
            loop {
                // SAFETY: a None-terminated list; booleans stand alone, others take a value.
                let a = unsafe { *attribs.add(i) };
                i += 1;
                match a {
                    0 => break,
                    config::GLX_USE_GL => {}
                    config::GLX_RGBA => rgba = true,
                    config::GLX_DOUBLEBUFFER => {
                        req.set(a, 1);
                    }
                    config::GLX_STEREO => {
                        req.set(a, 1);
                    }
                    _ => {
                        // SAFETY: as above.
                        let v = unsafe { *attribs.add(i) };
                        i += 1;
                        // The buffer size is for color-index visuals only.
                        if a != config::GLX_BUFFER_SIZE && !req.set(a, v) {
                            return std::ptr::null_mut();
                        }
                    }
                }
                if i > 8192 {
                    return std::ptr::null_mut();
                }
            }
        }
        if !rgba {
            return std::ptr::null_mut(); // no color-index visuals
        }
        match req.choose(&config::screen_configs(dpy, screen)).first() {
            Some(c) => g::visual_info(dpy, c),
            None => std::ptr::null_mut(),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard(GLX_BAD_VISUAL, || {
        if !ok(dpy) {
            return GLX_NO_EXTENSION;
        }
        if vis.is_null() || value.is_null() {
            return GLX_BAD_VISUAL;
        }
        // SAFETY: a non-null XVisualInfo.
        let screen = unsafe { (*vis).screen };
        let x = xlib().expect("checked");
        // SAFETY: a live Display.
        if screen < 0 || screen >= unsafe { (x.screen_count)(dpy) } {
            return GLX_BAD_SCREEN;
        }
        let Some(c) = g::visual_config(dpy, vis) else {
            if attrib == config::GLX_USE_GL {
                // SAFETY: non-null (checked).
                unsafe { *value = 0 };
                return SUCCESS;
            }
            return GLX_BAD_VISUAL;
        };
        match config::attrib(c, attrib) {
            Some(v) => {
                // SAFETY: non-null (checked).
                unsafe { *value = v };
                SUCCESS
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

/// A malloc'd array of configs (the caller frees it with XFree).
fn config_array(v: &[&'static FbConfig], n: *mut c_int) -> *mut GLXFBConfig {
    if !n.is_null() {
        // SAFETY: non-null out-pointer.
        unsafe { *n = v.len() as c_int };
    }
    if v.is_empty() {
        return std::ptr::null_mut();
    }
    // SAFETY: malloc of v.len() pointers, filled in full; XFree is free().
    unsafe {
        let p = libc::malloc(std::mem::size_of::<GLXFBConfig>() * v.len()) as *mut GLXFBConfig;
        if p.is_null() {
            if !n.is_null() {
                *n = 0;
            }
            return p;
        }
        for (i, c) in v.iter().enumerate() {
            *p.add(i) = *c as *const FbConfig;
        }
        p
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigs(dpy: *mut Display, screen: c_int, n: *mut c_int) -> *mut GLXFBConfig {
    guard(std::ptr::null_mut(), || {
        if !ok(dpy) {
            return config_array(&[], n);
        }
        config_array(&config::listed_configs(dpy, screen), n)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribs: *const c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    guard(std::ptr::null_mut(), || {
        if !ok(dpy) {
            return config_array(&[], n);
        }
        let mut req = Request::new();
        // SAFETY: a None-terminated attribute list (or null).
        for (a, v) in unsafe { pairs(attribs) } {
            if !req.set(a, v) {
                return config_array(&[], n); // BadValue
            }
        }
        config_array(&req.choose(&config::screen_configs(dpy, screen)), n)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard(GLX_BAD_ATTRIBUTE, || {
        if !ok(dpy) {
            return GLX_NO_EXTENSION;
        }
        let Some(c) = config::validate(cfg) else { return GLX_BAD_ATTRIBUTE };
        match (config::attrib(c, attrib), value.is_null()) {
            (Some(v), false) => {
                // SAFETY: non-null (checked).
                unsafe { *value = v };
                SUCCESS
            }
            _ => GLX_BAD_ATTRIBUTE,
        }
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXGetVisualFromFBConfig(dpy: *mut Display, cfg: GLXFBConfig) -> *mut XVisualInfo {
    guard(std::ptr::null_mut(), || match (ok(dpy), config::validate(cfg)) {
        (true, Some(c)) => g::visual_info(dpy, c),
        _ => std::ptr::null_mut(),
    })
}

// ---- Contexts ----

#[no_mangle]
pub unsafe extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    guard(std::ptr::null_mut(), || {
        if !ok(dpy) {
            return std::ptr::null_mut();
        }
        let r = match g::visual_config(dpy, vis) {
            Some(c) => g::create_context(c, share, config::GLX_RGBA_TYPE),
            None => Err(Failure::core(BAD_VALUE, 0)),
        };
        report(dpy, r, op::CREATE_CONTEXT, std::ptr::null_mut())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    render_type: c_int,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    guard(std::ptr::null_mut(), || {
        if !ok(dpy) {
            return std::ptr::null_mut();
        }
        let r = match config::validate(cfg) {
            None => Err(Failure::glx(GLX_BAD_FBCONFIG, 0)),
            // No color-index configs: that type is as unsupported as an unknown one.
            Some(_) if render_type != config::GLX_RGBA_TYPE => Err(Failure::core(BAD_VALUE, 0)),
            Some(c) => g::create_context(c, share, render_type),
        };
        report(dpy, r, op::CREATE_NEW_CONTEXT, std::ptr::null_mut())
    })
}

/// The context glXCreateContextAttribsARB asks for, checked in the order of the
/// GLX_ARB_create_context(_profile) error list: BadValue for an unknown attribute, flag bit
/// or render type; GLXBadProfileARB for a profile mask that is not exactly one of core and
/// compatibility (below 3.2 a valid mask is ignored); BadMatch for a version, flags and
/// render type that name no OpenGL (1.0-1.5, 2.0-2.1, 3.0-3.3 and 4.0-4.6 exist;
/// forward-compatible contexts from 3.0, color index below 3.0); GLXBadContext for a bad
/// share context; GLXBadFBConfig for an OpenGL that exists but this implementation does not
/// provide (anything past 1.5); BadMatch for color index, which no config supports.
fn attribs_context(cfg: GLXFBConfig, share: GLXContext, attribs: &[(c_int, c_int)]) -> Result<GLXContext, Failure> {
    let Some(c) = config::validate(cfg) else { return Err(Failure::glx(GLX_BAD_FBCONFIG, 0)) };
    let (mut major, mut minor, mut flags, mut profile, mut render_type) = (1, 0, 0, None, config::GLX_RGBA_TYPE);
    let mut release_flush = true;
    for &(a, v) in attribs {
        match a {
            // GLX_ARB_context_flush_control: BadValue for a value that is neither.
            GLX_CONTEXT_RELEASE_BEHAVIOR_ARB => match v {
                GLX_CONTEXT_RELEASE_BEHAVIOR_NONE_ARB => release_flush = false,
                GLX_CONTEXT_RELEASE_BEHAVIOR_FLUSH_ARB => release_flush = true,
                _ => return Err(Failure::core(BAD_VALUE, 0)),
            },
            GLX_CONTEXT_MAJOR_VERSION_ARB => major = v,
            GLX_CONTEXT_MINOR_VERSION_ARB => minor = v,
            GLX_CONTEXT_FLAGS_ARB => flags = v,
            GLX_CONTEXT_PROFILE_MASK_ARB => profile = Some(v),
            config::GLX_RENDER_TYPE => render_type = v,
            _ => return Err(Failure::core(BAD_VALUE, 0)),
        }
    }
    if flags & !(GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB) != 0 {
        return Err(Failure::core(BAD_VALUE, 0));
    }
    if profile.is_some_and(|p| p != GLX_CONTEXT_CORE_PROFILE_BIT_ARB && p != GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB)
    {
        return Err(Failure::glx(GLX_BAD_PROFILE_ARB, 0));
    }
    if render_type != config::GLX_RGBA_TYPE && render_type != GLX_COLOR_INDEX_TYPE {
        return Err(Failure::core(BAD_VALUE, 0));
    }
    let defined = match major {
        1 => (0..=5).contains(&minor),
        2 => (0..=1).contains(&minor),
        3 => (0..=3).contains(&minor),
        4 => (0..=6).contains(&minor),
        _ => false,
    };
    let forward = flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB != 0;
    if !defined || (forward && major < 3) || (render_type == GLX_COLOR_INDEX_TYPE && major >= 3) {
        return Err(Failure::core(BAD_MATCH, 0));
    }
    if !share.is_null() && !g::is_live(share) {
        return Err(Failure::glx(GLX_BAD_CONTEXT, 0));
    }
    if major > 1 {
        return Err(Failure::glx(GLX_BAD_FBCONFIG, 0));
    }
    if render_type != config::GLX_RGBA_TYPE {
        return Err(Failure::core(BAD_MATCH, 0));
    }
    let ctx = g::create_context(c, share, render_type)?;
    g::set_release_flush(ctx, release_flush);
    Ok(ctx)
}

/// GLX_ARB_create_context(_profile): OpenGL 1.0 to 1.5, compatibility profile (a profile
/// mask names no profile below 3.2); the debug flag is accepted (it changes nothing).
#[no_mangle]
pub unsafe extern "C" fn glXCreateContextAttribsARB(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    share: GLXContext,
    _direct: Bool,
    attribs: *const c_int,
) -> GLXContext {
    guard(std::ptr::null_mut(), || {
        if !ok(dpy) {
            return std::ptr::null_mut();
        }
        // SAFETY: a None-terminated attribute list (or null).
        let list = unsafe { pairs(attribs) };
        report(dpy, attribs_context(cfg, share, &list), op::CREATE_CONTEXT_ATTRIBS_ARB, std::ptr::null_mut())
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
    guard((), || {
        if ok(dpy) {
            report(dpy, g::destroy_context(ctx), op::DESTROY_CONTEXT, ())
        }
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXMakeCurrent(dpy: *mut Display, drawable: Xid, ctx: GLXContext) -> Bool {
    guard(FALSE, || report(dpy, g::make_current(dpy, drawable, drawable, ctx).map(|_| TRUE), op::MAKE_CURRENT, FALSE))
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXMakeContextCurrent(dpy: *mut Display, draw: Xid, read: Xid, ctx: GLXContext) -> Bool {
    guard(FALSE, || report(dpy, g::make_current(dpy, draw, read, ctx).map(|_| TRUE), op::MAKE_CONTEXT_CURRENT, FALSE))
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXCopyContext(dpy: *mut Display, src: GLXContext, dst: GLXContext, mask: c_ulong) {
    guard((), || {
        if ok(dpy) {
            report(dpy, g::copy_context(src, dst, mask as u32), op::COPY_CONTEXT, ())
        }
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXIsDirect(dpy: *mut Display, ctx: GLXContext) -> Bool {
    guard(FALSE, || {
        if !ok(dpy) {
            return FALSE;
        }
        let r = if g::is_live(ctx) { Ok(TRUE) } else { Err(Failure::glx(GLX_BAD_CONTEXT, 0)) };
        report(dpy, r, op::IS_DIRECT, FALSE)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryContext(
    dpy: *mut Display,
    ctx: GLXContext,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard(RET_BAD_CONTEXT, || {
        if !ok(dpy) {
            return GLX_NO_EXTENSION;
        }
        if !g::is_live(ctx) {
            error::send(dpy, Failure::glx(GLX_BAD_CONTEXT, 0), op::QUERY_CONTEXT);
            return RET_BAD_CONTEXT;
        }
        // SAFETY: live (checked).
        let c = unsafe { &*ctx };
        let v = match attrib {
            config::GLX_FBCONFIG_ID => c.config.id,
            config::GLX_RENDER_TYPE => c.render_type,
            config::GLX_SCREEN => c.config.screen,
            _ => return GLX_BAD_ATTRIBUTE,
        };
        if !value.is_null() {
            // SAFETY: non-null (checked).
            unsafe { *value = v };
        }
        SUCCESS
    })
}

#[no_mangle]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    guard(std::ptr::null_mut(), || g::current().ctx)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDrawable() -> Xid {
    guard(0, || g::current().draw)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawable() -> Xid {
    guard(0, || g::current().read)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    guard(std::ptr::null_mut(), g::current_display)
}

// ---- Drawing ----

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXSwapBuffers(dpy: *mut Display, drawable: Xid) {
    guard((), || report(dpy, g::swap_buffers(dpy, drawable), op::SWAP_BUFFERS, ()))
}

#[no_mangle]
pub extern "C" fn glXWaitGL() {
    guard((), || {
        super::with_ctx(|c| c.finish());
        g::after_flush();
    })
}

#[no_mangle]
pub extern "C" fn glXWaitX() {
    guard((), || {
        let dpy = g::current_display();
        if let (false, Some(x)) = (dpy.is_null(), xlib()) {
            // SAFETY: the Display of the current binding, still open while in use.
            unsafe { (x.sync)(dpy, 0) };
        }
    })
}

// ---- GLX 1.3 drawables ----

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXCreateWindow(dpy: *mut Display, cfg: GLXFBConfig, win: Xid, _attribs: *const c_int) -> Xid {
    guard(0, || {
        if !ok(dpy) {
            return 0;
        }
        let r = match config::validate(cfg) {
            Some(c) => g::create_drawable(dpy, c, win, Kind::Window),
            None => Err(Failure::glx(GLX_BAD_FBCONFIG, 0)),
        };
        report(dpy, r, op::CREATE_WINDOW, 0)
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXDestroyWindow(dpy: *mut Display, win: Xid) {
    guard((), || {
        if ok(dpy) {
            report(dpy, g::destroy_drawable(dpy, win, Kind::Window), op::DESTROY_WINDOW, ())
        }
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXCreatePixmap(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    pixmap: Xid,
    _attribs: *const c_int,
) -> Xid {
    guard(0, || {
        if !ok(dpy) {
            return 0;
        }
        let r = match config::validate(cfg) {
            Some(c) => g::create_drawable(dpy, c, pixmap, Kind::Pixmap),
            None => Err(Failure::glx(GLX_BAD_FBCONFIG, 0)),
        };
        report(dpy, r, op::CREATE_PIXMAP, 0)
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: Xid) {
    guard((), || {
        if ok(dpy) {
            report(dpy, g::destroy_drawable(dpy, pixmap, Kind::Pixmap), op::DESTROY_PIXMAP, ())
        }
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXCreateGLXPixmap(dpy: *mut Display, vis: *mut XVisualInfo, pixmap: Xid) -> Xid {
    guard(0, || {
        if !ok(dpy) {
            return 0;
        }
        let r = match g::visual_config(dpy, vis) {
            Some(c) => g::create_drawable(dpy, c, pixmap, Kind::Pixmap),
            None => Err(Failure::core(BAD_VALUE, 0)),
        };
        report(dpy, r, op::CREATE_GLX_PIXMAP, 0)
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: Xid) {
    guard((), || {
        if ok(dpy) {
            report(dpy, g::destroy_drawable(dpy, pixmap, Kind::Pixmap), op::DESTROY_GLX_PIXMAP, ())
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXCreatePbuffer(dpy: *mut Display, cfg: GLXFBConfig, attribs: *const c_int) -> Xid {
    guard(0, || {
        if !ok(dpy) {
            return 0;
        }
        let Some(c) = config::validate(cfg) else {
            return report(dpy, Err(Failure::glx(GLX_BAD_FBCONFIG, 0)), op::CREATE_PBUFFER, 0);
        };
        let (mut w, mut h, mut preserved, mut largest) = (0, 0, true, false);
        // SAFETY: a None-terminated attribute list (or null).
        for (a, v) in unsafe { pairs(attribs) } {
            // GLX 1.4 (3.3.5) lists no error for other attributes; they are ignored, as Mesa
            // does.
            match a {
                GLX_PBUFFER_WIDTH => w = v,
                GLX_PBUFFER_HEIGHT => h = v,
                GLX_PRESERVED_CONTENTS => preserved = v != 0,
                GLX_LARGEST_PBUFFER => largest = v != 0,
                _ => {}
            }
        }
        report(dpy, g::create_pbuffer(dpy, c, w, h, preserved, largest), op::CREATE_PBUFFER, 0)
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: Xid) {
    guard((), || {
        if ok(dpy) {
            report(dpy, g::destroy_drawable(dpy, pbuf, Kind::Pbuffer), op::DESTROY_PBUFFER, ())
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryDrawable(dpy: *mut Display, draw: Xid, attrib: c_int, value: *mut c_uint) {
    guard((), || {
        if !ok(dpy) {
            return;
        }
        let got = if draw == 0 {
            None
        } else {
            g::with_surface(dpy, draw, |s| match attrib {
                GLX_WIDTH => s.width as c_uint,
                GLX_HEIGHT => s.height as c_uint,
                GLX_PRESERVED_CONTENTS => s.preserved as c_uint,
                GLX_LARGEST_PBUFFER => s.largest as c_uint,
                config::GLX_FBCONFIG_ID => s.config.id as c_uint,
                GLX_EVENT_MASK => s.event_mask as c_uint,
                // An attribute GLX 1.4 does not list reads as 0, as in Mesa.
                _ => 0,
            })
            // A window used without glXCreateWindow: its size.
            .or_else(|| {
                g::drawable_size(dpy, draw).map(|(w, h)| match attrib {
                    GLX_WIDTH => w as c_uint,
                    GLX_HEIGHT => h as c_uint,
                    _ => 0,
                })
            })
        };
        match got {
            None => error::send(dpy, Failure::glx(GLX_BAD_DRAWABLE, draw), op::GET_DRAWABLE_ATTRIBUTES),
            Some(v) if !value.is_null() => {
                // SAFETY: non-null (checked).
                unsafe { *value = v };
            }
            Some(_) => {}
        }
    })
}

/// # Safety
/// `dpy` must be a live Xlib display (and the other handles ones it made).
#[no_mangle]
pub unsafe extern "C" fn glXSelectEvent(dpy: *mut Display, draw: Xid, mask: c_ulong) {
    guard((), || {
        if ok(dpy) && g::with_surface(dpy, draw, |s| s.event_mask = mask).is_none() {
            error::send(dpy, Failure::glx(GLX_BAD_DRAWABLE, draw), op::CHANGE_DRAWABLE_ATTRIBUTES);
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetSelectedEvent(dpy: *mut Display, draw: Xid, mask: *mut c_ulong) {
    guard((), || {
        if !ok(dpy) {
            return;
        }
        match g::with_surface(dpy, draw, |s| s.event_mask) {
            None => error::send(dpy, Failure::glx(GLX_BAD_DRAWABLE, draw), op::GET_DRAWABLE_ATTRIBUTES),
            Some(m) if !mask.is_null() => {
                // SAFETY: non-null (checked).
                unsafe { *mask = m };
            }
            Some(_) => {}
        }
    })
}

// ---- Entry points ----

/// glXGetProcAddress: any exported gl*/glX* function of this library, extension aliases
/// included (NULL otherwise).
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(name: *const u8) -> GLXextFuncPtr {
    guard(None, || {
        if name.is_null() {
            return None;
        }
        // SAFETY: a NUL-terminated string from the caller.
        let n = unsafe { CStr::from_ptr(name.cast()) }.to_bytes();
        if !n.starts_with(b"gl") {
            return None;
        }
        let p = super::ext::proc_address(n)?;
        // SAFETY: the address of one of our extern "C" functions; the caller casts it to the
        // function's real type before calling.
        Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(p) })
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(name: *const u8) -> GLXextFuncPtr {
    // SAFETY: same contract.
    unsafe { glXGetProcAddress(name) }
}

/// glXUseXFont: display lists of the font's glyphs as glBitmaps (see `glx::xfont`). Needs a
/// current context; does nothing without one or for a bad font.
#[no_mangle]
pub extern "C" fn glXUseXFont(font: Xid, first: c_int, count: c_int, list_base: c_int) {
    guard((), || {
        let dpy = g::current_display();
        if dpy.is_null() || !ok(dpy) {
            return;
        }
        // SAFETY: the Display of the current binding, checked live above.
        unsafe { crate::glx::xfont::use_x_font(dpy, font, first, count, list_base as u32) };
    })
}

// ---- GLX_MESA_query_renderer ----

/// Write the values of renderer attribute `attribute` to `value`; False (nothing written)
/// for an unknown attribute.
unsafe fn renderer_integer(attribute: c_int, value: *mut c_uint) -> Bool {
    match g::renderer::integer(attribute) {
        Some(v) if !value.is_null() => {
            // SAFETY: the caller provides room for the attribute's values (1 to 3; the
            // extension's contract).
            unsafe { std::ptr::copy_nonoverlapping(v.as_ptr(), value, v.len()) };
            TRUE
        }
        _ => FALSE,
    }
}

/// Whether renderer `renderer` of `screen` exists: renderer 0 of each screen.
fn renderer_exists(dpy: *mut Display, screen: c_int, renderer: c_int) -> bool {
    // SAFETY: ok() checked that Xlib is loaded and dpy is not null; XScreenCount reads it.
    ok(dpy) && renderer == 0 && screen >= 0 && screen < unsafe { (xlib().expect("checked").screen_count)(dpy) }
}

/// # Safety
/// `dpy` must be a live Xlib display; `value` must have room for the attribute's values.
#[no_mangle]
pub unsafe extern "C" fn glXQueryRendererIntegerMESA(
    dpy: *mut Display,
    screen: c_int,
    renderer: c_int,
    attribute: c_int,
    value: *mut c_uint,
) -> Bool {
    guard(FALSE, || {
        if !renderer_exists(dpy, screen, renderer) {
            return FALSE;
        }
        // SAFETY: forwarded caller contract.
        unsafe { renderer_integer(attribute, value) }
    })
}

/// # Safety
/// `value` must have room for the attribute's values.
#[no_mangle]
pub unsafe extern "C" fn glXQueryCurrentRendererIntegerMESA(attribute: c_int, value: *mut c_uint) -> Bool {
    guard(FALSE, || {
        if g::current().ctx.is_null() {
            return FALSE;
        }
        // SAFETY: forwarded caller contract.
        unsafe { renderer_integer(attribute, value) }
    })
}

/// # Safety
/// `dpy` must be a live Xlib display.
#[no_mangle]
pub unsafe extern "C" fn glXQueryRendererStringMESA(
    dpy: *mut Display,
    screen: c_int,
    renderer: c_int,
    attribute: c_int,
) -> *const c_char {
    guard(std::ptr::null(), || {
        if !renderer_exists(dpy, screen, renderer) {
            return std::ptr::null();
        }
        g::renderer::string(attribute).map_or(std::ptr::null(), CStr::as_ptr)
    })
}

#[no_mangle]
pub extern "C" fn glXQueryCurrentRendererStringMESA(attribute: c_int) -> *const c_char {
    guard(std::ptr::null(), || {
        if g::current().ctx.is_null() {
            return std::ptr::null();
        }
        g::renderer::string(attribute).map_or(std::ptr::null(), CStr::as_ptr)
    })
}
