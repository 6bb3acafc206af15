//! The `softgl` command: `run` and `compare` on a GLUT program built against the system
//! libglut/libGL, `info`, and the one-line errors for programs it cannot run.

mod common;

use common::*;
use std::path::Path;
use std::process::Command;

fn softgl(args: &[&str]) -> (bool, String, String) {
    let (code, out, err) = softgl_status(args);
    (code == Some(0), out, err)
}

/// Exit code (None for a signal), stdout, stderr.
fn softgl_status(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(args)
        .env("SOFTGL_LIBDIR", softgl_lib_dir())
        .output()
        .expect("run softgl");
    (
        out.status.code(),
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

/// --help, -h, help and SUBCOMMAND --help print the whole help on stdout and exit 0;
/// --version prints the version; no arguments, an unknown subcommand or option exit 2.
#[test]
fn help_version_and_usage_errors() {
    for args in [&["--help"][..], &["-h"], &["help"], &["run", "--help"], &["compare", "-h"]] {
        let (code, out, err) = softgl_status(args);
        assert_eq!(code, Some(0), "{args:?}: {err}");
        for want in [
            "USAGE",
            "--out DIR",
            "--frames N",
            "--input SCRIPT",
            "--every-frame",
            "--softpipe",
            "--within N",
            "--json FILE",
            "--tsv FILE",
            "--max-diff N",
            "--min-psnr DB",
            "--min-within PCT",
            "--reference DIR",
            "--save-reference DIR",
            "EXIT STATUS",
            "INPUT SCRIPT",
            "mouse:BUTTON:STATE:X:Y",
            "ENVIRONMENT",
            "SOFTGL_THREADS",
            "SOFTGL_LIBDIR",
            "EXAMPLES",
        ] {
            assert!(out.contains(want), "{args:?}: help lacks {want:?}");
        }
    }
    let (code, out, _) = softgl_status(&["--version"]);
    assert_eq!(code, Some(0));
    assert_eq!(out.trim(), format!("softgl {}", env!("CARGO_PKG_VERSION")));
    for (args, want) in [
        (&[][..], "usage"),
        (&["frobnicate"], "unknown subcommand"),
        (&["run", "--frobnicate", "--", "x"], "unknown option --frobnicate"),
        (&["compare", "--max-diff", "lots", "--", "x"], "--max-diff needs a number"),
    ] {
        let (code, _, err) = softgl_status(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

/// `softgl compare --reference` against stored images (softgl's own frame, then the same
/// frame with a 3x3 block changed by 50): the JSON figures, and the exit status of each
/// threshold both ways. Stale files of an earlier run in --out are removed.
#[test]
fn compare_thresholds_json_and_reference() {
    let dir = out_dir("softgl_cli_compare");
    let src = repo_root().join("tests/glut/spin_scene.c");
    let exe = dir.join("spin_scene");
    if !try_cc(&[src], &exe, &["-lglut", "-lGL", "-lm"]) {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "cannot link against the system libglut/libGL");
        eprintln!("SKIP: no system libglut/libGL to link against");
        return;
    }
    let (exe, out, refd) = (exe.to_str().unwrap(), dir.join("out"), dir.join("ref"));
    let o = out.to_str().unwrap();
    std::fs::create_dir_all(&out).unwrap();
    let stale = out.join("diff-llvmpipe-0007.png");
    std::fs::write(&stale, b"stale").unwrap();
    let (ok, _, err) = softgl(&["run", "--out", o, "--", exe]);
    assert!(ok, "{err}");
    assert!(!stale.exists(), "a file of an earlier run is removed");
    std::fs::create_dir_all(&refd).unwrap();
    std::fs::copy(out.join("softgl-last.png"), refd.join("last.png")).unwrap();
    let r = refd.to_str().unwrap();

    // Equal images.
    let (code, json, err) =
        softgl_status(&["compare", "--reference", r, "--json", "-", "--max-diff", "0", "--out", o, "--", exe]);
    assert_eq!(code, Some(0), "{err}");
    print!("{json}");
    for want in [
        "\"frame\": \"last\"",
        "\"against\": \"reference\"",
        "\"exact_pct\": 100.0000",
        "\"max_diff\": 0",
        "\"psnr\": null",
        "\"pass\": true",
    ] {
        assert!(json.contains(want), "JSON lacks {want}");
    }
    assert!(json.trim_start().starts_with('{') && json.trim_end().ends_with('}'), "only JSON on stdout");

    // A 3x3 block 50 brighter in the reference.
    let mut img = image::open(refd.join("last.png")).unwrap().to_rgba8();
    for y in 10..13 {
        for x in 20..23 {
            let p = img.get_pixel_mut(x, y);
            p[0] = if p[0] < 128 { p[0] + 50 } else { p[0] - 50 };
        }
    }
    img.save(refd.join("last.png")).unwrap();
    let n = (img.width() * img.height()) as f64;
    // RMSE over the RGB values: nine values of 50 among 3n.
    let rmse = (9.0 * 2500.0 / (3.0 * n)).sqrt();
    let psnr = 20.0 * (255.0 / rmse).log10();
    let within = 100.0 * (n - 9.0) / n;
    println!("expected: max diff 50, RMSE {rmse:.4}, PSNR {psnr:.3}, within {within:.4}%");
    let (code, json, err) =
        softgl_status(&["compare", "--reference", r, "--json", "-", "--max-diff", "2", "--out", o, "--", exe]);
    print!("{json}");
    assert_eq!(code, Some(1), "max diff 50 > 2 fails: {err}");
    assert!(err.contains("threshold failed: frame last vs reference: max diff 50 > 2"), "{err}");
    for want in [
        "\"max_diff\": 50".to_string(),
        format!("\"rmse\": {rmse:.4}"),
        format!("\"psnr\": {psnr:.3}"),
        format!("\"within_pct\": {within:.4}"),
        "\"over\": 9".to_string(),
        "\"pass\": false".to_string(),
    ] {
        assert!(json.contains(&want), "JSON lacks {want}");
    }
    let cases: [(&[&str], Option<i32>); 7] = [
        (&["--max-diff", "50"], Some(0)),
        (&["--min-psnr", &format!("{:.1}", psnr - 0.1)], Some(0)),
        (&["--min-psnr", &format!("{:.1}", psnr + 0.1)], Some(1)),
        (&["--min-within", "99.9"], Some(0)),
        (&["--min-within", "100"], Some(1)),
        (&["--within", "50", "--min-within", "100"], Some(0)),
        (&["--within", "49", "--min-within", "100"], Some(1)),
    ];
    for (extra, want) in cases {
        let mut args = vec!["compare", "--reference", r, "--out", o];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--", exe]);
        let (code, _, err) = softgl_status(&args);
        assert_eq!(code, want, "{extra:?}: {err}");
    }
    let tsv_path = out.join("figures.tsv");
    let (code, _, err) =
        softgl_status(&["compare", "--reference", r, "--tsv", tsv_path.to_str().unwrap(), "--out", o, "--", exe]);
    assert_eq!(code, Some(0), "{err}");
    let tsv = std::fs::read_to_string(&tsv_path).unwrap();
    let rows: Vec<Vec<&str>> = tsv.lines().map(|l| l.split('\t').collect()).collect();
    assert_eq!(rows[0], ["frame", "against", "pixels", "exact_pct", "within_pct", "max_diff", "rmse", "psnr", "over"]);
    assert_eq!((rows[1][0], rows[1][1], rows[1][5], rows[1][8]), ("last", "reference", "50", "9"));
    // The difference image marks exactly the changed block in red.
    let diff = image::open(out.join("diff-reference-last.png")).unwrap().to_rgba8();
    let red = diff.pixels().filter(|p| p.0 == [255, 0, 0, 255]).count();
    assert_eq!(red, 9, "red pixels in the difference image");

    // A missing reference frame is an error (exit 2).
    let (code, _, err) = softgl_status(&["compare", "--reference", dir.to_str().unwrap(), "--out", o, "--", exe]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no reference image"), "{err}");

    // --save-reference stores Mesa's frames.
    if mesa_osmesa().is_some() {
        let saved = dir.join("saved");
        let _ = std::fs::remove_dir_all(&saved);
        let (code, _, err) =
            softgl_status(&["compare", "--save-reference", saved.to_str().unwrap(), "--out", o, "--", exe]);
        assert_eq!(code, Some(0), "{err}");
        assert!(saved.join("last.png").is_file(), "Mesa's frame saved");
    }
}

/// An OSMesa program (examples/c/sphere.c, built against the system's libOSMesa) under
/// `softgl run`: softgl writes its color buffer when the program destroys its context, and
/// that frame equals the PPM the program wrote itself from the same buffer; `compare
/// --reference` then works on it (a live Mesa run captures nothing: exit 2, said why).
#[test]
fn run_and_compare_an_osmesa_program() {
    let dir = out_dir("softgl_cli_osmesa");
    let src = repo_root().join("examples/c/sphere.c");
    let exe = dir.join("sphere");
    if !try_cc(&[src], &exe, &["-I", repo_root().join("examples/c").to_str().unwrap(), "-lOSMesa", "-lm"]) {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "cannot link against the system libOSMesa");
        eprintln!("SKIP: no system libOSMesa to link against");
        return;
    }
    let (out, ppm) = (dir.join("out"), dir.join("own.ppm"));
    let (ok, stdout, err) =
        softgl(&["run", "--out", out.to_str().unwrap(), "--", exe.to_str().unwrap(), ppm.to_str().unwrap()]);
    print!("{stdout}");
    assert!(ok, "softgl run: {err}");
    let png = out.join("softgl-osmesa1.png");
    let captured = image::open(&png).expect("captured frame").to_rgb8();
    let own = read_ppm(&ppm);
    assert_eq!(captured.dimensions(), own.dimensions());
    let same = captured.pixels().zip(own.pixels()).filter(|(a, b)| a == b).count();
    println!("captured vs the program's own image: {same} of {} pixels equal", own.pixels().len());
    assert_eq!(same, own.pixels().len());

    let refd = dir.join("ref");
    std::fs::create_dir_all(&refd).unwrap();
    std::fs::copy(&png, refd.join("osmesa1.png")).unwrap();
    let args = ["compare", "--reference", refd.to_str().unwrap(), "--max-diff", "0", "--out", out.to_str().unwrap()];
    let (code, _, err) = softgl_status(&[&args[..], &["--", exe.to_str().unwrap(), ppm.to_str().unwrap()]].concat());
    assert_eq!(code, Some(0), "{err}");
    if mesa_osmesa().is_some() {
        let (code, _, err) = softgl_status(&[
            "compare",
            "--out",
            out.to_str().unwrap(),
            "--",
            exe.to_str().unwrap(),
            ppm.to_str().unwrap(),
        ]);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("compare them with --reference"), "{err}");
    }
}

/// A binary PPM (P6, maxval 255, `#` comments allowed in the header).
fn read_ppm(path: &Path) -> image::RgbImage {
    let data = std::fs::read(path).expect("read ppm");
    let (mut fields, mut i) = (Vec::new(), 0);
    while fields.len() < 4 {
        while data[i].is_ascii_whitespace() {
            i += 1;
        }
        if data[i] == b'#' {
            while data[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        let start = i;
        while !data[i].is_ascii_whitespace() {
            i += 1;
        }
        fields.push(String::from_utf8_lossy(&data[start..i]).into_owned());
    }
    assert_eq!((fields[0].as_str(), fields[3].as_str()), ("P6", "255"), "{}", path.display());
    let (w, h): (u32, u32) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let px = data[i + 1..i + 1 + (w * h * 3) as usize].to_vec();
    image::RgbImage::from_raw(w, h, px).expect("ppm size")
}
