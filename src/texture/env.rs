//! Texture environments (3.8.13): how a unit's texel combines with the incoming fragment
//! color. The fixed functions REPLACE, MODULATE, DECAL, BLEND and ADD follow tables 3.22 and
//! 3.23 per base format; COMBINE (1.3, with the 1.4 crossbar sources TEXTUREn) follows
//! tables 3.24-3.26.
//!
//! Choices: DECAL on ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY textures is undefined
//! by the spec; like Mesa's swrast it passes the fragment color through. A TEXTUREn source
//! naming a unit outside `textures` reads (0, 0, 0, 1) (the spec leaves a disabled unit's
//! crossbar result undefined). Results are clamped to [0, 1]; the inputs are assumed to be.

use super::format::Base;
use crate::gl::*;

/// One texture unit's environment (glTexEnv), initial values per table 6.19.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    /// GL_TEXTURE_ENV_MODE.
    pub mode: GLenum,
    /// GL_TEXTURE_ENV_COLOR (Cc, Ac), clamped to [0, 1] when specified.
    pub color: [f32; 4],
    pub combine_rgb: GLenum,
    pub combine_alpha: GLenum,
    pub source_rgb: [GLenum; 3],
    pub source_alpha: [GLenum; 3],
    pub operand_rgb: [GLenum; 3],
    pub operand_alpha: [GLenum; 3],
    /// 1, 2 or 4.
    pub rgb_scale: f32,
    pub alpha_scale: f32,
    /// GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS (1.4): the caller adds it to λ before
    /// sampling (see `sample::sample_1d`).
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: GL_MODULATE,
            color: [0.0; 4],
            combine_rgb: GL_MODULATE,
            combine_alpha: GL_MODULATE,
            source_rgb: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            source_alpha: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            operand_rgb: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            operand_alpha: [GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
            lod_bias: 0.0,
        }
    }
}

#[inline(always)]
pub fn clamp01(x: f32) -> f32 {
    x.max(0.0).min(1.0)
}

#[inline(always)]
fn lerp3(a: [f32; 4], b: [f32; 4], t: [f32; 4]) -> [f32; 3] {
    [0, 1, 2].map(|i| a[i] * (1.0 - t[i]) + b[i] * t[i])
}

/// The fixed-function environments (table 3.22/3.23) for `mode` (GL_TEXTURE_ENV_MODE other
/// than COMBINE). `t` is the expanded texel, so Lt, It are `t[0]` and Ct is `t[0..3]`; `f` is the
/// incoming color Cf/Af. Not clamped (`apply` clamps). Inlined everywhere, so a caller with
/// constant `mode` and `base` (the fast texture stage's per-environment instances) gets only
/// its row of the table.
#[inline(always)]
pub fn fixed(mode: GLenum, env: &TexEnv, base: Base, t: [f32; 4], f: [f32; 4]) -> [f32; 4] {
    use Base::*;
    let c = env.color;
    let rgb = |v: [f32; 3], a: f32| [v[0], v[1], v[2], a];
    let fc = [f[0], f[1], f[2]];
    let tc = [t[0], t[1], t[2]];
    let mul = |a: [f32; 3], b: [f32; 3]| [a[0] * b[0], a[1] * b[1], a[2] * b[2]];
    let has_alpha = matches!(base, Alpha | LuminanceAlpha | Rgba);
    match mode {
        GL_REPLACE => match base {
            Alpha => rgb(fc, t[3]),
            Intensity => t,
            _ => rgb(tc, if has_alpha { t[3] } else { f[3] }),
        },
        GL_MODULATE => match base {
            Alpha => rgb(fc, f[3] * t[3]),
            Intensity => [0, 1, 2, 3].map(|i| f[i] * t[i]),
            _ => rgb(mul(fc, tc), if has_alpha { f[3] * t[3] } else { f[3] }),
        },
        GL_DECAL => match base {
            Rgb => rgb(tc, f[3]),
            Rgba => rgb(lerp3(f, t, [t[3]; 4]), f[3]),
            _ => f,
        },
        GL_BLEND => match base {
            Alpha => rgb(fc, f[3] * t[3]),
            Intensity => [0, 1, 2, 3].map(|i| f[i] * (1.0 - t[i]) + c[i] * t[i]),
            _ => rgb(lerp3(f, c, t), if has_alpha { f[3] * t[3] } else { f[3] }),
        },
        GL_ADD => match base {
            Alpha => rgb(fc, f[3] * t[3]),
            Intensity => [0, 1, 2, 3].map(|i| f[i] + t[i]),
            _ => rgb([0, 1, 2].map(|i| f[i] + t[i]), if has_alpha { f[3] * t[3] } else { f[3] }),
        },
        _ => f,
    }
}

/// The color of a COMBINE source (table 3.24 sources), before the operand.
#[inline]
fn source(
    src: GLenum,
    env: &TexEnv,
    texel: [f32; 4],
    previous: [f32; 4],
    primary: [f32; 4],
    textures: &[[f32; 4]],
) -> [f32; 4] {
    match src {
        GL_TEXTURE => texel,
        GL_CONSTANT => env.color,
        GL_PRIMARY_COLOR => primary,
        GL_PREVIOUS => previous,
        s if (GL_TEXTURE0..=GL_TEXTURE31).contains(&s) => {
            textures.get((s - GL_TEXTURE0) as usize).copied().unwrap_or([0.0, 0.0, 0.0, 1.0])
        }
        _ => previous,
    }
}

/// An RGB operand (SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA).
#[inline(always)]
fn operand_rgb(op: GLenum, c: [f32; 4]) -> [f32; 3] {
    match op {
        GL_ONE_MINUS_SRC_COLOR => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
        GL_SRC_ALPHA => [c[3]; 3],
        GL_ONE_MINUS_SRC_ALPHA => [1.0 - c[3]; 3],
        _ => [c[0], c[1], c[2]],
    }
}

/// An alpha operand (SRC_ALPHA, ONE_MINUS_SRC_ALPHA).
#[inline(always)]
fn operand_alpha(op: GLenum, c: [f32; 4]) -> f32 {
    if op == GL_ONE_MINUS_SRC_ALPHA {
        1.0 - c[3]
    } else {
        c[3]
    }
}

/// One combine function on one component (table 3.25), DOT3 excepted.
#[inline(always)]
fn combine1(func: GLenum, a0: f32, a1: f32, a2: f32) -> f32 {
    match func {
        GL_REPLACE => a0,
        GL_MODULATE => a0 * a1,
        GL_ADD => a0 + a1,
        GL_ADD_SIGNED => a0 + a1 - 0.5,
        GL_INTERPOLATE => a0 * a2 + a1 * (1.0 - a2),
        GL_SUBTRACT => a0 - a1,
        _ => a0,
    }
}

/// The texture environment function (3.8.13): the color this unit passes on.
/// - `base`: the texture's base format as the environment sees it
///   (`TextureObject::env_base`: a depth texture acts as its DEPTH_TEXTURE_MODE).
/// - `texel`: the filtered, expanded texel (`sample::sample`).
/// - `previous`: Cf, the previous unit's result (the primary color for unit 0).
/// - `primary`: the fragment's primary color (COMBINE's PRIMARY_COLOR).
/// - `textures`: the texels of all units, indexed by unit, for the TEXTUREn crossbar.
///
/// COMBINE: each function runs on the operands, is scaled by RGB_SCALE/ALPHA_SCALE and
/// clamped; DOT3_RGB(A) is 4 * Σ (a0 - 1/2)(a1 - 1/2) in every RGB component (and in alpha for
/// DOT3_RGBA, which then ignores COMBINE_ALPHA), scaled by RGB_SCALE (as Mesa).
/// EXT_texture_env_dot3's DOT3_RGB(A)_EXT are the same without the scale: that extension
/// predates RGB_SCALE's use with DOT3 (it says the scale is ignored; Mesa does so too).
pub fn apply(
    env: &TexEnv,
    base: Base,
    texel: [f32; 4],
    previous: [f32; 4],
    primary: [f32; 4],
    textures: &[[f32; 4]],
) -> [f32; 4] {
    if env.mode != GL_COMBINE {
        return fixed(env.mode, env, base, texel, previous).map(clamp01);
    }
    let src = |s: GLenum| source(s, env, texel, previous, primary, textures);
    let rgb_args: [[f32; 3]; 3] = [0, 1, 2].map(|i| operand_rgb(env.operand_rgb[i], src(env.source_rgb[i])));
    let alpha_args: [f32; 3] = [0, 1, 2].map(|i| operand_alpha(env.operand_alpha[i], src(env.source_alpha[i])));
    let [a0, a1, a2] = rgb_args;
    let dot = matches!(env.combine_rgb, GL_DOT3_RGB | GL_DOT3_RGBA | GL_DOT3_RGB_EXT | GL_DOT3_RGBA_EXT);
    let rgb = if dot {
        let d = 4.0 * (0..3).map(|i| (a0[i] - 0.5) * (a1[i] - 0.5)).sum::<f32>();
        [d; 3]
    } else {
        [0, 1, 2].map(|i| combine1(env.combine_rgb, a0[i], a1[i], a2[i]))
    };
    let scale = if matches!(env.combine_rgb, GL_DOT3_RGB_EXT | GL_DOT3_RGBA_EXT) { 1.0 } else { env.rgb_scale };
    let rgb = rgb.map(|c| clamp01(c * scale));
    let alpha = if matches!(env.combine_rgb, GL_DOT3_RGBA | GL_DOT3_RGBA_EXT) {
        rgb[0]
    } else {
        let [b0, b1, b2] = alpha_args;
        clamp01(combine1(env.combine_alpha, b0, b1, b2) * env.alpha_scale)
    };
    [rgb[0], rgb[1], rgb[2], alpha]
}

/// 64 fragments' colors, one array per component.
pub type Block = [[f32; 64]; 4];

/// COMBINE for a block of 64 fragments of one unit, `unit`, whose filtered, expanded texels are
/// `texel`: `prev` holds the incoming colors (which are also the primary color: unit 0, or a
/// draw with one unit) and receives the results. Every value is `apply`'s for that fragment,
/// with the same operations in the same order; only the matches on sources, operands and
/// functions are made once per block instead of per fragment, so each step is a loop over 64
/// lanes the compiler vectorizes. Other units' texels (the TEXTUREn crossbar) are (0, 0, 0, 1),
/// as for a unit that samples nothing.
pub fn combine_block(env: &TexEnv, unit: usize, texel: &Block, prev: &mut Block) {
    // Arguments are references into their source blocks wherever the operand leaves the
    // value as it is; only the complemented ones (1 - x) are written out, and the constant
    // and "no texture" blocks are filled only when a source names them (blocks are 1 KiB:
    // measured, copying and filling them was a quarter of a COMBINE draw's time).
    let splat = |c: [f32; 4]| c.map(|v| [v; 64]);
    let constant = std::cell::OnceCell::new();
    let none = std::cell::OnceCell::new();
    let mut rgb_rest = [[[0f32; 64]; 3]; 3];
    let mut alpha_rest = [[0f32; 64]; 3];
    let incoming: &Block = prev;
    let src = |s: GLenum| -> &Block {
        match s {
            GL_TEXTURE => texel,
            GL_CONSTANT => constant.get_or_init(|| splat(env.color)),
            GL_PRIMARY_COLOR | GL_PREVIOUS => incoming,
            s if (GL_TEXTURE0..=GL_TEXTURE31).contains(&s) => {
                if (s - GL_TEXTURE0) as usize == unit {
                    texel
                } else {
                    none.get_or_init(|| splat([0.0, 0.0, 0.0, 1.0]))
                }
            }
            _ => incoming,
        }
    };
    {
        // The complemented arguments (operand_rgb / operand_alpha matched once).
        for i in 0..3 {
            let c = src(env.source_rgb[i]);
            for (ch, out) in rgb_rest[i].iter_mut().enumerate() {
                match env.operand_rgb[i] {
                    GL_ONE_MINUS_SRC_COLOR => out.iter_mut().zip(&c[ch]).for_each(|(o, &x)| *o = 1.0 - x),
                    GL_ONE_MINUS_SRC_ALPHA => out.iter_mut().zip(&c[3]).for_each(|(o, &x)| *o = 1.0 - x),
                    _ => {}
                }
            }
            if env.operand_alpha[i] == GL_ONE_MINUS_SRC_ALPHA {
                let c = src(env.source_alpha[i]);
                alpha_rest[i].iter_mut().zip(&c[3]).for_each(|(o, &x)| *o = 1.0 - x);
            }
        }
    }
    let mut rgb = [[0f32; 64]; 3];
    let mut alpha = [[0f32; 64]; 1];
    {
        let rgb_arg = |i: usize| -> [&[f32; 64]; 3] {
            let c = src(env.source_rgb[i]);
            std::array::from_fn(|ch| match env.operand_rgb[i] {
                GL_ONE_MINUS_SRC_COLOR | GL_ONE_MINUS_SRC_ALPHA => &rgb_rest[i][ch],
                GL_SRC_ALPHA => &c[3],
                _ => &c[ch],
            })
        };
        let alpha_arg = |i: usize| -> [&[f32; 64]; 1] {
            if env.operand_alpha[i] == GL_ONE_MINUS_SRC_ALPHA {
                [&alpha_rest[i]]
            } else {
                [&src(env.source_alpha[i])[3]]
            }
        };
        let (a0, a1, a2) = (rgb_arg(0), rgb_arg(1), rgb_arg(2));
        let dot = matches!(env.combine_rgb, GL_DOT3_RGB | GL_DOT3_RGBA | GL_DOT3_RGB_EXT | GL_DOT3_RGBA_EXT);
        let scale = if matches!(env.combine_rgb, GL_DOT3_RGB_EXT | GL_DOT3_RGBA_EXT) { 1.0 } else { env.rgb_scale };
        if dot {
            for k in 0..64 {
                let d = 4.0 * (0..3).map(|i| (a0[i][k] - 0.5) * (a1[i][k] - 0.5)).sum::<f32>();
                for c in rgb.iter_mut() {
                    c[k] = clamp01(d * scale);
                }
            }
        } else {
            combine_lanes(env.combine_rgb, a0, a1, a2, scale, &mut rgb);
        }
        if !matches!(env.combine_rgb, GL_DOT3_RGBA | GL_DOT3_RGBA_EXT) {
            combine_lanes(env.combine_alpha, alpha_arg(0), alpha_arg(1), alpha_arg(2), env.alpha_scale, &mut alpha);
        }
    }
    if matches!(env.combine_rgb, GL_DOT3_RGBA | GL_DOT3_RGBA_EXT) {
        prev[3] = rgb[0];
    } else {
        prev[3] = alpha[0];
    }
    prev[..3].copy_from_slice(&rgb);
}

/// clamp01(combine1(func, a0, a1, a2) * scale) on `N` components of 64 lanes, the function
/// matched once.
#[inline(always)]
fn combine_lanes<const N: usize>(
    func: GLenum,
    a0: [&[f32; 64]; N],
    a1: [&[f32; 64]; N],
    a2: [&[f32; 64]; N],
    scale: f32,
    out: &mut [[f32; 64]; N],
) {
    #[inline(always)]
    fn lanes<const F: GLenum, const N: usize>(
        a0: [&[f32; 64]; N],
        a1: [&[f32; 64]; N],
        a2: [&[f32; 64]; N],
        scale: f32,
        out: &mut [[f32; 64]; N],
    ) {
        for c in 0..N {
            for k in 0..64 {
                out[c][k] = clamp01(combine1(F, a0[c][k], a1[c][k], a2[c][k]) * scale);
            }
        }
    }
    match func {
        GL_REPLACE => lanes::<GL_REPLACE, N>(a0, a1, a2, scale, out),
        GL_MODULATE => lanes::<GL_MODULATE, N>(a0, a1, a2, scale, out),
        GL_ADD => lanes::<GL_ADD, N>(a0, a1, a2, scale, out),
        GL_ADD_SIGNED => lanes::<GL_ADD_SIGNED, N>(a0, a1, a2, scale, out),
        GL_INTERPOLATE => lanes::<GL_INTERPOLATE, N>(a0, a1, a2, scale, out),
        GL_SUBTRACT => lanes::<GL_SUBTRACT, N>(a0, a1, a2, scale, out),
        // combine1's default: a0.
        _ => lanes::<GL_REPLACE, N>(a0, a1, a2, scale, out),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::format::expand;

    /// combine_block gives apply's result, bit for bit, for random combine states (every
    /// function, source, operand and scale) on random blocks, and the fixed environments'
    /// `fixed` is what apply uses.
    #[test]
    fn combine_block_matches_apply() {
        let mut rng = crate::test_rng::XorShift(0x0DD_BA11_CAFE_F00D);
        let mut pick = |v: &[GLenum]| v[(rng.next() % v.len() as u64) as usize];
        let funcs = [
            GL_REPLACE,
            GL_MODULATE,
            GL_ADD,
            GL_ADD_SIGNED,
            GL_INTERPOLATE,
            GL_SUBTRACT,
            GL_DOT3_RGB,
            GL_DOT3_RGBA,
            GL_DOT3_RGB_EXT,
            GL_DOT3_RGBA_EXT,
        ];
        let afuncs = [GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT];
        let srcs = [GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE3];
        let ops = [GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA];
        let aops = [GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA];
        let scales = [1.0, 2.0, 4.0];
        let mut vals = crate::test_rng::XorShift(0x1234_5678_9ABC_DEF1);
        let mut unit = || (vals.next() >> 40) as f32 / (1u64 << 24) as f32;
        for n in 0..3000 {
            let env = TexEnv {
                mode: GL_COMBINE,
                color: [unit(), unit(), unit(), unit()],
                combine_rgb: pick(&funcs),
                combine_alpha: pick(&afuncs),
                source_rgb: [pick(&srcs), pick(&srcs), pick(&srcs)],
                source_alpha: [pick(&srcs), pick(&srcs), pick(&srcs)],
                operand_rgb: [pick(&ops), pick(&ops), pick(&ops)],
                operand_alpha: [pick(&aops), pick(&aops), pick(&aops)],
                rgb_scale: scales[n % 3],
                alpha_scale: scales[(n / 3) % 3],
                lod_bias: 0.0,
            };
            let u = n % 2;
            let mut texel = [[0f32; 64]; 4];
            let mut prev = [[0f32; 64]; 4];
            for c in 0..4 {
                for k in 0..64 {
                    texel[c][k] = unit();
                    prev[c][k] = unit();
                }
            }
            let want: Vec<[f32; 4]> = (0..64)
                .map(|k| {
                    let t = [texel[0][k], texel[1][k], texel[2][k], texel[3][k]];
                    let p = [prev[0][k], prev[1][k], prev[2][k], prev[3][k]];
                    let mut texels = [[0.0, 0.0, 0.0, 1.0]; 8];
                    texels[u] = t;
                    apply(&env, Base::Rgba, t, p, p, &texels)
                })
                .collect();
            combine_block(&env, u, &texel, &mut prev);
            for (k, w) in want.iter().enumerate() {
                let got = [prev[0][k], prev[1][k], prev[2][k], prev[3][k]];
                assert_eq!(got.map(f32::to_bits), w.map(f32::to_bits), "case {n} lane {k}: {env:?}");
            }
        }
    }

    const F: [f32; 4] = [0.8, 0.6, 0.4, 0.5];
    const CC: [f32; 4] = [0.1, 0.3, 0.9, 0.7];
    // Raw texel components: Ct = (0.2, 0.4, 0.6), At = 0.25; L and I are the first.
    const T: [f32; 4] = [0.2, 0.4, 0.6, 0.25];

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    /// Tables 3.22/3.23 restated per (mode, base): (Cv, Av) from Cf, Af, Ct/Lt/It, At, Cc, Ac.
    fn table(mode: GLenum, base: Base) -> [f32; 4] {
        let (cf, af, at, ac) = ([F[0], F[1], F[2]], F[3], T[3], CC[3]);
        let ct = [T[0], T[1], T[2]];
        let l = [T[0]; 3];
        let i = T[0];
        let cc = [CC[0], CC[1], CC[2]];
        let m = |a: [f32; 3], b: [f32; 3]| [a[0] * b[0], a[1] * b[1], a[2] * b[2]];
        let blend = |t: [f32; 3]| [0, 1, 2].map(|k| cf[k] * (1.0 - t[k]) + cc[k] * t[k]);
        let add = |t: [f32; 3]| [0, 1, 2].map(|k| (cf[k] + t[k]).min(1.0));
        let (c, a) = match (mode, base) {
            (GL_REPLACE, Base::Alpha) => (cf, at),
            (GL_REPLACE, Base::Luminance) => (l, af),
            (GL_REPLACE, Base::LuminanceAlpha) => (l, at),
            (GL_REPLACE, Base::Intensity) => ([i; 3], i),
            (GL_REPLACE, Base::Rgb) => (ct, af),
            (GL_REPLACE, Base::Rgba) => (ct, at),
            (GL_MODULATE, Base::Alpha) => (cf, af * at),
            (GL_MODULATE, Base::Luminance) => (m(cf, l), af),
            (GL_MODULATE, Base::LuminanceAlpha) => (m(cf, l), af * at),
            (GL_MODULATE, Base::Intensity) => (m(cf, [i; 3]), af * i),
            (GL_MODULATE, Base::Rgb) => (m(cf, ct), af),
            (GL_MODULATE, Base::Rgba) => (m(cf, ct), af * at),
            (GL_DECAL, Base::Rgb) => (ct, af),
            (GL_DECAL, Base::Rgba) => ([0, 1, 2].map(|k| cf[k] * (1.0 - at) + ct[k] * at), af),
            (GL_DECAL, _) => (cf, af),
            (GL_BLEND, Base::Alpha) => (cf, af * at),
            (GL_BLEND, Base::Luminance) => (blend(l), af),
            (GL_BLEND, Base::LuminanceAlpha) => (blend(l), af * at),
            (GL_BLEND, Base::Intensity) => (blend([i; 3]), af * (1.0 - i) + ac * i),
            (GL_BLEND, Base::Rgb) => (blend(ct), af),
            (GL_BLEND, Base::Rgba) => (blend(ct), af * at),
            (GL_ADD, Base::Alpha) => (cf, af * at),
            (GL_ADD, Base::Luminance) => (add(l), af),
            (GL_ADD, Base::LuminanceAlpha) => (add(l), af * at),
            (GL_ADD, Base::Intensity) => (add([i; 3]), (af + i).min(1.0)),
            (GL_ADD, Base::Rgb) => (add(ct), af),
            (GL_ADD, Base::Rgba) => (add(ct), af * at),
            _ => unreachable!(),
        };
        [c[0], c[1], c[2], a]
    }

    #[test]
    fn fixed_modes_per_base() {
        let bases = [Base::Alpha, Base::Luminance, Base::LuminanceAlpha, Base::Intensity, Base::Rgb, Base::Rgba];
        for mode in [GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD] {
            let env = TexEnv { mode, color: CC, ..TexEnv::default() };
            for base in bases {
                // The sampler hands over the expanded texel (stored slots: L/I in R, A in A).
                let texel = expand(base, crate::texture::format::select(base, T));
                let got = apply(&env, base, texel, F, [0.0; 4], &[]);
                assert!(close(got, table(mode, base)), "mode {mode:#x} {base:?}: {got:?} vs {:?}", table(mode, base));
            }
        }
        assert_eq!(TexEnv::default().mode, GL_MODULATE);
    }

    #[test]
    fn combine_functions() {
        let p = [0.9, 0.2, 0.5, 0.6]; // previous
        let t = [0.3, 0.7, 0.1, 0.4]; // texel
        let c = [0.5, 0.25, 1.0, 0.75]; // constant
        let base = TexEnv { mode: GL_COMBINE, color: c, ..TexEnv::default() };
        // Initial sources TEXTURE, PREVIOUS, CONSTANT; operands SRC_COLOR, SRC_COLOR, SRC_ALPHA.
        type Func = fn([f32; 3]) -> f32;
        let cases: [(GLenum, Func); 6] = [
            (GL_REPLACE, |a| a[0]),
            (GL_MODULATE, |a| a[0] * a[1]),
            (GL_ADD, |a| a[0] + a[1]),
            (GL_ADD_SIGNED, |a| a[0] + a[1] - 0.5),
            (GL_INTERPOLATE, |a| a[0] * a[2] + a[1] * (1.0 - a[2])),
            (GL_SUBTRACT, |a| a[0] - a[1]),
        ];
        for (func, f) in cases {
            for scale in [1.0, 2.0, 4.0] {
                let env =
                    TexEnv { combine_rgb: func, combine_alpha: func, rgb_scale: scale, alpha_scale: scale, ..base };
                let got = apply(&env, Base::Rgba, t, p, [0.0; 4], &[]);
                let want: [f32; 4] = [0, 1, 2, 3].map(|k| {
                    // RGB arg2 is the constant's alpha (SRC_ALPHA); alpha args are all alphas.
                    let a2 = c[3];
                    let args = if k < 3 { [t[k], p[k], a2] } else { [t[3], p[3], c[3]] };
                    (f(args) * scale).clamp(0.0, 1.0)
                });
                assert!(close(got, want), "{func:#x} x{scale}: {got:?} vs {want:?}");
            }
        }
        // DOT3: 4 * sum((a0 - 0.5)(a1 - 0.5)) = 4 * (-0.2*0.4 + 0.2*-0.3 + -0.4*0) = -0.56 -> 0;
        // swap in a texel that gives a positive dot.
        let t2 = [0.9, 0.9, 0.5, 0.1];
        let dot = 4.0 * (0.4 * 0.4 + 0.4 * -0.3 + 0.0 * 0.0);
        let env = TexEnv { combine_rgb: GL_DOT3_RGB, combine_alpha: GL_REPLACE, ..base };
        assert!(close(apply(&env, Base::Rgba, t2, p, [0.0; 4], &[]), [dot, dot, dot, 0.1]));
        assert_eq!(apply(&env, Base::Rgba, t, p, [0.0; 4], &[])[0], 0.0);
        let env = TexEnv { combine_rgb: GL_DOT3_RGBA, rgb_scale: 2.0, ..env };
        let ext = TexEnv { combine_rgb: GL_DOT3_RGBA_EXT, ..env };
        let d2 = (2.0f32 * dot).min(1.0);
        assert!(close(apply(&env, Base::Rgba, t2, p, [0.0; 4], &[]), [d2; 4]));
        // The EXT form ignores RGB_SCALE (dot = 0.16 * 4 = 0.64, not 1.0 after x2).
        assert!(close(apply(&ext, Base::Rgba, t2, p, [0.0; 4], &[]), [dot; 4]));
        let ext_rgb = TexEnv { combine_rgb: GL_DOT3_RGB_EXT, ..ext };
        assert!(close(apply(&ext_rgb, Base::Rgba, t2, p, [0.0; 4], &[]), [dot, dot, dot, 0.1]));
    }

    #[test]
    fn combine_sources_and_operands() {
        let prim = [0.1, 0.2, 0.3, 0.4];
        let prev = [0.5, 0.6, 0.7, 0.8];
        let units = [[0.9, 0.8, 0.7, 0.6], [0.25, 0.5, 0.75, 0.125]];
        let mk = |src: GLenum, op_rgb: GLenum, op_a: GLenum| TexEnv {
            mode: GL_COMBINE,
            combine_rgb: GL_REPLACE,
            combine_alpha: GL_REPLACE,
            source_rgb: [src, GL_PREVIOUS, GL_CONSTANT],
            source_alpha: [src, GL_PREVIOUS, GL_CONSTANT],
            operand_rgb: [op_rgb, GL_SRC_COLOR, GL_SRC_ALPHA],
            operand_alpha: [op_a, GL_SRC_ALPHA, GL_SRC_ALPHA],
            color: [0.3, 0.3, 0.3, 0.3],
            ..TexEnv::default()
        };
        let run = |e: TexEnv| apply(&e, Base::Rgba, [0.0, 0.0, 0.0, 1.0], prev, prim, &units);
        assert_eq!(run(mk(GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA)), prim);
        assert_eq!(run(mk(GL_PREVIOUS, GL_SRC_COLOR, GL_SRC_ALPHA)), prev);
        assert_eq!(run(mk(GL_CONSTANT, GL_SRC_COLOR, GL_SRC_ALPHA)), [0.3; 4]);
        assert_eq!(run(mk(GL_TEXTURE1, GL_SRC_COLOR, GL_SRC_ALPHA)), units[1]);
        assert_eq!(run(mk(GL_TEXTURE0, GL_SRC_COLOR, GL_SRC_ALPHA)), units[0]);
        assert_eq!(run(mk(GL_TEXTURE5, GL_SRC_COLOR, GL_SRC_ALPHA)), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(run(mk(GL_TEXTURE1, GL_ONE_MINUS_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA)), [0.75, 0.5, 0.25, 0.875]);
        assert_eq!(run(mk(GL_TEXTURE1, GL_SRC_ALPHA, GL_SRC_ALPHA)), [0.125; 4]);
        assert_eq!(run(mk(GL_TEXTURE1, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA)), [0.875, 0.875, 0.875, 0.125]);
    }
}
