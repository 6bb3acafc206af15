//! Color write (without blending/logic op yet): quantize to the buffer's precision and store
//! through the color mask. Works a block row (8 pixels) at a time with branch-free selects so
//! the conversion vectorizes.

use super::{FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::framebuffer::{pack_rgba8, quantize_u8, ColorKind, Framebuffer};

/// Round [0,1] floats of 8 pixels to bytes (NaN and negatives to 0).
#[inline(always)]
fn to_u8x8(c: &[f32]) -> [u32; 8] {
    let mut out = [0u32; 8];
    for i in 0..8 {
        let v = crate::framebuffer::round_even(super::clamp(c[i], 0.0, 1.0) * 255.0);
        // SAFETY: clamp maps NaN to 0 and limits to [0, 1], so v is an integer in [0, 255]; the
        // unchecked conversion (unlike `as`, which must handle NaN) vectorizes (measured:
        // the checked form made this stage scalar and twice as slow).
        out[i] = unsafe { v.to_int_unchecked::<i32>() } as u32;
    }
    out
}

#[inline(always)]
fn write_rgba8_body<const MASKED: bool, const OPAQUE: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let n = ((v.width() - f.x0) as usize).min(8);
    let m = ctx.state.color_mask;
    let keep = !pack_rgba8(
        if m[0] { 255 } else { 0 },
        if m[1] { 255 } else { 0 },
        if m[2] { 255 } else { 0 },
        if m[3] { 255 } else { 0 },
    );
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        let k = j * 8;
        let r = to_u8x8(&f.rgba[0][k..k + 8]);
        let g = to_u8x8(&f.rgba[1][k..k + 8]);
        let b = to_u8x8(&f.rgba[2][k..k + 8]);
        let a = if OPAQUE { [255u32; 8] } else { to_u8x8(&f.rgba[3][k..k + 8]) };
        let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, n) else { return };
        for (i, p) in row.iter_mut().enumerate() {
            let val = r[i] | (g[i] << 8) | (b[i] << 16) | (a[i] << 24);
            let val = if MASKED { (*p & keep) | (val & !keep) } else { val };
            *p = if rm & (1 << i) != 0 { val } else { *p };
        }
    }
}

fn write_rgba8<const MASKED: bool, const OPAQUE: bool>(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    write_rgba8_body::<MASKED, OPAQUE>(ctx, f, fb)
}

#[cfg(target_arch = "x86_64")]
/// The write in explicit AVX2 for rows wholly inside the buffer (the lane loops of
/// `write_rgba8_body` compiled to per-pixel inserts and horizontal ors there): per row the
/// bytes as `to_u8x8` computes them (maxps/minps clamp as `clamp` does, NaN to 0), packed,
/// and stored to the covered pixels with a masked store. Blocks at the right edge take the
/// generic body.
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[target_feature(enable = "avx2")]
unsafe fn write_rgba8_avx2_tf<const MASKED: bool, const OPAQUE: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use std::arch::x86_64::*;
    if v.width() - f.x0 < 8 {
        return write_rgba8_body::<MASKED, OPAQUE>(ctx, f, v);
    }
    let m = ctx.state.color_mask;
    let keep = !pack_rgba8(
        if m[0] { 255 } else { 0 },
        if m[1] { 255 } else { 0 },
        if m[2] { 255 } else { 0 },
        if m[3] { 255 } else { 0 },
    );
    let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let byte = |x: __m256| {
        let c = _mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
        let magic = _mm256_set1_ps(12_582_912.0);
        // round_even(c * 255) as to_u8x8, then an exact conversion of the integer value.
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
        // SAFETY: AVX2 (the caller's guarantee); 8-lane loads at k of the 64-element channel
        // arrays (k + 8 <= 64), and loads and masked stores of the 8 words of `row`.
        unsafe {
            let ch = |c: usize| _mm256_loadu_ps(f.rgba[c][k..].as_ptr());
            let a = if OPAQUE { _mm256_set1_epi32(255) } else { byte(ch(3)) };
            let mut val = _mm256_or_si256(
                _mm256_or_si256(byte(ch(0)), _mm256_slli_epi32::<8>(byte(ch(1)))),
                _mm256_or_si256(_mm256_slli_epi32::<16>(byte(ch(2))), _mm256_slli_epi32::<24>(a)),
            );
            let p = row.as_mut_ptr() as *mut i32;
            if MASKED {
                let old = _mm256_loadu_si256(p as *const __m256i);
                let kv = _mm256_set1_epi32(keep as i32);
                val = _mm256_or_si256(_mm256_and_si256(old, kv), _mm256_andnot_si256(kv, val));
            }
            let sel = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(rm as i32), lane_bit), lane_bit);
            _mm256_maskstore_epi32(p, sel, val);
        }
    }
}

#[cfg(target_arch = "x86_64")]
fn write_rgba8_avx2<const MASKED: bool, const OPAQUE: bool>(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { write_rgba8_avx2_tf::<MASKED, OPAQUE>(ctx, f, fb) }
}

/// 5/6/5 storage: quantized per pixel (rare format, kept simple).
fn write_565(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let m = ctx.state.color_mask;
    let keep = !pack_rgba8(if m[0] { 255 } else { 0 }, if m[1] { 255 } else { 0 }, if m[2] { 255 } else { 0 }, 0);
    let kind = v.kind();
    for i in super::bits(f.mask) {
        let q = quantize_u8(kind, [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]]);
        let val = pack_rgba8(q[0], q[1], q[2], q[3]);
        let Some(p) = v.color_u8(f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32, 1) else { return };
        p[0] = (p[0] & keep) | (val & !keep);
    }
}

fn write_f32(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let m = ctx.state.color_mask;
    // OSMesaColorClamp(GL_FALSE) leaves float results unclamped; interpolated colors are
    // within [0,1] already, so clamping matters only once blending exists.
    for i in super::bits(f.mask) {
        let Some(p) = v.color_f32(f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32, 1) else { return };
        for c in 0..4 {
            if m[c] {
                p[0][c] = f.rgba[c][i];
            }
        }
    }
}

/// The write stage for this mask and buffer.
pub fn choose(mask: [bool; 4], fb: &Framebuffer) -> Stage {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        let all = mask == [true; 4];
        match fb.kind {
            ColorKind::Rgb8 if all => return write_rgba8_avx2::<false, true>,
            ColorKind::Rgb8 => return write_rgba8_avx2::<true, true>,
            ColorKind::Rgba8 if all => return write_rgba8_avx2::<false, false>,
            ColorKind::Rgba8 => return write_rgba8_avx2::<true, false>,
            _ => {}
        }
    }
    match fb.kind {
        ColorKind::RgbaF32 => write_f32,
        ColorKind::Rgb565 => write_565,
        // Buffers without alpha store 255 there, so a destination alpha reads as 1.
        ColorKind::Rgb8 if mask == [true; 4] => write_rgba8::<false, true>,
        ColorKind::Rgb8 => write_rgba8::<true, true>,
        ColorKind::Rgba8 if mask == [true; 4] => write_rgba8::<false, false>,
        ColorKind::Rgba8 => write_rgba8::<true, false>,
    }
}
