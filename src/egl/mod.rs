//! EGL 1.5 over softgl's GLX layer (the entry points are in `capi/egl.rs`). An EGL context
//! wraps a GLX context (`glx::GlxContext`, so every gl* call finds it through the same
//! thread-local slot), an EGL surface is a GLX drawable (`glx::Surface`): an X11 window
//! surface is presented exactly as a GLX window is (`glx::swap_buffers`: XPutImage of the
//! back buffer), a pbuffer is a GLX pbuffer. Displays: X11 (EGL_KHR/EXT_platform_x11, the
//! X connection given or opened from $DISPLAY), surfaceless (EGL_MESA_platform_surfaceless)
//! and device (EGL_EXT_platform_device, one software device); the last two have no X
//! server and key their pbuffers in the GLX table by the EGLDisplay's own address.
//!
//! Errors: each call's outcome goes to the thread's eglGetError slot (EGL_SUCCESS when it
//! succeeds), with the codes EGL 1.5 gives for it. Client APIs: desktop OpenGL 1.5 and
//! OpenGL ES 1.1 (`context::Api`; no ES 2/3, no OpenVG). Limits: no
//! pixmap surfaces, no EGLImage targets, no multisample configs; reads come from the draw
//! surface, so eglMakeCurrent with draw != read is EGL_BAD_MATCH.

pub mod config;
pub mod enums;

use crate::glx::config::{self as gconfig, FbConfig};
use crate::glx::error::{self as gerr, Failure, XErr};
use crate::glx::xlib::{xlib, Display, Xid};
use crate::glx::{self, GLXContext, Kind};
use enums::*;
use std::cell::Cell;
use std::ffi::c_int;
use std::sync::{Mutex, MutexGuard};

/// An EGL call's result: the value, or the EGL error code.
pub type Res<T> = Result<T, c_int>;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Platform {
    X11,
    Surfaceless,
    Device,
}

/// An EGLDisplay (its address is the handle; never freed, as the spec keeps display
/// handles valid for the process).
pub struct EglDisplay {
    pub platform: Platform,
    /// The native display given (an Xlib `Display *` for X11; 0 for EGL_DEFAULT_DISPLAY).
    native: usize,
    /// EGL_PLATFORM_X11_SCREEN_KHR, if given.
    screen: Option<c_int>,
    st: Mutex<DisplayState>,
}

#[derive(Default)]
struct DisplayState {
    initialized: bool,
    /// The X connection (the native one, or one opened by eglInitialize).
    x: usize,
    /// `x` was opened here (closed by eglTerminate).
    own_x: bool,
    configs: Vec<&'static FbConfig>,
}

impl EglDisplay {
    fn state(&self) -> MutexGuard<'_, DisplayState> {
        self.st.lock().unwrap_or_else(|e| e.into_inner())
    }
    fn x11(&self) -> bool {
        self.platform == Platform::X11
    }
    /// The display pointer GLX keys this display's drawables by: the X connection, or for
    /// a display with no X server this EglDisplay's address (no X connection has it).
    fn glx_display(&self) -> *mut Display {
        let x = self.state().x;
        if x != 0 {
            x as *mut Display
        } else {
            self as *const EglDisplay as *mut Display
        }
    }
}

pub struct EglContext {
    display: usize,
    pub config: &'static FbConfig,
    /// The GLX context (a `GLXContext`, kept as an address so the registry is Send).
    glx: usize,
    /// EGL_CONTEXT_MAJOR_VERSION as asked (eglQueryContext's EGL_CONTEXT_CLIENT_VERSION).
    major: c_int,
    /// EGL_OPENGL_API or EGL_OPENGL_ES_API: the API bound when it was created.
    api: c_int,
    /// Current in some thread.
    bound: bool,
    /// The surface it was last made current with (0 for none).
    surface: usize,
    /// eglDestroyContext or eglTerminate while current: freed when released.
    destroyed: bool,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum SurfaceKind {
    Window,
    Pbuffer,
    Pixmap,
}

pub struct EglSurface {
    display: usize,
    pub kind: SurfaceKind,
    pub config: &'static FbConfig,
    /// GLX's key: its display pointer and drawable id.
    gdpy: usize,
    id: Xid,
    bound: bool,
    destroyed: bool,
    /// EGL_RENDER_BUFFER as asked at creation.
    render_buffer: c_int,
    swap_behavior: c_int,
    largest: bool,
    mipmap_level: c_int,
}

pub struct Sync {
    display: usize,
}

/// Boxed: each object's address is its EGL handle, which must not move as the vectors grow.
#[allow(clippy::vec_box)]
#[derive(Default)]
struct Registry {
    displays: Vec<Box<EglDisplay>>,
    contexts: Vec<Box<EglContext>>,
    surfaces: Vec<Box<EglSurface>>,
    syncs: Vec<Box<Sync>>,
}

static REG: Mutex<Option<Registry>> = Mutex::new(None);

fn reg() -> MutexGuard<'static, Option<Registry>> {
    let mut g = REG.lock().unwrap_or_else(|e| e.into_inner());
    if g.is_none() {
        *g = Some(Registry::default());
    }
    g
}

fn with_reg<R>(f: impl FnOnce(&mut Registry) -> R) -> R {
    let mut g = reg();
    f(g.as_mut().expect("registry initialised"))
}

thread_local! {
    static ERROR: Cell<c_int> = const { Cell::new(EGL_SUCCESS) };
    /// eglBindAPI: EGL_OPENGL_ES_API until bound, as EGL 1.5 (3.7) says for an
    /// implementation with OpenGL ES.
    static API: Cell<c_int> = const { Cell::new(EGL_OPENGL_ES_API) };
    /// This thread's current context and draw/read surfaces (handles; 0 for none).
    static CURRENT: Cell<(usize, usize, usize)> = const { Cell::new((0, 0, 0)) };
}

/// Record the outcome of a call for eglGetError and turn it into the call's value.
pub fn finish<T>(r: Res<T>, failed: T) -> T {
    match r {
        Ok(v) => {
            ERROR.with(|e| e.set(EGL_SUCCESS));
            v
        }
        Err(code) => {
            ERROR.with(|e| e.set(code));
            failed
        }
    }
}

/// eglGetError: the last call's error, then EGL_SUCCESS.
pub fn get_error() -> c_int {
    ERROR.with(|e| e.replace(EGL_SUCCESS))
}

fn map_failure(f: Failure) -> c_int {
    match f.err {
        XErr::Core(gerr::BAD_MATCH) => EGL_BAD_MATCH,
        XErr::Core(gerr::BAD_ACCESS) => EGL_BAD_ACCESS,
        XErr::Core(gerr::BAD_WINDOW) => EGL_BAD_NATIVE_WINDOW,
        XErr::Core(gerr::BAD_PIXMAP) => EGL_BAD_NATIVE_PIXMAP,
        XErr::Glx(gerr::GLX_BAD_CONTEXT) => EGL_BAD_CONTEXT,
        XErr::Glx(gerr::GLX_BAD_WINDOW) | XErr::Glx(gerr::GLX_BAD_DRAWABLE) => EGL_BAD_NATIVE_WINDOW,
        XErr::Glx(gerr::GLX_BAD_PBUFFER) => EGL_BAD_SURFACE,
        _ => EGL_BAD_ALLOC,
    }
}

// ---- Displays ----

/// The one software device of EGL_EXT_device_base (its address is the EGLDeviceEXT).
static DEVICE: u8 = 0;

pub fn device() -> usize {
    &DEVICE as *const u8 as usize
}

fn find_display(r: &Registry, d: usize) -> Option<&EglDisplay> {
    r.displays.iter().map(|b| &**b).find(|x| *x as *const EglDisplay as usize == d)
}

/// The display handle `d` if it is one (EGL_BAD_DISPLAY otherwise); `init`: and it is
/// initialized (EGL_NOT_INITIALIZED otherwise).
fn display(d: usize, init: bool) -> Res<&'static EglDisplay> {
    let p = with_reg(|r| find_display(r, d).map(|x| x as *const EglDisplay)).ok_or(EGL_BAD_DISPLAY)?;
    // SAFETY: displays are boxed in the registry and never removed, so the address stays
    // valid for the rest of the process.
    let disp: &'static EglDisplay = unsafe { &*p };
    if init && !disp.state().initialized {
        return Err(EGL_NOT_INITIALIZED);
    }
    Ok(disp)
}

fn display_for(platform: Platform, native: usize, screen: Option<c_int>) -> usize {
    with_reg(|r| {
        if let Some(d) = r.displays.iter().find(|d| d.platform == platform && d.native == native && d.screen == screen)
        {
            return &**d as *const EglDisplay as usize;
        }
        let d = Box::new(EglDisplay { platform, native, screen, st: Mutex::default() });
        let p = &*d as *const EglDisplay as usize;
        r.displays.push(d);
        p
    })
}

/// eglGetPlatformDisplay(EXT): the same handle for the same platform, native display and
/// attributes.
pub fn get_platform_display(platform: c_int, native: usize, attribs: &[(isize, isize)]) -> Res<usize> {
    let platform = match platform {
        EGL_PLATFORM_X11_KHR => Platform::X11,
        EGL_PLATFORM_SURFACELESS_MESA => Platform::Surfaceless,
        EGL_PLATFORM_DEVICE_EXT => Platform::Device,
        _ => return Err(EGL_BAD_PARAMETER),
    };
    let mut screen = None;
    for &(a, v) in attribs {
        match (platform, a as c_int) {
            (Platform::X11, EGL_PLATFORM_X11_SCREEN_KHR) => screen = Some(v as c_int),
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
    }
    match platform {
        // EGL_MESA_platform_surfaceless: the native display must be EGL_DEFAULT_DISPLAY.
        Platform::Surfaceless if native != 0 => return Err(EGL_BAD_PARAMETER),
        Platform::Device if native != device() => return Err(EGL_BAD_PARAMETER),
        _ => {}
    }
    Ok(display_for(platform, native, screen))
}

/// eglGetDisplay: a native display is an Xlib `Display *`; EGL_DEFAULT_DISPLAY is the X11
/// display of $DISPLAY when that is set, else the surfaceless one (as Mesa chooses).
pub fn get_display(native: usize) -> usize {
    if native != 0 {
        return display_for(Platform::X11, native, None);
    }
    let x = std::env::var_os("DISPLAY").is_some_and(|v| !v.is_empty()) && xlib().is_some();
    display_for(if x { Platform::X11 } else { Platform::Surfaceless }, 0, None)
}

/// eglInitialize: (major, minor) = (1, 5). EGL_NOT_INITIALIZED when the X connection cannot
/// be had or offers no usable visual.
pub fn initialize(d: usize) -> Res<(c_int, c_int)> {
    let disp = display(d, false)?;
    let mut st = disp.state();
    if st.initialized {
        return Ok((1, 5));
    }
    match disp.platform {
        Platform::X11 => {
            let x = xlib().ok_or(EGL_NOT_INITIALIZED)?;
            let (dpy, own) = if disp.native != 0 {
                (disp.native as *mut Display, false)
            } else {
                let open = x.open_display.ok_or(EGL_NOT_INITIALIZED)?;
                // SAFETY: XOpenDisplay(NULL) opens $DISPLAY; null on failure.
                let p = unsafe { open(std::ptr::null()) };
                if p.is_null() {
                    return Err(EGL_NOT_INITIALIZED);
                }
                (p, true)
            };
            // SAFETY: a live Display (the application's, or just opened).
            let screen = disp.screen.unwrap_or_else(|| unsafe { (x.default_screen)(dpy) });
            let configs: Vec<_> = gconfig::listed_configs(dpy, screen).into_iter().filter(|c| c.double).collect();
            if configs.is_empty() {
                if own {
                    if let Some(close) = x.close_display {
                        // SAFETY: opened above, used by nothing else.
                        unsafe { close(dpy) };
                    }
                }
                return Err(EGL_NOT_INITIALIZED);
            }
            st.x = dpy as usize;
            st.own_x = own;
            st.configs = configs;
        }
        Platform::Surfaceless | Platform::Device => {
            st.x = 0;
            st.configs = gconfig::offscreen_configs();
        }
    }
    st.initialized = true;
    Ok((1, 5))
}

/// eglTerminate: the display's contexts and surfaces are destroyed (those current in some
/// thread when they are released); initializing again is allowed.
pub fn terminate(d: usize) -> Res<()> {
    let disp = display(d, false)?;
    if !disp.state().initialized {
        return Ok(());
    }
    let (ctxs, surfs) = with_reg(|r| {
        let c: Vec<usize> = r.contexts.iter().filter(|c| c.display == d && !c.destroyed).map(handle_of).collect();
        let s: Vec<usize> = r.surfaces.iter().filter(|s| s.display == d && !s.destroyed).map(handle_of).collect();
        let y: Vec<usize> = r.syncs.iter().filter(|s| s.display == d).map(handle_of).collect();
        r.syncs.retain(|s| !y.contains(&handle_of(s)));
        (c, s)
    });
    for c in ctxs {
        let _ = destroy_context_unchecked(c);
    }
    for s in surfs {
        destroy_surface_unchecked(s);
    }
    let busy = with_reg(|r| r.contexts.iter().any(|c| c.display == d) || r.surfaces.iter().any(|s| s.display == d));
    let mut st = disp.state();
    st.initialized = false;
    if st.own_x && !busy {
        if let Some(close) = xlib().and_then(|x| x.close_display) {
            // SAFETY: opened by eglInitialize; nothing of this display uses it any more.
            unsafe { close(st.x as *mut Display) };
        }
        st.x = 0;
        st.own_x = false;
    }
    Ok(())
}

/// The handle of a registered object: its box's address (not the address of the Box in
/// the vector, which moves).
#[allow(clippy::borrowed_box)]
fn handle_of<T>(b: &Box<T>) -> usize {
    &**b as *const T as usize
}

pub const CLIENT_EXTENSIONS: &std::ffi::CStr = c"EGL_EXT_client_extensions EGL_EXT_platform_base EGL_KHR_platform_x11 EGL_EXT_platform_x11 EGL_MESA_platform_surfaceless EGL_EXT_device_base EGL_EXT_device_enumeration EGL_EXT_device_query EGL_EXT_platform_device EGL_KHR_client_get_all_proc_addresses";
const EXTENSIONS_X11: &std::ffi::CStr =
    c"EGL_KHR_create_context EGL_KHR_get_all_proc_addresses EGL_KHR_surfaceless_context EGL_MESA_x11_native_visual_id";
const EXTENSIONS: &std::ffi::CStr =
    c"EGL_KHR_create_context EGL_KHR_get_all_proc_addresses EGL_KHR_surfaceless_context";

/// eglQueryString. On EGL_NO_DISPLAY: the client extensions and the version (EGL 1.5).
pub fn query_string(d: usize, name: c_int) -> Res<&'static std::ffi::CStr> {
    if d == 0 {
        return match name {
            EGL_EXTENSIONS => Ok(CLIENT_EXTENSIONS),
            EGL_VERSION => Ok(c"1.5"),
            _ => Err(EGL_BAD_DISPLAY),
        };
    }
    let disp = display(d, true)?;
    match name {
        EGL_VENDOR => Ok(c"softgl"),
        EGL_VERSION => Ok(c"1.5 softgl"),
        EGL_CLIENT_APIS => Ok(c"OpenGL OpenGL_ES"),
        EGL_EXTENSIONS => Ok(if disp.x11() { EXTENSIONS_X11 } else { EXTENSIONS }),
        _ => Err(EGL_BAD_PARAMETER),
    }
}

/// eglQueryDisplayAttribEXT (EGL_EXT_device_query): EGL_DEVICE_EXT, the software device.
pub fn query_display_attrib(d: usize, attr: c_int) -> Res<isize> {
    display(d, true)?;
    if attr == EGL_DEVICE_EXT {
        Ok(device() as isize)
    } else {
        Err(EGL_BAD_ATTRIBUTE)
    }
}

// ---- Configs ----

/// eglGetConfigs: every config of an initialized display.
pub fn configs(d: usize) -> Res<Vec<&'static FbConfig>> {
    Ok(display(d, true)?.state().configs.clone())
}

/// eglChooseConfig: the matching configs, best first.
pub fn choose_config(d: usize, attribs: &[(c_int, c_int)]) -> Res<Vec<&'static FbConfig>> {
    let disp = display(d, true)?;
    let req = config::Request::new(attribs)?;
    let mut chosen = req.choose(&disp.state().configs, disp.x11());
    // EGL_MATCH_NATIVE_PIXMAP (3.4.1.2): only the configs a pixmap surface of that pixmap can
    // have (its depth; pixmap surfaces at all), EGL_BAD_NATIVE_PIXMAP for no pixmap.
    let pixmap = attribs.iter().rev().find(|p| p.0 == EGL_MATCH_NATIVE_PIXMAP).map_or(EGL_NONE, |p| p.1);
    if pixmap != EGL_NONE {
        let depth = if disp.x11() { glx::pixmap_depth(disp.glx_display(), pixmap as u32 as Xid) } else { None };
        let depth = depth.ok_or(EGL_BAD_NATIVE_PIXMAP)?;
        chosen.retain(|c| c.depth == depth);
    }
    Ok(chosen)
}

/// A config of display `disp` (EGL_BAD_CONFIG otherwise).
fn config_of(disp: &EglDisplay, c: *const FbConfig) -> Res<&'static FbConfig> {
    let f = gconfig::validate(c).ok_or(EGL_BAD_CONFIG)?;
    if disp.state().configs.iter().any(|x| std::ptr::eq(*x, f)) {
        Ok(f)
    } else {
        Err(EGL_BAD_CONFIG)
    }
}

/// eglGetConfigAttrib.
pub fn config_attrib(d: usize, c: *const FbConfig, attr: c_int) -> Res<c_int> {
    let disp = display(d, true)?;
    let f = config_of(disp, c)?;
    config::attrib(f, attr, disp.x11()).ok_or(EGL_BAD_ATTRIBUTE)
}

// ---- Surfaces ----

fn find_surface(r: &Registry, s: usize) -> Option<&EglSurface> {
    r.surfaces.iter().map(|b| &**b).find(|x| *x as *const EglSurface as usize == s)
}

fn find_surface_mut(r: &mut Registry, s: usize) -> Option<&mut EglSurface> {
    r.surfaces.iter_mut().map(|b| &mut **b).find(|x| &**x as *const EglSurface as usize == s)
}

/// The attributes a window or pbuffer surface shares: EGL_GL_COLORSPACE (linear only: no
/// config is sRGB-capable, as in GLX), and OpenVG's two, which have their defaults only
/// (no config renders OpenVG).
#[allow(non_upper_case_globals)] // EGL_VG_COLORSPACE_sRGB is Khronos' spelling.
fn common_surface_attrib(a: c_int, v: c_int) -> Res<()> {
    match (a, v) {
        (EGL_GL_COLORSPACE, EGL_GL_COLORSPACE_LINEAR) => Ok(()),
        (EGL_GL_COLORSPACE, EGL_GL_COLORSPACE_SRGB) => Err(EGL_BAD_MATCH),
        (EGL_VG_COLORSPACE, EGL_VG_COLORSPACE_sRGB) | (EGL_VG_ALPHA_FORMAT, EGL_VG_ALPHA_FORMAT_NONPRE) => Ok(()),
        (EGL_VG_COLORSPACE, EGL_VG_COLORSPACE_LINEAR) | (EGL_VG_ALPHA_FORMAT, EGL_VG_ALPHA_FORMAT_PRE) => {
            Err(EGL_BAD_MATCH)
        }
        _ => Err(EGL_BAD_ATTRIBUTE),
    }
}

fn new_surface(disp: &EglDisplay, d: usize, kind: SurfaceKind, config: &'static FbConfig, id: Xid) -> EglSurface {
    EglSurface {
        display: d,
        kind,
        config,
        gdpy: disp.glx_display() as usize,
        id,
        bound: false,
        destroyed: false,
        render_buffer: EGL_BACK_BUFFER,
        swap_behavior: EGL_BUFFER_DESTROYED,
        largest: false,
        mipmap_level: 0,
    }
}

fn register_surface(s: EglSurface) -> usize {
    let b = Box::new(s);
    let p = &*b as *const EglSurface as usize;
    with_reg(|r| r.surfaces.push(b));
    p
}

/// eglCreateWindowSurface / eglCreatePlatformWindowSurface on X11 window `win`.
pub fn create_window_surface(d: usize, c: *const FbConfig, win: Xid, attribs: &[(c_int, c_int)]) -> Res<usize> {
    let disp = display(d, true)?;
    let config = config_of(disp, c)?;
    if config::surface_type(disp.x11()) & EGL_WINDOW_BIT == 0 {
        return Err(EGL_BAD_MATCH);
    }
    let mut render_buffer = EGL_BACK_BUFFER;
    for &(a, v) in attribs {
        match (a, v) {
            // A window surface always has a back buffer; EGL_SINGLE_BUFFER is recorded (the
            // surface's EGL_RENDER_BUFFER) and the context's EGL_RENDER_BUFFER says the
            // back one is drawn into, as 3.5.1 allows.
            (EGL_RENDER_BUFFER, EGL_BACK_BUFFER | EGL_SINGLE_BUFFER) => render_buffer = v,
            (EGL_RENDER_BUFFER, _) => return Err(EGL_BAD_ATTRIBUTE),
            _ => common_surface_attrib(a, v)?,
        }
    }
    if win == 0 {
        return Err(EGL_BAD_NATIVE_WINDOW);
    }
    let dpy = disp.glx_display();
    glx::create_drawable(dpy, config, win, Kind::Window).map_err(map_failure)?;
    let mut s = new_surface(disp, d, SurfaceKind::Window, config, win);
    s.render_buffer = render_buffer;
    Ok(register_surface(s))
}

/// eglCreatePbufferSurface.
pub fn create_pbuffer_surface(d: usize, c: *const FbConfig, attribs: &[(c_int, c_int)]) -> Res<usize> {
    let disp = display(d, true)?;
    let config = config_of(disp, c)?;
    let (mut w, mut h, mut largest) = (0, 0, false);
    let (mut tex_format, mut tex_target) = (EGL_NO_TEXTURE, EGL_NO_TEXTURE);
    for &(a, v) in attribs {
        match a {
            EGL_WIDTH => w = v,
            EGL_HEIGHT => h = v,
            EGL_LARGEST_PBUFFER => largest = v != 0,
            EGL_TEXTURE_FORMAT => match v {
                EGL_NO_TEXTURE | EGL_TEXTURE_RGB | EGL_TEXTURE_RGBA => tex_format = v,
                _ => return Err(EGL_BAD_ATTRIBUTE),
            },
            EGL_TEXTURE_TARGET => match v {
                EGL_NO_TEXTURE | EGL_TEXTURE_2D => tex_target = v,
                _ => return Err(EGL_BAD_ATTRIBUTE),
            },
            EGL_MIPMAP_TEXTURE => {}
            _ => common_surface_attrib(a, v)?,
        }
    }
    if w < 0 || h < 0 {
        return Err(EGL_BAD_PARAMETER);
    }
    // No config can be bound to a texture (EGL_BIND_TO_TEXTURE_RGB(A) false), and a target
    // needs a format and the other way round (3.5.2).
    if tex_format != EGL_NO_TEXTURE || tex_target != EGL_NO_TEXTURE {
        return Err(EGL_BAD_MATCH);
    }
    let dpy = disp.glx_display();
    let id = glx::create_pbuffer(dpy, config, w, h, true, largest).map_err(map_failure)?;
    let mut s = new_surface(disp, d, SurfaceKind::Pbuffer, config, id);
    s.largest = largest;
    Ok(register_surface(s))
}

/// eglCreatePixmapSurface: no config has EGL_PIXMAP_BIT.
pub fn create_pixmap_surface(d: usize, c: *const FbConfig, pixmap: Xid, attribs: &[(c_int, c_int)]) -> Res<usize> {
    let disp = display(d, true)?;
    let config = config_of(disp, c)?;
    if config::surface_type(disp.x11()) & EGL_PIXMAP_BIT == 0 {
        return Err(EGL_BAD_MATCH);
    }
    for &(a, v) in attribs {
        common_surface_attrib(a, v)?;
    }
    if pixmap == 0 {
        return Err(EGL_BAD_NATIVE_PIXMAP);
    }
    // A GLX pixmap of the X pixmap (BadPixmap: not one; BadMatch: another depth). Its one
    // color buffer is drawn into and reaches the pixmap at glFlush/glFinish/eglWaitClient.
    let id = glx::create_drawable(disp.glx_display(), config, pixmap, Kind::Pixmap).map_err(map_failure)?;
    let mut s = new_surface(disp, d, SurfaceKind::Pixmap, config, id);
    s.render_buffer = EGL_SINGLE_BUFFER;
    Ok(register_surface(s))
}

/// A live surface of display `d` (EGL_BAD_SURFACE otherwise).
fn surface(d: usize, s: usize) -> Res<()> {
    with_reg(|r| match find_surface(r, s) {
        Some(x) if x.display == d && !x.destroyed => Ok(()),
        _ => Err(EGL_BAD_SURFACE),
    })
}

fn destroy_surface_unchecked(s: usize) {
    let info = with_reg(|r| {
        let x = find_surface_mut(r, s)?;
        x.destroyed = true;
        Some((x.gdpy, x.id, x.kind, x.bound))
    });
    let Some((gdpy, id, kind, bound)) = info else { return };
    let k = match kind {
        SurfaceKind::Window => Kind::Window,
        SurfaceKind::Pbuffer => Kind::Pbuffer,
        SurfaceKind::Pixmap => Kind::Pixmap,
    };
    // GLX frees the drawable now or when no thread has it current any more; a window whose
    // X window is already gone goes too (the error GLX gives for that is no EGL error).
    let _ = glx::destroy_drawable(gdpy as *mut Display, id, k);
    if !bound {
        with_reg(|r| r.surfaces.retain(|b| handle_of(b) != s));
    }
}

/// eglDestroySurface: at once, or when no thread has it current.
pub fn destroy_surface(d: usize, s: usize) -> Res<()> {
    display(d, true)?;
    surface(d, s)?;
    destroy_surface_unchecked(s);
    Ok(())
}

/// eglQuerySurface: Ok(None) leaves the caller's value as it is (EGL_LARGEST_PBUFFER of a
/// window, as 3.5.6 says).
pub fn query_surface(d: usize, s: usize, attr: c_int) -> Res<Option<c_int>> {
    let disp = display(d, true)?;
    surface(d, s)?;
    let (kind, config, gdpy, id, rb, sb, largest, mip) = with_reg(|r| {
        let x = find_surface(r, s).expect("checked");
        (x.kind, x.config, x.gdpy, x.id, x.render_buffer, x.swap_behavior, x.largest, x.mipmap_level)
    });
    let size = || glx::with_surface(gdpy as *mut Display, id, |g| (g.width, g.height)).unwrap_or((0, 0));
    Ok(Some(match attr {
        EGL_CONFIG_ID => config.id,
        EGL_WIDTH => size().0,
        EGL_HEIGHT => size().1,
        EGL_LARGEST_PBUFFER => {
            if kind != SurfaceKind::Pbuffer {
                return Ok(None);
            }
            largest as c_int
        }
        EGL_TEXTURE_FORMAT | EGL_TEXTURE_TARGET => EGL_NO_TEXTURE,
        EGL_MIPMAP_TEXTURE => 0,
        EGL_MIPMAP_LEVEL => mip,
        // A window's as created; a pbuffer is back-buffered, a pixmap single-buffered (3.5).
        EGL_RENDER_BUFFER => {
            if kind == SurfaceKind::Pbuffer {
                EGL_BACK_BUFFER
            } else {
                rb
            }
        }
        EGL_SWAP_BEHAVIOR => sb,
        EGL_MULTISAMPLE_RESOLVE => EGL_MULTISAMPLE_RESOLVE_DEFAULT,
        EGL_HORIZONTAL_RESOLUTION | EGL_VERTICAL_RESOLUTION | EGL_PIXEL_ASPECT_RATIO => EGL_UNKNOWN,
        EGL_GL_COLORSPACE => EGL_GL_COLORSPACE_LINEAR,
        EGL_VG_ALPHA_FORMAT => EGL_VG_ALPHA_FORMAT_NONPRE,
        EGL_VG_COLORSPACE => EGL_VG_COLORSPACE_sRGB,
        _ => {
            let _ = disp;
            return Err(EGL_BAD_ATTRIBUTE);
        }
    }))
}

/// eglSurfaceAttrib: EGL_SWAP_BEHAVIOR (both behaviors: every config has
/// EGL_SWAP_BEHAVIOR_PRESERVED_BIT), EGL_MULTISAMPLE_RESOLVE (the default only: no config
/// has EGL_MULTISAMPLE_RESOLVE_BOX_BIT), EGL_MIPMAP_LEVEL (recorded; no surface is a
/// texture).
pub fn surface_attrib(d: usize, s: usize, attr: c_int, value: c_int) -> Res<()> {
    display(d, true)?;
    surface(d, s)?;
    with_reg(|r| {
        let x = find_surface_mut(r, s).expect("checked");
        match (attr, value) {
            (EGL_SWAP_BEHAVIOR, EGL_BUFFER_DESTROYED | EGL_BUFFER_PRESERVED) => x.swap_behavior = value,
            (EGL_SWAP_BEHAVIOR, _) => return Err(EGL_BAD_PARAMETER),
            (EGL_MULTISAMPLE_RESOLVE, EGL_MULTISAMPLE_RESOLVE_DEFAULT) => {}
            (EGL_MULTISAMPLE_RESOLVE, EGL_MULTISAMPLE_RESOLVE_BOX) => return Err(EGL_BAD_MATCH),
            (EGL_MULTISAMPLE_RESOLVE, _) => return Err(EGL_BAD_PARAMETER),
            (EGL_MIPMAP_LEVEL, _) => x.mipmap_level = value,
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
        Ok(())
    })
}

/// eglBindTexImage / eglReleaseTexImage: no surface has a texture format (3.6.1).
pub fn tex_image(d: usize, s: usize, buffer: c_int) -> Res<()> {
    display(d, true)?;
    surface(d, s)?;
    if buffer != EGL_BACK_BUFFER {
        return Err(EGL_BAD_PARAMETER);
    }
    Err(EGL_BAD_MATCH)
}

// ---- Contexts ----

fn find_context(r: &Registry, c: usize) -> Option<&EglContext> {
    r.contexts.iter().map(|b| &**b).find(|x| *x as *const EglContext as usize == c)
}

fn find_context_mut(r: &mut Registry, c: usize) -> Option<&mut EglContext> {
    r.contexts.iter_mut().map(|b| &mut **b).find(|x| &**x as *const EglContext as usize == c)
}

/// A live context of display `d` (EGL_BAD_CONTEXT otherwise).
fn context(d: usize, c: usize) -> Res<()> {
    with_reg(|r| match find_context(r, c) {
        Some(x) if x.display == d && !x.destroyed => Ok(()),
        _ => Err(EGL_BAD_CONTEXT),
    })
}

/// eglBindAPI: EGL_OPENGL_API and EGL_OPENGL_ES_API (EGL_BAD_PARAMETER for OpenVG).
pub fn bind_api(api: c_int) -> Res<()> {
    if api == EGL_OPENGL_API || api == EGL_OPENGL_ES_API {
        API.with(|a| a.set(api));
        Ok(())
    } else {
        Err(EGL_BAD_PARAMETER)
    }
}

pub fn query_api() -> c_int {
    API.with(Cell::get)
}

/// eglCreateContext with EGL 1.5's and EGL_KHR_create_context's attributes. An OpenGL
/// context of any version 1.0-2.1 (compatibility profile, or no profile, which is all a
/// version below 3.2 has) is created as OpenGL 1.5 compatibility, which is what softgl is
/// (Mesa gives such programs a compatibility context of its highest version); the debug
/// flag is accepted and changes nothing. EGL_BAD_MATCH for versions 3.0 and above,
/// forward-compatible contexts (3.0 and above only), robust access and lose-on-reset, none
/// of which exist here, and for a version no OpenGL has; EGL_BAD_ATTRIBUTE for an unknown
/// attribute or flag bit.
pub fn create_context(d: usize, c: *const FbConfig, share: usize, attribs: &[(c_int, c_int)]) -> Res<usize> {
    let disp = display(d, true)?;
    if query_api() == EGL_NONE {
        return Err(EGL_BAD_MATCH);
    }
    let config = config_of(disp, c)?;
    let share_glx = if share == 0 {
        std::ptr::null_mut()
    } else {
        context(d, share).map_err(|_| EGL_BAD_CONTEXT)?;
        let (g, api) =
            with_reg(|r| find_context(r, share).map(|x| (x.glx as GLXContext, x.api))).ok_or(EGL_BAD_CONTEXT)?;
        // Objects are shared only within one client API (EGL 1.5 3.7.1: "share_context
        // ... of the same client API type").
        if api != query_api() {
            return Err(EGL_BAD_CONTEXT);
        }
        g
    };
    let es = query_api() == EGL_OPENGL_ES_API;
    // Unset, the version is 1.0 (KHR_create_context's defaults; for OpenGL ES the client
    // version 1).
    let (mut major, mut minor, mut flags, mut profile) = (1, 0, 0, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT);
    let mut reset = EGL_NO_RESET_NOTIFICATION;
    for &(a, v) in attribs {
        match a {
            EGL_CONTEXT_MAJOR_VERSION => major = v,
            EGL_CONTEXT_MINOR_VERSION => minor = v,
            // KHR_create_context: the forward-compatible and robust-access flags are OpenGL's
            // only; for an OpenGL ES context any bit but the debug one is EGL_BAD_ATTRIBUTE
            // (as Mesa, which takes the debug bit there, as EGL 1.5's EGL_CONTEXT_OPENGL_DEBUG).
            EGL_CONTEXT_FLAGS_KHR if es && v & !EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR != 0 => return Err(EGL_BAD_ATTRIBUTE),
            EGL_CONTEXT_FLAGS_KHR => {
                let known = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR
                    | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR
                    | EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR;
                if v & !known != 0 {
                    return Err(EGL_BAD_ATTRIBUTE);
                }
                flags = v;
            }
            // The profile and forward compatibility are desktop OpenGL's (KHR_create_context:
            // EGL_BAD_ATTRIBUTE for another API, as Mesa).
            EGL_CONTEXT_OPENGL_PROFILE_MASK | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE if es => {
                return Err(EGL_BAD_ATTRIBUTE)
            }
            EGL_CONTEXT_OPENGL_PROFILE_MASK => profile = v,
            EGL_CONTEXT_OPENGL_DEBUG => set_flag(&mut flags, EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR, v)?,
            EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE => {
                set_flag(&mut flags, EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR, v)?
            }
            EGL_CONTEXT_OPENGL_ROBUST_ACCESS => set_flag(&mut flags, EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR, v)?,
            EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY => match v {
                EGL_NO_RESET_NOTIFICATION | EGL_LOSE_CONTEXT_ON_RESET => reset = v,
                _ => return Err(EGL_BAD_ATTRIBUTE),
            },
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
    }
    if es {
        return create_es_context(d, config, share_glx, major, minor, flags);
    }
    let defined = match major {
        1 => (0..=5).contains(&minor),
        2 => (0..=1).contains(&minor),
        3 => (0..=3).contains(&minor),
        4 => (0..=6).contains(&minor),
        _ => false,
    };
    // A profile mask counts from 3.2 on (below it is ignored, KHR_create_context); from
    // there softgl would need 3.2 anyway. 2.0 and later are versions softgl cannot give:
    // the context returned must be backward compatible with the one asked for (3.7.1), and
    // a 1.5 context is not a 2.0 one (piglit's egl-create-context-verify-gl-flavor and
    // -default-minor-version-gl fail such a context and skip on EGL_BAD_MATCH).
    let _ = profile;
    if !defined || major >= 2 {
        return Err(EGL_BAD_MATCH);
    }
    if flags & (EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR | EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR) != 0
        || reset != EGL_NO_RESET_NOTIFICATION
    {
        return Err(EGL_BAD_MATCH);
    }
    let g = glx::create_context(config, share_glx, gconfig::GLX_RGBA_TYPE).map_err(map_failure)?;
    register_context(d, config, g, major, EGL_OPENGL_API)
}

fn register_context(d: usize, config: &'static FbConfig, g: GLXContext, major: c_int, api: c_int) -> Res<usize> {
    let b = Box::new(EglContext {
        display: d,
        config,
        glx: g as usize,
        major,
        api,
        bound: false,
        surface: 0,
        destroyed: false,
    });
    let p = &*b as *const EglContext as usize;
    with_reg(|r| r.contexts.push(b));
    Ok(p)
}

/// An OpenGL ES context: EGL_CONTEXT_CLIENT_VERSION (EGL_CONTEXT_MAJOR_VERSION) 1 (also
/// when unset), with minor version 0 or 1, makes an OpenGL ES 1.1 common profile
/// context (1.0 programs run on 1.1, as on Mesa); ES 2 and 3 are EGL_BAD_MATCH, a version
/// softgl cannot create (3.7.1); the debug flag is accepted, robust access is EGL_BAD_MATCH
/// as for OpenGL.
fn create_es_context(
    d: usize,
    config: &'static FbConfig,
    share: GLXContext,
    major: c_int,
    minor: c_int,
    flags: c_int,
) -> Res<usize> {
    // An explicit client version 0 is none (EGL_BAD_MATCH, as Mesa and piglit's
    // egl-create-context-invalid-gl-version); unset, it is 1.
    if major != 1 || !(0..=1).contains(&minor) {
        return Err(EGL_BAD_MATCH);
    }
    if flags & !EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR != 0 {
        return Err(EGL_BAD_MATCH);
    }
    let g = glx::create_context(config, share, gconfig::GLX_RGBA_TYPE).map_err(map_failure)?;
    glx::set_api(g, crate::context::Api::Es1);
    register_context(d, config, g, major, EGL_OPENGL_ES_API)
}

fn set_flag(flags: &mut c_int, bit: c_int, v: c_int) -> Res<()> {
    match v {
        0 => *flags &= !bit,
        1 => *flags |= bit,
        _ => return Err(EGL_BAD_ATTRIBUTE),
    }
    Ok(())
}

fn destroy_context_unchecked(c: usize) -> Res<()> {
    let info = with_reg(|r| {
        let x = find_context_mut(r, c)?;
        x.destroyed = true;
        Some((x.glx, x.bound))
    });
    let Some((g, bound)) = info else { return Ok(()) };
    // GLX frees it now or when it is released.
    glx::destroy_context(g as GLXContext).map_err(map_failure)?;
    if !bound {
        with_reg(|r| r.contexts.retain(|b| handle_of(b) != c));
    }
    Ok(())
}

/// eglDestroyContext: at once, or when no thread has it current.
pub fn destroy_context(d: usize, c: usize) -> Res<()> {
    display(d, true)?;
    context(d, c)?;
    destroy_context_unchecked(c)
}

/// eglQueryContext.
pub fn query_context(d: usize, c: usize, attr: c_int) -> Res<c_int> {
    display(d, true)?;
    context(d, c)?;
    with_reg(|r| {
        let x = find_context(r, c).expect("checked");
        Ok(match attr {
            EGL_CONFIG_ID => x.config.id,
            EGL_CONTEXT_CLIENT_TYPE => x.api,
            EGL_CONTEXT_CLIENT_VERSION => x.major,
            // The buffer drawn into: the back one of any surface; none without one.
            EGL_RENDER_BUFFER => {
                if x.surface != 0 && find_surface(r, x.surface).is_some() {
                    EGL_BACK_BUFFER
                } else {
                    EGL_NONE
                }
            }
            _ => return Err(EGL_BAD_ATTRIBUTE),
        })
    })
}

// ---- Current context ----

/// Free what the thread no longer has current and was destroyed meanwhile.
fn release_handles(ctx: usize, surfs: &[usize]) {
    with_reg(|r| {
        if let Some(x) = find_context_mut(r, ctx) {
            x.bound = false;
            if x.destroyed {
                r.contexts.retain(|b| handle_of(b) != ctx);
            }
        }
        for &s in surfs {
            if let Some(x) = find_surface_mut(r, s) {
                x.bound = false;
                if x.destroyed {
                    r.surfaces.retain(|b| handle_of(b) != s);
                }
            }
        }
    });
}

/// eglMakeCurrent (3.7.3), with EGL_KHR_surfaceless_context: a context with no surfaces.
pub fn make_current(d: usize, draw: usize, read: usize, ctx: usize) -> Res<()> {
    let disp = display(d, false)?;
    let release = ctx == 0 && draw == 0 && read == 0;
    if !release && !disp.state().initialized {
        return Err(EGL_NOT_INITIALIZED);
    }
    if ctx == 0 {
        if draw != 0 || read != 0 {
            return Err(EGL_BAD_MATCH);
        }
        return release_current();
    }
    context(d, ctx)?;
    if draw != 0 {
        surface(d, draw)?;
    }
    if read != 0 {
        surface(d, read)?;
    }
    if (draw == 0) != (read == 0) || draw != read {
        return Err(EGL_BAD_MATCH);
    }
    let (cur_ctx, cur_draw, _) = CURRENT.with(Cell::get);
    let (g, info) = with_reg(|r| {
        let x = find_context(r, ctx).expect("checked");
        let info = (draw != 0).then(|| {
            let s = find_surface(r, draw).expect("checked");
            (s.gdpy, s.id, s.kind, s.bound)
        });
        (if x.bound && cur_ctx != ctx { None } else { Some(x.glx as GLXContext) }, info)
    });
    // Current in another thread: the context or the surface.
    let g = g.ok_or(EGL_BAD_ACCESS)?;
    if info.is_some_and(|i| i.3) && cur_draw != draw {
        return Err(EGL_BAD_ACCESS);
    }
    match info {
        None => glx::make_current_surfaceless(g).map_err(map_failure)?,
        Some((gdpy, id, kind, _)) => {
            let r = if disp.x11() {
                glx::make_current(gdpy as *mut Display, id, id, g)
            } else {
                glx::bind_current(gdpy as *mut Display, id, id, g)
            };
            r.map_err(|f| match (kind, map_failure(f)) {
                (SurfaceKind::Pbuffer, EGL_BAD_NATIVE_WINDOW) => EGL_BAD_SURFACE,
                (_, e) => e,
            })?;
        }
    }
    with_reg(|r| {
        if let Some(x) = find_context_mut(r, ctx) {
            x.bound = true;
            x.surface = draw;
        }
        if let Some(s) = find_surface_mut(r, draw) {
            s.bound = true;
        }
    });
    let old: Vec<usize> = [cur_draw].into_iter().filter(|&s| s != 0 && s != draw).collect();
    if cur_ctx != ctx && cur_ctx != 0 {
        release_handles(cur_ctx, &old);
    } else {
        release_handles(0, &old);
    }
    CURRENT.with(|c| c.set((ctx, draw, read)));
    Ok(())
}

fn release_current() -> Res<()> {
    let (ctx, draw, _) = CURRENT.with(Cell::get);
    if ctx == 0 {
        return Ok(());
    }
    glx::bind_current(std::ptr::null_mut(), 0, 0, std::ptr::null_mut()).map_err(map_failure)?;
    release_handles(ctx, &[draw]);
    CURRENT.with(|c| c.set((0, 0, 0)));
    Ok(())
}

/// eglGetCurrentContext / eglGetCurrentSurface(EGL_DRAW / EGL_READ) / eglGetCurrentDisplay.
pub fn current() -> (usize, usize, usize) {
    CURRENT.with(Cell::get)
}

pub fn current_display() -> usize {
    let (c, _, _) = current();
    if c == 0 {
        return 0;
    }
    with_reg(|r| find_context(r, c).map_or(0, |x| x.display))
}

/// eglReleaseThread: release the current context, and the thread's API and error go back
/// to their initial values.
pub fn release_thread() -> Res<()> {
    release_current()?;
    API.with(|a| a.set(EGL_OPENGL_ES_API));
    Ok(())
}

/// eglSwapBuffers: the back buffer of a window surface to its X window (as glXSwapBuffers);
/// nothing for a pbuffer. EGL_BAD_SURFACE if `s` is not the calling thread's current draw
/// surface (EGL 1.5, 3.10.1).
pub fn swap_buffers(d: usize, s: usize) -> Res<()> {
    display(d, true)?;
    surface(d, s)?;
    let (ctx, draw, _) = current();
    if ctx == 0 || draw != s {
        return Err(EGL_BAD_SURFACE);
    }
    let (gdpy, id, kind) = with_reg(|r| {
        let x = find_surface(r, s).expect("checked");
        (x.gdpy, x.id, x.kind)
    });
    // No effect on a pbuffer or pixmap surface (3.10.1).
    if kind != SurfaceKind::Window {
        return Ok(());
    }
    glx::swap_buffers(gdpy as *mut Display, id).map_err(map_failure)
}

/// eglSwapInterval: the interval is clamped to the configs' [EGL_MIN_SWAP_INTERVAL,
/// EGL_MAX_SWAP_INTERVAL] = [0, 0] (3.10.3), which is what presentation does anyway: it
/// never waits for a vertical blank.
pub fn swap_interval(d: usize, _interval: c_int) -> Res<()> {
    display(d, true)?;
    let (ctx, draw, _) = current();
    if ctx == 0 {
        return Err(EGL_BAD_CONTEXT);
    }
    if draw == 0 {
        return Err(EGL_BAD_SURFACE);
    }
    Ok(())
}

/// eglWaitClient / eglWaitGL: finish the current context's rendering (and show the front
/// buffer as glFinish does).
pub fn wait_client() -> Res<()> {
    if current().0 == 0 {
        return Ok(());
    }
    crate::capi::with_ctx(|c| c.finish());
    glx::after_flush();
    Ok(())
}

/// eglWaitNative(EGL_CORE_NATIVE_ENGINE): XSync on the current X11 display.
pub fn wait_native(engine: c_int) -> Res<()> {
    if engine != EGL_CORE_NATIVE_ENGINE {
        return Err(EGL_BAD_PARAMETER);
    }
    let d = current_display();
    if d == 0 {
        return Ok(());
    }
    let disp = display(d, false)?;
    let x = disp.state().x;
    if let (true, Some(xl)) = (x != 0, xlib()) {
        // SAFETY: the display's live X connection.
        unsafe { (xl.sync)(x as *mut Display, 0) };
    }
    Ok(())
}

// ---- Sync objects (EGL 1.5 core: fence syncs) ----

/// eglCreateSync(EGL_SYNC_FENCE): the fence is signaled once the commands before it are
/// complete; softgl completes them here (glFinish), so the sync is created signaled.
pub fn create_sync(d: usize, ty: c_int, attribs: &[(isize, isize)]) -> Res<usize> {
    display(d, true)?;
    if ty != EGL_SYNC_FENCE {
        return Err(EGL_BAD_PARAMETER);
    }
    if !attribs.is_empty() {
        return Err(EGL_BAD_ATTRIBUTE);
    }
    if current().0 == 0 || current_display() != d {
        return Err(EGL_BAD_MATCH);
    }
    crate::capi::with_ctx(|c| c.finish());
    let b = Box::new(Sync { display: d });
    let p = &*b as *const Sync as usize;
    with_reg(|r| r.syncs.push(b));
    Ok(p)
}

fn sync(d: usize, s: usize) -> Res<()> {
    display(d, true)?;
    with_reg(|r| r.syncs.iter().any(|b| handle_of(b) == s && b.display == d)).then_some(()).ok_or(EGL_BAD_PARAMETER)
}

pub fn destroy_sync(d: usize, s: usize) -> Res<()> {
    sync(d, s)?;
    with_reg(|r| r.syncs.retain(|b| handle_of(b) != s));
    Ok(())
}

/// eglClientWaitSync: always satisfied (every sync is signaled).
pub fn client_wait_sync(d: usize, s: usize) -> Res<c_int> {
    sync(d, s)?;
    Ok(EGL_CONDITION_SATISFIED)
}

/// eglWaitSync: nothing to wait for on the server side either.
pub fn wait_sync(d: usize, s: usize, flags: c_int) -> Res<()> {
    sync(d, s)?;
    if flags != 0 {
        return Err(EGL_BAD_PARAMETER);
    }
    if current().0 == 0 {
        return Err(EGL_BAD_MATCH);
    }
    Ok(())
}

pub fn sync_attrib(d: usize, s: usize, attr: c_int) -> Res<isize> {
    sync(d, s)?;
    Ok(match attr {
        EGL_SYNC_TYPE => EGL_SYNC_FENCE as isize,
        EGL_SYNC_STATUS => EGL_SIGNALED as isize,
        EGL_SYNC_CONDITION => EGL_SYNC_PRIOR_COMMANDS_COMPLETE as isize,
        _ => return Err(EGL_BAD_ATTRIBUTE),
    })
}

/// eglCreateImage / eglDestroyImage: no image target is supported (no EGL_KHR_image_base).
pub fn create_image(d: usize) -> Res<usize> {
    display(d, true)?;
    Err(EGL_BAD_PARAMETER)
}

/// eglCopyBuffers: surface `s`'s color buffer into X pixmap `pixmap` (3.9.2): the
/// context current on the surface is finished first; EGL_BAD_NATIVE_PIXMAP for no pixmap
/// (or a display without X), EGL_BAD_MATCH for a pixmap of another depth.
pub fn copy_buffers(d: usize, s: usize, pixmap: Xid) -> Res<()> {
    let disp = display(d, true)?;
    surface(d, s)?;
    if !disp.x11() || pixmap == 0 {
        return Err(EGL_BAD_NATIVE_PIXMAP);
    }
    let (gdpy, id) = with_reg(|r| {
        let x = find_surface(r, s).expect("checked");
        (x.gdpy, x.id)
    });
    glx::copy_to_pixmap(gdpy as *mut Display, id, pixmap).map_err(map_failure)
}

/// eglCreatePbufferFromClientBuffer: only OpenVG buffers exist for it, and no OpenVG.
pub fn pbuffer_from_client_buffer(d: usize, c: *const FbConfig) -> Res<usize> {
    let disp = display(d, true)?;
    config_of(disp, c)?;
    Err(EGL_BAD_PARAMETER)
}
