//! Entry points of texture coordinate generation (OpenGL 1.5 §2.11.4):
//! `glTexGen{ifd}{v}` and `glGetTexGen{ifd}v`.

use crate::abi::types::*;
use crate::ffi::boundary::{array, command, query, write_array};
use crate::gl::GlError;
use crate::gl::texgen::param_len;

/// `values` is `None` for a null pointer.
fn tex_gen(name: &'static str, coord: GLenum, pname: GLenum, values: Option<Vec<f64>>) {
    command(name, move |ctx| {
        param_len(pname).ok_or(GlError::InvalidEnum)?;
        let v = values.as_deref().ok_or(GlError::InvalidValue)?;
        let modelview = *ctx.state().matrices.modelview.top();
        let s = ctx.state_mut();
        s.texgen[s.texture.active_unit].set(coord, pname, v, &modelview)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    tex_gen("glTexGeni", coord, pname, Some(vec![f64::from(param), 0.0, 0.0, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    tex_gen("glTexGenf", coord, pname, Some(vec![f64::from(param), 0.0, 0.0, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    tex_gen("glTexGend", coord, pname, Some(vec![param, 0.0, 0.0, 0.0]));
}

/// Reads as many values as `pname` takes from `p` (none for a name
/// `glTexGen` does not know, whose error the command raises).
///
/// # Safety
/// `p` must be null or point to that many values.
unsafe fn read<T: Copy>(pname: GLenum, p: *const T, to_f64: fn(T) -> f64) -> Option<Vec<f64>> {
    match param_len(pname) {
        // SAFETY: the caller guarantees 4 values for a plane; null is checked.
        Some(4) => unsafe { array::<T, 4>(p) }.map(|a| a.map(to_f64).to_vec()),
        // SAFETY: as above, one value for the mode.
        Some(_) => unsafe { array::<T, 1>(p) }.map(|a| vec![to_f64(a[0])]),
        None => Some(Vec::new()),
    }
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (4 for a plane, else 1).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: as this function's contract says.
    let v = unsafe { read(pname, params, f64::from) };
    tex_gen("glTexGeniv", coord, pname, v);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (4 for a plane, else 1).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: as this function's contract says.
    let v = unsafe { read(pname, params, f64::from) };
    tex_gen("glTexGenfv", coord, pname, v);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (4 for a plane, else 1).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    // SAFETY: as this function's contract says.
    let v = unsafe { read(pname, params, |d| d) };
    tex_gen("glTexGendv", coord, pname, v);
}

/// `glGetTexGen*v`: the values converted by `convert` written to `params`.
fn get_tex_gen<T: Copy>(name: &'static str, coord: GLenum, pname: GLenum, params: *mut T, convert: fn(f64) -> T) {
    query(name, (), |ctx| {
        let s = ctx.state();
        let (v, _) = s.texgen[s.texture.active_unit].get(coord, pname)?;
        let out: Vec<T> = v.into_iter().map(convert).collect();
        // SAFETY: `params` has room for the values of `pname`, as the C API
        // requires of the caller; null is checked.
        if unsafe { write_array(params, &out) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    // Planes convert to integers by truncation, as Mesa converts them.
    get_tex_gen("glGetTexGeniv", coord, pname, params, |v| v as GLint);
}

/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    get_tex_gen("glGetTexGenfv", coord, pname, params, |v| v as GLfloat);
}

/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    get_tex_gen("glGetTexGendv", coord, pname, params, |v| v);
}
