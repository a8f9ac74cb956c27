//! Entry points of texturing (OpenGL 1.5 §3.8): texture objects, images,
//! parameters and the texture environment.

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{array, command, command_immediate, query, with_current, write_array};
use crate::gl::GlError;
use crate::gl::get::{Kind, Value};
use crate::gl::texture::commands::{self, ClientImage};
use crate::gl::texture::image::transfer;
use crate::gl::texture::{Target, env_param_len, param_len};

/// Integer colour components map [-1, 1] to the whole integer range.
fn int_to_unit(i: GLint) -> f32 {
    ((2.0 * f64::from(i) + 1.0) / 4294967295.0) as f32
}

fn is_color(pname: GLenum) -> bool {
    matches!(pname, GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_ENV_COLOR)
}

/// Queried as integers like colours (Mesa maps [0, 1] to the whole range).
fn is_normalized(pname: GLenum) -> bool {
    is_color(pname) || pname == GL_TEXTURE_PRIORITY
}

/// Reads `n` values of a parameter array; `None` for a null pointer.
///
/// # Safety
/// `p` must be null or point to `n` readable values (1 or 4).
unsafe fn values<T: Copy>(p: *const T, n: usize) -> Option<Vec<T>> {
    // SAFETY: the caller guarantees `n` readable values; null is checked.
    unsafe {
        if n == 4 {
            array::<T, 4>(p).map(|a| a.to_vec())
        } else {
            array::<T, 1>(p).map(|a| a.to_vec())
        }
    }
}

/// Reads a client image at call time with the current unpack modes.
fn client_image(
    name: &'static str,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) -> ClientImage {
    let modes = with_current(name, None, |os| Some(os.gl.state().pixel.unpack));
    let Some(modes) = modes else {
        return Err(GlError::InvalidOperation);
    };
    let t = transfer(width.max(0), height.max(0), format, ty, &modes)?;
    if pixels.is_null() || t.total == 0 {
        return Ok((t, None));
    }
    // SAFETY: the GL API requires `pixels` to hold the image as the unpack
    // modes lay it out, which is `t.total` bytes; it is copied at once.
    let bytes = unsafe { std::slice::from_raw_parts(pixels.cast::<u8>(), t.total) }.to_vec();
    Ok((t, Some(bytes)))
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    command_immediate("glGenTextures", |ctx| {
        let n = usize::try_from(n).map_err(|_| GlError::InvalidValue)?;
        if n == 0 || textures.is_null() {
            return Ok(());
        }
        let names = ctx.state_mut().texture.gen_names(n);
        // SAFETY: the caller provides room for `n` names (names.len() ≤ n).
        unsafe { write_array(textures, &names) };
        Ok(())
    });
}

/// Reads `n` names from a C array (null: none).
///
/// # Safety
/// `p` must be null or point to `n` readable values.
unsafe fn names<T: Copy>(n: usize, p: *const T) -> Vec<T> {
    if p.is_null() {
        return Vec::new();
    }
    // SAFETY: the caller guarantees `n` readable values.
    unsafe { std::slice::from_raw_parts(p, n) }.to_vec()
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    command_immediate("glDeleteTextures", |ctx| {
        let n = usize::try_from(n).map_err(|_| GlError::InvalidValue)?;
        // SAFETY: the GL API requires `n` names at `textures`.
        let list = unsafe { names(n, textures) };
        ctx.state_mut().texture.delete(&list);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    command("glBindTexture", move |ctx| {
        let t = Target::of(target).ok_or(GlError::InvalidEnum)?;
        ctx.state_mut().texture.bind(t, texture)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    query("glIsTexture", GL_FALSE as GLboolean, |ctx| {
        Ok(GLboolean::from(ctx.state().texture.is_texture(texture)))
    })
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    let Ok(count) = usize::try_from(n) else {
        command("glPrioritizeTextures", |_| Err(GlError::InvalidValue));
        return;
    };
    // SAFETY: the GL API requires `n` names and `n` priorities.
    let (list, prio) = unsafe { (names(count, textures), names(count, priorities)) };
    command("glPrioritizeTextures", move |ctx| {
        ctx.state_mut().texture.prioritize(&list, &prio);
        Ok(())
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    query("glAreTexturesResident", GL_FALSE as GLboolean, |ctx| {
        let n = usize::try_from(n).map_err(|_| GlError::InvalidValue)?;
        // SAFETY: the GL API requires `n` names at `textures`.
        let list = unsafe { names(n, textures) };
        // Names from glGenTextures count, bound or not (as in Mesa).
        let t = &ctx.state().texture;
        if list.iter().any(|&n| !t.is_texture(n) && !t.reserved.contains(&n)) {
            return Err(GlError::InvalidValue);
        }
        // Every texture is resident: `residences` is left alone.
        let _ = residences;
        Ok(GL_TRUE as GLboolean)
    })
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let image = client_image("glTexImage2D", width, height, format, type_, pixels);
    let size = [width, height, 1];
    command("glTexImage2D", move |ctx| {
        commands::tex_image(ctx, 2, target, level, internalFormat, size, border, 0, &image)
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let image = client_image("glTexSubImage2D", width, height, format, type_, pixels);
    command("glTexSubImage2D", move |ctx| {
        let size = [width, height, 1];
        commands::tex_sub_image(ctx, 2, target, level, [xoffset, yoffset, 0], size, 0, &image)
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    command_immediate("glGetTexImage", |ctx| {
        // A 3D level is packed as one image of its slices.
        let [w, h, d] = commands::level_size(ctx, target, level);
        let modes = ctx.state().pixel.pack;
        let t = transfer(w, h * d, format, type_, &modes)?;
        t.check_pack()?;
        if t.total == 0 || pixels.is_null() {
            return commands::get_tex_image(ctx, target, level, &t, &mut []);
        }
        // SAFETY: the GL API requires `pixels` to have room for the level as
        // the pack modes lay it out, which is `t.total` bytes.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), t.total) };
        commands::get_tex_image(ctx, target, level, &t, out)
    });
}

fn tex_parameter(name: &'static str, target: GLenum, pname: GLenum, v: Option<Vec<f32>>) {
    command(name, move |ctx| {
        let v = v.as_deref().ok_or(GlError::InvalidValue)?;
        if v.is_empty() {
            return Err(GlError::InvalidEnum);
        }
        commands::tex_parameter(ctx, target, pname, v)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    let v = (param_len(pname) == Some(1)).then(|| vec![param]);
    tex_parameter("glTexParameterf", target, pname, Some(v.unwrap_or_default()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    let v = (param_len(pname) == Some(1)).then(|| vec![param as f32]);
    tex_parameter("glTexParameteri", target, pname, Some(v.unwrap_or_default()));
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    let v = match param_len(pname) {
        // SAFETY: reads as many floats as pname takes; null is checked.
        Some(n) => unsafe { values(params, n) },
        None => Some(Vec::new()),
    };
    tex_parameter("glTexParameterfv", target, pname, v);
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    let v = match param_len(pname) {
        // SAFETY: reads as many ints as pname takes; null is checked.
        Some(n) => unsafe { values(params, n) }.map(|v| {
            v.iter()
                .map(|&i| if is_color(pname) { int_to_unit(i) } else { i as f32 })
                .collect()
        }),
        None => Some(Vec::new()),
    };
    tex_parameter("glTexParameteriv", target, pname, v);
}

/// Writes queried values as floats.
fn write_floats(params: *mut GLfloat, v: &[f32]) -> crate::gl::GlResult {
    // SAFETY: the caller provides room for as many values as the pname
    // returns (per the GL API); null is checked.
    if unsafe { write_array(params, v) } {
        Ok(())
    } else {
        Err(GlError::InvalidValue)
    }
}

/// Writes queried values as integers: enums exactly, colours scaled to
/// the integer range, other values rounded (Mesa's conversions).
fn write_ints(params: *mut GLint, pname: GLenum, v: &[f32], is_enum: bool) -> crate::gl::GlResult {
    let kind = if is_enum {
        Kind::Enum
    } else if is_normalized(pname) {
        Kind::Normalized
    } else {
        Kind::Float
    };
    let mut val = Value {
        kind,
        len: v.len(),
        v: [0.0; 16],
    };
    for (d, s) in val.v.iter_mut().zip(v) {
        *d = f64::from(*s);
    }
    // SAFETY: as in write_floats.
    if unsafe { write_array(params, &val.as_ints()) } {
        Ok(())
    } else {
        Err(GlError::InvalidValue)
    }
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    command_immediate("glGetTexParameterfv", |ctx| {
        let (v, _) = commands::get_tex_parameter(ctx, target, pname)?;
        write_floats(params, &v)
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    command_immediate("glGetTexParameteriv", |ctx| {
        let (v, is_enum) = commands::get_tex_parameter(ctx, target, pname)?;
        write_ints(params, pname, &v, is_enum)
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
    command_immediate("glGetTexLevelParameteriv", |ctx| {
        let v = commands::get_tex_level_parameter(ctx, target, level, pname)?;
        // SAFETY: one value is written; null is checked.
        if unsafe { write_array(params, &[v]) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
    command_immediate("glGetTexLevelParameterfv", |ctx| {
        let v = commands::get_tex_level_parameter(ctx, target, level, pname)?;
        write_floats(params, &[v as f32])
    });
}

fn tex_env(name: &'static str, target: GLenum, pname: GLenum, v: Option<Vec<f32>>) {
    command(name, move |ctx| {
        let v = v.as_deref().ok_or(GlError::InvalidValue)?;
        if v.is_empty() {
            return Err(GlError::InvalidEnum);
        }
        ctx.state_mut().texture.set_env(target, pname, v)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    let v = (env_param_len(pname) == Some(1)).then(|| vec![param]);
    tex_env("glTexEnvf", target, pname, Some(v.unwrap_or_default()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    let v = (env_param_len(pname) == Some(1)).then(|| vec![param as f32]);
    tex_env("glTexEnvi", target, pname, Some(v.unwrap_or_default()));
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    let v = match env_param_len(pname) {
        // SAFETY: reads as many floats as pname takes; null is checked.
        Some(n) => unsafe { values(params, n) },
        None => Some(Vec::new()),
    };
    tex_env("glTexEnvfv", target, pname, v);
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    let v = match env_param_len(pname) {
        // SAFETY: reads as many ints as pname takes; null is checked.
        Some(n) => unsafe { values(params, n) }.map(|v| {
            v.iter()
                .map(|&i| if is_color(pname) { int_to_unit(i) } else { i as f32 })
                .collect()
        }),
        None => Some(Vec::new()),
    };
    tex_env("glTexEnviv", target, pname, v);
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    command_immediate("glGetTexEnvfv", |ctx| {
        let (v, _) = ctx.state().texture.get_env(target, pname)?;
        write_floats(params, &v)
    });
}

/// # Safety
/// Pointer arguments must be null or valid as the GL API describes them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    command_immediate("glGetTexEnviv", |ctx| {
        let (v, is_enum) = ctx.state().texture.get_env(target, pname)?;
        write_ints(params, pname, &v, is_enum)
    });
}
