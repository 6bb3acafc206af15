//! Fragments of pixel rectangles and bitmaps (3.6.4, 3.7, 4.3.2): glDrawPixels and
//! glCopyPixels bin one rectangle primitive (`Coverage::Rect`) whose draw-state snapshot
//! carries the image ([`PixelImage`], already through unpacking, pixel transfer and zoom,
//! one value per window pixel of the clipped rectangle); glBitmap bins a `Coverage::Bitmap`
//! whose bits ([`BitRows`], in the frame's arena) are its coverage. The stage list is the
//! usual one ([`pixel_draw_state`]) with these changes:
//! color images replace color interpolation; depth images supply the fragments' depth to
//! the depth (or stencil and depth) test; stencil images skip every fragment operation and
//! write the stencil buffer through the stencil write mask (4.3.1). The other values of the
//! fragments (color for depth images, depth for color images, texture coordinates, fog
//! distance, secondary color) are the raster position's, as constant attribute planes.

use super::{bits, DrawState, FragCtx, FragmentParams, Frags, Stage};
use crate::base::geom::Rect;
use crate::framebuffer::view::{DepthRow, TileView};
use crate::framebuffer::Framebuffer;

/// Per-pixel data of a pixel rectangle, row by row over `rect`.
#[derive(Debug)]
pub enum PixelData {
    /// RGBA after pixel transfer and clamping.
    Color(Vec<[f32; 4]>),
    /// Depth in depth-buffer units after transfer and clamping.
    Depth(Vec<u32>),
    /// Stencil indices after transfer, and the stencil write mask.
    Stencil(Vec<u8>, u8),
    /// DEPTH_STENCIL (EXT_packed_depth_stencil): depth in buffer units and stencil indices,
    /// written through the stencil write mask and the depth mask, bypassing every other
    /// fragment operation.
    DepthStencil { depth: Vec<u32>, stencil: Vec<u8>, write_mask: u8, depth_write: bool },
}

/// A bitmap's bits, one per window pixel of `rect`, in words aligned to window x: bit
/// x mod 64 of word `(y - rect.y0) * words + x / 64 - word0`, where word0 = rect.x0 / 64
/// and `words` spans rect's columns. A block (x0 a multiple of 8) then finds each row's 8
/// bits in one word, at one shift. The words live in the frame's bit arena
/// (`Coverage::Bitmap`), so a bitmap costs no allocation of its own.
pub struct BitRows;

impl BitRows {
    fn layout(rect: Rect) -> (i32, usize) {
        let word0 = rect.x0.div_euclid(64);
        (word0, ((rect.x1 - 1).div_euclid(64) - word0 + 1) as usize)
    }

    /// Append the bits of `rect` (x >= 0, not empty) to `out`: `row(x, y, n)` gives the
    /// n <= 64 bits of row y from x on (bit k for pixel x + k). GL_OUT_OF_MEMORY when the
    /// storage cannot be had.
    pub fn fill(rect: Rect, mut row: impl FnMut(i32, i32, usize) -> u64, out: &mut Vec<u64>) -> Result<(), u32> {
        let (word0, words) = Self::layout(rect);
        let n = words * (rect.y1 - rect.y0) as usize;
        out.try_reserve(n).map_err(|_| crate::gl::GL_OUT_OF_MEMORY)?;
        for y in rect.y0..rect.y1 {
            for w in 0..words as i32 {
                let lo = (64 * (word0 + w)).max(rect.x0);
                let hi = (64 * (word0 + w + 1)).min(rect.x1);
                out.push(row(lo, y, (hi - lo) as usize) << (lo - 64 * (word0 + w)));
            }
        }
        Ok(())
    }

    /// The set bits of the 8x8 block at (x0, y0) (x0 a multiple of 8) as a block mask, from
    /// the words `bits` that [`BitRows::fill`] wrote for `rect`.
    #[inline]
    pub fn block_mask(bits: &[u64], rect: Rect, x0: i32, y0: i32) -> u64 {
        let (word0, words) = Self::layout(rect);
        let wx = x0.div_euclid(64) - word0;
        if wx < 0 || wx as usize >= words {
            return 0;
        }
        let shift = x0.rem_euclid(64);
        let mut m = 0u64;
        for j in 0..8 {
            let y = y0 + j;
            if y >= rect.y0 && y < rect.y1 {
                let w = bits[(y - rect.y0) as usize * words + wx as usize];
                m |= ((w >> shift) & 0xFF) << (8 * j);
            }
        }
        m
    }
}

#[derive(Debug)]
pub struct PixelImage {
    /// The window pixels the data covers (clipped to the framebuffer and scissor box).
    pub rect: Rect,
    pub data: PixelData,
}

impl PixelImage {
    #[inline(always)]
    fn at(&self, f: &Frags, i: usize) -> usize {
        let x = f.x0 + (i & 7) as i32 - self.rect.x0;
        let y = f.y0 + (i >> 3) as i32 - self.rect.y0;
        (y * (self.rect.x1 - self.rect.x0) + x) as usize
    }

    /// Depth (buffer units) of the block's fragments for a depth image; false otherwise.
    pub fn block_depth(&self, f: &Frags, out: &mut [u32; 64]) -> bool {
        let PixelData::Depth(d) = &self.data else { return false };
        for i in bits(f.mask) {
            out[i] = d[self.at(f, i)];
        }
        true
    }
}

fn image<'a>(ctx: &FragCtx<'a>) -> &'a PixelImage {
    ctx.state.pixels.as_deref().expect("pixel stage without an image")
}

/// Color images: the fragment colors are the image's.
fn image_color(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let img = image(ctx);
    let PixelData::Color(c) = &img.data else { return };
    for i in bits(f.mask) {
        let p = c[img.at(f, i)];
        for (k, ch) in f.rgba.iter_mut().enumerate() {
            ch[i] = p[k];
        }
    }
}

/// Depth images: the depth test with the image's depth values.
fn image_depth(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let Some(d) = ctx.state.depth else { return };
    let mut z = [0u32; 64];
    image(ctx).block_depth(f, &mut z);
    let mut mask = f.mask;
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let pass = match v.depth(x, y, 1) {
            Some(DepthRow::D16(b)) => {
                let ok = super::stencil::compare(d.func, z[i], b[0] as u32);
                if ok && d.write {
                    b[0] = z[i] as u16;
                }
                ok
            }
            Some(DepthRow::D24(b)) | Some(DepthRow::D32(b)) => {
                let ok = super::stencil::compare(d.func, z[i], b[0]);
                if ok && d.write {
                    b[0] = z[i];
                }
                ok
            }
            None => true,
        };
        if !pass {
            mask &= !(1 << i);
        }
    }
    f.mask = mask;
}

/// Stencil images: write the indices through the write mask; no other operation applies.
fn stencil_write(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let img = image(ctx);
    let PixelData::Stencil(s, wm) = &img.data else { return };
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let val = s[img.at(f, i)];
        if let Some(row) = v.stencil(x, y, 1) {
            row[0] = (row[0] & !wm) | (val & wm);
        }
    }
    f.mask = 0;
}

/// DEPTH_STENCIL images: write depth and stencil through their masks; nothing else applies.
fn depth_stencil_write(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let img = image(ctx);
    let PixelData::DepthStencil { depth, stencil, write_mask, depth_write } = &img.data else { return };
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let k = img.at(f, i);
        if let Some(row) = v.stencil(x, y, 1) {
            row[0] = (row[0] & !write_mask) | (stencil[k] & write_mask);
        }
        if *depth_write {
            match v.depth(x, y, 1) {
                Some(DepthRow::D16(b)) => b[0] = depth[k] as u16,
                Some(DepthRow::D24(b)) | Some(DepthRow::D32(b)) => b[0] = depth[k],
                None => {}
            }
        }
    }
    f.mask = 0;
}

/// The snapshot of a pixel rectangle: `p` as for other primitives (polygon stipple and
/// antialiasing coverage do not apply), the image attached, the stages as the module doc
/// says. Without an image, a bitmap's: its bits are its coverage, so one snapshot serves
/// every bitmap drawn in the same state.
pub fn pixel_draw_state(p: &FragmentParams, fb: &Framebuffer, img: Option<std::sync::Arc<PixelImage>>) -> DrawState {
    let mut p = p.clone();
    p.polygon_stipple = None;
    p.smooth = false;
    // The raster position was lit per vertex: no Phong stage.
    p.phong = None;
    let mut ds = DrawState::new(&p, fb);
    ds.fused = None;
    // Every sample of a pixel rectangle's pixels is covered: in a multisample framebuffer
    // the stage list runs in each sample plane (`multisample::run_all_samples`).
    ds.ms = None;
    let mut stages: Vec<Stage> = Vec::new();
    let (is_color, is_depth) = match img.as_deref().map(|i| &i.data) {
        Some(PixelData::Stencil(..)) => {
            ds.stages = vec![stencil_write as Stage];
            ds.pixels = img;
            return ds;
        }
        Some(PixelData::DepthStencil { .. }) => {
            ds.stages = vec![depth_stencil_write as Stage];
            ds.pixels = img;
            return ds;
        }
        None => (false, false),
        Some(PixelData::Color(_)) => (true, false),
        Some(PixelData::Depth(_)) => (false, true),
    };
    let writes_color = !p.draw_buffer_none && p.color_mask.iter().any(|&m| m);
    let tests = |stages: &mut Vec<Stage>| {
        if ds.stencil.is_some() {
            // Pixel rectangles are front-facing: the one-sided stage.
            stages.push(super::stencil::choose(false));
        } else if let Some(d) = ds.depth {
            if is_depth {
                stages.push(image_depth);
            } else if let Some(s) = super::depth::choose(d.func, d.write, fb) {
                stages.push(s);
            }
        }
    };
    let color = |stages: &mut Vec<Stage>| {
        stages.push(if is_color { image_color } else { super::shade::choose() });
        if !p.texture.is_empty() {
            stages.push(super::texture::choose_general());
        }
        if p.color_sum {
            stages.push(super::color_sum::choose());
        }
        if let Some(f) = p.fog {
            stages.push(super::fog::choose(f.per_vertex, f.params.mode));
        }
    };
    let alpha = p.alpha_test.and_then(|(f, _)| super::alpha_test::choose(f));
    if let Some(a) = alpha {
        color(&mut stages);
        stages.push(a);
        tests(&mut stages);
    } else {
        tests(&mut stages);
        if p.occlusion.is_some() {
            stages.push(super::occlusion_count_stage());
        }
        if writes_color {
            color(&mut stages);
        }
    }
    if writes_color {
        super::push_store(&mut stages, &p, fb);
    }
    ds.stages = stages;
    ds.pixels = img;
    ds
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Block masks of a bitmap against its bits pixel by pixel, for rectangles that start
    /// and end inside words and blocks, and blocks partly or wholly outside.
    #[test]
    fn bit_rows_block_masks() {
        let set = |x: i32, y: i32| (x * 7 + y * 13) % 5 < 2;
        for rect in [
            Rect { x0: 3, y0: 2, x1: 11, y1: 15 },
            Rect { x0: 60, y0: 0, x1: 200, y1: 9 },
            Rect { x0: 0, y0: 5, x1: 64, y1: 6 },
        ] {
            // After other words in the arena, as a frame holds them.
            let mut b = vec![!0u64; 3];
            BitRows::fill(rect, |x, y, n| (0..n).fold(0, |m, k| m | (set(x + k as i32, y) as u64) << k), &mut b)
                .unwrap();
            for by in (0..24).step_by(8) {
                for bx in (0..208).step_by(8) {
                    let got = BitRows::block_mask(&b[3..], rect, bx, by);
                    for i in 0..64 {
                        let (x, y) = (bx + (i & 7), by + (i >> 3));
                        let inside = x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1;
                        assert_eq!(got >> i & 1 != 0, inside && set(x, y), "{rect:?} ({x}, {y})");
                    }
                }
            }
        }
    }
}
