//! Deferred rendering: set-up primitives and clears are recorded into per-tile bins and
//! rasterized tile by tile later (glFinish, glFlush, glReadPixels, access to the OSMesa
//! buffers, or on the raster threads while recording goes on).
//!
//! Every command carries the index of the draw-state snapshot that was current when it was
//! recorded, so later state changes do not affect it. Tiles are independent: each reads the
//! shared set-up data and writes only its own 64x64 pixels.
//!
//! With more than one thread (see [`threads`]), draws are *deferred*: the vertex stage of a
//! draw runs as a job on the raster threads, recording into a frame of its own, and frames
//! are rasterized in the order the draws were issued (see `workers`). With one thread, draws
//! are recorded on the calling thread into the renderer's frame.

use super::setup::{Coverage, DepthArgs, Edge, Prim, WinPos, WinVert};
use super::triangle::{cover, rect_mask};
use super::workers;
use super::{BLOCK, FIXED_ONE};
use crate::base::geom::{Plane, Rect, TILE};
use crate::fragment::{self, DrawState, FragCtx, Frags};
use crate::framebuffer::clear::{self, ClearCmd};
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

/// A deferred draw: the vertex stage of one draw, recording into the job's frame.
pub type Job = Box<dyn FnOnce(&mut Recorder) + Send>;

#[derive(Clone, Copy, Debug)]
pub(super) enum Cmd {
    Prim(u32),
    Clear(u32),
}

/// What is recorded between flushes (or segment hand-overs): the bins of every tile and the
/// set-up data they refer to. Rasterizing reads it only, so tiles can share it.
#[derive(Default)]
pub(super) struct Frame {
    bins: Vec<Vec<Cmd>>,
    prims: Vec<Prim>,
    planes: Vec<Plane>,
    /// Ownership and boundary edges of antialiased polygons (`Coverage::SmoothPolygon`).
    edges: Vec<Edge>,
    /// Bitmaps' bits (`Coverage::Bitmap`).
    bits: Vec<u64>,
    /// Draw-state snapshots; a primitive's `state` is `state_base` plus an index into them.
    /// Indices grow across frames, so a snapshot carried into the next frame (or segment) keeps
    /// the index primitives set up before the hand-over were given.
    pub(super) states: Vec<Arc<DrawState>>,
    pub(super) state_base: u32,
    clears: Vec<ClearCmd>,
    /// Commands in all bins.
    cmds: usize,
    /// Pixels in the primitives' bounding boxes (within the framebuffer): the work a flush
    /// has ahead, which the command count misses for a few big primitives.
    area: u64,
    /// The order in which the raster threads claim the tiles ([`Frame::seal`]).
    order: Vec<u32>,
    /// Image bytes the snapshots brought in ([`SNAPSHOT_BYTES`]).
    snapshot_bytes: usize,
}

impl Frame {
    /// Everything recorded, printed (float values in their shortest exact form), for tests
    /// that compare two ways of recording the same primitives.
    #[cfg(test)]
    pub(super) fn dump(&self) -> String {
        format!("{:?}\n{:?}\n{:?}", self.bins, self.prims, self.planes)
    }

    pub(super) fn new(ntiles: usize) -> Frame {
        Frame { bins: vec![Vec::new(); ntiles], ..Frame::default() }
    }

    /// Forget everything, keeping the storage.
    pub(super) fn clear(&mut self) {
        for b in &mut self.bins {
            b.clear();
        }
        self.prims.clear();
        self.planes.clear();
        self.edges.clear();
        self.bits.clear();
        self.states.clear();
        self.clears.clear();
        self.cmds = 0;
        self.area = 0;
        self.order.clear();
        self.snapshot_bytes = 0;
    }

    /// Fix the order in which threads claim the tiles. When one bin holds over three times
    /// the mean command count of the used bins, the tiles with the most commands go first,
    /// then the rest (longest processing time first), so that the last tiles claimed are
    /// short ones and no thread is left with a long one while the others wait (measured on
    /// bench_gears, where a few tiles hold most of the gears); otherwise index order.
    pub(super) fn seal(&mut self) {
        self.order.clear();
        let (mut longest, mut used) = (0, 0);
        for b in &self.bins {
            longest = longest.max(b.len());
            used += !b.is_empty() as usize;
        }
        if longest * used <= 3 * self.cmds {
            // No tile much longer than the mean: index order, which keeps neighbouring tiles
            // (sharing primitives) together in time (measured: sorting cost bench_list 3%).
            return;
        }
        self.order.extend((0..self.bins.len() as u32).filter(|&t| !self.bins[t as usize].is_empty()));
        let bins = &self.bins;
        self.order.sort_by_key(|&t| std::cmp::Reverse(bins[t as usize].len()));
        self.order.extend((0..self.bins.len() as u32).filter(|&t| self.bins[t as usize].is_empty()));
        debug_assert_eq!(self.order.len(), self.bins.len());
    }

    /// The tile claimed `k`-th (see [`Frame::seal`]; in index order before it): a
    /// permutation of the tiles, which the raster threads' exclusive access relies on.
    #[inline]
    pub(super) fn tile_at(&self, k: usize) -> usize {
        if self.order.len() == self.bins.len() {
            self.order[k] as usize
        } else {
            k
        }
    }

    fn is_idle(&self) -> bool {
        self.prims.is_empty() && self.clears.is_empty()
    }

    pub(super) fn ntiles(&self) -> usize {
        self.bins.len()
    }

    fn push(&mut self, tile: usize, c: Cmd) {
        self.bins[tile].push(c);
        self.cmds += 1;
    }

    fn recorded_bytes(&self) -> usize {
        self.prims.len() * std::mem::size_of::<Prim>()
            + self.planes.len() * std::mem::size_of::<Plane>()
            + self.edges.len() * std::mem::size_of::<Edge>()
            + self.cmds * std::mem::size_of::<Cmd>()
    }

    /// Rasterize tile `t`'s commands in recording order.
    pub(super) fn raster_tile(&self, t: usize, view: &mut TileView, frags: &mut Frags) {
        let tile = view.rect();
        // Whether the tile's pending clear (if any) is written: before its first primitive.
        let mut resolved = false;
        let bin = &self.bins[t];
        for (k, cmd) in bin.iter().enumerate() {
            // The records of primitives a few commands ahead are fetched meanwhile: written
            // by another thread (or long ago), they missed the cache when first read
            // (measured on bench_small_blocks: the first loads of a record were 8% of the
            // time, and this takes 4% off; fetching the planes too gained nothing more).
            if let Some(Cmd::Prim(j)) = bin.get(k + PREFETCH_AHEAD) {
                let p = self.prims.as_ptr().wrapping_add(*j as usize) as *const u8;
                prefetch(p, std::mem::size_of::<Prim>());
            }
            match *cmd {
                Cmd::Clear(i) => {
                    self.clears[i as usize].record(view);
                    resolved = false;
                }
                Cmd::Prim(i) => {
                    if !resolved {
                        clear::resolve(view);
                        resolved = true;
                    }
                    let p = &self.prims[i as usize];
                    let ctx = FragCtx {
                        prim: p,
                        planes: &self.planes[p.var_off as usize..],
                        state: &self.states[p.state.wrapping_sub(self.state_base) as usize],
                    };
                    raster_prim(&ctx, (&self.edges, &self.bits), tile, frags, view);
                }
            }
        }
    }
}

/// How many commands ahead raster_tile fetches primitive records.
const PREFETCH_AHEAD: usize = 6;

/// Ask for the cache lines of `len` bytes from `p` (a hint: never faults, whatever `p`).
#[inline(always)]
fn prefetch(p: *const u8, len: usize) {
    #[cfg(target_arch = "x86_64")]
    for off in (0..len).step_by(64) {
        // SAFETY: prefetching reads nothing architecturally and cannot fault; the address
        // is computed with wrapping arithmetic.
        unsafe {
            std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(p.wrapping_add(off) as *const i8)
        };
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (p, len);
}

/// Where set-up primitives go: a frame and what binning needs to know of the framebuffer.
/// The renderer has one for what the calling thread records; each deferred job gets its own.
pub struct Recorder {
    pub(super) frame: Frame,
    tiles_x: i32,
    width: i32,
    height: i32,
    depth_max: f64,
}

impl Recorder {
    pub(super) fn new(frame: Frame, (tiles_x, width, height): (i32, i32, i32), depth_max: f64) -> Recorder {
        Recorder { frame, tiles_x, width, height, depth_max }
    }

    /// 2^bits - 1 of the depth buffer (1 without one).
    pub fn depth_max(&self) -> f64 {
        self.depth_max
    }

    /// Arena where set-up writes attribute planes.
    pub fn planes_mut(&mut self) -> &mut Vec<Plane> {
        &mut self.frame.planes
    }

    /// Arena of antialiased polygons' edges.
    pub fn edges_mut(&mut self) -> &mut Vec<Edge> {
        &mut self.frame.edges
    }

    /// Arena of bitmaps' bits.
    pub fn bits_mut(&mut self) -> &mut Vec<u64> {
        &mut self.frame.bits
    }

    /// Set up a triangle (as [`super::setup::triangle`]) straight into the frame and bin it.
    pub fn add_triangle(
        &mut self,
        v: [&WinVert; 3],
        flat: Option<&[f32]>,
        view: Rect,
        clip: Rect,
        depth: DepthArgs,
        state: u32,
    ) {
        self.add_triangle_at(
            [&v[0].pos, &v[1].pos, &v[2].pos],
            [v[0].var, v[1].var, v[2].var],
            flat,
            view,
            clip,
            depth,
            state,
        )
    }

    /// [`Recorder::add_triangle`] from positions and varyings apart: the vertex stage passes
    /// references to its stored positions rather than copies (a position copied field by
    /// field just before setup read it back stalled on store forwarding).
    #[allow(clippy::too_many_arguments)]
    pub fn add_triangle_at(
        &mut self,
        pos: [&WinPos; 3],
        var: [&[f32]; 3],
        flat: Option<&[f32]>,
        view: Rect,
        clip: Rect,
        depth: DepthArgs,
        state: u32,
    ) {
        #[cfg(target_arch = "x86_64")]
        if super::triangle::avx2() {
            // SAFETY: avx2() checked the CPU.
            return unsafe { self.add_triangle_avx2(pos, var, flat, view, clip, depth, state) };
        }
        self.add_triangle_body(pos, var, flat, view, clip, depth, state)
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn add_triangle_body(
        &mut self,
        pos: [&WinPos; 3],
        var: [&[f32]; 3],
        flat: Option<&[f32]>,
        view: Rect,
        clip: Rect,
        depth: DepthArgs,
        state: u32,
    ) {
        let planes = &mut self.frame.planes;
        if let Some(p) = super::setup::triangle_in(pos, var, flat, view, clip, depth, state, planes, None) {
            self.frame.prims.push(p);
            self.bin_last();
        }
    }

    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[allow(clippy::too_many_arguments)]
    #[target_feature(enable = "avx2")]
    unsafe fn add_triangle_avx2(
        &mut self,
        pos: [&WinPos; 3],
        var: [&[f32]; 3],
        flat: Option<&[f32]>,
        view: Rect,
        clip: Rect,
        depth: DepthArgs,
        state: u32,
    ) {
        self.add_triangle_body(pos, var, flat, view, clip, depth, state)
    }

    /// Set up and bin triangles `tris` in order, as [`Recorder::add_triangle_at`] does one by
    /// one without flat shading (the same records and planes), four at a time in AVX2 lanes
    /// (`setup4`) where the CPU has AVX2 and the polygon offset is 0. A triangle is three
    /// indices into `verts`: the window positions, and the varyings, the first `nvar` of
    /// each vertex's `stride` floats.
    pub fn add_triangles(
        &mut self,
        tris: &[[usize; 3]],
        verts: (&[WinPos], &[f32], usize, usize),
        view: Rect,
        clip: Rect,
        depth: DepthArgs,
        state: u32,
    ) {
        // A lone triangle (a one-triangle glBegin/glEnd) costs less set up alone than in lanes.
        #[cfg(target_arch = "x86_64")]
        if tris.len() > 1 && super::triangle::avx2() && depth.offset.to_bits() == 0 {
            // SAFETY: avx2() checked the CPU.
            return unsafe { self.add_triangles_avx2(tris, verts, view, clip, depth, state) };
        }
        let (win, var, stride, nvar) = verts;
        let var = |i: usize| &var[i * stride..i * stride + nvar];
        for t in tris {
            let pos = [&win[t[0]], &win[t[1]], &win[t[2]]];
            self.add_triangle_at(pos, [var(t[0]), var(t[1]), var(t[2])], None, view, clip, depth, state);
        }
    }

    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn add_triangles_avx2(
        &mut self,
        tris: &[[usize; 3]],
        verts: (&[WinPos], &[f32], usize, usize),
        view: Rect,
        clip: Rect,
        depth: DepthArgs,
        state: u32,
    ) {
        let (win, var, stride, nvar) = verts;
        let var = |i: usize| &var[i * stride..i * stride + nvar];
        let mut lanes = super::setup4::Lanes::default();
        for four in tris.chunks(4) {
            // Short groups repeat their first triangle in the spare lanes.
            let t = [
                four[0],
                *four.get(1).unwrap_or(&four[0]),
                *four.get(2).unwrap_or(&four[0]),
                *four.get(3).unwrap_or(&four[0]),
            ];
            // SAFETY: the CPU has AVX2 (this function's contract).
            if unsafe { lanes.fill(win, &t, view, clip, depth.max) } {
                for (i, t) in four.iter().enumerate() {
                    if let Some(p) = lanes.finish(i, [var(t[0]), var(t[1]), var(t[2])], state, &mut self.frame.planes) {
                        self.add_prim(p);
                    }
                }
            } else {
                for t in four {
                    let pos = [&win[t[0]], &win[t[1]], &win[t[2]]];
                    self.add_triangle_body(pos, [var(t[0]), var(t[1]), var(t[2])], None, view, clip, depth, state);
                }
            }
        }
    }

    /// Bin a set-up primitive into every tile its bounding box touches (and, for triangles,
    /// whose square is not entirely outside one edge).
    pub fn add_prim(&mut self, p: Prim) {
        self.frame.prims.push(p);
        self.bin_last();
    }

    /// Bin the last recorded primitive.
    #[inline]
    fn bin_last(&mut self) {
        let idx = self.frame.prims.len() as u32 - 1;
        let b = self.frame.prims[idx as usize].bbox;
        let tx0 = b.x0.max(0) / TILE;
        let ty0 = b.y0.max(0) / TILE;
        let tx1 = (b.x1 - 1).min(self.width - 1) / TILE;
        let ty1 = (b.y1 - 1).min(self.height - 1) / TILE;
        let (w, h) = (b.x1.min(self.width) - b.x0.max(0), b.y1.min(self.height) - b.y0.max(0));
        self.frame.area += (w.max(0) as u64) * (h.max(0) as u64);
        if tx0 == tx1 && ty0 == ty1 {
            // One tile: the bounding box (non-empty, within the framebuffer) meets it, so
            // the per-tile edge test below could only keep it.
            self.frame.push((ty0 * self.tiles_x + tx0) as usize, Cmd::Prim(idx));
        } else {
            self.bin_range(idx, (tx0, ty0, tx1, ty1));
        }
    }

    fn bin_range(&mut self, idx: u32, (tx0, ty0, tx1, ty1): (i32, i32, i32, i32)) {
        let f = &mut self.frame;
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                if let Coverage::Triangle(edges) = &f.prims[idx as usize].cov {
                    let step = FIXED_ONE * (TILE as i64 - 1);
                    let outside = edges.iter().any(|e| {
                        let v = e.at_pixel(tx * TILE, ty * TILE);
                        v + (e.a * step).max(0) + (e.b * step).max(0) < 0
                    });
                    if outside {
                        continue;
                    }
                }
                f.push((ty * self.tiles_x + tx) as usize, Cmd::Prim(idx));
            }
        }
    }
}

/// Deferred draws not handed over yet, and the snapshots they use.
pub(super) struct JobList {
    pub(super) jobs: Vec<Job>,
    pub(super) states: Vec<Arc<DrawState>>,
    pub(super) state_base: u32,
    vertices: usize,
    /// Vertices of each draw.
    sizes: Vec<usize>,
}

impl JobList {
    /// Split into `n` lists (fewer when there are fewer draws) of consecutive draws with
    /// about the same number of vertices each, in order, each with the same snapshots.
    fn split(mut self, n: usize) -> Vec<JobList> {
        let mut parts = Vec::with_capacity(n);
        for left in (2..=n).rev() {
            if self.sizes.len() < 2 {
                break;
            }
            // The last draws, at least one, holding about 1 / left of what remains.
            let want = self.vertices / left;
            let mut k = self.sizes.len() - 1;
            let mut tail = self.sizes[k];
            while k > 1 && tail + self.sizes[k - 1] <= want {
                k -= 1;
                tail += self.sizes[k];
            }
            parts.push(JobList {
                jobs: self.jobs.split_off(k),
                states: self.states.clone(),
                state_base: self.state_base,
                vertices: tail,
                sizes: self.sizes.split_off(k),
            });
            self.vertices -= tail;
        }
        parts.push(self);
        parts.reverse();
        parts
    }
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
        let rec = Recorder::new(Frame::new(workers::ntiles(geometry)), geometry, depth_max);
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
            unshown: true,
        }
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
        self.unshown = true;
        if let (ColorBuffer::Front, Some(share)) = (self.fb.buffer(b), &self.fb.share) {
            share.note_front_drawn();
        }
    }

    /// Work for the current target has reached (or is on its way to) the storage: a shown
    /// front buffer is out of date.
    fn note_drawn(&self) {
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

    /// As [`Renderer::pixels_mut`] with color buffer `b` (the front one without a back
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
            self.wait_segments(MAX_IN_FLIGHT);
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
        for t in 0..self.rec.frame.ntiles() {
            // SAFETY: one view at a time on this thread, the raster threads are idle for this
            // framebuffer (waited above, and kept so by the exclusive access for shared
            // storage), and `fb` is borrowed by `ptrs`.
            let mut view = unsafe { TileView::new(ptrs, workers::tile_rect(t, geometry)) };
            self.rec.frame.raster_tile(t, &mut view, &mut frags);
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

/// Rasterize one primitive inside one tile.
fn raster_prim(ctx: &FragCtx, (edges, bits): (&[Edge], &[u64]), tile: Rect, frags: &mut Frags, fb: &mut TileView) {
    let area = ctx.prim.bbox.intersect(tile);
    if area.is_empty() {
        return;
    }
    if let Coverage::SmoothPolygon { edges: e, n, own, n_own } = ctx.prim.cov {
        let boundary = &edges[e as usize..e as usize + n as usize];
        let own = &edges[own as usize..own as usize + n_own as usize];
        smooth_polygon(ctx, own, boundary, area, frags, fb);
        return;
    }
    if matches!(ctx.prim.cov, Coverage::SmoothPoint { .. } | Coverage::SmoothLine { .. }) {
        let cov = |x: f32, y: f32| smooth_coverage(&ctx.prim.cov, x, y);
        // Antialiased points and lines: every pixel of the box whose square the shape meets,
        // with its coverage.
        walk_rect_blocks(area, &mut |bx, by, m| {
            let mut mask = 0u64;
            for i in fragment::bits(m) {
                let a = cov((bx + (i & 7) as i32) as f32, (by + (i >> 3) as i32) as f32);
                if a > 0.0 {
                    mask |= 1 << i;
                    frags.coverage[i] = a.min(1.0);
                }
            }
            if mask != 0 {
                frags.x0 = bx;
                frags.y0 = by;
                frags.mask = mask;
                fragment::run(ctx, frags, fb);
            }
        });
        return;
    }
    let mut shade = |bx: i32, by: i32, mask: u64| {
        frags.x0 = bx;
        frags.y0 = by;
        frags.mask = mask;
        fragment::run(ctx, frags, fb);
    };
    match &ctx.prim.cov {
        Coverage::Triangle(edges) => match &ctx.state.polygon_stipple {
            None => cover(edges, area, shade),
            // 3.5.2: fragment (x, y) survives when bit (x mod 32) of row (y mod 32) is set.
            Some(pat) => cover(edges, area, |bx, by, m| {
                let keep = stipple_mask(pat, bx, by);
                if m & keep != 0 {
                    shade(bx, by, m & keep)
                }
            }),
        },
        Coverage::Masks { x0, y0, m } => {
            for (k, &mask) in m.iter().enumerate() {
                let (bx, by) = (x0 + BLOCK * (k as i32 & 1), y0 + BLOCK * (k as i32 >> 1));
                if mask == 0 || bx < tile.x0 || bx >= tile.x1 || by < tile.y0 || by >= tile.y1 {
                    continue;
                }
                let keep = match &ctx.state.polygon_stipple {
                    None => !0,
                    Some(pat) => stipple_mask(pat, bx, by),
                };
                if mask & keep != 0 {
                    shade(bx, by, mask & keep);
                }
            }
        }
        Coverage::SmoothPoint { .. } | Coverage::SmoothLine { .. } | Coverage::SmoothPolygon { .. } => {}
        Coverage::Rect => walk_rect_blocks(area, &mut shade),
        Coverage::Bitmap { bits: at } => {
            let (bits, rect) = (&bits[*at as usize..], ctx.prim.bbox);
            walk_rect_blocks(area, &mut |bx, by, m| {
                let m = m & crate::fragment::pixels::BitRows::block_mask(bits, rect, bx, by);
                if m != 0 {
                    shade(bx, by, m)
                }
            })
        }
        Coverage::Point { x0, y0, size } => {
            let sq = super::point::square(*x0, *y0, *size, area);
            walk_rect_blocks(sq, &mut shade);
        }
        Coverage::Line(l) => {
            // Gather the tile's fragments into per-block masks, then shade each block once.
            let mut masks = [0u64; ((TILE / BLOCK) * (TILE / BLOCK)) as usize];
            l.for_each_in(area, |x, y| {
                let (lx, ly) = (x - tile.x0, y - tile.y0);
                let b = (ly / BLOCK) * (TILE / BLOCK) + lx / BLOCK;
                masks[b as usize] |= 1u64 << ((ly % BLOCK) * 8 + lx % BLOCK);
            });
            for (b, &m) in masks.iter().enumerate() {
                if m != 0 {
                    let b = b as i32;
                    shade(tile.x0 + (b % (TILE / BLOCK)) * BLOCK, tile.y0 + (b / (TILE / BLOCK)) * BLOCK, m);
                }
            }
        }
    }
}

/// The polygon stipple's mask for the block at (bx, by) (3.5.2: fragment (x, y) survives
/// when bit (x mod 32) of row (y mod 32) is set).
fn stipple_mask(pat: &[u32; 32], bx: i32, by: i32) -> u64 {
    let mut keep = 0u64;
    for j in 0..8 {
        let row = pat[((by + j) & 31) as usize] >> (bx & 31);
        keep |= ((row & 0xFF) as u64) << (8 * j);
    }
    keep
}

/// Coverage of pixel (x, y) by an antialiased point or line (1 for anything else).
fn smooth_coverage(c: &Coverage, x: f32, y: f32) -> f32 {
    match *c {
        Coverage::SmoothPoint { cx, cy, radius } => super::smooth::disc_square_area(cx, cy, radius, x, y),
        Coverage::SmoothLine { seg, width, stipple: None } => super::smooth::aa_line_coverage(seg, width, x, y),
        Coverage::SmoothLine { seg, width, stipple } => {
            super::smooth::rect_square_coverage(seg, width.max(1.0), stipple, x, y)
        }
        _ => 1.0,
    }
}

/// Rasterize one fan triangle of an antialiased polygon in `area`: the pixels it owns (centre
/// inside every edge of `own`) whose squares meet the polygon bounded by `boundary`, with the
/// covered area as coverage. Blocks wholly outside one edge are skipped; blocks wholly inside
/// the polygon get coverage 1 without computing areas.
fn smooth_polygon(ctx: &FragCtx, own: &[Edge], boundary: &[Edge], area: Rect, frags: &mut Frags, fb: &mut TileView) {
    let mut buf = [Vec::new(), Vec::new()];
    let b = BLOCK as i64 * FIXED_ONE;
    // Range of an edge over the block square's corners [bx, bx + 8] x [by, by + 8].
    let range = |e: &Edge, bx: i32, by: i32| {
        let v = e.at_corner(bx, by);
        let (ax, ay) = (e.a * b, e.b * b);
        (v + ax.min(0) + ay.min(0), v + ax.max(0) + ay.max(0))
    };
    walk_rect_blocks(area, &mut |bx, by, m| {
        let mut full = true;
        for e in boundary {
            let (lo, hi) = range(e, bx, by);
            if hi <= 0 {
                return;
            }
            full &= lo >= 0;
        }
        let mut mask = m;
        for e in own {
            // Centres of the block span [bx + 0.5, bx + 7.5].
            let v = e.at_pixel(bx, by);
            let step = FIXED_ONE * (BLOCK as i64 - 1);
            let (ax, ay) = (e.a * step, e.b * step);
            if v + ax.max(0) + ay.max(0) < 0 {
                return;
            }
            if v + ax.min(0) + ay.min(0) < 0 {
                let mut keep = 0u64;
                for j in 0..BLOCK {
                    for i in 0..BLOCK {
                        keep |= ((e.at_pixel(bx + i, by + j) >= 0) as u64) << (j * 8 + i);
                    }
                }
                mask &= keep;
            }
        }
        if let Some(pat) = &ctx.state.polygon_stipple {
            // 3.5.2 applies to antialiased polygons too.
            let mut keep = 0u64;
            for j in 0..8 {
                let row = pat[((by + j) & 31) as usize] >> (bx & 31);
                keep |= ((row & 0xFF) as u64) << (8 * j);
            }
            mask &= keep;
        }
        let mut out = 0u64;
        for i in fragment::bits(mask) {
            let a = if full {
                1.0
            } else {
                super::smooth::polygon_square_area(boundary, bx + (i & 7) as i32, by + (i >> 3) as i32, &mut buf)
            };
            if a > 0.0 {
                out |= 1 << i;
                frags.coverage[i] = a;
            }
        }
        if out != 0 {
            frags.x0 = bx;
            frags.y0 = by;
            frags.mask = out;
            fragment::run(ctx, frags, fb);
        }
    });
}

fn walk_rect_blocks(r: Rect, shade: &mut impl FnMut(i32, i32, u64)) {
    if r.is_empty() {
        return;
    }
    let mut by = r.y0 & !(BLOCK - 1);
    while by < r.y1 {
        let mut bx = r.x0 & !(BLOCK - 1);
        while bx < r.x1 {
            let m = rect_mask(bx, by, r);
            if m != 0 {
                shade(bx, by, m);
            }
            bx += BLOCK;
        }
        by += BLOCK;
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
    });
    textures + pixels
}

#[cfg(test)]
mod tests {
    use super::JobList;

    fn list(sizes: &[usize]) -> JobList {
        JobList {
            jobs: sizes.iter().map(|_| Box::new(|_: &mut super::Recorder| {}) as super::Job).collect(),
            states: Vec::new(),
            state_base: 7,
            vertices: sizes.iter().sum(),
            sizes: sizes.to_vec(),
        }
    }

    /// The claim order is a permutation of the tiles (the raster threads' exclusive access
    /// relies on it): longest bins first when one is much longer than the mean, else
    /// index order.
    #[test]
    fn seal_orders_tiles_as_a_permutation() {
        let mut f = super::Frame::new(6);
        for (t, n) in [(1, 2), (3, 40), (4, 1), (5, 3)] {
            for _ in 0..n {
                f.push(t, super::Cmd::Prim(0));
            }
        }
        f.seal();
        let order: Vec<usize> = (0..6).map(|k| f.tile_at(k)).collect();
        assert_eq!(order, [3, 5, 1, 4, 0, 2]);
        let mut g = super::Frame::new(4);
        for t in 0..4 {
            g.push(t, super::Cmd::Prim(0));
        }
        g.seal();
        assert_eq!((0..4).map(|k| g.tile_at(k)).collect::<Vec<_>>(), [0, 1, 2, 3]);
    }

    /// Parts keep the draws in order, each draw once, with their vertex counts, and are
    /// balanced as far as whole draws allow.
    #[test]
    fn job_split_keeps_order_and_balances() {
        type Case<'a> = (&'a [usize], usize, &'a [&'a [usize]]);
        let cases: [Case; 5] = [
            (&[100, 100, 100, 100], 2, &[&[100, 100], &[100, 100]]),
            (&[300, 50, 50, 100], 2, &[&[300], &[50, 50, 100]]),
            (&[60, 60, 60, 60, 60, 60], 3, &[&[60, 60], &[60, 60], &[60, 60]]),
            (&[500], 2, &[&[500]]),
            (&[10, 900], 2, &[&[10], &[900]]),
        ];
        for (sizes, n, want) in cases {
            let parts = list(sizes).split(n);
            let got: Vec<Vec<usize>> = parts.iter().map(|p| p.sizes.clone()).collect();
            assert_eq!(got, want.iter().map(|w| w.to_vec()).collect::<Vec<_>>(), "{sizes:?} in {n}");
            for p in &parts {
                assert_eq!(p.jobs.len(), p.sizes.len());
                assert_eq!(p.vertices, p.sizes.iter().sum::<usize>());
                assert_eq!(p.state_base, 7);
            }
        }
    }
}
