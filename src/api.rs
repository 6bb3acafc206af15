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
