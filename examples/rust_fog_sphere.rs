//! The seed's lit, fogged, textured sphere scene from safe Rust only (`#![forbid(unsafe_code)]`):
//! a row of spheres receding into linear fog, each from one vertex buffer and one index buffer
//! (`softgl::api::Buffer`, `draw_buffer_elements`), a checker texture (`Texture`), lights and
//! materials through the slice forms, capabilities through typed enums.
//!
//! `cargo run --release --example rust_fog_sphere` writes target/examples/rust_fog_sphere.png.

#![forbid(unsafe_code)]

use softgl::api::{
    self, Buffer, BufferArrays, BufferAttrib, BufferTarget, BufferUsage, Capability, Context, ContextOptions,
    MatrixMode, Primitive, Texture,
};
use softgl::capi::*;
use softgl::gl::*;

const W: u32 = 512;
const H: u32 = 256;
const SLICES: u32 = 32;
const STACKS: u32 = 16;

/// Interleaved position (3), normal (3) and texture coordinate (2) per vertex, and the
/// triangle indices of a unit sphere.
fn sphere() -> (Vec<f32>, Vec<u32>) {
    use std::f32::consts::PI;
    let mut v = Vec::new();
    for j in 0..=STACKS {
        let lat = PI * j as f32 / STACKS as f32 - PI / 2.0;
        for i in 0..=SLICES {
            let lon = 2.0 * PI * i as f32 / SLICES as f32;
            let n = [lat.cos() * lon.cos(), lat.sin(), lat.cos() * lon.sin()];
            v.extend_from_slice(&n);
            v.extend_from_slice(&n);
            v.extend_from_slice(&[4.0 * i as f32 / SLICES as f32, 2.0 * j as f32 / STACKS as f32]);
        }
    }
    let row = SLICES + 1;
    let mut idx = Vec::new();
    for j in 0..STACKS {
        for i in 0..SLICES {
            let (a, b) = (j * row + i, (j + 1) * row + i);
            idx.extend_from_slice(&[a, b, b + 1, a, b + 1, a + 1]);
        }
    }
    (v, idx)
}

fn checker() -> Vec<u8> {
    (0..8 * 8).flat_map(|k| if (k % 8 + k / 8) % 2 == 0 { [240, 200, 60, 255] } else { [50, 90, 200, 255] }).collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut ctx = Context::new(W, H, ContextOptions::default())?;
    ctx.make_current()?;
    let fog = [0.55, 0.6, 0.7, 1.0];
    glClearColor(fog[0], fog[1], fog[2], fog[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    api::matrix_mode(MatrixMode::Projection);
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.2, 0.2, 1.0, 40.0);
    api::matrix_mode(MatrixMode::ModelView);
    glLoadIdentity();
    // RescaleNormal: the spheres are scaled by 1/2, which without it doubles every normal
    // (and raises the specular term to saturation).
    for cap in [
        Capability::RescaleNormal,
        Capability::DepthTest,
        Capability::Lighting,
        Capability::Light(0),
        Capability::Fog,
        Capability::Texture2D,
    ] {
        api::enable(cap);
    }
    api::light(GL_LIGHT0, GL_POSITION, &[-1.0, 1.5, 1.0, 0.0])?;
    api::light(GL_LIGHT0, GL_SPECULAR, &[1.0; 4])?;
    api::light_model(GL_LIGHT_MODEL_AMBIENT, &[0.25, 0.25, 0.3, 1.0])?;
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as i32);
    api::material(GL_FRONT, GL_SPECULAR, &[0.7, 0.7, 0.7, 1.0])?;
    api::material(GL_FRONT, GL_SHININESS, &[30.0])?;
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogf(GL_FOG_START, 3.0);
    glFogf(GL_FOG_END, 16.0);
    api::fog(GL_FOG_COLOR, &fog)?;
    api::tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32])?;
    let tex = Texture::rgba8_2d(8, 8, &checker(), GL_LINEAR)?;
    tex.bind();

    let (verts, idx) = sphere();
    let vbo = Buffer::new(BufferTarget::Array, &verts, BufferUsage::StaticDraw)?;
    let ibo = Buffer::new(BufferTarget::ElementArray, &idx, BufferUsage::StaticDraw)?;
    let stride = 8 * 4;
    let arrays = BufferArrays {
        position: BufferAttrib::new(&vbo, 3, 0, stride),
        normal: Some(BufferAttrib::new(&vbo, 3, 12, stride)),
        tex_coord: Some(BufferAttrib::new(&vbo, 2, 24, stride)),
        color: None,
    };
    for k in 0..6 {
        glPushMatrix();
        glTranslatef(-0.6 + 0.9 * k as f32, -0.3, -2.6 - 2.4 * k as f32);
        glRotatef(20.0 * k as f32, 0.0, 1.0, 0.0);
        glScalef(0.5, 0.5, 0.5);
        api::draw_buffer_elements(Primitive::Triangles, &arrays, &ibo, idx.len(), 0)?;
        glPopMatrix();
    }
    assert_eq!(glGetError(), GL_NO_ERROR);

    let img = ctx.read_image();
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/examples");
    std::fs::create_dir_all(&out)?;
    let path = out.join("rust_fog_sphere.png");
    img.save(&path)?;
    println!("{}", path.display());
    Ok(())
}
