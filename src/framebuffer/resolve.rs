//! Multisample resolve: the single-sample value of a pixel of a multisample framebuffer,
//! which every read of one sees (glReadPixels, glCopyPixels and glCopyTexImage of a window
//! with sample buffers, GL 1.3's 4.3.2; showing it; glBlitFramebuffer's resolve).
//!
//! A color is the mean of its samples rounded to nearest, halves up, as llvmpipe's resolve
//! (measured: one of four samples at 255 gives 64, two 128, three 191), so images compare
//! byte for byte with Mesa's. Depth and stencil are sample 0's (the spec lets the
//! implementation pick; sample 0 is the first plane of the storage, so depth and stencil
//! reads need no resolve at all).

use super::{pack_rgba8, ColorData, Framebuffer, PixelBuf};

/// The resolved RGBA8 word of pixel `i` of `planes` (`ns` planes of `n` pixels each).
#[inline]
pub fn resolve_u8(planes: &[u32], i: usize, n: usize, ns: usize) -> u32 {
    if ns == 1 {
        return planes[i];
    }
    let mut sum = [0u32; 4];
    for k in 0..ns {
        let b = planes[i + k * n].to_le_bytes();
        for c in 0..4 {
            sum[c] += b[c] as u32;
        }
    }
    let avg = sum.map(|v| ((2 * v + ns as u32) / (2 * ns as u32)) as u8);
    pack_rgba8(avg[0], avg[1], avg[2], avg[3])
}

/// The resolved float color of pixel `i` of `planes` (the plain mean).
#[inline]
pub fn resolve_f32(planes: &[[f32; 4]], i: usize, n: usize, ns: usize) -> [f32; 4] {
    if ns == 1 {
        return planes[i];
    }
    let mut sum = [0f32; 4];
    for k in 0..ns {
        for c in 0..4 {
            sum[c] += planes[i + k * n][c];
        }
    }
    sum.map(|v| v / ns as f32)
}

/// The resolved color of pixel `i` of the front (or only) color buffer, as stored.
#[cfg(test)]
#[inline]
pub fn resolve_pixel_u8(fb: &Framebuffer, i: usize) -> Option<u32> {
    let n = fb.width.max(0) as usize * fb.height.max(0) as usize;
    match &fb.color {
        ColorData::U8(p) => Some(resolve_u8(p, i, n, fb.samples.max(1) as usize)),
        ColorData::F32(_) => None,
    }
}

/// A single-sample copy of multisample `fb` for reading: its front color buffer resolved,
/// depth and stencil those of sample 0, no back or accumulation buffer. None if memory is
/// short.
pub fn resolved(fb: &Framebuffer) -> Option<Framebuffer> {
    resolved_copy(fb, true)
}

/// As [`resolved`], the color buffer alone (for showing it).
pub fn resolved_color(fb: &Framebuffer) -> Option<Framebuffer> {
    resolved_copy(fb, false)
}

fn resolved_copy(fb: &Framebuffer, depth_stencil: bool) -> Option<Framebuffer> {
    let n = fb.width.max(0) as usize * fb.height.max(0) as usize;
    let ns = fb.samples.max(1) as usize;
    let color = match &fb.color {
        ColorData::U8(p) => {
            let mut out = PixelBuf::try_new(n, 0u32)?;
            for (i, o) in out.iter_mut().enumerate() {
                *o = resolve_u8(p, i, n, ns);
            }
            ColorData::U8(out)
        }
        ColorData::F32(p) => {
            let mut out = PixelBuf::try_new(n, [0f32; 4])?;
            for (i, o) in out.iter_mut().enumerate() {
                *o = resolve_f32(p, i, n, ns);
            }
            ColorData::F32(out)
        }
    };
    let depth = match &fb.depth {
        Some(d) if depth_stencil => {
            let mut out = super::DepthData::new(d.bits(), n)?;
            for i in 0..n {
                out.set(i, d.get(i));
            }
            Some(out)
        }
        _ => None,
    };
    let stencil = match &fb.stencil {
        Some(s) if depth_stencil => {
            let mut out = PixelBuf::try_new(n, 0u8)?;
            out.copy_from_slice(&s[..n]);
            Some(out)
        }
        _ => None,
    };
    let mut r = Framebuffer::from_parts(fb.width, fb.height, fb.kind, color, depth, stencil)?;
    r.srgb = fb.srgb;
    Some(r)
}

/// Make every sample of the front color buffer's pixels equal to sample 0's (after sample 0
/// alone was written by a copy into the buffer: the window system's image after a swap).
pub fn replicate_front(fb: &mut Framebuffer) {
    let n = fb.width.max(0) as usize * fb.height.max(0) as usize;
    let ns = fb.samples.max(1) as usize;
    match &mut fb.color {
        ColorData::U8(p) => {
            for k in 1..ns {
                p.copy_within(0..n, k * n);
            }
        }
        ColorData::F32(p) => {
            for k in 1..ns {
                p.copy_within(0..n, k * n);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::ColorKind;

    #[test]
    fn the_mean_rounds_halves_up_as_llvmpipe() {
        // One, two, three of four samples at 255: 64, 128, 191 (measured on llvmpipe).
        for (on, want) in [(0, 0u8), (1, 64), (2, 128), (3, 191), (4, 255)] {
            let planes: Vec<u32> = (0..4).map(|k| if k < on { pack_rgba8(255, 0, 0, 255) } else { 0 }).collect();
            let r = resolve_u8(&planes, 0, 1, 4).to_le_bytes();
            assert_eq!(r[0], want, "{on} of 4 samples");
        }
    }

    #[test]
    fn a_resolved_copy_is_single_sample_with_sample_zero_depth() {
        let (w, h) = (3, 2);
        let n = (w * h) as usize;
        let color = ColorData::U8(PixelBuf::try_new(n * 4, 0u32).unwrap());
        let depth = crate::framebuffer::DepthData::new(24, n * 4).unwrap();
        let fb = Framebuffer::from_parts(w, h, ColorKind::Rgba8, color, Some(depth), None).unwrap();
        let mut fb = fb.with_samples(4).unwrap();
        if let ColorData::U8(p) = &mut fb.color {
            p[n + 1] = pack_rgba8(200, 100, 0, 40); // sample 1 of pixel 1
        }
        if let Some(d) = fb.depth.as_mut() {
            d.set(2, 77);
            d.set(2 + n, 99);
        }
        let r = resolved(&fb).unwrap();
        assert_eq!(r.samples, 1);
        assert_eq!(r.color.len(), n);
        // 200/4 = 50, 100/4 = 25, 40/4 = 10.
        assert_eq!(resolve_pixel_u8(&r, 1), Some(pack_rgba8(50, 25, 0, 10)));
        assert_eq!(r.depth.as_ref().unwrap().get(2), 77);
        replicate_front(&mut fb);
        assert_eq!(resolve_pixel_u8(&fb, 1), Some(0));
    }
}
