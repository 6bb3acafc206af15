//! Coverage per sample, for framebuffers with sample planes (3.2.1, 3.5.6): a triangle's edge
//! functions are evaluated at each sample position of llvmpipe's pattern
//! (`fragment::multisample::POSITIONS_4`) by moving their constants (the tie rule applies to
//! samples as it does to centres), giving each 8x8 block one mask per sample; the block is
//! shaded once and its samples tested and stored per plane (`fragment::multisample::run`).
//! Other primitives, and everything with GL_MULTISAMPLE off, are rasterized at pixel centres
//! as in a single-sample framebuffer and cover all samples of their pixels.

use super::bins::{raster_prim_with, stipple_mask};
use super::setup::{Coverage, Edge};
use super::triangle::cover;
use super::{BLOCK, FIXED_ONE};
use crate::base::geom::{Rect, TILE};
use crate::fragment::multisample::{self as ms, Multisample, MAX_SAMPLES, POSITIONS_4};
use crate::fragment::{FragCtx, Frags};
use crate::framebuffer::view::TileView;

/// Blocks per tile.
const NB: usize = ((TILE / BLOCK) * (TILE / BLOCK)) as usize;

/// Rasterize one primitive inside one tile of a multisample framebuffer.
pub(super) fn raster_prim(ctx: &FragCtx, arenas: (&[Edge], &[u64]), tile: Rect, frags: &mut Frags, fb: &mut TileView) {
    if let (Some(m), Coverage::Triangle(edges)) = (ctx.state.ms.as_deref(), &ctx.prim.cov) {
        return triangle(ctx, m, edges, tile, frags, fb);
    }
    raster_prim_with(ctx, arenas, tile, frags, fb, &ms::run_all_samples)
}

/// The edges moved so that their value at a pixel centre is the value at sample position
/// (sx, sy) of that pixel: E(p + d) = E(p) + a dx + b dy, d in subpixel units (exact: the
/// positions are multiples of 1/8 pixel).
fn at_sample(edges: &[Edge; 3], (sx, sy): (f32, f32)) -> [Edge; 3] {
    let dx = ((sx - 0.5) * FIXED_ONE as f32) as i64;
    let dy = ((sy - 0.5) * FIXED_ONE as f32) as i64;
    edges.map(|e| Edge { c: e.c + e.a * dx + e.b * dy, ..e })
}

fn triangle(ctx: &FragCtx, m: &Multisample, edges: &[Edge; 3], tile: Rect, frags: &mut Frags, fb: &mut TileView) {
    let area = ctx.prim.bbox.intersect(tile);
    if area.is_empty() {
        return;
    }
    let n = (m.samples as usize).min(MAX_SAMPLES);
    let mut masks = [[0u64; NB]; MAX_SAMPLES];
    let per_row = (TILE / BLOCK) as usize;
    for (s, &pos) in POSITIONS_4.iter().enumerate().take(n) {
        let e = at_sample(edges, pos);
        let out = &mut masks[s];
        cover(&e, area, |bx, by, mask| {
            let b = ((by - tile.y0) / BLOCK) as usize * per_row + ((bx - tile.x0) / BLOCK) as usize;
            out[b] |= mask;
        });
    }
    for b in 0..NB {
        let mut union = 0u64;
        for mk in masks.iter().take(n) {
            union |= mk[b];
        }
        if union == 0 {
            continue;
        }
        let (bx, by) = (tile.x0 + (b % per_row) as i32 * BLOCK, tile.y0 + (b / per_row) as i32 * BLOCK);
        // 3.5.2: the stipple drops whole fragments, every sample of them.
        let keep = ctx.state.polygon_stipple.as_ref().map_or(!0, |pat| stipple_mask(pat, bx, by));
        union &= keep;
        if union == 0 {
            continue;
        }
        for (out, mk) in frags.samples.iter_mut().zip(&masks).take(n) {
            *out = mk[b] & keep;
        }
        frags.x0 = bx;
        frags.y0 = by;
        frags.mask = union;
        ms::run(ctx, frags, fb, m);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_edges_move_by_whole_subpixels() {
        // A vertical edge x = 10 running up (inside to the left): at the centre of pixel 9
        // the value is 0.5 px in; at sample 1 (x + 0.875) 0.125 px, at sample 2 (x + 0.125)
        // 0.875 px.
        let e = Edge::new((10 * FIXED_ONE, 0), (10 * FIXED_ONE, 20 * FIXED_ONE));
        let c = e.at_pixel(9, 5);
        let s1 = at_sample(&[e; 3], POSITIONS_4[1])[0].at_pixel(9, 5);
        let s2 = at_sample(&[e; 3], POSITIONS_4[2])[0].at_pixel(9, 5);
        assert_eq!(s1 - c, -(s2 - c));
        assert!(s1 > 0 && c > s1 && s2 > c);
    }
}
