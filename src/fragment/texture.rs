//! Texturing (3.8): per fragment and per enabled unit, the texture coordinates are
//! interpolated (perspective-correct: s/q, t/q, r/q from planes of s/w, t/w, r/w, q/w), the
//! level of detail computed, the texture sampled, and the units' environment functions
//! applied in unit order (3.8.13), each to the previous unit's result.
//!
//! Level of detail: one λ per 2x2 quad (pixels (2i, 2j) to (2i + 1, 2j + 1) of the window),
//! as llvmpipe does, from the differences of the coordinates across the quad taken at its
//! upper-left pixel (the top-left of a y-down raster, llvmpipe's reference pixel):
//! ∂/∂x = c(x0 + 1, y0 + 1) - c(x0, y0 + 1), ∂/∂y = c(x0, y0 + 1) - c(x0, y0). These are the
//! exact derivatives for affine coordinates and a one-pixel secant under perspective.
//! ρ is the exact formula of 3.8.8 on them (no approximation of the norm, unlike llvmpipe's
//! default, so λ = log2 ρ exactly for screen-aligned mappings): λ = ½ log2 ρ². For cube maps
//! the differences are those of the face coordinates (`quad_rho2_cube`). log2 is
//! libm's, except in the AVX2 fast stage, which takes an 8-lane polynomial within 1 ulp of
//! it and exact at powers of two ([`sample::log2_8_avx2`]).
//!
//! Two stages: the general one (any number of units, any target, filter, wrap mode and
//! environment, through `texture::sample` and `texture::env`), and a fast one for the common
//! case of units whose textures [`fast::eligible`] takes (2D, color, REPEAT on power-of-two
//! sizes or CLAMP_TO_EDGE), one unit with any environment or several without COMBINE:
//! integer filtering (`texture::fast`), MODULATE, REPLACE and DECAL on RGB and RGBA textures
//! applied directly, the other fixed environments as constant-mode instances of
//! `env::fixed`. Its AVX2 build filters two adjacent quads
//! (8 pixels) at once when they share their levels ([`fast::avx2::filter8_regs`], bit for bit the
//! scalar sampler) and selects the levels of a block's 16 quads in vector lanes.
//! Anisotropic textures (EXT_texture_filter_anisotropic, [`sample::anisotropic`]) take
//! stages of their own, chosen at validation so that isotropic draws run exactly the code
//! above: `fast_aniso_stage` for fast-eligible ones (N fixed-point lookups per pixel along
//! the quad's major axis, averaged) and the general stage's `ANISO` instance for the rest
//! ([`sample::sample_aniso`]); N and λ' per quad by [`sample::probe_count`]. Both stages
//! use the same level selection ([`sample::select_levels`]; the fast stage through the
//! draw's [`LevelSelect`], skipping λ when it cannot matter).

use super::{FragCtx, Frags, Stage};
use crate::base::geom::Plane;
use crate::base::limits::MAX_UNITS;
use crate::framebuffer::view::TileView;
use crate::gl::*;
use crate::texture::env::{self, TexEnv};
use crate::texture::fast::{self, Level};
use crate::texture::format::{self, Base};
use crate::texture::object::TextureObject;
use crate::texture::sample::{self, LevelSelect, Selection};
use std::sync::Arc;

/// A texture a draw samples.
#[derive(Clone, Debug)]
pub struct TextureUnitState {
    /// The texture unit (GL_TEXTUREi - GL_TEXTURE0).
    pub unit: usize,
    pub obj: Arc<TextureObject>,
    pub env: TexEnv,
    pub base: Base,
    /// Texels of the base level (width, height, depth), scaling coordinate derivatives.
    pub size: [f32; 3],
    /// Level selection on face 0 (2D textures: the fast stage), prepared for `obj`.
    pub select: LevelSelect,
}

/// The first `N` of s/q, t/q, r/q at the 64 pixels of the block whose first pixel is at
/// (bx, by) relative to the planes' reference point (covered or not: quads need their
/// neighbours). When perspective, the planes interpolate s/w, ..., q/w and the 1/w cancels.
#[inline(always)]
fn block_coords<const N: usize>(pl: &[Plane], bx: f32, by: f32, out: &mut [[f32; 64]; N]) {
    let pq = pl[3];
    for k in 0..64 {
        let (x, y) = (bx + (k & 7) as f32, by + (k >> 3) as f32);
        let q = pq.a0 + pq.dx * x + pq.dy * y;
        let q = if q != 0.0 { q } else { f32::MIN_POSITIVE };
        for (c, o) in out.iter_mut().enumerate() {
            o[k] = (pl[c].a0 + pl[c].dx * x + pl[c].dy * y) / q;
        }
    }
}

/// The pixels (bits of a block mask) of quad `q` (0..16, row-major in 2x2 steps).
#[inline(always)]
fn quad_bits(q: usize) -> u64 {
    0x0303u64 << ((q >> 2) * 16 + (q & 3) * 2)
}

/// λ (before any bias) of quad `q` from the block's coordinates `c`, scaled by `size` texels
/// (axes of size 0 do not count). See the module doc for the differences used.
#[inline(always)]
fn quad_lambda<const N: usize>(c: &[[f32; 64]; N], size: [f32; 3], q: usize) -> f32 {
    0.5 * quad_rho2(c, size, q).log2()
}

/// ρ² of quad `q`: max(|∂/∂x|², |∂/∂y|²) in texels, as [`quad_lambda`] takes its log2.
#[inline(always)]
fn quad_rho2<const N: usize>(c: &[[f32; 64]; N], size: [f32; 3], q: usize) -> f32 {
    let p0 = (q >> 2) * 16 + 8 + (q & 3) * 2;
    let (px, py) = (p0 + 1, p0 - 8);
    let (mut rx, mut ry) = (0.0f32, 0.0f32);
    for k in 0..N {
        if size[k] != 0.0 {
            let dx = (c[k][px] - c[k][p0]) * size[k];
            let dy = (c[k][p0] - c[k][py]) * size[k];
            rx += dx * dx;
            ry += dy * dy;
        }
    }
    rx.max(ry)
}

/// ρ² of quad `q` of a cube map: 3.8.8 takes the derivatives of the face coordinates (3.8.6),
/// here of the quad's three reference pixels projected onto the face that the first pixel of
/// the quad in `mask` (a fragment of the primitive) selects, scaled by the face size. (The
/// direction's own derivatives are not those: across a face its two varying components span
/// 2, not 1, and which two vary depends on the face. A reference pixel outside the primitive
/// may point past the face's edge, at another face.)
#[inline]
fn quad_rho2_cube(c: &[[f32; 64]; 3], size: [f32; 3], q: usize, mask: u64) -> f32 {
    let p0 = (q >> 2) * 16 + 8 + (q & 3) * 2;
    let (px, py) = (p0 + 1, p0 - 8);
    let covered = mask & quad_bits(q);
    let f0 = if covered != 0 { covered.trailing_zeros() as usize } else { p0 };
    let face = sample::cube_face(c[0][f0], c[1][f0], c[2][f0]);
    let on = |p: usize| sample::cube_coords_on(face, c[0][p], c[1][p], c[2][p]);
    let ((s0, t0), (sx, tx), (sy, ty)) = (on(p0), on(px), on(py));
    let (dsx, dtx) = ((sx - s0) * size[0], (tx - t0) * size[1]);
    let (dsy, dty) = ((s0 - sy) * size[0], (t0 - ty) * size[1]);
    (dsx * dsx + dtx * dtx).max(dsy * dsy + dty * dty)
}

/// The footprint of quad `q` for an anisotropic lookup: (|∂/∂x|², |∂/∂y|²) in texels and
/// the coordinate derivative (s, t) of the longer one, from the same differences as
/// [`quad_rho2`] (so max of the two squares is its ρ²).
#[inline(always)]
fn quad_footprint<const N: usize>(c: &[[f32; 64]; N], size: [f32; 3], q: usize) -> (f32, f32, [f32; 2]) {
    let p0 = (q >> 2) * 16 + 8 + (q & 3) * 2;
    let (px, py) = (p0 + 1, p0 - 8);
    let (mut rx, mut ry) = (0.0f32, 0.0f32);
    let (mut ax, mut ay) = ([0.0f32; 2], [0.0f32; 2]);
    for k in 0..2 {
        if size[k] != 0.0 {
            ax[k] = c[k][px] - c[k][p0];
            ay[k] = c[k][p0] - c[k][py];
            let (dx, dy) = (ax[k] * size[k], ay[k] * size[k]);
            rx += dx * dx;
            ry += dy * dy;
        }
    }
    (rx, ry, if rx >= ry { ax } else { ay })
}

/// The general stage. `ANISO`: some unit's texture is [`sample::anisotropic`]; those units
/// take [`sample::probe_count`] probes per pixel along the quad's major axis. Without it
/// (every isotropic draw) the anisotropic code is not compiled in.
fn apply<const ANISO: bool>(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let units = &ctx.state.texture;
    let persp = ctx.prim.persp as usize;
    let base = persp + ctx.state.tex_var;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let mut coords = [[[0.0f32; 64]; 3]; MAX_UNITS];
    let mut lambdas = [[0.0f32; 16]; MAX_UNITS];
    // Per unit and quad: the probe count (1: isotropic) and the major axis in coordinates.
    let mut probes = [[(1u32, [0.0f32; 2]); 16]; MAX_UNITS];
    for (k, t) in units.iter().enumerate() {
        block_coords::<3>(&ctx.planes[base + 4 * k..base + 4 * k + 4], bx, by, &mut coords[k]);
        let cube = t.obj.target == GL_TEXTURE_CUBE_MAP;
        let aniso = ANISO && sample::anisotropic(&t.obj);
        for (q, l) in lambdas[k].iter_mut().enumerate() {
            if f.mask & quad_bits(q) != 0 {
                let lambda = if cube {
                    0.5 * quad_rho2_cube(&coords[k], t.size, q, f.mask).log2()
                } else if aniso {
                    let (rx, ry, axis) = quad_footprint(&coords[k], t.size, q);
                    let n = sample::probe_count(rx, ry, t.obj.max_anisotropy);
                    probes[k][q] = (n, axis);
                    // λ' = log2(Pmax / N); for N = 1 the isotropic λ of `quad_lambda`
                    // (the same operations on the same values).
                    let lam = 0.5 * rx.max(ry).log2();
                    if n > 1 {
                        lam - (n as f32).log2()
                    } else {
                        lam
                    }
                } else {
                    quad_lambda(&coords[k], t.size, q)
                };
                *l = lambda + t.env.lod_bias;
            }
        }
    }
    for i in super::bits(f.mask) {
        let q = (i >> 4) * 4 + ((i & 7) >> 1);
        // GL_TEXTUREi sources of combine (ARB_texture_env_crossbar) read any unit's texel;
        // a unit that samples nothing reads as (0, 0, 0, 1).
        let mut texels = [[0.0, 0.0, 0.0, 1.0]; MAX_UNITS];
        for (k, t) in units.iter().enumerate() {
            let c = &coords[k];
            let str = [c[0][i], c[1][i], c[2][i]];
            texels[t.unit] = if ANISO {
                let (n, axis) = probes[k][q];
                sample::sample_aniso(&t.obj, str, lambdas[k][q], n, axis)
            } else {
                sample::sample(&t.obj, str, lambdas[k][q])
            };
        }
        let primary = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
        let mut c = primary;
        for t in units {
            c = env::apply(&t.env, t.base, texels[t.unit], c, primary, &texels);
        }
        for (ch, &v) in f.rgba.iter_mut().zip(&c) {
            ch[i] = v;
        }
    }
}

/// Environments the fast stage applies itself (table 3.22 rows for RGB and RGBA); anything
/// else goes through `env::apply` after fast sampling.
const MODULATE_RGBA: u8 = 0;
const MODULATE_RGB: u8 = 1;
const REPLACE_RGBA: u8 = 2;
/// REPLACE on RGB and DECAL on RGB: (Ct, Af).
const REPLACE_RGB: u8 = 3;
const DECAL_RGBA: u8 = 4;
const OTHER: u8 = 5;

fn env_op(env: &TexEnv, base: Base) -> u8 {
    match (env.mode, base) {
        (GL_MODULATE, Base::Rgba) => MODULATE_RGBA,
        (GL_MODULATE, Base::Rgb) => MODULATE_RGB,
        (GL_REPLACE, Base::Rgba) => REPLACE_RGBA,
        (GL_REPLACE | GL_DECAL, Base::Rgb) => REPLACE_RGB,
        (GL_DECAL, Base::Rgba) => DECAL_RGBA,
        _ => OTHER,
    }
}

/// Apply environment `OP` to the block: `tex` holds the stored texel words (all 64 pixels
/// get a result; only covered ones are used later). Same f32 arithmetic as `env::apply`.
#[inline(always)]
fn env_block<const OP: u8>(t: &TextureUnitState, f: &mut Frags, tex: &[u32; 64]) {
    if OP == OTHER {
        // COMBINE, one unit (the fast stage takes several units only without COMBINE): the
        // primary color is the previous one, and the other units' texels are (0, 0, 0, 1).
        if t.env.mode != GL_COMBINE {
            // Not reached (env_fixed_any takes every fixed mode on the fast sampler's bases),
            // kept general: the per-fragment environment.
            let mut texels = [[0.0, 0.0, 0.0, 1.0]; MAX_UNITS];
            for i in super::bits(f.mask) {
                let texel = format::expand(t.base, format::decode_rgba8(tex[i]));
                let primary = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
                texels[t.unit] = texel;
                let c = env::apply(&t.env, t.base, texel, primary, primary, &texels);
                for (ch, &v) in f.rgba.iter_mut().zip(&c) {
                    ch[i] = v;
                }
            }
            return;
        }
        let mut texel = [[0f32; 64]; 4];
        for (k, &word) in tex.iter().enumerate() {
            let c = format::expand(t.base, format::decode_rgba8(word));
            for ch in 0..4 {
                texel[ch][k] = c[ch];
            }
        }
        env::combine_block(&t.env, t.unit, &texel, &mut f.rgba);
        return;
    }
    // One max and one min (super::clamp; NaN to 0 as max/min do).
    let clamp = |x: f32| super::clamp(x, 0.0, 1.0);
    for (i, word) in tex.iter().enumerate() {
        // Division, as format::decode_rgba8: k/255 is the same float everywhere.
        let b = word.to_le_bytes();
        let tc = [b[0] as f32 / 255.0, b[1] as f32 / 255.0, b[2] as f32 / 255.0, b[3] as f32 / 255.0];
        let fc = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
        let out = match OP {
            MODULATE_RGBA => [fc[0] * tc[0], fc[1] * tc[1], fc[2] * tc[2], fc[3] * tc[3]],
            MODULATE_RGB => [fc[0] * tc[0], fc[1] * tc[1], fc[2] * tc[2], fc[3]],
            REPLACE_RGBA => tc,
            REPLACE_RGB => [tc[0], tc[1], tc[2], fc[3]],
            _ => {
                let a = tc[3];
                let l = |c: usize| fc[c] * (1.0 - a) + tc[c] * a;
                [l(0), l(1), l(2), fc[3]]
            }
        };
        for (ch, v) in f.rgba.iter_mut().zip(out) {
            ch[i] = clamp(v);
        }
    }
}

/// The fixed-function environment `MODE` on a texture of base `BASE` (an index into
/// [`BASES`]) for the whole block: `env::fixed` and its clamp, the same function
/// `env::apply` calls, inlined with constant mode and base so that each instance is one row
/// of table 3.22/3.23 over 64 lanes (measured: the per-pixel `env::apply` cost a luminance
/// texture under GL_BLEND five times the time of the direct MODULATE).
#[inline(always)]
fn env_fixed<const MODE: GLenum, const BASE: usize>(t: &TextureUnitState, f: &mut Frags, tex: &[u32; 64]) {
    let base = BASES[BASE];
    for (i, &word) in tex.iter().enumerate() {
        let texel = format::expand(base, format::decode_rgba8(word));
        let fc = [f.rgba[0][i], f.rgba[1][i], f.rgba[2][i], f.rgba[3][i]];
        let out = env::fixed(MODE, &t.env, base, texel, fc);
        for (ch, v) in f.rgba.iter_mut().zip(out) {
            ch[i] = env::clamp01(v);
        }
    }
}

/// The color bases the fast sampler serves (depth textures take the general stage).
const BASES: [Base; 6] = [Base::Alpha, Base::Luminance, Base::LuminanceAlpha, Base::Intensity, Base::Rgb, Base::Rgba];

/// `env_fixed` for the unit's mode and base; false for COMBINE (or a base the fast sampler
/// does not serve).
#[inline(always)]
fn env_fixed_any(t: &TextureUnitState, f: &mut Frags, tex: &[u32; 64]) -> bool {
    macro_rules! bases {
        ($mode:expr) => {
            match t.base {
                Base::Alpha => env_fixed::<$mode, 0>(t, f, tex),
                Base::Luminance => env_fixed::<$mode, 1>(t, f, tex),
                Base::LuminanceAlpha => env_fixed::<$mode, 2>(t, f, tex),
                Base::Intensity => env_fixed::<$mode, 3>(t, f, tex),
                Base::Rgb => env_fixed::<$mode, 4>(t, f, tex),
                Base::Rgba => env_fixed::<$mode, 5>(t, f, tex),
                Base::Depth => return false,
            }
        };
    }
    match t.env.mode {
        GL_REPLACE => bases!(GL_REPLACE),
        GL_MODULATE => bases!(GL_MODULATE),
        GL_DECAL => bases!(GL_DECAL),
        GL_BLEND => bases!(GL_BLEND),
        GL_ADD => bases!(GL_ADD),
        _ => return false,
    }
    true
}

/// A covered quad's levels: the first, the second (trilinear, when its weight `w` in 1/256
/// is not 0), whether LINEAR.
#[derive(Clone, Copy)]
struct QuadLevels {
    l0: i32,
    l1: Option<i32>,
    w: u32,
    linear: bool,
}

/// The levels of quad `q`, None when the first one has no image (the quad stays untextured).
/// `fixed`: the selection when it does not depend on λ ([`LevelSelect::constant`]).
#[inline(always)]
fn quad_levels(
    t: &TextureUnitState,
    sel: &LevelSelect,
    fixed: Option<Selection>,
    c: &[[f32; 64]; 2],
    q: usize,
) -> Option<QuadLevels> {
    let obj: &TextureObject = &t.obj;
    let (levels, n, linear) = match fixed {
        Some(f) => f,
        None => sel.select(quad_lambda(c, t.size, q) + t.env.lod_bias + obj.lod_bias),
    };
    // The second level's weight in 1/256, truncated (as llvmpipe).
    let w = if n == 2 { (levels[1].1 * 256.0) as u32 } else { 0 };
    quad_from(sel, levels[0].0, levels[1].0, w, linear)
}

/// λ plus the two biases of all 16 quads, as [`quad_lambda`] + `bias` + `obj_bias` but with
/// the vector log2 ([`sample::log2_8_avx2`], within 1 ulp of libm's).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn block_lambdas_avx2(c: &[[f32; 64]; 2], size: [f32; 3], bias: f32, obj_bias: f32) -> [f32; 16] {
    use std::arch::x86_64::*;
    let m: [f32; 16] = std::array::from_fn(|q| quad_rho2(c, size, q));
    let mut lam = [0f32; 16];
    for h in 0..2 {
        // SAFETY: the AVX2 build (the only caller is the SIMD stage); 8-lane loads and stores
        // at 8 * h in arrays of 16.
        unsafe {
            let l = sample::log2_8_avx2(_mm256_loadu_ps(m[8 * h..].as_ptr()));
            let l = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(0.5), l), _mm256_set1_ps(bias));
            _mm256_storeu_ps(lam[8 * h..].as_mut_ptr(), _mm256_add_ps(l, _mm256_set1_ps(obj_bias)));
        }
    }
    lam
}

/// A quad's levels from its selection: first level `l0`, second `l1` with weight `w`.
#[inline(always)]
fn quad_from(sel: &LevelSelect, l0: i32, l1: i32, w: u32, linear: bool) -> Option<QuadLevels> {
    if !sel.present(l0) {
        return None;
    }
    let l1 = Some(l1).filter(|&l| w > 0 && sel.present(l));
    Some(QuadLevels { l0, l1, w, linear })
}

/// The levels of every covered quad of the block (None for the others, and for quads whose
/// first level has no image). The AVX2 build selects for all 16 quads at once when the
/// selection has a vector form ([`LevelSelect::vector`]); λ itself stays the scalar
/// [`quad_lambda`] (libm log2).
#[inline(always)]
fn block_levels<const SIMD: bool>(
    t: &TextureUnitState,
    mask: u64,
    c: &[[f32; 64]; 2],
    out: &mut [Option<QuadLevels>; 16],
) {
    let sel = &t.select;
    let fixed = sel.constant();
    #[cfg(target_arch = "x86_64")]
    if SIMD && fixed.is_none() && sel.vector() {
        let lam = block_lambdas_avx2(c, t.size, t.env.lod_bias, t.obj.lod_bias);
        let (mut l0, mut w) = ([0i32; 16], [0u32; 16]);
        // SAFETY: SIMD is only set by the AVX2 build of the stage (see `choose`); the
        // selection has a vector form (checked above).
        let linear = unsafe { sel.select16_avx2(&lam, &mut l0, &mut w) };
        for (q, o) in out.iter_mut().enumerate() {
            *o = if mask & quad_bits(q) != 0 {
                quad_from(sel, l0[q], l0[q] + 1, w[q], linear >> q & 1 != 0)
            } else {
                None
            };
        }
        return;
    }
    for (q, o) in out.iter_mut().enumerate() {
        *o = if mask & quad_bits(q) != 0 { quad_levels(t, sel, fixed, c, q) } else { None };
    }
}

/// Filter the pixels `m` of one quad one at a time.
#[inline(always)]
fn quad_scalar(obj: &TextureObject, k: QuadLevels, c: &[[f32; 64]; 2], m: u64, tex: &mut [u32; 64]) {
    let Some(img0) = obj.image(0, k.l0) else { return };
    let l0 = Level::new(obj, img0);
    match k.l1.and_then(|l| obj.image(0, l)) {
        Some(img1) => {
            let l1 = Level::new(obj, img1);
            for i in super::bits(m) {
                let (s, tt) = (c[0][i], c[1][i]);
                tex[i] = fast::lerp_words(l0.filter(s, tt, k.linear), l1.filter(s, tt, k.linear), k.w);
            }
        }
        None => {
            for i in super::bits(m) {
                tex[i] = l0.filter(c[0][i], c[1][i], k.linear);
            }
        }
    }
}

/// Filter the 8 pixels of quads 2 * `pair` and 2 * `pair` + 1 (a 4x2 rectangle) at once
/// with the levels `k` and per-quad trilinear weights `wa`, `wb` (0 for a bilinear quad).
/// Pixels outside the coverage get a texel too (their coordinates still select texels
/// in range); only covered ones are used.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn pair_avx2(
    obj: &TextureObject,
    k: QuadLevels,
    wa: u32,
    wb: u32,
    c: &[[f32; 64]; 2],
    pair: usize,
    tex: &mut [u32; 64],
) {
    let Some(img0) = obj.image(0, k.l0) else { return };
    let l0 = Level::new(obj, img0);
    let l1 = k.l1.and_then(|l| obj.image(0, l)).map(|img| Level::new(obj, img));
    let p = (pair >> 1) * 16 + (pair & 1) * 4;
    use std::arch::x86_64::*;
    // SAFETY: AVX2 (the caller's guarantee); p + 12 <= 64, so the 4-lane loads and stores at
    // p and p + 8 stay inside the 64-element arrays.
    unsafe {
        let lanes = |a: &[f32; 64]| _mm256_set_m128(_mm_loadu_ps(a[p + 8..].as_ptr()), _mm_loadu_ps(a[p..].as_ptr()));
        let (s, t) = (lanes(&c[0]), lanes(&c[1]));
        let (wa, wb) = (wa as i32, wb as i32);
        let w = _mm256_setr_epi32(wa, wa, wb, wb, wa, wa, wb, wb);
        let out = fast::avx2::filter8_regs(&l0, l1.as_ref(), w, s, t, k.linear);
        _mm_storeu_si128(tex[p..].as_mut_ptr() as *mut __m128i, _mm256_castsi256_si128(out));
        _mm_storeu_si128(tex[p + 8..].as_mut_ptr() as *mut __m128i, _mm256_extracti128_si256::<1>(out));
    }
}

/// The fast stage's body: one unit, [`fast::eligible`] texture. `SIMD`: filter two quads at
/// once with AVX2 when they share their levels (the CPU must have AVX2).
#[inline(always)]
fn fast_body<const SIMD: bool>(ctx: &FragCtx, f: &mut Frags) {
    // Units in order, each applied to the previous one's result (no COMBINE past one unit:
    // see `choose`).
    for k in 0..ctx.state.texture.len() {
        fast_unit::<SIMD>(ctx, f, k);
    }
}

/// Unit `k` of the fast stage.
#[inline(always)]
fn fast_unit<const SIMD: bool>(ctx: &FragCtx, f: &mut Frags, k: usize) {
    let t = &ctx.state.texture[k];
    let obj: &TextureObject = &t.obj;
    let base = ctx.prim.persp as usize + ctx.state.tex_var + 4 * k;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let mut c = [[0.0f32; 64]; 2];
    block_coords::<2>(&ctx.planes[base..base + 4], bx, by, &mut c);
    let mut tex = [0u32; 64];
    let mut levels = [None; 16];
    block_levels::<SIMD>(t, f.mask, &c, &mut levels);
    #[cfg(target_arch = "x86_64")]
    if SIMD {
        for pair in 0..8 {
            let (qa, qb) = (2 * pair, 2 * pair + 1);
            let (ma, mb) = (f.mask & quad_bits(qa), f.mask & quad_bits(qb));
            let (ka, kb) = (levels[qa], levels[qb]);
            // A bilinear quad next to a trilinear one takes weight 0 on the second level:
            // lerp(a, b, 0) = a exactly.
            let wt = |k: QuadLevels| if k.l1.is_some() { k.w } else { 0 };
            let shared = match (ka, kb) {
                (Some(a), Some(b))
                    if a.l0 == b.l0 && a.linear == b.linear && (a.l1 == b.l1 || a.l1.is_none() || b.l1.is_none()) =>
                {
                    Some((QuadLevels { l1: a.l1.or(b.l1), ..a }, wt(a), wt(b)))
                }
                // The other quad is not covered (a covered quad without levels stays 0).
                (Some(a), None) if mb == 0 => Some((a, wt(a), wt(a))),
                (None, Some(b)) if ma == 0 => Some((b, wt(b), wt(b))),
                _ => None,
            };
            match shared {
                // SAFETY: SIMD is only set by the AVX2 build of the stage (see `choose`).
                Some((k, wa, wb)) => unsafe { pair_avx2(obj, k, wa, wb, &c, pair, &mut tex) },
                None => {
                    if let Some(a) = ka {
                        quad_scalar(obj, a, &c, ma, &mut tex);
                    }
                    if let Some(b) = kb {
                        quad_scalar(obj, b, &c, mb, &mut tex);
                    }
                }
            }
        }
    }
    if !SIMD {
        for (q, k) in levels.iter().enumerate() {
            if let Some(k) = *k {
                quad_scalar(obj, k, &c, f.mask & quad_bits(q), &mut tex);
            }
        }
    }
    env_unit(t, f, &tex);
}

/// The unit's environment on the block's stored texel words `tex`.
#[inline(always)]
fn env_unit(t: &TextureUnitState, f: &mut Frags, tex: &[u32; 64]) {
    match env_op(&t.env, t.base) {
        MODULATE_RGBA => env_block::<MODULATE_RGBA>(t, f, tex),
        MODULATE_RGB => env_block::<MODULATE_RGB>(t, f, tex),
        REPLACE_RGBA => env_block::<REPLACE_RGBA>(t, f, tex),
        REPLACE_RGB => env_block::<REPLACE_RGB>(t, f, tex),
        DECAL_RGBA => env_block::<DECAL_RGBA>(t, f, tex),
        _ => {
            if !env_fixed_any(t, f, tex) {
                env_block::<OTHER>(t, f, tex)
            }
        }
    }
}

/// Unit `k` of the fast stage for an anisotropic texture ([`sample::anisotropic`]): per quad
/// the probe count N and λ' of [`sample::probe_count`], the levels selected at λ' as the
/// isotropic stage selects them at λ, and per pixel the mean ([`fast::mean_words`]) of N
/// fast-sampler lookups spaced along the major axis as in [`sample::sample_aniso`]. A quad
/// with N = 1 takes exactly the isotropic stage's λ, levels and lookups (`quad_scalar`).
/// `SIMD`: the probes go through the 8-lane AVX2 filter ([`fast::avx2::filter8_regs`], bit
/// for bit the scalar one), 8 (pixel, probe) pairs at a time.
#[inline(always)]
fn fast_unit_aniso<const SIMD: bool>(ctx: &FragCtx, f: &mut Frags, k: usize) {
    let t = &ctx.state.texture[k];
    let obj: &TextureObject = &t.obj;
    let base = ctx.prim.persp as usize + ctx.state.tex_var + 4 * k;
    let bx = (f.x0 - ctx.prim.ref_x) as f32;
    let by = (f.y0 - ctx.prim.ref_y) as f32;
    let mut c = [[0.0f32; 64]; 2];
    block_coords::<2>(&ctx.planes[base..base + 4], bx, by, &mut c);
    let mut tex = [0u32; 64];
    let sel = &t.select;
    let fixed = sel.constant();
    for q in 0..16 {
        let m = f.mask & quad_bits(q);
        if m == 0 {
            continue;
        }
        let (rx, ry, axis) = quad_footprint(&c, t.size, q);
        let n = sample::probe_count(rx, ry, obj.max_anisotropy);
        if n <= 1 {
            if let Some(l) = quad_levels(t, sel, fixed, &c, q) {
                quad_scalar(obj, l, &c, m, &mut tex);
            }
            continue;
        }
        let (levels, cnt, linear) = match fixed {
            Some(f) => f,
            None => {
                let lam = 0.5 * rx.max(ry).log2() - (n as f32).log2();
                sel.select(lam + t.env.lod_bias + obj.lod_bias)
            }
        };
        let w = if cnt == 2 { (levels[1].1 * 256.0) as u32 } else { 0 };
        let Some(l) = quad_from(sel, levels[0].0, levels[1].0, w, linear) else { continue };
        let Some(img0) = obj.image(0, l.l0) else { continue };
        let l0 = Level::new(obj, img0);
        let l1 = l.l1.and_then(|x| obj.image(0, x)).map(|img| Level::new(obj, img));
        let nf = n as f32;
        #[cfg(target_arch = "x86_64")]
        if SIMD {
            // (pixel, probe) pairs: at most 4 pixels x 16 probes.
            let (mut ps, mut pt, mut pix) = ([0f32; 64], [0f32; 64], [0usize; 64]);
            let mut len = 0;
            for i in super::bits(m) {
                for p in 0..n {
                    let kk = (p as f32 + 0.5) / nf - 0.5;
                    (ps[len], pt[len], pix[len]) = (c[0][i] + kk * axis[0], c[1][i] + kk * axis[1], i);
                    len += 1;
                }
            }
            let mut sums = [0u64; 64];
            let mut words = [0u32; 8];
            for chunk in (0..len).step_by(8) {
                use std::arch::x86_64::*;
                // SAFETY: SIMD is only set by the AVX2 stage (see `choose`); the loads read 8
                // of 64 lanes at chunk <= 56, the store 8 lanes into an array of 8. Lanes past
                // `len` hold coordinates 0 (some texel) and are not summed.
                unsafe {
                    let w = _mm256_set1_epi32(l.w as i32);
                    let (s8, t8) = (_mm256_loadu_ps(ps[chunk..].as_ptr()), _mm256_loadu_ps(pt[chunk..].as_ptr()));
                    let out = fast::avx2::filter8_regs(&l0, l1.as_ref(), w, s8, t8, l.linear);
                    _mm256_storeu_si256(words.as_mut_ptr() as *mut __m256i, out);
                }
                for (j, &word) in words.iter().enumerate().take(len - chunk) {
                    sums[pix[chunk + j]] += fast::spread_word(word);
                }
            }
            for i in super::bits(m) {
                tex[i] = fast::mean_words(sums[i], n);
            }
            continue;
        }
        for i in super::bits(m) {
            let (s0, t0) = (c[0][i], c[1][i]);
            let mut sum = 0u64;
            for p in 0..n {
                let kk = (p as f32 + 0.5) / nf - 0.5;
                let (s, tt) = (s0 + kk * axis[0], t0 + kk * axis[1]);
                let a = l0.filter(s, tt, l.linear);
                let word = match &l1 {
                    Some(l1) => fast::lerp_words(a, l1.filter(s, tt, l.linear), l.w),
                    None => a,
                };
                sum += fast::spread_word(word);
            }
            tex[i] = fast::mean_words(sum, n);
        }
    }
    env_unit(t, f, &tex);
}

/// The fast stage for draws with an anisotropic unit (the isotropic units take `fast_unit`).
#[inline(always)]
fn fast_aniso_body<const SIMD: bool>(ctx: &FragCtx, f: &mut Frags) {
    for k in 0..ctx.state.texture.len() {
        if sample::anisotropic(&ctx.state.texture[k].obj) {
            fast_unit_aniso::<SIMD>(ctx, f, k);
        } else {
            fast_unit::<SIMD>(ctx, f, k);
        }
    }
}

fn fast_aniso_stage(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    fast_aniso_body::<false>(ctx, f)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn fast_aniso_avx2_tf(ctx: &FragCtx, f: &mut Frags) {
    fast_aniso_body::<true>(ctx, f)
}

#[cfg(target_arch = "x86_64")]
fn fast_aniso_avx2(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { fast_aniso_avx2_tf(ctx, f) }
}

fn fast_stage(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    fast_body::<false>(ctx, f)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn fast_avx2_tf(ctx: &FragCtx, f: &mut Frags) {
    fast_body::<true>(ctx, f)
}

#[cfg(target_arch = "x86_64")]
fn fast_avx2(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    // SAFETY: only chosen by `choose` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { fast_avx2_tf(ctx, f) }
}

/// The general texturing stage (every unit, format and mode), for pixel rectangles, whose
/// fragments all carry the raster position's coordinates.
pub fn choose_general() -> Stage {
    apply::<false>
}

/// The texturing stage for the draw's units: the fast one when every unit's texture is
/// [`fast::eligible`] and, with several units, none combines (COMBINE may read the primary
/// color and other units' texels, which the fast stage's unit-by-unit order does not keep).
pub fn choose(units: &[TextureUnitState]) -> Stage {
    let fast_ok = match units {
        [] => false,
        [t] => fast::eligible(&t.obj),
        _ => units.iter().all(|t| fast::eligible(&t.obj) && t.env.mode != GL_COMBINE),
    };
    let aniso = units.iter().any(|t| sample::anisotropic(&t.obj));
    if fast_ok && aniso {
        #[cfg(target_arch = "x86_64")]
        if crate::base::cpu::use_avx2() {
            return fast_aniso_avx2;
        }
        return fast_aniso_stage;
    }
    if fast_ok {
        #[cfg(target_arch = "x86_64")]
        if crate::base::cpu::use_avx2() {
            return fast_avx2;
        }
        return fast_stage;
    }
    if aniso {
        return apply::<true>;
    }
    apply::<false>
}
