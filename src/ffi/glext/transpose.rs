//! `GL_ARB_transpose_matrix`'s names of the GL 1.3 transpose-matrix commands.
//!
//! Each reads 16 values from a pointer the caller must provide (a null
//! pointer is an error); that is their safety contract.
#![allow(clippy::missing_safety_doc)]

use crate::abi::types::*;
use crate::ffi::boundary::array;
use crate::ffi::gl::matrix::{doubles, load, mult};

/// `GL_ARB_transpose_matrix`'s name for glLoadTransposeMatrixf.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixfARB(m: *const GLfloat) {
    // SAFETY: reads 16 floats; null is checked.
    load("glLoadTransposeMatrixfARB", unsafe { array(m) }, true);
}

/// `GL_ARB_transpose_matrix`'s name for glLoadTransposeMatrixd.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixdARB(m: *const GLdouble) {
    // SAFETY: reads 16 doubles; null is checked.
    load("glLoadTransposeMatrixdARB", doubles(unsafe { array(m) }), true);
}

/// `GL_ARB_transpose_matrix`'s name for glMultTransposeMatrixf.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixfARB(m: *const GLfloat) {
    // SAFETY: reads 16 floats; null is checked.
    mult("glMultTransposeMatrixfARB", unsafe { array(m) }, true);
}

/// `GL_ARB_transpose_matrix`'s name for glMultTransposeMatrixd.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixdARB(m: *const GLdouble) {
    // SAFETY: reads 16 doubles; null is checked.
    mult("glMultTransposeMatrixdARB", doubles(unsafe { array(m) }), true);
}
