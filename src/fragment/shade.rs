//! Color interpolation: the primary color of each covered fragment from the primitive's
//! planes (flat planes have zero gradients). Perspective-correct primitives interpolate c/w
//! and 1/w and divide per fragment (3.5.1); results clamp to the vertex-value range (with
//! `fragment::clamp`: one max and one min instruction; the vertex values are never NaN, as the
//! vertex stage clamps colors to [0, 1]).

use super::{clamp, FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;

/// Offset of the primary color among the varyings.
pub const COLOR: usize = 0;

#[inline(always)]
fn affine(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let mask = f.mask;
    for (c, out) in f.rgba.iter_mut().enumerate() {
        let p = &ctx.planes[COLOR + c];
        let base = p.a0 + p.dx * bx + p.dy * by;
        for j in 0..8 {
            if (mask >> (8 * j)) as u8 == 0 {
                continue;
            }
            let row = base + p.dy * j as f32;
            for i in 0..8 {
                out[j * 8 + i] = clamp(row + p.dx * i as f32, p.min, p.max);
            }
        }
    }
}

#[inline(always)]
fn perspective(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let q = &ctx.planes[0];
    let mut w = [0f32; 64];
    let base = q.a0 + q.dx * bx + q.dy * by;
    let mask = f.mask;
    for j in 0..8 {
        if (mask >> (8 * j)) as u8 == 0 {
            continue;
        }
        let row = base + q.dy * j as f32;
        for i in 0..8 {
            w[j * 8 + i] = 1.0 / (row + q.dx * i as f32);
        }
    }
    for (c, out) in f.rgba.iter_mut().enumerate() {
        let p = &ctx.planes[1 + COLOR + c];
        let base = p.a0 + p.dx * bx + p.dy * by;
        for j in 0..8 {
            if (mask >> (8 * j)) as u8 == 0 {
                continue;
            }
            let row = base + p.dy * j as f32;
            for i in 0..8 {
                let k = j * 8 + i;
                // A NaN from 0/0 at a degenerate corner becomes min (see `clamp`).
                out[k] = clamp((row + p.dx * i as f32) * w[k], p.min, p.max);
            }
        }
    }
}

#[inline(always)]
fn dispatch_body(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    if ctx.prim.persp {
        perspective(ctx, f, fb)
    } else {
        affine(ctx, f, fb)
    }
}

fn dispatch(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    dispatch_body(ctx, f, fb)
}

#[cfg(target_arch = "x86_64")]
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[target_feature(enable = "avx2")]
unsafe fn dispatch_avx2_tf(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    dispatch_body(ctx, f, fb)
}

#[cfg(target_arch = "x86_64")]
fn dispatch_avx2(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { dispatch_avx2_tf(ctx, f, fb) }
}

/// The color interpolation stage.
pub fn choose() -> Stage {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        return dispatch_avx2;
    }
    dispatch
}
