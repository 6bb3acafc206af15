//! Occlusion query entry points (GL 1.5, 4.1.7). glBeginQuery and glEndQuery are compiled
//! into display lists; the others execute immediately (5.4).

use super::{with_ctx_list_outside, with_ctx_outside};
use crate::gl::*;

#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if ids.is_null() {
            return;
        }
        for (i, name) in c.queries.gen(n as usize).into_iter().enumerate() {
            // SAFETY: room for n names at a non-null pointer (glGenQueries contract).
            unsafe { std::ptr::write_unaligned(ids.add(i), name) };
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if ids.is_null() {
            return;
        }
        // SAFETY: n names at a non-null pointer (glDeleteQueries contract).
        let names: Vec<GLuint> = (0..n as usize).map(|i| unsafe { std::ptr::read_unaligned(ids.add(i)) }).collect();
        c.delete_queries(&names);
    })
}

/// True for a name that glBeginQuery has made a query object (as Mesa: a generated but
/// never begun name is not yet one).
#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    with_ctx_outside(|c| c.queries.objects.contains_key(&id) as GLboolean)
}

#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    with_ctx_list_outside(move |c| c.begin_query(target, id))
}

#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    with_ctx_list_outside(move |c| c.end_query(target))
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_ctx_outside(|c| {
        if target != GL_SAMPLES_PASSED {
            return c.set_error(GL_INVALID_ENUM);
        }
        let v = match pname {
            GL_CURRENT_QUERY => c.queries.active.as_ref().map_or(0, |(id, _)| *id as GLint),
            // The counter is 64 bits wide.
            GL_QUERY_COUNTER_BITS => 64,
            _ => return c.set_error(GL_INVALID_ENUM),
        };
        if !params.is_null() {
            // SAFETY: one value at a non-null pointer.
            unsafe { std::ptr::write_unaligned(params, v) };
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    with_ctx_outside(|c| match c.query_object(id, pname) {
        Ok(v) if !params.is_null() => {
            // SAFETY: one value at a non-null pointer. Counts beyond the int range saturate.
            unsafe { std::ptr::write_unaligned(params, v.min(i32::MAX as u64) as GLint) }
        }
        Ok(_) => {}
        Err(e) => c.set_error(e),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    with_ctx_outside(|c| match c.query_object(id, pname) {
        Ok(v) if !params.is_null() => {
            // SAFETY: one value at a non-null pointer. Counts beyond the range saturate.
            unsafe { std::ptr::write_unaligned(params, v.min(u32::MAX as u64) as GLuint) }
        }
        Ok(_) => {}
        Err(e) => c.set_error(e),
    })
}
