//! The accumulation buffer (4.2.4): glAccum runs synchronously over the scissor box (or the
//! whole buffer) after pending rendering has been rasterized, and glClear of the accumulation
//! buffer fills it directly.

use super::resolve::{resolve_f32, resolve_u8};
use super::{pack_rgba8, quantize_u8, unpack, ColorData, ColorKind, Framebuffer};
use crate::base::geom::Rect;
use crate::gl::*;

fn clamp1(v: f32) -> f32 {
    v.max(-1.0).min(1.0)
}

/// glAccum(op, value) over `r`. RETURN writes through `mask`; nothing else of the fragment
/// pipeline applies to it (4.2.4). Of a multisample buffer (a window with sample buffers;
/// the accumulation buffer has one value per pixel) the color read is the resolved one and
/// RETURN writes every sample.
pub fn accum(fb: &mut Framebuffer, op: GLenum, value: f32, r: Rect, mask: [bool; 4]) {
    let w = fb.width as usize;
    let n = w * fb.height.max(0) as usize;
    let ns = fb.samples.max(1) as usize;
    // The scissor box may lie partly or wholly outside the buffer.
    let r = r.intersect(Rect { x0: 0, y0: 0, x1: fb.width, y1: fb.height });
    if r.is_empty() {
        return;
    }
    let kind = fb.kind;
    let Some(acc) = fb.accum.as_mut() else { return };
    let keep = !pack_rgba8(
        if mask[0] { 255 } else { 0 },
        if mask[1] { 255 } else { 0 },
        if mask[2] { 255 } else { 0 },
        if mask[3] { 255 } else { 0 },
    );
    for y in r.y0.max(0) as usize..r.y1.max(0) as usize {
        for x in r.x0.max(0) as usize..r.x1.max(0) as usize {
            let i = y * w + x;
            let color = || match &fb.color {
                ColorData::U8(px) => unpack(kind, resolve_u8(px, i, n, ns)),
                ColorData::F32(px) => resolve_f32(px, i, n, ns),
            };
            let a = &mut acc[i];
            match op {
                GL_ACCUM => {
                    let c = color();
                    for k in 0..4 {
                        a[k] = clamp1(a[k] + value * c[k]);
                    }
                }
                GL_LOAD => {
                    let c = color();
                    for k in 0..4 {
                        a[k] = clamp1(value * c[k]);
                    }
                }
                GL_ADD => a.iter_mut().for_each(|v| *v = clamp1(*v + value)),
                GL_MULT => a.iter_mut().for_each(|v| *v = clamp1(*v * value)),
                _ => {
                    // GL_RETURN: scale, clamp to [0,1], store through the color mask.
                    let c = a.map(|v| (v * value).max(0.0).min(1.0));
                    match &mut fb.color {
                        ColorData::U8(px) => {
                            let q = quantize_u8(kind, c);
                            let v = pack_rgba8(q[0], q[1], q[2], if kind == ColorKind::Rgba8 { q[3] } else { 255 });
                            for s in 0..ns {
                                let p = &mut px[i + s * n];
                                *p = (*p & keep) | (v & !keep);
                            }
                        }
                        ColorData::F32(px) => {
                            for s in 0..ns {
                                for k in 0..4 {
                                    if mask[k] {
                                        px[i + s * n][k] = c[k];
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}

/// glClear(GL_ACCUM_BUFFER_BIT) inside `r`.
pub fn clear(fb: &mut Framebuffer, value: [f32; 4], r: Rect) {
    let w = fb.width as usize;
    // The scissor box may lie partly or wholly outside the buffer.
    let r = r.intersect(Rect { x0: 0, y0: 0, x1: fb.width, y1: fb.height });
    if r.is_empty() {
        return;
    }
    let Some(acc) = fb.accum.as_mut() else { return };
    let v = value.map(clamp1);
    for y in r.y0.max(0) as usize..r.y1.max(0) as usize {
        acc[y * w + r.x0.max(0) as usize..y * w + r.x1.max(0) as usize].fill(v);
    }
}
