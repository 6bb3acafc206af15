//! glMaterial against GL_COLOR_MATERIAL as Mesa orders them, and glLightModel. The lighting
//! state itself is `vertex::lighting::state::LightingState`.

use crate::gl::*;

/// How glMaterial and GL_COLOR_MATERIAL meet, as in Mesa (measured on llvmpipe and softpipe;
/// docs/COVERAGE.md). Mesa holds a glMaterial given outside glBegin/glEnd as a pending
/// current value, applied at its next synchronizing command (a draw, a query of current
/// state or of the material, glPushAttrib/glPopAttrib, glColorMaterial,
/// glDisable(GL_COLOR_MATERIAL), and any state command while vertices of an earlier draw are
/// still buffered), so that it lands after the copy of the current color that
/// glEnable(GL_COLOR_MATERIAL) makes: a parameter set by glMaterial just before that enable
/// keeps its value ("kept"). It then follows the current color only once that color has
/// changed at a synchronizing command, and draws whose vertices have no colors of their own
/// (no glColor between their glBegin and glEnd, no color array) light with the kept value;
/// draws with per-vertex colors use those, as ever.
#[derive(Clone, Copy, Debug, Default)]
pub struct MaterialTrack {
    /// Per face, the parameters glMaterial set since the last synchronizing command.
    pub pending: [u8; 2],
    /// Per face, the tracked parameters that kept their glMaterial values at glEnable.
    pub kept: [u8; 2],
    /// The current color when they were kept.
    pub kept_color: [f32; 4],
    /// The current draw's vertices have colors of their own (set only while some are kept).
    pub varying: bool,
    /// A draw with vertices happened and no state command since: Mesa still holds the
    /// vertices, and the next state command (glEnable(GL_COLOR_MATERIAL) included) sends
    /// them on, which also synchronizes (`capi::with_ctx_list_outside`, glFinish, glFlush).
    pub drawn: bool,
}

impl super::Context {
    /// glLightModel with its values converted to floats.
    pub fn light_model(&mut self, pname: GLenum, v: [f32; 4]) {
        if self.api == super::Api::Es1 && !super::es1::LIGHT_MODEL.contains(&pname) {
            return self.set_error(GL_INVALID_ENUM);
        }
        let lm = &mut self.lighting_mut();
        match pname {
            GL_LIGHT_MODEL_AMBIENT => lm.model_ambient = v,
            GL_LIGHT_MODEL_LOCAL_VIEWER => lm.local_viewer = v[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => lm.two_side = v[0] != 0.0,
            GL_LIGHT_MODEL_COLOR_CONTROL => {
                let m = v[0] as GLenum;
                if !matches!(m, GL_SINGLE_COLOR | GL_SEPARATE_SPECULAR_COLOR) || m as f32 != v[0] {
                    return self.set_error(GL_INVALID_ENUM);
                }
                lm.color_control = m;
            }
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }
}
