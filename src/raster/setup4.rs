//! Triangle set-up four at a time: the per-triangle scalar part of [`super::setup`]'s
//! `triangle_in` (orientation, edge functions, bounding and reference boxes, barycentric
//! gradients, the 1/w and depth planes) computed for four triangles in AVX2 lanes, with the
//! same operations in the same order, so the same bits. What stays per triangle (the
//! small-triangle masks, the varyings' planes, which are already four varyings to a
//! vector, and the record) is [`Lanes::finish`].
//!
//! Lanes take what the vertex stage's common case gives: positions from `to_fixed` (within
//! +-2^29 subpixels, so differences fit i32 and products i64), 1/w positive and finite, and
//! no polygon offset. Four triangles with anything else, or whose unsnapped area disagrees
//! with the snapped one (setup then falls back to the snapped vertices), are set up one by
//! one instead.

#![cfg(target_arch = "x86_64")]

use super::setup::{push_var_planes, Coverage, Edge, PlaneBuilder, Prim, WinPos};
use crate::base::geom::{DepthPlane, Plane, Rect};
use std::arch::x86_64::*;

// The lanes load a position as one 32-byte vector (`slot`).
const _: () = assert!(std::mem::size_of::<WinPos>() == 32);

/// Four triangles' set-up, lane `i` being triangle `i`.
#[derive(Default)]
pub(super) struct Lanes {
    area: [i64; 4],
    /// Edge coefficients a, b, c of the three edges.
    edge: [[[i64; 4]; 3]; 3],
    /// Bounding box within the clip rectangle (x0, y0, x1, y1), and the reference pixel.
    bbox: [[i32; 4]; 4],
    reference: [[i32; 4]; 2],
    /// w1x, w1y, w2x, w2y, rx, ry.
    pb: [[f64; 4]; 6],
    /// Lane bits of the perspective triangles, their 1/w weights and 1/w plane.
    persp: u32,
    o: [[f64; 4]; 3],
    wplane: [[f32; 4]; 3],
    /// Depth plane a0, dx, dy, min, max.
    z: [[f64; 4]; 5],
}

/// Vertex `k` of the four triangles: snapped x and y (i32 lanes), x, y, z and 1/w, and
/// whether the snapped values are within +-2^29 (the lanes' bound).
struct Slot {
    xf: __m128i,
    yf: __m128i,
    x: __m128,
    y: __m128,
    z: __m128,
    w: __m128,
    ok: __m128i,
}

/// Vertex `k` of each of the triangles `t` (indices into `win`).
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn slot(win: &[WinPos], t: &[[usize; 3]; 4], k: usize) -> Slot {
    // SAFETY: WinPos is repr(C), 32 bytes: xf, yf (i64), x, y, z, inv_w.
    let l = |w: &WinPos| unsafe { _mm256_loadu_si256(w as *const WinPos as *const __m256i) };
    let (a, b, c, d) = (l(&win[t[0][k]]), l(&win[t[1][k]]), l(&win[t[2][k]]), l(&win[t[3][k]]));
    // Transpose the four records' dwords: per 128-bit half, (xf.lo, xf.hi, yf.lo, yf.hi)
    // and (x, y, z, inv_w) of each record become one vector per field.
    let (t0, t1) = (_mm256_unpacklo_epi32(a, b), _mm256_unpacklo_epi32(c, d));
    let (t2, t3) = (_mm256_unpackhi_epi32(a, b), _mm256_unpackhi_epi32(c, d));
    let (u0, u1) = (_mm256_unpacklo_epi64(t0, t1), _mm256_unpackhi_epi64(t0, t1));
    let (u2, u3) = (_mm256_unpacklo_epi64(t2, t3), _mm256_unpackhi_epi64(t2, t3));
    let (xf, xhi) = (_mm256_castsi256_si128(u0), _mm256_castsi256_si128(u1));
    let (yf, yhi) = (_mm256_castsi256_si128(u2), _mm256_castsi256_si128(u3));
    // In range: within +-2^29, with the high dword the low one's sign.
    let lo = _mm_set1_epi32(-(1 << 29) - 1);
    let hi = _mm_set1_epi32((1 << 29) + 1);
    let xok = _mm_and_si128(_mm_cmpgt_epi32(xf, lo), _mm_cmpgt_epi32(hi, xf));
    let yok = _mm_and_si128(_mm_cmpgt_epi32(yf, lo), _mm_cmpgt_epi32(hi, yf));
    let xs = _mm_cmpeq_epi32(xhi, _mm_srai_epi32::<31>(xf));
    let ys = _mm_cmpeq_epi32(yhi, _mm_srai_epi32::<31>(yf));
    Slot {
        xf,
        yf,
        x: _mm_castsi128_ps(_mm256_extracti128_si256::<1>(u0)),
        y: _mm_castsi128_ps(_mm256_extracti128_si256::<1>(u1)),
        z: _mm_castsi128_ps(_mm256_extracti128_si256::<1>(u2)),
        w: _mm_castsi128_ps(_mm256_extracti128_si256::<1>(u3)),
        ok: _mm_and_si128(_mm_and_si128(xok, yok), _mm_and_si128(xs, ys)),
    }
}

/// One edge function per lane, from `p` to `q`, as `Edge::new` makes it, stored as
/// (a, b, c) lanes.
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn edge(p: (__m128i, __m128i), q: (__m128i, __m128i), out: &mut [[i64; 4]; 3]) {
    let a = _mm_sub_epi32(p.1, q.1);
    let b = _mm_sub_epi32(q.0, p.0);
    let (a64, b64) = (_mm256_cvtepi32_epi64(a), _mm256_cvtepi32_epi64(b));
    // |a|, |b| <= 2^30 and |p| <= 2^29: each product within 2^59, the sum within i64.
    let dot = _mm256_add_epi64(
        _mm256_mul_epi32(a64, _mm256_cvtepi32_epi64(p.0)),
        _mm256_mul_epi32(b64, _mm256_cvtepi32_epi64(p.1)),
    );
    let c = _mm256_sub_epi64(_mm256_setzero_si256(), dot);
    let zero = _mm_setzero_si128();
    let owns =
        _mm_or_si128(_mm_cmpgt_epi32(a, zero), _mm_and_si128(_mm_cmpeq_epi32(a, zero), _mm_cmpgt_epi32(b, zero)));
    // c - 1 where the edge does not own its ties: adding the sign-extended complement.
    let c = _mm256_add_epi64(c, _mm256_cvtepi32_epi64(_mm_xor_si128(owns, _mm_set1_epi32(-1))));
    // SAFETY: four i64 each.
    unsafe {
        _mm256_storeu_si256(out[0].as_mut_ptr() as *mut __m256i, a64);
        _mm256_storeu_si256(out[1].as_mut_ptr() as *mut __m256i, b64);
        _mm256_storeu_si256(out[2].as_mut_ptr() as *mut __m256i, c);
    }
}

/// `PlaneBuilder::plane` in lanes: (a0, dx, dy).
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn plane(pb: &[__m256d; 6], f0: __m256d, f1: __m256d, f2: __m256d) -> [__m256d; 3] {
    let (d1, d2) = (_mm256_sub_pd(f1, f0), _mm256_sub_pd(f2, f0));
    let dx = _mm256_add_pd(_mm256_mul_pd(d1, pb[0]), _mm256_mul_pd(d2, pb[2]));
    let dy = _mm256_add_pd(_mm256_mul_pd(d1, pb[1]), _mm256_mul_pd(d2, pb[3]));
    let a0 = _mm256_add_pd(_mm256_add_pd(f0, _mm256_mul_pd(dx, pb[4])), _mm256_mul_pd(dy, pb[5]));
    [a0, dx, dy]
}

impl Lanes {
    /// The set-up of triangles `tris` (vertex indices into `win`) up to the varyings; false when a lane is outside what lanes
    /// handle (see the module). `depth_max` is the depth buffer's 2^bits - 1 (the polygon
    /// offset is 0).
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) unsafe fn fill(
        &mut self,
        win: &[WinPos],
        tris: &[[usize; 3]; 4],
        view: Rect,
        clip: Rect,
        depth_max: f64,
    ) -> bool {
        // SAFETY: the CPU has AVX2 (this function's contract).
        let v = unsafe { [slot(win, tris, 0), slot(win, tris, 1), slot(win, tris, 2)] };
        // Positive, finite 1/w (so the largest needs no NaN or signed-zero care).
        let (zero_ps, inf_ps) = (_mm_setzero_ps(), _mm_set1_ps(f32::INFINITY));
        let w_good = |w: __m128| _mm_and_ps(_mm_cmp_ps::<_CMP_GT_OQ>(w, zero_ps), _mm_cmp_ps::<_CMP_LT_OQ>(w, inf_ps));
        let w_ok = _mm_and_ps(_mm_and_ps(w_good(v[0].w), w_good(v[1].w)), w_good(v[2].w));
        let pos_ok = _mm_and_si128(_mm_and_si128(v[0].ok, v[1].ok), v[2].ok);
        if _mm_movemask_ps(_mm_and_ps(w_ok, _mm_castsi128_ps(pos_ok))) != 0xF {
            return false;
        }
        // Snapped doubled area (i64 lanes), and the counter-clockwise order.
        let (dx1, dy1) = (_mm_sub_epi32(v[1].xf, v[0].xf), _mm_sub_epi32(v[1].yf, v[0].yf));
        let (dx2, dy2) = (_mm_sub_epi32(v[2].xf, v[0].xf), _mm_sub_epi32(v[2].yf, v[0].yf));
        let w64 = |x: __m128i| _mm256_cvtepi32_epi64(x);
        let area = _mm256_sub_epi64(_mm256_mul_epi32(w64(dx1), w64(dy2)), _mm256_mul_epi32(w64(dx2), w64(dy1)));
        let zero64 = _mm256_setzero_si256();
        let neg64 = _mm256_cmpgt_epi64(zero64, area);
        let pos64 = _mm256_cmpgt_epi64(area, zero64);
        let zero_area = _mm256_cmpeq_epi64(area, zero64);
        let neg = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(neg64, _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6)));
        let p0 = (v[0].xf, v[0].yf);
        let p1 = (_mm_blendv_epi8(v[1].xf, v[2].xf, neg), _mm_blendv_epi8(v[1].yf, v[2].yf, neg));
        let p2 = (_mm_blendv_epi8(v[2].xf, v[1].xf, neg), _mm_blendv_epi8(v[2].yf, v[1].yf, neg));
        // SAFETY: as above.
        unsafe {
            edge(p0, p1, &mut self.edge[0]);
            edge(p1, p2, &mut self.edge[1]);
            edge(p2, p0, &mut self.edge[2]);
        }
        // Boxes, as bbox_of (whose clamps cannot act within +-2^29): first pixel whose centre
        // is >= min, last whose centre is <= max.
        let min3 = |a: __m128i, b: __m128i, c: __m128i| _mm_min_epi32(_mm_min_epi32(a, b), c);
        let max3 = |a: __m128i, b: __m128i, c: __m128i| _mm_max_epi32(_mm_max_epi32(a, b), c);
        let first = |m: __m128i| _mm_srai_epi32::<8>(_mm_add_epi32(m, _mm_set1_epi32(127)));
        let last =
            |m: __m128i| _mm_add_epi32(_mm_srai_epi32::<8>(_mm_sub_epi32(m, _mm_set1_epi32(128))), _mm_set1_epi32(1));
        let fx0 = first(min3(v[0].xf, v[1].xf, v[2].xf));
        let fy0 = first(min3(v[0].yf, v[1].yf, v[2].yf));
        let fx1 = last(max3(v[0].xf, v[1].xf, v[2].xf));
        let fy1 = last(max3(v[0].yf, v[1].yf, v[2].yf));
        let (rx0, ry0) = (_mm_max_epi32(fx0, _mm_set1_epi32(view.x0)), _mm_max_epi32(fy0, _mm_set1_epi32(view.y0)));
        let bbox = [
            _mm_max_epi32(fx0, _mm_set1_epi32(clip.x0)),
            _mm_max_epi32(fy0, _mm_set1_epi32(clip.y0)),
            _mm_min_epi32(fx1, _mm_set1_epi32(clip.x1)),
            _mm_min_epi32(fy1, _mm_set1_epi32(clip.y1)),
        ];
        // Barycentric gradients from the unsnapped positions.
        let pd = |f: __m128| _mm256_cvtps_pd(f);
        let (bx0, by0) = (pd(v[0].x), pd(v[0].y));
        let (ux1, uy1) = (_mm256_sub_pd(pd(v[1].x), bx0), _mm256_sub_pd(pd(v[1].y), by0));
        let (ux2, uy2) = (_mm256_sub_pd(pd(v[2].x), bx0), _mm256_sub_pd(pd(v[2].y), by0));
        let area_px = _mm256_sub_pd(_mm256_mul_pd(ux1, uy2), _mm256_mul_pd(ux2, uy1));
        let sign = _mm256_set1_pd(-0.0);
        let zero = _mm256_setzero_pd();
        let finite = _mm256_cmp_pd::<_CMP_LT_OQ>(_mm256_andnot_pd(sign, area_px), _mm256_set1_pd(f64::INFINITY));
        let nonzero = _mm256_cmp_pd::<_CMP_NEQ_OQ>(area_px, zero);
        let differ = _mm256_xor_pd(_mm256_cmp_pd::<_CMP_GT_OQ>(area_px, zero), _mm256_castsi256_pd(pos64));
        // Zero-area lanes are dropped whatever their unsnapped area; any other lane must
        // keep the unsnapped triangle (the fallback to the snapped one is the scalar path's).
        let unsnapped = _mm256_andnot_pd(differ, _mm256_and_pd(finite, nonzero));
        if _mm256_movemask_pd(_mm256_or_pd(unsnapped, _mm256_castsi256_pd(zero_area))) != 0xF {
            return false;
        }
        let half = _mm256_set1_pd(0.5);
        let pb = [
            _mm256_div_pd(uy2, area_px),
            _mm256_div_pd(_mm256_xor_pd(ux2, sign), area_px),
            _mm256_div_pd(_mm256_xor_pd(uy1, sign), area_px),
            _mm256_div_pd(ux1, area_px),
            _mm256_sub_pd(_mm256_add_pd(_mm256_cvtepi32_pd(rx0), half), bx0),
            _mm256_sub_pd(_mm256_add_pd(_mm256_cvtepi32_pd(ry0), half), by0),
        ];
        // 1/w weights and plane, where 1/w differs between the vertices.
        let persp = _mm_or_ps(_mm_cmp_ps::<_CMP_NEQ_UQ>(v[1].w, v[0].w), _mm_cmp_ps::<_CMP_NEQ_UQ>(v[2].w, v[0].w));
        let wmax = pd(_mm_max_ps(_mm_max_ps(v[0].w, v[1].w), v[2].w));
        let o = [_mm256_div_pd(pd(v[0].w), wmax), _mm256_div_pd(pd(v[1].w), wmax), _mm256_div_pd(pd(v[2].w), wmax)];
        // Depth: the plane of z times depth_max, and the range of z (NaN as 0, clamped to
        // [0, 1]) in buffer units, each plus the zero offset as DepthArgs::apply adds it.
        let dmax = _mm256_set1_pd(depth_max);
        let (z0, z1, z2) = (pd(v[0].z), pd(v[1].z), pd(v[2].z));
        let one = _mm256_set1_pd(1.0);
        let unit = |z: __m256d| {
            let z = _mm256_blendv_pd(z, zero, _mm256_cmp_pd::<_CMP_LT_OQ>(z, zero));
            let z = _mm256_blendv_pd(z, one, _mm256_cmp_pd::<_CMP_GT_OQ>(z, one));
            _mm256_blendv_pd(z, zero, _mm256_cmp_pd::<_CMP_UNORD_Q>(z, z))
        };
        let (c0, c1, c2) = (unit(z0), unit(z1), unit(z2));
        let zlo = _mm256_min_pd(_mm256_min_pd(c0, c1), c2);
        let zhi = _mm256_max_pd(_mm256_max_pd(c0, c1), c2);
        let cl = |x: __m256d| _mm256_min_pd(_mm256_max_pd(_mm256_add_pd(_mm256_mul_pd(x, dmax), zero), zero), dmax);
        // SAFETY: as above; every store writes four values of the vector's lane type.
        unsafe {
            let wp = plane(&pb, o[0], o[1], o[2]);
            let zp = plane(&pb, _mm256_mul_pd(z0, dmax), _mm256_mul_pd(z1, dmax), _mm256_mul_pd(z2, dmax));
            _mm256_storeu_si256(self.area.as_mut_ptr() as *mut __m256i, area);
            for (out, b) in self.bbox.iter_mut().zip(bbox) {
                _mm_storeu_si128(out.as_mut_ptr() as *mut __m128i, b);
            }
            _mm_storeu_si128(self.reference[0].as_mut_ptr() as *mut __m128i, rx0);
            _mm_storeu_si128(self.reference[1].as_mut_ptr() as *mut __m128i, ry0);
            for (out, p) in self.pb.iter_mut().zip(pb) {
                _mm256_storeu_pd(out.as_mut_ptr(), p);
            }
            for k in 0..3 {
                _mm256_storeu_pd(self.o[k].as_mut_ptr(), o[k]);
                _mm_storeu_ps(self.wplane[k].as_mut_ptr(), _mm256_cvtpd_ps(wp[k]));
            }
            _mm256_storeu_pd(self.z[0].as_mut_ptr(), _mm256_add_pd(zp[0], zero));
            _mm256_storeu_pd(self.z[1].as_mut_ptr(), zp[1]);
            _mm256_storeu_pd(self.z[2].as_mut_ptr(), zp[2]);
            _mm256_storeu_pd(self.z[3].as_mut_ptr(), cl(zlo));
            _mm256_storeu_pd(self.z[4].as_mut_ptr(), cl(zhi));
        }
        self.persp = _mm_movemask_ps(persp) as u32;
        true
    }

    /// Triangle `i`'s record, its planes pushed (the varyings `var`), as `setup::triangle`
    /// makes them without flat shading; None when it covers no pixel.
    #[inline(always)]
    pub(super) fn finish(&self, i: usize, var: [&[f32]; 3], state: u32, planes: &mut Vec<Plane>) -> Option<Prim> {
        if self.area[i] == 0 {
            return None;
        }
        let b = &self.bbox;
        let bbox = Rect { x0: b[0][i], y0: b[1][i], x1: b[2][i], y1: b[3][i] };
        if bbox.is_empty() {
            return None;
        }
        let e = &self.edge;
        let edges = [
            Edge { a: e[0][0][i], b: e[0][1][i], c: e[0][2][i] },
            Edge { a: e[1][0][i], b: e[1][1][i], c: e[1][2][i] },
            Edge { a: e[2][0][i], b: e[2][1][i], c: e[2][2][i] },
        ];
        let cov = match super::triangle::small_masks(&edges, bbox) {
            Some((_, _, [0, 0, 0, 0])) => return None,
            Some((x0, y0, m)) => Coverage::Masks { x0, y0, m },
            None => Coverage::Triangle(edges),
        };
        let p = &self.pb;
        let pb = PlaneBuilder { w1x: p[0][i], w1y: p[1][i], w2x: p[2][i], w2y: p[3][i], rx: p[4][i], ry: p[5][i] };
        let var_off = planes.len() as u32;
        let persp = self.persp & (1 << i) != 0;
        let o = if persp {
            let w = &self.wplane;
            planes.push(Plane { a0: w[0][i], dx: w[1][i], dy: w[2][i], min: 0.0, max: 0.0 });
            [self.o[0][i], self.o[1][i], self.o[2][i]]
        } else {
            [1.0; 3]
        };
        push_var_planes(&pb, var, o, None, planes);
        let z = &self.z;
        Some(Prim {
            back: false,
            cov,
            bbox,
            ref_x: self.reference[0][i],
            ref_y: self.reference[1][i],
            z: DepthPlane { a0: z[0][i], dx: z[1][i], dy: z[2][i], min: z[3][i], max: z[4][i] },
            persp,
            var_off,
            nvar: var[0].len() as u16,
            state,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::bins::{Frame, Recorder};
    use super::super::setup::{DepthArgs, WinPos};
    use super::super::workers;
    use super::Lanes;
    use crate::base::geom::Rect;
    use crate::test_rng::XorShift;

    /// Random triangles, mostly the vertex stage's kind (small, perspective, in range), some
    /// big, degenerate or outside what lanes take (huge or unsnapped-inconsistent positions,
    /// bad 1/w, NaN depth): four-lane set-up must record exactly what one-by-one set-up does.
    #[test]
    fn lanes_match_one_by_one_setup() {
        if !super::super::triangle::avx2() {
            return;
        }
        let mut rng = XorShift(0x5eed_1234_abcd_0001);
        let geometry = (4, 256, 192);
        let view = Rect { x0: 0, y0: 0, x1: 256, y1: 192 };
        let (mut taken, mut groups) = (0, 0);
        for round in 0..300 {
            let nvar = [4, 1, 5, 8][round % 4];
            let n = 3 * (1 + rng.next() as usize % 40);
            let mut win = Vec::new();
            let mut var = Vec::new();
            let w_common = 0.1 + (rng.next() % 1000) as f32 / 100.0;
            for i in 0..n {
                let corner = i % 3 == 0;
                let (cx, cy) = if corner {
                    (rng.signed(300 * 256) + 128 * 256, rng.signed(250 * 256) + 96 * 256)
                } else {
                    let last: &WinPos = &win[i - 1];
                    let span = [2560, 256, 40 * 256, 1 << 20][rng.next() as usize % 4];
                    (last.xf + rng.signed(span), last.yf + rng.signed(span))
                };
                let mut p = WinPos {
                    xf: cx,
                    yf: cy,
                    x: cx as f32 / 256.0 + rng.signed(64) as f32 / 65536.0,
                    y: cy as f32 / 256.0 + rng.signed(64) as f32 / 65536.0,
                    z: rng.signed(1000) as f32 / 600.0 + 0.5,
                    inv_w: if round % 3 == 0 { w_common } else { 0.05 + (rng.next() % 4000) as f32 / 1000.0 },
                };
                match rng.next() % 160 {
                    0 => p.xf = 1 << 30,
                    1 => p.yf = -(1 << 29),
                    2 => p.x = f32::NAN,
                    3 => p.x += 3.0,
                    4 => p.z = f32::NAN,
                    5 => p.z = -0.0,
                    6 => p.inv_w = 0.0,
                    7 => p.inv_w = f32::INFINITY,
                    8 => p.xf = win.last().map_or(0, |l: &WinPos| l.xf),
                    _ => {}
                }
                win.push(p);
                var.extend((0..nvar).map(|_| rng.signed(1000) as f32 / 1000.0));
            }
            let tris: Vec<[usize; 3]> = (0..n / 3).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]).collect();
            let clip = if round % 5 == 0 { Rect { x0: 20, y0: 10, x1: 200, y1: 150 } } else { view };
            let depth = DepthArgs { max: 16777215.0, offset: 0.0 };
            let new = || Recorder::new(Frame::new(workers::ntiles(geometry)), geometry, depth.max, false);
            let (mut lanes, mut one) = (new(), new());
            lanes.add_triangles(&tris, (&win, &var, nvar, nvar), view, clip, depth, 7);
            for t in &tris {
                let v = |i: usize| &var[i * nvar..(i + 1) * nvar];
                one.add_triangle_at(
                    [&win[t[0]], &win[t[1]], &win[t[2]]],
                    [v(t[0]), v(t[1]), v(t[2])],
                    None,
                    view,
                    clip,
                    depth,
                    7,
                );
            }
            assert_eq!(lanes.frame.dump(), one.frame.dump(), "round {round}");
            for four in tris.chunks_exact(4) {
                groups += 1;
                let mut l = Lanes::default();
                // SAFETY: avx2() checked the CPU.
                taken += unsafe { l.fill(&win, &[four[0], four[1], four[2], four[3]], view, clip, depth.max) } as usize;
            }
        }
        // Most groups take the lanes, some the fallback.
        assert!(taken * 4 > groups && taken < groups, "{taken} of {groups}");
    }
}
