//! glXUseXFont: one display list per character, holding a glBitmap of the glyph as the X
//! server draws it (so the bitmaps are exactly the server's font), with the glyph's origin
//! and advance from its XCharStruct. The Xlib font and pixmap functions are resolved on first
//! use from the libX11 the rest of GLX loaded.

use super::xlib::{xlib, Display, Gc, XImage, Xid};
use std::ffi::{c_char, c_int, c_uint, c_ulong, c_void};
use std::sync::OnceLock;

/// `XCharStruct` (Xlib.h).
#[repr(C)]
#[derive(Clone, Copy, Default)]
struct XCharStruct {
    lbearing: i16,
    rbearing: i16,
    width: i16,
    ascent: i16,
    descent: i16,
    attributes: u16,
}

/// `XFontStruct` (Xlib.h).
#[repr(C)]
struct XFontStruct {
    ext_data: *mut c_void,
    fid: Xid,
    direction: c_uint,
    min_char_or_byte2: c_uint,
    max_char_or_byte2: c_uint,
    min_byte1: c_uint,
    max_byte1: c_uint,
    all_chars_exist: c_int,
    default_char: c_uint,
    n_properties: c_int,
    properties: *mut c_void,
    min_bounds: XCharStruct,
    max_bounds: XCharStruct,
    per_char: *mut XCharStruct,
    ascent: c_int,
    descent: c_int,
}

struct FontFns {
    query_font: unsafe extern "C" fn(*mut Display, Xid) -> *mut XFontStruct,
    free_font_info: unsafe extern "C" fn(*mut *mut c_char, *mut XFontStruct, c_int) -> c_int,
    default_root_window: unsafe extern "C" fn(*mut Display) -> Xid,
    create_pixmap: unsafe extern "C" fn(*mut Display, Xid, c_uint, c_uint, c_uint) -> Xid,
    free_pixmap: unsafe extern "C" fn(*mut Display, Xid) -> c_int,
    set_foreground: unsafe extern "C" fn(*mut Display, Gc, c_ulong) -> c_int,
    set_font: unsafe extern "C" fn(*mut Display, Gc, Xid) -> c_int,
    fill_rectangle: unsafe extern "C" fn(*mut Display, Xid, Gc, c_int, c_int, c_uint, c_uint) -> c_int,
    draw_string: unsafe extern "C" fn(*mut Display, Xid, Gc, c_int, c_int, *const c_char, c_int) -> c_int,
    #[allow(clippy::type_complexity)]
    get_image: unsafe extern "C" fn(*mut Display, Xid, c_int, c_int, c_uint, c_uint, c_ulong, c_int) -> *mut XImage,
    get_pixel: unsafe extern "C" fn(*mut XImage, c_int, c_int) -> c_ulong,
    destroy_image: unsafe extern "C" fn(*mut XImage) -> c_int,
}

// SAFETY: function pointers into libX11, which is never unloaded.
unsafe impl Send for FontFns {}
// SAFETY: as above.
unsafe impl Sync for FontFns {}

fn fns() -> Option<&'static FontFns> {
    static F: OnceLock<Option<FontFns>> = OnceLock::new();
    F.get_or_init(|| {
        xlib()?;
        macro_rules! f {
            ($n:literal) => {
                // SAFETY: the Xlib function of that name, whose prototype (Xlib.h) the field
                // type spells out.
                unsafe { super::xlib::cast(super::xlib::sym($n)?) }
            };
        }
        Some(FontFns {
            query_font: f!("XQueryFont"),
            free_font_info: f!("XFreeFontInfo"),
            default_root_window: f!("XDefaultRootWindow"),
            create_pixmap: f!("XCreatePixmap"),
            free_pixmap: f!("XFreePixmap"),
            set_foreground: f!("XSetForeground"),
            set_font: f!("XSetFont"),
            fill_rectangle: f!("XFillRectangle"),
            draw_string: f!("XDrawString"),
            get_image: f!("XGetImage"),
            get_pixel: f!("XGetPixel"),
            destroy_image: f!("XDestroyImage"),
        })
    })
    .as_ref()
}

/// A glyph as glBitmap wants it: rows bottom-up, MSB first, byte-aligned.
struct Glyph {
    w: i32,
    h: i32,
    xorig: f32,
    yorig: f32,
    advance: f32,
    bits: Vec<u8>,
}

/// Draw character `c` of `font` into a depth-1 pixmap and read its bits back.
///
/// # Safety
/// `dpy` is a live Display and `cs` the character's metrics from the server.
unsafe fn render(f: &FontFns, dpy: *mut Display, font: Xid, c: u8, cs: XCharStruct) -> Glyph {
    let x = xlib().expect("checked by fns()");
    let w = i32::from(cs.rbearing) - i32::from(cs.lbearing);
    let h = i32::from(cs.ascent) + i32::from(cs.descent);
    let mut g = Glyph {
        w: w.max(0),
        h: h.max(0),
        xorig: -f32::from(cs.lbearing),
        yorig: f32::from(cs.descent),
        advance: f32::from(cs.width),
        bits: Vec::new(),
    };
    if w <= 0 || h <= 0 {
        (g.w, g.h) = (0, 0);
        return g;
    }
    let stride = (w as usize).div_ceil(8);
    g.bits = vec![0u8; stride * h as usize];
    // SAFETY (the X calls): a live Display; every resource created here is freed here.
    unsafe {
        let root = (f.default_root_window)(dpy);
        let pm = (f.create_pixmap)(dpy, root, w as c_uint, h as c_uint, 1);
        let gc = (x.create_gc)(dpy, pm, 0, std::ptr::null_mut());
        (f.set_foreground)(dpy, gc, 0);
        (f.fill_rectangle)(dpy, pm, gc, 0, 0, w as c_uint, h as c_uint);
        (f.set_foreground)(dpy, gc, 1);
        (f.set_font)(dpy, gc, font);
        let ch = c as c_char;
        (f.draw_string)(dpy, pm, gc, -i32::from(cs.lbearing), i32::from(cs.ascent), &ch, 1);
        // XYPixmap (1) of plane 1.
        let img = (f.get_image)(dpy, pm, 0, 0, w as c_uint, h as c_uint, 1, 1);
        if !img.is_null() {
            for row in 0..h {
                // glBitmap rows go bottom-up; X rows top-down.
                let out = (h - 1 - row) as usize * stride;
                for col in 0..w {
                    if (f.get_pixel)(img, col, row) != 0 {
                        g.bits[out + col as usize / 8] |= 0x80 >> (col % 8);
                    }
                }
            }
            (f.destroy_image)(img);
        }
        (x.free_gc)(dpy, gc);
        (f.free_pixmap)(dpy, pm);
    }
    g
}

/// glXUseXFont(font, first, count, list_base): lists list_base .. list_base + count - 1 draw
/// characters first .. first + count - 1. Characters the font lacks get lists that draw
/// nothing. Returns false when Xlib's font functions are missing or the font is not one.
///
/// # Safety
/// `dpy` is a live Display with a GLX context current on it.
pub unsafe fn use_x_font(dpy: *mut Display, font: Xid, first: i32, count: i32, list_base: u32) -> bool {
    let Some(f) = fns() else { return false };
    // SAFETY: a live Display (checked by the caller); errors of a bad font id are trapped.
    let (fs, err) = super::trap_errors(dpy, || unsafe { (f.query_font)(dpy, font) });
    if fs.is_null() || err {
        return false;
    }
    // SAFETY: XQueryFont returned a font description, freed below.
    let info = unsafe { &*fs };
    let metrics = |c: i32| -> Option<XCharStruct> {
        let single_row = info.min_byte1 == 0 && info.max_byte1 == 0;
        if !single_row || c < info.min_char_or_byte2 as i32 || c > info.max_char_or_byte2 as i32 {
            return None;
        }
        if info.per_char.is_null() {
            return Some(info.max_bounds);
        }
        // SAFETY: per_char has max - min + 1 entries (Xlib.h).
        let cs = unsafe { *info.per_char.add((c - info.min_char_or_byte2 as i32) as usize) };
        // All-zero metrics mark a missing character.
        let missing = cs.width == 0 && cs.lbearing == 0 && cs.rbearing == 0 && cs.ascent == 0 && cs.descent == 0;
        (!missing).then_some(cs)
    };
    use crate::capi::*;
    use crate::gl::*;
    // The bitmaps are unpacked when the lists are compiled: a pixel store for them.
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    for (pname, v) in [
        (GL_UNPACK_SWAP_BYTES, 0),
        (GL_UNPACK_LSB_FIRST, 0),
        (GL_UNPACK_ROW_LENGTH, 0),
        (GL_UNPACK_SKIP_ROWS, 0),
        (GL_UNPACK_SKIP_PIXELS, 0),
        (GL_UNPACK_ALIGNMENT, 1),
    ] {
        glPixelStorei(pname, v);
    }
    for i in 0..count.max(0) {
        let c = first + i;
        glNewList(list_base.wrapping_add(i as u32), GL_COMPILE);
        if let Some(cs) = metrics(c).filter(|_| (0..256).contains(&c)) {
            // SAFETY: a live Display and the server's metrics for this character.
            let g = unsafe { render(f, dpy, font, c as u8, cs) };
            let p = if g.bits.is_empty() { std::ptr::null() } else { g.bits.as_ptr() };
            // SAFETY: `p` holds g.h rows of ceil(g.w / 8) bytes, as the pixel store set
            // above reads them (or is NULL for an empty glyph, which reads nothing).
            unsafe { glBitmap(g.w, g.h, g.xorig, g.yorig, g.advance, 0.0, p) };
        }
        glEndList();
    }
    glPopClientAttrib();
    // SAFETY: the description from XQueryFont, freed once (no names array).
    unsafe { (f.free_font_info)(std::ptr::null_mut(), fs, 1) };
    true
}
