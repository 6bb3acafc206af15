//! The AVX2 builds of the fragment stages must produce exactly the bytes of the baseline
//! builds: every scene (comparison and benchmark scenes) is rendered with and without
//! SOFTGL_NO_SIMD and the images are compared byte for byte. On a CPU without AVX2 both
//! runs take the baseline path and the test still checks repeatability.

mod common;

use common::*;

#[test]
fn simd_and_scalar_paths_render_identical_bytes() {
    let softgl = softgl_lib();
    let dir = out_dir("simd_identity");
    let runner = build_runner(&dir);
    let mut scenes = scene_sources(false);
    scenes.extend(scene_sources(true));
    let mut failures = Vec::new();
    for src in &scenes {
        let name = scene_name(src);
        let so = build_scene(src, &dir);
        let a = dir.join(format!("{name}-simd.raw"));
        let b = dir.join(format!("{name}-scalar.raw"));
        run_scene(&runner, &softgl, &so, &a, None, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
        run_scene(&runner, &softgl, &so, &b, None, &[("SOFTGL_NO_SIMD", "1")])
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let (ia, ib) = (read_runner_image(&a).unwrap(), read_runner_image(&b).unwrap());
        let differing = ia.rgba.chunks_exact(4).zip(ib.rgba.chunks_exact(4)).filter(|(p, q)| p != q).count();
        println!("{name}: {differing} of {} pixels differ between the AVX2 and baseline paths", ia.rgba.len() / 4);
        if differing != 0 {
            failures.push(name);
        }
    }
    assert!(failures.is_empty(), "SIMD and scalar paths differ in: {failures:?}");
}
