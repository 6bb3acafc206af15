//! The vertex stage: vertices collected between glBegin and glEnd ([`Batch`]) are
//! transformed as a batch, assembled into primitives ([`assemble`]), clipped in homogeneous
//! space ([`clip`]), divided, mapped to the viewport and handed to primitive setup.

pub mod assemble;
pub mod clip;
pub mod feedback;
pub mod lighting;
pub mod multisample;
pub mod texgen;
#[cfg(target_arch = "x86_64")]
mod transform8;

use crate::base::geom::Rect;
use crate::gl::*;
use crate::raster::bins::Recorder;
use crate::raster::setup::{self, Coverage, DepthArgs, Edge, LineStyle, WinPos, WinVert};
use crate::raster::{to_fixed, SUBPIXEL_BITS};
use assemble::Prim as AsmPrim;
use clip::{code_user, ClipBuf, ClipPlanes, CODE_BAD};
use glam::{Mat4, Vec4};

/// Varyings carried per vertex: the primary color RGBA, the secondary color (RGB and a 0
/// alpha, only with GL_SEPARATE_SPECULAR_COLOR lighting or GL_COLOR_SUM), four texture
/// coordinates per sampled unit, then the fog varying when fog is on, then with GL_PHONG_WIN
/// shading the eye normal and position ([`PHONG_VARS`]): at most 8 + 4 * 4 + 1 + 6 = 31.
/// Flat shading applies to the colors only.
pub const MAX_VAR: usize = 8 + 4 * crate::base::limits::MAX_UNITS + 1 + PHONG_VARS;

/// The most varyings GL_PHONG_WIN shading adds: the eye normal and the eye position.
pub const PHONG_VARS: usize = 6;

/// Vertices of the current glBegin/glEnd, with the attributes current at each glVertex.
#[derive(Default)]
pub struct Batch {
    pub pos: Vec<[f32; 4]>,
    pub color: Vec<[f32; 4]>,
    /// glFogCoord values, captured only while fog takes its coordinate from them.
    pub fog_coord: Vec<f32>,
    /// Normals, captured only while lighting is on.
    pub normal: Vec<[f32; 3]>,
    /// Edge flags, captured only while a polygon mode is not GL_FILL.
    pub edge: Vec<bool>,
    /// Texture coordinates per unit, captured only while the unit is enabled.
    pub texcoord: [Vec<[f32; 4]>; crate::base::limits::MAX_UNITS],
    /// Secondary colors, captured only for GL_COLOR_SUM without lighting.
    pub secondary: Vec<[f32; 4]>,
}

/// The vertex stage's input: per-vertex attributes as slices, from a [`Batch`] or straight
/// from a display list's block (no copy). `pos` and `color` have one entry per vertex; the
/// others are empty unless captured (see `Batch`).
#[derive(Clone, Copy)]
pub struct Verts<'a> {
    pub pos: &'a [[f32; 4]],
    pub color: &'a [[f32; 4]],
    pub fog_coord: &'a [f32],
    pub normal: &'a [[f32; 3]],
    pub edge: &'a [bool],
    pub texcoord: [&'a [[f32; 4]]; crate::base::limits::MAX_UNITS],
    pub secondary: &'a [[f32; 4]],
}

impl Verts<'_> {
    pub fn len(&self) -> usize {
        self.pos.len()
    }
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
}

impl Batch {
    /// The batch as the vertex stage reads it.
    pub fn verts(&self) -> Verts<'_> {
        Verts {
            pos: &self.pos,
            color: &self.color,
            fog_coord: &self.fog_coord,
            normal: &self.normal,
            edge: &self.edge,
            texcoord: std::array::from_fn(|u| &self.texcoord[u][..]),
            secondary: &self.secondary,
        }
    }

    pub fn clear(&mut self) {
        self.pos.clear();
        self.color.clear();
        self.fog_coord.clear();
        self.normal.clear();
        self.edge.clear();
        for t in &mut self.texcoord {
            t.clear();
        }
        self.secondary.clear();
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
    /// glPolygonMode of front and back faces.
    pub polygon_mode: [GLenum; 2],
    /// glPolygonOffset (factor, units), and its enables for FILL, LINE, POINT.
    pub offset: Option<(f32, f32)>,
    pub offset_enable: [bool; 3],
    /// Line width rounded to whole pixels (>= 1) and stipple (factor, pattern) if enabled.
    pub line_width: i32,
    pub line_stipple: Option<(u32, u16)>,
    /// Point size rounded to whole pixels (>= 1).
    pub point_size: i32,
    /// Sizes as specified, for antialiased points and lines (GL_POINT_SMOOTH / GL_LINE_SMOOTH
    /// when set).
    pub smooth_point_size: Option<f32>,
    /// GL_POINT_SPRITE_ARB on: points are sprites of this (unrounded) size, with these
    /// coordinate replacements (`setup::sprite_point`); antialiasing is then ignored.
    pub sprite: Option<(f32, setup::SpriteCoords)>,
    pub smooth_line_width: Option<f32>,
    /// GL_POLYGON_SMOOTH: filled polygons are antialiased (3.5.6).
    pub smooth_polygon: bool,
    /// Multisample rasterization (a framebuffer with sample planes and GL_MULTISAMPLE on):
    /// points and lines are squares and rectangles (`multisample`), antialiasing is off.
    pub ms: Option<multisample::MsRaster>,
    /// GL 1.4 point parameters when they change anything: (size, min, max, attenuation
    /// coefficients a, b, c). The derived size is size * sqrt(1 / (a + b d + c d^2)) clamped
    /// to [min, max], d the eye distance of the point (3.3).
    pub point_params: Option<(f32, f32, f32, [f32; 3])>,
    /// Enabled user clip planes in eye coordinates (2.12).
    pub user_planes: [Option<Vec4>; 6],
    /// Per sampled texture, in unit order: the unit, its texture matrix and its coordinate
    /// generation (its coordinates become four varyings).
    pub tex_units: [Option<(usize, Mat4, Option<texgen::TexGenParams>)>; crate::base::limits::MAX_UNITS],
    /// The secondary color of each vertex is a varying (GL_COLOR_SUM, lighting off).
    pub secondary: bool,
    pub front_ccw: bool,
    pub flat: bool,
    /// How quads and quad strips split (glDrawElements, display lists, evaluator meshes);
    /// GL_QUADS also split along 1-3 when some vertex of the draw is outside.
    pub split: assemble::Split,
    /// Index of the fragment-state snapshot.
    pub state: u32,
    /// Back-facing polygons have stencil state of their own (the snapshot's
    /// `stencil_back`), or GL_PHONG_WIN shading lights back faces with the back material
    /// (two-sided lighting): their primitives are marked ([`Recorder::mark_back`]), and
    /// filled triangles take the general path, which knows the facing.
    pub mark_back: bool,
}

/// What the fog varying carries (3.10).
impl VertexParams {
    /// The viewport mapping (sx, ox, sy, oy, sz, oz).
    #[inline(always)]
    pub fn viewport(&self) -> [f32; 6] {
        [self.sx, self.ox, self.sy, self.oy, self.sz, self.oz]
    }
}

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
    code: Vec<u16>,
    win: Vec<Win>,
    var: Vec<f32>,
    prims: Vec<AsmPrim>,
    clipper: ClipBuf,
    /// Per batch vertex, for indexed draws: outside the view volume or a user plane.
    outside: Vec<bool>,
}

impl Scratch {
    /// Room for `n` vertices of `stride` varyings. An allocation failure panics (caught: at
    /// the C boundary, or by the raster thread running a deferred draw; either raises
    /// GL_OUT_OF_MEMORY) instead of aborting the process as a failed `Vec` growth would.
    fn reserve(&mut self, n: usize, stride: usize) {
        let ok = self.var.try_reserve(n.saturating_mul(stride).saturating_sub(self.var.len())).is_ok()
            && self.clip.try_reserve(n.saturating_sub(self.clip.len())).is_ok()
            && self.code.try_reserve(n.saturating_sub(self.code.len())).is_ok()
            && self.win.try_reserve(n.saturating_sub(self.win.len())).is_ok()
            && self.outside.try_reserve(n.saturating_sub(self.outside.len())).is_ok()
            && self.prims.try_reserve(n.saturating_sub(self.prims.len())).is_ok();
        if !ok {
            out_of_memory(n);
        }
    }
}

#[cold]
#[inline(never)]
fn out_of_memory(n: usize) -> ! {
    panic!("out of memory for the vertex stage's scratch of {n} vertices")
}

/// Run `f` with this thread's scratch (each thread that runs the vertex stage keeps one).
pub fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
    thread_local!(static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::default());
    SCRATCH.with(|s| f(&mut s.borrow_mut()))
}

/// Run the vertex stage for `mode` over the batch and bin the resulting primitives.
///
/// With lighting, the stored varyings per vertex are the front color, the back color when
/// two-sided lighting is on, then the fog varying; each triangle picks the color of the face
/// it shows (2.14.1), lines and points the front color.
///
/// With `elements`, the primitives are assembled over `batch[elements[k]]` (glDrawElements
/// with each referenced vertex transformed and lit once); without, over the batch in order.
#[allow(clippy::too_many_arguments)]
pub fn draw(
    mode: GLenum,
    batch: &Verts,
    elements: Option<&[u32]>,
    p: &VertexParams,
    light: Option<&lighting::LightingParams>,
    s: &mut Scratch,
    r: &mut Recorder,
) {
    let n = batch.len();
    if n == 0 {
        return;
    }
    // Polygons drawn as edges or points are clipped at the view volume (see `clip`).
    let outlines = p.polygon_mode != [GL_FILL, GL_FILL] && mode >= GL_TRIANGLES;
    let mut planes = if outlines { ClipPlanes::view_volume() } else { ClipPlanes::new(p.sx, p.ox, p.sy, p.oy) };
    // GL_PHONG_WIN (`LightingParams::phong`): the vertex is not lit; its varyings are its
    // color (for color material), then after the texture coordinates and fog its eye normal
    // and, when the lighting reads it, its eye position, all interpolated for
    // `fragment::phong`. One color set serves both faces (the fragment stage knows the face).
    let phong = light.and_then(|l| l.phong);
    // Color varyings: primary, plus secondary with separate specular.
    let ncol = if phong.is_none() && light.is_some_and(|l| l.separate_specular()) || p.secondary { 8 } else { 4 };
    let ntex = 4 * p.tex_units.iter().flatten().count();
    let nphong = phong.map_or(0, |pos| 3 + 3 * pos as usize);
    let nvar = ncol + ntex + p.fog.is_some() as usize + nphong;
    let two_side = phong.is_none() && light.is_some_and(|l| l.state.two_side);
    // User clip-plane distances go last, after the back colors.
    let nuser = p.user_planes.iter().flatten().count();
    // Points of polygon mode GL_POINT need the eye position of every polygon vertex for the
    // point parameters, including vertices clipping creates: it travels as four varyings
    // after the user-plane distances. Eye coordinates map linearly to clip coordinates, so
    // interpolating them with the clipper's t gives the new vertex's eye position exactly
    // (up to f32 rounding), unlike interpolating the distance, which is not linear.
    let neye = if p.point_params.is_some() && p.polygon_mode.contains(&GL_POINT) { 4 } else { 0 };
    let stride = nvar + if two_side { ncol } else { 0 } + nuser + neye;
    planes.user_off = stride - nuser - neye;
    planes.user_count = nuser;
    s.reserve(n, stride);
    // Positions: transform, classify, map to the window (one tight pass; the varyings
    // follow in passes of their own).
    let track_outside = elements.is_some();
    let (any_outside, all_outside) = transform(batch, p, &planes, nuser, track_outside, s);
    if mode == GL_POINTS && all_outside {
        // 2.12: no point outside the view volume is drawn, so nothing of this batch is.
        return;
    }
    // Varyings, each pass writing its columns of the `stride`-float records.
    s.var.clear();
    s.var.resize(n * stride, 0.0);
    match light {
        Some(l) if phong.is_some() => {
            let off = nvar - nphong;
            for (i, rec) in s.var.chunks_exact_mut(stride).enumerate() {
                if l.color_material {
                    // 2.14.6's clamp, as the color of an unlit vertex.
                    let c = batch.color.get(i).copied().unwrap_or([1.0; 4]);
                    rec[..4].copy_from_slice(&c.map(|c| c.max(0.0).min(1.0)));
                }
                let (v, n) = l.eye_normal(batch.pos[i], batch.normal.get(i).copied().unwrap_or([0.0, 0.0, 1.0]));
                rec[off..off + 3].copy_from_slice(&n.to_array());
                if nphong == 6 {
                    rec[off + 3..off + 6].copy_from_slice(&v.to_array());
                }
            }
        }
        Some(l) => {
            let var = &mut s.var;
            l.light_batch(batch.pos, batch.normal, batch.color, two_side, &mut |i, front, back| {
                let rec = &mut var[i * stride..(i + 1) * stride];
                rec[..ncol].copy_from_slice(&front[..ncol]);
                if two_side {
                    rec[ncol..2 * ncol].copy_from_slice(&back[..ncol]);
                }
            });
        }
        // 2.14.6: colors are clamped to [0, 1] at the vertex (with lighting off too).
        None => {
            for (rec, c) in s.var.chunks_exact_mut(stride).zip(batch.color) {
                rec[..4].copy_from_slice(&c.map(|c| c.max(0.0).min(1.0)));
            }
            if p.secondary {
                for (i, rec) in s.var.chunks_exact_mut(stride).enumerate() {
                    let sc = batch.secondary.get(i).copied().unwrap_or([0.0; 4]);
                    rec[4..8].copy_from_slice(&sc.map(|c| c.max(0.0).min(1.0)));
                }
            }
        }
    }
    // Then (after the back colors) the texture coordinates and the fog varying.
    let mut off = if two_side { 2 * ncol } else { ncol };
    for &(u, tm, ref g) in p.tex_units.iter().flatten() {
        for (i, rec) in s.var.chunks_exact_mut(stride).enumerate() {
            let mut t = batch.texcoord[u].get(i).copied().unwrap_or([0.0, 0.0, 0.0, 1.0]);
            if let Some(g) = g {
                t = g.apply(t, batch.pos[i], batch.normal.get(i).copied().unwrap_or([0.0, 0.0, 1.0]));
            }
            rec[off..off + 4].copy_from_slice(&(tm * Vec4::from_array(t)).to_array());
        }
        off += 4;
    }
    if let Some(fog) = p.fog {
        for (i, rec) in s.var.chunks_exact_mut(stride).enumerate() {
            // 3.10: the eye-space distance may be approximated by |z_eye|, as Mesa does.
            let dist = || p.modelview.row(2).dot(Vec4::from_array(batch.pos[i])).abs();
            let coord = || batch.fog_coord.get(i).copied().unwrap_or(0.0);
            rec[off] = match fog {
                FogVarying::Distance => dist(),
                FogVarying::Coord => coord(),
                FogVarying::VertexFactor(fp) => fp.factor(dist()),
                FogVarying::VertexFactorCoord(fp) => fp.factor(coord()),
            };
        }
    }
    if nuser > 0 || neye > 0 {
        let uoff = stride - nuser - neye;
        for (i, rec) in s.var.chunks_exact_mut(stride).enumerate() {
            let eye = p.modelview * Vec4::from_array(batch.pos[i]);
            // 2.12: inside a user plane when p_eye . v_eye >= 0 (the codes are in `transform`).
            for (k, pl) in p.user_planes.iter().flatten().enumerate() {
                rec[uoff + k] = pl.dot(eye);
            }
            if neye > 0 {
                rec[stride - 4..].copy_from_slice(&eye.to_array());
            }
        }
    }
    s.prims.clear();
    match elements {
        None => {
            let split = assemble::Split { quads_13: p.split.quads_13 || any_outside, ..p.split };
            assemble::assemble(mode, n, split, &mut s.prims)
        }
        Some(idx) => {
            // Independent primitives are assembled per EMIT_CHUNK elements, as immediate mode
            // sends them, so that the image equals the same vertices sent by glVertex.
            let chunk = match mode {
                GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS => crate::base::limits::EMIT_CHUNK,
                _ => idx.len().max(1),
            };
            for part in idx.chunks(chunk) {
                let any = part.iter().any(|&i| s.outside[i as usize]);
                let start = s.prims.len();
                let split = assemble::Split { quads_13: p.split.quads_13 || any, ..p.split };
                assemble::assemble(mode, part.len(), split, &mut s.prims);
                for pr in &mut s.prims[start..] {
                    pr.remap(part);
                }
            }
        }
    }
    let dmax = r.depth_max();
    let lay = Layout { ncol, nvar, stride, two_side, eye_off: (neye > 0).then_some(stride - neye) };
    let mut stipple_counter = 0u32;
    // Filled triangles without polygon offset, back colors or polygon-mode points.
    let simple_fill = !two_side
        && !p.mark_back
        && p.polygon_mode == [GL_FILL, GL_FILL]
        && !p.smooth_polygon
        && (p.offset.is_none() || !p.offset_enable[0])
        && lay.eye_off.is_none();
    // Quads and polygons are split into triangles by assembly; antialiased filled polygons
    // need the whole polygon (its coverage, not each triangle's, or the diagonals would show).
    let whole_polygons = p.smooth_polygon
        && p.polygon_mode == [GL_FILL, GL_FILL]
        && matches!(mode, GL_QUADS | GL_QUAD_STRIP | GL_POLYGON);
    // Common-case triangles waiting to be set up four at a time; anything else recorded
    // first sends them on, so the recording order stays that of the primitives.
    let mut quad = [[0usize; 3]; 4];
    let mut nquad = 0;
    let set_up = |quad: &[[usize; 3]], s: &Scratch, r: &mut Recorder| {
        let d = DepthArgs { max: dmax, offset: 0.0 };
        r.add_triangles(quad, (&s.win, &s.var, stride, nvar), p.view_rect, p.clip_rect, d, p.state);
    };
    macro_rules! flush_quad {
        () => {
            if nquad > 0 {
                set_up(&quad[..nquad], s, r);
                nquad = 0;
            }
        };
    }
    for k in 0..s.prims.len() {
        match s.prims[k] {
            AsmPrim::Tri { v, provoking, edges, flags, first } => {
                if first {
                    stipple_counter = 0;
                }
                if whole_polygons {
                    flush_quad!();
                    // GL_POLYGON_SMOOTH: the polygon is antialiased as a whole, from its
                    // first triangle; the others are part of it.
                    if first {
                        let flat = if p.flat { Some(provoking) } else { None };
                        smooth_polygon_draw(s, (mode, n, v[0]), lay, flat, &planes, p, dmax, r);
                    }
                    continue;
                }
                let codes = [s.code[v[0]], s.code[v[1]], s.code[v[2]]];
                let or = codes[0] | codes[1] | codes[2];
                if or & CODE_BAD != 0 || codes[0] & codes[1] & codes[2] != 0 {
                    continue;
                }
                if or == 0 && simple_fill {
                    // The common case, as `polygon` would draw it: one filled triangle, no
                    // offset, no back colors (so the stored varyings are the output ones),
                    // set up straight into the frame.
                    let w = [&s.win[v[0]], &s.win[v[1]], &s.win[v[2]]];
                    let area = (w[1].xf - w[0].xf) * (w[2].yf - w[0].yf) - (w[2].xf - w[0].xf) * (w[1].yf - w[0].yf);
                    if area == 0 || culled(area as f64, p) {
                        continue;
                    }
                    if !p.flat {
                        quad[nquad] = v;
                        nquad += 1;
                        if nquad == 4 {
                            flush_quad!();
                        }
                        continue;
                    }
                    let var = |i: usize| &s.var[i * stride..i * stride + nvar];
                    let flat = p.flat.then(|| &s.var[provoking * stride..provoking * stride + ncol]);
                    let d = DepthArgs { max: dmax, offset: 0.0 };
                    let vars = [var(v[0]), var(v[1]), var(v[2])];
                    r.add_triangle_at(w, vars, flat, p.view_rect, p.clip_rect, d, p.state);
                    continue;
                }
                flush_quad!();
                // Boundary edges (2.6.2): original polygon edges whose first vertex has its
                // edge flag set, or every edge of strips and fans.
                let mut boundary = [false; 3];
                for e in 0..3 {
                    boundary[e] = edges & (1 << e) != 0 && (!flags || batch.edge.get(v[e]).copied().unwrap_or(true));
                }
                let flat = if p.flat { Some(provoking) } else { None };
                if or == 0 {
                    let w = [s.win[v[0]], s.win[v[1]], s.win[v[2]]];
                    let area = (w[1].xf - w[0].xf) * (w[2].yf - w[0].yf) - (w[2].xf - w[0].xf) * (w[1].yf - w[0].yf);
                    let mut vars = [[0f32; MAX_VAR]; 3];
                    let mut pv = [0f32; MAX_VAR];
                    let Some(back) = face_of(area as f64, p, two_side) else { continue };
                    for j in 0..3 {
                        select(
                            &s.var[v[j] * stride..(v[j] + 1) * stride],
                            (ncol, nvar, two_side, back.1),
                            &mut vars[j],
                        );
                    }
                    if let Some(f) = flat {
                        select(&s.var[f * stride..(f + 1) * stride], (ncol, nvar, two_side, back.1), &mut pv);
                    }
                    let verts: [WinVert; 3] = std::array::from_fn(|j| vert(&w[j], &vars[j][..nvar]));
                    let eyes = lay.eye_off.map(|o| v.map(|i| eye_at(&s.var[i * stride + o..])));
                    polygon(
                        &verts,
                        &boundary,
                        eyes.as_ref().map(|e| &e[..]),
                        back.0,
                        flat.map(|_| &pv[..ncol]),
                        lay,
                        p,
                        dmax,
                        &mut stipple_counter,
                        r,
                    );
                } else {
                    clip_polygon(s, &v, &boundary, lay, flat, or, &planes, p, dmax, &mut stipple_counter, r);
                }
            }
            AsmPrim::Line { v, provoking, restart } => {
                flush_quad!();
                if restart {
                    stipple_counter = 0;
                }
                let codes = [s.code[v[0]], s.code[v[1]]];
                let or = codes[0] | codes[1];
                if or & CODE_BAD != 0 || codes[0] & codes[1] != 0 {
                    continue;
                }
                let mut pv = [0f32; MAX_VAR];
                pv[..ncol].copy_from_slice(&s.var[provoking * stride..provoking * stride + ncol]);
                let flat_var = p.flat.then_some(&pv[..ncol]);
                let (ends, vars): ([Win; 2], [[f32; MAX_VAR]; 2]) = if or == 0 {
                    let mut vars = [[0f32; MAX_VAR]; 2];
                    for j in 0..2 {
                        select(&s.var[v[j] * stride..(v[j] + 1) * stride], (ncol, nvar, two_side, false), &mut vars[j]);
                    }
                    ([s.win[v[0]], s.win[v[1]]], vars)
                } else {
                    let c = &mut s.clipper;
                    c.start(
                        stride,
                        &[(s.clip[v[0]], &s.var[v[0] * stride..]), (s.clip[v[1]], &s.var[v[1] * stride..])],
                    );
                    let idx: Vec<u16> = c.clip(&planes, or, false).to_vec();
                    if idx.len() != 2 {
                        continue;
                    }
                    let mut vars = [[0f32; MAX_VAR]; 2];
                    for j in 0..2 {
                        select(c.var(idx[j] as usize), (ncol, nvar, two_side, false), &mut vars[j]);
                    }
                    ([window(c.pos[idx[0] as usize], p.viewport()), window(c.pos[idx[1] as usize], p.viewport())], vars)
                };
                let verts = [vert(&ends[0], &vars[0][..nvar]), vert(&ends[1], &vars[1][..nvar])];
                let d = DepthArgs { max: dmax, offset: 0.0 };
                line(&verts[0], &verts[1], flat_var, d, p, &mut stipple_counter, r);
            }
            AsmPrim::Point { v } => {
                flush_quad!();
                // 2.12: a point is drawn only if it lies inside the view volume.
                let c = s.clip[v];
                let inside =
                    c[0] >= -c[3] && c[0] <= c[3] && c[1] >= -c[3] && c[1] <= c[3] && c[2] >= -c[3] && c[2] <= c[3];
                if !inside || s.code[v] != 0 {
                    continue;
                }
                let mut var = [0f32; MAX_VAR];
                select(&s.var[v * stride..(v + 1) * stride], (ncol, nvar, two_side, false), &mut var);
                let vert = vert(&s.win[v], &var[..nvar]);
                let d = DepthArgs { max: dmax, offset: 0.0 };
                match p.point_params {
                    None => point(&vert, d, p, ncol, r),
                    Some(_) => point(&vert, d, &attenuated(p, p.modelview * Vec4::from_array(batch.pos[v])), ncol, r),
                }
            }
        }
    }
    if nquad > 0 {
        set_up(&quad[..nquad], s, r);
    }
}

/// Transform the batch's positions to clip space, compute their clip codes (view volume,
/// guard band, user planes), whether each is outside the view volume (`track_outside`,
/// for indexed draws) and its window position when it needs no clipping. Returns whether
/// any vertex, and whether every vertex, is outside the view volume or a user plane.
fn transform(
    batch: &Verts,
    p: &VertexParams,
    planes: &ClipPlanes,
    nuser: usize,
    track_outside: bool,
    s: &mut Scratch,
) -> (bool, bool) {
    #[cfg(target_arch = "x86_64")]
    if crate::base::cpu::use_avx2() {
        // SAFETY: the CPU has AVX2 (checked at run time just above).
        return unsafe { transform_avx2(batch, p, planes, nuser, track_outside, s) };
    }
    transform_body::<false>(batch, p, planes, nuser, track_outside, s)
}

/// [`transform`] compiled for AVX2: the same operations (no FMA), in VEX encodings with
/// SSE4.1 conversions.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn transform_avx2(
    batch: &Verts,
    p: &VertexParams,
    planes: &ClipPlanes,
    nuser: usize,
    track_outside: bool,
    s: &mut Scratch,
) -> (bool, bool) {
    transform_body::<true>(batch, p, planes, nuser, track_outside, s)
}

#[inline(always)]
fn transform_body<const AVX: bool>(
    batch: &Verts,
    p: &VertexParams,
    planes: &ClipPlanes,
    nuser: usize,
    track_outside: bool,
    s: &mut Scratch,
) -> (bool, bool) {
    let n = batch.len();
    s.clip.clear();
    s.code.clear();
    s.win.clear();
    s.outside.clear();
    s.clip.reserve(n);
    s.code.reserve(n);
    s.win.reserve(n);
    let mut any_outside = false;
    let mut all_outside = true;
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if AVX && nuser == 0 {
        // Whole groups of eight through the AVX2 pass (bit for bit this loop's results).
        let vp = p.viewport();
        for pos in batch.pos.chunks_exact(8) {
            let pos: &[[f32; 4]; 8] = pos.try_into().expect("chunks of 8");
            // SAFETY: AVX is only set by transform_avx2, which runs with AVX2.
            let o = unsafe { transform8::transform8(pos, &p.mvp, vp, planes) };
            for j in 0..8 {
                any_outside |= o.outside[j];
                all_outside &= o.outside[j];
            }
            if track_outside {
                s.outside.extend_from_slice(&o.outside);
            }
            s.clip.extend_from_slice(&o.clip);
            s.code.extend_from_slice(&o.code);
            s.win.extend_from_slice(&o.win);
        }
        done = batch.pos.len() / 8 * 8;
    }
    for &o in &batch.pos[done..] {
        let ov = Vec4::from_array(o);
        let c = (p.mvp * ov).to_array();
        let w = c[3];
        let mut outside = !(c[0].abs() <= w && c[1].abs() <= w && c[2].abs() <= w);
        let mut code = planes.code(c);
        if nuser > 0 {
            let eye = p.modelview * ov;
            // 2.12: inside a user plane when p_eye . v_eye >= 0.
            for (k, pl) in p.user_planes.iter().flatten().enumerate() {
                if !(pl.dot(eye) >= 0.0) {
                    code |= code_user(k);
                }
            }
            // A vertex outside a user plane also sends llvmpipe down its clipping path.
            outside |= code & !0x3F & !CODE_BAD != 0;
        }
        any_outside |= outside;
        all_outside &= outside;
        if track_outside {
            s.outside.push(outside);
        }
        s.clip.push(c);
        s.code.push(code);
        s.win.push(if code == 0 { window(c, p.viewport()) } else { Win::default() });
    }
    (any_outside, all_outside)
}

/// How the varyings of a draw are laid out (see [`draw`]).
#[derive(Clone, Copy, Debug)]
struct Layout {
    ncol: usize,
    nvar: usize,
    stride: usize,
    two_side: bool,
    /// Offset of the eye-position varyings (polygon-mode points with point parameters).
    eye_off: Option<usize>,
}

/// The eye position stored at the start of `v`.
fn eye_at(v: &[f32]) -> Vec4 {
    Vec4::new(v[0], v[1], v[2], v[3])
}

/// The draw's parameters with the point size derived from the GL 1.4 point parameters for a
/// point at eye position `e` (3.3): size * sqrt(1 / (a + b d + c d^2)) clamped to [min, max],
/// d the Euclidean eye distance. Without multisampling the derived size is the point's width
/// (the fade threshold only applies with multisampling, 3.3, and OSMesa buffers have none),
/// rounded for aliased points, as specified for antialiased ones.
fn attenuated(p: &VertexParams, e: Vec4) -> VertexParams {
    let Some((size, min, max, [a, b, c])) = p.point_params else { return *p };
    let dist = (e.truncate() / if e.w != 0.0 { e.w } else { 1.0 }).length();
    let f = (1.0 / (a + b * dist + c * dist * dist)).sqrt();
    let derived = (size * f).max(min).min(max);
    let derived = if derived.is_finite() { derived } else { size };
    let mut q = *p;
    q.point_size = (derived.round() as i32).clamp(1, crate::base::limits::MAX_POINT_SIZE);
    q.smooth_point_size = p.smooth_point_size.map(|_| derived);
    q.sprite = p.sprite.map(|(_, c)| (derived, c));
    q.ms = p.ms.map(|m| multisample::MsRaster { point_size: derived, ..m });
    q
}

/// Whether a polygon of window area `area` is drawn: None when culled, else (front-facing,
/// uses the back color).
fn face_of(area: f64, p: &VertexParams, two_side: bool) -> Option<(bool, bool)> {
    if culled(area, p) {
        return None;
    }
    let front = front_facing(area, p);
    Some((front, two_side && !front))
}

/// r of 3.5.5, "the smallest value that is guaranteed to produce a resolvable difference in
/// window coordinate depth values", in steps of the depth buffer: 2, as in Mesa (llvmpipe
/// doubles the units). The spec leaves r to the implementation; one step would be resolvable
/// too, but vertex coordinates are f32, so next to the near plane of a perspective
/// projection primitives at adjacent eye distances lie 2^-23 apart in window z, 2 steps of a
/// 24-bit buffer: piglit gl-1.4-polygon-offset measures that as the resolvable difference and
/// requires r to reach it, and with Mesa's r offset images compare.
const RESOLVABLE_STEPS: f64 = 2.0;

/// Polygon offset (3.5.5) in depth-buffer units for the plane through `v`: factor times the
/// larger window-z slope plus units times r ([`RESOLVABLE_STEPS`]).
fn offset_of(v: &[WinVert], factor: f32, units: f32, dmax: f64) -> f64 {
    let units = units as f64 * RESOLVABLE_STEPS;
    if v.len() < 3 {
        return units;
    }
    let (a, b, c) = (&v[0], &v[1], &v[2]);
    let (x1, y1, z1) = (b.x as f64 - a.x as f64, b.y as f64 - a.y as f64, b.z as f64 - a.z as f64);
    let (x2, y2, z2) = (c.x as f64 - a.x as f64, c.y as f64 - a.y as f64, c.z as f64 - a.z as f64);
    let det = x1 * y2 - x2 * y1;
    let m = if det != 0.0 && det.is_finite() {
        let dzdx = (z1 * y2 - z2 * y1) / det;
        let dzdy = (x1 * z2 - x2 * z1) / det;
        dzdx.abs().max(dzdy.abs())
    } else {
        0.0
    };
    let o = factor as f64 * m * dmax + units;
    if o.is_finite() {
        o
    } else {
        0.0
    }
}

/// Rasterize a (clipped) convex polygon per its face's polygon mode (3.5.4): filled as a fan,
/// or its boundary edges as lines, or the vertices that start boundary edges as points.
#[allow(clippy::too_many_arguments)]
fn polygon(
    verts: &[WinVert],
    boundary: &[bool],
    eyes: Option<&[Vec4]>,
    front: bool,
    flat: Option<&[f32]>,
    lay: Layout,
    p: &VertexParams,
    dmax: f64,
    stipple_counter: &mut u32,
    r: &mut Recorder,
) {
    // EXT_stencil_two_side: whatever a back-facing polygon is drawn as (filled, edges or
    // vertices) is back-facing for the stencil test (and for two-sided Phong lighting).
    let mark = (!front && p.mark_back).then(|| r.prim_count());
    polygon_body(verts, boundary, eyes, front, flat, lay, p, dmax, stipple_counter, r);
    if let Some(from) = mark {
        r.mark_back(from);
    }
}

#[allow(clippy::too_many_arguments)]
fn polygon_body(
    verts: &[WinVert],
    boundary: &[bool],
    eyes: Option<&[Vec4]>,
    front: bool,
    flat: Option<&[f32]>,
    lay: Layout,
    p: &VertexParams,
    dmax: f64,
    stipple_counter: &mut u32,
    r: &mut Recorder,
) {
    let mode = p.polygon_mode[if front { 0 } else { 1 }];
    let offset_for = |i: usize| -> f64 {
        match p.offset {
            Some((f, u)) if p.offset_enable[i] => offset_of(verts, f, u, dmax),
            _ => 0.0,
        }
    };
    match mode {
        GL_POINT => {
            let d = DepthArgs { max: dmax, offset: offset_for(2) };
            for (i, v) in verts.iter().enumerate() {
                if boundary[i] {
                    let mut var = [0f32; MAX_VAR];
                    var[..lay.nvar].copy_from_slice(v.var);
                    if let Some(fl) = flat {
                        var[..lay.ncol].copy_from_slice(fl);
                    }
                    let v = v.with_var(&var[..lay.nvar]);
                    match eyes {
                        // 3.3: point parameters apply to polygon vertices drawn as points too.
                        Some(e) => point(&v, d, &attenuated(p, e[i]), lay.ncol, r),
                        None => point(&v, d, p, lay.ncol, r),
                    }
                }
            }
        }
        GL_LINE => {
            // 3.5.4: the edges are connected segments for stippling: the counter continues
            // over the polygon (it restarts with each new polygon, see `assemble`).
            let d = DepthArgs { max: dmax, offset: offset_for(1) };
            for i in 0..verts.len() {
                if boundary[i] {
                    let j = (i + 1) % verts.len();
                    line(&verts[i], &verts[j], flat, d, p, stipple_counter, r);
                }
            }
        }
        _ => {
            let d = DepthArgs { max: dmax, offset: offset_for(0) };
            // Fan from the first vertex; sub-triangles whose snapped winding disagrees with
            // the polygon's are slivers of (almost) zero area and are skipped.
            let area = poly_area(verts);
            if area == 0 {
                return;
            }
            if p.smooth_polygon {
                smooth_fill(verts, area > 0, flat, p, d, r);
                return;
            }
            for k in 1..verts.len() - 1 {
                let (a, b, c) = (&verts[0], &verts[k], &verts[k + 1]);
                if !fan_kept(a, b, c, area > 0) {
                    continue;
                }
                r.add_triangle([a, b, c], flat, p.view_rect, p.clip_rect, d, p.state);
            }
        }
    }
}

/// Whether fan triangle (v0, b, c) is kept: its snapped winding agrees with the polygon's
/// (`ccw`); otherwise it is a sliver of (almost) zero area.
fn fan_kept(a: &WinVert, b: &WinVert, c: &WinVert, ccw: bool) -> bool {
    let sub = (b.xf - a.xf) as i128 * (c.yf - a.yf) as i128 - (c.xf - a.xf) as i128 * (b.yf - a.yf) as i128;
    sub != 0 && (sub > 0) == ccw
}

/// An antialiased polygon (3.5.6): every pixel whose square meets the polygon gets one
/// fragment whose coverage is the area of the square inside the whole polygon, so shared
/// fan diagonals leave no seam. Each kept fan triangle (its planes give the attributes) owns
/// a region of the plane: with d_i the line through v0 and the first vertex after v0 of kept
/// triangle i (i >= 1), triangle i owns the pixel centres on the forward side of d_i (i > 0)
/// and not on the forward side of d_{i+1} (i < last), and the last one also needs the
/// forward side of d_1. Inside the polygon that is the containing triangle. Outside it the
/// diagonals' sides form a prefix or suffix pattern (the diagonals span less than a half
/// turn around v0 of a convex polygon), which the extra test on d_1 gives to exactly one
/// triangle. Each test is one exact edge function and its exact complement, so a centre on
/// a diagonal has one owner.
#[cold]
#[inline(never)]
fn smooth_fill(verts: &[WinVert], ccw: bool, flat: Option<&[f32]>, p: &VertexParams, d: DepthArgs, r: &mut Recorder) {
    let n = verts.len();
    let kept: Vec<usize> = (1..n - 1).filter(|&k| fan_kept(&verts[0], &verts[k], &verts[k + 1], ccw)).collect();
    if kept.is_empty() {
        return;
    }
    let pt = |v: &WinVert| (v.xf, v.yf);
    // Forward side of the line v0 -> v_j: towards v_{j+1}, E >= 0 with the tie rule's bias.
    let diag = |j: usize| {
        if ccw {
            Edge::new(pt(&verts[0]), pt(&verts[j]))
        } else {
            Edge::new(pt(&verts[j]), pt(&verts[0]))
        }
    };
    // Pixels whose squares may meet the polygon (a pixel's square is [x, x + 1]).
    let lo = |f: i64| (f >> SUBPIXEL_BITS).clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
    let (xs, ys) = (verts.iter().map(|v| v.xf), verts.iter().map(|v| v.yf));
    let pixels = Rect {
        x0: lo(xs.clone().min().unwrap_or(0)),
        y0: lo(ys.clone().min().unwrap_or(0)),
        x1: lo(xs.max().unwrap_or(0)) + 1,
        y1: lo(ys.max().unwrap_or(0)) + 1,
    }
    .intersect(p.clip_rect);
    if pixels.is_empty() {
        return;
    }
    let edges = r.edges_mut();
    let base = edges.len();
    for j in 0..n {
        let (a, b) = (pt(&verts[j]), pt(&verts[(j + 1) % n]));
        edges.push(if ccw { Edge::line(a, b) } else { Edge::line(b, a) });
    }
    let m = kept.len();
    for (i, &k) in kept.iter().enumerate() {
        let edges = r.edges_mut();
        let own = edges.len();
        if i > 0 {
            edges.push(diag(k));
        }
        if i + 1 < m {
            edges.push(diag(kept[i + 1]).complement());
        }
        if i + 1 == m && i > 1 {
            edges.push(diag(kept[1]));
        }
        let n_own = (edges.len() - own) as u8;
        let cov = Coverage::SmoothPolygon { edges: base as u32, n: n as u16, own: own as u32, n_own };
        let tri = [&verts[0], &verts[k], &verts[k + 1]];
        match setup::smooth_triangle(tri, flat, p.view_rect, pixels, cov, d, p.state, r.planes_mut()) {
            Some(pr) => r.add_prim(pr),
            None => r.edges_mut().truncate(own),
        }
    }
}

/// Twice the signed window area of a polygon, exactly (i128 on the snapped coordinates).
fn poly_area(v: &[WinVert]) -> i128 {
    let mut area: i128 = 0;
    for k in 0..v.len() {
        let (a, b) = (&v[k], &v[(k + 1) % v.len()]);
        area += a.xf as i128 * b.yf as i128 - b.xf as i128 * a.yf as i128;
    }
    area
}

/// Set up and bin one line segment with the draw's width and stipple; advances the stipple
/// counter by the segment's length in fragments.
fn line(
    a: &WinVert,
    b: &WinVert,
    flat: Option<&[f32]>,
    d: DepthArgs,
    p: &VertexParams,
    counter: &mut u32,
    r: &mut Recorder,
) {
    if let Some(ms) = p.ms {
        return multisample::line(a, b, flat, d, p, ms, counter, r);
    }
    if let Some(w) = p.smooth_line_width {
        let stipple = p.line_stipple.map(|(f, pat)| (f, pat, *counter));
        let pr = setup::smooth_line([a, b], flat, w, stipple, p.view_rect, p.clip_rect, d, p.state, r.planes_mut());
        if let Some(pr) = pr {
            r.add_prim(pr);
        }
        // The counter advances by the segment's major-axis length in pixels.
        let major = (b.x - a.x).abs().max((b.y - a.y).abs());
        if major.is_finite() {
            *counter = counter.wrapping_add(major.round() as u32);
        }
        return;
    }
    let style = LineStyle { width: p.line_width, stipple: p.line_stipple.map(|(f, pat)| (f, pat, *counter)) };
    if let Some(pr) = setup::line([a, b], flat, p.view_rect, p.clip_rect, d, style, p.state, r.planes_mut()) {
        if let Coverage::Line(l) = &pr.cov {
            *counter = counter.wrapping_add(l.fragment_count());
        }
        r.add_prim(pr);
    }
}

/// Set up and bin one point of the draw's size (`tex_off`: its first texture varying).
fn point(v: &WinVert, d: DepthArgs, p: &VertexParams, tex_off: usize, r: &mut Recorder) {
    if let Some(ms) = p.ms {
        return multisample::point(v, ms.point_size, d, p, tex_off, r);
    }
    let pr = match (p.sprite, p.smooth_point_size) {
        (Some((size, c)), _) => setup::sprite_point(v, size, c, tex_off, p.clip_rect, d, p.state, r.planes_mut()),
        (None, Some(size)) => setup::smooth_point(v, size, p.clip_rect, d, p.state, r.planes_mut()),
        (None, None) => setup::point(v, p.point_size, p.clip_rect, d, p.state, r.planes_mut()),
    };
    if let Some(pr) = pr {
        r.add_prim(pr);
    }
}

/// A vertex in window space.
type Win = WinPos;

/// The vertex at window position `w` with varyings `var`.
#[inline(always)]
fn vert<'a>(w: &Win, var: &'a [f32]) -> WinVert<'a> {
    WinVert { pos: *w, var }
}

/// Divide and map to the viewport (2.11.1), then snap.
#[inline(always)]
fn window(c: [f32; 4], [sx, ox, sy, oy, sz, oz]: [f32; 6]) -> Win {
    let inv_w = 1.0 / c[3];
    let x = (c[0] * inv_w) * sx + ox;
    let y = (c[1] * inv_w) * sy + oy;
    let z = ((c[2] * inv_w) * sz + oz).clamp(0.0, 1.0);
    Win { xf: to_fixed(x), yf: to_fixed(y), x, y, z, inv_w }
}

/// Copy a vertex's `nvar` output varyings from its stored ones: the front or back color
/// (stored one after the other when two-sided lighting is on), then the rest (the stored
/// values past them, user-plane distances and eye positions, are not output varyings).
#[inline(always)]
fn select(src: &[f32], (ncol, nvar, two_side, back): (usize, usize, bool, bool), out: &mut [f32; MAX_VAR]) {
    if two_side {
        let c = if back { ncol } else { 0 };
        out[..ncol].copy_from_slice(&src[c..c + ncol]);
        out[ncol..nvar].copy_from_slice(&src[2 * ncol..ncol + nvar]);
    } else {
        out[..nvar].copy_from_slice(&src[..nvar]);
    }
}

/// Facing (2.14.1 / 3.5.1): the sign of the window-space area, against glFrontFace.
fn front_facing(area: f64, p: &VertexParams) -> bool {
    (area > 0.0) == p.front_ccw
}

/// Face culling: GL_FRONT, GL_BACK or GL_FRONT_AND_BACK faces are discarded.
fn culled(area: f64, p: &VertexParams) -> bool {
    let Some(mode) = p.cull else { return false };
    let front = front_facing(area, p);
    match mode {
        GL_FRONT => front,
        GL_BACK => !front,
        _ => true,
    }
}

/// The vertices, in order, of the quad or polygon whose first assembled triangle starts at
/// vertex `v0` (see `assemble`).
fn polygon_vertices(mode: GLenum, n: usize, v0: usize) -> Vec<usize> {
    match mode {
        GL_QUADS => vec![v0, v0 + 1, v0 + 2, v0 + 3],
        GL_QUAD_STRIP => vec![v0, v0 + 1, v0 + 3, v0 + 2],
        _ => (0..n).collect(),
    }
}

/// Draw one whole quad or polygon (the one whose first triangle starts at vertex `v0` of the
/// `n` vertices drawn in `mode`) filled and antialiased: clipped
/// as a polygon when needed, culled by its own area, then [`smooth_fill`].
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn smooth_polygon_draw(
    s: &mut Scratch,
    (mode, n, v0): (GLenum, usize, usize),
    lay: Layout,
    flat: Option<usize>,
    planes: &ClipPlanes,
    p: &VertexParams,
    dmax: f64,
    r: &mut Recorder,
) {
    let poly = &polygon_vertices(mode, n, v0)[..];
    let (mut or, mut and) = (0u16, !0u16);
    for &i in poly {
        or |= s.code[i];
        and &= s.code[i];
    }
    if or & CODE_BAD != 0 || and != 0 {
        return;
    }
    let boundary = vec![true; poly.len()];
    if or != 0 {
        let mut unused = 0;
        clip_polygon(s, poly, &boundary, lay, flat, or, planes, p, dmax, &mut unused, r);
        return;
    }
    let stride = lay.stride;
    let wins: Vec<Win> = poly.iter().map(|&i| s.win[i]).collect();
    let mut area: i128 = 0;
    for k in 0..wins.len() {
        let (a, b) = (wins[k], wins[(k + 1) % wins.len()]);
        area += a.xf as i128 * b.yf as i128 - b.xf as i128 * a.yf as i128;
    }
    let Some((front, back)) = face_of(area as f64, p, lay.two_side) else { return };
    let sel = (lay.ncol, lay.nvar, lay.two_side, back);
    let mut pv = [0f32; MAX_VAR];
    if let Some(f) = flat {
        select(&s.var[f * stride..(f + 1) * stride], sel, &mut pv);
    }
    let vars: Vec<[f32; MAX_VAR]> = poly
        .iter()
        .map(|&i| {
            let mut a = [0f32; MAX_VAR];
            select(&s.var[i * stride..(i + 1) * stride], sel, &mut a);
            a
        })
        .collect();
    let verts: Vec<WinVert> = wins.iter().zip(&vars).map(|(w, a)| vert(w, &a[..lay.nvar])).collect();
    let mut unused = 0;
    polygon(&verts, &boundary, None, front, flat.map(|_| &pv[..lay.ncol]), lay, p, dmax, &mut unused, r);
}

#[allow(clippy::too_many_arguments)]
fn clip_polygon(
    s: &mut Scratch,
    v: &[usize],
    boundary: &[bool],
    lay: Layout,
    flat: Option<usize>,
    or: u16,
    planes: &ClipPlanes,
    p: &VertexParams,
    dmax: f64,
    stipple_counter: &mut u32,
    r: &mut Recorder,
) {
    let stride = lay.stride;
    let c = &mut s.clipper;
    let input = |i: usize| (s.clip[i], &s.var[i * stride..]);
    if let &[a, b, d] = v {
        c.start(stride, &[input(a), input(b), input(d)]);
    } else {
        c.start(stride, &v.iter().map(|&i| input(i)).collect::<Vec<_>>());
    }
    c.set_edge_flags(boundary);
    let poly: Vec<u16> = c.clip(planes, or, true).to_vec();
    if poly.len() < 3 {
        return;
    }
    let flags: Vec<bool> = c.edge_flags().to_vec();
    let wins: Vec<Win> = poly.iter().map(|&i| window(c.pos[i as usize], p.viewport())).collect();
    // Facing of the clipped polygon from its exact fixed-point area.
    let mut area: i128 = 0;
    for k in 0..wins.len() {
        let (a, b) = (wins[k], wins[(k + 1) % wins.len()]);
        area += a.xf as i128 * b.yf as i128 - b.xf as i128 * a.yf as i128;
    }
    let Some((front, back)) = face_of(area as f64, p, lay.two_side) else { return };
    let mut pv = [0f32; MAX_VAR];
    if let Some(f) = flat {
        select(&s.var[f * stride..(f + 1) * stride], (lay.ncol, lay.nvar, lay.two_side, back), &mut pv);
    }
    let c = &s.clipper;
    let vars: Vec<[f32; MAX_VAR]> = poly
        .iter()
        .map(|&i| {
            let mut a = [0f32; MAX_VAR];
            select(c.var(i as usize), (lay.ncol, lay.nvar, lay.two_side, back), &mut a);
            a
        })
        .collect();
    let verts: Vec<WinVert> = wins.iter().zip(&vars).map(|(w, a)| vert(w, &a[..lay.nvar])).collect();
    let eyes: Option<Vec<Vec4>> = lay.eye_off.map(|o| poly.iter().map(|&i| eye_at(&c.var(i as usize)[o..])).collect());
    polygon(&verts, &flags, eyes.as_deref(), front, flat.map(|_| &pv[..lay.ncol]), lay, p, dmax, stipple_counter, r);
}
