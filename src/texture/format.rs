//! Texture internal formats (3.8.1, table 3.16): every GL 1.x internalformat maps to a base
//! format, which decides which components a texel has and how they expand to RGBA when
//! sampled (3.8.13, table 3.21).
//!
//! Storage, one `u32` per texel whatever the internalformat:
//! - Color bases are stored as RGBA8: bytes R, G, B, A in memory order
//!   (`u32::from_le_bytes([r, g, b, a])`). The components are kept in the slots that table 6.1
//!   (glGetTexImage) assigns them: L and I in R, A in A, unused color slots 0, unused alpha 1.
//!   Every color internalformat, sized or not, gets this store, also the 10/12/16-bit ones: it is
//!   the format GL_TEXTURE_*_SIZE then reports (8 bits for each component the base has, 0 for
//!   the others), as 3.8.1 allows ("the GL may choose an internal representation with more or
//!   fewer bits"). Mesa picks a nearer size for 12/16-bit formats; 8 bits is enough for an RGBA8
//!   framebuffer and keeps one fetch path.
//! - Depth bases store the depth value as an f32 in [0, 1] (`f32::to_bits`), reported as 32
//!   bits; 32-bit integer depth uploads keep 24 bits of precision.

use crate::gl::*;

/// Base internal format (table 3.15). `Depth` is a DEPTH_COMPONENT texture (ARB_depth_texture,
/// 1.4); when sampled it acts as the base its DEPTH_TEXTURE_MODE names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Base {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    Depth,
}

/// The base format of an internalformat accepted by glTexImage in GL 1.5, or None (the caller
/// raises GL_INVALID_VALUE, as 3.8.1 and Mesa do for a bad internalformat). The legacy
/// component counts 1..4 are LUMINANCE, LUMINANCE_ALPHA, RGB, RGBA. Generic compressed formats
/// (1.3) are accepted and stored uncompressed, which 3.8.3 allows.
pub fn base_format(internal: GLenum) -> Option<Base> {
    Some(match internal {
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 | GL_COMPRESSED_ALPHA => Base::Alpha,
        1
        | GL_LUMINANCE
        | GL_LUMINANCE4
        | GL_LUMINANCE8
        | GL_LUMINANCE12
        | GL_LUMINANCE16
        | GL_COMPRESSED_LUMINANCE => Base::Luminance,
        2
        | GL_LUMINANCE_ALPHA
        | GL_LUMINANCE4_ALPHA4
        | GL_LUMINANCE6_ALPHA2
        | GL_LUMINANCE8_ALPHA8
        | GL_LUMINANCE12_ALPHA4
        | GL_LUMINANCE12_ALPHA12
        | GL_LUMINANCE16_ALPHA16
        | GL_COMPRESSED_LUMINANCE_ALPHA => Base::LuminanceAlpha,
        GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 | GL_COMPRESSED_INTENSITY => {
            Base::Intensity
        }
        3 | GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 | GL_COMPRESSED_RGB => {
            Base::Rgb
        }
        4 | GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12 | GL_RGBA16
        | GL_COMPRESSED_RGBA => Base::Rgba,
        // EXT_texture_sRGB: stored as their linear counterparts, decoded when sampled.
        GL_SRGB_EXT | GL_SRGB8_EXT | GL_COMPRESSED_SRGB_EXT => Base::Rgb,
        GL_SRGB_ALPHA_EXT | GL_SRGB8_ALPHA8_EXT | GL_COMPRESSED_SRGB_ALPHA_EXT => Base::Rgba,
        GL_SLUMINANCE_EXT | GL_SLUMINANCE8_EXT | GL_COMPRESSED_SLUMINANCE_EXT => Base::Luminance,
        GL_SLUMINANCE_ALPHA_EXT | GL_SLUMINANCE8_ALPHA8_EXT | GL_COMPRESSED_SLUMINANCE_ALPHA_EXT => {
            Base::LuminanceAlpha
        }
        // EXT_texture_compression_s3tc, S3_s3tc, EXT_texture_sRGB's S3TC formats (texture::s3tc).
        f if super::s3tc::Dxt::from_enum(f).is_some() => super::s3tc::Dxt::from_enum(f)?.base(),
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => Base::Depth,
        // EXT_packed_depth_stencil: sampled as depth textures; the stencil values live beside
        // the depth texels (`TexImage::stencil`).
        GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => Base::Depth,
        _ => return None,
    })
}

/// GL_TEXTURE_INTERNAL_FORMAT of an image specified with `internal` in a `dims`-dimensional
/// target: the S3TC format it is stored in when it is one or a generic format that maps to
/// one (`s3tc::Dxt::for_internal`, as Mesa reports); otherwise what the application passed,
/// except that a generic compressed format, which softgl stores uncompressed, becomes its base
/// internal format (3.8.3: "If no specific compressed format is available, internalformat is
/// instead replaced by the corresponding base internal format"), as in Mesa.
/// EXT_texture_sRGB's generic GL_COMPRESSED_SRGB(_ALPHA) take the sRGB S3TC formats Mesa 22.3
/// picks (DXT1, DXT3; not in 1D targets), the generic sluminance ones stay uncompressed, and
/// all four report their base internal format when uncompressed, as Mesa (measured).
pub fn stored_internal_format(internal: GLenum, dims: u32) -> GLenum {
    if let Some(f) = super::s3tc::Dxt::for_internal(internal, dims) {
        return if is_srgb(internal) { f.srgb_enum() } else { f.gl_enum() };
    }
    match internal {
        GL_COMPRESSED_SRGB_EXT
        | GL_COMPRESSED_SRGB_ALPHA_EXT
        | GL_COMPRESSED_SLUMINANCE_EXT
        | GL_COMPRESSED_SLUMINANCE_ALPHA_EXT
        | GL_COMPRESSED_ALPHA
        | GL_COMPRESSED_LUMINANCE
        | GL_COMPRESSED_LUMINANCE_ALPHA
        | GL_COMPRESSED_INTENSITY
        | GL_COMPRESSED_RGB
        | GL_COMPRESSED_RGBA => base_format(internal).map_or(internal, Base::gl_enum),
        _ => internal,
    }
}

/// Whether `internal` (as the application passes it) is one of EXT_texture_sRGB's formats,
/// whose stored R, G, B (L for the sluminance ones) are sRGB-encoded and decoded to linear
/// per texel when sampled (alpha stays linear).
pub fn is_srgb(internal: GLenum) -> bool {
    (GL_SRGB_EXT..=GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT).contains(&internal)
}

// The transfer functions live below texture and framebuffer (both use them: sampling
// decodes, EXT_framebuffer_sRGB's writes encode).
pub use crate::pixel::srgb::{linear_to_srgb_f64, SRGB_TO_LINEAR};

/// A stored RGBA8 word of an sRGB image decoded to table 6.1 slots: R, G, B through
/// [`SRGB_TO_LINEAR`] (for the sluminance bases G and B hold 0, which decodes to 0), A as
/// [`decode_rgba8`].
#[inline]
pub fn decode_srgb8(t: u32, table: &[f32; 256]) -> [f32; 4] {
    let b = t.to_le_bytes();
    [table[b[0] as usize], table[b[1] as usize], table[b[2] as usize], b[3] as f32 / 255.0]
}

/// Bits per component of the stored image, as the GL_TEXTURE_*_SIZE queries report them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ComponentSizes {
    pub red: i32,
    pub green: i32,
    pub blue: i32,
    pub alpha: i32,
    pub luminance: i32,
    pub intensity: i32,
    pub depth: i32,
}

impl Base {
    /// The GLenum of the base format itself (GL_TEXTURE_INTERNAL_FORMAT reports the
    /// internalformat the application asked for; this is for code that needs the base).
    pub fn gl_enum(self) -> GLenum {
        match self {
            Base::Alpha => GL_ALPHA,
            Base::Luminance => GL_LUMINANCE,
            Base::LuminanceAlpha => GL_LUMINANCE_ALPHA,
            Base::Intensity => GL_INTENSITY,
            Base::Rgb => GL_RGB,
            Base::Rgba => GL_RGBA,
            Base::Depth => GL_DEPTH_COMPONENT,
        }
    }

    /// Stored sizes (see the module doc): 8 bits per color component present, 32 for depth.
    pub fn sizes(self) -> ComponentSizes {
        let z = ComponentSizes::default();
        match self {
            Base::Alpha => ComponentSizes { alpha: 8, ..z },
            Base::Luminance => ComponentSizes { luminance: 8, ..z },
            Base::LuminanceAlpha => ComponentSizes { luminance: 8, alpha: 8, ..z },
            Base::Intensity => ComponentSizes { intensity: 8, ..z },
            Base::Rgb => ComponentSizes { red: 8, green: 8, blue: 8, ..z },
            Base::Rgba => ComponentSizes { red: 8, green: 8, blue: 8, alpha: 8, ..z },
            Base::Depth => ComponentSizes { depth: 32, ..z },
        }
    }

    /// The base a depth texture acts as for DEPTH_TEXTURE_MODE `mode` (LUMINANCE, INTENSITY or
    /// ALPHA); other bases are returned unchanged. The texture environment uses this base.
    pub fn for_depth_mode(self, mode: GLenum) -> Base {
        match (self, mode) {
            (Base::Depth, GL_INTENSITY) => Base::Intensity,
            (Base::Depth, GL_ALPHA) => Base::Alpha,
            (Base::Depth, _) => Base::Luminance,
            (b, _) => b,
        }
    }
}

/// Select a base's components from an RGBA pixel group (table 3.15: L and I take R) and put
/// them in their stored slots (table 6.1): L/I in R, absent colors 0, absent alpha 1. The
/// group must already be clamped to [0, 1]. For `Depth`, R is the depth value.
#[inline]
pub fn select(base: Base, c: [f32; 4]) -> [f32; 4] {
    match base {
        Base::Alpha => [0.0, 0.0, 0.0, c[3]],
        Base::Luminance | Base::Intensity | Base::Depth => [c[0], 0.0, 0.0, 1.0],
        Base::LuminanceAlpha => [c[0], 0.0, 0.0, c[3]],
        Base::Rgb => [c[0], c[1], c[2], 1.0],
        Base::Rgba => c,
    }
}

/// Expand stored components (table 6.1 slots) to the RGBA a texture unit sees (the
/// correspondence of table 3.21): LUMINANCE (L,L,L,1), LUMINANCE_ALPHA (L,L,L,A), ALPHA
/// (0,0,0,A), INTENSITY (I,I,I,I), RGB (R,G,B,1). `base` must not be `Depth`: pass
/// `Base::for_depth_mode` of it, with the depth (or comparison result) in R.
/// Expansion commutes with filtering (it only copies components), so it runs once per
/// sample, after filtering.
#[inline]
pub fn expand(base: Base, c: [f32; 4]) -> [f32; 4] {
    match base {
        Base::Alpha => [0.0, 0.0, 0.0, c[3]],
        Base::Luminance | Base::Depth => [c[0], c[0], c[0], 1.0],
        Base::LuminanceAlpha => [c[0], c[0], c[0], c[3]],
        Base::Intensity => [c[0]; 4],
        Base::Rgb => [c[0], c[1], c[2], 1.0],
        Base::Rgba => c,
    }
}

/// Quantize a [0, 1] component to 8 bits, round to nearest (NaN becomes 0). The product is
/// formed in f64, where it is exact, so a float input that is close to a rounding tie goes the
/// way its exact value says.
#[inline]
pub fn to_unorm8(c: f32) -> u8 {
    (c.max(0.0).min(1.0) as f64 * 255.0 + 0.5) as u8
}

/// Pack stored components into the RGBA8 texel word.
#[inline]
pub fn encode_rgba8(c: [f32; 4]) -> u32 {
    u32::from_le_bytes(c.map(to_unorm8))
}

/// Unpack an RGBA8 texel word to [0, 1] floats.
#[inline]
pub fn decode_rgba8(t: u32) -> [f32; 4] {
    // Division, not a reciprocal multiply: k/255 must be the same float glColor4ub gives.
    t.to_le_bytes().map(|b| b as f32 / 255.0)
}

/// The stored word for `c` (table 6.1 slots, already selected) in `base`'s layout.
#[inline]
pub fn encode(base: Base, c: [f32; 4]) -> u32 {
    match base {
        Base::Depth => c[0].max(0.0).min(1.0).to_bits(),
        _ => encode_rgba8(c),
    }
}

/// The stored word of `base` decoded to table 6.1 slots (depth in R).
#[inline]
pub fn decode(base: Base, t: u32) -> [f32; 4] {
    match base {
        Base::Depth => [f32::from_bits(t), 0.0, 0.0, 1.0],
        _ => decode_rgba8(t),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generic_compressed_formats_report_their_base() {
        let generic = [
            (GL_COMPRESSED_ALPHA, GL_ALPHA),
            (GL_COMPRESSED_LUMINANCE, GL_LUMINANCE),
            (GL_COMPRESSED_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA),
            (GL_COMPRESSED_INTENSITY, GL_INTENSITY),
            (GL_COMPRESSED_RGB, GL_RGB),
            (GL_COMPRESSED_RGBA, GL_RGBA),
        ];
        // In 1D targets every generic format is stored uncompressed (Mesa compresses none).
        for (g, b) in generic {
            assert_eq!(stored_internal_format(g, 1), b);
        }
        // In 2D, GL_COMPRESSED_RGB/RGBA pick S3TC formats, as Mesa; the others stay generic.
        assert_eq!(stored_internal_format(GL_COMPRESSED_RGB, 2), GL_COMPRESSED_RGB_S3TC_DXT1_EXT);
        assert_eq!(stored_internal_format(GL_COMPRESSED_RGBA, 3), GL_COMPRESSED_RGBA_S3TC_DXT5_EXT);
        assert_eq!(stored_internal_format(GL_COMPRESSED_ALPHA, 2), GL_ALPHA);
        assert_eq!(stored_internal_format(GL_RGBA_S3TC, 2), GL_COMPRESSED_RGBA_S3TC_DXT3_EXT);
        for f in [1, 3, GL_RGB5, GL_LUMINANCE12_ALPHA4, GL_DEPTH_COMPONENT16, GL_RGBA] {
            assert_eq!(stored_internal_format(f, 2), f);
        }
    }

    #[test]
    fn every_internal_format_has_its_base() {
        let table: &[(Base, &[GLenum])] = &[
            (Base::Alpha, &[GL_ALPHA, GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16]),
            (Base::Luminance, &[1, GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE8, GL_LUMINANCE12, GL_LUMINANCE16]),
            (
                Base::LuminanceAlpha,
                &[
                    2,
                    GL_LUMINANCE_ALPHA,
                    GL_LUMINANCE4_ALPHA4,
                    GL_LUMINANCE6_ALPHA2,
                    GL_LUMINANCE8_ALPHA8,
                    GL_LUMINANCE12_ALPHA4,
                    GL_LUMINANCE12_ALPHA12,
                    GL_LUMINANCE16_ALPHA16,
                ],
            ),
            (Base::Intensity, &[GL_INTENSITY, GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16]),
            (Base::Rgb, &[3, GL_RGB, GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16]),
            (Base::Rgba, &[4, GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12, GL_RGBA16]),
            (Base::Depth, &[GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32]),
        ];
        for (base, formats) in table {
            for &f in *formats {
                assert_eq!(base_format(f), Some(*base), "{f:#x}");
            }
        }
        for bad in [0, 5, GL_BGRA, GL_BGR, GL_RED, GL_COLOR_INDEX, GL_UNSIGNED_BYTE] {
            assert_eq!(base_format(bad), None, "{bad:#x}");
        }
    }

    #[test]
    fn expansion_follows_the_base() {
        let c = [0.25, 0.5, 0.75, 0.125];
        assert_eq!(expand(Base::Alpha, select(Base::Alpha, c)), [0.0, 0.0, 0.0, 0.125]);
        assert_eq!(expand(Base::Luminance, select(Base::Luminance, c)), [0.25, 0.25, 0.25, 1.0]);
        assert_eq!(expand(Base::LuminanceAlpha, select(Base::LuminanceAlpha, c)), [0.25, 0.25, 0.25, 0.125]);
        assert_eq!(expand(Base::Intensity, select(Base::Intensity, c)), [0.25; 4]);
        assert_eq!(expand(Base::Rgb, select(Base::Rgb, c)), [0.25, 0.5, 0.75, 1.0]);
        assert_eq!(expand(Base::Rgba, select(Base::Rgba, c)), c);
        assert_eq!(Base::Depth.for_depth_mode(GL_ALPHA), Base::Alpha);
        assert_eq!(Base::Depth.for_depth_mode(GL_LUMINANCE), Base::Luminance);
        assert_eq!(Base::Rgb.for_depth_mode(GL_ALPHA), Base::Rgb);
    }

    #[test]
    fn srgb_formats_and_decoding() {
        for (f, b) in [
            (GL_SRGB8_EXT, Base::Rgb),
            (GL_SRGB_ALPHA_EXT, Base::Rgba),
            (GL_SLUMINANCE8_EXT, Base::Luminance),
            (GL_SLUMINANCE_ALPHA_EXT, Base::LuminanceAlpha),
            (GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT, Base::Rgba),
            (GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, Base::Rgb),
        ] {
            assert_eq!(base_format(f), Some(b), "{f:#x}");
            assert!(is_srgb(f));
        }
        assert!(!is_srgb(GL_RGBA8) && !is_srgb(GL_COMPRESSED_RGB_S3TC_DXT1_EXT));
        assert_eq!(stored_internal_format(GL_COMPRESSED_SRGB_EXT, 2), GL_COMPRESSED_SRGB_S3TC_DXT1_EXT);
        assert_eq!(stored_internal_format(GL_COMPRESSED_SRGB_ALPHA_EXT, 2), GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT);
        assert_eq!(stored_internal_format(GL_COMPRESSED_SRGB_ALPHA_EXT, 1), GL_RGBA);
        assert_eq!(stored_internal_format(GL_COMPRESSED_SLUMINANCE_EXT, 2), GL_LUMINANCE);
        assert_eq!(stored_internal_format(GL_SLUMINANCE8_ALPHA8_EXT, 2), GL_SLUMINANCE8_ALPHA8_EXT);
        // The table against the formula's two branches at known points; monotonic; ends exact.
        let t = &*SRGB_TO_LINEAR;
        assert_eq!((t[0], t[255]), (0.0, 1.0));
        assert_eq!(t[10], (10.0f64 / 255.0 / 12.92) as f32);
        assert_eq!(t[128], ((128.0f64 / 255.0 + 0.055) / 1.055).powf(2.4) as f32);
        assert!(t.windows(2).all(|w| w[0] < w[1]));
        // Encoding inverts decoding: every byte comes back.
        for k in 0..=255u8 {
            assert_eq!(to_unorm8(linear_to_srgb_f64(t[k as usize] as f64) as f32), k);
        }
        // Alpha stays linear.
        let w = u32::from_le_bytes([128, 0, 255, 128]);
        assert_eq!(decode_srgb8(w, t), [t[128], 0.0, 1.0, 128.0 / 255.0]);
    }

    #[test]
    fn rgba8_round_trip_and_rounding() {
        for b in 0..=255u8 {
            assert_eq!(to_unorm8(b as f32 / 255.0), b);
        }
        // 0.5 * 255 = 127.5 rounds up; just below rounds down.
        assert_eq!(to_unorm8(0.5), 128);
        assert_eq!(to_unorm8(127.49 / 255.0), 127);
        assert_eq!(to_unorm8(f32::NAN), 0);
        assert_eq!(to_unorm8(7.0), 255);
        let w = encode_rgba8([1.0, 0.0, 0.5, 0.2]);
        assert_eq!(w.to_le_bytes(), [255, 0, 128, 51]);
        assert_eq!(decode(Base::Depth, encode(Base::Depth, [0.3, 0.0, 0.0, 1.0]))[0], 0.3);
        assert_eq!(Base::Rgb.sizes().red, 8);
        assert_eq!(Base::Rgb.sizes().alpha, 0);
        assert_eq!(Base::Intensity.sizes().intensity, 8);
    }
}
