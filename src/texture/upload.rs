//! Client image data to and from the texture store: glTexImage's unpacking (3.6.4, 3.8.1) and
//! the packing of glGetTexImage and glReadPixels (4.3.2, 6.1.4).
//!
//! Unpacking, per pixel group: read the elements at the address the unpack state gives (3.6.4:
//! alignment, row length, skip pixels/rows, and for 3D images image height and skip images;
//! swap bytes per element, a packed type's whole pixel being one element), convert each
//! component to float by table 2.9 (unsigned c/(2^b - 1), signed (2c + 1)/(2^b - 1)), build
//! the RGBA group (absent R, G, B are 0 and A is 1; L is copied to R, G and B), clamp to
//! [0, 1], select the base format's components (table 3.15) and store them ([`format`]),
//! rounding to nearest for the 8-bit store.
//!
//! Pixel transfer (scale, bias, maps) is not applied here: this module unpacks at its identity
//! state, and the caller first runs an image the transfer state changes through
//! `Context::transfer_tex_image`, which always converts COLOR_INDEX images (GL_BITMAP ones
//! included, see [`check_tex_format_type`]) to RGBA through the PIXEL_MAP_I_TO_* tables (3.6.5).
//! Unpacked here directly, an index image becomes (0, 0, 0, 0), as through the initial maps.
//!
//! Client memory is a byte slice: [`client_extent`] says how many bytes the pointer must cover,
//! and the C boundary makes the slice. Multi-byte elements are read in native byte order.
//!
//! [`format`]: super::format

pub mod depth_stencil;
pub mod rect;

use super::format::{self, Base};
use crate::gl::*;
use crate::pixel::PixelStore;

/// A client image as glTexImage*/glGetTexImage describe it. `dims` is 1, 2 or 3: SKIP_IMAGES
/// and IMAGE_HEIGHT apply only to 3D images; SKIP_ROWS applies to 1D images too (as Mesa).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientImage {
    pub dims: u32,
    pub width: i32,
    pub height: i32,
    pub depth: i32,
    pub format: GLenum,
    pub ty: GLenum,
}

/// Component slots of a pixel group; the order a format lists them in.
const R: u8 = 0;
const G: u8 = 1;
const B: u8 = 2;
const A: u8 = 3;
const L: u8 = 4;
const D: u8 = 5;
const I: u8 = 6;
/// The stencil index of a DEPTH_STENCIL group (EXT_packed_depth_stencil): not a color or
/// depth component; `depth_stencil` reads it.
const S: u8 = 7;

/// The components of `format`, in element order (table 3.6), or None for an invalid format.
fn channels(format: GLenum) -> Option<&'static [u8]> {
    Some(match format {
        GL_RED => &[R],
        GL_GREEN => &[G],
        GL_BLUE => &[B],
        GL_ALPHA => &[A],
        GL_RGB => &[R, G, B],
        GL_BGR => &[B, G, R],
        GL_RGBA => &[R, G, B, A],
        GL_BGRA => &[B, G, R, A],
        // EXT_abgr.
        GL_ABGR_EXT => &[A, B, G, R],
        GL_LUMINANCE => &[L],
        GL_LUMINANCE_ALPHA => &[L, A],
        GL_DEPTH_COMPONENT => &[D],
        GL_COLOR_INDEX => &[I],
        GL_DEPTH_STENCIL => &[D, S],
        _ => return None,
    })
}

/// A packed pixel type (3.6.4, tables 3.8-3.10): its size in bytes and, first component first,
/// each component's (shift, bits) within the pixel.
struct Packing {
    bytes: usize,
    fields: &'static [(u32, u32)],
}

#[derive(Clone, Copy)]
enum Ty {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    Packed(&'static Packing),
}

fn pixel_type(ty: GLenum) -> Option<Ty> {
    macro_rules! packed {
        ($bytes:expr, $($f:expr),+) => {{
            const P: Packing = Packing { bytes: $bytes, fields: &[$($f),+] };
            Ty::Packed(&P)
        }};
    }
    Some(match ty {
        GL_UNSIGNED_BYTE => Ty::U8,
        GL_BYTE => Ty::I8,
        GL_UNSIGNED_SHORT => Ty::U16,
        GL_SHORT => Ty::I16,
        GL_UNSIGNED_INT => Ty::U32,
        GL_INT => Ty::I32,
        GL_FLOAT => Ty::F32,
        GL_UNSIGNED_BYTE_3_3_2 => packed!(1, (5, 3), (2, 3), (0, 2)),
        GL_UNSIGNED_BYTE_2_3_3_REV => packed!(1, (0, 3), (3, 3), (6, 2)),
        GL_UNSIGNED_SHORT_5_6_5 => packed!(2, (11, 5), (5, 6), (0, 5)),
        GL_UNSIGNED_SHORT_5_6_5_REV => packed!(2, (0, 5), (5, 6), (11, 5)),
        GL_UNSIGNED_SHORT_4_4_4_4 => packed!(2, (12, 4), (8, 4), (4, 4), (0, 4)),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => packed!(2, (0, 4), (4, 4), (8, 4), (12, 4)),
        GL_UNSIGNED_SHORT_5_5_5_1 => packed!(2, (11, 5), (6, 5), (1, 5), (0, 1)),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => packed!(2, (0, 5), (5, 5), (10, 5), (15, 1)),
        GL_UNSIGNED_INT_8_8_8_8 => packed!(4, (24, 8), (16, 8), (8, 8), (0, 8)),
        GL_UNSIGNED_INT_8_8_8_8_REV => packed!(4, (0, 8), (8, 8), (16, 8), (24, 8)),
        GL_UNSIGNED_INT_10_10_10_2 => packed!(4, (22, 10), (12, 10), (2, 10), (0, 2)),
        GL_UNSIGNED_INT_2_10_10_10_REV => packed!(4, (0, 10), (10, 10), (20, 10), (30, 2)),
        // EXT_packed_depth_stencil: depth in the high 24 bits, stencil in the low 8.
        GL_UNSIGNED_INT_24_8 => packed!(4, (8, 24), (0, 8)),
        _ => return None,
    })
}

impl Ty {
    /// Bytes per element (a packed pixel is one element).
    fn size(self) -> usize {
        match self {
            Ty::U8 | Ty::I8 => 1,
            Ty::U16 | Ty::I16 => 2,
            Ty::U32 | Ty::I32 | Ty::F32 => 4,
            Ty::Packed(p) => p.bytes,
        }
    }
}

/// glTexImage's format/type check: GL_INVALID_ENUM for an unknown format or type (BITMAP
/// included, see the module doc), GL_INVALID_OPERATION for a packed type whose component count
/// does not match the format (3.6.4: the 3-component types need RGB, the 4-component ones RGBA
/// or BGRA, or EXT_abgr's ABGR).
pub fn check_format_type(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    channels(format).ok_or(GL_INVALID_ENUM)?;
    let ty_ok = pixel_type(ty).ok_or(GL_INVALID_ENUM)?;
    // EXT_packed_depth_stencil: DEPTH_STENCIL takes UNSIGNED_INT_24_8 only (else
    // GL_INVALID_ENUM), and that type no other format (GL_INVALID_OPERATION), as Mesa.
    if format == GL_DEPTH_STENCIL && ty != GL_UNSIGNED_INT_24_8 {
        return Err(GL_INVALID_ENUM);
    }
    if ty == GL_UNSIGNED_INT_24_8 && format != GL_DEPTH_STENCIL {
        return Err(GL_INVALID_OPERATION);
    }
    match ty_ok {
        Ty::Packed(p) if p.fields.len() == 3 && format != GL_RGB => Err(GL_INVALID_OPERATION),
        // The 4-component packed types take ABGR_EXT too, as Mesa.
        Ty::Packed(p) if p.fields.len() == 4 && !matches!(format, GL_RGBA | GL_BGRA | GL_ABGR_EXT) => {
            Err(GL_INVALID_OPERATION)
        }
        _ => Ok(()),
    }
}

/// glTexImage's and glTexSubImage's format/type check: [`check_format_type`], and GL_BITMAP,
/// which 3.6.4 allows with COLOR_INDEX (one bit per index, converted to RGBA through the
/// PIXEL_MAP_I_TO_* maps like every index image) and no other texture format.
/// GL_STENCIL_INDEX is a pixel format that textures do not take (3.8.1: "The format
/// STENCIL_INDEX is not allowed", no error named): GL_INVALID_OPERATION for any type
/// glDrawPixels takes with it, as Mesa does (the depth/color mismatch of ARB_depth_texture
/// has the same error; piglit teximage-errors expects it for depth internal formats).
pub fn check_tex_format_type(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    if format == GL_STENCIL_INDEX {
        return if ty == GL_BITMAP || pixel_type(ty).is_some() {
            Err(GL_INVALID_OPERATION)
        } else {
            Err(GL_INVALID_ENUM)
        };
    }
    if ty == GL_BITMAP {
        return if format == GL_COLOR_INDEX { Ok(()) } else { Err(GL_INVALID_ENUM) };
    }
    check_format_type(format, ty)
}

/// A client image as one 2D image of all its rows, the way pixel transfer reads a 3D image:
/// (rows, rows per image, the unpack state with SKIP_IMAGES folded into SKIP_ROWS). The rows
/// of consecutive slices lie IMAGE_HEIGHT (or height) rows apart, so the addresses are the same.
/// None if the row count does not fit an i32.
pub fn as_rows(img: &ClientImage, unpack: &PixelStore) -> Option<(i32, usize, PixelStore)> {
    let (h, d) = (img.height.max(0) as usize, img.depth.max(0) as usize);
    let mut st = *unpack;
    let rows_per_image = if img.dims == 3 && unpack.image_height > 0 { unpack.image_height as usize } else { h };
    let mut rows = h;
    if img.dims == 3 {
        let skip = unpack.skip_images.max(0) as usize * rows_per_image + unpack.skip_rows.max(0) as usize;
        st.skip_rows = i32::try_from(skip).ok()?;
        rows = d.saturating_sub(1) * rows_per_image + h;
    }
    Some((i32::try_from(rows).ok()?, rows_per_image, st))
}

/// ARB_depth_texture (1.4): DEPTH_COMPONENT data goes only into a depth texture and a depth
/// texture takes only DEPTH_COMPONENT data; otherwise GL_INVALID_OPERATION. glGetTexImage
/// follows the same rule (as Mesa).
pub fn check_format_for_base(format: GLenum, base: Base) -> Result<(), GLenum> {
    // DEPTH_STENCIL data is depth data too (EXT_packed_depth_stencil).
    if matches!(format, GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL) != (base == Base::Depth) {
        Err(GL_INVALID_OPERATION)
    } else {
        Ok(())
    }
}

/// Byte offsets of a client image (3.6.4).
struct Layout {
    ty: Ty,
    chans: &'static [u8],
    /// Bytes per pixel group.
    group: usize,
    row: usize,
    image: usize,
    start: usize,
    /// Bytes from the client pointer to the end of the last pixel; 0 for an empty image.
    extent: usize,
}

fn layout(img: &ClientImage, st: &PixelStore) -> Result<Layout, GLenum> {
    check_format_type(img.format, img.ty)?;
    let chans = channels(img.format).ok_or(GL_INVALID_ENUM)?;
    let ty = pixel_type(img.ty).ok_or(GL_INVALID_ENUM)?;
    if img.width < 0 || img.height < 0 || img.depth < 0 {
        return Err(GL_INVALID_VALUE);
    }
    let nn = |v: i32| v.max(0) as usize;
    let (w, h, d) = (nn(img.width), nn(img.height), nn(img.depth));
    let s = ty.size();
    let group = match ty {
        Ty::Packed(_) => s,
        _ => s * chans.len(),
    };
    let per_row = if st.row_length > 0 { nn(st.row_length) } else { w };
    // 3.6.4: k = a/s * ceil(s*n*l / a) elements when s < a, else n*l; in bytes both are the
    // row's byte length rounded up to the alignment (a is 1, 2, 4 or 8; s divides a or a s).
    let a = st.alignment.max(1) as usize;
    let ovf = GL_INVALID_VALUE;
    let row = group.checked_mul(per_row).and_then(|b| b.checked_next_multiple_of(a)).ok_or(ovf)?;
    let three_d = img.dims == 3;
    let rows_per_image = if three_d && st.image_height > 0 { nn(st.image_height) } else { h };
    let image = row.checked_mul(rows_per_image).ok_or(ovf)?;
    let skip_images = if three_d { nn(st.skip_images) } else { 0 };
    let mul = |x: usize, y: usize| x.checked_mul(y).ok_or(ovf);
    let add = |x: usize, y: usize| x.checked_add(y).ok_or(ovf);
    let start = add(add(mul(skip_images, image)?, mul(nn(st.skip_rows), row)?)?, mul(nn(st.skip_pixels), group)?)?;
    let extent = if w == 0 || h == 0 || d == 0 {
        0
    } else {
        let last = add(mul(d - 1, image)?, mul(h - 1, row)?)?;
        add(add(start, last)?, mul(w, group)?)?
    };
    Ok(Layout { ty, chans, group, row, image, start, extent })
}

/// How many bytes from the client pointer an image with this unpack (or pack) state touches:
/// the C boundary must provide a slice at least this long. Errors as [`check_format_type`],
/// plus GL_INVALID_VALUE for negative sizes or an extent beyond the address space.
pub fn client_extent(img: &ClientImage, st: &PixelStore) -> Result<usize, GLenum> {
    if img.ty == GL_BITMAP {
        check_tex_format_type(img.format, img.ty)?;
        if img.width < 0 || img.height < 0 || img.depth < 0 {
            return Err(GL_INVALID_VALUE);
        }
        if img.width == 0 || img.height == 0 || img.depth == 0 {
            return Ok(0);
        }
        let (rows, _, st) = as_rows(img, st).ok_or(GL_INVALID_VALUE)?;
        return rect::extent(img.width, rows, img.format, img.ty, &st);
    }
    layout(img, st).map(|l| l.extent)
}

/// Allocate a texel vector, GL_OUT_OF_MEMORY if that fails.
pub fn alloc_texels(n: usize) -> Result<Vec<u32>, GLenum> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
    Ok(v)
}

#[inline]
fn read_elem(src: &[u8], off: usize, size: usize, swap: bool) -> u32 {
    match size {
        1 => src[off] as u32,
        2 => {
            let mut b = [src[off], src[off + 1]];
            if swap {
                b.reverse();
            }
            u16::from_ne_bytes(b) as u32
        }
        _ => {
            let mut b = [src[off], src[off + 1], src[off + 2], src[off + 3]];
            if swap {
                b.reverse();
            }
            u32::from_ne_bytes(b)
        }
    }
}

#[inline]
fn write_elem(dst: &mut [u8], off: usize, size: usize, v: u32, swap: bool) {
    match size {
        1 => dst[off] = v as u8,
        2 => {
            let mut b = (v as u16).to_ne_bytes();
            if swap {
                b.reverse();
            }
            dst[off..off + 2].copy_from_slice(&b);
        }
        _ => {
            let mut b = v.to_ne_bytes();
            if swap {
                b.reverse();
            }
            dst[off..off + 4].copy_from_slice(&b);
        }
    }
}

/// Table 2.9: an element's raw bits to a float component.
#[inline]
fn to_float(ty: Ty, v: u32) -> f32 {
    match ty {
        Ty::U8 => v as f32 * (1.0 / 255.0),
        Ty::I8 => (2.0 * (v as u8 as i8) as f32 + 1.0) * (1.0 / 255.0),
        Ty::U16 => v as f32 * (1.0 / 65535.0),
        Ty::I16 => (2.0 * (v as u16 as i16) as f32 + 1.0) * (1.0 / 65535.0),
        Ty::U32 => (v as f64 / 4294967295.0) as f32,
        Ty::I32 => ((2.0 * (v as i32) as f64 + 1.0) / 4294967295.0) as f32,
        Ty::F32 => f32::from_bits(v),
        Ty::Packed(_) => unreachable!("packed pixels are split into fields first"),
    }
}

/// Put a component into an RGBA group (3.6.4 "Conversion to RGB/RGBA"; depth goes in R).
#[inline]
fn assign(g: &mut [f32; 4], ch: u8, v: f32) {
    match ch {
        L => {
            g[0] = v;
            g[1] = v;
            g[2] = v;
        }
        D => g[0] = v,
        I | S => {}
        c => g[c as usize] = v,
    }
}

/// Convert a client image to the store of `base` (see the module doc), one `u32` per texel,
/// x fastest, then y, then z. `src` must cover [`client_extent`] bytes (else
/// GL_INVALID_OPERATION, which only a caller bug produces). Errors: those of
/// [`check_format_type`] and [`check_format_for_base`], GL_OUT_OF_MEMORY if the store cannot
/// be allocated.
pub fn unpack_image(src: &[u8], img: &ClientImage, unpack: &PixelStore, base: Base) -> Result<Vec<u32>, GLenum> {
    let lay = layout(img, unpack)?;
    check_format_for_base(img.format, base)?;
    if src.len() < lay.extent {
        return Err(GL_INVALID_OPERATION);
    }
    let (w, h, d) = (img.width as usize, img.height as usize, img.depth as usize);
    let n = w.checked_mul(h).and_then(|x| x.checked_mul(d)).ok_or(GL_OUT_OF_MEMORY)?;
    let mut out = alloc_texels(n)?;
    if n == 0 {
        return Ok(out);
    }
    let size = lay.ty.size();
    let swap = unpack.swap_bytes && size > 1;
    // Color indices map to 0 through the initial pixel maps, alpha included.
    let init = if img.format == GL_COLOR_INDEX { [0.0; 4] } else { [0.0, 0.0, 0.0, 1.0] };
    // Fast paths, bit-identical to the general one: 8-bit unsigned components convert
    // exactly (k/255 rounds back to k), so the stored bytes are the client's, selected for the
    // base (L and I in R, absent colors 0, absent alpha 255); RGBA into RGBA is a copy.
    let rgba8 = img.format == GL_RGBA && img.ty == GL_UNSIGNED_BYTE && base == Base::Rgba;
    let ub = img.ty == GL_UNSIGNED_BYTE && base != Base::Depth && !lay.chans.iter().any(|&c| c == I || c == D);
    for z in 0..d {
        for y in 0..h {
            let row = lay.start + z * lay.image + y * lay.row;
            if rgba8 {
                let bytes = &src[row..row + 4 * w];
                out.extend(bytes.chunks_exact(4).map(|p| u32::from_le_bytes([p[0], p[1], p[2], p[3]])));
                continue;
            }
            if ub {
                let n = lay.chans.len();
                out.extend(src[row..row + n * w].chunks_exact(n).map(|p| {
                    let mut g = [0u8, 0, 0, 255];
                    for (&ch, &v) in lay.chans.iter().zip(p) {
                        match ch {
                            L => g = [v, v, v, g[3]],
                            c => g[c as usize] = v,
                        }
                    }
                    let [r, gg, b, a] = g;
                    u32::from_le_bytes(match base {
                        Base::Alpha => [0, 0, 0, a],
                        Base::Luminance | Base::Intensity | Base::Depth => [r, 0, 0, 255],
                        Base::LuminanceAlpha => [r, 0, 0, a],
                        Base::Rgb => [r, gg, b, 255],
                        Base::Rgba => [r, gg, b, a],
                    })
                }));
                continue;
            }
            for x in 0..w {
                let off = row + x * lay.group;
                let mut g = init;
                match lay.ty {
                    Ty::Packed(p) => {
                        let v = read_elem(src, off, size, swap);
                        for (&(shift, bits), &ch) in p.fields.iter().zip(lay.chans) {
                            let max = (1u32 << bits) - 1;
                            assign(&mut g, ch, ((v >> shift) & max) as f32 / max as f32);
                        }
                    }
                    ty => {
                        for (k, &ch) in lay.chans.iter().enumerate() {
                            assign(&mut g, ch, to_float(ty, read_elem(src, off + k * size, size, swap)));
                        }
                    }
                }
                // Final conversion (3.6.4 via 3.8.1): clamp to [0, 1]; NaN becomes 0.
                let g = g.map(|c| c.max(0.0).min(1.0));
                out.push(format::encode(base, format::select(base, g)));
            }
        }
    }
    Ok(out)
}

/// A component value num/den in [0, 1] to an element's raw bits (4.3.2, table 4.7: unsigned
/// c(2^b - 1), signed ((2^b - 1)c - 1)/2), rounded to nearest. Taking the value as a fraction
/// keeps max * num / den exact where it is an integer or a half (8-bit colors give num/255,
/// and 65535/255 = 257), so ties break the same way on every platform: unsigned ties to even,
/// signed ties upwards, which is what Mesa's glReadPixels and glGetTexImage give (a stored 2/255
/// read as GL_BYTE is 1, as GL_SHORT 257).
#[inline]
fn from_fraction(ty: Ty, num: f64, den: f64) -> u32 {
    let scaled = |max: f64| max * num / den;
    let un = |max: f64| scaled(max).round_ties_even().max(0.0).min(max) as u32;
    // ((s - 1) / 2 + 1/2).floor() = (s / 2).floor(), and s / 2 is exact.
    let sn = |max: f64| (scaled(max) / 2.0).floor() as i64 as u32;
    match ty {
        Ty::U8 => un(255.0),
        Ty::I8 => sn(255.0) & 0xff,
        Ty::U16 => un(65535.0),
        Ty::I16 => sn(65535.0) & 0xffff,
        Ty::U32 => un(4294967295.0),
        Ty::I32 => sn(4294967295.0),
        Ty::F32 => ((num / den) as f32).to_bits(),
        Ty::Packed(p) => {
            let max = ((1u64 << p.fields[0].1) - 1) as f64;
            un(max)
        }
    }
}

/// Where a packed group's LUMINANCE comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Luminance {
    /// glReadPixels: L = R + G + B, clamped to 1 (4.3.2).
    Sum,
    /// glGetTexImage: L = R, the slot table 6.1 gives a texture's luminance; Mesa reads an RGBA
    /// texture back as LUMINANCE this way too (piglit getteximage-luminance).
    Red,
}

/// One pixel group to pack: R, G, B, A as exact fractions (numerator, denominator > 0) in
/// [0, 1]; depth goes in R.
pub type Group = [(f64, f64); 4];

/// The pack side of a client image (4.3.2 for glReadPixels, 6.1.4 for glGetTexImage): where
/// each pixel group goes under the pack state, and how its components become elements of the
/// format and type, every GL 1.2 type including the packed ones. glReadPixels and
/// glGetTexImage both write through it.
pub struct Packer {
    lay: Layout,
    swap: bool,
    lum: Luminance,
}

impl Packer {
    /// Errors: those of [`check_format_type`] and the extent's (see [`client_extent`]).
    pub fn new(img: &ClientImage, pack: &PixelStore, lum: Luminance) -> Result<Packer, GLenum> {
        let lay = layout(img, pack)?;
        let swap = pack.swap_bytes && lay.ty.size() > 1;
        Ok(Packer { lay, swap, lum })
    }

    /// Bytes from the client pointer to the end of the image ([`client_extent`]).
    pub fn extent(&self) -> usize {
        self.lay.extent
    }

    /// Byte offset of group (x, y) of image z.
    #[inline]
    pub fn offset(&self, x: usize, y: usize, z: usize) -> usize {
        self.lay.start + z * self.lay.image + y * self.lay.row + x * self.lay.group
    }

    /// Write group `g` at byte offset `off` (from [`Packer::offset`]; `dst` covers the extent).
    #[inline]
    pub fn put(&self, dst: &mut [u8], off: usize, g: &Group) {
        let comp = |ch: u8| -> (f64, f64) {
            match ch {
                L if self.lum == Luminance::Sum => {
                    let [(r, dr), (gn, dg), (b, db), _] = *g;
                    if dr == dg && dg == db {
                        ((r + gn + b).min(dr), dr)
                    } else {
                        ((r / dr + gn / dg + b / db).min(1.0), 1.0)
                    }
                }
                L | D | I => g[0],
                ch => g[ch as usize],
            }
        };
        let size = self.lay.ty.size();
        match self.lay.ty {
            Ty::Packed(p) => {
                let mut v = 0u32;
                for (&(shift, bits), &ch) in p.fields.iter().zip(self.lay.chans) {
                    let max = ((1u64 << bits) - 1) as f64;
                    let (num, den) = comp(ch);
                    let f = (max * num / den).round_ties_even().max(0.0).min(max);
                    v |= (f as u32) << shift;
                }
                write_elem(dst, off, size, v, self.swap);
            }
            ty => {
                for (k, &ch) in self.lay.chans.iter().enumerate() {
                    let (num, den) = comp(ch);
                    write_elem(dst, off + k * size, size, from_fraction(ty, num, den), self.swap);
                }
            }
        }
    }
}

/// glGetTexImage: write stored texels of `base` (x fastest; `img` gives the size) into `dst`
/// per the pack state and `img.format`/`img.ty`. Stored components become RGBA by table 6.1
/// (they are kept in those slots) and LUMINANCE is R ([`Luminance::Red`]). Bytes the pack
/// state skips are left untouched.
/// Errors: those of [`check_format_type`] (COLOR_INDEX is GL_INVALID_ENUM here: 6.1.4 does not
/// list it), [`check_format_for_base`]; GL_INVALID_OPERATION if `dst` is shorter than
/// [`client_extent`] or `texels` than the image.
pub fn pack_image(
    texels: &[u32],
    base: Base,
    img: &ClientImage,
    pack: &PixelStore,
    dst: &mut [u8],
) -> Result<(), GLenum> {
    if img.format == GL_COLOR_INDEX {
        return Err(GL_INVALID_ENUM);
    }
    let packer = Packer::new(img, pack, Luminance::Red)?;
    check_format_for_base(img.format, base)?;
    let (w, h, d) = (img.width as usize, img.height as usize, img.depth as usize);
    if dst.len() < packer.extent() || texels.len() < w * h * d {
        return Err(GL_INVALID_OPERATION);
    }
    let mut i = 0;
    for z in 0..d {
        for y in 0..h {
            for x in 0..w {
                // Components as fractions: 8-bit color q/255, depth d/1.
                let t = texels[i];
                i += 1;
                let g = if base == Base::Depth {
                    [(f32::from_bits(t) as f64, 1.0), (0.0, 1.0), (0.0, 1.0), (1.0, 1.0)]
                } else {
                    t.to_le_bytes().map(|b| (b as f64, 255.0))
                };
                packer.put(dst, packer.offset(x, y, z), &g);
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> u32 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*seed >> 32) as u32
    }

    fn img(dims: u32, width: i32, height: i32, depth: i32, format: GLenum, ty: GLenum) -> ClientImage {
        ClientImage { dims, width, height, depth, format, ty }
    }

    /// Plain types: (type, bytes, signed, float).
    const PLAIN: [(GLenum, usize, bool, bool); 7] = [
        (GL_UNSIGNED_BYTE, 1, false, false),
        (GL_BYTE, 1, true, false),
        (GL_UNSIGNED_SHORT, 2, false, false),
        (GL_SHORT, 2, true, false),
        (GL_UNSIGNED_INT, 4, false, false),
        (GL_INT, 4, true, false),
        (GL_FLOAT, 4, false, true),
    ];

    /// Packed types restated as (component bits, first component first; REV). Non-REV types
    /// put the first component in the most significant bits, REV ones in the least (3.6.4).
    const PACKED: [(GLenum, usize, &[u32], bool); 12] = [
        (GL_UNSIGNED_BYTE_3_3_2, 1, &[3, 3, 2], false),
        (GL_UNSIGNED_BYTE_2_3_3_REV, 1, &[3, 3, 2], true),
        (GL_UNSIGNED_SHORT_5_6_5, 2, &[5, 6, 5], false),
        (GL_UNSIGNED_SHORT_5_6_5_REV, 2, &[5, 6, 5], true),
        (GL_UNSIGNED_SHORT_4_4_4_4, 2, &[4, 4, 4, 4], false),
        (GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, &[4, 4, 4, 4], true),
        (GL_UNSIGNED_SHORT_5_5_5_1, 2, &[5, 5, 5, 1], false),
        (GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, &[5, 5, 5, 1], true),
        (GL_UNSIGNED_INT_8_8_8_8, 4, &[8, 8, 8, 8], false),
        (GL_UNSIGNED_INT_8_8_8_8_REV, 4, &[8, 8, 8, 8], true),
        (GL_UNSIGNED_INT_10_10_10_2, 4, &[10, 10, 10, 2], false),
        (GL_UNSIGNED_INT_2_10_10_10_REV, 4, &[10, 10, 10, 2], true),
    ];

    /// Format components as letters, in element order.
    const FORMATS: [(GLenum, &str); 10] = [
        (GL_RED, "R"),
        (GL_GREEN, "G"),
        (GL_BLUE, "B"),
        (GL_ALPHA, "A"),
        (GL_RGB, "RGB"),
        (GL_BGR, "BGR"),
        (GL_RGBA, "RGBA"),
        (GL_BGRA, "BGRA"),
        (GL_LUMINANCE, "L"),
        (GL_LUMINANCE_ALPHA, "LA"),
    ];

    /// The texture base that keeps every component of `format`, so a round trip is lossless
    /// up to the 8-bit store.
    fn base_for(format: GLenum) -> Base {
        match format {
            GL_LUMINANCE => Base::Luminance,
            GL_LUMINANCE_ALPHA => Base::LuminanceAlpha,
            _ => Base::Rgba,
        }
    }

    /// Reference (f64) for one pixel: the components in element order to the stored 8-bit
    /// RGBA (table 6.1 slots), then back to the components a pack of `letters` writes, as
    /// 8-bit numerators k of k/255.
    fn reference(letters: &str, comps: &[f64], base: Base) -> Vec<f64> {
        let mut rgba = [0.0, 0.0, 0.0, 1.0];
        for (ch, &v) in letters.chars().zip(comps) {
            let v = v.clamp(0.0, 1.0);
            match ch {
                'R' => rgba[0] = v,
                'G' => rgba[1] = v,
                'B' => rgba[2] = v,
                'A' => rgba[3] = v,
                _ => rgba[0] = v, // L: only R is kept by the luminance bases
            }
        }
        if base != Base::Rgba {
            rgba[1] = 0.0;
            rgba[2] = 0.0;
            if base == Base::Luminance {
                rgba[3] = 1.0;
            }
        }
        let q = rgba.map(|c| (c * 255.0).round());
        letters
            .chars()
            .map(|ch| match ch {
                'R' => q[0],
                'G' => q[1],
                'B' => q[2],
                'A' => q[3],
                _ => q[0], // L is R (Luminance::Red)
            })
            .collect()
    }

    fn put(buf: &mut Vec<u8>, bytes: usize, v: u32) {
        match bytes {
            1 => buf.push(v as u8),
            2 => buf.extend_from_slice(&(v as u16).to_ne_bytes()),
            _ => buf.extend_from_slice(&v.to_ne_bytes()),
        }
    }

    /// Unpack then pack `n` random pixels with tight packing; compare with the f64 reference.
    #[test]
    fn round_trip_every_format_and_type() {
        let mut seed = 7u64;
        let st = PixelStore { alignment: 1, ..PixelStore::default() };
        let n = 64;
        // Plain types with every format.
        for &(format, letters) in &FORMATS {
            for &(ty, bytes, signed, float) in &PLAIN {
                let k = letters.len();
                let mut src = Vec::new();
                let mut comps = Vec::new();
                for _ in 0..n * k {
                    let r = lcg(&mut seed);
                    let (raw, val) = if float {
                        let f = (r % 1500) as f32 / 1000.0 - 0.25;
                        (f.to_bits(), f as f64)
                    } else {
                        let bits = 8 * bytes as u32;
                        let max = ((1u64 << bits) - 1) as f64;
                        let raw = if bits == 32 { r } else { r & ((1 << bits) - 1) };
                        let c = if signed {
                            // Sign-extend, table 2.9: (2c + 1) / (2^b - 1).
                            let s = ((raw as u64) << (64 - bits)) as i64 >> (64 - bits);
                            (2.0 * s as f64 + 1.0) / max
                        } else {
                            raw as f64 / max
                        };
                        (raw, c)
                    };
                    put(&mut src, bytes, raw);
                    comps.push(val);
                }
                let base = base_for(format);
                let im = img(2, n as i32, 1, 1, format, ty);
                let texels = unpack_image(&src, &im, &st, base).unwrap();
                let mut out = vec![0u8; client_extent(&im, &st).unwrap()];
                pack_image(&texels, base, &im, &st, &mut out).unwrap();
                for p in 0..n {
                    let want = reference(letters, &comps[p * k..p * k + k], base);
                    for (c, &w) in want.iter().enumerate() {
                        let off = (p * k + c) * bytes;
                        let b = &out[off..off + bytes];
                        let raw = match bytes {
                            1 => b[0] as u32,
                            2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
                            _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                        };
                        let bits = 8 * bytes as u32;
                        let max = ((1u64 << bits) - 1) as f64;
                        let expect = if float {
                            ((w / 255.0) as f32).to_bits()
                        } else if signed {
                            // Table 4.7: ((2^b - 1)c - 1) / 2, to nearest, ties upwards (Mesa).
                            let v = ((max * w / 255.0 - 1.0) / 2.0 + 0.5).floor() as i64;
                            (v as u64 & (max as u64)) as u32
                        } else {
                            (w * max / 255.0).round() as u32
                        };
                        assert_eq!(raw, expect, "format {format:#x} type {ty:#x} pixel {p} comp {c}");
                    }
                }
            }
        }
        // Packed types with their formats.
        for &(ty, bytes, bits, rev) in &PACKED {
            let formats: &[(GLenum, &str)] =
                if bits.len() == 3 { &[(GL_RGB, "RGB")] } else { &[(GL_RGBA, "RGBA"), (GL_BGRA, "BGRA")] };
            let total: u32 = bits.iter().sum();
            let shift = |k: usize| -> u32 {
                if rev {
                    bits[..k].iter().sum()
                } else {
                    total - bits[..=k].iter().sum::<u32>()
                }
            };
            for &(format, letters) in formats {
                let mut src = Vec::new();
                let mut fields = Vec::new();
                for _ in 0..n {
                    let r = lcg(&mut seed);
                    let raw = if total == 32 { r } else { r & ((1 << total) - 1) };
                    put(&mut src, bytes, raw);
                    fields.push(raw);
                }
                let im = img(2, n as i32, 1, 1, format, ty);
                let texels = unpack_image(&src, &im, &st, Base::Rgba).unwrap();
                let mut out = vec![0u8; client_extent(&im, &st).unwrap()];
                pack_image(&texels, Base::Rgba, &im, &st, &mut out).unwrap();
                for (p, &raw) in fields.iter().enumerate() {
                    let comps: Vec<f64> = (0..bits.len())
                        .map(|k| ((raw >> shift(k)) & ((1 << bits[k]) - 1)) as f64 / ((1u32 << bits[k]) - 1) as f64)
                        .collect();
                    let want = reference(letters, &comps, Base::Rgba);
                    let mut expect = 0u32;
                    for (k, w) in want.iter().enumerate() {
                        expect |= ((w * ((1u32 << bits[k]) - 1) as f64 / 255.0).round() as u32) << shift(k);
                    }
                    let b = &out[p * bytes..p * bytes + bytes];
                    let got = match bytes {
                        1 => b[0] as u32,
                        2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
                        _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                    };
                    assert_eq!(got, expect, "type {ty:#x} format {format:#x} pixel {p}");
                }
            }
        }
    }

    /// The 8-bit fast path stores what the general path does: the same bytes as 16-bit
    /// components k * 257 (= k/255 exactly), which take the general path, for every format
    /// into every color base.
    #[test]
    fn unsigned_byte_path_equals_general_path() {
        let st = PixelStore { alignment: 1, ..PixelStore::default() };
        let bases = [Base::Alpha, Base::Luminance, Base::LuminanceAlpha, Base::Intensity, Base::Rgb, Base::Rgba];
        let mut seed = 3u64;
        for &(format, letters) in &FORMATS {
            let n = 50 * letters.len();
            let ub: Vec<u8> = (0..n).map(|_| lcg(&mut seed) as u8).collect();
            let us: Vec<u8> = ub.iter().flat_map(|&k| (k as u16 * 257).to_ne_bytes()).collect();
            for base in bases {
                let a = unpack_image(&ub, &img(2, 50, 1, 1, format, GL_UNSIGNED_BYTE), &st, base).unwrap();
                let b = unpack_image(&us, &img(2, 50, 1, 1, format, GL_UNSIGNED_SHORT), &st, base).unwrap();
                assert_eq!(a, b, "format {format:#x} base {base:?}");
            }
        }
    }

    #[test]
    fn known_values() {
        let st = PixelStore { alignment: 1, ..PixelStore::default() };
        // 5_6_5: R = 31, G = 0, B = 16 -> (255, 0, round(16/31*255) = 132).
        let v: u16 = (31 << 11) | 16;
        let t = unpack_image(&v.to_ne_bytes(), &img(2, 1, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5), &st, Base::Rgba);
        assert_eq!(t.unwrap()[0].to_le_bytes(), [255, 0, 132, 255]);
        // BYTE -128 -> (2(-128)+1)/255 < 0 -> clamped to 0; 127 -> 1.
        let t = unpack_image(&[0x80, 0x7f, 0, 0], &img(2, 1, 1, 1, GL_RGBA, GL_BYTE), &st, Base::Rgba);
        assert_eq!(t.unwrap()[0].to_le_bytes(), [0, 255, 1, 1]);
        // ALPHA data into a LUMINANCE texture: L = R = 0. RGB into ALPHA: A = 1.
        let t = unpack_image(&[200], &img(2, 1, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE), &st, Base::Luminance);
        assert_eq!(t.unwrap()[0].to_le_bytes(), [0, 0, 0, 255]);
        let t = unpack_image(&[1, 2, 3], &img(2, 1, 1, 1, GL_RGB, GL_UNSIGNED_BYTE), &st, Base::Alpha);
        assert_eq!(t.unwrap()[0].to_le_bytes(), [0, 0, 0, 255]);
        // BGRA bytes land in RGBA order.
        let t = unpack_image(&[1, 2, 3, 4], &img(2, 1, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE), &st, Base::Rgba);
        assert_eq!(t.unwrap()[0].to_le_bytes(), [3, 2, 1, 4]);
        // Color index: the initial pixel maps give (0, 0, 0, 0).
        let t = unpack_image(&[9], &img(2, 1, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE), &st, Base::Rgba);
        assert_eq!(t.unwrap()[0], 0);
        // Depth: UNSIGNED_SHORT 32768 -> 32768/65535; FLOAT 1.5 clamps to 1.
        let t = unpack_image(
            &32768u16.to_ne_bytes(),
            &img(2, 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT),
            &st,
            Base::Depth,
        );
        assert_eq!(f32::from_bits(t.unwrap()[0]), (32768.0f64 / 65535.0) as f32);
        let t = unpack_image(&1.5f32.to_ne_bytes(), &img(2, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT), &st, Base::Depth);
        assert_eq!(f32::from_bits(t.unwrap()[0]), 1.0);
        let mut out = [0u8; 4];
        let d = [0.5f32.to_bits()];
        pack_image(&d, Base::Depth, &img(2, 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT), &st, &mut out).unwrap();
        assert_eq!(u32::from_ne_bytes(out), 2147483648); // round(0.5 * (2^32 - 1)), ties to even

        // An RGB texture read back as LUMINANCE gives R (as Mesa; glReadPixels sums R + G + B).
        let t = [u32::from_le_bytes([51, 52, 53, 255]), u32::from_le_bytes([200, 200, 0, 255])];
        let mut out = [0u8; 2];
        pack_image(&t, Base::Rgb, &img(2, 2, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE), &st, &mut out).unwrap();
        assert_eq!(out, [51, 200]);
        // Signed ties go upwards, as Mesa's: 2/255 as BYTE is (2 - 1) / 2 = 0.5 -> 1, and
        // 2/255 as SHORT (514 - 1) / 2 = 256.5 -> 257; 0 is 0 (-0.5 -> 0).
        let t = [u32::from_le_bytes([2, 0, 0, 255])];
        let mut out = [0u8; 4];
        pack_image(&t, Base::Rgba, &img(2, 1, 1, 1, GL_RGBA, GL_BYTE), &st, &mut out).unwrap();
        assert_eq!(out, [1, 0, 0, 127]);
        let mut out = [0u8; 8];
        pack_image(&t, Base::Rgba, &img(2, 1, 1, 1, GL_RGBA, GL_SHORT), &st, &mut out).unwrap();
        assert_eq!(out[..2], 257i16.to_ne_bytes());
    }

    #[test]
    fn unpack_parameters() {
        // 3x2 RGB ubyte image inside a 5-pixel-wide client image, skipping 1 pixel and 1 row.
        let base = PixelStore { row_length: 5, skip_pixels: 1, skip_rows: 1, ..PixelStore::default() };
        for (alignment, row_bytes) in [(1, 15), (2, 16), (4, 16), (8, 16)] {
            let st = PixelStore { alignment, ..base };
            let im = img(2, 3, 2, 1, GL_RGB, GL_UNSIGNED_BYTE);
            // start = 1 row + 1 pixel; end = start + 1 row + 3 pixels.
            let extent = row_bytes + 3 + row_bytes + 9;
            assert_eq!(client_extent(&im, &st), Ok(extent), "alignment {alignment}");
            let src: Vec<u8> = (0..extent).map(|i| i as u8).collect();
            let t = unpack_image(&src, &im, &st, Base::Rgba).unwrap();
            for y in 0..2 {
                for x in 0..3 {
                    let o = (1 + y) * row_bytes + (1 + x) * 3;
                    let want = [o as u8, o as u8 + 1, o as u8 + 2, 255];
                    assert_eq!(t[y * 3 + x].to_le_bytes(), want, "alignment {alignment} ({x},{y})");
                }
            }
            assert_eq!(unpack_image(&src[..extent - 1], &im, &st, Base::Rgba), Err(GL_INVALID_OPERATION));
        }
        // Default alignment 4 pads a 1-pixel RGB row of 3 bytes to 4.
        let im = img(2, 1, 2, 1, GL_RGB, GL_UNSIGNED_BYTE);
        let t = unpack_image(&[1, 2, 3, 0, 4, 5, 6], &im, &PixelStore::default(), Base::Rgb).unwrap();
        assert_eq!(t[1].to_le_bytes(), [4, 5, 6, 255]);
        // Swap bytes for shorts and for packed pixels.
        let st = PixelStore { swap_bytes: true, alignment: 1, ..PixelStore::default() };
        let v = 0xff00u16.swap_bytes().to_ne_bytes();
        let t = unpack_image(&v, &img(2, 1, 1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT), &st, Base::Luminance).unwrap();
        assert_eq!(t[0].to_le_bytes()[0], (0xff00 as f64 / 65535.0 * 255.0).round() as u8);
        let v = 0xf000u16.swap_bytes().to_ne_bytes(); // R = 15 in 4_4_4_4
        let t = unpack_image(&v, &img(2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4), &st, Base::Rgba).unwrap();
        assert_eq!(t[0].to_le_bytes(), [255, 0, 0, 0]);
        let mut out = [0u8; 2];
        pack_image(&t, Base::Rgba, &img(2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4), &st, &mut out).unwrap();
        assert_eq!(out, v);
        // 3D: image height 3 (one padding row per image), skip one image; 2x2x2 luminance.
        let st = PixelStore { alignment: 1, image_height: 3, skip_images: 1, ..PixelStore::default() };
        let im = img(3, 2, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE);
        // start = 1 image of 6 bytes; end = start + 1 image + 1 row + 2 bytes.
        assert_eq!(client_extent(&im, &st), Ok(6 + 6 + 2 + 2));
        let src: Vec<u8> = (0..16).collect();
        let t = unpack_image(&src, &im, &st, Base::Luminance).unwrap();
        let got: Vec<u8> = t.iter().map(|w| w.to_le_bytes()[0]).collect();
        assert_eq!(got, [6, 7, 8, 9, 12, 13, 14, 15]);
        // 2D ignores image height and skip images; 1D still honours skip rows (as Mesa).
        assert_eq!(client_extent(&img(2, 2, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE), &st), Ok(4));
        let st = PixelStore { alignment: 1, skip_rows: 2, ..PixelStore::default() };
        assert_eq!(client_extent(&img(1, 4, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE), &st), Ok(12));
        // Empty images read nothing.
        assert_eq!(client_extent(&img(2, 0, 5, 1, GL_RGBA, GL_FLOAT), &st), Ok(0));
        assert_eq!(unpack_image(&[], &img(2, 0, 5, 1, GL_RGBA, GL_FLOAT), &st, Base::Rgba), Ok(vec![]));
        // Pack honours the pack state and leaves skipped bytes alone.
        let st = PixelStore { alignment: 4, skip_pixels: 1, ..PixelStore::default() };
        let t = [u32::from_le_bytes([10, 0, 0, 255]), u32::from_le_bytes([20, 0, 0, 255])];
        let im = img(2, 1, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE);
        let mut out = [0xaau8; 6];
        assert_eq!(client_extent(&im, &st), Ok(6));
        pack_image(&t, Base::Luminance, &im, &st, &mut out).unwrap();
        assert_eq!(out, [0xaa, 10, 0xaa, 0xaa, 0xaa, 20]);
    }

    #[test]
    fn format_type_errors() {
        for (ty, ok) in [
            (GL_UNSIGNED_BYTE_3_3_2, GL_RGB),
            (GL_UNSIGNED_BYTE_2_3_3_REV, GL_RGB),
            (GL_UNSIGNED_SHORT_5_6_5, GL_RGB),
            (GL_UNSIGNED_SHORT_5_6_5_REV, GL_RGB),
        ] {
            assert_eq!(check_format_type(ok, ty), Ok(()));
            for bad in [GL_RGBA, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_ALPHA, GL_DEPTH_COMPONENT, GL_RED] {
                assert_eq!(check_format_type(bad, ty), Err(GL_INVALID_OPERATION), "{bad:#x} {ty:#x}");
            }
        }
        for ty in [
            GL_UNSIGNED_SHORT_4_4_4_4,
            GL_UNSIGNED_SHORT_4_4_4_4_REV,
            GL_UNSIGNED_SHORT_5_5_5_1,
            GL_UNSIGNED_SHORT_1_5_5_5_REV,
            GL_UNSIGNED_INT_8_8_8_8,
            GL_UNSIGNED_INT_8_8_8_8_REV,
            GL_UNSIGNED_INT_10_10_10_2,
            GL_UNSIGNED_INT_2_10_10_10_REV,
        ] {
            assert_eq!(check_format_type(GL_RGBA, ty), Ok(()));
            assert_eq!(check_format_type(GL_BGRA, ty), Ok(()));
            for bad in [GL_RGB, GL_BGR, GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_COLOR_INDEX] {
                assert_eq!(check_format_type(bad, ty), Err(GL_INVALID_OPERATION), "{bad:#x} {ty:#x}");
            }
        }
        assert_eq!(check_format_type(GL_INTENSITY, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(check_format_type(GL_RGBA, GL_BITMAP), Err(GL_INVALID_ENUM));
        assert_eq!(check_format_type(GL_RGBA, GL_DOUBLE), Err(GL_INVALID_ENUM));
        assert_eq!(check_format_for_base(GL_DEPTH_COMPONENT, Base::Rgba), Err(GL_INVALID_OPERATION));
        assert_eq!(check_format_for_base(GL_RGBA, Base::Depth), Err(GL_INVALID_OPERATION));
        assert_eq!(check_format_for_base(GL_DEPTH_COMPONENT, Base::Depth), Ok(()));
        let st = PixelStore::default();
        let im = img(2, 1, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE);
        assert_eq!(pack_image(&[0], Base::Rgba, &im, &st, &mut [0; 4]), Err(GL_INVALID_ENUM));
        let im = img(2, -1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE);
        assert_eq!(client_extent(&im, &st), Err(GL_INVALID_VALUE));
        let huge = PixelStore { row_length: i32::MAX, skip_rows: i32::MAX, ..st };
        let im = img(3, 4, 4, 4, GL_RGBA, GL_FLOAT);
        let big = PixelStore { image_height: i32::MAX, skip_images: i32::MAX, ..huge };
        assert!(client_extent(&im, &big).is_err() || client_extent(&im, &big).unwrap() > 1 << 40);
    }
}
