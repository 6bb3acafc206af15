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
