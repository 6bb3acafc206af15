//! The GL 1.5 lighting equation (2.14.1) at one point, shared by per-vertex lighting
//! (`vertex::lighting`, which keeps the lighting state and its eight-lane batch path) and
//! per-fragment Phong shading (`fragment::phong`, GL_WIN_phong_shading), so both evaluate
//! the same expressions in the same order: [`eval`] for one point, [`light_lanes`] (and its
//! explicit AVX2 form, [`avx::light_lanes`]) for one light at eight points, bit for bit the
//! same (tested in `vertex::lighting`). GL_PHONG_HINT_WIN GL_FASTEST's one approximation,
//! the renormalisation of the interpolated normal, is [`fast_normalize_or_zero`] (its error
//! is measured by tests/api/phong.c).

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

/// `v` scaled to unit length, zero when that is not defined, with the reciprocal square
/// root from the CPU's estimate (rsqrtss, relative error at most 1.5 * 2^-12) without a
/// Newton step: GL_PHONG_HINT_WIN GL_FASTEST's renormalisation of the interpolated normal.
/// Zero and non-finite lengths give zero, as glam's `normalize_or_zero`.
#[inline(always)]
pub fn fast_normalize_or_zero(v: Vec3) -> Vec3 {
    let l2 = v.length_squared();
    if l2 > 0.0 && l2.is_finite() {
        v * fast_rsqrt(l2)
    } else {
        Vec3::ZERO
    }
}

/// 1/sqrt(x) for finite x > 0 to 1.5 * 2^-12 relatively ([`fast_normalize_or_zero`]).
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
pub fn eval(lights: &[PreLight], m: &Material, model: &Model, v: Vec3, n: Vec3) -> [f32; 8] {
    let v4 = |a: [f32; 4]| Vec3::new(a[0], a[1], a[2]);
    let mut prim = v4(m.emission) + v4(m.ambient) * v4(model.ambient);
    let mut spec_sum = Vec3::ZERO;
    let eye_dir = if model.local_viewer { (-v).normalize_or_zero() } else { Vec3::Z };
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
            let h = if !l.positional && !model.local_viewer { l.half_inf } else { (vp + eye_dir).normalize_or_zero() };
            let ndh = n.dot(h).max(0.0);
            let f = spec_pow(ndh, m.shininess);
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

/// [`pow_int`] over eight lanes (the same products in the same order), rounded to f32.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
pub fn pow_int_lanes(x: F8, e: u32) -> F8 {
    let mut b = [0f64; LANES];
    for j in 0..LANES {
        b[j] = x.0[j] as f64;
    }
    let mut acc = [1f64; LANES];
    let mut e = e;
    while e > 0 {
        if e & 1 != 0 {
            for j in 0..LANES {
                acc[j] *= b[j];
            }
        }
        e >>= 1;
        if e > 0 {
            for j in 0..LANES {
                b[j] *= b[j];
            }
        }
    }
    let mut r = F8([0.0; LANES]);
    for j in 0..LANES {
        r.0[j] = acc[j] as f32;
    }
    r
}

/// Points lit together by the lane functions (vertices in `vertex::lighting`'s batch path,
/// a block row's pixels in `fragment::phong`).
pub const LANES: usize = 8;
pub type Lanes = [f32; LANES];

/// One face's material terms that do not depend on the vertex (without color material).
pub struct FaceConst {
    /// Emission plus material ambient times the scene ambient.
    pub base: Vec3,
    pub alpha: f32,
    pub shininess: f32,
    /// Per enabled light: material times light ambient, diffuse, specular.
    pub lights: Vec<[Vec3; 3]>,
}

impl FaceConst {
    /// The terms of material `m` under `lights` and the scene ambient `model_ambient`.
    pub fn new(m: &Material, model_ambient: [f32; 4], lights: &[PreLight]) -> FaceConst {
        let v4 = |a: [f32; 4]| Vec3::new(a[0], a[1], a[2]);
        let (ma, md, ms) = (v4(m.ambient), v4(m.diffuse), v4(m.specular));
        FaceConst {
            // The products `eval` evaluates first, so the same values.
            base: v4(m.emission) + ma * v4(model_ambient),
            alpha: m.diffuse[3],
            shininess: m.shininess,
            lights: lights.iter().map(|l| [ma * l.ambient, md * l.diffuse, ms * l.specular]).collect(),
        }
    }
}

/// Eight f32 lanes; every operation is a plain loop over the lanes, which the compiler
/// turns into vector instructions (IEEE operations, so each lane is what the scalar
/// expression gives).
#[derive(Clone, Copy)]
pub struct F8(pub [f32; LANES]);

/// Eight lane conditions: all ones (true) or zero per lane, so selects are bit operations.
#[derive(Clone, Copy)]
struct M8([u32; LANES]);

macro_rules! lanewise {
    ($($name:ident($($arg:ident),*) -> F8 $body:block)*) => {
        $(#[inline(always)]
        fn $name($($arg: F8),*) -> F8 {
            let mut r = F8([0.0; LANES]);
            for j in 0..LANES {
                $(let $arg = $arg.0[j];)*
                r.0[j] = $body;
            }
            r
        })*
    };
}

macro_rules! lanetest {
    ($($name:ident($a:ident) $body:block)*) => {
        $(#[inline(always)]
        fn $name($a: F8) -> M8 {
            let mut r = M8([0; LANES]);
            for j in 0..LANES {
                let $a = $a.0[j];
                r.0[j] = 0u32.wrapping_sub($body as u32);
            }
            r
        })*
    };
}

lanewise! {
    add(a, b) -> F8 { a + b }
    sub(a, b) -> F8 { a - b }
    mul(a, b) -> F8 { a * b }
    div(a, b) -> F8 { a / b }
    sqrt(a) -> F8 { a.sqrt() }
    max0(a) -> F8 { a.max(0.0) }
    neg(a) -> F8 { -a }
}

lanetest! {
    gt0(a) { a > 0.0 }
    ne0(a) { a != 0.0 }
    // Finite and positive, as glam's `is_finite() && > 0`. Spelled as a - a == 0 (false
    // for infinities and NaN) because LLVM turns `|a| < inf` into integer class tests that
    // it does not vectorize (measured: one extract and eight integer ops per lane).
    finite_pos(a) {
        #[allow(clippy::eq_op)]
        let d = a - a;
        (d == 0.0) & (a > 0.0)
    }
}

#[inline(always)]
fn splat(x: f32) -> F8 {
    F8([x; LANES])
}

/// Lane j of `a` where `m` holds, else of `b`.
#[inline(always)]
fn select(m: M8, a: F8, b: F8) -> F8 {
    let mut r = b;
    for j in 0..LANES {
        r.0[j] = f32::from_bits((a.0[j].to_bits() & m.0[j]) | (b.0[j].to_bits() & !m.0[j]));
    }
    r
}

#[inline(always)]
fn and(a: M8, b: M8) -> M8 {
    let mut r = a;
    for j in 0..LANES {
        r.0[j] &= b.0[j];
    }
    r
}

/// x*x' + y*y' + z*z', in that order (glam's Vec3::dot).
#[inline(always)]
fn dot(a: [F8; 3], b: [F8; 3]) -> F8 {
    add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]))
}

/// Add light `l`'s contribution to eight vertices (eye positions `v`, normals `n`, directions
/// to the viewer `e`), as [`eval`] does for one.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn light_lanes(
    l: &PreLight,
    [amb, dif, spc]: &[Vec3; 3],
    shininess: f32,
    local_viewer: bool,
    separate: bool,
    v: &[Lanes; 3],
    n: &[Lanes; 3],
    e: &[Lanes; 3],
    prim: &mut [Lanes; 3],
    spec: &mut [Lanes; 3],
) {
    // Arrays are built element by element here, not with `map`: an array map over F8
    // values was sometimes left as an out-of-line call in this loop (measured).
    let f8x3 = |a: &[Lanes; 3]| [F8(a[0]), F8(a[1]), F8(a[2])];
    let (v, n, e) = (f8x3(v), f8x3(n), f8x3(e));
    let lp = [splat(l.pos.x), splat(l.pos.y), splat(l.pos.z)];
    let (vp, mut k) = if l.positional {
        let d = [sub(lp[0], v[0]), sub(lp[1], v[1]), sub(lp[2], v[2])];
        let dist = sqrt(dot(d, d));
        let some = gt0(dist);
        let rcp = div(splat(1.0), dist);
        let sel = |dc: F8| select(some, mul(dc, rcp), splat(0.0));
        let vp = [sel(d[0]), sel(d[1]), sel(d[2])];
        let att = if l.attenuation == [1.0, 0.0, 0.0] {
            // The default attenuation: 1 / (1 + 0 d + 0 d d) is 1 for finite d and NaN
            // otherwise, which is 1 + 0 d, without the division.
            add(splat(1.0), mul(splat(0.0), dist))
        } else {
            let a = [splat(l.attenuation[0]), splat(l.attenuation[1]), splat(l.attenuation[2])];
            div(splat(1.0), add(add(a[0], mul(a[1], dist)), mul(mul(a[2], dist), dist)))
        };
        (vp, att)
    } else {
        (lp, splat(1.0))
    };
    if l.spot {
        let sd = [splat(l.spot_dir.x), splat(l.spot_dir.y), splat(l.spot_dir.z)];
        let c = dot([neg(vp[0]), neg(vp[1]), neg(vp[2])], sd);
        for j in 0..LANES {
            let c = c.0[j];
            let spot = if c >= l.cos_cutoff {
                // 2.1.1: 0^0 = 1.
                if l.spot_exponent == 0.0 {
                    1.0
                } else {
                    c.max(0.0).powf(l.spot_exponent)
                }
            } else {
                0.0
            };
            k.0[j] *= spot;
        }
    }
    let ndl = dot(n, vp);
    let h = if !l.positional && !local_viewer {
        [splat(l.half_inf.x), splat(l.half_inf.y), splat(l.half_inf.z)]
    } else {
        // Vec3::normalize_or_zero, spelled out.
        let s = [add(vp[0], e[0]), add(vp[1], e[1]), add(vp[2], e[2])];
        let rcp = div(splat(1.0), sqrt(dot(s, s)));
        let ok = finite_pos(rcp);
        let sel = |sc: F8| select(ok, mul(sc, rcp), splat(0.0));
        [sel(s[0]), sel(s[1]), sel(s[2])]
    };
    let ndh = max0(dot(n, h));
    let lit = gt0(ndl);
    let on = ne0(k);
    // The specular factor where it is used: `spec_pow`, lane-wise for whole exponents, else
    // per lane (powf is a scalar libm call).
    let need = and(lit, on);
    let f = if shininess == 0.0 {
        select(need, splat(1.0), splat(0.0))
    } else if let Some(e) = whole_exponent(shininess) {
        select(need, pow_int_lanes(ndh, e), splat(0.0))
    } else {
        let mut f = splat(0.0);
        for j in 0..LANES {
            if need.0[j] != 0 {
                f.0[j] = ndh.0[j].powf(shininess);
            }
        }
        f
    };
    let nd = max0(ndl);
    for c in 0..3 {
        let mut term = add(splat(amb[c]), mul(splat(dif[c]), nd));
        let sp = mul(splat(spc[c]), f);
        if separate {
            // A light with k == 0 adds nothing (`face` skips it).
            let s = F8(spec[c]);
            spec[c] = select(and(lit, on), add(s, mul(sp, k)), s).0;
        } else {
            term = select(lit, add(term, sp), term);
        }
        let p = F8(prim[c]);
        prim[c] = select(on, add(p, mul(term, k)), p).0;
    }
}

/// [`light_lanes`] in explicit AVX2, operation for operation (Rust's `max(0.0)` and
/// `min(1.0)` are maxps/minps with the constant second, which is what they compile to; masks
/// are compare results; `select` is a blend), so bit for bit the portable lanes and
/// [`eval`] (tested in `vertex::lighting`).
#[cfg(target_arch = "x86_64")]
pub mod avx {
    use super::{whole_exponent, Lanes, PreLight, LANES};
    use glam::Vec3;
    use std::arch::x86_64::*;

    type V3 = [__m256; 3];

    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn dot(a: V3, b: V3) -> __m256 {
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a[0], b[0]), _mm256_mul_ps(a[1], b[1])), _mm256_mul_ps(a[2], b[2]))
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn load(a: &[Lanes; 3]) -> V3 {
        // SAFETY: 8-lane loads of arrays of 8, with AVX2.
        unsafe { [_mm256_loadu_ps(a[0].as_ptr()), _mm256_loadu_ps(a[1].as_ptr()), _mm256_loadu_ps(a[2].as_ptr())] }
    }

    /// x * r where `m` holds, else 0 (`select(m, mul(x, r), splat(0.0))`). Helpers rather
    /// than closures: a closure does not take on its function's target features.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn sel_mul(x: __m256, r: __m256, m: __m256) -> __m256 {
        _mm256_blendv_ps(_mm256_setzero_ps(), _mm256_mul_ps(x, r), m)
    }

    /// x^e per lane as `pow_int_lanes`: square-and-multiply in f64, one rounding to f32.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn pow_int(x: __m256, mut e: u32) -> __m256 {
        let mut b = [_mm256_cvtps_pd(_mm256_castps256_ps128(x)), _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(x))];
        let mut acc = [_mm256_set1_pd(1.0); 2];
        while e > 0 {
            if e & 1 != 0 {
                acc = [_mm256_mul_pd(acc[0], b[0]), _mm256_mul_pd(acc[1], b[1])];
            }
            e >>= 1;
            if e > 0 {
                b = [_mm256_mul_pd(b[0], b[0]), _mm256_mul_pd(b[1], b[1])];
            }
        }
        _mm256_set_m128(_mm256_cvtpd_ps(acc[1]), _mm256_cvtpd_ps(acc[0]))
    }

    /// See [`super::light_lanes`].
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[inline]
    #[target_feature(enable = "avx2")]
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn light_lanes(
        l: &PreLight,
        [amb, dif, spc]: &[Vec3; 3],
        shininess: f32,
        local_viewer: bool,
        separate: bool,
        v: &[Lanes; 3],
        n: &[Lanes; 3],
        e: &[Lanes; 3],
        prim: &mut [Lanes; 3],
        spec: &mut [Lanes; 3],
    ) {
        // SAFETY: the AVX2 helpers above, with AVX2; loads and stores of arrays of 8 lanes.
        unsafe {
            let zero = _mm256_setzero_ps();
            let one = _mm256_set1_ps(1.0);
            let (v, n, e) = (load(v), load(n), load(e));
            let lp = [_mm256_set1_ps(l.pos.x), _mm256_set1_ps(l.pos.y), _mm256_set1_ps(l.pos.z)];
            let (vp, mut k) = if l.positional {
                let d = [_mm256_sub_ps(lp[0], v[0]), _mm256_sub_ps(lp[1], v[1]), _mm256_sub_ps(lp[2], v[2])];
                let dist = _mm256_sqrt_ps(dot(d, d));
                let some = _mm256_cmp_ps::<_CMP_GT_OQ>(dist, zero);
                let rcp = _mm256_div_ps(one, dist);
                let vp = [sel_mul(d[0], rcp, some), sel_mul(d[1], rcp, some), sel_mul(d[2], rcp, some)];
                let att = if l.attenuation == [1.0, 0.0, 0.0] {
                    _mm256_add_ps(one, _mm256_mul_ps(zero, dist))
                } else {
                    let at = l.attenuation;
                    let a = [_mm256_set1_ps(at[0]), _mm256_set1_ps(at[1]), _mm256_set1_ps(at[2])];
                    let den = _mm256_add_ps(
                        _mm256_add_ps(a[0], _mm256_mul_ps(a[1], dist)),
                        _mm256_mul_ps(_mm256_mul_ps(a[2], dist), dist),
                    );
                    _mm256_div_ps(one, den)
                };
                (vp, att)
            } else {
                (lp, one)
            };
            if l.spot {
                let sd = [_mm256_set1_ps(l.spot_dir.x), _mm256_set1_ps(l.spot_dir.y), _mm256_set1_ps(l.spot_dir.z)];
                let sign = _mm256_set1_ps(-0.0);
                let c = dot([_mm256_xor_ps(vp[0], sign), _mm256_xor_ps(vp[1], sign), _mm256_xor_ps(vp[2], sign)], sd);
                let (mut cs, mut ks) = ([0f32; LANES], [0f32; LANES]);
                _mm256_storeu_ps(cs.as_mut_ptr(), c);
                _mm256_storeu_ps(ks.as_mut_ptr(), k);
                for j in 0..LANES {
                    let c = cs[j];
                    let spot = if c >= l.cos_cutoff {
                        // 2.1.1: 0^0 = 1.
                        if l.spot_exponent == 0.0 {
                            1.0
                        } else {
                            c.max(0.0).powf(l.spot_exponent)
                        }
                    } else {
                        0.0
                    };
                    ks[j] *= spot;
                }
                k = _mm256_loadu_ps(ks.as_ptr());
            }
            let ndl = dot(n, vp);
            let h = if !l.positional && !local_viewer {
                [_mm256_set1_ps(l.half_inf.x), _mm256_set1_ps(l.half_inf.y), _mm256_set1_ps(l.half_inf.z)]
            } else {
                let s = [_mm256_add_ps(vp[0], e[0]), _mm256_add_ps(vp[1], e[1]), _mm256_add_ps(vp[2], e[2])];
                let rcp = _mm256_div_ps(one, _mm256_sqrt_ps(dot(s, s)));
                // Finite and positive: rcp - rcp == 0 (false for infinities and NaN), rcp > 0.
                let ok = _mm256_and_ps(
                    _mm256_cmp_ps::<_CMP_EQ_OQ>(_mm256_sub_ps(rcp, rcp), zero),
                    _mm256_cmp_ps::<_CMP_GT_OQ>(rcp, zero),
                );
                [sel_mul(s[0], rcp, ok), sel_mul(s[1], rcp, ok), sel_mul(s[2], rcp, ok)]
            };
            let ndh = _mm256_max_ps(dot(n, h), zero);
            let lit = _mm256_cmp_ps::<_CMP_GT_OQ>(ndl, zero);
            // k != 0, true for NaN as Rust's !=.
            let on = _mm256_cmp_ps::<_CMP_NEQ_UQ>(k, zero);
            let need = _mm256_and_ps(lit, on);
            let f = if shininess == 0.0 {
                _mm256_blendv_ps(zero, one, need)
            } else if let Some(ex) = whole_exponent(shininess) {
                _mm256_blendv_ps(zero, pow_int(ndh, ex), need)
            } else {
                let (mut hs, mut fs, mut ns) = ([0f32; LANES], [0f32; LANES], [0f32; LANES]);
                _mm256_storeu_ps(hs.as_mut_ptr(), ndh);
                _mm256_storeu_ps(ns.as_mut_ptr(), need);
                for j in 0..LANES {
                    if ns[j].to_bits() != 0 {
                        fs[j] = hs[j].powf(shininess);
                    }
                }
                _mm256_loadu_ps(fs.as_ptr())
            };
            let nd = _mm256_max_ps(ndl, zero);
            for c in 0..3 {
                let mut term = _mm256_add_ps(_mm256_set1_ps(amb[c]), _mm256_mul_ps(_mm256_set1_ps(dif[c]), nd));
                let sp = _mm256_mul_ps(_mm256_set1_ps(spc[c]), f);
                if separate {
                    // A light with k == 0 adds nothing (`face` skips it).
                    let s = _mm256_loadu_ps(spec[c].as_ptr());
                    let s = _mm256_blendv_ps(s, _mm256_add_ps(s, _mm256_mul_ps(sp, k)), need);
                    _mm256_storeu_ps(spec[c].as_mut_ptr(), s);
                } else {
                    term = _mm256_blendv_ps(term, _mm256_add_ps(term, sp), lit);
                }
                let p = _mm256_loadu_ps(prim[c].as_ptr());
                let p = _mm256_blendv_ps(p, _mm256_add_ps(p, _mm256_mul_ps(term, k)), on);
                _mm256_storeu_ps(prim[c].as_mut_ptr(), p);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_normalize_is_close_to_exact() {
        // A 64-bit LCG (Knuth's MMIX constants): base imports nothing of the crate.
        let mut state = 0x1234_5678_9abc_def1u64;
        let mut unit = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        for _ in 0..10_000 {
            let v = Vec3::new(unit() - 0.5, unit() - 0.5, unit() - 0.5) * 7.0;
            let (a, b) = (v.normalize_or_zero(), fast_normalize_or_zero(v));
            assert!((a - b).length() <= 4e-4 * a.length().max(1e-30), "{v:?}: {a:?} {b:?}");
        }
        assert_eq!(fast_normalize_or_zero(Vec3::ZERO), Vec3::ZERO);
        assert_eq!(fast_normalize_or_zero(Vec3::new(f32::INFINITY, 0.0, 0.0)), Vec3::ZERO);
    }
}
