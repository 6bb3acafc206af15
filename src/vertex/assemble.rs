//! Primitive assembly (2.6.1): the ten glBegin modes decomposed into points, line segments
//! and triangles, each with its provoking vertex for flat shading (2.14.7: the last vertex
//! of each primitive, except the first vertex of a polygon).
//!
//! How a quadrilateral is split decides how smooth colors interpolate across a non-planar
//! quad, and the spec leaves it open (3.5.1 asks only for a convex combination of the
//! vertices' values). We split as Mesa does, measured against llvmpipe and softpipe
//! ([`Split`]): GL_QUADS along 0-2, (0,1,2) and (0,2,3), in the draws llvmpipe sends to its
//! rasterizer directly (glBegin/glEnd and glDrawArrays with every vertex inside the view
//! volume), and along 1-3, (0,1,3) and (1,2,3), in every other draw (some vertex outside, which
//! takes llvmpipe's clipping path, and indexed draws: glDrawElements and display lists; softpipe
//! always does so). Quad strips split along the diagonal from the first to the fourth vertex
//! of each quad, except those of glEvalMesh2(GL_FILL), which Mesa draws as triangle strips:
//! their cells split along the second-to-third diagonal (the spec's quad strip edges and
//! provoking vertex are kept). Polygons are fans from vertex 0.
//! Incomplete trailing primitives are ignored.

use crate::gl::*;

#[derive(Clone, Copy, Debug)]
pub enum Prim {
    Point {
        v: usize,
    },
    /// `restart`: the line stipple counter restarts at this segment (every segment of
    /// GL_LINES, the first of a strip or loop).
    Line {
        v: [usize; 2],
        provoking: usize,
        restart: bool,
    },
    /// `edges`: bit k set when edge k (`v[k]` -> `v[k+1 mod 3]`) is an edge of the original
    /// polygon (not a diagonal added by splitting it); `flags`: whether those edges are
    /// boundary only when their first vertex's edge flag is set (independent triangles,
    /// quads and polygons; 2.6.2) or always (strips and fans).
    /// `first`: the triangle starts a new polygon (the line-stipple counter of polygon mode
    /// LINE continues over the edges of one polygon, 3.5.4).
    Tri {
        v: [usize; 3],
        provoking: usize,
        edges: u8,
        flags: bool,
        first: bool,
    },
}

impl Prim {
    /// Replace sequence positions by the vertices `elements` names (indexed draws).
    pub fn remap(&mut self, elements: &[u32]) {
        let m = |v: &mut usize| *v = elements[*v] as usize;
        match self {
            Prim::Point { v } => m(v),
            Prim::Line { v, provoking, .. } => {
                v.iter_mut().for_each(m);
                m(provoking);
            }
            Prim::Tri { v, provoking, .. } => {
                v.iter_mut().for_each(m);
                m(provoking);
            }
        }
    }
}

/// How quadrilaterals are split (see the module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Split {
    /// GL_QUADS along 1-3 instead of 0-2.
    pub quads_13: bool,
    /// GL_QUAD_STRIP cells (2q, 2q+1, 2q+3, 2q+2) along 2q+1 - 2q+2 instead of 2q - 2q+3
    /// (glEvalMesh2's meshes).
    pub mesh: bool,
}

/// Append the primitives of `n` vertices in `mode` to `out`.
pub fn assemble(mode: GLenum, n: usize, split: Split, out: &mut Vec<Prim>) {
    let tri = |out: &mut Vec<Prim>, a, b, c, p, edges, flags| {
        let first = match mode {
            GL_QUADS => a % 4 == 0 && b == a + 1,
            GL_QUAD_STRIP => a % 2 == 0 && b == a + 1,
            GL_POLYGON => a == 0 && b == 1,
            _ => true,
        };
        out.push(Prim::Tri { v: [a, b, c], provoking: p, edges, flags, first })
    };
    match mode {
        GL_POINTS => out.extend((0..n).map(|v| Prim::Point { v })),
        GL_LINES => {
            for i in 0..n / 2 {
                out.push(Prim::Line { v: [2 * i, 2 * i + 1], provoking: 2 * i + 1, restart: true });
            }
        }
        GL_LINE_STRIP | GL_LINE_LOOP => {
            if n < 2 {
                return;
            }
            for i in 0..n - 1 {
                out.push(Prim::Line { v: [i, i + 1], provoking: i + 1, restart: i == 0 });
            }
            if mode == GL_LINE_LOOP {
                out.push(Prim::Line { v: [n - 1, 0], provoking: 0, restart: false });
            }
        }
        GL_TRIANGLES => {
            for i in 0..n / 3 {
                tri(out, 3 * i, 3 * i + 1, 3 * i + 2, 3 * i + 2, 0b111, true);
            }
        }
        GL_TRIANGLE_STRIP => {
            for i in 0..n.saturating_sub(2) {
                if i % 2 == 0 {
                    tri(out, i, i + 1, i + 2, i + 2, 0b111, false);
                } else {
                    tri(out, i + 1, i, i + 2, i + 2, 0b111, false);
                }
            }
        }
        GL_TRIANGLE_FAN => {
            for i in 0..n.saturating_sub(2) {
                tri(out, 0, i + 1, i + 2, i + 2, 0b111, false);
            }
        }
        GL_QUADS => {
            for q in 0..n / 4 {
                let b = 4 * q;
                if split.quads_13 {
                    // Edges 0-1, 3-0 | 1-2, 2-3; the diagonal 1-3 is not drawn.
                    tri(out, b, b + 1, b + 3, b + 3, 0b101, true);
                    tri(out, b + 1, b + 2, b + 3, b + 3, 0b011, true);
                } else {
                    // Edges 0-1, 1-2 | 2-3, 3-0; the diagonal 0-2 is not drawn.
                    tri(out, b, b + 1, b + 2, b + 3, 0b011, true);
                    tri(out, b, b + 2, b + 3, b + 3, 0b110, true);
                }
            }
        }
        GL_QUAD_STRIP => {
            for q in 0..(n / 2).saturating_sub(1) {
                // Quad (2q, 2q+1, 2q+3, 2q+2); provoking vertex 2q+3.
                let (a, b, c, d) = (2 * q, 2 * q + 1, 2 * q + 3, 2 * q + 2);
                // Quad strips draw all four edges of each quad (edge flags do not apply).
                if split.mesh {
                    // As a triangle strip's (a, b, d) and (d, b, c): edges a-b, d-a | b-c, c-d.
                    tri(out, a, b, d, c, 0b101, false);
                    tri(out, d, b, c, c, 0b110, false);
                } else {
                    tri(out, a, b, c, c, 0b011, false);
                    tri(out, a, c, d, c, 0b110, false);
                }
            }
        }
        GL_POLYGON => {
            let last = n.saturating_sub(2);
            for i in 1..n.saturating_sub(1) {
                // Fan triangle (0, i, i+1): edge 0-i is the polygon's first edge only for
                // i = 1, edge (i+1)-0 its last only for the last triangle.
                let e = 0b010 | ((i == 1) as u8) | (((i == last) as u8) << 2);
                tri(out, 0, i, i + 1, 0, e, true);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn provoking(mode: GLenum, n: usize) -> Vec<usize> {
        let mut v = Vec::new();
        assemble(mode, n, Split::default(), &mut v);
        v.iter()
            .map(|p| match p {
                Prim::Point { v } => *v,
                Prim::Line { provoking, .. } | Prim::Tri { provoking, .. } => *provoking,
            })
            .collect()
    }

    #[test]
    fn provoking_vertices_follow_table_2_x() {
        // 1-based table of 2.14.7 converted to 0-based indices.
        assert_eq!(provoking(GL_LINE_STRIP, 4), vec![1, 2, 3]);
        assert_eq!(provoking(GL_LINES, 5), vec![1, 3]);
        assert_eq!(provoking(GL_TRIANGLE_STRIP, 5), vec![2, 3, 4]);
        assert_eq!(provoking(GL_TRIANGLE_FAN, 5), vec![2, 3, 4]);
        assert_eq!(provoking(GL_TRIANGLES, 7), vec![2, 5]);
        assert_eq!(provoking(GL_QUAD_STRIP, 6), vec![3, 3, 5, 5]);
        assert_eq!(provoking(GL_QUADS, 9), vec![3, 3, 7, 7]);
        assert_eq!(provoking(GL_POLYGON, 5), vec![0, 0, 0]);
    }

    /// (vertices, boundary-edge mask, provoking vertex) of each triangle.
    fn tris(mode: GLenum, n: usize, split: Split) -> Vec<([usize; 3], u8, usize)> {
        let mut v = Vec::new();
        assemble(mode, n, split, &mut v);
        v.iter()
            .filter_map(|p| match *p {
                Prim::Tri { v, edges, provoking, .. } => Some((v, edges, provoking)),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn quads_split_as_mesa() {
        let plain = Split::default();
        assert_eq!(tris(GL_QUADS, 4, plain), vec![([0, 1, 2], 0b011, 3), ([0, 2, 3], 0b110, 3)]);
        let indexed = Split { quads_13: true, mesh: false };
        assert_eq!(tris(GL_QUADS, 4, indexed), vec![([0, 1, 3], 0b101, 3), ([1, 2, 3], 0b011, 3)]);
        // Quad strip cell (0, 1, 3, 2): along 0-3, or along 1-2 for a mesh (as the triangle
        // strip 0 1 2 3), the quad's four edges drawn, the diagonal not, vertex 3 provoking.
        assert_eq!(tris(GL_QUAD_STRIP, 4, plain), vec![([0, 1, 3], 0b011, 3), ([0, 3, 2], 0b110, 3)]);
        assert_eq!(tris(GL_QUAD_STRIP, 4, indexed), tris(GL_QUAD_STRIP, 4, plain));
        let mesh = Split { quads_13: false, mesh: true };
        assert_eq!(tris(GL_QUAD_STRIP, 6, mesh)[..2], [([0, 1, 2], 0b101, 3), ([2, 1, 3], 0b110, 3)]);
        assert_eq!(tris(GL_QUAD_STRIP, 6, mesh)[2..], [([2, 3, 4], 0b101, 5), ([4, 3, 5], 0b110, 5)]);
        assert_eq!(tris(GL_QUADS, 4, mesh), tris(GL_QUADS, 4, plain));
    }

    #[test]
    fn incomplete_primitives_are_ignored() {
        let mut v = Vec::new();
        assemble(GL_TRIANGLES, 5, Split::default(), &mut v);
        assert_eq!(v.len(), 1);
        v.clear();
        assemble(GL_QUADS, 7, Split::default(), &mut v);
        assert_eq!(v.len(), 2);
        v.clear();
        assemble(GL_POLYGON, 2, Split::default(), &mut v);
        assert!(v.is_empty());
        v.clear();
        assemble(GL_QUAD_STRIP, 5, Split::default(), &mut v);
        assert_eq!(v.len(), 2);
    }
}
