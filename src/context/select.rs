//! Render modes (5.2 selection, 5.3 feedback): glRenderMode, glSelectBuffer, the name stack,
//! hit records, glFeedbackBuffer, feedback tokens and glPassThrough.
//!
//! In GL_SELECT and GL_FEEDBACK, `Context::draw_batch` hands the batch to
//! [`crate::vertex::feedback::run`] (transform, lighting when colors are fed back, assembly,
//! clipping, culling) and the primitives it reports end here: selection widens the pending
//! hit's depth range, feedback appends tokens. Nothing is rasterized and glClear/glAccum do
//! nothing. Hit records and feedback values are collected here (bounded by the application's
//! array size) and copied into the application's array by glRenderMode, which 5.2/5.3 allow
//! ("values are not guaranteed to be written ... until RenderMode is called").
//!
//! Raster-position commands (glRasterPos, glBitmap, glDrawPixels, glCopyPixels) are not
//! implemented in this module; their hook is [`Context::raster_pos_hit`] (selection) and
//! [`Context::feedback_raster_token`] (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN,
//! GL_COPY_PIXEL_TOKEN with the raster position as the vertex).

use super::Context;
use crate::gl::*;
use crate::vertex::feedback::{self, FbPrim, FbVertex, FeedbackParams, FeedbackScratch};
use crate::vertex::lighting::LightingParams;

/// GL_MAX_NAME_STACK_DEPTH (as Mesa; the GL minimum is 64).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// Values to copy into the application's selection or feedback array (f32 feedback values
/// as their bits).
pub struct RenderOut {
    pub ptr: usize,
    pub words: Vec<u32>,
}

/// Selection and feedback state.
pub struct RenderModeState {
    pub mode: GLenum,
    pub select_ptr: usize,
    pub select_size: usize,
    select: Vec<u32>,
    /// Words the hit records needed so far (more than `select_size` on overflow).
    select_count: usize,
    hits: i32,
    hit: bool,
    hit_min: f64,
    hit_max: f64,
    pub names: Vec<GLuint>,
    pub feedback_ptr: usize,
    pub feedback_size: usize,
    pub feedback_type: GLenum,
    feedback: Vec<f32>,
    feedback_count: usize,
    scratch: FeedbackScratch,
}

impl Default for RenderModeState {
    fn default() -> Self {
        RenderModeState {
            mode: GL_RENDER,
            select_ptr: 0,
            select_size: 0,
            select: Vec::new(),
            select_count: 0,
            hits: 0,
            hit: false,
            hit_min: 1.0,
            hit_max: 0.0,
            names: Vec::new(),
            feedback_ptr: 0,
            feedback_size: 0,
            feedback_type: GL_2D,
            feedback: Vec::new(),
            feedback_count: 0,
            scratch: FeedbackScratch::default(),
        }
    }
}

/// Window depth in [0, 1] as a hit-record value, as Mesa writes it: the f32 depth times
/// 2^32 (exact), truncated to 32 bits. 5.2 asks for z * (2^32 - 1) rounded; this differs by
/// at most 1 below z = 1 (0.75 gives 0x40000000 more than half, 3221225472 for 3221225471),
/// and z = 1, a primitive on the far plane, gives 0 (Mesa's conversion wraps), so that a
/// program picking the nearest hit picks, as with Mesa, a far-plane primitive first
/// (docs/COVERAGE.md, "Where the spec leaves latitude").
fn depth_word(z: f64) -> u32 {
    let z = z.clamp(0.0, 1.0) as f32;
    (z as f64 * 4294967296.0) as u64 as u32
}

impl RenderModeState {
    /// A selection hit with these window depths.
    fn hit_z(&mut self, z: f64) {
        self.hit = true;
        self.hit_min = self.hit_min.min(z);
        self.hit_max = self.hit_max.max(z);
    }

    fn select_word(&mut self, w: u32) {
        if self.select_count < self.select_size {
            self.select.push(w);
        }
        self.select_count += 1;
    }

    /// Write the pending hit record (5.2): name count, min and max depth, the names bottom
    /// first. A record that does not fit is written partially and sets the overflow.
    fn write_hit_record(&mut self) {
        let (min, max) = (depth_word(self.hit_min), depth_word(self.hit_max));
        self.select_word(self.names.len() as u32);
        self.select_word(min);
        self.select_word(max);
        for i in 0..self.names.len() {
            self.select_word(self.names[i]);
        }
        self.hits = self.hits.saturating_add(1);
        self.hit = false;
        self.hit_min = 1.0;
        self.hit_max = 0.0;
    }

    fn flush_hit(&mut self) {
        if self.hit {
            self.write_hit_record();
        }
    }

    fn value(&mut self, v: f32) {
        if self.feedback_count < self.feedback_size {
            self.feedback.push(v);
        }
        self.feedback_count = self.feedback_count.saturating_add(1);
    }

    fn token(&mut self, t: GLenum) {
        self.value(t as f32);
    }

    /// A vertex in the layout of the feedback type (table 5.2).
    fn vertex(&mut self, v: &FbVertex) {
        let ty = self.feedback_type;
        self.value(v.win[0] as f32);
        self.value(v.win[1] as f32);
        if ty != GL_2D {
            self.value(v.win[2] as f32);
        }
        if ty == GL_4D_COLOR_TEXTURE {
            self.value(v.win[3] as f32);
        }
        if matches!(ty, GL_3D_COLOR | GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE) {
            for c in v.color {
                self.value(c);
            }
        }
        if matches!(ty, GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE) {
            for t in v.tex {
                self.value(t);
            }
        }
    }

    /// A primitive the vertex stage let through.
    fn primitive(&mut self, prim: FbPrim, polygon_mode: [GLenum; 2]) {
        if self.mode == GL_SELECT {
            // Selection depends on the polygon itself, not on its polygon mode (5.2).
            match prim {
                FbPrim::Point(v) => self.hit_z(v.win[2]),
                FbPrim::Line(a, b, _) => {
                    self.hit_z(a.win[2]);
                    self.hit_z(b.win[2]);
                }
                FbPrim::Polygon(vs, _, _) => vs.iter().for_each(|v| self.hit_z(v.win[2])),
            }
            return;
        }
        match prim {
            FbPrim::Point(v) => {
                self.token(GL_POINT_TOKEN);
                self.vertex(v);
            }
            FbPrim::Line(a, b, reset) => {
                self.token(if reset { GL_LINE_RESET_TOKEN } else { GL_LINE_TOKEN });
                self.vertex(a);
                self.vertex(b);
            }
            // Feedback follows culling and the polygon mode (5.3, 3.5.4): boundary edges as
            // lines (the stipple restarts with each polygon), or their first vertices as
            // points.
            FbPrim::Polygon(vs, boundary, front) => match polygon_mode[if front { 0 } else { 1 }] {
                GL_LINE => {
                    let mut first = true;
                    for i in 0..vs.len() {
                        if boundary[i] {
                            self.token(if first { GL_LINE_RESET_TOKEN } else { GL_LINE_TOKEN });
                            self.vertex(&vs[i]);
                            self.vertex(&vs[(i + 1) % vs.len()]);
                            first = false;
                        }
                    }
                }
                GL_POINT => {
                    for i in 0..vs.len() {
                        if boundary[i] {
                            self.token(GL_POINT_TOKEN);
                            self.vertex(&vs[i]);
                        }
                    }
                }
                _ => {
                    self.token(GL_POLYGON_TOKEN);
                    self.value(vs.len() as f32);
                    for v in vs {
                        self.vertex(v);
                    }
                }
            },
        }
    }
}

impl Context {
    /// glSelectBuffer.
    pub fn select_buffer(&mut self, size: i32, ptr: usize) {
        if self.render.mode == GL_SELECT {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if size < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.render.select_ptr = ptr;
        self.render.select_size = if ptr == 0 { 0 } else { size as usize };
    }

    /// glFeedbackBuffer.
    pub fn feedback_buffer(&mut self, size: i32, ty: GLenum, ptr: usize) {
        if self.render.mode == GL_FEEDBACK {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if size < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !matches!(ty, GL_2D | GL_3D | GL_3D_COLOR | GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.render.feedback_ptr = ptr;
        self.render.feedback_size = if ptr == 0 { 0 } else { size as usize };
        self.render.feedback_type = ty;
    }

    /// glRenderMode: leaves the current mode (returning its hit count or value count, -1 on
    /// overflow, 0 from GL_RENDER, and the data to copy out) and enters `mode`.
    pub fn render_mode(&mut self, mode: GLenum) -> (i32, Option<RenderOut>) {
        if self.begin_mode.is_some() {
            self.set_error(GL_INVALID_OPERATION);
            return (0, None);
        }
        let ok = match mode {
            GL_RENDER => true,
            GL_SELECT => self.render.select_ptr != 0,
            GL_FEEDBACK => self.render.feedback_ptr != 0,
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return (0, None);
            }
        };
        if !ok {
            // 5.2 / 5.3: entering selection or feedback before its array was given.
            self.set_error(GL_INVALID_OPERATION);
            return (0, None);
        }
        let r = &mut self.render;
        let result = match r.mode {
            GL_SELECT => {
                r.flush_hit();
                let n = if r.select_count > r.select_size { -1 } else { r.hits };
                (n, Some(RenderOut { ptr: r.select_ptr, words: std::mem::take(&mut r.select) }))
            }
            GL_FEEDBACK => {
                let n = if r.feedback_count > r.feedback_size { -1 } else { r.feedback_count as i32 };
                let words = r.feedback.drain(..).map(f32::to_bits).collect();
                (n, Some(RenderOut { ptr: r.feedback_ptr, words }))
            }
            _ => (0, None),
        };
        // "The name stack is cleared and the stack pointer reset whenever RenderMode is
        // called" (5.2); both arrays restart at their beginning.
        r.names.clear();
        r.select.clear();
        r.select_count = 0;
        r.hits = 0;
        r.hit = false;
        r.hit_min = 1.0;
        r.hit_max = 0.0;
        r.feedback.clear();
        r.feedback_count = 0;
        r.mode = mode;
        result
    }

    /// glInitNames. Name-stack commands are ignored outside selection mode.
    pub fn init_names(&mut self) {
        if self.render.mode == GL_SELECT {
            self.render.flush_hit();
            self.render.names.clear();
        }
    }

    /// glPushName.
    pub fn push_name(&mut self, name: GLuint) {
        if self.render.mode != GL_SELECT {
            return;
        }
        self.render.flush_hit();
        if self.render.names.len() >= MAX_NAME_STACK_DEPTH {
            return self.set_error(GL_STACK_OVERFLOW);
        }
        self.render.names.push(name);
    }

    /// glPopName.
    pub fn pop_name(&mut self) {
        if self.render.mode != GL_SELECT {
            return;
        }
        self.render.flush_hit();
        if self.render.names.pop().is_none() {
            self.set_error(GL_STACK_UNDERFLOW);
        }
    }

    /// glLoadName.
    pub fn load_name(&mut self, name: GLuint) {
        if self.render.mode != GL_SELECT {
            return;
        }
        if self.render.names.is_empty() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.render.flush_hit();
        if let Some(top) = self.render.names.last_mut() {
            *top = name;
        }
    }

    /// glPassThrough: a marker in feedback mode, ignored otherwise.
    pub fn pass_through(&mut self, token: f32) {
        if self.render.mode == GL_FEEDBACK {
            self.render.token(GL_PASS_THROUGH_TOKEN);
            self.render.value(token);
        }
    }

    /// Hook for raster-position commands in selection mode: a valid raster position at
    /// window depth `z` is a hit (5.2).
    pub fn raster_pos_hit(&mut self, z: f64) {
        if self.render.mode == GL_SELECT {
            self.render.hit_z(z);
        }
    }

    /// Hook for glBitmap / glDrawPixels / glCopyPixels in feedback mode with a valid raster
    /// position: `token` (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or GL_COPY_PIXEL_TOKEN)
    /// followed by the raster position as a vertex (window x, y, z, clip w, color, texture
    /// coordinates of unit 0).
    pub fn feedback_raster_token(&mut self, token: GLenum, v: &FbVertex) {
        if self.render.mode == GL_FEEDBACK {
            self.render.token(token);
            self.render.vertex(v);
        }
    }

    /// The vertex stage of selection and feedback (see the module documentation).
    pub(crate) fn feedback_batch(&mut self, mode: GLenum, elements: Option<&[u32]>) {
        let st = self.state.get();
        let ty = self.render.feedback_type;
        let feedback = self.render.mode == GL_FEEDBACK;
        let colors = feedback && matches!(ty, GL_3D_COLOR | GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE);
        let tex = feedback && matches!(ty, GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE);
        let [vx, vy, vw, vh] = st.view.rect.map(|v| v as f64);
        let [n, f] = st.view.depth_range;
        let params = FeedbackParams {
            mvp: *self.projection.top() * *self.modelview.top(),
            modelview: *self.modelview.top(),
            sx: vw / 2.0,
            ox: vx + vw / 2.0,
            sy: vh / 2.0,
            oy: vy + vh / 2.0,
            sz: (f - n) / 2.0,
            oz: (n + f) / 2.0,
            user_planes: std::array::from_fn(|k| {
                st.caps.get(GL_CLIP_PLANE0 + k as GLenum).then(|| {
                    let q = st.transform.clip_planes[k];
                    glam::Vec4::new(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32)
                })
            }),
            cull: st.caps.get(GL_CULL_FACE).then_some(st.polygon.cull_face_mode),
            front_ccw: st.polygon.front_face == GL_CCW,
            flat: st.shade_model == GL_FLAT,
            colors,
            tex: tex.then(|| (*self.texture[0].top(), self.texgen_params(0))),
            mesh: self.drawing_mesh,
        };
        let caps = st.caps;
        let material_runs = std::mem::take(&mut self.material_runs);
        let st = self.state.get();
        let light = (colors && caps.get(GL_LIGHTING)).then(|| {
            let lights = [GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7];
            let (lighting, color_material) = self.draw_lighting(self.material_track.varying);
            let mut l = LightingParams::new(
                &lighting,
                lights.map(|l| caps.get(l)),
                self.modelview.top(),
                caps.get(GL_NORMALIZE),
                caps.get(GL_RESCALE_NORMAL),
                color_material,
            );
            l.material_runs = material_runs;
            l
        });
        let polygon_mode = st.polygon.mode;
        let mut scratch = std::mem::take(&mut self.render.scratch);
        let r = &mut self.render;
        feedback::run(mode, &self.batch, elements, &params, light.as_ref(), &mut scratch, &mut |p| {
            r.primitive(p, polygon_mode)
        });
        self.render.scratch = scratch;
        self.batch.clear();
    }
}
