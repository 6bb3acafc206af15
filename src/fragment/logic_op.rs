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

/// [`logic`] on 8 lanes.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn logic8(
    op: GLenum,
    s: std::arch::x86_64::__m256i,
    d: std::arch::x86_64::__m256i,
) -> std::arch::x86_64::__m256i {
    use std::arch::x86_64::*;
    let not = |x: __m256i| _mm256_xor_si256(x, _mm256_set1_epi32(-1));
    match op {
        GL_CLEAR => _mm256_setzero_si256(),
        GL_AND => _mm256_and_si256(s, d),
        GL_AND_REVERSE => _mm256_andnot_si256(d, s),
        GL_COPY => s,
        GL_AND_INVERTED => _mm256_andnot_si256(s, d),
        GL_NOOP => d,
        GL_XOR => _mm256_xor_si256(s, d),
        GL_OR => _mm256_or_si256(s, d),
        GL_NOR => not(_mm256_or_si256(s, d)),
        GL_EQUIV => not(_mm256_xor_si256(s, d)),
        GL_INVERT => not(d),
        GL_OR_REVERSE => _mm256_or_si256(s, not(d)),
        GL_COPY_INVERTED => not(s),
        GL_OR_INVERTED => _mm256_or_si256(not(s), d),
        GL_NAND => not(_mm256_and_si256(s, d)),
        _ => _mm256_set1_epi32(-1),
    }
}

/// The logic op into 8-bit RGBA / RGB buffers in explicit AVX2, a block row at a time:
/// the row's sources quantized as `quantize_u8` does (maxps/minps clamp: NaN and negatives
/// to 0; round to nearest even; alpha 255 for RGB), combined with the stored row, merged
/// through the color mask and stored to the covered pixels (the per-pixel loop of
/// `logic_write` measured 57 ms for 20 full-screen XOR layers, llvmpipe 20). Blocks cut by
/// the view's right edge, and other buffers, take `logic_write`.
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn logic_write_avx2_tf(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use crate::framebuffer::ColorKind;
    use std::arch::x86_64::*;
    let kind = v.kind();
    if v.width() - f.x0 < 8 || !matches!(kind, ColorKind::Rgba8 | ColorKind::Rgb8) {
        return logic_write(ctx, f, v);
    }
    let op = ctx.state.logic_op.expect("logic-op stage without logic op");
    let m = ctx.state.color_mask;
    let opaque = kind == ColorKind::Rgb8;
    let bits_mask = pack_rgba8(255, 255, 255, if opaque { 0 } else { 255 });
    let keep = !(pack_rgba8(
        if m[0] { 255 } else { 0 },
        if m[1] { 255 } else { 0 },
        if m[2] { 255 } else { 0 },
        if m[3] { 255 } else { 0 },
    ) & bits_mask);
    let kv = _mm256_set1_epi32(keep as i32);
    let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let byte = |x: __m256| {
        let c = _mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
        let magic = _mm256_set1_ps(12_582_912.0);
        let r = _mm256_sub_ps(_mm256_add_ps(_mm256_mul_ps(c, _mm256_set1_ps(255.0)), magic), magic);
        _mm256_cvttps_epi32(r)
    };
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        let k = j * 8;
        let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, 8) else { return };
        // SAFETY: 8-lane loads at k of the 64-entry channel arrays (k + 8 <= 64); loads and
        // masked stores of the 8 words of `row`.
        unsafe {
            let ch = |c: usize| _mm256_loadu_ps(f.rgba[c][k..].as_ptr());
            let a = if opaque { _mm256_set1_epi32(255) } else { byte(ch(3)) };
            let src = _mm256_or_si256(
                _mm256_or_si256(byte(ch(0)), _mm256_slli_epi32::<8>(byte(ch(1)))),
                _mm256_or_si256(_mm256_slli_epi32::<16>(byte(ch(2))), _mm256_slli_epi32::<24>(a)),
            );
            let p = row.as_mut_ptr() as *mut i32;
            let old = _mm256_loadu_si256(p as *const __m256i);
            let val = logic8(op, src, old);
            let out = _mm256_or_si256(_mm256_and_si256(old, kv), _mm256_andnot_si256(kv, val));
            let sel = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(rm as i32), lane_bit), lane_bit);
            _mm256_maskstore_epi32(p, sel, out);
        }
    }
}

#[cfg(target_arch = "x86_64")]
fn logic_write_avx2(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { logic_write_avx2_tf(ctx, f, v) }
}

/// The logic-op-and-write stage (explicit AVX2 where the CPU has it; same bytes).
pub fn choose() -> Stage {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        return logic_write_avx2;
    }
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

    /// The AVX2 stage writes `logic_write`'s bytes over 3000 random blocks: all 16 ops, random
    /// color masks, RGBA8, RGB8 and 5/6/5 buffers (the last two through their own rules),
    /// sources in and out of [0, 1], exact k/255 values and NaN, random coverage, and blocks
    /// cut by the view's right edge (width 61).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_matches_scalar() {
        use crate::base::geom::{Plane, Rect};
        use crate::framebuffer::view::FbPtrs;
        use crate::framebuffer::{ColorData, ColorKind, Framebuffer};
        use crate::raster::setup::{Coverage, Prim};
        if !crate::base::cpu::use_avx2() {
            eprintln!("SKIPPED logic_op avx2_matches_scalar: no AVX2 on this CPU");
            return;
        }
        let mut rng = crate::test_rng::XorShift(0x1F83_D9AB_5BE0_CD19);
        let (w, h) = (61, 64);
        let rect = Rect { x0: 0, y0: 0, x1: w, y1: h };
        let prim = Prim {
            cov: Coverage::Rect,
            bbox: rect,
            ref_x: 0,
            ref_y: 0,
            z: Default::default(),
            persp: false,
            var_off: 0,
            nvar: 0,
            state: 0,
            back: false,
        };
        let planes: [Plane; 0] = [];
        for n in 0..3000 {
            let op = GL_CLEAR + (rng.next() % 16) as GLenum;
            let mb = rng.next() % 16;
            let color_mask = [mb & 1 != 0, mb & 2 != 0, mb & 4 != 0, mb & 8 != 0 || n % 3 == 0];
            let kind = [ColorKind::Rgba8, ColorKind::Rgb8, ColorKind::Rgb565][(rng.next() % 3) as usize];
            let params = crate::fragment::FragmentParams {
                color_mask,
                logic_op: Some(op),
                ..crate::fragment::FragmentParams::all_off()
            };
            let mut a = Framebuffer::new(w, h, kind, 0, false, false).unwrap();
            if let ColorData::U8(c) = &mut a.color {
                c.iter_mut().for_each(|p| *p = rng.next() as u32);
            }
            let mut b = Framebuffer::new(w, h, kind, 0, false, false).unwrap();
            if let (ColorData::U8(x), ColorData::U8(y)) = (&a.color, &mut b.color) {
                y.copy_from_slice(x);
            }
            let state = crate::fragment::DrawState::new(&params, &a);
            let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
            let mut f = Frags::new();
            (f.x0, f.y0, f.mask) = (8 * (rng.next() % 8) as i32, 8 * (rng.next() % 8) as i32, rng.next() | rng.next());
            let lanes = (w - f.x0).min(8) as u32;
            f.mask &= 0x0101_0101_0101_0101u64 * ((1u64 << lanes) - 1);
            for c in 0..4 {
                for k in 0..64 {
                    let u = (rng.next() >> 40) as f32 / (1u64 << 24) as f32;
                    f.rgba[c][k] = match rng.next() % 16 {
                        0 => f32::NAN,
                        1 => u * 3.0 - 1.0,
                        2 => (u * 255.0).round() / 255.0,
                        3 => -0.0,
                        _ => u,
                    };
                }
            }
            let mut g = Frags::new();
            (g.x0, g.y0, g.mask, g.rgba) = (f.x0, f.y0, f.mask, f.rgba);
            // SAFETY: the only view of each framebuffer.
            let mut va = unsafe { TileView::new(FbPtrs::new(&mut a), rect) };
            logic_write_avx2(&ctx, &mut f, &mut va);
            // SAFETY: as above.
            let mut vb = unsafe { TileView::new(FbPtrs::new(&mut b), rect) };
            logic_write(&ctx, &mut g, &mut vb);
            let same = match (&a.color, &b.color) {
                (ColorData::U8(x), ColorData::U8(y)) => x[..] == y[..],
                _ => false,
            };
            assert!(same, "block {n} at ({}, {}) op {op:#x} mask {color_mask:?} {kind:?}", f.x0, f.y0);
        }
    }
}
