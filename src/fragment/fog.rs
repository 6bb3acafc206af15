//! Fog (3.10): blend the fragment color towards the fog color by the factor f, computed from
//! the eye distance or the fog coordinate. With GL_FOG_HINT GL_FASTEST the factor is
//! computed per vertex and interpolated; otherwise (GL_DONT_CARE, GL_NICEST) per fragment from
//! the interpolated distance, as llvmpipe does. The eye distance is approximated by |z_eye|,
//! which 3.10 allows.

use super::{FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::gl::*;

/// The fog equation's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogParams {
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
}

impl FogParams {
    /// f(c) for eye distance or fog coordinate `c`, clamped to [0, 1]. NaN (from e == s with
    /// linear fog, where the spec leaves the result undefined) becomes 1, no fog.
    #[inline(always)]
    pub fn factor(&self, c: f32) -> f32 {
        match self.mode {
            GL_LINEAR => self.factor_in::<GL_LINEAR>(c),
            GL_EXP => self.factor_in::<GL_EXP>(c),
            _ => self.factor_in::<GL_EXP2>(c),
        }
    }

    /// [`Self::factor`] for a mode known at compile time. The fragment stage is instantiated
    /// per mode: with the mode matched per fragment, the compiler if-converted the loop and
    /// called expf for every fragment even under linear fog (measured: a fifth of a blended,
    /// fogged full-screen draw's time in expf and its overflow path).
    #[inline(always)]
    pub fn factor_in<const MODE: GLenum>(&self, c: f32) -> f32 {
        let f = match MODE {
            GL_LINEAR => (self.end - c) / (self.end - self.start),
            GL_EXP => (-(self.density * c)).exp(),
            _ => {
                let dc = self.density * c;
                (-(dc * dc)).exp()
            }
        };
        if f >= 1.0 || f.is_nan() {
            1.0
        } else if f > 0.0 {
            f
        } else {
            0.0
        }
    }
}

fn apply<const PER_VERTEX: bool, const MODE: GLenum>(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let fs = ctx.state.fog.expect("fog stage without fog state");
    let persp = ctx.prim.persp as usize;
    let p = &ctx.planes[persp + ctx.state.fog_var];
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let base = p.a0 + p.dx * bx + p.dy * by;
    let q = &ctx.planes[0];
    let qbase = q.a0 + q.dx * bx + q.dy * by;
    for j in 0..8 {
        if (f.mask >> (8 * j)) as u8 == 0 {
            continue;
        }
        for i in 0..8 {
            let k = j * 8 + i;
            let mut c = base + p.dx * i as f32 + p.dy * j as f32;
            if persp == 1 {
                c /= qbase + q.dx * i as f32 + q.dy * j as f32;
            }
            let c = c.max(p.min).min(p.max);
            let t = if PER_VERTEX { c } else { fs.params.factor_in::<MODE>(c) };
            for ch in 0..3 {
                f.rgba[ch][k] = t * f.rgba[ch][k] + (1.0 - t) * fs.color[ch];
            }
        }
    }
}

/// Fog state of a draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub params: FogParams,
    /// Fog color, clamped.
    pub color: [f32; 4],
    /// The varying is the per-vertex factor, not the distance.
    pub per_vertex: bool,
}

/// The fog stage for a per-vertex factor, or per fragment in `mode`.
pub fn choose(per_vertex: bool, mode: GLenum) -> Stage {
    match (per_vertex, mode) {
        (true, _) => apply::<true, GL_LINEAR>,
        (false, GL_LINEAR) => apply::<false, GL_LINEAR>,
        (false, GL_EXP) => apply::<false, GL_EXP>,
        (false, _) => apply::<false, GL_EXP2>,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_at_extremes() {
        let lin = FogParams { mode: GL_LINEAR, density: 1.0, start: 0.0, end: 8.0 };
        assert_eq!(lin.factor(2.0), 0.75);
        assert_eq!(lin.factor(20.0), 0.0);
        assert_eq!(lin.factor(-3.0), 1.0);
        let exp = FogParams { mode: GL_EXP, density: 1.0, start: 0.0, end: 1.0 };
        assert_eq!(exp.factor(1e5), 0.0);
        let exp2 = FogParams { mode: GL_EXP2, density: 1e20, start: 0.0, end: 1.0 };
        assert_eq!(exp2.factor(1.0), 0.0);
        let degenerate = FogParams { mode: GL_LINEAR, density: 1.0, start: 5.0, end: 5.0 };
        assert!((0.0..=1.0).contains(&degenerate.factor(5.0)));
    }
}
