//! Logical operation (4.1.10) and the color write behind it: with GL_COLOR_LOGIC_OP the
//! quantized source and the stored destination combine bitwise (blending is then off, as
//! the spec says). Only fixed-point buffers take logic ops; float buffers write the source.

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::framebuffer::{pack_rgba8, quantize_u8};
use crate::gl::*;

/// `op` applied to source `s` and destination `d`.
#[inline]
pub fn logic(op: GLenum, s: u32, d: u32) -> u32 {
    match op {
        GL_CLEAR => 0,
        GL_AND => s & d,
        GL_AND_REVERSE => s & !d,
        GL_COPY => s,
        GL_AND_INVERTED => !s & d,
        GL_NOOP => d,
        GL_XOR => s ^ d,
        GL_OR => s | d,
        GL_NOR => !(s | d),
        GL_EQUIV => !(s ^ d),
        GL_INVERT => !d,
        GL_OR_REVERSE => s | !d,
        GL_COPY_INVERTED => !s,
        GL_OR_INVERTED => !s | d,
        GL_NAND => !(s & d),
        _ => !0, // GL_SET
    }
}

fn logic_write(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let op = ctx.state.logic_op.expect("logic-op stage without logic op");
    let m = ctx.state.color_mask;
    let kind = v.kind();
    // Channels without storage (alpha of RGB buffers) keep their stored 255.
    let bits_mask = pack_rgba8(255, 255, 255, if kind.bits()[3] > 0 { 255 } else { 0 });
    let keep = !(pack_rgba8(
        if m[0] { 255 } else { 0 },
        if m[1] { 255 } else { 0 },
        if m[2] { 255 } else { 0 },
        if m[3] { 255 } else { 0 },
    ) & bits_mask);
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let s = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
        if let Some(p) = v.color_u8(x, y, 1) {
            let q = quantize_u8(kind, s);
            let mut val = logic(op, pack_rgba8(q[0], q[1], q[2], q[3]), p[0]);
            if kind == crate::framebuffer::ColorKind::Rgb565 {
                // Keep the stored values exact 5/6/5 expansions.
                let b = val.to_le_bytes();
                let e = |v: u8, bits: u32| {
                    let t = (v as u32) >> (8 - bits);
                    ((t << (8 - bits)) | (t >> (2 * bits - 8))) as u8
                };
                val = pack_rgba8(e(b[0], 5), e(b[1], 6), e(b[2], 5), 255);
            }
            p[0] = (p[0] & keep) | (val & !keep);
        } else if let Some(p) = v.color_f32(x, y, 1) {
            for c in 0..4 {
                if m[c] {
                    p[0][c] = s[c];
                }
            }
        }
    }
}

/// The logic-op-and-write stage.
pub fn choose() -> Stage {
    logic_write
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_sixteen_ops() {
        let (s, d) = (0b1100u32, 0b1010u32);
        let want = [
            (GL_CLEAR, 0),
            (GL_AND, 0b1000),
            (GL_AND_REVERSE, 0b0100),
            (GL_COPY, 0b1100),
            (GL_AND_INVERTED, 0b0010),
            (GL_NOOP, 0b1010),
            (GL_XOR, 0b0110),
            (GL_OR, 0b1110),
        ];
        for (op, w) in want {
            assert_eq!(logic(op, s, d) & 0xF, w, "{op:#x}");
        }
        for (op, w) in [(GL_NOR, 0b0001), (GL_EQUIV, 0b1001), (GL_INVERT, 0b0101), (GL_OR_REVERSE, 0b1101)] {
            assert_eq!(logic(op, s, d) & 0xF, w, "{op:#x}");
        }
        for (op, w) in [(GL_COPY_INVERTED, 0b0011), (GL_OR_INVERTED, 0b1011), (GL_NAND, 0b0111), (GL_SET, 0b1111)] {
            assert_eq!(logic(op, s, d) & 0xF, w, "{op:#x}");
        }
    }
}
