//! Phong shading (GL_WIN_phong_shading): with glShadeModel(GL_PHONG_WIN) and lighting on,
//! the vertex stage does not light; it passes each vertex's eye normal (and its eye
//! position when a light is positional or the viewer is local, and its color for color
//! material) as varyings, interpolated perspective-correctly like texture coordinates. This
//! stage, in place of color interpolation (`shade`), renormalises the normal at each
//! fragment and evaluates the whole GL 1.5 lighting equation there (`base::light::eval`,
//! the code per-vertex lighting runs): every light, attenuation, spot, two-sided lighting
//! (the back material and the reversed normal on back faces, `Prim::back`), color material
//! (the interpolated color), emission, global ambient, separate specular (the specular sum
//! is the fragment's secondary color, which [`color_sum`] adds after texturing). Texturing,
//! color sum and fog then run as in the fixed pipeline. GL_PHONG_HINT_WIN GL_FASTEST
//! renormalises with the CPU's reciprocal square root estimate
//! (`base::light::fast_normalize_or_zero`), the other hints exactly in f32.

use super::{bits, clamp, row_bits, FragCtx, Frags, Rows, Stage};
use crate::base::geom::Plane;
#[cfg(target_arch = "x86_64")]
use crate::base::light::avx;
use crate::base::light::{eval, fast_normalize_or_zero, light_lanes, FaceConst, Material, Model, PreLight, LANES};
use crate::framebuffer::view::TileView;
use glam::Vec3;

/// What the stage lights with, fixed for the snapshot (the context makes a new snapshot when
/// any of it changes).
#[derive(Clone, Debug, PartialEq)]
pub struct PhongState {
    pub lights: Vec<PreLight>,
    /// Front and back.
    pub material: [Material; 2],
    pub model: Model,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    pub two_side: bool,
    /// Per face, the material parameters the interpolated color replaces (color material,
    /// `base::light::MAT_*` bits); 0 without color material.
    pub track: [u8; 2],
    /// GL_PHONG_HINT_WIN is GL_FASTEST.
    pub fast: bool,
    /// The eye position is a varying (after the normal).
    pub position: bool,
}

impl PhongState {
    /// Whether the equation reads the eye position: some light is positional (attenuation,
    /// direction to the light, spot) or the viewer is local.
    pub fn needs_position(lights: &[PreLight], local_viewer: bool) -> bool {
        local_viewer || lights.iter().any(|l| l.positional)
    }
}

/// Plane `k`'s value at pixel (i, j) of the block whose offset from the primitive's
/// reference pixel is (bx, by), times `w` (1/(1/w) for perspective-correct primitives), as
/// `shade` evaluates planes.
#[inline(always)]
fn at(ctx: &FragCtx, persp: usize, (bx, by): (f32, f32), k: usize, i: f32, j: f32, w: f32) -> f32 {
    let p = &ctx.planes[persp + k];
    let row = p.a0 + p.dx * bx + p.dy * by + p.dy * j;
    clamp((row + p.dx * i) * w, p.min, p.max)
}

/// The renormalised normal: exact (glam's normalize_or_zero) or `FAST`.
#[inline(always)]
fn renormalise<const FAST: bool>(n: Vec3) -> Vec3 {
    if FAST {
        fast_normalize_or_zero(n)
    } else {
        n.normalize_or_zero()
    }
}

/// Plane `p` over a block row's eight pixels (row `j`, block offset `b`), times `w`, as
/// [`at`] per lane.
#[inline(always)]
fn plane_lanes(p: &Plane, b: (f32, f32), j: f32, w: &[f32; LANES]) -> [f32; LANES] {
    let row = p.a0 + p.dx * b.0 + p.dy * b.1 + p.dy * j;
    let mut o = [0f32; LANES];
    for (i, oi) in o.iter_mut().enumerate() {
        *oi = clamp((row + p.dx * i as f32) * w[i], p.min, p.max);
    }
    o
}

/// [`renormalise`] over lanes (`neg`: then reversed, for back faces): exactly glam's
/// `normalize_or_zero` per lane (1 / sqrt of the dot product in its order, zero unless that
/// is finite and positive), or with `FAST` [`fast_normalize_or_zero`]'s estimate (rsqrtps,
/// the instruction rsqrtss is the one-lane form of).
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn renormalise_lanes<const FAST: bool>(n: &mut [[f32; LANES]; 3], neg: bool) {
    let mut l2 = [0f32; LANES];
    for i in 0..LANES {
        l2[i] = n[0][i] * n[0][i] + n[1][i] * n[1][i] + n[2][i] * n[2][i];
    }
    let mut r = [0f32; LANES];
    if FAST {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::x86_64::*;
            // SAFETY: SSE is part of x86-64; unaligned loads and stores of 4 of the 8 lanes.
            unsafe {
                for h in [0, 4] {
                    _mm_storeu_ps(r.as_mut_ptr().add(h), _mm_rsqrt_ps(_mm_loadu_ps(l2.as_ptr().add(h))));
                }
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        for i in 0..LANES {
            r[i] = crate::base::light::fast_rsqrt(l2[i]);
        }
        for i in 0..LANES {
            // fast_normalize_or_zero's test: a zero or non-finite length gives zero.
            #[allow(clippy::eq_op)]
            let ok = l2[i] > 0.0 && l2[i] - l2[i] == 0.0;
            r[i] = if ok { r[i] } else { 0.0 };
        }
    } else {
        for i in 0..LANES {
            let rcp = 1.0 / l2[i].sqrt();
            #[allow(clippy::eq_op)]
            let ok = rcp > 0.0 && rcp - rcp == 0.0;
            r[i] = if ok { rcp } else { 0.0 };
        }
    }
    if neg {
        for x in &mut r {
            *x = -*x;
        }
    }
    for c in n.iter_mut() {
        for i in 0..LANES {
            c[i] *= r[i];
        }
    }
}

/// One fragment at a time with [`eval`]: with color material, where each fragment has its
/// own material.
#[inline(always)]
fn scalar<const FAST: bool>(ctx: &FragCtx, f: &mut Frags) {
    let Some(ph) = ctx.state.phong.as_deref() else { return };
    let persp = ctx.prim.persp as usize;
    let b = ((f.x0 - ctx.prim.ref_x) as f32, (f.y0 - ctx.prim.ref_y) as f32);
    let q = &ctx.planes[0];
    let qbase = q.a0 + q.dx * b.0 + q.dy * b.1;
    let back = ph.two_side && ctx.prim.back;
    let face = back as usize;
    let track = ph.track[face];
    let nv = ctx.state.phong_var;
    for k in bits(f.mask) {
        let (i, j) = ((k & 7) as f32, (k >> 3) as f32);
        let w = if persp == 1 { 1.0 / (qbase + q.dy * j + q.dx * i) } else { 1.0 };
        let at = |k: usize| at(ctx, persp, b, k, i, j, w);
        let mut n = renormalise::<FAST>(Vec3::new(at(nv), at(nv + 1), at(nv + 2)));
        if back {
            n = -n;
        }
        let v = if ph.position { Vec3::new(at(nv + 3), at(nv + 4), at(nv + 5)) } else { Vec3::ZERO };
        let mut m = ph.material[face];
        if track != 0 {
            m.take_color(track, [at(0), at(1), at(2), at(3)]);
        }
        let out = eval(&ph.lights, &m, &ph.model, v, n);
        for (ch, &o) in f.rgba.iter_mut().zip(&out[..4]) {
            ch[k] = o;
        }
        if ph.model.separate {
            for (ch, &o) in f.secondary.iter_mut().zip(&out[4..7]) {
                ch[k] = o;
            }
        }
    }
}

/// A block row's eight pixels at a time with [`light_lanes`] (`AVX`: its explicit AVX2 form),
/// without color material: the material is the face's. The lane functions are bit for bit
/// [`eval`] (the vertex stage's batch path relies on it, and tests it), and the interpolation
/// and renormalisation are [`scalar`]'s per lane, so both paths give the same colors.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn rows<const AVX: bool, const FAST: bool>(ctx: &FragCtx, f: &mut Frags) {
    let Some(ph) = ctx.state.phong.as_deref() else { return };
    let persp = ctx.prim.persp as usize;
    let b = ((f.x0 - ctx.prim.ref_x) as f32, (f.y0 - ctx.prim.ref_y) as f32);
    let q = &ctx.planes[0];
    let qbase = q.a0 + q.dx * b.0 + q.dy * b.1;
    let back = ph.two_side && ctx.prim.back;
    let face = back as usize;
    let fc = FaceConst::new(&ph.material[face], ph.model.ambient, &ph.lights);
    let nv = ctx.state.phong_var;
    let local = ph.model.local_viewer;
    for j in Rows::<false>::new(row_bits(f.mask)) {
        let jf = j as f32;
        // Per lane, `scalar`'s operations in its order (plain loops over the lanes, which
        // the compiler vectorizes): 1/(1/w), the planes, the renormalisation.
        let mut w = [1f32; LANES];
        if persp == 1 {
            for (i, wi) in w.iter_mut().enumerate() {
                *wi = 1.0 / (qbase + q.dy * jf + q.dx * i as f32);
            }
        }
        let lanes = |k: usize| plane_lanes(&ctx.planes[persp + k], b, jf, &w);
        let mut n = [lanes(nv), lanes(nv + 1), lanes(nv + 2)];
        renormalise_lanes::<FAST>(&mut n, back);
        let mut v = [[0f32; LANES]; 3];
        let mut e = [[0f32; LANES], [0.0; LANES], [1.0; LANES]];
        if ph.position {
            v = [lanes(nv + 3), lanes(nv + 4), lanes(nv + 5)];
            if local {
                e = [v[0].map(|x| -x), v[1].map(|x| -x), v[2].map(|x| -x)];
                renormalise_lanes::<false>(&mut e, false);
            }
        }
        let mut prim = [[fc.base.x; LANES], [fc.base.y; LANES], [fc.base.z; LANES]];
        let mut spec = [[0f32; LANES]; 3];
        for (l, lc) in ph.lights.iter().zip(&fc.lights) {
            #[cfg(target_arch = "x86_64")]
            if AVX {
                // SAFETY: AVX is only set by the AVX2 stage, chosen when the CPU has AVX2.
                unsafe {
                    avx::light_lanes(l, lc, fc.shininess, local, ph.model.separate, &v, &n, &e, &mut prim, &mut spec)
                };
                continue;
            }
            light_lanes(l, lc, fc.shininess, local, ph.model.separate, &v, &n, &e, &mut prim, &mut spec);
        }
        // 2.14.6: both colors are clamped to [0, 1].
        let cl = |x: f32| x.max(0.0).min(1.0);
        for i in 0..LANES {
            let k = j * 8 + i;
            for c in 0..3 {
                f.rgba[c][k] = cl(prim[c][i]);
            }
            f.rgba[3][k] = cl(fc.alpha);
            if ph.model.separate {
                for c in 0..3 {
                    f.secondary[c][k] = cl(spec[c][i]);
                }
            }
        }
    }
}

fn scalar_exact(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    scalar::<false>(ctx, f)
}

fn scalar_fast(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    scalar::<true>(ctx, f)
}

fn rows_exact(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    rows::<false, false>(ctx, f)
}

fn rows_fast(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    rows::<false, true>(ctx, f)
}

/// # Safety
/// The CPU supports AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn rows_avx2<const FAST: bool>(ctx: &FragCtx, f: &mut Frags) {
    rows::<true, FAST>(ctx, f)
}

#[cfg(target_arch = "x86_64")]
fn rows_exact_avx2(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { rows_avx2::<false>(ctx, f) }
}

#[cfg(target_arch = "x86_64")]
fn rows_fast_avx2(ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { rows_avx2::<true>(ctx, f) }
}

/// The Phong lighting stage for `s`: per fragment with color material, else per block row
/// in lanes (AVX2 when the CPU has it).
pub fn choose(s: &PhongState) -> Stage {
    if s.track != [0, 0] {
        return if s.fast { scalar_fast } else { scalar_exact };
    }
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        return if s.fast { rows_fast_avx2 } else { rows_exact_avx2 };
    }
    if s.fast {
        rows_fast
    } else {
        rows_exact
    }
}

/// Color sum (3.9) of the secondary colors this stage computed (separate specular): the
/// fragment's own, where `color_sum` interpolates a varying.
fn add_secondary(_ctx: &FragCtx, f: &mut Frags, _fb: &mut TileView) {
    for k in bits(f.mask) {
        for c in 0..3 {
            f.rgba[c][k] = (f.rgba[c][k] + f.secondary[c][k]).max(0.0).min(1.0);
        }
    }
}

/// The color-sum stage of Phong shading with separate specular.
pub fn color_sum() -> Stage {
    add_secondary
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::base::geom::Rect;
    use crate::framebuffer::{ColorKind, Framebuffer};
    use crate::raster::setup::{Coverage, Prim};

    /// The block-row lanes (portable and AVX2) give the per-fragment path's colors, for random
    /// planes, lights (directional, point, spot, attenuated), local and infinite viewers,
    /// two-sided lighting on back faces, separate specular, both hints.
    #[test]
    fn lanes_match_per_fragment() {
        let mut rng = crate::test_rng::XorShift(0x5EED_0F9A_0B0E_5A11);
        let unit = |rng: &mut crate::test_rng::XorShift| (rng.next() >> 40) as f32 / (1u64 << 24) as f32;
        let fb = Framebuffer::new(64, 64, ColorKind::Rgba8, 0, false, false).unwrap();
        let avx2 = cfg!(target_arch = "x86_64") && crate::base::cpu::use_avx2();
        let mut compared = 0usize;
        for n in 0..400 {
            let mut lights = Vec::new();
            for k in 0..1 + rng.next() % 4 {
                let positional = k % 2 == 1 || rng.next() % 3 == 0;
                let pos = Vec3::new(unit(&mut rng) * 4.0 - 2.0, unit(&mut rng) * 4.0 - 2.0, unit(&mut rng) * 2.0 - 3.0);
                let pos = if positional { pos } else { pos.normalize() };
                let spot = positional && rng.next() % 2 == 0;
                lights.push(PreLight {
                    pos,
                    positional,
                    half_inf: (pos + Vec3::Z).normalize_or_zero(),
                    spot,
                    spot_dir: Vec3::new(0.1, -0.2, -1.0).normalize(),
                    cos_cutoff: 0.8,
                    spot_exponent: if rng.next() % 2 == 0 { 0.0 } else { 4.5 },
                    attenuation: if rng.next() % 2 == 0 { [1.0, 0.0, 0.0] } else { [0.5, 0.2, 0.05] },
                    ambient: Vec3::splat(0.05),
                    diffuse: Vec3::new(0.7, 0.6, 0.5),
                    specular: Vec3::splat(0.9),
                });
            }
            let local_viewer = rng.next() % 2 == 0;
            let mut material = [Material::default(); 2];
            material[0].specular = [0.8, 0.8, 0.8, 1.0];
            material[0].shininess = [0.0, 10.0, 37.5, 128.0][(rng.next() % 4) as usize];
            material[1].diffuse = [0.2, 0.9, 0.3, 0.5];
            material[1].shininess = 5.0;
            let ph = PhongState {
                position: PhongState::needs_position(&lights, local_viewer),
                lights,
                material,
                model: Model { ambient: [0.1, 0.1, 0.1, 1.0], local_viewer, separate: rng.next() % 2 == 0 },
                two_side: rng.next() % 2 == 0,
                track: [0, 0],
                fast: n % 2 == 1,
            };
            let params = crate::fragment::FragmentParams {
                phong: Some(std::sync::Arc::new(ph.clone())),
                ..crate::fragment::FragmentParams::all_off()
            };
            let state = crate::fragment::DrawState::new(&params, &fb);
            let persp = rng.next() % 2 == 0;
            // Colors (unused without color material), then the normal and position planes.
            let mut planes = vec![Plane { a0: 0.5, dx: 0.0, dy: 0.0, min: 0.5, max: 0.5 }; 1 + state.phong_var + 6];
            planes[0] =
                Plane { a0: 0.5 + unit(&mut rng), dx: 0.01 * (unit(&mut rng) - 0.5), dy: 0.01, min: 0.0, max: 1e30 };
            for p in &mut planes[1 + state.phong_var..] {
                let a0 = unit(&mut rng) * 2.0 - 1.0;
                *p = Plane {
                    a0,
                    dx: (unit(&mut rng) - 0.5) * 0.1,
                    dy: (unit(&mut rng) - 0.5) * 0.1,
                    min: -3.0,
                    max: 3.0,
                };
            }
            let prim = Prim {
                cov: Coverage::Rect,
                bbox: Rect { x0: 0, y0: 0, x1: 64, y1: 64 },
                ref_x: 0,
                ref_y: 0,
                z: Default::default(),
                persp,
                var_off: 0,
                nvar: 0,
                state: 0,
                back: rng.next() % 2 == 0,
            };
            let ctx = FragCtx { prim: &prim, planes: &planes[persp as usize ^ 1..], state: &state };
            let mut f = Frags::new();
            (f.x0, f.y0, f.mask) = (8 * (rng.next() % 8) as i32, 8 * (rng.next() % 8) as i32, rng.next() | 1);
            let mut outs = Vec::new();
            let mut g = Frags::new();
            (g.x0, g.y0, g.mask) = (f.x0, f.y0, f.mask);
            if ph.fast {
                scalar::<true>(&ctx, &mut f);
                rows::<false, true>(&ctx, &mut g);
            } else {
                scalar::<false>(&ctx, &mut f);
                rows::<false, false>(&ctx, &mut g);
            }
            outs.push(g);
            #[cfg(target_arch = "x86_64")]
            if avx2 {
                let mut h = Frags::new();
                (h.x0, h.y0, h.mask) = (f.x0, f.y0, f.mask);
                // SAFETY: the CPU has AVX2 (checked above).
                unsafe {
                    if ph.fast {
                        rows_avx2::<true>(&ctx, &mut h)
                    } else {
                        rows_avx2::<false>(&ctx, &mut h)
                    }
                };
                outs.push(h);
            }
            for g in &outs {
                for k in bits(f.mask) {
                    for c in 0..4 {
                        assert_eq!(f.rgba[c][k], g.rgba[c][k], "block {n} pixel {k} channel {c}");
                    }
                    if ph.model.separate {
                        for c in 0..3 {
                            assert_eq!(f.secondary[c][k], g.secondary[c][k], "block {n} pixel {k} secondary {c}");
                        }
                    }
                    compared += 1;
                }
            }
        }
        eprintln!("phong lanes against per-fragment: {compared} pixels equal");
    }
}
