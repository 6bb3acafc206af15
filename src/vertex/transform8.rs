//! The position pass of the vertex stage (`transform` in the parent module) for eight
//! vertices at once in explicit AVX2: clip coordinates, the view-volume test, the outcode and
//! the window position, each lane with the operations of the scalar pass in the same order
//! (glam's Mat4 * Vec4 is ((x_axis x + y_axis y) + z_axis z) + w_axis w; the clamps are
//! compare-and-blend so NaN and -0 come out as `f32::clamp` leaves them; `to_fixed` as
//! `raster::to_fixed`), so bit for bit the scalar pass (tested below). Only for draws without
//! user clip planes, whose distances the scalar pass adds.

use super::clip::{ClipPlanes, CODE_BAD};
use super::Win;
use glam::Mat4;
use std::arch::x86_64::*;

/// The results for eight vertices.
pub struct Out8 {
    pub clip: [[f32; 4]; 8],
    pub code: [u16; 8],
    pub win: [Win; 8],
    pub outside: [bool; 8],
}

/// `raster::to_fixed` per lane, as i32 (its range is +-2^29).
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn to_fixed8(v: __m256) -> __m256i {
    let lim = _mm256_set1_ps((1i64 << 29) as f32);
    let s = _mm256_mul_ps(v, _mm256_set1_ps(crate::raster::FIXED_ONE as f32));
    // NaN to 0, then the two compare-selects of to_fixed.
    let s = _mm256_andnot_ps(_mm256_cmp_ps::<_CMP_UNORD_Q>(s, s), s);
    let neg_lim = _mm256_sub_ps(_mm256_setzero_ps(), lim);
    let s = _mm256_blendv_ps(neg_lim, s, _mm256_cmp_ps::<_CMP_GT_OQ>(s, neg_lim));
    let s = _mm256_blendv_ps(lim, s, _mm256_cmp_ps::<_CMP_LT_OQ>(s, lim));
    let t = _mm256_cvttps_epi32(s);
    let frac = _mm256_sub_ps(s, _mm256_cvtepi32_ps(t));
    // Compare masks are -1 where true: t - (frac >= 0.5) + (frac <= -0.5).
    let up = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_GE_OQ>(frac, _mm256_set1_ps(0.5)));
    let down = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_LE_OQ>(frac, _mm256_set1_ps(-0.5)));
    _mm256_add_epi32(_mm256_sub_epi32(t, up), down)
}

/// Transform the eight positions `pos`.
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
pub unsafe fn transform8(
    pos: &[[f32; 4]; 8],
    m: &Mat4,
    [sx, ox, sy, oy, sz, oz]: [f32; 6],
    planes: &ClipPlanes,
) -> Out8 {
    let lane = |c: usize| {
        _mm256_setr_ps(pos[0][c], pos[1][c], pos[2][c], pos[3][c], pos[4][c], pos[5][c], pos[6][c], pos[7][c])
    };
    let (x, y, z, w) = (lane(0), lane(1), lane(2), lane(3));
    let cols = [m.x_axis, m.y_axis, m.z_axis, m.w_axis];
    let row = |r: usize| {
        let t =
            _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(cols[0][r]), x), _mm256_mul_ps(_mm256_set1_ps(cols[1][r]), y));
        let t = _mm256_add_ps(t, _mm256_mul_ps(_mm256_set1_ps(cols[2][r]), z));
        _mm256_add_ps(t, _mm256_mul_ps(_mm256_set1_ps(cols[3][r]), w))
    };
    let c = [row(0), row(1), row(2), row(3)];
    let cw = c[3];
    let abs = |v: __m256| _mm256_and_ps(v, _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFF_FFFF)));
    // outside = !(|x| <= w && |y| <= w && |z| <= w)
    let inside = _mm256_and_ps(
        _mm256_and_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(abs(c[0]), cw), _mm256_cmp_ps::<_CMP_LE_OQ>(abs(c[1]), cw)),
        _mm256_cmp_ps::<_CMP_LE_OQ>(abs(c[2]), cw),
    );
    // ClipPlanes::code: NaN or infinite coordinates, else the six distances.
    let inf = _mm256_set1_ps(f32::INFINITY);
    let finite = _mm256_and_ps(
        _mm256_and_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(abs(c[0]), inf), _mm256_cmp_ps::<_CMP_LT_OQ>(abs(c[1]), inf)),
        _mm256_and_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(abs(c[2]), inf), _mm256_cmp_ps::<_CMP_LT_OQ>(abs(cw), inf)),
    );
    let k = |i: usize| _mm256_set1_ps(planes.planes[i][3]);
    let neg = |v: __m256| _mm256_xor_ps(v, _mm256_set1_ps(-0.0));
    let d = [
        _mm256_add_ps(c[2], cw),
        _mm256_add_ps(neg(c[2]), cw),
        _mm256_add_ps(c[0], _mm256_mul_ps(k(2), cw)),
        _mm256_add_ps(neg(c[0]), _mm256_mul_ps(k(3), cw)),
        _mm256_add_ps(c[1], _mm256_mul_ps(k(4), cw)),
        _mm256_add_ps(neg(c[1]), _mm256_mul_ps(k(5), cw)),
    ];
    let mut code = _mm256_setzero_si256();
    for (i, di) in d.iter().enumerate() {
        // !(d >= 0): not-greater-or-equal, true for NaN.
        let out = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_NGE_UQ>(*di, _mm256_setzero_ps()));
        code = _mm256_or_si256(code, _mm256_and_si256(out, _mm256_set1_epi32(1 << i)));
    }
    let bad = _mm256_set1_epi32((CODE_BAD | 0x3F) as i32);
    let code = _mm256_blendv_epi8(bad, code, _mm256_castps_si256(finite));
    // window(): divide, viewport, clamp z to [0, 1] as f32::clamp (NaN and -0 kept), snap.
    let inv_w = _mm256_div_ps(_mm256_set1_ps(1.0), cw);
    let wx = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(c[0], inv_w), _mm256_set1_ps(sx)), _mm256_set1_ps(ox));
    let wy = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(c[1], inv_w), _mm256_set1_ps(sy)), _mm256_set1_ps(oy));
    let wz = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(c[2], inv_w), _mm256_set1_ps(sz)), _mm256_set1_ps(oz));
    let one = _mm256_set1_ps(1.0);
    let wz = _mm256_blendv_ps(wz, _mm256_setzero_ps(), _mm256_cmp_ps::<_CMP_LT_OQ>(wz, _mm256_setzero_ps()));
    let wz = _mm256_blendv_ps(wz, one, _mm256_cmp_ps::<_CMP_GT_OQ>(wz, one));
    // SAFETY: AVX2 (this function's contract).
    let (xf, yf) = unsafe { (to_fixed8(wx), to_fixed8(wy)) };

    let mut o = Out8 { clip: [[0.0; 4]; 8], code: [0; 8], win: [Win::default(); 8], outside: [false; 8] };
    let (mut cs, mut codes, mut xs, mut ys) = ([[0f32; 8]; 4], [0i32; 8], [0i32; 8], [0i32; 8]);
    let (mut fx, mut fy, mut fz, mut fw) = ([0f32; 8], [0f32; 8], [0f32; 8], [0f32; 8]);
    // SAFETY: 8-lane stores into arrays of 8, with AVX2.
    unsafe {
        for (a, v) in cs.iter_mut().zip(c) {
            _mm256_storeu_ps(a.as_mut_ptr(), v);
        }
        _mm256_storeu_si256(codes.as_mut_ptr() as *mut __m256i, code);
        _mm256_storeu_si256(xs.as_mut_ptr() as *mut __m256i, xf);
        _mm256_storeu_si256(ys.as_mut_ptr() as *mut __m256i, yf);
        _mm256_storeu_ps(fx.as_mut_ptr(), wx);
        _mm256_storeu_ps(fy.as_mut_ptr(), wy);
        _mm256_storeu_ps(fz.as_mut_ptr(), wz);
        _mm256_storeu_ps(fw.as_mut_ptr(), inv_w);
    }
    let inside = _mm256_movemask_ps(inside);
    for j in 0..8 {
        o.clip[j] = [cs[0][j], cs[1][j], cs[2][j], cs[3][j]];
        o.code[j] = codes[j] as u16;
        o.outside[j] = inside >> j & 1 == 0;
        if codes[j] == 0 {
            o.win[j] = Win { xf: xs[j] as i64, yf: ys[j] as i64, x: fx[j], y: fy[j], z: fz[j], inv_w: fw[j] };
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    /// Against the scalar pass, field by field and bit by bit: random positions in and out
    /// of the volume, on its faces, behind the eye, huge, infinite and NaN, through a
    /// perspective and an orthographic matrix.
    #[test]
    #[allow(clippy::needless_range_loop)]
    fn transform8_matches_scalar() {
        if !std::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut seed = 7u32;
        let mut rnd = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
        };
        let persp = Mat4::perspective_rh_gl(1.0, 1.33, 0.5, 50.0) * Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0));
        let ortho = Mat4::orthographic_rh_gl(-2.0, 2.0, -1.5, 1.5, -1.0, 1.0);
        let specials = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, 0.0, -0.0, 1.0, -1.0];
        let mut checked = 0;
        let vp = [320.0, 320.0, 240.0, 240.0, 0.5, 0.5];
        for mvp in [persp, ortho, Mat4::IDENTITY] {
            let planes = ClipPlanes::new(vp[0], vp[1], vp[2], vp[3]);
            for round in 0..400 {
                let mut pos = [[0f32; 4]; 8];
                for (j, v) in pos.iter_mut().enumerate() {
                    let scale = [1.0, 3.0, 1e6][round % 3];
                    *v = [rnd() * scale, rnd() * scale, rnd() * scale * 4.0, if round % 5 == 0 { rnd() } else { 1.0 }];
                    if (round + j) % 7 == 0 {
                        v[j % 4] = specials[(round / 7 + j) % specials.len()];
                    }
                }
                // SAFETY: AVX2 checked above.
                let got = unsafe { transform8(&pos, &mvp, vp, &planes) };
                for j in 0..8 {
                    let c = (mvp * glam::Vec4::from_array(pos[j])).to_array();
                    let w = c[3];
                    let outside = !(c[0].abs() <= w && c[1].abs() <= w && c[2].abs() <= w);
                    let code = planes.code(c);
                    let win = if code == 0 { super::super::window(c, vp) } else { Win::default() };
                    assert_eq!(got.clip[j].map(f32::to_bits), c.map(f32::to_bits), "{:?}", pos[j]);
                    assert_eq!(got.code[j], code, "{:?}", pos[j]);
                    assert_eq!(got.outside[j], outside, "{:?}", pos[j]);
                    let g = got.win[j];
                    assert_eq!(
                        (g.xf, g.yf, g.x.to_bits(), g.y.to_bits(), g.z.to_bits(), g.inv_w.to_bits()),
                        (win.xf, win.yf, win.x.to_bits(), win.y.to_bits(), win.z.to_bits(), win.inv_w.to_bits()),
                        "{:?}",
                        pos[j]
                    );
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 3 * 400 * 8);
    }
}
