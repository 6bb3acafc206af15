//! GLX on softgl under Xvfb: (1) tests/glx/glx_triangles.c draws through GLX into X windows
//! (double- and single-buffered visuals, resizes followed at glXSwapBuffers and at
//! glViewport, an FBConfig window, a pbuffer, a pixmap),
//! reads the windows back with XGetImage and must match softgl's OSMesa image of the same drawing
//! exactly, besides its own checks of the GLX queries and error cases; the same program
//! with libX11 unloadable (SOFTGL_LIBX11) sees every GLX call fail cleanly. (2) The system
//! freeglut, linked as usual with -lglut -lGL and run with only libGL.so.1 mapped to
//! softgl, opens a window and draws; the window read back must equal the image softgl's
//! headless GLUT makes of the same program. Without Xvfb the tests print SKIP and pass,
//! unless SOFTGL_REQUIRE_OSMESA=1.

mod common;
#[path = "common/xvfb.rs"]
mod xvfb;

use common::*;
use std::path::Path;
use std::process::Command;
use xvfb::{run, Xvfb};

/// An image written by glx_triangles: u32 width, u32 height, RGB rows top-down; as RGBA.
fn read_rgb(path: &Path) -> (u32, u32, Vec<u8>) {
    let d = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let w = u32::from_le_bytes(d[0..4].try_into().unwrap());
    let h = u32::from_le_bytes(d[4..8].try_into().unwrap());
    assert_eq!(d.len(), 8 + (w * h * 3) as usize, "{}: size", path.display());
    (w, h, d[8..].chunks_exact(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect())
}

/// A binary PPM (P6, maxval 255) as RGBA.
fn read_ppm(path: &Path) -> (u32, u32, Vec<u8>) {
    let d = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut fields = Vec::new();
    let mut i = 0;
    while fields.len() < 4 {
        while d[i].is_ascii_whitespace() {
            i += 1;
        }
        let s = i;
        while !d[i].is_ascii_whitespace() {
            i += 1;
        }
        fields.push(String::from_utf8_lossy(&d[s..i]).into_owned());
    }
    assert_eq!(fields[0], "P6");
    let (w, h): (u32, u32) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let px = &d[i + 1..];
    assert_eq!(px.len(), (w * h * 3) as usize, "{}: size", path.display());
    (w, h, px.chunks_exact(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect())
}

fn save_png(path: &Path, w: u32, h: u32, rgba: &[u8]) {
    image::save_buffer(path, rgba, w, h, image::ExtendedColorType::Rgba8).expect("write png");
}

#[test]
fn glx_windows_match_osmesa() {
    let dir = out_dir("glx");
    // libsoftgl itself has no link-time X dependency.
    if let Ok(out) = Command::new("readelf").arg("-d").arg(softgl_lib()).output() {
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("NEEDED"), "readelf lists libsoftgl's dependencies");
        assert!(!text.contains("libX11"), "libsoftgl.so must not link libX11:\n{text}");
    }
    let Some(x) = Xvfb::start(&dir) else { return };
    let exe = dir.join("glx_triangles");
    cc_softgl(&[repo_root().join("tests/glx/glx_triangles.c")], &exe, &["-lX11"]);

    let (ok, out, err) = run(Command::new(&exe).arg(&dir).env("DISPLAY", &x.display));
    print!("{out}");
    eprint!("{err}");
    let checks: Vec<&str> = out.lines().filter(|l| l.starts_with("check ")).collect();
    // "check NAME ok|FAIL DETAIL", NAME possibly of several words.
    let failed: Vec<&&str> = checks.iter().filter(|l| !l.split_whitespace().any(|t| t == "ok")).collect();
    println!("{} GLX checks, {} failed", checks.len(), failed.len());
    assert!(ok && failed.is_empty() && out.contains("failures 0"), "GLX checks failed: {failed:?}\n{err}");
    assert!(checks.len() >= 44, "all checks ran ({})", checks.len());

    for name in ["double", "resized", "viewport", "single", "fbconfig", "pbuffer", "pixmap"] {
        let (w, h, win) = read_rgb(&dir.join(format!("{name}-window.rgb")));
        let (w2, h2, reference) = read_rgb(&dir.join(format!("{name}-osmesa.rgb")));
        assert_eq!((w, h), (w2, h2), "{name}: sizes");
        save_png(&dir.join(format!("{name}-window.png")), w, h, &win);
        let d = compare_rgba(&win, &reference, 3);
        println!("{name:>9} {w}x{h} window vs OSMesa: {d}");
        assert!(d.exact == d.pixels, "{name}: the window differs from softgl's OSMesa image: {d}");
        let colors: std::collections::HashSet<&[u8]> = win.chunks_exact(4).collect();
        assert!(colors.len() > 100, "{name}: the triangles are drawn ({} colors)", colors.len());
    }

    // Without libX11 every GLX call fails cleanly.
    let (ok, out, err) = run(Command::new(&exe)
        .arg("--no-x")
        .env("DISPLAY", &x.display)
        .env("SOFTGL_LIBX11", "/nonexistent/libX11.so.6"));
    print!("{out}");
    assert!(ok && out.contains("failures 0") && out.matches(" ok").count() == 6, "no-X11 checks failed:\n{out}{err}");
}

/// Whether libsoftgl exports `name`.
fn softgl_exports(name: &str) -> bool {
    let lib = std::ffi::CString::new(softgl_lib().to_string_lossy().as_bytes()).unwrap();
    let sym = std::ffi::CString::new(name).unwrap();
    // SAFETY: dlopen/dlsym/dlclose with NUL-terminated strings; nothing from the library is
    // called.
    unsafe {
        let h = libc::dlopen(lib.as_ptr(), libc::RTLD_LAZY | libc::RTLD_LOCAL);
        assert!(!h.is_null(), "dlopen libsoftgl");
        let found = !libc::dlsym(h, sym.as_ptr()).is_null();
        libc::dlclose(h);
        found
    }
}

#[test]
fn system_freeglut_on_glx() {
    let dir = out_dir("glx-freeglut");
    let src = repo_root().join("tests/glx/glut_window.c");
    let x_exe = dir.join("glut_window_x");
    let headless_exe = dir.join("glut_window");
    if !try_cc(std::slice::from_ref(&src), &x_exe, &["-DREAD_X", "-lglut", "-lGL", "-lX11"])
        || !try_cc(&[src], &headless_exe, &["-lglut", "-lGL"])
    {
        assert!(
            std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(),
            "could not build against the system freeglut/libGL/libX11 (apt-get install libglut-dev libgl-dev libx11-dev)"
        );
        eprintln!("SKIP: no system freeglut/libGL/libX11 to link against");
        return;
    }
    let Some(x) = Xvfb::start(&dir) else { return };

    // Only libGL.so.1 is softgl: the GLUT is the system freeglut.
    let gl_dir = dropin_dir(&dir.join("dropin-gl"), &softgl_lib(), false);
    let mut cmd = Command::new(&x_exe);
    let readback = dir.join("window.ppm");
    cmd.env("DISPLAY", &x.display).env("LD_LIBRARY_PATH", &gl_dir).env("GLX_READBACK", &readback);
    // freeglut is linked with BIND_NOW: every GL function it references (glBitmap and
    // glRasterPos2i among them) must be in libsoftgl for it to load at all.
    for f in ["glBitmap", "glRasterPos2i"] {
        assert!(softgl_exports(f), "{f} exported (freeglut needs it at load time)");
    }
    let (ok, xlog, err) = run(&mut cmd);
    print!("{xlog}");
    eprint!("{err}");
    assert!(ok, "the program failed on the system freeglut with softgl's GLX");
    assert_eq!(xlog.lines().collect::<Vec<_>>(), ["display 1 320x240", "display 2 320x240"], "freeglut's callbacks");
    let (w, h, win) = read_ppm(&readback);
    assert_eq!((w, h), (320, 240));
    save_png(&dir.join("window.png"), w, h, &win);

    // The same program on softgl's headless GLUT.
    let headless_dir = dropin_dir(&dir.join("dropin-headless"), &softgl_lib(), true);
    let png = dir.join("headless.png");
    let (ok, hlog, err) = run(Command::new(&headless_exe)
        .env("LD_LIBRARY_PATH", &headless_dir)
        .env("SOFTGL_GLUT_OUTPUT", &png)
        .env_remove("DISPLAY"));
    eprint!("{err}");
    assert!(ok, "the program failed on the headless GLUT");
    assert_eq!(hlog, xlog, "the same callbacks on both GLUTs");
    let img = image::open(&png).expect("headless frame").to_rgba8();
    assert_eq!(img.dimensions(), (w, h));
    let d = compare_rgba(&win, img.as_raw(), 3);
    println!("freeglut window vs headless GLUT {w}x{h}: {d}");
    let lit = win.chunks_exact(4).filter(|p| p[0] > 60 || p[1] > 60 || p[2] > 90).count();
    assert!(lit > 5000, "the scene is drawn ({lit} bright pixels)");
    assert!(d.exact == d.pixels, "the X window differs from the headless GLUT frame: {d}");
}

/// GLX errors reach the application's X error handler with the specification's codes and
/// the GLX request's minor opcode (tests/glx/glx_errors.c lists the cases), with and
/// without XInitThreads (the display's lock is taken around the handler's call, which itself
/// makes a request there).
#[test]
fn glx_errors_reach_the_handler() {
    let dir = out_dir("glx_errors");
    let Some(x) = Xvfb::start(&dir) else { return };
    let exe = dir.join("glx_errors");
    cc_softgl(&[repo_root().join("tests/glx/glx_errors.c")], &exe, &["-lX11"]);
    for args in [&[][..], &["--threads"][..]] {
        let (ok, out, err) = run(Command::new(&exe).args(args).env("DISPLAY", &x.display));
        print!("{out}");
        eprint!("{err}");
        let checks = out.lines().filter(|l| l.starts_with("check ")).count();
        let failed: Vec<&str> = out.lines().filter(|l| l.starts_with("check ") && l.contains(" FAIL")).collect();
        assert!(ok && failed.is_empty() && out.contains("failures 0"), "{args:?}: {failed:?}\n{err}");
        assert!(checks >= 50, "{args:?}: all checks ran ({checks})");
    }
}

/// A GLX drawable owns its buffers (tests/glx/glx_buffers.c, hand-computed pixels): two
/// contexts on one window share its depth buffer, a context of another thread draws into
/// the same back buffer, front and back are separate images (glFlush shows front-buffer
/// drawing, glXSwapBuffers the back buffer, after which the front buffer reads what it
/// showed), GL_FRONT_AND_BACK draws and blends into both, a single-buffered window has only
/// the front buffer.
#[test]
fn glx_drawables_own_their_buffers() {
    let dir = out_dir("glx_buffers");
    let Some(x) = Xvfb::start(&dir) else { return };
    let exe = dir.join("glx_buffers");
    cc_softgl(&[repo_root().join("tests/glx/glx_buffers.c")], &exe, &["-lX11", "-lpthread"]);
    let (ok, out, err) = run(Command::new(&exe).env("DISPLAY", &x.display));
    print!("{out}");
    eprint!("{err}");
    let checks = out.lines().filter(|l| l.starts_with("check ")).count();
    let failed: Vec<&str> = out.lines().filter(|l| l.starts_with("check ") && l.contains(" FAIL")).collect();
    assert!(ok && failed.is_empty() && out.contains("failures 0"), "{failed:?}\n{err}");
    assert!(checks >= 34, "all checks ran ({checks})");
}

/// A window of a multisample config (tests/glx/glx_multisample.c): configs and queries,
/// a triangle whose every pixel equals the resolve of its 4x coverage computed in double
/// (llvmpipe's sample positions), the swap showing the resolved image, GL_MULTISAMPLE off,
/// glCopyPixels and glAccum reading resolved colors. The same program on Mesa's GLX
/// (llvmpipe) is run for its figures only: Mesa 22.3's multisample windows resolve to
/// halves (0, 128, 255; measured 80 of 3072 pixels off the 4-sample resolve, and its window
/// differs from its own glReadPixels), so softgl is held to the analytic image instead.
#[test]
fn multisample_windows_resolve() {
    let dir = out_dir("glx_multisample");
    let Some(x) = Xvfb::start(&dir) else { return };
    let exe = dir.join("glx_multisample");
    cc_softgl(&[repo_root().join("tests/glx/glx_multisample.c")], &exe, &["-lX11", "-lm"]);
    let ppm = dir.join("softgl.ppm");
    let (ok, out, err) = run(Command::new(&exe).arg(&ppm).env("DISPLAY", &x.display));
    print!("{out}");
    eprint!("{err}");
    let checks = out.lines().filter(|l| l.starts_with("check ")).count();
    let failed: Vec<&str> = out.lines().filter(|l| l.starts_with("check ") && l.contains(" FAIL")).collect();
    assert!(ok && failed.is_empty() && out.contains("failures 0"), "{failed:?}\n{err}");
    assert!(checks >= 11, "all checks ran ({checks})");
    let (w, h, win) = read_ppm(&ppm);
    save_png(&dir.join("softgl.png"), w, h, &win);

    let mesa_exe = dir.join("glx_multisample_mesa");
    if try_cc(&[repo_root().join("tests/glx/glx_multisample.c")], &mesa_exe, &["-lGL", "-lX11", "-lm"]) {
        let mppm = dir.join("mesa.ppm");
        let (_, mout, _) = run(Command::new(&mesa_exe)
            .arg(&mppm)
            .env("DISPLAY", &x.display)
            .env("LIBGL_ALWAYS_SOFTWARE", "1")
            .env("GALLIUM_DRIVER", "llvmpipe"));
        let mfailed = mout.lines().filter(|l| l.starts_with("check ") && l.contains(" FAIL")).count();
        println!("Mesa's GLX on the same program: {mfailed} checks fail");
        if mppm.exists() {
            let (mw, mh, mesa) = read_ppm(&mppm);
            assert_eq!((mw, mh), (w, h), "window sizes");
            println!("softgl window vs Mesa window: {}", compare_rgba(&win, &mesa, 3));
        }
    }
}

/// GLX_MESA_query_renderer (tests/glx/glx_query_renderer.c): value counts, the current
/// form agreeing, versions and strings matching glGetString, False/NULL for bad screens,
/// renderers, attributes and without a current context. The same program passes on Mesa's
/// GLX (run when it is there), so the checks are Mesa's behaviour too.
#[test]
fn query_renderer_answers_as_mesa() {
    let dir = out_dir("glx_query_renderer");
    let Some(x) = Xvfb::start(&dir) else { return };
    let src = repo_root().join("tests/glx/glx_query_renderer.c");
    let exe = dir.join("glx_query_renderer");
    cc_softgl(std::slice::from_ref(&src), &exe, &["-lX11"]);
    let check = |out: &str, ok: bool, who: &str| {
        let checks = out.lines().filter(|l| l.starts_with("check ")).count();
        let failed: Vec<&str> = out.lines().filter(|l| l.starts_with("check ") && l.contains(" FAIL")).collect();
        assert!(ok && failed.is_empty() && out.contains("failures 0"), "{who}: {failed:?}\n{out}");
        assert!(checks >= 12, "{who}: all checks ran ({checks})");
    };
    let (ok, out, err) = run(Command::new(&exe).env("DISPLAY", &x.display));
    print!("{out}");
    eprint!("{err}");
    check(&out, ok, "softgl");
    let mesa_exe = dir.join("glx_query_renderer_mesa");
    if try_cc(&[src], &mesa_exe, &["-lGL", "-lX11"]) {
        let (ok, out, _) = run(Command::new(&mesa_exe).env("DISPLAY", &x.display).env("LIBGL_ALWAYS_SOFTWARE", "1"));
        println!("Mesa's GLX:\n{out}");
        check(&out, ok, "Mesa");
    }
}

/// glXUseXFont: the glyph lists light exactly the pixels XDrawString lights.
#[test]
fn use_x_font_matches_the_server() {
    let dir = out_dir("glx_xfont");
    let Some(x) = Xvfb::start(&dir) else { return };
    let exe = dir.join("glx_xfont");
    cc_softgl(&[repo_root().join("tests/glx/glx_xfont.c")], &exe, &["-lX11"]);
    let (ok, out, err) = run(Command::new(&exe).env("DISPLAY", &x.display));
    print!("{out}");
    eprint!("{err}");
    assert!(ok, "glx_xfont failed");
    let line = out.lines().find(|l| l.starts_with("lit ")).expect("result line");
    let f: Vec<&str> = line.split_whitespace().collect();
    let (gl, xs): (usize, usize) = (f[1].parse().unwrap(), f[2].parse().unwrap());
    assert!(xs > 100, "the server drew the string ({xs} pixels)");
    assert_eq!(f[3], "MATCH", "glXUseXFont text ({gl} pixels) differs from XDrawString ({xs})");
}

/// The classic GLUT programs of tests/glut, unmodified, on the system freeglut with softgl's
/// GLX under Xvfb, each frame read back from the X server at the first swap to a viewable
/// window (tests/glx/swap_dump.c, preloaded). Programs that draw no GLUT objects or fonts
/// must equal the headless GLUT's frame exactly (the objects and fonts are freeglut's in one
/// run and softgl's GLUT in the other). Every program is also run on Mesa's own GLX (the
/// system libGL with llvmpipe, same freeglut) and compared with MESA_CLASSIC tolerances:
/// (name, must equal the headless frame, minimum % within +-1 of Mesa's window). Measured:
/// bezier 99.993% and tess_star 99.995% (line end pixels, as headless), fog_scene 100%, text
/// (freeglut's bitmap fonts through softgl's glBitmap) 100% exact; dof_accum 96.25%, max diff
/// 63 (headless, against Mesa's OSMesa, it is 100% within +-1: Mesa's GLX visual accumulates
/// differently from its OSMesa context).
const MESA_CLASSIC: &[(&str, bool, f64)] = &[
    ("bezier", true, 99.9),
    ("tess_star", true, 99.9),
    ("dof_accum", false, 95.0),
    ("fog_scene", false, 99.9),
    ("text", false, 99.9),
    ("quadrics", true, 99.9),
];

#[test]
fn classic_programs_on_freeglut_and_glx() {
    let dir = out_dir("glx-classic");
    let shim = dir.join("swap_dump.so");
    if !try_cc(&[repo_root().join("tests/glx/swap_dump.c")], &shim, &["-shared", "-fPIC", "-lGL", "-lX11", "-ldl"]) {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "cannot build the swap_dump shim (libx11-dev)");
        return;
    }
    let Some(x) = Xvfb::start(&dir) else { return };
    let gl_dir = dropin_dir(&dir.join("dropin-gl"), &softgl_lib(), false);
    let headless_dir = dropin_dir(&dir.join("dropin-headless"), &softgl_lib(), true);
    let mut failures = Vec::new();
    for &(name, exact_headless, min_within1) in MESA_CLASSIC {
        let exe = dir.join(name);
        let src = repo_root().join("tests/glut").join(format!("{name}.c"));
        assert!(try_cc(&[src], &exe, &["-lglut", "-lGLU", "-lGL", "-lm"]), "{name}: build");
        // Without a window manager freeglut places the window at (-1, -1), partly off the
        // screen, where XGetImage cannot read it: the standard -geometry option moves it.
        let on_x = |libdir: Option<&Path>, ppm: &Path| {
            let mut cmd = Command::new(&exe);
            cmd.args(["-geometry", "+10+10"]).env("DISPLAY", &x.display).env("LD_PRELOAD", &shim).env("DUMP_PPM", ppm);
            match libdir {
                Some(d) => cmd.env("LD_LIBRARY_PATH", d),
                // Mesa's GLX, software rendered by llvmpipe.
                None => cmd.env("LIBGL_ALWAYS_SOFTWARE", "1").env("GALLIUM_DRIVER", "llvmpipe"),
            };
            run(&mut cmd)
        };
        let ppm = dir.join(format!("{name}-x.ppm"));
        let (ok, _, err) = on_x(Some(&gl_dir), &ppm);
        assert!(ok, "{name} on freeglut + softgl's GLX failed: {err}");
        let (w, h, win) = read_ppm(&ppm);
        if exact_headless {
            let (ok, _, err) = run(Command::new(&exe)
                .args(["-geometry", "+10+10"])
                .env("LD_LIBRARY_PATH", &headless_dir)
                .env("SOFTGL_GLUT_OUTPUT", dir.join(format!("{name}-headless-%d.png")))
                .env("SOFTGL_GLUT_FRAMES", "1")
                .env_remove("DISPLAY"));
            assert!(ok, "{name} on the headless GLUT failed: {err}");
            let first = dir.join(format!("{name}-headless-1.png"));
            let img = image::open(&first).unwrap_or_else(|e| panic!("{}: {e}", first.display())).to_rgba8();
            assert_eq!(img.dimensions(), (w, h), "{name}: window size");
            let d = compare_rgba(&win, img.as_raw(), 3);
            println!("{name:>10} freeglut+GLX window vs headless GLUT {w}x{h}: {d}");
            if d.exact != d.pixels {
                failures.push(format!("{name}: X window differs from the headless frame: {d}"));
            }
        }
        let mppm = dir.join(format!("{name}-mesa-x.ppm"));
        let (ok, _, err) = on_x(None, &mppm);
        if !ok || !mppm.exists() {
            println!(
                "{name:>10}: Mesa's GLX did not run here ({}), comparison skipped",
                err.lines().next().unwrap_or("")
            );
            continue;
        }
        let (mw, mh, mesa) = read_ppm(&mppm);
        assert_eq!((mw, mh), (w, h), "{name}: window sizes");
        let d = compare_rgba(&win, &mesa, 3);
        println!("{name:>10} softgl GLX vs Mesa GLX (llvmpipe), same freeglut: {d}");
        if d.pct_within1() < min_within1 {
            failures.push(format!("{name}: vs Mesa {d} (need >= {min_within1}% within +-1)"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// freeglut's own objects drawn by the system freeglut (through softgl's GLX under Xvfb) and
/// by the headless GLUT, captured with GL_FEEDBACK by the same program: the printed
/// primitives (window coordinates to 4 decimals, feedback tokens, lit colors that depend on
/// the normals) must be the same line for line. tests/glut/sponge.c: the Sierpinski sponge,
/// levels -1..2 solid, 0..1 wire, level 1 lit (measured: 167 lines, all equal).
const FEEDBACK_PROGRAMS: &[&str] = &["sponge"];

#[test]
fn freeglut_objects_match_in_feedback() {
    let dir = out_dir("glx-feedback");
    let Some(x) = Xvfb::start(&dir) else { return };
    let gl_dir = dropin_dir(&dir.join("dropin-gl"), &softgl_lib(), false);
    let headless_dir = dropin_dir(&dir.join("dropin-headless"), &softgl_lib(), true);
    for &name in FEEDBACK_PROGRAMS {
        let exe = dir.join(name);
        let src = repo_root().join("tests/glut").join(format!("{name}.c"));
        if !try_cc(&[src], &exe, &["-lglut", "-lGL", "-lm"]) {
            assert!(
                std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(),
                "{name}: cannot build against the system freeglut"
            );
            eprintln!("SKIP: no system freeglut to build {name} against");
            return;
        }
        let (ok, fg, err) = run(Command::new(&exe).env("DISPLAY", &x.display).env("LD_LIBRARY_PATH", &gl_dir));
        assert!(ok, "{name} on the system freeglut + softgl's GLX failed: {err}");
        let (ok, ours, err) = run(Command::new(&exe).env("LD_LIBRARY_PATH", &headless_dir).env_remove("DISPLAY"));
        assert!(ok, "{name} on the headless GLUT failed: {err}");
        let (a, b): (Vec<&str>, Vec<&str>) = (fg.lines().collect(), ours.lines().collect());
        let same = a.iter().zip(&b).filter(|(x, y)| x == y).count();
        println!("{name}: freeglut {} lines, headless {} lines, {same} equal", a.len(), b.len());
        let first = a.iter().zip(&b).position(|(x, y)| x != y);
        assert!(
            a.len() == b.len() && first.is_none(),
            "{name}: first difference at line {first:?}: freeglut {:?} vs headless {:?}",
            first.map(|i| a[i]),
            first.map(|i| b[i])
        );
        assert!(a.len() > 100, "{name}: the program printed its primitives");
    }
}

/// glutSolid/WireTeapot against the system freeglut 3.4's under Xvfb (both through softgl's
/// GL, tests/glut/teapot.c). freeglut 3.4 no longer evaluates the teapot with glMap2 on GLUT
/// 3.7's grid: it tessellates the same patches itself and computes its own normals, so the
/// images cannot be equal; they must agree on the silhouette and on the lit surface. Measured:
/// 93.6% of pixels within +-1, 96.2% within +-8, 1184 pixels (1.5%) background in one image
/// and not in the other (the wire teapot's lines fall differently); of the solid teapot's
/// 5499 pixels 518 (9.4%) are covered in one image only, along the lid knob, the rim and the
/// base, 1-2 pixels wide (freeglut's own tessellation; the patches themselves agree with a
/// second Debian source, geomview's teapot.bez, to its 0.003 rounding).
#[test]
fn teapot_matches_system_freeglut() {
    let dir = out_dir("glx-teapot");
    let shim = dir.join("swap_dump.so");
    if !try_cc(&[repo_root().join("tests/glx/swap_dump.c")], &shim, &["-shared", "-fPIC", "-lGL", "-lX11", "-ldl"]) {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "cannot build the swap_dump shim (libx11-dev)");
        return;
    }
    let exe = dir.join("teapot");
    let src = repo_root().join("tests/glut/teapot.c");
    if !try_cc(&[src], &exe, &["-lglut", "-lGLU", "-lGL", "-lm"]) {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "teapot: cannot build against the system freeglut");
        return;
    }
    let Some(x) = Xvfb::start(&dir) else { return };
    let gl_dir = dropin_dir(&dir.join("dropin-gl"), &softgl_lib(), false);
    let headless_dir = dropin_dir(&dir.join("dropin-headless"), &softgl_lib(), true);
    let ppm = dir.join("teapot-freeglut.ppm");
    let (ok, _, err) = run(Command::new(&exe)
        .args(["-geometry", "+10+10"])
        .env("DISPLAY", &x.display)
        .env("LD_LIBRARY_PATH", &gl_dir)
        .env("LD_PRELOAD", &shim)
        .env("DUMP_PPM", &ppm));
    assert!(ok, "teapot on the system freeglut + softgl's GLX failed: {err}");
    let (w, h, fg) = read_ppm(&ppm);
    save_png(&dir.join("teapot-freeglut.png"), w, h, &fg);
    let png = dir.join("teapot-headless.png");
    let (ok, _, err) = run(Command::new(&exe)
        .env("LD_LIBRARY_PATH", &headless_dir)
        .env("SOFTGL_GLUT_OUTPUT", &png)
        .env("SOFTGL_GLUT_FRAMES", "1")
        .env_remove("DISPLAY"));
    assert!(ok, "teapot on the headless GLUT failed: {err}");
    let img = image::open(&png).unwrap_or_else(|e| panic!("{}: {e}", png.display())).to_rgba8();
    assert_eq!(img.dimensions(), (w, h), "window size");
    let ours = img.into_raw();
    let d = compare_rgba(&fg, &ours, 3);
    let within8 =
        fg.chunks_exact(4).zip(ours.chunks_exact(4)).filter(|(a, b)| (0..3).all(|c| a[c].abs_diff(b[c]) <= 8)).count();
    // The clear color (0.1, 0.1, 0.15) is (26, 26, 38); anything else is the teapots.
    let drawn = |p: &[u8]| p[0].abs_diff(26) > 3 || p[1].abs_diff(26) > 3 || p[2].abs_diff(38) > 3;
    let silhouette = fg.chunks_exact(4).zip(ours.chunks_exact(4)).filter(|(a, b)| drawn(a) != drawn(b)).count();
    let teapot_px = ours.chunks_exact(4).filter(|p| drawn(p)).count();
    // The solid teapot alone: the left half of the window.
    let left = |img: &[u8]| -> Vec<bool> {
        img.chunks_exact(4).enumerate().filter(|(i, _)| (*i as u32 % w) < w / 2).map(|(_, p)| drawn(p)).collect()
    };
    let (lf, lo) = (left(&fg), left(&ours));
    let solid_px = lo.iter().filter(|&&b| b).count();
    let solid_diff = lf.iter().zip(&lo).filter(|(a, b)| a != b).count();
    println!("solid teapot: {solid_px} pixels, {solid_diff} drawn in one image only");
    assert!(solid_diff * 100 < solid_px * 12, "solid teapot silhouettes differ by {solid_diff} of {solid_px} pixels");
    let n = (w * h) as f64;
    println!(
        "teapot freeglut 3.4 vs headless GLUT {w}x{h}: {d}, {:.2}% within +-8, {silhouette} pixels drawn in one only \
         ({teapot_px} drawn by the headless GLUT)",
        100.0 * within8 as f64 / n
    );
    assert!(teapot_px > 8000, "the teapots are drawn ({teapot_px} pixels)");
    assert!(100.0 * within8 as f64 / n >= 95.0, "teapot differs from freeglut's: {d}");
    assert!((silhouette as f64) < 0.025 * n, "teapot silhouettes differ: {silhouette} pixels");
}

/// exit() while other threads are inside glXMakeCurrent (tests/glx/glx_exit_race.c) exits
/// cleanly every time: softgl stops calling Xlib from other threads once exit has begun
/// (before, between one run in seven and one in forty faulted in libX11's freed global lock).
#[test]
fn exit_while_threads_are_in_glx() {
    let dir = out_dir("glx_exit_race");
    let Some(x) = Xvfb::start(&dir) else { return };
    let exe = dir.join("glx_exit_race");
    cc_softgl(&[repo_root().join("tests/glx/glx_exit_race.c")], &exe, &["-lX11", "-lpthread"]);
    let runs = 200;
    let mut bad = Vec::new();
    for i in 0..runs {
        let (ok, out, err) = run(Command::new(&exe).env("DISPLAY", &x.display));
        if !ok || !out.contains("all 12 threads running") {
            bad.push(format!("run {i}: {out}{err}"));
        }
    }
    println!("glx_exit_race: {} of {runs} runs exited 0", runs - bad.len());
    assert!(bad.is_empty(), "{bad:?}");
}

/// softgl as libglvnd's GLX vendor (src/capi/glx_vendor.rs): tests/glx/glx_glvnd.c, linked
/// against the system's libGL.so.1 (libglvnd) with -z now and a GL 2.0 import it never calls,
/// runs with only `__GLX_VENDOR_LIBRARY_NAME=softgl` and the vendor directory
/// (`dropin/glvnd`, holding `libGLX_softgl.so.0` and no libGL) on LD_LIBRARY_PATH, while
/// Mesa stays installed: GL_RENDERER is softgl's, its GLX checks pass (contexts made by
/// glXCreateContext and glXCreateContextAttribsARB, glXCreateWindow windows, pbuffers,
/// GLX_MESA_query_renderer through the vendor's dispatch stubs), and its three images
/// equal, byte for byte, those of the same program (without the import, which softgl's
/// libGL.so.1 drop-in cannot satisfy: measured, the loader refuses it) run on the drop-in,
/// and match Mesa's (measured 100% exact on all three).
#[test]
fn glx_through_glvnd_vendor() {
    let dir = out_dir("glx_glvnd");
    let src = repo_root().join("tests/glx/glx_glvnd.c");
    let exe = dir.join("glx_glvnd");
    let exe_gl2 = dir.join("glx_glvnd_gl2");
    let built = try_cc(std::slice::from_ref(&src), &exe, &["-lGL", "-lX11"])
        && try_cc(std::slice::from_ref(&src), &exe_gl2, &["-DGL2_IMPORT", "-Wl,-z,now", "-lGL", "-lX11"]);
    if !built {
        assert!(
            std::env::var("SOFTGL_REQUIRE_OSMESA").as_deref() != Ok("1"),
            "cannot build glx_glvnd against the system libGL (apt-get install libgl-dev libx11-dev)"
        );
        eprintln!("SKIP: no system libGL/libX11 to build glx_glvnd against");
        return;
    }
    let Some(x) = Xvfb::start(&dir) else { return };
    // The vendor directory: libGLX_softgl.so.0 naming the library this test run built.
    let vendor = dir.join("vendor");
    std::fs::create_dir_all(&vendor).unwrap();
    let link = vendor.join("libGLX_softgl.so.0");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(softgl_lib(), &link).unwrap();
    let dropin = dropin_dir(&dir.join("dropin"), &softgl_lib(), false);
    type Env<'a> = Vec<(&'a str, &'a std::ffi::OsStr)>;
    let modes: [(&str, &Path, Env); 3] = [
        (
            "glvnd",
            &exe_gl2,
            vec![("LD_LIBRARY_PATH", vendor.as_os_str()), ("__GLX_VENDOR_LIBRARY_NAME", "softgl".as_ref())],
        ),
        ("dropin", &exe, vec![("LD_LIBRARY_PATH", dropin.as_os_str())]),
        ("mesa", &exe, vec![("LIBGL_ALWAYS_SOFTWARE", "1".as_ref()), ("GALLIUM_DRIVER", "llvmpipe".as_ref())]),
    ];
    for (name, prog, env) in &modes {
        let out_dir = dir.join(name);
        std::fs::create_dir_all(&out_dir).unwrap();
        let mut cmd = Command::new(prog);
        cmd.arg(&out_dir).env("DISPLAY", &x.display).env_remove("LD_LIBRARY_PATH");
        for (k, v) in env {
            cmd.env(k, v);
        }
        let (ok, out, err) = run(&mut cmd);
        println!("{name}:\n{out}");
        let checks = out.lines().filter(|l| l.starts_with("check ")).count();
        let failed: Vec<&str> = out.lines().filter(|l| l.starts_with("check ") && l.contains(" FAIL")).collect();
        assert!(ok && failed.is_empty() && out.contains("failures 0"), "{name}: {failed:?}\n{out}{err}");
        assert!(checks >= 25, "{name}: all checks ran ({checks})");
        let softgl = out.contains("renderer softgl");
        assert_eq!(softgl, *name != "mesa", "{name}: the renderer:\n{out}");
    }
    // The drop-in cannot load the BIND_NOW binary that imports a GL 2.0 name: what the
    // vendor path is for.
    let (ok, _, err) = run(Command::new(&exe_gl2).arg(&dir).env("DISPLAY", &x.display).env("LD_LIBRARY_PATH", &dropin));
    assert!(!ok && err.contains("glCreateShader"), "the drop-in refuses the GL 2.0 import: {err}");
    for image in ["window", "glxwindow", "pbuffer"] {
        let (w, h, glvnd) = read_rgb(&dir.join("glvnd").join(format!("{image}.rgb")));
        let (_, _, dropin) = read_rgb(&dir.join("dropin").join(format!("{image}.rgb")));
        let (_, _, mesa) = read_rgb(&dir.join("mesa").join(format!("{image}.rgb")));
        save_png(&dir.join(format!("{image}-glvnd.png")), w, h, &glvnd);
        let colors: std::collections::HashSet<&[u8]> = glvnd.chunks_exact(4).collect();
        assert!(colors.len() > 100, "{image}: the triangles are drawn ({} colors)", colors.len());
        let d = compare_rgba(&glvnd, &dropin, 3);
        println!("{image:>10} {w}x{h} glvnd vendor vs drop-in: {d}");
        assert!(d.exact == d.pixels, "{image}: the vendor path draws another image: {d}");
        let d = compare_rgba(&glvnd, &mesa, 3);
        println!("{image:>10} {w}x{h} glvnd vendor vs Mesa: {d}");
        assert!(d.pct_exact() >= 99.5 && d.max_diff <= 1, "{image}: differs from Mesa: {d}");
    }
}
