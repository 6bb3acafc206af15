//! softgl as a libglvnd EGL vendor library (libglvnd's `libeglabi`, EGL vendor ABI 0.1):
//! `__egl_Main` hands libglvnd's `libEGL.so.1` the callbacks it needs, and libglvnd then
//! calls softgl's own egl* functions (found with `getProcAddress`) for every display softgl
//! made, and softgl's gl* functions through libGLdispatch while a softgl context is current.
//! The same `libsoftgl.so` is the vendor: `target/release/dropin/libEGL_softgl.so.0` names
//! it and `target/release/dropin/glvnd/egl_vendor.d/50_softgl.json` points at that name, so
//! `__EGL_VENDOR_LIBRARY_FILENAMES=.../50_softgl.json prog` selects softgl with Mesa
//! installed. The one display extension function, eglQueryDisplayAttribEXT, gets a
//! dispatch stub (`getDispatchAddress`) that finds the display's vendor through libglvnd.

use super::egl::{self as c, EGLAttrib, EGLBoolean, EGLDisplay, EGLint};
use crate::egl::enums::*;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::atomic::{AtomicI32, AtomicPtr, Ordering};

type Fn0 = Option<unsafe extern "C" fn()>;

/// `__EGLapiExports` (libeglabi.h): the functions libglvnd's libEGL gives its vendors.
#[repr(C)]
pub struct Exports {
    thread_init: Option<unsafe extern "C" fn()>,
    get_current_api: Option<unsafe extern "C" fn() -> u32>,
    get_current_vendor: Option<unsafe extern "C" fn() -> *mut c_void>,
    get_current_context: Option<unsafe extern "C" fn() -> *mut c_void>,
    get_current_display: Option<unsafe extern "C" fn() -> *mut c_void>,
    get_current_surface: Option<unsafe extern "C" fn(EGLint) -> *mut c_void>,
    fetch_dispatch_entry: Option<unsafe extern "C" fn(*mut c_void, c_int) -> Fn0>,
    set_egl_error: Option<unsafe extern "C" fn(EGLint)>,
    set_last_vendor: Option<unsafe extern "C" fn(*mut c_void) -> EGLBoolean>,
    get_vendor_from_display: Option<unsafe extern "C" fn(EGLDisplay) -> *mut c_void>,
    get_vendor_from_device: Option<unsafe extern "C" fn(*mut c_void) -> *mut c_void>,
}

/// `__EGLapiImports` (libeglabi.h): what the vendor fills in.
#[repr(C)]
pub struct Imports {
    get_platform_display: Option<unsafe extern "C" fn(u32, *mut c_void, *const EGLAttrib) -> EGLDisplay>,
    get_supports_api: Option<unsafe extern "C" fn(u32) -> EGLBoolean>,
    get_vendor_string: Option<unsafe extern "C" fn(c_int) -> *const c_char>,
    get_proc_address: Option<unsafe extern "C" fn(*const c_char) -> *mut c_void>,
    get_dispatch_address: Option<unsafe extern "C" fn(*const c_char) -> *mut c_void>,
    set_dispatch_index: Option<unsafe extern "C" fn(*const c_char, c_int)>,
    is_patch_supported: Option<unsafe extern "C" fn(c_int, c_int) -> u8>,
    initiate_patch: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void) -> u8>,
    release_patch: Option<unsafe extern "C" fn()>,
    patch_thread_attach: Option<unsafe extern "C" fn()>,
    find_native_display_platform: Option<unsafe extern "C" fn(*mut c_void) -> u32>,
}

/// libglvnd's exports, kept for the dispatch stub (valid while the vendor is loaded).
static EXPORTS: AtomicPtr<Exports> = AtomicPtr::new(std::ptr::null_mut());
/// The dynamic dispatch index libglvnd gave eglQueryDisplayAttribEXT (-1 until then).
static QUERY_DISPLAY_ATTRIB_INDEX: AtomicI32 = AtomicI32::new(-1);

/// `__EGL_VENDOR_STRING_PLATFORM_EXTENSIONS`.
const VENDOR_STRING_PLATFORM_EXTENSIONS: c_int = 0;

/// EGL vendor ABI major version 0 (the only one libglvnd has defined).
///
/// # Safety
/// Called by libglvnd with its exports table (alive while the vendor is loaded) and an
/// imports table to fill.
#[no_mangle]
pub unsafe extern "C" fn __egl_Main(
    version: u32,
    exports: *const Exports,
    _vendor: *mut c_void,
    imports: *mut Imports,
) -> EGLBoolean {
    std::panic::catch_unwind(|| {
        if version >> 16 != 0 || exports.is_null() || imports.is_null() {
            return 0;
        }
        EXPORTS.store(exports as *mut Exports, Ordering::Release);
        // SAFETY: libglvnd's imports table, ours to fill (all fields are function
        // pointers; the optional ones stay None).
        unsafe {
            let i = &mut *imports;
            i.get_platform_display = Some(get_platform_display);
            i.get_supports_api = Some(get_supports_api);
            i.get_vendor_string = Some(get_vendor_string);
            i.get_proc_address = Some(get_proc_address);
            i.get_dispatch_address = Some(get_dispatch_address);
            i.set_dispatch_index = Some(set_dispatch_index);
        }
        1
    })
    .unwrap_or(0)
}

/// eglGetPlatformDisplay, and eglGetDisplay(EGL_DEFAULT_DISPLAY) as platform EGL_NONE.
unsafe extern "C" fn get_platform_display(platform: u32, native: *mut c_void, attribs: *const EGLAttrib) -> EGLDisplay {
    if platform as c_int == EGL_NONE {
        // SAFETY: libglvnd passes the application's native display through.
        return unsafe { c::eglGetDisplay(native) };
    }
    // SAFETY: libglvnd passes the application's attribute list through.
    unsafe { c::eglGetPlatformDisplay(platform, native, attribs) }
}

unsafe extern "C" fn get_supports_api(api: u32) -> EGLBoolean {
    (api as c_int == EGL_OPENGL_API || api as c_int == EGL_OPENGL_ES_API) as EGLBoolean
}

unsafe extern "C" fn get_vendor_string(name: c_int) -> *const c_char {
    if name == VENDOR_STRING_PLATFORM_EXTENSIONS {
        c"EGL_KHR_platform_x11 EGL_EXT_platform_x11 EGL_MESA_platform_surfaceless EGL_EXT_platform_device".as_ptr()
    } else {
        std::ptr::null()
    }
}

/// Every egl* and gl* function of softgl (libglvnd builds the GL dispatch table with it).
unsafe extern "C" fn get_proc_address(name: *const c_char) -> *mut c_void {
    // SAFETY: a NUL-terminated name from libglvnd.
    unsafe { c::eglGetProcAddress(name) }.map_or(std::ptr::null_mut(), |f| f as *mut c_void)
}

unsafe extern "C" fn get_dispatch_address(name: *const c_char) -> *mut c_void {
    if name.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: a NUL-terminated name from libglvnd.
    if unsafe { CStr::from_ptr(name) }.to_bytes() == b"eglQueryDisplayAttribEXT" {
        dispatch_query_display_attrib as *mut c_void
    } else {
        std::ptr::null_mut()
    }
}

unsafe extern "C" fn set_dispatch_index(name: *const c_char, index: c_int) {
    // SAFETY: as above.
    if !name.is_null() && unsafe { CStr::from_ptr(name) }.to_bytes() == b"eglQueryDisplayAttribEXT" {
        QUERY_DISPLAY_ATTRIB_INDEX.store(index, Ordering::Release);
    }
}

/// The vendor-neutral eglQueryDisplayAttribEXT: the display's vendor's function, as
/// libeglabi.h describes a dispatch stub (threadInit, look the vendor up, setLastVendor,
/// fetch the entry, call it).
unsafe extern "C" fn dispatch_query_display_attrib(dpy: EGLDisplay, attr: EGLint, value: *mut EGLAttrib) -> EGLBoolean {
    let e = EXPORTS.load(Ordering::Acquire);
    if e.is_null() {
        return 0;
    }
    // SAFETY: libglvnd's exports table, alive while this vendor is loaded; its functions
    // are called as libeglabi.h declares them.
    unsafe {
        let e = &*e;
        if let Some(f) = e.thread_init {
            f();
        }
        let vendor = e.get_vendor_from_display.map_or(std::ptr::null_mut(), |f| f(dpy));
        let index = QUERY_DISPLAY_ATTRIB_INDEX.load(Ordering::Acquire);
        let entry =
            if vendor.is_null() || index < 0 { None } else { e.fetch_dispatch_entry.and_then(|f| f(vendor, index)) };
        let Some(entry) = entry else {
            if let Some(f) = e.set_egl_error {
                f(EGL_BAD_DISPLAY);
            }
            return 0;
        };
        if let Some(f) = e.set_last_vendor {
            f(vendor);
        }
        let f: unsafe extern "C" fn(EGLDisplay, EGLint, *mut EGLAttrib) -> EGLBoolean = std::mem::transmute(entry);
        f(dpy, attr, value)
    }
}
