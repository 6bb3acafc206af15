//! Stencil test (4.1.5) together with the depth test that follows it, because the stencil
//! update depends on both results: a fragment failing the stencil test gets `sfail`, one
//! passing it but failing the depth test `zfail`, one passing both `zpass`. With the depth
//! test disabled (or no depth buffer) every stencil-passing fragment takes `zpass` (4.1.6).
//! The reference is clamped to [0, 255] when the state is set; the comparison is
//! (ref & mask) op (stencil & mask); the write mask applies to the stored value.

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::view::{DepthRow, TileView};
use crate::gl::*;

/// Stencil state of a draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub func: GLenum,
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    pub sfail: GLenum,
    pub zfail: GLenum,
    pub zpass: GLenum,
}

/// The depth test as the combined stage needs it (None: disabled).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthState {
    pub func: GLenum,
    pub write: bool,
}

#[inline]
pub fn compare(func: GLenum, a: u32, b: u32) -> bool {
    match func {
        GL_NEVER => false,
        GL_LESS => a < b,
        GL_EQUAL => a == b,
        GL_LEQUAL => a <= b,
        GL_GREATER => a > b,
        GL_NOTEQUAL => a != b,
        GL_GEQUAL => a >= b,
        _ => true,
    }
}

/// The new stencil value for operation `op` on `s` (8-bit buffer).
#[inline]
pub fn apply_op(op: GLenum, s: u8, reference: u8) -> u8 {
    match op {
        GL_ZERO => 0,
        GL_REPLACE => reference,
        GL_INCR => s.saturating_add(1),
        GL_DECR => s.saturating_sub(1),
        GL_INVERT => !s,
        GL_INCR_WRAP => s.wrapping_add(1),
        GL_DECR_WRAP => s.wrapping_sub(1),
        _ => s, // GL_KEEP
    }
}

/// The body of both stages: `TWO` (EXT_stencil_two_side / ATI_separate_stencil, back-face
/// state differing from the front's) takes a back-facing primitive's state from
/// `DrawState::stencil_back`; the one-sided stage never looks at the facing.
#[inline(always)]
fn stencil_depth_body<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let front = ctx.state.stencil.expect("stencil stage without stencil state");
    let st = if TWO && ctx.prim.back { ctx.state.stencil_back.unwrap_or(front) } else { front };
    let depth = ctx.state.depth.filter(|_| v.depth_bits() > 0);
    let mut z = [0u32; 64];
    if depth.is_some() {
        super::depth::block_depth(ctx, f, v.depth_bits() == 32, &mut z);
    }
    let r = st.reference & st.value_mask;
    let mut mask = f.mask;
    for i in bits(f.mask) {
        let (x, y) = (f.x0 + (i & 7) as i32, f.y0 + (i >> 3) as i32);
        let Some(srow) = v.stencil(x, y, 1) else { return };
        let s = srow[0];
        let op = if !compare(st.func, r as u32, (s & st.value_mask) as u32) {
            mask &= !(1 << i);
            st.sfail
        } else if let Some(d) = depth {
            let pass = match v.depth(x, y, 1) {
                Some(DepthRow::D16(b)) => {
                    let ok = compare(d.func, z[i], b[0] as u32);
                    if ok && d.write {
                        b[0] = z[i] as u16;
                    }
                    ok
                }
                Some(DepthRow::D24(b)) | Some(DepthRow::D32(b)) => {
                    let ok = compare(d.func, z[i], b[0]);
                    if ok && d.write {
                        b[0] = z[i];
                    }
                    ok
                }
                None => true,
            };
            if pass {
                st.zpass
            } else {
                mask &= !(1 << i);
                st.zfail
            }
        } else {
            st.zpass
        };
        let new = apply_op(op, s, st.reference);
        if let Some(srow) = v.stencil(x, y, 1) {
            srow[0] = (s & !st.write_mask) | (new & st.write_mask);
        }
    }
    f.mask = mask;
}

fn stencil_depth<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    stencil_depth_body::<TWO>(ctx, f, v)
}

/// Lanes of `a` and `b` (unsigned bytes) where `a func b` holds: all ones, else zero.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn cmp_u8(
    func: GLenum,
    a: std::arch::x86_64::__m128i,
    b: std::arch::x86_64::__m128i,
) -> std::arch::x86_64::__m128i {
    use std::arch::x86_64::*;
    let ones = _mm_set1_epi8(-1);
    // a >= b exactly when max(a, b) == a, a <= b when min(a, b) == a (unsigned).
    let ge = || _mm_cmpeq_epi8(_mm_max_epu8(a, b), a);
    let le = || _mm_cmpeq_epi8(_mm_min_epu8(a, b), a);
    match func {
        GL_NEVER => _mm_setzero_si128(),
        GL_LESS => _mm_xor_si128(ge(), ones),
        GL_EQUAL => _mm_cmpeq_epi8(a, b),
        GL_LEQUAL => le(),
        GL_GREATER => _mm_xor_si128(le(), ones),
        GL_NOTEQUAL => _mm_xor_si128(_mm_cmpeq_epi8(a, b), ones),
        GL_GEQUAL => ge(),
        _ => ones,
    }
}

/// [`cmp_u8`] for unsigned 32-bit lanes (depth values).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn cmp_u32(
    func: GLenum,
    a: std::arch::x86_64::__m256i,
    b: std::arch::x86_64::__m256i,
) -> std::arch::x86_64::__m256i {
    use std::arch::x86_64::*;
    let ones = _mm256_set1_epi8(-1);
    let ge = || _mm256_cmpeq_epi32(_mm256_max_epu32(a, b), a);
    let le = || _mm256_cmpeq_epi32(_mm256_min_epu32(a, b), a);
    match func {
        GL_NEVER => _mm256_setzero_si256(),
        GL_LESS => _mm256_xor_si256(ge(), ones),
        GL_EQUAL => _mm256_cmpeq_epi32(a, b),
        GL_LEQUAL => le(),
        GL_GREATER => _mm256_xor_si256(le(), ones),
        GL_NOTEQUAL => _mm256_xor_si256(_mm256_cmpeq_epi32(a, b), ones),
        GL_GEQUAL => ge(),
        _ => ones,
    }
}

/// [`apply_op`] on 16 byte lanes (saturating and wrapping byte adds as the u8 operations).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn op_u8(op: GLenum, s: std::arch::x86_64::__m128i, reference: u8) -> std::arch::x86_64::__m128i {
    use std::arch::x86_64::*;
    let one = _mm_set1_epi8(1);
    match op {
        GL_ZERO => _mm_setzero_si128(),
        GL_REPLACE => _mm_set1_epi8(reference as i8),
        GL_INCR => _mm_adds_epu8(s, one),
        GL_DECR => _mm_subs_epu8(s, one),
        GL_INVERT => _mm_xor_si128(s, _mm_set1_epi8(-1)),
        GL_INCR_WRAP => _mm_add_epi8(s, one),
        GL_DECR_WRAP => _mm_sub_epi8(s, one),
        _ => s,
    }
}

/// The stencil (and depth) stage in explicit AVX2, a block row at a time: the row's 8
/// stencil bytes compared and updated as byte lanes, its depths compared as 32-bit lanes,
/// with the scalar body's results per pixel (a failing stencil test leaves depth untouched
/// and takes `sfail`; a passing one takes `zfail` or `zpass` after the depth test, which
/// writes only where both pass). The per-pixel loop of `stencil_depth_body` did two
/// bounds-checked row look-ups and three matches per fragment (measured: 147 ms for 20
/// full-screen layers, llvmpipe 56). Blocks cut by the view's right edge take the scalar
/// body.
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn stencil_depth_avx2_tf<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    use std::arch::x86_64::*;
    if v.width() - f.x0 < 8 {
        return stencil_depth_body::<TWO>(ctx, f, v);
    }
    // The face as stencil_depth_body picks it.
    let front = ctx.state.stencil.expect("stencil stage without stencil state");
    let st = if TWO && ctx.prim.back { ctx.state.stencil_back.unwrap_or(front) } else { front };
    let depth = ctx.state.depth.filter(|_| v.depth_bits() > 0);
    let mut z = [0u32; 64];
    if depth.is_some() {
        super::depth::block_depth(ctx, f, v.depth_bits() == 32, &mut z);
    }
    // SAFETY (all intrinsics below): AVX2, the caller's guarantee.
    let bit_sel = _mm_setr_epi8(1, 2, 4, 8, 16, 32, 64, -128, 0, 0, 0, 0, 0, 0, 0, 0);
    // Byte lane i all ones where bit i of `b` is set.
    let expand = |b: u8| _mm_cmpeq_epi8(_mm_and_si128(_mm_set1_epi8(b as i8), bit_sel), bit_sel);
    let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let expand32 = |b: u8| _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(b as i32), lane_bit), lane_bit);
    let vm = _mm_set1_epi8(st.value_mask as i8);
    let r = _mm_set1_epi8((st.reference & st.value_mask) as i8);
    let wm = _mm_set1_epi8(st.write_mask as i8);
    let mut mask = 0u64;
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        let y = f.y0 + j as i32;
        let Some(srow) = v.stencil(f.x0, y, 8) else { return };
        let sp_ptr = srow.as_mut_ptr();
        // SAFETY: `srow` is 8 bytes of the stencil buffer; the unaligned 8-byte load reads them.
        let s = unsafe { _mm_loadl_epi64(sp_ptr as *const __m128i) };
        // SAFETY: AVX2 (the caller's guarantee), which the helpers need.
        let s_pass = (_mm_movemask_epi8(unsafe { cmp_u8(st.func, r, _mm_and_si128(s, vm)) }) & 0xFF) as u8;
        let z_pass = match depth {
            None => 0xFF,
            Some(d) => {
                // SAFETY: 8 lanes at 8j of the 64-entry depth array.
                let zv = unsafe { _mm256_loadu_si256(z[j * 8..].as_ptr() as *const __m256i) };
                let tested = rm & s_pass;
                match v.depth(f.x0, y, 8) {
                    Some(DepthRow::D16(b)) => {
                        let p = b.as_mut_ptr();
                        // SAFETY: `b` is the row's 8 u16 depth values: a 16-byte load and store.
                        unsafe {
                            let old = _mm256_cvtepu16_epi32(_mm_loadu_si128(p as *const __m128i));
                            let ok = (_mm256_movemask_ps(_mm256_castsi256_ps(cmp_u32(d.func, zv, old))) & 0xFF) as u8;
                            if d.write {
                                let new = _mm256_blendv_epi8(old, zv, expand32(ok & tested));
                                // Values below 2^16: the unsigned pack is exact; it packs within
                                // 128-bit halves, the permute joins the halves' low quads.
                                let packed = _mm256_permute4x64_epi64::<0b1000>(_mm256_packus_epi32(new, new));
                                _mm_storeu_si128(p as *mut __m128i, _mm256_castsi256_si128(packed));
                            }
                            ok
                        }
                    }
                    Some(DepthRow::D24(b)) | Some(DepthRow::D32(b)) => {
                        let p = b.as_mut_ptr() as *mut __m256i;
                        // SAFETY: `b` is the row's 8 u32 depth values: a 32-byte load and
                        // masked store.
                        unsafe {
                            let old = _mm256_loadu_si256(p);
                            let ok = (_mm256_movemask_ps(_mm256_castsi256_ps(cmp_u32(d.func, zv, old))) & 0xFF) as u8;
                            if d.write {
                                _mm256_maskstore_epi32(p as *mut i32, expand32(ok & tested), zv);
                            }
                            ok
                        }
                    }
                    None => 0xFF,
                }
            }
        };
        let sp = expand(s_pass);
        let zp = expand(z_pass);
        // SAFETY: AVX2, as above.
        let (sfail, zfail, zpass) = unsafe {
            (op_u8(st.sfail, s, st.reference), op_u8(st.zfail, s, st.reference), op_u8(st.zpass, s, st.reference))
        };
        let new = _mm_blendv_epi8(sfail, _mm_blendv_epi8(zfail, zpass, zp), sp);
        let stored = _mm_or_si128(_mm_andnot_si128(wm, s), _mm_and_si128(new, wm));
        let out = _mm_blendv_epi8(s, stored, expand(rm));
        // SAFETY: the row's 8 stencil bytes, as loaded above (the depth row is a different buffer).
        unsafe { _mm_storel_epi64(sp_ptr as *mut __m128i, out) };
        mask |= ((rm & s_pass & z_pass) as u64) << (8 * j);
    }
    f.mask = mask;
}

#[cfg(target_arch = "x86_64")]
fn stencil_depth_avx2<const TWO: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { stencil_depth_avx2_tf::<TWO>(ctx, f, v) }
}

/// The combined stencil (and depth) stage (the AVX2 build computes the block's depths
/// 4 or 8 at a time; same values); `two_sided` when back-facing polygons have stencil state
/// of their own (chosen per snapshot, so one-sided drawing never tests the facing).
pub fn choose(two_sided: bool) -> Stage {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        return if two_sided { stencil_depth_avx2::<true> } else { stencil_depth_avx2::<false> };
    }
    if two_sided {
        stencil_depth::<true>
    } else {
        stencil_depth::<false>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ops_saturate_and_wrap() {
        assert_eq!(apply_op(GL_INCR, 255, 0), 255);
        assert_eq!(apply_op(GL_DECR, 0, 0), 0);
        assert_eq!(apply_op(GL_INCR_WRAP, 255, 0), 0);
        assert_eq!(apply_op(GL_DECR_WRAP, 0, 0), 255);
        assert_eq!(apply_op(GL_INVERT, 0x5A, 0), 0xA5);
        assert_eq!(apply_op(GL_REPLACE, 3, 9), 9);
    }

    /// The AVX2 stage leaves the scalar body's stencil and depth buffers and coverage, over
    /// 4000 random blocks (half of them through the two-sided stages with a back state of
    /// their own and random facing): every function and operation, random reference and masks, depth
    /// test on or off with or without writes, 0/16/24/32-bit depth buffers, stencil values
    /// biased to 0 and 255 (saturation, wrap), depth planes crossing the stored depths, and
    /// blocks cut by the view's right edge (width 61).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_matches_scalar() {
        use crate::base::geom::{DepthPlane, Plane, Rect};
        use crate::framebuffer::view::FbPtrs;
        use crate::framebuffer::{ColorKind, DepthData, Framebuffer};
        use crate::raster::setup::{Coverage, Prim};
        if !crate::base::cpu::use_avx2() {
            eprintln!("SKIPPED stencil avx2_matches_scalar: no AVX2 on this CPU");
            return;
        }
        const FUNCS: [GLenum; 8] =
            [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS];
        const OPS: [GLenum; 8] =
            [GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP];
        let mut rng = crate::test_rng::XorShift(0x2545_F491_4F6C_DD1D);
        let (w, h) = (61, 64);
        let rect = Rect { x0: 0, y0: 0, x1: w, y1: h };
        let planes: [Plane; 0] = [];
        for n in 0..4000 {
            let mut pick = |k: usize| (rng.next() % k as u64) as usize;
            let bits = [0, 16, 24, 32][pick(4)];
            let maxv = if bits == 32 { u32::MAX as f64 } else { ((1u64 << bits) - 1) as f64 };
            let byte = |v: usize| [0u8, 255, 1, 254, v as u8][v % 5];
            let st = StencilState {
                func: FUNCS[pick(8)],
                reference: byte(pick(1000)),
                value_mask: if pick(2) == 0 { 0xFF } else { pick(256) as u8 },
                write_mask: if pick(2) == 0 { 0xFF } else { pick(256) as u8 },
                sfail: OPS[pick(8)],
                zfail: OPS[pick(8)],
                zpass: OPS[pick(8)],
            };
            // Odd blocks: the two-sided stage, a back state of its own, the primitive's facing
            // random.
            let two = n % 2 == 1;
            let st_back = StencilState {
                func: FUNCS[pick(8)],
                reference: byte(pick(1000)),
                value_mask: pick(256) as u8,
                write_mask: pick(256) as u8,
                sfail: OPS[pick(8)],
                zfail: OPS[pick(8)],
                zpass: OPS[pick(8)],
            };
            let back = two && pick(2) == 0;
            let depth = (pick(4) != 0).then(|| DepthState { func: FUNCS[pick(8)], write: pick(2) == 0 });
            let level = maxv * pick(1001) as f64 / 1000.0;
            let slope = maxv / 64.0 * (pick(201) as f64 - 100.0) / 100.0;
            let z = DepthPlane { a0: level, dx: slope, dy: -slope * 0.7, min: 0.0, max: maxv };
            let prim = Prim {
                cov: Coverage::Rect,
                bbox: rect,
                ref_x: 0,
                ref_y: 0,
                z,
                persp: false,
                var_off: 0,
                nvar: 0,
                state: 0,
                back,
            };
            let params = super::super::FragmentParams {
                depth,
                draw_buffer_none: true,
                stencil: Some(st),
                stencil_back: two.then_some(st_back),
                ..super::super::FragmentParams::all_off()
            };
            let mut a = Framebuffer::new(w, h, ColorKind::Rgba8, bits, true, false).unwrap();
            for p in a.stencil.as_mut().unwrap().iter_mut() {
                *p = byte(pick(1000));
            }
            if let Some(d) = a.depth.as_mut() {
                for i in 0..(w * h) as usize {
                    let v = (maxv * pick(1_000_001) as f64 / 1e6) as u32;
                    d.set(i, v);
                }
            }
            let state = super::super::DrawState::new(&params, &a);
            let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
            let mut b = Framebuffer::new(w, h, ColorKind::Rgba8, bits, true, false).unwrap();
            b.stencil.as_mut().unwrap().copy_from_slice(a.stencil.as_ref().unwrap());
            if let (Some(DepthData::D16(x)), Some(DepthData::D16(y))) = (&a.depth, &mut b.depth) {
                y.copy_from_slice(x);
            }
            if let (Some(DepthData::D24(x) | DepthData::D32(x)), Some(DepthData::D24(y) | DepthData::D32(y))) =
                (&a.depth, &mut b.depth)
            {
                y.copy_from_slice(x);
            }
            let mut f = Frags::new();
            let r64 = |pick: &mut dyn FnMut(usize) -> usize| (pick(1 << 32) as u64) << 32 | pick(1 << 32) as u64;
            let m = r64(&mut pick) | r64(&mut pick);
            (f.x0, f.y0, f.mask) = (8 * pick(8) as i32, 8 * pick(8) as i32, m);
            let lanes = (w - f.x0).min(8) as u32;
            f.mask &= 0x0101_0101_0101_0101u64 * ((1u64 << lanes) - 1);
            let mut g = Frags::new();
            (g.x0, g.y0, g.mask) = (f.x0, f.y0, f.mask);
            // SAFETY: the only view of each framebuffer.
            let mut va = unsafe { TileView::new(FbPtrs::new(&mut a), rect) };
            if two {
                stencil_depth_avx2::<true>(&ctx, &mut f, &mut va);
            } else {
                stencil_depth_avx2::<false>(&ctx, &mut f, &mut va);
            }
            // SAFETY: as above.
            let mut vb = unsafe { TileView::new(FbPtrs::new(&mut b), rect) };
            if two {
                stencil_depth::<true>(&ctx, &mut g, &mut vb);
            } else {
                stencil_depth::<false>(&ctx, &mut g, &mut vb);
            }
            let what =
                format!("block {n} at ({}, {}) {st:?} back {back} {st_back:?} {depth:?} {bits} bits", f.x0, f.y0);
            assert_eq!(f.mask, g.mask, "{what}");
            assert!(a.stencil.as_ref().unwrap()[..] == b.stencil.as_ref().unwrap()[..], "{what}");
            let same_depth =
                (0..(w * h) as usize).all(|i| a.depth.as_ref().map(|d| d.get(i)) == b.depth.as_ref().map(|d| d.get(i)));
            assert!(same_depth, "{what}");
        }
    }
}
