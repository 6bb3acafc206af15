//! glReadPixels (4.3.2) for color and depth, with the pack state's alignment, row length and
//! skips. Reads outside the framebuffer leave the destination untouched (as Mesa does).

use super::{ColorData, ColorKind, DepthData, Framebuffer};
use crate::context::PixelStore;
use crate::gl::*;

/// Components a color format delivers, as indices into RGBA; LUMINANCE sums R+G+B (4.3.2).
fn components(format: GLenum) -> Option<&'static [usize]> {
    Some(match format {
        GL_RGBA => &[0, 1, 2, 3],
        GL_RGB => &[0, 1, 2],
        GL_BGRA => &[2, 1, 0, 3],
        GL_BGR => &[2, 1, 0],
        GL_RED => &[0],
        GL_GREEN => &[1],
        GL_BLUE => &[2],
        GL_ALPHA => &[3],
        GL_LUMINANCE => &[4],
        GL_LUMINANCE_ALPHA => &[4, 3],
        _ => return None,
    })
}

/// Bytes of one component of `ty`, None for types this reader does not handle.
pub fn type_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

/// Errors glReadPixels reports before reading.
pub fn check(fb: &Framebuffer, format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    let fmt_ok = components(format).is_some() || format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX;
    if !fmt_ok {
        return Err(GL_INVALID_ENUM);
    }
    if type_size(ty).is_none() {
        return Err(GL_INVALID_ENUM);
    }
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
    transfer: Option<&crate::context::pixels::Transfer>,
    pixels: *mut u8,
) {
    if pixels.is_null() || width <= 0 || height <= 0 {
        return;
    }
    let ncomp = match format {
        GL_DEPTH_COMPONENT | GL_STENCIL_INDEX => 1,
        f => components(f).map_or(1, |c| c.len()),
    };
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
                _ => {
                    let comps = components(format).expect("checked");
                    match &fb.color {
                        ColorData::U8(px) if ty == GL_UNSIGNED_BYTE && !comps.contains(&4) && transfer.is_none() => {
                            let b = px[idx].to_le_bytes();
                            for (k, &c) in comps.iter().enumerate() {
                                // SAFETY: see above.
                                unsafe { *dst.add(k) = b[c] };
                            }
                        }
                        _ => {
                            let p = match &fb.color {
                                // 5/6/5 values are stored as their 8-bit expansions; read the
                                // stored 5- and 6-bit values exactly (v/31, v/63).
                                ColorData::U8(px) if fb.kind == ColorKind::Rgb565 => {
                                    let b = px[idx].to_le_bytes();
                                    [
                                        (b[0] >> 3) as f32 / 31.0,
                                        (b[1] >> 2) as f32 / 63.0,
                                        (b[2] >> 3) as f32 / 31.0,
                                        1.0,
                                    ]
                                }
                                ColorData::U8(px) => px[idx].to_le_bytes().map(|v| v as f32 / 255.0),
                                ColorData::F32(px) => px[idx],
                            };
                            let p = transfer.map_or(p, |t| t.color(p).map(|c| c.max(0.0).min(1.0)));
                            for (k, &c) in comps.iter().enumerate() {
                                let v = if c == 4 { (p[0] + p[1] + p[2]).min(1.0) } else { p[c] };
                                // SAFETY: see above.
                                put(unsafe { dst.add(k * size) }, ty, v, pack.swap_bytes);
                            }
                        }
                    }
                }
            }
        }
    }
}
