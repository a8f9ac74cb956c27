//! Vertex transformation (OpenGL 1.5 §2.11): object coordinates to eye and
//! clip coordinates, normals by the inverse transpose of the modelview, and
//! the per-vertex lighting call.

use glam::{Mat3, Mat4, Vec3, Vec4, Vec4Swizzles};

use super::Vertex;
use super::light::LightSetup;
use crate::gl::lighting::Lighting;

/// How eye-space normals are scaled before lighting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NormalScaling {
    None,
    /// `GL_RESCALE_NORMAL` (without `GL_NORMALIZE`): multiply by this factor.
    Rescale(f32),
    /// `GL_NORMALIZE`.
    Normalize,
}

/// The per-vertex work for the current state.
#[derive(Clone, Debug)]
pub struct VertexSetup {
    pub mvp: Mat4,
    pub modelview: Mat4,
    /// Inverse transpose of the modelview's upper 3×3.
    pub normal_matrix: Mat3,
    pub normal_scaling: NormalScaling,
    /// `None` when lighting is off: vertices keep the current colour.
    pub lighting: Option<LightSetup>,
}

/// The attributes current when `glVertex` is called.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub secondary_color: Vec4,
    pub normal: Vec3,
    pub texcoord: Vec4,
    pub edge_flag: bool,
}

impl Default for CurrentAttribs {
    fn default() -> Self {
        CurrentAttribs {
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            normal: Vec3::Z,
            texcoord: Vec4::new(0.0, 0.0, 0.0, 1.0),
            edge_flag: true,
        }
    }
}

impl VertexSetup {
    pub fn new(modelview: &Mat4, projection: &Mat4, lighting: &Lighting) -> VertexSetup {
        let upper = Mat3::from_mat4(*modelview);
        // A singular modelview has no inverse; keep normals as they are then.
        let inverse = if upper.determinant() != 0.0 {
            upper.inverse()
        } else {
            Mat3::IDENTITY
        };
        let normal_scaling = if lighting.normalize {
            NormalScaling::Normalize
        } else if lighting.rescale_normal {
            // The length of the inverse's third row (the spec's m31..m33).
            let row = inverse.row(2);
            let len = row.length();
            NormalScaling::Rescale(if len > 0.0 { 1.0 / len } else { 1.0 })
        } else {
            NormalScaling::None
        };
        VertexSetup {
            mvp: *projection * *modelview,
            modelview: *modelview,
            normal_matrix: inverse.transpose(),
            normal_scaling,
            lighting: lighting.enabled.then(|| LightSetup::new(lighting)),
        }
    }

    /// Transforms and lights one vertex.
    pub fn process(&self, object: Vec4, current: &CurrentAttribs, lighting: &Lighting) -> Vertex {
        let clip = self.mvp * object;
        let (color, secondary) = match &self.lighting {
            None => ([super::light::clamp_unit(current.color); 2], [Vec4::ZERO; 2]),
            Some(light) => {
                let eye = if light.needs_eye_position {
                    let e = self.modelview * object;
                    if e.w != 0.0 && e.w != 1.0 {
                        e.xyz() / e.w
                    } else {
                        e.xyz()
                    }
                } else {
                    Vec3::ZERO
                };
                let n = self.normal_matrix * current.normal;
                let n = match self.normal_scaling {
                    NormalScaling::None => n,
                    NormalScaling::Rescale(f) => n * f,
                    NormalScaling::Normalize => {
                        let len2 = n.length_squared();
                        if len2 > 0.0 { n / len2.sqrt() } else { n }
                    }
                };
                let front = light.shade(&lighting.material[0], eye, n);
                let back = if light.two_side {
                    light.shade(&lighting.material[1], eye, -n)
                } else {
                    front
                };
                ([front.primary, back.primary], [front.secondary, back.secondary])
            }
        };
        Vertex {
            clip,
            color,
            secondary,
            texcoord: current.texcoord,
            edge: current.edge_flag,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normals_use_inverse_transpose() {
        // Non-uniform scale: a normal (1,1,0)/√2 of the plane x + y = c
        // becomes proportional to (1/2, 1, 0) under scale (2, 1, 1).
        let mv = Mat4::from_scale(Vec3::new(2.0, 1.0, 1.0));
        let setup = VertexSetup::new(&mv, &Mat4::IDENTITY, &Lighting::default());
        let n = setup.normal_matrix * Vec3::new(1.0, 1.0, 0.0);
        assert!((n.x * 2.0 - n.y).abs() < 1e-6);
    }

    #[test]
    fn rescale_factor_undoes_uniform_scale() {
        let mut l = Lighting::default();
        l.rescale_normal = true;
        let setup = VertexSetup::new(&Mat4::from_scale(Vec3::splat(4.0)), &Mat4::IDENTITY, &l);
        match setup.normal_scaling {
            NormalScaling::Rescale(f) => assert!((f - 4.0).abs() < 1e-5),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn unlit_vertex_keeps_current_colour() {
        let setup = VertexSetup::new(&Mat4::IDENTITY, &Mat4::IDENTITY, &Lighting::default());
        let cur = CurrentAttribs {
            color: Vec4::new(0.1, 0.2, 0.3, 0.4),
            ..Default::default()
        };
        let v = setup.process(Vec4::new(1.0, 2.0, 3.0, 1.0), &cur, &Lighting::default());
        assert_eq!(v.color, [cur.color; 2]);
        assert_eq!(v.clip, Vec4::new(1.0, 2.0, 3.0, 1.0));
    }
}
