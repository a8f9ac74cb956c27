//! Entry points of the alpha test, blending and fog (OpenGL 1.5 §4.1.4,
//! §4.1.8, §3.10).

use glam::Vec4;

use crate::abi::types::*;
use crate::ffi::boundary::{array, command};
use crate::gl::GlError;
use crate::gl::fragment_ops::fog_param_len;

#[unsafe(no_mangle)]
pub extern "C" fn glAlphaFunc(func: GLenum, ref_: GLclampf) {
    command("glAlphaFunc", move |ctx| ctx.state_mut().alpha_test.set(func, ref_));
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    command("glBlendFunc", move |ctx| {
        ctx.state_mut().blend.set_func(sfactor, dfactor)
    });
}

pub(crate) fn blend_func_separate(
    name: &'static str,
    src_rgb: GLenum,
    dst_rgb: GLenum,
    src_alpha: GLenum,
    dst_alpha: GLenum,
) {
    command(name, move |ctx| {
        ctx.state_mut()
            .blend
            .set_func_separate(src_rgb, dst_rgb, src_alpha, dst_alpha)
    });
}

pub(crate) fn blend_equation(name: &'static str, mode: GLenum) {
    command(name, move |ctx| ctx.state_mut().blend.set_equation(mode));
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    blend_equation("glBlendEquation", mode);
}

pub(crate) fn blend_color(name: &'static str, c: Vec4) {
    command(name, move |ctx| {
        ctx.state_mut().blend.set_color(c);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    blend_color("glBlendColor", Vec4::new(red, green, blue, alpha));
}

/// `values` is `None` for a null pointer.
fn fog(name: &'static str, pname: GLenum, values: Option<Vec<f32>>, scalar: bool) {
    command(name, move |ctx| {
        fog_param_len(pname).ok_or(GlError::InvalidEnum)?;
        let v = values.as_deref().ok_or(GlError::InvalidValue)?;
        ctx.state_mut().fog.set(pname, v, scalar)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    fog("glFogf", pname, Some(vec![param; 4]), true);
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    fog("glFogi", pname, Some(vec![param as GLfloat; 4]), true);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (4 for `GL_FOG_COLOR`, else 1).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    let v = match fog_param_len(pname) {
        // SAFETY: glFogfv reads as many floats as pname takes; null is checked.
        Some(4) => unsafe { array::<GLfloat, 4>(params) }.map(|a| a.to_vec()),
        Some(_) => unsafe { array::<GLfloat, 1>(params) }.map(|a| a.to_vec()),
        None => Some(Vec::new()),
    };
    fog("glFogfv", pname, v, false);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (4 for `GL_FOG_COLOR`, else 1).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    let v = match fog_param_len(pname) {
        // SAFETY: glFogiv reads as many ints as pname takes; null is checked.
        // The colour maps the integer range to [-1, 1].
        Some(4) => unsafe { array::<GLint, 4>(params) }
            .map(|a| a.map(|i| ((2.0 * f64::from(i) + 1.0) / 4294967295.0) as f32).to_vec()),
        Some(_) => unsafe { array::<GLint, 1>(params) }.map(|a| vec![a[0] as f32]),
        None => Some(Vec::new()),
    };
    fog("glFogiv", pname, v, false);
}
