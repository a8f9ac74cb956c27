//! Occlusion queries (OpenGL 1.5 §4.1.6), under their core and
//! `GL_ARB_occlusion_query` names. `glBeginQuery` and `glEndQuery` compile
//! into display lists (as in Mesa); the others execute at once (§5.4). All
//! are illegal between glBegin and glEnd.
//!
//! The pointer arguments are read or written for as many values as the C
//! API says (null pointers are checked); that is their safety contract.
#![allow(clippy::missing_safety_doc)]

use crate::abi::gl::GL_FALSE;
use crate::abi::types::*;
use crate::ffi::boundary::{command, command_immediate, query};
use crate::gl::GlError;
use crate::gl::occlusion;

fn gen_queries(name: &'static str, n: GLsizei, ids: *mut GLuint) {
    command_immediate(name, |ctx| {
        let names = ctx.queries.gen_names(n)?;
        if n > 0 && ids.is_null() {
            return Err(GlError::InvalidValue);
        }
        for (i, id) in names.enumerate() {
            // SAFETY: glGenQueries writes n names to `ids`; null is checked.
            unsafe { ids.add(i).write_unaligned(id) };
        }
        Ok(())
    });
}

fn delete_queries(name: &'static str, n: GLsizei, ids: *const GLuint) {
    command_immediate(name, |ctx| {
        if n < 0 || (n > 0 && ids.is_null()) {
            return Err(GlError::InvalidValue);
        }
        for i in 0..n as usize {
            // SAFETY: glDeleteQueries reads n names from `ids`; null is checked.
            let id = unsafe { ids.add(i).read_unaligned() };
            occlusion::delete(ctx, id);
        }
        Ok(())
    });
}

fn is_query(name: &'static str, id: GLuint) -> GLboolean {
    query(name, GL_FALSE, |ctx| Ok(GLboolean::from(ctx.queries.is_query(id))))
}

fn begin_query(name: &'static str, target: GLenum, id: GLuint) {
    command(name, move |ctx| occlusion::begin(ctx, target, id));
}

fn end_query(name: &'static str, target: GLenum) {
    command(name, move |ctx| occlusion::end(ctx, target));
}

fn get_queryiv(name: &'static str, target: GLenum, pname: GLenum, params: *mut GLint) {
    command_immediate(name, |ctx| {
        let v = occlusion::get_query(ctx, target, pname)?;
        if !params.is_null() {
            // SAFETY: glGetQueryiv writes one value; null is checked.
            unsafe { params.write_unaligned(v as GLint) };
        }
        Ok(())
    });
}

/// `glGetQueryObject{i,ui}v`: the value converted by `convert`.
fn get_query_object<T>(name: &'static str, id: GLuint, pname: GLenum, params: *mut T, convert: fn(u64) -> T) {
    command_immediate(name, |ctx| {
        ctx.flush_batch();
        let v = occlusion::get_object(ctx, id, pname)?;
        if !params.is_null() {
            // SAFETY: glGetQueryObject*v writes one value; null is checked.
            unsafe { params.write_unaligned(convert(v)) };
        }
        Ok(())
    });
}

/// A count too large for the type saturates (as Mesa does).
fn to_int(v: u64) -> GLint {
    v.min(GLint::MAX as u64) as GLint
}

fn to_uint(v: u64) -> GLuint {
    v.min(u64::from(GLuint::MAX)) as GLuint
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    gen_queries("glGenQueries", n, ids);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenQueriesARB(n: GLsizei, ids: *mut GLuint) {
    gen_queries("glGenQueriesARB", n, ids);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    delete_queries("glDeleteQueries", n, ids);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteQueriesARB(n: GLsizei, ids: *const GLuint) {
    delete_queries("glDeleteQueriesARB", n, ids);
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    is_query("glIsQuery", id)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsQueryARB(id: GLuint) -> GLboolean {
    is_query("glIsQueryARB", id)
}

#[unsafe(no_mangle)]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    begin_query("glBeginQuery", target, id);
}

#[unsafe(no_mangle)]
pub extern "C" fn glBeginQueryARB(target: GLenum, id: GLuint) {
    begin_query("glBeginQueryARB", target, id);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEndQuery(target: GLenum) {
    end_query("glEndQuery", target);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEndQueryARB(target: GLenum) {
    end_query("glEndQueryARB", target);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    get_queryiv("glGetQueryiv", target, pname, params);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    get_queryiv("glGetQueryivARB", target, pname, params);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    get_query_object("glGetQueryObjectiv", id, pname, params, to_int);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectivARB(id: GLuint, pname: GLenum, params: *mut GLint) {
    get_query_object("glGetQueryObjectivARB", id, pname, params, to_int);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    get_query_object("glGetQueryObjectuiv", id, pname, params, to_uint);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectuivARB(id: GLuint, pname: GLenum, params: *mut GLuint) {
    get_query_object("glGetQueryObjectuivARB", id, pname, params, to_uint);
}
