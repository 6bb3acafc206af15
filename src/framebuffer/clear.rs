//! glClear as a binned command: the values, the write masks and the rectangle (the whole
//! framebuffer, or the scissor box once scissoring exists) are captured when glClear is
//! called and applied per tile at flush.

use super::{pack_rgba8, quantize_u8, ColorData, DepthData, Framebuffer};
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

    /// Apply inside `tile`.
    pub fn apply(&self, tile: Rect, fb: &mut Framebuffer) {
        let r = self.rect.intersect(tile);
        if r.is_empty() {
            return;
        }
        let w = fb.width as usize;
        let rows = r.y0 as usize..r.y1 as usize;
        let cols = r.x0 as usize..r.x1 as usize;
        if let Some((c, m)) = self.color {
            match &mut fb.color {
                ColorData::U8(px) => {
                    let q = quantize_u8(fb.kind, c);
                    let v = pack_rgba8(q[0], q[1], q[2], q[3]);
                    let keep = !pack_rgba8(
                        if m[0] { 255 } else { 0 },
                        if m[1] { 255 } else { 0 },
                        if m[2] { 255 } else { 0 },
                        if m[3] { 255 } else { 0 },
                    );
                    for y in rows.clone() {
                        for p in &mut px[y * w + cols.start..y * w + cols.end] {
                            *p = (*p & keep) | (v & !keep);
                        }
                    }
                }
                ColorData::F32(px) => {
                    for y in rows.clone() {
                        for p in &mut px[y * w + cols.start..y * w + cols.end] {
                            for k in 0..4 {
                                if m[k] {
                                    p[k] = c[k];
                                }
                            }
                        }
                    }
                }
            }
        }
        if let (Some(d), Some(buf)) = (self.depth, fb.depth.as_mut()) {
            for y in rows.clone() {
                let span = y * w + cols.start..y * w + cols.end;
                match buf {
                    DepthData::D16(b) => b[span].fill(d as u16),
                    DepthData::D24(b) | DepthData::D32(b) => b[span].fill(d),
                }
            }
        }
        if let (Some((v, m)), Some(buf)) = (self.stencil, fb.stencil.as_mut()) {
            for y in rows {
                for s in &mut buf[y * w + cols.start..y * w + cols.end] {
                    *s = (*s & !m) | (v & m);
                }
            }
        }
    }
}
