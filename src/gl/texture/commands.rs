//! The texture commands on a context: argument checks in the order and
//! with the errors Mesa raises, then the state change.

use std::sync::Arc;

use super::image::{BaseFormat, TexImage, Transfer};
use super::{MAX_LEVELS, MAX_TEXTURE_SIZE, TextureObject};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::gl::context::Context;
use crate::gl::error::{GlError, GlResult, check_value};

/// Client pixel data read at call time (display lists keep a copy, as GL
/// unpacks when a command is compiled): its layout, and the bytes (`None`
/// for a null pointer), or the format/type error.
pub type ClientImage = GlResult<(Transfer, Option<Vec<u8>>)>;

/// Targets softgl accepts but has no textures for yet.
fn unimplemented_target(target: GLenum) -> Option<&'static str> {
    match target {
        GL_TEXTURE_1D | GL_PROXY_TEXTURE_1D => Some("one-dimensional textures"),
        GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D => Some("three-dimensional textures"),
        GL_TEXTURE_CUBE_MAP
        | GL_PROXY_TEXTURE_CUBE_MAP
        | GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => Some("cube map textures"),
        _ => None,
    }
}

/// `target` names the 2D texture (for parameters): else reports or errs.
fn check_2d(ctx: &mut Context, target: GLenum) -> GlResult<bool> {
    if target == GL_TEXTURE_2D {
        return Ok(true);
    }
    if let Some(what) = unimplemented_target(target) {
        ctx.report_unimplemented(what);
        return Ok(false);
    }
    Err(GlError::InvalidEnum)
}

fn check_level(level: i32) -> GlResult<usize> {
    check_value((0..MAX_LEVELS as i32).contains(&level))?;
    Ok(level as usize)
}

/// `glTexImage2D`.
#[allow(clippy::too_many_arguments)]
pub fn tex_image_2d(
    ctx: &mut Context,
    target: GLenum,
    level: i32,
    internal: i32,
    width: i32,
    height: i32,
    border: i32,
    image: &ClientImage,
) -> GlResult {
    let proxy = match target {
        GL_TEXTURE_2D => false,
        GL_PROXY_TEXTURE_2D => true,
        _ => {
            if let Some(what) = unimplemented_target(target) {
                ctx.report_unimplemented(what);
                return Ok(());
            }
            return Err(GlError::InvalidEnum);
        }
    };
    let level = check_level(level)?;
    check_value(border == 0 || border == 1)?;
    check_value(width >= 2 * border && height >= 2 * border)?;
    let max = (MAX_TEXTURE_SIZE >> level) as i64;
    let too_big = i64::from(width - 2 * border) > max || i64::from(height - 2 * border) > max;
    if too_big && !proxy {
        return Err(GlError::InvalidValue);
    }
    let base = BaseFormat::of_internal(internal).ok_or(GlError::InvalidValue)?;
    let (transfer, data) = image.as_ref().map_err(|e| *e)?;
    if transfer.is_depth() != (base == BaseFormat::Depth) {
        return Err(GlError::InvalidOperation);
    }
    let (w, h) = ((width - 2 * border) as usize, (height - 2 * border) as usize);
    if proxy {
        // The proxy records the level's parameters, all zero when the
        // texture could not be made; it holds no texels.
        let img = (!too_big).then(|| TexImage {
            width: w,
            height: h,
            internal_format: internal,
            base,
            border,
            texels: Arc::new(Vec::new()),
        });
        ctx.state_mut().texture.proxy_2d.set_level(level, img);
        return Ok(());
    }
    let mut full = TexImage::filled(width as usize, height as usize, internal, base, border, [0, 0, 0, 255])?;
    if let Some(bytes) = data {
        let ops = crate::gl::pixels::rect::transfer_ops(ctx);
        transfer.unpack_with(Some(&ops), bytes, base, &mut full, 0, 0);
    }
    let img = if border == 0 {
        full
    } else {
        // Mesa's drivers strip the border and sample the interior alone.
        let mut inner = TexImage::filled(w, h, internal, base, border, [0; 4])?;
        let texels = Arc::make_mut(&mut inner.texels);
        for y in 0..h {
            let from = (y + 1) * full.width + 1;
            texels[y * w..(y + 1) * w].copy_from_slice(&full.texels[from..from + w]);
        }
        inner
    };
    let t = ctx.state_mut().texture.bound_mut();
    t.set_level(level, Some(img));
    generate_if_asked(t, level)
}

fn generate_if_asked(t: &mut TextureObject, level: usize) -> GlResult {
    if t.params.generate_mipmap && level as i32 == t.params.base_level {
        t.generate_mipmaps(level)?;
    }
    Ok(())
}

/// `glTexSubImage2D`.
#[allow(clippy::too_many_arguments)]
pub fn tex_sub_image_2d(
    ctx: &mut Context,
    target: GLenum,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    width: i32,
    height: i32,
    image: &ClientImage,
) -> GlResult {
    if !check_2d(ctx, target)? {
        return Ok(());
    }
    let level = check_level(level)?;
    check_value(width >= 0 && height >= 0)?;
    let (transfer, data) = image.as_ref().map_err(|e| *e)?;
    let t = ctx.state().texture.bound();
    let img = t.level(level).ok_or(GlError::InvalidOperation)?;
    let b = i64::from(img.border);
    let (x, y) = (i64::from(xoffset), i64::from(yoffset));
    let fits = x >= -b
        && y >= -b
        && x + i64::from(width) <= img.width as i64 + b
        && y + i64::from(height) <= img.height as i64 + b;
    check_value(fits)?;
    if transfer.is_depth() != (img.base == BaseFormat::Depth) {
        return Err(GlError::InvalidOperation);
    }
    let Some(bytes) = data else { return Ok(()) };
    let ops = crate::gl::pixels::rect::transfer_ops(ctx);
    let t = ctx.state_mut().texture.bound_mut();
    let Some(img) = t.levels.get_mut(level).and_then(Option::as_mut) else {
        return Ok(());
    };
    let base = img.base;
    transfer.unpack_with(Some(&ops), bytes, base, img, x, y);
    generate_if_asked(t, level)
}

/// `glTexParameter*`.
pub fn tex_parameter(ctx: &mut Context, target: GLenum, pname: GLenum, v: &[f32]) -> GlResult {
    if !check_2d(ctx, target)? {
        return Ok(());
    }
    super::param_len(pname).ok_or(GlError::InvalidEnum)?;
    // Validated on a copy, so a bad value changes nothing.
    let mut p = ctx.state().texture.bound().params;
    p.set(pname, v)?;
    if p != ctx.state().texture.bound().params {
        ctx.state_mut().texture.bound_mut().params = p;
    }
    Ok(())
}

/// `glGetTexParameter*`: the values and whether they are enums.
pub fn get_tex_parameter(ctx: &mut Context, target: GLenum, pname: GLenum) -> GlResult<(Vec<f32>, bool)> {
    if target != GL_TEXTURE_2D {
        return Err(GlError::InvalidEnum);
    }
    ctx.state().texture.bound().params.get(pname, true)
}

/// `glGetTexLevelParameter*` for the 2D texture and its proxy.
pub fn get_tex_level_parameter(ctx: &mut Context, target: GLenum, level: i32, pname: GLenum) -> GlResult<i32> {
    let t = &ctx.state().texture;
    let obj = match target {
        GL_TEXTURE_2D => &**t.bound(),
        GL_PROXY_TEXTURE_2D => &t.proxy_2d,
        _ => return Err(GlError::InvalidEnum),
    };
    let level = check_level(level)?;
    let img = obj.level(level);
    let sizes = img.map_or([0; 7], |i| i.base.sizes());
    let dim = |f: fn(&TexImage) -> usize| img.map_or(0, |i| (f(i) + 2 * i.border as usize) as i32);
    Ok(match pname {
        GL_TEXTURE_WIDTH => dim(|i| i.width),
        GL_TEXTURE_HEIGHT => dim(|i| i.height),
        GL_TEXTURE_DEPTH => i32::from(img.is_some()),
        // Mesa reports GL_RGBA for a level without an image.
        GL_TEXTURE_INTERNAL_FORMAT => img.map_or(GL_RGBA as i32, |i| i.internal_format),
        GL_TEXTURE_BORDER => img.map_or(0, |i| i.border),
        GL_TEXTURE_RED_SIZE => sizes[0],
        GL_TEXTURE_GREEN_SIZE => sizes[1],
        GL_TEXTURE_BLUE_SIZE => sizes[2],
        GL_TEXTURE_ALPHA_SIZE => sizes[3],
        GL_TEXTURE_LUMINANCE_SIZE => sizes[4],
        GL_TEXTURE_INTENSITY_SIZE => sizes[5],
        crate::abi::glext::GL_TEXTURE_DEPTH_SIZE => sizes[6],
        GL_TEXTURE_COMPRESSED => 0,
        _ => return Err(GlError::InvalidEnum),
    })
}

/// `glGetTexImage` into `out` (the pack layout's bytes).
pub fn get_tex_image(ctx: &mut Context, target: GLenum, level: i32, transfer: &Transfer, out: &mut [u8]) -> GlResult {
    if target != GL_TEXTURE_2D {
        return Err(GlError::InvalidEnum);
    }
    let level = check_level(level)?;
    let Some(img) = ctx.state().texture.bound().level(level) else {
        return Ok(());
    };
    if transfer.is_depth() != (img.base == BaseFormat::Depth) {
        return Err(GlError::InvalidOperation);
    }
    transfer.pack_from(img, out);
    Ok(())
}

/// The size of level `level` of the bound 2D texture, for laying out
/// `glGetTexImage` (zero when it has no image).
pub fn level_size(ctx: &Context, level: i32) -> (i32, i32) {
    let Ok(level) = usize::try_from(level) else {
        return (0, 0);
    };
    ctx.state()
        .texture
        .bound()
        .level(level)
        .map_or((0, 0), |i| (i.width as i32, i.height as i32))
}
