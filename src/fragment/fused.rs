//! The fused fill stage: the commonest state combination in one pass over a block, a row of
//! 8 fragments at a time, instead of the stage list's depth, shade, fog and write stages
//! each walking the block. Chosen by [`super::DrawState::new`] for exactly this state:
//! depth test LESS or LEQUAL with depth write into a 24- or 32-bit buffer, no stencil, alpha
//! test, texture, color sum, antialiasing, logic op or occlusion query, all channels written
//! to an RGBA8 (or RGB8 without blending) buffer, optionally blending SRC_ALPHA /
//! ONE_MINUS_SRC_ALPHA (FUNC_ADD) and linear per-fragment fog.
//!
//! Every value is computed with the same operations in the same order as the stages it
//! replaces (`depth::test_fmt`, `shade::affine`, `fog::apply`, `blend::over_rgba8_body`,
//! `color_write::write_rgba8_body`), so the result is bit-identical; the unit test below
//! compares the two on random blocks. Perspective primitives divide by the interpolated 1/w
//! as `shade::perspective` and `fog::apply` do. Blocks that reach past the framebuffer's
//! right edge run the general stage list.

use super::depth::{Cmp, Lequal, Less};
use super::{clamp, clamp64, FragCtx, Frags, Stage};
use crate::framebuffer::round_even;
use crate::framebuffer::view::{Block8, DepthRow, TileView};
use crate::gl::*;

/// Round [0,1] floats of 8 pixels to bytes, as `color_write::to_u8x8`.
#[inline(always)]
fn to_u8(c: f32) -> u32 {
    let v = round_even(c.max(0.0).min(1.0) * 255.0);
    // SAFETY: clamp maps NaN to 0 and limits to [0, 1], so v is an integer in [0, 255].
    (unsafe { v.to_int_unchecked::<i32>() }) as u32
}

// Lanes are indexed across several arrays, in the form the compiler vectorizes.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn body<C: Cmp, const D32: bool, const BLEND: bool, const FOG: bool, const OPAQUE: bool, const PERSP: bool>(
    ctx: &FragCtx,
    f: &mut Frags,
    v: &mut TileView,
) {
    let z = &ctx.prim.z;
    let zbase = z.a0 + z.dx * (f.x0 - ctx.prim.ref_x) as f64 + z.dy * (f.y0 - ctx.prim.ref_y) as f64;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    // Perspective primitives: plane 0 is 1/w and the attribute planes (a/w) follow it.
    let off = PERSP as usize;
    let pl = [&ctx.planes[off], &ctx.planes[off + 1], &ctx.planes[off + 2], &ctx.planes[off + 3]];
    let cbase = pl.map(|p| p.a0 + p.dx * bx + p.dy * by);
    let q = if PERSP { ctx.planes[0] } else { crate::base::geom::Plane::default() };
    let qbase = q.a0 + q.dx * bx + q.dy * by;
    let fp = if FOG { ctx.planes[off + ctx.state.fog_var] } else { crate::base::geom::Plane::default() };
    let fbase = fp.a0 + fp.dx * bx + fp.dy * by;
    let (fend, fden, fcol) = match ctx.state.fog {
        Some(fs) => (fs.params.end, fs.params.end - fs.params.start, fs.color),
        None => (0.0, 1.0, [0.0; 4]),
    };
    // The block's depth rows are all read before any is written, and the color rows the
    // same: rows are 4 KiB apart in a 1024-wide buffer, and a load behind a store to the
    // same address modulo 4096 waits for it (measured: the row-by-row order stalled there).
    let mut old = [[0u32; 8]; 8];
    for j in 0..8 {
        if (f.mask >> (8 * j)) as u8 == 0 {
            continue;
        }
        match v.depth(f.x0, f.y0 + j as i32, 8) {
            Some(DepthRow::D24(r)) | Some(DepthRow::D32(r)) => old[j].copy_from_slice(r),
            _ => unreachable!("fused stage without a 24/32-bit depth buffer"),
        }
    }
    let mut passes = [0u8; 8];
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        // Depth, as depth::test_fmt.
        let row_z = zbase + z.dy * j as f64;
        let mut zs = [0u32; 8];
        for (i, out) in zs.iter_mut().enumerate() {
            let zz = clamp64(row_z + z.dx * i as f64, z.min, z.max) + 0.5;
            *out = if D32 {
                zz as u32
            } else {
                // SAFETY: setup guarantees 0 <= z.min <= z.max <= 2^24 - 1 (finite), and
                // max/min map NaN to z.min, so zz is finite and below 2^31.
                unsafe { zz.to_int_unchecked::<i32>() as u32 }
            };
        }
        let r = &mut old[j];
        // All-ones lanes where the fragment passes, then their bits gathered at once (a bit
        // or-ed in per lane compiled to an extract per lane).
        let mut ok = [0u32; 8];
        for i in 0..8 {
            ok[i] = ((((rm as u32) >> i) & 1 != 0) & C::pass(zs[i], r[i])) as u32;
            ok[i] = ok[i].wrapping_neg();
            r[i] = (zs[i] & ok[i]) | (r[i] & !ok[i]);
        }
        passes[j] = super::lane_bits(&ok);
    }
    let mut mask = 0u64;
    for j in 0..8 {
        if passes[j] == 0 {
            continue;
        }
        mask |= (passes[j] as u64) << (8 * j);
        match v.depth(f.x0, f.y0 + j as i32, 8) {
            Some(DepthRow::D24(r)) | Some(DepthRow::D32(r)) => r.copy_from_slice(&old[j]),
            _ => unreachable!("fused stage without a 24/32-bit depth buffer"),
        }
    }
    f.mask = mask;
    let mut dst = [[0u32; 8]; 8];
    for j in 0..8 {
        if passes[j] == 0 || !BLEND && passes[j] == 0xFF {
            continue;
        }
        let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, 8) else { return };
        dst[j].copy_from_slice(row);
    }
    for j in 0..8 {
        let pass = passes[j];
        if pass == 0 {
            continue;
        }
        // Color, as shade::affine (shade::perspective: times w = 1 / (1/w)).
        let mut w = [1f32; 8];
        if PERSP {
            let row = qbase + q.dy * j as f32;
            for (i, o) in w.iter_mut().enumerate() {
                *o = 1.0 / (row + q.dx * i as f32);
            }
        }
        let mut c = [[0f32; 8]; 4];
        for (ch, out) in c.iter_mut().enumerate() {
            let p = pl[ch];
            let row = cbase[ch] + p.dy * j as f32;
            for (i, o) in out.iter_mut().enumerate() {
                let x = row + p.dx * i as f32;
                let x = if PERSP { x * w[i] } else { x };
                // Both forms are the same value (see `clamp`); which one vectorizes better
                // with the code after it was measured (instruction counts).
                *o = if BLEND || FOG { x.max(p.min).min(p.max) } else { clamp(x, p.min, p.max) };
            }
        }
        if FOG {
            // As fog::apply with a linear, per-fragment factor (FogParams::factor), in lane
            // loops with the clamp as selects: t >= 1 or NaN gives 1, then t <= 0 gives 0.
            let mut t = [0f32; 8];
            for i in 0..8 {
                let mut d = fbase + fp.dx * i as f32 + fp.dy * j as f32;
                if PERSP {
                    d /= qbase + q.dx * i as f32 + q.dy * j as f32;
                }
                let d = d.max(fp.min).min(fp.max);
                let x = (fend - d) / fden;
                let x = if (x >= 1.0) | x.is_nan() { 1.0 } else { x };
                t[i] = if x > 0.0 { x } else { 0.0 };
            }
            for ch in 0..3 {
                for i in 0..8 {
                    c[ch][i] = t[i] * c[ch][i] + (1.0 - t[i]) * fcol[ch];
                }
            }
        }
        let d = &dst[j];
        let mut out = [0u32; 8];
        if BLEND {
            // As blend::over_rgba8_body, a channel at a time over the 8 lanes.
            let q = |x: f32| round_even(x.max(0.0).min(1.0) * 255.0) / 255.0;
            let mut a = [0f32; 8];
            for i in 0..8 {
                a[i] = q(c[3][i]);
            }
            for ch in 0..4 {
                for i in 0..8 {
                    let s = q(c[ch][i]);
                    let dv = ((d[i] >> (8 * ch)) & 0xFF) as f32 / 255.0;
                    let r = (s * a[i] + dv * (1.0 - a[i])).max(0.0).min(1.0);
                    out[i] |= to_u8(r) << (8 * ch);
                }
            }
        } else {
            // As color_write::write_rgba8_body with every channel written.
            for i in 0..8 {
                let a = if OPAQUE { 255 } else { to_u8(c[3][i]) };
                out[i] = to_u8(c[0][i]) | (to_u8(c[1][i]) << 8) | (to_u8(c[2][i]) << 16) | (a << 24);
            }
        }
        if pass != 0xFF {
            // Branch-free select (an all-ones lane for each passing fragment).
            for i in 0..8 {
                let m = (((pass >> i) & 1) as u32).wrapping_neg();
                out[i] = (out[i] & m) | (d[i] & !m);
            }
        }
        let Some(row) = v.color_u8(f.x0, f.y0 + j as i32, 8) else { return };
        row.copy_from_slice(&out);
    }
}

#[inline(always)]
fn entry<C: Cmp, const D32: bool, const BLEND: bool, const FOG: bool, const OPAQUE: bool>(
    ctx: &FragCtx,
    f: &mut Frags,
    v: &mut TileView,
) {
    if ctx.prim.persp {
        body::<C, D32, BLEND, FOG, OPAQUE, true>(ctx, f, v)
    } else {
        body::<C, D32, BLEND, FOG, OPAQUE, false>(ctx, f, v)
    }
}

fn stage<C: Cmp, const D32: bool, const BLEND: bool, const FOG: bool, const OPAQUE: bool>(
    ctx: &FragCtx,
    f: &mut Frags,
    v: &mut TileView,
) {
    entry::<C, D32, BLEND, FOG, OPAQUE>(ctx, f, v)
}

#[cfg(target_arch = "x86_64")]
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[target_feature(enable = "avx2")]
unsafe fn stage_avx2_tf<C: Cmp, const D32: bool, const BLEND: bool, const FOG: bool, const OPAQUE: bool>(
    ctx: &FragCtx,
    f: &mut Frags,
    v: &mut TileView,
) {
    if !D32 {
        let Some(mut b) = v.block_u8_d32(f.x0, f.y0) else {
            // A block cut by the tile's edge (the framebuffer's top rows).
            return entry::<C, D32, BLEND, FOG, OPAQUE>(ctx, f, v);
        };
        let b = &mut b;
        // SAFETY: AVX2 (this function's contract).
        return unsafe {
            // Blocks with every row covered (inside bigger triangles) loop over the eight
            // rows unrolled; the others over their covered rows only.
            match (ctx.prim.persp, super::row_bits(f.mask) == 0xFF) {
                (true, true) => kernel_avx2::<C, BLEND, FOG, OPAQUE, true, true>(ctx, f, b),
                (true, false) => kernel_avx2::<C, BLEND, FOG, OPAQUE, true, false>(ctx, f, b),
                (false, true) => kernel_avx2::<C, BLEND, FOG, OPAQUE, false, true>(ctx, f, b),
                (false, false) => kernel_avx2::<C, BLEND, FOG, OPAQUE, false, false>(ctx, f, b),
            }
        };
    }
    entry::<C, D32, BLEND, FOG, OPAQUE>(ctx, f, v)
}

/// `body` for a 24-bit depth buffer in explicit AVX2 with the same operations lane by lane
/// (max/min intrinsics are `clamp`/`clamp64`'s compare-selects and Rust's max/min with a
/// constant second operand, and, for the channel clamps under blending or fog, Rust's
/// max/min up to the sign of a zero, which no output byte depends on; rounding to even is
/// roundps/cvtps2dq), so the same bytes (the unit test compares both with the stage list).
/// Depth rows are all loaded before any is stored, and the destination colors before any
/// is written, as in `body`; colors are stored with a masked store of the passing pixels,
/// which leaves the others as `body`'s select does.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2")]
#[allow(clippy::needless_range_loop)]
unsafe fn kernel_avx2<
    C: Cmp,
    const BLEND: bool,
    const FOG: bool,
    const OPAQUE: bool,
    const PERSP: bool,
    const ALL_ROWS: bool,
>(
    ctx: &FragCtx,
    f: &mut Frags,
    b: &mut Block8,
) {
    use std::arch::x86_64::*;
    let z = &ctx.prim.z;
    let zbase = z.a0 + z.dx * (f.x0 - ctx.prim.ref_x) as f64 + z.dy * (f.y0 - ctx.prim.ref_y) as f64;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let off = PERSP as usize;
    let pl = [ctx.planes[off], ctx.planes[off + 1], ctx.planes[off + 2], ctx.planes[off + 3]];
    let cbase = pl.map(|p| p.a0 + p.dx * bx + p.dy * by);
    let q = if PERSP { ctx.planes[0] } else { crate::base::geom::Plane::default() };
    let qbase = q.a0 + q.dx * bx + q.dy * by;
    // LEQUAL passes equal values, LESS does not (known at compile time).
    let lequal = C::pass(1, 1);
    let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let idx_lo = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
    let idx_hi = _mm256_setr_pd(4.0, 5.0, 6.0, 7.0);
    let idx = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
    // Loops run over the covered rows only (small triangles cover one or two rows of their
    // block; a test per row of all eight mispredicted).
    let covered_rows = super::row_bits(f.mask);
    let rows = |r: u8| super::Rows::<ALL_ROWS>::new(r);
    let mut old = [_mm256_setzero_si256(); 8];
    for j in rows(covered_rows) {
        // SAFETY: an 8-word row.
        old[j] = unsafe { _mm256_loadu_si256(b.depth_row(j).as_ptr() as *const __m256i) };
    }
    let (zdx, zmin, zmax) = (_mm256_set1_pd(z.dx), _mm256_set1_pd(z.min), _mm256_set1_pd(z.max));
    let mut passes = [0u8; 8];
    let mut mask = 0u64;
    for j in rows(covered_rows) {
        let rm = (f.mask >> (8 * j)) as u8;
        // As body: clamp64(row_z + dx * i, min, max) + 0.5, truncated.
        let row_z = _mm256_set1_pd(zbase + z.dy * j as f64);
        let zz = |i: __m256d| {
            let x = _mm256_add_pd(row_z, _mm256_mul_pd(zdx, i));
            let x = _mm256_min_pd(_mm256_max_pd(x, zmin), zmax);
            _mm256_cvttpd_epi32(_mm256_add_pd(x, _mm256_set1_pd(0.5)))
        };
        let zs = _mm256_set_m128i(zz(idx_hi), zz(idx_lo));
        // 24-bit values: the signed compares order them as unsigned ones.
        let pass = if lequal {
            _mm256_xor_si256(_mm256_cmpgt_epi32(zs, old[j]), _mm256_set1_epi32(-1))
        } else {
            _mm256_cmpgt_epi32(old[j], zs)
        };
        let covered = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(rm as i32), lane_bit), lane_bit);
        let pass = _mm256_and_si256(pass, covered);
        old[j] = _mm256_blendv_epi8(old[j], zs, pass);
        passes[j] = _mm256_movemask_ps(_mm256_castsi256_ps(pass)) as u8;
        mask |= (passes[j] as u64) << (8 * j);
    }
    let passed_rows = super::row_bits(mask);
    for j in rows(passed_rows) {
        // SAFETY: an 8-word row.
        unsafe { _mm256_storeu_si256(b.depth_row(j).as_mut_ptr() as *mut __m256i, old[j]) };
    }
    f.mask = mask;
    let (zero, one) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0));
    // to_u8: round_even(c.max(0.0).min(1.0) * 255.0) as an integer. cvtps2dq rounds to
    // nearest even (the default MXCSR, which nothing changes), the same integer as
    // round_even and truncation. The clamp to [0, 1] is skipped when the channel planes'
    // own clamps already keep every value there (vertex colors are clamped to [0, 1], so
    // always in practice): it would return its input.
    // (Not under fog, whose mix could round a hair past 1.)
    let in_unit = !FOG && pl.iter().all(|p| p.min >= 0.0 && p.max <= 1.0);
    let byte = |c: __m256| {
        let c = if in_unit { c } else { _mm256_min_ps(_mm256_max_ps(c, zero), one) };
        _mm256_cvtps_epi32(_mm256_mul_ps(c, _mm256_set1_ps(255.0)))
    };
    let fp = if FOG { ctx.planes[off + ctx.state.fog_var] } else { crate::base::geom::Plane::default() };
    let fbase = fp.a0 + fp.dx * bx + fp.dy * by;
    let (fend, fden, fcol) = match ctx.state.fog {
        Some(fs) => (fs.params.end, fs.params.end - fs.params.start, fs.color),
        None => (0.0, 1.0, [0.0; 4]),
    };
    // A channel whose plane has min == max is that value at every pixel whatever the
    // interpolation gives (the clamp to [min, max] returns one of the two, NaN included),
    // so with all four such (flat shading, or equal vertex colors) and no per-pixel fog or
    // blend the output pixel is one value for the block, computed once as each row would.
    let flat = !BLEND && !FOG && pl.iter().all(|p| p.min == p.max);
    let pack = |c: [__m256; 4]| {
        let a = if OPAQUE { _mm256_set1_epi32(255) } else { byte(c[3]) };
        _mm256_or_si256(
            _mm256_or_si256(byte(c[0]), _mm256_slli_epi32::<8>(byte(c[1]))),
            _mm256_or_si256(_mm256_slli_epi32::<16>(byte(c[2])), _mm256_slli_epi32::<24>(a)),
        )
    };
    let flat_out = if flat { pack(pl.map(|p| _mm256_set1_ps(p.min))) } else { _mm256_setzero_si256() };
    let mut dst = [_mm256_setzero_si256(); 8];
    if BLEND {
        for j in rows(passed_rows) {
            // SAFETY: an 8-word row.
            dst[j] = unsafe { _mm256_loadu_si256(b.color_row(j).as_ptr() as *const __m256i) };
        }
    }
    // Row j's output pixels.
    let shade_row = |j: usize| {
        let w = if PERSP {
            let row = _mm256_set1_ps(qbase + q.dy * j as f32);
            _mm256_div_ps(one, _mm256_add_ps(row, _mm256_mul_ps(_mm256_set1_ps(q.dx), idx)))
        } else {
            one
        };
        // As body: clamp(row + dx * i (times w), min, max) per channel.
        let ch = |k: usize| {
            let p = pl[k];
            let row = _mm256_set1_ps(cbase[k] + p.dy * j as f32);
            let x = _mm256_add_ps(row, _mm256_mul_ps(_mm256_set1_ps(p.dx), idx));
            let x = if PERSP { _mm256_mul_ps(x, w) } else { x };
            _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(p.min)), _mm256_set1_ps(p.max))
        };
        let mut c = [ch(0), ch(1), ch(2), ch(3)];
        if FOG {
            // As body: d = (fbase + dx i) + dy j (divided by (qbase + q.dx i) + q.dy j),
            // clamped; x = (end - d) / (end - start); 1 where x >= 1 or NaN; then max(x, 0).
            let jf = j as f32;
            let d = _mm256_add_ps(
                _mm256_add_ps(_mm256_set1_ps(fbase), _mm256_mul_ps(_mm256_set1_ps(fp.dx), idx)),
                _mm256_set1_ps(fp.dy * jf),
            );
            let d = if PERSP {
                let den = _mm256_add_ps(
                    _mm256_add_ps(_mm256_set1_ps(qbase), _mm256_mul_ps(_mm256_set1_ps(q.dx), idx)),
                    _mm256_set1_ps(q.dy * jf),
                );
                _mm256_div_ps(d, den)
            } else {
                d
            };
            let d = _mm256_min_ps(_mm256_max_ps(d, _mm256_set1_ps(fp.min)), _mm256_set1_ps(fp.max));
            let x = _mm256_div_ps(_mm256_sub_ps(_mm256_set1_ps(fend), d), _mm256_set1_ps(fden));
            let x = _mm256_blendv_ps(x, one, _mm256_cmp_ps::<_CMP_NLT_UQ>(x, one));
            let t = _mm256_max_ps(x, zero);
            let u = _mm256_sub_ps(one, t);
            for (k, ck) in c.iter_mut().take(3).enumerate() {
                *ck = _mm256_add_ps(_mm256_mul_ps(t, *ck), _mm256_mul_ps(u, _mm256_set1_ps(fcol[k])));
            }
        }
        if BLEND {
            // As blend::over_rgba8_body: the source at 8-bit precision, over the destination.
            let inv = _mm256_set1_ps(255.0);
            let q = |x: __m256| {
                let x = _mm256_min_ps(_mm256_max_ps(x, zero), one);
                _mm256_div_ps(
                    _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(_mm256_mul_ps(x, inv)),
                    inv,
                )
            };
            let a = q(c[3]);
            let na = _mm256_sub_ps(one, a);
            let mut out = _mm256_setzero_si256();
            for (k, ck) in c.iter().enumerate() {
                let s = if k == 3 { a } else { q(*ck) };
                let dk = match k {
                    0 => _mm256_and_si256(dst[j], _mm256_set1_epi32(0xFF)),
                    1 => _mm256_and_si256(_mm256_srli_epi32::<8>(dst[j]), _mm256_set1_epi32(0xFF)),
                    2 => _mm256_and_si256(_mm256_srli_epi32::<16>(dst[j]), _mm256_set1_epi32(0xFF)),
                    _ => _mm256_srli_epi32::<24>(dst[j]),
                };
                let dv = _mm256_div_ps(_mm256_cvtepi32_ps(dk), inv);
                let r = _mm256_add_ps(_mm256_mul_ps(s, a), _mm256_mul_ps(dv, na));
                let r = _mm256_min_ps(_mm256_max_ps(r, zero), one);
                let b = _mm256_cvtps_epi32(_mm256_mul_ps(r, inv));
                out = _mm256_or_si256(out, _mm256_sllv_epi32(b, _mm256_set1_epi32(8 * k as i32)));
            }
            out
        } else {
            pack(c)
        }
    };
    for j in rows(passed_rows) {
        let out = if flat { flat_out } else { shade_row(j) };
        let row = b.color_row(j);
        let sel = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(passes[j] as i32), lane_bit), lane_bit);
        // SAFETY: an 8-word row.
        unsafe { _mm256_maskstore_epi32(row.as_mut_ptr() as *mut i32, sel, out) };
    }
}

#[cfg(target_arch = "x86_64")]
fn stage_avx2<C: Cmp, const D32: bool, const BLEND: bool, const FOG: bool, const OPAQUE: bool>(
    ctx: &FragCtx,
    f: &mut Frags,
    v: &mut TileView,
) {
    // SAFETY: only chosen by `pick` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { stage_avx2_tf::<C, D32, BLEND, FOG, OPAQUE>(ctx, f, v) }
}

fn pick<C: Cmp, const D32: bool, const BLEND: bool, const FOG: bool, const OPAQUE: bool>(simd: bool) -> Stage {
    #[cfg(target_arch = "x86_64")]
    if simd {
        return stage_avx2::<C, D32, BLEND, FOG, OPAQUE>;
    }
    let _ = simd;
    stage::<C, D32, BLEND, FOG, OPAQUE>
}

fn with_fog<C: Cmp, const D32: bool, const BLEND: bool, const OPAQUE: bool>(fog: bool, simd: bool) -> Stage {
    if fog {
        pick::<C, D32, BLEND, true, OPAQUE>(simd)
    } else {
        pick::<C, D32, BLEND, false, OPAQUE>(simd)
    }
}

fn with_d32<C: Cmp>(d32: bool, blend: bool, fog: bool, opaque: bool, simd: bool) -> Stage {
    match (d32, blend, opaque) {
        (true, true, _) => with_fog::<C, true, true, false>(fog, simd),
        (false, true, _) => with_fog::<C, false, true, false>(fog, simd),
        (true, false, false) => with_fog::<C, true, false, false>(fog, simd),
        (false, false, false) => with_fog::<C, false, false, false>(fog, simd),
        (true, false, true) => with_fog::<C, true, false, true>(fog, simd),
        (false, false, true) => with_fog::<C, false, false, true>(fog, simd),
    }
}

/// The fused stage for depth function `func` (LESS or LEQUAL, with write) on a buffer of
/// `depth_bits` (24 or 32), over-blending or not, linear fog or not, into RGB8 (`opaque`,
/// without blending) or RGBA8. None for any other combination.
pub fn choose(func: GLenum, depth_bits: u32, blend: bool, fog: bool, opaque: bool) -> Option<Stage> {
    if opaque && blend || !(depth_bits == 24 || depth_bits == 32) {
        return None;
    }
    let d32 = depth_bits == 32;
    let simd = crate::base::cpu::use_avx2();
    match func {
        GL_LESS => Some(with_d32::<Less>(d32, blend, fog, opaque, simd)),
        GL_LEQUAL => Some(with_d32::<Lequal>(d32, blend, fog, opaque, simd)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::super::{blend::BlendState, fog, run_stages, stencil::DepthState, DrawState, FragmentParams};
    use super::*;
    use crate::base::geom::{DepthPlane, Plane, Rect};
    use crate::framebuffer::view::FbPtrs;
    use crate::framebuffer::{ColorData, ColorKind, DepthData, Framebuffer};
    use crate::raster::setup::{Coverage, Prim};

    /// xorshift64*: deterministic test data.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
        }
        fn unit(&mut self) -> f32 {
            (self.next() >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    fn params(func: GLenum, blend: bool, fog: bool) -> FragmentParams {
        FragmentParams {
            depth: Some(DepthState { func, write: true }),
            blend: blend.then_some(BlendState {
                src_rgb: GL_SRC_ALPHA,
                dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
                src_a: GL_SRC_ALPHA,
                dst_a: GL_ONE_MINUS_SRC_ALPHA,
                eq_rgb: GL_FUNC_ADD,
                eq_a: GL_FUNC_ADD,
                color: [0.0; 4],
            }),
            fog: fog.then_some(fog::FogState {
                params: fog::FogParams { mode: GL_LINEAR, density: 1.0, start: 0.1, end: 0.9 },
                color: [0.5, 0.55, 0.6, 1.0],
                per_vertex: false,
            }),
            ..FragmentParams::all_off()
        }
    }

    fn fill(fb: &mut Framebuffer, rng: &mut Rng) {
        if let ColorData::U8(c) = &mut fb.color {
            c.iter_mut().for_each(|p| *p = rng.next() as u32);
        }
        match &mut fb.depth {
            Some(DepthData::D24(d)) => d.iter_mut().for_each(|z| *z = rng.next() as u32 & 0xFF_FFFF),
            Some(DepthData::D32(d)) => d.iter_mut().for_each(|z| *z = rng.next() as u32),
            _ => {}
        }
    }

    /// Run `fused` on framebuffer `fb.0` and the stage list on its copy `fb.1` over the
    /// block (x0, y0) with coverage `mask`, the whole framebuffer being the view: whether
    /// both leave the same pixels (the surviving masks must match too).
    fn same_as_stage_list(
        ctx: &FragCtx,
        fused: Stage,
        fb: (&mut Framebuffer, &mut Framebuffer),
        (x0, y0, mask): (i32, i32, u64),
    ) -> bool {
        let rect = Rect { x0: 0, y0: 0, x1: fb.0.width, y1: fb.0.height };
        let (mut fa, mut fb_) = (Frags::new(), Frags::new());
        (fa.x0, fa.y0, fa.mask) = (x0, y0, mask);
        (fb_.x0, fb_.y0, fb_.mask) = (x0, y0, mask);
        // SAFETY: the only view of each framebuffer.
        let mut va = unsafe { TileView::new(FbPtrs::new(fb.0), rect) };
        fused(ctx, &mut fa, &mut va);
        // SAFETY: as above.
        let mut vb = unsafe { TileView::new(FbPtrs::new(fb.1), rect) };
        run_stages(ctx, &mut fb_, &mut vb);
        assert_eq!(fa.mask, fb_.mask);
        buffers(fb.0) == buffers(fb.1)
    }

    fn buffers(fb: &Framebuffer) -> (Vec<u32>, Vec<u32>) {
        let c = match &fb.color {
            ColorData::U8(c) => c.to_vec(),
            ColorData::F32(_) => Vec::new(),
        };
        let d = match &fb.depth {
            Some(DepthData::D24(d)) | Some(DepthData::D32(d)) => d.to_vec(),
            _ => Vec::new(),
        };
        (c, d)
    }

    #[test]
    fn fused_matches_stage_list_on_random_blocks() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let mut checked = 0;
        for (kind, bits) in [(ColorKind::Rgba8, 24), (ColorKind::Rgba8, 32), (ColorKind::Rgb8, 24)] {
            for func in [GL_LESS, GL_LEQUAL] {
                for blend in [false, true] {
                    for fog in [false, true] {
                        let mut a = Framebuffer::new(64, 64, kind, bits, false, false).unwrap();
                        let p = params(func, blend, fog);
                        let state = DrawState::new(&p, &a);
                        if blend && kind == ColorKind::Rgb8 {
                            assert!(state.fused.is_none());
                            continue;
                        }
                        let fused = state.fused.expect("fused stage for this state");
                        let zmax = if bits == 32 { u32::MAX as f64 } else { 0xFF_FFFF as f64 };
                        for n in 0..400 {
                            let persp = n % 2 == 1;
                            fill(&mut a, &mut rng);
                            let mut b = Framebuffer::new(64, 64, kind, bits, false, false).unwrap();
                            b.color = match &a.color {
                                ColorData::U8(c) => ColorData::U8(c.clone()),
                                ColorData::F32(c) => ColorData::F32(c.clone()),
                            };
                            b.depth = match &a.depth {
                                Some(DepthData::D24(d)) => Some(DepthData::D24(d.clone())),
                                Some(DepthData::D32(d)) => Some(DepthData::D32(d.clone())),
                                _ => None,
                            };
                            // Colors and fog distance sometimes outside [min, max] so the
                            // clamps matter, and on every fourth block ranges reaching
                            // outside [0, 1] so the byte conversion's own clamp does; the
                            // depth plane crosses the buffer's values.
                            let wide = n % 4 == 3;
                            let plane = |rng: &mut Rng| {
                                let lo = if wide { rng.unit() - 0.6 } else { rng.unit() * 0.5 };
                                Plane {
                                    a0: rng.unit() * 1.4 - 0.2,
                                    dx: (rng.unit() - 0.5) * 0.2,
                                    dy: (rng.unit() - 0.5) * 0.2,
                                    min: lo,
                                    max: lo + if wide { 1.2 } else { 0.5 },
                                }
                            };
                            let mut planes: Vec<Plane> = (0..6).map(|_| plane(&mut rng)).collect();
                            if persp {
                                // 1/w: positive across the block.
                                planes[0] = Plane {
                                    a0: 0.5 + rng.unit(),
                                    dx: (rng.unit() - 0.5) * 0.01,
                                    dy: (rng.unit() - 0.5) * 0.01,
                                    min: 0.0,
                                    max: 0.0,
                                };
                            }
                            if n % 5 == 2 {
                                // Flat colors (min == max: the kernel's one-value path),
                                // with gradients left in place, which the clamp overrides.
                                for p in &mut planes[persp as usize..persp as usize + 4] {
                                    p.max = p.min;
                                }
                            }
                            let prim = Prim {
                                back: false,
                                cov: Coverage::Rect,
                                bbox: Rect { x0: 0, y0: 0, x1: 64, y1: 64 },
                                ref_x: (rng.next() % 64) as i32,
                                ref_y: (rng.next() % 64) as i32,
                                z: DepthPlane {
                                    a0: rng.unit() as f64 * zmax,
                                    dx: (rng.unit() as f64 - 0.5) * zmax / 32.0,
                                    dy: (rng.unit() as f64 - 0.5) * zmax / 32.0,
                                    min: 0.0,
                                    max: zmax,
                                },
                                persp,
                                var_off: 0,
                                nvar: 6,
                                state: 0,
                            };
                            let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
                            let (x0, y0) = ((rng.next() % 8) as i32 * 8, (rng.next() % 8) as i32 * 8);
                            // Full blocks, scattered pixels (most rows covered) and a row
                            // or two (small triangles), for both row loops of the kernel.
                            let mask = match rng.next() % 4 {
                                0 => !0,
                                1 => {
                                    let rows =
                                        (0xFFu64 << (8 * (rng.next() % 8))) | (0xFFu64 << (8 * (rng.next() % 8)));
                                    rng.next() & rows
                                }
                                _ => rng.next() & rng.next(),
                            };
                            assert!(
                                same_as_stage_list(&ctx, fused, (&mut a, &mut b), (x0, y0, mask)),
                                "{kind:?} {bits} {func:#x} blend {blend} fog {fog} persp {persp}"
                            );
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 400 * 20);
    }

    /// A block cut by the framebuffer's top edge (height 61: rows 56..61 of its last block
    /// row exist) takes the scalar body from the AVX2 stage; the result is the stage list's.
    #[test]
    fn fused_matches_stage_list_on_cut_blocks() {
        let mut rng = Rng(0x2545_F491_4F6C_DD1D);
        let (w, h) = (64, 61);
        let rect = Rect { x0: 0, y0: 0, x1: w, y1: h };
        for (func, blend) in [(GL_LESS, false), (GL_LEQUAL, true)] {
            let mut a = Framebuffer::new(w, h, ColorKind::Rgba8, 24, false, false).unwrap();
            let state = DrawState::new(&params(func, blend, false), &a);
            let fused = state.fused.expect("fused stage for this state");
            for n in 0..200 {
                fill(&mut a, &mut rng);
                let mut b = Framebuffer::new(w, h, ColorKind::Rgba8, 24, false, false).unwrap();
                (b.color, b.depth) = match (&a.color, &a.depth) {
                    (ColorData::U8(c), Some(DepthData::D24(d))) => {
                        (ColorData::U8(c.clone()), Some(DepthData::D24(d.clone())))
                    }
                    _ => unreachable!("an RGBA8, 24-bit depth framebuffer"),
                };
                let planes: Vec<Plane> = (0..4)
                    .map(|_| {
                        let lo = rng.unit() * 0.5;
                        let (a0, dx, dy) = (rng.unit(), (rng.unit() - 0.5) * 0.2, (rng.unit() - 0.5) * 0.2);
                        Plane { a0, dx, dy, min: lo, max: lo + 0.5 }
                    })
                    .collect();
                let prim = Prim {
                    back: false,
                    cov: Coverage::Rect,
                    bbox: rect,
                    ref_x: (rng.next() % 64) as i32,
                    ref_y: (rng.next() % 61) as i32,
                    z: DepthPlane {
                        a0: rng.unit() as f64 * 16_777_215.0,
                        dx: (rng.unit() as f64 - 0.5) * 500_000.0,
                        dy: (rng.unit() as f64 - 0.5) * 500_000.0,
                        min: 0.0,
                        max: 16_777_215.0,
                    },
                    persp: false,
                    var_off: 0,
                    nvar: 4,
                    state: 0,
                };
                let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
                // Every other block in the cut row (rows 0..5 of it exist), the others whole.
                let y0 = if n % 2 == 0 { 56 } else { 8 * (rng.next() % 7) as i32 };
                let x0 = 8 * (rng.next() % 8) as i32;
                let rows = if y0 == 56 { (1u64 << 40) - 1 } else { !0 };
                let mask = rng.next() & rng.next() & rows;
                assert!(
                    same_as_stage_list(&ctx, fused, (&mut a, &mut b), (x0, y0, mask)),
                    "{func:#x} blend {blend} block ({x0}, {y0})"
                );
            }
        }
    }
}
