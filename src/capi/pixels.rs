//! Raster position, pixel rectangles and bitmaps (2.13, 3.6, 3.7, 4.3): glRasterPos and
//! glWindowPos cores (the typed variants are generated in `attrib_gen.rs`), glPixelZoom,
//! glPixelTransfer, glPixelMap, glGetPixelMap, glBitmap, glDrawPixels and glCopyPixels.

use super::with_ctx_list_outside;
use crate::gl::*;

/// glRasterPos{2,3,4}{s,i,f,d}[v].
pub(crate) fn raster_pos(x: f32, y: f32, z: f32, w: f32) {
    with_ctx_list_outside(move |c| c.raster_pos([x, y, z, w]))
}

/// glWindowPos{2,3}{s,i,f,d}[v] (GL 1.4).
pub(crate) fn window_pos(x: f32, y: f32, z: f32) {
    with_ctx_list_outside(move |c| c.window_pos(x, y, z))
}

#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    with_ctx_list_outside(move |c| c.state.pixel.zoom = [xfactor, yfactor])
}

#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    with_ctx_list_outside(move |c| c.pixel_transfer(pname, param))
}

#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    with_ctx_list_outside(move |c| c.pixel_transfer(pname, param as f32))
}

use super::with_ctx_outside;
use crate::pixel::transfer::{map_holds_index, map_index, MAX_PIXEL_MAP_TABLE};
use crate::texture::upload::rect::{self, RectReader};
use std::ffi::c_void;

/// The client rectangle a glBitmap/glDrawPixels call describes, through the unpack state
/// `unpack`: in place for a command executed now (only the pixels that reach the window are
/// read), or, with `copy`, a copy for a display list (5.4 unpacks pixel data at compile time;
/// GL_OUT_OF_MEMORY when there is no room for it). None for a NULL pointer; an error for a
/// format/type/size the unpack state cannot describe.
///
/// # Safety
/// `pixels` is NULL or points to the image the unpack state describes, alive while a
/// borrowed reader is used.
unsafe fn client_rect<'a>(
    w: i32,
    h: i32,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
    unpack: &crate::pixel::PixelStore,
    copy: bool,
) -> Option<Result<RectReader<'a>, GLenum>> {
    if pixels.is_null() {
        return None;
    }
    Some(rect::extent(w, h, format, ty, unpack).and_then(|n| {
        // SAFETY: the unpack state describes an image of n bytes at `pixels`, which the
        // application provides (glDrawPixels/glBitmap contract).
        let bytes: &'a [u8] = unsafe { std::slice::from_raw_parts(pixels as *const u8, n) };
        if !copy {
            return RectReader::new(bytes, w, h, format, ty, unpack);
        }
        let mut v = Vec::new();
        v.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
        v.extend_from_slice(bytes);
        RectReader::new(v, w, h, format, ty, unpack)
    }))
}

/// Whether a display list is being compiled (client data is then copied now, 5.4).
fn compiling() -> bool {
    super::with_ctx(|c| c.lists.compiling.is_some())
}

#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    let has = width > 0 && height > 0;
    if !compiling() {
        return with_ctx_outside(|c| {
            c.state_command();
            // SAFETY: forwarded caller contract; read during this call.
            let bits = if has {
                unsafe { client_rect(width, height, GL_COLOR_INDEX, GL_BITMAP, bitmap.cast(), &c.state.unpack, false) }
            } else {
                None
            };
            match bits {
                Some(Err(GL_OUT_OF_MEMORY)) => c.set_error(GL_OUT_OF_MEMORY),
                bits => c.bitmap(width, height, xorig, yorig, xmove, ymove, bits.and_then(|r| r.ok()).as_ref()),
            }
        });
    }
    let unpack = super::with_ctx(|c| c.state.unpack);
    // SAFETY: forwarded caller contract.
    let bits = if has {
        unsafe { client_rect(width, height, GL_COLOR_INDEX, GL_BITMAP, bitmap.cast(), &unpack, true) }
    } else {
        None
    };
    with_ctx_list_outside(move |c| match &bits {
        Some(Err(GL_OUT_OF_MEMORY)) => c.set_error(GL_OUT_OF_MEMORY),
        bits => c.bitmap(width, height, xorig, yorig, xmove, ymove, bits.as_ref().and_then(|r| r.as_ref().ok())),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    let valid = width > 0 && height > 0 && rect::check(format, ty).is_ok();
    if !compiling() {
        return with_ctx_outside(|c| {
            c.state_command();
            // SAFETY: forwarded caller contract; read during this call.
            let src = if valid {
                unsafe { client_rect(width, height, format, ty, pixels, &c.state.unpack, false) }
            } else {
                None
            };
            let pixels = src.as_ref().map(|r| r.as_ref().map_err(|e| *e));
            c.draw_pixels_ref(width, height, format, ty, pixels)
        });
    }
    let unpack = super::with_ctx(|c| c.state.unpack);
    // SAFETY: forwarded caller contract.
    let src = if valid { unsafe { client_rect(width, height, format, ty, pixels, &unpack, true) } } else { None };
    with_ctx_list_outside(move |c| {
        // A compiled list may run several times: each run reads the same copy.
        let pixels = src.as_ref().map(|r| r.as_ref().map_err(|e| *e));
        c.draw_pixels_ref(width, height, format, ty, pixels)
    })
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, ty: GLenum) {
    with_ctx_list_outside(move |c| c.copy_pixels(x, y, width, height, ty))
}

/// glPixelMap*: copy `mapsize` values converted to the stored form (index maps hold integer
/// values, color maps components clamped to [0, 1]).
fn pixel_map(map: GLenum, mapsize: GLsizei, read: impl Fn(usize, bool) -> f32) {
    let values: Option<Vec<f32>> = (1..=MAX_PIXEL_MAP_TABLE as GLsizei).contains(&mapsize).then(|| {
        let index = map_index(map).is_some_and(map_holds_index);
        (0..mapsize as usize).map(|i| read(i, index)).collect()
    });
    with_ctx_list_outside(move |c| match &values {
        Some(v) => c.pixel_map(map, v.clone()),
        None if map_index(map).is_none() => c.set_error(GL_INVALID_ENUM),
        None => c.set_error(GL_INVALID_VALUE),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    if values.is_null() {
        return;
    }
    pixel_map(map, mapsize, |i, index| {
        // SAFETY: the application passes `mapsize` values (glPixelMap contract); i < mapsize.
        let v = unsafe { values.add(i).read_unaligned() };
        if index {
            v
        } else {
            v.max(0.0).min(1.0)
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    if values.is_null() {
        return;
    }
    pixel_map(map, mapsize, |i, index| {
        // SAFETY: as in glPixelMapfv.
        let v = unsafe { values.add(i).read_unaligned() };
        if index {
            v as f32
        } else {
            (v as f64 / 4294967295.0) as f32
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    if values.is_null() {
        return;
    }
    pixel_map(map, mapsize, |i, index| {
        // SAFETY: as in glPixelMapfv.
        let v = unsafe { values.add(i).read_unaligned() };
        if index {
            v as f32
        } else {
            v as f32 / 65535.0
        }
    })
}

/// glGetPixelMap*: write each entry converted by `put(i, value, index map)`.
fn get_pixel_map(map: GLenum, mut put: impl FnMut(usize, f32, bool)) {
    with_ctx_outside(|c| {
        let Some(i) = map_index(map) else { return c.set_error(GL_INVALID_ENUM) };
        for (k, &v) in c.state.pixel.maps[i].iter().enumerate() {
            put(k, v, map_holds_index(i));
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    if values.is_null() {
        return;
    }
    // SAFETY: the application provides room for GL_PIXEL_MAP_*_SIZE values.
    get_pixel_map(map, |k, v, _| unsafe { values.add(k).write_unaligned(v) })
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    if values.is_null() {
        return;
    }
    get_pixel_map(map, |k, v, index| {
        let x = if index { v as u32 } else { (v as f64 * 4294967295.0).round() as u32 };
        // SAFETY: as in glGetPixelMapfv.
        unsafe { values.add(k).write_unaligned(x) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    if values.is_null() {
        return;
    }
    get_pixel_map(map, |k, v, index| {
        let x = if index { v as u16 } else { (v * 65535.0).round() as u16 };
        // SAFETY: as in glGetPixelMapfv.
        unsafe { values.add(k).write_unaligned(x) }
    })
}
