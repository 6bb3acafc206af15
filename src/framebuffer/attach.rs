//! A framebuffer object's texture images as framebuffer storage, and back.
//!
//! The framebuffer of a framebuffer object (`context::fbo`) draws into storage of the
//! framebuffer's own layout (rows of the framebuffer's width, depth as integers): a
//! renderbuffer of the framebuffer's size is used in place, a texture image (one face or
//! 3D slice of one level) is copied in when the framebuffer is made and copied back into the
//! texture when drawing into it ends. Texture texels are stored as `texture::format` says:
//! colors as the same RGBA8 words the framebuffer's 8-bit color buffers hold, depth as f32
//! in [0, 1], which becomes a 16-, 24- or 32-bit integer here (rounded to nearest) and goes
//! back as that integer over 2^bits - 1.

use super::{DepthData, PixelBuf};

/// Copy the `w` x `h` rectangle at the origin of an image with rows of `src_w` values into one
/// with rows of `dst_w`, converting each value.
pub fn copy_rows<S: Copy, D>(
    src: &[S],
    src_w: usize,
    dst: &mut [D],
    dst_w: usize,
    (w, h): (usize, usize),
    f: impl Fn(S) -> D,
) {
    for y in 0..h {
        let (s, d) = (&src[y * src_w..y * src_w + w], &mut dst[y * dst_w..y * dst_w + w]);
        for (o, &v) in d.iter_mut().zip(s) {
            *o = f(v);
        }
    }
}

/// A depth texel (f32 in [0, 1]) as a value of a depth buffer whose largest value is `max`.
#[inline]
pub fn texel_to_depth(t: u32, max: u32) -> u32 {
    let v = f32::from_bits(t);
    let v = if v > 0.0 { v.min(1.0) } else { 0.0 };
    (v as f64 * max as f64).round() as u32
}

/// A depth buffer value as a depth texel.
#[inline]
pub fn depth_to_texel(d: u32, max: u32) -> u32 {
    ((d as f64 / max as f64) as f32).to_bits()
}

/// `w` x `h` colors from the texels of an image with rows of `tw` texels (None if memory is
/// short).
pub fn color_in(texels: &[u32], tw: usize, (w, h): (usize, usize)) -> Option<PixelBuf<u32>> {
    let mut buf = PixelBuf::try_new(w * h, 0u32)?;
    copy_rows(texels, tw, &mut buf, w, (w, h), |t| t);
    Some(buf)
}

/// `w` x `h` depth values of `bits` bits from the depth texels of an image with rows of `tw`.
pub fn depth_in(texels: &[u32], tw: usize, (w, h): (usize, usize), bits: u32) -> Option<DepthData> {
    let mut d = DepthData::new(bits, w * h)?;
    let max = d.max_value();
    for y in 0..h {
        for x in 0..w {
            d.set(y * w + x, texel_to_depth(texels[y * tw + x], max));
        }
    }
    Some(d)
}

/// The depth values of a `w` x `h` buffer back into depth texels (rows of `tw`).
pub fn depth_out(d: &DepthData, (w, h): (usize, usize), texels: &mut [u32], tw: usize) {
    let max = d.max_value();
    for y in 0..h {
        for x in 0..w {
            texels[y * tw + x] = depth_to_texel(d.get(y * w + x), max);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_texels_round_trip_through_each_buffer_size() {
        for bits in [16u32, 24, 32] {
            let max = ((1u64 << bits) - 1) as u32;
            // Values of the buffer survive the trip into a texel and back.
            for k in [0u32, 1, 2, max / 3, max / 2, max - 1, max] {
                let t = depth_to_texel(k, max);
                let back = texel_to_depth(t, max);
                if bits < 32 {
                    assert_eq!(back, k, "{bits} bits, {k}");
                } else {
                    // f32 keeps 24 bits: within the spacing of f32 near the value.
                    assert!((back as i64 - k as i64).abs() <= 256, "{bits} bits, {k} -> {back}");
                }
            }
        }
        assert_eq!(texel_to_depth(0.5f32.to_bits(), 0xFFFF), 32768);
        assert_eq!(texel_to_depth((-1.0f32).to_bits(), 0xFFFF), 0);
        assert_eq!(texel_to_depth(f32::NAN.to_bits(), 0xFFFF), 0);
        assert_eq!(texel_to_depth(2.0f32.to_bits(), 0xFF_FFFF), 0xFF_FFFF);
    }

    #[test]
    fn rows_copy_the_origin_rectangle() {
        // A 4 x 3 image into a 2 x 2 buffer and back into a 3 x 2 one.
        let src: Vec<u32> = (0..12).collect();
        let b = color_in(&src, 4, (2, 2)).unwrap();
        assert_eq!(&b[..], &[0, 1, 4, 5]);
        let mut out = vec![99u32; 6];
        copy_rows(&b, 2, &mut out, 3, (2, 2), |v| v + 100);
        assert_eq!(out, [100, 101, 99, 104, 105, 99]);
        let d = depth_in(&[0.0f32, 1.0, 0.25, 0.5].map(f32::to_bits), 2, (2, 2), 16).unwrap();
        assert_eq!((0..4).map(|i| d.get(i)).collect::<Vec<_>>(), [0, 65535, 16384, 32768]);
        let mut t = vec![0u32; 4];
        depth_out(&d, (2, 2), &mut t, 2);
        assert_eq!(f32::from_bits(t[1]), 1.0);
        assert_eq!(f32::from_bits(t[3]), (32768.0f64 / 65535.0) as f32);
    }
}
