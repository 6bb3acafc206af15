//! Matrix entry points (2.11.2). Matrices are f32, as in Mesa; the f64 variants convert.

use super::with_ctx_list_outside;
use crate::context::matrix::{frustum, ortho, rotation};
use crate::gl::*;
use glam::Mat4;

fn apply(f: impl Fn(&mut Mat4) + Send + Sync + 'static) {
    with_ctx_list_outside(move |c| f(c.current_stack().top_mut()))
}

fn mult(m: Mat4) {
    apply(move |t| *t *= m)
}

/// Read 16 values from a C array.
unsafe fn read16<T: Copy + Into<f64>>(p: *const T) -> Option<[f32; 16]> {
    if p.is_null() {
        return None;
    }
    let mut m = [0f32; 16];
    for (i, v) in m.iter_mut().enumerate() {
        // SAFETY: the GL API requires 16 values at `p`; NULL was rejected.
        *v = unsafe { std::ptr::read_unaligned(p.add(i)) }.into() as f32;
    }
    Some(m)
}

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    with_ctx_list_outside(move |c| match mode {
        _ if c.api == crate::context::Api::Es1 && !crate::context::es1::MATRIX_MODES.contains(&mode) => {
            c.set_error(GL_INVALID_ENUM)
        }
        // GL_COLOR: the color matrix of ARB_imaging (3.6.3).
        GL_MODELVIEW | GL_PROJECTION | GL_TEXTURE | GL_COLOR => c.transform_mut().matrix_mode = mode,
        _ => c.set_error(GL_INVALID_ENUM),
    })
}

#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    apply(move |t| *t = Mat4::IDENTITY)
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        apply(move |t| *t = Mat4::from_cols_array(&m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        apply(move |t| *t = Mat4::from_cols_array(&m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        mult(Mat4::from_cols_array(&m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        mult(Mat4::from_cols_array(&m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        apply(move |t| *t = Mat4::from_cols_array(&m).transpose())
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        apply(move |t| *t = Mat4::from_cols_array(&m).transpose())
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        mult(Mat4::from_cols_array(&m).transpose())
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: forwarded caller contract.
    if let Some(m) = unsafe { read16(m) } {
        mult(Mat4::from_cols_array(&m).transpose())
    }
}

#[no_mangle]
pub extern "C" fn glPushMatrix() {
    with_ctx_list_outside(move |c| {
        if !c.current_stack().push() {
            c.set_error(GL_STACK_OVERFLOW);
        }
    })
}

#[no_mangle]
pub extern "C" fn glPopMatrix() {
    with_ctx_list_outside(move |c| {
        if !c.current_stack().pop() {
            c.set_error(GL_STACK_UNDERFLOW);
        }
    })
}

#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    mult(rotation(angle as f64, x as f64, y as f64, z as f64))
}

#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    mult(rotation(angle, x, y, z))
}

#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    mult(Mat4::from_translation(glam::Vec3::new(x, y, z)))
}

#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    glTranslatef(x as f32, y as f32, z as f32)
}

#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    mult(Mat4::from_scale(glam::Vec3::new(x, y, z)))
}

#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    glScalef(x as f32, y as f32, z as f32)
}

/// glFrustum; GL_INVALID_VALUE for n <= 0, f <= 0, l == r, b == t or n == f (2.11.1).
#[no_mangle]
pub extern "C" fn glFrustum(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    with_ctx_list_outside(move |c| {
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return c.set_error(GL_INVALID_VALUE);
        }
        *c.current_stack().top_mut() *= frustum(l, r, b, t, n, f);
    })
}

/// glOrtho; GL_INVALID_VALUE for l == r, b == t or n == f.
#[no_mangle]
pub extern "C" fn glOrtho(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    with_ctx_list_outside(move |c| {
        if l == r || b == t || n == f {
            return c.set_error(GL_INVALID_VALUE);
        }
        *c.current_stack().top_mut() *= ortho(l, r, b, t, n, f);
    })
}
