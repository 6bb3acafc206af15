//! EGL configs: the GLX configs of `glx::config` (one table for both APIs), seen through
//! EGL's attributes, and eglChooseConfig's matching and sort order (EGL 1.5, 3.4.1).
//! An EGLConfig is a pointer to the interned `FbConfig`, as a GLXFBConfig is.
//!
//! A display lists the double-buffered configs its GLX screen lists (EGL has no single
//! buffered configs: a window surface always has a back buffer, EGL_RENDER_BUFFER says
//! which one a context draws into); a display with no X server has the one off-screen
//! config (`glx::config::offscreen_configs`), for pbuffers.

use super::enums::*;
use crate::glx::config::{FbConfig, ACCUM_BITS, DEPTH_BITS, STENCIL_BITS};
use crate::glx::xlib;
use std::ffi::c_int;

/// The client APIs a config renders (and is conformant for): desktop OpenGL and OpenGL ES
/// 1.x (Mesa's llvmpipe reports 0x4d, adding ES 2 and 3, which softgl does not have).
pub const RENDERABLE: c_int = EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT;

/// The value of `attr` for config `c` (on an X11 display when `x11`), None if `attr` is no
/// config attribute (EGL 1.5 table 3.1).
pub fn attrib(c: &FbConfig, attr: c_int, x11: bool) -> Option<c_int> {
    let _ = ACCUM_BITS; // EGL has no accumulation attribute; the buffers have one anyway.
    Some(match attr {
        // R + G + B + A, as the spec defines it for RGB buffers.
        EGL_BUFFER_SIZE => 32,
        EGL_RED_SIZE | EGL_GREEN_SIZE | EGL_BLUE_SIZE | EGL_ALPHA_SIZE => 8,
        EGL_LUMINANCE_SIZE | EGL_ALPHA_MASK_SIZE => 0,
        EGL_DEPTH_SIZE => DEPTH_BITS,
        EGL_STENCIL_SIZE => STENCIL_BITS,
        EGL_COLOR_BUFFER_TYPE => EGL_RGB_BUFFER,
        EGL_BIND_TO_TEXTURE_RGB | EGL_BIND_TO_TEXTURE_RGBA => 0,
        EGL_CONFIG_CAVEAT => EGL_NONE,
        EGL_CONFIG_ID => c.id,
        EGL_CONFORMANT | EGL_RENDERABLE_TYPE => RENDERABLE,
        EGL_LEVEL => 0,
        EGL_MAX_PBUFFER_WIDTH | EGL_MAX_PBUFFER_HEIGHT => crate::context::MAX_SIZE,
        EGL_MAX_PBUFFER_PIXELS => crate::context::MAX_SIZE.saturating_mul(crate::context::MAX_SIZE),
        // Presentation never waits for a vertical blank (XPutImage at each swap), which is
        // swap interval 0; eglSwapInterval clamps to this range (3.10.3).
        EGL_MIN_SWAP_INTERVAL | EGL_MAX_SWAP_INTERVAL => 0,
        EGL_NATIVE_RENDERABLE => x11 as c_int,
        EGL_NATIVE_VISUAL_ID => {
            if x11 {
                c.visualid as c_int
            } else {
                0
            }
        }
        EGL_NATIVE_VISUAL_TYPE => {
            if !x11 {
                EGL_NONE
            } else if c.class == xlib::TRUE_COLOR {
                xlib::TRUE_COLOR
            } else {
                xlib::DIRECT_COLOR
            }
        }
        // The GLX table's multisample configs (4 samples) carry theirs.
        EGL_SAMPLES => c.samples,
        EGL_SAMPLE_BUFFERS => (c.samples > 0) as c_int,
        EGL_SURFACE_TYPE => surface_type(x11),
        EGL_TRANSPARENT_TYPE => EGL_NONE,
        EGL_TRANSPARENT_RED_VALUE | EGL_TRANSPARENT_GREEN_VALUE | EGL_TRANSPARENT_BLUE_VALUE => 0,
        _ => return None,
    })
}

/// Windows and pixmaps on X11, pbuffers everywhere; the back buffer is kept as it was after
/// a swap (the swap copies it out), so EGL_BUFFER_PRESERVED is available.
pub fn surface_type(x11: bool) -> c_int {
    let native = if x11 { EGL_WINDOW_BIT | EGL_PIXMAP_BIT } else { 0 };
    native | EGL_PBUFFER_BIT | EGL_SWAP_BEHAVIOR_PRESERVED_BIT
}

/// How eglChooseConfig compares an attribute (table 3.4).
#[derive(Clone, Copy, PartialEq)]
enum Rule {
    AtLeast,
    Exact,
    Mask,
    /// Accepted but not compared (EGL_MAX_PBUFFER_*).
    Ignored,
}

/// Whether `attr` is an attribute of table 3.4 (eglChooseConfig's list may hold it).
pub fn is_attribute(attr: c_int) -> bool {
    rule(attr).is_some()
}

fn rule(attr: c_int) -> Option<(Rule, c_int)> {
    use Rule::*;
    Some(match attr {
        EGL_BUFFER_SIZE | EGL_RED_SIZE | EGL_GREEN_SIZE | EGL_BLUE_SIZE | EGL_LUMINANCE_SIZE | EGL_ALPHA_SIZE
        | EGL_ALPHA_MASK_SIZE | EGL_DEPTH_SIZE | EGL_STENCIL_SIZE | EGL_SAMPLE_BUFFERS | EGL_SAMPLES => (AtLeast, 0),
        EGL_BIND_TO_TEXTURE_RGB | EGL_BIND_TO_TEXTURE_RGBA | EGL_CONFIG_CAVEAT | EGL_CONFIG_ID => {
            (Exact, EGL_DONT_CARE)
        }
        EGL_COLOR_BUFFER_TYPE => (Exact, EGL_RGB_BUFFER),
        EGL_CONFORMANT => (Mask, 0),
        EGL_LEVEL => (Exact, 0),
        EGL_MAX_PBUFFER_WIDTH | EGL_MAX_PBUFFER_HEIGHT | EGL_MAX_PBUFFER_PIXELS => (Ignored, 0),
        EGL_MAX_SWAP_INTERVAL | EGL_MIN_SWAP_INTERVAL | EGL_NATIVE_RENDERABLE | EGL_NATIVE_VISUAL_TYPE => {
            (Exact, EGL_DONT_CARE)
        }
        // Ignored by EGL 1.5; matched exactly on X11 as EGL_MESA_x11_native_visual_id says
        // (listed in that display's extensions), which is what programs that pass the
        // visual of their window expect.
        EGL_NATIVE_VISUAL_ID => (Exact, EGL_DONT_CARE),
        EGL_RENDERABLE_TYPE => (Mask, EGL_OPENGL_ES_BIT),
        EGL_SURFACE_TYPE => (Mask, EGL_WINDOW_BIT),
        EGL_TRANSPARENT_TYPE => (Exact, EGL_NONE),
        EGL_TRANSPARENT_RED_VALUE | EGL_TRANSPARENT_GREEN_VALUE | EGL_TRANSPARENT_BLUE_VALUE => (Exact, EGL_DONT_CARE),
        EGL_MATCH_NATIVE_PIXMAP => (Ignored, EGL_NONE),
        _ => return None,
    })
}

/// An eglChooseConfig request: every attribute of table 3.4 with its value.
pub struct Request {
    pairs: Vec<(c_int, c_int)>,
}

impl Request {
    /// The request of an attribute list (None-terminated pairs already read), or
    /// EGL_BAD_ATTRIBUTE for an attribute that is none. EGL_MATCH_NATIVE_PIXMAP is the
    /// caller's to apply (it needs the display: `egl::choose_config`).
    pub fn new(list: &[(c_int, c_int)]) -> Result<Request, c_int> {
        let mut pairs: Vec<(c_int, c_int)> = Vec::new();
        for &(a, v) in list {
            if rule(a).is_none() {
                return Err(EGL_BAD_ATTRIBUTE);
            }
            match pairs.iter_mut().find(|p| p.0 == a) {
                Some(p) => p.1 = v,
                None => pairs.push((a, v)),
            }
        }
        Ok(Request { pairs })
    }

    fn get(&self, attr: c_int) -> c_int {
        self.pairs.iter().find(|p| p.0 == attr).map_or_else(|| rule(attr).map_or(0, |r| r.1), |p| p.1)
    }

    pub fn matches(&self, c: &FbConfig, x11: bool) -> bool {
        // EGL_CONFIG_ID other than EGL_DONT_CARE: every other attribute is ignored.
        let id = self.get(EGL_CONFIG_ID);
        if id != EGL_DONT_CARE {
            return c.id == id;
        }
        let rgb_transparency = self.get(EGL_TRANSPARENT_TYPE) == EGL_TRANSPARENT_RGB;
        let attrs = [
            EGL_BUFFER_SIZE,
            EGL_RED_SIZE,
            EGL_GREEN_SIZE,
            EGL_BLUE_SIZE,
            EGL_LUMINANCE_SIZE,
            EGL_ALPHA_SIZE,
            EGL_ALPHA_MASK_SIZE,
            EGL_DEPTH_SIZE,
            EGL_STENCIL_SIZE,
            EGL_SAMPLE_BUFFERS,
            EGL_SAMPLES,
            EGL_BIND_TO_TEXTURE_RGB,
            EGL_BIND_TO_TEXTURE_RGBA,
            EGL_CONFIG_CAVEAT,
            EGL_COLOR_BUFFER_TYPE,
            EGL_CONFORMANT,
            EGL_LEVEL,
            EGL_MAX_SWAP_INTERVAL,
            EGL_MIN_SWAP_INTERVAL,
            EGL_NATIVE_RENDERABLE,
            EGL_NATIVE_VISUAL_TYPE,
            EGL_NATIVE_VISUAL_ID,
            EGL_RENDERABLE_TYPE,
            EGL_SURFACE_TYPE,
            EGL_TRANSPARENT_TYPE,
            EGL_TRANSPARENT_RED_VALUE,
            EGL_TRANSPARENT_GREEN_VALUE,
            EGL_TRANSPARENT_BLUE_VALUE,
        ];
        attrs.iter().all(|&a| {
            let want = self.get(a);
            if want == EGL_DONT_CARE {
                return true;
            }
            // The transparent values count only with EGL_TRANSPARENT_RGB asked for.
            if matches!(a, EGL_TRANSPARENT_RED_VALUE | EGL_TRANSPARENT_GREEN_VALUE | EGL_TRANSPARENT_BLUE_VALUE)
                && !rgb_transparency
            {
                return true;
            }
            // The visual id is matched on X11 only (elsewhere configs have none).
            if a == EGL_NATIVE_VISUAL_ID && !x11 {
                return true;
            }
            let Some(have) = attrib(c, a, x11) else { return false };
            match rule(a).map(|r| r.0) {
                Some(Rule::AtLeast) => have >= want,
                Some(Rule::Exact) => have == want,
                Some(Rule::Mask) => have & want == want,
                _ => true,
            }
        })
    }

    /// The sort key of 3.4.1.2: caveat, buffer type, more of the requested color bits,
    /// smaller buffer, sample buffers, samples, depth, stencil, alpha mask, visual type,
    /// then config id.
    fn key(&self, c: &FbConfig, x11: bool) -> [i64; 11] {
        let a = |attr| i64::from(attrib(c, attr, x11).unwrap_or(0));
        let caveat = match attrib(c, EGL_CONFIG_CAVEAT, x11) {
            Some(EGL_SLOW_CONFIG) => 1,
            Some(EGL_NON_CONFORMANT_CONFIG) => 2,
            _ => 0,
        };
        let color: i64 = [EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE, EGL_LUMINANCE_SIZE]
            .iter()
            .filter(|&&x| {
                let w = self.get(x);
                w != 0 && w != EGL_DONT_CARE
            })
            .map(|&x| a(x))
            .sum();
        [
            caveat,
            (a(EGL_COLOR_BUFFER_TYPE) != i64::from(EGL_RGB_BUFFER)) as i64,
            -color,
            a(EGL_BUFFER_SIZE),
            a(EGL_SAMPLE_BUFFERS),
            a(EGL_SAMPLES),
            a(EGL_DEPTH_SIZE),
            a(EGL_STENCIL_SIZE),
            a(EGL_ALPHA_MASK_SIZE),
            // "Implementation-defined": TrueColor first, as the GLX screen lists them.
            (c.class != xlib::TRUE_COLOR) as i64,
            i64::from(c.id),
        ]
    }

    /// The matching configs of `configs`, best first.
    pub fn choose(&self, configs: &[&'static FbConfig], x11: bool) -> Vec<&'static FbConfig> {
        let mut v: Vec<&'static FbConfig> = configs.iter().copied().filter(|c| self.matches(c, x11)).collect();
        v.sort_by_key(|c| self.key(c, x11));
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(id: c_int, class: c_int) -> FbConfig {
        FbConfig {
            id,
            screen: 0,
            visualid: 0x21 + id as std::ffi::c_ulong,
            class,
            depth: 24,
            format: crate::gl::GL_RGBA,
            double: true,
            samples: 0,
            listed: true,
            red_mask: 0xff,
            green_mask: 0xff00,
            blue_mask: 0xff0000,
        }
    }

    #[test]
    fn defaults_ask_for_es_and_windows() {
        let c = cfg(1, xlib::TRUE_COLOR);
        // The default EGL_RENDERABLE_TYPE is EGL_OPENGL_ES_BIT, which every config has.
        assert!(Request::new(&[]).unwrap().matches(&c, true));
        assert!(!Request::new(&[(EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT)]).unwrap().matches(&c, true));
        let gl = Request::new(&[(EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT)]).unwrap();
        assert!(gl.matches(&c, true));
        // No window bit off X11.
        assert!(!gl.matches(&c, false));
        let pb = Request::new(&[(EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT), (EGL_SURFACE_TYPE, EGL_PBUFFER_BIT)]).unwrap();
        assert!(pb.matches(&c, false));
    }

    #[test]
    fn sizes_at_least_and_exact_ids() {
        let c = cfg(1, xlib::TRUE_COLOR);
        let r = |l: &[(c_int, c_int)]| {
            let mut v = vec![(EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT)];
            v.extend_from_slice(l);
            Request::new(&v).unwrap().matches(&c, true)
        };
        assert!(r(&[(EGL_DEPTH_SIZE, 24), (EGL_STENCIL_SIZE, 1), (EGL_RED_SIZE, 8)]));
        assert!(!r(&[(EGL_DEPTH_SIZE, 32)]));
        assert!(!r(&[(EGL_SAMPLES, 1)]));
        assert!(r(&[(EGL_NATIVE_VISUAL_ID, 0x22)]));
        assert!(!r(&[(EGL_NATIVE_VISUAL_ID, 0x23)]));
        assert!(r(&[(EGL_NATIVE_VISUAL_ID, EGL_DONT_CARE)]));
        // EGL_CONFIG_ID overrides everything else (even the ES default).
        assert!(Request::new(&[(EGL_CONFIG_ID, 1), (EGL_DEPTH_SIZE, 99)]).unwrap().matches(&c, true));
        assert_eq!(Request::new(&[(0x7777, 1)]).err(), Some(EGL_BAD_ATTRIBUTE));
    }

    #[test]
    fn sort_puts_truecolor_then_lower_ids_first() {
        let a: &'static FbConfig = Box::leak(Box::new(cfg(3, xlib::DIRECT_COLOR)));
        let b: &'static FbConfig = Box::leak(Box::new(cfg(2, xlib::TRUE_COLOR)));
        let c: &'static FbConfig = Box::leak(Box::new(cfg(1, xlib::TRUE_COLOR)));
        let r = Request::new(&[(EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT)]).unwrap();
        let ids: Vec<c_int> = r.choose(&[a, b, c], true).iter().map(|c| c.id).collect();
        assert_eq!(ids, vec![1, 2, 3]);
    }
}
