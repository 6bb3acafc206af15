//! Point coverage: a `size` x `size` square of pixels starting at (x0, y0) (3.3).

use crate::base::geom::Rect;

/// The pixels of a point square, clipped to `r`.
pub fn square(x0: i32, y0: i32, size: i32, r: Rect) -> Rect {
    Rect { x0, y0, x1: x0.saturating_add(size), y1: y0.saturating_add(size) }.intersect(r)
}
