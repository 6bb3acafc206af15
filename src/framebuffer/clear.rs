//! glClear as a binned command: the values, the write masks and the rectangle (the whole
//! framebuffer, or the scissor box) are captured when glClear is called and applied per
//! tile when the tile is rasterized.
//!
//! Clears are lazy per tile: a clear that covers a tile and writes every channel of the
//! buffers it names is only noted as the tile's pending clear ([`ClearCmd::record`]). It
//! is written when something else first draws into the tile ([`resolve`], on the thread
//! rasterizing the tile, just before the tile's pixels are used), or, for the color, into
//! the caller's buffer directly when a tile nothing drew into is copied out
//! (`copy_out.rs`); reads of the framebuffer outside rasterization see every pending
//! clear written first (`Framebuffer::resolve_lazy_clears`). A tile that is cleared every
//! frame and never drawn into is never written at all.

use super::view::{tile_rect, DepthRow, TileView};
use super::{pack_rgba8, quantize_u8, ColorKind, Framebuffer};
use crate::base::geom::{Rect, TILE};

#[derive(Clone, Copy, Debug)]
pub struct ClearCmd {
    pub rect: Rect,
    /// Clear color (already clamped to \[0,1\]) and the per-channel write mask.
    pub color: Option<([f32; 4], [bool; 4])>,
    /// The color buffers a pending clear's color is for (`ColorTarget::bits`: front 1,
    /// back 2), set when it becomes pending; a clear being recorded writes the buffers the
    /// view draws into.
    pub color_bufs: u8,
    /// Depth value in buffer units.
    pub depth: Option<u32>,
    /// Stencil value and write mask.
    pub stencil: Option<(u8, u8)>,
}

impl ClearCmd {
    /// True when this clear overwrites every allocated buffer completely.
    pub fn covers_everything(&self, fb: &Framebuffer) -> bool {
        let full = self.rect == Rect { x0: 0, y0: 0, x1: fb.width, y1: fb.height };
        let color_ok = matches!(self.color, Some((_, m)) if m == [true; 4]);
        let depth_ok = fb.depth.is_none() || self.depth.is_some();
        let stencil_ok = fb.stencil.is_none() || matches!(self.stencil, Some((_, 0xFF)));
        full && color_ok && depth_ok && stencil_ok
    }

    /// The clear as the tile of view `v` (one tile) sees it in command order: kept pending
    /// when it covers the tile with all channels of each buffer it names (merged with a
    /// pending one for other buffers), else written after any pending one.
    pub fn record(&self, v: &mut TileView) {
        let tile = v.rect();
        let covers = self.rect.intersect(tile) == tile;
        let whole_color = !matches!(self.color, Some((_, m)) if m != [true; 4]);
        let whole_stencil = !matches!(self.stencil, Some((_, m)) if m != 0xFF);
        let bufs = v.target_bits();
        if covers && whole_color && whole_stencil {
            let (tx, ty) = (tile.x0 / TILE, tile.y0 / TILE);
            let mut old = *v.lazy_clear(tx, ty);
            if self.color.is_some() && old.is_some_and(|o| o.color.is_some() && o.color_bufs != bufs) {
                // A pending clear holds one color: the other buffers' is written first.
                resolve(v);
                old = None;
            }
            *v.lazy_clear(tx, ty) = Some(ClearCmd {
                rect: tile,
                color: self.color.or(old.and_then(|o| o.color)),
                color_bufs: if self.color.is_some() { bufs } else { old.map_or(0, |o| o.color_bufs) },
                depth: self.depth.or(old.and_then(|o| o.depth)),
                stencil: self.stencil.or(old.and_then(|o| o.stencil)),
            });
            return;
        }
        resolve(v);
        self.apply(v, bufs);
    }

    /// The color this clear leaves in a pending tile of the 8-bit buffer `bit` (front 1,
    /// back 2) of `kind`, packed; None if it clears no color there.
    pub fn packed_color(&self, kind: ColorKind, bit: u8) -> Option<u32> {
        let (c, _) = self.color.filter(|_| self.color_bufs & bit != 0)?;
        let q = quantize_u8(kind, c);
        Some(pack_rgba8(q[0], q[1], q[2], q[3]))
    }

    /// Apply inside the view's tile, the color to the buffers `bufs` (front 1, back 2), in
    /// every sample plane of a multisample framebuffer (the view is left on plane 0).
    pub fn apply(&self, v: &mut TileView, bufs: u8) {
        let n = v.samples();
        if n == 1 {
            return self.apply_plane(v, bufs);
        }
        for s in 0..n {
            v.set_sample(s);
            self.apply_plane(v, bufs);
        }
        v.set_sample(0);
    }

    /// [`ClearCmd::apply`] in the view's current sample plane.
    fn apply_plane(&self, v: &mut TileView, bufs: u8) {
        let r = self.rect.intersect(v.rect());
        if r.is_empty() {
            return;
        }
        let n = (r.x1 - r.x0) as usize;
        // The stored 8-bit value and the bits of a pixel it leaves, worked out once.
        let color = self.color.map(|(c, m)| {
            let q = quantize_u8(v.kind(), c);
            let keep = !pack_rgba8(
                if m[0] { 255 } else { 0 },
                if m[1] { 255 } else { 0 },
                if m[2] { 255 } else { 0 },
                if m[3] { 255 } else { 0 },
            );
            (c, m, pack_rgba8(q[0], q[1], q[2], q[3]), keep)
        });
        for y in r.y0..r.y1 {
            if let Some(c) = color {
                if bufs & 1 != 0 {
                    color_row(v, 1, r.x0, y, n, c);
                }
                if bufs & 2 != 0 {
                    color_row(v, 2, r.x0, y, n, c);
                }
            }
            if let Some(d) = self.depth {
                match v.depth(r.x0, y, n) {
                    Some(DepthRow::D16(b)) => b.fill(d as u16),
                    Some(DepthRow::D24(b)) | Some(DepthRow::D32(b)) => fill_u32(b, d),
                    None => {}
                }
            }
            if let (Some((val, m)), Some(row)) = (self.stencil, v.stencil(r.x0, y, n)) {
                for s in row {
                    *s = (*s & !m) | (val & m);
                }
            }
        }
    }
}

/// Clear `n` pixels of row y from x of color buffer `bit` (front 1, back 2) to the color
/// `c` (through mask `m`), stored as `val` with the bits `keep` left in 8-bit buffers.
#[inline]
fn color_row(v: &mut TileView, bit: u8, x: i32, y: i32, n: usize, (c, m, val, keep): ([f32; 4], [bool; 4], u32, u32)) {
    if let Some(row) = v.color_u8_of(bit, x, y, n) {
        if keep == 0 {
            // Every channel written: a plain store, no read of the old pixels.
            fill_u32(row, val);
        } else {
            for p in row {
                *p = (*p & keep) | (val & !keep);
            }
        }
    } else if let Some(row) = v.color_f32_of(bit, x, y, n) {
        for p in row {
            for k in 0..4 {
                if m[k] {
                    p[k] = c[k];
                }
            }
        }
    }
}

/// `row.fill(v)` in 32-byte stores where the CPU has AVX2 (the baseline build stores 16
/// bytes at a time, and the clear's stores miss the cache).
#[inline]
fn fill_u32(row: &mut [u32], v: u32) {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        // SAFETY: the CPU has AVX2 (checked).
        return unsafe { fill_u32_avx2(row, v) };
    }
    row.fill(v)
}

/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn fill_u32_avx2(row: &mut [u32], v: u32) {
    row.fill(v)
}

/// Write the pending clear of the tile of view `v` (one tile), if any.
#[inline]
pub fn resolve(v: &mut TileView) {
    let r = v.rect();
    if let Some(c) = v.lazy_clear(r.x0 / TILE, r.y0 / TILE).take() {
        c.apply(v, c.color_bufs);
    }
}

/// Write the pending clears of every tile inside view `v`.
pub fn resolve_all(v: &mut TileView) {
    let r = v.rect();
    if r.is_empty() {
        return;
    }
    let (w, h) = (v.width(), v.height());
    for ty in r.y0 / TILE..=(r.y1 - 1) / TILE {
        for tx in r.x0 / TILE..=(r.x1 - 1) / TILE {
            let t = tile_rect(tx, ty, w, h);
            if t.intersect(r) != t {
                continue;
            }
            if let Some(c) = v.lazy_clear(tx, ty).take() {
                c.apply(v, c.color_bufs);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::copy_out::Drawable;
    use crate::framebuffer::view::FbPtrs;
    use crate::framebuffer::{ColorData, ColorKind, DepthData};
    use crate::gl::{GL_RGBA, GL_UNSIGNED_BYTE};

    fn full(fb: &Framebuffer, color: [f32; 4], depth: u32) -> ClearCmd {
        let rect = Rect { x0: 0, y0: 0, x1: fb.width, y1: fb.height };
        ClearCmd { rect, color: Some((color, [true; 4])), color_bufs: 0, depth: Some(depth), stencil: None }
    }

    fn color(fb: &Framebuffer) -> &[u32] {
        match &fb.color {
            ColorData::U8(c) => c,
            _ => unreachable!(),
        }
    }

    fn depth(fb: &Framebuffer) -> &[u32] {
        match &fb.depth {
            Some(DepthData::D24(d)) => d,
            _ => unreachable!(),
        }
    }

    /// Record `c` in every tile, as raster_tile does.
    fn record_all(fb: &mut Framebuffer, c: &ClearCmd) {
        let (w, h) = (fb.width, fb.height);
        for ty in 0..(h + TILE - 1) / TILE {
            for tx in 0..(w + TILE - 1) / TILE {
                // SAFETY: one view at a time of a framebuffer borrowed mutably.
                let mut v = unsafe { TileView::new(FbPtrs::new(fb), tile_rect(tx, ty, w, h)) };
                c.record(&mut v);
            }
        }
    }

    #[test]
    fn whole_clears_stay_pending_until_resolved() {
        // 100x70: edge tiles are cut.
        let mut fb = Framebuffer::new(100, 70, ColorKind::Rgba8, 24, false, false).unwrap();
        let c = full(&fb, [1.0, 0.5, 0.0, 1.0], 0xFF_FFFF);
        record_all(&mut fb, &c);
        assert!(color(&fb).iter().all(|&p| p == 0) && depth(&fb).iter().all(|&d| d == 0), "written eagerly");
        assert!(fb.lazy.iter().all(Option::is_some));
        // A later depth-only clear merges with the pending color.
        let d = ClearCmd { color: None, depth: Some(7), ..c };
        record_all(&mut fb, &d);
        fb.resolve_lazy_clears();
        assert!(fb.lazy.iter().all(Option::is_none));
        let want = pack_rgba8(255, 128, 0, 255);
        assert!(color(&fb).iter().all(|&p| p == want), "{:#x}", color(&fb)[0]);
        assert!(depth(&fb).iter().all(|&d| d == 7));
    }

    #[test]
    fn masked_or_partial_clears_write_the_pending_one_first() {
        let mut fb = Framebuffer::new(128, 64, ColorKind::Rgba8, 24, false, false).unwrap();
        let white = full(&fb, [1.0, 1.0, 1.0, 1.0], 5);
        record_all(&mut fb, &white);
        // Red channel only, over the whole framebuffer: not lazy, so the white must land first.
        let masked =
            ClearCmd { color: Some(([0.0; 4], [true, false, false, false])), depth: None, ..full(&fb, [0.0; 4], 0) };
        record_all(&mut fb, &masked);
        // A clear of part of the second tile only.
        let part = ClearCmd { rect: Rect { x0: 70, y0: 0, x1: 80, y1: 10 }, depth: Some(9), ..full(&fb, [0.0; 4], 0) };
        record_all(&mut fb, &part);
        fb.resolve_lazy_clears();
        let (c, d) = (color(&fb), depth(&fb));
        assert_eq!(c[0], pack_rgba8(0, 255, 255, 255));
        assert_eq!(d[0], 5);
        assert_eq!((c[75], d[75]), (0, 9));
        assert_eq!((c[128 * 20 + 75], d[128 * 20 + 75]), (pack_rgba8(0, 255, 255, 255), 5));
    }

    /// Record `c` in every tile of a framebuffer drawing into `t`.
    fn record_all_in(fb: &mut Framebuffer, c: &ClearCmd, t: crate::framebuffer::ColorTarget) {
        let (w, h) = (fb.width, fb.height);
        for ty in 0..(h + TILE - 1) / TILE {
            for tx in 0..(w + TILE - 1) / TILE {
                // SAFETY: one view at a time of a framebuffer borrowed mutably.
                let mut v = unsafe { TileView::new(FbPtrs::with_target(fb, t), tile_rect(tx, ty, w, h)) };
                c.record(&mut v);
            }
        }
    }

    #[test]
    fn pending_clears_name_their_color_buffers() {
        use crate::framebuffer::{ColorBuffer, ColorTarget};
        let (w, h) = (70, 64);
        let mut fb = Framebuffer::new(w, h, ColorKind::Rgba8, 24, false, false).unwrap().with_back_buffer().unwrap();
        let red = full(&fb, [1.0, 0.0, 0.0, 1.0], 3);
        record_all_in(&mut fb, &red, ColorTarget::Front);
        assert!(fb.lazy.iter().all(|c| c.is_some_and(|c| c.color_bufs == 1)));
        // A clear of the back buffer to another color: the front one's is written first, and
        // the pending one is the back buffer's (with the depth).
        let blue = ClearCmd { depth: None, ..full(&fb, [0.0, 0.0, 1.0, 1.0], 0) };
        record_all_in(&mut fb, &blue, ColorTarget::Back);
        assert_eq!(color(&fb)[0], pack_rgba8(255, 0, 0, 255), "front written");
        assert!(fb.lazy.iter().all(|c| c.is_some_and(|c| c.color_bufs == 2 && c.depth.is_none())));
        assert!(depth(&fb).iter().all(|&d| d == 3), "depth written with the front clear");
        // Copying each buffer out: the back one from the pending clear, the front one from
        // its storage.
        let mut out = vec![0u8; (w * h * 4) as usize];
        let d = Drawable {
            buffer: out.as_mut_ptr(),
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            width: w,
            height: h,
            row_length: 0,
            y_up: true,
        };
        d.copy_buffer_from(&mut fb, ColorBuffer::Back);
        assert_eq!(&out[0..4], &[0, 0, 255, 255]);
        d.copy_buffer_from(&mut fb, ColorBuffer::Front);
        assert_eq!(&out[0..4], &[255, 0, 0, 255]);
        // Both buffers at once: one pending clear for both, written into each.
        let green = ClearCmd { depth: None, ..full(&fb, [0.0, 1.0, 0.0, 1.0], 0) };
        record_all_in(&mut fb, &green, ColorTarget::Both);
        assert!(fb.lazy.iter().all(|c| c.is_some_and(|c| c.color_bufs == 3)));
        fb.resolve_lazy_clears();
        let g = pack_rgba8(0, 255, 0, 255);
        let back = match &fb.back {
            Some(ColorData::U8(c)) => c,
            _ => unreachable!(),
        };
        assert!(back.iter().all(|&p| p == g) && color(&fb).iter().all(|&p| p == g));
    }

    #[test]
    fn copy_out_fills_pending_tiles_without_writing_them() {
        let (w, h) = (130, 70);
        let mut fb = Framebuffer::new(w, h, ColorKind::Rgba8, 24, false, false).unwrap();
        let blue = full(&fb, [0.0, 0.0, 1.0, 1.0], 0);
        record_all(&mut fb, &blue);
        // Tile (1, 0) drawn into: resolved, then one pixel changed.
        {
            // SAFETY: the only view.
            let mut v = unsafe { TileView::new(FbPtrs::new(&mut fb), tile_rect(1, 0, w, h)) };
            resolve(&mut v);
            v.color_u8(64, 0, 1).unwrap()[0] = pack_rgba8(9, 9, 9, 9);
        }
        let mut out = vec![0u8; (w * h * 4) as usize];
        let d = Drawable {
            buffer: out.as_mut_ptr(),
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            width: w,
            height: h,
            row_length: 0,
            y_up: true,
        };
        d.copy_from(&mut fb);
        let px = |x: i32, y: i32| {
            let i = ((y * w + x) * 4) as usize;
            [out[i], out[i + 1], out[i + 2], out[i + 3]]
        };
        for (x, y) in [(0, 0), (63, 63), (129, 69), (100, 5), (70, 3)] {
            assert_eq!(px(x, y), [0, 0, 255, 255], "({x}, {y})");
        }
        assert_eq!(px(64, 0), [9, 9, 9, 9]);
        // The pending tiles' storage was not written; tile (1, 0)'s was.
        assert_eq!(color(&fb)[0], 0);
        assert_eq!(color(&fb)[65], pack_rgba8(0, 0, 255, 255));
        assert!(fb.lazy[0].is_some() && fb.lazy[1].is_none());
    }
}
