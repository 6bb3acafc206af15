//! The framebuffer: color, depth and stencil storage in GL window orientation (row 0 is the
//! bottom row), plus clears, pixel reads and the copy into the caller's OSMesa buffer.
//!
//! Only the buffers the context asked for are allocated: a back color buffer only for a
//! double-buffered drawable. The color buffers keep the precision of the caller's format
//! (8 bits per channel, 5/6/5, or f32), so that what a later blend or read sees is what the
//! caller's buffer can hold.

pub mod accum;
pub mod attach;
pub mod blit;
pub mod clear;
pub mod copy_out;
pub mod depth_stencil;
pub mod read_pixels;
pub mod resolve;
pub mod shared;
pub mod storage;
pub mod view;

use crate::base::geom::{Rect, TILE};
use clear::ClearCmd;
use shared::FbShare;
use std::sync::Arc;
pub use storage::PixelBuf;

/// How colors are stored and quantized.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorKind {
    /// 8 bits per channel, with alpha.
    Rgba8,
    /// 8 bits per channel, no alpha channel: alpha reads as 1.
    Rgb8,
    /// 5/6/5 bits, no alpha. Stored as 8-bit values that are exact 5/6/5 expansions.
    Rgb565,
    /// 32-bit float per channel (OSMesa GL_FLOAT buffers).
    RgbaF32,
}

impl ColorKind {
    /// GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS.
    pub fn bits(self) -> [i32; 4] {
        match self {
            ColorKind::Rgba8 => [8, 8, 8, 8],
            ColorKind::Rgb8 => [8, 8, 8, 0],
            ColorKind::Rgb565 => [5, 6, 5, 0],
            ColorKind::RgbaF32 => [32, 32, 32, 32],
        }
    }
}

/// One color buffer of a framebuffer (the left ones: there are no stereo buffers).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorBuffer {
    Front,
    Back,
}

impl ColorBuffer {
    /// The buffer's bit in a [`ColorTarget`]'s mask.
    pub fn bit(self) -> u8 {
        match self {
            ColorBuffer::Front => 1,
            ColorBuffer::Back => 2,
        }
    }
}

/// The color buffers drawing writes (glDrawBuffer, 4.2.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ColorTarget {
    #[default]
    Front,
    Back,
    Both,
}

impl ColorTarget {
    /// Bit 0 the front buffer, bit 1 the back buffer.
    pub fn bits(self) -> u8 {
        match self {
            ColorTarget::Front => 1,
            ColorTarget::Back => 2,
            ColorTarget::Both => 3,
        }
    }

    /// The buffers, front first.
    pub fn buffers(self) -> &'static [ColorBuffer] {
        match self {
            ColorTarget::Front => &[ColorBuffer::Front],
            ColorTarget::Back => &[ColorBuffer::Back],
            ColorTarget::Both => &[ColorBuffer::Front, ColorBuffer::Back],
        }
    }
}

/// Color storage. 8-bit kinds pack R,G,B,A bytes in memory order into a `u32`.
pub enum ColorData {
    U8(PixelBuf<u32>),
    F32(PixelBuf<[f32; 4]>),
}

impl ColorData {
    /// Another handle on the same storage.
    ///
    /// # Safety
    /// As [`PixelBuf::share`].
    pub unsafe fn share(&self) -> ColorData {
        // SAFETY: forwarded contract.
        unsafe {
            match self {
                ColorData::U8(b) => ColorData::U8(b.share()),
                ColorData::F32(b) => ColorData::F32(b.share()),
            }
        }
    }

    /// Pixels stored.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        match self {
            ColorData::U8(b) => b.len(),
            ColorData::F32(b) => b.len(),
        }
    }
}

/// Depth storage, values in [0, 2^bits - 1].
pub enum DepthData {
    D16(PixelBuf<u16>),
    /// 24-bit values in the low bits of a u32.
    D24(PixelBuf<u32>),
    D32(PixelBuf<u32>),
}

impl DepthData {
    /// Values stored.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        match self {
            DepthData::D16(b) => b.len(),
            DepthData::D24(b) | DepthData::D32(b) => b.len(),
        }
    }

    pub fn bits(&self) -> u32 {
        match self {
            DepthData::D16(_) => 16,
            DepthData::D24(_) => 24,
            DepthData::D32(_) => 32,
        }
    }
    /// Another handle on the same storage.
    ///
    /// # Safety
    /// As [`PixelBuf::share`].
    pub unsafe fn share(&self) -> DepthData {
        // SAFETY: forwarded contract.
        unsafe {
            match self {
                DepthData::D16(b) => DepthData::D16(b.share()),
                DepthData::D24(b) => DepthData::D24(b.share()),
                DepthData::D32(b) => DepthData::D32(b.share()),
            }
        }
    }

    /// Zeroed storage of `n` values of `bits` (16, 24 or 32) bits; None if memory is short.
    pub fn new(bits: u32, n: usize) -> Option<DepthData> {
        Some(match bits {
            16 => DepthData::D16(PixelBuf::try_new(n, 0)?),
            24 => DepthData::D24(PixelBuf::try_new(n, 0)?),
            _ => DepthData::D32(PixelBuf::try_new(n, 0)?),
        })
    }

    /// The value at `i`.
    #[inline]
    pub fn get(&self, i: usize) -> u32 {
        match self {
            DepthData::D16(b) => b[i] as u32,
            DepthData::D24(b) | DepthData::D32(b) => b[i],
        }
    }

    /// Store `v` (at most [`DepthData::max_value`]) at `i`.
    #[inline]
    pub fn set(&mut self, i: usize, v: u32) {
        match self {
            DepthData::D16(b) => b[i] = v as u16,
            DepthData::D24(b) | DepthData::D32(b) => b[i] = v,
        }
    }

    /// Largest storable value, 2^bits - 1.
    pub fn max_value(&self) -> u32 {
        match self {
            DepthData::D16(_) => 0xFFFF,
            DepthData::D24(_) => 0xFF_FFFF,
            DepthData::D32(_) => 0xFFFF_FFFF,
        }
    }
}

/// The buffers of one drawable.
pub struct Framebuffer {
    pub width: i32,
    pub height: i32,
    pub kind: ColorKind,
    /// The front (or only) color buffer.
    pub color: ColorData,
    /// The back color buffer of a double-buffered drawable.
    pub back: Option<ColorData>,
    pub depth: Option<DepthData>,
    pub stencil: Option<PixelBuf<u8>>,
    /// Accumulation buffer: RGBA in f32 per channel (24-bit mantissa and a sign, more than
    /// the 16 signed bits Mesa keeps, so long accumulations lose less; values stay within
    /// [-1, 1] as the spec's fixed-point range).
    pub accum: Option<PixelBuf<[f32; 4]>>,
    /// Per tile of `crate::base::geom::TILE` pixels (row-major), a clear not yet written (lazy
    /// clears, see `clear.rs`): the tile's pixels are that clear's values in every buffer
    /// it names, whatever the storage holds. Raster threads read and write a tile's entry
    /// only while they own the tile; everything else sees a framebuffer with none pending
    /// (`resolve_lazy_clears`).
    pub lazy: PixelBuf<Option<ClearCmd>>,
    /// Set when the storage is shared with other handles (a GLX drawable's buffers, see
    /// `shared.rs`): its pixels are then reached only under that protocol.
    pub share: Option<Arc<FbShare>>,
    /// The color buffer holds sRGB-encoded R, G, B (a framebuffer object's sRGB texture or
    /// renderbuffer, EXT_framebuffer_sRGB's FRAMEBUFFER_SRGB_CAPABLE): with
    /// GL_FRAMEBUFFER_SRGB on, writes encode and blending decodes. Window buffers are linear.
    pub srgb: bool,
    /// Sample planes (1 for a single-sample framebuffer): a multisample framebuffer's color,
    /// depth and stencil storage hold `samples` images of width x height one after another
    /// (`view::FbPtrs`); only the drawing pipeline (per-sample views) and the resolve read
    /// planes past the first.
    pub samples: u32,
}

/// Depth bits rounded to a storage format the way Mesa's OSMesa does: 1..16 -> 16,
/// 17..24 -> 24, more -> 32.
pub fn depth_storage_bits(requested: i32) -> u32 {
    match requested {
        i32::MIN..=0 => 0,
        1..=16 => 16,
        17..=24 => 24,
        _ => 32,
    }
}

impl Framebuffer {
    /// Allocates the buffers (one color buffer). Returns None when the size overflows or
    /// memory is short.
    pub fn new(width: i32, height: i32, kind: ColorKind, depth_bits: u32, stencil: bool, accum: bool) -> Option<Self> {
        Framebuffer::with_planes(width, height, kind, depth_bits, stencil, accum, 1)
    }

    /// As [`Framebuffer::new`] with `samples` sample planes of color, depth and stencil (a
    /// window of a multisample config); the accumulation buffer has one value per pixel.
    pub fn with_planes(
        width: i32,
        height: i32,
        kind: ColorKind,
        depth_bits: u32,
        stencil: bool,
        accum: bool,
        samples: u32,
    ) -> Option<Self> {
        let samples = samples.max(1);
        let pixels = (width.max(0) as usize).checked_mul(height.max(0) as usize)?;
        let n = pixels.checked_mul(samples as usize)?;
        let color = color_storage(kind, n)?;
        let depth = match depth_bits {
            0 => None,
            b => Some(DepthData::new(b, n)?),
        };
        let stencil = if stencil { Some(PixelBuf::try_new(n, 0u8)?) } else { None };
        let accum = if accum { Some(PixelBuf::try_new(pixels, [0.0f32; 4])?) } else { None };
        let lazy = PixelBuf::try_new(tiles(width) * tiles(height), None)?;
        Some(Framebuffer {
            width,
            height,
            kind,
            color,
            back: None,
            depth,
            stencil,
            accum,
            lazy,
            share: None,
            srgb: false,
            samples,
        })
    }

    /// A framebuffer of existing buffers (a framebuffer object's images, each `width` x
    /// `height`), with no back or accumulation buffer. None if memory is short.
    pub fn from_parts(
        width: i32,
        height: i32,
        kind: ColorKind,
        color: ColorData,
        depth: Option<DepthData>,
        stencil: Option<PixelBuf<u8>>,
    ) -> Option<Self> {
        let lazy = PixelBuf::try_new(tiles(width) * tiles(height), None)?;
        Some(Framebuffer {
            width,
            height,
            kind,
            color,
            back: None,
            depth,
            stencil,
            accum: None,
            lazy,
            share: None,
            samples: 1,
            srgb: false,
        })
    }

    /// The same as a multisample framebuffer of `samples` sample planes, whose buffers hold
    /// `samples` times the pixels (checked: a short buffer would put planes outside it).
    pub fn with_samples(mut self, samples: u32) -> Option<Self> {
        let n = (self.width.max(0) as usize * self.height.max(0) as usize).checked_mul(samples.max(1) as usize)?;
        let ok = self.color.len() == n
            && self.back.as_ref().map_or(true, |b| b.len() == n)
            && self.depth.as_ref().map_or(true, |d| d.len() == n)
            && self.stencil.as_ref().map_or(true, |s| s.len() == n)
            && self.accum.is_none();
        self.samples = samples.max(1);
        ok.then_some(self)
    }

    /// The same made shareable ([`Framebuffer::shared_handle`]), with `share` describing how
    /// it is shown.
    pub fn into_shared(mut self, share: FbShare) -> Framebuffer {
        self.share = Some(Arc::new(share));
        self
    }

    /// Another handle on a shared framebuffer's storage (None if it is not shared): the
    /// same buffers, to be drawn into by another renderer.
    pub fn shared_handle(&self) -> Option<Framebuffer> {
        let share = self.share.clone()?;
        // SAFETY: the storage of a framebuffer with a share is reached only by the raster
        // threads' segments, which run one at a time, or under `FbShare::exclusive`, whatever
        // handle a renderer holds (`shared.rs`), so accesses through the handles never overlap.
        unsafe {
            Some(Framebuffer {
                width: self.width,
                height: self.height,
                kind: self.kind,
                color: self.color.share(),
                back: self.back.as_ref().map(|c| c.share()),
                depth: self.depth.as_ref().map(|d| d.share()),
                stencil: self.stencil.as_ref().map(|b| b.share()),
                accum: self.accum.as_ref().map(|b| b.share()),
                lazy: self.lazy.share(),
                share: Some(share),
                srgb: self.srgb,
                samples: self.samples,
            })
        }
    }

    /// Whether `other` is a handle on the same shared storage.
    pub fn same_storage(&self, other: &Framebuffer) -> bool {
        self.share.is_some() && self.lazy.same_storage(&other.lazy)
    }

    /// The same with a back color buffer (None if memory is short).
    pub fn with_back_buffer(mut self) -> Option<Self> {
        let n = self.width.max(0) as usize * self.height.max(0) as usize * self.samples.max(1) as usize;
        self.back = Some(color_storage(self.kind, n)?);
        Some(self)
    }

    /// Where drawing into `t` goes: without a back buffer every target is the front one.
    pub fn target(&self, t: ColorTarget) -> ColorTarget {
        if self.back.is_some() {
            t
        } else {
            ColorTarget::Front
        }
    }

    /// The buffer reads of `b` see: without a back buffer, the front one.
    pub fn buffer(&self, b: ColorBuffer) -> ColorBuffer {
        if self.back.is_some() {
            b
        } else {
            ColorBuffer::Front
        }
    }

    /// Exchange the front and back buffers' storage (a no-op without a back buffer), so that
    /// code reading or writing `color` works on the back one. Pending lazy clears name the
    /// buffers by position, so there must be none (`resolve_lazy_clears`).
    pub fn exchange_color(&mut self) {
        debug_assert!(self.lazy.iter().all(Option::is_none));
        if let Some(b) = self.back.as_mut() {
            std::mem::swap(&mut self.color, b);
        }
    }

    /// Tiles per row of tiles.
    pub fn tiles_x(&self) -> usize {
        tiles(self.width)
    }

    /// Write every pending lazy clear into the storage.
    pub fn resolve_lazy_clears(&mut self) {
        if self.lazy.iter().all(Option::is_none) {
            return;
        }
        let (w, h) = (self.width, self.height);
        let ptrs = view::FbPtrs::new(self);
        // SAFETY: `self` is borrowed mutably for the whole loop and one view is used at a time.
        let mut v = unsafe { view::TileView::new(ptrs, Rect { x0: 0, y0: 0, x1: w, y1: h }) };
        clear::resolve_all(&mut v);
    }

    pub fn depth_bits(&self) -> u32 {
        self.depth.as_ref().map_or(0, |d| d.bits())
    }
}

/// A zeroed color buffer of `n` pixels.
pub fn color_storage(kind: ColorKind, n: usize) -> Option<ColorData> {
    Some(match kind {
        ColorKind::RgbaF32 => ColorData::F32(PixelBuf::try_new(n, [0.0; 4])?),
        _ => ColorData::U8(PixelBuf::try_new(n, 0)?),
    })
}

/// Tiles along an edge of `n` pixels.
fn tiles(n: i32) -> usize {
    (n.max(0) as usize).div_ceil(TILE as usize)
}

/// Pack 8-bit channels into the in-memory RGBA byte order.
#[inline(always)]
pub fn pack_rgba8(r: u8, g: u8, b: u8, a: u8) -> u32 {
    u32::from_le_bytes([r, g, b, a])
}

/// Round to the nearest integer, ties to even, for 0 <= v < 2^22: adding and subtracting
/// 1.5 * 2^23 leaves the rounded value under IEEE round-to-nearest-even. Branch-free and
/// vectorizable (unlike `round_ties_even` on baseline x86-64, which is a libm call).
#[inline(always)]
pub fn round_even(v: f32) -> f32 {
    const MAGIC: f32 = 12582912.0;
    (v + MAGIC) - MAGIC
}

/// Round a \[0,1\] float to an n-bit unsigned normalized value: to nearest, ties to even, as
/// Mesa's float-to-unorm conversion (and llvmpipe's) does, so that e.g. a clear color of 0.3
/// (76.5 in 8 bits) stores 76 as there. NaN becomes 0.
#[inline(always)]
pub fn float_to_unorm(c: f32, max: f32) -> u32 {
    let c = if c > 0.0 { c.min(1.0) } else { 0.0 };
    round_even(c * max) as u32
}

/// Quantize a color to the storage of `kind`, returning the stored 8-bit channels.
#[inline(always)]
pub fn quantize_u8(kind: ColorKind, c: [f32; 4]) -> [u8; 4] {
    match kind {
        ColorKind::Rgb565 => {
            let r = float_to_unorm(c[0], 31.0);
            let g = float_to_unorm(c[1], 63.0);
            let b = float_to_unorm(c[2], 31.0);
            [((r << 3) | (r >> 2)) as u8, ((g << 2) | (g >> 4)) as u8, ((b << 3) | (b >> 2)) as u8, 255]
        }
        ColorKind::Rgb8 => [
            float_to_unorm(c[0], 255.0) as u8,
            float_to_unorm(c[1], 255.0) as u8,
            float_to_unorm(c[2], 255.0) as u8,
            255,
        ],
        _ => [
            float_to_unorm(c[0], 255.0) as u8,
            float_to_unorm(c[1], 255.0) as u8,
            float_to_unorm(c[2], 255.0) as u8,
            float_to_unorm(c[3], 255.0) as u8,
        ],
    }
}

/// An 8-bit stored color as floats; 5/6/5 values exactly (v/31, v/63); no alpha reads 1.
#[inline(always)]
pub fn unpack(kind: ColorKind, p: u32) -> [f32; 4] {
    let b = p.to_le_bytes();
    match kind {
        ColorKind::Rgb565 => [(b[0] >> 3) as f32 / 31.0, (b[1] >> 2) as f32 / 63.0, (b[2] >> 3) as f32 / 31.0, 1.0],
        ColorKind::Rgb8 => [b[0] as f32 / 255.0, b[1] as f32 / 255.0, b[2] as f32 / 255.0, 1.0],
        _ => b.map(|v| v as f32 / 255.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm_rounding_round_trips_every_byte() {
        for i in 0..=255u32 {
            assert_eq!(float_to_unorm(i as f32 / 255.0, 255.0), i);
        }
        assert_eq!(float_to_unorm(f32::NAN, 255.0), 0);
        assert_eq!(float_to_unorm(2.0, 255.0), 255);
        assert_eq!(float_to_unorm(-1.0, 255.0), 0);
        // Ties go to even, as in Mesa: 0.3 * 255 = 76.5 in f32.
        assert_eq!(float_to_unorm(0.3, 255.0), 76);
        assert_eq!(float_to_unorm(0.1, 255.0), 26);
    }

    #[test]
    fn rgb565_stores_exact_expansions() {
        let q = quantize_u8(ColorKind::Rgb565, [1.0, 0.5, 0.0, 0.3]);
        assert_eq!(q, [255, 130, 0, 255]); // 0.5*63 = 31.5 -> 32 -> 32<<2|32>>4 = 130
    }
}
