//! GLUT's bitmap fonts (drawn with glBitmap, as GLUT does) and stroke fonts (line strips in
//! the modelview's units). The glyph data is generated (`fonts_gen.rs`, by
//! tools/gen_glut_fonts.py from Debian's X11 and Hershey font packages).

use crate::guard;
use std::ffi::{c_void, CString};
use std::sync::OnceLock;

pub struct BitmapGlyph {
    pub w: i32,
    pub h: i32,
    pub xorig: i32,
    pub yorig: i32,
    pub advance: i32,
    /// Offset of the glyph's rows (bottom-up, MSB first, byte-aligned) in the font's bits.
    pub off: usize,
}

pub struct BitmapFont {
    /// The X11 font (XLFD or alias) the glyphs come from.
    #[cfg_attr(not(test), allow(dead_code))]
    pub name: &'static str,
    pub height: i32,
    pub bits: &'static [u8],
    pub glyphs: [Option<BitmapGlyph>; 256],
}

pub struct StrokeGlyph {
    pub advance: f32,
    pub first: usize,
    pub count: usize,
}

pub struct StrokeFont {
    pub height: f32,
    pub mono: bool,
    pub points: &'static [[f32; 2]],
    pub strokes: &'static [(u32, u32)],
    /// Characters 32..=127.
    pub glyphs: [StrokeGlyph; 96],
}

/// Advance of every GLUT_STROKE_MONO_ROMAN character.
const MONO_ADVANCE: f32 = 104.76;

/// The font handles programs pass: the addresses of these symbols (freeglut's `extern void*
/// glutBitmap8By13;` on X11). Small integers (the handles of GLUT on Windows) are accepted
/// as well.
#[no_mangle]
pub static glutStrokeRoman: usize = 0;
#[no_mangle]
pub static glutStrokeMonoRoman: usize = 1;
#[no_mangle]
pub static glutBitmap9By15: usize = 2;
#[no_mangle]
pub static glutBitmap8By13: usize = 3;
#[no_mangle]
pub static glutBitmapTimesRoman10: usize = 4;
#[no_mangle]
pub static glutBitmapTimesRoman24: usize = 5;
#[no_mangle]
pub static glutBitmapHelvetica10: usize = 6;
#[no_mangle]
pub static glutBitmapHelvetica12: usize = 7;
#[no_mangle]
pub static glutBitmapHelvetica18: usize = 8;

const HANDLES: [&str; 9] = [
    "glutStrokeRoman",
    "glutStrokeMonoRoman",
    "glutBitmap9By15",
    "glutBitmap8By13",
    "glutBitmapTimesRoman10",
    "glutBitmapTimesRoman24",
    "glutBitmapHelvetica10",
    "glutBitmapHelvetica12",
    "glutBitmapHelvetica18",
];

/// Addresses of this library's own handle instances, in HANDLES order.
fn own_handles() -> [usize; 9] {
    [
        &glutStrokeRoman,
        &glutStrokeMonoRoman,
        &glutBitmap9By15,
        &glutBitmap8By13,
        &glutBitmapTimesRoman10,
        &glutBitmapTimesRoman24,
        &glutBitmapHelvetica10,
        &glutBitmapHelvetica12,
        &glutBitmapHelvetica18,
    ]
    .map(|h| h as *const usize as usize)
}

/// The font index of a handle. The address is compared with the one the dynamic linker
/// gives the symbol, since an executable may hold a copy-relocated instance of it, and
/// with this library's own instance.
fn font_index(font: *const c_void) -> Option<usize> {
    let p = font as usize;
    if p < HANDLES.len() {
        return Some(p);
    }
    static ADDRS: OnceLock<[usize; 9]> = OnceLock::new();
    let addrs = ADDRS.get_or_init(|| {
        let own = own_handles();
        std::array::from_fn(|k| {
            let c = CString::new(HANDLES[k]).expect("no NUL");
            // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name.
            let a = unsafe { libc::dlsym(libc::RTLD_DEFAULT, c.as_ptr()) } as usize;
            if a != 0 {
                a
            } else {
                own[k]
            }
        })
    });
    addrs.iter().position(|&a| a == p).or_else(|| own_handles().iter().position(|&a| a == p))
}

fn bitmap_font(font: *const c_void) -> Option<&'static BitmapFont> {
    use crate::fonts_gen::*;
    Some(match font_index(font)? {
        2 => &BITMAP_9_BY_15,
        3 => &BITMAP_8_BY_13,
        4 => &BITMAP_TIMES_ROMAN_10,
        5 => &BITMAP_TIMES_ROMAN_24,
        6 => &BITMAP_HELVETICA_10,
        7 => &BITMAP_HELVETICA_12,
        8 => &BITMAP_HELVETICA_18,
        _ => return None,
    })
}

fn stroke_font(font: *const c_void) -> Option<&'static StrokeFont> {
    use crate::fonts_gen::*;
    Some(match font_index(font)? {
        0 => &STROKE_ROMAN,
        1 => &STROKE_MONO_ROMAN,
        _ => return None,
    })
}

macro_rules! text_api {
    ($api:ident, $getter:ident; $($name:ident : fn($($arg:ty),*);)*) => {
        #[allow(non_snake_case)]
        struct $api { $($name: unsafe extern "C" fn($($arg),*),)* }
        fn $getter() -> Option<&'static $api> {
            static API: OnceLock<Option<$api>> = OnceLock::new();
            API.get_or_init(|| {
                let get = |n: &str| {
                    let c = CString::new(n).expect("no NUL");
                    // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name.
                    let p = unsafe { libc::dlsym(libc::RTLD_DEFAULT, c.as_ptr()) };
                    let p = if p.is_null() {
                        // SAFETY: OSMesaGetProcAddress takes a NUL-terminated name.
                        unsafe { (crate::gl::api().OSMesaGetProcAddress)(c.as_ptr()) }
                    } else {
                        p
                    };
                    (!p.is_null()).then_some(p)
                };
                let api = $api {
                    // SAFETY: each pointer is the C function of that name, whose signature is
                    // the one the GL header declares.
                    $($name: unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*)>(get(stringify!($name))?) },)*
                };
                Some(api)
            })
            .as_ref()
        }
    };
}

text_api! {
    BitmapApi, bitmap_api;
    glBitmap: fn(i32, i32, f32, f32, f32, f32, *const u8);
    glPixelStorei: fn(u32, i32);
    glPushClientAttrib: fn(u32);
    glPopClientAttrib: fn();
}

text_api! {
    StrokeApi, stroke_api;
    glBegin: fn(u32);
    glEnd: fn();
    glVertex2f: fn(f32, f32);
    glTranslatef: fn(f32, f32, f32);
}

fn api_or_warn() -> Option<&'static BitmapApi> {
    let a = bitmap_api();
    if a.is_none() {
        static WARNED: OnceLock<()> = OnceLock::new();
        WARNED.get_or_init(|| crate::warn("this GL has no glBitmap/glPixelStorei; bitmap text is not drawn"));
    }
    a
}

/// Draw one bitmap glyph at the raster position and advance it, with the pixel-store state
/// GLUT's glyphs need (saved and restored around the call).
fn bitmap_char(api: &BitmapApi, f: &BitmapFont, c: u8) {
    let Some(g) = &f.glyphs[c as usize] else { return };
    let bits = f.bits[g.off..].as_ptr();
    // SAFETY: GL calls with a current context; `bits` holds h rows of ceil(w/8) bytes,
    // which the unpack state set here (alignment 1, no skips) reads.
    unsafe {
        (api.glPushClientAttrib)(0x0000_0001); // GL_CLIENT_PIXEL_STORE_BIT
        for (pname, v) in [(0x0CF0, 0), (0x0CF1, 0), (0x0CF2, 0), (0x0CF3, 0), (0x0CF4, 0), (0x0CF5, 1)] {
            (api.glPixelStorei)(pname, v);
        }
        (api.glBitmap)(g.w, g.h, g.xorig as f32, g.yorig as f32, g.advance as f32, 0.0, bits);
        (api.glPopClientAttrib)();
    }
}

fn cbytes<'a>(s: *const u8) -> &'a [u8] {
    if s.is_null() {
        return &[];
    }
    // SAFETY: GLUT strings are NUL-terminated (API contract).
    unsafe { std::ffi::CStr::from_ptr(s as *const libc::c_char) }.to_bytes()
}

#[no_mangle]
pub extern "C" fn glutBitmapCharacter(font: *const c_void, c: i32) {
    guard(|| {
        let (Some(f), Some(api)) = (bitmap_font(font), api_or_warn()) else { return };
        if (0..256).contains(&c) {
            bitmap_char(api, f, c as u8)
        }
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapWidth(font: *const c_void, c: i32) -> i32 {
    guard(|| {
        let Some(f) = bitmap_font(font) else { return 0 };
        if !(0..256).contains(&c) {
            return 0;
        }
        f.glyphs[c as usize].as_ref().map_or(0, |g| g.advance)
    })
}

/// The width of the longest line of `s` (freeglut: lines end at '\n').
#[no_mangle]
pub unsafe extern "C" fn glutBitmapLength(font: *const c_void, s: *const u8) -> i32 {
    guard(|| {
        let Some(f) = bitmap_font(font) else { return 0 };
        let width = |c: u8| f.glyphs[c as usize].as_ref().map_or(0, |g| g.advance);
        cbytes(s).split(|&c| c == b'\n').map(|l| l.iter().map(|&c| width(c)).sum::<i32>()).max().unwrap_or(0)
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapHeight(font: *const c_void) -> i32 {
    guard(|| bitmap_font(font).map_or(0, |f| f.height))
}

/// Draw a string; '\n' moves the raster position back to the line's start, one font height
/// down (a zero-size glBitmap moves it, as freeglut does).
#[no_mangle]
pub unsafe extern "C" fn glutBitmapString(font: *const c_void, s: *const u8) {
    guard(|| {
        let (Some(f), Some(api)) = (bitmap_font(font), api_or_warn()) else { return };
        let mut x = 0;
        for &c in cbytes(s) {
            if c == b'\n' {
                // SAFETY: a GL call with a current context; a 0x0 bitmap reads no data.
                unsafe { (api.glBitmap)(0, 0, 0.0, 0.0, -(x as f32), -(f.height as f32), std::ptr::null()) };
                x = 0;
            } else {
                bitmap_char(api, f, c);
                x += f.glyphs[c as usize].as_ref().map_or(0, |g| g.advance);
            }
        }
    })
}

fn stroke_glyph(f: &StrokeFont, c: i32) -> Option<&StrokeGlyph> {
    (32..128).contains(&c).then(|| &f.glyphs[(c - 32) as usize])
}

fn stroke_advance(f: &StrokeFont, g: &StrokeGlyph) -> f32 {
    if f.mono {
        MONO_ADVANCE
    } else {
        g.advance
    }
}

fn stroke_char(api: &StrokeApi, f: &StrokeFont, c: i32) {
    let Some(g) = stroke_glyph(f, c) else { return };
    let dx = if f.mono { (MONO_ADVANCE - g.advance) / 2.0 } else { 0.0 };
    for &(p0, n) in &f.strokes[g.first..g.first + g.count] {
        // SAFETY: GL calls with a current context.
        unsafe {
            (api.glBegin)(0x0003); // GL_LINE_STRIP
            for p in &f.points[p0 as usize..(p0 + n) as usize] {
                (api.glVertex2f)(p[0] + dx, p[1]);
            }
            (api.glEnd)();
        }
    }
    // SAFETY: as above.
    unsafe { (api.glTranslatef)(stroke_advance(f, g), 0.0, 0.0) };
}

#[no_mangle]
pub extern "C" fn glutStrokeCharacter(font: *const c_void, c: i32) {
    guard(|| {
        let (Some(f), Some(api)) = (stroke_font(font), stroke_api()) else { return };
        stroke_char(api, f, c)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeString(font: *const c_void, s: *const u8) {
    guard(|| {
        let (Some(f), Some(api)) = (stroke_font(font), stroke_api()) else { return };
        let mut x = 0.0;
        for &c in cbytes(s) {
            if c == b'\n' {
                // SAFETY: a GL call with a current context.
                unsafe { (api.glTranslatef)(-x, -f.height, 0.0) };
                x = 0.0;
            } else if let Some(g) = stroke_glyph(f, c as i32) {
                stroke_char(api, f, c as i32);
                x += stroke_advance(f, g);
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeWidthf(font: *const c_void, c: i32) -> f32 {
    guard(|| stroke_font(font).and_then(|f| stroke_glyph(f, c).map(|g| stroke_advance(f, g))).unwrap_or(0.0))
}

#[no_mangle]
pub extern "C" fn glutStrokeWidth(font: *const c_void, c: i32) -> i32 {
    glutStrokeWidthf(font, c) as i32
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeLengthf(font: *const c_void, s: *const u8) -> f32 {
    guard(|| {
        let Some(f) = stroke_font(font) else { return 0.0 };
        let w = |c: u8| stroke_glyph(f, c as i32).map_or(0.0, |g| stroke_advance(f, g));
        cbytes(s).split(|&c| c == b'\n').map(|l| l.iter().map(|&c| w(c)).sum::<f32>()).fold(0.0, f32::max)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeLength(font: *const c_void, s: *const u8) -> i32 {
    // SAFETY: forwarded.
    unsafe { glutStrokeLengthf(font, s) as i32 }
}

#[no_mangle]
pub extern "C" fn glutStrokeHeight(font: *const c_void) -> f32 {
    guard(|| stroke_font(font).map_or(0.0, |f| f.height))
}

#[cfg(test)]
mod tests {
    use crate::fonts_gen::*;

    #[test]
    fn fixed_fonts_have_their_cell_sizes() {
        // misc-fixed 8x13 and 9x15: every printable character advances by the cell width,
        // and the font is as tall as its name says.
        for (f, w, h) in [(&BITMAP_8_BY_13, 8, 13), (&BITMAP_9_BY_15, 9, 15)] {
            assert_eq!(f.height, h);
            for c in 32..127 {
                assert_eq!(f.glyphs[c].as_ref().map(|g| g.advance), Some(w), "{} char {c}", f.name);
            }
        }
        // 'I' of 8x13 has ink; space has none.
        let i = BITMAP_8_BY_13.glyphs[b'I' as usize].as_ref().unwrap();
        let ink: u32 = BITMAP_8_BY_13.bits[i.off..i.off + i.h as usize].iter().map(|b| b.count_ones()).sum();
        assert!(ink > 10);
    }

    #[test]
    fn stroke_font_scale() {
        // 'H' spans the cap height, 100 units, standing on the baseline.
        let g = &STROKE_ROMAN.glyphs[(b'H' - 32) as usize];
        let pts: Vec<[f32; 2]> = STROKE_ROMAN.strokes[g.first..g.first + g.count]
            .iter()
            .flat_map(|&(p, n)| STROKE_ROMAN.points[p as usize..(p + n) as usize].iter().copied())
            .collect();
        let (lo, hi) = pts.iter().fold((f32::MAX, f32::MIN), |(a, b), p| (a.min(p[1]), b.max(p[1])));
        assert!(lo.abs() < 1e-3 && (hi - 100.0).abs() < 1e-3, "H from {lo} to {hi}");
    }
}
