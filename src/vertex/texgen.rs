//! Texture coordinate generation (2.11.4): per coordinate S, T, R, Q, when its
//! GL_TEXTURE_GEN_* is enabled, OBJECT_LINEAR (plane . object position), EYE_LINEAR (eye plane,
//! transformed by the inverse modelview when specified, . eye position), SPHERE_MAP,
//! REFLECTION_MAP and NORMAL_MAP from the eye position and normal. Generated coordinates then
//! go through the texture matrix like specified ones.

use crate::gl::*;
use glam::{Mat3, Mat4, Vec3, Vec4};

/// Generation state of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenCoord {
    pub mode: GLenum,
    pub object_plane: [f32; 4],
    /// Stored in eye space.
    pub eye_plane: [f32; 4],
}

/// Initial values (table 6.x): EYE_LINEAR with planes (1,0,0,0), (0,1,0,0), 0, 0.
pub fn initial() -> [TexGenCoord; 4] {
    let p = |i: usize| {
        let mut v = [0.0; 4];
        if i < 2 {
            v[i] = 1.0;
        }
        v
    };
    std::array::from_fn(|i| TexGenCoord { mode: GL_EYE_LINEAR, object_plane: p(i), eye_plane: p(i) })
}

/// The generated coordinates of one draw.
#[derive(Clone, Copy, Debug)]
pub struct TexGenParams {
    pub enabled: [bool; 4],
    pub coords: [TexGenCoord; 4],
    pub modelview: Mat4,
    pub normal_matrix: Mat3,
}

impl TexGenParams {
    /// Whether any mode needs the eye normal.
    pub fn needs_normal(&self) -> bool {
        (0..4).any(|i| {
            self.enabled[i] && matches!(self.coords[i].mode, GL_SPHERE_MAP | GL_REFLECTION_MAP | GL_NORMAL_MAP)
        })
    }

    /// Replace the enabled coordinates of `tc` for a vertex at object position `obj` with
    /// normal `n`.
    pub fn apply(&self, tc: [f32; 4], obj: [f32; 4], n: [f32; 3]) -> [f32; 4] {
        let o = Vec4::from_array(obj);
        let e = self.modelview * o;
        let needs_n = self.needs_normal();
        let (ne, r) = if needs_n {
            // u: unit vector from the eye to the vertex; r = u - 2 n (n . u).
            let u = if e.w != 0.0 { e.truncate() / e.w } else { e.truncate() }.normalize_or_zero();
            let ne = (self.normal_matrix * Vec3::from_array(n)).normalize_or_zero();
            (ne, u - 2.0 * ne * ne.dot(u))
        } else {
            (Vec3::ZERO, Vec3::ZERO)
        };
        let m = {
            let z1 = r + Vec3::Z;
            let len = z1.length();
            if len > 0.0 {
                2.0 * len
            } else {
                1.0
            }
        };
        let mut out = tc;
        for i in 0..4 {
            if !self.enabled[i] {
                continue;
            }
            let c = &self.coords[i];
            out[i] = match c.mode {
                GL_OBJECT_LINEAR => Vec4::from_array(c.object_plane).dot(o),
                GL_EYE_LINEAR => Vec4::from_array(c.eye_plane).dot(e),
                // 2.11.4: s = r_x / m + 1/2, t = r_y / m + 1/2 (only S and T).
                GL_SPHERE_MAP => {
                    if i < 2 {
                        r[i] / m + 0.5
                    } else {
                        tc[i]
                    }
                }
                GL_REFLECTION_MAP => {
                    if i < 3 {
                        r[i]
                    } else {
                        tc[i]
                    }
                }
                GL_NORMAL_MAP => {
                    if i < 3 {
                        ne[i]
                    } else {
                        tc[i]
                    }
                }
                _ => tc[i],
            };
        }
        out
    }
}
