//! A smooth-shaded triangle drawn from Rust through softgl's safe context API.
//!
//! `cargo run --release --example rust_triangle` writes target/examples/rust_triangle.png.

use softgl::api::{Context, ContextOptions};
use softgl::capi::*;
use softgl::gl::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (w, h) = (256, 256);
    let mut ctx = Context::new(w, h, ContextOptions::default())?;
    ctx.make_current()?;

    glViewport(0, 0, w as i32, h as i32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.1, 0.1, 0.15, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);

    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glVertex3f(-0.85, -0.8, 0.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex3f(0.85, -0.8, 0.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex3f(0.0, 0.85, 0.0);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);

    let img = ctx.read_image();
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/examples");
    std::fs::create_dir_all(&out)?;
    let path = out.join("rust_triangle.png");
    img.save(&path)?;
    println!("{}", path.display());
    Ok(())
}
