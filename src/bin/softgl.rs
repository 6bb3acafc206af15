//! `softgl`: run legacy GL programs on softgl and compare them with Mesa: `softgl --help`
//! (`HELP` below) lists the subcommands, options, exit status, input grammar and
//! environment.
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

const USAGE: &str = "usage: softgl run|compare [OPTIONS] -- PROGRAM [ARGS]\n       softgl info | --help | --version\n(softgl --help for the options)";

/// `softgl --help`.
const HELP: &str = concat!(
    "softgl ",
    env!("CARGO_PKG_VERSION"),
    r#": run legacy OpenGL programs on softgl and compare them with Mesa.

USAGE
  softgl run     [OPTIONS] -- PROGRAM [ARGS]   run on softgl, save frames as PNG
  softgl compare [OPTIONS] -- PROGRAM [ARGS]   run on softgl and on Mesa's OSMesa (or
                                              against stored images), compare the frames
  softgl info                                  version, entry points, drop-in directory
  softgl help | --help | -h                    this text;  softgl SUBCOMMAND --help
  softgl --version | -V                        the version

PROGRAM is a dynamically linked GLUT or libGL program (built against the system headers
and libraries, or against softgl's). It runs with a drop-in directory first in
LD_LIBRARY_PATH, so libGL.so.1, libOSMesa.so.8 and libglut.so.3 resolve to softgl and its
headless GLUT; for Mesa they resolve to Mesa's libOSMesa with the same headless GLUT, so
both runs see identical input. Frames are captured at glutSwapBuffers; an OSMesa program's
image is captured on softgl when it destroys its context (frame "osmesa1", "osmesa2", ...;
compare such programs against stored images with --reference).

OPTIONS (run and compare)
  --out DIR          output directory (default softgl-out); files of an earlier run there
                     (frames, differences, reports) are removed first
  --frames N         GLUT main-loop iterations before the program is ended (default 100)
  --input SCRIPT     scripted input (SOFTGL_GLUT_INPUT, grammar below)
  --every-frame      one PNG per swap (default: the last frame only)

OPTIONS (compare)
  --softpipe         compare with Mesa's softpipe too
  --within N         the tolerance of "% within" and of "pixels over" (default 1)
  --json FILE        write the figures as JSON (FILE "-": standard output)
  --tsv FILE         write the figures as tab-separated values (FILE "-": standard output)
  --max-diff N       fail if a frame's largest channel difference exceeds N
  --min-psnr DB      fail if a frame's PSNR is below DB
  --min-within PCT   fail if fewer than PCT % of a frame's pixels are within +-N
  --reference DIR    compare against DIR/<frame>.png (e.g. DIR/last.png) instead of Mesa
  --save-reference DIR
                     save Mesa llvmpipe's frames as DIR/<frame>.png for later --reference

Figures per frame and against each reference: % exact, % within +-N, max diff (largest
difference of a red, green or blue value, 0-255), RMSE (over the RGB values), PSNR in dB
(inf for equal images; null in JSON), pixels over N. side-<ref>-<frame>.png shows softgl | reference |
difference (differing pixels red over a faded copy of softgl's image, as ImageMagick's
compare draws it); report.md has the table.

EXIT STATUS
  0  success (compare: every frame meets every threshold given)
  1  compare: a threshold failed (the failures are printed)
  2  usage error, or the program could not be run or compared

INPUT SCRIPT
  FRAME:EVENT items separated by ';' or newlines, delivered at the start of that main-loop
  iteration to the first window. EVENT is one of
    key:C                  a character, a decimal code, or esc/space/enter/tab/backspace/delete
    special:NAME           F1..F12, LEFT, UP, RIGHT, DOWN, PAGE_UP, PAGE_DOWN, HOME, END, INSERT
    mouse:BUTTON:STATE:X:Y BUTTON left/middle/right or a number, STATE down/up
    click:BUTTON:X:Y       down then up
    motion:X:Y             drag;   passive:X:Y  move without a button
    wheel:DIR:X:Y          reshape:W:H          menu:BUTTON:VALUE (the item of that value)
  Prefix key, special and mouse events with shift+, ctrl+ or alt+ for glutGetModifiers.
  Example: --input '3:key:w; 10:click:left:20:30; 12:reshape:320:240'

ENVIRONMENT
  SOFTGL_LIBDIR          directory of libsoftgl.so and libglut.so (default: beside softgl)
  SOFTGL_THREADS         raster threads (default: one per CPU)
  SOFTGL_NO_SIMD=1       no AVX2 paths (the scalar code)
  SOFTGL_DEBUG=1         print GL errors and caught panics as they happen
  SOFTGL_DEFAULT_HINT    fastest|nicest: the initial value of every glHint target
  SOFTGL_GLUT_FRAMES, SOFTGL_GLUT_FRAME_MS, SOFTGL_GLUT_INPUT, SOFTGL_GLUT_OUTPUT
                         the headless GLUT's loop length, virtual frame time (default 16),
                         input script and frame file pattern (what run and compare set)
  SOFTGL_LIBX11          the libX11 GLX loads (default libX11.so.6)
  SOFTGL_OSMESA_OUTPUT   PNG path (%d: a count) each destroyed OSMesa context writes
  docs/USAGE.md has the full list.

EXAMPLES
  softgl run --every-frame -- ./gears
  softgl compare --json - --max-diff 2 -- ./lesson05
  softgl compare --save-reference ref -- ./prog && softgl compare --reference ref -- ./prog
"#
);

/// What `compare` measures against and how it decides.
struct Thresholds {
    max_diff: Option<u8>,
    min_psnr: Option<f64>,
    min_within: Option<f64>,
}

struct Options {
    out: PathBuf,
    frames: u32,
    input: Option<String>,
    every_frame: bool,
    softpipe: bool,
    within: u8,
    json: Option<String>,
    tsv: Option<String>,
    limits: Thresholds,
    reference: Option<PathBuf>,
    save_reference: Option<PathBuf>,
    program: Vec<String>,
}

impl Options {
    /// Whether standard output carries the JSON or TSV figures (`--json -`, `--tsv -`), so
    /// messages and the program's own output go to stderr.
    fn figures_on_stdout(&self) -> bool {
        self.json.as_deref() == Some("-") || self.tsv.as_deref() == Some("-")
    }
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        out: PathBuf::from("softgl-out"),
        frames: 100,
        input: None,
        every_frame: false,
        softpipe: false,
        within: 1,
        json: None,
        tsv: None,
        limits: Thresholds { max_diff: None, min_psnr: None, min_within: None },
        reference: None,
        save_reference: None,
        program: Vec::new(),
    };
    fn num<T: std::str::FromStr>(opt: &str, v: String) -> Result<T, String> {
        v.parse().map_err(|_| format!("{opt} needs a number, not {v:?}"))
    }
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        let mut value = || {
            i += 1;
            args.get(i).cloned().ok_or_else(|| format!("{a} needs a value"))
        };
        match a {
            "--out" => o.out = PathBuf::from(value()?),
            "--frames" => o.frames = num(a, value()?)?,
            "--input" => o.input = Some(value()?),
            "--every-frame" => o.every_frame = true,
            "--softpipe" => o.softpipe = true,
            "--within" => o.within = num(a, value()?)?,
            "--json" => o.json = Some(value()?),
            "--tsv" => o.tsv = Some(value()?),
            "--max-diff" => o.limits.max_diff = Some(num(a, value()?)?),
            "--min-psnr" => o.limits.min_psnr = Some(num(a, value()?)?),
            "--min-within" => o.limits.min_within = Some(num(a, value()?)?),
            "--reference" => o.reference = Some(PathBuf::from(value()?)),
            "--save-reference" => o.save_reference = Some(PathBuf::from(value()?)),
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
        .env("SOFTGL_GLUT_FRAMES", o.frames.to_string())
        // OSMesa programs: softgl writes each context's image when it is destroyed.
        .env("SOFTGL_OSMESA_OUTPUT", dir.join(format!("{prefix}-osmesa%d.png")));
    if let Some(i) = &o.input {
        cmd.env("SOFTGL_GLUT_INPUT", i);
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    if o.figures_on_stdout() {
        // Standard output carries the figures: the program's own output goes to stderr.
        cmd.stdout(std::io::stderr());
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
            "{} ({prefix}) finished without drawing a frame (no glutSwapBuffers and no OSMesa context destroyed; Mesa's OSMesa does not capture OSMesa programs: compare them with --reference)",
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

/// The figures of one comparison (RGB; alpha is not compared).
#[derive(Clone, Copy, Default)]
struct Diff {
    pixels: u64,
    exact: u64,
    /// Pixels whose every channel is within +-`within`.
    within: u64,
    max: u8,
    /// Sum of squared channel differences.
    sq: f64,
}

impl Diff {
    fn add(&mut self, d: &Diff) {
        self.pixels += d.pixels;
        self.exact += d.exact;
        self.within += d.within;
        self.max = self.max.max(d.max);
        self.sq += d.sq;
    }

    fn pct(&self, n: u64) -> f64 {
        100.0 * n as f64 / self.pixels.max(1) as f64
    }

    fn rmse(&self) -> f64 {
        (self.sq / (3 * self.pixels.max(1)) as f64).sqrt()
    }

    /// PSNR in dB for 8-bit values; infinite for equal images.
    fn psnr(&self) -> f64 {
        let r = self.rmse();
        if r == 0.0 {
            f64::INFINITY
        } else {
            20.0 * (255.0 / r).log10()
        }
    }

    fn over(&self) -> u64 {
        self.pixels - self.within
    }

    /// The thresholds this comparison fails, as sentences.
    fn failures(&self, t: &Thresholds, within: u8) -> Vec<String> {
        let mut f = Vec::new();
        if let Some(m) = t.max_diff.filter(|&m| self.max > m) {
            f.push(format!("max diff {} > {m}", self.max));
        }
        if let Some(m) = t.min_psnr.filter(|&m| self.psnr() < m) {
            f.push(format!("PSNR {:.2} dB < {m}", self.psnr()));
        }
        if let Some(m) = t.min_within.filter(|&m| self.pct(self.within) < m) {
            f.push(format!("{:.3}% within +-{within} < {m}%", self.pct(self.within)));
        }
        f
    }

    fn json(&self) -> String {
        let psnr = self.psnr();
        format!(
            "\"pixels\": {}, \"exact_pct\": {:.4}, \"within_pct\": {:.4}, \"max_diff\": {}, \"rmse\": {:.4}, \"psnr\": {}, \"over\": {}",
            self.pixels,
            self.pct(self.exact),
            self.pct(self.within),
            self.max,
            self.rmse(),
            if psnr.is_finite() { format!("{psnr:.3}") } else { "null".into() },
            self.over()
        )
    }
}

/// Compare RGB of `a` (softgl) with `b` (the reference); write the ImageMagick-style
/// difference image (pixels over +-`within` red, the others a faded copy of `a`) and the
/// side-by-side image (a | b | difference).
fn compare_images(
    a: &image::RgbaImage,
    b: &image::RgbaImage,
    within: u8,
    diff_png: &Path,
    side_png: &Path,
) -> Result<Diff, String> {
    if a.dimensions() != b.dimensions() {
        return Err(format!("image sizes differ: {:?} vs {:?}", a.dimensions(), b.dimensions()));
    }
    let (w, h) = a.dimensions();
    let mut diff = image::RgbaImage::new(w, h);
    let mut r = Diff { pixels: w as u64 * h as u64, ..Diff::default() };
    for (x, y, pa) in a.enumerate_pixels() {
        let pb = b.get_pixel(x, y);
        let ds = [0, 1, 2].map(|c| pa[c].abs_diff(pb[c]));
        let d = ds.into_iter().max().unwrap_or(0);
        r.exact += (d == 0) as u64;
        r.within += (d <= within) as u64;
        r.max = r.max.max(d);
        r.sq += ds.iter().map(|&v| (v as f64) * (v as f64)).sum::<f64>();
        // As ImageMagick's compare: the highlight colour over a faded (80% white) image.
        let px = if d > within {
            [255, 0, 0, 255]
        } else {
            let fade = |v: u8| 204 + v / 5;
            [fade(pa[0]), fade(pa[1]), fade(pa[2]), 255]
        };
        diff.put_pixel(x, y, image::Rgba(px));
    }
    let mut side = image::RgbaImage::new(w * 3, h);
    for (x, y, p) in a.enumerate_pixels() {
        side.put_pixel(x, y, *p);
        side.put_pixel(x + w, y, *b.get_pixel(x, y));
        side.put_pixel(x + 2 * w, y, *diff.get_pixel(x, y));
    }
    diff.save(diff_png).map_err(|e| e.to_string())?;
    side.save(side_png).map_err(|e| e.to_string())?;
    Ok(r)
}

/// Remove what an earlier run wrote into `out` (frames, differences, reports), so the
/// directory shows this run only; other files are left alone.
fn clean_out(out: &Path) -> Result<(), String> {
    let Ok(entries) = std::fs::read_dir(out) else { return Ok(()) };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let ours = ["softgl-", "llvmpipe-", "softpipe-", "reference-", "diff-", "side-"]
            .iter()
            .any(|p| name.starts_with(p) && name.ends_with(".png"))
            || matches!(name.as_str(), "report.md" | "report.json" | "report.tsv");
        if ours {
            std::fs::remove_file(e.path()).map_err(|e| format!("{}: {e}", out.display()))?;
        }
    }
    Ok(())
}

/// A frame's name: `last` or its number, from `prefix-NAME.png`.
fn frame_stem(p: &Path) -> String {
    let s = p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    s.split_once('-').map(|(_, r)| r.to_string()).unwrap_or(s)
}

/// JSON string literal.
fn jstr(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o += "\\\"",
            '\\' => o += "\\\\",
            c if (c as u32) < 0x20 => o += &format!("\\u{:04x}", c as u32),
            c => o.push(c),
        }
    }
    o + "\""
}

fn write_output(dest: &str, text: &str, default: &Path) -> Result<(), String> {
    if dest == "-" {
        print!("{text}");
        Ok(())
    } else {
        let p = if dest.is_empty() { default.to_path_buf() } else { PathBuf::from(dest) };
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))
    }
}

/// Compare; Ok(true) when every frame meets every threshold.
fn cmd_compare(o: &Options) -> Result<bool, String> {
    clean_out(&o.out)?;
    let exe = prepare(o)?;
    let soft = run_with(o, &exe, &softgl_dropin(&o.out)?, &[], &o.out, "softgl")?;
    // The references: stored images, or Mesa run now.
    let mut refs: Vec<(&str, Option<f64>, Vec<PathBuf>)> = Vec::new();
    if let Some(dir) = &o.reference {
        let frames = soft
            .frames
            .iter()
            .map(|f| {
                let p = dir.join(format!("{}.png", frame_stem(f)));
                if p.is_file() {
                    Ok(p)
                } else {
                    Err(format!("{}: no reference image for frame {}", p.display(), frame_stem(f)))
                }
            })
            .collect::<Result<Vec<_>, String>>()?;
        refs.push(("reference", None, frames));
    } else {
        let mesa_dir = mesa_dropin(&o.out)?;
        let r = run_with(o, &exe, &mesa_dir, &[("GALLIUM_DRIVER", "llvmpipe")], &o.out, "llvmpipe")?;
        refs.push(("llvmpipe", Some(r.seconds), r.frames));
        if o.softpipe {
            let r = run_with(o, &exe, &mesa_dir, &[("GALLIUM_DRIVER", "softpipe")], &o.out, "softpipe")?;
            refs.push(("softpipe", Some(r.seconds), r.frames));
        }
    }
    if let Some(dir) = &o.save_reference {
        let (_, _, frames) = refs
            .iter()
            .find(|r| r.0 == "llvmpipe")
            .ok_or("--save-reference needs a Mesa run (not with --reference)")?;
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for f in frames {
            let to = dir.join(format!("{}.png", frame_stem(f)));
            std::fs::copy(f, &to).map_err(|e| format!("{}: {e}", to.display()))?;
        }
        println!("saved {} reference frame(s) in {}", frames.len(), dir.display());
    }
    let n = o.within;
    let mut report = format!("# softgl compare: {}\n\nsoftgl ran in {:.2} s", o.program.join(" "), soft.seconds);
    for (name, secs, _) in &refs {
        if let Some(t) = secs {
            report += &format!(", Mesa {name} in {t:.2} s");
        }
    }
    report += &format!(
        ".\n\n| frame | against | % exact | % within +-{n} | max diff | RMSE | PSNR (dB) | pixels over {n} | side by side (softgl, reference, difference) |\n|---|---|---:|---:|---:|---:|---:|---:|---|\n"
    );
    let mut tsv = "frame\tagainst\tpixels\texact_pct\twithin_pct\tmax_diff\trmse\tpsnr\tover\n".to_string();
    let mut jframes = Vec::new();
    let mut total = Diff::default();
    let mut failures = Vec::new();
    let quiet = o.figures_on_stdout();
    let say = |s: String| {
        if quiet {
            eprintln!("{s}");
        } else {
            println!("{s}");
        }
    };
    say(format!("softgl: {} frame(s) in {:.2} s", soft.frames.len(), soft.seconds));
    for (name, secs, frames) in &refs {
        match secs {
            Some(t) => say(format!("Mesa {name}: {} frame(s) in {t:.2} s", frames.len())),
            None => say(format!(
                "{name}: {} frame(s) from {}",
                frames.len(),
                o.reference.as_ref().expect("reference").display()
            )),
        }
        if frames.len() != soft.frames.len() {
            say(format!("warning: softgl wrote {} frame(s), {name} {}", soft.frames.len(), frames.len()));
        }
        for (fs, fm) in soft.frames.iter().zip(frames) {
            let stem = frame_stem(fs);
            let diff_png = o.out.join(format!("diff-{name}-{stem}.png"));
            let side_png = o.out.join(format!("side-{name}-{stem}.png"));
            let d = compare_images(&load(fs)?, &load(fm)?, n, &diff_png, &side_png)?;
            total.add(&d);
            say(format!(
                "frame {stem} vs {name}: {:.3}% exact, {:.3}% within +-{n}, max diff {}, RMSE {:.3}, PSNR {:.2} dB, {} pixel(s) over {n} ({})",
                d.pct(d.exact),
                d.pct(d.within),
                d.max,
                d.rmse(),
                d.psnr(),
                d.over(),
                side_png.display()
            ));
            report += &format!(
                "| {stem} | {name} | {:.3} | {:.3} | {} | {:.3} | {:.2} | {} | ![]({}) |\n",
                d.pct(d.exact),
                d.pct(d.within),
                d.max,
                d.rmse(),
                d.psnr(),
                d.over(),
                side_png.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
            );
            tsv += &format!(
                "{stem}\t{name}\t{}\t{:.4}\t{:.4}\t{}\t{:.4}\t{:.3}\t{}\n",
                d.pixels,
                d.pct(d.exact),
                d.pct(d.within),
                d.max,
                d.rmse(),
                d.psnr(),
                d.over()
            );
            let fails = d.failures(&o.limits, n);
            jframes.push(format!(
                "    {{\"frame\": {}, \"against\": {}, {}, \"pass\": {}}}",
                jstr(&stem),
                jstr(name),
                d.json(),
                fails.is_empty()
            ));
            failures.extend(fails.into_iter().map(|f| format!("frame {stem} vs {name}: {f}")));
        }
    }
    let report_path = o.out.join("report.md");
    std::fs::write(&report_path, report).map_err(|e| e.to_string())?;
    say(format!("report: {}", report_path.display()));
    let opt = |v: Option<String>| v.unwrap_or_else(|| "null".into());
    let json = format!(
        "{{\n  \"program\": [{}],\n  \"softgl_seconds\": {:.3},\n  \"within\": {n},\n  \"thresholds\": {{\"max_diff\": {}, \"min_psnr\": {}, \"min_within\": {}}},\n  \"frames\": [\n{}\n  ],\n  \"overall\": {{{}}},\n  \"failures\": [{}],\n  \"pass\": {}\n}}\n",
        o.program.iter().map(|a| jstr(a)).collect::<Vec<_>>().join(", "),
        soft.seconds,
        opt(o.limits.max_diff.map(|v| v.to_string())),
        opt(o.limits.min_psnr.map(|v| v.to_string())),
        opt(o.limits.min_within.map(|v| v.to_string())),
        jframes.join(",\n"),
        total.json(),
        failures.iter().map(|f| jstr(f)).collect::<Vec<_>>().join(", "),
        failures.is_empty()
    );
    if let Some(dest) = &o.json {
        write_output(dest, &json, &o.out.join("report.json"))?;
    }
    if let Some(dest) = &o.tsv {
        write_output(dest, &tsv, &o.out.join("report.tsv"))?;
    }
    for f in &failures {
        eprintln!("softgl: threshold failed: {f}");
    }
    Ok(failures.is_empty())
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
    // A closed pipe (`softgl compare ... | head`) ends the process quietly, as for C tools,
    // instead of making println! panic.
    // SAFETY: resetting a signal disposition to the default before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let args: Vec<String> = std::env::args().skip(1).collect();
    let help = |a: &[String]| a.iter().take_while(|x| *x != "--").any(|x| x == "--help" || x == "-h");
    let result = match args.first().map(String::as_str) {
        None => Err(USAGE.to_string()),
        Some("help" | "--help" | "-h") => {
            print!("{HELP}");
            Ok(true)
        }
        Some("--version" | "-V" | "version") => {
            println!("softgl {}", env!("CARGO_PKG_VERSION"));
            Ok(true)
        }
        Some("run" | "compare" | "info") if help(&args[1..]) => {
            print!("{HELP}");
            Ok(true)
        }
        Some("run") => parse(&args[1..]).and_then(|o| {
            clean_out(&o.out)?;
            cmd_run(&o).map(|()| true)
        }),
        Some("compare") => parse(&args[1..]).and_then(|o| cmd_compare(&o)),
        Some("info") => cmd_info().map(|()| true),
        Some(other) => Err(format!("unknown subcommand {other:?}\n{USAGE}")),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("softgl: {e}");
            ExitCode::from(2)
        }
    }
}
