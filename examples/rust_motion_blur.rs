//! The seed's accumulation-buffer motion blur from safe Rust only (`#![forbid(unsafe_code)]`):
//! a spinning, lit square drawn at 12 moments of its motion from one vertex slice
//! (`softgl::api::draw_arrays`), each frame added to the accumulation buffer with weight
//! 1/12 (glAccum), the average returned to the color buffer.
//!
//! `cargo run --release --example rust_motion_blur` writes target/examples/rust_motion_blur.png.

#![forbid(unsafe_code)]

use softgl::api::{self, Arrays, Attrib, Capability, Context, ContextOptions, MatrixMode, Primitive};
use softgl::capi::*;
use softgl::gl::*;

const W: u32 = 384;
const H: u32 = 256;
const FRAMES: u32 = 12;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let opts = ContextOptions { accum_bits: 16, ..ContextOptions::default() };
    let mut ctx = Context::new(W, H, opts)?;
    ctx.make_current()?;
    api::matrix_mode(MatrixMode::Projection);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.0, 1.0, -1.0, 1.0);
    api::matrix_mode(MatrixMode::ModelView);
    glClearColor(0.08, 0.08, 0.12, 1.0);
    glClearAccum(0.0, 0.0, 0.0, 0.0);
    glClear(GL_ACCUM_BUFFER_BIT);
    api::enable(Capability::Lighting);
    api::enable(Capability::Light(0));
    api::enable(Capability::ColorMaterial);
    api::light(GL_LIGHT0, GL_POSITION, &[0.3, 0.5, 1.0, 0.0])?;

    // A square of two triangles, with one color per corner and the normal facing the viewer.
    let pos = [-0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, -0.5, 0.5, 0.5, -0.5, 0.5f32];
    let corner = [[1.0, 0.3, 0.2, 1.0], [1.0, 0.9, 0.2, 1.0], [0.2, 0.8, 0.4, 1.0], [0.2, 0.4, 1.0, 1.0f32]];
    let colors: Vec<f32> = [0, 1, 2, 0, 2, 3].iter().flat_map(|&k| corner[k]).collect();
    let normals = [0.0, 0.0, 1.0f32].repeat(6);
    let square = Arrays {
        position: Attrib::new(&pos, 2),
        color: Some(Attrib::new(&colors, 4)),
        normal: Some(&normals),
        tex_coord: None,
    };
    for f in 0..FRAMES {
        let t = f as f32 / (FRAMES - 1) as f32;
        glClear(GL_COLOR_BUFFER_BIT);
        glLoadIdentity();
        glTranslatef(-0.8 + 1.6 * t, 0.0, 0.0);
        glRotatef(90.0 * t, 0.0, 0.0, 1.0);
        api::draw_arrays(Primitive::Triangles, &square, 0, 6)?;
        glAccum(GL_ACCUM, 1.0 / FRAMES as f32);
    }
    glAccum(GL_RETURN, 1.0);
    assert_eq!(glGetError(), GL_NO_ERROR);

    let img = ctx.read_image();
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/examples");
    std::fs::create_dir_all(&out)?;
    let path = out.join("rust_motion_blur.png");
    img.save(&path)?;
    println!("{}", path.display());
    Ok(())
}
