//! Lighting entry points (OpenGL 1.5 §2.14): lights, the light model,
//! materials and colour material, and their queries.

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{array, command, command_anywhere, command_immediate, write_array};
use crate::gl::get::{Kind, Value};
use crate::gl::lighting::{is_color_param, light_index, light_param_count};
use crate::gl::{GlError, GlResult};

/// Integer light and material colours map from the integer range to [-1, 1].
fn from_ints(pname: GLenum, v: &[GLint]) -> Vec<f32> {
    if is_color_param(pname) {
        v.iter()
            .map(|&i| ((2.0 * f64::from(i) + 1.0) / 4294967295.0) as f32)
            .collect()
    } else {
        v.iter().map(|&i| i as f32).collect()
    }
}

fn light(name: &'static str, light: GLenum, pname: GLenum, values: Option<Vec<f32>>) {
    command(name, move |ctx| {
        light_index(light)?;
        light_param_count(pname)?;
        let v = values.as_deref().ok_or(GlError::InvalidValue)?;
        let mv = *ctx.state().matrices.modelview.top();
        ctx.update(|s| &mut s.lighting, |l| l.set_light(light, pname, v, &mv))
    });
}

/// The scalar forms only take scalar parameters.
fn scalar_light_param(pname: GLenum) -> GlResult {
    if light_param_count(pname)? == 1 {
        Ok(())
    } else {
        Err(GlError::InvalidEnum)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightf(light_: GLenum, pname: GLenum, param: GLfloat) {
    if scalar_light_param(pname).is_err() && light_index(light_).is_ok() {
        return command("glLightf", move |_| Err(GlError::InvalidEnum));
    }
    light("glLightf", light_, pname, Some(vec![param]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glLighti(light_: GLenum, pname: GLenum, param: GLint) {
    glLightf(light_, pname, param as GLfloat);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (up to 4).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightfv(light_: GLenum, pname: GLenum, params: *const GLfloat) {
    let v: Option<Vec<f32>> = match light_param_count(pname) {
        // SAFETY: glLightfv reads as many floats as pname takes; null is checked.
        Ok(4) => unsafe { array::<GLfloat, 4>(params) }.map(|a| a.to_vec()),
        Ok(3) => unsafe { array::<GLfloat, 3>(params) }.map(|a| a.to_vec()),
        Ok(_) => unsafe { array::<GLfloat, 1>(params) }.map(|a| a.to_vec()),
        Err(_) => Some(Vec::new()),
    };
    light("glLightfv", light_, pname, v);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (up to 4).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightiv(light_: GLenum, pname: GLenum, params: *const GLint) {
    let v: Option<Vec<GLint>> = match light_param_count(pname) {
        // SAFETY: glLightiv reads as many ints as pname takes; null is checked.
        Ok(4) => unsafe { array::<GLint, 4>(params) }.map(|a| a.to_vec()),
        Ok(3) => unsafe { array::<GLint, 3>(params) }.map(|a| a.to_vec()),
        Ok(_) => unsafe { array::<GLint, 1>(params) }.map(|a| a.to_vec()),
        Err(_) => Some(Vec::new()),
    };
    let f = v.map(|v| from_ints(pname, &v));
    light("glLightiv", light_, pname, f);
}

fn light_model(name: &'static str, pname: GLenum, values: Option<Vec<f32>>) {
    command(name, move |ctx| {
        let v = values.as_deref().ok_or(GlError::InvalidValue)?;
        ctx.update(|s| &mut s.lighting, |l| l.set_light_model(pname, v))
    });
}

fn light_model_count(pname: GLenum) -> usize {
    if pname == GL_LIGHT_MODEL_AMBIENT { 4 } else { 1 }
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    if pname == GL_LIGHT_MODEL_AMBIENT {
        return command("glLightModelf", move |_| Err(GlError::InvalidEnum));
    }
    light_model("glLightModelf", pname, Some(vec![param]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    glLightModelf(pname, param as GLfloat);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (up to 4).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    let v = if light_model_count(pname) == 4 {
        // SAFETY: the ambient colour is four floats; null is checked.
        unsafe { array::<GLfloat, 4>(params) }.map(|a| a.to_vec())
    } else {
        // SAFETY: other parameters are one float; null is checked.
        unsafe { array::<GLfloat, 1>(params) }.map(|a| a.to_vec())
    };
    light_model("glLightModelfv", pname, v);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (up to 4).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    let v = if light_model_count(pname) == 4 {
        // SAFETY: the ambient colour is four ints; null is checked.
        unsafe { array::<GLint, 4>(params) }.map(|a| a.to_vec())
    } else {
        // SAFETY: other parameters are one int; null is checked.
        unsafe { array::<GLint, 1>(params) }.map(|a| a.to_vec())
    };
    let f = v.map(|v| from_ints(pname, &v));
    light_model("glLightModeliv", pname, f);
}

/// How many values `glMaterial*v` reads: none for a name it does not know
/// (the call fails with GL_INVALID_ENUM before it reads anything).
fn material_count(pname: GLenum) -> usize {
    match pname {
        GL_SHININESS => 1,
        GL_COLOR_INDEXES => 3,
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => 4,
        _ => 0,
    }
}

fn material(name: &'static str, face: GLenum, pname: GLenum, values: Option<Vec<f32>>) {
    // Allowed between glBegin and glEnd.
    command_anywhere(name, move |ctx| {
        let v = values.as_deref().ok_or(GlError::InvalidValue)?;
        ctx.materials_mut().set_material(face, pname, v)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    if pname != GL_SHININESS {
        return command_anywhere("glMaterialf", move |_| Err(GlError::InvalidEnum));
    }
    material("glMaterialf", face, pname, Some(vec![param]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    glMaterialf(face, pname, param as GLfloat);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (up to 4).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    let v = match material_count(pname) {
        // SAFETY: glMaterialfv reads as many floats as pname takes; null is checked.
        4 => unsafe { array::<GLfloat, 4>(params) }.map(|a| a.to_vec()),
        3 => unsafe { array::<GLfloat, 3>(params) }.map(|a| a.to_vec()),
        1 => unsafe { array::<GLfloat, 1>(params) }.map(|a| a.to_vec()),
        _ => Some(Vec::new()),
    };
    material("glMaterialfv", face, pname, v);
}

/// # Safety
/// `params` must be null or point to as many values as `pname` takes (up to 4).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    let v = match material_count(pname) {
        // SAFETY: glMaterialiv reads as many ints as pname takes; null is checked.
        4 => unsafe { array::<GLint, 4>(params) }.map(|a| a.to_vec()),
        3 => unsafe { array::<GLint, 3>(params) }.map(|a| a.to_vec()),
        1 => unsafe { array::<GLint, 1>(params) }.map(|a| a.to_vec()),
        _ => Some(Vec::new()),
    };
    let f = v.map(|v| from_ints(pname, &v));
    material("glMaterialiv", face, pname, f);
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    command("glColorMaterial", move |ctx| {
        ctx.materials_mut().set_color_material(face, mode)?;
        // The tracked properties take the current colour at once.
        let c = ctx.current.color;
        ctx.set_color(c);
        Ok(())
    });
}

/// Writes light/material values as floats or, for the `iv` queries, as
/// integers with Mesa's conversions (colours scaled, the rest truncated or
/// rounded).
fn write_floats(
    name: &'static str,
    params: *mut GLfloat,
    get: impl FnOnce(&mut crate::gl::Context) -> GlResult<Vec<f32>>,
) {
    command_immediate(name, |ctx| {
        let v = get(ctx)?;
        // SAFETY: the query writes as many floats as its pname returns (the
        // caller provides room, per the GL API); null is checked.
        if unsafe { write_array(params, &v) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

fn write_ints(
    name: &'static str,
    params: *mut GLint,
    round: bool,
    get: impl FnOnce(&mut crate::gl::Context) -> GlResult<(GLenum, Vec<f32>)>,
) {
    command_immediate(name, |ctx| {
        let (pname, v) = get(ctx)?;
        let kind = if is_color_param(pname) {
            Kind::Normalized
        } else {
            Kind::Float
        };
        let ints: Vec<GLint> = if kind == Kind::Float && !round {
            v.iter().map(|&f| f as GLint).collect()
        } else {
            let mut val = Value {
                kind,
                len: v.len(),
                v: [0.0; 16],
            };
            for (d, s) in val.v.iter_mut().zip(&v) {
                *d = f64::from(*s);
            }
            val.as_ints()
        };
        // SAFETY: as in write_floats.
        if unsafe { write_array(params, &ints) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetLightfv(light_: GLenum, pname: GLenum, params: *mut GLfloat) {
    write_floats("glGetLightfv", params, |ctx| {
        ctx.state().lighting.get_light(light_, pname)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetLightiv(light_: GLenum, pname: GLenum, params: *mut GLint) {
    write_ints("glGetLightiv", params, false, |ctx| {
        Ok((pname, ctx.state().lighting.get_light(light_, pname)?))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    write_floats("glGetMaterialfv", params, |ctx| {
        ctx.state().lighting.get_material(face, pname)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    write_ints("glGetMaterialiv", params, true, |ctx| {
        Ok((pname, ctx.state().lighting.get_material(face, pname)?))
    });
}
