//! glBitmap, glDrawPixels and glCopyPixels (3.6.4, 3.7, 4.3.3) on the context: the image
//! is unpacked (or read from the framebuffer), passed through pixel transfer and zoomed into
//! one value per window pixel of the rectangle it covers, clipped to the framebuffer and the
//! scissor box (so memory never exceeds the framebuffer's size whatever the zoom), and
//! binned as one rectangle primitive whose fragments take the raster position's remaining
//! values (see `fragment::pixels`).

use super::Context;
use crate::base::geom::{DepthPlane, Plane, Rect};
use crate::fragment::pixels::{pixel_draw_state, BitRows, PixelData, PixelImage};
use crate::framebuffer::{ColorData, ColorKind, DepthData, Framebuffer};
use crate::gl::*;
use crate::pixel::imaging::{Dims, Image, Stages};
use crate::pixel::transfer::Transfer;
use crate::raster::setup::{Coverage, Prim};
use crate::texture::upload::rect::RectReader;

/// Which window pixels the groups 0..n of a row (or column) cover at zoom `z` from raster
/// coordinate `r` (3.6.4): group k covers the pixels whose centres lie in the half-open
/// interval between r + z k and r + z (k + 1), its lower end included whichever the sign of
/// z. Returns the covered pixels [a, b).
fn zoom_span(r: f32, z: f32, n: usize) -> (i64, i64) {
    if z == 0.0 || n == 0 || !r.is_finite() || !z.is_finite() {
        return (0, 0);
    }
    let (r, z) = (r as f64, z as f64);
    let e = r + z * n as f64;
    let (lo, hi) = (r.min(e), r.max(e));
    let cl = |v: f64| v.clamp(-(1i64 << 40) as f64, (1i64 << 40) as f64);
    ((cl(lo - 0.5)).ceil() as i64, (cl(hi - 0.5)).ceil() as i64)
}

/// The group whose zoomed region holds the centre of pixel `p` (see [`zoom_span`]).
#[inline]
fn zoom_src(r: f32, z: f32, n: usize, p: i32) -> usize {
    let t = (p as f64 + 0.5 - r as f64) / z as f64;
    let k = if z > 0.0 { t.floor() } else { t.ceil() - 1.0 };
    (k.max(0.0) as usize).min(n - 1)
}

/// What Mesa adds to the raster position before taking the floor for glBitmap.
const BITMAP_EPSILON: f32 = 1e-4;

/// The raster position coordinate glDrawPixels and glCopyPixels draw from: rounded to an
/// integer, halves away from zero, in f32 as Mesa does. 3.6.4 places the image's groups at
/// x_r + n (zoomed) and draws the pixels whose centres they cover, which for zoom 1 is the
/// same rounding except for halves, which it takes down (19.5 -> 19, Mesa and here 20); with
/// a zoom the rectangle then starts at the rounded position, as in Mesa.
fn pixel_origin(r: f32) -> f32 {
    if !r.is_finite() || r.abs() >= (1u32 << 30) as f32 {
        return r;
    }
    let t = if r >= 0.0 { r + 0.5 } else { r - 0.5 };
    t.trunc()
}

/// Window rectangle covered by a `w` x `h` image at raster position (x, y) with zoom.
fn zoom_rect(x: f32, y: f32, zoom: [f32; 2], w: usize, h: usize) -> Rect {
    let (x0, x1) = zoom_span(x, zoom[0], w);
    let (y0, y1) = zoom_span(y, zoom[1], h);
    let c = |v: i64| v.clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
    Rect { x0: c(x0), y0: c(y0), x1: c(x1), y1: c(y1) }
}

fn try_fill<T>(clip: Rect, mut f: impl FnMut(i32, i32) -> T) -> Result<Vec<T>, GLenum> {
    let n = (clip.x1 - clip.x0) as usize * (clip.y1 - clip.y0) as usize;
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
    for y in clip.y0..clip.y1 {
        for x in clip.x0..clip.x1 {
            v.push(f(x, y));
        }
    }
    Ok(v)
}

/// A depth value in [0, 1] in buffer units.
fn depth_units(d: f32, max: f64) -> u32 {
    (d.max(0.0).min(1.0) as f64 * max).round() as u32
}

/// A client image after pixel transfer: bytes, description and unpack state to upload.
pub type TransferredImage = (Vec<u8>, crate::texture::upload::ClientImage, crate::pixel::PixelStore);

/// The kind of image glDrawPixels/glCopyPixels draws.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Color,
    Depth,
    Stencil,
    /// EXT_packed_depth_stencil's DEPTH_STENCIL: depth and stencil together.
    DepthStencil,
}

/// The pixels of a rectangle before zoom: read from client memory or copied from the
/// framebuffer (already through pixel transfer).
enum Source<'a> {
    Client(&'a RectReader<'a>, GLenum),
    Copied(&'a CopiedRect),
}

enum CopiedRect {
    Color(Vec<[f32; 4]>, usize),
    Depth(Vec<f32>, usize),
    Stencil(Vec<u8>, usize),
    DepthStencil(Vec<f32>, Vec<u8>, usize),
}

/// RGBA of the color buffer at index `i`, exactly as stored.
fn fb_color(fb: &Framebuffer, i: usize) -> [f32; 4] {
    match &fb.color {
        ColorData::U8(px) if fb.kind == ColorKind::Rgb565 => {
            let b = px[i].to_le_bytes();
            [(b[0] >> 3) as f32 / 31.0, (b[1] >> 2) as f32 / 63.0, (b[2] >> 3) as f32 / 31.0, 1.0]
        }
        ColorData::U8(px) => px[i].to_le_bytes().map(|v| v as f32 / 255.0),
        ColorData::F32(px) => px[i],
    }
}

/// [`fb_color`] of an sRGB image read with GL_FRAMEBUFFER_SRGB on (glCopyPixels): R, G, B
/// decoded, so that the copy's fragments, encoded again on the way into an sRGB draw buffer,
/// keep their values (as Mesa 22.3 does, measured: an sRGB-to-sRGB copy is exact).
fn fb_color_decoded(fb: &Framebuffer, i: usize) -> [f32; 4] {
    match &fb.color {
        ColorData::U8(px) if fb.kind != ColorKind::Rgb565 => {
            let t = &*crate::pixel::srgb::SRGB_TO_LINEAR;
            let b = px[i].to_le_bytes();
            [t[b[0] as usize], t[b[1] as usize], t[b[2] as usize], b[3] as f32 / 255.0]
        }
        _ => fb_color(fb, i),
    }
}

impl Context {
    /// Bin a rectangle covering `rect` (window pixels), its data made by `make` over the
    /// clipped rectangle.
    fn draw_rect(&mut self, rect: Rect, make: impl FnOnce(Rect, f64) -> Result<PixelData, GLenum>) {
        let Some((clip, dmax)) = self.pixel_clip(rect) else { return };
        let data = match make(clip, dmax) {
            Ok(d) => d,
            Err(e) => return self.set_error(e),
        };
        let fp = self.fragment_params();
        let r = self.renderer.as_mut().expect("pixel_clip checked it");
        let img = std::sync::Arc::new(PixelImage { rect: clip, data });
        let ds = pixel_draw_state(&fp, r.fb(), Some(img));
        let state = r.push_state(ds);
        self.push_rect_prim(clip, Coverage::Rect, state, &fp, dmax);
    }

    /// `rect` clipped to the framebuffer and scissor box, and 2^bits - 1 of the depth
    /// buffer; None when nothing is left (or there is no framebuffer).
    fn pixel_clip(&mut self, rect: Rect) -> Option<(Rect, f64)> {
        let Some(r) = self.renderer.as_ref() else {
            self.no_framebuffer(false);
            return None;
        };
        let clip = rect.intersect(self.scissor_rect(r.fb().width, r.fb().height));
        let dmax = r.fb().depth.as_ref().map_or(1.0, |d| d.max_value() as f64);
        (!clip.is_empty()).then_some((clip, dmax))
    }

    /// Bin the primitive of a pixel rectangle or bitmap over `clip` with snapshot `state`:
    /// the raster position's values as constant planes.
    fn push_rect_prim(
        &mut self,
        clip: Rect,
        cov: Coverage,
        state: u32,
        fp: &crate::fragment::FragmentParams,
        dmax: f64,
    ) {
        let rp = self.state.get().current.raster;
        let fog = fp.fog.map(|f| if f.per_vertex { self.fog_params().factor(rp.distance) } else { rp.distance });
        let r = self.renderer.as_mut().expect("pixel_clip checked it");
        let rec = r.record();
        let planes = rec.planes_mut();
        let var_off = planes.len() as u32;
        let konst = |v: f32| Plane { a0: v, dx: 0.0, dy: 0.0, min: v, max: v };
        planes.extend(rp.color.map(konst));
        if fp.color_sum {
            planes.extend(rp.secondary.map(konst));
        }
        for t in &fp.texture {
            planes.extend(rp.texcoord[t.unit].map(konst));
        }
        if let Some(f) = fog {
            planes.push(konst(f));
        }
        let nvar = (planes.len() as u32 - var_off) as u16;
        let z = (rp.pos[2].max(0.0).min(1.0) as f64 * dmax).round();
        rec.add_prim(Prim {
            back: false,
            cov,
            bbox: clip,
            ref_x: clip.x0,
            ref_y: clip.y0,
            z: DepthPlane { a0: z, dx: 0.0, dy: 0.0, min: z, max: z },
            persp: false,
            var_off,
            nvar,
            state,
        });
        r.end_primitive();
    }

    /// A bitmap's bits over `rect` (clipped) as its coverage: the bits go to the frame's
    /// arena and one snapshot serves consecutive bitmaps, so a glBitmap allocates nothing
    /// (each had made a snapshot, an image and a bit vector, and malloc and free were a
    /// quarter of bench_bitmap_text, the frees on other threads).
    fn draw_bitmap(&mut self, rect: Rect, row: impl FnMut(i32, i32, usize) -> u64) {
        let Some((clip, dmax)) = self.pixel_clip(rect) else { return };
        let fp = self.fragment_params();
        let r = self.renderer.as_mut().expect("pixel_clip checked it");
        let state = r.bitmap_state_index(|fb| pixel_draw_state(&fp, fb, None));
        let bits = r.record().bits_mut();
        let at = bits.len();
        if let Err(e) = BitRows::fill(clip, row, bits) {
            bits.truncate(at);
            return self.set_error(e);
        }
        self.push_rect_prim(clip, Coverage::Bitmap { bits: at as u32 }, state, &fp, dmax);
    }

    /// In feedback mode, `token` and the raster position as a feedback vertex (5.3).
    fn raster_feedback(&mut self, token: GLenum) {
        let r = self.state.get().current.raster;
        let v = crate::vertex::feedback::FbVertex { win: r.pos.map(f64::from), color: r.color, tex: r.texcoord[0] };
        self.feedback_raster_token(token, &v);
    }

    /// glBitmap (3.7); `bits` is None for a NULL bitmap.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        w: i32,
        h: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        bits: Option<&RectReader<'_>>,
    ) {
        if w < 0 || h < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !self.state.get().current.raster.valid {
            return;
        }
        if self.render.mode != GL_RENDER {
            // 5.2/5.3: no pixels in selection or feedback mode; feedback records the token.
            self.raster_feedback(GL_BITMAP_TOKEN);
        } else if let Some(b) = bits.filter(|_| w > 0 && h > 0) {
            let [xr, yr, ..] = self.state.get().current.raster.pos;
            let c = |v: f32| (v.floor() as i64).clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
            // 3.7 puts the bitmap's lower left corner at floor(xr - xo); Mesa first adds 1e-4
            // (in f32, as here), so a raster position a rounding error short of an integer
            // (19.9999981 from an ortho transform of 20) draws from that integer.
            let (x0, y0) = (c(xr + BITMAP_EPSILON - xorig), c(yr + BITMAP_EPSILON - yorig));
            let rect = Rect { x0, y0, x1: x0.saturating_add(w), y1: y0.saturating_add(h) };
            self.draw_bitmap(rect, |x, y, n| b.bit_row((x - x0) as usize, (y - y0) as usize, n).unwrap_or(0));
        }
        self.current_mut().raster.pos[0] += xmove;
        self.current_mut().raster.pos[1] += ymove;
    }

    /// Errors of glDrawPixels/glCopyPixels for a kind: no depth or stencil buffer.
    fn check_buffers(&mut self, kind: Kind) -> bool {
        let Some(fb) = self.renderer.as_ref().map(|r| r.fb()) else {
            self.no_framebuffer(false);
            return false;
        };
        let ok = match kind {
            Kind::Depth => fb.depth.is_some(),
            Kind::Stencil => fb.stencil.is_some(),
            Kind::DepthStencil => fb.depth.is_some() && fb.stencil.is_some(),
            Kind::Color => true,
        };
        if !ok {
            self.set_error(GL_INVALID_OPERATION);
        }
        ok
    }

    /// Zoom a `w` x `h` source at the raster position and bin it.
    fn draw_source(&mut self, origin: [f32; 2], w: usize, h: usize, kind: Kind, src: Source) {
        let zoom = self.state.get().pixel.zoom;
        let rect = zoom_rect(origin[0], origin[1], zoom, w, h);
        if rect.is_empty() {
            return;
        }
        let t = Transfer::new(&self.state.get().pixel);
        let swm = self.state.get().stencil.front.write_mask as u8;
        let dwrite = self.state.get().depth.mask;
        let map = |x: i32, y: i32| (zoom_src(origin[0], zoom[0], w, x), zoom_src(origin[1], zoom[1], h, y));
        self.draw_rect(rect, |clip, dmax| {
            Ok(match (kind, src) {
                (Kind::Color, Source::Client(rd, format)) => PixelData::Color(try_fill(clip, |x, y| {
                    let (n, m) = map(x, y);
                    let g =
                        if format == GL_COLOR_INDEX { t.index_to_rgba(rd.index(n, m)) } else { t.color(rd.rgba(n, m)) };
                    g.map(|c| c.max(0.0).min(1.0))
                })?),
                (Kind::Depth, Source::Client(rd, _)) => PixelData::Depth(try_fill(clip, |x, y| {
                    let (n, m) = map(x, y);
                    depth_units(t.depth(rd.depth(n, m)), dmax)
                })?),
                (Kind::Stencil, Source::Client(rd, _)) => PixelData::Stencil(
                    try_fill(clip, |x, y| {
                        let (n, m) = map(x, y);
                        t.stencil(rd.index(n, m)) as u8
                    })?,
                    swm,
                ),
                (_, Source::Copied(CopiedRect::Color(v, sw))) => PixelData::Color(try_fill(clip, |x, y| {
                    let (n, m) = map(x, y);
                    v[m * sw + n]
                })?),
                (_, Source::Copied(CopiedRect::Depth(v, sw))) => PixelData::Depth(try_fill(clip, |x, y| {
                    let (n, m) = map(x, y);
                    depth_units(v[m * sw + n], dmax)
                })?),
                (_, Source::Copied(CopiedRect::Stencil(v, sw))) => PixelData::Stencil(
                    try_fill(clip, |x, y| {
                        let (n, m) = map(x, y);
                        v[m * sw + n]
                    })?,
                    swm,
                ),
                (Kind::DepthStencil, Source::Client(rd, _)) => PixelData::DepthStencil {
                    depth: try_fill(clip, |x, y| {
                        let (n, m) = map(x, y);
                        depth_units(t.depth(rd.depth(n, m)), dmax)
                    })?,
                    stencil: try_fill(clip, |x, y| {
                        let (n, m) = map(x, y);
                        // The group's low 8 bits (UNSIGNED_INT_24_8).
                        t.stencil(rd.index(n, m) & 0xFF) as u8
                    })?,
                    write_mask: swm,
                    depth_write: dwrite,
                },
                (_, Source::Copied(CopiedRect::DepthStencil(d, s, sw))) => PixelData::DepthStencil {
                    depth: try_fill(clip, |x, y| {
                        let (n, m) = map(x, y);
                        depth_units(d[m * sw + n], dmax)
                    })?,
                    stencil: try_fill(clip, |x, y| {
                        let (n, m) = map(x, y);
                        s[m * sw + n]
                    })?,
                    write_mask: swm,
                    depth_write: dwrite,
                },
            })
        });
    }

    /// glDrawPixels (3.6.4); `pixels` is the unpacked client rectangle (None for NULL).
    pub fn draw_pixels_ref(
        &mut self,
        w: i32,
        h: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<Result<&RectReader<'_>, GLenum>>,
    ) {
        if w < 0 || h < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if let Err(e) = crate::texture::upload::rect::check(format, ty) {
            return self.set_error(e);
        }
        let kind = match format {
            GL_DEPTH_COMPONENT => Kind::Depth,
            GL_STENCIL_INDEX => Kind::Stencil,
            GL_DEPTH_STENCIL => Kind::DepthStencil,
            _ => Kind::Color,
        };
        if !self.check_buffers(kind) || !self.state.get().current.raster.valid {
            return;
        }
        if self.render.mode != GL_RENDER {
            return self.raster_feedback(GL_DRAW_PIXEL_TOKEN);
        }
        let rd = match pixels {
            None => return,
            Some(Err(e)) => return self.set_error(e),
            Some(Ok(rd)) => rd,
        };
        let [xr, yr, ..] = self.state.get().current.raster.pos;
        let origin = [pixel_origin(xr), pixel_origin(yr)];
        let stages = if kind == Kind::Color { self.imaging_stages(Dims::Two) } else { Stages::default() };
        if stages.any() {
            // The imaging stages take the whole image (convolution reads neighbours, and may
            // shrink it): transfer it first, then draw the result like a copied rectangle.
            let t = Transfer::new(&self.state.get().pixel);
            let (w, h) = (w as usize, h as usize);
            let mut px = Vec::new();
            if px.try_reserve_exact(w * h).is_err() {
                return self.set_error(GL_OUT_OF_MEMORY);
            }
            for m in 0..h {
                for n in 0..w {
                    px.push(if format == GL_COLOR_INDEX {
                        t.index_to_rgba(rd.index(n, m))
                    } else {
                        t.color(rd.rgba(n, m))
                    });
                }
            }
            let mut img = Image { width: w, height: h, px };
            if !self.imaging_apply(&stages, &mut img) {
                return;
            }
            let v = img.px.iter().map(|g| g.map(|c| c.max(0.0).min(1.0))).collect();
            let copied = CopiedRect::Color(v, img.width);
            return self.draw_source(origin, img.width, img.height, kind, Source::Copied(&copied));
        }
        self.draw_source(origin, w as usize, h as usize, kind, Source::Client(rd, format));
    }

    /// glCopyPixels (4.3.3): the source rectangle is read completely (through pixel
    /// transfer) before anything is drawn, so overlapping rectangles copy the original
    /// pixels. Source pixels outside the framebuffer are not copied: the source is clipped
    /// and the destination moves with it, as Mesa does.
    pub fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: GLenum) {
        let kind = match ty {
            GL_COLOR => Kind::Color,
            GL_DEPTH => Kind::Depth,
            GL_STENCIL => Kind::Stencil,
            GL_DEPTH_STENCIL => Kind::DepthStencil,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        if w < 0 || h < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !self.check_buffers(kind) || !self.state.get().current.raster.valid {
            return;
        }
        if self.render.mode != GL_RENDER {
            return self.raster_feedback(GL_COPY_PIXEL_TOKEN);
        }
        let buf = self.read_color_buffer();
        if !self.fbo_complete_or_error(true)
            || !self.single_sample_read_or_error()
            || kind == Kind::Color && !self.read_color_or_error()
        {
            return;
        }
        let stages = if kind == Kind::Color { self.imaging_stages(Dims::Two) } else { Stages::default() };
        // With imaging stages the colors are clamped after them, not after the transfer.
        let clamp = |c: f32| if stages.any() { c } else { c.max(0.0).min(1.0) };
        // EXT_framebuffer_sRGB: an sRGB read buffer is decoded with the enable on.
        let read_color: fn(&Framebuffer, usize) -> [f32; 4] =
            if kind == Kind::Color && self.state.get().caps.get(GL_FRAMEBUFFER_SRGB) && self.read_srgb() {
                fb_color_decoded
            } else {
                fb_color
            };
        let reader = super::fbo::read_renderer_of(&mut self.fbo, &mut self.renderer);
        let Some(guard) = reader.map(|r| r.resolved_of(buf)) else { return };
        let fb: &Framebuffer = &guard;
        // The read framebuffer needs the buffer too (it may be another one than the draw
        // framebuffer).
        let missing = match kind {
            Kind::Depth => fb.depth.is_none(),
            Kind::Stencil => fb.stencil.is_none(),
            Kind::DepthStencil => fb.depth.is_none() || fb.stencil.is_none(),
            Kind::Color => false,
        };
        if missing {
            drop(guard);
            return self.set_error(GL_INVALID_OPERATION);
        }
        let src = Rect { x0: x, y0: y, x1: x.saturating_add(w), y1: y.saturating_add(h) }.intersect(Rect {
            x0: 0,
            y0: 0,
            x1: fb.width,
            y1: fb.height,
        });
        if src.is_empty() {
            return;
        }
        let (sw, sh) = ((src.x1 - src.x0) as usize, (src.y1 - src.y0) as usize);
        let t = Transfer::new(&self.state.get().pixel);
        let fbw = fb.width as usize;
        let idx = |i: usize, j: usize| (src.y0 as usize + j) * fbw + src.x0 as usize + i;
        let read = (|| -> Result<CopiedRect, GLenum> {
            let mut n = 0usize;
            let mut grid = |f: &mut dyn FnMut(usize)| {
                for j in 0..sh {
                    for i in 0..sw {
                        f(idx(i, j));
                        n += 1;
                    }
                }
            };
            Ok(match kind {
                Kind::Color => {
                    let mut v = Vec::new();
                    v.try_reserve_exact(sw * sh).map_err(|_| GL_OUT_OF_MEMORY)?;
                    grid(&mut |k| v.push(t.color(read_color(fb, k)).map(clamp)));
                    CopiedRect::Color(v, sw)
                }
                Kind::Depth => {
                    let d = fb.depth.as_ref().expect("checked");
                    let max = d.max_value() as f64;
                    let mut v = Vec::new();
                    v.try_reserve_exact(sw * sh).map_err(|_| GL_OUT_OF_MEMORY)?;
                    grid(&mut |k| {
                        let raw = match d {
                            DepthData::D16(b) => b[k] as u32,
                            DepthData::D24(b) | DepthData::D32(b) => b[k],
                        };
                        v.push(t.depth((raw as f64 / max) as f32).max(0.0).min(1.0));
                    });
                    CopiedRect::Depth(v, sw)
                }
                Kind::Stencil => {
                    let s = fb.stencil.as_ref().expect("checked");
                    let mut v = Vec::new();
                    v.try_reserve_exact(sw * sh).map_err(|_| GL_OUT_OF_MEMORY)?;
                    grid(&mut |k| v.push(t.stencil(s[k] as i64) as u8));
                    CopiedRect::Stencil(v, sw)
                }
                Kind::DepthStencil => {
                    let (d, s) = (fb.depth.as_ref().expect("checked"), fb.stencil.as_ref().expect("checked"));
                    let max = d.max_value() as f64;
                    let (mut dv, mut sv) = (Vec::new(), Vec::new());
                    dv.try_reserve_exact(sw * sh).map_err(|_| GL_OUT_OF_MEMORY)?;
                    sv.try_reserve_exact(sw * sh).map_err(|_| GL_OUT_OF_MEMORY)?;
                    grid(&mut |k| {
                        dv.push(t.depth((d.get(k) as f64 / max) as f32).max(0.0).min(1.0));
                        sv.push(t.stencil(s[k] as i64) as u8);
                    });
                    CopiedRect::DepthStencil(dv, sv, sw)
                }
            })
        })();
        drop(guard);
        let mut copied = match read {
            Ok(c) => c,
            Err(e) => return self.set_error(e),
        };
        let (mut sw, mut sh) = (sw, sh);
        if stages.any() {
            let CopiedRect::Color(px, _) = &mut copied else { unreachable!("stages only for colors") };
            let mut img = Image { width: sw, height: sh, px: std::mem::take(px) };
            if !self.imaging_apply(&stages, &mut img) {
                return;
            }
            (sw, sh) = (img.width, img.height);
            let v = img.px.iter().map(|g| g.map(|c| c.max(0.0).min(1.0))).collect();
            copied = CopiedRect::Color(v, sw);
        }
        let zoom = self.state.get().pixel.zoom;
        let [xr, yr, ..] = self.state.get().current.raster.pos;
        let (xr, yr) = (pixel_origin(xr), pixel_origin(yr));
        let origin = [xr + zoom[0] * (src.x0 - x) as f32, yr + zoom[1] * (src.y0 - y) as f32];
        self.draw_source(origin, sw, sh, kind, Source::Copied(&copied));
    }
}

impl Context {
    /// Pixel transfer for texture uploads (3.8.1 takes groups through 3.6.3 like
    /// glDrawPixels): when the transfer state changes a client image of `img` (any color
    /// format with scale, bias or color maps in effect; COLOR_INDEX, always mapped to RGBA;
    /// DEPTH_COMPONENT with a depth scale or bias), returns the transferred image as tightly
    /// packed GL_FLOAT RGBA (or depth) with its description and unpack state, to be uploaded
    /// instead. None when the image passes unchanged.
    pub fn transfer_tex_image(
        &mut self,
        bytes: &[u8],
        img: &crate::texture::upload::ClientImage,
        unpack: &crate::pixel::PixelStore,
    ) -> Option<Result<TransferredImage, GLenum>> {
        let dims = match img.dims {
            1 => Dims::One,
            2 => Dims::Two,
            _ => Dims::Three,
        };
        let stages = if img.format == GL_DEPTH_COMPONENT { Stages::default() } else { self.imaging_stages(dims) };
        let p = &self.state.get().pixel;
        let t = Transfer::new(p);
        let needed = match img.format {
            GL_COLOR_INDEX => true,
            GL_DEPTH_COMPONENT => p.depth_scale != 1.0 || p.depth_bias != 0.0,
            _ => !t.color_identity() || stages.any(),
        };
        if !needed {
            return None;
        }
        let new_img = crate::texture::upload::ClientImage {
            format: if img.format == GL_DEPTH_COMPONENT { GL_DEPTH_COMPONENT } else { GL_RGBA },
            ty: GL_FLOAT,
            ..*img
        };
        let new_unpack = crate::pixel::PixelStore { alignment: 1, ..Default::default() };
        if img.width <= 0 || img.height <= 0 || img.depth <= 0 {
            // Nothing to read; an index image (GL_BITMAP maybe) still uploads as RGBA.
            return Some(Ok((Vec::new(), new_img, new_unpack)));
        }
        let (w, h, d) = (img.width as usize, img.height as usize, img.depth as usize);
        // A 3D image is read as one 2D image of its slices' rows (same addresses).
        let (rows, rows_per_image, st) = crate::texture::upload::as_rows(img, unpack)?;
        let reader = match RectReader::new(bytes, img.width, rows, img.format, img.ty, &st) {
            Ok(r) => r,
            Err(e) => return Some(Err(e)),
        };
        let depth = img.format == GL_DEPTH_COMPONENT;
        let comps = if depth { 1 } else { 4 };
        let mut out: Vec<u8> = Vec::new();
        if out.try_reserve_exact(w * h * d * comps * 4).is_err() {
            return Some(Err(GL_OUT_OF_MEMORY));
        }
        for z in 0..d {
            for y in 0..h {
                let row = z * rows_per_image + y;
                for x in 0..w {
                    if depth {
                        out.extend_from_slice(&t.depth(reader.depth(x, row)).to_ne_bytes());
                    } else {
                        let g = if img.format == GL_COLOR_INDEX {
                            t.index_to_rgba(reader.index(x, row))
                        } else {
                            t.color(reader.rgba(x, row))
                        };
                        for c in g {
                            out.extend_from_slice(&c.to_ne_bytes());
                        }
                    }
                }
            }
        }
        if !stages.any() {
            return Some(Ok((out, new_img, new_unpack)));
        }
        // The imaging stages on the transferred image (a 3D image as one image of its
        // slices' rows: no convolution applies to it). A sink leaves the texture image as
        // it was transferred (3.6.3 discards the groups; the spec gives the texture no
        // contents then: softgl keeps them).
        let px: Vec<[f32; 4]> = out
            .chunks_exact(16)
            .map(|b| std::array::from_fn(|c| f32::from_ne_bytes(b[c * 4..c * 4 + 4].try_into().expect("4 bytes"))))
            .collect();
        let mut image = Image { width: w, height: h * d, px };
        let keep = image.clone();
        if !self.imaging_apply(&stages, &mut image) {
            image = keep;
        }
        let (nw, nh) = if dims == Dims::Three { (w, h) } else { (image.width, image.height) };
        let new_img = crate::texture::upload::ClientImage { width: nw as i32, height: nh as i32, ..new_img };
        let mut out = Vec::with_capacity(image.px.len() * 16);
        for g in &image.px {
            for c in g {
                out.extend_from_slice(&c.to_ne_bytes());
            }
        }
        Some(Ok((out, new_img, new_unpack)))
    }

    /// Pixel transfer of colors read from the framebuffer (glCopyTexImage): scale, bias,
    /// maps, then the imaging stages for an image of `dims` (which may make it smaller:
    /// the result's size is returned). A sink keeps the image as it was transferred (see
    /// `transfer_tex_image`).
    pub fn transfer_colors(&mut self, px: &mut Vec<[f32; 4]>, w: usize, h: usize, dims: Dims) -> (usize, usize) {
        let t = Transfer::new(&self.state.get().pixel);
        let stages = self.imaging_stages(dims);
        if t.color_identity() && !stages.any() {
            return (w, h);
        }
        let clamp = |c: f32| c.max(0.0).min(1.0);
        for p in px.iter_mut() {
            *p = t.color(*p);
            if !stages.any() {
                *p = p.map(clamp);
            }
        }
        if !stages.any() {
            return (w, h);
        }
        let mut img = Image { width: w, height: h, px: std::mem::take(px) };
        let keep = img.clone();
        if !self.imaging_apply(&stages, &mut img) {
            img = keep;
        }
        *px = img.px.iter().map(|g| g.map(clamp)).collect();
        (img.width, img.height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoom_coverage_rule() {
        // Zoom 1 at an integer position: one pixel per group.
        assert_eq!(zoom_span(10.0, 1.0, 4), (10, 14));
        assert_eq!((10..14).map(|p| zoom_src(10.0, 1.0, 4, p)).collect::<Vec<_>>(), vec![0, 1, 2, 3]);
        // Zoom -1: groups go leftwards from x = 10: group 0 covers pixel 9 (centre 9.5 in [9, 10)).
        assert_eq!(zoom_span(10.0, -1.0, 4), (6, 10));
        assert_eq!((6..10).map(|p| zoom_src(10.0, -1.0, 4, p)).collect::<Vec<_>>(), vec![3, 2, 1, 0]);
        // Zoom 1.5 from 10: boundaries 10, 11.5, 13, 14.5; centre 11.5 is group 1's lower end.
        assert_eq!(zoom_span(10.0, 1.5, 3), (10, 14));
        assert_eq!((10..14).map(|p| zoom_src(10.0, 1.5, 3, p)).collect::<Vec<_>>(), vec![0, 1, 1, 2]);
        // Zoom 0.5: every other group.
        assert_eq!(zoom_span(0.0, 0.5, 4), (0, 2));
        assert_eq!((0..2).map(|p| zoom_src(0.0, 0.5, 4, p)).collect::<Vec<_>>(), vec![1, 3]);
        assert_eq!(zoom_span(0.0, 0.0, 4), (0, 0));
    }
}
