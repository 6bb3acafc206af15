//! Primitive setup: from snapped window-space vertices to a [`Prim`] record (coverage
//! description, bounding box, depth and attribute planes) ready for binning.

use super::{line::LineCov, FIXED_HALF, FIXED_ONE};
use crate::base::geom::{DepthPlane, Plane, Rect};

/// A vertex's window position after transform, clipping, division and viewport mapping.
/// `repr(C)`: the four-triangle set-up (`setup4`) loads it as one 32-byte vector.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C)]
pub struct WinPos {
    /// Snapped window x, y in 1/256 pixel (coverage).
    pub xf: i64,
    pub yf: i64,
    /// Unsnapped window x, y (attribute planes).
    pub x: f32,
    pub y: f32,
    /// Window z in [0, 1].
    pub z: f32,
    /// 1 / w_clip (positive for anything that survived clipping).
    pub inv_w: f32,
}

/// A vertex for setup: its window position and its varyings. Reads of the position fields
/// go through `Deref` (`v.xf`).
#[derive(Clone, Copy, Debug)]
pub struct WinVert<'a> {
    pub pos: WinPos,
    /// Varyings (colors, ...), as many as the draw uses.
    pub var: &'a [f32],
}

impl std::ops::Deref for WinVert<'_> {
    type Target = WinPos;
    fn deref(&self) -> &WinPos {
        &self.pos
    }
}

impl<'a> WinVert<'a> {
    /// The same vertex with other varyings.
    pub fn with_var<'b>(&self, var: &'b [f32]) -> WinVert<'b> {
        WinVert { pos: self.pos, var }
    }
}

/// One edge function `E(p) = a*x + b*y + c` over fixed-point pixel coordinates; a pixel
/// centre is inside when `E >= 0` (the tie-rule bias is folded into `c`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Edge {
    pub a: i64,
    pub b: i64,
    pub c: i64,
}

impl Edge {
    /// Edge from `p` to `q` of a counter-clockwise triangle (y up): inside is to the left.
    pub fn new(p: (i64, i64), q: (i64, i64)) -> Edge {
        let a = p.1 - q.1;
        let b = q.0 - p.0;
        let mut c = -(a * p.0 + b * p.1);
        // Tie rule: a centre exactly on an edge is in when the edge is a left edge or a
        // bottom edge in GL's y-up window coordinates, i.e. the top-left rule of a y-down
        // raster, which is what llvmpipe applies to OSMesa buffers (measured: hardcases
        // H02 reports the same owners). In y-up, for a counter-clockwise triangle, a left
        // edge runs downward (a > 0) and a bottom edge runs rightward (a == 0, b > 0).
        let owns_ties = a > 0 || (a == 0 && b > 0);
        if !owns_ties {
            c -= 1;
        }
        Edge { a, b, c }
    }

    /// The edge from `p` to `q` (inside to the left) without the tie-rule bias: `E` is the
    /// exact signed area, for antialiased coverage.
    pub fn line(p: (i64, i64), q: (i64, i64)) -> Edge {
        let a = p.1 - q.1;
        let b = q.0 - p.0;
        Edge { a, b, c: -(a * p.0 + b * p.1) }
    }

    /// The complement of `self` at integer points: `E' >= 0` exactly where `E < 0`.
    pub fn complement(self) -> Edge {
        Edge { a: -self.a, b: -self.b, c: -self.c - 1 }
    }

    /// Value at the lower-left corner of pixel (x, y).
    #[inline(always)]
    pub fn at_corner(&self, x: i32, y: i32) -> i64 {
        self.a * (x as i64 * FIXED_ONE) + self.b * (y as i64 * FIXED_ONE) + self.c
    }

    /// Value at the centre of pixel (x, y).
    #[inline(always)]
    pub fn at_pixel(&self, x: i32, y: i32) -> i64 {
        self.a * (x as i64 * FIXED_ONE + FIXED_HALF) + self.b * (y as i64 * FIXED_ONE + FIXED_HALF) + self.c
    }
}

/// How a primitive covers pixels.
#[derive(Clone, Copy, Debug)]
pub enum Coverage {
    /// Every pixel of the bounding box (pixel rectangles).
    Rect,
    /// The pixels of the bounding box whose bit is set: a bitmap, its bits from word `bits`
    /// of the frame's bit arena, laid out as `fragment::pixels::BitRows` over the box.
    Bitmap {
        bits: u32,
    },
    Triangle([Edge; 3]),
    /// A small triangle's coverage, computed at setup (`triangle::small_masks`): the masks
    /// of the 2 x 2 blocks from block (x0, y0), row-major. Triangles that cover no pixel
    /// are dropped there instead of being binned.
    Masks {
        x0: i32,
        y0: i32,
        m: [u64; 4],
    },
    Line(LineCov),
    /// A single-pixel point at (x, y) for size 1; square of `size` pixels otherwise.
    Point {
        x0: i32,
        y0: i32,
        size: i32,
    },
    /// An antialiased point: a disc of `radius` around the window position (3.3.1).
    SmoothPoint {
        cx: f32,
        cy: f32,
        radius: f32,
    },
    /// An antialiased line (3.4.3) of `width`: llvmpipe's rectangle and coverage
    /// (`smooth::aa_line_coverage`, see `smooth_line`), or with a stipple the area of the
    /// width's rectangle on the stipple's "on" pieces (`smooth::rect_square_coverage`).
    SmoothLine {
        seg: [f32; 4],
        width: f32,
        /// Line stipple: (factor, pattern, counter at the segment start).
        stipple: Option<(u32, u16, u32)>,
    },
    /// One fan triangle of an antialiased polygon (3.5.6): its fragments are the pixels it
    /// owns whose squares meet the polygon, with the area of the square inside the whole
    /// polygon as coverage. The frame's edge arena holds, from `edges`, the `n` boundary edges
    /// of the polygon (inside where `E >= 0`, no tie bias; shared by its fan triangles) and,
    /// from `own`, the `n_own` ownership edges of this triangle (a pixel belongs to it when
    /// its centre is inside all of them; the fan's triangles partition the plane, see
    /// `vertex::smooth_fill`).
    SmoothPolygon {
        edges: u32,
        n: u16,
        own: u32,
        n_own: u8,
    },
}

impl Prim {
    /// Whether its fragments carry a coverage that multiplies alpha.
    #[inline]
    pub fn is_smooth(&self) -> bool {
        matches!(self.cov, Coverage::SmoothPoint { .. } | Coverage::SmoothLine { .. } | Coverage::SmoothPolygon { .. })
    }
}

/// A set-up primitive, as binned.
#[derive(Clone, Copy, Debug)]
pub struct Prim {
    pub cov: Coverage,
    /// Pixels that may be covered, already clamped to the draw's clip rectangle.
    pub bbox: Rect,
    /// Reference pixel of all planes.
    pub ref_x: i32,
    pub ref_y: i32,
    pub z: DepthPlane,
    /// Attribute planes are a/w and the plane at `var_off` is 1/w.
    pub persp: bool,
    /// Offset of this primitive's planes in the frame's plane arena.
    pub var_off: u32,
    pub nvar: u16,
    /// Index of the draw-state snapshot.
    pub state: u32,
    /// A back-facing polygon's fragments (points, lines, bitmaps and pixel rectangles are
    /// front-facing): only the two-sided stencil stage reads it (EXT_stencil_two_side).
    pub back: bool,
}

/// Planes for `nvar` attributes from per-vertex values, given a linear map from vertex
/// weights to the gradient. `grad(f0, f1, f2) -> (dfdx, dfdy)` and the reference offset.
pub(super) struct PlaneBuilder {
    // Gradient of barycentric weights: d(w1)/dx, d(w1)/dy, d(w2)/dx, d(w2)/dy, with w0 = 1 - w1 - w2.
    pub(super) w1x: f64,
    pub(super) w1y: f64,
    pub(super) w2x: f64,
    pub(super) w2y: f64,
    // Reference pixel centre relative to vertex 0, in pixels.
    pub(super) rx: f64,
    pub(super) ry: f64,
}

impl PlaneBuilder {
    fn plane(&self, f0: f64, f1: f64, f2: f64) -> (f64, f64, f64) {
        let dx = (f1 - f0) * self.w1x + (f2 - f0) * self.w2x;
        let dy = (f1 - f0) * self.w1y + (f2 - f0) * self.w2y;
        (f0 + dx * self.rx + dy * self.ry, dx, dy)
    }
}

fn bbox_of(xs: &[i64], ys: &[i64]) -> Rect {
    let xmin = *xs.iter().min().unwrap();
    let xmax = *xs.iter().max().unwrap();
    let ymin = *ys.iter().min().unwrap();
    let ymax = *ys.iter().max().unwrap();
    // First pixel whose centre is >= min, last whose centre is <= max.
    let c = |v: i64| v.clamp(-(1 << 40), 1 << 40);
    Rect {
        x0: (c(xmin - FIXED_HALF + FIXED_ONE - 1) >> 8).clamp(i32::MIN as i64, i32::MAX as i64) as i32,
        y0: (c(ymin - FIXED_HALF + FIXED_ONE - 1) >> 8).clamp(i32::MIN as i64, i32::MAX as i64) as i32,
        x1: ((c(xmax - FIXED_HALF) >> 8) + 1).clamp(i32::MIN as i64, i32::MAX as i64) as i32,
        y1: ((c(ymax - FIXED_HALF) >> 8) + 1).clamp(i32::MIN as i64, i32::MAX as i64) as i32,
    }
}

/// Depth-buffer scale and the polygon offset (3.5.5) of a primitive, in buffer units.
#[derive(Clone, Copy, Debug)]
pub struct DepthArgs {
    /// 2^bits - 1 (1 without a depth buffer).
    pub max: f64,
    /// Added to every depth value; the result is clamped to [0, max].
    pub offset: f64,
}

impl DepthArgs {
    fn apply(&self, a0: f64, dx: f64, dy: f64, (min, max): (f64, f64)) -> DepthPlane {
        let o = if self.offset.is_finite() { self.offset } else { 0.0 };
        let cl = |v: f64| v.max(0.0).min(self.max);
        DepthPlane { a0: a0 + o, dx, dy, min: cl(min + o), max: cl(max + o) }
    }
}

/// How a line is drawn: its width in pixels (rounded, >= 1) and stipple.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStyle {
    pub width: i32,
    /// (repeat factor, pattern, counter at the segment's first fragment).
    pub stipple: Option<(u32, u16, u32)>,
}

/// The depth interval of a primitive in buffer units: within [0, depth_max] and finite
/// even for NaN vertex depths, so depth stages can convert without checks.
fn depth_range(zs: impl Iterator<Item = f32>, depth_max: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for z in zs {
        let z = if z.is_nan() { 0.0 } else { (z as f64).clamp(0.0, 1.0) };
        lo = lo.min(z);
        hi = hi.max(z);
    }
    if lo > hi {
        return (0.0, 0.0);
    }
    (lo * depth_max, hi * depth_max)
}

/// Push the attribute planes (1/w first when perspective), returning `persp`. `vals` and
/// `inv_w` have 2 (line) or 3 (triangle) entries.
fn push_planes(pb: &PlaneBuilder, vals: &[&[f32]], inv_w: &[f32], flat: Option<&[f32]>, out: &mut Vec<Plane>) -> bool {
    let n = vals.len();
    let nvar = vals[0].len();
    let persp = inv_w.iter().any(|&w| w != inv_w[0]);
    // Scale 1/w so the largest is 1: the quotient is unchanged and f32 cannot overflow.
    let wmax = inv_w.iter().fold(0.0f32, |m, &w| m.max(w)) as f64;
    let mut o = [1.0f64; 3];
    if persp {
        for i in 0..n {
            o[i] = inv_w[i] as f64 / wmax;
        }
    }
    let last = n - 1;
    let pl = |f0: f64, f1: f64, f2: f64| pb.plane(f0, f1, if n == 3 { f2 } else { f1 });
    if persp {
        let (a0, dx, dy) = pl(o[0], o[1], o[last]);
        out.push(Plane { a0: a0 as f32, dx: dx as f32, dy: dy as f32, min: 0.0, max: 0.0 });
    }
    for k in 0..nvar {
        // Flat shading replaces the leading varyings (the colors) by the provoking vertex's.
        if let Some(&v) = flat.and_then(|fl| fl.get(k)) {
            out.push(Plane { a0: v, dx: 0.0, dy: 0.0, min: v, max: v });
            continue;
        }
        let f = |i: usize| vals[i][k] as f64 * o[i];
        let (a0, dx, dy) = pl(f(0), f(1), f(last));
        let (mut mn, mut mx) = (f32::INFINITY, f32::NEG_INFINITY);
        for v in vals.iter() {
            mn = mn.min(v[k]);
            mx = mx.max(v[k]);
        }
        out.push(Plane { a0: a0 as f32, dx: dx as f32, dy: dy as f32, min: mn, max: mx });
    }
    persp
}

/// [`push_planes`] for a triangle, the same arithmetic in the same order (so the same
/// bits), without the generic two-or-three-vertex indexing.
#[inline(always)]
fn push_planes_tri(
    pb: &PlaneBuilder,
    vals: [&[f32]; 3],
    inv_w: [f32; 3],
    flat: Option<&[f32]>,
    out: &mut Vec<Plane>,
) -> bool {
    let persp = inv_w[1] != inv_w[0] || inv_w[2] != inv_w[0];
    out.reserve(vals[0].len() + 1);
    let mut o = [1.0f64; 3];
    if persp {
        let wmax = 0.0f32.max(inv_w[0]).max(inv_w[1]).max(inv_w[2]) as f64;
        o = inv_w.map(|w| w as f64 / wmax);
        let (a0, dx, dy) = pb.plane(o[0], o[1], o[2]);
        out.push(Plane { a0: a0 as f32, dx: dx as f32, dy: dy as f32, min: 0.0, max: 0.0 });
    }
    push_var_planes(pb, vals, o, flat, out);
    persp
}

/// The planes of a triangle's varyings (after its 1/w plane, if any), each value weighted
/// by `o` (its vertex's 1/w over the largest, or 1).
#[inline(always)]
pub(super) fn push_var_planes(
    pb: &PlaneBuilder,
    vals: [&[f32]; 3],
    o: [f64; 3],
    flat: Option<&[f32]>,
    out: &mut Vec<Plane>,
) {
    let nvar = vals[0].len();
    let (a, b, c) = (&vals[0][..nvar], &vals[1][..nvar], &vals[2][..nvar]);
    out.reserve(nvar);
    let nflat = flat.map_or(0, |f| f.len().min(nvar));
    if let Some(fl) = flat {
        for &v in &fl[..nflat] {
            out.push(Plane { a0: v, dx: 0.0, dy: 0.0, min: v, max: v });
        }
    }
    let mut k = nflat;
    #[cfg(target_arch = "x86_64")]
    if super::triangle::avx2() {
        while k + 4 <= nvar {
            // SAFETY: avx2() checked the CPU; k + 4 <= nvar, the length of a, b and c.
            unsafe { planes4_avx2(pb, [&a[k..k + 4], &b[k..k + 4], &c[k..k + 4]], o, out) };
            k += 4;
        }
    }
    for k in k..nvar {
        out.push(tri_plane(pb, [a[k], b[k], c[k]], o));
    }
}

/// One varying's plane from its three vertex values `v` (times the 1/w weights `o`).
#[inline(always)]
fn tri_plane(pb: &PlaneBuilder, v: [f32; 3], o: [f64; 3]) -> Plane {
    let (va, vb, vc) = (v[0], v[1], v[2]);
    let (a0, dx, dy) = pb.plane(va as f64 * o[0], vb as f64 * o[1], vc as f64 * o[2]);
    let mn = f32::INFINITY.min(va).min(vb).min(vc);
    let mx = f32::NEG_INFINITY.max(va).max(vb).max(vc);
    Plane { a0: a0 as f32, dx: dx as f32, dy: dy as f32, min: mn, max: mx }
}

/// Four consecutive varyings' planes as [`tri_plane`] makes them, in
/// f64 lanes with the same operations in the same order (no fused multiply-add), so the
/// same bits: `f = v * o`, `dx = (f1 - f0) w1x + (f2 - f0) w2x` (and dy), `a0 = (f0 + dx rx)
/// + dy ry`, rounded to f32; min and max of the three f32 values from +-infinity as
/// `f32::min`/`max` give them (the accumulator is never NaN, so `minps(v, acc)` is
/// `acc.min(v)`, equal zeros included).
///
/// # Safety
/// The CPU must have AVX2, and each of `v` must hold 4 values.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn planes4_avx2(pb: &PlaneBuilder, v: [&[f32]; 3], o: [f64; 3], out: &mut Vec<Plane>) {
    use std::arch::x86_64::*;
    debug_assert!(v.iter().all(|s| s.len() == 4));
    // SAFETY: four values each (the contract).
    let (va, vb, vc) =
        unsafe { (_mm_loadu_ps(v[0].as_ptr()), _mm_loadu_ps(v[1].as_ptr()), _mm_loadu_ps(v[2].as_ptr())) };
    let f0 = _mm256_mul_pd(_mm256_cvtps_pd(va), _mm256_set1_pd(o[0]));
    let f1 = _mm256_mul_pd(_mm256_cvtps_pd(vb), _mm256_set1_pd(o[1]));
    let f2 = _mm256_mul_pd(_mm256_cvtps_pd(vc), _mm256_set1_pd(o[2]));
    let (d1, d2) = (_mm256_sub_pd(f1, f0), _mm256_sub_pd(f2, f0));
    let mul = |x: __m256d, w: f64| _mm256_mul_pd(x, _mm256_set1_pd(w));
    let dx = _mm256_add_pd(mul(d1, pb.w1x), mul(d2, pb.w2x));
    let dy = _mm256_add_pd(mul(d1, pb.w1y), mul(d2, pb.w2y));
    let a0 = _mm256_add_pd(_mm256_add_pd(f0, mul(dx, pb.rx)), mul(dy, pb.ry));
    let (a0, dx, dy) = (_mm256_cvtpd_ps(a0), _mm256_cvtpd_ps(dx), _mm256_cvtpd_ps(dy));
    let mn = _mm_min_ps(vc, _mm_min_ps(vb, _mm_min_ps(va, _mm_set1_ps(f32::INFINITY))));
    let mx = _mm_max_ps(vc, _mm_max_ps(vb, _mm_max_ps(va, _mm_set1_ps(f32::NEG_INFINITY))));
    // Transpose (a0, dx, dy, min) to one vector per plane.
    let (t0, t1) = (_mm_unpacklo_ps(a0, dx), _mm_unpacklo_ps(dy, mn));
    let (t2, t3) = (_mm_unpackhi_ps(a0, dx), _mm_unpackhi_ps(dy, mn));
    let rows = [_mm_movelh_ps(t0, t1), _mm_movehl_ps(t1, t0), _mm_movelh_ps(t2, t3), _mm_movehl_ps(t3, t2)];
    let mut maxes = [0.0f32; 4];
    // SAFETY: four floats.
    unsafe { _mm_storeu_ps(maxes.as_mut_ptr(), mx) };
    out.reserve(4);
    let len = out.len();
    for (i, r) in rows.iter().enumerate() {
        // SAFETY: reserved above; Plane is repr(C) with a0, dx, dy, min first, so the
        // vector fills those and the last field is written apart; then the length covers
        // four fully written planes.
        unsafe {
            let p = out.as_mut_ptr().add(len + i);
            _mm_storeu_ps(p as *mut f32, *r);
            std::ptr::addr_of_mut!((*p).max).write(maxes[i]);
        }
    }
    // SAFETY: the four planes after len are written.
    unsafe { out.set_len(len + 4) };
}

/// Set up a triangle. Vertices may come in either winding (culling is the caller's job).
/// Returns None for zero-area triangles or when nothing of it lies in `clip`. Planes refer
/// to a pixel of the bounding box within `view` (the viewport), not within `clip`, so the
/// scissor box never changes interpolated values (Appendix A, rule 2).
/// `flat` holds the provoking vertex's leading (color) varyings for GL_FLAT.
#[cfg(test)]
#[allow(clippy::too_many_arguments)]
pub fn triangle(
    v: [&WinVert; 3],
    flat: Option<&[f32]>,
    view: Rect,
    clip: Rect,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    triangle_in(
        [&v[0].pos, &v[1].pos, &v[2].pos],
        [v[0].var, v[1].var, v[2].var],
        flat,
        view,
        clip,
        depth,
        state,
        planes,
        None,
    )
}

/// Set up one fan triangle of an antialiased polygon as [`triangle`] does, but with `pixels`
/// (the pixels whose squares may meet the polygon, within the clip rectangle) as its box and
/// `cov` as its coverage; planes and their reference pixel are those of the aliased triangle.
#[allow(clippy::too_many_arguments)]
pub fn smooth_triangle(
    v: [&WinVert; 3],
    flat: Option<&[f32]>,
    view: Rect,
    pixels: Rect,
    cov: Coverage,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    let (p, var) = ([&v[0].pos, &v[1].pos, &v[2].pos], [v[0].var, v[1].var, v[2].var]);
    triangle_in(p, var, flat, view, pixels, depth, state, planes, Some(cov))
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn triangle_in(
    v: [&WinPos; 3],
    var: [&[f32]; 3],
    flat: Option<&[f32]>,
    view: Rect,
    clip: Rect,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
    smooth: Option<Coverage>,
) -> Option<Prim> {
    let depth_max = depth.max;
    let (x0, y0) = (v[0].xf, v[0].yf);
    let (dx1, dy1) = (v[1].xf - x0, v[1].yf - y0);
    let (dx2, dy2) = (v[2].xf - x0, v[2].yf - y0);
    let area = dx1 * dy2 - dx2 * dy1;
    if area == 0 {
        return None;
    }
    let pts = if area > 0 {
        [(v[0].xf, v[0].yf), (v[1].xf, v[1].yf), (v[2].xf, v[2].yf)]
    } else {
        [(v[0].xf, v[0].yf), (v[2].xf, v[2].yf), (v[1].xf, v[1].yf)]
    };
    let edges = [Edge::new(pts[0], pts[1]), Edge::new(pts[1], pts[2]), Edge::new(pts[2], pts[0])];
    let full = bbox_of(&[v[0].xf, v[1].xf, v[2].xf], &[v[0].yf, v[1].yf, v[2].yf]);
    let reference = full.intersect(view);
    let bbox = if smooth.is_some() { clip } else { full.intersect(clip) };
    if bbox.is_empty() {
        return None;
    }
    // Small triangles get their coverage here, and those covering no pixel centre (a
    // sixth of bench_list's) go no further: no planes, no bins, no rasterization.
    let cov = match smooth {
        Some(c) => c,
        None => match super::triangle::small_masks(&edges, bbox) {
            Some((_, _, [0, 0, 0, 0])) => return None,
            Some((x0, y0, m)) => Coverage::Masks { x0, y0, m },
            None => Coverage::Triangle(edges),
        },
    };
    // Barycentric gradients in pixels from the unsnapped positions, so attributes follow
    // the true triangle (as the f64 oracle and llvmpipe do); coverage uses the snapped ones.
    // If rounding made the unsnapped triangle degenerate, fall back to the snapped one.
    let s = FIXED_ONE as f64;
    let (bx0, by0) = (v[0].x as f64, v[0].y as f64);
    let (mut fx1, mut fy1) = (v[1].x as f64 - bx0, v[1].y as f64 - by0);
    let (mut fx2, mut fy2) = (v[2].x as f64 - bx0, v[2].y as f64 - by0);
    let mut area_px = fx1 * fy2 - fx2 * fy1;
    let (mut ox, mut oy) = (bx0, by0);
    if !(area_px.is_finite() && area_px != 0.0 && (area_px > 0.0) == (area > 0)) {
        (fx1, fy1, fx2, fy2) = (dx1 as f64 / s, dy1 as f64 / s, dx2 as f64 / s, dy2 as f64 / s);
        area_px = area as f64 / (s * s);
        (ox, oy) = (x0 as f64 / s, y0 as f64 / s);
    }
    let pb = PlaneBuilder {
        w1x: fy2 / area_px,
        w1y: -fx2 / area_px,
        w2x: -fy1 / area_px,
        w2y: fx1 / area_px,
        rx: (reference.x0 as f64 + 0.5) - ox,
        ry: (reference.y0 as f64 + 0.5) - oy,
    };
    let var_off = planes.len() as u32;
    let persp = push_planes_tri(&pb, var, [v[0].inv_w, v[1].inv_w, v[2].inv_w], flat, planes);
    let (za, zdx, zdy) = pb.plane(v[0].z as f64 * depth_max, v[1].z as f64 * depth_max, v[2].z as f64 * depth_max);
    let (zmin, zmax) = depth_range(v.iter().map(|p| p.z), depth_max);
    Some(Prim {
        back: false,
        cov,
        bbox,
        ref_x: reference.x0,
        ref_y: reference.y0,
        z: depth.apply(za, zdx, zdy, (zmin, zmax)),
        persp,
        var_off,
        nvar: var[0].len() as u16,
        state,
    })
}

/// Set up a triangle for a framebuffer with sample planes: as [`triangle_in`], but always
/// with its edges (no small-triangle masks, which are of pixel centres, and no dropping of
/// triangles that cover no centre: they may cover samples) and with every pixel whose square
/// meets the vertices' box as its box.
#[allow(clippy::too_many_arguments)]
pub(crate) fn triangle_ms(
    v: [&WinPos; 3],
    var: [&[f32]; 3],
    flat: Option<&[f32]>,
    view: Rect,
    clip: Rect,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    let (dx1, dy1) = (v[1].xf - v[0].xf, v[1].yf - v[0].yf);
    let (dx2, dy2) = (v[2].xf - v[0].xf, v[2].yf - v[0].yf);
    let area = dx1 * dy2 - dx2 * dy1;
    if area == 0 {
        return None;
    }
    let pts = if area > 0 {
        [(v[0].xf, v[0].yf), (v[1].xf, v[1].yf), (v[2].xf, v[2].yf)]
    } else {
        [(v[0].xf, v[0].yf), (v[2].xf, v[2].yf), (v[1].xf, v[1].yf)]
    };
    let edges = [Edge::new(pts[0], pts[1]), Edge::new(pts[1], pts[2]), Edge::new(pts[2], pts[0])];
    let xs = [v[0].xf, v[1].xf, v[2].xf];
    let ys = [v[0].yf, v[1].yf, v[2].yf];
    let c = |v: i64| v.clamp(-(1 << 40), 1 << 40);
    let px = |v: i64| (c(v) >> 8).clamp(i32::MIN as i64, i32::MAX as i64 - 1) as i32;
    let squares = Rect {
        x0: px(*xs.iter().min().unwrap()),
        y0: px(*ys.iter().min().unwrap()),
        x1: px(*xs.iter().max().unwrap()) + 1,
        y1: px(*ys.iter().max().unwrap()) + 1,
    };
    let bbox = squares.intersect(clip);
    if bbox.is_empty() {
        return None;
    }
    triangle_in(v, var, flat, view, bbox, depth, state, planes, Some(Coverage::Triangle(edges)))
}

/// Set up a width-1 line segment from `v[0]` to `v[1]` (diamond-exit rasterization).
/// `view` and `clip` as for [`triangle`].
#[allow(clippy::too_many_arguments)]
pub fn line(
    v: [&WinVert; 2],
    flat: Option<&[f32]>,
    view: Rect,
    clip: Rect,
    depth: DepthArgs,
    style: LineStyle,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    let depth_max = depth.max;
    // The major axis from the unsnapped window coordinates in f32, as llvmpipe decides it
    // (|dx| >= |dy|): cell outlines that are diagonal after snapping to 1/256 were y-major
    // there, and the runs of a wide line's fragments and their attributes follow the axis
    // (measured on the sweep's wide-line grid: 97.3% -> 98.5% of pixels equal to
    // llvmpipe's; its width-1 lines came out the same either way).
    let x_major = Some((v[1].x - v[0].x).abs() >= (v[1].y - v[0].y).abs());
    let cov = LineCov::new((v[0].xf, v[0].yf), (v[1].xf, v[1].yf), style, x_major)?;
    let reference = cov.bbox().intersect(view);
    let bbox = cov.bbox().intersect(clip);
    if bbox.is_empty() {
        return None;
    }
    // Attributes follow t along the segment (3.4.1). 3.4.1 projects the fragment centre on
    // the segment; we take t from the major-axis coordinate alone, as llvmpipe's line
    // parallelograms do (measured: wide lines match llvmpipe only this way, since the whole
    // run of fragments across the width then shares the centre's value; for width 1 the two
    // differ by a fraction of the attribute's change per pixel).
    let s = FIXED_ONE as f64;
    let dx = (v[1].xf - v[0].xf) as f64 / s;
    let dy = (v[1].yf - v[0].yf) as f64 / s;
    let (tx, ty) = if cov.x_major() { (1.0 / dx, 0.0) } else { (0.0, 1.0 / dy) };
    let pb = PlaneBuilder {
        w1x: tx,
        w1y: ty,
        w2x: 0.0,
        w2y: 0.0,
        rx: (reference.x0 as f64 + 0.5) - v[0].xf as f64 / s,
        ry: (reference.y0 as f64 + 0.5) - v[0].yf as f64 / s,
    };
    let var_off = planes.len() as u32;
    let persp = push_planes(&pb, &[v[0].var, v[1].var], &[v[0].inv_w, v[1].inv_w], flat, planes);
    let (z0, z1) = (v[0].z as f64 * depth_max, v[1].z as f64 * depth_max);
    let (za, zdx, zdy) = pb.plane(z0, z1, z1);
    Some(Prim {
        back: false,
        cov: Coverage::Line(cov),
        bbox,
        ref_x: reference.x0,
        ref_y: reference.y0,
        z: depth.apply(za, zdx, zdy, depth_range([v[0].z, v[1].z].into_iter(), depth_max)),
        persp,
        var_off,
        nvar: v[0].var.len() as u16,
        state,
    })
}

/// Set up an antialiased point of diameter `size` (3.3.1): the fragments whose squares meet the
/// disc, each with its covered area as coverage.
pub fn smooth_point(
    v: &WinVert,
    size: f32,
    clip: Rect,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    let r = size.max(1.0) * 0.5;
    let (cx, cy) = (v.x, v.y);
    if !(cx.is_finite() && cy.is_finite()) {
        return None;
    }
    let fl = |a: f32| (a.floor() as i64).clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
    let bbox = Rect { x0: fl(cx - r), y0: fl(cy - r), x1: fl(cx + r) + 1, y1: fl(cy + r) + 1 }.intersect(clip);
    if bbox.is_empty() {
        return None;
    }
    let var_off = planes.len() as u32;
    for &c in v.var {
        planes.push(Plane { a0: c, dx: 0.0, dy: 0.0, min: c, max: c });
    }
    let (z, _) = depth_range(std::iter::once(v.z), depth.max);
    Some(Prim {
        back: false,
        cov: Coverage::SmoothPoint { cx, cy, radius: r },
        bbox,
        ref_x: bbox.x0,
        ref_y: bbox.y0,
        z: depth.apply(z, 0.0, 0.0, (z, z)),
        persp: false,
        var_off,
        nvar: v.var.len() as u16,
        state,
    })
}

/// Set up an antialiased line (3.4.3) as llvmpipe draws one (3.4.3 leaves the coverage
/// computation to the implementation; measured against llvmpipe): a rectangle reaching
/// `aa_half_width` from the segment on each side and half a pixel past each end, whose
/// fragments (pixel centres inside it) take the coverage of `aa_line_coverage`. The
/// attributes interpolate along the rectangle, from the first endpoint's values at its near
/// end to the second's at its far end (llvmpipe stretches them so over the extra half pixel
/// at each end, rather than extrapolating), the same across the width. With a stipple the
/// coverage is the rectangle's area on the "on" pieces instead (see `Coverage::SmoothLine`).
#[allow(clippy::too_many_arguments)]
pub fn smooth_line(
    v: [&WinVert; 2],
    flat: Option<&[f32]>,
    width: f32,
    stipple: Option<(u32, u16, u32)>,
    view: Rect,
    clip: Rect,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    let seg = [v[0].x, v[0].y, v[1].x, v[1].y];
    if !seg.iter().all(|c| c.is_finite()) {
        return None;
    }
    let [x0, y0, x1, y1] = seg.map(|c| c as f64);
    let (dx, dy) = (x1 - x0, y1 - y0);
    let len = (dx * dx + dy * dy).sqrt();
    if !(len > 0.0 && len.is_finite()) {
        return None;
    }
    let (ux, uy) = (dx / len, dy / len);
    let reach = aa_half_width(width).max(width.max(1.0) as f64 * 0.5) + 1.0;
    let fl = |a: f64| (a.floor() as i64).clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
    let full = Rect {
        x0: fl(x0.min(x1) - reach),
        y0: fl(y0.min(y1) - reach),
        x1: fl(x0.max(x1) + reach) + 1,
        y1: fl(y0.max(y1) + reach) + 1,
    };
    let bbox = full.intersect(clip);
    if bbox.is_empty() {
        return None;
    }
    let reference = full.intersect(view);
    let (ref_x, ref_y) = if reference.is_empty() { (bbox.x0, bbox.y0) } else { (reference.x0, reference.y0) };
    // Weight of the second endpoint: 0 half a pixel before the first, 1 half a pixel past
    // the second.
    let span = len + 1.0;
    let pb = PlaneBuilder {
        w1x: ux / span,
        w1y: uy / span,
        w2x: 0.0,
        w2y: 0.0,
        rx: (ref_x as f64 + 0.5) - (x0 - 0.5 * ux),
        ry: (ref_y as f64 + 0.5) - (y0 - 0.5 * uy),
    };
    let var_off = planes.len() as u32;
    let persp = push_planes(&pb, &[v[0].var, v[1].var], &[v[0].inv_w, v[1].inv_w], flat, planes);
    let (z0, z1) = (v[0].z as f64 * depth.max, v[1].z as f64 * depth.max);
    let (za, zdx, zdy) = pb.plane(z0, z1, z1);
    Some(Prim {
        back: false,
        cov: Coverage::SmoothLine { seg, width, stipple },
        bbox,
        ref_x,
        ref_y,
        z: depth.apply(za, zdx, zdy, depth_range([v[0].z, v[1].z].into_iter(), depth.max)),
        persp,
        var_off,
        nvar: v[0].var.len() as u16,
        state,
    })
}

/// How far an antialiased line's coverage reaches from the segment, in pixels: llvmpipe's
/// half width plus half a pixel, and 1 for widths up to 1 (a width below 1 draws as 1).
pub fn aa_half_width(width: f32) -> f64 {
    if width <= 1.0 {
        1.0
    } else {
        0.5 * width as f64 + 0.5
    }
}

/// Set up a point of `size` pixels (already rounded, >= 1) as a square (3.3): odd sizes
/// centre on the pixel containing the position, even sizes on the nearest pixel corner.
pub fn point(
    v: &WinVert,
    size: i32,
    clip: Rect,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    let half = (size / 2) as i64;
    let (x, y) = if size % 2 == 1 {
        ((v.xf >> 8) - (size as i64 - 1) / 2, (v.yf >> 8) - (size as i64 - 1) / 2)
    } else {
        (((v.xf + FIXED_HALF) >> 8) - half, ((v.yf + FIXED_HALF) >> 8) - half)
    };
    let cl = |a: i64| a.clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
    let (x, y) = (cl(x), cl(y));
    let bbox = Rect { x0: x, y0: y, x1: x.saturating_add(size), y1: y.saturating_add(size) }.intersect(clip);
    if bbox.is_empty() {
        return None;
    }
    let var_off = planes.len() as u32;
    for &c in v.var {
        planes.push(Plane { a0: c, dx: 0.0, dy: 0.0, min: c, max: c });
    }
    let (z, _) = depth_range(std::iter::once(v.z), depth.max);
    Some(Prim {
        back: false,
        cov: Coverage::Point { x0: x, y0: y, size },
        bbox,
        ref_x: x,
        ref_y: y,
        z: depth.apply(z, 0.0, 0.0, (z, z)),
        persp: false,
        var_off,
        nvar: v.var.len() as u16,
        state,
    })
}

/// How a point sprite's texture coordinates are replaced (ARB/NV_point_sprite, 3.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpriteCoords {
    /// Bit k: the k-th sampled unit's coordinates (varyings `tex_off + 4k ..`) are replaced.
    pub replace: u8,
    /// NV_point_sprite's r: 0 (GL_ZERO, ARB_point_sprite's only mode), the vertex's s/q
    /// (GL_S) or its r/q (GL_R).
    pub r_mode: SpriteR,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpriteR {
    Zero,
    S,
    R,
}

/// Subpixel steps of a sprite's side: its size rounded to 1/256 pixel, at least one pixel
/// (as llvmpipe, whose sprite sizes are the same 8-bit subpixel values), so the sizes
/// supported are every multiple of 1/256 from 1 up.
pub fn sprite_side(size: f32) -> i64 {
    let s = (size as f64 * FIXED_ONE as f64).round();
    if s.is_nan() {
        FIXED_ONE
    } else {
        s.clamp(FIXED_ONE as f64, (crate::base::limits::MAX_POINT_SIZE as i64 * FIXED_ONE) as f64) as i64
    }
}

/// Set up a point sprite (ARB_point_sprite, 3.3): the fragments are the pixels whose
/// centres lie in the square of side `size` centred on the window position (left and bottom
/// sides in, right and top out, the triangles' tie rule, as llvmpipe; antialiasing is
/// ignored), and each unit of `coords.replace` gets
///   s = 1/2 + (x_f + 1/2 - x_w) / size,  t = 1/2 - (y_f + 1/2 - y_w) / size,
///   r = 0 (or the vertex's s or r, NV), q = 1,
/// as planes in x and y (computed in f64 from the unsnapped position); the other varyings
/// are constant as for any point. `tex_off` is the first texture varying.
#[allow(clippy::too_many_arguments)]
pub fn sprite_point(
    v: &WinVert,
    size: f32,
    coords: SpriteCoords,
    tex_off: usize,
    clip: Rect,
    depth: DepthArgs,
    state: u32,
    planes: &mut Vec<Plane>,
) -> Option<Prim> {
    if !(v.x.is_finite() && v.y.is_finite()) {
        return None;
    }
    let side = sprite_side(size);
    // The square in subpixels; pixel p is in when lo <= p * 256 + 128 < lo + side.
    let (lo_x, lo_y) = (v.xf - side / 2, v.yf - side / 2);
    let first = |lo: i64| (lo - FIXED_HALF + FIXED_ONE - 1).div_euclid(FIXED_ONE);
    let cl = |a: i64| a.clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
    let full =
        Rect { x0: cl(first(lo_x)), y0: cl(first(lo_y)), x1: cl(first(lo_x + side)), y1: cl(first(lo_y + side)) };
    let bbox = full.intersect(clip);
    if bbox.is_empty() {
        return None;
    }
    let (ref_x, ref_y) = (full.x0, full.y0);
    let size = side as f64 / FIXED_ONE as f64;
    let (xw, yw) = (v.x as f64, v.y as f64);
    // s and t at the centres of the first and last pixel columns / rows of the square.
    let s_at = |x: i32| 0.5 + (x as f64 + 0.5 - xw) / size;
    let t_at = |y: i32| 0.5 - (y as f64 + 0.5 - yw) / size;
    let var_off = planes.len() as u32;
    for (i, &c) in v.var.iter().enumerate() {
        let k = i.wrapping_sub(tex_off) / 4;
        let replaced = i >= tex_off && k < 8 && coords.replace >> k & 1 != 0;
        if !replaced {
            planes.push(Plane { a0: c, dx: 0.0, dy: 0.0, min: c, max: c });
            continue;
        }
        let unit = &v.var[tex_off + 4 * k..tex_off + 4 * k + 4];
        let p = match (i - tex_off) % 4 {
            0 => {
                let (a, b) = (s_at(full.x0), s_at(full.x1 - 1));
                Plane { a0: a as f32, dx: (1.0 / size) as f32, dy: 0.0, min: a.min(b) as f32, max: a.max(b) as f32 }
            }
            1 => {
                let (a, b) = (t_at(full.y0), t_at(full.y1 - 1));
                Plane { a0: a as f32, dx: 0.0, dy: (-1.0 / size) as f32, min: a.min(b) as f32, max: a.max(b) as f32 }
            }
            2 => {
                let q = if unit[3] != 0.0 { unit[3] } else { f32::MIN_POSITIVE };
                let r = match coords.r_mode {
                    SpriteR::Zero => 0.0,
                    SpriteR::S => unit[0] / q,
                    SpriteR::R => unit[2] / q,
                };
                Plane { a0: r, dx: 0.0, dy: 0.0, min: r, max: r }
            }
            _ => Plane { a0: 1.0, dx: 0.0, dy: 0.0, min: 1.0, max: 1.0 },
        };
        planes.push(p);
    }
    let (z, _) = depth_range(std::iter::once(v.z), depth.max);
    Some(Prim {
        back: false,
        cov: Coverage::Rect,
        bbox,
        ref_x,
        ref_y,
        z: depth.apply(z, 0.0, 0.0, (z, z)),
        persp: false,
        var_off,
        nvar: v.var.len() as u16,
        state,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32, var: &[f32]) -> WinVert<'_> {
        let pos = WinPos { xf: super::super::to_fixed(x), yf: super::super::to_fixed(y), x, y, z: 0.5, inv_w: 1.0 };
        WinVert { pos, var }
    }

    #[test]
    fn plane_reproduces_vertex_values() {
        let (a, b, c) = ([0.0f32], [1.0f32], [0.5f32]);
        let v = [wv(0.5, 0.5, &a), wv(10.5, 0.5, &b), wv(0.5, 10.5, &c)];
        let mut planes = Vec::new();
        let clip = Rect { x0: 0, y0: 0, x1: 64, y1: 64 };
        let d = DepthArgs { max: 1.0, offset: 0.0 };
        let p = triangle([&v[0], &v[1], &v[2]], None, clip, clip, d, 0, &mut planes).unwrap();
        assert_eq!((p.ref_x, p.ref_y), (0, 0));
        let pl = planes[0];
        // pixel (0,0) centre is vertex 0; pixel (10,0) centre is vertex 1.
        assert!((pl.a0 - 0.0).abs() < 1e-6);
        assert!((pl.a0 + pl.dx * 10.0 - 1.0).abs() < 1e-6);
        assert!((pl.a0 + pl.dy * 10.0 - 0.5).abs() < 1e-6);
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_planes_match_scalar() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut rng = crate::test_rng::XorShift(0x2545_f491_4f6c_dd1d);
        let mut next = move || rng.next();
        // Ordinary values, and on some triangles zeros of both signs, infinities and NaN
        // among them (the min/max order and the conversions).
        let special = [0.0f32, -0.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 1.0, -1.0, 1e30];
        for n in 0..20000 {
            let val = |next: &mut dyn FnMut() -> u64| {
                let r = next();
                if n % 3 == 0 && r % 4 == 0 {
                    special[(r >> 8) as usize % special.len()]
                } else {
                    ((r >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0) as f32
                }
            };
            let v: [[f32; 4]; 3] = std::array::from_fn(|_| std::array::from_fn(|_| val(&mut next)));
            let g = |next: &mut dyn FnMut() -> u64| ((next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 3.0;
            let pb = PlaneBuilder {
                w1x: g(&mut next),
                w1y: g(&mut next),
                w2x: g(&mut next),
                w2y: g(&mut next),
                rx: g(&mut next) * 20.0,
                ry: g(&mut next) * 20.0,
            };
            let o = if n % 2 == 0 { [1.0; 3] } else { [g(&mut next) + 1.6, g(&mut next) + 1.6, 1.0] };
            let mut got = Vec::new();
            // SAFETY: AVX2 checked above; four values each.
            unsafe { planes4_avx2(&pb, [&v[0], &v[1], &v[2]], o, &mut got) };
            for k in 0..4 {
                let want = tri_plane(&pb, [v[0][k], v[1][k], v[2][k]], o);
                let bits = |p: &Plane| [p.a0, p.dx, p.dy, p.min, p.max].map(f32::to_bits);
                let nan_eq = |x: [u32; 5], y: [u32; 5]| {
                    x.iter().zip(&y).all(|(&a, &b)| a == b || f32::from_bits(a).is_nan() && f32::from_bits(b).is_nan())
                };
                assert!(nan_eq(bits(&got[k]), bits(&want)), "{:?} vs {want:?} from {v:?} {o:?}", got[k]);
            }
        }
    }

    #[test]
    fn sprite_planes_give_the_spec_coordinates() {
        // ARB_point_sprite 3.3: s = 1/2 + (x_f + 1/2 - x_w) / size, t = 1/2 - (y_f + 1/2 -
        // y_w) / size, r = 0, q = 1, over the pixels whose centres lie in the square, in f64
        // here against the f32 planes.
        let clip = Rect { x0: 0, y0: 0, x1: 256, y1: 256 };
        let d = DepthArgs { max: 1.0, offset: 0.0 };
        // Colors (4), then two units' (s, t, r, q); the second is replaced.
        let var = [0.1, 0.2, 0.3, 0.4, 0.3, 0.6, 0.7, 2.0, 0.25, 0.5, 0.75, 2.0];
        for &(x, y, size) in &[(20.0f32, 30.0f32, 8.0f32), (21.3, 17.7, 10.5), (40.0, 20.0, 7.0), (100.1, 50.9, 3.25)] {
            for mode in [SpriteR::Zero, SpriteR::S, SpriteR::R] {
                let mut planes = Vec::new();
                let v = wv(x, y, &var);
                let c = SpriteCoords { replace: 0b10, r_mode: mode };
                let p = sprite_point(&v, size, c, 4, clip, d, 0, &mut planes).unwrap();
                assert!(matches!(p.cov, Coverage::Rect));
                let (x, y, size) = (x as f64, y as f64, size as f64);
                let mut n = 0;
                for py in 0..256 {
                    for px in 0..256 {
                        let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
                        let inside =
                            cx >= x - size / 2.0 && cx < x + size / 2.0 && cy >= y - size / 2.0 && cy < y + size / 2.0;
                        let in_box = px >= p.bbox.x0 && px < p.bbox.x1 && py >= p.bbox.y0 && py < p.bbox.y1;
                        assert_eq!(inside, in_box, "pixel ({px}, {py}) of ({x}, {y}) size {size}");
                        if !inside {
                            continue;
                        }
                        n += 1;
                        let at = |k: usize| {
                            let pl = planes[k];
                            pl.a0 as f64 + pl.dx as f64 * (px - p.ref_x) as f64 + pl.dy as f64 * (py - p.ref_y) as f64
                        };
                        let s = 0.5 + (cx - x) / size;
                        let t = 0.5 - (cy - y) / size;
                        assert!(
                            (at(8) - s).abs() < 1e-5 && (at(9) - t).abs() < 1e-5,
                            "({px}, {py}): {} {}",
                            at(8),
                            at(9)
                        );
                        let r = match mode {
                            SpriteR::Zero => 0.0,
                            SpriteR::S => 0.125,
                            SpriteR::R => 0.375,
                        };
                        assert_eq!((at(10), at(11)), (r, 1.0));
                        // The unit without replacement and the colors stay the vertex's.
                        for (k, &c) in var.iter().enumerate().take(8) {
                            assert_eq!(at(k), c as f64);
                        }
                    }
                }
                assert!(n > 0);
            }
        }
    }

    #[test]
    fn prim_size() {
        // Recorded per triangle: keep the antialiased-polygon variant from growing it.
        println!("Prim {} bytes", std::mem::size_of::<Prim>());
        assert!(std::mem::size_of::<Prim>() <= 168);
    }

    #[test]
    fn zero_area_is_dropped() {
        let a = [0.0f32];
        let v = [wv(10.5, 10.5, &a), wv(20.5, 20.5, &a), wv(30.5, 30.5, &a)];
        let clip = Rect { x0: 0, y0: 0, x1: 64, y1: 64 };
        let d = DepthArgs { max: 1.0, offset: 0.0 };
        assert!(triangle([&v[0], &v[1], &v[2]], None, clip, clip, d, 0, &mut Vec::new()).is_none());
    }

    #[test]
    fn small_triangles_carry_their_masks_and_empty_ones_are_dropped() {
        if !crate::raster::triangle::avx2() {
            return;
        }
        let a = [0.0f32];
        let clip = Rect { x0: 0, y0: 0, x1: 64, y1: 64 };
        let d = DepthArgs { max: 1.0, offset: 0.0 };
        let set_up =
            |v: [WinVert; 3], planes: &mut Vec<Plane>| triangle([&v[0], &v[1], &v[2]], None, clip, clip, d, 0, planes);
        // Between the centres of pixels (10, 10) and (11, 11): no centre inside, no record
        // and no planes.
        let mut planes = Vec::new();
        assert!(set_up([wv(10.6, 10.6, &a), wv(11.4, 10.6, &a), wv(10.6, 11.4, &a)], &mut planes).is_none());
        assert!(planes.is_empty());
        // Around the centre of pixel (15, 9): block (8, 8), bit (9 - 8) * 8 + (15 - 8).
        let p = set_up([wv(15.2, 9.2, &a), wv(16.0, 9.2, &a), wv(15.2, 10.0, &a)], &mut planes).unwrap();
        match p.cov {
            Coverage::Masks { x0, y0, m } => assert_eq!((x0, y0, m), (8, 8, [1 << 15, 0, 0, 0])),
            c => panic!("{c:?}"),
        }
        // Across a block corner: one pixel in each of the four blocks.
        let p = set_up([wv(7.2, 7.2, &a), wv(9.0, 7.2, &a), wv(7.2, 9.0, &a)], &mut planes).unwrap();
        match p.cov {
            Coverage::Masks { x0, y0, m } => assert_eq!((x0, y0, m), (0, 0, [1 << 63, 1 << 56, 1 << 7, 0])),
            c => panic!("{c:?}"),
        }
        // Bigger boxes keep their edges.
        let p = set_up([wv(1.0, 1.0, &a), wv(30.0, 1.0, &a), wv(1.0, 30.0, &a)], &mut planes).unwrap();
        assert!(matches!(p.cov, Coverage::Triangle(_)));
    }
}
