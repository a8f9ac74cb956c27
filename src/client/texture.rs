//! The GL calls of GLU's mipmap builders: the pixel-store queries and
//! settings, `glTexImage1D`/`glTexImage2D`/`glTexImage3D` and the proxy query that picks
//! the largest size that fits, looked up like the rest of [`super::gl`].

use core::ffi::c_void;
use std::sync::OnceLock;

use super::resolve;
use crate::abi::gl::*;
use crate::abi::types::{GLenum, GLint, GLsizei};
use crate::glu::mipmap::{StoreModes, TexSink};

type GetIntegervFn = unsafe extern "C" fn(GLenum, *mut GLint);
type PixelStoreiFn = unsafe extern "C" fn(GLenum, GLint);
type TexImage1DFn = unsafe extern "C" fn(GLenum, GLint, GLint, GLsizei, GLint, GLenum, GLenum, *const c_void);
type TexImage2DFn = unsafe extern "C" fn(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, *const c_void);
type TexImage3DFn =
    unsafe extern "C" fn(GLenum, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint, GLenum, GLenum, *const c_void);
type GetTexLevelParameterivFn = unsafe extern "C" fn(GLenum, GLint, GLenum, *mut GLint);

/// The texture functions GLU calls.
pub struct TexGl {
    get_integerv: Option<GetIntegervFn>,
    pixel_storei: Option<PixelStoreiFn>,
    tex_image_1d: Option<TexImage1DFn>,
    tex_image_2d: Option<TexImage2DFn>,
    tex_image_3d: Option<TexImage3DFn>,
    get_tex_level_parameteriv: Option<GetTexLevelParameterivFn>,
}

impl TexGl {
    fn resolve() -> TexGl {
        TexGl {
            get_integerv: resolve!("glGetIntegerv", GetIntegervFn),
            pixel_storei: resolve!("glPixelStorei", PixelStoreiFn),
            tex_image_1d: resolve!("glTexImage1D", TexImage1DFn),
            tex_image_2d: resolve!("glTexImage2D", TexImage2DFn),
            tex_image_3d: resolve!("glTexImage3D", TexImage3DFn),
            get_tex_level_parameteriv: resolve!("glGetTexLevelParameteriv", GetTexLevelParameterivFn),
        }
    }

    fn get_int(&self, pname: GLenum) -> i32 {
        let Some(f) = self.get_integerv else { return 0 };
        // Room for the largest state a query writes (a matrix).
        let mut v = [0 as GLint; 16];
        // SAFETY: 16 integers cover every glGet result.
        unsafe { f(pname, v.as_mut_ptr()) };
        v[0]
    }

    fn store(&self, pname: GLenum, value: i32) {
        if let Some(f) = self.pixel_storei {
            // SAFETY: plain integer arguments.
            unsafe { f(pname, value) }
        }
    }

    /// The unpack modes as they are set (the pack modes with `pack`).
    fn modes(&self, pack: bool) -> StoreModes {
        let q = |unpack: GLenum, packed: GLenum| self.get_int(if pack { packed } else { unpack });
        StoreModes {
            alignment: q(GL_UNPACK_ALIGNMENT, GL_PACK_ALIGNMENT).max(1),
            row_length: q(GL_UNPACK_ROW_LENGTH, GL_PACK_ROW_LENGTH),
            skip_rows: q(GL_UNPACK_SKIP_ROWS, GL_PACK_SKIP_ROWS),
            skip_pixels: q(GL_UNPACK_SKIP_PIXELS, GL_PACK_SKIP_PIXELS),
            lsb_first: q(GL_UNPACK_LSB_FIRST, GL_PACK_LSB_FIRST) != 0,
            swap_bytes: q(GL_UNPACK_SWAP_BYTES, GL_PACK_SWAP_BYTES) != 0,
            skip_images: q(GL_UNPACK_SKIP_IMAGES, GL_PACK_SKIP_IMAGES),
            image_height: q(GL_UNPACK_IMAGE_HEIGHT, GL_PACK_IMAGE_HEIGHT),
        }
    }

    fn level_width(&self, target: GLenum) -> i32 {
        let Some(f) = self.get_tex_level_parameteriv else {
            return 0;
        };
        let mut w: GLint = 0;
        // SAFETY: one integer is written into `w`.
        unsafe { f(target, 1, GL_TEXTURE_WIDTH, &mut w) };
        w
    }
}

impl TexSink for TexGl {
    fn unpack_modes(&self) -> StoreModes {
        self.modes(false)
    }

    fn pack_modes(&self) -> StoreModes {
        self.modes(true)
    }

    fn set_unpack_modes(&self, m: &StoreModes) {
        self.store(GL_UNPACK_ALIGNMENT, m.alignment);
        self.store(GL_UNPACK_ROW_LENGTH, m.row_length);
        self.store(GL_UNPACK_SKIP_ROWS, m.skip_rows);
        self.store(GL_UNPACK_SKIP_PIXELS, m.skip_pixels);
        self.store(GL_UNPACK_SWAP_BYTES, i32::from(m.swap_bytes));
        self.store(GL_UNPACK_SKIP_IMAGES, m.skip_images);
        self.store(GL_UNPACK_IMAGE_HEIGHT, m.image_height);
    }

    fn tex_image(
        &self,
        target: GLenum,
        level: i32,
        internal: i32,
        size: (i32, i32),
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) {
        let ptr = if data.is_empty() {
            std::ptr::null()
        } else {
            data.as_ptr().cast::<c_void>()
        };
        if size.1 == 0 {
            if let Some(f) = self.tex_image_1d {
                // SAFETY: the caller set the unpack modes so that the GL reads
                // one tightly packed row of `size.0` pixels, which `data`
                // holds (or null, for a proxy).
                unsafe { f(target, level, internal, size.0, 0, format, ty, ptr) }
            }
        } else if let Some(f) = self.tex_image_2d {
            // SAFETY: as above, `size.1` tightly packed rows.
            unsafe { f(target, level, internal, size.0, size.1, 0, format, ty, ptr) }
        }
    }

    fn tex_image_3d(
        &self,
        target: GLenum,
        level: i32,
        internal: i32,
        size: (i32, i32, i32),
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) {
        let ptr = if data.is_empty() {
            std::ptr::null()
        } else {
            data.as_ptr().cast::<c_void>()
        };
        if let Some(f) = self.tex_image_3d {
            // SAFETY: the caller set the unpack modes so that the GL reads
            // `size.2` tightly packed images of `size.1` rows, which `data`
            // holds (or null).
            unsafe { f(target, level, internal, size.0, size.1, size.2, 0, format, ty, ptr) }
        }
    }

    fn proxy_width(&self, proxy: GLenum) -> i32 {
        self.level_width(proxy)
    }

    fn max_texture_size(&self) -> i32 {
        self.get_int(GL_MAX_TEXTURE_SIZE)
    }
}

/// The texture table, resolved on first use.
pub fn tex_gl() -> &'static TexGl {
    static GL: OnceLock<TexGl> = OnceLock::new();
    GL.get_or_init(TexGl::resolve)
}
