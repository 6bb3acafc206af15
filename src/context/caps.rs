//! glEnable/glDisable capabilities (GL 1.5, table 6.x "enable" entries), as a bitset.
//! The imaging subset's (ARB_imaging) are among them.

use crate::gl::*;

/// Every capability glEnable accepts, in a fixed order that defines its bit.
pub const CAPS: &[GLenum] = &[
    GL_ALPHA_TEST,
    GL_AUTO_NORMAL,
    GL_BLEND,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE1,
    GL_CLIP_PLANE2,
    GL_CLIP_PLANE3,
    GL_CLIP_PLANE4,
    GL_CLIP_PLANE5,
    GL_COLOR_LOGIC_OP,
    GL_COLOR_MATERIAL,
    GL_COLOR_SUM,
    GL_CULL_FACE,
    GL_DEPTH_TEST,
    GL_DITHER,
    GL_FOG,
    GL_INDEX_LOGIC_OP,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT2,
    GL_LIGHT3,
    GL_LIGHT4,
    GL_LIGHT5,
    GL_LIGHT6,
    GL_LIGHT7,
    GL_LIGHTING,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MULTISAMPLE,
    GL_NORMALIZE,
    GL_POINT_SMOOTH,
    GL_POINT_SPRITE_ARB,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT,
    GL_POLYGON_SMOOTH,
    GL_POLYGON_STIPPLE,
    GL_RESCALE_NORMAL,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
    GL_STENCIL_TEST_TWO_SIDE_EXT,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
    // ARB_imaging (3.6.3).
    GL_COLOR_TABLE,
    GL_POST_CONVOLUTION_COLOR_TABLE,
    GL_POST_COLOR_MATRIX_COLOR_TABLE,
    GL_CONVOLUTION_1D,
    GL_CONVOLUTION_2D,
    GL_SEPARABLE_2D,
    GL_HISTOGRAM,
    GL_MINMAX,
    // EXT/ARB_framebuffer_sRGB.
    GL_FRAMEBUFFER_SRGB,
];

/// The bits of `caps` in a [`Caps`] set (each must be in CAPS).
pub const fn caps_mask(caps: &[GLenum]) -> u128 {
    let mut m = 0u128;
    let mut i = 0;
    while i < CAPS.len() {
        let mut j = 0;
        while j < caps.len() {
            if CAPS[i] == caps[j] {
                m |= 1u128 << i;
            }
            j += 1;
        }
        i += 1;
    }
    m
}

/// The imaging subset's enables: with none of them on (and an identity color matrix), a
/// pixel command runs no imaging stage, decided by one test of this mask.
pub const IMAGING_CAPS: u128 = caps_mask(&[
    GL_COLOR_TABLE,
    GL_POST_CONVOLUTION_COLOR_TABLE,
    GL_POST_COLOR_MATRIX_COLOR_TABLE,
    GL_CONVOLUTION_1D,
    GL_CONVOLUTION_2D,
    GL_SEPARABLE_2D,
    GL_HISTOGRAM,
    GL_MINMAX,
]);

/// Bit index of a capability, None for an enum glEnable does not accept.
pub fn cap_bit(cap: GLenum) -> Option<u32> {
    CAPS.iter().position(|&c| c == cap).map(|i| i as u32)
}

/// The enable bits. Initial values per the state tables: everything off except GL_DITHER
/// and GL_MULTISAMPLE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Caps(pub u128);

impl Default for Caps {
    fn default() -> Self {
        let mut c = Caps(0);
        c.set(GL_DITHER, true);
        c.set(GL_MULTISAMPLE, true);
        c
    }
}

impl Caps {
    pub fn get(&self, cap: GLenum) -> bool {
        cap_bit(cap).is_some_and(|b| self.0 & (1u128 << b) != 0)
    }
    /// Returns false when `cap` is not a capability.
    pub fn set(&mut self, cap: GLenum, on: bool) -> bool {
        match cap_bit(cap) {
            Some(b) => {
                if on {
                    self.0 |= 1u128 << b;
                } else {
                    self.0 &= !(1u128 << b);
                }
                true
            }
            None => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn caps_fit_and_are_unique() {
        assert!(CAPS.len() <= 128);
        for (i, c) in CAPS.iter().enumerate() {
            assert_eq!(cap_bit(*c), Some(i as u32));
        }
        let d = Caps::default();
        assert!(d.get(GL_DITHER) && !d.get(GL_DEPTH_TEST));
        assert_eq!(IMAGING_CAPS.count_ones(), 8);
        assert_eq!(IMAGING_CAPS & d.0, 0);
    }
}
