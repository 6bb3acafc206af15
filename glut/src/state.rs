//! GLUT's state: windows (each an OSMesa context rendering into its own buffer), their
//! callbacks, timers, menus, and the virtual clock.

use std::ffi::c_void;
use std::sync::Mutex;

/// Defines one callback type per C signature. A callback is kept in freeglut's `Ucall`
/// form, the function and the user data it is given back; a plain GLUT callback is kept as
/// a trampoline with the plain function as its user data (as freeglut does), so registering
/// either form replaces the other and every call site calls one form.
macro_rules! callback_types {
    ($($(#[$m:meta])* $name:ident($($a:ident: $t:ty),*);)*) => {$(
        $(#[$m])*
        #[derive(Clone, Copy)]
        // Callbacks of absent devices are stored and never called.
        #[allow(dead_code)]
        pub struct $name {
            f: unsafe extern "C" fn($($t,)* *mut c_void),
            data: *mut c_void,
        }

        #[allow(dead_code)]
        impl $name {
            /// A `*Ucall` registration: `f` gets `data` as its last argument.
            pub fn ucall(f: Option<unsafe extern "C" fn($($t,)* *mut c_void)>, data: *mut c_void) -> Option<Self> {
                f.map(|f| $name { f, data })
            }

            /// A plain registration, called through a trampoline.
            pub fn plain(f: Option<unsafe extern "C" fn($($t),*)>) -> Option<Self> {
                unsafe extern "C" fn trampoline($($a: $t,)* data: *mut c_void) {
                    // SAFETY: `data` was made from a function pointer of exactly this
                    // signature by `plain` below (function and data pointers have the same
                    // size and representation on the platforms GLUT runs on).
                    let f = unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($t),*)>(data) };
                    // SAFETY: the program's callback, called with GLUT's arguments.
                    unsafe { f($($a),*) }
                }
                f.map(|f| $name { f: trampoline, data: f as *mut c_void })
            }

            /// Call the program's callback.
            ///
            /// # Safety
            /// The arguments must be the ones GLUT documents for this callback.
            pub unsafe fn call(self, $($a: $t),*) {
                // SAFETY: a callback the program registered with this signature (caller's
                // contract for the arguments).
                unsafe { (self.f)($($a,)* self.data) }
            }
        }
    )*};
}

callback_types! {
    /// `void (*)(void)`: display, overlay display, idle, close, menu destroy, init context.
    VoidCb();
    /// `void (*)(int)`: entry, visibility, window status, timer, menu, menu state, app status.
    IntCb(a: i32);
    /// `void (*)(int, int)`: reshape, motion, position, spaceball button, dials, ...
    Int2Cb(a: i32, b: i32);
    /// `void (*)(int, int, int)`: special keys, menu status, spaceball motion, ...
    Int3Cb(a: i32, b: i32, c: i32);
    /// `void (*)(int, int, int, int)`: mouse, wheel, tablet button.
    Int4Cb(a: i32, b: i32, c: i32, d: i32);
    /// `void (*)(int, int, int, int, int)`: multi-pointer button.
    Int5Cb(a: i32, b: i32, c: i32, d: i32, e: i32);
    /// `void (*)(unsigned char, int, int)`: keyboard.
    KeyCb(k: u8, x: i32, y: i32);
    /// `void (*)(unsigned int, int, int, int)`: joystick.
    JoystickCb(buttons: u32, x: i32, y: i32, z: i32);
    /// `void (*)(const char *fmt, va_list ap)`: error and warning messages (`ap` is the
    /// pointer a `va_list` argument is passed as on x86_64).
    MessageCb(fmt: *const std::ffi::c_char, ap: *mut c_void);
}

/// Callbacks of one window (GLUT 3.7 section 7 plus freeglut's). Those of devices a
/// headless session does not have (overlay, spaceball, button box, dials, tablet, joystick,
/// multi-pointer) are kept like the others and never called.
#[derive(Clone, Copy, Default)]
pub struct Callbacks {
    pub display: Option<VoidCb>,
    pub reshape: Option<Int2Cb>,
    pub keyboard: Option<KeyCb>,
    pub keyboard_up: Option<KeyCb>,
    pub special: Option<Int3Cb>,
    pub special_up: Option<Int3Cb>,
    pub mouse: Option<Int4Cb>,
    pub motion: Option<Int2Cb>,
    pub passive: Option<Int2Cb>,
    pub entry: Option<IntCb>,
    pub visibility: Option<IntCb>,
    pub window_status: Option<IntCb>,
    pub wheel: Option<Int4Cb>,
    pub close: Option<VoidCb>,
    pub position: Option<Int2Cb>,
    pub overlay_display: Option<VoidCb>,
    pub spaceball_motion: Option<Int3Cb>,
    pub spaceball_rotate: Option<Int3Cb>,
    pub spaceball_button: Option<Int2Cb>,
    pub button_box: Option<Int2Cb>,
    pub dials: Option<Int2Cb>,
    pub tablet_motion: Option<Int2Cb>,
    pub tablet_button: Option<Int4Cb>,
    /// The joystick callback and its poll interval in milliseconds.
    pub joystick: Option<(JoystickCb, i32)>,
    pub multi_entry: Option<Int2Cb>,
    pub multi_button: Option<Int5Cb>,
    pub multi_motion: Option<Int3Cb>,
    pub multi_passive: Option<Int3Cb>,
}

/// GLUT_* display-mode bits.
pub const GLUT_INDEX: u32 = 0x0001;
pub const GLUT_DOUBLE: u32 = 0x0002;
pub const GLUT_ACCUM: u32 = 0x0004;
pub const GLUT_DEPTH: u32 = 0x0010;
pub const GLUT_STENCIL: u32 = 0x0020;
pub const GLUT_STEREO: u32 = 0x0100;
pub const GLUT_LUMINANCE: u32 = 0x0200;

pub struct Window {
    pub id: i32,
    pub x: i32,
    pub y: i32,
    pub w: i32,
    pub h: i32,
    pub mode: u32,
    pub title: String,
    pub ctx: *mut c_void,
    /// The OSMesa color buffer, RGBA8, rows bottom-up.
    pub buf: Vec<u8>,
    pub cb: Callbacks,
    pub redisplay: bool,
    pub reshape_pending: bool,
    pub shown: bool,
    /// glutSwapBuffers calls (or finished single-buffered redraws) so far.
    pub frames: u32,
    /// The last finished image was written out.
    pub written: bool,
    pub menus: [i32; 3],
    pub data: *mut c_void,
    pub cursor: i32,
}

impl Window {
    pub fn depth_bits(&self) -> i32 {
        if self.mode & GLUT_DEPTH != 0 {
            24
        } else {
            0
        }
    }
    pub fn stencil_bits(&self) -> i32 {
        if self.mode & GLUT_STENCIL != 0 {
            8
        } else {
            0
        }
    }
    pub fn accum_bits(&self) -> i32 {
        if self.mode & GLUT_ACCUM != 0 {
            16
        } else {
            0
        }
    }
}

pub struct Menu {
    pub callback: Option<IntCb>,
    /// (label, value or submenu id, is submenu)
    pub items: Vec<(String, i32, bool)>,
    pub data: *mut c_void,
    /// glutMenuDestroyFunc: called when the menu is destroyed.
    pub on_destroy: Option<VoidCb>,
}

pub struct Timer {
    pub due_ms: f64,
    pub seq: u64,
    pub callback: IntCb,
    pub value: i32,
}

pub struct Glut {
    pub initialized: bool,
    pub init_pos: (i32, i32),
    pub init_size: (i32, i32),
    pub init_mode: u32,
    /// Window slots; id k lives at index k - 1 (ids are never reused, as in GLUT).
    pub windows: Vec<Option<Window>>,
    pub current: i32,
    pub menus: Vec<Option<Menu>>,
    pub current_menu: i32,
    pub timers: Vec<Timer>,
    pub timer_seq: u64,
    pub idle: Option<VoidCb>,
    pub menu_status: Option<Int3Cb>,
    /// glutMenuStateFunc: kept, never called (menus never pop up).
    pub menu_state: Option<IntCb>,
    /// glutAppStatusFunc: kept, never called (no application status changes headless).
    pub app_status: Option<IntCb>,
    pub now_ms: f64,
    pub frame: u64,
    pub modifiers: i32,
    pub mouse: (i32, i32),
    pub leave: bool,
    pub ignore_key_repeat: bool,
    pub key_repeat: i32,
    pub in_main_loop: bool,
    /// glutInitContextFunc: called when a window's context has been created.
    pub init_context: Option<VoidCb>,
}

// SAFETY: GLUT is single-threaded by its API contract (all calls from the thread that runs
// glutMainLoop); the raw pointers inside are only dereferenced by OSMesa on that thread. The
// Mutex exists so that the state can be a static that outlives thread-local destruction (the
// atexit handler that writes the last frame runs after it).
unsafe impl Send for Glut {}

pub static STATE: Mutex<Glut> = Mutex::new(Glut {
    initialized: false,
    init_pos: (-1, -1),
    init_size: (300, 300),
    init_mode: 0,
    windows: Vec::new(),
    current: 0,
    menus: Vec::new(),
    current_menu: 0,
    timers: Vec::new(),
    timer_seq: 0,
    idle: None,
    menu_status: None,
    menu_state: None,
    app_status: None,
    now_ms: 0.0,
    frame: 0,
    modifiers: 0,
    mouse: (0, 0),
    leave: false,
    ignore_key_repeat: false,
    key_repeat: 2,
    in_main_loop: false,
    init_context: None,
});

/// Run `f` with the state locked. Callbacks into the program must never run inside `f`
/// (they call back into GLUT): copy what they need out, then call them.
pub fn with<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    let mut g = STATE.lock().unwrap_or_else(|e| e.into_inner());
    f(&mut g)
}

impl Glut {
    pub fn window(&self, id: i32) -> Option<&Window> {
        self.windows.get((id as usize).wrapping_sub(1)).and_then(|w| w.as_ref())
    }
    pub fn window_mut(&mut self, id: i32) -> Option<&mut Window> {
        self.windows.get_mut((id as usize).wrapping_sub(1)).and_then(|w| w.as_mut())
    }
    pub fn cur(&mut self) -> Option<&mut Window> {
        let id = self.current;
        self.window_mut(id)
    }
    pub fn menu_mut(&mut self, id: i32) -> Option<&mut Menu> {
        self.menus.get_mut((id as usize).wrapping_sub(1)).and_then(|m| m.as_mut())
    }
    pub fn window_ids(&self) -> Vec<i32> {
        self.windows.iter().flatten().map(|w| w.id).collect()
    }
}
