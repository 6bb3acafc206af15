//! Triangle coverage over one tile: walk the 8x8 blocks of the bounding box, reject blocks
//! outside an edge, accept fully covered blocks without per-pixel tests, and build the 64-bit
//! coverage mask of the partial ones.

use super::setup::Edge;
use super::{BLOCK, FIXED_ONE};
use crate::base::geom::Rect;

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
    // The row's bits in every byte, kept in bytes r0..r1 (1 <= r1 - r0 <= 8).
    let rows = (!0u64 >> (64 - 8 * (r1 - r0))) << (8 * r0);
    (row * 0x0101_0101_0101_0101) & rows
}

/// Calls `emit(bx, by, mask)` for every block of `area` with covered pixels.
#[inline]
pub fn cover(edges: &[Edge; 3], area: Rect, emit: impl FnMut(i32, i32, u64)) {
    #[cfg(target_arch = "x86_64")]
    if avx2() {
        let mut emit = emit;
        // SAFETY: avx2() checked that the CPU has AVX2.
        unsafe {
            if area.x1 - area.x0 <= SMALL && area.y1 - area.y0 <= SMALL && cover_small_avx2(edges, area, &mut emit) {
                return;
            }
            cover_avx2(edges, area, emit)
        };
        return;
    }
    cover_body::<false>(edges, area, emit)
}

/// Whether to use the AVX2 build of the coverage loop (base::cpu::use_avx2, read once).
#[cfg(target_arch = "x86_64")]
pub(super) fn avx2() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(crate::base::cpu::use_avx2)
}

/// [`cover_body`] compiled for AVX2, with the per-pixel tests of partial blocks as
/// [`partial_mask_avx2`].
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn cover_avx2(edges: &[Edge; 3], area: Rect, emit: impl FnMut(i32, i32, u64)) {
    cover_body::<true>(edges, area, emit)
}

/// Coverage of a triangle whose box `area` lies within a square of 2 x 2 blocks, computed
/// at setup: the square's lower-left block and the masks of its four blocks (row-major:
/// (x0, y0), (x0 + 8, y0), (x0, y0 + 8), (x0 + 8, y0 + 8)), the same masks `cover` gives.
/// None when the box is larger, the edges are too steep for the small-triangle lanes, or
/// the CPU has no AVX2 (the triangle keeps its edges and `cover` runs per tile).
pub(super) fn small_masks(edges: &[Edge; 3], area: Rect) -> Option<(i32, i32, [u64; 4])> {
    #[cfg(target_arch = "x86_64")]
    if avx2() {
        let (x0, y0) = (area.x0 & !(BLOCK - 1), area.y0 & !(BLOCK - 1));
        if area.is_empty() || area.x1 > x0 + 2 * BLOCK || area.y1 > y0 + 2 * BLOCK {
            return None;
        }
        // SAFETY: avx2() checked that the CPU has AVX2.
        return unsafe { masks16_avx2(edges, area, x0, y0) }.map(|m| (x0, y0, m));
    }
    let _ = (edges, area);
    None
}

/// Each edge's change per pixel step in x and in y (a and b in subpixel units), or None
/// when one edge's |x step| + |y step| reaches `limit` (too steep for the i32 lanes of the
/// small-triangle coverage). Written out rather than with array::map and closures, which
/// were not inlined into those loops.
#[inline(always)]
fn pixel_steps(edges: &[Edge; 3], limit: i64) -> Option<[(i64, i64); 3]> {
    let s0 = (edges[0].a * FIXED_ONE, edges[0].b * FIXED_ONE);
    let s1 = (edges[1].a * FIXED_ONE, edges[1].b * FIXED_ONE);
    let s2 = (edges[2].a * FIXED_ONE, edges[2].b * FIXED_ONE);
    if s0.0.abs() + s0.1.abs() >= limit || s1.0.abs() + s1.1.abs() >= limit || s2.0.abs() + s2.1.abs() >= limit {
        return None;
    }
    Some([s0, s1, s2])
}

/// [`small_masks`]' masks: the box's rows of the 16 x 16 square at (x0, y0) one at a
/// time, each row's 16 pixels in two vectors of eight i32 lanes per edge (a pixel is
/// outside when any edge value's sign bit is set), its bits put into the lower or upper
/// blocks' masks without a branch, so a triangle costs one loop however its box falls on
/// the blocks (the block-by-block walk mispredicted its loops' ends). Values are exact:
/// the start value is clamped to +-2^30 and, with |a| + |b| below 2^26 in subpixel steps,
/// the 15 steps across the square change it by less than 2^30, so no lane overflows and a
/// clamped start keeps the sign of every value in the square. None for steeper edges.
///
/// # Safety
/// The CPU must have AVX2; `area` must lie in the square.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn masks16_avx2(edges: &[Edge; 3], area: Rect, x0: i32, y0: i32) -> Option<[u64; 4]> {
    use std::arch::x86_64::*;
    let [(sx0, sy0), (sx1, sy1), (sx2, sy2)] = pixel_steps(edges, 1 << 26)?;
    let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let start = |e: &Edge, sx: i64| {
        let v = e.at_pixel(x0, area.y0).clamp(-(1 << 30), 1 << 30) as i32;
        let lo = _mm256_add_epi32(_mm256_set1_epi32(v), _mm256_mullo_epi32(lanes, _mm256_set1_epi32(sx as i32)));
        (lo, _mm256_add_epi32(lo, _mm256_set1_epi32(8 * sx as i32)))
    };
    let (mut a0, mut b0) = start(&edges[0], sx0);
    let (mut a1, mut b1) = start(&edges[1], sx1);
    let (mut a2, mut b2) = start(&edges[2], sx2);
    let (dy0, dy1, dy2) = (_mm256_set1_epi32(sy0 as i32), _mm256_set1_epi32(sy1 as i32), _mm256_set1_epi32(sy2 as i32));
    // The box's columns of the square, as a 16-bit row.
    let in_box = ((1u32 << (area.x1 - x0)) - (1u32 << (area.x0 - x0))) as u64;
    let mut m = [0u64; 4];
    for r in area.y0 - y0..area.y1 - y0 {
        let lo = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_or_si256(_mm256_or_si256(a0, a1), a2))) as u64;
        let hi = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_or_si256(_mm256_or_si256(b0, b1), b2))) as u64;
        let row = !(lo | hi << 8) & in_box;
        // Row r of the square: byte r & 7 of the lower (r < 8) or upper blocks' masks.
        let upper = ((r >> 3) as u64).wrapping_neg();
        let shift = 8 * (r & 7) as u32;
        let (left, right) = ((row & 0xFF) << shift, (row >> 8) << shift);
        m[0] |= left & !upper;
        m[1] |= right & !upper;
        m[2] |= left & upper;
        m[3] |= right & upper;
        a0 = _mm256_add_epi32(a0, dy0);
        a1 = _mm256_add_epi32(a1, dy1);
        a2 = _mm256_add_epi32(a2, dy2);
        b0 = _mm256_add_epi32(b0, dy0);
        b1 = _mm256_add_epi32(b1, dy1);
        b2 = _mm256_add_epi32(b2, dy2);
    }
    Some(m)
}

/// Boxes up to this many pixels wide and high take [`cover_small_avx2`].
const SMALL: i32 = 16;

/// Coverage of a small triangle (box at most [`SMALL`] pixels each way, so a few blocks):
/// every block of the box gets its per-pixel tests at once, only in the box's rows, with no
/// block-level accept or reject test first (for boxes this size it would cost as much as
/// the tests it saves). The three edges are tested together in eight i32 lanes, a pixel
/// being outside when any edge value's sign bit is set; values are exact under the same
/// bound and clamp as [`partial_mask_avx2`]'s. False (nothing emitted) for edges too steep
/// for i32 lanes, which the general walk takes.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn cover_small_avx2(edges: &[Edge; 3], area: Rect, emit: &mut impl FnMut(i32, i32, u64)) -> bool {
    use std::arch::x86_64::*;
    if area.is_empty() {
        return true;
    }
    let Some([(sx0, sy0), (sx1, sy1), (sx2, sy2)]) = pixel_steps(edges, 1 << 27) else {
        return false;
    };
    let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let cols = [
        _mm256_mullo_epi32(lanes, _mm256_set1_epi32(sx0 as i32)),
        _mm256_mullo_epi32(lanes, _mm256_set1_epi32(sx1 as i32)),
        _mm256_mullo_epi32(lanes, _mm256_set1_epi32(sx2 as i32)),
    ];
    let rows = [_mm256_set1_epi32(sy0 as i32), _mm256_set1_epi32(sy1 as i32), _mm256_set1_epi32(sy2 as i32)];
    let mut by = area.y0 & !(BLOCK - 1);
    while by < area.y1 {
        let (r0, r1) = ((area.y0 - by).max(0), (area.y1 - by).min(BLOCK));
        let mut bx = area.x0 & !(BLOCK - 1);
        while bx < area.x1 {
            let (c0, c1) = ((area.x0 - bx).max(0), (area.x1 - bx).min(BLOCK));
            let in_box = ((1u32 << c1) - (1u32 << c0)) as u8;
            let e0 = edges[0].at_pixel(bx, by + r0).clamp(-(1 << 30), 1 << 30) as i32;
            let e1 = edges[1].at_pixel(bx, by + r0).clamp(-(1 << 30), 1 << 30) as i32;
            let e2 = edges[2].at_pixel(bx, by + r0).clamp(-(1 << 30), 1 << 30) as i32;
            let mut v0 = _mm256_add_epi32(_mm256_set1_epi32(e0), cols[0]);
            let mut v1 = _mm256_add_epi32(_mm256_set1_epi32(e1), cols[1]);
            let mut v2 = _mm256_add_epi32(_mm256_set1_epi32(e2), cols[2]);
            let mut mask = 0u64;
            for j in r0..r1 {
                let any_neg = _mm256_or_si256(_mm256_or_si256(v0, v1), v2);
                let outside = _mm256_movemask_ps(_mm256_castsi256_ps(any_neg)) as u8;
                mask |= ((!outside & in_box) as u64) << (8 * j);
                v0 = _mm256_add_epi32(v0, rows[0]);
                v1 = _mm256_add_epi32(v1, rows[1]);
                v2 = _mm256_add_epi32(v2, rows[2]);
            }
            if mask != 0 {
                emit(bx, by, mask);
            }
            bx += BLOCK;
        }
        by += BLOCK;
    }
    true
}

/// `AVX2` only from [`cover_avx2`], which runs on CPUs with AVX2.
#[inline(always)]
fn cover_body<const AVX2: bool>(edges: &[Edge; 3], area: Rect, mut emit: impl FnMut(i32, i32, u64)) {
    if area.is_empty() {
        return;
    }
    let step = FIXED_ONE * (BLOCK as i64 - 1);
    let bx0 = area.x0 & !(BLOCK - 1);
    let by0 = area.y0 & !(BLOCK - 1);
    // Edge values at each block's first centre, stepped from block to block (exact integer
    // sums, the same values as `at_pixel`; computed per block, the compiler vectorized the
    // products for a whole row of blocks up front, which small triangles paid for).
    let block_dx = edges.map(|e| e.a * FIXED_ONE * BLOCK as i64);
    let block_dy = edges.map(|e| e.b * FIXED_ONE * BLOCK as i64);
    let mut row_e = edges.map(|e| e.at_pixel(bx0, by0));
    let mut by = by0;
    while by < area.y1 {
        let mut bx = bx0;
        let mut block_e = row_e;
        while bx < area.x1 {
            let mut full = true;
            let mut empty = false;
            let e00 = block_e;
            for k in 0..3 {
                block_e[k] += block_dx[k];
            }
            for (e, &v) in edges.iter().zip(&e00) {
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
                    #[cfg(target_arch = "x86_64")]
                    // SAFETY: AVX2 is set only in cover_avx2, called after checking the CPU.
                    let fast = if AVX2 { unsafe { partial_mask_avx2(edges, &e00) } } else { None };
                    #[cfg(not(target_arch = "x86_64"))]
                    let fast = None;
                    let mask = match fast {
                        Some(m) => m,
                        // Out of line for the AVX2 build, whose blocks rarely get here: inlined,
                        // its loop set-up was hoisted into every call (per triangle and tile).
                        None if AVX2 => partial_mask_out_of_line(edges, &e00, cols, rows),
                        None => partial_mask(edges, &e00, cols, rows),
                    };
                    rm & mask
                };
                if mask != 0 {
                    emit(bx, by, mask);
                }
            }
            bx += BLOCK;
        }
        for k in 0..3 {
            row_e[k] += block_dy[k];
        }
        by += BLOCK;
    }
}

#[inline(never)]
fn partial_mask_out_of_line(edges: &[Edge; 3], e00: &[i64; 3], cols: (i32, i32), rows: (i32, i32)) -> u64 {
    partial_mask(edges, e00, cols, rows)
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

/// The inside tests of all 64 centres of a block whose first centre has the values `e00`, eight
/// lanes of i32 at a time: `E(i, j) = e00 + sx*i + sy*j`, where the offset `sx*i + sy*j`
/// stays below 2^30 in magnitude when |sx| + |sy| < 2^27 (edges of triangles up to a few
/// thousand pixels). Clamping `e00` to +-2^30 then leaves every sign unchanged (beyond the
/// clamp all 64 centres are on the same side) and the sums inside i32, so the sign bit of
/// each lane is the outside test. None for steeper edges, which take the i64 path.
///
/// Not inlined: inlined, its per-row offsets were hoisted out of the block loop and spilled,
/// which cost more than the call for small triangles (a block or two per call).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn partial_mask_avx2(edges: &[Edge; 3], e00: &[i64; 3]) -> Option<u64> {
    use std::arch::x86_64::*;
    let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let mut row = [_mm256_setzero_si256(); 3];
    let mut step = [_mm256_setzero_si256(); 3];
    for k in 0..3 {
        let (sx, sy) = (edges[k].a * FIXED_ONE, edges[k].b * FIXED_ONE);
        if sx.abs() + sy.abs() >= 1 << 27 {
            return None;
        }
        let base = _mm256_set1_epi32(e00[k].clamp(-(1 << 30), 1 << 30) as i32);
        row[k] = _mm256_add_epi32(base, _mm256_mullo_epi32(lanes, _mm256_set1_epi32(sx as i32)));
        step[k] = _mm256_set1_epi32(sy as i32);
    }
    // A centre is outside when any edge value is negative: the sign bit of the three values
    // ored. Four rows' lanes are narrowed to bytes by saturating packs (which keep signs),
    // put back in row order (the packs interleave the 128-bit halves) and read by one
    // movemask: two movemasks per block instead of one per edge and row.
    let order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
    let mut four_rows = || {
        let mut r = [_mm256_setzero_si256(); 4];
        for rj in r.iter_mut() {
            *rj = _mm256_or_si256(_mm256_or_si256(row[0], row[1]), row[2]);
            for k in 0..3 {
                row[k] = _mm256_add_epi32(row[k], step[k]);
            }
        }
        let b = _mm256_packs_epi16(_mm256_packs_epi32(r[0], r[1]), _mm256_packs_epi32(r[2], r[3]));
        _mm256_movemask_epi8(_mm256_permutevar8x32_epi32(b, order)) as u32 as u64
    };
    let lo = four_rows();
    let hi = four_rows();
    Some(!(lo | hi << 32))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::XorShift;

    /// The snapped triangle `p` (either winding) as its doubled signed area and the edges of
    /// its counter-clockwise order, as setup makes them.
    fn ccw_edges(p: [(i64, i64); 3]) -> (i64, [Edge; 3]) {
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
        let p = if area < 0 { [p[0], p[2], p[1]] } else { p };
        (area, [Edge::new(p[0], p[1]), Edge::new(p[1], p[2]), Edge::new(p[2], p[0])])
    }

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

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_partial_mask_matches_pixel_tests() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut rng = XorShift(0x1234_5678_9abc_def0u64);
        let mut rnd = |m: i64| rng.signed(m);
        let (mut fast, mut total) = (0, 0);
        for n in 0..20000 {
            // Small triangles near the block, long ones, and some far away or huge (the
            // i64 fallback and the clamp).
            let span = [64 * 256, 4096 * 256, 1 << 28][n % 3];
            let p = [(rnd(span), rnd(span)), (rnd(span), rnd(span)), (rnd(span), rnd(span))];
            let (_, edges) = ccw_edges(p);
            let (bx, by) = (8 * (rnd(4) as i32), 8 * (rnd(4) as i32));
            let e00 = edges.map(|e| e.at_pixel(bx, by));
            let mut want = 0u64;
            for j in 0..8 {
                for i in 0..8 {
                    let inside = edges.iter().all(|e| e.at_pixel(bx + i, by + j) >= 0);
                    want |= (inside as u64) << (8 * j + i);
                }
            }
            total += 1;
            // SAFETY: AVX2 checked above.
            if let Some(got) = unsafe { partial_mask_avx2(&edges, &e00) } {
                fast += 1;
                assert_eq!(got, want, "{p:?} block {bx} {by}");
            }
        }
        println!("{fast} of {total} blocks took the i32 lanes");
        assert!(fast > total / 4, "too few blocks exercised the fast path");
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn small_masks_match_pixel_tests() {
        if !avx2() {
            return;
        }
        let mut rng = XorShift(0x1234_5678_9abc_def1u64);
        let mut rnd = |m: i64| rng.signed(m);
        let mut taken = 0;
        for _ in 0..20000 {
            let c = (rnd(40 * 256), rnd(40 * 256));
            let p = [c, (c.0 + rnd(2560), c.1 + rnd(2560)), (c.0 + rnd(2560), c.1 + rnd(2560))];
            let (area, edges) = ccw_edges(p);
            if area == 0 {
                continue;
            }
            let (x0, y0) = ((c.0 >> 8) as i32 + rnd(6) as i32, (c.1 >> 8) as i32 + rnd(6) as i32);
            let r = Rect { x0, y0, x1: x0 + 1 + rnd(10).abs() as i32, y1: y0 + 1 + rnd(10).abs() as i32 };
            let fits = r.x1 <= (r.x0 & !7) + 16 && r.y1 <= (r.y0 & !7) + 16;
            let Some((bx, by, m)) = small_masks(&edges, r) else {
                assert!(!fits, "{r:?} fits 2 x 2 blocks");
                continue;
            };
            taken += 1;
            assert_eq!((bx, by), (r.x0 & !7, r.y0 & !7));
            for (k, &mask) in m.iter().enumerate() {
                for i in 0..64 {
                    let (x, y) = (bx + 8 * (k as i32 & 1) + (i & 7), by + 8 * (k as i32 >> 1) + (i >> 3));
                    let inside =
                        x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1 && edges.iter().all(|e| e.at_pixel(x, y) >= 0);
                    assert_eq!(mask >> i & 1 == 1, inside, "{p:?} {r:?} pixel ({x}, {y})");
                }
            }
        }
        assert!(taken > 10000, "{taken}");
    }

    #[test]
    fn small_cover_matches_pixel_tests() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut rng = XorShift(0x0bad_cafe_1234_5678u64);
        let mut rnd = |m: i64| rng.signed(m);
        let (mut taken, mut total) = (0, 0);
        for n in 0..20000 {
            // Vertices within a few pixels of each other (boxes of one to a few blocks, on
            // and off block boundaries), some with a far vertex clipped by the box.
            let c = (rnd(40 * 256), rnd(40 * 256));
            let span = if n % 5 == 0 { 1 << 24 } else { 10 * 256 };
            let p = [c, (c.0 + rnd(span), c.1 + rnd(span)), (c.0 + rnd(span), c.1 + rnd(span))];
            let (area, edges) = ccw_edges(p);
            if area == 0 {
                continue;
            }
            let (x0, y0) = ((c.0 >> 8) as i32 + rnd(6) as i32, (c.1 >> 8) as i32 + rnd(6) as i32);
            let r = Rect { x0, y0, x1: x0 + 1 + rnd(8).abs() as i32 * 2, y1: y0 + 1 + rnd(8).abs() as i32 * 2 };
            let mut want = Vec::new();
            for y in r.y0..r.y1 {
                for x in r.x0..r.x1 {
                    if edges.iter().all(|e| e.at_pixel(x, y) >= 0) {
                        want.push((x, y));
                    }
                }
            }
            let mut got = Vec::new();
            total += 1;
            // SAFETY: AVX2 checked above.
            let ok = unsafe {
                cover_small_avx2(&edges, r, &mut |bx, by, m| {
                    assert_eq!((bx % 8, by % 8), (0, 0));
                    for i in crate::fragment::bits(m) {
                        got.push((bx + (i & 7) as i32, by + (i >> 3) as i32));
                    }
                })
            };
            if ok {
                taken += 1;
                got.sort_by_key(|&(x, y)| (y, x));
                assert_eq!(got, want, "{p:?} {r:?}");
            } else {
                assert!(got.is_empty());
            }
        }
        println!("{taken} of {total} triangles took the small path");
        assert!(taken > total / 2);
    }

    #[test]
    fn rect_mask_edges() {
        assert_eq!(rect_mask(0, 0, Rect { x0: 0, y0: 0, x1: 8, y1: 8 }), !0);
        assert_eq!(rect_mask(0, 0, Rect { x0: 1, y0: 0, x1: 2, y1: 1 }), 0b10);
        assert_eq!(rect_mask(8, 0, Rect { x0: 0, y0: 0, x1: 8, y1: 8 }), 0);
        assert_eq!(rect_mask(0, 0, Rect { x0: 0, y0: 7, x1: 8, y1: 9 }), 0xFFu64 << 56);
    }
}
