//! GLUT's state: windows (each an OSMesa context rendering into its own buffer), their
//! callbacks, timers, menus, and the virtual clock.

use std::ffi::c_void;
use std::sync::Mutex;

pub type VoidFn = unsafe extern "C" fn();
pub type IntFn = unsafe extern "C" fn(i32);
pub type Int2Fn = unsafe extern "C" fn(i32, i32);
pub type Int3Fn = unsafe extern "C" fn(i32, i32, i32);
pub type Int4Fn = unsafe extern "C" fn(i32, i32, i32, i32);
pub type KeyFn = unsafe extern "C" fn(u8, i32, i32);

/// Callbacks of one window (GLUT 3.7 section 7 plus freeglut's wheel and close).
#[derive(Clone, Copy, Default)]
pub struct Callbacks {
    pub display: Option<VoidFn>,
    pub reshape: Option<Int2Fn>,
    pub keyboard: Option<KeyFn>,
    pub keyboard_up: Option<KeyFn>,
    pub special: Option<Int3Fn>,
    pub special_up: Option<Int3Fn>,
    pub mouse: Option<Int4Fn>,
    pub motion: Option<Int2Fn>,
    pub passive: Option<Int2Fn>,
    pub entry: Option<IntFn>,
    pub visibility: Option<IntFn>,
    pub window_status: Option<IntFn>,
    pub wheel: Option<Int4Fn>,
    pub close: Option<VoidFn>,
    pub position: Option<Int2Fn>,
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
    pub callback: Option<IntFn>,
    /// (label, value or submenu id, is submenu)
    pub items: Vec<(String, i32, bool)>,
    pub data: *mut c_void,
    /// glutMenuDestroyFunc: called when the menu is destroyed.
    pub on_destroy: Option<VoidFn>,
}

pub struct Timer {
    pub due_ms: f64,
    pub seq: u64,
    pub callback: IntFn,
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
    pub idle: Option<VoidFn>,
    pub menu_status: Option<Int3Fn>,
    pub now_ms: f64,
    pub frame: u64,
    pub modifiers: i32,
    pub mouse: (i32, i32),
    pub leave: bool,
    pub ignore_key_repeat: bool,
    pub key_repeat: i32,
    pub in_main_loop: bool,
    /// glutInitContextFunc: called when a window's context has been created.
    pub init_context: Option<VoidFn>,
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
