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
    with_ctx_list_outside(move |c| c.pixel_mut().zoom = [xfactor, yfactor])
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
use std::borrow::Cow;
use std::ffi::c_void;

/// The client rectangle a glBitmap/glDrawPixels call describes, through the unpack state
/// `unpack`: in place for a command executed now (only the pixels that reach the window are
/// read), or, with `copy`, a copy for a display list (5.4 unpacks pixel data at compile time;
/// GL_OUT_OF_MEMORY when there is no room for it); from the unpack buffer when one is bound
/// (ARB_pixel_buffer_object: its errors are GL_INVALID_OPERATION). None for a NULL pointer
/// without a buffer; an error for a format/type/size the unpack state cannot describe.
///
/// # Safety
/// `pixels` is NULL or points to the image the unpack state describes, alive while a
/// borrowed reader is used; or it is an offset into the bound unpack buffer.
#[allow(clippy::too_many_arguments)]
unsafe fn client_rect<'a>(
    c: &crate::context::Context,
    w: i32,
    h: i32,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
    unpack: &crate::pixel::PixelStore,
    copy: bool,
) -> Option<Result<RectReader<'a>, GLenum>> {
    if !super::pbo::has_data(unpack, pixels) {
        return None;
    }
    Some(rect::extent(w, h, format, ty, unpack).and_then(|n| {
        // SAFETY: the unpack state describes an image of n bytes at `pixels`, which the
        // application provides (glDrawPixels/glBitmap contract), or `pixels` is an offset.
        let bytes = unsafe { super::pbo::unpack_bytes(c, unpack, pixels, n) }?.ok_or(GL_INVALID_OPERATION)?;
        let unpack = super::pbo::resolved(unpack);
        match bytes {
            Cow::Borrowed(b) if copy => {
                let mut v = Vec::new();
                v.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
                v.extend_from_slice(b);
                RectReader::new(v, w, h, format, ty, &unpack)
            }
            bytes => RectReader::new(bytes, w, h, format, ty, &unpack),
        }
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
            let unpack = c.state().unpack;
            let bits = if has {
                unsafe { client_rect(c, width, height, GL_COLOR_INDEX, GL_BITMAP, bitmap.cast(), &unpack, false) }
            } else {
                None
            };
            match bits {
                // Out of memory, or a pixel unpack buffer error (mapped, too small).
                Some(Err(e @ (GL_OUT_OF_MEMORY | GL_INVALID_OPERATION))) => c.set_error(e),
                bits => c.bitmap(width, height, xorig, yorig, xmove, ymove, bits.and_then(|r| r.ok()).as_ref()),
            }
        });
    }
    // SAFETY: forwarded caller contract.
    let bits = if has {
        super::with_ctx(|c| unsafe {
            let unpack = c.state().unpack;
            client_rect(c, width, height, GL_COLOR_INDEX, GL_BITMAP, bitmap.cast(), &unpack, true)
        })
    } else {
        None
    };
    with_ctx_list_outside(move |c| match &bits {
        Some(Err(e @ (GL_OUT_OF_MEMORY | GL_INVALID_OPERATION))) => c.set_error(*e),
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
            let unpack = c.state().unpack;
            let src =
                if valid { unsafe { client_rect(c, width, height, format, ty, pixels, &unpack, false) } } else { None };
            let pixels = src.as_ref().map(|r| r.as_ref().map_err(|e| *e));
            c.draw_pixels_ref(width, height, format, ty, pixels)
        });
    }
    // SAFETY: forwarded caller contract.
    let src = if valid {
        super::with_ctx(|c| unsafe {
            let unpack = c.state().unpack;
            client_rect(c, width, height, format, ty, pixels, &unpack, true)
        })
    } else {
        None
    };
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

/// glPixelMap*: copy `mapsize` values of type `T` at `values` (client memory, or an offset
/// into the unpack buffer: ARB_pixel_buffer_object) converted to the stored form by `conv`
/// (index maps hold integer values, color maps components clamped to [0, 1]).
///
/// # Safety
/// `values` is NULL or points to `mapsize` values, or is an offset into the unpack buffer.
unsafe fn pixel_map<T: Copy>(map: GLenum, mapsize: GLsizei, values: *const T, conv: impl Fn(T, bool) -> f32) {
    let size_ok = (1..=MAX_PIXEL_MAP_TABLE as GLsizei).contains(&mapsize);
    let index = map_index(map).is_some_and(map_holds_index);
    // The values, read now (also while a list is compiled, 5.4); None: nothing to do.
    let got: Option<Result<Vec<f32>, GLenum>> = if !size_ok || map_index(map).is_none() {
        Some(Ok(Vec::new()))
    } else {
        super::with_ctx(|c| {
            let unpack = c.state().unpack;
            let n = mapsize as usize * std::mem::size_of::<T>();
            let read = || -> Result<Option<Vec<f32>>, GLenum> {
                super::pbo::check_aligned(&unpack, values.cast(), std::mem::size_of::<T>())?;
                // SAFETY: forwarded caller contract (`mapsize` values of T, or an offset).
                let Some(bytes) = (unsafe { super::pbo::unpack_bytes(c, &unpack, values.cast(), n) })? else {
                    return Ok(None);
                };
                Ok(Some(
                    (0..mapsize as usize)
                        // SAFETY: `bytes` holds `mapsize` values of T; i < mapsize.
                        .map(|i| conv(unsafe { (bytes.as_ptr() as *const T).add(i).read_unaligned() }, index))
                        .collect(),
                ))
            };
            read().transpose()
        })
    };
    let Some(got) = got else { return };
    with_ctx_list_outside(move |c| match &got {
        _ if map_index(map).is_none() => c.set_error(GL_INVALID_ENUM),
        _ if !size_ok => c.set_error(GL_INVALID_VALUE),
        Ok(v) => c.pixel_map(map, v.clone()),
        Err(e) => c.set_error(*e),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { pixel_map(map, mapsize, values, |v, index| if index { v } else { v.max(0.0).min(1.0) }) }
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        pixel_map(map, mapsize, values, |v, index| if index { v as f32 } else { (v as f64 / 4294967295.0) as f32 })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    // SAFETY: forwarded caller contract.
    unsafe { pixel_map(map, mapsize, values, |v, index| if index { v as f32 } else { v as f32 / 65535.0 }) }
}

/// glGetPixelMap*: write each entry of type `T` converted by `conv(value, index map)` at
/// `values` (client memory, or an offset into the pack buffer: ARB_pixel_buffer_object).
///
/// # Safety
/// `values` is NULL or has room for GL_PIXEL_MAP_*_SIZE values, or is an offset into the
/// pack buffer.
unsafe fn get_pixel_map<T: Copy>(map: GLenum, values: *mut T, conv: impl Fn(f32, bool) -> T) {
    with_ctx_outside(|c| {
        let Some(i) = map_index(map) else { return c.set_error(GL_INVALID_ENUM) };
        let pack = c.state().pack;
        if let Err(e) = super::pbo::check_aligned(&pack, values.cast(), std::mem::size_of::<T>()) {
            return c.set_error(e);
        }
        let n = c.state().pixel.maps[i].len();
        let write = |c: &mut crate::context::Context, dst: *mut u8| {
            for (k, &v) in c.state().pixel.maps[i].iter().enumerate() {
                // SAFETY: `dst` has room for the n values (caller contract, or checked
                // against the pack buffer by `with_pack_dest`).
                unsafe { (dst as *mut T).add(k).write_unaligned(conv(v, map_holds_index(i))) }
            }
        };
        // SAFETY: forwarded caller contract; `write` writes n values of T.
        if let Err(e) =
            unsafe { super::pbo::with_pack_dest(c, &pack, values.cast(), n * std::mem::size_of::<T>(), write) }
        {
            c.set_error(e);
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { get_pixel_map(map, values, |v, _| v) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_pixel_map(map, values, |v, index| if index { v as u32 } else { (v as f64 * 4294967295.0).round() as u32 })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    // SAFETY: forwarded caller contract.
    unsafe { get_pixel_map(map, values, |v, index| if index { v as u16 } else { (v * 65535.0).round() as u16 }) }
}
