//! `glMultiDrawArrays` and `glMultiDrawElements` (OpenGL 1.4), and their
//! `GL_EXT_multi_draw_arrays` names: one `glDrawArrays` / `glDrawElements`
//! per primitive, as the spec defines them.
//!
//! The arrays of counts and offsets are read for `primcount` values (null
//! pointers are checked); that is their safety contract.
#![allow(clippy::missing_safety_doc)]

use core::ffi::c_void;

use crate::abi::types::*;
use crate::ffi::boundary::command_immediate;
use crate::ffi::gl::arrays::{check_mode, draw, read_indices};
use crate::gl::GlError;

/// `primcount` values from `p`, or the error for a bad count or pointer.
///
/// # Safety
/// `p` must be null or hold `primcount` values.
unsafe fn read_all<T: Copy>(p: *const T, primcount: GLsizei) -> Result<Vec<T>, GlError> {
    if primcount < 0 {
        return Err(GlError::InvalidValue);
    }
    if primcount == 0 {
        return Ok(Vec::new());
    }
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    // SAFETY: the caller's contract; null is checked.
    Ok((0..primcount as usize)
        .map(|i| unsafe { p.add(i).read_unaligned() })
        .collect())
}

/// Raises `e` as the named command would.
fn fail(name: &'static str, e: GlError) {
    command_immediate(name, |_| Err(e));
}

unsafe fn multi_draw_arrays(
    name: &'static str,
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    // SAFETY: both arrays hold primcount values (the C API contract).
    let args = check_mode(mode).and_then(|()| {
        Ok((unsafe { read_all(first, primcount) }?, unsafe {
            read_all(count, primcount)
        }?))
    });
    let (first, count) = match args {
        Ok(a) => a,
        Err(e) => return fail(name, e),
    };
    // A negative first or count anywhere makes the whole command an
    // error with no effect (none of its primitives is drawn), as in Mesa.
    if first.iter().chain(&count).any(|&v| v < 0) {
        return fail(name, GlError::InvalidValue);
    }
    for (f, c) in first.into_iter().zip(count) {
        draw(name, mode, Ok((f as usize..f as usize + c as usize).collect()));
    }
}

unsafe fn multi_draw_elements(
    name: &'static str,
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const c_void,
    primcount: GLsizei,
) {
    // SAFETY: both arrays hold primcount values (the C API contract).
    let args = check_mode(mode).and_then(|()| {
        Ok((unsafe { read_all(count, primcount) }?, unsafe {
            read_all(indices, primcount)
        }?))
    });
    let (count, indices) = match args {
        Ok(a) => a,
        Err(e) => return fail(name, e),
    };
    if count.iter().any(|&c| c < 0) {
        return fail(name, GlError::InvalidValue);
    }
    for (c, p) in count.into_iter().zip(indices) {
        draw(name, mode, read_indices(name, c, type_, p));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    // SAFETY: forwarded under the same contract.
    unsafe { multi_draw_arrays("glMultiDrawArrays", mode, first, count, primcount) };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArraysEXT(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    // SAFETY: forwarded under the same contract.
    unsafe { multi_draw_arrays("glMultiDrawArraysEXT", mode, first, count, primcount) };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const c_void,
    primcount: GLsizei,
) {
    // SAFETY: forwarded under the same contract.
    unsafe { multi_draw_elements("glMultiDrawElements", mode, count, type_, indices, primcount) };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElementsEXT(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const c_void,
    primcount: GLsizei,
) {
    // SAFETY: forwarded under the same contract.
    unsafe { multi_draw_elements("glMultiDrawElementsEXT", mode, count, type_, indices, primcount) };
}
