//! Entry points of the stencil test (OpenGL 1.5 §4.1.5), the logic op
//! (§4.1.10) and the polygon stipple (§3.5.2).

use crate::abi::types::*;
use crate::ffi::boundary::{command, command_immediate, with_current};
use crate::pipeline::bitmap::{BitmapImage, byte_len, pack_bits};

#[unsafe(no_mangle)]
pub extern "C" fn glStencilFunc(func: GLenum, ref_: GLint, mask: GLuint) {
    command("glStencilFunc", move |ctx| {
        ctx.state_mut().stencil.set_func(func, ref_, mask)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    command("glStencilOp", move |ctx| {
        ctx.state_mut().stencil.set_ops(fail, zfail, zpass)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glStencilMask(mask: GLuint) {
    command("glStencilMask", move |ctx| {
        ctx.state_mut().stencil.set_write_mask(mask);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    command("glLogicOp", move |ctx| ctx.state_mut().logic_op.set(opcode));
}

/// Side of the stipple pattern, in pixels.
const STIPPLE: usize = 32;

/// # Safety
/// `mask` must be null or point to a 32 × 32 bitmap laid out as the unpack
/// modes say.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    // The pattern is read now, under the unpack modes of now (also when the
    // command goes into a display list).
    let layout = with_current("glPolygonStipple", None, |os| Some(os.gl.state().pixel.unpack));
    let data: Option<Vec<u8>> = layout.and_then(|layout| {
        (!mask.is_null()).then(|| {
            let len = byte_len(&layout, STIPPLE, STIPPLE);
            // SAFETY: glPolygonStipple reads the 32 rows the unpack modes
            // describe, `len` bytes from `mask` (checked non-null).
            unsafe { std::slice::from_raw_parts(mask, len) }.to_vec()
        })
    });
    let layout = layout.unwrap_or_default();
    command("glPolygonStipple", move |ctx| {
        // A null pattern is ignored, as Mesa does.
        if let Some(data) = data.as_deref() {
            let image = BitmapImage {
                width: STIPPLE,
                height: STIPPLE,
                layout,
                data,
            };
            ctx.state_mut().polygon_stipple.set_bits(|i, j| image.bit(i, j));
        }
        Ok(())
    });
}

/// # Safety
/// `mask` must be null or point to room for a 32 × 32 bitmap laid out as the
/// pack modes say.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    command_immediate("glGetPolygonStipple", |ctx| {
        if mask.is_null() {
            return Ok(());
        }
        let layout = ctx.state().pixel.pack;
        let len = byte_len(&layout, STIPPLE, STIPPLE);
        // SAFETY: glGetPolygonStipple writes the 32 rows the pack modes
        // describe, `len` bytes at `mask` (checked non-null); bytes between
        // the pattern's bits keep their values, so they are read first.
        let out = unsafe { std::slice::from_raw_parts_mut(mask, len) };
        let stipple = ctx.state().polygon_stipple;
        pack_bits(&layout, STIPPLE, STIPPLE, out, |i, j| stipple.bit(i, j));
        Ok(())
    });
}
