//! Access to one tile of the framebuffer while tiles are rasterized, possibly on several
//! threads at once. A [`TileView`] hands out rows only inside its tile's rectangle (checked),
//! and the flush creates exactly one view per tile at a time, so no two threads ever touch
//! the same pixel.

use super::clear::ClearCmd;
use super::{ColorData, ColorKind, ColorTarget, DepthData, Framebuffer};
use crate::base::geom::{Rect, TILE};
use std::marker::PhantomData;

#[derive(Clone, Copy)]
enum ColorPtr {
    U8(*mut u32),
    F32(*mut [f32; 4]),
}

#[derive(Clone, Copy)]
enum DepthPtr {
    None,
    D16(*mut u16),
    D24(*mut u32),
    D32(*mut u32),
}

/// The framebuffer's storage as raw pointers, shared by the rasterizing threads.
#[derive(Clone, Copy)]
pub struct FbPtrs<'a> {
    width: usize,
    height: usize,
    pub kind: ColorKind,
    /// The color buffer drawing writes; with two (GL_FRONT_AND_BACK), the first.
    color: ColorPtr,
    /// The second buffer drawing writes.
    color2: Option<ColorPtr>,
    /// The front and back buffers themselves, which lazy clears name.
    front: ColorPtr,
    back: Option<ColorPtr>,
    /// `ColorTarget::bits` of what `color` and `color2` are.
    target: u8,
    depth: DepthPtr,
    stencil: *mut u8,
    /// `Framebuffer::lazy`, `tiles_x` entries per row of tiles.
    lazy: *mut Option<ClearCmd>,
    tiles_x: usize,
    /// Pixels per sample plane (width * height) and the number of planes: a multisample
    /// framebuffer's storage holds its samples as `samples` whole images one after another
    /// (sample s of pixel i at s * plane + i), so a view of one sample plane is a view of an
    /// ordinary framebuffer ([`TileView::set_sample`]).
    plane: usize,
    samples: u32,
    _fb: PhantomData<&'a mut Framebuffer>,
}

// SAFETY: the pointers are only dereferenced through TileViews, which are handed out one per
// tile (see `TileView::new`) and only reach inside their tile, so sharing the pointers between
// threads cannot create overlapping accesses.
unsafe impl Send for FbPtrs<'_> {}
// SAFETY: as above.
unsafe impl Sync for FbPtrs<'_> {}

fn color_ptr(c: &mut ColorData) -> ColorPtr {
    match c {
        ColorData::U8(v) => ColorPtr::U8(v.as_raw()),
        ColorData::F32(v) => ColorPtr::F32(v.as_raw()),
    }
}

impl<'a> FbPtrs<'a> {
    /// The pointers for drawing into (or copying from) the front buffer.
    pub fn new(fb: &'a mut Framebuffer) -> FbPtrs<'a> {
        FbPtrs::with_target(fb, ColorTarget::Front)
    }

    /// The pointers for drawing into `target` (the front buffer when there is no back one).
    pub fn with_target(fb: &'a mut Framebuffer, target: ColorTarget) -> FbPtrs<'a> {
        let target = fb.target(target);
        let front = color_ptr(&mut fb.color);
        let back = fb.back.as_mut().map(color_ptr);
        let (color, color2) = match (target, back) {
            (ColorTarget::Back, Some(b)) => (b, None),
            (ColorTarget::Both, Some(b)) => (front, Some(b)),
            _ => (front, None),
        };
        let depth = match &mut fb.depth {
            None => DepthPtr::None,
            Some(DepthData::D16(v)) => DepthPtr::D16(v.as_raw()),
            Some(DepthData::D24(v)) => DepthPtr::D24(v.as_raw()),
            Some(DepthData::D32(v)) => DepthPtr::D32(v.as_raw()),
        };
        let stencil = fb.stencil.as_ref().map_or(std::ptr::null_mut(), |s| s.as_raw());
        let tiles_x = fb.tiles_x();
        FbPtrs {
            width: fb.width as usize,
            height: fb.height as usize,
            kind: fb.kind,
            color,
            color2,
            front,
            back,
            target: target.bits(),
            depth,
            stencil,
            lazy: fb.lazy.as_raw(),
            tiles_x,
            plane: fb.width.max(0) as usize * fb.height.max(0) as usize,
            samples: fb.samples.max(1),
            _fb: PhantomData,
        }
    }
}

impl FbPtrs<'_> {
    /// The same pointers with the borrow of the framebuffer forgotten.
    ///
    /// # Safety
    /// The caller keeps the framebuffer's storage alive, unmoved and otherwise untouched for as
    /// long as the result (or a view made from it) is used.
    pub unsafe fn detach(self) -> FbPtrs<'static> {
        FbPtrs {
            width: self.width,
            height: self.height,
            kind: self.kind,
            color: self.color,
            color2: self.color2,
            front: self.front,
            back: self.back,
            target: self.target,
            depth: self.depth,
            stencil: self.stencil,
            lazy: self.lazy,
            tiles_x: self.tiles_x,
            plane: self.plane,
            samples: self.samples,
            _fb: PhantomData,
        }
    }

    /// Sample planes of the framebuffer (1 for a single-sample one).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// The pointers of sample plane `s` (< `samples`): every buffer's pointer moved by
    /// `s` planes (the lazy clears stay, they are the pixels' for every sample).
    fn of_sample(self, s: u32) -> Self {
        let k = s as usize * self.plane;
        let c = |p: ColorPtr| match p {
            ColorPtr::U8(p) => ColorPtr::U8(p.wrapping_add(k)),
            ColorPtr::F32(p) => ColorPtr::F32(p.wrapping_add(k)),
        };
        FbPtrs {
            color: c(self.color),
            color2: self.color2.map(c),
            front: c(self.front),
            back: self.back.map(c),
            depth: match self.depth {
                DepthPtr::None => DepthPtr::None,
                DepthPtr::D16(p) => DepthPtr::D16(p.wrapping_add(k)),
                DepthPtr::D24(p) => DepthPtr::D24(p.wrapping_add(k)),
                DepthPtr::D32(p) => DepthPtr::D32(p.wrapping_add(k)),
            },
            stencil: if self.stencil.is_null() { self.stencil } else { self.stencil.wrapping_add(k) },
            ..self
        }
    }
}

/// A row of a depth buffer.
pub enum DepthRow<'v> {
    D16(&'v mut [u16]),
    D24(&'v mut [u32]),
    D32(&'v mut [u32]),
}

/// One tile's pixels.
pub struct TileView<'a> {
    p: FbPtrs<'a>,
    /// Sample plane 0's pointers ([`TileView::set_sample`] moves `p` from them).
    base: FbPtrs<'a>,
    rect: Rect,
}

impl<'a> TileView<'a> {
    /// # Safety
    /// While this view is used, no other view of an overlapping rectangle may be used, and
    /// nothing else may access the framebuffer.
    pub unsafe fn new(p: FbPtrs<'a>, rect: Rect) -> TileView<'a> {
        debug_assert!(rect.x0 >= 0 && rect.y0 >= 0 && rect.x1 as usize <= p.width && rect.y1 as usize <= p.height);
        TileView { p, base: p, rect }
    }

    /// Sample planes of the framebuffer (1 for a single-sample one).
    #[inline]
    pub fn samples(&self) -> u32 {
        self.base.samples
    }

    /// Make the rows this view hands out those of sample plane `s` (0 is the first, and the
    /// only one of a single-sample framebuffer). The pointers of a multisample framebuffer's
    /// other planes are the same tile's pixels in another image of the storage, so the view
    /// still only reaches its own tile. A color swap (`swap_colors`) is undone.
    #[inline]
    pub fn set_sample(&mut self, s: u32) {
        assert!(s < self.base.samples, "sample outside the framebuffer");
        self.p = self.base.of_sample(s);
    }

    pub fn width(&self) -> i32 {
        self.p.width as i32
    }

    /// The framebuffer's height.
    pub fn height(&self) -> i32 {
        self.p.height as i32
    }

    pub fn kind(&self) -> ColorKind {
        self.p.kind
    }

    /// `ColorTarget::bits` of the buffers drawing writes (the one a copy reads).
    pub fn target_bits(&self) -> u8 {
        self.p.target
    }

    /// With two color buffers drawn into, make the other one the one the color rows are of
    /// (so a store stage runs again for it); a no-op with one.
    #[inline]
    pub fn swap_colors(&mut self) {
        if let Some(c2) = self.p.color2 {
            self.p.color2 = Some(self.p.color);
            self.p.color = c2;
        }
    }

    /// Bits of the depth buffer (0 without one).
    pub fn depth_bits(&self) -> u32 {
        match self.p.depth {
            DepthPtr::None => 0,
            DepthPtr::D16(_) => 16,
            DepthPtr::D24(_) => 24,
            DepthPtr::D32(_) => 32,
        }
    }

    pub fn rect(&self) -> Rect {
        self.rect
    }

    /// The pending lazy clear of tile (tx, ty), which must lie wholly inside this view
    /// (checked): like its pixels, only the view that owns the tile may touch it.
    #[inline]
    pub fn lazy_clear(&mut self, tx: i32, ty: i32) -> &mut Option<ClearCmd> {
        let t = tile_rect(tx, ty, self.p.width as i32, self.p.height as i32);
        let r = self.rect;
        assert!(!t.is_empty() && t.x0 >= r.x0 && t.y0 >= r.y0 && t.x1 <= r.x1 && t.y1 <= r.y1, "tile outside the view");
        // SAFETY: the tile is inside the framebuffer (it is non-empty and inside this view,
        // which is), so its index is within `lazy`'s tiles_x * tiles_y entries; the tile is
        // inside this view, which only this thread may use (TileView::new's contract).
        unsafe { &mut *self.p.lazy.add(ty as usize * self.p.tiles_x + tx as usize) }
    }

    /// Offset of pixel (x, y) after checking that x..x+n of row y lies in the tile.
    #[inline(always)]
    fn offset(&self, x: i32, y: i32, n: usize) -> usize {
        let r = self.rect;
        assert!(x >= r.x0 && y >= r.y0 && y < r.y1 && x as i64 + n as i64 <= r.x1 as i64, "row outside the tile");
        y as usize * self.p.width + x as usize
    }

    /// `n` packed 8-bit colors of row y from x, or None for a float buffer.
    #[inline(always)]
    pub fn color_u8(&mut self, x: i32, y: i32, n: usize) -> Option<&mut [u32]> {
        let o = self.offset(x, y, n);
        match self.p.color {
            // SAFETY: the range lies in this view's tile (checked in `offset`), inside the
            // framebuffer, and only this view may touch the tile (TileView::new's contract).
            ColorPtr::U8(ptr) => Some(unsafe { std::slice::from_raw_parts_mut(ptr.add(o), n) }),
            ColorPtr::F32(_) => None,
        }
    }

    /// `n` float colors of row y from x, or None for an 8-bit buffer.
    #[inline(always)]
    pub fn color_f32(&mut self, x: i32, y: i32, n: usize) -> Option<&mut [[f32; 4]]> {
        let o = self.offset(x, y, n);
        match self.p.color {
            // SAFETY: as in color_u8.
            ColorPtr::F32(ptr) => Some(unsafe { std::slice::from_raw_parts_mut(ptr.add(o), n) }),
            ColorPtr::U8(_) => None,
        }
    }

    /// `n` packed 8-bit colors of row y from x of the front (`bit` 1) or back (2) buffer,
    /// or None for a float buffer or one that does not exist.
    pub fn color_u8_of(&mut self, bit: u8, x: i32, y: i32, n: usize) -> Option<&mut [u32]> {
        let o = self.offset(x, y, n);
        match self.buffer_ptr(bit)? {
            // SAFETY: as in color_u8.
            ColorPtr::U8(ptr) => Some(unsafe { std::slice::from_raw_parts_mut(ptr.add(o), n) }),
            ColorPtr::F32(_) => None,
        }
    }

    /// [`TileView::color_u8_of`] for float buffers.
    pub fn color_f32_of(&mut self, bit: u8, x: i32, y: i32, n: usize) -> Option<&mut [[f32; 4]]> {
        let o = self.offset(x, y, n);
        match self.buffer_ptr(bit)? {
            // SAFETY: as in color_u8.
            ColorPtr::F32(ptr) => Some(unsafe { std::slice::from_raw_parts_mut(ptr.add(o), n) }),
            ColorPtr::U8(_) => None,
        }
    }

    fn buffer_ptr(&self, bit: u8) -> Option<ColorPtr> {
        if bit == 1 {
            Some(self.p.front)
        } else {
            self.p.back
        }
    }

    /// `n` depth values of row y from x, or None without a depth buffer.
    #[inline(always)]
    pub fn depth(&mut self, x: i32, y: i32, n: usize) -> Option<DepthRow<'_>> {
        let o = self.offset(x, y, n);
        // SAFETY: as in color_u8.
        unsafe {
            match self.p.depth {
                DepthPtr::None => None,
                DepthPtr::D16(ptr) => Some(DepthRow::D16(std::slice::from_raw_parts_mut(ptr.add(o), n))),
                DepthPtr::D24(ptr) => Some(DepthRow::D24(std::slice::from_raw_parts_mut(ptr.add(o), n))),
                DepthPtr::D32(ptr) => Some(DepthRow::D32(std::slice::from_raw_parts_mut(ptr.add(o), n))),
            }
        }
    }

    /// The 8 x 8 block at (x, y) of an 8-bit color buffer and a 24- or 32-bit depth buffer,
    /// checked once to lie in the tile (None when it does not, or for other buffers): its
    /// rows without the per-row checks of [`TileView::color_u8`] and [`TileView::depth`]
    /// (measured: a tenth of the fused stage's instructions on bench_gears).
    #[inline(always)]
    pub fn block_u8_d32(&mut self, x: i32, y: i32) -> Option<Block8<'_>> {
        let r = self.rect;
        let (ColorPtr::U8(color), DepthPtr::D24(depth) | DepthPtr::D32(depth)) = (self.p.color, self.p.depth) else {
            return None;
        };
        if x < r.x0 || y < r.y0 || x + 8 > r.x1 || y + 8 > r.y1 {
            return None;
        }
        let o = y as usize * self.p.width + x as usize;
        // SAFETY: pixel (x, y) is in the tile, inside the framebuffer, so the offset is in
        // both buffers, which have a pixel per position.
        let (color, depth) = unsafe { (color.add(o), depth.add(o)) };
        Some(Block8 { color, depth, stride: self.p.width, _view: PhantomData })
    }

    /// `n` stencil values of row y from x, or None without a stencil buffer.
    #[inline(always)]
    pub fn stencil(&mut self, x: i32, y: i32, n: usize) -> Option<&mut [u8]> {
        let o = self.offset(x, y, n);
        if self.p.stencil.is_null() {
            return None;
        }
        // SAFETY: as in color_u8.
        Some(unsafe { std::slice::from_raw_parts_mut(self.p.stencil.add(o), n) })
    }
}

/// An 8 x 8 block of a tile's 8-bit colors and 32-bit depth words ([`TileView::block_u8_d32`]),
/// borrowing its view.
pub struct Block8<'v> {
    color: *mut u32,
    depth: *mut u32,
    stride: usize,
    _view: PhantomData<&'v mut ()>,
}

impl Block8<'_> {
    /// Row `j & 7` of the block's colors.
    #[inline(always)]
    pub fn color_row(&mut self, j: usize) -> &mut [u32; 8] {
        // SAFETY: rows 0..8 of the block lie in the view's tile (checked when it was made),
        // which only this view may touch, and `&mut self` makes the row the only reference.
        unsafe { &mut *(self.color.add((j & 7) * self.stride) as *mut [u32; 8]) }
    }

    /// Row `j & 7` of the block's depth words.
    #[inline(always)]
    pub fn depth_row(&mut self, j: usize) -> &mut [u32; 8] {
        // SAFETY: as in color_row.
        unsafe { &mut *(self.depth.add((j & 7) * self.stride) as *mut [u32; 8]) }
    }
}

/// Pixels of tile (tx, ty) of a `width` x `height` framebuffer (edge tiles are cut).
pub fn tile_rect(tx: i32, ty: i32, width: i32, height: i32) -> Rect {
    Rect { x0: tx * TILE, y0: ty * TILE, x1: ((tx + 1) * TILE).min(width), y1: ((ty + 1) * TILE).min(height) }
}
