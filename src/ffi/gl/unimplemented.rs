//! GL 1.2 imaging-subset entry points softgl does not implement (colour
//! tables, histograms, minmax, convolution).
//!
//! They exist so that programs link and run; each reports itself once on
//! stderr as not implemented and raises GL_INVALID_OPERATION, as Mesa's
//! do (see [`imaging`]).

use crate::abi::types::*;
use crate::ffi::boundary::with_current;
use crate::gl::GlError;

/// The ARB_imaging entry points (colour tables, convolution, histogram,
/// minmax). softgl, like Mesa 22.3, does not expose the imaging subset
/// (GL_EXTENSIONS lists neither it nor the EXT/SGI extensions it came
/// from), and does what Mesa's stubs do: every call, whatever its
/// arguments, raises GL_INVALID_OPERATION and writes nothing
/// (`c_tests/state/imaging.c`; docs/pixels.md). Each is still reported as
/// not implemented, as a full OpenGL would draw with it.
fn imaging(name: &'static str) {
    with_current(name, (), |os| {
        if os.gl.in_begin_end() {
            // A mistake of the program's with any OpenGL.
            os.gl.record_error(GlError::InvalidOperation);
        } else {
            os.gl.report_unimplemented(name);
            os.gl.record_unimplemented_error(GlError::InvalidOperation);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTable(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    table: *const GLvoid,
) {
    let _ = (target, internalformat, width, format, type_, table);
    imaging("glColorTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorSubTable(
    target: GLenum,
    start: GLsizei,
    count: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) {
    let _ = (target, start, count, format, type_, data);
    imaging("glColorSubTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    let _ = (target, pname, params);
    imaging("glColorTableParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    let _ = (target, pname, params);
    imaging("glColorTableParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorSubTable(target: GLenum, start: GLsizei, x: GLint, y: GLint, width: GLsizei) {
    let _ = (target, start, x, y, width);
    imaging("glCopyColorSubTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorTable(target: GLenum, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei) {
    let _ = (target, internalformat, x, y, width);
    imaging("glCopyColorTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTable(target: GLenum, format: GLenum, type_: GLenum, table: *mut GLvoid) {
    let _ = (target, format, type_, table);
    imaging("glGetColorTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let _ = (target, pname, params);
    imaging("glGetColorTableParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let _ = (target, pname, params);
    imaging("glGetColorTableParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glHistogram(target: GLenum, width: GLsizei, internalformat: GLenum, sink: GLboolean) {
    let _ = (target, width, internalformat, sink);
    imaging("glHistogram");
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetHistogram(target: GLenum) {
    let _ = (target,);
    imaging("glResetHistogram");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogram(target: GLenum, reset: GLboolean, format: GLenum, type_: GLenum, values: *mut GLvoid) {
    let _ = (target, reset, format, type_, values);
    imaging("glGetHistogram");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let _ = (target, pname, params);
    imaging("glGetHistogramParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let _ = (target, pname, params);
    imaging("glGetHistogramParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMinmax(target: GLenum, internalformat: GLenum, sink: GLboolean) {
    let _ = (target, internalformat, sink);
    imaging("glMinmax");
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetMinmax(target: GLenum) {
    let _ = (target,);
    imaging("glResetMinmax");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmax(target: GLenum, reset: GLboolean, format: GLenum, types: GLenum, values: *mut GLvoid) {
    let _ = (target, reset, format, types, values);
    imaging("glGetMinmax");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let _ = (target, pname, params);
    imaging("glGetMinmaxParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let _ = (target, pname, params);
    imaging("glGetMinmaxParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter1D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    image: *const GLvoid,
) {
    let _ = (target, internalformat, width, format, type_, image);
    imaging("glConvolutionFilter1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter2D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    image: *const GLvoid,
) {
    let _ = (target, internalformat, width, height, format, type_, image);
    imaging("glConvolutionFilter2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterf(target: GLenum, pname: GLenum, params: GLfloat) {
    let _ = (target, pname, params);
    imaging("glConvolutionParameterf");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    let _ = (target, pname, params);
    imaging("glConvolutionParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameteri(target: GLenum, pname: GLenum, params: GLint) {
    let _ = (target, pname, params);
    imaging("glConvolutionParameteri");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    let _ = (target, pname, params);
    imaging("glConvolutionParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter1D(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    let _ = (target, internalformat, x, y, width);
    imaging("glCopyConvolutionFilter1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter2D(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    let _ = (target, internalformat, x, y, width, height);
    imaging("glCopyConvolutionFilter2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionFilter(target: GLenum, format: GLenum, type_: GLenum, image: *mut GLvoid) {
    let _ = (target, format, type_, image);
    imaging("glGetConvolutionFilter");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let _ = (target, pname, params);
    imaging("glGetConvolutionParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let _ = (target, pname, params);
    imaging("glGetConvolutionParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glSeparableFilter2D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    row: *const GLvoid,
    column: *const GLvoid,
) {
    let _ = (target, internalformat, width, height, format, type_, row, column);
    imaging("glSeparableFilter2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetSeparableFilter(
    target: GLenum,
    format: GLenum,
    type_: GLenum,
    row: *mut GLvoid,
    column: *mut GLvoid,
    span: *mut GLvoid,
) {
    let _ = (target, format, type_, row, column, span);
    imaging("glGetSeparableFilter");
}
