//! `glCopyTexImage1D/2D` and `glCopyTexSubImage1D/2D/3D` (OpenGL 1.5
//! §3.8.2): texture images from a rectangle of the read buffer, colour
//! (converted to the texture's base format, luminance from red) or depth
//! for depth textures.

use std::sync::Arc;

use super::formats::quantize;
use super::image::{BaseFormat, TexImage, has_stencil};
use super::targets::{MAX_IMAGE_BYTES, Target, image_target, stored_bytes};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::{ColorBuffer, DEPTH_MAX, Framebuffer};
use crate::gl::context::Context;
use crate::gl::error::{GlError, GlResult, check_value};

/// The read buffer's pixels of the `width × height` rectangle at (x, y)
/// as texels of `base` (pixels outside the framebuffer read as zero);
/// `stencil`: a depth-stencil image, which takes the stencil too.
fn read_block(fb: &Framebuffer, buffer: ColorBuffer, base: BaseFormat, stencil: bool, rect: [i32; 4]) -> Vec<[u8; 4]> {
    let [x, y, width, height] = rect;
    let (w, h) = (width.max(0) as usize, height.max(0) as usize);
    let color = fb.color(buffer);
    let mut out = Vec::with_capacity(w * h);
    for row in 0..h {
        for col in 0..w {
            let (fx, fy) = (i64::from(x) + col as i64, i64::from(y) + row as i64);
            let inside = (0..fb.width as i64).contains(&fx) && (0..fb.height as i64).contains(&fy);
            let idx = if inside {
                fy as usize * fb.width + fx as usize
            } else {
                usize::MAX
            };
            let texel = if stencil {
                let d = fb.depth.get(idx).map_or(0, |&d| d as u32);
                super::formats::encode_depth_stencil(d, fb.stencil.get(idx).copied().unwrap_or(0))
            } else if base == BaseFormat::Depth {
                let d = fb.depth.get(idx).map_or(0.0, |&d| f64::from(d) / f64::from(DEPTH_MAX));
                super::formats::encode_depth(d)
            } else {
                let c = color.get(idx).copied().unwrap_or(0).to_le_bytes();
                let unit = c.map(|b| f32::from(b) / 255.0);
                base.expand(unit).map(super::image::unit_to_byte)
            };
            out.push(texel);
        }
    }
    out
}

/// The colour buffer `glReadBuffer` selects.
fn read_buffer(ctx: &Context) -> ColorBuffer {
    match ctx.state().color.read_buffer {
        GL_BACK | GL_BACK_LEFT => ColorBuffer::Back,
        _ => ColorBuffer::Front,
    }
}

/// Depth textures need a depth buffer to copy from, depth-stencil ones a
/// stencil buffer too.
fn check_source(ctx: &Context, base: BaseFormat, stencil: bool) -> GlResult {
    let config = ctx.framebuffer().config;
    if (base == BaseFormat::Depth && !config.depth) || (stencil && !config.stencil) {
        return Err(GlError::InvalidOperation);
    }
    Ok(())
}

/// `glCopyTexImage1D` (`dims` 1, `height` 1) and `glCopyTexImage2D`.
#[allow(clippy::too_many_arguments)]
pub fn copy_tex_image(
    ctx: &mut Context,
    dims: usize,
    target: GLenum,
    level: i32,
    internal: i32,
    rect: [i32; 4],
    border: i32,
) -> GlResult {
    let t = image_target(target, dims, false)?;
    check_value((0..t.target.max_levels() as i32).contains(&level))?;
    let level = level as usize;
    check_value(border == 0 || border == 1)?;
    let [x, y, width, height] = rect;
    let height = if dims == 1 { 1 } else { height };
    let w = i64::from(width) - 2 * i64::from(border);
    let h = if dims == 1 {
        1
    } else {
        i64::from(height) - 2 * i64::from(border)
    };
    check_value(w >= 0 && h >= 0)?;
    if t.target == Target::Cube {
        check_value(width == height)?;
    }
    let max = (t.target.max_size() >> level).max(1) as i64;
    check_value(w <= max && h <= max)?;
    // An unknown internal format is GL_INVALID_ENUM here (Mesa's choice;
    // glTexImage makes it GL_INVALID_VALUE), and so are 1-4: OpenGL 1.1
    // §3.8 does not accept the 1.0 component counts for copies.
    if (1..=4).contains(&internal) {
        return Err(GlError::InvalidEnum);
    }
    let base = BaseFormat::of_internal(internal).ok_or(GlError::InvalidEnum)?;
    let stencil = has_stencil(internal);
    check_source(ctx, base, stencil)?;
    if (w * h) as u64 * stored_bytes(internal, base) > MAX_IMAGE_BYTES {
        return Err(GlError::OutOfMemory);
    }
    ctx.flush_batch();
    let texels = read_block(
        ctx.framebuffer(),
        read_buffer(ctx),
        base,
        stencil,
        [x, y, width, height],
    );
    let fw = width as usize;
    // The border texels are read and dropped, as the drivers strip them.
    let b = border as usize;
    let (w, h) = (w as usize, h as usize);
    let mut img = TexImage::filled(w, h, internal, base, 0, [0; 4])?;
    let dst = Arc::make_mut(&mut img.texels);
    let by = if dims == 1 { 0 } else { b };
    for row in 0..h {
        let from = (row + by) * fw + b;
        dst[row * w..(row + 1) * w].copy_from_slice(&texels[from..from + w]);
    }
    quantize(&mut img);
    let obj = ctx.state_mut().texture.bound_mut(t.target);
    obj.set_face_level(t.face, level, Some(img));
    if obj.params.generate_mipmap && level as i32 == obj.params.base_level {
        obj.generate_mipmaps(t.face, level)?;
    }
    Ok(())
}

/// `glCopyTexSubImage1D/2D/3D`: `offset` in the texture (z the slice of a
/// 3D texture), `rect` in the read buffer.
pub fn copy_tex_sub_image(
    ctx: &mut Context,
    dims: usize,
    target: GLenum,
    level: i32,
    offset: [i32; 3],
    rect: [i32; 4],
) -> GlResult {
    let t = image_target(target, dims, false)?;
    check_value((0..t.target.max_levels() as i32).contains(&level))?;
    let level = level as usize;
    let [x, y, width, height] = rect;
    let height = if dims == 1 { 1 } else { height };
    check_value(width >= 0 && height >= 0)?;
    let img = ctx
        .state()
        .texture
        .bound(t.target)
        .face_level(t.face, level)
        .ok_or(GlError::InvalidOperation)?;
    let b = i64::from(img.border);
    let size = img.size().map(|n| n as i64);
    let base = img.base;
    let stencil = has_stencil(img.internal_format);
    let (ox, oy, oz) = (i64::from(offset[0]), i64::from(offset[1]), i64::from(offset[2]));
    let fits_x = ox >= -b && ox + i64::from(width) <= size[0] + b;
    let fits_y = dims == 1 || (oy >= -b && oy + i64::from(height) <= size[1] + b);
    let fits_z = dims < 3 || (oz >= -b && oz < size[2] + b);
    check_value(fits_x && fits_y && fits_z)?;
    check_source(ctx, base, stencil)?;
    ctx.flush_batch();
    let texels = read_block(
        ctx.framebuffer(),
        read_buffer(ctx),
        base,
        stencil,
        [x, y, width, height],
    );
    let (w, h) = (width as usize, height as usize);
    let (oy, oz) = (if dims == 1 { 0 } else { oy }, if dims < 3 { 0 } else { oz });
    let obj = ctx.state_mut().texture.bound_mut(t.target);
    let Some(img) = obj.faces[t.face].get_mut(level).and_then(Option::as_mut) else {
        return Ok(());
    };
    let [iw, ih, id] = img.size().map(|n| n as i64);
    let dst = Arc::make_mut(&mut img.texels);
    for row in 0..h {
        for col in 0..w {
            let (tx, ty) = (ox + col as i64, oy + row as i64);
            if (0..iw).contains(&tx) && (0..ih).contains(&ty) && (0..id).contains(&oz) {
                dst[((oz * ih + ty) * iw + tx) as usize] = texels[row * w + col];
            }
        }
    }
    quantize(img);
    if obj.params.generate_mipmap && level as i32 == obj.params.base_level {
        obj.generate_mipmaps(t.face, level)?;
    }
    Ok(())
}
