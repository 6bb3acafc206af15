//! The C entry points. Each converts its arguments, checks what needs no state, and calls
//! into the current context. No panic crosses into C: every call runs under
//! `catch_unwind`, and a call with no current context does nothing (returns 0).

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

mod attrib_gen;
pub mod get;
pub mod immediate;
pub mod matrix;
pub mod osmesa;
pub mod state;

pub use attrib_gen::*;
pub use get::*;
pub use immediate::*;
pub use matrix::*;
pub use osmesa::*;
pub use state::*;

use crate::context::Context;
use crate::gl::*;
use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};

thread_local! {
    /// The context current in this thread (OSMesaMakeCurrent), or null.
    static CURRENT: Cell<*mut osmesa::Handle> = const { Cell::new(std::ptr::null_mut()) };
}

pub(crate) fn current_handle() -> *mut osmesa::Handle {
    CURRENT.with(|c| c.get())
}

pub(crate) fn set_current_handle(h: *mut osmesa::Handle) {
    CURRENT.with(|c| c.set(h));
}

/// Run `f` on the current context. Without one, or if `f` panics, returns `R::default()`.
#[inline]
pub(crate) fn with_ctx<R: Default>(f: impl FnOnce(&mut Context) -> R) -> R {
    let h = current_handle();
    if h.is_null() {
        return R::default();
    }
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `h` was made current on this thread by OSMesaMakeCurrent, which refuses a
        // context current in another thread; it stays alive until released here (destroying
        // a current context defers the free until it is released).
        let ctx = unsafe { &mut (*h).ctx };
        f(ctx)
    }));
    r.unwrap_or_else(|_| {
        internal_error();
        R::default()
    })
}

/// Like [`with_ctx`] for commands that are not allowed between glBegin and glEnd (2.6.3):
/// there they raise GL_INVALID_OPERATION and do nothing.
#[inline]
pub(crate) fn with_ctx_outside<R: Default>(f: impl FnOnce(&mut Context) -> R) -> R {
    with_ctx(|c| {
        if c.begin_mode.is_some() {
            c.set_error(GL_INVALID_OPERATION);
            R::default()
        } else {
            f(c)
        }
    })
}

#[cold]
fn internal_error() {
    // The panic message has been printed by the default hook; record that the call failed.
    let h = current_handle();
    if !h.is_null() {
        // SAFETY: as in with_ctx; the closure that panicked no longer borrows the context.
        unsafe { (*h).ctx.set_error(GL_OUT_OF_MEMORY) };
    }
}

/// Convert a C boolean.
#[inline(always)]
pub(crate) fn b(v: GLboolean) -> bool {
    v != 0
}
