//! Alpha test (4.1.4): compare the fragment's alpha with the reference. As Mesa does, both
//! are compared at the color buffer's precision: the reference (clamped to \[0,1\] when set)
//! and the fragment alpha are rounded to 8 bits, so glColor4ub alphas compare exactly.

use super::{FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::gl::*;

#[inline(always)]
fn to_u8(a: f32) -> u32 {
    crate::framebuffer::float_to_unorm(a, 255.0)
}

fn test(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let (func, reference) = ctx.state.alpha_test.expect("alpha stage without alpha state");
    let r = to_u8(reference);
    let mut mask = f.mask;
    for i in super::bits(f.mask) {
        if !super::stencil::compare(func, to_u8(f.rgba[3][i]), r) {
            mask &= !(1 << i);
        }
    }
    f.mask = mask;
}

/// The alpha test in explicit AVX2, a block row at a time: the alphas rounded to 8 bits
/// as `to_u8` does (maxps/minps clamp, NaN and negatives to 0; round to nearest even) and
/// compared with the rounded reference as 32-bit lanes, the passing lanes' bits gathered
/// with movmskps. Touches only the coverage, so blocks at the view's edge need no other path.
///
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn test_avx2_tf(ctx: &FragCtx, f: &mut Frags) {
    use std::arch::x86_64::*;
    let (func, reference) = ctx.state.alpha_test.expect("alpha stage without alpha state");
    let r = _mm256_set1_epi32(to_u8(reference) as i32);
    let magic = _mm256_set1_ps(12_582_912.0);
    let ones = _mm256_set1_epi32(-1);
    let mut mask = 0u64;
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        // SAFETY: 8 lanes at 8j of the 64-entry alpha array.
        let a = unsafe { _mm256_loadu_ps(f.rgba[3][j * 8..].as_ptr()) };
        let c = _mm256_min_ps(_mm256_max_ps(a, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
        let q =
            _mm256_cvttps_epi32(_mm256_sub_ps(_mm256_add_ps(_mm256_mul_ps(c, _mm256_set1_ps(255.0)), magic), magic));
        // Both sides are in 0..=255, so signed compares order them as unsigned ones.
        let pass = match func {
            GL_NEVER => _mm256_setzero_si256(),
            GL_LESS => _mm256_cmpgt_epi32(r, q),
            GL_EQUAL => _mm256_cmpeq_epi32(q, r),
            GL_LEQUAL => _mm256_xor_si256(_mm256_cmpgt_epi32(q, r), ones),
            GL_GREATER => _mm256_cmpgt_epi32(q, r),
            GL_NOTEQUAL => _mm256_xor_si256(_mm256_cmpeq_epi32(q, r), ones),
            GL_GEQUAL => _mm256_xor_si256(_mm256_cmpgt_epi32(r, q), ones),
            _ => ones,
        };
        let bits = (_mm256_movemask_ps(_mm256_castsi256_ps(pass)) & 0xFF) as u8;
        mask |= ((bits & rm) as u64) << (8 * j);
    }
    f.mask = mask;
}

#[cfg(target_arch = "x86_64")]
fn test_avx2(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { test_avx2_tf(ctx, f) }
}

/// The alpha test stage; None when it passes everything.
pub fn choose(func: GLenum) -> Option<Stage> {
    if func == GL_ALWAYS {
        return None;
    }
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        return Some(test_avx2);
    }
    Some(test)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX2 test keeps `test`'s coverage over 20000 random blocks: all 8 functions,
    /// references in and out of [0, 1] (exact k/255 and halfway values), alphas likewise and
    /// NaN, random coverage.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_matches_scalar() {
        use crate::base::geom::{Plane, Rect};
        use crate::framebuffer::view::FbPtrs;
        use crate::framebuffer::{ColorKind, Framebuffer};
        use crate::raster::setup::{Coverage, Prim};
        if !crate::base::cpu::use_avx2() {
            eprintln!("SKIPPED alpha_test avx2_matches_scalar: no AVX2 on this CPU");
            return;
        }
        const FUNCS: [GLenum; 8] =
            [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS];
        let mut rng = crate::test_rng::XorShift(0x6A09_E667_F3BC_C908);
        let rect = Rect { x0: 0, y0: 0, x1: 64, y1: 64 };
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
        let mut fb = Framebuffer::new(64, 64, ColorKind::Rgba8, 0, false, false).unwrap();
        let value = |rng: &mut crate::test_rng::XorShift| {
            let u = (rng.next() >> 40) as f32 / (1u64 << 24) as f32;
            match rng.next() % 8 {
                0 => f32::NAN,
                1 => u * 3.0 - 1.0,
                2 => (u * 255.0).round() / 255.0,
                3 => ((u * 255.0).floor() + 0.5) / 255.0,
                _ => u,
            }
        };
        for n in 0..20000 {
            let func = FUNCS[(rng.next() % 8) as usize];
            let mut reference = value(&mut rng);
            if reference.is_nan() {
                reference = 0.5;
            }
            let mut state = crate::fragment::DrawState::new(
                &crate::fragment::FragmentParams {
                    draw_buffer_none: true,
                    ..crate::fragment::FragmentParams::all_off()
                },
                &fb,
            );
            state.alpha_test = Some((func, reference));
            let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
            let mut f = Frags::new();
            f.mask = rng.next() | rng.next();
            for k in 0..64 {
                f.rgba[3][k] = value(&mut rng);
            }
            let mut g = Frags::new();
            (g.mask, g.rgba) = (f.mask, f.rgba);
            // SAFETY: the only view of the framebuffer (neither stage touches it).
            let mut v = unsafe { TileView::new(FbPtrs::new(&mut fb), rect) };
            test_avx2(&ctx, &mut f, &mut v);
            test(&ctx, &mut g, &mut v);
            assert_eq!(f.mask, g.mask, "block {n}: {func:#x} ref {reference}");
        }
    }
}
