//! OES_compressed_paletted_texture (required by OpenGL ES 1.1): a palette of 16 (PALETTE4) or
//! 256 (PALETTE8) entries in one of five colour formats, then one index per texel (4-bit
//! indices two per byte, the first texel in the high nibble; rows not padded; with
//! `levels` > 1 the levels follow one another, each level's indices starting on a byte).
//! Decoded once at upload into RGBA8, which the texture then stores as its base format
//! (GL_RGB or GL_RGBA), as Mesa decodes them (texcompress_cpal.c) before glTexImage2D.

use crate::gl::*;

/// The palette's bits per index, bytes per entry and whether it has alpha.
pub fn info(format: GLenum) -> Option<(usize, usize, bool)> {
    Some(match format {
        GL_PALETTE4_RGB8_OES => (4, 3, false),
        GL_PALETTE4_RGBA8_OES => (4, 4, true),
        GL_PALETTE4_R5_G6_B5_OES => (4, 2, false),
        GL_PALETTE4_RGBA4_OES => (4, 2, true),
        GL_PALETTE4_RGB5_A1_OES => (4, 2, true),
        GL_PALETTE8_RGB8_OES => (8, 3, false),
        GL_PALETTE8_RGBA8_OES => (8, 4, true),
        GL_PALETTE8_R5_G6_B5_OES => (8, 2, false),
        GL_PALETTE8_RGBA4_OES => (8, 2, true),
        GL_PALETTE8_RGB5_A1_OES => (8, 2, true),
        _ => return None,
    })
}

/// The byte size of the data for `levels` levels of a `w` x `h` image.
pub fn data_size(format: GLenum, w: usize, h: usize, levels: usize) -> Option<usize> {
    let (bits, entry, _) = info(format)?;
    let mut n = (1usize << bits) * entry;
    for l in 0..levels {
        let t = (w >> l).max(1).checked_mul((h >> l).max(1))?;
        n = n.checked_add(if bits == 4 { t.div_ceil(2) } else { t })?;
    }
    Some(n)
}

/// An n-bit field as 8 bits: round(v * 255 / (2^n - 1)), GL's unsigned normalized
/// conversion (2.14.9) stored at 8 bits.
fn expand(v: u16, n: u32) -> u8 {
    let max = (1u32 << n) - 1;
    ((v as u32 * 255 * 2 + max) / (2 * max)) as u8
}

/// Palette entry `i` as RGBA8. The 16-bit formats are host-order shorts with red in the
/// high bits, as GL_UNSIGNED_SHORT_5_6_5 / 4_4_4_4 / 5_5_5_1 (the extension's table).
fn entry(format: GLenum, pal: &[u8], i: usize) -> [u8; 4] {
    let (_, size, _) = info(format).expect("a palette format");
    let e = &pal[i * size..i * size + size];
    let s = || u16::from_ne_bytes([e[0], e[1]]);
    match format {
        GL_PALETTE4_RGB8_OES | GL_PALETTE8_RGB8_OES => [e[0], e[1], e[2], 255],
        GL_PALETTE4_RGBA8_OES | GL_PALETTE8_RGBA8_OES => [e[0], e[1], e[2], e[3]],
        GL_PALETTE4_R5_G6_B5_OES | GL_PALETTE8_R5_G6_B5_OES => {
            let v = s();
            [expand(v >> 11, 5), expand((v >> 5) & 63, 6), expand(v & 31, 5), 255]
        }
        GL_PALETTE4_RGBA4_OES | GL_PALETTE8_RGBA4_OES => {
            let v = s();
            [expand(v >> 12, 4), expand((v >> 8) & 15, 4), expand((v >> 4) & 15, 4), expand(v & 15, 4)]
        }
        _ => {
            let v = s();
            [expand(v >> 11, 5), expand((v >> 6) & 31, 5), expand((v >> 1) & 31, 5), expand(v & 1, 1)]
        }
    }
}

/// The `levels` images (each RGBA8, rows bottom first as uploaded) of `data`, which must
/// be `data_size` bytes.
pub fn decode(format: GLenum, w: usize, h: usize, levels: usize, data: &[u8]) -> Vec<Vec<u8>> {
    let (bits, size, _) = info(format).expect("a palette format");
    let pal_len = (1usize << bits) * size;
    let (pal, mut idx) = data.split_at(pal_len);
    let mut out = Vec::with_capacity(levels);
    for l in 0..levels {
        let t = (w >> l).max(1) * (h >> l).max(1);
        let mut img = Vec::with_capacity(t * 4);
        for k in 0..t {
            let i = if bits == 4 {
                let b = idx[k / 2];
                (if k % 2 == 0 { b >> 4 } else { b & 15 }) as usize
            } else {
                idx[k] as usize
            };
            img.extend_from_slice(&entry(format, pal, i));
        }
        idx = &idx[if bits == 4 { t.div_ceil(2) } else { t }..];
        out.push(img);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn palette4_nibbles_high_first_and_565_expansion() {
        // 16 entries of 565: entry 1 = pure red (31 << 11), entry 2 = green 32/63.
        let mut data = vec![0u8; 32];
        data[2..4].copy_from_slice(&(31u16 << 11).to_ne_bytes());
        data[4..6].copy_from_slice(&(32u16 << 5).to_ne_bytes());
        // 3 x 1 texels: indices 1, 2, 0 -> bytes 0x12, 0x00.
        data.extend_from_slice(&[0x12, 0x00]);
        assert_eq!(data_size(GL_PALETTE4_R5_G6_B5_OES, 3, 1, 1), Some(data.len()));
        let img = &decode(GL_PALETTE4_R5_G6_B5_OES, 3, 1, 1, &data)[0];
        // 32 / 63 * 255 = 129.52 -> 130.
        assert_eq!(img, &[255, 0, 0, 255, 0, 130, 0, 255, 0, 0, 0, 255]);
    }

    #[test]
    fn palette8_levels_follow_each_other() {
        let mut data = vec![0u8; 256 * 4];
        data[4..8].copy_from_slice(&[10, 20, 30, 40]);
        data[8..12].copy_from_slice(&[50, 60, 70, 80]);
        // 2 x 2 level 0 of entry 1, 1 x 1 level 1 of entry 2.
        data.extend_from_slice(&[1, 1, 1, 1, 2]);
        assert_eq!(data_size(GL_PALETTE8_RGBA8_OES, 2, 2, 2), Some(data.len()));
        let imgs = decode(GL_PALETTE8_RGBA8_OES, 2, 2, 2, &data);
        assert_eq!(imgs[0], [10, 20, 30, 40].repeat(4));
        assert_eq!(imgs[1], vec![50, 60, 70, 80]);
    }

    #[test]
    fn expansion_is_rounded_unorm() {
        for n in [1, 4, 5, 6] {
            let max = (1u16 << n) - 1;
            for v in 0..=max {
                assert_eq!(expand(v, n) as f64, (v as f64 * 255.0 / max as f64).round(), "{v}/{max}");
            }
        }
    }
}
