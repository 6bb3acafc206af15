//! SOFTGL_DEBUG=1: what softgl catches is reported on stderr as it happens (as Mesa's
//! MESA_DEBUG does): each GL error once per (error, entry point), and caught panics.

use std::collections::HashSet;
use std::sync::{Mutex, OnceLock};

/// Whether SOFTGL_DEBUG is set (to anything but empty or `0`); read once.
#[inline]
pub fn enabled() -> bool {
    static DEBUG: OnceLock<bool> = OnceLock::new();
    *DEBUG.get_or_init(|| std::env::var("SOFTGL_DEBUG").is_ok_and(|v| !v.is_empty() && v != "0"))
}

fn error_name(e: u32) -> String {
    match e {
        0x0500 => "GL_INVALID_ENUM".into(),
        0x0501 => "GL_INVALID_VALUE".into(),
        0x0502 => "GL_INVALID_OPERATION".into(),
        0x0503 => "GL_STACK_OVERFLOW".into(),
        0x0504 => "GL_STACK_UNDERFLOW".into(),
        0x0505 => "GL_OUT_OF_MEMORY".into(),
        0x0506 => "GL_INVALID_FRAMEBUFFER_OPERATION".into(),
        e => format!("0x{e:04x}"),
    }
}

/// The C entry point on the current stack: the outermost frame whose symbol is an
/// unmangled gl*, glX* or OSMesa* name (the `#[no_mangle]` functions). Needs the symbols
/// the release profile keeps (`debug = 1`).
fn entry_point() -> Option<String> {
    let bt = std::backtrace::Backtrace::force_capture().to_string();
    bt.lines()
        .filter_map(|l| l.trim().split_once(": ").map(|(_, name)| name.trim()))
        .rfind(|n| !n.contains("::") && (n.starts_with("gl") || n.starts_with("OSMesa")))
        .map(str::to_string)
}

/// A GL error was recorded (`Context::set_error`): printed the first time this error
/// arises in this entry point.
#[cold]
#[inline(never)]
pub fn gl_error(e: u32) {
    static SEEN: Mutex<Option<HashSet<(u32, String)>>> = Mutex::new(None);
    let entry = entry_point().unwrap_or_else(|| "(unknown entry point)".into());
    let mut seen = SEEN.lock().unwrap_or_else(|p| p.into_inner());
    if seen.get_or_insert_with(HashSet::new).insert((e, entry.clone())) {
        eprintln!("softgl: {} in {entry} (SOFTGL_DEBUG: printed once per error and entry point)", error_name(e));
    }
}
