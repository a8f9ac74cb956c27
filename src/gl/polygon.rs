//! Point, line and polygon rasterization state (OpenGL 1.5 §3.3–3.5):
//! sizes, widths, facing, culling, polygon mode and polygon offset.

use super::error::{GlResult, check_enum, check_value};
use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// The largest point size and line width softgl rasterizes.
pub const MAX_POINT_SIZE: f32 = 255.0;
pub const MAX_LINE_WIDTH: f32 = 255.0;

#[derive(Clone, Debug, PartialEq)]
pub struct PolygonState {
    pub front_face: GLenum,
    pub cull_enabled: bool,
    pub cull_face: GLenum,
    /// `GL_POLYGON_MODE` for front and back faces.
    pub mode: [GLenum; 2],
    pub point_size: f32,
    pub line_width: f32,
    pub line_stipple: LineStipple,
    pub offset: PolygonOffset,
}

/// `glPolygonOffset` and its three capabilities (§3.5.5).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PolygonOffset {
    pub factor: f32,
    pub units: f32,
    /// `GL_POLYGON_OFFSET_FILL`, `_LINE`, `_POINT`: which polygon modes it
    /// applies to.
    pub fill: bool,
    pub line: bool,
    pub point: bool,
}

/// `glLineStipple` and `GL_LINE_STIPPLE` (§3.4.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStipple {
    pub enabled: bool,
    /// The repeat count, clamped to [1, 256].
    pub factor: u32,
    pub pattern: u16,
}

impl Default for PolygonState {
    fn default() -> Self {
        PolygonState {
            front_face: GL_CCW,
            cull_enabled: false,
            cull_face: GL_BACK,
            mode: [GL_FILL; 2],
            point_size: 1.0,
            line_width: 1.0,
            line_stipple: LineStipple {
                enabled: false,
                factor: 1,
                pattern: 0xffff,
            },
            offset: PolygonOffset::default(),
        }
    }
}

impl PolygonState {
    pub fn set_front_face(&mut self, mode: GLenum) -> GlResult {
        check_enum(matches!(mode, GL_CW | GL_CCW))?;
        self.front_face = mode;
        Ok(())
    }

    pub fn set_cull_face(&mut self, mode: GLenum) -> GlResult {
        check_enum(matches!(mode, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK))?;
        self.cull_face = mode;
        Ok(())
    }

    pub fn set_polygon_mode(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        check_enum(matches!(mode, GL_POINT | GL_LINE | GL_FILL))?;
        match face {
            GL_FRONT => self.mode[0] = mode,
            GL_BACK => self.mode[1] = mode,
            GL_FRONT_AND_BACK => self.mode = [mode; 2],
            _ => return Err(super::GlError::InvalidEnum),
        }
        Ok(())
    }

    /// `glLineStipple`: the factor is clamped, not an error.
    pub fn set_line_stipple(&mut self, factor: i32, pattern: u16) {
        self.line_stipple.factor = factor.clamp(1, 256) as u32;
        self.line_stipple.pattern = pattern;
    }

    pub fn set_point_size(&mut self, size: f32) -> GlResult {
        check_value(size > 0.0)?;
        self.point_size = size;
        Ok(())
    }

    pub fn set_line_width(&mut self, width: f32) -> GlResult {
        check_value(width > 0.0)?;
        self.line_width = width;
        Ok(())
    }
}

/// The width of a non-antialiased line: rounded to the nearest integer,
/// at least 1 (§3.4.2). Halves round up, as in llvmpipe.
pub fn rasterized_line_width(v: f32) -> u32 {
    let r = v.clamp(1.0, MAX_LINE_WIDTH).round();
    if r.is_finite() { (r as u32).max(1) } else { 1 }
}

/// The size of a non-antialiased point: rounded to the nearest integer, at
/// least 1 (§3.3). Halves round down, as in both Mesa drivers.
pub fn rasterized_point_size(v: f32) -> u32 {
    let r = (v.clamp(1.0, MAX_POINT_SIZE) - 0.5).ceil();
    if r.is_finite() { (r as u32).max(1) } else { 1 }
}
