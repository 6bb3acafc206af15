//! S3TC / DXTn block compression (EXT_texture_compression_s3tc, S3_s3tc): the four formats,
//! their block decoder and a simple encoder.
//!
//! A compressed image keeps its blocks (for glGetCompressedTexImage and
//! GL_TEXTURE_COMPRESSED_IMAGE_SIZE) beside texels decoded once per upload into the ordinary
//! RGBA8 store of [`super::format`], so sampling reads them as any RGB/RGBA texture and costs
//! the same. Blocks are 4x4 texels, row-major from the image's first row (y = 0, the bottom
//! row in GL's terms), 8 bytes for DXT1 and 16 for DXT3/DXT5; an image of w x h x d has
//! ceil(w/4) * ceil(h/4) blocks per slice, slices one after another.
//!
//! Decoding follows the published DXTn definition: 5- and 6-bit endpoints widened by bit
//! replication; DXT1 takes the 3-color mode (midpoint and black, transparent for RGBA_DXT1)
//! when color0 <= color1 as 16-bit words, DXT3/DXT5 color blocks always the 4-color mode;
//! DXT3 alpha is the 4-bit value replicated (a * 17); DXT5 alpha interpolates 6 values between
//! a0 and a1 when a0 > a1, else 4 values plus 0 and 255. The spec gives the interpolated
//! values as exact fractions ((2*c0 + c1) / 3 ...) and leaves their rounding open; softgl
//! rounds as Mesa 22.3 llvmpipe does, bit for bit (measured on 16000 random texels of each
//! format through glGetTexImage: 100% identical): a + ((b - a) * w) >> 8 with the weight an
//! 8-bit fraction rounded down (85 and 170 for the thirds, floor(255 j / 7) and
//! floor(255 j / 5) for alpha), and the midpoint (a + b + 1) / 2. That is within 1 of the
//! exact fraction everywhere.
//!
//! Encoding (glTexImage with an S3TC internal format, mipmap generation, sub-image updates
//! of uncompressed data) is a simple fit, not an optimizing compressor: the endpoints are the
//! two texels of the block farthest apart, rounded to 5:6:5, and each texel takes the nearest
//! of the palette they decode to (squared RGB distance); alpha (DXT5) the
//! block's extremes in the 8-value mode and the nearest value, (DXT3) a rounded to 4 bits,
//! (RGBA_DXT1) the 3-color mode with index 3 for texels of alpha < 128. Quality on smooth
//! images is within a few 8-bit steps (tests below); Mesa's encoder searches more and is
//! sharper on edges. Images made from client blocks are never re-encoded.

use super::format::Base;
use crate::gl::*;

/// One of the four S3TC formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dxt {
    /// COMPRESSED_RGB_S3TC_DXT1_EXT: opaque; the 3-color mode's fourth color is black.
    Rgb1,
    /// COMPRESSED_RGBA_S3TC_DXT1_EXT: the 3-color mode's fourth color is transparent black.
    Rgba1,
    /// COMPRESSED_RGBA_S3TC_DXT3_EXT: explicit 4-bit alpha.
    Rgba3,
    /// COMPRESSED_RGBA_S3TC_DXT5_EXT: interpolated alpha.
    Rgba5,
}

impl Dxt {
    /// The format of a specific compressed internal format: the four EXT enums and the
    /// S3_s3tc ones Mesa accepts (RGB_S3TC, RGB4_S3TC as DXT1; RGBA_S3TC, RGBA4_S3TC as DXT3,
    /// Mesa's choice). Not the generic GL_COMPRESSED_* formats: see [`Dxt::for_internal`].
    pub fn from_enum(internal: GLenum) -> Option<Dxt> {
        Some(match internal {
            GL_COMPRESSED_RGB_S3TC_DXT1_EXT | GL_RGB_S3TC | GL_RGB4_S3TC => Dxt::Rgb1,
            GL_COMPRESSED_RGBA_S3TC_DXT1_EXT => Dxt::Rgba1,
            GL_COMPRESSED_RGBA_S3TC_DXT3_EXT | GL_RGBA_S3TC | GL_RGBA4_S3TC => Dxt::Rgba3,
            GL_COMPRESSED_RGBA_S3TC_DXT5_EXT => Dxt::Rgba5,
            // EXT_texture_sRGB: the same blocks, the decoded texels sRGB-encoded
            // (TexImage::srgb says so).
            GL_COMPRESSED_SRGB_S3TC_DXT1_EXT => Dxt::Rgb1,
            GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT => Dxt::Rgba1,
            GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT => Dxt::Rgba3,
            GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT => Dxt::Rgba5,
            _ => return None,
        })
    }

    /// The format an image specified by glTexImage/glCopyTexImage with `internal` in a
    /// `dims`-dimensional target is stored in: a specific format's own, and for the generic
    /// GL_COMPRESSED_RGB / GL_COMPRESSED_RGBA the formats Mesa 22.3 llvmpipe picks (DXT1 and
    /// DXT5; 2D, cube, rectangle and 3D targets, not 1D; for EXT_texture_sRGB's
    /// GL_COMPRESSED_SRGB / GL_COMPRESSED_SRGB_ALPHA the sRGB DXT1 and DXT3, measured). The
    /// other generic formats stay uncompressed (Mesa picks LATC for luminance ones, which softgl does not have).
    pub fn for_internal(internal: GLenum, dims: u32) -> Option<Dxt> {
        match internal {
            GL_COMPRESSED_RGB if dims >= 2 => Some(Dxt::Rgb1),
            GL_COMPRESSED_RGBA if dims >= 2 => Some(Dxt::Rgba5),
            GL_COMPRESSED_SRGB_EXT if dims >= 2 => Some(Dxt::Rgb1),
            GL_COMPRESSED_SRGB_ALPHA_EXT if dims >= 2 => Some(Dxt::Rgba3),
            _ => Dxt::from_enum(internal),
        }
    }

    /// GL_TEXTURE_INTERNAL_FORMAT of an image in this format (the EXT enum, as Mesa reports
    /// for every internal format that chose it).
    pub fn gl_enum(self) -> GLenum {
        match self {
            Dxt::Rgb1 => GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
            Dxt::Rgba1 => GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
            Dxt::Rgba3 => GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
            Dxt::Rgba5 => GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
        }
    }

    /// GL_TEXTURE_INTERNAL_FORMAT of an sRGB image in this format (EXT_texture_sRGB).
    pub fn srgb_enum(self) -> GLenum {
        match self {
            Dxt::Rgb1 => GL_COMPRESSED_SRGB_S3TC_DXT1_EXT,
            Dxt::Rgba1 => GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT,
            Dxt::Rgba3 => GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT,
            Dxt::Rgba5 => GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT,
        }
    }

    pub fn base(self) -> Base {
        if self == Dxt::Rgb1 {
            Base::Rgb
        } else {
            Base::Rgba
        }
    }

    /// Bytes per 4x4 block.
    pub fn block_bytes(self) -> usize {
        if matches!(self, Dxt::Rgb1 | Dxt::Rgba1) {
            8
        } else {
            16
        }
    }

    /// The bytes of a w x h x d image (ceil(w/4) * ceil(h/4) blocks per slice), or None for a
    /// negative size or one whose byte count overflows.
    pub fn image_bytes(self, w: i64, h: i64, d: i64) -> Option<usize> {
        if w < 0 || h < 0 || d < 0 {
            return None;
        }
        let n = ((w + 3) / 4).checked_mul((h + 3) / 4)?.checked_mul(d)?.checked_mul(self.block_bytes() as i64)?;
        usize::try_from(n).ok()
    }
}

/// GL_COMPRESSED_TEXTURE_FORMATS: Mesa's list of S3TC formats, without RGBA_DXT1 (its
/// comment: transparent texels become black, a restriction that keeps it out of the list of
/// general-purpose formats; NVIDIA leaves it out too).
pub const LISTED_FORMATS: [GLenum; 3] =
    [GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT];

/// The 4x4 block size of S3TC formats.
pub const BLOCK: usize = 4;

/// A 5:6:5 color widened to 8 bits per channel by bit replication.
#[inline]
fn rgb565(c: u16) -> [u32; 3] {
    let (r, g, b) = ((c >> 11) as u32 & 31, (c >> 5) as u32 & 63, c as u32 & 31);
    [(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)]
}

/// a + (b - a) * w / 256 rounded down (an arithmetic shift), w an 8-bit weight: the
/// interpolation Mesa 22.3 llvmpipe decodes with (see the module doc).
#[inline]
fn lerp8(a: u32, b: u32, w: i32) -> u32 {
    (a as i32 + (((b as i32 - a as i32) * w) >> 8)) as u32
}

/// The four RGBA8 colors of a color block (`four`: the 4-color mode regardless of the
/// endpoint order, as DXT3/DXT5; `alpha0`: the 3-color mode's fourth color is transparent).
fn palette(c0: u16, c1: u16, four: bool, alpha0: bool) -> [[u32; 4]; 4] {
    let (a, b) = (rgb565(c0), rgb565(c1));
    let px = |f: &dyn Fn(u32, u32) -> u32, al: u32| [f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), al];
    if four || c0 > c1 {
        // Weights 1/3 and 2/3 as 8-bit fractions: floor(255 / 3) = 85 and 170.
        [px(&|x, _| x, 255), px(&|_, y| y, 255), px(&|x, y| lerp8(x, y, 85), 255), px(&|x, y| lerp8(x, y, 170), 255)]
    } else {
        // The midpoint rounds up (pavgb).
        [
            px(&|x, _| x, 255),
            px(&|_, y| y, 255),
            px(&|x, y| (x + y + 1) >> 1, 255),
            [0, 0, 0, if alpha0 { 0 } else { 255 }],
        ]
    }
}

/// The eight alpha values of a DXT5 alpha block: code k between the endpoints at weight
/// (k - 1) / 7 (or / 5), as the 8-bit fraction floor(255 (k - 1) / 7).
fn alpha_palette(a0: u32, a1: u32) -> [u32; 8] {
    let mut p = [a0, a1, 0, 0, 0, 0, 0, 255];
    for (k, v) in p.iter_mut().enumerate().skip(2) {
        let j = k as i32 - 1;
        if a0 > a1 {
            *v = lerp8(a0, a1, j * 255 / 7);
        } else if k < 6 {
            *v = lerp8(a0, a1, j * 255 / 5);
        }
    }
    p
}

/// The 16 texels of one block (index 4 * row + column) as RGBA8 words ([`super::format`]).
/// `block` must hold [`Dxt::block_bytes`] bytes.
pub fn decode_block(fmt: Dxt, block: &[u8]) -> [u32; 16] {
    let color = if fmt.block_bytes() == 16 { &block[8..16] } else { &block[..8] };
    let c0 = u16::from_le_bytes([color[0], color[1]]);
    let c1 = u16::from_le_bytes([color[2], color[3]]);
    let bits = u32::from_le_bytes([color[4], color[5], color[6], color[7]]);
    let pal = palette(c0, c1, fmt.block_bytes() == 16, fmt == Dxt::Rgba1);
    let mut out = [0u32; 16];
    let alpha = match fmt {
        Dxt::Rgba5 => {
            let ap = alpha_palette(block[0] as u32, block[1] as u32);
            let mut idx = [0u8; 8];
            idx[..6].copy_from_slice(&block[2..8]);
            let bits = u64::from_le_bytes(idx);
            Some(std::array::from_fn::<u32, 16, _>(|t| ap[((bits >> (3 * t)) & 7) as usize]))
        }
        Dxt::Rgba3 => {
            let bits = u64::from_le_bytes(block[..8].try_into().expect("8 bytes"));
            Some(std::array::from_fn::<u32, 16, _>(|t| ((bits >> (4 * t)) & 15) as u32 * 17))
        }
        _ => None,
    };
    for (t, o) in out.iter_mut().enumerate() {
        let mut c = pal[((bits >> (2 * t)) & 3) as usize];
        if let Some(a) = &alpha {
            c[3] = a[t];
        }
        *o = u32::from_le_bytes(c.map(|v| v as u8));
    }
    out
}

/// Decode a w x h x d image's blocks (exactly [`Dxt::image_bytes`] of them) into texels,
/// x fastest, then y, then z.
pub fn decode_image(fmt: Dxt, blocks: &[u8], w: usize, h: usize, d: usize) -> Result<Vec<u32>, GLenum> {
    let mut data = super::upload::alloc_texels(w * h * d)?;
    data.resize(w * h * d, 0);
    decode_region(fmt, blocks, &mut data, [w, h, d], [0, 0, 0], [w, h, d]);
    Ok(data)
}

/// Decode the blocks covering the texel region at `off` of size `size` (block-aligned at
/// its start; its end at a block boundary or the image edge) into `data`.
pub fn decode_region(fmt: Dxt, blocks: &[u8], data: &mut [u32], dims: [usize; 3], off: [usize; 3], size: [usize; 3]) {
    let [w, h, _] = dims;
    let (bw, bh, bb) = (w.div_ceil(BLOCK), h.div_ceil(BLOCK), fmt.block_bytes());
    for z in off[2]..off[2] + size[2] {
        for by in off[1] / BLOCK..(off[1] + size[1]).div_ceil(BLOCK) {
            for bx in off[0] / BLOCK..(off[0] + size[0]).div_ceil(BLOCK) {
                let at = ((z * bh + by) * bw + bx) * bb;
                let texels = decode_block(fmt, &blocks[at..at + bb]);
                for j in 0..BLOCK.min(h - by * BLOCK) {
                    for i in 0..BLOCK.min(w - bx * BLOCK) {
                        data[(z * h + by * BLOCK + j) * w + bx * BLOCK + i] = texels[j * BLOCK + i];
                    }
                }
            }
        }
    }
}

/// Squared RGB distance of two RGBA8 colors.
#[inline]
fn dist(a: [u32; 4], b: [u32; 4]) -> u32 {
    (0..3).map(|k| a[k].abs_diff(b[k]).pow(2)).sum()
}

/// An 8-bit color rounded to 5:6:5.
fn to565(c: [u32; 4]) -> u16 {
    let q = |v: u32, max: u32| (v * max + 127) / 255;
    ((q(c[0], 31) << 11) | (q(c[1], 63) << 5) | q(c[2], 31)) as u16
}

/// The 8-byte color block for 16 RGBA8 texels; `transparent` texels (RGBA_DXT1's alpha <
/// 128) take the 3-color mode's index 3. `four`: DXT3/DXT5, whose decoder always uses the
/// 4-color mode.
fn encode_color(px: &[[u32; 4]; 16], transparent: &[bool; 16], four: bool) -> [u8; 8] {
    let any_t = transparent.iter().any(|&t| t);
    // Endpoints: the two opaque texels farthest apart (256 distances per block): exact for
    // blocks of two colors, and on the line of a gradient's extremes.
    let (mut lo, mut hi, mut best) = ([0u32; 4], [0u32; 4], None);
    for (i, (a, &ta)) in px.iter().zip(transparent).enumerate() {
        for (b, &tb) in px[i..].iter().zip(&transparent[i..]) {
            if !ta && !tb && best.map_or(true, |d| dist(*a, *b) > d) {
                (lo, hi, best) = (*a, *b, Some(dist(*a, *b)));
            }
        }
    }
    let (mut c0, mut c1) = (to565(hi), to565(lo));
    if any_t {
        // 3-color mode: color0 <= color1.
        if c0 > c1 {
            std::mem::swap(&mut c0, &mut c1);
        }
    } else if c0 < c1 {
        std::mem::swap(&mut c0, &mut c1);
    }
    let pal = palette(c0, c1, four, true);
    // Opaque texels choose among the palette's colors: all four in the 4-color mode, the
    // first three in the 3-color mode (c0 == c1 in the 4-color order is the 3-color mode
    // too: its third entry is then c0 as well).
    let usable = if four || c0 > c1 { 4 } else { 3 };
    let mut bits = 0u32;
    for (t, (p, &tr)) in px.iter().zip(transparent).enumerate() {
        let idx = if tr { 3 } else { (0..usable).min_by_key(|&i| dist(pal[i], *p)).expect("non-empty") as u32 };
        bits |= idx << (2 * t);
    }
    let mut out = [0u8; 8];
    out[..2].copy_from_slice(&c0.to_le_bytes());
    out[2..4].copy_from_slice(&c1.to_le_bytes());
    out[4..].copy_from_slice(&bits.to_le_bytes());
    out
}

/// The block for 16 RGBA8 texel words (index 4 * row + column).
pub fn encode_block(fmt: Dxt, texels: &[u32; 16]) -> [u8; 16] {
    let px: [[u32; 4]; 16] = std::array::from_fn(|t| texels[t].to_le_bytes().map(|b| b as u32));
    let mut out = [0u8; 16];
    match fmt {
        Dxt::Rgb1 => out[..8].copy_from_slice(&encode_color(&px, &[false; 16], false)),
        Dxt::Rgba1 => {
            let tr = std::array::from_fn(|t| px[t][3] < 128);
            out[..8].copy_from_slice(&encode_color(&px, &tr, false));
        }
        Dxt::Rgba3 => {
            let mut bits = 0u64;
            for (t, p) in px.iter().enumerate() {
                bits |= (((p[3] * 15 + 127) / 255) as u64) << (4 * t);
            }
            out[..8].copy_from_slice(&bits.to_le_bytes());
            out[8..].copy_from_slice(&encode_color(&px, &[false; 16], true));
        }
        Dxt::Rgba5 => {
            let a0 = px.iter().map(|p| p[3]).max().expect("16");
            let a1 = px.iter().map(|p| p[3]).min().expect("16");
            let ap = alpha_palette(a0, a1);
            let mut bits = 0u64;
            if a0 != a1 {
                for (t, p) in px.iter().enumerate() {
                    let k = (0..8).min_by_key(|&k| ap[k].abs_diff(p[3])).expect("8");
                    bits |= (k as u64) << (3 * t);
                }
            }
            out[0] = a0 as u8;
            out[1] = a1 as u8;
            out[2..8].copy_from_slice(&bits.to_le_bytes()[..6]);
            out[8..].copy_from_slice(&encode_color(&px, &[false; 16], true));
        }
    }
    out
}

/// Encode the blocks covering the texel region at `off` of size `size` of `data` (a
/// w x h x d image) into `blocks`; a partial block at the image edge repeats its last
/// column/row (those texels are never sampled).
pub fn encode_region(fmt: Dxt, data: &[u32], blocks: &mut [u8], dims: [usize; 3], off: [usize; 3], size: [usize; 3]) {
    let [w, h, _] = dims;
    let (bw, bh, bb) = (w.div_ceil(BLOCK), h.div_ceil(BLOCK), fmt.block_bytes());
    for z in off[2]..off[2] + size[2] {
        for by in off[1] / BLOCK..(off[1] + size[1]).div_ceil(BLOCK) {
            for bx in off[0] / BLOCK..(off[0] + size[0]).div_ceil(BLOCK) {
                let texels: [u32; 16] = std::array::from_fn(|t| {
                    let x = (bx * BLOCK + t % BLOCK).min(w - 1);
                    let y = (by * BLOCK + t / BLOCK).min(h - 1);
                    data[(z * h + y) * w + x]
                });
                let at = ((z * bh + by) * bw + bx) * bb;
                blocks[at..at + bb].copy_from_slice(&encode_block(fmt, &texels)[..bb]);
            }
        }
    }
}

/// Encode a whole w x h x d image.
pub fn encode_image(fmt: Dxt, data: &[u32], w: usize, h: usize, d: usize) -> Result<Vec<u8>, GLenum> {
    let n = fmt.image_bytes(w as i64, h as i64, d as i64).ok_or(GL_OUT_OF_MEMORY)?;
    let mut blocks = Vec::new();
    blocks.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
    blocks.resize(n, 0);
    if w > 0 && h > 0 {
        encode_region(fmt, data, &mut blocks, [w, h, d], [0, 0, 0], [w, h, d]);
    }
    Ok(blocks)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rgba(t: u32) -> [u8; 4] {
        t.to_le_bytes()
    }

    #[test]
    fn dxt1_four_color_mode_by_hand() {
        // color0 = pure red 0xF800 (255,0,0), color1 = pure blue 0x001F (0,0,255):
        // c0 > c1, so 4-color: c2 = 255 + (-255 * 85 >> 8) = 255 - 85 = 170 red and
        // 255 * 85 >> 8 = 84 blue (exact thirds: 170, 85); c3 = 85 red, 169 blue.
        // Indices: texel t gets t % 4.
        let bits: u32 = (0..16).map(|t| (t % 4) << (2 * t)).sum();
        let mut b = vec![0x00, 0xF8, 0x1F, 0x00];
        b.extend_from_slice(&bits.to_le_bytes());
        let t = decode_block(Dxt::Rgb1, &b);
        assert_eq!(rgba(t[0]), [255, 0, 0, 255]);
        assert_eq!(rgba(t[1]), [0, 0, 255, 255]);
        assert_eq!(rgba(t[2]), [170, 0, 84, 255]);
        assert_eq!(rgba(t[3]), [85, 0, 169, 255]);
        assert_eq!(rgba(t[7]), [85, 0, 169, 255]);
    }

    #[test]
    fn dxt1_three_color_mode_by_hand() {
        // color0 = 0x001F (blue) < color1 = 0xF800 (red): 3-color, c2 = (0+255+1)/2 = 128
        // each, c3 black (transparent for RGBA_DXT1).
        let bits: u32 = (0..16).map(|t| (t % 4) << (2 * t)).sum();
        let mut b = vec![0x1F, 0x00, 0x00, 0xF8];
        b.extend_from_slice(&bits.to_le_bytes());
        let t = decode_block(Dxt::Rgb1, &b);
        assert_eq!(rgba(t[2]), [128, 0, 128, 255]);
        assert_eq!(rgba(t[3]), [0, 0, 0, 255]);
        let t = decode_block(Dxt::Rgba1, &b);
        assert_eq!(rgba(t[3]), [0, 0, 0, 0]);
        // DXT3's color block ignores the order: 4-color mode.
        let mut b3 = vec![0xFF; 8];
        b3.extend_from_slice(&b);
        let t = decode_block(Dxt::Rgba3, &b3);
        assert_eq!(rgba(t[2]), [84, 0, 170, 255]);
    }

    #[test]
    fn dxt5_alpha_modes_by_hand() {
        // a0 = 200 > a1 = 100: 8 values, code k = 200 + (-100 * floor(255 (k-1) / 7)) >> 8:
        // weights 36, 72, 109, 145, 182, 218 give 185, 171, 157, 143, 128, 114 (exact
        // sevenths: 185.7, 171.4, 157.1, 142.9, 128.6, 114.3).
        let codes = [0u64, 1, 2, 7, 6, 5, 4, 3, 0, 0, 0, 0, 0, 0, 0, 0];
        let bits: u64 = codes.iter().enumerate().map(|(t, &c)| c << (3 * t)).sum();
        let mut b = vec![200u8, 100];
        b.extend_from_slice(&bits.to_le_bytes()[..6]);
        b.extend_from_slice(&[0xFF, 0xFF, 0xFF, 0xFF, 0, 0, 0, 0]);
        let t = decode_block(Dxt::Rgba5, &b);
        let a: Vec<u8> = t.iter().map(|&w| rgba(w)[3]).collect();
        assert_eq!(&a[..8], &[200, 100, 185, 114, 128, 143, 157, 171]);
        assert_eq!(rgba(t[0])[..3], [255, 255, 255]);
        // a0 = 100 <= a1 = 200: 6 values, weights 51, 102, 153, 204: 119, 139, 159, 179
        // (exact fifths 120, 140, 160, 180); 6 -> 0, 7 -> 255.
        b[0] = 100;
        b[1] = 200;
        let t = decode_block(Dxt::Rgba5, &b);
        let a: Vec<u8> = t.iter().map(|&w| rgba(w)[3]).collect();
        assert_eq!(&a[..8], &[100, 200, 119, 255, 0, 179, 159, 139]);
    }

    #[test]
    fn dxt3_alpha_by_hand() {
        let bits: u64 = (0..16u64).map(|t| t << (4 * t)).sum();
        let mut b = bits.to_le_bytes().to_vec();
        b.extend_from_slice(&[0, 0, 0, 0, 0, 0, 0, 0]);
        let t = decode_block(Dxt::Rgba3, &b);
        for (k, w) in t.iter().enumerate() {
            assert_eq!(rgba(*w), [0, 0, 0, 17 * k as u8]);
        }
    }

    /// The encoder round trip: exact on blocks of two 5:6:5 colors, close on gradients.
    #[test]
    fn encoder_quality() {
        let mut rng = crate::test_rng::XorShift(7);
        for fmt in [Dxt::Rgb1, Dxt::Rgba1, Dxt::Rgba3, Dxt::Rgba5] {
            // Two exactly representable colors: decoded exactly.
            let a = u32::from_le_bytes([255, 0, 0, 255]);
            let b = u32::from_le_bytes([0, 255, 255, 255]);
            let texels: [u32; 16] = std::array::from_fn(|t| if t % 3 == 0 { a } else { b });
            assert_eq!(decode_block(fmt, &encode_block(fmt, &texels)), texels, "{fmt:?}");
            // A smooth gradient: max error small.
            let mut worst = 0;
            for _ in 0..200 {
                let base = rng.next() as u32;
                let texels: [u32; 16] = std::array::from_fn(|t| {
                    let v = [(base & 0xff) + t as u32 * 3, ((base >> 8) & 0x7f) + t as u32 * 2, 60, 255];
                    u32::from_le_bytes(v.map(|x| x.min(255) as u8))
                });
                let got = decode_block(fmt, &encode_block(fmt, &texels));
                for (g, e) in got.iter().zip(&texels) {
                    for (x, y) in rgba(*g).iter().zip(rgba(*e)) {
                        worst = worst.max(x.abs_diff(y));
                    }
                }
            }
            // The gradient spans 45 steps in red: four palette colors 15 apart leave up to 7.5,
            // 5:6:5 endpoints up to 4 more (measured: 10 for RGB_DXT1, 11 for the others).
            println!("{fmt:?}: max error {worst} on 45-step gradients");
            assert!(worst <= 12, "{fmt:?}: max error {worst}");
        }
    }

    #[test]
    fn image_bytes() {
        assert_eq!(Dxt::Rgb1.image_bytes(5, 3, 1), Some(16));
        assert_eq!(Dxt::Rgba5.image_bytes(5, 3, 1), Some(32));
        assert_eq!(Dxt::Rgba5.image_bytes(0, 0, 1), Some(0));
        assert_eq!(Dxt::Rgba5.image_bytes(-4, 4, 1), None);
        assert_eq!(Dxt::Rgba3.image_bytes(8, 8, 4), Some(256));
    }
}
