//! glGetBooleanv / glGetIntegerv / glGetFloatv / glGetDoublev.

use super::with_ctx_outside;
use crate::context::get::Value;
use crate::gl::*;

pub(super) fn query(pname: GLenum) -> Option<Value> {
    with_ctx_outside(|c| {
        if matches!(
            pname,
            GL_CURRENT_COLOR
                | GL_CURRENT_NORMAL
                | GL_CURRENT_TEXTURE_COORDS
                | GL_CURRENT_SECONDARY_COLOR
                | GL_CURRENT_FOG_COORDINATE
                | GL_CURRENT_INDEX
                | GL_EDGE_FLAG
        ) {
            // Queries of current values synchronize glMaterial as in Mesa.
            c.sync_material();
        }
        let es_rejects = c.api == crate::context::Api::Es1 && !crate::context::es1::get(pname);
        let v = if es_rejects { None } else { c.get(pname) };
        if v.is_none() {
            c.set_error(GL_INVALID_ENUM);
        }
        v
    })
}

/// Write `vals` to `out` (no-op for NULL).
unsafe fn store<T: Copy>(out: *mut T, vals: &[T]) {
    if out.is_null() {
        return;
    }
    for (i, &v) in vals.iter().enumerate() {
        // SAFETY: the caller provides room for every value of the queried state (6.1).
        unsafe { std::ptr::write_unaligned(out.add(i), v) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    if let Some(v) = query(pname) {
        let vals: Vec<GLboolean> = v.as_bool().iter().map(|&b| b as GLboolean).collect();
        // SAFETY: forwarded caller contract.
        unsafe { store(params, &vals) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    if let Some(v) = query(pname) {
        // SAFETY: forwarded caller contract.
        unsafe { store(params, &v.as_i32()) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = query(pname) {
        let vals: Vec<f32> = v.as_f64().iter().map(|&f| f as f32).collect();
        // SAFETY: forwarded caller contract.
        unsafe { store(params, &vals) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    if let Some(v) = query(pname) {
        // SAFETY: forwarded caller contract.
        unsafe { store(params, &v.as_f64()) };
    }
}
