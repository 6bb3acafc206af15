//! The imaging subset (GL_ARB_imaging; GL 1.5 3.6.3, "Pixel Transfer Operations" after
//! the arithmetic on components and the color maps): color table lookup, convolution with its
//! post-convolution scale and bias, the post-convolution color table, the color matrix with
//! its post-color-matrix scale and bias, the post-color-matrix color table, histogram and
//! minmax, in that order, on a whole image of RGBA groups. The state that glPushAttrib saves
//! (`ImagingParams`, part of `PixelState`, GL_PIXEL_MODE_BIT) is kept apart from the tables,
//! filters and counters (`Imaging`), which no attribute group holds (state tables 6.17-6.21).
//!
//! Nothing here runs unless an imaging stage is in effect ([`Stages::any`], decided once per
//! command): the per-group transfer of `transfer.rs` stays the path of every other command.

use crate::gl::*;

/// GL_MAX_COLOR_TABLE_WIDTH is not a GL query; tables wider than this are GL_TABLE_TOO_LARGE
/// (a proxy reads back as width 0). 256 as Mesa's MAX_COLOR_TABLE_SIZE was.
pub const MAX_COLOR_TABLE_WIDTH: usize = 256;
/// GL_MAX_CONVOLUTION_WIDTH / _HEIGHT: 9, as Mesa's MAX_CONVOLUTION_WIDTH/HEIGHT were.
pub const MAX_CONVOLUTION_WIDTH: usize = 9;
pub const MAX_CONVOLUTION_HEIGHT: usize = 9;
/// The widest histogram (a power of two); wider is GL_TABLE_TOO_LARGE. Mesa's HISTOGRAM_TABLE_SIZE.
pub const MAX_HISTOGRAM_WIDTH: usize = 256;
/// GL_MAX_COLOR_MATRIX_STACK_DEPTH: the spec's minimum, 2; Mesa had 4 (MAX_COLOR_STACK_DEPTH).
pub const MAX_COLOR_MATRIX_STACK_DEPTH: usize = 4;

/// The three color tables in pipeline order, the index of their state.
pub const TABLE_TARGETS: [GLenum; 3] =
    [GL_COLOR_TABLE, GL_POST_CONVOLUTION_COLOR_TABLE, GL_POST_COLOR_MATRIX_COLOR_TABLE];
pub const PROXY_TABLE_TARGETS: [GLenum; 3] =
    [GL_PROXY_COLOR_TABLE, GL_PROXY_POST_CONVOLUTION_COLOR_TABLE, GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE];
/// The three convolution filters, the index of their state.
pub const CONV_TARGETS: [GLenum; 3] = [GL_CONVOLUTION_1D, GL_CONVOLUTION_2D, GL_SEPARABLE_2D];

/// (index, proxy) of a color-table target.
pub fn table_index(target: GLenum) -> Option<(usize, bool)> {
    if let Some(i) = TABLE_TARGETS.iter().position(|&t| t == target) {
        return Some((i, false));
    }
    PROXY_TABLE_TARGETS.iter().position(|&t| t == target).map(|i| (i, true))
}

pub fn conv_index(target: GLenum) -> Option<usize> {
    CONV_TARGETS.iter().position(|&t| t == target)
}

/// Component sizes reported for a stored image: R, G, B, A, L, I bits.
pub type Sizes = [u8; 6];

/// The base format and component bits of an internal format that color tables, filters,
/// histograms and minmax take (tables 3.15 and 3.16; not 1..4, which only textures take).
/// Unsized formats store 8 bits per component, as Mesa's 8-bit tables did. None: not allowed
/// (GL_INVALID_ENUM).
pub fn internal_format(f: GLenum) -> Option<(GLenum, Sizes)> {
    let a = |b| (GL_ALPHA, [0, 0, 0, b, 0, 0]);
    let l = |b| (GL_LUMINANCE, [0, 0, 0, 0, b, 0]);
    let la = |lb, ab| (GL_LUMINANCE_ALPHA, [0, 0, 0, ab, lb, 0]);
    let i = |b| (GL_INTENSITY, [0, 0, 0, 0, 0, b]);
    let rgb = |r, g, b| (GL_RGB, [r, g, b, 0, 0, 0]);
    let rgba = |r, g, b, al| (GL_RGBA, [r, g, b, al, 0, 0]);
    Some(match f {
        GL_ALPHA | GL_ALPHA8 => a(8),
        GL_ALPHA4 => a(4),
        GL_ALPHA12 => a(12),
        GL_ALPHA16 => a(16),
        GL_LUMINANCE | GL_LUMINANCE8 => l(8),
        GL_LUMINANCE4 => l(4),
        GL_LUMINANCE12 => l(12),
        GL_LUMINANCE16 => l(16),
        GL_LUMINANCE_ALPHA | GL_LUMINANCE8_ALPHA8 => la(8, 8),
        GL_LUMINANCE4_ALPHA4 => la(4, 4),
        GL_LUMINANCE6_ALPHA2 => la(6, 2),
        GL_LUMINANCE12_ALPHA4 => la(12, 4),
        GL_LUMINANCE12_ALPHA12 => la(12, 12),
        GL_LUMINANCE16_ALPHA16 => la(16, 16),
        GL_INTENSITY | GL_INTENSITY8 => i(8),
        GL_INTENSITY4 => i(4),
        GL_INTENSITY12 => i(12),
        GL_INTENSITY16 => i(16),
        GL_RGB | GL_RGB8 => rgb(8, 8, 8),
        GL_R3_G3_B2 => rgb(3, 3, 2),
        GL_RGB4 => rgb(4, 4, 4),
        GL_RGB5 => rgb(5, 5, 5),
        GL_RGB10 => rgb(10, 10, 10),
        GL_RGB12 => rgb(12, 12, 12),
        GL_RGB16 => rgb(16, 16, 16),
        GL_RGBA | GL_RGBA8 => rgba(8, 8, 8, 8),
        GL_RGBA2 => rgba(2, 2, 2, 2),
        GL_RGBA4 => rgba(4, 4, 4, 4),
        GL_RGB5_A1 => rgba(5, 5, 5, 1),
        GL_RGB10_A2 => rgba(10, 10, 10, 2),
        GL_RGBA12 => rgba(12, 12, 12, 12),
        GL_RGBA16 => rgba(16, 16, 16, 16),
        _ => return None,
    })
}

/// Which of R, G, B, A a base format holds a value for, and from which component of an
/// RGBA group each stored value is taken (table 3.15: L and I from R).
fn base_slots(base: GLenum) -> [Option<usize>; 4] {
    match base {
        GL_ALPHA => [None, None, None, Some(3)],
        GL_LUMINANCE | GL_INTENSITY => [Some(0), None, None, None],
        GL_LUMINANCE_ALPHA => [Some(0), None, None, Some(3)],
        GL_RGB => [Some(0), Some(1), Some(2), None],
        _ => [Some(0), Some(1), Some(2), Some(3)],
    }
}

/// An RGBA group reduced to the base format's components, in the canonical slots (L and I in
/// R's slot, A in A's), the others 0: what is stored and what the Get commands return.
pub fn to_base(base: GLenum, g: [f32; 4]) -> [f32; 4] {
    let s = base_slots(base);
    std::array::from_fn(|c| s[c].map_or(0.0, |k| g[k]))
}

/// The stored group as the RGBA group the Get commands pack (table 6.1 of glGetTexImage:
/// L and I into R, missing colors 0, missing alpha 1).
pub fn base_to_rgba(base: GLenum, v: [f32; 4]) -> [f32; 4] {
    match base {
        GL_ALPHA => [0.0, 0.0, 0.0, v[3]],
        GL_LUMINANCE | GL_INTENSITY => [v[0], 0.0, 0.0, 1.0],
        GL_LUMINANCE_ALPHA => [v[0], 0.0, 0.0, v[3]],
        GL_RGB => [v[0], v[1], v[2], 1.0],
        _ => v,
    }
}

/// Round `v` (in [0, 1]) to `bits` bits, the precision the internal format keeps.
fn quantize(v: f32, bits: u8) -> f32 {
    if bits == 0 || bits >= 24 {
        return v;
    }
    let m = ((1u32 << bits) - 1) as f64;
    ((v as f64 * m).round() / m) as f32
}

/// A color table (3.6.3 "Color Table Specification"): `width` entries of the base format,
/// each already scaled, biased, clamped and held at the internal format's precision.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub internal: GLenum,
    pub base: GLenum,
    pub sizes: Sizes,
    pub data: Vec<[f32; 4]>,
}

impl Default for Table {
    /// The initial table: width 0, internal format RGBA (table 6.18), sizes 0.
    fn default() -> Self {
        Table { internal: GL_RGBA, base: GL_RGBA, sizes: [0; 6], data: Vec::new() }
    }
}

impl Table {
    /// The table of `groups` (RGBA after unpacking) through `scale`, `bias` and [0, 1].
    pub fn new(internal: GLenum, groups: &[[f32; 4]], scale: [f32; 4], bias: [f32; 4]) -> Option<Table> {
        let (base, sizes) = internal_format(internal)?;
        let bits = slot_bits(base, &sizes);
        let data = groups
            .iter()
            .map(|g| {
                let v: [f32; 4] = std::array::from_fn(|c| (g[c] * scale[c] + bias[c]).max(0.0).min(1.0));
                let b = to_base(base, v);
                std::array::from_fn(|c| quantize(b[c], bits[c]))
            })
            .collect();
        Some(Table { internal, base, sizes, data })
    }

    /// Replace entries `start..start + groups.len()` (glColorSubTable), with the table's
    /// scale and bias; the caller checked the range.
    pub fn replace(&mut self, start: usize, groups: &[[f32; 4]], scale: [f32; 4], bias: [f32; 4]) {
        let bits = slot_bits(self.base, &self.sizes);
        for (k, g) in groups.iter().enumerate() {
            let v: [f32; 4] = std::array::from_fn(|c| (g[c] * scale[c] + bias[c]).max(0.0).min(1.0));
            let b = to_base(self.base, v);
            self.data[start + k] = std::array::from_fn(|c| quantize(b[c], bits[c]));
        }
    }

    pub fn width(&self) -> usize {
        self.data.len()
    }

    /// Table 3.16's lookup: each component the base format replaces is the entry at
    /// round(c * (width - 1)) for c clamped to [0, 1]. Luminance and intensity entries index by
    /// the component they replace (R, G, B; and A for intensity).
    #[inline]
    pub fn lookup(&self, g: [f32; 4]) -> [f32; 4] {
        let n = self.data.len();
        if n == 0 {
            return g;
        }
        let at = |c: f32| {
            let i = (c.max(0.0).min(1.0) * (n - 1) as f32).round() as usize;
            &self.data[i.min(n - 1)]
        };
        let [r, gg, b, a] = g;
        match self.base {
            GL_ALPHA => [r, gg, b, at(a)[3]],
            GL_LUMINANCE => [at(r)[0], at(gg)[0], at(b)[0], a],
            GL_LUMINANCE_ALPHA => [at(r)[0], at(gg)[0], at(b)[0], at(a)[3]],
            GL_INTENSITY => [at(r)[0], at(gg)[0], at(b)[0], at(a)[0]],
            GL_RGB => [at(r)[0], at(gg)[1], at(b)[2], a],
            _ => [at(r)[0], at(gg)[1], at(b)[2], at(a)[3]],
        }
    }
}

/// The bits each canonical slot (R, G, B, A) holds for a base format's sizes.
fn slot_bits(base: GLenum, s: &Sizes) -> [u8; 4] {
    match base {
        GL_ALPHA => [0, 0, 0, s[3]],
        GL_LUMINANCE => [s[4], 0, 0, 0],
        GL_LUMINANCE_ALPHA => [s[4], 0, 0, s[3]],
        GL_INTENSITY => [s[5], 0, 0, 0],
        _ => [s[0], s[1], s[2], s[3]],
    }
}

/// A proxy's state: what a table of that internal format and width would have.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ProxyTable {
    pub internal: GLenum,
    pub sizes: Sizes,
    pub width: usize,
}

/// A convolution filter (3.6.3 "Convolution Filter Specification"): the 1D or 2D filter's
/// taps, or the separable filter's row and column, scaled and biased and never clamped,
/// stored in f32 (the spec: floating point).
#[derive(Clone, Debug, PartialEq)]
pub struct Filter {
    pub internal: GLenum,
    pub base: GLenum,
    pub width: usize,
    pub height: usize,
    /// Taps in the canonical slots (`to_base`): width * height of them, rows bottom-up; for a
    /// separable filter the row (width) then the column (height).
    pub data: Vec<[f32; 4]>,
}

impl Default for Filter {
    fn default() -> Self {
        Filter { internal: GL_RGBA, base: GL_RGBA, width: 0, height: 0, data: Vec::new() }
    }
}

impl Filter {
    /// A filter of `groups` (RGBA after unpacking) through the filter scale and bias.
    pub fn new(
        internal: GLenum,
        w: usize,
        h: usize,
        groups: &[[f32; 4]],
        scale: [f32; 4],
        bias: [f32; 4],
    ) -> Option<Filter> {
        let (base, _) = internal_format(internal)?;
        let data = groups.iter().map(|g| to_base(base, std::array::from_fn(|c| g[c] * scale[c] + bias[c]))).collect();
        Some(Filter { internal, base, width: w, height: h, data })
    }

    /// The weight of tap (m, n) for each of R, G, B, A, and which components the base format
    /// filters (table 3.17): L filters R, G, B; A filters A; I all four.
    #[inline]
    fn tap(&self, separable: bool, m: usize, n: usize) -> [f32; 4] {
        let v = if separable {
            let (r, c) = (self.data[m], self.data[self.width + n]);
            std::array::from_fn(|k| r[k] * c[k])
        } else {
            self.data[n * self.width + m]
        };
        match self.base {
            GL_ALPHA => [0.0, 0.0, 0.0, v[3]],
            GL_LUMINANCE => [v[0], v[0], v[0], 0.0],
            GL_LUMINANCE_ALPHA => [v[0], v[0], v[0], v[3]],
            GL_INTENSITY => [v[0]; 4],
            GL_RGB => [v[0], v[1], v[2], 0.0],
            _ => v,
        }
    }

    /// Which of R, G, B, A the filter changes.
    fn filtered(&self) -> [bool; 4] {
        match self.base {
            GL_ALPHA => [false, false, false, true],
            GL_LUMINANCE | GL_RGB => [true, true, true, false],
            _ => [true; 4],
        }
    }
}

/// The histogram's table (3.6.3 "Histogram"): `width` counters per component of the base
/// format, and whether it is a sink.
#[derive(Clone, Debug, PartialEq)]
pub struct Histogram {
    pub internal: GLenum,
    pub base: GLenum,
    pub sizes: Sizes,
    pub sink: bool,
    pub counts: Vec<[u64; 4]>,
}

impl Default for Histogram {
    fn default() -> Self {
        Histogram { internal: GL_RGBA, base: GL_RGBA, sizes: [0; 6], sink: false, counts: Vec::new() }
    }
}

/// Counter bits reported by GL_HISTOGRAM_*_SIZE: the counters are 64-bit here; Mesa reported
/// 8 * sizeof(GLuint) = 32 for every component the format has, and so does softgl (the count
/// a GL_UNSIGNED_INT read can return).
pub const HISTOGRAM_COUNTER_BITS: u8 = 32;

impl Histogram {
    pub fn new(internal: GLenum, width: usize, sink: bool) -> Option<Histogram> {
        let (base, sizes) = internal_format(internal)?;
        let sizes = sizes.map(|b| if b > 0 { HISTOGRAM_COUNTER_BITS } else { 0 });
        Some(Histogram { internal, base, sizes, sink, counts: vec![[0; 4]; width] })
    }

    /// Count each group: the counter at round(c * (width - 1)) of each component the base
    /// format has (L from R), c clamped to [0, 1].
    pub fn add(&mut self, px: &[[f32; 4]]) {
        let n = self.counts.len();
        if n == 0 {
            return;
        }
        let slots = base_slots(self.base);
        for g in px {
            for (c, s) in slots.iter().enumerate() {
                if let Some(k) = s {
                    let i = (g[*k].max(0.0).min(1.0) * (n - 1) as f32).round() as usize;
                    self.counts[i.min(n - 1)][c] += 1;
                }
            }
        }
    }

    pub fn reset(&mut self) {
        self.counts.iter_mut().for_each(|c| *c = [0; 4]);
    }
}

/// Minmax (3.6.3 "Minmax"): the least and greatest value of each component of the base
/// format over the groups seen since the last reset.
#[derive(Clone, Debug, PartialEq)]
pub struct Minmax {
    pub internal: GLenum,
    pub base: GLenum,
    pub sink: bool,
    pub min: [f32; 4],
    pub max: [f32; 4],
}

impl Default for Minmax {
    fn default() -> Self {
        Minmax { internal: GL_RGBA, base: GL_RGBA, sink: false, min: [f32::MAX; 4], max: [f32::MIN; 4] }
    }
}

impl Minmax {
    pub fn new(internal: GLenum, sink: bool) -> Option<Minmax> {
        let (base, _) = internal_format(internal)?;
        Some(Minmax { internal, base, sink, ..Default::default() })
    }

    pub fn add(&mut self, px: &[[f32; 4]]) {
        let slots = base_slots(self.base);
        for g in px {
            for (c, s) in slots.iter().enumerate() {
                if let Some(k) = s {
                    self.min[c] = self.min[c].min(g[*k]);
                    self.max[c] = self.max[c].max(g[*k]);
                }
            }
        }
    }

    /// The reset values: the largest and smallest representable (3.6.3: "the minimum
    /// value is set to the maximum representable value").
    pub fn reset(&mut self) {
        self.min = [f32::MAX; 4];
        self.max = [f32::MIN; 4];
    }
}

/// The imaging state glPushAttrib(GL_PIXEL_MODE_BIT) saves (tables 6.17-6.20): the tables'
/// and filters' scale and bias, the border modes and colors, the post-convolution and
/// post-color-matrix scale and bias. The enables are capabilities (`caps`).
#[derive(Clone, Debug, PartialEq)]
pub struct ImagingParams {
    pub table_scale: [[f32; 4]; 3],
    pub table_bias: [[f32; 4]; 3],
    pub border_mode: [GLenum; 3],
    pub border_color: [[f32; 4]; 3],
    pub filter_scale: [[f32; 4]; 3],
    pub filter_bias: [[f32; 4]; 3],
    pub post_conv_scale: [f32; 4],
    pub post_conv_bias: [f32; 4],
    pub post_cm_scale: [f32; 4],
    pub post_cm_bias: [f32; 4],
}

impl Default for ImagingParams {
    fn default() -> Self {
        ImagingParams {
            table_scale: [[1.0; 4]; 3],
            table_bias: [[0.0; 4]; 3],
            border_mode: [GL_REDUCE; 3],
            border_color: [[0.0; 4]; 3],
            filter_scale: [[1.0; 4]; 3],
            filter_bias: [[0.0; 4]; 3],
            post_conv_scale: [1.0; 4],
            post_conv_bias: [0.0; 4],
            post_cm_scale: [1.0; 4],
            post_cm_bias: [0.0; 4],
        }
    }
}

/// The tables, filters, histogram and minmax (no attribute group: state tables 6.18-6.21
/// mark them "-").
#[derive(Clone, Debug, Default)]
pub struct Imaging {
    pub tables: [Table; 3],
    pub proxies: [ProxyTable; 3],
    pub filters: [Filter; 3],
    pub histogram: Histogram,
    pub proxy_histogram: ProxyHistogram,
    pub minmax: Minmax,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct ProxyHistogram {
    pub internal: GLenum,
    pub sizes: Sizes,
    pub width: usize,
    pub sink: bool,
}

/// What kind of image a command transfers: convolution applies by dimensionality (3.6.3:
/// the 1D filter to 1D texture images only; the 2D and separable filters to the 2D images of
/// glDrawPixels, glCopyPixels, glReadPixels, glTexImage2D, glCopyTexImage2D and their
/// sub-image forms, glCopyTexSubImage3D); 3D texture images are not convolved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dims {
    One,
    Two,
    Three,
}

/// The imaging stages in effect for one command, decided once from the enables and the
/// state (a stage that cannot change a group is not in effect).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stages {
    pub table: [bool; 3],
    /// Index into `CONV_TARGETS` of the filter applied.
    pub conv: Option<usize>,
    pub color_matrix: Option<[[f32; 4]; 4]>,
    pub histogram: bool,
    pub minmax: bool,
}

impl Stages {
    pub fn any(&self) -> bool {
        self.table.iter().any(|&t| t)
            || self.conv.is_some()
            || self.color_matrix.is_some()
            || self.histogram
            || self.minmax
    }
}

/// An RGBA image, rows bottom-up.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub px: Vec<[f32; 4]>,
}

/// The convolution of `img` by filter `f` (3.6.3 "Convolution"), in f32, taps in index order:
/// GL_REDUCE gives a (w - Wf + 1) x (h - Hf + 1) image (0 x 0 when the filter is larger)
/// from C[i, j] = sum Cs[i + m, j + n] * Cf[m, n]; GL_CONSTANT_BORDER and GL_REPLICATE_BORDER
/// keep the size, with Cs[i + m - Cw, j + n - Ch] (Cw = floor(Wf / 2), Ch = floor(Hf / 2))
/// outside the image the border color or the nearest edge pixel. A component the filter's base
/// format does not filter (table 3.17: "Rs") is the source pixel under the filter's centre
/// tap (i + Cw, j + Ch for REDUCE, i, j otherwise): the value it would have with an identity
/// filter. Then the post-convolution scale and bias.
pub fn convolve(img: &Image, f: &Filter, separable: bool, mode: GLenum, border: [f32; 4], p: &ImagingParams) -> Image {
    let (wf, hf) = (f.width, f.height.max(1));
    let (cw, ch) = (wf / 2, hf / 2);
    let (w, h) = (img.width, img.height);
    let reduce = mode == GL_REDUCE;
    let (ow, oh) = if reduce { ((w + 1).saturating_sub(wf), (h + 1).saturating_sub(hf)) } else { (w, h) };
    if wf == 0 || f.height == 0 {
        return img.clone();
    }
    if ow == 0 || oh == 0 {
        return Image { width: 0, height: 0, px: Vec::new() };
    }
    let filtered = f.filtered();
    let taps: Vec<[f32; 4]> =
        (0..hf).flat_map(|n| (0..wf).map(move |m| (m, n))).map(|(m, n)| f.tap(separable, m, n)).collect();
    let src = |x: i64, y: i64| -> [f32; 4] {
        if x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h {
            img.px[y as usize * w + x as usize]
        } else if mode == GL_REPLICATE_BORDER {
            img.px[(y.clamp(0, h as i64 - 1) as usize) * w + x.clamp(0, w as i64 - 1) as usize]
        } else {
            border
        }
    };
    let (ox, oy) = if reduce { (0i64, 0i64) } else { (cw as i64, ch as i64) };
    let mut px = Vec::with_capacity(ow * oh);
    for j in 0..oh {
        for i in 0..ow {
            let mut sum = [0.0f32; 4];
            for n in 0..hf {
                for m in 0..wf {
                    let s = src(i as i64 + m as i64 - ox, j as i64 + n as i64 - oy);
                    let t = &taps[n * wf + m];
                    for c in 0..4 {
                        sum[c] += s[c] * t[c];
                    }
                }
            }
            let centre = src(i as i64 + cw as i64 - ox, j as i64 + ch as i64 - oy);
            px.push(std::array::from_fn(|c| {
                let v = if filtered[c] { sum[c] } else { centre[c] };
                v * p.post_conv_scale[c] + p.post_conv_bias[c]
            }));
        }
    }
    Image { width: ow, height: oh, px }
}

impl Imaging {
    /// The stages in effect for an image of `dims` under `enabled(cap)`, with the color
    /// matrix `cm` (column-major, as GL stores it) and the pushed parameters `p`.
    pub fn stages(&self, enabled: impl Fn(GLenum) -> bool, dims: Dims, cm: &[f32; 16], p: &ImagingParams) -> Stages {
        let table: [bool; 3] = std::array::from_fn(|i| enabled(TABLE_TARGETS[i]) && self.tables[i].width() > 0);
        let conv = match dims {
            Dims::One if enabled(GL_CONVOLUTION_1D) => Some(0),
            Dims::Two if enabled(GL_CONVOLUTION_2D) => Some(1),
            Dims::Two if enabled(GL_SEPARABLE_2D) => Some(2),
            _ => None,
        };
        const IDENTITY: [f32; 16] = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        let color_matrix = (*cm != IDENTITY || p.post_cm_scale != [1.0; 4] || p.post_cm_bias != [0.0; 4])
            .then(|| std::array::from_fn(|r| std::array::from_fn(|c| cm[c * 4 + r])));
        Stages { table, conv, color_matrix, histogram: enabled(GL_HISTOGRAM), minmax: enabled(GL_MINMAX) }
    }

    /// Run the stages on `img` (groups after scale, bias and color maps). False when the
    /// histogram or minmax sink took the groups (nothing is drawn, read or stored).
    pub fn apply(&mut self, s: &Stages, p: &ImagingParams, img: &mut Image) -> bool {
        if s.table[0] {
            let t = &self.tables[0];
            img.px.iter_mut().for_each(|g| *g = t.lookup(*g));
        }
        if let Some(k) = s.conv {
            *img = convolve(img, &self.filters[k], k == 2, p.border_mode[k], p.border_color[k], p);
        }
        if s.table[1] {
            let t = &self.tables[1];
            img.px.iter_mut().for_each(|g| *g = t.lookup(*g));
        }
        if let Some(m) = &s.color_matrix {
            for g in img.px.iter_mut() {
                let v = *g;
                *g = std::array::from_fn(|r| {
                    let t = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2] + m[r][3] * v[3];
                    t * p.post_cm_scale[r] + p.post_cm_bias[r]
                });
            }
        }
        if s.table[2] {
            let t = &self.tables[2];
            img.px.iter_mut().for_each(|g| *g = t.lookup(*g));
        }
        if s.histogram {
            self.histogram.add(&img.px);
            if self.histogram.sink {
                return false;
            }
        }
        if s.minmax {
            self.minmax.add(&img.px);
            if self.minmax.sink {
                return false;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_lookup_per_base_format() {
        let ramp: Vec<[f32; 4]> = (0..4).map(|i| [i as f32 / 3.0, 1.0 - i as f32 / 3.0, 0.5, 0.25]).collect();
        let t = Table::new(GL_RGBA32F_FAKE_GUARD, &ramp, [1.0; 4], [0.0; 4]);
        assert!(t.is_none());
        let t = Table::new(GL_LUMINANCE16, &ramp, [1.0; 4], [0.0; 4]).unwrap();
        // R = 0.4 -> index round(0.4 * 3) = 1 -> L = 1/3; alpha untouched.
        let g = t.lookup([0.4, 1.0, -2.0, 0.7]);
        assert!((g[0] - 1.0 / 3.0).abs() < 1e-4 && (g[1] - 1.0).abs() < 1e-4 && g[2] == 0.0 && g[3] == 0.7);
        let t = Table::new(GL_ALPHA8, &ramp, [1.0; 4], [0.0; 4]).unwrap();
        assert_eq!(t.lookup([0.3, 0.3, 0.3, 1.0]), [0.3, 0.3, 0.3, quantize(0.25, 8)]);
        // Scale and bias, then clamping: 2 * 1/3 + 0.5 > 1.
        let t = Table::new(GL_RGB16, &ramp, [2.0; 4], [0.5; 4]).unwrap();
        assert_eq!(t.data[1][0], 1.0);
    }

    const GL_RGBA32F_FAKE_GUARD: GLenum = 0x8814;

    #[test]
    fn reduce_and_borders() {
        let img = Image { width: 3, height: 1, px: vec![[1.0; 4], [2.0; 4], [4.0; 4]] };
        let f = Filter::new(GL_RGBA, 2, 1, &[[1.0; 4], [10.0; 4]], [1.0; 4], [0.0; 4]).unwrap();
        let p = ImagingParams::default();
        let r = convolve(&img, &f, false, GL_REDUCE, [0.0; 4], &p);
        assert_eq!((r.width, r.height), (2, 1));
        assert_eq!(r.px[0][0], 1.0 + 20.0);
        assert_eq!(r.px[1][0], 2.0 + 40.0);
        // Cw = 1: C[i] = Cs[i - 1] + 10 Cs[i].
        let c = convolve(&img, &f, false, GL_CONSTANT_BORDER, [0.5; 4], &p);
        assert_eq!(c.px.iter().map(|g| g[0]).collect::<Vec<_>>(), vec![0.5 + 10.0, 1.0 + 20.0, 2.0 + 40.0]);
        let rp = convolve(&img, &f, false, GL_REPLICATE_BORDER, [0.5; 4], &p);
        assert_eq!(rp.px[0][0], 1.0 + 10.0);
    }

    #[test]
    fn histogram_and_minmax() {
        let mut h = Histogram::new(GL_LUMINANCE, 4, false).unwrap();
        h.add(&[[0.0, 1.0, 1.0, 1.0], [1.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0]]);
        // 0.5 * 3 = 1.5 rounds to 2.
        assert_eq!(h.counts.iter().map(|c| c[0]).collect::<Vec<_>>(), vec![1, 0, 1, 1]);
        let mut m = Minmax::new(GL_RGB, false).unwrap();
        m.add(&[[0.2, -1.0, 3.0, 9.0], [0.1, 0.0, 0.0, 9.0]]);
        assert_eq!((m.min[0], m.max[2], m.max[3]), (0.1, 3.0, f32::MIN));
    }
}
