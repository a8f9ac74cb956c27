//! Lighting state (OpenGL 1.5 §2.14): lights, the light model, front and
//! back materials and colour material, with the commands that set and read
//! them. The equation that uses this state is in `pipeline::light`.

use glam::{Mat4, Vec3, Vec4};

use super::error::{GlError, GlResult, check_enum, check_value};
use crate::abi::gl::*;
use crate::abi::types::GLenum;

pub const MAX_LIGHTS: usize = 8;

#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    pub enabled: bool,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// In eye coordinates: transformed by the modelview at `glLight` time.
    pub position: Vec4,
    /// In eye coordinates (upper 3×3 of the modelview), not normalised.
    pub spot_direction: Vec3,
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    pub attenuation: [f32; 3],
}

impl Light {
    fn new(index: usize) -> Self {
        let white = if index == 0 {
            Vec4::ONE
        } else {
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        };
        Light {
            enabled: false,
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white,
            specular: white,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    pub shininess: f32,
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

/// Which faces a material command addresses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Faces {
    Front,
    Back,
    Both,
}

impl Faces {
    pub fn from_gl(face: GLenum) -> GlResult<Faces> {
        match face {
            GL_FRONT => Ok(Faces::Front),
            GL_BACK => Ok(Faces::Back),
            GL_FRONT_AND_BACK => Ok(Faces::Both),
            _ => Err(GlError::InvalidEnum),
        }
    }

    pub fn to_gl(self) -> GLenum {
        match self {
            Faces::Front => GL_FRONT,
            Faces::Back => GL_BACK,
            Faces::Both => GL_FRONT_AND_BACK,
        }
    }

    /// The material indices (0 front, 1 back) this addresses.
    pub fn indices(self) -> &'static [usize] {
        match self {
            Faces::Front => &[0],
            Faces::Back => &[1],
            Faces::Both => &[0, 1],
        }
    }
}

/// Material properties as bits, for colour material tracking.
pub mod prop {
    pub const AMBIENT: u8 = 1;
    pub const DIFFUSE: u8 = 2;
    pub const SPECULAR: u8 = 4;
    pub const EMISSION: u8 = 8;
}

#[derive(Clone, Debug, PartialEq)]
pub struct ColorMaterial {
    pub enabled: bool,
    pub faces: Faces,
    /// `GL_COLOR_MATERIAL_PARAMETER`.
    pub mode: GLenum,
}

impl ColorMaterial {
    /// The properties the current colour sets while enabled.
    pub fn tracked(&self) -> u8 {
        match self.mode {
            GL_AMBIENT => prop::AMBIENT,
            GL_DIFFUSE => prop::DIFFUSE,
            GL_SPECULAR => prop::SPECULAR,
            GL_EMISSION => prop::EMISSION,
            _ => prop::AMBIENT | prop::DIFFUSE,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    pub enabled: bool,
    pub lights: [Light; MAX_LIGHTS],
    pub model: LightModel,
    /// Front (0) and back (1).
    pub material: [Material; 2],
    pub color_material: ColorMaterial,
    /// The colour `glColor` last gave the properties colour material
    /// tracks, not yet written into `material`: a `glColor` only notes it
    /// here, and the vertex stage takes the tracked properties from it.
    /// It is written ([`Lighting::write_pending_color`]) before the
    /// materials are read or changed otherwise, so what is observed is what
    /// writing at every `glColor` would have left (§2.14.3).
    pub pending_color: Option<Vec4>,
    pub normalize: bool,
    pub rescale_normal: bool,
    /// `GL_SHADE_MODEL` is `GL_FLAT`.
    pub flat: bool,
    /// `GL_PROVOKING_VERTEX_EXT` is `GL_FIRST_VERTEX_CONVENTION_EXT`. In
    /// no attribute group: Mesa's `glPopAttrib(GL_LIGHTING_BIT)` leaves it.
    pub flat_first: bool,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            enabled: false,
            lights: std::array::from_fn(Light::new),
            model: LightModel {
                ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
                local_viewer: false,
                two_side: false,
                separate_specular: false,
            },
            material: [Material::default(); 2],
            color_material: ColorMaterial {
                enabled: false,
                faces: Faces::Both,
                mode: GL_AMBIENT_AND_DIFFUSE,
            },
            pending_color: None,
            normalize: false,
            rescale_normal: false,
            flat: false,
            flat_first: false,
        }
    }
}

/// The index of `GL_LIGHTi`, or `InvalidEnum`.
pub fn light_index(light: GLenum) -> GlResult<usize> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    if i < MAX_LIGHTS {
        Ok(i)
    } else {
        Err(GlError::InvalidEnum)
    }
}

/// How many values `pname` takes in `glLight*v`, or `InvalidEnum`.
pub fn light_param_count(pname: GLenum) -> GlResult<usize> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => Ok(4),
        GL_SPOT_DIRECTION => Ok(3),
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => Ok(1),
        _ => Err(GlError::InvalidEnum),
    }
}

/// Whether `pname` of `glLight`/`glMaterial` is a colour (integer forms map
/// them linearly from the integer range).
pub fn is_color_param(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE | GL_LIGHT_MODEL_AMBIENT
    )
}

fn vec4(p: &[f32]) -> Vec4 {
    Vec4::new(p[0], p[1], p[2], p[3])
}

impl Lighting {
    /// `glLightfv`: `params` holds [`light_param_count`] values; `modelview`
    /// is the current modelview matrix.
    pub fn set_light(&mut self, light: GLenum, pname: GLenum, p: &[f32], modelview: &Mat4) -> GlResult {
        let i = light_index(light)?;
        let n = light_param_count(pname)?;
        debug_assert!(p.len() >= n);
        let l = &mut self.lights[i];
        match pname {
            GL_AMBIENT => l.ambient = vec4(p),
            GL_DIFFUSE => l.diffuse = vec4(p),
            GL_SPECULAR => l.specular = vec4(p),
            GL_POSITION => l.position = *modelview * vec4(p),
            GL_SPOT_DIRECTION => l.spot_direction = modelview.transform_vector3(Vec3::new(p[0], p[1], p[2])),
            GL_SPOT_EXPONENT => {
                check_value((0.0..=128.0).contains(&p[0]))?;
                l.spot_exponent = p[0];
            }
            GL_SPOT_CUTOFF => {
                check_value((0.0..=90.0).contains(&p[0]) || p[0] == 180.0)?;
                l.spot_cutoff = p[0];
            }
            GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => {
                check_value(p[0] >= 0.0)?;
                l.attenuation[(pname - GL_CONSTANT_ATTENUATION) as usize] = p[0];
            }
            _ => unreachable!("light_param_count accepted it"),
        }
        Ok(())
    }

    /// `glGetLightfv`: the stored values (positions in eye coordinates).
    pub fn get_light(&self, light: GLenum, pname: GLenum) -> GlResult<Vec<f32>> {
        let l = &self.lights[light_index(light)?];
        light_param_count(pname)?;
        Ok(match pname {
            GL_AMBIENT => l.ambient.to_array().to_vec(),
            GL_DIFFUSE => l.diffuse.to_array().to_vec(),
            GL_SPECULAR => l.specular.to_array().to_vec(),
            GL_POSITION => l.position.to_array().to_vec(),
            GL_SPOT_DIRECTION => l.spot_direction.to_array().to_vec(),
            GL_SPOT_EXPONENT => vec![l.spot_exponent],
            GL_SPOT_CUTOFF => vec![l.spot_cutoff],
            _ => vec![l.attenuation[(pname - GL_CONSTANT_ATTENUATION) as usize]],
        })
    }

    /// `glLightModelfv`. `p` holds 4 values for the ambient colour, else 1.
    pub fn set_light_model(&mut self, pname: GLenum, p: &[f32]) -> GlResult {
        match pname {
            GL_LIGHT_MODEL_AMBIENT => self.model.ambient = vec4(p),
            GL_LIGHT_MODEL_LOCAL_VIEWER => self.model.local_viewer = p[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => self.model.two_side = p[0] != 0.0,
            GL_LIGHT_MODEL_COLOR_CONTROL => {
                self.model.separate_specular = match p[0] as GLenum {
                    GL_SINGLE_COLOR => false,
                    GL_SEPARATE_SPECULAR_COLOR => true,
                    _ => return Err(GlError::InvalidEnum),
                }
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// `glMaterialfv`. `p` holds 4 values for colours, 3 for colour indexes,
    /// else 1. Properties tracked by an enabled colour material are left
    /// alone, as Mesa does.
    pub fn set_material(&mut self, face: GLenum, pname: GLenum, p: &[f32]) -> GlResult {
        let faces = Faces::from_gl(face)?;
        let bits = match pname {
            GL_AMBIENT => prop::AMBIENT,
            GL_DIFFUSE => prop::DIFFUSE,
            GL_SPECULAR => prop::SPECULAR,
            GL_EMISSION => prop::EMISSION,
            GL_AMBIENT_AND_DIFFUSE => prop::AMBIENT | prop::DIFFUSE,
            GL_SHININESS => {
                check_value((0.0..=128.0).contains(&p[0]))?;
                0
            }
            GL_COLOR_INDEXES => 0,
            _ => return Err(GlError::InvalidEnum),
        };
        for &i in faces.indices() {
            let tracked = if self.color_material.enabled && self.color_material.faces.indices().contains(&i) {
                self.color_material.tracked()
            } else {
                0
            };
            let m = &mut self.material[i];
            match pname {
                GL_SHININESS => m.shininess = p[0],
                GL_COLOR_INDEXES => m.color_indexes = [p[0], p[1], p[2]],
                _ => set_props(m, bits & !tracked, vec4(p)),
            }
        }
        Ok(())
    }

    /// `glGetMaterialfv`: the material with a pending tracked colour.
    pub fn get_material(&self, face: GLenum, pname: GLenum) -> GlResult<Vec<f32>> {
        let m = &match face {
            GL_FRONT => self.effective_material(0),
            GL_BACK => self.effective_material(1),
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(match pname {
            GL_AMBIENT => m.ambient.to_array().to_vec(),
            GL_DIFFUSE => m.diffuse.to_array().to_vec(),
            GL_SPECULAR => m.specular.to_array().to_vec(),
            GL_EMISSION => m.emission.to_array().to_vec(),
            GL_SHININESS => vec![m.shininess],
            GL_COLOR_INDEXES => m.color_indexes.to_vec(),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// `glColorMaterial`. The caller applies the current colour afterwards.
    pub fn set_color_material(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        let faces = Faces::from_gl(face)?;
        check_enum(matches!(
            mode,
            GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE
        ))?;
        self.color_material.faces = faces;
        self.color_material.mode = mode;
        Ok(())
    }

    /// `glColor` under colour material: the tracked properties take
    /// `color`, written later ([`Self::pending_color`]).
    #[inline(always)]
    pub fn note_color(&mut self, color: Vec4) {
        if self.color_material.enabled {
            self.pending_color = Some(color);
        }
    }

    /// Writes the pending tracked colour into the materials; whether there
    /// was one.
    pub fn write_pending_color(&mut self) -> bool {
        match self.pending_color.take() {
            Some(c) => {
                self.track_color(c);
                true
            }
            None => false,
        }
    }

    /// Face `side`'s material (0 front, 1 back) as the equation sees it:
    /// with the pending tracked colour.
    pub fn effective_material(&self, side: usize) -> Material {
        let mut m = self.material[side];
        if let Some(c) = self.pending_color
            && self.color_material.enabled
            && self.color_material.faces.indices().contains(&side)
        {
            set_props(&mut m, self.color_material.tracked(), c);
        }
        m
    }

    /// Colour material: while enabled, the current colour sets the tracked
    /// properties.
    pub fn track_color(&mut self, color: Vec4) {
        if !self.color_material.enabled {
            return;
        }
        let bits = self.color_material.tracked();
        for &i in self.color_material.faces.indices() {
            set_props(&mut self.material[i], bits, color);
        }
    }
}

pub fn set_props(m: &mut Material, bits: u8, c: Vec4) {
    if bits & prop::AMBIENT != 0 {
        m.ambient = c;
    }
    if bits & prop::DIFFUSE != 0 {
        m.diffuse = c;
    }
    if bits & prop::SPECULAR != 0 {
        m.specular = c;
    }
    if bits & prop::EMISSION != 0 {
        m.emission = c;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_follow_the_spec() {
        let l = Lighting::default();
        assert_eq!(l.lights[0].diffuse, Vec4::ONE);
        assert_eq!(l.lights[1].diffuse, Vec4::new(0.0, 0.0, 0.0, 1.0));
        assert_eq!(l.material[0].diffuse, Vec4::new(0.8, 0.8, 0.8, 1.0));
        assert_eq!(l.model.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
    }

    #[test]
    fn position_is_transformed_at_set_time() {
        let mut l = Lighting::default();
        let mv = Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0));
        l.set_light(GL_LIGHT0, GL_POSITION, &[1.0, 2.0, 3.0, 1.0], &mv).unwrap();
        assert_eq!(l.lights[0].position, Vec4::new(1.0, 2.0, -2.0, 1.0));
        // A direction (w = 0) ignores the translation.
        l.set_light(GL_LIGHT0, GL_POSITION, &[0.0, 0.0, 1.0, 0.0], &mv).unwrap();
        assert_eq!(l.lights[0].position, Vec4::new(0.0, 0.0, 1.0, 0.0));
    }

    #[test]
    fn range_errors() {
        let mut l = Lighting::default();
        let id = Mat4::IDENTITY;
        assert_eq!(
            l.set_light(GL_LIGHT0, GL_SPOT_CUTOFF, &[91.0], &id),
            Err(GlError::InvalidValue)
        );
        assert!(l.set_light(GL_LIGHT0, GL_SPOT_CUTOFF, &[180.0], &id).is_ok());
        assert_eq!(
            l.set_light(GL_LIGHT0, GL_SPOT_EXPONENT, &[129.0], &id),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            l.set_light(GL_LIGHT0, GL_LINEAR_ATTENUATION, &[-1.0], &id),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            l.set_light(GL_LIGHT0 + 8, GL_DIFFUSE, &[0.0; 4], &id),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            l.set_material(GL_FRONT, GL_SHININESS, &[128.5]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(l.get_material(GL_FRONT_AND_BACK, GL_DIFFUSE), Err(GlError::InvalidEnum));
    }

    #[test]
    fn color_material_tracks_and_masks_material_calls() {
        let mut l = Lighting::default();
        l.color_material.enabled = true;
        l.track_color(Vec4::new(1.0, 0.0, 0.0, 1.0));
        assert_eq!(l.material[1].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
        l.set_material(GL_FRONT, GL_DIFFUSE, &[0.0, 1.0, 0.0, 1.0]).unwrap();
        assert_eq!(l.material[0].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
        l.set_material(GL_FRONT, GL_SPECULAR, &[0.0, 1.0, 0.0, 1.0]).unwrap();
        assert_eq!(l.material[0].specular, Vec4::new(0.0, 1.0, 0.0, 1.0));
    }

    #[test]
    fn a_noted_colour_is_seen_before_it_is_written() {
        let mut l = Lighting::default();
        l.color_material.enabled = true;
        l.color_material.faces = Faces::Back;
        l.color_material.mode = GL_EMISSION;
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        l.note_color(red);
        assert_eq!(l.material[1].emission, Material::default().emission, "not written yet");
        assert_eq!(l.effective_material(1).emission, red);
        assert_eq!(l.effective_material(0), Material::default());
        assert_eq!(l.get_material(GL_BACK, GL_EMISSION).unwrap(), red.to_array().to_vec());
        assert!(l.write_pending_color());
        assert_eq!(l.material[1].emission, red);
        assert!(!l.write_pending_color());
        // Disabled, a colour is not noted.
        l.color_material.enabled = false;
        l.note_color(Vec4::ONE);
        assert_eq!(l.pending_color, None);
    }
}
