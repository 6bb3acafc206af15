//! `softgl`: run legacy GL programs on softgl and compare them with Mesa.
//!
//! ```text
//! softgl run [OPTIONS] -- PROGRAM [ARGS]      run on softgl, frames as PNG
//! softgl compare [OPTIONS] -- PROGRAM [ARGS]  run on softgl and on Mesa's OSMesa, compare
//! softgl info                                 version, entry points, drop-in directory
//!
//! OPTIONS: --out DIR (default softgl-out), --frames N (GLUT loop iterations, default 100),
//!          --input SCRIPT (SOFTGL_GLUT_INPUT), --every-frame (one PNG per swap, default the
//!          last frame only), --softpipe (compare also with Mesa's softpipe)
//! ```
//!
//! Programs are dynamically linked GLUT/OSMesa/libGL programs (built against the system
//! headers and libraries, or against softgl's): they run with a drop-in directory (made in
//! the output directory) first in LD_LIBRARY_PATH, so libGL.so.1, libOSMesa.so.8 and
//! libglut.so.3 resolve to softgl and its headless GLUT (the libraries beside this binary,
//! or in `SOFTGL_LIBDIR`). For Mesa, libGL.so.1 and libOSMesa.so.8 resolve
//! to Mesa's libOSMesa with the same headless GLUT, so both runs see identical input.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

const USAGE: &str = "usage: softgl run|compare [--out DIR] [--frames N] [--input SCRIPT] [--every-frame] [--softpipe] -- PROGRAM [ARGS]\n       softgl info";

struct Options {
    out: PathBuf,
    frames: u32,
    input: Option<String>,
    every_frame: bool,
    softpipe: bool,
    program: Vec<String>,
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        out: PathBuf::from("softgl-out"),
        frames: 100,
        input: None,
        every_frame: false,
        softpipe: false,
        program: Vec::new(),
    };
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        let mut value = || {
            i += 1;
            args.get(i).cloned().ok_or_else(|| format!("{a} needs a value"))
        };
        match a {
            "--out" => o.out = PathBuf::from(value()?),
            "--frames" => o.frames = value()?.parse().map_err(|_| "--frames needs a number".to_string())?,
            "--input" => o.input = Some(value()?),
            "--every-frame" => o.every_frame = true,
            "--softpipe" => o.softpipe = true,
            "--" => {
                o.program = args[i + 1..].to_vec();
                break;
            }
            _ if a.starts_with("--") => return Err(format!("unknown option {a}")),
            _ => {
                o.program = args[i..].to_vec();
                break;
            }
        }
        i += 1;
    }
    if o.program.is_empty() {
        return Err("no program given".to_string());
    }
    Ok(o)
}

/// The directory holding libsoftgl.so and libglut.so: `SOFTGL_LIBDIR`, else this binary's
/// directory (target/<profile>/ after `cargo build`).
fn home() -> PathBuf {
    if let Some(d) = std::env::var_os("SOFTGL_LIBDIR") {
        return PathBuf::from(d);
    }
    std::env::current_exe().ok().and_then(|e| e.parent().map(Path::to_path_buf)).unwrap_or_else(|| PathBuf::from("."))
}

fn mesa_osmesa() -> Option<PathBuf> {
    [
        "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8",
        "/usr/lib/aarch64-linux-gnu/libOSMesa.so.8",
        "/usr/lib64/libOSMesa.so.8",
        "/usr/lib/libOSMesa.so.8",
    ]
    .iter()
    .map(PathBuf::from)
    .find(|p| p.exists())
}

/// Find the program: a path, or a name on PATH.
fn locate(prog: &str) -> Result<PathBuf, String> {
    let p = Path::new(prog);
    if prog.contains('/') {
        return if p.is_file() { Ok(p.to_path_buf()) } else { Err(format!("{prog}: no such file")) };
    }
    std::env::var_os("PATH")
        .and_then(|path| std::env::split_paths(&path).map(|d| d.join(prog)).find(|c| c.is_file()))
        .ok_or_else(|| format!("{prog}: not found on PATH"))
}

/// Whether an ELF file is dynamically linked (has a PT_INTERP or PT_DYNAMIC segment): a
/// statically linked program cannot be given other libraries.
fn check_dynamic(path: &Path) -> Result<(), String> {
    let data = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if data.len() < 64 || &data[..4] != b"\x7fELF" {
        return Err(format!("{}: not an ELF executable", path.display()));
    }
    if data[4] != 2 || data[5] != 1 {
        return Err(format!("{}: not a 64-bit little-endian ELF file", path.display()));
    }
    let u16_at = |o: usize| u16::from_le_bytes([data[o], data[o + 1]]) as usize;
    let u64_at = |o: usize| u64::from_le_bytes(data[o..o + 8].try_into().expect("8 bytes")) as usize;
    let (phoff, phentsize, phnum) = (u64_at(32), u16_at(54), u16_at(56));
    for k in 0..phnum {
        let o = phoff + k * phentsize;
        if o + 4 > data.len() {
            break;
        }
        let ty = u32::from_le_bytes(data[o..o + 4].try_into().expect("4 bytes"));
        if ty == 2 || ty == 3 {
            return Ok(());
        }
    }
    Err(format!("{}: statically linked; softgl can only run dynamically linked programs", path.display()))
}

struct RunResult {
    frames: Vec<PathBuf>,
    seconds: f64,
}

/// Run the program with `libdir` first in LD_LIBRARY_PATH, frames into `dir/prefix-*.png`.
fn run_with(
    o: &Options,
    exe: &Path,
    libdir: &Path,
    env: &[(&str, &str)],
    dir: &Path,
    prefix: &str,
) -> Result<RunResult, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for e in std::fs::read_dir(dir).map_err(|e| e.to_string())?.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with(&format!("{prefix}-")) && name.ends_with(".png") {
            let _ = std::fs::remove_file(e.path());
        }
    }
    let pattern =
        if o.every_frame { dir.join(format!("{prefix}-%04d.png")) } else { dir.join(format!("{prefix}-last.png")) };
    let ld = match std::env::var("LD_LIBRARY_PATH") {
        Ok(old) if !old.is_empty() => format!("{}:{old}", libdir.display()),
        _ => libdir.display().to_string(),
    };
    let mut cmd = Command::new(exe);
    cmd.args(&o.program[1..])
        .env("LD_LIBRARY_PATH", ld)
        .env("SOFTGL_GLUT_OUTPUT", &pattern)
        .env("SOFTGL_GLUT_FRAMES", o.frames.to_string());
    if let Some(i) = &o.input {
        cmd.env("SOFTGL_GLUT_INPUT", i);
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    let t = Instant::now();
    let status = cmd.status().map_err(|e| format!("{}: cannot start: {e}", exe.display()))?;
    let seconds = t.elapsed().as_secs_f64();
    if !status.success() {
        use std::os::unix::process::ExitStatusExt;
        return Err(match status.signal() {
            Some(sig) => format!("{} ({prefix}) crashed with signal {sig}", exe.display()),
            None => format!("{} ({prefix}) exited with status {}", exe.display(), status.code().unwrap_or(-1)),
        });
    }
    let mut frames: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| e.to_string())?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .is_some_and(|n| n.starts_with(&format!("{prefix}-")) && n.ends_with(".png"))
        })
        .collect();
    frames.sort();
    if frames.is_empty() {
        return Err(format!(
            "{} ({prefix}) finished without drawing a frame (no glutSwapBuffers, or not a GLUT program: OSMesa programs write their own images)",
            exe.display()
        ));
    }
    Ok(RunResult { frames, seconds })
}

fn prepare(o: &Options) -> Result<PathBuf, String> {
    let exe = locate(&o.program[0])?;
    check_dynamic(&exe)?;
    Ok(exe)
}

/// A directory `out/<name>-dropin` mapping the GL and OSMesa library names to `gl` and the
/// GLUT names to softgl's headless GLUT.
fn dropin(out: &Path, name: &str, gl: &Path) -> Result<PathBuf, String> {
    let glut = home().join("libglut.so");
    for lib in [gl, glut.as_path()] {
        if !lib.exists() {
            return Err(format!("{}: not found; run `cargo build --release` (or set SOFTGL_LIBDIR)", lib.display()));
        }
    }
    let d = out.join(format!("{name}-dropin"));
    std::fs::create_dir_all(&d).map_err(|e| format!("{}: {e}", d.display()))?;
    let gl = std::fs::canonicalize(gl).map_err(|e| e.to_string())?;
    let glut = std::fs::canonicalize(glut).map_err(|e| e.to_string())?;
    for (link, target) in [
        ("libGL.so.1", &gl),
        ("libGL.so", &gl),
        ("libOSMesa.so.8", &gl),
        ("libOSMesa.so", &gl),
        ("libglut.so.3", &glut),
        ("libglut.so.3.12", &glut),
    ] {
        let l = d.join(link);
        let _ = std::fs::remove_file(&l);
        std::os::unix::fs::symlink(target, &l).map_err(|e| e.to_string())?;
    }
    Ok(d)
}

fn softgl_dropin(out: &Path) -> Result<PathBuf, String> {
    dropin(out, "softgl", &home().join("libsoftgl.so"))
}

fn mesa_dropin(out: &Path) -> Result<PathBuf, String> {
    let mesa = mesa_osmesa().ok_or("Mesa's libOSMesa.so.8 not found (apt-get install libosmesa6-dev)")?;
    dropin(out, "mesa", &mesa)
}

fn cmd_run(o: &Options) -> Result<(), String> {
    let exe = prepare(o)?;
    let r = run_with(o, &exe, &softgl_dropin(&o.out)?, &[], &o.out, "softgl")?;
    println!("softgl: {} frame(s) in {:.2} s", r.frames.len(), r.seconds);
    for f in &r.frames {
        println!("{}", f.display());
    }
    Ok(())
}

fn load(p: &Path) -> Result<image::RgbaImage, String> {
    Ok(image::open(p).map_err(|e| format!("{}: {e}", p.display()))?.to_rgba8())
}

struct Diff {
    exact: f64,
    within1: f64,
    max: u8,
}

/// Compare RGB; write a difference image (|a - b| scaled by 8, saturated) and a side-by-side
/// image (a | b | difference).
fn compare_images(
    a: &image::RgbaImage,
    b: &image::RgbaImage,
    diff_png: &Path,
    side_png: &Path,
) -> Result<Diff, String> {
    if a.dimensions() != b.dimensions() {
        return Err(format!("image sizes differ: {:?} vs {:?}", a.dimensions(), b.dimensions()));
    }
    let (w, h) = a.dimensions();
    let mut diff = image::RgbaImage::new(w, h);
    let (mut exact, mut within1, mut max) = (0usize, 0usize, 0u8);
    for (x, y, pa) in a.enumerate_pixels() {
        let pb = b.get_pixel(x, y);
        let d = (0..3).map(|c| pa[c].abs_diff(pb[c])).max().unwrap_or(0);
        exact += (d == 0) as usize;
        within1 += (d <= 1) as usize;
        max = max.max(d);
        let v = d.saturating_mul(8);
        diff.put_pixel(x, y, image::Rgba([v, v, v, 255]));
    }
    let mut side = image::RgbaImage::new(w * 3, h);
    for (x, y, p) in a.enumerate_pixels() {
        side.put_pixel(x, y, *p);
        side.put_pixel(x + w, y, *b.get_pixel(x, y));
        side.put_pixel(x + 2 * w, y, *diff.get_pixel(x, y));
    }
    diff.save(diff_png).map_err(|e| e.to_string())?;
    side.save(side_png).map_err(|e| e.to_string())?;
    let n = (w * h).max(1) as f64;
    Ok(Diff { exact: 100.0 * exact as f64 / n, within1: 100.0 * within1 as f64 / n, max })
}

fn cmd_compare(o: &Options) -> Result<(), String> {
    let exe = prepare(o)?;
    let soft = run_with(o, &exe, &softgl_dropin(&o.out)?, &[], &o.out, "softgl")?;
    let mesa_dir = mesa_dropin(&o.out)?;
    let mut refs =
        vec![("llvmpipe", run_with(o, &exe, &mesa_dir, &[("GALLIUM_DRIVER", "llvmpipe")], &o.out, "llvmpipe")?)];
    if o.softpipe {
        refs.push(("softpipe", run_with(o, &exe, &mesa_dir, &[("GALLIUM_DRIVER", "softpipe")], &o.out, "softpipe")?));
    }
    let mut report = format!("# softgl compare: {}\n\nsoftgl ran in {:.2} s", o.program.join(" "), soft.seconds);
    for (name, r) in &refs {
        report += &format!(", Mesa {name} in {:.2} s", r.seconds);
    }
    report += ".\n\n| frame | against | % exact | % within +-1 | max diff | side by side (softgl, Mesa, difference x8) |\n|---|---|---:|---:|---:|---|\n";
    println!("softgl: {} frame(s) in {:.2} s", soft.frames.len(), soft.seconds);
    let mut worst = 0u8;
    for (name, r) in &refs {
        println!("Mesa {name}: {} frame(s) in {:.2} s", r.frames.len(), r.seconds);
        if r.frames.len() != soft.frames.len() {
            println!("warning: softgl wrote {} frame(s), Mesa {name} {}", soft.frames.len(), r.frames.len());
        }
        for (fs, fm) in soft.frames.iter().zip(&r.frames) {
            let stem = fs.file_stem().map(|s| s.to_string_lossy().replace("softgl-", "")).unwrap_or_default();
            let diff_png = o.out.join(format!("diff-{name}-{stem}.png"));
            let side_png = o.out.join(format!("side-{name}-{stem}.png"));
            let d = compare_images(&load(fs)?, &load(fm)?, &diff_png, &side_png)?;
            worst = worst.max(d.max);
            println!(
                "frame {stem} vs {name}: {:.3}% exact, {:.3}% within +-1, max diff {} ({})",
                d.exact,
                d.within1,
                d.max,
                side_png.display()
            );
            report += &format!(
                "| {stem} | {name} | {:.3} | {:.3} | {} | ![]({}) |\n",
                d.exact,
                d.within1,
                d.max,
                side_png.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
            );
        }
    }
    let report_path = o.out.join("report.md");
    std::fs::write(&report_path, report).map_err(|e| e.to_string())?;
    println!("report: {}", report_path.display());
    Ok(())
}

fn cmd_info() -> Result<(), String> {
    println!("softgl {}", env!("CARGO_PKG_VERSION"));
    let lib = home().join("libsoftgl.so");
    println!("library: {}", lib.display());
    println!("drop-in directory: {} (LD_LIBRARY_PATH for existing binaries)", home().join("dropin").display());
    let c = std::ffi::CString::new(lib.display().to_string()).map_err(|e| e.to_string())?;
    // SAFETY: dlopen with a NUL-terminated path.
    let h = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    if h.is_null() {
        return Err(format!("{}: cannot load (run `cargo build --release`)", lib.display()));
    }
    // The GL 1.0-1.5 entry points by version, as the generated header declares them.
    let header = include_str!("../../include/GL/gl.h");
    let mut version = String::new();
    let mut counts: Vec<(String, usize, usize)> = Vec::new();
    for line in header.lines() {
        if let Some(v) = line.strip_prefix("/* GL_VERSION_").and_then(|r| r.strip_suffix(" functions */")) {
            version = v.replace('_', ".");
            counts.push((version.clone(), 0, 0));
            continue;
        }
        if line.starts_with("/*") {
            // Any other section ends the version's functions.
            version.clear();
            continue;
        }
        let Some(rest) = line.strip_prefix("GLAPI ") else { continue };
        let Some(name) = rest.split("GLAPIENTRY ").nth(1).and_then(|r| r.split('(').next()) else { continue };
        if version.is_empty() {
            continue;
        }
        let n = std::ffi::CString::new(name.trim()).map_err(|e| e.to_string())?;
        // SAFETY: dlsym on a live handle with a NUL-terminated name.
        let found = !unsafe { libc::dlsym(h, n.as_ptr()) }.is_null();
        if let Some(last) = counts.last_mut() {
            last.1 += found as usize;
            last.2 += 1;
        }
    }
    for (v, found, total) in &counts {
        println!("GL {v}: {found}/{total} entry points");
    }
    let (f, t) = counts.iter().fold((0, 0), |(a, b), c| (a + c.1, b + c.2));
    println!("GL 1.0-1.5: {f}/{t}");
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("run") => parse(&args[1..]).and_then(|o| cmd_run(&o)),
        Some("compare") => parse(&args[1..]).and_then(|o| cmd_compare(&o)),
        Some("info") => cmd_info(),
        _ => Err(USAGE.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("softgl: {e}");
            ExitCode::FAILURE
        }
    }
}
