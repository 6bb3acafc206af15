//! Programs built against the system's Mesa headers and libraries, run unchanged on softgl
//! through the drop-in names (libOSMesa.so.8 and libGL.so.1 mapped to libsoftgl.so in
//! LD_LIBRARY_PATH), as a user of a prebuilt binary would: a binary that calls ARB/EXT
//! entry points must load and draw the same image with them as with the core names
//! (tests/dropin/ext_names.c checks that itself), and that image must match Mesa's.

mod common;

use common::*;
use std::path::Path;
use std::process::Command;

const W: usize = 96;
const H: usize = 64;

/// libOSMesa.so.8 and libGL.so.1 -> softgl.
fn osmesa_dropin(dir: &Path) -> std::path::PathBuf {
    let d = dropin_dir(dir, &softgl_lib(), false);
    let link = d.join("libOSMesa.so.8");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(softgl_lib(), &link).expect("symlink");
    d
}

fn run(exe: &Path, image: &Path, dropin: Option<&Path>) -> (bool, String) {
    let mut cmd = Command::new(exe);
    cmd.arg(image);
    match dropin {
        Some(d) => {
            cmd.env("LD_LIBRARY_PATH", d).env("EXT_NAMES_SAME_ADDRESS", "1");
        }
        None => {
            cmd.envs(MESA_LLVMPIPE_ENV.iter().copied());
        }
    }
    let out = cmd.output().expect("run program");
    let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
    text.push_str(&String::from_utf8_lossy(&out.stderr));
    (out.status.success(), text)
}

#[test]
fn extension_names_from_a_mesa_built_binary() {
    let dir = out_dir("dropin");
    if mesa_osmesa().is_none() {
        return;
    }
    // Built with the system's GL/gl.h, GL/glext.h and GL/osmesa.h, linked against Mesa.
    let exe = dir.join("ext_names");
    let src = repo_root().join("tests/dropin/ext_names.c");
    let out = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-O1", "-Wall"])
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .args(["-lOSMesa", "-lGL"])
        .output()
        .expect("cc");
    assert!(out.status.success(), "building against the system Mesa failed:\n{}", String::from_utf8_lossy(&out.stderr));

    let dropin = osmesa_dropin(&dir.join("lib"));
    let (ok, text) = run(&exe, &dir.join("softgl.rgba"), Some(&dropin));
    println!("softgl:\n{text}");
    assert!(ok, "the Mesa-built program failed on softgl:\n{text}");
    assert!(text.contains("GL_VERSION 1.5 softgl"), "the drop-in run did not reach softgl:\n{text}");

    let (mesa_ok, mesa_text) = run(&exe, &dir.join("mesa.rgba"), None);
    println!("mesa:\n{mesa_text}");
    assert!(mesa_ok, "the program failed on Mesa (the reference):\n{mesa_text}");

    let a = std::fs::read(dir.join("softgl.rgba")).expect("softgl image");
    let b = std::fs::read(dir.join("mesa.rgba")).expect("mesa image");
    assert_eq!(a.len(), W * H * 4);
    assert_eq!(b.len(), W * H * 4);
    write_png_bottom_up(&dir.join("softgl.png"), &a, W as u32, H as u32);
    write_png_bottom_up(&dir.join("mesa.png"), &b, W as u32, H as u32);
    let d = compare_rgba(&a, &b, 4);
    println!(
        "softgl vs Mesa llvmpipe: {:.2}% exact, {:.2}% within +-1, max diff {}",
        d.pct_exact(),
        d.pct_within1(),
        d.max_diff
    );
    // Measured: byte-identical to llvmpipe (a few pixels of slack for rounding).
    assert!(d.pct_exact() >= 99.9 && d.max_diff <= 2, "image too far from Mesa's: {d:?}");
}

/// A program built with `pkg-config --cflags --libs osmesa gl` against
/// target/<profile>/dropin/pkgconfig runs on softgl without LD_LIBRARY_PATH (the .pc files
/// carry an rpath to the drop-in directory): GL_RENDERER is softgl's, not Mesa's.
#[test]
fn pkg_config_build_runs_on_softgl() {
    let dir = out_dir("dropin_pkgconfig");
    // target/<profile>/dropin/pkgconfig (the test binary is in target/<profile>/deps).
    let lib_dir = softgl_lib_dir();
    let pc_dir = lib_dir.parent().unwrap_or(&lib_dir).join("dropin").join("pkgconfig");
    assert!(pc_dir.join("osmesa.pc").is_file(), "{} made by build.rs", pc_dir.display());
    // PKG_CONFIG_LIBDIR, not _PATH: the system's own gl.pc and osmesa.pc must not answer.
    let flags = Command::new("pkg-config")
        .args(["--cflags", "--libs", "osmesa", "gl"])
        .env("PKG_CONFIG_LIBDIR", &pc_dir)
        .output();
    let flags = match flags {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).into_owned(),
        r => {
            assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "pkg-config failed: {r:?}");
            eprintln!("SKIP: pkg-config not available ({r:?})");
            return;
        }
    };
    println!("pkg-config: {}", flags.trim());
    assert!(flags.contains("-Wl,-rpath,"), "rpath in the flags: {flags}");
    let src = dir.join("renderer.c");
    std::fs::write(
        &src,
        "#include <GL/osmesa.h>\n#include <GL/gl.h>\n#include <stdio.h>\nint main(void) {\n  static unsigned char b[4 * 4 * 4];\n  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);\n  if (!c || !OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 4, 4)) return 1;\n  printf(\"%s\\n\", (const char *)glGetString(GL_RENDERER));\n  return 0;\n}\n",
    )
    .unwrap();
    let exe = dir.join("renderer");
    let mut cmd = Command::new("cc");
    cmd.arg(&src).arg("-o").arg(&exe).args(flags.split_whitespace());
    let st = cmd.status().expect("cc");
    assert!(st.success(), "cc {flags}");
    let out = Command::new(&exe).env_remove("LD_LIBRARY_PATH").output().expect("run");
    let text = String::from_utf8_lossy(&out.stdout);
    println!("GL_RENDERER: {}", text.trim());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(text.starts_with("softgl"), "ran on softgl: {text}");
}
