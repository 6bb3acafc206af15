//! The few Xlib functions GLX needs (and libX11's `_XError`, for reporting GLX errors), loaded at run time with dlopen("libX11.so.6"), so that
//! libsoftgl.so has no link-time X dependency: without libX11 every GLX call fails cleanly.
//! `SOFTGL_LIBX11` names another library to load instead (the tests point it at a missing
//! file to check that path). Struct layouts follow X11/Xlib.h and X11/Xutil.h.

use std::ffi::{c_char, c_int, c_long, c_uint, c_ulong, c_void, CString};
use std::sync::OnceLock;

/// Opaque `Display`.
pub type Display = c_void;
pub type Xid = c_ulong;
pub type Gc = *mut c_void;

pub const TRUE_COLOR: c_int = 4;
pub const DIRECT_COLOR: c_int = 5;
pub const VISUAL_ID_MASK: c_long = 0x1;
pub const VISUAL_SCREEN_MASK: c_long = 0x2;
pub const Z_PIXMAP: c_int = 2;
pub const LSB_FIRST: c_int = 0;

/// `XVisualInfo` (Xutil.h).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct XVisualInfo {
    pub visual: *mut c_void,
    pub visualid: c_ulong,
    pub screen: c_int,
    pub depth: c_int,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub colormap_size: c_int,
    pub bits_per_rgb: c_int,
}

/// `XPixmapFormatValues` (Xlib.h).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct XPixmapFormatValues {
    pub depth: c_int,
    pub bits_per_pixel: c_int,
    pub scanline_pad: c_int,
}

/// `XImage` (Xlib.h), filled in by hand and completed by XInitImage; the data stays ours.
#[repr(C)]
pub struct XImage {
    pub width: c_int,
    pub height: c_int,
    pub xoffset: c_int,
    pub format: c_int,
    pub data: *mut c_char,
    pub byte_order: c_int,
    pub bitmap_unit: c_int,
    pub bitmap_bit_order: c_int,
    pub bitmap_pad: c_int,
    pub depth: c_int,
    pub bytes_per_line: c_int,
    pub bits_per_pixel: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub obdata: *mut c_char,
    /// The six function pointers of `struct funcs`, set by XInitImage.
    pub funcs: [*mut c_void; 6],
}

/// `XErrorEvent` (Xlib.h).
#[repr(C)]
pub struct XErrorEvent {
    pub kind: c_int,
    pub display: *mut Display,
    pub resourceid: Xid,
    pub serial: c_ulong,
    pub error_code: u8,
    pub request_code: u8,
    pub minor_code: u8,
}

pub type ErrorHandler = Option<unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int>;

/// `struct _XLockPtrs` (Xlibint.h): the display lock's functions, set by XInitThreads.
#[repr(C)]
pub struct LockPtrs {
    pub lock_display: Option<unsafe extern "C" fn(*mut Display)>,
    pub unlock_display: Option<unsafe extern "C" fn(*mut Display)>,
}

/// The start of libX11's `struct _XDisplay` (Xlibint.h) up to `lock_fns`: fields above the
/// line that header marks as never moving, for binary compatibility. Only `request` and
/// `lock_fns` are read (`error::send`).
#[repr(C)]
pub struct DisplayPrefix {
    ext_data: *mut c_void,
    free_funcs: *mut c_void,
    fd: c_int,
    conn_checker: c_int,
    proto_major_version: c_int,
    proto_minor_version: c_int,
    vendor: *mut c_char,
    resource_base: Xid,
    resource_mask: Xid,
    resource_id: Xid,
    resource_shift: c_int,
    resource_alloc: *mut c_void,
    byte_order: c_int,
    bitmap_unit: c_int,
    bitmap_pad: c_int,
    bitmap_bit_order: c_int,
    nformats: c_int,
    pixmap_format: *mut c_void,
    vnumber: c_int,
    release: c_int,
    head: *mut c_void,
    tail: *mut c_void,
    qlen: c_int,
    last_request_read: c_ulong,
    /// Sequence number of the last request sent.
    pub request: c_ulong,
    last_req: *mut c_char,
    buffer: *mut c_char,
    bufptr: *mut c_char,
    bufmax: *mut c_char,
    max_request_size: c_uint,
    db: *mut c_void,
    synchandler: *mut c_void,
    display_name: *mut c_char,
    default_screen: c_int,
    nscreens: c_int,
    screens: *mut c_void,
    motion_buffer: c_ulong,
    flags: c_ulong,
    min_keycode: c_int,
    max_keycode: c_int,
    keysyms: *mut c_void,
    modifiermap: *mut c_void,
    keysyms_per_keycode: c_int,
    xdefaults: *mut c_char,
    scratch_buffer: *mut c_char,
    scratch_length: c_ulong,
    ext_number: c_int,
    ext_procs: *mut c_void,
    event_vec: [*mut c_void; 128],
    wire_vec: [*mut c_void; 128],
    lock_meaning: Xid,
    lock: *mut c_void,
    async_handlers: *mut c_void,
    bigreq_size: c_ulong,
    /// The lock functions, null until XInitThreads.
    pub lock_fns: *const LockPtrs,
}

/// The resolved functions.
pub struct Xlib {
    pub get_visual_info: unsafe extern "C" fn(*mut Display, c_long, *mut XVisualInfo, *mut c_int) -> *mut XVisualInfo,
    pub free: unsafe extern "C" fn(*mut c_void) -> c_int,
    pub default_screen: unsafe extern "C" fn(*mut Display) -> c_int,
    pub screen_count: unsafe extern "C" fn(*mut Display) -> c_int,
    #[allow(clippy::type_complexity)]
    pub get_geometry: unsafe extern "C" fn(
        *mut Display,
        Xid,
        *mut Xid,
        *mut c_int,
        *mut c_int,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
    ) -> c_int,
    pub create_gc: unsafe extern "C" fn(*mut Display, Xid, c_ulong, *mut c_void) -> Gc,
    pub free_gc: unsafe extern "C" fn(*mut Display, Gc) -> c_int,
    #[allow(clippy::type_complexity)]
    pub put_image:
        unsafe extern "C" fn(*mut Display, Xid, Gc, *mut XImage, c_int, c_int, c_int, c_int, c_uint, c_uint) -> c_int,
    pub init_image: unsafe extern "C" fn(*mut XImage) -> c_int,
    pub sync: unsafe extern "C" fn(*mut Display, c_int) -> c_int,
    pub set_error_handler: unsafe extern "C" fn(ErrorHandler) -> ErrorHandler,
    pub list_pixmap_formats: unsafe extern "C" fn(*mut Display, *mut c_int) -> *mut XPixmapFormatValues,
    pub query_extension: unsafe extern "C" fn(*mut Display, *const c_char, *mut c_int, *mut c_int, *mut c_int) -> c_int,
    #[allow(clippy::type_complexity)]
    pub query_tree: unsafe extern "C" fn(*mut Display, Xid, *mut Xid, *mut Xid, *mut *mut Xid, *mut c_uint) -> c_int,
    /// XOpenDisplay and XCloseDisplay: EGL opens the X connection of an X11 display made
    /// from EGL_DEFAULT_DISPLAY itself.
    pub open_display: Option<unsafe extern "C" fn(*const c_char) -> *mut Display>,
    pub close_display: Option<unsafe extern "C" fn(*mut Display) -> c_int>,
    /// `_XError`: hands an error event from the wire to the error handlers (libX11's own,
    /// exported for extension libraries).
    pub x_error: Option<unsafe extern "C" fn(*mut Display, *mut c_void) -> c_int>,
}

// SAFETY: the struct holds only function pointers into a library that is never unloaded.
unsafe impl Send for Xlib {}
// SAFETY: as above.
unsafe impl Sync for Xlib {}

/// libX11, loaded on first use; None when it cannot be loaded or lacks a function.
pub fn xlib() -> Option<&'static Xlib> {
    static LIB: OnceLock<Option<Xlib>> = OnceLock::new();
    LIB.get_or_init(load).as_ref()
}

/// The loaded libX11 (as an address), or None; loaded once.
fn library() -> Option<usize> {
    static LIB: OnceLock<Option<usize>> = OnceLock::new();
    *LIB.get_or_init(|| {
        let name = std::env::var("SOFTGL_LIBX11").unwrap_or_else(|_| "libX11.so.6".to_string());
        let cname = CString::new(name).ok()?;
        // SAFETY: dlopen with a NUL-terminated name; the handle is kept for the process lifetime.
        let handle = unsafe { libc::dlopen(cname.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        (!handle.is_null()).then_some(handle as usize)
    })
}

/// The address of libX11's symbol `name`, if the library loads and has it.
pub fn sym(name: &str) -> Option<*mut c_void> {
    let handle = library()? as *mut c_void;
    let c = CString::new(name).ok()?;
    // SAFETY: a valid handle and a NUL-terminated symbol name.
    let p = unsafe { libc::dlsym(handle, c.as_ptr()) };
    (!p.is_null()).then_some(p)
}

/// A function pointer of type `T` from a symbol address.
///
/// # Safety
/// `p` is a function whose C prototype `T` spells out.
pub unsafe fn cast<T>(p: *mut c_void) -> T {
    assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<*mut c_void>());
    // SAFETY: the caller says `p` is a function of type `T`; the sizes are equal.
    unsafe { std::mem::transmute_copy::<*mut c_void, T>(&p) }
}

fn load() -> Option<Xlib> {
    macro_rules! f {
        ($name:literal) => {
            // SAFETY: the symbol is the Xlib function of that name, whose C prototype the
            // field type spells out (Xlib.h).
            unsafe { cast(sym($name)?) }
        };
    }
    Some(Xlib {
        get_visual_info: f!("XGetVisualInfo"),
        free: f!("XFree"),
        default_screen: f!("XDefaultScreen"),
        screen_count: f!("XScreenCount"),
        get_geometry: f!("XGetGeometry"),
        create_gc: f!("XCreateGC"),
        free_gc: f!("XFreeGC"),
        put_image: f!("XPutImage"),
        init_image: f!("XInitImage"),
        sync: f!("XSync"),
        set_error_handler: f!("XSetErrorHandler"),
        list_pixmap_formats: f!("XListPixmapFormats"),
        query_extension: f!("XQueryExtension"),
        query_tree: f!("XQueryTree"),
        // SAFETY: XOpenDisplay(const char *) -> Display * and XCloseDisplay(Display *) -> int
        // (Xlib.h).
        open_display: sym("XOpenDisplay").map(|p| unsafe { cast(p) }),
        // SAFETY: as above.
        close_display: sym("XCloseDisplay").map(|p| unsafe { cast(p) }),
        // SAFETY: `_XError(Display *, xError *)` returning int (Xlibint.h).
        x_error: sym("_XError").map(|p| unsafe { cast(p) }),
    })
}

#[cfg(test)]
mod tests {
    /// The offsets of the two fields read, as offsetof() gives them for X11/Xlibint.h
    /// (libX11 1.8, x86-64): `request` 152, `lock_fns` 2408.
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    #[test]
    fn display_prefix_matches_xlibint() {
        assert_eq!(std::mem::offset_of!(super::DisplayPrefix, request), 152);
        assert_eq!(std::mem::offset_of!(super::DisplayPrefix, lock_fns), 2408);
    }
}
