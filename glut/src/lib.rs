//! A headless GLUT: the GLUT 3.7 API (with the freeglut additions Red Book-era programs use)
//! for programs that render offscreen. Each window is an OSMesa context drawing into its own
//! buffer; glutMainLoop runs a deterministic loop on a virtual clock, delivers scripted
//! input and writes frames as PNG (see `headless` for the environment variables). OSMesa
//! and GL are resolved at run time (`gl`), so the same library runs on softgl and on Mesa.
//!
//! No panic unwinds into C: every entry point runs under `catch_unwind`.

#![allow(non_snake_case, clippy::missing_safety_doc)]

mod gl;
mod headless;
mod shapes;
mod state;

use headless::Event;
use state::{with, Callbacks, Menu, Timer, Window, GLUT_DOUBLE, GLUT_INDEX, GLUT_LUMINANCE, GLUT_STEREO};
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

const OSMESA_RGBA: u32 = 0x1908;
const GL_UNSIGNED_BYTE: u32 = 0x1401;

/// Print a GLUT fatal error and end the program, as GLUT does.
pub(crate) fn fatal(msg: &str) -> ! {
    eprintln!("glut (softgl headless): {msg}");
    std::process::exit(1)
}

fn guard<R: Default>(f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| fatal("internal error"))
}

fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: a non-null GLUT string argument is NUL-terminated (API contract).
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

fn need_init(what: &str) {
    if !with(|g| g.initialized) {
        fatal(&format!("{what} called before glutInit"));
    }
}

fn need_window(what: &str) -> i32 {
    let id = with(|g| g.current);
    if with(|g| g.window(id).is_none()) {
        fatal(&format!("{what} called with no current window"));
    }
    id
}

/// Make window `id`'s context current (OSMesaMakeCurrent with its buffer).
fn make_current(id: i32) {
    let api = gl::api();
    let target = with(|g| g.window_mut(id).map(|w| (w.ctx, w.buf.as_mut_ptr() as *mut c_void, w.w, w.h)));
    if let Some((ctx, buf, w, h)) = target {
        // SAFETY: `ctx` is a live context of this window; `buf` holds w*h RGBA8 pixels and
        // stays allocated (it is only replaced by glutReshapeWindow, which rebinds).
        if unsafe { (api.OSMesaMakeCurrent)(ctx, buf, GL_UNSIGNED_BYTE, w, h) } == 0 {
            fatal("OSMesaMakeCurrent failed");
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glutInit(pargc: *mut i32, argv: *mut *mut c_char) {
    guard(|| {
        // Standard X options are accepted; -geometry WxH+X+Y sets the initial window.
        if !pargc.is_null() && !argv.is_null() {
            // SAFETY: argv holds *pargc strings (C main contract).
            let args: Vec<String> =
                (0..unsafe { *pargc }.max(0) as usize).map(|i| cstr(unsafe { *argv.add(i) })).collect();
            if let Some(i) = args.iter().position(|a| a == "-geometry") {
                if let Some(geo) = args.get(i + 1) {
                    let (size, _) = geo.split_once(['+', '-']).unwrap_or((geo, ""));
                    if let Some((w, h)) = size.split_once('x') {
                        if let (Ok(w), Ok(h)) = (w.parse(), h.parse()) {
                            with(|g| g.init_size = (w, h));
                        }
                    }
                }
            }
        }
        with(|g| g.initialized = true);
        // SAFETY: registering an extern "C" fn with no arguments.
        unsafe { libc::atexit(headless::at_exit) };
    })
}

#[no_mangle]
pub extern "C" fn glutInitWindowPosition(x: i32, y: i32) {
    guard(|| with(|g| g.init_pos = (x, y)))
}

#[no_mangle]
pub extern "C" fn glutInitWindowSize(w: i32, h: i32) {
    guard(|| {
        if w > 0 && h > 0 {
            with(|g| g.init_size = (w, h))
        }
    })
}

#[no_mangle]
pub extern "C" fn glutInitDisplayMode(mode: u32) {
    guard(|| with(|g| g.init_mode = mode))
}

/// Display strings: the words GLUT knows map to mode bits (`double`, `depth`, `stencil`,
/// `accum`, `alpha`, `rgba`/`rgb`, `samples`, with optional comparisons).
#[no_mangle]
pub unsafe extern "C" fn glutInitDisplayString(s: *const c_char) {
    guard(|| {
        let s = cstr(s);
        let mut mode = 0;
        for word in s.split_whitespace() {
            let name: String = word.chars().take_while(|c| c.is_ascii_alphabetic()).collect();
            mode |= match name.as_str() {
                "double" => GLUT_DOUBLE,
                "depth" => state::GLUT_DEPTH,
                "stencil" => state::GLUT_STENCIL,
                "accum" | "acca" => state::GLUT_ACCUM,
                "alpha" => 0x0008,
                "samples" => 0x0080,
                "index" => GLUT_INDEX,
                _ => 0,
            };
        }
        with(|g| g.init_mode = mode);
    })
}

fn create_window(title: String) -> i32 {
    need_init("glutCreateWindow");
    let (mode, (w, h), (x, y)) = with(|g| (g.init_mode, g.init_size, g.init_pos));
    if mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE) != 0 {
        fatal("the requested display mode is not available (color index, stereo and luminance are not supported)");
    }
    let api = gl::api();
    let mut win = Window {
        id: 0,
        x: x.max(0),
        y: y.max(0),
        w,
        h,
        mode,
        title,
        ctx: std::ptr::null_mut(),
        buf: vec![0u8; (w as usize) * (h as usize) * 4],
        cb: Callbacks::default(),
        redisplay: true,
        reshape_pending: true,
        shown: false,
        frames: 0,
        written: true,
        menus: [0; 3],
        data: std::ptr::null_mut(),
        cursor: 0,
    };
    // SAFETY: plain call into OSMesa with a valid format and no sharelist.
    win.ctx = unsafe {
        (api.OSMesaCreateContextExt)(
            OSMESA_RGBA,
            win.depth_bits(),
            win.stencil_bits(),
            win.accum_bits(),
            std::ptr::null_mut(),
        )
    };
    if win.ctx.is_null() {
        fatal("OSMesaCreateContextExt failed");
    }
    let id = with(|g| {
        let id = g.windows.len() as i32 + 1;
        win.id = id;
        g.windows.push(Some(win));
        g.current = id;
        id
    });
    make_current(id);
    id
}

#[no_mangle]
pub unsafe extern "C" fn glutCreateWindow(title: *const c_char) -> i32 {
    guard(|| create_window(cstr(title)))
}

/// Subwindows render as separate offscreen windows of their own size (there is no screen to
/// composite them on).
#[no_mangle]
pub extern "C" fn glutCreateSubWindow(_parent: i32, x: i32, y: i32, w: i32, h: i32) -> i32 {
    guard(|| {
        let saved = with(|g| (g.init_pos, g.init_size));
        with(|g| {
            g.init_pos = (x, y);
            g.init_size = (w.max(1), h.max(1));
        });
        let id = create_window(String::new());
        with(|g| {
            g.init_pos = saved.0;
            g.init_size = saved.1;
        });
        id
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyWindow(id: i32) {
    guard(|| {
        let Some(w) = with(|g| {
            let slot = g.windows.get_mut((id as usize).wrapping_sub(1))?;
            slot.take()
        }) else {
            return;
        };
        if let Some(close) = w.cb.close {
            // SAFETY: a callback the program registered.
            unsafe { close() };
        }
        if let Ok(p) = std::env::var("SOFTGL_GLUT_OUTPUT") {
            if !p.is_empty() && !w.written && w.frames > 0 {
                headless::write_png(&w, &headless::frame_path(&p, w.id, w.frames));
            }
        }
        // SAFETY: the window's own context, destroyed once.
        unsafe { (gl::api().OSMesaDestroyContext)(w.ctx) };
        with(|g| {
            if g.current == id {
                g.current = 0;
            }
        });
    })
}

#[no_mangle]
pub extern "C" fn glutSetWindow(id: i32) {
    guard(|| {
        if with(|g| g.window(id).is_some()) {
            with(|g| g.current = id);
            make_current(id);
        }
    })
}

#[no_mangle]
pub extern "C" fn glutGetWindow() -> i32 {
    guard(|| with(|g| if g.window(g.current).is_some() { g.current } else { 0 }))
}

#[no_mangle]
pub unsafe extern "C" fn glutSetWindowTitle(t: *const c_char) {
    guard(|| {
        let t = cstr(t);
        with(|g| {
            if let Some(w) = g.cur() {
                w.title = t
            }
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutSetIconTitle(_t: *const c_char) {}

/// Resize the current window: a new buffer of that size, the reshape callback before the
/// next redraw.
fn reshape_window(id: i32, w: i32, h: i32) {
    let (w, h) = (w.max(1), h.max(1));
    with(|g| {
        if let Some(win) = g.window_mut(id) {
            if win.w != w || win.h != h {
                win.w = w;
                win.h = h;
                win.buf = vec![0u8; (w as usize) * (h as usize) * 4];
                win.reshape_pending = true;
                win.redisplay = true;
            }
        }
    });
    let cur = with(|g| g.current);
    if cur == id {
        make_current(id);
    }
}

#[no_mangle]
pub extern "C" fn glutReshapeWindow(w: i32, h: i32) {
    guard(|| {
        let id = need_window("glutReshapeWindow");
        reshape_window(id, w, h)
    })
}

#[no_mangle]
pub extern "C" fn glutPositionWindow(x: i32, y: i32) {
    guard(|| {
        with(|g| {
            if let Some(w) = g.cur() {
                w.x = x;
                w.y = y;
            }
        })
    })
}

/// Full screen: the window takes the virtual screen's size (GLUT_SCREEN_WIDTH/HEIGHT).
#[no_mangle]
pub extern "C" fn glutFullScreen() {
    guard(|| {
        let id = need_window("glutFullScreen");
        reshape_window(id, SCREEN.0, SCREEN.1)
    })
}

#[no_mangle]
pub extern "C" fn glutFullScreenToggle() {
    glutFullScreen()
}

#[no_mangle]
pub extern "C" fn glutLeaveFullScreen() {}

/// Showing, hiding, iconifying and stacking have no effect on an offscreen window.
#[no_mangle]
pub extern "C" fn glutShowWindow() {}
#[no_mangle]
pub extern "C" fn glutHideWindow() {}
#[no_mangle]
pub extern "C" fn glutIconifyWindow() {}
#[no_mangle]
pub extern "C" fn glutPushWindow() {}
#[no_mangle]
pub extern "C" fn glutPopWindow() {}
#[no_mangle]
pub extern "C" fn glutWarpPointer(x: i32, y: i32) {
    guard(|| with(|g| g.mouse = (x, y)))
}
#[no_mangle]
pub extern "C" fn glutSetCursor(c: i32) {
    guard(|| {
        with(|g| {
            if let Some(w) = g.cur() {
                w.cursor = c
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutPostRedisplay() {
    guard(|| {
        with(|g| {
            if let Some(w) = g.cur() {
                w.redisplay = true
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(id: i32) {
    guard(|| {
        with(|g| {
            if let Some(w) = g.window_mut(id) {
                w.redisplay = true
            }
        })
    })
}

/// glutSwapBuffers: the frame is finished (glFinish makes OSMesa update the buffer).
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    guard(|| {
        let id = need_window("glutSwapBuffers");
        // SAFETY: a GL call with a current context.
        unsafe { (gl::api().glFinish)() };
        headless::frame_done(id);
    })
}

macro_rules! callback {
    ($($name:ident, $field:ident, $ty:ty);* $(;)?) => {$(
        #[no_mangle]
        pub extern "C" fn $name(f: Option<$ty>) {
            guard(|| with(|g| if let Some(w) = g.cur() { w.cb.$field = f }))
        }
    )*};
}

callback! {
    glutDisplayFunc, display, state::VoidFn;
    glutReshapeFunc, reshape, state::Int2Fn;
    glutKeyboardFunc, keyboard, state::KeyFn;
    glutKeyboardUpFunc, keyboard_up, state::KeyFn;
    glutSpecialFunc, special, state::Int3Fn;
    glutSpecialUpFunc, special_up, state::Int3Fn;
    glutMouseFunc, mouse, state::Int4Fn;
    glutMotionFunc, motion, state::Int2Fn;
    glutPassiveMotionFunc, passive, state::Int2Fn;
    glutEntryFunc, entry, state::IntFn;
    glutVisibilityFunc, visibility, state::IntFn;
    glutWindowStatusFunc, window_status, state::IntFn;
    glutMouseWheelFunc, wheel, state::Int4Fn;
    glutCloseFunc, close, state::VoidFn;
    glutWMCloseFunc, close, state::VoidFn;
    glutPositionFunc, position, state::Int2Fn;
}

/// Callbacks of devices a headless session does not have (spaceball, dials, button box,
/// tablet, joystick, overlay display) are accepted and never called, as GLUT does on a
/// machine without the device.
macro_rules! absent_device_callback {
    ($($name:ident, $ty:ty);* $(;)?) => {$(
        #[no_mangle]
        pub extern "C" fn $name(_f: Option<$ty>) {}
    )*};
}

absent_device_callback! {
    glutSpaceballMotionFunc, state::Int3Fn;
    glutSpaceballRotateFunc, state::Int3Fn;
    glutSpaceballButtonFunc, state::Int2Fn;
    glutButtonBoxFunc, state::Int2Fn;
    glutDialsFunc, state::Int2Fn;
    glutTabletMotionFunc, state::Int2Fn;
    glutTabletButtonFunc, state::Int4Fn;
    glutMenuStateFunc, state::IntFn;
}

#[no_mangle]
pub extern "C" fn glutJoystickFunc(_f: Option<unsafe extern "C" fn(u32, i32, i32, i32)>, _poll: i32) {}

#[no_mangle]
pub extern "C" fn glutMenuStatusFunc(f: Option<state::Int3Fn>) {
    guard(|| with(|g| g.menu_status = f))
}

#[no_mangle]
pub extern "C" fn glutIdleFunc(f: Option<state::VoidFn>) {
    guard(|| with(|g| g.idle = f))
}

#[no_mangle]
pub extern "C" fn glutTimerFunc(ms: u32, f: Option<state::IntFn>, value: i32) {
    guard(|| {
        let Some(f) = f else { return };
        with(|g| {
            g.timer_seq += 1;
            let t = Timer { due_ms: g.now_ms + ms as f64, seq: g.timer_seq, callback: f, value };
            g.timers.push(t);
        })
    })
}

// Menus: no pop-up UI; menus are kept so that scripted `menu:` input can choose items.

#[no_mangle]
pub extern "C" fn glutCreateMenu(f: Option<state::IntFn>) -> i32 {
    guard(|| {
        with(|g| {
            g.menus.push(Some(Menu { callback: f, items: Vec::new(), data: std::ptr::null_mut() }));
            g.current_menu = g.menus.len() as i32;
            g.current_menu
        })
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyMenu(m: i32) {
    guard(|| {
        with(|g| {
            if let Some(slot) = g.menus.get_mut((m as usize).wrapping_sub(1)) {
                *slot = None;
            }
            if g.current_menu == m {
                g.current_menu = 0;
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutGetMenu() -> i32 {
    guard(|| with(|g| g.current_menu))
}

#[no_mangle]
pub extern "C" fn glutSetMenu(m: i32) {
    guard(|| {
        with(|g| {
            if g.menu_mut(m).is_some() {
                g.current_menu = m
            }
        })
    })
}

fn menu_edit(f: impl FnOnce(&mut Menu)) {
    with(|g| {
        let m = g.current_menu;
        if let Some(menu) = g.menu_mut(m) {
            f(menu)
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutAddMenuEntry(label: *const c_char, value: i32) {
    guard(|| {
        let l = cstr(label);
        menu_edit(|m| m.items.push((l, value, false)))
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutAddSubMenu(label: *const c_char, sub: i32) {
    guard(|| {
        let l = cstr(label);
        menu_edit(|m| m.items.push((l, sub, true)))
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutChangeToMenuEntry(item: i32, label: *const c_char, value: i32) {
    guard(|| {
        let l = cstr(label);
        menu_edit(|m| {
            if let Some(it) = m.items.get_mut((item as usize).wrapping_sub(1)) {
                *it = (l, value, false)
            }
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutChangeToSubMenu(item: i32, label: *const c_char, sub: i32) {
    guard(|| {
        let l = cstr(label);
        menu_edit(|m| {
            if let Some(it) = m.items.get_mut((item as usize).wrapping_sub(1)) {
                *it = (l, sub, true)
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutRemoveMenuItem(item: i32) {
    guard(|| {
        menu_edit(|m| {
            let i = (item as usize).wrapping_sub(1);
            if i < m.items.len() {
                m.items.remove(i);
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutAttachMenu(button: i32) {
    guard(|| {
        with(|g| {
            let m = g.current_menu;
            if let Some(w) = g.cur() {
                if let Some(slot) = w.menus.get_mut(button as usize) {
                    *slot = m;
                }
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutDetachMenu(button: i32) {
    guard(|| {
        with(|g| {
            if let Some(w) = g.cur() {
                if let Some(slot) = w.menus.get_mut(button as usize) {
                    *slot = 0;
                }
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutGetMenuData() -> *mut c_void {
    guard(|| {
        SendPtr(with(|g| {
            let m = g.current_menu;
            g.menu_mut(m).map_or(std::ptr::null_mut(), |m| m.data)
        }))
    })
    .0
}

#[no_mangle]
pub extern "C" fn glutSetMenuData(data: *mut c_void) {
    let d = SendPtr(data);
    guard(|| menu_edit(move |m| m.data = d.0))
}

#[no_mangle]
pub extern "C" fn glutGetWindowData() -> *mut c_void {
    guard(|| SendPtr(with(|g| g.cur().map_or(std::ptr::null_mut(), |w| w.data)))).0
}

#[no_mangle]
pub extern "C" fn glutSetWindowData(data: *mut c_void) {
    let d = SendPtr(data);
    guard(|| {
        with(move |g| {
            if let Some(w) = g.cur() {
                w.data = d.0
            }
        })
    })
}

/// A raw pointer passed through `guard` (which needs `Default`).
struct SendPtr(*mut c_void);
impl Default for SendPtr {
    fn default() -> Self {
        SendPtr(std::ptr::null_mut())
    }
}

/// The virtual screen: 1920x1080 at about 96 dpi.
const SCREEN: (i32, i32) = (1920, 1080);

#[no_mangle]
pub extern "C" fn glutGet(q: u32) -> i32 {
    guard(|| {
        with(|g| {
            let w = g.window(g.current);
            let win = |f: &dyn Fn(&Window) -> i32| w.map_or(0, f);
            match q {
                0x64 => win(&|w| w.x),
                0x65 => win(&|w| w.y),
                0x66 => win(&|w| w.w),
                0x67 => win(&|w| w.h),
                0x68 => 32,
                0x69 => win(&|w| w.stencil_bits()),
                0x6A => win(&|w| w.depth_bits()),
                0x6B..=0x6E => 8,
                0x6F..=0x72 => win(&|w| w.accum_bits()),
                0x73 => win(&|w| (w.mode & GLUT_DOUBLE != 0) as i32),
                0x74 => 1,
                0x75..=0x79 => 0,
                0x7A => win(&|w| w.cursor),
                0x7B => 0,
                0xC8 => SCREEN.0,
                0xC9 => SCREEN.1,
                0xCA => 508,
                0xCB => 286,
                0x12C => {
                    let m = g.current_menu;
                    g.menus
                        .get((m as usize).wrapping_sub(1))
                        .and_then(|m| m.as_ref())
                        .map_or(0, |m| m.items.len() as i32)
                }
                0x190 => (g.init_mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE) == 0) as i32,
                0x1F4 => g.init_pos.0,
                0x1F5 => g.init_pos.1,
                0x1F6 => g.init_size.0,
                0x1F7 => g.init_size.1,
                0x1F8 => g.init_mode as i32,
                0x2BC => g.now_ms as i32,
                _ => -1,
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutDeviceGet(q: u32) -> i32 {
    guard(|| {
        with(|g| match q {
            0x258 | 0x259 => 1,
            0x25D => 3,
            0x262 => g.ignore_key_repeat as i32,
            0x263 => g.key_repeat,
            _ => 0,
        })
    })
}

/// No overlays: GLUT_OVERLAY_POSSIBLE is false, the normal plane is the layer in use.
#[no_mangle]
pub extern "C" fn glutLayerGet(q: u32) -> i32 {
    match q {
        0x323 | 0x325 => -1,
        _ => 0,
    }
}

#[no_mangle]
pub extern "C" fn glutGetModifiers() -> i32 {
    guard(|| with(|g| g.modifiers))
}

#[no_mangle]
pub extern "C" fn glutIgnoreKeyRepeat(ignore: i32) {
    guard(|| with(|g| g.ignore_key_repeat = ignore != 0))
}

#[no_mangle]
pub extern "C" fn glutSetKeyRepeat(mode: i32) {
    guard(|| with(|g| g.key_repeat = mode))
}

#[no_mangle]
pub unsafe extern "C" fn glutExtensionSupported(name: *const c_char) -> i32 {
    guard(|| {
        let n = cstr(name);
        if n.is_empty() || n.contains(' ') {
            return 0;
        }
        let api = gl::api();
        let get: Option<unsafe extern "C" fn(u32) -> *const u8> = {
            let p = c"glGetString";
            // SAFETY: OSMesaGetProcAddress takes a NUL-terminated name.
            let f = unsafe { (api.OSMesaGetProcAddress)(p.as_ptr()) };
            // SAFETY: glGetString's signature.
            (!f.is_null())
                .then(|| unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn(u32) -> *const u8>(f) })
        };
        let Some(get) = get else { return 0 };
        // SAFETY: glGetString(GL_EXTENSIONS) returns a NUL-terminated string or NULL.
        let ext = unsafe { get(0x1F03) };
        if ext.is_null() {
            return 0;
        }
        // SAFETY: as above.
        let ext = unsafe { CStr::from_ptr(ext as *const c_char) }.to_string_lossy().into_owned();
        ext.split_whitespace().any(|e| e == n) as i32
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutGetProcAddress(name: *const c_char) -> *mut c_void {
    if name.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: forwarded NUL-terminated name.
    guard(|| SendPtr(unsafe { (gl::api().OSMesaGetProcAddress)(name) })).0
}

/// GL errors are reported on stderr, as glutReportErrors does.
#[no_mangle]
pub extern "C" fn glutReportErrors() {
    guard(|| {
        let api = gl::api();
        // SAFETY: NUL-terminated name; glGetError's signature.
        let f = unsafe { (api.OSMesaGetProcAddress)(c"glGetError".as_ptr()) };
        if f.is_null() {
            return;
        }
        // SAFETY: as above.
        let get_error = unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn() -> u32>(f) };
        for _ in 0..16 {
            // SAFETY: a GL call.
            let e = unsafe { get_error() };
            if e == 0 {
                break;
            }
            eprintln!("GL error: 0x{e:04x}");
        }
    })
}

#[no_mangle]
pub extern "C" fn glutSetOption(_option: u32, _value: i32) {}

#[no_mangle]
pub extern "C" fn glutInitContextVersion(_major: i32, _minor: i32) {}
#[no_mangle]
pub extern "C" fn glutInitContextFlags(_flags: i32) {}
#[no_mangle]
pub extern "C" fn glutInitContextProfile(_profile: i32) {}

// ---- the main loop -------------------------------------------------------------------

/// Call window `id`'s callback picked by `pick` with it current.
fn call_for<F: Copy>(id: i32, pick: impl Fn(&Callbacks) -> Option<F>, call: impl FnOnce(F)) {
    let Some(f) = with(|g| g.window(id).and_then(|w| pick(&w.cb))) else { return };
    with(|g| g.current = id);
    make_current(id);
    call(f);
}

fn deliver(id: i32, mods: i32, ev: &Event) {
    with(|g| g.modifiers = mods);
    let (mx, my) = with(|g| g.mouse);
    match *ev {
        // SAFETY (all calls below): callbacks the program registered, with GLUT's arguments.
        Event::Key(k) => {
            call_for(id, |c| c.keyboard, |f| unsafe { f(k, mx, my) });
            call_for(id, |c| c.keyboard_up, |f| unsafe { f(k, mx, my) });
        }
        Event::Special(k) => {
            call_for(id, |c| c.special, |f| unsafe { f(k, mx, my) });
            call_for(id, |c| c.special_up, |f| unsafe { f(k, mx, my) });
        }
        Event::Mouse(b, s, x, y) => {
            with(|g| g.mouse = (x, y));
            call_for(id, |c| c.mouse, |f| unsafe { f(b, s, x, y) });
        }
        Event::Motion(x, y) => {
            with(|g| g.mouse = (x, y));
            call_for(id, |c| c.motion, |f| unsafe { f(x, y) });
        }
        Event::Passive(x, y) => {
            with(|g| g.mouse = (x, y));
            call_for(id, |c| c.passive, |f| unsafe { f(x, y) });
        }
        Event::Wheel(d, x, y) => call_for(id, |c| c.wheel, |f| unsafe { f(0, d, x, y) }),
        Event::Reshape(w, h) => reshape_window(id, w, h),
        Event::Menu(button, value) => {
            let cb = with(|g| {
                let m = g.window(id).and_then(|w| w.menus.get(button as usize).copied())?;
                let menu = g.menu_mut(m)?;
                menu.callback.map(|c| (m, c))
            });
            if let Some((m, cb)) = cb {
                with(|g| {
                    g.current = id;
                    g.current_menu = m;
                });
                make_current(id);
                unsafe { cb(value) };
            }
        }
    }
    with(|g| g.modifiers = 0);
}

/// One iteration: input, timers, reshapes and redraws, idle.
fn iteration(cfg: &headless::Config, next_input: &mut usize) {
    let frame = with(|g| g.frame);
    with(|g| g.now_ms = frame as f64 * cfg.frame_ms);
    let first = with(|g| g.window_ids().first().copied());
    while *next_input < cfg.input.len() && cfg.input[*next_input].0 <= frame {
        let (_, mods, ev) = &cfg.input[*next_input];
        *next_input += 1;
        if let Some(id) = first {
            deliver(id, *mods, ev);
        }
    }
    // Timers due by now, in due order (registration order on ties).
    loop {
        let due = with(|g| {
            let now = g.now_ms;
            let k = (0..g.timers.len()).filter(|&k| g.timers[k].due_ms <= now).min_by(|&a, &b| {
                (g.timers[a].due_ms, g.timers[a].seq).partial_cmp(&(g.timers[b].due_ms, g.timers[b].seq)).unwrap()
            })?;
            Some(g.timers.remove(k))
        });
        let Some(t) = due else { break };
        // SAFETY: a timer callback the program registered.
        unsafe { (t.callback)(t.value) };
    }
    for id in with(|g| g.window_ids()) {
        let (reshape, shown) = with(|g| {
            let w = g.window_mut(id).expect("listed");
            let r = std::mem::replace(&mut w.reshape_pending, false).then_some((w.w, w.h));
            (r, std::mem::replace(&mut w.shown, true))
        });
        if !shown {
            // SAFETY: callbacks the program registered.
            call_for(id, |c| c.visibility, |f| unsafe { f(1) });
            call_for(id, |c| c.window_status, |f| unsafe { f(0) });
        }
        if let Some((w, h)) = reshape {
            with(|g| g.current = id);
            make_current(id);
            match with(|g| g.window(id).and_then(|w| w.cb.reshape)) {
                // SAFETY: as above.
                Some(f) => unsafe { f(w, h) },
                // GLUT's default reshape sets the viewport to the window.
                // SAFETY: a GL call with the window's context current.
                None => unsafe { (gl::api().glViewport)(0, 0, w, h) },
            }
        }
        let redraw = with(|g| g.window_mut(id).is_some_and(|w| std::mem::replace(&mut w.redisplay, false)));
        if redraw {
            let display = with(|g| g.window(id).and_then(|w| w.cb.display));
            let Some(display) = display else {
                fatal(&format!("no display callback registered for window {id}"));
            };
            with(|g| g.current = id);
            make_current(id);
            // SAFETY: as above.
            unsafe { display() };
            let single = with(|g| g.window(id).is_some_and(|w| w.mode & GLUT_DOUBLE == 0));
            if single {
                // SAFETY: a GL call with a current context.
                unsafe { (gl::api().glFinish)() };
                headless::frame_done(id);
            }
        }
    }
    if let Some(idle) = with(|g| g.idle) {
        // SAFETY: as above.
        unsafe { idle() };
    }
    with(|g| g.frame += 1);
}

fn pending(cfg: &headless::Config, next_input: usize) -> bool {
    next_input < cfg.input.len()
        || with(|g| {
            g.idle.is_some()
                || !g.timers.is_empty()
                || g.windows.iter().flatten().any(|w| w.redisplay || w.reshape_pending)
        })
}

#[no_mangle]
pub extern "C" fn glutMainLoop() {
    guard(|| {
        need_init("glutMainLoop");
        let cfg = headless::config();
        let mut next_input = 0;
        with(|g| g.in_main_loop = true);
        while with(|g| !g.leave && g.frame < cfg.frames) && pending(&cfg, next_input) {
            iteration(&cfg, &mut next_input);
            if with(|g| g.windows.iter().all(|w| w.is_none())) {
                break;
            }
        }
        let left = with(|g| g.leave);
        with(|g| g.in_main_loop = false);
        if !left {
            // GLUT's glutMainLoop never returns.
            std::process::exit(0);
        }
        headless::at_exit();
    })
}

/// freeglut: one iteration of the loop.
#[no_mangle]
pub extern "C" fn glutMainLoopEvent() {
    guard(|| {
        let cfg = headless::config();
        // Scripted input is delivered by glutMainLoop only.
        let mut none = cfg.input.len();
        iteration(&cfg, &mut none);
    })
}

#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    guard(|| with(|g| g.leave = true))
}

#[no_mangle]
pub extern "C" fn glutExit() {
    guard(|| {
        headless::at_exit();
        for id in with(|g| g.window_ids()) {
            glutDestroyWindow(id);
        }
    })
}
