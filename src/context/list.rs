//! Display lists (5.4): the list namespace (shared between contexts created with an OSMesa
//! sharelist), the list being compiled, and replay.
//!
//! A list is a sequence of [`Op`]s. Most commands compile to [`Op::Call`], a closure running
//! the same code the C entry point runs, with every argument (and every array a pointer
//! argument names) copied at compile time. The immediate-mode attribute and vertex commands
//! compile to plain data instead, so that a glBegin/glEnd block holding nothing else becomes
//! one [`Block`]: ready vertex arrays that replay straight into the vertex stage's batch, at
//! vertex-array speed rather than one C call per attribute.

use super::Context;
use crate::gl::*;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

/// GL_MAX_LIST_NESTING: glCallList deeper than this is ignored (5.4), as in Mesa.
pub const MAX_LIST_NESTING: u32 = 64;

/// A compiled command: runs against the context executing the list.
pub type Command = Arc<dyn Fn(&mut Context) + Send + Sync>;

/// A current-attribute command (2.7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Attr {
    Color([f32; 4]),
    Normal([f32; 3]),
    /// Texture unit, coordinates.
    TexCoord(u8, [f32; 4]),
    Secondary([f32; 4]),
    FogCoord(f32),
    EdgeFlag(bool),
}

/// One display-list command.
#[derive(Clone)]
pub enum Op {
    Call(Command),
    Begin(GLenum),
    End,
    Vertex([f32; 4]),
    Attr(Attr),
    /// Shared with the deferred draws that read its vertices in place.
    Block(Arc<Block>),
    /// glCallList: by name, resolved when executed (the list may be redefined).
    CallList(GLuint),
    /// glCallLists: the offsets, added to glListBase when executed.
    CallLists(Vec<GLuint>),
}

/// An attribute over a compiled block's vertices: vertices before `first` take the value
/// current when the list runs, vertex `first + i` takes `values[i]`; `last` is the value the
/// block leaves current (set after the last vertex too), None when the block never sets it.
#[derive(Clone, Debug)]
pub struct Track<T> {
    pub first: usize,
    pub values: Vec<T>,
    pub last: Option<T>,
}

impl<T: Copy> Track<T> {
    fn new() -> Self {
        // Never set: every vertex takes the current value.
        Track { first: usize::MAX, values: Vec::new(), last: None }
    }
    fn set(&mut self, v: T, nverts: usize) {
        if self.last.is_none() {
            self.first = nverts;
        }
        self.last = Some(v);
    }
    fn on_vertex(&mut self) {
        if let Some(v) = self.last {
            self.values.push(v);
        }
    }
    /// Append the values of vertices `range` to `dst`, `current` before `first`.
    pub fn fill(&self, dst: &mut Vec<T>, current: T, range: std::ops::Range<usize>) {
        let split = self.first.clamp(range.start, range.end);
        dst.extend(std::iter::repeat(current).take(split - range.start));
        if split < range.end {
            dst.extend_from_slice(&self.values[split - self.first..range.end - self.first]);
        }
    }
    /// The value of vertex `i`, if the block sets it by then.
    pub fn at(&self, i: usize) -> Option<T> {
        (i >= self.first).then(|| self.values[i - self.first])
    }
}

/// A glBegin/glEnd block of attribute and vertex commands only.
#[derive(Clone, Debug)]
pub struct Block {
    pub mode: GLenum,
    pub pos: Vec<[f32; 4]>,
    pub color: Track<[f32; 4]>,
    pub normal: Track<[f32; 3]>,
    pub texcoord: [Track<[f32; 4]>; crate::base::limits::MAX_UNITS],
    pub secondary: Track<[f32; 4]>,
    pub fog_coord: Track<f32>,
    pub edge: Track<bool>,
    /// For blocks of independent primitives: each `EMIT_CHUNK` of vertices as its distinct
    /// vertices and an index per vertex, when that saves work (see [`Dedup`]).
    pub dedup: Option<Box<Dedup>>,
    /// Compiled from one command that is not allowed between glBegin and glEnd (glRect, the
    /// array draws) rather than from glBegin, attributes, vertices and glEnd: executed
    /// between glBegin and glEnd it is GL_INVALID_OPERATION as a whole and draws nothing
    /// (2.6.3), where a block of separate commands lets its vertices join the outer primitive.
    pub whole: bool,
}

/// A block's vertices with repeats removed, per `EMIT_CHUNK` (the unit independent
/// primitives are drawn in): a list of a triangle mesh sent as GL_TRIANGLES repeats each
/// vertex several times (about 6 times in a sphere), and replay then transforms and lights
/// each distinct vertex once per chunk and assembles the chunk by index, as glDrawElements
/// does. Vertices are equal when every attribute a replay can read from the block has the
/// same bits, so they give the same results; assembling each chunk by index gives the same
/// primitives, in the same order, as drawing the chunk's vertices (`vertex::draw`), so the
/// image is the same.
#[derive(Clone, Debug)]
pub struct Dedup {
    /// The distinct vertices of every chunk, chunk after chunk (its `dedup` is None).
    pub verts: Block,
    /// Where each chunk's distinct vertices start in `verts`, and the end of the last.
    pub starts: Vec<usize>,
    /// For each vertex of the block, the index of its copy among its chunk's vertices.
    pub index: Vec<u32>,
}

impl Dedup {
    /// Distinct vertices of the block's chunks, when they are at most three quarters of
    /// its vertices (otherwise the indices would cost more than they save).
    fn build(b: &Block) -> Option<Box<Dedup>> {
        use std::collections::HashMap;
        let n = b.pos.len();
        let independent = matches!(b.mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS);
        if !independent || n < 64 {
            return None;
        }
        // The attributes a covered replay can read: those set from the first vertex on
        // (`Block::covers`); the others are never read from the block.
        let whole = |first: usize| first == 0;
        let (col, nor, sec, fog, edge) = (
            whole(b.color.first),
            whole(b.normal.first),
            whole(b.secondary.first),
            whole(b.fog_coord.first),
            whole(b.edge.first),
        );
        let tex: [bool; crate::base::limits::MAX_UNITS] = std::array::from_fn(|u| whole(b.texcoord[u].first));
        if !col {
            // Not drawn in place (see `covers`).
            return None;
        }
        let mut key: Vec<u32> = Vec::with_capacity(40);
        let key_of = |i: usize, key: &mut Vec<u32>| {
            key.clear();
            key.extend(b.pos[i].iter().map(|v| v.to_bits()));
            key.extend(b.color.values[i].iter().map(|v| v.to_bits()));
            if nor {
                key.extend(b.normal.values[i].iter().map(|v| v.to_bits()));
            }
            for (u, &on) in tex.iter().enumerate() {
                if on {
                    key.extend(b.texcoord[u].values[i].iter().map(|v| v.to_bits()));
                }
            }
            if sec {
                key.extend(b.secondary.values[i].iter().map(|v| v.to_bits()));
            }
            if fog {
                key.push(b.fog_coord.values[i].to_bits());
            }
            if edge {
                key.push(b.edge.values[i] as u32);
            }
        };
        // The distinct vertices' block: the same tracks, empty, to be filled below.
        fn like<T: Copy>(t: &Track<T>, on: bool) -> Track<T> {
            Track { first: if on { 0 } else { usize::MAX }, values: Vec::new(), last: t.last }
        }
        let mut out = Block::empty(b.mode);
        out.color = like(&b.color, col);
        out.normal = like(&b.normal, nor);
        out.secondary = like(&b.secondary, sec);
        out.fog_coord = like(&b.fog_coord, fog);
        out.edge = like(&b.edge, edge);
        for (u, &on) in tex.iter().enumerate() {
            out.texcoord[u] = like(&b.texcoord[u], on);
        }
        let mut starts = vec![0];
        let mut index = Vec::with_capacity(n);
        // Chunk-local index of a distinct vertex by a 64-bit hash of its key; a hit is
        // confirmed against the key of that vertex (`firsts`: where it first occurs), and a
        // collision just keeps the vertex apart.
        let mut seen: HashMap<u64, u32> = HashMap::new();
        let mut firsts: Vec<usize> = Vec::new();
        let mut other: Vec<u32> = Vec::with_capacity(40);
        let hash = |key: &[u32]| {
            key.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &w| {
                (h.rotate_left(5) ^ w as u64).wrapping_mul(0x517c_c1b7_2722_0a95)
            })
        };
        for start in (0..n).step_by(crate::base::limits::EMIT_CHUNK) {
            seen.clear();
            firsts.clear();
            for i in start..(start + crate::base::limits::EMIT_CHUNK).min(n) {
                key_of(i, &mut key);
                let next = firsts.len() as u32;
                let k = *seen.entry(hash(&key)).or_insert(next);
                let k = if k == next {
                    k
                } else {
                    key_of(firsts[k as usize], &mut other);
                    if other == key {
                        k
                    } else {
                        next
                    }
                };
                if k == next {
                    firsts.push(i);
                    out.pos.push(b.pos[i]);
                    out.color.values.push(b.color.values[i]);
                    if nor {
                        out.normal.values.push(b.normal.values[i]);
                    }
                    for (u, &on) in tex.iter().enumerate() {
                        if on {
                            out.texcoord[u].values.push(b.texcoord[u].values[i]);
                        }
                    }
                    if sec {
                        out.secondary.values.push(b.secondary.values[i]);
                    }
                    if fog {
                        out.fog_coord.values.push(b.fog_coord.values[i]);
                    }
                    if edge {
                        out.edge.values.push(b.edge.values[i]);
                    }
                }
                index.push(k);
            }
            starts.push(out.pos.len());
        }
        if out.pos.len() * 4 > n * 3 {
            return None;
        }
        Some(Box::new(Dedup { verts: out, starts, index }))
    }

    /// Chunk `k`'s distinct vertices (as [`Block::verts`] with captures `c`) and indices.
    pub fn chunk(&self, k: usize, c: Captures) -> (crate::vertex::Verts<'_>, &[u32]) {
        let n = self.index.len();
        let r = k * crate::base::limits::EMIT_CHUNK..((k + 1) * crate::base::limits::EMIT_CHUNK).min(n);
        (self.verts.verts(self.starts[k]..self.starts[k + 1], c), &self.index[r])
    }
}

/// Which attributes glVertex records besides position and color (`Context::begin_capture`).
#[derive(Clone, Copy, Debug)]
pub struct Captures {
    pub fog_coord: bool,
    pub normal: bool,
    pub edge: bool,
    pub texcoord: [bool; crate::base::limits::MAX_UNITS],
    pub secondary: bool,
}

impl Block {
    /// Whether the block sets, before its first vertex, every attribute `c` records, and the
    /// color: then each has a value per vertex and [`Block::verts`] can stand for the batch.
    pub fn covers(&self, c: Captures) -> bool {
        self.color.first == 0
            && (!c.fog_coord || self.fog_coord.first == 0)
            && (!c.normal || self.normal.first == 0)
            && (!c.edge || self.edge.first == 0)
            && (0..self.texcoord.len()).all(|u| !c.texcoord[u] || self.texcoord[u].first == 0)
            && (!c.secondary || self.secondary.first == 0)
    }

    /// Vertices `r` as the batch would hold them with captures `c` (the block `covers` them).
    pub fn verts(&self, r: std::ops::Range<usize>, c: Captures) -> crate::vertex::Verts<'_> {
        fn pick<'a, T>(t: &'a Track<T>, on: bool, r: &std::ops::Range<usize>) -> &'a [T] {
            if on {
                &t.values[r.clone()]
            } else {
                &[]
            }
        }
        crate::vertex::Verts {
            pos: &self.pos[r.clone()],
            color: pick(&self.color, true, &r),
            fog_coord: pick(&self.fog_coord, c.fog_coord, &r),
            normal: pick(&self.normal, c.normal, &r),
            edge: pick(&self.edge, c.edge, &r),
            texcoord: std::array::from_fn(|u| pick(&self.texcoord[u], c.texcoord[u], &r)),
            secondary: pick(&self.secondary, c.secondary, &r),
        }
    }

    fn empty(mode: GLenum) -> Block {
        Block {
            mode,
            pos: Vec::new(),
            color: Track::new(),
            normal: Track::new(),
            texcoord: std::array::from_fn(|_| Track::new()),
            secondary: Track::new(),
            fog_coord: Track::new(),
            edge: Track::new(),
            dedup: None,
            whole: false,
        }
    }

    /// The block of one command that draws a whole primitive of `mode` from the attribute and
    /// vertex ops `ops` (see [`Block::whole`]).
    pub fn command(mode: GLenum, ops: &[Op]) -> Option<Block> {
        let mut b = Block::from_ops(mode, ops)?;
        b.whole = true;
        Some(b)
    }

    /// Build from the ops between glBegin and glEnd, if they are all attributes and vertices.
    fn from_ops(mode: GLenum, ops: &[Op]) -> Option<Block> {
        let mut b = Block::empty(mode);
        for op in ops {
            let n = b.pos.len();
            match *op {
                Op::Vertex(p) => {
                    b.pos.push(p);
                    b.color.on_vertex();
                    b.normal.on_vertex();
                    b.texcoord.iter_mut().for_each(Track::on_vertex);
                    b.secondary.on_vertex();
                    b.fog_coord.on_vertex();
                    b.edge.on_vertex();
                }
                Op::Attr(Attr::Color(v)) => b.color.set(v, n),
                Op::Attr(Attr::Normal(v)) => b.normal.set(v, n),
                Op::Attr(Attr::TexCoord(u, v)) => b.texcoord[u as usize].set(v, n),
                Op::Attr(Attr::Secondary(v)) => b.secondary.set(v, n),
                Op::Attr(Attr::FogCoord(v)) => b.fog_coord.set(v, n),
                Op::Attr(Attr::EdgeFlag(v)) => b.edge.set(v, n),
                _ => return None,
            }
        }
        b.dedup = Dedup::build(&b);
        Some(b)
    }
}

/// A display list.
#[derive(Default)]
pub struct DisplayList {
    pub ops: Vec<Op>,
}

/// The list namespace; contexts sharing lists share one of these. Names glGenLists reserved
/// and no list has filled yet are kept as ranges, so reserving a hundred million names costs
/// one entry, not one per name.
#[derive(Default)]
pub struct ListTable {
    /// Names with a compiled list.
    lists: BTreeMap<GLuint, Arc<DisplayList>>,
    /// Reserved names without a list: first -> last (inclusive), disjoint, not adjacent to
    /// each other's ends only by chance (ranges are not merged).
    reserved: BTreeMap<GLuint, GLuint>,
}

impl ListTable {
    /// The list of `name`, if one was compiled (a reserved name's list is empty).
    pub fn get(&self, name: GLuint) -> Option<Arc<DisplayList>> {
        self.lists.get(&name).cloned()
    }

    /// glIsList: the name has a list or was reserved by glGenLists (as in Mesa).
    pub fn is_list(&self, name: GLuint) -> bool {
        self.lists.contains_key(&name) || self.reserved_range(name).is_some()
    }

    /// glEndList: `name` now holds `list`.
    pub fn insert(&mut self, name: GLuint, list: Arc<DisplayList>) {
        self.unreserve(name, name);
        self.lists.insert(name, list);
    }

    /// The reserved range holding `name`.
    fn reserved_range(&self, name: GLuint) -> Option<(GLuint, GLuint)> {
        self.reserved.range(..=name).next_back().filter(|(_, &last)| last >= name).map(|(&f, &l)| (f, l))
    }

    /// Names first..=last are no longer reserved (the ranges are cut around them).
    fn unreserve(&mut self, first: GLuint, last: GLuint) {
        let overlapping: Vec<(GLuint, GLuint)> =
            self.reserved.range(..=last).rev().take_while(|(_, &l)| l >= first).map(|(&f, &l)| (f, l)).collect();
        for (f, l) in overlapping {
            self.reserved.remove(&f);
            if f < first {
                self.reserved.insert(f, first - 1);
            }
            if l > last {
                self.reserved.insert(last + 1, l);
            }
        }
    }

    /// glGenLists: `range` consecutive unused names (neither listed nor reserved), reserved
    /// (so glIsList is true for them, as in Mesa); 0 when there is no such run. As Mesa: the
    /// names after the largest used one, or when those run out the first free run from 1.
    pub fn gen(&mut self, range: u32) -> GLuint {
        if range == 0 {
            return 0;
        }
        let top = self.lists.keys().next_back().copied().max(self.reserved.values().next_back().copied()).unwrap_or(0);
        let start = if u64::from(top) + u64::from(range) <= u64::from(u32::MAX) {
            u64::from(top) + 1
        } else {
            // Used names in order (single lists and reserved ranges, merged): the first gap.
            let mut used: Vec<(u64, u64)> = self.lists.keys().map(|&k| (u64::from(k), u64::from(k))).collect();
            used.extend(self.reserved.iter().map(|(&f, &l)| (u64::from(f), u64::from(l))));
            used.sort_unstable();
            let mut start: u64 = 1;
            for (f, l) in used {
                if f >= start + u64::from(range) {
                    break;
                }
                if l >= start {
                    start = l + 1;
                }
            }
            start
        };
        let last = start + u64::from(range) - 1;
        if last > u64::from(u32::MAX) {
            return 0;
        }
        self.reserved.insert(start as GLuint, last as GLuint);
        start as GLuint
    }

    /// glDeleteLists: names without a list are ignored.
    pub fn delete(&mut self, first: GLuint, range: u32) {
        if range == 0 {
            return;
        }
        let last = u64::from(first) + u64::from(range) - 1;
        let last = last.min(u64::from(u32::MAX)) as u32;
        let names: Vec<GLuint> = self.lists.range(first..=last).map(|(&k, _)| k).collect();
        for n in names {
            self.lists.remove(&n);
        }
        self.unreserve(first, last);
    }
}

/// The list between glNewList and glEndList.
pub struct Compiling {
    pub name: GLuint,
    pub mode: GLenum,
    pub ops: Vec<Op>,
    /// Index of the Begin op of the open glBegin block, and whether it still holds only
    /// attributes and vertices.
    block: Option<(usize, bool)>,
}

/// Display-list state of a context.
pub struct ListState {
    pub table: Arc<Mutex<ListTable>>,
    pub compiling: Option<Compiling>,
    /// Lists being executed, for GL_MAX_LIST_NESTING.
    pub depth: u32,
}

impl Default for ListState {
    fn default() -> Self {
        ListState { table: Arc::new(Mutex::new(ListTable::default())), compiling: None, depth: 0 }
    }
}

impl ListState {
    /// The list table, usable even if a thread panicked while holding it (its data is a
    /// map of complete lists, consistent at every point a panic can occur).
    pub fn table(&self) -> std::sync::MutexGuard<'_, ListTable> {
        self.table.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// Store four floats with one 16-byte store. The glVertex after a glColor reads the current
/// color back at once, with one 16-byte load, which cannot be forwarded from the four 4-byte
/// stores a plain assignment compiled to and waits for them to reach the cache: measured,
/// that load was 47% of glVertex3f's own time in bench_smalltris (CPU -4% with this). A
/// load inside one store is always forwarded, whatever loads the compiler picks. (The same
/// for glNormal's three floats, as an 8-byte and a 4-byte store, moved the time into
/// glNormal3f itself and was dropped.)
#[inline(always)]
fn store4(dst: &mut [f32; 4], v: [f32; 4]) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE is part of x86-64; both pointers address four f32.
        unsafe { _mm_storeu_ps(dst.as_mut_ptr(), _mm_loadu_ps(v.as_ptr())) };
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        *dst = v;
    }
}

impl Context {
    /// Record `op` into the list being compiled. Returns true when the command must not be
    /// executed now (GL_COMPILE); false when no list is being compiled or it is
    /// GL_COMPILE_AND_EXECUTE.
    #[inline]
    pub fn record(&mut self, op: impl FnOnce() -> Op) -> bool {
        match self.lists.compiling.as_mut() {
            None => false,
            Some(l) => {
                l.push(op());
                l.mode == GL_COMPILE
            }
        }
    }

    /// [`Context::record`] for an op the caller executes itself: returns the op back unless
    /// the list is GL_COMPILE.
    #[inline]
    pub fn record_or_keep(&mut self, op: Op) -> Option<Op> {
        match self.lists.compiling.as_mut() {
            None => Some(op),
            Some(l) => {
                let keep = (l.mode != GL_COMPILE).then(|| op.clone());
                l.push(op);
                keep
            }
        }
    }

    /// An error found while compiling a command that is compiled with its data (the array
    /// commands): recorded, so that it is raised when the list executes (5.4).
    pub fn compiled_error(&mut self, e: GLenum) {
        if !self.record(|| Op::Call(Arc::new(move |c: &mut Context| c.set_error(e)))) {
            self.set_error(e)
        }
    }

    /// glNewList.
    pub fn new_list(&mut self, name: GLuint, mode: GLenum) {
        if name == 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.lists.compiling.is_some() || self.begin_mode.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.lists.compiling = Some(Compiling { name, mode, ops: Vec::new(), block: None });
    }

    /// glEndList: the list replaces any list of that name.
    pub fn end_list(&mut self) {
        if self.begin_mode.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let Some(l) = self.lists.compiling.take() else { return self.set_error(GL_INVALID_OPERATION) };
        let mut ops = l.ops;
        ops.shrink_to_fit();
        self.lists.table().insert(l.name, Arc::new(DisplayList { ops }));
    }

    /// glCallList.
    pub fn call_list(&mut self, name: GLuint) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(list) = self.lists.table().get(name) else { return };
        self.lists.depth += 1;
        for op in &list.ops {
            self.execute(op);
        }
        self.lists.depth -= 1;
    }

    fn execute(&mut self, op: &Op) {
        match op {
            Op::Call(f) => f(self),
            Op::Begin(mode) => self.begin(*mode),
            Op::End => self.end(),
            Op::Vertex(p) => self.emit_vertex(*p),
            Op::Attr(a) => self.set_attr(*a),
            Op::Block(b) => self.replay_block(b),
            Op::CallList(n) => self.call_list(*n),
            Op::CallLists(offsets) => {
                for &o in offsets {
                    self.call_list(self.state.get().list_base.wrapping_add(o));
                }
            }
        }
    }

    /// glBegin.
    pub fn begin(&mut self, mode: GLenum) {
        if self.begin_mode.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if mode > GL_POLYGON {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.batch.clear();
        self.material_runs.clear();
        self.begin_capture();
        // A draw synchronizes glMaterial against color material (`lighting::MaterialTrack`).
        self.sync_material();
        self.material_track.varying = false;
        self.begin_mode = Some(mode);
    }

    /// glEnd.
    pub fn end(&mut self) {
        match self.begin_mode.take() {
            None => self.set_error(GL_INVALID_OPERATION),
            Some(mode) => {
                self.end_primitive(mode);
                self.track_color_material();
            }
        }
    }

    /// A current-attribute command (2.7). Inlined into the entry points for the same reason
    /// as `emit_vertex`: the values stay in registers instead of being read back whole from
    /// narrower stores (measured: most of glColor3f's time).
    #[inline(always)]
    pub fn set_attr(&mut self, a: Attr) {
        match a {
            Attr::Color(v) => {
                store4(&mut self.current_mut().color, v);
                if self.state.get().caps.get(GL_COLOR_MATERIAL)
                    && (self.begin_mode.is_none() || self.material_track.kept != [0, 0])
                {
                    self.track_color_material();
                }
            }
            Attr::Normal(v) => self.current_mut().normal = v,
            Attr::TexCoord(u, v) => store4(&mut self.current_mut().texcoord[u as usize], v),
            Attr::Secondary(v) => store4(&mut self.current_mut().secondary_color, v),
            Attr::FogCoord(v) => self.current_mut().fog_coord = v,
            Attr::EdgeFlag(v) => self.current_mut().edge_flag = v,
        }
    }

    /// Run a compiled block: the batch is filled from its arrays, with the same chunking of
    /// independent primitives as glVertex, so the image equals the commands issued directly.
    fn replay_block(&mut self, b: &Arc<Block>) {
        if self.begin_mode.is_some() && b.whole {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if self.begin_mode.is_some() {
            // Inside an outer glBegin (a list called between glBegin and glEnd): glBegin is an
            // error there and the vertices join the outer primitive; replay command by command.
            self.set_error(GL_INVALID_OPERATION);
            for i in 0..b.pos.len() {
                self.set_block_attrs(b, Some(i));
                self.emit_vertex(b.pos[i]);
            }
            self.set_block_attrs(b, None);
            return self.end();
        }
        self.begin(b.mode);
        if b.color.last.is_some() {
            self.material_track.varying = true;
        }
        let n = b.pos.len();
        let chunk = match b.mode {
            GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS => crate::base::limits::EMIT_CHUNK,
            _ => n.max(1),
        };
        if self.render.mode == GL_RENDER && b.covers(self.captures()) {
            // Every attribute the vertex stage reads is in the block for every vertex: the
            // chunks are drawn from the block itself, as the batch would hold them.
            for (k, start) in (0..n).step_by(chunk).enumerate() {
                let part = match &b.dedup {
                    Some(_) => super::BlockPart::Chunk(k),
                    None => super::BlockPart::Range(start..(start + chunk).min(n)),
                };
                self.draw_block(b.mode, b.clone(), part);
            }
            self.set_block_attrs(b, None);
            return self.end();
        }
        let mut start = 0;
        while start < n {
            let end = (start + chunk).min(n);
            let st = self.state.get();
            let bt = &mut self.batch;
            bt.pos.extend_from_slice(&b.pos[start..end]);
            b.color.fill(&mut bt.color, st.current.color, start..end);
            if self.capture_fog_coord {
                b.fog_coord.fill(&mut bt.fog_coord, st.current.fog_coord, start..end);
            }
            if self.capture_normal {
                b.normal.fill(&mut bt.normal, st.current.normal, start..end);
            }
            if self.capture_edge_flag {
                b.edge.fill(&mut bt.edge, st.current.edge_flag, start..end);
            }
            for (u, &on) in self.capture_texcoord.iter().enumerate() {
                if on {
                    b.texcoord[u].fill(&mut bt.texcoord[u], st.current.texcoord[u], start..end);
                }
            }
            if self.capture_secondary {
                b.secondary.fill(&mut bt.secondary, st.current.secondary_color, start..end);
            }
            if end - start == chunk && end < n {
                self.end_primitive(b.mode);
            }
            start = end;
        }
        self.set_block_attrs(b, None);
        self.end();
    }

    /// Make current the attributes a block sets by vertex `i`, or (None) those it leaves.
    fn set_block_attrs(&mut self, b: &Block, i: Option<usize>) {
        fn pick<T: Copy>(t: &Track<T>, i: Option<usize>) -> Option<T> {
            match i {
                Some(i) => t.at(i),
                None => t.last,
            }
        }
        let mut attrs = Vec::with_capacity(6);
        attrs.extend(pick(&b.color, i).map(Attr::Color));
        attrs.extend(pick(&b.normal, i).map(Attr::Normal));
        for (u, t) in b.texcoord.iter().enumerate() {
            attrs.extend(pick(t, i).map(|v| Attr::TexCoord(u as u8, v)));
        }
        attrs.extend(pick(&b.secondary, i).map(Attr::Secondary));
        attrs.extend(pick(&b.fog_coord, i).map(Attr::FogCoord));
        attrs.extend(pick(&b.edge, i).map(Attr::EdgeFlag));
        for a in attrs {
            self.set_attr(a);
        }
    }
}

impl Compiling {
    fn push(&mut self, op: Op) {
        match op {
            Op::Begin(_) => self.block = Some((self.ops.len(), true)),
            Op::Vertex(_) | Op::Attr(_) => {}
            Op::End => {
                if let Some((s, true)) = self.block {
                    let Op::Begin(mode) = self.ops[s] else { unreachable!("block starts at a Begin") };
                    if let Some(b) = Block::from_ops(mode, &self.ops[s + 1..]) {
                        self.ops.truncate(s);
                        self.ops.push(Op::Block(Arc::new(b)));
                        self.block = None;
                        return;
                    }
                }
                self.block = None;
            }
            _ => {
                if let Some((_, pure)) = self.block.as_mut() {
                    *pure = false;
                }
            }
        }
        self.ops.push(op);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A block from glColor/glTexCoord/glVertex per vertex of `verts` (position, color).
    fn block(mode: GLenum, verts: &[([f32; 4], [f32; 4])]) -> Block {
        let mut ops = Vec::new();
        for &(p, c) in verts {
            ops.push(Op::Attr(Attr::Color(c)));
            ops.push(Op::Attr(Attr::TexCoord(1, [p[0], 0.0, 0.0, 1.0])));
            ops.push(Op::Vertex(p));
        }
        Block::from_ops(mode, &ops).expect("attributes and vertices only")
    }

    #[test]
    fn dedup_gives_back_every_vertex() {
        // A 40 x 40 grid as triangles (each grid vertex sent up to six times, over several
        // chunks), with a few vertices repeated at the same position in another color, and
        // a -0.0 beside a 0.0 (other bits: kept apart).
        let mut verts = Vec::new();
        for j in 0..39 {
            for i in 0..39 {
                for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
                    let (x, y) = ((i + di) as f32, (j + dj) as f32);
                    let x = if x == 0.0 && j % 2 == 1 { -0.0 } else { x };
                    let red = if (i + j) % 5 == 0 { 1.0 } else { 0.0 };
                    verts.push(([x, y, 0.5, 1.0], [red, x / 40.0, y / 40.0, 1.0]));
                }
            }
        }
        let b = block(GL_TRIANGLES, &verts);
        let d = b.dedup.as_ref().expect("a mesh of repeated vertices is deduplicated");
        let n = verts.len();
        let chunks = n.div_ceil(crate::base::limits::EMIT_CHUNK);
        assert_eq!((d.starts.len(), d.index.len()), (chunks + 1, n));
        assert!(d.verts.pos.len() * 2 < n, "{} distinct of {n}", d.verts.pos.len());
        for (i, &(p, c)) in verts.iter().enumerate() {
            let k = i / crate::base::limits::EMIT_CHUNK;
            let at = d.starts[k] + d.index[i] as usize;
            assert!(at < d.starts[k + 1]);
            let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&d.verts.pos[at]), bits(&p), "vertex {i}");
            assert_eq!(bits(&d.verts.color.values[at]), bits(&c), "vertex {i}");
            assert_eq!(d.verts.texcoord[1].values[at][0].to_bits(), p[0].to_bits(), "vertex {i}");
        }
        // Each chunk's vertices are distinct.
        for k in 0..chunks {
            let mut seen = std::collections::HashSet::new();
            for at in d.starts[k]..d.starts[k + 1] {
                let key = (d.verts.pos[at].map(f32::to_bits), d.verts.color.values[at].map(f32::to_bits));
                assert!(seen.insert(key), "chunk {k} repeats a vertex");
            }
        }
        // Strips share vertices already; distinct vertices gain nothing.
        assert!(block(GL_TRIANGLE_STRIP, &verts).dedup.is_none());
        let distinct: Vec<_> = (0..300).map(|i| ([i as f32, 0.0, 0.0, 1.0], [0.0; 4])).collect();
        assert!(block(GL_TRIANGLES, &distinct).dedup.is_none());
    }

    #[test]
    fn gen_lists_finds_free_runs() {
        let mut t = ListTable::default();
        assert_eq!(t.gen(3), 1);
        assert_eq!(t.gen(2), 4);
        t.delete(2, 1);
        assert!(t.is_list(1) && !t.is_list(2) && t.is_list(3) && t.is_list(5) && !t.is_list(6));
        // After the largest used name, as Mesa.
        assert_eq!(t.gen(1), 6);
        t.insert(2, Arc::default());
        assert!(t.is_list(2));
        t.delete(1, u32::MAX);
        assert!(t.lists.is_empty() && t.reserved.is_empty());
        // With the top name taken, the first free run from 1.
        t.insert(u32::MAX, Arc::default());
        assert_eq!(t.gen(1), 1);
        assert_eq!(t.gen(3), 2);
        t.delete(3, 1);
        assert_eq!(t.gen(1), 3);
        assert_eq!(t.gen(u32::MAX), 0);
        // A hundred million names are one range.
        let mut t = ListTable::default();
        assert_eq!(t.gen(100_000_000), 1);
        assert_eq!(t.reserved.len(), 1);
        assert!(t.is_list(100_000_000) && !t.is_list(100_000_001));
        t.insert(50, Arc::default());
        assert_eq!(t.reserved.len(), 2);
        assert!(t.is_list(49) && t.is_list(50) && t.is_list(51));
    }

    #[test]
    fn track_fill_splits_at_first() {
        let mut t: Track<f32> = Track::new();
        // Vertex 0 before the attribute is set, vertices 1 and 2 after.
        t.on_vertex();
        t.set(5.0, 1);
        t.on_vertex();
        t.set(6.0, 2);
        t.on_vertex();
        let mut v = Vec::new();
        t.fill(&mut v, 9.0, 0..3);
        assert_eq!(v, [9.0, 5.0, 6.0]);
        v.clear();
        t.fill(&mut v, 9.0, 2..3);
        assert_eq!(v, [6.0]);
        v.clear();
        t.fill(&mut v, 9.0, 0..1);
        assert_eq!(v, [9.0]);
        assert_eq!(t.at(0), None);
        assert_eq!(t.at(2), Some(6.0));
    }
}
