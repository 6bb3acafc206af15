//! Lighting state (2.14): lights, the light model, front and back materials, color material;
//! the context keeps it, the vertex stage lights with it.

use crate::gl::*;

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

/// One light source, with position and spot direction in eye coordinates (transformed by the
/// modelview matrix current when they were specified).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub position: [f32; 4],
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    /// Constant, linear, quadratic.
    pub attenuation: [f32; 3],
}

impl Light {
    /// Initial values (table 6.x): light 0 is white, the others black.
    pub fn new(i: usize) -> Light {
        let c = if i == 0 { [1.0, 1.0, 1.0, 1.0] } else { [0.0, 0.0, 0.0, 1.0] };
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: c,
            specular: c,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

pub use crate::base::light::Material;

/// Lighting state besides the enables.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    pub lights: [Light; MAX_LIGHTS],
    pub model_ambient: [f32; 4],
    pub local_viewer: bool,
    pub two_side: bool,
    pub color_control: GLenum,
    /// Front and back.
    pub material: [Material; 2],
    pub color_material_face: GLenum,
    pub color_material_mode: GLenum,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            lights: std::array::from_fn(Light::new),
            model_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            color_control: GL_SINGLE_COLOR,
            material: [Material::default(); 2],
            color_material_face: GL_FRONT_AND_BACK,
            color_material_mode: GL_AMBIENT_AND_DIFFUSE,
        }
    }
}

pub use crate::base::light::{MAT_AMBIENT, MAT_DIFFUSE, MAT_EMISSION, MAT_SPECULAR};

/// The material bits a glMaterial pname sets (none for GL_SHININESS and GL_COLOR_INDEXES).
pub fn material_bits(pname: GLenum) -> u8 {
    match pname {
        GL_AMBIENT => MAT_AMBIENT,
        GL_DIFFUSE => MAT_DIFFUSE,
        GL_AMBIENT_AND_DIFFUSE => MAT_AMBIENT | MAT_DIFFUSE,
        GL_SPECULAR => MAT_SPECULAR,
        GL_EMISSION => MAT_EMISSION,
        _ => 0,
    }
}

impl LightingState {
    /// The material parameters of face index `face` (0 front, 1 back) that glColorMaterial's
    /// face and mode select.
    pub fn tracked(&self, face: usize) -> u8 {
        let applies = match self.color_material_face {
            GL_FRONT => face == 0,
            GL_BACK => face == 1,
            _ => true,
        };
        if !applies {
            return 0;
        }
        match self.color_material_mode {
            GL_AMBIENT => MAT_AMBIENT,
            GL_DIFFUSE => MAT_DIFFUSE,
            GL_SPECULAR => MAT_SPECULAR,
            GL_EMISSION => MAT_EMISSION,
            _ => MAT_AMBIENT | MAT_DIFFUSE,
        }
    }

    /// Apply the color-material substitution of `color` to `m` for face index `face`
    /// (0 front, 1 back).
    pub fn color_material(&self, m: &mut Material, face: usize, color: [f32; 4]) {
        self.color_material_except(m, face, color, 0)
    }

    /// [`LightingState::color_material`] leaving the parameters of `keep` as they are.
    pub fn color_material_except(&self, m: &mut Material, face: usize, color: [f32; 4], keep: u8) {
        m.take_color(self.tracked(face) & !keep, color);
    }
}
