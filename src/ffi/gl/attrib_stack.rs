//! Attribute-stack entry points (OpenGL 1.5 §6.1.14). The server stack's
//! commands are illegal between `glBegin` and `glEnd` and compile into
//! display lists; the client stack's run at once even while a list is
//! being compiled (§5.4), and Mesa refuses them between `glBegin` and
//! `glEnd` too.

use crate::abi::types::*;
use crate::ffi::boundary::{command, command_immediate};
use crate::gl::attrib_stack;

#[unsafe(no_mangle)]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    command("glPushAttrib", move |ctx| attrib_stack::push_attrib(ctx, mask));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopAttrib() {
    command("glPopAttrib", attrib_stack::pop_attrib);
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    command_immediate("glPushClientAttrib", |ctx| attrib_stack::push_client_attrib(ctx, mask));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopClientAttrib() {
    command_immediate("glPopClientAttrib", attrib_stack::pop_client_attrib);
}
