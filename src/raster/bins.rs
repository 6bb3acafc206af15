//! Binning: set-up primitives and clears are recorded into per-tile bins (a `Frame`, filled
//! through a [`Recorder`]) and rasterized tile by tile later, each primitive by
//! `raster_prim`. When that happens (glFinish, glFlush, glReadPixels, access to the OSMesa
//! buffers, or on the raster threads while recording goes on) is the renderer's choice
//! (`renderer`).
//!
//! Every command carries the index of the draw-state snapshot that was current when it was
//! recorded, so later state changes do not affect it. Tiles are independent: each reads the
//! shared set-up data and writes only its own 64x64 pixels.

use super::setup::{Coverage, DepthArgs, Edge, Prim, WinPos, WinVert};
use super::triangle::{cover, rect_mask};
use super::{BLOCK, FIXED_ONE};
use crate::base::geom::{Plane, Rect, TILE};
use crate::fragment::{self, DrawState, FragCtx, Frags};
use crate::framebuffer::clear::{self, ClearCmd};
use crate::framebuffer::view::TileView;
use std::sync::Arc;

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
    pub(super) clears: Vec<ClearCmd>,
    /// Commands in all bins.
    pub(super) cmds: usize,
    /// Pixels in the primitives' bounding boxes (within the framebuffer): the work a flush
    /// has ahead, which the command count misses for a few big primitives.
    pub(super) area: u64,
    /// The order in which the raster threads claim the tiles ([`Frame::seal`]).
    order: Vec<u32>,
    /// Image bytes the snapshots brought in (`renderer::SNAPSHOT_BYTES`).
    pub(super) snapshot_bytes: usize,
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

    pub(super) fn is_idle(&self) -> bool {
        self.prims.is_empty() && self.clears.is_empty()
    }

    pub(super) fn ntiles(&self) -> usize {
        self.bins.len()
    }

    pub(super) fn push(&mut self, tile: usize, c: Cmd) {
        self.bins[tile].push(c);
        self.cmds += 1;
    }

    pub(super) fn recorded_bytes(&self) -> usize {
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
    pub(super) tiles_x: i32,
    pub(super) width: i32,
    pub(super) height: i32,
    pub(super) depth_max: f64,
    /// The framebuffer has sample planes: triangles keep their edges and a box of every pixel
    /// whose square they may meet (`setup::triangle_ms`), for coverage per sample.
    pub(super) ms: bool,
}

impl Recorder {
    pub(super) fn new(frame: Frame, (tiles_x, width, height): (i32, i32, i32), depth_max: f64, ms: bool) -> Recorder {
        Recorder { frame, tiles_x, width, height, depth_max, ms }
    }

    /// 2^bits - 1 of the depth buffer (1 without one).
    pub fn depth_max(&self) -> f64 {
        self.depth_max
    }

    /// Arena where set-up writes attribute planes.
    /// How many primitives the frame holds (see [`Recorder::mark_back`]).
    pub fn prim_count(&self) -> usize {
        self.frame.prims.len()
    }

    /// Mark the primitives recorded since `from` back-facing (a back-facing polygon's
    /// triangles, edges or vertices, for the two-sided stencil stage).
    pub fn mark_back(&mut self, from: usize) {
        for p in &mut self.frame.prims[from..] {
            p.back = true;
        }
    }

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
        if self.ms {
            if let Some(p) = super::setup::triangle_ms(pos, var, flat, view, clip, depth, state, planes) {
                self.frame.prims.push(p);
                self.bin_last();
            }
            return;
        }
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
        if tris.len() > 1 && super::triangle::avx2() && depth.offset.to_bits() == 0 && !self.ms {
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
        let ms = self.ms;
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                if let Coverage::Triangle(edges) = &f.prims[idx as usize].cov {
                    // The tile's pixel centres; with sample planes, its whole square (samples
                    // lie anywhere inside their pixels).
                    let outside = if ms {
                        let step = FIXED_ONE * TILE as i64;
                        edges.iter().any(|e| {
                            let v = e.at_corner(tx * TILE, ty * TILE);
                            v + (e.a * step).max(0) + (e.b * step).max(0) < 0
                        })
                    } else {
                        let step = FIXED_ONE * (TILE as i64 - 1);
                        edges.iter().any(|e| {
                            let v = e.at_pixel(tx * TILE, ty * TILE);
                            v + (e.a * step).max(0) + (e.b * step).max(0) < 0
                        })
                    };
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
    pub(super) vertices: usize,
    /// Vertices of each draw.
    pub(super) sizes: Vec<usize>,
}

impl JobList {
    /// Split into `n` lists (fewer when there are fewer draws) of consecutive draws with
    /// about the same number of vertices each, in order, each with the same snapshots.
    pub(super) fn split(mut self, n: usize) -> Vec<JobList> {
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

/// Rasterize one primitive inside one tile.
#[inline]
fn raster_prim(ctx: &FragCtx, arenas: (&[Edge], &[u64]), tile: Rect, frags: &mut Frags, fb: &mut TileView) {
    if fb.samples() > 1 {
        return super::multisample::raster_prim(ctx, arenas, tile, frags, fb);
    }
    raster_prim_with(ctx, arenas, tile, frags, fb, &fragment::run)
}

/// How a block of fragments is processed: `fragment::run`, or in a multisample framebuffer
/// a function writing the sample planes.
pub(super) trait RunBlock: Fn(&FragCtx, &mut Frags, &mut TileView) {}
impl<F: Fn(&FragCtx, &mut Frags, &mut TileView)> RunBlock for F {}

/// [`raster_prim`] with each block's fragments handed to `run`.
#[inline(always)]
pub(super) fn raster_prim_with(
    ctx: &FragCtx,
    (edges, bits): (&[Edge], &[u64]),
    tile: Rect,
    frags: &mut Frags,
    fb: &mut TileView,
    run: &impl RunBlock,
) {
    let area = ctx.prim.bbox.intersect(tile);
    if area.is_empty() {
        return;
    }
    if let Coverage::SmoothPolygon { edges: e, n, own, n_own } = ctx.prim.cov {
        let boundary = &edges[e as usize..e as usize + n as usize];
        let own = &edges[own as usize..own as usize + n_own as usize];
        smooth_polygon(ctx, own, boundary, area, frags, fb, run);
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
                run(ctx, frags, fb);
            }
        });
        return;
    }
    let mut shade = |bx: i32, by: i32, mask: u64| {
        frags.x0 = bx;
        frags.y0 = by;
        frags.mask = mask;
        run(ctx, frags, fb);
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
pub(super) fn stipple_mask(pat: &[u32; 32], bx: i32, by: i32) -> u64 {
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
fn smooth_polygon(
    ctx: &FragCtx,
    own: &[Edge],
    boundary: &[Edge],
    area: Rect,
    frags: &mut Frags,
    fb: &mut TileView,
    run: &impl RunBlock,
) {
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
            run(ctx, frags, fb);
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
