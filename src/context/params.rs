//! The GL semantics of glFog, glPointParameter and glPixelStore: argument checks, clamping
//! and the state change (capi converts the argument forms and calls these).

use super::Context;
use crate::gl::*;

impl Context {
    /// glFog for one parameter given as floats (`v` holds 4 values for GL_FOG_COLOR).
    pub fn fog(&mut self, pname: GLenum, v: &[f32]) {
        if self.api == super::Api::Es1 && !super::es1::FOG.contains(&pname) {
            return self.set_error(GL_INVALID_ENUM);
        }
        match pname {
            GL_FOG_MODE => {
                let m = v[0] as GLenum;
                if !matches!(m, GL_LINEAR | GL_EXP | GL_EXP2) || v[0] != m as f32 {
                    return self.set_error(GL_INVALID_ENUM);
                }
                self.fog_mut().mode = m;
            }
            GL_FOG_DENSITY => {
                if v[0] < 0.0 {
                    return self.set_error(GL_INVALID_VALUE);
                }
                self.fog_mut().density = v[0];
            }
            GL_FOG_START => self.fog_mut().start = v[0],
            GL_FOG_END => self.fog_mut().end = v[0],
            GL_FOG_INDEX => self.fog_mut().index = v[0],
            GL_FOG_COLOR => {
                self.fog_mut().color = [v[0], v[1], v[2], v[3]].map(|x| if x > 0.0 { x.min(1.0) } else { 0.0 })
            }
            GL_FOG_COORDINATE_SOURCE => {
                let m = v[0] as GLenum;
                if !matches!(m, GL_FOG_COORDINATE | GL_FRAGMENT_DEPTH) || v[0] != m as f32 {
                    return self.set_error(GL_INVALID_ENUM);
                }
                self.fog_mut().coord_src = m;
            }
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glPointParameter (1.4). The fade threshold (3.3, multisampling only) is stored but not
    /// applied to multisampled points, as llvmpipe does not (measured).
    pub fn point_parameter(&mut self, pname: GLenum, v: [f32; 3]) {
        match pname {
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE if v[0] < 0.0 || v[0].is_nan() => {
                self.set_error(GL_INVALID_VALUE)
            }
            GL_POINT_SIZE_MIN => self.point_mut().size_min = v[0],
            GL_POINT_SIZE_MAX => self.point_mut().size_max = v[0],
            GL_POINT_FADE_THRESHOLD_SIZE => self.point_mut().fade_threshold = v[0],
            GL_POINT_DISTANCE_ATTENUATION => self.point_mut().attenuation = v,
            // NV_point_sprite; a value other than the three is GL_INVALID_VALUE, as Mesa's.
            // (GL_POINT_SPRITE_COORD_ORIGIN is GL 2.0, and Mesa takes it only from 2.0 on: an
            // unknown pname here.)
            GL_POINT_SPRITE_R_MODE_NV => match v[0] as GLenum {
                m @ (GL_ZERO | GL_S | GL_R) => self.point_mut().sprite_r_mode = m,
                _ => self.set_error(GL_INVALID_VALUE),
            },
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    pub fn pixel_store(&mut self, pname: GLenum, v: i32) {
        if self.api == super::Api::Es1 && !super::es1::PIXEL_STORE.contains(&pname) {
            return self.set_error(GL_INVALID_ENUM);
        }
        let neg = v < 0;
        let (store, field) = match pname {
            GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT | GL_PACK_IMAGE_HEIGHT | GL_PACK_SKIP_IMAGES => {
                (self.pack_mut(), pname)
            }
            GL_UNPACK_SWAP_BYTES..=GL_UNPACK_ALIGNMENT | GL_UNPACK_IMAGE_HEIGHT | GL_UNPACK_SKIP_IMAGES => {
                (self.unpack_mut(), pname)
            }
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        let is = |p: GLenum, q: GLenum| field == p || field == q;
        if is(GL_PACK_SWAP_BYTES, GL_UNPACK_SWAP_BYTES) {
            store.swap_bytes = v != 0;
        } else if is(GL_PACK_LSB_FIRST, GL_UNPACK_LSB_FIRST) {
            store.lsb_first = v != 0;
        } else if is(GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT) {
            if !matches!(v, 1 | 2 | 4 | 8) {
                return self.set_error(GL_INVALID_VALUE);
            }
            store.alignment = v;
        } else {
            if neg {
                return self.set_error(GL_INVALID_VALUE);
            }
            if is(GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH) {
                store.row_length = v;
            } else if is(GL_PACK_SKIP_ROWS, GL_UNPACK_SKIP_ROWS) {
                store.skip_rows = v;
            } else if is(GL_PACK_SKIP_PIXELS, GL_UNPACK_SKIP_PIXELS) {
                store.skip_pixels = v;
            } else if is(GL_PACK_IMAGE_HEIGHT, GL_UNPACK_IMAGE_HEIGHT) {
                store.image_height = v;
            } else {
                store.skip_images = v;
            }
        }
    }
}
