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
//!
//! The equation is written once, generic over the precision ([`Real`]):
//! single precision normally, double precision in the `exact` quality mode.
//! With the `phong` specular option the highlight is Phong's original
//! (v̂⊙r̂)^s_rm, r̂ = 2(n·VP̂_i)n − VP̂_i, in place of (n⊙ĥ_i)^s_rm.

use std::ops::{Add, Mul, Neg, Sub};

use glam::{DVec3, Vec3, Vec4, Vec4Swizzles};

use super::options::{Quality, RenderOptions, Specular};
use crate::gl::lighting::{Lighting, MAX_LIGHTS, Material};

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
    pub specular_model: Specular,
    /// Powers by a fast approximation (the `fast` mode; relative error
    /// below 2·10⁻³ for exponents up to 128).
    pub fast_pow: bool,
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

/// [`Lit`] in double precision (the `exact` mode).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LitF64 {
    pub primary: DVec3,
    pub alpha: f64,
    pub secondary: DVec3,
}

/// One light's terms with one face's material: a_cm·a_cli, d_cm·d_cli and
/// s_cm·s_cli, the last `None` when it is black (no highlight to compute).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightProducts<V> {
    pub ambient: V,
    pub diffuse: V,
    pub specular: Option<V>,
}

/// What the equation needs of one face's material, multiplied out with the
/// lights of a [`LightSetup`]: computed when the lights or the material
/// change ([`LightSetup::products`]), not per vertex. The products are the
/// very operations the equation made per vertex before, so the colours are
/// the same to the bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaceProducts<R: Real> {
    /// e_cm + a_cm·a_cs.
    pub base: R::V3,
    /// The diffuse material's alpha, the lit colour's.
    pub alpha: f32,
    pub shininess: R,
    /// Per enabled light, in the order of [`LightSetup::lights`].
    pub lights: [LightProducts<R::V3>; MAX_LIGHTS],
}

/// Both faces' products for the current lights and materials, kept by the
/// context while neither changes.
#[derive(Clone, Debug, PartialEq)]
pub struct MaterialProducts {
    pub front: FaceProducts<f32>,
    /// With two-sided lighting only.
    pub back: Option<FaceProducts<f32>>,
    /// The pending colour-material colour they were made with
    /// ([`Lighting::pending_color`]).
    pub tracked: Option<Vec4>,
}

impl MaterialProducts {
    pub fn new(setup: &LightSetup, lighting: &Lighting) -> MaterialProducts {
        MaterialProducts {
            front: setup.products(&lighting.effective_material(0)),
            back: setup.two_side.then(|| setup.products(&lighting.effective_material(1))),
            tracked: lighting.pending_color,
        }
    }

    /// Whether these are still the products of `lighting`'s materials,
    /// given that they are remade whenever a material is written.
    #[inline(always)]
    pub fn current_for(&self, lighting: &Lighting) -> bool {
        match (self.tracked, lighting.pending_color) {
            (None, None) => true,
            // By bits: −0 and 0 give different products, and NaN is NaN.
            (Some(a), Some(b)) => a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits),
            _ => false,
        }
    }
}

/// A floating-point type the lighting equation can be evaluated in.
pub trait Real: Copy + PartialOrd + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {
    type V3: Copy
        + Default
        + PartialEq
        + Add<Output = Self::V3>
        + Sub<Output = Self::V3>
        + Mul<Output = Self::V3>
        + Mul<Self, Output = Self::V3>
        + Neg<Output = Self::V3>;
    const ZERO: Self;
    const ONE: Self;
    fn of(v: f32) -> Self;
    fn vec(v: Vec3) -> Self::V3;
    fn dot(a: Self::V3, b: Self::V3) -> Self;
    fn sqrt(self) -> Self;
    fn powf(self, e: Self) -> Self;
    fn recip(self) -> Self;
    /// `powf`, approximated where the type has a fast form.
    fn fast_powf(self, e: Self) -> Self {
        self.powf(e)
    }
}

impl Real for f32 {
    type V3 = Vec3;
    const ZERO: f32 = 0.0;
    const ONE: f32 = 1.0;
    #[inline(always)]
    fn of(v: f32) -> f32 {
        v
    }
    #[inline(always)]
    fn vec(v: Vec3) -> Vec3 {
        v
    }
    #[inline(always)]
    fn dot(a: Vec3, b: Vec3) -> f32 {
        a.dot(b)
    }
    #[inline(always)]
    fn sqrt(self) -> f32 {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn powf(self, e: f32) -> f32 {
        f32::powf(self, e)
    }
    #[inline(always)]
    fn recip(self) -> f32 {
        1.0 / self
    }
    #[inline(always)]
    fn fast_powf(self, e: f32) -> f32 {
        fast_pow(self, e)
    }
}

/// x^e for x ≥ 0 as 2^(e·log2 x), each by a short series: log2 from the
/// exponent bits and 2·atanh((m−1)/(m+1)) of the mantissa m, 2^f by its
/// Taylor polynomial.
#[inline]
pub fn fast_pow(x: f32, e: f32) -> f32 {
    if e == 0.0 {
        return 1.0;
    }
    if x <= 0.0 {
        return 0.0;
    }
    let bits = x.to_bits();
    let exponent = ((bits >> 23) & 0xff) as i32 - 127;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    let log2_m = s * (2.885_39 + s2 * (0.961_797 + s2 * (0.577_078 + s2 * 0.412_199)));
    let y = e * (exponent as f32 + log2_m);
    if y < -126.0 {
        return 0.0;
    }
    let i = y.floor();
    let f = (y - i) * std::f32::consts::LN_2;
    let p = 1.0 + f * (1.0 + f * (0.5 + f * (1.0 / 6.0 + f * (1.0 / 24.0 + f * (1.0 / 120.0 + f * (1.0 / 720.0))))));
    p * f32::from_bits(((i as i32 + 127) as u32) << 23)
}

impl Real for f64 {
    type V3 = DVec3;
    const ZERO: f64 = 0.0;
    const ONE: f64 = 1.0;
    #[inline(always)]
    fn of(v: f32) -> f64 {
        f64::from(v)
    }
    #[inline(always)]
    fn vec(v: Vec3) -> DVec3 {
        v.as_dvec3()
    }
    #[inline(always)]
    fn dot(a: DVec3, b: DVec3) -> f64 {
        a.dot(b)
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn powf(self, e: f64) -> f64 {
        f64::powf(self, e)
    }
    #[inline(always)]
    fn recip(self) -> f64 {
        1.0 / self
    }
}

#[inline(always)]
fn normalized<R: Real>(v: R::V3) -> R::V3 {
    let len2 = R::dot(v, v);
    if len2 > R::ZERO { v * len2.sqrt().recip() } else { v }
}

#[inline(always)]
fn max0<R: Real>(v: R) -> R {
    if v > R::ZERO { v } else { R::ZERO }
}

fn normalize_or_zero(v: Vec3) -> Vec3 {
    normalized::<f32>(v)
}

impl LightSetup {
    pub fn new(state: &Lighting, options: &RenderOptions) -> LightSetup {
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
            specular_model: options.specular,
            fast_pow: options.quality == Quality::Fast,
            needs_eye_position,
        }
    }

    /// The products of `m` with the enabled lights, in precision `R`.
    pub fn products<R: Real>(&self, m: &Material) -> FaceProducts<R> {
        let v = |c: Vec4| R::vec(c.xyz());
        let mut lights = [LightProducts::default(); MAX_LIGHTS];
        for (p, light) in lights.iter_mut().zip(&self.lights) {
            // Multiplied in single precision (and only then widened), as
            // the equation always has.
            let specular = m.specular.xyz() * light.specular.xyz();
            *p = LightProducts {
                ambient: v(m.ambient) * v(light.ambient),
                diffuse: v(m.diffuse) * v(light.diffuse),
                specular: (specular != Vec3::ZERO).then(|| R::vec(specular)),
            };
        }
        FaceProducts {
            base: v(m.emission) + v(m.ambient) * v(self.scene_ambient),
            alpha: m.diffuse.w,
            shininess: R::of(m.shininess),
            lights,
        }
    }

    /// Lights one face of material `m`: `eye` is the eye-space position
    /// (only read when [`Self::needs_eye_position`]), `n` the eye-space
    /// normal as the equation should see it (already negated for a back
    /// face).
    #[inline(always)]
    pub fn shade(&self, m: &Material, eye: Vec3, n: Vec3) -> Lit {
        self.shade_products(&self.products(m), eye, n)
    }

    /// [`Self::shade`] with the material's products already made. Always
    /// inlined into the vertex stage, for the reason
    /// `VertexSetup::window_clipped` is.
    #[inline(always)]
    pub fn shade_products(&self, p: &FaceProducts<f32>, eye: Vec3, n: Vec3) -> Lit {
        let (color, specular) = self.equation::<f32>(p, eye, n);
        Lit {
            primary: clamp_unit(color.extend(p.alpha)),
            secondary: clamp_unit(specular.extend(0.0)),
        }
    }

    /// [`Self::shade`] in double precision.
    pub fn shade_f64(&self, m: &Material, eye: DVec3, n: DVec3) -> LitF64 {
        let p = self.products::<f64>(m);
        let (color, specular) = self.equation::<f64>(&p, eye, n);
        LitF64 {
            primary: color.map(clamp_unit_f64),
            alpha: clamp_unit_f64(f64::from(p.alpha)),
            secondary: specular.map(clamp_unit_f64),
        }
    }

    #[inline(always)]
    pub(crate) fn pow<R: Real>(&self, x: R, e: R) -> R {
        if self.fast_pow { x.fast_powf(e) } else { x.powf(e) }
    }

    /// The lighting equation: the primary colour and, with separate
    /// specular, the specular sum (both unclamped), for the face whose
    /// material products are `p`.
    #[inline(always)]
    fn equation<R: Real>(&self, p: &FaceProducts<R>, eye: R::V3, n: R::V3) -> (R::V3, R::V3) {
        let zero = R::vec(Vec3::ZERO);
        let mut color = p.base;
        let mut specular_sum = zero;
        let to_eye = if self.local_viewer {
            normalized::<R>(-eye)
        } else {
            R::vec(Vec3::Z)
        };

        // By index (a zip of the two cost a tenth of the equation).
        for i in 0..self.lights.len().min(MAX_LIGHTS) {
            let (light, products) = (&self.lights[i], &p.lights[i]);
            let (to_light, mut factor, half_infinite) = match light.placement {
                Placement::Directional {
                    to_light,
                    half_infinite,
                } => (R::vec(to_light), R::ONE, Some(half_infinite)),
                Placement::Positional { position, attenuation } => {
                    let d_vec = R::vec(position) - eye;
                    let d = R::dot(d_vec, d_vec).sqrt();
                    let to_light = if d > R::ZERO { d_vec * d.recip() } else { d_vec };
                    let att = match attenuation {
                        None => R::ONE,
                        Some([k0, k1, k2]) => (R::of(k0) + R::of(k1) * d + R::of(k2) * d * d).recip(),
                    };
                    (to_light, att, None)
                }
            };
            if let Some(spot) = &light.spot {
                let cos = R::dot(-to_light, R::vec(spot.direction));
                // Mesa keeps only directions strictly inside the cone.
                factor = factor
                    * if cos > R::of(spot.cos_cutoff) {
                        self.pow(max0(cos), R::of(spot.exponent))
                    } else {
                        R::ZERO
                    };
            }
            if factor == R::ZERO {
                continue;
            }

            let mut term = products.ambient;
            let n_dot_l = R::dot(n, to_light);
            if n_dot_l > R::ZERO {
                term = term + products.diffuse * n_dot_l;
                if let Some(spec_color) = products.specular {
                    // The cosine the shininess exponent applies to.
                    let cos = match self.specular_model {
                        Specular::Blinn => {
                            let h = match (self.local_viewer, half_infinite) {
                                (false, Some(h)) => R::vec(h),
                                _ => normalized::<R>(to_light + to_eye),
                            };
                            R::dot(n, h)
                        }
                        Specular::Phong => {
                            let r = n * (n_dot_l + n_dot_l) - to_light;
                            R::dot(r, to_eye)
                        }
                    };
                    let shininess = p.shininess;
                    if cos > R::ZERO || shininess == R::ZERO {
                        let s = spec_color * (self.pow(max0(cos), shininess) * factor);
                        if self.separate_specular {
                            specular_sum = specular_sum + s;
                        } else {
                            color = color + s;
                        }
                    }
                }
            }
            color = color + term * factor;
        }
        (color, specular_sum)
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

/// [`clamp_unit`] for one double-precision component.
#[inline]
fn clamp_unit_f64(v: f64) -> f64 {
    if v.is_nan() { 1.0 } else { v.clamp(0.0, 1.0) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::lighting::Lighting;

    fn one_light() -> Lighting {
        let mut l = Lighting {
            enabled: true,
            ..Lighting::default()
        };
        l.lights[0].enabled = true;
        l.model.ambient = Vec4::new(0.0, 0.0, 0.0, 1.0);
        l
    }

    #[test]
    fn lambert_term_is_cosine() {
        let mut state = one_light();
        state.material[0].ambient = Vec4::ZERO.with_w(1.0);
        let setup = LightSetup::new(&state, &RenderOptions::default());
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
        let setup = LightSetup::new(&state, &RenderOptions::default());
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
        let setup = LightSetup::new(&state, &RenderOptions::default());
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
        let setup = LightSetup::new(&state, &RenderOptions::default());
        let m = state.material[0];
        assert!(setup.shade(&m, Vec3::ZERO, Vec3::Z).primary.x > 0.7);
        // 60 degrees off the spot axis: outside the 45 degree cone.
        let off = Vec3::new((60f32).to_radians().tan(), 0.0, 0.0);
        assert_eq!(setup.shade(&m, off, Vec3::Z).primary.x, 0.0);
    }

    #[test]
    fn fast_pow_is_close() {
        let mut worst = 0.0f32;
        for i in 1..=1000 {
            let x = i as f32 / 1000.0;
            for e in [0.5f32, 1.0, 2.0, 7.5, 30.0, 64.0, 128.0] {
                let (want, got) = (x.powf(e), fast_pow(x, e));
                if want > 1e-6 {
                    worst = worst.max((got - want).abs() / want);
                }
            }
        }
        assert!(worst < 2e-3, "worst relative error {worst}");
        assert_eq!(fast_pow(0.0, 3.0), 0.0);
        assert_eq!(fast_pow(0.3, 0.0), 1.0);
    }

    #[test]
    fn phong_specular_reflects_the_light() {
        // Light 30 degrees off the normal, viewer along it (infinite): the
        // halfway vector is 15 degrees off, the reflection 30 degrees.
        let mut state = one_light();
        let a = 30f32.to_radians();
        state.lights[0].position = Vec4::new(a.sin(), 0.0, a.cos(), 0.0);
        state.material[0] = Material {
            specular: Vec4::ONE,
            shininess: 1.0,
            ambient: Vec4::ZERO,
            diffuse: Vec4::ZERO.with_w(1.0),
            ..Material::default()
        };
        let m = state.material[0];
        let blinn = LightSetup::new(&state, &RenderOptions::default()).shade(&m, Vec3::ZERO, Vec3::Z);
        let phong = RenderOptions {
            specular: Specular::Phong,
            ..RenderOptions::default()
        };
        let phong = LightSetup::new(&state, &phong).shade(&m, Vec3::ZERO, Vec3::Z);
        assert!((blinn.primary.x - 15f32.to_radians().cos()).abs() < 1e-5, "{blinn:?}");
        assert!((phong.primary.x - 30f32.to_radians().cos()).abs() < 1e-5, "{phong:?}");
    }

    #[test]
    fn double_precision_agrees_with_single() {
        let mut state = one_light();
        state.lights[0].position = Vec4::new(1.0, 2.0, 3.0, 1.0);
        state.lights[0].attenuation = [1.0, 0.1, 0.01];
        state.material[0].specular = Vec4::ONE;
        state.material[0].shininess = 20.0;
        state.model.local_viewer = true;
        let setup = LightSetup::new(&state, &RenderOptions::default());
        let (eye, n) = (Vec3::new(0.2, -0.1, -2.0), Vec3::new(0.3, 0.4, 0.866).normalize());
        let single = setup.shade(&state.material[0], eye, n);
        let double = setup.shade_f64(&state.material[0], eye.as_dvec3(), n.as_dvec3());
        assert!(
            (single.primary.truncate().as_dvec3() - double.primary)
                .abs()
                .max_element()
                < 1e-5
        );
    }

    #[test]
    fn separate_specular_goes_to_secondary() {
        let mut state = one_light();
        state.model.separate_specular = true;
        state.material[0].specular = Vec4::ONE;
        state.material[0].shininess = 1.0;
        let setup = LightSetup::new(&state, &RenderOptions::default());
        let lit = setup.shade(&state.material[0], Vec3::ZERO, Vec3::Z);
        assert!((lit.secondary.x - 1.0).abs() < 1e-6);
        assert!((lit.primary.x - 0.8).abs() < 1e-6);
    }
}
