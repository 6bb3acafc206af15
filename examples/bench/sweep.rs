//! `bench --sweep`: the state-combination sweep. One scene (tests/scenes/sweep/sweep.c) drawn
//! under each combination of the states real programs set together, on softgl and on Mesa
//! llvmpipe with 2 threads, alternated in rounds; each combination's time is the median over
//! the rounds of the runner's per-frame median, beside the final image's difference from
//! llvmpipe's. A fast path that a neighbouring combination falls off shows up here as a row
//! whose ratio stands out.

use super::common::*;
use std::path::Path;

/// The settings each combination adds to its workload (see sweep.c for the keys).
const FACTORS: &[&str] = &[
    "",
    "proj=ortho",
    "shade=flat",
    "depth=off",
    "depth=less",
    "depth=lequal_nowrite",
    "blend=over",
    "blend=add",
    "blend=modulate",
    "blend=over depth=off",
    "blend=add depth=off",
    "fog=linear",
    "fog=exp",
    "fog=exp2",
    "fog=linear_vertex",
    "fog=coord",
    "fog=linear blend=over depth=off",
    "fog=exp depth=off",
    "alpha=on tex=modulate",
    "tex=modulate",
    "tex=modulate depth=off",
    "tex=modulate filter=nearest",
    "tex=modulate filter=trilinear",
    "tex=replace fmt=rgb filter=nearest",
    "tex=decal fmt=rgb",
    "tex=blend fmt=luminance",
    "tex=modulate fmt=alpha blend=over",
    "tex=add",
    "tex=two",
    "tex=combine",
    "light=1",
    "light=8",
    "light=1 twoside=1",
    "light=1 local=1",
    "light=1 colormat=1",
    "stencil=1",
    "offset=1",
    "stipple=1",
    "scissor=1",
    "cmask=1",
    "logic=1",
    "proj=ortho depth=off blend=over tex=modulate",
    "tex=modulate filter=trilinear fog=linear blend=over light=1",
    "tex=modulate light=8 fog=exp depth=less",
    "shade=flat light=1 fog=linear",
];

/// Line and point combinations, on the small-cell workload only.
const PRIMS: &[&str] = &[
    "prim=lines",
    "prim=lines width=3",
    "prim=lines smooth=1",
    "prim=lines lstipple=1",
    "prim=lines depth=off blend=over",
    "prim=points",
    "prim=points width=4",
    "prim=points width=4 smooth=1",
];

fn combinations(filter: Option<&str>) -> Vec<String> {
    let mut v = Vec::new();
    for work in ["full", "small"] {
        for f in FACTORS {
            v.push(format!("work={work} {f}").trim_end().to_string());
        }
    }
    for p in PRIMS {
        v.push(format!("work=small {p}"));
    }
    v.retain(|c| filter.map_or(true, |f| c.contains(f)));
    v
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

struct Row {
    combo: String,
    softgl: f64,
    llvmpipe: f64,
    diff: Option<DiffStats>,
}

/// Run the sweep: `rounds` alternated runs of `frames` frames per implementation and
/// combination. Prints each row as it is measured, then the summary; writes the table as
/// Markdown into the output directory.
pub fn run(rounds: usize, frames: u32, filter: Option<&str>, softgl: &Path, mesa: &Path) {
    let dir = out_dir("bench-sweep");
    let runner = build_runner(&dir);
    let so = build_scene(&repo_root().join("tests/scenes/sweep/sweep.c"), &dir);
    let combos = combinations(filter);
    if combos.is_empty() {
        eprintln!("no combination matches {filter:?}");
        std::process::exit(1);
    }
    println!("{:<62} {:>9} {:>9} {:>6}  difference from llvmpipe", "combination", "softgl", "llvmpipe", "ratio");
    let mut rows = Vec::new();
    for combo in &combos {
        let (mut ts, mut tm) = (Vec::new(), Vec::new());
        let (sraw, mraw) = (dir.join("softgl.raw"), dir.join("llvmpipe.raw"));
        let mut failed = None;
        for _ in 0..rounds {
            let s = run_scene(&runner, softgl, &so, &sraw, Some(frames), &[("SOFTGL_SWEEP", combo)]);
            let m = run_scene(
                &runner,
                mesa,
                &so,
                &mraw,
                Some(frames),
                &[("SOFTGL_SWEEP", combo), ("GALLIUM_DRIVER", "llvmpipe"), ("LP_NUM_THREADS", "2")],
            );
            match (s, m) {
                (Ok(s), Ok(m)) => {
                    ts.extend(super::median_ms(&s));
                    tm.extend(super::median_ms(&m));
                }
                (Err(e), _) | (_, Err(e)) => failed = Some(e),
            }
        }
        if let Some(e) = failed.filter(|_| ts.is_empty() || tm.is_empty()) {
            println!("{combo:<62} FAILED: {e}");
            continue;
        }
        let diff = match (read_runner_image(&sraw), read_runner_image(&mraw)) {
            (Ok(a), Ok(b)) if a.rgba.len() == b.rgba.len() => Some(compare_rgba(&a.rgba, &b.rgba, 3)),
            _ => None,
        };
        let row = Row { combo: combo.clone(), softgl: median(ts), llvmpipe: median(tm), diff };
        println!(
            "{:<62} {:>9.2} {:>9.2} {:>6.2}  {}",
            row.combo,
            row.softgl,
            row.llvmpipe,
            row.softgl / row.llvmpipe,
            row.diff.as_ref().map_or("-".to_string(), |d| d.to_string())
        );
        rows.push(row);
    }
    if rows.is_empty() {
        return;
    }
    let ratios: Vec<f64> = rows.iter().map(|r| r.softgl / r.llvmpipe).collect();
    let geomean = (ratios.iter().map(|r| r.ln()).sum::<f64>() / ratios.len() as f64).exp();
    let over = ratios.iter().filter(|&&r| r > 1.0).count();
    println!(
        "\n{} combinations, {rounds} rounds of {frames} frames: geometric mean of softgl / llvmpipe-2T {geomean:.3}, \
         {over} above 1.0",
        rows.len()
    );
    let mut by_ratio: Vec<&Row> = rows.iter().collect();
    by_ratio.sort_by(|a, b| (b.softgl / b.llvmpipe).total_cmp(&(a.softgl / a.llvmpipe)));
    let mut md = String::from(
        "| combination | softgl ms | llvmpipe-2T ms | ratio | exact % | within 1 % | max diff |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in &by_ratio {
        let (e, w, m) = r.diff.as_ref().map_or(("-".into(), "-".into(), "-".into()), |d| {
            (format!("{:.2}", d.pct_exact()), format!("{:.2}", d.pct_within1()), d.max_diff.to_string())
        });
        md.push_str(&format!(
            "| `{}` | {:.2} | {:.2} | {:.2} | {e} | {w} | {m} |\n",
            r.combo,
            r.softgl,
            r.llvmpipe,
            r.softgl / r.llvmpipe
        ));
    }
    md.push_str(&format!("\n{} combinations; geometric mean {geomean:.3}; {over} above 1.0.\n", rows.len()));
    let path = dir.join("sweep.md");
    std::fs::write(&path, md).expect("write sweep.md");
    println!("(table, slowest ratio first: {})", path.display());
}
