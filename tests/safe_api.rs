//! A crate with `#![forbid(unsafe_code)]` (each integration test is its own crate) renders
//! a lit, fogged, textured scene through softgl's safe API: the slice forms of the pointer
//! calls (`softgl::api::light`, `material`, `fog`, ...), an RAII `Texture` and
//! `DisplayList`, and the value-only GL functions. The oracle is the same scene drawn in a
//! second context through the raw C entry points (tests/rust_api.rs and the C tests check
//! those against Mesa): the images must be equal bytes, so the wrappers pass exactly what
//! they are given. Also: short slices are refused, objects are deleted on drop.

#![forbid(unsafe_code)]

mod common;

use softgl::api::{self, Context, ContextOptions, DisplayList, ShortSlice, Texture};
use softgl::capi::*;
use softgl::gl::*;

const N: u32 = 64;

fn checker() -> Vec<u8> {
    let mut px = Vec::new();
    for y in 0..8 {
        for x in 0..8 {
            let on = (x + y) % 2 == 0;
            px.extend_from_slice(if on { &[250, 240, 40, 255] } else { &[40, 90, 230, 255] });
        }
    }
    px
}

/// A sphere of `stacks` x `slices` quads with normals and texture coordinates.
fn sphere(stacks: u32, slices: u32) {
    use std::f32::consts::PI;
    for i in 0..stacks {
        let (a0, a1) = (PI * i as f32 / stacks as f32, PI * (i + 1) as f32 / stacks as f32);
        glBegin(GL_QUAD_STRIP);
        for j in 0..=slices {
            let b = 2.0 * PI * j as f32 / slices as f32;
            for a in [a0, a1] {
                let (x, y, z) = (a.sin() * b.cos(), a.cos(), a.sin() * b.sin());
                glNormal3f(x, y, z);
                glTexCoord2f(j as f32 / slices as f32 * 4.0, a / PI * 2.0);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

/// The scene's value-only state (the C oracle makes the same calls).
fn setup_projection() {
    glViewport(0, 0, N as i32, N as i32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -3.0);
    glRotatef(25.0, 1.0, 0.3, 0.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogf(GL_FOG_START, 2.0);
    glFogf(GL_FOG_END, 4.5);
    glEnable(GL_TEXTURE_2D);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as i32);
    glClearColor(0.1, 0.1, 0.15, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

fn safe_scene() -> Vec<u8> {
    let mut ctx = Context::new(N, N, ContextOptions::default()).expect("context");
    ctx.make_current().expect("current");
    setup_projection();
    api::light(GL_LIGHT0, GL_POSITION, &[1.0, 1.5, 2.0, 0.0]).unwrap();
    api::light(GL_LIGHT0, GL_DIFFUSE, &[0.9, 0.85, 0.8, 1.0]).unwrap();
    api::light(GL_LIGHT0, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]).unwrap();
    api::light_model(GL_LIGHT_MODEL_AMBIENT, &[0.15, 0.15, 0.2, 1.0]).unwrap();
    api::material(GL_FRONT, GL_SPECULAR, &[0.8, 0.8, 0.8, 1.0]).unwrap();
    api::material(GL_FRONT, GL_SHININESS, &[24.0]).unwrap();
    api::fog(GL_FOG_COLOR, &[0.1, 0.1, 0.15, 1.0]).unwrap();
    api::tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32]).unwrap();
    let tex = Texture::rgba8_2d(8, 8, &checker(), GL_LINEAR).expect("texture");
    tex.bind();
    let list = DisplayList::compile(|| sphere(12, 16));
    list.call();
    ctx.read_rgba()
}

#[test]
fn safe_api_scene_equals_the_raw_api_scene() {
    let safe = safe_scene();
    let raw = softgl_raw_scene();
    let same = safe.iter().zip(&raw).filter(|(a, b)| a == b).count();
    println!("safe vs raw API: {} of {} bytes equal", same, raw.len());
    assert_eq!(safe.len(), raw.len());
    assert!(safe == raw, "the safe wrappers drew a different image");
    // Not a blank image: lit, textured (both checker colours show through) and fogged.
    let distinct: std::collections::HashSet<&[u8]> = safe.chunks(4).collect();
    println!("{} distinct colours", distinct.len());
    assert!(distinct.len() > 100, "a shaded, textured sphere");
}

/// The same scene through the C entry points (tests/c/safe_api_scene.c), top row first.
fn softgl_raw_scene() -> Vec<u8> {
    let dir = common::out_dir("safe_api");
    let exe = dir.join("safe_api_scene");
    common::cc_softgl(&[common::repo_root().join("tests/c/safe_api_scene.c")], &exe, &["-lm"]);
    let out = dir.join("raw.rgba");
    let st = std::process::Command::new(&exe).arg(&out).status().expect("run safe_api_scene");
    assert!(st.success(), "safe_api_scene failed");
    std::fs::read(&out).expect("raw scene bytes")
}

#[test]
fn short_slices_are_refused_and_objects_deleted() {
    let mut ctx = Context::new(8, 8, ContextOptions::default()).expect("context");
    ctx.make_current().expect("current");
    assert_eq!(api::light(GL_LIGHT0, GL_POSITION, &[1.0, 2.0]), Err(ShortSlice { needed: 4, got: 2 }));
    assert_eq!(api::light(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.0, 0.0]), Err(ShortSlice { needed: 3, got: 2 }));
    assert_eq!(api::material(GL_FRONT, GL_DIFFUSE, &[1.0]), Err(ShortSlice { needed: 4, got: 1 }));
    assert_eq!(api::fog(GL_FOG_COLOR, &[]), Err(ShortSlice { needed: 4, got: 0 }));
    assert!(api::fog(GL_FOG_DENSITY, &[0.5]).is_ok());
    assert_eq!(Texture::rgba8_2d(4, 4, &[0; 63], GL_NEAREST).err(), Some(ShortSlice { needed: 64, got: 63 }));
    assert_eq!(glGetError(), GL_NO_ERROR, "refused calls reach no GL command");
    let t = Texture::rgba8_2d(4, 4, &[255; 64], GL_NEAREST).expect("texture");
    let name = t.name();
    assert_eq!(glIsTexture(name), 1);
    drop(t);
    assert_eq!(glIsTexture(name), 0, "deleted on drop");
    let l = DisplayList::compile(|| glColor3f(1.0, 0.0, 0.0));
    let ln = l.name();
    assert_eq!(glIsList(ln), 1);
    drop(l);
    assert_eq!(glIsList(ln), 0, "deleted on drop");
}
