//! The OSMesa and GL entry points GLUT itself calls, resolved when first needed from the
//! process (the libGL/libOSMesa the program is linked against: softgl's or Mesa's), else
//! from `SOFTGL_GLUT_OSMESA` or libOSMesa.so.8. Resolving at run time is what lets one
//! libglut run on either implementation.

use std::ffi::{c_void, CString};
use std::sync::OnceLock;

type GLenum = u32;

macro_rules! api {
    ($($name:ident : fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// Function pointers into the OSMesa implementation in use.
        #[allow(non_snake_case)]
        pub struct Api {
            $(pub $name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl Api {
            fn load() -> Result<Api, String> {
                Ok(Api {
                    $($name: {
                        let p = resolve(stringify!($name))?;
                        // SAFETY: `p` is the non-null address of the C function of this name,
                        // whose signature is the one the OSMesa/GL headers declare.
                        unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(p) }
                    },)*
                })
            }
        }
    };
}

api! {
    OSMesaCreateContextExt: fn(GLenum, i32, i32, i32, *mut c_void) -> *mut c_void;
    OSMesaMakeCurrent: fn(*mut c_void, *mut c_void, GLenum, i32, i32) -> u8;
    OSMesaDestroyContext: fn(*mut c_void);
    OSMesaGetProcAddress: fn(*const libc::c_char) -> *mut c_void;
    glFinish: fn();
    glViewport: fn(i32, i32, i32, i32);
    glBegin: fn(GLenum);
    glEnd: fn();
    glVertex3d: fn(f64, f64, f64);
    glNormal3d: fn(f64, f64, f64);
    glEnable: fn(GLenum);
    glPushAttrib: fn(GLenum);
    glPopAttrib: fn();
    glPushMatrix: fn();
    glPopMatrix: fn();
    glRotated: fn(f64, f64, f64, f64);
    glScaled: fn(f64, f64, f64);
    glTranslated: fn(f64, f64, f64);
    glMap2f: fn(GLenum, f32, f32, i32, i32, f32, f32, i32, i32, *const f32);
    glMapGrid2d: fn(i32, f64, f64, i32, f64, f64);
    glEvalMesh2: fn(GLenum, i32, i32, i32, i32);
}

fn resolve(name: &str) -> Result<*mut c_void, String> {
    let c = CString::new(name).expect("no NUL in symbol names");
    // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name has no preconditions.
    let p = unsafe { libc::dlsym(libc::RTLD_DEFAULT, c.as_ptr()) };
    if !p.is_null() {
        return Ok(p);
    }
    let lib = fallback_library();
    if !lib.is_null() {
        // SAFETY: `lib` is a handle from dlopen; the name is NUL-terminated.
        let p = unsafe { libc::dlsym(lib, c.as_ptr()) };
        if !p.is_null() {
            return Ok(p);
        }
    }
    Err(format!("{name} not found in the process or in the OSMesa library"))
}

fn fallback_library() -> *mut c_void {
    static LIB: OnceLock<usize> = OnceLock::new();
    *LIB.get_or_init(|| {
        let path = std::env::var("SOFTGL_GLUT_OSMESA").unwrap_or_else(|_| "libOSMesa.so.8".to_string());
        let c = CString::new(path).unwrap_or_default();
        // SAFETY: dlopen with a NUL-terminated path has no preconditions.
        unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_GLOBAL) as usize }
    }) as *mut c_void
}

/// The API, loaded on first use. A program whose OSMesa cannot be found is told why and
/// ends, as freeglut ends when it cannot open a display.
pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| match Api::load() {
        Ok(a) => a,
        Err(e) => crate::fatal(&format!("cannot find OSMesa: {e} (set SOFTGL_GLUT_OSMESA to a libOSMesa)")),
    })
}
