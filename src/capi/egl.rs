//! The EGL 1.5 entry points (EGL/egl.h) and those of the client extensions softgl lists
//! (EGL_EXT_platform_base, EGL_EXT_device_base). Each reads its C arguments and calls into
//! `crate::egl`, which records the error for eglGetError. Every call runs under
//! `catch_unwind`; a panic answers as a failed call with EGL_BAD_ALLOC.

use crate::egl::enums::*;
use crate::egl::{self as e, Res};
use crate::glx::config::FbConfig;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type EGLBoolean = u32;
pub type EGLint = i32;
pub type EGLenum = u32;
pub type EGLAttrib = isize;
pub type EGLDisplay = *mut c_void;
pub type EGLConfig = *const FbConfig;
pub type EGLSurface = *mut c_void;
pub type EGLContext = *mut c_void;
pub type EGLSync = *mut c_void;
pub type EGLImage = *mut c_void;
pub type EGLDeviceEXT = *mut c_void;
pub type EGLTime = u64;
pub type EglProc = Option<unsafe extern "C" fn()>;

const TRUE: EGLBoolean = 1;
const FALSE: EGLBoolean = 0;
const NULL: *mut c_void = std::ptr::null_mut();

/// Run `f` (an EGL call's body), record its outcome for eglGetError, return its value or
/// `failed`; a panic is a failed call with EGL_BAD_ALLOC.
fn call<T: Copy>(failed: T, f: impl FnOnce() -> Res<T>) -> T {
    let r = catch_unwind(AssertUnwindSafe(f)).unwrap_or(Err(EGL_BAD_ALLOC));
    e::finish(r, failed)
}

fn boolean(f: impl FnOnce() -> Res<()>) -> EGLBoolean {
    call(FALSE, || f().map(|_| TRUE))
}

/// Read an EGL_NONE-terminated list of (attribute, value) pairs of EGLint or EGLAttrib.
/// Reading stops at the first attribute name `known` does not accept, before its value:
/// a list such as `{0xffff0000, EGL_NONE}` (a bad name without a value, as piglit's
/// egl-create-context-invalid-attribute-gl passes) is not read past its end. That name is
/// returned last, with value 0, for the caller to reject (EGL_BAD_ATTRIBUTE).
///
/// # Safety
/// `list` is null or an EGL_NONE-terminated attribute list whose known names have values.
unsafe fn pairs<T: Copy>(list: *const T, widen: impl Fn(T) -> isize, known: Known) -> Vec<(isize, isize)> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    let mut i = 0;
    loop {
        // SAFETY: terminated by EGL_NONE, each known attribute followed by its value (EGL's
        // contract); read up to the terminator or the first unknown name (bounded, against a
        // list with no terminator).
        let a = widen(unsafe { *list.add(i) });
        if a == EGL_NONE as isize || v.len() > 4096 {
            return v;
        }
        if !known(a as c_int) {
            v.push((a, 0));
            return v;
        }
        // SAFETY: as above.
        v.push((a, widen(unsafe { *list.add(i + 1) })));
        i += 2;
    }
}

/// Which attribute names a function's list may hold (see [`pairs`]).
type Known = fn(c_int) -> bool;

/// eglGetPlatformDisplay's attributes.
fn display_attribute(a: c_int) -> bool {
    a == EGL_PLATFORM_X11_SCREEN_KHR
}

/// eglChooseConfig's: table 3.4's.
fn config_attribute(a: c_int) -> bool {
    crate::egl::config::is_attribute(a)
}

/// The attributes every surface takes (EGL 1.5 3.5).
fn common_surface_attribute(a: c_int) -> bool {
    matches!(a, EGL_GL_COLORSPACE | EGL_VG_COLORSPACE | EGL_VG_ALPHA_FORMAT)
}

fn window_attribute(a: c_int) -> bool {
    a == EGL_RENDER_BUFFER || common_surface_attribute(a)
}

fn pbuffer_attribute(a: c_int) -> bool {
    matches!(
        a,
        EGL_WIDTH | EGL_HEIGHT | EGL_LARGEST_PBUFFER | EGL_TEXTURE_FORMAT | EGL_TEXTURE_TARGET | EGL_MIPMAP_TEXTURE
    ) || common_surface_attribute(a)
}

fn pixmap_attribute(a: c_int) -> bool {
    common_surface_attribute(a)
}

/// eglCreateContext's (EGL 1.5 3.7.1 and EGL_KHR_create_context; EGL_CONTEXT_CLIENT_VERSION
/// is EGL_CONTEXT_MAJOR_VERSION's value).
fn context_attribute(a: c_int) -> bool {
    matches!(
        a,
        EGL_CONTEXT_MAJOR_VERSION
            | EGL_CONTEXT_MINOR_VERSION
            | EGL_CONTEXT_FLAGS_KHR
            | EGL_CONTEXT_OPENGL_PROFILE_MASK
            | EGL_CONTEXT_OPENGL_DEBUG
            | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE
            | EGL_CONTEXT_OPENGL_ROBUST_ACCESS
            | EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY
    )
}

/// eglCreateSync's: a fence sync takes none.
fn sync_attribute(_: c_int) -> bool {
    false
}

/// An EGLint list.
///
/// # Safety
/// As [`pairs`].
unsafe fn int_pairs(list: *const EGLint, known: Known) -> Vec<(c_int, c_int)> {
    // SAFETY: the caller's contract.
    unsafe { pairs(list, |x| x as isize, known) }.into_iter().map(|(a, v)| (a as c_int, v as c_int)).collect()
}

/// An EGLAttrib list.
///
/// # Safety
/// As [`pairs`].
unsafe fn attrib_pairs(list: *const EGLAttrib, known: Known) -> Vec<(isize, isize)> {
    // SAFETY: the caller's contract.
    unsafe { pairs(list, |x| x, known) }
}

/// An EGLAttrib list whose values are EGLint-sized (surface attributes).
///
/// # Safety
/// As [`pairs`].
unsafe fn attrib_pairs_int(list: *const EGLAttrib, known: Known) -> Vec<(c_int, c_int)> {
    // SAFETY: the caller's contract.
    unsafe { attrib_pairs(list, known) }.into_iter().map(|(a, v)| (a as c_int, v as c_int)).collect()
}

/// # Safety
/// `p` is null or points to a writable T.
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: the caller's contract.
        unsafe { p.write(v) };
    }
}

// ---- Errors, displays, strings ----

#[no_mangle]
pub extern "C" fn eglGetError() -> EGLint {
    catch_unwind(e::get_error).unwrap_or(EGL_BAD_ALLOC)
}

/// # Safety
/// `native` is EGL_DEFAULT_DISPLAY or an Xlib `Display *` (it is only compared here, and
/// used as the X connection once the display is initialized).
#[no_mangle]
pub unsafe extern "C" fn eglGetDisplay(native: *mut c_void) -> EGLDisplay {
    call(NULL, || Ok(e::get_display(native as usize) as EGLDisplay))
}

/// # Safety
/// `attribs` is null or an EGL_NONE-terminated EGLAttrib list.
#[no_mangle]
pub unsafe extern "C" fn eglGetPlatformDisplay(
    platform: EGLenum,
    native: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLDisplay {
    // SAFETY: the caller's list.
    let list = unsafe { attrib_pairs(attribs, display_attribute) };
    call(NULL, || Ok(e::get_platform_display(platform as c_int, native as usize, &list)? as EGLDisplay))
}

/// # Safety
/// `attribs` is null or an EGL_NONE-terminated EGLint list.
#[no_mangle]
pub unsafe extern "C" fn eglGetPlatformDisplayEXT(
    platform: EGLenum,
    native: *mut c_void,
    attribs: *const EGLint,
) -> EGLDisplay {
    // SAFETY: the caller's list.
    let list: Vec<(isize, isize)> = unsafe { pairs(attribs, |x| x as isize, display_attribute) };
    call(NULL, || Ok(e::get_platform_display(platform as c_int, native as usize, &list)? as EGLDisplay))
}

/// # Safety
/// `major` and `minor` are null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglInitialize(dpy: EGLDisplay, major: *mut EGLint, minor: *mut EGLint) -> EGLBoolean {
    boolean(|| {
        let (a, b) = e::initialize(dpy as usize)?;
        // SAFETY: the caller's out-pointers.
        unsafe {
            put(major, a);
            put(minor, b);
        }
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn eglTerminate(dpy: EGLDisplay) -> EGLBoolean {
    boolean(|| e::terminate(dpy as usize))
}

#[no_mangle]
pub extern "C" fn eglQueryString(dpy: EGLDisplay, name: EGLint) -> *const c_char {
    call(std::ptr::null(), || Ok(e::query_string(dpy as usize, name)?.as_ptr()))
}

// ---- Devices (EGL_EXT_device_enumeration, EGL_EXT_device_query) ----

/// # Safety
/// `devices` is null or has room for `max` handles; `num` is writable.
#[no_mangle]
pub unsafe extern "C" fn eglQueryDevicesEXT(max: EGLint, devices: *mut EGLDeviceEXT, num: *mut EGLint) -> EGLBoolean {
    boolean(|| {
        if num.is_null() || (!devices.is_null() && max <= 0) {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: the caller's buffers (room for `max` >= 1 handles when non-null).
        unsafe {
            if !devices.is_null() {
                *devices = e::device() as EGLDeviceEXT;
            }
            *num = 1;
        }
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn eglQueryDeviceStringEXT(dev: EGLDeviceEXT, name: EGLint) -> *const c_char {
    call(std::ptr::null(), || {
        if dev as usize != e::device() {
            return Err(EGL_BAD_DEVICE_EXT);
        }
        match name {
            // EGL_MESA_device_software: this device is a software renderer (no DRM node).
            EGL_EXTENSIONS => Ok(c"EGL_MESA_device_software".as_ptr()),
            _ => Err(EGL_BAD_PARAMETER),
        }
    })
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglQueryDeviceAttribEXT(
    dev: EGLDeviceEXT,
    _attr: EGLint,
    _value: *mut EGLAttrib,
) -> EGLBoolean {
    boolean(|| {
        if dev as usize != e::device() {
            return Err(EGL_BAD_DEVICE_EXT);
        }
        // The device has no attribute (no DRM device file, EGL_EXT_device_drm).
        Err(EGL_BAD_ATTRIBUTE)
    })
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglQueryDisplayAttribEXT(dpy: EGLDisplay, attr: EGLint, value: *mut EGLAttrib) -> EGLBoolean {
    boolean(|| {
        let v = e::query_display_attrib(dpy as usize, attr)?;
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: the caller's out-pointer.
        unsafe { *value = v };
        Ok(())
    })
}

// ---- Configs ----

/// Copy `list` into the caller's config array (or only count it when `out` is null).
///
/// # Safety
/// `out` is null or has room for `size` configs; `num` is null or writable.
unsafe fn give_configs(list: &[&'static FbConfig], out: *mut EGLConfig, size: EGLint, num: *mut EGLint) -> Res<()> {
    if num.is_null() {
        return Err(EGL_BAD_PARAMETER);
    }
    let n = if out.is_null() { list.len() } else { list.len().min(size.max(0) as usize) };
    if !out.is_null() {
        for (i, c) in list.iter().take(n).enumerate() {
            // SAFETY: i < size, the room the caller gave.
            unsafe { *out.add(i) = *c as *const FbConfig };
        }
    }
    // SAFETY: checked non-null.
    unsafe { *num = n as EGLint };
    Ok(())
}

/// # Safety
/// `configs` is null or has room for `size` configs; `num` is writable.
#[no_mangle]
pub unsafe extern "C" fn eglGetConfigs(
    dpy: EGLDisplay,
    configs: *mut EGLConfig,
    size: EGLint,
    num: *mut EGLint,
) -> EGLBoolean {
    // SAFETY: the caller's buffers.
    boolean(|| unsafe { give_configs(&e::configs(dpy as usize)?, configs, size, num) })
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated; `configs` null or room for `size`; `num`
/// writable.
#[no_mangle]
pub unsafe extern "C" fn eglChooseConfig(
    dpy: EGLDisplay,
    attribs: *const EGLint,
    configs: *mut EGLConfig,
    size: EGLint,
    num: *mut EGLint,
) -> EGLBoolean {
    // SAFETY: the caller's list.
    let list = unsafe { int_pairs(attribs, config_attribute) };
    // SAFETY: the caller's buffers.
    boolean(|| unsafe { give_configs(&e::choose_config(dpy as usize, &list)?, configs, size, num) })
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglGetConfigAttrib(
    dpy: EGLDisplay,
    config: EGLConfig,
    attr: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    boolean(|| {
        let v = e::config_attrib(dpy as usize, config, attr)?;
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: the caller's out-pointer.
        unsafe { *value = v };
        Ok(())
    })
}

// ---- Surfaces ----

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreateWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    win: std::ffi::c_ulong,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: the caller's list.
    let list = unsafe { int_pairs(attribs, window_attribute) };
    call(NULL, || Ok(e::create_window_surface(dpy as usize, config, win, &list)? as EGLSurface))
}

/// For X11 `native` points to the Window (EGL_KHR_platform_x11).
///
/// # Safety
/// `native` is null or points to an X Window id; `attribs` null or EGL_NONE-terminated.
unsafe fn platform_window(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    list: &[(c_int, c_int)],
) -> EGLSurface {
    // SAFETY: the caller's pointer to a Window.
    let win = unsafe { native_xid(native) };
    call(NULL, || Ok(e::create_window_surface(dpy as usize, config, win, list)? as EGLSurface))
}

/// The XID a platform form's `native` points to (EGL_KHR_platform_x11: a pointer to the
/// Window or Pixmap), 0 for null.
///
/// # Safety
/// `native` is null or points to an XID.
unsafe fn native_xid(native: *mut c_void) -> std::ffi::c_ulong {
    if native.is_null() {
        0
    } else {
        // SAFETY: the caller's pointer to an XID.
        unsafe { *(native as *const std::ffi::c_ulong) }
    }
}

/// # Safety
/// `native` is null or points to an X Window id; `attribs` null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePlatformWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLSurface {
    // SAFETY: the caller's list and window pointer.
    unsafe { platform_window(dpy, config, native, &attrib_pairs_int(attribs, window_attribute)) }
}

/// # Safety
/// `native` is null or points to an X Window id; `attribs` null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePlatformWindowSurfaceEXT(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: the caller's list and window pointer.
    unsafe { platform_window(dpy, config, native, &int_pairs(attribs, window_attribute)) }
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePbufferSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: the caller's list.
    let list = unsafe { int_pairs(attribs, pbuffer_attribute) };
    call(NULL, || Ok(e::create_pbuffer_surface(dpy as usize, config, &list)? as EGLSurface))
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    pixmap: std::ffi::c_ulong,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: the caller's list.
    let list = unsafe { int_pairs(attribs, pixmap_attribute) };
    call(NULL, || Ok(e::create_pixmap_surface(dpy as usize, config, pixmap, &list)? as EGLSurface))
}

/// The platform forms: `native` points to an X Pixmap id (EGL_EXT_platform_x11).
unsafe fn platform_pixmap(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    list: &[(c_int, c_int)],
) -> EGLSurface {
    // SAFETY: the caller's pointer to a Pixmap.
    let pixmap = unsafe { native_xid(native) };
    call(NULL, || Ok(e::create_pixmap_surface(dpy as usize, config, pixmap, list)? as EGLSurface))
}

/// # Safety
/// `native` is null or points to an X Pixmap id; `attribs` null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePlatformPixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLSurface {
    // SAFETY: the caller's list and pixmap pointer.
    unsafe { platform_pixmap(dpy, config, native, &attrib_pairs_int(attribs, pixmap_attribute)) }
}

/// # Safety
/// `native` is null or points to an X Pixmap id; `attribs` null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePlatformPixmapSurfaceEXT(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    attribs: *const EGLint,
) -> EGLSurface {
    // SAFETY: the caller's list and pixmap pointer.
    unsafe { platform_pixmap(dpy, config, native, &int_pairs(attribs, pixmap_attribute)) }
}

/// # Safety
/// The pointer arguments are not read (a native display is only compared; no pixmap,
/// client buffer or image source exists here); any value is accepted.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePbufferFromClientBuffer(
    dpy: EGLDisplay,
    _buftype: EGLenum,
    _buffer: *mut c_void,
    config: EGLConfig,
    _attribs: *const EGLint,
) -> EGLSurface {
    call(NULL, || Ok(e::pbuffer_from_client_buffer(dpy as usize, config)? as EGLSurface))
}

#[no_mangle]
pub extern "C" fn eglDestroySurface(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    boolean(|| e::destroy_surface(dpy as usize, surface as usize))
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglQuerySurface(
    dpy: EGLDisplay,
    surface: EGLSurface,
    attr: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    boolean(|| {
        let v = e::query_surface(dpy as usize, surface as usize, attr)?;
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        if let Some(v) = v {
            // SAFETY: the caller's out-pointer.
            unsafe { *value = v };
        }
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn eglSurfaceAttrib(dpy: EGLDisplay, surface: EGLSurface, attr: EGLint, value: EGLint) -> EGLBoolean {
    boolean(|| e::surface_attrib(dpy as usize, surface as usize, attr, value))
}

#[no_mangle]
pub extern "C" fn eglBindTexImage(dpy: EGLDisplay, surface: EGLSurface, buffer: EGLint) -> EGLBoolean {
    boolean(|| e::tex_image(dpy as usize, surface as usize, buffer))
}

#[no_mangle]
pub extern "C" fn eglReleaseTexImage(dpy: EGLDisplay, surface: EGLSurface, buffer: EGLint) -> EGLBoolean {
    boolean(|| e::tex_image(dpy as usize, surface as usize, buffer))
}

#[no_mangle]
pub extern "C" fn eglCopyBuffers(dpy: EGLDisplay, surface: EGLSurface, target: std::ffi::c_ulong) -> EGLBoolean {
    boolean(|| e::copy_buffers(dpy as usize, surface as usize, target))
}

// ---- Contexts ----

#[no_mangle]
pub extern "C" fn eglBindAPI(api: EGLenum) -> EGLBoolean {
    boolean(|| e::bind_api(api as c_int))
}

#[no_mangle]
pub extern "C" fn eglQueryAPI() -> EGLenum {
    call(EGL_NONE as EGLenum, || Ok(e::query_api() as EGLenum))
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreateContext(
    dpy: EGLDisplay,
    config: EGLConfig,
    share: EGLContext,
    attribs: *const EGLint,
) -> EGLContext {
    // SAFETY: the caller's list.
    let list = unsafe { int_pairs(attribs, context_attribute) };
    call(NULL, || Ok(e::create_context(dpy as usize, config, share as usize, &list)? as EGLContext))
}

#[no_mangle]
pub extern "C" fn eglDestroyContext(dpy: EGLDisplay, ctx: EGLContext) -> EGLBoolean {
    boolean(|| e::destroy_context(dpy as usize, ctx as usize))
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglQueryContext(
    dpy: EGLDisplay,
    ctx: EGLContext,
    attr: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    boolean(|| {
        let v = e::query_context(dpy as usize, ctx as usize, attr)?;
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: the caller's out-pointer.
        unsafe { *value = v };
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn eglMakeCurrent(dpy: EGLDisplay, draw: EGLSurface, read: EGLSurface, ctx: EGLContext) -> EGLBoolean {
    boolean(|| e::make_current(dpy as usize, draw as usize, read as usize, ctx as usize))
}

#[no_mangle]
pub extern "C" fn eglGetCurrentContext() -> EGLContext {
    call(NULL, || Ok(e::current().0 as EGLContext))
}

#[no_mangle]
pub extern "C" fn eglGetCurrentSurface(which: EGLint) -> EGLSurface {
    call(NULL, || match which {
        EGL_DRAW => Ok(e::current().1 as EGLSurface),
        EGL_READ => Ok(e::current().2 as EGLSurface),
        _ => Err(EGL_BAD_PARAMETER),
    })
}

#[no_mangle]
pub extern "C" fn eglGetCurrentDisplay() -> EGLDisplay {
    call(NULL, || Ok(e::current_display() as EGLDisplay))
}

#[no_mangle]
pub extern "C" fn eglSwapBuffers(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    boolean(|| e::swap_buffers(dpy as usize, surface as usize))
}

#[no_mangle]
pub extern "C" fn eglSwapInterval(dpy: EGLDisplay, interval: EGLint) -> EGLBoolean {
    boolean(|| e::swap_interval(dpy as usize, interval))
}

#[no_mangle]
pub extern "C" fn eglWaitClient() -> EGLBoolean {
    boolean(e::wait_client)
}

#[no_mangle]
pub extern "C" fn eglWaitGL() -> EGLBoolean {
    boolean(e::wait_client)
}

#[no_mangle]
pub extern "C" fn eglWaitNative(engine: EGLint) -> EGLBoolean {
    boolean(|| e::wait_native(engine))
}

#[no_mangle]
pub extern "C" fn eglReleaseThread() -> EGLBoolean {
    boolean(e::release_thread)
}

// ---- Syncs and images (EGL 1.5 core) ----

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreateSync(dpy: EGLDisplay, ty: EGLenum, attribs: *const EGLAttrib) -> EGLSync {
    // SAFETY: the caller's list.
    let list = unsafe { attrib_pairs(attribs, sync_attribute) };
    call(NULL, || Ok(e::create_sync(dpy as usize, ty as c_int, &list)? as EGLSync))
}

#[no_mangle]
pub extern "C" fn eglDestroySync(dpy: EGLDisplay, sync: EGLSync) -> EGLBoolean {
    boolean(|| e::destroy_sync(dpy as usize, sync as usize))
}

#[no_mangle]
pub extern "C" fn eglClientWaitSync(dpy: EGLDisplay, sync: EGLSync, _flags: EGLint, _timeout: EGLTime) -> EGLint {
    call(FALSE as EGLint, || e::client_wait_sync(dpy as usize, sync as usize))
}

#[no_mangle]
pub extern "C" fn eglWaitSync(dpy: EGLDisplay, sync: EGLSync, flags: EGLint) -> EGLBoolean {
    boolean(|| e::wait_sync(dpy as usize, sync as usize, flags))
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglGetSyncAttrib(
    dpy: EGLDisplay,
    sync: EGLSync,
    attr: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    boolean(|| {
        let v = e::sync_attrib(dpy as usize, sync as usize, attr)?;
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: the caller's out-pointer.
        unsafe { *value = v };
        Ok(())
    })
}

/// # Safety
/// The pointer arguments are not read (a native display is only compared; no pixmap,
/// client buffer or image source exists here); any value is accepted.
#[no_mangle]
pub unsafe extern "C" fn eglCreateImage(
    dpy: EGLDisplay,
    _ctx: EGLContext,
    _target: EGLenum,
    _buffer: *mut c_void,
    _attribs: *const EGLAttrib,
) -> EGLImage {
    call(NULL, || Ok(e::create_image(dpy as usize)? as EGLImage))
}

#[no_mangle]
pub extern "C" fn eglDestroyImage(dpy: EGLDisplay, _image: EGLImage) -> EGLBoolean {
    // No image can exist, so no handle is one.
    boolean(|| e::create_image(dpy as usize).map(|_| ()))
}

// ---- Entry points ----

macro_rules! egl_procs {
    ($($name:ident),* $(,)?) => {
        /// Every egl* function of this library, sorted by name.
        static EGL_PROCS: Procs = Procs(&[$((stringify!($name), $name as *const ())),*]);
    };
}

struct Procs(&'static [(&'static str, *const ())]);
// SAFETY: function addresses only, never written.
unsafe impl std::marker::Sync for Procs {}

egl_procs!(
    eglBindAPI,
    eglBindTexImage,
    eglChooseConfig,
    eglClientWaitSync,
    eglCopyBuffers,
    eglCreateContext,
    eglCreateImage,
    eglCreatePbufferFromClientBuffer,
    eglCreatePbufferSurface,
    eglCreatePixmapSurface,
    eglCreatePlatformPixmapSurface,
    eglCreatePlatformPixmapSurfaceEXT,
    eglCreatePlatformWindowSurface,
    eglCreatePlatformWindowSurfaceEXT,
    eglCreateSync,
    eglCreateWindowSurface,
    eglDestroyContext,
    eglDestroyImage,
    eglDestroySurface,
    eglDestroySync,
    eglGetConfigAttrib,
    eglGetConfigs,
    eglGetCurrentContext,
    eglGetCurrentDisplay,
    eglGetCurrentSurface,
    eglGetDisplay,
    eglGetError,
    eglGetPlatformDisplay,
    eglGetPlatformDisplayEXT,
    eglGetProcAddress,
    eglGetSyncAttrib,
    eglInitialize,
    eglMakeCurrent,
    eglQueryAPI,
    eglQueryContext,
    eglQueryDeviceAttribEXT,
    eglQueryDeviceStringEXT,
    eglQueryDevicesEXT,
    eglQueryDisplayAttribEXT,
    eglQueryString,
    eglQuerySurface,
    eglReleaseTexImage,
    eglReleaseThread,
    eglSurfaceAttrib,
    eglSwapBuffers,
    eglSwapInterval,
    eglTerminate,
    eglWaitClient,
    eglWaitGL,
    eglWaitNative,
    eglWaitSync,
);

/// eglGetProcAddress: every egl* function above and every gl* entry point of softgl
/// (extension aliases included; EGL_KHR_get_all_proc_addresses), NULL otherwise.
///
/// # Safety
/// `name` is null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglGetProcAddress(name: *const c_char) -> EglProc {
    let r = catch_unwind(|| {
        if name.is_null() {
            return None;
        }
        // SAFETY: a NUL-terminated string from the caller.
        let n = unsafe { CStr::from_ptr(name) }.to_bytes();
        let p = if n.starts_with(b"egl") {
            EGL_PROCS.0.iter().find(|(k, _)| k.as_bytes() == n).map(|e| e.1)?
        } else if n.starts_with(b"gl") && !n.starts_with(b"glX") {
            // A desktop-only command comes guarded: GL_INVALID_OPERATION when called in an
            // OpenGL ES context, as Mesa (every other name is the function itself).
            let guards = &super::gles1_gen::ES_GUARDS;
            match guards.binary_search_by(|(k, _)| k.as_bytes().cmp(n)) {
                Ok(i) => guards[i].1 .0,
                Err(_) => super::ext::proc_address(n)?,
            }
        } else {
            return None;
        };
        // SAFETY: the address of one of our extern "C" functions; the caller casts it to
        // the function's real type before calling.
        Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(p) })
    });
    r.unwrap_or(None)
}

#[cfg(test)]
mod tests {
    #[test]
    fn proc_table_is_sorted_and_complete() {
        let names: Vec<&str> = super::EGL_PROCS.0.iter().map(|p| p.0).collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(names, sorted);
        assert_eq!(names.len(), 51);
    }
}
