//! GLUT's error and warning messages, and freeglut's glutInitErrorFunc/glutInitWarningFunc
//! (and their `Ucall` forms) that take them over.
//!
//! The program's handler has the C type `void (*)(const char *fmt, va_list ap)`. Rust (stable)
//! cannot make a `va_list`, but on x86_64 System V one is a pointer to a small structure
//! whose layout the ABI fixes (gp_offset, fp_offset, overflow_arg_area, reg_save_area):
//! with both offsets at their ends (48 and 176: every register slot used) `va_arg` takes
//! each argument from `overflow_arg_area` in turn, so an array holding the message pointer
//! there makes `("%s", ap)` a valid format and argument list for vprintf and friends. The
//! handler is called that way. On other targets the `va_list` representation differs; there
//! the handler is kept but not called and the message is printed as without one.
//!
//! After the error handler returns the program ends with status 1 (freeglut's fgError does
//! the same); after a warning handler it goes on.

use crate::state::MessageCb;
use std::ffi::c_void;
use std::sync::Mutex;

/// The handlers, outside the GLUT state so that a message can be reported while that state
/// is locked.
struct Handlers {
    error: Option<MessageCb>,
    warning: Option<MessageCb>,
}

// SAFETY: the handlers are function pointers and the program's user data, only used on the
// GLUT thread (GLUT's API contract, as for the state).
unsafe impl Send for Handlers {}

static HANDLERS: Mutex<Handlers> = Mutex::new(Handlers { error: None, warning: None });

fn handlers() -> std::sync::MutexGuard<'static, Handlers> {
    HANDLERS.lock().unwrap_or_else(|e| e.into_inner())
}

pub fn set_error(cb: Option<MessageCb>) {
    handlers().error = cb;
}

pub fn set_warning(cb: Option<MessageCb>) {
    handlers().warning = cb;
}

/// Call `cb` with the format "%s" and a `va_list` holding `msg`.
#[cfg(all(target_arch = "x86_64", unix))]
fn call_handler(cb: MessageCb, msg: &str) -> bool {
    /// One element of the x86_64 System V `va_list` array (its ABI, section 3.5.7).
    #[repr(C)]
    struct VaListTag {
        gp_offset: u32,
        fp_offset: u32,
        overflow_arg_area: *mut c_void,
        reg_save_area: *mut c_void,
    }
    let text = std::ffi::CString::new(msg.replace('\0', " ")).expect("NULs replaced");
    let mut args: [*const std::ffi::c_char; 1] = [text.as_ptr()];
    let mut ap = VaListTag {
        gp_offset: 6 * 8,
        fp_offset: 6 * 8 + 8 * 16,
        overflow_arg_area: args.as_mut_ptr().cast(),
        reg_save_area: std::ptr::null_mut(),
    };
    // SAFETY: `ap` is a well-formed va_list whose only argument is a pointer to the
    // NUL-terminated `text`, matching the format "%s"; `ap`, `args` and `text` outlive the
    // call. The handler is the program's, with freeglut's signature.
    unsafe { cb.call(c"%s".as_ptr(), (&mut ap as *mut VaListTag).cast()) };
    true
}

#[cfg(not(all(target_arch = "x86_64", unix)))]
fn call_handler(_cb: MessageCb, _msg: &str) -> bool {
    false
}

/// Report a fatal error (the handler's, else on stderr) and end the program with status 1.
pub fn error(msg: &str) -> ! {
    let cb = handlers().error;
    if !cb.is_some_and(|cb| call_handler(cb, msg)) {
        eprintln!("glut (softgl headless): {msg}");
    }
    std::process::exit(1)
}

/// Report a warning (the handler's, else on stderr); the program goes on.
pub fn warning(msg: &str) {
    let cb = handlers().warning;
    if !cb.is_some_and(|cb| call_handler(cb, msg)) {
        eprintln!("glut (softgl headless) warning: {msg}");
    }
}
