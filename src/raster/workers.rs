//! Raster threads. A renderer hands its recorded frame over as a *segment* every few
//! thousand binned commands (`bins::SEGMENT_CMDS`) and goes on recording while the segment
//! is rasterized; a flush hands over the rest and helps until its segments are done.
//!
//! Ordering, which makes images independent of the thread count: segments are queued in
//! hand-over order and only the front segment is worked on; its tiles are claimed one at a
//! time through an atomic counter, so each tile of a segment is rasterized by one thread,
//! and the next segment starts only when every tile of the front one is finished. A tile
//! therefore sees its commands in recording order, segment after segment.
//!
//! The pool is process-wide: `threads() - 1` threads started at the first hand-over, the
//! waiting thread being the last one.

use super::bins::{threads, Frame};
use super::Rect;
use super::TILE;
use crate::fragment::Frags;
use crate::framebuffer::view::{FbPtrs, TileView};
use std::collections::VecDeque;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, OnceLock};

/// Tile `t`'s pixels for a framebuffer of `(tiles_x, width, height)`.
pub(super) fn tile_rect(t: usize, (tiles_x, width, height): (i32, i32, i32)) -> Rect {
    let (tx, ty) = (t as i32 % tiles_x, t as i32 / tiles_x);
    Rect { x0: tx * TILE, y0: ty * TILE, x1: ((tx + 1) * TILE).min(width), y1: ((ty + 1) * TILE).min(height) }
}

/// One renderer's side of the pool: how many of its segments are unfinished, and frames
/// whose storage can be recorded into again (bins keep their capacity across frames).
#[derive(Default)]
pub(super) struct Owner {
    /// Changed under the pool's lock, so a waiter that reads it there cannot miss the wake-up.
    pending: AtomicUsize,
    spare: Mutex<Vec<Frame>>,
}

impl Owner {
    pub(super) fn idle(&self) -> bool {
        self.pending.load(Ordering::Acquire) == 0
    }

    pub(super) fn spare(&self) -> Option<Frame> {
        self.spare.lock().unwrap_or_else(|e| e.into_inner()).pop()
    }
}

/// A frame handed over for rasterization.
pub(super) struct Segment {
    frame: Frame,
    fb: FbPtrs<'static>,
    geometry: (i32, i32, i32),
    /// Next tile to claim, and tiles finished.
    next: AtomicUsize,
    done: AtomicUsize,
    owner: Arc<Owner>,
}

impl Segment {
    pub(super) fn new(frame: Frame, fb: FbPtrs<'static>, geometry: (i32, i32, i32), owner: Arc<Owner>) -> Segment {
        Segment { frame, fb, geometry, next: AtomicUsize::new(0), done: AtomicUsize::new(0), owner }
    }
}

impl Drop for Segment {
    fn drop(&mut self) {
        // The last reference goes after every tile is finished: recycle the storage.
        let mut f = std::mem::take(&mut self.frame);
        f.clear();
        self.owner.spare.lock().unwrap_or_else(|e| e.into_inner()).push(f);
    }
}

struct Pool {
    queue: Mutex<VecDeque<Arc<Segment>>>,
    /// Signalled when a segment is queued or finished.
    changed: Condvar,
}

fn pool() -> &'static Pool {
    static POOL: OnceLock<Pool> = OnceLock::new();
    static STARTED: OnceLock<()> = OnceLock::new();
    let p = POOL.get_or_init(|| Pool { queue: Mutex::new(VecDeque::new()), changed: Condvar::new() });
    STARTED.get_or_init(|| {
        for i in 1..threads() {
            // A pool thread that cannot start only leaves more work to the waiting thread.
            let _ = std::thread::Builder::new().name(format!("softgl-raster-{i}")).spawn(|| {
                let mut frags = Frags::new();
                help(&mut frags, |_| false);
            });
        }
    });
    p
}

fn lock(p: &Pool) -> MutexGuard<'_, VecDeque<Arc<Segment>>> {
    // Tiles run outside the lock and a panic in one is caught at the C boundary of the
    // thread that waits, so a poisoned queue is still consistent.
    p.queue.lock().unwrap_or_else(|e| e.into_inner())
}

/// Queue a segment behind the ones handed over before it.
pub(super) fn submit(s: Segment) {
    let p = pool();
    if s.frame.ntiles() == 0 {
        return;
    }
    let mut q = lock(p);
    s.owner.pending.fetch_add(1, Ordering::AcqRel);
    q.push_back(Arc::new(s));
    p.changed.notify_all();
}

/// Rasterize with the pool until at most `max` of `owner`'s segments are unfinished.
pub(super) fn wait(owner: &Arc<Owner>, max: usize) {
    if owner.pending.load(Ordering::Acquire) <= max {
        return;
    }
    let mut frags = Frags::new();
    help(&mut frags, |_| owner.pending.load(Ordering::Acquire) <= max);
}

/// Work on the front segment's unclaimed tiles, segment after segment, until `done` says
/// so (checked under the lock, where segments finish).
fn help(frags: &mut Frags, done: impl Fn(&VecDeque<Arc<Segment>>) -> bool) {
    let p = pool();
    loop {
        let seg = {
            let mut q = lock(p);
            loop {
                if done(&q) {
                    return;
                }
                match q.front() {
                    Some(s) if s.next.load(Ordering::Relaxed) < s.frame.ntiles() => break s.clone(),
                    // Empty, or every tile of the front segment is claimed: its last tile's
                    // thread pops it and signals.
                    _ => q = p.changed.wait(q).unwrap_or_else(|e| e.into_inner()),
                }
            }
        };
        run(p, &seg, frags);
    }
}

/// Claim and rasterize tiles of `seg` until none is left; the thread finishing the last one
/// retires the segment.
fn run(p: &Pool, seg: &Arc<Segment>, frags: &mut Frags) {
    let n = seg.frame.ntiles();
    loop {
        let t = seg.next.fetch_add(1, Ordering::Relaxed);
        if t >= n {
            return;
        }
        // SAFETY: the counter hands tile `t` of this segment to this thread alone, and no
        // other segment of the same framebuffer runs before this one is retired; the
        // renderer does not touch the pixels until its segments are finished (see
        // `Renderer::hand_over`).
        let mut view = unsafe { TileView::new(seg.fb, tile_rect(t, seg.geometry)) };
        // A panicking tile still counts as finished, or the segment would never retire and
        // every later wait would hang; the panic itself has been reported by the hook.
        let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| seg.frame.raster_tile(t, &mut view, frags)));
        // AcqRel: the retiring thread (and, through the lock, the waiter) sees every tile's
        // writes.
        if seg.done.fetch_add(1, Ordering::AcqRel) + 1 == n {
            let mut q = lock(p);
            let front = q.pop_front();
            debug_assert!(front.as_ref().is_some_and(|f| Arc::ptr_eq(f, seg)));
            seg.owner.pending.fetch_sub(1, Ordering::AcqRel);
            p.changed.notify_all();
            drop(q);
            drop(front);
            return;
        }
    }
}
