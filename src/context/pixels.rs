//! Pixel-rectangle state (3.6.3, 3.6.4): glPixelZoom, glPixelTransfer and the ten
//! glPixelMap tables (GL_PIXEL_MODE_BIT), their queries, and the pixel-transfer operations
//! that glDrawPixels, glCopyPixels, glReadPixels and texture uploads apply to pixel groups.
//! The imaging subset (color table, convolution, color matrix, histogram, minmax) is not
//! implemented.

use super::get::Value;
use super::Context;
use crate::gl::*;

/// GL_MAX_PIXEL_MAP_TABLE, as Mesa.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;
/// GL 2.1's GL_CURRENT_RASTER_SECONDARY_COLOR (not in the 1.5 headers; Mesa answers it).
pub const GL_CURRENT_RASTER_SECONDARY_COLOR: GLenum = 0x845f;

/// The maps in enum order: I_TO_I, S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A, R_TO_R, G_TO_G,
/// B_TO_B, A_TO_A.
pub const NUM_MAPS: usize = 10;
pub const MAP_I_TO_I: usize = 0;
pub const MAP_S_TO_S: usize = 1;
pub const MAP_I_TO_R: usize = 2;
pub const MAP_R_TO_R: usize = 6;

/// The index of a GL_PIXEL_MAP_* enum.
pub fn map_index(map: GLenum) -> Option<usize> {
    (GL_PIXEL_MAP_I_TO_I..=GL_PIXEL_MAP_A_TO_A).contains(&map).then(|| (map - GL_PIXEL_MAP_I_TO_I) as usize)
}

/// Whether a map is indexed by a color or stencil index (its size must be a power of two).
pub fn map_is_indexed(i: usize) -> bool {
    i < MAP_R_TO_R
}

/// Whether a map holds integer indices (I_TO_I, S_TO_S) rather than color components.
pub fn map_holds_index(i: usize) -> bool {
    i < MAP_I_TO_R
}

#[derive(Clone, Debug, PartialEq)]
pub struct PixelState {
    pub zoom: [f32; 2],
    /// RED, GREEN, BLUE, ALPHA scale and bias.
    pub scale: [f32; 4],
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// The ten tables (see [`NUM_MAPS`]); each holds 1..=MAX_PIXEL_MAP_TABLE entries.
    pub maps: [Vec<f32>; NUM_MAPS],
}

impl Default for PixelState {
    fn default() -> Self {
        PixelState {
            zoom: [1.0, 1.0],
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

/// The pixel-transfer operations of 3.6.3 as they apply to one draw, read or upload.
#[derive(Clone, Debug)]
pub struct Transfer {
    scale: [f32; 4],
    bias: [f32; 4],
    depth_scale: f32,
    depth_bias: f32,
    map_color: bool,
    map_stencil: bool,
    index_shift: i32,
    index_offset: i32,
    maps: [Vec<f32>; NUM_MAPS],
}

impl Transfer {
    pub fn new(p: &PixelState) -> Transfer {
        Transfer {
            scale: p.scale,
            bias: p.bias,
            depth_scale: p.depth_scale,
            depth_bias: p.depth_bias,
            map_color: p.map_color,
            map_stencil: p.map_stencil,
            index_shift: p.index_shift,
            index_offset: p.index_offset,
            maps: p.maps.clone(),
        }
    }

    /// True when RGBA groups pass unchanged.
    pub fn color_identity(&self) -> bool {
        self.scale == [1.0; 4] && self.bias == [0.0; 4] && !self.map_color
    }

    /// True when no group of any kind changes.
    pub fn is_identity(&self) -> bool {
        self.color_identity()
            && self.depth_scale == 1.0
            && self.depth_bias == 0.0
            && !self.map_stencil
            && self.index_shift == 0
            && self.index_offset == 0
    }

    /// Scale and bias, then with GL_MAP_COLOR the R_TO_R.. A_TO_A lookups (3.6.3). The
    /// result is not clamped (final conversion does that).
    #[inline]
    pub fn color(&self, g: [f32; 4]) -> [f32; 4] {
        let mut out = [0.0; 4];
        for c in 0..4 {
            let v = g[c] * self.scale[c] + self.bias[c];
            out[c] = if self.map_color { lookup_component(&self.maps[MAP_R_TO_R + c], v) } else { v };
        }
        out
    }

    /// Depth scale and bias (clamping is the final conversion's).
    #[inline]
    pub fn depth(&self, d: f32) -> f32 {
        d * self.depth_scale + self.depth_bias
    }

    /// Index shift and offset (3.6.3, "Arithmetic on Indices").
    #[inline]
    pub fn shift_index(&self, i: i64) -> i64 {
        let s = self.index_shift;
        // In i64: -s of i32::MIN does not overflow there.
        let s = s as i64;
        let v = if s >= 0 { i.wrapping_shl(s.min(63) as u32) } else { i >> (-s).min(63) };
        v.wrapping_add(self.index_offset as i64)
    }

    /// A stencil index after shift, offset and (GL_MAP_STENCIL) the S_TO_S map.
    #[inline]
    pub fn stencil(&self, i: i64) -> i64 {
        let v = self.shift_index(i);
        if self.map_stencil {
            lookup_index(&self.maps[MAP_S_TO_S], v) as i64
        } else {
            v
        }
    }

    /// A color index after shift and offset, converted to RGBA by the I_TO_R.. I_TO_A maps
    /// (an RGBA context always maps indices, 3.6.3).
    #[inline]
    pub fn index_to_rgba(&self, i: i64) -> [f32; 4] {
        let v = self.shift_index(i);
        std::array::from_fn(|c| lookup_index(&self.maps[MAP_I_TO_R + c], v))
    }
}

/// A color-component map: the entry at round(c * (size - 1)) for c clamped to [0, 1].
#[inline]
fn lookup_component(map: &[f32], v: f32) -> f32 {
    let n = map.len().max(1);
    let c = v.max(0.0).min(1.0);
    let i = (c * (n - 1) as f32).round() as usize;
    map.get(i.min(n - 1)).copied().unwrap_or(0.0)
}

/// An index map (size a power of two): the entry at index & (size - 1).
#[inline]
fn lookup_index(map: &[f32], i: i64) -> f32 {
    let n = map.len().max(1);
    map.get((i as u64 as usize) & (n - 1)).copied().unwrap_or(0.0)
}

impl Context {
    /// glPixelTransfer{i,f}.
    pub fn pixel_transfer(&mut self, pname: GLenum, v: f32) {
        let p = &mut self.state.pixel;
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
        self.state.pixel.maps[i] = values;
    }

    /// The pixel-state queries (zoom, transfer, map sizes) and the raster position's.
    pub fn get_pixels(&self, pname: GLenum) -> Option<Value> {
        use Value::*;
        let p = &self.state.pixel;
        let r = &self.state.raster;
        let f = |v: f32| Some(Float(vec![v as f64]));
        let fv = |v: &[f32]| Float(v.iter().map(|&x| x as f64).collect());
        let nv = |v: &[f32]| Norm(v.iter().map(|&x| x as f64).collect());
        Some(match pname {
            GL_CURRENT_RASTER_POSITION => fv(&r.pos),
            GL_CURRENT_RASTER_POSITION_VALID => Bool(vec![r.valid]),
            GL_CURRENT_RASTER_COLOR => nv(&r.color),
            GL_CURRENT_RASTER_SECONDARY_COLOR => nv(&r.secondary),
            GL_CURRENT_RASTER_TEXTURE_COORDS => fv(&r.texcoord[self.state.texture.active]),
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
