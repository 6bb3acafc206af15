//! Raster threads. The renderer hands work over as *segments*, in issue order: frames
//! recorded on the calling thread (clears, pixel rectangles; handed over every few thousand
//! commands) and jobs of deferred draws, whose vertex stage runs here and records a frame of
//! its own. A flush hands over the rest and helps until its segments are done.
//!
//! Ordering, which makes images independent of the thread count: jobs may run in any order
//! and on any thread (each records only into its own frame, as the calling thread would
//! have, given the same snapshot indices), but only the front segment of the queue is
//! rasterized: its tiles are claimed one at a time through an atomic counter, so each tile
//! of a segment is rasterized by one thread, and the next segment starts only when every
//! tile of the front one is finished. A tile therefore sees its commands in recording order,
//! segment after segment.
//!
//! The pool is process-wide: `threads() - 1` threads started at the first hand-over, the
//! waiting thread being the last one.

use super::bins::{Frame, JobList, Recorder};
use super::profile;
use super::renderer::threads;
use crate::base::geom::Rect;
use crate::base::geom::TILE;
use crate::fragment::Frags;
use crate::framebuffer::copy_out::Drawable;
use crate::framebuffer::view::{FbPtrs, TileView};
use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, OnceLock};

/// Tile `t`'s pixels for a framebuffer of `(tiles_x, width, height)`. With `tiles_x` 0 the
/// "tiles" are bands of `TILE` whole rows (for clears, see `Renderer::clear`).
pub(super) fn tile_rect(t: usize, (tiles_x, width, height): (i32, i32, i32)) -> Rect {
    if tiles_x == 0 {
        let y = t as i32 * TILE;
        return Rect { x0: 0, y0: y, x1: width, y1: (y + TILE).min(height) };
    }
    let (tx, ty) = (t as i32 % tiles_x, t as i32 / tiles_x);
    Rect { x0: tx * TILE, y0: ty * TILE, x1: ((tx + 1) * TILE).min(width), y1: ((ty + 1) * TILE).min(height) }
}

/// A caller buffer to copy into.
pub(super) struct CopyTarget(Drawable);

// SAFETY: the buffer stays valid while the segment exists (the flush that queued it waits
// for it), and each tile's copy writes only that tile's part of the buffer, so threads
// copying different tiles never touch the same bytes.
unsafe impl Send for CopyTarget {}
// SAFETY: as above.
unsafe impl Sync for CopyTarget {}

/// How many tiles (or bands, with `tiles_x` 0) `tile_rect` numbers for `(tiles_x, width,
/// height)`.
pub(super) fn ntiles((tiles_x, width, height): (i32, i32, i32)) -> usize {
    let rows = ((height + TILE - 1) / TILE).max(0);
    if tiles_x == 0 {
        return if width > 0 { rows as usize } else { 0 };
    }
    (tiles_x.max(0) * rows) as usize
}

/// One framebuffer's side of the pool (every renderer drawing into it: one, or the contexts
/// bound to a shared GLX drawable): how many of its segments are unfinished, whether a
/// thread is reaching its pixels directly ([`exclusive`]), and frames whose storage can be
/// recorded into again (bins keep their capacity across frames).
#[derive(Default)]
pub(crate) struct Owner {
    /// Changed under the pool's lock, so a waiter that reads it there cannot miss the wake-up.
    pending: AtomicUsize,
    /// A thread holds [`Exclusive`]: no segment of this owner starts. Changed under the lock.
    blocked: AtomicBool,
    spare: Mutex<Vec<Frame>>,
    /// Panics a raster thread caught in this owner's work since the renderer last looked
    /// ([`Owner::take_panics`]): each lost a job's primitives or a tile's pixels.
    panics: AtomicUsize,
}

impl Owner {
    /// How many panics the raster threads caught in this owner's work since the last call.
    pub(crate) fn take_panics(&self) -> usize {
        self.panics.swap(0, Ordering::AcqRel)
    }

    /// A raster thread caught a panic in this owner's work: counted for the renderer, which
    /// raises GL_OUT_OF_MEMORY at the next glGetError, and printed (the payload's message;
    /// the panic hook has printed its location) so that a lost draw is never silent.
    #[cold]
    fn caught(&self, what: &str, payload: Box<dyn std::any::Any + Send>) {
        self.panics.fetch_add(1, Ordering::AcqRel);
        let msg = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "(no message)".into());
        eprintln!("softgl: a raster thread caught a panic in {what}: {msg}; GL_OUT_OF_MEMORY is raised");
    }

    pub(super) fn idle(&self) -> bool {
        self.pending.load(Ordering::Acquire) == 0
    }

    /// A recycled frame with `ntiles` bins (frames of row bands, for clears, have fewer).
    pub(super) fn spare(&self, ntiles: usize) -> Option<Frame> {
        let mut spare = self.spare.lock().unwrap_or_else(|e| e.into_inner());
        while let Some(f) = spare.pop() {
            if f.ntiles() == ntiles {
                return Some(f);
            }
        }
        None
    }
}

/// Work handed over: a frame to rasterize, or deferred draws that make it.
pub(super) struct Segment {
    /// Set when the frame is recorded (at hand-over, or by the thread that ran the jobs).
    frame: OnceLock<Frame>,
    /// Deferred draws and what their frame needs, taken by the thread that runs them.
    jobs: Mutex<Option<(JobList, f64)>>,
    /// Whether a thread has taken the jobs (changed under the pool's lock).
    claimed: AtomicBool,
    fb: FbPtrs<'static>,
    geometry: (i32, i32, i32),
    /// After its commands, each tile is copied into this caller buffer (glFinish).
    copy: Option<CopyTarget>,
    /// Next tile to claim, and tiles finished.
    next: AtomicUsize,
    done: AtomicUsize,
    owner: Arc<Owner>,
    /// With SOFTGL_PROFILE: each claim's tile CPU time and the thread that ran it.
    times: Option<Box<[(AtomicU64, AtomicUsize)]>>,
}

impl Segment {
    fn new(fb: FbPtrs<'static>, geometry: (i32, i32, i32), owner: Arc<Owner>) -> Segment {
        Segment {
            frame: OnceLock::new(),
            jobs: Mutex::new(None),
            claimed: AtomicBool::new(false),
            fb,
            geometry,
            copy: None,
            next: AtomicUsize::new(0),
            done: AtomicUsize::new(0),
            owner,
            times: profile::enabled()
                .then(|| (0..ntiles(geometry)).map(|_| (AtomicU64::new(0), AtomicUsize::new(0))).collect()),
        }
    }

    /// A frame recorded on the calling thread.
    pub(super) fn ready(
        mut frame: Frame,
        fb: FbPtrs<'static>,
        geometry: (i32, i32, i32),
        owner: Arc<Owner>,
    ) -> Segment {
        frame.seal();
        let s = Segment::new(fb, geometry, owner);
        let _ = s.frame.set(frame);
        s.claimed.store(true, Ordering::Relaxed);
        s
    }

    /// A frame whose tiles are copied into the caller's buffer `d` after their commands.
    pub(super) fn copy_out(
        frame: Frame,
        d: Drawable,
        fb: FbPtrs<'static>,
        geometry: (i32, i32, i32),
        owner: Arc<Owner>,
    ) -> Segment {
        let mut s = Segment::ready(frame, fb, geometry, owner);
        s.copy = Some(CopyTarget(d));
        s
    }

    /// Deferred draws, to be run into a frame of their own.
    pub(super) fn job(
        jobs: JobList,
        fb: FbPtrs<'static>,
        geometry: (i32, i32, i32),
        depth_max: f64,
        owner: Arc<Owner>,
    ) -> Segment {
        let s = Segment::new(fb, geometry, owner);
        *s.jobs.lock().unwrap_or_else(|e| e.into_inner()) = Some((jobs, depth_max));
        s
    }

    fn ntiles(&self) -> usize {
        ntiles(self.geometry)
    }

    /// Run the deferred draws into a new frame.
    fn run_jobs(&self) {
        let Some((list, depth_max)) = self.jobs.lock().unwrap_or_else(|e| e.into_inner()).take() else { return };
        let t0 = profile::enabled().then(profile::thread_cpu_ns);
        let mut frame = self.owner.spare(self.ntiles()).unwrap_or_else(|| Frame::new(self.ntiles()));
        frame.states = list.states;
        frame.state_base = list.state_base;
        let mut rec = Recorder::new(frame, self.geometry, depth_max, self.fb.samples() > 1);
        for job in list.jobs {
            // A panicking draw loses its own primitives only, and is reported.
            if let Err(p) = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job(&mut rec))) {
                self.owner.caught("a deferred draw (its primitives are lost)", p);
            }
        }
        let mut frame = rec.frame;
        frame.seal();
        let _ = self.frame.set(frame);
        if let Some(t0) = t0 {
            profile::job(profile::thread_cpu_ns() - t0);
        }
    }
}

impl Drop for Segment {
    fn drop(&mut self) {
        // The last reference goes after every tile is finished: recycle the storage.
        if let Some(mut f) = self.frame.take() {
            f.clear();
            self.owner.spare.lock().unwrap_or_else(|e| e.into_inner()).push(f);
        }
    }
}

struct Pool {
    queue: Mutex<VecDeque<Arc<Segment>>>,
    /// Signalled when a segment is queued, gets its frame, or is finished.
    changed: Condvar,
    /// Bumped (under the lock) at each of those signals, so a thread about to sleep can
    /// spin on it first.
    generation: AtomicUsize,
}

impl Pool {
    /// Wake the waiters: called with the queue locked.
    fn signal(&self) {
        self.generation.fetch_add(1, Ordering::Release);
        self.changed.notify_all();
    }
}

fn pool() -> &'static Pool {
    static POOL: OnceLock<Pool> = OnceLock::new();
    static STARTED: OnceLock<()> = OnceLock::new();
    let p = POOL.get_or_init(|| Pool {
        queue: Mutex::new(VecDeque::new()),
        changed: Condvar::new(),
        generation: AtomicUsize::new(0),
    });
    STARTED.get_or_init(|| {
        for i in 1..threads() {
            // A pool thread that cannot start only leaves more work to the waiting thread.
            let _ = std::thread::Builder::new().name(format!("softgl-raster-{i}")).spawn(move || {
                profile::set_worker(i);
                let mut frags = Frags::new();
                help(&mut frags, || false);
            });
        }
    });
    p
}

fn lock(p: &Pool) -> MutexGuard<'_, VecDeque<Arc<Segment>>> {
    // Tiles and jobs run outside the lock and catch their panics, so a poisoned queue is
    // still consistent.
    p.queue.lock().unwrap_or_else(|e| e.into_inner())
}

/// Queue a segment behind the ones handed over before it.
pub(super) fn submit(s: Segment) {
    if s.ntiles() == 0 {
        // Nothing to draw into (and a segment without tiles would never retire).
        return;
    }
    let p = pool();
    let mut q = lock(p);
    s.owner.pending.fetch_add(1, Ordering::AcqRel);
    q.push_back(Arc::new(s));
    p.signal();
}

/// Work with the pool until at most `max` of `owner`'s segments are unfinished.
pub(super) fn wait(owner: &Arc<Owner>, max: usize) {
    if owner.pending.load(Ordering::Acquire) <= max {
        return;
    }
    let mut frags = Frags::new();
    let t0 = profile::enabled().then(profile::thread_cpu_ns);
    help(&mut frags, || owner.pending.load(Ordering::Acquire) <= max);
    if let Some(t0) = t0 {
        profile::helped(profile::thread_cpu_ns() - t0);
    }
}

/// The calling thread's access to an owner's framebuffer outside the segments: while it is
/// held no segment of the owner is being rasterized and none starts (a later one waits at
/// the queue's front, and with it everything behind it), and no other thread holds it. The
/// holder must not wait for the pool.
pub(crate) struct Exclusive(Arc<Owner>);

/// Wait until none of `owner`'s segments is unfinished (helping the pool) and no other thread
/// has exclusive access, then take it.
pub(crate) fn exclusive(owner: &Arc<Owner>) -> Exclusive {
    let p = pool();
    loop {
        wait(owner, 0);
        let mut q = lock(p);
        loop {
            if owner.pending.load(Ordering::Acquire) != 0 {
                break; // queued meanwhile: help again
            }
            if !owner.blocked.load(Ordering::Relaxed) {
                owner.blocked.store(true, Ordering::Relaxed);
                return Exclusive(owner.clone());
            }
            q = p.changed.wait(q).unwrap_or_else(|e| e.into_inner());
        }
    }
}

impl Drop for Exclusive {
    fn drop(&mut self) {
        let p = pool();
        let _q = lock(p);
        self.0.blocked.store(false, Ordering::Relaxed);
        p.signal();
    }
}

enum Task {
    Raster(Arc<Segment>),
    Jobs(Arc<Segment>),
}

/// Rasterize the front segment's unclaimed tiles when its frame is ready, else run the
/// earliest unclaimed jobs, until `done` says so (checked under the lock, where segments
/// finish).
fn help(frags: &mut Frags, done: impl Fn() -> bool) {
    let p = pool();
    loop {
        let task = {
            let mut q = lock(p);
            loop {
                if done() {
                    return;
                }
                if let Some(s) = q.front() {
                    if s.frame.get().is_some()
                        && s.next.load(Ordering::Relaxed) < s.ntiles()
                        && !s.owner.blocked.load(Ordering::Relaxed)
                    {
                        break Task::Raster(s.clone());
                    }
                }
                if let Some(s) = q.iter().find(|s| !s.claimed.load(Ordering::Relaxed)) {
                    s.claimed.store(true, Ordering::Relaxed);
                    break Task::Jobs(s.clone());
                }
                // Nothing to take: the front's frame is being recorded or its last tiles
                // are being rasterized; whoever finishes signals.
                let g = p.generation.load(Ordering::Acquire);
                drop(q);
                spin_while_unchanged(p, g);
                q = lock(p);
                if p.generation.load(Ordering::Acquire) == g {
                    q = p.changed.wait(q).unwrap_or_else(|e| e.into_inner());
                }
            }
        };
        match task {
            Task::Raster(s) => raster(p, &s, frags),
            Task::Jobs(s) => {
                s.run_jobs();
                let _q = lock(p);
                p.signal();
            }
        }
    }
}

/// How long a thread with nothing to take spins before it sleeps on the condition variable.
/// Waking a sleeping thread took tens of microseconds on the VM measured, which is several
/// percent of a one-millisecond frame, paid at every hand-over and at the end of every
/// flush; a bounded spin on a generation counter sees the change at once. Measured on
/// bench_gears (medians of 5 alternated runs, 2 threads): no spin 0.82 ms, 20 us 0.79,
/// 100 us 0.73, 1000 us 0.76; the small-triangle scenes did not move. Bounded, so an idle
/// pool stops using the CPU 0.1 ms after its last work.
const SPIN_MICROS: u128 = 100;

/// Spin for at most [`SPIN_MICROS`] until the pool's generation moves on from `g`.
fn spin_while_unchanged(p: &Pool, g: usize) {
    let start = std::time::Instant::now();
    loop {
        // The clock is read once per 64 polls (a few microseconds of pause instructions).
        for _ in 0..64 {
            if p.generation.load(Ordering::Acquire) != g {
                return;
            }
            std::hint::spin_loop();
        }
        if start.elapsed().as_micros() >= SPIN_MICROS {
            return;
        }
    }
}

/// Claim and rasterize tiles of `seg` until none is left; the thread finishing the last one
/// retires the segment.
fn raster(p: &Pool, seg: &Arc<Segment>, frags: &mut Frags) {
    let Some(frame) = seg.frame.get() else { return };
    let n = seg.ntiles();
    loop {
        let k = seg.next.fetch_add(1, Ordering::Relaxed);
        if k >= n {
            return;
        }
        let t = frame.tile_at(k);
        // SAFETY: the counter hands claim `k` to this thread alone and `tile_at` is a
        // permutation of the tiles (`Frame::seal`), so tile `t` of this segment too; no
        // other segment of the same framebuffer is rasterized before this one is retired;
        // the renderer does not touch the pixels until its segments are finished (see
        // `Renderer::hand_over`).
        let mut view = unsafe { TileView::new(seg.fb, tile_rect(t, seg.geometry)) };
        let t0 = seg.times.as_ref().map(|_| profile::thread_cpu_ns());
        // A panicking tile still counts as finished, or the segment would never retire and
        // every later wait would hang; the panic is reported.
        if let Err(p) = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            frame.raster_tile(t, &mut view, frags);
            if let Some(CopyTarget(d)) = &seg.copy {
                d.copy_rect(&mut view);
            }
        })) {
            seg.owner.caught("a tile (its pixels of this segment are lost)", p);
        }
        if let (Some(times), Some(t0)) = (&seg.times, t0) {
            times[k].0.store(profile::thread_cpu_ns() - t0, Ordering::Relaxed);
            times[k].1.store(profile::worker(), Ordering::Relaxed);
        }
        // AcqRel: the retiring thread (and, through the lock, the waiter) sees every tile's
        // writes.
        if seg.done.fetch_add(1, Ordering::AcqRel) + 1 == n {
            if let Some(times) = &seg.times {
                // Every tile's time is in (the AcqRel count above orders their stores).
                let tiles: Vec<(usize, u64)> =
                    times.iter().map(|(t, w)| (w.load(Ordering::Relaxed), t.load(Ordering::Relaxed))).collect();
                profile::segment(&tiles);
            }
            let mut q = lock(p);
            let front = q.pop_front();
            debug_assert!(front.as_ref().is_some_and(|f| Arc::ptr_eq(f, seg)));
            seg.owner.pending.fetch_sub(1, Ordering::AcqRel);
            p.signal();
            drop(q);
            drop(front);
            return;
        }
    }
}
