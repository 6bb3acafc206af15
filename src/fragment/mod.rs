//! Per-fragment processing. A primitive's fragments arrive 8x8 at a time ([`Frags`]: a
//! block position and a 64-bit coverage mask) and run through the draw's stage list, a
//! `Vec` of plain functions chosen once per state snapshot ([`DrawState::new`]). A disabled
//! feature has no stage, so it costs nothing per fragment. Each stage is one file, named
//! after the GL operation: `shade` (color interpolation), `fog`, `alpha_test`, `stencil`
//! (with the depth test), `depth`, then one of `blend`, `logic_op` or `color_write`, which
//! apply the color mask and store. [`DrawState::new`] states the order.

pub mod alpha_test;
pub mod blend;
pub mod color_sum;
pub mod color_write;
pub mod depth;
pub mod fog;
pub mod fused;
pub mod logic_op;
pub mod multisample;
pub mod phong;
pub mod pixels;
pub mod shade;
pub mod srgb;
pub mod stencil;
pub mod texture;

use crate::base::geom::Plane;
use crate::framebuffer::view::TileView;
use crate::framebuffer::{ColorKind, Framebuffer};
use crate::gl::*;
use crate::raster::setup::Prim;

/// Fragments of one primitive in one 8x8 block. Bit `j*8 + i` of `mask` is pixel
/// (x0 + i, y0 + j). Channel arrays are indexed the same way.
pub struct Frags {
    pub x0: i32,
    pub y0: i32,
    pub mask: u64,
    pub rgba: [[f32; 64]; 4],
    /// Coverage of antialiased points, lines and polygons (fraction of each pixel), applied
    /// to alpha.
    pub coverage: [f32; 64],
    /// The secondary colors Phong shading computes per fragment (separate specular), for its
    /// color sum ([`phong`]); unused otherwise.
    pub secondary: [[f32; 64]; 3],
    /// In a multisample framebuffer, the pixels whose sample s is covered, as `mask` (which
    /// has every pixel with one), for the multisample stages (`multisample::run`).
    pub samples: [u64; multisample::MAX_SAMPLES],
}

impl Frags {
    pub fn new() -> Frags {
        Frags {
            x0: 0,
            y0: 0,
            mask: 0,
            rgba: [[0.0; 64]; 4],
            coverage: [1.0; 64],
            secondary: [[0.0; 64]; 3],
            samples: [0; multisample::MAX_SAMPLES],
        }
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
    pub color_mask: [bool; 4],
    pub depth: Option<stencil::DepthState>,
    pub alpha_test: Option<(GLenum, f32)>,
    pub stencil: Option<stencil::StencilState>,
    /// Back-facing polygons' stencil state, when it differs from `stencil`'s.
    pub stencil_back: Option<stencil::StencilState>,
    pub blend: Option<blend::BlendState>,
    pub logic_op: Option<GLenum>,
    pub fog: Option<fog::FogState>,
    /// Index of the fog varying (after the colors and texture coordinates).
    pub fog_var: usize,
    /// Index of the secondary color varying.
    pub secondary_var: usize,
    /// Index of the texture coordinates (after the colors).
    pub tex_var: usize,
    /// The sampled textures in unit order (coordinates at tex_var + 4k).
    pub texture: Vec<texture::TextureUnitState>,
    /// GL_PHONG_WIN shading's lighting ([`phong`]), and the index of its first varying (the
    /// eye normal, after the fog varying).
    pub phong: Option<std::sync::Arc<phong::PhongState>>,
    pub phong_var: usize,
    /// Float buffers clamp blended colors (OSMesaColorClamp).
    pub clamp_float: bool,
    /// Polygon stipple applied to triangle coverage (3.5.2), at rasterization.
    pub polygon_stipple: Option<[u32; 32]>,
    pub stages: Vec<Stage>,
    /// One stage doing the work of the whole list for blocks inside the framebuffer
    /// ([`fused`]), when the state is exactly the combination it handles.
    pub fused: Option<Stage>,
    /// The image of a pixel rectangle or bitmap ([`pixels`]).
    pub pixels: Option<std::sync::Arc<pixels::PixelImage>>,
    /// The sample counter of the active occlusion query.
    pub occlusion: Option<std::sync::Arc<std::sync::atomic::AtomicU64>>,
    /// Multisample rasterization and fragment operations: a framebuffer with sample planes
    /// and GL_MULTISAMPLE on (`stages` then shade only; see `multisample`).
    pub ms: Option<Box<multisample::Multisample>>,
}

/// GL state the fragment stages depend on, as the context passes it in. Disabled features
/// are None.
#[derive(Clone, Debug)]
pub struct FragmentParams {
    pub depth: Option<stencil::DepthState>,
    pub color_mask: [bool; 4],
    /// glDrawBuffer(GL_NONE): no color buffer is written.
    pub draw_buffer_none: bool,
    /// Two color buffers are written (GL_FRONT_AND_BACK or GL_LEFT with a back buffer): the
    /// store stage runs for each.
    pub draw_both: bool,
    pub alpha_test: Option<(GLenum, f32)>,
    pub stencil: Option<stencil::StencilState>,
    /// The state back-facing polygons use when it differs from `stencil` (EXT_stencil_two_side,
    /// ATI_separate_stencil; None otherwise, and whenever `stencil` is None).
    pub stencil_back: Option<stencil::StencilState>,
    pub blend: Option<blend::BlendState>,
    pub logic_op: Option<GLenum>,
    pub fog: Option<fog::FogState>,
    /// A secondary color varying is present (separate specular lighting) and is added
    /// (with `phong`, the stage's own secondary color is added instead).
    pub color_sum: bool,
    /// glShadeModel(GL_PHONG_WIN) with lighting on: lighting per fragment ([`phong`]).
    pub phong: Option<std::sync::Arc<phong::PhongState>>,
    /// GL_POLYGON_STIPPLE pattern (filled polygons only).
    pub polygon_stipple: Option<[u32; 32]>,
    /// Antialiased points, lines or polygons may be drawn: their coverage multiplies alpha
    /// (3.3.1, 3.4.3, 3.5.6).
    pub smooth: bool,
    pub clamp_float: bool,
    /// GL_FRAMEBUFFER_SRGB is enabled (EXT_framebuffer_sRGB): writes into an sRGB color
    /// buffer (`Framebuffer::srgb`) are encoded, blending reads it linearized ([`srgb`]).
    pub framebuffer_srgb: bool,
    /// The sampled textures in unit order.
    pub texture: Vec<texture::TextureUnitState>,
    /// The active occlusion query's sample counter (GL_SAMPLES_PASSED, 4.1.7).
    pub occlusion: Option<std::sync::Arc<std::sync::atomic::AtomicU64>>,
    /// GL_MULTISAMPLE and the multisample fragment operations (used only when the framebuffer
    /// has sample planes).
    pub multisample: multisample::MsParams,
}

#[cfg(test)]
impl FragmentParams {
    /// Every fragment operation off and all channels written: the state a stage's unit test
    /// starts from, naming only what it turns on.
    pub(crate) fn all_off() -> FragmentParams {
        FragmentParams {
            depth: None,
            color_mask: [true; 4],
            draw_buffer_none: false,
            draw_both: false,
            alpha_test: None,
            stencil: None,
            stencil_back: None,
            blend: None,
            logic_op: None,
            fog: None,
            color_sum: false,
            phong: None,
            polygon_stipple: None,
            smooth: false,
            clamp_float: false,
            framebuffer_srgb: false,
            texture: Vec::new(),
            occlusion: None,
            multisample: Default::default(),
        }
    }
}

impl DrawState {
    /// Choose the smallest stage list for `p` on framebuffer `fb`, in the spec's order (4.1)
    /// except that the depth/stencil tests move before color interpolation when nothing
    /// before them can discard fragments (no alpha test): the result is the same, and occluded
    /// fragments are never shaded. Scissoring is not a stage: the scissor box clips each
    /// primitive's bounding box. Dithering is a no-op for 8-bit buffers (as in llvmpipe), so
    /// it has no stage either.
    pub fn new(p: &FragmentParams, fb: &Framebuffer) -> DrawState {
        let tex_vars = 4 * p.texture.len();
        // Phong shading computes the secondary color per fragment: no varying.
        let color_sum = p.color_sum && p.phong.is_none();
        let mut stages: Vec<Stage> = Vec::new();
        // 4.1.5/4.1.6: without a depth buffer the depth test always passes; without a stencil
        // buffer the stencil test does.
        let depth = p.depth.filter(|_| fb.depth.is_some());
        let stencil = p.stencil.filter(|_| fb.stencil.is_some());
        let stencil_back = p.stencil_back.filter(|_| stencil.is_some());
        let alpha = p.alpha_test.and_then(|(f, r)| alpha_test::choose(f).map(|s| (s, f, r)));
        let writes_color = !p.draw_buffer_none && p.color_mask.iter().any(|&m| m);
        let tests = |stages: &mut Vec<Stage>| {
            if stencil.is_some() {
                stages.push(stencil::choose(stencil_back.is_some()));
            } else if let Some(d) = depth {
                if let Some(s) = depth::choose(d.func, d.write, fb) {
                    stages.push(s);
                }
            }
        };
        let color = |stages: &mut Vec<Stage>| {
            stages.push(p.phong.as_deref().map_or_else(shade::choose, phong::choose));
            if !p.texture.is_empty() {
                stages.push(texture::choose(&p.texture));
            }
            if color_sum {
                stages.push(color_sum::choose());
            }
            if p.phong.as_ref().is_some_and(|ph| ph.model.separate) {
                stages.push(phong::color_sum());
            }
            if p.smooth {
                stages.push(coverage_stage);
            }
            if let Some(f) = p.fog {
                stages.push(fog::choose(f.per_vertex, f.params.mode));
            }
        };
        // The state around the chosen stages, which both paths below build.
        let draw_state =
            |fused: Option<Stage>, stages: Vec<Stage>, ms: Option<Box<multisample::Multisample>>| DrawState {
                fused,
                color_mask: p.color_mask,
                depth,
                alpha_test: alpha.map(|(_, f, r)| (f, r)),
                stencil,
                stencil_back,
                blend: p.blend,
                logic_op: p.logic_op,
                fog: p.fog,
                fog_var: if color_sum { 8 } else { 4 } + tex_vars,
                secondary_var: 4,
                tex_var: if color_sum { 8 } else { 4 },
                texture: p.texture.clone(),
                phong: p.phong.clone(),
                phong_var: phong_var(p),
                clamp_float: p.clamp_float,
                polygon_stipple: p.polygon_stipple,
                stages,
                pixels: None,
                occlusion: p.occlusion.clone(),
                ms,
            };
        let ms_on = fb.samples > 1 && p.multisample.enabled;
        if ms_on {
            // Shading once per fragment, then per sample (`multisample`): no fused stage.
            let mut sample_stages = Vec::new();
            color(&mut stages);
            let mp = p.multisample;
            if mp.alpha_to_coverage || mp.alpha_to_one {
                stages.push(multisample::alpha_ops);
            }
            if let Some((a, _, _)) = alpha {
                stages.push(a);
            }
            tests(&mut sample_stages);
            if p.occlusion.is_some() {
                sample_stages.push(occlusion_count);
            }
            if writes_color {
                push_store(&mut sample_stages, p, fb);
            }
            let ms = multisample::Multisample {
                samples: fb.samples,
                sample_stages,
                coverage: multisample::coverage_mask(fb.samples, mp.coverage),
                alpha_to_coverage: mp.alpha_to_coverage,
                alpha_to_one: mp.alpha_to_one,
            };
            return draw_state(None, stages, Some(Box::new(ms)));
        }
        if let Some((a, _, _)) = alpha {
            color(&mut stages);
            stages.push(a);
            tests(&mut stages);
        } else {
            tests(&mut stages);
        }
        // 4.1.7: an occlusion query counts the fragments that pass the depth (and stencil)
        // test; with no query active there is no stage.
        if p.occlusion.is_some() {
            stages.push(occlusion_count);
        }
        if alpha.is_none() && writes_color {
            color(&mut stages);
        }
        if writes_color {
            push_store(&mut stages, p, fb);
        }
        let fused = (!p.draw_both
            && !srgb_store(p, fb)
            && stencil.is_none()
            && alpha.is_none()
            && p.occlusion.is_none()
            && writes_color
            && p.color_mask == [true; 4]
            && p.logic_op.is_none()
            && p.texture.is_empty()
            && !color_sum
            && p.phong.is_none()
            && !p.smooth
            && p.fog.map_or(true, |f| !f.per_vertex && f.params.mode == GL_LINEAR))
        .then_some(())
        .and(depth.filter(|d| d.write))
        .and_then(|d| {
            let over = match &p.blend {
                None => false,
                Some(b) if blend::is_over(b) => true,
                Some(_) => return None,
            };
            let opaque = match fb.kind {
                ColorKind::Rgba8 => false,
                ColorKind::Rgb8 => true,
                _ => return None,
            };
            fused::choose(d.func, fb.depth.as_ref().map_or(0, |z| z.bits()), over, p.fog.is_some(), opaque)
        });
        draw_state(fused, stages, None)
    }
}

/// The index of the first Phong varying: after the colors (primary, and secondary with a
/// color sum), the texture coordinates and the fog varying, as the vertex stage lays them out.
fn phong_var(p: &FragmentParams) -> usize {
    (if p.color_sum && p.phong.is_none() { 8 } else { 4 }) + 4 * p.texture.len() + p.fog.is_some() as usize
}

/// The stage that stores colors (blending, a logic op, or a plain write, 4.1.8-4.1.10), once
/// per color buffer drawn into: with two, it runs again after the view switches to the
/// second (each blends with its own destination; the stages read the fragments' colors and
/// do not change them).
pub fn push_store(stages: &mut Vec<Stage>, p: &FragmentParams, fb: &Framebuffer) {
    // 4.1.10: a logic op replaces blending for fixed-point buffers.
    let logic = p.logic_op.filter(|_| fb.kind != ColorKind::RgbaF32);
    let store = if srgb_store(p, fb) {
        srgb::choose(p.blend.is_some(), p.logic_op.is_some())
    } else if logic.is_some() {
        logic_op::choose()
    } else if let Some(b) = &p.blend {
        blend::choose(b, fb.kind, p.color_mask)
    } else {
        color_write::choose(p.color_mask, fb)
    };
    stages.push(store);
    if p.draw_both {
        stages.extend([swap_colors as Stage, store, swap_colors as Stage]);
    }
}

/// Whether writes into `fb` take the sRGB stores (EXT_framebuffer_sRGB: the enable, and an
/// sRGB color buffer, which is always 8-bit RGBA or RGB).
fn srgb_store(p: &FragmentParams, fb: &Framebuffer) -> bool {
    p.framebuffer_srgb && fb.srgb && matches!(fb.kind, ColorKind::Rgba8 | ColorKind::Rgb8)
}

fn swap_colors(_ctx: &FragCtx, _f: &mut Frags, v: &mut TileView) {
    v.swap_colors();
}

/// The occlusion-count stage, for stage lists built elsewhere (pixel rectangles).
pub fn occlusion_count_stage() -> Stage {
    occlusion_count
}

/// Add the fragments still alive after the depth and stencil tests to the query's count.
fn occlusion_count(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    if let Some(c) = &ctx.state.occlusion {
        c.fetch_add(u64::from(f.mask.count_ones()), std::sync::atomic::Ordering::Relaxed);
    }
}

/// Multiply alpha by the pixel coverage of antialiased points, lines and polygons (after texturing,
/// color sum and fog, 3.11); other primitives pass unchanged.
fn coverage_stage(ctx: &FragCtx, f: &mut Frags, _v: &mut TileView) {
    if !ctx.prim.is_smooth() {
        return;
    }
    for i in bits(f.mask) {
        f.rgba[3][i] *= f.coverage[i];
    }
}

/// Run the stage list over one block, stopping when no fragment is left.
#[inline]
pub fn run(ctx: &FragCtx, frags: &mut Frags, fb: &mut TileView) {
    if let Some(fused) = ctx.state.fused {
        if frags.x0 + 8 <= fb.width() {
            fused(ctx, frags, fb);
            return;
        }
    }
    run_stages(ctx, frags, fb);
}

/// Run the general stage list over one block (what [`run`] does without a fused stage).
#[inline]
pub fn run_stages(ctx: &FragCtx, frags: &mut Frags, fb: &mut TileView) {
    for stage in &ctx.state.stages {
        if frags.mask == 0 {
            return;
        }
        stage(ctx, frags, fb);
    }
}

/// Bit j set when row j of a block's mask has a covered pixel.
#[inline(always)]
pub(crate) fn row_bits(mask: u64) -> u8 {
    let mut t = mask | (mask >> 4);
    t |= t >> 2;
    t |= t >> 1;
    // Bit 8j of t is now the OR of row j; the multiply gathers those eight bits into the
    // top byte (each partial product lands on its own bit, so there are no carries).
    ((t & 0x0101_0101_0101_0101).wrapping_mul(0x0102_0408_1020_4080) >> 56) as u8
}

/// The set bits of a byte of row numbers: with `ALL`, by testing the eight in turn (a loop
/// the compiler unrolls, for blocks whose rows are all or mostly set), else one `trailing_zeros` per set bit (for blocks with a row or two set,
/// whose eight tests would mispredict).
pub(crate) struct Rows<const ALL: bool> {
    r: u8,
    j: usize,
}

impl<const ALL: bool> Rows<ALL> {
    #[inline(always)]
    pub(crate) fn new(r: u8) -> Self {
        Rows { r, j: 0 }
    }
}

impl<const ALL: bool> Iterator for Rows<ALL> {
    type Item = usize;
    #[inline(always)]
    fn next(&mut self) -> Option<usize> {
        if ALL {
            while self.j < 8 {
                let j = self.j;
                self.j += 1;
                if self.r >> j & 1 == 1 {
                    return Some(j);
                }
            }
            None
        } else if self.r == 0 {
            None
        } else {
            let j = self.r.trailing_zeros() as usize;
            self.r &= self.r - 1;
            Some(j)
        }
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

/// `x.max(lo).min(hi)` for `lo <= hi`, neither NaN, as one max and one min instruction
/// (Rust's max/min add a NaN test and a blend each). A NaN `x` gives `lo`, as `max` does;
/// otherwise the result equals max-then-min as a value, and only the sign of a zero
/// result may differ. No output depends on that sign: depth adds 0.5 and truncates, colors
/// are rounded to bytes (`to_u8`, the blend's quantization: round_even(-0.0) is +0.0), and
/// the fog and blend sums of a signed zero with other terms are equal as values.
#[inline(always)]
pub(crate) fn clamp(x: f32, lo: f32, hi: f32) -> f32 {
    let y = if x > lo { x } else { lo };
    if y < hi {
        y
    } else {
        hi
    }
}

/// [`clamp`] for the f64 depth plane.
#[inline(always)]
pub(crate) fn clamp64(x: f64, lo: f64, hi: f64) -> f64 {
    let y = if x > lo { x } else { lo };
    if y < hi {
        y
    } else {
        hi
    }
}

/// Bit i set where lane i is all ones (lanes are all ones or zero).
#[inline(always)]
pub(crate) fn lane_bits(m: &[u32; 8]) -> u8 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of x86-64; the loads read the 32 bytes of `m`.
        unsafe {
            let lo = _mm_loadu_si128(m.as_ptr() as *const __m128i);
            let hi = _mm_loadu_si128(m.as_ptr().add(4) as *const __m128i);
            // Saturating packs keep all-ones lanes all ones (-1) and zeros zero.
            let w = _mm_packs_epi32(lo, hi);
            (_mm_movemask_epi8(_mm_packs_epi16(w, w)) & 0xFF) as u8
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let mut b = 0u8;
        for (i, &v) in m.iter().enumerate() {
            b |= ((v != 0) as u8) << i;
        }
        b
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn row_bits_marks_rows_with_coverage() {
        let mut rng = crate::test_rng::XorShift(0x9e37_79b9_7f4a_7c15);
        for _ in 0..100_000 {
            let seed = rng.next();
            // Random rows emptied, so every row pattern occurs.
            let keep = (seed >> 56) as u8;
            let m = (0..8).fold(0u64, |m, j| {
                if keep >> j & 1 == 1 {
                    m | (seed.rotate_left(j * 8) & (0xFF << (8 * j)))
                } else {
                    m
                }
            });
            let want = (0..8).fold(0u8, |r, j| r | (((m >> (8 * j)) as u8 != 0) as u8) << j);
            assert_eq!(super::row_bits(m), want, "{m:#x}");
            let set = (0..8).filter(|&j| want >> j & 1 == 1).collect::<Vec<_>>();
            assert_eq!(super::Rows::<true>::new(want).collect::<Vec<_>>(), set);
            assert_eq!(super::Rows::<false>::new(want).collect::<Vec<_>>(), set);
        }
        assert_eq!(super::row_bits(0), 0);
        assert_eq!(super::row_bits(!0), 0xFF);
        assert_eq!(super::row_bits(1 << 63), 0x80);
    }
}
