//! Renders every scene in tests/scenes (except the bench_* ones) with softgl and with
//! Mesa's OSMesa (llvmpipe, one thread) through tests/c/runner.c, and compares the images.
//!
//! Per scene it writes softgl.png, mesa.png and diff.png (RGB difference amplified 32x)
//! to target/test-output/compare_mesa/<scene>/ and prints
//! `scene: 99.912% exact, 100.000% within +-1, max diff   2` (over RGB channels).
//! Every scene is run before the single assertion, which lists all the failures.

mod common;

use common::*;

/// Minimum share of pixels (percent) whose R, G and B all lie within +-1 of Mesa's.
/// Interpolated colors may round differently by one step; anything more widespread is a
/// real difference (coverage, interpolation or state handling).
const MIN_PCT_WITHIN1: f64 = 99.0;

/// Largest difference allowed on any channel of any pixel. Kept small so that a few
/// pixels of wrong coverage (a wrong edge rule, a missing line pixel) fail the scene, while
/// leaving room for slightly different interpolation arithmetic.
const MAX_DIFF: u8 = 8;

/// Scenes with width-1 lines and points, and how many of their pixels may exceed
/// MAX_DIFF. Line rasterization is implementation latitude within one pixel (3.4.1); softgl
/// follows llvmpipe's rule but its end-pixel decisions still differ on a few segments whose
/// endpoints fall exactly on pixel centres or corners (measured: 3 pixels in prims_all, 3 in
/// prims_flat, 5 in wire_offset, all at segment ends). Anything beyond this allowance fails
/// as usual. clip_polygon (polygons cut by the view volume, drawn as lines and points too)
/// has 3 such pixels: a line's end pixel at a clip-created vertex (2), and a point centred
/// exactly on the viewport's right side, whose pixel, outside the viewport, llvmpipe draws
/// and softgl does not (softgl keeps every primitive inside the viewport).
/// multisample_prims (4 samples): its lines, points and triangles resolve to llvmpipe's bytes
/// in the hand-made cases of tests/api/multisample.c, but where a stipple cuts a line strip
/// into pieces, and at a few edges of wide and crossing primitives, one sample of a pixel
/// lies on the other side of an edge (corner positions computed and snapped in a different
/// order): measured 53 pixels, each one sample (a quarter of the color) off.
const LINE_SCENE_ALLOWANCE: &[(&str, usize)] =
    &[("prims_all", 6), ("prims_flat", 6), ("wire_offset", 8), ("clip_polygon", 4), ("multisample_prims", 60)];

/// Trilinear (mipmapped) scenes: (name, minimum % within +-1, pixels allowed over MAX_DIFF).
/// softgl and llvmpipe both compute one lambda per 2x2 quad from the same differences, but
/// softgl takes the exact log2 of the exact rho (3.8.8) while llvmpipe uses a piecewise-linear
/// log2 (measured in hardcases H19(c): at an exact lambda of 1.25 llvmpipe blends levels 1 and
/// 2 with weight ~0.20 instead of 0.25; H19 requires the exact value). The trilinear weight
/// frac(lambda) therefore differs wherever adjacent mip levels differ: along every checker
/// edge and across the distant, strongly minified floor. Measured on tex_floor: 96.74% within
/// +-1, max diff 59, 1 pixel over 8 (with a per-pixel lambda it was 94.3% and 10 pixels). The
/// same scene with GL_LINEAR (no mipmaps) gives 99.997% within +-1, and with
/// NEAREST_MIPMAP_NEAREST 99.85% exact, so filtering and coverage agree and the cause is log2.
/// glu_scene has the same cause on its trilinear checker quad (the GLU-built mipmaps): every
/// pixel off by more than 1 lies on that quad, measured 98.28% within +-1, max diff 3.
const LOD_SCENE_ALLOWANCE: &[(&str, f64, usize)] = &[("tex_floor", 96.5, 2), ("glu_scene", 98.0, 0)];

/// texture_srgb (EXT_texture_sRGB): softgl decodes with the spec's formula exactly (a table
/// of the f64 values rounded to f32); llvmpipe approximates it, so 30 of the 256 byte values
/// land one step off after the framebuffer's rounding (measured by drawing all 256 NEAREST:
/// softgl's value is always round(255 * decode(c)), e.g. 65 -> 13.48 -> 13 where llvmpipe
/// gives 14): the top panels are 39-89% exact, 99.6-100% within +-1, max diff 2. The bottom
/// panels sample generated mipmaps, which both make by decode, average, re-encode but round
/// differently (glGetTexImage of levels 1-3: 67-76% exact, 99.4-100% within +-1, max 2); at
/// bright values one encoded step is about 2.2 linear steps, so after decoding those panels
/// are 65-91% within +-1, max diff 4. Whole scene measured: 60.6% exact, 89.0% within +-1,
/// max diff 4, no pixel over 8.
const SRGB_SCENE_ALLOWANCE: &[(&str, f64)] = &[("texture_srgb", 88.5)];

/// Scenes that must be identical to llvmpipe's: s3tc_decode shows decoded S3TC texels one per
/// pixel (NEAREST), so any difference is the decoder's (measured: 100% exact).
const EXACT_SCENES: &[&str] = &["s3tc_decode"];

/// RGB only: alpha is not compared.
const CHANNELS: usize = 3;

#[test]
fn scenes_match_mesa_llvmpipe() {
    let Some(mesa) = mesa_osmesa() else {
        return;
    };
    let softgl = softgl_lib();
    let dir = out_dir("compare_mesa");
    let runner = build_runner(&dir);
    let mut scenes = scene_sources(false);
    assert!(!scenes.is_empty(), "no scenes found in tests/scenes");
    // SOFTGL_SCENES=a,b runs only the named scenes (for quick iteration).
    if let Ok(only) = std::env::var("SOFTGL_SCENES") {
        let names: Vec<&str> = only.split(',').map(str::trim).collect();
        scenes.retain(|s| names.contains(&scene_name(s).as_str()));
        assert!(!scenes.is_empty(), "SOFTGL_SCENES={only} names no scene");
    }

    let mut failures = Vec::new();
    for src in &scenes {
        let name = scene_name(src);
        let so = build_scene(src, &dir);
        let scene_dir = dir.join(&name);
        std::fs::create_dir_all(&scene_dir).expect("create scene output dir");

        let render = |implementation: &std::path::Path, file: &str, env: &[(&str, &str)]| {
            let raw = scene_dir.join(format!("{file}.raw"));
            run_scene(&runner, implementation, &so, &raw, None, env)?;
            let img = read_runner_image(&raw)?;
            write_png_bottom_up(&scene_dir.join(format!("{file}.png")), &img.rgba, img.width, img.height);
            Ok::<_, String>(img)
        };
        let mesa_img = match render(&mesa, "mesa", MESA_LLVMPIPE_ENV) {
            Ok(img) => img,
            Err(e) => {
                println!("{name}: Mesa failed: {e}");
                failures.push(format!("{name}: Mesa failed: {e}"));
                continue;
            }
        };
        if is_blank(&mesa_img) {
            failures.push(format!("{name}: Mesa's image is blank: the scene draws nothing"));
        }
        let softgl_img = match render(&softgl, "softgl", &[]) {
            Ok(img) => img,
            Err(e) => {
                println!("{name}: softgl failed: {e}");
                failures.push(format!("{name}: softgl failed: {e}"));
                continue;
            }
        };
        if (softgl_img.width, softgl_img.height) != (mesa_img.width, mesa_img.height) {
            failures.push(format!("{name}: image sizes differ"));
            continue;
        }
        write_diff_png(&scene_dir.join("diff.png"), &softgl_img, &mesa_img);
        let stats = compare_rgba(&softgl_img.rgba, &mesa_img.rgba, CHANNELS);
        let over = count_over(&softgl_img.rgba, &mesa_img.rgba, MAX_DIFF);
        println!("{name}: {stats}, {over} pixels off by more than {MAX_DIFF}");
        let lod = LOD_SCENE_ALLOWANCE.iter().find(|(n, _, _)| *n == name);
        let allowed = LINE_SCENE_ALLOWANCE
            .iter()
            .find(|(n, _)| *n == name)
            .map_or(0, |&(_, k)| k)
            .max(lod.map_or(0, |&(_, _, k)| k));
        let srgb = SRGB_SCENE_ALLOWANCE.iter().find(|(n, _)| *n == name).map(|&(_, p)| p);
        let min_pct = lod.map(|&(_, p, _)| p).or(srgb).unwrap_or(MIN_PCT_WITHIN1);
        if EXACT_SCENES.contains(&name.as_str()) && stats.pct_exact() < 100.0 {
            failures.push(format!("{name}: {stats}: must be identical to llvmpipe's"));
        }
        if stats.pct_within1() < min_pct || over > allowed {
            failures.push(format!(
                "{name}: {stats}, {over} pixels off by more than {MAX_DIFF} (need >= {min_pct}% within +-1, at most {allowed} pixels off by more than {MAX_DIFF})"
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} scenes differ from Mesa llvmpipe (images in {}):\n  {}",
        failures.len(),
        scenes.len(),
        dir.display(),
        failures.join("\n  ")
    );
}

/// Pixels whose largest RGB difference exceeds `limit`.
fn count_over(a: &[u8], b: &[u8], limit: u8) -> usize {
    a.chunks_exact(4).zip(b.chunks_exact(4)).filter(|(p, q)| (0..CHANNELS).any(|c| p[c].abs_diff(q[c]) > limit)).count()
}
