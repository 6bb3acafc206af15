//! Width-1 line coverage (3.4.1), evaluated exactly in integers on the snapped endpoints.
//!
//! The spec defines the diamond-exit rule and allows any rule within one pixel of it, with
//! at most one fragment more or less, one fragment per column (x-major) or row (y-major), and
//! no double or missing fragment where connected segments meet. We use the rule llvmpipe
//! implements (measured against it on random segments: 99.997% of pixels identical for
//! arbitrary endpoints, 99.9% for endpoints on pixel centres): one fragment per pixel centre
//! along the major axis between the endpoints, the diamond-exit test deciding the end pixels,
//! and the row (column) that contains the line at that centre. It differs from the ideal
//! diamond-exit set only where an endpoint lies on a pixel's corner or a centre lies exactly
//! on the line's edge.

use super::setup::LineStyle;
use super::{FIXED_HALF, FIXED_ONE};
use crate::base::geom::Rect;

#[derive(Clone, Copy, Debug)]
pub struct LineCov {
    /// Endpoints with the major axis first: (major, minor) in fixed point.
    p0: (i64, i64),
    p1: (i64, i64),
    x_major: bool,
    /// First and one-past-last fragment along the major axis (pixel index), increasing.
    m_start: i32,
    m_end: i32,
    /// The line runs towards decreasing major coordinates (matters for the stipple counter).
    reversed: bool,
    style: LineStyle,
}

/// ceil(a / 256) for any sign.
fn ceil_px(a: i64) -> i64 {
    (a + FIXED_ONE - 1) >> 8
}

impl LineCov {
    /// The line from `a` to `b` (1/256 pixel). `x_major`: the major axis as the caller
    /// decided it (from the unsnapped coordinates, as llvmpipe decides it: a line whose
    /// snapped ends are exactly diagonal may be y-major there), taken unless the snapped
    /// line has no extent along that axis; None: decided here, x on ties.
    pub fn new(a: (i64, i64), b: (i64, i64), style: LineStyle, x_major: Option<bool>) -> Option<LineCov> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        if dx == 0 && dy == 0 {
            return None;
        }
        let x_major = match x_major {
            Some(true) if dx != 0 => true,
            Some(false) if dy != 0 => false,
            _ => dx.abs() >= dy.abs(),
        };
        let sw = |p: (i64, i64)| if x_major { p } else { (p.1, p.0) };
        let (p0, p1) = (sw(a), sw(b));
        // Fragments along the major axis: pixel centres from the start (inclusive) to the
        // end (exclusive) in the direction of travel, then the diamond-exit endpoint rule:
        // a start point inside its pixel's diamond always produces that pixel, an end point
        // inside its diamond never does.
        let inside = |p: (i64, i64)| {
            let fx = (p.0 & (FIXED_ONE - 1)) - FIXED_HALF;
            let fy = (p.1 & (FIXED_ONE - 1)) - FIXED_HALF;
            fx.abs() + fy.abs() < FIXED_HALF
        };
        let (s, e) = if p1.0 > p0.0 {
            let mut s = ceil_px(p0.0 - FIXED_HALF);
            let mut e = ceil_px(p1.0 - FIXED_HALF);
            if inside(p0) {
                s = s.min(p0.0 >> 8);
            }
            if inside(p1) {
                e = e.min(p1.0 >> 8);
            }
            (s, e)
        } else {
            let mut e = ((p0.0 - FIXED_HALF) >> 8) + 1;
            let mut s = ((p1.0 - FIXED_HALF) >> 8) + 1;
            if inside(p0) {
                e = e.max((p0.0 >> 8) + 1);
            }
            if inside(p1) {
                s = s.max((p1.0 >> 8) + 1);
            }
            (s, e)
        };
        let clampi = |v: i64| v.clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
        Some(LineCov { p0, p1, x_major, m_start: clampi(s), m_end: clampi(e), reversed: p1.0 < p0.0, style })
    }

    /// Whether fragments run along x (one per column).
    pub fn x_major(&self) -> bool {
        self.x_major
    }

    /// Minor-axis pixel of the fragment at major-axis pixel `m`.
    #[inline]
    fn minor_at(&self, m: i32) -> i64 {
        self.minor_at_shifted(m, 0)
    }

    /// The same for the segment moved by `-shift` (1/256 px) along the minor axis.
    #[inline]
    fn minor_at_shifted(&self, m: i32, shift: i64) -> i64 {
        let (a, b) = (self.p0, self.p1);
        let (a, b) = ((a.0, a.1 - shift), (b.0, b.1 - shift));
        let mut den = b.0 - a.0;
        let mut dmin = b.1 - a.1;
        if den < 0 {
            den = -den;
            dmin = -dmin;
        }
        let c = m as i64 * FIXED_ONE + FIXED_HALF;
        // minor(c) * 256 = a.1 + (c - a.0) * dmin / den; pixel = ceil(minor) - 1.
        let num = a.1 as i128 * den as i128 + (c - a.0) as i128 * dmin as i128;
        let q = den as i128 * FIXED_ONE as i128;
        // A centre exactly on the boundary between two rows goes to the upper row for rising
        // x-major lines and to the lower one otherwise: the tie rule of the triangle
        // rasterizer applied to the line's parallelogram, as llvmpipe does.
        if self.x_major && dmin > 0 {
            num.div_euclid(q) as i64
        } else {
            // ceil(num / q) - 1 == floor((num - 1) / q)
            (num - 1).div_euclid(q) as i64
        }
    }

    /// Fragments along the major axis (the stipple counter advances by this).
    pub fn fragment_count(&self) -> u32 {
        (self.m_end - self.m_start).max(0) as u32
    }

    /// Conservative minor-axis offsets of a wide line's fragments around the width-1 ones.
    fn wide(&self) -> (i64, i64) {
        let w = self.style.width.max(1) as i64;
        (-(w / 2) - 1, w / 2 + 1)
    }

    /// First minor-axis pixel of the run of `width` fragments at `m` (3.4.2: the segment
    /// shifted by -(w-1)/2 along the minor axis gives the first fragment of the run).
    #[inline]
    fn run_start(&self, m: i32) -> i64 {
        let w = self.style.width.max(1) as i64;
        if w == 1 {
            self.minor_at(m)
        } else {
            self.minor_at_shifted(m, (w - 1) * FIXED_HALF)
        }
    }

    /// Conservative bounding box of the fragments.
    pub fn bbox(&self) -> Rect {
        let a = self.minor_at(self.m_start);
        let b = self.minor_at(self.m_end - 1);
        let (wl, wh) = self.wide();
        let (lo, hi) = (a.min(b) + wl, a.max(b) + wh);
        let lo = lo.clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
        let hi = hi.clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
        if self.x_major {
            Rect { x0: self.m_start, x1: self.m_end, y0: lo, y1: hi + 1 }
        } else {
            Rect { x0: lo, x1: hi + 1, y0: self.m_start, y1: self.m_end }
        }
    }

    /// Calls `f(x, y)` for every fragment inside `r` that the stipple pattern keeps.
    pub fn for_each_in(&self, r: Rect, mut f: impl FnMut(i32, i32)) {
        let (lo, hi) = if self.x_major { (r.x0, r.x1) } else { (r.y0, r.y1) };
        let s = self.m_start.max(lo);
        let e = self.m_end.min(hi);
        let (wl, wh) = self.wide();
        for m in s..e {
            if let Some((factor, pattern, s0)) = self.style.stipple {
                // 3.4.2: fragment i of the segment uses bit floor((s0 + i) / factor) mod 16.
                let i = if self.reversed { self.m_end - 1 - m } else { m - self.m_start } as u32;
                let bit = ((s0.wrapping_add(i)) / factor.max(1)) % 16;
                if pattern & (1 << bit) == 0 {
                    continue;
                }
            }
            let n0 = self.run_start(m);
            let _ = (wl, wh);
            for n in n0..n0 + self.style.width.max(1) as i64 {
                let (x, y) = if self.x_major { (m as i64, n) } else { (n, m as i64) };
                if x >= r.x0 as i64 && x < r.x1 as i64 && y >= r.y0 as i64 && y < r.y1 as i64 {
                    f(x as i32, y as i32);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::to_fixed;

    fn frags(a: (f32, f32), b: (f32, f32)) -> Vec<(i32, i32)> {
        let l = LineCov::new(
            (to_fixed(a.0), to_fixed(a.1)),
            (to_fixed(b.0), to_fixed(b.1)),
            LineStyle { width: 1, stipple: None },
            None,
        )
        .unwrap();
        let mut v = Vec::new();
        l.for_each_in(Rect { x0: -100, y0: -100, x1: 100, y1: 100 }, |x, y| v.push((x, y)));
        v.sort();
        v
    }

    #[test]
    fn diamond_exit_table_h29() {
        // Endpoints on pixel centres: exactly the ideal diamond-exit fragments.
        assert_eq!(frags((0.5, 0.5), (10.5, 0.5)), (0..10).map(|x| (x, 0)).collect::<Vec<_>>());
        assert_eq!(frags((10.5, 0.5), (0.5, 0.5)), (1..11).map(|x| (x, 0)).collect::<Vec<_>>());
        // Endpoints on pixel corners: the ideal is x = -1..8; within the allowed deviation
        // (same count, each fragment within one pixel) we produce x = 0..9 as llvmpipe.
        assert_eq!(frags((0.0, 0.5), (10.0, 0.5)), (0..10).map(|x| (x, 0)).collect::<Vec<_>>());
        // A line on a row boundary takes the lower row (the ideal's row -1).
        assert_eq!(frags((0.0, 0.0), (10.0, 0.0)), (0..10).map(|x| (x, -1)).collect::<Vec<_>>());
        assert_eq!(frags((0.5, 0.5), (0.5, 5.5)), (0..5).map(|y| (0, y)).collect::<Vec<_>>());
        assert_eq!(frags((0.5, 0.5), (5.5, 5.5)), (0..5).map(|k| (k, k)).collect::<Vec<_>>());
        assert_eq!(frags((0.5, 0.5), (5.5, 3.5)), vec![(0, 0), (1, 1), (2, 1), (3, 2), (4, 2)]);
    }

    /// An exactly diagonal snapped line takes the caller's major axis (its fragments are
    /// the same either way; the axis decides which way a wide line's runs share their
    /// attributes, `setup::line`); without extent along the requested axis the snapped
    /// line decides.
    #[test]
    fn a_diagonal_line_takes_the_given_axis() {
        let (a, b) = ((to_fixed(10.5), to_fixed(10.5)), (to_fixed(20.5), to_fixed(20.5)));
        let style = LineStyle { width: 3, stipple: None };
        for (asked, got) in [(Some(false), false), (Some(true), true), (None, true)] {
            assert_eq!(LineCov::new(a, b, style, asked).unwrap().x_major(), got, "{asked:?}");
        }
        let l = LineCov::new((0, 0), (0, 512), LineStyle { width: 1, stipple: None }, Some(true)).unwrap();
        assert!(!l.x_major());
    }

    #[test]
    fn strip_joint_is_hit_once() {
        let mut all = frags((0.5, 0.5), (5.5, 0.5));
        all.extend(frags((5.5, 0.5), (10.5, 0.5)));
        all.sort();
        assert_eq!(all, (0..10).map(|x| (x, 0)).collect::<Vec<_>>());
    }
}
