//! The vertex stage: vertices collected between glBegin and glEnd ([`Batch`]) are
//! transformed as a batch, assembled into primitives ([`assemble`]), clipped in homogeneous
//! space ([`clip`]), divided, mapped to the viewport and handed to primitive setup.

pub mod assemble;
pub mod clip;

use crate::gl::*;
use crate::raster::setup::{self, WinVert};
use crate::raster::{to_fixed, Rect, Renderer};
use assemble::Prim as AsmPrim;
use clip::{ClipBuf, ClipPlanes, CODE_BAD};
use glam::{Mat4, Vec4};

/// Varyings carried per vertex: the primary color RGBA, then the fog varying when fog is on.
/// Flat shading applies to the colors (`FLAT_VARS`) only.
pub const MAX_VAR: usize = 8;
/// Leading varyings that flat shading replaces by the provoking vertex's.
pub const FLAT_VARS: usize = 4;

/// Vertices of the current glBegin/glEnd, with the attributes current at each glVertex.
#[derive(Default)]
pub struct Batch {
    pub pos: Vec<[f32; 4]>,
    pub color: Vec<[f32; 4]>,
    /// glFogCoord values, captured only while fog takes its coordinate from them.
    pub fog_coord: Vec<f32>,
}

impl Batch {
    pub fn clear(&mut self) {
        self.pos.clear();
        self.color.clear();
        self.fog_coord.clear();
    }
    pub fn len(&self) -> usize {
        self.pos.len()
    }
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
}

/// Everything the vertex stage needs from GL state for one draw.
#[derive(Clone, Copy, Debug)]
pub struct VertexParams {
    pub mvp: Mat4,
    /// Viewport mapping x_w = x_ndc*sx + ox, y_w = y_ndc*sy + oy, z_w = z_ndc*sz + oz.
    pub sx: f32,
    pub ox: f32,
    pub sy: f32,
    pub oy: f32,
    pub sz: f32,
    pub oz: f32,
    /// The viewport within the framebuffer: the reference rectangle of attribute planes.
    pub view_rect: Rect,
    /// Pixels a primitive may touch: `view_rect` within the scissor box.
    pub clip_rect: Rect,
    /// The fog varying, when fog is enabled.
    pub fog: Option<FogVarying>,
    /// Modelview matrix (for eye-space fog distance).
    pub modelview: Mat4,
    /// Faces to discard: None, or GL_FRONT / GL_BACK / GL_FRONT_AND_BACK.
    pub cull: Option<GLenum>,
    pub front_ccw: bool,
    pub flat: bool,
    /// Index of the fragment-state snapshot.
    pub state: u32,
}

/// What the fog varying carries (3.10).
#[derive(Clone, Copy, Debug)]
pub enum FogVarying {
    /// |z_eye| of each vertex, fog factor computed per fragment.
    Distance,
    /// The glFogCoord value, fog factor computed per fragment.
    Coord,
    /// The fog factor computed per vertex from |z_eye| (GL_FOG_HINT GL_FASTEST).
    VertexFactor(crate::fragment::fog::FogParams),
    /// The fog factor computed per vertex from glFogCoord (GL_FASTEST).
    VertexFactorCoord(crate::fragment::fog::FogParams),
}

/// Per-draw scratch reused across draws (no allocation per primitive).
#[derive(Default)]
pub struct Scratch {
    clip: Vec<[f32; 4]>,
    code: Vec<u8>,
    win: Vec<Win>,
    var: Vec<f32>,
    prims: Vec<AsmPrim>,
    clipper: ClipBuf,
}

/// Run the vertex stage for `mode` over the batch and bin the resulting primitives.
pub fn draw(mode: GLenum, batch: &Batch, p: &VertexParams, s: &mut Scratch, r: &mut Renderer) {
    let n = batch.len();
    if n == 0 {
        return;
    }
    let planes = ClipPlanes::new(p.sx, p.ox, p.sy, p.oy);
    // Transform and classify.
    s.clip.clear();
    s.code.clear();
    s.win.clear();
    s.var.clear();
    let nvar = FLAT_VARS + p.fog.is_some() as usize;
    let mut any_outside = false;
    for (i, &o) in batch.pos.iter().enumerate() {
        let ov = Vec4::from_array(o);
        let c = (p.mvp * ov).to_array();
        let w = c[3];
        any_outside |= !(c[0].abs() <= w && c[1].abs() <= w && c[2].abs() <= w);
        let code = planes.code(c);
        s.clip.push(c);
        s.code.push(code);
        s.win.push(if code == 0 { window(c, p) } else { Win::default() });
        s.var.extend_from_slice(&batch.color[i]);
        if let Some(fog) = p.fog {
            // 3.10: the eye-space distance may be approximated by |z_eye|, as Mesa does.
            let dist = || p.modelview.row(2).dot(ov).abs();
            let coord = || batch.fog_coord.get(i).copied().unwrap_or(0.0);
            s.var.push(match fog {
                FogVarying::Distance => dist(),
                FogVarying::Coord => coord(),
                FogVarying::VertexFactor(fp) => fp.factor(dist()),
                FogVarying::VertexFactorCoord(fp) => fp.factor(coord()),
            });
        }
    }
    s.prims.clear();
    assemble::assemble(mode, n, any_outside, &mut s.prims);
    let depth_max = r.fb.depth.as_ref().map_or(1.0, |d| d.max_value() as f64);
    let (view_rect, clip_rect) = (p.view_rect, p.clip_rect);
    for k in 0..s.prims.len() {
        let prim = s.prims[k];
        match prim {
            AsmPrim::Tri { v, provoking } => {
                let codes = [s.code[v[0]], s.code[v[1]], s.code[v[2]]];
                let or = codes[0] | codes[1] | codes[2];
                if or & CODE_BAD != 0 || codes[0] & codes[1] & codes[2] != 0 {
                    continue;
                }
                let flat = if p.flat { Some(provoking) } else { None };
                if or == 0 {
                    let verts = [0, 1, 2].map(|j| s.win[v[j]].vert(&s.var[v[j] * nvar..(v[j] + 1) * nvar]));
                    let area = (verts[1].xf - verts[0].xf) * (verts[2].yf - verts[0].yf)
                        - (verts[2].xf - verts[0].xf) * (verts[1].yf - verts[0].yf);
                    if culled(area as f64, p) {
                        continue;
                    }
                    let fl = flat.map(|f| &s.var[f * nvar..f * nvar + FLAT_VARS]);
                    let st = p.state;
                    let tri = [&verts[0], &verts[1], &verts[2]];
                    if let Some(pr) = setup::triangle(tri, fl, view_rect, clip_rect, depth_max, st, r.planes_mut()) {
                        r.add_prim(pr);
                    }
                } else {
                    clip_triangle(s, v, nvar, flat, or, &planes, p, depth_max, r);
                }
            }
            AsmPrim::Line { v, provoking } => {
                let codes = [s.code[v[0]], s.code[v[1]]];
                let or = codes[0] | codes[1];
                if or & CODE_BAD != 0 || codes[0] & codes[1] != 0 {
                    continue;
                }
                let flat_var: Option<[f32; FLAT_VARS]> = if p.flat {
                    let mut a = [0f32; FLAT_VARS];
                    a.copy_from_slice(&s.var[provoking * nvar..provoking * nvar + FLAT_VARS]);
                    Some(a)
                } else {
                    None
                };
                let (ends, vars): ([Win; 2], [[f32; MAX_VAR]; 2]) = if or == 0 {
                    let mut vars = [[0f32; MAX_VAR]; 2];
                    for j in 0..2 {
                        vars[j][..nvar].copy_from_slice(&s.var[v[j] * nvar..(v[j] + 1) * nvar]);
                    }
                    ([s.win[v[0]], s.win[v[1]]], vars)
                } else {
                    let c = &mut s.clipper;
                    c.start(nvar, &[(s.clip[v[0]], &s.var[v[0] * nvar..]), (s.clip[v[1]], &s.var[v[1] * nvar..])]);
                    let idx: Vec<u16> = c.clip(&planes, or, false).to_vec();
                    if idx.len() != 2 {
                        continue;
                    }
                    let mut vars = [[0f32; MAX_VAR]; 2];
                    for j in 0..2 {
                        vars[j][..nvar].copy_from_slice(c.var(idx[j] as usize));
                    }
                    ([window(c.pos[idx[0] as usize], p), window(c.pos[idx[1] as usize], p)], vars)
                };
                let verts = [0, 1].map(|j| ends[j].vert(&vars[j][..nvar]));
                if let Some(pr) = setup::line(
                    [&verts[0], &verts[1]],
                    flat_var.as_ref().map(|a| &a[..]),
                    view_rect,
                    clip_rect,
                    depth_max,
                    p.state,
                    r.planes_mut(),
                ) {
                    r.add_prim(pr);
                }
            }
            AsmPrim::Point { v } => {
                // 2.12: a point is drawn only if it lies inside the view volume.
                let c = s.clip[v];
                let inside =
                    c[0] >= -c[3] && c[0] <= c[3] && c[1] >= -c[3] && c[1] <= c[3] && c[2] >= -c[3] && c[2] <= c[3];
                if !inside || s.code[v] != 0 {
                    continue;
                }
                let vert = s.win[v].vert(&s.var[v * nvar..(v + 1) * nvar]);
                if let Some(pr) = setup::point(&vert, clip_rect, depth_max, p.state, r.planes_mut()) {
                    r.add_prim(pr);
                }
            }
        }
    }
}

/// A vertex in window space.
#[derive(Clone, Copy, Debug, Default)]
struct Win {
    xf: i64,
    yf: i64,
    x: f32,
    y: f32,
    z: f32,
    inv_w: f32,
}

impl Win {
    fn vert<'a>(&self, var: &'a [f32]) -> WinVert<'a> {
        WinVert { xf: self.xf, yf: self.yf, x: self.x, y: self.y, z: self.z, inv_w: self.inv_w, var }
    }
}

/// Divide and map to the viewport (2.11.1), then snap.
#[inline]
fn window(c: [f32; 4], p: &VertexParams) -> Win {
    let inv_w = 1.0 / c[3];
    let x = (c[0] * inv_w) * p.sx + p.ox;
    let y = (c[1] * inv_w) * p.sy + p.oy;
    let z = ((c[2] * inv_w) * p.sz + p.oz).clamp(0.0, 1.0);
    Win { xf: to_fixed(x), yf: to_fixed(y), x, y, z, inv_w }
}

/// Face culling (2.14.1 / 3.5.1): the sign of the window-space area decides facing.
fn culled(area: f64, p: &VertexParams) -> bool {
    let Some(mode) = p.cull else { return false };
    let ccw = area > 0.0;
    let front = ccw == p.front_ccw;
    match mode {
        GL_FRONT => front,
        GL_BACK => !front,
        _ => true,
    }
}

#[allow(clippy::too_many_arguments)]
fn clip_triangle(
    s: &mut Scratch,
    v: [usize; 3],
    nvar: usize,
    flat: Option<usize>,
    or: u8,
    planes: &ClipPlanes,
    p: &VertexParams,
    depth_max: f64,
    r: &mut Renderer,
) {
    let c = &mut s.clipper;
    c.start(
        nvar,
        &[
            (s.clip[v[0]], &s.var[v[0] * nvar..]),
            (s.clip[v[1]], &s.var[v[1] * nvar..]),
            (s.clip[v[2]], &s.var[v[2] * nvar..]),
        ],
    );
    let poly: Vec<u16> = c.clip(planes, or, true).to_vec();
    if poly.len() < 3 {
        return;
    }
    let wins: Vec<Win> = poly.iter().map(|&i| window(c.pos[i as usize], p)).collect();
    // Facing of the clipped polygon from its (exact, i128) fixed-point area.
    let mut area: i128 = 0;
    for k in 0..wins.len() {
        let (a, b) = (wins[k], wins[(k + 1) % wins.len()]);
        area += a.xf as i128 * b.yf as i128 - b.xf as i128 * a.yf as i128;
    }
    if area == 0 || culled(area as f64, p) {
        return;
    }
    let fl: Option<[f32; FLAT_VARS]> = flat.map(|f| {
        let mut a = [0f32; FLAT_VARS];
        a.copy_from_slice(&s.var[f * nvar..f * nvar + FLAT_VARS]);
        a
    });
    let c = &s.clipper;
    let verts: Vec<WinVert> = poly.iter().zip(&wins).map(|(&i, w)| w.vert(c.var(i as usize))).collect();
    // Fan from the first vertex; sub-triangles whose snapped winding disagrees with the
    // polygon's are slivers of (almost) zero area and are skipped.
    for k in 1..verts.len() - 1 {
        let (a, b, d) = (&verts[0], &verts[k], &verts[k + 1]);
        let sub = (b.xf - a.xf) as i128 * (d.yf - a.yf) as i128 - (d.xf - a.xf) as i128 * (b.yf - a.yf) as i128;
        if sub == 0 || (sub > 0) != (area > 0) {
            continue;
        }
        let fl = fl.as_ref().map(|x| &x[..]);
        if let Some(pr) = setup::triangle([a, b, d], fl, p.view_rect, p.clip_rect, depth_max, p.state, r.planes_mut()) {
            r.add_prim(pr);
        }
    }
}
