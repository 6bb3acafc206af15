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
    /// Mapped by glMapBuffer or glMapBufferRange (the pointer is `data.as_ptr() + map_offset`).
    pub mapped: bool,
    /// The mapping's GL_BUFFER_ACCESS_FLAGS (ARB_map_buffer_range; glMapBuffer's access maps
    /// to READ, WRITE or both), 0 when unmapped.
    pub access_flags: u32,
    /// The mapped byte range [map_offset, map_offset + map_length).
    pub map_offset: usize,
    pub map_length: usize,
}

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject {
            data: Vec::new(),
            usage: GL_STATIC_DRAW,
            access: GL_READ_WRITE,
            mapped: false,
            access_flags: 0,
            map_offset: 0,
            map_length: 0,
        }
    }
}

impl BufferObject {
    /// Maps [offset, offset + length) with the given access flags: the mapping's address.
    /// The store is never reallocated while mapped (glBufferData replaces the object and so
    /// unmaps it), so the address stays valid until glUnmapBuffer.
    pub fn map(&mut self, offset: usize, length: usize, flags: u32) -> *mut u8 {
        self.mapped = true;
        self.access_flags = flags;
        self.access = match flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) {
            GL_MAP_READ_BIT => GL_READ_ONLY,
            GL_MAP_WRITE_BIT => GL_WRITE_ONLY,
            _ => GL_READ_WRITE,
        };
        self.map_offset = offset;
        self.map_length = length;
        // `offset <= data.len()` is checked by the callers; `wrapping_add` keeps an empty
        // store's dangling pointer legal to form.
        self.data.as_mut_ptr().wrapping_add(offset)
    }

    pub fn unmap(&mut self) {
        self.mapped = false;
        self.access_flags = 0;
        self.map_offset = 0;
        self.map_length = 0;
    }

    /// The mapping's address, NULL when unmapped (glGetBufferPointerv).
    pub fn map_pointer(&mut self) -> *mut u8 {
        if self.mapped {
            self.data.as_mut_ptr().wrapping_add(self.map_offset)
        } else {
            std::ptr::null_mut()
        }
    }
}

/// The buffer objects of a context.
#[derive(Debug, Default)]
pub struct BufferState {
    pub objects: HashMap<u32, BufferObject>,
    /// The GL_COPY_READ_BUFFER / GL_COPY_WRITE_BUFFER bindings (ARB_copy_buffer), in no
    /// attribute group. Per context: a context's buffer state is not shared.
    pub copy_read: u32,
    pub copy_write: u32,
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
