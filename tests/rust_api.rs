//! The safe Rust API (`softgl::api`): clearing, a triangle under a pixel-exact ortho
//! projection checked against hand-computed coverage and barycentric colors, and two
//! contexts with separate buffers, also drawing on four threads at once (through the one
//! process-wide pool of raster threads).

use softgl::api::{Context, ContextOptions};
use softgl::capi::*;
use softgl::gl::*;

const N: u32 = 32;

/// Pixel (x, y) in GL window coordinates (y up) of an image read top row first.
fn px(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, N - 1 - y).0
}

/// Window coordinates = object coordinates on an `n` x `n` window.
fn pixel_ortho_of(n: u32) {
    glViewport(0, 0, n as i32, n as i32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, n as f64, 0.0, n as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

fn pixel_ortho() {
    pixel_ortho_of(N)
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

/// A scene big enough to go through the deferred vertex stage and several raster segments,
/// with state changes, a scissored clear and a glReadPixels in the middle; `seed` varies it.
fn busy_scene(seed: u32) -> image::RgbaImage {
    const S: u32 = 192;
    let mut ctx = new_current(S, S);
    pixel_ortho_of(S);
    glClearColor(0.1, 0.1 * seed as f32, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    let mut rng = 0x9E37_79B9u32.wrapping_mul(seed + 1);
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 17;
        rng ^= rng << 5;
        (rng % 10_000) as f32 / 10_000.0
    };
    for pass in 0..6 {
        if pass % 2 == 1 {
            glEnable(GL_BLEND);
        } else {
            glDisable(GL_BLEND);
        }
        glBegin(GL_TRIANGLES);
        for _ in 0..3000 {
            let (x, y) = (next() * S as f32, next() * S as f32);
            for k in 0..3 {
                glColor4f(next(), next(), next(), 0.5 + 0.5 * next());
                glVertex3f(x + 12.0 * next() - 6.0 + k as f32, y + 12.0 * next() - 6.0, 0.0);
            }
        }
        glEnd();
        if pass == 2 {
            let mut px = [0u8; 4];
            // SAFETY: a 1x1 RGBA read into 4 bytes.
            unsafe { glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr() as *mut _) };
            glEnable(GL_SCISSOR_TEST);
            glScissor(40, 40, 50, 30);
            glClear(GL_COLOR_BUFFER_BIT);
            glDisable(GL_SCISSOR_TEST);
        }
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    ctx.read_image()
}

#[test]
fn contexts_on_threads_share_the_raster_threads() {
    // Each image rendered alone first, then all at once on their own threads (one process-wide
    // pool serves every context): the images must be the same bytes.
    let alone: Vec<_> = (0..4).map(busy_scene).collect();
    for img in &alone {
        let mut colors: Vec<[u8; 4]> = img.pixels().map(|p| p.0).collect();
        colors.sort_unstable();
        colors.dedup();
        assert!(colors.len() > 1000, "the scene drew too little to test anything ({} colors)", colors.len());
    }
    let together: Vec<_> = (0..4)
        .map(|s| std::thread::spawn(move || busy_scene(s)))
        .collect::<Vec<_>>()
        .into_iter()
        .map(|t| t.join().unwrap())
        .collect();
    for (s, (a, b)) in alone.iter().zip(&together).enumerate() {
        let differing = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
        println!("scene {s}: {differing} of {} pixels differ between alone and four threads at once", a.len() / 4);
        assert_eq!(differing, 0, "scene {s} depends on the other contexts");
    }
}

/// Context::new says why it refuses: sizes and buffer bits softgl does not store.
#[test]
fn context_errors_say_why() {
    use softgl::api::Error;
    let d = ContextOptions::default();
    let e = Context::new(70000, 10, d).err().expect("70000 wide refused");
    assert_eq!(e, Error::Size { width: 70000, height: 10, max: 16384 });
    assert_eq!(e.to_string(), "a 70000x10 context: width and height must be 1 to 16384");
    assert!(matches!(Context::new(0, 10, d), Err(Error::Size { .. })));
    let e = Context::new(8, 8, ContextOptions { depth_bits: 99, ..d }).err().expect("99 depth bits refused");
    assert_eq!(e.to_string(), "99 depth bits: softgl stores 0, 16, 24 or 32");
    assert!(matches!(
        Context::new(8, 8, ContextOptions { stencil_bits: 4, ..d }),
        Err(Error::Bits { what: "stencil", .. })
    ));
    assert!(matches!(
        Context::new(8, 8, ContextOptions { accum_bits: 8, ..d }),
        Err(Error::Bits { what: "accumulation", .. })
    ));
    for depth_bits in [0, 16, 24, 32] {
        assert!(Context::new(8, 8, ContextOptions { depth_bits, ..d }).is_ok(), "{depth_bits} depth bits");
    }
}

/// read_rgba and read_rgba_into give the image's bytes, top row first.
#[test]
fn read_rgba_matches_read_image() {
    let mut ctx = new_current(N, N);
    pixel_ortho();
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_triangle();
    let img: softgl::api::image::RgbaImage = ctx.read_image();
    let bytes = ctx.read_rgba();
    assert_eq!(bytes, img.as_raw().clone());
    let mut out = vec![0u8; (N * N * 4) as usize];
    ctx.read_rgba_into(&mut out).expect("right size");
    assert_eq!(out, bytes);
    assert!(ctx.read_rgba_into(&mut out[1..]).is_err(), "wrong size refused");
}
