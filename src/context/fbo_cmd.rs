//! The framebuffer-object commands on the context (4.4 of the GL 3.0 compatibility text as
//! ARB_framebuffer_object states it; the EXT commands are the same with one binding point):
//! object names, renderbuffer storage, attachments, status and queries, glGenerateMipmap.
//! Errors are checked in Mesa's order where the spec leaves it open.

use super::fbo::{
    check_textarget, color_index, level_ok, renderbuffer_format, status, texture_renderable, Attachment, Point,
    Renderable, TexAttach, MAX_COLOR_ATTACHMENTS, MAX_RENDERBUFFER_SIZE, MAX_SAMPLES,
};
use super::texture::target_index;
use super::Context;
use crate::gl::*;
use crate::texture::object::{cube_face, MAX_3D_TEXTURE_SIZE};

/// The attachment points `attachment` names: GL_INVALID_OPERATION for a color attachment
/// past GL_MAX_COLOR_ATTACHMENTS, GL_INVALID_ENUM for anything else unknown.
pub fn points(attachment: GLenum) -> Result<&'static [Point], GLenum> {
    const COLOR: [[Point; 1]; MAX_COLOR_ATTACHMENTS] = {
        let mut a = [[Point::Depth]; MAX_COLOR_ATTACHMENTS];
        let mut i = 0;
        while i < MAX_COLOR_ATTACHMENTS {
            a[i] = [Point::Color(i)];
            i += 1;
        }
        a
    };
    Ok(match attachment {
        GL_DEPTH_ATTACHMENT => &[Point::Depth],
        GL_STENCIL_ATTACHMENT => &[Point::Stencil],
        GL_DEPTH_STENCIL_ATTACHMENT => &[Point::Depth, Point::Stencil],
        a if color_index(a).is_some() => &COLOR[color_index(a).expect("checked")],
        a if (GL_COLOR_ATTACHMENT0..=GL_COLOR_ATTACHMENT15).contains(&a) => return Err(GL_INVALID_OPERATION),
        _ => return Err(GL_INVALID_ENUM),
    })
}

impl Context {
    /// glGenFramebuffers.
    pub fn gen_framebuffers(&mut self, n: usize) -> Vec<u32> {
        self.fbo.table().gen_framebuffers(n)
    }

    /// glGenRenderbuffers.
    pub fn gen_renderbuffers(&mut self, n: usize) -> Vec<u32> {
        self.fbo.table().gen_renderbuffers(n)
    }

    /// glIsFramebuffer: a name that has been bound (and not deleted).
    pub fn is_framebuffer(&self, name: u32) -> bool {
        name != 0 && self.fbo.table().fbos.contains_key(&name)
    }

    /// glIsRenderbuffer.
    pub fn is_renderbuffer(&self, name: u32) -> bool {
        name != 0 && self.fbo.table().rbs.contains_key(&name)
    }

    /// glDeleteFramebuffers: a bound one is unbound first (as glBindFramebuffer with 0 for
    /// the targets it is bound to).
    pub fn delete_framebuffers(&mut self, names: &[u32]) {
        for &n in names.iter().filter(|&&n| n != 0) {
            let (d, r) = (self.fbo.draw, self.fbo.read);
            if d == n || r == n {
                self.set_fbo_bindings(if d == n { 0 } else { d }, if r == n { 0 } else { r });
            }
            self.fbo.table().delete_framebuffer(n);
        }
    }

    /// glDeleteRenderbuffers: a bound one is unbound; its images attached to the bound
    /// framebuffers are detached (4.4.2.2; other framebuffer objects keep them).
    pub fn delete_renderbuffers(&mut self, names: &[u32]) {
        let mut detached = false;
        for &n in names.iter().filter(|&&n| n != 0) {
            if self.fbo.renderbuffer == n {
                self.fbo.renderbuffer = 0;
            }
            let bound = [self.fbo.draw, self.fbo.read];
            let mut t = self.fbo.table();
            let Some(rb) = t.delete_renderbuffer(n) else { continue };
            for b in bound.iter().filter(|&&b| b != 0) {
                if let Some(f) = t.fbos.get_mut(b) {
                    for p in f.color.iter_mut().chain([&mut f.depth, &mut f.stencil]) {
                        if matches!(p, Attachment::Renderbuffer(_, r) if std::sync::Arc::ptr_eq(r, &rb)) {
                            *p = Attachment::None;
                            detached = true;
                        }
                    }
                }
            }
        }
        if detached {
            self.fbo_rebuild();
        }
    }

    /// glBindRenderbuffer(EXT).
    pub fn bind_renderbuffer(&mut self, target: GLenum, name: u32) {
        if target != GL_RENDERBUFFER {
            return self.set_error(GL_INVALID_ENUM);
        }
        if name != 0 {
            self.fbo.table().renderbuffer_or_new(name);
        }
        self.fbo.renderbuffer = name;
    }

    /// glRenderbufferStorage(Multisample) (4.4.2.1), `samples` None for the single-sample
    /// command.
    pub fn renderbuffer_storage(&mut self, target: GLenum, samples: Option<i32>, internal: GLenum, w: i32, h: i32) {
        if target != GL_RENDERBUFFER {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.fbo.renderbuffer == 0 {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let Some(r) = renderbuffer_format(internal) else { return self.set_error(GL_INVALID_ENUM) };
        if !(0..=MAX_RENDERBUFFER_SIZE).contains(&w) || !(0..=MAX_RENDERBUFFER_SIZE).contains(&h) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if samples.is_some_and(|s| !(0..=MAX_SAMPLES).contains(&s)) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let name = self.fbo.renderbuffer;
        let rb = self.fbo.table().renderbuffer_or_new(name);
        // What was drawn into the old storage through a copy is copied back first.
        self.fbo_sync();
        // Mesa's llvmpipe gives 4 samples for any request of 1 to 4.
        let samples = if samples.unwrap_or(0) > 0 { MAX_SAMPLES } else { 0 };
        let res = rb.lock().unwrap_or_else(|e| e.into_inner()).storage(internal, r, w, h, samples);
        if let Err(e) = res {
            return self.set_error(e);
        }
        if self.bound_fbos_attach_renderbuffer(&rb) {
            self.fbo_rebuild();
        }
    }

    fn bound_fbos_attach_renderbuffer(&self, rb: &super::fbo::RbRef) -> bool {
        let t = self.fbo.table();
        [self.fbo.draw, self.fbo.read].iter().filter(|&&b| b != 0).any(|b| {
            t.fbos.get(b).is_some_and(|f| {
                f.color
                    .iter()
                    .chain([&f.depth, &f.stencil])
                    .any(|a| matches!(a, Attachment::Renderbuffer(_, r) if std::sync::Arc::ptr_eq(r, rb)))
            })
        })
    }

    /// glGetRenderbufferParameteriv.
    pub fn renderbuffer_parameter(&mut self, target: GLenum, pname: GLenum) -> Result<i32, GLenum> {
        if target != GL_RENDERBUFFER {
            return Err(GL_INVALID_ENUM);
        }
        if self.fbo.renderbuffer == 0 {
            return Err(GL_INVALID_OPERATION);
        }
        let rb = self.fbo.table().renderbuffer_or_new(self.fbo.renderbuffer);
        let rb = rb.lock().unwrap_or_else(|e| e.into_inner());
        let r = rb.renderable;
        let bits = r.map_or([0; 4], |r| r.color_bits());
        Ok(match pname {
            GL_RENDERBUFFER_WIDTH => rb.width,
            GL_RENDERBUFFER_HEIGHT => rb.height,
            GL_RENDERBUFFER_INTERNAL_FORMAT => rb.internal_format as i32,
            GL_RENDERBUFFER_RED_SIZE => bits[0],
            GL_RENDERBUFFER_GREEN_SIZE => bits[1],
            GL_RENDERBUFFER_BLUE_SIZE => bits[2],
            GL_RENDERBUFFER_ALPHA_SIZE => bits[3],
            GL_RENDERBUFFER_DEPTH_SIZE => r.map_or(0, |r| r.depth_bits() as i32),
            GL_RENDERBUFFER_STENCIL_SIZE => r.map_or(0, |r| if r.has_stencil() { 8 } else { 0 }),
            GL_RENDERBUFFER_SAMPLES => rb.samples,
            _ => return Err(GL_INVALID_ENUM),
        })
    }

    /// glCheckFramebufferStatus: the window's framebuffer is always complete.
    pub fn check_framebuffer_status(&mut self, target: GLenum) -> Result<GLenum, GLenum> {
        let name = self.fbo_binding(target)?;
        if name == 0 {
            return Ok(GL_FRAMEBUFFER_COMPLETE);
        }
        let t = self.fbo.table();
        let textures = self.state.get().texture.table();
        let f = t.fbos.get(&name).cloned().unwrap_or_default();
        Ok(status(&f, &textures, &t.orphans))
    }

    /// The bound object of `target` for an attachment command: GL_INVALID_OPERATION for the
    /// window's framebuffer.
    fn attach_target(&self, target: GLenum) -> Result<u32, GLenum> {
        match self.fbo_binding(target)? {
            0 => Err(GL_INVALID_OPERATION),
            n => Ok(n),
        }
    }

    /// Replace the attachments at `pts` of framebuffer object `name` and remake the
    /// framebuffers if it is bound.
    fn set_attachment(&mut self, name: u32, pts: &[Point], a: Attachment) {
        {
            let mut t = self.fbo.table();
            let f = t.framebuffer_or_new(name);
            for &p in pts {
                *f.point_mut(p) = a.clone();
            }
            t.sweep_orphans();
        }
        if name == self.fbo.draw || name == self.fbo.read {
            self.fbo_rebuild();
        }
    }

    /// glFramebufferRenderbuffer.
    pub fn framebuffer_renderbuffer(&mut self, target: GLenum, attachment: GLenum, rb_target: GLenum, rb: u32) {
        if rb_target != GL_RENDERBUFFER {
            return self.set_error(GL_INVALID_ENUM);
        }
        if let Err(e) = self.fbo_binding(target) {
            return self.set_error(e);
        }
        let obj = if rb == 0 {
            None
        } else {
            let found = self.fbo.table().rbs.get(&rb).cloned();
            match found {
                Some(r) => Some(r),
                None => return self.set_error(GL_INVALID_OPERATION),
            }
        };
        let name = match self.attach_target(target) {
            Ok(n) => n,
            Err(e) => return self.set_error(e),
        };
        let pts = match points(attachment) {
            Ok(p) => p,
            Err(e) => return self.set_error(e),
        };
        let a = obj.map_or(Attachment::None, |o| Attachment::Renderbuffer(rb, o));
        self.set_attachment(name, pts, a);
    }

    /// glFramebufferTexture{1D,2D,3D} (`dims` 1..3, `textarget` as passed) and
    /// glFramebufferTextureLayer (`dims` 0: no textarget, a 3D texture).
    #[allow(clippy::too_many_arguments)]
    pub fn framebuffer_texture(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        dims: u32,
        textarget: GLenum,
        texture: u32,
        level: i32,
        layer: i32,
    ) {
        if let Err(e) = self.fbo_binding(target) {
            return self.set_error(e);
        }
        let mut att = Attachment::None;
        if texture != 0 {
            let found = self.state.get().texture.table().objects.get(&texture).map(|o| o.target);
            let Some(tex_target) = found else { return self.set_error(GL_INVALID_OPERATION) };
            let (textarget, face) = if dims == 0 {
                // Layers of 3D textures only (no array textures).
                if tex_target != GL_TEXTURE_3D {
                    return self.set_error(GL_INVALID_OPERATION);
                }
                (GL_TEXTURE_3D, 0)
            } else {
                match check_textarget(dims, textarget, tex_target) {
                    Ok(f) => (textarget, f),
                    Err(e) => return self.set_error(e),
                }
            };
            let three = textarget == GL_TEXTURE_3D;
            if three && !(0..MAX_3D_TEXTURE_SIZE).contains(&layer) {
                return self.set_error(GL_INVALID_VALUE);
            }
            if !level_ok(textarget, level) {
                return self.set_error(GL_INVALID_VALUE);
            }
            att = Attachment::Texture(TexAttach {
                name: texture,
                orphan: None,
                textarget,
                face,
                level,
                layer: if three { layer } else { 0 },
            });
        }
        let name = match self.attach_target(target) {
            Ok(n) => n,
            Err(e) => return self.set_error(e),
        };
        let pts = match points(attachment) {
            Ok(p) => p,
            Err(e) => return self.set_error(e),
        };
        self.set_attachment(name, pts, att);
    }

    /// glGetFramebufferAttachmentParameteriv.
    pub fn framebuffer_attachment_parameter(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        pname: GLenum,
    ) -> Result<i32, GLenum> {
        let name = self.fbo_binding(target)?;
        if name == 0 {
            return self.default_attachment_parameter(attachment, pname);
        }
        let pts = points(attachment)?;
        let t = self.fbo.table();
        let f = t.fbos.get(&name).cloned().unwrap_or_default();
        let a = f.point(pts[0]).clone();
        if pts.len() == 2 && !a.same_image(f.point(pts[1])) {
            // DEPTH_STENCIL_ATTACHMENT names one image only when both points hold it.
            return Err(GL_INVALID_OPERATION);
        }
        let textures = self.state.get().texture.table();
        let renderable = match &a {
            Attachment::None => None,
            Attachment::Renderbuffer(_, rb) => rb.lock().unwrap_or_else(|e| e.into_inner()).renderable,
            Attachment::Texture(ta) => {
                let obj = match ta.orphan {
                    Some(k) => t.orphans.get(&k).cloned(),
                    None => textures.objects.get(&ta.name).cloned(),
                };
                obj.and_then(|o| o.image(ta.face, ta.level).and_then(texture_renderable))
            }
        };
        let is_tex = matches!(a, Attachment::Texture(_));
        let ty = match a {
            Attachment::None => GL_NONE,
            Attachment::Renderbuffer(..) => GL_RENDERBUFFER,
            Attachment::Texture(_) => GL_TEXTURE,
        };
        let size = |c: usize| -> i32 {
            match (c, renderable) {
                (0..=3, Some(r)) => r.color_bits()[c],
                (4, Some(r)) => r.depth_bits() as i32,
                (5, Some(r)) if r.has_stencil() => 8,
                _ => 0,
            }
        };
        match pname {
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => return Ok(ty as i32),
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => {
                return Ok(match &a {
                    Attachment::None => 0,
                    Attachment::Renderbuffer(n, _) => *n as i32,
                    Attachment::Texture(ta) => ta.name as i32,
                })
            }
            _ => {}
        }
        if ty == GL_NONE {
            // 6.1.3 (GL 3.0): no image attached, only the type and name can be queried.
            return Err(GL_INVALID_OPERATION);
        }
        Ok(match (pname, &a) {
            (GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, Attachment::Texture(ta)) => ta.level,
            (GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE, Attachment::Texture(ta)) => {
                if cube_face(ta.textarget).is_some() {
                    ta.textarget as i32
                } else {
                    0
                }
            }
            (GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER, Attachment::Texture(ta)) => ta.layer,
            (GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, _) => size(0),
            (GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE, _) => size(1),
            (GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE, _) => size(2),
            (GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, _) => size(3),
            (GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, _) => size(4),
            (GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, _) => size(5),
            (GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, _) => {
                if pts.len() == 2 {
                    return Err(GL_INVALID_OPERATION);
                }
                match renderable {
                    Some(Renderable::Stencil) => GL_INDEX as i32,
                    Some(_) if pts[0] == Point::Stencil => GL_INDEX as i32,
                    Some(_) => GL_UNSIGNED_NORMALIZED as i32,
                    None => GL_NONE as i32,
                }
            }
            // EXT_framebuffer_sRGB with ARB_framebuffer_object: SRGB for sRGB images.
            (GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, _) => {
                if super::fbo::attachment_srgb(&a, &textures, &t.orphans) {
                    GL_SRGB_EXT as i32
                } else {
                    GL_LINEAR as i32
                }
            }
            _ => {
                let _ = is_tex;
                return Err(GL_INVALID_ENUM);
            }
        })
    }

    /// glGetFramebufferAttachmentParameteriv on the window's framebuffer
    /// (ARB_framebuffer_object): its buffers by their names.
    fn default_attachment_parameter(&mut self, attachment: GLenum, pname: GLenum) -> Result<i32, GLenum> {
        let Some(fb) = self.window_renderer().map(|r| r.fb()) else { return Err(GL_INVALID_OPERATION) };
        let (has_back, depth, stencil, bits) =
            (fb.back.is_some(), fb.depth_bits() as i32, fb.stencil.is_some(), fb.kind.bits());
        let exists = match attachment {
            GL_FRONT | GL_FRONT_LEFT | GL_LEFT => Some(true),
            GL_BACK | GL_BACK_LEFT => Some(has_back),
            GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_RIGHT => Some(false),
            GL_DEPTH => Some(depth > 0),
            GL_STENCIL => Some(stencil),
            a if (GL_AUX0..GL_AUX0 + 4).contains(&a) => Some(false),
            _ => None,
        };
        let Some(exists) = exists else { return Err(GL_INVALID_ENUM) };
        if pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE {
            return Ok(if exists { GL_FRAMEBUFFER_DEFAULT } else { GL_NONE } as i32);
        }
        if !exists {
            return Err(GL_INVALID_OPERATION);
        }
        let color = !matches!(attachment, GL_DEPTH | GL_STENCIL);
        let pick = |c: usize| if color { bits[c] } else { 0 };
        Ok(match pname {
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => 0,
            GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE => pick(0),
            GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE => pick(1),
            GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE => pick(2),
            GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE => pick(3),
            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE => {
                if attachment == GL_DEPTH {
                    depth
                } else {
                    0
                }
            }
            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE => {
                if attachment == GL_STENCIL {
                    8
                } else {
                    0
                }
            }
            GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE => match attachment {
                GL_STENCIL => GL_INDEX as i32,
                _ => GL_UNSIGNED_NORMALIZED as i32,
            },
            GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING => GL_LINEAR as i32,
            _ => return Err(GL_INVALID_ENUM),
        })
    }

    /// glGenerateMipmap (3.8.8 of GL 3.0): the levels above the base level of the bound
    /// texture of `target` from its base image, by the box filter of GL_GENERATE_MIPMAP.
    pub fn generate_mipmap(&mut self, target: GLenum) {
        // Rectangle textures have no mipmaps (ARB_texture_rectangle).
        let Some(ti) = target_index(target).filter(|_| target != GL_TEXTURE_RECTANGLE_ARB) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        let name = self.state.get().texture.unit().bound[ti];
        self.fbo_before_texture(name);
        let obj = self.state.get().texture.bound(ti);
        let Some(base) = obj.image(0, obj.base_level) else { return };
        if super::fbo::is_depth_stencil_format(base.internal_format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if obj.faces.len() == 6 {
            let b = obj.base_level;
            let cube = (0..6).all(|f| {
                obj.image(f, b).is_some_and(|m| {
                    m.width == base.width && m.width == m.height && m.internal_format == base.internal_format
                })
            });
            if !cube {
                return self.set_error(GL_INVALID_OPERATION);
            }
        }
        let level = obj.base_level;
        drop(obj);
        let res = self.texture_mut().bound_mut(ti).generate_mipmaps(level);
        if let Err(e) = res {
            self.set_error(e);
        }
        self.fbo_after_texture(name);
        self.invalidate();
    }
}

impl Attachment {
    /// Whether both name the same image (the same renderbuffer, or the same texture image).
    pub fn same_image(&self, other: &Attachment) -> bool {
        match (self, other) {
            (Attachment::None, Attachment::None) => true,
            (Attachment::Renderbuffer(_, a), Attachment::Renderbuffer(_, b)) => std::sync::Arc::ptr_eq(a, b),
            (Attachment::Texture(a), Attachment::Texture(b)) => a == b,
            _ => false,
        }
    }
}
