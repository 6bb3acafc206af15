//! GLX 1.4 direct rendering into X windows, pixmaps and pbuffers (the entry points are in
//! `capi/glx.rs`). A GLX context wraps an OSMesa context (`capi::osmesa::Handle`, so every
//! gl* call finds it through the same thread-local slot); a GLX drawable is a `Surface`,
//! which owns the drawable's buffers: front and (for a double-buffered window or pbuffer)
//! back color, depth, stencil and accumulation, a shared `Framebuffer` that every context
//! made current on the drawable draws into through a handle of its own
//! (`framebuffer/shared.rs`). glXSwapBuffers copies the back buffer into the shown image
//! (the visual's pixel layout, rows top-down) and sends it to the window with XPutImage;
//! glFlush/glFinish do the same with the front buffer of a single-buffered window or a
//! pixmap, and of a double-buffered window when something was drawn into its front buffer.
//! After a swap the front buffer's content is the shown image. The window size is read with
//! XGetGeometry at make-current, at glViewport and at each swap; a new size gives the
//! drawable new buffers (contents undefined), which each context bound to it takes at its
//! next make-current, glViewport or swap. Xlib is loaded at run time (`xlib.rs`); without it
//! every GLX call fails.
//!
//! Once exit() has begun on one thread, other threads block at their next X error trap
//! instead of calling Xlib (whose destructor frees its global lock): see `on_exit`.
//!
//! Limits: the read drawable of glXMakeContextCurrent is recorded but reads come from the
//! draw drawable; no MIT-SHM; pbuffers are never clobbered (no GLX_PbufferClobber events).

pub mod config;
pub mod error;
pub mod renderer;
pub mod shm;
pub mod xfont;
pub mod xlib;

use crate::capi::osmesa::OSMesaMakeCurrent;
use crate::capi::osmesa::{
    make_current_shared, make_current_surfaceless as make_current_surfaceless_handle, OSMesaContext,
    OSMesaCreateContextExt, OSMesaDestroyContext,
};
use crate::capi::{current_handle, with_ctx};
use crate::framebuffer::copy_out::Drawable;
use crate::framebuffer::shared::{FbShare, Shown};
use crate::framebuffer::{depth_storage_bits, ColorBuffer, Framebuffer};
use crate::gl::*;
use config::{FbConfig, ACCUM_BITS, DEPTH_BITS, STENCIL_BITS};
use error::{Failure, BAD_ACCESS, BAD_ALLOC, BAD_MATCH, BAD_PIXMAP, BAD_WINDOW};
use error::{GLX_BAD_CONTEXT, GLX_BAD_DRAWABLE, GLX_BAD_PBUFFER, GLX_BAD_PIXMAP, GLX_BAD_WINDOW};
use std::cell::Cell;
use std::collections::HashMap;
use std::ffi::{c_int, c_uint, c_ulong, c_void};
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Mutex, MutexGuard};
use xlib::{xlib, Display, XVisualInfo, Xid};

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

// ---- X errors ----

static TRAPPED: AtomicBool = AtomicBool::new(false);
static TRAP_LOCK: Mutex<()> = Mutex::new(());

unsafe extern "C" fn on_x_error(_: *mut Display, _: *mut xlib::XErrorEvent) -> c_int {
    TRAPPED.store(true, Ordering::SeqCst);
    0
}

thread_local! {
    /// Set by `on_exit` on the thread that called exit().
    static EXIT_THREAD: Cell<bool> = const { Cell::new(false) };
}

/// Registered with atexit() when GLX first loads Xlib. exit() runs atexit handlers before
/// the shared libraries' destructors, and libX11's destructor frees the global lock that
/// XSetErrorHandler takes: a second thread inside `trap_errors` (glXMakeCurrent during
/// another thread's exit(), as piglit's glx-multithread tests do) would then lock freed
/// memory. Holding TRAP_LOCK from here to the end of the process keeps other threads out.
extern "C" fn on_exit() {
    EXIT_THREAD.with(|t| t.set(true));
    // Wait for a thread inside trap_errors to leave it; bounded, because exit() may come
    // from an X I/O error handler called inside this thread's own trap_errors.
    for _ in 0..2000 {
        match TRAP_LOCK.try_lock() {
            Ok(g) => return std::mem::forget(g),
            Err(std::sync::TryLockError::Poisoned(e)) => return std::mem::forget(e.into_inner()),
            Err(std::sync::TryLockError::WouldBlock) => std::thread::sleep(std::time::Duration::from_micros(500)),
        }
    }
}

/// Registers `on_exit` once; called where GLX first needs Xlib.
fn guard_exit() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    // SAFETY: atexit with a function that never unwinds (it only locks and sleeps).
    ONCE.call_once(|| unsafe {
        libc::atexit(on_exit);
    });
}

/// Run `f` (X requests on `dpy` whose errors must not reach the application's handler,
/// whose default exits) and report whether an X error arrived. Earlier requests are synced
/// first so their errors still go to the application.
fn trap_errors<R>(dpy: *mut Display, f: impl FnOnce() -> R) -> (R, bool) {
    let x = xlib().expect("trap_errors needs Xlib");
    guard_exit();
    // Once exit() has begun, only the exiting thread may go on (its atexit handlers still
    // run before libX11's destructors); any other thread waits here until the process ends.
    let _g = (!EXIT_THREAD.with(Cell::get)).then(|| lock(&TRAP_LOCK));
    // SAFETY: a live Display from the caller; the handler is restored before returning.
    unsafe {
        (x.sync)(dpy, 0);
        TRAPPED.store(false, Ordering::SeqCst);
        let old = (x.set_error_handler)(Some(on_x_error));
        let r = f();
        (x.sync)(dpy, 0);
        (x.set_error_handler)(old);
        (r, TRAPPED.load(Ordering::SeqCst))
    }
}

/// Width, height and depth of an X drawable, or None if it is not one.
fn geometry(dpy: *mut Display, d: Xid) -> Option<(i32, i32, i32)> {
    let x = xlib()?;
    let (mut root, mut px, mut py) = (0, 0, 0);
    let (mut w, mut h, mut bw, mut depth): (c_uint, c_uint, c_uint, c_uint) = (0, 0, 0, 0);
    let (status, err) = trap_errors(dpy, || {
        // SAFETY: out-pointers to locals; errors are trapped.
        unsafe { (x.get_geometry)(dpy, d, &mut root, &mut px, &mut py, &mut w, &mut h, &mut bw, &mut depth) }
    });
    (status != 0 && !err).then_some((w as i32, h as i32, depth as i32))
}

/// Whether `d` is a window (XQueryTree fails on pixmaps).
/// eglCopyBuffers: the color buffer surface `draw` is drawn through (the back buffer of a
/// double-buffered one) into X pixmap `p`, after finishing the current context's rendering
/// into it. BadPixmap if `p` is no pixmap, BadMatch if its depth is not the config's.
pub(crate) fn copy_to_pixmap(dpy: *mut Display, draw: Xid, p: Xid) -> Result<(), Failure> {
    if dpy.is_null() || xlib().is_none() {
        return Err(Failure::core(BAD_PIXMAP, p));
    }
    let Some(depth) = pixmap_depth(dpy, p) else { return Err(Failure::core(BAD_PIXMAP, p)) };
    let cur = current();
    if !cur.ctx.is_null() && cur.dpy == dpy && cur.draw == draw {
        with_ctx(|c| c.finish());
    }
    let mut g = surfaces();
    let Some(s) = g.as_mut().and_then(|m| m.get_mut(&(dpy as usize, draw))) else {
        return Err(Failure::glx(GLX_BAD_DRAWABLE, draw));
    };
    if depth != s.config.depth {
        return Err(Failure::core(BAD_MATCH, p));
    }
    // Buffers are made at the first make-current: before it nothing was drawn to copy.
    let Some(fb) = s.fb.as_mut() else { return Ok(()) };
    let Some(share) = fb.share.clone() else { return Ok(()) };
    let b = if fb.back.is_some() { ColorBuffer::Back } else { ColorBuffer::Front };
    let Some(mut image) = share.snapshot(fb, b) else { return Err(Failure::core(BAD_ALLOC, p)) };
    let config = s.config;
    drop(g);
    let mut gc = 0usize;
    let _ = trap_errors(dpy, || put_image(dpy, p, depth, config, &mut gc, None, &mut image));
    if gc != 0 {
        if let Some(x) = xlib() {
            // SAFETY: the GC `put_image` created on this display.
            unsafe { (x.free_gc)(dpy, gc as xlib::Gc) };
        }
    }
    Ok(())
}

/// The depth of X pixmap `p`, or None if it is not one.
pub(crate) fn pixmap_depth(dpy: *mut Display, p: Xid) -> Option<i32> {
    let (_, _, depth) = geometry(dpy, p)?;
    (!is_window(dpy, p)).then_some(depth)
}

fn is_window(dpy: *mut Display, d: Xid) -> bool {
    let Some(x) = xlib() else { return false };
    let (mut root, mut parent, mut children, mut n): (Xid, Xid, *mut Xid, c_uint) = (0, 0, std::ptr::null_mut(), 0);
    let (status, err) = trap_errors(dpy, || {
        // SAFETY: out-pointers to locals; errors are trapped.
        unsafe { (x.query_tree)(dpy, d, &mut root, &mut parent, &mut children, &mut n) }
    });
    if !children.is_null() {
        // SAFETY: the child list XQueryTree allocated.
        unsafe { (x.free)(children.cast()) };
    }
    status != 0 && !err
}

// ---- Drawables ----

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Kind {
    /// An X window used directly with glXMakeCurrent (GLX 1.0-1.2).
    ImplicitWindow,
    /// glXCreateWindow.
    Window,
    /// glXCreatePixmap / glXCreateGLXPixmap.
    Pixmap,
    /// glXCreatePbuffer: our image only.
    Pbuffer,
}

pub struct Surface {
    pub kind: Kind,
    /// The X drawable (the window, or the X pixmap of a GLX pixmap; 0 for a pbuffer).
    pub x: Xid,
    /// Its depth, which the image sent to it has (the config's, or for a window used
    /// directly, the window's).
    depth: c_int,
    pub config: &'static FbConfig,
    pub width: i32,
    pub height: i32,
    /// The drawable's buffers (shared with the contexts drawing into them), made at the
    /// first make-current and remade when the size changes.
    fb: Option<Framebuffer>,
    gc: usize,
    /// A window's MIT-SHM segment for presenting (shm.rs), made at the first swap and remade
    /// when the size changes; `shm_off` once the display refused one (then XPutImage).
    shm: Option<shm::ShmImage>,
    shm_off: bool,
    pub event_mask: c_ulong,
    /// Threads that have this surface as their draw drawable.
    bound: u32,
    destroyed: bool,
    pub preserved: bool,
    pub largest: bool,
}

type Key = (usize, Xid);
static SURFACES: Mutex<Option<HashMap<Key, Surface>>> = Mutex::new(None);

fn surfaces() -> MutexGuard<'static, Option<HashMap<Key, Surface>>> {
    let mut g = lock(&SURFACES);
    if g.is_none() {
        *g = Some(HashMap::new());
    }
    g
}

fn new_surface(kind: Kind, x: Xid, config: &'static FbConfig, width: i32, height: i32) -> Surface {
    Surface {
        kind,
        x,
        depth: config.depth,
        config,
        width,
        height,
        fb: None,
        gc: 0,
        shm: None,
        shm_off: false,
        event_mask: 0,
        bound: 0,
        destroyed: false,
        preserved: true,
        largest: false,
    }
}

fn free_surface(dpy: *mut Display, mut s: Surface) {
    if let Some(shm) = s.shm.take() {
        shm.free(dpy, |f| trap_errors(dpy, f).1);
    }
    if s.gc != 0 {
        if let Some(x) = xlib() {
            // SAFETY: the GC was created on this display by `present`.
            unsafe { (x.free_gc)(dpy, s.gc as xlib::Gc) };
        }
    }
}

/// The drawable's buffers at w x h: a back buffer for a double-buffered window or pbuffer
/// (pixmaps are single-buffered), and what the config has of the rest (with a multisample
/// config, sample planes of color, depth and stencil).
fn new_framebuffer(config: &FbConfig, kind: Kind, w: i32, h: i32) -> Option<Framebuffer> {
    let layout = Drawable {
        buffer: std::ptr::null_mut(),
        format: config.format,
        ty: GL_UNSIGNED_BYTE,
        width: w,
        height: h,
        row_length: 0,
        y_up: false,
    };
    let fb = Framebuffer::with_planes(
        w,
        h,
        layout.color_kind(),
        depth_storage_bits(DEPTH_BITS),
        STENCIL_BITS > 0,
        ACCUM_BITS > 0,
        config.samples.max(1) as u32,
    )?;
    let fb = if config.double && kind != Kind::Pixmap { fb.with_back_buffer()? } else { fb };
    Some(fb.into_shared(FbShare::new(w, h, config.format)?))
}

/// Show color buffer `b` of the surface: copy it into the shown image (`FbShare::show`) and
/// send that to the X drawable (a pbuffer has none). X errors are trapped: the X window may
/// have been destroyed while still current (as piglit's visual iterations do), which is no
/// error of the application's GL calls.
fn present(dpy: *mut Display, s: &mut Surface, b: ColorBuffer) {
    let Some(fb) = s.fb.as_mut() else { return };
    let Some(share) = fb.share.clone() else { return };
    let mut shown = share.show(fb, b);
    if s.kind == Kind::Pbuffer || xlib().is_none() {
        return;
    }
    if matches!(s.kind, Kind::Window | Kind::ImplicitWindow)
        && !s.shm_off
        && !s.shm.as_ref().is_some_and(|m| (m.width, m.height) == (shown.width, shown.height))
    {
        if let Some(old) = s.shm.take() {
            old.free(dpy, |f| trap_errors(dpy, f).1);
        }
        s.shm = shm::ShmImage::new(dpy, shown.width, shown.height, |f| trap_errors(dpy, f).1);
        s.shm_off = s.shm.is_none();
    }
    let (d, depth, config, gc, shm) = (s.x, s.depth, s.config, &mut s.gc, s.shm.as_mut());
    let _ = trap_errors(dpy, || put_image(dpy, d, depth, config, gc, shm, &mut shown));
}

/// Send the shown image to `d`: through the MIT-SHM segment when there is one, else through
/// the socket (XPutImage). Runs inside an error trap, whose closing XSync also means the
/// server has read the segment before the next frame overwrites it.
fn put_image(
    dpy: *mut Display,
    d: Xid,
    depth: c_int,
    config: &FbConfig,
    gc: &mut usize,
    shm: Option<&mut shm::ShmImage>,
    shown: &mut Shown,
) {
    let Some(x) = xlib() else { return };
    if shown.image.len() != shown.width as usize * shown.height as usize * 4 || shown.image.is_empty() {
        return;
    }
    // SAFETY: the XImage describes the image exactly (width*height 32-bit pixels, rows of
    // width*4 bytes, least significant byte first), which outlives the XPutImage call; the
    // GC is created on `d`'s display for drawables of its depth.
    unsafe {
        if *gc == 0 {
            *gc = (x.create_gc)(dpy, d, 0, std::ptr::null_mut()) as usize;
            if *gc == 0 {
                return;
            }
        }
        let mut img = xlib::XImage {
            width: shown.width,
            height: shown.height,
            xoffset: 0,
            format: xlib::Z_PIXMAP,
            data: shown.image.as_mut_ptr().cast(),
            byte_order: xlib::LSB_FIRST,
            bitmap_unit: 32,
            bitmap_bit_order: xlib::LSB_FIRST,
            bitmap_pad: 32,
            depth,
            bytes_per_line: shown.width * 4,
            bits_per_pixel: 32,
            red_mask: config.red_mask,
            green_mask: config.green_mask,
            blue_mask: config.blue_mask,
            obdata: std::ptr::null_mut(),
            funcs: [std::ptr::null_mut(); 6],
        };
        if (x.init_image)(&mut img) == 0 {
            return;
        }
        if let Some(shm) = shm {
            if shm.put(dpy, d, *gc as xlib::Gc, &shown.image, &img) {
                return;
            }
        }
        (x.put_image)(dpy, d, *gc as xlib::Gc, &mut img, 0, 0, 0, 0, shown.width as c_uint, shown.height as c_uint);
    }
}

// ---- Contexts ----

pub struct GlxContext {
    pub handle: OSMesaContext,
    pub config: &'static FbConfig,
    pub render_type: c_int,
    state: Mutex<CtxState>,
}

#[derive(Default)]
struct CtxState {
    /// Current in some thread.
    bound: bool,
    /// glXDestroyContext while current: destroy on release.
    destroy_pending: bool,
}

pub type GLXContext = *mut GlxContext;

static CONTEXTS: Mutex<Vec<usize>> = Mutex::new(Vec::new());

pub(crate) fn is_live(c: GLXContext) -> bool {
    !c.is_null() && lock(&CONTEXTS).contains(&(c as usize))
}

/// A new context for `config`, sharing display lists and textures with `share` if non-null
/// (GLXBadContext if that is not a context).
pub(crate) fn create_context(
    config: &'static FbConfig,
    share: GLXContext,
    render_type: c_int,
) -> Result<GLXContext, Failure> {
    if !share.is_null() && !is_live(share) {
        return Err(Failure::glx(GLX_BAD_CONTEXT, 0));
    }
    // SAFETY: `share` is live (checked); its handle is read only.
    let share_h = if share.is_null() { std::ptr::null_mut() } else { unsafe { (*share).handle } };
    // SAFETY: `share_h` is NULL or the handle of a live context.
    let h = unsafe { OSMesaCreateContextExt(config.format, DEPTH_BITS, STENCIL_BITS, ACCUM_BITS, share_h) };
    if h.is_null() {
        return Err(Failure::core(BAD_ALLOC, 0));
    }
    if config.double {
        // GL_DRAW_BUFFER and GL_READ_BUFFER start as GL_BACK in a double-buffered context
        // (4.2.1, 4.3.2).
        // SAFETY: just created, current nowhere.
        let ctx = unsafe { &mut (*h).ctx };
        ctx.color_mut().draw_buffer = GL_BACK;
        *ctx.read_buffer_mut() = GL_BACK;
    }
    let c = Box::into_raw(Box::new(GlxContext { handle: h, config, render_type, state: Mutex::default() }));
    lock(&CONTEXTS).push(c as usize);
    Ok(c)
}

/// Make a context just created (current nowhere) one of another client API (EGL's OpenGL
/// ES contexts are GLX contexts of `Api::Es1`).
pub(crate) fn set_api(c: GLXContext, api: crate::context::Api) {
    if is_live(c) {
        // SAFETY: live (checked) and just created by the caller, so no thread uses it.
        unsafe { (*(*c).handle).ctx.api = api };
    }
}

/// Free a context that is current nowhere.
fn free_context(c: GLXContext) {
    lock(&CONTEXTS).retain(|&p| p != c as usize);
    // SAFETY: `c` came from Box::into_raw in create_context and was just removed from the
    // live list, so it is freed once; its handle is current nowhere.
    unsafe {
        OSMesaDestroyContext((*c).handle);
        drop(Box::from_raw(c));
    }
}

/// glXDestroyContext (GLXBadContext for a pointer that is not a context; NULL is ignored).
pub(crate) fn destroy_context(c: GLXContext) -> Result<(), Failure> {
    if c.is_null() {
        return Ok(());
    }
    if !is_live(c) {
        return Err(Failure::glx(GLX_BAD_CONTEXT, 0));
    }
    // SAFETY: live (checked).
    let ctx = unsafe { &*c };
    let mut st = lock(&ctx.state);
    if st.bound {
        st.destroy_pending = true;
        return Ok(());
    }
    drop(st);
    free_context(c);
    Ok(())
}

// ---- The current context and drawables of this thread ----

#[derive(Clone, Copy)]
pub struct Current {
    pub ctx: GLXContext,
    pub dpy: *mut Display,
    pub draw: Xid,
    pub read: Xid,
}

const NONE: Current = Current { ctx: std::ptr::null_mut(), dpy: std::ptr::null_mut(), draw: 0, read: 0 };

thread_local! {
    static CURRENT: Cell<Current> = const { Cell::new(NONE) };
}

/// This thread's GLX state, if its GLX context is still the current GL context.
pub(crate) fn current() -> Current {
    let c = CURRENT.with(|c| c.get());
    // SAFETY: a context current in this thread is alive (destruction is deferred).
    if c.ctx.is_null() || unsafe { (*c.ctx).handle } != current_handle() {
        return NONE;
    }
    c
}

/// Show what glFlush/glFinish make visible on this thread's draw drawable: the front buffer
/// of a single-buffered window or a pixmap, and of a double-buffered window if something
/// was drawn into it since it was last shown. Called by glFlush/glFinish after finishing.
pub(crate) fn after_flush() {
    let cur = current();
    if cur.ctx.is_null() {
        return;
    }
    let mut g = surfaces();
    if let Some(s) = g.as_mut().and_then(|m| m.get_mut(&(cur.dpy as usize, cur.draw))) {
        let drawn = s.fb.as_ref().and_then(|f| f.share.as_ref()).is_some_and(|sh| sh.take_front_dirty());
        let single = s.kind == Kind::Pixmap || !s.config.double;
        if s.kind != Kind::Pbuffer && (single || drawn) {
            present(cur.dpy, s, ColorBuffer::Front);
        }
    }
}

/// Point `ctx` (current in this thread after the call, or becoming so) at surface `s` of
/// size w x h, giving the surface new buffers when its size changed. False if memory is
/// short (nothing changed then).
fn bind(ctx: &GlxContext, s: &mut Surface, w: i32, h: i32) -> bool {
    if s.fb.as_ref().map_or(true, |f| (f.width, f.height) != (w, h)) {
        let Some(fb) = new_framebuffer(s.config, s.kind, w, h) else { return false };
        s.fb = Some(fb);
        s.width = w;
        s.height = h;
    }
    let Some(handle) = s.fb.as_ref().and_then(|f| f.shared_handle()) else { return false };
    make_current_shared(ctx.handle, handle)
}

/// Drop this thread's binding of the surface `key`.
fn unbind_surface(map: &mut HashMap<Key, Surface>, key: Key) {
    let Some(s) = map.get_mut(&key) else { return };
    s.bound = s.bound.saturating_sub(1);
    if s.bound == 0 && s.destroyed {
        if let Some(s) = map.remove(&key) {
            free_surface(key.0 as *mut Display, s);
        }
    }
}

/// The context `c` is no longer current in this thread.
fn unbind_context(c: GLXContext) {
    if c.is_null() {
        return;
    }
    // SAFETY: current in this thread until now, so alive.
    let ctx = unsafe { &*c };
    let mut st = lock(&ctx.state);
    st.bound = false;
    if st.destroy_pending {
        drop(st);
        free_context(c);
    }
}

/// Finish the current context's rendering and show it if the drawable is single buffered.
fn flush_current() {
    with_ctx(|c| c.finish());
    after_flush();
}

/// The current context is released for `next` (null: for none): flush it unless it was made
/// with GLX_CONTEXT_RELEASE_BEHAVIOR_NONE_ARB (KHR_context_flush_control), which leaves what
/// it recorded pending until it is current and flushed again. Rebinding the same context to
/// another drawable is no release and flushes.
fn release_current(cur: Current, next: GLXContext) {
    if cur.ctx.is_null() {
        return;
    }
    if cur.ctx == next || with_ctx(|c| c.release_flush) {
        flush_current();
    }
}

/// Whether releasing `c` flushes it (GLX_CONTEXT_RELEASE_BEHAVIOR_ARB at creation).
pub(crate) fn set_release_flush(c: GLXContext, flush: bool) {
    if is_live(c) {
        // SAFETY: live (checked) and just created by the caller, current nowhere.
        unsafe { (*(*c).handle).ctx.release_flush = flush };
    }
}

/// glXMakeContextCurrent, with the error of GLX 1.4 section 3.3.7 when it fails.
pub(crate) fn make_current(dpy: *mut Display, draw: Xid, read: Xid, c: GLXContext) -> Result<(), Failure> {
    if xlib().is_none() {
        return Err(Failure::core(BAD_MATCH, 0));
    }
    bind_current(dpy, draw, read, c)
}

/// [`make_current`] without the need for Xlib: EGL's surfaceless and device displays bind
/// pbuffers (keyed by a display pointer that is no X connection) on systems without libX11.
pub(crate) fn bind_current(dpy: *mut Display, draw: Xid, read: Xid, c: GLXContext) -> Result<(), Failure> {
    let cur = CURRENT.with(|c| c.get());
    if c.is_null() {
        if draw != 0 || read != 0 {
            return Err(Failure::core(BAD_MATCH, if draw != 0 { draw } else { read }));
        }
        if !cur.ctx.is_null() {
            release_current(cur, std::ptr::null_mut());
            // SAFETY: a null context releases the current one.
            unsafe { OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) };
            if let Some(m) = surfaces().as_mut() {
                unbind_surface(m, (cur.dpy as usize, cur.draw));
            }
            unbind_context(cur.ctx);
            CURRENT.with(|x| x.set(NONE));
        }
        return Ok(());
    }
    if !is_live(c) {
        return Err(Failure::glx(GLX_BAD_CONTEXT, 0));
    }
    if dpy.is_null() || draw == 0 || read == 0 {
        return Err(Failure::core(BAD_MATCH, 0));
    }
    // SAFETY: live (checked); contexts are freed only when current nowhere.
    let ctx = unsafe { &*c };
    let mut st = lock(&ctx.state);
    if st.bound && cur.ctx != c {
        return Err(Failure::core(BAD_ACCESS, 0)); // current in another thread
    }
    let key = (dpy as usize, draw);
    let mut implicit_depth = ctx.config.depth;
    // The drawable and its size, checked before anything changes.
    let known = surfaces().as_ref().and_then(|m| m.get(&key).map(|s| (s.kind, s.x, s.config, s.width, s.height)));
    let (kind, xd, sconfig, w, h) = match known {
        Some((Kind::Pbuffer, xd, cfg, w, h)) => (Kind::Pbuffer, xd, cfg, w, h),
        Some((kind, xd, cfg, _, _)) => {
            let Some((w, h, _)) = geometry(dpy, xd) else {
                if kind == Kind::ImplicitWindow {
                    if let Some(s) = surfaces().as_mut().and_then(|m| m.remove(&key)) {
                        if s.bound == 0 {
                            free_surface(dpy, s);
                        }
                    }
                }
                // The X drawable under a GLX drawable is gone.
                let code = if kind == Kind::Window { GLX_BAD_WINDOW } else { GLX_BAD_DRAWABLE };
                return Err(Failure::glx(code, draw));
            };
            (kind, xd, cfg, w, h)
        }
        None => {
            // A window used directly (GLX 1.2); a plain pixmap is not a GLX drawable.
            let Some((w, h, depth)) = geometry(dpy, draw).filter(|_| is_window(dpy, draw)) else {
                return Err(Failure::glx(GLX_BAD_DRAWABLE, draw));
            };
            if depth != 24 && depth != 32 {
                return Err(Failure::core(BAD_MATCH, draw));
            }
            implicit_depth = depth;
            (Kind::ImplicitWindow, draw, ctx.config, w, h)
        }
    };
    // Compatible (GLX 1.4, 2.1): the same screen and pixel layout. The X depth may differ
    // (24 or 32, both 32-bit pixels here), as Mesa allows: piglit's framework makes a
    // context of a depth-32 config current on the depth-24 window of an earlier one.
    if sconfig.format != ctx.config.format || sconfig.screen != ctx.config.screen {
        return Err(Failure::core(BAD_MATCH, draw));
    }
    if w <= 0 || h <= 0 || w > crate::context::MAX_SIZE || h > crate::context::MAX_SIZE {
        return Err(Failure::core(BAD_ALLOC, draw));
    }
    release_current(cur, c);
    let mut g = surfaces();
    let map = g.as_mut().expect("surfaces initialised");
    let s = map.entry(key).or_insert_with(|| {
        let mut s = new_surface(kind, xd, sconfig, w, h);
        if kind == Kind::ImplicitWindow {
            s.depth = implicit_depth;
        }
        s
    });
    if s.destroyed {
        return Err(Failure::glx(GLX_BAD_DRAWABLE, draw));
    }
    let same_surface = !cur.ctx.is_null() && (cur.dpy as usize, cur.draw) == key;
    if !bind(ctx, s, w, h) {
        // The buffers could not be allocated: nothing changed, the old binding stays.
        return Err(Failure::core(BAD_ALLOC, draw));
    }
    if !same_surface {
        s.bound += 1;
        if !cur.ctx.is_null() {
            unbind_surface(map, (cur.dpy as usize, cur.draw));
        }
    }
    drop(g);
    st.bound = true;
    drop(st);
    if cur.ctx != c {
        unbind_context(cur.ctx);
    }
    CURRENT.with(|x| x.set(Current { ctx: c, dpy, draw, read }));
    Ok(())
}

/// Make `c` current in this thread with no drawable (EGL_KHR_surfaceless_context): the
/// context keeps its state but has no window framebuffer, so only framebuffer objects are
/// drawn into. BadAccess if `c` is current in another thread.
pub(crate) fn make_current_surfaceless(c: GLXContext) -> Result<(), Failure> {
    if !is_live(c) {
        return Err(Failure::glx(GLX_BAD_CONTEXT, 0));
    }
    let cur = CURRENT.with(|c| c.get());
    // SAFETY: live (checked); contexts are freed only when current nowhere.
    let ctx = unsafe { &*c };
    let mut st = lock(&ctx.state);
    if st.bound && cur.ctx != c {
        return Err(Failure::core(BAD_ACCESS, 0));
    }
    release_current(cur, c);
    if !make_current_surfaceless_handle(ctx.handle) {
        return Err(Failure::core(BAD_ACCESS, 0));
    }
    if !cur.ctx.is_null() && cur.draw != 0 {
        if let Some(m) = surfaces().as_mut() {
            unbind_surface(m, (cur.dpy as usize, cur.draw));
        }
    }
    st.bound = true;
    drop(st);
    if cur.ctx != c {
        unbind_context(cur.ctx);
    }
    CURRENT.with(|x| x.set(Current { ctx: c, dpy: std::ptr::null_mut(), draw: 0, read: 0 }));
    Ok(())
}

/// glXSwapBuffers: finish (if current here), show the back buffer (the front one of a
/// single-buffered drawable, as the swap's implicit glFlush; nothing for a pixmap), and
/// follow a window resize; GLXBadDrawable if `draw` is not a GLX drawable (nor a window made
/// current).
pub(crate) fn swap_buffers(dpy: *mut Display, draw: Xid) -> Result<(), Failure> {
    if xlib().is_none() || dpy.is_null() {
        return Ok(());
    }
    let cur = current();
    let here = !cur.ctx.is_null() && cur.dpy == dpy && cur.draw == draw;
    if here {
        with_ctx(|c| c.finish());
    }
    let key = (dpy as usize, draw);
    let kind = {
        let mut g = surfaces();
        let Some(s) = g.as_mut().and_then(|m| m.get_mut(&key)) else {
            return Err(Failure::glx(GLX_BAD_DRAWABLE, draw));
        };
        match s.kind {
            Kind::Pixmap => {}
            _ if s.fb.as_ref().is_some_and(|f| f.back.is_some()) => present(dpy, s, ColorBuffer::Back),
            Kind::Pbuffer => {}
            _ => present(dpy, s, ColorBuffer::Front),
        }
        s.kind
    };
    if here {
        // A context drawing into the front buffer goes on from what the swap showed.
        with_ctx(|c| {
            if let Some(r) = c.window_renderer_mut() {
                r.sync_front();
            }
        });
        if kind != Kind::Pbuffer {
            resize_current(cur);
        }
    }
    Ok(())
}

/// glViewport: follow a resize of the current window before the frame is drawn (as Mesa's
/// X drivers do), so the first frame after a resize already has the new size.
pub(crate) fn follow_resize() {
    let _ = std::panic::catch_unwind(|| {
        let cur = current();
        if cur.ctx.is_null() || xlib().is_none() || with_ctx(|c| c.begin_mode.is_some()) {
            return;
        }
        let kind = surfaces().as_ref().and_then(|m| m.get(&(cur.dpy as usize, cur.draw)).map(|s| s.kind));
        if kind.is_some_and(|k| k != Kind::Pbuffer) {
            resize_current(cur);
        }
    });
}

/// Give the current drawable new buffers if the X drawable's size changed, and point the
/// current context at the drawable's buffers if another context gave it new ones.
fn resize_current(cur: Current) {
    let mut g = surfaces();
    let Some(s) = g.as_mut().and_then(|m| m.get_mut(&(cur.dpy as usize, cur.draw))) else { return };
    let Some((w, h, _)) = geometry(cur.dpy, s.x) else { return };
    let resized = (w, h) != (s.width, s.height)
        && w > 0
        && h > 0
        && w <= crate::context::MAX_SIZE
        && h <= crate::context::MAX_SIZE;
    let attached =
        with_ctx(|c| c.window_renderer().is_some_and(|r| s.fb.as_ref().is_some_and(|f| r.fb().same_storage(f))));
    if resized || !attached {
        // SAFETY: current in this thread, so alive.
        let ctx = unsafe { &*cur.ctx };
        let (nw, nh) = if resized { (w, h) } else { (s.width, s.height) };
        // On failure (memory) the context keeps drawing at the old size.
        let _ = bind(ctx, s, nw, nh);
    }
}

// ---- Visuals ----

/// The config each XVisualInfo returned by glXChooseVisual/glXGetVisualFromFBConfig stands
/// for (its address and visual id), most recent last.
static VISINFO: Mutex<Vec<(usize, c_ulong, &'static FbConfig)>> = Mutex::new(Vec::new());

/// An XVisualInfo (freed by the caller with XFree) for a config.
pub(crate) fn visual_info(dpy: *mut Display, c: &'static FbConfig) -> *mut XVisualInfo {
    let Some(x) = xlib() else { return std::ptr::null_mut() };
    // SAFETY: a zeroed template with the visual id and screen, as the mask says.
    let mut t: XVisualInfo = unsafe { std::mem::zeroed() };
    t.visualid = c.visualid;
    t.screen = c.screen;
    let mut n = 0;
    // SAFETY: a live Display; the result is Xlib's to free with XFree.
    let p = unsafe { (x.get_visual_info)(dpy, xlib::VISUAL_ID_MASK | xlib::VISUAL_SCREEN_MASK, &mut t, &mut n) };
    if !p.is_null() {
        let mut v = lock(&VISINFO);
        if v.len() >= 256 {
            v.remove(0);
        }
        v.push((p as usize, c.visualid, c));
    }
    p
}

/// The config of a visual: the one it was handed out for, else the visual's own.
pub(crate) fn visual_config(dpy: *mut Display, vis: *const XVisualInfo) -> Option<&'static FbConfig> {
    if vis.is_null() || dpy.is_null() {
        return None;
    }
    // SAFETY: a non-null XVisualInfo from the caller.
    let v = unsafe { *vis };
    let handed = lock(&VISINFO).iter().rev().find(|(p, id, _)| *p == vis as usize && *id == v.visualid).map(|e| e.2);
    handed.filter(|c| c.screen == v.screen).or_else(|| config::visual_config(dpy, v.screen, v.visualid))
}

// ---- GLX 1.3 drawables ----

static NEXT_ID: AtomicU32 = AtomicU32::new(1);

/// A GLX drawable id that no X resource has: XIDs have their top three bits clear.
fn new_id() -> Xid {
    0xE000_0000 | (NEXT_ID.fetch_add(1, Ordering::Relaxed) as Xid & 0x0FFF_FFFF)
}

/// Register a GLX window or pixmap for an X drawable: BadWindow / BadPixmap if `d` is not
/// one, BadMatch if its depth is not the config's. A window has one GLX window, which is
/// the window's own id (BadAlloc for a second); an X pixmap may have several GLX pixmaps,
/// each with an id of its own (as the server gives them).
pub(crate) fn create_drawable(
    dpy: *mut Display,
    config: &'static FbConfig,
    d: Xid,
    kind: Kind,
) -> Result<Xid, Failure> {
    let not_one = Failure::core(if kind == Kind::Window { BAD_WINDOW } else { BAD_PIXMAP }, d);
    let Some((w, h, depth)) = geometry(dpy, d) else { return Err(not_one) };
    if is_window(dpy, d) != (kind == Kind::Window) {
        return Err(not_one);
    }
    if depth != config.depth {
        return Err(Failure::core(BAD_MATCH, d));
    }
    let mut g = surfaces();
    let map = g.as_mut().expect("surfaces initialised");
    if kind == Kind::Pixmap {
        let id = new_id();
        map.insert((dpy as usize, id), new_surface(kind, d, config, w, h));
        return Ok(id);
    }
    match map.get_mut(&(dpy as usize, d)) {
        Some(s) if s.kind == Kind::ImplicitWindow && !s.destroyed => {
            s.kind = kind;
            s.config = config;
        }
        Some(_) => return Err(Failure::core(BAD_ALLOC, d)),
        None => {
            map.insert((dpy as usize, d), new_surface(kind, d, config, w, h));
        }
    }
    Ok(d)
}

/// A pbuffer; BadAlloc if too large.
pub(crate) fn create_pbuffer(
    dpy: *mut Display,
    config: &'static FbConfig,
    w: i32,
    h: i32,
    preserved: bool,
    largest: bool,
) -> Result<Xid, Failure> {
    let max = crate::context::MAX_SIZE;
    let (w, h) = if largest { (w.clamp(0, max), h.clamp(0, max)) } else { (w, h) };
    if w < 0 || h < 0 || w > max || h > max {
        return Err(Failure::core(BAD_ALLOC, 0));
    }
    let id = new_id();
    let mut s = new_surface(Kind::Pbuffer, 0, config, w, h);
    s.preserved = preserved;
    s.largest = largest;
    surfaces().as_mut().expect("surfaces initialised").insert((dpy as usize, id), s);
    Ok(id)
}

/// glXDestroyWindow/Pixmap/Pbuffer: free now, or when no thread has it current.
/// GLXBadWindow / GLXBadPixmap / GLXBadPbuffer if `d` is not one; a GLX window whose X
/// window was destroyed first is destroyed with GLXBadWindow, as the server does (the X
/// window's destruction took the GLX window with it).
pub(crate) fn destroy_drawable(dpy: *mut Display, d: Xid, kind: Kind) -> Result<(), Failure> {
    let code = match kind {
        Kind::Window | Kind::ImplicitWindow => GLX_BAD_WINDOW,
        Kind::Pixmap => GLX_BAD_PIXMAP,
        Kind::Pbuffer => GLX_BAD_PBUFFER,
    };
    let bad = Failure::glx(code, d);
    let key = (dpy as usize, d);
    let known = surfaces().as_ref().and_then(|m| m.get(&key).map(|s| (s.kind, s.destroyed)));
    if !matches!(known, Some((k, false)) if k == kind) {
        return Err(bad);
    }
    // A GLX window's id is its X window's.
    let gone = kind == Kind::Window && geometry(dpy, d).is_none();
    let mut g = surfaces();
    let map = g.as_mut().expect("surfaces initialised");
    if let Some(s) = map.get_mut(&key) {
        if s.bound > 0 {
            s.destroyed = true;
        } else if let Some(s) = map.remove(&key) {
            free_surface(dpy, s);
        }
    }
    if gone {
        Err(bad)
    } else {
        Ok(())
    }
}

/// Read a surface's fields (None if `d` is not a GLX drawable of `dpy`).
pub(crate) fn with_surface<R>(dpy: *mut Display, d: Xid, f: impl FnOnce(&mut Surface) -> R) -> Option<R> {
    let mut g = surfaces();
    g.as_mut().and_then(|m| m.get_mut(&(dpy as usize, d))).map(f)
}

/// Width and height of an X drawable (for glXQueryDrawable on a plain window).
pub(crate) fn drawable_size(dpy: *mut Display, d: Xid) -> Option<(i32, i32)> {
    geometry(dpy, d).map(|(w, h, _)| (w, h))
}

/// glXCopyContext: the attribute groups of `mask` from `src` into `dst`. GLXBadContext if
/// either is not a context, BadMatch if they are the same, BadAccess if `dst` is current.
pub(crate) fn copy_context(src: GLXContext, dst: GLXContext, mask: GLbitfield) -> Result<(), Failure> {
    if !is_live(src) || !is_live(dst) {
        return Err(Failure::glx(GLX_BAD_CONTEXT, 0));
    }
    if src == dst {
        return Err(Failure::core(BAD_MATCH, 0));
    }
    let cur = current();
    // SAFETY: both live (checked).
    let (s, d) = unsafe { (&*src, &*dst) };
    let dst_st = lock(&d.state);
    if dst_st.bound {
        return Err(Failure::core(BAD_ACCESS, 0));
    }
    let src_bound = lock(&s.state).bound;
    if src_bound && cur.ctx != src {
        // In use by another thread: its state cannot be read now.
        return Err(Failure::core(BAD_ACCESS, 0));
    }
    // SAFETY: src is current nowhere or in this thread (not in use during this call), dst
    // is current nowhere and its lock is held; they are distinct.
    unsafe {
        let saved = (*s.handle).ctx.state().clone();
        let dc = &mut (*d.handle).ctx;
        dc.copy_groups(&saved, mask);
    }
    Ok(())
}

/// The Display of a context's current binding, for glXGetCurrentDisplay.
pub(crate) fn current_display() -> *mut c_void {
    current().dpy
}
