//! Per-fragment processing. A primitive's fragments arrive 8x8 at a time ([`Frags`]: a
//! block position and a 64-bit coverage mask) and run through the draw's stage list, a
//! `Vec` of plain functions chosen once per state snapshot ([`DrawState::new`]). A disabled
//! feature has no stage, so it costs nothing per fragment. Each stage is one file, named
//! after the GL operation (spec 4.1 order): `depth`, then `shade` (color interpolation, done
//! after the depth test because nothing before it can discard yet), then `color_write`.

pub mod color_write;
pub mod depth;
pub mod shade;

use crate::framebuffer::view::TileView;
use crate::framebuffer::{ColorKind, Framebuffer};
use crate::gl::*;
use crate::raster::setup::Prim;
use crate::raster::Plane;

/// Fragments of one primitive in one 8x8 block. Bit `j*8 + i` of `mask` is pixel
/// (x0 + i, y0 + j). Channel arrays are indexed the same way.
pub struct Frags {
    pub x0: i32,
    pub y0: i32,
    pub mask: u64,
    pub rgba: [[f32; 64]; 4],
}

impl Frags {
    pub fn new() -> Frags {
        Frags { x0: 0, y0: 0, mask: 0, rgba: [[0.0; 64]; 4] }
    }
}

impl Default for Frags {
    fn default() -> Self {
        Self::new()
    }
}

/// What a stage sees besides the fragments: the primitive, its planes, the snapshot.
pub struct FragCtx<'a> {
    pub prim: &'a Prim,
    pub planes: &'a [Plane],
    pub state: &'a DrawState,
}

/// One fragment operation over a block.
pub type Stage = fn(&FragCtx, &mut Frags, &mut TileView);

/// The per-fragment state a draw was recorded with, and its stage list.
pub struct DrawState {
    pub depth_func: GLenum,
    pub depth_write: bool,
    pub color_mask: [bool; 4],
    pub color_kind: ColorKind,
    pub stages: Vec<Stage>,
}

/// GL state the fragment stages depend on, as the context passes it in.
#[derive(Clone, Copy, Debug)]
pub struct FragmentParams {
    pub depth_test: bool,
    pub depth_func: GLenum,
    pub depth_mask: bool,
    pub color_mask: [bool; 4],
}

impl DrawState {
    /// Choose the smallest stage list for `p` on framebuffer `fb`.
    pub fn new(p: &FragmentParams, fb: &Framebuffer) -> DrawState {
        let mut stages: Vec<Stage> = Vec::new();
        // 4.1.5: with the depth test disabled there is no test and no depth write. Without a
        // depth buffer the test always passes.
        if p.depth_test && fb.depth.is_some() {
            if let Some(s) = depth::choose(p.depth_func, p.depth_mask, fb) {
                stages.push(s);
            }
        }
        let writes_color = p.color_mask.iter().any(|&m| m);
        if writes_color {
            stages.push(shade::choose());
            stages.push(color_write::choose(p.color_mask, fb));
        }
        DrawState {
            depth_func: p.depth_func,
            depth_write: p.depth_mask,
            color_mask: p.color_mask,
            color_kind: fb.kind,
            stages,
        }
    }
}

/// Whether the AVX2 variants of the hot stages may be used. Each such stage is the same
/// Rust code compiled twice (baseline x86-64 and AVX2, chosen when the state snapshot is
/// built); without fused multiply-add the results are bit-identical, only wider.
#[inline]
pub fn use_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2") && std::env::var_os("SOFTGL_NO_SIMD").is_none()
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Run the stage list over one block, stopping when no fragment is left.
#[inline]
pub fn run(ctx: &FragCtx, frags: &mut Frags, fb: &mut TileView) {
    for stage in &ctx.state.stages {
        if frags.mask == 0 {
            return;
        }
        stage(ctx, frags, fb);
    }
}

/// Iterate the set bits of a mask as pixel indices 0..64.
#[inline(always)]
pub fn bits(mut m: u64) -> impl Iterator<Item = usize> {
    std::iter::from_fn(move || {
        if m == 0 {
            None
        } else {
            let i = m.trailing_zeros() as usize;
            m &= m - 1;
            Some(i)
        }
    })
}
