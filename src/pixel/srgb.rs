//! The sRGB transfer functions (EXT_texture_sRGB eq. 3.21 and its inverse, which
//! EXT_framebuffer_sRGB gives for framebuffer writes) and the 8-bit tables built from them:
//! decoding for sampling, blending and glBlitFramebuffer; encoding for writes into sRGB
//! color buffers.

/// The sRGB decoding of every 8-bit value:
/// c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4, c = k / 255, evaluated in f64 and
/// rounded once to f32, so each entry is the correctly rounded value (within 2^-25 relative).
pub static SRGB_TO_LINEAR: std::sync::LazyLock<[f32; 256]> =
    std::sync::LazyLock::new(|| std::array::from_fn(|k| srgb_to_linear_f64(k as f64 / 255.0) as f32));

/// The sRGB decoding of a component c in [0, 1].
pub fn srgb_to_linear_f64(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB encoding of a linear component l in [0, 1] (the inverse of
/// [`srgb_to_linear_f64`], as EXT_texture_sRGB's issues and EXT_framebuffer_sRGB give it).
pub fn linear_to_srgb_f64(l: f64) -> f64 {
    if l <= 0.0031308 {
        l * 12.92
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    }
}

/// Linear values at which the 8-bit encoding steps up: entry k is the l with
/// 255 * encode(l) = k + 0.5, i.e. decode((k + 0.5) / 255), in f64 (the encoding is
/// increasing, so its inverse at the rounding midpoints is exact up to f64 rounding).
static STEPS: std::sync::LazyLock<[f64; 255]> =
    std::sync::LazyLock::new(|| std::array::from_fn(|k| srgb_to_linear_f64((k as f64 + 0.5) / 255.0)));

/// `round(255 * encode(clamp(l, 0, 1)))`, halves up, with the encoding evaluated exactly
/// (numeric choice: the spec's formula rounded to nearest, which is what the f64 reference
/// gives; Mesa 22.3 llvmpipe's polynomial approximation differs by 1 on 17 of the 256
/// k / 255 inputs, measured). A binary search of the 255 rounding midpoints instead of a
/// pow per channel: eight comparisons. NaN encodes as 0.
#[inline]
pub fn encode_u8(l: f32) -> u8 {
    let l = l as f64;
    let steps = &*STEPS;
    // Number of midpoints <= l, found by halving [lo, lo + len).
    let (mut lo, mut len) = (0usize, 255usize);
    while len > 0 {
        let half = len / 2;
        if steps[lo + half] <= l {
            lo += half + 1;
            len -= half + 1;
        } else {
            len = half;
        }
    }
    lo as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The f64 reference: the formula, clamped, rounded half up.
    fn reference(l: f64) -> u8 {
        (linear_to_srgb_f64(l.clamp(0.0, 1.0)) * 255.0 + 0.5).floor() as u8
    }

    #[test]
    fn encoding_matches_the_formula() {
        for k in 0..=255u32 {
            let l = k as f32 / 255.0;
            assert_eq!(encode_u8(l), reference(l as f64), "k/255 = {k}");
        }
        let mut rng = crate::test_rng::XorShift(0x1234_5678_9abc_def1);
        for _ in 0..200_000 {
            let l = (rng.next() >> 40) as f32 / (1u64 << 24) as f32;
            assert_eq!(encode_u8(l), reference(l as f64), "{l}");
        }
        assert_eq!(encode_u8(-1.0), 0);
        assert_eq!(encode_u8(2.0), 255);
        assert_eq!(encode_u8(f32::NAN), 0);
        // Every stored value decodes and encodes back to itself.
        for k in 0..=255usize {
            assert_eq!(encode_u8(SRGB_TO_LINEAR[k]) as usize, k);
        }
    }
}
