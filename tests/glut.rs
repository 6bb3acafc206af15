//! The headless GLUT with unmodified programs: GLUT programs in tests/glut are built
//! against the system GL/glut.h and linked against the system libglut and libGL, then run
//! with a drop-in directory in LD_LIBRARY_PATH that maps those names to softgl's libraries
//! (and, for the reference image, libGL.so.1 to Mesa's libOSMesa with the same libglut).
//! The callbacks the program logs must arrive in GLUT's order with GLUT's arguments on the
//! virtual clock, and the final frame must match Mesa's image of the same program.

mod common;

use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

fn build_program(name: &str, dir: &Path) -> Option<PathBuf> {
    let src = repo_root().join("tests/glut").join(format!("{name}.c"));
    let exe = dir.join(name);
    if try_cc(&[src], &exe, &["-lglut", "-lGL", "-lm"]) {
        Some(exe)
    } else {
        None
    }
}

fn run(exe: &Path, libdir: &Path, env: &[(&str, String)]) -> (bool, String) {
    let mut cmd = Command::new(exe);
    cmd.env("LD_LIBRARY_PATH", libdir);
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().expect("run GLUT program");
    if !out.stderr.is_empty() {
        eprintln!("{}", String::from_utf8_lossy(&out.stderr));
    }
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned())
}

fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let img = image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgba8();
    (img.width(), img.height(), img.into_raw())
}

#[test]
fn spin_scene_on_softgl_and_mesa() {
    let dir = out_dir("glut");
    let Some(exe) = build_program("spin_scene", &dir) else {
        assert!(
            std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(),
            "could not build a program against the system libglut/libGL (apt-get install libglut-dev libgl-dev)"
        );
        eprintln!("skipped: no system libglut/libGL to link against");
        return;
    };
    let script = "2:key:w;3:special:LEFT;4:shift+click:left:10:20;5:menu:right:7;6:key:w;40:key:esc".to_string();
    let softgl_dir = dropin_dir(&dir.join("dropin-softgl"), &softgl_lib(), true);
    let frames = dir.join("softgl-%02d.png");
    let env = |out: &Path| {
        vec![
            ("SOFTGL_GLUT_INPUT", script.clone()),
            ("SOFTGL_GLUT_FRAMES", "100".to_string()),
            ("SOFTGL_GLUT_OUTPUT", out.display().to_string()),
        ]
    };
    let (ok, log) = run(&exe, &softgl_dir, &env(&frames));
    print!("{log}");
    assert!(ok, "the program failed on softgl");
    // GLUT's order: the window exists before the loop; reshape, then display, at t = 0; input
    // at its frames (16 ms each); timers when the virtual clock reaches them.
    let expected = [
        "window 1 size 320x240 depth 1 double 1",
        "reshape 320 240",
        "display 1 t=0",
        "key 119 mods=0",
        "display 2 t=32",
        "special 100",
        "display 3 t=48",
        "mouse 0 0 10 20",
        "mouse 0 1 10 20",
        "menu 7",
        "key 119 mods=0",
        "display 4 t=96",
        "timer 1 t=112",
        "display 5 t=112",
        "timer 2 t=224",
        "display 6 t=224",
        "timer 3 t=336",
        "display 7 t=336",
        "timer 4 t=448",
        "display 8 t=448",
        "key 27 mods=0",
        "exit frames=8",
    ];
    let got: Vec<&str> = log.lines().collect();
    assert_eq!(got, expected, "callback sequence");
    // One PNG per glutSwapBuffers.
    for k in 1..=8 {
        assert!(dir.join(format!("softgl-{k:02}.png")).exists(), "frame {k} written");
    }
    assert!(!dir.join("softgl-09.png").exists(), "no frame beyond the 8 swaps");

    // The shift+click set the modifiers only for that event: a last-frame-only run with the
    // same script writes one file, at exit() from the key callback.
    let last = dir.join("softgl-last.png");
    let _ = std::fs::remove_file(&last);
    let (ok, _) = run(&exe, &softgl_dir, &env(&last));
    assert!(ok);
    let (w, h, soft) = read_png(&last);
    assert_eq!((w, h), (320, 240));
    assert_eq!(soft, read_png(&dir.join("softgl-08.png")).2, "the last frame is frame 8");
    let lit = soft.chunks_exact(4).filter(|p| p[0] > 60 || p[1] > 60 || p[2] > 90).count();
    assert!(lit > 5000, "the objects are drawn ({lit} bright pixels)");

    let Some(mesa) = mesa_osmesa() else {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "Mesa's libOSMesa is required");
        return;
    };
    let mesa_dir = dropin_dir(&dir.join("dropin-mesa"), &mesa, true);
    let mesa_png = dir.join("mesa-last.png");
    let mut menv = env(&mesa_png);
    menv.push(("GALLIUM_DRIVER", "llvmpipe".to_string()));
    let (ok, mlog) = run(&exe, &mesa_dir, &menv);
    assert!(ok, "the program failed on Mesa");
    assert_eq!(mlog.lines().collect::<Vec<_>>(), expected, "the same GLUT drives Mesa the same way");
    let (_, _, reference) = read_png(&mesa_png);
    let d = compare_rgba(&soft, &reference, 3);
    println!("spin_scene final frame vs llvmpipe: {d}");
    assert!(d.pct_within1() >= 99.0 && d.max_diff <= 64, "spin_scene differs from Mesa: {d}");
}

/// The classic GLUT programs of tests/glut: (name, input script, minimum % of pixels within
/// +-1 of llvmpipe's final frame, most pixels allowed more than 8 apart). The allowances are
/// the measured figures with a small margin; the reasons are in the comments.
/// Measured: bezier 99.993% within +-1, 5 pixels over 8; tess_star 99.995%, 4 over 8 (both
/// at line ends: the line end-pixel decisions of LINE_SCENE_ALLOWANCE in compare_mesa.rs);
/// dof_accum 100%, 0 (97.3% exact: accumulation rounding); fog_scene 99.840%, 0 (its teapots, as
/// teapot below); picking and
/// text (every bitmap font through glBitmap, stroke text) 100% exact; quadrics (GLU quadrics,
/// lit and as lines) 100% within +-1; teapot (GLUT's evaluator teapot, lit with face culling,
/// and as lines) 99.833% within +-1, 1 pixel over 8 (max 9: evaluator rounding along the
/// lit surface).
const PROGRAMS: &[(&str, &str, f64, usize)] = &[
    ("bezier", "", 99.9, 12),
    ("tess_star", "", 99.9, 10),
    ("dof_accum", "", 99.9, 0),
    ("fog_scene", "", 99.7, 0),
    ("picking", "2:click:left:50:180;3:click:left:190:110;4:click:left:85:145", 99.9, 0),
    ("text", "", 99.9, 0),
    ("quadrics", "", 99.9, 0),
    ("teapot", "", 99.7, 4),
];

#[test]
fn classic_programs_on_softgl_and_mesa() {
    let dir = out_dir("glut_programs");
    let softgl_dir = dropin_dir(&dir.join("dropin-softgl"), &softgl_lib(), true);
    let mesa = mesa_osmesa();
    let mesa_dir = mesa.as_ref().map(|m| dropin_dir(&dir.join("dropin-mesa"), m, true));
    let mut failures = Vec::new();
    for &(name, script, min_within1, max_over8) in PROGRAMS {
        let src = repo_root().join("tests/glut").join(format!("{name}.c"));
        let exe = dir.join(name);
        if !try_cc(&[src], &exe, &["-lglut", "-lGLU", "-lGL", "-lm"]) {
            assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "{name}: cannot build against the system libglut");
            continue;
        }
        let env = |png: &Path| {
            vec![
                ("SOFTGL_GLUT_INPUT", script.to_string()),
                ("SOFTGL_GLUT_FRAMES", "30".to_string()),
                ("SOFTGL_GLUT_OUTPUT", png.display().to_string()),
                ("GALLIUM_DRIVER", "llvmpipe".to_string()),
            ]
        };
        let soft_png = dir.join(format!("{name}-softgl.png"));
        let (ok, log) = run(&exe, &softgl_dir, &env(&soft_png));
        assert!(ok, "{name} failed on softgl");
        if name == "picking" {
            // Names under the clicked pixels, computed from the program's layout.
            let expected = ["click 50 180: 1 hit(s) 0", "click 190 110: 1 hit(s) 7", "click 85 145: 0 hit(s)"];
            assert_eq!(log.lines().collect::<Vec<_>>(), expected, "picking hits");
        }
        if name == "text" {
            // The fixed fonts are as wide and tall as their names; glutBitmapLength is the sum
            // of the widths (8x13 "8x13" = 32, 9x15 "9x15" = 36); the stroke font's height
            // is GLUT's 119.05 + 33.33 and its monospaced advance 104.76.
            for want in ["8x13: height 13, width(M) 8, length 32", "9x15: height 15, width(M) 9, length 36"] {
                assert!(log.lines().any(|l| l == want), "{want:?} in {log}");
            }
            assert!(
                log.lines().any(|l| l.starts_with("stroke: height 152.38") && l.ends_with("mono width(i) 104")),
                "{log}"
            );
        }
        let (w, h, soft) = read_png(&soft_png);
        assert!(w > 0 && h > 0);
        let Some(mesa_dir) = &mesa_dir else { continue };
        let mesa_png = dir.join(format!("{name}-mesa.png"));
        let (ok, mlog) = run(&exe, mesa_dir, &env(&mesa_png));
        assert!(ok, "{name} failed on Mesa");
        if name == "picking" {
            assert_eq!(mlog, log, "Mesa picks the same names");
        }
        let (_, _, reference) = read_png(&mesa_png);
        let d = compare_rgba(&soft, &reference, 3);
        let over8 = soft
            .chunks_exact(4)
            .zip(reference.chunks_exact(4))
            .filter(|(a, b)| (0..3).any(|c| a[c].abs_diff(b[c]) > 8))
            .count();
        println!("{name:10} vs llvmpipe: {d}, {over8} pixels off by more than 8");
        if d.pct_within1() < min_within1 || over8 > max_over8 {
            failures.push(format!(
                "{name}: {d}, {over8} over 8 (need >= {min_within1}% within +-1, <= {max_over8} over 8)"
            ));
        }
    }
    assert!(failures.is_empty(), "GLUT programs differ from Mesa:\n{}", failures.join("\n"));
}

/// Build tests/glut/NAME.c against the system freeglut headers, or skip (None) where they
/// or the system libglut are missing.
fn build_or_skip(name: &str, dir: &Path) -> Option<PathBuf> {
    let exe = build_program(name, dir);
    if exe.is_none() {
        assert!(std::env::var("SOFTGL_REQUIRE_OSMESA").is_err(), "{name}: cannot build against the system libglut");
        eprintln!("skipped: no system libglut/libGL to link against");
    }
    exe
}

/// Every freeglut `*Ucall` registration links and is accepted; the callbacks that the
/// headless GLUT delivers get their user data back, at GLUT's moments; the later of a plain
/// and a Ucall registration of the same callback is the one called (keyboard: plain then
/// Ucall; special: Ucall then plain); the menu destroy, close and init-context callbacks
/// get theirs too; none of the never-delivered device callbacks is called.
#[test]
fn ucall_callbacks_get_their_user_data() {
    let dir = out_dir("glut_ucall");
    let Some(exe) = build_or_skip("ucall", &dir) else { return };
    let softgl_dir = dropin_dir(&dir.join("dropin-softgl"), &softgl_lib(), true);
    let script = "2:key:a;3:special:LEFT;4:click:left:5:6;5:wheel:1:3:4;6:menu:right:2;9:key:q".to_string();
    let (ok, log) = run(&exe, &softgl_dir, &[("SOFTGL_GLUT_INPUT", script)]);
    print!("{log}");
    assert!(ok, "the ucall program failed");
    let expected = [
        "context data=G window=1",
        "menu destroyed data=X",
        "visibility 1 data=V",
        "window status 0 data=W",
        "reshape 64 48 data=R",
        "display 1 data=D t=0",
        "key ucall 97 data=K",
        "key up 97 data=P",
        "timer 8 data=(null) t=32",
        "display 2 data=D t=32",
        "idle 3 data=I",
        "special plain 100",
        "special up 100 data=(null)",
        "timer 7 data=T t=48",
        "display 3 data=D t=48",
        "mouse 0 0 5 6 data=M",
        "mouse 0 1 5 6 data=M",
        "wheel 0 1 3 4 data=H",
        "menu 2 data=U",
        "key ucall 113 data=K",
        "close data=C",
        "exit frames=3 idles=3",
    ];
    assert_eq!(log.lines().collect::<Vec<_>>(), expected, "Ucall callback sequence");
}

/// glutInitWarningFunc(Ucall) and glutInitErrorFuncUcall: the handlers get a format and a
/// va_list that vsnprintf expands to the headless GLUT's message (built by hand for the
/// x86_64 System V ABI, see glut/src/messages.rs), the Ucall ones with their user data; the
/// later registration replaces the earlier; after the error handler returns the program ends
/// with status 1 (nothing after glutMainLoop runs). Without handlers the same messages go to
/// stderr.
#[test]
fn error_and_warning_handlers_get_the_message() {
    let dir = out_dir("glut_messages");
    let Some(exe) = build_or_skip("messages", &dir) else { return };
    let softgl_dir = dropin_dir(&dir.join("dropin-softgl"), &softgl_lib(), true);
    let out = Command::new(&exe).env("LD_LIBRARY_PATH", &softgl_dir).output().expect("run messages");
    let log = String::from_utf8_lossy(&out.stdout).into_owned();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    print!("{log}");
    println!("exit status {:?}, stderr {err:?}", out.status.code());
    if cfg!(all(target_arch = "x86_64", unix)) {
        let expected = [
            "warning ucall data=warn-data: glutSetColor: the current window is RGBA",
            "warning plain: glutGetColor: the current window is RGBA",
            "error ucall data=err-data: no display callback registered for window 1",
        ];
        assert_eq!(log.lines().collect::<Vec<_>>(), expected, "messages through the handlers");
        assert!(err.is_empty(), "handled messages are not printed: {err:?}");
    } else {
        // Other targets: the handlers are kept but the messages are printed.
        assert!(err.contains("no display callback registered for window 1"), "{err}");
    }
    assert_eq!(out.status.code(), Some(1), "GLUT ends the program after the error handler");
}

/// Parse tests/glut/sponge.c's output: sections "NAME LEVEL: COUNT", each followed by COUNT
/// lines of a kind letter and numbers.
/// One section: its name, its level, and its primitives (kind letter, numbers).
type Section = (String, i32, Vec<(char, Vec<f64>)>);

fn sponge_sections(log: &str) -> Vec<Section> {
    let mut out: Vec<Section> = Vec::new();
    for line in log.lines() {
        if let Some((head, count)) = line.split_once(": ") {
            let (name, level) = head.split_once(' ').expect("section header");
            out.push((name.to_string(), level.parse().unwrap(), Vec::new()));
            let _: usize = count.parse().expect("count");
        } else {
            let mut f = line.split_whitespace();
            let kind = f.next().unwrap().chars().next().unwrap();
            let nums = f.map(|v| v.parse::<f64>().unwrap()).collect();
            out.last_mut().expect("a section first").2.push((kind, nums));
        }
    }
    out
}

/// glutSolid/WireSierpinskiSponge in GL_FEEDBACK against hand-computed figures: level n is
/// 4^n tetrahedra of circumradius scale/2^n (edge sqrt(8/3) scale/2^n), 4 triangles or 4
/// three-segment loops each, all inside the level-0 tetrahedron offset + scale * {(1,0,0),
/// (-1/3, 2sqrt2/3, 0), (-1/3, -sqrt2/3, +-sqrt6/3)} and touching its extremes, their
/// vertices averaging to the offset; a negative level draws nothing. (tests/glx.rs checks the
/// same output equals the system freeglut's.)
#[test]
fn sierpinski_sponge_feedback() {
    let dir = out_dir("glut_sponge");
    let Some(exe) = build_or_skip("sponge", &dir) else { return };
    let softgl_dir = dropin_dir(&dir.join("dropin-softgl"), &softgl_lib(), true);
    let (ok, log) = run(&exe, &softgl_dir, &[]);
    assert!(ok, "the sponge program failed");
    let (off, s) = ([0.5, -0.25, 2.0], 2.0);
    let (r2, r6) = (2f64.sqrt(), 6f64.sqrt());
    let lo = [off[0] - s / 3.0, off[1] - s * r2 / 3.0, off[2] - s * r6 / 3.0];
    let hi = [off[0] + s, off[1] + 2.0 * s * r2 / 3.0, off[2] + s * r6 / 3.0];
    // Window (x, y, depth) back to object coordinates (glOrtho(-10, 10) on 200x200).
    let world = |p: &[f64]| [(p[0] - 100.0) / 10.0, (p[1] - 100.0) / 10.0, 10.0 * (1.0 - 2.0 * p[2])];
    let sections = sponge_sections(&log);
    let mut checked = 0;
    for (name, level, prims) in &sections {
        if name == "lit" {
            assert_eq!(prims.len(), 16, "lit level 1: 16 triangles");
            continue;
        }
        let wire = name == "wire";
        let want = if *level < 0 { 0 } else { 4usize.pow(*level as u32) * if wire { 12 } else { 4 } };
        let verts: Vec<[f64; 3]> = prims.iter().flat_map(|(_, n)| n.chunks_exact(3).map(world)).collect::<Vec<_>>();
        let mut bmin = [f64::MAX; 3];
        let mut bmax = [f64::MIN; 3];
        let mut sum = [0.0; 3];
        for p in &verts {
            for k in 0..3 {
                bmin[k] = bmin[k].min(p[k]);
                bmax[k] = bmax[k].max(p[k]);
                sum[k] += p[k];
            }
        }
        let edge = s * (8f64 / 3.0).sqrt() / 2f64.powi((*level).max(0));
        let mut worst_edge: f64 = 0.0;
        for (kind, nums) in prims {
            let p: Vec<[f64; 3]> = nums.chunks_exact(3).map(world).collect();
            assert_eq!(p.len(), if wire { 2 } else { 3 }, "{name} {level}: {kind} with {} vertices", p.len());
            assert!(if wire { *kind == 'R' || *kind == 'L' } else { *kind == 'P' });
            for a in 0..p.len() {
                let b = (a + 1) % p.len();
                let d = ((0..3).map(|k| (p[a][k] - p[b][k]).powi(2)).sum::<f64>()).sqrt();
                worst_edge = worst_edge.max((d - edge).abs());
            }
        }
        if verts.is_empty() {
            println!("{name} level {level}: {} primitives (want {want})", prims.len());
            assert_eq!(prims.len(), want, "{name} level {level}: primitive count");
            continue;
        }
        let n = verts.len() as f64;
        let centroid = [sum[0] / n, sum[1] / n, sum[2] / n];
        println!(
            "{name} level {level}: {} primitives (want {want}), box {bmin:.4?}..{bmax:.4?}, centroid {centroid:.4?}, \
             worst edge error {worst_edge:.2e} (edge {edge:.4})",
            prims.len()
        );
        assert_eq!(prims.len(), want, "{name} level {level}: primitive count");
        if wire {
            // One loop of three segments per face: a reset token starts each.
            let resets = prims.iter().filter(|(k, _)| *k == 'R').count();
            assert_eq!(resets, want / 3, "{name} level {level}: loops");
        }
        for k in 0..3 {
            assert!((bmin[k] - lo[k]).abs() < 2e-3 && (bmax[k] - hi[k]).abs() < 2e-3, "{name} {level}: box axis {k}");
            assert!((centroid[k] - off[k]).abs() < 2e-3, "{name} {level}: centroid axis {k}");
        }
        assert!(worst_edge < 2e-3, "{name} level {level}: edges of {edge}");
        checked += 1;
    }
    assert_eq!(checked, 5, "solid levels 0..2 and wire 0..1 checked");
}
