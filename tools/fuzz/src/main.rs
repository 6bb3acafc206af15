//! softgl-fuzz: random legal GL 1.x + OSMesa call streams against a GL library loaded at
//! run time (softgl's libsoftgl.so, or Mesa's libOSMesa.so.8 for comparison), one forked
//! child per seed, with guard pages around every buffer handed to GL. See docs/FUZZING.md.

use softgl_fuzz::{gen, lib_gl, sys};

use std::io::Write as _;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

const USAGE: &str = "\
usage: softgl-fuzz [--lib PATH] [--seeds A..B | --seed N] [--calls N] [options]

  --lib PATH        GL/OSMesa library to dlopen (default target/release/libsoftgl.so)
  --seeds A..B      seeds A to B-1 (default 0..100); --seed N: just N
  --calls N         GL calls per seed, split over its threads (default 300)
  --threads-every K every K-th seed runs 2 or 3 threads with contexts of their own (default 5; 0: never)
  --timeout S       seconds before a seed counts as a hang (default 20)
  --jobs J          seeds run at once (default 1)
  --verbose         print every call as C text as it is made (use with --seed)
  --show N          failing seeds reported in full (default 5)
  --tail N          calls shown per thread of a failing seed (default 16)
  --fail-on-panic   a panic softgl caught (printed on stderr) fails the run too
  --quiet           no per-seed lines, only failures and the summary
  --known FILE      failures listed there (lines 'SEED OUTCOME # why') do not fail the run;
                    listed seeds that no longer fail that way are reported

Exit status 1 if any seed crashed, hung, touched a guard page or wrote outside its region.";

struct Opts {
    lib: String,
    seeds: std::ops::Range<u64>,
    calls: u64,
    threads_every: u64,
    timeout: Duration,
    jobs: usize,
    verbose: bool,
    show: usize,
    tail: usize,
    fail_on_panic: bool,
    quiet: bool,
    known: Vec<(u64, String, String)>,
}

fn parse() -> Result<Opts, String> {
    let mut o = Opts {
        lib: "target/release/libsoftgl.so".into(),
        seeds: 0..100,
        calls: 300,
        threads_every: 5,
        timeout: Duration::from_secs(20),
        jobs: 1,
        verbose: false,
        show: 5,
        tail: 16,
        fail_on_panic: false,
        quiet: false,
        known: Vec::new(),
    };
    let mut args = std::env::args().skip(1);
    let num = |v: Option<String>, what: &str| -> Result<u64, String> {
        v.ok_or(format!("{what} needs a value"))?.parse::<u64>().map_err(|e| format!("{what}: {e}"))
    };
    while let Some(a) = args.next() {
        match a.as_str() {
            "--lib" => o.lib = args.next().ok_or("--lib needs a path")?,
            "--seeds" => {
                let v = args.next().ok_or("--seeds needs A..B")?;
                let (a, b) = v.split_once("..").ok_or("--seeds takes A..B")?;
                o.seeds =
                    a.parse().map_err(|e| format!("--seeds: {e}"))?..b.parse().map_err(|e| format!("--seeds: {e}"))?;
            }
            "--seed" => {
                let n = num(args.next(), "--seed")?;
                o.seeds = n..n + 1;
            }
            "--calls" => o.calls = num(args.next(), "--calls")?,
            "--threads-every" => o.threads_every = num(args.next(), "--threads-every")?,
            "--timeout" => o.timeout = Duration::from_secs(num(args.next(), "--timeout")?),
            "--jobs" => o.jobs = num(args.next(), "--jobs")?.max(1) as usize,
            "--show" => o.show = num(args.next(), "--show")? as usize,
            "--tail" => o.tail = num(args.next(), "--tail")? as usize,
            "--verbose" => o.verbose = true,
            "--fail-on-panic" => o.fail_on_panic = true,
            "--quiet" => o.quiet = true,
            "--known" => {
                let path = args.next().ok_or("--known needs a file")?;
                let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
                for line in text.lines() {
                    let (entry, why) = line.split_once('#').unwrap_or((line, ""));
                    let mut w = entry.split_whitespace();
                    let (Some(seed), Some(outcome)) = (w.next(), w.next()) else { continue };
                    let seed = seed.parse().map_err(|e| format!("{path}: {line}: {e}"))?;
                    o.known.push((seed, outcome.to_string(), why.trim().to_string()));
                }
            }
            "-h" | "--help" => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            _ => return Err(format!("unknown argument {a}\n{USAGE}")),
        }
    }
    Ok(o)
}

/// Threads a seed runs (a pure function of the seed, so a reproduction runs the same).
fn threads_for(seed: u64, every: u64) -> usize {
    if every > 0 && seed % every == every - 1 {
        2 + (seed / every % 2) as usize
    } else {
        1
    }
}

/// The child: run the seed's streams, then _exit (no atexit handlers of the library).
fn child(o: &Opts, seed: u64) -> ! {
    sys::install_handler();
    // The zero region plus 3 GiB for the library (Mesa's LLVM and heaps included).
    sys::limit_memory((sys::HUGE as u64) + (3 << 30));
    std::env::set_var("SOFTGL_DEBUG", "1");
    let lib = match lib_gl::Lib::open(&o.lib) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("{e}");
            // SAFETY: ending the child.
            unsafe { libc::_exit(sys::EXIT_SETUP) };
        }
    };
    let n = threads_for(seed, o.threads_every);
    if n == 1 {
        gen::Fz::new(&lib, seed, 0, o.calls, o.verbose).run();
    } else {
        std::thread::scope(|s| {
            for t in 0..n {
                let lib = &lib;
                let calls = o.calls / n as u64;
                let verbose = o.verbose;
                s.spawn(move || {
                    sys::THREAD.with(|c| c.set(t as u32));
                    gen::Fz::new(lib, seed, t as u32, calls, verbose).run();
                });
            }
        });
    }
    let _ = std::io::stdout().flush();
    // SAFETY: ending the child.
    unsafe { libc::_exit(sys::EXIT_OK) };
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Outcome {
    Ok,
    Crash(i32),
    Hang,
    GuardWrite,
    GuardRead,
    Overwrite,
    Panic,
    Setup,
    FuzzerError(i32),
}

impl Outcome {
    fn failed(self, fail_on_panic: bool) -> bool {
        match self {
            Outcome::Ok => false,
            Outcome::Panic => fail_on_panic,
            _ => true,
        }
    }
}

struct Running {
    pid: libc::pid_t,
    seed: u64,
    start: Instant,
    report: &'static sys::Report,
    stderr_fd: i32,
}

struct Done {
    seed: u64,
    outcome: Outcome,
    calls: u64,
    oom: u32,
    detail: String,
    stderr: String,
    tails: Vec<(usize, Vec<(u64, String)>)>,
}

fn spawn(o: &Opts, seed: u64) -> Running {
    let report = sys::new_report();
    let name = c"softgl-fuzz-stderr";
    // SAFETY: memfd_create with a C string name.
    let fd = unsafe { libc::memfd_create(name.as_ptr(), 0) };
    assert!(fd >= 0, "memfd_create failed");
    let _ = std::io::stdout().flush();
    // SAFETY: the parent is single-threaded, so the child may run Rust code after fork.
    let pid = unsafe { libc::fork() };
    assert!(pid >= 0, "fork failed");
    if pid == 0 {
        // SAFETY: the child's stderr becomes the memfd.
        unsafe { libc::dup2(fd, 2) };
        child(o, seed);
    }
    Running { pid, seed, start: Instant::now(), report, stderr_fd: fd }
}

fn read_fd(fd: i32) -> String {
    let mut out = Vec::new();
    let mut buf = [0u8; 4096];
    // SAFETY: reading our own memfd from its start into a local buffer.
    unsafe {
        libc::lseek(fd, 0, libc::SEEK_SET);
        loop {
            let n = libc::read(fd, buf.as_mut_ptr() as *mut libc::c_void, buf.len());
            if n <= 0 || out.len() > 1 << 20 {
                break;
            }
            out.extend_from_slice(&buf[..n as usize]);
        }
        libc::close(fd);
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn finish(r: Running, status: Option<i32>, o: &Opts) -> Done {
    let rep = r.report;
    let stderr = read_fd(r.stderr_fd);
    let fault = rep.fault_addr.load(Ordering::Relaxed);
    let fault_thread = rep.fault_thread.load(Ordering::Relaxed);
    let kind = match rep.fault_kind.load(Ordering::Relaxed) {
        1 => "a guard page",
        2 => "a freed buffer",
        _ => "no buffer of ours",
    };
    let (outcome, mut detail) = match status {
        None => (Outcome::Hang, format!("killed after {:?}", o.timeout)),
        Some(st) if libc::WIFSIGNALED(st) => {
            let sig = libc::WTERMSIG(st);
            let d = if sig == libc::SIGSEGV || sig == libc::SIGBUS {
                format!("signal {sig} at 0x{fault:x} (thread {fault_thread})")
            } else {
                format!("signal {sig}")
            };
            (Outcome::Crash(sig), d)
        }
        Some(st) => match libc::WEXITSTATUS(st) {
            sys::EXIT_OK => (Outcome::Ok, String::new()),
            sys::EXIT_GUARD_WRITE => {
                (Outcome::GuardWrite, format!("write at 0x{fault:x} in {kind} (thread {fault_thread})"))
            }
            sys::EXIT_GUARD_READ => {
                (Outcome::GuardRead, format!("read at 0x{fault:x} in {kind} (thread {fault_thread})"))
            }
            sys::EXIT_SETUP => (Outcome::Setup, stderr.lines().next().unwrap_or("").to_string()),
            99 => (
                Outcome::FuzzerError(99),
                "exit status 99: valgrind --error-exitcode=99 found errors (stderr below)".to_string(),
            ),
            c => (Outcome::FuzzerError(c), format!("exit status {c}")),
        },
    };
    let mut outcome = outcome;
    if outcome == Outcome::Ok && rep.overwrites.load(Ordering::Relaxed) > 0 {
        outcome = Outcome::Overwrite;
        let m = &rep.overwrite_msg;
        let end = m.iter().position(|&b| b == 0).unwrap_or(m.len());
        detail = String::from_utf8_lossy(&m[..end]).into_owned();
    }
    if outcome == Outcome::Ok && stderr.contains("panicked at") {
        outcome = Outcome::Panic;
        detail = panic_lines(&stderr);
    }
    let tails = (0..sys::MAX_THREADS)
        .map(|t| (t, rep.rings[t].lines()))
        .filter(|(_, l)| !l.is_empty())
        .map(|(t, l)| {
            let skip = l.len().saturating_sub(o.tail);
            (t, l[skip..].to_vec())
        })
        .collect();
    let d = Done {
        seed: r.seed,
        outcome,
        calls: rep.calls.load(Ordering::Relaxed),
        oom: rep.oom.load(Ordering::Relaxed),
        detail,
        stderr,
        tails,
    };
    sys::free_report(rep);
    d
}

/// The first panic's message and location.
fn panic_lines(stderr: &str) -> String {
    let mut lines = stderr.lines().skip_while(|l| !l.contains("panicked at"));
    let a = lines.next().unwrap_or("");
    let b = lines.next().unwrap_or("");
    format!("{} {}", a.trim(), b.trim())
}

fn main() {
    let o = match parse() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    // Entry points the library lacks: the generator skips the few optional ones; a missing
    // core one would panic in the child, so say so up front.
    match lib_gl::Lib::open(&o.lib) {
        Ok(l) => {
            let miss = l.gl.missing();
            let imaging = ["Color", "Convolution", "Histogram", "Minmax", "SeparableFilter"];
            let miss: Vec<_> = miss.into_iter().filter(|n| !imaging.iter().any(|i| n.contains(i))).collect();
            if !miss.is_empty() {
                println!("note: {} lacks {} entry points: {}", o.lib, miss.len(), miss.join(" "));
            }
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
    // The check above dlopened the library in the parent; its threads (if any) are not
    // inherited, but its state is: a fresh process per seed would be cleaner, fork is cheap.
    let started = Instant::now();
    let mut pending = o.seeds.clone();
    let mut running: Vec<Running> = Vec::new();
    let mut done: Vec<Done> = Vec::new();
    loop {
        while running.len() < o.jobs {
            let Some(seed) = pending.next() else { break };
            running.push(spawn(&o, seed));
        }
        if running.is_empty() {
            break;
        }
        let mut i = 0;
        while i < running.len() {
            let mut st = 0;
            // SAFETY: waiting for our own child.
            let rc = unsafe { libc::waitpid(running[i].pid, &mut st, libc::WNOHANG) };
            let timed_out = running[i].start.elapsed() > o.timeout;
            if rc == running[i].pid || timed_out {
                let status = if rc == running[i].pid {
                    Some(st)
                } else {
                    // SAFETY: killing and reaping our own child.
                    unsafe {
                        libc::kill(running[i].pid, libc::SIGKILL);
                        libc::waitpid(running[i].pid, &mut st, 0);
                    }
                    None
                };
                let r = running.swap_remove(i);
                let d = finish(r, status, &o);
                if !o.quiet || d.outcome.failed(o.fail_on_panic) {
                    let extra = if d.detail.is_empty() { String::new() } else { format!(": {}", d.detail) };
                    println!(
                        "seed {}: {:?} calls={} oom={} threads={}{extra}",
                        d.seed,
                        d.outcome,
                        d.calls,
                        d.oom,
                        threads_for(d.seed, o.threads_every)
                    );
                }
                if o.verbose && !d.stderr.is_empty() {
                    print!("stderr:\n{}", d.stderr);
                }
                done.push(d);
            } else {
                i += 1;
            }
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    done.sort_by_key(|d| d.seed);
    summary(&o, &done, started.elapsed());
}

fn summary(o: &Opts, done: &[Done], elapsed: Duration) {
    let count = |f: &dyn Fn(Outcome) -> bool| done.iter().filter(|d| f(d.outcome)).count();
    let calls: u64 = done.iter().map(|d| d.calls).sum();
    let failing: Vec<&Done> =
        done.iter().filter(|d| d.outcome.failed(o.fail_on_panic) || d.outcome == Outcome::Panic).collect();
    for d in failing.iter().take(o.show) {
        println!("\n== seed {} {:?}: {}", d.seed, d.outcome, d.detail);
        println!(
            "   reproduce: softgl-fuzz --lib {} --seed {} --calls {} --threads-every {} --verbose",
            o.lib, d.seed, o.calls, o.threads_every
        );
        for (t, lines) in &d.tails {
            println!("   thread {t}, last calls:");
            for (n, l) in lines {
                println!("   {n:6} {l}");
            }
        }
        if !d.stderr.is_empty() {
            let s: String = d.stderr.chars().take(1500).collect();
            println!("   stderr: {}", s.trim_end().replace('\n', "\n           "));
        }
    }
    let oom_seeds = done.iter().filter(|d| d.oom > 0).count();
    let oom: u64 = done.iter().map(|d| d.oom as u64).sum();
    println!(
        "\nsummary: {} seeds, {} calls in {:.1} s: ok {}, crash {}, hang {}, guard-write {}, guard-read {}, overwrite {}, panic {}, other {}; GL_OUT_OF_MEMORY {} times in {} seeds",
        done.len(),
        calls,
        elapsed.as_secs_f64(),
        count(&|x| x == Outcome::Ok),
        count(&|x| matches!(x, Outcome::Crash(_))),
        count(&|x| x == Outcome::Hang),
        count(&|x| x == Outcome::GuardWrite),
        count(&|x| x == Outcome::GuardRead),
        count(&|x| x == Outcome::Overwrite),
        count(&|x| x == Outcome::Panic),
        count(&|x| matches!(x, Outcome::Setup | Outcome::FuzzerError(_))),
        oom,
        oom_seeds
    );
    let bad: Vec<String> = failing.iter().take(20).map(|d| format!("{}({:?})", d.seed, d.outcome)).collect();
    if !bad.is_empty() {
        println!("failing seeds: {}", bad.join(" "));
    }
    // Known failures: the outcome's name without its signal number (Crash(11) -> Crash).
    let class = |x: Outcome| format!("{x:?}").split('(').next().unwrap_or("").to_string();
    let is_known = |d: &Done| o.known.iter().any(|(s, c, _)| *s == d.seed && *c == class(d.outcome));
    let unexpected: Vec<&Done> = done.iter().filter(|d| d.outcome.failed(o.fail_on_panic) && !is_known(d)).collect();
    if !o.known.is_empty() {
        let ran: std::collections::HashMap<u64, &Done> = done.iter().map(|d| (d.seed, d)).collect();
        for (seed, c, why) in &o.known {
            match ran.get(seed) {
                Some(d) if class(d.outcome) == *c => println!("known failure: seed {seed} {c} ({why})"),
                Some(d) => println!("known failure seed {seed} {c} is now {:?}: update the list ({why})", d.outcome),
                None => {}
            }
        }
    }
    if !unexpected.is_empty() {
        println!("new failures (as a known-failures list):");
        for d in &unexpected {
            println!("{} {} # {}", d.seed, class(d.outcome), d.detail);
        }
    }
    std::process::exit(if unexpected.is_empty() { 0 } else { 1 });
}
