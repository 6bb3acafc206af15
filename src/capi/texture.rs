//! Texture entry points (3.8): objects, images, parameters, environment, and their queries.
//! One texture unit is wired so far (multitexture comes later).

use super::{read_params_f, read_params_i, with_ctx, with_ctx_list_outside, with_ctx_outside};
use crate::context::es1;
use crate::context::texture::target_index;
use crate::context::Context;
use crate::gl::*;
use crate::texture::object::{check_tex_image, cube_face, target_dims, TexImage};
use crate::texture::s3tc::{self, Dxt};
use crate::texture::upload::{client_extent, unpack_image, ClientImage};
use std::ffi::c_void;

#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if textures.is_null() {
            return;
        }
        for (i, name) in c.texture_mut().gen(n as usize).into_iter().enumerate() {
            // SAFETY: the caller provides room for n names (glGenTextures contract).
            unsafe { std::ptr::write_unaligned(textures.add(i), name) };
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    with_ctx_outside(|c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if textures.is_null() {
            return;
        }
        // SAFETY: n names at a non-null pointer (glDeleteTextures contract).
        let names: Vec<u32> = (0..n as usize).map(|i| unsafe { std::ptr::read_unaligned(textures.add(i)) }).collect();
        c.fbo_textures_deleted(&names);
        c.texture_mut().delete(&names);
    })
}

#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    with_ctx_list_outside(move |c| {
        if c.api == crate::context::Api::Es1 && target != es1::TEXTURE_TARGET {
            return c.set_error(GL_INVALID_ENUM);
        }
        let Some(ti) = target_index(target) else { return c.set_error(GL_INVALID_ENUM) };
        if let Err(e) = c.texture_mut().bind(ti, texture) {
            c.set_error(e)
        }
    })
}

#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    with_ctx_outside(|c| c.state().texture.is_texture(texture) as GLboolean)
}

/// The TARGETS index of a proxy target.
fn proxy_index(target: GLenum) -> Option<usize> {
    match target {
        GL_PROXY_TEXTURE_1D => Some(0),
        GL_PROXY_TEXTURE_2D => Some(1),
        GL_PROXY_TEXTURE_3D => Some(2),
        GL_PROXY_TEXTURE_CUBE_MAP => Some(3),
        GL_PROXY_TEXTURE_RECTANGLE_ARB => Some(crate::context::texture::RECT),
        _ => None,
    }
}

/// glTexImage on a proxy target (3.8.1): errors other than an unsupported size are reported
/// as for the real target; an image that fits is recorded without texels, one that does not
/// clears the proxy level (all its state reads as 0), with no error.
fn proxy_image(
    c: &mut Context,
    pi: usize,
    target: GLenum,
    level: GLint,
    internal: GLenum,
    border: GLint,
    img: &ClientImage,
) {
    // In i64: 2 * border of any i32 border does not overflow there (check_tex_image rejects
    // a border other than 0 or 1 before anything uses its product).
    let b2 = 2 * border as i64;
    let small = |n: i32| if n as i64 >= b2 { b2.clamp(0, 2) as i32 } else { n };
    let shape = ClientImage {
        width: small(img.width),
        height: if img.dims >= 2 { small(img.height) } else { img.height },
        depth: if img.dims >= 3 { small(img.depth) } else { img.depth },
        ..*img
    };
    let base = match check_tex_image(target, level, internal, border, &shape) {
        Ok(b) => b,
        Err(e) => return c.set_error(e),
    };
    let fits = check_tex_image(target, level, internal, border, img).is_ok();
    c.texture_mut().proxies[pi][level as usize] = fits.then(|| TexImage {
        width: img.width - 2 * border,
        height: if img.dims >= 2 { img.height - 2 * border } else { 1 },
        depth: if img.dims >= 3 { img.depth - 2 * border } else { 1 },
        border,
        internal_format: crate::texture::format::stored_internal_format(internal, img.dims),
        base,
        data: Vec::new(),
        blocks: Vec::new(),
        stencil: None,
        srgb: crate::texture::format::is_srgb(internal),
    });
}

/// (binding index, face) of a target of the `dims`-dimensional image commands
/// (glTex[Sub]Image, glCopyTex[Sub]Image): any other target, a 2D one for glTexSubImage1D
/// say, is GL_INVALID_ENUM (3.8.1, 3.8.2).
fn image_target_dims(target: GLenum, dims: u32) -> Option<(usize, usize)> {
    image_target(target).filter(|_| target_dims(target) == Some(dims))
}

/// (binding index, face) of a glTexImage target.
fn image_target(target: GLenum) -> Option<(usize, usize)> {
    if let Some(f) = cube_face(target) {
        return Some((3, f));
    }
    match target {
        GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_RECTANGLE_ARB => Some((target_index(target)?, 0)),
        _ => None,
    }
}

/// The client bytes of an image, read through the current unpack state: None for a NULL
/// pointer or an image the unpack state cannot describe (the checks reject those).
type ClientBytes = Option<(Vec<u8>, crate::pixel::PixelStore)>;

/// A copy of the client bytes of an image (or of the unpack buffer's, ARB_pixel_buffer_object),
/// for a display list (5.4: pixel data is unpacked when the command is compiled), or the
/// error: `GL_OUT_OF_MEMORY` when there is no room for it, a pixel-buffer error.
///
/// # Safety
/// `pixels` is NULL or points to the image the unpack state describes (or is an offset into
/// the bound unpack buffer).
unsafe fn client_copy(img: &ClientImage, pixels: *const c_void) -> Result<ClientBytes, GLenum> {
    let got = with_ctx(|c| {
        let unpack = c.state().unpack;
        // SAFETY: forwarded caller contract.
        Some(unsafe { client_view(c, img, &unpack, pixels) })
    });
    let Some((bytes, unpack)) = got.unwrap_or(Ok(None))? else { return Ok(None) };
    let v = match bytes {
        std::borrow::Cow::Owned(v) => v,
        std::borrow::Cow::Borrowed(b) => {
            let mut v = Vec::new();
            v.try_reserve_exact(b.len()).map_err(|_| GL_OUT_OF_MEMORY)?;
            v.extend_from_slice(b);
            v
        }
    };
    Ok(Some((v, unpack)))
}

/// Client bytes in place (or copied from the unpack buffer) and the unpack state to read them.
type ClientView<'a> = (std::borrow::Cow<'a, [u8]>, crate::pixel::PixelStore);

/// The client bytes of an image, in place for a command executed now (after its checks, so a
/// size they reject never makes softgl read past the caller's memory), or copied from the
/// unpack buffer (`pbo::unpack_bytes`, whose errors this returns). The unpack state returned
/// has no buffer binding: the bytes are resolved.
///
/// # Safety
/// `pixels` is NULL or points to the image the unpack state describes, alive while the
/// returned slice is used (during the call); or an offset into the bound unpack buffer.
unsafe fn client_view<'a>(
    c: &Context,
    img: &ClientImage,
    unpack: &crate::pixel::PixelStore,
    pixels: *const c_void,
) -> Result<Option<ClientView<'a>>, GLenum> {
    if !super::pbo::has_data(unpack, pixels) {
        return Ok(None);
    }
    let Ok(n) = client_extent(img, unpack) else { return Ok(None) };
    // SAFETY: the unpack state describes an image of n bytes at `pixels`, which the
    // application provides (glTexImage contract), or `pixels` is a buffer offset.
    let bytes = unsafe { super::pbo::unpack_bytes(c, unpack, pixels, n) }?;
    Ok(bytes.map(|b| (b, super::pbo::resolved(unpack))))
}

/// Whether a display list is being compiled: commands with client data then copy it now
/// (5.4) and check later; executed commands check first and read the data in place.
fn compiling() -> bool {
    with_ctx(|c| c.lists.compiling.is_some())
}

/// glTexImage's checks and upload, the client bytes taken from `src` after the checks.
#[allow(clippy::too_many_arguments)]
fn tex_image_exec(
    c: &mut Context,
    dims: u32,
    target: GLenum,
    level: GLint,
    internal: GLint,
    border: GLint,
    img: &ClientImage,
    src: Option<(&[u8], crate::pixel::PixelStore)>,
) {
    let Some((ti, face)) = image_target_dims(target, dims) else { return c.set_error(GL_INVALID_ENUM) };
    if let Err(e) = check_tex_image(target, level, internal as GLenum, border, img) {
        return c.set_error(e);
    }
    let image = match src {
        Some((bytes, unpack)) => match c.transfer_tex_image(bytes, img, &unpack) {
            // Pixel transfer (3.6.3) changes the image: upload the transferred copy.
            Some(Ok((b, i, u))) => TexImage::from_client(&b, &i, &u, internal as GLenum, border),
            Some(Err(e)) => Err(e),
            None => TexImage::from_client(bytes, img, &unpack, internal as GLenum, border),
        },
        // Undefined contents: the texels of zeros, of the right size.
        None => TexImage::zeroed(img, internal as GLenum, border),
    };
    let image = match image {
        Ok(i) => i,
        Err(e) => return c.set_error(e),
    };
    let name = c.fbo_before_bound_texture(ti);
    let err = {
        let mut obj = c.texture_mut().bound_mut(ti);
        obj.set_image(face, level, Some(image));
        let gen = obj.generate_mipmap && level == obj.base_level;
        if gen {
            obj.generate_mipmaps(level).err()
        } else {
            None
        }
    };
    if let Some(e) = err {
        c.set_error(e);
    }
    c.fbo_after_texture(name);
}

#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn tex_image(
    dims: u32,
    target: GLenum,
    level: GLint,
    internal: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    let img = ClientImage { dims, width, height, depth, format, ty };
    if let Some(pi) = proxy_index(target).filter(|_| target_dims(target) == Some(dims)) {
        // Proxy queries execute immediately, also while a list is compiled (5.4).
        return with_ctx_outside(|c| proxy_image(c, pi, target, level, internal as GLenum, border, &img));
    }
    if !compiling() {
        return with_ctx_outside(|c| {
            c.state_command();
            // Checked first: `src` reads the client image only for a command that passes.
            let src = if check_tex_image(target, level, internal as GLenum, border, &img).is_ok() {
                let unpack = c.state().unpack;
                // SAFETY: forwarded caller contract; the image is read during this call.
                match unsafe { client_view(c, &img, &unpack, pixels) } {
                    Ok(s) => s,
                    Err(e) => return c.set_error(e),
                }
            } else {
                None
            };
            let src = src.as_ref().map(|(b, u)| (&b[..], *u));
            tex_image_exec(c, dims, target, level, internal, border, &img, src)
        });
    }
    // SAFETY: forwarded caller contract.
    let src = unsafe { client_copy(&img, pixels) };
    with_ctx_list_outside(move |c| match &src {
        Err(e) => c.set_error(*e),
        Ok(s) => {
            let s = s.as_ref().map(|(b, u)| (b.as_slice(), *u));
            tex_image_exec(c, dims, target, level, internal, border, &img, s)
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internal: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: forwarded caller contract.
    unsafe { tex_image(1, target, level, internal, width, 1, 1, border, format, ty, pixels) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internal: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    if super::gles::es_rejects(|| es1::tex_image(target, internal, format, ty)) {
        return;
    }
    // SAFETY: forwarded caller contract.
    unsafe { tex_image(2, target, level, internal, width, height, 1, border, format, ty, pixels) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internal: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: forwarded caller contract.
    unsafe { tex_image(3, target, level, internal, width, height, depth, border, format, ty, pixels) }
}

/// Where a glTexSubImage writes: the command's dimensions, target, level, offsets and size.
#[derive(Clone, Copy)]
struct SubRegion {
    dims: u32,
    target: GLenum,
    level: GLint,
    off: [i32; 3],
    size: [i32; 3],
}

/// glTexSubImage's checks (those that need no client data): (binding index, face, the
/// region's offsets in the stored level, border stripped).
fn tex_sub_image_check(
    c: &Context,
    r: SubRegion,
    format: GLenum,
    ty: GLenum,
) -> Result<(usize, usize, [i64; 3]), GLenum> {
    let SubRegion { dims, target, level, off, size } = r;
    let (ti, face) = image_target_dims(target, dims).ok_or(GL_INVALID_ENUM)?;
    if size.iter().any(|&s| s < 0) {
        return Err(GL_INVALID_VALUE);
    }
    crate::texture::upload::check_tex_format_type(format, ty)?;
    if ti == crate::context::texture::RECT && level != 0 {
        // Level 0 is a rectangle texture's only level (ARB_texture_rectangle), as Mesa.
        return Err(GL_INVALID_VALUE);
    }
    let bound = c.state().texture.bound(ti);
    let dst = bound.image(face, level).ok_or(GL_INVALID_OPERATION)?;
    let (w, h, d, b) = (dst.width as i64, dst.height as i64, dst.depth as i64, dst.border as i64);
    // Offsets are relative to the border (3.8.2); the border itself is not stored. In i64:
    // offset + size of any two i32 values cannot wrap there.
    let o = |k: usize| off[k] as i64 + b;
    let x0 = o(0);
    let y0 = if dims >= 2 { o(1) } else { 0 };
    let z0 = if dims == 3 { o(2) } else { 0 };
    let (sw, sh, sd) = (size[0] as i64, size[1] as i64, size[2] as i64);
    if x0 < 0 || y0 < 0 || z0 < 0 || x0 + sw > w || y0 + sh > h || z0 + sd > d {
        return Err(GL_INVALID_VALUE);
    }
    if dst.dxt().is_some() {
        // Whole blocks only (re-encoded from the new texels), as Mesa.
        block_aligned([x0, y0], [sw, sh], [w, h])?;
    }
    Ok((ti, face, [x0, y0, z0]))
}

/// glTexSubImage after its checks: unpack `src` into the region.
fn tex_sub_image_exec(
    c: &mut Context,
    r: SubRegion,
    img: &ClientImage,
    src: Option<(&[u8], crate::pixel::PixelStore)>,
) {
    let (ti, face, [x0, y0, z0]) = match tex_sub_image_check(c, r, img.format, img.ty) {
        Ok(r) => r,
        Err(e) => return c.set_error(e),
    };
    let SubRegion { level, mut size, .. } = r;
    let Some((bytes, unpack)) = src else { return };
    if size.contains(&0) {
        return;
    }
    let (base, w, h, has_stencil) = {
        let bound = c.state().texture.bound(ti);
        let dst = bound.image(face, level).expect("checked");
        (dst.base, dst.width as usize, dst.height as usize, dst.stencil.is_some())
    };
    let texels = match c.transfer_tex_image(bytes, img, &unpack) {
        // Pixel transfer (3.6.3) changes the image: upload the transferred copy (which
        // GL_REDUCE convolution makes smaller: that much of the region is replaced).
        Some(Ok((b, i, u))) => {
            size = [i.width, i.height, i.depth];
            unpack_image(&b, &i, &u, base)
        }
        Some(Err(e)) => Err(e),
        None => unpack_image(bytes, img, &unpack, base),
    };
    let texels = match texels {
        Ok(t) => t,
        Err(e) => return c.set_error(e),
    };
    // A DEPTH_STENCIL image takes the stencil indices too (0 from depth-only data).
    let stencil = if has_stencil {
        match crate::texture::upload::depth_stencil::unpack_stencil(bytes, img, &unpack) {
            Ok(s) => s,
            Err(e) => return c.set_error(e),
        }
    } else {
        Vec::new()
    };
    let name = c.fbo_before_bound_texture(ti);
    {
        let mut obj = c.texture_mut().bound_mut(ti);
        let gen = obj.generate_mipmap && level == obj.base_level;
        if let Some(Some(dst)) = obj.faces.get_mut(face).and_then(|f| f.get_mut(level as usize)) {
            let (sw, sh) = (size[0] as usize, size[1] as usize);
            let (x0, y0, z0) = (x0 as usize, y0 as usize, z0 as usize);
            for z in 0..size[2] as usize {
                for y in 0..sh {
                    let s = (z * sh + y) * sw;
                    let t = ((z0 + z) * h + y0 + y) * w + x0;
                    dst.data[t..t + sw].copy_from_slice(&texels[s..s + sw]);
                    if let Some(plane) = dst.stencil.as_mut() {
                        plane[t..t + sw].copy_from_slice(&stencil[s..s + sw]);
                    }
                }
            }
            dst.recompress_region([x0, y0, z0], [sw, sh, size[2] as usize]);
        }
        if gen {
            let _ = obj.generate_mipmaps(level);
        }
    }
    c.fbo_after_texture(name);
}

#[allow(clippy::too_many_arguments)]
unsafe fn tex_sub_image(
    dims: u32,
    target: GLenum,
    level: GLint,
    off: [i32; 3],
    size: [i32; 3],
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    let img = ClientImage { dims, width: size[0], height: size[1], depth: size[2], format, ty };
    let region = SubRegion { dims, target, level, off, size };
    if !compiling() {
        return with_ctx_outside(|c| {
            c.state_command();
            // Checked first (offsets and sizes against the level): only a region that fits is
            // read from the client image.
            let ok = size.iter().all(|&s| s > 0) && tex_sub_image_check(c, region, format, ty).is_ok();
            let src = if ok {
                let unpack = c.state().unpack;
                // SAFETY: forwarded caller contract; the image is read during this call.
                match unsafe { client_view(c, &img, &unpack, pixels) } {
                    Ok(s) => s,
                    Err(e) => return c.set_error(e),
                }
            } else {
                None
            };
            let src = src.as_ref().map(|(b, u)| (&b[..], *u));
            tex_sub_image_exec(c, region, &img, src)
        });
    }
    // SAFETY: forwarded caller contract.
    let src = if size.iter().any(|&s| s <= 0) { Ok(None) } else { unsafe { client_copy(&img, pixels) } };
    with_ctx_list_outside(move |c| match &src {
        Err(e) => c.set_error(*e),
        Ok(s) => {
            let s = s.as_ref().map(|(b, u)| (b.as_slice(), *u));
            tex_sub_image_exec(c, region, &img, s)
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: forwarded caller contract.
    unsafe { tex_sub_image(1, target, level, [xoffset, 0, 0], [width, 1, 1], format, ty, pixels) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    let es = || if target != es1::TEXTURE_TARGET { Err(GL_INVALID_ENUM) } else { es1::format_type(format, ty) };
    if super::gles::es_rejects(es) {
        return;
    }
    // SAFETY: forwarded caller contract.
    unsafe { tex_sub_image(2, target, level, [xoffset, yoffset, 0], [width, height, 1], format, ty, pixels) }
}

#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: forwarded caller contract.
    unsafe { tex_sub_image(3, target, level, [xoffset, yoffset, zoffset], [width, height, depth], format, ty, pixels) }
}

/// The number of values of a texture parameter (glTexParameter*v, glGetTexParameter*v).
pub(super) fn tex_parameter_count(pname: GLenum) -> usize {
    match pname {
        GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_SWIZZLE_RGBA_EXT | GL_TEXTURE_CROP_RECT_OES => 4,
        _ => 1,
    }
}

/// glTexParameter with the value(s) as floats (`v[0]`, or 4 for the border color).
fn tex_parameter(c: &mut Context, target: GLenum, pname: GLenum, v: [f32; 4]) {
    if c.api == crate::context::Api::Es1 {
        if let Err(e) = es1::tex_param(target, pname, Some(v[0])) {
            return c.set_error(e);
        }
    }
    let Some(ti) = target_index(target) else { return c.set_error(GL_INVALID_ENUM) };
    let e = v[0] as GLenum;
    let valid_swizzle = |s: GLenum| matches!(s, GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_ZERO | GL_ONE);
    let valid_wrap =
        |m: GLenum| matches!(m, GL_REPEAT | GL_CLAMP | GL_CLAMP_TO_EDGE | GL_CLAMP_TO_BORDER | GL_MIRRORED_REPEAT);
    let err = match pname {
        GL_TEXTURE_MIN_FILTER => !matches!(
            e,
            GL_NEAREST
                | GL_LINEAR
                | GL_NEAREST_MIPMAP_NEAREST
                | GL_LINEAR_MIPMAP_NEAREST
                | GL_NEAREST_MIPMAP_LINEAR
                | GL_LINEAR_MIPMAP_LINEAR
        ),
        GL_TEXTURE_MAG_FILTER => !matches!(e, GL_NEAREST | GL_LINEAR),
        GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => !valid_wrap(e),
        GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => v[0] < 0.0,
        GL_TEXTURE_COMPARE_MODE => !matches!(e, GL_NONE | GL_COMPARE_R_TO_TEXTURE),
        GL_TEXTURE_COMPARE_FUNC => !(GL_NEVER..=GL_ALWAYS).contains(&e),
        GL_DEPTH_TEXTURE_MODE => !matches!(e, GL_LUMINANCE | GL_INTENSITY | GL_ALPHA),
        // EXT_texture_swizzle: one of six values each (GL_INVALID_ENUM otherwise, and then
        // none of the four of GL_TEXTURE_SWIZZLE_RGBA is set).
        GL_TEXTURE_SWIZZLE_R_EXT..=GL_TEXTURE_SWIZZLE_A_EXT => !valid_swizzle(e),
        GL_TEXTURE_SWIZZLE_RGBA_EXT => !v.iter().all(|&x| valid_swizzle(x as GLenum)),
        // EXT_texture_filter_anisotropic: GL_INVALID_VALUE below 1 (NaN passes and clamps
        // to the maximum, as Mesa's `MIN2`).
        GL_TEXTURE_MAX_ANISOTROPY_EXT if v[0] < 1.0 => return c.set_error(GL_INVALID_VALUE),
        GL_TEXTURE_MAX_ANISOTROPY_EXT
        | GL_TEXTURE_BORDER_COLOR
        | GL_TEXTURE_MIN_LOD
        | GL_TEXTURE_MAX_LOD
        | GL_TEXTURE_LOD_BIAS
        | GL_TEXTURE_PRIORITY
        | GL_GENERATE_MIPMAP => false,
        // OES_draw_texture: ES contexts only (checked above).
        GL_TEXTURE_CROP_RECT_OES if c.api == crate::context::Api::Es1 => false,
        _ => return c.set_error(GL_INVALID_ENUM),
    };
    // ARB_texture_rectangle: no repeating wraps, no mipmap filters (GL_INVALID_ENUM), base
    // level 0 only (GL_INVALID_OPERATION, the error GL 3.1 names and Mesa gives).
    if target == GL_TEXTURE_RECTANGLE_ARB && !err {
        let bad = match pname {
            GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => matches!(e, GL_REPEAT | GL_MIRRORED_REPEAT),
            GL_TEXTURE_MIN_FILTER => !matches!(e, GL_NEAREST | GL_LINEAR),
            GL_TEXTURE_BASE_LEVEL => v[0] != 0.0,
            _ => false,
        };
        if bad {
            return c.set_error(if pname == GL_TEXTURE_BASE_LEVEL { GL_INVALID_OPERATION } else { GL_INVALID_ENUM });
        }
    }
    if err {
        return c.set_error(if matches!(pname, GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL) {
            GL_INVALID_VALUE
        } else {
            GL_INVALID_ENUM
        });
    }
    let mut o = c.texture_mut().bound_mut(ti);
    match pname {
        GL_TEXTURE_MIN_FILTER => o.min_filter = e,
        GL_TEXTURE_MAG_FILTER => o.mag_filter = e,
        GL_TEXTURE_WRAP_S => o.wrap_s = e,
        GL_TEXTURE_WRAP_T => o.wrap_t = e,
        GL_TEXTURE_WRAP_R => o.wrap_r = e,
        GL_TEXTURE_BORDER_COLOR => o.border_color = v.map(|x| x.max(0.0).min(1.0)),
        GL_TEXTURE_MIN_LOD => o.min_lod = v[0],
        GL_TEXTURE_MAX_LOD => o.max_lod = v[0],
        GL_TEXTURE_BASE_LEVEL => o.base_level = v[0] as i32,
        GL_TEXTURE_MAX_LEVEL => o.max_level = v[0] as i32,
        GL_TEXTURE_LOD_BIAS => o.lod_bias = v[0],
        GL_TEXTURE_PRIORITY => o.priority = v[0].max(0.0).min(1.0),
        GL_GENERATE_MIPMAP => o.generate_mipmap = v[0] != 0.0,
        GL_TEXTURE_COMPARE_MODE => o.compare_mode = e,
        GL_TEXTURE_COMPARE_FUNC => o.compare_func = e,
        GL_TEXTURE_SWIZZLE_R_EXT..=GL_TEXTURE_SWIZZLE_A_EXT => {
            o.swizzle[(pname - GL_TEXTURE_SWIZZLE_R_EXT) as usize] = e
        }
        GL_TEXTURE_SWIZZLE_RGBA_EXT => o.swizzle = v.map(|x| x as GLenum),
        GL_TEXTURE_CROP_RECT_OES => o.crop_rect = v.map(|x| x as i32),
        GL_TEXTURE_MAX_ANISOTROPY_EXT => {
            let max = crate::texture::object::MAX_ANISOTROPY;
            o.max_anisotropy = if v[0] < max { v[0] } else { max }
        }
        _ => o.depth_texture_mode = e,
    }
    drop(o);
}

/// With GL_TEXTURE_BORDER_COLOR the scalar forms take (param, 0, 0, 0), the integer one
/// converted as glTexParameteriv's, as Mesa does in display lists (docs/COVERAGE.md,
/// differences from the spec).
#[no_mangle]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    with_ctx_list_outside(move |c| {
        // GL_TEXTURE_SWIZZLE_RGBA and the crop rectangle are vectors only (Mesa:
        // GL_INVALID_ENUM).
        if matches!(pname, GL_TEXTURE_SWIZZLE_RGBA_EXT | GL_TEXTURE_CROP_RECT_OES) {
            return c.set_error(GL_INVALID_ENUM);
        }
        tex_parameter(c, target, pname, [param, 0.0, 0.0, 0.0])
    })
}

#[no_mangle]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    let x = if pname == GL_TEXTURE_BORDER_COLOR {
        ((2.0 * param as f64 + 1.0) / 4294967295.0) as f32
    } else {
        param as f32
    };
    with_ctx_list_outside(move |c| {
        if matches!(pname, GL_TEXTURE_SWIZZLE_RGBA_EXT | GL_TEXTURE_CROP_RECT_OES) {
            return c.set_error(GL_INVALID_ENUM);
        }
        tex_parameter(c, target, pname, [x, 0.0, 0.0, 0.0])
    })
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: 4 values for the border color, 1 otherwise (the entry point's contract).
    let n = tex_parameter_count(pname);
    if let Some(v) = unsafe { read_params_f(params, n) } {
        with_ctx_list_outside(move |c| tex_parameter(c, target, pname, v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    let color = pname == GL_TEXTURE_BORDER_COLOR;
    let n = tex_parameter_count(pname);
    // SAFETY: as for glTexParameterfv.
    if let Some(v) = unsafe { read_params_i(params, n, color) } {
        with_ctx_list_outside(move |c| tex_parameter(c, target, pname, v))
    }
}

fn get_tex_parameter(c: &mut Context, target: GLenum, pname: GLenum) -> Option<(Vec<f32>, bool)> {
    if c.api == crate::context::Api::Es1 {
        if let Err(e) = es1::tex_param(target, pname, None) {
            c.set_error(e);
            return None;
        }
    }
    let Some(ti) = target_index(target) else {
        c.set_error(GL_INVALID_ENUM);
        return None;
    };
    let o = c.state().texture.bound(ti);
    let e = |v: GLenum| (vec![v as f32], false);
    Some(match pname {
        GL_TEXTURE_MIN_FILTER => e(o.min_filter),
        GL_TEXTURE_MAG_FILTER => e(o.mag_filter),
        GL_TEXTURE_WRAP_S => e(o.wrap_s),
        GL_TEXTURE_WRAP_T => e(o.wrap_t),
        GL_TEXTURE_WRAP_R => e(o.wrap_r),
        GL_TEXTURE_BORDER_COLOR => (o.border_color.to_vec(), true),
        GL_TEXTURE_MIN_LOD => (vec![o.min_lod], false),
        GL_TEXTURE_MAX_LOD => (vec![o.max_lod], false),
        GL_TEXTURE_BASE_LEVEL => (vec![o.base_level as f32], false),
        GL_TEXTURE_MAX_LEVEL => (vec![o.max_level as f32], false),
        GL_TEXTURE_LOD_BIAS => (vec![o.lod_bias], false),
        GL_TEXTURE_PRIORITY => (vec![o.priority], true),
        GL_TEXTURE_RESIDENT => (vec![1.0], false),
        GL_GENERATE_MIPMAP => (vec![o.generate_mipmap as i32 as f32], false),
        GL_TEXTURE_COMPARE_MODE => e(o.compare_mode),
        GL_TEXTURE_COMPARE_FUNC => e(o.compare_func),
        GL_DEPTH_TEXTURE_MODE => e(o.depth_texture_mode),
        GL_TEXTURE_SWIZZLE_R_EXT..=GL_TEXTURE_SWIZZLE_A_EXT => {
            e(o.swizzle[(pname - GL_TEXTURE_SWIZZLE_R_EXT) as usize])
        }
        GL_TEXTURE_SWIZZLE_RGBA_EXT => (o.swizzle.iter().map(|&s| s as f32).collect(), false),
        GL_TEXTURE_MAX_ANISOTROPY_EXT => (vec![o.max_anisotropy], false),
        GL_TEXTURE_CROP_RECT_OES if c.api == crate::context::Api::Es1 => {
            (o.crop_rect.iter().map(|&v| v as f32).collect(), false)
        }
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    })
}

unsafe fn store_f(out: *mut GLfloat, v: &[f32]) {
    if !out.is_null() {
        for (i, x) in v.iter().enumerate() {
            // SAFETY: room for the parameter's values (glGet* contract).
            unsafe { std::ptr::write_unaligned(out.add(i), *x) };
        }
    }
}

unsafe fn store_i(out: *mut GLint, v: &[f32], norm: bool) {
    if !out.is_null() {
        for (i, x) in v.iter().enumerate() {
            let iv = if norm { (x.max(-1.0).min(1.0) as f64 * 2147483647.0) as i32 } else { x.round() as i32 };
            // SAFETY: room for the parameter's values (glGet* contract).
            unsafe { std::ptr::write_unaligned(out.add(i), iv) };
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some((v, _)) = with_ctx_outside(|c| get_tex_parameter(c, target, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { store_f(params, &v) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some((v, norm)) = with_ctx_outside(|c| get_tex_parameter(c, target, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { store_i(params, &v, norm && pname == GL_TEXTURE_BORDER_COLOR) }
    }
}

fn get_level_parameter(c: &mut Context, target: GLenum, level: GLint, pname: GLenum) -> Option<f32> {
    let proxy = proxy_index(target);
    let Some((ti, face)) = image_target(target).or(proxy.map(|p| (p, 0))) else {
        c.set_error(GL_INVALID_ENUM);
        return None;
    };
    // A rectangle texture has level 0 only (ARB_texture_rectangle).
    let rect = ti == crate::context::texture::RECT;
    if !(0..crate::texture::object::MAX_LEVELS as i32).contains(&level) || (rect && level != 0) {
        c.set_error(GL_INVALID_VALUE);
        return None;
    }
    let bound = c.state().texture.bound(ti);
    let img = match proxy {
        Some(p) => c.state().texture.proxies[p][level as usize].as_ref(),
        None => bound.image(face, level),
    };
    // A cleared proxy level reads as 0 throughout, internal format included (3.8.1).
    if proxy.is_some() && img.is_none() && pname == GL_TEXTURE_INTERNAL_FORMAT {
        return Some(0.0);
    }
    let mut sizes = img.map(|i| i.base.sizes()).unwrap_or_default();
    let dxt = img.and_then(|i| i.dxt());
    if let Some(f) = dxt {
        // S3TC: 4 bits per color component and alpha (RGBA formats), as Mesa reports.
        let a = if f.base() == crate::texture::format::Base::Rgba { 4 } else { 0 };
        sizes = crate::texture::format::ComponentSizes { red: 4, green: 4, blue: 4, alpha: a, ..Default::default() };
    }
    if pname == GL_TEXTURE_COMPRESSED_IMAGE_SIZE {
        // Of a compressed image with blocks only: GL_INVALID_OPERATION for an uncompressed
        // one, a missing level and proxies (which have none), as Mesa.
        return match img.filter(|_| proxy.is_none() && dxt.is_some()) {
            Some(i) => Some(i.blocks.len() as f32),
            None => {
                c.set_error(GL_INVALID_OPERATION);
                None
            }
        };
    }
    Some(match pname {
        GL_TEXTURE_WIDTH => img.map_or(0, |i| i.width + 2 * i.border) as f32,
        GL_TEXTURE_HEIGHT => img.map_or(0, |i| i.height + 2 * i.border) as f32,
        GL_TEXTURE_DEPTH => img.map_or(0, |i| i.depth + 2 * i.border) as f32,
        GL_TEXTURE_BORDER => img.map_or(0, |i| i.border) as f32,
        GL_TEXTURE_INTERNAL_FORMAT => img.map_or(1, |i| i.internal_format) as f32,
        GL_TEXTURE_RED_SIZE => sizes.red as f32,
        GL_TEXTURE_GREEN_SIZE => sizes.green as f32,
        GL_TEXTURE_BLUE_SIZE => sizes.blue as f32,
        GL_TEXTURE_ALPHA_SIZE => sizes.alpha as f32,
        GL_TEXTURE_LUMINANCE_SIZE => sizes.luminance as f32,
        GL_TEXTURE_INTENSITY_SIZE => sizes.intensity as f32,
        // A DEPTH_STENCIL image's depth values are 24-bit ones (EXT_packed_depth_stencil).
        GL_TEXTURE_DEPTH_SIZE if img.is_some_and(|i| i.stencil.is_some()) => 24.0,
        GL_TEXTURE_DEPTH_SIZE => sizes.depth as f32,
        GL_TEXTURE_STENCIL_SIZE => img.map_or(0.0, |i| if i.stencil.is_some() { 8.0 } else { 0.0 }),
        GL_TEXTURE_COMPRESSED => dxt.is_some() as i32 as f32,
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_ctx_outside(|c| get_level_parameter(c, target, level, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { store_f(params, &[v]) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_ctx_outside(|c| get_level_parameter(c, target, level, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { store_i(params, &[v], false) }
    }
}

/// glTexEnv for GL_TEXTURE_ENV (and GL_TEXTURE_FILTER_CONTROL's LOD bias).
fn tex_env(c: &mut Context, target: GLenum, pname: GLenum, v: [f32; 4]) {
    if c.api == crate::context::Api::Es1 && !es1::TEX_ENV_TARGETS.contains(&target) {
        return c.set_error(GL_INVALID_ENUM);
    }
    if target == GL_POINT_SPRITE_ARB {
        // ARB_point_sprite: COORD_REPLACE of the active unit, TRUE or FALSE (anything else
        // GL_INVALID_VALUE, as Mesa), the only pname of this target.
        if pname != GL_COORD_REPLACE_ARB {
            return c.set_error(GL_INVALID_ENUM);
        }
        let bit = 1u8 << c.state().texture.active;
        match v[0] as GLint {
            1 => c.point_mut().coord_replace |= bit,
            0 => c.point_mut().coord_replace &= !bit,
            _ => return c.set_error(GL_INVALID_VALUE),
        }
        // Sprites are set up in the vertex stage, whose parameters are made per draw; the
        // fragment snapshot does not depend on it.
        return;
    }
    let env = &mut c.texture_mut().unit_mut().env;
    let e = v[0] as GLenum;
    match (target, pname) {
        (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => env.lod_bias = v[0],
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => {
            if !matches!(e, GL_MODULATE | GL_DECAL | GL_BLEND | GL_REPLACE | GL_ADD | GL_COMBINE) {
                return c.set_error(GL_INVALID_ENUM);
            }
            env.mode = e;
        }
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => env.color = v.map(|x| x.max(0.0).min(1.0)),
        // Table 3.24's functions (DOT3 for RGB only, ARB and EXT_texture_env_dot3 values),
        // the sources of table 3.25 with 1.4's TEXTUREn crossbar for existing units, and the
        // operands of table 3.26 (alpha takes only the alpha ones): anything else is
        // INVALID_ENUM (3.8.13; ARB_texture_env_combine, ARB_texture_env_crossbar).
        (GL_TEXTURE_ENV, GL_COMBINE_RGB | GL_COMBINE_ALPHA) => {
            let common = matches!(e, GL_REPLACE | GL_MODULATE | GL_ADD | GL_ADD_SIGNED | GL_INTERPOLATE | GL_SUBTRACT);
            let dot3 = matches!(e, GL_DOT3_RGB | GL_DOT3_RGBA | GL_DOT3_RGB_EXT | GL_DOT3_RGBA_EXT);
            if pname == GL_COMBINE_RGB && (common || dot3) {
                env.combine_rgb = e;
            } else if pname == GL_COMBINE_ALPHA && common {
                env.combine_alpha = e;
            } else {
                c.set_error(GL_INVALID_ENUM)
            }
        }
        (GL_TEXTURE_ENV, GL_SOURCE0_RGB..=GL_SOURCE2_RGB | GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA) => {
            let unit = e.wrapping_sub(GL_TEXTURE0) < crate::base::limits::MAX_UNITS as u32;
            if !(unit || matches!(e, GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS)) {
                return c.set_error(GL_INVALID_ENUM);
            }
            if pname <= GL_SOURCE2_RGB {
                env.source_rgb[(pname - GL_SOURCE0_RGB) as usize] = e;
            } else {
                env.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize] = e;
            }
        }
        (GL_TEXTURE_ENV, GL_OPERAND0_RGB..=GL_OPERAND2_RGB | GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA) => {
            let alpha_op = matches!(e, GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA);
            if pname <= GL_OPERAND2_RGB && (alpha_op || matches!(e, GL_SRC_COLOR | GL_ONE_MINUS_SRC_COLOR)) {
                env.operand_rgb[(pname - GL_OPERAND0_RGB) as usize] = e;
            } else if pname >= GL_OPERAND0_ALPHA && alpha_op {
                env.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize] = e;
            } else {
                c.set_error(GL_INVALID_ENUM)
            }
        }
        (GL_TEXTURE_ENV, GL_RGB_SCALE | GL_ALPHA_SCALE) => {
            if !matches!(v[0], 1.0 | 2.0 | 4.0) {
                return c.set_error(GL_INVALID_VALUE);
            }
            if pname == GL_RGB_SCALE {
                env.rgb_scale = v[0];
            } else {
                env.alpha_scale = v[0];
            }
        }
        (GL_TEXTURE_ENV | GL_TEXTURE_FILTER_CONTROL, _) => c.set_error(GL_INVALID_ENUM),
        _ => c.set_error(GL_INVALID_ENUM),
    }
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    with_ctx_list_outside(move |c| {
        // 3.8.13: the scalar forms set single-valued parameters; the color is a vector.
        if pname == GL_TEXTURE_ENV_COLOR {
            return c.set_error(GL_INVALID_ENUM);
        }
        tex_env(c, target, pname, [param, 0.0, 0.0, 0.0])
    })
}

#[no_mangle]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    glTexEnvf(target, pname, param as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: 4 values for the environment color, 1 otherwise (the entry point's contract).
    if let Some(v) = unsafe { read_params_f(params, if pname == GL_TEXTURE_ENV_COLOR { 4 } else { 1 }) } {
        with_ctx_list_outside(move |c| tex_env(c, target, pname, v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    let color = pname == GL_TEXTURE_ENV_COLOR;
    // SAFETY: as for glTexEnvfv.
    if let Some(v) = unsafe { read_params_i(params, if color { 4 } else { 1 }, color) } {
        with_ctx_list_outside(move |c| tex_env(c, target, pname, v))
    }
}

fn get_tex_env(c: &mut Context, target: GLenum, pname: GLenum) -> Option<Vec<f32>> {
    if c.api == crate::context::Api::Es1 && !es1::TEX_ENV_TARGETS.contains(&target) {
        c.set_error(GL_INVALID_ENUM);
        return None;
    }
    let env = &c.state().texture.unit().env;
    let e = |v: GLenum| vec![v as f32];
    Some(match (target, pname) {
        (GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB) => {
            vec![(c.state().point.coord_replace >> c.state().texture.active & 1) as f32]
        }
        (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => vec![env.lod_bias],
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => e(env.mode),
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => env.color.to_vec(),
        (GL_TEXTURE_ENV, GL_COMBINE_RGB) => e(env.combine_rgb),
        (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => e(env.combine_alpha),
        (GL_TEXTURE_ENV, GL_SOURCE0_RGB..=GL_SOURCE2_RGB) => e(env.source_rgb[(pname - GL_SOURCE0_RGB) as usize]),
        (GL_TEXTURE_ENV, GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA) => {
            e(env.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize])
        }
        (GL_TEXTURE_ENV, GL_OPERAND0_RGB..=GL_OPERAND2_RGB) => e(env.operand_rgb[(pname - GL_OPERAND0_RGB) as usize]),
        (GL_TEXTURE_ENV, GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA) => {
            e(env.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize])
        }
        (GL_TEXTURE_ENV, GL_RGB_SCALE) => vec![env.rgb_scale],
        (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => vec![env.alpha_scale],
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_ctx_outside(|c| get_tex_env(c, target, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { store_f(params, &v) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_ctx_outside(|c| get_tex_env(c, target, pname)) {
        // SAFETY: forwarded caller contract.
        unsafe { store_i(params, &v, pname == GL_TEXTURE_ENV_COLOR) }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    with_ctx_outside(|c| {
        if n < 0 {
            c.set_error(GL_INVALID_VALUE);
            return GL_FALSE as GLboolean;
        }
        for i in 0..n as usize {
            if textures.is_null() {
                break;
            }
            // SAFETY: n names at a non-null pointer.
            let t = unsafe { std::ptr::read_unaligned(textures.add(i)) };
            if !c.state().texture.is_texture(t) {
                c.set_error(GL_INVALID_VALUE);
                return GL_FALSE as GLboolean;
            }
        }
        // Every texture is resident in system memory; `residences` is left alone when all
        // are resident (3.8.12).
        let _ = residences;
        GL_TRUE as GLboolean
    })
}

#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    let pairs: Vec<(GLuint, f32)> = if n > 0 && !textures.is_null() && !priorities.is_null() {
        // SAFETY: n names and n priorities at non-null pointers (glPrioritizeTextures contract).
        (0..n as usize)
            .map(|i| unsafe {
                (std::ptr::read_unaligned(textures.add(i)), std::ptr::read_unaligned(priorities.add(i)))
            })
            .collect()
    } else {
        Vec::new()
    };
    with_ctx_list_outside(move |c| {
        if n < 0 {
            return c.set_error(GL_INVALID_VALUE);
        }
        for &(t, p) in &pairs {
            c.texture_mut().with_object_mut(t, |o| o.priority = p.max(0.0).min(1.0));
        }
    })
}

/// Colors of the framebuffer rectangle (rows bottom-up), for glCopyTexImage; pixels outside
/// the framebuffer read as 0 (undefined in GL).
/// The pixel transfer and the imaging stages of a `dims`-dimensional image (2 for
/// glCopyTexSubImage3D's rectangle) apply, which may make it smaller: its size is returned.
fn read_framebuffer(c: &mut Context, dims: u32, x: i32, y: i32, w: i32, h: i32) -> (Vec<[f32; 4]>, i32, i32) {
    let buf = c.read_color_buffer();
    let Some(fb) = c.read_renderer().map(|r| r.resolved_of(buf)) else {
        return (vec![[0.0; 4]; (w.max(0) * h.max(0)) as usize], w, h);
    };
    let mut out = read_rect(&fb, [x, y, w, h], [0.0; 4], |idx| match &fb.color {
        crate::framebuffer::ColorData::U8(px) => crate::framebuffer::unpack(fb.kind, px[idx]),
        crate::framebuffer::ColorData::F32(px) => px[idx].map(|v| v.max(0.0).min(1.0)),
    });
    drop(fb);
    let dims = if dims == 1 { crate::pixel::imaging::Dims::One } else { crate::pixel::imaging::Dims::Two };
    let (nw, nh) = c.transfer_colors(&mut out, w.max(0) as usize, h.max(0) as usize, dims);
    (out, nw as i32, nh as i32)
}

/// The rectangle [x, y, w, h] of the framebuffer (rows bottom-up), each pixel from `at` of
/// its buffer index; pixels outside the framebuffer are `outside` (undefined in GL).
fn read_rect(
    fb: &crate::framebuffer::Framebuffer,
    [x, y, w, h]: [i32; 4],
    outside: [f32; 4],
    at: impl Fn(usize) -> [f32; 4],
) -> Vec<[f32; 4]> {
    let mut out = vec![outside; (w.max(0) * h.max(0)) as usize];
    for j in 0..h {
        for i in 0..w {
            let (sx, sy) = (x as i64 + i as i64, y as i64 + j as i64);
            if sx < 0 || sy < 0 || sx >= fb.width as i64 || sy >= fb.height as i64 {
                continue;
            }
            out[(j * w + i) as usize] = at((sy * fb.width as i64 + sx) as usize);
        }
    }
    out
}

/// Depth values of the framebuffer rectangle in [0, 1] as [d, 0, 0, 1] (rows bottom-up),
/// for glCopyTexImage of depth components; GL_INVALID_OPERATION without a depth buffer
/// (3.8.2). Pixels outside the framebuffer read as 0.
fn read_depth(c: &mut Context, x: i32, y: i32, w: i32, h: i32) -> Result<Vec<[f32; 4]>, GLenum> {
    let Some(fb) = c.read_renderer().map(|r| r.pixels()) else { return Err(GL_INVALID_OPERATION) };
    let Some(depth) = fb.depth.as_ref() else { return Err(GL_INVALID_OPERATION) };
    let max = depth.max_value() as f64;
    Ok(read_rect(&fb, [x, y, w, h], [0.0, 0.0, 0.0, 1.0], |idx| {
        let d = match depth {
            crate::framebuffer::DepthData::D16(v) => v[idx] as f64,
            crate::framebuffer::DepthData::D24(v) | crate::framebuffer::DepthData::D32(v) => v[idx] as f64,
        };
        // Stored depth d of 2^n - 1 maps to d / (2^n - 1) (2.11.1), rounded to f32.
        [(d / max) as f32, 0.0, 0.0, 1.0]
    }))
}

/// Stencil indices of the read framebuffer's rectangle (rows bottom-up), for copies into
/// DEPTH_STENCIL images; 0 outside the framebuffer or without a stencil buffer.
fn read_stencil(c: &mut Context, [x, y, w, h]: [i32; 4]) -> Vec<u8> {
    let Some(fb) = c.read_renderer().map(|r| r.pixels()) else { return vec![0; (w.max(0) * h.max(0)) as usize] };
    let Some(s) = fb.stencil.as_ref() else { return vec![0; (w.max(0) * h.max(0)) as usize] };
    read_rect(&fb, [x, y, w, h], [0.0; 4], |idx| [s[idx] as f32, 0.0, 0.0, 0.0]).iter().map(|p| p[0] as u8).collect()
}

#[allow(clippy::too_many_arguments)]
fn copy_tex_image(
    c: &mut Context,
    dims: u32,
    target: GLenum,
    level: i32,
    internal: GLenum,
    x: i32,
    y: i32,
    w: i32,
    h: i32,
    border: i32,
) {
    let Some((ti, face)) = image_target_dims(target, dims) else { return c.set_error(GL_INVALID_ENUM) };
    // CopyTexImage takes the internal formats of TexImage except 1, 2, 3 and 4 (3.8.2); the
    // spec names no error for them, Mesa and later specs say GL_INVALID_ENUM, for any
    // internal format CopyTexImage does not take.
    if (1..=4).contains(&internal) || crate::texture::format::base_format(internal).is_none() {
        return c.set_error(GL_INVALID_ENUM);
    }
    if !c.fbo_complete_or_error(true) || !c.single_sample_read_or_error() {
        return;
    }
    // Depth internal formats copy the depth buffer (3.8.2), as DEPTH_COMPONENT floats.
    let depth = crate::texture::format::base_format(internal) == Some(crate::texture::format::Base::Depth);
    if !depth && !c.read_color_or_error() {
        return;
    }
    let format = if depth { GL_DEPTH_COMPONENT } else { GL_RGBA };
    let img = ClientImage { dims, width: w, height: h, depth: 1, format, ty: GL_FLOAT };
    if let Err(e) = check_tex_image(target, level, internal, border, &img) {
        return c.set_error(e);
    }
    let (px, w, h) = if depth {
        match read_depth(c, x, y, w, h) {
            Ok(px) => (px, w, h),
            Err(e) => return c.set_error(e),
        }
    } else {
        read_framebuffer(c, dims, x, y, w, h)
    };
    // GL_REDUCE convolution makes the image smaller (3.6.3): the texture takes its size.
    let img = ClientImage { width: w, height: h, ..img };
    // Build a float client image and upload it the usual way (the border is skipped).
    let comps = if depth { 1 } else { 4 };
    // A plain loop: the nested flat_map's inner array iterators made valgrind report a branch
    // on uninitialised bytes (their MaybeUninit storage), in every glCopyTexImage.
    let mut bytes = Vec::with_capacity(px.len() * comps * 4);
    for p in &px {
        for v in &p[..comps] {
            bytes.extend_from_slice(&v.to_ne_bytes());
        }
    }
    let unpack = crate::pixel::PixelStore { alignment: 1, ..Default::default() };
    let mut image = match TexImage::from_client(&bytes, &img, &unpack, internal, border) {
        Ok(i) => i,
        Err(e) => return c.set_error(e),
    };
    if image.stencil.is_some() {
        // DEPTH_STENCIL: the stencil indices come along (inside the border).
        let b = border.max(0);
        let inner_h = if dims >= 2 { h - 2 * b } else { 1 };
        image.stencil = Some(read_stencil(c, [x + b, y + if dims >= 2 { b } else { 0 }, w - 2 * b, inner_h]));
    }
    let name = c.fbo_before_bound_texture(ti);
    {
        let mut obj = c.texture_mut().bound_mut(ti);
        obj.set_image(face, level, Some(image));
        if obj.generate_mipmap && level == obj.base_level {
            let _ = obj.generate_mipmaps(level);
        }
    }
    c.fbo_after_texture(name);
}

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internal: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    with_ctx_list_outside(move |c| copy_tex_image(c, 1, target, level, internal, x, y, width, 1, border))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internal: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    with_ctx_list_outside(move |c| {
        if c.api == crate::context::Api::Es1 {
            if target != es1::TEXTURE_TARGET {
                return c.set_error(GL_INVALID_ENUM);
            }
            if !es1::copy_internal(internal) {
                return c.set_error(GL_INVALID_VALUE);
            }
        }
        copy_tex_image(c, 2, target, level, internal, x, y, width, height, border)
    })
}

#[allow(clippy::too_many_arguments)]
fn copy_tex_sub_image(
    c: &mut Context,
    dims: u32,
    target: GLenum,
    level: i32,
    off: [i32; 3],
    x: i32,
    y: i32,
    w: i32,
    h: i32,
) {
    let Some((ti, face)) = image_target_dims(target, dims) else { return c.set_error(GL_INVALID_ENUM) };
    if w < 0 || h < 0 {
        return c.set_error(GL_INVALID_VALUE);
    }
    if !c.fbo_complete_or_error(true) || !c.single_sample_read_or_error() {
        return;
    }
    let name = c.fbo_before_bound_texture(ti);
    let bound = c.state().texture.bound(ti);
    let Some(dst) = bound.image(face, level) else { return c.set_error(GL_INVALID_OPERATION) };
    let (tw, th, td, b, base) = (dst.width, dst.height, dst.depth, dst.border, dst.base);
    // In i64: an offset near INT_MAX plus the border or the size must not wrap past the check.
    let b = b as i64;
    let (x0, y0, z0) = (
        off[0] as i64 + b,
        if dims >= 2 { off[1] as i64 + b } else { 0 },
        if dims == 3 { off[2] as i64 + b } else { 0 },
    );
    if x0 < 0 || y0 < 0 || z0 < 0 || z0 >= td as i64 || x0 + w as i64 > tw as i64 || y0 + h as i64 > th as i64 {
        return c.set_error(GL_INVALID_VALUE);
    }
    if dst.dxt().is_some() {
        // Whole blocks only (re-encoded from the copied texels), as Mesa.
        if let Err(e) = block_aligned([x0, y0], [w as i64, h as i64], [tw as i64, th as i64]) {
            return c.set_error(e);
        }
    }
    let has_stencil = dst.stencil.is_some();
    drop(bound);
    if base != crate::texture::format::Base::Depth && !c.read_color_or_error() {
        return;
    }
    let stencil = if has_stencil { read_stencil(c, [x, y, w, h]) } else { Vec::new() };
    let px = if base == crate::texture::format::Base::Depth {
        match read_depth(c, x, y, w, h) {
            Ok(px) => (px, w, h),
            Err(e) => return c.set_error(e),
        }
    } else {
        // GL_REDUCE convolution makes the rectangle smaller: that much is replaced (inside
        // the region checked above).
        read_framebuffer(c, dims, x, y, w, h)
    };
    let (px, w, h) = px;
    {
        let mut obj = c.texture_mut().bound_mut(ti);
        let gen = obj.generate_mipmap && level == obj.base_level;
        if let Some(Some(dst)) = obj.faces.get_mut(face).and_then(|f| f.get_mut(level as usize)) {
            for j in 0..h as usize {
                for i in 0..w as usize {
                    let t = ((z0 as usize * th as usize) + y0 as usize + j) * tw as usize + x0 as usize + i;
                    let p = px[j * w as usize + i];
                    dst.data[t] = crate::texture::format::encode(base, crate::texture::format::select(base, p));
                    if let Some(plane) = dst.stencil.as_mut() {
                        plane[t] = stencil[j * w as usize + i];
                    }
                }
            }
            dst.recompress_region([x0 as usize, y0 as usize, z0 as usize], [w as usize, h as usize, 1]);
        }
        if gen {
            let _ = obj.generate_mipmaps(level);
        }
    }
    c.fbo_after_texture(name);
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    with_ctx_list_outside(move |c| copy_tex_sub_image(c, 1, target, level, [xoffset, 0, 0], x, y, width, 1))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    with_ctx_list_outside(move |c| {
        if c.api == crate::context::Api::Es1 && target != es1::TEXTURE_TARGET {
            return c.set_error(GL_INVALID_ENUM);
        }
        copy_tex_sub_image(c, 2, target, level, [xoffset, yoffset, 0], x, y, width, height)
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    with_ctx_list_outside(move |c| {
        copy_tex_sub_image(c, 3, target, level, [xoffset, yoffset, zoffset], x, y, width, height)
    })
}

/// glGetTexImage through the pack state.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, ty: GLenum, pixels: *mut c_void) {
    with_ctx_outside(|c| {
        let Some((ti, face)) = image_target(target) else { return c.set_error(GL_INVALID_ENUM) };
        if level < 0 || level >= crate::texture::object::MAX_LEVELS as i32 {
            return c.set_error(GL_INVALID_VALUE);
        }
        if let Err(e) = crate::texture::upload::check_format_type(format, ty) {
            return c.set_error(e);
        }
        c.fbo_before_bound_texture(ti);
        let bound = c.state().texture.bound(ti);
        let Some(img) = bound.image(face, level) else { return };
        let dims = crate::texture::object::target_dims(target).unwrap_or(2);
        let ci = ClientImage { dims, width: img.width, height: img.height, depth: img.depth, format, ty };
        let pack = c.state().pack;
        let n = match client_extent(&ci, &pack) {
            Ok(n) => n,
            Err(e) => return c.set_error(e),
        };
        let dst = match super::pbo::pack_ptr(&mut c.buffers, &pack, pixels, n) {
            Ok(p) => p,
            Err(e) => return c.set_error(e),
        };
        if dst.is_null() {
            return;
        }
        // SAFETY: the pack state describes n bytes at `dst`, which the application provides
        // (glGetTexImage contract), or `pack_ptr` checked them in the pack buffer.
        let dst = unsafe { std::slice::from_raw_parts_mut(dst, n) };
        let pack = super::pbo::resolved(&pack);
        let packed = if format == GL_DEPTH_STENCIL {
            // EXT_packed_depth_stencil: from a DEPTH_STENCIL image only.
            match img.stencil.as_ref() {
                Some(s) => crate::texture::upload::depth_stencil::pack(&ci, &pack, dst, |i| {
                    let d = f32::from_bits(img.data[i]) as f64;
                    (crate::texture::upload::depth_stencil::to_depth24(d), s[i])
                }),
                None => Err(GL_INVALID_OPERATION),
            }
        } else {
            crate::texture::upload::pack_image(&img.data, img.base, &ci, &pack, dst)
        };
        if let Err(e) = packed {
            c.set_error(e);
        }
    })
}

fn tex_gen(c: &mut Context, coord: GLenum, pname: GLenum, v: [f64; 4]) {
    let i = match coord {
        GL_S => 0,
        GL_T => 1,
        GL_R => 2,
        GL_Q => 3,
        _ => return c.set_error(GL_INVALID_ENUM),
    };
    match pname {
        GL_TEXTURE_GEN_MODE => {
            let m = v[0] as GLenum;
            let ok = match m {
                GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
                GL_SPHERE_MAP => i < 2,
                GL_REFLECTION_MAP | GL_NORMAL_MAP => i < 3,
                _ => false,
            };
            if !ok || m as f64 != v[0] {
                return c.set_error(GL_INVALID_ENUM);
            }
            c.texture_mut().unit_mut().texgen[i].mode = m;
        }
        GL_OBJECT_PLANE => c.texture_mut().unit_mut().texgen[i].object_plane = v.map(|x| x as f32),
        GL_EYE_PLANE => {
            // Stored in eye coordinates: p M^-1 with M the modelview when specified (2.11.4).
            let m = c.modelview.top().as_dmat4();
            let q = m.inverse().transpose() * glam::DVec4::from_array(v);
            let q = if q.is_finite() { q.to_array() } else { v };
            c.texture_mut().unit_mut().texgen[i].eye_plane = q.map(|x| x as f32);
        }
        _ => c.set_error(GL_INVALID_ENUM),
    }
}

macro_rules! texgen_fns {
    ($($name:ident, $namev:ident, $t:ty);*) => {$(
        #[no_mangle]
        /// With a plane (GL_OBJECT_PLANE, GL_EYE_PLANE) the scalar forms take
        /// (param, 0, 0, 0), as Mesa does (docs/COVERAGE.md, differences from the spec).
        pub extern "C" fn $name(coord: GLenum, pname: GLenum, param: $t) {
            with_ctx_list_outside(move |c| tex_gen(c, coord, pname, [param as f64, 0.0, 0.0, 0.0]))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $namev(coord: GLenum, pname: GLenum, params: *const $t) {
            if params.is_null() {
                return;
            }
            let n = if pname == GL_TEXTURE_GEN_MODE { 1 } else { 4 };
            let mut v = [0f64; 4];
            for (k, x) in v.iter_mut().enumerate().take(n) {
                // SAFETY: 1 value for the mode, 4 for a plane, at a non-null pointer.
                *x = unsafe { std::ptr::read_unaligned(params.add(k)) } as f64;
            }
            with_ctx_list_outside(move |c| tex_gen(c, coord, pname, v))
        }
    )*};
}

texgen_fns!(glTexGeni, glTexGeniv, GLint; glTexGenf, glTexGenfv, GLfloat; glTexGend, glTexGendv, GLdouble);

fn get_tex_gen(c: &mut Context, coord: GLenum, pname: GLenum) -> Option<Vec<f64>> {
    let i = match coord {
        GL_S => 0,
        GL_T => 1,
        GL_R => 2,
        GL_Q => 3,
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    };
    let g = c.state().texture.unit().texgen[i];
    Some(match pname {
        GL_TEXTURE_GEN_MODE => vec![g.mode as f64],
        GL_OBJECT_PLANE => g.object_plane.iter().map(|&x| x as f64).collect(),
        GL_EYE_PLANE => g.eye_plane.iter().map(|&x| x as f64).collect(),
        _ => {
            c.set_error(GL_INVALID_ENUM);
            return None;
        }
    })
}

macro_rules! get_texgen_fns {
    ($($name:ident, $t:ty);*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(coord: GLenum, pname: GLenum, params: *mut $t) {
            if let Some(v) = with_ctx_outside(|c| get_tex_gen(c, coord, pname)) {
                if params.is_null() {
                    return;
                }
                for (k, x) in v.iter().enumerate() {
                    // SAFETY: room for the parameter's values (glGetTexGen contract).
                    unsafe { std::ptr::write_unaligned(params.add(k), *x as $t) };
                }
            }
        }
    )*};
}

get_texgen_fns!(glGetTexGeniv, GLint; glGetTexGenfv, GLfloat; glGetTexGendv, GLdouble);

#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    with_ctx_list_outside(move |c| match crate::context::texture::unit_index(texture) {
        Some(u) => c.texture_mut().active = u,
        None => c.set_error(GL_INVALID_ENUM),
    })
}

#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    with_ctx_outside(|c| match crate::context::texture::unit_index(texture) {
        Some(u) => c.arrays_mut().client_active = u,
        None => c.set_error(GL_INVALID_ENUM),
    })
}

/// Texture compression (3.8.3, GL 1.3) with EXT_texture_compression_s3tc's formats
/// (texture::s3tc): glCompressedTexImage2D and glCompressedTexSubImage2D for 2D and cube map
/// face targets (the only ones S3TC takes: glCompressedTexImage1D/3D are GL_INVALID_ENUM,
/// glCompressedTexSubImage1D GL_INVALID_ENUM and glCompressedTexSubImage3D of a 3D texture
/// GL_INVALID_OPERATION, as Mesa), glGetCompressedTexImage. The blocks are copied as they are
/// (the unpack and pack state other than the buffer bindings does not apply: that is
/// ARB_compressed_texture_pixel_storage, GL 4.2), decoded once into the texel store.
///
/// glCompressedTexImage2D's checks, in Mesa's order: GL_INVALID_ENUM for a target other than
/// TEXTURE_2D, a cube face, their proxies, or a format that is not an S3TC one; the unpack
/// buffer's range (GL_INVALID_OPERATION); GL_INVALID_VALUE for a bad level;
/// GL_INVALID_OPERATION for a border; GL_INVALID_VALUE for an image size that is not
/// ceil(w/4) * ceil(h/4) blocks, then the sizes as glTexImage2D checks them (a proxy that
/// does not fit is cleared instead).
fn compressed_tex_image_check(target: GLenum, internal: GLenum) -> Result<Dxt, GLenum> {
    let ok_target = matches!(target, GL_TEXTURE_2D | GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_CUBE_MAP)
        || cube_face(target).is_some();
    if !ok_target {
        return Err(GL_INVALID_ENUM);
    }
    Dxt::from_enum(internal).ok_or(GL_INVALID_ENUM)
}

/// Whether `image_size` is the byte count of a w x h image of `fmt` (a negative one never is).
fn size_matches(fmt: Dxt, w: GLsizei, h: GLsizei, image_size: GLsizei) -> bool {
    image_size >= 0 && fmt.image_bytes(w as i64, h as i64, 1) == Some(image_size as usize)
}

/// The level, border and image-size checks of glCompressedTexImage2D (after the unpack
/// buffer's; see [`compressed_tex_image_check`]).
fn compressed_level_checks(
    fmt: Dxt,
    level: GLint,
    w: GLsizei,
    h: GLsizei,
    border: GLint,
    image_size: GLsizei,
) -> Result<(), GLenum> {
    if !(0..crate::texture::object::MAX_LEVELS as i32).contains(&level) {
        return Err(GL_INVALID_VALUE);
    }
    if border != 0 {
        return Err(GL_INVALID_OPERATION);
    }
    if !size_matches(fmt, w, h, image_size) {
        return Err(GL_INVALID_VALUE);
    }
    Ok(())
}

/// The sizes as glTexImage2D checks them for `target` (level limit, cube faces square):
/// GL_INVALID_VALUE.
fn compressed_dims_check(fmt: Dxt, target: GLenum, level: GLint, w: GLsizei, h: GLsizei) -> Result<(), GLenum> {
    let img = ClientImage { dims: 2, width: w, height: h, depth: 1, format: GL_RGBA, ty: GL_UNSIGNED_BYTE };
    check_tex_image(target, level, fmt.gl_enum(), 0, &img).map(|_| ())
}

/// glCompressedTexImage2D after the target, format and unpack-buffer checks, with the blocks
/// (None: undefined contents, a NULL pointer without an unpack buffer).
#[allow(clippy::too_many_arguments)]
fn compressed_tex_image_exec(
    c: &mut Context,
    fmt: Dxt,
    internal: GLenum,
    target: GLenum,
    level: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    image_size: GLsizei,
    blocks: Option<&[u8]>,
) {
    if let Err(e) = compressed_level_checks(fmt, level, width, height, border, image_size) {
        return c.set_error(e);
    }
    // EXT_texture_sRGB's S3TC formats are the same blocks with sRGB-encoded colors.
    let srgb = crate::texture::format::is_srgb(internal);
    let internal_format = if srgb { fmt.srgb_enum() } else { fmt.gl_enum() };
    if let Some(pi) = proxy_index(target) {
        // A size that does not fit clears the proxy level, with no error (3.8.1).
        let real = if target == GL_PROXY_TEXTURE_CUBE_MAP { GL_TEXTURE_CUBE_MAP_POSITIVE_X } else { GL_TEXTURE_2D };
        let fits = compressed_dims_check(fmt, real, level, width, height).is_ok();
        c.texture_mut().proxies[pi][level as usize] = fits.then(|| TexImage {
            width,
            height,
            depth: 1,
            border: 0,
            internal_format,
            base: fmt.base(),
            data: Vec::new(),
            blocks: Vec::new(),
            stencil: None,
            srgb,
        });
        return;
    }
    if let Err(e) = compressed_dims_check(fmt, target, level, width, height) {
        return c.set_error(e);
    }
    let Some((ti, face)) = image_target_dims(target, 2) else { return c.set_error(GL_INVALID_ENUM) };
    let n = image_size as usize;
    let mut stored = Vec::new();
    if stored.try_reserve_exact(n).is_err() {
        return c.set_error(GL_OUT_OF_MEMORY);
    }
    match blocks {
        Some(b) => stored.extend_from_slice(&b[..n]),
        None => stored.resize(n, 0),
    }
    let data = match s3tc::decode_image(fmt, &stored, width as usize, height as usize, 1) {
        Ok(d) => d,
        Err(e) => return c.set_error(e),
    };
    let image = TexImage {
        width,
        height,
        depth: 1,
        border: 0,
        internal_format,
        base: fmt.base(),
        data,
        blocks: stored,
        stencil: None,
        srgb,
    };
    let name = c.fbo_before_bound_texture(ti);
    let err = {
        let mut obj = c.texture_mut().bound_mut(ti);
        obj.set_image(face, level, Some(image));
        if obj.generate_mipmap && level == obj.base_level {
            obj.generate_mipmaps(level).err()
        } else {
            None
        }
    };
    if let Some(e) = err {
        c.set_error(e);
    }
    c.fbo_after_texture(name);
}

/// The blocks of a compressed command: `n` bytes at `data`, or in the unpack buffer at that
/// offset (its range and mapping checked: GL_INVALID_OPERATION). Ok(None) for a NULL pointer
/// without an unpack buffer.
///
/// # Safety
/// `data` is NULL, an offset into the bound unpack buffer, or points to `n` readable bytes.
unsafe fn compressed_bytes(c: &Context, data: *const c_void, n: usize) -> Result<Option<Vec<u8>>, GLenum> {
    let unpack = c.state().unpack;
    // SAFETY: forwarded caller contract.
    let b = unsafe { super::pbo::unpack_bytes(c, &unpack, data, n) }?;
    let Some(b) = b else { return Ok(None) };
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GL_OUT_OF_MEMORY)?;
    v.extend_from_slice(&b);
    Ok(Some(v))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glCompressedTexImage1D(
    _target: GLenum,
    _level: GLint,
    _internal: GLenum,
    _width: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    // No 1D target takes a compressed format (S3TC is 2D-only), as Mesa: GL_INVALID_ENUM
    // before anything else. Compiled into a display list like the other image commands.
    with_ctx_list_outside(move |c| c.set_error(GL_INVALID_ENUM))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glCompressedTexImage2D(
    target: GLenum,
    level: GLint,
    internal: GLenum,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    if crate::texture::paletted::info(internal).is_some() && with_ctx(|c| c.api == crate::context::Api::Es1) {
        // SAFETY: forwarded caller contract.
        return unsafe {
            super::gles::paletted_tex_image(target, level, internal, width, height, border, image_size, data)
        };
    }
    let pre = compressed_tex_image_check(target, internal);
    if proxy_index(target).is_some() {
        // Proxy queries execute immediately, also while a list is compiled (5.4).
        return with_ctx_outside(|c| match pre {
            Err(e) => c.set_error(e),
            Ok(f) => compressed_tex_image_exec(c, f, internal, target, level, width, height, border, image_size, None),
        });
    }
    let run = move |c: &mut Context, bytes: &Result<Option<Vec<u8>>, GLenum>| match (pre, bytes) {
        (Err(e), _) => c.set_error(e),
        (Ok(_), Err(e)) => c.set_error(*e),
        (Ok(f), Ok(b)) => {
            compressed_tex_image_exec(c, f, internal, target, level, width, height, border, image_size, b.as_deref())
        }
    };
    // The bytes are read only for a command whose image size is the format's for its
    // dimensions, so a wrong image_size never makes softgl read past the caller's memory.
    let bytes = with_ctx(|c| match pre {
        Ok(f) if size_matches(f, width, height, image_size) || c.state().unpack.buffer != 0 => {
            // SAFETY: forwarded caller contract: image_size bytes at `data` (checked to be the
            // format's size for these dimensions), or an unpack-buffer offset.
            Some(unsafe { compressed_bytes(c, data, image_size.max(0) as usize) })
        }
        _ => Some(Ok(None)),
    })
    .unwrap_or(Ok(None));
    if !compiling() {
        return with_ctx_outside(|c| {
            c.state_command();
            run(c, &bytes)
        });
    }
    with_ctx_list_outside(move |c| run(c, &bytes))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glCompressedTexImage3D(
    _target: GLenum,
    _level: GLint,
    _internal: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    // S3TC takes no 3D target (Mesa: GL_INVALID_ENUM, proxies too); softgl has no other
    // specific compressed format.
    with_ctx_list_outside(move |c| c.set_error(GL_INVALID_ENUM))
}

/// glCompressedTexSubImage2D's checks, in Mesa's order: GL_INVALID_ENUM for a target other
/// than TEXTURE_2D or a cube face; GL_INVALID_OPERATION for a format that is not an S3TC
/// one; GL_INVALID_VALUE for a bad level, a negative size, an image size that is not the
/// region's blocks; GL_INVALID_OPERATION without an image at the level or for a format other
/// than the image's; GL_INVALID_VALUE for a region outside the image; GL_INVALID_OPERATION for
/// offsets that are not multiples of 4 or sizes that are not, except where the region reaches
/// the image's edge. Returns (binding index, face, format).
fn compressed_sub_check(
    c: &Context,
    target: GLenum,
    level: GLint,
    off: [i32; 2],
    size: [i32; 2],
    format: GLenum,
    image_size: GLsizei,
) -> Result<(usize, usize, Dxt), GLenum> {
    let (ti, face) = image_target_dims(target, 2).ok_or(GL_INVALID_ENUM)?;
    if ti == crate::context::texture::RECT {
        return Err(GL_INVALID_ENUM);
    }
    let fmt = Dxt::from_enum(format).ok_or(GL_INVALID_OPERATION)?;
    if !(0..crate::texture::object::MAX_LEVELS as i32).contains(&level) {
        return Err(GL_INVALID_VALUE);
    }
    if !size_matches(fmt, size[0], size[1], image_size) {
        return Err(GL_INVALID_VALUE);
    }
    let bound = c.state().texture.bound(ti);
    let img = bound.image(face, level).ok_or(GL_INVALID_OPERATION)?;
    if img.internal_format != format {
        return Err(GL_INVALID_OPERATION);
    }
    let (x0, y0) = (off[0] as i64, off[1] as i64);
    let (w, h) = (img.width as i64, img.height as i64);
    if x0 < 0 || y0 < 0 || x0 + size[0] as i64 > w || y0 + size[1] as i64 > h {
        return Err(GL_INVALID_VALUE);
    }
    block_aligned([x0, y0], [size[0] as i64, size[1] as i64], [w, h])?;
    Ok((ti, face, fmt))
}

/// The S3TC block rule for a sub-image region of an image of `dims` texels: offsets
/// multiples of 4, sizes too except where the region ends at the image's edge
/// (GL_INVALID_OPERATION otherwise, EXT_texture_compression_s3tc).
fn block_aligned(off: [i64; 2], size: [i64; 2], dims: [i64; 2]) -> Result<(), GLenum> {
    let b = s3tc::BLOCK as i64;
    for k in 0..2 {
        if off[k] % b != 0 || (size[k] % b != 0 && off[k] + size[k] != dims[k]) {
            return Err(GL_INVALID_OPERATION);
        }
    }
    Ok(())
}

/// glCompressedTexSubImage2D after its checks: replace the region's blocks and decode them.
#[allow(clippy::too_many_arguments)]
fn compressed_sub_exec(
    c: &mut Context,
    target: GLenum,
    level: GLint,
    off: [i32; 2],
    size: [i32; 2],
    format: GLenum,
    image_size: GLsizei,
    bytes: Option<&[u8]>,
) {
    let (ti, face, fmt) = match compressed_sub_check(c, target, level, off, size, format, image_size) {
        Ok(r) => r,
        Err(e) => return c.set_error(e),
    };
    let Some(src) = bytes else { return };
    if size.contains(&0) {
        return;
    }
    let name = c.fbo_before_bound_texture(ti);
    {
        let mut obj = c.texture_mut().bound_mut(ti);
        let gen = obj.generate_mipmap && level == obj.base_level;
        if let Some(Some(dst)) = obj.faces.get_mut(face).and_then(|f| f.get_mut(level as usize)) {
            let bb = fmt.block_bytes();
            let (bw, sbw) = ((dst.width as usize).div_ceil(4), (size[0] as usize).div_ceil(4));
            let (bx0, by0) = (off[0] as usize / 4, off[1] as usize / 4);
            for j in 0..(size[1] as usize).div_ceil(4) {
                let at = ((by0 + j) * bw + bx0) * bb;
                dst.blocks[at..at + sbw * bb].copy_from_slice(&src[j * sbw * bb..(j + 1) * sbw * bb]);
            }
            let dims = [dst.width as usize, dst.height as usize, 1];
            let (o, sz) = ([off[0] as usize, off[1] as usize, 0], [size[0] as usize, size[1] as usize, 1]);
            s3tc::decode_region(fmt, &dst.blocks, &mut dst.data, dims, o, sz);
        }
        if gen {
            let _ = obj.generate_mipmaps(level);
        }
    }
    c.fbo_after_texture(name);
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glCompressedTexSubImage1D(
    _target: GLenum,
    _level: GLint,
    _x: GLint,
    _width: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    // No 1D image is compressed (S3TC is 2D-only): GL_INVALID_ENUM, as Mesa.
    with_ctx_list_outside(move |c| c.set_error(GL_INVALID_ENUM))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    level: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const c_void,
) {
    // OES_compressed_paletted_texture: no sub-image updates of a paletted image.
    if crate::texture::paletted::info(format).is_some()
        && with_ctx(|c| {
            let es = c.api == crate::context::Api::Es1;
            if es {
                c.set_error(GL_INVALID_OPERATION);
            }
            es
        })
    {
        return;
    }
    let (off, size) = ([x, y], [width, height]);
    let run = move |c: &mut Context, bytes: &Result<Option<Vec<u8>>, GLenum>| match bytes {
        Err(e) => {
            // The checks' error first; the unpack buffer's only for a command that passes.
            match compressed_sub_check(c, target, level, off, size, format, image_size) {
                Err(e2) => c.set_error(e2),
                Ok(_) => c.set_error(*e),
            }
        }
        Ok(b) => compressed_sub_exec(c, target, level, off, size, format, image_size, b.as_deref()),
    };
    let bytes = with_ctx(|c| {
        // Executed now: read only for a command that passes every check. Compiled: the image
        // is checked at execution, so copy whenever the size is the region's (5.4).
        let ok = if c.lists.compiling.is_some() {
            Dxt::from_enum(format).is_some_and(|f| size_matches(f, width, height, image_size))
        } else {
            compressed_sub_check(c, target, level, off, size, format, image_size).is_ok()
        };
        if ok {
            // SAFETY: forwarded caller contract: image_size bytes at `data`, checked to be the
            // region's block bytes, or an unpack-buffer offset.
            Some(unsafe { compressed_bytes(c, data, image_size as usize) })
        } else {
            Some(Ok(None))
        }
    })
    .unwrap_or(Ok(None));
    if !compiling() {
        return with_ctx_outside(|c| {
            c.state_command();
            run(c, &bytes)
        });
    }
    with_ctx_list_outside(move |c| run(c, &bytes))
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    level: GLint,
    _x: GLint,
    _y: GLint,
    _z: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    // A 3D texture (the only 3D target) takes no compressed sub-image: S3TC's 3D images
    // exist only through the generic formats, and Mesa answers GL_INVALID_OPERATION for
    // them; any other target is GL_INVALID_ENUM.
    with_ctx_list_outside(move |c| {
        if target != GL_TEXTURE_3D {
            return c.set_error(GL_INVALID_ENUM);
        }
        let _ = level;
        c.set_error(GL_INVALID_OPERATION)
    })
}

/// glGetCompressedTexImage: the image's blocks as they were given (or encoded), written to
/// `img` or at that offset into the pixel pack buffer (its range checked:
/// GL_INVALID_OPERATION). GL_INVALID_ENUM for a target that is not an image target (proxies,
/// GL_TEXTURE_CUBE_MAP), GL_INVALID_VALUE for a bad level or one without an image (Mesa),
/// GL_INVALID_OPERATION for an uncompressed image.
#[no_mangle]
pub unsafe extern "C" fn glGetCompressedTexImage(target: GLenum, level: GLint, img: *mut c_void) {
    with_ctx_outside(|c| {
        let Some((ti, face)) = image_target(target) else { return c.set_error(GL_INVALID_ENUM) };
        if !(0..crate::texture::object::MAX_LEVELS as i32).contains(&level) {
            return c.set_error(GL_INVALID_VALUE);
        }
        c.fbo_before_bound_texture(ti);
        let bound = c.state().texture.bound(ti);
        let Some(image) = bound.image(face, level) else { return c.set_error(GL_INVALID_VALUE) };
        if image.dxt().is_none() {
            return c.set_error(GL_INVALID_OPERATION);
        }
        let blocks = &image.blocks;
        let pack = c.state().pack;
        let dst = match super::pbo::pack_ptr(&mut c.buffers, &pack, img, blocks.len()) {
            Ok(p) => p,
            Err(e) => return c.set_error(e),
        };
        if dst.is_null() || blocks.is_empty() {
            return;
        }
        // SAFETY: the caller provides GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes at `img`
        // (glGetCompressedTexImage contract), or `pack_ptr` checked them in the pack buffer.
        unsafe { std::ptr::copy_nonoverlapping(blocks.as_ptr(), dst, blocks.len()) };
    })
}
