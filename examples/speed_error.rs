//! Speed against error: every benchmark scene on each softgl configuration and on Mesa
//! (llvmpipe with 1 and 2 threads, softpipe), as points (ms/frame, error).
//!
//! `cargo run --release --example speed_error [-- --scene NAME]` writes docs/speed-vs-error.md
//! (the table) and docs/speed-vs-error.png (the plot), and prints the table (with --scene,
//! one scene, printed only).
//!
//! Error is measured against Mesa's softpipe, Mesa's reference rasterizer (floating-point
//! interpolation, no JIT), for every scene: the mean absolute difference per RGB channel (in
//! 8-bit units) and the share of pixels more than 1 apart. The f64 oracle of hardcases.md
//! section 1 covers the hard-case programs (tests/hardcases.rs), not these scenes.
//! Time is the median of 5 timed frames after a warm-up; the machine is shared and noisy.

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use std::fmt::Write as _;

const FRAMES: u32 = 5;

struct Config {
    label: &'static str,
    softgl: bool,
    env: Vec<(&'static str, &'static str)>,
    color: [u8; 3],
}

fn median_ms(stdout: &str) -> Option<f64> {
    stdout.lines().find_map(|l| l.strip_prefix("median_ms:")).and_then(|v| v.trim().parse().ok())
}

/// Mean absolute RGB difference and % of pixels more than 1 apart.
fn error(a: &[u8], b: &[u8]) -> (f64, f64) {
    let (mut sum, mut over, mut n) = (0u64, 0usize, 0usize);
    for (p, q) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let mut m = 0;
        for c in 0..3 {
            let d = p[c].abs_diff(q[c]);
            sum += d as u64;
            m = m.max(d);
        }
        over += (m > 1) as usize;
        n += 1;
    }
    (sum as f64 / (3 * n.max(1)) as f64, 100.0 * over as f64 / n.max(1) as f64)
}

/// The plot: x = ms/frame relative to llvmpipe with 2 threads (log2, 1/8 to 16), y = mean
/// absolute error (linear, 0 to the largest). One colored square per (scene, configuration).
fn plot(points: &[(usize, f64, f64)], configs: &[Config], path: &std::path::Path) {
    let (w, h, m) = (900u32, 520u32, 50u32);
    let mut img = image::RgbImage::from_pixel(w, h, image::Rgb([255, 255, 255]));
    let ymax = points.iter().map(|p| p.2).fold(0.5f64, f64::max) * 1.1;
    let (lo, hi) = (-3.0f64, 4.0f64);
    let px = |x: f64| m as f64 + (x.log2().clamp(lo, hi) - lo) / (hi - lo) * (w - 2 * m) as f64;
    let py = |y: f64| (h - m) as f64 - (y / ymax) * (h - 2 * m) as f64;
    // Grid: powers of two on x (ratio 1 darker), tenths of the range on y.
    for k in (lo as i32)..=(hi as i32) {
        let x = px(2f64.powi(k)) as u32;
        let shade = if k == 0 { 120 } else { 215 };
        for y in m..h - m {
            img.put_pixel(x, y, image::Rgb([shade, shade, shade]));
        }
    }
    for k in 0..=10 {
        let y = py(ymax * k as f64 / 10.0) as u32;
        for x in m..w - m {
            img.put_pixel(x, y.min(h - 1), image::Rgb([225, 225, 225]));
        }
    }
    for x in m..w - m {
        img.put_pixel(x, h - m, image::Rgb([0, 0, 0]));
    }
    for y in m..=h - m {
        img.put_pixel(m, y, image::Rgb([0, 0, 0]));
    }
    for &(c, x, y) in points {
        let (cx, cy) = (px(x) as i64, py(y) as i64);
        for dy in -3..=3 {
            for dx in -3..=3 {
                let (x, y) = (cx + dx, cy + dy);
                if x >= 0 && y >= 0 && (x as u32) < w && (y as u32) < h {
                    img.put_pixel(x as u32, y as u32, image::Rgb(configs[c].color));
                }
            }
        }
    }
    // Legend: one square per configuration along the top, in the order of the table.
    for (k, cfg) in configs.iter().enumerate() {
        for dy in 0..10 {
            for dx in 0..30 {
                img.put_pixel(m + 40 * k as u32 + dx, 15 + dy, image::Rgb(cfg.color));
            }
        }
    }
    if let Err(e) = img.save(path) {
        eprintln!("cannot write {}: {e}", path.display());
    }
}

fn main() {
    let Some(softgl) = example_softgl() else {
        eprintln!("libsoftgl.so not found next to this example (cargo build --release)");
        std::process::exit(1);
    };
    let Some(mesa) = mesa_osmesa() else {
        eprintln!("Mesa's libOSMesa.so.8 is needed (apt-get install libosmesa6-dev)");
        std::process::exit(1);
    };
    let configs = vec![
        Config { label: "softgl", softgl: true, env: vec![], color: [220, 30, 30] },
        Config { label: "softgl 1 thread", softgl: true, env: vec![("SOFTGL_THREADS", "1")], color: [240, 150, 30] },
        Config {
            label: "softgl GL_FASTEST hints",
            softgl: true,
            env: vec![("SOFTGL_DEFAULT_HINT", "fastest")],
            color: [170, 0, 170],
        },
        Config {
            label: "llvmpipe 1 thread",
            softgl: false,
            env: vec![("GALLIUM_DRIVER", "llvmpipe"), ("LP_NUM_THREADS", "1")],
            color: [40, 160, 40],
        },
        Config {
            label: "llvmpipe 2 threads",
            softgl: false,
            env: vec![("GALLIUM_DRIVER", "llvmpipe"), ("LP_NUM_THREADS", "2")],
            color: [20, 90, 220],
        },
        Config { label: "softpipe", softgl: false, env: vec![("GALLIUM_DRIVER", "softpipe")], color: [0, 0, 0] },
    ];
    // `--scene NAME` limits the run to one scene (and writes nothing to docs/).
    let args: Vec<String> = std::env::args().skip(1).collect();
    let only = match args.as_slice() {
        [flag, name] if flag == "--scene" => Some(name.clone()),
        _ => None,
    };
    let dir = out_dir("speed_error");
    let runner = build_runner(&dir);
    let mut md = String::from(
        "# Speed against error\n\nMade by `cargo run --release --example speed_error` (see the example's documentation).\n\
         Error is against Mesa's softpipe (mean absolute RGB difference in 8-bit units, and % of\n\
         pixels more than 1 apart); time is the median of 5 frames, ms. In the plot\n\
         (speed-vs-error.png) x is the time relative to llvmpipe with 2 threads (log2 scale, 1/8\n\
         to 16, the darker line at 1), y the mean error; colors: softgl red, softgl 1 thread\n\
         orange, softgl with GL_FASTEST hints purple, llvmpipe 1 thread green, llvmpipe 2\n\
         threads blue, softpipe black (legend squares in this order at the top). Where softgl\n\
         and llvmpipe show the same error (fill, blend_fog, small_blocks: they agree with each\n\
         other to within 1, see docs/PERFORMANCE.md), it is softpipe that differs from both.\n\n",
    );
    md += "| scene |";
    for c in &configs {
        let _ = write!(md, " {} ms | err | >1 % |", c.label);
    }
    md += "\n|---|";
    for _ in &configs {
        md += "---:|---:|---:|";
    }
    md += "\n";
    let mut points = Vec::new();
    for src in scene_sources(true) {
        let name = scene_name(&src);
        if only.as_ref().is_some_and(|o| *o != name) {
            continue;
        }
        let so = build_scene(&src, &dir);
        let mut rows = Vec::new();
        for c in &configs {
            let raw = dir.join(format!("{name}.{}.raw", c.label.replace(' ', "_")));
            let lib = if c.softgl { &softgl } else { &mesa };
            let r = run_scene(&runner, lib, &so, &raw, Some(FRAMES), &c.env);
            let ms = r.as_ref().ok().and_then(|s| median_ms(s));
            let img = r.ok().and_then(|_| read_runner_image(&raw).ok());
            rows.push((ms, img));
        }
        let reference = rows.last().and_then(|r| r.1.as_ref()).map(|i| i.rgba.clone());
        let base = rows[4].0;
        let _ = write!(md, "| {name} |");
        print!("{name:<24}");
        for (k, (ms, img)) in rows.iter().enumerate() {
            let err = match (img, &reference) {
                (Some(i), Some(r)) if i.rgba.len() == r.len() => Some(error(&i.rgba, r)),
                _ => None,
            };
            match (ms, err) {
                (Some(ms), Some((mean, over))) => {
                    let _ = write!(md, " {ms:.1} | {mean:.3} | {over:.2} |");
                    print!(" {:>8.1} ms {mean:.3}", ms);
                    if let Some(b) = base {
                        points.push((k, ms / b, mean));
                    }
                }
                _ => {
                    md += " - | - | - |";
                    print!(" {:>8} ", "-");
                }
            }
        }
        md += "\n";
        println!();
    }
    if only.is_some() {
        return;
    }
    let root = repo_root();
    let png = root.join("docs/speed-vs-error.png");
    plot(&points, &configs, &png);
    md += "\n![speed against error](speed-vs-error.png)\n";
    let out = root.join("docs/speed-vs-error.md");
    if let Err(e) = std::fs::write(&out, md) {
        eprintln!("cannot write {}: {e}", out.display());
        std::process::exit(1);
    }
    println!("wrote {} and {}", out.display(), png.display());
}
