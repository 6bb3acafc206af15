//! SOFTGL_PROFILE (src/raster/profile.rs): bench_fill (50 full-screen quads) with 3 threads
//! prints one line per glFinish frame whose figures hang together: every timed frame has
//! tile work on all three threads, the busy times add up to the jobs' and tiles' CPU time,
//! the projection shrinks from 1 to 8 cores but never below the lower bound or below the
//! longest single thread's share, and the image equals the unprofiled run's.

mod common;

use common::*;
use std::process::Command;

fn field<'a>(line: &'a str, key: &str) -> &'a str {
    let mut it = line.split_whitespace();
    while let Some(k) = it.next() {
        if k == key {
            return it.next().unwrap_or("");
        }
    }
    panic!("no {key} in {line}")
}

fn list(line: &str, key: &str) -> Vec<f64> {
    field(line, key).split(',').map(|v| v.parse().unwrap()).collect()
}

#[test]
fn profile_lines_add_up() {
    let dir = out_dir("profile");
    let runner = build_runner(&dir);
    let src = repo_root().join("tests/scenes/bench_fill.c");
    let so = build_scene(&src, &dir);
    let plain = dir.join("plain.raw");
    run_scene(&runner, &softgl_lib(), &so, &plain, Some(2), &[("SOFTGL_THREADS", "3")]).unwrap();
    let profiled = dir.join("profiled.raw");
    let out = Command::new(&runner)
        .arg(softgl_lib())
        .arg(&so)
        .arg(&profiled)
        .args(["--frames", "2"])
        .env("SOFTGL_THREADS", "3")
        .env("SOFTGL_PROFILE", "1")
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("softgl-profile: ")).collect();
    println!("{}", lines.join("\n"));
    // The warm-up frame and two timed frames.
    assert_eq!(lines.len(), 3, "{err}");
    for l in &lines[1..] {
        let num = |k| field(l, k).parse::<f64>().unwrap();
        let (wall, tiles, jobs) = (num("wall_ms"), num("tiles_ms"), num("jobs_ms"));
        let busy = list(l, "busy_ms");
        let (proj, bound) = (list(l, "proj_ms"), list(l, "bound_ms"));
        assert!(wall > 0.0 && tiles > 0.0, "{l}");
        assert_eq!(busy.len(), 3, "three threads: {l}");
        assert!(busy.iter().all(|&b| b > 0.0), "every thread rasterized: {l}");
        let sum: f64 = busy.iter().sum();
        // Each value is rounded to 1 us in the line.
        assert!((sum - (tiles + jobs)).abs() < 0.01, "busy {sum} = tiles + jobs {}: {l}", tiles + jobs);
        assert_eq!(proj.len(), 4);
        for i in 1..4 {
            assert!(proj[i] <= proj[i - 1] + 1e-3, "fewer cores are never faster: {l}");
        }
        for i in 0..4 {
            assert!(bound[i] <= proj[i] + 1e-3, "bound <= projection: {l}");
        }
        // One core does everything: the projection is all the work.
        assert!((proj[0] - (num("serial_ms") + tiles + jobs)).abs() < 0.01, "{l}");
    }
    let (a, b) = (read_runner_image(&plain).unwrap(), read_runner_image(&profiled).unwrap());
    assert!(a.rgba == b.rgba, "profiling changes no pixel");
}
