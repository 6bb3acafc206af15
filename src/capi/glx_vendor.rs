//! softgl as a libglvnd GLX vendor library (libglvnd's `libglxabi.h`, GLX vendor ABI 1.0):
//! `__glx_Main` hands libglvnd's `libGLX.so.0` the callbacks it needs; libglvnd then calls
//! softgl's own glX* functions (found with `getProcAddress`) for every screen it gives to
//! softgl, records which vendor owns each context, FBConfig and drawable those functions
//! return, and reaches softgl's gl* functions through libGLdispatch while a softgl context is
//! current. The same `libsoftgl.so` is the vendor: `target/release/dropin/glvnd/
//! libGLX_softgl.so.0` names it, so `LD_LIBRARY_PATH=.../dropin/glvnd
//! __GLX_VENDOR_LIBRARY_NAME=softgl prog` selects softgl for an unmodified binary with Mesa
//! installed (libglvnd builds the file name from the vendor name and loads it through the
//! loader's search path). GLX_MESA_query_renderer's four functions are the GLX extension
//! functions libglvnd does not dispatch itself: each gets a dispatch stub
//! (`getDispatchAddress`) that finds the screen's or the current context's vendor through
//! libglvnd and calls that vendor's function.

use super::glx as c;
use crate::glx::xlib::{Display, Xid};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr};
use std::sync::atomic::{AtomicI32, AtomicPtr, Ordering};

type Bool = c_int;
type Fn0 = Option<unsafe extern "C" fn()>;
type Vendor = *mut c_void;

/// `__GLXapiExports` (libglxabi.h): the functions libglvnd's libGLX gives its vendors.
#[repr(C)]
pub struct Exports {
    get_dyn_dispatch: Option<unsafe extern "C" fn(*mut Display, c_int) -> Vendor>,
    get_current_dyn_dispatch: Option<unsafe extern "C" fn() -> Vendor>,
    fetch_dispatch_entry: Option<unsafe extern "C" fn(Vendor, c_int) -> Fn0>,
    get_current_context: Option<unsafe extern "C" fn() -> *mut c_void>,
    add_vendor_context_mapping: Option<unsafe extern "C" fn(*mut Display, *mut c_void, Vendor) -> c_int>,
    remove_vendor_context_mapping: Option<unsafe extern "C" fn(*mut Display, *mut c_void)>,
    vendor_from_context: Option<unsafe extern "C" fn(*mut c_void) -> Vendor>,
    add_vendor_fbconfig_mapping: Option<unsafe extern "C" fn(*mut Display, *mut c_void, Vendor) -> c_int>,
    remove_vendor_fbconfig_mapping: Option<unsafe extern "C" fn(*mut Display, *mut c_void)>,
    vendor_from_fbconfig: Option<unsafe extern "C" fn(*mut Display, *mut c_void) -> Vendor>,
    add_vendor_drawable_mapping: Option<unsafe extern "C" fn(*mut Display, Xid, Vendor) -> c_int>,
    remove_vendor_drawable_mapping: Option<unsafe extern "C" fn(*mut Display, Xid)>,
    vendor_from_drawable: Option<unsafe extern "C" fn(*mut Display, Xid) -> Vendor>,
}

/// `__GLXapiImports` (libglxabi.h): what the vendor fills in (the patch callbacks and
/// notifyError are optional and stay None: softgl's entry points are not patchable stubs,
/// and the X errors libglvnd itself raises need no vendor filter).
#[repr(C)]
pub struct Imports {
    is_screen_supported: Option<unsafe extern "C" fn(*mut Display, c_int) -> Bool>,
    get_proc_address: Option<unsafe extern "C" fn(*const u8) -> *mut c_void>,
    get_dispatch_address: Option<unsafe extern "C" fn(*const u8) -> *mut c_void>,
    set_dispatch_index: Option<unsafe extern "C" fn(*const u8, c_int)>,
    notify_error: Option<unsafe extern "C" fn(*mut Display, u8, Xid, u8, Bool) -> Bool>,
    is_patch_supported: Option<unsafe extern "C" fn(c_int, c_int) -> u8>,
    initiate_patch: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void) -> u8>,
    release_patch: Option<unsafe extern "C" fn()>,
    patch_thread_attach: Option<unsafe extern "C" fn()>,
}

/// libglvnd's exports, kept for the dispatch stubs (valid while the vendor is loaded).
static EXPORTS: AtomicPtr<Exports> = AtomicPtr::new(std::ptr::null_mut());

/// The functions that get a dispatch stub, with the dynamic dispatch index libglvnd gave
/// each (-1 until then).
const DISPATCHED: [&[u8]; 4] = [
    b"glXQueryCurrentRendererIntegerMESA",
    b"glXQueryCurrentRendererStringMESA",
    b"glXQueryRendererIntegerMESA",
    b"glXQueryRendererStringMESA",
];
static INDEX: [AtomicI32; 4] = [AtomicI32::new(-1), AtomicI32::new(-1), AtomicI32::new(-1), AtomicI32::new(-1)];

/// GLX vendor ABI major version 1 (libglvnd 1.x); any minor version of it.
///
/// # Safety
/// Called by libglvnd with its exports table (alive while the vendor is loaded) and an
/// imports table to fill.
#[no_mangle]
pub unsafe extern "C" fn __glx_Main(
    version: u32,
    exports: *const Exports,
    _vendor: *mut c_void,
    imports: *mut Imports,
) -> Bool {
    std::panic::catch_unwind(|| {
        if version >> 16 != 1 || exports.is_null() || imports.is_null() {
            return 0;
        }
        EXPORTS.store(exports as *mut Exports, Ordering::Release);
        // SAFETY: libglvnd's imports table, ours to fill (all fields are function
        // pointers; the optional ones stay as libglvnd left them, zeroed).
        unsafe {
            let i = &mut *imports;
            i.is_screen_supported = Some(is_screen_supported);
            i.get_proc_address = Some(get_proc_address);
            i.get_dispatch_address = Some(get_dispatch_address);
            i.set_dispatch_index = Some(set_dispatch_index);
        }
        1
    })
    .unwrap_or(0)
}

/// Every screen whose visuals softgl can draw to: one with at least one GLX config.
unsafe extern "C" fn is_screen_supported(dpy: *mut Display, screen: c_int) -> Bool {
    std::panic::catch_unwind(|| (c::ok(dpy) && !crate::glx::config::listed_configs(dpy, screen).is_empty()) as Bool)
        .unwrap_or(0)
}

/// Every glX* and gl* function of softgl (libglvnd looks up the GLX 1.4 functions with it
/// when it loads the vendor, and builds the GL dispatch table with it).
unsafe extern "C" fn get_proc_address(name: *const u8) -> *mut c_void {
    if name.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: a NUL-terminated name from libglvnd.
    let n = unsafe { CStr::from_ptr(name.cast()) }.to_bytes();
    if !n.starts_with(b"gl") {
        return std::ptr::null_mut();
    }
    super::ext::proc_address(n).map_or(std::ptr::null_mut(), |p| p as *mut c_void)
}

unsafe extern "C" fn get_dispatch_address(name: *const u8) -> *mut c_void {
    if name.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: a NUL-terminated name from libglvnd.
    let n = unsafe { CStr::from_ptr(name.cast()) }.to_bytes();
    let stubs: [*mut c_void; 4] = [
        dispatch_current_integer as *mut c_void,
        dispatch_current_string as *mut c_void,
        dispatch_integer as *mut c_void,
        dispatch_string as *mut c_void,
    ];
    DISPATCHED.iter().position(|d| *d == n).map_or(std::ptr::null_mut(), |i| stubs[i])
}

unsafe extern "C" fn set_dispatch_index(name: *const u8, index: c_int) {
    if name.is_null() {
        return;
    }
    // SAFETY: a NUL-terminated name from libglvnd.
    let n = unsafe { CStr::from_ptr(name.cast()) }.to_bytes();
    if let Some(i) = DISPATCHED.iter().position(|d| *d == n) {
        INDEX[i].store(index, Ordering::Release);
    }
}

/// The entry of function `which` (a `DISPATCHED` index) of the vendor `find` picks, through
/// libglvnd's exports: None when no vendor owns the screen or context, or it lacks the
/// function.
fn entry(which: usize, find: impl FnOnce(&Exports) -> Vendor) -> Fn0 {
    let e = EXPORTS.load(Ordering::Acquire);
    let index = INDEX[which].load(Ordering::Acquire);
    if e.is_null() || index < 0 {
        return None;
    }
    // SAFETY: libglvnd's exports table, alive while this vendor is loaded.
    let e = unsafe { &*e };
    let vendor = find(e);
    if vendor.is_null() {
        return None;
    }
    // SAFETY: a vendor handle libglvnd gave and the index it assigned to this name.
    e.fetch_dispatch_entry.and_then(|f| unsafe { f(vendor, index) })
}

fn screen_vendor(dpy: *mut Display, screen: c_int) -> impl FnOnce(&Exports) -> Vendor {
    move |e| {
        // SAFETY: libglvnd's function with the application's display and screen.
        e.get_dyn_dispatch.map_or(std::ptr::null_mut(), |f| unsafe { f(dpy, screen) })
    }
}

fn current_vendor(e: &Exports) -> Vendor {
    // SAFETY: libglvnd's function, no arguments.
    e.get_current_dyn_dispatch.map_or(std::ptr::null_mut(), |f| unsafe { f() })
}

type CurrentInteger = unsafe extern "C" fn(c_int, *mut c_uint) -> Bool;
type CurrentString = unsafe extern "C" fn(c_int) -> *const c_char;
type Integer = unsafe extern "C" fn(*mut Display, c_int, c_int, c_int, *mut c_uint) -> Bool;
type StringFn = unsafe extern "C" fn(*mut Display, c_int, c_int, c_int) -> *const c_char;

// The vendor-neutral GLX_MESA_query_renderer functions: the owning vendor's function, or
// False / NULL (the extension's answer for a screen or context it does not know).

unsafe extern "C" fn dispatch_current_integer(attribute: c_int, value: *mut c_uint) -> Bool {
    let Some(f) = entry(0, current_vendor) else { return 0 };
    // SAFETY: the entry libglvnd holds for this name is a function of this type.
    unsafe { std::mem::transmute::<unsafe extern "C" fn(), CurrentInteger>(f)(attribute, value) }
}

unsafe extern "C" fn dispatch_current_string(attribute: c_int) -> *const c_char {
    let Some(f) = entry(1, current_vendor) else { return std::ptr::null() };
    // SAFETY: as above.
    unsafe { std::mem::transmute::<unsafe extern "C" fn(), CurrentString>(f)(attribute) }
}

unsafe extern "C" fn dispatch_integer(
    dpy: *mut Display,
    screen: c_int,
    renderer: c_int,
    attribute: c_int,
    value: *mut c_uint,
) -> Bool {
    let Some(f) = entry(2, screen_vendor(dpy, screen)) else { return 0 };
    // SAFETY: as above.
    unsafe { std::mem::transmute::<unsafe extern "C" fn(), Integer>(f)(dpy, screen, renderer, attribute, value) }
}

unsafe extern "C" fn dispatch_string(
    dpy: *mut Display,
    screen: c_int,
    renderer: c_int,
    attribute: c_int,
) -> *const c_char {
    let Some(f) = entry(3, screen_vendor(dpy, screen)) else { return std::ptr::null() };
    // SAFETY: as above.
    unsafe { std::mem::transmute::<unsafe extern "C" fn(), StringFn>(f)(dpy, screen, renderer, attribute) }
}
