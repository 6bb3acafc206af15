//! A GL context: the state machine behind the C entry points.
//!
//! Entry points in `capi` check what needs no state, then call the methods here. State that
//! the fragment stages read is snapshotted into the renderer at draw time; changing it only
//! marks the snapshot stale.

pub mod arrays;
pub mod attrib;
pub mod blit;
pub mod buffer;
pub mod caps;
pub mod es1;
pub mod eval;
pub mod fbo;
pub mod fbo_cmd;
pub mod get;
pub mod groups;
pub mod imaging;
pub mod lighting;
pub mod list;
pub mod matrix;
pub mod params;
pub mod pixel_draw;
pub mod pixels;
pub mod query;
pub mod raster_pos;
pub mod select;
pub mod texture;

use crate::base::geom::Rect;
use crate::base::limits::{EMIT_CHUNK, MAX_LINE_WIDTH, MAX_POINT_SIZE};
use crate::fragment::blend::BlendState;
use crate::fragment::fog::{FogParams, FogState};
use crate::fragment::stencil::{DepthState, StencilState};
use crate::fragment::{DrawState, FragmentParams};
use crate::framebuffer::{copy_out::Drawable, depth_storage_bits, ColorBuffer, ColorTarget, Framebuffer};
use crate::gl::*;
use crate::raster::setup::{SpriteCoords, SpriteR};
use crate::raster::Renderer;
use crate::vertex::lighting::LightingParams;
use crate::vertex::{self, Batch, FogVarying, VertexParams};
use matrix::MatrixStack;

/// Stack depths: as Mesa (GL minimums are 32 / 2 / 2).
pub const MAX_MODELVIEW_STACK_DEPTH: usize = 32;
pub const MAX_PROJECTION_STACK_DEPTH: usize = 32;
pub const MAX_TEXTURE_STACK_DEPTH: usize = 10;
/// Largest drawable (OSMESA_MAX_WIDTH/HEIGHT, GL_MAX_VIEWPORT_DIMS).
pub const MAX_SIZE: i32 = 16384;
/// Texture-coordinate sets kept as current state.
pub const MAX_TEXTURE_COORDS: usize = 8;

/// glGenTextures/glGenBuffers/glGenQueries: `n` names not in `names` (reserved, not yet
/// objects) and not `taken` (objects), counting up after `*last` and skipping 0 on
/// wrapping; they are reserved in `names`.
pub fn gen_names(
    names: &mut std::collections::BTreeSet<u32>,
    last: &mut u32,
    n: usize,
    taken: impl Fn(u32) -> bool,
) -> Vec<u32> {
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        *last = last.wrapping_add(1).max(1);
        let name = *last;
        if !names.contains(&name) && !taken(name) {
            names.insert(name);
            out.push(name);
        }
    }
    out
}

/// The initial value of every glHint target: GL_DONT_CARE (table 6.32), unless the
/// environment variable SOFTGL_DEFAULT_HINT is `fastest` or `nicest`, a speed-against-error
/// knob for programs that never call glHint (only GL_FOG_HINT and GL_PHONG_HINT_WIN change
/// rendering).
fn initial_hint() -> GLenum {
    static HINT: std::sync::OnceLock<GLenum> = std::sync::OnceLock::new();
    *HINT.get_or_init(|| match std::env::var("SOFTGL_DEFAULT_HINT").as_deref() {
        Ok("fastest") => GL_FASTEST,
        Ok("nicest") => GL_NICEST,
        _ => GL_DONT_CARE,
    })
}

/// Which vertices of a display-list block one draw takes.
#[derive(Clone, Debug)]
pub enum BlockPart {
    /// These vertices, read in place.
    Range(std::ops::Range<usize>),
    /// Chunk `k` (of `EMIT_CHUNK` vertices) from the block's distinct vertices, by index.
    Chunk(usize),
}

impl BlockPart {
    /// Vertices the draw sends to assembly.
    fn len(&self, b: &list::Block) -> usize {
        match self {
            BlockPart::Range(r) => r.len(),
            BlockPart::Chunk(k) => (b.pos.len() - k * EMIT_CHUNK).min(EMIT_CHUNK),
        }
    }
}

/// Index of a glHint target in `State::hints`.
pub fn hint_index(target: GLenum) -> Option<usize> {
    Some(match target {
        GL_PERSPECTIVE_CORRECTION_HINT => 0,
        GL_POINT_SMOOTH_HINT => 1,
        GL_LINE_SMOOTH_HINT => 2,
        GL_POLYGON_SMOOTH_HINT => 3,
        GL_FOG_HINT => 4,
        GL_TEXTURE_COMPRESSION_HINT => 5,
        GL_GENERATE_MIPMAP_HINT => 6,
        GL_PHONG_HINT_WIN => 7,
        _ => return None,
    })
}

pub use groups::{
    ColorBufferAttrib, CurrentAttrib, DepthAttrib, Dirty, FogAttrib, LineAttrib, PointAttrib, PolygonAttrib, State,
    StencilAttrib, TransformAttrib, ViewportAttrib,
};

/// What the context was created with (OSMesaCreateContextExt).
#[derive(Clone, Copy, Debug)]
pub struct Config {
    /// OSMESA_RGBA, OSMESA_BGRA, ...
    pub format: GLenum,
    pub depth_bits: i32,
    pub stencil_bits: i32,
    pub accum_bits: i32,
}

/// Which vertex attributes besides position and color the state consumes
/// ([`Context::used_attributes`]).
#[derive(Clone, Copy, Debug)]
pub struct UsedAttributes {
    pub fog_coord: bool,
    pub normal: bool,
    pub edge_flag: bool,
    pub texcoord: [bool; crate::base::limits::MAX_UNITS],
    pub secondary: bool,
}

/// The client API a context implements, decided when it is created (EGL's eglBindAPI and
/// EGL_CONTEXT_CLIENT_VERSION) and never changed: OpenGL 1.5 compatibility, or OpenGL ES
/// 1.1 common profile (the same fixed-function pipeline with ES's strings, its
/// fixed-point arrays and point size arrays, and its paletted textures).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Api {
    #[default]
    Gl,
    Es1,
}

pub struct Context {
    pub config: Config,
    /// The context's API (see [`Api`]).
    pub api: Api,
    state: groups::Tracked,
    error: GLenum,
    /// The primitive mode while between glBegin and glEnd.
    pub begin_mode: Option<GLenum>,
    pub batch: Batch,
    /// A vertex of the current glBegin/glEnd could not be stored (`grow_batch`).
    batch_lost: bool,
    /// Buffer objects (GL 1.5).
    pub buffers: buffer::BufferState,
    /// Set at glBegin: glVertex records the current fog coordinate.
    pub capture_fog_coord: bool,
    /// Set at glBegin: glVertex records the current normal (lighting is on).
    pub capture_normal: bool,
    /// Set at glBegin: glVertex records the edge flag (a polygon mode is not GL_FILL).
    pub capture_edge_flag: bool,
    /// Set at glBegin: glVertex records the texture coordinates of each enabled unit.
    pub capture_texcoord: [bool; crate::base::limits::MAX_UNITS],
    /// Set at glBegin: glVertex records the secondary color (GL_COLOR_SUM without lighting).
    pub capture_secondary: bool,
    /// Any of the captures above: without one, a vertex is its position and color.
    capture_extra: bool,
    /// The normal is the only one of them (lit, untextured drawing).
    capture_normal_only: bool,
    /// Batches that deferred draws have finished with (see `draw_batch`).
    spare_batches: std::sync::Arc<std::sync::Mutex<Vec<vertex::Batch>>>,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    pub texture: Vec<MatrixStack>,
    /// The color matrix stack (ARB_imaging; glMatrixMode(GL_COLOR)).
    pub color_matrix: MatrixStack,
    /// The imaging subset's color tables, filters, histogram and minmax (no attribute group).
    pub imaging: crate::pixel::imaging::Imaging,
    /// The framebuffer and the frame recorded into it; None until first made current.
    pub renderer: Option<Renderer>,
    pub drawable: Option<Drawable>,
    /// OSMesaColorClamp: clamp fragment colors of float buffers (8-bit buffers always
    /// clamp). Off by default, as Mesa's GL_FIXED_ONLY default.
    pub clamp_color: bool,
    viewport_initialized: bool,
    /// glPushAttrib / glPushClientAttrib stacks: the mask and the state when pushed.
    pub attrib_stack: Vec<attrib::Pushed>,
    pub client_attrib_stack: Vec<(GLbitfield, Box<State>)>,
    /// Display lists: the (possibly shared) namespace and the list being compiled.
    pub lists: list::ListState,
    /// Occlusion query objects (GL 1.5).
    pub queries: query::QueryState,
    /// Evaluator maps (5.1; not attribute state).
    pub eval_maps: eval::Maps,
    /// glRenderMode, selection and feedback (5.2, 5.3).
    pub render: select::RenderModeState,
    /// Framebuffer and renderbuffer objects, their bindings and framebuffers.
    pub fbo: fbo::FboState,
    /// Between glBegin and glEnd, the materials that glMaterial replaced, each with the batch
    /// length when it did: the vertices before that length are lit with it (see
    /// `vertex::lighting::LightingParams::material_runs`). Taken by each draw of the batch.
    pub material_runs: Vec<(usize, [crate::vertex::lighting::state::Material; 2])>,
    /// Set while glDrawElements/glDrawRangeElements draws: Mesa splits their quads along 1-3
    /// (`vertex::assemble::Split`).
    pub drawing_elements: bool,
    /// Set while glEvalMesh2(GL_FILL) draws its quad strips (`vertex::assemble::Split`).
    pub drawing_mesh: bool,
    /// glMaterial against GL_COLOR_MATERIAL as in Mesa.
    pub material_track: lighting::MaterialTrack,
    /// KHR_context_flush_control: whether releasing the context flushes it (the default;
    /// a GLX context made with GLX_CONTEXT_RELEASE_BEHAVIOR_NONE_ARB does not).
    pub release_flush: bool,
}

impl Context {
    pub fn new(config: Config) -> Context {
        Context {
            config,
            api: Api::Gl,
            state: Default::default(),
            error: GL_NO_ERROR,
            begin_mode: None,
            batch: Batch::default(),
            batch_lost: false,
            buffers: Default::default(),
            capture_fog_coord: false,
            capture_normal: false,
            capture_edge_flag: false,
            capture_texcoord: [false; crate::base::limits::MAX_UNITS],
            capture_secondary: false,
            capture_extra: false,
            capture_normal_only: false,
            spare_batches: Default::default(),
            modelview: MatrixStack::new(MAX_MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_STACK_DEPTH),
            texture: (0..MAX_TEXTURE_COORDS).map(|_| MatrixStack::new(MAX_TEXTURE_STACK_DEPTH)).collect(),
            color_matrix: MatrixStack::new(crate::pixel::imaging::MAX_COLOR_MATRIX_STACK_DEPTH),
            imaging: Default::default(),
            renderer: None,
            drawable: None,
            clamp_color: false,
            viewport_initialized: false,
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            lists: list::ListState::default(),
            queries: query::QueryState::default(),
            eval_maps: eval::Maps::default(),
            render: select::RenderModeState::default(),
            fbo: fbo::FboState::default(),
            material_runs: Vec::new(),
            drawing_elements: false,
            drawing_mesh: false,
            material_track: Default::default(),
            release_flush: true,
        }
    }

    /// Record an error: the first one sticks until glGetError reads it (as Mesa does).
    pub fn set_error(&mut self, e: GLenum) {
        if crate::base::debug::enabled() {
            crate::base::debug::gl_error(e);
        }
        if self.error == GL_NO_ERROR {
            self.error = e;
        }
    }

    /// Swap the recorded error for `e` (the OpenGL ES fixed-point queries run a float query
    /// with no error pending, to see its own, then put the first error back).
    pub fn replace_error(&mut self, e: GLenum) -> GLenum {
        std::mem::replace(&mut self.error, e)
    }

    /// glGetError.
    pub fn take_error(&mut self) -> GLenum {
        // A panic a raster thread caught in this context's work lost primitives or pixels:
        // the command is reported failed as the C boundary reports its own panics.
        if self.renderer.as_ref().is_some_and(|r| r.take_worker_panics()) {
            self.set_error(GL_OUT_OF_MEMORY);
        }
        std::mem::replace(&mut self.error, GL_NO_ERROR)
    }

    /// The GL state, for reading; it changes only through the group accessors below.
    #[inline]
    pub fn state(&self) -> &State {
        self.state.get()
    }

    /// A change to the groups `bits`: what is derived from them is made again before the
    /// next draw (the fragment snapshot, for the groups in `groups::SNAPSHOT`). The group
    /// accessors call it, so no setter can forget it.
    #[inline]
    fn changed(&mut self, bits: Dirty) {
        if bits & groups::SNAPSHOT != 0 {
            self.invalidate();
        }
    }

    /// GL_LIGHTING_BIT's material parameters, which change between vertices (glMaterial,
    /// color material): the fragment snapshot does not depend on them.
    #[inline]
    pub fn material_mut(&mut self) -> &mut [crate::vertex::lighting::state::Material; 2] {
        self.changed(groups::MATERIAL);
        &mut self.state.raw_mut().lighting.material
    }

    /// Every group may have changed (glPopAttrib, glPopClientAttrib).
    fn changed_all(&mut self) {
        self.changed(!0);
    }

    /// The fragment snapshot must be rebuilt before the next draw: for what it reads
    /// beside `State` (the draw target, texture objects, the active occlusion query).
    fn invalidate(&mut self) {
        if let Some(r) = self.renderer.as_mut() {
            r.invalidate_state();
        }
    }

    /// Multisample rasterization is on (3.2.1): the draw framebuffer has sample buffers and
    /// GL_MULTISAMPLE is enabled.
    pub fn multisample_raster(&self) -> bool {
        self.state.get().caps.get(GL_MULTISAMPLE) && self.draw_samples() > 0
    }

    /// OSMesaColorClamp: the clamp is a fragment parameter of the draw snapshot.
    pub fn set_clamp_color(&mut self, on: bool) {
        if self.clamp_color != on {
            self.clamp_color = on;
            self.invalidate();
        }
    }

    /// Attach a caller buffer (OSMesaMakeCurrent). Reallocates the framebuffer when the size
    /// or format changed; the first attachment also sets viewport and scissor to its size.
    pub fn bind_drawable(&mut self, d: Drawable) -> bool {
        let kind = d.color_kind();
        let needs_new = match self.window_renderer() {
            Some(r) => r.fb().width != d.width || r.fb().height != d.height || r.fb().kind != kind,
            None => true,
        };
        if needs_new {
            let fb = match Framebuffer::new(
                d.width,
                d.height,
                kind,
                depth_storage_bits(self.config.depth_bits),
                self.config.stencil_bits > 0,
                self.config.accum_bits > 0,
            ) {
                Some(fb) => fb,
                None => return false,
            };
            *self.window_renderer_slot() = Some(Renderer::new(fb));
        }
        if !self.viewport_initialized {
            self.view_mut().rect = [0, 0, d.width, d.height];
            *self.scissor_mut() = [0, 0, d.width, d.height];
            self.viewport_initialized = true;
        }
        self.drawable = Some(d);
        self.update_draw_target();
        true
    }

    /// Draw into `fb`, a handle on a shared framebuffer (a GLX drawable's buffers, which
    /// other contexts may draw into too), instead of a caller buffer of this context's own.
    /// A new storage gets a new renderer, after what was recorded for the old one is
    /// rasterized; the first framebuffer also sets viewport and scissor to its size.
    pub fn attach_shared(&mut self, fb: Framebuffer) {
        let same = self.window_renderer().is_some_and(|r| r.fb().same_storage(&fb));
        let (w, h) = (fb.width, fb.height);
        if !same {
            let slot = self.window_renderer_slot();
            if let Some(r) = slot.as_mut() {
                r.flush();
            }
            *slot = Some(Renderer::new(fb));
        }
        if !self.viewport_initialized {
            self.view_mut().rect = [0, 0, w, h];
            *self.scissor_mut() = [0, 0, w, h];
            self.viewport_initialized = true;
        }
        self.drawable = None;
        self.update_draw_target();
    }

    /// Let go of the window framebuffer (made current with no surface, EGL_KHR_surfaceless_context):
    /// what was recorded for it is rasterized first; drawing then reaches only framebuffer
    /// objects (the window framebuffer is absent, as with an incomplete object).
    pub fn detach_window(&mut self) {
        let slot = self.window_renderer_slot();
        if let Some(r) = slot.as_mut() {
            r.flush();
        }
        *slot = None;
        self.drawable = None;
        self.update_draw_target();
    }

    /// The color buffers glDrawBuffer's mode names (4.2.1): GL_FRONT_AND_BACK and GL_LEFT
    /// both left buffers; a framebuffer without a back buffer draws every mode into its
    /// front one. None for GL_NONE.
    pub fn draw_target(&self) -> Option<ColorTarget> {
        let t = match self.state.get().color.draw_buffer {
            GL_NONE => return None,
            GL_BACK | GL_BACK_LEFT => ColorTarget::Back,
            GL_FRONT_AND_BACK | GL_LEFT => ColorTarget::Both,
            _ => ColorTarget::Front,
        };
        Some(self.renderer.as_ref().map_or(t, |r| r.fb().target(t)))
    }

    /// The color buffer glReadBuffer's mode names (4.3.2: GL_FRONT and GL_LEFT are the front
    /// left buffer).
    pub fn read_color_buffer(&self) -> ColorBuffer {
        if let Some(b) = self.fbo_read_buffer() {
            return b;
        }
        match self.state.get().read_buffer {
            GL_BACK | GL_BACK_LEFT => ColorBuffer::Back,
            _ => ColorBuffer::Front,
        }
    }

    /// Point the renderer at the buffers glDrawBuffer names (after it or a glPopAttrib
    /// changed them, or a new framebuffer was bound). GL_NONE writes no color and leaves
    /// the target as it was.
    pub fn update_draw_target(&mut self) {
        if let Some(t) = self.draw_target() {
            if let Some(r) = self.renderer.as_mut() {
                r.set_target(t);
            }
        }
    }

    /// Rasterize everything recorded.
    pub fn flush_raster(&mut self) {
        if let Some(r) = self.renderer.as_mut() {
            r.flush();
        }
    }

    /// glFlush/glFinish: rasterize and copy the image into the caller's buffer. What was
    /// drawn into framebuffer objects' texture images is copied into the textures (other
    /// contexts sharing them may read them after this).
    pub fn finish(&mut self) {
        if self.fbo.draw != 0 {
            self.fbo_sync();
        }
        let d = self.drawable;
        match (self.window_renderer_mut(), d.as_ref()) {
            (Some(r), Some(d)) => r.finish_into(d),
            (Some(r), None) => r.flush(),
            _ => {}
        }
    }

    /// The matrix stack glMatrixMode selects.
    pub fn current_stack(&mut self) -> &mut MatrixStack {
        match self.state.get().transform.matrix_mode {
            GL_PROJECTION => &mut self.projection,
            GL_TEXTURE => &mut self.texture[self.state.get().texture.active],
            GL_COLOR => &mut self.color_matrix,
            _ => &mut self.modelview,
        }
    }

    /// 2^n - 1 for the context's n depth bits (1 without a depth buffer): the depth
    /// buffer's largest value, the scale between window z and depth-buffer steps.
    pub fn depth_max(&self) -> f64 {
        match depth_storage_bits(self.config.depth_bits) {
            0 => 1.0,
            n => ((1u64 << n) - 1) as f64,
        }
    }

    /// The stencil state back-facing polygons use when the stencil test is on and it differs
    /// from the front face's: EXT_stencil_two_side's with GL_STENCIL_TEST_TWO_SIDE_EXT on,
    /// else ATI_separate_stencil's (Mesa's faces 2 and 1). Chosen here, once per snapshot:
    /// with equal faces the one-sided stage runs.
    fn stencil_back_state(&self) -> Option<StencilState> {
        let st = self.state.get();
        let two = st.caps.get(GL_STENCIL_TEST_TWO_SIDE_EXT) as usize;
        st.caps
            .get(GL_STENCIL_TEST)
            .then(|| st.stencil.back[two].draw_state())
            .filter(|b| *b != st.stencil_front().draw_state())
    }

    fn fragment_params(&self) -> FragmentParams {
        let st = self.state.get();
        let on = |c| st.caps.get(c);
        let clamp01 = |v: f32| v.max(0.0).min(1.0);
        FragmentParams {
            depth: on(GL_DEPTH_TEST).then_some(DepthState { func: st.depth.func, write: st.depth.mask }),
            color_mask: {
                // A framebuffer object's color image writes only the components it has.
                let ch = self.draw_channels();
                [0, 1, 2, 3].map(|i| st.color.mask[i] && ch[i])
            },
            draw_buffer_none: st.color.draw_buffer == GL_NONE,
            draw_both: matches!(st.color.draw_buffer, GL_FRONT_AND_BACK | GL_LEFT)
                && self.draw_target() == Some(ColorTarget::Both),
            alpha_test: on(GL_ALPHA_TEST).then_some((st.color.alpha_func, st.color.alpha_ref)),
            stencil: on(GL_STENCIL_TEST).then(|| st.stencil_front().draw_state()),
            // Chosen here, once per snapshot: with equal faces the one-sided stage runs.
            stencil_back: self.stencil_back_state(),
            // EXT_blend_logic_op: with the blend equation LOGIC_OP, enabling blending
            // enables the logic op instead (as COLOR_LOGIC_OP, which takes precedence anyway).
            blend: (on(GL_BLEND) && st.color.blend_equation[0] != GL_LOGIC_OP).then(|| BlendState {
                src_rgb: st.color.blend_func[0],
                dst_rgb: st.color.blend_func[1],
                src_a: st.color.blend_func[2],
                dst_a: st.color.blend_func[3],
                eq_rgb: st.color.blend_equation[0],
                eq_a: st.color.blend_equation[1],
                color: st.color.blend_color,
            }),
            logic_op: (on(GL_COLOR_LOGIC_OP) || on(GL_BLEND) && st.color.blend_equation[0] == GL_LOGIC_OP)
                .then_some(st.color.logic_op),
            fog: on(GL_FOG).then(|| FogState {
                params: self.fog_params(),
                color: st.fog.color.map(clamp01),
                per_vertex: st.hints[4] == GL_FASTEST,
            }),
            color_sum: self.color_sum(),
            // Set by `draw_vertices`, the only draw that lights (pixel rectangles' raster
            // position is lit per vertex).
            phong: None,
            polygon_stipple: on(GL_POLYGON_STIPPLE).then_some(st.polygon_stipple),
            // Sprites ignore GL_POINT_SMOOTH (ARB_point_sprite 3.3).
            smooth: (on(GL_POINT_SMOOTH) && !on(GL_POINT_SPRITE_ARB) || on(GL_LINE_SMOOTH) || on(GL_POLYGON_SMOOTH))
                && !self.multisample_raster(),
            clamp_float: self.clamp_color,
            multisample: crate::fragment::multisample::MsParams {
                enabled: on(GL_MULTISAMPLE),
                alpha_to_coverage: on(GL_SAMPLE_ALPHA_TO_COVERAGE),
                alpha_to_one: on(GL_SAMPLE_ALPHA_TO_ONE),
                coverage: on(GL_SAMPLE_COVERAGE).then_some(st.sample_coverage),
            },
            framebuffer_srgb: on(GL_FRAMEBUFFER_SRGB),
            texture: self.texture_units(),
            occlusion: self.queries.active.as_ref().map(|(_, c)| c.clone()),
        }
    }

    /// GL_WIN_phong_shading: with glShadeModel(GL_PHONG_WIN) and lighting on, what the
    /// fragment stage lights with (with lighting off GL_PHONG_WIN shades as GL_SMOOTH, as
    /// the extension says). The materials are those the vertex stage would light this draw
    /// with (`draw_lighting`: color material's kept parameters resolved), which are not in
    /// the snapshot's groups: `draw_vertices` compares them with the current snapshot's.
    fn phong_state(&self) -> Option<std::sync::Arc<crate::fragment::phong::PhongState>> {
        let st = self.state.get();
        if st.shade_model != GL_PHONG_WIN || !st.caps.get(GL_LIGHTING) {
            return None;
        }
        let (lighting, color_material) = self.draw_lighting(self.material_track.varying);
        let lights: Vec<_> = (0..crate::vertex::lighting::state::MAX_LIGHTS)
            .filter(|&i| st.caps.get(GL_LIGHT0 + i as GLenum))
            .map(|i| crate::vertex::lighting::pre_light(&lighting.lights[i]))
            .collect();
        let position = crate::fragment::phong::PhongState::needs_position(&lights, lighting.local_viewer);
        Some(std::sync::Arc::new(crate::fragment::phong::PhongState {
            lights,
            material: lighting.material,
            model: crate::base::light::Model {
                ambient: lighting.model_ambient,
                local_viewer: lighting.local_viewer,
                separate: lighting.color_control == GL_SEPARATE_SPECULAR_COLOR,
            },
            two_side: lighting.two_side,
            track: if color_material { [lighting.tracked(0), lighting.tracked(1)] } else { [0, 0] },
            fast: st.hints[7] == GL_FASTEST,
            position,
        }))
    }

    /// 3.9: the secondary color is added with separate specular lighting, or with
    /// GL_COLOR_SUM and lighting off (lit vertices without it have a zero secondary).
    fn color_sum(&self) -> bool {
        let st = self.state.get();
        if st.caps.get(GL_LIGHTING) {
            st.lighting.color_control == GL_SEPARATE_SPECULAR_COLOR
        } else {
            st.caps.get(GL_COLOR_SUM)
        }
    }

    /// The textures the next draw samples, in unit order.
    pub fn texture_units(&self) -> Vec<crate::fragment::texture::TextureUnitState> {
        (0..crate::base::limits::MAX_UNITS).filter_map(|u| self.texture_unit(u)).collect()
    }

    /// The texture unit `u` samples: the enabled target's bound object when complete
    /// (3.8.10: an incomplete texture disables the unit).
    pub fn texture_unit(&self, u: usize) -> Option<crate::fragment::texture::TextureUnitState> {
        let ti = self.state.get().texture.units[u].enabled_target()?;
        let obj = self.state.get().texture.bound_on(u, ti);
        if !obj.is_complete() {
            return None;
        }
        let img = obj.image(0, obj.base_level)?;
        let base = obj.env_base()?;
        let dims = crate::texture::object::target_dims(obj.target).unwrap_or(2);
        // λ's scale from coordinates to texels (3.8.8): a rectangle texture's coordinates are
        // texels already (ARB_texture_rectangle).
        let size = if obj.target == GL_TEXTURE_RECTANGLE_ARB {
            [1.0, 1.0, 0.0]
        } else {
            [
                img.width as f32,
                if dims >= 2 { img.height as f32 } else { 0.0 },
                if dims >= 3 { img.depth as f32 } else { 0.0 },
            ]
        };
        Some(crate::fragment::texture::TextureUnitState {
            unit: u,
            obj: obj.clone(),
            env: self.state.get().texture.units[u].env,
            base,
            size,
            select: crate::texture::sample::LevelSelect::new(&obj, 0),
        })
    }

    /// The fog equation's parameters.
    pub fn fog_params(&self) -> FogParams {
        let st = self.state.get();
        FogParams { mode: st.fog.mode, density: st.fog.density, start: st.fog.start, end: st.fog.end }
    }

    /// The scissor box within the framebuffer when GL_SCISSOR_TEST is on, else the framebuffer.
    pub fn scissor_rect(&self, fb_w: i32, fb_h: i32) -> Rect {
        let fbr = Rect { x0: 0, y0: 0, x1: fb_w, y1: fb_h };
        if !self.state.get().caps.get(GL_SCISSOR_TEST) {
            return fbr;
        }
        let [x, y, w, h] = self.state.get().scissor;
        Rect { x0: x, y0: y, x1: x.saturating_add(w), y1: y.saturating_add(h) }.intersect(fbr)
    }

    /// The viewport rectangle within the framebuffer: primitives never touch pixels outside.
    fn viewport_rect(&self, fb_w: i32, fb_h: i32) -> Rect {
        let [x, y, w, h] = self.state.get().view.rect;
        Rect { x0: x, y0: y, x1: x.saturating_add(w), y1: y.saturating_add(h) }.intersect(Rect {
            x0: 0,
            y0: 0,
            x1: fb_w,
            y1: fb_h,
        })
    }

    /// Texture coordinate generation of unit `u`, if any coordinate has it enabled.
    pub fn texgen_params(&self, u: usize) -> Option<crate::vertex::texgen::TexGenParams> {
        let unit = &self.state.get().texture.units[u];
        let (enabled, any) = unit.texgen_enabled();
        if !any {
            return None;
        }
        let mv = *self.modelview.top();
        let m3 = glam::Mat3::from_mat4(mv);
        let det = m3.determinant();
        let normal_matrix = if det.is_finite() && det != 0.0 { m3.inverse().transpose() } else { m3 };
        Some(crate::vertex::texgen::TexGenParams { enabled, coords: unit.texgen, modelview: mv, normal_matrix })
    }

    /// The vertex attributes besides position and color that the current state consumes
    /// (what glVertex records, and the vertex arrays a draw fetches).
    pub fn used_attributes(&self) -> UsedAttributes {
        let st = self.state.get();
        let units = 0..crate::base::limits::MAX_UNITS;
        let mut texcoord: [bool; crate::base::limits::MAX_UNITS] =
            std::array::from_fn(|u| st.texture.units[u].enabled_target().is_some());
        // Feedback with texture coordinates reports unit 0's, enabled or not (5.3).
        if self.render.mode == GL_FEEDBACK
            && matches!(self.render.feedback_type, GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE)
        {
            texcoord[0] = true;
        }
        UsedAttributes {
            fog_coord: st.caps.get(GL_FOG) && st.fog.coord_src == GL_FOG_COORDINATE,
            normal: st.caps.get(GL_LIGHTING)
                || units.clone().any(|u| self.texgen_params(u).is_some_and(|g| g.needs_normal())),
            edge_flag: st.polygon.mode != [GL_FILL, GL_FILL],
            texcoord,
            secondary: !st.caps.get(GL_LIGHTING) && st.caps.get(GL_COLOR_SUM),
        }
    }

    /// glBegin's choice of what glVertex records: state cannot change inside glBegin/glEnd,
    /// so which attributes the draw needs is known now.
    pub fn begin_capture(&mut self) {
        let u = self.used_attributes();
        self.capture_fog_coord = u.fog_coord;
        self.capture_normal = u.normal;
        self.capture_edge_flag = u.edge_flag;
        self.capture_texcoord = u.texcoord;
        self.capture_secondary = u.secondary;
        let others = self.capture_fog_coord
            || self.capture_edge_flag
            || self.capture_secondary
            || self.capture_texcoord.iter().any(|&t| t);
        self.capture_extra = others || self.capture_normal;
        self.capture_normal_only = self.capture_normal && !others;
    }

    /// glVertex between glBegin and glEnd: record the position with the current attributes
    /// the draw needs. Independent primitives are sent on every `EMIT_CHUNK` vertices (divisible by
    /// 1, 2, 3 and 4, so no primitive is split), which keeps the batch in cache.
    ///
    /// The glVertex entry points take [`Context::push_vertex_fast`] first and this for the
    /// other cases, passing the floats as arguments: passed through memory, the four floats
    /// were stored one by one and loaded as one 16-byte value, which stalls on store
    /// forwarding (measured: most of the per-call time of glVertex3f).
    #[inline(always)]
    pub fn emit_vertex(&mut self, pos: [f32; 4]) {
        let Some(mode) = self.begin_mode else { return };
        self.capture_vertex(pos);
        if self.batch.len() >= EMIT_CHUNK && matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS) {
            self.end_primitive(mode);
        }
    }

    /// [`Context::emit_vertex`] for its commonest cases, or false (and nothing done) for
    /// any other: inside glBegin/glEnd, position and color (and the normal, if lit) the
    /// only attributes captured, room in their arrays, and no chunk to send on after this
    /// vertex.
    #[inline(always)]
    pub fn push_vertex_fast(&mut self, pos: [f32; 4]) -> bool {
        let b = &mut self.batch;
        let n = b.pos.len();
        let (nc, nn) = (b.color.len(), b.normal.len());
        let normal = self.capture_normal_only;
        if self.begin_mode.is_none()
            || self.capture_extra && !normal
            || n + 1 >= EMIT_CHUNK
            || n >= b.pos.capacity()
            || nc >= b.color.capacity()
            || normal && nn >= b.normal.capacity()
        {
            return false;
        }
        // Written in place at the lengths read above: with `Vec::push` the compiler could not
        // always tell that the stored vertex leaves the vectors' lengths alone, so it checked
        // the normal's capacity again and kept a grow call (two saved registers) in every
        // glVertex; whether it did changed with unrelated edits to `Context`.
        // SAFETY: each vector has room for one more element (checked above), and each length
        // is set only after its element is written.
        unsafe {
            b.pos.as_mut_ptr().add(n).write(pos);
            b.pos.set_len(n + 1);
            b.color.as_mut_ptr().add(nc).write(self.state.get().current.color);
            b.color.set_len(nc + 1);
            if normal {
                b.normal.as_mut_ptr().add(nn).write(self.state.get().current.normal);
                b.normal.set_len(nn + 1);
            }
        }
        true
    }

    /// Append a vertex with the current attributes the draw needs to the batch.
    #[inline(always)]
    pub fn capture_vertex(&mut self, pos: [f32; 4]) {
        if self.batch.pos.len() == self.batch.pos.capacity() && !self.grow_batch() {
            return;
        }
        push_hot(&mut self.batch.pos, pos);
        push_hot(&mut self.batch.color, self.state.get().current.color);
        if !self.capture_extra {
            return;
        }
        if self.capture_fog_coord {
            self.batch.fog_coord.push(self.state.get().current.fog_coord);
        }
        if self.capture_normal {
            self.batch.normal.push(self.state.get().current.normal);
        }
        if self.capture_edge_flag {
            self.batch.edge.push(self.state.get().current.edge_flag);
        }
        for (u, &on) in self.capture_texcoord.iter().enumerate() {
            if on {
                self.batch.texcoord[u].push(self.state.get().current.texcoord[u]);
            }
        }
        if self.capture_secondary {
            self.batch.secondary.push(self.state.get().current.secondary_color);
        }
    }

    /// Room for as many vertices again in every array the batch captures, or false with the
    /// batch marked lost: an allocation failure (a glBegin of tens of millions of strip,
    /// fan or polygon vertices under an address-space limit) drops the primitive and raises
    /// GL_OUT_OF_MEMORY at glEnd instead of aborting the process.
    #[cold]
    #[inline(never)]
    fn grow_batch(&mut self) -> bool {
        if self.batch_lost {
            return false;
        }
        let n = self.batch.pos.len().max(64);
        let b = &mut self.batch;
        let mut ok = b.pos.try_reserve(n).is_ok() && b.color.try_reserve(n).is_ok();
        ok &= !self.capture_fog_coord || b.fog_coord.try_reserve(n).is_ok();
        ok &= !self.capture_normal || b.normal.try_reserve(n).is_ok();
        ok &= !self.capture_edge_flag || b.edge.try_reserve(n).is_ok();
        for (u, &on) in self.capture_texcoord.iter().enumerate() {
            ok &= !on || b.texcoord[u].try_reserve(n).is_ok();
        }
        ok &= !self.capture_secondary || b.secondary.try_reserve(n).is_ok();
        self.batch_lost = !ok;
        ok
    }

    /// With GL_COLOR_MATERIAL on, the material follows the current color (2.14.3), except
    /// the parameters kept from glMaterial (`lighting::MaterialTrack`), which wait for the
    /// next synchronizing command; between glBegin and glEnd (called there only while some
    /// are kept) it notes that the draw's vertices have colors of their own. Out of line:
    /// glColor's common path (no color material) then saves no registers.
    #[cold]
    #[inline(never)]
    pub fn track_color_material(&mut self) {
        if !self.state.get().caps.get(GL_COLOR_MATERIAL) {
            return;
        }
        if self.begin_mode.is_some() {
            self.material_track.varying = true;
            return;
        }
        let keep = self.material_track.kept;
        self.copy_color_to_material(keep);
    }

    /// The current color into the tracked material parameters but those of `keep`.
    fn copy_color_to_material(&mut self, keep: [u8; 2]) {
        let c = self.state.get().current.color;
        let l = &self.state.get().lighting;
        let mut m = l.material;
        for (f, mf) in m.iter_mut().enumerate() {
            l.color_material_except(mf, f, c, keep[f]);
        }
        *self.material_mut() = m;
    }

    /// glEnable(GL_COLOR_MATERIAL) turning it on: the current color goes into the tracked
    /// parameters except those glMaterial set since the last synchronizing command, which
    /// Mesa applies after this copy (`lighting::MaterialTrack`).
    pub fn color_material_enabled(&mut self) {
        let t = &mut self.material_track;
        let l = &self.state.get().lighting;
        t.kept = [0, 1].map(|f| t.pending[f] & l.tracked(f));
        t.kept_color = self.state.get().current.color;
        let keep = t.kept;
        self.copy_color_to_material(keep);
    }

    /// A state command: Mesa sends on the vertices it still holds, which synchronizes
    /// glMaterial (`lighting::MaterialTrack::drawn`).
    #[inline]
    pub fn state_command(&mut self) {
        if self.material_track.drawn {
            self.material_track.drawn = false;
            self.sync_material();
        }
    }

    /// A synchronizing command of Mesa's (`lighting::MaterialTrack`): glMaterial values given
    /// before it are no longer pending, and kept parameters follow the current color from
    /// here if it has changed since they were kept.
    #[inline]
    pub fn sync_material(&mut self) {
        let t = &self.material_track;
        if t.pending != [0, 0] || t.kept != [0, 0] {
            self.sync_material_cold();
        }
    }

    #[cold]
    #[inline(never)]
    fn sync_material_cold(&mut self) {
        let t = &mut self.material_track;
        t.pending = [0, 0];
        if t.kept == [0, 0] {
            return;
        }
        if !self.state.get().caps.get(GL_COLOR_MATERIAL) {
            t.kept = [0, 0];
        } else if self.state.get().current.color != t.kept_color {
            t.kept = [0, 0];
            self.copy_color_to_material([0, 0]);
        }
    }

    /// The lighting state and color-material flag a draw lights with: while tracked
    /// parameters are kept and the draw's vertices have no colors of their own (`varying`
    /// false, so each has the current color), the kept parameters come from the material and
    /// the others from the current color, without per-vertex color material.
    pub fn draw_lighting(
        &self,
        varying: bool,
    ) -> (std::borrow::Cow<'_, crate::vertex::lighting::state::LightingState>, bool) {
        let cm = self.state.get().caps.get(GL_COLOR_MATERIAL);
        let t = &self.material_track;
        if !cm || t.kept == [0, 0] || varying {
            return (std::borrow::Cow::Borrowed(&self.state.get().lighting), cm);
        }
        let mut l = self.state.get().lighting.clone();
        let mut m = l.material;
        for (f, mf) in m.iter_mut().enumerate() {
            l.color_material_except(mf, f, self.state.get().current.color, t.kept[f]);
        }
        l.material = m;
        (std::borrow::Cow::Owned(l), false)
    }

    /// How this draw splits quads as Mesa would (`vertex::assemble::Split`): display lists
    /// (replayed while `lists.depth` > 0) and glDrawElements as indexed draws, glEvalMesh2's
    /// strips as triangle strips.
    pub fn quad_split(&self) -> crate::vertex::assemble::Split {
        crate::vertex::assemble::Split {
            quads_13: self.lists.depth > 0 || self.drawing_elements,
            mesh: self.drawing_mesh,
        }
    }

    /// glEnd: run the batch through the vertex stage into the bins.
    pub fn end_primitive(&mut self, mode: GLenum) {
        self.draw_batch(mode, None)
    }

    /// Run the batch through the vertex stage, assembled over `elements` when given.
    pub fn draw_batch(&mut self, mode: GLenum, elements: Option<Vec<u32>>) {
        self.draw_vertices(mode, elements, None)
    }

    /// What glVertex records now besides position and color.
    pub fn captures(&self) -> list::Captures {
        list::Captures {
            fog_coord: self.capture_fog_coord,
            normal: self.capture_normal,
            edge: self.capture_edge_flag,
            texcoord: self.capture_texcoord,
            secondary: self.capture_secondary,
        }
    }

    /// Draw vertices `r` of a display-list block that covers this draw's captures in place
    /// of the batch, as if the batch held them (GL_RENDER mode only); a deferred draw keeps
    /// the block alive and reads it where it is, without copying it into a batch.
    pub fn draw_block(&mut self, mode: GLenum, b: std::sync::Arc<list::Block>, part: BlockPart) {
        debug_assert!(self.render.mode == GL_RENDER && self.batch.is_empty());
        self.draw_vertices(mode, None, Some((b, part)))
    }

    fn draw_vertices(
        &mut self,
        mode: GLenum,
        elements: Option<Vec<u32>>,
        block: Option<(std::sync::Arc<list::Block>, BlockPart)>,
    ) {
        if self.batch_lost {
            self.batch_lost = false;
            self.batch.clear();
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        if self.render.mode != GL_RENDER {
            return self.feedback_batch(mode, elements.as_deref());
        }
        let material_runs = std::mem::take(&mut self.material_runs);
        let Some((fbw, fbh)) = self.renderer.as_ref().map(|r| (r.fb().width, r.fb().height)) else {
            self.batch.clear();
            return self.no_framebuffer(false);
        };
        // Phong shading's lights and materials are in the snapshot, but the materials are
        // not in its groups (they change between vertices): a snapshot made with others is
        // replaced. Shade model, lighting and hints are in the groups, so outside Phong
        // shading this is one comparison of None with None. (A current snapshot missing from
        // the frame, which carries it over, is replaced too when it matters.) glMaterial
        // between glBegin and glEnd gives vertices materials of their own, which per-vertex
        // lighting applies and a per-fragment material cannot: such a draw is lit per vertex
        // (Gouraud), as GL_SMOOTH.
        let phong = self.phong_state().filter(|_| material_runs.is_empty());
        let stale = self.renderer.as_ref().is_some_and(|r| {
            r.has_current_state()
                && r.current_state().map_or(phong.is_some(), |s| s.phong.as_deref() != phong.as_deref())
        });
        if stale {
            self.invalidate();
        }
        // The fragment parameters only when the snapshot must be made (every glEnd of many
        // small blocks had built and copied them); what the vertex stage needs of them
        // (the sampled units, the color sum) comes straight from the state.
        let fp = self
            .renderer
            .as_ref()
            .is_some_and(|r| !r.has_current_state())
            .then(|| FragmentParams { phong: phong.clone(), ..self.fragment_params() });
        let textures = match &fp {
            Some(fp) => fp.texture.clone(),
            None => self.texture_units(),
        };
        let [vx, vy, vw, vh] = self.state.get().view.rect;
        let [n, f] = self.state.get().view.depth_range;
        let view_rect = self.viewport_rect(fbw, fbh);
        let clip_rect = view_rect.intersect(self.scissor_rect(fbw, fbh));
        let fog = self.state.get().caps.get(GL_FOG).then(|| {
            let coord = self.state.get().fog.coord_src == GL_FOG_COORDINATE;
            match (self.state.get().hints[4] == GL_FASTEST, coord) {
                (false, false) => FogVarying::Distance,
                (false, true) => FogVarying::Coord,
                (true, false) => FogVarying::VertexFactor(self.fog_params()),
                (true, true) => FogVarying::VertexFactorCoord(self.fog_params()),
            }
        });
        let mut tex_units = [None; crate::base::limits::MAX_UNITS];
        for (k, t) in textures.iter().enumerate() {
            tex_units[k] = Some((t.unit, *self.texture[t.unit].top(), self.texgen_params(t.unit)));
        }
        let secondary = self.color_sum() && !self.state.get().caps.get(GL_LIGHTING);
        let mark_back = self.stencil_back_state().is_some() || phong.as_ref().is_some_and(|p| p.two_side);
        let r = self.renderer.as_mut().expect("checked above");
        let state = r.state_index(|fb| DrawState::new(fp.as_ref().expect("made when there is no snapshot"), fb));
        let params = VertexParams {
            mvp: *self.projection.top() * *self.modelview.top(),
            sx: vw as f32 / 2.0,
            ox: vx as f32 + vw as f32 / 2.0,
            sy: vh as f32 / 2.0,
            oy: vy as f32 + vh as f32 / 2.0,
            sz: ((f - n) / 2.0) as f32,
            oz: ((n + f) / 2.0) as f32,
            view_rect,
            clip_rect,
            fog,
            modelview: *self.modelview.top(),
            cull: if self.state.get().caps.get(GL_CULL_FACE) {
                Some(self.state.get().polygon.cull_face_mode)
            } else {
                None
            },
            polygon_mode: self.state.get().polygon.mode,
            offset: Some((self.state.get().polygon.offset_factor, self.state.get().polygon.offset_units)),
            offset_enable: [
                self.state.get().caps.get(GL_POLYGON_OFFSET_FILL),
                self.state.get().caps.get(GL_POLYGON_OFFSET_LINE),
                self.state.get().caps.get(GL_POLYGON_OFFSET_POINT),
            ],
            // 3.4.2 / 3.3: non-antialiased widths round to the nearest integer, 0 acts as 1.
            line_width: (self.state.get().line.width.round() as i32).clamp(1, MAX_LINE_WIDTH),
            line_stipple: self.state.get().caps.get(GL_LINE_STIPPLE).then_some((
                self.state.get().line.stipple_factor.clamp(1, 256) as u32,
                self.state.get().line.stipple_pattern,
            )),
            point_size: (self.state.get().point.size.round() as i32).clamp(1, MAX_POINT_SIZE),
            smooth_point_size: self
                .state
                .get()
                .caps
                .get(GL_POINT_SMOOTH)
                .then_some(self.state.get().point.size.min(MAX_POINT_SIZE as f32)),
            point_params: {
                let st = self.state.get();
                let default = st.point.attenuation == [1.0, 0.0, 0.0]
                    && st.point.size_min <= st.point.size.min(1.0)
                    && st.point.size_max >= st.point.size;
                (!default).then_some((st.point.size, st.point.size_min, st.point.size_max, st.point.attenuation))
            },
            sprite: self.state.get().caps.get(GL_POINT_SPRITE_ARB).then(|| {
                // Bit k for the k-th sampled unit whose GL_COORD_REPLACE is set.
                let replace = textures
                    .iter()
                    .enumerate()
                    .filter(|(_, t)| self.state.get().point.coord_replace >> t.unit & 1 != 0)
                    .fold(0u8, |m, (k, _)| m | 1 << k);
                let r_mode = match self.state.get().point.sprite_r_mode {
                    GL_S => SpriteR::S,
                    GL_R => SpriteR::R,
                    _ => SpriteR::Zero,
                };
                (self.state.get().point.size, SpriteCoords { replace, r_mode })
            }),
            smooth_line_width: self
                .state
                .get()
                .caps
                .get(GL_LINE_SMOOTH)
                .then_some(self.state.get().line.width.min(MAX_LINE_WIDTH as f32)),
            // 3.3.3, 3.4.4, 3.5.6: with multisample rasterization antialiasing is off.
            smooth_polygon: self.state.get().caps.get(GL_POLYGON_SMOOTH) && !self.multisample_raster(),
            ms: self.multisample_raster().then(|| crate::vertex::multisample::MsRaster {
                line_width: self.state.get().line.width.min(MAX_LINE_WIDTH as f32),
                point_size: self.state.get().point.size.min(MAX_POINT_SIZE as f32),
            }),
            tex_units,
            secondary,
            user_planes: std::array::from_fn(|k| {
                self.state.get().caps.get(GL_CLIP_PLANE0 + k as GLenum).then(|| {
                    let q = self.state.get().transform.clip_planes[k];
                    glam::Vec4::new(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32)
                })
            }),
            front_ccw: self.state.get().polygon.front_face == GL_CCW,
            flat: self.state.get().shade_model == GL_FLAT,
            split: self.quad_split(),
            state,
            mark_back,
        };
        let caps = self.state.get().caps;
        let light = caps.get(GL_LIGHTING).then(|| {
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
            l.phong = phong.as_ref().map(|p| p.position);
            l
        });
        let caps = self.captures();
        let r = self.renderer.as_mut().expect("checked above");
        let count = block.as_ref().map_or(self.batch.len(), |(b, part)| part.len(b));
        self.material_track.drawn |= count > 0;
        if let Some((b, part)) = block {
            let draw = move |rec: &mut crate::raster::bins::Recorder| {
                let (v, idx) = match (&part, &b.dedup) {
                    (BlockPart::Chunk(k), Some(d)) => {
                        let (v, idx) = d.chunk(*k, caps);
                        (v, Some(idx))
                    }
                    (BlockPart::Range(range), _) => (b.verts(range.clone(), caps), None),
                    (BlockPart::Chunk(_), None) => unreachable!("chunks are drawn from deduplicated blocks"),
                };
                vertex::with_scratch(|s| vertex::draw(mode, &v, idx, &params, light.as_ref(), s, rec));
            };
            if !r.defers(count) {
                draw(r.record());
                r.end_primitive();
                return;
            }
            return r.defer(state, count, Box::new(draw));
        }
        if !r.defers(elements.as_ref().map_or(count, |e| e.len())) {
            let (batch, rec) = (&self.batch, r.record());
            vertex::with_scratch(|s| {
                vertex::draw(mode, &batch.verts(), elements.as_deref(), &params, light.as_ref(), s, rec)
            });
            r.end_primitive();
            self.batch.clear();
            return;
        }
        // Deferred: the batch goes with the job and comes back cleared through `spare_batches`.
        let spare = self.spare_batches.clone();
        let fresh = spare.lock().unwrap_or_else(|e| e.into_inner()).pop().unwrap_or_default();
        let batch = std::mem::replace(&mut self.batch, fresh);
        let vertices = elements.as_ref().map_or(batch.len(), |e| e.len().max(batch.len()));
        r.defer(
            state,
            vertices,
            Box::new(move |rec| {
                let mut batch = batch;
                vertex::with_scratch(|s| {
                    vertex::draw(mode, &batch.verts(), elements.as_deref(), &params, light.as_ref(), s, rec)
                });
                batch.clear();
                spare.lock().unwrap_or_else(|e| e.into_inner()).push(batch);
            }),
        );
    }
}

/// `Vec::push` for the glVertex path with the growing out of line, where the value is an
/// argument: on the common path no call is made that the value must survive.
#[inline(always)]
fn push_hot<T>(v: &mut Vec<T>, x: T) {
    if v.len() < v.capacity() {
        v.push(x)
    } else {
        push_grow(v, x)
    }
}

#[cold]
#[inline(never)]
fn push_grow<T>(v: &mut Vec<T>, x: T) {
    v.push(x)
}

#[cfg(test)]
mod tests {
    use crate::capi::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};
    use crate::fragment::DrawState;
    use crate::gl::*;

    /// Issue 19 finding 5: a panic in a deferred draw (run by a raster thread when there are
    /// several) is not dropped silently: the next glGetError says GL_OUT_OF_MEMORY, once.
    #[test]
    fn a_panicking_deferred_draw_raises_out_of_memory() {
        let mut buf = vec![0u8; 64 * 64 * 4];
        // SAFETY: a live buffer of 64 x 64 RGBA pixels, current only in this test's thread
        // and released before it is freed.
        unsafe {
            let ctx = OSMesaCreateContextExt(GL_RGBA, 0, 0, 0, std::ptr::null_mut());
            assert!(!ctx.is_null());
            assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 64, 64), 1);
            crate::capi::with_ctx(|c| {
                let fp = c.fragment_params();
                let r = c.renderer.as_mut().expect("current with a buffer");
                let s = r.state_index(|fb| DrawState::new(&fp, fb));
                r.defer(s, 1000, Box::new(|_| panic!("a deliberate panic in a deferred draw (test)")));
                r.flush();
            });
            assert_eq!(crate::capi::with_ctx(|c| c.take_error()), GL_OUT_OF_MEMORY);
            assert_eq!(crate::capi::with_ctx(|c| c.take_error()), GL_NO_ERROR);
            OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            OSMesaDestroyContext(ctx);
        }
    }
}

/// One face's stencil state (the front face's is `State`'s `stencil_*` fields).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilFace {
    pub func: GLenum,
    /// As given: clamped to the stencil range when drawn and queried.
    pub reference: i32,
    pub value_mask: u32,
    pub write_mask: u32,
    pub fail: GLenum,
    pub zfail: GLenum,
    pub zpass: GLenum,
}

impl StencilFace {
    /// Table 6.21's initial values.
    pub const INITIAL: StencilFace = StencilFace {
        func: GL_ALWAYS,
        reference: 0,
        value_mask: !0,
        write_mask: !0,
        fail: GL_KEEP,
        zfail: GL_KEEP,
        zpass: GL_KEEP,
    };

    /// The fragment stage's form: the reference clamped to [0, 255], masks to 8 bits.
    pub fn draw_state(&self) -> StencilState {
        StencilState {
            func: self.func,
            reference: self.reference.clamp(0, 255) as u8,
            value_mask: self.value_mask as u8,
            write_mask: self.write_mask as u8,
            sfail: self.fail,
            zfail: self.zfail,
            zpass: self.zpass,
        }
    }
}

impl State {
    pub fn stencil_front(&self) -> StencilFace {
        self.stencil.front
    }

    /// The face glGetIntegerv's GL_STENCIL_* queries report: the active face's
    /// (EXT_stencil_two_side), as Mesa.
    pub fn stencil_active(&self) -> StencilFace {
        if self.stencil.active_face == GL_BACK {
            self.stencil.back[1]
        } else {
            self.stencil_front()
        }
    }
}

impl Context {
    /// glStencilFunc/glStencilOp/glStencilMask: with the back face active
    /// (glActiveStencilFaceEXT) only EXT_stencil_two_side's back face changes; otherwise the
    /// front face and ATI_separate_stencil's back face both do, as in Mesa.
    pub fn update_stencil(&mut self, f: impl Fn(&mut StencilFace)) {
        if self.state.get().stencil.active_face == GL_BACK {
            f(&mut self.stencil_mut().back[1]);
        } else {
            self.update_stencil_faces(true, true, f);
        }
    }

    /// Change the front face and/or ATI_separate_stencil's back face.
    pub fn update_stencil_faces(&mut self, front: bool, back: bool, f: impl Fn(&mut StencilFace)) {
        if front {
            let mut s = self.state.get().stencil_front();
            f(&mut s);
            self.stencil_mut().front = s;
        }
        if back {
            f(&mut self.stencil_mut().back[0]);
        }
    }
}

/// One accessor per attribute group: `&mut` to the group, after marking it changed.
macro_rules! group_accessors {
    ($($(#[$m:meta])* $name:ident => $field:ident: $t:ty, $bit:ident;)*) => {
        impl Context {
            $(
                $(#[$m])*
                #[inline]
                pub fn $name(&mut self) -> &mut $t {
                    self.changed(groups::$bit);
                    &mut self.state.raw_mut().$field
                }
            )*
        }
    };
}

group_accessors! {
    /// GL_ENABLE_BIT.
    caps_mut => caps: caps::Caps, ENABLE;
    /// GL_CURRENT_BIT.
    current_mut => current: CurrentAttrib, CURRENT;
    /// GL_POINT_BIT.
    point_mut => point: PointAttrib, POINT;
    /// GL_LINE_BIT.
    line_mut => line: LineAttrib, LINE;
    /// GL_POLYGON_BIT.
    polygon_mut => polygon: PolygonAttrib, POLYGON;
    /// GL_POLYGON_STIPPLE_BIT.
    polygon_stipple_mut => polygon_stipple: [u32; 32], POLYGON_STIPPLE;
    /// GL_LIGHTING_BIT.
    lighting_mut => lighting: crate::vertex::lighting::state::LightingState, LIGHTING;
    /// GL_LIGHTING_BIT.
    shade_model_mut => shade_model: GLenum, LIGHTING;
    /// GL_FOG_BIT.
    fog_mut => fog: FogAttrib, FOG;
    /// GL_DEPTH_BUFFER_BIT.
    depth_mut => depth: DepthAttrib, DEPTH;
    /// GL_STENCIL_BUFFER_BIT.
    stencil_mut => stencil: StencilAttrib, STENCIL;
    /// GL_COLOR_BUFFER_BIT.
    color_mut => color: ColorBufferAttrib, COLOR;
    /// GL_VIEWPORT_BIT.
    view_mut => view: ViewportAttrib, VIEWPORT;
    /// GL_TRANSFORM_BIT.
    transform_mut => transform: TransformAttrib, TRANSFORM;
    /// GL_PIXEL_MODE_BIT.
    pixel_mut => pixel: crate::pixel::transfer::PixelState, PIXEL_MODE;
    /// GL_PIXEL_MODE_BIT.
    read_buffer_mut => read_buffer: GLenum, PIXEL_MODE;
    /// GL_HINT_BIT.
    hints_mut => hints: [GLenum; 8], HINT;
    /// GL_SCISSOR_BIT.
    scissor_mut => scissor: [i32; 4], SCISSOR;
    /// GL_ACCUM_BUFFER_BIT.
    clear_accum_mut => clear_accum: [f32; 4], ACCUM;
    /// GL_LIST_BIT.
    list_base_mut => list_base: GLuint, LIST;
    /// GL_MULTISAMPLE_BIT.
    sample_coverage_mut => sample_coverage: (f32, bool), MULTISAMPLE;
    /// GL_EVAL_BIT.
    eval_grid_mut => eval_grid: eval::Grid, EVAL;
    /// GL_TEXTURE_BIT (and the texture objects).
    texture_mut => texture: texture::TextureState, TEXTURE;
    /// GL_CLIENT_PIXEL_STORE_BIT.
    pack_mut => pack: crate::pixel::PixelStore, CLIENT_PIXEL_STORE;
    /// GL_CLIENT_PIXEL_STORE_BIT.
    unpack_mut => unpack: crate::pixel::PixelStore, CLIENT_PIXEL_STORE;
    /// GL_CLIENT_VERTEX_ARRAY_BIT.
    arrays_mut => arrays: arrays::ArrayState, CLIENT_VERTEX_ARRAY;
}
