//! Coverage of antialiased points, lines and polygons (3.3.1, 3.4.3, 3.5.6): the fraction of
//! each pixel square covered by the point's disc, the line's rectangle or the polygon, which
//! multiplies the fragment's alpha.
//!
//! Disc coverage integrates the exact vertical chord overlap with 16 midpoints per pixel
//! column (error well below 1/255 of a pixel); lines take llvmpipe's distance-based coverage
//! (`aa_line_coverage`), stippled lines 8x8 samples per pixel (1/64 steps), within the spec's
//! latitude for antialiasing. Polygon coverage is the exact
//! area of the pixel square clipped by the polygon's edges (on the snapped vertices), in f64:
//! the edge values at the square's corners are exact integers, so the only error is f64
//! rounding in the clip and the shoelace sum, relative ~1e-15, far below 1/255.

use super::setup::Edge;
use super::FIXED_ONE;

/// Area of the unit square of pixel (x, y) inside the convex polygon whose edges are
/// `edges` (inside where `E >= 0`). `buf` is scratch, reused between calls.
pub fn polygon_square_area(edges: &[Edge], x: i32, y: i32, buf: &mut [Vec<[f64; 2]>; 2]) -> f32 {
    let [cur, next] = buf;
    cur.clear();
    cur.extend_from_slice(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    let s = FIXED_ONE as f64;
    for e in edges {
        // E over the square in local coordinates: e0 + ex u + ey v, exact at the corners.
        let c00 = e.at_corner(x, y);
        let (ax, by) = (e.a * FIXED_ONE, e.b * FIXED_ONE);
        let corners = [c00, c00 + ax, c00 + ax + by, c00 + by];
        if corners.iter().all(|&c| c >= 0) {
            continue;
        }
        if corners.iter().all(|&c| c <= 0) {
            return 0.0;
        }
        let (e0, ex, ey) = (c00 as f64, e.a as f64 * s, e.b as f64 * s);
        let f = |p: [f64; 2]| e0 + ex * p[0] + ey * p[1];
        next.clear();
        for i in 0..cur.len() {
            let (p, q) = (cur[i], cur[(i + 1) % cur.len()]);
            let (fp, fq) = (f(p), f(q));
            if fp >= 0.0 {
                next.push(p);
            }
            if (fp >= 0.0) != (fq >= 0.0) {
                let t = fp / (fp - fq);
                next.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
            }
        }
        std::mem::swap(cur, next);
        if cur.len() < 3 {
            return 0.0;
        }
    }
    let mut a = 0.0;
    for i in 0..cur.len() {
        let (p, q) = (cur[i], cur[(i + 1) % cur.len()]);
        a += p[0] * q[1] - q[0] * p[1];
    }
    (a * 0.5).clamp(0.0, 1.0) as f32
}

/// Area of the disc (centre (cx, cy), radius r) inside the unit square at (px, py).
pub fn disc_square_area(cx: f32, cy: f32, r: f32, px: f32, py: f32) -> f32 {
    const N: usize = 16;
    let (cx, cy, r, px, py) = (cx as f64, cy as f64, r as f64, px as f64, py as f64);
    if px + 1.0 <= cx - r || px >= cx + r || py + 1.0 <= cy - r || py >= cy + r {
        return 0.0;
    }
    let mut area = 0.0;
    for k in 0..N {
        let x = px + (k as f64 + 0.5) / N as f64;
        let dx = x - cx;
        let h2 = r * r - dx * dx;
        if h2 <= 0.0 {
            continue;
        }
        let h = h2.sqrt();
        let lo = (cy - h).max(py);
        let hi = (cy + h).min(py + 1.0);
        if hi > lo {
            area += hi - lo;
        }
    }
    (area / N as f64) as f32
}

/// Coverage of the pixel at (px, py) by an antialiased line as llvmpipe computes it (its
/// rectangle, see `setup::smooth_line`): at the pixel centre, clamp(h - |d|, 0, 1) across
/// times clamp(L / 2 + 1/2 - |a|, 0, 1) along, with d and a the centre's distances from the
/// segment's midpoint across and along it, h = `setup::aa_half_width`. For a line along an
/// axis this is the exact area of the pixel square inside the width's rectangle (lengthened
/// by half a pixel at each end); for others an approximation, well within 3.4.3's latitude.
pub fn aa_line_coverage(seg: [f32; 4], width: f32, px: f32, py: f32) -> f32 {
    let [x0, y0, x1, y1] = seg.map(|v| v as f64);
    let (dx, dy) = (x1 - x0, y1 - y0);
    let len = (dx * dx + dy * dy).sqrt();
    if !(len > 0.0) {
        return 0.0;
    }
    let (ux, uy) = (dx / len, dy / len);
    let cx = px as f64 + 0.5 - 0.5 * (x0 + x1);
    let cy = py as f64 + 0.5 - 0.5 * (y0 + y1);
    let along = (cx * ux + cy * uy).abs();
    let across = (cy * ux - cx * uy).abs();
    let h = super::setup::aa_half_width(width);
    let c = (h - across).clamp(0.0, 1.0) * (0.5 * len + 0.5 - along).clamp(0.0, 1.0);
    c as f32
}

/// Fraction of the unit square at (px, py) inside the rectangle of `width` centred on the
/// segment (x0, y0)-(x1, y1), and with a stipple (factor, pattern, counter at the segment
/// start) inside its "on" pieces: the piece of a sample is its distance from the start along
/// the major axis in whole pixels, numbered from the counter as for aliased lines (3.4.2,
/// 3.4.3: the rectangle is cut into unit pieces along the line, each with its stipple bit).
pub fn rect_square_coverage(seg: [f32; 4], width: f32, stipple: Option<(u32, u16, u32)>, px: f32, py: f32) -> f32 {
    const N: usize = 8;
    let [x0, y0, x1, y1] = seg.map(|v| v as f64);
    let (dx, dy) = (x1 - x0, y1 - y0);
    let len = (dx * dx + dy * dy).sqrt();
    if !(len > 0.0) {
        return 0.0;
    }
    let (ux, uy) = (dx / len, dy / len);
    // Major-axis distance per unit of t.
    let major = ux.abs().max(uy.abs());
    let hw = width as f64 * 0.5;
    let mut inside = 0;
    for j in 0..N {
        for i in 0..N {
            let sx = px as f64 + (i as f64 + 0.5) / N as f64 - x0;
            let sy = py as f64 + (j as f64 + 0.5) / N as f64 - y0;
            let t = sx * ux + sy * uy;
            let n = -sx * uy + sy * ux;
            if t >= 0.0 && t < len && n.abs() <= hw {
                if let Some((factor, pattern, s0)) = stipple {
                    let k = (t * major) as u32;
                    let bit = (s0.wrapping_add(k) / factor.max(1)) % 16;
                    if pattern & (1 << bit) == 0 {
                        continue;
                    }
                }
                inside += 1;
            }
        }
    }
    inside as f32 / (N * N) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Boundary edges of the CCW polygon `v` (pixel units, multiples of 1/256).
    fn poly_edges(v: &[(f64, f64)]) -> Vec<Edge> {
        let f = |p: (f64, f64)| ((p.0 * 256.0) as i64, (p.1 * 256.0) as i64);
        (0..v.len()).map(|i| Edge::line(f(v[i]), f(v[(i + 1) % v.len()]))).collect()
    }

    #[test]
    fn polygon_area_sums_to_the_polygon_area() {
        let mut buf = [Vec::new(), Vec::new()];
        let tri = [(3.25, 2.5), (40.75, 9.125), (17.5, 30.0)];
        let e = poly_edges(&tri);
        let (mut total, mut full, mut partial) = (0.0f64, 0, 0);
        for y in 0..40 {
            for x in 0..48 {
                let a = polygon_square_area(&e, x, y, &mut buf) as f64;
                total += a;
                full += (a == 1.0) as i32;
                partial += (a > 0.0 && a < 1.0) as i32;
            }
        }
        let area = 0.5 * ((40.75 - 3.25) * (30.0 - 2.5) - (17.5 - 3.25) * (9.125 - 2.5));
        // f32 results: each pixel rounds by at most 2^-24 relative.
        assert!((total - area).abs() < 1e-4, "{total} vs {area}");
        assert!(full > 300 && partial > 50, "{full} {partial}");
        // A rectangle with edges through pixel middles: halves and a quarter at the corner.
        let r = poly_edges(&[(2.5, 2.5), (20.5, 2.5), (20.5, 10.0), (2.5, 10.0)]);
        assert_eq!(polygon_square_area(&r, 5, 2, &mut buf), 0.5);
        assert_eq!(polygon_square_area(&r, 2, 2, &mut buf), 0.25);
        assert_eq!(polygon_square_area(&r, 5, 9, &mut buf), 1.0);
        assert_eq!(polygon_square_area(&r, 5, 10, &mut buf), 0.0);
        assert_eq!(polygon_square_area(&r, 5, 1, &mut buf), 0.0);
    }

    #[test]
    fn disc_h31_f_pixels() {
        // Size 4 at (20.5, 20.5): radius 2. The 5x5 block 18..22 minus its corners is covered.
        let a = |x: i32, y: i32| disc_square_area(20.5, 20.5, 2.0, x as f32, y as f32);
        assert!(a(20, 20) > 0.99);
        assert_eq!(a(18, 18), 0.0);
        assert!(a(18, 20) > 0.0 && a(22, 20) > 0.0);
        assert_eq!(a(17, 20), 0.0);
        let total: f32 = (15..26).flat_map(|x| (15..26).map(move |y| (x, y))).map(|(x, y)| a(x, y)).sum();
        assert!((total - std::f32::consts::PI * 4.0).abs() < 0.02, "{total}");
    }

    #[test]
    fn rect_area_sums_to_length_times_width() {
        let seg = [10.3, 10.7, 30.1, 18.2];
        let total: f32 = (0..45)
            .flat_map(|x| (0..35).map(move |y| (x, y)))
            .map(|(x, y)| rect_square_coverage(seg, 2.0, None, x as f32, y as f32))
            .sum();
        let len = ((30.1f32 - 10.3).powi(2) + (18.2f32 - 10.7).powi(2)).sqrt();
        assert!((total - 2.0 * len).abs() < 0.5, "{total} vs {}", 2.0 * len);
    }

    #[test]
    fn aa_line_coverage_is_the_area_for_axis_lines() {
        // Width 2 along y = 10.5 from x = 5 to 15: rows 10 full, 9 and 11 half (the
        // rectangle reaches 1 pixel each side of the centre line, the ramp half a pixel
        // more); the end pixels, whose squares end at the endpoints, full.
        let seg = [5.0, 10.5, 15.0, 10.5];
        let c = |x: i32, y: i32| aa_line_coverage(seg, 2.0, x as f32, y as f32);
        assert_eq!(c(10, 10), 1.0);
        assert_eq!((c(10, 9), c(10, 11)), (0.5, 0.5));
        assert_eq!((c(10, 8), c(10, 12)), (0.0, 0.0));
        assert_eq!((c(5, 10), c(14, 10)), (1.0, 1.0));
        assert_eq!((c(4, 10), c(15, 10)), (0.0, 0.0));
        let total: f32 = (0..20).flat_map(|x| (0..20).map(move |y| (x, y))).map(|(x, y)| c(x, y)).sum();
        assert_eq!(total, 20.0);
        // An endpoint in the middle of a pixel: half of it.
        assert_eq!(aa_line_coverage([5.5, 10.5, 15.5, 10.5], 2.0, 5.0, 10.0), 0.5);
        // Widths up to 1 draw as 1: a pixel-wide ramp on each side of the centre line.
        for w in [0.25, 0.5, 1.0] {
            let d = |y: f32| aa_line_coverage([5.0, 10.25, 15.0, 10.25], w, 10.0, y);
            assert_eq!((d(10.0), d(9.0), d(11.0)), (0.75, 0.25, 0.0), "width {w}");
        }
        // Diagonal: the sum over pixels is the rectangle's area (lengthened by the ramps).
        let d = [3.25, 4.5, 33.75, 25.0];
        let len = ((30.5f32).powi(2) + 20.5f32.powi(2)).sqrt();
        let sum: f32 = (0..40)
            .flat_map(|x| (0..32).map(move |y| (x, y)))
            .map(|(x, y)| aa_line_coverage(d, 3.0, x as f32, y as f32))
            .sum();
        assert!((sum - 3.0 * len).abs() < 0.03 * 3.0 * len, "{sum} vs {}", 3.0 * len);
    }

    #[test]
    fn stipple_cuts_unit_pieces_along_the_major_axis() {
        // Horizontal, width 1, centred on row 10: pattern 0x00FF keeps pieces 0-7, drops 8-15.
        let seg = [0.0, 10.5, 32.0, 10.5];
        let c = |x: i32, s0: u32| rect_square_coverage(seg, 1.0, Some((1, 0x00FF, s0)), x as f32, 10.0);
        assert!(c(3, 0) > 0.99 && c(7, 0) > 0.99);
        assert_eq!(c(8, 0), 0.0);
        assert_eq!(c(15, 0), 0.0);
        assert!(c(16, 0) > 0.99);
        // The counter shifts the pattern: starting at 4, piece 4 is bit 8 (off).
        assert_eq!(c(4, 4), 0.0);
        // Factor 2 doubles each bit's length: pieces 0-15 on.
        assert!(rect_square_coverage(seg, 1.0, Some((2, 0x00FF, 0)), 12.0, 10.0) > 0.99);
        // Over a diagonal line the total coverage halves with a half-on pattern.
        let d = [2.0, 3.0, 34.0, 27.0];
        let sum = |st| -> f32 {
            (0..40)
                .flat_map(|x| (0..32).map(move |y| (x, y)))
                .map(|(x, y)| rect_square_coverage(d, 1.0, st, x as f32, y as f32))
                .sum()
        };
        let ratio = sum(Some((1, 0x5555, 0))) / sum(None);
        assert!((ratio - 0.5).abs() < 0.03, "{ratio}");
    }
}
