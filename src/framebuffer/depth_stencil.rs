//! glReadPixels of DEPTH_STENCIL (EXT_packed_depth_stencil): depth and stencil buffers read
//! together as UNSIGNED_INT_24_8 groups, depth through the depth scale and bias, stencil
//! through the index shift, offset and stencil map when pixel transfer is not the identity.
//! A 24-bit depth buffer's values are written as they are; other depth buffers' are
//! rescaled to 24 bits, rounded to nearest.

use super::Framebuffer;
use crate::gl::*;
use crate::pixel::transfer::Transfer;
use crate::pixel::PixelStore;
use crate::texture::upload::depth_stencil::{pack_some, to_depth24};
use crate::texture::upload::ClientImage;

/// Read the `w` x `h` rectangle at (x, y) into `dst` (which the pack state's extent for this
/// image must fit); pixels outside the framebuffer are left untouched. The framebuffer has a
/// depth and a stencil buffer (GL_INVALID_OPERATION otherwise).
#[allow(clippy::too_many_arguments)]
pub fn read(
    fb: &Framebuffer,
    (x, y, w, h): (i32, i32, i32, i32),
    pack: &PixelStore,
    transfer: Option<&Transfer>,
    dst: &mut [u8],
) -> Result<(), GLenum> {
    let (Some(depth), Some(stencil)) = (fb.depth.as_ref(), fb.stencil.as_ref()) else {
        return Err(GL_INVALID_OPERATION);
    };
    let img =
        ClientImage { dims: 2, width: w, height: h, depth: 1, format: GL_DEPTH_STENCIL, ty: GL_UNSIGNED_INT_24_8 };
    let max = depth.max_value();
    let (fw, fh) = (fb.width as i64, fb.height as i64);
    pack_some(&img, pack, dst, |i| {
        let (sx, sy) = (x as i64 + (i % w as usize) as i64, y as i64 + (i / w as usize) as i64);
        if sx < 0 || sy < 0 || sx >= fw || sy >= fh {
            return None;
        }
        let k = (sy * fw + sx) as usize;
        let (d, s) = (depth.get(k), stencil[k]);
        Some(match transfer {
            None if max == 0xFF_FFFF => (d, s),
            None => (to_depth24(d as f64 / max as f64), s),
            Some(t) => {
                (to_depth24(t.depth((d as f64 / max as f64) as f32) as f64), t.stencil(s as i64).clamp(0, 255) as u8)
            }
        })
    })
}
