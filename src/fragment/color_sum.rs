//! Color sum (3.9): the secondary color (the specular term of GL_SEPARATE_SPECULAR_COLOR
//! lighting) is added to the primary color after texturing, and the sum clamped to [0, 1].
//! The secondary color is interpolated like the primary one; its planes follow the primary's.

use super::{FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;

fn add(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let persp = ctx.prim.persp as usize;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let q = &ctx.planes[0];
    for c in 0..3 {
        let p = &ctx.planes[persp + ctx.state.secondary_var + c];
        let base = p.a0 + p.dx * bx + p.dy * by;
        let qbase = q.a0 + q.dx * bx + q.dy * by;
        for j in 0..8 {
            if (f.mask >> (8 * j)) as u8 == 0 {
                continue;
            }
            for i in 0..8 {
                let k = j * 8 + i;
                let mut s = base + p.dx * i as f32 + p.dy * j as f32;
                if persp == 1 {
                    s /= qbase + q.dx * i as f32 + q.dy * j as f32;
                }
                let s = s.max(p.min).min(p.max);
                f.rgba[c][k] = (f.rgba[c][k] + s).max(0.0).min(1.0);
            }
        }
    }
}

/// The color-sum stage.
pub fn choose() -> Stage {
    add
}
