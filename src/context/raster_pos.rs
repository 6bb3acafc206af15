//! The current raster position (2.13): glRasterPos transforms its coordinates like a vertex
//! (modelview, projection, the view-volume and user-plane clip tests, division and the
//! viewport) and captures the color, secondary color, texture coordinates and distance that
//! pixel rectangles and bitmaps use; glWindowPos (2.13 in GL 1.4) sets it in window
//! coordinates directly. The lighting and texgen of the vertex stage are reused.

use super::{Context, MAX_TEXTURE_COORDS};
use crate::gl::*;
use crate::vertex::lighting::LightingParams;
use glam::Vec4;

/// GL_CURRENT_RASTER_* state (part of GL_CURRENT_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window x, y, z and the clip w.
    pub pos: [f32; 4],
    pub valid: bool,
    pub color: [f32; 4],
    pub secondary: [f32; 4],
    pub texcoord: [[f32; 4]; MAX_TEXTURE_COORDS],
    /// Eye distance (or the fog coordinate), the fog coordinate of the fragments.
    pub distance: f32,
    pub index: f32,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            pos: [0.0, 0.0, 0.0, 1.0],
            valid: true,
            color: [1.0; 4],
            secondary: [0.0, 0.0, 0.0, 1.0],
            texcoord: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_COORDS],
            distance: 0.0,
            index: 1.0,
        }
    }
}

fn clamp01(c: [f32; 4]) -> [f32; 4] {
    c.map(|v| v.max(0.0).min(1.0))
}

impl Context {
    /// glRasterPos with object coordinates `obj` (2.13).
    pub fn raster_pos(&mut self, obj: [f32; 4]) {
        // It reads the current values, which synchronizes glMaterial as in Mesa.
        self.sync_material();
        let st = self.state.get();
        let o = Vec4::from_array(obj);
        let mv = *self.modelview.top();
        let eye = mv * o;
        let clip = *self.projection.top() * eye;
        let inside = clip.x.abs() <= clip.w && clip.y.abs() <= clip.w && clip.z.abs() <= clip.w;
        // 2.12: a user plane keeps the points with p_eye . v_eye >= 0.
        let user_ok = (0..6).all(|k| {
            !st.caps.get(GL_CLIP_PLANE0 + k as GLenum) || {
                let q = st.transform.clip_planes[k];
                let p = Vec4::new(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32);
                p.dot(eye) >= 0.0
            }
        });
        if !(inside && user_ok) {
            self.current_mut().raster.valid = false;
            return;
        }
        let [vx, vy, vw, vh] = st.view.rect;
        let [n, f] = st.view.depth_range;
        let inv_w = 1.0 / clip.w;
        let x = clip.x * inv_w * (vw as f32 / 2.0) + vx as f32 + vw as f32 / 2.0;
        let y = clip.y * inv_w * (vh as f32 / 2.0) + vy as f32 + vh as f32 / 2.0;
        let z = (clip.z as f64 * inv_w as f64 * (f - n) / 2.0 + (n + f) / 2.0).clamp(0.0, 1.0) as f32;
        let caps = st.caps;
        let (color, secondary) = if caps.get(GL_LIGHTING) {
            let lights = [GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7];
            let (lighting, color_material) = self.draw_lighting(false);
            let l = LightingParams::new(
                &lighting,
                lights.map(|l| caps.get(l)),
                &mv,
                caps.get(GL_NORMALIZE),
                caps.get(GL_RESCALE_NORMAL),
                color_material,
            );
            // The raster position takes the front color (2.13).
            let (front, _) = l.light(obj, st.current.normal, st.current.color, false);
            let sec = if l.separate_specular() { [front[4], front[5], front[6], 1.0] } else { [0.0, 0.0, 0.0, 1.0] };
            (clamp01([front[0], front[1], front[2], front[3]]), clamp01(sec))
        } else {
            (clamp01(st.current.color), clamp01(st.current.secondary_color))
        };
        let mut texcoord = st.current.texcoord;
        for (u, t) in texcoord.iter_mut().enumerate() {
            if u < crate::base::limits::MAX_UNITS {
                if let Some(g) = self.texgen_params(u) {
                    *t = g.apply(*t, obj, st.current.normal);
                }
            }
            *t = (*self.texture[u].top() * Vec4::from_array(*t)).to_array();
        }
        let distance = if st.fog.coord_src == GL_FOG_COORDINATE {
            st.current.fog_coord
        } else {
            let e = if eye.w != 0.0 { eye.truncate() / eye.w } else { eye.truncate() };
            e.length()
        };
        self.current_mut().raster = RasterPos {
            pos: [x, y, z, clip.w],
            valid: true,
            color,
            secondary,
            texcoord,
            distance,
            index: st.current.index,
        };
        // 5.2: a valid raster position is a hit in selection mode.
        self.raster_pos_hit(z as f64);
    }

    /// glWindowPos (GL 1.4): window x and y as given, z mapped into the depth range; the
    /// current color, secondary color and texture coordinates unchanged; always valid.
    pub fn window_pos(&mut self, x: f32, y: f32, z: f32) {
        let st = self.state.get();
        let [n, f] = st.view.depth_range;
        let zw = (n + z.clamp(0.0, 1.0) as f64 * (f - n)) as f32;
        let distance = if st.fog.coord_src == GL_FOG_COORDINATE { st.current.fog_coord } else { 0.0 };
        self.current_mut().raster = RasterPos {
            pos: [x, y, zw, 1.0],
            valid: true,
            color: clamp01(st.current.color),
            secondary: clamp01(st.current.secondary_color),
            texcoord: st.current.texcoord,
            distance,
            index: st.current.index,
        };
        self.raster_pos_hit(zw as f64);
    }
}
