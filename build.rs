//! Makes target/<profile>/dropin/: the library names legacy programs load (libGL.so.1,
//! libEGL.so.1, libOSMesa.so.8, libglut.so.3, ...) as links to softgl's libsoftgl.so and
//! headless libglut.so in the profile directory, libglvnd's EGL vendor file for softgl
//! (glvnd/egl_vendor.d/50_softgl.json), and pkg-config files (gl, osmesa, glut) pointing at
//! this repository's include/ and at the drop-in directory. The links are made before the
//! libraries exist and resolve once `cargo build` has put them there; nothing outside
//! target/ is touched, and nothing at all when softgl is built as another crate's
//! dependency.

use std::path::{Path, PathBuf};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // libsoftgl.so's own references to its exported functions (the gl*/egl* addresses that
    // glXGetProcAddress, eglGetProcAddress and the glvnd vendor tables hand out, and calls
    // between entry points) bind to its own definitions, not to a same-named function of a
    // library loaded before it: as a glvnd vendor it sits beside libglvnd's libEGL.so.1 and
    // libGL.so.1, which export every one of those names as dispatch stubs that would lead
    // back into softgl without end.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-Bsymbolic-functions");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    // OUT_DIR is target/<profile>/build/<pkg>-<hash>/out.
    let Some(profile) = out.ancestors().nth(3) else { return };
    // Only for softgl's own build (its target/ or an explicit CARGO_TARGET_DIR): a crate
    // that depends on softgl gets no drop-in directory written into its target/.
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let own = profile.starts_with(manifest.join("target"))
        || std::env::var_os("CARGO_TARGET_DIR").is_some_and(|t| profile.starts_with(PathBuf::from(t)));
    println!("cargo:rerun-if-env-changed=CARGO_TARGET_DIR");
    if !own {
        return;
    }
    let dropin = profile.join("dropin");
    if std::fs::create_dir_all(&dropin).is_err() {
        return;
    }
    let links = [
        ("libGL.so.1", "libsoftgl.so"),
        ("libGL.so", "libsoftgl.so"),
        ("libEGL.so.1", "libsoftgl.so"),
        ("libEGL.so", "libsoftgl.so"),
        // OpenGL ES 1.1 (common profile): the same library, contexts from EGL.
        ("libGLESv1_CM.so.1", "libsoftgl.so"),
        ("libGLESv1_CM.so", "libsoftgl.so"),
        ("libOSMesa.so.8", "libsoftgl.so"),
        ("libOSMesa.so.6", "libsoftgl.so"),
        ("libOSMesa.so", "libsoftgl.so"),
        ("libglut.so.3", "libglut.so"),
        // Debian 12's freeglut soname.
        ("libglut.so.3.12", "libglut.so"),
        ("libglut.so", "libglut.so"),
    ];
    for (name, target) in links {
        let link = dropin.join(name);
        let _ = std::fs::remove_file(&link);
        let _ = std::os::unix::fs::symlink(Path::new("..").join(target), &link);
    }
    // libglvnd's EGL vendor file: `__EGL_VENDOR_LIBRARY_FILENAMES=<this file>` makes the
    // system libEGL.so.1 load softgl as its vendor (absolute path: glvnd resolves a bare
    // name through the loader's search path, where Mesa's libraries are).
    // The vendor library name is in a directory of its own, dropin/glvnd/, which holds no
    // libGL.so.1 or libEGL.so.1 to shadow the system's dispatchers.
    let glvnd = dropin.join("glvnd");
    let vendor_dir = glvnd.join("egl_vendor.d");
    if std::fs::create_dir_all(&vendor_dir).is_ok() {
        let link = glvnd.join("libEGL_softgl.so.0");
        let _ = std::fs::remove_file(&link);
        let _ = std::os::unix::fs::symlink(Path::new("../..").join("libsoftgl.so"), &link);
        let json = format!(
            "{{\n    \"file_format_version\" : \"1.0.0\",\n    \"ICD\" : {{\n        \"library_path\" : \"{}\"\n    }}\n}}\n",
            glvnd.join("libEGL_softgl.so.0").display()
        );
        let _ = std::fs::write(vendor_dir.join("50_softgl.json"), json);
    }
    // libglvnd's GLX vendor: `__GLX_VENDOR_LIBRARY_NAME=softgl` makes the system libGLX.so.0
    // dlopen `libGLX_softgl.so.0` by that bare name (it takes no path), found through
    // `LD_LIBRARY_PATH=<dropin>/glvnd`.
    let link = glvnd.join("libGLX_softgl.so.0");
    let _ = std::fs::remove_file(&link);
    let _ = std::os::unix::fs::symlink(Path::new("../..").join("libsoftgl.so"), &link);
    let include = Path::new(env!("CARGO_MANIFEST_DIR")).join("include");
    // The libraries have no SONAME (one file answers to libGL.so.1 and libOSMesa.so.8), so a
    // program linked through these records the drop-in name it was linked with; the rpath
    // makes that name resolve to softgl at run time without LD_LIBRARY_PATH (without it the
    // loader would take the system's Mesa library of the same name).
    let pc = |name: &str, desc: &str, libs: &str| {
        format!(
            "prefix={}\nincludedir={}\nlibdir={}\n\nName: {name}\nDescription: {desc}\nVersion: {}\nCflags: -I${{includedir}}\nLibs: -L${{libdir}} -Wl,-rpath,${{libdir}} {libs}\n",
            dropin.display(),
            include.display(),
            dropin.display(),
            env!("CARGO_PKG_VERSION")
        )
    };
    let pkgconfig = dropin.join("pkgconfig");
    let _ = std::fs::create_dir_all(&pkgconfig);
    let files = [
        ("gl.pc", pc("gl", "softgl: OpenGL 1.5 on a software rasterizer", "-lGL")),
        ("osmesa.pc", pc("osmesa", "softgl's OSMesa API", "-lOSMesa")),
        ("glut.pc", pc("glut", "softgl's headless GLUT", "-lglut")),
    ];
    for (name, text) in files {
        let _ = std::fs::write(pkgconfig.join(name), text);
    }
}
