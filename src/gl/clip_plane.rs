//! User clip planes (OpenGL 1.5 §2.12): `glClipPlane`, `glGetClipPlane`
//! and the `GL_CLIP_PLANEi` capabilities.
//!
//! A plane is given in object coordinates and stored in eye coordinates:
//! `(p1 p2 p3 p4) M⁻¹` with `M` the modelview current at the call. The
//! equation is rounded to single precision first and the result kept in
//! single precision, as Mesa stores it (so `glGetClipPlane` answers what
//! Mesa does). A singular modelview has no inverse; Mesa then uses the
//! identity, and so does softgl.

use glam::{DMat4, Mat4, Vec4};

use super::error::{GlError, GlResult};
use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// `GL_MAX_CLIP_PLANES`: Mesa 22.3 answers 8 on llvmpipe and softpipe (the
/// spec's minimum is 6); planes 6 and 7 have no names in GL 1.x headers and
/// are `GL_CLIP_PLANE0 + 6` and `+ 7`.
pub const MAX_CLIP_PLANES: usize = 8;

/// The last `GL_CLIP_PLANEi`.
pub const GL_CLIP_PLANE_LAST: GLenum = GL_CLIP_PLANE0 + MAX_CLIP_PLANES as GLenum - 1;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClipPlanes {
    /// The equations in eye coordinates (all zero initially).
    pub eye: [Vec4; MAX_CLIP_PLANES],
    pub enabled: [bool; MAX_CLIP_PLANES],
    /// `GL_DEPTH_CLAMP` (ARB_depth_clamp): the near and far planes do not
    /// clip, window depths are clamped to the depth range instead.
    pub depth_clamp: bool,
}

/// `GL_DEPTH_CLAMP` (ARB_depth_clamp, `GL_DEPTH_CLAMP_NV` too).
pub use crate::abi::glext::GL_DEPTH_CLAMP;

/// The index of `GL_CLIP_PLANEi`, or `GL_INVALID_ENUM`.
pub fn plane_index(plane: GLenum) -> GlResult<usize> {
    let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
    if i < MAX_CLIP_PLANES {
        Ok(i)
    } else {
        Err(GlError::InvalidEnum)
    }
}

impl ClipPlanes {
    /// `glClipPlane`: `equation` in object coordinates under `modelview`.
    pub fn set(&mut self, plane: GLenum, equation: [f64; 4], modelview: &Mat4) -> GlResult {
        let i = plane_index(plane)?;
        let p = Vec4::from_array(equation.map(|c| c as f32)).as_dvec4();
        let m = modelview.as_dmat4();
        let det = m.determinant();
        let inverse = if det != 0.0 && det.is_finite() {
            m.inverse()
        } else {
            DMat4::IDENTITY
        };
        // The row vector p times M⁻¹ is (M⁻¹)ᵀ p.
        self.eye[i] = (inverse.transpose() * p).as_vec4();
        Ok(())
    }

    /// `glGetClipPlane`: the equation in eye coordinates.
    pub fn get(&self, plane: GLenum) -> GlResult<[f64; 4]> {
        let i = plane_index(plane)?;
        Ok(self.eye[i].as_dvec4().to_array())
    }

    /// The enabled planes' eye-space equations, for the pipeline.
    pub fn active(&self) -> UserPlanes {
        let mut u = UserPlanes::default();
        for (eq, on) in self.eye.iter().zip(self.enabled) {
            if on {
                u.planes[u.len] = *eq;
                u.len += 1;
            }
        }
        u
    }
}

/// The enabled user clip planes in eye coordinates: a point (homogeneous
/// eye coordinates) is kept where `dot(plane, eye) >= 0` for each.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UserPlanes {
    pub planes: [Vec4; MAX_CLIP_PLANES],
    pub len: usize,
}

impl UserPlanes {
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn iter(&self) -> impl Iterator<Item = &Vec4> {
        self.planes[..self.len].iter()
    }

    /// Whether a point with these eye coordinates is inside every plane.
    #[inline]
    pub fn contains(&self, eye: Vec4) -> bool {
        self.iter().all(|p| p.dot(eye) >= 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn planes_are_stored_in_eye_coordinates() {
        // Under a translation by (0, 0, -5), the object-space plane z >= 0
        // is the eye-space plane z >= -5, i.e. (0, 0, 1, 5).
        let mut c = ClipPlanes::default();
        let mv = Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0));
        c.set(GL_CLIP_PLANE2, [0.0, 0.0, 1.0, 0.0], &mv).unwrap();
        assert_eq!(c.get(GL_CLIP_PLANE2).unwrap(), [0.0, 0.0, 1.0, 5.0]);
        // A point keeps its side of the plane through the transform.
        let object = Vec4::new(0.3, -2.0, 0.25, 1.0);
        assert!((c.eye[2].dot(mv * object) - 0.25).abs() < 1e-6);
        assert_eq!(c.set(GL_CLIP_PLANE0 + 8, [0.0; 4], &mv), Err(GlError::InvalidEnum));
        assert_eq!(c.get(GL_CLIP_PLANE0 - 1), Err(GlError::InvalidEnum));
    }

    #[test]
    fn a_singular_modelview_uses_the_identity() {
        let mut c = ClipPlanes::default();
        c.set(GL_CLIP_PLANE0, [1.0, 2.0, 3.0, 4.0], &Mat4::ZERO).unwrap();
        assert_eq!(c.get(GL_CLIP_PLANE0).unwrap(), [1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn only_enabled_planes_are_active() {
        let mut c = ClipPlanes::default();
        c.eye[3] = Vec4::X;
        c.eye[5] = Vec4::Y;
        c.enabled[5] = true;
        let a = c.active();
        assert_eq!(a.len, 1);
        assert!(a.contains(Vec4::new(-1.0, 0.5, 0.0, 1.0)));
        assert!(!a.contains(Vec4::new(1.0, -0.5, 0.0, 1.0)));
    }
}
