//! EXT_framebuffer_sRGB (4.1.8 as the extension amends it): with GL_FRAMEBUFFER_SRGB enabled
//! and an sRGB color buffer drawn into (an FBO's sRGB texture or renderbuffer,
//! `Framebuffer::srgb`), blending reads the destination's R, G, B decoded to linear, and the
//! written R, G, B (blended or not) are sRGB-encoded; alpha stays linear. These are the
//! store stages chosen for that case at validation (`push_store`), so the other stores and
//! the fused stage carry no test for it. The logic op has no effect on such a buffer and
//! blending stays off while it is enabled (GL 4.6 compatibility 17.3.11; Mesa 22.3 llvmpipe
//! does the same, measured). Per pixel and scalar: a rare state, kept simple.

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::framebuffer::{float_to_unorm, pack_rgba8, ColorKind};
use crate::pixel::srgb::{encode_u8, SRGB_TO_LINEAR};

/// The stored word of linear color `c`: R, G, B encoded, A rounded as any 8-bit write
/// (255 for a buffer without alpha, whose alpha reads as 1).
#[inline]
fn encode(c: [f32; 4], opaque: bool) -> u32 {
    let a = if opaque { 255 } else { float_to_unorm(c[3], 255.0) as u8 };
    pack_rgba8(encode_u8(c[0]), encode_u8(c[1]), encode_u8(c[2]), a)
}

/// The bits of a stored word the color mask keeps.
fn keep_bits(m: [bool; 4]) -> u32 {
    let b = |on: bool| if on { 255 } else { 0 };
    !pack_rgba8(b(m[0]), b(m[1]), b(m[2]), b(m[3]))
}

fn write(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let keep = keep_bits(ctx.state.color_mask);
    let opaque = v.kind() == ColorKind::Rgb8;
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let Some(p) = v.color_u8(x, y, 1) else { return };
        let val = encode([f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]], opaque);
        p[0] = (p[0] & keep) | (val & !keep);
    }
}

fn blend(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let b = ctx.state.blend.expect("sRGB blend stage without blend state");
    let keep = keep_bits(ctx.state.color_mask);
    let opaque = v.kind() == ColorKind::Rgb8;
    let table = &*SRGB_TO_LINEAR;
    // The constant color as GL keeps it, clamped to [0, 1] (it is linear: not decoded).
    let mut b = b;
    b.color = b.color.map(|c| c.clamp(0.0, 1.0));
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let Some(p) = v.color_u8(x, y, 1) else { return };
        // The source in [0, 1] (fixed-point buffers clamp it, 2.14.9), unquantized: it is
        // linear, and the buffer's precision is that of the encoded values.
        let s = [0, 1, 2, 3].map(|c| f.rgba[c][i].clamp(0.0, 1.0));
        let d8 = p[0].to_le_bytes();
        let d = [
            table[d8[0] as usize],
            table[d8[1] as usize],
            table[d8[2] as usize],
            if opaque { 1.0 } else { d8[3] as f32 / 255.0 },
        ];
        let val = encode(super::blend::blend(&b, &s, &d), opaque);
        p[0] = (p[0] & keep) | (val & !keep);
    }
}

/// The store stage for an sRGB color buffer with GL_FRAMEBUFFER_SRGB on: blending when it
/// is enabled and no logic op is (the logic op then disables blending and does nothing).
pub fn choose(blending: bool, logic_op: bool) -> Stage {
    if blending && !logic_op {
        blend
    } else {
        write
    }
}

#[cfg(test)]
mod tests {
    use super::super::{DrawState, FragmentParams};
    use super::*;
    use crate::base::geom::{Plane, Rect};
    use crate::framebuffer::view::FbPtrs;
    use crate::framebuffer::{ColorData, Framebuffer};
    use crate::gl::*;
    use crate::pixel::srgb::{linear_to_srgb_f64, srgb_to_linear_f64};
    use crate::raster::setup::{Coverage, Prim};

    fn enc8(l: f64) -> i32 {
        (linear_to_srgb_f64(l.clamp(0.0, 1.0)) * 255.0 + 0.5).floor() as i32
    }

    /// Runs `p`'s stage list over one full block of an 8x8 sRGB (or linear) RGBA8 framebuffer
    /// whose pixels hold `dst`, with source colors `src`; returns the stored words.
    fn run(p: &FragmentParams, srgb: bool, dst: &[u32; 64], src: &[[f32; 4]; 64]) -> Vec<u32> {
        let rect = Rect { x0: 0, y0: 0, x1: 8, y1: 8 };
        let prim = Prim {
            back: false,
            cov: Coverage::Rect,
            bbox: rect,
            ref_x: 0,
            ref_y: 0,
            z: Default::default(),
            persp: false,
            var_off: 0,
            nvar: 0,
            state: 0,
        };
        let planes: [Plane; 0] = [];
        let mut fb = Framebuffer::new(8, 8, ColorKind::Rgba8, 0, false, false).unwrap();
        fb.srgb = srgb;
        if let ColorData::U8(c) = &mut fb.color {
            c.copy_from_slice(dst);
        }
        let state = DrawState::new(p, &fb);
        assert!(state.fused.is_none(), "no fused stage without depth");
        let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
        let mut f = Frags::new();
        f.mask = !0;
        for (i, s) in src.iter().enumerate() {
            for (ch, v) in f.rgba.iter_mut().zip(s) {
                ch[i] = *v;
            }
        }
        // SAFETY: the only view of the framebuffer.
        let mut v = unsafe { TileView::new(FbPtrs::new(&mut fb), rect) };
        // The store is the last stage (the color stages read planes this test has none of).
        (state.stages.last().unwrap())(&ctx, &mut f, &mut v);
        match &fb.color {
            ColorData::U8(c) => c.to_vec(),
            _ => unreachable!(),
        }
    }

    #[test]
    fn writes_and_blends_match_the_f64_reference() {
        let mut rng = crate::test_rng::XorShift(0x0dd5_eed5_1234_5678);
        let blend = crate::fragment::blend::BlendState {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_a: GL_ONE,
            dst_a: GL_ZERO,
            eq_rgb: GL_FUNC_ADD,
            eq_a: GL_FUNC_ADD,
            color: [0.0; 4],
        };
        let (mut worst_w, mut worst_b) = (0, 0);
        for _ in 0..200 {
            let dst: [u32; 64] = std::array::from_fn(|_| rng.next() as u32);
            let src: [[f32; 4]; 64] =
                std::array::from_fn(|_| std::array::from_fn(|_| (rng.next() >> 40) as f32 / (1u64 << 24) as f32));
            let on = FragmentParams { framebuffer_srgb: true, ..FragmentParams::all_off() };
            let out = run(&on, true, &dst, &src);
            let blended = run(&FragmentParams { blend: Some(blend), ..on.clone() }, true, &dst, &src);
            for i in 0..64 {
                let (o, b, d) = (out[i].to_le_bytes(), blended[i].to_le_bytes(), dst[i].to_le_bytes());
                let a = src[i][3] as f64;
                for c in 0..3 {
                    worst_w = worst_w.max((o[c] as i32 - enc8(src[i][c] as f64)).abs());
                    let lin = a * src[i][c] as f64 + (1.0 - a) * srgb_to_linear_f64(d[c] as f64 / 255.0);
                    worst_b = worst_b.max((b[c] as i32 - enc8(lin)).abs());
                }
                assert_eq!(o[3] as i32, (src[i][3] * 255.0).round() as i32, "alpha is linear");
            }
            // Enable off, or a linear buffer: the ordinary store writes the values as given.
            for (p, srgb) in [(FragmentParams::all_off(), true), (on.clone(), false)] {
                let plain = run(&p, srgb, &dst, &src);
                for i in 0..64 {
                    let b = plain[i].to_le_bytes();
                    assert!((0..4).all(|c| (b[c] as f32 - src[i][c] * 255.0).abs() <= 0.5001));
                }
            }
        }
        // The write is the formula rounded; the blend adds f32 arithmetic (within one step).
        assert_eq!(worst_w, 0);
        assert!(worst_b <= 1, "blend off by {worst_b}");
    }

    #[test]
    fn the_fused_stage_is_kept_unless_srgb_applies() {
        let depth = Some(crate::fragment::stencil::DepthState { func: GL_LESS, write: true });
        let mut fb = Framebuffer::new(8, 8, ColorKind::Rgba8, 24, false, false).unwrap();
        let p = FragmentParams { depth, ..FragmentParams::all_off() };
        assert!(DrawState::new(&p, &fb).fused.is_some());
        let on = FragmentParams { framebuffer_srgb: true, ..p.clone() };
        assert!(DrawState::new(&on, &fb).fused.is_some(), "linear buffer: enable ignored");
        fb.srgb = true;
        assert!(DrawState::new(&p, &fb).fused.is_some(), "enable off: unchanged");
        assert!(DrawState::new(&on, &fb).fused.is_none());
    }
}
