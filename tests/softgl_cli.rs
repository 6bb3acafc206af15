//! The `softgl` command: `run` and `compare` on a GLUT program built against the system
//! libglut/libGL, `info`, and the one-line errors for programs it cannot run.

mod common;

use common::*;
use std::path::Path;
use std::process::Command;

fn softgl(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(args)
        .env("SOFTGL_LIBDIR", softgl_lib_dir())
        .output()
        .expect("run softgl");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn info_counts_entry_points() {
    let (ok, out, err) = softgl(&["info"]);
    assert!(ok, "softgl info failed: {err}");
    print!("{out}");
    let total = out.lines().find_map(|l| l.strip_prefix("GL 1.0-1.5: ")).expect("total line");
    let (found, all) = total.split_once('/').expect("n/m");
    let (found, all): (usize, usize) = (found.parse().unwrap(), all.parse().unwrap());
    assert_eq!(all, 452, "the GL 1.0-1.5 functions of the registry");
    assert!(found >= 360, "at least the entry points exported when this test was written");
}

#[test]
fn run_and_compare_a_glut_program() {
    let dir = out_dir("softgl_cli");
    let src = repo_root().join("tests/glut/spin_scene.c");
    let exe = dir.join("spin_scene");
    if !try_cc(&[src], &exe, &["-lglut", "-lGL", "-lm"]) {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "cannot link against the system libglut/libGL");
        return;
    }
    let out = dir.join("out");
    let (ok, stdout, err) =
        softgl(&["run", "--every-frame", "--out", out.to_str().unwrap(), "--", exe.to_str().unwrap()]);
    print!("{stdout}");
    assert!(ok, "softgl run failed: {err}");
    // Without input the program redraws at t=0 and on its four timers: 5 frames.
    assert!(stdout.contains("softgl: 5 frame(s)"), "frame count in: {stdout}");
    assert!(out.join("softgl-0005.png").exists());

    if mesa_osmesa().is_none() {
        return;
    }
    let (ok, stdout, err) =
        softgl(&["compare", "--input", "3:key:w;9:key:w", "--out", out.to_str().unwrap(), "--", exe.to_str().unwrap()]);
    print!("{stdout}");
    assert!(ok, "softgl compare failed: {err}");
    let line = stdout.lines().find(|l| l.starts_with("frame last vs llvmpipe:")).expect("comparison line");
    let exact: f64 =
        line.split_whitespace().nth(4).and_then(|v| v.trim_end_matches('%').parse().ok()).expect("% exact");
    assert!(exact >= 99.0, "final frame close to llvmpipe: {line}");
    for f in ["report.md", "side-llvmpipe-last.png", "diff-llvmpipe-last.png", "llvmpipe-last.png"] {
        assert!(out.join(f).exists(), "{f} written");
    }
}

#[test]
fn clear_errors() {
    let dir = out_dir("softgl_cli_errors");
    let (ok, _, err) = softgl(&["run", "--", "/nonexistent/prog"]);
    assert!(!ok && err.contains("no such file"), "missing program: {err}");
    let (ok, _, err) = softgl(&["run", "--out", dir.to_str().unwrap(), "--", "/bin/true"]);
    assert!(!ok && err.contains("without drawing a frame"), "no frames: {err}");
    let (ok, _, err) = softgl(&["frobnicate"]);
    assert!(!ok && err.contains("usage"), "usage: {err}");
    // A statically linked program (if the C library's static archive is installed).
    let src = dir.join("static.c");
    std::fs::write(&src, "int main(void) { return 0; }\n").unwrap();
    let exe = dir.join("static");
    if try_cc(&[src], &exe, &["-static"]) && Path::new(&exe).exists() {
        let (ok, _, err) = softgl(&["run", "--", exe.to_str().unwrap()]);
        assert!(!ok && err.contains("statically linked"), "static program: {err}");
    }
    // A program that crashes.
    let src = dir.join("crash.c");
    std::fs::write(&src, "#include <signal.h>\nint main(void) { raise(SIGSEGV); return 0; }\n").unwrap();
    let exe = dir.join("crash");
    if try_cc(&[src], &exe, &[]) {
        let (ok, _, err) = softgl(&["run", "--out", dir.to_str().unwrap(), "--", exe.to_str().unwrap()]);
        assert!(!ok && err.contains("signal 11"), "crash: {err}");
    }
}
