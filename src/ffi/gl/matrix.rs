//! Matrix entry points (OpenGL 1.5 §2.11.2).

use glam::Mat4;

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{array, command};
use crate::gl::matrix::{self, MatrixMode};
use crate::gl::{GlError, GlResult};

fn multiply(name: &'static str, m: GlResult<Mat4>) {
    command(name, move |ctx| {
        let m = m?;
        ctx.matrices_mut(|s| s.multiply(&m));
        Ok(())
    });
}

pub(crate) fn load(name: &'static str, m: Option<[f32; 16]>, transpose: bool) {
    command(name, move |ctx| {
        let m = Mat4::from_cols_array(&m.ok_or(GlError::InvalidValue)?);
        ctx.matrices_mut(|s| *s.current().top_mut() = if transpose { m.transpose() } else { m });
        Ok(())
    });
}

pub(crate) fn mult(name: &'static str, m: Option<[f32; 16]>, transpose: bool) {
    let m = m.ok_or(GlError::InvalidValue).map(|a| {
        let m = Mat4::from_cols_array(&a);
        if transpose { m.transpose() } else { m }
    });
    multiply(name, m);
}

pub(crate) fn doubles(m: Option<[GLdouble; 16]>) -> Option<[f32; 16]> {
    m.map(|a| a.map(|v| v as f32))
}

#[unsafe(no_mangle)]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    command("glMatrixMode", move |ctx| {
        let mode = match mode {
            GL_MODELVIEW => MatrixMode::Modelview,
            GL_PROJECTION => MatrixMode::Projection,
            GL_TEXTURE => MatrixMode::Texture,
            _ => return Err(GlError::InvalidEnum),
        };
        ctx.set_matrix_mode(mode);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLoadIdentity() {
    command("glLoadIdentity", move |ctx| {
        ctx.matrices_mut(|s| *s.current().top_mut() = Mat4::IDENTITY);
        Ok(())
    });
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: glLoadMatrixf reads 16 floats; null is checked.
    load("glLoadMatrixf", unsafe { array(m) }, false);
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: glLoadMatrixd reads 16 doubles; null is checked.
    load("glLoadMatrixd", doubles(unsafe { array(m) }), false);
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: reads 16 floats; null is checked.
    load("glLoadTransposeMatrixf", unsafe { array(m) }, true);
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: reads 16 doubles; null is checked.
    load("glLoadTransposeMatrixd", doubles(unsafe { array(m) }), true);
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: reads 16 floats; null is checked.
    mult("glMultMatrixf", unsafe { array(m) }, false);
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: reads 16 doubles; null is checked.
    mult("glMultMatrixd", doubles(unsafe { array(m) }), false);
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: reads 16 floats; null is checked.
    mult("glMultTransposeMatrixf", unsafe { array(m) }, true);
}

/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: reads 16 doubles; null is checked.
    mult("glMultTransposeMatrixd", doubles(unsafe { array(m) }), true);
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushMatrix() {
    command("glPushMatrix", move |ctx| ctx.matrices_mut(|s| s.current().push()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopMatrix() {
    command("glPopMatrix", move |ctx| ctx.matrices_mut(|s| s.current().pop()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    multiply("glTranslatef", Ok(matrix::translation(x, y, z)));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    multiply("glTranslated", Ok(matrix::translation(x as f32, y as f32, z as f32)));
}

#[unsafe(no_mangle)]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    multiply("glRotatef", Ok(matrix::rotation(angle, x, y, z)));
}

#[unsafe(no_mangle)]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    multiply(
        "glRotated",
        Ok(matrix::rotation(angle as f32, x as f32, y as f32, z as f32)),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    multiply("glScalef", Ok(matrix::scaling(x, y, z)));
}

#[unsafe(no_mangle)]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    multiply("glScaled", Ok(matrix::scaling(x as f32, y as f32, z as f32)));
}

#[unsafe(no_mangle)]
pub extern "C" fn glOrtho(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    zNear: GLdouble,
    zFar: GLdouble,
) {
    let m = matrix::ortho(
        left as f32,
        right as f32,
        bottom as f32,
        top as f32,
        zNear as f32,
        zFar as f32,
    );
    multiply("glOrtho", m);
}

#[unsafe(no_mangle)]
pub extern "C" fn glFrustum(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    zNear: GLdouble,
    zFar: GLdouble,
) {
    let m = matrix::frustum(
        left as f32,
        right as f32,
        bottom as f32,
        top as f32,
        zNear as f32,
        zFar as f32,
    );
    multiply("glFrustum", m);
}
