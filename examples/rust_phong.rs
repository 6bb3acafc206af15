//! Flat, Gouraud and Phong shading (GL_WIN_phong_shading) of one low-polygon sphere, side by
//! side, from Rust through softgl's safe context API: the Rust form of examples/c/shading.c.
//!
//! `cargo run --release --example rust_phong` writes target/examples/rust_phong.png.

use softgl::api::{self, Context, ContextOptions};
use softgl::capi::*;
use softgl::gl::*;

const PANEL: u32 = 256;
const SLICES: u32 = 12;
const STACKS: u32 = 8;

fn sphere_vertex(i: u32, j: u32) {
    let lon = 2.0 * std::f64::consts::PI * i as f64 / SLICES as f64;
    let lat = std::f64::consts::PI * j as f64 / STACKS as f64 - std::f64::consts::FRAC_PI_2;
    let (x, y, z) = (lat.cos() * lon.cos(), lat.sin(), lat.cos() * lon.sin());
    glNormal3d(x, y, z);
    glVertex3d(x, y, z);
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut ctx = Context::new(3 * PANEL, PANEL, ContextOptions::default())?;
    ctx.make_current()?;

    glClearColor(0.06, 0.06, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    api::light_model(GL_LIGHT_MODEL_AMBIENT, &[0.15, 0.15, 0.2, 1.0])?;
    api::light(GL_LIGHT0, GL_SPECULAR, &[1.0; 4])?;
    api::light(GL_LIGHT1, GL_DIFFUSE, &[0.9, 0.6, 0.3, 1.0])?;
    api::light(GL_LIGHT1, GL_SPECULAR, &[0.9, 0.6, 0.3, 1.0])?;
    api::light(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, &[0.1])?;
    api::material(GL_FRONT, GL_DIFFUSE, &[0.35, 0.45, 0.8, 1.0])?;
    api::material(GL_FRONT, GL_SPECULAR, &[0.9, 0.9, 0.9, 1.0])?;
    api::material(GL_FRONT, GL_SHININESS, &[60.0])?;

    for (k, model) in [GL_FLAT, GL_SMOOTH, GL_PHONG_WIN].into_iter().enumerate() {
        glViewport(k as i32 * PANEL as i32, 0, PANEL as i32, PANEL as i32);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        // Lights in eye space.
        api::light(GL_LIGHT0, GL_POSITION, &[-1.0, 1.2, 1.5, 0.0])?;
        api::light(GL_LIGHT1, GL_POSITION, &[2.2, -0.8, -2.0, 1.0])?;
        glTranslatef(0.0, 0.0, -4.2);
        glRotatef(25.0, 1.0, 0.0, 0.0);
        glRotatef(20.0, 0.0, 1.0, 0.0);
        glShadeModel(model);
        glBegin(GL_TRIANGLES);
        for i in 0..SLICES {
            for j in 0..STACKS {
                for (a, b) in [(i, j), (i, j + 1), (i + 1, j + 1), (i, j), (i + 1, j + 1), (i + 1, j)] {
                    sphere_vertex(a, b);
                }
            }
        }
        glEnd();
    }
    assert_eq!(glGetError(), GL_NO_ERROR);

    let img = ctx.read_image();
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/examples");
    std::fs::create_dir_all(&out)?;
    let path = out.join("rust_phong.png");
    img.save(&path)?;
    println!("{}", path.display());
    Ok(())
}
