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
    // SAFETY: as glFogxv (one value, four for the crop rectangle).
    let n = super::texture::tex_parameter_count(pname);
    if let Some(f) = unsafe { read_fixed(params, n, tex_param_raw(pname)) } {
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
    let n = super::texture::tex_parameter_count(pname);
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

// ---- OES_draw_texture.

/// One glDrawTex*OES (OES_draw_texture): the window rectangle (xs, ys) - (xs + ws, ys + hs)
/// at depth zs (clamped to [0, 1], then mapped by the depth range), drawn as a triangle fan
/// through the rasterizer and the fragment pipeline with the current color and fog distance
/// 0 (eye z 0), and on each unit with GL_TEXTURE_2D enabled the texture coordinates
/// s = (Ucr + (X - xs) Wcr / ws) / Wt, t = (Vcr + (Y - ys) Hcr / hs) / Ht, r = 0, q = 1 of its
/// texture's crop rectangle and base level: given at the corners, which is exact at every
/// fragment since s and t are affine in X and Y. No vertex processing applies: for the draw
/// the modelview and texture matrices are the identity, lighting, the user clip planes,
/// culling and polygon offset are off (GL_ENABLE_BIT, GL_TRANSFORM_BIT, GL_VIEWPORT_BIT and
/// GL_CURRENT_BIT pushed and popped, the matrices saved and restored), and the viewport is
/// the whole drawable, as Mesa's st_DrawTex. GL_INVALID_VALUE for ws or hs <= 0; in an
/// OpenGL context GL_INVALID_OPERATION (the command belongs to ES).
fn draw_tex(xs: f32, ys: f32, zs: f32, ws: f32, hs: f32) {
    use crate::context::Api;
    use glam::{Mat4, Vec4};
    let plan = with_ctx_outside(|c| {
        if c.api != Api::Es1 {
            c.set_error(GL_INVALID_OPERATION);
            return None;
        }
        if ws <= 0.0 || hs <= 0.0 {
            c.set_error(GL_INVALID_VALUE);
            return None;
        }
        let fb = c.renderer.as_ref().map(|r| (r.fb().width, r.fb().height))?;
        let st = c.state();
        let mut units = Vec::new();
        for u in 0..st.texture.units.len() {
            if !st.texture.units[u].enabled(GL_TEXTURE_2D) {
                continue;
            }
            let o = st.texture.bound_on(u, 1);
            let Some(img) = o.image(0, o.base_level) else { continue };
            let (wt, ht) = (img.width as f32, img.height as f32);
            let [uc, vc, wc, hc] = o.crop_rect.map(|v| v as f32);
            units.push((u, [uc / wt, vc / ht, (uc + wc) / wt, (vc + hc) / ht]));
        }
        Some((fb, units))
    });
    let Some(((fw, fh), units)) = plan else { return };
    let z = if zs > 0.0 { zs.min(1.0) } else { 0.0 };
    let saved = with_ctx(|c| {
        c.state_command();
        c.push_attrib(GL_ENABLE_BIT | GL_TRANSFORM_BIT | GL_VIEWPORT_BIT | GL_CURRENT_BIT);
        let mut caps = c.state().caps;
        for cap in
            [GL_LIGHTING, GL_CULL_FACE, GL_POLYGON_OFFSET_FILL].into_iter().chain(GL_CLIP_PLANE0..=GL_CLIP_PLANE5)
        {
            caps.set(cap, false);
        }
        *c.caps_mut() = caps;
        c.view_mut().rect = [0, 0, fw, fh];
        // Window x, y to clip coordinates over the drawable; clip z the constant 2z - 1, so
        // that the depth range maps it to n + z (f - n) whatever the eye z (0: no fog).
        let (sx, sy) = (2.0 / fw as f32, 2.0 / fh as f32);
        let proj = Mat4::from_cols(
            Vec4::new(sx, 0.0, 0.0, 0.0),
            Vec4::new(0.0, sy, 0.0, 0.0),
            Vec4::ZERO,
            Vec4::new(-1.0, -1.0, 2.0 * z - 1.0, 1.0),
        );
        let saved = (*c.modelview.top(), *c.projection.top(), c.texture.iter().map(|s| *s.top()).collect::<Vec<_>>());
        *c.modelview.top_mut() = Mat4::IDENTITY;
        *c.projection.top_mut() = proj;
        for s in c.texture.iter_mut() {
            *s.top_mut() = Mat4::IDENTITY;
        }
        c.begin(GL_TRIANGLE_FAN);
        Some(saved)
    });
    let Some((mv, pr, tx)) = saved else { return };
    for (i, j) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
        for (u, r) in &units {
            super::immediate::multi_tex_coord(GL_TEXTURE0 + *u as GLenum, r[2 * i], r[1 + 2 * j], 0.0, 1.0);
        }
        super::immediate::vertex(xs + i as f32 * ws, ys + j as f32 * hs, 0.0, 1.0);
    }
    with_ctx(|c| {
        c.end();
        *c.modelview.top_mut() = mv;
        *c.projection.top_mut() = pr;
        for (s, m) in c.texture.iter_mut().zip(tx) {
            *s.top_mut() = m;
        }
        c.pop_attrib();
    })
}

#[no_mangle]
pub extern "C" fn glDrawTexfOES(x: GLfloat, y: GLfloat, z: GLfloat, width: GLfloat, height: GLfloat) {
    draw_tex(x, y, z, width, height)
}

#[no_mangle]
pub extern "C" fn glDrawTexiOES(x: GLint, y: GLint, z: GLint, width: GLint, height: GLint) {
    draw_tex(x as f32, y as f32, z as f32, width as f32, height as f32)
}

#[no_mangle]
pub extern "C" fn glDrawTexsOES(x: GLshort, y: GLshort, z: GLshort, width: GLshort, height: GLshort) {
    draw_tex(x as f32, y as f32, z as f32, width as f32, height as f32)
}

#[no_mangle]
pub extern "C" fn glDrawTexxOES(x: GLfixed, y: GLfixed, z: GLfixed, width: GLfixed, height: GLfixed) {
    let f = |v: GLfixed| v as f32 / 65536.0;
    draw_tex(f(x), f(y), f(z), f(width), f(height))
}

/// The five values of a glDrawTex*vOES (null: nothing).
unsafe fn draw_tex_v<T: Copy>(p: *const T, f: impl Fn(T) -> f32) {
    if p.is_null() {
        return;
    }
    // SAFETY: the v forms read five values (OES_draw_texture).
    let v: [f32; 5] = std::array::from_fn(|i| f(unsafe { std::ptr::read_unaligned(p.add(i)) }));
    draw_tex(v[0], v[1], v[2], v[3], v[4])
}

#[no_mangle]
pub unsafe extern "C" fn glDrawTexfvOES(coords: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { draw_tex_v(coords, |v| v) }
}

#[no_mangle]
pub unsafe extern "C" fn glDrawTexivOES(coords: *const GLint) {
    // SAFETY: forwarded caller contract.
    unsafe { draw_tex_v(coords, |v| v as f32) }
}

#[no_mangle]
pub unsafe extern "C" fn glDrawTexsvOES(coords: *const GLshort) {
    // SAFETY: forwarded caller contract.
    unsafe { draw_tex_v(coords, |v| v as f32) }
}

#[no_mangle]
pub unsafe extern "C" fn glDrawTexxvOES(coords: *const GLfixed) {
    // SAFETY: forwarded caller contract.
    unsafe { draw_tex_v(coords, |v| v as f32 / 65536.0) }
}
