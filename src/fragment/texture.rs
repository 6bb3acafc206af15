//! Texturing (3.8): per fragment and per enabled unit, the texture coordinates are
//! interpolated (perspective-correct: s/q, t/q, r/q from planes of s/w, t/w, r/w, q/w), the
//! level of detail computed per fragment from the exact derivatives of those quotients
//! (3.8.8; llvmpipe uses one λ per 2x2 quad), the texture sampled, and the units'
//! environment functions applied in unit order (3.8.13), each to the previous unit's result.

use super::{FragCtx, Frags, Stage};
use crate::context::texture::MAX_UNITS;
use crate::framebuffer::view::TileView;
use crate::texture::env::{self, TexEnv};
use crate::texture::format::Base;
use crate::texture::object::TextureObject;
use crate::texture::sample;
use std::sync::Arc;

/// A texture a draw samples.
#[derive(Clone, Debug)]
pub struct TextureUnitState {
    /// The texture unit (GL_TEXTUREi - GL_TEXTURE0).
    pub unit: usize,
    pub obj: Arc<TextureObject>,
    pub env: TexEnv,
    pub base: Base,
    /// Texels of the base level (width, height, depth), scaling coordinate derivatives.
    pub size: [f32; 3],
}

/// The texel unit `t` samples at pixel (x, y) relative to the planes' reference point.
fn sample_unit(t: &TextureUnitState, pl: &[crate::raster::Plane], x: f32, y: f32) -> [f32; 4] {
    // Interpolants of s, t, r, q (divided by w when perspective; the 1/w cancels in s/q).
    let v = [0, 1, 2, 3].map(|k| pl[k].a0 + pl[k].dx * x + pl[k].dy * y);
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
    sample::sample(&t.obj, s, lambda)
}

fn apply(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let units = &ctx.state.texture;
    let persp = ctx.prim.persp as usize;
    let base = persp + ctx.state.tex_var;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    for i in super::bits(f.mask) {
        let (x, y) = (bx + (i & 7) as f32, by + (i >> 3) as f32);
        // GL_TEXTUREi sources of combine (ARB_texture_env_crossbar) read any unit's texel;
        // a unit that samples nothing reads as (0, 0, 0, 1).
        let mut texels = [[0.0, 0.0, 0.0, 1.0]; MAX_UNITS];
        for (k, t) in units.iter().enumerate() {
            texels[t.unit] = sample_unit(t, &ctx.planes[base + 4 * k..base + 4 * k + 4], x, y);
        }
        let primary = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
        let mut c = primary;
        for t in units {
            c = env::apply(&t.env, t.base, texels[t.unit], c, primary, &texels);
        }
        for (ch, &v) in f.rgba.iter_mut().zip(&c) {
            ch[i] = v;
        }
    }
}

/// The texturing stage.
pub fn choose() -> Stage {
    apply
}
