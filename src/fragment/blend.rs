//! Blending (4.1.8) and the color write behind it: source and destination are combined with
//! the factors and equations of glBlendFuncSeparate/glBlendEquation in f32, clamped to \[0,1\]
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

/// The row loop of the integer AVX2 blend stages: for each covered row of the block, `op` maps
/// the row's 8 source colors (f32 lanes, one vector per channel) and its 8 destination words
/// to the 8 words to store, which are written at the covered pixels only. Inlined into each
/// stage's AVX2 body (its caller must have AVX2, and the block must lie inside the view).
/// The over and general stages keep loops of their own: the over stage measured 14% slower
/// through this one.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn rgba8_rows(
    f: &Frags,
    v: &mut TileView,
    op: impl Fn([std::arch::x86_64::__m256; 4], std::arch::x86_64::__m256i) -> std::arch::x86_64::__m256i,
) {
    use std::arch::x86_64::*;
    // SAFETY: AVX2 (every caller is an AVX2 stage body); f.rgba[c] has 64 floats and o + 8 <=
    // 64; `row` has 8 words and only the covered pixels are written.
    unsafe {
        let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
        for j in 0..8 {
            let rm = (f.mask >> (8 * j)) as u8;
            if rm == 0 {
                continue;
            }
            let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, 8) else { return };
            let o = j * 8;
            let src = [0, 1, 2, 3].map(|c| _mm256_loadu_ps(f.rgba[c].as_ptr().add(o)));
            let dw = _mm256_loadu_si256(row.as_ptr() as *const __m256i);
            let out = op(src, dw);
            let sel = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(rm as i32), lane_bit), lane_bit);
            _mm256_maskstore_epi32(row.as_mut_ptr() as *mut i32, sel, out);
        }
    }
}

/// `blend_write` into an RGBA8 buffer in explicit AVX2, a row of eight pixels per operation:
/// every factor, equation and conversion is the scalar path's, lane by lane (the factor and
/// equation are matched once per row and channel instead of per pixel; the clamps are
/// max/min against constants, which map NaN to 0 as `float_to_unorm` does; rounding to even
/// is cvtps2dq; products and sums stay separate, as Rust keeps them). Blocks reaching past the
/// view's right edge take the scalar path. Measured: an ONE, ONE full-screen blend had been 12
/// times the time of the over blend (per-pixel matches and bounds checks).
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn blend_write_rgba8_avx2_tf(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use std::arch::x86_64::*;
    if v.width() - f.x0 < 8 || v.kind() != ColorKind::Rgba8 {
        return blend_write(ctx, f, v);
    }
    let b = ctx.state.blend.expect("blend stage without blend state");
    let m = ctx.state.color_mask;
    let keep = !pack_rgba8(
        if m[0] { 255 } else { 0 },
        if m[1] { 255 } else { 0 },
        if m[2] { 255 } else { 0 },
        if m[3] { 255 } else { 0 },
    );
    // The constant color at the buffer's precision, as blend_write's b8.
    let kq = quantize_u8(ColorKind::Rgba8, b.color);
    let k = unpack(ColorKind::Rgba8, pack_rgba8(kq[0], kq[1], kq[2], kq[3])).map(|x| _mm256_set1_ps(x));
    let (zero, one, s255) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0), _mm256_set1_ps(255.0));
    let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let byte_mask = _mm256_set1_epi32(0xFF);
    let keepv = _mm256_set1_epi32(keep as i32);
    // float_to_unorm(c, 255) as an integer per lane.
    let unorm = |c: __m256| _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(c, zero), one), s255));
    let factor = |fac: GLenum, c: usize, s: &[__m256; 4], d: &[__m256; 4]| match fac {
        GL_ZERO => zero,
        GL_ONE => one,
        GL_SRC_COLOR => s[c],
        GL_ONE_MINUS_SRC_COLOR => _mm256_sub_ps(one, s[c]),
        GL_DST_COLOR => d[c],
        GL_ONE_MINUS_DST_COLOR => _mm256_sub_ps(one, d[c]),
        GL_SRC_ALPHA => s[3],
        GL_ONE_MINUS_SRC_ALPHA => _mm256_sub_ps(one, s[3]),
        GL_DST_ALPHA => d[3],
        GL_ONE_MINUS_DST_ALPHA => _mm256_sub_ps(one, d[3]),
        GL_CONSTANT_COLOR => k[c],
        GL_ONE_MINUS_CONSTANT_COLOR => _mm256_sub_ps(one, k[c]),
        GL_CONSTANT_ALPHA => k[3],
        GL_ONE_MINUS_CONSTANT_ALPHA => _mm256_sub_ps(one, k[3]),
        GL_SRC_ALPHA_SATURATE if c == 3 => one,
        GL_SRC_ALPHA_SATURATE => _mm256_min_ps(s[3], _mm256_sub_ps(one, d[3])),
        _ => zero,
    };
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, 8) else { return };
        let o = j * 8;
        // SAFETY: f.rgba[c] has 64 floats, o + 8 <= 64; `row` has 8 words.
        let (src, dw) = unsafe {
            (
                [0, 1, 2, 3].map(|c| _mm256_loadu_ps(f.rgba[c].as_ptr().add(o))),
                _mm256_loadu_si256(row.as_ptr() as *const __m256i),
            )
        };
        let s = src.map(|c| _mm256_div_ps(_mm256_cvtepi32_ps(unorm(c)), s255));
        let d = [0, 1, 2, 3].map(|c| {
            let byte = _mm256_and_si256(_mm256_srlv_epi32(dw, _mm256_set1_epi32(8 * c)), byte_mask);
            _mm256_div_ps(_mm256_cvtepi32_ps(byte), s255)
        });
        let mut out = _mm256_setzero_si256();
        for c in 0..4 {
            let (sf, df, eq) = if c < 3 { (b.src_rgb, b.dst_rgb, b.eq_rgb) } else { (b.src_a, b.dst_a, b.eq_a) };
            let r = match eq {
                GL_MIN => _mm256_min_ps(s[c], d[c]),
                GL_MAX => _mm256_max_ps(s[c], d[c]),
                _ => {
                    let a = _mm256_mul_ps(s[c], factor(sf, c, &s, &d));
                    let e = _mm256_mul_ps(d[c], factor(df, c, &s, &d));
                    match eq {
                        GL_FUNC_SUBTRACT => _mm256_sub_ps(a, e),
                        GL_FUNC_REVERSE_SUBTRACT => _mm256_sub_ps(e, a),
                        _ => _mm256_add_ps(a, e),
                    }
                }
            };
            out = _mm256_or_si256(out, _mm256_sllv_epi32(unorm(r), _mm256_set1_epi32(8 * c as i32)));
        }
        let out = _mm256_or_si256(_mm256_and_si256(dw, keepv), _mm256_andnot_si256(keepv, out));
        let sel = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(rm as i32), lane_bit), lane_bit);
        // SAFETY: an 8-word row; only the covered pixels are written.
        unsafe { _mm256_maskstore_epi32(row.as_mut_ptr() as *mut i32, sel, out) };
    }
}

#[cfg(target_arch = "x86_64")]
fn blend_write_rgba8_avx2(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { blend_write_rgba8_avx2_tf(ctx, f, v) }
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

/// `over_rgba8_body` in explicit AVX2, eight pixels of a row per operation, with the same
/// operations lane by lane: the clamps are max/min against constants (NaN becomes 0, as
/// Rust's max/min with a constant give), rounding to even is roundps / cvtps2dq, products and
/// sums are separate (Rust does not contract them into FMAs either). Blocks reaching past the
/// tile's right edge take the scalar body. The compiler did not vectorize the scalar body
/// (a channel loop inside the pixel loop, with divisions): measured, a blended, fogged
/// full-screen draw without the depth test spent three quarters of its time there.
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn over_rgba8_avx2_tf(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use std::arch::x86_64::*;
    if v.width() - f.x0 < 8 {
        return over_rgba8_body(ctx, f, v);
    }
    let (zero, one, s255) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0), _mm256_set1_ps(255.0));
    let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let byte_mask = _mm256_set1_epi32(0xFF);
    // q(c) of the scalar body: the source at 8-bit precision.
    let q = |x: __m256| {
        let x = _mm256_min_ps(_mm256_max_ps(x, zero), one);
        _mm256_div_ps(
            _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(_mm256_mul_ps(x, s255)),
            s255,
        )
    };
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, 8) else { return };
        let k = j * 8;
        // SAFETY: f.rgba[c] has 64 floats, k + 8 <= 64; `row` has 8 words.
        let (src, d) = unsafe {
            (
                [0, 1, 2, 3].map(|c| _mm256_loadu_ps(f.rgba[c].as_ptr().add(k))),
                _mm256_loadu_si256(row.as_ptr() as *const __m256i),
            )
        };
        let a = q(src[3]);
        let na = _mm256_sub_ps(one, a);
        let mut out = _mm256_setzero_si256();
        for (c, &sc) in src.iter().enumerate() {
            let s = if c == 3 { a } else { q(sc) };
            let dc = match c {
                0 => _mm256_and_si256(d, byte_mask),
                1 => _mm256_and_si256(_mm256_srli_epi32::<8>(d), byte_mask),
                2 => _mm256_and_si256(_mm256_srli_epi32::<16>(d), byte_mask),
                _ => _mm256_srli_epi32::<24>(d),
            };
            let dv = _mm256_div_ps(_mm256_cvtepi32_ps(dc), s255);
            let r = _mm256_add_ps(_mm256_mul_ps(s, a), _mm256_mul_ps(dv, na));
            let r = _mm256_min_ps(_mm256_max_ps(r, zero), one);
            let b = _mm256_cvtps_epi32(_mm256_mul_ps(r, s255));
            out = _mm256_or_si256(out, _mm256_sllv_epi32(b, _mm256_set1_epi32(8 * c as i32)));
        }
        let sel = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(rm as i32), lane_bit), lane_bit);
        // SAFETY: an 8-word row; only the covered pixels are written.
        unsafe { _mm256_maskstore_epi32(row.as_mut_ptr() as *mut i32, sel, out) };
    }
}

#[cfg(target_arch = "x86_64")]
fn over_rgba8_avx2(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { over_rgba8_avx2_tf(ctx, f, v) }
}

/// The additive blend (ONE, ONE, FUNC_ADD for all channels: glow, particles, light
/// accumulation) into an RGBA8 buffer with all channels written, in integers: the source at
/// 8-bit precision plus the destination, saturated. This is `blend_write`'s result exactly:
/// there s/255 + d/255 (f32) times 255 is within 1e-4 of the integer s + d <= 510, which
/// rounds to it, and the clamp to 1 is the saturation at 255.
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn add_rgba8_avx2_tf(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use std::arch::x86_64::*;
    if v.width() - f.x0 < 8 {
        return blend_write(ctx, f, v);
    }
    // SAFETY: AVX2 (this function's contract).
    rgba8_rows(f, v, |src, dw| unsafe { _mm256_adds_epu8(pack_unorm8(src), dw) });
}

/// The modulating blend (DST_COLOR, ZERO, FUNC_ADD for all channels: multi-pass light
/// maps, shadows darkening what is drawn) into an RGBA8 buffer with all channels written, in
/// integers: the source at 8-bit precision s times the destination d, divided by 255 and
/// rounded to nearest. This is `blend_write`'s result exactly: its f32 s/255 * d/255 * 255
/// is within 1e-4 of s d / 255, whose fraction k/255 is never within 0.0019 of a half, so
/// both round to the same integer (`modulate_is_blend_write_exactly` checks all 65536 pairs).
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn modulate_rgba8_avx2_tf(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use std::arch::x86_64::*;
    if v.width() - f.x0 < 8 {
        return blend_write(ctx, f, v);
    }
    let zero = _mm256_setzero_si256();
    let half = _mm256_set1_epi16(128);
    // round(x / 255) for x = s d <= 65025: t = x + 128, (t + t / 256) / 256.
    let div255 = |x: __m256i| {
        let t = _mm256_add_epi16(x, half);
        _mm256_srli_epi16::<8>(_mm256_add_epi16(t, _mm256_srli_epi16::<8>(t)))
    };
    rgba8_rows(f, v, |src, dw| {
        // SAFETY: AVX2 (this function's contract).
        let sw = unsafe { pack_unorm8(src) };
        // Bytes widened to 16 bits within each 128-bit lane; packus undoes the same split.
        let lo = div255(_mm256_mullo_epi16(_mm256_unpacklo_epi8(sw, zero), _mm256_unpacklo_epi8(dw, zero)));
        let hi = div255(_mm256_mullo_epi16(_mm256_unpackhi_epi8(sw, zero), _mm256_unpackhi_epi8(dw, zero)));
        _mm256_packus_epi16(lo, hi)
    });
}

#[cfg(target_arch = "x86_64")]
fn modulate_rgba8_avx2(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { modulate_rgba8_avx2_tf(ctx, f, v) }
}

/// Whether `b` is the modulating blend (DST_COLOR, ZERO, FUNC_ADD everywhere).
pub fn is_modulate(b: &BlendState) -> bool {
    adds_with(b, GL_DST_COLOR, GL_ZERO)
}

/// Eight RGBA colors as RGBA8 words: each channel `float_to_unorm(c, 255)` (clamped to
/// [0, 1], NaN to 0, as max/min against constants give; rounded to even by cvtps2dq).
///
/// # Safety
/// The CPU supports AVX2.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn pack_unorm8(c: [std::arch::x86_64::__m256; 4]) -> std::arch::x86_64::__m256i {
    use std::arch::x86_64::*;
    let (zero, one, s255) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0), _mm256_set1_ps(255.0));
    let unorm = |c: __m256| _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(c, zero), one), s255));
    _mm256_or_si256(
        _mm256_or_si256(unorm(c[0]), _mm256_slli_epi32::<8>(unorm(c[1]))),
        _mm256_or_si256(_mm256_slli_epi32::<16>(unorm(c[2])), _mm256_slli_epi32::<24>(unorm(c[3]))),
    )
}

#[cfg(target_arch = "x86_64")]
fn add_rgba8_avx2(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { add_rgba8_avx2_tf(ctx, f, v) }
}

/// Whether `b` is the additive blend (ONE, ONE, FUNC_ADD everywhere).
pub fn is_add(b: &BlendState) -> bool {
    adds_with(b, GL_ONE, GL_ONE)
}

/// Whether `b` is FUNC_ADD with source factor `src` and destination factor `dst` for color
/// and alpha alike (the blends with stages of their own).
fn adds_with(b: &BlendState, src: GLenum, dst: GLenum) -> bool {
    b.src_rgb == src
        && b.src_a == src
        && b.dst_rgb == dst
        && b.dst_a == dst
        && b.eq_rgb == GL_FUNC_ADD
        && b.eq_a == GL_FUNC_ADD
}

/// Whether `b` is the "over" blend (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD everywhere).
pub fn is_over(b: &BlendState) -> bool {
    adds_with(b, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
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
    #[cfg(target_arch = "x86_64")]
    if kind == ColorKind::Rgba8 && crate::base::cpu::use_avx2() {
        if is_add(b) && mask == [true; 4] {
            return add_rgba8_avx2;
        }
        if is_modulate(b) && mask == [true; 4] {
            return modulate_rgba8_avx2;
        }
        return blend_write_rgba8_avx2;
    }
    blend_write
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FUNC_ADD with the factors `src`, `dst` for color and alpha alike.
    fn same_for_all(src: GLenum, dst: GLenum) -> BlendState {
        BlendState {
            src_rgb: src,
            dst_rgb: dst,
            src_a: src,
            dst_a: dst,
            eq_rgb: GL_FUNC_ADD,
            eq_a: GL_FUNC_ADD,
            color: [0.0; 4],
        }
    }

    /// Runs stages `a` and `b` on copies of a random framebuffer over 2000 random blocks
    /// (sources in and out of [0, 1], exact k/255 values and NaN; random coverage; blocks cut by
    /// the view's right edge, width 61) under the blend state `pick` gives per block, and
    /// asserts identical bytes.
    #[cfg(target_arch = "x86_64")]
    fn same_bytes(
        a_stage: Stage,
        b_stage: Stage,
        pick: &mut dyn FnMut(&mut crate::test_rng::XorShift) -> (BlendState, [bool; 4]),
    ) {
        use crate::base::geom::{Plane, Rect};
        use crate::framebuffer::view::FbPtrs;
        use crate::framebuffer::{ColorData, Framebuffer};
        use crate::raster::setup::{Coverage, Prim};
        let mut rng = crate::test_rng::XorShift(0x51ED_2701_A3C4_9B15);
        let (w, h) = (61, 64);
        let rect = Rect { x0: 0, y0: 0, x1: w, y1: h };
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
        for n in 0..2000 {
            let (blend, color_mask) = pick(&mut rng);
            let params = super::super::FragmentParams {
                color_mask,
                blend: Some(blend),
                ..super::super::FragmentParams::all_off()
            };
            let mut a = Framebuffer::new(w, h, ColorKind::Rgba8, 0, false, false).unwrap();
            let state = super::super::DrawState::new(&params, &a);
            let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
            if let ColorData::U8(c) = &mut a.color {
                c.iter_mut().for_each(|p| *p = rng.next() as u32);
            }
            let mut b = Framebuffer::new(w, h, ColorKind::Rgba8, 0, false, false).unwrap();
            b.color = match &a.color {
                ColorData::U8(c) => ColorData::U8(c.clone()),
                _ => unreachable!(),
            };
            let mut f = Frags::new();
            (f.x0, f.y0, f.mask) = (8 * (rng.next() % 8) as i32, 8 * (rng.next() % 8) as i32, rng.next() & rng.next());
            // Coverage stays inside the view, as the rasterizer's does.
            let lanes = (w - f.x0).min(8) as u32;
            f.mask &= 0x0101_0101_0101_0101u64 * ((1u64 << lanes) - 1);
            for c in 0..4 {
                for k in 0..64 {
                    let u = (rng.next() >> 40) as f32 / (1u64 << 24) as f32;
                    f.rgba[c][k] = match rng.next() % 16 {
                        0 => f32::NAN,
                        1 => u * 3.0 - 1.0,
                        2 => (u * 255.0).round() / 255.0,
                        _ => u,
                    };
                }
            }
            let mut g = Frags::new();
            (g.x0, g.y0, g.mask, g.rgba) = (f.x0, f.y0, f.mask, f.rgba);
            // SAFETY: the only view of each framebuffer.
            let mut va = unsafe { TileView::new(FbPtrs::new(&mut a), rect) };
            a_stage(&ctx, &mut f, &mut va);
            // SAFETY: as above.
            let mut vb = unsafe { TileView::new(FbPtrs::new(&mut b), rect) };
            b_stage(&ctx, &mut g, &mut vb);
            let same = match (&a.color, &b.color) {
                (ColorData::U8(x), ColorData::U8(y)) => x.to_vec() == y.to_vec(),
                _ => false,
            };
            assert!(same, "block {n} at ({}, {}) with {blend:?} mask {color_mask:?}", f.x0, f.y0);
        }
    }

    /// The AVX2 over stage writes the scalar body's bytes.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn over_avx2_matches_scalar() {
        if !crate::base::cpu::use_avx2() {
            eprintln!("SKIPPED over_avx2_matches_scalar: no AVX2 on this CPU");
            return;
        }
        let over = same_for_all(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        same_bytes(over_rgba8_avx2, over_rgba8, &mut |_| (over, [true; 4]));
    }

    /// The integer additive stage writes blend_write's bytes.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn add_avx2_matches_scalar() {
        if !crate::base::cpu::use_avx2() {
            eprintln!("SKIPPED add_avx2_matches_scalar: no AVX2 on this CPU");
            return;
        }
        let add = same_for_all(GL_ONE, GL_ONE);
        assert!(is_add(&add));
        same_bytes(add_rgba8_avx2, blend_write, &mut |_| (add, [true; 4]));
    }

    /// The modulating stage writes blend_write's bytes.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn modulate_avx2_matches_scalar() {
        if !crate::base::cpu::use_avx2() {
            eprintln!("SKIPPED modulate_avx2_matches_scalar: no AVX2 on this CPU");
            return;
        }
        let m = same_for_all(GL_DST_COLOR, GL_ZERO);
        assert!(is_modulate(&m));
        same_bytes(modulate_rgba8_avx2, blend_write, &mut |_| (m, [true; 4]));
    }

    /// The integer modulation equals the f32 blend of every pair of 8-bit source and
    /// destination values.
    #[test]
    fn modulate_is_blend_write_exactly() {
        let m = same_for_all(GL_DST_COLOR, GL_ZERO);
        for s in 0..=255u32 {
            for d in 0..=255u32 {
                let (sf, df) = ([s as f32 / 255.0; 4], [d as f32 / 255.0; 4]);
                let want = quantize_u8(ColorKind::Rgba8, blend(&m, &sf, &df))[0] as u32;
                let t = s * d + 128;
                assert_eq!((t + (t >> 8)) >> 8, want, "{s} * {d}");
            }
        }
    }

    /// The general AVX2 blend writes blend_write's bytes for random factors (all 15),
    /// equations (all 5), constant colors and color masks.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn general_blend_avx2_matches_scalar() {
        if !crate::base::cpu::use_avx2() {
            eprintln!("SKIPPED general_blend_avx2_matches_scalar: no AVX2 on this CPU");
            return;
        }
        const F: [GLenum; 15] = [
            GL_ZERO,
            GL_ONE,
            GL_SRC_COLOR,
            GL_ONE_MINUS_SRC_COLOR,
            GL_DST_COLOR,
            GL_ONE_MINUS_DST_COLOR,
            GL_SRC_ALPHA,
            GL_ONE_MINUS_SRC_ALPHA,
            GL_DST_ALPHA,
            GL_ONE_MINUS_DST_ALPHA,
            GL_CONSTANT_COLOR,
            GL_ONE_MINUS_CONSTANT_COLOR,
            GL_CONSTANT_ALPHA,
            GL_ONE_MINUS_CONSTANT_ALPHA,
            GL_SRC_ALPHA_SATURATE,
        ];
        const E: [GLenum; 5] = [GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX];
        same_bytes(blend_write_rgba8_avx2, blend_write, &mut |rng| {
            let mut pick = |n: usize| (rng.next() % n as u64) as usize;
            let b = BlendState {
                src_rgb: F[pick(15)],
                dst_rgb: F[pick(15)],
                src_a: F[pick(15)],
                dst_a: F[pick(15)],
                eq_rgb: E[pick(5)],
                eq_a: E[pick(5)],
                color: [0, 1, 2, 3].map(|_| pick(1000) as f32 / 700.0 - 0.2),
            };
            let m = pick(16);
            (b, [m & 1 != 0, m & 2 != 0, m & 4 != 0, m & 8 != 0])
        });
    }

    fn q(x: f32) -> u8 {
        crate::framebuffer::float_to_unorm(x, 255.0) as u8
    }

    #[test]
    fn h20_rounding_table() {
        let b = same_for_all(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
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
