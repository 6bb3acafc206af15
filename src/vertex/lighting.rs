//! Per-vertex lighting (2.14.1), run on the batch when GL_LIGHTING is on: only the enabled
//! lights are visited, and a draw with lighting off never enters this module.
//!
//! Normals go to eye space by the inverse transpose of the modelview's upper 3x3. For a
//! singular matrix the cofactor matrix (the inverse transpose times the determinant) is used
//! instead: it keeps the normal direction where one is defined (e.g. a scale of 0 in z keeps
//! z normals), and any NaN that still arises is mapped to 0 by the color clamp.

pub mod state;

use crate::gl::*;
use glam::{Mat3, Mat4, Vec3, Vec4};
use state::{Light, LightingState, Material};

use crate::base::light::whole_exponent;
pub use crate::base::light::{spec_pow, PreLight};

/// An enabled light with what does not depend on the vertex computed once per draw.
pub fn pre_light(l: &Light) -> PreLight {
    let p = Vec4::from_array(l.position);
    let positional = p.w != 0.0;
    let pos = if positional { p.truncate() / p.w } else { p.truncate().normalize_or_zero() };
    let rgb = |a: [f32; 4]| Vec3::new(a[0], a[1], a[2]);
    PreLight {
        pos,
        positional,
        half_inf: (pos + Vec3::Z).normalize_or_zero(),
        spot: l.spot_cutoff != 180.0,
        spot_dir: Vec3::from_array(l.spot_direction).normalize_or_zero(),
        cos_cutoff: l.spot_cutoff.to_radians().cos(),
        spot_exponent: l.spot_exponent,
        attenuation: l.attenuation,
        ambient: rgb(l.ambient),
        diffuse: rgb(l.diffuse),
        specular: rgb(l.specular),
    }
}

/// Per-draw lighting data: enabled lights, normal matrix, flags.
#[derive(Clone)]
pub struct LightingParams {
    pub lights: Vec<PreLight>,
    pub state: LightingState,
    pub normal_matrix: Mat3,
    pub normalize: bool,
    /// GL_RESCALE_NORMAL factor (1 when disabled).
    pub rescale: f32,
    pub color_material: bool,
    pub modelview: Mat4,
    /// The materials of the batch's first vertices when glMaterial changed the material
    /// between glBegin and glEnd, where it applies to the vertices that follow (2.6.3): run
    /// (end, front and back) covers the vertices from the previous run's end up to `end`;
    /// the vertices after the last run use `state.material`. Empty in the common case.
    pub material_runs: Vec<(usize, [Material; 2])>,
    /// GL_PHONG_WIN shading: the vertex stage passes eye normals (and eye positions when
    /// this is true) to `fragment::phong` instead of lighting.
    pub phong: Option<bool>,
}

impl LightingParams {
    pub fn new(
        state: &LightingState,
        enabled: [bool; 8],
        modelview: &Mat4,
        normalize: bool,
        rescale: bool,
        color_material: bool,
    ) -> Self {
        let m3 = Mat3::from_mat4(*modelview);
        let det = m3.determinant();
        // Inverse transpose = cofactor / det.
        let cof = Mat3::from_cols(m3.y_axis.cross(m3.z_axis), m3.z_axis.cross(m3.x_axis), m3.x_axis.cross(m3.y_axis));
        let usable = det.is_finite() && det.abs() > f32::MIN_POSITIVE;
        let normal_matrix = if usable { cof * (1.0 / det) } else { cof };
        let rescale = if rescale && usable {
            // 2.11.3: f = 1/sqrt(m31^2 + m32^2 + m33^2) over row 3 of M^-1 = column 3 of the
            // inverse transpose.
            let r = normal_matrix.z_axis;
            let l = r.length();
            if l > 0.0 && l.is_finite() {
                1.0 / l
            } else {
                1.0
            }
        } else {
            1.0
        };
        let lights = (0..8).filter(|&i| enabled[i]).map(|i| pre_light(&state.lights[i])).collect();
        LightingParams {
            lights,
            state: state.clone(),
            normal_matrix,
            normalize,
            rescale,
            color_material,
            modelview: *modelview,
            material_runs: Vec::new(),
            phong: None,
        }
    }

    /// These parameters with material `m` for every vertex.
    fn with_material(&self, m: [Material; 2]) -> LightingParams {
        let mut p = LightingParams { material_runs: Vec::new(), ..self.clone() };
        p.state.material = m;
        p
    }

    /// The material of batch vertex `i` ([`LightingParams::material_runs`]).
    fn material_of(&self, i: usize) -> [Material; 2] {
        self.material_runs.iter().find(|r| i < r.0).map_or(self.state.material, |r| r.1)
    }

    /// [`light`](Self::light) for vertex `i` of a batch, with that vertex's material.
    pub fn light_vertex(
        &self,
        i: usize,
        obj: [f32; 4],
        normal: [f32; 3],
        color: [f32; 4],
        back: bool,
    ) -> ([f32; 8], [f32; 8]) {
        if self.material_runs.is_empty() {
            return self.light(obj, normal, color, back);
        }
        self.with_material(self.material_of(i)).light(obj, normal, color, back)
    }

    /// GL_SEPARATE_SPECULAR_COLOR: the specular term goes to a secondary color.
    pub fn separate_specular(&self) -> bool {
        self.state.color_control == GL_SEPARATE_SPECULAR_COLOR
    }

    /// The lit colors of a vertex for the faces asked (`back` also computes the back face
    /// color with the back material and the reversed normal). Each is the primary RGBA
    /// followed by the secondary RGB and 0 (zero unless separate specular). Returns
    /// (front, back).
    pub fn light(&self, obj: [f32; 4], normal: [f32; 3], color: [f32; 4], back: bool) -> ([f32; 8], [f32; 8]) {
        let (v, n) = self.eye_normal(obj, normal);
        let front = self.face(0, v, n, color);
        let backc = if back { self.face(1, v, -n, color) } else { [0.0; 8] };
        (front, backc)
    }

    /// The eye position (dehomogenized) and eye normal of a vertex.
    #[inline(always)]
    pub(crate) fn eye_normal(&self, obj: [f32; 4], normal: [f32; 3]) -> (Vec3, Vec3) {
        let eye = self.modelview * Vec4::from_array(obj);
        let v = if eye.w != 0.0 { eye.truncate() / eye.w } else { eye.truncate() };
        let mut n = self.normal_matrix * Vec3::from_array(normal) * self.rescale;
        if self.normalize {
            let l = n.length();
            if l > 0.0 {
                n /= l;
            }
        }
        (v, n)
    }

    /// [`light`](Self::light) for every vertex of a batch (`normal` and `color` may be shorter
    /// than `pos`: missing normals are (0, 0, 1), as missing colors never are read without
    /// color material). Calls `emit(i, front, back)` for vertex i in order. Vertices are lit
    /// eight at a time, one light after the other over all eight (structure of arrays, which
    /// the compiler vectorizes; an AVX2 build is chosen at run time), with the arithmetic of
    /// [`light`](Self::light) in the same order, so the colors are bit-identical to it. Each
    /// vertex takes its own material when glMaterial changed it ([`Self::material_runs`]).
    pub fn light_batch(
        &self,
        pos: &[[f32; 4]],
        normal: &[[f32; 3]],
        color: &[[f32; 4]],
        back: bool,
        emit: &mut impl FnMut(usize, &[f32; 8], &[f32; 8]),
    ) {
        if !self.material_runs.is_empty() {
            return self.light_batch_runs(pos, normal, color, back, emit);
        }
        if self.color_material {
            // The material follows each vertex's color: per vertex.
            for (i, &o) in pos.iter().enumerate() {
                let nrm = normal.get(i).copied().unwrap_or([0.0, 0.0, 1.0]);
                let (f, b) = self.light(o, nrm, color[i], back);
                emit(i, &f, &b);
            }
            return;
        }
        #[cfg(target_arch = "x86_64")]
        if crate::base::cpu::use_avx2() {
            // SAFETY: the CPU has AVX2 (checked at run time just above).
            unsafe { self.light_batch_avx2(pos, normal, back, emit) };
            return;
        }
        self.light_batch_body::<false>(pos, normal, back, emit)
    }

    /// [`light_batch`](Self::light_batch) when glMaterial changed the material between
    /// glBegin and glEnd: vertex by vertex with [`light`](Self::light), which the batch path is
    /// bit-identical to, each vertex with its own material. Rare, so kept apart from the
    /// batch path.
    #[cold]
    fn light_batch_runs(
        &self,
        pos: &[[f32; 4]],
        normal: &[[f32; 3]],
        color: &[[f32; 4]],
        back: bool,
        emit: &mut impl FnMut(usize, &[f32; 8], &[f32; 8]),
    ) {
        let mut start = 0;
        for k in 0..=self.material_runs.len() {
            let (end, m) = match self.material_runs.get(k) {
                Some(&(end, m)) => (end.min(pos.len()), m),
                None => (pos.len(), self.state.material),
            };
            let p = self.with_material(m);
            for (i, &o) in pos.iter().enumerate().take(end).skip(start) {
                let nrm = normal.get(i).copied().unwrap_or([0.0, 0.0, 1.0]);
                let c = color.get(i).copied().unwrap_or([1.0; 4]);
                let (f, b) = p.light(o, nrm, c, back);
                emit(i, &f, &b);
            }
            start = start.max(end);
        }
    }

    /// The batch path with the lights applied by [`avx::light_lanes`] (explicit AVX2: the
    /// portable lane loops compiled to full-width code or to per-lane inserts depending on
    /// how the crate was split into codegen units, measured 10% apart on bench_lit8).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn light_batch_avx2(
        &self,
        pos: &[[f32; 4]],
        normal: &[[f32; 3]],
        back: bool,
        emit: &mut impl FnMut(usize, &[f32; 8], &[f32; 8]),
    ) {
        self.light_batch_body::<true>(pos, normal, back, emit)
    }

    /// The batch path without color material (the material is the same for every vertex).
    /// `AVX`: light with [`avx::light_lanes`] (only from the AVX2 build).
    #[inline(always)]
    fn light_batch_body<const AVX: bool>(
        &self,
        pos: &[[f32; 4]],
        normal: &[[f32; 3]],
        back: bool,
        emit: &mut impl FnMut(usize, &[f32; 8], &[f32; 8]),
    ) {
        let faces = [FaceConst::new(self, 0), FaceConst::new(self, 1)];
        let nfaces = if back { 2 } else { 1 };
        let separate = self.separate_specular();
        let local = self.state.local_viewer;
        for start in (0..pos.len()).step_by(LANES) {
            let count = LANES.min(pos.len() - start);
            // Per vertex, as `light`: eye position, normal, direction to the viewer. Lanes past
            // the batch's end repeat its last vertex.
            let mut v = [[0f32; LANES]; 3];
            let mut n = [[0f32; LANES]; 3];
            let mut e = [[0f32, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0; LANES], [1.0; LANES]];
            for j in 0..LANES {
                let i = start + j.min(count - 1);
                let (vj, nj) = self.eye_normal(pos[i], normal.get(i).copied().unwrap_or([0.0, 0.0, 1.0]));
                for c in 0..3 {
                    v[c][j] = vj[c];
                    n[c][j] = nj[c];
                }
                if local {
                    let ej = (-vj).normalize_or_zero();
                    for c in 0..3 {
                        e[c][j] = ej[c];
                    }
                }
            }
            let mut out = [[[0f32; 8]; LANES]; 2];
            for (face, fc) in faces.iter().enumerate().take(nfaces) {
                if face == 1 {
                    for nc in &mut n {
                        for x in nc.iter_mut() {
                            *x = -*x;
                        }
                    }
                }
                let mut prim = [[fc.base.x; LANES], [fc.base.y; LANES], [fc.base.z; LANES]];
                let mut spec = [[0f32; LANES]; 3];
                for (l, lc) in self.lights.iter().zip(&fc.lights) {
                    #[cfg(target_arch = "x86_64")]
                    if AVX {
                        // SAFETY: AVX is only set by light_batch_avx2, which runs with AVX2.
                        unsafe {
                            avx::light_lanes(l, lc, fc.shininess, local, separate, &v, &n, &e, &mut prim, &mut spec)
                        };
                        continue;
                    }
                    light_lanes(l, lc, fc.shininess, local, separate, &v, &n, &e, &mut prim, &mut spec);
                }
                // 2.14.6: both colors are clamped to [0, 1].
                let clamp = |x: f32| x.max(0.0).min(1.0);
                for (j, o) in out[face].iter_mut().enumerate() {
                    *o = [
                        clamp(prim[0][j]),
                        clamp(prim[1][j]),
                        clamp(prim[2][j]),
                        clamp(fc.alpha),
                        clamp(spec[0][j]),
                        clamp(spec[1][j]),
                        clamp(spec[2][j]),
                        0.0,
                    ];
                }
            }
            for (j, (f, b)) in out[0].iter().zip(&out[1]).take(count).enumerate() {
                emit(start + j, f, b);
            }
        }
    }

    fn face(&self, face: usize, v: Vec3, n: Vec3, color: [f32; 4]) -> [f32; 8] {
        let mut m: Material = self.state.material[face];
        if self.color_material {
            self.state.color_material(&mut m, face, color);
        }
        crate::base::light::eval::<crate::base::light::Exact>(&self.lights, &m, &self.model(), v, n)
    }

    /// The light model's values the lighting equation reads.
    pub fn model(&self) -> crate::base::light::Model {
        crate::base::light::Model {
            ambient: self.state.model_ambient,
            local_viewer: self.state.local_viewer,
            separate: self.separate_specular(),
        }
    }
}

/// [`pow_int`] over eight lanes (the same products in the same order), rounded to f32.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn pow_int_lanes(x: F8, e: u32) -> F8 {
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

/// Vertices lit together by [`LightingParams::light_batch`].
const LANES: usize = 8;
type Lanes = [f32; LANES];

/// One face's material terms that do not depend on the vertex (without color material).
struct FaceConst {
    /// Emission plus material ambient times the scene ambient.
    base: Vec3,
    alpha: f32,
    shininess: f32,
    /// Per enabled light: material times light ambient, diffuse, specular.
    lights: Vec<[Vec3; 3]>,
}

impl FaceConst {
    fn new(p: &LightingParams, face: usize) -> FaceConst {
        let m = &p.state.material[face];
        let v4 = |a: [f32; 4]| Vec3::new(a[0], a[1], a[2]);
        let (ma, md, ms) = (v4(m.ambient), v4(m.diffuse), v4(m.specular));
        FaceConst {
            // The products `face` evaluates first, so the same values.
            base: v4(m.emission) + ma * v4(p.state.model_ambient),
            alpha: m.diffuse[3],
            shininess: m.shininess,
            lights: p.lights.iter().map(|l| [ma * l.ambient, md * l.diffuse, ms * l.specular]).collect(),
        }
    }
}

/// Eight f32 lanes; every operation is a plain loop over the lanes, which the compiler
/// turns into vector instructions (IEEE operations, so each lane is what the scalar
/// expression gives).
#[derive(Clone, Copy)]
struct F8([f32; LANES]);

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
/// to the viewer `e`), as `LightingParams::face` does for one.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn light_lanes(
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
/// `LightingParams::light` (tested).
#[cfg(target_arch = "x86_64")]
mod avx {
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
    use super::state::LightingState;
    use super::*;

    fn rnd(seed: &mut u32) -> f32 {
        *seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
        (*seed >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
    }

    #[test]
    fn spec_pow_is_as_close_as_powf() {
        // Against the power in f64 (within 1e-15 relatively for these exponents): never
        // further than 0.5 ulp + a hair, and never further than powf.
        let mut seed = 3u32;
        for s in [1.0f32, 2.0, 5.0, 32.0, 77.0, 128.0] {
            for _ in 0..2000 {
                let x = (rnd(&mut seed) + 1.0) * 0.5;
                let exact = (x as f64).powf(s as f64);
                let ulp = (f32::from_bits((exact as f32).to_bits() + 1) - exact as f32) as f64;
                let got = (spec_pow(x, s) as f64 - exact).abs();
                assert!(got <= 0.5 * ulp * (1.0 + 1e-6), "{x}^{s}: {got} vs ulp {ulp}");
                assert!(got <= (x.powf(s) as f64 - exact).abs() + 1e-6 * ulp, "{x}^{s}");
            }
        }
        assert_eq!(spec_pow(0.0, 0.0), 1.0);
        assert_eq!(spec_pow(0.0, 32.0), 0.0);
        assert_eq!(spec_pow(0.5, 2.5), 0.5f32.powf(2.5));
        let x = F8([0.0, 0.1, 0.5, 0.9, 0.99, 1.0, 1.5, 0.75]);
        for e in [1, 3, 32, 128] {
            let l = pow_int_lanes(x, e);
            for j in 0..LANES {
                assert_eq!(l.0[j].to_bits(), spec_pow(x.0[j], e as f32).to_bits());
            }
        }
    }

    /// The batch path (baseline and AVX2 builds) gives the per-vertex colors bit for bit.
    #[test]
    fn batch_matches_per_vertex() {
        let mut seed = 1u32;
        for config in 0..64u32 {
            let mut st = LightingState {
                local_viewer: config & 1 != 0,
                two_side: config & 2 != 0,
                color_control: if config & 4 != 0 { GL_SEPARATE_SPECULAR_COLOR } else { GL_SINGLE_COLOR },
                ..Default::default()
            };
            st.material[0].shininess = if config & 8 != 0 { 0.0 } else { 27.5 };
            st.material[1].shininess = 5.0;
            st.material[0].specular = [0.9, 0.8, 0.7, 1.0];
            st.material[1].diffuse = [0.3, 0.5, 0.7, 0.4];
            let mut enabled = [false; 8];
            for (i, l) in st.lights.iter_mut().enumerate().take(5) {
                enabled[i] = true;
                l.position =
                    [rnd(&mut seed) * 3.0, rnd(&mut seed) * 3.0, rnd(&mut seed), if i % 2 == 0 { 1.0 } else { 0.0 }];
                l.diffuse = [0.6, 0.5, 0.4, 1.0];
                l.specular = [0.7, 0.7, 0.7, 1.0];
                l.ambient = [0.1, 0.2, 0.05, 1.0];
                if config & 16 != 0 {
                    l.attenuation = [1.0, 0.3, 0.2];
                }
                if config & 32 != 0 && i < 3 {
                    l.spot_cutoff = 40.0;
                    l.spot_exponent = if i == 0 { 0.0 } else { 3.5 };
                    l.spot_direction = [0.0, 0.0, -1.0];
                }
            }
            let mv = Mat4::from_translation(Vec3::new(0.1, -0.2, -3.0)) * Mat4::from_rotation_y(0.7);
            let p = LightingParams::new(&st, enabled, &mv, config % 3 == 0, config % 5 == 0, false);
            let count = 8 * 3 + 5;
            let pos: Vec<[f32; 4]> =
                (0..count).map(|_| [rnd(&mut seed), rnd(&mut seed), rnd(&mut seed), 1.0]).collect();
            // One normal short: the last vertex takes (0, 0, 1).
            let nrm: Vec<[f32; 3]> = (0..count - 1).map(|_| [rnd(&mut seed), rnd(&mut seed), rnd(&mut seed)]).collect();
            let col = vec![[1.0; 4]; count];
            let want: Vec<_> = (0..count)
                .map(|i| p.light(pos[i], nrm.get(i).copied().unwrap_or([0.0, 0.0, 1.0]), col[i], st.two_side))
                .collect();
            let check = |got: &[([f32; 8], [f32; 8])]| {
                assert_eq!(got.len(), count);
                for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                    let bits = |a: &[f32; 8]| a.map(f32::to_bits);
                    assert_eq!(bits(&g.0), bits(&w.0), "config {config} vertex {i} front");
                    if st.two_side {
                        assert_eq!(bits(&g.1), bits(&w.1), "config {config} vertex {i} back");
                    }
                }
            };
            let mut got = Vec::new();
            p.light_batch_body::<false>(&pos, &nrm, st.two_side, &mut |i, f, b| {
                assert_eq!(i, got.len());
                got.push((*f, *b));
            });
            check(&got);
            #[cfg(target_arch = "x86_64")]
            if std::is_x86_feature_detected!("avx2") {
                let mut got = Vec::new();
                // SAFETY: AVX2 checked just above.
                unsafe { p.light_batch_avx2(&pos, &nrm, st.two_side, &mut |_, f, b| got.push((*f, *b))) };
                check(&got);
            }
        }
    }
}
