//! Client pixel data: the glPixelStore layout of client memory and the pixel-transfer
//! operations, shared by texture upload and glGetTexImage, glDrawPixels, glReadPixels and
//! glCopyPixels. Below texture and framebuffer, above `base`.

pub mod imaging;
pub mod srgb;
pub mod transfer;

/// glPixelStore state for one direction (pack or unpack).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelStore {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub alignment: i32,
    pub image_height: i32,
    pub skip_images: i32,
    /// The buffer object bound to GL_PIXEL_PACK_BUFFER / GL_PIXEL_UNPACK_BUFFER
    /// (ARB_pixel_buffer_object), 0 for none. Client pointers of the commands using this
    /// state are offsets into it then (`capi::pbo`). Saved with the pixel-store state by
    /// glPushClientAttrib, as Mesa does.
    pub buffer: u32,
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            alignment: 4,
            image_height: 0,
            skip_images: 0,
            buffer: 0,
        }
    }
}
