//! `EXT_vertex_array`: the extension's names of the GL 1.1 vertex-array
//! commands. Its pointer commands take one more argument, `count` (how
//! many elements the program promises are static); like Mesa, softgl reads
//! the arrays at draw time whatever it says, so it is ignored (`let _`).

use crate::abi::types::*;
use crate::ffi::gl::arrays::{
    glArrayElement, glColorPointer, glDrawArrays, glEdgeFlagPointer, glIndexPointer, glNormalPointer,
    glTexCoordPointer, glVertexPointer,
};
use crate::ffi::gl::query::glGetPointerv;

#[unsafe(no_mangle)]
pub extern "C" fn glArrayElementEXT(i: GLint) {
    glArrayElement(i);
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawArraysEXT(mode: GLenum, first: GLint, count: GLsizei) {
    glDrawArrays(mode, first, count);
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointerEXT(size: GLint, type_: GLenum, stride: GLsizei, count: GLsizei, ptr: *const GLvoid) {
    let _ = count;
    glVertexPointer(size, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointerEXT(type_: GLenum, stride: GLsizei, count: GLsizei, ptr: *const GLvoid) {
    let _ = count;
    glNormalPointer(type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorPointerEXT(size: GLint, type_: GLenum, stride: GLsizei, count: GLsizei, ptr: *const GLvoid) {
    let _ = count;
    glColorPointer(size, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointerEXT(type_: GLenum, stride: GLsizei, count: GLsizei, ptr: *const GLvoid) {
    let _ = count;
    glIndexPointer(type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointerEXT(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    ptr: *const GLvoid,
) {
    let _ = count;
    glTexCoordPointer(size, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointerEXT(stride: GLsizei, count: GLsizei, ptr: *const GLboolean) {
    let _ = count;
    glEdgeFlagPointer(stride, ptr.cast());
}

/// # Safety
/// `params` must be null or have room for one pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointervEXT(pname: GLenum, params: *mut *mut GLvoid) {
    // SAFETY: the same contract as glGetPointerv.
    unsafe { glGetPointerv(pname, params) }
}
