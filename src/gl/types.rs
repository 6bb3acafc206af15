//! C types of the GL API, as gl.h declares them (LP64 and ILP32 alike).
#![allow(non_camel_case_types)]

pub type GLenum = u32;
pub type GLboolean = u8;
pub type GLbitfield = u32;
pub type GLvoid = core::ffi::c_void;
pub type GLbyte = i8;
pub type GLshort = i16;
pub type GLint = i32;
pub type GLubyte = u8;
pub type GLushort = u16;
pub type GLuint = u32;
pub type GLsizei = i32;
pub type GLfloat = f32;
pub type GLclampf = f32;
pub type GLdouble = f64;
pub type GLclampd = f64;
pub type GLchar = core::ffi::c_char;
pub type GLintptr = isize;
pub type GLsizeiptr = isize;
/// OpenGL ES 1.1's fixed-point number: s15.16 two's complement (x / 65536).
pub type GLfixed = i32;
/// OpenGL ES 1.1's GLfixed clamped to [0, 1] where it is used.
pub type GLclampx = i32;
