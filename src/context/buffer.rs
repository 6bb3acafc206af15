//! Buffer objects (2.9, GL 1.5): named byte stores that vertex arrays and element indices
//! may live in. Draws read them synchronously (the vertex stage copies what it needs into the
//! batch), so no snapshot is needed; reads are bounds-checked against the store.

use crate::gl::*;
use std::collections::{BTreeSet, HashMap};

/// One buffer object.
#[derive(Debug)]
pub struct BufferObject {
    pub data: Vec<u8>,
    pub usage: GLenum,
    pub access: GLenum,
    /// Mapped by glMapBuffer (the pointer is `data.as_ptr()`).
    pub mapped: bool,
}

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject { data: Vec::new(), usage: GL_STATIC_DRAW, access: GL_READ_WRITE, mapped: false }
    }
}

/// The buffer objects of a context.
#[derive(Debug, Default)]
pub struct BufferState {
    pub objects: HashMap<u32, BufferObject>,
    /// Names returned by glGenBuffers and not yet deleted.
    names: BTreeSet<u32>,
    next_name: u32,
}

impl BufferState {
    /// n unused names.
    pub fn gen(&mut self, n: usize) -> Vec<u32> {
        let objects = &self.objects;
        super::gen_names(&mut self.names, &mut self.next_name, n, |k| objects.contains_key(&k))
    }

    /// glBindBuffer: a name not yet an object becomes one (2.9).
    pub fn bind(&mut self, name: u32) {
        if name != 0 {
            self.names.insert(name);
            self.objects.entry(name).or_default();
        }
    }

    pub fn delete(&mut self, name: u32) {
        if name != 0 {
            self.names.remove(&name);
            self.objects.remove(&name);
        }
    }

    pub fn is_buffer(&self, name: u32) -> bool {
        name != 0 && self.objects.contains_key(&name)
    }

    pub fn get(&self, name: u32) -> Option<&BufferObject> {
        self.objects.get(&name)
    }

    pub fn get_mut(&mut self, name: u32) -> Option<&mut BufferObject> {
        self.objects.get_mut(&name)
    }
}

/// A buffer usage of glBufferData.
pub fn valid_usage(u: GLenum) -> bool {
    matches!(
        u,
        GL_STREAM_DRAW
            | GL_STREAM_READ
            | GL_STREAM_COPY
            | GL_STATIC_DRAW
            | GL_STATIC_READ
            | GL_STATIC_COPY
            | GL_DYNAMIC_DRAW
            | GL_DYNAMIC_READ
            | GL_DYNAMIC_COPY
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gen_skips_bound_names_and_delete_frees() {
        let mut b = BufferState::default();
        b.bind(2);
        assert_eq!(b.gen(2), vec![1, 3]);
        assert!(b.is_buffer(2) && !b.is_buffer(1));
        b.delete(2);
        assert!(!b.is_buffer(2));
        assert!(!b.is_buffer(0));
    }
}
