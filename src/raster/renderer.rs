//! The renderer: the framebuffer and what is being recorded into it, and the policy of when
//! recorded work moves on: which draws are deferred to the raster threads and how they are
//! gathered into jobs, when a frame is handed over or flushed, how many segments may be in
//! flight, the draw-state snapshots primitives refer to (and the image bytes they keep
//! alive), and the framebuffer's pixels for reads and the copy into the caller's buffer
//! once everything recorded is rasterized. Binning itself is `bins`.
//!
//! With more than one thread (see [`threads`]), draws are *deferred*: the vertex stage of a
//! draw runs as a job on the raster threads, recording into a frame of its own, and frames
//! are rasterized in the order the draws were issued (see `workers`). With one thread, draws
//! are recorded on the calling thread into the renderer's frame.

use super::bins::{Cmd, Frame, Job, JobList, Recorder};
use super::workers;
use crate::base::geom::TILE;
use crate::fragment::{DrawState, Frags};
use crate::framebuffer::clear::ClearCmd;
use crate::framebuffer::copy_out::Drawable;
use crate::framebuffer::view::{FbPtrs, TileView};
use crate::framebuffer::{ColorBuffer, ColorTarget, Framebuffer};
use std::sync::Arc;

/// Recorded data above which the frame is flushed early (bounds memory for huge scenes
/// drawn with one thread).
const FLUSH_BYTES: usize = 64 << 20;

/// Bytes of texture images and pixel rectangles that the frame's snapshots hold, beyond
/// which the frame is handed over (and waited for, as at `SEGMENT_CMDS`), so that the
/// images it keeps alive stay bounded: a program that makes a new texture for every draw
/// (piglit streaming-texture-leak: 5000 draws, each with its own 4 MB texture) otherwise
/// kept a segment's worth of them, 1.8 GB for 450 draws, and paid a page fault for every
/// 4 KB of the fresh memory each new image took.
const SNAPSHOT_BYTES: usize = 64 << 20;

/// Binned commands after which the frame recorded on the calling thread (clears, pixel
/// rectangles) is handed to the raster threads, so they start on it while recording goes
/// on. Big enough that a hand-over (a lock, a wake-up, a walk over the bins) is noise
/// against the segment's work.
const SEGMENT_CMDS: usize = 8192;

/// Vertices of deferred draws gathered into one job (one frame, set up by one thread):
/// enough that a 200k-triangle frame makes a few dozen jobs, not thousands of frames.
const JOB_VERTICES: usize = 12 * 1024;

/// Vertices from which a draw is deferred even when no job is gathering.
const DEFER_MIN_VERTICES: usize = 48;

/// Deferred vertices at a flush from which they are split into one job per thread
/// (`Renderer::submit_jobs_at_flush`).
const SPLIT_MIN_VERTICES: usize = 512;

/// Deferred draws per job at most: each holds a batch until the job has run.
const JOB_DRAWS: usize = 256;

/// Segments handed over and not rasterized yet above which the calling thread stops to help
/// the raster threads: keeps a few jobs ready ahead of rasterization and bounds memory.
const MAX_IN_FLIGHT: usize = 6;

/// Commands in a flush below which it is rasterized on the calling thread.
const PARALLEL_MIN_COMMANDS: usize = 512;
/// Pixels of primitive bounding boxes in a flush from which it is rasterized in parallel
/// whatever the command count (four full-screen quads are a few dozen commands).
const PARALLEL_MIN_AREA: u64 = 256 * 256;

/// Threads that set up and rasterize: SOFTGL_THREADS, else one per available core (the
/// calling thread is one of them while it waits for the others).
pub fn threads() -> usize {
    static N: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *N.get_or_init(|| {
        std::env::var("SOFTGL_THREADS")
            .ok()
            .and_then(|v| v.parse::<usize>().ok())
            .filter(|&n| n > 0)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
            .min(64)
    })
}

/// The framebuffer plus the frame being recorded into it.
pub struct Renderer {
    /// Private: its pixels may be being written by the raster threads; `pixels` and
    /// `pixels_mut` wait for them.
    fb: Framebuffer,
    rec: Recorder,
    /// Index of the snapshot new primitives use; None when state changed since.
    current_state: Option<u32>,
    /// The same for bitmaps (whose snapshot differs), valid while it is in the frame being
    /// recorded (it is not carried over to the next).
    bitmap_state: Option<u32>,
    /// Deferred draws gathered for the next job.
    open: Option<JobList>,
    /// This renderer's side of the raster threads (created at the first hand-over).
    owner: Option<Arc<workers::Owner>>,
    /// The application holds a pointer into the storage (OSMesaGetDepthBuffer): every
    /// flush then writes pending lazy clears, so what it reads there is the image.
    exposed: bool,
    /// The color buffers what is recorded draws into: fixed between flushes, so a segment
    /// (and a frame rasterized here) writes one target.
    target: ColorTarget,
    /// Something was drawn or written since [`Renderer::take_drawn`] last asked (a framebuffer
    /// object's texture images are copied back only then).
    drawn: bool,
    /// Something was drawn (or the framebuffer is new) since the image was last copied into
    /// the caller's buffer: [`Renderer::finish_into`] copies only then, as Mesa's OSMesa
    /// does, so a buffer the application has moved on from (rebound another, freed, reused
    /// after glFinish) is never written again.
    unshown: bool,
}

impl Drop for Renderer {
    fn drop(&mut self) {
        // The raster threads write into `fb` through raw pointers: they must be done first.
        self.wait_segments(0);
    }
}

impl Renderer {
    pub fn new(fb: Framebuffer) -> Renderer {
        let geometry = ((fb.width + TILE - 1) / TILE, fb.width, fb.height);
        let depth_max = fb.depth.as_ref().map_or(1.0, |d| d.max_value() as f64);
        let rec = Recorder::new(Frame::new(workers::ntiles(geometry)), geometry, depth_max, fb.samples > 1);
        // Renderers drawing into shared storage share its side of the pool, so that their
        // segments are ordered and exclusive access waits for all of them.
        let owner = fb.share.as_ref().map(|s| s.owner.clone());
        Renderer {
            fb,
            rec,
            current_state: None,
            bitmap_state: None,
            open: None,
            owner,
            exposed: false,
            target: ColorTarget::Front,
            drawn: false,
            unshown: true,
        }
    }

    /// Whether anything was drawn into the framebuffer (or written through
    /// [`Renderer::note_written`]) since the last call.
    pub fn take_drawn(&mut self) -> bool {
        std::mem::take(&mut self.drawn)
    }

    /// Keep the storage free of pending lazy clears after every flush, as for storage the
    /// application holds: a framebuffer object's images are also reached through other
    /// framebuffers (each with pending clears of its own) and copied into textures.
    pub fn keep_resolved(&mut self) {
        self.exposed = true;
    }

    /// After a flush, forget the current snapshot, so that nothing here holds the texture
    /// objects it samples (which would make the next change to them copy the object).
    pub fn release_snapshots(&mut self) {
        self.flush();
        self.invalidate_state();
        let f = &mut self.rec.frame;
        let next = f.state_base.wrapping_add(f.states.len() as u32);
        f.clear();
        f.state_base = next;
    }

    /// Draw into `t` from now on (the front buffer when there is no back one): what is
    /// recorded for the old target is rasterized first.
    pub fn set_target(&mut self, t: ColorTarget) {
        let t = self.fb.target(t);
        if t != self.target {
            self.flush();
            self.target = t;
        }
        self.sync_front();
    }

    /// Before drawing into the front buffer of shared storage: after a swap its content is
    /// the shown image, copied into its storage now.
    pub fn sync_front(&mut self) {
        if self.target.bits() & ColorBuffer::Front.bit() != 0 {
            if let Some(share) = self.fb.share.clone() {
                share.materialize_front(&mut self.fb);
            }
        }
    }

    /// `b` was written directly (through [`Renderer::pixels_of`]).
    pub fn note_written(&mut self, b: ColorBuffer) {
        self.drawn = true;
        self.unshown = true;
        if let (ColorBuffer::Front, Some(share)) = (self.fb.buffer(b), &self.fb.share) {
            share.note_front_drawn();
        }
    }

    /// Work for the current target has reached (or is on its way to) the storage: a shown
    /// front buffer is out of date.
    fn note_drawn(&mut self) {
        self.drawn = true;
        if self.target.bits() & ColorBuffer::Front.bit() != 0 {
            if let Some(share) = &self.fb.share {
                share.note_front_drawn();
            }
        }
    }

    /// Whether the raster threads caught a panic in this renderer's work since the last
    /// call (each printed when caught).
    pub fn take_worker_panics(&self) -> bool {
        self.owner.as_ref().is_some_and(|o| o.take_panics() > 0)
    }

    /// The color buffers drawing writes.
    pub fn target(&self) -> ColorTarget {
        self.target
    }

    /// As `Renderer::pixels_mut` with color buffer `b` (the front one without a back
    /// buffer) as the framebuffer's `color`, for reading it (glReadPixels, glCopyPixels,
    /// glCopyTexImage, glAccum) or writing it directly (glAccum's GL_RETURN). The back buffer
    /// trades places with the front one until the guard is dropped.
    pub fn pixels_of(&mut self, b: ColorBuffer) -> Pixels<'_> {
        let b = self.fb.buffer(b);
        self.flush();
        if let (ColorBuffer::Front, Some(share)) = (b, self.fb.share.clone()) {
            share.materialize_front(&mut self.fb);
        }
        let exclusive = self.fb.share.as_ref().map(|s| s.exclusive());
        self.fb.resolve_lazy_clears();
        let exchanged = b == ColorBuffer::Back;
        if exchanged {
            self.fb.exchange_color();
        }
        Pixels { fb: &mut self.fb, exchanged, unshown: &mut self.unshown, _exclusive: exclusive }
    }

    /// As [`Renderer::pixels_of`], for reading only: a multisample framebuffer's pixels
    /// resolved into a single-sample copy (`framebuffer::resolve`), as every read of a
    /// window with sample buffers sees them (GL 1.3, 4.3.2); a single-sample one's own.
    pub fn resolved_of(&mut self, b: ColorBuffer) -> Readable<'_> {
        let px = self.pixels_of(b);
        let copy = if px.samples > 1 { crate::framebuffer::resolve::resolved(&px) } else { None };
        Readable { copy, px }
    }

    /// The framebuffer's description (size, formats, which buffers exist). Its pixel
    /// contents are only meaningful through [`Renderer::pixels`], which waits for the
    /// raster threads.
    pub fn fb(&self) -> &Framebuffer {
        &self.fb
    }

    /// The framebuffer with everything recorded rasterized into it, for reading or writing
    /// its pixels (accumulation, depth and stencil reads); the front color buffer is
    /// `color`. While the guard lives, shared storage is this thread's alone.
    pub fn pixels(&mut self) -> Pixels<'_> {
        self.pixels_of(ColorBuffer::Front)
    }

    /// As [`Renderer::pixels`], for storage whose address is handed to the application,
    /// which may read it after later flushes without asking again (OSMesa's own buffers,
    /// never shared).
    pub fn pixels_exposed(&mut self) -> &mut Framebuffer {
        self.exposed = true;
        self.flush();
        self.fb.resolve_lazy_clears();
        &mut self.fb
    }

    fn geometry(&self) -> (i32, i32, i32) {
        (self.rec.tiles_x, self.rec.width, self.rec.height)
    }

    /// Forget the current snapshot: the next draw records a new one.
    pub fn invalidate_state(&mut self) {
        self.current_state = None;
        self.bitmap_state = None;
    }

    /// Snapshot index for a bitmap, recording `make()` if state changed or the snapshot is
    /// not in the frame being recorded (frames hand over every few thousand commands).
    pub fn bitmap_state_index(&mut self, make: impl FnOnce(&Framebuffer) -> DrawState) -> u32 {
        let f = &self.rec.frame;
        if let Some(i) = self.bitmap_state {
            if (i.wrapping_sub(f.state_base) as usize) < f.states.len() {
                return i;
            }
        }
        let s = make(&self.fb);
        let i = self.push_state(s);
        self.bitmap_state = Some(i);
        i
    }

    /// The current snapshot, if any (the one `state_index` returns without calling `make`).
    pub fn current_state(&self) -> Option<&DrawState> {
        let f = &self.rec.frame;
        self.current_state.and_then(|i| f.states.get(i.wrapping_sub(f.state_base) as usize)).map(|s| &**s)
    }

    /// Whether new primitives have a snapshot (`state_index` will not call its `make`).
    pub fn has_current_state(&self) -> bool {
        self.current_state.is_some()
    }

    /// Snapshot index for new primitives, recording `make()` if state changed.
    pub fn state_index(&mut self, make: impl FnOnce(&Framebuffer) -> DrawState) -> u32 {
        if let Some(i) = self.current_state {
            return i;
        }
        let s = make(&self.fb);
        let i = self.push_state(s);
        self.current_state = Some(i);
        i
    }

    /// Record a snapshot used only by the primitive added next (a pixel rectangle); the
    /// current snapshot stays current.
    pub fn push_state(&mut self, s: DrawState) -> u32 {
        let bytes = images_added(self.rec.frame.states.last().map(|p| &**p), &s);
        if bytes > 0 && self.rec.frame.snapshot_bytes + bytes > SNAPSHOT_BYTES && !self.rec.frame.is_idle() {
            self.images_full();
        }
        let f = &mut self.rec.frame;
        f.snapshot_bytes += bytes;
        f.states.push(Arc::new(s));
        f.state_base.wrapping_add(f.states.len() as u32 - 1)
    }

    /// The frame's snapshots hold [`SNAPSHOT_BYTES`] of images: hand it over, or flush it with
    /// one thread, so that its images are released.
    #[cold]
    fn images_full(&mut self) {
        if threads() > 1 {
            self.submit_jobs();
            self.hand_over();
            // At most one other segment in flight: with MAX_IN_FLIGHT, raster threads slowed
            // by other processes let 6 segments of SNAPSHOT_BYTES each pile up (measured: a
            // 739 MB peak in CI where an idle machine peaks near 200 MB).
            self.wait_segments(1);
        } else {
            self.flush();
        }
    }

    /// What a new frame carries over from the current one: the current snapshot, and the
    /// index after the last one recorded.
    fn carry(&self) -> (Option<Arc<DrawState>>, u32) {
        let f = &self.rec.frame;
        let keep = self.current_state.map(|i| f.states[i.wrapping_sub(f.state_base) as usize].clone());
        (keep, f.state_base.wrapping_add(f.states.len() as u32))
    }

    /// Start the (empty) frame with what `carry` kept: the current snapshot keeps its index.
    fn start_frame(&mut self, (keep, next): (Option<Arc<DrawState>>, u32)) {
        match (keep, self.current_state) {
            (Some(s), Some(i)) => {
                self.rec.frame.states.push(s);
                self.rec.frame.state_base = i;
            }
            _ => self.rec.frame.state_base = next,
        }
    }

    /// Whether a draw of `vertices` vertices runs as a deferred job ([`Renderer::defer`])
    /// rather than on the calling thread into [`Renderer::record`]. Tiny draws (one-triangle
    /// glBegin/glEnd blocks) cost more to hand over than to set up, so they are recorded
    /// here, unless they come among deferred draws (a job is gathering), where staying
    /// deferred saves cutting the work into many small segments.
    pub fn defers(&self, vertices: usize) -> bool {
        threads() > 1 && (vertices >= DEFER_MIN_VERTICES || self.open.is_some())
    }

    /// The recorder of the calling thread, for a draw or pixel rectangle recorded now
    /// (after the deferred draws issued before it). Call [`Renderer::end_primitive`] after.
    pub fn record(&mut self) -> &mut Recorder {
        self.submit_jobs();
        self.unshown = true;
        &mut self.rec
    }

    /// After recording through [`Renderer::record`]: the frame may be handed to the raster
    /// threads here, or flushed when it has grown past `FLUSH_BYTES`.
    #[inline]
    pub fn end_primitive(&mut self) {
        if self.rec.frame.cmds >= SEGMENT_CMDS {
            self.segment_full();
        }
    }

    #[cold]
    fn segment_full(&mut self) {
        if threads() > 1 {
            self.hand_over();
            self.wait_segments(MAX_IN_FLIGHT);
        } else if self.rec.frame.recorded_bytes() > FLUSH_BYTES {
            self.flush();
        }
    }

    /// Defer a draw of `vertices` vertices that uses snapshot `state` (the current one): it
    /// joins the next job, after everything recorded before it.
    pub fn defer(&mut self, state: u32, vertices: usize, job: Job) {
        self.unshown = true;
        if !self.rec.frame.is_idle() {
            // Recorded on this thread before the draw: it goes first.
            self.hand_over();
        }
        let f = &self.rec.frame;
        let snapshot = f.states[state.wrapping_sub(f.state_base) as usize].clone();
        let list = self.open.get_or_insert_with(|| JobList {
            jobs: Vec::new(),
            states: Vec::new(),
            state_base: state,
            vertices: 0,
            sizes: Vec::new(),
        });
        // Snapshot indices of successive draws only grow; indices in between (used by
        // nothing in this job) get the same snapshot so the offsets stay dense.
        while list.state_base.wrapping_add(list.states.len() as u32) <= state {
            list.states.push(snapshot.clone());
        }
        list.jobs.push(job);
        list.vertices += vertices;
        list.sizes.push(vertices);
        if list.vertices >= JOB_VERTICES || list.jobs.len() >= JOB_DRAWS {
            self.submit_jobs();
            self.wait_segments(MAX_IN_FLIGHT);
        }
    }

    /// Hand the gathered deferred draws over as one job.
    fn submit_jobs(&mut self) {
        let Some(list) = self.open.take() else { return };
        self.submit_job(list);
    }

    fn submit_job(&mut self, list: JobList) {
        self.note_drawn();
        let (geometry, depth_max) = (self.geometry(), self.rec.depth_max);
        self.submit(self.target, |fb, owner| workers::Segment::job(list, fb, geometry, depth_max, owner));
    }

    /// At a flush: hand the gathered draws over as one job per thread, each with about the
    /// same number of vertices, when there are enough, so that every thread runs the vertex
    /// stage (a frame's last job, or its only one for a scene such as bench_gears, had one
    /// thread set it up while the others waited; measured there, 60-100 us of waiting
    /// per frame). They are rasterized in order like any segments.
    fn submit_jobs_at_flush(&mut self) {
        let Some(list) = self.open.take() else { return };
        if threads() == 1 || list.vertices < SPLIT_MIN_VERTICES {
            return self.submit_job(list);
        }
        for part in list.split(threads()) {
            self.submit_job(part);
        }
    }

    /// This renderer's side of the pool.
    fn owner(&mut self) -> Arc<workers::Owner> {
        self.owner.get_or_insert_with(|| Arc::new(workers::Owner::default())).clone()
    }

    /// Queue the segment `make` builds from the framebuffer's pointers for drawing into
    /// `target` and [`Self::owner`].
    fn submit(
        &mut self,
        target: ColorTarget,
        make: impl FnOnce(FbPtrs<'static>, Arc<workers::Owner>) -> workers::Segment,
    ) {
        let owner = self.owner();
        // SAFETY: the segment writes `fb` until it is finished; `fb` is neither moved,
        // reallocated nor read for pixels before `wait_segments(0)` returns (every pixel access
        // goes through `pixels`/`pixels_mut`, which flush, and `Drop` waits), so the pointers
        // outlive their use even though their lifetime is erased.
        let fb = unsafe { FbPtrs::with_target(&mut self.fb, target).detach() };
        workers::submit(make(fb, owner));
    }

    /// Record a clear. A clear of the whole framebuffer that writes every channel of every
    /// buffer makes everything recorded before it dead, so the frame restarts from it.
    pub fn clear(&mut self, c: ClearCmd) {
        self.submit_jobs();
        self.unshown = true;
        if c.covers_everything(&self.fb) {
            // Nothing recorded before it survives. Each tile keeps the clear pending until
            // something draws into it (see framebuffer/clear.rs).
            self.reset_frame();
        }
        let f = &mut self.rec.frame;
        let idx = f.clears.len() as u32;
        let r = c.rect;
        if r.is_empty() {
            return;
        }
        for ty in r.y0 / TILE..=(r.y1 - 1) / TILE {
            for tx in r.x0 / TILE..=(r.x1 - 1) / TILE {
                f.push((ty * self.rec.tiles_x + tx) as usize, Cmd::Clear(idx));
            }
        }
        f.clears.push(c);
        self.end_primitive();
    }

    /// Empty the frame being recorded, keeping the current snapshot.
    fn reset_frame(&mut self) {
        let carried = self.carry();
        self.rec.frame.clear();
        self.start_frame(carried);
    }

    /// Hand the frame recorded so far to the raster threads as the next segment and start a
    /// new one (the current snapshot carries over).
    fn hand_over(&mut self) {
        if self.rec.frame.is_idle() {
            return;
        }
        let ntiles = self.rec.frame.ntiles();
        let spare = self.owner().spare(ntiles).unwrap_or_else(|| Frame::new(ntiles));
        let carried = self.carry();
        let frame = std::mem::replace(&mut self.rec.frame, spare);
        self.start_frame(carried);
        let geometry = self.geometry();
        self.note_drawn();
        self.submit(self.target, |fb, owner| workers::Segment::ready(frame, fb, geometry, owner));
    }

    /// Help the raster threads until at most `max` of this renderer's segments are unfinished.
    fn wait_segments(&mut self, max: usize) {
        if let Some(o) = &self.owner {
            workers::wait(o, max);
        }
    }

    /// [`Renderer::flush`], then copy the image into the caller's buffer `d`. With threads,
    /// the copy is a segment of bands of whole rows after everything else, so the threads
    /// share it and each copies in memory order.
    pub fn finish_into(&mut self, d: &Drawable) {
        if !std::mem::replace(&mut self.unshown, false) {
            // Nothing new to show: the buffer keeps what the application made of it.
            self.flush();
            return;
        }
        let small = (self.fb.width as u64) * (self.fb.height.max(0) as u64) < PARALLEL_MIN_AREA;
        if threads() == 1 || small || d.width != self.fb.width || d.height != self.fb.height {
            // One thread, or an image whose copy costs less than handing it over.
            self.flush();
            let _x = self.fb.share.as_ref().map(|s| s.exclusive());
            d.copy_from(&mut self.fb);
            return;
        }
        self.finish_recorded();
        let (bands, geometry) = self.band_frame();
        let d = *d;
        // `d`'s buffer is valid until this returns, after the segment is finished.
        // The copy reads the front buffer (the caller's image).
        self.submit(ColorTarget::Front, |fb, owner| workers::Segment::copy_out(bands, d, fb, geometry, owner));
        self.wait_all();
    }

    /// An empty frame of bands of `TILE` whole rows, and its geometry (see `workers::tile_rect`).
    fn band_frame(&self) -> (Frame, (i32, i32, i32)) {
        let geometry = (0, self.fb.width, self.fb.height);
        (Frame::new(workers::ntiles(geometry)), geometry)
    }

    /// Hand over the gathered jobs and the frame recorded on this thread, or rasterize that
    /// frame here when it is small and nothing else is pending (the first part of a flush).
    fn finish_recorded(&mut self) {
        self.submit_jobs_at_flush();
        let pending = self.owner.as_ref().is_some_and(|o| !o.idle());
        if !self.rec.frame.is_idle() {
            let f = &self.rec.frame;
            if threads() > 1 && (pending || f.cmds >= PARALLEL_MIN_COMMANDS || f.area >= PARALLEL_MIN_AREA) {
                self.hand_over();
            } else {
                self.raster_here();
            }
        }
    }

    /// Rasterize the frame being recorded on this thread, after what was handed over.
    fn raster_here(&mut self) {
        self.wait_segments(0);
        self.note_drawn();
        // Shared storage: no other renderer's segment or thread reaches it meanwhile.
        let _x = self.fb.share.as_ref().map(|s| s.exclusive());
        let geometry = self.geometry();
        let ptrs = FbPtrs::with_target(&mut self.fb, self.target);
        let mut frags = Frags::new();
        let t0 = super::profile::enabled().then(super::profile::thread_cpu_ns);
        for t in 0..self.rec.frame.ntiles() {
            // SAFETY: one view at a time on this thread, the raster threads are idle for this
            // framebuffer (waited above, and kept so by the exclusive access for shared
            // storage), and `fb` is borrowed by `ptrs`.
            let mut view = unsafe { TileView::new(ptrs, workers::tile_rect(t, geometry)) };
            self.rec.frame.raster_tile(t, &mut view, &mut frags);
        }
        if let Some(t0) = t0 {
            super::profile::here(super::profile::thread_cpu_ns() - t0);
        }
    }

    /// Rasterize everything recorded, tile by tile, in recording order within each tile.
    /// Jobs and segments already handed over are finished by the raster threads with this
    /// thread's help; the rest is rasterized the same way, or on this thread alone when it
    /// is small and nothing else is pending. Each tile is processed by exactly one thread at a
    /// time, segment after segment, so the result does not depend on the number of threads.
    pub fn flush(&mut self) {
        self.finish_recorded();
        self.wait_all();
    }

    /// The end of a flush: wait for every segment handed over, start an empty frame, and
    /// keep storage the application holds up to date (`exposed`).
    fn wait_all(&mut self) {
        self.wait_segments(0);
        self.reset_frame();
        if self.exposed {
            self.fb.resolve_lazy_clears();
        }
    }
}

/// The framebuffer's pixels ([`Renderer::pixels_of`]): one color buffer in the place of the
/// front one, and exclusive access to shared storage.
pub struct Pixels<'a> {
    fb: &'a mut Framebuffer,
    exchanged: bool,
    /// The renderer's [`Renderer::unshown`], set by a mutable borrow of the pixels.
    unshown: &'a mut bool,
    /// Released after `Drop` has put the buffers back.
    _exclusive: Option<workers::Exclusive>,
}

impl std::ops::Deref for Pixels<'_> {
    type Target = Framebuffer;
    fn deref(&self) -> &Framebuffer {
        self.fb
    }
}

impl std::ops::DerefMut for Pixels<'_> {
    fn deref_mut(&mut self) -> &mut Framebuffer {
        *self.unshown = true;
        self.fb
    }
}

impl Drop for Pixels<'_> {
    fn drop(&mut self) {
        if self.exchanged {
            self.fb.exchange_color();
        }
    }
}

/// A framebuffer's pixels for reading ([`Renderer::resolved_of`]): its own, or a resolved
/// copy of a multisample one (sample 0's, the first plane, if memory for the copy was short).
pub struct Readable<'a> {
    copy: Option<Framebuffer>,
    px: Pixels<'a>,
}

impl std::ops::Deref for Readable<'_> {
    type Target = Framebuffer;
    fn deref(&self) -> &Framebuffer {
        self.copy.as_ref().unwrap_or(&self.px)
    }
}

/// Bytes of the texture images and the pixel rectangle that snapshot `s` holds and the
/// snapshot before it, `prev`, does not (texture objects are compared by identity: an
/// unchanged binding shares its object between snapshots).
fn images_added(prev: Option<&DrawState>, s: &DrawState) -> usize {
    let held = |o: &Arc<crate::texture::object::TextureObject>| {
        prev.is_some_and(|p| p.texture.iter().any(|t| Arc::ptr_eq(&t.obj, o)))
    };
    let textures: usize = s.texture.iter().filter(|t| !held(&t.obj)).map(|t| t.obj.bytes()).sum();
    let pixels = s.pixels.as_ref().map_or(0, |p| match &p.data {
        crate::fragment::pixels::PixelData::Color(v) => v.len() * 16,
        crate::fragment::pixels::PixelData::Depth(v) => v.len() * 4,
        crate::fragment::pixels::PixelData::Stencil(v, _) => v.len(),
        crate::fragment::pixels::PixelData::DepthStencil { depth, stencil, .. } => depth.len() * 4 + stencil.len(),
    });
    textures + pixels
}
