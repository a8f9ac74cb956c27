//! `glRasterPos` and `glBitmap` (OpenGL 1.5 §2.13, §3.7); the state is
//! in [`crate::gl::raster_pos`].
//!
//! The `v` forms read as many values as the C API says from a pointer the
//! caller must provide (a null pointer is ignored); that is their safety
//! contract, so they carry no separate `# Safety` sections.
#![allow(clippy::missing_safety_doc)]

use glam::Vec4;

use crate::abi::types::*;
use crate::ffi::boundary::{array, command, with_current};
use crate::gl::raster_pos;
use crate::pipeline::bitmap::{BitmapImage, byte_len};

fn raster_pos(name: &'static str, v: [f32; 4]) {
    command(name, move |ctx| {
        raster_pos::raster_pos(ctx, Vec4::from_array(v));
        Ok(())
    });
}

/// A `v` variant: a null pointer is ignored (as by Mesa).
fn raster_posv(name: &'static str, v: Option<[f32; 4]>) {
    if let Some(v) = v {
        raster_pos(name, v);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    raster_pos("glRasterPos2s", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    raster_pos("glRasterPos2i", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    raster_pos("glRasterPos2f", [x, y, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    raster_pos("glRasterPos2d", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    raster_pos("glRasterPos3s", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    raster_pos("glRasterPos3i", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    raster_pos("glRasterPos3f", [x, y, z, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    raster_pos("glRasterPos3d", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    raster_pos("glRasterPos4s", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    raster_pos("glRasterPos4i", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    raster_pos("glRasterPos4f", [x, y, z, w]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    raster_pos("glRasterPos4d", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    // SAFETY: glRasterPos2sv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    raster_posv("glRasterPos2sv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    // SAFETY: glRasterPos2iv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    raster_posv("glRasterPos2iv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    // SAFETY: glRasterPos2fv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    raster_posv("glRasterPos2fv", a.map(|a| [a[0], a[1], 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    // SAFETY: glRasterPos2dv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    raster_posv("glRasterPos2dv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    // SAFETY: glRasterPos3sv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    raster_posv(
        "glRasterPos3sv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    // SAFETY: glRasterPos3iv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    raster_posv(
        "glRasterPos3iv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    // SAFETY: glRasterPos3fv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    raster_posv("glRasterPos3fv", a.map(|a| [a[0], a[1], a[2], 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    // SAFETY: glRasterPos3dv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    raster_posv(
        "glRasterPos3dv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    // SAFETY: glRasterPos4sv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 4>(v) };
    raster_posv(
        "glRasterPos4sv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    // SAFETY: glRasterPos4iv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 4>(v) };
    raster_posv(
        "glRasterPos4iv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    // SAFETY: glRasterPos4fv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 4>(v) };
    raster_posv("glRasterPos4fv", a.map(|a| [a[0], a[1], a[2], a[3]]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    // SAFETY: glRasterPos4dv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 4>(v) };
    raster_posv(
        "glRasterPos4dv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    // The image is read now, under the unpack modes of now (also when the
    // command goes into a display list, as the spec says).
    let layout = with_current("glBitmap", None, |os| Some(os.gl.state().pixel.unpack));
    let (w, h) = (width.max(0) as usize, height.max(0) as usize);
    let data: Option<Vec<u8>> = layout.and_then(|layout| {
        let len = byte_len(&layout, w, h);
        (!bitmap.is_null() && len > 0).then(|| {
            // SAFETY: glBitmap reads the rows the unpack modes describe,
            // `len` bytes from `bitmap` (checked non-null), which the C API
            // requires the caller to provide.
            unsafe { std::slice::from_raw_parts(bitmap, len) }.to_vec()
        })
    });
    let layout = layout.unwrap_or_default();
    command("glBitmap", move |ctx| {
        let image = data.as_deref().map(|data| BitmapImage {
            width: w,
            height: h,
            layout,
            data,
        });
        raster_pos::bitmap(ctx, width, height, xorig, yorig, xmove, ymove, image)
    });
}
