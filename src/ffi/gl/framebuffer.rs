//! Entry points that touch the framebuffer: clearing, flushing (which
//! brings an OSMesa caller's buffer up to date) and reading pixels back.

use crate::abi::types::*;
use crate::ffi::boundary::{command, command_immediate, with_current};
use crate::gl::{GlError, pixels};

#[unsafe(no_mangle)]
pub extern "C" fn glClear(mask: GLbitfield) {
    command("glClear", move |ctx| ctx.clear(mask));
}

fn flush(name: &'static str) {
    with_current(name, (), |os| {
        if os.gl.in_begin_end() {
            os.gl.record_error(GlError::InvalidOperation);
        } else {
            os.present();
            // A single-buffered GLUT window drawn outside its display
            // callback presents a frame by flushing.
            crate::glut::frames::note_flush();
        }
    });
    // A single-buffered display callback that flushes in a loop of its own
    // ends the program like one that swaps in a loop (outside the GL lock).
    crate::glut::mainloop::after_flush();
}

#[unsafe(no_mangle)]
pub extern "C" fn glFlush() {
    flush("glFlush");
}

#[unsafe(no_mangle)]
pub extern "C" fn glFinish() {
    flush("glFinish");
}

/// # Safety
/// `pixels` must have room for the image as the pack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    command_immediate("glReadPixels", |ctx| {
        ctx.flush_batch();
        let modes = ctx.state().pixel.pack;
        let image = pixels::check_read(ctx.framebuffer(), width, height, format, type_, &modes)?;
        if image.total == 0 {
            return Ok(());
        }
        if pixels.is_null() {
            return Err(GlError::InvalidValue);
        }
        // SAFETY: the GL API requires `pixels` to have room for the image
        // as the pack modes lay it out, which is `image.total` bytes.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), image.total) };
        let buffer = pixels::rect::read_buffer(ctx);
        let ops = pixels::rect::transfer_ops(ctx);
        pixels::read(ctx.framebuffer(), buffer, x, y, &image, &ops, out);
        Ok(())
    });
}
