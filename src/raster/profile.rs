//! `SOFTGL_PROFILE=1`: where a frame's time goes across the raster threads, and what the
//! same work would take on more cores than this machine has (issue 24, thread scaling).
//!
//! A frame is the time from one glFinish to the next (frame 0: from the first draw). For each
//! frame one line goes to stderr:
//!
//! ```text
//! softgl-profile: frame N wall_ms W serial_ms S jobs_ms J tiles_ms R here_ms H busy_ms b0,b1,..
//!     proj_ms p1,p2,p4,p8 bound_ms l1,l2,l4,l8
//! ```
//!
//! - `serial_ms`: the calling thread's CPU time outside the pool (API calls, recording,
//!   draws too small to defer, the copy-out of small frames, rasterization it does alone in
//!   `raster_here`, which `here_ms` repeats) — the part no number of threads shortens;
//! - `jobs_ms`: the deferred draws' vertex stage and set-up (`Segment::run_jobs`), and
//!   `tiles_ms`: tile rasterization of handed-over segments, both as CPU time of whichever
//!   thread ran them (CPU time, not wall time, so that threads oversubscribing the cores do
//!   not count the time they wait for one);
//! - `busy_ms`: each thread's CPU time in jobs and tiles (index 0: the calling thread);
//! - `proj_ms`: the frame projected onto 1, 2, 4 and 8 cores: serial + jobs / P + each
//!   segment's tiles scheduled greedily, in their claim order, onto P workers (what the
//!   pool's tile counter does), with nothing overlapping the calling thread's serial work;
//!   `bound_ms`: the lower bound max(serial, all work / P), where everything overlaps. Jobs
//!   are taken as perfectly parallel and memory bandwidth as unshared: a model, checked
//!   against measured frames at P = 2 (docs/PERFORMANCE.md, "Thread scaling").
//!
//! Off (the default), each hook is one relaxed load of a cached flag.

use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::Mutex;

/// Cores the projection schedules onto.
pub(crate) const CORES: [usize; 4] = [1, 2, 4, 8];
/// Threads whose busy time is kept apart (more are added to the last).
const MAX_THREADS: usize = 16;

/// Whether SOFTGL_PROFILE is set (read once).
#[inline]
pub(crate) fn enabled() -> bool {
    static ON: AtomicU8 = AtomicU8::new(2);
    match ON.load(Ordering::Relaxed) {
        2 => {
            let on = std::env::var("SOFTGL_PROFILE").is_ok_and(|v| !v.is_empty() && v != "0");
            ON.store(on as u8, Ordering::Relaxed);
            if on {
                // Frame 0 starts at the first question (the first draw or glFinish).
                with_acc(|_| ());
            }
            on
        }
        v => v == 1,
    }
}

/// This thread's CPU time in nanoseconds.
pub(crate) fn thread_cpu_ns() -> u64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes the timespec it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

fn wall_ns() -> u64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: as above.
    unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut ts) };
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

thread_local! {
    /// This thread's index in `busy` (0: a thread that is not one of the pool's).
    static WORKER: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// The current thread's index in the busy list.
pub(crate) fn worker() -> usize {
    WORKER.with(|w| w.get())
}

/// Name the current thread as pool thread `i` (1, 2, ...).
pub(crate) fn set_worker(i: usize) {
    WORKER.with(|w| w.set(i.min(MAX_THREADS - 1)));
}

#[derive(Default)]
struct Acc {
    frame: u64,
    /// The calling thread's CPU and wall clock at the last frame end.
    start_cpu: u64,
    start_wall: u64,
    /// CPU time the calling thread spent helping the pool (waits included).
    help: u64,
    here: u64,
    jobs: u64,
    tiles: u64,
    busy: [u64; MAX_THREADS],
    /// Σ over segments of their tiles' greedy makespan on each of `CORES`.
    tiles_on: [u64; CORES.len()],
}

static ACC: Mutex<Option<Acc>> = Mutex::new(None);

fn with_acc(f: impl FnOnce(&mut Acc)) {
    let mut g = ACC.lock().unwrap_or_else(|e| e.into_inner());
    f(g.get_or_insert_with(|| Acc { start_cpu: thread_cpu_ns(), start_wall: wall_ns(), ..Acc::default() }));
}

/// A deferred job of `ns` CPU time ran on this thread.
pub(crate) fn job(ns: u64) {
    let w = WORKER.with(|w| w.get());
    with_acc(|a| {
        a.jobs += ns;
        a.busy[w] += ns;
    });
}

/// A handed-over segment finished; `tiles` are its tiles in claim order as (the index of the
/// thread that ran it, its CPU time in ns).
pub(crate) fn segment(tiles: &[(usize, u64)]) {
    let times: Vec<u64> = tiles.iter().map(|t| t.1).collect();
    let total: u64 = times.iter().sum();
    let spans = CORES.map(|p| makespan(&times, p));
    with_acc(|a| {
        a.tiles += total;
        for (i, s) in spans.iter().enumerate() {
            a.tiles_on[i] += s;
        }
        for &(w, ns) in tiles {
            a.busy[w.min(MAX_THREADS - 1)] += ns;
        }
    });
}

/// The calling thread rasterized a frame alone for `ns` (counted as serial).
pub(crate) fn here(ns: u64) {
    with_acc(|a| a.here += ns);
}

/// The calling thread spent `ns` of CPU time in the pool (helping or waiting).
pub(crate) fn helped(ns: u64) {
    with_acc(|a| a.help += ns);
}

/// Tiles of `d` (in claim order) handed to whichever of `p` workers is free first.
fn makespan(d: &[u64], p: usize) -> u64 {
    let mut free = [0u64; 8];
    let free = &mut free[..p.clamp(1, 8)];
    for &t in d {
        let i = (0..free.len()).min_by_key(|&i| free[i]).unwrap_or(0);
        free[i] += t;
    }
    free.iter().copied().max().unwrap_or(0)
}

/// A glFinish ended a frame: print it and start the next.
pub(crate) fn frame_end() {
    let (cpu, wall) = (thread_cpu_ns(), wall_ns());
    let line = {
        let mut g = ACC.lock().unwrap_or_else(|e| e.into_inner());
        let a = g.get_or_insert_with(|| Acc { start_cpu: cpu, start_wall: wall, ..Acc::default() });
        let ms = |ns: u64| ns as f64 / 1e6;
        // The calling thread's own work: its CPU time minus what it did in the pool.
        let serial = (cpu - a.start_cpu).saturating_sub(a.help);
        let used = a.busy.iter().rposition(|&b| b > 0).map_or(1, |i| i + 1);
        let busy: Vec<String> = a.busy[..used].iter().map(|&b| format!("{:.3}", ms(b))).collect();
        let proj: Vec<String> = CORES
            .iter()
            .enumerate()
            .map(|(i, &p)| format!("{:.3}", ms(serial + a.jobs / p as u64 + a.tiles_on[i])))
            .collect();
        let all = serial + a.jobs + a.tiles;
        let bound: Vec<String> = CORES.iter().map(|&p| format!("{:.3}", ms(serial.max(all / p as u64)))).collect();
        let line = format!(
            "softgl-profile: frame {} wall_ms {:.3} serial_ms {:.3} jobs_ms {:.3} tiles_ms {:.3} here_ms {:.3} busy_ms {} proj_ms {} bound_ms {}",
            a.frame,
            ms(wall - a.start_wall),
            ms(serial),
            ms(a.jobs),
            ms(a.tiles),
            ms(a.here),
            busy.join(","),
            proj.join(","),
            bound.join(",")
        );
        *a = Acc { frame: a.frame + 1, start_cpu: cpu, start_wall: wall, ..Acc::default() };
        line
    };
    eprintln!("{line}");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn greedy_makespan() {
        assert_eq!(makespan(&[], 4), 0);
        assert_eq!(makespan(&[5, 5, 5, 5], 1), 20);
        assert_eq!(makespan(&[5, 5, 5, 5], 2), 10);
        // One long tile bounds the segment whatever the core count.
        assert_eq!(makespan(&[30, 1, 1, 1], 8), 30);
        // Claim order matters: the long tile comes last, after the others filled two workers.
        assert_eq!(makespan(&[4, 4, 4, 10], 2), 14);
    }
}
