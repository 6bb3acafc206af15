//! Fog (3.10): blend the fragment color towards the fog color by the factor f, computed from
//! the eye distance or the fog coordinate. With GL_FOG_HINT GL_FASTEST the factor is
//! computed per vertex and interpolated; otherwise (GL_DONT_CARE, GL_NICEST) per fragment from
//! the interpolated distance, as llvmpipe does. The eye distance is approximated by |z_eye|,
//! which 3.10 allows.

use super::{FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;
use crate::gl::*;

/// The fog equation's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogParams {
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
}

impl FogParams {
    /// f(c) for eye distance or fog coordinate `c`, clamped to [0, 1]. NaN (from e == s with
    /// linear fog, where the spec leaves the result undefined) becomes 1, no fog.
    #[inline(always)]
    pub fn factor(&self, c: f32) -> f32 {
        match self.mode {
            GL_LINEAR => self.factor_in::<GL_LINEAR>(c),
            GL_EXP => self.factor_in::<GL_EXP>(c),
            _ => self.factor_in::<GL_EXP2>(c),
        }
    }

    /// [`Self::factor`] for a mode known at compile time. The fragment stage is instantiated
    /// per mode: with the mode matched per fragment, the compiler if-converted the loop and
    /// called expf for every fragment even under linear fog (measured: a fifth of a blended,
    /// fogged full-screen draw's time in expf and its overflow path).
    #[inline(always)]
    pub fn factor_in<const MODE: GLenum>(&self, c: f32) -> f32 {
        let f = match MODE {
            GL_LINEAR => (self.end - c) / (self.end - self.start),
            GL_EXP => (-(self.density * c)).exp(),
            _ => {
                let dc = self.density * c;
                (-(dc * dc)).exp()
            }
        };
        if f >= 1.0 || f.is_nan() {
            1.0
        } else if f > 0.0 {
            f
        } else {
            0.0
        }
    }
}

fn apply<const PER_VERTEX: bool, const MODE: GLenum>(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let fs = ctx.state.fog.expect("fog stage without fog state");
    let persp = ctx.prim.persp as usize;
    let p = &ctx.planes[persp + ctx.state.fog_var];
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let base = p.a0 + p.dx * bx + p.dy * by;
    let q = &ctx.planes[0];
    let qbase = q.a0 + q.dx * bx + q.dy * by;
    for j in 0..8 {
        if (f.mask >> (8 * j)) as u8 == 0 {
            continue;
        }
        for i in 0..8 {
            let k = j * 8 + i;
            let mut c = base + p.dx * i as f32 + p.dy * j as f32;
            if persp == 1 {
                c /= qbase + q.dx * i as f32 + q.dy * j as f32;
            }
            let c = c.max(p.min).min(p.max);
            let t = if PER_VERTEX { c } else { fs.params.factor_in::<MODE>(c) };
            for ch in 0..3 {
                f.rgba[ch][k] = t * f.rgba[ch][k] + (1.0 - t) * fs.color[ch];
            }
        }
    }
}

/// `expf` on 8 lanes, with the algorithm of glibc's (2.28+) expf in double precision, so
/// that the fog factors are the scalar stage's bits: x = (k + r) ln2 / 32 with k the nearest
/// integer to 32 x / ln 2, 2^(k/32) from a 32-entry table of 2^(i/32) (as doubles, correctly
/// rounded, each less i << 47 so that adding k << 47 puts k / 32 into the exponent), and
/// 2^(r/32) by a cubic, rounded once to f32. With fused multiply-adds where glibc's FMA
/// build has them, it returned libm's expf bits for every one of the 2,239,836,984 floats
/// in [-103.9, 88.7] on the development machine (glibc 2.36, which selects its FMA variant
/// on AVX2 + FMA CPUs; without the fused operations 2 inputs differed by one ulp), and the
/// unit test compares every float of [-103.972, -87] (subnormal results) and random ones.
/// Valid for x in [-0x1.9fe368p6, 88.7]: callers map the rest (below: 0, as expf).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn exp8(x: std::arch::x86_64::__m256) -> std::arch::x86_64::__m256 {
    use std::arch::x86_64::*;
    /// 2^(i/32) as f64 bits less i << 47.
    const TAB: [u64; 32] = [
        0x3ff0000000000000,
        0x3fefd9b0d3158574,
        0x3fefb5586cf9890f,
        0x3fef9301d0125b51,
        0x3fef72b83c7d517b,
        0x3fef54873168b9aa,
        0x3fef387a6e756238,
        0x3fef1e9df51fdee1,
        0x3fef06fe0a31b715,
        0x3feef1a7373aa9cb,
        0x3feedea64c123422,
        0x3feece086061892d,
        0x3feebfdad5362a27,
        0x3feeb42b569d4f82,
        0x3feeab07dd485429,
        0x3feea47eb03a5585,
        0x3feea09e667f3bcd,
        0x3fee9f75e8ec5f74,
        0x3feea11473eb0187,
        0x3feea589994cce13,
        0x3feeace5422aa0db,
        0x3feeb737b0cdc5e5,
        0x3feec49182a3f090,
        0x3feed503b23e255d,
        0x3feee89f995ad3ad,
        0x3feeff76f2fb5e47,
        0x3fef199bdd85529c,
        0x3fef3720dcef9069,
        0x3fef5818dcfba487,
        0x3fef7c97337b9b5f,
        0x3fefa4afa2a490da,
        0x3fefd0765b6e4540,
    ];
    // 32 / ln 2; 1.5 * 2^52 (adding it rounds to an integer, kept in the low bits); the
    // cubic's coefficients of r^3, r^2, r for 2^(r/32).
    let inv = _mm256_set1_pd(f64::from_bits(0x4047_1547_652B_82FE));
    let shift = _mm256_set1_pd(f64::from_bits(0x4338_0000_0000_0000));
    let c0 = _mm256_set1_pd(f64::from_bits(0x3EBC_6AF8_4B91_2394));
    let c1 = _mm256_set1_pd(f64::from_bits(0x3F2E_BFCE_50FA_C4F3));
    let c2 = _mm256_set1_pd(f64::from_bits(0x3F96_2E42_FF0C_52D6));
    let half = |xd: __m256d| {
        let kd_s = _mm256_fmadd_pd(inv, xd, shift);
        let kd = _mm256_sub_pd(kd_s, shift);
        let r = _mm256_fmsub_pd(inv, xd, kd);
        let ki = _mm256_castpd_si256(kd_s);
        let idx = _mm256_and_si256(ki, _mm256_set1_epi64x(31));
        // SAFETY: idx is in 0..32, inside TAB.
        let t = unsafe { _mm256_i64gather_epi64::<8>(TAB.as_ptr() as *const i64, idx) };
        let s = _mm256_castsi256_pd(_mm256_add_epi64(t, _mm256_slli_epi64::<47>(ki)));
        let z = _mm256_fmadd_pd(c0, r, c1);
        let y = _mm256_fmadd_pd(c2, r, _mm256_set1_pd(1.0));
        let y = _mm256_fmadd_pd(z, _mm256_mul_pd(r, r), y);
        _mm256_cvtpd_ps(_mm256_mul_pd(y, s))
    };
    let lo = half(_mm256_cvtps_pd(_mm256_castps256_ps128(x)));
    let hi = half(_mm256_cvtps_pd(_mm256_extractf128_ps::<1>(x)));
    _mm256_insertf128_ps::<1>(_mm256_castps128_ps256(lo), hi)
}

/// [`FogParams::factor_in`] for EXP and EXP2 on 8 lanes, the same bits: the exponent is
/// formed in f32 as the scalar code does; a NaN or positive exponent gives 1 (expf >= 1
/// there, and NaN becomes 1), one below expf's underflow bound 0 (expf returns 0).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn factor8<const MODE: GLenum>(fp: &FogParams, c: std::arch::x86_64::__m256) -> std::arch::x86_64::__m256 {
    use std::arch::x86_64::*;
    let dc = _mm256_mul_ps(_mm256_set1_ps(fp.density), c);
    let e = if MODE == GL_EXP { dc } else { _mm256_mul_ps(dc, dc) };
    let x = _mm256_xor_ps(e, _mm256_set1_ps(-0.0));
    // min(x, 0) is 0 for NaN (minps returns its second operand then).
    let x = _mm256_min_ps(x, _mm256_setzero_ps());
    let bound = _mm256_set1_ps(f32::from_bits(0xC2CF_F1B4));
    let under = _mm256_cmp_ps::<_CMP_LT_OQ>(x, bound);
    // SAFETY: AVX2 and FMA (this function's features); the argument is in exp8's range.
    let f = unsafe { exp8(_mm256_max_ps(x, bound)) };
    // f in [0, 1] here: factor_in's clamp is min(f, 1).
    _mm256_andnot_ps(under, _mm256_min_ps(f, _mm256_set1_ps(1.0)))
}

/// The EXP / EXP2 per-fragment stage in explicit AVX2 + FMA: `apply`'s operations on a block
/// row at a time, with [`factor8`] for the expf that took most of the scalar stage's time
/// (measured: 150 ms for 20 full-screen exp-fogged layers, llvmpipe 90). Touches only the
/// fragments' colors, so blocks at the view's edge need no other path.
///
/// # Safety
/// The CPU supports AVX2 and FMA (`choose` checks both).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn apply_exp_avx2_tf<const MODE: GLenum>(ctx: &FragCtx, f: &mut Frags) {
    use std::arch::x86_64::*;
    let fs = ctx.state.fog.expect("fog stage without fog state");
    let persp = ctx.prim.persp as usize;
    let p = &ctx.planes[persp + ctx.state.fog_var];
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let base = p.a0 + p.dx * bx + p.dy * by;
    let q = &ctx.planes[0];
    let qbase = q.a0 + q.dx * bx + q.dy * by;
    let lanes = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
    // base + dx * i, then + dy * j, as the scalar sum (lane by lane).
    let c_row = _mm256_add_ps(_mm256_set1_ps(base), _mm256_mul_ps(_mm256_set1_ps(p.dx), lanes));
    let q_row = _mm256_add_ps(_mm256_set1_ps(qbase), _mm256_mul_ps(_mm256_set1_ps(q.dx), lanes));
    for j in 0..8 {
        if (f.mask >> (8 * j)) as u8 == 0 {
            continue;
        }
        let jf = j as f32;
        let mut c = _mm256_add_ps(c_row, _mm256_set1_ps(p.dy * jf));
        if persp == 1 {
            c = _mm256_div_ps(c, _mm256_add_ps(q_row, _mm256_set1_ps(q.dy * jf)));
        }
        // c.max(min).min(max): maxps/minps return the bound for a NaN c, as max does; a
        // zero's sign may differ, which the factor (exp of a zero is 1) does not see.
        let c = _mm256_min_ps(_mm256_max_ps(c, _mm256_set1_ps(p.min)), _mm256_set1_ps(p.max));
        // SAFETY: AVX2 and FMA (this function's features).
        let t = unsafe { factor8::<MODE>(&fs.params, c) };
        let u = _mm256_sub_ps(_mm256_set1_ps(1.0), t);
        let k = j * 8;
        for ch in 0..3 {
            let row = &mut f.rgba[ch][k..k + 8];
            // SAFETY: 8 lanes of a 64-entry channel array at k + 8 <= 64.
            unsafe {
                let v = _mm256_loadu_ps(row.as_ptr());
                let out = _mm256_add_ps(_mm256_mul_ps(t, v), _mm256_mul_ps(u, _mm256_set1_ps(fs.color[ch])));
                _mm256_storeu_ps(row.as_mut_ptr(), out);
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
fn apply_exp_avx2<const MODE: GLenum>(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 and FMA.
    unsafe { apply_exp_avx2_tf::<MODE>(ctx, f) }
}

/// Fog state of a draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub params: FogParams,
    /// Fog color, clamped.
    pub color: [f32; 4],
    /// The varying is the per-vertex factor, not the distance.
    pub per_vertex: bool,
}

/// The fog stage for a per-vertex factor, or per fragment in `mode`.
pub fn choose(per_vertex: bool, mode: GLenum) -> Stage {
    #[cfg(target_arch = "x86_64")]
    if !per_vertex && mode != GL_LINEAR && crate::base::cpu::use_avx2() && std::is_x86_feature_detected!("fma") {
        return if mode == GL_EXP { apply_exp_avx2::<GL_EXP> } else { apply_exp_avx2::<GL_EXP2> };
    }
    match (per_vertex, mode) {
        (true, _) => apply::<true, GL_LINEAR>,
        (false, GL_LINEAR) => apply::<false, GL_LINEAR>,
        (false, GL_EXP) => apply::<false, GL_EXP>,
        (false, _) => apply::<false, GL_EXP2>,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_at_extremes() {
        let lin = FogParams { mode: GL_LINEAR, density: 1.0, start: 0.0, end: 8.0 };
        assert_eq!(lin.factor(2.0), 0.75);
        assert_eq!(lin.factor(20.0), 0.0);
        assert_eq!(lin.factor(-3.0), 1.0);
        let exp = FogParams { mode: GL_EXP, density: 1.0, start: 0.0, end: 1.0 };
        assert_eq!(exp.factor(1e5), 0.0);
        let exp2 = FogParams { mode: GL_EXP2, density: 1e20, start: 0.0, end: 1.0 };
        assert_eq!(exp2.factor(1.0), 0.0);
        let degenerate = FogParams { mode: GL_LINEAR, density: 1.0, start: 5.0, end: 5.0 };
        assert!((0.0..=1.0).contains(&degenerate.factor(5.0)));
    }

    #[cfg(target_arch = "x86_64")]
    fn avx2_fma() -> bool {
        crate::base::cpu::use_avx2() && std::is_x86_feature_detected!("fma")
    }

    /// exp8 against libm's expf: every float of [-0x1.9fe368p6, -87] (the subnormal
    /// results), 2^20 random floats of [-104, 0], and the ends. glibc (2.28 and later) gives
    /// the same bits (the algorithm is its expf's); another libm may round differently, within
    /// one ulp (both are then within about 0.5 ulp of exp).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn exp8_matches_libm() {
        use std::arch::x86_64::*;
        if !avx2_fma() {
            eprintln!("SKIPPED exp8_matches_libm: no AVX2 + FMA on this CPU");
            return;
        }
        let mut rng = crate::test_rng::XorShift(0x0DDB_1A5E_5BAD_5EED);
        let lo = 0xC2CF_F1B4u32;
        let hi = (-87.0f32).to_bits();
        let mut xs: Vec<f32> = (hi..=lo).map(f32::from_bits).collect();
        xs.extend((0..1 << 20).map(|_| -104.0 * ((rng.next() >> 40) as f32 / (1u64 << 24) as f32)));
        xs.extend([0.0, -0.0, -1e-30, -1.0, -88.0, f32::from_bits(lo)]);
        let (mut differ, mut max_ulp) = (0usize, 0i64);
        for chunk in xs.chunks(8) {
            let mut v = [0.0f32; 8];
            v[..chunk.len()].copy_from_slice(chunk);
            let mut out = [0.0f32; 8];
            // SAFETY: AVX2 and FMA checked above; 8-lane load and store of local arrays.
            unsafe { _mm256_storeu_ps(out.as_mut_ptr(), exp8(_mm256_loadu_ps(v.as_ptr()))) };
            for (x, y) in v.iter().zip(out) {
                let want = x.exp();
                if want.to_bits() != y.to_bits() {
                    differ += 1;
                    max_ulp = max_ulp.max((want.to_bits() as i64 - y.to_bits() as i64).abs());
                }
            }
        }
        eprintln!("exp8 vs libm expf: {} inputs, {differ} differ, max {max_ulp} ulp", xs.len());
        assert!(max_ulp <= 1);
        #[cfg(all(target_os = "linux", target_env = "gnu"))]
        assert_eq!(differ, 0, "glibc's expf bits expected");
    }

    /// The AVX2 EXP and EXP2 stages give `apply`'s colors, bit for bit (up to exp8's bound
    /// on a libm other than glibc), over 3000 random blocks: random densities (zero
    /// included), fog colors, planes (perspective or not; distances negative, huge and
    /// tiny), NaN and out-of-range colors, random coverage.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn exp_stages_avx2_match_scalar() {
        use crate::base::geom::{Plane, Rect};
        use crate::framebuffer::view::FbPtrs;
        use crate::framebuffer::{ColorKind, Framebuffer};
        use crate::raster::setup::{Coverage, Prim};
        if !avx2_fma() {
            eprintln!("SKIPPED exp_stages_avx2_match_scalar: no AVX2 + FMA on this CPU");
            return;
        }
        let mut rng = crate::test_rng::XorShift(0x7A3F_00C1_9E42_D1B5);
        let unit = |rng: &mut crate::test_rng::XorShift| (rng.next() >> 40) as f32 / (1u64 << 24) as f32;
        let rect = Rect { x0: 0, y0: 0, x1: 64, y1: 64 };
        let mut fb = Framebuffer::new(64, 64, ColorKind::Rgba8, 0, false, false).unwrap();
        let (mut lanes, mut differ) = (0usize, 0usize);
        for n in 0..3000 {
            let mode = if n % 2 == 0 { GL_EXP } else { GL_EXP2 };
            let persp = rng.next() % 2 == 0;
            let density = match rng.next() % 8 {
                0 => 0.0,
                1 => 50.0 * unit(&mut rng),
                _ => 0.3 * unit(&mut rng),
            };
            let scale = [0.01f32, 1.0, 30.0, 1e4][(rng.next() % 4) as usize];
            let plane = |rng: &mut crate::test_rng::XorShift, s: f32| Plane {
                a0: s * (2.0 * unit(rng) - 0.5),
                dx: s * (unit(rng) - 0.5) / 8.0,
                dy: s * (unit(rng) - 0.5) / 8.0,
                min: -s,
                max: s * 2.0,
            };
            let q =
                Plane { a0: 0.5 + unit(&mut rng), dx: 0.01 * (unit(&mut rng) - 0.5), dy: 0.01, min: 0.0, max: 1e30 };
            let fogp = plane(&mut rng, scale);
            // planes[0] is 1/w under perspective; the fog varying follows at fog_var (4).
            let planes = [q, q, q, q, q, fogp];
            let prim = Prim {
                cov: Coverage::Rect,
                bbox: rect,
                ref_x: 0,
                ref_y: 0,
                z: Default::default(),
                persp,
                var_off: 0,
                nvar: 0,
                state: 0,
                back: false,
            };
            let fog = FogState {
                params: FogParams { mode, density, start: 0.0, end: 1.0 },
                color: [unit(&mut rng), unit(&mut rng), unit(&mut rng), 1.0],
                per_vertex: false,
            };
            let params =
                crate::fragment::FragmentParams { fog: Some(fog), ..crate::fragment::FragmentParams::all_off() };
            let state = crate::fragment::DrawState::new(&params, &fb);
            let ctx = FragCtx { prim: &prim, planes: &planes, state: &state };
            let mut f = Frags::new();
            (f.x0, f.y0, f.mask) = (8 * (rng.next() % 8) as i32, 8 * (rng.next() % 8) as i32, rng.next() & rng.next());
            for c in 0..4 {
                for k in 0..64 {
                    let u = unit(&mut rng);
                    f.rgba[c][k] = match rng.next() % 16 {
                        0 => f32::NAN,
                        1 => u * 3.0 - 1.0,
                        _ => u,
                    };
                }
            }
            let mut g = Frags::new();
            (g.x0, g.y0, g.mask, g.rgba) = (f.x0, f.y0, f.mask, f.rgba);
            // SAFETY: the only view of the framebuffer (neither stage touches it).
            let mut v = unsafe { TileView::new(FbPtrs::new(&mut fb), rect) };
            if mode == GL_EXP {
                apply_exp_avx2::<GL_EXP>(&ctx, &mut f, &mut v);
                apply::<false, GL_EXP>(&ctx, &mut g, &mut v);
            } else {
                apply_exp_avx2::<GL_EXP2>(&ctx, &mut f, &mut v);
                apply::<false, GL_EXP2>(&ctx, &mut g, &mut v);
            }
            for c in 0..4 {
                for k in 0..64 {
                    let (a, b) = (f.rgba[c][k], g.rgba[c][k]);
                    lanes += 1;
                    if a.to_bits() != b.to_bits() {
                        differ += 1;
                        // One ulp of the factor moves a color by at most about 2^-23.
                        assert!((a - b).abs() <= 1e-6, "block {n} ch {c} lane {k}: {a} vs {b}");
                    }
                }
            }
        }
        eprintln!("fog exp stages: {lanes} lanes, {differ} differ from the scalar stage");
        #[cfg(all(target_os = "linux", target_env = "gnu"))]
        assert_eq!(differ, 0);
    }
}
