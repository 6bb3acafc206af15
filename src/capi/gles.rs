//! OpenGL ES 1.1 (common profile) entry points that are not plain conversions (those are
//! generated into `gles1_gen.rs`): the single-precision forms of GL 1.x's double commands,
//! the fixed-point commands whose GLfixed argument is an enum or a vector, the fixed-point
//! queries, and OES_point_size_array's pointer.
//!
//! GLfixed is s15.16: a real argument converts with f32 = x / 65536 (computed in f64, exact,
//! then rounded once to f32); an enum or boolean passed in a GLfixed (GL_FOG_MODE,
//! GL_TEXTURE_ENV_MODE, the texture parameters, GL_LIGHT_MODEL_TWO_SIDE) is taken as the
//! integer it is, as Mesa's es1_conversion does. glGetFixedv returns reals as
//! trunc(f * 65536) clamped to the GLfixed range, integers and enums as i << 16 saturated,
//! booleans as 0 or 1 << 16 (what Mesa 22.3 returns, measured); the glGet*xv of parameters
//! return enum-valued parameters unscaled, as Mesa's es1_conversion.

use super::get::query;
use super::{with_ctx, with_ctx_outside};
use crate::context::get::Value;
use crate::gl::*;
use std::ffi::c_void;

/// GLfixed as a float (see the module comment).
fn fx(x: GLfixed) -> f32 {
    (x as f64 / 65536.0) as f32
}

/// A real value as GLfixed: truncated, clamped to the GLfixed range (Mesa's FLOAT_TO_FIXED).
fn to_fixed(v: f64) -> GLfixed {
    let s = v * 65536.0;
    if s.is_nan() {
        0
    } else {
        s.clamp(i32::MIN as f64, i32::MAX as f64) as GLfixed
    }
}

/// Read `n` (at most 16) GLfixed values as floats; `raw` keeps them as integers (enums).
///
/// # Safety
/// `p` is null or points at `n` GLfixed values.
unsafe fn read_fixed(p: *const GLfixed, n: usize, raw: bool) -> Option<[f32; 16]> {
    if p.is_null() {
        return None;
    }
    let mut out = [0f32; 16];
    for (i, o) in out.iter_mut().take(n).enumerate() {
        // SAFETY: per this function's contract.
        let x = unsafe { std::ptr::read_unaligned(p.add(i)) };
        *o = if raw { x as f32 } else { fx(x) };
    }
    Some(out)
}

/// Write `vals` as GLfixed (`raw`: integers unchanged, else scaled).
///
/// # Safety
/// `p` is null or has room for `vals.len()` values.
unsafe fn write_fixed(p: *mut GLfixed, vals: &[f32], raw: bool) {
    if p.is_null() {
        return;
    }
    for (i, &v) in vals.iter().enumerate() {
        let x = if raw { v as GLfixed } else { to_fixed(v as f64) };
        // SAFETY: per this function's contract.
        unsafe { std::ptr::write_unaligned(p.add(i), x) };
    }
}

/// The current context is an OpenGL ES one (the desktop-only entry points' guards,
/// `gles1_gen.rs` ES_GUARDS).
pub(crate) fn es_current() -> bool {
    with_ctx(|c| c.api == crate::context::Api::Es1)
}

/// In an OpenGL ES context, `check`'s error if it has one (set; true: the command is
/// rejected); false in an OpenGL context, where `check` is not called (src/context/es1.rs).
pub(crate) fn es_rejects(check: impl FnOnce() -> Result<(), GLenum>) -> bool {
    with_ctx(|c| {
        if c.api != crate::context::Api::Es1 {
            return false;
        }
        match check() {
            Ok(()) => false,
            Err(e) => {
                c.set_error(e);
                true
            }
        }
    })
}

/// A desktop-only command called in an OpenGL ES context: GL_INVALID_OPERATION and nothing
/// else, as Mesa's ES dispatch (`_mesa_generic_nop`).
pub(crate) fn es_desktop_only() {
    with_ctx(|c| c.set_error(GL_INVALID_OPERATION))
}

// ---- OES_single_precision's commands (core in ES 1.1): GL 1.x's double forms.

#[no_mangle]
pub extern "C" fn glClearDepthf(depth: GLclampf) {
    super::glClearDepth(depth as f64)
}

#[no_mangle]
pub extern "C" fn glDepthRangef(n: GLclampf, f: GLclampf) {
    super::glDepthRange(n as f64, f as f64)
}

#[no_mangle]
pub extern "C" fn glFrustumf(l: GLfloat, r: GLfloat, b: GLfloat, t: GLfloat, n: GLfloat, f: GLfloat) {
    super::glFrustum(l as f64, r as f64, b as f64, t as f64, n as f64, f as f64)
}

#[no_mangle]
pub extern "C" fn glOrthof(l: GLfloat, r: GLfloat, b: GLfloat, t: GLfloat, n: GLfloat, f: GLfloat) {
    super::glOrtho(l as f64, r as f64, b as f64, t as f64, n as f64, f as f64)
}

/// # Safety
/// `equation` is null or points at 4 floats.
#[no_mangle]
pub unsafe extern "C" fn glClipPlanef(plane: GLenum, equation: *const GLfloat) {
    if equation.is_null() {
        return;
    }
    let mut e = [0f64; 4];
    for (i, v) in e.iter_mut().enumerate() {
        // SAFETY: 4 floats (the contract), non-null.
        *v = unsafe { std::ptr::read_unaligned(equation.add(i)) } as f64;
    }
    // SAFETY: a local array of 4 doubles.
    unsafe { super::glClipPlane(plane, e.as_ptr()) }
}

/// # Safety
/// `equation` is null or points at 4 GLfixed values.
#[no_mangle]
pub unsafe extern "C" fn glClipPlanex(plane: GLenum, equation: *const GLfixed) {
    if equation.is_null() {
        return;
    }
    let mut e = [0f64; 4];
    for (i, v) in e.iter_mut().enumerate() {
        // SAFETY: 4 values (the contract), non-null.
        *v = unsafe { std::ptr::read_unaligned(equation.add(i)) } as f64 / 65536.0;
    }
    // SAFETY: a local array of 4 doubles.
    unsafe { super::glClipPlane(plane, e.as_ptr()) }
}

/// The plane's equation in f64, or None (the error set) for a bad plane name.
fn clip_plane(plane: GLenum) -> Option<[f64; 4]> {
    let mut e = [0f64; 4];
    // SAFETY: a local array of 4 doubles.
    unsafe { super::glGetClipPlane(plane, e.as_mut_ptr()) };
    ((plane.wrapping_sub(GL_CLIP_PLANE0) as usize) < 6).then_some(e)
}

/// # Safety
/// `equation` is null or has room for 4 floats.
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlanef(plane: GLenum, equation: *mut GLfloat) {
    if let (Some(e), false) = (clip_plane(plane), equation.is_null()) {
        for (i, v) in e.iter().enumerate() {
            // SAFETY: room for 4 (the contract), non-null.
            unsafe { std::ptr::write_unaligned(equation.add(i), *v as f32) };
        }
    }
}

/// # Safety
/// `equation` is null or has room for 4 GLfixed values.
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlanex(plane: GLenum, equation: *mut GLfixed) {
    if let (Some(e), false) = (clip_plane(plane), equation.is_null()) {
        for (i, v) in e.iter().enumerate() {
            // SAFETY: room for 4 (the contract), non-null.
            unsafe { std::ptr::write_unaligned(equation.add(i), to_fixed(*v)) };
        }
    }
}

// ---- Matrices.

/// # Safety
/// `m` is null or points at 16 GLfixed values.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixx(m: *const GLfixed) {
    // SAFETY: forwarded contract; the float copy is local.
    if let Some(f) = unsafe { read_fixed(m, 16, false) } {
        unsafe { super::glLoadMatrixf(f.as_ptr()) }
    }
}

/// # Safety
/// `m` is null or points at 16 GLfixed values.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixx(m: *const GLfixed) {
    // SAFETY: forwarded contract; the float copy is local.
    if let Some(f) = unsafe { read_fixed(m, 16, false) } {
        unsafe { super::glMultMatrixf(f.as_ptr()) }
    }
}

// ---- Parameters passed in GLfixed: how many values each pname has and whether they are
// enums (taken unscaled). An unknown pname passes one value on, and the float command
// raises its error.

fn fog_count(pname: GLenum) -> (usize, bool) {
    match pname {
        GL_FOG_COLOR => (4, false),
        GL_FOG_MODE => (1, true),
        _ => (1, false),
    }
}

fn light_count(pname: GLenum) -> usize {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => 4,
        GL_SPOT_DIRECTION => 3,
        _ => 1,
    }
}

fn light_model_count(pname: GLenum) -> (usize, bool) {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => (4, false),
        GL_LIGHT_MODEL_TWO_SIDE => (1, true),
        _ => (1, false),
    }
}

fn material_count(pname: GLenum) -> usize {
    match pname {
        GL_SHININESS => 1,
        _ => 4,
    }
}

fn tex_env_count(pname: GLenum) -> (usize, bool) {
    match pname {
        GL_TEXTURE_ENV_COLOR => (4, false),
        GL_RGB_SCALE | GL_ALPHA_SCALE => (1, false),
        // GL_TEXTURE_ENV_MODE, the combiner's functions, sources and operands; GL_COORD_REPLACE.
        _ => (1, true),
    }
}

/// ES 1.1's texture parameters are enums or booleans (Mesa's TexParameterx takes them
/// unscaled); GL_TEXTURE_MAX_ANISOTROPY_EXT would be real, but ES 1.1 has no such name.
fn tex_param_raw(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_TEXTURE_MIN_FILTER | GL_TEXTURE_MAG_FILTER | GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_GENERATE_MIPMAP
    )
}

fn point_param_count(pname: GLenum) -> usize {
    match pname {
        GL_POINT_DISTANCE_ATTENUATION => 3,
        _ => 1,
    }
}

#[no_mangle]
pub extern "C" fn glFogx(pname: GLenum, param: GLfixed) {
    let v = if fog_count(pname).1 { param as f32 } else { fx(param) };
    super::glFogf(pname, v)
}

/// # Safety
/// `params` is null or points at the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glFogxv(pname: GLenum, params: *const GLfixed) {
    let (n, raw) = fog_count(pname);
    // SAFETY: forwarded contract; the float copy is local and holds 16.
    if let Some(f) = unsafe { read_fixed(params, n, raw) } {
        unsafe { super::glFogfv(pname, f.as_ptr()) }
    }
}

/// # Safety
/// `params` is null or points at the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glLightxv(light: GLenum, pname: GLenum, params: *const GLfixed) {
    // SAFETY: as glFogxv.
    if let Some(f) = unsafe { read_fixed(params, light_count(pname), false) } {
        unsafe { super::glLightfv(light, pname, f.as_ptr()) }
    }
}

#[no_mangle]
pub extern "C" fn glLightModelx(pname: GLenum, param: GLfixed) {
    let v = if light_model_count(pname).1 { param as f32 } else { fx(param) };
    super::glLightModelf(pname, v)
}

/// # Safety
/// `params` is null or points at the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glLightModelxv(pname: GLenum, params: *const GLfixed) {
    let (n, raw) = light_model_count(pname);
    // SAFETY: as glFogxv.
    if let Some(f) = unsafe { read_fixed(params, n, raw) } {
        unsafe { super::glLightModelfv(pname, f.as_ptr()) }
    }
}

/// # Safety
/// `params` is null or points at the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glMaterialxv(face: GLenum, pname: GLenum, params: *const GLfixed) {
    // SAFETY: as glFogxv.
    if let Some(f) = unsafe { read_fixed(params, material_count(pname), false) } {
        unsafe { super::glMaterialfv(face, pname, f.as_ptr()) }
    }
}

#[no_mangle]
pub extern "C" fn glTexEnvx(target: GLenum, pname: GLenum, param: GLfixed) {
    let v = if tex_env_count(pname).1 { param as f32 } else { fx(param) };
    super::glTexEnvf(target, pname, v)
}

/// # Safety
/// `params` is null or points at the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexEnvxv(target: GLenum, pname: GLenum, params: *const GLfixed) {
    let (n, raw) = tex_env_count(pname);
    // SAFETY: as glFogxv.
    if let Some(f) = unsafe { read_fixed(params, n, raw) } {
        unsafe { super::glTexEnvfv(target, pname, f.as_ptr()) }
    }
}

#[no_mangle]
pub extern "C" fn glTexParameterx(target: GLenum, pname: GLenum, param: GLfixed) {
    let v = if tex_param_raw(pname) { param as f32 } else { fx(param) };
    super::glTexParameterf(target, pname, v)
}

/// # Safety
/// `params` is null or points at the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glTexParameterxv(target: GLenum, pname: GLenum, params: *const GLfixed) {
    // SAFETY: as glFogxv (every ES 1.1 texture parameter is one value).
    if let Some(f) = unsafe { read_fixed(params, 1, tex_param_raw(pname)) } {
        unsafe { super::glTexParameterfv(target, pname, f.as_ptr()) }
    }
}

/// # Safety
/// `params` is null or points at the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glPointParameterxv(pname: GLenum, params: *const GLfixed) {
    // SAFETY: as glFogxv.
    if let Some(f) = unsafe { read_fixed(params, point_param_count(pname), false) } {
        unsafe { super::glPointParameterfv(pname, f.as_ptr()) }
    }
}

// ---- Fixed-point queries.

/// # Safety
/// `params` is null or has room for every value of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetFixedv(pname: GLenum, params: *mut GLfixed) {
    let Some(v) = query(pname) else { return };
    let out: Vec<GLfixed> = match v {
        Value::Bool(b) => b.iter().map(|&b| (b as GLfixed) << 16).collect(),
        // Mesa's INT_TO_FIXED, for enums too (Mesa 22.3 returns GL_MATRIX_MODE as
        // GL_MODELVIEW << 16 and GL_ACTIVE_TEXTURE as INT_MAX): i << 16, saturated outside
        // the s15.16 range.
        Value::Int(i) => i
            .iter()
            .map(|&i| match i {
                i if i > 32767 => i32::MAX,
                i if i < -32768 => i32::MIN,
                i => (i as GLfixed) << 16,
            })
            .collect(),
        Value::Float(f) | Value::Norm(f) => f.iter().map(|&f| to_fixed(f)).collect(),
    };
    if params.is_null() {
        return;
    }
    for (i, x) in out.iter().enumerate() {
        // SAFETY: room for every value (the contract), non-null.
        unsafe { std::ptr::write_unaligned(params.add(i), *x) };
    }
}

/// A float query's values as GLfixed, not written when the query fails. The query runs
/// with no error pending so that its own is seen; the first error is then put back.
///
/// # Safety
/// `params` is null or has room for `n` values.
unsafe fn get_fixed_from(params: *mut GLfixed, n: usize, raw: bool, f: impl FnOnce(*mut GLfloat)) {
    let prev = with_ctx_outside(|c| c.replace_error(GL_NO_ERROR));
    let mut buf = [0f32; 16];
    f(buf.as_mut_ptr());
    let now = with_ctx_outside(|c| {
        let now = c.replace_error(GL_NO_ERROR);
        c.replace_error(if prev != GL_NO_ERROR { prev } else { now });
        now
    });
    if now != GL_NO_ERROR {
        return;
    }
    // SAFETY: forwarded contract.
    unsafe { write_fixed(params, &buf[..n], raw) }
}

/// # Safety
/// `params` is null or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetLightxv(light: GLenum, pname: GLenum, params: *mut GLfixed) {
    // SAFETY: the float query writes at most 4 values into a local 16; forwarded contract.
    unsafe { get_fixed_from(params, light_count(pname), false, |p| super::glGetLightfv(light, pname, p)) }
}

/// # Safety
/// `params` is null or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialxv(face: GLenum, pname: GLenum, params: *mut GLfixed) {
    // SAFETY: as glGetLightxv.
    unsafe { get_fixed_from(params, material_count(pname), false, |p| super::glGetMaterialfv(face, pname, p)) }
}

/// # Safety
/// `params` is null or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvxv(target: GLenum, pname: GLenum, params: *mut GLfixed) {
    let (n, raw) = tex_env_count(pname);
    // SAFETY: as glGetLightxv.
    unsafe { get_fixed_from(params, n, raw, |p| super::glGetTexEnvfv(target, pname, p)) }
}

/// # Safety
/// `params` is null or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterxv(target: GLenum, pname: GLenum, params: *mut GLfixed) {
    let n = if pname == GL_TEXTURE_BORDER_COLOR { 4 } else { 1 };
    // SAFETY: as glGetLightxv.
    unsafe { get_fixed_from(params, n, tex_param_raw(pname), |p| super::glGetTexParameterfv(target, pname, p)) }
}

// ---- OES_point_size_array.

/// glPointSizePointerOES: GL_FLOAT or GL_FIXED sizes, one per point (OpenGL ES contexts
/// only: in an OpenGL context the array does not exist, GL_INVALID_OPERATION as for a
/// command of another API).
///
/// # Safety
/// `ptr` (unless a buffer object is bound, when it is an offset) must stay valid for every
/// draw that reads the array, for the elements the draw reads.
#[no_mangle]
pub unsafe extern "C" fn glPointSizePointerOES(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_ctx_outside(|c| {
        if c.api != crate::context::Api::Es1 {
            return c.set_error(GL_INVALID_OPERATION);
        }
        _ = super::arrays::set_pointer(c, GL_POINT_SIZE_ARRAY_OES, 1, ty, stride, ptr)
    })
}

// ---- OES_compressed_paletted_texture.

/// glCompressedTexImage2D with a PALETTE format in an OpenGL ES context: `level` 0 or
/// -(levels - 1) (GL_INVALID_VALUE above 0 or for more levels than log2(max(w, h)) + 1),
/// border 0, image_size exactly the palette and indices (else GL_INVALID_VALUE), target
/// GL_TEXTURE_2D (else GL_INVALID_ENUM). Each level is decoded (texture::paletted) and
/// uploaded as glTexImage2D(GL_RGB or GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE) with the default
/// unpack state (the application's is put back after).
///
/// # Safety
/// `data` is null or points at `image_size` bytes.
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn paletted_tex_image(
    target: GLenum,
    level: GLint,
    internal: GLenum,
    w: GLsizei,
    h: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    use crate::texture::paletted;
    let (_, _, alpha) = paletted::info(internal).expect("the caller checked the format");
    let levels = (1 - level.min(1)) as usize;
    let too_many_levels = levels > 1 && (levels - 1) as u32 > (w.max(h).max(1) as u32).ilog2();
    let size_ok = image_size >= 0
        && paletted::data_size(internal, w.max(0) as usize, h.max(0) as usize, levels) == Some(image_size as usize);
    let err = if target != GL_TEXTURE_2D {
        GL_INVALID_ENUM
    } else if level > 0 || w < 0 || h < 0 || border != 0 || too_many_levels || !size_ok {
        GL_INVALID_VALUE
    } else {
        GL_NO_ERROR
    };
    if err != GL_NO_ERROR {
        return with_ctx_outside(|c| c.set_error(err));
    }
    let base = if alpha { GL_RGBA } else { GL_RGB } as GLint;
    let images = if data.is_null() {
        None
    } else {
        // SAFETY: image_size bytes at `data` (the contract), non-null, size checked >= 0.
        let bytes = unsafe { std::slice::from_raw_parts(data as *const u8, image_size as usize) };
        Some(paletted::decode(internal, w as usize, h as usize, levels, bytes))
    };
    let saved = with_ctx_outside(|c| {
        let s = c.state().unpack;
        *c.unpack_mut() = crate::pixel::PixelStore::default();
        Some(s)
    });
    for l in 0..levels {
        let (lw, lh) = ((w >> l).max(1), (h >> l).max(1));
        let p = images.as_ref().map_or(std::ptr::null(), |i| i[l].as_ptr() as *const c_void);
        // SAFETY: a decoded lw x lh RGBA8 image (or null: no contents), tightly packed as the
        // default unpack state (alignment 4 divides its 4-byte pixels) reads it. Not through
        // glTexImage2D, whose ES checks reject this internal format / format pair.
        unsafe { super::texture::tex_image(2, target, l as GLint, base, lw, lh, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p) };
    }
    if let Some(s) = saved {
        with_ctx_outside(|c| *c.unpack_mut() = s);
    }
}
