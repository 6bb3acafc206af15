//! Per-vertex lighting (2.14.1), run on the batch when GL_LIGHTING is on: only the enabled
//! lights are visited, and a draw with lighting off never enters this module.
//!
//! Normals go to eye space by the inverse transpose of the modelview's upper 3x3. For a
//! singular matrix the cofactor matrix (the inverse transpose times the determinant) is used
//! instead: it keeps the normal direction where one is defined (e.g. a scale of 0 in z keeps
//! z normals), and any NaN that still arises is mapped to 0 by the color clamp.

use crate::context::lighting::{Light, LightingState, Material};
use crate::gl::*;
use glam::{Mat3, Mat4, Vec3, Vec4};

/// An enabled light with what does not depend on the vertex computed once per draw.
#[derive(Clone, Copy, Debug)]
pub struct PreLight {
    /// Dehomogenized eye position (positional lights) or unit direction (directional).
    pos: Vec3,
    positional: bool,
    /// Half vector of a directional light with an infinite viewer.
    half_inf: Vec3,
    spot: bool,
    spot_dir: Vec3,
    cos_cutoff: f32,
    spot_exponent: f32,
    attenuation: [f32; 3],
    ambient: Vec3,
    diffuse: Vec3,
    specular: Vec3,
}

impl PreLight {
    fn new(l: &Light) -> PreLight {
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
}

/// Per-draw lighting data: enabled lights, normal matrix, flags.
pub struct LightingParams {
    pub lights: Vec<PreLight>,
    pub state: LightingState,
    pub normal_matrix: Mat3,
    pub normalize: bool,
    /// GL_RESCALE_NORMAL factor (1 when disabled).
    pub rescale: f32,
    pub color_material: bool,
    pub modelview: Mat4,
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
        let lights = (0..8).filter(|&i| enabled[i]).map(|i| PreLight::new(&state.lights[i])).collect();
        LightingParams {
            lights,
            state: state.clone(),
            normal_matrix,
            normalize,
            rescale,
            color_material,
            modelview: *modelview,
        }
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
        let eye = self.modelview * Vec4::from_array(obj);
        let v = if eye.w != 0.0 { eye.truncate() / eye.w } else { eye.truncate() };
        let mut n = self.normal_matrix * Vec3::from_array(normal) * self.rescale;
        if self.normalize {
            let l = n.length();
            if l > 0.0 {
                n /= l;
            }
        }
        let front = self.face(0, v, n, color);
        let backc = if back { self.face(1, v, -n, color) } else { [0.0; 8] };
        (front, backc)
    }

    fn face(&self, face: usize, v: Vec3, n: Vec3, color: [f32; 4]) -> [f32; 8] {
        let mut m: Material = self.state.material[face];
        if self.color_material {
            self.state.color_material(&mut m, face, color);
        }
        let v4 = |a: [f32; 4]| Vec3::new(a[0], a[1], a[2]);
        let mut prim = v4(m.emission) + v4(m.ambient) * v4(self.state.model_ambient);
        let mut spec_sum = Vec3::ZERO;
        let eye_dir = if self.state.local_viewer { (-v).normalize_or_zero() } else { Vec3::Z };
        let (ma, md, ms) = (v4(m.ambient), v4(m.diffuse), v4(m.specular));
        for l in &self.lights {
            let (vp, att) = if l.positional {
                let d = l.pos - v;
                let dist = d.length();
                let k = l.attenuation;
                let vp = if dist > 0.0 { d / dist } else { Vec3::ZERO };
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
                let h = if !l.positional && !self.state.local_viewer {
                    l.half_inf
                } else {
                    (vp + eye_dir).normalize_or_zero()
                };
                let ndh = n.dot(h).max(0.0);
                let f = if m.shininess == 0.0 { 1.0 } else { ndh.powf(m.shininess) };
                let sp = ms * l.specular * f;
                if self.state.color_control == GL_SEPARATE_SPECULAR_COLOR {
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
}
