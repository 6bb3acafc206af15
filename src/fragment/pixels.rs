//! Fragments of pixel rectangles and bitmaps (3.6.4, 3.7, 4.3.2): glDrawPixels, glCopyPixels
//! and glBitmap bin one rectangle primitive (`Coverage::Rect`) whose draw-state snapshot
//! carries the image ([`PixelImage`], already through unpacking, pixel transfer and zoom,
//! one value per window pixel of the clipped rectangle). Its stage list is the usual one
//! ([`pixel_draw_state`]) with these changes: a bitmap first drops the fragments of 0 bits;
//! color images replace color interpolation; depth images supply the fragments' depth to
//! the depth (or stencil and depth) test; stencil images skip every fragment operation and
//! write the stencil buffer through the stencil write mask (4.3.1). The other values of the
//! fragments (color for depth images, depth for color images, texture coordinates, fog
//! distance, secondary color) are the raster position's, as constant attribute planes.

use super::{bits, DrawState, FragCtx, FragmentParams, Frags, Stage};
use crate::framebuffer::view::{DepthRow, TileView};
use crate::framebuffer::{ColorKind, Framebuffer};
use crate::raster::Rect;

/// Per-pixel data of a pixel rectangle, row by row over `rect`.
#[derive(Debug)]
pub enum PixelData {
    /// glBitmap: 1 where a fragment is generated.
    Bitmap(Vec<u8>),
    /// RGBA after pixel transfer and clamping.
    Color(Vec<[f32; 4]>),
    /// Depth in depth-buffer units after transfer and clamping.
    Depth(Vec<u32>),
    /// Stencil indices after transfer, and the stencil write mask.
    Stencil(Vec<u8>, u8),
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

/// glBitmap: keep the fragments of 1 bits.
fn bitmap_mask(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let img = image(ctx);
    let PixelData::Bitmap(b) = &img.data else { return };
    let mut mask = f.mask;
    for i in bits(f.mask) {
        if b[img.at(f, i)] == 0 {
            mask &= !(1 << i);
        }
    }
    f.mask = mask;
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

/// The snapshot of a pixel rectangle: `p` as for other primitives (polygon stipple and
/// antialiasing coverage do not apply), the image attached, the stages as the module doc says.
pub fn pixel_draw_state(p: &FragmentParams, fb: &Framebuffer, img: std::sync::Arc<PixelImage>) -> DrawState {
    let mut p = p.clone();
    p.polygon_stipple = None;
    p.smooth = false;
    let mut ds = DrawState::new(&p, fb);
    ds.fused = None;
    let mut stages: Vec<Stage> = Vec::new();
    let (is_color, is_depth) = match &img.data {
        PixelData::Stencil(..) => {
            ds.stages = vec![stencil_write as Stage];
            ds.pixels = Some(img);
            return ds;
        }
        PixelData::Bitmap(_) => {
            stages.push(bitmap_mask);
            (false, false)
        }
        PixelData::Color(_) => (true, false),
        PixelData::Depth(_) => (false, true),
    };
    let writes_color = !p.draw_buffer_none && p.color_mask.iter().any(|&m| m);
    let tests = |stages: &mut Vec<Stage>| {
        if ds.stencil.is_some() {
            stages.push(super::stencil::choose());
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
            stages.push(super::fog::choose(f.per_vertex));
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
        let logic = p.logic_op.filter(|_| fb.kind != ColorKind::RgbaF32);
        if logic.is_some() {
            stages.push(super::logic_op::choose());
        } else if let Some(b) = &p.blend {
            stages.push(super::blend::choose(b, fb.kind, p.color_mask));
        } else {
            stages.push(super::color_write::choose(p.color_mask, fb));
        }
    }
    ds.stages = stages;
    ds.pixels = Some(img);
    ds
}
