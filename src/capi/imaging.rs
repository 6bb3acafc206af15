//! ARB_imaging entry points (3.6.3): color tables, convolution filters, histogram and
//! minmax. Client images are unpacked here into RGBA groups when the command is called
//! (also while a display list is compiled: 5.4 takes the data then), and the Get commands
//! pack through the pack state here (client memory or the pack buffer). The commands that
//! define state are compiled into display lists; the proxy forms and every Get are executed
//! immediately (5.4).

use super::{read_params_f, read_params_i, with_ctx, with_ctx_list_outside, with_ctx_outside};
use crate::context::get::Value;
use crate::context::imaging::check_color_format;
use crate::context::Context;
use crate::gl::*;
use crate::pixel::imaging::{MAX_COLOR_TABLE_WIDTH, MAX_CONVOLUTION_HEIGHT, MAX_CONVOLUTION_WIDTH};
use crate::texture::upload::{client_extent, ClientImage, Group, Luminance, Packer};
use std::ffi::c_void;

/// The groups of a `w` x `h` client image at `ptr` through the unpack state, read now.
/// Some(Ok(empty)) when the sizes or format are wrong (the command reports that itself);
/// None for NULL without an unpack buffer.
///
/// # Safety
/// `ptr` is NULL, or points to the image the unpack state describes, or is an offset into
/// the bound unpack buffer.
unsafe fn unpack_groups(
    w: i32,
    h: i32,
    max: (usize, usize),
    format: GLenum,
    ty: GLenum,
    ptr: *const c_void,
) -> Option<Result<Vec<[f32; 4]>, GLenum>> {
    if w <= 0 || h <= 0 || w as usize > max.0 || h as usize > max.1 || check_color_format(format, ty).is_err() {
        return Some(Ok(Vec::new()));
    }
    with_ctx(|c| {
        let unpack = c.state().unpack;
        // SAFETY: forwarded caller contract; the reader is used within this call.
        let rd = unsafe { super::pixels::client_rect(c, w, h, format, ty, ptr, &unpack, false) };
        rd.map(|r| {
            r.map(|rd| {
                let mut v = Vec::with_capacity(w as usize * h as usize);
                for y in 0..h as usize {
                    for x in 0..w as usize {
                        v.push(rd.rgba(x, y));
                    }
                }
                v
            })
        })
    })
}

fn as_groups(g: &Option<Result<Vec<[f32; 4]>, GLenum>>) -> crate::context::imaging::Groups<'_> {
    g.as_ref().map(|r| r.as_ref().map(|v| v.as_slice()).map_err(|e| *e))
}

/// The largest value of each component of `ty` at the places of `format` (a histogram's
/// counts saturate there; float types hold any count).
fn count_max(format: GLenum, ty: GLenum) -> [f64; 4] {
    let per = |m: f64| [m; 4];
    match ty {
        GL_UNSIGNED_BYTE => per(255.0),
        GL_BYTE => per(127.0),
        GL_UNSIGNED_SHORT => per(65535.0),
        GL_SHORT => per(32767.0),
        GL_UNSIGNED_INT => per(4294967295.0),
        GL_INT => per(2147483647.0),
        GL_FLOAT => per(f64::INFINITY),
        _ => {
            // Packed types: field widths in component order (the REV forms order the same).
            let widths: [u32; 4] = match ty {
                GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV => [3, 3, 2, 0],
                GL_UNSIGNED_SHORT_5_6_5 | GL_UNSIGNED_SHORT_5_6_5_REV => [5, 6, 5, 0],
                GL_UNSIGNED_SHORT_4_4_4_4 | GL_UNSIGNED_SHORT_4_4_4_4_REV => [4; 4],
                GL_UNSIGNED_SHORT_5_5_5_1 | GL_UNSIGNED_SHORT_1_5_5_5_REV => [5, 5, 5, 1],
                GL_UNSIGNED_INT_8_8_8_8 | GL_UNSIGNED_INT_8_8_8_8_REV => [8; 4],
                _ => [10, 10, 10, 2],
            };
            let order: [usize; 4] = match format {
                GL_BGRA | GL_BGR => [2, 1, 0, 3],
                GL_ABGR_EXT => [3, 2, 1, 0],
                _ => [0, 1, 2, 3],
            };
            let mut m = [1.0; 4];
            for (pos, &ch) in order.iter().enumerate() {
                m[ch] = ((1u64 << widths[pos].max(1)) - 1) as f64;
            }
            m
        }
    }
}

/// Pack `w` x `h` groups through the pack state to `ptr` (6.1.4: as glGetTexImage, no pixel
/// transfer; luminance from R).
///
/// # Safety
/// `ptr` is NULL, or has room for the image the pack state describes, or is an offset into
/// the bound pack buffer.
unsafe fn pack_groups(
    c: &mut Context,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    ptr: *mut c_void,
    group: impl Fn(usize) -> Group,
) {
    if w == 0 || h == 0 {
        return;
    }
    let ci = ClientImage { dims: 2, width: w as i32, height: h as i32, depth: 1, format, ty };
    let pack = c.state().pack;
    let n = match client_extent(&ci, &pack) {
        Ok(n) => n,
        Err(e) => return c.set_error(e),
    };
    let dst = match super::pbo::pack_ptr(&mut c.buffers, &pack, ptr, n) {
        Ok(p) => p,
        Err(e) => return c.set_error(e),
    };
    if dst.is_null() {
        return;
    }
    // SAFETY: the pack state describes n bytes at `dst`, which the application provides (the
    // Get command's contract), or `pack_ptr` checked them in the pack buffer.
    let dst = unsafe { std::slice::from_raw_parts_mut(dst, n) };
    let pack = super::pbo::resolved(&pack);
    let packer = match Packer::new(&ci, &pack, Luminance::Red) {
        Ok(p) => p,
        Err(e) => return c.set_error(e),
    };
    for j in 0..h {
        for i in 0..w {
            packer.put(dst, packer.offset(i, j, 0), &group(j * w + i));
        }
    }
}

fn color_group(v: [f32; 4]) -> Group {
    v.map(|x| (x as f64, 1.0))
}

/// Write a parameter query's values (no-op for NULL or None).
unsafe fn store_f(out: *mut GLfloat, v: Option<Value>) {
    if let (false, Some(v)) = (out.is_null(), v) {
        for (i, x) in v.as_f64().iter().enumerate() {
            // SAFETY: the caller provides room for every value of the parameter.
            unsafe { out.add(i).write_unaligned(*x as f32) };
        }
    }
}

unsafe fn store_i(out: *mut GLint, v: Option<Value>) {
    if let (false, Some(v)) = (out.is_null(), v) {
        for (i, x) in v.as_i32().iter().enumerate() {
            // SAFETY: the caller provides room for every value of the parameter.
            unsafe { out.add(i).write_unaligned(*x) };
        }
    }
}

// ------------------------------------------------------------------- color tables

/// Proxy targets are executed immediately, never compiled (5.4).
fn is_proxy_table(target: GLenum) -> bool {
    matches!(
        target,
        GL_PROXY_COLOR_TABLE | GL_PROXY_POST_CONVOLUTION_COLOR_TABLE | GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE
    )
}

#[no_mangle]
pub unsafe extern "C" fn glColorTable(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    table: *const c_void,
) {
    if is_proxy_table(target) {
        return with_ctx_outside(|c| c.color_table(target, internalformat, width, format, ty, None));
    }
    // SAFETY: forwarded caller contract.
    let g = unsafe { unpack_groups(width, 1, (MAX_COLOR_TABLE_WIDTH, 1), format, ty, table) };
    with_ctx_list_outside(move |c| c.color_table(target, internalformat, width, format, ty, as_groups(&g)))
}

#[no_mangle]
pub unsafe extern "C" fn glColorSubTable(
    target: GLenum,
    start: GLsizei,
    count: GLsizei,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
) {
    // SAFETY: forwarded caller contract.
    let g = unsafe { unpack_groups(count, 1, (MAX_COLOR_TABLE_WIDTH, 1), format, ty, data) };
    with_ctx_list_outside(move |c| c.color_sub_table(target, start, count, format, ty, as_groups(&g)))
}

#[no_mangle]
pub extern "C" fn glCopyColorTable(target: GLenum, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei) {
    with_ctx_list_outside(move |c| c.copy_color_table(target, internalformat, x, y, width))
}

#[no_mangle]
pub extern "C" fn glCopyColorSubTable(target: GLenum, start: GLsizei, x: GLint, y: GLint, width: GLsizei) {
    with_ctx_list_outside(move |c| c.copy_color_sub_table(target, start, x, y, width))
}

#[no_mangle]
pub unsafe extern "C" fn glColorTableParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract (four values).
    let Some(v) = (unsafe { read_params_f(params, 4) }) else { return };
    with_ctx_list_outside(move |c| c.color_table_parameter(target, pname, v))
}

#[no_mangle]
pub unsafe extern "C" fn glColorTableParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract (four values, converted as plain numbers).
    let Some(v) = (unsafe { read_params_i(params, 4, false) }) else { return };
    with_ctx_list_outside(move |c| c.color_table_parameter(target, pname, v))
}

#[no_mangle]
pub unsafe extern "C" fn glGetColorTable(target: GLenum, format: GLenum, ty: GLenum, table: *mut c_void) {
    with_ctx_outside(|c| {
        let Some(px) = c.get_color_table(target, format, ty) else { return };
        // SAFETY: forwarded caller contract.
        unsafe { pack_groups(c, px.len(), 1, format, ty, table, |i| color_group(px[i])) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetColorTableParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let v = with_ctx_outside(|c| c.get_color_table_parameter(target, pname));
    // SAFETY: forwarded caller contract.
    unsafe { store_f(params, v) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetColorTableParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_ctx_outside(|c| c.get_color_table_parameter(target, pname));
    // SAFETY: forwarded caller contract.
    unsafe { store_i(params, v) }
}

// ------------------------------------------------------------------- convolution

#[no_mangle]
pub unsafe extern "C" fn glConvolutionFilter1D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    image: *const c_void,
) {
    // SAFETY: forwarded caller contract.
    let g = unsafe { unpack_groups(width, 1, (MAX_CONVOLUTION_WIDTH, 1), format, ty, image) };
    with_ctx_list_outside(move |c| {
        if target != GL_CONVOLUTION_1D {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.convolution_filter(target, internalformat, width, 1, format, ty, as_groups(&g))
    })
}

#[no_mangle]
pub unsafe extern "C" fn glConvolutionFilter2D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    image: *const c_void,
) {
    let max = (MAX_CONVOLUTION_WIDTH, MAX_CONVOLUTION_HEIGHT);
    // SAFETY: forwarded caller contract.
    let g = unsafe { unpack_groups(width, height, max, format, ty, image) };
    with_ctx_list_outside(move |c| {
        if target != GL_CONVOLUTION_2D {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.convolution_filter(target, internalformat, width, height, format, ty, as_groups(&g))
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glSeparableFilter2D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    row: *const c_void,
    column: *const c_void,
) {
    // SAFETY: forwarded caller contract (a row of width groups, a column of height).
    let (r, col) = unsafe {
        (
            unpack_groups(width, 1, (MAX_CONVOLUTION_WIDTH, 1), format, ty, row),
            unpack_groups(height, 1, (MAX_CONVOLUTION_HEIGHT, 1), format, ty, column),
        )
    };
    let g = match (r, col) {
        (Some(Err(e)), _) | (_, Some(Err(e))) => Some(Err(e)),
        (Some(Ok(mut a)), Some(Ok(b))) => {
            a.extend_from_slice(&b);
            Some(Ok(a))
        }
        _ => None,
    };
    with_ctx_list_outside(move |c| {
        if target != GL_SEPARABLE_2D {
            return c.set_error(GL_INVALID_ENUM);
        }
        c.convolution_filter(target, internalformat, width, height, format, ty, as_groups(&g))
    })
}

#[no_mangle]
pub extern "C" fn glCopyConvolutionFilter1D(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    with_ctx_list_outside(move |c| c.copy_convolution_filter(false, target, internalformat, x, y, width, 1))
}

#[no_mangle]
pub extern "C" fn glCopyConvolutionFilter2D(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    with_ctx_list_outside(move |c| c.copy_convolution_filter(true, target, internalformat, x, y, width, height))
}

#[no_mangle]
pub extern "C" fn glConvolutionParameterf(target: GLenum, pname: GLenum, params: GLfloat) {
    let v = [params as f64, 0.0, 0.0, 0.0];
    with_ctx_list_outside(move |c| c.convolution_parameter(target, pname, v, false, false))
}

#[no_mangle]
pub extern "C" fn glConvolutionParameteri(target: GLenum, pname: GLenum, params: GLint) {
    let v = [params as f64, 0.0, 0.0, 0.0];
    with_ctx_list_outside(move |c| c.convolution_parameter(target, pname, v, false, true))
}

#[no_mangle]
pub unsafe extern "C" fn glConvolutionParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    let n = if pname == GL_CONVOLUTION_BORDER_MODE { 1 } else { 4 };
    // SAFETY: forwarded caller contract (one value for the mode, four for the others).
    let Some(v) = (unsafe { read_params_f(params, n) }) else { return };
    let v = v.map(f64::from);
    with_ctx_list_outside(move |c| c.convolution_parameter(target, pname, v, true, false))
}

#[no_mangle]
pub unsafe extern "C" fn glConvolutionParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    if params.is_null() {
        return;
    }
    let n = if pname == GL_CONVOLUTION_BORDER_MODE { 1 } else { 4 };
    let mut v = [0f64; 4];
    for (i, x) in v.iter_mut().enumerate().take(n) {
        // SAFETY: forwarded caller contract (n values at a non-null pointer).
        *x = unsafe { params.add(i).read_unaligned() } as f64;
    }
    with_ctx_list_outside(move |c| c.convolution_parameter(target, pname, v, true, true))
}

#[no_mangle]
pub unsafe extern "C" fn glGetConvolutionFilter(target: GLenum, format: GLenum, ty: GLenum, image: *mut c_void) {
    with_ctx_outside(|c| {
        let Some((w, h, px)) = c.get_convolution_filter(target, format, ty, false) else { return };
        // SAFETY: forwarded caller contract.
        unsafe { pack_groups(c, w, h, format, ty, image, |i| color_group(px[i])) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetSeparableFilter(
    target: GLenum,
    format: GLenum,
    ty: GLenum,
    row: *mut c_void,
    column: *mut c_void,
    span: *mut c_void,
) {
    // `span` is unused (3.6.3: "reserved for future use").
    let _ = span;
    with_ctx_outside(|c| {
        let Some((w, h, px)) = c.get_convolution_filter(target, format, ty, true) else { return };
        // SAFETY: forwarded caller contract: the row of w groups, the column of h.
        unsafe {
            pack_groups(c, w, 1, format, ty, row, |i| color_group(px[i]));
            pack_groups(c, h, 1, format, ty, column, |i| color_group(px[w + i]));
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetConvolutionParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let v = with_ctx_outside(|c| c.get_convolution_parameter(target, pname, false));
    // SAFETY: forwarded caller contract.
    unsafe { store_f(params, v) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetConvolutionParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_ctx_outside(|c| c.get_convolution_parameter(target, pname, true));
    // SAFETY: forwarded caller contract.
    unsafe { store_i(params, v) }
}

// ------------------------------------------------------------------- histogram, minmax

#[no_mangle]
pub extern "C" fn glHistogram(target: GLenum, width: GLsizei, internalformat: GLenum, sink: GLboolean) {
    let f = move |c: &mut Context| c.histogram(target, width, internalformat, sink != 0);
    if target == GL_PROXY_HISTOGRAM {
        return with_ctx_outside(f);
    }
    with_ctx_list_outside(f)
}

#[no_mangle]
pub extern "C" fn glResetHistogram(target: GLenum) {
    with_ctx_list_outside(move |c| c.reset_histogram(target))
}

#[no_mangle]
pub unsafe extern "C" fn glGetHistogram(
    target: GLenum,
    reset: GLboolean,
    format: GLenum,
    ty: GLenum,
    values: *mut c_void,
) {
    with_ctx_outside(|c| {
        let Some(counts) = c.get_histogram(target, reset != 0, format, ty) else { return };
        let m = count_max(format, ty);
        // Counts are not normalized: an integer type holds the count itself, saturated at
        // the type's largest value; a float type the count.
        let g = |i: usize| -> Group {
            std::array::from_fn(|k| {
                let n = counts[i][k] as f64;
                if m[k].is_infinite() {
                    (n, 1.0)
                } else {
                    (n.min(m[k]), m[k])
                }
            })
        };
        // SAFETY: forwarded caller contract.
        unsafe { pack_groups(c, counts.len(), 1, format, ty, values, g) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetHistogramParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let v = with_ctx_outside(|c| c.get_histogram_parameter(target, pname));
    // SAFETY: forwarded caller contract.
    unsafe { store_f(params, v) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetHistogramParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_ctx_outside(|c| c.get_histogram_parameter(target, pname));
    // SAFETY: forwarded caller contract.
    unsafe { store_i(params, v) }
}

#[no_mangle]
pub extern "C" fn glMinmax(target: GLenum, internalformat: GLenum, sink: GLboolean) {
    with_ctx_list_outside(move |c| c.minmax(target, internalformat, sink != 0))
}

#[no_mangle]
pub extern "C" fn glResetMinmax(target: GLenum) {
    with_ctx_list_outside(move |c| c.reset_minmax(target))
}

#[no_mangle]
pub unsafe extern "C" fn glGetMinmax(
    target: GLenum,
    reset: GLboolean,
    format: GLenum,
    ty: GLenum,
    values: *mut c_void,
) {
    with_ctx_outside(|c| {
        let Some(mm) = c.get_minmax(target, reset != 0, format, ty) else { return };
        // SAFETY: forwarded caller contract (two groups: minimum, maximum).
        unsafe { pack_groups(c, 2, 1, format, ty, values, |i| color_group(mm[i])) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetMinmaxParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let v = with_ctx_outside(|c| c.get_minmax_parameter(target, pname));
    // SAFETY: forwarded caller contract.
    unsafe { store_f(params, v) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMinmaxParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_ctx_outside(|c| c.get_minmax_parameter(target, pname));
    // SAFETY: forwarded caller contract.
    unsafe { store_i(params, v) }
}
