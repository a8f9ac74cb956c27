//! Selection and feedback (OpenGL 1.5 §5.2, §5.3); the state is in
//! [`crate::gl::select`]. The name-stack commands and `glPassThrough` go
//! into display lists; `glRenderMode` and the buffer commands run at once.
//!
//! The records are kept by the context and copied into the program's
//! buffer here, when `glRenderMode` ends selection or feedback.

use crate::abi::types::*;
use crate::ffi::boundary::{command, command_immediate, query, write_array};
use crate::gl::select::Finished;

#[unsafe(no_mangle)]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    query("glRenderMode", 0, |ctx| {
        ctx.flush_batch();
        let (result, finished, error) = ctx.render_mode.set_mode(mode)?;
        match finished {
            Finished::None => {}
            Finished::Select { pointer, records } => {
                // SAFETY: `pointer` is the buffer the program gave
                // glSelectBuffer, with room for its size in values, which
                // `records` never exceeds; null is checked.
                unsafe { write_array(pointer as *mut GLuint, &records) };
            }
            Finished::Feedback { pointer, values } => {
                // SAFETY: as above, for glFeedbackBuffer's buffer.
                unsafe { write_array(pointer as *mut GLfloat, &values) };
            }
        }
        if let Some(e) = error {
            ctx.record_error(e);
        }
        Ok(result)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    let pointer = buffer as usize;
    command_immediate("glSelectBuffer", |ctx| ctx.render_mode.select_buffer(size, pointer));
}

#[unsafe(no_mangle)]
pub extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    let pointer = buffer as usize;
    command_immediate("glFeedbackBuffer", |ctx| {
        ctx.render_mode.feedback_buffer(size, type_, pointer)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glInitNames() {
    command("glInitNames", |ctx| {
        ctx.render_mode.init_names();
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLoadName(name: GLuint) {
    command("glLoadName", move |ctx| ctx.render_mode.load_name(name));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushName(name: GLuint) {
    command("glPushName", move |ctx| ctx.render_mode.push_name(name));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopName() {
    command("glPopName", |ctx| ctx.render_mode.pop_name());
}

#[unsafe(no_mangle)]
pub extern "C" fn glPassThrough(token: GLfloat) {
    command("glPassThrough", move |ctx| {
        ctx.render_mode.pass_through(token);
        Ok(())
    });
}
