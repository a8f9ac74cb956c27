//! THE lighting equation (OpenGL 1.5 §2.14.1), evaluated in eye space.
//!
//! For each vertex and face:
//!
//! ```text
//! c = e_cm + a_cm·a_cs
//!     + Σ_i att_i · spot_i · [ a_cm·a_cli + (n⊙VP̂_i)·d_cm·d_cli + f_i·(n⊙ĥ_i)^s_rm · s_cm·s_cli ]
//! ```
//!
//! with x⊙y = max(x·y, 0), f_i = 1 when n·VP̂_i > 0 (else 0: no highlight on
//! a surface facing away from the light), ĥ_i = normalize(VP̂_i + VP̂_e) for a
//! local viewer or normalize(VP̂_i + (0,0,1)) for the infinite one,
//! att_i = 1/(k0 + k1·d + k2·d²) for positional lights and 1 for directional
//! ones, and spot_i = (−VP̂_i·ŝ)^exponent inside the cone (1 for cutoff 180).
//! The alpha of the result is the diffuse material's alpha.
//!
//! [`LightSetup`] is derived once per state change from `gl::lighting`: only
//! the enabled lights, their eye-space vectors normalised, attenuation and
//! spot maths present only where they change the result.

use glam::{Vec3, Vec4, Vec4Swizzles};

use crate::gl::lighting::{Lighting, Material};

/// Where a light is, in the form the equation needs.
#[derive(Clone, Copy, Debug)]
pub enum Placement {
    /// w ≠ 0: a point in eye space; `attenuation` is `None` for (1, 0, 0).
    Positional {
        position: Vec3,
        attenuation: Option<[f32; 3]>,
    },
    /// w = 0: the unit vector towards the light and, for the infinite viewer,
    /// the precomputed unit halfway vector.
    Directional { to_light: Vec3, half_infinite: Vec3 },
}

#[derive(Clone, Copy, Debug)]
pub struct Spot {
    /// Unit spot direction in eye space.
    pub direction: Vec3,
    pub exponent: f32,
    pub cos_cutoff: f32,
}

#[derive(Clone, Copy, Debug)]
pub struct EyeLight {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub placement: Placement,
    pub spot: Option<Spot>,
}

/// The lighting work for the current state.
#[derive(Clone, Debug)]
pub struct LightSetup {
    pub lights: Vec<EyeLight>,
    pub scene_ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
    /// Whether the equation needs the eye-space vertex position.
    pub needs_eye_position: bool,
}

/// A lit colour: the primary colour, and the specular part on its own when
/// `GL_SEPARATE_SPECULAR_COLOR` is on (zero otherwise).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Lit {
    pub primary: Vec4,
    pub secondary: Vec4,
}

fn normalize_or_zero(v: Vec3) -> Vec3 {
    let len2 = v.length_squared();
    if len2 > 0.0 { v / len2.sqrt() } else { v }
}

impl LightSetup {
    pub fn new(state: &Lighting) -> LightSetup {
        let lights: Vec<EyeLight> = state
            .lights
            .iter()
            .filter(|l| l.enabled)
            .map(|l| {
                let placement = if l.position.w != 0.0 {
                    let k = l.attenuation;
                    Placement::Positional {
                        position: l.position.xyz() / l.position.w,
                        attenuation: if k == [1.0, 0.0, 0.0] { None } else { Some(k) },
                    }
                } else {
                    let to_light = normalize_or_zero(l.position.xyz());
                    Placement::Directional {
                        to_light,
                        half_infinite: normalize_or_zero(to_light + Vec3::Z),
                    }
                };
                let spot = (l.spot_cutoff != 180.0).then(|| Spot {
                    direction: normalize_or_zero(l.spot_direction),
                    exponent: l.spot_exponent,
                    cos_cutoff: (f64::from(l.spot_cutoff).to_radians().cos()) as f32,
                });
                EyeLight {
                    ambient: l.ambient,
                    diffuse: l.diffuse,
                    specular: l.specular,
                    placement,
                    spot,
                }
            })
            .collect();
        let local_viewer = state.model.local_viewer;
        let needs_eye_position = local_viewer
            || lights
                .iter()
                .any(|l| matches!(l.placement, Placement::Positional { .. }));
        LightSetup {
            lights,
            scene_ambient: state.model.ambient,
            local_viewer,
            two_side: state.model.two_side,
            separate_specular: state.model.separate_specular,
            needs_eye_position,
        }
    }

    /// Lights one face: `eye` is the eye-space position (only read when
    /// [`Self::needs_eye_position`]), `n` the eye-space normal as the
    /// equation should see it (already negated for a back face).
    pub fn shade(&self, m: &Material, eye: Vec3, n: Vec3) -> Lit {
        let mut color = m.emission.xyz() + m.ambient.xyz() * self.scene_ambient.xyz();
        let mut specular_sum = Vec3::ZERO;
        let to_eye = if self.local_viewer {
            normalize_or_zero(-eye)
        } else {
            Vec3::Z
        };

        for light in &self.lights {
            let (to_light, mut factor, half_infinite) = match light.placement {
                Placement::Directional {
                    to_light,
                    half_infinite,
                } => (to_light, 1.0, Some(half_infinite)),
                Placement::Positional { position, attenuation } => {
                    let v = position - eye;
                    let d = v.length();
                    let to_light = if d > 0.0 { v / d } else { v };
                    let att = match attenuation {
                        None => 1.0,
                        Some([k0, k1, k2]) => 1.0 / (k0 + k1 * d + k2 * d * d),
                    };
                    (to_light, att, None)
                }
            };
            if let Some(spot) = &light.spot {
                let cos = (-to_light).dot(spot.direction);
                // Mesa keeps only directions strictly inside the cone.
                factor *= if cos > spot.cos_cutoff {
                    cos.max(0.0).powf(spot.exponent)
                } else {
                    0.0
                };
            }
            if factor == 0.0 {
                continue;
            }

            let mut term = m.ambient.xyz() * light.ambient.xyz();
            let n_dot_l = n.dot(to_light);
            if n_dot_l > 0.0 {
                term += n_dot_l * (m.diffuse.xyz() * light.diffuse.xyz());
                let spec_color = m.specular.xyz() * light.specular.xyz();
                if spec_color != Vec3::ZERO {
                    let h = match (self.local_viewer, half_infinite) {
                        (false, Some(h)) => h,
                        _ => normalize_or_zero(to_light + to_eye),
                    };
                    let n_dot_h = n.dot(h);
                    if n_dot_h > 0.0 || m.shininess == 0.0 {
                        let s = n_dot_h.max(0.0).powf(m.shininess) * factor * spec_color;
                        if self.separate_specular {
                            specular_sum += s;
                        } else {
                            color += s;
                        }
                    }
                }
            }
            color += factor * term;
        }

        let alpha = m.diffuse.w;
        Lit {
            primary: clamp_unit(color.extend(alpha)),
            secondary: clamp_unit(specular_sum.extend(0.0)),
        }
    }
}

/// Colour clamping (§2.14.8), before colours are interpolated: each
/// component to [0, 1]. NaN (0 × ∞ from an attenuation of 1/0, or a NaN
/// colour) becomes 1, as in llvmpipe.
#[inline]
pub fn clamp_unit(c: Vec4) -> Vec4 {
    let f = |v: f32| if v.is_nan() { 1.0 } else { v.clamp(0.0, 1.0) };
    Vec4::new(f(c.x), f(c.y), f(c.z), f(c.w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::lighting::Lighting;

    fn one_light() -> Lighting {
        let mut l = Lighting::default();
        l.enabled = true;
        l.lights[0].enabled = true;
        l.model.ambient = Vec4::new(0.0, 0.0, 0.0, 1.0);
        l
    }

    #[test]
    fn lambert_term_is_cosine() {
        let mut state = one_light();
        state.material[0].ambient = Vec4::ZERO.with_w(1.0);
        let setup = LightSetup::new(&state);
        let n = Vec3::new(0.0, (60f32).to_radians().sin(), (60f32).to_radians().cos());
        let lit = setup.shade(&state.material[0], Vec3::ZERO, n);
        assert!((lit.primary.x - 0.8 * 0.5).abs() < 1e-5, "{lit:?}");
        assert_eq!(lit.primary.w, 1.0);
    }

    #[test]
    fn no_specular_when_facing_away_from_light() {
        let mut state = one_light();
        state.material[0] = Material {
            specular: Vec4::ONE,
            shininess: 0.0,
            ..Material::default()
        };
        state.material[0].ambient = Vec4::ZERO;
        state.material[0].diffuse = Vec4::ZERO;
        let setup = LightSetup::new(&state);
        // Shininess 0: factor 1 wherever n·l > 0 ...
        assert_eq!(
            setup
                .shade(&state.material[0], Vec3::ZERO, Vec3::new(0.0, 0.6, 0.8))
                .primary
                .x,
            1.0
        );
        // ... and 0 where n·l <= 0.
        assert_eq!(setup.shade(&state.material[0], Vec3::ZERO, -Vec3::Z).primary.x, 0.0);
    }

    #[test]
    fn attenuation_scales_every_term() {
        let mut state = one_light();
        state.lights[0].position = Vec4::new(0.0, 0.0, 2.0, 1.0);
        state.lights[0].ambient = Vec4::new(1.0, 1.0, 1.0, 1.0);
        state.lights[0].attenuation = [0.0, 0.0, 1.0];
        state.material[0].diffuse = Vec4::ZERO.with_w(1.0);
        state.material[0].ambient = Vec4::new(1.0, 1.0, 1.0, 1.0);
        let setup = LightSetup::new(&state);
        let lit = setup.shade(&state.material[0], Vec3::ZERO, Vec3::Z);
        assert!((lit.primary.x - 0.25).abs() < 1e-6, "{lit:?}");
    }

    #[test]
    fn spot_cone_is_strict() {
        let mut state = one_light();
        state.lights[0].position = Vec4::new(0.0, 0.0, 1.0, 1.0);
        state.lights[0].spot_cutoff = 45.0;
        state.lights[0].spot_direction = Vec3::new(0.0, 0.0, -1.0);
        state.material[0].ambient = Vec4::ZERO;
        let setup = LightSetup::new(&state);
        let m = state.material[0];
        assert!(setup.shade(&m, Vec3::ZERO, Vec3::Z).primary.x > 0.7);
        // 60 degrees off the spot axis: outside the 45 degree cone.
        let off = Vec3::new((60f32).to_radians().tan(), 0.0, 0.0);
        assert_eq!(setup.shade(&m, off, Vec3::Z).primary.x, 0.0);
    }

    #[test]
    fn separate_specular_goes_to_secondary() {
        let mut state = one_light();
        state.model.separate_specular = true;
        state.material[0].specular = Vec4::ONE;
        state.material[0].shininess = 1.0;
        let setup = LightSetup::new(&state);
        let lit = setup.shade(&state.material[0], Vec3::ZERO, Vec3::Z);
        assert!((lit.secondary.x - 1.0).abs() < 1e-6);
        assert!((lit.primary.x - 0.8).abs() < 1e-6);
    }
}
