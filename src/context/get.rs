//! glGet* (6.1): each query yields a [`Value`]; the typed entry points convert it by the
//! rules of 6.1.2 (booleans are non-zero, integers from normalized values map [-1,1] to the
//! full integer range, other floats round to the nearest integer).

use super::caps::cap_bit;
use super::{Context, MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH, MAX_SIZE, MAX_TEXTURE_STACK_DEPTH};
use crate::gl::*;
use crate::raster::SUBPIXEL_BITS;

/// A queried value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Bool(Vec<bool>),
    Int(Vec<i64>),
    /// Floating-point state that converts to integers by rounding.
    Float(Vec<f64>),
    /// Normalized state (colors, normals, depth values) that converts to integers linearly.
    Norm(Vec<f64>),
}

impl Value {
    pub fn as_f64(&self) -> Vec<f64> {
        match self {
            Value::Bool(v) => v.iter().map(|&b| b as i32 as f64).collect(),
            Value::Int(v) => v.iter().map(|&i| i as f64).collect(),
            Value::Float(v) | Value::Norm(v) => v.clone(),
        }
    }
    pub fn as_i32(&self) -> Vec<i32> {
        match self {
            Value::Bool(v) => v.iter().map(|&b| b as i32).collect(),
            Value::Int(v) => v.iter().map(|&i| i.clamp(i32::MIN as i64, i32::MAX as i64) as i32).collect(),
            Value::Float(v) => v.iter().map(|&f| f.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32).collect(),
            Value::Norm(v) => v.iter().map(|&f| (f.clamp(-1.0, 1.0) * 2147483647.0) as i32).collect(),
        }
    }
    pub fn as_bool(&self) -> Vec<bool> {
        match self {
            Value::Bool(v) => v.clone(),
            Value::Int(v) => v.iter().map(|&i| i != 0).collect(),
            Value::Float(v) | Value::Norm(v) => v.iter().map(|&f| f != 0.0).collect(),
        }
    }
}

fn mat(m: &glam::Mat4, transpose: bool) -> Value {
    let m = if transpose { m.transpose() } else { *m };
    Value::Float(m.to_cols_array().iter().map(|&v| v as f64).collect())
}

impl Context {
    /// The state only an OpenGL ES 1.1 context has (OES_point_size_array, OES_read_format,
    /// OES_matrix_get).
    fn get_es(&self, pname: GLenum) -> Option<Value> {
        let st = self.state.get();
        let one = |v: i64| Some(Value::Int(vec![v]));
        // OES_matrix_get: the float matrix's bit patterns as integers.
        let bits =
            |m: &glam::Mat4| Some(Value::Int(m.to_cols_array().iter().map(|v| v.to_bits() as i32 as i64).collect()));
        match pname {
            GL_POINT_SIZE_ARRAY_OES => Some(Value::Bool(vec![st.arrays.point_size.enabled])),
            GL_POINT_SIZE_ARRAY_TYPE_OES => one(st.arrays.point_size.ty as i64),
            GL_POINT_SIZE_ARRAY_STRIDE_OES => one(st.arrays.point_size.stride as i64),
            GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES => one(st.arrays.point_size.buffer as i64),
            // The format and type glReadPixels reads fastest besides GL_RGBA/GL_UNSIGNED_BYTE,
            // which is that pair again for every softgl buffer (as Mesa's RGBA8 visuals).
            GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES => one(GL_RGBA as i64),
            GL_IMPLEMENTATION_COLOR_READ_TYPE_OES => one(GL_UNSIGNED_BYTE as i64),
            // The formats glCompressedTexImage2D takes in ES: OES_compressed_paletted_texture's.
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => one(10),
            GL_COMPRESSED_TEXTURE_FORMATS => {
                Some(Value::Int((GL_PALETTE4_RGB8_OES..=GL_PALETTE8_RGB5_A1_OES).map(|f| f as i64).collect()))
            }
            GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES => bits(self.modelview.top()),
            GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES => bits(self.projection.top()),
            GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES => bits(self.texture[st.texture.active].top()),
            _ => None,
        }
    }

    /// The value of `pname`, or None for an enum that is not a state query.
    pub fn get(&self, pname: GLenum) -> Option<Value> {
        use Value::*;
        if self.api == super::Api::Es1 {
            if let Some(v) = self.get_es(pname) {
                return Some(v);
            }
        }
        let st = self.state.get();
        let fb = self.renderer.as_ref().map(|r| r.fb());
        // A framebuffer object's: its first color image's bits, its depth and stencil bits
        // (4.4.5; all 0 while incomplete).
        let fbo_bits = (self.fbo.draw != 0).then(|| self.fbo.draw_real.as_ref().map_or([0; 6], |r| r.bits));
        let bits = match fbo_bits {
            Some(b) => [b[0], b[1], b[2], b[3]],
            None => fb.map_or([0; 4], |f| f.kind.bits()),
        };
        let one = |v: i64| Some(Int(vec![v]));
        let tex_depth = self.texture[st.texture.active].depth() as i64;
        Some(match pname {
            GL_CURRENT_COLOR => Norm(st.current.color.iter().map(|&v| v as f64).collect()),
            GL_CURRENT_NORMAL => Norm(st.current.normal.iter().map(|&v| v as f64).collect()),
            GL_CURRENT_SECONDARY_COLOR => Norm(st.current.secondary_color.iter().map(|&v| v as f64).collect()),
            GL_CURRENT_TEXTURE_COORDS => {
                Float(st.current.texcoord[st.texture.active].iter().map(|&v| v as f64).collect())
            }
            GL_COLOR_CLEAR_VALUE => Norm(st.color.clear_color.iter().map(|&v| v as f64).collect()),
            GL_DEPTH_CLEAR_VALUE => Norm(vec![st.depth.clear]),
            GL_STENCIL_CLEAR_VALUE => return one(st.stencil.clear as i64),
            GL_VIEWPORT => Int(st.view.rect.iter().map(|&v| v as i64).collect()),
            GL_DEPTH_RANGE => Norm(st.view.depth_range.to_vec()),
            GL_DEPTH_FUNC => return one(st.depth.func as i64),
            GL_DEPTH_WRITEMASK => Bool(vec![st.depth.mask]),
            GL_COLOR_WRITEMASK => Bool(st.color.mask.to_vec()),
            // Reported within the 8 stencil bits, as Mesa does.
            GL_STENCIL_WRITEMASK => return one((st.stencil_active().write_mask & 0xFF) as i64),
            GL_CULL_FACE_MODE => return one(st.polygon.cull_face_mode as i64),
            GL_FRONT_FACE => return one(st.polygon.front_face as i64),
            GL_SHADE_MODEL => return one(st.shade_model as i64),
            GL_MATRIX_MODE => return one(st.transform.matrix_mode as i64),
            GL_MODELVIEW_MATRIX => mat(self.modelview.top(), false),
            GL_PROJECTION_MATRIX => mat(self.projection.top(), false),
            GL_TEXTURE_MATRIX => mat(self.texture[st.texture.active].top(), false),
            GL_TRANSPOSE_MODELVIEW_MATRIX => mat(self.modelview.top(), true),
            GL_TRANSPOSE_PROJECTION_MATRIX => mat(self.projection.top(), true),
            GL_TRANSPOSE_TEXTURE_MATRIX => mat(self.texture[st.texture.active].top(), true),
            GL_COLOR_MATRIX => mat(self.color_matrix.top(), false),
            GL_TRANSPOSE_COLOR_MATRIX => mat(self.color_matrix.top(), true),
            GL_COLOR_MATRIX_STACK_DEPTH => return one(self.color_matrix.depth() as i64),
            GL_MAX_COLOR_MATRIX_STACK_DEPTH => return one(crate::pixel::imaging::MAX_COLOR_MATRIX_STACK_DEPTH as i64),
            GL_MODELVIEW_STACK_DEPTH => return one(self.modelview.depth() as i64),
            GL_PROJECTION_STACK_DEPTH => return one(self.projection.depth() as i64),
            GL_TEXTURE_STACK_DEPTH => return one(tex_depth),
            GL_MAX_MODELVIEW_STACK_DEPTH => return one(MAX_MODELVIEW_STACK_DEPTH as i64),
            GL_MAX_PROJECTION_STACK_DEPTH => return one(MAX_PROJECTION_STACK_DEPTH as i64),
            GL_MAX_TEXTURE_STACK_DEPTH => return one(MAX_TEXTURE_STACK_DEPTH as i64),
            GL_MAX_VIEWPORT_DIMS => Int(vec![MAX_SIZE as i64, MAX_SIZE as i64]),
            GL_SUBPIXEL_BITS => return one(SUBPIXEL_BITS as i64),
            GL_RED_BITS => return one(bits[0] as i64),
            GL_GREEN_BITS => return one(bits[1] as i64),
            GL_BLUE_BITS => return one(bits[2] as i64),
            GL_ALPHA_BITS => return one(bits[3] as i64),
            GL_DEPTH_BITS => return one(fbo_bits.map_or(fb.map_or(0, |f| f.depth_bits() as i32), |b| b[4]) as i64),
            GL_STENCIL_BITS => {
                return one(
                    fbo_bits.map_or(if fb.is_some_and(|f| f.stencil.is_some()) { 8 } else { 0 }, |b| b[5]) as i64
                )
            }
            // The accumulation buffer stores f32 channels.
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                return one(if fb.is_some_and(|f| f.accum.is_some()) { 32 } else { 0 })
            }
            GL_INDEX_BITS | GL_AUX_BUFFERS => return one(0),
            GL_RGBA_MODE => Bool(vec![true]),
            GL_DOUBLEBUFFER => Bool(vec![fbo_bits.is_none() && fb.is_some_and(|f| f.back.is_some())]),
            GL_DRAW_FRAMEBUFFER_BINDING => return one(self.fbo.draw as i64),
            GL_READ_FRAMEBUFFER_BINDING => return one(self.fbo.read as i64),
            GL_RENDERBUFFER_BINDING => return one(self.fbo.renderbuffer as i64),
            GL_MAX_RENDERBUFFER_SIZE => return one(super::fbo::MAX_RENDERBUFFER_SIZE as i64),
            GL_MAX_COLOR_ATTACHMENTS => return one(super::fbo::MAX_COLOR_ATTACHMENTS as i64),
            GL_MAX_SAMPLES => return one(super::fbo::MAX_SAMPLES as i64),
            GL_CONTEXT_RELEASE_BEHAVIOR => {
                return one(if self.release_flush { GL_CONTEXT_RELEASE_BEHAVIOR_FLUSH } else { GL_NONE } as i64)
            }
            GL_INDEX_MODE | GL_STEREO => Bool(vec![false]),
            GL_DRAW_BUFFER => return one(st.color.draw_buffer as i64),
            GL_READ_BUFFER => return one(st.read_buffer as i64),
            GL_PACK_SWAP_BYTES => Bool(vec![st.pack.swap_bytes]),
            GL_PACK_LSB_FIRST => Bool(vec![st.pack.lsb_first]),
            GL_PACK_ROW_LENGTH => return one(st.pack.row_length as i64),
            GL_PACK_SKIP_ROWS => return one(st.pack.skip_rows as i64),
            GL_PACK_SKIP_PIXELS => return one(st.pack.skip_pixels as i64),
            GL_PACK_ALIGNMENT => return one(st.pack.alignment as i64),
            GL_PACK_IMAGE_HEIGHT => return one(st.pack.image_height as i64),
            GL_PACK_SKIP_IMAGES => return one(st.pack.skip_images as i64),
            GL_UNPACK_SWAP_BYTES => Bool(vec![st.unpack.swap_bytes]),
            GL_UNPACK_LSB_FIRST => Bool(vec![st.unpack.lsb_first]),
            GL_UNPACK_ROW_LENGTH => return one(st.unpack.row_length as i64),
            GL_UNPACK_SKIP_ROWS => return one(st.unpack.skip_rows as i64),
            GL_UNPACK_SKIP_PIXELS => return one(st.unpack.skip_pixels as i64),
            GL_UNPACK_ALIGNMENT => return one(st.unpack.alignment as i64),
            GL_UNPACK_IMAGE_HEIGHT => return one(st.unpack.image_height as i64),
            GL_UNPACK_SKIP_IMAGES => return one(st.unpack.skip_images as i64),
            GL_SCISSOR_BOX => Int(st.scissor.iter().map(|&v| v as i64).collect()),
            GL_ALPHA_TEST_FUNC => return one(st.color.alpha_func as i64),
            GL_ALPHA_TEST_REF => Norm(vec![st.color.alpha_ref as f64]),
            // 4.1.5: the reference value is clamped to [0, 2^s - 1] (s stencil bits) when
            // specified; kept as given so that a later stencil buffer could use it, clamped
            // here as the query reports it.
            GL_STENCIL_REF => {
                let max = if self.config.stencil_bits > 0 { 255 } else { 0 };
                return one(st.stencil_active().reference.clamp(0, max) as i64);
            }
            // Masks are reported within the 8 stencil bits, as Mesa does.
            GL_STENCIL_VALUE_MASK => return one((st.stencil_active().value_mask & 0xFF) as i64),
            GL_STENCIL_FUNC => return one(st.stencil_active().func as i64),
            GL_STENCIL_FAIL => return one(st.stencil_active().fail as i64),
            GL_STENCIL_PASS_DEPTH_FAIL => return one(st.stencil_active().zfail as i64),
            GL_STENCIL_PASS_DEPTH_PASS => return one(st.stencil_active().zpass as i64),
            GL_STENCIL_BACK_FUNC_ATI => return one(st.stencil.back[0].func as i64),
            GL_STENCIL_BACK_FAIL_ATI => return one(st.stencil.back[0].fail as i64),
            GL_STENCIL_BACK_PASS_DEPTH_FAIL_ATI => return one(st.stencil.back[0].zfail as i64),
            GL_STENCIL_BACK_PASS_DEPTH_PASS_ATI => return one(st.stencil.back[0].zpass as i64),
            GL_ACTIVE_STENCIL_FACE_EXT => return one(st.stencil.active_face as i64),
            GL_BLEND_SRC | GL_BLEND_SRC_RGB => return one(st.color.blend_func[0] as i64),
            GL_BLEND_DST | GL_BLEND_DST_RGB => return one(st.color.blend_func[1] as i64),
            GL_BLEND_SRC_ALPHA => return one(st.color.blend_func[2] as i64),
            GL_BLEND_DST_ALPHA => return one(st.color.blend_func[3] as i64),
            // GL_BLEND_EQUATION_RGB_EXT is GL_BLEND_EQUATION's value.
            GL_BLEND_EQUATION => return one(st.color.blend_equation[0] as i64),
            GL_BLEND_EQUATION_ALPHA_EXT => return one(st.color.blend_equation[1] as i64),
            GL_BLEND_COLOR => Norm(st.color.blend_color.iter().map(|&v| v as f64).collect()),
            GL_LOGIC_OP_MODE => return one(st.color.logic_op as i64),
            GL_FOG_MODE => return one(st.fog.mode as i64),
            GL_FOG_DENSITY => Float(vec![st.fog.density as f64]),
            GL_FOG_START => Float(vec![st.fog.start as f64]),
            GL_FOG_END => Float(vec![st.fog.end as f64]),
            GL_FOG_INDEX => Float(vec![st.fog.index as f64]),
            GL_FOG_COLOR => Norm(st.fog.color.iter().map(|&v| v as f64).collect()),
            GL_FOG_COORDINATE_SOURCE => return one(st.fog.coord_src as i64),
            GL_CURRENT_FOG_COORDINATE => Float(vec![st.current.fog_coord as f64]),
            GL_PERSPECTIVE_CORRECTION_HINT
            | GL_POINT_SMOOTH_HINT
            | GL_LINE_SMOOTH_HINT
            | GL_POLYGON_SMOOTH_HINT
            | GL_FOG_HINT
            | GL_TEXTURE_COMPRESSION_HINT
            | GL_GENERATE_MIPMAP_HINT
            | GL_PHONG_HINT_WIN => return one(st.hints[super::hint_index(pname).expect("hint target")] as i64),
            GL_MAX_LIGHTS => return one(crate::vertex::lighting::state::MAX_LIGHTS as i64),
            GL_LIGHT_MODEL_AMBIENT => Norm(st.lighting.model_ambient.iter().map(|&v| v as f64).collect()),
            GL_LIGHT_MODEL_LOCAL_VIEWER => Bool(vec![st.lighting.local_viewer]),
            GL_LIGHT_MODEL_TWO_SIDE => Bool(vec![st.lighting.two_side]),
            GL_LIGHT_MODEL_COLOR_CONTROL => return one(st.lighting.color_control as i64),
            GL_COLOR_MATERIAL_FACE => return one(st.lighting.color_material_face as i64),
            GL_COLOR_MATERIAL_PARAMETER => return one(st.lighting.color_material_mode as i64),
            GL_MAX_CLIP_PLANES => return one(6),
            GL_TEXTURE_BINDING_1D => return one(st.texture.unit().bound[0] as i64),
            GL_TEXTURE_BINDING_2D => return one(st.texture.unit().bound[1] as i64),
            GL_TEXTURE_BINDING_3D => return one(st.texture.unit().bound[2] as i64),
            GL_TEXTURE_BINDING_CUBE_MAP => return one(st.texture.unit().bound[3] as i64),
            GL_TEXTURE_BINDING_RECTANGLE_ARB => {
                return one(st.texture.unit().bound[super::texture::RECT] as i64);
            }
            GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB => {
                return one(crate::texture::object::MAX_RECTANGLE_TEXTURE_SIZE as i64);
            }
            GL_MAX_TEXTURE_SIZE => return one(crate::texture::object::MAX_TEXTURE_SIZE as i64),
            GL_MAX_3D_TEXTURE_SIZE => return one(crate::texture::object::MAX_3D_TEXTURE_SIZE as i64),
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => return one(crate::texture::object::MAX_CUBE_MAP_TEXTURE_SIZE as i64),
            GL_MAX_TEXTURE_LOD_BIAS => Float(vec![crate::texture::object::MAX_TEXTURE_LOD_BIAS as f64]),
            GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT => Float(vec![crate::texture::object::MAX_ANISOTROPY as f64]),
            GL_MAX_TEXTURE_UNITS => return one(crate::base::limits::MAX_UNITS as i64),
            // The S3TC formats Mesa lists: not RGBA_DXT1, whose transparent texels turn black
            // (Mesa and NVIDIA leave it out of the general-purpose list).
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => return one(crate::texture::s3tc::LISTED_FORMATS.len() as i64),
            GL_COMPRESSED_TEXTURE_FORMATS => {
                Int(crate::texture::s3tc::LISTED_FORMATS.iter().map(|&f| f as i64).collect())
            }
            GL_ACTIVE_TEXTURE => return one((GL_TEXTURE0 as usize + st.texture.active) as i64),
            GL_CLIENT_ACTIVE_TEXTURE => return one((GL_TEXTURE0 as usize + st.arrays.client_active) as i64),
            cap if super::texture::UNIT_CAPS.contains(&cap) => Bool(vec![st.texture.unit().enabled(cap)]),
            GL_CURRENT_INDEX => Float(vec![st.current.index as f64]),
            GL_INDEX_CLEAR_VALUE => Float(vec![st.color.clear_index as f64]),
            GL_INDEX_WRITEMASK => return one(st.color.index_mask as i32 as i64),
            GL_MAX_ATTRIB_STACK_DEPTH | GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => {
                return one(super::attrib::MAX_ATTRIB_STACK_DEPTH as i64)
            }
            GL_LIST_BASE => return one(st.list_base as i64),
            GL_LIST_INDEX => return one(self.lists.compiling.as_ref().map_or(0, |l| l.name) as i64),
            GL_LIST_MODE => return one(self.lists.compiling.as_ref().map_or(0, |l| l.mode) as i64),
            GL_MAX_LIST_NESTING => return one(super::list::MAX_LIST_NESTING as i64),
            GL_ATTRIB_STACK_DEPTH => return one(self.attrib_stack.len() as i64),
            GL_CLIENT_ATTRIB_STACK_DEPTH => return one(self.client_attrib_stack.len() as i64),
            GL_VERTEX_ARRAY
            | GL_NORMAL_ARRAY
            | GL_COLOR_ARRAY
            | GL_SECONDARY_COLOR_ARRAY
            | GL_INDEX_ARRAY
            | GL_TEXTURE_COORD_ARRAY
            | GL_EDGE_FLAG_ARRAY
            | GL_FOG_COORDINATE_ARRAY => {
                let mut a = st.arrays.clone();
                Bool(vec![a.by_cap(pname).is_some_and(|x| x.enabled)])
            }
            GL_VERTEX_ARRAY_SIZE => return one(st.arrays.vertex.size as i64),
            GL_VERTEX_ARRAY_TYPE => return one(st.arrays.vertex.ty as i64),
            GL_VERTEX_ARRAY_STRIDE => return one(st.arrays.vertex.stride as i64),
            GL_NORMAL_ARRAY_TYPE => return one(st.arrays.normal.ty as i64),
            GL_NORMAL_ARRAY_STRIDE => return one(st.arrays.normal.stride as i64),
            GL_COLOR_ARRAY_SIZE => return one(st.arrays.color.size as i64),
            GL_COLOR_ARRAY_TYPE => return one(st.arrays.color.ty as i64),
            GL_COLOR_ARRAY_STRIDE => return one(st.arrays.color.stride as i64),
            GL_SECONDARY_COLOR_ARRAY_SIZE => return one(st.arrays.secondary_color.size as i64),
            GL_SECONDARY_COLOR_ARRAY_TYPE => return one(st.arrays.secondary_color.ty as i64),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => return one(st.arrays.secondary_color.stride as i64),
            GL_INDEX_ARRAY_TYPE => return one(st.arrays.index.ty as i64),
            GL_INDEX_ARRAY_STRIDE => return one(st.arrays.index.stride as i64),
            GL_TEXTURE_COORD_ARRAY_SIZE => return one(st.arrays.texcoord().size as i64),
            GL_TEXTURE_COORD_ARRAY_TYPE => return one(st.arrays.texcoord().ty as i64),
            GL_TEXTURE_COORD_ARRAY_STRIDE => return one(st.arrays.texcoord().stride as i64),
            GL_EDGE_FLAG_ARRAY_STRIDE => return one(st.arrays.edge_flag.stride as i64),
            GL_FOG_COORDINATE_ARRAY_TYPE => return one(st.arrays.fog_coord.ty as i64),
            GL_FOG_COORDINATE_ARRAY_STRIDE => return one(st.arrays.fog_coord.stride as i64),
            GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => return one(1 << 20),
            GL_ARRAY_BUFFER_BINDING => return one(st.arrays.array_buffer as i64),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => return one(st.arrays.element_buffer as i64),
            GL_PIXEL_PACK_BUFFER_BINDING_ARB => return one(st.pack.buffer as i64),
            GL_COPY_READ_BUFFER_BINDING => return one(self.buffers.copy_read as i64),
            GL_COPY_WRITE_BUFFER_BINDING => return one(self.buffers.copy_write as i64),
            GL_PIXEL_UNPACK_BUFFER_BINDING_ARB => return one(st.unpack.buffer as i64),
            GL_VERTEX_ARRAY_BUFFER_BINDING => return one(st.arrays.vertex.buffer as i64),
            GL_NORMAL_ARRAY_BUFFER_BINDING => return one(st.arrays.normal.buffer as i64),
            GL_COLOR_ARRAY_BUFFER_BINDING => return one(st.arrays.color.buffer as i64),
            GL_INDEX_ARRAY_BUFFER_BINDING => return one(st.arrays.index.buffer as i64),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => return one(st.arrays.texcoord().buffer as i64),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => return one(st.arrays.edge_flag.buffer as i64),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => return one(st.arrays.secondary_color.buffer as i64),
            GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING => return one(st.arrays.fog_coord.buffer as i64),
            // 3.2.1: the draw framebuffer's (windows have no sample buffers).
            GL_SAMPLE_BUFFERS => return one((self.draw_samples() > 0) as i64),
            GL_SAMPLES => return one(self.draw_samples() as i64),
            GL_SAMPLE_COVERAGE_VALUE => Float(vec![st.sample_coverage.0 as f64]),
            GL_SAMPLE_COVERAGE_INVERT => Bool(vec![st.sample_coverage.1]),
            GL_POINT_SIZE_MIN => Float(vec![st.point.size_min as f64]),
            GL_POINT_SIZE_MAX => Float(vec![st.point.size_max as f64]),
            GL_POINT_FADE_THRESHOLD_SIZE => Float(vec![st.point.fade_threshold as f64]),
            GL_POINT_DISTANCE_ATTENUATION => Float(st.point.attenuation.iter().map(|&v| v as f64).collect()),
            GL_POINT_SIZE => Float(vec![st.point.size as f64]),
            GL_POINT_SPRITE_R_MODE_NV => return one(st.point.sprite_r_mode as i64),
            GL_LINE_WIDTH => Float(vec![st.line.width as f64]),
            GL_LINE_STIPPLE_PATTERN => return one(st.line.stipple_pattern as i64),
            GL_LINE_STIPPLE_REPEAT => return one(st.line.stipple_factor as i64),
            GL_POLYGON_MODE => Int(st.polygon.mode.iter().map(|&m| m as i64).collect()),
            GL_POLYGON_OFFSET_FACTOR => Float(vec![st.polygon.offset_factor as f64]),
            GL_POLYGON_OFFSET_UNITS => Float(vec![st.polygon.offset_units as f64]),
            GL_EDGE_FLAG => Bool(vec![st.current.edge_flag]),
            GL_ALIASED_POINT_SIZE_RANGE | GL_POINT_SIZE_RANGE => {
                Float(vec![1.0, crate::base::limits::MAX_POINT_SIZE as f64])
            }
            GL_ALIASED_LINE_WIDTH_RANGE | GL_LINE_WIDTH_RANGE => {
                Float(vec![1.0, crate::base::limits::MAX_LINE_WIDTH as f64])
            }
            // Antialiased sizes are used as given (any value in the range is drawn as is);
            // 0.1 is Mesa's figure, which programs stepping through widths use.
            GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => Float(vec![0.1]),
            GL_RENDER_MODE => return one(self.render.mode as i64),
            GL_NAME_STACK_DEPTH => return one(self.render.names.len() as i64),
            GL_MAX_NAME_STACK_DEPTH => return one(super::select::MAX_NAME_STACK_DEPTH as i64),
            GL_SELECTION_BUFFER_SIZE => return one(self.render.select_size as i64),
            GL_FEEDBACK_BUFFER_SIZE => return one(self.render.feedback_size as i64),
            GL_FEEDBACK_BUFFER_TYPE => return one(self.render.feedback_type as i64),
            GL_MAX_EVAL_ORDER => return one(super::eval::MAX_EVAL_ORDER as i64),
            GL_MAP1_GRID_DOMAIN => Float(st.eval_grid.u1.to_vec()),
            GL_MAP1_GRID_SEGMENTS => return one(st.eval_grid.n1 as i64),
            GL_MAP2_GRID_DOMAIN => Float(st.eval_grid.u2.to_vec()),
            GL_MAP2_GRID_SEGMENTS => Int(st.eval_grid.n2.iter().map(|&n| n as i64).collect()),
            GL_ACCUM_CLEAR_VALUE => Norm(st.clear_accum.iter().map(|&v| v as f64).collect()),
            // EXT_vertex_array's element counts.
            GL_VERTEX_ARRAY_COUNT_EXT => return one(st.arrays.vertex.count as i64),
            GL_NORMAL_ARRAY_COUNT_EXT => return one(st.arrays.normal.count as i64),
            GL_COLOR_ARRAY_COUNT_EXT => return one(st.arrays.color.count as i64),
            GL_INDEX_ARRAY_COUNT_EXT => return one(st.arrays.index.count as i64),
            GL_TEXTURE_COORD_ARRAY_COUNT_EXT => return one(st.arrays.texcoord().count as i64),
            GL_EDGE_FLAG_ARRAY_COUNT_EXT => return one(st.arrays.edge_flag.count as i64),
            GL_ARRAY_ELEMENT_LOCK_FIRST_EXT => return one(st.arrays.lock_first as i64),
            GL_ARRAY_ELEMENT_LOCK_COUNT_EXT => return one(st.arrays.lock_count as i64),
            // EXT_polygon_offset: the units in depth-range terms (capi/ext.rs).
            GL_POLYGON_OFFSET_BIAS_EXT => Float(vec![st.polygon.offset_units as f64 / self.depth_max()]),
            // NV_light_max_exponent: the GL 1.x limits of glMaterial/glLight (2.14.1).
            GL_MAX_SHININESS_NV | GL_MAX_SPOT_EXPONENT_NV => Float(vec![128.0]),
            // EXT_framebuffer_sRGB: a framebuffer object with an sRGB color image (window
            // buffers are linear).
            GL_FRAMEBUFFER_SRGB_CAPABLE_EXT => {
                Bool(vec![self.fbo.draw != 0 && self.fbo.draw_real.as_ref().is_some_and(|r| r.srgb_capable)])
            }
            cap if cap_bit(cap).is_some() => Bool(vec![st.caps.get(cap)]),
            _ => return self.get_pixels(pname),
        })
    }
}
