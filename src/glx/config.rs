//! Visuals and FBConfigs. Every TrueColor or DirectColor visual of depth 24 or 32 whose
//! pixels are 32 bits with 8-bit red, green and blue in byte lanes is usable; each has one
//! config (RGBA 8888, depth 24, stencil 8, accumulation 16 per channel), double buffered or
//! single buffered by the parity of its place among the visuals of its kind, so that
//! glXGetConfig on a visual always has one true answer. GLX_BUFFER_SIZE is the visual's
//! depth. The configs listed by
//! glXGetFBConfigs are the first double- and single-buffered one of each kind (a kind with a
//! single visual lists it twice, once single buffered). Configs are interned: a GLXFBConfig
//! is a pointer to a `FbConfig` that lives as long as the process.

use super::xlib::{self, Display, XVisualInfo};
use crate::framebuffer::copy_out::OSMESA_BGRA;
use crate::gl::*;
use std::ffi::{c_int, c_ulong};
use std::sync::Mutex;

pub const GLX_USE_GL: c_int = 1;
pub const GLX_BUFFER_SIZE: c_int = 2;
pub const GLX_LEVEL: c_int = 3;
pub const GLX_RGBA: c_int = 4;
pub const GLX_DOUBLEBUFFER: c_int = 5;
pub const GLX_STEREO: c_int = 6;
pub const GLX_AUX_BUFFERS: c_int = 7;
pub const GLX_RED_SIZE: c_int = 8;
pub const GLX_GREEN_SIZE: c_int = 9;
pub const GLX_BLUE_SIZE: c_int = 10;
pub const GLX_ALPHA_SIZE: c_int = 11;
pub const GLX_DEPTH_SIZE: c_int = 12;
pub const GLX_STENCIL_SIZE: c_int = 13;
pub const GLX_ACCUM_RED_SIZE: c_int = 14;
pub const GLX_ACCUM_GREEN_SIZE: c_int = 15;
pub const GLX_ACCUM_BLUE_SIZE: c_int = 16;
pub const GLX_ACCUM_ALPHA_SIZE: c_int = 17;
pub const GLX_CONFIG_CAVEAT: c_int = 0x20;
pub const GLX_X_VISUAL_TYPE: c_int = 0x22;
pub const GLX_TRANSPARENT_TYPE: c_int = 0x23;
pub const GLX_TRANSPARENT_INDEX_VALUE: c_int = 0x24;
pub const GLX_TRANSPARENT_RED_VALUE: c_int = 0x25;
pub const GLX_TRANSPARENT_GREEN_VALUE: c_int = 0x26;
pub const GLX_TRANSPARENT_BLUE_VALUE: c_int = 0x27;
pub const GLX_TRANSPARENT_ALPHA_VALUE: c_int = 0x28;
pub const GLX_DONT_CARE: c_int = -1;
pub const GLX_NONE: c_int = 0x8000;
pub const GLX_TRUE_COLOR: c_int = 0x8002;
pub const GLX_DIRECT_COLOR: c_int = 0x8003;
pub const GLX_VISUAL_ID: c_int = 0x800B;
pub const GLX_SCREEN: c_int = 0x800C;
pub const GLX_DRAWABLE_TYPE: c_int = 0x8010;
pub const GLX_RENDER_TYPE: c_int = 0x8011;
pub const GLX_X_RENDERABLE: c_int = 0x8012;
pub const GLX_FBCONFIG_ID: c_int = 0x8013;
pub const GLX_RGBA_TYPE: c_int = 0x8014;
pub const GLX_MAX_PBUFFER_WIDTH: c_int = 0x8016;
pub const GLX_MAX_PBUFFER_HEIGHT: c_int = 0x8017;
pub const GLX_MAX_PBUFFER_PIXELS: c_int = 0x8018;
pub const GLX_WINDOW_BIT: c_int = 1;
pub const GLX_PIXMAP_BIT: c_int = 2;
pub const GLX_PBUFFER_BIT: c_int = 4;
pub const GLX_RGBA_BIT: c_int = 1;
pub const GLX_SAMPLE_BUFFERS: c_int = 100000;
pub const GLX_SAMPLES: c_int = 100001;
/// GLX_ARB/EXT_framebuffer_sRGB's attribute (both extensions give it this value).
pub const GLX_FRAMEBUFFER_SRGB_CAPABLE_EXT: c_int = 0x20B2;

pub const GLX_BAD_SCREEN: c_int = 1;
pub const GLX_BAD_ATTRIBUTE: c_int = 2;
pub const GLX_NO_EXTENSION: c_int = 3;
pub const GLX_BAD_VISUAL: c_int = 4;

pub const DEPTH_BITS: c_int = 24;
pub const STENCIL_BITS: c_int = 8;
pub const ACCUM_BITS: c_int = 16;
/// The samples of a multisample config: the framebuffer objects' only count (4, llvmpipe's
/// positions, see `raster::multisample`), so windows and renderbuffers rasterize alike.
pub const MULTISAMPLE_SAMPLES: c_int = 4;

/// One framebuffer configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FbConfig {
    /// GLX_FBCONFIG_ID, unique in the process.
    pub id: c_int,
    pub screen: c_int,
    pub visualid: c_ulong,
    /// X visual class (TrueColor 4, DirectColor 5).
    pub class: c_int,
    /// X depth of the visual (24 or 32).
    pub depth: c_int,
    /// OSMESA_BGRA (red in bits 16..24 of the pixel) or GL_RGBA (red in bits 0..8).
    pub format: GLenum,
    pub double: bool,
    /// GLX_SAMPLES: 0 (no sample buffers) or [`MULTISAMPLE_SAMPLES`].
    pub samples: c_int,
    /// Listed by glXGetFBConfigs / chosen by glXChooseFBConfig.
    pub listed: bool,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
}

static INTERNED: Mutex<Vec<&'static FbConfig>> = Mutex::new(Vec::new());

/// The one `&'static FbConfig` equal to `c` (apart from its id).
fn intern(mut c: FbConfig) -> &'static FbConfig {
    let mut t = INTERNED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(f) = t.iter().find(|f| FbConfig { id: f.id, ..c } == ***f) {
        return f;
    }
    c.id = t.len() as c_int + 1;
    let f: &'static FbConfig = Box::leak(Box::new(c));
    t.push(f);
    f
}

/// `p` if it is a GLXFBConfig we handed out.
pub(crate) fn validate(p: *const FbConfig) -> Option<&'static FbConfig> {
    let t = INTERNED.lock().unwrap_or_else(|e| e.into_inner());
    t.iter().copied().find(|f| std::ptr::eq(*f, p))
}

/// The configs of a screen: every usable visual's (all), in order.
pub(crate) fn screen_configs(dpy: *mut Display, screen: c_int) -> Vec<&'static FbConfig> {
    let Some(x) = xlib::xlib() else { return Vec::new() };
    if dpy.is_null() {
        return Vec::new();
    }
    // SAFETY: a Display from the caller; XScreenCount reads connection data.
    if screen < 0 || screen >= unsafe { (x.screen_count)(dpy) } {
        return Vec::new();
    }
    // The bits per pixel of each depth.
    let mut bpp32 = [false; 33];
    let mut n: c_int = 0;
    // SAFETY: XListPixmapFormats returns n entries (or null), freed with XFree.
    unsafe {
        let f = (x.list_pixmap_formats)(dpy, &mut n);
        if !f.is_null() {
            for pf in std::slice::from_raw_parts(f, n.max(0) as usize) {
                if (0..=32).contains(&pf.depth) && pf.bits_per_pixel == 32 {
                    bpp32[pf.depth as usize] = true;
                }
            }
            (x.free)(f.cast());
        }
    }
    // SAFETY: the template is a valid XVisualInfo; only `screen` is read (the mask says so).
    let mut tmpl: XVisualInfo = unsafe { std::mem::zeroed() };
    tmpl.screen = screen;
    let mut count: c_int = 0;
    // SAFETY: XGetVisualInfo returns `count` entries or null; copied, then freed with XFree.
    let visuals: Vec<XVisualInfo> = unsafe {
        let p = (x.get_visual_info)(dpy, xlib::VISUAL_SCREEN_MASK, &mut tmpl, &mut count);
        if p.is_null() {
            return Vec::new();
        }
        let v = std::slice::from_raw_parts(p, count.max(0) as usize).to_vec();
        (x.free)(p.cast());
        v
    };
    let mut kinds: Vec<((c_int, c_int, GLenum), Vec<XVisualInfo>)> = Vec::new();
    for v in visuals {
        if !(v.class == xlib::TRUE_COLOR || v.class == xlib::DIRECT_COLOR)
            || !(v.depth == 24 || v.depth == 32)
            || !bpp32[v.depth as usize]
        {
            continue;
        }
        let format = match (v.red_mask, v.green_mask, v.blue_mask) {
            (0xff0000, 0xff00, 0xff) => OSMESA_BGRA,
            (0xff, 0xff00, 0xff0000) => GL_RGBA,
            _ => continue,
        };
        let key = (v.class, v.depth, format);
        match kinds.iter_mut().find(|(k, _)| *k == key) {
            Some((_, list)) => list.push(v),
            None => kinds.push((key, vec![v])),
        }
    }
    // TrueColor before DirectColor, depth 24 before 32.
    kinds.sort_by_key(|((class, depth, _), _)| (*class != xlib::TRUE_COLOR, *depth));
    let mut out = Vec::new();
    for ((class, depth, format), mut list) in kinds {
        list.sort_by_key(|v| v.visualid);
        let make = |v: &XVisualInfo, double: bool, listed: bool, samples: c_int| {
            intern(FbConfig {
                id: 0,
                screen,
                visualid: v.visualid,
                class,
                depth,
                format,
                double,
                samples,
                listed,
                red_mask: v.red_mask,
                green_mask: v.green_mask,
                blue_mask: v.blue_mask,
            })
        };
        for (i, v) in list.iter().enumerate() {
            out.push(make(v, i % 2 == 0, i < 2, 0));
        }
        if list.len() == 1 {
            out.push(make(&list[0], false, true, 0));
        }
        // A multisample config beside each listed one, on the same visual (a visual's own
        // config, which glXGetConfig describes, stays the one without sample buffers;
        // glXChooseVisual and glXGetVisualFromFBConfig hand out the visual of a
        // multisample config as that config's).
        let (first, second) = (&list[0], list.get(1).unwrap_or(&list[0]));
        out.push(make(first, true, true, MULTISAMPLE_SAMPLES));
        out.push(make(second, false, true, MULTISAMPLE_SAMPLES));
    }
    out
}

/// The configs of a display with no X server (EGL's surfaceless and device platforms): one
/// double-buffered RGBA 8888 config like the X visuals' (depth 24, stencil 8, accumulation
/// 16), for pbuffers only, with no visual (id 0) and no screen (-1).
pub(crate) fn offscreen_configs() -> Vec<&'static FbConfig> {
    vec![intern(FbConfig {
        id: 0,
        screen: -1,
        visualid: 0,
        class: xlib::TRUE_COLOR,
        depth: 32,
        format: GL_RGBA,
        double: true,
        samples: 0,
        listed: true,
        red_mask: 0xff,
        green_mask: 0xff00,
        blue_mask: 0xff0000,
    })]
}

/// The listed configs of a screen (glXGetFBConfigs).
pub(crate) fn listed_configs(dpy: *mut Display, screen: c_int) -> Vec<&'static FbConfig> {
    screen_configs(dpy, screen).into_iter().filter(|c| c.listed).collect()
}

/// The config glXGetConfig describes for a visual id: the visual's own.
pub(crate) fn visual_config(dpy: *mut Display, screen: c_int, visualid: c_ulong) -> Option<&'static FbConfig> {
    let all = screen_configs(dpy, screen);
    // The visual's own config is the first with its id that is not the extra single one.
    all.iter().copied().find(|c| c.visualid == visualid)
}

/// glXGetFBConfigAttrib / glXGetConfig: the value of `attr`, or None if it is not one.
pub(crate) fn attrib(c: &FbConfig, attr: c_int) -> Option<c_int> {
    Some(match attr {
        GLX_USE_GL => 1,
        // The bits of a pixel the X drawable holds (as Mesa: 24 for a depth-24 visual, whose
        // alpha the window does not show).
        GLX_BUFFER_SIZE => c.depth,
        GLX_LEVEL => 0,
        GLX_RGBA => 1,
        GLX_DOUBLEBUFFER => c.double as c_int,
        GLX_STEREO => 0,
        GLX_AUX_BUFFERS => 0,
        GLX_RED_SIZE | GLX_GREEN_SIZE | GLX_BLUE_SIZE | GLX_ALPHA_SIZE => 8,
        GLX_DEPTH_SIZE => DEPTH_BITS,
        GLX_STENCIL_SIZE => STENCIL_BITS,
        GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE | GLX_ACCUM_ALPHA_SIZE => ACCUM_BITS,
        GLX_CONFIG_CAVEAT => GLX_NONE,
        GLX_X_VISUAL_TYPE => {
            if c.class == xlib::TRUE_COLOR {
                GLX_TRUE_COLOR
            } else {
                GLX_DIRECT_COLOR
            }
        }
        GLX_TRANSPARENT_TYPE => GLX_NONE,
        GLX_TRANSPARENT_INDEX_VALUE
        | GLX_TRANSPARENT_RED_VALUE
        | GLX_TRANSPARENT_GREEN_VALUE
        | GLX_TRANSPARENT_BLUE_VALUE
        | GLX_TRANSPARENT_ALPHA_VALUE => 0,
        GLX_VISUAL_ID => c.visualid as c_int,
        GLX_SCREEN => c.screen,
        GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT,
        GLX_RENDER_TYPE => GLX_RGBA_BIT,
        GLX_X_RENDERABLE => 1,
        GLX_FBCONFIG_ID => c.id,
        GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT => crate::context::MAX_SIZE,
        GLX_MAX_PBUFFER_PIXELS => crate::context::MAX_SIZE.saturating_mul(crate::context::MAX_SIZE),
        GLX_SAMPLE_BUFFERS => (c.samples > 0) as c_int,
        GLX_SAMPLES => c.samples,
        // Window, pixmap and pbuffer buffers are linear (only framebuffer objects' sRGB
        // images take GL_FRAMEBUFFER_SRGB), so no config is sRGB-capable and the GLX part
        // of EXT/ARB_framebuffer_sRGB is not in GLX_EXTENSIONS; the attribute answers False,
        // as a GLX without sRGB visuals does.
        GLX_FRAMEBUFFER_SRGB_CAPABLE_EXT => 0,
        _ => return None,
    })
}

/// How an attribute of glXChooseFBConfig matches (GLX 1.4, table 3.4).
enum Rule {
    Min,
    Exact,
    Mask,
}

fn rule(attr: c_int) -> Option<Rule> {
    Some(match attr {
        GLX_BUFFER_SIZE
        | GLX_AUX_BUFFERS
        | GLX_RED_SIZE
        | GLX_GREEN_SIZE
        | GLX_BLUE_SIZE
        | GLX_ALPHA_SIZE
        | GLX_DEPTH_SIZE
        | GLX_STENCIL_SIZE
        | GLX_ACCUM_RED_SIZE
        | GLX_ACCUM_GREEN_SIZE
        | GLX_ACCUM_BLUE_SIZE
        | GLX_ACCUM_ALPHA_SIZE
        | GLX_SAMPLE_BUFFERS
        | GLX_SAMPLES
        | GLX_MAX_PBUFFER_WIDTH
        | GLX_MAX_PBUFFER_HEIGHT
        | GLX_MAX_PBUFFER_PIXELS => Rule::Min,
        GLX_LEVEL
        | GLX_DOUBLEBUFFER
        | GLX_STEREO
        | GLX_X_RENDERABLE
        | GLX_X_VISUAL_TYPE
        | GLX_CONFIG_CAVEAT
        | GLX_TRANSPARENT_TYPE
        | GLX_TRANSPARENT_INDEX_VALUE
        | GLX_TRANSPARENT_RED_VALUE
        | GLX_TRANSPARENT_GREEN_VALUE
        | GLX_TRANSPARENT_BLUE_VALUE
        | GLX_TRANSPARENT_ALPHA_VALUE
        | GLX_FBCONFIG_ID
        | GLX_VISUAL_ID
        | GLX_SCREEN
        | GLX_FRAMEBUFFER_SRGB_CAPABLE_EXT => Rule::Exact,
        GLX_DRAWABLE_TYPE | GLX_RENDER_TYPE => Rule::Mask,
        _ => return None,
    })
}

/// Requested (attribute, value) pairs, with the defaults of glXChooseFBConfig filled in.
pub struct Request {
    pairs: Vec<(c_int, c_int)>,
}

impl Request {
    /// GLX 1.3 defaults: RGBA rendering, window drawables, level 0, mono, no transparency.
    pub fn new() -> Request {
        Request {
            pairs: vec![
                (GLX_RENDER_TYPE, GLX_RGBA_BIT),
                (GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT),
                (GLX_LEVEL, 0),
                (GLX_STEREO, 0),
                (GLX_TRANSPARENT_TYPE, GLX_NONE),
            ],
        }
    }

    /// Set an attribute; false if it is not one glXChooseFBConfig knows.
    pub fn set(&mut self, attr: c_int, value: c_int) -> bool {
        if rule(attr).is_none() {
            return false;
        }
        match self.pairs.iter_mut().find(|(a, _)| *a == attr) {
            Some(p) => p.1 = value,
            None => self.pairs.push((attr, value)),
        }
        true
    }

    fn get(&self, attr: c_int) -> Option<c_int> {
        self.pairs.iter().find(|(a, _)| *a == attr).map(|p| p.1)
    }

    pub fn matches(&self, c: &FbConfig) -> bool {
        if let Some(id) = self.get(GLX_FBCONFIG_ID).filter(|v| *v != GLX_DONT_CARE) {
            return c.id == id;
        }
        self.pairs.iter().all(|&(attr, want)| {
            if want == GLX_DONT_CARE {
                return true;
            }
            let Some(have) = attrib(c, attr) else { return false };
            match rule(attr) {
                Some(Rule::Min) => have >= want,
                Some(Rule::Exact) => have == want,
                Some(Rule::Mask) => have & want == want,
                None => false,
            }
        })
    }

    /// The matching listed configs in the order of GLX 1.4 table 3.5 (caveat, color bits,
    /// buffer size, single before double, fewer samples first, ...; our configs differ only
    /// in buffering, samples and visual type), keeping the screen order otherwise.
    pub fn choose(&self, configs: &[&'static FbConfig]) -> Vec<&'static FbConfig> {
        let mut v: Vec<&'static FbConfig> = configs.iter().copied().filter(|c| c.listed && self.matches(c)).collect();
        v.sort_by_key(|c| (c.double, c.samples, c.class != xlib::TRUE_COLOR));
        v
    }
}

impl Default for Request {
    fn default() -> Self {
        Request::new()
    }
}
