//! Depth test (4.1.6): compare the interpolated window z with the buffer, drop failing
//! fragments, write passing ones when the depth mask is on. Monomorphized per buffer format,
//! comparison and write flag.

use super::{clamp64, FragCtx, Frags, Stage};
use crate::framebuffer::view::{DepthRow, TileView};
use crate::framebuffer::Framebuffer;
use crate::gl::*;

pub(super) trait Cmp {
    fn pass(z: u32, d: u32) -> bool;
}
macro_rules! cmp {
    ($name:ident, |$z:ident, $d:ident| $e:expr) => {
        pub(super) struct $name;
        impl Cmp for $name {
            #[inline(always)]
            fn pass($z: u32, $d: u32) -> bool {
                $e
            }
        }
    };
}
cmp!(Never, |_z, _d| false);
cmp!(Less, |z, d| z < d);
cmp!(Equal, |z, d| z == d);
cmp!(Lequal, |z, d| z <= d);
cmp!(Greater, |z, d| z > d);
cmp!(Notequal, |z, d| z != d);
cmp!(Gequal, |z, d| z >= d);
cmp!(Always, |_z, _d| true);

/// Depth values (buffer units) of the block's 64 fragments, as the depth stage computes them
/// (rows without covered fragments are left as they were).
#[inline(always)]
pub fn block_depth(ctx: &FragCtx, f: &Frags, d32: bool, out: &mut [u32; 64]) {
    if ctx.state.pixels.as_ref().is_some_and(|img| img.block_depth(f, out)) {
        return;
    }
    if d32 {
        block_depth_fmt::<true>(ctx, f, out)
    } else {
        block_depth_fmt::<false>(ctx, f, out)
    }
}

#[inline(always)]
fn block_depth_fmt<const D32: bool>(ctx: &FragCtx, f: &Frags, out: &mut [u32; 64]) {
    let z = &ctx.prim.z;
    let base = z.a0 + z.dx * (f.x0 - ctx.prim.ref_x) as f64 + z.dy * (f.y0 - ctx.prim.ref_y) as f64;
    for j in 0..8 {
        if (f.mask >> (8 * j)) as u8 == 0 {
            continue;
        }
        let row_z = base + z.dy * j as f64;
        for i in 0..8 {
            let zz = clamp64(row_z + z.dx * i as f64, z.min, z.max) + 0.5;
            out[j * 8 + i] = if D32 {
                zz as u32
            } else {
                // SAFETY: as in test_fmt: 0 <= z.min <= z.max <= 2^24 - 1, and max/min map
                // NaN to z.min, so zz is finite and below 2^31 (the same value as `as i32`).
                unsafe { zz.to_int_unchecked::<i32>() as u32 }
            };
        }
    }
}

/// Test one row of up to 8 fragments (`rm` = covered bits); returns the passing bits and
/// writes their depth when `WRITE`. Branch-free selects so it vectorizes.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn row_test<T: Copy, C: Cmp, const WRITE: bool>(
    row: &mut [T],
    zs: &[u32; 8],
    rm: u8,
    load: impl Fn(T) -> u32,
    store: impl Fn(u32) -> T,
) -> u8 {
    // All-ones lanes where the fragment passes, their bits gathered at once
    // (`super::lane_bits`).
    let mut lanes = [0u32; 8];
    if let Ok(row) = <&mut [T; 8]>::try_from(&mut *row) {
        // A whole row: fixed-length lane loops, which vectorize (the slice loop below did not).
        let mut old = [0u32; 8];
        for i in 0..8 {
            old[i] = load(row[i]);
        }
        for i in 0..8 {
            let ok = (((rm as u32) >> i) & 1 != 0) & C::pass(zs[i], old[i]);
            lanes[i] = (ok as u32).wrapping_neg();
            old[i] = (zs[i] & lanes[i]) | (old[i] & !lanes[i]);
        }
        if WRITE {
            for i in 0..8 {
                row[i] = store(old[i]);
            }
        }
        return super::lane_bits(&lanes);
    }
    for (i, d) in row.iter_mut().enumerate() {
        let ok = (((rm as u32) >> i) & 1 != 0) & C::pass(zs[i], load(*d));
        lanes[i] = (ok as u32).wrapping_neg();
        if WRITE {
            *d = if ok { store(zs[i]) } else { *d };
        }
    }
    super::lane_bits(&lanes)
}

/// The depth test over one block, a row of 8 at a time. Depth values come from the plane
/// evaluated in f64 at the block corner and stepped in f64 (exact enough for 32-bit
/// buffers), clamped to the primitive's depth range so no value leaves [0, 2^bits - 1], and
/// rounded to buffer units.
#[inline(always)]
fn test_body<C: Cmp, const WRITE: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    if v.depth_bits() == 32 {
        test_fmt::<C, WRITE, true>(ctx, f, v)
    } else {
        test_fmt::<C, WRITE, false>(ctx, f, v)
    }
}

#[inline(always)]
fn test_fmt<C: Cmp, const WRITE: bool, const D32: bool>(ctx: &FragCtx, f: &mut Frags, v: &mut TileView) {
    let n = ((v.width() - f.x0) as usize).min(8);
    let d32 = D32;
    let z = &ctx.prim.z;
    let base = z.a0 + z.dx * (f.x0 - ctx.prim.ref_x) as f64 + z.dy * (f.y0 - ctx.prim.ref_y) as f64;
    let mut mask = 0u64;
    for j in 0..8 {
        let rm = (f.mask >> (8 * j)) as u8;
        if rm == 0 {
            continue;
        }
        let row_z = base + z.dy * j as f64;
        let mut zs = [0u32; 8];
        for (i, out) in zs.iter_mut().enumerate() {
            // clamp64: one max and one min instruction, so the row vectorizes (the value
            // of max-then-min; a NaN becomes z.min as with max).
            let zz = clamp64(row_z + z.dx * i as f64, z.min, z.max) + 0.5;
            *out = if d32 {
                zz as u32
            } else {
                // SAFETY: setup guarantees 0 <= z.min <= z.max <= 2^24 - 1 (finite), and
                // max/min map NaN to z.min, so zz is finite and below 2^31.
                unsafe { zz.to_int_unchecked::<i32>() as u32 }
            };
        }
        let pass = match v.depth(f.x0, f.y0 + j, n) {
            Some(DepthRow::D16(r)) => row_test::<u16, C, WRITE>(r, &zs, rm, |d| d as u32, |x| x as u16),
            Some(DepthRow::D24(r)) | Some(DepthRow::D32(r)) => row_test::<u32, C, WRITE>(r, &zs, rm, |d| d, |x| x),
            None => rm,
        };
        mask |= (pass as u64) << (8 * j);
    }
    f.mask = mask;
}

fn test<C: Cmp, const WRITE: bool>(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    test_body::<C, WRITE>(ctx, f, fb)
}

#[cfg(target_arch = "x86_64")]
/// # Safety
/// The CPU supports AVX2 (callers check `use_avx2()`); an unsafe fn so that it builds
/// with Rust 1.80 (safe `#[target_feature]` functions need 1.86).
#[target_feature(enable = "avx2")]
unsafe fn test_avx2_tf<C: Cmp, const WRITE: bool>(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    test_body::<C, WRITE>(ctx, f, fb)
}

#[cfg(target_arch = "x86_64")]
fn test_avx2<C: Cmp, const WRITE: bool>(ctx: &FragCtx, f: &mut Frags, fb: &mut TileView) {
    // SAFETY: only chosen by `with_cmp` when the CPU has AVX2 (base::cpu::use_avx2).
    unsafe { test_avx2_tf::<C, WRITE>(ctx, f, fb) }
}

fn with_cmp<C: Cmp>(write: bool) -> Stage {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        return if write { test_avx2::<C, true> } else { test_avx2::<C, false> };
    }
    if write {
        test::<C, true>
    } else {
        test::<C, false>
    }
}

/// The depth stage for `func`; None when the stage would do nothing (ALWAYS without write).
pub fn choose(func: GLenum, write: bool, _fb: &Framebuffer) -> Option<Stage> {
    if func == GL_ALWAYS && !write {
        return None;
    }
    Some(match func {
        GL_NEVER => with_cmp::<Never>(write),
        GL_LESS => with_cmp::<Less>(write),
        GL_EQUAL => with_cmp::<Equal>(write),
        GL_LEQUAL => with_cmp::<Lequal>(write),
        GL_GREATER => with_cmp::<Greater>(write),
        GL_NOTEQUAL => with_cmp::<Notequal>(write),
        GL_GEQUAL => with_cmp::<Gequal>(write),
        _ => with_cmp::<Always>(write),
    })
}
