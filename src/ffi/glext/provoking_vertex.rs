//! `GL_EXT_provoking_vertex`: which vertex of a line or triangle gives a
//! flat-shaded primitive its colour.

use crate::abi::glext::{GL_FIRST_VERTEX_CONVENTION_EXT, GL_LAST_VERTEX_CONVENTION_EXT};
use crate::abi::types::*;
use crate::ffi::boundary::command;
use crate::gl::GlError;

#[unsafe(no_mangle)]
pub extern "C" fn glProvokingVertexEXT(mode: GLenum) {
    command("glProvokingVertexEXT", move |ctx| {
        let first = match mode {
            GL_FIRST_VERTEX_CONVENTION_EXT => true,
            GL_LAST_VERTEX_CONVENTION_EXT => false,
            _ => return Err(GlError::InvalidEnum),
        };
        ctx.update(
            |s| &mut s.lighting.flat_first,
            |f| {
                *f = first;
                Ok(())
            },
        )
    });
}
