//! Buffer objects (OpenGL 1.5 §2.9), under their core and
//! `GL_ARB_vertex_buffer_object` names. None is compiled into a display
//! list; all are illegal between glBegin and glEnd.
//!
//! The pointer arguments are read or written for as many bytes or values as
//! the C API says (null pointers are checked); that is their safety contract.
#![allow(clippy::missing_safety_doc)]

use core::ffi::c_void;
use std::ptr;

use crate::abi::gl::GL_FALSE;
use crate::abi::glext::*;
use crate::abi::types::*;
use crate::ffi::boundary::{command_immediate, query, write_array};
use crate::gl::buffer_objects::{Buffer, Target};
use crate::gl::{Context, GlError, GlResult};

/// The name bound to `target`.
fn binding(ctx: &Context, target: GLenum) -> GlResult<u32> {
    Ok(match Target::from_gl(target)? {
        Target::Array => ctx.arrays.array_buffer,
        Target::ElementArray => ctx.arrays.element_buffer,
    })
}

/// The buffer bound to `target` (`GL_INVALID_OPERATION` for none).
fn bound(ctx: &mut Context, target: GLenum) -> GlResult<&mut Buffer> {
    let name = binding(ctx, target)?;
    ctx.buffers.bound_mut(name)
}

fn gen_buffers(name: &'static str, n: GLsizei, buffers: *mut GLuint) {
    command_immediate(name, |ctx| {
        let names = ctx.buffers.gen_names(n)?;
        if n > 0 && buffers.is_null() {
            return Err(GlError::InvalidValue);
        }
        for (i, b) in names.enumerate() {
            // SAFETY: glGenBuffers writes n names to `buffers`; null is checked.
            unsafe { buffers.add(i).write_unaligned(b) };
        }
        Ok(())
    });
}

fn delete_buffers(name: &'static str, n: GLsizei, buffers: *const GLuint) {
    command_immediate(name, |ctx| {
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if n > 0 && buffers.is_null() {
            return Err(GlError::InvalidValue);
        }
        for i in 0..n as usize {
            // SAFETY: glDeleteBuffers reads n names from `buffers`; null is checked.
            let b = unsafe { buffers.add(i).read_unaligned() };
            if ctx.buffers.delete(b) {
                ctx.arrays.unbind_buffer(b);
            }
        }
        Ok(())
    });
}

fn bind_buffer(name: &'static str, target: GLenum, buffer: GLuint) {
    command_immediate(name, |ctx| {
        let t = Target::from_gl(target)?;
        ctx.buffers.bind(buffer);
        match t {
            Target::Array => ctx.arrays.array_buffer = buffer,
            Target::ElementArray => ctx.arrays.element_buffer = buffer,
        }
        Ok(())
    });
}

fn is_buffer(name: &'static str, buffer: GLuint) -> GLboolean {
    query(name, GL_FALSE, |ctx| Ok(GLboolean::from(ctx.buffers.is_buffer(buffer))))
}

fn buffer_data(name: &'static str, target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    command_immediate(name, |ctx| {
        let buf = bound(ctx, target)?;
        let bytes = (!data.is_null() && size > 0).then(|| {
            // SAFETY: glBufferData reads `size` bytes from `data`; null and a
            // negative size are checked.
            unsafe { std::slice::from_raw_parts(data.cast::<u8>(), size as usize) }
        });
        buf.set_data(size, bytes, usage)
    });
}

fn buffer_sub_data(name: &'static str, target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    command_immediate(name, |ctx| {
        let buf = bound(ctx, target)?;
        let r = buf.range(offset, size)?;
        if r.is_empty() {
            return Ok(());
        }
        if data.is_null() {
            return Err(GlError::InvalidValue);
        }
        // SAFETY: glBufferSubData reads `size` bytes from `data`; null is checked.
        let src = unsafe { std::slice::from_raw_parts(data.cast::<u8>(), r.len()) };
        buf.data[r].copy_from_slice(src);
        Ok(())
    });
}

fn get_buffer_sub_data(name: &'static str, target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    command_immediate(name, |ctx| {
        let buf = bound(ctx, target)?;
        let r = buf.range(offset, size)?;
        if r.is_empty() {
            return Ok(());
        }
        if data.is_null() {
            return Err(GlError::InvalidValue);
        }
        // SAFETY: glGetBufferSubData writes `size` bytes to `data`; null is checked.
        unsafe { ptr::copy_nonoverlapping(buf.data[r.clone()].as_ptr(), data.cast::<u8>(), r.len()) };
        Ok(())
    });
}

fn map_buffer(name: &'static str, target: GLenum, access: GLenum) -> *mut c_void {
    let p = query(name, 0usize, |ctx| Ok(bound(ctx, target)?.map(access)? as usize));
    p as *mut c_void
}

/// `glMapBufferRange` (ARB_map_buffer_range): null on an error.
#[unsafe(no_mangle)]
pub extern "C" fn glMapBufferRange(
    target: GLenum,
    offset: GLintptr,
    length: GLsizeiptr,
    access: GLbitfield,
) -> *mut c_void {
    let p = query("glMapBufferRange", 0usize, |ctx| {
        Ok(bound(ctx, target)?.map_range(offset, length, access)? as usize)
    });
    p as *mut c_void
}

#[unsafe(no_mangle)]
pub extern "C" fn glFlushMappedBufferRange(target: GLenum, offset: GLintptr, length: GLsizeiptr) {
    command_immediate("glFlushMappedBufferRange", |ctx| {
        bound(ctx, target)?.flush_range(offset, length)
    });
}

fn unmap_buffer(name: &'static str, target: GLenum) -> GLboolean {
    query(name, GL_FALSE, |ctx| Ok(GLboolean::from(bound(ctx, target)?.unmap()?)))
}

fn get_buffer_parameteriv(name: &'static str, target: GLenum, pname: GLenum, params: *mut GLint) {
    query(name, (), |ctx| {
        let v = bound(ctx, target)?.parameter(pname)?;
        // SAFETY: one value is written; null is checked.
        if unsafe { write_array(params, &[v]) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

fn get_buffer_pointerv(name: &'static str, target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    query(name, (), |ctx| {
        if pname != GL_BUFFER_MAP_POINTER {
            return Err(GlError::InvalidEnum);
        }
        let p = bound(ctx, target)?.map_pointer();
        // SAFETY: one pointer is written; null is checked.
        if unsafe { write_array(params, &[p as *mut c_void]) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    gen_buffers("glGenBuffers", n, buffers);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenBuffersARB(n: GLsizei, buffers: *mut GLuint) {
    gen_buffers("glGenBuffersARB", n, buffers);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    delete_buffers("glDeleteBuffers", n, buffers);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteBuffersARB(n: GLsizei, buffers: *const GLuint) {
    delete_buffers("glDeleteBuffersARB", n, buffers);
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    bind_buffer("glBindBuffer", target, buffer);
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindBufferARB(target: GLenum, buffer: GLuint) {
    bind_buffer("glBindBufferARB", target, buffer);
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    is_buffer("glIsBuffer", buffer)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsBufferARB(buffer: GLuint) -> GLboolean {
    is_buffer("glIsBufferARB", buffer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    buffer_data("glBufferData", target, size, data, usage);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferDataARB(target: GLenum, size: GLsizeiptrARB, data: *const c_void, usage: GLenum) {
    buffer_data("glBufferDataARB", target, size, data, usage);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    buffer_sub_data("glBufferSubData", target, offset, size, data);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferSubDataARB(
    target: GLenum,
    offset: GLintptrARB,
    size: GLsizeiptrARB,
    data: *const c_void,
) {
    buffer_sub_data("glBufferSubDataARB", target, offset, size, data);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    get_buffer_sub_data("glGetBufferSubData", target, offset, size, data);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferSubDataARB(
    target: GLenum,
    offset: GLintptrARB,
    size: GLsizeiptrARB,
    data: *mut c_void,
) {
    get_buffer_sub_data("glGetBufferSubDataARB", target, offset, size, data);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void {
    map_buffer("glMapBuffer", target, access)
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapBufferARB(target: GLenum, access: GLenum) -> *mut c_void {
    map_buffer("glMapBufferARB", target, access)
}

#[unsafe(no_mangle)]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    unmap_buffer("glUnmapBuffer", target)
}

#[unsafe(no_mangle)]
pub extern "C" fn glUnmapBufferARB(target: GLenum) -> GLboolean {
    unmap_buffer("glUnmapBufferARB", target)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    get_buffer_parameteriv("glGetBufferParameteriv", target, pname, params);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferParameterivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    get_buffer_parameteriv("glGetBufferParameterivARB", target, pname, params);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    get_buffer_pointerv("glGetBufferPointerv", target, pname, params);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferPointervARB(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    get_buffer_pointerv("glGetBufferPointervARB", target, pname, params);
}
