//! The texture commands on a context: argument checks in the order and
//! with the errors Mesa raises, then the state change. One set of
//! functions serves the 1D, 2D, 3D and cube map forms (`dims` is the
//! command's dimension: `glTexImage1D` is 1).

use std::sync::Arc;

use super::TextureObject;
use super::formats::quantize;
use super::image::{BaseFormat, TexImage, Transfer, has_stencil};
use super::targets::{ImageTarget, MAX_IMAGE_BYTES, Target, image_target, stored_bytes};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::gl::context::Context;
use crate::gl::error::{GlError, GlResult, check_value};
use crate::gl::pixels::transfer::TransferOps;

/// Client pixel data read at call time (display lists keep a copy, as GL
/// unpacks when a command is compiled): its layout as rows of the image
/// (a 3D image's slices one after another, `rows_per_image` apart), and
/// the bytes (`None` for a null pointer), or the format/type error.
pub type ClientImage = GlResult<(Transfer, Option<Vec<u8>>)>;

/// Rows between the slices of a client 3D image (`GL_UNPACK_IMAGE_HEIGHT`,
/// or the height when it is 0).
pub fn rows_per_image(image_height: i32, height: i32) -> usize {
    if image_height > 0 {
        image_height as usize
    } else {
        height.max(0) as usize
    }
}

fn check_level(target: Target, level: i32) -> GlResult<usize> {
    check_value((0..target.max_levels() as i32).contains(&level))?;
    Ok(level as usize)
}

/// The interior size of an image given with a border: every dimension the
/// command has (the others are 1).
fn interior(dims: usize, size: [i32; 3], border: i32) -> [i64; 3] {
    std::array::from_fn(|k| {
        if k < dims {
            i64::from(size[k]) - 2 * i64::from(border)
        } else {
            1
        }
    })
}

/// `glTexImage1D/2D/3D` (`size` is [width, height, depth] with the border;
/// the dimensions past `dims` are ignored).
#[allow(clippy::too_many_arguments)]
pub fn tex_image(
    ctx: &mut Context,
    dims: usize,
    target: GLenum,
    level: i32,
    internal: i32,
    size: [i32; 3],
    border: i32,
    rows_per_image: usize,
    image: &ClientImage,
) -> GlResult {
    let t = image_target(target, dims, true)?;
    let level = check_level(t.target, level)?;
    check_value(border == 0 || border == 1)?;
    let inner = interior(dims, size, border);
    check_value(inner.iter().all(|&n| n >= 0))?;
    // A cube face must be square (a proxy records the failure, as Mesa).
    let not_square = t.target == Target::Cube && size[0] != size[1];
    if not_square && !t.proxy {
        return Err(GlError::InvalidValue);
    }
    let max = (t.target.max_size() >> level).max(1) as i64;
    let too_big = not_square || inner.iter().take(dims).any(|&n| n > max);
    if too_big && !t.proxy {
        return Err(GlError::InvalidValue);
    }
    let base = BaseFormat::of_internal(internal).ok_or(GlError::InvalidValue)?;
    let (transfer, data) = image.as_ref().map_err(|e| *e)?;
    if !transfer.unpacks_into(base) {
        return Err(GlError::InvalidOperation);
    }
    if base == BaseFormat::Depth && t.target == Target::D3 {
        return Err(GlError::InvalidOperation);
    }
    let inner = inner.map(|n| n as usize);
    let texels = inner.iter().map(|&n| n as u64).product::<u64>();
    let too_much = texels.saturating_mul(stored_bytes(internal, base)) > MAX_IMAGE_BYTES;
    if t.proxy {
        // The proxy records the level's parameters, all zero when the
        // texture could not be made; it holds no texels.
        let img = (!too_big && !too_much).then(|| TexImage {
            width: inner[0],
            height: inner[1],
            depth: inner[2],
            internal_format: internal,
            base,
            border,
            texels: Arc::new(Vec::new()),
        });
        ctx.state_mut().texture.proxies[t.target.index()].set_face_level(0, level, img);
        return Ok(());
    }
    if too_much {
        return Err(GlError::OutOfMemory);
    }
    let full: [usize; 3] = std::array::from_fn(|k| if k < dims { size[k] as usize } else { 1 });
    let mut img = TexImage::volume(full, internal, base, border, [0, 0, 0, 255])?;
    if let Some(bytes) = data {
        let ops = crate::gl::pixels::rect::transfer_ops(ctx);
        unpack_block(transfer, &ops, bytes, &mut img, [0, 0, 0], full, rows_per_image)?;
    }
    // Mesa's drivers strip the border and keep the interior alone, which
    // the level parameters then describe (border 0).
    let mut img = if border == 0 {
        img
    } else {
        strip_border(&img, dims, inner)?
    };
    img.border = 0;
    quantize(&mut img);
    let obj = ctx.state_mut().texture.bound_mut(t.target);
    obj.set_face_level(t.face, level, Some(img));
    generate_if_asked(obj, t.face, level)
}

/// The interior of `img` (its border, one texel along each of the `dims`
/// dimensions, removed).
fn strip_border(img: &TexImage, dims: usize, inner: [usize; 3]) -> GlResult<TexImage> {
    let mut out = TexImage::volume(inner, img.internal_format, img.base, img.border, [0; 4])?;
    let texels = Arc::make_mut(&mut out.texels);
    let b = |k: usize| usize::from(k < dims);
    let mut o = 0;
    for z in 0..inner[2] {
        for y in 0..inner[1] {
            for x in 0..inner[0] {
                texels[o] = img.at(x + b(0), y + b(1), z + b(2));
                o += 1;
            }
        }
    }
    Ok(out)
}

/// Unpacks the client block of `size` texels into `dest` at `offset`
/// (texels outside `dest` are dropped). A 3D block's slices are
/// `rows_per_image` rows apart in the client's data.
fn unpack_block(
    transfer: &Transfer,
    ops: &TransferOps,
    bytes: &[u8],
    dest: &mut TexImage,
    offset: [i64; 3],
    size: [usize; 3],
    rows_per_image: usize,
) -> GlResult {
    if size[2] <= 1 && dest.depth == 1 {
        // One slice: straight into the image.
        let base = dest.base;
        transfer.unpack_with(Some(ops), bytes, base, dest, offset[0], offset[1]);
        return Ok(());
    }
    // The slices as one tall image of every row the transfer covers.
    let rows = transfer_rows(size, rows_per_image);
    let mut tall = TexImage::filled(size[0], rows, dest.internal_format, dest.base, 0, [0, 0, 0, 255])?;
    transfer.unpack_with(Some(ops), bytes, dest.base, &mut tall, 0, 0);
    let [w, h, d] = dest.size().map(|n| n as i64);
    let texels = Arc::make_mut(&mut dest.texels);
    for z in 0..size[2] {
        for y in 0..size[1] {
            for x in 0..size[0] {
                let (dx, dy, dz) = (offset[0] + x as i64, offset[1] + y as i64, offset[2] + z as i64);
                if (0..w).contains(&dx) && (0..h).contains(&dy) && (0..d).contains(&dz) {
                    texels[((dz * h + dy) * w + dx) as usize] = tall.texels[(z * rows_per_image + y) * size[0] + x];
                }
            }
        }
    }
    Ok(())
}

/// The client rows a `size` block spans (its slices `rows_per_image` apart).
pub fn transfer_rows(size: [usize; 3], rows_per_image: usize) -> usize {
    if size[2] == 0 || size[1] == 0 {
        0
    } else {
        (size[2] - 1) * rows_per_image + size[1]
    }
}

fn generate_if_asked(t: &mut TextureObject, face: usize, level: usize) -> GlResult {
    if t.params.generate_mipmap && level as i32 == t.params.base_level {
        t.generate_mipmaps(face, level)?;
    }
    Ok(())
}

/// The image a sub-image command changes, after its checks: the target,
/// the level, and the offset of the block in the stored (border-stripped)
/// image. `GL_INVALID_VALUE` when the block does not fit.
fn sub_image_target(
    ctx: &Context,
    dims: usize,
    target: GLenum,
    level: i32,
    offset: [i32; 3],
    size: [i32; 3],
) -> GlResult<(ImageTarget, usize, [i64; 3])> {
    let t = image_target(target, dims, false)?;
    let level = check_level(t.target, level)?;
    check_value(size.iter().take(dims).all(|&n| n >= 0))?;
    let img = ctx
        .state()
        .texture
        .bound(t.target)
        .face_level(t.face, level)
        .ok_or(GlError::InvalidOperation)?;
    let b = i64::from(img.border);
    let stored = img.size();
    let mut at = [0i64; 3];
    for k in 0..dims {
        let (o, n) = (i64::from(offset[k]), i64::from(size[k]));
        check_value(o >= -b && o + n <= stored[k] as i64 + b)?;
        at[k] = o;
    }
    Ok((t, level, at))
}

/// `glTexSubImage1D/2D/3D`.
#[allow(clippy::too_many_arguments)]
pub fn tex_sub_image(
    ctx: &mut Context,
    dims: usize,
    target: GLenum,
    level: i32,
    offset: [i32; 3],
    size: [i32; 3],
    rows_per_image: usize,
    image: &ClientImage,
) -> GlResult {
    let (t, level, at) = sub_image_target(ctx, dims, target, level, offset, size)?;
    let (transfer, data) = image.as_ref().map_err(|e| *e)?;
    let base = ctx
        .state()
        .texture
        .bound(t.target)
        .face_level(t.face, level)
        .map(|i| i.base);
    let fits = match base {
        Some(base) => transfer.unpacks_into(base),
        None => !transfer.is_depth() && !transfer.is_depth_stencil(),
    };
    if !fits {
        return Err(GlError::InvalidOperation);
    }
    let Some(bytes) = data else { return Ok(()) };
    let block: [usize; 3] = std::array::from_fn(|k| if k < dims { size[k].max(0) as usize } else { 1 });
    let ops = crate::gl::pixels::rect::transfer_ops(ctx);
    let obj = ctx.state_mut().texture.bound_mut(t.target);
    let Some(img) = obj.faces[t.face].get_mut(level).and_then(Option::as_mut) else {
        return Ok(());
    };
    unpack_block(transfer, &ops, bytes, img, at, block, rows_per_image)?;
    quantize(img);
    generate_if_asked(obj, t.face, level)
}

/// `glTexParameter*`.
pub fn tex_parameter(ctx: &mut Context, target: GLenum, pname: GLenum, v: &[f32]) -> GlResult {
    let t = Target::of(target).ok_or(GlError::InvalidEnum)?;
    super::param_len(pname).ok_or(GlError::InvalidEnum)?;
    // Validated on a copy, so a bad value changes nothing.
    let mut p = ctx.state().texture.bound(t).params;
    p.set(pname, v)?;
    if p != ctx.state().texture.bound(t).params {
        ctx.state_mut().texture.bound_mut(t).params = p;
    }
    Ok(())
}

/// `glGetTexParameter*`: the values and whether they are enums.
pub fn get_tex_parameter(ctx: &mut Context, target: GLenum, pname: GLenum) -> GlResult<(Vec<f32>, bool)> {
    let t = Target::of(target).ok_or(GlError::InvalidEnum)?;
    ctx.state().texture.bound(t).params.get(pname, true)
}

/// The image target of a level query or `glGetTexImage`: any 1D, 2D or 3D
/// image target (a cube face, not the cube map itself).
fn query_target(target: GLenum, proxy_ok: bool) -> GlResult<ImageTarget> {
    (1..=3)
        .find_map(|dims| image_target(target, dims, proxy_ok).ok())
        .ok_or(GlError::InvalidEnum)
}

/// `glCompressedTexImage*` and `glCompressedTexSubImage*` (§3.8.3): softgl
/// has no compressed internal formats (`GL_NUM_COMPRESSED_TEXTURE_FORMATS`
/// is 0), so no format these take is one they accept: a bad target or any
/// format is `GL_INVALID_ENUM`.
pub fn compressed_tex_image(dims: usize, target: GLenum) -> GlResult {
    image_target(target, dims, true)?;
    Err(GlError::InvalidEnum)
}

/// `glGetCompressedTexImage`: no image is ever compressed, so a level is
/// `GL_INVALID_OPERATION` (after the target and level checks).
pub fn get_compressed_tex_image(target: GLenum, level: i32) -> GlResult {
    let t = query_target(target, false)?;
    check_level(t.target, level)?;
    Err(GlError::InvalidOperation)
}
/// `GL_TEXTURE_STENCIL_SIZE_EXT` (EXT_packed_depth_stencil, OpenGL 3.0).
use crate::abi::glext::GL_TEXTURE_STENCIL_SIZE_EXT as GL_TEXTURE_STENCIL_SIZE;

/// `glGetTexLevelParameter*` for every image target and proxy.
pub fn get_tex_level_parameter(ctx: &mut Context, target: GLenum, level: i32, pname: GLenum) -> GlResult<i32> {
    let t = query_target(target, true)?;
    let level = check_level(t.target, level)?;
    let img = ctx.state().texture.image_object(t).face_level(t.face, level);
    let sizes = img.map_or([0; 7], |i| super::formats::component_bits(i.internal_format, i.base));
    let border = img.map_or(0, |i| i.border as usize);
    let dim = |k: usize| {
        img.map_or(0, |i| {
            let with_border = k < t.target.dims();
            (i.size()[k] + if with_border { 2 * border } else { 0 }) as i32
        })
    };
    Ok(match pname {
        GL_TEXTURE_WIDTH => dim(0),
        GL_TEXTURE_HEIGHT => dim(1),
        GL_TEXTURE_DEPTH => dim(2),
        // Mesa reports GL_RGBA for a level without an image.
        GL_TEXTURE_INTERNAL_FORMAT => img.map_or(GL_RGBA as i32, |i| i.internal_format),
        GL_TEXTURE_BORDER => border as i32,
        GL_TEXTURE_RED_SIZE => sizes[0],
        GL_TEXTURE_GREEN_SIZE => sizes[1],
        GL_TEXTURE_BLUE_SIZE => sizes[2],
        GL_TEXTURE_ALPHA_SIZE => sizes[3],
        GL_TEXTURE_LUMINANCE_SIZE => sizes[4],
        GL_TEXTURE_INTENSITY_SIZE => sizes[5],
        crate::abi::glext::GL_TEXTURE_DEPTH_SIZE => sizes[6],
        // Depth-stencil images keep 8 bits of stencil.
        GL_TEXTURE_STENCIL_SIZE => img.map_or(0, |i| if has_stencil(i.internal_format) { 8 } else { 0 }),
        GL_TEXTURE_COMPRESSED => 0,
        _ => return Err(GlError::InvalidEnum),
    })
}

/// `glGetTexImage` into `out` (the pack layout's bytes, for the level as
/// one tall image of its slices).
pub fn get_tex_image(ctx: &mut Context, target: GLenum, level: i32, transfer: &Transfer, out: &mut [u8]) -> GlResult {
    let t = query_target(target, false)?;
    let level = check_level(t.target, level)?;
    let Some(img) = ctx.state().texture.bound(t.target).face_level(t.face, level) else {
        return Ok(());
    };
    if !transfer.packs_from(img.base, img.internal_format) {
        return Err(GlError::InvalidOperation);
    }
    // The components as table 6.1 returns them (luminance and intensity in
    // red, green and blue 0), the slices one after another as one image.
    let mut image = img.clone();
    image.height = img.height * img.depth;
    image.depth = 1;
    // Depth texels stay as they are: packed with their 24 bits.
    let keep = match img.base {
        BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::LuminanceAlpha => Some(img.base),
        _ => None,
    };
    if let Some(base) = keep {
        for t in Arc::make_mut(&mut image.texels).iter_mut() {
            let a = if base == BaseFormat::LuminanceAlpha { t[3] } else { 255 };
            *t = [t[0], 0, 0, a];
        }
    }
    transfer.pack_from(&image, out);
    Ok(())
}

/// The size of a level of the texture `target` names, for laying out
/// `glGetTexImage` (zero when it has no image, or the target is not one).
pub fn level_size(ctx: &Context, target: GLenum, level: i32) -> [i32; 3] {
    let (Ok(t), Ok(level)) = (query_target(target, false), usize::try_from(level)) else {
        return [0; 3];
    };
    ctx.state()
        .texture
        .bound(t.target)
        .face_level(t.face, level)
        .map_or([0; 3], |i| i.size().map(|n| n as i32))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_of_a_volume() {
        assert_eq!(transfer_rows([4, 3, 2], 3), 6);
        assert_eq!(transfer_rows([4, 3, 2], 5), 8);
        assert_eq!(transfer_rows([4, 0, 2], 5), 0);
        assert_eq!(rows_per_image(0, 7), 7);
        assert_eq!(rows_per_image(9, 7), 9);
    }
}
