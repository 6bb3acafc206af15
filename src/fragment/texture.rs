//! Texturing (3.8) for one unit: per fragment, the texture coordinates are interpolated
//! (perspective-correct: s/q, t/q, r/q from planes of s/w, t/w, r/w, q/w), the level of detail
//! computed per fragment from the exact derivatives of those quotients (3.8.8; llvmpipe uses
//! one λ per 2x2 quad), the texture sampled and the environment function applied to the
//! fragment color.

use super::{FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::texture::env::{self, TexEnv};
use crate::texture::format::Base;
use crate::texture::object::TextureObject;
use crate::texture::sample;
use std::sync::Arc;

/// The texture a draw samples.
#[derive(Clone, Debug)]
pub struct TextureUnitState {
    pub obj: Arc<TextureObject>,
    pub env: TexEnv,
    pub base: Base,
    /// Texels of the base level (width, height, depth), scaling coordinate derivatives.
    pub size: [f32; 3],
}

fn apply(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let Some(t) = ctx.state.texture.as_ref() else { return };
    let persp = ctx.prim.persp as usize;
    let base = persp + ctx.state.tex_var;
    let pl = [0, 1, 2, 3].map(|k| ctx.planes[base + k]);
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let textures = [[0f32; 4]; 1];
    for i in super::bits(f.mask) {
        let (x, y) = (bx + (i & 7) as f32, by + (i >> 3) as f32);
        // Interpolants of s, t, r, q (divided by w when perspective; the 1/w cancels in s/q).
        let v = pl.map(|p| p.a0 + p.dx * x + p.dy * y);
        let q = if v[3] != 0.0 { v[3] } else { f32::MIN_POSITIVE };
        let s = [v[0] / q, v[1] / q, v[2] / q];
        // d(n/q)/dx = (n_x - (n/q) q_x) / q.
        let d = |k: usize, dx: bool| -> f32 {
            let (nd, qd) = if dx { (pl[k].dx, pl[3].dx) } else { (pl[k].dy, pl[3].dy) };
            (nd - s[k] * qd) / q
        };
        let lambda = sample::lambda_3d(
            [d(0, true) * t.size[0], d(1, true) * t.size[1], d(2, true) * t.size[2]],
            [d(0, false) * t.size[0], d(1, false) * t.size[1], d(2, false) * t.size[2]],
        ) + t.env.lod_bias;
        let texel = sample::sample(&t.obj, s, lambda);
        let c = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
        let out = env::apply(&t.env, t.base, texel, c, c, &textures[..0]);
        for (ch, &v) in f.rgba.iter_mut().zip(&out) {
            ch[i] = v;
        }
    }
}

/// The texturing stage.
pub fn choose() -> Stage {
    apply
}
