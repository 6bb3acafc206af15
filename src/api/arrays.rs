//! Vertex arrays without raw pointers: draws from slices (the arrays are set, drawn and
//! restored inside one call, so no pointer into the caller's memory stays in GL state), and
//! buffer objects owned by a [`Buffer`] (GL keeps only the buffer's name and an offset; every
//! read from a buffer object is bounds-checked by the draw, GL_INVALID_OPERATION otherwise).

use super::enums::{BufferTarget, BufferUsage, Primitive};
use super::{current, ShortSlice};
use crate::capi::{self, OSMesaContext};
use crate::gl::*;

/// Why an array draw was refused before reaching the GL (nothing drawn, no GL error set).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ArrayError {
    /// An attribute's slice holds fewer values than the draw reads.
    Short { attrib: &'static str, short: ShortSlice },
    /// A component count the array does not take (`allowed` says which do).
    Size { attrib: &'static str, size: i32, allowed: &'static str },
    /// A count or index beyond what a GLsizei / GLint can carry.
    TooLarge,
}

impl std::fmt::Display for ArrayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArrayError::Short { attrib, short } => write!(f, "{attrib} array: {short}"),
            ArrayError::Size { attrib, size, allowed } => {
                write!(f, "{attrib} array: {size} components per vertex (allowed: {allowed})")
            }
            ArrayError::TooLarge => write!(f, "count or index too large for the GL"),
        }
    }
}

impl std::error::Error for ArrayError {}

/// One attribute in a slice of floats, `size` components per vertex, tightly packed.
#[derive(Clone, Copy, Debug)]
pub struct Attrib<'a> {
    pub data: &'a [f32],
    pub size: i32,
}

impl<'a> Attrib<'a> {
    pub fn new(data: &'a [f32], size: i32) -> Attrib<'a> {
        Attrib { data, size }
    }
}

/// The arrays of a draw from slices: positions (2 to 4 components), and optionally colors
/// (3 or 4), normals (3 per vertex) and texture coordinates of unit 0 (1 to 4). Arrays not
/// given are disabled for the draw, so the current color, normal and texture coordinates
/// apply to every vertex.
#[derive(Clone, Copy, Debug)]
pub struct Arrays<'a> {
    pub position: Attrib<'a>,
    pub color: Option<Attrib<'a>>,
    pub normal: Option<&'a [f32]>,
    pub tex_coord: Option<Attrib<'a>>,
}

impl<'a> Arrays<'a> {
    /// Positions only.
    pub fn positions(data: &'a [f32], size: i32) -> Arrays<'a> {
        Arrays { position: Attrib::new(data, size), color: None, normal: None, tex_coord: None }
    }

    /// The number of whole vertices every given array holds.
    pub fn vertices(&self) -> usize {
        let mut n = self.position.data.len() / self.position.size.max(1) as usize;
        if let Some(c) = self.color {
            n = n.min(c.data.len() / c.size.max(1) as usize);
        }
        if let Some(nv) = self.normal {
            n = n.min(nv.len() / 3);
        }
        if let Some(t) = self.tex_coord {
            n = n.min(t.data.len() / t.size.max(1) as usize);
        }
        n
    }

    /// Every given array has a size its pointer call takes and holds `vertices` vertices.
    fn check(&self, vertices: usize) -> Result<(), ArrayError> {
        let each: [(&'static str, Option<Attrib>, &[i32], &'static str); 4] = [
            ("position", Some(self.position), &[2, 3, 4], "2, 3 or 4"),
            ("color", self.color, &[3, 4], "3 or 4"),
            ("normal", self.normal.map(|d| Attrib::new(d, 3)), &[3], "3"),
            ("texture coordinate", self.tex_coord, &[1, 2, 3, 4], "1 to 4"),
        ];
        for (attrib, a, sizes, allowed) in each {
            let Some(a) = a else { continue };
            if !sizes.contains(&a.size) {
                return Err(ArrayError::Size { attrib, size: a.size, allowed });
            }
            let needed = vertices.checked_mul(a.size as usize).ok_or(ArrayError::TooLarge)?;
            if a.data.len() < needed {
                return Err(ArrayError::Short { attrib, short: ShortSlice { needed, got: a.data.len() } });
            }
        }
        Ok(())
    }
}

/// Run `draw` with exactly the client arrays `set` enables (every other array of every unit
/// disabled, no buffer object bound), then put the caller's array state back. The state is
/// saved and restored directly, not with glPushClientAttrib, which a full attribute stack or
/// an open glBegin refuses: then a pointer into the caller's slice would stay in GL state.
fn with_client_arrays(set: impl FnOnce(), draw: impl FnOnce()) {
    let Some(saved) = capi::with_ctx(|c| Some(c.state().arrays.clone())) else {
        return; // no current context: GL calls do nothing
    };
    capi::with_ctx(|c| *c.arrays_mut() = crate::context::arrays::ArrayState::default());
    set();
    draw();
    capi::with_ctx(move |c| *c.arrays_mut() = saved);
}

/// Point the client arrays at the slices of `a` (checked by the caller).
fn set_slices(a: &Arrays) {
    // SAFETY (each call below): the pointer is to a live slice that holds every vertex the
    // draw reads (Arrays::check), and it leaves GL state at the glPopClientAttrib of
    // with_client_arrays, before the slice's borrow ends.
    unsafe { capi::glVertexPointer(a.position.size, GL_FLOAT, 0, a.position.data.as_ptr().cast()) };
    capi::glEnableClientState(GL_VERTEX_ARRAY);
    if let Some(c) = a.color {
        // SAFETY: as above.
        unsafe { capi::glColorPointer(c.size, GL_FLOAT, 0, c.data.as_ptr().cast()) };
        capi::glEnableClientState(GL_COLOR_ARRAY);
    }
    if let Some(n) = a.normal {
        // SAFETY: as above.
        unsafe { capi::glNormalPointer(GL_FLOAT, 0, n.as_ptr().cast()) };
        capi::glEnableClientState(GL_NORMAL_ARRAY);
    }
    if let Some(t) = a.tex_coord {
        // SAFETY: as above.
        unsafe { capi::glTexCoordPointer(t.size, GL_FLOAT, 0, t.data.as_ptr().cast()) };
        capi::glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    }
}

/// glDrawArrays(mode, first, count) from slices. In a display list being compiled the
/// vertices are copied into the list, as GL does.
pub fn draw_arrays(mode: Primitive, arrays: &Arrays, first: usize, count: usize) -> Result<(), ArrayError> {
    let end = first.checked_add(count).ok_or(ArrayError::TooLarge)?;
    let (Ok(first), Ok(count)) = (GLint::try_from(first), GLsizei::try_from(count)) else {
        return Err(ArrayError::TooLarge);
    };
    arrays.check(end)?;
    with_client_arrays(|| set_slices(arrays), || capi::glDrawArrays(mode.gl(), first, count));
    Ok(())
}

/// glDrawElements(mode, indices) from slices: every index must name a vertex the arrays hold.
pub fn draw_elements(mode: Primitive, arrays: &Arrays, indices: &[u32]) -> Result<(), ArrayError> {
    let count = GLsizei::try_from(indices.len()).map_err(|_| ArrayError::TooLarge)?;
    let vertices = indices.iter().max().map_or(0, |&m| m as usize + 1);
    arrays.check(vertices)?;
    with_client_arrays(
        || set_slices(arrays),
        || {
            // SAFETY: no element buffer is bound (with_client_arrays), so the GL reads
            // `count` GL_UNSIGNED_INT indices from the slice, which holds them.
            unsafe { capi::glDrawElements(mode.gl(), count, GL_UNSIGNED_INT, indices.as_ptr().cast()) }
        },
    );
    Ok(())
}

mod sealed {
    pub trait Sealed {}
}

/// Element types a [`Buffer`] can be filled from (plain numbers: every byte is initialised).
pub trait BufferData: sealed::Sealed + Copy {}

macro_rules! buffer_data {
    ($($t:ty),*) => {
        $(impl sealed::Sealed for $t {} impl BufferData for $t {})*
    };
}
buffer_data!(u8, i8, u16, i16, u32, i32, f32, f64);

/// A buffer object (GL 1.5 2.9) of the context current when it was made, deleted when
/// dropped (as [`Texture`](super::Texture)).
pub struct Buffer {
    name: GLuint,
    target: BufferTarget,
    owner: OSMesaContext,
}

fn byte_len<T>(data: &[T]) -> Result<GLsizeiptr, ArrayError> {
    GLsizeiptr::try_from(std::mem::size_of_val(data)).map_err(|_| ArrayError::TooLarge)
}

impl Buffer {
    /// A buffer bound to `target` holding a copy of `data`.
    pub fn new<T: BufferData>(target: BufferTarget, data: &[T], usage: BufferUsage) -> Result<Buffer, ArrayError> {
        let size = byte_len(data)?;
        let mut name = 0;
        // SAFETY: one name into a local.
        unsafe { capi::glGenBuffers(1, &mut name) };
        capi::glBindBuffer(target.gl(), name);
        // SAFETY: glBufferData reads `size` bytes, the slice's whole length in bytes, from a
        // live slice of plain numbers.
        unsafe { capi::glBufferData(target.gl(), size, data.as_ptr().cast(), usage.gl()) };
        Ok(Buffer { name, target, owner: current() })
    }

    /// Replace bytes `offset..offset + size_of_val(data)` of the store (a range beyond the
    /// store is the GL's GL_INVALID_VALUE, nothing written). Binds the buffer to its target.
    pub fn sub_data<T: BufferData>(&self, offset: usize, data: &[T]) -> Result<(), ArrayError> {
        let size = byte_len(data)?;
        let offset = GLintptr::try_from(offset).map_err(|_| ArrayError::TooLarge)?;
        self.bind();
        // SAFETY: glBufferSubData reads `size` bytes from the live slice.
        unsafe { capi::glBufferSubData(self.target.gl(), offset, size, data.as_ptr().cast()) };
        Ok(())
    }

    /// glBindBuffer(target, this).
    pub fn bind(&self) {
        capi::glBindBuffer(self.target.gl(), self.name);
    }

    pub fn name(&self) -> GLuint {
        self.name
    }

    pub fn target(&self) -> BufferTarget {
        self.target
    }
}

impl Drop for Buffer {
    fn drop(&mut self) {
        if !self.owner.is_null() && current() == self.owner {
            // SAFETY: one name from a field.
            unsafe { capi::glDeleteBuffers(1, &self.name) };
        }
    }
}

/// One float attribute in a buffer object: `size` components per vertex starting `offset`
/// bytes into the store, vertices `stride` bytes apart (0: tightly packed).
#[derive(Clone, Copy)]
pub struct BufferAttrib<'a> {
    pub buffer: &'a Buffer,
    pub size: i32,
    pub offset: usize,
    pub stride: i32,
}

impl<'a> BufferAttrib<'a> {
    pub fn new(buffer: &'a Buffer, size: i32, offset: usize, stride: i32) -> BufferAttrib<'a> {
        BufferAttrib { buffer, size, offset, stride }
    }
}

/// The arrays of a draw from buffer objects, as [`Arrays`] (normals have 3 components).
#[derive(Clone, Copy)]
pub struct BufferArrays<'a> {
    pub position: BufferAttrib<'a>,
    pub color: Option<BufferAttrib<'a>>,
    pub normal: Option<BufferAttrib<'a>>,
    pub tex_coord: Option<BufferAttrib<'a>>,
}

impl BufferArrays<'_> {
    fn set(&self) {
        let bind = |a: &BufferAttrib| capi::glBindBuffer(GL_ARRAY_BUFFER, a.buffer.name);
        // With an array buffer bound the pointer argument is an offset into its store (2.9),
        // never dereferenced as an address: each draw checks that every element it reads
        // lies inside the store (GL_INVALID_OPERATION and no draw otherwise).
        let off = |a: &BufferAttrib| a.offset as *const std::ffi::c_void;
        bind(&self.position);
        // SAFETY (each pointer call): an offset into the bound buffer object, as above.
        unsafe { capi::glVertexPointer(self.position.size, GL_FLOAT, self.position.stride, off(&self.position)) };
        capi::glEnableClientState(GL_VERTEX_ARRAY);
        if let Some(c) = &self.color {
            bind(c);
            // SAFETY: as above.
            unsafe { capi::glColorPointer(c.size, GL_FLOAT, c.stride, off(c)) };
            capi::glEnableClientState(GL_COLOR_ARRAY);
        }
        if let Some(n) = &self.normal {
            bind(n);
            // SAFETY: as above.
            unsafe { capi::glNormalPointer(GL_FLOAT, n.stride, off(n)) };
            capi::glEnableClientState(GL_NORMAL_ARRAY);
        }
        if let Some(t) = &self.tex_coord {
            bind(t);
            // SAFETY: as above.
            unsafe { capi::glTexCoordPointer(t.size, GL_FLOAT, t.stride, off(t)) };
            capi::glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        }
    }
}

/// glDrawArrays from buffer objects. Sizes, strides and ranges are the GL's to check: a bad
/// size or stride is GL_INVALID_VALUE at the pointer call, a read beyond a store
/// GL_INVALID_OPERATION at the draw, and nothing is drawn (glGetError tells).
pub fn draw_buffer_arrays(
    mode: Primitive,
    arrays: &BufferArrays,
    first: usize,
    count: usize,
) -> Result<(), ArrayError> {
    let (Ok(first), Ok(count)) = (GLint::try_from(first), GLsizei::try_from(count)) else {
        return Err(ArrayError::TooLarge);
    };
    with_client_arrays(|| arrays.set(), || capi::glDrawArrays(mode.gl(), first, count));
    Ok(())
}

/// glDrawElements from buffer objects: `count` GL_UNSIGNED_INT indices starting `offset`
/// bytes into `indices` (an element-array buffer). Ranges are checked as for
/// [`draw_buffer_arrays`], the index range against the element buffer's store too.
pub fn draw_buffer_elements(
    mode: Primitive,
    arrays: &BufferArrays,
    indices: &Buffer,
    count: usize,
    offset: usize,
) -> Result<(), ArrayError> {
    let count = GLsizei::try_from(count).map_err(|_| ArrayError::TooLarge)?;
    with_client_arrays(
        || {
            arrays.set();
            capi::glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.name);
        },
        || {
            // SAFETY: an element array buffer is bound (a buffer of another target bound here
            // still holds a store the draw checks its reads against), so `offset` is an
            // offset into that store, bounds-checked by the draw, never an address.
            unsafe { capi::glDrawElements(mode.gl(), count, GL_UNSIGNED_INT, offset as *const std::ffi::c_void) }
        },
    );
    Ok(())
}
