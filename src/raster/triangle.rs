//! Triangle coverage over one tile: walk the 8x8 blocks of the bounding box, reject blocks
//! outside an edge, accept fully covered blocks without per-pixel tests, and build the 64-bit
//! coverage mask of the partial ones.

use super::setup::Edge;
use super::{Rect, BLOCK, FIXED_ONE};

/// Coverage bits of the pixels of block (bx, by) that lie inside `r`.
#[inline]
pub fn rect_mask(bx: i32, by: i32, r: Rect) -> u64 {
    let c0 = (r.x0 - bx).clamp(0, 8);
    let c1 = (r.x1 - bx).clamp(0, 8);
    let r0 = (r.y0 - by).clamp(0, 8);
    let r1 = (r.y1 - by).clamp(0, 8);
    if c0 >= c1 || r0 >= r1 {
        return 0;
    }
    let row = ((1u32 << c1) - (1u32 << c0)) as u64;
    let mut m = 0u64;
    for j in r0..r1 {
        m |= row << (8 * j);
    }
    m
}

/// Calls `emit(bx, by, mask)` for every block of `area` with covered pixels.
#[inline]
pub fn cover(edges: &[Edge; 3], area: Rect, emit: impl FnMut(i32, i32, u64)) {
    #[cfg(target_arch = "x86_64")]
    if avx2() {
        // SAFETY: avx2() checked that the CPU has AVX2.
        unsafe { cover_avx2(edges, area, emit) };
        return;
    }
    cover_body(edges, area, emit)
}

/// Whether to use the AVX2 build of the coverage loop (fragment::use_avx2, read once).
#[cfg(target_arch = "x86_64")]
fn avx2() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(crate::fragment::use_avx2)
}

/// The same integer arithmetic as [`cover_body`], compiled for AVX2 (the per-pixel edge
/// tests of partial blocks run four lanes at a time).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn cover_avx2(edges: &[Edge; 3], area: Rect, emit: impl FnMut(i32, i32, u64)) {
    cover_body(edges, area, emit)
}

#[inline(always)]
fn cover_body(edges: &[Edge; 3], area: Rect, mut emit: impl FnMut(i32, i32, u64)) {
    if area.is_empty() {
        return;
    }
    let step = FIXED_ONE * (BLOCK as i64 - 1);
    let bx0 = area.x0 & !(BLOCK - 1);
    let by0 = area.y0 & !(BLOCK - 1);
    let mut by = by0;
    while by < area.y1 {
        let mut bx = bx0;
        while bx < area.x1 {
            let mut full = true;
            let mut empty = false;
            let mut e00 = [0i64; 3];
            for (k, e) in edges.iter().enumerate() {
                let v = e.at_pixel(bx, by);
                e00[k] = v;
                let (ax, ay) = (e.a * step, e.b * step);
                let max = v + ax.max(0) + ay.max(0);
                let min = v + ax.min(0) + ay.min(0);
                if max < 0 {
                    empty = true;
                    break;
                }
                if min < 0 {
                    full = false;
                }
            }
            if !empty {
                let rm = rect_mask(bx, by, area);
                let mask = if full || rm == 0 {
                    rm
                } else {
                    // Only the block's pixels inside `area` are tested (small triangles
                    // cover a few pixels of their block).
                    let cols = ((area.x0 - bx).clamp(0, 8), (area.x1 - bx).clamp(0, 8));
                    let rows = ((area.y0 - by).clamp(0, 8), (area.y1 - by).clamp(0, 8));
                    rm & partial_mask(edges, &e00, cols, rows)
                };
                if mask != 0 {
                    emit(bx, by, mask);
                }
            }
            bx += BLOCK;
        }
        by += BLOCK;
    }
}

/// Per-pixel inside test of the centres of a block whose corner values are `e00`, in
/// columns `cols.0..cols.1` and rows `rows.0..rows.1` of the block (other bits are 0).
#[inline(always)]
fn partial_mask(edges: &[Edge; 3], e00: &[i64; 3], cols: (i32, i32), rows: (i32, i32)) -> u64 {
    let mut mask = !0u64;
    for (e, &v0) in edges.iter().zip(e00) {
        let sx = e.a * FIXED_ONE;
        let sy = e.b * FIXED_ONE;
        let mut m = 0u64;
        let mut row = v0 + sy * rows.0 as i64;
        if cols == (0, 8) {
            // Whole rows: a fixed-length loop the compiler unrolls.
            for j in rows.0..rows.1 {
                let mut v = row;
                let mut bits = 0u64;
                for i in 0..8 {
                    bits |= ((v >= 0) as u64) << i;
                    v += sx;
                }
                m |= bits << (8 * j);
                row += sy;
            }
        } else {
            row += sx * cols.0 as i64;
            for j in rows.0..rows.1 {
                let mut v = row;
                let mut bits = 0u64;
                for i in cols.0..cols.1 {
                    bits |= ((v >= 0) as u64) << i;
                    v += sx;
                }
                m |= bits << (8 * j);
                row += sy;
            }
        }
        mask &= m;
        if mask == 0 {
            break;
        }
    }
    mask
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partial_mask_matches_pixel_tests() {
        // Every window of columns and rows gives the per-pixel inside tests there.
        let edges = [Edge::new((3, 5), (900, 300)), Edge::new((900, 300), (200, 1900)), Edge::new((200, 1900), (3, 5))];
        let e00 = edges.map(|e| e.at_pixel(0, 0));
        for (c0, c1, r0, r1) in [(0, 8, 0, 8), (2, 5, 1, 7), (0, 1, 7, 8), (3, 3, 0, 8)] {
            let mut want = 0u64;
            for j in r0..r1 {
                for i in c0..c1 {
                    let inside = edges.iter().all(|e| e.at_pixel(i, j) >= 0);
                    want |= (inside as u64) << (8 * j + i);
                }
            }
            assert_eq!(partial_mask(&edges, &e00, (c0, c1), (r0, r1)), want, "{c0} {c1} {r0} {r1}");
        }
    }

    #[test]
    fn rect_mask_edges() {
        assert_eq!(rect_mask(0, 0, Rect { x0: 0, y0: 0, x1: 8, y1: 8 }), !0);
        assert_eq!(rect_mask(0, 0, Rect { x0: 1, y0: 0, x1: 2, y1: 1 }), 0b10);
        assert_eq!(rect_mask(8, 0, Rect { x0: 0, y0: 0, x1: 8, y1: 8 }), 0);
        assert_eq!(rect_mask(0, 0, Rect { x0: 0, y0: 7, x1: 8, y1: 9 }), 0xFFu64 << 56);
    }
}
