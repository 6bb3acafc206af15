//! A safe entry for Rust programs: create a context with its own buffer, make it current,
//! call GL through the same functions C uses (`softgl::capi::*`), read the image back.
//!
//! ```no_run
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

/// Errors from context creation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// OSMesaCreateContextExt refused the options.
    Create,
    /// OSMesaMakeCurrent refused the size or the context is current in another thread.
    MakeCurrent,
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Create => write!(f, "context creation failed"),
            Error::MakeCurrent => write!(f, "making the context current failed"),
        }
    }
}

impl std::error::Error for Error {}

/// An RGBA8 context that owns its color buffer.
pub struct Context {
    handle: OSMesaContext,
    buffer: Vec<u8>,
    width: u32,
    height: u32,
}

impl Context {
    pub fn new(width: u32, height: u32, opts: ContextOptions) -> Result<Context, Error> {
        // SAFETY: no share context (NULL is allowed).
        let handle = unsafe {
            OSMesaCreateContextExt(GL_RGBA, opts.depth_bits, opts.stencil_bits, opts.accum_bits, std::ptr::null_mut())
        };
        if handle.is_null() {
            return Err(Error::Create);
        }
        let n = (width as usize).checked_mul(height as usize).and_then(|n| n.checked_mul(4)).ok_or(Error::Create)?;
        Ok(Context { handle, buffer: vec![0; n], width, height })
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
