//! Pixel geometry every stage shares: the tile size, rectangles of pixels, and the
//! attribute and depth planes that setup makes and the fragment stages evaluate.

/// Tile edge in pixels: the unit of binning (`raster::bins`), of the framebuffer's lazy
/// clears and of the copy-out.
pub const TILE: i32 = 64;

/// An attribute plane: value at pixel (x, y) is `a0 + dx*(x - ref_x) + dy*(y - ref_y)`,
/// `a0` being the value at the reference pixel's centre; results clamp to [min, max].
///
/// `repr(C)`: setup's AVX2 path stores the first four fields as one vector.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Plane {
    pub a0: f32,
    pub dx: f32,
    pub dy: f32,
    pub min: f32,
    pub max: f32,
}

/// Depth plane in depth-buffer units (already scaled by 2^bits - 1), in f64 so that 24- and
/// 32-bit buffers keep their precision across the bounding box.
#[derive(Clone, Copy, Debug, Default)]
pub struct DepthPlane {
    pub a0: f64,
    pub dx: f64,
    pub dy: f64,
    pub min: f64,
    pub max: f64,
}

/// A rectangle of pixels, `x0..x1` by `y0..y1` (exclusive ends).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Rect {
    /// The common part; when there is none, an empty rectangle that is never inverted
    /// (x1 >= x0, y1 >= y0), so that a width or a slice range taken from it is never negative.
    pub fn intersect(self, o: Rect) -> Rect {
        let (x0, y0) = (self.x0.max(o.x0), self.y0.max(o.y0));
        Rect { x0, y0, x1: self.x1.min(o.x1).max(x0), y1: self.y1.min(o.y1).max(y0) }
    }
    pub fn is_empty(self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }
}
