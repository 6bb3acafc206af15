//! ARB_pixel_buffer_object: the pointer of a pixel command is an offset into the buffer
//! object bound to GL_PIXEL_UNPACK_BUFFER (commands that read client memory: glDrawPixels,
//! glBitmap, glPolygonStipple, glPixelMap, glTexImage, glTexSubImage) or GL_PIXEL_PACK_BUFFER
//! (commands that write it: glReadPixels, glGetTexImage, glGetPolygonStipple, glGetPixelMap)
//! while one is bound. The bindings live in the pack and unpack `PixelStore`s.
//!
//! Errors (the extension's "Errors" section): GL_INVALID_OPERATION when the buffer is mapped,
//! when the bytes the command would read or write (from the offset to the end of the last
//! pixel, as the pack/unpack state lays them out) reach past the buffer's end, and, for
//! glPixelMap/glGetPixelMap, when the offset is not a multiple of the value's size. Each
//! command checks these after its other errors, as Mesa does.
//!
//! Unpacking copies the bytes out of the store (a texture or pixel upload converts them
//! anyway, and a display list keeps a copy: 5.4, data is taken when the command is compiled);
//! packing writes into the store in place, taken out of the table for the call.

use crate::context::buffer::BufferObject;
use crate::context::Context;
use crate::gl::*;
use crate::pixel::PixelStore;
use std::borrow::Cow;
use std::ffi::c_void;

/// The bound buffer of `store`, or the error a pixel command gives with it: a name that is
/// no longer an object (deleted while saved by glPushClientAttrib) or a mapped buffer.
fn object<'a>(c: &'a Context, store: &PixelStore) -> Result<&'a BufferObject, GLenum> {
    let b = c.buffers.get(store.buffer).ok_or(GL_INVALID_OPERATION)?;
    if b.mapped {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(b)
}

/// The byte range `[offset, offset + n)` of a store of `len` bytes, or GL_INVALID_OPERATION.
fn range(offset: usize, n: usize, len: usize) -> Result<std::ops::Range<usize>, GLenum> {
    match offset.checked_add(n) {
        Some(end) if end <= len => Ok(offset..end),
        _ => Err(GL_INVALID_OPERATION),
    }
}

/// The `n` bytes an unpacking command reads at `ptr` through `unpack`: client memory (None
/// for a NULL pointer), or a copy of the bytes at offset `ptr` of the unpack buffer.
///
/// # Safety
/// Without an unpack buffer, `ptr` is NULL or points to `n` readable bytes alive while the
/// result is used.
pub(crate) unsafe fn unpack_bytes<'a>(
    c: &Context,
    unpack: &PixelStore,
    ptr: *const c_void,
    n: usize,
) -> Result<Option<Cow<'a, [u8]>>, GLenum> {
    if unpack.buffer == 0 {
        if ptr.is_null() {
            return Ok(None);
        }
        // SAFETY: forwarded caller contract.
        return Ok(Some(Cow::Borrowed(unsafe { std::slice::from_raw_parts(ptr as *const u8, n) })));
    }
    let b = object(c, unpack)?;
    let r = range(ptr as usize, n, b.data.len())?;
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
    v.extend_from_slice(&b.data[r]);
    Ok(Some(Cow::Owned(v)))
}

/// Whether `ptr` of an unpacking or packing command names data: a non-NULL client pointer,
/// or any offset (0 included) into a bound buffer.
pub(crate) fn has_data(store: &PixelStore, ptr: *const c_void) -> bool {
    store.buffer != 0 || !ptr.is_null()
}

/// Run `f` with the destination of a packing command that writes `n` bytes at `ptr`
/// through `pack`: the client's pointer, or offset `ptr` into the pack buffer (whose store is
/// taken out of the table while `f` runs and put back after). Ok(None) for a NULL client
/// pointer (nothing is written).
///
/// # Safety
/// Without a pack buffer, `ptr` is NULL or points to `n` writable bytes. `f` writes at most
/// `n` bytes from the pointer it gets and does not touch buffer objects.
pub(crate) unsafe fn with_pack_dest<R>(
    c: &mut Context,
    pack: &PixelStore,
    ptr: *mut c_void,
    n: usize,
    f: impl FnOnce(&mut Context, *mut u8) -> R,
) -> Result<Option<R>, GLenum> {
    if pack.buffer == 0 {
        if ptr.is_null() {
            return Ok(None);
        }
        return Ok(Some(f(c, ptr as *mut u8)));
    }
    let len = object(c, pack)?.data.len();
    let r = range(ptr as usize, n, len)?;
    let mut data = std::mem::take(&mut c.buffers.get_mut(pack.buffer).expect("checked").data);
    let out = f(c, data[r].as_mut_ptr());
    if let Some(b) = c.buffers.get_mut(pack.buffer) {
        b.data = data;
    }
    Ok(Some(out))
}

/// The destination of a packing command that writes `n` bytes at `ptr` through `pack`, for
/// commands that cannot give up the context while they write (glReadPixels, glGetTexImage
/// hold a renderer or a texture): the client's pointer (NULL: nothing is written), or the
/// address of offset `ptr` in the pack buffer's store after the checks. The address is valid
/// until the next command that changes buffer objects.
pub(crate) fn pack_ptr(
    buffers: &mut crate::context::buffer::BufferState,
    pack: &PixelStore,
    ptr: *mut c_void,
    n: usize,
) -> Result<*mut u8, GLenum> {
    if pack.buffer == 0 {
        return Ok(ptr as *mut u8);
    }
    let b = buffers.get_mut(pack.buffer).ok_or(GL_INVALID_OPERATION)?;
    if b.mapped {
        return Err(GL_INVALID_OPERATION);
    }
    let r = range(ptr as usize, n, b.data.len())?;
    Ok(b.data[r].as_mut_ptr())
}

/// For glPixelMap*/glGetPixelMap* with a bound buffer: the offset must be a multiple of the
/// value's size (`align` bytes), else GL_INVALID_OPERATION.
pub(crate) fn check_aligned(store: &PixelStore, ptr: *const c_void, align: usize) -> Result<(), GLenum> {
    if store.buffer != 0 && (ptr as usize) % align != 0 {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(())
}

/// `store` without its buffer binding: what the packing/unpacking code that receives bytes
/// already resolved by this module sees.
pub(crate) fn resolved(store: &PixelStore) -> PixelStore {
    PixelStore { buffer: 0, ..*store }
}

#[cfg(test)]
mod tests {
    use super::range;

    #[test]
    fn ranges_past_the_end_or_wrapping_are_invalid_operation() {
        assert_eq!(range(0, 16, 16), Ok(0..16));
        assert_eq!(range(4, 12, 16), Ok(4..16));
        assert_eq!(range(16, 0, 16), Ok(16..16));
        assert!(range(5, 12, 16).is_err());
        assert!(range(usize::MAX, 2, 16).is_err());
    }
}
