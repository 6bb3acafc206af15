//! The import graph keeps to the layer order (issue 20): tools/check_layers.py must find no
//! layer violation beyond those in tools/layers_allowlist.txt, and must fail when one of them
//! is taken out of the allowlist (so the check itself can fail).

mod common;

use std::process::Command;

fn check_layers(allowlist: &std::path::Path) -> (bool, String) {
    let out = Command::new("python3")
        .arg(common::repo_root().join("tools/check_layers.py"))
        .arg("--allowlist")
        .arg(allowlist)
        .output()
        .expect("running python3 tools/check_layers.py");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    (out.status.success(), text)
}

#[test]
fn no_new_layer_violations() {
    let (ok, out) = check_layers(&common::repo_root().join("tools/layers_allowlist.txt"));
    print!("{out}");
    assert!(ok, "new layer violations (see NEW lines above); fix the import or, if it must stay, add it to tools/layers_allowlist.txt");
}

#[test]
fn a_violation_missing_from_the_allowlist_fails() {
    let list = std::fs::read_to_string(common::repo_root().join("tools/layers_allowlist.txt")).expect("allowlist");
    let Some(first) = list.lines().find(|l| l.starts_with("up ")) else {
        // No upward import left to take out: nothing to check.
        return;
    };
    let dir = common::out_dir("layers");
    let trimmed = dir.join("allowlist.txt");
    std::fs::write(&trimmed, list.lines().filter(|l| *l != first).collect::<Vec<_>>().join("\n"))
        .expect("write allowlist");
    let (ok, out) = check_layers(&trimmed);
    assert!(!ok, "check_layers.py passed without allowing {first}:\n{out}");
    assert!(out.contains(&format!("NEW {first}")), "check_layers.py did not name {first}:\n{out}");
}

/// Every C entry point that takes a pointer is an `unsafe fn` (tools/check_unsafe_ptrs.py),
/// so safe Rust cannot hand softgl a dangling pointer (issue 23: `glVertexPointer` was safe,
/// and a safe caller's `glDrawArrays` then read through whatever it had been given).
#[test]
fn pointer_taking_entry_points_are_unsafe() {
    let out = Command::new("python3")
        .arg(common::repo_root().join("tools/check_unsafe_ptrs.py"))
        .output()
        .expect("running python3 tools/check_unsafe_ptrs.py");
    let text = String::from_utf8_lossy(&out.stdout);
    print!("{text}");
    assert!(out.status.success() && text.contains("0 entry point(s) to fix"), "{text}");
}
