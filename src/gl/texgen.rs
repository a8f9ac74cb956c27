//! Texture coordinate generation (OpenGL 1.5 §2.11.4): `glTexGen`,
//! `glGetTexGen` and the `GL_TEXTURE_GEN_S`…`Q` capabilities.
//!
//! An eye plane is stored in eye coordinates: `(p1 p2 p3 p4) M⁻¹` with `M`
//! the modelview current at the call (as clip planes are, and with the same
//! rule for a singular modelview: the identity, as Mesa has it).

use glam::{DMat4, Mat4, Vec4};

use super::error::{GlError, GlResult, check_enum};
use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// The generation of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoordGen {
    pub enabled: bool,
    /// `GL_TEXTURE_GEN_MODE`.
    pub mode: GLenum,
    pub object_plane: Vec4,
    /// In eye coordinates.
    pub eye_plane: Vec4,
}

/// The four coordinates' generation, s, t, r, q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    pub coords: [CoordGen; 4],
}

impl Default for TexGen {
    fn default() -> Self {
        // The initial planes: s = x, t = y, r = q = 0 (§2.11.4).
        let plane = |k: usize| match k {
            0 => Vec4::X,
            1 => Vec4::Y,
            _ => Vec4::ZERO,
        };
        TexGen {
            coords: std::array::from_fn(|k| CoordGen {
                enabled: false,
                mode: GL_EYE_LINEAR,
                object_plane: plane(k),
                eye_plane: plane(k),
            }),
        }
    }
}

/// The index of `GL_S`…`GL_Q`, or `GL_INVALID_ENUM`.
pub fn coord_index(coord: GLenum) -> GlResult<usize> {
    match coord {
        GL_S..=GL_Q => Ok((coord - GL_S) as usize),
        _ => Err(GlError::InvalidEnum),
    }
}

/// The index of `GL_TEXTURE_GEN_S`…`Q` as a capability.
pub fn capability_index(cap: GLenum) -> Option<usize> {
    (GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q)
        .contains(&cap)
        .then(|| (cap - GL_TEXTURE_GEN_S) as usize)
}

/// The number of values a `glTexGen` parameter takes.
pub fn param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_TEXTURE_GEN_MODE => Some(1),
        GL_OBJECT_PLANE | GL_EYE_PLANE => Some(4),
        _ => None,
    }
}

impl TexGen {
    /// `glTexGen*v`, the values as doubles (`glTexGen{ifd}` passes its
    /// value and three zeros: given a plane name, it sets the plane
    /// (param, 0, 0, 0), as Mesa does).
    pub fn set(&mut self, coord: GLenum, pname: GLenum, v: &[f64], modelview: &Mat4) -> GlResult {
        let k = coord_index(coord)?;
        let c = &mut self.coords[k];
        match pname {
            GL_TEXTURE_GEN_MODE => {
                let mode = v[0] as GLenum;
                let ok = match mode {
                    GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
                    // The sphere map makes s and t only; the cube-map
                    // vectors s, t and r (§2.11.4).
                    GL_SPHERE_MAP => k < 2,
                    GL_NORMAL_MAP | GL_REFLECTION_MAP => k < 3,
                    _ => false,
                };
                check_enum(v[0] >= 0.0 && ok)?;
                c.mode = mode;
            }
            GL_OBJECT_PLANE => {
                c.object_plane = Vec4::from_array([v[0], v[1], v[2], v[3]].map(|x| x as f32));
            }
            GL_EYE_PLANE => {
                let p = Vec4::from_array([v[0], v[1], v[2], v[3]].map(|x| x as f32)).as_dvec4();
                let m = modelview.as_dmat4();
                let det = m.determinant();
                let inverse = if det != 0.0 && det.is_finite() {
                    m.inverse()
                } else {
                    DMat4::IDENTITY
                };
                c.eye_plane = (inverse.transpose() * p).as_vec4();
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// `glGetTexGen*v`: the values, and whether they are an enum.
    pub fn get(&self, coord: GLenum, pname: GLenum) -> GlResult<(Vec<f64>, bool)> {
        let c = &self.coords[coord_index(coord)?];
        let plane = |p: Vec4| p.as_dvec4().to_array().to_vec();
        Ok(match pname {
            GL_TEXTURE_GEN_MODE => (vec![f64::from(c.mode)], true),
            GL_OBJECT_PLANE => (plane(c.object_plane), false),
            GL_EYE_PLANE => (plane(c.eye_plane), false),
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modes_per_coordinate_and_eye_planes() {
        let mut g = TexGen::default();
        let id = Mat4::IDENTITY;
        let mode = |m: GLenum| [f64::from(m)];
        assert_eq!(
            g.set(GL_R, GL_TEXTURE_GEN_MODE, &mode(GL_SPHERE_MAP), &id),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            g.set(GL_Q, GL_TEXTURE_GEN_MODE, &mode(GL_NORMAL_MAP), &id),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(g.set(GL_R, GL_TEXTURE_GEN_MODE, &mode(GL_REFLECTION_MAP), &id), Ok(()));
        assert_eq!(
            g.set(GL_S, GL_TEXTURE_ENV_MODE, &[1.0, 0.0, 0.0, 0.0], &id),
            Err(GlError::InvalidEnum)
        );
        // Set under a translation by (2, 0, 0): the plane x = 0 becomes x = 2.
        let m = Mat4::from_translation(glam::Vec3::new(2.0, 0.0, 0.0));
        g.set(GL_S, GL_EYE_PLANE, &[1.0, 0.0, 0.0, 0.0], &m).unwrap();
        assert_eq!(g.coords[0].eye_plane, Vec4::new(1.0, 0.0, 0.0, -2.0));
        assert_eq!(g.get(GL_T, GL_OBJECT_PLANE).unwrap().0, vec![0.0, 1.0, 0.0, 0.0]);
        assert_eq!(g.get(0x1234, GL_OBJECT_PLANE), Err(GlError::InvalidEnum));
    }
}
