//! The safe Rust API (`softgl::api`): clearing, a triangle under a pixel-exact ortho
//! projection checked against hand-computed coverage and barycentric colors, and two
//! contexts with separate buffers.

use softgl::api::{Context, ContextOptions};
use softgl::capi::*;
use softgl::gl::*;

const N: u32 = 32;

/// Pixel (x, y) in GL window coordinates (y up) of an image read top row first.
fn px(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, N - 1 - y).0
}

fn pixel_ortho() {
    glViewport(0, 0, N as i32, N as i32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, N as f64, 0.0, N as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/// Red at (0, 0), green at (32, 0), blue at (0, 32): the lower-left half of the window.
fn draw_triangle() {
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glVertex3f(0.0, 0.0, 0.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex3f(N as f32, 0.0, 0.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex3f(0.0, N as f32, 0.0);
    glEnd();
}

fn new_current(w: u32, h: u32) -> Context {
    let mut ctx = Context::new(w, h, ContextOptions::default()).expect("create context");
    ctx.make_current().expect("make current");
    ctx
}

#[test]
fn clear_sets_every_pixel() {
    let mut ctx = new_current(N, N);
    glClearColor(0.2, 0.4, 0.6, 0.8);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let img = ctx.read_image();
    assert_eq!(img.dimensions(), (N, N));
    for (x, y, p) in img.enumerate_pixels() {
        assert_eq!(p.0, [51, 102, 153, 204], "pixel ({x}, {y}) from the top");
    }
}

#[test]
fn triangle_coverage_and_interpolation() {
    let mut ctx = new_current(N, N);
    pixel_ortho();
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_triangle();
    assert_eq!(glGetError(), GL_NO_ERROR);
    let img = ctx.read_image();

    // The hypotenuse is x + y = 32 in window coordinates; the centre of pixel (x, y) is
    // (x + 0.5, y + 0.5), inside when x + y < 31. Centres exactly on it (x + y == 31) are
    // decided by the tie rule and are not checked here.
    for y in 0..N {
        for x in 0..N {
            let p = px(&img, x, y);
            if x + y <= 30 {
                assert_eq!(p[3], 255, "pixel ({x}, {y}) should be covered: {p:?}");
            } else if x + y >= 32 {
                assert_eq!(p, [0, 0, 0, 0], "pixel ({x}, {y}) should be background");
            }
        }
    }

    // Barycentric weights at a pixel centre: green = px / 32, blue = py / 32, red = rest.
    for &(x, y) in &[(5u32, 10u32), (0, 0), (20, 3), (2, 27)] {
        let (cx, cy) = (x as f64 + 0.5, y as f64 + 0.5);
        let g = cx / N as f64;
        let b = cy / N as f64;
        let r = 1.0 - g - b;
        let want = [r * 255.0, g * 255.0, b * 255.0];
        let got = px(&img, x, y);
        for c in 0..3 {
            assert!(
                (got[c] as f64 - want[c]).abs() <= 1.0,
                "pixel ({x}, {y}) channel {c}: got {got:?}, want {want:?} (within 1/255)"
            );
        }
    }
}

#[test]
fn second_context_leaves_first_image_alone() {
    let mut first = new_current(N, N);
    pixel_ortho();
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_triangle();
    let before = first.read_image();

    let mut second = new_current(16, 8);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let img2 = second.read_image();
    assert_eq!(img2.dimensions(), (16, 8));
    assert!(img2.pixels().all(|p| p.0 == [255, 255, 255, 255]));

    // Rendering into the second context did not touch the first one's buffer, before or
    // after making the first current again.
    assert!(before == first.read_image(), "first image changed");
    first.make_current().expect("make the first context current again");
    assert!(before == first.read_image(), "first image changed after re-binding");
    drop(second);
    assert!(before == first.read_image(), "first image changed after destroying the second");
}
