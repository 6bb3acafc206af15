//! The imaging subset's commands (ARB_imaging, 3.6.3): color tables, convolution filters,
//! histogram and minmax, their parameters and queries, and the imaging stages of the pixel
//! commands (`imaging_stages`, `imaging_apply`). The operations themselves are
//! `pixel::imaging`'s. Errors as the spec, in Mesa's order where it had one (Mesa 7's
//! colortab.c, convolve.c, histogram.c; Mesa 22 no longer offers the extension).

use super::get::Value;
use super::Context;
use crate::gl::*;
use crate::pixel::imaging::{
    conv_index, internal_format, table_index, Dims, Filter, Histogram, Image, Minmax, ProxyHistogram, ProxyTable,
    Stages, Table, MAX_COLOR_TABLE_WIDTH, MAX_CONVOLUTION_HEIGHT, MAX_CONVOLUTION_WIDTH, MAX_HISTOGRAM_WIDTH,
};

/// The format/type errors of an imaging command's image (like glDrawPixels', 3.6.4), and
/// GL_INVALID_ENUM for the formats that are not colors (index, depth, stencil).
pub fn check_color_format(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    if matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL) || ty == GL_BITMAP {
        return Err(GL_INVALID_ENUM);
    }
    crate::texture::upload::rect::check(format, ty)
}

/// The client image of a command, unpacked to RGBA groups: None for a NULL pointer (the
/// command's state changes, its contents are undefined: zeros), else the groups or the
/// unpack error.
pub type Groups<'a> = Option<Result<&'a [[f32; 4]], GLenum>>;

impl Context {
    /// The imaging stages in effect for a pixel command's image of `dims`.
    pub fn imaging_stages(&self, dims: Dims) -> Stages {
        let caps = &self.state.get().caps;
        let p = &self.state.get().pixel.imaging;
        // The common case, in one mask test and a 16-float compare: nothing to do.
        if caps.0 & super::caps::IMAGING_CAPS == 0
            && *self.color_matrix.top() == glam::Mat4::IDENTITY
            && p.post_cm_scale == [1.0; 4]
            && p.post_cm_bias == [0.0; 4]
        {
            return Stages::default();
        }
        let mut s = self.imaging.stages(|c| caps.get(c), dims, &self.color_matrix.top().to_cols_array(), p);
        // A filter never specified (or of no taps) convolves nothing.
        if s.conv.is_some_and(|k| self.imaging.filters[k].width == 0 || self.imaging.filters[k].height == 0) {
            s.conv = None;
        }
        s
    }

    /// Run the stages `s` on `img`; false when a sink took the groups.
    pub fn imaging_apply(&mut self, s: &Stages, img: &mut Image) -> bool {
        let p = self.state.get().pixel.imaging.clone();
        self.imaging.apply(s, &p, img)
    }

    /// The read buffer's colors in the rectangle (rows bottom-up), without pixel transfer
    /// (the Copy commands of tables and filters stop "after the final conversion to RGBA");
    /// outside the framebuffer 0 (undefined in GL).
    pub fn read_colors(&mut self, x: i32, y: i32, w: i32, h: i32) -> Vec<[f32; 4]> {
        let (w, h) = (w.max(0) as usize, h.max(0) as usize);
        let mut out = vec![[0.0; 4]; w * h];
        let buf = self.read_color_buffer();
        let Some(fb) = self.read_renderer().map(|r| r.resolved_of(buf)) else { return out };
        for j in 0..h {
            for i in 0..w {
                let (sx, sy) = (x as i64 + i as i64, y as i64 + j as i64);
                if sx < 0 || sy < 0 || sx >= fb.width as i64 || sy >= fb.height as i64 {
                    continue;
                }
                let idx = sy as usize * fb.width as usize + sx as usize;
                out[j * w + i] = match &fb.color {
                    crate::framebuffer::ColorData::U8(px) => crate::framebuffer::unpack(fb.kind, px[idx]),
                    crate::framebuffer::ColorData::F32(px) => px[idx].map(|v| v.max(0.0).min(1.0)),
                };
            }
        }
        out
    }

    /// glColorTable (3.6.3 "Color Table Specification"); `groups` unpacked by the caller.
    pub fn color_table(
        &mut self,
        target: GLenum,
        internal: GLenum,
        width: i32,
        format: GLenum,
        ty: GLenum,
        groups: Groups,
    ) {
        let Some((i, proxy)) = table_index(target) else { return self.set_error(GL_INVALID_ENUM) };
        if let Err(e) = check_color_format(format, ty) {
            return self.set_error(e);
        }
        self.color_table_groups(i, proxy, internal, width, groups)
    }

    /// glCopyColorTable: `width` pixels of row `y` from `x`.
    pub fn copy_color_table(&mut self, target: GLenum, internal: GLenum, x: i32, y: i32, width: i32) {
        let Some((i, false)) = table_index(target) else { return self.set_error(GL_INVALID_ENUM) };
        if !self.fbo_complete_or_error(true) || !self.read_color_or_error() {
            return;
        }
        let px = if width > 0 && width as usize <= MAX_COLOR_TABLE_WIDTH {
            self.read_colors(x, y, width, 1)
        } else {
            Vec::new()
        };
        self.color_table_groups(i, false, internal, width, Some(Ok(&px)))
    }

    fn color_table_groups(&mut self, i: usize, proxy: bool, internal: GLenum, width: i32, groups: Groups) {
        let Some((_, sizes)) = internal_format(internal) else { return self.set_error(GL_INVALID_ENUM) };
        let bad_width = width < 0 || (width != 0 && !(width as u32).is_power_of_two());
        let too_large = width as i64 > MAX_COLOR_TABLE_WIDTH as i64;
        if proxy {
            // A proxy that cannot be made reads back as all zero, with no error (3.6.3).
            self.imaging.proxies[i] = if bad_width || too_large {
                ProxyTable::default()
            } else {
                ProxyTable { internal, sizes, width: width as usize }
            };
            return;
        }
        if bad_width {
            return self.set_error(GL_INVALID_VALUE);
        }
        if too_large {
            return self.set_error(GL_TABLE_TOO_LARGE);
        }
        let n = width as usize;
        let zeros;
        let src: &[[f32; 4]] = match groups {
            Some(Err(e)) => return self.set_error(e),
            Some(Ok(g)) if g.len() >= n => &g[..n],
            _ => {
                zeros = vec![[0.0; 4]; n];
                &zeros
            }
        };
        let p = &self.state.get().pixel.imaging;
        self.imaging.tables[i] = Table::new(internal, src, p.table_scale[i], p.table_bias[i]).expect("checked");
    }

    /// glColorSubTable.
    pub fn color_sub_table(
        &mut self,
        target: GLenum,
        start: i32,
        count: i32,
        format: GLenum,
        ty: GLenum,
        groups: Groups,
    ) {
        let Some((i, false)) = table_index(target) else { return self.set_error(GL_INVALID_ENUM) };
        if let Err(e) = check_color_format(format, ty) {
            return self.set_error(e);
        }
        self.color_sub_table_groups(i, start, count, groups)
    }

    /// glCopyColorSubTable.
    pub fn copy_color_sub_table(&mut self, target: GLenum, start: i32, x: i32, y: i32, width: i32) {
        let Some((i, false)) = table_index(target) else { return self.set_error(GL_INVALID_ENUM) };
        if !self.fbo_complete_or_error(true) || !self.read_color_or_error() {
            return;
        }
        let w = self.imaging.tables[i].width() as i64;
        let px =
            if width > 0 && start as i64 + width as i64 <= w { self.read_colors(x, y, width, 1) } else { Vec::new() };
        self.color_sub_table_groups(i, start, width, Some(Ok(&px)))
    }

    fn color_sub_table_groups(&mut self, i: usize, start: i32, count: i32, groups: Groups) {
        let w = self.imaging.tables[i].width() as i64;
        if start < 0 || count < 0 || start as i64 + count as i64 > w {
            return self.set_error(GL_INVALID_VALUE);
        }
        let g = match groups {
            Some(Err(e)) => return self.set_error(e),
            Some(Ok(g)) => g,
            None => return,
        };
        let n = (count as usize).min(g.len());
        let p = &self.state.get().pixel.imaging;
        let (s, b) = (p.table_scale[i], p.table_bias[i]);
        self.imaging.tables[i].replace(start as usize, &g[..n], s, b);
    }

    /// glColorTableParameter{if}v: COLOR_TABLE_SCALE or COLOR_TABLE_BIAS of a table.
    pub fn color_table_parameter(&mut self, target: GLenum, pname: GLenum, v: [f32; 4]) {
        let Some((i, false)) = table_index(target) else { return self.set_error(GL_INVALID_ENUM) };
        let p = &mut self.pixel_mut().imaging;
        match pname {
            GL_COLOR_TABLE_SCALE => p.table_scale[i] = v,
            GL_COLOR_TABLE_BIAS => p.table_bias[i] = v,
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glGetColorTableParameter{if}v.
    pub fn get_color_table_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<Value> {
        let Some((i, proxy)) = table_index(target) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        let (internal, sizes, width) = if proxy {
            let p = &self.imaging.proxies[i];
            (p.internal, p.sizes, p.width)
        } else {
            let t = &self.imaging.tables[i];
            (t.internal, t.sizes, t.width())
        };
        let p = &self.state.get().pixel.imaging;
        let int = |v: i64| Some(Value::Int(vec![v]));
        match pname {
            GL_COLOR_TABLE_SCALE if !proxy => Some(Value::Float(p.table_scale[i].map(f64::from).to_vec())),
            GL_COLOR_TABLE_BIAS if !proxy => Some(Value::Float(p.table_bias[i].map(f64::from).to_vec())),
            GL_COLOR_TABLE_FORMAT => int(internal as i64),
            GL_COLOR_TABLE_WIDTH => int(width as i64),
            n if (GL_COLOR_TABLE_RED_SIZE..=GL_COLOR_TABLE_INTENSITY_SIZE).contains(&n) => {
                int(sizes[(n - GL_COLOR_TABLE_RED_SIZE) as usize] as i64)
            }
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glGetColorTable's groups (RGBA per table 6.1's slots), after its checks.
    pub fn get_color_table(&mut self, target: GLenum, format: GLenum, ty: GLenum) -> Option<Vec<[f32; 4]>> {
        let Some((i, false)) = table_index(target) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        if let Err(e) = check_get_format(format, ty) {
            self.set_error(e);
            return None;
        }
        let t = &self.imaging.tables[i];
        Some(t.data.iter().map(|v| crate::pixel::imaging::base_to_rgba(t.base, *v)).collect())
    }

    /// glConvolutionFilter1D/2D (`height` 1 for 1D) and glSeparableFilter2D (`groups` the row
    /// then the column).
    #[allow(clippy::too_many_arguments)]
    pub fn convolution_filter(
        &mut self,
        target: GLenum,
        internal: GLenum,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        groups: Groups,
    ) {
        let Some(k) = conv_index(target) else { return self.set_error(GL_INVALID_ENUM) };
        if internal_format(internal).is_none() {
            return self.set_error(GL_INVALID_ENUM);
        }
        let hmax = if k == 0 { 1 } else { MAX_CONVOLUTION_HEIGHT as i32 };
        if !(0..=MAX_CONVOLUTION_WIDTH as i32).contains(&width) || !(0..=hmax).contains(&height) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if let Err(e) = check_color_format(format, ty) {
            return self.set_error(e);
        }
        self.filter_groups(k, internal, width as usize, height as usize, groups)
    }

    /// glCopyConvolutionFilter1D/2D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_convolution_filter(
        &mut self,
        two: bool,
        target: GLenum,
        internal: GLenum,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        let Some(k) = conv_index(target).filter(|&k| k == two as usize) else { return self.set_error(GL_INVALID_ENUM) };
        if internal_format(internal).is_none() {
            return self.set_error(GL_INVALID_ENUM);
        }
        let hmax = if k == 0 { 1 } else { MAX_CONVOLUTION_HEIGHT as i32 };
        if !(0..=MAX_CONVOLUTION_WIDTH as i32).contains(&width) || !(0..=hmax).contains(&height) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !self.fbo_complete_or_error(true) || !self.read_color_or_error() {
            return;
        }
        let px = self.read_colors(x, y, width, height);
        self.filter_groups(k, internal, width as usize, height as usize, Some(Ok(&px)))
    }

    fn filter_groups(&mut self, k: usize, internal: GLenum, w: usize, h: usize, groups: Groups) {
        let n = if k == 2 { w + h } else { w * h };
        let zeros;
        let src: &[[f32; 4]] = match groups {
            Some(Err(e)) => return self.set_error(e),
            Some(Ok(g)) if g.len() >= n => &g[..n],
            _ => {
                zeros = vec![[0.0; 4]; n];
                &zeros
            }
        };
        let p = &self.state.get().pixel.imaging;
        self.imaging.filters[k] =
            Filter::new(internal, w, h, src, p.filter_scale[k], p.filter_bias[k]).expect("checked");
    }

    /// glConvolutionParameter{if}\[v\]; `vector` for the v forms (which take every pname), `int`
    /// for the integer forms (a border color then maps as a signed normalized integer).
    pub fn convolution_parameter(&mut self, target: GLenum, pname: GLenum, v: [f64; 4], vector: bool, int: bool) {
        let Some(k) = conv_index(target) else { return self.set_error(GL_INVALID_ENUM) };
        let p = &mut self.pixel_mut().imaging;
        let f = v.map(|x| x as f32);
        match pname {
            GL_CONVOLUTION_BORDER_MODE => match v[0] as GLenum {
                m @ (GL_REDUCE | GL_CONSTANT_BORDER | GL_REPLICATE_BORDER) if v[0] == m as f64 => p.border_mode[k] = m,
                _ => self.set_error(GL_INVALID_ENUM),
            },
            GL_CONVOLUTION_BORDER_COLOR if vector => {
                p.border_color[k] = if int { v.map(|x| ((2.0 * x + 1.0) / 4294967295.0).max(-1.0) as f32) } else { f };
            }
            GL_CONVOLUTION_FILTER_SCALE if vector => p.filter_scale[k] = f,
            GL_CONVOLUTION_FILTER_BIAS if vector => p.filter_bias[k] = f,
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glGetConvolutionParameter{if}v (`int` for the integer form).
    pub fn get_convolution_parameter(&mut self, target: GLenum, pname: GLenum, int: bool) -> Option<Value> {
        let Some(k) = conv_index(target) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        let p = &self.state.get().pixel.imaging;
        let f = &self.imaging.filters[k];
        let fv = |v: [f32; 4]| Some(Value::Float(v.map(f64::from).to_vec()));
        let one = |v: i64| Some(Value::Int(vec![v]));
        match pname {
            GL_CONVOLUTION_BORDER_COLOR if int => Some(Value::Norm(p.border_color[k].map(f64::from).to_vec())),
            GL_CONVOLUTION_BORDER_COLOR => fv(p.border_color[k]),
            GL_CONVOLUTION_BORDER_MODE => one(p.border_mode[k] as i64),
            GL_CONVOLUTION_FILTER_SCALE => fv(p.filter_scale[k]),
            GL_CONVOLUTION_FILTER_BIAS => fv(p.filter_bias[k]),
            GL_CONVOLUTION_FORMAT => one(f.internal as i64),
            GL_CONVOLUTION_WIDTH => one(f.width as i64),
            GL_CONVOLUTION_HEIGHT => one(f.height as i64),
            GL_MAX_CONVOLUTION_WIDTH => one(MAX_CONVOLUTION_WIDTH as i64),
            GL_MAX_CONVOLUTION_HEIGHT => one(if k == 0 { 1 } else { MAX_CONVOLUTION_HEIGHT as i64 }),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glGetConvolutionFilter (1D and 2D; GL_SEPARABLE_2D is glGetSeparableFilter's) or, with
    /// `separable`, glGetSeparableFilter: the filter's size and RGBA groups after the checks.
    pub fn get_convolution_filter(
        &mut self,
        target: GLenum,
        format: GLenum,
        ty: GLenum,
        separable: bool,
    ) -> Option<(usize, usize, Vec<[f32; 4]>)> {
        match conv_index(target) {
            Some(2) if separable => {}
            Some(0 | 1) if !separable => {}
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        }
        let k = conv_index(target).expect("checked");
        if let Err(e) = check_get_format(format, ty) {
            self.set_error(e);
            return None;
        }
        let f = &self.imaging.filters[k];
        let px = f.data.iter().map(|v| crate::pixel::imaging::base_to_rgba(f.base, *v)).collect();
        Some((f.width, f.height, px))
    }

    /// glHistogram.
    pub fn histogram(&mut self, target: GLenum, width: i32, internal: GLenum, sink: bool) {
        let proxy = match target {
            GL_HISTOGRAM => false,
            GL_PROXY_HISTOGRAM => true,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        let err = if width < 0 {
            Some(GL_INVALID_VALUE)
        } else if width as usize > MAX_HISTOGRAM_WIDTH {
            Some(GL_TABLE_TOO_LARGE)
        } else if width != 0 && !(width as u32).is_power_of_two() {
            Some(GL_INVALID_VALUE)
        } else if !histogram_format(internal) {
            Some(GL_INVALID_ENUM)
        } else {
            None
        };
        if proxy {
            self.imaging.proxy_histogram = match err {
                Some(_) => ProxyHistogram::default(),
                None => {
                    let h = Histogram::new(internal, 0, sink).expect("checked");
                    ProxyHistogram { internal, sizes: h.sizes, width: width as usize, sink }
                }
            };
            return;
        }
        if let Some(e) = err {
            return self.set_error(e);
        }
        self.imaging.histogram = Histogram::new(internal, width as usize, sink).expect("checked");
    }

    pub fn reset_histogram(&mut self, target: GLenum) {
        if target != GL_HISTOGRAM {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.imaging.histogram.reset();
    }

    /// glGetHistogram's counts (in table 6.1's slots) after its checks; resets with `reset`.
    pub fn get_histogram(&mut self, target: GLenum, reset: bool, format: GLenum, ty: GLenum) -> Option<Vec<[u64; 4]>> {
        if target != GL_HISTOGRAM {
            self.set_error(GL_INVALID_ENUM);
            return None;
        }
        if let Err(e) = check_get_format(format, ty) {
            self.set_error(e);
            return None;
        }
        let h = &mut self.imaging.histogram;
        let out = h.counts.iter().map(|c| slots_to_rgba(h.base, *c)).collect();
        if reset {
            h.reset();
        }
        Some(out)
    }

    /// glGetHistogramParameter{if}v.
    pub fn get_histogram_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<Value> {
        let (internal, sizes, width, sink) = match target {
            GL_HISTOGRAM => {
                let h = &self.imaging.histogram;
                (h.internal, h.sizes, h.counts.len(), h.sink)
            }
            GL_PROXY_HISTOGRAM => {
                let h = &self.imaging.proxy_histogram;
                (h.internal, h.sizes, h.width, h.sink)
            }
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        };
        let one = |v: i64| Some(Value::Int(vec![v]));
        match pname {
            GL_HISTOGRAM_WIDTH => one(width as i64),
            GL_HISTOGRAM_FORMAT => one(internal as i64),
            n if (GL_HISTOGRAM_RED_SIZE..=GL_HISTOGRAM_LUMINANCE_SIZE).contains(&n) => {
                one(sizes[(n - GL_HISTOGRAM_RED_SIZE) as usize] as i64)
            }
            GL_HISTOGRAM_SINK => Some(Value::Bool(vec![sink])),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glMinmax.
    pub fn minmax(&mut self, target: GLenum, internal: GLenum, sink: bool) {
        if target != GL_MINMAX {
            return self.set_error(GL_INVALID_ENUM);
        }
        match Minmax::new(internal, sink).filter(|_| histogram_format(internal)) {
            Some(m) => self.imaging.minmax = m,
            None => self.set_error(GL_INVALID_ENUM),
        }
    }

    pub fn reset_minmax(&mut self, target: GLenum) {
        if target != GL_MINMAX {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.imaging.minmax.reset();
    }

    /// glGetMinmax's two groups (minimum, maximum; table 6.1's slots) after its checks.
    pub fn get_minmax(&mut self, target: GLenum, reset: bool, format: GLenum, ty: GLenum) -> Option<[[f32; 4]; 2]> {
        if target != GL_MINMAX {
            self.set_error(GL_INVALID_ENUM);
            return None;
        }
        if let Err(e) = check_get_format(format, ty) {
            self.set_error(e);
            return None;
        }
        let m = &mut self.imaging.minmax;
        let b = |v: [f32; 4]| crate::pixel::imaging::base_to_rgba(m.base, v);
        let out = [b(m.min), b(m.max)];
        if reset {
            m.reset();
        }
        Some(out)
    }

    /// glGetMinmaxParameter{if}v.
    pub fn get_minmax_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<Value> {
        if target != GL_MINMAX {
            self.set_error(GL_INVALID_ENUM);
            return None;
        }
        let m = &self.imaging.minmax;
        match pname {
            GL_MINMAX_FORMAT => Some(Value::Int(vec![m.internal as i64])),
            GL_MINMAX_SINK => Some(Value::Bool(vec![m.sink])),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }
}

/// The format/type checks of the imaging Get commands (as glGetTexImage's: 6.1.4), colors only.
pub fn check_get_format(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    if matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL) || ty == GL_BITMAP {
        return Err(GL_INVALID_ENUM);
    }
    crate::texture::upload::check_format_type(format, ty)
}

/// The internal formats of glHistogram and glMinmax: the color tables' but the intensity
/// ones (3.6.3 "Histogram Table Specification").
fn histogram_format(internal: GLenum) -> bool {
    internal_format(internal).is_some_and(|(b, _)| b != GL_INTENSITY)
}

/// Histogram counters in table 6.1's RGBA slots (L into R; missing components 0).
fn slots_to_rgba(base: GLenum, c: [u64; 4]) -> [u64; 4] {
    match base {
        GL_ALPHA => [0, 0, 0, c[3]],
        GL_LUMINANCE => [c[0], 0, 0, 0],
        GL_LUMINANCE_ALPHA => [c[0], 0, 0, c[3]],
        GL_RGB => [c[0], c[1], c[2], 0],
        _ => c,
    }
}
