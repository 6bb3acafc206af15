//! libFuzzer target: the input's bytes are the generator's decisions (8 bytes each), so
//! libFuzzer's mutations steer the same legal GL call streams softgl-fuzz makes from seeds,
//! against softgl linked in (instrumented for coverage). A guard-page fault or a content-check
//! failure (a panic here) is a crash libFuzzer reports and minimizes.
#![no_main]

use libfuzzer_sys::fuzz_target;
use softgl_fuzz::{gen, lib_gl, sys};
use std::ffi::{c_void, CString};
use std::sync::OnceLock;

fn lib() -> &'static lib_gl::Lib {
    static LIB: OnceLock<lib_gl::Lib> = OnceLock::new();
    LIB.get_or_init(|| {
        sys::set_in_process();
        sys::new_report();
        let sym = |name: &str| -> *mut c_void {
            let n = CString::new(name).unwrap();
            // SAFETY: a NUL-terminated name; softgl answers its own gl*/OSMesa* entry points.
            let p = unsafe { softgl::capi::osmesa::OSMesaGetProcAddress(n.as_ptr()) };
            p.map_or(std::ptr::null_mut(), |f| f as *mut c_void)
        };
        lib_gl::Lib::from_lookup("softgl (linked)", &sym).expect("softgl's OSMesa entry points")
    })
}

fuzz_target!(|data: &[u8]| {
    let rng = gen::Rng::from_bytes(data);
    gen::Fz::with_rng(lib(), rng, 0, 2000, false).run();
});
