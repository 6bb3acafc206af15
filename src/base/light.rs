//! The GL 1.5 lighting equation (2.14.1) at one point, shared by per-vertex lighting
//! (`vertex::lighting`, which keeps the lighting state and its eight-lane batch path) and
//! per-fragment Phong shading (`fragment::phong`, GL_WIN_phong_shading), so both evaluate
//! the same expressions in the same order. [`eval`] is generic over [`Math`]: [`Exact`] is
//! the f32 arithmetic the vertex stage has always used (GL_PHONG_HINT_WIN NICEST and
//! DONT_CARE use it too); [`Fast`] approximates the normalizations and the specular power
//! (GL_PHONG_HINT_WIN GL_FASTEST; its error is measured by tests/api/phong.c).

use glam::Vec3;

/// A material (front or back).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

/// Material parameters as bits (`LightingState::tracked`, `MaterialTrack`).
pub const MAT_AMBIENT: u8 = 1;
pub const MAT_DIFFUSE: u8 = 2;
pub const MAT_SPECULAR: u8 = 4;
pub const MAT_EMISSION: u8 = 8;

impl Material {
    /// Color material (2.14.3): the parameters of `bits` become `color`.
    #[inline(always)]
    pub fn take_color(&mut self, bits: u8, color: [f32; 4]) {
        if bits & MAT_AMBIENT != 0 {
            self.ambient = color;
        }
        if bits & MAT_DIFFUSE != 0 {
            self.diffuse = color;
        }
        if bits & MAT_SPECULAR != 0 {
            self.specular = color;
        }
        if bits & MAT_EMISSION != 0 {
            self.emission = color;
        }
    }
}

/// An enabled light with what does not depend on the point lit computed once per draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreLight {
    /// Dehomogenized eye position (positional lights) or unit direction (directional).
    pub pos: Vec3,
    pub positional: bool,
    /// Half vector of a directional light with an infinite viewer.
    pub half_inf: Vec3,
    pub spot: bool,
    pub spot_dir: Vec3,
    pub cos_cutoff: f32,
    pub spot_exponent: f32,
    pub attenuation: [f32; 3],
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

/// The light model's values the equation reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Model {
    pub ambient: [f32; 4],
    pub local_viewer: bool,
    /// GL_SEPARATE_SPECULAR_COLOR: the specular sum is the secondary color.
    pub separate: bool,
}

/// The operations where [`Exact`] and [`Fast`] differ.
pub trait Math {
    /// `v` scaled to unit length, zero when that is not defined (glam's `normalize_or_zero`).
    fn normalize_or_zero(v: Vec3) -> Vec3;
    /// The specular factor `x^s`, `x >= 0` (0^0 = 1).
    fn spec_pow(x: f32, s: f32) -> f32;
}

/// Exact f32 math: what per-vertex lighting computes.
pub struct Exact;

impl Math for Exact {
    #[inline(always)]
    fn normalize_or_zero(v: Vec3) -> Vec3 {
        v.normalize_or_zero()
    }
    #[inline(always)]
    fn spec_pow(x: f32, s: f32) -> f32 {
        spec_pow(x, s)
    }
}

/// GL_PHONG_HINT_WIN GL_FASTEST: the reciprocal square root from the CPU's estimate
/// (rsqrtss, relative error at most 1.5 * 2^-12) without a Newton step, and whole specular
/// exponents by square-and-multiply in f32 (each squaring doubles the relative error: x^s is
/// within about s * 2^-24 relatively, 8e-6 for s = 128).
pub struct Fast;

impl Math for Fast {
    #[inline(always)]
    fn normalize_or_zero(v: Vec3) -> Vec3 {
        let l2 = v.length_squared();
        // The same zero/non-finite cases as glam's normalize_or_zero.
        if l2 > 0.0 && l2.is_finite() {
            v * fast_rsqrt(l2)
        } else {
            Vec3::ZERO
        }
    }
    #[inline(always)]
    fn spec_pow(x: f32, s: f32) -> f32 {
        if s == 0.0 {
            return 1.0;
        }
        match whole_exponent(s) {
            Some(e) => pow_int_f32(x, e),
            None => x.powf(s),
        }
    }
}

/// 1/sqrt(x) for finite x > 0 to 1.5 * 2^-12 relatively ([`Fast`]).
#[inline(always)]
pub fn fast_rsqrt(x: f32) -> f32 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE is part of x86-64; the intrinsics take and return registers only.
        unsafe { _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x))) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        1.0 / x.sqrt()
    }
}

/// The lit colors at eye position `v` with eye normal `n` (unit length where lighting is
/// defined; the caller normalizes): primary RGBA, then the secondary RGB (the specular sum
/// with separate specular, else zero) and 0, each clamped to [0, 1] (2.14.6). `v` is read
/// only for positional lights and a local viewer.
#[inline(always)]
pub fn eval<M: Math>(lights: &[PreLight], m: &Material, model: &Model, v: Vec3, n: Vec3) -> [f32; 8] {
    let v4 = |a: [f32; 4]| Vec3::new(a[0], a[1], a[2]);
    let mut prim = v4(m.emission) + v4(m.ambient) * v4(model.ambient);
    let mut spec_sum = Vec3::ZERO;
    let eye_dir = if model.local_viewer { M::normalize_or_zero(-v) } else { Vec3::Z };
    let (ma, md, ms) = (v4(m.ambient), v4(m.diffuse), v4(m.specular));
    for l in lights {
        let (vp, att) = if l.positional {
            let d = l.pos - v;
            let dist = d.length();
            let k = l.attenuation;
            let vp = if dist > 0.0 { d * (1.0 / dist) } else { Vec3::ZERO };
            (vp, 1.0 / (k[0] + k[1] * dist + k[2] * dist * dist))
        } else {
            (l.pos, 1.0)
        };
        let spot = if !l.spot {
            1.0
        } else {
            let c = (-vp).dot(l.spot_dir);
            if c >= l.cos_cutoff {
                // 2.1.1: 0^0 = 1.
                if l.spot_exponent == 0.0 {
                    1.0
                } else {
                    c.max(0.0).powf(l.spot_exponent)
                }
            } else {
                0.0
            }
        };
        let k = att * spot;
        if k == 0.0 {
            continue;
        }
        let ndl = n.dot(vp);
        let mut term = ma * l.ambient + md * l.diffuse * ndl.max(0.0);
        if ndl > 0.0 {
            let h = if !l.positional && !model.local_viewer { l.half_inf } else { M::normalize_or_zero(vp + eye_dir) };
            let ndh = n.dot(h).max(0.0);
            let f = M::spec_pow(ndh, m.shininess);
            let sp = ms * l.specular * f;
            if model.separate {
                spec_sum += sp * k;
            } else {
                term += sp;
            }
        }
        prim += term * k;
    }
    // 2.14.6: both colors are clamped to [0, 1]; the secondary one is added per fragment
    // by the color-sum stage (3.9).
    let clamp = |x: f32| x.max(0.0).min(1.0);
    let c = prim.to_array().map(clamp);
    let s = spec_sum.to_array().map(clamp);
    [c[0], c[1], c[2], clamp(m.diffuse[3]), s[0], s[1], s[2], 0.0]
}

/// The specular factor `x^s` for `x = max(n . h, 0)` and the material shininess `s`
/// (2.14.1; 0^0 = 1). For a whole `s` up to 128 (GL's range; shininess is usually whole) it
/// is computed by square-and-multiply in f64 and rounded once to f32: at most 14 f64
/// products, each off by at most 2^-53 relatively, so the result is within 0.5 ulp of f32
/// plus 2e-15 relatively of the exact power, never worse than libm's `powf` (glibc: within
/// 0.82 ulp), and it vectorizes (`pow_int_lanes`). Other exponents use `powf`.
#[inline]
pub fn spec_pow(x: f32, s: f32) -> f32 {
    if s == 0.0 {
        return 1.0;
    }
    match whole_exponent(s) {
        Some(e) => pow_int(x as f64, e) as f32,
        None => x.powf(s),
    }
}

/// `s` as a whole exponent in 1..=128, if it is one.
#[inline]
pub fn whole_exponent(s: f32) -> Option<u32> {
    ((1.0..=128.0).contains(&s) && s.fract() == 0.0).then_some(s as u32)
}

/// x^e by square-and-multiply (the low bit first), in f64.
#[inline(always)]
pub fn pow_int(mut x: f64, mut e: u32) -> f64 {
    let mut acc = 1.0f64;
    while e > 0 {
        if e & 1 != 0 {
            acc *= x;
        }
        e >>= 1;
        if e > 0 {
            x *= x;
        }
    }
    acc
}

/// [`pow_int`] in f32 ([`Fast`]).
#[inline(always)]
fn pow_int_f32(mut x: f32, mut e: u32) -> f32 {
    let mut acc = 1.0f32;
    while e > 0 {
        if e & 1 != 0 {
            acc *= x;
        }
        e >>= 1;
        if e > 0 {
            x *= x;
        }
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_math_is_close_to_exact() {
        // A 64-bit LCG (Knuth's MMIX constants): base imports nothing of the crate.
        let mut state = 0x1234_5678_9abc_def1u64;
        let mut unit = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        for _ in 0..10_000 {
            let v = Vec3::new(unit() - 0.5, unit() - 0.5, unit() - 0.5) * 7.0;
            let (a, b) = (Exact::normalize_or_zero(v), Fast::normalize_or_zero(v));
            assert!((a - b).length() <= 4e-4 * a.length().max(1e-30), "{v:?}: {a:?} {b:?}");
            let x = unit();
            for s in [1.0, 7.0, 32.0, 128.0] {
                let (p, q) = (Exact::spec_pow(x, s), Fast::spec_pow(x, s));
                assert!((p - q).abs() <= s * 1.2e-7 * p.max(f32::MIN_POSITIVE), "{x}^{s}: {p} {q}");
            }
        }
        assert_eq!(Fast::normalize_or_zero(Vec3::ZERO), Vec3::ZERO);
        assert_eq!(Fast::spec_pow(0.0, 0.0), 1.0);
    }
}
