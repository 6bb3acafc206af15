//! Buffer object entry points (2.9, GL 1.5): glGenBuffers, glBindBuffer, glBufferData,
//! glMapBuffer and the rest. Vertex arrays and element indices read from the bound buffers
//! (`arrays.rs`), pixel commands from and into the pixel pack/unpack buffers
//! (ARB_pixel_buffer_object, `pbo.rs`); the stores are in `context::buffer`.

use super::with_ctx_outside;
use crate::context::buffer::valid_usage;
use crate::context::Context;
use crate::gl::*;
use std::ffi::c_void;

/// The name bound to a buffer target, or the error for a bad target.
fn binding(c: &Context, target: GLenum) -> Result<u32, GLenum> {
    match target {
        GL_ARRAY_BUFFER => Ok(c.state().arrays.array_buffer),
        GL_ELEMENT_ARRAY_BUFFER => Ok(c.state().arrays.element_buffer),
        GL_PIXEL_PACK_BUFFER_ARB => Ok(c.state().pack.buffer),
        GL_PIXEL_UNPACK_BUFFER_ARB => Ok(c.state().unpack.buffer),
        GL_COPY_READ_BUFFER => Ok(c.buffers.copy_read),
        GL_COPY_WRITE_BUFFER => Ok(c.buffers.copy_write),
        _ => Err(GL_INVALID_ENUM),
    }
}

/// The buffer object bound to `target`: INVALID_ENUM for a bad target, INVALID_OPERATION
/// when 0 is bound (2.9).
fn bound(c: &mut Context, target: GLenum) -> Result<&mut crate::context::buffer::BufferObject, GLenum> {
    let name = binding(c, target)?;
    c.buffers.get_mut(name).ok_or(GL_INVALID_OPERATION)
}

#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if buffers.is_null() {
            return;
        }
        for (i, name) in c.buffers.gen(n as usize).into_iter().enumerate() {
            // SAFETY: the caller provides room for n names (glGenBuffers contract).
            unsafe { std::ptr::write_unaligned(buffers.add(i), name) };
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if buffers.is_null() {
            return;
        }
        for i in 0..n as usize {
            // SAFETY: n names at a non-null pointer (glDeleteBuffers contract).
            let name = unsafe { std::ptr::read_unaligned(buffers.add(i)) };
            if name == 0 {
                continue;
            }
            // 2.9: bindings to a deleted buffer revert to 0 (the array bindings too, as Mesa).
            let a = c.arrays_mut();
            for b in [&mut a.array_buffer, &mut a.element_buffer] {
                if *b == name {
                    *b = 0;
                }
            }
            for arr in a.each_mut() {
                if arr.buffer == name {
                    arr.buffer = 0;
                }
            }
            let bufs = &mut c.buffers;
            for b in [&mut bufs.copy_read, &mut bufs.copy_write] {
                if *b == name {
                    *b = 0;
                }
            }
            if c.state().pack.buffer == name {
                c.pack_mut().buffer = 0;
            }
            if c.state().unpack.buffer == name {
                c.unpack_mut().buffer = 0;
            }
            c.buffers.delete(name);
        }
    })
}

#[no_mangle]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    with_ctx_outside(|c| {
        let slot = match target {
            GL_ARRAY_BUFFER => &mut c.arrays_mut().array_buffer,
            GL_ELEMENT_ARRAY_BUFFER => &mut c.arrays_mut().element_buffer,
            GL_PIXEL_PACK_BUFFER_ARB => &mut c.pack_mut().buffer,
            GL_PIXEL_UNPACK_BUFFER_ARB => &mut c.unpack_mut().buffer,
            GL_COPY_READ_BUFFER => &mut c.buffers.copy_read,
            GL_COPY_WRITE_BUFFER => &mut c.buffers.copy_write,
            _ => return c.set_error(GL_INVALID_ENUM),
        };
        *slot = buffer;
        c.buffers.bind(buffer);
    })
}

#[no_mangle]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    with_ctx_outside(|c| c.buffers.is_buffer(buffer) as GLboolean)
}

#[no_mangle]
pub unsafe extern "C" fn glBufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    with_ctx_outside(|c| {
        if let Err(e) = binding(c, target) {
            return c.set_error(e);
        }
        if !valid_usage(usage) {
            return c.set_error(GL_INVALID_ENUM);
        }
        if size < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        let b = match bound(c, target) {
            Ok(b) => b,
            Err(e) => return c.set_error(e),
        };
        let n = size as usize;
        let mut store = Vec::new();
        if store.try_reserve_exact(n).is_err() {
            return c.set_error(GL_OUT_OF_MEMORY);
        }
        if data.is_null() {
            store.resize(n, 0);
        } else {
            // SAFETY: `data` holds `size` bytes (glBufferData contract).
            store.extend_from_slice(unsafe { std::slice::from_raw_parts(data as *const u8, n) });
        }
        // Replacing the store unmaps the buffer.
        *b = crate::context::buffer::BufferObject { data: store, usage, ..Default::default() };
    })
}

/// The byte range [offset, offset + size) of the bound buffer, with the errors of
/// glBufferSubData / glGetBufferSubData.
fn sub_range(
    c: &mut Context,
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
) -> Result<(u32, usize, usize), GLenum> {
    let name = binding(c, target)?;
    let b = c.buffers.get(name).ok_or(GL_INVALID_OPERATION)?;
    if offset < 0 || size < 0 || (offset as usize).checked_add(size as usize).map_or(true, |e| e > b.data.len()) {
        return Err(GL_INVALID_VALUE);
    }
    if b.mapped {
        return Err(GL_INVALID_OPERATION);
    }
    Ok((name, offset as usize, size as usize))
}

#[no_mangle]
pub unsafe extern "C" fn glBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    with_ctx_outside(|c| match sub_range(c, target, offset, size) {
        Err(e) => c.set_error(e),
        Ok((_, _, 0)) => {}
        Ok((name, off, n)) => {
            if data.is_null() {
                return;
            }
            let b = c.buffers.get_mut(name).expect("checked by sub_range");
            // SAFETY: `data` holds `size` bytes (glBufferSubData contract).
            b.data[off..off + n].copy_from_slice(unsafe { std::slice::from_raw_parts(data as *const u8, n) });
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    with_ctx_outside(|c| match sub_range(c, target, offset, size) {
        Err(e) => c.set_error(e),
        Ok((_, _, 0)) => {}
        Ok((name, off, n)) => {
            if data.is_null() {
                return;
            }
            let b = c.buffers.get(name).expect("checked by sub_range");
            // SAFETY: `data` has room for `size` bytes (glGetBufferSubData contract).
            unsafe { std::ptr::copy_nonoverlapping(b.data[off..].as_ptr(), data as *mut u8, n) };
        }
    })
}

#[no_mangle]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void {
    with_ctx_outside(|c| {
        if let Err(e) = binding(c, target) {
            c.set_error(e);
            return Ptr::default();
        }
        if !matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE) {
            c.set_error(GL_INVALID_ENUM);
            return Ptr::default();
        }
        match bound(c, target) {
            Ok(b) if !b.mapped => {
                let flags = match access {
                    GL_READ_ONLY => GL_MAP_READ_BIT,
                    GL_WRITE_ONLY => GL_MAP_WRITE_BIT,
                    _ => GL_MAP_READ_BIT | GL_MAP_WRITE_BIT,
                };
                let n = b.data.len();
                Ptr(b.map(0, n, flags) as *mut c_void)
            }
            Ok(_) => {
                c.set_error(GL_INVALID_OPERATION);
                Ptr::default()
            }
            Err(e) => {
                c.set_error(e);
                Ptr::default()
            }
        }
    })
    .0
}

#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    with_ctx_outside(|c| {
        let r = bound(c, target).and_then(|b| if b.mapped { Ok(b) } else { Err(GL_INVALID_OPERATION) });
        match r {
            Ok(b) => {
                b.unmap();
                // The store cannot become corrupt here: GL_TRUE.
                GL_TRUE as GLboolean
            }
            Err(e) => {
                c.set_error(e);
                GL_FALSE as GLboolean
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_ctx_outside(|c| {
        let b = match bound(c, target) {
            Ok(b) => b,
            Err(e) => return c.set_error(e),
        };
        let v = match pname {
            GL_BUFFER_SIZE => b.data.len().min(i32::MAX as usize) as GLint,
            GL_BUFFER_USAGE => b.usage as GLint,
            GL_BUFFER_ACCESS => b.access as GLint,
            GL_BUFFER_MAPPED => b.mapped as GLint,
            // ARB_map_buffer_range's queries (as GL 3.0 has them, and Mesa answers them).
            GL_BUFFER_ACCESS_FLAGS => b.access_flags as GLint,
            GL_BUFFER_MAP_OFFSET => b.map_offset.min(i32::MAX as usize) as GLint,
            GL_BUFFER_MAP_LENGTH => b.map_length.min(i32::MAX as usize) as GLint,
            _ => return c.set_error(GL_INVALID_ENUM),
        };
        if !params.is_null() {
            // SAFETY: room for one value (glGetBufferParameteriv contract).
            unsafe { std::ptr::write_unaligned(params, v) };
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    with_ctx_outside(|c| {
        let b = match bound(c, target) {
            Ok(b) => b,
            Err(e) => return c.set_error(e),
        };
        if pname != GL_BUFFER_MAP_POINTER {
            return c.set_error(GL_INVALID_ENUM);
        }
        let p = b.map_pointer() as *mut c_void;
        if !params.is_null() {
            // SAFETY: room for one pointer (glGetBufferPointerv contract).
            unsafe { std::ptr::write_unaligned(params, p) };
        }
    })
}

/// The access bits glMapBufferRange takes (ARB_map_buffer_range).
const MAP_ACCESS_BITS: u32 = GL_MAP_READ_BIT
    | GL_MAP_WRITE_BIT
    | GL_MAP_INVALIDATE_RANGE_BIT
    | GL_MAP_INVALIDATE_BUFFER_BIT
    | GL_MAP_FLUSH_EXPLICIT_BIT
    | GL_MAP_UNSYNCHRONIZED_BIT;

/// glMapBufferRange's checks, in Mesa's order (which piglit's map_buffer_range_error_check
/// follows): the range's signs, a zero length (INVALID_OPERATION, as GL 4.5 and Mesa), unknown
/// bits, the access combinations the extension forbids, an existing mapping, then the range
/// against the store.
fn map_range_check(
    c: &mut Context,
    target: GLenum,
    offset: GLintptr,
    length: GLsizeiptr,
    access: GLbitfield,
) -> Result<(), GLenum> {
    binding(c, target)?;
    let b = bound(c, target)?;
    if offset < 0 || length < 0 {
        return Err(GL_INVALID_VALUE);
    }
    if length == 0 {
        return Err(GL_INVALID_OPERATION);
    }
    if access & !MAP_ACCESS_BITS != 0 {
        return Err(GL_INVALID_VALUE);
    }
    if access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) == 0 {
        return Err(GL_INVALID_OPERATION);
    }
    let no_read = GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT;
    if access & GL_MAP_READ_BIT != 0 && access & no_read != 0 {
        return Err(GL_INVALID_OPERATION);
    }
    if access & GL_MAP_FLUSH_EXPLICIT_BIT != 0 && access & GL_MAP_WRITE_BIT == 0 {
        return Err(GL_INVALID_OPERATION);
    }
    if b.mapped {
        return Err(GL_INVALID_OPERATION);
    }
    if (offset as usize).checked_add(length as usize).map_or(true, |e| e > b.data.len()) {
        return Err(GL_INVALID_VALUE);
    }
    Ok(())
}

/// ARB_map_buffer_range. Draws read buffer stores synchronously, so a mapping is the store
/// itself: unsynchronized, invalidating and explicitly flushed maps all see and change the
/// store directly (the invalidate bits allow but do not require discarding the contents).
#[no_mangle]
pub extern "C" fn glMapBufferRange(
    target: GLenum,
    offset: GLintptr,
    length: GLsizeiptr,
    access: GLbitfield,
) -> *mut c_void {
    with_ctx_outside(|c| {
        if let Err(e) = map_range_check(c, target, offset, length, access) {
            c.set_error(e);
            return Ptr::default();
        }
        let b = bound(c, target).expect("checked by map_range_check");
        Ptr(b.map(offset as usize, length as usize, access) as *mut c_void)
    })
    .0
}

/// A no-op on the store once its checks pass: writes through the mapping are already in it.
#[no_mangle]
pub extern "C" fn glFlushMappedBufferRange(target: GLenum, offset: GLintptr, length: GLsizeiptr) {
    with_ctx_outside(|c| {
        let r = bound(c, target).and_then(|b| {
            if offset < 0 || length < 0 {
                return Err(GL_INVALID_VALUE);
            }
            if !b.mapped || b.access_flags & GL_MAP_FLUSH_EXPLICIT_BIT == 0 {
                return Err(GL_INVALID_OPERATION);
            }
            if (offset as usize).checked_add(length as usize).map_or(true, |e| e > b.map_length) {
                return Err(GL_INVALID_VALUE);
            }
            Ok(())
        });
        if let Err(e) = r {
            c.set_error(e);
        }
    })
}

/// ARB_copy_buffer: bytes from one bound buffer's store into another's (or within one, for
/// ranges that do not overlap), with the extension's errors.
#[no_mangle]
pub extern "C" fn glCopyBufferSubData(
    read_target: GLenum,
    write_target: GLenum,
    read_offset: GLintptr,
    write_offset: GLintptr,
    size: GLsizeiptr,
) {
    with_ctx_outside(|c| {
        let r = (|| {
            let src = binding(c, read_target)?;
            let dst = binding(c, write_target)?;
            let (rlen, rmapped) = c.buffers.get(src).map(|b| (b.data.len(), b.mapped)).ok_or(GL_INVALID_OPERATION)?;
            let (wlen, wmapped) = c.buffers.get(dst).map(|b| (b.data.len(), b.mapped)).ok_or(GL_INVALID_OPERATION)?;
            if rmapped || wmapped {
                return Err(GL_INVALID_OPERATION);
            }
            if read_offset < 0 || write_offset < 0 || size < 0 {
                return Err(GL_INVALID_VALUE);
            }
            let (ro, wo, n) = (read_offset as usize, write_offset as usize, size as usize);
            if ro.checked_add(n).map_or(true, |e| e > rlen) || wo.checked_add(n).map_or(true, |e| e > wlen) {
                return Err(GL_INVALID_VALUE);
            }
            if src == dst && ro < wo + n && wo < ro + n {
                return Err(GL_INVALID_VALUE);
            }
            if src == dst {
                c.buffers.get_mut(src).expect("bound").data.copy_within(ro..ro + n, wo);
            } else {
                // Two stores of one map: take the source's out for the copy, then put it back.
                let tmp = std::mem::take(&mut c.buffers.get_mut(src).expect("bound").data);
                c.buffers.get_mut(dst).expect("bound").data[wo..wo + n].copy_from_slice(&tmp[ro..ro + n]);
                c.buffers.get_mut(src).expect("bound").data = tmp;
            }
            Ok(())
        })();
        if let Err(e) = r {
            c.set_error(e);
        }
    })
}

/// A raw pointer with a null default, for with_ctx's return value.
struct Ptr(*mut c_void);

impl Default for Ptr {
    fn default() -> Self {
        Ptr(std::ptr::null_mut())
    }
}
