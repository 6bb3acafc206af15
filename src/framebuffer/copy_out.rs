//! The caller's OSMesa buffer. Rendering goes to the internal framebuffer; at glFlush,
//! glFinish, OSMesaGetColorBuffer and when the context is released, the image is copied into
//! the caller's buffer in its format, honouring OSMESA_ROW_LENGTH and OSMESA_Y_UP, as Mesa's
//! Gallium OSMesa does.

use super::clear;
use super::view::{FbPtrs, TileView};
use super::{pack_rgba8, ColorBuffer, ColorData, ColorKind, ColorTarget, Framebuffer};
use crate::base::geom::{Rect, TILE};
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

    /// Copy the framebuffer's front color buffer into the caller's buffer.
    pub fn copy_from(&self, fb: &mut Framebuffer) {
        self.copy_buffer_from(fb, ColorBuffer::Front);
    }

    /// Copy color buffer `b` of the framebuffer into the caller's buffer.
    pub fn copy_buffer_from(&self, fb: &mut Framebuffer, b: ColorBuffer) {
        self.copy_from_as(fb, b, self.streams());
    }

    /// [`Drawable::copy_buffer_from`] with streaming stores or without.
    fn copy_from_as(&self, fb: &mut Framebuffer, b: ColorBuffer, stream: bool) {
        if fb.width != self.width || fb.height != self.height {
            return;
        }
        let r = Rect { x0: 0, y0: 0, x1: fb.width, y1: fb.height };
        let t = if b == ColorBuffer::Back { ColorTarget::Back } else { ColorTarget::Front };
        // SAFETY: `fb` is borrowed mutably while the view is used, and it is the only view.
        let mut v = unsafe { TileView::new(FbPtrs::with_target(fb, t), r) };
        self.copy_rect_as(&mut v, stream);
    }

    /// Whether the copy writes with non-temporal stores: only an image too big to stay in
    /// the last-level cache until the caller reads it (over a quarter of it; glibc's memcpy
    /// makes the same kind of choice), since a cached image is written to memory at all
    /// only when evicted. Measured on bench_gears (3 MB image, alternated runs): on a
    /// 2-core AMD EPYC (Zen 5) VM with a 32 MiB L3, cached stores (and a memcpy for the
    /// RGBA rows) took the frame from 0.494 to 0.439 ms (p50); streaming every image had
    /// taken it from 0.706 to 0.690 on the Intel Xeon VM of the earlier sessions, whose
    /// cache size was not recorded. With no size known, it streams.
    fn streams(&self) -> bool {
        let bytes = self.row_bytes() as u64 * self.height.max(0) as u64;
        bytes > last_level_cache_bytes() / 4
    }

    /// Bytes from one row of the caller's buffer to the next.
    fn row_bytes(&self) -> usize {
        (if self.row_length > 0 { self.row_length } else { self.width }).max(0) as usize * self.bytes_per_pixel()
    }

    /// Copy the view's rectangle of the framebuffer (whole tiles) into the caller's buffer
    /// (the raster threads copy bands of whole rows in parallel; each writes only its rows),
    /// from the color buffer the view draws into (one). A tile with a pending lazy clear of
    /// that buffer's color gets the clear color without its storage being read (or
    /// written: the clear stays pending).
    pub fn copy_rect(&self, v: &mut TileView) {
        self.copy_rect_as(v, self.streams())
    }

    /// [`Drawable::copy_rect`] with streaming stores (where a row allows) or without.
    fn copy_rect_as(&self, v: &mut TileView, stream: bool) {
        let r = v.rect();
        if self.buffer.is_null() || v.width() != self.width || r.y1 > self.height || r.is_empty() {
            return;
        }
        let kind = v.kind();
        let float = v.color_f32(r.x0, r.y0, 0).is_some();
        if float {
            // Float colors are rare enough to write their pending clears first.
            clear::resolve_all(v);
        }
        let bpp = self.bytes_per_pixel();
        let stride = self.row_bytes();
        let (tx0, tx1) = (r.x0 / TILE, (r.x1 - 1) / TILE);
        // Per tile column of the current row of tiles: the pending clear color, if any.
        let mut fills: Vec<Option<u32>> = Vec::with_capacity((tx1 - tx0 + 1) as usize);
        let mut fill_row = [0u32; TILE as usize];
        let mut tile_row = -1;
        for y in r.y0..r.y1 {
            if y / TILE != tile_row {
                tile_row = y / TILE;
                fills.clear();
                for tx in tx0..=tx1 {
                    let pending = if float { None } else { *v.lazy_clear(tx, tile_row) };
                    fills.push(pending.and_then(|c| c.packed_color(kind, v.target_bits())));
                }
            }
            let dst_row = if self.y_up { y as usize } else { (self.height - 1 - y) as usize };
            let mut x = r.x0;
            while x < r.x1 {
                // A run of tiles to copy, or one tile to fill.
                let fill = fills[(x / TILE - tx0) as usize];
                let mut end = ((x / TILE + 1) * TILE).min(r.x1);
                while fill.is_none() && end < r.x1 && fills[(end / TILE - tx0) as usize].is_none() {
                    end = ((end / TILE + 1) * TILE).min(r.x1);
                }
                let n = (end - x) as usize;
                // SAFETY: as OSMesaMakeCurrent requires, the buffer holds `height` rows of the
                // row length (at least `width` pixels); this is part of row `dst_row` within
                // the view's columns, which no other view's copy touches.
                let dst = unsafe {
                    std::slice::from_raw_parts_mut(self.buffer.add(dst_row * stride + x as usize * bpp), n * bpp)
                };
                if let Some(val) = fill {
                    if fill_row[0] != val || fill_row[TILE as usize - 1] != val {
                        fill_row = [val; TILE as usize];
                    }
                    self.write_row_u8(&fill_row[..n], dst, stream);
                } else if let Some(src) = v.color_u8(x, y, n) {
                    self.write_row_u8(src, dst, stream);
                } else if let Some(src) = v.color_f32(x, y, n) {
                    for (i, p) in src.iter().enumerate() {
                        for c in 0..4 {
                            dst[i * 16 + c * 4..i * 16 + c * 4 + 4].copy_from_slice(&p[c].to_ne_bytes());
                        }
                    }
                }
                x = end;
            }
        }
        if stream {
            stream_fence();
        }
    }

    /// The inverse of [`Drawable::copy_from`] for buffers of 4-byte pixels (GL_RGBA,
    /// OSMESA_BGRA, OSMESA_ARGB bytes) into the 8-bit front color buffer: an image this
    /// framebuffer's color was copied into comes back unchanged (a buffer without alpha
    /// stores 255 there). Other buffers are left as they are.
    pub fn copy_into_front(&self, fb: &mut Framebuffer) {
        if fb.width != self.width || fb.height != self.height || self.buffer.is_null() || self.bytes_per_pixel() != 4 {
            return;
        }
        let (w, h) = (self.width as usize, self.height as usize);
        let stride = self.row_bytes();
        let opaque = fb.kind != ColorKind::Rgba8;
        let ColorData::U8(px) = &mut fb.color else { return };
        for y in 0..h {
            let src_row = if self.y_up { y } else { h - 1 - y };
            // SAFETY: as OSMesaMakeCurrent requires, the buffer holds `height` rows of the
            // row length (at least `width` pixels of 4 bytes).
            let src = unsafe { std::slice::from_raw_parts(self.buffer.add(src_row * stride), w * 4) };
            for (d, p) in px[y * w..(y + 1) * w].iter_mut().zip(src.chunks_exact(4)) {
                let [r, g, b, a] = match self.format {
                    OSMESA_BGRA => [p[2], p[1], p[0], p[3]],
                    OSMESA_ARGB => [p[1], p[2], p[3], p[0]],
                    _ => [p[0], p[1], p[2], p[3]],
                };
                *d = pack_rgba8(r, g, b, if opaque { 255 } else { a });
            }
        }
    }

    fn write_row_u8(&self, src: &[u32], dst: &mut [u8], stream: bool) {
        match self.format {
            GL_RGBA if stream && stream_row(src, dst) => {}
            GL_RGBA => copy_rgba(src, dst),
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
/// Copy the pixels `src` into `dst` (the same byte order) with non-temporal stores, and
/// say whether it did (not for a `dst` that is not 16-byte aligned or a row that is not
/// whole 16-byte pieces; the caller then copies). The image is the caller's, read after
/// glFinish if at all: non-temporal stores write whole lines without reading them for
/// ownership first, as cached stores of lines not in the cache do, and leave our caches
/// alone. Measured on bench_gears (alternated runs): 0.706 -> 0.690 ms per frame, CPU -5%;
/// the caller's first read of the image then comes from memory.
#[inline]
fn stream_row(src: &[u32], dst: &mut [u8]) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{__m128i, _mm_loadu_si128, _mm_stream_si128};
        if dst.as_ptr() as usize % 16 != 0 || src.len() % 4 != 0 || dst.len() < 4 * src.len() {
            return false;
        }
        for (i, c) in src.chunks_exact(4).enumerate() {
            // SAFETY: SSE2 is part of x86-64. `c` is 16 bytes; `dst` holds 16 bytes at 16 i
            // (its length is checked), 16-byte aligned since its start is.
            unsafe {
                _mm_stream_si128(
                    dst.as_mut_ptr().add(16 * i) as *mut __m128i,
                    _mm_loadu_si128(c.as_ptr() as *const __m128i),
                )
            };
        }
        true
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = (src, dst);
        false
    }
}

/// Copy RGBA8 pixels (little-endian words, see `pack_rgba8`) into `dst` as bytes.
fn copy_rgba(src: &[u32], dst: &mut [u8]) {
    #[cfg(target_endian = "little")]
    {
        // SAFETY: the same memory as `src`, 4 bytes per word, all initialized (u8 has no
        // alignment); the words' bytes in memory order are the pixels' bytes.
        let bytes = unsafe { std::slice::from_raw_parts(src.as_ptr() as *const u8, 4 * src.len()) };
        dst[..bytes.len()].copy_from_slice(bytes);
    }
    #[cfg(not(target_endian = "little"))]
    for (p, d) in src.iter().zip(dst.chunks_exact_mut(4)) {
        d.copy_from_slice(&p.to_le_bytes());
    }
}

/// The size of the last-level cache (glibc's sysconf; 0 where unknown), read once.
fn last_level_cache_bytes() -> u64 {
    static BYTES: std::sync::OnceLock<u64> = std::sync::OnceLock::new();
    *BYTES.get_or_init(|| {
        #[cfg(all(target_os = "linux", target_env = "gnu"))]
        for name in [libc::_SC_LEVEL3_CACHE_SIZE, libc::_SC_LEVEL2_CACHE_SIZE] {
            // SAFETY: sysconf has no preconditions; it returns -1 or 0 when it does not know.
            let v = unsafe { libc::sysconf(name) };
            if v > 0 {
                return v as u64;
            }
        }
        0
    })
}

/// Order the copy's non-temporal stores before what follows (the segment's completion, which
/// tells the caller the image is there).
#[inline]
fn stream_fence() {
    // SAFETY: SSE is part of x86-64.
    #[cfg(target_arch = "x86_64")]
    unsafe {
        std::arch::x86_64::_mm_sfence()
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::view::tile_rect;
    use crate::framebuffer::{pack_rgba8, ColorKind};
    use crate::gl::GL_UNSIGNED_BYTE;

    #[test]
    fn streamed_rows_are_the_pixels_bytes() {
        let src: Vec<u32> = (0..64u32).map(|i| i.wrapping_mul(0x9E37_79B9)).collect();
        let want: Vec<u8> = src.iter().flat_map(|p| p.to_le_bytes()).collect();
        // A 16-byte aligned destination, at an offset of 0 and of 4 bytes.
        let mut buf = vec![0u128; 20];
        // SAFETY: a byte view of the u128 buffer (alignment 16), 320 bytes.
        let bytes = unsafe { std::slice::from_raw_parts_mut(buf.as_mut_ptr() as *mut u8, 320) };
        for (off, n, streams) in [(0, 64, true), (0, 12, true), (4, 64, false), (0, 6, false)] {
            bytes.fill(0xAA);
            let did = stream_row(&src[..n], &mut bytes[off..off + 4 * n]);
            assert_eq!(did, streams, "offset {off}, {n} pixels");
            if did {
                stream_fence();
                assert_eq!(&bytes[off..off + 4 * n], &want[..4 * n]);
                assert!(bytes[off + 4 * n..].iter().all(|&b| b == 0xAA), "nothing written past the row");
            }
        }
    }

    /// The copy into a 16-byte aligned buffer and into one 4 bytes off (never streamed),
    /// each with streaming stores and without, gives the same image, with a drawn tile and
    /// a pending clear.
    #[test]
    fn copy_out_is_the_same_streamed_or_not() {
        let (w, h) = (200, 70);
        let mut fb = Framebuffer::new(w, h, ColorKind::Rgba8, 0, false, false).unwrap();
        let clear = crate::framebuffer::clear::ClearCmd {
            rect: crate::base::geom::Rect { x0: 0, y0: 0, x1: w, y1: h },
            color: Some(([0.0, 0.5, 1.0, 1.0], [true; 4])),
            color_bufs: 0,
            depth: None,
            stencil: None,
        };
        for t in 0..8 {
            let (tx, ty) = (t % 4, t / 4);
            // SAFETY: one view at a time.
            let mut v = unsafe { TileView::new(FbPtrs::new(&mut fb), tile_rect(tx, ty, w, h)) };
            clear.record(&mut v);
        }
        {
            // Tile (1, 0) drawn into: resolved, then a row of pixels changed.
            // SAFETY: the only view.
            let mut v = unsafe { TileView::new(FbPtrs::new(&mut fb), tile_rect(1, 0, w, h)) };
            crate::framebuffer::clear::resolve(&mut v);
            for (i, p) in v.color_u8(64, 3, 64).unwrap().iter_mut().enumerate() {
                *p = pack_rgba8(i as u8, 2 * i as u8, 7, 255);
            }
        }
        let n = (w * h * 4) as usize;
        let mut images = Vec::new();
        for off in [0usize, 4] {
            let mut buf = vec![0u128; n / 16 + 2];
            // SAFETY: a byte view of the u128 buffer (alignment 16), at least n + off bytes.
            let bytes = unsafe { std::slice::from_raw_parts_mut((buf.as_mut_ptr() as *mut u8).add(off), n) };
            let d = Drawable {
                buffer: bytes.as_mut_ptr(),
                format: GL_RGBA,
                ty: GL_UNSIGNED_BYTE,
                width: w,
                height: h,
                row_length: 0,
                y_up: true,
            };
            for stream in [true, false] {
                bytes.fill(0xAA);
                d.copy_from_as(&mut fb, ColorBuffer::Front, stream);
                images.push(bytes.to_vec());
            }
        }
        assert!(images.iter().all(|i| *i == images[0]));
        let px = |x: i32, y: i32| {
            let i = ((y * w + x) * 4) as usize;
            [images[0][i], images[0][i + 1], images[0][i + 2], images[0][i + 3]]
        };
        assert_eq!(px(0, 0), [0, 128, 255, 255]);
        assert_eq!(px(199, 69), [0, 128, 255, 255]);
        assert_eq!(px(64 + 5, 3), [5, 10, 7, 255]);
        assert_eq!(px(64 + 5, 4), [0, 128, 255, 255]);
    }
}
