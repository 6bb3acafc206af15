//! softgl's safe vertex arrays and buffer objects (`softgl::api::draw_arrays`, `Buffer`, ...)
//! and typed enums, from a crate with `#![forbid(unsafe_code)]`. The oracle is analytic:
//! axis-aligned rectangles with edges on pixel boundaries cover exactly the pixels whose
//! centres lie inside (the GL 1.5 3.5.1 point-sampling rule), in the rectangle's color, and
//! nothing else changes. Also: what is refused (short slices, bad sizes, out-of-range reads)
//! draws nothing; the caller's array state is as before every draw; objects are deleted on
//! drop; a display list keeps the vertices after the slice is gone.

#![forbid(unsafe_code)]

use softgl::api::{
    self, ArrayError, Arrays, Attrib, Buffer, BufferArrays, BufferAttrib, BufferTarget, BufferUsage, Capability,
    Context, ContextOptions, DisplayList, MatrixMode, Primitive,
};
use softgl::capi::*;
use softgl::gl::*;

const N: u32 = 64;
const BG: [u8; 4] = [0, 0, 0, 255];

fn context() -> Context {
    let mut ctx = Context::new(N, N, ContextOptions::default()).expect("context");
    ctx.make_current().expect("current");
    api::matrix_mode(MatrixMode::Projection);
    glLoadIdentity();
    glOrtho(0.0, N as f64, 0.0, N as f64, -1.0, 1.0);
    api::matrix_mode(MatrixMode::ModelView);
    glLoadIdentity();
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    ctx
}

/// Two triangles (6 vertices, x y) covering [x0, x1) x [y0, y1).
fn rect(x0: f32, y0: f32, x1: f32, y1: f32) -> Vec<f32> {
    vec![x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1]
}

/// Every pixel: the color of the rectangle (of `rects`) its centre lies in, else BG; prints
/// and returns the number of pixels that differ.
fn check(ctx: &mut Context, rects: &[([u32; 4], [u8; 4])], what: &str) -> usize {
    let img = ctx.read_image();
    let mut bad = 0;
    for y in 0..N {
        for x in 0..N {
            let want =
                rects.iter().find(|(r, _)| x >= r[0] && x < r[2] && y >= r[1] && y < r[3]).map_or(BG, |(_, c)| *c);
            // read_image is top row first; GL's y goes up.
            if img.get_pixel(x, N - 1 - y).0 != want {
                bad += 1;
            }
        }
    }
    println!("{what}: {} of {} pixels as computed", N * N - bad as u32, N * N);
    bad
}

#[test]
fn typed_enums_are_the_gl_values() {
    assert_eq!(Primitive::Triangles.gl(), GL_TRIANGLES);
    assert_eq!(Primitive::Polygon.gl(), GL_POLYGON);
    assert_eq!(Capability::Light(3).gl(), GL_LIGHT3);
    assert_eq!(Capability::ClipPlane(5).gl(), GL_CLIP_PLANE5);
    assert_eq!(GLenum::from(BufferTarget::ElementArray), GL_ELEMENT_ARRAY_BUFFER);
    let _ctx = context();
    assert!(!api::is_enabled(Capability::DepthTest));
    api::enable(Capability::DepthTest);
    assert!(api::is_enabled(Capability::DepthTest) && glIsEnabled(GL_DEPTH_TEST) == 1);
    api::disable(Capability::DepthTest);
    assert!(!api::is_enabled(Capability::DepthTest));
    // A light beyond GL_MAX_LIGHTS is the GL's own error, as for a C caller.
    api::enable(Capability::Light(8));
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn slices_draw_exactly_and_leave_the_array_state_alone() {
    let mut ctx = context();
    // The caller's own array state, which every draw must leave as it was.
    glEnableClientState(GL_COLOR_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glColor3f(1.0, 0.0, 0.0);
    let pos = rect(8.0, 8.0, 24.0, 40.0);
    api::draw_arrays(Primitive::Triangles, &Arrays::positions(&pos, 2), 0, 6).unwrap();
    // Per-vertex colors (all green) and 3-component positions through glDrawElements.
    let pos3: Vec<f32> =
        [[32.0, 4.0], [60.0, 4.0], [60.0, 20.0], [32.0, 20.0]].iter().flat_map(|p| [p[0], p[1], 0.0]).collect();
    let green = [0.0, 1.0, 0.0, 1.0].repeat(4);
    let quad =
        Arrays { position: Attrib::new(&pos3, 3), color: Some(Attrib::new(&green, 4)), normal: None, tex_coord: None };
    api::draw_elements(Primitive::Triangles, &quad, &[0, 1, 2, 0, 2, 3]).unwrap();
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(glIsEnabled(GL_COLOR_ARRAY), 1, "the caller's enabled color array stays enabled");
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), 0, "the draw's own vertex array is gone");
    // Still unit 1 after the draws: glClientActiveTexture's selection is restored with the
    // rest (a texcoord enable lands on unit 1, not 0).
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 0, "unit 0's array untouched");
    glDisableClientState(GL_COLOR_ARRAY);
    let bad = check(
        &mut ctx,
        &[([8, 8, 24, 40], [255, 0, 0, 255]), ([32, 4, 60, 20], [0, 255, 0, 255])],
        "draw_arrays + draw_elements from slices",
    );
    assert_eq!(bad, 0);
}

#[test]
fn refused_draws_draw_nothing() {
    let mut ctx = context();
    glColor3f(1.0, 1.0, 1.0);
    let pos = rect(0.0, 0.0, 64.0, 64.0);
    let short = Arrays::positions(&pos[..11], 2);
    assert!(matches!(
        api::draw_arrays(Primitive::Triangles, &short, 0, 6),
        Err(ArrayError::Short { attrib: "position", short: api::ShortSlice { needed: 12, got: 11 } })
    ));
    assert!(matches!(
        api::draw_arrays(Primitive::Triangles, &Arrays::positions(&pos, 1), 0, 6),
        Err(ArrayError::Size { attrib: "position", size: 1, .. })
    ));
    let colors = [1.0f32; 15];
    let a = Arrays { color: Some(Attrib::new(&colors, 3)), ..Arrays::positions(&pos, 2) };
    assert!(matches!(api::draw_arrays(Primitive::Triangles, &a, 0, 6), Err(ArrayError::Short { attrib: "color", .. })));
    // An index past the arrays' end.
    assert!(matches!(
        api::draw_elements(Primitive::Triangles, &Arrays::positions(&pos, 2), &[0, 1, 6]),
        Err(ArrayError::Short { attrib: "position", .. })
    ));
    assert!(matches!(
        api::draw_arrays(Primitive::Points, &Arrays::positions(&pos, 2), usize::MAX, 2),
        Err(ArrayError::TooLarge)
    ));
    assert_eq!(glGetError(), GL_NO_ERROR, "refused before the GL");
    // Inside glBegin/glEnd the draw is the GL's GL_INVALID_OPERATION, and the slice's pointer
    // does not stay in GL state.
    api::begin(Primitive::Points);
    api::draw_arrays(Primitive::Triangles, &Arrays::positions(&pos, 2), 0, 6).unwrap();
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), 0);
    assert_eq!(check(&mut ctx, &[], "refused draws"), 0);
}

#[test]
fn buffers_draw_exactly_check_ranges_and_delete_on_drop() {
    let mut ctx = context();
    // Interleaved x, y, r, g, b per vertex: stride 20 bytes, color at offset 8.
    let mut data = Vec::new();
    for p in rect(40.0, 30.0, 56.0, 62.0).chunks(2) {
        data.extend_from_slice(&[p[0], p[1], 0.0, 0.0, 1.0]);
    }
    let vbo = Buffer::new(BufferTarget::Array, &data, BufferUsage::StaticDraw).unwrap();
    let arrays = BufferArrays {
        position: BufferAttrib::new(&vbo, 2, 0, 20),
        color: Some(BufferAttrib::new(&vbo, 3, 8, 20)),
        normal: None,
        tex_coord: None,
    };
    api::draw_buffer_arrays(Primitive::Triangles, &arrays, 0, 6).unwrap();
    assert_eq!(glGetError(), GL_NO_ERROR);
    // A read past the store: the GL refuses the whole draw.
    api::draw_buffer_arrays(Primitive::Triangles, &arrays, 0, 7).unwrap();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // Elements from an element-array buffer: the same rectangle moved by 30 in x via a
    // second vertex buffer, indices 0..6 in u32.
    let mut moved = data.clone();
    for v in moved.chunks_mut(5) {
        v[0] -= 30.0;
        v[2] = 1.0;
        v[4] = 0.0;
    }
    let vbo2 = Buffer::new(BufferTarget::Array, &moved, BufferUsage::StaticDraw).unwrap();
    let ibo = Buffer::new(BufferTarget::ElementArray, &[0u32, 1, 2, 3, 4, 5], BufferUsage::StaticDraw).unwrap();
    let arrays2 = BufferArrays {
        position: BufferAttrib::new(&vbo2, 2, 0, 20),
        color: Some(BufferAttrib::new(&vbo2, 3, 8, 20)),
        ..arrays
    };
    api::draw_buffer_elements(Primitive::Triangles, &arrays2, &ibo, 6, 0).unwrap();
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Indices past the element store: refused.
    api::draw_buffer_elements(Primitive::Triangles, &arrays2, &ibo, 3, 16).unwrap();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // sub_data past the end: the GL's GL_INVALID_VALUE.
    vbo.sub_data(data.len() * 4 - 4, &[0.0f32, 0.0]).unwrap();
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    let bad = check(
        &mut ctx,
        &[([40, 30, 56, 62], [0, 0, 255, 255]), ([10, 30, 26, 62], [255, 0, 0, 255])],
        "buffer-object draws",
    );
    assert_eq!(bad, 0);
    let names = [vbo.name(), vbo2.name(), ibo.name()];
    assert!(names.iter().all(|&n| glIsBuffer(n) == 1));
    drop((vbo, vbo2, ibo));
    assert!(names.iter().all(|&n| glIsBuffer(n) == 0), "deleted on drop");
}

#[test]
fn a_display_list_keeps_the_vertices() {
    let mut ctx = context();
    glColor3f(1.0, 1.0, 0.0);
    let list = {
        let pos = rect(16.0, 16.0, 48.0, 32.0);
        DisplayList::compile(|| api::draw_arrays(Primitive::Triangles, &Arrays::positions(&pos, 2), 0, 6).unwrap())
        // `pos` is dropped here; the list holds its own copy (GL 1.5 5.4).
    };
    assert_eq!(check(&mut ctx, &[], "after compiling (GL_COMPILE draws nothing)"), 0);
    list.call();
    assert_eq!(check(&mut ctx, &[([16, 16, 48, 32], [255, 255, 0, 255])], "the list called"), 0);
}
