//! Constants of `GL/osmesa.h`, plus softgl's private additions.

use core::ffi::c_int;

use super::gl::{GL_RGB, GL_RGBA};
use super::types::GLenum;

pub const OSMESA_MAJOR_VERSION: c_int = 11;
pub const OSMESA_MINOR_VERSION: c_int = 2;
pub const OSMESA_PATCH_VERSION: c_int = 0;

pub const OSMESA_COLOR_INDEX: GLenum = super::gl::GL_COLOR_INDEX;
pub const OSMESA_RGBA: GLenum = GL_RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = GL_RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;

pub const OSMESA_ROW_LENGTH: c_int = 0x10;
pub const OSMESA_Y_UP: c_int = 0x11;

pub const OSMESA_WIDTH: c_int = 0x20;
pub const OSMESA_HEIGHT: c_int = 0x21;
pub const OSMESA_FORMAT: c_int = 0x22;
pub const OSMESA_TYPE: c_int = 0x23;
pub const OSMESA_MAX_WIDTH: c_int = 0x24;
pub const OSMESA_MAX_HEIGHT: c_int = 0x25;

pub const OSMESA_DEPTH_BITS: c_int = 0x30;
pub const OSMESA_STENCIL_BITS: c_int = 0x31;
pub const OSMESA_ACCUM_BITS: c_int = 0x32;
pub const OSMESA_PROFILE: c_int = 0x33;
pub const OSMESA_CORE_PROFILE: c_int = 0x34;
pub const OSMESA_COMPAT_PROFILE: c_int = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;

/// softgl only: `OSMesaCreateContextAttribs` attribute asking for a separate
/// back buffer (the caller's buffer is then the front buffer, updated by
/// `softglSwapBuffers`). Mesa rejects it, so callers can tell the two apart.
pub const SOFTGL_OSMESA_DOUBLE_BUFFER: c_int = 0x5347;

/// softgl only: `OSMesaCreateContextAttribs` attribute; a non-zero value
/// makes a colour buffer without alpha (`GL_ALPHA_BITS` 0, destination alpha
/// reads as 1, alpha writes are dropped), as a window visual without alpha.
pub const SOFTGL_OSMESA_NO_ALPHA: c_int = 0x5348;
