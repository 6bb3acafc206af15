//! The caller's OSMesa buffer. Rendering goes to the internal framebuffer; at glFlush,
//! glFinish, OSMesaGetColorBuffer and when the context is released, the image is copied into
//! the caller's buffer in its format, honouring OSMESA_ROW_LENGTH and OSMESA_Y_UP, as Mesa's
//! Gallium OSMesa does.

use super::view::TileView;
use super::{ColorData, ColorKind, Framebuffer};
use crate::gl::*;

pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;

/// A caller buffer bound by OSMesaMakeCurrent.
#[derive(Clone, Copy, Debug)]
pub struct Drawable {
    pub buffer: *mut u8,
    pub format: GLenum,
    pub ty: GLenum,
    pub width: i32,
    pub height: i32,
    /// Pixels per row in the caller's buffer (OSMESA_ROW_LENGTH; 0 means `width`).
    pub row_length: i32,
    /// OSMESA_Y_UP: row 0 of the buffer is the bottom row (the default).
    pub y_up: bool,
}

impl Drawable {
    /// The internal color storage that holds exactly what this buffer can.
    pub fn color_kind(&self) -> ColorKind {
        match (self.format, self.ty) {
            (GL_RGBA, GL_FLOAT) => ColorKind::RgbaF32,
            (GL_RGB, _) | (OSMESA_BGR, _) => ColorKind::Rgb8,
            (OSMESA_RGB_565, _) => ColorKind::Rgb565,
            _ => ColorKind::Rgba8,
        }
    }

    /// Whether (format, type) is one OSMesaMakeCurrent accepts.
    pub fn valid_format(format: GLenum, ty: GLenum) -> bool {
        matches!(
            (format, ty),
            (GL_RGBA, GL_UNSIGNED_BYTE)
                | (OSMESA_BGRA, GL_UNSIGNED_BYTE)
                | (OSMESA_ARGB, GL_UNSIGNED_BYTE)
                | (GL_RGB, GL_UNSIGNED_BYTE)
                | (OSMESA_BGR, GL_UNSIGNED_BYTE)
                | (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5)
                | (GL_RGBA, GL_FLOAT)
        )
    }

    /// Bytes per pixel in the caller's buffer.
    pub fn bytes_per_pixel(&self) -> usize {
        match (self.format, self.ty) {
            (GL_RGBA, GL_FLOAT) => 16,
            (GL_RGB, _) | (OSMESA_BGR, _) => 3,
            (OSMESA_RGB_565, _) => 2,
            _ => 4,
        }
    }

    /// Copy the framebuffer into the caller's buffer.
    pub fn copy_from(&self, fb: &Framebuffer) {
        if self.buffer.is_null() || fb.width != self.width || fb.height != self.height {
            return;
        }
        let w = self.width as usize;
        let stride = if self.row_length > 0 { self.row_length as usize } else { w } * self.bytes_per_pixel();
        for y in 0..self.height as usize {
            let dst_row = if self.y_up { y } else { self.height as usize - 1 - y };
            // SAFETY: OSMesaMakeCurrent's contract is that `buffer` holds `height` rows of
            // `row_length` (or `width`) pixels of the given type; dst_row < height and the
            // row slice spans w pixels <= the row length.
            let dst = unsafe {
                std::slice::from_raw_parts_mut(self.buffer.add(dst_row * stride), w * self.bytes_per_pixel())
            };
            match &fb.color {
                ColorData::U8(px) => {
                    let src = &px[y * w..(y + 1) * w];
                    self.write_row_u8(src, dst);
                }
                ColorData::F32(px) => {
                    for (i, p) in px[y * w..(y + 1) * w].iter().enumerate() {
                        for c in 0..4 {
                            dst[i * 16 + c * 4..i * 16 + c * 4 + 4].copy_from_slice(&p[c].to_ne_bytes());
                        }
                    }
                }
            }
        }
    }

    /// Copy the view's rectangle of the framebuffer into the caller's buffer (the raster
    /// threads copy bands of whole rows in parallel; each writes only its rows).
    pub fn copy_rect(&self, v: &mut TileView) {
        let r = v.rect();
        if self.buffer.is_null() || v.width() != self.width || r.y1 > self.height || r.is_empty() {
            return;
        }
        let bpp = self.bytes_per_pixel();
        let stride = if self.row_length > 0 { self.row_length as usize } else { self.width as usize } * bpp;
        let n = (r.x1 - r.x0) as usize;
        for y in r.y0..r.y1 {
            let dst_row = if self.y_up { y as usize } else { (self.height - 1 - y) as usize };
            // SAFETY: as in `copy_from` (the buffer holds `height` rows of the row length),
            // restricted to this rectangle's columns of row `dst_row`, which no other
            // rectangle's copy touches.
            let dst = unsafe {
                std::slice::from_raw_parts_mut(self.buffer.add(dst_row * stride + r.x0 as usize * bpp), n * bpp)
            };
            if let Some(src) = v.color_u8(r.x0, y, n) {
                self.write_row_u8(src, dst);
            } else if let Some(src) = v.color_f32(r.x0, y, n) {
                for (i, p) in src.iter().enumerate() {
                    for c in 0..4 {
                        dst[i * 16 + c * 4..i * 16 + c * 4 + 4].copy_from_slice(&p[c].to_ne_bytes());
                    }
                }
            }
        }
    }

    fn write_row_u8(&self, src: &[u32], dst: &mut [u8]) {
        match self.format {
            GL_RGBA => {
                for (p, d) in src.iter().zip(dst.chunks_exact_mut(4)) {
                    d.copy_from_slice(&p.to_le_bytes());
                }
            }
            OSMESA_BGRA => {
                for (p, d) in src.iter().zip(dst.chunks_exact_mut(4)) {
                    let [r, g, b, a] = p.to_le_bytes();
                    d.copy_from_slice(&[b, g, r, a]);
                }
            }
            OSMESA_ARGB => {
                for (p, d) in src.iter().zip(dst.chunks_exact_mut(4)) {
                    let [r, g, b, a] = p.to_le_bytes();
                    d.copy_from_slice(&[a, r, g, b]);
                }
            }
            GL_RGB => {
                for (p, d) in src.iter().zip(dst.chunks_exact_mut(3)) {
                    let [r, g, b, _] = p.to_le_bytes();
                    d.copy_from_slice(&[r, g, b]);
                }
            }
            OSMESA_BGR => {
                for (p, d) in src.iter().zip(dst.chunks_exact_mut(3)) {
                    let [r, g, b, _] = p.to_le_bytes();
                    d.copy_from_slice(&[b, g, r]);
                }
            }
            OSMESA_RGB_565 => {
                for (p, d) in src.iter().zip(dst.chunks_exact_mut(2)) {
                    let [r, g, b, _] = p.to_le_bytes();
                    let v = ((r as u16 >> 3) << 11) | ((g as u16 >> 2) << 5) | (b as u16 >> 3);
                    d.copy_from_slice(&v.to_ne_bytes());
                }
            }
            _ => {}
        }
    }
}
