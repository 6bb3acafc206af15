//! Rasterization: primitive setup in fixed point, tile binning, and coverage.
//!
//! Set-up primitives are recorded into per-tile bins ([`bins`]) and rasterized tile by tile,
//! on a pool of threads while recording goes on (`workers`) or at flush points. A tile only
//! ever touches its own pixels and reads shared, immutable set-up data, so tiles run on
//! several threads with output identical to serial order.
//!
//! Numeric choices, stated once here:
//! - Window coordinates snap to 1/256 pixel (`SUBPIXEL_BITS` = 8, as llvmpipe), rounding to
//!   nearest. Edge functions are evaluated exactly in i64 on those integers.
//! - The guard band keeps every vertex within +-2^20 pixels (see `vertex::clip`), so snapped
//!   coordinates fit in 29 bits, edge coefficients in 30 bits and edge values in 60 bits.
//! - Pixel centres are at +0.5. A centre exactly on an edge belongs to the triangle for which
//!   that edge is a left or bottom edge in y-up window coordinates (the top-left rule of a
//!   y-down raster, as llvmpipe applies it; see `setup::Edge::new`).
//! - Attributes interpolate as f32 planes relative to a reference pixel inside the bounding
//!   box; perspective-correct attributes interpolate a/w and 1/w. Interpolated values are
//!   clamped to the range of the primitive's vertex values, so slivers whose gradients
//!   explode still produce convex combinations.

pub mod bins;
pub mod line;
mod multisample;
pub mod point;
pub(crate) mod profile;
pub mod renderer;
pub mod setup;
#[cfg(target_arch = "x86_64")]
mod setup4;
pub mod smooth;
pub mod triangle;
pub(crate) mod workers;

pub use renderer::Renderer;

/// Sub-pixel precision of snapped window coordinates (GL_SUBPIXEL_BITS).
pub const SUBPIXEL_BITS: u32 = 8;
/// One pixel in fixed point.
pub const FIXED_ONE: i64 = 1 << SUBPIXEL_BITS;
/// Half a pixel in fixed point (pixel centres).
pub const FIXED_HALF: i64 = FIXED_ONE / 2;
/// Block edge in pixels: fragments are shaded 8x8 at a time with a 64-bit coverage mask.
pub const BLOCK: i32 = 8;

/// Snap a window coordinate to fixed point, round to nearest. Callers guarantee a finite
/// value inside the guard band (+-2^20 px); the clamp to +-2^21 px only keeps the edge
/// arithmetic inside i64 if rounding pushed a value slightly out (NaN becomes 0).
///
/// In f32: v * 256 is exact (a power of two, and |v| * 256 overflows only for |v| > 2^120,
/// which the clamp catches as infinity), truncation of an f32 is an f32, and s - trunc(s)
/// is exact, so this is the exact value rounded half away from zero, with one f32 -> i32
/// conversion (the f64 form spent a third of the per-vertex transform here).
#[inline(always)]
pub fn to_fixed(v: f32) -> i64 {
    const LIM: f32 = (1i64 << 29) as f32;
    let s = v * FIXED_ONE as f32;
    // NaN to 0; then one max and one min (the value of clamp for non-NaN s).
    let s = if !s.is_nan() { s } else { 0.0 };
    let s = if s > -LIM { s } else { -LIM };
    let s = if s < LIM { s } else { LIM };
    // Round half away from zero without a libm call (f32::round is one on baseline x86-64).
    // SAFETY: s is finite (NaN was replaced) and within +-2^29, so it truncates into i32.
    let t = unsafe { s.to_int_unchecked::<i32>() };
    let frac = s - t as f32;
    (t + (frac >= 0.5) as i32 - (frac <= -0.5) as i32) as i64
}

#[cfg(test)]
mod tests {
    #[test]
    fn to_fixed_rounds_half_away_from_zero() {
        for v in [0.0f32, 1.0 / 512.0, -1.0 / 512.0, 3.3, -3.3, 1e6, -1e6, 0.49 / 256.0, 1.5 / 256.0] {
            assert_eq!(super::to_fixed(v), (v as f64 * 256.0).round() as i64, "{v}");
        }
        assert_eq!(super::to_fixed(f32::NAN), 0);
        assert_eq!(super::to_fixed(f32::INFINITY), 1 << 29);
        assert_eq!(super::to_fixed(f32::NEG_INFINITY), -(1 << 29));
        // Against the rounding done in f64 with the clamp there, on every 4099th f32 bit
        // pattern (all exponents, both signs, ties at half a subpixel, NaN and infinities).
        let reference = |v: f32| {
            let s = (v as f64 * 256.0).clamp(-(1i64 << 29) as f64, (1i64 << 29) as f64);
            if s.is_nan() {
                0
            } else {
                s.round() as i64
            }
        };
        let mut n = 0;
        for bits in (0..=u32::MAX).step_by(4099).chain([0x3B00_0000, 0xBB00_0000, 0x3BC0_0000, 0x4E80_0000]) {
            let v = f32::from_bits(bits);
            assert_eq!(super::to_fixed(v), reference(v), "{v:e} ({bits:#x})");
            n += 1;
        }
        for k in -3000i32..3000 {
            // Exact ties (k + 1/2 subpixels) and their neighbours.
            for v in [(k as f32 + 0.5) / 256.0, k as f32 / 256.0 + 1e-7, k as f32 * 1021.5 / 256.0] {
                assert_eq!(super::to_fixed(v), reference(v), "{v:e}");
            }
        }
        assert!(n > 1_000_000);
    }
}
