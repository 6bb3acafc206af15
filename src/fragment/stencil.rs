//! Stencil test (4.1.5) together with the depth test that follows it, because the stencil
//! update depends on both results: a fragment failing the stencil test gets `sfail`, one
//! passing it but failing the depth test `zfail`, one passing both `zpass`. With the depth
//! test disabled (or no depth buffer) every stencil-passing fragment takes `zpass` (4.1.6).
//! The reference is clamped to [0, 255] when the state is set; the comparison is
//! (ref & mask) op (stencil & mask); the write mask applies to the stored value.

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::view::{DepthRow, TileView};
use crate::gl::*;

/// Stencil state of a draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub func: GLenum,
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    pub sfail: GLenum,
    pub zfail: GLenum,
    pub zpass: GLenum,
}

/// The depth test as the combined stage needs it (None: disabled).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthState {
    pub func: GLenum,
    pub write: bool,
}

#[inline]
pub fn compare(func: GLenum, a: u32, b: u32) -> bool {
    match func {
        GL_NEVER => false,
        GL_LESS => a < b,
        GL_EQUAL => a == b,
        GL_LEQUAL => a <= b,
        GL_GREATER => a > b,
        GL_NOTEQUAL => a != b,
        GL_GEQUAL => a >= b,
        _ => true,
    }
}

/// The new stencil value for operation `op` on `s` (8-bit buffer).
#[inline]
pub fn apply_op(op: GLenum, s: u8, reference: u8) -> u8 {
    match op {
        GL_ZERO => 0,
        GL_REPLACE => reference,
        GL_INCR => s.saturating_add(1),
        GL_DECR => s.saturating_sub(1),
        GL_INVERT => !s,
        GL_INCR_WRAP => s.wrapping_add(1),
        GL_DECR_WRAP => s.wrapping_sub(1),
        _ => s, // GL_KEEP
    }
}

/// The body of both stages: `TWO` (EXT_stencil_two_side / ATI_separate_stencil, back-face
/// state differing from the front's) takes a back-facing primitive's state from
/// `DrawState::stencil_back`; the one-sided stage never looks at the facing.
#[inline(always)]
fn stencil_depth_body<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let front = ctx.state.stencil.expect("stencil stage without stencil state");
    let st = if TWO && ctx.prim.back { ctx.state.stencil_back.unwrap_or(front) } else { front };
    let depth = ctx.state.depth.filter(|_| v.depth_bits() > 0);
    let mut z = [0u32; 64];
    if depth.is_some() {
        super::depth::block_depth(ctx, f, v.depth_bits() == 32, &mut z);
    }
    let r = st.reference & st.value_mask;
    let mut mask = f.mask;
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let Some(srow) = v.stencil(x, y, 1) else { return };
        let s = srow[0];
        let op = if !compare(st.func, r as u32, (s & st.value_mask) as u32) {
            mask &= !(1 << i);
            st.sfail
        } else if let Some(d) = depth {
            let pass = match v.depth(x, y, 1) {
                Some(DepthRow::D16(b)) => {
                    let ok = compare(d.func, z[i], b[0] as u32);
                    if ok && d.write {
                        b[0] = z[i] as u16;
                    }
                    ok
                }
                Some(DepthRow::D24(b)) | Some(DepthRow::D32(b)) => {
                    let ok = compare(d.func, z[i], b[0]);
                    if ok && d.write {
                        b[0] = z[i];
                    }
                    ok
                }
                None => true,
            };
            if pass {
                st.zpass
            } else {
                mask &= !(1 << i);
                st.zfail
            }
        } else {
            st.zpass
        };
        let new = apply_op(op, s, st.reference);
        if let Some(srow) = v.stencil(x, y, 1) {
            srow[0] = (s & !st.write_mask) | (new & st.write_mask);
        }
    }
    f.mask = mask;
}

fn stencil_depth<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    stencil_depth_body::<TWO>(ctx, f, v)
}

#[cfg(target_arch = "x86_64")]
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[target_feature(enable = "avx2")]
unsafe fn stencil_depth_avx2_tf<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    stencil_depth_body::<TWO>(ctx, f, v)
}

#[cfg(target_arch = "x86_64")]
fn stencil_depth_avx2<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { stencil_depth_avx2_tf::<TWO>(ctx, f, v) }
}

/// The combined stencil (and depth) stage (the AVX2 build computes the block's depths
/// 4 or 8 at a time; same values); `two_sided` when back-facing polygons have stencil state
/// of their own (chosen per snapshot, so one-sided drawing never tests the facing).
pub fn choose(two_sided: bool) -> Stage {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        return if two_sided { stencil_depth_avx2::<true> } else { stencil_depth_avx2::<false> };
    }
    if two_sided {
        stencil_depth::<true>
    } else {
        stencil_depth::<false>
    }
}
