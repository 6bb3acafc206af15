//! MIT-SHM presentation: a window's shown image reaches the X server through a System V shared
//! memory segment (XShmPutImage), not through the socket. Through the socket a 800x600 frame
//! is 1.9 MB copied into the kernel and out again by the server, with the syscalls and the
//! server's time on the same cores as the renderer's: 25-30% of glxgears -fullscreen's
//! profile on softgl. libXext is loaded at run time as libX11 is; where it, the extension or
//! the segment is missing (a remote display, an X server in another IPC namespace), or
//! `SOFTGL_NO_SHM=1` is set, the image goes through XPutImage as before.

use super::xlib::{self, Display, Gc, Xid};
use std::ffi::{c_char, c_int, c_uint, c_ulong, c_void};
use std::sync::OnceLock;

/// `XShmSegmentInfo` (X11/extensions/XShm.h).
#[repr(C)]
struct SegmentInfo {
    shmseg: c_ulong,
    shmid: c_int,
    shmaddr: *mut c_char,
    read_only: c_int,
}

struct Ext {
    query: unsafe extern "C" fn(*mut Display) -> c_int,
    attach: unsafe extern "C" fn(*mut Display, *mut SegmentInfo) -> c_int,
    detach: unsafe extern "C" fn(*mut Display, *mut SegmentInfo) -> c_int,
    #[allow(clippy::type_complexity)]
    put: unsafe extern "C" fn(
        *mut Display,
        Xid,
        Gc,
        *mut xlib::XImage,
        c_int,
        c_int,
        c_int,
        c_int,
        c_uint,
        c_uint,
        c_int,
    ) -> c_int,
}

// SAFETY: function pointers into a library that is never unloaded.
unsafe impl Send for Ext {}
// SAFETY: as above.
unsafe impl Sync for Ext {}

fn ext() -> Option<&'static Ext> {
    static EXT: OnceLock<Option<Ext>> = OnceLock::new();
    EXT.get_or_init(|| {
        if std::env::var("SOFTGL_NO_SHM").is_ok_and(|v| !v.is_empty() && v != "0") {
            return None;
        }
        // SAFETY: dlopen with a NUL-terminated name; the handle is kept for the process.
        let h = unsafe { libc::dlopen(c"libXext.so.6".as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if h.is_null() {
            return None;
        }
        let sym = |name: &std::ffi::CStr| {
            // SAFETY: a valid handle and a NUL-terminated name.
            let p = unsafe { libc::dlsym(h, name.as_ptr()) };
            (!p.is_null()).then_some(p)
        };
        // SAFETY (each cast): the symbols are the XShm functions whose prototypes
        // (X11/extensions/XShm.h) the field types spell out.
        unsafe {
            Some(Ext {
                query: xlib::cast(sym(c"XShmQueryExtension")?),
                attach: xlib::cast(sym(c"XShmAttach")?),
                detach: xlib::cast(sym(c"XShmDetach")?),
                put: xlib::cast(sym(c"XShmPutImage")?),
            })
        }
    })
    .as_ref()
}

/// A shared segment attached to a display's server, holding one width x height image of
/// 32-bit pixels.
pub struct ShmImage {
    info: Box<SegmentInfo>,
    pub width: i32,
    pub height: i32,
    len: usize,
}

// SAFETY: the segment is process memory like any heap block; the surfaces that own an
// ShmImage live in a Mutex-guarded table, and each is used by one thread at a time under it.
unsafe impl Send for ShmImage {}

impl ShmImage {
    /// A segment for a `width` x `height` image, attached to `dpy`'s server, or None (no
    /// MIT-SHM here: the caller sends the image through the socket). `trap` runs a call with
    /// X errors trapped and returns whether one came (an attach the server refuses, as a
    /// remote server does, is a BadAccess error).
    pub fn new(
        dpy: *mut Display,
        width: i32,
        height: i32,
        trap: impl FnOnce(&mut dyn FnMut()) -> bool,
    ) -> Option<ShmImage> {
        let e = ext()?;
        let len = (width.max(0) as usize).checked_mul(height.max(0) as usize)?.checked_mul(4)?;
        // SAFETY: a live Display from the caller.
        if len == 0 || unsafe { (e.query)(dpy) } == 0 {
            return None;
        }
        // SAFETY: plain System V calls; every failure is checked.
        let id = unsafe { libc::shmget(libc::IPC_PRIVATE, len, libc::IPC_CREAT | 0o600) };
        if id < 0 {
            return None;
        }
        // SAFETY: as above; shmat's failure value is (void *)-1.
        let addr = unsafe { libc::shmat(id, std::ptr::null(), 0) };
        if addr as isize == -1 {
            // SAFETY: the segment just made.
            unsafe { libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut()) };
            return None;
        }
        let mut info = Box::new(SegmentInfo { shmseg: 0, shmid: id, shmaddr: addr.cast(), read_only: 1 });
        let mut ok = 0;
        let failed = trap(&mut || {
            // SAFETY: a live Display and a segment info that outlives the attachment (boxed,
            // freed after XShmDetach).
            ok = unsafe { (e.attach)(dpy, &mut *info) };
        });
        // Marked for removal now that both sides have it attached (the trap synced with the
        // server): the segment goes when the last one detaches, even if this process dies.
        // SAFETY: our segment.
        unsafe { libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut()) };
        if ok == 0 || failed {
            // SAFETY: attached above, not used since.
            unsafe { libc::shmdt(addr) };
            return None;
        }
        Some(ShmImage { info, width, height, len })
    }

    /// Copy `image` (width * height 32-bit pixels, rows top-down) into the segment and have
    /// the server draw it into `d`. The caller syncs with the server (as the error trap does)
    /// before the next put overwrites the segment.
    ///
    /// # Safety
    /// `dpy` is the display the segment is attached to, `gc` a GC of it for drawables of
    /// `template`'s depth; `template` describes the image's pixel layout.
    pub unsafe fn put(&mut self, dpy: *mut Display, d: Xid, gc: Gc, image: &[u8], template: &xlib::XImage) -> bool {
        let Some(e) = ext() else { return false };
        if image.len() != self.len {
            return false;
        }
        // SAFETY: the segment holds `len` bytes, mapped writable in this process.
        unsafe { std::ptr::copy_nonoverlapping(image.as_ptr(), self.info.shmaddr.cast(), self.len) };
        let mut img =
            xlib::XImage { data: self.info.shmaddr, obdata: (&mut *self.info as *mut SegmentInfo).cast(), ..*template };
        // SAFETY: the XImage describes the segment's image (XShmPutImage reads `obdata` for
        // the segment and `data` for the offset into it); the caller vouches for dpy and gc.
        unsafe { (e.put)(dpy, d, gc, &mut img, 0, 0, 0, 0, self.width as c_uint, self.height as c_uint, 0) != 0 }
    }

    /// Detach from the server (errors trapped by `trap`) and unmap.
    pub fn free(mut self, dpy: *mut Display, trap: impl FnOnce(&mut dyn FnMut()) -> bool) {
        if let Some(e) = ext() {
            let info = &mut *self.info;
            // SAFETY: the segment was attached to `dpy`.
            trap(&mut || unsafe {
                (e.detach)(dpy, info);
            });
        }
        // SAFETY: mapped by `new`; the server has detached (the trap synced).
        unsafe { libc::shmdt(self.info.shmaddr as *const c_void) };
    }
}
