//! `glPointParameter` (OpenGL 1.4), under its core, `GL_ARB_point_parameters`
//! and `GL_EXT_point_parameters` names.
//!
//! The `v` forms read one value, or three for `GL_POINT_DISTANCE_ATTENUATION`,
//! from a pointer the caller must provide (a null pointer raises
//! `GL_INVALID_VALUE`); that is their safety contract, so they carry no
//! separate `# Safety` sections.
#![allow(clippy::missing_safety_doc)]

use crate::abi::types::*;
use crate::ffi::boundary::{array, command};
use crate::gl::GlError;
use crate::gl::point::PointParams;

/// The scalar forms: one value, and no vector parameter.
fn point_parameter(name: &'static str, pname: GLenum, value: f32) {
    command(name, move |ctx| ctx.state_mut().point.set(pname, &[value], false));
}

/// The vector forms, with the values read from `v` as `pname` says.
///
/// # Safety
/// `v` must be null or point to as many values as `pname` takes.
unsafe fn point_parameterv<T: Copy + Into<f64>>(name: &'static str, pname: GLenum, v: *const T) {
    let values: Option<Vec<f32>> = match PointParams::count(pname) {
        // SAFETY: one value for this pname, as the C API requires; null is checked.
        1 => unsafe { array::<T, 1>(v) }.map(|a| vec![a[0].into() as f32]),
        // SAFETY: three values for this pname, as the C API requires; null is checked.
        3 => unsafe { array::<T, 3>(v) }.map(|a| a.iter().map(|&x| x.into() as f32).collect()),
        // Not a point parameter: nothing is read, the setter reports it.
        _ => Some(vec![0.0]),
    };
    match values {
        Some(values) => command(name, move |ctx| ctx.state_mut().point.set(pname, &values, true)),
        None => command(name, |_| Err(GlError::InvalidValue)),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    point_parameter("glPointParameterf", pname, param);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: `params` holds the values `pname` takes (this function's contract).
    unsafe { point_parameterv("glPointParameterfv", pname, params) };
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterfARB(pname: GLenum, param: GLfloat) {
    point_parameter("glPointParameterfARB", pname, param);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfvARB(pname: GLenum, params: *const GLfloat) {
    // SAFETY: `params` holds the values `pname` takes (this function's contract).
    unsafe { point_parameterv("glPointParameterfvARB", pname, params) };
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterfEXT(pname: GLenum, param: GLfloat) {
    point_parameter("glPointParameterfEXT", pname, param);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfvEXT(pname: GLenum, params: *const GLfloat) {
    // SAFETY: `params` holds the values `pname` takes (this function's contract).
    unsafe { point_parameterv("glPointParameterfvEXT", pname, params) };
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    point_parameter("glPointParameteri", pname, param as f32);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    // SAFETY: `params` holds the values `pname` takes (this function's contract).
    unsafe { point_parameterv("glPointParameteriv", pname, params) };
}
