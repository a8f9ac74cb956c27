//! Entry points of the per-face stencil state: `GL_ATI_separate_stencil`
//! and `GL_EXT_stencil_two_side` (the state is in `gl::stencil`).

use crate::abi::types::*;
use crate::ffi::boundary::command;

#[unsafe(no_mangle)]
pub extern "C" fn glStencilFuncSeparateATI(frontfunc: GLenum, backfunc: GLenum, ref_: GLint, mask: GLuint) {
    command("glStencilFuncSeparateATI", move |ctx| {
        ctx.state_mut()
            .stencil
            .set_func_separate_ati(frontfunc, backfunc, ref_, mask)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glStencilOpSeparateATI(face: GLenum, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
    command("glStencilOpSeparateATI", move |ctx| {
        ctx.state_mut().stencil.set_ops_separate(face, sfail, dpfail, dppass)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glActiveStencilFaceEXT(face: GLenum) {
    command("glActiveStencilFaceEXT", move |ctx| {
        ctx.state_mut().stencil.set_active_face(face)
    });
}
