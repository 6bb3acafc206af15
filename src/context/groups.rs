//! The GL state, grouped as glPushAttrib groups it (6.1.14, tables 6.5-6.33): each server
//! attribute group is one struct, so glPopAttrib restores a group by copying it whole, and
//! the context's mutable accessors (`Context::color_mut` and its neighbours) are the one
//! place a group changes, which marks the per-draw snapshot stale.
//!
//! Groups of a single value stay plain fields (scissor, hints, list base, accumulation
//! clear value, polygon stipple, eval grid, sample coverage); lighting (`vertex::lighting`),
//! pixel transfer (`pixel::transfer`), texture and vertex-array state have their own
//! modules. GL_ENABLE_BIT's capabilities (`caps`) belong to the enable group and to
//! their own groups at once (`attrib::cap_group`).

use super::caps::Caps;
use super::{arrays, eval, raster_pos, texture, StencilFace, MAX_TEXTURE_COORDS};
use crate::base::limits::MAX_POINT_SIZE;
use crate::gl::*;
use crate::pixel::PixelStore;

/// A set of attribute groups that changed (`Context::changed`), one bit per group.
pub type Dirty = u32;
pub const ENABLE: Dirty = 1 << 0;
pub const CURRENT: Dirty = 1 << 1;
pub const POINT: Dirty = 1 << 2;
pub const LINE: Dirty = 1 << 3;
pub const POLYGON: Dirty = 1 << 4;
pub const POLYGON_STIPPLE: Dirty = 1 << 5;
pub const LIGHTING: Dirty = 1 << 6;
pub const FOG: Dirty = 1 << 7;
pub const DEPTH: Dirty = 1 << 8;
pub const STENCIL: Dirty = 1 << 9;
pub const COLOR: Dirty = 1 << 10;
pub const VIEWPORT: Dirty = 1 << 11;
pub const TRANSFORM: Dirty = 1 << 12;
pub const PIXEL_MODE: Dirty = 1 << 13;
pub const HINT: Dirty = 1 << 14;
pub const SCISSOR: Dirty = 1 << 15;
pub const ACCUM: Dirty = 1 << 16;
pub const LIST: Dirty = 1 << 17;
pub const MULTISAMPLE: Dirty = 1 << 18;
pub const EVAL: Dirty = 1 << 19;
pub const TEXTURE: Dirty = 1 << 20;
pub const CLIENT_PIXEL_STORE: Dirty = 1 << 21;
pub const CLIENT_VERTEX_ARRAY: Dirty = 1 << 22;
/// The material parameters of GL_LIGHTING_BIT (`Context::material_mut`).
pub const MATERIAL: Dirty = 1 << 23;

/// The groups the per-draw fragment snapshot (`Context::fragment_params`, then
/// `fragment::DrawState`) is made from: a change to one of them makes the next draw record
/// a new snapshot. The others (current values, point, line, polygon, viewport, transform,
/// ...) are read by the vertex and raster stages at every draw. Lighting is here for
/// GL_LIGHT_MODEL_COLOR_CONTROL (the color sum), multisample for glSampleCoverage (the
/// sample mask of draws into multisample framebuffers).
pub const SNAPSHOT: Dirty =
    ENABLE | LIGHTING | FOG | DEPTH | STENCIL | COLOR | HINT | POLYGON_STIPPLE | TEXTURE | MULTISAMPLE;

/// GL_CURRENT_BIT: the current vertex attributes and the raster position (table 6.5).
#[derive(Clone, Copy, Debug)]
pub struct CurrentAttrib {
    pub color: [f32; 4],
    /// glSecondaryColor (alpha unused, 1 as in Mesa).
    pub secondary_color: [f32; 4],
    pub normal: [f32; 3],
    pub texcoord: [[f32; 4]; MAX_TEXTURE_COORDS],
    pub fog_coord: f32,
    pub edge_flag: bool,
    /// Color-index state, kept but unused (RGBA contexts only).
    pub index: f32,
    /// The current raster position (2.13).
    pub raster: raster_pos::RasterPos,
}

/// GL_POINT_BIT (table 6.12), with GL 1.4's point parameters and the point sprite state.
#[derive(Clone, Copy, Debug)]
pub struct PointAttrib {
    pub size: f32,
    pub size_min: f32,
    pub size_max: f32,
    pub fade_threshold: f32,
    pub attenuation: [f32; 3],
    /// ARB_point_sprite's GL_COORD_REPLACE, one bit per texture unit (set through glTexEnv,
    /// but point state: GL_POINT_BIT saves it, GL_TEXTURE_BIT does not).
    pub coord_replace: u8,
    /// NV_point_sprite's GL_POINT_SPRITE_R_MODE_NV: GL_ZERO, GL_S or GL_R.
    pub sprite_r_mode: GLenum,
}

/// GL_LINE_BIT (table 6.13).
#[derive(Clone, Copy, Debug)]
pub struct LineAttrib {
    pub width: f32,
    pub stipple_factor: i32,
    pub stipple_pattern: u16,
}

/// GL_POLYGON_BIT (table 6.14).
#[derive(Clone, Copy, Debug)]
pub struct PolygonAttrib {
    pub cull_face_mode: GLenum,
    pub front_face: GLenum,
    /// glPolygonMode for front and back faces.
    pub mode: [GLenum; 2],
    pub offset_factor: f32,
    pub offset_units: f32,
}

/// GL_FOG_BIT (table 6.10), without the enable.
#[derive(Clone, Copy, Debug)]
pub struct FogAttrib {
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub index: f32,
    pub color: [f32; 4],
    pub coord_src: GLenum,
}

/// GL_DEPTH_BUFFER_BIT (table 6.21), without the enable.
#[derive(Clone, Copy, Debug)]
pub struct DepthAttrib {
    pub func: GLenum,
    pub mask: bool,
    pub clear: f64,
}

/// GL_STENCIL_BUFFER_BIT (table 6.21), without the enables.
#[derive(Clone, Copy, Debug)]
pub struct StencilAttrib {
    pub front: StencilFace,
    /// Back-face stencil state, as Mesa keeps it: `[0]` is ATI_separate_stencil's back face
    /// (what back-facing polygons use with GL_STENCIL_TEST_TWO_SIDE_EXT off; glStencilFunc,
    /// glStencilOp and glStencilMask with the front face active set it with the front
    /// face), `[1]` EXT_stencil_two_side's (used with the enable on; set by those calls
    /// while glActiveStencilFaceEXT(GL_BACK) is active, and only then).
    pub back: [StencilFace; 2],
    /// glActiveStencilFaceEXT: GL_FRONT or GL_BACK.
    pub active_face: GLenum,
    pub clear: i32,
}

/// GL_COLOR_BUFFER_BIT (tables 6.21-6.22), without the enables.
#[derive(Clone, Copy, Debug)]
pub struct ColorBufferAttrib {
    pub alpha_func: GLenum,
    pub alpha_ref: f32,
    /// Source/destination factors for RGB and alpha (glBlendFuncSeparate).
    pub blend_func: [GLenum; 4],
    /// Equations for RGB and alpha.
    pub blend_equation: [GLenum; 2],
    pub blend_color: [f32; 4],
    pub logic_op: GLenum,
    pub draw_buffer: GLenum,
    pub clear_color: [f32; 4],
    pub mask: [bool; 4],
    /// Color-index state, kept but unused (RGBA contexts only).
    pub clear_index: f32,
    pub index_mask: u32,
}

/// GL_VIEWPORT_BIT (table 6.8).
#[derive(Clone, Copy, Debug)]
pub struct ViewportAttrib {
    pub rect: [i32; 4],
    pub depth_range: [f64; 2],
}

/// GL_TRANSFORM_BIT (table 6.9), without the enables and the matrix stacks (which are not
/// attribute state).
#[derive(Clone, Copy, Debug)]
pub struct TransformAttrib {
    pub matrix_mode: GLenum,
    /// User clip planes in eye coordinates (transformed when specified).
    pub clip_planes: [[f64; 4]; 6],
}

/// The GL server and client state this version implements.
#[derive(Clone, Debug)]
pub struct State {
    /// GL_ENABLE_BIT.
    pub caps: Caps,
    pub current: CurrentAttrib,
    pub point: PointAttrib,
    pub line: LineAttrib,
    pub polygon: PolygonAttrib,
    /// GL_POLYGON_STIPPLE_BIT: 32 rows of 32 bits (bit x of row y).
    pub polygon_stipple: [u32; 32],
    /// GL_LIGHTING_BIT, with `shade_model`.
    pub lighting: crate::vertex::lighting::state::LightingState,
    pub shade_model: GLenum,
    pub fog: FogAttrib,
    pub depth: DepthAttrib,
    pub stencil: StencilAttrib,
    pub color: ColorBufferAttrib,
    pub view: ViewportAttrib,
    pub transform: TransformAttrib,
    /// GL_PIXEL_MODE_BIT: pixel zoom, transfer modes and maps, and `read_buffer`.
    pub pixel: crate::pixel::transfer::PixelState,
    pub read_buffer: GLenum,
    /// GL_HINT_BIT: glHint values, by target (see `attrib::hint_index`).
    pub hints: [GLenum; 8],
    /// GL_SCISSOR_BIT.
    pub scissor: [i32; 4],
    /// GL_ACCUM_BUFFER_BIT.
    pub clear_accum: [f32; 4],
    /// GL_LIST_BIT: glListBase.
    pub list_base: GLuint,
    /// GL_MULTISAMPLE_BIT: glSampleCoverage (value, invert). It affects only drawing into a
    /// multisample framebuffer object (3.2.1).
    pub sample_coverage: (f32, bool),
    /// GL_EVAL_BIT: glMapGrid1/glMapGrid2.
    pub eval_grid: eval::Grid,
    /// GL_TEXTURE_BIT: units, bindings and environments (and the texture objects, which
    /// are not attribute state).
    pub texture: texture::TextureState,
    /// GL_CLIENT_PIXEL_STORE_BIT.
    pub pack: PixelStore,
    pub unpack: PixelStore,
    /// GL_CLIENT_VERTEX_ARRAY_BIT.
    pub arrays: arrays::ArrayState,
}

impl Default for State {
    fn default() -> Self {
        State {
            caps: Caps::default(),
            current: CurrentAttrib {
                color: [1.0; 4],
                secondary_color: [0.0, 0.0, 0.0, 1.0],
                normal: [0.0, 0.0, 1.0],
                texcoord: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_COORDS],
                fog_coord: 0.0,
                edge_flag: true,
                index: 1.0,
                raster: Default::default(),
            },
            point: PointAttrib {
                size: 1.0,
                size_min: 0.0,
                size_max: MAX_POINT_SIZE as f32,
                fade_threshold: 1.0,
                attenuation: [1.0, 0.0, 0.0],
                coord_replace: 0,
                sprite_r_mode: GL_ZERO,
            },
            line: LineAttrib { width: 1.0, stipple_factor: 1, stipple_pattern: 0xFFFF },
            polygon: PolygonAttrib {
                cull_face_mode: GL_BACK,
                front_face: GL_CCW,
                mode: [GL_FILL, GL_FILL],
                offset_factor: 0.0,
                offset_units: 0.0,
            },
            polygon_stipple: [!0; 32],
            lighting: Default::default(),
            shade_model: GL_SMOOTH,
            fog: FogAttrib {
                mode: GL_EXP,
                density: 1.0,
                start: 0.0,
                end: 1.0,
                index: 0.0,
                color: [0.0; 4],
                coord_src: GL_FRAGMENT_DEPTH,
            },
            depth: DepthAttrib { func: GL_LESS, mask: true, clear: 1.0 },
            stencil: StencilAttrib {
                front: StencilFace::INITIAL,
                back: [StencilFace::INITIAL; 2],
                active_face: GL_FRONT,
                clear: 0,
            },
            color: ColorBufferAttrib {
                alpha_func: GL_ALWAYS,
                alpha_ref: 0.0,
                blend_func: [GL_ONE, GL_ZERO, GL_ONE, GL_ZERO],
                blend_equation: [GL_FUNC_ADD, GL_FUNC_ADD],
                blend_color: [0.0; 4],
                logic_op: GL_COPY,
                draw_buffer: GL_FRONT,
                clear_color: [0.0; 4],
                mask: [true; 4],
                clear_index: 0.0,
                index_mask: !0,
            },
            view: ViewportAttrib { rect: [0; 4], depth_range: [0.0, 1.0] },
            transform: TransformAttrib { matrix_mode: GL_MODELVIEW, clip_planes: [[0.0; 4]; 6] },
            pixel: Default::default(),
            read_buffer: GL_FRONT,
            hints: [super::initial_hint(); 8],
            scissor: [0; 4],
            clear_accum: [0.0; 4],
            list_base: 0,
            sample_coverage: (1.0, false),
            eval_grid: eval::Grid::default(),
            texture: texture::TextureState::default(),
            pack: PixelStore::default(),
            unpack: PixelStore::default(),
            arrays: arrays::ArrayState::default(),
        }
    }
}

/// The context's `State` behind its accessors: reading through [`Tracked::get`], writing
/// only through the group accessors (`Context::color_mut` ...), which mark the group
/// changed. `raw_mut` is for those accessors and for glPopAttrib, which marks every group
/// it restores.
#[derive(Default)]
pub struct Tracked {
    state: State,
}

impl Tracked {
    #[inline]
    pub fn get(&self) -> &State {
        &self.state
    }

    #[inline]
    pub(super) fn raw_mut(&mut self) -> &mut State {
        &mut self.state
    }
}
