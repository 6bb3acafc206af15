//! Depth test (4.1.6): compare the interpolated window z with the buffer, drop failing
//! fragments, write passing ones when the depth mask is on. Monomorphized per buffer format,
//! comparison and write flag.

use super::{bits, FragCtx, Frags, Stage};
use crate::framebuffer::{DepthData, Framebuffer};
use crate::gl::*;

trait Cmp {
    fn pass(z: u32, d: u32) -> bool;
}
macro_rules! cmp {
    ($name:ident, |$z:ident, $d:ident| $e:expr) => {
        struct $name;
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

/// Depth values of the block's covered fragments, rounded to buffer units. The plane is
/// evaluated in f64 at the block corner, then stepped in f64 (exact enough for 32 bits) and
/// clamped to the primitive's depth range, so no value leaves [0, 2^bits - 1].
#[inline(always)]
pub fn block_depth(ctx: &FragCtx, f: &Frags, out: &mut [u32; 64]) {
    let z = &ctx.prim.z;
    let bx = (f.x0 - ctx.prim.ref_x) as f64;
    let by = (f.y0 - ctx.prim.ref_y) as f64;
    let base = z.a0 + z.dx * bx + z.dy * by;
    for j in 0..8 {
        let row = base + z.dy * j as f64;
        for i in 0..8 {
            let v = (row + z.dx * i as f64).max(z.min).min(z.max);
            out[j * 8 + i] = (v + 0.5) as u32;
        }
    }
}

fn run_on<T: Copy, C: Cmp, const WRITE: bool>(
    buf: &mut [T],
    f: &mut Frags,
    w: usize,
    z: &[u32; 64],
    load: impl Fn(T) -> u32,
    store: impl Fn(u32) -> T,
) {
    let base = f.y0 as usize * w + f.x0 as usize;
    let mut mask = f.mask;
    for i in bits(f.mask) {
        let idx = base + (i >> 3) * w + (i & 7);
        if C::pass(z[i], load(buf[idx])) {
            if WRITE {
                buf[idx] = store(z[i]);
            }
        } else {
            mask &= !(1u64 << i);
        }
    }
    f.mask = mask;
}

fn test<C: Cmp, const WRITE: bool>(ctx: &FragCtx, f: &mut Frags, fb: &mut Framebuffer) {
    let mut z = [0u32; 64];
    block_depth(ctx, f, &mut z);
    let w = fb.width as usize;
    match fb.depth.as_mut() {
        Some(DepthData::D16(b)) => run_on::<u16, C, WRITE>(b, f, w, &z, |d| d as u32, |v| v as u16),
        Some(DepthData::D24(b)) | Some(DepthData::D32(b)) => run_on::<u32, C, WRITE>(b, f, w, &z, |d| d, |v| v),
        None => {}
    }
}

fn with_cmp<C: Cmp>(write: bool) -> Stage {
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
