//! Texture sampling (3.8.7-3.8.9, 3.8.14 ARB_shadow): wrap modes, NEAREST/LINEAR filtering,
//! mipmap level selection, cube map face selection, depth comparison.
//!
//! Numeric choices:
//! - Texel coordinates u = s * size are formed in f64 from the f32 s, so they are exact, and
//!   floors go through an i64 with saturation: no integer overflow for huge s, no loops, and
//!   NaN or infinite s give some texel or the border color, never a panic. REPEAT reduces the integer
//!   texel index modulo the size, which is exact for |u| < 2^63; H18's f32 analysis holds
//!   (exact for s < 2^14 at 256 texels).
//! - Indices outside the image (only CLAMP and CLAMP_TO_BORDER produce them) read the border
//!   color, which stands in for border texels too (see `object`).
//! - λ is clamped with `max`/`min`, so a NaN λ becomes MIN_LOD (magnification).
//! - Weights are f32; filtering runs on the stored components and the base-format expansion
//!   follows ([`format::expand`]).
//! - Depth comparison (COMPARE_R_TO_TEXTURE) compares each fetched texel and filters the 0/1
//!   results (percentage closer filtering, as Mesa), which ARB_shadow allows for non-NEAREST
//!   filters. R is clamped to [0, 1] first.

use super::format::{self, Base};
use super::object::{TexImage, TextureObject};
use crate::gl::*;

/// log2 of the scale factor ρ (3.8.8, eq. 3.21): ρ = max(|(∂u/∂x, ∂v/∂x)|, |(∂u/∂y, ∂v/∂y)|),
/// derivatives in texels (u = s * width, v = t * height) per window pixel. This is the exact
/// formula, not one of the approximations the spec allows. ρ = 0 gives -inf, which the LOD
/// clamp maps to MIN_LOD.
#[cfg(test)]
pub fn lambda(dudx: f32, dvdx: f32, dudy: f32, dvdy: f32) -> f32 {
    let x = (dudx * dudx + dvdx * dvdx).sqrt();
    let y = (dudy * dudy + dvdy * dvdy).sqrt();
    x.max(y).log2()
}

/// [`lambda`] for 3D textures, with the w = r * depth derivatives.
#[cfg(test)]
pub fn lambda_3d(d_dx: [f32; 3], d_dy: [f32; 3]) -> f32 {
    let len = |d: [f32; 3]| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    len(d_dx).max(len(d_dy)).log2()
}

/// log2 in eight lanes, for the fast texture stage's λ: within 1 ulp of libm's log2f
/// on positive normal numbers (tested below), exact at powers of two (so λ is
/// exact for mappings scaled by a power of two, as the module's λ is), and libm's value in
/// the lanes that are zero, subnormal, negative, infinite or NaN. Method: x = 2^e * f with f
/// in [sqrt(1/2), sqrt(2)), ln(f) = u - u^2/2 + u^3 P(u) for u = f - 1, P the degree-8
/// polynomial of Cephes' logf (S. L. Moshier), then e + ln(f) * log2(e).
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2")]
pub unsafe fn log2_8_avx2(x: std::arch::x86_64::__m256) -> std::arch::x86_64::__m256 {
    use std::arch::x86_64::*;
    const P: [f32; 9] = [
        7.037_683_6e-2,
        -1.151_461_1e-1,
        1.167_699_9e-1,
        -1.242_014_1e-1,
        1.424_932_3e-1,
        -1.666_805_8e-1,
        2.000_071_5e-1,
        -2.499_999_4e-1,
        3.333_333e-1,
    ];
    let bits = _mm256_castps_si256(x);
    // Positive normal finite: bits in [0x0080_0000, 0x7F7F_FFFF].
    let normal =
        _mm256_cmpgt_epi32(_mm256_set1_epi32(0x7F00_0000), _mm256_sub_epi32(bits, _mm256_set1_epi32(0x0080_0000)));
    let normal = _mm256_and_si256(normal, _mm256_cmpgt_epi32(bits, _mm256_set1_epi32(0x007F_FFFF)));
    let mut e = _mm256_sub_epi32(_mm256_srli_epi32::<23>(bits), _mm256_set1_epi32(127));
    let mut f = _mm256_castsi256_ps(_mm256_or_si256(
        _mm256_and_si256(bits, _mm256_set1_epi32(0x007F_FFFF)),
        _mm256_set1_epi32(0x3F80_0000),
    ));
    let big = _mm256_cmp_ps::<_CMP_GT_OQ>(f, _mm256_set1_ps(std::f32::consts::SQRT_2));
    f = _mm256_blendv_ps(f, _mm256_mul_ps(f, _mm256_set1_ps(0.5)), big);
    e = _mm256_sub_epi32(e, _mm256_castps_si256(big));
    let u = _mm256_sub_ps(f, _mm256_set1_ps(1.0));
    let z = _mm256_mul_ps(u, u);
    let mut y = _mm256_set1_ps(P[0]);
    for &k in &P[1..] {
        y = _mm256_add_ps(_mm256_mul_ps(y, u), _mm256_set1_ps(k));
    }
    y = _mm256_mul_ps(_mm256_mul_ps(y, u), z);
    y = _mm256_sub_ps(y, _mm256_mul_ps(_mm256_set1_ps(0.5), z));
    let ln = _mm256_add_ps(u, y);
    let r = _mm256_add_ps(_mm256_cvtepi32_ps(e), _mm256_mul_ps(ln, _mm256_set1_ps(std::f32::consts::LOG2_E)));
    let special = !_mm256_movemask_ps(_mm256_castsi256_ps(normal)) & 0xFF;
    if special == 0 {
        return r;
    }
    let (mut xs, mut rs) = ([0f32; 8], [0f32; 8]);
    // SAFETY: stores and a load of 8 lanes to and from arrays of 8, with AVX2.
    unsafe {
        _mm256_storeu_ps(xs.as_mut_ptr(), x);
        _mm256_storeu_ps(rs.as_mut_ptr(), r);
        for (k, o) in rs.iter_mut().enumerate() {
            if special >> k & 1 != 0 {
                *o = xs[k].log2();
            }
        }
        _mm256_loadu_ps(rs.as_ptr())
    }
}

/// floor to i64, saturating (NaN becomes 0). Avoids a libm call on baseline x86-64.
#[inline(always)]
fn ifloor(u: f64) -> i64 {
    let t = u as i64;
    t.saturating_sub(((t as f64) > u) as i64)
}

/// NaN-safe clamp to [0, 1] (NaN becomes 0).
#[inline(always)]
fn clamp01(x: f64) -> f64 {
    x.max(0.0).min(1.0)
}

/// MIRRORED_REPEAT's coordinate map (1.4): frac(s) when floor(s) is even, 1 - frac(s) when odd.
#[inline]
fn mirror(s: f64) -> f64 {
    let f = ifloor(s);
    let fr = clamp01(s - f as f64);
    if f & 1 == 1 {
        1.0 - fr
    } else {
        fr
    }
}

/// i mod n in [0, n) for GL_REPEAT: a mask for power-of-two sizes (the common case, where
/// the i64 division of `rem_euclid` dominated the bilinear lookup), identical results.
#[inline]
fn repeat(i: i64, n: i64) -> i64 {
    if n > 0 && n & (n - 1) == 0 {
        i & (n - 1)
    } else {
        i.rem_euclid(n)
    }
}

/// u = s * n, and s clamped to [0, 1] times n; with `RECT` (ARB_texture_rectangle) `s` is
/// u already (unnormalized), and the clamp is to [0, n]: the same values without a division.
#[inline(always)]
fn texel_coord<const RECT: bool>(s: f64, nf: f64) -> (f64, f64) {
    if RECT {
        (s, s.max(0.0).min(nf))
    } else {
        (s * nf, clamp01(s) * nf)
    }
}

/// The texel index along one axis for NEAREST (3.8.8: i = floor(u), after the wrap mode).
/// Results are in 0..n except -1 and n (border) for CLAMP_TO_BORDER. Unknown modes act as
/// CLAMP_TO_EDGE. `RECT`: unnormalized `s` (rectangle textures take no repeating wrap).
#[inline]
fn wrap_nearest<const RECT: bool>(mode: GLenum, s: f32, n: i32) -> i64 {
    let (s, nf, n) = (s as f64, n as f64, n as i64);
    let (u, uc) = texel_coord::<RECT>(s, nf);
    match mode {
        GL_REPEAT => repeat(ifloor(u), n),
        // s clamped to [0, 1]; s = 1 gives i = n - 1.
        GL_CLAMP => ifloor(uc).min(n - 1),
        GL_CLAMP_TO_BORDER => ifloor(u).max(-1).min(n),
        GL_MIRRORED_REPEAT => ifloor(mirror(s) * nf).max(0).min(n - 1),
        _ => ifloor(u).max(0).min(n - 1),
    }
}

/// The two texel indices along one axis for LINEAR (3.8.8: i0 = floor(u - 1/2), i1 = i0 + 1,
/// weight α = frac(u - 1/2) on i1), after the wrap mode. Out-of-image indices (CLAMP,
/// CLAMP_TO_BORDER) mean the border.
#[inline]
fn wrap_linear<const RECT: bool>(mode: GLenum, s: f32, n: i32) -> (i64, i64, f32) {
    let (s, nf, ni) = (s as f64, n as f64, n as i64);
    let (su, suc) = texel_coord::<RECT>(s, nf);
    let split = |u: f64| {
        let i0 = ifloor(u);
        (i0, clamp01(u - i0 as f64) as f32)
    };
    match mode {
        GL_REPEAT => {
            let (i0, a) = split(su - 0.5);
            let i0 = repeat(i0, ni);
            (i0, repeat(i0 + 1, ni), a)
        }
        GL_CLAMP => {
            let (i0, a) = split(suc - 0.5);
            (i0, i0 + 1, a)
        }
        GL_CLAMP_TO_BORDER => {
            // s clamped to [-1/2N, 1 + 1/2N]; NaN goes to the border.
            let (i0, a) = split((su - 0.5).max(-1.0).min(nf));
            (i0, i0 + 1, a)
        }
        _ => {
            // CLAMP_TO_EDGE, and MIRRORED_REPEAT after the mirror: indices clamp to the image,
            // which is s clamped to [1/2N, 1 - 1/2N].
            let u = if mode == GL_MIRRORED_REPEAT { mirror(s) * nf } else { su };
            let (i0, a) = split((u - 0.5).max(-1.0).min(nf));
            (i0.max(0).min(ni - 1), (i0 + 1).max(0).min(ni - 1), a)
        }
    }
}

/// What a lookup needs besides the coordinates.
struct Lookup<'a> {
    obj: &'a TextureObject,
    /// Border color in the stored slots of the image's base.
    border: [f32; 4],
    /// Depth comparison: function and clamped R.
    compare: Option<(GLenum, f32)>,
    /// A rectangle texture: coordinates are in texels (ARB_texture_rectangle).
    rect: bool,
    /// An sRGB texture (EXT_texture_sRGB): the decoding table, applied to each texel's R, G, B
    /// as it is fetched, before filtering (the spec's preferred order, and llvmpipe's). The
    /// border color is not decoded (it is linear, as in Mesa).
    srgb: Option<&'static [f32; 256]>,
}

/// The ARB_shadow / 1.5 comparison of R with the texture's depth, as 0 or 1.
#[inline]
fn compare(func: GLenum, r: f32, d: f32) -> f32 {
    let pass = match func {
        GL_LEQUAL => r <= d,
        GL_GEQUAL => r >= d,
        GL_LESS => r < d,
        GL_GREATER => r > d,
        GL_EQUAL => r == d,
        GL_NOTEQUAL => r != d,
        GL_ALWAYS => true,
        _ => false,
    };
    pass as u32 as f32
}

impl Lookup<'_> {
    /// Texel (i, j, k) of `img` in stored slots, the border color outside the image, and the
    /// comparison result in R for a comparing depth texture.
    #[inline]
    fn fetch<const SRGB: bool>(&self, img: &TexImage, i: i64, j: i64, k: i64) -> [f32; 4] {
        let inside = (0..img.width as i64).contains(&i)
            && (0..img.height as i64).contains(&j)
            && (0..img.depth as i64).contains(&k);
        let mut c = if !inside {
            self.border
        } else {
            let t = img.texel(i as usize, j as usize, k as usize);
            match self.srgb {
                Some(table) if SRGB => format::decode_srgb8(t, table),
                _ => format::decode(img.base, t),
            }
        };
        if let Some((func, r)) = self.compare {
            c[0] = compare(func, r, c[0]);
        }
        c
    }

    /// NEAREST or LINEAR within one image (3.8.8), over `dims` axes.
    fn filter(&self, img: &TexImage, coords: [f32; 3], dims: usize, linear: bool) -> [f32; 4] {
        // Chosen once per sample, so a linear texture's texel loop has no sRGB test.
        match (self.rect, self.srgb.is_some()) {
            (true, false) => self.filter_in::<true, false>(img, coords, dims, linear),
            (false, false) => self.filter_in::<false, false>(img, coords, dims, linear),
            (true, true) => self.filter_in::<true, true>(img, coords, dims, linear),
            (false, true) => self.filter_in::<false, true>(img, coords, dims, linear),
        }
    }

    #[inline(always)]
    fn filter_in<const RECT: bool, const SRGB: bool>(
        &self,
        img: &TexImage,
        coords: [f32; 3],
        dims: usize,
        linear: bool,
    ) -> [f32; 4] {
        let o = self.obj;
        let wraps = [o.wrap_s, o.wrap_t, o.wrap_r];
        let sizes = [img.width, img.height, img.depth];
        if !linear {
            let mut idx = [0i64; 3];
            for a in 0..dims {
                idx[a] = wrap_nearest::<RECT>(wraps[a], coords[a], sizes[a]);
            }
            return self.fetch::<SRGB>(img, idx[0], idx[1], idx[2]);
        }
        let mut ax = [(0i64, 0i64, 0.0f32); 3];
        for a in 0..dims {
            ax[a] = wrap_linear::<RECT>(wraps[a], coords[a], sizes[a]);
        }
        let mut out = [0.0f32; 4];
        for corner in 0..1usize << dims {
            let mut w = 1.0f32;
            let mut idx = [0i64; 3];
            for a in 0..dims {
                let (i0, i1, al) = ax[a];
                let hi = corner >> a & 1 == 1;
                idx[a] = if hi { i1 } else { i0 };
                w *= if hi { al } else { 1.0 - al };
            }
            if w != 0.0 {
                let t = self.fetch::<SRGB>(img, idx[0], idx[1], idx[2]);
                for (o, t) in out.iter_mut().zip(t) {
                    *o += w * t;
                }
            }
        }
        out
    }
}

/// The magnification/minification switch point c (3.8.9): 0.5 when MAG_FILTER is LINEAR and
/// MIN_FILTER is NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR, else 0.
pub fn mag_min_switch(obj: &TextureObject) -> f32 {
    let nearest_mip = matches!(obj.min_filter, GL_NEAREST_MIPMAP_NEAREST | GL_NEAREST_MIPMAP_LINEAR);
    if obj.mag_filter == GL_LINEAR && nearest_mip {
        0.5
    } else {
        0.0
    }
}

/// The levels a lookup with (already biased) λ reads: (level, weight) pairs and whether they
/// are filtered LINEAR. λ is clamped to [MIN_LOD, MAX_LOD]; then λ <= c magnifies level_base
/// with MAG_FILTER, otherwise MIN_FILTER picks levels by the formulas of 3.8.8:
/// *_MIPMAP_NEAREST level_base + ceil(λ + 1/2) - 1 (level_base for λ <= 1/2, q above
/// q - level_base + 1/2), *_MIPMAP_LINEAR levels floor(λ) and floor(λ) + 1 weighted by frac(λ)
/// (just q from λ >= q - level_base). Public so the lead and tests can check selection alone.
pub fn select_levels(obj: &TextureObject, face: usize, lambda: f32) -> Selection {
    LevelSelect::new(obj, face).select(lambda)
}

/// What [`select_levels`] returns: (level, weight) pairs, how many are used, LINEAR.
pub type Selection = ([(i32, f32); 2], usize, bool);

/// [`select_levels`] with what depends only on the texture computed once (for the fast
/// texturing stage, which selects per 2x2 quad); the same operations, so the same results.
#[derive(Clone, Copy, Debug)]
pub struct LevelSelect {
    base: i32,
    min_lod: f32,
    max_lod: f32,
    switch: f32,
    mag_linear: bool,
    q: i32,
    rel_q: f32,
    min_filter: GLenum,
    linear: bool,
    /// Bit l set when `face` has an image at level l (l < 16; MAX_LEVELS is 13).
    present: u16,
}

impl LevelSelect {
    pub fn new(obj: &TextureObject, face: usize) -> LevelSelect {
        let base = obj.base_level;
        let q = obj.max_used_level(face).unwrap_or(base).max(base);
        LevelSelect {
            base,
            min_lod: obj.min_lod,
            max_lod: obj.max_lod,
            switch: mag_min_switch(obj),
            mag_linear: obj.mag_filter == GL_LINEAR,
            q,
            rel_q: (q - base) as f32,
            min_filter: obj.min_filter,
            linear: matches!(obj.min_filter, GL_LINEAR | GL_LINEAR_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_LINEAR),
            present: (0..16).filter(|&l| obj.image(face, l).is_some()).fold(0, |m, l| m | 1 << l),
        }
    }

    /// Whether `face` has an image at `level`.
    #[inline(always)]
    pub fn present(&self, level: i32) -> bool {
        (0..16).contains(&level) && self.present >> level & 1 != 0
    }

    /// Whether [`LevelSelect::select16_avx2`] handles this selection: the *_MIPMAP_LINEAR
    /// filters (the others stay per quad) with LOD limits that are not NaN (max/min
    /// instructions then clamp as f32::max/min do).
    pub fn vector(&self) -> bool {
        matches!(self.min_filter, GL_NEAREST_MIPMAP_LINEAR | GL_LINEAR_MIPMAP_LINEAR)
            && !self.min_lod.is_nan()
            && !self.max_lod.is_nan()
    }

    /// [`LevelSelect::select`] at 16 (already biased) λ at once, in the fast stage's form:
    /// per lane the first level, the second level's weight in 1/256 truncated (0: one level),
    /// and in `linear` bit k whether lane k filters LINEAR. Bit for bit `select` (tested
    /// below). Only for selections with [`LevelSelect::vector`].
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn select16_avx2(&self, lam: &[f32; 16], l0: &mut [i32; 16], w: &mut [u32; 16]) -> u16 {
        use std::arch::x86_64::*;
        debug_assert!(self.vector());
        let mut linear = 0u16;
        for h in 0..2 {
            // SAFETY: AVX2 (the caller's guarantee); loads and stores of 8 lanes at 8 * h in
            // arrays of 16.
            unsafe {
                let x = _mm256_loadu_ps(lam[8 * h..].as_ptr());
                // maxps returns its second operand for a NaN λ: min_lod, as f32::max.
                let lam = _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(self.min_lod)), _mm256_set1_ps(self.max_lod));
                let mag = _mm256_cmp_ps::<_CMP_LE_OQ>(lam, _mm256_set1_ps(self.switch));
                let top = _mm256_cmp_ps::<_CMP_GE_OQ>(lam, _mm256_set1_ps(self.rel_q));
                // In the lanes that are neither, 0 < λ < rel_q: truncation is floor.
                let f = _mm256_cvttps_epi32(lam);
                let frac = _mm256_sub_ps(lam, _mm256_cvtepi32_ps(f));
                let wt = _mm256_cvttps_epi32(_mm256_mul_ps(frac, _mm256_set1_ps(256.0)));
                let base = _mm256_set1_epi32(self.base);
                let d =
                    _mm256_blendv_epi8(_mm256_add_epi32(base, f), _mm256_set1_epi32(self.q), _mm256_castps_si256(top));
                let d = _mm256_blendv_epi8(d, base, _mm256_castps_si256(mag));
                let single = _mm256_castps_si256(_mm256_or_ps(mag, top));
                _mm256_storeu_si256(l0[8 * h..].as_mut_ptr() as *mut __m256i, d);
                _mm256_storeu_si256(w[8 * h..].as_mut_ptr() as *mut __m256i, _mm256_andnot_si256(single, wt));
                let lin = if self.linear { !0 } else { 0 };
                let mag_lin = if self.mag_linear { !0 } else { 0 };
                let m = _mm256_movemask_ps(mag) as u16;
                linear |= (((m & mag_lin) | (!m & lin)) & 0xFF) << (8 * h);
            }
        }
        linear
    }

    /// The selection when it does not depend on λ (no mipmapping, MIN_FILTER and
    /// MAG_FILTER alike): what [`LevelSelect::select`] returns for every λ, NaN included.
    pub fn constant(&self) -> Option<Selection> {
        let unmipped = matches!(self.min_filter, GL_NEAREST | GL_LINEAR);
        // The switch point is 0 without mipmaps: either branch of `select` picks base.
        (unmipped && self.linear == self.mag_linear).then_some(([(self.base, 1.0), (self.base, 0.0)], 1, self.linear))
    }

    /// [`select_levels`] at (already biased) `lambda`.
    #[inline(always)]
    pub fn select(&self, lambda: f32) -> Selection {
        let base = self.base;
        let lam = lambda.max(self.min_lod).min(self.max_lod);
        let single = |lvl: i32, linear: bool| ([(lvl, 1.0), (lvl, 0.0)], 1, linear);
        if lam <= self.switch {
            return single(base, self.mag_linear);
        }
        let (q, rel_q, linear) = (self.q, self.rel_q, self.linear);
        match self.min_filter {
            GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => {
                let d = if lam <= 0.5 {
                    base
                } else if lam <= rel_q + 0.5 {
                    // ceil(λ + 1/2) - 1, with ceil(x) = -floor(-x).
                    base - ifloor(-(lam as f64 + 0.5)) as i32 - 1
                } else {
                    q
                };
                single(d, linear)
            }
            GL_NEAREST_MIPMAP_LINEAR | GL_LINEAR_MIPMAP_LINEAR => {
                if lam >= rel_q {
                    single(q, linear)
                } else {
                    // Here 0 <= switch < λ < rel_q < MAX_LEVELS, so truncation is floor and
                    // λ - floor(λ) is exact: the same as the f64 ifloor, without it. A NaN λ
                    // (NaN LOD clamps) gives level d1 = base with a NaN weight, as ifloor.
                    let f = lam as i32;
                    let frac = lam - f as f32;
                    let d1 = base + f;
                    ([(d1, 1.0 - frac), (d1 + 1, frac)], 2, linear)
                }
            }
            _ => single(base, linear),
        }
    }
}

/// Shared sampler: `dims` coordinates of `coords` on `face`, with λ = `lambda` + LOD_BIAS,
/// optional depth reference R. Returns expanded RGBA; (0, 0, 0, 1) if a needed image is
/// missing (the caller should have skipped an incomplete texture).
fn sample_face(
    obj: &TextureObject,
    face: usize,
    coords: [f32; 3],
    dims: usize,
    lambda: f32,
    r: Option<f32>,
) -> [f32; 4] {
    const MISSING: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
    let Some(base_img) = obj.image(face, obj.base_level) else { return MISSING };
    let base = base_img.base;
    let compare = match (base, r) {
        (Base::Depth, Some(r)) if obj.compare_mode == GL_COMPARE_R_TO_TEXTURE => {
            Some((obj.compare_func, r.max(0.0).min(1.0)))
        }
        _ => None,
    };
    let bc = obj.border_color.map(|c| c.max(0.0).min(1.0));
    let srgb = base_img.srgb.then(|| &*format::SRGB_TO_LINEAR);
    let look =
        Lookup { obj, border: format::select(base, bc), compare, rect: obj.target == GL_TEXTURE_RECTANGLE_ARB, srgb };
    let (levels, n, linear) = select_levels(obj, face, lambda + obj.lod_bias);
    let mut out = [0.0f32; 4];
    for &(lvl, w) in &levels[..n] {
        let Some(img) = obj.image(face, lvl) else { return MISSING };
        if img.width <= 0 || img.height <= 0 || img.depth <= 0 {
            return MISSING;
        }
        let t = look.filter(img, coords, dims, linear);
        for (o, t) in out.iter_mut().zip(t) {
            *o += w * t;
        }
    }
    if base == Base::Depth {
        // The depth (or comparison result) is every component of the group DEPTH_TEXTURE_MODE
        // then selects from.
        out = [out[0]; 4];
    }
    let rgba = format::expand(base.for_depth_mode(obj.depth_texture_mode), out);
    if obj.swizzle == super::object::SWIZZLE_IDENTITY {
        rgba
    } else {
        swizzle(obj.swizzle, rgba)
    }
}

/// EXT_texture_swizzle: each component from the expanded texel's R, G, B or A, or 0 or 1.
/// The border color takes it too, being part of the filtered texel by then.
pub fn swizzle(sw: [GLenum; 4], c: [f32; 4]) -> [f32; 4] {
    sw.map(|s| match s {
        GL_RED => c[0],
        GL_GREEN => c[1],
        GL_BLUE => c[2],
        GL_ALPHA => c[3],
        GL_ZERO => 0.0,
        _ => 1.0,
    })
}

/// Sample a 1D texture at s. `lambda` is log2 ρ ([`lambda`]) plus the texture unit's LOD bias;
/// the object's LOD_BIAS is added here. No depth comparison (see [`sample`]).
#[cfg(test)]
pub fn sample_1d(obj: &TextureObject, s: f32, lambda: f32) -> [f32; 4] {
    sample_face(obj, 0, [s, 0.0, 0.0], 1, lambda, None)
}

/// Sample a 2D texture at (s, t); `lambda` as for [`sample_1d`]. No depth comparison.
#[cfg(test)]
pub fn sample_2d(obj: &TextureObject, s: f32, t: f32, lambda: f32) -> [f32; 4] {
    sample_face(obj, 0, [s, t, 0.0], 2, lambda, None)
}

/// Sample a 3D texture at (s, t, r).
pub fn sample_3d(obj: &TextureObject, s: f32, t: f32, r: f32, lambda: f32) -> [f32; 4] {
    sample_face(obj, 0, [s, t, r], 3, lambda, None)
}

/// Cube map face selection (3.8.6, table 3.19): the major axis picks the face (ties go to X,
/// then Y, as Mesa); returns the face index and (s, t) = ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2).
/// A zero vector gives NaN coordinates, which the wrap modes map to an edge texel.
pub fn cube_face_coords(rx: f32, ry: f32, rz: f32) -> (usize, f32, f32) {
    let face = cube_face(rx, ry, rz);
    let (s, t) = cube_coords_on(face, rx, ry, rz);
    (face, s, t)
}

/// The face direction (rx, ry, rz) selects (table 3.19; see [`cube_face_coords`]).
#[inline]
pub fn cube_face(rx: f32, ry: f32, rz: f32) -> usize {
    let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
    if ax >= ay && ax >= az {
        if rx >= 0.0 {
            0
        } else {
            1
        }
    } else if ay >= az {
        if ry >= 0.0 {
            2
        } else {
            3
        }
    } else if rz >= 0.0 {
        4
    } else {
        5
    }
}

/// (s, t) = ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2) of direction (rx, ry, rz) on `face` by table
/// 3.19, also for a direction that selects another face (level of detail projects the
/// neighbours of a fragment onto the fragment's face).
#[inline]
pub fn cube_coords_on(face: usize, rx: f32, ry: f32, rz: f32) -> (f32, f32) {
    let (sc, tc, ma) = match face {
        0 => (-rz, -ry, rx),
        1 => (rz, -ry, -rx),
        2 => (rx, rz, ry),
        3 => (rx, -rz, -ry),
        4 => (rx, -ry, rz),
        _ => (-rx, -ry, -rz),
    };
    let ma = ma.abs();
    ((sc / ma + 1.0) * 0.5, (tc / ma + 1.0) * 0.5)
}

/// Sample a cube map in direction (s, t, r). `lambda` is computed by the caller from the
/// derivatives of the selected face's coordinates ([`cube_face_coords`]).
pub fn sample_cube(obj: &TextureObject, s: f32, t: f32, r: f32, lambda: f32) -> [f32; 4] {
    let (face, fs, ft) = cube_face_coords(s, t, r);
    sample_face(obj, face, [fs, ft, 0.0], 2, lambda, None)
}

/// Sample a 1D or 2D depth texture with R as the comparison reference when COMPARE_MODE is
/// COMPARE_R_TO_TEXTURE (for a 1D texture `t` is ignored).
pub fn sample_shadow(obj: &TextureObject, s: f32, t: f32, r: f32, lambda: f32) -> [f32; 4] {
    let dims = if obj.target == GL_TEXTURE_1D { 1 } else { 2 };
    sample_face(obj, 0, [s, t, 0.0], dims, lambda, Some(r))
}

/// EXT_texture_filter_anisotropic: whether lookups in `obj` take anisotropic probes. The
/// extension leaves the scheme to the implementation and lets it consider the filters; here
/// MAX_ANISOTROPY > 1 with a minification filter other than NEAREST (a NEAREST texture keeps
/// its one texel, as llvmpipe), on 1D, 2D and rectangle textures. 3D and cube map textures
/// stay isotropic (their footprint is not a 2D ellipse in one image; docs/COVERAGE.md).
pub fn anisotropic(obj: &TextureObject) -> bool {
    obj.max_anisotropy > 1.0
        && obj.min_filter != GL_NEAREST
        && matches!(obj.target, GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_RECTANGLE_ARB)
}

/// The probe count of an anisotropic lookup, the extension's suggested scheme: with the
/// footprint's axes Px = |∂(u, v)/∂x| and Py = |∂(u, v)/∂y| in texels (given squared, as
/// `rx`, `ry`), Pmax = max, Pmin = min, N = min(ceil(Pmax / Pmin), maxAniso), and each
/// probe is filtered at λ' = log2(Pmax / N) = λ - log2 N. N is an integer no larger than
/// `max_aniso` (floor of it: the degree used never exceeds the one asked for). A zero minor
/// axis gives N = maxAniso; a zero or NaN footprint gives 1 (the isotropic lookup, exactly).
#[inline]
pub fn probe_count(rx: f32, ry: f32, max_aniso: f32) -> u32 {
    let (max, min) = if rx >= ry { (rx, ry) } else { (ry, rx) };
    // f64: the ratio of two squares of f32 neither overflows nor loses the ceil's integer.
    let ratio = (max as f64 / min as f64).sqrt();
    let cap = (max_aniso as f64).floor().min(MAX_PROBES as f64);
    if ratio > 1.0 {
        // ratio is +inf for min = 0; the cap is at least 1 (MAX_ANISOTROPY >= 1).
        ratio.ceil().min(cap).max(1.0) as u32
    } else {
        1
    }
}

/// The most probes [`probe_count`] returns (GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT).
pub const MAX_PROBES: u32 = super::object::MAX_ANISOTROPY as u32;

/// An anisotropic lookup: the mean of `n` lookups ([`sample`]) at (s, t, r) + k * `axis`,
/// k = (i + 1/2) / n - 1/2 for i in 0..n (evenly spaced over the footprint's major axis, `axis`
/// being that axis's derivative in coordinates, not texels), each at `lambda` (already λ'
/// of [`probe_count`], plus the unit's bias). n = 1 is [`sample`] itself.
pub fn sample_aniso(obj: &TextureObject, str: [f32; 3], lambda: f32, n: u32, axis: [f32; 2]) -> [f32; 4] {
    if n <= 1 {
        return sample(obj, str, lambda);
    }
    let [s, t, r] = str;
    let mut acc = [0.0f32; 4];
    let nf = n as f32;
    for i in 0..n {
        let k = (i as f32 + 0.5) / nf - 0.5;
        let c = sample(obj, [s + k * axis[0], t + k * axis[1], r], lambda);
        for (a, c) in acc.iter_mut().zip(c) {
            *a += c;
        }
    }
    acc.map(|a| a / nf)
}

/// The general entry: sample `obj` by its target at texture coordinates (s, t, r) (already
/// divided by q), comparing with R for depth textures when enabled. `lambda` as for
/// [`sample_1d`].
pub fn sample(obj: &TextureObject, str: [f32; 3], lambda: f32) -> [f32; 4] {
    let [s, t, r] = str;
    match obj.target {
        GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_RECTANGLE_ARB => sample_shadow(obj, s, t, r, lambda),
        GL_TEXTURE_3D => sample_3d(obj, s, t, r, lambda),
        GL_TEXTURE_CUBE_MAP => sample_cube(obj, s, t, r, lambda),
        _ => [0.0, 0.0, 0.0, 1.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::format::base_format;

    #[test]
    fn repeat_matches_rem_euclid() {
        for n in 1..70i64 {
            for i in -300..300i64 {
                assert_eq!(repeat(i, n), i.rem_euclid(n), "i {i} n {n}");
            }
        }
        assert_eq!(repeat(i64::MIN, 64), i64::MIN.rem_euclid(64));
    }

    const WRAPS: [GLenum; 5] = [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT];

    fn lcg(seed: &mut u64) -> u32 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*seed >> 32) as u32
    }

    fn image(w: i32, h: i32, d: i32, internal: GLenum, data: Vec<u32>) -> TexImage {
        let base = base_format(internal).unwrap();
        TexImage {
            width: w,
            height: h,
            depth: d,
            border: 0,
            internal_format: internal,
            base,
            data,
            blocks: Vec::new(),
            stencil: None,
            srgb: crate::texture::format::is_srgb(internal),
        }
    }

    fn random_image(w: i32, h: i32, d: i32, seed: &mut u64) -> TexImage {
        image(w, h, d, GL_RGBA8, (0..w * h * d).map(|_| lcg(seed)).collect())
    }

    fn object(target: GLenum, img: TexImage, filter: GLenum) -> TextureObject {
        let mut o = TextureObject::new(target);
        o.set_image(0, 0, Some(img));
        o.min_filter = filter;
        o.mag_filter = filter;
        o
    }

    /// Reference wrap (3.8.7, 1.4 MIRRORED_REPEAT), straight from the spec text in f64:
    /// the coordinate after wrapping and the clamp for NEAREST/LINEAR.
    fn ref_coord(mode: GLenum, s: f64, n: f64) -> f64 {
        let half = 0.5 / n;
        match mode {
            GL_REPEAT => s - s.floor(),
            GL_CLAMP => s.clamp(0.0, 1.0),
            GL_CLAMP_TO_EDGE => s.clamp(half, 1.0 - half),
            GL_CLAMP_TO_BORDER => s.clamp(-half, 1.0 + half),
            _ => {
                let f = s.floor();
                let m = if f.rem_euclid(2.0) == 0.0 { s - f } else { 1.0 - (s - f) };
                m.clamp(half, 1.0 - half)
            }
        }
    }

    /// Reference texel index for NEAREST; None for the border.
    fn ref_nearest(mode: GLenum, s: f64, n: i64) -> Option<i64> {
        let c = ref_coord(mode, s, n as f64);
        let i = if mode == GL_CLAMP && c == 1.0 { n - 1 } else { (c * n as f64).floor() as i64 };
        let i = if mode == GL_REPEAT { i.min(n - 1) } else { i };
        (0..n).contains(&i).then_some(i)
    }

    /// Reference LINEAR taps: (index or border, weight) pairs.
    fn ref_linear(mode: GLenum, s: f64, n: i64) -> [(Option<i64>, f64); 2] {
        let u = ref_coord(mode, s, n as f64) * n as f64 - 0.5;
        let i0 = u.floor() as i64;
        let a = u - u.floor();
        let fix = |i: i64| match mode {
            GL_REPEAT => Some(i.rem_euclid(n)),
            GL_CLAMP_TO_EDGE | GL_MIRRORED_REPEAT => Some(i.clamp(0, n - 1)),
            _ => (0..n).contains(&i).then_some(i),
        };
        [(fix(i0), 1.0 - a), (fix(i0 + 1), a)]
    }

    fn ref_texel(img: &TexImage, border: [f64; 4], idx: [Option<i64>; 3]) -> [f64; 4] {
        match idx {
            [Some(i), Some(j), Some(k)] => {
                let t = img.texel(i as usize, j as usize, k as usize).to_le_bytes();
                t.map(|b| b as f64 / 255.0)
            }
            _ => border,
        }
    }

    /// Reference NEAREST/LINEAR lookup in one RGBA image over `dims` axes.
    fn ref_filter(o: &TextureObject, img: &TexImage, c: [f64; 3], dims: usize, linear: bool) -> [f64; 4] {
        let wraps = [o.wrap_s, o.wrap_t, o.wrap_r];
        let sizes = [img.width as i64, img.height as i64, img.depth as i64];
        let border = o.border_color.map(|v| v as f64);
        let mut taps = [[(Some(0), 1.0), (Some(0), 0.0)]; 3];
        for a in 0..dims {
            taps[a] = if linear {
                ref_linear(wraps[a], c[a], sizes[a])
            } else {
                [(ref_nearest(wraps[a], c[a], sizes[a]), 1.0), (Some(0), 0.0)]
            };
        }
        let mut out = [0.0; 4];
        for (i, wi) in taps[0] {
            for (j, wj) in taps[1] {
                for (k, wk) in taps[2] {
                    let t = ref_texel(img, border, [i, j, k]);
                    for ch in 0..4 {
                        out[ch] += wi * wj * wk * t[ch];
                    }
                }
            }
        }
        out
    }

    fn assert_close(got: [f32; 4], want: [f64; 4], tol: f64, what: &str) {
        for ch in 0..4 {
            assert!((got[ch] as f64 - want[ch]).abs() <= tol, "{what}: got {got:?} want {want:?}");
        }
    }

    #[test]
    fn nearest_and_bilinear_match_reference_for_every_wrap() {
        let mut seed = 3;
        let img = random_image(5, 3, 1, &mut seed);
        let coords: Vec<f32> = (-30..=45).map(|k| k as f32 / 13.0 - 0.01).collect();
        for &ws in &WRAPS {
            for &wt in &WRAPS {
                for linear in [false, true] {
                    let mut o = object(GL_TEXTURE_2D, img.clone(), if linear { GL_LINEAR } else { GL_NEAREST });
                    (o.wrap_s, o.wrap_t) = (ws, wt);
                    o.border_color = [0.25, 0.5, 0.75, 1.0];
                    for &s in &coords {
                        for &t in coords.iter().step_by(7) {
                            let got = sample_2d(&o, s, t, 0.0);
                            let want = ref_filter(&o, &img, [s as f64, t as f64, 0.0], 2, linear);
                            assert_close(
                                got,
                                want,
                                1e-5,
                                &format!("wrap {ws:#x}/{wt:#x} linear {linear} at ({s}, {t})"),
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn one_and_three_dimensional_lookups() {
        let mut seed = 11;
        let img3 = random_image(3, 2, 4, &mut seed);
        let img1 = random_image(7, 1, 1, &mut seed);
        for &w in &WRAPS {
            for linear in [false, true] {
                let f = if linear { GL_LINEAR } else { GL_NEAREST };
                let mut o3 = object(GL_TEXTURE_3D, img3.clone(), f);
                (o3.wrap_s, o3.wrap_t, o3.wrap_r) = (w, GL_REPEAT, w);
                let mut o1 = object(GL_TEXTURE_1D, img1.clone(), f);
                o1.wrap_s = w;
                for k in -12..=20 {
                    let s = k as f32 * 0.093;
                    let c = [s, 1.0 - s, s * 1.7];
                    let want = ref_filter(&o3, &img3, c.map(|v| v as f64), 3, linear);
                    assert_close(sample_3d(&o3, c[0], c[1], c[2], 0.0), want, 1e-5, "3D");
                    assert_close(sample(&o3, c, 0.0), want, 1e-5, "3D via sample");
                    let want = ref_filter(&o1, &img1, [s as f64, 0.0, 0.0], 1, linear);
                    assert_close(sample_1d(&o1, s, 0.0), want, 1e-5, "1D");
                }
            }
        }
    }

    #[test]
    fn edges_of_each_wrap_mode() {
        // 4x1 texels with R = 0, 1/3, 2/3, 1 (as bytes 0, 85, 170, 255); red border.
        let data = [0u8, 85, 170, 255].map(|r| u32::from_le_bytes([r, 0, 0, 255])).to_vec();
        let mut o = object(GL_TEXTURE_2D, image(4, 1, 1, GL_RGBA8, data), GL_NEAREST);
        o.border_color = [1.0, 0.0, 0.0, 1.0];
        o.wrap_t = GL_CLAMP_TO_EDGE;
        let r = |o: &TextureObject, s: f32| (sample_2d(o, s, 0.5, 0.0)[0] * 255.0).round() as i32;
        let g = |o: &TextureObject, s: f32| sample_2d(o, s, 0.5, 0.0)[1];
        o.wrap_s = GL_REPEAT;
        assert_eq!([r(&o, 0.0), r(&o, 0.999), r(&o, 1.0), r(&o, -0.01), r(&o, -1e-9)], [0, 255, 0, 255, 255]);
        o.wrap_s = GL_CLAMP;
        assert_eq!([r(&o, -5.0), r(&o, 1.0), r(&o, 7.0)], [0, 255, 255]);
        o.wrap_s = GL_MIRRORED_REPEAT;
        // floor(s) odd mirrors: s = 1.1 -> 0.9 -> texel 3; s = -0.1 -> 0.1 -> texel 0.
        assert_eq!([r(&o, 1.1), r(&o, -0.1), r(&o, 2.1), r(&o, -1.1)], [255, 0, 0, 255]);
        o.wrap_s = GL_CLAMP_TO_BORDER;
        assert_eq!([r(&o, -0.2), r(&o, 1.2), r(&o, 0.1)], [255, 255, 0]);
        assert_eq!(g(&o, -0.2), 0.0);
        // H18 (d), LINEAR at s = 1: CLAMP half border, CLAMP_TO_EDGE none, CLAMP_TO_BORDER all
        // border from 1 + 1/2N on. Texel 3 is (255, 0, 0, 255); use the alpha of a border with
        // alpha 0 to see the share.
        o.min_filter = GL_LINEAR;
        o.mag_filter = GL_LINEAR;
        o.border_color = [1.0, 0.0, 0.0, 0.0];
        let a = |o: &TextureObject, s: f32| sample_2d(o, s, 0.5, 0.0)[3];
        o.wrap_s = GL_CLAMP;
        assert_eq!(a(&o, 1.0), 0.5);
        o.wrap_s = GL_CLAMP_TO_EDGE;
        assert_eq!(a(&o, 1.0), 1.0);
        assert_eq!(a(&o, 100.0), 1.0);
        o.wrap_s = GL_CLAMP_TO_BORDER;
        assert_eq!(a(&o, 1.0), 0.5);
        assert_eq!(a(&o, 1.0 + 1.0 / 8.0), 0.0);
        assert_eq!(a(&o, 1e9), 0.0);
    }

    #[test]
    fn h18_repeat_precision_and_mirror() {
        let data = (0..256u32).map(|i| u32::from_le_bytes([i as u8, 255 - i as u8, 0, 255])).collect();
        let mut o = object(GL_TEXTURE_2D, image(256, 1, 1, GL_RGBA8, data), GL_NEAREST);
        for m in 0..=16 {
            for i in 0..256 {
                let s = (2f64.powi(m) + (i as f64 + 0.5) / 256.0) as f32;
                let want = (256.0 * (s as f64 - (s as f64).floor())).floor() as i32;
                let got = (sample_2d(&o, s, 0.5, 0.0)[0] * 255.0).round() as i32;
                assert_eq!(got, want, "m {m} i {i}");
                if m <= 14 {
                    assert_eq!(got, i, "m {m}");
                }
            }
        }
        o.wrap_s = GL_MIRRORED_REPEAT;
        let texel = |o: &TextureObject, s: f32| (sample_2d(o, s, 0.5, 0.0)[0] * 255.0).round() as i32;
        assert_eq!(texel(&o, -0.2519), 64);
        assert_eq!(texel(&o, -0.2480), 63);
        assert_eq!(texel(&o, 1.25 - 1.0 / 1024.0), 192);
    }

    #[test]
    fn huge_and_non_finite_coordinates_do_not_panic() {
        let mut seed = 5;
        let img = random_image(5, 4, 1, &mut seed);
        let weird =
            [16777216.0, -16777216.0, 1e30, -1e30, f32::MAX, f32::MIN, f32::NAN, f32::INFINITY, -f32::INFINITY, 1e-45];
        for &w in &WRAPS {
            for f in [GL_NEAREST, GL_LINEAR] {
                let mut o = object(GL_TEXTURE_2D, img.clone(), f);
                (o.wrap_s, o.wrap_t) = (w, w);
                for &s in &weird {
                    for &t in &weird {
                        let c = sample_2d(&o, s, t, 0.0);
                        assert!(c.iter().all(|v| (0.0..=1.0).contains(v)), "{w:#x} {s} {t}: {c:?}");
                    }
                }
                // 2^24 is an integer: REPEAT reads texel 0 exactly.
                if w == GL_REPEAT && f == GL_NEAREST {
                    let want = ref_filter(&o, &img, [0.0, 0.0, 0.0], 2, false);
                    assert_close(sample_2d(&o, 16777216.0, -16777216.0, 0.0), want, 1e-6, "2^24");
                }
            }
        }
        let mut o = object(GL_TEXTURE_2D, img, GL_LINEAR_MIPMAP_LINEAR);
        o.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        for l in [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30] {
            let _ = sample_2d(&o, 0.5, 0.5, l);
        }
        let _ = sample_cube(&TextureObject::new(GL_TEXTURE_CUBE_MAP), 0.0, 0.0, 0.0, 0.0);
    }

    /// A 256x256 texture with levels 0..8, level k solid R = 30k.
    fn h19_texture() -> TextureObject {
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        for k in 0..=8 {
            let n = 256 >> k;
            let word = u32::from_le_bytes([30 * k as u8, 0, 0, 255]);
            o.set_image(0, k, Some(image(n, n, 1, GL_RGBA8, vec![word; (n * n) as usize])));
        }
        o
    }

    fn red(c: [f32; 4]) -> f32 {
        c[0] * 255.0
    }

    #[test]
    fn h19_level_selection() {
        let mut o = h19_texture();
        o.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        o.mag_filter = GL_NEAREST;
        assert!(o.is_complete());
        for (lam, level) in [
            (0.0, 0),
            (1.0, 1),
            (2.0, 2),
            (3.0, 3),
            (0.45, 0),
            (0.55, 1),
            (1.45, 1),
            (1.55, 2),
            (2.45, 2),
            (2.55, 3),
            (20.0, 8),
        ] {
            assert_eq!(red(sample_2d(&o, 0.5, 0.5, lam)).round(), 30.0 * level as f32, "λ {lam}");
        }
        // (c) LINEAR_MIPMAP_LINEAR at 1.25: 0.75 c1 + 0.25 c2.
        o.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!((red(sample_2d(&o, 0.3, 0.7, 1.25)) - (0.75 * 30.0 + 0.25 * 60.0)).abs() < 1e-3);
        assert!((red(sample_2d(&o, 0.3, 0.7, 9.5)) - 240.0).abs() < 1e-3, "beyond q");
        // (d) the switch c.
        o.mag_filter = GL_LINEAR;
        o.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        assert_eq!(mag_min_switch(&o), 0.5);
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, 0.3)), 0.0);
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, 0.5)), 0.0, "λ = c magnifies");
        assert!(select_levels(&o, 0, 0.5).2, "magnified with LINEAR");
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, 0.51)).round(), 30.0);
        o.min_filter = GL_NEAREST_MIPMAP_LINEAR;
        assert_eq!(mag_min_switch(&o), 0.5);
        for f in [GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST, GL_LINEAR] {
            o.min_filter = f;
            assert_eq!(mag_min_switch(&o), 0.0, "{f:#x}");
        }
        o.mag_filter = GL_NEAREST;
        o.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!((red(sample_2d(&o, 0.5, 0.5, 0.3)) - 0.3 * 30.0).abs() < 1e-3);
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, -0.3)), 0.0);
    }

    #[test]
    fn constant_level_selection_is_select_at_every_lambda() {
        let mut o = h19_texture();
        let filters = [
            GL_NEAREST,
            GL_LINEAR,
            GL_NEAREST_MIPMAP_NEAREST,
            GL_LINEAR_MIPMAP_NEAREST,
            GL_NEAREST_MIPMAP_LINEAR,
            GL_LINEAR_MIPMAP_LINEAR,
        ];
        for (base, min_lod, max_lod) in [(0, -1000.0, 1000.0), (2, 1.5, 2.5)] {
            (o.base_level, o.min_lod, o.max_lod) = (base, min_lod, max_lod);
            for min in filters {
                for mag in [GL_NEAREST, GL_LINEAR] {
                    (o.min_filter, o.mag_filter) = (min, mag);
                    let sel = LevelSelect::new(&o, 0);
                    let unmipped = min == GL_NEAREST || min == GL_LINEAR;
                    assert_eq!(sel.constant().is_some(), unmipped && (min == GL_LINEAR) == (mag == GL_LINEAR));
                    for lam in [f32::NAN, f32::NEG_INFINITY, -3.0, -0.0, 0.0, 0.25, 0.5, 0.75, 1.0, 7.5, f32::INFINITY]
                    {
                        let got = sel.select(lam);
                        assert_eq!(format!("{got:?}"), format!("{:?}", select_levels(&o, 0, lam)));
                        if let Some(c) = sel.constant() {
                            assert_eq!(format!("{got:?}"), format!("{c:?}"), "min {min:#x} mag {mag:#x} λ {lam}");
                        }
                    }
                }
            }
        }
    }

    /// The vector log2 against libm: within 1 ulp on every 1021st positive normal f32, exact
    /// at powers of two, libm's value on zero, subnormals, negatives, infinities and NaN.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn log2_8_is_close_to_libm() {
        use std::arch::x86_64::*;
        if !std::is_x86_feature_detected!("avx2") {
            return;
        }
        let run = |xs: [f32; 8]| {
            let mut out = [0f32; 8];
            // SAFETY: AVX2 checked above; 8 lanes to and from arrays of 8.
            unsafe { _mm256_storeu_ps(out.as_mut_ptr(), log2_8_avx2(_mm256_loadu_ps(xs.as_ptr()))) };
            out
        };
        let mut worst = 0u32;
        let normals: Vec<f32> = (0x0080_0000u32..0x7F80_0000).step_by(1021).map(f32::from_bits).collect();
        for chunk in normals.chunks_exact(8) {
            let xs: [f32; 8] = chunk.try_into().unwrap();
            let got = run(xs);
            for k in 0..8 {
                let want = xs[k].log2();
                let ulps = (got[k].to_bits() as i64 - want.to_bits() as i64).unsigned_abs() as u32;
                // Near x = 1 both are tiny; compare there in absolute terms.
                if (got[k] - want).abs() > 1e-7 {
                    worst = worst.max(ulps);
                }
            }
        }
        assert!(worst <= 1, "worst {worst} ulp");
        for e in -126..128 {
            let x = 2f32.powi(e);
            assert_eq!(run([x; 8])[0], e as f32, "2^{e}");
        }
        let specials =
            [0.0, -0.0, f32::from_bits(1), f32::from_bits(0x007F_FFFF), -1.0, f32::INFINITY, f32::NAN, -f32::INFINITY];
        let got = run(specials);
        for k in 0..8 {
            let want = specials[k].log2();
            assert!(got[k] == want || got[k].is_nan() && want.is_nan(), "{} -> {} vs {}", specials[k], got[k], want);
        }
    }

    /// The 16-lane AVX2 selection against `select`, lane by lane, on λ around every switch
    /// and level boundary, infinities and NaN, for both MIPMAP_LINEAR filters, both
    /// magnification filters and clamped LOD ranges.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn select16_matches_select() {
        if !std::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut o = h19_texture();
        let mut lams: Vec<f32> = vec![f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 0.0, 1e-30, -1e-30];
        for k in -8..=40 {
            let x = k as f32 * 0.25;
            lams.extend([x, f32::from_bits(x.to_bits().wrapping_add(1)), f32::from_bits(x.to_bits().wrapping_sub(1))]);
        }
        for i in 0..200 {
            lams.push((i as f32 * 0.618_034).fract() * 12.0 - 2.0);
        }
        let mut checked = 0;
        for (base, min_lod, max_lod) in [(0, -1000.0, 1000.0), (1, -1000.0, 1000.0), (2, 1.5, 2.5), (0, 0.25, 0.75)] {
            (o.base_level, o.min_lod, o.max_lod) = (base, min_lod, max_lod);
            for min in [GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR] {
                for mag in [GL_NEAREST, GL_LINEAR] {
                    (o.min_filter, o.mag_filter) = (min, mag);
                    let sel = LevelSelect::new(&o, 0);
                    assert!(sel.vector());
                    for chunk in lams.chunks(16) {
                        let mut lam = [0f32; 16];
                        lam[..chunk.len()].copy_from_slice(chunk);
                        let (mut l0, mut w) = ([0i32; 16], [0u32; 16]);
                        // SAFETY: AVX2 checked above.
                        let linear = unsafe { sel.select16_avx2(&lam, &mut l0, &mut w) };
                        for k in 0..16 {
                            let (levels, n, lin) = sel.select(lam[k]);
                            let want_w = if n == 2 { (levels[1].1 * 256.0) as u32 } else { 0 };
                            let what = format!("min {min:#x} mag {mag:#x} base {base} λ {}", lam[k]);
                            assert_eq!(l0[k], levels[0].0, "{what}");
                            assert_eq!(w[k], want_w, "{what}");
                            assert_eq!(linear >> k & 1 != 0, lin, "{what}");
                            if n == 2 {
                                assert_eq!(levels[1].0, levels[0].0 + 1);
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 5000);
        o.min_lod = f32::NAN;
        assert!(!LevelSelect::new(&o, 0).vector());
        (o.min_lod, o.min_filter) = (-1000.0, GL_LINEAR_MIPMAP_NEAREST);
        assert!(!LevelSelect::new(&o, 0).vector());
    }

    #[test]
    fn h19_lod_clamps_and_bias() {
        let mut o = h19_texture();
        (o.base_level, o.max_level, o.min_lod, o.max_lod, o.lod_bias) = (2, 4, 1.5, 2.5, 1.0);
        o.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        o.mag_filter = GL_NEAREST;
        // λ = 0 + 1 -> clamped to 1.5 -> level 2 + ceil(2) - 1 = 3.
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, 0.0)).round(), 90.0);
        // λ = 6 -> 2.5 = q - base + 1/2 -> level 4 (q = min(2 + 6, 4)).
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, 5.0)).round(), 120.0);
        o.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!((red(sample_2d(&o, 0.5, 0.5, -10.0)) - (0.5 * 90.0 + 0.5 * 120.0)).abs() < 1e-3);
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, 5.0)).round(), 120.0);
        // Magnification uses the base level.
        o.min_lod = -1000.0;
        assert_eq!(red(sample_2d(&o, 0.5, 0.5, -5.0)).round(), 60.0);
    }

    #[test]
    fn trilinear_matches_reference() {
        let mut seed = 9;
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        let imgs: Vec<TexImage> = (0..4).map(|k| random_image(8 >> k, 8 >> k, 1, &mut seed)).collect();
        for (k, img) in imgs.iter().enumerate() {
            o.set_image(0, k as i32, Some(img.clone()));
        }
        o.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        o.mag_filter = GL_LINEAR;
        for &lam in &[0.1f32, 0.9, 1.25, 1.5, 2.75, 3.0, 4.0] {
            for k in 0..9 {
                let (s, t) = (k as f32 * 0.137 - 0.2, 1.1 - k as f32 * 0.11);
                let (d1, fr) = (lam.floor() as usize, lam as f64 - lam.floor() as f64);
                let want = if d1 >= 3 {
                    ref_filter(&o, &imgs[3], [s as f64, t as f64, 0.0], 2, true)
                } else {
                    let a = ref_filter(&o, &imgs[d1], [s as f64, t as f64, 0.0], 2, true);
                    let b = ref_filter(&o, &imgs[d1 + 1], [s as f64, t as f64, 0.0], 2, true);
                    [0, 1, 2, 3].map(|c| (1.0 - fr) * a[c] + fr * b[c])
                };
                assert_close(sample_2d(&o, s, t, lam), want, 1e-5, &format!("λ {lam} ({s}, {t})"));
            }
        }
    }

    #[test]
    fn lambda_is_log2_rho() {
        assert_eq!(lambda(2.0, 0.0, 0.0, 2.0), 1.0);
        assert_eq!(lambda(3.0, 4.0, 0.0, 1.0), 5f32.log2());
        assert_eq!(lambda(0.0, 1.0, 0.0, 8.0), 3.0);
        assert_eq!(lambda(0.0, 0.0, 0.0, 0.0), f32::NEG_INFINITY);
        assert_eq!(lambda_3d([0.0, 0.0, 4.0], [1.0, 0.0, 0.0]), 2.0);
    }

    #[test]
    fn cube_faces_per_table() {
        // (direction, face, sc, tc, ma) from table 3.19.
        let cases = [
            ([1.0, 0.2, -0.4], 0, 0.4, -0.2, 1.0),
            ([-2.0, 0.5, 0.4], 1, 0.4, -0.5, 2.0),
            ([0.3, 1.0, -0.6], 2, 0.3, -0.6, 1.0),
            ([0.3, -1.0, -0.6], 3, 0.3, 0.6, 1.0),
            ([0.3, -0.2, 4.0], 4, 0.3, 0.2, 4.0),
            ([0.3, -0.2, -1.0], 5, -0.3, 0.2, 1.0),
        ];
        for (d, face, sc, tc, ma) in cases {
            let (f, s, t) = cube_face_coords(d[0], d[1], d[2]);
            assert_eq!(f, face, "{d:?}");
            assert!((s as f64 - (sc / ma + 1.0) / 2.0).abs() < 1e-6 && (t as f64 - (tc / ma + 1.0) / 2.0).abs() < 1e-6);
        }
        let mut o = TextureObject::new(GL_TEXTURE_CUBE_MAP);
        o.min_filter = GL_NEAREST;
        for f in 0..6 {
            o.set_image(
                f,
                0,
                Some(image(2, 2, 1, GL_LUMINANCE8, vec![u32::from_le_bytes([40 * f as u8, 0, 0, 255]); 4])),
            );
        }
        assert!(o.is_complete());
        let l = 120.0 / 255.0;
        assert_close(sample(&o, [0.1, -3.0, 0.2], 0.0), [l, l, l, 1.0], 1e-6, "face -Y");
    }

    #[test]
    fn depth_textures_and_comparison() {
        let data = [0.25f32, 0.75].map(f32::to_bits).to_vec();
        let mut o = object(GL_TEXTURE_2D, image(2, 1, 1, GL_DEPTH_COMPONENT24, data), GL_NEAREST);
        o.wrap_s = GL_CLAMP_TO_EDGE;
        assert_eq!(sample(&o, [0.75, 0.5, 0.1], 0.0), [0.75, 0.75, 0.75, 1.0], "no compare: the depth");
        o.compare_mode = GL_COMPARE_R_TO_TEXTURE;
        assert_eq!(sample(&o, [0.25, 0.5, 0.5], 0.0), [0.0, 0.0, 0.0, 1.0], "0.5 <= 0.25 fails");
        assert_eq!(sample(&o, [0.75, 0.5, 0.5], 0.0), [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(sample(&o, [0.75, 0.5, 3.0], 0.0)[0], 0.0, "R clamps to 1 > 0.75");
        o.compare_func = GL_GEQUAL;
        assert_eq!(sample(&o, [0.25, 0.5, 0.5], 0.0)[0], 1.0);
        for (func, want) in
            [(GL_LESS, 0.0), (GL_GREATER, 1.0), (GL_EQUAL, 0.0), (GL_NOTEQUAL, 1.0), (GL_ALWAYS, 1.0), (GL_NEVER, 0.0)]
        {
            o.compare_func = func;
            assert_eq!(sample(&o, [0.25, 0.5, 0.5], 0.0)[0], want, "{func:#x}");
        }
        // LINEAR filters the comparison results (PCF): halfway between pass and fail.
        o.compare_func = GL_LEQUAL;
        o.mag_filter = GL_LINEAR;
        assert_eq!(sample(&o, [0.5, 0.5, 0.5], 0.0)[0], 0.5);
        o.depth_texture_mode = GL_INTENSITY;
        assert_eq!(sample(&o, [0.5, 0.5, 0.5], 0.0), [0.5; 4]);
        o.depth_texture_mode = GL_ALPHA;
        assert_eq!(sample(&o, [0.5, 0.5, 0.5], 0.0), [0.0, 0.0, 0.0, 0.5]);
        assert_eq!(o.env_base(), Some(Base::Alpha));
    }

    #[test]
    fn swizzle_follows_the_expansion_and_takes_the_border() {
        // LUMINANCE_ALPHA (L 0.4, A 0.8) expands to (L, L, L, A), then each output takes the
        // named component; the border color (CLAMP_TO_BORDER, s < 0) is swizzled the same way.
        let word = u32::from_le_bytes([102, 0, 0, 204]);
        let mut o = object(GL_TEXTURE_2D, image(1, 1, 1, GL_LUMINANCE8_ALPHA8, vec![word]), GL_NEAREST);
        let (l, a) = (102.0 / 255.0, 204.0 / 255.0);
        assert!(crate::texture::fast::eligible(&o), "identity: the fast sampler's");
        o.swizzle = [GL_ALPHA, GL_ZERO, GL_ONE, GL_RED];
        assert!(!crate::texture::fast::eligible(&o), "swizzled: the general sampler");
        assert_eq!(sample_2d(&o, 0.5, 0.5, 0.0), [a, 0.0, 1.0, l]);
        (o.wrap_s, o.border_color) = (GL_CLAMP_TO_BORDER, [0.5, 0.25, 1.0, 0.75]);
        assert_eq!(sample_2d(&o, -1.0, 0.5, 0.0), [0.75, 0.0, 1.0, 0.5]);
        assert_eq!(swizzle([GL_BLUE, GL_GREEN, GL_RED, GL_ALPHA], [0.1, 0.2, 0.3, 0.4]), [0.3, 0.2, 0.1, 0.4]);
    }

    #[test]
    fn srgb_texels_decode_before_filtering() {
        let t = &*format::SRGB_TO_LINEAR;
        let data = vec![u32::from_le_bytes([0, 50, 255, 0]), u32::from_le_bytes([255, 200, 255, 255])];
        let mut o = object(GL_TEXTURE_2D, image(2, 1, 1, GL_SRGB8_ALPHA8_EXT, data.clone()), GL_LINEAR);
        o.wrap_s = GL_CLAMP_TO_EDGE;
        // s = 0.5: half of each texel.
        let c = sample_2d(&o, 0.5, 0.5, 0.0);
        let want = [(t[0] + t[255]) / 2.0, (t[50] + t[200]) / 2.0, 1.0, 0.5];
        for k in 0..4 {
            assert!((c[k] - want[k]).abs() < 1e-6, "{k}: {c:?} {want:?}");
        }
        assert!(!crate::texture::fast::eligible(&o), "sRGB takes the general sampler");
        // The border color is not decoded.
        o.wrap_s = GL_CLAMP_TO_BORDER;
        o.border_color = [0.5, 0.25, 0.0, 1.0];
        let c = sample_2d(&o, -4.0, 0.5, 0.0);
        assert_eq!(c, [0.5, 0.25, 0.0, 1.0]);
        // A linear texture of the same bytes is not decoded.
        let l = object(GL_TEXTURE_2D, image(2, 1, 1, GL_RGBA8, data), GL_NEAREST);
        assert_eq!(sample_2d(&l, 0.25, 0.5, 0.0), [0.0, 50.0 / 255.0, 1.0, 0.0]);
    }

    #[test]
    fn border_color_follows_the_base() {
        let mut o = object(GL_TEXTURE_2D, image(1, 1, 1, GL_LUMINANCE, vec![0]), GL_NEAREST);
        (o.wrap_s, o.border_color) = (GL_CLAMP_TO_BORDER, [0.5, 0.25, 1.0, 0.0]);
        assert_eq!(sample_2d(&o, -1.0, 0.5, 0.0), [0.5, 0.5, 0.5, 1.0]);
        let mut o = object(GL_TEXTURE_2D, image(1, 1, 1, GL_ALPHA8, vec![0]), GL_NEAREST);
        (o.wrap_s, o.border_color) = (GL_CLAMP_TO_BORDER, [0.5, 0.25, 1.0, 0.75]);
        assert_eq!(sample_2d(&o, -1.0, 0.5, 0.0), [0.0, 0.0, 0.0, 0.75]);
        let mut o = object(GL_TEXTURE_2D, image(1, 1, 1, GL_INTENSITY, vec![0]), GL_NEAREST);
        (o.wrap_s, o.border_color) = (GL_CLAMP_TO_BORDER, [0.5, 0.25, 1.0, 0.75]);
        assert_eq!(sample_2d(&o, -1.0, 0.5, 0.0), [0.5; 4]);
    }
}

#[cfg(test)]
mod aniso_tests {
    use super::*;

    #[test]
    fn probe_count_follows_the_ratio_of_the_axes() {
        // Pmax / Pmin = sqrt(rx / ry) (the squares are given).
        assert_eq!(probe_count(64.0, 1.0, 16.0), 8);
        assert_eq!(probe_count(1.0, 64.0, 16.0), 8);
        assert_eq!(probe_count(65.0, 1.0, 16.0), 9, "ceil");
        assert_eq!(probe_count(64.0, 1.0, 4.0), 4, "capped by max anisotropy");
        assert_eq!(probe_count(64.0, 1.0, 2.5), 2, "a fractional maximum is floored");
        assert_eq!(probe_count(4.0, 4.0, 16.0), 1, "isotropic");
        assert_eq!(probe_count(9.0, 0.0, 16.0), 16, "zero minor axis: the maximum");
        assert_eq!(probe_count(0.0, 0.0, 16.0), 1, "no footprint");
        assert_eq!(probe_count(f32::NAN, 1.0, 16.0), 1);
        assert_eq!(probe_count(f32::INFINITY, 1.0, 16.0), 16);
        assert_eq!(probe_count(1e6, 1.0, 1000.0), MAX_PROBES, "never above 16");
    }

    #[test]
    fn active_only_for_filtering_2d_like_textures() {
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        assert!(!anisotropic(&o), "max anisotropy 1");
        o.max_anisotropy = 2.0;
        assert!(anisotropic(&o));
        o.min_filter = GL_NEAREST;
        assert!(!anisotropic(&o), "NEAREST keeps its one texel");
        let mut c = TextureObject::new(GL_TEXTURE_CUBE_MAP);
        c.max_anisotropy = 16.0;
        assert!(!anisotropic(&c));
    }

    #[test]
    fn sample_aniso_averages_probes_along_the_axis() {
        // A 4 x 1 texture of 0, 255, 0, 255 (red), NEAREST magnification at λ = -1: probes at
        // s = 0.5 + k * 0.5 for k = -3/8, -1/8, 1/8, 3/8 hit texels 1, 1, 2, 2: mean 0.5.
        use crate::texture::format::base_format;
        let img = TexImage {
            width: 4,
            height: 1,
            depth: 1,
            border: 0,
            internal_format: GL_RGBA8,
            base: base_format(GL_RGBA8).unwrap(),
            data: vec![0xFF00_0000, 0xFF00_00FF, 0xFF00_0000, 0xFF00_00FF],
            blocks: Vec::new(),
            stencil: None,
            srgb: false,
        };
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        o.set_image(0, 0, Some(img));
        o.min_filter = GL_LINEAR;
        o.mag_filter = GL_NEAREST;
        o.max_anisotropy = 4.0;
        let c = sample_aniso(&o, [0.5, 0.5, 0.0], -1.0, 4, [0.5, 0.0]);
        assert_eq!(c[0], 0.5);
        assert_eq!(sample_aniso(&o, [0.3, 0.5, 0.0], -1.0, 1, [0.5, 0.0]), sample(&o, [0.3, 0.5, 0.0], -1.0));
    }
}
