//! Entry points of the one- and three-dimensional texture images and of
//! the copies from the framebuffer (OpenGL 1.5 §3.8.1–3.8.2).

use crate::abi::types::*;
use crate::ffi::boundary::{command, with_current};
use crate::gl::GlError;
use crate::gl::texture::commands::{self, ClientImage, rows_per_image, transfer_rows};
use crate::gl::texture::copy;
use crate::gl::texture::image::transfer;

/// Reads a client image at call time with the current unpack modes: a 3D
/// image's slices as one tall image of `GL_UNPACK_IMAGE_HEIGHT`-row slices
/// (skipped images become skipped rows; a 1D image, `dims` 1, has
/// neither). Also returns the rows per slice.
fn client_volume(
    name: &'static str,
    dims: usize,
    size: [GLsizei; 3],
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) -> (ClientImage, usize) {
    let Some(mut modes) = with_current(name, None, |os| Some(os.gl.state().pixel.unpack)) else {
        return (Err(GlError::InvalidOperation), 0);
    };
    if dims < 3 {
        modes.image_height = 0;
        modes.skip_images = 0;
    }
    let [w, h, d] = size.map(|n| n.max(0));
    let per_image = rows_per_image(modes.image_height, h);
    let rows = transfer_rows([w as usize, h as usize, d as usize], per_image);
    let skip = i64::from(modes.skip_images.max(0)) * per_image as i64 + i64::from(modes.skip_rows);
    let Ok(rows) = i32::try_from(rows) else {
        return (Err(GlError::InvalidValue), per_image);
    };
    modes.skip_rows = i32::try_from(skip).unwrap_or(i32::MAX);
    let image = transfer(w, rows, format, ty, &modes).map(|t| {
        if pixels.is_null() || t.total == 0 {
            return (t, None);
        }
        // SAFETY: the GL API requires `pixels` to hold the image as the
        // unpack modes lay it out, which is `t.total` bytes; copied at once.
        let bytes = unsafe { std::slice::from_raw_parts(pixels.cast::<u8>(), t.total) }.to_vec();
        (t, Some(bytes))
    });
    (image, per_image)
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let (image, rows) = client_volume("glTexImage1D", 1, [width, 1, 1], format, type_, pixels);
    command("glTexImage1D", move |ctx| {
        commands::tex_image(
            ctx,
            1,
            target,
            level,
            internalFormat,
            [width, 1, 1],
            border,
            rows,
            &image,
        )
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let (image, rows) = client_volume("glTexSubImage1D", 1, [width, 1, 1], format, type_, pixels);
    command("glTexSubImage1D", move |ctx| {
        commands::tex_sub_image(ctx, 1, target, level, [xoffset, 0, 0], [width, 1, 1], rows, &image)
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let size = [width, height, depth];
    let (image, rows) = client_volume("glTexImage3D", 3, size, format, type_, pixels);
    command("glTexImage3D", move |ctx| {
        commands::tex_image(ctx, 3, target, level, internalFormat, size, border, rows, &image)
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage3D(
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
    let size = [width, height, depth];
    let (image, rows) = client_volume("glTexSubImage3D", 3, size, format, type_, pixels);
    command("glTexSubImage3D", move |ctx| {
        commands::tex_sub_image(ctx, 3, target, level, [xoffset, yoffset, zoffset], size, rows, &image)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    command("glCopyTexImage1D", move |ctx| {
        copy::copy_tex_image(ctx, 1, target, level, internalformat as i32, [x, y, width, 1], border)
    });
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    command("glCopyTexImage2D", move |ctx| {
        copy::copy_tex_image(
            ctx,
            2,
            target,
            level,
            internalformat as i32,
            [x, y, width, height],
            border,
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    command("glCopyTexSubImage1D", move |ctx| {
        copy::copy_tex_sub_image(ctx, 1, target, level, [xoffset, 0, 0], [x, y, width, 1])
    });
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    command("glCopyTexSubImage2D", move |ctx| {
        copy::copy_tex_sub_image(ctx, 2, target, level, [xoffset, yoffset, 0], [x, y, width, height])
    });
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage3D(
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
    command("glCopyTexSubImage3D", move |ctx| {
        copy::copy_tex_sub_image(
            ctx,
            3,
            target,
            level,
            [xoffset, yoffset, zoffset],
            [x, y, width, height],
        )
    });
}
