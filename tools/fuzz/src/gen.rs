//! The call-stream generator: one seeded stream of legal C calls per thread.
//!
//! "Legal" means every pointer handed to GL points to memory of the size the call declares
//! (per the GL 1.5 spec and the pixel-store state), every pointer GL keeps (vertex arrays,
//! selection and feedback buffers, the OSMesa color buffer) stays valid while GL may use
//! it, and GL is called only with a context current. Everything else is random: valid and
//! invalid enums, sizes, NaN/Inf/huge/denormal values, unbalanced stacks and Begin/End.
//!
//! The decisions depend only on the seed, not on what the library answers, so the same seed
//! is the same stream on any library, except where an answer sizes a buffer (glGetTexImage
//! asks the level's size first) or a failed OSMesaMakeCurrent leaves no context current.

use crate::lib_gl::*;
use crate::pixel::{self, Store};
use crate::sys::{self, GBuf, Ring};
use crate::table::*;
use std::ffi::c_void;
use std::fmt::{self, Write as _};
use std::sync::atomic::Ordering;

/// Vertices every vertex array holds: draws index below this.
const MAXV: usize = 64;
/// Bytes in the buffer objects that vertex arrays and indices may point into (1 and 2):
/// MAXV vertices at the largest stride generated (64) plus the largest offset and element.
const VBO_BYTES: usize = 64 * MAXV + 256;
const MAX_CTX: usize = 3;

// ------------------------------------------------------------------------------------ rng

/// splitmix64 from a seed, or (for libFuzzer) the input's bytes, 8 per decision, then
/// splitmix64 of what was read once they run out (the stream ends at the next action).
pub struct Rng {
    s: u64,
    bytes: Option<(Vec<u8>, usize)>,
}

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng { s: seed ^ 0x9E37_79B9_7F4A_7C15, bytes: None }
    }
    pub fn from_bytes(data: &[u8]) -> Rng {
        Rng { s: 0, bytes: Some((data.to_vec(), 0)) }
    }
    /// The input bytes are used up (never, for a seeded Rng).
    pub fn exhausted(&self) -> bool {
        self.bytes.as_ref().is_some_and(|(d, p)| *p >= d.len())
    }
    pub fn next_u64(&mut self) -> u64 {
        if let Some((d, p)) = &mut self.bytes {
            if *p < d.len() {
                let mut w = [0u8; 8];
                let n = (d.len() - *p).min(8);
                w[..n].copy_from_slice(&d[*p..*p + n]);
                *p += n;
                let v = u64::from_le_bytes(w);
                self.s ^= v;
                return v;
            }
        }
        self.s = self.s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
    /// `pct` percent of the time.
    pub fn pct(&mut self, pct: usize) -> bool {
        self.below(100) < pct
    }
    pub fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len())]
    }
    pub fn range(&mut self, lo: i32, hi: i32) -> i32 {
        lo + self.below((hi - lo + 1) as usize) as i32
    }
}

// ------------------------------------------------------------------ C-like call arguments

/// A call argument: how it prints in the log, and its C value.
pub trait Arg {
    type R;
    fn show(&self, s: &mut String);
    fn raw(&self) -> Self::R;
}

macro_rules! plain_arg {
    ($($t:ty),*) => {$(
        impl Arg for $t {
            type R = $t;
            fn show(&self, s: &mut String) {
                let _ = write!(s, "{}", self);
            }
            fn raw(&self) -> $t {
                *self
            }
        }
    )*};
}
plain_arg!(i32, u32, u8, i8, i16, u16, isize);

impl Arg for f32 {
    type R = f32;
    fn show(&self, s: &mut String) {
        show_float(*self as f64, s, "f");
    }
    fn raw(&self) -> f32 {
        *self
    }
}

impl Arg for f64 {
    type R = f64;
    fn show(&self, s: &mut String) {
        show_float(*self, s, "");
    }
    fn raw(&self) -> f64 {
        *self
    }
}

fn show_float(x: f64, s: &mut String, suffix: &str) {
    if x.is_nan() {
        s.push_str("NAN");
    } else if x.is_infinite() {
        s.push_str(if x > 0.0 { "INFINITY" } else { "-INFINITY" });
    } else {
        let _ = write!(s, "{x:e}{suffix}");
    }
}

/// An enum argument (printed by name).
#[derive(Clone, Copy)]
pub struct E(pub GLenum);

impl Arg for E {
    type R = GLenum;
    fn show(&self, s: &mut String) {
        match enum_name(self.0) {
            Some(n) => s.push_str(n),
            None => {
                let _ = write!(s, "0x{:x}", self.0);
            }
        }
    }
    fn raw(&self) -> GLenum {
        self.0
    }
}

/// A pointer argument: a guard buffer (printed as its name bN) or NULL.
pub struct P<T> {
    ptr: *mut T,
    id: u64,
}

impl<T> Clone for P<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for P<T> {}

impl<T> P<T> {
    pub fn of(b: &Buf) -> P<T> {
        P { ptr: b.g.ptr as *mut T, id: b.id }
    }
    pub fn null() -> P<T> {
        P { ptr: std::ptr::null_mut(), id: 0 }
    }
    /// An offset into the bound buffer object, as GL takes it in a pointer argument.
    pub fn offset(off: usize) -> P<T> {
        P { ptr: off as *mut T, id: u64::MAX }
    }
}

impl<T> Arg for P<T> {
    type R = *mut T;
    fn show(&self, s: &mut String) {
        match self.id {
            0 => s.push_str("NULL"),
            u64::MAX => {
                let _ = write!(s, "(void *){}", self.ptr as usize);
            }
            // Zero bytes up to a guard page (mmap of PROT_READ, MAP_NORESERVE pages).
            0xffff_ffff_ffff_fffe => s.push_str("huge_zeros"),
            id => {
                let _ = write!(s, "b{id}");
            }
        }
    }
    fn raw(&self) -> *mut T {
        self.ptr
    }
}

/// The source of an unpack: a guard buffer, or the read-only zero region for an image too
/// large to allocate.
pub enum Src {
    B(Buf),
    Huge(*mut u8),
}

impl Src {
    fn p<T>(&self) -> P<T> {
        match self {
            Src::B(b) => P::of(b),
            Src::Huge(p) => P { ptr: *p as *mut T, id: u64::MAX - 1 },
        }
    }
}

/// A guard buffer with its log name.
pub struct Buf {
    pub g: GBuf,
    pub id: u64,
}

/// Log a GL call as C text, then make it. Arguments are evaluated twice (for the log and
/// for the call): pass variables or side-effect-free expressions.
macro_rules! call {
    ($s:ident, $f:ident ( $($a:expr),* $(,)? )) => {{
        let mut line = String::with_capacity(96);
        line.push_str(concat!("gl", stringify!($f), "("));
        #[allow(unused_variables)]
        let start = line.len();
        $(
            if line.len() > start {
                line.push_str(", ");
            }
            Arg::show(&$a, &mut line);
        )*
        line.push_str(");");
        $s.log(&line);
        // SAFETY: the generator's contract: a context is current and every pointer argument
        // points to memory of the size the call declares (module docs).
        #[allow(unused_unsafe)]
        unsafe {
            $s.lib.gl.$f($(Arg::raw(&$a)),*)
        }
    }};
}

// ------------------------------------------------------------------------------ state

struct Ctx {
    h: OsCtx,
    name: usize,
    format: GLenum,
    /// OSMESA_ROW_LENGTH as last set (0: the width).
    row_length: i32,
    /// Index in `pool` of the buffer bound while current.
    buf: Option<usize>,
    /// Width and height it was bound with.
    bw: usize,
    bh: usize,
    initialized: bool,
    units: i32,
}

/// An OSMesa color buffer: rows of `rowcap` pixels, `h` rows, `bpp` bytes per pixel.
struct OsBuf {
    b: Buf,
    rowcap: usize,
    h: usize,
    bpp: usize,
}

pub struct Fz<'a> {
    pub lib: &'a Lib,
    rng: Rng,
    ring: &'static Ring,
    verbose: bool,
    tid: u32,
    budget: u64,
    calls: u64,
    ctxs: Vec<Ctx>,
    next_ctx_name: usize,
    cur: Option<usize>,
    pool: Vec<Option<OsBuf>>,
    /// Buffers GL may keep pointers to (arrays, select/feedback): kept for the thread's life.
    arena: Vec<Buf>,
    /// glGetError answers seen.
    pub errors: u64,
    pub oom: u64,
}

static BUF_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// The (function, calls) mix: weights of the generator's actions.
type Action = fn(&mut Fz);

const ACTIONS: &[(u32, Action)] = &[
    (10, |f: &mut Fz| f.act_enable()),
    (22, |f: &mut Fz| f.act_state()),
    (16, |f: &mut Fz| f.act_begin_end()),
    (8, |f: &mut Fz| f.act_matrix()),
    (10, |f: &mut Fz| f.act_texture()),
    (5, |f: &mut Fz| f.act_pixel_store()),
    (9, |f: &mut Fz| f.act_pixel_rect()),
    (7, |f: &mut Fz| f.act_lists()),
    (10, |f: &mut Fz| f.act_arrays()),
    (4, |f: &mut Fz| f.act_select_feedback()),
    (5, |f: &mut Fz| f.act_attrib_stack()),
    (12, |f: &mut Fz| f.act_get()),
    (3, |f: &mut Fz| f.act_eval()),
    (3, |f: &mut Fz| f.act_buffer_objects()),
    (4, |f: &mut Fz| f.act_osmesa()),
    (3, |f: &mut Fz| f.act_clear_finish()),
];

impl<'a> Fz<'a> {
    pub fn new(lib: &'a Lib, seed: u64, tid: u32, budget: u64, verbose: bool) -> Fz<'a> {
        let rng = Rng::new(seed.wrapping_mul(0x1000_0000_01b3).wrapping_add(tid as u64 * 7919));
        Fz::with_rng(lib, rng, tid, budget, verbose)
    }

    /// A stream whose decisions come from `rng` (libFuzzer: from its input).
    pub fn with_rng(lib: &'a Lib, rng: Rng, tid: u32, budget: u64, verbose: bool) -> Fz<'a> {
        Fz {
            lib,
            rng,
            ring: &sys::report().rings[tid as usize],
            verbose,
            tid,
            budget,
            calls: 0,
            ctxs: Vec::new(),
            next_ctx_name: 0,
            cur: None,
            pool: Vec::new(),
            arena: Vec::new(),
            errors: 0,
            oom: 0,
        }
    }

    fn log(&mut self, line: &str) {
        self.ring.push(line.as_bytes());
        self.calls += 1;
        sys::report().calls.fetch_add(1, Ordering::Relaxed);
        if self.verbose {
            println!("/* t{} #{} */ {line}", self.tid, self.calls);
        }
    }

    /// A comment line in the log (buffer declarations, answers); not a call.
    fn note(&mut self, a: fmt::Arguments) {
        let s = format!("/* {a} */");
        self.ring.push(s.as_bytes());
        if self.verbose {
            println!("/* t{} */ {s}", self.tid);
        }
    }

    /// A guard buffer of `len` bytes filled with random bytes.
    fn buf(&mut self, len: usize) -> Buf {
        let mut g = GBuf::new(len);
        for (i, b) in g.bytes_mut().iter_mut().enumerate() {
            if i % 8 == 0 {
                let r = self.rng.next_u64();
                *b = r as u8;
            } else {
                *b = (i as u8).wrapping_mul(37);
            }
        }
        let id = BUF_ID.fetch_add(1, Ordering::Relaxed);
        self.note(format_args!("b{id}: {len} bytes at {:p}", g.ptr));
        Buf { g, id }
    }

    /// A buffer of `n` values from `f`.
    fn buf_of<T: Copy>(&mut self, n: usize, mut f: impl FnMut(&mut Rng) -> T) -> Buf {
        let b = self.buf(n * std::mem::size_of::<T>());
        let p = b.g.ptr as *mut T;
        for i in 0..n {
            let v = f(&mut self.rng);
            // SAFETY: i < n elements of T in a buffer of n * size_of::<T>() bytes, aligned
            // (the buffer ends at a page boundary and holds whole elements).
            unsafe { p.add(i).write(v) };
        }
        b
    }

    /// Output buffer: filled with 0xA5 (and its slack before it) for the content check.
    fn out_buf(&mut self, len: usize) -> Buf {
        let mut b = self.buf(len);
        b.g.bytes_mut().fill(0xA5);
        b.g.slack_mut().fill(0xA5);
        b
    }

    /// Report bytes of `b` outside `allowed` (sorted ranges) that are no longer 0xA5.
    fn check_writes(&mut self, what: &str, b: &Buf, allowed: &[(usize, usize)]) {
        let bytes = b.g.bytes();
        let mut ok = vec![false; bytes.len()];
        for &(s, e) in allowed {
            for o in ok.iter_mut().take(e.min(bytes.len())).skip(s) {
                *o = true;
            }
        }
        let bad = bytes.iter().zip(&ok).filter(|(&v, &o)| !o && v != 0xA5).count();
        let slack_bad = b.g.slack().iter().filter(|&&v| v != 0xA5).count();
        if bad + slack_bad > 0 {
            let first = bytes.iter().zip(&ok).position(|(&v, &o)| !o && v != 0xA5);
            let msg = format!(
                "{what}: {bad} bytes written outside the allowed region of b{} ({} bytes; first at {:?}), {slack_bad} before it",
                b.id,
                bytes.len(),
                first
            );
            self.note(format_args!("OVERWRITE {msg}"));
            sys::set_overwrite(&msg);
        }
    }

    // --------------------------------------------------------------------- values

    fn f(&mut self) -> f32 {
        match self.rng.below(40) {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => f32::NEG_INFINITY,
            3 => 1e30,
            4 => -1e30,
            5 => 1e-40, // denormal
            6 => -0.0,
            7 => f32::MAX,
            8 => 1e9,
            9 => 0.0,
            10..=19 => self.rng.range(-64, 64) as f32,
            _ => (self.rng.next_u64() % 20001) as f32 / 10000.0 - 1.0,
        }
    }

    /// A float that is usually an ordinary coordinate.
    fn coord(&mut self) -> f32 {
        if self.rng.pct(8) {
            self.f()
        } else {
            (self.rng.next_u64() % 4001) as f32 / 1000.0 - 2.0
        }
    }

    fn d(&mut self) -> f64 {
        if self.rng.pct(3) {
            return 1e300;
        }
        self.f() as f64
    }

    fn i(&mut self) -> i32 {
        match self.rng.below(20) {
            0 => i32::MAX,
            1 => i32::MIN,
            2 => -1,
            3 => 0x7fff,
            4 => self.rng.next_u64() as i32,
            _ => self.rng.range(0, 64),
        }
    }

    /// An image size: usually small, sometimes zero, negative or odd.
    fn dim(&mut self) -> i32 {
        match self.rng.below(30) {
            0 => -1,
            1 => 0,
            2 => self.rng.range(65, 300),
            3 => 256,
            4..=8 => 1 << self.rng.below(7),
            _ => self.rng.range(1, 40),
        }
    }

    /// 85% from `valid`, else any 1.x enum or a random value.
    fn e(&mut self, valid: &[GLenum]) -> GLenum {
        match self.rng.below(100) {
            0..=84 => self.rng.pick(valid),
            85..=94 => self.rng.pick(ALL_ENUMS),
            95..=97 => self.rng.next_u64() as u32 & 0xffff,
            _ => self.rng.next_u64() as u32,
        }
    }

    // ------------------------------------------------------------------- driving

    pub fn run(&mut self) {
        self.act_create_context();
        self.act_make_current();
        let total: u32 = ACTIONS.iter().map(|a| a.0).sum();
        while self.calls < self.budget && !self.rng.exhausted() {
            if self.cur.is_none() {
                if self.ctxs.is_empty() || self.rng.pct(30) {
                    self.act_create_context();
                }
                self.act_make_current();
                if self.cur.is_none() {
                    // Nothing could be made current (e.g. no context can be created): stop.
                    if self.ctxs.is_empty() {
                        break;
                    }
                    continue;
                }
            }
            let mut r = self.rng.below(total as usize) as u32;
            for &(w, f) in ACTIONS {
                if r < w {
                    f(self);
                    break;
                }
                r -= w;
            }
            if self.cur.is_some() && self.rng.pct(12) {
                self.check_error();
            }
        }
        self.teardown();
    }

    fn check_error(&mut self) {
        for _ in 0..4 {
            let e = call!(self, GetError());
            if e == GL_NO_ERROR {
                break;
            }
            self.errors += 1;
            if e == GL_OUT_OF_MEMORY {
                self.oom += 1;
                sys::report().oom.fetch_add(1, Ordering::Relaxed);
                self.note(format_args!("GL_OUT_OF_MEMORY"));
            }
        }
    }

    fn teardown(&mut self) {
        if self.cur.is_some() {
            call!(self, Finish());
            self.release();
        }
        while let Some(c) = self.ctxs.pop() {
            self.log(&format!("OSMesaDestroyContext(ctx{});", c.name));
            // SAFETY: a live context from OSMesaCreateContextExt, current nowhere.
            unsafe { (self.lib.os.destroy)(c.h) };
        }
    }

    // ---------------------------------------------------------------- OSMesa

    fn act_create_context(&mut self) {
        if self.ctxs.len() >= MAX_CTX {
            self.act_destroy();
        }
        let format = self.rng.pick(&[GL_RGBA, GL_RGBA, OSMESA_BGRA, OSMESA_ARGB, GL_RGB, OSMESA_BGR, OSMESA_RGB_565]);
        let depth = self.rng.pick(&[0, 16, 24, 24, 32]);
        let stencil = self.rng.pick(&[0, 8, 8]);
        let accum = self.rng.pick(&[0, 0, 16]);
        let share =
            if !self.ctxs.is_empty() && self.rng.pct(30) { Some(self.rng.below(self.ctxs.len())) } else { None };
        let name = self.next_ctx_name;
        self.next_ctx_name += 1;
        let share_h = share.map_or(std::ptr::null_mut(), |i| self.ctxs[i].h);
        let share_s = share.map_or("NULL".to_string(), |i| format!("ctx{}", self.ctxs[i].name));
        self.log(&format!(
            "OSMesaContext ctx{name} = OSMesaCreateContextExt({}, {depth}, {stencil}, {accum}, {share_s});",
            os_format_name(format)
        ));
        // SAFETY: plain values and a live (or null) sharelist context.
        let h = unsafe { (self.lib.os.create_ext)(format, depth, stencil, accum, share_h) };
        if h.is_null() {
            self.note(format_args!("ctx{name} is NULL"));
            return;
        }
        self.ctxs.push(Ctx { h, name, format, row_length: 0, buf: None, bw: 0, bh: 0, initialized: false, units: 1 });
    }

    fn act_destroy(&mut self) {
        if self.ctxs.is_empty() {
            return;
        }
        let i = self.rng.below(self.ctxs.len());
        if self.cur == Some(i) {
            call!(self, Finish());
            self.release();
        }
        let c = self.ctxs.remove(i);
        if let Some(cur) = self.cur {
            if cur > i {
                self.cur = Some(cur - 1);
            }
        }
        self.log(&format!("OSMesaDestroyContext(ctx{});", c.name));
        // SAFETY: a live context, current nowhere (released above if it was here; contexts
        // never leave their thread).
        unsafe { (self.lib.os.destroy)(c.h) };
    }

    /// OSMesaMakeCurrent(NULL, NULL, ...): nothing current afterwards.
    fn release(&mut self) {
        self.log("OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);");
        // SAFETY: Mesa's documented way to release the current context.
        unsafe { (self.lib.os.make_current)(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) };
        if let Some(c) = self.cur.take() {
            self.ctxs[c].buf = None;
        }
    }

    /// Bind a context (maybe the current one) to a new or pooled buffer.
    fn act_make_current(&mut self) {
        if self.ctxs.is_empty() {
            return;
        }
        let ci = self.rng.below(self.ctxs.len());
        let format = self.ctxs[ci].format;
        let (ty, bpp) = match format {
            OSMESA_RGB_565 => (GL_UNSIGNED_SHORT_5_6_5, 2),
            GL_RGB | OSMESA_BGR => (GL_UNSIGNED_BYTE, 3),
            GL_RGBA if self.rng.pct(15) => (GL_FLOAT, 16),
            _ => (GL_UNSIGNED_BYTE, 4),
        };
        let (w, h) = match self.rng.below(12) {
            0 => (1, 1),
            1 => (self.rng.range(100, 300) as usize, self.rng.range(1, 8) as usize),
            2 => (self.rng.range(1, 8) as usize, self.rng.range(60, 200) as usize),
            _ => (self.rng.range(1, 96) as usize, self.rng.range(1, 96) as usize),
        };
        let rl = self.ctxs[ci].row_length.max(0) as usize;
        let need_row = rl.max(w);
        // Reuse a pooled buffer that fits (not bound to another current context: only one
        // context is current per thread, so any pooled buffer but the current one's).
        let cur_buf = self.cur.and_then(|c| self.ctxs[c].buf);
        let reuse = (0..self.pool.len()).find(|&i| {
            Some(i) != cur_buf
                && self.pool[i].as_ref().is_some_and(|p| p.bpp == bpp && p.rowcap >= need_row && p.h >= h)
        });
        let bi = match reuse {
            Some(i) if self.rng.pct(60) => i,
            _ => {
                let rowcap = need_row + if self.rng.pct(40) { self.rng.below(40) } else { 0 };
                let b = self.buf(rowcap * h * bpp);
                self.pool.push(Some(OsBuf { b, rowcap, h, bpp }));
                self.pool.len() - 1
            }
        };
        let prev = self.cur.map(|c| (c, self.ctxs[c].buf));
        let finished = prev.is_some() && self.rng.pct(90);
        if finished {
            call!(self, Finish());
        }
        // The content check after glFinish looks for bytes GL changed outside the image:
        // fill the buffer before the bind when nothing may be pending for it (a flush of
        // unfinished rendering into the previous binding of this very buffer is allowed),
        // else after.
        let pending = !finished && prev.is_some_and(|(_, pb)| pb == Some(bi));
        let fill = |p: &mut OsBuf| {
            p.b.g.bytes_mut().fill(0xA5);
            p.b.g.slack_mut().fill(0xA5);
        };
        if !pending {
            fill(self.pool[bi].as_mut().unwrap());
        }
        let (ptr, id) = {
            let p = self.pool[bi].as_ref().unwrap();
            (p.b.g.mv(), p.b.id)
        };
        self.log(&format!(
            "OSMesaMakeCurrent(ctx{}, b{id}, {}, {w}, {h});",
            self.ctxs[ci].name,
            enum_name(ty).unwrap_or("?")
        ));
        // SAFETY: a live context and a buffer of at least max(row length, w) * h * bpp bytes.
        let ok = unsafe { (self.lib.os.make_current)(self.ctxs[ci].h, ptr, ty, w as i32, h as i32) };
        if let Some((pc, _)) = prev {
            self.ctxs[pc].buf = None;
        }
        if pending {
            fill(self.pool[bi].as_mut().unwrap());
        }
        if ok == 0 {
            self.note(format_args!("OSMesaMakeCurrent failed"));
            self.cur = None;
            self.release();
        } else {
            self.cur = Some(ci);
            self.ctxs[ci].buf = Some(bi);
            self.ctxs[ci].bw = w;
            self.ctxs[ci].bh = h;
        }
        // The previous buffer, finished and bound nowhere now, may be freed by the program.
        if let Some((_, Some(pb))) = prev {
            if finished && Some(pb) != self.cur.and_then(|c| self.ctxs[c].buf) && self.rng.pct(50) {
                if let Some(p) = self.pool[pb].take() {
                    self.note(format_args!("free(b{})", p.b.id));
                }
            }
        }
        if ok != 0 && !self.ctxs[ci].initialized {
            self.init_context();
        }
    }

    /// First time current: every vertex array gets a valid pointer (so that any array the
    /// stream enables points to MAXV vertices), buffer objects 1 and 2 get VBO_BYTES bytes of
    /// indices below MAXV.
    fn init_context(&mut self) {
        let ci = self.cur.unwrap();
        self.ctxs[ci].initialized = true;
        let q = self.out_buf(4);
        call!(self, GetIntegerv(E(GL_MAX_TEXTURE_UNITS), P::<i32>::of(&q)));
        // SAFETY: 4 bytes, aligned.
        let units = unsafe { *(q.g.ptr as *const i32) };
        self.ctxs[ci].units = if (1..=8).contains(&units) { units } else { 1 };
        let data = self.buf_of::<u32>(VBO_BYTES / 4, |r| r.below(MAXV) as u32);
        for name in [1u32, 2] {
            for target in [GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER] {
                call!(self, BindBuffer(E(target), name));
                call!(self, BufferData(E(target), VBO_BYTES as isize, P::<c_void>::of(&data), E(GL_STATIC_DRAW)));
                call!(self, BindBuffer(E(target), 0u32));
            }
        }
        for kind in 0..8 {
            if kind == 4 {
                for u in 0..self.ctxs[ci].units {
                    let unit = GL_TEXTURE0 + u as u32;
                    call!(self, ClientActiveTexture(E(unit)));
                    self.set_pointer(kind, true);
                }
                call!(self, ClientActiveTexture(E(GL_TEXTURE0)));
            } else {
                self.set_pointer(kind, true);
            }
        }
        // Every array must point somewhere now: an error here is the generator's bug.
        let e = call!(self, GetError());
        if e != GL_NO_ERROR {
            self.note(format_args!("context setup raised 0x{e:x}"));
            sys::set_overwrite("context setup raised a GL error (generator bug)");
        }
    }

    fn act_osmesa(&mut self) {
        match self.rng.below(10) {
            0..=2 => self.act_make_current(),
            3 => {
                call!(self, Finish());
                self.release();
            }
            4 => {
                self.act_create_context();
            }
            5 if self.rng.pct(50) => self.act_destroy(),
            5 => {
                self.log("OSMesaGetCurrentContext();");
                // SAFETY: no arguments.
                let h = unsafe { (self.lib.os.get_current)() };
                let want = self.cur.map_or(std::ptr::null_mut(), |c| self.ctxs[c].h);
                if h != want {
                    self.note(format_args!("OSMesaGetCurrentContext returned {h:?}, expected {want:?}"));
                    sys::set_overwrite("OSMesaGetCurrentContext returned the wrong context");
                }
            }
            6 => {
                // ROW_LENGTH within what the bound buffer holds.
                let Some(bi) = self.cur.and_then(|c| self.ctxs[c].buf) else { return };
                let rowcap = self.pool[bi].as_ref().unwrap().rowcap as i32;
                let v = match self.rng.below(6) {
                    0 => 0,
                    1 => -1,
                    _ => self.rng.range(1, rowcap),
                };
                // Copies made so far lie where the old row length put them: judge them now
                // (the check refills the buffer), the next check judges the new layout.
                self.check_color_buffer();
                self.log(&format!("OSMesaPixelStore(OSMESA_ROW_LENGTH, {v});"));
                // SAFETY: plain values.
                unsafe { (self.lib.os.pixel_store)(OSMESA_ROW_LENGTH, v) };
                if v >= 0 {
                    let c = self.cur.unwrap();
                    self.ctxs[c].row_length = v;
                }
            }
            7 => {
                let (p, v) = if self.rng.pct(80) { (OSMESA_Y_UP, self.rng.range(0, 1)) } else { (self.i(), self.i()) };
                // ROW_LENGTH only through the branch above, which keeps it within the buffer.
                let p = if p == OSMESA_ROW_LENGTH { OSMESA_Y_UP } else { p };
                self.log(&format!("OSMesaPixelStore(0x{p:x}, {v});"));
                // SAFETY: plain values.
                unsafe { (self.lib.os.pixel_store)(p, v) };
            }
            8 => {
                let p = self.rng.pick(&[0x20, 0x21, 0x22, 0x23, 0x24, 0x25, 0x10, 0x11, 0x30, 0x31, 0x32, 0x99]);
                let out = self.out_buf(4);
                self.log(&format!("OSMesaGetIntegerv(0x{p:x}, b{});", out.id));
                // SAFETY: one GLint of output.
                unsafe { (self.lib.os.get_integerv)(p, out.g.ptr as *mut GLint) };
            }
            _ => {
                let Some(c) = self.cur else { return };
                let outs: Vec<Buf> = (0..3).map(|_| self.out_buf(4)).collect();
                let pp = self.out_buf(8);
                let depth = self.rng.pct(50);
                let fname = if depth { "OSMesaGetDepthBuffer" } else { "OSMesaGetColorBuffer" };
                self.log(&format!(
                    "{fname}(ctx{}, b{}, b{}, b{}, b{});",
                    self.ctxs[c].name, outs[0].id, outs[1].id, outs[2].id, pp.id
                ));
                let f = if depth { self.lib.os.get_depth_buffer } else { self.lib.os.get_color_buffer };
                // SAFETY: three GLint outputs and one pointer output.
                unsafe {
                    f(
                        self.ctxs[c].h,
                        outs[0].g.ptr as *mut GLint,
                        outs[1].g.ptr as *mut GLint,
                        outs[2].g.ptr as *mut GLint,
                        pp.g.ptr as *mut *mut c_void,
                    )
                };
            }
        }
    }

    // ------------------------------------------------------------------ state

    fn act_enable(&mut self) {
        let cap = self.e(CAPS);
        match self.rng.below(10) {
            0..=5 => {
                call!(self, Enable(E(cap)));
            }
            6..=8 => {
                call!(self, Disable(E(cap)));
            }
            _ => {
                call!(self, IsEnabled(E(cap)));
            }
        }
    }

    /// One of the many state setters with random (valid or not) arguments.
    fn act_state(&mut self) {
        let g = &self.lib.gl;
        match self.rng.below(46) {
            0 => {
                let (s, d) = (self.e(BLEND_FACTORS), self.e(BLEND_FACTORS));
                call!(self, BlendFunc(E(s), E(d)));
            }
            1 => {
                let f = self.e(FUNCS);
                call!(self, DepthFunc(E(f)));
            }
            2 => {
                let (f, r) = (self.e(FUNCS), self.f());
                call!(self, AlphaFunc(E(f), r));
            }
            3 => {
                let (f, r, m) = (self.e(FUNCS), self.i(), self.rng.next_u64() as u32);
                call!(self, StencilFunc(E(f), r, m));
            }
            4 => {
                let (a, b, c) = (self.e(STENCIL_OPS), self.e(STENCIL_OPS), self.e(STENCIL_OPS));
                call!(self, StencilOp(E(a), E(b), E(c)));
            }
            5 => {
                let o = self.e(&[GL_CLEAR, GL_AND, GL_COPY, GL_XOR, GL_INVERT, GL_NAND, GL_SET, GL_OR_REVERSE]);
                call!(self, LogicOp(E(o)));
            }
            6 => {
                let f = self.e(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]);
                call!(self, CullFace(E(f)));
            }
            7 => {
                let f = self.e(&[GL_CW, GL_CCW]);
                call!(self, FrontFace(E(f)));
            }
            8 => {
                let (f, m) = (self.e(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]), self.e(&[GL_POINT, GL_LINE, GL_FILL]));
                call!(self, PolygonMode(E(f), E(m)));
            }
            9 => {
                let m = self.e(&[GL_FLAT, GL_SMOOTH]);
                call!(self, ShadeModel(E(m)));
            }
            10 => {
                let t = self.e(&[
                    GL_PERSPECTIVE_CORRECTION_HINT,
                    GL_POINT_SMOOTH_HINT,
                    GL_LINE_SMOOTH_HINT,
                    GL_POLYGON_SMOOTH_HINT,
                    GL_FOG_HINT,
                    GL_GENERATE_MIPMAP_HINT,
                ]);
                let m = self.e(&[GL_FASTEST, GL_NICEST, GL_DONT_CARE]);
                call!(self, Hint(E(t), E(m)));
            }
            11 => {
                let w = self.f();
                call!(self, LineWidth(w));
            }
            12 => {
                let w = self.f();
                call!(self, PointSize(w));
            }
            13 => {
                let (f, p) = (self.i(), self.rng.next_u64() as u16);
                call!(self, LineStipple(f, p));
            }
            14 => {
                let (a, b) = (self.f(), self.f());
                call!(self, PolygonOffset(a, b));
            }
            15 => {
                let (x, y) = if self.rng.pct(30) {
                    (self.rng.range(-300, 400), self.rng.range(-300, 400))
                } else {
                    (self.i() - 8, self.i() - 8)
                };
                let (w, h) = (self.dim(), self.dim());
                call!(self, Scissor(x, y, w, h));
            }
            16 => {
                let (x, y, w, h) = (self.i() - 8, self.i() - 8, self.dim(), self.dim());
                call!(self, Viewport(x, y, w, h));
            }
            17 => {
                let (n, f) = (self.d(), self.d());
                call!(self, DepthRange(n, f));
            }
            18 => {
                let (r, gg, b, a) = (self.f(), self.f(), self.f(), self.f());
                call!(self, ClearColor(r, gg, b, a));
                let (r, gg, b, a) = (self.f(), self.f(), self.f(), self.f());
                call!(self, ClearAccum(r, gg, b, a));
                let d = self.d();
                call!(self, ClearDepth(d));
                let s = self.i();
                call!(self, ClearStencil(s));
            }
            19 => {
                let m: Vec<u8> = (0..4).map(|_| self.rng.below(2) as u8).collect();
                call!(self, ColorMask(m[0], m[1], m[2], m[3]));
                let d = self.rng.below(2) as u8;
                call!(self, DepthMask(d));
                let s = self.rng.next_u64() as u32;
                call!(self, StencilMask(s));
            }
            20 => {
                let b = self.e(&[GL_FRONT, GL_BACK, GL_FRONT_LEFT, GL_BACK_LEFT, GL_NONE, GL_FRONT_AND_BACK, GL_AUX0]);
                if self.rng.pct(50) {
                    call!(self, DrawBuffer(E(b)));
                } else {
                    call!(self, ReadBuffer(E(b)));
                }
            }
            21 => {
                let p =
                    self.e(&[GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX, GL_FOG_COORD_SRC]);
                let v = if p == GL_FOG_MODE {
                    self.e(&[GL_LINEAR, GL_EXP, GL_EXP2]) as f32
                } else if p == GL_FOG_COORD_SRC {
                    self.e(&[GL_FOG_COORD, GL_FRAGMENT_DEPTH]) as f32
                } else {
                    self.f()
                };
                call!(self, Fogf(E(p), v));
            }
            22 => {
                let p = self.e(&[GL_FOG_COLOR, GL_FOG_DENSITY, GL_FOG_END]);
                let n = if p == GL_FOG_COLOR || enum_name(p).is_none() { 4 } else { 1 };
                let b = self.floats(n);
                call!(self, Fogfv(E(p), P::<f32>::of(&b)));
            }
            23 => {
                let light = self.light();
                let p = self.e(LIGHT_PARAMS);
                let b = self.floats(light_param_len(p));
                call!(self, Lightfv(E(light), E(p), P::<f32>::of(&b)));
            }
            24 => {
                let light = self.light();
                let p = self.e(LIGHT_PARAMS);
                let v = self.f();
                call!(self, Lightf(E(light), E(p), v));
            }
            25 => {
                let p = self.e(&[
                    GL_LIGHT_MODEL_AMBIENT,
                    GL_LIGHT_MODEL_LOCAL_VIEWER,
                    GL_LIGHT_MODEL_TWO_SIDE,
                    GL_LIGHT_MODEL_COLOR_CONTROL,
                ]);
                let n = if p == GL_LIGHT_MODEL_AMBIENT || enum_name(p).is_none() { 4 } else { 1 };
                let b = if p == GL_LIGHT_MODEL_COLOR_CONTROL {
                    let v = self.e(&[GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR]) as f32;
                    self.buf_of::<f32>(1, |_| v)
                } else {
                    self.floats(n)
                };
                call!(self, LightModelfv(E(p), P::<f32>::of(&b)));
            }
            26 => {
                let face = self.e(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]);
                let p = self.e(MATERIAL_PARAMS);
                let b = self.floats(material_param_len(p));
                call!(self, Materialfv(E(face), E(p), P::<f32>::of(&b)));
            }
            27 => {
                let face = self.e(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]);
                let m = self.e(&[GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE]);
                call!(self, ColorMaterial(E(face), E(m)));
            }
            28 => {
                let p = self.e(&[
                    GL_TEXTURE_ENV_MODE,
                    GL_TEXTURE_ENV_COLOR,
                    GL_COMBINE_RGB,
                    GL_COMBINE_ALPHA,
                    GL_SOURCE0_RGB,
                    GL_OPERAND1_ALPHA,
                    GL_RGB_SCALE,
                    GL_ALPHA_SCALE,
                ]);
                let target = self.e(&[GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL]);
                let v = self.e(&[
                    GL_MODULATE,
                    GL_DECAL,
                    GL_BLEND,
                    GL_REPLACE,
                    GL_ADD,
                    GL_COMBINE,
                    GL_INTERPOLATE,
                    GL_DOT3_RGB,
                    GL_TEXTURE,
                    GL_PREVIOUS,
                    GL_CONSTANT,
                    GL_SRC_COLOR,
                    GL_ONE_MINUS_SRC_ALPHA,
                    1,
                    2,
                    4,
                ]);
                if self.rng.pct(70) {
                    call!(self, TexEnvi(E(target), E(p), v as i32));
                } else {
                    let n = if p == GL_TEXTURE_ENV_COLOR || enum_name(p).is_none() { 4 } else { 1 };
                    let b = self.floats(n);
                    call!(self, TexEnvfv(E(target), E(p), P::<f32>::of(&b)));
                }
            }
            29 => {
                let coord = self.e(&[GL_S, GL_T, GL_R, GL_Q]);
                let p = self.e(&[GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE]);
                if p == GL_TEXTURE_GEN_MODE && self.rng.pct(70) {
                    let m = self.e(&[GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_NORMAL_MAP, GL_REFLECTION_MAP]);
                    call!(self, TexGeni(E(coord), E(p), m as i32));
                } else {
                    let n = if p == GL_TEXTURE_GEN_MODE { 1 } else { 4 };
                    let b = self.buf_of::<f64>(n, |r| r.range(-3, 3) as f64);
                    call!(self, TexGendv(E(coord), E(p), P::<f64>::of(&b)));
                }
            }
            30 => self.tex_parameter(),
            31 => {
                let plane = GL_CLIP_PLANE0 + self.rng.below(7) as u32;
                let b = self.buf_of::<f64>(4, |r| r.range(-2, 2) as f64);
                call!(self, ClipPlane(E(plane), P::<f64>::of(&b)));
            }
            32 => {
                let p = self.e(&[
                    GL_MAP_COLOR,
                    GL_MAP_STENCIL,
                    GL_INDEX_SHIFT,
                    GL_INDEX_OFFSET,
                    GL_RED_SCALE,
                    GL_GREEN_BIAS,
                    GL_DEPTH_SCALE,
                    GL_DEPTH_BIAS,
                    GL_ALPHA_SCALE,
                ]);
                if self.rng.pct(50) {
                    let v = self.i();
                    call!(self, PixelTransferi(E(p), v));
                } else {
                    let v = self.f();
                    call!(self, PixelTransferf(E(p), v));
                }
            }
            33 => {
                let (x, y) = (self.f(), self.f());
                call!(self, PixelZoom(x, y));
            }
            34 => {
                let map = self.e(PIXEL_MAPS);
                let n = self.rng.pick(&[1, 2, 4, 8, 16, 3, 0, -1, 256]);
                let b = self.floats(n.max(0) as usize);
                call!(self, PixelMapfv(E(map), n, P::<f32>::of(&b)));
            }
            35 => {
                let (x, y, z, w) = (self.coord(), self.coord(), self.coord(), self.f());
                match self.rng.below(4) {
                    0 => call!(self, RasterPos2f(x, y)),
                    1 => call!(self, RasterPos4f(x, y, z, w)),
                    2 if g.glWindowPos2f.is_some() => {
                        let (x, y) = (self.f() * 8.0, self.f() * 8.0);
                        call!(self, WindowPos2f(x, y))
                    }
                    _ => {
                        let b = self.buf_of::<f64>(3, |r| r.range(-64, 64) as f64);
                        call!(self, RasterPos3dv(P::<f64>::of(&b)))
                    }
                }
            }
            36 => {
                let (r, gg, b, a) = (self.f(), self.f(), self.f(), self.f());
                call!(self, BlendColor(r, gg, b, a));
                let m = self.e(&[GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX]);
                call!(self, BlendEquation(E(m)));
            }
            37 => {
                let f: Vec<GLenum> = (0..4).map(|_| self.e(BLEND_FACTORS)).collect();
                call!(self, BlendFuncSeparate(E(f[0]), E(f[1]), E(f[2]), E(f[3])));
            }
            38 => {
                let u = GL_TEXTURE0 + self.rng.below(9) as u32;
                if self.rng.pct(60) {
                    call!(self, ActiveTexture(E(u)));
                } else {
                    call!(self, ClientActiveTexture(E(u)));
                }
            }
            39 => {
                let p = self.e(&[
                    GL_POINT_SIZE_MIN,
                    GL_POINT_SIZE_MAX,
                    GL_POINT_FADE_THRESHOLD_SIZE,
                    GL_POINT_DISTANCE_ATTENUATION,
                ]);
                let n = if p == GL_POINT_DISTANCE_ATTENUATION || enum_name(p).is_none() { 3 } else { 1 };
                let b = self.floats(n);
                call!(self, PointParameterfv(E(p), P::<f32>::of(&b)));
            }
            40 => {
                let (op, v) = (self.e(&[GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD]), self.f());
                call!(self, Accum(E(op), v));
            }
            41 => match self.rng.below(5) {
                0 => call!(self, InitNames()),
                1 => {
                    let n = self.rng.next_u64() as u32;
                    call!(self, PushName(n))
                }
                2 => call!(self, PopName()),
                3 => {
                    let n = self.rng.below(10) as u32;
                    call!(self, LoadName(n))
                }
                _ => {
                    let t = self.f();
                    call!(self, PassThrough(t))
                }
            },
            42 => {
                let (v, inv) = (self.f(), self.rng.below(2) as u8);
                call!(self, SampleCoverage(v, inv));
            }
            43 => self.queries(),
            44 => {
                let m = self.rng.next_u64() as u32;
                call!(self, IndexMask(m));
                let c = self.f();
                call!(self, ClearIndex(c));
            }
            _ => {
                let (i, mode) = (self.rng.below(10) as u32, self.e(&[GL_COMPILE, GL_COMPILE_AND_EXECUTE]));
                // An unbalanced NewList here and there, closed by a later action.
                call!(self, NewList(i, E(mode)));
            }
        }
    }

    fn floats(&mut self, n: usize) -> Buf {
        let v: Vec<f32> = (0..n).map(|_| self.f()).collect();
        let mut it = v.into_iter();
        self.buf_of::<f32>(n, |_| it.next().unwrap())
    }

    fn light(&mut self) -> GLenum {
        if self.rng.pct(90) {
            GL_LIGHT0 + self.rng.below(8) as u32
        } else {
            self.e(&[GL_LIGHT0 + 8, GL_LIGHT0 - 1])
        }
    }

    fn tex_parameter(&mut self) {
        let target = self.e(TEX_TARGETS);
        let p = self.e(&[
            GL_TEXTURE_MIN_FILTER,
            GL_TEXTURE_MAG_FILTER,
            GL_TEXTURE_WRAP_S,
            GL_TEXTURE_WRAP_T,
            GL_TEXTURE_WRAP_R,
            GL_TEXTURE_BORDER_COLOR,
            GL_TEXTURE_PRIORITY,
            GL_TEXTURE_MIN_LOD,
            GL_TEXTURE_MAX_LOD,
            GL_TEXTURE_BASE_LEVEL,
            GL_TEXTURE_MAX_LEVEL,
            GL_TEXTURE_LOD_BIAS,
            GL_DEPTH_TEXTURE_MODE,
            GL_TEXTURE_COMPARE_MODE,
            GL_TEXTURE_COMPARE_FUNC,
            GL_GENERATE_MIPMAP,
        ]);
        if p == GL_TEXTURE_BORDER_COLOR || enum_name(p).is_none() || self.rng.pct(20) {
            let n = if p == GL_TEXTURE_BORDER_COLOR || enum_name(p).is_none() { 4 } else { 1 };
            let b = self.floats(n);
            call!(self, TexParameterfv(E(target), E(p), P::<f32>::of(&b)));
        } else {
            let v = self.e(&[
                GL_NEAREST,
                GL_LINEAR,
                GL_LINEAR_MIPMAP_LINEAR,
                GL_NEAREST_MIPMAP_LINEAR,
                GL_REPEAT,
                GL_CLAMP,
                GL_CLAMP_TO_EDGE,
                GL_CLAMP_TO_BORDER,
                GL_MIRRORED_REPEAT,
                GL_COMPARE_R_TO_TEXTURE,
                GL_LUMINANCE,
                GL_LEQUAL,
                0,
                1,
                3,
                1000,
            ]);
            call!(self, TexParameteri(E(target), E(p), v as i32));
        }
    }

    fn queries(&mut self) {
        let g = &self.lib.gl;
        if g.glBeginQuery.is_none() {
            return;
        }
        match self.rng.below(5) {
            0 => {
                let id = self.rng.below(4) as u32;
                let t = self.e(&[GL_SAMPLES_PASSED]);
                call!(self, BeginQuery(E(t), id));
            }
            1 => {
                let t = self.e(&[GL_SAMPLES_PASSED]);
                call!(self, EndQuery(E(t)));
            }
            2 => {
                let id = self.rng.below(4) as u32;
                let p = self.e(&[GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE]);
                let out = self.out_buf(4);
                call!(self, GetQueryObjectuiv(id, E(p), P::<u32>::of(&out)));
            }
            3 => {
                let t = self.e(&[GL_SAMPLES_PASSED]);
                let p = self.e(&[GL_CURRENT_QUERY, GL_QUERY_COUNTER_BITS]);
                let out = self.out_buf(4);
                call!(self, GetQueryiv(E(t), E(p), P::<i32>::of(&out)));
            }
            _ => {
                let n = self.rng.range(-1, 4);
                let b = self.buf_of::<u32>(n.max(0) as usize, |r| r.below(6) as u32);
                if self.rng.pct(50) {
                    call!(self, GenQueries(n, P::<u32>::of(&b)));
                } else {
                    call!(self, DeleteQueries(n, P::<u32>::of(&b)));
                }
            }
        }
    }

    // ------------------------------------------------------------ Begin / End

    /// Before an offset is passed as a pointer: a glBegin the stream left open makes the
    /// glBindBuffer that gives the offset its meaning GL_INVALID_OPERATION, and the offset
    /// would then be a client address, which no legal program passes. glEnd closes any open
    /// glBegin: an executed glBegin can only be open outside a GL_COMPILE list (glNewList is
    /// an error between glBegin and glEnd), and there glEnd is executed too. When nothing is
    /// open it is GL_INVALID_OPERATION and nothing else.
    fn close_begin(&mut self) {
        call!(self, End());
    }

    fn act_begin_end(&mut self) {
        let mode = self.e(&[
            GL_POINTS,
            GL_LINES,
            GL_LINE_LOOP,
            GL_LINE_STRIP,
            GL_TRIANGLES,
            GL_TRIANGLE_STRIP,
            GL_TRIANGLE_FAN,
            GL_QUADS,
            GL_QUAD_STRIP,
            GL_POLYGON,
        ]);
        call!(self, Begin(E(mode)));
        let n = if self.rng.pct(5) { self.rng.below(200) } else { self.rng.below(13) };
        for _ in 0..n {
            self.attribute();
            self.vertex();
        }
        if self.rng.pct(4) {
            // Not allowed between Begin and End: GL_INVALID_OPERATION, nothing else.
            let cap = self.e(CAPS);
            call!(self, Enable(E(cap)));
            let out = self.out_buf(16 * 4);
            call!(self, GetFloatv(E(GL_CURRENT_COLOR), P::<f32>::of(&out)));
        }
        if self.rng.pct(93) {
            call!(self, End());
        }
    }

    fn attribute(&mut self) {
        let g = &self.lib.gl;
        match self.rng.below(16) {
            0 => {
                let (r, gg, b) = (self.f(), self.f(), self.f());
                call!(self, Color3f(r, gg, b));
            }
            1 => {
                let b = self.buf_of::<u8>(4, |r| r.next_u64() as u8);
                call!(self, Color4ubv(P::<u8>::of(&b)));
            }
            2 => {
                let (x, y, z) = (self.f(), self.f(), self.f());
                call!(self, Normal3f(x, y, z));
            }
            3 => {
                let b = self.buf_of::<i8>(3, |r| r.next_u64() as i8);
                call!(self, Normal3bv(P::<i8>::of(&b)));
            }
            4 => {
                let (s, t) = (self.coord(), self.coord());
                call!(self, TexCoord2f(s, t));
            }
            5 => {
                let b = self.floats(4);
                call!(self, TexCoord4fv(P::<f32>::of(&b)));
            }
            6 => {
                let u = GL_TEXTURE0 + self.rng.below(9) as u32;
                let (s, t, r) = (self.coord(), self.coord(), self.coord());
                call!(self, MultiTexCoord3f(E(u), s, t, r));
            }
            7 => {
                let f = self.rng.below(2) as u8;
                call!(self, EdgeFlag(f));
            }
            8 if g.glFogCoordf.is_some() => {
                let f = self.f();
                call!(self, FogCoordf(f));
            }
            9 if g.glSecondaryColor3f.is_some() => {
                let (r, gg, b) = (self.f(), self.f(), self.f());
                call!(self, SecondaryColor3f(r, gg, b));
            }
            10 => {
                let face = self.e(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]);
                let p = self.e(MATERIAL_PARAMS);
                let b = self.floats(material_param_len(p));
                call!(self, Materialfv(E(face), E(p), P::<f32>::of(&b)));
            }
            11 => {
                let i = self.rng.below(MAXV) as i32;
                call!(self, ArrayElement(i));
            }
            12 => {
                let (u, v) = (self.coord(), self.coord());
                if self.rng.pct(50) {
                    call!(self, EvalCoord1f(u));
                } else {
                    call!(self, EvalCoord2f(u, v));
                }
            }
            13 => {
                let (i, j) = (self.rng.range(-2, 20), self.rng.range(-2, 20));
                call!(self, EvalPoint2(i, j));
            }
            14 if self.rng.pct(20) => {
                let l = self.rng.range(0, 12) as u32;
                call!(self, CallList(l));
            }
            _ => {
                let c = self.f();
                call!(self, Indexf(c));
            }
        }
    }

    fn vertex(&mut self) {
        match self.rng.below(8) {
            0 => {
                let (x, y) = (self.coord(), self.coord());
                call!(self, Vertex2f(x, y));
            }
            1 => {
                let (x, y, z, w) = (self.coord(), self.coord(), self.coord(), self.f());
                call!(self, Vertex4f(x, y, z, w));
            }
            2 => {
                let (x, y, z) = (self.d() as f32 as f64, self.d(), self.d());
                call!(self, Vertex3d(x, y, z));
            }
            3 => {
                let (x, y) = (self.i(), self.i());
                call!(self, Vertex2i(x, y));
            }
            4 => {
                let b = self.buf_of::<i16>(3, |r| r.next_u64() as i16);
                call!(self, Vertex3sv(P::<i16>::of(&b)));
            }
            5 => {
                let v: Vec<f64> = (0..4).map(|_| self.d()).collect();
                let mut it = v.into_iter();
                let b = self.buf_of::<f64>(4, |_| it.next().unwrap());
                call!(self, Vertex4dv(P::<f64>::of(&b)));
            }
            _ => {
                let (x, y, z) = (self.coord(), self.coord(), self.coord());
                call!(self, Vertex3f(x, y, z));
            }
        }
    }

    fn act_matrix(&mut self) {
        let g = &self.lib.gl;
        match self.rng.below(14) {
            0 => {
                let m = self.e(&[GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR]);
                call!(self, MatrixMode(E(m)));
            }
            1 => call!(self, LoadIdentity()),
            2 => call!(self, PushMatrix()),
            3 => call!(self, PopMatrix()),
            4 => {
                let b = self.floats(16);
                call!(self, LoadMatrixf(P::<f32>::of(&b)));
            }
            5 => {
                let v: Vec<f64> = (0..16).map(|_| self.coord() as f64).collect();
                let mut it = v.into_iter();
                let b = self.buf_of::<f64>(16, |_| it.next().unwrap());
                if g.glMultTransposeMatrixd.is_some() && self.rng.pct(50) {
                    call!(self, MultTransposeMatrixd(P::<f64>::of(&b)));
                } else {
                    call!(self, MultMatrixd(P::<f64>::of(&b)));
                }
            }
            6 => {
                let (a, x, y, z) = (self.f() * 90.0, self.coord(), self.coord(), self.coord());
                call!(self, Rotatef(a, x, y, z));
            }
            7 => {
                let (x, y, z) = (self.coord(), self.coord(), self.coord());
                call!(self, Translatef(x, y, z));
            }
            8 => {
                let (x, y, z) = (self.coord(), self.coord(), self.f());
                call!(self, Scalef(x, y, z));
            }
            9 => {
                let v: Vec<f64> = (0..6).map(|_| self.d()).collect();
                call!(self, Frustum(v[0], v[1], v[2], v[3], v[4], v[5]));
            }
            _ => {
                // A usable projection most of the time, so that things get drawn.
                call!(self, MatrixMode(E(GL_PROJECTION)));
                call!(self, LoadIdentity());
                let (l, r) = if self.rng.pct(80) { (-2.0, 2.0) } else { (self.d(), self.d()) };
                call!(self, Ortho(l, r, -2.0f64, 2.0f64, -2.0f64, 2.0f64));
                call!(self, MatrixMode(E(GL_MODELVIEW)));
            }
        }
    }

    // ------------------------------------------------------------------ pixels

    /// The pixel-store state GL holds now, asked from GL (the generator does not mirror it:
    /// Push/PopClientAttrib and calls inside Begin/End would make a mirror guess), joined
    /// with what the generator last set, so a buffer sized for it fits either.
    fn store(&mut self, pack: bool) -> Store {
        let names = if pack {
            [
                GL_PACK_ROW_LENGTH,
                GL_PACK_SKIP_ROWS,
                GL_PACK_SKIP_PIXELS,
                GL_PACK_ALIGNMENT,
                GL_PACK_IMAGE_HEIGHT,
                GL_PACK_SKIP_IMAGES,
            ]
        } else {
            [
                GL_UNPACK_ROW_LENGTH,
                GL_UNPACK_SKIP_ROWS,
                GL_UNPACK_SKIP_PIXELS,
                GL_UNPACK_ALIGNMENT,
                GL_UNPACK_IMAGE_HEIGHT,
                GL_UNPACK_SKIP_IMAGES,
            ]
        };
        let out = self.buf(4 * 6);
        let mut v = [0i32; 6];
        for (k, &n) in names.iter().enumerate() {
            // -1: never a valid answer, so "unchanged" shows an error (inside Begin/End).
            // SAFETY: 4 bytes at offset 4k of a 24-byte buffer.
            let p = unsafe { (out.g.ptr as *mut i32).add(k) };
            // SAFETY: as above.
            unsafe { p.write(-1) };
            let pp = P::<i32> { ptr: p, id: out.id };
            call!(self, GetIntegerv(E(n), pp));
            // SAFETY: as above.
            v[k] = unsafe { p.read() };
        }
        let q = Store {
            row_length: v[0],
            skip_rows: v[1],
            skip_pixels: v[2],
            alignment: v[3],
            image_height: v[4],
            skip_images: v[5],
        };
        // If a query failed, assume the largest values the generator ever sets (a row
        // length of 0 means the width, which may be larger: `span` takes both).
        if v.iter().any(|&x| x < 0) {
            return Store {
                row_length: 310,
                skip_rows: 9,
                skip_pixels: 9,
                alignment: 8,
                image_height: 310,
                skip_images: 3,
            }
            .max(q);
        }
        q
    }

    /// The footprint under `s`, and under `s` with the row length the width instead when
    /// `s` is the fallback of a failed query (either may be what GL holds).
    fn span(s: &Store, l: pixel::Layout, w: i32, h: i32, d: i32, three_d: bool) -> usize {
        let a = pixel::footprint(s, l, w, h, d, three_d).0;
        if s.row_length == 310 {
            let mut t = *s;
            t.row_length = 0;
            let mut b = pixel::footprint(&t, l, w, h, d, three_d).0;
            t.image_height = 0;
            b = b.max(pixel::footprint(&t, l, w, h, d, three_d).0);
            return a.max(b);
        }
        a
    }

    fn act_pixel_store(&mut self) {
        let pack = self.rng.pct(50);
        let base = if pack { GL_PACK_SWAP_BYTES } else { GL_UNPACK_SWAP_BYTES };
        // SWAP_BYTES, LSB_FIRST, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, ALIGNMENT are
        // consecutive from base; IMAGE_HEIGHT and SKIP_IMAGES (1.2) elsewhere.
        let k = self.rng.below(8);
        let pname = match k {
            0..=5 => base + k as u32,
            6 => {
                if pack {
                    GL_PACK_IMAGE_HEIGHT
                } else {
                    GL_UNPACK_IMAGE_HEIGHT
                }
            }
            _ => {
                if pack {
                    GL_PACK_SKIP_IMAGES
                } else {
                    GL_UNPACK_SKIP_IMAGES
                }
            }
        };
        let pname = if self.rng.pct(5) { self.rng.pick(ALL_ENUMS) } else { pname };
        let v = match k {
            0 | 1 => self.rng.range(0, 1),
            2 | 6 => self.rng.pick(&[0, 0, 1, 3, 7, 17, 64, 300, -2]),
            5 => self.rng.pick(&[1, 2, 4, 8, 4, 3, 0]),
            _ => self.rng.pick(&[0, 0, 1, 2, 3, 9, -1]),
        };
        if self.rng.pct(20) {
            call!(self, PixelStoref(E(pname), v as f32));
        } else {
            call!(self, PixelStorei(E(pname), v));
        }
    }

    /// A format/type pair: usually valid, sometimes not.
    fn format_type(&mut self, depth_stencil: bool) -> (GLenum, GLenum) {
        let mut formats = vec![
            GL_RGBA,
            GL_RGB,
            GL_BGRA,
            GL_BGR,
            GL_LUMINANCE,
            GL_LUMINANCE_ALPHA,
            GL_ALPHA,
            GL_RED,
            GL_GREEN,
            GL_BLUE,
        ];
        if depth_stencil {
            formats.extend([GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT]);
        }
        let format = self.e(&formats);
        let ty = if self.rng.pct(60) {
            self.e(&[GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT])
        } else {
            self.e(&[
                GL_BITMAP,
                GL_UNSIGNED_BYTE_3_3_2,
                GL_UNSIGNED_BYTE_2_3_3_REV,
                GL_UNSIGNED_SHORT_5_6_5,
                GL_UNSIGNED_SHORT_5_6_5_REV,
                GL_UNSIGNED_SHORT_4_4_4_4,
                GL_UNSIGNED_SHORT_4_4_4_4_REV,
                GL_UNSIGNED_SHORT_5_5_5_1,
                GL_UNSIGNED_SHORT_1_5_5_5_REV,
                GL_UNSIGNED_INT_8_8_8_8,
                GL_UNSIGNED_INT_8_8_8_8_REV,
                GL_UNSIGNED_INT_10_10_10_2,
                GL_UNSIGNED_INT_2_10_10_10_REV,
            ])
        };
        (format, ty)
    }

    /// Client image to unpack; None when it would not fit even the zero region.
    fn unpack_image(&mut self, format: GLenum, ty: GLenum, w: i32, h: i32, d: i32, three_d: bool) -> Option<Src> {
        let s = self.store(false);
        let l = pixel::layout(format, ty);
        let n = Self::span(&s, l, w, h, d, three_d);
        if n > sys::HUGE {
            return None;
        }
        let n = n.next_multiple_of(l.elem.max(1));
        self.note(format_args!("unpack {w}x{h}x{d} under {s:?}: {n} bytes"));
        if n > 64 << 20 {
            self.note(format_args!("huge_zeros: {n} readable zero bytes"));
            return Some(Src::Huge(sys::huge(n)));
        }
        Some(Src::B(if l.elem == 4 && ty == GL_FLOAT {
            self.buf_of::<f32>(n / 4, |r| if r.pct(3) { f32::NAN } else { (r.next_u64() % 1000) as f32 / 500.0 - 0.5 })
        } else {
            self.buf(n)
        }))
    }

    /// An unpack dimension, now and then one too large to allocate.
    fn udim(&mut self) -> i32 {
        if self.rng.pct(2) {
            self.rng.pick(&[i32::MAX, 65536, 1 << 20, 46341, 16385])
        } else {
            self.dim()
        }
    }

    fn act_pixel_rect(&mut self) {
        match self.rng.below(9) {
            0 | 1 => {
                let (format, ty) = self.format_type(true);
                let (w, h) = (self.udim(), self.dim());
                let Some(b) = self.unpack_image(format, ty, w, h, 1, false) else { return };
                call!(self, DrawPixels(w, h, E(format), E(ty), b.p::<c_void>()));
            }
            2..=4 => {
                let (format, ty) = self.format_type(true);
                let (x, y, w, h) = (self.rng.range(-20, 100), self.rng.range(-20, 100), self.dim(), self.dim());
                let s = self.store(true);
                let l = pixel::layout(format, ty);
                let n = Self::span(&s, l, w, h, 1, false);
                let b = self.out_buf(n.next_multiple_of(l.elem.max(1)));
                call!(self, ReadPixels(x, y, w, h, E(format), E(ty), P::<c_void>::of(&b)));
                let allowed = pixel::write_ranges(&s, l, w, h, 1, false);
                if s.row_length != 310 {
                    self.check_writes("glReadPixels", &b, &allowed);
                }
            }
            5 => {
                let (x, y, w, h) = (self.rng.range(-20, 100), self.rng.range(-20, 100), self.dim(), self.dim());
                let t = self.e(&[GL_COLOR, GL_DEPTH, GL_STENCIL]);
                call!(self, CopyPixels(x, y, w, h, E(t)));
            }
            6 => {
                let (w, h) = (self.udim(), self.dim());
                let Some(b) = self.unpack_image(GL_COLOR_INDEX, GL_BITMAP, w, h, 1, false) else { return };
                let (xo, yo, xm, ym) = (self.f(), self.f(), self.coord() * 4.0, self.coord() * 4.0);
                call!(self, Bitmap(w, h, xo, yo, xm, ym, b.p::<u8>()));
            }
            7 => {
                let Some(b) = self.unpack_image(GL_COLOR_INDEX, GL_BITMAP, 32, 32, 1, false) else { return };
                call!(self, PolygonStipple(b.p::<u8>()));
            }
            _ => {
                let s = self.store(true);
                let l = pixel::layout(GL_COLOR_INDEX, GL_BITMAP);
                let n = Self::span(&s, l, 32, 32, 1, false);
                let b = self.out_buf(n);
                call!(self, GetPolygonStipple(P::<u8>::of(&b)));
                let allowed = pixel::write_ranges(&s, l, 32, 32, 1, false);
                if s.row_length != 310 {
                    self.check_writes("glGetPolygonStipple", &b, &allowed);
                }
            }
        }
    }

    // ---------------------------------------------------------------- textures

    fn act_texture(&mut self) {
        let g = &self.lib.gl;
        match self.rng.below(14) {
            0 | 1 => {
                let target = self.e(&[GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP]);
                let name = self.rng.below(8) as u32;
                call!(self, BindTexture(E(target), name));
            }
            2..=4 => {
                let target = self.e(&[
                    GL_TEXTURE_2D,
                    GL_PROXY_TEXTURE_2D,
                    GL_TEXTURE_CUBE_MAP_POSITIVE_X,
                    GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
                    GL_TEXTURE_1D,
                ]);
                let level = self.level();
                let internal = self.e(INTERNAL_FORMATS) as i32;
                let border = match self.rng.below(40) {
                    0 => i32::MAX,
                    1 => -1,
                    2 => 2,
                    3..=6 => 1,
                    _ => 0,
                };
                let (w, h) = (self.tex_dim(border.clamp(0, 1)), self.tex_dim(border.clamp(0, 1)));
                let (w, h) = if self.rng.pct(3) { (self.udim(), self.udim()) } else { (w, h) };
                let (format, ty) = self.format_type(true);
                let b = if self.rng.pct(10) { None } else { self.unpack_image(format, ty, w, h, 1, false) };
                let p = b.as_ref().map_or(P::<c_void>::null(), |b| b.p());
                call!(self, TexImage2D(E(target), level, internal, w, h, border, E(format), E(ty), p));
            }
            5 => {
                let target = self.e(&[GL_TEXTURE_1D, GL_PROXY_TEXTURE_1D]);
                let (level, internal, border) =
                    (self.level(), self.e(INTERNAL_FORMATS) as i32, self.rng.below(2) as i32);
                let w = self.tex_dim(border);
                let (format, ty) = self.format_type(true);
                let b = self.unpack_image(format, ty, w, 1, 1, false);
                let p = b.as_ref().map_or(P::<c_void>::null(), |b| b.p());
                call!(self, TexImage1D(E(target), level, internal, w, border, E(format), E(ty), p));
            }
            6 if g.glTexImage3D.is_some() => {
                let target = self.e(&[GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D]);
                let (level, internal) = (self.level(), self.e(INTERNAL_FORMATS) as i32);
                let (w, h, d) = (self.rng.range(0, 17), self.rng.range(0, 9), self.rng.range(-1, 9));
                let (format, ty) = self.format_type(false);
                let b = self.unpack_image(format, ty, w, h, d, true);
                let p = b.as_ref().map_or(P::<c_void>::null(), |b| b.p());
                call!(self, TexImage3D(E(target), level, internal, w, h, d, 0, E(format), E(ty), p));
            }
            7 | 8 => {
                let target = self.e(&[GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP_POSITIVE_Y]);
                let level = self.level();
                let (x, y) = (self.offset(), self.offset());
                let (w, h) = if self.rng.pct(50) { (self.udim(), self.dim()) } else { (self.dim(), self.udim()) };
                let (format, ty) = self.format_type(true);
                let Some(b) = self.unpack_image(format, ty, w, h, 1, false) else { return };
                call!(self, TexSubImage2D(E(target), level, x, y, w, h, E(format), E(ty), b.p::<c_void>()));
            }
            9 => {
                let target = self.e(&[GL_TEXTURE_2D, GL_TEXTURE_1D]);
                let (level, internal) = (self.level(), self.e(INTERNAL_FORMATS));
                let (x, y, w, h) = (self.rng.range(-10, 50), self.rng.range(-10, 50), self.tex_dim(0), self.tex_dim(0));
                if target == GL_TEXTURE_1D {
                    call!(self, CopyTexImage1D(E(target), level, E(internal), x, y, w, 0));
                } else if self.rng.pct(50) {
                    call!(self, CopyTexImage2D(E(target), level, E(internal), x, y, w, h, 0));
                } else {
                    let (xo, yo) = (self.offset(), self.offset());
                    call!(self, CopyTexSubImage2D(E(target), level, xo, yo, x, y, w, h));
                }
            }
            10 => self.get_tex_image(),
            11 => {
                let target = self.e(TEX_TARGETS);
                let level = self.level();
                let p = self.e(&[
                    GL_TEXTURE_WIDTH,
                    GL_TEXTURE_HEIGHT,
                    GL_TEXTURE_DEPTH,
                    GL_TEXTURE_INTERNAL_FORMAT,
                    GL_TEXTURE_BORDER,
                    GL_TEXTURE_RED_SIZE,
                    GL_TEXTURE_COMPRESSED,
                    GL_TEXTURE_DEPTH_SIZE,
                ]);
                let out = self.out_buf(4);
                call!(self, GetTexLevelParameteriv(E(target), level, E(p), P::<i32>::of(&out)));
            }
            12 => {
                let n = self.rng.range(-1, 5);
                let names = self.buf_of::<u32>(n.max(0) as usize, |r| r.below(10) as u32);
                match self.rng.below(4) {
                    0 => call!(self, DeleteTextures(n, P::<u32>::of(&names))),
                    1 => {
                        let out = self.out_buf(n.max(0) as usize * 4);
                        call!(self, GenTextures(n, P::<u32>::of(&out)))
                    }
                    2 => {
                        let pr = self.floats(n.max(0) as usize);
                        call!(self, PrioritizeTextures(n, P::<u32>::of(&names), P::<f32>::of(&pr)))
                    }
                    _ => {
                        let out = self.out_buf(n.max(0) as usize);
                        call!(self, AreTexturesResident(n, P::<u32>::of(&names), P::<u8>::of(&out)));
                    }
                }
            }
            _ => self.tex_parameter(),
        }
    }

    fn level(&mut self) -> i32 {
        match self.rng.below(20) {
            0 => -1,
            1 => 40,
            2..=11 => 0,
            _ => self.rng.range(1, 6),
        }
    }

    fn offset(&mut self) -> i32 {
        match self.rng.below(20) {
            0 => i32::MAX,
            1 => i32::MIN,
            2 => -1,
            _ => self.rng.range(0, 40),
        }
    }

    /// A texture dimension: a power of two plus the border, sometimes not.
    fn tex_dim(&mut self, border: i32) -> i32 {
        if self.rng.pct(15) {
            return self.dim();
        }
        (1 << self.rng.below(7)) + 2 * border
    }

    fn get_tex_image(&mut self) {
        let target = self.e(&[GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP_POSITIVE_X]);
        let level = self.level();
        let mut dims = [0i32; 3];
        for (k, p) in [GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH].into_iter().enumerate() {
            let out = self.out_buf(4);
            // SAFETY: 4 bytes.
            unsafe { (out.g.ptr as *mut i32).write(0) };
            call!(self, GetTexLevelParameteriv(E(target), level, E(p), P::<i32>::of(&out)));
            // SAFETY: as above.
            dims[k] = unsafe { (out.g.ptr as *const i32).read() };
        }
        let [w, h, d] = dims;
        if !(0..=4096).contains(&w) || !(0..=4096).contains(&h) || !(0..=4096).contains(&d) {
            self.note(format_args!("implausible level size {w}x{h}x{d}: not read"));
            return;
        }
        let (format, ty) = self.format_type(true);
        let three_d = target == GL_TEXTURE_3D;
        let s = self.store(true);
        let l = pixel::layout(format, ty);
        let n = Self::span(&s, l, w, h, d, three_d);
        let b = self.out_buf(n.next_multiple_of(l.elem.max(1)));
        call!(self, GetTexImage(E(target), level, E(format), E(ty), P::<c_void>::of(&b)));
        let allowed = pixel::write_ranges(&s, l, w, h, d, three_d);
        if s.row_length != 310 {
            self.check_writes("glGetTexImage", &b, &allowed);
        }
    }

    // ------------------------------------------------------------------- lists

    fn act_lists(&mut self) {
        match self.rng.below(10) {
            0 | 1 => {
                let (i, mode) = (self.rng.below(12) as u32, self.e(&[GL_COMPILE, GL_COMPILE_AND_EXECUTE]));
                call!(self, NewList(i, E(mode)));
                // A few commands, maybe calling other lists (nesting, recursion).
                for _ in 0..self.rng.below(6) {
                    let f = self.rng.pick(&[
                        (|f: &mut Fz| f.act_enable()) as fn(&mut Fz),
                        |f: &mut Fz| f.act_begin_end(),
                        |f: &mut Fz| f.act_matrix(),
                        |f: &mut Fz| f.act_state(),
                        |f: &mut Fz| f.act_pixel_rect(),
                        |f: &mut Fz| f.act_texture(),
                        |f: &mut Fz| f.act_call_list(),
                    ]);
                    f(self);
                }
                if self.rng.pct(90) {
                    call!(self, EndList());
                }
            }
            2..=4 => self.act_call_list(),
            5 => call!(self, EndList()),
            6 => {
                let (i, n) = (self.rng.range(0, 12) as u32, self.rng.range(-1, 6));
                call!(self, DeleteLists(i, n));
            }
            7 => {
                let n = self.rng.range(-1, 4);
                call!(self, GenLists(n));
            }
            8 => {
                let b = self.rng.range(-2, 8) as u32;
                call!(self, ListBase(b));
            }
            _ => {
                let i = self.rng.below(12) as u32;
                call!(self, IsList(i));
            }
        }
    }

    fn act_call_list(&mut self) {
        if self.rng.pct(50) {
            let i = self.rng.below(12) as u32;
            call!(self, CallList(i));
            return;
        }
        let ty = self.e(&[
            GL_BYTE,
            GL_UNSIGNED_BYTE,
            GL_SHORT,
            GL_UNSIGNED_SHORT,
            GL_INT,
            GL_UNSIGNED_INT,
            GL_FLOAT,
            GL_2_BYTES,
            GL_3_BYTES,
            GL_4_BYTES,
        ]);
        let n = self.rng.range(-1, 6);
        let size = match ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
            GL_3_BYTES => 3,
            GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
            _ => 0,
        };
        let b = if ty == GL_FLOAT {
            self.buf_of::<f32>(n.max(0) as usize, |r| r.below(12) as f32)
        } else if size == 0 {
            self.buf(0)
        } else {
            // Small list numbers in every byte order: each byte below 12.
            self.buf_of::<u8>(n.max(0) as usize * size, |r| if r.pct(70) { r.below(12) as u8 } else { 0 })
        };
        call!(self, CallLists(n, E(ty), P::<c_void>::of(&b)));
    }

    // ---------------------------------------------------------- vertex arrays

    /// kind: 0 vertex, 1 normal, 2 color, 3 index, 4 texcoord (client active unit),
    /// 5 edge flag, 6 fog coord, 7 secondary color. The buffer always holds MAXV elements
    /// at the call's stride, valid or not, so a GL that accepts a bad call stays inside it.
    fn set_pointer(&mut self, kind: usize, plain: bool) {
        let g = &self.lib.gl;
        let (sizes, types): (&[i32], &[GLenum]) = match kind {
            0 => (&[2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            1 => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            7 => (
                &[3],
                &[GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE],
            ),
            2 => (
                &[3, 4],
                &[GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE],
            ),
            3 => (&[1], &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            4 => (&[1, 2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            5 => (&[1], &[GL_UNSIGNED_BYTE]),
            _ => (&[1], &[GL_FLOAT, GL_DOUBLE]),
        };
        if (kind == 6 && g.glFogCoordPointer.is_none()) || (kind == 7 && g.glSecondaryColorPointer.is_none()) {
            return;
        }
        let (size, ty) = if plain {
            (sizes[sizes.len() - 1], GL_FLOAT)
        } else {
            let s = if self.rng.pct(5) { self.rng.pick(&[0, 1, 5, -1]) } else { self.rng.pick(sizes) };
            (s, self.e(types))
        };
        let ty = if kind == 5 { GL_UNSIGNED_BYTE } else { ty };
        // Normals, indices, edge flags and fog coordinates have a fixed size (the call takes
        // none): the buffer holds that many components whatever `size` was drawn.
        let size = match kind {
            1 => 3,
            3 | 5 | 6 => 1,
            _ => size,
        };
        let tsize = match ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT => 2,
            GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
            _ => 8,
        };
        let elem = size.clamp(1, 5) as usize * tsize;
        let stride = if plain {
            0
        } else {
            match self.rng.below(10) {
                0 => -4,
                1 => self.rng.range(1, 64),
                2 | 3 => (elem + 4 * self.rng.below(4)) as i32,
                _ => 0,
            }
        };
        let eff = if stride > 0 { stride as usize } else { elem };
        let vbo = !plain && self.rng.pct(25);
        let p = if vbo {
            let name = self.rng.range(1, 2) as u32;
            self.close_begin();
            call!(self, BindBuffer(E(GL_ARRAY_BUFFER), name));
            P::<c_void>::offset(if self.rng.pct(80) { 4 * self.rng.below(16) } else { self.rng.below(64) })
        } else {
            call!(self, BindBuffer(E(GL_ARRAY_BUFFER), 0u32));
            let b = if tsize == 8 {
                let mut v = Vec::new();
                for _ in 0..((MAXV - 1) * eff + elem).div_ceil(8) {
                    v.push(self.d());
                }
                let mut it = v.into_iter();
                self.buf_of::<f64>(((MAXV - 1) * eff + elem).div_ceil(8), |_| it.next().unwrap())
            } else if ty == GL_FLOAT && eff % 4 == 0 {
                let n = ((MAXV - 1) * eff + elem) / 4;
                let v: Vec<f32> = (0..n).map(|_| self.coord()).collect();
                let mut it = v.into_iter();
                self.buf_of::<f32>(n, |_| it.next().unwrap())
            } else {
                self.buf((MAXV - 1) * eff + elem)
            };
            let p = P::of(&b);
            self.arena.push(b);
            p
        };
        let (size, stride) = (size, stride);
        match kind {
            0 => call!(self, VertexPointer(size, E(ty), stride, p)),
            1 => call!(self, NormalPointer(E(ty), stride, p)),
            2 => call!(self, ColorPointer(size, E(ty), stride, p)),
            3 => call!(self, IndexPointer(E(ty), stride, p)),
            4 => call!(self, TexCoordPointer(size, E(ty), stride, p)),
            5 => call!(self, EdgeFlagPointer(stride, p)),
            6 => call!(self, FogCoordPointer(E(ty), stride, p)),
            _ => call!(self, SecondaryColorPointer(size, E(ty), stride, p)),
        }
        if vbo {
            call!(self, BindBuffer(E(GL_ARRAY_BUFFER), 0u32));
        }
    }

    fn act_arrays(&mut self) {
        let g = &self.lib.gl;
        match self.rng.below(12) {
            0 | 1 => {
                let kind = self.rng.below(8);
                self.set_pointer(kind, false);
            }
            2 | 3 => {
                let a = self.e(&[
                    GL_VERTEX_ARRAY,
                    GL_NORMAL_ARRAY,
                    GL_COLOR_ARRAY,
                    GL_INDEX_ARRAY,
                    GL_TEXTURE_COORD_ARRAY,
                    GL_EDGE_FLAG_ARRAY,
                    GL_FOG_COORD_ARRAY,
                    GL_SECONDARY_COLOR_ARRAY,
                ]);
                if self.rng.pct(70) {
                    call!(self, EnableClientState(E(a)));
                } else {
                    call!(self, DisableClientState(E(a)));
                }
            }
            4 => {
                let format = self.e(&[
                    GL_V2F,
                    GL_V3F,
                    GL_C4UB_V2F,
                    GL_C4UB_V3F,
                    GL_C3F_V3F,
                    GL_N3F_V3F,
                    GL_C4F_N3F_V3F,
                    GL_T2F_V3F,
                    GL_T4F_V4F,
                    GL_T2F_C4UB_V3F,
                    GL_T2F_C3F_V3F,
                    GL_T2F_N3F_V3F,
                    GL_T2F_C4F_N3F_V3F,
                    GL_T4F_C4F_N3F_V4F,
                ]);
                let stride = self.rng.pick(&[0, 0, 64, 60, -4]);
                // The largest format is 15 floats (60 bytes).
                let eff = if stride > 0 { stride as usize } else { 60 };
                let n = ((MAXV - 1) * eff + 60) / 4;
                let v: Vec<f32> = (0..n).map(|_| self.coord()).collect();
                let mut it = v.into_iter();
                let b = self.buf_of::<f32>(n, |_| it.next().unwrap());
                call!(self, BindBuffer(E(GL_ARRAY_BUFFER), 0u32));
                call!(self, InterleavedArrays(E(format), stride, P::<c_void>::of(&b)));
                self.arena.push(b);
            }
            5 | 6 => {
                let mode = self.prim_mode();
                let first = self.rng.below(MAXV) as i32;
                let count = if self.rng.pct(5) { -1 } else { self.rng.below(MAXV - first as usize + 1) as i32 };
                call!(self, DrawArrays(E(mode), first, count));
            }
            7..=9 => {
                let mode = self.prim_mode();
                let ty = self.e(&[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT]);
                let count = if self.rng.pct(5) { -1 } else { self.rng.range(0, 2 * MAXV as i32) };
                let n = count.max(0) as usize;
                let tsize = match ty {
                    GL_UNSIGNED_BYTE => 1,
                    GL_UNSIGNED_SHORT => 2,
                    _ => 4,
                };
                let vbo = self.rng.pct(20);
                let (p, _keep) = if vbo {
                    let name = self.rng.range(1, 2) as u32;
                    self.close_begin();
                    call!(self, BindBuffer(E(GL_ELEMENT_ARRAY_BUFFER), name));
                    // Offsets keep whole indices of any type (the data are u32 below MAXV).
                    (P::<c_void>::offset(4 * self.rng.below(8)), None)
                } else {
                    call!(self, BindBuffer(E(GL_ELEMENT_ARRAY_BUFFER), 0u32));
                    let b = match tsize {
                        1 => self.buf_of::<u8>(n, |r| r.below(MAXV) as u8),
                        2 => self.buf_of::<u16>(n, |r| r.below(MAXV) as u16),
                        _ => self.buf_of::<u32>(n, |r| r.below(MAXV) as u32),
                    };
                    (P::of(&b), Some(b))
                };
                if g.glDrawRangeElements.is_some() && self.rng.pct(30) {
                    // Indices lie in [0, MAXV); the declared range says so.
                    call!(self, DrawRangeElements(E(mode), 0u32, (MAXV - 1) as u32, count, E(ty), p));
                } else {
                    call!(self, DrawElements(E(mode), count, E(ty), p));
                }
                if vbo {
                    call!(self, BindBuffer(E(GL_ELEMENT_ARRAY_BUFFER), 0u32));
                }
            }
            10 if g.glMultiDrawArrays.is_some() => {
                let mode = self.prim_mode();
                let pc = self.rng.range(-1, 4);
                let n = pc.max(0) as usize;
                let firsts: Vec<i32> = (0..n).map(|_| self.rng.below(MAXV) as i32).collect();
                let counts: Vec<i32> = firsts.iter().map(|&f| self.rng.below(MAXV - f as usize + 1) as i32).collect();
                let mut fi = firsts.into_iter();
                let fb = self.buf_of::<i32>(n, |_| fi.next().unwrap());
                let mut ci = counts.into_iter();
                let cb = self.buf_of::<i32>(n, |_| ci.next().unwrap());
                call!(self, MultiDrawArrays(E(mode), P::<i32>::of(&fb), P::<i32>::of(&cb), pc));
            }
            _ => {
                call!(self, BindBuffer(E(GL_ELEMENT_ARRAY_BUFFER), 0u32));
                let i = self.rng.below(MAXV) as i32;
                call!(self, ArrayElement(i));
            }
        }
    }

    fn prim_mode(&mut self) -> GLenum {
        self.e(&[
            GL_POINTS,
            GL_LINES,
            GL_LINE_LOOP,
            GL_LINE_STRIP,
            GL_TRIANGLES,
            GL_TRIANGLE_STRIP,
            GL_TRIANGLE_FAN,
            GL_QUADS,
            GL_QUAD_STRIP,
            GL_POLYGON,
        ])
    }

    // ------------------------------------------------------- select / feedback

    fn act_select_feedback(&mut self) {
        match self.rng.below(5) {
            0 => {
                let n = self.rng.pick(&[0, 1, 2, 4, 8, 32, -1]);
                let b = self.out_buf(n.max(0) as usize * 4);
                call!(self, SelectBuffer(n, P::<u32>::of(&b)));
                self.arena.push(b);
            }
            1 => {
                let n = self.rng.pick(&[0, 1, 3, 7, 16, 64, -1]);
                let t = self.e(&[GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE]);
                let b = self.out_buf(n.max(0) as usize * 4);
                call!(self, FeedbackBuffer(n, E(t), P::<f32>::of(&b)));
                self.arena.push(b);
            }
            _ => {
                let m = self.e(&[GL_RENDER, GL_SELECT, GL_FEEDBACK]);
                call!(self, RenderMode(E(m)));
            }
        }
    }

    fn act_attrib_stack(&mut self) {
        match self.rng.below(4) {
            0 => {
                let any = self.rng.next_u64() as u32;
                let m = self.rng.pick(&[
                    GL_ALL_ATTRIB_BITS,
                    GL_ENABLE_BIT,
                    GL_TEXTURE_BIT,
                    GL_LIGHTING_BIT,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                    GL_PIXEL_MODE_BIT,
                    GL_EVAL_BIT,
                    GL_TRANSFORM_BIT | GL_VIEWPORT_BIT,
                    any,
                ]);
                call!(self, PushAttrib(m));
            }
            1 => call!(self, PopAttrib()),
            2 => {
                let m =
                    self.rng.pick(&[GL_CLIENT_ALL_ATTRIB_BITS, GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT]);
                call!(self, PushClientAttrib(m));
            }
            _ => call!(self, PopClientAttrib()),
        }
    }

    // -------------------------------------------------------------------- glGet

    fn act_get(&mut self) {
        match self.rng.below(16) {
            0..=5 => {
                let p = if self.rng.pct(70) { self.rng.pick(GET_PNAMES) } else { self.e(ALL_ENUMS) };
                let n = if p == GL_COMPRESSED_TEXTURE_FORMATS {
                    let q = self.out_buf(4);
                    // SAFETY: 4 bytes.
                    unsafe { (q.g.ptr as *mut i32).write(0) };
                    call!(self, GetIntegerv(E(GL_NUM_COMPRESSED_TEXTURE_FORMATS), P::<i32>::of(&q)));
                    // SAFETY: as above.
                    (unsafe { (q.g.ptr as *const i32).read() }).clamp(0, 1000) as usize
                } else {
                    get_len(p)
                };
                match self.rng.below(4) {
                    0 => {
                        let b = self.out_buf(n);
                        call!(self, GetBooleanv(E(p), P::<u8>::of(&b)));
                    }
                    1 => {
                        let b = self.out_buf(n * 4);
                        call!(self, GetIntegerv(E(p), P::<i32>::of(&b)));
                    }
                    2 => {
                        let b = self.out_buf(n * 4);
                        call!(self, GetFloatv(E(p), P::<f32>::of(&b)));
                    }
                    _ => {
                        let b = self.out_buf(n * 8);
                        call!(self, GetDoublev(E(p), P::<f64>::of(&b)));
                    }
                }
            }
            6 => {
                let light = self.light();
                let p = self.e(LIGHT_PARAMS);
                let b = self.out_buf(light_param_len(p) * 4);
                call!(self, GetLightfv(E(light), E(p), P::<f32>::of(&b)));
            }
            7 => {
                let face = self.e(&[GL_FRONT, GL_BACK]);
                let p = self.e(MATERIAL_PARAMS);
                let b = self.out_buf(material_param_len(p) * 4);
                call!(self, GetMaterialfv(E(face), E(p), P::<f32>::of(&b)));
            }
            8 => {
                let target = self.e(TEX_TARGETS);
                let p = self.e(&[
                    GL_TEXTURE_MIN_FILTER,
                    GL_TEXTURE_BORDER_COLOR,
                    GL_TEXTURE_RESIDENT,
                    GL_TEXTURE_PRIORITY,
                    GL_TEXTURE_MAX_LEVEL,
                    GL_GENERATE_MIPMAP,
                ]);
                let n = if p == GL_TEXTURE_BORDER_COLOR || enum_name(p).is_none() { 4 } else { 1 };
                let b = self.out_buf(n * 4);
                call!(self, GetTexParameteriv(E(target), E(p), P::<i32>::of(&b)));
            }
            9 => {
                let target = self.e(&[GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL]);
                let p = self.e(&[
                    GL_TEXTURE_ENV_MODE,
                    GL_TEXTURE_ENV_COLOR,
                    GL_COMBINE_RGB,
                    GL_RGB_SCALE,
                    GL_TEXTURE_LOD_BIAS,
                ]);
                let n = if p == GL_TEXTURE_ENV_COLOR || enum_name(p).is_none() { 4 } else { 1 };
                let b = self.out_buf(n * 4);
                call!(self, GetTexEnvfv(E(target), E(p), P::<f32>::of(&b)));
            }
            10 => {
                let coord = self.e(&[GL_S, GL_T, GL_R, GL_Q]);
                let p = self.e(&[GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE]);
                let n = if p == GL_TEXTURE_GEN_MODE { 1 } else { 4 };
                let b = self.out_buf(n * 8);
                call!(self, GetTexGendv(E(coord), E(p), P::<f64>::of(&b)));
            }
            11 => {
                let plane = GL_CLIP_PLANE0 + self.rng.below(7) as u32;
                let b = self.out_buf(32);
                call!(self, GetClipPlane(E(plane), P::<f64>::of(&b)));
            }
            12 => {
                let name = self.e(&[GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS]);
                let s = call!(self, GetString(E(name)));
                if !s.is_null() {
                    // SAFETY: GL returns a NUL-terminated string or NULL.
                    let n = unsafe { std::ffi::CStr::from_ptr(s as *const std::ffi::c_char) }.to_bytes().len();
                    self.note(format_args!("{n} characters"));
                }
            }
            13 => {
                let p = self.e(&[
                    GL_VERTEX_ARRAY_POINTER,
                    GL_NORMAL_ARRAY_POINTER,
                    GL_COLOR_ARRAY_POINTER,
                    GL_TEXTURE_COORD_ARRAY_POINTER,
                    GL_SELECTION_BUFFER_POINTER,
                    GL_FEEDBACK_BUFFER_POINTER,
                    GL_EDGE_FLAG_ARRAY_POINTER,
                ]);
                let b = self.out_buf(8);
                call!(self, GetPointerv(E(p), P::<*mut c_void>::of(&b)));
            }
            14 => {
                let map = self.e(PIXEL_MAPS);
                // The size enum of each map is 0x40 above it (PIXEL_MAP_I_TO_I_SIZE etc.); for
                // a name that is no map, 0x40 above may be a 4-valued query: not asked.
                let q = self.out_buf(4);
                let n = if PIXEL_MAPS.contains(&map) {
                    // SAFETY: 4 bytes.
                    unsafe { (q.g.ptr as *mut i32).write(0) };
                    call!(self, GetIntegerv(E(map + 0x40), P::<i32>::of(&q)));
                    // SAFETY: as above.
                    (unsafe { (q.g.ptr as *const i32).read() }).clamp(0, 1 << 16) as usize
                } else {
                    0
                };
                let b = self.out_buf(n * 4);
                call!(self, GetPixelMapfv(E(map), P::<f32>::of(&b)));
            }
            _ => {
                let target = self.e(&[
                    GL_MAP1_VERTEX_3,
                    GL_MAP1_COLOR_4,
                    GL_MAP2_VERTEX_4,
                    GL_MAP2_TEXTURE_COORD_2,
                    GL_MAP1_INDEX,
                ]);
                let q = self.out_buf(8);
                // SAFETY: 8 bytes.
                unsafe { (q.g.ptr as *mut [i32; 2]).write([0, 0]) };
                call!(self, GetMapiv(E(target), E(GL_ORDER), P::<i32>::of(&q)));
                // SAFETY: as above.
                let [u, v] = unsafe { (q.g.ptr as *const [i32; 2]).read() };
                let k = map_components(target);
                let two = is_map2(target);
                let n = if k == 0 {
                    0
                } else {
                    k * u.clamp(0, 64) as usize * if two { v.clamp(0, 64) as usize } else { 1 }
                };
                let query = self.e(&[GL_COEFF, GL_ORDER, GL_DOMAIN]);
                let len = match query {
                    GL_COEFF => n,
                    GL_ORDER => {
                        if two {
                            2
                        } else {
                            1
                        }
                    }
                    GL_DOMAIN => {
                        if two {
                            4
                        } else {
                            2
                        }
                    }
                    _ => 0,
                };
                let b = self.out_buf(len * 4);
                call!(self, GetMapfv(E(target), E(query), P::<f32>::of(&b)));
            }
        }
    }

    // -------------------------------------------------------------- evaluators

    fn act_eval(&mut self) {
        match self.rng.below(5) {
            0 | 1 => {
                let target = self.e(&[
                    GL_MAP1_VERTEX_3,
                    GL_MAP1_VERTEX_4,
                    GL_MAP1_COLOR_4,
                    GL_MAP1_NORMAL,
                    GL_MAP1_TEXTURE_COORD_2,
                    GL_MAP1_INDEX,
                ]);
                let k = map_components(target).max(4);
                let order = self.rng.pick(&[1, 2, 3, 4, 8, 30, 31, 0, -1]);
                let stride = if self.rng.pct(80) { k as i32 } else { self.rng.range(-1, 9) };
                let n = (order.clamp(1, 40) as usize - 1) * stride.max(k as i32) as usize + k;
                let b = self.floats(n);
                let (u1, u2) = (self.f(), self.f());
                call!(self, Map1f(E(target), u1, u2, stride, order, P::<f32>::of(&b)));
            }
            2 => {
                let target = self.e(&[
                    GL_MAP2_VERTEX_3,
                    GL_MAP2_VERTEX_4,
                    GL_MAP2_COLOR_4,
                    GL_MAP2_NORMAL,
                    GL_MAP2_TEXTURE_COORD_1,
                ]);
                let k = map_components(target).max(4) as i32;
                let (uo, vo) = (self.rng.pick(&[1, 2, 3, 4, 31, 0]), self.rng.pick(&[1, 2, 3, 5, -1]));
                let (us, vs) =
                    if self.rng.pct(70) { (k, k * uo.max(1)) } else { (self.rng.range(-1, 9), self.rng.range(-1, 40)) };
                let n = (uo.clamp(1, 40) - 1) as usize * us.max(k) as usize
                    + (vo.clamp(1, 40) - 1) as usize * vs.max(k) as usize
                    + k as usize;
                let b = self.floats(n);
                let (u1, u2, v1, v2) = (self.f(), self.f(), self.f(), self.f());
                call!(self, Map2f(E(target), u1, u2, us, uo, v1, v2, vs, vo, P::<f32>::of(&b)));
            }
            3 => {
                let (n, u1, u2) = (self.rng.range(-1, 20), self.f(), self.f());
                call!(self, MapGrid1f(n, u1, u2));
                let (m, v1, v2) = (self.rng.range(-1, 20), self.f(), self.f());
                call!(self, MapGrid2f(n, u1, u2, m, v1, v2));
            }
            _ => {
                let mode = self.e(&[GL_POINT, GL_LINE, GL_FILL]);
                let (a, b, c, d) =
                    (self.rng.range(-2, 20), self.rng.range(-2, 20), self.rng.range(-2, 20), self.rng.range(-2, 20));
                if self.rng.pct(50) {
                    call!(self, EvalMesh1(E(mode), a, b));
                } else {
                    call!(self, EvalMesh2(E(mode), a, b, c, d));
                }
            }
        }
    }

    // ----------------------------------------------------------- buffer objects

    /// Buffer objects 5..8 (1 and 2 back vertex arrays and are never resized or deleted).
    fn act_buffer_objects(&mut self) {
        let g = &self.lib.gl;
        if g.glBindBuffer.is_none() {
            return;
        }
        let target = self.e(&[GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER]);
        let name = self.rng.range(5, 8) as u32;
        match self.rng.below(7) {
            0 => {
                call!(self, BindBuffer(E(target), name));
                let size = self.rng.pick(&[0isize, 1, 16, 100, 4096, -1, 1 << 40]);
                let usage = self.e(&[GL_STATIC_DRAW, GL_DYNAMIC_READ, GL_STREAM_COPY]);
                if (0..=4096).contains(&size) && self.rng.pct(70) {
                    let b = self.buf(size as usize);
                    call!(self, BufferData(E(target), size, P::<c_void>::of(&b), E(usage)));
                } else {
                    call!(self, BufferData(E(target), size, P::<c_void>::null(), E(usage)));
                }
                call!(self, BindBuffer(E(target), 0u32));
            }
            1 | 2 => {
                call!(self, BindBuffer(E(target), name));
                let (off, size) = (self.rng.pick(&[0isize, 4, 99, -1, 5000]), self.rng.pick(&[0isize, 1, 16, 64, -1]));
                let b =
                    if self.rng.pct(50) { self.buf(size.max(0) as usize) } else { self.out_buf(size.max(0) as usize) };
                if self.rng.pct(50) {
                    call!(self, BufferSubData(E(target), off, size, P::<c_void>::of(&b)));
                } else {
                    call!(self, GetBufferSubData(E(target), off, size, P::<c_void>::of(&b)));
                }
                call!(self, BindBuffer(E(target), 0u32));
            }
            3 => {
                call!(self, BindBuffer(E(target), name));
                let access = self.e(&[GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE]);
                let p = call!(self, MapBuffer(E(target), E(access)));
                let q = self.out_buf(4);
                call!(self, GetBufferParameteriv(E(target), E(GL_BUFFER_SIZE), P::<i32>::of(&q)));
                // SAFETY: 4 bytes.
                let size = unsafe { (q.g.ptr as *const i32).read() };
                if !p.is_null() && (1..=4096).contains(&size) && access != GL_READ_ONLY {
                    self.note(format_args!("write {size} bytes to the mapping"));
                    // SAFETY: a non-null mapping of a store of `size` bytes, writable.
                    unsafe { std::ptr::write_bytes(p as *mut u8, 0x3c, size as usize) };
                }
                let pp = self.out_buf(8);
                call!(self, GetBufferPointerv(E(target), E(GL_BUFFER_MAP_POINTER), P::<*mut c_void>::of(&pp)));
                call!(self, UnmapBuffer(E(target)));
                call!(self, BindBuffer(E(target), 0u32));
            }
            4 => {
                let n = self.rng.range(-1, 3);
                let b = self.buf_of::<u32>(n.max(0) as usize, |r| r.range(5, 9) as u32);
                call!(self, DeleteBuffers(n, P::<u32>::of(&b)));
            }
            5 => {
                let n = self.rng.range(-1, 3);
                let b = self.out_buf(n.max(0) as usize * 4);
                call!(self, GenBuffers(n, P::<u32>::of(&b)));
            }
            _ => {
                call!(self, IsBuffer(name));
            }
        }
    }

    fn act_clear_finish(&mut self) {
        match self.rng.below(5) {
            0..=2 => {
                let m = self.rng.pick(&[
                    GL_COLOR_BUFFER_BIT,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
                    GL_ACCUM_BUFFER_BIT,
                    GL_DEPTH_BUFFER_BIT,
                    0x8000_0000,
                ]);
                call!(self, Clear(m));
            }
            3 => call!(self, Flush()),
            _ => {
                call!(self, Finish());
                self.check_color_buffer();
            }
        }
    }

    /// After glFinish: GL may have written the bound buffer's w x h image (rows
    /// ROW_LENGTH pixels apart), nothing else of it.
    fn check_color_buffer(&mut self) {
        let Some(c) = self.cur else { return };
        let Some(bi) = self.ctxs[c].buf else { return };
        let (w, h, rl) = (self.ctxs[c].bw, self.ctxs[c].bh, self.ctxs[c].row_length.max(0) as usize);
        let p = self.pool[bi].take().unwrap();
        // A row length below the width: OSMesa's header leaves it undefined; Mesa keeps it
        // (rows overlap), softgl uses the width. Either stays in the buffer: allow both.
        let mut allowed: Vec<(usize, usize)> = Vec::new();
        for px in [if rl > 0 { rl } else { w }, rl.max(w)] {
            let stride = px * p.bpp;
            allowed.extend((0..h).map(|r| (r * stride, r * stride + w * p.bpp)));
        }
        self.check_writes("OSMesa color buffer after glFinish", &p.b, &allowed);
        // Refill: the next check judges the next copy-out alone (the row length may change
        // in between, moving the region).
        let mut p = p;
        p.b.g.bytes_mut().fill(0xA5);
        p.b.g.slack_mut().fill(0xA5);
        self.pool[bi] = Some(p);
    }
}

fn os_format_name(f: GLenum) -> String {
    match f {
        GL_RGBA => "OSMESA_RGBA".into(),
        GL_RGB => "OSMESA_RGB".into(),
        OSMESA_BGRA => "OSMESA_BGRA".into(),
        OSMESA_ARGB => "OSMESA_ARGB".into(),
        OSMESA_BGR => "OSMESA_BGR".into(),
        OSMESA_RGB_565 => "OSMESA_RGB_565".into(),
        _ => format!("0x{f:x}"),
    }
}

// ------------------------------------------------------------------- tables

const CAPS: &[GLenum] = &[
    GL_ALPHA_TEST,
    GL_AUTO_NORMAL,
    GL_BLEND,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE0 + 5,
    GL_COLOR_LOGIC_OP,
    GL_COLOR_MATERIAL,
    GL_CULL_FACE,
    GL_DEPTH_TEST,
    GL_DITHER,
    GL_FOG,
    GL_LIGHT0,
    GL_LIGHT0 + 7,
    GL_LIGHTING,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_INDEX_LOGIC_OP,
    GL_MAP1_VERTEX_3,
    GL_MAP1_COLOR_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_TEXTURE_COORD_2,
    GL_NORMALIZE,
    GL_POINT_SMOOTH,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_SMOOTH,
    GL_POLYGON_STIPPLE,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
    GL_RESCALE_NORMAL,
    GL_MULTISAMPLE,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_COLOR_SUM,
    GL_VERTEX_ARRAY,
];

const FUNCS: &[GLenum] = &[GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS];

const STENCIL_OPS: &[GLenum] = &[GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP];

const BLEND_FACTORS: &[GLenum] = &[
    GL_ZERO,
    GL_ONE,
    GL_SRC_COLOR,
    GL_ONE_MINUS_SRC_COLOR,
    GL_DST_COLOR,
    GL_SRC_ALPHA,
    GL_ONE_MINUS_DST_ALPHA,
    GL_SRC_ALPHA_SATURATE,
    GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_ALPHA,
];

const TEX_TARGETS: &[GLenum] = &[GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP];

const INTERNAL_FORMATS: &[GLenum] = &[
    1,
    2,
    3,
    4,
    GL_RGBA,
    GL_RGB,
    GL_ALPHA,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_INTENSITY,
    GL_RGBA8,
    GL_RGB5_A1,
    GL_R3_G3_B2,
    GL_RGB10_A2,
    GL_RGBA16,
    GL_ALPHA4,
    GL_LUMINANCE12_ALPHA4,
    GL_INTENSITY16,
    GL_DEPTH_COMPONENT,
    GL_DEPTH_COMPONENT24,
    GL_COMPRESSED_RGB,
    GL_COMPRESSED_RGBA,
    GL_COLOR_INDEX,
];

const LIGHT_PARAMS: &[GLenum] = &[
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_POSITION,
    GL_SPOT_DIRECTION,
    GL_SPOT_EXPONENT,
    GL_SPOT_CUTOFF,
    GL_CONSTANT_ATTENUATION,
    GL_LINEAR_ATTENUATION,
    GL_QUADRATIC_ATTENUATION,
];

/// Values a glLight*v parameter has (4 for an unknown one: a GL that reads before it
/// rejects the name stays inside).
fn light_param_len(p: GLenum) -> usize {
    match p {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => 4,
        GL_SPOT_DIRECTION => 3,
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => 1,
        _ => 4,
    }
}

const MATERIAL_PARAMS: &[GLenum] =
    &[GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES];

fn material_param_len(p: GLenum) -> usize {
    match p {
        GL_SHININESS => 1,
        GL_COLOR_INDEXES => 3,
        _ => 4,
    }
}

const PIXEL_MAPS: &[GLenum] = &[
    GL_PIXEL_MAP_I_TO_I,
    GL_PIXEL_MAP_S_TO_S,
    GL_PIXEL_MAP_I_TO_R,
    GL_PIXEL_MAP_I_TO_G,
    GL_PIXEL_MAP_I_TO_B,
    GL_PIXEL_MAP_I_TO_A,
    GL_PIXEL_MAP_R_TO_R,
    GL_PIXEL_MAP_G_TO_G,
    GL_PIXEL_MAP_B_TO_B,
    GL_PIXEL_MAP_A_TO_A,
];

fn map_components(t: GLenum) -> usize {
    match t {
        GL_MAP1_INDEX | GL_MAP2_INDEX | GL_MAP1_TEXTURE_COORD_1 | GL_MAP2_TEXTURE_COORD_1 => 1,
        GL_MAP1_TEXTURE_COORD_2 | GL_MAP2_TEXTURE_COORD_2 => 2,
        GL_MAP1_VERTEX_3
        | GL_MAP2_VERTEX_3
        | GL_MAP1_NORMAL
        | GL_MAP2_NORMAL
        | GL_MAP1_TEXTURE_COORD_3
        | GL_MAP2_TEXTURE_COORD_3 => 3,
        GL_MAP1_VERTEX_4
        | GL_MAP2_VERTEX_4
        | GL_MAP1_COLOR_4
        | GL_MAP2_COLOR_4
        | GL_MAP1_TEXTURE_COORD_4
        | GL_MAP2_TEXTURE_COORD_4 => 4,
        _ => 0,
    }
}

fn is_map2(t: GLenum) -> bool {
    (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&t)
}

/// State queried with glGet*v; multi-valued ones have their counts in `get_len`.
const GET_PNAMES: &[GLenum] = &[
    GL_CURRENT_COLOR,
    GL_CURRENT_INDEX,
    GL_CURRENT_NORMAL,
    GL_CURRENT_TEXTURE_COORDS,
    GL_CURRENT_RASTER_COLOR,
    GL_CURRENT_RASTER_POSITION,
    GL_CURRENT_RASTER_POSITION_VALID,
    GL_CURRENT_RASTER_DISTANCE,
    GL_POINT_SIZE_RANGE,
    GL_LINE_WIDTH_RANGE,
    GL_LINE_STIPPLE_PATTERN,
    GL_POLYGON_MODE,
    GL_LIST_INDEX,
    GL_LIST_MODE,
    GL_MAX_LIST_NESTING,
    GL_DEPTH_RANGE,
    GL_DEPTH_CLEAR_VALUE,
    GL_ACCUM_CLEAR_VALUE,
    GL_STENCIL_REF,
    GL_STENCIL_VALUE_MASK,
    GL_MATRIX_MODE,
    GL_VIEWPORT,
    GL_MODELVIEW_STACK_DEPTH,
    GL_MODELVIEW_MATRIX,
    GL_PROJECTION_MATRIX,
    GL_TEXTURE_MATRIX,
    GL_TRANSPOSE_MODELVIEW_MATRIX,
    GL_ATTRIB_STACK_DEPTH,
    GL_CLIENT_ATTRIB_STACK_DEPTH,
    GL_FOG_COLOR,
    GL_LIGHT_MODEL_AMBIENT,
    GL_SCISSOR_BOX,
    GL_COLOR_CLEAR_VALUE,
    GL_COLOR_WRITEMASK,
    GL_BLEND_COLOR,
    GL_MAP1_GRID_DOMAIN,
    GL_MAP2_GRID_DOMAIN,
    GL_MAP2_GRID_SEGMENTS,
    GL_MAX_VIEWPORT_DIMS,
    GL_MAX_TEXTURE_SIZE,
    GL_MAX_3D_TEXTURE_SIZE,
    GL_MAX_EVAL_ORDER,
    GL_MAX_ATTRIB_STACK_DEPTH,
    GL_ALIASED_POINT_SIZE_RANGE,
    GL_ALIASED_LINE_WIDTH_RANGE,
    GL_RED_BITS,
    GL_DEPTH_BITS,
    GL_STENCIL_BITS,
    GL_ACCUM_RED_BITS,
    GL_FEEDBACK_BUFFER_SIZE,
    GL_SELECTION_BUFFER_SIZE,
    GL_RENDER_MODE,
    GL_NAME_STACK_DEPTH,
    GL_PACK_ALIGNMENT,
    GL_UNPACK_ROW_LENGTH,
    GL_TEXTURE_BINDING_2D,
    GL_ACTIVE_TEXTURE,
    GL_CURRENT_SECONDARY_COLOR,
    GL_CURRENT_FOG_COORD,
    GL_POINT_DISTANCE_ATTENUATION,
    GL_NUM_COMPRESSED_TEXTURE_FORMATS,
    GL_COMPRESSED_TEXTURE_FORMATS,
    GL_ARRAY_BUFFER_BINDING,
    GL_VERTEX_ARRAY_SIZE,
    GL_COLOR_MATRIX,
    GL_SAMPLE_COVERAGE_VALUE,
    GL_INDEX_WRITEMASK,
    GL_EDGE_FLAG,
    GL_ZOOM_X,
];

/// Values a glGet*v answer has: the GL 1.5 state tables' counts; 16 (a matrix, the most any
/// 1.x query answers but the compressed format list) for a name not in 1.x.
fn get_len(p: GLenum) -> usize {
    match p {
        GL_MODELVIEW_MATRIX
        | GL_PROJECTION_MATRIX
        | GL_TEXTURE_MATRIX
        | GL_COLOR_MATRIX
        | GL_TRANSPOSE_MODELVIEW_MATRIX
        | GL_TRANSPOSE_PROJECTION_MATRIX
        | GL_TRANSPOSE_TEXTURE_MATRIX
        | GL_TRANSPOSE_COLOR_MATRIX => 16,
        GL_CURRENT_COLOR
        | GL_CURRENT_TEXTURE_COORDS
        | GL_CURRENT_RASTER_COLOR
        | GL_CURRENT_RASTER_POSITION
        | GL_CURRENT_RASTER_TEXTURE_COORDS
        | GL_CURRENT_SECONDARY_COLOR
        | GL_VIEWPORT
        | GL_FOG_COLOR
        | GL_LIGHT_MODEL_AMBIENT
        | GL_SCISSOR_BOX
        | GL_COLOR_CLEAR_VALUE
        | GL_COLOR_WRITEMASK
        | GL_ACCUM_CLEAR_VALUE
        | GL_BLEND_COLOR
        | GL_MAP2_GRID_DOMAIN => 4,
        GL_CURRENT_NORMAL | GL_POINT_DISTANCE_ATTENUATION => 3,
        GL_POINT_SIZE_RANGE
        | GL_LINE_WIDTH_RANGE
        | GL_ALIASED_POINT_SIZE_RANGE
        | GL_ALIASED_LINE_WIDTH_RANGE
        | GL_POLYGON_MODE
        | GL_DEPTH_RANGE
        | GL_MAP1_GRID_DOMAIN
        | GL_MAP2_GRID_SEGMENTS
        | GL_MAX_VIEWPORT_DIMS => 2,
        _ if enum_name(p).is_some() => 1,
        _ => 16,
    }
}
