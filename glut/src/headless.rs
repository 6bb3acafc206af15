//! The headless main loop: a virtual clock, scripted input, and frames written as PNG.
//!
//! Environment (read when glutMainLoop starts):
//! - `SOFTGL_GLUT_FRAMES`: loop iterations to run at most (default 100). The loop also ends
//!   early once nothing can happen any more (no redisplay posted, no idle callback, no
//!   timer, no scripted input left).
//! - `SOFTGL_GLUT_FRAME_MS`: virtual milliseconds per iteration (default 16), what
//!   glutGet(GLUT_ELAPSED_TIME) and timers see; runs are deterministic.
//! - `SOFTGL_GLUT_OUTPUT`: where images go. With a `%d` (or `%0Nd`) the frame number is put
//!   there and every finished frame (glutSwapBuffers, or a single-buffered redraw) is
//!   written; otherwise only the last frame is written, at exit (also when the program
//!   calls exit() in a callback). Windows other than the first get `-wN` before the
//!   extension. Unset: nothing is written.
//! - `SOFTGL_GLUT_INPUT`: events, `FRAME:EVENT` separated by `;` or newlines, delivered at
//!   the start of that iteration to the first window: `key:C` (a character, or a decimal
//!   code, or esc/space/enter/tab/backspace/delete), `special:NAME` (F1..F12, LEFT, UP,
//!   RIGHT, DOWN, PAGE_UP, PAGE_DOWN, HOME, END, INSERT, or a number), `mouse:BUTTON:STATE:X:Y`
//!   (left/middle/right or a number; down/up), `click:BUTTON:X:Y`, `motion:X:Y` (drag),
//!   `passive:X:Y`, `wheel:DIR:X:Y`, `reshape:W:H`, `menu:BUTTON:VALUE` (choose the item of
//!   value VALUE in the menu attached to BUTTON). Prefix a key, special or mouse event with
//!   `shift+`, `ctrl+` or `alt+` to set glutGetModifiers.

use crate::state::{self, Window};

#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    Key(u8),
    Special(i32),
    Mouse(i32, i32, i32, i32),
    Motion(i32, i32),
    Passive(i32, i32),
    Wheel(i32, i32, i32),
    Reshape(i32, i32),
    Menu(i32, i32),
}

pub struct Config {
    pub frames: u64,
    pub frame_ms: f64,
    pub input: Vec<(u64, i32, Event)>,
}

pub fn config() -> Config {
    let env = |k: &str| std::env::var(k).ok();
    let input = match env("SOFTGL_GLUT_INPUT") {
        Some(s) => parse_script(&s).unwrap_or_else(|e| crate::fatal(&format!("SOFTGL_GLUT_INPUT: {e}"))),
        None => Vec::new(),
    };
    Config {
        frames: env("SOFTGL_GLUT_FRAMES").and_then(|v| v.parse().ok()).unwrap_or(100),
        frame_ms: env("SOFTGL_GLUT_FRAME_MS").and_then(|v| v.parse().ok()).unwrap_or(16.0),
        input,
    }
}

fn special_key(name: &str) -> Option<i32> {
    let n = name.to_ascii_uppercase();
    if let Some(f) = n.strip_prefix('F').and_then(|d| d.parse::<i32>().ok()).filter(|f| (1..=12).contains(f)) {
        return Some(f);
    }
    Some(match n.as_str() {
        "LEFT" => 100,
        "UP" => 101,
        "RIGHT" => 102,
        "DOWN" => 103,
        "PAGE_UP" => 104,
        "PAGE_DOWN" => 105,
        "HOME" => 106,
        "END" => 107,
        "INSERT" => 108,
        _ => return n.parse().ok(),
    })
}

fn button(name: &str) -> Option<i32> {
    match name {
        "left" => Some(0),
        "middle" => Some(1),
        "right" => Some(2),
        _ => name.parse().ok(),
    }
}

/// Parse a SOFTGL_GLUT_INPUT script into (frame, modifiers, event).
pub fn parse_script(s: &str) -> Result<Vec<(u64, i32, Event)>, String> {
    let mut out = Vec::new();
    for item in s.split([';', '\n']).map(str::trim).filter(|i| !i.is_empty()) {
        let bad = || format!("bad event {item:?}");
        let (frame, rest) = item.split_once(':').ok_or_else(bad)?;
        let frame: u64 = frame.trim().parse().map_err(|_| bad())?;
        let mut mods = 0;
        let mut rest = rest.trim();
        loop {
            if let Some(r) = rest.strip_prefix("shift+") {
                mods |= 1;
                rest = r;
            } else if let Some(r) = rest.strip_prefix("ctrl+") {
                mods |= 2;
                rest = r;
            } else if let Some(r) = rest.strip_prefix("alt+") {
                mods |= 4;
                rest = r;
            } else {
                break;
            }
        }
        let f: Vec<&str> = rest.split(':').collect();
        let num = |k: usize| f.get(k).and_then(|v| v.parse::<i32>().ok()).ok_or_else(bad);
        let ev = match f[0] {
            "key" => {
                let k = *f.get(1).ok_or_else(bad)?;
                let code = match k {
                    "esc" => 27,
                    "space" => 32,
                    "enter" => 13,
                    "tab" => 9,
                    "backspace" => 8,
                    "delete" => 127,
                    _ if k.chars().count() == 1 => k.as_bytes()[0],
                    _ => k.parse::<u8>().map_err(|_| bad())?,
                };
                Event::Key(code)
            }
            "special" => Event::Special(special_key(f.get(1).ok_or_else(bad)?).ok_or_else(bad)?),
            "mouse" => {
                let b = button(f.get(1).ok_or_else(bad)?).ok_or_else(bad)?;
                let st = match *f.get(2).ok_or_else(bad)? {
                    "down" => 0,
                    "up" => 1,
                    _ => return Err(bad()),
                };
                Event::Mouse(b, st, num(3)?, num(4)?)
            }
            "click" => {
                let b = button(f.get(1).ok_or_else(bad)?).ok_or_else(bad)?;
                let (x, y) = (num(2)?, num(3)?);
                out.push((frame, mods, Event::Mouse(b, 0, x, y)));
                Event::Mouse(b, 1, x, y)
            }
            "motion" => Event::Motion(num(1)?, num(2)?),
            "passive" => Event::Passive(num(1)?, num(2)?),
            "wheel" => Event::Wheel(num(1)?, num(2)?, num(3)?),
            "reshape" => Event::Reshape(num(1)?, num(2)?),
            "menu" => Event::Menu(button(f.get(1).ok_or_else(bad)?).ok_or_else(bad)?, num(2)?),
            _ => return Err(bad()),
        };
        out.push((frame, mods, ev));
    }
    out.sort_by_key(|e| e.0);
    Ok(out)
}

/// The file name for frame `n` of window `id`, from the output pattern.
pub fn frame_path(pattern: &str, id: i32, n: u32) -> String {
    let mut p = pattern.to_string();
    if let Some(i) = p.find('%') {
        let spec_end = p[i + 1..].find('d').map(|e| i + 1 + e);
        if let Some(e) = spec_end {
            let width: usize = p[i + 1..e].trim_start_matches('0').parse().unwrap_or(0);
            p.replace_range(i..=e, &format!("{n:0width$}"));
        }
    }
    if id != 1 {
        match p.rfind('.') {
            Some(dot) if dot > p.rfind('/').map_or(0, |s| s + 1) => p.insert_str(dot, &format!("-w{id}")),
            _ => p.push_str(&format!("-w{id}")),
        }
    }
    p
}

pub fn per_frame(pattern: &str) -> bool {
    pattern.contains('%')
}

/// Write a window's image (rows bottom-up in the buffer) as a PNG, top row first. A failure
/// is returned, for the caller to warn about once it no longer holds the GLUT state (the
/// warning handler may call GLUT).
pub fn write_png(w: &Window, path: &str) -> Result<(), String> {
    let (wd, ht) = (w.w.max(0) as usize, w.h.max(0) as usize);
    if wd == 0 || ht == 0 || w.buf.len() < wd * ht * 4 {
        return Ok(());
    }
    let mut img = Vec::with_capacity(wd * ht * 4);
    for row in (0..ht).rev() {
        img.extend_from_slice(&w.buf[row * wd * 4..(row + 1) * wd * 4]);
    }
    // Alpha is written opaque: a window shows no alpha (and a PNG viewer would blend).
    for px in img.chunks_exact_mut(4) {
        px[3] = 255;
    }
    if let Some(dir) = std::path::Path::new(path).parent().filter(|d| !d.as_os_str().is_empty()) {
        let _ = std::fs::create_dir_all(dir);
    }
    image::save_buffer(path, &img, wd as u32, ht as u32, image::ColorType::Rgba8)
        .map_err(|e| format!("cannot write {path}: {e}"))
}

/// A frame of window `id` finished: write it now (per-frame output) or remember it.
pub fn frame_done(id: i32) {
    let pattern = std::env::var("SOFTGL_GLUT_OUTPUT").ok().filter(|s| !s.is_empty());
    let written = state::with(|g| {
        let w = g.window_mut(id)?;
        w.frames += 1;
        w.written = false;
        let p = pattern.filter(|p| per_frame(p))?;
        w.written = true;
        Some(write_png(w, &frame_path(&p, id, w.frames)))
    });
    if let Some(Err(e)) = written {
        crate::warn(&e);
    }
}

/// At exit: write the last frame of every window not yet written (single-file output).
pub extern "C" fn at_exit() {
    let Some(pattern) = std::env::var("SOFTGL_GLUT_OUTPUT").ok().filter(|s| !s.is_empty()) else { return };
    let _ = std::panic::catch_unwind(|| {
        let mut failed = Vec::new();
        state::with(|g| {
            for w in g.windows.iter_mut().flatten() {
                if !w.written && w.frames > 0 {
                    failed.extend(write_png(w, &frame_path(&pattern, w.id, w.frames)).err());
                    w.written = true;
                }
            }
        });
        for e in failed {
            crate::warn(&e);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn script_parses_every_event() {
        let ev =
            parse_script("3:key:a; 1:special:F5\n2:shift+click:left:10:20;4:reshape:64:48;5:key:esc;6:menu:right:7")
                .unwrap();
        assert_eq!(ev[0], (1, 0, Event::Special(5)));
        assert_eq!(ev[1], (2, 1, Event::Mouse(0, 0, 10, 20)));
        assert_eq!(ev[2], (2, 1, Event::Mouse(0, 1, 10, 20)));
        assert_eq!(ev[3], (3, 0, Event::Key(b'a')));
        assert_eq!(ev[4], (4, 0, Event::Reshape(64, 48)));
        assert_eq!(ev[5], (5, 0, Event::Key(27)));
        assert_eq!(ev[6], (6, 0, Event::Menu(2, 7)));
        assert!(parse_script("x:key:a").is_err());
        assert!(parse_script("1:jump").is_err());
    }

    #[test]
    fn frame_paths() {
        assert_eq!(frame_path("out/f%04d.png", 1, 7), "out/f0007.png");
        assert_eq!(frame_path("out/f%d.png", 2, 12), "out/f12-w2.png");
        assert_eq!(frame_path("last.png", 1, 3), "last.png");
        assert_eq!(frame_path("dir.v/last", 3, 1), "dir.v/last-w3");
    }
}
