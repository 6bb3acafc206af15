//! The differential state test (issue 20): tests/state/state_diff.c changes every GL 1.5
//! state setter between two draws in one context, in a display list and across
//! glPushAttrib/glPopAttrib, and compares each image byte for byte with a fresh context that
//! had the final state from the start (see the program's header). This test checks that the
//! setter list is what tools/gen_state_setters.py makes of ../shared/gl-1x-functions.tsv,
//! runs the program against softgl (every case must pass and every setter of the list must
//! have a case), and runs it against Mesa's OSMesa for comparison (printed, never a failure).

mod common;

use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const TIMEOUT: Duration = Duration::from_secs(300);

/// Run `exe`; returns (exited 0, stdout, stderr).
fn run(exe: &Path, env: &[(&str, &str)]) -> (bool, String, String) {
    let mut child = Command::new(exe)
        .envs(env.iter().copied())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("starting {}: {e}", exe.display()));
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut s = Vec::new();
            let _ = r.read_to_end(&mut s);
            String::from_utf8_lossy(&s).into_owned()
        })
    };
    let stdout = drain(Box::new(child.stdout.take().expect("stdout")));
    let stderr = drain(Box::new(child.stderr.take().expect("stderr")));
    let start = Instant::now();
    let ok = loop {
        match child.try_wait().expect("waiting for the program") {
            Some(s) => break s.success(),
            None if start.elapsed() > TIMEOUT => {
                let _ = child.kill();
                let _ = child.wait();
                break false;
            }
            None => std::thread::sleep(Duration::from_millis(5)),
        }
    };
    (ok, stdout.join().unwrap_or_default(), stderr.join().unwrap_or_default())
}

/// One "CASE\t<setters>\t<what>\t<ok|FAIL>\t<modes>" line of the program.
struct CaseLine {
    setters: Vec<String>,
    ok: bool,
    modes: String,
}

fn parse_cases(out: &str) -> Vec<CaseLine> {
    out.lines()
        .filter_map(|l| l.strip_prefix("CASE\t"))
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            assert_eq!(f.len(), 4, "malformed CASE line: {l}");
            CaseLine {
                setters: f[0].split_whitespace().map(str::to_string).collect(),
                ok: f[2] == "ok",
                modes: f[3].to_string(),
            }
        })
        .collect()
}

/// The setter and attribute entry points of tests/state/setters.tsv.
fn listed_setters() -> Vec<String> {
    let path = common::repo_root().join("tests/state/setters.tsv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("name\t"))
        .filter_map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            matches!(f.get(2), Some(&"setter") | Some(&"attribute")).then(|| f[0].to_string())
        })
        .collect()
}

#[test]
fn setter_list_is_generated() {
    // The generator's input is the project's shared GL 1.x table beside the repository (as
    // tests/headers.rs needs the registry there); a clone without it cannot regenerate.
    let table = common::repo_root().join("../shared/gl-1x-functions.tsv");
    if !table.exists() {
        eprintln!("SKIP: {} not found; cannot regenerate tests/state/setters.tsv", table.display());
        return;
    }
    let dir = common::out_dir("state-gen");
    let status = Command::new("python3")
        .arg(common::repo_root().join("tools/gen_state_setters.py"))
        .arg("--out")
        .arg(&dir)
        .status()
        .expect("running python3 tools/gen_state_setters.py");
    assert!(status.success(), "tools/gen_state_setters.py failed");
    for f in ["setters.tsv", "attr_cases.h"] {
        let want = std::fs::read(dir.join(f)).expect("generated file");
        let have = std::fs::read(common::repo_root().join("tests/state").join(f)).expect("committed file");
        assert!(want == have, "tests/state/{f} is not what tools/gen_state_setters.py generates: rerun it");
    }
}

#[test]
fn state_changes_match_fresh_contexts() {
    let dir = common::out_dir("state");
    let src = common::repo_root().join("tests/state/state_diff.c");
    let exe = dir.join("state_diff");
    common::cc_softgl(std::slice::from_ref(&src), &exe, &[]);
    let (ok, out, err) = run(&exe, &[]);
    for l in out.lines().filter(|l| l.starts_with("FAIL ")) {
        println!("{l}");
    }
    let cases = parse_cases(&out);

    // Per setter: cases, cases failed, and the modes its cases ran in.
    let mut per: BTreeMap<String, (usize, usize, BTreeMap<String, ()>)> = BTreeMap::new();
    for c in &cases {
        for s in &c.setters {
            let e = per.entry(s.clone()).or_default();
            e.0 += 1;
            e.1 += !c.ok as usize;
            for m in c.modes.split_whitespace() {
                e.2.insert(m.to_string(), ());
            }
        }
    }
    println!("{:<28} {:>5} {:>6} {:>6}  modes", "setter", "cases", "values", "failed");
    for (s, (n, failed, modes)) in &per {
        let modes: Vec<&str> = modes.keys().map(String::as_str).collect();
        println!("{s:<28} {n:>5} {:>6} {failed:>6}  {}", 2 * n, modes.join(" "));
    }
    let listed = listed_setters();
    let missing: Vec<&String> = listed.iter().filter(|s| !per.contains_key(*s)).collect();
    let unlisted: Vec<&String> = per.keys().filter(|s| !listed.contains(s)).collect();
    let failed = cases.iter().filter(|c| !c.ok).count();
    let values: usize = per.values().map(|(n, ..)| 2 * n).sum();
    println!(
        "softgl: {} cases ({} failed) over {} of {} listed setters, {values} setter values; {}",
        cases.len(),
        failed,
        listed.len() - missing.len(),
        listed.len(),
        out.lines().last().unwrap_or("")
    );

    if let Some(lib) = common::mesa_osmesa() {
        let mexe = dir.join("state_diff-mesa");
        let l = format!("-L{}", lib.parent().expect("lib dir").display());
        if common::try_cc(std::slice::from_ref(&src), &mexe, &[l.as_str(), "-l:libOSMesa.so.8", "-lm"]) {
            let (_, mout, _) = run(&mexe, common::MESA_LLVMPIPE_ENV);
            for l in mout.lines().filter(|l| l.starts_with("FAIL ")) {
                println!("mesa: {l}");
            }
            let mcases = parse_cases(&mout);
            let mfailed = mcases.iter().filter(|c| !c.ok).count();
            let finished = mout.lines().any(|l| l.starts_with("summary:"));
            println!(
                "mesa: {} cases run, {mfailed} failed (not a failure of this test){}",
                mcases.len(),
                if finished {
                    ""
                } else {
                    "; the program died before the end (llvmpipe crashes now and then in a glTexImage2D case)"
                }
            );
        }
    }

    assert!(missing.is_empty(), "listed setters without a case: {missing:?}");
    assert!(unlisted.is_empty(), "cases name entry points not in tests/state/setters.tsv: {unlisted:?}");
    assert!(!cases.is_empty() && failed == 0 && ok, "{failed} case(s) failed; stderr:\n{}", err.trim());
}
