//! Output must not depend on how it was computed: every scene (comparison and benchmark
//! scenes) is rendered with the default configuration, with the baseline (non-AVX2) stages
//! (SOFTGL_NO_SIMD=1) and with 1, 2 and 3 rasterizer threads (SOFTGL_THREADS), and all images
//! must be byte-identical to the default one. The benchmark scenes are large enough to be
//! rasterized in parallel.

mod common;

use common::*;

const VARIANTS: &[(&str, &[(&str, &str)])] = &[
    ("baseline stages", &[("SOFTGL_NO_SIMD", "1")]),
    ("1 thread", &[("SOFTGL_THREADS", "1")]),
    ("2 threads", &[("SOFTGL_THREADS", "2")]),
    ("3 threads", &[("SOFTGL_THREADS", "3")]),
];

#[test]
fn images_do_not_depend_on_simd_or_thread_count() {
    let softgl = softgl_lib();
    let dir = out_dir("determinism");
    let runner = build_runner(&dir);
    let mut scenes = scene_sources(false);
    scenes.extend(scene_sources(true));
    let mut failures = Vec::new();
    for src in &scenes {
        let name = scene_name(src);
        let so = build_scene(src, &dir);
        let reference = dir.join(format!("{name}-default.raw"));
        run_scene(&runner, &softgl, &so, &reference, None, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
        let want = read_runner_image(&reference).unwrap();
        for (label, env) in VARIANTS {
            let out = dir.join(format!("{name}-{}.raw", label.replace(' ', "_")));
            run_scene(&runner, &softgl, &so, &out, None, env).unwrap_or_else(|e| panic!("{name} ({label}): {e}"));
            let got = read_runner_image(&out).unwrap();
            let differing = want.rgba.chunks_exact(4).zip(got.rgba.chunks_exact(4)).filter(|(p, q)| p != q).count();
            println!("{name} ({label}): {differing} of {} pixels differ from the default", want.rgba.len() / 4);
            if differing != 0 {
                failures.push(format!("{name} ({label})"));
            }
        }
    }
    assert!(failures.is_empty(), "images differ: {failures:?}");
}
