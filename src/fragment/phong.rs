//! Phong shading (GL_WIN_phong_shading): with glShadeModel(GL_PHONG_WIN) and lighting on,
//! the vertex stage does not light; it passes each vertex's eye normal (and its eye
//! position when a light is positional or the viewer is local, and its color for color
//! material) as varyings, interpolated perspective-correctly like texture coordinates. This
//! stage, in place of color interpolation (`shade`), renormalises the normal at each
//! fragment and evaluates the whole GL 1.5 lighting equation there (`base::light::eval`,
//! the code per-vertex lighting runs): every light, attenuation, spot, two-sided lighting
//! (the back material and the reversed normal on back faces, `Prim::back`), color material
//! (the interpolated color), emission, global ambient, separate specular (the specular sum
//! is the fragment's secondary color, which [`color_sum`] adds after texturing). Texturing,
//! color sum and fog then run as in the fixed pipeline. GL_PHONG_HINT_WIN GL_FASTEST takes
//! `base::light::Fast` (approximate normalization and power), the other hints exact f32.

use super::{bits, clamp, FragCtx, Frags, Stage};
use crate::base::light::{eval, Exact, Fast, Material, Math, Model, PreLight};
use crate::framebuffer::view::TileView;
use glam::Vec3;

/// What the stage lights with, fixed for the snapshot (the context makes a new snapshot when
/// any of it changes).
#[derive(Clone, Debug, PartialEq)]
pub struct PhongState {
    pub lights: Vec<PreLight>,
    /// Front and back.
    pub material: [Material; 2],
    pub model: Model,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    pub two_side: bool,
    /// Per face, the material parameters the interpolated color replaces (color material,
    /// `base::light::MAT_*` bits); 0 without color material.
    pub track: [u8; 2],
    /// GL_PHONG_HINT_WIN is GL_FASTEST.
    pub fast: bool,
    /// The eye position is a varying (after the normal).
    pub position: bool,
}

impl PhongState {
    /// Whether the equation reads the eye position: some light is positional (attenuation,
    /// direction to the light, spot) or the viewer is local.
    pub fn needs_position(lights: &[PreLight], local_viewer: bool) -> bool {
        local_viewer || lights.iter().any(|l| l.positional)
    }
}

#[inline(always)]
fn body<M: Math>(ctx: &FragCtx, f: &mut Frags) {
    let Some(ph) = ctx.state.phong.as_deref() else { return };
    let persp = ctx.prim.persp as usize;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let q = &ctx.planes[0];
    let qbase = q.a0 + q.dx * bx + q.dy * by;
    // Plane k's value at pixel (i, j) of the block, as `shade` evaluates planes.
    let at = |k: usize, i: f32, j: f32, w: f32| {
        let p = &ctx.planes[persp + k];
        let row = p.a0 + p.dx * bx + p.dy * by + p.dy * j;
        clamp((row + p.dx * i) * w, p.min, p.max)
    };
    let back = ph.two_side && ctx.prim.back;
    let face = back as usize;
    let track = ph.track[face];
    let nvar = ctx.state.phong_var;
    for k in bits(f.mask) {
        let (i, j) = ((k & 7) as f32, (k >> 3) as f32);
        let w = if persp == 1 { 1.0 / (qbase + q.dy * j + q.dx * i) } else { 1.0 };
        let mut n = M::normalize_or_zero(Vec3::new(at(nvar, i, j, w), at(nvar + 1, i, j, w), at(nvar + 2, i, j, w)));
        if back {
            n = -n;
        }
        let v = if ph.position {
            Vec3::new(at(nvar + 3, i, j, w), at(nvar + 4, i, j, w), at(nvar + 5, i, j, w))
        } else {
            Vec3::ZERO
        };
        let mut m = ph.material[face];
        if track != 0 {
            let c = [at(0, i, j, w), at(1, i, j, w), at(2, i, j, w), at(3, i, j, w)];
            m.take_color(track, c);
        }
        let out = eval::<M>(&ph.lights, &m, &ph.model, v, n);
        for (ch, &o) in f.rgba.iter_mut().zip(&out[..4]) {
            ch[k] = o;
        }
        if ph.model.separate {
            for (ch, &o) in f.secondary.iter_mut().zip(&out[4..7]) {
                ch[k] = o;
            }
        }
    }
}

fn exact(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    body::<Exact>(ctx, f)
}

fn fast(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    body::<Fast>(ctx, f)
}

/// The Phong lighting stage for `s`.
pub fn choose(s: &PhongState) -> Stage {
    if s.fast {
        fast
    } else {
        exact
    }
}

/// Color sum (3.9) of the secondary colors this stage computed (separate specular): the
/// fragment's own, where `color_sum` interpolates a varying.
fn add_secondary(_ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    for k in bits(f.mask) {
        for c in 0..3 {
            f.rgba[c][k] = (f.rgba[c][k] + f.secondary[c][k]).max(0.0).min(1.0);
        }
    }
}

/// The color-sum stage of Phong shading with separate specular.
pub fn color_sum() -> Stage {
    add_secondary
}
