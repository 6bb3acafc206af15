//! Attribute stacks (6.1.14): glPushAttrib saves the groups of server state named by its mask
//! and glPopAttrib restores exactly those groups; glPushClientAttrib/glPopClientAttrib do the
//! same for pixel-store and vertex-array client state.

use super::texture::TARGETS;
use super::{caps::CAPS, Context, State};
use crate::base::limits::MAX_UNITS;
use crate::gl::*;
use crate::texture::object::TextureObject;
use std::sync::Arc;

/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// The attribute group a capability belongs to besides GL_ENABLE_BIT (table 6.x).
fn cap_group(cap: GLenum) -> GLbitfield {
    match cap {
        // EXT_framebuffer_sRGB: FRAMEBUFFER_SRGB is color-buffer state too (as in Mesa).
        GL_ALPHA_TEST | GL_BLEND | GL_DITHER | GL_COLOR_LOGIC_OP | GL_INDEX_LOGIC_OP | GL_FRAMEBUFFER_SRGB => {
            GL_COLOR_BUFFER_BIT
        }
        GL_AUTO_NORMAL => GL_EVAL_BIT,
        c if (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).contains(&c) || (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&c) => {
            GL_EVAL_BIT
        }
        c if (GL_CLIP_PLANE0..=GL_CLIP_PLANE5).contains(&c) => GL_TRANSFORM_BIT,
        GL_NORMALIZE | GL_RESCALE_NORMAL => GL_TRANSFORM_BIT,
        GL_COLOR_MATERIAL | GL_LIGHTING => GL_LIGHTING_BIT,
        c if (GL_LIGHT0..=GL_LIGHT7).contains(&c) => GL_LIGHTING_BIT,
        GL_CULL_FACE
        | GL_POLYGON_SMOOTH
        | GL_POLYGON_STIPPLE
        | GL_POLYGON_OFFSET_FILL
        | GL_POLYGON_OFFSET_LINE
        | GL_POLYGON_OFFSET_POINT => GL_POLYGON_BIT,
        GL_DEPTH_TEST => GL_DEPTH_BUFFER_BIT,
        GL_FOG => GL_FOG_BIT,
        GL_LINE_SMOOTH | GL_LINE_STIPPLE => GL_LINE_BIT,
        // ARB_point_sprite: the enable is in the point group too.
        GL_POINT_SMOOTH | GL_POINT_SPRITE_ARB => GL_POINT_BIT,
        GL_SCISSOR_TEST => GL_SCISSOR_BIT,
        GL_STENCIL_TEST | GL_STENCIL_TEST_TWO_SIDE_EXT => GL_STENCIL_BUFFER_BIT,
        GL_MULTISAMPLE | GL_SAMPLE_ALPHA_TO_COVERAGE | GL_SAMPLE_ALPHA_TO_ONE | GL_SAMPLE_COVERAGE => {
            GL_MULTISAMPLE_BIT
        }
        GL_TEXTURE_1D
        | GL_TEXTURE_2D
        | GL_TEXTURE_3D
        | GL_TEXTURE_CUBE_MAP
        | GL_TEXTURE_RECTANGLE_ARB
        | GL_TEXTURE_GEN_S
        | GL_TEXTURE_GEN_T
        | GL_TEXTURE_GEN_R
        | GL_TEXTURE_GEN_Q => GL_TEXTURE_BIT,
        // Tables 6.17-6.20: the imaging enables are pixel state too.
        GL_COLOR_TABLE
        | GL_POST_CONVOLUTION_COLOR_TABLE
        | GL_POST_COLOR_MATRIX_COLOR_TABLE
        | GL_CONVOLUTION_1D
        | GL_CONVOLUTION_2D
        | GL_SEPARABLE_2D
        | GL_HISTOGRAM
        | GL_MINMAX => GL_PIXEL_MODE_BIT,
        _ => 0,
    }
}

/// One glPushAttrib: the mask, the state when pushed, and with GL_TEXTURE_BIT the texture
/// objects then bound, whose parameters glPopAttrib restores after the bindings (6.1.14;
/// table 6.16 puts every glTexParameter value in the texture group). Each object is held as
/// it was: a later change copies it first (`context::texture`, copy on write).
pub struct Pushed {
    mask: GLbitfield,
    state: Box<State>,
    /// (unit, target index, bound name, the object).
    bound: Vec<(usize, usize, u32, Arc<TextureObject>)>,
}

impl Context {
    /// glPushAttrib.
    pub fn push_attrib(&mut self, mask: GLbitfield) {
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.set_error(GL_STACK_OVERFLOW);
        }
        self.sync_material();
        let mut bound = Vec::new();
        if mask & GL_TEXTURE_BIT != 0 {
            let t = &self.state.get().texture;
            for u in 0..MAX_UNITS {
                for ti in 0..TARGETS.len() {
                    bound.push((u, ti, t.units[u].bound[ti], t.bound_on(u, ti)));
                }
            }
        }
        self.attrib_stack.push(Pushed { mask, state: Box::new(self.state.get().clone()), bound });
    }

    /// glPopAttrib.
    pub fn pop_attrib(&mut self) {
        let Some(p) = self.attrib_stack.pop() else { return self.set_error(GL_STACK_UNDERFLOW) };
        self.sync_material();
        let buffers = (self.state.get().color.draw_buffer, self.state.get().read_buffer);
        restore(self.state.raw_mut(), &p.state, p.mask);
        self.changed_all();
        self.restored_buffers(buffers);
        // Objects bound again (not deleted since the push) get their parameters back.
        let t = &mut self.texture_mut();
        for (u, ti, name, saved) in &p.bound {
            if t.units[*u].bound[*ti] != *name {
                continue;
            }
            if *name == 0 {
                Arc::make_mut(&mut t.defaults[*ti]).copy_params(saved);
            } else {
                t.with_object_mut(*name, |o| o.copy_params(saved));
            }
        }
        self.update_draw_target();
        if p.mask & GL_LIGHTING_BIT != 0 {
            // Mesa restores color material through glColorMaterial: the current color goes
            // into the tracked parameters when it is on.
            self.material_track.kept = [0, 0];
            self.track_color_material();
        }
    }
}

/// Copy the groups of `mask` from `saved` into `st`.
pub fn restore(st: &mut State, saved: &State, mask: GLbitfield) {
    let has = |b: GLbitfield| mask & b != 0;
    for &cap in CAPS {
        if has(GL_ENABLE_BIT) || has(cap_group(cap)) {
            st.caps.set(cap, saved.caps.get(cap));
        }
    }
    // The per-unit texture enables belong to both groups; GL_TEXTURE_BIT restores them with
    // the whole units below.
    if has(GL_ENABLE_BIT) {
        for (u, s) in st.texture.units.iter_mut().zip(&saved.texture.units) {
            u.enables = s.enables;
        }
    }
    if has(GL_CURRENT_BIT) {
        st.current = saved.current;
    }
    if has(GL_POINT_BIT) {
        st.point = saved.point;
    }
    if has(GL_LINE_BIT) {
        st.line = saved.line;
    }
    if has(GL_POLYGON_BIT) {
        st.polygon = saved.polygon;
    }
    if has(GL_POLYGON_STIPPLE_BIT) {
        st.polygon_stipple = saved.polygon_stipple;
    }
    if has(GL_PIXEL_MODE_BIT) {
        st.read_buffer = saved.read_buffer;
        st.pixel = saved.pixel.clone();
    }
    if has(GL_LIGHTING_BIT) {
        st.lighting = saved.lighting.clone();
        st.shade_model = saved.shade_model;
    }
    if has(GL_FOG_BIT) {
        st.fog = saved.fog;
    }
    if has(GL_DEPTH_BUFFER_BIT) {
        st.depth = saved.depth;
    }
    if has(GL_ACCUM_BUFFER_BIT) {
        st.clear_accum = saved.clear_accum;
    }
    if has(GL_STENCIL_BUFFER_BIT) {
        st.stencil = saved.stencil;
    }
    if has(GL_VIEWPORT_BIT) {
        st.view = saved.view;
    }
    if has(GL_TRANSFORM_BIT) {
        st.transform = saved.transform;
    }
    if has(GL_COLOR_BUFFER_BIT) {
        st.color = saved.color;
    }
    if has(GL_HINT_BIT) {
        st.hints = saved.hints;
    }
    if has(GL_TEXTURE_BIT) {
        // Bindings and environment; the objects themselves are not attribute state. A bound
        // name deleted since the push falls back to the default texture.
        let mut units = saved.texture.units.clone();
        for b in units.iter_mut().flat_map(|u| u.bound.iter_mut()) {
            if !st.texture.is_texture(*b) {
                *b = 0;
            }
        }
        st.texture.units = units;
        st.texture.active = saved.texture.active;
    }
    if has(GL_SCISSOR_BIT) {
        st.scissor = saved.scissor;
    }
    if has(GL_LIST_BIT) {
        st.list_base = saved.list_base;
    }
    if has(GL_MULTISAMPLE_BIT) {
        st.sample_coverage = saved.sample_coverage;
    }
    if has(GL_EVAL_BIT) {
        // The enables (maps, GL_AUTO_NORMAL) are restored with the capabilities above.
        st.eval_grid = saved.eval_grid;
    }
}

impl Context {
    /// glXCopyContext: the server groups of `mask` from `saved`.
    pub fn copy_groups(&mut self, saved: &State, mask: GLbitfield) {
        restore(self.state.raw_mut(), saved, mask);
        self.changed_all();
    }

    /// glPopClientAttrib: the client groups of `mask` from `saved`.
    pub fn restore_client(&mut self, saved: &State, mask: GLbitfield) {
        restore_client(self.state.raw_mut(), saved, mask);
        self.changed_all();
    }
}

/// Copy the client groups of `mask` from `saved` into `st`.
fn restore_client(st: &mut State, saved: &State, mask: GLbitfield) {
    if mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
        st.pack = saved.pack;
        st.unpack = saved.unpack;
    }
    if mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
        st.arrays = saved.arrays.clone();
    }
}
