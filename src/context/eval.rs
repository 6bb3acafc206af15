//! Evaluators (5.1): one- and two-dimensional Bezier maps (glMap1/glMap2), glEvalCoord,
//! the grids of glMapGrid with glEvalMesh/glEvalPoint, and glGetMap.
//!
//! Maps are evaluated in f64 with de Casteljau's algorithm (repeated linear interpolation
//! of the control points), which is numerically stable for every order up to
//! [`MAX_EVAL_ORDER`] and yields the first derivative from the last two intermediate points
//! (p'(t) = n (b1 - b0) for degree n), used for GL_AUTO_NORMAL. Derivatives are taken with
//! respect to the normalized parameters u = (u' - u1) / (u2 - u1) of 5.1 (as Mesa does).
//!
//! glEvalCoord behaves as the spec's "as if" rule says: the enabled maps generate a color,
//! a normal, texture coordinates (unit 0) and an index as glColor/glNormal/glTexCoord/glIndex
//! would, then a vertex as glVertex would; the current values are not changed by the
//! evaluated ones (they are restored after the vertex, as in Mesa).

use super::Context;
use crate::gl::*;
use std::sync::Arc;

/// GL_MAX_EVAL_ORDER (as Mesa; the GL minimum is 8).
pub const MAX_EVAL_ORDER: usize = 30;

/// Points an EvalMesh may generate; a larger mesh raises GL_OUT_OF_MEMORY and draws nothing,
/// which bounds the time and memory a single call can take.
pub const MAX_MESH_POINTS: i64 = 1 << 24;

/// Map slots in the order of their enums (GL_MAP1_COLOR_4 + k, GL_MAP2_COLOR_4 + k).
pub const COLOR_4: usize = 0;
pub const INDEX: usize = 1;
pub const NORMAL: usize = 2;
pub const TEXTURE_COORD_1: usize = 3;
pub const VERTEX_3: usize = 7;
pub const VERTEX_4: usize = 8;
pub const NUM_MAPS: usize = 9;

/// Components of each map slot.
pub const COMPONENTS: [usize; NUM_MAPS] = [4, 1, 3, 1, 2, 3, 4, 3, 4];

/// (dimension 1 or 2, slot) of a map target.
pub fn map_target(target: GLenum) -> Option<(usize, usize)> {
    if (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).contains(&target) {
        Some((1, (target - GL_MAP1_COLOR_4) as usize))
    } else if (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&target) {
        Some((2, (target - GL_MAP2_COLOR_4) as usize))
    } else {
        None
    }
}

/// One map: orders (the v order is 1 for one-dimensional maps), domain [u1, u2, v1, v2] and
/// the control points, `order[0] * order[1]` of `COMPONENTS[slot]` values each, u-major
/// (point (i, j) at `(i * order[1] + j) * k`), which is also glGetMap(GL_COEFF)'s order.
#[derive(Clone, Debug)]
pub struct Map {
    pub order: [usize; 2],
    pub domain: [f64; 4],
    pub points: Arc<Vec<f64>>,
}

impl Map {
    /// The initial map of a slot (table 6.x): order 1, domain [0, 1], one control point equal
    /// to the initial value of the attribute.
    fn initial(slot: usize) -> Map {
        let p: &[f64] = match slot {
            COLOR_4 => &[1.0, 1.0, 1.0, 1.0],
            INDEX => &[1.0],
            NORMAL => &[0.0, 0.0, 1.0],
            3 => &[0.0],
            4 => &[0.0, 0.0],
            5 => &[0.0, 0.0, 0.0],
            6 => &[0.0, 0.0, 0.0, 1.0],
            VERTEX_3 => &[0.0, 0.0, 0.0],
            _ => &[0.0, 0.0, 0.0, 1.0],
        };
        Map { order: [1, 1], domain: [0.0, 1.0, 0.0, 1.0], points: Arc::new(p.to_vec()) }
    }
}

/// The maps of a context (not attribute state: GL_EVAL_BIT holds only the enables and grids).
#[derive(Clone, Debug)]
pub struct Maps {
    pub map1: [Map; NUM_MAPS],
    pub map2: [Map; NUM_MAPS],
}

impl Default for Maps {
    fn default() -> Self {
        Maps { map1: std::array::from_fn(Map::initial), map2: std::array::from_fn(Map::initial) }
    }
}

/// glMapGrid state (GL_EVAL_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub n1: i32,
    pub u1: [f64; 2],
    /// Segments (u, v) and domain [u1, u2, v1, v2] of the two-dimensional grid.
    pub n2: [i32; 2],
    pub u2: [f64; 4],
}

impl Default for Grid {
    fn default() -> Self {
        Grid { n1: 1, u1: [0.0, 1.0], n2: [1, 1], u2: [0.0, 1.0, 0.0, 1.0] }
    }
}

/// Grid coordinate i of n segments over [a, b]: i (b - a) / n + a, exactly a and b at the
/// ends.
fn grid_coord(i: i64, n: i32, a: f64, b: f64) -> f64 {
    if i == 0 {
        a
    } else if i == n as i64 {
        b
    } else {
        i as f64 * ((b - a) / n as f64) + a
    }
}

/// de Casteljau on `n` control points of `k` components (`at(i, c)`): the value at t and the
/// derivative with respect to t.
#[allow(clippy::needless_range_loop)]
fn casteljau(n: usize, k: usize, t: f64, at: impl Fn(usize, usize) -> f64) -> ([f64; 4], [f64; 4]) {
    let mut b = [[0f64; 4]; MAX_EVAL_ORDER];
    for (i, bi) in b.iter_mut().enumerate().take(n) {
        for (c, v) in bi.iter_mut().enumerate().take(k) {
            *v = at(i, c);
        }
    }
    if n <= 1 {
        return (b[0], [0.0; 4]);
    }
    let s = 1.0 - t;
    // Reduce to two points of degree 1, then finish.
    for r in 1..n - 1 {
        for i in 0..n - r {
            for c in 0..k {
                b[i][c] = s * b[i][c] + t * b[i + 1][c];
            }
        }
    }
    let mut p = [0f64; 4];
    let mut d = [0f64; 4];
    let deg = (n - 1) as f64;
    for c in 0..k {
        p[c] = s * b[0][c] + t * b[1][c];
        d[c] = deg * (b[1][c] - b[0][c]);
    }
    (p, d)
}

/// A one-dimensional map at u'.
fn eval1(m: &Map, k: usize, u: f64) -> ([f64; 4], [f64; 4]) {
    let t = (u - m.domain[0]) / (m.domain[1] - m.domain[0]);
    casteljau(m.order[0], k, t, |i, c| m.points[i * k + c])
}

/// A two-dimensional map at (u', v'): the value and its partial derivatives.
fn eval2(m: &Map, k: usize, u: f64, v: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let tu = (u - m.domain[0]) / (m.domain[1] - m.domain[0]);
    let tv = (v - m.domain[2]) / (m.domain[3] - m.domain[2]);
    let [nu, nv] = m.order;
    // Along v for each row i: values and v-derivatives, then along u.
    let mut rows = [[0f64; 4]; MAX_EVAL_ORDER];
    let mut drows = [[0f64; 4]; MAX_EVAL_ORDER];
    for i in 0..nu {
        let (p, d) = casteljau(nv, k, tv, |j, c| m.points[(i * nv + j) * k + c]);
        rows[i] = p;
        drows[i] = d;
    }
    let (p, du) = casteljau(nu, k, tu, |i, c| rows[i][c]);
    let (dv, _) = casteljau(nu, k, tu, |i, c| drows[i][c]);
    (p, du, dv)
}

fn f32x4(v: [f64; 4]) -> [f32; 4] {
    v.map(|x| x as f32)
}

impl Context {
    /// glMap1/glMap2 after the argument checks that need no state: `points` holds the
    /// control points read with the given strides (empty when the arguments were invalid or
    /// the pointer NULL; the checks are repeated here so that errors arise on execution).
    #[allow(clippy::too_many_arguments)]
    pub fn map(
        &mut self,
        target: GLenum,
        dims: usize,
        dom: [f64; 4],
        stride: [i32; 2],
        order: [i32; 2],
        points: &Arc<Vec<f64>>,
    ) {
        if self.begin_mode.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let Some((d, slot)) = map_target(target) else { return self.set_error(GL_INVALID_ENUM) };
        if d != dims {
            return self.set_error(GL_INVALID_ENUM);
        }
        if let Err(e) = check_map_args(slot, dims, dom, stride, order) {
            return self.set_error(e);
        }
        // Maps belong to texture unit 0: GL_INVALID_OPERATION while another unit is active
        // (GL 1.2.1 spec F.2.13, GL_ARB_multitexture; Mesa raises it for every target).
        if self.state.get().texture.active != 0 {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let order = [order[0] as usize, if dims == 2 { order[1] as usize } else { 1 }];
        if points.len() != order[0] * order[1] * COMPONENTS[slot] {
            return; // NULL points: nothing to store
        }
        let m = Map { order, domain: dom, points: points.clone() };
        if dims == 1 {
            self.eval_maps.map1[slot] = m;
        } else {
            self.eval_maps.map2[slot] = m;
        }
    }

    /// glGetMap: GL_COEFF, GL_ORDER or GL_DOMAIN of a map.
    pub fn get_map(&mut self, target: GLenum, query: GLenum) -> Option<Vec<f64>> {
        let Some((dims, slot)) = map_target(target) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        let m = if dims == 1 { &self.eval_maps.map1[slot] } else { &self.eval_maps.map2[slot] };
        Some(match (query, dims) {
            (GL_COEFF, _) => m.points.to_vec(),
            (GL_ORDER, 1) => vec![m.order[0] as f64],
            (GL_ORDER, _) => vec![m.order[0] as f64, m.order[1] as f64],
            (GL_DOMAIN, 1) => m.domain[..2].to_vec(),
            (GL_DOMAIN, _) => m.domain.to_vec(),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// The enabled map of the highest dimension among `slots` (5.1: of MAP_VERTEX_3 and
    /// _4, or of the texture-coordinate maps, only the highest is evaluated).
    fn enabled_slot(&self, base: GLenum, slots: std::ops::RangeInclusive<usize>) -> Option<usize> {
        slots.rev().find(|&s| self.state.get().caps.get(base + s as GLenum))
    }

    /// glEvalCoord1.
    pub fn eval_coord1(&mut self, u: f64) {
        let base = GL_MAP1_COLOR_4;
        let on = |c: &Context, s: usize| c.state().caps.get(base + s as GLenum);
        let saved = self.save_current();
        if on(self, INDEX) {
            self.current_mut().index = eval1(&self.eval_maps.map1[INDEX], 1, u).0[0] as f32;
        }
        if on(self, COLOR_4) {
            self.current_mut().color = f32x4(eval1(&self.eval_maps.map1[COLOR_4], 4, u).0);
        }
        if on(self, NORMAL) {
            let n = eval1(&self.eval_maps.map1[NORMAL], 3, u).0;
            self.current_mut().normal = [n[0] as f32, n[1] as f32, n[2] as f32];
        }
        if let Some(s) = self.enabled_slot(base, TEXTURE_COORD_1..=TEXTURE_COORD_1 + 3) {
            let k = COMPONENTS[s];
            self.current_mut().texcoord[0] = tex_of(eval1(&self.eval_maps.map1[s], k, u).0, k);
        }
        if let Some(s) = self.enabled_slot(base, VERTEX_3..=VERTEX_4) {
            let k = COMPONENTS[s];
            let p = eval1(&self.eval_maps.map1[s], k, u).0;
            self.emit_vertex([p[0] as f32, p[1] as f32, p[2] as f32, if k == 4 { p[3] as f32 } else { 1.0 }]);
        }
        self.restore_current(saved);
    }

    /// glEvalCoord2.
    pub fn eval_coord2(&mut self, u: f64, v: f64) {
        let base = GL_MAP2_COLOR_4;
        let on = |c: &Context, s: usize| c.state().caps.get(base + s as GLenum);
        let saved = self.save_current();
        if on(self, INDEX) {
            self.current_mut().index = eval2(&self.eval_maps.map2[INDEX], 1, u, v).0[0] as f32;
        }
        if on(self, COLOR_4) {
            self.current_mut().color = f32x4(eval2(&self.eval_maps.map2[COLOR_4], 4, u, v).0);
        }
        if on(self, NORMAL) {
            let n = eval2(&self.eval_maps.map2[NORMAL], 3, u, v).0;
            self.current_mut().normal = [n[0] as f32, n[1] as f32, n[2] as f32];
        }
        if let Some(s) = self.enabled_slot(base, TEXTURE_COORD_1..=TEXTURE_COORD_1 + 3) {
            let k = COMPONENTS[s];
            self.current_mut().texcoord[0] = tex_of(eval2(&self.eval_maps.map2[s], k, u, v).0, k);
        }
        if let Some(s) = self.enabled_slot(base, VERTEX_3..=VERTEX_4) {
            let k = COMPONENTS[s];
            let (p, du, dv) = eval2(&self.eval_maps.map2[s], k, u, v);
            if self.state.get().caps.get(GL_AUTO_NORMAL) {
                self.current_mut().normal = auto_normal(p, du, dv, k == 4);
            }
            self.emit_vertex([p[0] as f32, p[1] as f32, p[2] as f32, if k == 4 { p[3] as f32 } else { 1.0 }]);
        }
        self.restore_current(saved);
    }

    fn save_current(&self) -> (f32, [f32; 4], [f32; 3], [f32; 4]) {
        let st = self.state.get();
        (st.current.index, st.current.color, st.current.normal, st.current.texcoord[0])
    }

    fn restore_current(&mut self, s: (f32, [f32; 4], [f32; 3], [f32; 4])) {
        let cur = self.current_mut();
        (cur.index, cur.color, cur.normal, cur.texcoord[0]) = s;
    }

    /// glMapGrid1.
    pub fn map_grid1(&mut self, n: i32, u1: f64, u2: f64) {
        if n <= 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let g = &mut self.eval_grid_mut();
        g.n1 = n;
        g.u1 = [u1, u2];
    }

    /// glMapGrid2.
    pub fn map_grid2(&mut self, un: i32, u1: f64, u2: f64, vn: i32, v1: f64, v2: f64) {
        if un <= 0 || vn <= 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let g = &mut self.eval_grid_mut();
        g.n2 = [un, vn];
        g.u2 = [u1, u2, v1, v2];
    }

    /// glEvalPoint1.
    pub fn eval_point1(&mut self, i: i32) {
        let g = self.state.get().eval_grid;
        self.eval_coord1(grid_coord(i as i64, g.n1, g.u1[0], g.u1[1]));
    }

    /// glEvalPoint2.
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        let g = self.state.get().eval_grid;
        let u = grid_coord(i as i64, g.n2[0], g.u2[0], g.u2[1]);
        let v = grid_coord(j as i64, g.n2[1], g.u2[2], g.u2[3]);
        self.eval_coord2(u, v);
    }

    /// glEvalMesh1 (5.1): GL_POINT as GL_POINTS, GL_LINE as a GL_LINE_STRIP over i1..=i2.
    pub fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) {
        let prim = match mode {
            GL_POINT => GL_POINTS,
            GL_LINE => GL_LINE_STRIP,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        if self.begin_mode.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let count = (i2 as i64 - i1 as i64 + 1).max(0);
        if count > MAX_MESH_POINTS {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        let g = self.state.get().eval_grid;
        self.begin(prim);
        for i in i1 as i64..=i2 as i64 {
            self.eval_coord1(grid_coord(i, g.n1, g.u1[0], g.u1[1]));
        }
        self.end();
    }

    /// glEvalMesh2 (5.1): GL_FILL as one GL_QUAD_STRIP per row j1..j2-1, GL_LINE as line
    /// strips along every row and then every column, GL_POINT as GL_POINTS.
    pub fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.begin_mode.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let ni = (i2 as i64 - i1 as i64 + 1).max(0);
        let nj = (j2 as i64 - j1 as i64 + 1).max(0);
        if ni.saturating_mul(nj).saturating_mul(2) > MAX_MESH_POINTS {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        let g = self.state.get().eval_grid;
        let u = |i: i64| grid_coord(i, g.n2[0], g.u2[0], g.u2[1]);
        let v = |j: i64| grid_coord(j, g.n2[1], g.u2[2], g.u2[3]);
        let (i1, i2, j1, j2) = (i1 as i64, i2 as i64, j1 as i64, j2 as i64);
        match mode {
            GL_FILL => {
                // Mesa draws these strips as triangle strips: their cells split along the
                // other diagonal than quad strips' (`vertex::assemble::Split`).
                let outer = std::mem::replace(&mut self.drawing_mesh, true);
                for j in j1..j2 {
                    self.begin(GL_QUAD_STRIP);
                    for i in i1..=i2 {
                        self.eval_coord2(u(i), v(j));
                        self.eval_coord2(u(i), v(j + 1));
                    }
                    self.end();
                }
                self.drawing_mesh = outer;
            }
            GL_LINE => {
                for j in j1..=j2 {
                    self.begin(GL_LINE_STRIP);
                    for i in i1..=i2 {
                        self.eval_coord2(u(i), v(j));
                    }
                    self.end();
                }
                for i in i1..=i2 {
                    self.begin(GL_LINE_STRIP);
                    for j in j1..=j2 {
                        self.eval_coord2(u(i), v(j));
                    }
                    self.end();
                }
            }
            _ => {
                self.begin(GL_POINTS);
                for j in j1..=j2 {
                    for i in i1..=i2 {
                        self.eval_coord2(u(i), v(j));
                    }
                }
                self.end();
            }
        }
    }
}

/// Texture coordinates from a map of k components (the others as glTexCoord{k} sets them).
fn tex_of(p: [f64; 4], k: usize) -> [f32; 4] {
    let mut t = [0.0, 0.0, 0.0, 1.0];
    for c in 0..k {
        t[c] = p[c] as f32;
    }
    t
}

/// GL_AUTO_NORMAL (5.1): the normalized cross product of the partial derivatives of the
/// position; for a four-component map, of the derivatives of (x/w, y/w, z/w), whose
/// direction is that of (dq w - q dw) (the positive factor 1/w^2 dropped).
fn auto_normal(p: [f64; 4], du: [f64; 4], dv: [f64; 4], homogeneous: bool) -> [f32; 3] {
    let (mut a, mut b) = ([du[0], du[1], du[2]], [dv[0], dv[1], dv[2]]);
    if homogeneous {
        for c in 0..3 {
            a[c] = du[c] * p[3] - p[c] * du[3];
            b[c] = dv[c] * p[3] - p[c] * dv[3];
        }
    }
    let m = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        [(m[0] / len) as f32, (m[1] / len) as f32, (m[2] / len) as f32]
    } else {
        [m[0] as f32, m[1] as f32, m[2] as f32]
    }
}

/// The argument checks of glMap1/glMap2 (5.1): order in [1, MAX_EVAL_ORDER], u1 != u2 (and
/// v1 != v2), strides at least the number of components.
pub fn check_map_args(
    slot: usize,
    dims: usize,
    dom: [f64; 4],
    stride: [i32; 2],
    order: [i32; 2],
) -> Result<(), GLenum> {
    let k = COMPONENTS[slot] as i64;
    let range = 1..=MAX_EVAL_ORDER as i32;
    for d in 0..dims {
        if dom[2 * d] == dom[2 * d + 1] || !range.contains(&order[d]) || (stride[d] as i64) < k {
            return Err(GL_INVALID_VALUE);
        }
    }
    Ok(())
}

/// Read the control points of a map for [`Context::map`]: `order[0]` (by `order[1]`) points of
/// k values from `read(offset)`, offsets from the strides. Empty if the arguments are invalid.
pub fn gather_points(
    target: GLenum,
    dims: usize,
    dom: [f64; 4],
    stride: [i32; 2],
    order: [i32; 2],
    read: impl Fn(usize) -> f64,
) -> Vec<f64> {
    let Some((d, slot)) = map_target(target) else { return Vec::new() };
    if d != dims || check_map_args(slot, dims, dom, stride, order).is_err() {
        return Vec::new();
    }
    let k = COMPONENTS[slot];
    let (nu, nv) = (order[0] as usize, if dims == 2 { order[1] as usize } else { 1 });
    let (su, sv) = (stride[0] as usize, if dims == 2 { stride[1] as usize } else { 0 });
    let mut out = Vec::with_capacity(nu * nv * k);
    for i in 0..nu {
        for j in 0..nv {
            for c in 0..k {
                out.push(read(i * su + j * sv + c));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn casteljau_matches_bernstein_sum() {
        // Cubic with points 0, 1, 3, 2: p(t) = sum C(3,i) t^i (1-t)^(3-i) P_i.
        let pts = [0.0, 1.0, 3.0, 2.0];
        for &t in &[0.0, 0.25, 0.5, 0.8, 1.0] {
            let s: f64 = 1.0 - t;
            let want = 3.0 * t * s * s * 1.0 + 3.0 * t * t * s * 3.0 + t * t * t * 2.0;
            let dwant = 3.0 * (s * s * (1.0 - 0.0) + 2.0 * s * t * (3.0 - 1.0) + t * t * (2.0 - 3.0));
            let (p, d) = casteljau(4, 1, t, |i, _| pts[i]);
            assert!((p[0] - want).abs() < 1e-12, "t {t}: {} vs {want}", p[0]);
            assert!((d[0] - dwant).abs() < 1e-12, "t {t}: {} vs {dwant}", d[0]);
        }
    }

    #[test]
    fn planar_patch_normal_is_z() {
        // Bilinear patch in the z = 0 plane: the normal is +z (u along x, v along y).
        let m = Map {
            order: [2, 2],
            domain: [0.0, 1.0, 0.0, 1.0],
            points: Arc::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0]),
        };
        let (p, du, dv) = eval2(&m, 3, 0.3, 0.6);
        assert!((p[0] - 0.3).abs() < 1e-12 && (p[1] - 0.6).abs() < 1e-12);
        assert_eq!(auto_normal(p, du, dv, false), [0.0, 0.0, 1.0]);
    }
}
