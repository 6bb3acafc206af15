//! glClear as a binned command: the values, the write masks and the rectangle (the whole
//! framebuffer, or the scissor box once scissoring exists) are captured when glClear is
//! called and applied per tile at flush.

use super::view::{DepthRow, TileView};
use super::{pack_rgba8, quantize_u8, Framebuffer};
use crate::raster::Rect;

#[derive(Clone, Copy, Debug)]
pub struct ClearCmd {
    pub rect: Rect,
    /// Clear color (already clamped to [0,1]) and the per-channel write mask.
    pub color: Option<([f32; 4], [bool; 4])>,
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

    /// Apply inside the view's tile.
    pub fn apply(&self, v: &mut TileView) {
        let r = self.rect.intersect(v.rect());
        if r.is_empty() {
            return;
        }
        let n = (r.x1 - r.x0) as usize;
        let kind = v.kind();
        for y in r.y0..r.y1 {
            if let Some((c, m)) = self.color {
                if let Some(row) = v.color_u8(r.x0, y, n) {
                    let q = quantize_u8(kind, c);
                    let val = pack_rgba8(q[0], q[1], q[2], q[3]);
                    let keep = !pack_rgba8(
                        if m[0] { 255 } else { 0 },
                        if m[1] { 255 } else { 0 },
                        if m[2] { 255 } else { 0 },
                        if m[3] { 255 } else { 0 },
                    );
                    if keep == 0 {
                        // Every channel written: a plain store, no read of the old pixels.
                        row.fill(val);
                    } else {
                        for p in row {
                            *p = (*p & keep) | (val & !keep);
                        }
                    }
                } else if let Some(row) = v.color_f32(r.x0, y, n) {
                    for p in row {
                        for k in 0..4 {
                            if m[k] {
                                p[k] = c[k];
                            }
                        }
                    }
                }
            }
            if let Some(d) = self.depth {
                match v.depth(r.x0, y, n) {
                    Some(DepthRow::D16(b)) => b.fill(d as u16),
                    Some(DepthRow::D24(b)) | Some(DepthRow::D32(b)) => b.fill(d),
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
