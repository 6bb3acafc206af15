//! Threads: many OSMesa contexts rendering at once on application threads (2, 4 and 8, each
//! with its own context, contexts created and destroyed while others render, one context
//! moved between two threads), every image byte-identical to the same scene rendered by one
//! thread alone, no GL error that the single-threaded run did not raise, and no write into a
//! buffer after its context was destroyed. tests/threads/threads.c does the work.

mod common;

use common::*;
use std::process::Command;

/// Scenes of different kinds (fill, lighting, textures, display lists, accumulation and
/// stencil, pixel rectangles), each drawing at least 16 colors. The moved context's scene must
/// give the same image every frame after the first.
const SCENES: &[&str] = &[
    "tri_smooth",
    "lit_sphere",
    "tex_lit_sphere",
    "multitex",
    "stencil_mask",
    "accum_aa",
    "pixels_text",
    "blend_fog",
    "bench_gears",
    "bench_list",
];
const MOVER: &str = "lit_sphere";

#[test]
fn contexts_on_many_threads_render_as_one_thread() {
    let dir = out_dir("threads");
    let exe = dir.join("threads");
    cc_softgl(&[repo_root().join("tests/threads/threads.c")], &exe, &["-lpthread", "-ldl"]);
    let scenes: Vec<_> =
        SCENES.iter().map(|n| build_scene(&repo_root().join(format!("tests/scenes/{n}.c")), &dir)).collect();
    let refs = dir.join("refs");
    let tmp = dir.join("tmp");
    std::fs::create_dir_all(&refs).unwrap();
    std::fs::create_dir_all(&tmp).unwrap();
    let run = |args: &[&std::ffi::OsStr]| {
        let out = Command::new(&exe).args(args).output().expect("run threads");
        let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        print!("{text}");
        assert!(out.status.success(), "threads {:?} failed: {}", args.first(), out.status);
    };
    let mut w: Vec<&std::ffi::OsStr> = vec!["--write-refs".as_ref(), refs.as_os_str(), tmp.as_os_str()];
    w.extend(scenes.iter().map(|p| p.as_os_str()));
    run(&w);
    // About 1.5 s per thread count.
    let mut c: Vec<&std::ffi::OsStr> =
        vec!["--check".as_ref(), refs.as_os_str(), tmp.as_os_str(), "1500".as_ref(), MOVER.as_ref()];
    c.extend(scenes.iter().map(|p| p.as_os_str()));
    run(&c);
}
