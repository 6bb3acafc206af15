//! Framebuffer and renderbuffer objects (EXT_framebuffer_object, ARB_framebuffer_object as
//! Mesa offers it in compatibility contexts, EXT_framebuffer_blit's separate draw and read
//! bindings, EXT_packed_depth_stencil's DEPTH_STENCIL images).
//!
//! Objects live in a namespace ([`FboTable`]) that contexts sharing display lists share, as
//! Mesa shares both kinds of object (ARB_framebuffer_object says framebuffer objects made by
//! its own commands are not shared; Mesa makes no difference, and neither does this).
//!
//! **Drawing into a framebuffer object** uses the same renderer and tile pipeline as the
//! window: while an object is bound for drawing, the context's `renderer` is one made for it
//! (the window's is parked in [`FboState::window`]), over a [`Framebuffer`] whose buffers are
//! the attached images' storage. A renderbuffer of the framebuffer's size is drawn into in
//! place (its storage is reference counted, like a GLX drawable's). A texture image is
//! copied into storage of the framebuffer's layout when the framebuffer is made
//! ([`Context::fbo_rebuild`]) and copied back into the texture object when drawing into it
//! stops or the texture is next used through the texture API ([`Context::fbo_sync`]: at
//! every binding change, attachment change, glDrawBuffer/glReadBuffer change, glFlush,
//! glFinish, and before a texture command touches an attached texture). Why copies rather
//! than drawing into the texels: a texture object is shared with the draws recorded before
//! (copy on write, `context::texture`), and a texture may be sampled while one of its images
//! is drawn into (another level, face or slice: allowed; the same image: a feedback loop with
//! undefined results, but never a data race). With separate storage the raster threads never
//! write memory a texture sampler reads, and sampling, mipmap completeness and copy on write
//! stay as they were; the cost is one copy of each attached image per binding (a 512 x 512
//! RGBA image is 1 MiB, tens of microseconds), nothing per draw or per pixel.
//!
//! Every renderer drawing into a namespace's images shares one side of the raster pool
//! (`FboTable::owner`), so that segments of two contexts drawing into one renderbuffer are
//! ordered, and exclusive access (reads, copies) waits for all of them.

use super::texture::TextureTable;
use super::{Context, MAX_SIZE};
use crate::framebuffer::attach;
use crate::framebuffer::shared::FbShare;
use crate::framebuffer::PixelBuf;
use crate::framebuffer::{color_storage, ColorBuffer, ColorData, ColorKind, ColorTarget, DepthData, Framebuffer};
use crate::gl::*;
use crate::raster::workers::{self, Owner};
use crate::raster::Renderer;
use crate::texture::format::Base;
use crate::texture::object::{cube_face, max_size, TexImage, TextureObject};
use std::collections::{BTreeSet, HashMap};
use std::sync::{Arc, Mutex, MutexGuard};

/// GL_MAX_COLOR_ATTACHMENTS (as Mesa). One of them is drawn at a time: there is no
/// glDrawBuffers (GL_MAX_DRAW_BUFFERS is 1).
pub const MAX_COLOR_ATTACHMENTS: usize = 8;
/// GL_MAX_RENDERBUFFER_SIZE: the largest drawable.
pub const MAX_RENDERBUFFER_SIZE: i32 = MAX_SIZE;
/// GL_MAX_SAMPLES: 4, as llvmpipe; a request of 1 to 4 samples gets 4 (as there).
pub const MAX_SAMPLES: i32 = crate::fragment::multisample::MAX_SAMPLES as i32;

/// What an image can be attached as, with the storage it gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Renderable {
    /// A color image stored in 8-bit channels of `kind`; `channels` are the components the
    /// format has (R for luminance and intensity, A for alpha), the only ones drawing writes.
    Color { kind: ColorKind, channels: [bool; 4] },
    /// A depth image of 16, 24 or 32 bits.
    Depth(u32),
    /// An 8-bit stencil image.
    Stencil,
    /// DEPTH_STENCIL: a depth image of these bits and an 8-bit stencil image.
    DepthStencil(u32),
}

impl Renderable {
    pub fn has_color(self) -> bool {
        matches!(self, Renderable::Color { .. })
    }
    pub fn depth_bits(self) -> u32 {
        match self {
            Renderable::Depth(b) | Renderable::DepthStencil(b) => b,
            _ => 0,
        }
    }
    pub fn has_stencil(self) -> bool {
        matches!(self, Renderable::Stencil | Renderable::DepthStencil(_))
    }
    /// GL_*_SIZE of R, G, B, A: 8 bits for each component written.
    pub fn color_bits(self) -> [i32; 4] {
        match self {
            Renderable::Color { kind, channels } => {
                let k = kind.bits();
                [0, 1, 2, 3].map(|c| if channels[c] { k[c].max(if c == 3 { 0 } else { 8 }) } else { 0 })
            }
            _ => [0; 4],
        }
    }
}

const ALL: [bool; 4] = [true; 4];

/// The storage a color base format renders into: RGBA8 words in the texture store's layout
/// (`texture::format`: L and I in R, A in A, the other slots 0, a missing alpha 1), drawn
/// through a write mask of the components the format has.
fn color_of_base(base: Base) -> Option<Renderable> {
    let c = |kind, channels| Some(Renderable::Color { kind, channels });
    match base {
        Base::Rgba => c(ColorKind::Rgba8, ALL),
        Base::Rgb => c(ColorKind::Rgb8, ALL),
        Base::Alpha => c(ColorKind::Rgba8, [false, false, false, true]),
        Base::Luminance | Base::Intensity => c(ColorKind::Rgb8, [true, false, false, false]),
        Base::LuminanceAlpha => c(ColorKind::Rgba8, [true, false, false, true]),
        Base::Depth => None,
    }
}

/// Depth bits of a depth internal format: the sized ones as asked, unsized 24 (as Mesa).
fn depth_bits_of(internal: GLenum) -> u32 {
    match internal {
        GL_DEPTH_COMPONENT16 => 16,
        GL_DEPTH_COMPONENT32 => 32,
        _ => 24,
    }
}

/// The storage of a glRenderbufferStorage internal format, None if it is not color-,
/// depth- or stencil-renderable (4.4.4; ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY
/// formats are color-renderable in compatibility contexts, as in Mesa).
pub fn renderbuffer_format(internal: GLenum) -> Option<Renderable> {
    use crate::texture::format::base_format;
    match internal {
        GL_STENCIL_INDEX | GL_STENCIL_INDEX1 | GL_STENCIL_INDEX4 | GL_STENCIL_INDEX8 | GL_STENCIL_INDEX16 => {
            Some(Renderable::Stencil)
        }
        GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => Some(Renderable::DepthStencil(24)),
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => {
            Some(Renderable::Depth(depth_bits_of(internal)))
        }
        // Component counts and compressed formats are not renderbuffer formats.
        1..=4 => None,
        GL_COMPRESSED_ALPHA
        | GL_COMPRESSED_LUMINANCE
        | GL_COMPRESSED_LUMINANCE_ALPHA
        | GL_COMPRESSED_INTENSITY
        | GL_COMPRESSED_RGB
        | GL_COMPRESSED_RGBA => None,
        f if crate::texture::s3tc::Dxt::from_enum(f).is_some() => None,
        // EXT_texture_sRGB: the four sRGB(_ALPHA) formats are color-renderable (Mesa's
        // _mesa_base_fbo_format), the sluminance and compressed ones are not.
        f if crate::texture::format::is_srgb(f) && !srgb_renderable(f) => None,
        f => color_of_base(base_format(f)?),
    }
}

/// The sRGB internal formats an FBO can render to (without EXT_framebuffer_sRGB, values are
/// written unconverted, as GL 2.1 specifies for FRAMEBUFFER_SRGB disabled).
fn srgb_renderable(internal: GLenum) -> bool {
    matches!(internal, GL_SRGB_EXT | GL_SRGB8_EXT | GL_SRGB_ALPHA_EXT | GL_SRGB8_ALPHA8_EXT)
}

/// How a texture image can be attached (None: not renderable, e.g. a generic compressed
/// internal format).
pub fn texture_renderable(img: &TexImage) -> Option<Renderable> {
    if matches!(
        img.internal_format,
        GL_COMPRESSED_ALPHA
            | GL_COMPRESSED_LUMINANCE
            | GL_COMPRESSED_LUMINANCE_ALPHA
            | GL_COMPRESSED_INTENSITY
            | GL_COMPRESSED_RGB
            | GL_COMPRESSED_RGBA
    ) || img.dxt().is_some()
        || (img.srgb && !srgb_renderable(img.internal_format))
    {
        // Compressed images are not color-renderable (FRAMEBUFFER_INCOMPLETE_ATTACHMENT, as Mesa).
        return None;
    }
    match img.base {
        Base::Depth if is_depth_stencil_format(img.internal_format) => {
            Some(Renderable::DepthStencil(depth_bits_of(img.internal_format)))
        }
        Base::Depth => Some(Renderable::Depth(depth_bits_of(img.internal_format))),
        b => color_of_base(b),
    }
}

/// EXT_packed_depth_stencil's internal formats.
pub fn is_depth_stencil_format(internal: GLenum) -> bool {
    matches!(internal, GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8)
}

/// A renderbuffer object (4.4.2.1): its format, size and image.
pub struct Renderbuffer {
    /// GL_RENDERBUFFER_INTERNAL_FORMAT (initially GL_RGBA).
    pub internal_format: GLenum,
    pub width: i32,
    pub height: i32,
    /// None until storage is given (and for a 0 x 0 one).
    pub renderable: Option<Renderable>,
    pub color: Option<PixelBuf<u32>>,
    pub depth: Option<DepthData>,
    pub stencil: Option<PixelBuf<u8>>,
    /// GL_RENDERBUFFER_SAMPLES: 0, or the sample planes the storage holds one after another
    /// (`Framebuffer::samples`).
    pub samples: i32,
}

impl Default for Renderbuffer {
    fn default() -> Self {
        Renderbuffer {
            internal_format: GL_RGBA,
            width: 0,
            height: 0,
            renderable: None,
            color: None,
            depth: None,
            stencil: None,
            samples: 0,
        }
    }
}

impl Renderbuffer {
    /// glRenderbufferStorage: new zeroed storage (the contents are undefined in GL; Mesa's
    /// llvmpipe gives zeros too). Err(GL_OUT_OF_MEMORY) leaves the object unchanged.
    /// `samples` > 0 gives that many sample planes.
    pub fn storage(
        &mut self,
        internal: GLenum,
        r: Renderable,
        width: i32,
        height: i32,
        samples: i32,
    ) -> Result<(), GLenum> {
        let n = (width as usize * height as usize).checked_mul(samples.max(1) as usize).ok_or(GL_OUT_OF_MEMORY)?;
        let oom = GL_OUT_OF_MEMORY;
        let (mut color, mut depth, mut stencil) = (None, None, None);
        if n > 0 {
            match r {
                Renderable::Color { kind, .. } => {
                    // A format without alpha keeps alpha at 1, as its texture store does.
                    let init = if kind == ColorKind::Rgb8 { 0xFF00_0000u32 } else { 0 };
                    color = Some(PixelBuf::try_new(n, init).ok_or(oom)?);
                }
                Renderable::Depth(b) => depth = Some(DepthData::new(b, n).ok_or(oom)?),
                Renderable::Stencil => stencil = Some(PixelBuf::try_new(n, 0u8).ok_or(oom)?),
                Renderable::DepthStencil(b) => {
                    depth = Some(DepthData::new(b, n).ok_or(oom)?);
                    stencil = Some(PixelBuf::try_new(n, 0u8).ok_or(oom)?);
                }
            }
        }
        *self = Renderbuffer {
            internal_format: internal,
            width,
            height,
            renderable: Some(r),
            color,
            depth,
            stencil,
            samples,
        };
        Ok(())
    }
}

pub type RbRef = Arc<Mutex<Renderbuffer>>;

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// A texture image attached to a framebuffer object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TexAttach {
    /// The texture's name (what GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME reports).
    pub name: u32,
    /// Set when the texture's name was deleted while attached here: the object lives on in
    /// [`FboTable::orphans`] under this key (4.4.2.3: the image is not detached from
    /// framebuffers other than the bound ones).
    pub orphan: Option<u32>,
    /// The textarget (a cube face for cube maps).
    pub textarget: GLenum,
    pub face: usize,
    pub level: i32,
    /// The slice of a 3D texture (0 otherwise).
    pub layer: i32,
}

/// One attachment point's state (table 6.nnn).
#[derive(Clone, Default)]
pub enum Attachment {
    #[default]
    None,
    Renderbuffer(u32, RbRef),
    Texture(TexAttach),
}

impl Attachment {
    pub fn is_none(&self) -> bool {
        matches!(self, Attachment::None)
    }
}

/// A framebuffer object: its attachment points and its draw and read buffers (which are
/// framebuffer state: binding the object makes them GL_DRAW_BUFFER and GL_READ_BUFFER).
#[derive(Clone)]
pub struct FramebufferObject {
    pub color: [Attachment; MAX_COLOR_ATTACHMENTS],
    pub depth: Attachment,
    pub stencil: Attachment,
    pub draw_buffer: GLenum,
    pub read_buffer: GLenum,
}

impl Default for FramebufferObject {
    fn default() -> Self {
        FramebufferObject {
            color: Default::default(),
            depth: Attachment::None,
            stencil: Attachment::None,
            draw_buffer: GL_COLOR_ATTACHMENT0,
            read_buffer: GL_COLOR_ATTACHMENT0,
        }
    }
}

/// An attachment point of a framebuffer object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Point {
    Color(usize),
    Depth,
    Stencil,
}

impl FramebufferObject {
    pub fn point(&self, p: Point) -> &Attachment {
        match p {
            Point::Color(i) => &self.color[i],
            Point::Depth => &self.depth,
            Point::Stencil => &self.stencil,
        }
    }

    pub fn point_mut(&mut self, p: Point) -> &mut Attachment {
        match p {
            Point::Color(i) => &mut self.color[i],
            Point::Depth => &mut self.depth,
            Point::Stencil => &mut self.stencil,
        }
    }

    fn points(&self) -> impl Iterator<Item = (Point, &Attachment)> {
        (0..MAX_COLOR_ATTACHMENTS).map(Point::Color).chain([Point::Depth, Point::Stencil]).map(|p| (p, self.point(p)))
    }

    /// Whether an image of texture `name` (not orphaned) is attached.
    pub fn attaches_texture(&self, name: u32) -> bool {
        self.points().any(|(_, a)| matches!(a, Attachment::Texture(t) if t.name == name && t.orphan.is_none()))
    }
}

/// The color attachment a draw or read buffer names (None for GL_NONE or another value).
pub fn color_index(buffer: GLenum) -> Option<usize> {
    let i = buffer.wrapping_sub(GL_COLOR_ATTACHMENT0) as usize;
    (i < MAX_COLOR_ATTACHMENTS).then_some(i)
}

/// The framebuffer and renderbuffer objects of one namespace.
#[derive(Default)]
pub struct FboTable {
    pub fbos: HashMap<u32, FramebufferObject>,
    /// Names from glGenFramebuffers not deleted since (objects or not yet).
    fbo_names: BTreeSet<u32>,
    last_fbo: u32,
    pub rbs: HashMap<u32, RbRef>,
    rb_names: BTreeSet<u32>,
    last_rb: u32,
    /// Texture objects whose names were deleted while attached to a framebuffer object that
    /// was not bound (see [`TexAttach::orphan`]).
    pub orphans: HashMap<u32, Arc<TextureObject>>,
    last_orphan: u32,
    /// The raster pool's side of every renderer drawing into this namespace's images.
    pub(crate) owner: Arc<Owner>,
}

impl FboTable {
    pub fn gen_framebuffers(&mut self, n: usize) -> Vec<u32> {
        let fbos = &self.fbos;
        super::gen_names(&mut self.fbo_names, &mut self.last_fbo, n, |k| fbos.contains_key(&k))
    }

    pub fn gen_renderbuffers(&mut self, n: usize) -> Vec<u32> {
        let rbs = &self.rbs;
        super::gen_names(&mut self.rb_names, &mut self.last_rb, n, |k| rbs.contains_key(&k))
    }

    /// The renderbuffer `name`, made if it does not exist (glBindRenderbuffer).
    pub fn renderbuffer_or_new(&mut self, name: u32) -> RbRef {
        self.rb_names.insert(name);
        self.rbs.entry(name).or_default().clone()
    }

    /// The framebuffer object `name`, made if it does not exist (glBindFramebuffer).
    pub fn framebuffer_or_new(&mut self, name: u32) -> &mut FramebufferObject {
        self.fbo_names.insert(name);
        self.fbos.entry(name).or_default()
    }

    pub fn delete_framebuffer(&mut self, name: u32) {
        self.fbos.remove(&name);
        self.fbo_names.remove(&name);
        self.sweep_orphans();
    }

    pub fn delete_renderbuffer(&mut self, name: u32) -> Option<RbRef> {
        self.rb_names.remove(&name);
        self.rbs.remove(&name)
    }

    /// Keep texture `name`'s object (removed from the texture namespace) for the framebuffer
    /// objects other than `bound` that still attach it.
    pub fn orphan_texture(&mut self, name: u32, obj: Arc<TextureObject>, bound: &[u32]) {
        let mut key = None;
        for (fname, f) in self.fbos.iter_mut() {
            if bound.contains(fname) {
                continue;
            }
            for p in f.color.iter_mut().chain([&mut f.depth, &mut f.stencil]) {
                if let Attachment::Texture(t) = p {
                    if t.name == name && t.orphan.is_none() {
                        let k = *key.get_or_insert_with(|| {
                            self.last_orphan = self.last_orphan.wrapping_add(1);
                            self.last_orphan
                        });
                        t.orphan = Some(k);
                    }
                }
            }
        }
        if let Some(k) = key {
            self.orphans.insert(k, obj);
        }
    }

    /// Forget orphaned textures no attachment refers to any more.
    pub fn sweep_orphans(&mut self) {
        if self.orphans.is_empty() {
            return;
        }
        let mut used = BTreeSet::new();
        for f in self.fbos.values() {
            for (_, a) in f.points() {
                if let Attachment::Texture(TexAttach { orphan: Some(k), .. }) = a {
                    used.insert(*k);
                }
            }
        }
        self.orphans.retain(|k, _| used.contains(k));
    }
}

/// The texture object an attachment refers to.
fn texture_object(
    t: &TexAttach,
    textures: &TextureTable,
    orphans: &HashMap<u32, Arc<TextureObject>>,
) -> Option<Arc<TextureObject>> {
    match t.orphan {
        Some(k) => orphans.get(&k).cloned(),
        None => textures.objects.get(&t.name).cloned(),
    }
}

/// An attached image as completeness and the framebuffer see it.
struct ImageInfo {
    width: i32,
    height: i32,
    renderable: Renderable,
    /// GL_RENDERBUFFER_SAMPLES (0 for textures).
    samples: i32,
}

/// The image attached at `a`, if it exists and has a size and a renderable format
/// (4.4.4.1's first conditions); Err(()) when an image is attached but unusable.
fn image_info(
    a: &Attachment,
    textures: &TextureTable,
    orphans: &HashMap<u32, Arc<TextureObject>>,
) -> Result<Option<ImageInfo>, ()> {
    match a {
        Attachment::None => Ok(None),
        Attachment::Renderbuffer(_, rb) => {
            let rb = lock(rb);
            match rb.renderable {
                Some(r) if rb.width > 0 && rb.height > 0 => {
                    Ok(Some(ImageInfo { width: rb.width, height: rb.height, renderable: r, samples: rb.samples }))
                }
                _ => Err(()),
            }
        }
        Attachment::Texture(t) => {
            let obj = texture_object(t, textures, orphans).ok_or(())?;
            let img = obj.image(t.face, t.level).ok_or(())?;
            if img.width <= 0 || img.height <= 0 || t.layer >= img.depth {
                return Err(());
            }
            let r = texture_renderable(img).ok_or(())?;
            Ok(Some(ImageInfo { width: img.width, height: img.height, renderable: r, samples: 0 }))
        }
    }
}

/// Whether the image attached at `a` is sRGB-encoded (EXT_framebuffer_sRGB: an sRGB
/// texture image or renderbuffer; only the color-renderable sRGB formats get attached).
pub fn attachment_srgb(a: &Attachment, textures: &TextureTable, orphans: &HashMap<u32, Arc<TextureObject>>) -> bool {
    match a {
        Attachment::None => false,
        Attachment::Renderbuffer(_, rb) => crate::texture::format::is_srgb(lock(rb).internal_format),
        Attachment::Texture(t) => {
            texture_object(t, textures, orphans).and_then(|o| o.image(t.face, t.level).map(|i| i.srgb)).unwrap_or(false)
        }
    }
}

/// Framebuffer completeness (4.4.4) of `f`, the status glCheckFramebufferStatus returns.
/// Attachments of any sizes and color formats may be mixed (ARB_framebuffer_object, as Mesa
/// with it: EXT_framebuffer_object's INCOMPLETE_DIMENSIONS and INCOMPLETE_FORMATS are
/// never returned); separate depth and stencil images are supported. As Mesa's drivers do
/// (with ARB_ES2_compatibility, whose rule GL 4.1 made core), a draw or read buffer naming a
/// color attachment point without an image does not make the framebuffer incomplete: the
/// INCOMPLETE_DRAW_BUFFER and INCOMPLETE_READ_BUFFER rules of EXT/ARB_framebuffer_object
/// are not applied (a difference from those specs, listed in docs/COVERAGE.md). Drawing then
/// writes no color, and reading color is GL_INVALID_OPERATION. Programs that leave the draw
/// buffer at GL_COLOR_ATTACHMENT0 on a depth-only framebuffer (shadow maps) work as on
/// current drivers.
pub fn status(f: &FramebufferObject, textures: &TextureTable, orphans: &HashMap<u32, Arc<TextureObject>>) -> GLenum {
    let mut any = false;
    let (mut samples, mut multisample_mismatch) = (None, false);
    for (p, a) in f.points() {
        let Ok(info) = image_info(a, textures, orphans) else { return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT };
        let Some(info) = info else { continue };
        let ok = match p {
            Point::Color(_) => info.renderable.has_color(),
            Point::Depth => info.renderable.depth_bits() > 0,
            Point::Stencil => info.renderable.has_stencil(),
        };
        if !ok {
            return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
        }
        any = true;
        // EXT_framebuffer_multisample: every image has the same GL_RENDERBUFFER_SAMPLES.
        if *samples.get_or_insert(info.samples) != info.samples {
            multisample_mismatch = true;
        }
    }
    if !any {
        return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
    }
    if multisample_mismatch {
        return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
    }
    GL_FRAMEBUFFER_COMPLETE
}

/// Where a copied image goes back to.
enum LinkTarget {
    /// Slice `layer` of image (`face`, `level`) of a texture (by name, or orphaned).
    Texture(TexAttach),
    /// A renderbuffer of another size than the framebuffer.
    Renderbuffer(RbRef),
}

/// Storage handles of a copied image.
enum LinkStore {
    Color(PixelBuf<u32>),
    Depth(DepthData),
    Stencil(PixelBuf<u8>),
}

/// An image drawn into through a copy, to be copied back when drawing ends.
struct Link {
    target: LinkTarget,
    store: LinkStore,
    /// The framebuffer's size (the rectangle copied).
    size: (usize, usize),
}

/// A framebuffer object made into a framebuffer.
pub struct Realized {
    pub name: u32,
    /// glCheckFramebufferStatus when it was made; a renderer exists only if complete.
    pub status: GLenum,
    links: Vec<Link>,
    /// GL_RED_BITS..GL_ALPHA_BITS (the first color attachment's, as Mesa), GL_DEPTH_BITS,
    /// GL_STENCIL_BITS.
    pub bits: [i32; 6],
    /// The components of the draw attachment's format (a write mask for drawing and
    /// clearing).
    pub channels: [bool; 4],
    /// The read buffer is a color attachment other than the draw buffer's: the
    /// framebuffer's back buffer holds it.
    pub read_is_back: bool,
    /// The read buffer names an attached color image.
    pub read_color: bool,
    /// GL_FRAMEBUFFER_SRGB_CAPABLE_EXT: a color attachment is sRGB (as Mesa's
    /// Visual.sRGBCapable).
    pub srgb_capable: bool,
    /// The read buffer's image is sRGB (glBlitFramebuffer decodes it with FRAMEBUFFER_SRGB on).
    pub read_srgb: bool,
    /// The renderer of a read framebuffer that is not the draw framebuffer (the draw
    /// framebuffer's is the context's `renderer`).
    pub renderer: Option<Renderer>,
    /// GL_SAMPLES: the images' GL_RENDERBUFFER_SAMPLES (0 when single-sample).
    pub samples: i32,
}

/// A context's framebuffer-object state.
pub struct FboState {
    /// The object namespace (shared with the contexts sharing display lists).
    pub table: Arc<Mutex<FboTable>>,
    /// GL_DRAW_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER_BINDING, GL_RENDERBUFFER_BINDING.
    pub draw: u32,
    pub read: u32,
    pub renderbuffer: u32,
    /// The window's renderer while a framebuffer object is bound for drawing (the context's
    /// `renderer` is then the object's).
    pub window: Option<Renderer>,
    /// Whether `window` holds the window's renderer (set exactly while `draw` != 0).
    parked: bool,
    /// The window's GL_DRAW_BUFFER / GL_READ_BUFFER while an object is bound in their place.
    pub window_draw_buffer: GLenum,
    pub window_read_buffer: GLenum,
    pub draw_real: Option<Realized>,
    pub read_real: Option<Realized>,
}

impl Default for FboState {
    fn default() -> Self {
        FboState {
            table: Arc::default(),
            draw: 0,
            read: 0,
            renderbuffer: 0,
            window: None,
            parked: false,
            window_draw_buffer: GL_FRONT,
            window_read_buffer: GL_FRONT,
            draw_real: None,
            read_real: None,
        }
    }
}

impl FboState {
    pub fn table(&self) -> MutexGuard<'_, FboTable> {
        lock(&self.table)
    }

    /// Whether any framebuffer object is bound (draw or read).
    #[inline]
    pub fn any_bound(&self) -> bool {
        self.draw != 0 || self.read != 0
    }
}

/// [`Context::read_renderer`] from the context's framebuffer-object state and renderer, so
/// that the rest of the context can be borrowed meanwhile.
pub fn read_renderer_of<'a>(fbo: &'a mut FboState, renderer: &'a mut Option<Renderer>) -> Option<&'a mut Renderer> {
    if fbo.read == fbo.draw {
        return renderer.as_mut();
    }
    if fbo.read == 0 {
        return if fbo.parked { fbo.window.as_mut() } else { renderer.as_mut() };
    }
    fbo.read_real.as_mut().and_then(|r| r.renderer.as_mut())
}

/// The storage of one attachment point for a framebuffer of `size`: a handle on a
/// renderbuffer's storage of that size, or a copy (with its link back).
struct Part {
    color: Option<ColorData>,
    kind: ColorKind,
    depth: Option<DepthData>,
    stencil: Option<PixelBuf<u8>>,
}

impl Context {
    /// The framebuffer binding of `target` (GL_FRAMEBUFFER is the draw one), or
    /// GL_INVALID_ENUM.
    pub fn fbo_binding(&self, target: GLenum) -> Result<u32, GLenum> {
        match target {
            GL_FRAMEBUFFER | GL_DRAW_FRAMEBUFFER => Ok(self.fbo.draw),
            GL_READ_FRAMEBUFFER => Ok(self.fbo.read),
            _ => Err(GL_INVALID_ENUM),
        }
    }

    /// glBindFramebuffer(EXT): bind `name` (made if new, whether or not glGenFramebuffers
    /// gave it, as compatibility contexts allow) for drawing, reading or both.
    pub fn bind_framebuffer(&mut self, target: GLenum, name: u32) {
        let (draw, read) = match target {
            GL_FRAMEBUFFER => (true, true),
            GL_DRAW_FRAMEBUFFER => (true, false),
            GL_READ_FRAMEBUFFER => (false, true),
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        if name != 0 {
            self.fbo.table().framebuffer_or_new(name);
        }
        let d = if draw { name } else { self.fbo.draw };
        let r = if read { name } else { self.fbo.read };
        self.set_fbo_bindings(d, r);
    }

    /// Make `draw` and `read` the bound framebuffers (0: the window's): the draw and read
    /// buffer state follows the framebuffers, and the renderers are remade.
    pub fn set_fbo_bindings(&mut self, draw: u32, read: u32) {
        if draw == self.fbo.draw && read == self.fbo.read {
            return;
        }
        self.store_fbo_buffers();
        self.fbo.draw = draw;
        self.fbo.read = read;
        let (draw_buffer, read_buffer) = {
            let t = lock(&self.fbo.table);
            let d = match draw {
                0 => self.fbo.window_draw_buffer,
                n => t.fbos.get(&n).map_or(GL_COLOR_ATTACHMENT0, |f| f.draw_buffer),
            };
            let r = match read {
                0 => self.fbo.window_read_buffer,
                n => t.fbos.get(&n).map_or(GL_COLOR_ATTACHMENT0, |f| f.read_buffer),
            };
            (d, r)
        };
        self.color_mut().draw_buffer = draw_buffer;
        *self.read_buffer_mut() = read_buffer;
        self.fbo_rebuild();
    }

    /// Save GL_DRAW_BUFFER and GL_READ_BUFFER into the framebuffers they belong to.
    fn store_fbo_buffers(&mut self) {
        let (db, rb) = (self.state.get().color.draw_buffer, self.state.get().read_buffer);
        let (d, r) = (self.fbo.draw, self.fbo.read);
        if d == 0 {
            self.fbo.window_draw_buffer = db;
        }
        if r == 0 {
            self.fbo.window_read_buffer = rb;
        }
        let mut t = lock(&self.fbo.table);
        if let Some(f) = t.fbos.get_mut(&d).filter(|_| d != 0) {
            f.draw_buffer = db;
        }
        if let Some(f) = t.fbos.get_mut(&r).filter(|_| r != 0) {
            f.read_buffer = rb;
        }
    }

    /// After glDrawBuffer/glReadBuffer (or glPopAttrib) changed the buffers of bound
    /// framebuffer objects: store them in the objects and remake the framebuffers.
    pub fn fbo_buffers_changed(&mut self) {
        if !self.fbo.any_bound() {
            return;
        }
        self.store_fbo_buffers();
        self.fbo_rebuild();
    }

    /// After glPopAttrib restored GL_DRAW_BUFFER and GL_READ_BUFFER (`old` the values
    /// before): a value the bound framebuffer cannot take (a window buffer for a framebuffer
    /// object, or the reverse, pushed while the other was bound) is not restored.
    pub fn restored_buffers(&mut self, old: (GLenum, GLenum)) {
        let fits = |bound: u32, b: GLenum| {
            if bound != 0 {
                b == GL_NONE || color_index(b).is_some()
            } else {
                color_index(b).is_none()
            }
        };
        if !fits(self.fbo.draw, self.state.get().color.draw_buffer) {
            self.color_mut().draw_buffer = old.0;
        }
        if !fits(self.fbo.read, self.state.get().read_buffer) {
            *self.read_buffer_mut() = old.1;
        }
        if (self.state.get().color.draw_buffer, self.state.get().read_buffer) != old {
            self.fbo_buffers_changed();
        }
    }

    /// The renderer of the window's framebuffer (parked while an object is drawn into).
    pub fn window_renderer(&self) -> Option<&Renderer> {
        if self.fbo.parked {
            self.fbo.window.as_ref()
        } else {
            self.renderer.as_ref()
        }
    }

    /// As [`Context::window_renderer`], mutable.
    pub fn window_renderer_mut(&mut self) -> Option<&mut Renderer> {
        if self.fbo.parked {
            self.fbo.window.as_mut()
        } else {
            self.renderer.as_mut()
        }
    }

    /// The slot of the window's renderer, for replacing it (a new drawable).
    pub fn window_renderer_slot(&mut self) -> &mut Option<Renderer> {
        if self.fbo.parked {
            &mut self.fbo.window
        } else {
            &mut self.renderer
        }
    }

    /// The renderer of the read framebuffer: the draw framebuffer's when they are the same,
    /// the window's, or the read object's own; None for an incomplete one.
    pub fn read_renderer(&mut self) -> Option<&mut Renderer> {
        read_renderer_of(&mut self.fbo, &mut self.renderer)
    }

    /// GL_INVALID_FRAMEBUFFER_OPERATION for a command that found no framebuffer to draw
    /// into or read from because the bound object is incomplete (4.4.4.3); `read` for the
    /// read framebuffer.
    #[cold]
    pub fn no_framebuffer(&mut self, read: bool) {
        let bound = if read { self.fbo.read } else { self.fbo.draw };
        if bound != 0 {
            self.set_error(GL_INVALID_FRAMEBUFFER_OPERATION);
        }
    }

    /// Whether the framebuffer bound to `read` (or draw) is complete; raises
    /// GL_INVALID_FRAMEBUFFER_OPERATION when not.
    pub fn fbo_complete_or_error(&mut self, read: bool) -> bool {
        let bound = if read { self.fbo.read } else { self.fbo.draw };
        if bound == 0 {
            return true;
        }
        let ok = if read { self.read_renderer().is_some() } else { self.renderer.is_some() };
        if !ok {
            self.set_error(GL_INVALID_FRAMEBUFFER_OPERATION);
        }
        ok
    }

    /// The components the draw framebuffer's color buffer has (all for the window).
    #[inline]
    pub fn draw_channels(&self) -> [bool; 4] {
        self.fbo.draw_real.as_ref().map_or([true; 4], |r| r.channels)
    }

    /// Everything drawn into framebuffer objects' texture images is rasterized and copied
    /// back into the textures; the framebuffers stay as they are.
    pub fn fbo_sync(&mut self) {
        if self.fbo.draw_real.is_none() {
            return;
        }
        let Some(r) = self.renderer.as_mut() else { return };
        r.flush();
        if !r.take_drawn() {
            return;
        }
        let links = std::mem::take(&mut self.fbo.draw_real.as_mut().expect("checked").links);
        if !links.is_empty() {
            self.copy_back(&links);
            let read_shares = self.fbo.read_real.as_ref().is_some_and(|rr| {
                rr.links.iter().any(|l| {
                    links.iter().any(|k| match (&l.target, &k.target) {
                        (LinkTarget::Texture(a), LinkTarget::Texture(b)) => a.name == b.name && a.orphan == b.orphan,
                        (LinkTarget::Renderbuffer(a), LinkTarget::Renderbuffer(b)) => Arc::ptr_eq(a, b),
                        _ => false,
                    })
                })
            });
            self.fbo.draw_real.as_mut().expect("checked").links = links;
            if read_shares {
                // The read framebuffer holds a copy of an image just drawn: make it again.
                self.fbo.read_real = None;
                let read = self.fbo.read;
                let mut real = self.realize(read, false);
                if real.status != GL_FRAMEBUFFER_COMPLETE {
                    real.renderer = None;
                }
                self.fbo.read_real = Some(real);
            }
        }
    }

    /// Copy the linked images back into their textures and renderbuffers.
    fn copy_back(&mut self, links: &[Link]) {
        let table = self.fbo.table.clone();
        let mut t = lock(&table);
        let _x = workers::exclusive(&t.owner);
        let mut textures = self.state.get().texture.table();
        for l in links {
            let (w, h) = l.size;
            match &l.target {
                LinkTarget::Texture(a) => {
                    let slot = match a.orphan {
                        Some(k) => t.orphans.get_mut(&k),
                        None => textures.objects.get_mut(&a.name),
                    };
                    let Some(obj) = slot else { continue };
                    let obj = Arc::make_mut(obj);
                    let Some(img) = obj.faces.get_mut(a.face).and_then(|f| f.get_mut(a.level as usize)) else {
                        continue;
                    };
                    let Some(img) = img.as_mut() else { continue };
                    let (iw, ih) = (img.width as usize, img.height as usize);
                    if iw < w || ih < h || a.layer >= img.depth {
                        continue; // respecified meanwhile (by another context)
                    }
                    let at = a.layer as usize * iw * ih;
                    let texels = &mut img.data[at..at + iw * ih];
                    match &l.store {
                        LinkStore::Color(b) => attach::copy_rows(b, w, texels, iw, (w, h), |v| v),
                        LinkStore::Depth(d) => attach::depth_out(d, (w, h), texels, iw),
                        LinkStore::Stencil(s) => {
                            if let Some(st) = img.stencil.as_mut() {
                                attach::copy_rows(s, w, &mut st[at..at + iw * ih], iw, (w, h), |v| v);
                            }
                        }
                    }
                }
                LinkTarget::Renderbuffer(rb) => {
                    let mut rb = lock(rb);
                    let rw = rb.width as usize;
                    if rw < w || (rb.height as usize) < h {
                        continue;
                    }
                    // Sample plane by sample plane for a multisample image (`make_part`).
                    let (planes, src_plane, dst_plane) = (rb.samples.max(1) as usize, w * h, rw * rb.height as usize);
                    // Planes the copy has (fewer if the renderbuffer was respecified meanwhile).
                    let have = match &l.store {
                        LinkStore::Color(b) => b.len(),
                        LinkStore::Depth(d) => d.len(),
                        LinkStore::Stencil(s) => s.len(),
                    } / src_plane.max(1);
                    for k in 0..planes.min(have) {
                        let (so, dof) = (k * src_plane, k * dst_plane);
                        match (&l.store, &mut *rb) {
                            (LinkStore::Color(b), Renderbuffer { color: Some(c), .. }) => {
                                attach::copy_rows(&b[so..], w, &mut c[dof..], rw, (w, h), |v| v)
                            }
                            (LinkStore::Depth(d), Renderbuffer { depth: Some(dd), .. }) if dd.bits() == d.bits() => {
                                for y in 0..h {
                                    for x in 0..w {
                                        dd.set(dof + y * rw + x, d.get(so + y * w + x));
                                    }
                                }
                            }
                            (LinkStore::Stencil(s), Renderbuffer { stencil: Some(ss), .. }) => {
                                attach::copy_rows(&s[so..], w, &mut ss[dof..], rw, (w, h), |v| v)
                            }
                            _ => {}
                        }
                    }
                }
            }
        }
    }

    /// Copy back what was drawn, then make the draw and read framebuffers again from the
    /// bound objects' current state (after a binding or attachment change, a change to an
    /// attached image, or to the draw or read buffer).
    pub fn fbo_rebuild(&mut self) {
        self.fbo_sync();
        if let Some(r) = self.fbo.read_real.as_mut().and_then(|r| r.renderer.as_mut()) {
            r.flush();
        }
        self.fbo.read_real = None;
        self.fbo.draw_real = None;
        if self.fbo.parked {
            // The object's renderer goes (everything it recorded is rasterized: synced above).
            self.renderer = self.fbo.window.take();
            self.fbo.parked = false;
        }
        let (draw, read) = (self.fbo.draw, self.fbo.read);
        if draw != 0 {
            let mut win = self.renderer.take();
            if let Some(w) = win.as_mut() {
                w.release_snapshots();
            }
            self.fbo.window = win;
            self.fbo.parked = true;
            let mut real = self.realize(draw, true);
            self.renderer = real.renderer.take().filter(|_| real.status == GL_FRAMEBUFFER_COMPLETE);
            self.fbo.draw_real = Some(real);
        }
        if read != 0 && read != draw {
            let mut real = self.realize(read, false);
            if real.status != GL_FRAMEBUFFER_COMPLETE {
                real.renderer = None;
            }
            self.fbo.read_real = Some(real);
        }
        self.update_draw_target();
        self.invalidate();
    }

    /// Make framebuffer object `name` into a framebuffer: for drawing (its draw buffer's
    /// color attachment as the color buffer, its read buffer's as the back buffer when
    /// another), or for reading only (the read buffer's attachment as the color buffer).
    fn realize(&mut self, name: u32, for_draw: bool) -> Realized {
        let table = self.fbo.table.clone();
        let t = lock(&table);
        let textures = self.state.get().texture.table();
        let f = t.fbos.get(&name).cloned().unwrap_or_default();
        let status = status(&f, &textures, &t.orphans);
        let mut real = Realized {
            name,
            status,
            links: Vec::new(),
            bits: [0; 6],
            channels: [true; 4],
            read_is_back: false,
            read_color: false,
            srgb_capable: false,
            read_srgb: false,
            renderer: None,
            samples: 0,
        };
        if status != GL_FRAMEBUFFER_COMPLETE {
            return real;
        }
        real.samples =
            f.points().find_map(|(_, a)| image_info(a, &textures, &t.orphans).ok().flatten()).map_or(0, |i| i.samples);
        let planes = real.samples.max(1) as usize;
        // The framebuffer is the intersection of the attached images (ARB_framebuffer_object).
        let mut size: Option<(i32, i32)> = None;
        for (_, a) in f.points() {
            if let Ok(Some(i)) = image_info(a, &textures, &t.orphans) {
                size = Some(size.map_or((i.width, i.height), |(w, h)| (w.min(i.width), h.min(i.height))));
            }
        }
        let (w, h) = size.expect("complete framebuffers have an image");
        // Mesa's visual: the first color attachment's bits.
        if let Some(i) =
            (0..MAX_COLOR_ATTACHMENTS).find_map(|c| image_info(&f.color[c], &textures, &t.orphans).ok().flatten())
        {
            let b = i.renderable.color_bits();
            real.bits[..4].copy_from_slice(&b);
        }
        let _x = workers::exclusive(&t.owner);
        let n = w as usize * h as usize * planes;
        let draw_i = color_index(f.draw_buffer).filter(|&i| !f.color[i].is_none());
        let read_i = color_index(f.read_buffer).filter(|&i| !f.color[i].is_none());
        real.read_color = read_i.is_some();
        real.srgb_capable = f.color.iter().any(|a| attachment_srgb(a, &textures, &t.orphans));
        real.read_srgb = read_i.is_some_and(|i| attachment_srgb(&f.color[i], &textures, &t.orphans));
        let draw_srgb = for_draw && draw_i.is_some_and(|i| attachment_srgb(&f.color[i], &textures, &t.orphans));
        let color_i = if for_draw { draw_i } else { read_i };
        let mut links = Vec::new();
        let part_of = |a: &Attachment, links: &mut Vec<Link>| -> Option<Part> {
            make_part(a, (w, h), &textures, &t.orphans, links)
        };
        let color = match color_i.map(|i| part_of(&f.color[i], &mut links)) {
            Some(Some(p)) => p,
            Some(None) => return real, // out of memory
            None => {
                // No color image is drawn: a buffer nothing writes (the color mask is off).
                real.channels = [false; 4];
                Part { color: color_storage(ColorKind::Rgba8, n), kind: ColorKind::Rgba8, depth: None, stencil: None }
            }
        };
        if let Some(i) = color_i {
            if let Ok(Some(info)) = image_info(&f.color[i], &textures, &t.orphans) {
                if let Renderable::Color { channels, .. } = info.renderable {
                    real.channels = channels;
                }
            }
        }
        let mut back = None;
        if for_draw {
            if let Some(ri) = read_i {
                if !draw_i.is_some_and(|di| ri == di || f.color[ri].same_image(&f.color[di])) {
                    back = part_of(&f.color[ri], &mut links).and_then(|p| p.color);
                    real.read_is_back = back.is_some();
                }
            }
        }
        let depth_part = if f.depth.is_none() { None } else { part_of(&f.depth, &mut links) };
        // A DEPTH_STENCIL image attached at both points is one image: it gets one copy (a
        // second one would be copied back after the first, its undrawn depth over the drawn).
        let (depth, stencil) = if !f.stencil.is_none() && f.stencil.same_image(&f.depth) {
            depth_part.map_or((None, None), |p| (p.depth, p.stencil))
        } else {
            let stencil =
                if f.stencil.is_none() { None } else { part_of(&f.stencil, &mut links).and_then(|p| p.stencil) };
            (depth_part.and_then(|p| p.depth), stencil)
        };
        real.bits[4] = depth.as_ref().map_or(0, |d| d.bits() as i32);
        real.bits[5] = if stencil.is_some() { 8 } else { 0 };
        let (Some(c), kind) = (color.color, color.kind) else { return real };
        let Some(mut fb) = Framebuffer::from_parts(w, h, kind, c, depth, stencil) else { return real };
        fb.back = back;
        fb.srgb = draw_srgb;
        let Some(fb) = fb.with_samples(planes as u32) else { return real };
        let fb = fb.into_shared(FbShare::offscreen(t.owner.clone()));
        let mut r = Renderer::new(fb);
        r.keep_resolved();
        r.set_target(ColorTarget::Front);
        real.links = links;
        real.renderer = Some(r);
        real
    }

    /// The color buffer reads take in the read framebuffer (for glReadPixels and the
    /// other reads, through [`Context::read_renderer`]).
    pub fn fbo_read_buffer(&self) -> Option<ColorBuffer> {
        if self.fbo.read == 0 {
            return None;
        }
        if self.fbo.read == self.fbo.draw {
            let back = self.fbo.draw_real.as_ref().is_some_and(|r| r.read_is_back);
            return Some(if back { ColorBuffer::Back } else { ColorBuffer::Front });
        }
        Some(ColorBuffer::Front)
    }

    /// Whether the read framebuffer has a color buffer to read (an object's read buffer may
    /// be GL_NONE or name a point without an image); raises GL_INVALID_OPERATION if not.
    pub fn read_color_or_error(&mut self) -> bool {
        let ok = self.has_read_color();
        if !ok {
            self.set_error(GL_INVALID_OPERATION);
        }
        ok
    }

    /// GL_SAMPLES of the draw framebuffer (0 for a single-sample one).
    pub fn draw_samples(&self) -> i32 {
        if self.fbo.draw == 0 {
            return self.window_samples();
        }
        self.fbo.draw_real.as_ref().map_or(0, |r| r.samples)
    }

    /// GL_SAMPLES of the read framebuffer.
    pub fn read_samples(&self) -> i32 {
        match self.fbo.read {
            0 => self.window_samples(),
            r if r == self.fbo.draw => self.draw_samples(),
            _ => self.fbo.read_real.as_ref().map_or(0, |r| r.samples),
        }
    }

    /// GL_SAMPLES of the window's framebuffer (a GLX drawable of a multisample config; 0
    /// without sample buffers).
    fn window_samples(&self) -> i32 {
        match self.window_renderer().map_or(1, |r| r.fb().samples) {
            1 => 0,
            s => s as i32,
        }
    }

    /// EXT_framebuffer_multisample: glReadPixels, glCopyPixels and glCopyTex(Sub)Image read
    /// no multisample framebuffer object (GL_INVALID_OPERATION, raised here); the images are
    /// read after glBlitFramebuffer resolves them. A window's sample buffers are resolved
    /// by the read itself (GL 1.3, 4.3.2: `Renderer::resolved_of`).
    pub fn single_sample_read_or_error(&mut self) -> bool {
        let ok = self.fbo.read == 0 || self.read_samples() == 0;
        if !ok {
            self.set_error(GL_INVALID_OPERATION);
        }
        ok
    }

    /// Whether the read framebuffer's read buffer is an sRGB image (EXT_framebuffer_sRGB).
    pub fn read_srgb(&self) -> bool {
        if self.fbo.read == 0 {
            return false;
        }
        let real = if self.fbo.read == self.fbo.draw { &self.fbo.draw_real } else { &self.fbo.read_real };
        real.as_ref().is_some_and(|r| r.read_srgb)
    }

    /// Whether the read framebuffer has a color buffer to read.
    pub fn has_read_color(&self) -> bool {
        if self.fbo.read == 0 {
            return true;
        }
        let real = if self.fbo.read == self.fbo.draw { &self.fbo.draw_real } else { &self.fbo.read_real };
        real.as_ref().is_some_and(|r| r.read_color)
    }

    /// Before a texture command reads or changes texture `name`: what was drawn into its
    /// attached images is copied back first.
    pub fn fbo_before_texture(&mut self, name: u32) {
        if name != 0 && self.fbo.any_bound() && self.bound_fbos_attach(name) {
            self.fbo_sync();
        }
    }

    /// [`Context::fbo_before_texture`] for the texture bound to target `ti` (an index of
    /// `texture::TARGETS`) of the active unit; returns its name.
    pub fn fbo_before_bound_texture(&mut self, ti: usize) -> u32 {
        let name = self.state.get().texture.unit().bound[ti];
        self.fbo_before_texture(name);
        name
    }

    /// After a texture command changed texture `name`: framebuffers with its images are made
    /// again (sizes, formats and texels may have changed).
    pub fn fbo_after_texture(&mut self, name: u32) {
        if name != 0 && self.fbo.any_bound() && self.bound_fbos_attach(name) {
            self.fbo_rebuild();
        }
    }

    fn bound_fbos_attach(&self, name: u32) -> bool {
        let t = self.fbo.table();
        [self.fbo.draw, self.fbo.read].iter().any(|b| t.fbos.get(b).is_some_and(|f| f.attaches_texture(name)))
    }

    /// glDeleteTextures, before the names go: images of them attached to the bound
    /// framebuffers are detached (4.4.2.3), other framebuffer objects keep the objects.
    pub fn fbo_textures_deleted(&mut self, names: &[u32]) {
        let bound = [self.fbo.draw, self.fbo.read];
        let mut detached = false;
        {
            let mut t = self.fbo.table();
            if t.fbos.is_empty() {
                return;
            }
            let textures = self.state.get().texture.table();
            for &n in names.iter().filter(|&&n| n != 0) {
                for b in bound.iter().filter(|&&b| b != 0) {
                    if let Some(f) = t.fbos.get_mut(b) {
                        for p in f.color.iter_mut().chain([&mut f.depth, &mut f.stencil]) {
                            if matches!(p, Attachment::Texture(a) if a.name == n && a.orphan.is_none()) {
                                *p = Attachment::None;
                                detached = true;
                            }
                        }
                    }
                }
                if let Some(obj) = textures.objects.get(&n) {
                    t.orphan_texture(n, obj.clone(), &bound);
                }
            }
        }
        if detached {
            self.fbo_rebuild();
        }
    }
}

/// The storage of attachment `a` for a framebuffer of `size`: a renderbuffer's own storage
/// when it has that size, else a copy (linked back).
fn make_part(
    a: &Attachment,
    (w, h): (i32, i32),
    textures: &TextureTable,
    orphans: &HashMap<u32, Arc<TextureObject>>,
    links: &mut Vec<Link>,
) -> Option<Part> {
    let size = (w as usize, h as usize);
    let mut part = Part { color: None, kind: ColorKind::Rgba8, depth: None, stencil: None };
    match a {
        Attachment::None => None,
        Attachment::Renderbuffer(_, rbref) => {
            let rb = lock(rbref);
            if let Some(Renderable::Color { kind, .. }) = rb.renderable {
                part.kind = kind;
            }
            let rw = rb.width as usize;
            // A multisample image's sample planes are copied each (rows of `rw` in planes of
            // `rw` x height, into planes of the framebuffer's size).
            let planes = rb.samples.max(1) as usize;
            let (src_plane, dst_plane) = (rw * rb.height as usize, size.0 * size.1);
            if rb.width == w && rb.height == h {
                // SAFETY: renderbuffer storage is reached only by the segments of the
                // namespace's renderers (one at a time) or under its exclusive access, which
                // the caller holds (`FboTable::owner`).
                unsafe {
                    part.color = rb.color.as_ref().map(|c| ColorData::U8(c.share()));
                    part.depth = rb.depth.as_ref().map(|d| d.share());
                    part.stencil = rb.stencil.as_ref().map(|s| s.share());
                }
                return Some(part);
            }
            if let Some(c) = &rb.color {
                let mut b = PixelBuf::try_new(dst_plane * planes, 0u32)?;
                for k in 0..planes {
                    attach::copy_rows(&c[k * src_plane..], rw, &mut b[k * dst_plane..], size.0, size, |v| v);
                }
                // SAFETY: the copy is this framebuffer's own; the link is only used after
                // its renderer's segments are finished.
                links.push(Link {
                    target: LinkTarget::Renderbuffer(rbref.clone()),
                    store: LinkStore::Color(unsafe { b.share() }),
                    size,
                });
                part.color = Some(ColorData::U8(b));
            }
            if let Some(d) = &rb.depth {
                let mut c = DepthData::new(d.bits(), dst_plane * planes)?;
                for k in 0..planes {
                    for y in 0..size.1 {
                        for x in 0..size.0 {
                            c.set(k * dst_plane + y * size.0 + x, d.get(k * src_plane + y * rw + x));
                        }
                    }
                }
                // SAFETY: as above.
                links.push(Link {
                    target: LinkTarget::Renderbuffer(rbref.clone()),
                    store: LinkStore::Depth(unsafe { c.share() }),
                    size,
                });
                part.depth = Some(c);
            }
            if let Some(s) = &rb.stencil {
                let mut c = PixelBuf::try_new(dst_plane * planes, 0u8)?;
                for k in 0..planes {
                    attach::copy_rows(&s[k * src_plane..], rw, &mut c[k * dst_plane..], size.0, size, |v| v);
                }
                // SAFETY: as above.
                links.push(Link {
                    target: LinkTarget::Renderbuffer(rbref.clone()),
                    store: LinkStore::Stencil(unsafe { c.share() }),
                    size,
                });
                part.stencil = Some(c);
            }
            Some(part)
        }
        Attachment::Texture(ta) => {
            let obj = texture_object(ta, textures, orphans)?;
            let img = obj.image(ta.face, ta.level)?;
            let r = texture_renderable(img)?;
            let (iw, ih) = (img.width as usize, img.height as usize);
            let at = ta.layer as usize * iw * ih;
            let texels = img.data.get(at..at + iw * ih)?;
            match r {
                Renderable::Color { kind, .. } => {
                    part.kind = kind;
                    let b = attach::color_in(texels, iw, size)?;
                    // SAFETY: as for renderbuffer copies.
                    links.push(Link {
                        target: LinkTarget::Texture(*ta),
                        store: LinkStore::Color(unsafe { b.share() }),
                        size,
                    });
                    part.color = Some(ColorData::U8(b));
                }
                Renderable::Depth(bits) | Renderable::DepthStencil(bits) => {
                    let d = attach::depth_in(texels, iw, size, bits)?;
                    // SAFETY: as above.
                    links.push(Link {
                        target: LinkTarget::Texture(*ta),
                        store: LinkStore::Depth(unsafe { d.share() }),
                        size,
                    });
                    part.depth = Some(d);
                    if let (true, Some(st)) = (r.has_stencil(), img.stencil.as_ref()) {
                        let plane = st.get(at..at + iw * ih)?;
                        let mut c = PixelBuf::try_new(size.0 * size.1, 0u8)?;
                        attach::copy_rows(plane, iw, &mut c, size.0, size, |v| v);
                        // SAFETY: as above.
                        links.push(Link {
                            target: LinkTarget::Texture(*ta),
                            store: LinkStore::Stencil(unsafe { c.share() }),
                            size,
                        });
                        part.stencil = Some(c);
                    }
                }
                Renderable::Stencil => return None,
            }
            Some(part)
        }
    }
}

/// The face index and the checks of glFramebufferTexture{1D,2D,3D}'s textarget against the
/// command's dimensions `dims` and the texture's target (Mesa's order and errors): an
/// unknown textarget is GL_INVALID_ENUM, one of another dimension or not the texture's
/// GL_INVALID_OPERATION.
pub fn check_textarget(dims: u32, textarget: GLenum, tex_target: GLenum) -> Result<usize, GLenum> {
    let ok_dims = match textarget {
        GL_TEXTURE_1D => dims == 1,
        GL_TEXTURE_2D | GL_TEXTURE_RECTANGLE_ARB => dims == 2,
        GL_TEXTURE_3D => dims == 3,
        t if cube_face(t).is_some() => dims == 2,
        _ => return Err(GL_INVALID_ENUM),
    };
    if !ok_dims {
        return Err(GL_INVALID_OPERATION);
    }
    let face = cube_face(textarget);
    let matches = if tex_target == GL_TEXTURE_CUBE_MAP { face.is_some() } else { tex_target == textarget };
    if !matches {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(face.unwrap_or(0))
}

/// Whether `level` is a valid level for `textarget` (0..=log2 of its size limit).
pub fn level_ok(textarget: GLenum, level: i32) -> bool {
    if textarget == GL_TEXTURE_RECTANGLE_ARB {
        return level == 0;
    }
    let max = max_size(textarget);
    level >= 0 && level <= 31 - (max as u32).leading_zeros() as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renderbuffer_formats_and_their_storage() {
        assert_eq!(renderbuffer_format(GL_RGBA8), Some(Renderable::Color { kind: ColorKind::Rgba8, channels: ALL }));
        assert_eq!(renderbuffer_format(GL_RGB5), Some(Renderable::Color { kind: ColorKind::Rgb8, channels: ALL }));
        assert_eq!(renderbuffer_format(GL_DEPTH_COMPONENT16), Some(Renderable::Depth(16)));
        assert_eq!(renderbuffer_format(GL_DEPTH_COMPONENT), Some(Renderable::Depth(24)));
        assert_eq!(renderbuffer_format(GL_DEPTH24_STENCIL8), Some(Renderable::DepthStencil(24)));
        assert_eq!(renderbuffer_format(GL_STENCIL_INDEX4), Some(Renderable::Stencil));
        assert_eq!(renderbuffer_format(3), None);
        assert_eq!(renderbuffer_format(GL_COMPRESSED_RGB), None);
        assert_eq!(renderbuffer_format(GL_COLOR_INDEX), None);
        let a = renderbuffer_format(GL_ALPHA8).unwrap();
        assert_eq!(a.color_bits(), [0, 0, 0, 8]);
        assert_eq!(renderbuffer_format(GL_LUMINANCE8).unwrap().color_bits(), [8, 0, 0, 0]);
        assert_eq!(renderbuffer_format(GL_RGB8).unwrap().color_bits(), [8, 8, 8, 0]);
        let mut rb = Renderbuffer::default();
        rb.storage(GL_RGB8, renderbuffer_format(GL_RGB8).unwrap(), 3, 2, 0).unwrap();
        // An RGB image stores alpha 1, as an RGB texture does.
        assert!(rb.color.as_ref().unwrap().iter().all(|&p| p == 0xFF00_0000));
        rb.storage(GL_DEPTH24_STENCIL8, Renderable::DepthStencil(24), 2, 2, 0).unwrap();
        assert!(rb.color.is_none() && rb.depth.as_ref().unwrap().bits() == 24 && rb.stencil.is_some());
    }

    fn tex(name: u32, level: i32) -> Attachment {
        Attachment::Texture(TexAttach { name, orphan: None, textarget: GL_TEXTURE_2D, face: 0, level, layer: 0 })
    }

    #[test]
    fn completeness_rules() {
        let mut textures = TextureTable::default();
        let mut obj = TextureObject::new(GL_TEXTURE_2D);
        let img = |w, h, internal| {
            let base = crate::texture::format::base_format(internal).unwrap();
            TexImage {
                width: w,
                height: h,
                depth: 1,
                border: 0,
                internal_format: internal,
                base,
                data: vec![0; (w * h) as usize],
                blocks: Vec::new(),
                stencil: None,
                srgb: false,
            }
        };
        obj.set_image(0, 0, Some(img(8, 4, GL_RGBA8)));
        obj.set_image(0, 1, Some(img(4, 2, GL_DEPTH_COMPONENT24)));
        obj.set_image(0, 2, Some(img(0, 0, GL_RGBA8)));
        textures.objects.insert(5, Arc::new(obj));
        let none = HashMap::new();
        let st = |f: &FramebufferObject| status(f, &textures, &none);
        let mut f = FramebufferObject::default();
        assert_eq!(st(&f), GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
        f.color[0] = tex(5, 0);
        assert_eq!(st(&f), GL_FRAMEBUFFER_COMPLETE);
        // A depth image at a color point, a color image at the depth point.
        f.color[0] = tex(5, 1);
        assert_eq!(st(&f), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
        f.color[0] = tex(5, 0);
        f.depth = tex(5, 0);
        assert_eq!(st(&f), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
        // Mixed sizes are complete.
        f.depth = tex(5, 1);
        assert_eq!(st(&f), GL_FRAMEBUFFER_COMPLETE);
        // Zero size, a missing level, a missing texture.
        f.color[0] = tex(5, 2);
        assert_eq!(st(&f), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
        f.color[0] = tex(5, 3);
        assert_eq!(st(&f), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
        f.color[0] = tex(6, 0);
        assert_eq!(st(&f), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
        // The draw and read buffers need not name attached color images (as Mesa).
        f.color[0] = Attachment::None;
        assert_eq!(st(&f), GL_FRAMEBUFFER_COMPLETE);
        f.draw_buffer = GL_NONE;
        f.read_buffer = GL_NONE;
        assert_eq!(st(&f), GL_FRAMEBUFFER_COMPLETE);
        // A renderbuffer without storage is incomplete.
        f.stencil = Attachment::Renderbuffer(1, Arc::default());
        assert_eq!(st(&f), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    }

    #[test]
    fn textarget_checks() {
        assert_eq!(check_textarget(2, GL_TEXTURE_2D, GL_TEXTURE_2D), Ok(0));
        assert_eq!(check_textarget(2, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP), Ok(3));
        assert_eq!(check_textarget(2, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP), Err(GL_INVALID_ENUM));
        assert_eq!(check_textarget(1, GL_TEXTURE_2D, GL_TEXTURE_2D), Err(GL_INVALID_OPERATION));
        assert_eq!(check_textarget(2, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP), Err(GL_INVALID_OPERATION));
        assert_eq!(check_textarget(3, GL_TEXTURE_3D, GL_TEXTURE_3D), Ok(0));
        assert!(level_ok(GL_TEXTURE_2D, 12) && !level_ok(GL_TEXTURE_2D, 13) && !level_ok(GL_TEXTURE_2D, -1));
        assert!(level_ok(GL_TEXTURE_3D, 9) && !level_ok(GL_TEXTURE_3D, 10));
    }
}
