//! Texture objects and their images (3.8.1-3.8.4, 3.8.10, 3.8.12): image specification checks,
//! the per-object parameters with their initial values (table 6.16/6.17), mipmap completeness
//! and automatic mipmap generation.
//!
//! Choices where the spec leaves latitude, or where this store differs from the 1.5 text:
//! - Non-power-of-two sizes are accepted (GL 2.0 behaviour, as Mesa does in every version).
//!   Mipmap chains halve with floor, max(1, w >> i).
//! - Image borders (border = 1) are accepted, but the border texels are dropped on upload, as
//!   Mesa's Gallium drivers do: [`TexImage`] keeps the inner w x h x d texels, and wherever a
//!   border texel would be sampled (CLAMP, CLAMP_TO_BORDER) the border color is used instead.
//! - Size limits are those of Mesa's swrast: [`MAX_TEXTURE_SIZE`] 4096, [`MAX_3D_TEXTURE_SIZE`]
//!   512, [`MAX_CUBE_MAP_TEXTURE_SIZE`] 4096; level n may be at most max >> n (plus border).

use super::format::{base_format, Base};
use super::s3tc::Dxt;
use super::upload::{self, alloc_texels, ClientImage};
use crate::gl::*;
use crate::pixel::PixelStore;

/// GL_MAX_TEXTURE_SIZE (1D and 2D).
pub const MAX_TEXTURE_SIZE: i32 = 4096;
/// GL_MAX_3D_TEXTURE_SIZE.
pub const MAX_3D_TEXTURE_SIZE: i32 = 512;
/// GL_MAX_CUBE_MAP_TEXTURE_SIZE.
pub const MAX_CUBE_MAP_TEXTURE_SIZE: i32 = 4096;
/// GL_MAX_RECTANGLE_TEXTURE_SIZE (ARB_texture_rectangle): that of 2D textures.
pub const MAX_RECTANGLE_TEXTURE_SIZE: i32 = MAX_TEXTURE_SIZE;
/// Mipmap levels per face: log2(4096) + 1.
pub const MAX_LEVELS: usize = 13;
/// GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, as Mesa (llvmpipe and softpipe): the most probes
/// an anisotropic lookup takes.
pub const MAX_ANISOTROPY: f32 = 16.0;

/// GL_MAX_TEXTURE_LOD_BIAS, as Mesa.
pub const MAX_TEXTURE_LOD_BIAS: f32 = 14.0;

/// The dimensionality of a glTexImage target (proxies included), or None if it is not one.
pub fn target_dims(target: GLenum) -> Option<u32> {
    Some(match target {
        GL_TEXTURE_1D | GL_PROXY_TEXTURE_1D => 1,
        GL_TEXTURE_2D | GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_CUBE_MAP => 2,
        GL_TEXTURE_RECTANGLE_ARB | GL_PROXY_TEXTURE_RECTANGLE_ARB => 2,
        t if cube_face(t).is_some() => 2,
        GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D => 3,
        _ => return None,
    })
}

/// Face index 0..6 (+X, -X, +Y, -Y, +Z, -Z) of a cube map face target.
pub fn cube_face(target: GLenum) -> Option<usize> {
    (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
        .contains(&target)
        .then(|| (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize)
}

/// The size limit for images of `target`.
pub fn max_size(target: GLenum) -> i32 {
    match target {
        GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D => MAX_3D_TEXTURE_SIZE,
        GL_PROXY_TEXTURE_CUBE_MAP => MAX_CUBE_MAP_TEXTURE_SIZE,
        GL_TEXTURE_RECTANGLE_ARB | GL_PROXY_TEXTURE_RECTANGLE_ARB => MAX_RECTANGLE_TEXTURE_SIZE,
        t if cube_face(t).is_some() => MAX_CUBE_MAP_TEXTURE_SIZE,
        _ => MAX_TEXTURE_SIZE,
    }
}

/// floor(log2(n)) for n >= 1.
fn log2_floor(n: i32) -> i32 {
    31 - (n.max(1) as u32).leading_zeros() as i32
}

/// All glTexImage{1,2,3}D checks that need no bound object, in Mesa's order of kinds:
/// - GL_INVALID_ENUM: target not a glTexImage target of dimension `img.dims`; bad format or
///   type ([`upload::check_format_type`]).
/// - GL_INVALID_VALUE: level < 0 or > log2(max size); internalformat not in table 3.16;
///   border not 0 or 1; a size below 2*border or above (max >> level) + 2*border; a cube face
///   that is not square. Sizes include the border, as passed to glTexImage; non-power-of-two
///   sizes are accepted (module doc).
/// - GL_INVALID_OPERATION: a packed type with the wrong format; a DEPTH_COMPONENT
///   internalformat for a target other than 1D/2D (ARB_depth_texture); format and
///   internalformat disagreeing on depth.
///
/// Returns the base format of `internal`.
pub fn check_tex_image(
    target: GLenum,
    level: i32,
    internal: GLenum,
    border: i32,
    img: &ClientImage,
) -> Result<Base, GLenum> {
    if target_dims(target) != Some(img.dims) {
        return Err(GL_INVALID_ENUM);
    }
    upload::check_tex_format_type(img.format, img.ty)?;
    let max = max_size(target);
    // A rectangle texture has level 0 only, and no border (ARB_texture_rectangle).
    let rect = matches!(target, GL_TEXTURE_RECTANGLE_ARB | GL_PROXY_TEXTURE_RECTANGLE_ARB);
    if level < 0 || level > log2_floor(max) || (rect && level != 0) {
        return Err(GL_INVALID_VALUE);
    }
    let base = base_format(internal).ok_or(GL_INVALID_VALUE)?;
    if border != 0 && (border != 1 || rect) {
        return Err(GL_INVALID_VALUE);
    }
    let limit = (max >> level) + 2 * border;
    let ok = |n: i32| n >= 2 * border && n <= limit;
    let sizes_ok = ok(img.width)
        && (img.dims < 2 || ok(img.height))
        && (img.dims < 3 || ok(img.depth))
        && (img.dims >= 2 || img.height == 1)
        && (img.dims >= 3 || img.depth == 1);
    if !sizes_ok {
        return Err(GL_INVALID_VALUE);
    }
    let cube = cube_face(target).is_some() || target == GL_PROXY_TEXTURE_CUBE_MAP;
    if cube && img.width != img.height {
        return Err(GL_INVALID_VALUE);
    }
    if base == Base::Depth && (img.dims == 3 || cube) {
        return Err(GL_INVALID_OPERATION);
    }
    upload::check_format_for_base(img.format, base)?;
    // A specific S3TC format (EXT_texture_compression_s3tc): 2D and cube map targets only
    // (GL_INVALID_ENUM for 1D, 3D and rectangle ones, as Mesa), and no border
    // (GL_INVALID_OPERATION, as Mesa in desktop GL).
    if Dxt::from_enum(internal).is_some() {
        if img.dims != 2 || rect {
            return Err(GL_INVALID_ENUM);
        }
        if border != 0 {
            return Err(GL_INVALID_OPERATION);
        }
    }
    Ok(base)
}

/// One mipmap level of one face: the inner texels (border stripped, see the module doc),
/// x fastest, then y, then z, in the store of [`super::format`].
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// Inner size, without the border (1 for unused dimensions).
    pub width: i32,
    pub height: i32,
    pub depth: i32,
    /// The border the image was specified with (0 or 1); GL_TEXTURE_WIDTH etc. report
    /// width + 2 * border.
    pub border: i32,
    /// GL_TEXTURE_INTERNAL_FORMAT: as the application passed it, generic compressed formats
    /// replaced by their base or the S3TC format they are stored in
    /// ([`super::format::stored_internal_format`]).
    pub internal_format: GLenum,
    pub base: Base,
    pub data: Vec<u32>,
    /// An S3TC image's blocks ([`super::s3tc`]), of which `data` is the decoding; empty for
    /// every other image (and for proxies, which have no texels).
    pub blocks: Vec<u8>,
    /// The stencil values of a DEPTH_STENCIL image (EXT_packed_depth_stencil), one per texel
    /// in the order of `data`; None for every other format.
    pub stencil: Option<Vec<u8>>,
    /// EXT_texture_sRGB: the image was specified with an sRGB internal format (also a generic
    /// compressed one, whose GL_TEXTURE_INTERNAL_FORMAT no longer says so), so its stored
    /// R, G, B are sRGB-encoded and the general sampler decodes them per texel.
    pub srgb: bool,
}

impl TexImage {
    /// Unpack a client image checked by [`check_tex_image`]: `img` has the sizes as passed to
    /// glTexImage (border included). The border is skipped by offsetting the unpack state, so
    /// it is never converted. `src` must cover [`upload::client_extent`]`(img, unpack)` bytes.
    pub fn from_client(
        src: &[u8],
        img: &ClientImage,
        unpack: &PixelStore,
        internal: GLenum,
        border: i32,
    ) -> Result<TexImage, GLenum> {
        let base = base_format(internal).ok_or(GL_INVALID_VALUE)?;
        let b = border.max(0);
        let mut st = *unpack;
        let mut inner = *img;
        inner.width = img.width - 2 * b;
        st.skip_pixels += b;
        if st.row_length <= 0 {
            st.row_length = img.width;
        }
        if img.dims >= 2 {
            inner.height = img.height - 2 * b;
            st.skip_rows += b;
        }
        if img.dims == 3 {
            inner.depth = img.depth - 2 * b;
            st.skip_images += b;
            if st.image_height <= 0 {
                st.image_height = img.height;
            }
        }
        if inner.width < 0 || inner.height < 0 || inner.depth < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let data = upload::unpack_image(src, &inner, &st, base)?;
        let stencil = match internal {
            GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => Some(upload::depth_stencil::unpack_stencil(src, &inner, &st)?),
            _ => None,
        };
        TexImage {
            width: inner.width,
            height: inner.height,
            depth: inner.depth,
            border: b,
            internal_format: super::format::stored_internal_format(internal, img.dims),
            base,
            data,
            blocks: Vec::new(),
            stencil,
            srgb: super::format::is_srgb(internal),
        }
        .compressed()
    }

    /// An image of `img`'s size (border included, as for [`TexImage::from_client`]) whose
    /// texels are what a client image of zeros gives: the undefined contents of glTexImage
    /// with a NULL pointer, made without unpacking a buffer of zeros (a 512^3 texture's would
    /// be 512 MB).
    pub fn zeroed(img: &ClientImage, internal: GLenum, border: i32) -> Result<TexImage, GLenum> {
        let base = base_format(internal).ok_or(GL_INVALID_VALUE)?;
        let b = border.max(0);
        // One group of the client's format and type (a bitmap's as bytes: both are index 0).
        let ty = if img.ty == GL_BITMAP { GL_UNSIGNED_BYTE } else { img.ty };
        let one = ClientImage { width: 1, height: 1, depth: 1, ty, ..*img };
        let st = PixelStore { alignment: 1, ..PixelStore::default() };
        let zeros = vec![0u8; upload::client_extent(&one, &st)?];
        let word = upload::unpack_image(&zeros, &one, &st, base)?[0];
        let (w, h, d) = (
            img.width - 2 * b,
            if img.dims >= 2 { img.height - 2 * b } else { img.height },
            if img.dims == 3 { img.depth - 2 * b } else { img.depth },
        );
        if w < 0 || h < 0 || d < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let n = (w as usize).checked_mul(h as usize).and_then(|x| x.checked_mul(d as usize)).ok_or(GL_OUT_OF_MEMORY)?;
        let mut data = upload::alloc_texels(n)?;
        data.resize(n, word);
        let stencil = match internal {
            GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => {
                let mut s = Vec::new();
                s.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
                s.resize(n, 0u8);
                Some(s)
            }
            _ => None,
        };
        TexImage {
            width: w,
            height: h,
            depth: d,
            border: b,
            internal_format: super::format::stored_internal_format(internal, img.dims),
            base,
            data,
            blocks: Vec::new(),
            stencil,
            srgb: super::format::is_srgb(internal),
        }
        .compressed()
    }

    /// The S3TC format of a compressed image (its internal format names it).
    #[inline]
    pub fn dxt(&self) -> Option<Dxt> {
        Dxt::from_enum(self.internal_format)
    }

    /// An image whose internal format is an S3TC one, made from uncompressed texels: encode
    /// them into blocks and replace them by the blocks' decoding, so sampling sees what
    /// glGetCompressedTexImage returns (as Mesa, which stores only the blocks). Other images
    /// are returned unchanged.
    pub fn compressed(mut self) -> Result<TexImage, GLenum> {
        if let Some(fmt) = self.dxt() {
            let (w, h, d) = (self.width as usize, self.height as usize, self.depth as usize);
            self.blocks = super::s3tc::encode_image(fmt, &self.data, w, h, d)?;
            super::s3tc::decode_region(fmt, &self.blocks, &mut self.data, [w, h, d], [0; 3], [w, h, d]);
        }
        Ok(self)
    }

    /// After texels of the region at `off` of size `size` changed in a compressed image:
    /// re-encode the blocks covering it and decode them back (offsets are block-aligned and
    /// the region ends at a block boundary or the image edge: the sub-image checks require
    /// it). Nothing for an uncompressed image.
    pub fn recompress_region(&mut self, off: [usize; 3], size: [usize; 3]) {
        let Some(fmt) = self.dxt() else { return };
        if size.contains(&0) || self.blocks.is_empty() {
            return;
        }
        let dims = [self.width as usize, self.height as usize, self.depth as usize];
        super::s3tc::encode_region(fmt, &self.data, &mut self.blocks, dims, off, size);
        super::s3tc::decode_region(fmt, &self.blocks, &mut self.data, dims, off, size);
    }

    /// The stored word at (x, y, z), which must be inside the image.
    #[inline]
    pub fn texel(&self, x: usize, y: usize, z: usize) -> u32 {
        self.data[(z * self.height as usize + y) * self.width as usize + x]
    }

    fn is_empty(&self) -> bool {
        self.width <= 0 || self.height <= 0 || self.depth <= 0
    }
}

/// A texture object (3.8.12): its images and parameters. Targets are GL_TEXTURE_1D, _2D, _3D
/// and _CUBE_MAP.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureObject {
    pub target: GLenum,
    /// `faces[face][level]`: one face, or six for a cube map (in [`cube_face`] order), of
    /// [`MAX_LEVELS`] levels each.
    pub faces: Vec<Vec<Option<TexImage>>>,
    pub min_filter: GLenum,
    pub mag_filter: GLenum,
    pub wrap_s: GLenum,
    pub wrap_t: GLenum,
    pub wrap_r: GLenum,
    /// Clamped to [0, 1] when specified.
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub lod_bias: f32,
    pub priority: f32,
    pub generate_mipmap: bool,
    /// GL_NONE or GL_COMPARE_R_TO_TEXTURE.
    pub compare_mode: GLenum,
    pub compare_func: GLenum,
    /// GL_LUMINANCE, GL_INTENSITY or GL_ALPHA.
    pub depth_texture_mode: GLenum,
    /// EXT_texture_swizzle: the source of each of R, G, B, A (GL_RED, GL_GREEN, GL_BLUE,
    /// GL_ALPHA, GL_ZERO or GL_ONE), applied to the expanded texel (`texture::sample`).
    pub swizzle: [GLenum; 4],
    /// EXT_texture_filter_anisotropic: GL_TEXTURE_MAX_ANISOTROPY_EXT, in [1, MAX_ANISOTROPY]
    /// (glTexParameter clamps above, as Mesa). 1 samples isotropically.
    pub max_anisotropy: f32,
    /// OES_draw_texture (ES contexts): GL_TEXTURE_CROP_RECT_OES, (Ucr, Vcr, Wcr, Hcr).
    pub crop_rect: [i32; 4],
}

/// The swizzle that changes nothing (the initial one).
pub const SWIZZLE_IDENTITY: [GLenum; 4] = [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA];

impl TextureObject {
    /// Take the values glTexParameter sets from `o` (glPopAttrib), leaving the images. The
    /// pattern names every field, so that a new one has to be sorted in here.
    pub fn copy_params(&mut self, o: &TextureObject) {
        let TextureObject {
            target: _,
            faces: _,
            min_filter,
            mag_filter,
            wrap_s,
            wrap_t,
            wrap_r,
            border_color,
            min_lod,
            max_lod,
            base_level,
            max_level,
            lod_bias,
            priority,
            generate_mipmap,
            compare_mode,
            compare_func,
            depth_texture_mode,
            swizzle,
            max_anisotropy,
            crop_rect,
        } = o;
        self.min_filter = *min_filter;
        self.mag_filter = *mag_filter;
        self.wrap_s = *wrap_s;
        self.wrap_t = *wrap_t;
        self.wrap_r = *wrap_r;
        self.border_color = *border_color;
        self.min_lod = *min_lod;
        self.max_lod = *max_lod;
        self.base_level = *base_level;
        self.max_level = *max_level;
        self.lod_bias = *lod_bias;
        self.priority = *priority;
        self.generate_mipmap = *generate_mipmap;
        self.compare_mode = *compare_mode;
        self.compare_func = *compare_func;
        self.depth_texture_mode = *depth_texture_mode;
        self.swizzle = *swizzle;
        self.max_anisotropy = *max_anisotropy;
        self.crop_rect = *crop_rect;
    }

    /// Bytes of texel storage in all its images.
    pub fn bytes(&self) -> usize {
        self.faces.iter().flatten().flatten().map(|i| i.data.len() * std::mem::size_of::<u32>()).sum()
    }

    /// A new object with the initial state of table 6.16/6.17.
    pub fn new(target: GLenum) -> TextureObject {
        let nfaces = if target == GL_TEXTURE_CUBE_MAP { 6 } else { 1 };
        // Rectangle textures start with LINEAR minification and CLAMP_TO_EDGE, the only
        // kinds of filter and wrap they have besides NEAREST, CLAMP and CLAMP_TO_BORDER.
        let rect = target == GL_TEXTURE_RECTANGLE_ARB;
        let wrap = if rect { GL_CLAMP_TO_EDGE } else { GL_REPEAT };
        TextureObject {
            target,
            faces: vec![vec![None; MAX_LEVELS]; nfaces],
            min_filter: if rect { GL_LINEAR } else { GL_NEAREST_MIPMAP_LINEAR },
            mag_filter: GL_LINEAR,
            wrap_s: wrap,
            wrap_t: wrap,
            wrap_r: wrap,
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            priority: 1.0,
            generate_mipmap: false,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
            depth_texture_mode: GL_LUMINANCE,
            swizzle: SWIZZLE_IDENTITY,
            max_anisotropy: 1.0,
            crop_rect: [0; 4],
        }
    }

    /// The image of `face` at `level`, if specified.
    #[inline]
    pub fn image(&self, face: usize, level: i32) -> Option<&TexImage> {
        self.faces.get(face)?.get(usize::try_from(level).ok()?)?.as_ref()
    }

    /// Store (or with None remove) an image; out-of-range face or level is ignored.
    pub fn set_image(&mut self, face: usize, level: i32, img: Option<TexImage>) {
        if let Some(slot) = self.faces.get_mut(face).and_then(|f| f.get_mut(usize::try_from(level).ok()?)) {
            *slot = img;
        }
    }

    /// The minification filter needs a mipmap chain.
    pub fn uses_mipmaps(&self) -> bool {
        !matches!(self.min_filter, GL_NEAREST | GL_LINEAR)
    }

    /// q of 3.8.10: the last level a mipmapped lookup may use, min(p, level_max) with
    /// p = floor(log2(max size of level_base)) + level_base, also capped at MAX_LEVELS - 1.
    /// None without a base image.
    pub fn max_used_level(&self, face: usize) -> Option<i32> {
        let b = self.image(face, self.base_level)?;
        let p = log2_floor(b.width.max(b.height).max(b.depth)) + self.base_level;
        Some(p.min(self.max_level).min(MAX_LEVELS as i32 - 1))
    }

    /// The base format the texture environment sees: the base level's, with a depth texture
    /// acting as its DEPTH_TEXTURE_MODE. None without a base image.
    pub fn env_base(&self) -> Option<Base> {
        Some(self.image(0, self.base_level)?.base.for_depth_mode(self.depth_texture_mode))
    }

    fn face_mipmap_complete(&self, face: usize) -> bool {
        let Some(b) = self.image(face, self.base_level) else { return false };
        if !self.uses_mipmaps() {
            return true;
        }
        if self.max_level < self.base_level {
            return false;
        }
        let q = self.max_used_level(face).unwrap_or(-1);
        (self.base_level + 1..=q).all(|lvl| {
            let k = lvl - self.base_level;
            let want = |n: i32| (n >> k).max(1);
            self.image(face, lvl).is_some_and(|m| {
                m.width == want(b.width)
                    && m.height == want(b.height)
                    && m.depth == want(b.depth)
                    && m.border == b.border
                    && m.internal_format == b.internal_format
            })
        })
    }

    /// Texture completeness (3.8.10): a base image of nonzero size at level_base
    /// (0 <= level_base < MAX_LEVELS); with a mipmapping min filter also level_base <=
    /// level_max and every level up to q present with the halved sizes, the same border and
    /// internalformat; for a cube map all six base images square, of one size and
    /// internalformat (cube complete), and each face mipmap complete as above. An incomplete
    /// texture disables its unit.
    pub fn is_complete(&self) -> bool {
        let Some(b) = self.image(0, self.base_level) else { return false };
        if b.is_empty() {
            return false;
        }
        if self.faces.len() == 6 {
            let cube = (0..6).all(|f| {
                self.image(f, self.base_level).is_some_and(|m| {
                    m.width == b.width
                        && m.height == b.height
                        && m.width == m.height
                        && m.border == b.border
                        && m.internal_format == b.internal_format
                })
            });
            return cube && (0..6).all(|f| self.face_mipmap_complete(f));
        }
        self.face_mipmap_complete(0)
    }

    /// Automatic mipmap generation (GL_GENERATE_MIPMAP, 3.8.8): derive levels from_level + 1
    /// through q (as [`Self::max_used_level`] computes it from `from_level`) of every face that
    /// has an image at `from_level`, each texel the box-filtered average of the 2x2(x2) block
    /// below it (a dimension of size 1 is not halved; the last row/column of an odd size is
    /// dropped, its neighbour block still covering 2 texels). Colors average per 8-bit
    /// component, rounded to nearest; depth averages as f32. GL_OUT_OF_MEMORY if a level
    /// cannot be allocated (earlier levels stay generated).
    pub fn generate_mipmaps(&mut self, from_level: i32) -> Result<(), GLenum> {
        if self.target == GL_TEXTURE_RECTANGLE_ARB {
            // No mipmaps (ARB_texture_rectangle): GENERATE_MIPMAP has nothing to make.
            return Ok(());
        }
        for face in 0..self.faces.len() {
            let Some(src) = self.image(face, from_level) else { continue };
            let p = log2_floor(src.width.max(src.height).max(src.depth)) + from_level;
            let q = p.min(self.max_level).min(MAX_LEVELS as i32 - 1);
            for lvl in from_level + 1..=q {
                let src = self.image(face, lvl - 1).expect("generated in order");
                if src.is_empty() {
                    break;
                }
                let next = downsample(src)?;
                self.set_image(face, lvl, Some(next));
            }
        }
        Ok(())
    }
}

/// One box-filtered level below `src`.
fn downsample(src: &TexImage) -> Result<TexImage, GLenum> {
    let half = |n: i32| (n / 2).max(1);
    let (w, h, d) = (half(src.width), half(src.height), half(src.depth));
    let mut data = alloc_texels(w as usize * h as usize * d as usize)?;
    let taps = |n: i32| if n > 1 { 2 } else { 1 };
    let (tx, ty, tz) = (taps(src.width), taps(src.height), taps(src.depth));
    let count = (tx * ty * tz) as u32;
    // EXT_texture_sRGB, as Mesa 22.3 llvmpipe generates (measured on a random 64x64 image):
    // an uncompressed sRGB/sRGB_ALPHA image averages decoded R, G, B and re-encodes the mean
    // (rounded to nearest; Mesa matches this on 90% of texels, the rest within 1), alpha as
    // other colors; an sluminance image (a format llvmpipe cannot render to, so Mesa's
    // software path does it) averages the stored bytes truncating (Mesa: identical on all
    // texels); compressed sRGB images average the stored bytes as the linear ones (Mesa's
    // decompress-average-recompress path does not decode).
    let linear_mean = src.srgb && src.dxt().is_none() && matches!(src.base, Base::Rgb | Base::Rgba);
    let truncate = src.srgb && matches!(src.base, Base::Luminance | Base::LuminanceAlpha);
    let table: &[f32; 256] = &super::format::SRGB_TO_LINEAR;
    for z in 0..d as usize {
        for y in 0..h as usize {
            for x in 0..w as usize {
                let mut sum = [0u32; 4];
                let mut dsum = 0.0f32;
                let mut lsum = [0.0f64; 3];
                for dz in 0..tz {
                    for dy in 0..ty {
                        for dx in 0..tx {
                            let t = src.texel(x * tx + dx, y * ty + dy, z * tz + dz);
                            if src.base == Base::Depth {
                                dsum += f32::from_bits(t);
                            } else {
                                for (s, b) in sum.iter_mut().zip(t.to_le_bytes()) {
                                    *s += b as u32;
                                }
                                if linear_mean {
                                    for (l, b) in lsum.iter_mut().zip(t.to_le_bytes()) {
                                        *l += table[b as usize] as f64;
                                    }
                                }
                            }
                        }
                    }
                }
                data.push(if src.base == Base::Depth {
                    (dsum / count as f32).to_bits()
                } else if linear_mean {
                    let mut b = sum.map(|s| ((s + count / 2) / count) as u8);
                    for (b, l) in b.iter_mut().zip(lsum) {
                        let e = super::format::linear_to_srgb_f64(l / count as f64);
                        *b = (e.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
                    }
                    u32::from_le_bytes(b)
                } else if truncate {
                    u32::from_le_bytes(sum.map(|s| (s / count) as u8))
                } else {
                    u32::from_le_bytes(sum.map(|s| ((s + count / 2) / count) as u8))
                });
            }
        }
    }
    TexImage {
        width: w,
        height: h,
        depth: d,
        border: src.border,
        internal_format: src.internal_format,
        base: src.base,
        data,
        blocks: Vec::new(),
        srgb: src.srgb,
        // A depth/stencil image's stencil indices are not averaged: each texel takes the
        // first of its block (GL leaves the generated stencil of such images undefined).
        stencil: src.stencil.as_ref().map(|s| {
            let (sw, sh) = (src.width as usize, src.height as usize);
            let mut out = Vec::with_capacity(w as usize * h as usize * d as usize);
            for z in 0..d as usize {
                for y in 0..h as usize {
                    for x in 0..w as usize {
                        out.push(s[(z * tz * sh + y * ty) * sw + x * tx]);
                    }
                }
            }
            out
        }),
    }
    // A compressed level's mipmaps are compressed too (as Mesa's): encoded from the average.
    .compressed()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solid(w: i32, h: i32, d: i32, internal: GLenum, word: u32) -> TexImage {
        let base = base_format(internal).unwrap();
        TexImage {
            width: w,
            height: h,
            depth: d,
            border: 0,
            internal_format: internal,
            base,
            data: vec![word; (w * h * d) as usize],
            blocks: Vec::new(),
            stencil: None,
            srgb: crate::texture::format::is_srgb(internal),
        }
    }

    fn chain(obj: &mut TextureObject, face: usize, w: i32, h: i32, from: i32, to: i32) {
        for lvl in from..=to {
            let k = lvl - from;
            obj.set_image(face, lvl, Some(solid((w >> k).max(1), (h >> k).max(1), 1, GL_RGBA8, lvl as u32)));
        }
    }

    #[test]
    fn initial_state() {
        let o = TextureObject::new(GL_TEXTURE_2D);
        assert_eq!((o.min_filter, o.mag_filter), (GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR));
        assert_eq!((o.wrap_s, o.wrap_t, o.wrap_r), (GL_REPEAT, GL_REPEAT, GL_REPEAT));
        assert_eq!((o.min_lod, o.max_lod, o.base_level, o.max_level), (-1000.0, 1000.0, 0, 1000));
        assert_eq!((o.compare_mode, o.compare_func, o.depth_texture_mode), (GL_NONE, GL_LEQUAL, GL_LUMINANCE));
        assert_eq!((o.border_color, o.priority, o.lod_bias, o.generate_mipmap), ([0.0; 4], 1.0, 0.0, false));
        assert_eq!(o.faces.len(), 1);
        assert_eq!(TextureObject::new(GL_TEXTURE_CUBE_MAP).faces.len(), 6);
        assert!(!o.is_complete());
    }

    #[test]
    fn completeness() {
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        chain(&mut o, 0, 8, 4, 0, 3);
        assert!(o.is_complete());
        // Missing level -> incomplete for a mipmap filter, fine for LINEAR.
        o.set_image(0, 2, None);
        assert!(!o.is_complete());
        o.min_filter = GL_LINEAR;
        assert!(o.is_complete());
        o.min_filter = GL_LINEAR_MIPMAP_NEAREST;
        // MAX_LEVEL 1 makes levels above 1 irrelevant.
        o.max_level = 1;
        assert!(o.is_complete());
        o.max_level = 1000;
        // Wrong size at level 2.
        o.set_image(0, 2, Some(solid(2, 2, 1, GL_RGBA8, 0)));
        assert!(!o.is_complete());
        o.set_image(0, 2, Some(solid(2, 1, 1, GL_RGBA8, 0)));
        assert!(o.is_complete());
        // Different internalformat at a level.
        o.set_image(0, 3, Some(solid(1, 1, 1, GL_RGB8, 0)));
        assert!(!o.is_complete());
        o.set_image(0, 3, Some(solid(1, 1, 1, GL_RGBA8, 0)));
        // Base level 1..3 chain is complete; base > max is not.
        o.base_level = 1;
        assert!(o.is_complete());
        o.max_level = 0;
        assert!(!o.is_complete());
        o.max_level = 1000;
        o.base_level = 4;
        assert!(!o.is_complete());
        // Zero-sized base.
        let mut z = TextureObject::new(GL_TEXTURE_2D);
        z.min_filter = GL_NEAREST;
        z.set_image(0, 0, Some(solid(0, 4, 1, GL_RGBA8, 0)));
        assert!(!z.is_complete());
        // Non-power-of-two chain: 5x3 -> 2x1 -> 1x1.
        let mut n = TextureObject::new(GL_TEXTURE_2D);
        n.set_image(0, 0, Some(solid(5, 3, 1, GL_RGBA8, 0)));
        n.set_image(0, 1, Some(solid(2, 1, 1, GL_RGBA8, 0)));
        assert!(!n.is_complete());
        n.set_image(0, 2, Some(solid(1, 1, 1, GL_RGBA8, 0)));
        assert!(n.is_complete());
    }

    #[test]
    fn cube_completeness() {
        let mut o = TextureObject::new(GL_TEXTURE_CUBE_MAP);
        o.min_filter = GL_LINEAR;
        for f in 0..5 {
            o.set_image(f, 0, Some(solid(4, 4, 1, GL_RGBA8, 0)));
        }
        assert!(!o.is_complete(), "a face missing");
        o.set_image(5, 0, Some(solid(2, 2, 1, GL_RGBA8, 0)));
        assert!(!o.is_complete(), "a face of another size");
        o.set_image(5, 0, Some(solid(4, 4, 1, GL_RGBA8, 0)));
        assert!(o.is_complete());
        o.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!(!o.is_complete());
        for f in 0..6 {
            chain(&mut o, f, 4, 4, 0, 2);
        }
        assert!(o.is_complete());
        o.set_image(3, 1, None);
        assert!(!o.is_complete());
    }

    #[test]
    fn generate_box_filtered_mipmaps() {
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        // 4x2: R channel 0, 10, 20, 30 / 40, 50, 60, 71; A 255 except one texel 0.
        let r = [0u8, 10, 20, 30, 40, 50, 60, 71];
        let data: Vec<u32> =
            r.iter().enumerate().map(|(i, &v)| u32::from_le_bytes([v, 0, 0, if i == 0 { 0 } else { 255 }])).collect();
        o.set_image(0, 0, Some(TexImage { data, ..solid(4, 2, 1, GL_RGBA, 0) }));
        o.generate_mipmaps(0).unwrap();
        let l1 = o.image(0, 1).unwrap();
        assert_eq!((l1.width, l1.height), (2, 1));
        // (0+10+40+50)/4 = 25; (20+30+60+71)/4 = 45.25 -> 45; alpha (0+3*255)/4 = 191.25 -> 191.
        assert_eq!(l1.data[0].to_le_bytes(), [25, 0, 0, 191]);
        assert_eq!(l1.data[1].to_le_bytes(), [45, 0, 0, 255]);
        let l2 = o.image(0, 2).unwrap();
        assert_eq!((l2.width, l2.height), (1, 1));
        // (25 + 45) / 2 = 35; (191 + 255) / 2 = 223.
        assert_eq!(l2.data[0].to_le_bytes(), [35, 0, 0, 223]);
        assert!(o.image(0, 3).is_none());
        assert!(o.is_complete());
        // Depth averages as f32; max level limits the chain.
        let mut d = TextureObject::new(GL_TEXTURE_2D);
        d.max_level = 1;
        let words = [0.0f32, 0.5, 1.0, 0.25].map(f32::to_bits).to_vec();
        d.set_image(0, 0, Some(TexImage { data: words, ..solid(2, 2, 1, GL_DEPTH_COMPONENT, 0) }));
        d.generate_mipmaps(0).unwrap();
        assert_eq!(f32::from_bits(d.image(0, 1).unwrap().data[0]), 0.4375);
        assert!(d.image(0, 2).is_none());
    }

    #[test]
    fn srgb_mipmaps_average_decoded_colors() {
        // Two texels per 2x2 block of each color: level 1 is the encoded mean of the decoded
        // colors (f64 reference), alpha the rounded linear mean.
        let (a, b) = ([0u8, 10, 100, 0], [255u8, 128, 150, 255]);
        let words: Vec<u32> = (0..16).map(|i| u32::from_le_bytes(if i % 2 == 0 { a } else { b })).collect();
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        o.set_image(0, 0, Some(TexImage { data: words.clone(), ..solid(4, 4, 1, GL_SRGB8_ALPHA8_EXT, 0) }));
        o.generate_mipmaps(0).unwrap();
        let got = o.image(0, 1).unwrap().texel(0, 0, 0).to_le_bytes();
        let dec = |v: u8| crate::pixel::srgb::srgb_to_linear_f64(v as f64 / 255.0);
        for c in 0..3 {
            let want = crate::texture::format::linear_to_srgb_f64((dec(a[c]) + dec(b[c])) / 2.0);
            assert_eq!(got[c], (want * 255.0 + 0.5) as u8, "component {c}");
        }
        assert_eq!(got[3], 128);
        assert!(o.image(0, 1).unwrap().srgb);
        // Sluminance: the stored bytes' mean, truncated (Mesa's software path).
        let mut l = TextureObject::new(GL_TEXTURE_2D);
        l.set_image(0, 0, Some(TexImage { data: words, ..solid(4, 4, 1, GL_SLUMINANCE8_ALPHA8_EXT, 0) }));
        l.generate_mipmaps(0).unwrap();
        assert_eq!(l.image(0, 1).unwrap().texel(0, 0, 0).to_le_bytes(), [127, 69, 125, 127]);
    }

    #[test]
    fn tex_image_checks() {
        let im =
            |dims, w, h, d| ClientImage { dims, width: w, height: h, depth: d, format: GL_RGBA, ty: GL_UNSIGNED_BYTE };
        let ok = |t, lvl, b, i: &ClientImage| check_tex_image(t, lvl, GL_RGBA8, b, i);
        assert_eq!(ok(GL_TEXTURE_2D, 0, 0, &im(2, 4096, 4096, 1)), Ok(Base::Rgba));
        assert_eq!(ok(GL_TEXTURE_2D, 0, 1, &im(2, 4098, 3, 1)), Ok(Base::Rgba));
        assert_eq!(ok(GL_TEXTURE_2D, 0, 0, &im(2, 4097, 1, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(ok(GL_TEXTURE_2D, 0, 0, &im(2, 100, 30, 1)), Ok(Base::Rgba), "NPOT accepted");
        assert_eq!(ok(GL_TEXTURE_2D, 0, 0, &im(2, 0, 0, 1)), Ok(Base::Rgba));
        assert_eq!(ok(GL_TEXTURE_2D, 0, 0, &im(2, -1, 1, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(ok(GL_TEXTURE_2D, 0, 1, &im(2, 1, 4, 1)), Err(GL_INVALID_VALUE), "below 2*border");
        assert_eq!(ok(GL_TEXTURE_2D, 0, 2, &im(2, 4, 4, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(ok(GL_TEXTURE_2D, 12, 0, &im(2, 1, 1, 1)), Ok(Base::Rgba));
        assert_eq!(ok(GL_TEXTURE_2D, 13, 0, &im(2, 1, 1, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(ok(GL_TEXTURE_2D, -1, 0, &im(2, 1, 1, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(ok(GL_TEXTURE_2D, 3, 0, &im(2, 513, 1, 1)), Err(GL_INVALID_VALUE), "4096 >> 3 = 512");
        assert_eq!(ok(GL_TEXTURE_3D, 0, 0, &im(3, 512, 512, 512)), Ok(Base::Rgba));
        assert_eq!(ok(GL_TEXTURE_3D, 0, 0, &im(3, 4, 4, 513)), Err(GL_INVALID_VALUE));
        assert_eq!(ok(GL_TEXTURE_3D, 10, 0, &im(3, 1, 1, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(ok(GL_TEXTURE_1D, 0, 0, &im(1, 4096, 1, 1)), Ok(Base::Rgba));
        assert_eq!(ok(GL_TEXTURE_1D, 0, 0, &im(2, 16, 1, 1)), Err(GL_INVALID_ENUM), "1D target for 2D");
        assert_eq!(ok(GL_TEXTURE_CUBE_MAP, 0, 0, &im(2, 4, 4, 1)), Err(GL_INVALID_ENUM));
        assert_eq!(ok(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, 0, &im(2, 4, 4, 1)), Ok(Base::Rgba));
        assert_eq!(ok(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0, &im(2, 4, 8, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(check_tex_image(GL_TEXTURE_2D, 0, 5, 0, &im(2, 1, 1, 1)), Err(GL_INVALID_VALUE));
        assert_eq!(
            check_tex_image(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, &im(2, 1, 1, 1)),
            Err(GL_INVALID_OPERATION)
        );
        let depth = ClientImage { format: GL_DEPTH_COMPONENT, ty: GL_FLOAT, ..im(2, 1, 1, 1) };
        assert_eq!(check_tex_image(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, &depth), Ok(Base::Depth));
        let depth3 = ClientImage { dims: 3, ..depth };
        assert_eq!(check_tex_image(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 0, &depth3), Err(GL_INVALID_OPERATION));
        let packed = ClientImage { format: GL_RGB, ty: GL_UNSIGNED_INT_8_8_8_8, ..im(2, 1, 1, 1) };
        assert_eq!(check_tex_image(GL_TEXTURE_2D, 0, GL_RGBA, 0, &packed), Err(GL_INVALID_OPERATION));
    }

    /// A NULL glTexImage's image equals the one a client image of zeros gives, with and
    /// without a border, for color, luminance, packed, index and depth data.
    #[test]
    fn zeroed_equals_an_image_of_zeros() {
        let st = PixelStore { alignment: 1, ..PixelStore::default() };
        let cases = [
            (2, GL_RGB, GL_UNSIGNED_BYTE, GL_RGBA8),
            (2, GL_RGBA, GL_FLOAT, GL_INTENSITY8),
            (1, GL_LUMINANCE, GL_UNSIGNED_SHORT, GL_LUMINANCE_ALPHA),
            (3, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, GL_RGB5),
            (2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, GL_RGBA),
            (2, GL_DEPTH_COMPONENT, GL_FLOAT, GL_DEPTH_COMPONENT24),
        ];
        for (dims, format, ty, internal) in cases {
            for border in [0, 1] {
                let im = ClientImage {
                    dims,
                    width: 5 + 2 * border,
                    height: if dims >= 2 { 3 + 2 * border } else { 1 },
                    depth: if dims == 3 { 2 + 2 * border } else { 1 },
                    format,
                    ty,
                };
                let zeros = vec![0u8; upload::client_extent(&im, &st).unwrap()];
                let want = TexImage::from_client(&zeros, &im, &st, internal, border).unwrap();
                assert_eq!(TexImage::zeroed(&im, internal, border).unwrap(), want, "{format:#x} {ty:#x} {border}");
            }
        }
    }

    #[test]
    fn border_is_stripped_on_upload() {
        // 4x3 luminance image with a border: the inner 2x1 texels are bytes 5 and 6.
        let src: Vec<u8> = (0..12).collect();
        let im = ClientImage { dims: 2, width: 4, height: 3, depth: 1, format: GL_LUMINANCE, ty: GL_UNSIGNED_BYTE };
        let st = PixelStore { alignment: 1, ..PixelStore::default() };
        let t = TexImage::from_client(&src, &im, &st, GL_LUMINANCE8, 1).unwrap();
        assert_eq!((t.width, t.height, t.depth, t.border), (2, 1, 1, 1));
        assert_eq!(t.data.iter().map(|w| w.to_le_bytes()[0]).collect::<Vec<_>>(), [5, 6]);
        // 1D: only the width has a border.
        let im = ClientImage { dims: 1, width: 4, height: 1, ..im };
        let t = TexImage::from_client(&src, &im, &st, GL_LUMINANCE8, 1).unwrap();
        assert_eq!((t.width, t.height), (2, 1));
        assert_eq!(t.data.iter().map(|w| w.to_le_bytes()[0]).collect::<Vec<_>>(), [1, 2]);
        // 3D: 3x3x3 with a border leaves texel (1,1,1) = byte 13.
        let src: Vec<u8> = (0..27).collect();
        let im = ClientImage { dims: 3, width: 3, height: 3, depth: 3, format: GL_LUMINANCE, ty: GL_UNSIGNED_BYTE };
        let t = TexImage::from_client(&src, &im, &st, GL_LUMINANCE, 1).unwrap();
        assert_eq!(t.data.len(), 1);
        assert_eq!(t.data[0].to_le_bytes()[0], 13);
    }
}
