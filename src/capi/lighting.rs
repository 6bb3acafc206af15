//! Lighting entry points (2.14): glLight*, glLightModel*, glMaterial*, glColorMaterial and
//! their queries. Integer forms of colors map the full integer range to [-1, 1] (2.14.2);
//! other integer parameters convert directly.

use super::{
    read_params_f, read_params_i, with_ctx_list, with_ctx_list_outside, with_ctx_list_outside_quiet, with_ctx_outside,
};
use crate::context::Context;
use crate::gl::*;
use crate::vertex::lighting::state::{material_bits, Material, MAT_AMBIENT, MAT_DIFFUSE, MAX_LIGHTS};
use glam::{Mat3, Vec3, Vec4};

/// Values glLight*v reads: none for a name glLight does not take (it raises
/// GL_INVALID_ENUM), so an invalid name never makes softgl read past what the caller passed.
pub(crate) fn light_count(pname: GLenum) -> usize {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => 4,
        GL_SPOT_DIRECTION => 3,
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => 1,
        _ => 0,
    }
}

/// Values glMaterial*v reads, as [`light_count`].
pub(crate) fn material_count(pname: GLenum) -> usize {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => 4,
        GL_COLOR_INDEXES => 3,
        GL_SHININESS => 1,
        _ => 0,
    }
}

/// Values glLightModel*v reads, as [`light_count`].
pub(crate) fn light_model_count(pname: GLenum) -> usize {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => 4,
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => 1,
        _ => 0,
    }
}

fn is_color(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE | GL_LIGHT_MODEL_AMBIENT
    )
}

fn light(c: &mut Context, l: GLenum, pname: GLenum, v: [f32; 4]) {
    let i = l.wrapping_sub(GL_LIGHT0) as usize;
    if i >= MAX_LIGHTS {
        return c.set_error(GL_INVALID_ENUM);
    }
    let mv = *c.modelview.top();
    let li = &mut c.lighting_mut().lights[i];
    match pname {
        GL_AMBIENT => li.ambient = v,
        GL_DIFFUSE => li.diffuse = v,
        GL_SPECULAR => li.specular = v,
        // Stored in eye coordinates, transformed when specified (2.14.2).
        GL_POSITION => li.position = (mv * Vec4::from_array(v)).to_array(),
        GL_SPOT_DIRECTION => li.spot_direction = (Mat3::from_mat4(mv) * Vec3::new(v[0], v[1], v[2])).to_array(),
        GL_SPOT_EXPONENT => {
            if !(0.0..=128.0).contains(&v[0]) {
                return c.set_error(GL_INVALID_VALUE);
            }
            li.spot_exponent = v[0];
        }
        GL_SPOT_CUTOFF => {
            if !((0.0..=90.0).contains(&v[0]) || v[0] == 180.0) {
                return c.set_error(GL_INVALID_VALUE);
            }
            li.spot_cutoff = v[0];
        }
        GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => {
            if v[0] < 0.0 || v[0].is_nan() {
                return c.set_error(GL_INVALID_VALUE);
            }
            li.attenuation[(pname - GL_CONSTANT_ATTENUATION) as usize] = v[0];
        }
        _ => c.set_error(GL_INVALID_ENUM),
    }
}

/// The parameters of a scalar form (glLightf, glLightModeli, glMaterialf, ...) as its vector
/// form receives them. 2.14.2 lets the scalar forms set single-valued parameters only, but
/// Mesa takes a vector parameter there as (param, 0, 0, 0) and programs rely on it (piglit
/// gl-1.0-beginend-coverage does; docs/COVERAGE.md, differences from the spec): the integer
/// forms of colors then convert as the iv forms do.
fn scalar_params(pname: GLenum, param: f64, int: bool) -> [f32; 4] {
    let x = if int && is_color(pname) { ((2.0 * param + 1.0) / 4294967295.0) as f32 } else { param as f32 };
    [x, 0.0, 0.0, 0.0]
}

#[no_mangle]
pub extern "C" fn glLightf(l: GLenum, pname: GLenum, param: GLfloat) {
    let v = scalar_params(pname, param as f64, false);
    with_ctx_list_outside(move |c| light(c, l, pname, v))
}

#[no_mangle]
pub extern "C" fn glLighti(l: GLenum, pname: GLenum, param: GLint) {
    let v = scalar_params(pname, param as f64, true);
    with_ctx_list_outside(move |c| light(c, l, pname, v))
}

#[no_mangle]
pub unsafe extern "C" fn glLightfv(l: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { read_params_f(params, light_count(pname)) } {
        with_ctx_list_outside(move |c| light(c, l, pname, v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightiv(l: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { read_params_i(params, light_count(pname), is_color(pname)) } {
        with_ctx_list_outside(move |c| light(c, l, pname, v))
    }
}

fn light_model(c: &mut Context, pname: GLenum, v: [f32; 4]) {
    c.light_model(pname, v)
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    let v = scalar_params(pname, param as f64, false);
    with_ctx_list_outside(move |c| light_model(c, pname, v))
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    let v = scalar_params(pname, param as f64, true);
    with_ctx_list_outside(move |c| light_model(c, pname, v))
}

#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { read_params_f(params, light_model_count(pname)) } {
        with_ctx_list_outside(move |c| light_model(c, pname, v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { read_params_i(params, light_model_count(pname), is_color(pname)) } {
        with_ctx_list_outside(move |c| light_model(c, pname, v))
    }
}

fn faces(face: GLenum) -> Option<&'static [usize]> {
    match face {
        GL_FRONT => Some(&[0]),
        GL_BACK => Some(&[1]),
        GL_FRONT_AND_BACK => Some(&[0, 1]),
        _ => None,
    }
}

/// glMaterial; allowed between glBegin and glEnd (2.6.3), where it applies to the vertices
/// that follow: the material the vertices collected so far are lit with is kept for them
/// (`Context::material_runs`). The glVertex path is untouched: only glMaterial does work.
fn material(c: &mut Context, face: GLenum, pname: GLenum, v: [f32; 4]) {
    let Some(fs) = faces(face) else { return c.set_error(GL_INVALID_ENUM) };
    if pname == GL_SHININESS && !(0.0..=128.0).contains(&v[0]) {
        return c.set_error(GL_INVALID_VALUE);
    }
    if !matches!(
        pname,
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_SHININESS | GL_AMBIENT_AND_DIFFUSE | GL_COLOR_INDEXES
    ) {
        return c.set_error(GL_INVALID_ENUM);
    }
    if c.begin_mode.is_some() {
        let n = c.batch.len();
        if n > 0 && c.material_runs.last().map_or(true, |r| r.0 < n) {
            c.material_runs.push((n, c.state().lighting.material));
        }
    }
    let cm = c.state().caps.get(GL_COLOR_MATERIAL);
    for &f in fs {
        // As Mesa: while color material is on, glMaterial leaves the parameters it tracks
        // alone (they follow the color), and the others it sets are held pending against a
        // later glEnable(GL_COLOR_MATERIAL) (`context::lighting::MaterialTrack`).
        let tracked = if cm { c.state().lighting.tracked(f) } else { 0 };
        let bits = material_bits(pname) & !tracked;
        c.material_track.pending[f] |= bits;
        let m: &mut Material = &mut c.material_mut()[f];
        match pname {
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE if bits == 0 => {}
            GL_AMBIENT_AND_DIFFUSE if bits != MAT_AMBIENT | MAT_DIFFUSE => {
                if bits & MAT_AMBIENT != 0 {
                    m.ambient = v;
                }
                if bits & MAT_DIFFUSE != 0 {
                    m.diffuse = v;
                }
            }
            GL_AMBIENT => m.ambient = v,
            GL_DIFFUSE => m.diffuse = v,
            GL_SPECULAR => m.specular = v,
            GL_EMISSION => m.emission = v,
            GL_SHININESS => m.shininess = v[0],
            GL_AMBIENT_AND_DIFFUSE => {
                m.ambient = v;
                m.diffuse = v;
            }
            _ => {} // GL_COLOR_INDEXES: color-index lighting is out of scope.
        }
    }
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    let v = scalar_params(pname, param as f64, false);
    with_ctx_list(move |c| material(c, face, pname, v))
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    let v = scalar_params(pname, param as f64, true);
    with_ctx_list(move |c| material(c, face, pname, v))
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { read_params_f(params, material_count(pname)) } {
        with_ctx_list(move |c| material(c, face, pname, v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    if let Some(v) = unsafe { read_params_i(params, material_count(pname), is_color(pname)) } {
        with_ctx_list(move |c| material(c, face, pname, v))
    }
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    with_ctx_list_outside_quiet(move |c| {
        if faces(face).is_none()
            || !matches!(mode, GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE)
        {
            return c.set_error(GL_INVALID_ENUM);
        }
        let l = &c.state().lighting;
        if l.color_material_face == face && l.color_material_mode == mode {
            // As Mesa: nothing changes, nothing is synchronized or copied.
            return;
        }
        c.state_command();
        c.lighting_mut().color_material_face = face;
        c.lighting_mut().color_material_mode = mode;
        if c.state().caps.get(GL_COLOR_MATERIAL) {
            // As Mesa: with color material on, it synchronizes glMaterial and copies the
            // current color into the parameters it now tracks (off, it does neither).
            c.sync_material();
            c.material_track.kept = [0, 0];
            c.track_color_material();
        }
    })
}

fn get_light(c: &mut Context, l: GLenum, pname: GLenum) -> Option<([f32; 4], usize)> {
    let i = l.wrapping_sub(GL_LIGHT0) as usize;
    if i >= MAX_LIGHTS {
        c.set_error(GL_INVALID_ENUM);
        return None;
    }
    let li = c.state().lighting.lights[i];
    let s = |x: f32| [x, 0.0, 0.0, 0.0];
    Some(match pname {
        GL_AMBIENT => (li.ambient, 4),
        GL_DIFFUSE => (li.diffuse, 4),
        GL_SPECULAR => (li.specular, 4),
        GL_POSITION => (li.position, 4),
        GL_SPOT_DIRECTION => ([li.spot_direction[0], li.spot_direction[1], li.spot_direction[2], 0.0], 3),
        GL_SPOT_EXPONENT => (s(li.spot_exponent), 1),
        GL_SPOT_CUTOFF => (s(li.spot_cutoff), 1),
        GL_CONSTANT_ATTENUATION => (s(li.attenuation[0]), 1),
        GL_LINEAR_ATTENUATION => (s(li.attenuation[1]), 1),
        GL_QUADRATIC_ATTENUATION => (s(li.attenuation[2]), 1),
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    })
}

fn get_material(c: &mut Context, face: GLenum, pname: GLenum) -> Option<([f32; 4], usize)> {
    c.sync_material();
    let f = match face {
        GL_FRONT => 0,
        GL_BACK => 1,
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    };
    let m = c.state().lighting.material[f];
    Some(match pname {
        GL_AMBIENT => (m.ambient, 4),
        GL_DIFFUSE => (m.diffuse, 4),
        GL_SPECULAR => (m.specular, 4),
        GL_EMISSION => (m.emission, 4),
        GL_SHININESS => ([m.shininess, 0.0, 0.0, 0.0], 1),
        GL_COLOR_INDEXES => ([0.0, 1.0, 1.0, 0.0], 3),
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    })
}

unsafe fn write_f(out: *mut GLfloat, v: [f32; 4], n: usize) {
    if out.is_null() {
        return;
    }
    for (i, x) in v.iter().enumerate().take(n) {
        // SAFETY: the caller provides room for the parameter's values.
        unsafe { std::ptr::write_unaligned(out.add(i), *x) };
    }
}

unsafe fn write_i(out: *mut GLint, v: [f32; 4], n: usize, color: bool) {
    if out.is_null() {
        return;
    }
    for (i, x) in v.iter().enumerate().take(n) {
        let iv = if color {
            (x.max(-1.0).min(1.0) as f64 * 2147483647.0) as i32
        } else {
            x.round().max(i32::MIN as f32).min(i32::MAX as f32) as i32
        };
        // SAFETY: the caller provides room for the parameter's values.
        unsafe { std::ptr::write_unaligned(out.add(i), iv) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(l: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some((v, n)) = with_ctx_outside(|c| get_light(c, l, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { write_f(params, v, n) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(l: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some((v, n)) = with_ctx_outside(|c| get_light(c, l, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { write_i(params, v, n, is_color(pname)) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some((v, n)) = with_ctx_outside(|c| get_material(c, face, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { write_f(params, v, n) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some((v, n)) = with_ctx_outside(|c| get_material(c, face, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { write_i(params, v, n, is_color(pname)) }
    }
}
