//! OpenGL ES 1.1 (common profile) enum tables: where an ES 1.1 context accepts less than
//! OpenGL 1.5, one small table per family of entry points. The entry points consult them
//! only when `Context::api` is `Api::Es1` (one branch on that field in an OpenGL context);
//! a value outside its table is GL_INVALID_ENUM (GL_INVALID_VALUE / GL_INVALID_OPERATION
//! for glTexImage2D's internal format and format/type pairs, as the specification says).
//! The tables follow the OpenGL ES 1.1.12 specification (its state tables 6.x and the
//! commands of chapter 2-5) and softgl's ES extension list: an enum of an extension that
//! Mesa's ES1 context lists and softgl's does not (OES_texture_cube_map's targets,
//! EXT_texture_lod_bias, OES_element_index_uint, ...) is rejected here (docs/COVERAGE.md).

use crate::gl::*;

/// glEnable / glDisable / glIsEnabled capabilities (the client arrays, which Mesa also
/// lets glEnable switch in ES 1, are looked up before this table).
pub const CAPS: &[GLenum] = &[
    GL_ALPHA_TEST,
    GL_BLEND,
    GL_COLOR_LOGIC_OP,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE1,
    GL_CLIP_PLANE2,
    GL_CLIP_PLANE3,
    GL_CLIP_PLANE4,
    GL_CLIP_PLANE5,
    GL_COLOR_MATERIAL,
    GL_CULL_FACE,
    GL_DEPTH_TEST,
    GL_DITHER,
    GL_FOG,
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
    GL_MULTISAMPLE,
    GL_NORMALIZE,
    GL_POINT_SMOOTH,
    GL_POINT_SPRITE_OES,
    GL_POLYGON_OFFSET_FILL,
    GL_RESCALE_NORMAL,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
    GL_TEXTURE_2D,
];

/// The client arrays of ES 1.1 and OES_point_size_array, as glGet / glIsEnabled names.
const ARRAYS: &[GLenum] =
    &[GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_POINT_SIZE_ARRAY_OES];

/// glGet* names besides [`CAPS`] and the arrays: ES 1.1's state tables 6.2-6.25 and the
/// listed extensions' (OES_read_format, OES_point_size_array, OES_matrix_get,
/// OES_compressed_paletted_texture through the core compressed format queries).
const GETS: &[GLenum] = &[
    // Current values, vertex arrays and buffer objects (tables 6.2-6.7).
    GL_CURRENT_COLOR,
    GL_CURRENT_NORMAL,
    GL_CURRENT_TEXTURE_COORDS,
    GL_CLIENT_ACTIVE_TEXTURE,
    GL_VERTEX_ARRAY_SIZE,
    GL_VERTEX_ARRAY_TYPE,
    GL_VERTEX_ARRAY_STRIDE,
    GL_NORMAL_ARRAY_TYPE,
    GL_NORMAL_ARRAY_STRIDE,
    GL_COLOR_ARRAY_SIZE,
    GL_COLOR_ARRAY_TYPE,
    GL_COLOR_ARRAY_STRIDE,
    GL_TEXTURE_COORD_ARRAY_SIZE,
    GL_TEXTURE_COORD_ARRAY_TYPE,
    GL_TEXTURE_COORD_ARRAY_STRIDE,
    GL_POINT_SIZE_ARRAY_TYPE_OES,
    GL_POINT_SIZE_ARRAY_STRIDE_OES,
    GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES,
    GL_ARRAY_BUFFER_BINDING,
    GL_ELEMENT_ARRAY_BUFFER_BINDING,
    GL_VERTEX_ARRAY_BUFFER_BINDING,
    GL_NORMAL_ARRAY_BUFFER_BINDING,
    GL_COLOR_ARRAY_BUFFER_BINDING,
    GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
    // Transformation, coloring, lighting (tables 6.8-6.11).
    GL_MODELVIEW_MATRIX,
    GL_PROJECTION_MATRIX,
    GL_TEXTURE_MATRIX,
    GL_VIEWPORT,
    GL_DEPTH_RANGE,
    GL_MODELVIEW_STACK_DEPTH,
    GL_PROJECTION_STACK_DEPTH,
    GL_TEXTURE_STACK_DEPTH,
    GL_MATRIX_MODE,
    GL_FOG_COLOR,
    GL_FOG_DENSITY,
    GL_FOG_START,
    GL_FOG_END,
    GL_FOG_MODE,
    GL_SHADE_MODEL,
    GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_TWO_SIDE,
    // Rasterization (tables 6.12-6.14).
    GL_POINT_SIZE,
    GL_POINT_SIZE_MIN,
    GL_POINT_SIZE_MAX,
    GL_POINT_FADE_THRESHOLD_SIZE,
    GL_POINT_DISTANCE_ATTENUATION,
    GL_LINE_WIDTH,
    GL_CULL_FACE_MODE,
    GL_FRONT_FACE,
    GL_POLYGON_OFFSET_FACTOR,
    GL_POLYGON_OFFSET_UNITS,
    GL_SAMPLE_COVERAGE_VALUE,
    GL_SAMPLE_COVERAGE_INVERT,
    // Texturing (tables 6.15-6.17).
    GL_TEXTURE_BINDING_2D,
    GL_ACTIVE_TEXTURE,
    // Pixel operations and framebuffer control (tables 6.18-6.20).
    GL_SCISSOR_BOX,
    GL_ALPHA_TEST_FUNC,
    GL_ALPHA_TEST_REF,
    GL_STENCIL_FUNC,
    GL_STENCIL_VALUE_MASK,
    GL_STENCIL_REF,
    GL_STENCIL_FAIL,
    GL_STENCIL_PASS_DEPTH_FAIL,
    GL_STENCIL_PASS_DEPTH_PASS,
    GL_DEPTH_FUNC,
    GL_BLEND_SRC,
    GL_BLEND_DST,
    GL_LOGIC_OP_MODE,
    GL_COLOR_WRITEMASK,
    GL_DEPTH_WRITEMASK,
    GL_STENCIL_WRITEMASK,
    GL_COLOR_CLEAR_VALUE,
    GL_DEPTH_CLEAR_VALUE,
    GL_STENCIL_CLEAR_VALUE,
    GL_UNPACK_ALIGNMENT,
    GL_PACK_ALIGNMENT,
    // Hints (table 6.21).
    GL_PERSPECTIVE_CORRECTION_HINT,
    GL_POINT_SMOOTH_HINT,
    GL_LINE_SMOOTH_HINT,
    GL_FOG_HINT,
    GL_GENERATE_MIPMAP_HINT,
    // Implementation dependent values (tables 6.22-6.24).
    GL_MAX_LIGHTS,
    GL_MAX_CLIP_PLANES,
    GL_MAX_MODELVIEW_STACK_DEPTH,
    GL_MAX_PROJECTION_STACK_DEPTH,
    GL_MAX_TEXTURE_STACK_DEPTH,
    GL_SUBPIXEL_BITS,
    GL_MAX_TEXTURE_SIZE,
    GL_MAX_VIEWPORT_DIMS,
    GL_ALIASED_POINT_SIZE_RANGE,
    GL_SMOOTH_POINT_SIZE_RANGE,
    GL_ALIASED_LINE_WIDTH_RANGE,
    GL_SMOOTH_LINE_WIDTH_RANGE,
    GL_MAX_TEXTURE_UNITS,
    GL_SAMPLE_BUFFERS,
    GL_SAMPLES,
    GL_COMPRESSED_TEXTURE_FORMATS,
    GL_NUM_COMPRESSED_TEXTURE_FORMATS,
    GL_RED_BITS,
    GL_GREEN_BITS,
    GL_BLUE_BITS,
    GL_ALPHA_BITS,
    GL_DEPTH_BITS,
    GL_STENCIL_BITS,
    // OES_read_format, OES_matrix_get.
    GL_IMPLEMENTATION_COLOR_READ_TYPE_OES,
    GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES,
    GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES,
    GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES,
    GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES,
];

/// glIsEnabled's capabilities: [`CAPS`] and the client arrays.
pub fn is_enabled(cap: GLenum) -> bool {
    CAPS.contains(&cap) || ARRAYS.contains(&cap)
}

/// A glGet* name (glGetBooleanv, glGetIntegerv, glGetFloatv, glGetFixedv).
pub fn get(pname: GLenum) -> bool {
    GETS.contains(&pname) || is_enabled(pname)
}

/// The last primitive of glDrawArrays / glDrawElements (2.6.1: no quads or polygons).
pub const MAX_PRIMITIVE: GLenum = GL_TRIANGLE_FAN;

/// glDrawElements index types (no OES_element_index_uint).
pub const INDEX_TYPES: &[GLenum] = &[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT];

/// The one texture target (glBindTexture, glTexParameter, glTexImage2D, glCopyTexImage2D,
/// their sub-image and query forms).
pub const TEXTURE_TARGET: GLenum = GL_TEXTURE_2D;

/// glTexImage2D / glTexSubImage2D / glReadPixels: each format with its types (table 3.4).
const FORMAT_TYPES: &[(GLenum, &[GLenum])] = &[
    (GL_ALPHA, &[GL_UNSIGNED_BYTE]),
    (GL_RGB, &[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_5_6_5]),
    (GL_RGBA, &[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_5_5_5_1]),
    (GL_LUMINANCE, &[GL_UNSIGNED_BYTE]),
    (GL_LUMINANCE_ALPHA, &[GL_UNSIGNED_BYTE]),
];

/// A format and type of table 3.4: GL_INVALID_ENUM for either outside it, GL_INVALID_OPERATION
/// for a type that is not one of the format's.
pub fn format_type(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    let all_types = [GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_5_5_5_1];
    let Some((_, types)) = FORMAT_TYPES.iter().find(|(f, _)| *f == format) else { return Err(GL_INVALID_ENUM) };
    if !all_types.contains(&ty) {
        return Err(GL_INVALID_ENUM);
    }
    if !types.contains(&ty) {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(())
}

/// glTexImage2D (3.7.1): the target, an internal format of table 3.8 (GL_INVALID_VALUE
/// otherwise; checked before the format, as Mesa and piglit's
/// oes_compressed_paletted_texture-api expect for a PALETTE format in both), the format
/// and type, and the internal format equal to the format (GL_INVALID_OPERATION otherwise).
pub fn tex_image(target: GLenum, internal: GLint, format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    if target != TEXTURE_TARGET {
        return Err(GL_INVALID_ENUM);
    }
    if !FORMAT_TYPES.iter().any(|(f, _)| *f as GLint == internal) {
        return Err(GL_INVALID_VALUE);
    }
    format_type(format, ty)?;
    if internal as GLenum != format {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(())
}

/// glCopyTexImage2D's internal formats (3.7.2: table 3.8's).
pub fn copy_internal(internal: GLenum) -> bool {
    FORMAT_TYPES.iter().any(|(f, _)| *f == internal)
}

/// glTexParameter / glGetTexParameter names and, for the enum-valued ones, their values
/// (3.7.4, 3.7.7, table 6.16, OES_draw_texture's crop rectangle; no GL_CLAMP,
/// GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT).
pub const TEX_PARAMS: &[(GLenum, &[GLenum])] = &[
    (GL_TEXTURE_MIN_FILTER, &[]),
    (GL_TEXTURE_MAG_FILTER, &[]),
    (GL_TEXTURE_WRAP_S, &[GL_REPEAT, GL_CLAMP_TO_EDGE]),
    (GL_TEXTURE_WRAP_T, &[GL_REPEAT, GL_CLAMP_TO_EDGE]),
    (GL_GENERATE_MIPMAP, &[]),
    (GL_TEXTURE_CROP_RECT_OES, &[]),
];

/// A glTexParameter name and value (`value` only for the set forms): the error if rejected.
pub fn tex_param(target: GLenum, pname: GLenum, value: Option<f32>) -> Result<(), GLenum> {
    if target != TEXTURE_TARGET {
        return Err(GL_INVALID_ENUM);
    }
    let Some((_, values)) = TEX_PARAMS.iter().find(|(p, _)| *p == pname) else { return Err(GL_INVALID_ENUM) };
    match value {
        Some(v) if !values.is_empty() && !values.iter().any(|&e| e as f32 == v) => Err(GL_INVALID_ENUM),
        _ => Ok(()),
    }
}

/// glTexEnv / glGetTexEnv targets (no GL_TEXTURE_FILTER_CONTROL: EXT_texture_lod_bias).
pub const TEX_ENV_TARGETS: &[GLenum] = &[GL_TEXTURE_ENV, GL_POINT_SPRITE_OES];

/// glHint targets (table 6.21).
pub const HINTS: &[GLenum] =
    &[GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT];

/// glLightModel names (2.12.1: no local viewer, no color control).
pub const LIGHT_MODEL: &[GLenum] = &[GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_TWO_SIDE];

/// glFog names (3.8: no fog coordinate source, no fog index).
pub const FOG: &[GLenum] = &[GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_COLOR];

/// glMatrixMode's modes (no ARB_imaging color matrix).
pub const MATRIX_MODES: &[GLenum] = &[GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE];

/// glPixelStorei names (3.6.1: the alignments only).
pub const PIXEL_STORE: &[GLenum] = &[GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT];

/// glReadPixels (4.3.1): GL_ALPHA, GL_RGB or GL_RGBA with a type of table 3.4 (else
/// GL_INVALID_ENUM), and then only GL_RGBA / GL_UNSIGNED_BYTE or the OES_read_format pair,
/// which is the same here (else GL_INVALID_OPERATION).
pub fn read_pixels(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    if !matches!(format, GL_ALPHA | GL_RGB | GL_RGBA) {
        return Err(GL_INVALID_ENUM);
    }
    format_type(format, ty)?;
    if (format, ty) != (GL_RGBA, GL_UNSIGNED_BYTE) {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tex_image_table() {
        assert_eq!(tex_image(GL_TEXTURE_2D, GL_RGB as GLint, GL_RGB, GL_UNSIGNED_SHORT_5_6_5), Ok(()));
        assert_eq!(tex_image(GL_TEXTURE_2D, GL_LUMINANCE as GLint, GL_LUMINANCE, GL_UNSIGNED_BYTE), Ok(()));
        assert_eq!(tex_image(GL_TEXTURE_1D, GL_RGB as GLint, GL_RGB, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(tex_image(GL_TEXTURE_2D, GL_RGBA8 as GLint, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
        assert_eq!(tex_image(GL_TEXTURE_2D, GL_RGB as GLint, GL_RGBA, GL_UNSIGNED_BYTE), Err(GL_INVALID_OPERATION));
        assert_eq!(
            tex_image(GL_TEXTURE_2D, GL_RGBA as GLint, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5),
            Err(GL_INVALID_OPERATION)
        );
        assert_eq!(tex_image(GL_TEXTURE_2D, GL_RGBA as GLint, GL_BGRA, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(tex_image(GL_TEXTURE_2D, GL_RGBA as GLint, GL_RGBA, GL_FLOAT), Err(GL_INVALID_ENUM));
        let pal = GL_PALETTE4_RGB8_OES;
        assert_eq!(tex_image(GL_TEXTURE_2D, pal as GLint, pal, GL_UNSIGNED_BYTE), Err(GL_INVALID_VALUE));
    }

    #[test]
    fn tables() {
        assert!(get(GL_LIGHTING) && get(GL_VERTEX_ARRAY) && get(GL_MAX_TEXTURE_UNITS));
        assert!(!get(GL_LIST_BASE) && !get(GL_TEXTURE_1D) && !get(GL_POLYGON_MODE));
        assert!(!is_enabled(GL_TEXTURE_GEN_S) && !is_enabled(GL_INDEX_ARRAY));
        assert_eq!(tex_param(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, Some(GL_CLAMP as f32)), Err(GL_INVALID_ENUM));
        assert_eq!(tex_param(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, Some(GL_CLAMP_TO_EDGE as f32)), Ok(()));
        assert_eq!(tex_param(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, None), Err(GL_INVALID_ENUM));
        assert_eq!(read_pixels(GL_RGB, GL_UNSIGNED_BYTE), Err(GL_INVALID_OPERATION));
        assert_eq!(read_pixels(GL_DEPTH_COMPONENT, GL_FLOAT), Err(GL_INVALID_ENUM));
        assert_eq!(read_pixels(GL_LUMINANCE, GL_UNSIGNED_BYTE), Err(GL_INVALID_ENUM));
        assert_eq!(read_pixels(GL_RGBA, GL_UNSIGNED_BYTE), Ok(()));
    }
}
