//! Client pixel rectangles for glDrawPixels and glBitmap (3.6.4, 3.7): random access to the
//! groups of a width x height client image through the unpack state, for every format and
//! type glTexImage takes plus GL_STENCIL_INDEX and the GL_BITMAP type (one bit per index,
//! GL_UNPACK_LSB_FIRST choosing the bit order; rows of ceil(row length / 8) bytes padded to
//! the alignment; GL_UNPACK_SKIP_PIXELS counted in bits).
//!
//! Values are returned before pixel transfer and unclamped: RGBA groups as floats (table
//! 2.9 conversion, missing components 0 and alpha 1, luminance copied to R, G and B), depth as
//! a float, indices as integers.

use super::{assign, layout, pixel_type, read_elem, to_float, ClientImage, Layout, Ty};
use crate::gl::*;
use crate::pixel::PixelStore;
use std::borrow::Cow;

/// The format/type checks of glDrawPixels (3.6.4): GL_INVALID_ENUM for an unknown format or
/// type and for GL_BITMAP with a format that is not an index; GL_INVALID_OPERATION for a packed
/// type that does not match the format's component count.
pub fn check(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    let index = matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX);
    if ty == GL_BITMAP {
        return if index { Ok(()) } else { Err(GL_INVALID_ENUM) };
    }
    if format == GL_STENCIL_INDEX {
        return super::check_format_type(GL_COLOR_INDEX, ty);
    }
    super::check_format_type(format, ty)
}

enum Src {
    Groups(Layout),
    /// GL_BITMAP: bytes per row, first byte, first bit.
    Bits {
        row: usize,
        start: usize,
        skip_bits: usize,
    },
}

/// A client rectangle ready to be read group by group.
pub struct RectReader<'a> {
    /// The client bytes: borrowed for a command executed now, owned by a display list.
    src: Cow<'a, [u8]>,
    kind: Src,
    swap: bool,
    lsb_first: bool,
    width: usize,
    height: usize,
}

fn bitmap_layout(w: usize, h: usize, st: &PixelStore) -> Result<(usize, usize, usize, usize), GLenum> {
    let nn = |v: i32| v.max(0) as usize;
    let per_row = if st.row_length > 0 { nn(st.row_length) } else { w };
    let a = st.alignment.max(1) as usize;
    let ovf = GL_INVALID_VALUE;
    let row = per_row.div_ceil(8).checked_next_multiple_of(a).ok_or(ovf)?;
    let start = nn(st.skip_rows).checked_mul(row).ok_or(ovf)?;
    let skip_bits = nn(st.skip_pixels);
    let extent = if w == 0 || h == 0 {
        0
    } else {
        let last = (h - 1).checked_mul(row).ok_or(ovf)?;
        start.checked_add(last).and_then(|v| v.checked_add((skip_bits + w).div_ceil(8))).ok_or(ovf)?
    };
    Ok((row, start, skip_bits, extent))
}

fn image(width: i32, height: i32, format: GLenum, ty: GLenum) -> ClientImage {
    let format = if format == GL_STENCIL_INDEX { GL_COLOR_INDEX } else { format };
    ClientImage { dims: 2, width, height, depth: 1, format, ty }
}

/// Bytes from the client pointer that a rectangle touches. Errors as [`check`], plus
/// GL_INVALID_VALUE for negative sizes.
pub fn extent(width: i32, height: i32, format: GLenum, ty: GLenum, st: &PixelStore) -> Result<usize, GLenum> {
    check(format, ty)?;
    if width < 0 || height < 0 {
        return Err(GL_INVALID_VALUE);
    }
    if ty == GL_BITMAP {
        return bitmap_layout(width as usize, height as usize, st).map(|l| l.3);
    }
    layout(&image(width, height, format, ty), st).map(|l| l.extent)
}

impl<'a> RectReader<'a> {
    /// `src` must hold [`extent`] bytes (else GL_INVALID_OPERATION).
    pub fn new(
        src: impl Into<Cow<'a, [u8]>>,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        st: &PixelStore,
    ) -> Result<Self, GLenum> {
        let n = extent(width, height, format, ty, st)?;
        let src = src.into();
        if src.len() < n {
            return Err(GL_INVALID_OPERATION);
        }
        let (w, h) = (width as usize, height as usize);
        let kind = if ty == GL_BITMAP {
            let (row, start, skip_bits, _) = bitmap_layout(w, h, st)?;
            Src::Bits { row, start, skip_bits }
        } else {
            Src::Groups(layout(&image(width, height, format, ty), st)?)
        };
        let size = pixel_type(ty).map_or(1, |t| t.size());
        Ok(RectReader { src, kind, swap: st.swap_bytes && size > 1, lsb_first: st.lsb_first, width: w, height: h })
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// The RGBA group at (x, y) of a color format (COLOR_INDEX and DEPTH are not colors).
    pub fn rgba(&self, x: usize, y: usize) -> [f32; 4] {
        let Src::Groups(lay) = &self.kind else { return [0.0; 4] };
        let off = lay.start + y * lay.row + x * lay.group;
        let size = lay.ty.size();
        let mut g = [0.0, 0.0, 0.0, 1.0];
        match lay.ty {
            Ty::Packed(p) => {
                let v = read_elem(&self.src, off, size, self.swap);
                for (&(shift, bits), &ch) in p.fields.iter().zip(lay.chans) {
                    let max = (1u32 << bits) - 1;
                    assign(&mut g, ch, ((v >> shift) & max) as f32 / max as f32);
                }
            }
            ty => {
                for (k, &ch) in lay.chans.iter().enumerate() {
                    assign(&mut g, ch, to_float(ty, read_elem(&self.src, off + k * size, size, self.swap)));
                }
            }
        }
        g
    }

    /// The depth value at (x, y) of a DEPTH_COMPONENT rectangle.
    pub fn depth(&self, x: usize, y: usize) -> f32 {
        self.rgba(x, y)[0]
    }

    /// For a GL_BITMAP rectangle, the `n` (at most 64) bits of row y from x on, bit k being
    /// `index(x + k, y)`: a byte at a time. None for other rectangles.
    pub fn bit_row(&self, x: usize, y: usize, n: usize) -> Option<u64> {
        let Src::Bits { row, start, skip_bits } = &self.kind else { return None };
        debug_assert!(n <= 64);
        let (mut out, mut k, mut bit) = (0u64, 0, skip_bits + x);
        while k < n {
            let byte = self.src[start + y * row + bit / 8];
            // Bit i of `byte` is now the byte's pixel i.
            let byte = if self.lsb_first { byte } else { byte.reverse_bits() };
            let off = bit % 8;
            let take = (8 - off).min(n - k);
            out |= ((byte >> off) as u64 & ((1u64 << take) - 1)) << k;
            k += take;
            bit += take;
        }
        Some(out)
    }

    /// The index at (x, y) of a COLOR_INDEX or STENCIL_INDEX rectangle (a bit for GL_BITMAP).
    pub fn index(&self, x: usize, y: usize) -> i64 {
        match &self.kind {
            Src::Bits { row, start, skip_bits } => {
                let bit = skip_bits + x;
                let byte = self.src[start + y * row + bit / 8];
                let k = if self.lsb_first { bit % 8 } else { 7 - bit % 8 };
                ((byte >> k) & 1) as i64
            }
            Src::Groups(lay) => {
                let off = lay.start + y * lay.row + x * lay.group;
                let size = lay.ty.size();
                let v = read_elem(&self.src, off, size, self.swap);
                match lay.ty {
                    Ty::I8 => v as u8 as i8 as i64,
                    Ty::I16 => v as u16 as i16 as i64,
                    Ty::I32 => v as i32 as i64,
                    // Saturating; NaN becomes 0.
                    Ty::F32 => f32::from_bits(v) as i64,
                    _ => v as i64,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `bit_row` against `index` bit by bit, over bit orders, skips, row lengths,
    /// alignments, start columns and lengths up to 64 that cross bytes.
    #[test]
    fn bit_row_matches_index() {
        let mut seed = 12345u32;
        let mut next = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            seed >> 8
        };
        let mut checked = 0;
        for lsb_first in [false, true] {
            for (skip_pixels, row_length, alignment) in [(0, 0, 1), (3, 0, 4), (13, 90, 2), (0, 71, 8)] {
                let st =
                    PixelStore { lsb_first, skip_pixels, row_length, skip_rows: 1, alignment, ..Default::default() };
                let (w, h) = (77, 5);
                let n = extent(w, h, GL_COLOR_INDEX, GL_BITMAP, &st).unwrap();
                let src: Vec<u8> = (0..n).map(|_| next() as u8).collect();
                let r = RectReader::new(src, w, h, GL_COLOR_INDEX, GL_BITMAP, &st).unwrap();
                for y in 0..h as usize {
                    for x in [0usize, 1, 7, 8, 13, 40] {
                        for len in [1usize, 5, 8, 9, 30, 64] {
                            let len = len.min(w as usize - x);
                            let got = r.bit_row(x, y, len).unwrap();
                            for k in 0..len {
                                assert_eq!(
                                    (got >> k) & 1,
                                    r.index(x + k, y) as u64,
                                    "lsb {lsb_first} x {x} y {y} k {k}"
                                );
                            }
                            if len < 64 {
                                assert_eq!(got >> len, 0, "bits past n are clear");
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 900);
    }
}
