//! Deferred rendering: set-up primitives and clears are recorded into per-tile bins and
//! rasterized tile by tile when the frame is flushed (glFinish, glFlush, glReadPixels, access
//! to the OSMesa buffers, or when the recorded data passes `FLUSH_BYTES`).
//!
//! Every command carries the index of the draw-state snapshot that was current when it was
//! recorded, so later state changes do not affect it. Tiles are independent: each reads the
//! shared set-up data and writes only its own 64x64 pixels.

use super::setup::{Coverage, DepthArgs, Edge, Prim, WinVert};
use super::triangle::{cover, rect_mask};
use super::{Plane, Rect, BLOCK, FIXED_ONE, TILE};
use crate::fragment::{self, DrawState, FragCtx, Frags};
use crate::framebuffer::clear::ClearCmd;
use crate::framebuffer::view::{FbPtrs, TileView};
use crate::framebuffer::Framebuffer;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Recorded data above which the frame is flushed early (bounds memory for huge scenes).
const FLUSH_BYTES: usize = 64 << 20;

#[derive(Clone, Copy, Debug)]
enum Cmd {
    Prim(u32),
    Clear(u32),
}

/// The framebuffer plus the frame being recorded into it.
pub struct Renderer {
    pub fb: Framebuffer,
    tiles_x: i32,
    bins: Vec<Vec<Cmd>>,
    prims: Vec<Prim>,
    planes: Vec<Plane>,
    /// Ownership and boundary edges of antialiased polygons (`Coverage::SmoothPolygon`).
    edges: Vec<Edge>,
    states: Vec<DrawState>,
    clears: Vec<ClearCmd>,
    /// Index of the snapshot new primitives use; None when state changed since.
    current_state: Option<u32>,
}

impl Renderer {
    pub fn new(fb: Framebuffer) -> Renderer {
        let tiles_x = (fb.width + TILE - 1) / TILE;
        let tiles_y = (fb.height + TILE - 1) / TILE;
        Renderer {
            fb,
            tiles_x,
            bins: vec![Vec::new(); (tiles_x * tiles_y) as usize],
            prims: Vec::new(),
            planes: Vec::new(),
            edges: Vec::new(),
            states: Vec::new(),
            clears: Vec::new(),
            current_state: None,
        }
    }

    /// Whole framebuffer.
    pub fn bounds(&self) -> Rect {
        Rect { x0: 0, y0: 0, x1: self.fb.width, y1: self.fb.height }
    }

    /// Forget the current snapshot: the next draw records a new one.
    pub fn invalidate_state(&mut self) {
        self.current_state = None;
    }

    /// Snapshot index for new primitives, recording `make()` if state changed.
    pub fn state_index(&mut self, make: impl FnOnce(&Framebuffer) -> DrawState) -> u32 {
        if let Some(i) = self.current_state {
            return i;
        }
        let i = self.states.len() as u32;
        let s = make(&self.fb);
        self.states.push(s);
        self.current_state = Some(i);
        i
    }

    /// Record a snapshot used only by the primitive added next (a pixel rectangle); the
    /// current snapshot stays current.
    pub fn push_state(&mut self, s: DrawState) -> u32 {
        self.states.push(s);
        (self.states.len() - 1) as u32
    }

    /// Arena where set-up writes attribute planes.
    pub fn planes_mut(&mut self) -> &mut Vec<Plane> {
        &mut self.planes
    }

    /// Arena of antialiased polygons' edges.
    pub fn edges_mut(&mut self) -> &mut Vec<Edge> {
        &mut self.edges
    }

    fn recorded_bytes(&self) -> usize {
        self.prims.len() * std::mem::size_of::<Prim>()
            + self.planes.len() * std::mem::size_of::<Plane>()
            + self.edges.len() * std::mem::size_of::<Edge>()
            + self.bins.iter().map(|b| b.len()).sum::<usize>() * std::mem::size_of::<Cmd>()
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
        if let Some(p) = super::setup::triangle_in(v, flat, view, clip, depth, state, &mut self.planes, None) {
            self.prims.push(p);
            self.bin_last();
        }
    }

    /// Bin a set-up primitive into every tile its bounding box touches (and, for triangles,
    /// whose square is not entirely outside one edge).
    pub fn add_prim(&mut self, p: Prim) {
        self.prims.push(p);
        self.bin_last();
    }

    /// Bin the last recorded primitive.
    #[inline]
    fn bin_last(&mut self) {
        let idx = self.prims.len() as u32 - 1;
        let p = &self.prims[idx as usize];
        let b = p.bbox;
        let tx0 = b.x0.max(0) / TILE;
        let ty0 = b.y0.max(0) / TILE;
        let tx1 = (b.x1 - 1).min(self.fb.width - 1) / TILE;
        let ty1 = (b.y1 - 1).min(self.fb.height - 1) / TILE;
        if tx0 == tx1 && ty0 == ty1 {
            // One tile: the bounding box (non-empty, within the framebuffer) meets it, so
            // the per-tile edge test below could only keep it.
            self.bins[(ty0 * self.tiles_x + tx0) as usize].push(Cmd::Prim(idx));
        } else {
            self.bin_range(idx, (tx0, ty0, tx1, ty1));
        }
        if self.prims.len() % 4096 == 0 && self.recorded_bytes() > FLUSH_BYTES {
            self.flush();
        }
    }

    fn bin_range(&mut self, idx: u32, (tx0, ty0, tx1, ty1): (i32, i32, i32, i32)) {
        let p = &self.prims[idx as usize];
        let bins = &mut self.bins;
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                if let Coverage::Triangle(edges) = &p.cov {
                    let step = FIXED_ONE * (TILE as i64 - 1);
                    let outside = edges.iter().any(|e| {
                        let v = e.at_pixel(tx * TILE, ty * TILE);
                        v + (e.a * step).max(0) + (e.b * step).max(0) < 0
                    });
                    if outside {
                        continue;
                    }
                }
                bins[(ty * self.tiles_x + tx) as usize].push(Cmd::Prim(idx));
            }
        }
    }

    /// Record a clear. A clear of the whole framebuffer that writes every channel of every
    /// buffer makes everything recorded before it dead, so the frame restarts from it.
    pub fn clear(&mut self, c: ClearCmd) {
        if c.covers_everything(&self.fb) {
            self.reset_frame();
        }
        let idx = self.clears.len() as u32;
        let r = c.rect;
        if r.is_empty() {
            return;
        }
        for ty in r.y0 / TILE..=(r.y1 - 1) / TILE {
            for tx in r.x0 / TILE..=(r.x1 - 1) / TILE {
                self.bins[(ty * self.tiles_x + tx) as usize].push(Cmd::Clear(idx));
            }
        }
        self.clears.push(c);
    }

    fn reset_frame(&mut self) {
        for b in &mut self.bins {
            b.clear();
        }
        self.prims.clear();
        self.planes.clear();
        self.edges.clear();
        self.clears.clear();
        // Keep the current snapshot alive across the reset.
        if let Some(i) = self.current_state.take() {
            let s = self.states.swap_remove(i as usize);
            self.states.clear();
            self.states.push(s);
            self.current_state = Some(0);
        } else {
            self.states.clear();
        }
    }

    /// True when nothing is recorded.
    pub fn is_idle(&self) -> bool {
        self.prims.is_empty() && self.clears.is_empty()
    }

    /// Rasterize everything recorded, tile by tile, in recording order within each tile.
    /// Tiles are shared out to worker threads (see [`threads`]); each tile is processed by
    /// exactly one thread in its own recording order, so the result does not depend on the
    /// number of threads.
    pub fn flush(&mut self) {
        if self.is_idle() {
            return;
        }
        let work: usize = self.bins.iter().map(|b| b.len()).sum();
        let nthreads = threads().min(self.bins.iter().filter(|b| !b.is_empty()).count()).max(1);
        let (tiles_x, width, height) = (self.tiles_x, self.fb.width, self.fb.height);
        let ntiles = self.bins.len();
        let frame = FrameRef {
            bins: &self.bins,
            prims: &self.prims,
            planes: &self.planes,
            edges: &self.edges,
            states: &self.states,
            clears: &self.clears,
        };
        let ptrs = FbPtrs::new(&mut self.fb);
        let next = AtomicUsize::new(0);
        let worker = || {
            let mut frags = Frags::new();
            loop {
                let t = next.fetch_add(1, Ordering::Relaxed);
                if t >= ntiles {
                    break;
                }
                let (tx, ty) = (t as i32 % tiles_x, t as i32 / tiles_x);
                let tile = Rect {
                    x0: tx * TILE,
                    y0: ty * TILE,
                    x1: ((tx + 1) * TILE).min(width),
                    y1: ((ty + 1) * TILE).min(height),
                };
                // SAFETY: the atomic counter hands each tile index to exactly one thread, so
                // this is the only view of this tile; the framebuffer is borrowed mutably by
                // `ptrs` for the whole flush, so nothing else accesses it.
                let mut view = unsafe { TileView::new(ptrs, tile) };
                frame.raster_tile(t, &mut view, &mut frags);
            }
        };
        // Threads only pay off with enough work; small flushes (e.g. a glReadPixels after each
        // of many tiny draws) stay on the calling thread.
        if nthreads > 1 && work >= PARALLEL_MIN_COMMANDS {
            std::thread::scope(|s| {
                for _ in 1..nthreads {
                    s.spawn(worker);
                }
                worker();
            });
        } else {
            worker();
        }
        self.reset_frame();
    }
}

/// Commands in a flush below which no threads are started.
const PARALLEL_MIN_COMMANDS: usize = 512;

/// Worker threads for rasterization: SOFTGL_THREADS, else one per available core.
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

/// The recorded frame, shared read-only by the rasterizing threads.
struct FrameRef<'a> {
    bins: &'a [Vec<Cmd>],
    prims: &'a [Prim],
    planes: &'a [Plane],
    edges: &'a [Edge],
    states: &'a [DrawState],
    clears: &'a [ClearCmd],
}

impl FrameRef<'_> {
    fn raster_tile(&self, t: usize, view: &mut TileView, frags: &mut Frags) {
        let tile = view.rect();
        for cmd in &self.bins[t] {
            match *cmd {
                Cmd::Clear(i) => self.clears[i as usize].apply(view),
                Cmd::Prim(i) => {
                    let p = &self.prims[i as usize];
                    let ctx = FragCtx {
                        prim: p,
                        planes: &self.planes[p.var_off as usize..],
                        state: &self.states[p.state as usize],
                    };
                    raster_prim(&ctx, self.edges, tile, frags, view);
                }
            }
        }
    }
}

/// Rasterize one primitive inside one tile.
fn raster_prim(ctx: &FragCtx, edges: &[Edge], tile: Rect, frags: &mut Frags, fb: &mut TileView) {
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
                let mut keep = 0u64;
                for j in 0..8 {
                    let row = pat[((by + j) & 31) as usize] >> (bx & 31);
                    keep |= ((row & 0xFF) as u64) << (8 * j);
                }
                if m & keep != 0 {
                    shade(bx, by, m & keep)
                }
            }),
        },
        Coverage::SmoothPoint { .. } | Coverage::SmoothLine { .. } | Coverage::SmoothPolygon { .. } => {}
        Coverage::Rect => walk_rect_blocks(area, &mut shade),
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

/// Coverage of pixel (x, y) by an antialiased point or line (1 for anything else).
fn smooth_coverage(c: &Coverage, x: f32, y: f32) -> f32 {
    match *c {
        Coverage::SmoothPoint { cx, cy, radius } => super::smooth::disc_square_area(cx, cy, radius, x, y),
        Coverage::SmoothLine { seg, width, stipple } => super::smooth::rect_square_coverage(seg, width, stipple, x, y),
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
