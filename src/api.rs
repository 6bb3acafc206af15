//! A safe entry for Rust programs: create a context with its own buffer, make it current,
//! call GL through the same functions C uses (`softgl::capi::*`), read the image back.
//!
//! ```
//! use softgl::api::{Context, ContextOptions};
//! use softgl::capi::*;
//! use softgl::gl::*;
//! let mut ctx = Context::new(64, 64, ContextOptions::default()).unwrap();
//! ctx.make_current().unwrap();
//! glClearColor(0.0, 0.0, 1.0, 1.0);
//! glClear(GL_COLOR_BUFFER_BIT);
//! let img = ctx.read_image();
//! assert_eq!(img.get_pixel(0, 0).0, [0, 0, 255, 255]);
//! ```

use crate::capi::{OSMesaContext, OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};
use crate::gl::*;

mod arrays;
mod enums;

pub use arrays::{
    draw_arrays, draw_buffer_arrays, draw_buffer_elements, draw_elements, ArrayError, Arrays, Attrib, Buffer,
    BufferArrays, BufferAttrib, BufferData,
};
pub use enums::{
    alpha_func, begin, blend_func, depth_func, disable, enable, is_enabled, matrix_mode, BlendFactor, BufferTarget,
    BufferUsage, Capability, Compare, MatrixMode, Primitive,
};

/// Buffers a context asks for.
#[derive(Clone, Copy, Debug)]
pub struct ContextOptions {
    pub depth_bits: i32,
    pub stencil_bits: i32,
    pub accum_bits: i32,
}

impl Default for ContextOptions {
    fn default() -> Self {
        ContextOptions { depth_bits: 24, stencil_bits: 8, accum_bits: 0 }
    }
}

/// Why a context could not be made.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// Width or height 0 or above `max` (GL_MAX_VIEWPORT_DIMS, OSMESA_MAX_WIDTH/HEIGHT).
    Size { width: u32, height: u32, max: u32 },
    /// A buffer size softgl does not store (`what` is "depth", "stencil" or
    /// "accumulation", `allowed` the accepted range).
    Bits { what: &'static str, bits: i32, allowed: &'static str },
    /// The color buffer (`bytes` long) could not be allocated.
    OutOfMemory { bytes: usize },
    /// OSMesaCreateContextExt failed for another reason.
    Create,
    /// OSMesaMakeCurrent refused the buffer.
    MakeCurrent,
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Size { width, height, max } => {
                write!(f, "a {width}x{height} context: width and height must be 1 to {max}")
            }
            Error::Bits { what, bits, allowed } => write!(f, "{bits} {what} bits: softgl stores {allowed}"),
            Error::OutOfMemory { bytes } => write!(f, "cannot allocate the {bytes}-byte color buffer"),
            Error::Create => write!(f, "context creation failed"),
            Error::MakeCurrent => write!(f, "making the context current failed"),
        }
    }
}

impl std::error::Error for Error {}

/// The image crate, so that callers can name [`Context::read_image`]'s type without a
/// dependency of their own.
pub use image;

/// An RGBA8 context that owns its color buffer.
pub struct Context {
    handle: OSMesaContext,
    buffer: Vec<u8>,
    width: u32,
    height: u32,
}

impl Context {
    /// A `width` x `height` RGBA8 context with the buffers `opts` asks for: depth 0, 16, 24
    /// or 32 bits, stencil 0 or 8, accumulation 0 or 16 (per channel); other values are
    /// an error that says so.
    pub fn new(width: u32, height: u32, opts: ContextOptions) -> Result<Context, Error> {
        let max = crate::context::MAX_SIZE as u32;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(Error::Size { width, height, max });
        }
        let checks: [(&'static str, i32, &[i32], &'static str); 3] = [
            ("depth", opts.depth_bits, &[0, 16, 24, 32], "0, 16, 24 or 32"),
            ("stencil", opts.stencil_bits, &[0, 8], "0 or 8"),
            ("accumulation", opts.accum_bits, &[0, 16], "0 or 16 per channel"),
        ];
        for (what, bits, ok, allowed) in checks {
            if !ok.contains(&bits) {
                return Err(Error::Bits { what, bits, allowed });
            }
        }
        let bytes = width as usize * height as usize * 4;
        let mut buffer = Vec::new();
        buffer.try_reserve_exact(bytes).map_err(|_| Error::OutOfMemory { bytes })?;
        buffer.resize(bytes, 0);
        // SAFETY: no share context (NULL is allowed).
        let handle = unsafe {
            OSMesaCreateContextExt(GL_RGBA, opts.depth_bits, opts.stencil_bits, opts.accum_bits, std::ptr::null_mut())
        };
        if handle.is_null() {
            return Err(Error::Create);
        }
        Ok(Context { handle, buffer, width, height })
    }

    /// Make this context current in the calling thread, rendering into its buffer.
    pub fn make_current(&mut self) -> Result<(), Error> {
        // SAFETY: the buffer holds width*height RGBA8 pixels and lives as long as the
        // context (it is released in Drop before the buffer is freed).
        let ok = unsafe {
            OSMesaMakeCurrent(
                self.handle,
                self.buffer.as_mut_ptr() as *mut _,
                GL_UNSIGNED_BYTE,
                self.width as i32,
                self.height as i32,
            )
        };
        if ok != 0 {
            Ok(())
        } else {
            Err(Error::MakeCurrent)
        }
    }

    /// Finish this context's rendering and return its RGBA8 pixels, top row first.
    pub fn read_rgba(&mut self) -> Vec<u8> {
        self.read_image().into_raw()
    }

    /// [`Context::read_rgba`] into `out`, which must hold width * height * 4 bytes.
    pub fn read_rgba_into(&mut self, out: &mut [u8]) -> Result<(), Error> {
        if out.len() != self.buffer.len() {
            return Err(Error::Size { width: self.width, height: self.height, max: crate::context::MAX_SIZE as u32 });
        }
        out.copy_from_slice(&self.read_rgba());
        Ok(())
    }

    /// Finish this context's rendering and return the image, top row first. Works whether
    /// or not this context is the current one.
    pub fn read_image(&mut self) -> image::RgbaImage {
        // SAFETY: the handle is live (owned by self) and, being !Send, this Context is used
        // only on the thread that created it, so no other thread touches the context now.
        unsafe { (*self.handle).ctx.finish() };
        let row = self.width as usize * 4;
        let mut out = Vec::with_capacity(self.buffer.len());
        for y in (0..self.height as usize).rev() {
            out.extend_from_slice(&self.buffer[y * row..(y + 1) * row]);
        }
        image::RgbaImage::from_raw(self.width, self.height, out).expect("buffer size matches")
    }
}

impl Drop for Context {
    fn drop(&mut self) {
        // SAFETY: the handle came from OSMesaCreateContextExt and is destroyed once.
        unsafe { OSMesaDestroyContext(self.handle) };
    }
}

/// The address of the GL entry point `name` (core or extension name, e.g. "glActiveTexture"
/// or "glActiveTextureARB"), or null: the loader the `gl` and `glow` crates take
/// (`gl::load_with(|s| softgl::api::get_proc_address(s))`), answering from softgl's own
/// table, so it works with softgl linked into the program as a crate.
pub fn get_proc_address(name: &str) -> *const std::ffi::c_void {
    if !name.starts_with("gl") || name.starts_with("glX") {
        return std::ptr::null();
    }
    crate::capi::ext::proc_address(name.as_bytes()).map_or(std::ptr::null(), |p| p.cast())
}

// ---- Safe forms of the calls that take pointers ----
//
// The C entry points that read through a pointer are `unsafe fn`s; these take slices and
// check their length against what the call reads, so a program with
// `#![forbid(unsafe_code)]` can light, fog and texture (tests/safe_api.rs).

/// A slice shorter than what the call reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShortSlice {
    pub needed: usize,
    pub got: usize,
}

impl std::fmt::Display for ShortSlice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the call reads {} values, the slice has {}", self.needed, self.got)
    }
}

impl std::error::Error for ShortSlice {}

fn check(v: &[f32], needed: usize) -> Result<(), ShortSlice> {
    if v.len() < needed {
        Err(ShortSlice { needed, got: v.len() })
    } else {
        Ok(())
    }
}

/// glLightfv: 4 values for GL_AMBIENT/DIFFUSE/SPECULAR/POSITION, 3 for
/// GL_SPOT_DIRECTION, 1 otherwise.
pub fn light(light: GLenum, pname: GLenum, v: &[f32]) -> Result<(), ShortSlice> {
    // The count the entry point itself reads (an unknown pname: 1, refused by the GL).
    check(v, crate::capi::lighting::light_count(pname).max(1))?;
    // SAFETY: `v` holds at least the values glLightfv reads for `pname`.
    unsafe { crate::capi::glLightfv(light, pname, v.as_ptr()) };
    Ok(())
}

/// glMaterialfv: 4 values for colors, 3 for GL_COLOR_INDEXES, 1 for GL_SHININESS.
pub fn material(face: GLenum, pname: GLenum, v: &[f32]) -> Result<(), ShortSlice> {
    check(v, crate::capi::lighting::material_count(pname).max(1))?;
    // SAFETY: as in `light`.
    unsafe { crate::capi::glMaterialfv(face, pname, v.as_ptr()) };
    Ok(())
}

/// glLightModelfv: 4 values for GL_LIGHT_MODEL_AMBIENT, 1 otherwise.
pub fn light_model(pname: GLenum, v: &[f32]) -> Result<(), ShortSlice> {
    check(v, crate::capi::lighting::light_model_count(pname).max(1))?;
    // SAFETY: as in `light`.
    unsafe { crate::capi::glLightModelfv(pname, v.as_ptr()) };
    Ok(())
}

/// glFogfv: 4 values for GL_FOG_COLOR, 1 otherwise.
pub fn fog(pname: GLenum, v: &[f32]) -> Result<(), ShortSlice> {
    check(v, if pname == GL_FOG_COLOR { 4 } else { 1 })?;
    // SAFETY: as in `light`.
    unsafe { crate::capi::glFogfv(pname, v.as_ptr()) };
    Ok(())
}

/// glTexEnvfv: 4 values for GL_TEXTURE_ENV_COLOR, 1 otherwise.
pub fn tex_env(target: GLenum, pname: GLenum, v: &[f32]) -> Result<(), ShortSlice> {
    check(v, if pname == GL_TEXTURE_ENV_COLOR { 4 } else { 1 })?;
    // SAFETY: as in `light`.
    unsafe { crate::capi::glTexEnvfv(target, pname, v.as_ptr()) };
    Ok(())
}

/// glLoadMatrixf / glMultMatrixf (column-major).
pub fn load_matrix(m: &[f32; 16]) {
    // SAFETY: 16 floats.
    unsafe { crate::capi::glLoadMatrixf(m.as_ptr()) }
}

/// glMultMatrixf (column-major).
pub fn mult_matrix(m: &[f32; 16]) {
    // SAFETY: 16 floats.
    unsafe { crate::capi::glMultMatrixf(m.as_ptr()) }
}

/// The context current on this thread (its handle), to tie objects to it.
fn current() -> OSMesaContext {
    crate::capi::OSMesaGetCurrentContext()
}

/// A texture object of the context current when it was made, deleted when dropped (if that
/// context is current then; otherwise it goes with its context).
pub struct Texture {
    name: GLuint,
    owner: OSMesaContext,
}

impl Texture {
    /// A GL_TEXTURE_2D texture from RGBA8 `pixels` (width * height * 4 bytes, the bottom row
    /// first, as glTexImage2D takes them), bound to the active unit, with `filter` as its
    /// minification and magnification filter (GL_NEAREST or GL_LINEAR) and REPEAT wrapping.
    /// The unpack state is the default for the upload (pixel store and unpack buffer are
    /// saved and restored), so the slice is read exactly.
    pub fn rgba8_2d(width: u32, height: u32, pixels: &[u8], filter: GLenum) -> Result<Texture, ShortSlice> {
        let needed = width as usize * height as usize * 4;
        if pixels.len() < needed {
            return Err(ShortSlice { needed, got: pixels.len() });
        }
        let mut name = 0;
        // SAFETY: one name into a local.
        unsafe { crate::capi::glGenTextures(1, &mut name) };
        crate::capi::glBindTexture(GL_TEXTURE_2D, name);
        crate::capi::glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        crate::capi::glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);
        for (p, v) in
            [(GL_UNPACK_ALIGNMENT, 1), (GL_UNPACK_ROW_LENGTH, 0), (GL_UNPACK_SKIP_ROWS, 0), (GL_UNPACK_SKIP_PIXELS, 0)]
        {
            crate::capi::glPixelStorei(p, v);
        }
        crate::capi::glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
        crate::capi::glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
        // SAFETY: with tight rows, no skips and no unpack buffer, glTexImage2D reads
        // width * height * 4 bytes, which `pixels` holds (checked above).
        unsafe {
            crate::capi::glTexImage2D(
                GL_TEXTURE_2D,
                0,
                GL_RGBA8 as i32,
                width as i32,
                height as i32,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                pixels.as_ptr().cast(),
            )
        };
        crate::capi::glPopClientAttrib();
        crate::capi::glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as i32);
        crate::capi::glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter as i32);
        crate::capi::glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT as i32);
        crate::capi::glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT as i32);
        Ok(Texture { name, owner: current() })
    }

    /// glBindTexture(GL_TEXTURE_2D, this) on the active unit.
    pub fn bind(&self) {
        crate::capi::glBindTexture(GL_TEXTURE_2D, self.name);
    }

    pub fn name(&self) -> GLuint {
        self.name
    }
}

impl Drop for Texture {
    fn drop(&mut self) {
        if !self.owner.is_null() && current() == self.owner {
            // SAFETY: one name from a local.
            unsafe { crate::capi::glDeleteTextures(1, &self.name) };
        }
    }
}

/// A display list of the context current when it was made, deleted when dropped (as
/// [`Texture`]).
pub struct DisplayList {
    name: GLuint,
    owner: OSMesaContext,
}

impl DisplayList {
    /// A list compiled from the GL calls `f` makes (glNewList(GL_COMPILE) ... glEndList).
    pub fn compile(f: impl FnOnce()) -> DisplayList {
        let name = crate::capi::glGenLists(1);
        crate::capi::glNewList(name, GL_COMPILE);
        f();
        crate::capi::glEndList();
        DisplayList { name, owner: current() }
    }

    /// glCallList.
    pub fn call(&self) {
        crate::capi::glCallList(self.name);
    }

    pub fn name(&self) -> GLuint {
        self.name
    }
}

impl Drop for DisplayList {
    fn drop(&mut self) {
        if !self.owner.is_null() && current() == self.owner {
            crate::capi::glDeleteLists(self.name, 1);
        }
    }
}
