//! `glWindowPos` (OpenGL 1.4), under its core, `GL_ARB_window_pos` and
//! `GL_MESA_window_pos` names, and `GL_MESA_window_pos`'s `glWindowPos4*MESA`,
//! which sets the raster position's w as well.
//!
//! The `v` forms read as many values as the C API says from a pointer the
//! caller must provide (a null pointer is ignored); that is their safety
//! contract, so they carry no separate `# Safety` sections.
#![allow(clippy::missing_safety_doc)]

use crate::abi::types::*;
use crate::ffi::boundary::{array, command};
use crate::gl::raster_pos;

fn window_pos(name: &'static str, v: [f32; 3]) {
    command(name, move |ctx| {
        raster_pos::window_pos(ctx, v[0], v[1], v[2]);
        Ok(())
    });
}

fn window_posv(name: &'static str, v: Option<[f32; 3]>) {
    if let Some(v) = v {
        window_pos(name, v);
    }
}

/// `glWindowPos4*MESA`: the raster position's w too.
fn window_pos4(name: &'static str, v: [f32; 4]) {
    command(name, move |ctx| {
        raster_pos::window_pos4(ctx, v);
        Ok(())
    });
}

fn window_pos4v(name: &'static str, v: Option<[f32; 4]>) {
    if let Some(v) = v {
        window_pos4(name, v);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    window_pos("glWindowPos2s", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    window_pos("glWindowPos2i", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    window_pos("glWindowPos2f", [x, y, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    window_pos("glWindowPos2d", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2sv(v: *const GLshort) {
    // SAFETY: glWindowPos2sv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    window_posv("glWindowPos2sv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2iv(v: *const GLint) {
    // SAFETY: glWindowPos2iv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    window_posv("glWindowPos2iv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    // SAFETY: glWindowPos2fv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    window_posv("glWindowPos2fv", a.map(|a| [a[0], a[1], 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    // SAFETY: glWindowPos2dv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    window_posv("glWindowPos2dv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    window_pos("glWindowPos3s", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    window_pos("glWindowPos3i", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos("glWindowPos3f", [x, y, z]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos("glWindowPos3d", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3sv(v: *const GLshort) {
    // SAFETY: glWindowPos3sv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    window_posv("glWindowPos3sv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3iv(v: *const GLint) {
    // SAFETY: glWindowPos3iv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    window_posv("glWindowPos3iv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    // SAFETY: glWindowPos3fv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    window_posv("glWindowPos3fv", a.map(|a| [a[0], a[1], a[2]]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    // SAFETY: glWindowPos3dv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    window_posv("glWindowPos3dv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2sARB(x: GLshort, y: GLshort) {
    window_pos("glWindowPos2sARB", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2iARB(x: GLint, y: GLint) {
    window_pos("glWindowPos2iARB", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2fARB(x: GLfloat, y: GLfloat) {
    window_pos("glWindowPos2fARB", [x, y, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2dARB(x: GLdouble, y: GLdouble) {
    window_pos("glWindowPos2dARB", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2svARB(v: *const GLshort) {
    // SAFETY: glWindowPos2svARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    window_posv("glWindowPos2svARB", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2ivARB(v: *const GLint) {
    // SAFETY: glWindowPos2ivARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    window_posv("glWindowPos2ivARB", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fvARB(v: *const GLfloat) {
    // SAFETY: glWindowPos2fvARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    window_posv("glWindowPos2fvARB", a.map(|a| [a[0], a[1], 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dvARB(v: *const GLdouble) {
    // SAFETY: glWindowPos2dvARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    window_posv("glWindowPos2dvARB", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3sARB(x: GLshort, y: GLshort, z: GLshort) {
    window_pos("glWindowPos3sARB", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3iARB(x: GLint, y: GLint, z: GLint) {
    window_pos("glWindowPos3iARB", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3fARB(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos("glWindowPos3fARB", [x, y, z]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3dARB(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos("glWindowPos3dARB", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3svARB(v: *const GLshort) {
    // SAFETY: glWindowPos3svARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    window_posv("glWindowPos3svARB", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3ivARB(v: *const GLint) {
    // SAFETY: glWindowPos3ivARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    window_posv("glWindowPos3ivARB", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fvARB(v: *const GLfloat) {
    // SAFETY: glWindowPos3fvARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    window_posv("glWindowPos3fvARB", a.map(|a| [a[0], a[1], a[2]]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dvARB(v: *const GLdouble) {
    // SAFETY: glWindowPos3dvARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    window_posv("glWindowPos3dvARB", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2sMESA(x: GLshort, y: GLshort) {
    window_pos("glWindowPos2sMESA", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2iMESA(x: GLint, y: GLint) {
    window_pos("glWindowPos2iMESA", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2fMESA(x: GLfloat, y: GLfloat) {
    window_pos("glWindowPos2fMESA", [x, y, 0.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2dMESA(x: GLdouble, y: GLdouble) {
    window_pos("glWindowPos2dMESA", [x as f32, y as f32, 0.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2svMESA(v: *const GLshort) {
    // SAFETY: glWindowPos2svMESA reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    window_posv("glWindowPos2svMESA", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2ivMESA(v: *const GLint) {
    // SAFETY: glWindowPos2ivMESA reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    window_posv("glWindowPos2ivMESA", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fvMESA(v: *const GLfloat) {
    // SAFETY: glWindowPos2fvMESA reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    window_posv("glWindowPos2fvMESA", a.map(|a| [a[0], a[1], 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dvMESA(v: *const GLdouble) {
    // SAFETY: glWindowPos2dvMESA reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    window_posv("glWindowPos2dvMESA", a.map(|a| [a[0] as f32, a[1] as f32, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3sMESA(x: GLshort, y: GLshort, z: GLshort) {
    window_pos("glWindowPos3sMESA", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3iMESA(x: GLint, y: GLint, z: GLint) {
    window_pos("glWindowPos3iMESA", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3fMESA(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos("glWindowPos3fMESA", [x, y, z]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3dMESA(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos("glWindowPos3dMESA", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3svMESA(v: *const GLshort) {
    // SAFETY: glWindowPos3svMESA reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    window_posv("glWindowPos3svMESA", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3ivMESA(v: *const GLint) {
    // SAFETY: glWindowPos3ivMESA reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    window_posv("glWindowPos3ivMESA", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fvMESA(v: *const GLfloat) {
    // SAFETY: glWindowPos3fvMESA reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    window_posv("glWindowPos3fvMESA", a.map(|a| [a[0], a[1], a[2]]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dvMESA(v: *const GLdouble) {
    // SAFETY: glWindowPos3dvMESA reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    window_posv("glWindowPos3dvMESA", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos4sMESA(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    window_pos4("glWindowPos4sMESA", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos4iMESA(x: GLint, y: GLint, z: GLint, w: GLint) {
    window_pos4("glWindowPos4iMESA", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos4fMESA(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    window_pos4("glWindowPos4fMESA", [x, y, z, w]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos4dMESA(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    window_pos4("glWindowPos4dMESA", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos4svMESA(v: *const GLshort) {
    // SAFETY: glWindowPos4svMESA reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 4>(v) };
    window_pos4v(
        "glWindowPos4svMESA",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos4ivMESA(v: *const GLint) {
    // SAFETY: glWindowPos4ivMESA reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 4>(v) };
    window_pos4v(
        "glWindowPos4ivMESA",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos4fvMESA(v: *const GLfloat) {
    // SAFETY: glWindowPos4fvMESA reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 4>(v) };
    window_pos4v("glWindowPos4fvMESA", a.map(|a| [a[0], a[1], a[2], a[3]]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos4dvMESA(v: *const GLdouble) {
    // SAFETY: glWindowPos4dvMESA reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 4>(v) };
    window_pos4v(
        "glWindowPos4dvMESA",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}
