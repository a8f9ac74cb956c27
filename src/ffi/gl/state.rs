//! Entry points that set rasterization and per-fragment state: enables,
//! viewport, depth, colour mask and buffers, polygon state and offset,
//! user clip planes, hints and pixel storage.

use glam::Vec4;

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{array, command, command_immediate, write_array};
use crate::gl::clip_plane::plane_index;
use crate::gl::error::check_value;
use crate::gl::{GlError, enable};

#[unsafe(no_mangle)]
pub extern "C" fn glEnable(cap: GLenum) {
    command("glEnable", move |ctx| enable::set(ctx, cap, true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glDisable(cap: GLenum) {
    command("glDisable", move |ctx| enable::set(ctx, cap, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    command("glViewport", move |ctx| {
        ctx.update(|s| &mut s.viewport, |v| v.set(x, y, width, height))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glDepthRange(near_val: GLclampd, far_val: GLclampd) {
    command("glDepthRange", move |ctx| {
        ctx.update(
            |s| &mut s.viewport,
            |v| {
                v.set_depth_range(near_val, far_val);
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    command("glScissor", move |ctx| {
        check_value(width >= 0 && height >= 0)?;
        ctx.update(
            |s| &mut s.scissor,
            |s| {
                (s.x, s.y, s.width, s.height) = (x, y, width, height);
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glDepthFunc(func: GLenum) {
    command("glDepthFunc", move |ctx| {
        ctx.update(|s| &mut s.depth, |d| d.set_func(func))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    command("glDepthMask", move |ctx| {
        ctx.update(
            |s| &mut s.depth.write_mask,
            |m| {
                *m = flag != GL_FALSE;
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    command("glColorMask", move |ctx| {
        ctx.update(
            |s| &mut s.color.write_mask,
            |m| {
                *m = [red, green, blue, alpha].map(|b| b != GL_FALSE);
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    command("glClearColor", move |ctx| {
        ctx.update(
            |s| &mut s.color,
            |c| {
                c.set_clear(Vec4::new(red, green, blue, alpha));
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    command("glClearDepth", move |ctx| {
        ctx.update(
            |s| &mut s.depth,
            |d| {
                d.set_clear(depth);
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearStencil(s: GLint) {
    command("glClearStencil", move |ctx| {
        ctx.underived_mut().stencil_clear = s;
        Ok(())
    });
}

/// Colour-index mode does not exist in softgl's RGBA contexts.
#[unsafe(no_mangle)]
pub extern "C" fn glClearIndex(c: GLfloat) {
    let _ = c;
    command("glClearIndex", move |_| Ok(()));
}

/// The colour-index write mask: softgl's visuals are all RGBA, so there is
/// no index buffer for it to mask (as `glClearIndex` and `glIndex*`, it is
/// accepted and changes nothing).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexMask(mask: GLuint) {
    let _ = mask;
    command("glIndexMask", move |_| Ok(()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    command("glClearAccum", move |ctx| {
        ctx.underived_mut().accum.set_clear([red, green, blue, alpha]);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    command("glAccum", move |ctx| crate::gl::accum::accum(ctx, op, value));
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    command("glDrawBuffer", move |ctx| {
        let double = ctx.framebuffer().config.double_buffered;
        ctx.update(|s| &mut s.color, |c| c.set_draw_buffer(mode, double))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    command("glReadBuffer", move |ctx| {
        let double = ctx.framebuffer().config.double_buffered;
        ctx.underived_mut().color.set_read_buffer(mode, double)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glShadeModel(mode: GLenum) {
    command("glShadeModel", move |ctx| {
        let flat = match mode {
            GL_FLAT => true,
            GL_SMOOTH => false,
            _ => return Err(GlError::InvalidEnum),
        };
        ctx.update(
            |s| &mut s.lighting.flat,
            |f| {
                *f = flat;
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glFrontFace(mode: GLenum) {
    command("glFrontFace", move |ctx| {
        ctx.update(|s| &mut s.polygon, |p| p.set_front_face(mode))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glCullFace(mode: GLenum) {
    command("glCullFace", move |ctx| {
        ctx.update(|s| &mut s.polygon, |p| p.set_cull_face(mode))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    command("glPolygonMode", move |ctx| {
        ctx.update(|s| &mut s.polygon, |p| p.set_polygon_mode(face, mode))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointSize(size: GLfloat) {
    command("glPointSize", move |ctx| {
        ctx.update(|s| &mut s.polygon, |p| p.set_point_size(size))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLineWidth(width: GLfloat) {
    command("glLineWidth", move |ctx| {
        ctx.update(|s| &mut s.polygon, |p| p.set_line_width(width))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    command("glLineStipple", move |ctx| {
        ctx.update(
            |s| &mut s.polygon,
            |p| {
                p.set_line_stipple(factor, pattern);
                Ok(())
            },
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    command("glHint", move |ctx| ctx.underived_mut().hints.set(target, mode));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    command_immediate("glPixelStorei", |ctx| ctx.underived_mut().pixel.set(pname, param));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    // Rounded to the nearest integer, as Mesa does.
    let v = if param.is_finite() { param.round() as GLint } else { -1 };
    command_immediate("glPixelStoref", |ctx| ctx.underived_mut().pixel.set(pname, v));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    command("glPolygonOffset", move |ctx| {
        ctx.update(
            |s| &mut s.polygon.offset,
            |o| {
                (o.factor, o.units) = (factor, units);
                Ok(())
            },
        )
    });
}

/// # Safety
/// `equation` must be null or point to 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    // SAFETY: glClipPlane reads four doubles; null is checked.
    let eq = unsafe { array::<GLdouble, 4>(equation) };
    command("glClipPlane", move |ctx| {
        plane_index(plane)?;
        let eq = eq.ok_or(GlError::InvalidValue)?;
        // Transformed by the modelview current when it executes (also
        // from a display list).
        let mv = *ctx.state().matrices.modelview.top();
        ctx.state_mut().clip_planes.set(plane, eq, &mv)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    command_immediate("glGetClipPlane", |ctx| {
        let eq = ctx.state().clip_planes.get(plane)?;
        write_doubles(equation, &eq)
    });
}

/// Writes a query's doubles; `GL_INVALID_VALUE` for a null pointer.
fn write_doubles(p: *mut GLdouble, values: &[f64]) -> crate::gl::GlResult {
    // SAFETY: the caller of the query provides room for its values (the GL
    // API); null is checked.
    if unsafe { write_array(p, values) } {
        Ok(())
    } else {
        Err(GlError::InvalidValue)
    }
}
