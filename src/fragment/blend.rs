//! Blending (4.1.8) and the color write behind it: source and destination are combined with
//! the factors and equations of glBlendFuncSeparate/glBlendEquation in f32, clamped to [0,1]
//! and rounded to nearest at the buffer's precision (exact k/255 inputs give the correctly
//! rounded 8-bit result; hardcases H20), then stored through the color mask. Float buffers
//! clamp only when OSMesaColorClamp asked for it.

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::framebuffer::{pack_rgba8, quantize_u8, unpack, ColorKind};
use crate::gl::*;

/// Blend state of a draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendState {
    pub src_rgb: GLenum,
    pub dst_rgb: GLenum,
    pub src_a: GLenum,
    pub dst_a: GLenum,
    pub eq_rgb: GLenum,
    pub eq_a: GLenum,
    pub color: [f32; 4],
}

/// The factor for channel `c` (0..3 RGB, 3 alpha).
#[inline(always)]
fn factor(f: GLenum, c: usize, s: &[f32; 4], d: &[f32; 4], k: &[f32; 4]) -> f32 {
    match f {
        GL_ZERO => 0.0,
        GL_ONE => 1.0,
        GL_SRC_COLOR => s[c],
        GL_ONE_MINUS_SRC_COLOR => 1.0 - s[c],
        GL_DST_COLOR => d[c],
        GL_ONE_MINUS_DST_COLOR => 1.0 - d[c],
        GL_SRC_ALPHA => s[3],
        GL_ONE_MINUS_SRC_ALPHA => 1.0 - s[3],
        GL_DST_ALPHA => d[3],
        GL_ONE_MINUS_DST_ALPHA => 1.0 - d[3],
        GL_CONSTANT_COLOR => k[c],
        GL_ONE_MINUS_CONSTANT_COLOR => 1.0 - k[c],
        GL_CONSTANT_ALPHA => k[3],
        GL_ONE_MINUS_CONSTANT_ALPHA => 1.0 - k[3],
        GL_SRC_ALPHA_SATURATE => {
            if c == 3 {
                1.0
            } else {
                s[3].min(1.0 - d[3])
            }
        }
        _ => 0.0,
    }
}

/// The blended color of source `s` over destination `d`.
#[inline(always)]
pub fn blend(b: &BlendState, s: &[f32; 4], d: &[f32; 4]) -> [f32; 4] {
    let mut out = [0.0; 4];
    for c in 0..4 {
        let (sf, df, eq) = if c < 3 { (b.src_rgb, b.dst_rgb, b.eq_rgb) } else { (b.src_a, b.dst_a, b.eq_a) };
        out[c] = match eq {
            GL_MIN => s[c].min(d[c]),
            GL_MAX => s[c].max(d[c]),
            _ => {
                let a = s[c] * factor(sf, c, s, d, &b.color);
                let e = d[c] * factor(df, c, s, d, &b.color);
                match eq {
                    GL_FUNC_SUBTRACT => a - e,
                    GL_FUNC_REVERSE_SUBTRACT => e - a,
                    _ => a + e,
                }
            }
        };
    }
    out
}

fn blend_write(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let b = ctx.state.blend.expect("blend stage without blend state");
    let m = ctx.state.color_mask;
    let kind = v.kind();
    let keep = !pack_rgba8(
        if m[0] { 255 } else { 0 },
        if m[1] { 255 } else { 0 },
        if m[2] { 255 } else { 0 },
        if m[3] { 255 } else { 0 },
    );
    let clamp = ctx.state.clamp_float;
    let mut b8 = b;
    let kq = quantize_u8(ColorKind::Rgba8, b.color);
    b8.color = unpack(ColorKind::Rgba8, pack_rgba8(kq[0], kq[1], kq[2], kq[3]));
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let s = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
        if let Some(p) = v.color_u8(x, y, 1) {
            // Fixed-point buffers: the source and the constant color enter at the buffer's
            // precision, as in llvmpipe (measured: a float source gives 1-LSB differences on
            // float colors like 0.3); with exact k/255 inputs this changes nothing, and the sum
            // is still rounded once.
            let sq = quantize_u8(kind, s);
            let s = unpack(kind, pack_rgba8(sq[0], sq[1], sq[2], sq[3]));
            let s = if kind == ColorKind::Rgba8 { s } else { [s[0], s[1], s[2], f.rgba[3][i]] };
            let d = unpack(kind, p[0]);
            let q = quantize_u8(kind, blend(&b8, &s, &d));
            let val = pack_rgba8(q[0], q[1], q[2], q[3]);
            p[0] = (p[0] & keep) | (val & !keep);
        } else if let Some(p) = v.color_f32(x, y, 1) {
            let mut r = blend(&b, &s, &p[0]);
            if clamp {
                r = r.map(|c| c.max(0.0).min(1.0));
            }
            for c in 0..4 {
                if m[c] {
                    p[0][c] = r[c];
                }
            }
        }
    }
}

/// The common "over" blend (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD for all channels) into
/// an RGBA8 buffer with all channels written: the same arithmetic as `blend_write`, a row of 8
/// at a time so it vectorizes.
#[inline(always)]
fn over_rgba8_body(_ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use crate::framebuffer::round_even;
    let n = ((v.width() - f.x0) as usize).min(8);
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, n) else { return };
        let k = j * 8;
        let mut out = [0u32; 8];
        for i in 0..n {
            let d = row[i].to_le_bytes();
            // Source at 8-bit precision, as in blend_write.
            let q = |c: f32| round_even(c.max(0.0).min(1.0) * 255.0) / 255.0;
            let a = q(f.rgba[3][k + i]);
            let mut px = 0u32;
            for (c, &dc) in d.iter().enumerate() {
                let s = q(f.rgba[c][k + i]);
                let dv = dc as f32 / 255.0;
                let r = (s * a + dv * (1.0 - a)).max(0.0).min(1.0);
                px |= (round_even(r * 255.0) as u32) << (8 * c);
            }
            out[i] = px;
        }
        for (i, p) in row.iter_mut().enumerate() {
            *p = if rm & (1 << i) != 0 { out[i] } else { *p };
        }
    }
}

fn over_rgba8(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    over_rgba8_body(ctx, f, v)
}

#[cfg(target_arch = "x86_64")]
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[target_feature(enable = "avx2")]
unsafe fn over_rgba8_avx2_tf(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    over_rgba8_body(ctx, f, v)
}

#[cfg(target_arch = "x86_64")]
fn over_rgba8_avx2(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { over_rgba8_avx2_tf(ctx, f, v) }
}

/// Whether `b` is the "over" blend (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD everywhere).
pub fn is_over(b: &BlendState) -> bool {
    b.src_rgb == GL_SRC_ALPHA
        && b.src_a == GL_SRC_ALPHA
        && b.dst_rgb == GL_ONE_MINUS_SRC_ALPHA
        && b.dst_a == GL_ONE_MINUS_SRC_ALPHA
        && b.eq_rgb == GL_FUNC_ADD
        && b.eq_a == GL_FUNC_ADD
}

/// The blend-and-write stage for `b` into a buffer of `kind` through `mask`.
pub fn choose(b: &BlendState, kind: ColorKind, mask: [bool; 4]) -> Stage {
    if is_over(b) && kind == ColorKind::Rgba8 && mask == [true; 4] {
        #[cfg(target_arch = "x86_64")]
        if crate::base::cpu::use_avx2() {
            return over_rgba8_avx2;
        }
        return over_rgba8;
    }
    blend_write
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(x: f32) -> u8 {
        crate::framebuffer::float_to_unorm(x, 255.0) as u8
    }

    #[test]
    fn h20_rounding_table() {
        let b = BlendState {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_a: GL_SRC_ALPHA,
            dst_a: GL_ONE_MINUS_SRC_ALPHA,
            eq_rgb: GL_FUNC_ADD,
            eq_a: GL_FUNC_ADD,
            color: [0.0; 4],
        };
        for (cs, a, cd, want) in [
            (200, 100, 50, 109),
            (255, 128, 0, 128),
            (77, 200, 77, 77),
            (255, 1, 0, 1),
            (128, 128, 128, 128),
            (254, 127, 3, 128),
        ] {
            let s = [cs as f32 / 255.0, 0.0, 0.0, a as f32 / 255.0];
            let d = [cd as f32 / 255.0, 0.0, 0.0, 1.0];
            assert_eq!(q(blend(&b, &s, &d)[0]), want, "{cs} {a} {cd}");
        }
    }

    #[test]
    fn exhaustive_src_alpha_blend_is_correctly_rounded() {
        let b = BlendState {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_a: GL_ONE,
            dst_a: GL_ZERO,
            eq_rgb: GL_FUNC_ADD,
            eq_a: GL_FUNC_ADD,
            color: [0.0; 4],
        };
        let mut wrong = 0;
        for cs in 0..256u32 {
            for a in 0..256u32 {
                for cd in [0u32, 1, 77, 128, 200, 254, 255] {
                    let x = cs * a + cd * (255 - a);
                    let t = x + 128;
                    let want = (t + (t >> 8)) >> 8;
                    let s = [cs as f32 / 255.0, 0.0, 0.0, a as f32 / 255.0];
                    let d = [cd as f32 / 255.0, 0.0, 0.0, 1.0];
                    if q(blend(&b, &s, &d)[0]) as u32 != want {
                        wrong += 1;
                    }
                }
            }
        }
        assert_eq!(wrong, 0);
    }
}
