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

/// Cache-line size the storage is aligned to.
const ALIGN: usize = 64;

/// A fixed-length buffer of `T` starting on an [`ALIGN`]-byte boundary: a `Vec` with a few
/// extra elements in front, so no unsafe allocation code is needed.
pub struct PixelBuf<T> {
    buf: Vec<T>,
    /// Elements skipped at the front of `buf`.
    off: usize,
}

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
        Some(PixelBuf { buf, off })
    }
}

impl<T: Clone> Clone for PixelBuf<T> {
    /// A copy in its own aligned allocation (aborts if memory is short, as `Vec::clone`).
    fn clone(&self) -> Self {
        let Some(first) = self.first() else { return PixelBuf { buf: Vec::new(), off: 0 } };
        let mut out = PixelBuf::try_new(self.len(), first.clone()).expect("out of memory");
        out.clone_from_slice(self);
        out
    }
}

impl<T> Deref for PixelBuf<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.buf[self.off..]
    }
}

impl<T> DerefMut for PixelBuf<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.buf[self.off..]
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
