//! GLUT's geometric objects, drawn with glBegin/glEnd and the normals GLUT defines: unit
//! position vectors on the sphere, the surface normal on cones, tori and cylinders, one
//! normal per face on the cube and the Platonic solids. Sizes and orientations follow GLUT
//! (spheres, cones, tori and cylinders around the z axis; the cone's base at z = 0; the
//! tetrahedron and dodecahedron of circumradius sqrt(3), octahedron and icosahedron of 1,
//! freeglut's rhombic dodecahedron with its 4-valent vertices at distance 1, freeglut's
//! Sierpinski sponge of circumradius-1 tetrahedra).

use crate::gl::api;
use crate::guard;
use std::f64::consts::PI;
use std::sync::OnceLock;

const GL_LINE_LOOP: u32 = 2;
const GL_LINE_STRIP: u32 = 3;
const GL_TRIANGLES: u32 = 4;
const GL_TRIANGLE_FAN: u32 = 6;
const GL_QUADS: u32 = 7;
const GL_QUAD_STRIP: u32 = 8;
const GL_POLYGON: u32 = 9;

type V = [f64; 3];
/// A face: outward normal and vertices counter-clockwise from outside.
type Face = (V, Vec<V>);

fn begin(mode: u32) {
    // SAFETY: GL calls; GLUT's objects are drawn with a current context (API contract).
    unsafe { (api().glBegin)(mode) }
}
fn end() {
    // SAFETY: as above.
    unsafe { (api().glEnd)() }
}
fn n(v: V) {
    // SAFETY: as above.
    unsafe { (api().glNormal3d)(v[0], v[1], v[2]) }
}
fn v(p: V) {
    // SAFETY: as above.
    unsafe { (api().glVertex3d)(p[0], p[1], p[2]) }
}

fn scale(a: V, s: f64) -> V {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: V, b: V) -> V {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn normalize(a: V) -> V {
    let l = dot(a, a).sqrt();
    if l > 0.0 {
        scale(a, 1.0 / l)
    } else {
        a
    }
}

/// Point of the unit sphere at stack `i` of `stacks` (from +z to -z) and slice `j`.
fn sphere_point(i: i32, stacks: i32, j: i32, slices: i32) -> V {
    let phi = PI * i as f64 / stacks as f64;
    let theta = 2.0 * PI * j as f64 / slices as f64;
    [phi.sin() * theta.cos(), phi.sin() * theta.sin(), phi.cos()]
}

fn sphere(r: f64, slices: i32, stacks: i32, wire: bool) {
    if slices < 1 || stacks < 1 {
        return;
    }
    if wire {
        for i in 1..stacks {
            begin(GL_LINE_LOOP);
            for j in 0..slices {
                let p = sphere_point(i, stacks, j, slices);
                n(p);
                v(scale(p, r));
            }
            end();
        }
        for j in 0..slices {
            begin(GL_LINE_STRIP);
            for i in 0..=stacks {
                let p = sphere_point(i, stacks, j, slices);
                n(p);
                v(scale(p, r));
            }
            end();
        }
        return;
    }
    for i in 0..stacks {
        begin(GL_QUAD_STRIP);
        for j in 0..=slices {
            for k in [i, i + 1] {
                let p = sphere_point(k, stacks, j, slices);
                n(p);
                v(scale(p, r));
            }
        }
        end();
    }
}

fn cone(base: f64, height: f64, slices: i32, stacks: i32, wire: bool) {
    if slices < 1 || stacks < 1 {
        return;
    }
    let len = (height * height + base * base).sqrt();
    let (nz, nr) = if len > 0.0 { (base / len, height / len) } else { (0.0, 1.0) };
    let ring = |j: i32| {
        let t = 2.0 * PI * j as f64 / slices as f64;
        (t.cos(), t.sin())
    };
    if wire {
        for i in 0..stacks {
            let z = height * i as f64 / stacks as f64;
            let r = base * (1.0 - i as f64 / stacks as f64);
            begin(GL_LINE_LOOP);
            for j in 0..slices {
                let (c, s) = ring(j);
                n([c * nr, s * nr, nz]);
                v([c * r, s * r, z]);
            }
            end();
        }
        begin(0x0001); // GL_LINES: base to apex along each slice
        for j in 0..slices {
            let (c, s) = ring(j);
            n([c * nr, s * nr, nz]);
            v([c * base, s * base, 0.0]);
            v([0.0, 0.0, height]);
        }
        end();
        return;
    }
    // Base, facing -z.
    begin(GL_TRIANGLE_FAN);
    n([0.0, 0.0, -1.0]);
    v([0.0, 0.0, 0.0]);
    for j in (0..=slices).rev() {
        let (c, s) = ring(j);
        v([c * base, s * base, 0.0]);
    }
    end();
    for i in 0..stacks {
        let (z0, z1) = (height * i as f64 / stacks as f64, height * (i + 1) as f64 / stacks as f64);
        let (r0, r1) = (base * (1.0 - i as f64 / stacks as f64), base * (1.0 - (i + 1) as f64 / stacks as f64));
        begin(GL_QUAD_STRIP);
        for j in 0..=slices {
            let (c, s) = ring(j);
            n([c * nr, s * nr, nz]);
            v([c * r0, s * r0, z0]);
            v([c * r1, s * r1, z1]);
        }
        end();
    }
}

fn torus(inner: f64, outer: f64, sides: i32, rings: i32, wire: bool) {
    if sides < 1 || rings < 1 {
        return;
    }
    // Ring angle u around z, side angle w around the tube.
    let point = |ui: i32, wi: i32| -> (V, V) {
        let u = 2.0 * PI * ui as f64 / rings as f64;
        let w = 2.0 * PI * wi as f64 / sides as f64;
        let nrm = [w.cos() * u.cos(), w.cos() * u.sin(), w.sin()];
        let r = outer + inner * w.cos();
        (nrm, [r * u.cos(), r * u.sin(), inner * w.sin()])
    };
    if wire {
        for ui in 0..rings {
            begin(GL_LINE_LOOP);
            for wi in 0..sides {
                let (nn, p) = point(ui, wi);
                n(nn);
                v(p);
            }
            end();
        }
        for wi in 0..sides {
            begin(GL_LINE_LOOP);
            for ui in 0..rings {
                let (nn, p) = point(ui, wi);
                n(nn);
                v(p);
            }
            end();
        }
        return;
    }
    for ui in 0..rings {
        begin(GL_QUAD_STRIP);
        for wi in 0..=sides {
            for k in [ui + 1, ui] {
                let (nn, p) = point(k, wi);
                n(nn);
                v(p);
            }
        }
        end();
    }
}

fn cylinder(r: f64, height: f64, slices: i32, stacks: i32, wire: bool) {
    if slices < 1 || stacks < 1 {
        return;
    }
    let ring = |j: i32| {
        let t = 2.0 * PI * j as f64 / slices as f64;
        (t.cos(), t.sin())
    };
    if wire {
        for i in 0..=stacks {
            let z = height * i as f64 / stacks as f64;
            begin(GL_LINE_LOOP);
            for j in 0..slices {
                let (c, s) = ring(j);
                n([c, s, 0.0]);
                v([c * r, s * r, z]);
            }
            end();
        }
        begin(0x0001);
        for j in 0..slices {
            let (c, s) = ring(j);
            n([c, s, 0.0]);
            v([c * r, s * r, 0.0]);
            v([c * r, s * r, height]);
        }
        end();
        return;
    }
    for (z, nz) in [(0.0, -1.0), (height, 1.0)] {
        begin(GL_TRIANGLE_FAN);
        n([0.0, 0.0, nz]);
        v([0.0, 0.0, z]);
        for k in 0..=slices {
            let j = if nz < 0.0 { slices - k } else { k };
            let (c, s) = ring(j);
            v([c * r, s * r, z]);
        }
        end();
    }
    for i in 0..stacks {
        let (z0, z1) = (height * i as f64 / stacks as f64, height * (i + 1) as f64 / stacks as f64);
        begin(GL_QUAD_STRIP);
        for j in 0..=slices {
            let (c, s) = ring(j);
            n([c, s, 0.0]);
            v([c * r, s * r, z0]);
            v([c * r, s * r, z1]);
        }
        end();
    }
}

fn cube(size: f64, wire: bool) {
    let h = size / 2.0;
    // Each face: its normal and its corners counter-clockwise seen from outside.
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let mut nrm = [0.0; 3];
            nrm[axis] = sign;
            let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner = |u: f64, w: f64| {
                let mut p = [0.0; 3];
                p[axis] = sign * h;
                p[a] = u * h;
                p[b] = w * h;
                p
            };
            let quad = if sign > 0.0 {
                [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)]
            } else {
                [corner(-1.0, -1.0), corner(-1.0, 1.0), corner(1.0, 1.0), corner(1.0, -1.0)]
            };
            begin(if wire { GL_LINE_LOOP } else { GL_QUADS });
            n(nrm);
            for p in quad {
                v(p);
            }
            end();
        }
    }
}

/// The faces of the convex hull of `verts` (all on a sphere around the origin), each with
/// its outward normal and its vertices counter-clockwise seen from outside. Found, rather
/// than typed in, from the planes through three vertices with all others behind them.
fn hull_faces(verts: &[V]) -> Vec<Face> {
    let eps = 1e-9;
    let mut faces: Vec<Face> = Vec::new();
    for i in 0..verts.len() {
        for j in i + 1..verts.len() {
            for k in j + 1..verts.len() {
                let mut nrm = normalize(cross(sub(verts[j], verts[i]), sub(verts[k], verts[i])));
                if dot(nrm, verts[i]) < 0.0 {
                    nrm = scale(nrm, -1.0);
                }
                let d = dot(nrm, verts[i]);
                if verts.iter().any(|&p| dot(nrm, p) > d + eps) {
                    continue;
                }
                if faces.iter().any(|(m, _)| dot(*m, nrm) > 1.0 - eps) {
                    continue;
                }
                let mut on: Vec<V> = verts.iter().copied().filter(|&p| (dot(nrm, p) - d).abs() <= eps).collect();
                let c = scale(
                    on.iter().fold([0.0; 3], |a, p| [a[0] + p[0], a[1] + p[1], a[2] + p[2]]),
                    1.0 / on.len() as f64,
                );
                let e0 = normalize(sub(on[0], c));
                let e1 = cross(nrm, e0);
                on.sort_by(|&p, &q| {
                    let ang = |x: V| dot(sub(x, c), e1).atan2(dot(sub(x, c), e0));
                    ang(p).partial_cmp(&ang(q)).unwrap_or(std::cmp::Ordering::Equal)
                });
                faces.push((nrm, on));
            }
        }
    }
    faces
}

#[derive(Clone, Copy)]
enum Solid {
    Tetrahedron,
    Octahedron,
    Icosahedron,
    Dodecahedron,
    RhombicDodecahedron,
}

fn solid_faces(s: Solid) -> &'static [Face] {
    static CACHE: [OnceLock<Vec<Face>>; 5] = [const { OnceLock::new() }; 5];
    CACHE[s as usize].get_or_init(|| {
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        let verts: Vec<V> = match s {
            Solid::Tetrahedron => vec![[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]],
            Solid::Octahedron => {
                vec![
                    [1.0, 0.0, 0.0],
                    [-1.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0],
                    [0.0, -1.0, 0.0],
                    [0.0, 0.0, 1.0],
                    [0.0, 0.0, -1.0],
                ]
            }
            Solid::Icosahedron => {
                let mut v = Vec::new();
                for a in [-1.0, 1.0] {
                    for b in [-phi, phi] {
                        v.push(normalize([0.0, a, b]));
                        v.push(normalize([a, b, 0.0]));
                        v.push(normalize([b, 0.0, a]));
                    }
                }
                v
            }
            Solid::Dodecahedron => {
                let mut v = Vec::new();
                for x in [-1.0, 1.0] {
                    for y in [-1.0, 1.0] {
                        for z in [-1.0, 1.0] {
                            v.push([x, y, z]);
                        }
                    }
                }
                for a in [-1.0 / phi, 1.0 / phi] {
                    for b in [-phi, phi] {
                        v.push([0.0, a, b]);
                        v.push([a, b, 0.0]);
                        v.push([b, 0.0, a]);
                    }
                }
                v
            }
            Solid::RhombicDodecahedron => {
                // freeglut's: a unit cube turned 45 degrees about z (its corners at distance
                // sqrt(3)/2) and the six points at distance 1 on its face normals.
                let c = std::f64::consts::FRAC_1_SQRT_2;
                let mut v = vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
                for (x, y) in [(c, c), (-c, c), (-c, -c), (c, -c)] {
                    v.push([x, y, 0.0]);
                }
                for z in [0.5, -0.5] {
                    for (x, y) in [(c, 0.0), (0.0, c), (-c, 0.0), (0.0, -c)] {
                        v.push([x, y, z]);
                    }
                }
                v
            }
        };
        hull_faces(&verts)
    })
}

fn draw_solid(s: Solid, wire: bool) {
    for (nrm, poly) in solid_faces(s) {
        begin(if wire { GL_LINE_LOOP } else { GL_POLYGON });
        n(*nrm);
        for &p in poly {
            v(p);
        }
        end();
    }
}

/// freeglut's tetrahedron for the Sierpinski sponge: circumradius 1, a vertex on +x, the
/// opposite face in the plane x = -1/3 with a vertex in the xy plane (y > 0).
fn sponge_tetrahedron() -> [V; 4] {
    let (r2, r6) = (2f64.sqrt(), 6f64.sqrt());
    [
        [1.0, 0.0, 0.0],
        [-1.0 / 3.0, 2.0 * r2 / 3.0, 0.0],
        [-1.0 / 3.0, -r2 / 3.0, r6 / 3.0],
        [-1.0 / 3.0, -r2 / 3.0, -r6 / 3.0],
    ]
}

/// The faces of that tetrahedron: face `i` is opposite vertex `i`, its outward normal is
/// `-vertex i`, its vertices are the other three in index order, the last two swapped where
/// that is needed to wind them counter-clockwise seen from outside.
fn sponge_faces() -> [(V, [usize; 3]); 4] {
    let t = sponge_tetrahedron();
    std::array::from_fn(|i| {
        let mut f = [0; 3];
        for (k, j) in (0..4).filter(|&j| j != i).enumerate() {
            f[k] = j;
        }
        let nrm = scale(t[i], -1.0);
        if dot(cross(sub(t[f[1]], t[f[0]]), sub(t[f[2]], t[f[0]])), nrm) < 0.0 {
            f.swap(1, 2);
        }
        (nrm, f)
    })
}

/// freeglut's Sierpinski sponge: level 0 is the tetrahedron scaled by `s` about `off`; level
/// n is four level n-1 sponges of half the scale, one at each vertex (sponge `i` shares
/// vertex `i`). A negative level draws nothing.
fn sponge(levels: i32, off: V, s: f64, wire: bool) {
    let t = sponge_tetrahedron();
    if levels > 0 {
        for p in t {
            let o = [off[0] + p[0] * s / 2.0, off[1] + p[1] * s / 2.0, off[2] + p[2] * s / 2.0];
            sponge(levels - 1, o, s / 2.0, wire);
        }
        return;
    }
    if levels < 0 {
        return;
    }
    let at = |k: usize| [off[0] + s * t[k][0], off[1] + s * t[k][1], off[2] + s * t[k][2]];
    if !wire {
        begin(GL_TRIANGLES);
    }
    for (nrm, f) in sponge_faces() {
        if wire {
            begin(GL_LINE_LOOP);
        }
        n(nrm);
        for k in f {
            v(at(k));
        }
        if wire {
            end();
        }
    }
    if !wire {
        end();
    }
}

fn sponge_entry(levels: i32, offset: *const f64, s: f64, wire: bool) {
    let off = if offset.is_null() {
        [0.0; 3]
    } else {
        // SAFETY: a non-null offset points at three doubles (API contract).
        unsafe { [*offset, *offset.add(1), *offset.add(2)] }
    };
    sponge(levels, off, s, wire)
}

#[no_mangle]
pub unsafe extern "C" fn glutSolidSierpinskiSponge(levels: i32, offset: *const f64, s: f64) {
    guard(|| sponge_entry(levels, offset, s, false))
}
#[no_mangle]
pub unsafe extern "C" fn glutWireSierpinskiSponge(levels: i32, offset: *const f64, s: f64) {
    guard(|| sponge_entry(levels, offset, s, true))
}

const GL_LINE: u32 = 0x1B01;
const GL_FILL: u32 = 0x1B02;
const GL_ENABLE_BIT: u32 = 0x0000_2000;
const GL_EVAL_BIT: u32 = 0x0001_0000;
const GL_AUTO_NORMAL: u32 = 0x0D80;
const GL_NORMALIZE: u32 = 0x0BA1;
const GL_MAP2_VERTEX_3: u32 = 0x0DB7;
const GL_MAP2_TEXTURE_COORD_2: u32 = 0x0DB4;

/// GLUT 3.7's teapot: the 32 Utah teapot patches (teapot_gen.rs, from Debian's
/// povray-examples) evaluated by GL on a `grid` x `grid` mesh (glMap2/glMapGrid2/
/// glEvalMesh2) with GL_AUTO_NORMAL and GL_NORMALIZE, texture coordinates (s, t) = (u, v)
/// over each patch; the teapot stood up (rotated -90 degrees about x, z up becoming y up),
/// scaled by size/2 and lowered 1.5 units of its own so that it sits around the origin.
/// The enables and evaluator state are restored afterwards. As GLUT documents, the
/// polygons wind clockwise seen from outside (the normals point outwards).
fn teapot(size: f64, grid: i32, mode: u32) {
    let api = api();
    const TEX: [f32; 8] = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    // SAFETY: GL calls with a current context (API contract); every pointer is to 16
    // three-float control points (ustride 3, vstride 12, order 4) or the 2x2 texture
    // coordinate map (ustride 2, vstride 4, order 2), alive for the call.
    unsafe {
        (api.glPushAttrib)(GL_ENABLE_BIT | GL_EVAL_BIT);
        (api.glEnable)(GL_AUTO_NORMAL);
        (api.glEnable)(GL_NORMALIZE);
        (api.glEnable)(GL_MAP2_VERTEX_3);
        (api.glEnable)(GL_MAP2_TEXTURE_COORD_2);
        (api.glPushMatrix)();
        (api.glRotated)(270.0, 1.0, 0.0, 0.0);
        (api.glScaled)(0.5 * size, 0.5 * size, 0.5 * size);
        (api.glTranslated)(0.0, 0.0, -1.5);
        for patch in &crate::teapot_gen::TEAPOT {
            (api.glMap2f)(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 4, 0.0, 1.0, 12, 4, patch.as_ptr().cast());
            (api.glMap2f)(GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, 0.0, 1.0, 4, 2, TEX.as_ptr());
            (api.glMapGrid2d)(grid, 0.0, 1.0, grid, 0.0, 1.0);
            (api.glEvalMesh2)(mode, 0, grid, 0, grid);
        }
        (api.glPopMatrix)();
        (api.glPopAttrib)();
    }
}

#[no_mangle]
pub extern "C" fn glutSolidTeapot(size: f64) {
    guard(|| teapot(size, 14, GL_FILL))
}
#[no_mangle]
pub extern "C" fn glutWireTeapot(size: f64) {
    guard(|| teapot(size, 10, GL_LINE))
}

#[no_mangle]
pub extern "C" fn glutSolidSphere(r: f64, slices: i32, stacks: i32) {
    guard(|| sphere(r, slices, stacks, false))
}
#[no_mangle]
pub extern "C" fn glutWireSphere(r: f64, slices: i32, stacks: i32) {
    guard(|| sphere(r, slices, stacks, true))
}
#[no_mangle]
pub extern "C" fn glutSolidCone(base: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| cone(base, height, slices, stacks, false))
}
#[no_mangle]
pub extern "C" fn glutWireCone(base: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| cone(base, height, slices, stacks, true))
}
#[no_mangle]
pub extern "C" fn glutSolidTorus(inner: f64, outer: f64, sides: i32, rings: i32) {
    guard(|| torus(inner, outer, sides, rings, false))
}
#[no_mangle]
pub extern "C" fn glutWireTorus(inner: f64, outer: f64, sides: i32, rings: i32) {
    guard(|| torus(inner, outer, sides, rings, true))
}
#[no_mangle]
pub extern "C" fn glutSolidCylinder(r: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| cylinder(r, height, slices, stacks, false))
}
#[no_mangle]
pub extern "C" fn glutWireCylinder(r: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| cylinder(r, height, slices, stacks, true))
}
#[no_mangle]
pub extern "C" fn glutSolidCube(size: f64) {
    guard(|| cube(size, false))
}
#[no_mangle]
pub extern "C" fn glutWireCube(size: f64) {
    guard(|| cube(size, true))
}

macro_rules! solids {
    ($($solid:ident, $wire:ident, $kind:ident);* $(;)?) => {$(
        #[no_mangle]
        pub extern "C" fn $solid() {
            guard(|| draw_solid(Solid::$kind, false))
        }
        #[no_mangle]
        pub extern "C" fn $wire() {
            guard(|| draw_solid(Solid::$kind, true))
        }
    )*};
}

solids! {
    glutSolidTetrahedron, glutWireTetrahedron, Tetrahedron;
    glutSolidOctahedron, glutWireOctahedron, Octahedron;
    glutSolidIcosahedron, glutWireIcosahedron, Icosahedron;
    glutSolidDodecahedron, glutWireDodecahedron, Dodecahedron;
    glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron, RhombicDodecahedron;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn platonic_face_counts_and_outward_normals() {
        for (s, faces, sides) in [
            (Solid::Tetrahedron, 4, 3),
            (Solid::Octahedron, 8, 3),
            (Solid::Icosahedron, 20, 3),
            (Solid::Dodecahedron, 12, 5),
            (Solid::RhombicDodecahedron, 12, 4),
        ] {
            let f = solid_faces(s);
            assert_eq!(f.len(), faces);
            for (nrm, poly) in f {
                assert_eq!(poly.len(), sides);
                // Counter-clockwise from outside: the polygon's own normal agrees.
                let pn = cross(sub(poly[1], poly[0]), sub(poly[2], poly[0]));
                assert!(dot(pn, *nrm) > 0.0);
            }
        }
        // Circumradii: sqrt(3) for the tetrahedron and dodecahedron, 1 for the others.
        let r = |s| dot(solid_faces(s)[0].1[0], solid_faces(s)[0].1[0]).sqrt();
        assert!((r(Solid::Tetrahedron) - 3f64.sqrt()).abs() < 1e-12);
        assert!((r(Solid::Dodecahedron) - 3f64.sqrt()).abs() < 1e-12);
        assert!((r(Solid::Icosahedron) - 1.0).abs() < 1e-12);
        // The sponge's tetrahedron: regular (edge sqrt(8/3) for circumradius 1), faces wound
        // counter-clockwise from outside around their outward normals -v_i.
        let t = sponge_tetrahedron();
        for a in 0..4 {
            assert!((dot(t[a], t[a]) - 1.0).abs() < 1e-12);
            for b in a + 1..4 {
                assert!((dot(sub(t[a], t[b]), sub(t[a], t[b])) - 8.0 / 3.0).abs() < 1e-12);
            }
        }
        for (nrm, f) in sponge_faces() {
            let pn = cross(sub(t[f[1]], t[f[0]]), sub(t[f[2]], t[f[0]]));
            assert!(dot(pn, nrm) > 0.0 && (dot(nrm, nrm) - 1.0).abs() < 1e-12);
        }
        // The rhombic dodecahedron's faces are rhombi: four equal sides.
        for (_, poly) in solid_faces(Solid::RhombicDodecahedron) {
            let side = |a: V, b: V| dot(sub(a, b), sub(a, b)).sqrt();
            let s0 = side(poly[0], poly[1]);
            for k in 1..4 {
                assert!((side(poly[k], poly[(k + 1) % 4]) - s0).abs() < 1e-12);
            }
        }
    }
}
