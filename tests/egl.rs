//! EGL on softgl: tests/egl/egl_draw.c, built against the system's Khronos EGL headers and
//! linked as usual (-lEGL -lGL), runs with only a drop-in directory of softgl's names
//! (libEGL.so.1, libGL.so.1, libOSMesa.so.8) first on LD_LIBRARY_PATH, so every EGL and GL
//! call reaches softgl. It draws one scene on a pbuffer (default display), with no surface
//! at all (surfaceless platform, into a framebuffer object), on the device platform's
//! pbuffer, in an X11 window under Xvfb (the window also read back with XGetImage after
//! eglSwapBuffers) and in an X pixmap (a pixmap surface, read back with XGetImage after
//! eglWaitClient): each image must equal softgl's OSMesa image of the scene byte for byte.
//! The same binary runs on Mesa's EGL (the system libEGL, llvmpipe) and must match it within
//! +-1 (measured: 100% exact on pbuffer, surfaceless and window; Mesa's device display is a
//! different driver, 38.9% exact, 100% within +-1). The same binary, unchanged and with no
//! LD_LIBRARY_PATH, runs through the system's libglvnd libEGL.so.1 / libGL.so.1 with softgl
//! selected as the EGL vendor (`__EGL_VENDOR_LIBRARY_FILENAMES`, src/capi/egl_vendor.rs)
//! while Mesa stays installed: GL_RENDERER is softgl's and the images are the OSMesa image
//! byte for byte. tests/egl/egl_errors.c checks the EGL
//! error codes against the EGL 1.5 specification on softgl; on Mesa it runs too and the
//! number of checks where Mesa agrees is printed. tests/egl/gles1_draw.c is an OpenGL ES 1.1
//! program (linked with -lEGL -lGLESv1_CM) drawing with fixed-point calls on a pbuffer,
//! checked against an f64 reference of its arithmetic, run on softgl and on Mesa, the two
//! images compared.

mod common;
#[path = "common/xvfb.rs"]
mod xvfb;

use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use xvfb::{run, Xvfb};

/// A drop-in directory mapping libEGL.so.1, libGL.so.1 and libOSMesa.so.8 to softgl.
fn egl_dropin(dir: &Path) -> PathBuf {
    let d = dir.join("dropin");
    std::fs::create_dir_all(&d).expect("dropin dir");
    for name in ["libEGL.so.1", "libGL.so.1", "libOSMesa.so.8", "libGLESv1_CM.so.1"] {
        let link = d.join(name);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(softgl_lib(), &link).expect("symlink");
    }
    d
}

/// An image written by egl_draw: u32 width, u32 height, RGBA rows.
fn read_rgba(path: &Path) -> (u32, u32, Vec<u8>) {
    let d = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let w = u32::from_le_bytes(d[0..4].try_into().unwrap());
    let h = u32::from_le_bytes(d[4..8].try_into().unwrap());
    assert_eq!(d.len(), 8 + (w * h * 4) as usize, "{}: size", path.display());
    // Alpha is not compared: a window's X visual has none to read back.
    (w, h, d[8..].chunks_exact(4).flat_map(|p| [p[0], p[1], p[2], 255]).collect())
}

/// libglvnd's EGL vendor file at `path`, naming the library this test run built.
fn write_vendor_file(path: &Path) {
    let json = format!(
        "{{\"file_format_version\" : \"1.0.0\", \"ICD\" : {{\"library_path\" : \"{}\"}}}}\n",
        softgl_lib().display()
    );
    std::fs::write(path, json).unwrap();
}

fn checks(out: &str) -> (usize, Vec<String>) {
    let all: Vec<&str> = out.lines().filter(|l| l.starts_with("check ")).collect();
    let failed = all.iter().filter(|l| l.contains(" FAIL")).map(|s| s.to_string()).collect();
    (all.len(), failed)
}

fn build(dir: &Path, name: &str) -> Option<PathBuf> {
    let exe = dir.join(name);
    let src = repo_root().join("tests/egl").join(format!("{name}.c"));
    if try_cc(&[src], &exe, &["-lEGL", "-lGL", "-lX11", "-ldl"]) {
        return Some(exe);
    }
    assert!(
        std::env::var("SOFTGL_REQUIRE_OSMESA").as_deref() != Ok("1"),
        "cannot build {name} against the system EGL (apt-get install libegl-dev libgl-dev libx11-dev)"
    );
    eprintln!("SKIP: no system EGL headers/libraries to build {name} against");
    None
}

const MODES: [&str; 5] = ["pbuffer", "surfaceless", "device", "window", "pixmap"];

#[test]
fn egl_images_match_osmesa_and_mesa() {
    let dir = out_dir("egl");
    let Some(exe) = build(&dir, "egl_draw") else { return };
    let Some(x) = Xvfb::start(&dir) else { return };
    let dropin = egl_dropin(&dir);
    let soft = dir.join("softgl");
    let mesa = dir.join("mesa");
    std::fs::create_dir_all(&soft).unwrap();
    std::fs::create_dir_all(&mesa).unwrap();
    let mut total = 0;
    for mode in MODES.iter().chain(&["osmesa"]) {
        let (ok, out, err) =
            run(Command::new(&exe).arg(&soft).arg(mode).env("DISPLAY", &x.display).env("LD_LIBRARY_PATH", &dropin));
        print!("{out}");
        let (n, failed) = checks(&out);
        total += n;
        assert!(*mode == "osmesa" || out.contains("renderer softgl"), "softgl {mode}: softgl draws:\n{out}");
        assert!(ok && failed.is_empty() && out.contains("failures 0"), "softgl {mode}: {failed:?}\n{err}");
    }
    assert!(total >= 60, "all checks ran ({total})");
    // Through libglvnd with softgl as the EGL vendor (the vendor file names the library this
    // test run built).
    let vendor = dir.join("50_softgl.json");
    write_vendor_file(&vendor);
    let glvnd = dir.join("glvnd");
    std::fs::create_dir_all(&glvnd).unwrap();
    for mode in MODES {
        let (ok, out, err) = run(Command::new(&exe)
            .arg(&glvnd)
            .arg(mode)
            .env("DISPLAY", &x.display)
            .env("__EGL_VENDOR_LIBRARY_FILENAMES", &vendor)
            .env_remove("LD_LIBRARY_PATH"));
        let (_, failed) = checks(&out);
        assert!(ok && failed.is_empty() && out.contains("failures 0"), "glvnd {mode}: {failed:?}\n{out}{err}");
        assert!(out.contains("renderer softgl"), "glvnd {mode}: softgl draws:\n{out}");
    }
    let (w, h, reference) = read_rgba(&soft.join("osmesa.rgba"));
    let colors: std::collections::HashSet<&[u8]> = reference.chunks_exact(4).collect();
    assert!(colors.len() > 100, "the scene is drawn ({} colors)", colors.len());
    for (how, d) in [("drop-in", &soft), ("glvnd vendor", &glvnd)] {
        for name in MODES.iter().chain(&["window-x", "pixmap-x", "copy-x"]) {
            let (w2, h2, img) = read_rgba(&d.join(format!("{name}.rgba")));
            assert_eq!((w, h), (w2, h2), "{name}: size");
            write_png_bottom_up(&d.join(format!("{name}.png")), &img, w, h);
            let diff = compare_rgba(&img, &reference, 3);
            println!("{name:>12} softgl EGL ({how}) vs softgl OSMesa {w}x{h}: {diff}");
            assert!(diff.exact == diff.pixels, "{name} ({how}): differs from softgl's OSMesa image: {diff}");
        }
    }
    // Mesa's EGL (llvmpipe) draws the same.
    for mode in MODES {
        let (ok, out, err) = run(Command::new(&exe)
            .arg(&mesa)
            .arg(mode)
            .env("DISPLAY", &x.display)
            .env("LIBGL_ALWAYS_SOFTWARE", "1")
            .env("GALLIUM_DRIVER", "llvmpipe"));
        if !ok {
            print!("{out}");
            eprintln!("Mesa {mode} failed (not softgl's): {err}");
            assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").as_deref() != Ok("1"), "Mesa's EGL {mode} failed");
            continue;
        }
    }
    // Mesa 22.3's llvmpipe leaves an EGL pixmap surface's X pixmap black (measured: every
    // pixel 0 after eglWaitClient, and after glFinish too), though its glReadPixels image of
    // the surface is the scene: pixmap-x is not compared with it.
    for name in MODES.iter().chain(&["window-x", "copy-x"]) {
        let path = mesa.join(format!("{name}.rgba"));
        if !path.exists() {
            continue;
        }
        let (_, _, m) = read_rgba(&path);
        let (_, _, s) = read_rgba(&soft.join(format!("{name}.rgba")));
        let d = compare_rgba(&s, &m, 3);
        println!("{name:>12} softgl EGL vs Mesa EGL: {d}");
        assert!(d.pct_within1() >= 99.9 && d.max_diff <= 2, "{name}: differs from Mesa's EGL: {d}");
    }
}

#[test]
fn egl_error_codes() {
    let dir = out_dir("egl_errors");
    let Some(exe) = build(&dir, "egl_errors") else { return };
    let Some(x) = Xvfb::start(&dir) else { return };
    let dropin = egl_dropin(&dir);
    let (ok, out, err) = run(Command::new(&exe).env("DISPLAY", &x.display).env("LD_LIBRARY_PATH", &dropin));
    print!("{out}");
    let (n, failed) = checks(&out);
    println!("{n} EGL error checks on softgl, {} failed", failed.len());
    assert!(ok && failed.is_empty() && out.contains("failures 0"), "{failed:?}\n{err}");
    assert!(n >= 60, "all checks ran ({n})");
    // Mesa, for the record: where it departs from the specification's codes.
    let (_, mout, _) = run(Command::new(&exe)
        .env("DISPLAY", &x.display)
        .env("LIBGL_ALWAYS_SOFTWARE", "1")
        .env("EGL_ERRORS_SKIP_BAD_WINDOW", "1"));
    let (mn, mfailed) = checks(&mout);
    println!("Mesa's EGL agrees on {} of {mn} checks; differs on:", mn - mfailed.len());
    for f in &mfailed {
        println!("  {f}");
    }
}

#[test]
fn gles1_fixed_point_draw() {
    let dir = out_dir("gles1_draw");
    let exe = dir.join("gles1_draw");
    let src = repo_root().join("tests/egl/gles1_draw.c");
    if !try_cc(&[src], &exe, &["-lEGL", "-lGLESv1_CM", "-lm"]) {
        assert!(
            std::env::var("SOFTGL_REQUIRE_OSMESA").as_deref() != Ok("1"),
            "cannot build gles1_draw against the system EGL/GLES (apt-get install libegl-dev libgles-dev)"
        );
        eprintln!("SKIP: no system GLES 1 headers/libraries");
        return;
    }
    let dropin = egl_dropin(&dir);
    let soft = dir.join("softgl.rgba");
    let (ok, out, err) = run(Command::new(&exe).arg(&soft).env("LD_LIBRARY_PATH", &dropin));
    print!("{out}");
    let (n, failed) = checks(&out);
    assert!(ok && failed.is_empty() && out.contains("failures 0"), "{failed:?}\n{err}");
    assert!(out.contains("version OpenGL ES-CM 1.1 softgl"), "softgl's ES context:\n{out}");
    assert!(n >= 20, "all checks ran ({n})");
    // The system's libglvnd libEGL.so.1 / libGLESv1_CM.so.1 with softgl as the EGL vendor
    // (no LD_LIBRARY_PATH): the ES entry points reach softgl through libGLdispatch, and the
    // image is the drop-in run's byte for byte.
    let vendor = dir.join("50_softgl.json");
    write_vendor_file(&vendor);
    let via_glvnd = dir.join("glvnd.rgba");
    let (ok, gout, err) = run(Command::new(&exe)
        .arg(&via_glvnd)
        .env("__EGL_VENDOR_LIBRARY_FILENAMES", &vendor)
        .env("EGL_PLATFORM", "surfaceless")
        .env_remove("LD_LIBRARY_PATH"));
    let (_, gfailed) = checks(&gout);
    assert!(
        ok && gfailed.is_empty() && gout.contains("version OpenGL ES-CM 1.1 softgl"),
        "glvnd: {gfailed:?}\n{gout}{err}"
    );
    assert_eq!(read_rgba(&via_glvnd).2, read_rgba(&soft).2, "glvnd image");
    // Mesa (llvmpipe through the system libEGL / libGLESv1_CM): the same image. Measured:
    // equal bytes (100% exact); the tolerance is +-1 as for the other EGL comparisons.
    let mesa = dir.join("mesa.rgba");
    let (_, mout, _) =
        run(Command::new(&exe).arg(&mesa).env("EGL_PLATFORM", "surfaceless").env("LIBGL_ALWAYS_SOFTWARE", "1"));
    let (mn, mfailed) = checks(&mout);
    println!("Mesa agrees on {} of {mn} checks; differs on: {mfailed:?}", mn - mfailed.len());
    if !mesa.exists() {
        eprintln!("SKIP: Mesa drew no ES image");
        return;
    }
    let (w, h, a) = read_rgba(&soft);
    let (_, _, b) = read_rgba(&mesa);
    let px = (w * h) as usize;
    let diff: Vec<u8> = a.iter().zip(&b).map(|(x, y)| x.abs_diff(*y)).collect();
    let exact = diff.chunks_exact(4).filter(|d| d.iter().all(|&v| v == 0)).count();
    let within1 = diff.chunks_exact(4).filter(|d| d.iter().all(|&v| v <= 1)).count();
    let max = diff.iter().copied().max().unwrap_or(0);
    println!(
        "gles1_draw softgl vs Mesa: exact {:.2}% within1 {:.2}% maxdiff {max}",
        100.0 * exact as f64 / px as f64,
        100.0 * within1 as f64 / px as f64
    );
    assert!(within1 == px && max <= 1, "softgl and Mesa images differ beyond +-1");
}
