//! The library under test, opened with dlopen: the GL table (generated) and the OSMesa calls.

use crate::table::*;
use std::ffi::{c_void, CString};

pub type OsCtx = *mut c_void;

type CreateExt = unsafe extern "C" fn(GLenum, GLint, GLint, GLint, OsCtx) -> OsCtx;
type Destroy = unsafe extern "C" fn(OsCtx);
type MakeCurrent = unsafe extern "C" fn(OsCtx, *mut c_void, GLenum, GLsizei, GLsizei) -> GLboolean;
type GetCurrent = unsafe extern "C" fn() -> OsCtx;
type PixelStore = unsafe extern "C" fn(GLint, GLint);
type GetIntegerv = unsafe extern "C" fn(GLint, *mut GLint);
type GetBuffer = unsafe extern "C" fn(OsCtx, *mut GLint, *mut GLint, *mut GLint, *mut *mut c_void) -> GLboolean;

pub struct Osm {
    pub create_ext: CreateExt,
    pub destroy: Destroy,
    pub make_current: MakeCurrent,
    pub get_current: GetCurrent,
    pub pixel_store: PixelStore,
    pub get_integerv: GetIntegerv,
    pub get_depth_buffer: GetBuffer,
    pub get_color_buffer: GetBuffer,
}

pub struct Lib {
    pub gl: Gl,
    pub os: Osm,
}

pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;

impl Lib {
    /// dlopen `path` and look every entry point up.
    pub fn open(path: &str) -> Result<Lib, String> {
        let c = CString::new(path).map_err(|e| e.to_string())?;
        // SAFETY: dlopen of a caller-named library (its constructors run here).
        let h = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if h.is_null() {
            // SAFETY: dlerror returns a C string or null.
            let e = unsafe { libc::dlerror() };
            let msg = if e.is_null() {
                "?".to_string()
            } else {
                // SAFETY: non-null C string from dlerror.
                unsafe { std::ffi::CStr::from_ptr(e) }.to_string_lossy().into_owned()
            };
            return Err(format!("dlopen {path}: {msg}"));
        }
        let sym = |name: &str| -> *mut c_void {
            let n = CString::new(name).unwrap();
            // SAFETY: `h` is a live handle from dlopen.
            unsafe { libc::dlsym(h, n.as_ptr()) }
        };
        Lib::from_lookup(path, &sym)
    }

    /// Look every entry point up with `sym` (dlsym, or a linked library's GetProcAddress).
    pub fn from_lookup(path: &str, sym: &dyn Fn(&str) -> *mut c_void) -> Result<Lib, String> {
        let need = |name: &str| -> Result<*mut c_void, String> {
            let p = sym(name);
            if p.is_null() {
                Err(format!("{path} has no {name}"))
            } else {
                Ok(p)
            }
        };
        // SAFETY: each symbol is the OSMesa entry point of that name with GL/osmesa.h's signature.
        let os = unsafe {
            Osm {
                create_ext: std::mem::transmute::<*mut c_void, CreateExt>(need("OSMesaCreateContextExt")?),
                destroy: std::mem::transmute::<*mut c_void, Destroy>(need("OSMesaDestroyContext")?),
                make_current: std::mem::transmute::<*mut c_void, MakeCurrent>(need("OSMesaMakeCurrent")?),
                get_current: std::mem::transmute::<*mut c_void, GetCurrent>(need("OSMesaGetCurrentContext")?),
                pixel_store: std::mem::transmute::<*mut c_void, PixelStore>(need("OSMesaPixelStore")?),
                get_integerv: std::mem::transmute::<*mut c_void, GetIntegerv>(need("OSMesaGetIntegerv")?),
                get_depth_buffer: std::mem::transmute::<*mut c_void, GetBuffer>(need("OSMesaGetDepthBuffer")?),
                get_color_buffer: std::mem::transmute::<*mut c_void, GetBuffer>(need("OSMesaGetColorBuffer")?),
            }
        };
        Ok(Lib { gl: Gl::load(sym), os })
    }
}
