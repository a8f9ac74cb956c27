//! State of the per-fragment operations after rasterization: the alpha
//! test (OpenGL 1.5 §4.1.4), blending (§4.1.8) and fog (§3.10), and the
//! commands that set it.

use glam::Vec4;

use super::error::{GlError, GlResult, check_enum, check_value};
use crate::abi::gl::*;
use crate::abi::glext::{GL_FOG_COORDINATE, GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH};
use crate::abi::types::GLenum;

/// `glAlphaFunc`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlphaTest {
    pub enabled: bool,
    pub func: GLenum,
    /// Clamped to [0, 1].
    pub reference: f32,
}

impl Default for AlphaTest {
    fn default() -> Self {
        AlphaTest {
            enabled: false,
            func: GL_ALWAYS,
            reference: 0.0,
        }
    }
}

impl AlphaTest {
    pub fn set(&mut self, func: GLenum, reference: f32) -> GlResult {
        check_enum((GL_NEVER..=GL_ALWAYS).contains(&func))?;
        self.func = func;
        self.reference = clamp01(reference);
        Ok(())
    }
}

fn clamp01(v: f32) -> f32 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}

/// `glBlendFunc`, `glBlendEquation` and `glBlendColor`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendState {
    pub enabled: bool,
    pub src_rgb: GLenum,
    pub dst_rgb: GLenum,
    pub src_alpha: GLenum,
    pub dst_alpha: GLenum,
    pub equation_rgb: GLenum,
    pub equation_alpha: GLenum,
    /// Clamped to [0, 1].
    pub color: Vec4,
}

impl Default for BlendState {
    fn default() -> Self {
        BlendState {
            enabled: false,
            src_rgb: GL_ONE,
            dst_rgb: GL_ZERO,
            src_alpha: GL_ONE,
            dst_alpha: GL_ZERO,
            equation_rgb: GL_FUNC_ADD,
            equation_alpha: GL_FUNC_ADD,
            color: Vec4::ZERO,
        }
    }
}

/// The blend factors of GL 1.4 (the source ones and the destination ones
/// are the same set there; `GL_SRC_ALPHA_SATURATE` is also accepted as a
/// destination factor, as Mesa does with `ARB_blend_func_extended`).
pub fn is_blend_factor(f: GLenum) -> bool {
    matches!(
        f,
        GL_ZERO
            | GL_ONE
            | GL_SRC_COLOR
            | GL_ONE_MINUS_SRC_COLOR
            | GL_DST_COLOR
            | GL_ONE_MINUS_DST_COLOR
            | GL_SRC_ALPHA
            | GL_ONE_MINUS_SRC_ALPHA
            | GL_DST_ALPHA
            | GL_ONE_MINUS_DST_ALPHA
            | GL_SRC_ALPHA_SATURATE
            | GL_CONSTANT_COLOR
            | GL_ONE_MINUS_CONSTANT_COLOR
            | GL_CONSTANT_ALPHA
            | GL_ONE_MINUS_CONSTANT_ALPHA
    )
}

impl BlendState {
    /// `glBlendFunc`: both factors for colour and alpha.
    pub fn set_func(&mut self, src: GLenum, dst: GLenum) -> GlResult {
        check_enum(is_blend_factor(src) && is_blend_factor(dst))?;
        (self.src_rgb, self.dst_rgb, self.src_alpha, self.dst_alpha) = (src, dst, src, dst);
        Ok(())
    }

    /// `glBlendFuncSeparate` (OpenGL 1.4).
    pub fn set_func_separate(
        &mut self,
        src_rgb: GLenum,
        dst_rgb: GLenum,
        src_alpha: GLenum,
        dst_alpha: GLenum,
    ) -> GlResult {
        check_enum(
            [src_rgb, dst_rgb, src_alpha, dst_alpha]
                .into_iter()
                .all(is_blend_factor),
        )?;
        (self.src_rgb, self.dst_rgb, self.src_alpha, self.dst_alpha) = (src_rgb, dst_rgb, src_alpha, dst_alpha);
        Ok(())
    }

    /// `glBlendEquation`.
    pub fn set_equation(&mut self, mode: GLenum) -> GlResult {
        check_enum(matches!(
            mode,
            GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX
        ))?;
        (self.equation_rgb, self.equation_alpha) = (mode, mode);
        Ok(())
    }

    /// `glBlendColor`.
    pub fn set_color(&mut self, c: Vec4) {
        self.color = Vec4::from_array(c.to_array().map(clamp01));
    }
}

/// `glFog`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub enabled: bool,
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    /// Clamped to [0, 1].
    pub color: Vec4,
    /// `GL_FOG_COORDINATE_SOURCE` (GL 1.4): `GL_FRAGMENT_DEPTH` or
    /// `GL_FOG_COORDINATE` (the current fog coordinate of each vertex).
    pub coord_source: GLenum,
    /// `GL_COLOR_SUM` (a capability of the fog group, §3.9): adds the
    /// secondary colour when lighting is off.
    pub color_sum: bool,
}

impl Default for FogState {
    fn default() -> Self {
        FogState {
            enabled: false,
            mode: GL_EXP,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: Vec4::ZERO,
            coord_source: GL_FRAGMENT_DEPTH,
            color_sum: false,
        }
    }
}

/// The number of values a `glFog` parameter takes, or `None` for a name
/// `glFog` does not know.
pub fn fog_param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_FOG_MODE | GL_FOG_DENSITY | GL_FOG_START | GL_FOG_END | GL_FOG_INDEX | GL_FOG_COORDINATE_SOURCE => Some(1),
        GL_FOG_COLOR => Some(4),
        _ => None,
    }
}

impl FogState {
    /// `glFog*v` with the values as floats (the integer forms convert
    /// `GL_FOG_COLOR` as colours first, everything else directly).
    /// `scalar` says the caller was `glFogf`/`glFogi`, which do not take
    /// `GL_FOG_COLOR`.
    pub fn set(&mut self, pname: GLenum, v: &[f32], scalar: bool) -> GlResult {
        match pname {
            GL_FOG_MODE => {
                let mode = v[0] as GLenum;
                check_enum(v[0] >= 0.0 && matches!(mode, GL_LINEAR | GL_EXP | GL_EXP2))?;
                self.mode = mode;
            }
            GL_FOG_DENSITY => {
                // NaN is refused too (Mesa stores it).
                check_value(v[0] >= 0.0)?;
                self.density = v[0];
            }
            GL_FOG_COORDINATE_SOURCE => {
                let source = v[0] as GLenum;
                check_enum(v[0] >= 0.0 && matches!(source, GL_FRAGMENT_DEPTH | GL_FOG_COORDINATE))?;
                self.coord_source = source;
            }
            GL_FOG_START => self.start = v[0],
            GL_FOG_END => self.end = v[0],
            // Colour index mode does not exist here: accepted, unused.
            GL_FOG_INDEX => {}
            GL_FOG_COLOR if !scalar => {
                self.color = Vec4::new(v[0], v[1], v[2], v[3]);
                self.color = Vec4::from_array(self.color.to_array().map(clamp01));
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blend_func_rejects_what_is_no_factor_and_keeps_the_old_one() {
        let mut b = BlendState::default();
        assert_eq!(b.set_func(GL_SRC_ALPHA, GL_LESS), Err(GlError::InvalidEnum));
        assert_eq!((b.src_rgb, b.dst_rgb), (GL_ONE, GL_ZERO));
        assert_eq!(b.set_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), Ok(()));
        assert_eq!((b.src_alpha, b.dst_alpha), (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
        assert_eq!(b.set_equation(GL_ADD), Err(GlError::InvalidEnum));
        assert_eq!(b.equation_rgb, GL_FUNC_ADD);
    }

    #[test]
    fn alpha_reference_and_fog_values() {
        let mut a = AlphaTest::default();
        a.set(GL_GREATER, 1.5).unwrap();
        assert_eq!(a.reference, 1.0);
        assert_eq!(a.set(GL_ZERO, 0.5), Err(GlError::InvalidEnum));
        let mut f = FogState::default();
        assert_eq!(f.set(GL_FOG_DENSITY, &[-1.0], true), Err(GlError::InvalidValue));
        assert_eq!(f.set(GL_FOG_MODE, &[GL_LINEAR as f32], true), Ok(()));
        assert_eq!(f.mode, GL_LINEAR);
        assert_eq!(f.set(GL_FOG_MODE, &[GL_LESS as f32], true), Err(GlError::InvalidEnum));
        assert_eq!(
            f.set(GL_FOG_COLOR, &[1.0, 0.5, 0.0, 1.0], true),
            Err(GlError::InvalidEnum)
        );
        f.set(GL_FOG_COLOR, &[2.0, 0.5, -1.0, 1.0], false).unwrap();
        assert_eq!(f.color, Vec4::new(1.0, 0.5, 0.0, 1.0));
    }
}
