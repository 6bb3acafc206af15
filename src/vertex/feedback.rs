//! The vertex stage in selection and feedback modes (5.2, 5.3): the batch is transformed,
//! lit (feedback with colors only), assembled, clipped against the view volume and the user
//! planes, mapped to window coordinates and culled; the surviving primitives are handed to
//! a callback instead of being set up and binned, so nothing is rasterized.
//!
//! Unlike the drawing path, x and y are clipped against the view volume itself (not a guard
//! band) and the arithmetic after the clip-space transform is f64, except window z (f32, as
//! drawn and as Mesa computes it).
//!
//! Polygons are reported as Mesa reports them (5.3 lets an implementation that draws
//! polygons as triangles feed those back): every quad, quad strip cell and polygon as its
//! triangles, each triangle clipped on its own and a clipped one as the fan of its clipped
//! polygon, with each triangle's vertices in Mesa's order (the provoking vertex last):
//! quads (0,1,3), (1,2,3); quad strip cells (2q+2, 2q, 2q+3), (2q, 2q+1, 2q+3), or as triangle
//! strips for glEvalMesh2's meshes; polygons (i, i+1, 0); a clipped triangle's polygon
//! p_0..p_n-1 as (p_i, p_i+1, p_0).

use super::assemble::{self, Prim};
use super::clip::{code_user, ClipBuf, ClipPlanes, CODE_BAD};
use super::lighting::LightingParams;
use super::texgen::TexGenParams;
use super::Batch;
use crate::gl::*;
use glam::{Mat4, Vec4};

/// What the feedback/selection stage needs from GL state.
#[derive(Clone, Copy, Debug)]
pub struct FeedbackParams {
    pub mvp: Mat4,
    pub modelview: Mat4,
    /// Viewport mapping: x_w = x_ndc * sx + ox, and so on for y and z.
    pub sx: f64,
    pub ox: f64,
    pub sy: f64,
    pub oy: f64,
    pub sz: f64,
    pub oz: f64,
    pub user_planes: [Option<Vec4>; 6],
    pub cull: Option<GLenum>,
    pub front_ccw: bool,
    pub flat: bool,
    /// Colors are wanted (feedback types with color).
    pub colors: bool,
    /// Texture coordinates of unit 0 are wanted: its texture matrix and coordinate
    /// generation.
    pub tex: Option<(Mat4, Option<TexGenParams>)>,
    /// The quad strips are glEvalMesh2's (`assemble::Split::mesh`).
    pub mesh: bool,
}

/// A vertex after clipping: window x, y, z and clip w; the primary color and the unit-0
/// texture coordinates when asked for.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FbVertex {
    pub win: [f64; 4],
    pub color: [f32; 4],
    pub tex: [f32; 4],
}

/// A primitive that survived clipping and culling.
#[derive(Debug)]
pub enum FbPrim<'a> {
    Point(&'a FbVertex),
    /// The segment's ends, and whether the line stipple restarts at it (LINE_RESET_TOKEN).
    Line(&'a FbVertex, &'a FbVertex, bool),
    /// The clipped polygon's vertices, whether the edge starting at each is a boundary edge
    /// (edge flags), and whether it is front-facing.
    Polygon(&'a [FbVertex], &'a [bool], bool),
}

/// Per-draw scratch of the feedback stage.
#[derive(Default)]
pub struct FeedbackScratch {
    clip: Vec<[f32; 4]>,
    code: Vec<u16>,
    var: Vec<f32>,
    prims: Vec<Prim>,
    clipper: ClipBuf,
    verts: Vec<FbVertex>,
    flags: Vec<bool>,
}

/// Varying layout: front color, back color (two-sided lighting), texture coordinates, then
/// the user-plane distances.
#[derive(Clone, Copy)]
struct Layout {
    back: Option<usize>,
    tex: Option<usize>,
    stride: usize,
}

/// Run `mode` over the batch (over `batch[elements[k]]` when given) and report every
/// primitive that survives clipping and culling to `out`.
pub fn run(
    mode: GLenum,
    batch: &Batch,
    elements: Option<&[u32]>,
    p: &FeedbackParams,
    light: Option<&LightingParams>,
    s: &mut FeedbackScratch,
    out: &mut dyn FnMut(FbPrim),
) {
    let n = batch.len();
    if n == 0 {
        return;
    }
    let two_side = p.colors && light.is_some_and(|l| l.state.two_side);
    let ncol = if p.colors { 4 } else { 0 };
    let back = two_side.then_some(ncol);
    let tex_off = ncol + if two_side { 4 } else { 0 };
    let tex = p.tex.is_some().then_some(tex_off);
    let nuser = p.user_planes.iter().flatten().count();
    let user_off = tex_off + if tex.is_some() { 4 } else { 0 };
    let lay = Layout { back, tex, stride: user_off + nuser };
    let planes = ClipPlanes {
        planes: [
            [0.0, 0.0, 1.0, 1.0],
            [0.0, 0.0, -1.0, 1.0],
            [1.0, 0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, 1.0],
            [0.0, -1.0, 0.0, 1.0],
        ],
        user_off,
        user_count: nuser,
    };
    s.clip.clear();
    s.code.clear();
    s.var.clear();
    for (i, &o) in batch.pos.iter().enumerate() {
        let ov = Vec4::from_array(o);
        let c = (p.mvp * ov).to_array();
        let mut code = planes.code(c);
        if p.colors {
            match light {
                Some(l) => {
                    let nrm = batch.normal.get(i).copied().unwrap_or([0.0, 0.0, 1.0]);
                    let (f, b) = l.light_vertex(i, o, nrm, batch.color[i], two_side);
                    s.var.extend_from_slice(&f[..4]);
                    if two_side {
                        s.var.extend_from_slice(&b[..4]);
                    }
                }
                None => s.var.extend_from_slice(&batch.color[i].map(|c| c.max(0.0).min(1.0))),
            }
        }
        if let Some((tm, g)) = &p.tex {
            let mut t = batch.texcoord[0].get(i).copied().unwrap_or([0.0, 0.0, 0.0, 1.0]);
            if let Some(g) = g {
                t = g.apply(t, o, batch.normal.get(i).copied().unwrap_or([0.0, 0.0, 1.0]));
            }
            s.var.extend_from_slice(&(*tm * Vec4::from_array(t)).to_array());
        }
        if nuser > 0 {
            let eye = p.modelview * ov;
            for (k, pl) in p.user_planes.iter().flatten().enumerate() {
                let d = pl.dot(eye);
                if !(d >= 0.0) {
                    code |= code_user(k);
                }
                s.var.push(d);
            }
        }
        s.clip.push(c);
        s.code.push(code);
    }
    let count = elements.map_or(n, |e| e.len());
    let edge = |v: usize| batch.edge.get(v).copied().unwrap_or(true);
    s.prims.clear();
    // Mesa's feedback splits every quad along 1-3 (its clipping path).
    assemble::assemble(mode, count, assemble::Split { quads_13: true, mesh: p.mesh }, &mut s.prims);
    let prims = std::mem::take(&mut s.prims);
    // A plain quad strip's cells come as (a, b, c), (a, c, d); Mesa reports (d, a, c) first.
    let pairs = mode == GL_QUAD_STRIP && !p.mesh;
    let mut k = 0;
    while k < prims.len() {
        let (first, rot) = if pairs && k + 1 < prims.len() { (k + 1, 2) } else { (k, 0) };
        // GL_POLYGON's fan triangles (0, i, i+1) go as Mesa's (i, i+1, 0).
        let rot = if mode == GL_POLYGON { 1 } else { rot };
        let mut todo = [(first, rot), (k, 0)];
        let n_todo = if first != k { 2 } else { 1 };
        for (j, r) in &mut todo[..n_todo] {
            let mut pr = prims[*j];
            if let Some(e) = elements {
                pr.remap(e);
            }
            match pr {
                Prim::Point { v } => {
                    if s.code[v] == 0 {
                        let fv = fb_vertex(s.clip[v], &s.var[v * lay.stride..(v + 1) * lay.stride], lay, false, p);
                        out(FbPrim::Point(&fv));
                    }
                }
                Prim::Line { v, provoking, restart } => line(s, v, provoking, restart, lay, &planes, p, out),
                Prim::Tri { v, provoking, edges, flags, .. } => {
                    let b = |e: usize| edges & (1 << e) != 0 && (!flags || edge(v[e]));
                    let at = |i: usize| (i + *r) % 3;
                    let tv = [v[at(0)], v[at(1)], v[at(2)]];
                    let boundary = [b(at(0)), b(at(1)), b(at(2))];
                    triangle(s, &tv, &boundary, provoking, lay, &planes, p, out);
                }
            }
        }
        k += n_todo;
    }
    s.prims = prims;
}

/// A vertex in window coordinates with its varyings (the back color when `back_face`).
fn fb_vertex(c: [f32; 4], var: &[f32], lay: Layout, back_face: bool, p: &FeedbackParams) -> FbVertex {
    let w = c[3] as f64;
    let win = [c[0] as f64 / w * p.sx + p.ox, c[1] as f64 / w * p.sy + p.oy, window_z(c, p), w];
    let mut v = FbVertex { win, color: [0.0; 4], tex: [0.0; 4] };
    if p.colors {
        let off = if back_face { lay.back.unwrap_or(0) } else { 0 };
        v.color.copy_from_slice(&var[off..off + 4]);
    }
    if let Some(t) = lay.tex {
        v.tex.copy_from_slice(&var[t..t + 4]);
    }
    v
}

/// Window z of clip position `c` in f32 with the drawing path's operations (`vertex::window`),
/// which are Mesa's: selection's hit depths then take Mesa's values (5.2's scaling of them
/// needs all 32 bits, which f32 rounding decides, see `context::select`).
fn window_z(c: [f32; 4], p: &FeedbackParams) -> f64 {
    let inv_w = 1.0 / c[3];
    ((c[2] * inv_w) * p.sz as f32 + p.oz as f32).clamp(0.0, 1.0) as f64
}

#[allow(clippy::too_many_arguments)]
fn line(
    s: &mut FeedbackScratch,
    v: [usize; 2],
    provoking: usize,
    restart: bool,
    lay: Layout,
    planes: &ClipPlanes,
    p: &FeedbackParams,
    out: &mut dyn FnMut(FbPrim),
) {
    let (c0, c1) = (s.code[v[0]], s.code[v[1]]);
    if (c0 | c1) & CODE_BAD != 0 || c0 & c1 != 0 {
        return;
    }
    let st = lay.stride;
    let mut ends = if c0 | c1 == 0 {
        v.map(|i| fb_vertex(s.clip[i], &s.var[i * st..(i + 1) * st], lay, false, p))
    } else {
        let c = &mut s.clipper;
        c.start(st, &[(s.clip[v[0]], &s.var[v[0] * st..]), (s.clip[v[1]], &s.var[v[1] * st..])]);
        let idx = c.clip(planes, c0 | c1, false).to_vec();
        if idx.len() != 2 {
            return;
        }
        [idx[0], idx[1]].map(|i| fb_vertex(c.pos[i as usize], c.var(i as usize), lay, false, p))
    };
    if p.flat && p.colors {
        let pc = fb_vertex(s.clip[provoking], &s.var[provoking * st..(provoking + 1) * st], lay, false, p).color;
        ends[0].color = pc;
        ends[1].color = pc;
    }
    out(FbPrim::Line(&ends[0], &ends[1], restart));
}

/// Clip, map and cull one triangle of batch vertices `v`; report it, or the fan of its
/// clipped polygon.
#[allow(clippy::too_many_arguments)]
fn triangle(
    s: &mut FeedbackScratch,
    v: &[usize],
    boundary: &[bool],
    provoking: usize,
    lay: Layout,
    planes: &ClipPlanes,
    p: &FeedbackParams,
    out: &mut dyn FnMut(FbPrim),
) {
    let or = v.iter().fold(0u16, |a, &i| a | s.code[i]);
    let and = v.iter().fold(!0u16, |a, &i| a & s.code[i]);
    if or & CODE_BAD != 0 || and != 0 {
        return;
    }
    let st = lay.stride;
    s.flags.clear();
    // Window positions first (for the facing), varyings once the face is known.
    let mut pos: Vec<([f32; 4], usize)> = Vec::with_capacity(v.len());
    if or == 0 {
        pos.extend(v.iter().map(|&i| (s.clip[i], i)));
        s.flags.extend_from_slice(boundary);
    } else {
        let c = &mut s.clipper;
        let verts: Vec<([f32; 4], &[f32])> = v.iter().map(|&i| (s.clip[i], &s.var[i * st..])).collect();
        c.start(st, &verts);
        c.set_edge_flags(boundary);
        let idx = c.clip(planes, or, true).to_vec();
        if idx.len() < 3 {
            return;
        }
        s.flags.extend_from_slice(c.edge_flags());
        pos.extend(idx.iter().map(|&i| (c.pos[i as usize], i as usize)));
    }
    let win: Vec<[f64; 2]> = pos
        .iter()
        .map(|(c, _)| {
            let w = c[3] as f64;
            [c[0] as f64 / w * p.sx + p.ox, c[1] as f64 / w * p.sy + p.oy]
        })
        .collect();
    let mut area = 0.0;
    for k in 0..win.len() {
        let (a, b) = (win[k], win[(k + 1) % win.len()]);
        area += a[0] * b[1] - b[0] * a[1];
    }
    let front = (area > 0.0) == p.front_ccw;
    if let Some(cull) = p.cull {
        // Zero-area polygons have no facing; with culling on they are dropped, as in Mesa.
        if area == 0.0 || cull == GL_FRONT_AND_BACK || (cull == GL_FRONT) == front {
            return;
        }
    }
    let back_face = !front && lay.back.is_some();
    s.verts.clear();
    for (c, i) in &pos {
        let var = if or == 0 { &s.var[i * st..(i + 1) * st] } else { s.clipper.var(*i) };
        s.verts.push(fb_vertex(*c, var, lay, back_face, p));
    }
    if p.flat && p.colors {
        let pc = fb_vertex(s.clip[provoking], &s.var[provoking * st..(provoking + 1) * st], lay, back_face, p).color;
        for fv in &mut s.verts {
            fv.color = pc;
        }
    }
    if or == 0 {
        return out(FbPrim::Polygon(&s.verts, &s.flags, front));
    }
    // The clipped polygon as Mesa's clipper emits it: (p_i, p_i+1, p_0), whose edges are the
    // polygon's edge i, and its last and first edges for the last and first triangles.
    let m = s.verts.len();
    for i in 1..m - 1 {
        let tri = [s.verts[i], s.verts[i + 1], s.verts[0]];
        let flags = [s.flags[i], i + 1 == m - 1 && s.flags[m - 1], i == 1 && s.flags[0]];
        out(FbPrim::Polygon(&tri, &flags, front));
    }
}
