//! Entry points for point, line and polygon rasterization state (3.3-3.5), edge flags and
//! glRect.

use super::{read_params_f, read_params_i, with_ctx, with_ctx_list_outside, with_ctx_outside};
use crate::context::list::{Block, Op};
use crate::gl::*;

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    with_ctx_list_outside(move |c| {
        if !(size > 0.0) {
            return c.set_error(GL_INVALID_VALUE);
        }
        c.point_mut().size = size;
    })
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    with_ctx_list_outside(move |c| {
        if !(width > 0.0) {
            return c.set_error(GL_INVALID_VALUE);
        }
        c.line_mut().width = width;
    })
}

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    with_ctx_list_outside(move |c| {
        // 3.4.2: the factor is clamped to [1, 256].
        c.line_mut().stipple_factor = factor.clamp(1, 256);
        c.line_mut().stipple_pattern = pattern;
    })
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    with_ctx_list_outside(move |c| {
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return c.set_error(GL_INVALID_ENUM);
        }
        match face {
            GL_FRONT => c.polygon_mut().mode[0] = mode,
            GL_BACK => c.polygon_mut().mode[1] = mode,
            GL_FRONT_AND_BACK => c.polygon_mut().mode = [mode, mode],
            _ => c.set_error(GL_INVALID_ENUM),
        }
    })
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    with_ctx_list_outside(move |c| {
        c.polygon_mut().offset_factor = factor;
        c.polygon_mut().offset_units = units;
    })
}

/// The bytes of a 32x32 stipple bitmap laid out by `st` (3.6.4: rows of ROW_LENGTH or 32
/// bits, padded to ALIGNMENT, after SKIP_ROWS rows and SKIP_PIXELS bits): (row stride, bytes
/// from the pointer to the end of the last row's last bit).
fn stipple_layout(st: &crate::pixel::PixelStore) -> (usize, usize) {
    let row_len = if st.row_length > 0 { st.row_length as usize } else { 32 };
    let a = st.alignment.max(1) as usize;
    let stride = row_len.div_ceil(8).div_ceil(a) * a;
    let (skip_rows, skip_pixels) = (st.skip_rows.max(0) as usize, st.skip_pixels.max(0) as usize);
    (stride, (skip_rows + 31) * stride + (skip_pixels + 31) / 8 + 1)
}

/// Read a 32x32 stipple through the unpack state as a bitmap (3.6.4: LSB_FIRST and row
/// alignment apply; rows are 4 bytes), from client memory or the unpack buffer
/// (ARB_pixel_buffer_object).
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    // Unpacked when specified, so a display list holds the pattern (5.4).
    let got = with_ctx(|c| {
        let u = c.state().unpack;
        let (stride, n) = stipple_layout(&u);
        // SAFETY: a polygon stipple is a 32x32 bitmap laid out by the unpack state; the caller
        // provides it (the GL contract for glPolygonStipple), or `mask` is a buffer offset.
        let bytes = match unsafe { super::pbo::unpack_bytes(c, &u, mask.cast(), n) } {
            Ok(Some(b)) => b,
            Ok(None) => return None,
            Err(e) => return Some(Err(e)),
        };
        let mut pat = [0u32; 32];
        for (y, row) in pat.iter_mut().enumerate() {
            for x in 0..32usize {
                let bitpos = u.skip_pixels.max(0) as usize + x;
                let byte = bytes[(u.skip_rows.max(0) as usize + y) * stride + bitpos / 8];
                let b = bitpos % 8;
                let set = if u.lsb_first { byte >> b & 1 } else { byte >> (7 - b) & 1 };
                *row |= (set as u32) << x;
            }
        }
        Some(Ok(pat))
    });
    let Some(got) = got else { return };
    with_ctx_list_outside(move |c| match got {
        Ok(pat) => {
            *c.polygon_stipple_mut() = pat;
        }
        Err(e) => c.set_error(e),
    })
}

/// glGetPolygonStipple into client memory or the pack buffer (ARB_pixel_buffer_object).
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    with_ctx_outside(|c| {
        c.flush_raster();
        let p = c.state().pack;
        let (stride, n) = stipple_layout(&p);
        let write = |c: &mut crate::context::Context, dst: *mut u8| {
            for (y, row) in c.state().polygon_stipple.iter().enumerate() {
                for x in 0..32usize {
                    let bitpos = p.skip_pixels.max(0) as usize + x;
                    let off = (p.skip_rows.max(0) as usize + y) * stride + bitpos / 8;
                    let b = bitpos % 8;
                    let bit = if p.lsb_first { 1u8 << b } else { 0x80u8 >> b };
                    // SAFETY: off < n, and `dst` has room for n bytes (the caller's 32x32
                    // bitmap laid out by the pack state, or checked against the pack buffer).
                    unsafe {
                        let q = dst.add(off);
                        if row >> x & 1 != 0 {
                            *q |= bit;
                        } else {
                            *q &= !bit;
                        }
                    }
                }
            }
        };
        // SAFETY: forwarded caller contract; `write` stays within n bytes.
        if let Err(e) = unsafe { super::pbo::with_pack_dest(c, &p, mask.cast(), n, write) } {
            c.set_error(e);
        }
    })
}

#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    super::immediate::edge_flag(flag != 0)
}

#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    if !flag.is_null() {
        // SAFETY: one value at a non-null pointer.
        glEdgeFlag(unsafe { *flag })
    }
}

fn rect(x1: f32, y1: f32, x2: f32, y2: f32) {
    // 2.10: glRect draws what glBegin(GL_POLYGON) with the four corners, counter-clockwise
    // from (x1, y1) when x1 < x2 and y1 < y2, would; but it is one command, not allowed between
    // glBegin and glEnd (2.6.3), so there it is GL_INVALID_OPERATION and draws nothing, also
    // from a display list (compiled as the block of one command).
    let corners = [[x1, y1, 0.0, 1.0], [x2, y1, 0.0, 1.0], [x2, y2, 0.0, 1.0], [x1, y2, 0.0, 1.0]];
    with_ctx(|c| {
        if c.lists.compiling.is_some() {
            let ops: Vec<Op> = corners.iter().map(|&p| Op::Vertex(p)).collect();
            let block = Block::command(GL_POLYGON, &ops).expect("vertices only");
            if c.record(|| Op::Block(std::sync::Arc::new(block))) {
                return;
            }
        }
        if c.begin_mode.is_some() {
            return c.set_error(GL_INVALID_OPERATION);
        }
        c.begin(GL_POLYGON);
        for p in corners {
            c.emit_vertex(p);
        }
        c.end();
    })
}

macro_rules! rects {
    ($($name:ident, $namev:ident, $t:ty);*) => {$(
        #[no_mangle]
        pub extern "C" fn $name(x1: $t, y1: $t, x2: $t, y2: $t) {
            rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32)
        }
        #[no_mangle]
        pub unsafe extern "C" fn $namev(v1: *const $t, v2: *const $t) {
            if v1.is_null() || v2.is_null() {
                return;
            }
            // SAFETY: two 2-component vectors at non-null pointers (glRect*v contract).
            let (a, b) = unsafe {
                ([std::ptr::read_unaligned(v1), std::ptr::read_unaligned(v1.add(1))],
                 [std::ptr::read_unaligned(v2), std::ptr::read_unaligned(v2.add(1))])
            };
            rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32)
        }
    )*};
}

rects!(glRects, glRectsv, GLshort; glRecti, glRectiv, GLint; glRectf, glRectfv, GLfloat; glRectd, glRectdv, GLdouble);

/// glClipPlane: the plane is stored in eye coordinates, p_eye = p M^-1 with M the modelview
/// matrix when specified (2.12). A singular M leaves the result undefined; the plane is then
/// stored untransformed, which cannot produce NaN.
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    if equation.is_null() {
        return;
    }
    let mut e = [0f64; 4];
    for (i, v) in e.iter_mut().enumerate() {
        // SAFETY: the equation has 4 doubles (glClipPlane contract), pointer non-null.
        *v = unsafe { std::ptr::read_unaligned(equation.add(i)) };
    }
    with_ctx_list_outside(move |c| {
        let k = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if k >= 6 {
            return c.set_error(GL_INVALID_ENUM);
        }
        let m = c.modelview.top().as_dmat4();
        let inv = m.inverse();
        let p = glam::DVec4::from_array(e);
        // Row vector times the inverse: (M^-1)^T p.
        let q = inv.transpose() * p;
        c.transform_mut().clip_planes[k] = if q.is_finite() && m.determinant() != 0.0 { q.to_array() } else { e };
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    let v = with_ctx_outside(|c| {
        let k = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if k >= 6 {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
        Some(c.state().transform.clip_planes[k])
    });
    if let (Some(v), false) = (v, equation.is_null()) {
        for (i, x) in v.iter().enumerate() {
            // SAFETY: room for 4 doubles (glGetClipPlane contract), pointer non-null.
            unsafe { std::ptr::write_unaligned(equation.add(i), *x) };
        }
    }
}

/// With GL_POINT_DISTANCE_ATTENUATION the scalar forms take (param, 0, 0), as Mesa does
/// (docs/COVERAGE.md, differences from the spec).
#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    with_ctx_list_outside(move |c| c.point_parameter(pname, [param, 0.0, 0.0]))
}

#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    glPointParameterf(pname, param as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    let n = if pname == GL_POINT_DISTANCE_ATTENUATION { 3 } else { 1 };
    // SAFETY: 3 values for GL_POINT_DISTANCE_ATTENUATION, 1 otherwise.
    if let Some(v) = unsafe { read_params_f(params, n) } {
        with_ctx_list_outside(move |c| c.point_parameter(pname, [v[0], v[1], v[2]]))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    let n = if pname == GL_POINT_DISTANCE_ATTENUATION { 3 } else { 1 };
    // SAFETY: as for glPointParameterfv.
    if let Some(v) = unsafe { read_params_i(params, n, false) } {
        with_ctx_list_outside(move |c| c.point_parameter(pname, [v[0], v[1], v[2]]))
    }
}
