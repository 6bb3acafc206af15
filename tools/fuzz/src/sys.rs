//! The child process's memory machinery: buffers with guard pages, the SIGSEGV handler that
//! tells a guard-page fault from any other, and the shared page the child reports through
//! (call counts, the last calls of each thread, the fault address) so that the parent can
//! still read them after the child died.

use std::cell::Cell;
use std::sync::atomic::{AtomicU32, AtomicU64, AtomicUsize, Ordering};

/// Child exit codes; anything else is a crash (signal) or a fuzzer error.
pub const EXIT_OK: i32 = 0;
pub const EXIT_GUARD_WRITE: i32 = 3;
pub const EXIT_GUARD_READ: i32 = 4;
pub const EXIT_SETUP: i32 = 5;

pub const MAX_THREADS: usize = 4;
/// Calls kept per thread for the failure report.
pub const RING: usize = 48;
pub const LINE: usize = 200;

pub fn page() -> usize {
    // SAFETY: sysconf has no memory-safety preconditions.
    unsafe { libc::sysconf(libc::_SC_PAGESIZE) as usize }
}

/// The last RING calls of one thread, as text; written only by that thread.
#[repr(C)]
pub struct Ring {
    pub next: AtomicU64,
    pub lines: [[u8; LINE]; RING],
}

/// What the child reports; lives in a MAP_SHARED page created before fork.
#[repr(C)]
pub struct Report {
    pub calls: AtomicU64,
    pub oom: AtomicU32,
    pub errors: AtomicU32,
    /// Bytes a GL command wrote outside the region it was allowed to write (content check).
    pub overwrites: AtomicU32,
    pub overwrite_msg: [u8; LINE],
    pub fault_addr: AtomicUsize,
    pub fault_thread: AtomicU32,
    /// 1: guard page of a live buffer, 2: a freed (retired) buffer.
    pub fault_kind: AtomicU32,
    pub rings: [Ring; MAX_THREADS],
}

static REPORT: AtomicUsize = AtomicUsize::new(0);

/// In-process use (libFuzzer): freed buffers are unmapped (many iterations would exhaust the
/// address space otherwise) and a content-check failure panics, which libFuzzer reports.
static IN_PROCESS: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

pub fn set_in_process() {
    IN_PROCESS.store(true, Ordering::Relaxed);
}

/// Map the shared report (zeroed) for the next child; the parent keeps the mapping.
pub fn new_report() -> &'static Report {
    let len = std::mem::size_of::<Report>();
    // SAFETY: an anonymous shared mapping; all-zero bytes are a valid Report (atomics, bytes).
    unsafe {
        let p = libc::mmap(
            std::ptr::null_mut(),
            len,
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_SHARED | libc::MAP_ANONYMOUS,
            -1,
            0,
        );
        assert!(p != libc::MAP_FAILED, "mmap of the report page failed");
        REPORT.store(p as usize, Ordering::Relaxed);
        &*(p as *const Report)
    }
}

pub fn free_report(r: &'static Report) {
    // SAFETY: `r` came from new_report and is not used after this.
    unsafe { libc::munmap(r as *const Report as *mut libc::c_void, std::mem::size_of::<Report>()) };
}

pub fn report() -> &'static Report {
    // SAFETY: set by new_report before the child starts, never unmapped in the child.
    unsafe { &*(REPORT.load(Ordering::Relaxed) as *const Report) }
}

pub fn set_overwrite(msg: &str) {
    if IN_PROCESS.load(Ordering::Relaxed) {
        panic!("{msg}");
    }
    let r = report();
    if r.overwrites.fetch_add(1, Ordering::Relaxed) == 0 {
        // SAFETY: only the first reporter writes the message (the counter was 0).
        let dst = unsafe { &mut *(r.overwrite_msg.as_ptr() as *mut [u8; LINE]) };
        let n = msg.len().min(LINE - 1);
        dst[..n].copy_from_slice(&msg.as_bytes()[..n]);
    }
}

impl Ring {
    pub fn push(&self, s: &[u8]) {
        let i = self.next.load(Ordering::Relaxed);
        let slot = (i as usize) % RING;
        // SAFETY: one writer per ring (its thread); the parent reads only after the child ended.
        let dst = unsafe { &mut *(self.lines[slot].as_ptr() as *mut [u8; LINE]) };
        let n = s.len().min(LINE - 1);
        dst[..n].copy_from_slice(&s[..n]);
        dst[n] = 0;
        self.next.store(i + 1, Ordering::Release);
    }

    /// The kept lines, oldest first, with their call numbers.
    pub fn lines(&self) -> Vec<(u64, String)> {
        let n = self.next.load(Ordering::Acquire);
        let first = n.saturating_sub(RING as u64);
        (first..n)
            .map(|i| {
                let l = &self.lines[(i as usize) % RING];
                let end = l.iter().position(|&b| b == 0).unwrap_or(LINE);
                (i, String::from_utf8_lossy(&l[..end]).into_owned())
            })
            .collect()
    }
}

// ---------------------------------------------------------------------------- guard buffers

/// Address ranges of every mapping made for GL: [map start, map end, data start, data end,
/// state]. Append-only (mappings are never unmapped while the child runs, only retired), so
/// the signal handler can read it without locks.
const REGISTRY: usize = 1 << 15;
static REG_N: AtomicUsize = AtomicUsize::new(0);
static REG: [[AtomicUsize; 5]; REGISTRY] = [const { [const { AtomicUsize::new(0) }; 5] }; REGISTRY];
const LIVE: usize = 1;
const RETIRED: usize = 2;

thread_local! {
    /// This thread's index (for the fault report).
    pub static THREAD: Cell<u32> = const { Cell::new(0) };
}

/// `len` bytes placed flush against a PROT_NONE page, with another PROT_NONE page before
/// them: one byte past the end, or any byte before the first page, faults.
pub struct GBuf {
    map: *mut u8,
    map_len: usize,
    pub ptr: *mut u8,
    pub len: usize,
    slot: usize,
}

// SAFETY: a GBuf is plain memory; the fuzzer hands it to one thread's GL at a time.
unsafe impl Send for GBuf {}

impl GBuf {
    pub fn new(len: usize) -> GBuf {
        let pg = page();
        let pages = len.div_ceil(pg).max(1);
        let map_len = (pages + 2) * pg;
        // SAFETY: a fresh anonymous mapping, its inner pages made writable.
        let map = unsafe {
            let m = libc::mmap(
                std::ptr::null_mut(),
                map_len,
                libc::PROT_NONE,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_NORESERVE,
                -1,
                0,
            );
            assert!(m != libc::MAP_FAILED, "mmap of {len} bytes failed");
            let rc = libc::mprotect(
                (m as *mut u8).add(pg) as *mut libc::c_void,
                pages * pg,
                libc::PROT_READ | libc::PROT_WRITE,
            );
            assert!(rc == 0, "mprotect failed");
            m as *mut u8
        };
        // SAFETY: within the mapping: the data ends where the trailing guard page begins.
        let ptr = unsafe { map.add((pages + 1) * pg - len) };
        let slot = REG_N.fetch_add(1, Ordering::AcqRel);
        if slot < REGISTRY {
            let e = &REG[slot];
            e[0].store(map as usize, Ordering::Relaxed);
            e[1].store(map as usize + map_len, Ordering::Relaxed);
            e[2].store(ptr as usize, Ordering::Relaxed);
            e[3].store(ptr as usize + len, Ordering::Relaxed);
            e[4].store(LIVE, Ordering::Release);
        }
        GBuf { map, map_len, ptr, len, slot }
    }

    pub fn bytes_mut(&mut self) -> &mut [u8] {
        // SAFETY: ptr..ptr+len is mapped read-write while the buffer is live.
        unsafe { std::slice::from_raw_parts_mut(self.ptr, self.len) }
    }

    pub fn bytes(&self) -> &[u8] {
        // SAFETY: as in bytes_mut.
        unsafe { std::slice::from_raw_parts(self.ptr, self.len) }
    }

    /// The writable bytes before `ptr` (up to the leading guard page): filled and checked by
    /// the content check too.
    pub fn slack_mut(&mut self) -> &mut [u8] {
        let start = self.map as usize + page();
        let n = self.ptr as usize - start;
        // SAFETY: [start, ptr) is inside the writable pages.
        unsafe { std::slice::from_raw_parts_mut(start as *mut u8, n) }
    }

    pub fn slack(&self) -> &[u8] {
        let start = self.map as usize + page();
        // SAFETY: as in slack_mut.
        unsafe { std::slice::from_raw_parts(start as *const u8, self.ptr as usize - start) }
    }

    pub fn mv(&self) -> *mut libc::c_void {
        self.ptr as *mut libc::c_void
    }
}

impl Drop for GBuf {
    /// Retire: the whole mapping becomes PROT_NONE (its memory given back) and stays
    /// reserved, so a GL that keeps using a buffer it was told to forget faults.
    fn drop(&mut self) {
        if IN_PROCESS.load(Ordering::Relaxed) {
            if self.slot < REGISTRY {
                REG[self.slot][4].store(0, Ordering::Release);
            }
            // SAFETY: our own mapping, not used after this.
            unsafe { libc::munmap(self.map as *mut libc::c_void, self.map_len) };
            return;
        }
        // SAFETY: our own mapping; never unmapped, so no later mapping reuses the addresses.
        unsafe {
            libc::madvise(self.map as *mut libc::c_void, self.map_len, libc::MADV_DONTNEED);
            libc::mprotect(self.map as *mut libc::c_void, self.map_len, libc::PROT_NONE);
        }
        if self.slot < REGISTRY {
            REG[self.slot][4].store(RETIRED, Ordering::Release);
        }
    }
}

/// Bytes of the read-only zero region for huge client images (a 1-row image of INT_MAX
/// one-byte pixels fits).
pub const HUGE: usize = (1 << 31) + (1 << 20);
static HUGE_BASE: AtomicUsize = AtomicUsize::new(0);

/// A pointer to `len` <= HUGE readable (zero) bytes ending at a guard page: legal memory
/// for an image too large to allocate. Mapped once, NORESERVE: only pages GL reads cost.
pub fn huge(len: usize) -> *mut u8 {
    assert!(len <= HUGE);
    let pg = page();
    let mut base = HUGE_BASE.load(Ordering::Acquire);
    if base == 0 {
        let map_len = HUGE + 2 * pg;
        // SAFETY: a fresh anonymous mapping; its inner part made readable.
        unsafe {
            let m = libc::mmap(
                std::ptr::null_mut(),
                map_len,
                libc::PROT_NONE,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_NORESERVE,
                -1,
                0,
            );
            assert!(m != libc::MAP_FAILED, "mmap of the huge region failed");
            libc::mprotect((m as *mut u8).add(pg) as *mut libc::c_void, HUGE, libc::PROT_READ);
            base = m as usize;
        }
        match HUGE_BASE.compare_exchange(0, base, Ordering::AcqRel, Ordering::Acquire) {
            Ok(_) => {
                let slot = REG_N.fetch_add(1, Ordering::AcqRel);
                if slot < REGISTRY {
                    let e = &REG[slot];
                    e[0].store(base, Ordering::Relaxed);
                    e[1].store(base + map_len, Ordering::Relaxed);
                    e[2].store(base + pg, Ordering::Relaxed);
                    e[3].store(base + pg + HUGE, Ordering::Relaxed);
                    e[4].store(LIVE, Ordering::Release);
                }
            }
            Err(other) => {
                // Another thread mapped it first: drop ours.
                // SAFETY: our own unused mapping.
                unsafe { libc::munmap(base as *mut libc::c_void, map_len) };
                base = other;
            }
        }
    }
    (base + pg + HUGE - len) as *mut u8
}

/// Cap the child's address space: a GL that tries to allocate many gigabytes for a legal
/// huge input fails (and should report GL_OUT_OF_MEMORY) instead of pushing a shared
/// machine into the OOM killer.
pub fn limit_memory(bytes: u64) {
    let r = libc::rlimit { rlim_cur: bytes, rlim_max: bytes };
    // SAFETY: setrlimit with a valid struct.
    unsafe { libc::setrlimit(libc::RLIMIT_AS, &r) };
}

/// 1: a guard page of a live buffer, 2: a retired buffer, 0: none of ours.
fn classify(addr: usize) -> usize {
    let n = REG_N.load(Ordering::Acquire).min(REGISTRY);
    for e in REG.iter().take(n) {
        let state = e[4].load(Ordering::Acquire);
        if state == 0 {
            continue;
        }
        if addr >= e[0].load(Ordering::Relaxed) && addr < e[1].load(Ordering::Relaxed) {
            if state == RETIRED {
                return 2;
            }
            let (d0, d1) = (e[2].load(Ordering::Relaxed), e[3].load(Ordering::Relaxed));
            return if addr < d0 || addr >= d1 { 1 } else { 0 };
        }
    }
    0
}

extern "C" fn on_fault(sig: libc::c_int, info: *mut libc::siginfo_t, uctx: *mut libc::c_void) {
    // SAFETY: the kernel passes a valid siginfo and ucontext to an SA_SIGINFO handler; only
    // atomics, plain loads and _exit follow (async-signal-safe).
    unsafe {
        let addr = (*info).si_addr() as usize;
        let r = report();
        r.fault_addr.store(addr, Ordering::Relaxed);
        r.fault_thread.store(THREAD.with(|t| t.get()), Ordering::Relaxed);
        let kind = if sig == libc::SIGSEGV { classify(addr) } else { 0 };
        if kind != 0 {
            r.fault_kind.store(kind as u32, Ordering::Relaxed);
            // x86-64 page-fault error code: bit 1 set for a write access.
            let err = (*(uctx as *const libc::ucontext_t)).uc_mcontext.gregs[libc::REG_ERR as usize];
            libc::_exit(if err & 2 != 0 { EXIT_GUARD_WRITE } else { EXIT_GUARD_READ });
        }
        // Not a guard page: die of the signal itself (the default action on return).
        libc::signal(sig, libc::SIG_DFL);
    }
}

/// Install the fault handler (in the child).
pub fn install_handler() {
    // SAFETY: a zeroed sigaction with our handler; sigemptyset on its mask.
    unsafe {
        let mut sa: libc::sigaction = std::mem::zeroed();
        sa.sa_sigaction = on_fault as *const () as usize;
        sa.sa_flags = libc::SA_SIGINFO | libc::SA_ONSTACK;
        libc::sigemptyset(&mut sa.sa_mask);
        libc::sigaction(libc::SIGSEGV, &sa, std::ptr::null_mut());
        libc::sigaction(libc::SIGBUS, &sa, std::ptr::null_mut());
    }
}
