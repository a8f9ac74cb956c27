//! Pixel rectangle entry points: `glDrawPixels`, `glCopyPixels`,
//! `glPixelZoom`, `glPixelTransfer`, `glPixelMap` and `glGetPixelMap`
//! (OpenGL 1.5 §3.6, §4.3.3); the state is in [`crate::gl::pixels`].
//!
//! Client data (a glDrawPixels image, a pixel map) is copied when the call
//! is made, under the unpack modes of that moment, also when the command
//! goes into a display list (as the spec says); pixel transfer applies
//! when it executes.

use crate::abi::types::*;
use crate::ffi::boundary::{command, query, with_current, write_array};
use crate::gl::GlError;
use crate::gl::pixels::ClientImage;
use crate::gl::pixels::rect::{self, DrawImage};
use crate::gl::pixels::transfer::{MAX_PIXEL_MAP_TABLE, check_map, holds_indices, map_slot};

#[unsafe(no_mangle)]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    command("glPixelZoom", move |ctx| {
        rect::pixel_zoom(ctx, xfactor, yfactor);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    command("glPixelTransferf", move |ctx| rect::pixel_transfer(ctx, pname, param));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    command("glPixelTransferi", move |ctx| {
        rect::pixel_transfer(ctx, pname, param as f32)
    });
}

/// `glPixelMap*`: reads `mapsize` values (only for a size the GL accepts,
/// so a bad size reads nothing) and converts them with `convert`, which is
/// told whether the map holds indices.
///
/// # Safety
/// `values` must be null or hold `mapsize` values.
unsafe fn pixel_map<T: Copy>(
    name: &'static str,
    map: GLenum,
    mapsize: GLsizei,
    values: *const T,
    convert: fn(T, bool) -> f32,
) {
    let n = usize::try_from(mapsize)
        .ok()
        .filter(|n| (1..=MAX_PIXEL_MAP_TABLE).contains(n));
    let data: Option<Vec<f32>> = match (n, map_slot(map)) {
        (Some(n), Ok(slot)) if !values.is_null() => {
            // SAFETY: the caller provides `mapsize` values (checked to be
            // 1..=256) at `values` (checked non-null); copied at once.
            let raw = unsafe { std::slice::from_raw_parts(values, n) };
            Some(raw.iter().map(|&v| convert(v, holds_indices(slot))).collect())
        }
        _ => None,
    };
    command(name, move |ctx| {
        map_slot(map)?;
        match (n, &data) {
            (None, _) => Err(GlError::InvalidValue),
            (Some(_), Some(values)) => rect::pixel_map(ctx, map, values),
            // A null pointer: nothing to store (as Mesa does).
            (Some(n), None) => check_map(map, n).map(|_| ()),
        }
    });
}

/// # Safety
/// `values` must be null or hold `mapsize` values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    // SAFETY: per this function's contract.
    unsafe { pixel_map("glPixelMapfv", map, mapsize, values, |v, _| v) }
}

/// # Safety
/// `values` must be null or hold `mapsize` values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    // Colour maps take unsigned integers as fractions of 2^32 − 1.
    // SAFETY: per this function's contract.
    unsafe {
        pixel_map("glPixelMapuiv", map, mapsize, values, |v, index| {
            if index {
                v as f32
            } else {
                (f64::from(v) / 4294967295.0) as f32
            }
        })
    }
}

/// # Safety
/// `values` must be null or hold `mapsize` values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    // SAFETY: per this function's contract.
    unsafe {
        pixel_map("glPixelMapusv", map, mapsize, values, |v, index| {
            if index { f32::from(v) } else { f32::from(v) / 65535.0 }
        })
    }
}

/// `glGetPixelMap*`: the map's entries converted by `convert` (told
/// whether the map holds indices); `GL_INVALID_VALUE` for a null pointer.
///
/// # Safety
/// `values` must be null or have room for the map's entries.
unsafe fn get_pixel_map<T: Copy>(name: &'static str, map: GLenum, values: *mut T, convert: fn(f32, bool) -> T) {
    query(name, (), |ctx| {
        let slot = map_slot(map)?;
        let out: Vec<T> = ctx
            .state()
            .pixel_maps
            .get(slot)
            .iter()
            .map(|&v| convert(v, holds_indices(slot)))
            .collect();
        // SAFETY: the caller provides room for the map's entries, as the GL
        // API requires (its size is GL_PIXEL_MAP_*_SIZE); null is checked.
        if unsafe { write_array(values, &out) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

/// # Safety
/// `values` must be null or have room for the map's entries.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    // SAFETY: per this function's contract.
    unsafe { get_pixel_map("glGetPixelMapfv", map, values, |v, _| v) }
}

/// # Safety
/// `values` must be null or have room for the map's entries.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    // Colour entries as fractions of 2^32 − 1, truncated as Mesa does;
    // indices as integers.
    // SAFETY: per this function's contract.
    unsafe {
        get_pixel_map("glGetPixelMapuiv", map, values, |v, index| {
            if index {
                v as i64 as GLuint
            } else {
                (f64::from(v) * 4294967295.0) as GLuint
            }
        })
    }
}

/// # Safety
/// `values` must be null or have room for the map's entries.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    // Colour entries as fractions of 65535, rounded; indices truncated
    // into 0..=65535, as Mesa returns them.
    // SAFETY: per this function's contract.
    unsafe {
        get_pixel_map("glGetPixelMapusv", map, values, |v, index| {
            if index {
                v.clamp(0.0, 65535.0) as GLushort
            } else {
                (v * 65535.0).round() as GLushort
            }
        })
    }
}

/// # Safety
/// `pixels` must be null or hold the image as the unpack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    let modes = with_current("glDrawPixels", None, |os| Some(os.gl.state().pixel.unpack));
    let image = modes
        .ok_or(GlError::InvalidOperation)
        .and_then(|modes| ClientImage::new(width, height, format, type_, &modes))
        .map(|image| {
            let data = (!pixels.is_null() && image.total > 0).then(|| {
                // SAFETY: the GL API requires `pixels` to hold the image as
                // the unpack modes lay it out, `image.total` bytes (checked
                // non-null); copied at once.
                unsafe { std::slice::from_raw_parts(pixels.cast::<u8>(), image.total) }.to_vec()
            });
            DrawImage { image, data }
        });
    command("glDrawPixels", move |ctx| rect::draw_pixels(ctx, &image));
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) {
    command("glCopyPixels", move |ctx| {
        rect::copy_pixels(ctx, x, y, width, height, type_)
    });
}
