//! Client vertex arrays (2.8): where each array is in the application's memory, its format,
//! and whether it is enabled. Arrays are read when a draw command fetches elements; the
//! memory is the application's, valid for the duration of the draw call (2.8).

use crate::gl::*;

/// One client array.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClientArray {
    pub enabled: bool,
    pub size: i32,
    pub ty: GLenum,
    /// Bytes between consecutive elements as specified (0: tightly packed).
    pub stride: i32,
    /// The address, or with `buffer` != 0 the offset into that buffer object (2.9).
    pub ptr: usize,
    /// GL_*_ARRAY_BUFFER_BINDING: the array buffer bound when the pointer was specified.
    pub buffer: u32,
    /// GL_*_ARRAY_COUNT_EXT: the element count of EXT_vertex_array's pointer calls (state
    /// only; GL 1.1's pointer calls leave it as it is).
    pub count: i32,
}

impl ClientArray {
    pub fn new(size: i32, ty: GLenum) -> ClientArray {
        ClientArray { enabled: false, size, ty, stride: 0, ptr: 0, buffer: 0, count: 0 }
    }

    /// Bytes per component of the array's type.
    pub fn type_size(ty: GLenum) -> usize {
        match ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT => 2,
            GL_DOUBLE => 8,
            _ => 4,
        }
    }

    /// Bytes of one element's components.
    pub fn element_size(&self) -> usize {
        self.size.max(1) as usize * Self::type_size(self.ty)
    }

    /// Bytes from one element to the next (the stride, or tightly packed when 0).
    pub fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.element_size()
        }
    }

    /// Address of element i.
    pub fn element(&self, i: usize) -> usize {
        self.ptr.wrapping_add(i.wrapping_mul(self.step()))
    }
}

/// The client array state.
#[derive(Clone, Debug, PartialEq)]
pub struct ArrayState {
    pub vertex: ClientArray,
    pub normal: ClientArray,
    pub color: ClientArray,
    pub secondary_color: ClientArray,
    pub index: ClientArray,
    /// One texture-coordinate array per texture unit (glClientActiveTexture selects).
    pub texcoords: [ClientArray; crate::base::limits::MAX_UNITS],
    pub client_active: usize,
    pub edge_flag: ClientArray,
    pub fog_coord: ClientArray,
    /// OES_point_size_array's GL_POINT_SIZE_ARRAY_OES (OpenGL ES 1.1 contexts only): one
    /// GL_FLOAT or GL_FIXED size per point, replacing GL_POINT_SIZE for that point.
    pub point_size: ClientArray,
    /// GL_ARRAY_BUFFER_BINDING and GL_ELEMENT_ARRAY_BUFFER_BINDING (vertex-array state,
    /// table 6.8, so glPushClientAttrib saves them).
    pub array_buffer: u32,
    pub element_buffer: u32,
    /// EXT_compiled_vertex_array's locked range (GL_ARRAY_ELEMENT_LOCK_FIRST/COUNT_EXT;
    /// count 0: unlocked). Client vertex-array state, as in Mesa. Locking promises the
    /// application will not change the locked elements; softgl fetches arrays per draw
    /// anyway, so the lock changes no result (the extension allows that) and costs nothing.
    pub lock_first: i32,
    pub lock_count: i32,
}

impl Default for ArrayState {
    fn default() -> Self {
        ArrayState {
            vertex: ClientArray::new(4, GL_FLOAT),
            normal: ClientArray::new(3, GL_FLOAT),
            color: ClientArray::new(4, GL_FLOAT),
            secondary_color: ClientArray::new(3, GL_FLOAT),
            index: ClientArray::new(1, GL_FLOAT),
            texcoords: [ClientArray::new(4, GL_FLOAT); crate::base::limits::MAX_UNITS],
            client_active: 0,
            edge_flag: ClientArray::new(1, GL_UNSIGNED_BYTE),
            fog_coord: ClientArray::new(1, GL_FLOAT),
            point_size: ClientArray::new(1, GL_FLOAT),
            array_buffer: 0,
            element_buffer: 0,
            lock_first: 0,
            lock_count: 0,
        }
    }
}

impl ArrayState {
    /// glLockArraysEXT: GL_INVALID_VALUE for a negative first or a count <= 0,
    /// GL_INVALID_OPERATION when already locked (as Mesa).
    pub fn lock(&mut self, first: i32, count: i32) -> Result<(), GLenum> {
        if first < 0 || count <= 0 {
            return Err(GL_INVALID_VALUE);
        }
        if self.lock_count != 0 {
            return Err(GL_INVALID_OPERATION);
        }
        (self.lock_first, self.lock_count) = (first, count);
        Ok(())
    }

    /// glUnlockArraysEXT: GL_INVALID_OPERATION when not locked.
    pub fn unlock(&mut self) -> Result<(), GLenum> {
        if self.lock_count == 0 {
            return Err(GL_INVALID_OPERATION);
        }
        (self.lock_first, self.lock_count) = (0, 0);
        Ok(())
    }

    /// The texture-coordinate array of the client-active unit.
    pub fn texcoord(&self) -> &ClientArray {
        &self.texcoords[self.client_active]
    }

    /// Every array a draw may read (the index array is state only).
    pub fn each_mut(&mut self) -> impl Iterator<Item = &mut ClientArray> {
        [&mut self.vertex, &mut self.normal, &mut self.color, &mut self.secondary_color, &mut self.edge_flag]
            .into_iter()
            .chain([&mut self.fog_coord, &mut self.index, &mut self.point_size])
            .chain(self.texcoords.iter_mut())
    }

    /// The array a glEnableClientState capability names.
    /// [`by_cap`](Self::by_cap) in a context of OpenGL ES 1.1 (`es`) or OpenGL: ES adds
    /// GL_POINT_SIZE_ARRAY_OES, which is no capability of OpenGL 1.5.
    pub fn by_cap_api(&mut self, cap: GLenum, es: bool) -> Option<&mut ClientArray> {
        if es && cap == GL_POINT_SIZE_ARRAY_OES {
            return Some(&mut self.point_size);
        }
        self.by_cap(cap)
    }

    pub fn by_cap(&mut self, cap: GLenum) -> Option<&mut ClientArray> {
        Some(match cap {
            GL_VERTEX_ARRAY => &mut self.vertex,
            GL_NORMAL_ARRAY => &mut self.normal,
            GL_COLOR_ARRAY => &mut self.color,
            GL_SECONDARY_COLOR_ARRAY => &mut self.secondary_color,
            GL_INDEX_ARRAY => &mut self.index,
            GL_TEXTURE_COORD_ARRAY => &mut self.texcoords[self.client_active],
            GL_EDGE_FLAG_ARRAY => &mut self.edge_flag,
            GL_FOG_COORDINATE_ARRAY => &mut self.fog_coord,
            _ => return None,
        })
    }
}
