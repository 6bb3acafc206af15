//! Texture state of a context (3.8): texture objects by name, the default object of each
//! target, and the texture unit's bindings and environment.
//!
//! Objects are shared with recorded draws through `Arc`: a draw snapshots the object it
//! samples, and a later glTexImage/glTexParameter copies the object first if a recorded draw
//! still holds it (copy on write), so deferred rasterization sees the texture as it was when
//! the draw was issued.

use crate::base::limits::MAX_UNITS;
use crate::gl::*;
use crate::texture::env::TexEnv;
use crate::texture::object::TextureObject;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard};

/// Targets with a binding point, in the order of `TextureUnit::bound`.
pub const TARGETS: [GLenum; 5] =
    [GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_RECTANGLE_ARB];

/// The TARGETS index of GL_TEXTURE_RECTANGLE_ARB.
pub const RECT: usize = 4;

/// Index of a bindable target.
pub fn target_index(target: GLenum) -> Option<usize> {
    TARGETS.iter().position(|&t| t == target)
}

/// The unit index of GL_TEXTUREi, if it names one of the MAX_UNITS units.
pub fn unit_index(texture: GLenum) -> Option<usize> {
    let u = texture.wrapping_sub(GL_TEXTURE0) as usize;
    (u < MAX_UNITS).then_some(u)
}

/// Per-unit enables (bit order): TEXTURE_1D, 2D, 3D, CUBE_MAP, TEXTURE_GEN_S, T, R, Q,
/// TEXTURE_RECTANGLE_ARB.
pub const UNIT_CAPS: [GLenum; 9] = [
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
    GL_TEXTURE_RECTANGLE_ARB,
];

#[derive(Clone, Debug)]
pub struct TextureUnit {
    /// Bound texture name per target (0: the default texture).
    pub bound: [u32; 5],
    pub env: TexEnv,
    /// Bits of UNIT_CAPS.
    pub enables: u16,
    /// Coordinate generation for S, T, R, Q.
    pub texgen: [crate::vertex::texgen::TexGenCoord; 4],
}

/// The texture objects of one namespace: a context's, or the one contexts created with an
/// OSMesa sharelist share (the default textures, name 0, are per context).
#[derive(Debug, Default)]
pub struct TextureTable {
    pub objects: HashMap<u32, Arc<TextureObject>>,
    /// Names returned by glGenTextures and not yet deleted (bound or not).
    pub names: std::collections::BTreeSet<u32>,
    /// The last name glGenTextures gave.
    last_name: u32,
}

/// The bound object of a target, for modification: the context's default object, or the
/// named object in the (locked) table, copied on first write if a recorded draw holds it.
pub enum BoundMut<'a> {
    Default(&'a mut TextureObject),
    Named(MutexGuard<'a, TextureTable>, u32),
}

impl std::ops::Deref for BoundMut<'_> {
    type Target = TextureObject;
    fn deref(&self) -> &TextureObject {
        match self {
            BoundMut::Default(o) => o,
            BoundMut::Named(t, name) => &t.objects[name],
        }
    }
}

impl std::ops::DerefMut for BoundMut<'_> {
    fn deref_mut(&mut self) -> &mut TextureObject {
        match self {
            BoundMut::Default(o) => o,
            BoundMut::Named(t, name) => Arc::make_mut(t.objects.get_mut(name).expect("inserted by bound_mut")),
        }
    }
}

#[derive(Clone, Debug)]
pub struct TextureState {
    /// The object namespace (shared with other contexts through the OSMesa sharelist).
    pub table: Arc<Mutex<TextureTable>>,
    pub defaults: [Arc<TextureObject>; 5],
    pub units: [TextureUnit; MAX_UNITS],
    /// glActiveTexture's unit.
    pub active: usize,
    /// Proxy texture state (3.8.1) per target of TARGETS and level: the image description
    /// (no texels) of the last glTexImage on the proxy target that could be supported.
    pub proxies: [[Option<crate::texture::object::TexImage>; crate::texture::object::MAX_LEVELS]; 5],
}

impl Default for TextureState {
    fn default() -> Self {
        TextureState {
            table: Arc::default(),
            defaults: TARGETS.map(|t| Arc::new(TextureObject::new(t))),
            units: std::array::from_fn(|_| TextureUnit {
                bound: [0; 5],
                env: TexEnv::default(),
                enables: 0,
                texgen: crate::vertex::texgen::initial(),
            }),
            active: 0,
            proxies: Default::default(),
        }
    }
}

impl TextureUnit {
    /// Whether capability `cap` (one of UNIT_CAPS) is enabled on this unit.
    pub fn enabled(&self, cap: GLenum) -> bool {
        UNIT_CAPS.iter().position(|&c| c == cap).is_some_and(|b| self.enables & (1 << b) != 0)
    }

    /// Which of GL_TEXTURE_GEN_S, T, R, Q are enabled (bits 4..8 of UNIT_CAPS), and whether
    /// any is (checked on every glBegin, so without searching UNIT_CAPS).
    #[inline]
    pub fn texgen_enabled(&self) -> ([bool; 4], bool) {
        let g = self.enables >> 4 & 15;
        ([g & 1 != 0, g & 2 != 0, g & 4 != 0, g & 8 != 0], g != 0)
    }

    /// The enabled target by the precedence of 3.8.15 and ARB_texture_rectangle (cube map,
    /// rectangle, 3D, 2D, 1D), as an index of TARGETS.
    pub fn enabled_target(&self) -> Option<usize> {
        // (enable bit, TARGETS index); the rectangle's bit follows the texgen ones.
        [(3usize, 3usize), (8, RECT), (2, 2), (1, 1), (0, 0)]
            .into_iter()
            .find(|&(bit, _)| self.enables & (1 << bit) != 0)
            .map(|(_, i)| i)
    }
}

impl TextureState {
    /// The active unit.
    pub fn unit(&self) -> &TextureUnit {
        &self.units[self.active]
    }

    pub fn unit_mut(&mut self) -> &mut TextureUnit {
        &mut self.units[self.active]
    }

    /// The object table, usable even if a thread panicked while holding it (every entry is
    /// a complete object at any point a panic can occur).
    pub fn table(&self) -> MutexGuard<'_, TextureTable> {
        self.table.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// n unused names (3.8.12).
    pub fn gen(&mut self, n: usize) -> Vec<u32> {
        let t = &mut *self.table();
        super::gen_names(&mut t.names, &mut t.last_name, n, |k| t.objects.contains_key(&k))
    }

    /// The object bound to `target` (index into TARGETS).
    pub fn bound(&self, ti: usize) -> Arc<TextureObject> {
        self.bound_on(self.active, ti)
    }

    /// The object bound to target `ti` of unit `u`.
    pub fn bound_on(&self, u: usize, ti: usize) -> Arc<TextureObject> {
        let name = self.units[u].bound[ti];
        if name == 0 {
            return self.defaults[ti].clone();
        }
        self.table().objects.get(&name).cloned().unwrap_or_else(|| self.defaults[ti].clone())
    }

    /// The bound object for modification (copied first if a recorded draw holds it).
    pub fn bound_mut(&mut self, ti: usize) -> BoundMut<'_> {
        let name = self.units[self.active].bound[ti];
        if name == 0 {
            return BoundMut::Default(Arc::make_mut(&mut self.defaults[ti]));
        }
        let mut t = self.table.lock().unwrap_or_else(|e| e.into_inner());
        t.objects.entry(name).or_insert_with(|| Arc::new(TextureObject::new(TARGETS[ti])));
        BoundMut::Named(t, name)
    }

    /// Modify the object named `name`, if it exists.
    pub fn with_object_mut(&mut self, name: u32, f: impl FnOnce(&mut TextureObject)) {
        if let Some(o) = self.table().objects.get_mut(&name) {
            f(Arc::make_mut(o))
        }
    }

    /// glBindTexture; Err for a name whose object has another target.
    pub fn bind(&mut self, ti: usize, name: u32) -> Result<(), GLenum> {
        if name != 0 {
            let mut t = self.table();
            match t.objects.get(&name) {
                Some(o) if o.target != TARGETS[ti] => return Err(GL_INVALID_OPERATION),
                Some(_) => {}
                None => {
                    t.objects.insert(name, Arc::new(TextureObject::new(TARGETS[ti])));
                    t.names.insert(name);
                }
            }
        }
        self.unit_mut().bound[ti] = name;
        Ok(())
    }

    /// glDeleteTextures: bound names of this context revert to the default texture
    /// (3.8.12). A context sharing the table that still has the name bound falls back to
    /// its default texture too (GL would keep the object alive while bound there).
    pub fn delete(&mut self, names: &[u32]) {
        {
            let mut t = self.table();
            for &n in names.iter().filter(|&&n| n != 0) {
                t.objects.remove(&n);
                t.names.remove(&n);
            }
        }
        for u in self.units.iter_mut() {
            for b in u.bound.iter_mut() {
                if *b != 0 && names.contains(b) {
                    *b = 0;
                }
            }
        }
    }

    pub fn is_texture(&self, name: u32) -> bool {
        name != 0 && self.table().objects.contains_key(&name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texgen_bits_are_the_texgen_caps() {
        let gens = [GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q];
        for enables in 0..=511u16 {
            let u = TextureUnit { enables, ..TextureState::default().units[0].clone() };
            let (bits, any) = u.texgen_enabled();
            assert_eq!(bits, gens.map(|c| u.enabled(c)), "{enables:#x}");
            assert_eq!(any, bits.contains(&true));
        }
    }

    #[test]
    fn enabled_target_precedence_cube_rect_3d_2d_1d() {
        let mut u = TextureState::default().units[0].clone();
        let bit = |cap| 1u16 << UNIT_CAPS.iter().position(|&c| c == cap).unwrap();
        u.enables = bit(GL_TEXTURE_1D) | bit(GL_TEXTURE_2D) | bit(GL_TEXTURE_3D) | bit(GL_TEXTURE_RECTANGLE_ARB);
        assert_eq!(u.enabled_target(), Some(RECT));
        u.enables |= bit(GL_TEXTURE_CUBE_MAP);
        assert_eq!(u.enabled_target(), Some(3));
        u.enables = bit(GL_TEXTURE_2D) | bit(GL_TEXTURE_GEN_S);
        assert_eq!(u.enabled_target(), Some(1));
        u.enables = bit(GL_TEXTURE_GEN_Q);
        assert_eq!(u.enabled_target(), None);
    }
}
