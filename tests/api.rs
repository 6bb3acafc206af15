//! API conformance programs (tests/api/*.c): each is built against include/ and libsoftgl, run,
//! and its "ok <name>" / "FAIL <name>: ..." lines printed; the test fails when the program
//! exits non-zero. If Mesa's OSMesa is installed, the same program is also built against it and
//! run for comparison: its output is printed with a "mesa:" prefix and never fails the test.
//!
//! With SOFTGL_MEMCHECK=1 (CI's tests/memcheck/run.sh) each program runs on softgl under
//! valgrind memcheck instead, and any invalid read or write, use of an uninitialised value or
//! invalid free fails it (Mesa is not run then).

mod common;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// How long one program may run before it is killed.
const TIMEOUT: Duration = Duration::from_secs(60);

/// target/test-output/api, created fresh once per test run (the tests run in parallel).
fn api_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| common::out_dir("api"))
}

/// SOFTGL_MEMCHECK=1: run the softgl programs under valgrind memcheck.
fn memcheck() -> bool {
    std::env::var("SOFTGL_MEMCHECK").is_ok_and(|v| v == "1")
}

/// Run `exe` (under valgrind if `valgrind`); returns (success, stdout + a note on stderr / a
/// crash / a timeout).
fn run_with(exe: &Path, valgrind: bool) -> (bool, String) {
    let mut cmd = if valgrind {
        let mut c = Command::new("valgrind");
        // Exit status 99 on any memcheck error; leaks are not errors here (a C program's
        // process exit frees what it did not).
        c.args(["-q", "--error-exitcode=99", "--leak-check=no", "--track-origins=yes"]).arg(exe);
        c
    } else {
        Command::new(exe)
    };
    let timeout = if valgrind { TIMEOUT * 20 } else { TIMEOUT };
    let mut child =
        match cmd.envs(common::MESA_LLVMPIPE_ENV.iter().copied()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn()
        {
            Ok(c) => c,
            Err(e) => return (false, format!("starting {}: {e}", exe.display())),
        };
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut s = Vec::new();
            let _ = r.read_to_end(&mut s);
            String::from_utf8_lossy(&s).into_owned()
        })
    };
    let stdout = drain(Box::new(child.stdout.take().expect("stdout")));
    let stderr = drain(Box::new(child.stderr.take().expect("stderr")));
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break Some(s),
            Ok(None) if start.elapsed() > timeout => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return (false, format!("waiting for {}: {e}", exe.display())),
        }
    };
    let mut out = stdout.join().unwrap_or_default();
    let err = stderr.join().unwrap_or_default();
    if !err.trim().is_empty() {
        out.push_str(&format!("stderr: {}\n", err.trim()));
    }
    match status {
        Some(s) if s.success() => (true, out),
        Some(s) => {
            out.push_str(&format!("exit status: {s}\n"));
            (false, out)
        }
        None => {
            out.push_str(&format!("killed after {timeout:?}\n"));
            (false, out)
        }
    }
}

/// Build and run tests/api/<name>.c against softgl (must pass) and against Mesa (printed).
fn api_program(name: &str) {
    api_program_with(name, &[])
}

/// [`api_program`] linking the extra libraries `libs` too (after the GL library, so that
/// their GL calls resolve to it).
fn api_program_with(name: &str, libs: &[&str]) {
    let src = common::repo_root().join("tests").join("api").join(format!("{name}.c"));
    let dir = api_dir();
    let exe = dir.join(name);
    let mut extra = vec!["-lm"];
    extra.extend_from_slice(libs);
    common::cc_softgl(std::slice::from_ref(&src), &exe, &extra);
    if memcheck() && name == "limits" {
        // 50 million vertices and 1 GB buffers under memcheck take over ten minutes; the
        // same allocation and size-check paths run under it in `robustness`.
        println!("NOT RUN UNDER MEMCHECK: limits (too slow under valgrind; runs in the normal suite)");
        return;
    }
    let (ok, out) = run_with(&exe, memcheck());
    print!("{out}");

    if let Some(lib) = common::mesa_osmesa().filter(|_| !memcheck()) {
        let mexe = dir.join(format!("{name}-mesa"));
        let l = format!("-L{}", lib.parent().expect("lib dir").display());
        let mut margs = vec![l.as_str(), "-l:libOSMesa.so.8", "-lm"];
        margs.extend_from_slice(libs);
        if common::try_cc(std::slice::from_ref(&src), &mexe, &margs) {
            let (mok, mout) = run_with(&mexe, false);
            for line in mout.lines() {
                println!("mesa: {line}");
            }
            let disagree: Vec<&str> = mout.lines().filter(|l| l.starts_with("FAIL ")).collect();
            println!(
                "mesa: {} ({} expectation(s) Mesa does not meet; not a failure)",
                if mok { "exited 0" } else { "exited non-zero" },
                disagree.len()
            );
        } else {
            println!("mesa: {name}: could not build against Mesa");
        }
    }

    let failing: Vec<&str> = out.lines().filter(|l| l.starts_with("FAIL ")).collect();
    assert!(
        ok,
        "{name} failed ({} failing check(s)):\n{}\n{}",
        failing.len(),
        failing.join("\n"),
        out.lines().last().unwrap_or("")
    );
}

#[test]
fn osmesa_formats() {
    api_program("osmesa_formats");
}

#[test]
fn osmesa_layout() {
    api_program("osmesa_layout");
}

#[test]
fn osmesa_procaddress() {
    api_program("osmesa_procaddress");
}

#[test]
fn gl_errors() {
    api_program("gl_errors");
}

#[test]
fn gl_state() {
    api_program("gl_state");
}

#[test]
fn copy_tex_offsets() {
    api_program("copy_tex_offsets");
}

#[test]
fn param_reads() {
    api_program("param_reads");
}

#[test]
fn read_pixels() {
    api_program("read_pixels");
}

#[test]
fn vertex_arrays() {
    api_program("vertex_arrays");
}

#[test]
fn attrib_stacks() {
    api_program("attrib_stacks");
}

#[test]
fn polygon_stipple() {
    api_program("polygon_stipple");
}

#[test]
fn display_lists() {
    api_program("display_lists");
}

#[test]
fn copy_tex_depth() {
    api_program("copy_tex_depth");
}

#[test]
fn evaluators() {
    api_program("evaluators");
}

#[test]
fn select_feedback() {
    api_program_with("select_feedback", &["-lGLU"]);
}

#[test]
fn glu_project() {
    api_program_with("glu_project", &["-lGLU"]);
}

#[test]
fn pixel_rects() {
    api_program("pixel_rects");
}

#[test]
fn cube_map_lod() {
    api_program("cube_map_lod");
}

#[test]
fn occlusion() {
    api_program("occlusion");
}

#[test]
fn feedback_pixels() {
    api_program("feedback_pixels");
}

#[test]
fn blend_equation_separate() {
    api_program("blend_equation_separate");
}

#[test]
fn stencil_two_side() {
    api_program("stencil_two_side");
}

#[test]
fn texture_filter_anisotropic() {
    api_program("texture_filter_anisotropic");
}

#[test]
fn aniso_accuracy() {
    api_program("aniso_accuracy");
}

#[test]
fn compiled_vertex_array() {
    api_program("compiled_vertex_array");
}

#[test]
fn phong() {
    api_program("phong");
}

#[test]
fn abgr() {
    api_program("abgr");
}

#[test]
fn imaging() {
    api_program("imaging");
}

#[test]
fn map_buffer_range() {
    api_program("map_buffer_range");
}

#[test]
fn limits() {
    api_program("limits");
}

#[test]
fn robustness() {
    api_program("robustness");
}

#[test]
fn osmesa_buffer_lifecycle() {
    api_program("osmesa_buffer_lifecycle");
}

#[test]
fn draw_buffers() {
    api_program("draw_buffers");
}

#[test]
fn texture_api() {
    api_program("texture_api");
}

#[test]
fn material_begin_end() {
    api_program("material_begin_end");
}

#[test]
fn texture_streaming() {
    api_program("texture_streaming");
}

#[test]
fn osmesa_color_clamp() {
    api_program("osmesa_color_clamp");
}

#[test]
fn fbo_render_to_texture() {
    api_program("fbo_render_to_texture");
}

#[test]
fn pixel_buffer_object() {
    api_program("pixel_buffer_object");
}

#[test]
fn texture_npot() {
    api_program("texture_npot");
}

#[test]
fn texture_rectangle() {
    api_program("texture_rectangle");
}

#[test]
fn point_sprite() {
    api_program("point_sprite");
}

#[test]
fn texture_swizzle() {
    api_program("texture_swizzle");
}

#[test]
fn s3tc() {
    api_program("s3tc");
}

#[test]
fn texture_srgb() {
    api_program("texture_srgb");
}

#[test]
fn multisample() {
    api_program("multisample");
}

#[test]
fn framebuffer_srgb() {
    api_program("framebuffer_srgb");
}

/// SOFTGL_DEBUG=1: each GL error printed once per error and entry point, naming both
/// (tests/c/debug_errors.c: glEnable(bad) twice, glTexParameteri(bad), glBegin in glBegin);
/// without it, nothing is printed.
#[test]
fn debug_prints_gl_errors() {
    let src = common::repo_root().join("tests/c/debug_errors.c");
    let exe = api_dir().join("debug_errors");
    common::cc_softgl(std::slice::from_ref(&src), &exe, &["-lm"]);
    let out = Command::new(&exe).env("SOFTGL_DEBUG", "1").output().expect("run debug_errors");
    let err = String::from_utf8_lossy(&out.stderr);
    print!("{err}");
    assert!(out.status.success());
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("softgl: GL_")).collect();
    let want =
        ["GL_INVALID_ENUM in glEnable ", "GL_INVALID_ENUM in glTexParameteri ", "GL_INVALID_OPERATION in glBegin "];
    for w in want {
        assert_eq!(lines.iter().filter(|l| l.contains(w)).count(), 1, "{w:?} once in {lines:?}");
    }
    assert_eq!(lines.len(), want.len(), "{lines:?}");
    let quiet = Command::new(&exe).output().expect("run debug_errors");
    assert!(quiet.stderr.is_empty(), "nothing without SOFTGL_DEBUG: {}", String::from_utf8_lossy(&quiet.stderr));
}
