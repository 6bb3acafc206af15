//! Multisample fragment processing (3.2.1, 4.1.3), for draws into a framebuffer with sample
//! planes (`Framebuffer::samples` > 1) while GL_MULTISAMPLE is on. The rasterizer hands a
//! block's fragments over with one coverage mask per sample (`Frags::samples`, bit as
//! `Frags::mask`, whose pixels are those with any sample covered). The fragment is shaded once
//! (the snapshot's `stages`: color, texturing, fog, the multisample operations, the alpha
//! test), then the depth and stencil tests, the occlusion count and the store run once per
//! sample plane ([`Multisample::sample_stages`]) on the pixels whose sample is covered, with
//! the view switched to that plane: each sample keeps its own depth (interpolated at its
//! position), stencil and color, and gets the fragment's one color. Nothing of this runs for single-sample framebuffers or with
//! GL_MULTISAMPLE off (then every sample of a covered pixel is written, `raster::bins`).

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::view::TileView;

/// Most sample planes a framebuffer has (`Frags::samples`' length).
pub const MAX_SAMPLES: usize = 4;

/// Sample positions in a pixel (x, y up, in pixels from its lower-left corner) for 4
/// samples: llvmpipe's, measured on Mesa's OSMesa in a 4x framebuffer object (a sliver's edge
/// swept across a pixel in 1/16 steps with GL_SAMPLE_COVERAGE leaving one sample at a time):
/// sample s lies in these 1/16 intervals, at the centres of the 1/4 columns and rows as the
/// standard 4x pattern has them. Multiples of 1/8, so exact in the 1/256 subpixel grid.
pub const POSITIONS_4: [(f32, f32); 4] = [(0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875)];

/// The multisample part of a draw-state snapshot.
#[derive(Clone, Debug)]
pub struct Multisample {
    pub samples: u32,
    /// Tests, occlusion count and store, run per sample.
    pub sample_stages: Vec<Stage>,
    /// GL_SAMPLE_COVERAGE's mask (bit s for sample s; all samples when disabled).
    pub coverage: u32,
    pub alpha_to_coverage: bool,
    pub alpha_to_one: bool,
}

/// GL state of the multisample fragment operations (GL_MULTISAMPLE_BIT).
#[derive(Clone, Copy, Debug, Default)]
pub struct MsParams {
    /// GL_MULTISAMPLE.
    pub enabled: bool,
    pub alpha_to_coverage: bool,
    pub alpha_to_one: bool,
    /// GL_SAMPLE_COVERAGE on: (value, invert).
    pub coverage: Option<(f32, bool)>,
}

/// GL_SAMPLE_COVERAGE's mask for `samples` samples: the first floor(value * samples) samples,
/// complemented when inverted (Mesa's choice, which the spec leaves to the implementation;
/// measured on llvmpipe: value 3/8 of 4 samples leaves one, 5/8 two).
pub fn coverage_mask(samples: u32, cov: Option<(f32, bool)>) -> u32 {
    let all = (1u32 << samples) - 1;
    let Some((value, invert)) = cov else { return all };
    // Value is clamped to [0, 1] when set, so the count is 0..=samples.
    let n = (value * samples as f32) as u32;
    let m = (1u32 << n.min(samples)) - 1;
    if invert {
        !m & all
    } else {
        m
    }
}

/// 4.1.3: alpha to coverage (sample s is kept where alpha > s / samples, as llvmpipe:
/// measured, alpha 1/16..4/16 keeps one of 4 samples, 5/16..8/16 two) and alpha to one,
/// before the alpha test.
pub fn alpha_ops(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    let Some(ms) = ctx.state.ms.as_deref() else { return };
    if ms.alpha_to_coverage {
        let step = 1.0 / ms.samples as f32;
        let mut any = 0u64;
        for s in 0..ms.samples as usize {
            let reference = step * s as f32;
            let mut keep = 0u64;
            for i in bits(f.mask) {
                keep |= ((f.rgba[3][i] > reference) as u64) << i;
            }
            f.samples[s] &= keep;
            any |= f.samples[s];
        }
        f.mask &= any;
    }
    if ms.alpha_to_one {
        for i in bits(f.mask) {
            f.rgba[3][i] = 1.0;
        }
    }
}

/// Run a block through the multisample stages: shading once on `f.mask`, then each sample's
/// tests and store on its covered pixels in its plane. The view is left on plane 0.
pub fn run(ctx: &FragCtx, f: &mut Frags, v: &mut TileView, ms: &Multisample) {
    for stage in &ctx.state.stages {
        if f.mask == 0 {
            return;
        }
        stage(ctx, f, v);
    }
    let shaded = f.mask;
    for s in 0..ms.samples {
        let m = shaded & f.samples[s as usize];
        if m == 0 || ms.coverage & (1 << s) == 0 {
            continue;
        }
        f.mask = m;
        v.set_sample(s);
        // Depth at the sample's position, as llvmpipe interpolates it (the depth stages
        // evaluate the plane at pixel centres, so its constant moves by the offset; the
        // primitive's depth range still clamps it).
        let (sx, sy) = POSITIONS_4[s as usize];
        let mut prim = *ctx.prim;
        prim.z.a0 += prim.z.dx * (sx as f64 - 0.5) + prim.z.dy * (sy as f64 - 0.5);
        let at = FragCtx { prim: &prim, planes: ctx.planes, state: ctx.state };
        for stage in &ms.sample_stages {
            if f.mask == 0 {
                break;
            }
            stage(&at, f, v);
        }
    }
    v.set_sample(0);
    f.mask = shaded;
}

/// A block whose coverage is the same for every sample (GL_MULTISAMPLE off, or a primitive
/// whose coverage is not computed per sample): each sample plane of a covered pixel gets the
/// fragment. With multisample stages it is shaded once; otherwise the whole stage list runs
/// in each plane (the same fragments each time).
pub fn run_all_samples(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    if let Some(ms) = ctx.state.ms.as_deref() {
        f.samples = [f.mask; MAX_SAMPLES];
        return run(ctx, f, v, ms);
    }
    let m = f.mask;
    for s in 0..v.samples() {
        f.mask = m;
        v.set_sample(s);
        super::run(ctx, f, v);
    }
    v.set_sample(0);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_masks_as_mesa() {
        // Measured on llvmpipe (value k/8, 4 samples): bits floor(k/2), inverted complements.
        let want = [0, 0, 1, 1, 2, 2, 3, 3, 4];
        for (k, &n) in want.iter().enumerate() {
            let m = coverage_mask(4, Some((k as f32 / 8.0, false)));
            assert_eq!(m, (1 << n) - 1, "value {k}/8");
            assert_eq!(coverage_mask(4, Some((k as f32 / 8.0, true))), !m & 15);
        }
        assert_eq!(coverage_mask(4, None), 15);
    }
}
