//! Point parameters (OpenGL 1.5 §3.3, GL 1.4's `glPointParameter`, as
//! `GL_ARB_point_parameters` and `GL_EXT_point_parameters` had them): the
//! derived size's bounds, its distance attenuation and the fade threshold.

use super::error::{GlError, GlResult, check_value};
use super::polygon::MAX_POINT_SIZE;
use crate::abi::glext::{
    GL_POINT_DISTANCE_ATTENUATION, GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_SIZE_MAX, GL_POINT_SIZE_MIN,
};
use crate::abi::types::GLenum;
use crate::pipeline::transform::PointAttenuation;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointParams {
    pub size_min: f32,
    pub size_max: f32,
    pub fade_threshold: f32,
    /// The constant, linear and quadratic coefficients (a, b, c).
    pub attenuation: [f32; 3],
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            size_min: 0.0,
            size_max: MAX_POINT_SIZE,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

impl PointParams {
    /// `glPointParameterf{v}`/`i{v}`: `values` holds what the pointer
    /// holds, one value or three. The scalar forms (`vector` false) take no
    /// vector parameter (§2.14's rule for glLight applies: the spec names
    /// only the three sizes for them; Mesa accepts the attenuation too).
    pub fn set(&mut self, pname: GLenum, values: &[f32], vector: bool) -> GlResult {
        match pname {
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => {
                let v = values[0];
                check_value(v >= 0.0)?;
                match pname {
                    GL_POINT_SIZE_MIN => self.size_min = v,
                    GL_POINT_SIZE_MAX => self.size_max = v,
                    _ => self.fade_threshold = v,
                }
                Ok(())
            }
            GL_POINT_DISTANCE_ATTENUATION if vector && values.len() >= 3 => {
                self.attenuation = [values[0], values[1], values[2]];
                Ok(())
            }
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// How many values `glPointParameter*v` reads for `pname` (0: not a
    /// point parameter).
    pub fn count(pname: GLenum) -> usize {
        match pname {
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => 1,
            GL_POINT_DISTANCE_ATTENUATION => 3,
            _ => 0,
        }
    }

    /// The per-vertex size computation, when the attenuation is not the
    /// default's constant 1 (then the size is the same for every vertex).
    pub fn attenuation_setup(&self, size: f32) -> Option<PointAttenuation> {
        (self.attenuation != [1.0, 0.0, 0.0]).then_some(PointAttenuation {
            size,
            coefficients: self.attenuation,
        })
    }

    /// The size a point of derived size `derived` is rasterized at: the
    /// derived size clamped to [min, max] (with or without attenuation).
    /// The fade threshold only matters with multisampling (§3.3), and
    /// softgl has no sample buffers: it is state only, as in both Mesa
    /// drivers without sample buffers.
    pub fn clamped(&self, derived: f32) -> f32 {
        clamp_size(derived, self.size_min, self.size_max)
    }
}

/// `size` clamped to [min, max] (max wins when min > max, as in Mesa,
/// which applies the max last).
fn clamp_size(size: f32, min: f32, max: f32) -> f32 {
    let s = if size.is_nan() { 0.0 } else { size };
    s.max(min).min(max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abi::gl::GL_POINT_SIZE;

    #[test]
    fn sizes_are_clamped() {
        let mut p = PointParams::default();
        assert_eq!(p.clamped(4.0), 4.0);
        p.set(GL_POINT_SIZE_MAX, &[3.0], false).unwrap();
        assert_eq!(p.clamped(4.0), 3.0);
        p.set(GL_POINT_SIZE_MIN, &[3.5], false).unwrap();
        // min > max: max wins.
        assert_eq!(p.clamped(1.0), 3.0);
        p.set(GL_POINT_FADE_THRESHOLD_SIZE, &[8.0], false).unwrap();
        assert_eq!(p.clamped(2.0), 3.0);
    }

    #[test]
    fn errors() {
        let mut p = PointParams::default();
        assert_eq!(p.set(GL_POINT_SIZE_MIN, &[-1.0], false), Err(GlError::InvalidValue));
        assert_eq!(
            p.set(GL_POINT_FADE_THRESHOLD_SIZE, &[-0.5], true),
            Err(GlError::InvalidValue)
        );
        assert_eq!(p.set(GL_POINT_SIZE, &[1.0], false), Err(GlError::InvalidEnum));
        assert_eq!(
            p.set(GL_POINT_DISTANCE_ATTENUATION, &[1.0], false),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(p.set(GL_POINT_DISTANCE_ATTENUATION, &[0.0, 1.0, 0.0], true), Ok(()));
        assert_eq!(p.attenuation, [0.0, 1.0, 0.0]);
        assert_eq!(
            p,
            PointParams {
                attenuation: [0.0, 1.0, 0.0],
                ..PointParams::default()
            }
        );
    }
}
