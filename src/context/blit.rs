//! glBlitFramebuffer (EXT_framebuffer_blit, ARB_framebuffer_object): a rectangle of the read
//! framebuffer's read buffer, depth and stencil copied into the draw framebuffer's draw
//! buffers, depth and stencil, stretched and mirrored as `framebuffer::blit` maps it.
//! Blits bypass the fragment pipeline: only the scissor test applies (4.3.3), not the write
//! masks. The source is read into a copy first, so source and destination may be the same
//! framebuffer (overlapping rectangles are undefined in GL; here the destination gets the
//! source as it was before the blit).

use super::Context;
use crate::base::geom::Rect;
use crate::framebuffer::blit::Axis;
use crate::framebuffer::resolve::{resolve_f32, resolve_u8};
use crate::framebuffer::{pack_rgba8, quantize_u8, ColorBuffer, ColorData, ColorKind, Framebuffer};
use crate::gl::*;

/// The source pixels a blit reads: a rectangle of the read framebuffer.
struct Source {
    rect: Rect,
    /// The framebuffer's size (LINEAR clamps to its edge pixels).
    size: (i32, i32),
    kind: ColorKind,
    /// 8-bit color words, or float colors; empty when no color is blitted.
    words: Vec<u32>,
    floats: Vec<[f32; 4]>,
    depth: Vec<u32>,
    stencil: Vec<u8>,
    /// EXT_framebuffer_sRGB: the 8-bit words are sRGB-encoded and read decoded.
    srgb: bool,
}

impl Source {
    fn at(&self, x: i32, y: i32) -> usize {
        ((y - self.rect.y0) * (self.rect.x1 - self.rect.x0) + x - self.rect.x0) as usize
    }

    fn rgba(&self, x: i32, y: i32) -> [f32; 4] {
        let i = self.at(x, y);
        if self.words.is_empty() {
            return self.floats[i];
        }
        let mut c = unpack(self.kind, self.words[i]);
        if self.srgb {
            let t = &*crate::pixel::srgb::SRGB_TO_LINEAR;
            let b = self.words[i].to_le_bytes();
            c[..3].copy_from_slice(&[t[b[0] as usize], t[b[1] as usize], t[b[2] as usize]]);
        }
        c
    }
}

/// An 8-bit color word of `kind` as RGBA in [0, 1] (alpha 1 without an alpha channel).
fn unpack(kind: ColorKind, w: u32) -> [f32; 4] {
    let b = w.to_le_bytes();
    match kind {
        ColorKind::Rgb565 => [(b[0] >> 3) as f32 / 31.0, (b[1] >> 2) as f32 / 63.0, (b[2] >> 3) as f32 / 31.0, 1.0],
        ColorKind::Rgb8 => [b[0] as f32 / 255.0, b[1] as f32 / 255.0, b[2] as f32 / 255.0, 1.0],
        _ => b.map(|v| v as f32 / 255.0),
    }
}

/// Copy rectangle `r` (inside `fb`) of the front color buffer, depth and stencil: of sample
/// plane `plane`, or with `None` of a multisample framebuffer resolved (EXT_framebuffer_
/// multisample) as `framebuffer::resolve` says.
fn capture(fb: &Framebuffer, r: Rect, color: bool, depth: bool, stencil: bool, plane: Option<u32>) -> Source {
    let mut s = Source {
        rect: r,
        size: (fb.width, fb.height),
        kind: fb.kind,
        words: Vec::new(),
        floats: Vec::new(),
        depth: Vec::new(),
        srgb: false,
        stencil: Vec::new(),
    };
    let w = fb.width as usize;
    let n = w * fb.height as usize;
    let base = plane.unwrap_or(0) as usize * n;
    let resolve = plane.is_none() && fb.samples > 1;
    let ns = fb.samples as usize;
    for y in r.y0..r.y1 {
        let row = base + y as usize * w;
        let span = row + r.x0 as usize..row + r.x1 as usize;
        if color {
            match &fb.color {
                ColorData::U8(p) if resolve => s.words.extend(span.clone().map(|i| resolve_u8(p, i, n, ns))),
                ColorData::F32(p) if resolve => s.floats.extend(span.clone().map(|i| resolve_f32(p, i, n, ns))),
                ColorData::U8(p) => s.words.extend_from_slice(&p[span.clone()]),
                ColorData::F32(p) => s.floats.extend_from_slice(&p[span.clone()]),
            }
        }
        if depth {
            if let Some(d) = &fb.depth {
                s.depth.extend(span.clone().map(|i| d.get(i)));
            }
        }
        if stencil {
            if let Some(st) = &fb.stencil {
                s.stencil.extend_from_slice(&st[span]);
            }
        }
    }
    s
}

impl Context {
    /// glBlitFramebuffer, with Mesa's order of checks.
    pub fn blit_framebuffer(&mut self, src: [i32; 4], dst: [i32; 4], mask: GLbitfield, filter: GLenum) {
        if !self.fbo_complete_or_error(false) || !self.fbo_complete_or_error(true) {
            return;
        }
        if filter != GL_NEAREST && filter != GL_LINEAR {
            return self.set_error(GL_INVALID_ENUM);
        }
        if mask & !(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) != 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) != 0 && filter != GL_NEAREST {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let read_buf = self.read_color_buffer();
        let read_none = self.state.get().read_buffer == GL_NONE || !self.has_read_color();
        let Some((rdepth, rstencil)) = self.read_renderer().map(|r| (r.fb().depth_bits(), r.fb().stencil.is_some()))
        else {
            return;
        };
        let Some((ddepth, dstencil, dw, dh)) = self
            .renderer
            .as_ref()
            .map(|r| (r.fb().depth_bits(), r.fb().stencil.is_some(), r.fb().width, r.fb().height))
        else {
            return;
        };
        // A buffer missing on either side is left out, silently (4.3.3); depth formats must
        // match.
        let depth = mask & GL_DEPTH_BUFFER_BIT != 0 && rdepth > 0 && ddepth > 0;
        if depth && rdepth != ddepth {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let stencil = mask & GL_STENCIL_BUFFER_BIT != 0 && rstencil && dstencil;
        let targets = match self.draw_target() {
            Some(t) if self.fbo.draw == 0 => t.buffers(),
            Some(_) => &[ColorBuffer::Front],
            None => &[],
        };
        let color = mask & GL_COLOR_BUFFER_BIT != 0 && !read_none && !targets.is_empty();
        // EXT_framebuffer_multisample (and Mesa): sample counts must agree when both sides
        // have samples, rectangles of a multisample side have equal sizes, and a resolved
        // color buffer has the draw buffer's format.
        let (rsamples, dsamples) = (self.read_samples(), self.draw_samples());
        if rsamples > 0 && dsamples > 0 && rsamples != dsamples {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let span = |a: i32, b: i32| (b as i64 - a as i64).abs();
        if (rsamples > 0 || dsamples > 0)
            && (span(src[0], src[2]) != span(dst[0], dst[2]) || span(src[1], src[3]) != span(dst[1], dst[3]))
        {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if rsamples > 0 && color {
            let rkind = self.read_renderer().map(|r| r.fb().kind);
            if rkind != self.renderer.as_ref().map(|r| r.fb().kind) {
                return self.set_error(GL_INVALID_OPERATION);
            }
        }
        let ax = Axis { src0: src[0], src1: src[2], dst0: dst[0], dst1: dst[2] };
        let ay = Axis { src0: src[1], src1: src[3], dst0: dst[1], dst1: dst[3] };
        if !(color || depth || stencil) || src[0] == src[2] || src[1] == src[3] || dst[0] == dst[2] || dst[1] == dst[3]
        {
            return;
        }
        let ((x0, x1), (y0, y1)) = (ax.dst_range(), ay.dst_range());
        let out = Rect { x0, y0, x1, y1 }.intersect(self.scissor_rect(dw, dh));
        if out.is_empty() {
            return;
        }
        // The source rectangle with a pixel around it (LINEAR's neighbours), in the read
        // framebuffer.
        let src_rect = |size: (i32, i32)| {
            let lo = |a: i32, b: i32| a.min(b).saturating_sub(1).max(0);
            let hi = |a: i32, b: i32, n: i32| a.max(b).saturating_add(1).min(n);
            Rect {
                x0: lo(src[0], src[2]),
                y0: lo(src[1], src[3]),
                x1: hi(src[0], src[2], size.0),
                y1: hi(src[1], src[3], size.1),
            }
        };
        // Into a multisample framebuffer each sample plane is written: from the same plane of
        // a multisample source, or from the one image of a single-sample one.
        let dplanes = dsamples.max(1) as u32;
        let sources: Vec<Source> = {
            let r = self.read_renderer().expect("checked");
            let px = r.pixels_of(read_buf);
            let rect = src_rect((px.width, px.height));
            if rect.is_empty() {
                return;
            }
            if rsamples > 0 && dsamples > 0 {
                (0..dplanes).map(|p| capture(&px, rect, color, depth, stencil, Some(p))).collect()
            } else {
                vec![capture(&px, rect, color, depth, stencil, None)]
            }
        };
        // EXT_framebuffer_sRGB with FRAMEBUFFER_SRGB on (GL 4.4 18.3.1, as Mesa 22.3 does in
        // compatibility contexts, measured): an sRGB source is decoded, and an sRGB
        // destination encoded; with it off, or between two linear buffers, values are copied.
        let srgb_on = self.state.get().caps.get(GL_FRAMEBUFFER_SRGB);
        let read_srgb = srgb_on && self.read_srgb();
        let mut sources = sources;
        for source in &mut sources {
            source.srgb = read_srgb && !source.words.is_empty();
        }
        let encode = srgb_on && self.renderer.as_ref().is_some_and(|r| r.fb().srgb);
        let channels = self.draw_channels();
        let keep = !pack_rgba8(
            if channels[0] { 255 } else { 0 },
            if channels[1] { 255 } else { 0 },
            if channels[2] { 255 } else { 0 },
            if channels[3] { 255 } else { 0 },
        );
        let (sw, sh) = sources[0].size;
        let r = self.renderer.as_mut().expect("checked");
        let mut first = true;
        let buffers: &[ColorBuffer] = if color { targets } else { &[ColorBuffer::Front] };
        for &b in buffers {
            let mut px = r.pixels_of(b);
            let fb: &mut Framebuffer = &mut px;
            let w = fb.width as usize;
            let n = w * fb.height as usize;
            let kind = fb.kind;
            for plane in 0..dplanes {
                let source = &sources[(plane as usize).min(sources.len() - 1)];
                let at = plane as usize * n;
                let raw = !source.words.is_empty()
                    && !source.srgb
                    && !encode
                    && matches!(fb.color, ColorData::U8(_))
                    && (kind == source.kind || kind != ColorKind::Rgb565 && source.kind != ColorKind::Rgb565);
                for y in out.y0..out.y1 {
                    let Some(sy) = ay.nearest(y, sh) else { continue };
                    let ly = if filter == GL_LINEAR { ay.linear(y, sh) } else { None };
                    for x in out.x0..out.x1 {
                        let Some(sx) = ax.nearest(x, sw) else { continue };
                        let i = at + y as usize * w + x as usize;
                        if color {
                            let lin = (filter == GL_LINEAR).then(|| ax.linear(x, sw)).flatten();
                            let c = match (lin, ly) {
                                (Some((xa, xb, wx)), Some((ya, yb, wy))) => {
                                    let lerp = |a: [f32; 4], b: [f32; 4], t: f32| {
                                        [0, 1, 2, 3].map(|k| a[k] + (b[k] - a[k]) * t)
                                    };
                                    let top = lerp(source.rgba(xa, ya), source.rgba(xb, ya), wx);
                                    let bot = lerp(source.rgba(xa, yb), source.rgba(xb, yb), wx);
                                    Err(lerp(top, bot, wy))
                                }
                                _ if raw => Ok(source.words[source.at(sx, sy)]),
                                _ => Err(source.rgba(sx, sy)),
                            };
                            match &mut fb.color {
                                ColorData::U8(p) => {
                                    let v = match c {
                                        Ok(wd) => wd,
                                        Err(f) if encode => {
                                            let e = crate::pixel::srgb::encode_u8;
                                            let a = quantize_u8(kind, f)[3];
                                            pack_rgba8(e(f[0]), e(f[1]), e(f[2]), a)
                                        }
                                        Err(f) => {
                                            let q = quantize_u8(kind, f);
                                            pack_rgba8(q[0], q[1], q[2], q[3])
                                        }
                                    };
                                    p[i] = (p[i] & keep) | (v & !keep);
                                }
                                ColorData::F32(p) => {
                                    let f = match c {
                                        Ok(wd) => unpack(source.kind, wd),
                                        Err(f) => f,
                                    };
                                    for k in 0..4 {
                                        if channels[k] {
                                            p[i][k] = f[k];
                                        }
                                    }
                                }
                            }
                        }
                        if first {
                            let s = source.at(sx, sy);
                            if depth {
                                if let Some(d) = fb.depth.as_mut() {
                                    d.set(i, source.depth[s]);
                                }
                            }
                            if stencil {
                                if let Some(st) = fb.stencil.as_mut() {
                                    st[i] = source.stencil[s];
                                }
                            }
                        }
                    }
                }
            }
            drop(px);
            r.note_written(b);
            first = false;
        }
    }
}
