//! An Xvfb server for the GLX and EGL tests (tests/glx.rs, tests/egl.rs include this file as
//! a module of their own: it has `unsafe` for kill(2), which tests/safe_api.rs's shared
//! helpers must not).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// An Xvfb server on a free display, killed on drop.
pub struct Xvfb {
    child: Child,
    pub display: String,
}

static START: Mutex<()> = Mutex::new(());

fn find_xvfb() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path).map(|d| d.join("Xvfb")).find(|p| p.is_file())
}

impl Xvfb {
    pub fn start(dir: &Path) -> Option<Xvfb> {
        let Some(exe) = find_xvfb() else {
            assert!(
                std::env::var("SOFTGL_REQUIRE_OSMESA").as_deref() != Ok("1"),
                "Xvfb is required (SOFTGL_REQUIRE_OSMESA=1) but not installed: apt-get install xvfb (scripts/setup.sh)"
            );
            eprintln!("SKIP: Xvfb not installed (apt-get install xvfb); X test skipped");
            return None;
        };
        let _g = START.lock().unwrap_or_else(|e| e.into_inner());
        for n in 91..160 {
            let lock = PathBuf::from(format!("/tmp/.X{n}-lock"));
            let socket = PathBuf::from(format!("/tmp/.X11-unix/X{n}"));
            if lock.exists() || socket.exists() {
                // A lock left by an Xvfb that is gone (killed) does not hold the display.
                let pid: Option<i32> = std::fs::read_to_string(&lock).ok().and_then(|s| s.trim().parse().ok());
                // SAFETY: kill(pid, 0) only checks whether the process exists.
                let alive = pid.is_some_and(|p| unsafe { libc::kill(p, 0) } == 0);
                if alive || pid.is_none() {
                    continue;
                }
                let _ = std::fs::remove_file(&lock);
                let _ = std::fs::remove_file(&socket);
            }
            let log = std::fs::File::create(dir.join(format!("xvfb-{n}.log"))).expect("xvfb log");
            let mut child = Command::new(&exe)
                .args([format!(":{n}").as_str(), "-screen", "0", "640x480x24", "-nolisten", "tcp"])
                .stdout(Stdio::null())
                .stderr(log)
                .spawn()
                .expect("start Xvfb");
            let start = Instant::now();
            while start.elapsed() < Duration::from_secs(20) {
                if child.try_wait().ok().flatten().is_some() {
                    break; // display taken after all: try the next one
                }
                let ours = std::fs::read_to_string(&lock).is_ok_and(|s| s.trim() == child.id().to_string());
                if ours && socket.exists() {
                    return Some(Xvfb { child, display: format!(":{n}") });
                }
                std::thread::sleep(Duration::from_millis(50));
            }
            let _ = child.kill();
            let _ = child.wait();
        }
        panic!("could not start Xvfb on any display :91..:159");
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        // SIGTERM lets Xvfb remove its /tmp/.X<n>-lock and socket (SIGKILL would leave them
        // and use up the display numbers); SIGKILL only if it does not exit in time.
        // SAFETY: kill(2) on the child's pid, which has not been reaped yet.
        unsafe { libc::kill(self.child.id() as libc::pid_t, libc::SIGTERM) };
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(5) {
            if self.child.try_wait().ok().flatten().is_some() {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Run a program with a time limit; returns (success, stdout, stderr).
pub fn run(cmd: &mut Command) -> (bool, String, String) {
    cmd.stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut child = cmd.spawn().expect("run test program");
    let start = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let out = child.wait_with_output().expect("output");
    let mut err = String::from_utf8_lossy(&out.stderr).into_owned();
    if !out.status.success() {
        err += &format!("\n({})\n", out.status);
    }
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned(), err)
}
