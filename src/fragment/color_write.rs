//! Color write (4.1.9 onwards, without blending/logic op yet): quantize to the buffer's
//! precision and store through the color mask.

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::{pack_rgba8, quantize_u8, ColorData, ColorKind, Framebuffer};

fn write_u8<const MASKED: bool>(ctx: &FragCtx, f: &mut Frags, fb: &mut Framebuffer) {
    let w = fb.width as usize;
    let base = f.y0 as usize * w + f.x0 as usize;
    let kind = fb.kind;
    let m = ctx.state.color_mask;
    let keep = !pack_rgba8(
        if m[0] { 255 } else { 0 },
        if m[1] { 255 } else { 0 },
        if m[2] { 255 } else { 0 },
        if m[3] { 255 } else { 0 },
    );
    let ColorData::U8(px) = &mut fb.color else { return };
    for i in bits(f.mask) {
        let q = quantize_u8(kind, [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]]);
        let v = pack_rgba8(q[0], q[1], q[2], q[3]);
        let p = &mut px[base + (i >> 3) * w + (i & 7)];
        *p = if MASKED { (*p & keep) | (v & !keep) } else { v };
    }
}

fn write_f32(ctx: &FragCtx, f: &mut Frags, fb: &mut Framebuffer) {
    let w = fb.width as usize;
    let base = f.y0 as usize * w + f.x0 as usize;
    let m = ctx.state.color_mask;
    let ColorData::F32(px) = &mut fb.color else { return };
    for i in bits(f.mask) {
        let p = &mut px[base + (i >> 3) * w + (i & 7)];
        for c in 0..4 {
            if m[c] {
                p[c] = f.rgba[c][i];
            }
        }
    }
}

/// The write stage for this mask and buffer.
pub fn choose(mask: [bool; 4], fb: &Framebuffer) -> Stage {
    match fb.kind {
        ColorKind::RgbaF32 => write_f32,
        _ if mask == [true; 4] => write_u8::<false>,
        _ => write_u8::<true>,
    }
}
