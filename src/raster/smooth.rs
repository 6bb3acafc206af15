//! Coverage of antialiased points and lines (3.3.1, 3.4.3): the fraction of each pixel square
//! covered by the point's disc or the line's rectangle, which multiplies the fragment's alpha.
//!
//! Disc coverage integrates the exact vertical chord overlap with 16 midpoints per pixel
//! column (error well below 1/255 of a pixel); line rectangles use 8x8 samples per pixel
//! (1/64 steps), within the spec's latitude for antialiasing.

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

/// Fraction of the unit square at (px, py) inside the rectangle of `width` centred on the
/// segment (x0, y0)-(x1, y1).
pub fn rect_square_coverage(seg: [f32; 4], width: f32, px: f32, py: f32) -> f32 {
    const N: usize = 8;
    let [x0, y0, x1, y1] = seg.map(|v| v as f64);
    let (dx, dy) = (x1 - x0, y1 - y0);
    let len = (dx * dx + dy * dy).sqrt();
    if !(len > 0.0) {
        return 0.0;
    }
    let (ux, uy) = (dx / len, dy / len);
    let hw = width as f64 * 0.5;
    let mut inside = 0;
    for j in 0..N {
        for i in 0..N {
            let sx = px as f64 + (i as f64 + 0.5) / N as f64 - x0;
            let sy = py as f64 + (j as f64 + 0.5) / N as f64 - y0;
            let t = sx * ux + sy * uy;
            let n = -sx * uy + sy * ux;
            if t >= 0.0 && t < len && n.abs() <= hw {
                inside += 1;
            }
        }
    }
    inside as f32 / (N * N) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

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
            .map(|(x, y)| rect_square_coverage(seg, 2.0, x as f32, y as f32))
            .sum();
        let len = ((30.1f32 - 10.3).powi(2) + (18.2f32 - 10.7).powi(2)).sqrt();
        assert!((total - 2.0 * len).abs() < 0.5, "{total} vs {}", 2.0 * len);
    }
}
