//! Thread scaling (`bench --scale`, issue 24): each benchmark scene on softgl with
//! SOFTGL_THREADS = 1 and 2 (measured: medians of alternated rounds), and with SOFTGL_PROFILE
//! at 2, 4 and 8 threads (src/raster/profile.rs): the serial part, the per-thread busy time
//! and the frame time projected onto 2, 4 and 8 cores from the tasks' CPU times. The
//! projection at 2 is printed beside the measured 2-thread time so that the model's error is
//! in the same table; 4 and 8 threads on this 2-core machine are oversubscribed, which is
//! why CPU time (not wall time) is what the profile records.

use crate::common::*;
use std::path::Path;
use std::process::Command;

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// One profiled frame's fields.
#[derive(Default, Clone)]
struct Frame {
    serial: f64,
    jobs: f64,
    tiles: f64,
    busy: Vec<f64>,
    proj: Vec<f64>,
    bound: Vec<f64>,
}

fn parse(line: &str) -> Option<(usize, Frame)> {
    let rest = line.strip_prefix("softgl-profile: ")?;
    let mut f = Frame::default();
    let mut frame = None;
    let mut it = rest.split_whitespace();
    while let (Some(k), Some(v)) = (it.next(), it.next()) {
        let list = || v.split(',').filter_map(|x| x.parse().ok()).collect::<Vec<f64>>();
        match k {
            "frame" => frame = v.parse().ok(),
            "serial_ms" => f.serial = v.parse().ok()?,
            "jobs_ms" => f.jobs = v.parse().ok()?,
            "tiles_ms" => f.tiles = v.parse().ok()?,
            "busy_ms" => f.busy = list(),
            "proj_ms" => f.proj = list(),
            "bound_ms" => f.bound = list(),
            _ => {}
        }
    }
    Some((frame?, f))
}

/// Run the scene; (median ms/frame, the timed frames' profiles when profiled).
fn run(
    runner: &Path,
    lib: &Path,
    so: &Path,
    raw: &Path,
    frames: u32,
    threads: usize,
    profile: bool,
) -> (f64, Vec<Frame>) {
    let mut cmd = Command::new(runner);
    cmd.arg(lib).arg(so).arg(raw).arg("--frames").arg(frames.to_string());
    cmd.env("SOFTGL_THREADS", threads.to_string());
    if profile {
        cmd.env("SOFTGL_PROFILE", "1");
    }
    let Ok(out) = cmd.output() else { return (f64::NAN, vec![]) };
    let stdout = String::from_utf8_lossy(&out.stdout);
    let ms = stdout
        .lines()
        .find_map(|l| l.strip_prefix("median_ms:"))
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(f64::NAN);
    // Frame 0 is the warm-up (and everything before it); the timed frames follow.
    let profiles = String::from_utf8_lossy(&out.stderr)
        .lines()
        .filter_map(parse)
        .filter(|(i, _)| *i >= 1 && *i <= frames as usize)
        .map(|(_, f)| f)
        .collect();
    (ms, profiles)
}

/// Each field's median over the frames.
fn median_frame(frames: &[Frame]) -> Frame {
    let col = |g: &dyn Fn(&Frame) -> f64| median(frames.iter().map(g).collect());
    let width = |g: &dyn Fn(&Frame) -> usize| frames.iter().map(g).max().unwrap_or(0);
    let nb = width(&|f| f.busy.len());
    let np = width(&|f| f.proj.len());
    Frame {
        serial: col(&|f| f.serial),
        jobs: col(&|f| f.jobs),
        tiles: col(&|f| f.tiles),
        busy: (0..nb).map(|i| col(&|f| f.busy.get(i).copied().unwrap_or(0.0))).collect(),
        proj: (0..np).map(|i| col(&|f| f.proj.get(i).copied().unwrap_or(f64::NAN))).collect(),
        bound: (0..np).map(|i| col(&|f| f.bound.get(i).copied().unwrap_or(f64::NAN))).collect(),
    }
}

/// The projection for `cores` (profile.rs's CORES: 1, 2, 4, 8): (lower bound, no overlap).
fn proj(f: &Frame, cores: usize) -> (f64, f64) {
    let i = [1, 2, 4, 8].iter().position(|&c| c == cores).unwrap_or(0);
    (f.bound.get(i).copied().unwrap_or(f64::NAN), f.proj.get(i).copied().unwrap_or(f64::NAN))
}

fn range((lo, hi): (f64, f64)) -> String {
    format!("{lo:.2}-{hi:.2}")
}

pub fn run_all(rounds: usize, frames: u32, only: Option<&str>, softgl: &Path) {
    let dir = out_dir("bench-scale");
    let runner = build_runner(&dir);
    let scenes: Vec<_> =
        scene_sources(true).into_iter().filter(|s| only.map_or(true, |o| scene_name(s).contains(o))).collect();
    println!(
        "{:<22} {:>8} {:>8} {:>13} {:>7} {:>13} {:>13} {:>11}  busy at 8 (min-max ms)",
        "scene", "1T ms", "2T ms", "2 cores", "serial", "4 cores", "8 cores", "1T / 8"
    );
    for src in &scenes {
        let name = scene_name(src);
        let so = build_scene(src, &dir);
        let raw = dir.join(format!("{name}.raw"));
        let (mut t1, mut t2) = (Vec::new(), Vec::new());
        let mut profiled: [Vec<Frame>; 3] = Default::default();
        for _ in 0..rounds {
            t1.push(run(&runner, softgl, &so, &raw, frames, 1, false).0);
            t2.push(run(&runner, softgl, &so, &raw, frames, 2, false).0);
            for (i, threads) in [2, 4, 8].into_iter().enumerate() {
                profiled[i].extend(run(&runner, softgl, &so, &raw, frames, threads, true).1);
            }
        }
        let (t1, t2) = (median(t1), median(t2));
        let [p2, p4, p8] = profiled.map(|f| median_frame(&f));
        // The serial share of the work at 8 threads: the calling thread's own CPU time over
        // all CPU time spent on the frame.
        let total = p8.serial + p8.jobs + p8.tiles;
        let serial = if total > 0.0 { 100.0 * p8.serial / total } else { f64::NAN };
        let busy = &p8.busy;
        let (bmin, bmax) = busy.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        let (lo8, hi8) = proj(&p8, 8);
        println!(
            "{name:<22} {t1:>8.2} {t2:>8.2} {:>13} {serial:>6.1}% {:>13} {:>13} {:>11}  {bmin:.2}-{bmax:.2} ({} threads)",
            range(proj(&p2, 2)),
            range(proj(&p4, 4)),
            range((lo8, hi8)),
            range((t1 / hi8, t1 / lo8)),
            busy.len()
        );
    }
    println!(
        "1T/2T: measured ms/frame (medians of {rounds} alternated rounds of {frames} frames); 2/4/8 cores: the profile's\nprojection of a frame onto that many cores from a run with that many threads, from full overlap of the calling\nthread's serial work with the pool's (lower) to none (upper); 1T / 8: the projected speedup from one thread to 8\ncores; serial: the calling thread's own share of the CPU time at 8 threads; busy: each thread's CPU time in jobs\nand tiles at 8 threads."
    );
}
