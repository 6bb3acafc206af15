//! Client-memory footprints of pixel rectangles under the pixel-store state (GL 1.5 spec
//! 3.6.4 "Unpacking" and 4.3.2 "Final Conversion"/packing): how many bytes a GL may read or
//! write for a width x height x depth image, and which of them it may write.

use crate::table::*;

/// One direction's pixel-store state (PACK_* or UNPACK_*).
#[derive(Clone, Copy, Debug, Default)]
pub struct Store {
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub alignment: i32,
    pub image_height: i32,
    pub skip_images: i32,
}

impl Store {
    /// The larger of two states in every field (a buffer sized for both fits either).
    pub fn max(self, o: Store) -> Store {
        Store {
            row_length: self.row_length.max(o.row_length),
            skip_rows: self.skip_rows.max(o.skip_rows),
            skip_pixels: self.skip_pixels.max(o.skip_pixels),
            alignment: self.alignment.max(o.alignment),
            image_height: self.image_height.max(o.image_height),
            skip_images: self.skip_images.max(o.skip_images),
        }
    }
}

/// Bytes per pixel group and per element; `bitmap`: one bit per pixel (type GL_BITMAP).
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    pub group: usize,
    pub elem: usize,
    pub bitmap: bool,
}

pub fn components(format: GLenum) -> Option<usize> {
    Some(match format {
        GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA
        | GL_LUMINANCE => 1,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGB | GL_BGR => 3,
        GL_RGBA | GL_BGRA => 4,
        _ => return None,
    })
}

/// The layout of a valid format/type pair; an invalid pair gets a generous one (16-byte
/// groups) so that a GL that reads before it rejects the pair still stays in the buffer.
pub fn layout(format: GLenum, ty: GLenum) -> Layout {
    let generous = Layout { group: 16, elem: 4, bitmap: false };
    let Some(n) = components(format) else { return generous };
    let (elem, packed_for) = match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => (1, 0),
        GL_UNSIGNED_SHORT | GL_SHORT => (2, 0),
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => (4, 0),
        GL_BITMAP => {
            return if matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX) {
                Layout { group: 1, elem: 1, bitmap: true }
            } else {
                generous
            }
        }
        GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV => (1, 3),
        GL_UNSIGNED_SHORT_5_6_5 | GL_UNSIGNED_SHORT_5_6_5_REV => (2, 3),
        GL_UNSIGNED_SHORT_4_4_4_4
        | GL_UNSIGNED_SHORT_4_4_4_4_REV
        | GL_UNSIGNED_SHORT_5_5_5_1
        | GL_UNSIGNED_SHORT_1_5_5_5_REV => (2, 4),
        GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV => (4, 4),
        _ => return generous,
    };
    if packed_for != 0 {
        if packed_for != n || format == GL_LUMINANCE_ALPHA {
            return generous;
        }
        return Layout { group: elem, elem, bitmap: false };
    }
    Layout { group: n * elem, elem, bitmap: false }
}

/// (bytes a w x h x d image spans from its pointer, row stride, image stride). `three_d`:
/// IMAGE_HEIGHT and SKIP_IMAGES apply (3D textures only).
pub fn footprint(s: &Store, l: Layout, w: i32, h: i32, d: i32, three_d: bool) -> (usize, usize, usize) {
    if w <= 0 || h <= 0 || d <= 0 {
        return (0, 0, 0);
    }
    let (w, h, d) = (w as usize, h as usize, d as usize);
    let a = s.alignment.clamp(1, 8) as usize;
    let len = if s.row_length > 0 { s.row_length as usize } else { w };
    let (sr, sp) = (s.skip_rows.max(0) as usize, s.skip_pixels.max(0) as usize);
    let row = if l.bitmap {
        a * len.div_ceil(8 * a)
    } else if l.elem >= a {
        l.group.saturating_mul(len)
    } else {
        a * l.group.saturating_mul(len).div_ceil(a)
    };
    let (img_rows, si) = if three_d {
        (if s.image_height > 0 { s.image_height as usize } else { h }, s.skip_images.max(0) as usize)
    } else {
        (h, 0)
    };
    // u128: huge sizes (INT_MAX x INT_MAX) must not wrap; the caller refuses them.
    let img = row as u128 * img_rows as u128;
    let last = if l.bitmap { (sp + w).div_ceil(8) as u128 } else { (sp + w) as u128 * l.group as u128 };
    let total = (si + d - 1) as u128 * img + (sr + h - 1) as u128 * row as u128 + last;
    let sat = |x: u128| usize::try_from(x).unwrap_or(usize::MAX);
    (sat(total), row, sat(img))
}

/// The byte ranges a pack of w x h x d may write (every group of every row; for bitmaps the
/// bytes holding the rows' bits).
pub fn write_ranges(s: &Store, l: Layout, w: i32, h: i32, d: i32, three_d: bool) -> Vec<(usize, usize)> {
    let (total, row, img) = footprint(s, l, w, h, d, three_d);
    if total == 0 {
        return Vec::new();
    }
    let (sr, sp) = (s.skip_rows.max(0) as usize, s.skip_pixels.max(0) as usize);
    let si = if three_d { s.skip_images.max(0) as usize } else { 0 };
    let mut v = Vec::new();
    for i in 0..d as usize {
        for r in 0..h as usize {
            let base = (si + i) * img + (sr + r) * row;
            if l.bitmap {
                v.push((base + sp / 8, base + (sp + w as usize).div_ceil(8)));
            } else {
                v.push((base + sp * l.group, base + (sp + w as usize) * l.group));
            }
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn st(row_length: i32, skip_rows: i32, skip_pixels: i32, alignment: i32) -> Store {
        Store { row_length, skip_rows, skip_pixels, alignment, image_height: 0, skip_images: 0 }
    }

    #[test]
    fn rgb_bytes_row_padded_to_alignment_but_not_the_last_row() {
        // 5 RGB/UNSIGNED_BYTE pixels = 15 bytes, rows of 16 at alignment 4; 3 rows: 16+16+15.
        let l = layout(GL_RGB, GL_UNSIGNED_BYTE);
        assert_eq!(footprint(&st(0, 0, 0, 4), l, 5, 3, 1, false), (47, 16, 48));
        // alignment 1: tight.
        assert_eq!(footprint(&st(0, 0, 0, 1), l, 5, 3, 1, false).0, 45);
    }

    #[test]
    fn skips_and_row_length() {
        // row length 10 RGBA floats (160 bytes), skip 2 rows and 3 pixels, 4 x 2 image:
        // (2 + 1) * 160 + (3 + 4) * 16 = 592.
        let l = layout(GL_RGBA, GL_FLOAT);
        assert_eq!(footprint(&st(10, 2, 3, 4), l, 4, 2, 1, false).0, 592);
    }

    #[test]
    fn bitmap_rows() {
        // 10 pixels per row, alignment 4: rows of 4 bytes; skip 3 pixels: last row needs
        // ceil(13 / 8) = 2 bytes; 2 rows: 4 + 2.
        let l = layout(GL_COLOR_INDEX, GL_BITMAP);
        assert_eq!(footprint(&st(0, 0, 3, 4), l, 10, 2, 1, false).0, 6);
        assert_eq!(write_ranges(&st(0, 0, 3, 4), l, 10, 2, 1, false), vec![(0, 2), (4, 6)]);
    }

    #[test]
    fn packed_types_need_their_format() {
        assert_eq!(layout(GL_RGB, GL_UNSIGNED_SHORT_5_6_5).group, 2);
        assert_eq!(layout(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5).group, 16);
        assert_eq!(layout(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV).group, 4);
    }
}
