//! Typed forms of the GL enums the safe API takes: a value outside the type cannot be
//! written, so the GL_INVALID_ENUM a C caller can hit is out of reach here (except where a
//! variant carries a number, [`Capability::Light`] and [`Capability::ClipPlane`], which the GL
//! checks against its limits as for a C caller).

use crate::gl::*;

macro_rules! gl_enum {
    ($(#[$meta:meta])* $name:ident { $($(#[$vmeta:meta])* $variant:ident = $value:ident),* $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $($(#[$vmeta])* $variant),*
        }

        impl $name {
            /// The GL enum value.
            pub const fn gl(self) -> GLenum {
                match self {
                    $($name::$variant => $value),*
                }
            }
        }

        impl From<$name> for GLenum {
            fn from(v: $name) -> GLenum {
                v.gl()
            }
        }
    };
}

gl_enum!(
    /// The primitive of glBegin, glDrawArrays and glDrawElements.
    Primitive {
        Points = GL_POINTS,
        Lines = GL_LINES,
        LineLoop = GL_LINE_LOOP,
        LineStrip = GL_LINE_STRIP,
        Triangles = GL_TRIANGLES,
        TriangleStrip = GL_TRIANGLE_STRIP,
        TriangleFan = GL_TRIANGLE_FAN,
        Quads = GL_QUADS,
        QuadStrip = GL_QUAD_STRIP,
        Polygon = GL_POLYGON,
    }
);

gl_enum!(
    /// glMatrixMode's stacks.
    MatrixMode {
        ModelView = GL_MODELVIEW,
        Projection = GL_PROJECTION,
        Texture = GL_TEXTURE,
        Color = GL_COLOR,
    }
);

gl_enum!(
    /// The comparison of glDepthFunc, glAlphaFunc and glStencilFunc.
    Compare {
        Never = GL_NEVER,
        Less = GL_LESS,
        Equal = GL_EQUAL,
        LessEqual = GL_LEQUAL,
        Greater = GL_GREATER,
        NotEqual = GL_NOTEQUAL,
        GreaterEqual = GL_GEQUAL,
        Always = GL_ALWAYS,
    }
);

gl_enum!(
    /// glBlendFunc's factors.
    BlendFactor {
        Zero = GL_ZERO,
        One = GL_ONE,
        SrcColor = GL_SRC_COLOR,
        OneMinusSrcColor = GL_ONE_MINUS_SRC_COLOR,
        DstColor = GL_DST_COLOR,
        OneMinusDstColor = GL_ONE_MINUS_DST_COLOR,
        SrcAlpha = GL_SRC_ALPHA,
        OneMinusSrcAlpha = GL_ONE_MINUS_SRC_ALPHA,
        DstAlpha = GL_DST_ALPHA,
        OneMinusDstAlpha = GL_ONE_MINUS_DST_ALPHA,
        ConstantColor = GL_CONSTANT_COLOR,
        OneMinusConstantColor = GL_ONE_MINUS_CONSTANT_COLOR,
        ConstantAlpha = GL_CONSTANT_ALPHA,
        OneMinusConstantAlpha = GL_ONE_MINUS_CONSTANT_ALPHA,
        SrcAlphaSaturate = GL_SRC_ALPHA_SATURATE,
    }
);

gl_enum!(
    /// The targets a [`Buffer`](super::Buffer) is made for.
    BufferTarget {
        /// Vertex data (glVertexPointer and the other array pointers read it).
        Array = GL_ARRAY_BUFFER,
        /// Indices for glDrawElements.
        ElementArray = GL_ELEMENT_ARRAY_BUFFER,
        PixelPack = GL_PIXEL_PACK_BUFFER_ARB,
        PixelUnpack = GL_PIXEL_UNPACK_BUFFER_ARB,
    }
);

gl_enum!(
    /// glBufferData's usage hint.
    BufferUsage {
        StaticDraw = GL_STATIC_DRAW,
        DynamicDraw = GL_DYNAMIC_DRAW,
        StreamDraw = GL_STREAM_DRAW,
        StaticRead = GL_STATIC_READ,
        DynamicRead = GL_DYNAMIC_READ,
        StreamRead = GL_STREAM_READ,
        StaticCopy = GL_STATIC_COPY,
        DynamicCopy = GL_DYNAMIC_COPY,
        StreamCopy = GL_STREAM_COPY,
    }
);

/// The capabilities of glEnable, glDisable and glIsEnabled (the client arrays are not among
/// them: the array draws set those themselves).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Capability {
    AlphaTest,
    AutoNormal,
    Blend,
    ColorLogicOp,
    ColorMaterial,
    ColorSum,
    CullFace,
    DepthTest,
    Dither,
    Fog,
    Lighting,
    LineSmooth,
    LineStipple,
    Multisample,
    Normalize,
    PointSmooth,
    PointSprite,
    PolygonOffsetFill,
    PolygonOffsetLine,
    PolygonOffsetPoint,
    PolygonSmooth,
    PolygonStipple,
    RescaleNormal,
    SampleAlphaToCoverage,
    SampleAlphaToOne,
    SampleCoverage,
    ScissorTest,
    StencilTest,
    Texture1D,
    Texture2D,
    Texture3D,
    TextureCubeMap,
    TextureGenS,
    TextureGenT,
    TextureGenR,
    TextureGenQ,
    /// GL_LIGHT0 + n; n at or above GL_MAX_LIGHTS (8) is the GL's GL_INVALID_ENUM.
    Light(u8),
    /// GL_CLIP_PLANE0 + n; n at or above GL_MAX_CLIP_PLANES (6) is GL_INVALID_ENUM.
    ClipPlane(u8),
}

impl Capability {
    /// The GL enum value.
    pub const fn gl(self) -> GLenum {
        use Capability::*;
        match self {
            AlphaTest => GL_ALPHA_TEST,
            AutoNormal => GL_AUTO_NORMAL,
            Blend => GL_BLEND,
            ColorLogicOp => GL_COLOR_LOGIC_OP,
            ColorMaterial => GL_COLOR_MATERIAL,
            ColorSum => GL_COLOR_SUM,
            CullFace => GL_CULL_FACE,
            DepthTest => GL_DEPTH_TEST,
            Dither => GL_DITHER,
            Fog => GL_FOG,
            Lighting => GL_LIGHTING,
            LineSmooth => GL_LINE_SMOOTH,
            LineStipple => GL_LINE_STIPPLE,
            Multisample => GL_MULTISAMPLE,
            Normalize => GL_NORMALIZE,
            PointSmooth => GL_POINT_SMOOTH,
            PointSprite => GL_POINT_SPRITE_ARB,
            PolygonOffsetFill => GL_POLYGON_OFFSET_FILL,
            PolygonOffsetLine => GL_POLYGON_OFFSET_LINE,
            PolygonOffsetPoint => GL_POLYGON_OFFSET_POINT,
            PolygonSmooth => GL_POLYGON_SMOOTH,
            PolygonStipple => GL_POLYGON_STIPPLE,
            RescaleNormal => GL_RESCALE_NORMAL,
            SampleAlphaToCoverage => GL_SAMPLE_ALPHA_TO_COVERAGE,
            SampleAlphaToOne => GL_SAMPLE_ALPHA_TO_ONE,
            SampleCoverage => GL_SAMPLE_COVERAGE,
            ScissorTest => GL_SCISSOR_TEST,
            StencilTest => GL_STENCIL_TEST,
            Texture1D => GL_TEXTURE_1D,
            Texture2D => GL_TEXTURE_2D,
            Texture3D => GL_TEXTURE_3D,
            TextureCubeMap => GL_TEXTURE_CUBE_MAP,
            TextureGenS => GL_TEXTURE_GEN_S,
            TextureGenT => GL_TEXTURE_GEN_T,
            TextureGenR => GL_TEXTURE_GEN_R,
            TextureGenQ => GL_TEXTURE_GEN_Q,
            Light(n) => GL_LIGHT0 + n as GLenum,
            ClipPlane(n) => GL_CLIP_PLANE0 + n as GLenum,
        }
    }
}

impl From<Capability> for GLenum {
    fn from(v: Capability) -> GLenum {
        v.gl()
    }
}

/// glEnable.
pub fn enable(cap: Capability) {
    crate::capi::glEnable(cap.gl());
}

/// glDisable.
pub fn disable(cap: Capability) {
    crate::capi::glDisable(cap.gl());
}

/// glIsEnabled.
pub fn is_enabled(cap: Capability) -> bool {
    crate::capi::glIsEnabled(cap.gl()) != 0
}

/// glMatrixMode.
pub fn matrix_mode(mode: MatrixMode) {
    crate::capi::glMatrixMode(mode.gl());
}

/// glDepthFunc.
pub fn depth_func(f: Compare) {
    crate::capi::glDepthFunc(f.gl());
}

/// glAlphaFunc.
pub fn alpha_func(f: Compare, reference: f32) {
    crate::capi::glAlphaFunc(f.gl(), reference);
}

/// glBlendFunc.
pub fn blend_func(src: BlendFactor, dst: BlendFactor) {
    crate::capi::glBlendFunc(src.gl(), dst.gl());
}

/// glBegin; pair with glEnd (`softgl::capi::glEnd`).
pub fn begin(mode: Primitive) {
    crate::capi::glBegin(mode.gl());
}
