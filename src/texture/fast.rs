//! The fast sampler for the common case: a 2D texture with a color base (stored RGBA8, see
//! [`format`](super::format)), wrap modes REPEAT (power-of-two sizes) or CLAMP_TO_EDGE on
//! both axes, no depth comparison, any filter. The caller (the fragment texture stage)
//! computes λ once per 2x2 quad and picks the levels with `select_levels`, exactly as the
//! general sampler does; this module only replaces the per-texel work: wrap, fetch and filter
//! in integers, on the four stored bytes at once.
//!
//! Numeric choices (those of llvmpipe's AoS sampler for 8-bit formats, which is what OSMesa
//! output is compared against):
//! - LINEAR: the texel coordinate is formed in fixed point with 8 fractional bits,
//!   u = round(s * width * 256) - 128 (round to nearest, ties to even), i0 = u >> 8,
//!   i1 = i0 + 1, weight of i1 = (u & 255) / 256. 8 bits because every product of a weight
//!   with a byte then fits a 16-bit lane, so one u64 multiply filters all four components
//!   (see `lerp`); 1/256 texel is below what an RGBA8 framebuffer can show.
//! - Each 1D interpolation is a + floor(((b - a) * w + 128) / 256), the rounded 8.8 product
//!   llvmpipe gets from pmulhrsw, computed as (a * (256 - w) + b * w + 128) >> 8 (the same
//!   value, never negative, at most 255 * 256 + 128 < 2^16). Bilinear
//!   is two interpolations along s then one along t; trilinear interpolates the two levels'
//!   results with w = trunc(frac(λ) * 256). A bilinear result is within 3/255 of the exact f32
//!   filter of the general sampler (1/512 texel of weight rounding and one rounding per
//!   interpolation).
//! - Coordinates are f32 (s * width * 256 is exact for power-of-two widths). REPEAT reduces s
//!   to frac(s) first so the fixed-point value stays below 2^21 for any s; CLAMP_TO_EDGE
//!   clamps s to [-1, 2] first, which selects the same texels. NaN coordinates give some texel.
//! - NEAREST: i = floor(s * width) after the same reductions: identical to the general
//!   sampler for power-of-two widths (and to within f32 rounding of s * width otherwise).

use super::format::Base;
use super::object::{TexImage, TextureObject};
use crate::gl::*;

/// Whether the fast sampler can stand in for the general one on `obj`.
pub fn eligible(obj: &TextureObject) -> bool {
    let Some(img) = obj.image(0, obj.base_level) else { return false };
    let pot = |n: i32| n > 0 && n & (n - 1) == 0;
    let wrap_ok = |mode: GLenum, n: i32| mode == GL_CLAMP_TO_EDGE || (mode == GL_REPEAT && pot(n));
    // A swizzled texture takes the general sampler (which applies it), so the fast one
    // stays as it was.
    obj.target == GL_TEXTURE_2D
        && obj.swizzle == super::object::SWIZZLE_IDENTITY
        && img.base != Base::Depth
        // sRGB textures decode each texel before filtering (EXT_texture_sRGB): the general
        // sampler does that, so this integer path stays as it was for every other texture.
        && !img.srgb
        && img.width <= super::object::MAX_TEXTURE_SIZE
        && img.height <= super::object::MAX_TEXTURE_SIZE
        && wrap_ok(obj.wrap_s, img.width)
        && wrap_ok(obj.wrap_t, img.height)
}

/// The mean of `n` (1..=16) stored words, per component rounded to nearest
/// ((sum + n/2) / n, sums at most 16 * 255 in a 16-bit lane): an anisotropic lookup's
/// probes ([`super::sample::probe_count`]) averaged as the general sampler averages them.
#[inline(always)]
pub fn mean_words(sum: u64, n: u32) -> u32 {
    let n = n.max(1) as u64;
    let half = n / 2;
    let lanes = (0..4).fold(0u64, |m, k| m | (((sum >> (16 * k) & 0xFFFF) + half) / n) << (16 * k));
    pack(lanes)
}

/// A stored word's four bytes in 16-bit lanes, to sum probes for [`mean_words`].
#[inline(always)]
pub fn spread_word(w: u32) -> u64 {
    spread(w)
}

/// One image prepared for fast lookups.
#[derive(Clone, Copy)]
pub struct Level<'a> {
    data: &'a [u32],
    w: i32,
    h: i32,
    /// width and height as f32, and times 256 (the LINEAR fixed-point scale).
    wf: f32,
    hf: f32,
    ws: f32,
    hs: f32,
    repeat_s: bool,
    repeat_t: bool,
    /// `data` holds all w * h texels (every stored image does): the gathering sampler
    /// ([`avx2`]) may then index it without bounds checks.
    full: bool,
}

impl<'a> Level<'a> {
    /// `img` must be non-empty with `data.len() == width * height` (every stored 2D image is).
    pub fn new(obj: &TextureObject, img: &'a TexImage) -> Level<'a> {
        let (w, h) = (img.width.max(1), img.height.max(1));
        let n = w as usize * h as usize;
        Level {
            full: img.data.len() >= n,
            data: &img.data[..n.min(img.data.len())],
            w,
            h,
            wf: w as f32,
            hf: h as f32,
            ws: (w * 256) as f32,
            hs: (h * 256) as f32,
            repeat_s: obj.wrap_s == GL_REPEAT,
            repeat_t: obj.wrap_t == GL_REPEAT,
        }
    }

    #[inline(always)]
    fn texel(&self, i: i32, j: i32) -> u32 {
        // i in 0..w and j in 0..h by construction; a short `data` (never stored) reads 0.
        self.data.get((j * self.w + i) as usize).copied().unwrap_or(0)
    }

    /// NEAREST (3.8.8) at (s, t): the stored texel word.
    #[inline(always)]
    pub fn nearest(&self, s: f32, t: f32) -> u32 {
        let i = nearest_index(s, self.wf, self.w, self.repeat_s);
        let j = nearest_index(t, self.hf, self.h, self.repeat_t);
        self.texel(i, j)
    }

    /// LINEAR (3.8.8) at (s, t) with 8-bit weights: the filtered stored word.
    #[inline(always)]
    pub fn bilinear(&self, s: f32, t: f32) -> u32 {
        let (i0, i1, a) = linear_taps(s, self.ws, self.w, self.repeat_s);
        let (j0, j1, b) = linear_taps(t, self.hs, self.h, self.repeat_t);
        let top = lerp(spread(self.texel(i0, j0)), spread(self.texel(i1, j0)), a);
        let bottom = lerp(spread(self.texel(i0, j1)), spread(self.texel(i1, j1)), a);
        pack(lerp(top, bottom, b))
    }

    #[inline(always)]
    pub fn filter(&self, s: f32, t: f32, linear: bool) -> u32 {
        if linear {
            self.bilinear(s, t)
        } else {
            self.nearest(s, t)
        }
    }
}

/// Interpolate two stored words with weight `w` (0..=256) on the second.
#[inline(always)]
pub fn lerp_words(a: u32, b: u32, w: u32) -> u32 {
    pack(lerp(spread(a), spread(b), w as u64))
}

/// 2^23 + 2^22: adding and subtracting it rounds an f32 of magnitude below 2^22 to an integer,
/// ties to even (the FPU's rounding), without a libm call on baseline x86-64.
const ROUND_MAGIC: f32 = 12_582_912.0;

/// s - floor(s) in [0, 1] (1 only by rounding of tiny negative s, which REPEAT's mask maps
/// to 0 as it should); 0 for |s| >= 2^23, where every f32 is an integer. NaN stays NaN.
#[inline(always)]
fn fract(s: f32) -> f32 {
    if s.abs() < 8_388_608.0 {
        let t = s as i32;
        s - (t - ((t as f32) > s) as i32) as f32
    } else if s.is_nan() {
        s
    } else {
        0.0
    }
}

#[inline(always)]
fn nearest_index(s: f32, nf: f32, n: i32, repeat: bool) -> i32 {
    if repeat {
        // frac(s) * n < 2^13 is exact for power-of-two n; `as` truncates, which is floor here.
        (fract(s) * nf) as i32 & (n - 1)
    } else {
        // Negative products truncate towards 0 but clamp to 0 anyway. NaN becomes 0.
        ((s.max(-1.0).min(2.0) * nf) as i32).max(0).min(n - 1)
    }
}

/// (i0, i1, weight of i1 in 1/256) for LINEAR along an axis of `n` texels, `ns` = n * 256.
#[inline(always)]
fn linear_taps(s: f32, ns: f32, n: i32, repeat: bool) -> (i32, i32, u64) {
    // |x| <= 2 * 4096 * 256 = 2^21 < 2^22, in range of ROUND_MAGIC.
    let x = if repeat { fract(s) * ns } else { s.max(-1.0).min(2.0) * ns };
    let u = ((x + ROUND_MAGIC) - ROUND_MAGIC) as i32 - 128;
    let i0 = u >> 8;
    let a = (u & 255) as u64;
    if repeat {
        (i0 & (n - 1), (i0 + 1) & (n - 1), a)
    } else {
        (i0.max(0).min(n - 1), (i0 + 1).max(0).min(n - 1), a)
    }
}

const LANES: u64 = 0x00FF_00FF_00FF_00FF;

/// The four bytes of a texel word in four 16-bit lanes (order R, B, G, A).
#[inline(always)]
fn spread(t: u32) -> u64 {
    let t = t as u64;
    (t | t << 24) & LANES
}

/// Inverse of [`spread`] for lanes that hold bytes.
#[inline(always)]
fn pack(y: u64) -> u32 {
    (y | y >> 24) as u32
}

/// 128 in every lane: the rounding term of [`lerp`].
const HALF: u64 = 0x0080_0080_0080_0080;

/// a + floor(((b - a) * w + 128) / 256) per lane, as (a * (256 - w) + b * w + 128) >> 8: each
/// lane's sum is at most 255 * 256 + 128 < 2^16, so lanes never carry into each other.
#[inline(always)]
fn lerp(a: u64, b: u64, w: u64) -> u64 {
    ((a * (256 - w) + b * w + HALF) >> 8) & LANES
}

/// The same sampler eight pixels at a time with AVX2: the taps and weights in 32-bit lanes,
/// the texels gathered, the filter in 16-bit lanes (four pixels' four components per
/// register). Every operation is the scalar one lane by lane, so results are bit-identical
/// (tested below); NaN coordinates, which the scalar `as i32` maps to 0 and the vector
/// conversion to i32::MIN, select the same texels and weights (see [`avx2::filter8_regs`]).
#[cfg(target_arch = "x86_64")]
pub mod avx2 {
    use super::{Level, ROUND_MAGIC};
    use std::arch::x86_64::*;

    /// [`super::fract`] per lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn fract(s: __m256) -> __m256 {
        let abs = _mm256_and_ps(s, _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFF_FFFF)));
        let small = _mm256_cmp_ps::<_CMP_LT_OQ>(abs, _mm256_set1_ps(8_388_608.0));
        let t = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(s));
        // t - 1 is exact for |t| < 2^23, as the scalar integer subtraction.
        let gt = _mm256_cmp_ps::<_CMP_GT_OQ>(t, s);
        let floor = _mm256_sub_ps(t, _mm256_and_ps(gt, _mm256_set1_ps(1.0)));
        let nan = _mm256_and_ps(s, _mm256_cmp_ps::<_CMP_UNORD_Q>(s, s));
        _mm256_blendv_ps(nan, _mm256_sub_ps(s, floor), small)
    }

    /// The coordinate reduced as the scalar sampler does (REPEAT: frac; CLAMP_TO_EDGE: to
    /// [-1, 2], NaN becoming -1 as f32::max does: maxps returns its second operand then).
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn reduce(s: __m256, repeat: bool) -> __m256 {
        if repeat {
            // SAFETY: AVX2 helpers of this module, called with AVX2 (as every caller here).
            unsafe { fract(s) }
        } else {
            _mm256_min_ps(_mm256_max_ps(s, _mm256_set1_ps(-1.0)), _mm256_set1_ps(2.0))
        }
    }

    /// Indices into 0..n: masked (REPEAT, n a power of two) or clamped.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn wrap(i: __m256i, n: i32, repeat: bool) -> __m256i {
        if repeat {
            _mm256_and_si256(i, _mm256_set1_epi32(n - 1))
        } else {
            _mm256_min_epi32(_mm256_max_epi32(i, _mm256_setzero_si256()), _mm256_set1_epi32(n - 1))
        }
    }

    /// [`super::nearest_index`] per lane, from `rs` already reduced ([`reduce`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn nearest_index(rs: __m256, nf: f32, n: i32, repeat: bool) -> __m256i {
        // SAFETY: AVX2 helper of this module, called with AVX2.
        unsafe { wrap(_mm256_cvttps_epi32(_mm256_mul_ps(rs, _mm256_set1_ps(nf))), n, repeat) }
    }

    /// [`super::linear_taps`] per lane: (i0, i1, weight of i1), from `rs` already reduced
    /// ([`reduce`], which does not depend on the level).
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn linear_taps(rs: __m256, ns: f32, n: i32, repeat: bool) -> (__m256i, __m256i, __m256i) {
        let x = _mm256_mul_ps(rs, _mm256_set1_ps(ns));
        // The scalar (x + M) - M, then an exact conversion; cvtps rounds to nearest even
        // (the default MXCSR) to the same integer for |x| < 2^22.
        let magic = _mm256_set1_ps(ROUND_MAGIC);
        let r = _mm256_sub_ps(_mm256_add_ps(x, magic), magic);
        let u = _mm256_sub_epi32(_mm256_cvtps_epi32(r), _mm256_set1_epi32(128));
        let i0 = _mm256_srai_epi32::<8>(u);
        let a = _mm256_and_si256(u, _mm256_set1_epi32(255));
        let i1 = _mm256_add_epi32(i0, _mm256_set1_epi32(1));
        // SAFETY: AVX2 helper of this module, called with AVX2.
        unsafe { (wrap(i0, n, repeat), wrap(i1, n, repeat), a) }
    }

    /// The texels at `idx` of `lvl`. SAFETY (callers): `lvl.full` and every lane of `idx`
    /// is j * w + i with i in 0..w, j in 0..h, so below `lvl.data.len()`.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn gather(lvl: &Level, idx: __m256i) -> __m256i {
        debug_assert!(lvl.full);
        // SAFETY: see above; the scale 4 is the size of a u32 texel.
        unsafe { _mm256_i32gather_epi32::<4>(lvl.data.as_ptr() as *const i32, idx) }
    }

    /// The texel pairs (idx, idx + 1) of eight pixels as [`unpack`] lays out single texels:
    /// ((first, second) of pixels 0, 1 | 4, 5), ((first, second) of pixels 2, 3 | 6, 7), from
    /// two 4-lane 64-bit gathers. SAFETY (callers): `lvl.full` and every lane of `idx` is
    /// j * w + i with i in 0..w - 1, j in 0..h, so idx + 1 < `lvl.data.len()`.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn gather_pairs(lvl: &Level, idx: __m256i) -> ((__m256i, __m256i), (__m256i, __m256i)) {
        debug_assert!(lvl.full);
        let base = lvl.data.as_ptr() as *const i64;
        let z = _mm256_setzero_si256();
        // Lanes (0, 1, 4, 5) and (2, 3, 6, 7) of idx: its 64-bit elements 0, 2 and 1, 3.
        let ia = _mm256_castsi256_si128(_mm256_permute4x64_epi64::<0b10_00>(idx));
        let ib = _mm256_castsi256_si128(_mm256_permute4x64_epi64::<0b11_01>(idx));
        // SAFETY: see above; the scale 4 is the size of a u32 texel (the 8-byte elements
        // are unaligned, which gathers allow).
        let (ga, gb) = unsafe { (_mm256_i32gather_epi64::<4>(base, ia), _mm256_i32gather_epi64::<4>(base, ib)) };
        // Per half (p, p') = [p.first, p.second, p'.first, p'.second] -> [p.first,
        // p'.first, p.second, p'.second], whose low and high 64 bits unpack to the firsts and
        // the seconds.
        let (ga, gb) = (_mm256_shuffle_epi32::<0b11_01_10_00>(ga), _mm256_shuffle_epi32::<0b11_01_10_00>(gb));
        (
            (_mm256_unpacklo_epi8(ga, z), _mm256_unpackhi_epi8(ga, z)),
            (_mm256_unpacklo_epi8(gb, z), _mm256_unpackhi_epi8(gb, z)),
        )
    }

    /// Per 128-bit half, the weights of pixels 0, 1 (`lo`) or 2, 3 (`hi`) repeated over
    /// their four 16-bit component lanes, as `unpack{lo,hi}_epi8` lays the texels out.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn spread_weights(w: __m256i) -> (__m256i, __m256i) {
        // Times 128, the scale `lerp` multiplies by (weights are at most 255, so at most
        // 32640); then the low two bytes of each 32-bit weight.
        let w = _mm256_slli_epi32::<7>(w);
        let lo = _mm256_setr_epi8(
            0, 1, 0, 1, 0, 1, 0, 1, 4, 5, 4, 5, 4, 5, 4, 5, 0, 1, 0, 1, 0, 1, 0, 1, 4, 5, 4, 5, 4, 5, 4, 5,
        );
        let hi = _mm256_setr_epi8(
            8, 9, 8, 9, 8, 9, 8, 9, 12, 13, 12, 13, 12, 13, 12, 13, 8, 9, 8, 9, 8, 9, 8, 9, 12, 13, 12, 13, 12, 13, 12,
            13,
        );
        (_mm256_shuffle_epi8(w, lo), _mm256_shuffle_epi8(w, hi))
    }

    /// [`super::lerp`] on 16-bit lanes, for weights `w128` = 128 w with w in 0..=255:
    /// a + floor(((b - a) w + 128) / 256), which is (a (256 - w) + b w + 128) >> 8 since 256 a
    /// is a multiple of 256, with one multiply: pmulhrsw gives floor((x y + 2^14) / 2^15),
    /// and for x = b - a, y = 128 w that is floor((x w + 128) / 256) exactly.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn lerp(a: __m256i, b: __m256i, w128: __m256i) -> __m256i {
        _mm256_add_epi16(a, _mm256_mulhrs_epi16(_mm256_sub_epi16(b, a), w128))
    }

    /// Four interleaved texels words per half as 16-bit components: (pixels 0, 1 | 4, 5),
    /// (pixels 2, 3 | 6, 7).
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn unpack(t: __m256i) -> (__m256i, __m256i) {
        let z = _mm256_setzero_si256();
        (_mm256_unpacklo_epi8(t, z), _mm256_unpackhi_epi8(t, z))
    }

    /// One level at eight pixels, as (lo, hi) 16-bit components (see [`unpack`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn level(l: &Level, rs: __m256, rt: __m256, linear: bool) -> (__m256i, __m256i) {
        // SAFETY: the AVX2 helpers of this module, with AVX2. Gathers: every tap is wrapped
        // into 0..w (i) and 0..h (j), so j * w + i < w * h <= l.data.len() (`l.full`,
        // checked by filter8_regs); the pair gathers only when i1 = i0 + 1 in every lane,
        // so i0 + 1 < w as well.
        unsafe {
            // j * w: a shift for power-of-two widths (every REPEAT level), else a multiply.
            let row = |j: __m256i| {
                if l.w & (l.w - 1) == 0 {
                    _mm256_sll_epi32(j, _mm_cvtsi32_si128(l.w.trailing_zeros() as i32))
                } else {
                    _mm256_mullo_epi32(j, _mm256_set1_epi32(l.w))
                }
            };
            if !linear {
                let i = nearest_index(rs, l.wf, l.w, l.repeat_s);
                let j = nearest_index(rt, l.hf, l.h, l.repeat_t);
                return unpack(gather(l, _mm256_add_epi32(row(j), i)));
            }
            let (i0, i1, a) = linear_taps(rs, l.ws, l.w, l.repeat_s);
            let (j0, j1, b) = linear_taps(rt, l.hs, l.h, l.repeat_t);
            let (r0, r1) = (row(j0), row(j1));
            let (alo, ahi) = spread_weights(a);
            let (blo, bhi) = spread_weights(b);
            // Away from the wrap seam and the clamped edges i1 = i0 + 1 in every lane: each
            // row's two taps are adjacent words, fetched as one 64-bit element (half the
            // gathered elements; measured in the sweep, see docs/PERFORMANCE.md).
            let adjacent = _mm256_cmpeq_epi32(i1, _mm256_add_epi32(i0, _mm256_set1_epi32(1)));
            if _mm256_movemask_ps(_mm256_castsi256_ps(adjacent)) == 0xFF {
                let ((a0, b0), (a1, b1)) = gather_pairs(l, _mm256_add_epi32(r0, i0));
                let ((c0, d0), (c1, d1)) = gather_pairs(l, _mm256_add_epi32(r1, i0));
                let lo = lerp(lerp(a0, b0, alo), lerp(c0, d0, alo), blo);
                let hi = lerp(lerp(a1, b1, ahi), lerp(c1, d1, ahi), bhi);
                return (lo, hi);
            }
            let t00 = gather(l, _mm256_add_epi32(r0, i0));
            let t10 = gather(l, _mm256_add_epi32(r0, i1));
            let t01 = gather(l, _mm256_add_epi32(r1, i0));
            let t11 = gather(l, _mm256_add_epi32(r1, i1));
            let ((a0, a1), (b0, b1), (c0, c1), (d0, d1)) = (unpack(t00), unpack(t10), unpack(t01), unpack(t11));
            let lo = lerp(lerp(a0, b0, alo), lerp(c0, d0, alo), blo);
            let hi = lerp(lerp(a1, b1, ahi), lerp(c1, d1, ahi), bhi);
            (lo, hi)
        }
    }

    /// [`filter8_regs`] on arrays (the tests' form).
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(test)]
    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn filter8(
        lvl0: &Level,
        lvl1: Option<&Level>,
        w: &[u32; 8],
        s: &[f32; 8],
        t: &[f32; 8],
        linear: bool,
        out: &mut [u32; 8],
    ) {
        // SAFETY: AVX2 (the caller's guarantee); 8 f32 / u32 loaded from and stored to arrays
        // of 8.
        unsafe {
            let w = _mm256_loadu_si256(w.as_ptr() as *const __m256i);
            let (s, t) = (_mm256_loadu_ps(s.as_ptr()), _mm256_loadu_ps(t.as_ptr()));
            let r = filter8_regs(lvl0, lvl1, w, s, t, linear);
            _mm256_storeu_si256(out.as_mut_ptr() as *mut __m256i, r);
        }
    }

    /// Lane k of the result = the scalar `lvl0.filter(s[k], t[k], linear)`, or with `lvl1`,
    /// `lerp_words(lvl0.filter(..), lvl1.filter(..), w[k])` (`w[k]` in 0..=255: trilinear
    /// weights are truncated fractions of 256). On registers: the texture stage builds its
    /// lanes there (two 4-pixel row pieces); going through arrays written as two halves and
    /// read whole stalled on store forwarding.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn filter8_regs(
        lvl0: &Level,
        lvl1: Option<&Level>,
        w: __m256i,
        s: __m256,
        t: __m256,
        linear: bool,
    ) -> __m256i {
        if !lvl0.full || lvl1.is_some_and(|l| !l.full) {
            let (mut sa, mut ta, mut wa, mut out) = ([0f32; 8], [0f32; 8], [0u32; 8], [0u32; 8]);
            // SAFETY: stores of 8 lanes into arrays of 8, with AVX2.
            unsafe {
                _mm256_storeu_ps(sa.as_mut_ptr(), s);
                _mm256_storeu_ps(ta.as_mut_ptr(), t);
                _mm256_storeu_si256(wa.as_mut_ptr() as *mut __m256i, w);
            }
            for k in 0..8 {
                let a = lvl0.filter(sa[k], ta[k], linear);
                out[k] = match lvl1 {
                    Some(l1) => super::lerp_words(a, l1.filter(sa[k], ta[k], linear), wa[k]),
                    None => a,
                };
            }
            // SAFETY: a load of 8 lanes from an array of 8, with AVX2.
            return unsafe { _mm256_loadu_si256(out.as_ptr() as *const __m256i) };
        }
        // SAFETY: AVX2 helpers of this module, with AVX2; both levels are full (checked
        // above).
        unsafe {
            // Both levels wrap alike (the object's modes): reduce once.
            let (rs, rt) = (reduce(s, lvl0.repeat_s), reduce(t, lvl0.repeat_t));
            let (mut lo, mut hi) = level(lvl0, rs, rt, linear);
            if let Some(l1) = lvl1 {
                let (lo1, hi1) = level(l1, rs, rt, linear);
                let (wlo, whi) = spread_weights(w);
                lo = lerp(lo, lo1, wlo);
                hi = lerp(hi, hi1, whi);
            }
            _mm256_packus_epi16(lo, hi)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::format::base_format;
    use crate::texture::sample;

    fn lcg(seed: &mut u64) -> u32 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*seed >> 32) as u32
    }

    fn object(w: i32, h: i32, seed: &mut u64) -> TextureObject {
        let data = (0..w * h).map(|_| lcg(seed)).collect();
        let img = TexImage {
            width: w,
            height: h,
            depth: 1,
            border: 0,
            internal_format: GL_RGBA8,
            base: base_format(GL_RGBA8).unwrap(),
            data,
            blocks: Vec::new(),
            stencil: None,
            srgb: false,
        };
        let mut o = TextureObject::new(GL_TEXTURE_2D);
        o.set_image(0, 0, Some(img));
        o
    }

    /// An independent statement of the fixed-point LINEAR filter, in f64 and i64 straight from
    /// the definition in the module doc.
    fn reference_bilinear(o: &TextureObject, s: f32, t: f32) -> [u8; 4] {
        let img = o.image(0, 0).unwrap();
        let taps = |c: f32, n: i64, mode: GLenum| {
            let c = c as f64;
            let c = if mode == GL_REPEAT { c - c.floor() } else { c.clamp(-1.0, 2.0) };
            let u = (c * n as f64 * 256.0).round_ties_even() as i64 - 128;
            let (i0, i1) = (u.div_euclid(256), u.div_euclid(256) + 1);
            let fix = |i: i64| if mode == GL_REPEAT { i.rem_euclid(n) } else { i.clamp(0, n - 1) };
            (fix(i0), fix(i1), u.rem_euclid(256))
        };
        let (i0, i1, a) = taps(s, img.width as i64, o.wrap_s);
        let (j0, j1, b) = taps(t, img.height as i64, o.wrap_t);
        let byte = |i: i64, j: i64, c: usize| img.texel(i as usize, j as usize, 0).to_le_bytes()[c] as i64;
        let l = |x: i64, y: i64, w: i64| x + ((y - x) * w + 128).div_euclid(256);
        [0, 1, 2, 3].map(|c| {
            let top = l(byte(i0, j0, c), byte(i1, j0, c), a);
            let bottom = l(byte(i0, j1, c), byte(i1, j1, c), a);
            l(top, bottom, b) as u8
        })
    }

    #[test]
    fn fast_sampler_matches_reference_and_general_sampler() {
        let mut seed = 77;
        let wraps = [GL_REPEAT, GL_CLAMP_TO_EDGE];
        for (w, h) in [(1, 1), (2, 8), (16, 4), (64, 64), (256, 32)] {
            for &ws in &wraps {
                for &wt in &wraps {
                    let mut o = object(w, h, &mut seed);
                    (o.wrap_s, o.wrap_t) = (ws, wt);
                    assert!(eligible(&o));
                    let img = o.image(0, 0).unwrap().clone();
                    let lvl = Level::new(&o, &img);
                    for _ in 0..2000 {
                        // Coordinates in [-3, 3], some on exact texel centres and edges.
                        let r = lcg(&mut seed);
                        let (s, t) =
                            if r & 7 == 0 { ((r >> 8) as i32 % 97 - 48, (r >> 16) as i32 % 61 - 30) } else { (0, 0) };
                        let (s, t) = if r & 7 == 0 {
                            (s as f32 / (2 * w) as f32, t as f32 / (2 * h) as f32)
                        } else {
                            (lcg(&mut seed) as f32 / 2f32.powi(32) * 6.0 - 3.0, r as f32 / 2f32.powi(32) * 6.0 - 3.0)
                        };
                        let what = format!("{w}x{h} wrap {ws:#x}/{wt:#x} at ({s}, {t})");
                        for linear in [false, true] {
                            (o.min_filter, o.mag_filter) =
                                if linear { (GL_LINEAR, GL_LINEAR) } else { (GL_NEAREST, GL_NEAREST) };
                            let got = lvl.filter(s, t, linear).to_le_bytes();
                            let general = sample::sample_2d(&o, s, t, 0.0).map(|c| c * 255.0);
                            let tol = if linear { 3.0 + 1e-3 } else { 1e-3 };
                            for c in 0..4 {
                                assert!(
                                    (got[c] as f32 - general[c]).abs() <= tol,
                                    "{what} linear {linear}: {got:?} vs {general:?}"
                                );
                            }
                            if linear {
                                assert_eq!(got, reference_bilinear(&o, s, t), "{what}");
                            }
                        }
                    }
                }
            }
        }
    }

    /// The AVX2 sampler against the scalar one, bit for bit: random sizes, wraps, filters,
    /// levels and trilinear weights; coordinates random, on texel centres and edges, huge,
    /// infinite and NaN.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_sampler_matches_scalar_sampler() {
        if !std::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut seed = 991;
        let wraps = [GL_REPEAT, GL_CLAMP_TO_EDGE];
        let sizes = [(1, 1), (2, 8), (16, 4), (64, 64), (256, 32), (4096, 1)];
        let odd = [(3, 5), (12, 7), (1, 9)];
        for round in 0..60 {
            let (ws, wt) = (wraps[round & 1], wraps[(round >> 1) & 1]);
            let pick = |seed: &mut u64, repeat: bool| {
                if repeat || lcg(seed) & 1 == 0 {
                    sizes[lcg(seed) as usize % sizes.len()]
                } else {
                    odd[lcg(seed) as usize % odd.len()]
                }
            };
            let (w0, h0) = pick(&mut seed, ws == GL_REPEAT || wt == GL_REPEAT);
            let (w1, h1) = pick(&mut seed, ws == GL_REPEAT || wt == GL_REPEAT);
            let mut o0 = object(w0, h0, &mut seed);
            let mut o1 = object(w1, h1, &mut seed);
            (o0.wrap_s, o0.wrap_t, o1.wrap_s, o1.wrap_t) = (ws, wt, ws, wt);
            let (img0, img1) = (o0.image(0, 0).unwrap().clone(), o1.image(0, 0).unwrap().clone());
            let (l0, l1) = (Level::new(&o0, &img0), Level::new(&o1, &img1));
            for _ in 0..400 {
                let mut s = [0f32; 8];
                let mut t = [0f32; 8];
                let mut w = [0u32; 8];
                for k in 0..8 {
                    let coord = |seed: &mut u64, n: i32| {
                        let r = lcg(seed);
                        match r & 15 {
                            0 => f32::NAN,
                            1 => {
                                [f32::INFINITY, f32::NEG_INFINITY, 3e9, -3e9, 8_388_608.5, -0.0][(r >> 4) as usize % 6]
                            }
                            2..=5 => ((r >> 8) as i32 % 97 - 48) as f32 / (2 * n) as f32,
                            _ => lcg(seed) as f32 / 2f32.powi(32) * 8.0 - 4.0,
                        }
                    };
                    s[k] = coord(&mut seed, w0);
                    t[k] = coord(&mut seed, h0);
                    w[k] = [0, 1, 128, 254, 255, lcg(&mut seed) % 256][lcg(&mut seed) as usize % 6];
                }
                for linear in [false, true] {
                    for tri in [false, true] {
                        let mut got = [0u32; 8];
                        let second = if tri { Some(&l1) } else { None };
                        // SAFETY: AVX2 checked above.
                        unsafe { avx2::filter8(&l0, second, &w, &s, &t, linear, &mut got) };
                        for k in 0..8 {
                            let a = l0.filter(s[k], t[k], linear);
                            let want = if tri { lerp_words(a, l1.filter(s[k], t[k], linear), w[k]) } else { a };
                            assert_eq!(
                                got[k], want,
                                "{w0}x{h0}/{w1}x{h1} wrap {ws:#x}/{wt:#x} linear {linear} tri {tri} at ({}, {}) w {}",
                                s[k], t[k], w[k]
                            );
                        }
                    }
                }
            }
        }
    }

    /// Rows of eight pixels as a rasterizer makes them (s stepping by a fraction of a texel)
    /// placed across the REPEAT seam, the CLAMP_TO_EDGE edges, the last texel row and column
    /// (where a pair fetch past i0 = w - 2 would read outside the level), and inside: the
    /// AVX2 sampler (pair gathers when every lane's taps are adjacent, else one gather per
    /// tap) against the scalar one bit for bit, and both forms counted as exercised.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_bilinear_rows_across_seams_and_edges() {
        if !std::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut seed = 4242;
        let (mut paired, mut split) = (0, 0);
        for (w, h) in [(2, 2), (4, 4), (8, 2), (64, 16), (256, 256), (5, 3), (13, 13)] {
            for ws in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
                for wt in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
                    let pot = |n: i32| n & (n - 1) == 0;
                    if (ws == GL_REPEAT && !pot(w)) || (wt == GL_REPEAT && !pot(h)) {
                        continue;
                    }
                    let mut o = object(w, h, &mut seed);
                    (o.wrap_s, o.wrap_t) = (ws, wt);
                    let img = o.image(0, 0).unwrap().clone();
                    let lvl = Level::new(&o, &img);
                    for _ in 0..300 {
                        // Start near s = 0 or 1 (the seam / edges) or anywhere, t near the
                        // last row or anywhere; steps from 1/16 to 2 texels.
                        let r = lcg(&mut seed);
                        let near = [0.0, 1.0, -1.0, 2.0, (lcg(&mut seed) % 1000) as f32 / 1000.0][r as usize % 5];
                        let s0 = near + ((lcg(&mut seed) % 64) as f32 - 32.0) / (8 * w) as f32;
                        let ds = [1.0 / 16.0, 0.25, 0.5, 1.0, 2.0][(r >> 4) as usize % 5] / w as f32;
                        let t0 = if r >> 8 & 1 == 0 {
                            1.0 - ((lcg(&mut seed) % 16) as f32) / (16 * h) as f32
                        } else {
                            lcg(&mut seed) as f32 / 2f32.powi(32)
                        };
                        let s: [f32; 8] = std::array::from_fn(|k| s0 + k as f32 * ds);
                        let t = [t0; 8];
                        let adjacent = (0..8).all(|k| {
                            let (i0, i1, _) = linear_taps(s[k], lvl.ws, w, ws == GL_REPEAT);
                            i1 == i0 + 1
                        });
                        if adjacent {
                            paired += 1;
                        } else {
                            split += 1;
                        }
                        let mut got = [0u32; 8];
                        // SAFETY: AVX2 checked above.
                        unsafe { avx2::filter8(&lvl, None, &[0; 8], &s, &t, true, &mut got) };
                        for k in 0..8 {
                            assert_eq!(got[k], lvl.bilinear(s[k], t[k]), "{w}x{h} {ws:#x}/{wt:#x} at ({}, {t0})", s[k]);
                        }
                    }
                }
            }
        }
        assert!(paired > 500 && split > 500, "paired {paired}, split {split}");
    }

    #[test]
    fn lerp_rounds_the_exact_interpolation() {
        for a in (0..=255u32).step_by(5) {
            for b in (0..=255u32).step_by(3) {
                for w in [0u32, 1, 77, 128, 255, 256] {
                    let got = lerp_words(a * 0x0101_0101, b * 0x0101_0101, w).to_le_bytes();
                    let want = (a as i64 * 256 + (b as i64 - a as i64) * w as i64 + 128).div_euclid(256) as u8;
                    assert_eq!(got, [want; 4], "a {a} b {b} w {w}");
                }
            }
        }
    }

    #[test]
    fn eligibility() {
        let mut seed = 1;
        let mut o = object(12, 16, &mut seed);
        (o.wrap_s, o.wrap_t) = (GL_CLAMP_TO_EDGE, GL_REPEAT);
        assert!(eligible(&o), "CLAMP_TO_EDGE takes any width");
        o.wrap_s = GL_REPEAT;
        assert!(!eligible(&o), "REPEAT needs a power of two");
        (o.wrap_s, o.wrap_t) = (GL_CLAMP_TO_EDGE, GL_CLAMP);
        assert!(!eligible(&o));
        o.wrap_t = GL_MIRRORED_REPEAT;
        assert!(!eligible(&o));
    }
}

#[cfg(test)]
mod mean_tests {
    use super::*;

    #[test]
    fn mean_words_rounds_each_component() {
        let words = [0x0102_03FFu32, 0x0304_0500, 0x0506_07FF];
        let sum: u64 = words.iter().map(|&w| spread_word(w)).sum();
        // (255 + 0 + 255 + 1) / 3 = 170; 3 + 5 + 7 = 15 -> 5; 2 + 4 + 6 -> 4; 1 + 3 + 5 -> 3.
        assert_eq!(mean_words(sum, 3), 0x0304_05AA);
        let full: u64 = (0..16).map(|_| spread_word(0xFFFF_FFFF)).sum();
        assert_eq!(mean_words(full, 16), 0xFFFF_FFFF, "16 probes of 255 stay in the lanes");
        assert_eq!(mean_words(spread_word(0x1234_5678), 1), 0x1234_5678);
    }
}
