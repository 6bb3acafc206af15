//! Pixel storage whose first element sits on a 64-byte cache-line boundary.
//!
//! The fragment stages read and write a block's rows 8 pixels (32 bytes of 8-bit color or
//! 24-bit depth) at a time, at x multiples of 8. A plain `Vec` of a frame-sized buffer
//! comes from mmap through malloc and starts 16 bytes into a page, so every other 32-byte
//! row access split two cache lines, and a row loaded right after the previous
//! primitive stored it could not be forwarded from that store. Aligning the start
//! measured fill 38.9 -> 33.4 ms, gears 1.05 -> 0.93 ms, blend_fog 32.7 -> 30.8 ms
//! (medians of 5 alternated runs; images identical).

use std::ops::{Deref, DerefMut};
use std::sync::Arc;

/// Cache-line size the storage is aligned to.
const ALIGN: usize = 64;

/// The allocation: a `Vec`'s parts, freed when the last handle goes.
struct Alloc<T> {
    ptr: *mut T,
    len: usize,
    cap: usize,
}

impl<T> Drop for Alloc<T> {
    fn drop(&mut self) {
        // SAFETY: the parts of a Vec taken apart in `PixelBuf::try_new`, rebuilt once.
        drop(unsafe { Vec::from_raw_parts(self.ptr, self.len, self.cap) });
    }
}

// SAFETY: `Alloc` owns its elements like the Vec it was; it is only freed (never read).
unsafe impl<T: Send> Send for Alloc<T> {}
// SAFETY: as above.
unsafe impl<T: Send> Sync for Alloc<T> {}

/// A fixed-length buffer of `T` starting on an `ALIGN`-byte boundary: a `Vec` with a few
/// extra elements in front, held by reference count so that a drawable's buffers can be
/// shared by the contexts drawing into it ([`PixelBuf::share`]).
pub struct PixelBuf<T> {
    alloc: Arc<Alloc<T>>,
    /// The first element, `ALIGN`-aligned.
    start: *mut T,
    len: usize,
}

// SAFETY: a handle is used like the `Vec` it came from; handles made by `share` rely on the
// contract stated there.
unsafe impl<T: Send> Send for PixelBuf<T> {}
// SAFETY: as above.
unsafe impl<T: Sync + Send> Sync for PixelBuf<T> {}

impl<T: Clone> PixelBuf<T> {
    /// `n` copies of `v`, or None if the allocation fails (never aborts).
    pub fn try_new(n: usize, v: T) -> Option<Self> {
        let size = std::mem::size_of::<T>();
        let pad = if size == 0 || ALIGN % size != 0 { 0 } else { ALIGN / size - 1 };
        let mut buf = Vec::new();
        buf.try_reserve_exact(n.checked_add(pad)?).ok()?;
        let mis = buf.as_ptr() as usize % ALIGN;
        // A `T`-aligned address is a whole number of elements short of the boundary when
        // the element size divides the alignment (every pixel type here); otherwise the
        // start stays where it is.
        let off = if pad == 0 || mis == 0 || (ALIGN - mis) % size != 0 { 0 } else { (ALIGN - mis) / size };
        buf.resize(off + n, v);
        let mut buf = std::mem::ManuallyDrop::new(buf);
        let (ptr, len, cap) = (buf.as_mut_ptr(), buf.len(), buf.capacity());
        // SAFETY: `off + n` elements were initialised, so `off` is within the allocation.
        let start = unsafe { ptr.add(off) };
        Some(PixelBuf { alloc: Arc::new(Alloc { ptr, len, cap }), start, len: n })
    }
}

impl<T> PixelBuf<T> {
    /// A buffer of no elements.
    fn empty() -> Self {
        let mut v = std::mem::ManuallyDrop::new(Vec::<T>::new());
        let ptr = v.as_mut_ptr();
        PixelBuf { alloc: Arc::new(Alloc { ptr, len: 0, cap: v.capacity() }), start: ptr, len: 0 }
    }

    /// Another handle on the same storage.
    ///
    /// # Safety
    /// The storage is then reachable through both handles (and their slices): the caller
    /// makes sure that no two accesses through different handles ever overlap in time, one
    /// of them a write (a shared framebuffer's pixels are only reached by the raster
    /// threads' segments, which run one at a time, or under `FbShare`'s exclusive access).
    pub unsafe fn share(&self) -> PixelBuf<T> {
        PixelBuf { alloc: Arc::clone(&self.alloc), start: self.start, len: self.len }
    }

    /// Whether `other` is a handle on the same storage.
    pub fn same_storage(&self, other: &PixelBuf<T>) -> bool {
        Arc::ptr_eq(&self.alloc, &other.alloc)
    }

    /// The first element, without making a reference to the storage (which another thread
    /// may be writing through a raw pointer).
    pub fn as_raw(&self) -> *mut T {
        self.start
    }
}

impl<T: Clone> Clone for PixelBuf<T> {
    /// A copy in its own aligned allocation (aborts if memory is short, as `Vec::clone`).
    fn clone(&self) -> Self {
        let Some(first) = self.first() else { return PixelBuf::empty() };
        let mut out = PixelBuf::try_new(self.len(), first.clone()).expect("out of memory");
        out.clone_from_slice(self);
        out
    }
}

impl<T> Deref for PixelBuf<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        // SAFETY: `len` initialised elements from `start`, kept alive by `alloc`; see
        // `share` for handles on shared storage.
        unsafe { std::slice::from_raw_parts(self.start, self.len) }
    }
}

impl<T> DerefMut for PixelBuf<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        // SAFETY: as in `deref`; `&mut self` excludes other uses of this handle.
        unsafe { std::slice::from_raw_parts_mut(self.start, self.len) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_on_a_cache_line_with_the_asked_length() {
        for n in [1usize, 7, 1000, 1 << 20] {
            let a = PixelBuf::try_new(n, 5u32).unwrap();
            assert_eq!(a.len(), n);
            assert_eq!(a.as_ptr() as usize % ALIGN, 0, "u32 x {n}");
            assert!(a.iter().all(|&v| v == 5));
            let b = PixelBuf::try_new(n, [0.5f32; 4]).unwrap();
            assert_eq!((b.len(), b.as_ptr() as usize % ALIGN), (n, 0));
            let c = PixelBuf::try_new(n, 1u8).unwrap();
            assert_eq!((c.len(), c.as_ptr() as usize % ALIGN), (n, 0));
        }
        let d = PixelBuf::try_new(3, 2u16).unwrap();
        let e = d.clone();
        assert_eq!((&e[..], e.as_ptr() as usize % ALIGN), (&[2u16, 2, 2][..], 0));
        assert_eq!(PixelBuf::try_new(0, 0u16).unwrap().len(), 0);
        assert!(PixelBuf::try_new(usize::MAX, 0u8).is_none());
    }
}
