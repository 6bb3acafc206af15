//! GLX_MESA_query_renderer: what a program may learn of the renderer before (or after)
//! making a context. softgl has one renderer per screen, the software one, which draws in
//! system memory; its answers are those of Mesa's software renderers in kind (no vendor or
//! device id, not accelerated, unified memory, the memory being the machine's) with
//! softgl's versions: the compatibility profile 1.5, no core or ES profile.

use std::ffi::{c_int, CStr};

pub const GLX_RENDERER_VENDOR_ID_MESA: c_int = 0x8183;
pub const GLX_RENDERER_DEVICE_ID_MESA: c_int = 0x8184;
pub const GLX_RENDERER_VERSION_MESA: c_int = 0x8185;
pub const GLX_RENDERER_ACCELERATED_MESA: c_int = 0x8186;
pub const GLX_RENDERER_VIDEO_MEMORY_MESA: c_int = 0x8187;
pub const GLX_RENDERER_UNIFIED_MEMORY_ARCHITECTURE_MESA: c_int = 0x8188;
pub const GLX_RENDERER_PREFERRED_PROFILE_MESA: c_int = 0x8189;
pub const GLX_RENDERER_OPENGL_CORE_PROFILE_VERSION_MESA: c_int = 0x818A;
pub const GLX_RENDERER_OPENGL_COMPATIBILITY_PROFILE_VERSION_MESA: c_int = 0x818B;
pub const GLX_RENDERER_OPENGL_ES_PROFILE_VERSION_MESA: c_int = 0x818C;
pub const GLX_RENDERER_OPENGL_ES2_PROFILE_VERSION_MESA: c_int = 0x818D;
/// GLX_ARB_create_context_profile's compatibility bit.
const COMPATIBILITY_PROFILE_BIT: u32 = 2;
/// The id value of a renderer that has none (a PCI id): Mesa's software renderers' answer.
const NO_ID: u32 = 0xFFFF_FFFF;

/// The values of integer attribute `attr` (1 to 3 of them), None for an unknown attribute.
pub fn integer(attr: c_int) -> Option<Vec<u32>> {
    let v = |s: &str| s.parse::<u32>().unwrap_or(0);
    Some(match attr {
        GLX_RENDERER_VENDOR_ID_MESA | GLX_RENDERER_DEVICE_ID_MESA => vec![NO_ID],
        GLX_RENDERER_VERSION_MESA => vec![
            v(env!("CARGO_PKG_VERSION_MAJOR")),
            v(env!("CARGO_PKG_VERSION_MINOR")),
            v(env!("CARGO_PKG_VERSION_PATCH")),
        ],
        GLX_RENDERER_ACCELERATED_MESA => vec![0],
        GLX_RENDERER_VIDEO_MEMORY_MESA => vec![memory_mb()],
        GLX_RENDERER_UNIFIED_MEMORY_ARCHITECTURE_MESA => vec![1],
        GLX_RENDERER_PREFERRED_PROFILE_MESA => vec![COMPATIBILITY_PROFILE_BIT],
        GLX_RENDERER_OPENGL_COMPATIBILITY_PROFILE_VERSION_MESA => vec![1, 5],
        GLX_RENDERER_OPENGL_CORE_PROFILE_VERSION_MESA
        | GLX_RENDERER_OPENGL_ES_PROFILE_VERSION_MESA
        | GLX_RENDERER_OPENGL_ES2_PROFILE_VERSION_MESA => vec![0, 0],
        _ => return None,
    })
}

/// The string attribute `attr`: the vendor and the renderer name (glGetString's), None for
/// any other attribute.
pub fn string(attr: c_int) -> Option<&'static CStr> {
    let s: &'static [u8] = match attr {
        GLX_RENDERER_VENDOR_ID_MESA => crate::capi::state::VENDOR,
        GLX_RENDERER_DEVICE_ID_MESA => crate::capi::state::RENDERER,
        _ => return None,
    };
    CStr::from_bytes_with_nul(s).ok()
}

/// The machine's memory in MiB (what a software renderer draws into; llvmpipe reports the
/// same kind of figure).
fn memory_mb() -> u32 {
    // SAFETY: sysconf takes no pointers.
    let (pages, size) = unsafe { (libc::sysconf(libc::_SC_PHYS_PAGES), libc::sysconf(libc::_SC_PAGESIZE)) };
    if pages <= 0 || size <= 0 {
        return 0;
    }
    ((pages as u64).saturating_mul(size as u64) >> 20).min(u32::MAX as u64) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_counts_are_the_extensions() {
        for (attr, n) in [
            (GLX_RENDERER_VENDOR_ID_MESA, 1),
            (GLX_RENDERER_VERSION_MESA, 3),
            (GLX_RENDERER_OPENGL_COMPATIBILITY_PROFILE_VERSION_MESA, 2),
            (GLX_RENDERER_PREFERRED_PROFILE_MESA, 1),
        ] {
            assert_eq!(integer(attr).map(|v| v.len()), Some(n), "{attr:#x}");
        }
        assert_eq!(integer(GLX_RENDERER_OPENGL_COMPATIBILITY_PROFILE_VERSION_MESA), Some(vec![1, 5]));
        assert!(integer(0x818E).is_none() && string(GLX_RENDERER_VERSION_MESA).is_none());
        assert!(memory_mb() > 0);
    }
}
