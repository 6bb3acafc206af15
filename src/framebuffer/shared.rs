//! A framebuffer shared by several renderers: a GLX drawable's buffers, which every context
//! made current on it draws into (each context's renderer holds handles on the same
//! storage, `Framebuffer::shared_handle`). Pixels of shared storage are reached in two ways
//! only: by the raster threads' segments, which run one at a time across the whole pool
//! (`raster::workers`), and by a thread holding the storage's exclusive access
//! (`FbShare::exclusive`: glReadPixels and the other reads, rasterizing on the calling
//! thread, copying the image out), during which no segment runs. So two contexts drawing
//! into one window from two threads without synchronizing get an undefined image, as GLX
//! says, but never touch the same pixels at once.
//!
//! The window system's image (what the window shows, in the visual's layout) lives here
//! too: after a buffer swap the front buffer's content is that image ([`Shown::front_stale`]),
//! and it is copied into the front buffer's storage only when something reads or draws into
//! the front buffer ([`FbShare::materialize_front`]).

use super::copy_out::Drawable;
use super::{ColorBuffer, Framebuffer};
use crate::gl::*;
use crate::raster::workers::{self, Exclusive, Owner};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// The state shared by every handle on one framebuffer's storage.
pub struct FbShare {
    /// The raster pool's side of every renderer drawing into the storage.
    pub(crate) owner: Arc<Owner>,
    shown: Mutex<Shown>,
    /// Something was drawn into the front buffer since it was last shown.
    front_dirty: AtomicBool,
}

/// The image a window system shows.
pub struct Shown {
    /// Rows top-down of 4-byte pixels in `format` (OSMESA_BGRA or GL_RGBA).
    pub image: Vec<u8>,
    pub format: GLenum,
    pub width: i32,
    pub height: i32,
    /// The front buffer's content is `image`, not its storage (since a swap).
    pub front_stale: bool,
}

impl Shown {
    fn drawable(&mut self) -> Drawable {
        Drawable {
            buffer: self.image.as_mut_ptr(),
            format: self.format,
            ty: GL_UNSIGNED_BYTE,
            width: self.width,
            height: self.height,
            row_length: 0,
            y_up: false,
        }
    }
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl FbShare {
    /// The share of a `width` x `height` framebuffer shown in 4-byte pixels of `format`
    /// (None if memory is short).
    pub fn new(width: i32, height: i32, format: GLenum) -> Option<FbShare> {
        let n = (width.max(0) as usize).checked_mul(height.max(0) as usize)?.checked_mul(4)?;
        let mut image = Vec::new();
        image.try_reserve_exact(n).ok()?;
        image.resize(n, 0);
        Some(FbShare {
            owner: Arc::default(),
            shown: Mutex::new(Shown { image, format, width, height, front_stale: false }),
            front_dirty: AtomicBool::new(false),
        })
    }

    /// The share of a framebuffer object's images, which nothing shows: `owner` is the
    /// raster pool's side of every renderer drawing into the images of one object namespace
    /// (an image may be attached to several framebuffer objects and drawn through several
    /// contexts, so all of them are ordered as one storage).
    pub(crate) fn offscreen(owner: Arc<Owner>) -> FbShare {
        FbShare {
            owner,
            shown: Mutex::new(Shown { image: Vec::new(), format: GL_RGBA, width: 0, height: 0, front_stale: false }),
            front_dirty: AtomicBool::new(false),
        }
    }

    /// Exclusive access to the storage's pixels (see the module doc). The holder must not
    /// wait for the raster threads.
    pub(crate) fn exclusive(&self) -> Exclusive {
        workers::exclusive(&self.owner)
    }

    /// Note that the front buffer was drawn into.
    pub fn note_front_drawn(&self) {
        self.front_dirty.store(true, Ordering::Relaxed);
    }

    /// Copy color buffer `b` of `fb` (a handle on this storage, everything recorded for it
    /// rasterized by its renderers) into the shown image, and return the image locked for
    /// sending it. Showing the back buffer makes the front buffer's content the image (a
    /// buffer swap); showing a front buffer whose content is the image already copies
    /// nothing.
    pub fn show(&self, fb: &mut Framebuffer, b: ColorBuffer) -> MutexGuard<'_, Shown> {
        let mut shown = lock(&self.shown);
        let b = fb.buffer(b);
        if b == ColorBuffer::Front && shown.front_stale {
            self.front_dirty.store(false, Ordering::Relaxed);
            return shown;
        }
        self.copy_into(fb, b, &mut shown);
        match b {
            ColorBuffer::Back => shown.front_stale = true,
            ColorBuffer::Front => self.front_dirty.store(false, Ordering::Relaxed),
        }
        shown
    }

    /// Copy color buffer `b` of `fb` (resolved, if multisampled: GL 1.3, 3.2.1) into `out`
    /// when it has `fb`'s size.
    fn copy_into(&self, fb: &mut Framebuffer, b: ColorBuffer, out: &mut Shown) {
        if fb.width != out.width || fb.height != out.height {
            return;
        }
        let d = out.drawable();
        let _x = self.exclusive();
        if fb.samples > 1 {
            fb.resolve_lazy_clears();
            let exchanged = b == ColorBuffer::Back;
            if exchanged {
                fb.exchange_color();
            }
            let resolved = super::resolve::resolved_color(fb);
            if exchanged {
                fb.exchange_color();
            }
            if let Some(mut r) = resolved {
                d.copy_buffer_from(&mut r, ColorBuffer::Front);
            }
        } else {
            d.copy_buffer_from(fb, b);
        }
    }

    /// A copy of the image color buffer `b` of `fb` holds, as `show` would show it, without
    /// showing it (eglCopyBuffers): a front buffer whose content is the shown image gives
    /// that image. None if memory is short.
    pub fn snapshot(&self, fb: &mut Framebuffer, b: ColorBuffer) -> Option<Shown> {
        let b = fb.buffer(b);
        let shown = lock(&self.shown);
        if b == ColorBuffer::Front && shown.front_stale {
            return Some(Shown { image: shown.image.clone(), front_stale: false, ..*shown });
        }
        let (format, width, height) = (shown.format, shown.width, shown.height);
        drop(shown);
        let n = (width.max(0) as usize).checked_mul(height.max(0) as usize)?.checked_mul(4)?;
        let mut image = Vec::new();
        image.try_reserve_exact(n).ok()?;
        image.resize(n, 0);
        let mut out = Shown { image, format, width, height, front_stale: false };
        self.copy_into(fb, b, &mut out);
        Some(out)
    }

    /// Whether the front buffer was drawn into since it was last shown (cleared).
    pub fn take_front_dirty(&self) -> bool {
        self.front_dirty.swap(false, Ordering::Relaxed)
    }

    /// After a swap, copy the shown image into the front buffer's storage of `fb` (a handle
    /// on this storage) before it is read or drawn into; pending lazy clears of the front
    /// buffer are dropped (the image replaces them).
    pub fn materialize_front(&self, fb: &mut Framebuffer) {
        let mut shown = lock(&self.shown);
        if !shown.front_stale {
            return;
        }
        if fb.width == shown.width && fb.height == shown.height {
            let d = shown.drawable();
            let _x = self.exclusive();
            for slot in fb.lazy.iter_mut() {
                if let Some(c) = slot.as_mut() {
                    c.color_bufs &= !ColorBuffer::Front.bit();
                    if c.color_bufs == 0 {
                        c.color = None;
                    }
                    if c.color.is_none() && c.depth.is_none() && c.stencil.is_none() {
                        *slot = None;
                    }
                }
            }
            d.copy_into_front(fb);
            if fb.samples > 1 {
                super::resolve::replicate_front(fb);
            }
        }
        shown.front_stale = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::copy_out::OSMESA_BGRA;
    use crate::framebuffer::{pack_rgba8, ColorData, ColorKind};

    fn fill(c: &mut ColorData, v: u32) {
        if let ColorData::U8(p) = c {
            p.fill(v);
        }
    }

    fn first(c: &ColorData) -> u32 {
        match c {
            ColorData::U8(p) => p[0],
            _ => unreachable!(),
        }
    }

    #[test]
    fn a_swap_makes_the_front_buffer_what_was_shown() {
        let (w, h) = (20, 10);
        let fb = Framebuffer::new(w, h, ColorKind::Rgba8, 0, false, false).unwrap().with_back_buffer().unwrap();
        let mut fb = fb.into_shared(FbShare::new(w, h, OSMESA_BGRA).unwrap());
        let mut other = fb.shared_handle().unwrap();
        assert!(other.same_storage(&fb));
        let (red, blue) = (pack_rgba8(255, 0, 0, 255), pack_rgba8(0, 0, 255, 7));
        fill(&mut fb.color, red);
        fill(fb.back.as_mut().unwrap(), blue);
        let share = fb.share.clone().unwrap();
        {
            let shown = share.show(&mut fb, ColorBuffer::Back);
            // BGRA bytes, the first row top-down.
            assert_eq!(&shown.image[0..4], &[255, 0, 0, 7]);
            assert!(shown.front_stale);
        }
        // The front storage is still the old front until something reads or draws it.
        assert_eq!(first(&other.color), red);
        share.materialize_front(&mut other);
        assert_eq!(first(&fb.color), blue, "through the other handle: the same storage");
        // Showing the front buffer now copies it again.
        fill(&mut other.color, red);
        share.note_front_drawn();
        assert!(share.take_front_dirty());
        let shown = share.show(&mut fb, ColorBuffer::Front);
        assert_eq!(&shown.image[0..4], &[0, 0, 255, 255]);
    }
}
