//! Shared helpers for the integration tests: where the built library is, how to compile a C
//! program against include/, where Mesa's OSMesa is, and how to compare two images.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// For the examples: the newest libsoftgl.so among target/<profile>/ and its deps/, next to
/// the running example's binary (target/<profile>/examples/NAME).
pub fn example_softgl() -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let profile_dir = exe.parent()?.parent()?;
    [profile_dir.join("libsoftgl.so"), profile_dir.join("deps/libsoftgl.so")]
        .into_iter()
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
        .max()
        .map(|(_, p)| p)
}

/// Repository root (where Cargo.toml is).
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Directory holding the `libsoftgl.so` built for this test run (`target/<profile>/deps`).
pub fn softgl_lib_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let deps = exe.parent().expect("deps dir").to_path_buf();
    assert!(deps.join("libsoftgl.so").exists(), "libsoftgl.so not found beside the test binary in {}", deps.display());
    deps
}

/// Path of the softgl shared library built for this test run.
pub fn softgl_lib() -> PathBuf {
    softgl_lib_dir().join("libsoftgl.so")
}

/// Mesa's libOSMesa, if installed. With SOFTGL_REQUIRE_OSMESA=1 a missing library is a
/// failure instead of a skip.
pub fn mesa_osmesa() -> Option<PathBuf> {
    for p in [
        "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8",
        "/usr/lib/aarch64-linux-gnu/libOSMesa.so.8",
        "/usr/lib64/libOSMesa.so.8",
        "/usr/lib/libOSMesa.so.8",
    ] {
        if Path::new(p).exists() {
            return Some(PathBuf::from(p));
        }
    }
    if std::env::var("SOFTGL_REQUIRE_OSMESA").as_deref() == Ok("1") {
        panic!("Mesa's libOSMesa.so.8 is required (SOFTGL_REQUIRE_OSMESA=1) but was not found; apt-get install libosmesa6-dev");
    }
    eprintln!("SKIP: Mesa's libOSMesa.so.8 not found (apt-get install libosmesa6-dev); comparison skipped");
    None
}

/// Per-test scratch directory under target/test-output/<name>, created fresh.
pub fn out_dir(name: &str) -> PathBuf {
    let d = repo_root().join("target").join("test-output").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("create test output dir");
    d
}

/// Compile C sources with the system compiler against our include/. `extra` is appended
/// (libraries, -shared, ...). Panics with the compiler's output on failure.
pub fn cc(sources: &[PathBuf], output: &Path, extra: &[&str]) {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let mut cmd = Command::new(&cc);
    cmd.arg("-O1").arg("-Wall").arg("-I").arg(repo_root().join("include"));
    for s in sources {
        cmd.arg(s);
    }
    cmd.arg("-o").arg(output);
    cmd.args(extra);
    let out = cmd.output().unwrap_or_else(|e| panic!("running {cc}: {e}"));
    assert!(
        out.status.success(),
        "compiling {:?} failed:\n{}{}",
        sources,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Compile a C program and link it against libsoftgl (with an rpath so it runs as is).
pub fn cc_softgl(sources: &[PathBuf], output: &Path, extra: &[&str]) {
    let dir = softgl_lib_dir();
    let l = format!("-L{}", dir.display());
    let rpath = format!("-Wl,-rpath,{}", dir.display());
    let mut args = vec![l.as_str(), "-lsoftgl", rpath.as_str(), "-lm"];
    args.extend_from_slice(extra);
    cc(sources, output, &args);
}

/// Image difference figures, per channel over RGBA8 pixels.
#[derive(Debug, Clone, Copy)]
pub struct DiffStats {
    pub pixels: usize,
    pub exact: usize,
    pub within1: usize,
    pub max_diff: u8,
}

impl DiffStats {
    pub fn pct_exact(&self) -> f64 {
        100.0 * self.exact as f64 / self.pixels.max(1) as f64
    }
    pub fn pct_within1(&self) -> f64 {
        100.0 * self.within1 as f64 / self.pixels.max(1) as f64
    }
}

impl std::fmt::Display for DiffStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{:7.3}% exact, {:7.3}% within +-1, max diff {:3}",
            self.pct_exact(),
            self.pct_within1(),
            self.max_diff
        )
    }
}

/// Compare two RGBA8 images of the same size. `channels` selects which channels count
/// (e.g. 3 to ignore alpha).
pub fn compare_rgba(a: &[u8], b: &[u8], channels: usize) -> DiffStats {
    assert_eq!(a.len(), b.len(), "image sizes differ");
    let mut s = DiffStats { pixels: a.len() / 4, exact: 0, within1: 0, max_diff: 0 };
    for (pa, pb) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let mut m = 0u8;
        for c in 0..channels {
            m = m.max(pa[c].abs_diff(pb[c]));
        }
        if m == 0 {
            s.exact += 1;
        }
        if m <= 1 {
            s.within1 += 1;
        }
        s.max_diff = s.max_diff.max(m);
    }
    s
}

/// Write an RGBA8 image (rows bottom-up, as GL reads them) to a PNG, top-down.
pub fn write_png_bottom_up(path: &Path, rgba: &[u8], w: u32, h: u32) {
    let mut flipped = Vec::with_capacity(rgba.len());
    for y in (0..h as usize).rev() {
        flipped.extend_from_slice(&rgba[y * w as usize * 4..(y + 1) * w as usize * 4]);
    }
    image::save_buffer(path, &flipped, w, h, image::ExtendedColorType::Rgba8).expect("write png");
}

// ---- Scene runner (tests/c/runner.c) and scenes (tests/scenes/*.c) ----

/// Environment for running Mesa's OSMesa deterministically: llvmpipe, one thread.
pub const MESA_LLVMPIPE_ENV: &[(&str, &str)] = &[("GALLIUM_DRIVER", "llvmpipe"), ("LP_NUM_THREADS", "1")];

/// How long one runner invocation may take before it is killed (a hung renderer must not
/// hang the test run).
pub const RUNNER_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(120);

/// An image written by the runner: "SGLR", u32 width, u32 height, u32 0 (little endian),
/// then width*height RGBA8 pixels, rows bottom-up.
#[derive(Debug, Clone)]
pub struct RunnerImage {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

/// Read a runner output file, checking its header and size.
pub fn read_runner_image(path: &Path) -> Result<RunnerImage, String> {
    let data = std::fs::read(path).map_err(|e| format!("reading {}: {e}", path.display()))?;
    if data.len() < 16 || &data[0..4] != b"SGLR" {
        return Err(format!("{}: not a runner image (bad header)", path.display()));
    }
    let u32_at = |i: usize| u32::from_le_bytes(data[i..i + 4].try_into().unwrap());
    let (width, height) = (u32_at(4), u32_at(8));
    let expected = 16 + width as usize * height as usize * 4;
    if data.len() != expected {
        return Err(format!("{}: {} bytes, expected {expected} for {width}x{height}", path.display(), data.len()));
    }
    Ok(RunnerImage { width, height, rgba: data[16..].to_vec() })
}

/// Compile tests/c/runner.c into `dir`; returns the executable's path.
pub fn build_runner(dir: &Path) -> PathBuf {
    let exe = dir.join("runner");
    cc(&[repo_root().join("tests/c/runner.c")], &exe, &["-ldl"]);
    exe
}

/// Compile one scene into `dir/<name>.so` (no GL library linked: the runner's
/// implementation provides the gl* symbols); returns the shared object's path.
pub fn build_scene(src: &Path, dir: &Path) -> PathBuf {
    let so = dir.join(format!("{}.so", scene_name(src)));
    // Scenes that use the system GLU link it; its gl* calls then bind to the implementation
    // the runner loaded first (softgl or Mesa), as for any GLU program.
    let glu = std::fs::read_to_string(src).is_ok_and(|t| t.contains("<GL/glu.h>"));
    let mut flags = vec!["-shared", "-fPIC", "-lm"];
    if glu {
        flags.push("-lGLU");
    }
    cc(&[src.to_path_buf()], &so, &flags);
    so
}

/// A scene's name: its file name without `.c`.
pub fn scene_name(src: &Path) -> String {
    src.file_stem().expect("scene file name").to_string_lossy().into_owned()
}

/// The scene sources in tests/scenes, sorted by name: the benchmark scenes (`bench_*`) if
/// `bench`, otherwise all the others.
pub fn scene_sources(bench: bool) -> Vec<PathBuf> {
    let dir = repo_root().join("tests/scenes");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .filter(|p| scene_name(p).starts_with("bench_") == bench)
        .collect();
    v.sort();
    v
}

/// Run `runner IMPL SCENE OUT [--frames N]` with extra environment variables. Returns the
/// runner's stdout, or a message with its exit status and stderr.
pub fn run_scene(
    runner: &Path,
    implementation: &Path,
    scene: &Path,
    out: &Path,
    frames: Option<u32>,
    env: &[(&str, &str)],
) -> Result<String, String> {
    use std::io::Read;
    use std::process::Stdio;
    let mut cmd = Command::new(runner);
    cmd.arg(implementation).arg(scene).arg(out);
    if let Some(n) = frames {
        cmd.arg("--frames").arg(n.to_string());
    }
    cmd.envs(env.iter().copied()).stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut child = cmd.spawn().map_err(|e| format!("starting {}: {e}", runner.display()))?;
    // Drain the pipes on threads so a chatty child cannot block on a full pipe.
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            let _ = r.read_to_string(&mut s);
            s
        })
    };
    let stdout = drain(Box::new(child.stdout.take().unwrap()));
    let stderr = drain(Box::new(child.stderr.take().unwrap()));
    let start = std::time::Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Some(status),
            Ok(None) if start.elapsed() > RUNNER_TIMEOUT => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(std::time::Duration::from_millis(5)),
            Err(e) => return Err(format!("waiting for runner: {e}")),
        }
    };
    let (stdout, stderr) = (stdout.join().unwrap(), stderr.join().unwrap());
    match status {
        Some(s) if s.success() => Ok(stdout),
        Some(s) => Err(format!("runner failed ({s}): {}", stderr.trim())),
        None => Err(format!("runner killed after {RUNNER_TIMEOUT:?}: {}", stderr.trim())),
    }
}

/// True if (almost) every pixel has the RGB of the first one: fewer than 1% differ.
pub fn is_blank(img: &RunnerImage) -> bool {
    let first = &img.rgba[0..3];
    let differing = img.rgba.chunks_exact(4).filter(|p| &p[0..3] != first).count();
    differing * 100 < img.rgba.len() / 4
}

/// Write a PNG of the per-channel RGB difference of two same-sized bottom-up images,
/// amplified 32x (a difference of 1 shows as 32, 8 or more as 255), opaque.
pub fn write_diff_png(path: &Path, a: &RunnerImage, b: &RunnerImage) {
    assert_eq!(a.rgba.len(), b.rgba.len(), "image sizes differ");
    let diff: Vec<u8> = a
        .rgba
        .chunks_exact(4)
        .zip(b.rgba.chunks_exact(4))
        .flat_map(|(pa, pb)| {
            let d = |c: usize| (pa[c].abs_diff(pb[c]) as u32 * 32).min(255) as u8;
            [d(0), d(1), d(2), 255]
        })
        .collect();
    write_png_bottom_up(path, &diff, a.width, a.height);
}

/// Like `cc`, but reports failure instead of panicking (for optional builds such as the
/// comparison against Mesa).
pub fn try_cc(sources: &[PathBuf], output: &Path, extra: &[&str]) -> bool {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let mut cmd = Command::new(&cc);
    cmd.arg("-O1").arg("-Wall").arg("-I").arg(repo_root().join("include"));
    for s in sources {
        cmd.arg(s);
    }
    cmd.arg("-o").arg(output);
    cmd.args(extra);
    match cmd.output() {
        Ok(out) if out.status.success() => true,
        Ok(out) => {
            eprintln!(
                "compiling {:?} failed:\n{}{}",
                sources,
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
            false
        }
        Err(e) => {
            eprintln!("running {cc}: {e}");
            false
        }
    }
}

/// A directory of library names to put first in LD_LIBRARY_PATH: `libGL.so.1` links to `gl`
/// and, with `glut`, the GLUT sonames (`libglut.so.3`, Debian's `libglut.so.3.12`) to softgl's
/// headless libglut.so, which `cargo build --release` builds beside libsoftgl.so.
pub fn dropin_dir(dir: &Path, gl: &Path, glut: bool) -> PathBuf {
    std::fs::create_dir_all(dir).expect("dropin dir");
    let mut links = vec![("libGL.so.1", gl.to_path_buf())];
    if glut {
        let lib = softgl_lib_dir().join("libglut.so");
        assert!(
            lib.exists(),
            "{} not found: build the headless GLUT first (`cargo build --release`, as the README's test command does)",
            lib.display()
        );
        links.push(("libglut.so.3", lib.clone()));
        links.push(("libglut.so.3.12", lib));
    }
    for (name, target) in links {
        let link = dir.join(name);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&target, &link).expect("symlink");
    }
    dir.to_path_buf()
}
