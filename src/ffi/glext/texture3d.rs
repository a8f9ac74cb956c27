//! `EXT_texture3D` / `EXT_copy_texture` names of the GL 1.2 commands of
//! three-dimensional textures.

use crate::abi::types::*;
use crate::ffi::gl::texture_targets::{glCopyTexSubImage3D, glTexImage3D, glTexSubImage3D};

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage3DEXT(
    target: GLenum,
    level: GLint,
    internalFormat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: the same contract as glTexImage3D.
    unsafe {
        glTexImage3D(
            target,
            level,
            internalFormat as GLint,
            width,
            height,
            depth,
            border,
            format,
            type_,
            pixels,
        )
    }
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage3DEXT(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: the same contract as glTexSubImage3D.
    unsafe {
        glTexSubImage3D(
            target, level, xoffset, yoffset, zoffset, width, height, depth, format, type_, pixels,
        )
    }
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage3DEXT(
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
    glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height);
}
