//! Homogeneous clipping (2.12) in clip space, before the perspective division.
//!
//! x and y are clipped against a guard band rather than the view volume: every vertex that
//! survives lies within +-2^20 pixels of the window origin, which bounds the fixed-point
//! arithmetic of setup (see `raster`), and pixels outside the viewport are dropped by the
//! viewport rectangle at rasterization instead, which gives the same fragments. z is clipped
//! against the near and far planes exactly. Together the planes imply w > 0, so nothing
//! behind the eye is drawn and no division by w <= 0 happens.
//!
//! Intersections are always computed from the inside vertex towards the outside one, so two
//! triangles sharing a clipped edge get bit-identical new vertices (no cracks).
//!
//! Polygons drawn in polygon mode GL_LINE or GL_POINT are clipped against the view volume
//! itself (`ClipPlanes::view_volume`): their new vertices on its sides are points of their
//! own, and the edges along its sides are not boundary edges (Mesa's choice), while those
//! along user planes are.

/// Guard band half-size in pixels.
pub const GUARD_BAND_PX: f64 = (1 << 20) as f64;

/// A clip plane `p . (x, y, z, w) >= 0`.
pub type Plane4 = [f32; 4];

/// Bit set in a clip code when a coordinate is NaN or infinite: such primitives are dropped.
pub const CODE_BAD: u16 = 0x8000;
/// Bit of user clip plane k in a clip code.
pub const fn code_user(k: usize) -> u16 {
    1 << (6 + k)
}

/// The six planes: near, far, then the guard band left, right, bottom, top; and the user
/// clip planes (2.12), whose eye-space distances travel with the vertices as varyings
/// starting at `user_off` (they interpolate linearly in clip space, as positions do).
#[derive(Clone, Copy, Debug)]
pub struct ClipPlanes {
    pub planes: [Plane4; 6],
    pub user_off: usize,
    pub user_count: usize,
}

impl ClipPlanes {
    /// Planes for a viewport mapping `x_w = x_ndc * sx + ox` (same for y).
    pub fn new(sx: f32, ox: f32, sy: f32, oy: f32) -> ClipPlanes {
        let g = GUARD_BAND_PX;
        let lo = |s: f32, o: f32| ((-g - o as f64) / s as f64) as f32;
        let hi = |s: f32, o: f32| ((g - o as f64) / s as f64) as f32;
        let (l, r) = (lo(sx, ox), hi(sx, ox));
        let (b, t) = (lo(sy, oy), hi(sy, oy));
        ClipPlanes {
            planes: [
                [0.0, 0.0, 1.0, 1.0],
                [0.0, 0.0, -1.0, 1.0],
                [1.0, 0.0, 0.0, -l],
                [-1.0, 0.0, 0.0, r],
                [0.0, 1.0, 0.0, -b],
                [0.0, -1.0, 0.0, t],
            ],
            user_off: 0,
            user_count: 0,
        }
    }

    /// The view volume's planes themselves (2.12), for polygons drawn as their edges or
    /// vertices: clipping them there makes the vertices and edges 2.12 introduces on the
    /// volume's sides, which the guard band would leave outside the window.
    pub fn view_volume() -> ClipPlanes {
        ClipPlanes {
            planes: [
                [0.0, 0.0, 1.0, 1.0],
                [0.0, 0.0, -1.0, 1.0],
                [1.0, 0.0, 0.0, 1.0],
                [-1.0, 0.0, 0.0, 1.0],
                [0.0, 1.0, 0.0, 1.0],
                [0.0, -1.0, 0.0, 1.0],
            ],
            user_off: 0,
            user_count: 0,
        }
    }

    /// Outcode: bit i set when the vertex is outside plane i; `CODE_BAD` for NaN/Inf.
    #[inline(always)]
    pub fn code(&self, v: [f32; 4]) -> u16 {
        if !(v[0].is_finite() && v[1].is_finite() && v[2].is_finite() && v[3].is_finite()) {
            return CODE_BAD | 0x3F;
        }
        // `dist` for the six planes of `new`, whose other coefficients are 0 and +-1: the
        // zero products add exact zeros, so these are the same sums (a zero's sign does not
        // matter to `>= 0`). Written so that a NaN distance (overflowing products) counts as
        // outside.
        let [x, y, z, w] = v;
        let d = [
            z + w,
            -z + w,
            x + self.planes[2][3] * w,
            -x + self.planes[3][3] * w,
            y + self.planes[4][3] * w,
            -y + self.planes[5][3] * w,
        ];
        let mut c = 0u16;
        for (i, d) in d.into_iter().enumerate() {
            #[allow(clippy::neg_cmp_op_on_partial_ord)]
            if !(d >= 0.0) {
                c |= 1 << i;
            }
        }
        c
    }
}

#[inline(always)]
fn dist(p: &Plane4, v: [f32; 4]) -> f32 {
    p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3] * v[3]
}

/// Scratch storage for clipping one primitive: positions and varyings of the polygon's
/// vertices (originals first, then generated ones).
pub struct ClipBuf {
    pub pos: Vec<[f32; 4]>,
    pub var: Vec<f32>,
    pub nvar: usize,
    poly: Vec<u16>,
    tmp: Vec<u16>,
    /// Per polygon vertex: whether the edge starting there is a boundary edge (2.12: edges
    /// introduced by clipping are boundary, cut original edges keep their flag).
    edge: Vec<bool>,
    edge_tmp: Vec<bool>,
}

impl ClipBuf {
    pub fn new() -> ClipBuf {
        ClipBuf {
            pos: Vec::new(),
            var: Vec::new(),
            nvar: 0,
            poly: Vec::new(),
            tmp: Vec::new(),
            edge: Vec::new(),
            edge_tmp: Vec::new(),
        }
    }

    /// Start a polygon of the given vertices.
    pub fn start(&mut self, nvar: usize, verts: &[([f32; 4], &[f32])]) {
        self.pos.clear();
        self.var.clear();
        self.poly.clear();
        self.edge.clear();
        self.nvar = nvar;
        for (i, (p, v)) in verts.iter().enumerate() {
            self.pos.push(*p);
            self.var.extend_from_slice(&v[..nvar]);
            self.poly.push(i as u16);
            self.edge.push(true);
        }
    }

    /// Edge flags of the polygon's edges (edge k starts at vertex k).
    pub fn set_edge_flags(&mut self, flags: &[bool]) {
        self.edge.clear();
        self.edge.extend_from_slice(flags);
    }

    /// Edge flags of the clipped polygon, parallel to the indices `clip` returned.
    pub fn edge_flags(&self) -> &[bool] {
        &self.edge
    }

    pub fn var(&self, i: usize) -> &[f32] {
        &self.var[i * self.nvar..(i + 1) * self.nvar]
    }

    /// New vertex between inside vertex `a` and outside vertex `b` at parameter t from a.
    fn lerp(&mut self, a: usize, b: usize, t: f32) -> u16 {
        let (pa, pb) = (self.pos[a], self.pos[b]);
        let mut p = [0f32; 4];
        for k in 0..4 {
            p[k] = pa[k] + t * (pb[k] - pa[k]);
        }
        let idx = self.pos.len();
        self.pos.push(p);
        for k in 0..self.nvar {
            let (va, vb) = (self.var[a * self.nvar + k], self.var[b * self.nvar + k]);
            self.var.push(va + t * (vb - va));
        }
        idx as u16
    }

    /// Clip the current polygon against the planes whose bits are set in `mask`. Returns the
    /// vertex indices of the clipped polygon (empty if nothing is left). With `closed` false
    /// the input is a line segment (two vertices) and is clipped as such.
    pub fn clip(&mut self, planes: &ClipPlanes, mask: u16, closed: bool) -> &[u16] {
        for pi in 0..6 + planes.user_count {
            if mask & (1 << pi) == 0 {
                continue;
            }
            // Signed distance of vertex i to plane pi (inside when >= 0).
            let dist = |cb: &ClipBuf, i: usize| -> f32 {
                if pi < 6 {
                    dist(&planes.planes[pi], cb.pos[i])
                } else {
                    cb.var[i * cb.nvar + planes.user_off + pi - 6]
                }
            };
            let n = self.poly.len();
            if n == 0 {
                break;
            }
            let mut out = std::mem::take(&mut self.tmp);
            out.clear();
            let mut eout = std::mem::take(&mut self.edge_tmp);
            eout.clear();
            let edges = if closed { n } else { n - 1 };
            if !closed {
                // A segment: keep the inside part.
                let (a, b) = (self.poly[0] as usize, self.poly[1] as usize);
                let (da, db) = (dist(self, a), dist(self, b));
                let (ia, ib) = (da >= 0.0, db >= 0.0);
                if ia && ib {
                    out.extend_from_slice(&[a as u16, b as u16]);
                } else if ia {
                    let v = self.lerp(a, b, da / (da - db));
                    out.extend_from_slice(&[a as u16, v]);
                } else if ib {
                    let v = self.lerp(b, a, db / (db - da));
                    out.extend_from_slice(&[v, b as u16]);
                }
            } else {
                for e in 0..edges {
                    let a = self.poly[e] as usize;
                    let b = self.poly[(e + 1) % n] as usize;
                    let flag = self.edge.get(e).copied().unwrap_or(true);
                    let (da, db) = (dist(self, a), dist(self, b));
                    let (ia, ib) = (da >= 0.0, db >= 0.0);
                    if ia {
                        out.push(a as u16);
                        eout.push(flag);
                    }
                    if ia != ib {
                        let v = if ia { self.lerp(a, b, da / (da - db)) } else { self.lerp(b, a, db / (db - da)) };
                        out.push(v);
                        // Leaving: the new vertex starts the edge along the plane, a boundary
                        // edge along a user plane and not along the view volume's (as Mesa,
                        // and NVIDIA's drivers: 2.12 would flag both, see
                        // docs/COVERAGE.md); entering: it starts what is left of the original
                        // edge.
                        eout.push(if ia { pi >= 6 } else { flag });
                    }
                }
                if out.len() < 3 {
                    out.clear();
                    eout.clear();
                }
            }
            self.tmp = std::mem::replace(&mut self.poly, out);
            if closed {
                self.edge_tmp = std::mem::replace(&mut self.edge, eout);
            } else {
                self.edge_tmp = eout;
            }
        }
        &self.poly
    }
}

impl Default for ClipBuf {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_edge_intersections_are_identical() {
        let planes = ClipPlanes::new(32.0, 32.0, 32.0, 32.0);
        let a = [0.1f32, 0.2, -3.0, 1.0]; // behind the near plane
        let b = [0.3f32, -0.4, 0.5, 1.0];
        let c = [-0.5f32, 0.5, 0.0, 1.0];
        let d = [0.9f32, 0.9, 0.0, 1.0];
        let v: [f32; 1] = [0.0];
        let mut cb = ClipBuf::new();
        cb.start(1, &[(a, &v), (b, &v), (c, &v)]);
        let i1 = cb.clip(&planes, 1, true).to_vec();
        let p1: Vec<[f32; 4]> = i1.iter().map(|&i| cb.pos[i as usize]).collect();
        cb.start(1, &[(b, &v), (a, &v), (d, &v)]);
        let i2 = cb.clip(&planes, 1, true).to_vec();
        let p2: Vec<[f32; 4]> = i2.iter().map(|&i| cb.pos[i as usize]).collect();
        // The intersection on edge a-b appears in both, bit for bit.
        let on_ab: Vec<_> = p1.iter().filter(|p| p[2] == -p[3] && p2.contains(p)).collect();
        assert_eq!(on_ab.len(), 1);
    }

    #[test]
    fn edges_along_the_view_volume_are_not_boundary() {
        // Triangle a, b, c with b behind the near plane: clipped to a, p, q, c, where p
        // (leaving on a-b) starts the edge along the plane and q (entering on b-c) the rest
        // of b-c.
        let mut planes = ClipPlanes::view_volume();
        let (a, b, c) = ([0.0f32, 0.0, 0.0, 1.0], [0.5f32, 0.0, -3.0, 1.0], [0.0f32, 0.5, 0.0, 1.0]);
        let mut cb = ClipBuf::new();
        // One varying: a user plane's distance, inside for a and c, outside for b.
        let (da, db, dc) = ([1.0f32], [-1.0f32], [1.0f32]);
        cb.start(1, &[(a, &da), (b, &db), (c, &dc)]);
        let n = cb.clip(&planes, 1, true).len();
        assert_eq!((n, cb.edge_flags()), (4, &[true, false, true, true][..]));
        // The same cut by a user plane: the edge along it is a boundary edge.
        planes.user_count = 1;
        cb.start(1, &[(a, &da), (b, &db), (c, &dc)]);
        let n = cb.clip(&planes, code_user(0), true).len();
        assert_eq!((n, cb.edge_flags()), (4, &[true, true, true, true][..]));
        // Original edge flags survive on what is left of the cut edges.
        cb.start(1, &[(a, &da), (b, &db), (c, &dc)]);
        cb.set_edge_flags(&[false, false, true]);
        cb.clip(&planes, code_user(0), true);
        assert_eq!(cb.edge_flags(), &[false, true, false, true]);
    }

    #[test]
    fn negative_w_is_outside() {
        let planes = ClipPlanes::new(32.0, 32.0, 32.0, 32.0);
        assert_ne!(planes.code([0.0, 0.0, 0.0, -1.0]), 0);
        // The specialised outcode equals the plane equations'.
        let mut seed = 7u32;
        let mut rnd = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            ((seed >> 8) as f32 / (1u32 << 24) as f32 - 0.5) * 4e6
        };
        for _ in 0..10000 {
            let v = [rnd(), rnd(), rnd(), rnd().abs() / 1000.0];
            let mut want = 0u16;
            for (i, p) in planes.planes.iter().enumerate() {
                want |= ((!(dist(p, v) >= 0.0)) as u16) << i;
            }
            assert_eq!(planes.code(v), want, "{v:?}");
        }
        assert_eq!(planes.code([f32::NAN, 0.0, 0.0, 1.0]) & CODE_BAD, CODE_BAD);
    }
}
