//! glReadPixels (4.3.2) for color, depth and stencil, with the pack state's alignment, row
//! length and skips. Color groups are packed by the glGetTexImage packer
//! ([`crate::texture::upload::Packer`]), so every format and type glDrawPixels and glTexImage
//! take, the GL 1.2 packed types included, reads back. Reads outside the framebuffer leave the
//! destination untouched (as Mesa does).

use super::{ColorData, ColorKind, DepthData, Framebuffer};
use crate::gl::*;
use crate::pixel::PixelStore;
use crate::texture::upload::{check_format_type, ClientImage, Group, Luminance, Packer};

/// Components a color format delivers, as indices into RGBA; LUMINANCE sums R+G+B (4.3.2).
fn components(format: GLenum) -> Option<&'static [usize]> {
    Some(match format {
        GL_RGBA => &[0, 1, 2, 3],
        GL_RGB => &[0, 1, 2],
        GL_BGRA => &[2, 1, 0, 3],
        GL_BGR => &[2, 1, 0],
        // EXT_abgr.
        GL_ABGR_EXT => &[3, 2, 1, 0],
        GL_RED => &[0],
        GL_GREEN => &[1],
        GL_BLUE => &[2],
        GL_ALPHA => &[3],
        GL_LUMINANCE => &[4],
        GL_LUMINANCE_ALPHA => &[4, 3],
        _ => return None,
    })
}

/// Bytes of one component of `ty` for depth and stencil reads, None for other types.
pub fn type_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

/// Errors glReadPixels reports before reading: GL_INVALID_ENUM for a format or type that is
/// not GL 1.2's (GL_BITMAP included), GL_INVALID_OPERATION for a packed type whose component
/// count the format does not have (3.6.4; depth and stencil have one) and for depth or stencil
/// without that buffer.
pub fn check(fb: &Framebuffer, format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    // A valid format the framebuffer cannot give: color indices of an RGBA buffer (4.3.2).
    if format == GL_COLOR_INDEX {
        check_format_type(format, ty)?;
        return Err(GL_INVALID_OPERATION);
    }
    if components(format).is_none() && format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX {
        return Err(GL_INVALID_ENUM);
    }
    // STENCIL_INDEX is not a glTexImage format: judge its type as DEPTH_COMPONENT's.
    check_format_type(if format == GL_STENCIL_INDEX { GL_DEPTH_COMPONENT } else { format }, ty)?;
    if format == GL_DEPTH_COMPONENT && fb.depth.is_none() {
        return Err(GL_INVALID_OPERATION);
    }
    if format == GL_STENCIL_INDEX && fb.stencil.is_none() {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(())
}

/// Store one component in [0,1] (or an index for stencil) as `ty` (table 4.7 conversions).
#[inline]
fn put(dst: *mut u8, ty: GLenum, v: f32, swap: bool) {
    let c = v.clamp(0.0, 1.0);
    // SAFETY: the caller computed `dst` inside the destination extent the GL pack state
    // describes for this read, which the application guarantees is writable.
    unsafe {
        match ty {
            GL_UNSIGNED_BYTE => *dst = super::float_to_unorm(c, 255.0) as u8,
            GL_BYTE => *dst = ((c * 255.0).round() as i32 - 1).div_euclid(2).max(-128) as i8 as u8,
            GL_UNSIGNED_SHORT => {
                // In f64: a float buffer's value must round from its exact product.
                let x = (c as f64 * 65535.0).round_ties_even() as u16;
                std::ptr::write_unaligned(dst as *mut u16, if swap { x.swap_bytes() } else { x })
            }
            GL_SHORT => {
                let x = (((c * 65535.0).round() as i32 - 1).div_euclid(2)) as i16;
                std::ptr::write_unaligned(dst as *mut i16, if swap { x.swap_bytes() } else { x })
            }
            GL_UNSIGNED_INT => {
                let x = (c as f64 * 4294967295.0 + 0.5) as u32;
                std::ptr::write_unaligned(dst as *mut u32, if swap { x.swap_bytes() } else { x })
            }
            GL_INT => {
                let x = (((c as f64 * 4294967295.0).round() as i64 - 1).div_euclid(2)) as i32;
                std::ptr::write_unaligned(dst as *mut i32, if swap { x.swap_bytes() } else { x })
            }
            _ => {
                let x = v.to_bits();
                std::ptr::write_unaligned(dst as *mut u32, if swap { x.swap_bytes() } else { x })
            }
        }
    }
}

/// Read the rectangle into `pixels`. The checks in [`check`] have passed. With `transfer`
/// (pixel-transfer state that is not the identity), groups go through it before packing
/// (4.3.2): colors scale, bias and maps, depth scale and bias, stencil shift, offset and map.
///
/// # Safety
/// `pixels` must be writable for the extent that the pack state describes for a
/// `width` x `height` rectangle of `format`/`ty` (or be null).
#[allow(clippy::too_many_arguments)]
pub unsafe fn read(
    fb: &Framebuffer,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    format: GLenum,
    ty: GLenum,
    pack: &PixelStore,
    transfer: Option<&crate::pixel::transfer::Transfer>,
    pixels: *mut u8,
) {
    if pixels.is_null() || width <= 0 || height <= 0 {
        return;
    }
    if format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX {
        // SAFETY: forwarded caller contract.
        return unsafe { read_color(fb, x, y, width, height, format, ty, pack, transfer, pixels) };
    }
    let ncomp = 1;
    let size = type_size(ty).unwrap_or(1);
    let row_px = if pack.row_length > 0 { pack.row_length } else { width } as usize;
    let a = pack.alignment.max(1) as usize;
    let row_bytes = row_px * ncomp * size;
    let stride = if size >= a { row_bytes } else { row_bytes.div_ceil(a) * a };
    let pix_bytes = ncomp * size;
    let w = fb.width as usize;
    for j in 0..height {
        let sy = y as i64 + j as i64;
        if sy < 0 || sy >= fb.height as i64 {
            continue;
        }
        let row_off = (pack.skip_rows as usize + j as usize) * stride + pack.skip_pixels as usize * pix_bytes;
        for i in 0..width {
            let sx = x as i64 + i as i64;
            if sx < 0 || sx >= fb.width as i64 {
                continue;
            }
            let idx = sy as usize * w + sx as usize;
            // SAFETY: offset inside the destination extent described by the pack state.
            let dst = unsafe { pixels.add(row_off + i as usize * pix_bytes) };
            match format {
                GL_DEPTH_COMPONENT => {
                    let d = fb.depth.as_ref().expect("checked");
                    let max = d.max_value() as f64;
                    let v = match d {
                        DepthData::D16(b) => b[idx] as u32,
                        DepthData::D24(b) | DepthData::D32(b) => b[idx],
                    };
                    if let Some(t) = transfer {
                        let z = t.depth((v as f64 / max) as f32).max(0.0).min(1.0);
                        put(dst, ty, z, pack.swap_bytes);
                    } else if ty == GL_UNSIGNED_INT {
                        // Exact expansion to 32 bits: v * (2^32-1) / (2^bits-1) by bit replication.
                        let x = match d.bits() {
                            16 => (v << 16) | v,
                            24 => (v << 8) | (v >> 16),
                            _ => v,
                        };
                        // SAFETY: see above.
                        unsafe {
                            std::ptr::write_unaligned(dst as *mut u32, if pack.swap_bytes { x.swap_bytes() } else { x })
                        };
                    } else {
                        put(dst, ty, (v as f64 / max) as f32, pack.swap_bytes);
                    }
                }
                GL_STENCIL_INDEX => {
                    let s0 = fb.stencil.as_ref().expect("checked")[idx];
                    let s = transfer.map_or(s0 as i64, |t| t.stencil(s0 as i64));
                    // SAFETY: see above.
                    unsafe {
                        match size {
                            1 => *dst = s as u8,
                            2 => std::ptr::write_unaligned(dst as *mut u16, s as u16),
                            _ if ty == GL_FLOAT => std::ptr::write_unaligned(dst as *mut f32, s as f32),
                            _ => std::ptr::write_unaligned(dst as *mut u32, s as u32),
                        }
                    }
                }
                _ => unreachable!("color formats are read by read_color"),
            }
        }
    }
}

/// [`read`] for the color formats.
///
/// # Safety
/// As [`read`].
#[allow(clippy::too_many_arguments)]
unsafe fn read_color(
    fb: &Framebuffer,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    format: GLenum,
    ty: GLenum,
    pack: &PixelStore,
    transfer: Option<&crate::pixel::transfer::Transfer>,
    pixels: *mut u8,
) {
    let img = ClientImage { dims: 2, width, height, depth: 1, format, ty };
    let Ok(packer) = Packer::new(&img, pack, Luminance::Sum) else { return };
    // SAFETY: the pack state describes `extent` bytes at `pixels` for this read, which the
    // application provides (glReadPixels contract).
    let dst = unsafe { std::slice::from_raw_parts_mut(pixels, packer.extent()) };
    let comps = components(format).expect("checked");
    // Bytes straight from an 8-bit buffer: the common case, bit-identical to packing k/255.
    let direct = matches!(fb.color, ColorData::U8(_))
        && fb.kind != ColorKind::Rgb565
        && ty == GL_UNSIGNED_BYTE
        && !comps.contains(&4)
        && transfer.is_none();
    let w = fb.width as usize;
    for j in 0..height {
        let sy = y as i64 + j as i64;
        if sy < 0 || sy >= fb.height as i64 {
            continue;
        }
        for i in 0..width {
            let sx = x as i64 + i as i64;
            if sx < 0 || sx >= fb.width as i64 {
                continue;
            }
            let idx = sy as usize * w + sx as usize;
            let off = packer.offset(i as usize, j as usize, 0);
            if direct {
                let ColorData::U8(px) = &fb.color else { unreachable!() };
                let b = px[idx].to_le_bytes();
                for (k, &c) in comps.iter().enumerate() {
                    dst[off + k] = b[c];
                }
                continue;
            }
            // The stored value as exact fractions: 8-bit q/255; 5/6/5 buffers hold exact 8-bit
            // expansions of their 5- and 6-bit values, read back as v/31, v/63.
            let mut g: Group = match &fb.color {
                ColorData::U8(px) if fb.kind == ColorKind::Rgb565 => {
                    let b = px[idx].to_le_bytes();
                    [((b[0] >> 3) as f64, 31.0), ((b[1] >> 2) as f64, 63.0), ((b[2] >> 3) as f64, 31.0), (1.0, 1.0)]
                }
                ColorData::U8(px) => px[idx].to_le_bytes().map(|v| (v as f64, 255.0)),
                ColorData::F32(px) => px[idx].map(|v| (v.max(0.0).min(1.0) as f64, 1.0)),
            };
            if let Some(t) = transfer {
                let p = g.map(|(n, d)| (n / d) as f32);
                g = t.color(p).map(|c| (c.max(0.0).min(1.0) as f64, 1.0));
            }
            packer.put(dst, off, &g);
        }
    }
}

/// The rectangle's colors (rows bottom-up) through `transfer`'s scale, bias and maps,
/// unclamped, for the imaging stages that follow (pixels outside the framebuffer are 0).
pub fn read_rgba(
    fb: &Framebuffer,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    transfer: &crate::pixel::transfer::Transfer,
) -> Result<Vec<[f32; 4]>, GLenum> {
    let (w, h) = (width.max(0) as usize, height.max(0) as usize);
    let mut out = Vec::new();
    out.try_reserve_exact(w * h).map_err(|_| GL_OUT_OF_MEMORY)?;
    for j in 0..h {
        for i in 0..w {
            let (sx, sy) = (x as i64 + i as i64, y as i64 + j as i64);
            if sx < 0 || sy < 0 || sx >= fb.width as i64 || sy >= fb.height as i64 {
                out.push([0.0; 4]);
                continue;
            }
            let idx = sy as usize * fb.width as usize + sx as usize;
            let g: [f32; 4] = match &fb.color {
                ColorData::U8(px) => super::unpack(fb.kind, px[idx]),
                ColorData::F32(px) => px[idx].map(|v| v.max(0.0).min(1.0)),
            };
            out.push(transfer.color(g));
        }
    }
    Ok(out)
}

/// Pack a `width` x `height` image of colors (clamped to [0, 1] here) as glReadPixels does.
///
/// # Safety
/// `pixels` must be writable for the extent the pack state describes for the image (or null).
pub unsafe fn pack_rgba(
    px: &[[f32; 4]],
    width: usize,
    height: usize,
    format: GLenum,
    ty: GLenum,
    pack: &PixelStore,
    pixels: *mut u8,
) {
    if pixels.is_null() || width == 0 || height == 0 {
        return;
    }
    let img = ClientImage { dims: 2, width: width as i32, height: height as i32, depth: 1, format, ty };
    let Ok(packer) = Packer::new(&img, pack, Luminance::Sum) else { return };
    // SAFETY: the caller's contract: `extent` bytes at `pixels`.
    let dst = unsafe { std::slice::from_raw_parts_mut(pixels, packer.extent()) };
    for j in 0..height {
        for i in 0..width {
            let g: Group = px[j * width + i].map(|c| (c.max(0.0).min(1.0) as f64, 1.0));
            packer.put(dst, packer.offset(i, j, 0), &g);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2x1 RGBA8 buffer holding (255, 128, 0, 64) and (1, 2, 3, 4).
    fn fb() -> Framebuffer {
        let mut fb = Framebuffer::new(2, 1, ColorKind::Rgba8, 24, true, false).unwrap();
        let ColorData::U8(px) = &mut fb.color else { unreachable!() };
        px[0] = u32::from_le_bytes([255, 128, 0, 64]);
        px[1] = u32::from_le_bytes([1, 2, 3, 4]);
        fb
    }

    fn read_bytes(fb: &Framebuffer, w: i32, format: GLenum, ty: GLenum, n: usize) -> Vec<u8> {
        assert_eq!(check(fb, format, ty), Ok(()), "format {format:#x} type {ty:#x}");
        let mut out = vec![0xee; n];
        let pack = PixelStore { alignment: 1, ..PixelStore::default() };
        // SAFETY: `out` holds the n bytes a tightly packed w x 1 read of this type writes.
        unsafe { read(fb, 0, 0, w, 1, format, ty, &pack, None, out.as_mut_ptr()) };
        out
    }

    fn u16s(b: &[u8]) -> Vec<u16> {
        b.chunks_exact(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect()
    }

    fn u32s(b: &[u8]) -> Vec<u32> {
        b.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
    }

    /// Every GL 1.2 packed type reads back, each field round(v * (2^bits - 1) / 255) (4.3.2),
    /// hand-computed for (255, 128, 0, 64): 3 bits 7 4 0, 2 bits 3 2 0 1, 4 bits 15 8 0 4,
    /// 5 bits 31 16 0 8, 6 bits 32, 1 bit 1 1 0 0, 10 bits 1023 514 0 257.
    #[test]
    fn packed_types() {
        let fb = fb();
        let one = |format, ty, n| read_bytes(&fb, 1, format, ty, n);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1), [7 << 5 | 4 << 2]);
        assert_eq!(one(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 1), [4 << 3 | 7]);
        assert_eq!(u16s(&one(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2)), [31 << 11 | 32 << 5]);
        assert_eq!(u16s(&one(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 2)), [32 << 5 | 31]);
        assert_eq!(u16s(&one(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2)), [15 << 12 | 8 << 8 | 4]);
        assert_eq!(u16s(&one(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, 2)), [8 << 8 | 15 << 4 | 4]);
        assert_eq!(u16s(&one(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2)), [4 << 12 | 8 << 4 | 15]);
        assert_eq!(u16s(&one(GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2)), [31 << 11 | 16 << 6]);
        assert_eq!(u16s(&one(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2)), [16 << 5 | 31]);
        assert_eq!(u32s(&one(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4)), [255 << 24 | 128 << 16 | 64]);
        assert_eq!(u32s(&one(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, 4)), [64 << 24 | 128 << 8 | 255]);
        assert_eq!(u32s(&one(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 4)), [1023 << 22 | 514 << 12 | 1]);
        assert_eq!(u32s(&one(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4)), [1 << 30 | 514 << 10 | 1023]);
        // BGRA + 8_8_8_8_REV is the byte order B, G, R, A on a little-endian machine.
        let bgra = read_bytes(&fb, 2, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 8);
        assert_eq!(u32s(&bgra), [u32::from_le_bytes([0, 128, 255, 64]), u32::from_le_bytes([3, 2, 1, 4])]);
    }

    /// 3.6.4's component-count rule, as glDrawPixels and glTexImage apply it.
    #[test]
    fn packed_type_errors() {
        let fb = fb();
        let three =
            [GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV];
        let four = [
            GL_UNSIGNED_SHORT_4_4_4_4,
            GL_UNSIGNED_SHORT_4_4_4_4_REV,
            GL_UNSIGNED_SHORT_5_5_5_1,
            GL_UNSIGNED_SHORT_1_5_5_5_REV,
            GL_UNSIGNED_INT_8_8_8_8,
            GL_UNSIGNED_INT_8_8_8_8_REV,
            GL_UNSIGNED_INT_10_10_10_2,
            GL_UNSIGNED_INT_2_10_10_10_REV,
        ];
        let formats = [
            GL_RED,
            GL_GREEN,
            GL_BLUE,
            GL_ALPHA,
            GL_RGB,
            GL_BGR,
            GL_RGBA,
            GL_BGRA,
            GL_LUMINANCE,
            GL_LUMINANCE_ALPHA,
            GL_DEPTH_COMPONENT,
            GL_STENCIL_INDEX,
        ];
        for f in formats {
            for t in three {
                let want = if f == GL_RGB { Ok(()) } else { Err(GL_INVALID_OPERATION) };
                assert_eq!(check(&fb, f, t), want, "format {f:#x} type {t:#x}");
            }
            for t in four {
                let want = if f == GL_RGBA || f == GL_BGRA { Ok(()) } else { Err(GL_INVALID_OPERATION) };
                assert_eq!(check(&fb, f, t), want, "format {f:#x} type {t:#x}");
            }
            assert_eq!(check(&fb, f, GL_BITMAP), Err(GL_INVALID_ENUM));
            assert_eq!(check(&fb, f, 0x1234), Err(GL_INVALID_ENUM));
        }
        assert_eq!(check(&fb, 0x1234, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
    }

    /// LUMINANCE is R + G + B clamped (4.3.2); signed types round ties upwards as Mesa does.
    #[test]
    fn luminance_and_signed() {
        let fb = fb();
        assert_eq!(read_bytes(&fb, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, 2), [255, 6]);
        assert_eq!(u16s(&read_bytes(&fb, 2, GL_LUMINANCE, GL_UNSIGNED_SHORT, 4)), [65535, 6 * 257]);
        // (1 - 1) / 2 = 0, (2 - 1) / 2 = 0.5 -> 1, (3 - 1) / 2 = 1, (4 - 1) / 2 = 1.5 -> 2.
        let b = read_bytes(&fb, 2, GL_RGBA, GL_BYTE, 8);
        assert_eq!(b[4..], [0, 1, 1, 2]);
    }
}
