//! glBlitFramebuffer's mapping from destination pixels to source positions (EXT_framebuffer_blit,
//! 4.3.3 of GL 3.0): the destination rectangle (x0, y0)-(x1, y1) is the source rectangle
//! stretched, mirrored where a rectangle's corners are given in decreasing order.
//! Destination pixel x samples the source at
//! `u = src0 + (x + 0.5 - dst0) * (src1 - src0) / (dst1 - dst0)`
//! (the destination pixel's centre carried to the source), computed in f64. NEAREST takes the
//! source pixel containing u; a destination pixel whose source pixel is outside the read
//! framebuffer, or outside the source rectangle, is not written (Mesa clips the rectangles
//! so: both rectangles are cut to their framebuffers, the other one proportionally). LINEAR
//! interpolates between the source pixel centres around u, clamped to the read framebuffer's
//! edge pixels (as a texture sampler with CLAMP_TO_EDGE, which Mesa's blits use).

/// One axis of a blit.
#[derive(Clone, Copy, Debug)]
pub struct Axis {
    pub src0: i32,
    pub src1: i32,
    pub dst0: i32,
    pub dst1: i32,
}

impl Axis {
    /// The destination pixels the blit covers along this axis (before clipping to the draw
    /// framebuffer), lowest first.
    pub fn dst_range(&self) -> (i32, i32) {
        (self.dst0.min(self.dst1), self.dst0.max(self.dst1))
    }

    /// Whether source and destination have the same extent and direction (a plain copy).
    pub fn is_copy(&self) -> bool {
        self.src1 - self.src0 == self.dst1 - self.dst0
    }

    /// The source position (in pixels, centres at i + 0.5) destination pixel `x` samples.
    #[inline]
    pub fn source(&self, x: i32) -> f64 {
        let scale = (self.src1 as f64 - self.src0 as f64) / (self.dst1 as f64 - self.dst0 as f64);
        self.src0 as f64 + (x as f64 + 0.5 - self.dst0 as f64) * scale
    }

    /// The source pixel NEAREST takes for destination pixel `x`, if it lies in the source
    /// rectangle and in `0..size` (the read framebuffer).
    #[inline]
    pub fn nearest(&self, x: i32, size: i32) -> Option<i32> {
        let s = if self.is_copy() { x - self.dst0 + self.src0 } else { self.source(x).floor() as i32 };
        let (lo, hi) = (self.src0.min(self.src1), self.src0.max(self.src1));
        (s >= lo && s < hi && s >= 0 && s < size).then_some(s)
    }

    /// LINEAR's two source pixels and the weight of the second for destination pixel `x`
    /// (pixels clamped into `0..size`), or None when the pixel NEAREST would take is outside
    /// the source rectangle or the read framebuffer (the destination pixel is not written).
    #[inline]
    pub fn linear(&self, x: i32, size: i32) -> Option<(i32, i32, f32)> {
        self.nearest(x, size)?;
        let u = self.source(x) - 0.5;
        let i0 = u.floor();
        let w = (u - i0) as f32;
        let c = |i: f64| (i as i64).clamp(0, size as i64 - 1) as i32;
        Some((c(i0), c(i0 + 1.0), w))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copies_mirrors_and_stretches() {
        // A plain copy with an offset.
        let a = Axis { src0: 2, src1: 6, dst0: 10, dst1: 14 };
        assert!(a.is_copy());
        assert_eq!((10..14).map(|x| a.nearest(x, 100).unwrap()).collect::<Vec<_>>(), [2, 3, 4, 5]);
        assert_eq!(a.nearest(14, 100), None);
        // Mirrored: the destination runs right to left.
        let m = Axis { src0: 0, src1: 4, dst0: 4, dst1: 0 };
        assert_eq!(m.dst_range(), (0, 4));
        assert_eq!((0..4).map(|x| m.nearest(x, 100).unwrap()).collect::<Vec<_>>(), [3, 2, 1, 0]);
        // Doubled: each source pixel twice.
        let d = Axis { src0: 0, src1: 2, dst0: 0, dst1: 4 };
        assert_eq!((0..4).map(|x| d.nearest(x, 100).unwrap()).collect::<Vec<_>>(), [0, 0, 1, 1]);
        // Halved: destination centres 0.5 and 1.5 carry to source positions 1 and 3.
        let h = Axis { src0: 0, src1: 4, dst0: 0, dst1: 2 };
        assert_eq!((0..2).map(|x| h.nearest(x, 100).unwrap()).collect::<Vec<_>>(), [1, 3]);
        // Source outside the read framebuffer: not written.
        assert_eq!(a.nearest(11, 3), None);
        assert_eq!(a.nearest(11, 4), Some(3));
        // LINEAR between centres: doubling samples at 0.25, 0.75, 1.25, 1.75 (minus 0.5).
        let l: Vec<_> = (0..4).map(|x| d.linear(x, 2).unwrap()).collect();
        assert_eq!(l, [(0, 0, 0.75), (0, 1, 0.25), (0, 1, 0.75), (1, 1, 0.25)]);
    }
}
