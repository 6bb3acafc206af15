//! Matrix stacks (2.11.2) and the matrix constructors of glRotate/glFrustum/glOrtho.

use glam::{Mat4, Vec3};

/// A matrix stack with a fixed maximum depth.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max: usize,
}

impl MatrixStack {
    pub fn new(max: usize) -> Self {
        MatrixStack { stack: vec![Mat4::IDENTITY], max }
    }
    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("stack never empty")
    }
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack.last_mut().expect("stack never empty")
    }
    pub fn depth(&self) -> usize {
        self.stack.len()
    }
    pub fn max_depth(&self) -> usize {
        self.max
    }
    /// False on overflow (the caller reports GL_STACK_OVERFLOW).
    pub fn push(&mut self) -> bool {
        if self.stack.len() >= self.max {
            return false;
        }
        let t = *self.top();
        self.stack.push(t);
        true
    }
    /// False on underflow.
    pub fn pop(&mut self) -> bool {
        if self.stack.len() <= 1 {
            return false;
        }
        self.stack.pop();
        true
    }
}

/// glRotate's matrix (2.11.2). Rotations about a coordinate axis are built exactly, as Mesa
/// does, so that e.g. a 90 degree turn about z has exact zero entries off the axis terms.
pub fn rotation(angle_deg: f64, x: f64, y: f64, z: f64) -> Mat4 {
    let rad = angle_deg * std::f64::consts::PI / 180.0;
    let (s, c) = (rad.sin() as f32, rad.cos() as f32);
    let (x, y, z) = (x as f32, y as f32, z as f32);
    if x == 0.0 && y == 0.0 && z != 0.0 {
        let s = if z < 0.0 { -s } else { s };
        return Mat4::from_cols_array(&[c, s, 0.0, 0.0, -s, c, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    }
    if x == 0.0 && z == 0.0 && y != 0.0 {
        let s = if y < 0.0 { -s } else { s };
        return Mat4::from_cols_array(&[c, 0.0, -s, 0.0, 0.0, 1.0, 0.0, 0.0, s, 0.0, c, 0.0, 0.0, 0.0, 0.0, 1.0]);
    }
    if y == 0.0 && z == 0.0 && x != 0.0 {
        let s = if x < 0.0 { -s } else { s };
        return Mat4::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 0.0, c, s, 0.0, 0.0, -s, c, 0.0, 0.0, 0.0, 0.0, 1.0]);
    }
    let len = (x * x + y * y + z * z).sqrt();
    if !len.is_finite() || len <= 0.0 {
        // A zero (or non-finite) axis: GL leaves the result undefined; identity is harmless.
        return Mat4::IDENTITY;
    }
    let a = Vec3::new(x / len, y / len, z / len);
    let (x, y, z) = (a.x, a.y, a.z);
    let t = 1.0 - c;
    Mat4::from_cols_array(&[
        x * x * t + c,
        y * x * t + z * s,
        x * z * t - y * s,
        0.0,
        x * y * t - z * s,
        y * y * t + c,
        y * z * t + x * s,
        0.0,
        x * z * t + y * s,
        y * z * t - x * s,
        z * z * t + c,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ])
}

/// glFrustum's matrix, computed in f64 and rounded once.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        2.0 * n / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 * n / (t - b),
        0.0,
        0.0,
        (r + l) / (r - l),
        (t + b) / (t - b),
        -(f + n) / (f - n),
        -1.0,
        0.0,
        0.0,
        -2.0 * f * n / (f - n),
        0.0,
    ];
    Mat4::from_cols_array(&m.map(|v| v as f32))
}

/// glOrtho's matrix, computed in f64 and rounded once.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        2.0 / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 / (t - b),
        0.0,
        0.0,
        0.0,
        0.0,
        -2.0 / (f - n),
        0.0,
        -(r + l) / (r - l),
        -(t + b) / (t - b),
        -(f + n) / (f - n),
        1.0,
    ];
    Mat4::from_cols_array(&m.map(|v| v as f32))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stack_limits() {
        let mut s = MatrixStack::new(3);
        assert!(s.push() && s.push());
        assert!(!s.push());
        assert_eq!(s.depth(), 3);
        assert!(s.pop() && s.pop());
        assert!(!s.pop());
    }

    #[test]
    fn rotate_z_90_is_exact_axis_swap() {
        let m = rotation(90.0, 0.0, 0.0, 1.0);
        let v = m * glam::Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!(v.x.abs() < 1e-7 && (v.y - 1.0).abs() < 1e-7);
    }

    #[test]
    fn ortho_pixel_mapping() {
        let m = ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
        let v = m * glam::Vec4::new(64.0, 0.0, 0.5, 1.0);
        assert_eq!((v.x, v.y, v.z), (1.0, -1.0, -0.5));
    }
}
