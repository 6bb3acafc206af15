//! Hard-case C programs (tests/hardcases/*.c, see /work/shared/hardcases.md): each is built
//! against include/ and libsoftgl, run, and its JSON lines printed. A program exits 0 when
//! every [MUST] criterion held. If Mesa's OSMesa is installed, the same program is also built
//! against it and its lines are printed as "mesa:" for comparison; Mesa never fails the test.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn run(exe: &Path, label: &str) -> Result<(), String> {
    let out = Command::new(exe)
        .env("GALLIUM_DRIVER", "llvmpipe")
        .output()
        .map_err(|e| format!("running {}: {e}", exe.display()))?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    for line in stdout.lines() {
        println!("{label}{line}");
    }
    if out.status.success() {
        return Ok(());
    }
    let failing: Vec<&str> = stdout.lines().filter(|l| l.contains("\"pass\":false")).collect();
    Err(format!(
        "{} exited with {:?}; failing lines: {:?}; stderr: {}",
        exe.display(),
        out.status.code(),
        failing,
        String::from_utf8_lossy(&out.stderr).trim()
    ))
}

#[test]
fn hardcases() {
    let src_dir = common::repo_root().join("tests").join("hardcases");
    let mut sources: Vec<PathBuf> = std::fs::read_dir(&src_dir)
        .expect("tests/hardcases")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    sources.sort();
    assert!(!sources.is_empty(), "no hard-case programs found");
    let out = common::out_dir("hardcases");
    let mesa = common::mesa_osmesa();
    let mut failures = Vec::new();
    for src in &sources {
        let stem = src.file_stem().unwrap().to_string_lossy().to_string();
        let exe = out.join(&stem);
        common::cc_softgl(std::slice::from_ref(src), &exe, &["-lm"]);
        if let Err(e) = run(&exe, "") {
            failures.push(format!("{stem}: {e}"));
        }
        if let Some(lib) = &mesa {
            let mexe = out.join(format!("{stem}-mesa"));
            let dir = lib.parent().expect("lib dir");
            let l = format!("-L{}", dir.display());
            if common::try_cc(std::slice::from_ref(src), &mexe, &[&l, "-l:libOSMesa.so.8", "-lm"]) {
                if let Err(e) = run(&mexe, "mesa:") {
                    println!("mesa: (not a failure) {e}");
                }
            } else {
                println!("mesa: {stem}: could not build against Mesa");
            }
        }
    }
    assert!(failures.is_empty(), "{} hard-case program(s) failed:\n{}", failures.len(), failures.join("\n"));
}
