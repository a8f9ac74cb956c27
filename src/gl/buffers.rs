//! Framebuffer-related state (OpenGL 1.5 §2.11.1, §4.1–4.2): viewport and
//! depth range, scissor, depth test, colour mask, draw and read buffers, and
//! the clear values.

use glam::Vec4;

use super::error::{GlError, GlResult, check_enum, check_value};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::MAX_DIMENSION;

/// Viewport origins are kept within this distance of the window.
pub const VIEWPORT_BOUND: i32 = 2 * MAX_DIMENSION as i32;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f64,
    pub far: f64,
}

impl Default for Viewport {
    fn default() -> Self {
        Viewport {
            x: 0,
            y: 0,
            width: 0,
            height: 0,
            near: 0.0,
            far: 1.0,
        }
    }
}

impl Viewport {
    /// `glViewport`: negative sizes are an error; sizes are clamped to
    /// `GL_MAX_VIEWPORT_DIMS` and origins to ±2·that, as Mesa does.
    pub fn set(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        check_value(width >= 0 && height >= 0)?;
        let max = MAX_DIMENSION as i32;
        self.x = x.clamp(-VIEWPORT_BOUND, VIEWPORT_BOUND - 1);
        self.y = y.clamp(-VIEWPORT_BOUND, VIEWPORT_BOUND - 1);
        self.width = width.min(max);
        self.height = height.min(max);
        Ok(())
    }

    pub fn set_depth_range(&mut self, near: f64, far: f64) {
        self.near = clamp01(near);
        self.far = clamp01(far);
    }
}

fn clamp01(v: f64) -> f64 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scissor {
    pub enabled: bool,
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

#[derive(Clone, Debug, PartialEq)]
pub struct DepthState {
    pub test: bool,
    pub func: GLenum,
    pub write_mask: bool,
    pub clear: f64,
}

impl Default for DepthState {
    fn default() -> Self {
        DepthState {
            test: false,
            func: GL_LESS,
            write_mask: true,
            clear: 1.0,
        }
    }
}

impl DepthState {
    pub fn set_func(&mut self, func: GLenum) -> GlResult {
        check_enum((GL_NEVER..=GL_ALWAYS).contains(&func))?;
        self.func = func;
        Ok(())
    }

    pub fn set_clear(&mut self, d: f64) {
        self.clear = clamp01(d);
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct ColorState {
    pub clear: Vec4,
    pub write_mask: [bool; 4],
    pub draw_buffer: GLenum,
    pub read_buffer: GLenum,
}

impl ColorState {
    pub fn new(double_buffered: bool) -> Self {
        let buffer = if double_buffered { GL_BACK } else { GL_FRONT };
        ColorState {
            clear: Vec4::ZERO,
            write_mask: [true; 4],
            draw_buffer: buffer,
            read_buffer: buffer,
        }
    }

    pub fn set_clear(&mut self, c: Vec4) {
        self.clear = Vec4::from_array(c.to_array().map(|v| clamp01(f64::from(v)) as f32));
    }

    /// The packed-RGBA bit mask of `glColorMask`.
    pub fn packed_mask(&self) -> u32 {
        self.write_mask
            .iter()
            .enumerate()
            .map(|(i, &on)| if on { 0xffu32 << (8 * i) } else { 0 })
            .fold(0, |a, b| a | b)
    }

    /// `glDrawBuffer`: which buffers exist decides between success and
    /// `GL_INVALID_OPERATION`.
    pub fn set_draw_buffer(&mut self, mode: GLenum, double_buffered: bool) -> GlResult {
        match mode {
            GL_NONE | GL_FRONT | GL_FRONT_LEFT | GL_LEFT | GL_FRONT_AND_BACK => {}
            GL_BACK | GL_BACK_LEFT => {
                if !double_buffered {
                    return Err(GlError::InvalidOperation);
                }
            }
            GL_RIGHT | GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_AUX0..=GL_AUX3 => {
                return Err(GlError::InvalidOperation);
            }
            _ => return Err(GlError::InvalidEnum),
        }
        self.draw_buffer = mode;
        Ok(())
    }

    /// `glReadBuffer`.
    pub fn set_read_buffer(&mut self, mode: GLenum, double_buffered: bool) -> GlResult {
        match mode {
            GL_FRONT | GL_FRONT_LEFT | GL_LEFT => {}
            GL_BACK | GL_BACK_LEFT => {
                if !double_buffered {
                    return Err(GlError::InvalidOperation);
                }
            }
            GL_RIGHT | GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_AUX0..=GL_AUX3 => {
                return Err(GlError::InvalidOperation);
            }
            _ => return Err(GlError::InvalidEnum),
        }
        self.read_buffer = mode;
        Ok(())
    }
}

/// `glHint` targets and their modes.
#[derive(Clone, Debug, PartialEq)]
pub struct Hints {
    pub perspective_correction: GLenum,
    pub point_smooth: GLenum,
    pub line_smooth: GLenum,
    pub polygon_smooth: GLenum,
    pub fog: GLenum,
    /// `GL_GENERATE_MIPMAP_HINT` (OpenGL 1.4, SGIS_generate_mipmap).
    pub generate_mipmap: GLenum,
}

impl Default for Hints {
    fn default() -> Self {
        Hints {
            perspective_correction: GL_DONT_CARE,
            point_smooth: GL_DONT_CARE,
            line_smooth: GL_DONT_CARE,
            polygon_smooth: GL_DONT_CARE,
            fog: GL_DONT_CARE,
            generate_mipmap: GL_DONT_CARE,
        }
    }
}

impl Hints {
    pub fn slot(&mut self, target: GLenum) -> Option<&mut GLenum> {
        Some(match target {
            GL_PERSPECTIVE_CORRECTION_HINT => &mut self.perspective_correction,
            GL_POINT_SMOOTH_HINT => &mut self.point_smooth,
            GL_LINE_SMOOTH_HINT => &mut self.line_smooth,
            GL_POLYGON_SMOOTH_HINT => &mut self.polygon_smooth,
            GL_FOG_HINT => &mut self.fog,
            crate::abi::glext::GL_GENERATE_MIPMAP_HINT => &mut self.generate_mipmap,
            _ => return None,
        })
    }

    pub fn set(&mut self, target: GLenum, mode: GLenum) -> GlResult {
        check_enum(matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE))?;
        *self.slot(target).ok_or(GlError::InvalidEnum)? = mode;
        Ok(())
    }
}
