//! Benchmark softgl against Mesa's OSMesa on the tests/scenes/bench_* scenes.
//!
//! `cargo run --release --example bench [-- --scene NAME]`
//! `cargo run --release --example bench -- --sweep [--rounds R] [--frames N] [--only TEXT]`
//! (the state-combination sweep, `sweep.rs`)
//! `cargo run --release --example bench -- --scale [--rounds R] [--frames N] [--only TEXT]`
//! (thread scaling, `scale.rs`)
//!
//! Each scene is drawn by tests/c/runner.c with `--frames 7` (after a warm-up frame) on
//! softgl, on Mesa llvmpipe with LP_NUM_THREADS=1 and 2, and on softpipe if
//! SOFTGL_BENCH_SOFTPIPE=1. The table shows the median time per frame, the throughput (the
//! scene's triangles, pixels, glyphs or vertices per frame over that time, see `workload`),
//! the runner process's peak resident memory, and how each final image differs from
//! llvmpipe's (1 thread).

#[path = "../../tests/common/mod.rs"]
mod common;
mod scale;
mod sweep;

use common::*;
use std::path::PathBuf;

const FRAMES: u32 = 7;

/// Work per frame of each benchmark scene, for the throughput column: (amount, unit).
fn workload(scene: &str) -> Option<(f64, &'static str)> {
    const SCREEN: f64 = 1024.0 * 768.0;
    match scene {
        // 50 full-screen quads at 1024x768, all passing the depth test.
        "bench_fill" | "bench_ms_fill" => Some((50.0 * SCREEN, "Mpix/s")),
        // 20 full-screen quads, blended and fogged.
        "bench_blend_fog" => Some((20.0 * SCREEN, "Mpix/s")),
        // Four quads covering the viewport once.
        "bench_texture" => Some((SCREEN, "Mpix/s")),
        // 20 quads over a 512 x 512 framebuffer object, then two full-screen textured layers.
        "bench_fbo_rtt" => Some((20.0 * 512.0 * 512.0 + 2.0 * SCREEN, "Mpix/s")),
        // Two full-screen S3TC layers (DXT1, and a DXT5 one re-uploaded every frame).
        "bench_dxt" => Some((2.0 * SCREEN, "Mpix/s")),
        // The anisotropic floor's pixels (computed from its geometry; the sky quad aside).
        "bench_aniso" => Some((426_232.0, "Mpix/s")),
        // 320 slices x (2 x 320 - 2) triangles, however they are sent.
        "bench_smalltris" | "bench_ms_smalltris" | "bench_list" | "bench_elements" | "bench_lit1" | "bench_lit8" => {
            Some((204_160.0, "Mtri/s"))
        }
        // The sphere's 256 x 196 x 2 triangles (the mask and the background quad aside).
        "bench_stencil" => Some((100_352.0, "Mtri/s")),
        // 8 passes of 160 x 160 quads.
        "bench_accum" => Some((8.0 * 51_200.0, "Mtri/s")),
        // 320 slices x (2 x 160 - 2) triangles.
        "bench_tex_sphere" => Some((102_080.0, "Mtri/s")),
        // 22 triangles per tooth (faces 8, tooth tops 4, outer faces 8, inner cylinder 2),
        // 20 + 10 + 10 teeth.
        "bench_gears" | "bench_gears_immediate" => Some((22.0 * 40.0, "Mtri/s")),
        // The lit sphere's pixels (320510 in frame 0, counted in the image).
        "bench_phong" | "bench_phong_fast" | "bench_phong_gouraud" => Some((320_000.0, "Mpix/s")),
        "bench_small_blocks" => Some((20_000.0, "Mtri/s")),
        "bench_bitmap_text" => Some((11_520.0, "Mglyph/s")),
        "bench_vertex_calls" => Some((1e6, "Mvert/s")),
        _ => None,
    }
}

struct Implementation {
    label: &'static str,
    lib: PathBuf,
    env: Vec<(&'static str, &'static str)>,
}

fn median_ms(stdout: &str) -> Option<f64> {
    stdout.lines().find_map(|l| l.strip_prefix("median_ms:")).and_then(|v| v.trim().parse().ok())
}

/// The runner's peak resident memory in MB.
fn peak_mb(stdout: &str) -> Option<f64> {
    stdout
        .lines()
        .find_map(|l| l.strip_prefix("peak_rss_kb:"))
        .and_then(|v| v.trim().parse::<f64>().ok())
        .map(|k| k / 1024.0)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--sweep") {
        return sweep_main(&args[1..]);
    }
    if args.first().map(String::as_str) == Some("--scale") {
        return scale_main(&args[1..]);
    }
    let filter = match args.as_slice() {
        [] => None,
        [flag, name] if flag == "--scene" => Some(name.clone()),
        _ => usage(),
    };

    let mut impls = Vec::new();
    match example_softgl() {
        Some(lib) => impls.push(Implementation { label: "softgl", lib, env: vec![] }),
        None => eprintln!("warning: libsoftgl.so not found next to the bench binary"),
    }
    if let Some(mesa) = mesa_osmesa() {
        for (label, threads) in [("llvmpipe 1 thread", "1"), ("llvmpipe 2 threads", "2")] {
            let env = vec![("GALLIUM_DRIVER", "llvmpipe"), ("LP_NUM_THREADS", threads)];
            impls.push(Implementation { label, lib: mesa.clone(), env });
        }
        if std::env::var("SOFTGL_BENCH_SOFTPIPE").as_deref() == Ok("1") {
            let env = vec![("GALLIUM_DRIVER", "softpipe")];
            impls.push(Implementation { label: "softpipe", lib: mesa, env });
        }
    }
    // Images are compared against this implementation's.
    const REFERENCE: &str = "llvmpipe 1 thread";

    let dir = out_dir("bench");
    let runner = build_runner(&dir);
    let scenes: Vec<PathBuf> = scene_sources(true)
        .into_iter()
        .filter(|s| match &filter {
            Some(f) => scene_name(s) == *f,
            None => true,
        })
        .collect();
    if scenes.is_empty() {
        eprintln!("no benchmark scene matches {filter:?}");
        std::process::exit(1);
    }

    println!(
        "{:<16} {:<19} {:>10} {:>14} {:>8}  difference from {REFERENCE}",
        "scene", "implementation", "ms/frame", "throughput", "peak MB"
    );
    for src in &scenes {
        let name = scene_name(src);
        let so = build_scene(src, &dir);
        // Run every implementation first, so the reference image exists for the diffs.
        let results: Vec<_> = impls
            .iter()
            .map(|im| {
                let raw = dir.join(format!("{name}.{}.raw", im.label.replace(' ', "_")));
                let out = run_scene(&runner, &im.lib, &so, &raw, Some(FRAMES), &im.env);
                let img = out.as_ref().ok().and_then(|_| read_runner_image(&raw).ok());
                (im.label, out, img)
            })
            .collect();
        let reference = results.iter().find(|r| r.0 == REFERENCE).and_then(|r| r.2.as_ref());
        for (label, out, img) in &results {
            let stdout = match out {
                Ok(s) => s,
                Err(e) => {
                    println!("{name:<16} {label:<19} FAILED: {e}");
                    continue;
                }
            };
            let Some(ms) = median_ms(stdout) else {
                println!("{name:<16} {label:<19} no median_ms in runner output");
                continue;
            };
            let rate = match workload(&name) {
                Some((amount, unit)) => format!("{:.1} {unit}", amount / (ms * 1e3)),
                None => "-".to_string(),
            };
            let diff = match (img, reference) {
                _ if *label == REFERENCE => "(reference)".to_string(),
                (Some(a), Some(b)) if a.rgba.len() == b.rgba.len() => compare_rgba(&a.rgba, &b.rgba, 3).to_string(),
                _ => "-".to_string(),
            };
            let peak = peak_mb(stdout).map_or("-".to_string(), |m| format!("{m:.0}"));
            println!("{name:<16} {label:<19} {ms:>10.2} {rate:>14} {peak:>8}  {diff}");
        }
        for (label, _, img) in &results {
            if let Some(img) = img {
                let png = dir.join(format!("{name}.{}.png", label.replace(' ', "_")));
                write_png_bottom_up(&png, &img.rgba, img.width, img.height);
            }
        }
    }
    println!("(images in {})", dir.display());
}

fn usage() -> ! {
    eprintln!(
        "usage: bench [--scene NAME]\n       bench --sweep [--rounds R] [--frames N] [--only TEXT] [--against LIB]\n       bench --scale [--rounds R] [--frames N] [--only TEXT]"
    );
    std::process::exit(2);
}

fn scale_main(args: &[String]) {
    let (mut rounds, mut frames, mut only) = (3usize, 5u32, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().cloned().unwrap_or_else(|| usage());
        match a.as_str() {
            "--rounds" => rounds = value().parse().unwrap_or_else(|_| usage()),
            "--frames" => frames = value().parse().unwrap_or_else(|_| usage()),
            "--only" => only = Some(value()),
            _ => usage(),
        }
    }
    let Some(softgl) = example_softgl() else {
        eprintln!("libsoftgl.so not found next to the bench binary");
        std::process::exit(1);
    };
    scale::run_all(rounds.max(1), frames.max(1), only.as_deref(), &softgl);
}

fn sweep_main(args: &[String]) {
    let (mut rounds, mut frames, mut only, mut against) = (3usize, 5u32, None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().cloned().unwrap_or_else(|| usage());
        match a.as_str() {
            "--rounds" => rounds = value().parse().unwrap_or_else(|_| usage()),
            "--frames" => frames = value().parse().unwrap_or_else(|_| usage()),
            "--only" => only = Some(value()),
            // A/B of a change: another libsoftgl.so in the place of Mesa's OSMesa (the
            // second column is then that build's).
            "--against" => against = Some(PathBuf::from(value())),
            _ => usage(),
        }
    }
    let Some(softgl) = example_softgl() else {
        eprintln!("libsoftgl.so not found next to the bench binary");
        std::process::exit(1);
    };
    let Some(mesa) = against.or_else(mesa_osmesa) else {
        eprintln!("the sweep compares with Mesa's OSMesa: apt-get install -y libosmesa6-dev");
        std::process::exit(1);
    };
    sweep::run(rounds.max(1), frames.max(1), only.as_deref(), &softgl, &mesa);
}
