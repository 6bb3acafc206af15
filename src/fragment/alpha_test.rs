//! Alpha test (4.1.4): compare the fragment's alpha with the reference. As Mesa does, both
//! are compared at the color buffer's precision: the reference (clamped to [0,1] when set)
//! and the fragment alpha are rounded to 8 bits, so glColor4ub alphas compare exactly.

use super::{FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::gl::*;

#[inline(always)]
fn to_u8(a: f32) -> u32 {
    crate::framebuffer::float_to_unorm(a, 255.0)
}

fn test(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let (func, reference) = ctx.state.alpha_test.expect("alpha stage without alpha state");
    let r = to_u8(reference);
    let mut mask = f.mask;
    for i in super::bits(f.mask) {
        if !super::stencil::compare(func, to_u8(f.rgba[3][i]), r) {
            mask &= !(1 << i);
        }
    }
    f.mask = mask;
}

/// The alpha test stage; None when it passes everything.
pub fn choose(func: GLenum) -> Option<Stage> {
    (func != GL_ALWAYS).then_some(test as Stage)
}
