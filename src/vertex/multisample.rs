//! Points and lines for multisample rasterization (3.3.3, 3.4.4): with GL_MULTISAMPLE on in a
//! framebuffer with sample planes, a line is the rectangle of its width centred on the
//! segment (two edges parallel to it at half the width, two through the endpoints,
//! perpendicular), a point the square of its size centred on it, whether or not they are
//! antialiased, and the samples inside are covered. Both are set up as two triangles whose
//! corners carry the endpoints' (or the point's) attributes, so coverage per sample is the
//! triangles' (`raster::multisample`) and attributes interpolate along the line only.
//! Measured on llvmpipe: lines are exactly those rectangles, a stipple cuts them at
//! whole pixel steps along the major axis (Euclidean with GL_LINE_SMOOTH), and points are squares of their
//! unrounded size (also antialiased ones and sprites, where the spec asks for a circle
//! for antialiased points; llvmpipe's squares are followed, as the images compare).

use super::VertexParams;
use crate::raster::bins::Recorder;
use crate::raster::setup::{DepthArgs, SpriteR, WinPos, WinVert};
use crate::raster::to_fixed;

/// Sizes for multisample rasterization, as the state gives them (unrounded).
#[derive(Clone, Copy, Debug)]
pub struct MsRaster {
    pub line_width: f32,
    pub point_size: f32,
}

fn corner(p: &WinPos, x: f32, y: f32) -> WinPos {
    WinPos { xf: to_fixed(x), yf: to_fixed(y), x, y, z: p.z, inv_w: p.inv_w }
}

/// The quad a, b, c, d (in order around it) as two triangles sharing the diagonal a-c.
fn quad(q: [&WinVert; 4], flat: Option<&[f32]>, d: DepthArgs, p: &VertexParams, r: &mut Recorder) {
    r.add_triangle([q[0], q[1], q[2]], flat, p.view_rect, p.clip_rect, d, p.state);
    r.add_triangle([q[0], q[2], q[3]], flat, p.view_rect, p.clip_rect, d, p.state);
}

/// One multisample line segment; advances the stipple counter by its major-axis length.
#[allow(clippy::too_many_arguments)]
pub(super) fn line(
    a: &WinVert,
    b: &WinVert,
    flat: Option<&[f32]>,
    d: DepthArgs,
    p: &VertexParams,
    ms: MsRaster,
    counter: &mut u32,
    r: &mut Recorder,
) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len = (dx * dx + dy * dy).sqrt();
    let major = dx.abs().max(dy.abs());
    if !(len > 0.0 && len.is_finite()) {
        return;
    }
    // Half the width along the unit normal.
    let h = 0.5 * ms.line_width;
    let (nx, ny) = (-dy / len * h, dx / len * h);
    let piece = |t0: f32, t1: f32, r: &mut Recorder| {
        let at = |t: f32| (a.x + dx * t, a.y + dy * t);
        let lerp = |t: f32, out: &mut Vec<f32>| {
            out.clear();
            out.extend(a.var.iter().zip(b.var).map(|(&u, &v)| u + (v - u) * t));
        };
        let (mut va, mut vb) = (Vec::new(), Vec::new());
        lerp(t0, &mut va);
        lerp(t1, &mut vb);
        let pa = WinPos { z: a.z + (b.z - a.z) * t0, inv_w: a.inv_w + (b.inv_w - a.inv_w) * t0, ..a.pos };
        let pb = WinPos { z: a.z + (b.z - a.z) * t1, inv_w: a.inv_w + (b.inv_w - a.inv_w) * t1, ..a.pos };
        let ((x0, y0), (x1, y1)) = (at(t0), at(t1));
        let q = [
            WinVert { pos: corner(&pa, x0 - nx, y0 - ny), var: &va },
            WinVert { pos: corner(&pb, x1 - nx, y1 - ny), var: &vb },
            WinVert { pos: corner(&pb, x1 + nx, y1 + ny), var: &vb },
            WinVert { pos: corner(&pa, x0 + nx, y0 + ny), var: &va },
        ];
        quad([&q[0], &q[1], &q[2], &q[3]], flat, d, p, r);
    };
    match p.line_stipple {
        None => piece(0.0, 1.0, r),
        Some((factor, pattern)) => {
            // As llvmpipe (Mesa's draw module): the segment's length is its major-axis
            // length, or its Euclidean one when GL_LINE_SMOOTH is on; step k of the
            // ceil(length) steps is on when bit (counter + k) / factor of the pattern is,
            // each run of on steps is one rectangle, and the counter advances by the steps.
            let length = if p.smooth_line_width.is_some() { len } else { major };
            let n = length.ceil().min(1e6) as u32;
            let on = |k: u32| pattern >> ((counter.wrapping_add(k) / factor) & 15) & 1 != 0;
            let mut k = 0;
            while k < n {
                if !on(k) {
                    k += 1;
                    continue;
                }
                let start = k;
                while k < n && on(k) {
                    k += 1;
                }
                piece(start as f32 / length, (k as f32 / length).min(1.0), r);
            }
            *counter = counter.wrapping_add(n);
        }
    }
}

/// One multisample point of `size` (a sprite's texture coordinates replaced at the corners
/// as `setup::sprite_point` does per pixel; `tex_off` is the first texture varying).
pub(super) fn point(v: &WinVert, size: f32, d: DepthArgs, p: &VertexParams, tex_off: usize, r: &mut Recorder) {
    if !(v.x.is_finite() && v.y.is_finite() && size > 0.0) {
        return;
    }
    let h = 0.5 * size;
    // Corners lower-left, lower-right, upper-right, upper-left with (s, t) of a sprite
    // (ARB_point_sprite: s from 0 at the left, t from 1 at the bottom to 0 at the top).
    let corners = [(-h, -h, 0.0, 1.0), (h, -h, 1.0, 1.0), (h, h, 1.0, 0.0), (-h, h, 0.0, 0.0)];
    let vars: Vec<Vec<f32>> = corners
        .iter()
        .map(|&(_, _, s, t)| {
            let mut var = v.var.to_vec();
            if let Some((_, c)) = p.sprite {
                for k in 0..8 {
                    let at = tex_off + 4 * k;
                    if c.replace >> k & 1 == 0 || at + 4 > var.len() {
                        continue;
                    }
                    let unit = &v.var[at..at + 4];
                    let q = if unit[3] != 0.0 { unit[3] } else { f32::MIN_POSITIVE };
                    let rr = match c.r_mode {
                        SpriteR::Zero => 0.0,
                        SpriteR::S => unit[0] / q,
                        SpriteR::R => unit[2] / q,
                    };
                    var[at..at + 4].copy_from_slice(&[s, t, rr, 1.0]);
                }
            }
            var
        })
        .collect();
    let q: Vec<WinVert> = corners
        .iter()
        .zip(&vars)
        .map(|(&(ox, oy, _, _), var)| WinVert { pos: corner(v, v.x + ox, v.y + oy), var })
        .collect();
    quad([&q[0], &q[1], &q[2], &q[3]], None, d, p, r);
}
