//! EXT_packed_depth_stencil's client data: DEPTH_STENCIL groups of type UNSIGNED_INT_24_8,
//! one 32-bit element per pixel with the depth in its high 24 bits (as an unsigned
//! normalized value) and the stencil index in its low 8. The depth component goes through
//! the common unpacking as a depth value (`super::unpack_image`); this reads the stencil
//! indices beside it and writes whole groups, with the same addressing (alignment, row
//! length, skips, byte swapping of the element).

use super::{layout, read_elem, write_elem, ClientImage};
use crate::gl::*;
use crate::pixel::PixelStore;

/// Largest 24-bit depth value.
pub const DEPTH24_MAX: u32 = 0xFF_FFFF;

/// The stencil indices of a client image for a DEPTH_STENCIL texture, x fastest, then y,
/// then z: the low 8 bits of each DEPTH_STENCIL group, 0 for DEPTH_COMPONENT data (3.8.1 of
/// GL 3.0: a depth/stencil texture given depth data only). `src` covers the image (checked
/// by the caller's unpacking of the same image).
pub fn unpack_stencil(src: &[u8], img: &ClientImage, unpack: &PixelStore) -> Result<Vec<u8>, GLenum> {
    let (w, h, d) = (img.width.max(0) as usize, img.height.max(0) as usize, img.depth.max(0) as usize);
    let n = w * h * d;
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
    if img.format != GL_DEPTH_STENCIL {
        out.resize(n, 0);
        return Ok(out);
    }
    let lay = layout(img, unpack)?;
    if src.len() < lay.extent {
        return Err(GL_INVALID_OPERATION);
    }
    let swap = unpack.swap_bytes;
    for z in 0..d {
        for y in 0..h {
            let row = lay.start + z * lay.image + y * lay.row;
            for x in 0..w {
                out.push(read_elem(src, row + x * lay.group, 4, swap) as u8);
            }
        }
    }
    Ok(out)
}

/// Write a `img.width` x `img.height` (x `img.depth`) DEPTH_STENCIL/UNSIGNED_INT_24_8 image
/// into `dst` per the pack state: `group(i)` gives pixel i's 24-bit depth and stencil index
/// (i counting x fastest). Bytes the pack state skips are left untouched.
pub fn pack(
    img: &ClientImage,
    pack: &PixelStore,
    dst: &mut [u8],
    mut group: impl FnMut(usize) -> (u32, u8),
) -> Result<(), GLenum> {
    pack_some(img, pack, dst, |i| Some(group(i)))
}

/// [`pack`] where `group` may give None for a pixel, whose bytes are then left untouched
/// (glReadPixels outside the framebuffer).
pub fn pack_some(
    img: &ClientImage,
    pack: &PixelStore,
    dst: &mut [u8],
    mut group: impl FnMut(usize) -> Option<(u32, u8)>,
) -> Result<(), GLenum> {
    let lay = layout(img, pack)?;
    if dst.len() < lay.extent {
        return Err(GL_INVALID_OPERATION);
    }
    let (w, h, d) = (img.width.max(0) as usize, img.height.max(0) as usize, img.depth.max(0) as usize);
    let mut i = 0;
    for z in 0..d {
        for y in 0..h {
            let row = lay.start + z * lay.image + y * lay.row;
            for x in 0..w {
                let g = group(i);
                i += 1;
                if let Some((depth, stencil)) = g {
                    let v = (depth.min(DEPTH24_MAX) << 8) | stencil as u32;
                    write_elem(dst, row + x * lay.group, 4, v, pack.swap_bytes);
                }
            }
        }
    }
    Ok(())
}

/// A depth in [0, 1] as a 24-bit value, rounded to nearest.
#[inline]
pub fn to_depth24(v: f64) -> u32 {
    let v = if v > 0.0 { v.min(1.0) } else { 0.0 };
    (v * DEPTH24_MAX as f64).round_ties_even() as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_round_trip_with_the_pack_state() {
        let img =
            ClientImage { dims: 2, width: 3, height: 2, depth: 1, format: GL_DEPTH_STENCIL, ty: GL_UNSIGNED_INT_24_8 };
        let st = PixelStore { row_length: 4, skip_pixels: 1, ..PixelStore::default() };
        let mut buf = vec![0xAAu8; 4 * 4 * 2];
        pack(&img, &st, &mut buf, |i| ((i as u32) * 0x10_0001, 200 + i as u8)).unwrap();
        // Pixel 0 sits one group in; the skipped group is untouched.
        assert_eq!(&buf[0..4], &[0xAA; 4]);
        assert_eq!(u32::from_ne_bytes(buf[4..8].try_into().unwrap()), 200);
        assert_eq!(u32::from_ne_bytes(buf[8..12].try_into().unwrap()), (0x10_0001 << 8) | 201);
        // The second row starts a row length (4 groups) later.
        assert_eq!(u32::from_ne_bytes(buf[20..24].try_into().unwrap()), ((3 * 0x10_0001) << 8) | 203);
        let s = unpack_stencil(&buf, &img, &st).unwrap();
        assert_eq!(s, [200, 201, 202, 203, 204, 205]);
        // The depth comes through the common unpacking as depth data.
        let d = super::super::unpack_image(&buf, &img, &st, crate::texture::format::Base::Depth).unwrap();
        assert_eq!(f32::from_bits(d[1]), (0x10_0001 as f32) / DEPTH24_MAX as f32);
        let depth_only = ClientImage { format: GL_DEPTH_COMPONENT, ty: GL_FLOAT, ..img };
        assert_eq!(unpack_stencil(&[], &depth_only, &st).unwrap(), [0; 6]);
        assert_eq!(to_depth24(1.0), DEPTH24_MAX);
        assert_eq!(to_depth24(0.5), 0x80_0000);
        assert_eq!(to_depth24(-1.0), 0);
    }

    #[test]
    fn format_and_type_rules() {
        use super::super::check_format_type as c;
        assert_eq!(c(GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8), Ok(()));
        assert_eq!(c(GL_DEPTH_STENCIL, GL_UNSIGNED_INT), Err(GL_INVALID_ENUM));
        assert_eq!(c(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8), Err(GL_INVALID_OPERATION));
        assert_eq!(c(GL_RGBA, GL_UNSIGNED_INT_24_8), Err(GL_INVALID_OPERATION));
    }
}
