//! Texture coordinate generation per vertex (OpenGL 1.5 §2.11.4): each
//! enabled coordinate of s, t, r, q replaced by a plane's value in object
//! or eye coordinates, or by the sphere-map, normal-map or reflection-map
//! function of the eye-space position and normal.

use glam::{Vec3, Vec4, Vec4Swizzles};

use crate::abi::gl::*;
use crate::gl::texgen::TexGen;

/// How one coordinate is generated.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Gen {
    Object(Vec4),
    Eye(Vec4),
    Sphere,
    Normal,
    Reflection,
}

/// The generation of the enabled coordinates, for the current state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenSetup {
    coords: [Option<Gen>; 4],
    /// Some coordinate reads the eye-space position or the normal.
    pub needs_eye: bool,
    pub needs_normal: bool,
}

impl TexGenSetup {
    /// The setup for `g`, `None` when no coordinate is generated.
    pub fn new(g: &TexGen) -> Option<TexGenSetup> {
        let coords = g.coords.map(|c| {
            c.enabled.then_some(match c.mode {
                GL_OBJECT_LINEAR => Gen::Object(c.object_plane),
                GL_SPHERE_MAP => Gen::Sphere,
                GL_NORMAL_MAP => Gen::Normal,
                GL_REFLECTION_MAP => Gen::Reflection,
                _ => Gen::Eye(c.eye_plane),
            })
        });
        if coords.iter().all(Option::is_none) {
            return None;
        }
        let any = |f: fn(&Gen) -> bool| coords.iter().flatten().any(f);
        Some(TexGenSetup {
            coords,
            needs_eye: any(|g| !matches!(g, Gen::Object(_) | Gen::Normal)),
            needs_normal: any(|g| matches!(g, Gen::Sphere | Gen::Normal | Gen::Reflection)),
        })
    }

    /// The texture coordinates `current` with the generated ones put in.
    /// `eye` and `normal` are read only when [`Self::needs_eye`] and
    /// [`Self::needs_normal`] say so (the normal as lighting sees it).
    pub fn apply(&self, current: Vec4, object: Vec4, eye: Vec4, normal: Vec3) -> Vec4 {
        // The reflection of the unit eye-to-vertex vector about the normal.
        let reflect = || {
            let u = eye.xyz().normalize_or_zero();
            u - 2.0 * normal * normal.dot(u)
        };
        let mut out = current.to_array();
        for (k, g) in self.coords.iter().enumerate() {
            let Some(g) = g else { continue };
            out[k] = match g {
                Gen::Object(p) => p.dot(object),
                Gen::Eye(p) => p.dot(eye),
                Gen::Sphere => {
                    let r = reflect();
                    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
                    let c = if k == 0 { r.x } else { r.y };
                    if m > 0.0 { c / m + 0.5 } else { 0.5 }
                }
                Gen::Normal => normal[k],
                Gen::Reflection => reflect()[k],
            };
        }
        Vec4::from_array(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::texgen::TexGen;

    #[test]
    fn planes_and_maps() {
        let mut g = TexGen::default();
        assert_eq!(TexGenSetup::new(&g), None);
        g.coords[0].enabled = true;
        g.coords[0].mode = GL_OBJECT_LINEAR;
        g.coords[0].object_plane = Vec4::new(1.0, 2.0, 0.0, 0.5);
        g.coords[1].enabled = true;
        g.coords[1].mode = GL_SPHERE_MAP;
        let s = TexGenSetup::new(&g).unwrap();
        assert!(s.needs_eye && s.needs_normal);
        // Looking straight at a surface facing the eye: the sphere map's
        // centre (r = (0, 0, 1)).
        let t = s.apply(
            Vec4::new(9.0, 9.0, 9.0, 1.0),
            Vec4::new(1.0, 1.0, 0.0, 1.0),
            Vec4::new(0.0, 0.0, -5.0, 1.0),
            Vec3::Z,
        );
        assert_eq!(t, Vec4::new(3.5, 0.5, 9.0, 1.0));
    }
}
