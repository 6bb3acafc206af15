//! Pixel-rectangle state (3.6.3, 3.6.4): glPixelZoom, glPixelTransfer and the ten
//! glPixelMap tables (GL_PIXEL_MODE_BIT, kept as a `pixel::transfer::PixelState`), and their
//! queries.

use super::get::Value;
use super::Context;
use crate::gl::*;
use crate::pixel::transfer::{map_index, map_is_indexed, MAX_PIXEL_MAP_TABLE};

/// GL 2.1's GL_CURRENT_RASTER_SECONDARY_COLOR (not in the 1.5 headers; Mesa answers it).
pub const GL_CURRENT_RASTER_SECONDARY_COLOR: GLenum = 0x845f;

impl Context {
    /// glPixelTransfer{i,f}.
    pub fn pixel_transfer(&mut self, pname: GLenum, v: f32) {
        let p = &mut self.pixel_mut();
        match pname {
            GL_MAP_COLOR => p.map_color = v != 0.0,
            GL_MAP_STENCIL => p.map_stencil = v != 0.0,
            GL_INDEX_SHIFT => p.index_shift = v.round() as i32,
            GL_INDEX_OFFSET => p.index_offset = v.round() as i32,
            GL_RED_SCALE => p.scale[0] = v,
            GL_GREEN_SCALE => p.scale[1] = v,
            GL_BLUE_SCALE => p.scale[2] = v,
            GL_ALPHA_SCALE => p.scale[3] = v,
            GL_RED_BIAS => p.bias[0] = v,
            GL_GREEN_BIAS => p.bias[1] = v,
            GL_BLUE_BIAS => p.bias[2] = v,
            GL_ALPHA_BIAS => p.bias[3] = v,
            GL_DEPTH_SCALE => p.depth_scale = v,
            GL_DEPTH_BIAS => p.depth_bias = v,
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glPixelMap*: `values` already converted to the stored form (see capi).
    pub fn pixel_map(&mut self, map: GLenum, values: Vec<f32>) {
        let Some(i) = map_index(map) else { return self.set_error(GL_INVALID_ENUM) };
        let n = values.len();
        if !(1..=MAX_PIXEL_MAP_TABLE).contains(&n) || (map_is_indexed(i) && !n.is_power_of_two()) {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.pixel_mut().maps[i] = values;
    }

    /// The pixel-state queries (zoom, transfer, map sizes) and the raster position's.
    pub fn get_pixels(&self, pname: GLenum) -> Option<Value> {
        use Value::*;
        let p = &self.state.get().pixel;
        let r = &self.state.get().current.raster;
        let f = |v: f32| Some(Float(vec![v as f64]));
        let fv = |v: &[f32]| Float(v.iter().map(|&x| x as f64).collect());
        let nv = |v: &[f32]| Norm(v.iter().map(|&x| x as f64).collect());
        Some(match pname {
            GL_CURRENT_RASTER_POSITION => fv(&r.pos),
            GL_CURRENT_RASTER_POSITION_VALID => Bool(vec![r.valid]),
            GL_CURRENT_RASTER_COLOR => nv(&r.color),
            GL_CURRENT_RASTER_SECONDARY_COLOR => nv(&r.secondary),
            GL_CURRENT_RASTER_TEXTURE_COORDS => fv(&r.texcoord[self.state.get().texture.active]),
            GL_CURRENT_RASTER_DISTANCE => return f(r.distance),
            GL_CURRENT_RASTER_INDEX => return f(r.index),
            GL_ZOOM_X => return f(p.zoom[0]),
            GL_ZOOM_Y => return f(p.zoom[1]),
            GL_RED_SCALE => return f(p.scale[0]),
            GL_GREEN_SCALE => return f(p.scale[1]),
            GL_BLUE_SCALE => return f(p.scale[2]),
            GL_ALPHA_SCALE => return f(p.scale[3]),
            GL_RED_BIAS => return f(p.bias[0]),
            GL_GREEN_BIAS => return f(p.bias[1]),
            GL_BLUE_BIAS => return f(p.bias[2]),
            GL_ALPHA_BIAS => return f(p.bias[3]),
            GL_DEPTH_SCALE => return f(p.depth_scale),
            GL_DEPTH_BIAS => return f(p.depth_bias),
            GL_MAP_COLOR => Bool(vec![p.map_color]),
            GL_MAP_STENCIL => Bool(vec![p.map_stencil]),
            GL_INDEX_SHIFT => Int(vec![p.index_shift as i64]),
            GL_INDEX_OFFSET => Int(vec![p.index_offset as i64]),
            GL_MAX_PIXEL_MAP_TABLE => Int(vec![MAX_PIXEL_MAP_TABLE as i64]),
            m if (GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE).contains(&m) => {
                Int(vec![p.maps[(m - GL_PIXEL_MAP_I_TO_I_SIZE) as usize].len() as i64])
            }
            _ => return None,
        })
    }
}
