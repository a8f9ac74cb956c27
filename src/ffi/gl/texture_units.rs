//! Entry points of multitexture (OpenGL 1.5 §2.7, §2.8, §3.8.16): which
//! texture unit the server's texture commands and the client's texture
//! coordinate array act on; and texture compression (§3.8.3), of which
//! softgl has no formats.

use crate::abi::types::*;
use crate::ffi::boundary::{command, command_immediate};
use crate::gl::texture::commands::{compressed_tex_image, get_compressed_tex_image};
use crate::gl::texture::unit_index;

fn active_texture(name: &'static str, texture: GLenum) {
    // A state command: display lists record it.
    command(name, move |ctx| {
        let unit = unit_index(texture)?;
        ctx.set_active_texture(unit);
        Ok(())
    });
}

fn client_active_texture(name: &'static str, texture: GLenum) {
    // Client state: never recorded.
    command_immediate(name, |ctx| {
        ctx.arrays.client_unit = unit_index(texture)?;
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    active_texture("glActiveTexture", texture);
}

#[unsafe(no_mangle)]
pub extern "C" fn glActiveTextureARB(texture: GLenum) {
    active_texture("glActiveTextureARB", texture);
}

#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    client_active_texture("glClientActiveTexture", texture);
}

#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    client_active_texture("glClientActiveTextureARB", texture);
}

/// Every compressed image command: the data is never read (no format is
/// accepted), so nothing is copied.
fn compressed(name: &'static str, dims: usize, target: GLenum) {
    command(name, move |_| compressed_tex_image(dims, target));
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    border: GLint,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (level, internalformat, width, border, imageSize, data);
    compressed("glCompressedTexImage1D", 1, target);
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (level, internalformat, width, height, border, imageSize, data);
    compressed("glCompressedTexImage2D", 2, target);
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (level, internalformat, width, height, depth, border, imageSize, data);
    compressed("glCompressedTexImage3D", 3, target);
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (level, xoffset, width, format, imageSize, data);
    compressed("glCompressedTexSubImage1D", 1, target);
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (level, xoffset, yoffset, width, height, format, imageSize, data);
    compressed("glCompressedTexSubImage2D", 2, target);
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    let _ = (
        level, xoffset, yoffset, zoffset, width, height, depth, format, imageSize, data,
    );
    compressed("glCompressedTexSubImage3D", 3, target);
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetCompressedTexImage(target: GLenum, lod: GLint, img: *mut GLvoid) {
    let _ = (img,);
    // A query: never recorded; nothing is written (no image is compressed).
    command_immediate("glGetCompressedTexImage", |_| get_compressed_tex_image(target, lod));
}
