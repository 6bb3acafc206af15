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

#[cfg(target_arch = "x86_64")]
use crate::base::light::avx;
pub use crate::base::light::PreLight;
use crate::base::light::{light_lanes, FaceConst, LANES};
#[cfg(test)]
use crate::base::light::{pow_int_lanes, spec_pow, F8};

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
        let faces = [0, 1].map(|f| FaceConst::new(&self.state.material[f], self.state.model_ambient, &self.lights));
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
        crate::base::light::eval(&self.lights, &m, &self.model(), v, n)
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
