//! Build and run the C programs in examples/c against softgl and save their images as PNG.
//!
//! `cargo run --release --example render`
//!
//! Each examples/c/*.c is compiled with
//! `cc -O2 -I<repo>/include prog.c -L<dir> -lsoftgl -Wl,-rpath,<dir> -lm`, where <dir> holds
//! the libsoftgl.so built with this example (the newer of target/<profile>/libsoftgl.so and
//! target/<profile>/deps/libsoftgl.so). It is run as `prog out.ppm`, and the PPM (P6) is
//! converted to target/examples/<name>.png. Set CC to use another compiler.
//!
//! Then each GLUT program in examples/glut is built against the system freeglut and libGL
//! and run, unchanged, through `softgl compare` (after `cargo build --release`): its frames
//! on softgl and on Mesa's llvmpipe, a side-by-side image and a report in
//! target/examples/<name>/. The Red Book imaging examples (colortable, colormatrix,
//! convolution, histogram, minmax: GL_ARB_imaging, which Mesa 22 lacks) run through
//! `softgl run`, on softgl only.

use std::path::{Path, PathBuf};
use std::process::{exit, Command};

/// The newest libsoftgl.so next to this example's binary (target/<profile>/examples/render).
fn find_softgl() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this binary: {e}"))?;
    let profile_dir = exe.parent().and_then(Path::parent).ok_or("unexpected binary location")?;
    let candidates = [profile_dir.join("libsoftgl.so"), profile_dir.join("deps/libsoftgl.so")];
    candidates
        .iter()
        .filter_map(|p| Some((std::fs::metadata(p).ok()?.modified().ok()?, p.clone())))
        .max()
        .map(|(_, p)| p)
        .ok_or_else(|| {
            format!(
                "libsoftgl.so not found in {} or its deps/ (build it with `cargo build --release`)",
                profile_dir.display()
            )
        })
}

/// Parse a binary PPM (P6, maxval 255) into an RGB image.
fn read_ppm(path: &Path) -> Result<image::RgbImage, String> {
    let data = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut pos = 0;
    let mut fields = Vec::new();
    while fields.len() < 4 {
        // Skip whitespace and comments.
        while pos < data.len() && (data[pos].is_ascii_whitespace() || data[pos] == b'#') {
            if data[pos] == b'#' {
                while pos < data.len() && data[pos] != b'\n' {
                    pos += 1;
                }
            } else {
                pos += 1;
            }
        }
        let start = pos;
        while pos < data.len() && !data[pos].is_ascii_whitespace() {
            pos += 1;
        }
        if start == pos {
            return Err(format!("{}: truncated PPM header", path.display()));
        }
        fields.push(String::from_utf8_lossy(&data[start..pos]).into_owned());
    }
    pos += 1; // the single whitespace byte after maxval
    let bad = || format!("{}: not a binary PPM with maxval 255", path.display());
    if fields[0] != "P6" || fields[3] != "255" {
        return Err(bad());
    }
    let w: u32 = fields[1].parse().map_err(|_| bad())?;
    let h: u32 = fields[2].parse().map_err(|_| bad())?;
    let n = w as usize * h as usize * 3;
    let pixels = data
        .get(pos..pos + n)
        .ok_or_else(|| format!("{}: expected {n} bytes of pixels for {w}x{h}", path.display()))?;
    image::RgbImage::from_raw(w, h, pixels.to_vec()).ok_or_else(bad)
}

/// Compile, run and convert one program; returns the PNG path.
fn render(src: &Path, lib_dir: &Path, include: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let name = src.file_stem().unwrap().to_string_lossy().into_owned();
    let build_dir = out_dir.join("build");
    let bin = build_dir.join(&name);
    let ppm = build_dir.join(format!("{name}.ppm"));
    let png = out_dir.join(format!("{name}.png"));
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());

    let mut cmd = Command::new(&cc);
    cmd.arg("-O2")
        .arg(format!("-I{}", include.display()))
        .arg(src)
        .arg("-o")
        .arg(&bin)
        .arg(format!("-L{}", lib_dir.display()))
        .arg("-lsoftgl")
        .arg(format!("-Wl,-rpath,{}", lib_dir.display()))
        .arg("-lm");
    let out = cmd.output().map_err(|e| format!("cannot run `{cc}`: {e} (install gcc: bash scripts/setup.sh)"))?;
    if !out.status.success() {
        return Err(format!(
            "compiling {} failed ({}):\n{}",
            src.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }

    let _ = std::fs::remove_file(&ppm);
    let out = Command::new(&bin).arg(&ppm).output().map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} {} failed ({}):\n{}{}",
            bin.display(),
            ppm.display(),
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ));
    }

    let img = read_ppm(&ppm)?;
    img.save(&png).map_err(|e| format!("cannot write {}: {e}", png.display()))?;
    Ok(png)
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib = find_softgl().unwrap_or_else(|e| {
        eprintln!("error: {e}");
        exit(1);
    });
    let lib_dir = lib.parent().unwrap().to_path_buf();
    let out_dir = root.join("target").join("examples");
    if let Err(e) = std::fs::create_dir_all(out_dir.join("build")) {
        eprintln!("error: cannot create {}: {e}", out_dir.display());
        exit(1);
    }

    let mut sources: Vec<PathBuf> = std::fs::read_dir(root.join("examples/c"))
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    sources.retain(|p| p.extension().is_some_and(|e| e == "c"));
    sources.sort();
    if sources.is_empty() {
        eprintln!("error: no C programs in {}", root.join("examples/c").display());
        exit(1);
    }

    println!("softgl: {}", lib.display());
    let mut failed = Vec::new();
    for src in &sources {
        match render(src, &lib_dir, &root.join("include"), &out_dir) {
            Ok(png) => println!("{}", png.display()),
            Err(e) => {
                eprintln!("error: {e}");
                failed.push(src.file_name().unwrap().to_string_lossy().into_owned());
            }
        }
    }
    let glut = glut_programs(&root, &lib_dir, &out_dir);
    failed.extend(glut.iter().cloned());
    if !failed.is_empty() {
        eprintln!("error: {} programs failed: {}", failed.len(), failed.join(", "));
        exit(1);
    }
}

/// Build each examples/glut/*.c against the system freeglut and libGL and run it through
/// `softgl compare` (target/<profile>/softgl, built by `cargo build --release`): its frames
/// on softgl and on Mesa, a side-by-side image and a report. Returns the programs that failed.
fn glut_programs(root: &Path, lib_dir: &Path, out_dir: &Path) -> Vec<String> {
    let mut sources: Vec<PathBuf> = std::fs::read_dir(root.join("examples/glut"))
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    sources.retain(|p| p.extension().is_some_and(|e| e == "c"));
    sources.sort();
    let profile = lib_dir.ancestors().find(|d| d.join("softgl").is_file()).map(Path::to_path_buf);
    let Some(profile) = profile else {
        eprintln!("note: GLUT examples skipped: target/release/softgl not built (run `cargo build --release` first)");
        return Vec::new();
    };
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let mut failed = Vec::new();
    for src in &sources {
        let name = src.file_stem().unwrap().to_string_lossy().into_owned();
        let exe = out_dir.join("build").join(&name);
        let built = Command::new(&cc)
            .arg("-O2")
            .arg(src)
            .arg("-o")
            .arg(&exe)
            .args(["-lglut", "-lGL", "-lm"])
            .status()
            .is_ok_and(|s| s.success());
        if !built {
            eprintln!(
                "error: {name}: cannot build against the system libglut/libGL (apt-get install libglut-dev libgl-dev)"
            );
            failed.push(name);
            continue;
        }
        let out = out_dir.join(&name);
        // The Red Book imaging examples need GL_ARB_imaging, which Mesa 22 does not offer
        // (they exit there): they run on softgl alone.
        let imaging = std::fs::read_to_string(src).is_ok_and(|t| t.contains("require_imaging()"));
        let status = Command::new(profile.join("softgl"))
            .args([if imaging { "run" } else { "compare" }, "--out"])
            .arg(&out)
            .arg("--")
            .arg(&exe)
            .env("SOFTGL_LIBDIR", &profile)
            .status();
        if !status.is_ok_and(|s| s.success()) {
            eprintln!("error: {name}: softgl compare failed");
            failed.push(name);
        }
    }
    failed
}
