//! Evaluator entry points (5.1): glMap1/glMap2, glEvalCoord, glMapGrid, glEvalMesh,
//! glEvalPoint, glGetMap. All but glGetMap are compiled into display lists, glMap with a
//! copy of its control points.

use super::{with_ctx_list, with_ctx_list_outside, with_ctx_outside};
use crate::context::eval::gather_points;
use crate::gl::*;
use std::sync::Arc;

/// Copy the control points at `points` (values of type T) into a compact f64 array.
///
/// # Safety
/// `points` is NULL or covers every control point at the given strides (glMap contract).
unsafe fn read_points<T: Copy + Into<f64>>(
    target: GLenum,
    dims: usize,
    dom: [f64; 4],
    stride: [i32; 2],
    order: [i32; 2],
    points: *const T,
) -> Arc<Vec<f64>> {
    if points.is_null() {
        return Arc::new(Vec::new());
    }
    // SAFETY: `gather_points` only reads offsets of valid control points (its arguments are
    // checked first), which the caller's array covers.
    Arc::new(gather_points(target, dims, dom, stride, order, |i| {
        unsafe { std::ptr::read_unaligned(points.add(i)) }.into()
    }))
}

fn map1(target: GLenum, u1: f64, u2: f64, stride: GLint, order: GLint, pts: Arc<Vec<f64>>) {
    with_ctx_list(move |c| c.map(target, 1, [u1, u2, 0.0, 1.0], [stride, 0], [order, 1], &pts))
}

#[allow(clippy::too_many_arguments)]
fn map2(target: GLenum, dom: [f64; 4], stride: [GLint; 2], order: [GLint; 2], pts: Arc<Vec<f64>>) {
    with_ctx_list(move |c| c.map(target, 2, dom, stride, order, &pts))
}

#[no_mangle]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    let (u1, u2) = (u1 as f64, u2 as f64);
    // SAFETY: forwarded caller contract.
    let pts = unsafe { read_points(target, 1, [u1, u2, 0.0, 1.0], [stride, 0], [order, 1], points) };
    map1(target, u1, u2, stride, order, pts)
}

#[no_mangle]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    // SAFETY: forwarded caller contract.
    let pts = unsafe { read_points(target, 1, [u1, u2, 0.0, 1.0], [stride, 0], [order, 1], points) };
    map1(target, u1, u2, stride, order, pts)
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    let dom = [u1 as f64, u2 as f64, v1 as f64, v2 as f64];
    // SAFETY: forwarded caller contract.
    let pts = unsafe { read_points(target, 2, dom, [ustride, vstride], [uorder, vorder], points) };
    map2(target, dom, [ustride, vstride], [uorder, vorder], pts)
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    let dom = [u1, u2, v1, v2];
    // SAFETY: forwarded caller contract.
    let pts = unsafe { read_points(target, 2, dom, [ustride, vstride], [uorder, vorder], points) };
    map2(target, dom, [ustride, vstride], [uorder, vorder], pts)
}

fn eval_coord1(u: f64) {
    with_ctx_list(move |c| c.eval_coord1(u))
}

fn eval_coord2(u: f64, v: f64) {
    with_ctx_list(move |c| c.eval_coord2(u, v))
}

#[no_mangle]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    eval_coord1(u as f64)
}

#[no_mangle]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    eval_coord1(u)
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    if !u.is_null() {
        // SAFETY: one value (glEvalCoord1fv contract), non-null.
        eval_coord1(unsafe { *u } as f64)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    if !u.is_null() {
        // SAFETY: one value (glEvalCoord1dv contract), non-null.
        eval_coord1(unsafe { *u })
    }
}

#[no_mangle]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    eval_coord2(u as f64, v as f64)
}

#[no_mangle]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    eval_coord2(u, v)
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    if !u.is_null() {
        // SAFETY: two values (glEvalCoord2fv contract), non-null.
        let (a, b) = unsafe { (*u, *u.add(1)) };
        eval_coord2(a as f64, b as f64)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    if !u.is_null() {
        // SAFETY: two values (glEvalCoord2dv contract), non-null.
        let (a, b) = unsafe { (*u, *u.add(1)) };
        eval_coord2(a, b)
    }
}

#[no_mangle]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    with_ctx_list_outside(move |c| c.map_grid1(un, u1 as f64, u2 as f64))
}

#[no_mangle]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    with_ctx_list_outside(move |c| c.map_grid1(un, u1, u2))
}

#[no_mangle]
pub extern "C" fn glMapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) {
    with_ctx_list_outside(move |c| c.map_grid2(un, u1 as f64, u2 as f64, vn, v1 as f64, v2 as f64))
}

#[no_mangle]
pub extern "C" fn glMapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) {
    with_ctx_list_outside(move |c| c.map_grid2(un, u1, u2, vn, v1, v2))
}

#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    with_ctx_list(move |c| c.eval_mesh1(mode, i1, i2))
}

#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    with_ctx_list(move |c| c.eval_mesh2(mode, i1, i2, j1, j2))
}

#[no_mangle]
pub extern "C" fn glEvalPoint1(i: GLint) {
    with_ctx_list(move |c| c.eval_point1(i))
}

#[no_mangle]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    with_ctx_list(move |c| c.eval_point2(i, j))
}

/// glGetMap: the values, or None after an error.
fn get_map(target: GLenum, query: GLenum) -> Option<Vec<f64>> {
    with_ctx_outside(|c| c.get_map(target, query))
}

/// Write `vals` to `out` (no-op for NULL).
///
/// # Safety
/// `out` is NULL or has room for every value.
unsafe fn store<T: Copy>(out: *mut T, vals: impl Iterator<Item = T>) {
    if out.is_null() {
        return;
    }
    for (i, v) in vals.enumerate() {
        // SAFETY: the caller provides room for every value of the query (6.1).
        unsafe { std::ptr::write_unaligned(out.add(i), v) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    if let Some(vals) = get_map(target, query) {
        // SAFETY: forwarded caller contract.
        unsafe { store(v, vals.into_iter()) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    if let Some(vals) = get_map(target, query) {
        // SAFETY: forwarded caller contract.
        unsafe { store(v, vals.into_iter().map(|x| x as f32)) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    if let Some(vals) = get_map(target, query) {
        // Floating-point values convert to the nearest integer (6.1.2).
        let ints = vals.into_iter().map(|x| x.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32);
        // SAFETY: forwarded caller contract.
        unsafe { store(v, ints) }
    }
}
