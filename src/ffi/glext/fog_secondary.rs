//! The GL 1.4 vertex arrays of the secondary colour and the fog coordinate
//! (`GL_EXT_secondary_color`, `GL_EXT_fog_coord`) under their core and EXT
//! names. The per-vertex commands are in the generated `attribs.rs`.

use crate::abi::types::*;
use crate::ffi::gl::arrays::pointer;
use crate::gl::arrays::Array;

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(
        "glSecondaryColorPointer",
        Array::SecondaryColor,
        size,
        type_,
        stride,
        ptr,
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointerEXT(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(
        "glSecondaryColorPointerEXT",
        Array::SecondaryColor,
        size,
        type_,
        stride,
        ptr,
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer("glFogCoordPointer", Array::FogCoord, 1, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordPointerEXT(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer("glFogCoordPointerEXT", Array::FogCoord, 1, type_, stride, ptr);
}
