//! Client image data to and from the texture store: glTexImage's unpacking (3.6.4, 3.8.1) and
//! glGetTexImage's packing (4.3.2, 6.1.4).
//!
//! Unpacking, per pixel group: read the elements at the address the unpack state gives (3.6.4:
//! alignment, row length, skip pixels/rows, and for 3D images image height and skip images;
//! swap bytes per element, a packed type's whole pixel being one element), convert each
//! component to float by table 2.9 (unsigned c/(2^b - 1), signed (2c + 1)/(2^b - 1)), build
//! the RGBA group (absent R, G, B are 0 and A is 1; L is copied to R, G and B), clamp to
//! [0, 1], select the base format's components (table 3.15) and store them ([`format`]),
//! rounding to nearest for the 8-bit store.
//!
//! Not modelled: pixel transfer (scale, bias, maps) is taken at its initial identity state. So a
//! COLOR_INDEX image, whose indices go through the PIXEL_MAP_I_TO_* tables (3.6.5), becomes
//! (0, 0, 0, 0): the initial maps have one entry, 0. BITMAP images are rejected with
//! GL_INVALID_ENUM, as Mesa does for glTexImage.
//!
//! Client memory is a byte slice: [`client_extent`] says how many bytes the pointer must cover,
//! and the C boundary makes the slice. Multi-byte elements are read in native byte order.
//!
//! [`format`]: super::format

use super::format::{self, Base};
use crate::context::PixelStore;
use crate::gl::*;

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
        GL_LUMINANCE => &[L],
        GL_LUMINANCE_ALPHA => &[L, A],
        GL_DEPTH_COMPONENT => &[D],
        GL_COLOR_INDEX => &[I],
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
/// or BGRA).
pub fn check_format_type(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    channels(format).ok_or(GL_INVALID_ENUM)?;
    match pixel_type(ty).ok_or(GL_INVALID_ENUM)? {
        Ty::Packed(p) if p.fields.len() == 3 && format != GL_RGB => Err(GL_INVALID_OPERATION),
        Ty::Packed(p) if p.fields.len() == 4 && format != GL_RGBA && format != GL_BGRA => Err(GL_INVALID_OPERATION),
        _ => Ok(()),
    }
}

/// ARB_depth_texture (1.4): DEPTH_COMPONENT data goes only into a depth texture and a depth
/// texture takes only DEPTH_COMPONENT data; otherwise GL_INVALID_OPERATION. glGetTexImage
/// follows the same rule (as Mesa).
pub fn check_format_for_base(format: GLenum, base: Base) -> Result<(), GLenum> {
    if (format == GL_DEPTH_COMPONENT) != (base == Base::Depth) {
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
        I => {}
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
    // Fast path for the common case; bit-identical to the general one (c/255 rounds back to c).
    let rgba8 = img.format == GL_RGBA && img.ty == GL_UNSIGNED_BYTE && base == Base::Rgba;
    for z in 0..d {
        for y in 0..h {
            let row = lay.start + z * lay.image + y * lay.row;
            if rgba8 {
                let bytes = &src[row..row + 4 * w];
                out.extend(bytes.chunks_exact(4).map(|p| u32::from_le_bytes([p[0], p[1], p[2], p[3]])));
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

/// Float to an element's raw bits, round to nearest even (4.3.2, table 4.7: unsigned
/// c*(2^b - 1), signed ((2^b - 1)c - 1)/2). `c` is in [0, 1].
#[inline]
fn from_float(ty: Ty, c: f32) -> u32 {
    let c = c as f64;
    let un = |max: f64| (c * max).round_ties_even().max(0.0).min(max) as u32;
    let sn = |max: f64| ((max * c - 1.0) / 2.0).round_ties_even() as i64 as u32;
    match ty {
        Ty::U8 => un(255.0),
        Ty::I8 => sn(255.0) & 0xff,
        Ty::U16 => un(65535.0),
        Ty::I16 => sn(65535.0) & 0xffff,
        Ty::U32 => un(4294967295.0),
        Ty::I32 => sn(4294967295.0),
        Ty::F32 => (c as f32).to_bits(),
        Ty::Packed(_) => unreachable!("packed pixels are assembled from fields"),
    }
}

/// glGetTexImage: write stored texels of `base` (x fastest; `img` gives the size) into `dst`
/// per the pack state and `img.format`/`img.ty`. Stored components become RGBA by table 6.1
/// (they are kept in those slots), and LUMINANCE is R + G + B clamped to 1 (4.3.2; for a
/// luminance texture that is L). Bytes the pack state skips are left untouched.
/// Errors: those of [`check_format_type`] (COLOR_INDEX is GL_INVALID_ENUM here: 6.1.4 does not
/// list it), [`check_format_for_base`]; GL_INVALID_OPERATION if `dst` is shorter than
/// [`client_extent`] or `texels` than the image.
pub fn pack_image(texels: &[u32], base: Base, img: &ClientImage, pack: &PixelStore, dst: &mut [u8]) -> Result<(), GLenum> {
    if img.format == GL_COLOR_INDEX {
        return Err(GL_INVALID_ENUM);
    }
    let lay = layout(img, pack)?;
    check_format_for_base(img.format, base)?;
    let (w, h, d) = (img.width as usize, img.height as usize, img.depth as usize);
    if dst.len() < lay.extent || texels.len() < w * h * d {
        return Err(GL_INVALID_OPERATION);
    }
    let size = lay.ty.size();
    let swap = pack.swap_bytes && size > 1;
    let mut i = 0;
    for z in 0..d {
        for y in 0..h {
            let row = lay.start + z * lay.image + y * lay.row;
            for x in 0..w {
                let c = format::decode(base, texels[i]);
                i += 1;
                let comp = |ch: u8| match ch {
                    L => (c[0] + c[1] + c[2]).min(1.0),
                    D => c[0],
                    ch => c[ch as usize],
                };
                let off = row + x * lay.group;
                match lay.ty {
                    Ty::Packed(p) => {
                        let mut v = 0u32;
                        for (&(shift, bits), &ch) in p.fields.iter().zip(lay.chans) {
                            let max = (1u32 << bits) - 1;
                            let f = (comp(ch) as f64 * max as f64).round_ties_even().max(0.0).min(max as f64);
                            v |= (f as u32) << shift;
                        }
                        write_elem(dst, off, size, v, swap);
                    }
                    ty => {
                        for (k, &ch) in lay.chans.iter().enumerate() {
                            write_elem(dst, off + k * size, size, from_float(ty, comp(ch)), swap);
                        }
                    }
                }
            }
        }
    }
    Ok(())
}
