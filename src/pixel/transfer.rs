//! Pixel transfer (3.6.3): the glPixelZoom, glPixelTransfer and glPixelMap state
//! (GL_PIXEL_MODE_BIT) and the operations that glDrawPixels, glCopyPixels, glReadPixels and
//! texture uploads apply to pixel groups. The imaging subset's stages, which follow these
//! on whole images, are in `imaging.rs`.

use crate::gl::*;

/// GL_MAX_PIXEL_MAP_TABLE, as Mesa.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// The maps in enum order: I_TO_I, S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A, R_TO_R, G_TO_G,
/// B_TO_B, A_TO_A.
pub const NUM_MAPS: usize = 10;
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
    /// The imaging subset's scale, bias and border state (GL_PIXEL_MODE_BIT too).
    pub imaging: super::imaging::ImagingParams,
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
            imaging: Default::default(),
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
