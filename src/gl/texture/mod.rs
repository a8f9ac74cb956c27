//! Texture state (OpenGL 1.5 §3.8): texture objects and their images and
//! parameters, the bindings, and the texture environment.
//!
//! Objects are shared (`Arc`) with the derived setups that sample them and
//! copied on write, so a setup keeps the images it was made with.
//! There are [`MAX_UNITS`] texture units (§2.7, §3.8.16); each has its own
//! bindings, enables and environment ([`TexUnit`]), and the commands act on
//! the active one (`glActiveTexture`). The targets are in [`targets`].

pub mod combine;
pub mod commands;
pub mod copy;
pub mod formats;
pub mod image;
pub mod targets;

use std::collections::BTreeMap;
use std::sync::Arc;

use glam::Vec4;

use super::error::{GlError, GlResult, check_enum, check_value};
use crate::abi::gl::*;
use crate::abi::glext::{
    GL_COMPARE_R_TO_TEXTURE, GL_DEPTH_TEXTURE_MODE, GL_GENERATE_MIPMAP, GL_MIRRORED_REPEAT, GL_TEXTURE_COMPARE_FUNC,
    GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_LOD_BIAS,
};
use crate::abi::types::GLenum;
pub use image::{BaseFormat, TexImage};
pub use targets::{ImageTarget, Target};

/// `GL_MAX_TEXTURE_SIZE`, as Mesa's llvmpipe and softpipe (15 levels).
pub const MAX_TEXTURE_SIZE: usize = 1 << (MAX_LEVELS - 1);
/// Mipmap levels of the largest texture.
pub const MAX_LEVELS: usize = 15;
/// `GL_MAX_TEXTURE_LOD_BIAS` (Mesa's).
pub const MAX_LOD_BIAS: f32 = 16.0;
/// `GL_MAX_TEXTURE_UNITS`: llvmpipe's fixed-function units (measured
/// through OSMesa: 8).
pub const MAX_UNITS: usize = 8;

/// The unit `GL_TEXTUREi` names, or `GL_INVALID_ENUM` past the last unit.
pub fn unit_index(texture: GLenum) -> GlResult<usize> {
    texture
        .checked_sub(GL_TEXTURE0)
        .map(|i| i as usize)
        .filter(|&i| i < MAX_UNITS)
        .ok_or(GlError::InvalidEnum)
}

/// A texture object's sampling parameters (table 3.19).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub min_filter: GLenum,
    pub mag_filter: GLenum,
    pub wrap_s: GLenum,
    pub wrap_t: GLenum,
    pub wrap_r: GLenum,
    pub border_color: Vec4,
    pub priority: f32,
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub lod_bias: f32,
    pub generate_mipmap: bool,
    /// `GL_TEXTURE_COMPARE_MODE`: `GL_NONE` or `GL_COMPARE_R_TO_TEXTURE`.
    pub compare_mode: GLenum,
    pub compare_func: GLenum,
    /// `GL_DEPTH_TEXTURE_MODE`: how a depth value is returned.
    pub depth_mode: GLenum,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap_s: GL_REPEAT,
            wrap_t: GL_REPEAT,
            wrap_r: GL_REPEAT,
            border_color: Vec4::ZERO,
            priority: 1.0,
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            generate_mipmap: false,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
            depth_mode: GL_LUMINANCE,
        }
    }
}

/// Values of a `glTexParameter` pname, and how many it takes.
pub fn param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_TEXTURE_BORDER_COLOR => Some(4),
        GL_TEXTURE_MIN_FILTER
        | GL_TEXTURE_MAG_FILTER
        | GL_TEXTURE_WRAP_S
        | GL_TEXTURE_WRAP_T
        | GL_TEXTURE_WRAP_R
        | GL_TEXTURE_PRIORITY
        | GL_TEXTURE_MIN_LOD
        | GL_TEXTURE_MAX_LOD
        | GL_TEXTURE_BASE_LEVEL
        | GL_TEXTURE_MAX_LEVEL
        | GL_TEXTURE_LOD_BIAS
        | GL_GENERATE_MIPMAP
        | GL_TEXTURE_COMPARE_MODE
        | GL_TEXTURE_COMPARE_FUNC
        | GL_DEPTH_TEXTURE_MODE => Some(1),
        _ => None,
    }
}

fn is_wrap(v: GLenum) -> bool {
    matches!(
        v,
        GL_REPEAT | GL_CLAMP | GL_CLAMP_TO_EDGE | GL_CLAMP_TO_BORDER | GL_MIRRORED_REPEAT
    )
}

impl Params {
    /// `glTexParameter`: `v` holds the values (as floats; enums exactly).
    pub fn set(&mut self, pname: GLenum, v: &[f32]) -> GlResult {
        let e = v[0] as GLenum;
        match pname {
            GL_TEXTURE_MIN_FILTER => {
                check_enum(matches!(
                    e,
                    GL_NEAREST
                        | GL_LINEAR
                        | GL_NEAREST_MIPMAP_NEAREST
                        | GL_LINEAR_MIPMAP_NEAREST
                        | GL_NEAREST_MIPMAP_LINEAR
                        | GL_LINEAR_MIPMAP_LINEAR
                ))?;
                self.min_filter = e;
            }
            GL_TEXTURE_MAG_FILTER => {
                check_enum(matches!(e, GL_NEAREST | GL_LINEAR))?;
                self.mag_filter = e;
            }
            GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
                check_enum(is_wrap(e))?;
                match pname {
                    GL_TEXTURE_WRAP_S => self.wrap_s = e,
                    GL_TEXTURE_WRAP_T => self.wrap_t = e,
                    _ => self.wrap_r = e,
                }
            }
            GL_TEXTURE_BORDER_COLOR => {
                self.border_color = Vec4::from_slice(&v[..4]).clamp(Vec4::ZERO, Vec4::ONE);
            }
            GL_TEXTURE_PRIORITY => self.priority = v[0].clamp(0.0, 1.0),
            GL_TEXTURE_MIN_LOD => self.min_lod = v[0],
            GL_TEXTURE_MAX_LOD => self.max_lod = v[0],
            GL_TEXTURE_BASE_LEVEL => {
                check_value(v[0] >= 0.0)?;
                self.base_level = v[0] as i32;
            }
            GL_TEXTURE_MAX_LEVEL => {
                check_value(v[0] >= 0.0)?;
                self.max_level = v[0] as i32;
            }
            GL_TEXTURE_LOD_BIAS => self.lod_bias = v[0],
            GL_GENERATE_MIPMAP => self.generate_mipmap = v[0] != 0.0,
            GL_TEXTURE_COMPARE_MODE => {
                check_enum(matches!(e, GL_NONE | GL_COMPARE_R_TO_TEXTURE))?;
                self.compare_mode = e;
            }
            GL_TEXTURE_COMPARE_FUNC => {
                check_enum((GL_NEVER..=GL_ALWAYS).contains(&e))?;
                self.compare_func = e;
            }
            GL_DEPTH_TEXTURE_MODE => {
                check_enum(matches!(e, GL_LUMINANCE | GL_INTENSITY | GL_ALPHA))?;
                self.depth_mode = e;
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// `glGetTexParameter`: the values and whether they are enums.
    pub fn get(&self, pname: GLenum, resident: bool) -> GlResult<(Vec<f32>, bool)> {
        let e = |v: GLenum| Ok((vec![v as f32], true));
        let f = |v: f32| Ok((vec![v], false));
        match pname {
            GL_TEXTURE_MIN_FILTER => e(self.min_filter),
            GL_TEXTURE_MAG_FILTER => e(self.mag_filter),
            GL_TEXTURE_WRAP_S => e(self.wrap_s),
            GL_TEXTURE_WRAP_T => e(self.wrap_t),
            GL_TEXTURE_WRAP_R => e(self.wrap_r),
            GL_TEXTURE_BORDER_COLOR => Ok((self.border_color.to_array().to_vec(), false)),
            GL_TEXTURE_PRIORITY => f(self.priority),
            GL_TEXTURE_RESIDENT => f(f32::from(u8::from(resident))),
            GL_TEXTURE_MIN_LOD => f(self.min_lod),
            GL_TEXTURE_MAX_LOD => f(self.max_lod),
            GL_TEXTURE_BASE_LEVEL => f(self.base_level as f32),
            GL_TEXTURE_MAX_LEVEL => f(self.max_level as f32),
            GL_TEXTURE_LOD_BIAS => f(self.lod_bias),
            GL_GENERATE_MIPMAP => f(f32::from(u8::from(self.generate_mipmap))),
            GL_TEXTURE_COMPARE_MODE => e(self.compare_mode),
            GL_TEXTURE_COMPARE_FUNC => e(self.compare_func),
            GL_DEPTH_TEXTURE_MODE => e(self.depth_mode),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// A texture object (§3.8.12).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TextureObject {
    pub params: Params,
    /// The target the object was first bound to (`None` before).
    pub target: Option<Target>,
    /// Mipmap levels by level number, per face (only a cube map has six).
    pub faces: [Vec<Option<TexImage>>; 6],
}

impl TextureObject {
    /// Level `level` of the first face.
    pub fn level(&self, level: usize) -> Option<&TexImage> {
        self.face_level(0, level)
    }

    pub fn face_level(&self, face: usize, level: usize) -> Option<&TexImage> {
        self.faces.get(face)?.get(level).and_then(Option::as_ref)
    }

    pub fn set_level(&mut self, level: usize, image: Option<TexImage>) {
        self.set_face_level(0, level, image);
    }

    pub fn set_face_level(&mut self, face: usize, level: usize, image: Option<TexImage>) {
        let levels = &mut self.faces[face];
        if levels.len() <= level {
            levels.resize(level + 1, None);
        }
        levels[level] = image;
    }

    /// The levels of `face` that sampling uses, from the base level down
    /// to the last one of the mipmap chain (§3.8.10), or `None` when the
    /// texture is not complete for its filter (then texturing is as if
    /// disabled).
    pub fn face_chain(&self, face: usize) -> Option<Vec<&TexImage>> {
        let p = &self.params;
        let base = usize::try_from(p.base_level).ok()?;
        let first = self.face_level(face, base)?;
        if first.width == 0 || first.height == 0 || first.depth == 0 {
            return None;
        }
        let mipmapped = !matches!(p.min_filter, GL_NEAREST | GL_LINEAR);
        if !mipmapped {
            return Some(vec![first]);
        }
        if p.max_level < p.base_level {
            return None;
        }
        let mut chain = vec![first];
        let mut size = first.size();
        let last = (p.max_level as usize).min(MAX_LEVELS + base);
        let mut level = base;
        while size.iter().any(|&n| n > 1) && level < last {
            level += 1;
            size = size.map(|n| (n / 2).max(1));
            let img = self.face_level(face, level)?;
            if img.size() != size || img.base != first.base || img.internal_format != first.internal_format {
                return None;
            }
            chain.push(img);
        }
        Some(chain)
    }

    /// The chain of the first face ([`Self::face_chain`]).
    pub fn complete_levels(&self) -> Option<Vec<&TexImage>> {
        self.face_chain(0)
    }

    /// A cube map's six chains, when it is cube complete (§3.8.10: square
    /// faces of one size and format, each complete).
    pub fn cube_chains(&self) -> Option<Vec<Vec<&TexImage>>> {
        let chains = (0..6).map(|f| self.face_chain(f)).collect::<Option<Vec<_>>>()?;
        let first = chains[0][0];
        let same = chains.iter().all(|c| {
            let i = c[0];
            i.width == i.height && i.size() == first.size() && i.internal_format == first.internal_format
        });
        same.then_some(chains)
    }

    /// `GL_GENERATE_MIPMAP`: rebuilds the levels of `face` below `base` by
    /// box filtering (each level from the one above, as Mesa does).
    pub fn generate_mipmaps(&mut self, face: usize, base: usize) -> GlResult {
        let Some(top) = self.face_level(face, base).cloned() else {
            return Ok(());
        };
        let mut prev = top;
        let mut level = base;
        while prev.size().iter().any(|&n| n > 1) && level < MAX_LEVELS - 1 {
            level += 1;
            let mut next = downsample(&prev)?;
            formats::quantize(&mut next);
            self.set_face_level(face, level, Some(next.clone()));
            prev = next;
        }
        Ok(())
    }
}

/// The next smaller mipmap level: each texel the rounded mean of a 2×2×2
/// block (fewer along a dimension of one texel).
pub fn downsample(src: &TexImage) -> GlResult<TexImage> {
    let size = src.size().map(|n| (n / 2).max(1));
    let mut out = TexImage::volume(size, src.internal_format, src.base, 0, [0; 4])?;
    // Whether each dimension halves (else its one texel is taken once).
    let step = src.size().map(|n| usize::from(n > 1));
    let texels = Arc::make_mut(&mut out.texels);
    let mut o = 0;
    for z in 0..size[2] {
        for y in 0..size[1] {
            for x in 0..size[0] {
                let mut sum = [0u32; 4];
                let mut depth_sum = 0.0f64;
                let mut n = 0;
                for dz in 0..=step[2] {
                    for dy in 0..=step[1] {
                        for dx in 0..=step[0] {
                            let t = src.at(2 * x * step[0] + dx, 2 * y * step[1] + dy, 2 * z * step[2] + dz);
                            for (s, v) in sum.iter_mut().zip(t) {
                                *s += u32::from(v);
                            }
                            depth_sum += f64::from(formats::decode_depth(t));
                            n += 1;
                        }
                    }
                }
                // Rounded to nearest: the values' mean.
                texels[o] = if src.base == BaseFormat::Depth {
                    formats::encode_depth(depth_sum / f64::from(n))
                } else {
                    sum.map(|s| ((s + n / 2) / n) as u8)
                };
                o += 1;
            }
        }
    }
    Ok(out)
}

/// The texture environment (§3.8.13) of a unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: GLenum,
    pub color: Vec4,
    pub lod_bias: f32,
    /// What `GL_COMBINE` does.
    pub combine: combine::Combine,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: GL_MODULATE,
            color: Vec4::ZERO,
            lod_bias: 0.0,
            combine: combine::Combine::default(),
        }
    }
}

/// The state of one texture unit (table 6.18–6.20, per unit).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TexUnit {
    /// `GL_TEXTURE_1D`, `_2D`, `_3D`, `_CUBE_MAP` enabled (by [`Target::index`]).
    pub enabled: [bool; 4],
    /// The object bound to each target (0: the default texture).
    pub bound: [u32; 4],
    pub env: TexEnv,
}

impl TexUnit {
    /// The enabled target that texturing uses (cube map over 3D over 2D
    /// over 1D, §3.8.16).
    pub fn target(&self) -> Option<Target> {
        Target::ALL.into_iter().rev().find(|t| self.enabled[t.index()])
    }
}

/// All texture state.
#[derive(Clone, Debug, Default)]
pub struct TextureState {
    pub units: [TexUnit; MAX_UNITS],
    /// `GL_ACTIVE_TEXTURE`, as an index: the unit commands act on.
    pub active_unit: usize,
    /// The default textures, object 0 of each target.
    pub defaults: [Arc<TextureObject>; 4],
    /// Named objects; a name is in use once bound (`glGenTextures` only
    /// reserves it).
    pub objects: BTreeMap<u32, Arc<TextureObject>>,
    /// Names returned by `glGenTextures` and not yet deleted.
    pub reserved: std::collections::BTreeSet<u32>,
    /// The level parameters of each proxy target.
    pub proxies: [TextureObject; 4],
}

impl TextureState {
    /// The active unit.
    pub fn unit(&self) -> &TexUnit {
        &self.units[self.active_unit]
    }

    pub fn unit_mut(&mut self) -> &mut TexUnit {
        &mut self.units[self.active_unit]
    }

    /// The object bound to `target` of the active unit.
    pub fn bound(&self, target: Target) -> &Arc<TextureObject> {
        self.bound_in(self.active_unit, target)
    }

    /// The object bound to `target` of unit `unit`.
    pub fn bound_in(&self, unit: usize, target: Target) -> &Arc<TextureObject> {
        let default = &self.defaults[target.index()];
        match self.units[unit].bound[target.index()] {
            0 => default,
            n => self.objects.get(&n).unwrap_or(default),
        }
    }

    /// The bound object, for changing (copied if a setup still shares it).
    pub fn bound_mut(&mut self, target: Target) -> &mut TextureObject {
        let obj = match self.unit().bound[target.index()] {
            0 => &mut self.defaults[target.index()],
            n => self.objects.entry(n).or_default(),
        };
        Arc::make_mut(obj)
    }

    /// The object whose images an image command with `t` changes.
    pub fn image_object_mut(&mut self, t: ImageTarget) -> &mut TextureObject {
        if t.proxy {
            &mut self.proxies[t.target.index()]
        } else {
            self.bound_mut(t.target)
        }
    }

    /// The object an image query with `t` reads.
    pub fn image_object(&self, t: ImageTarget) -> &TextureObject {
        if t.proxy {
            &self.proxies[t.target.index()]
        } else {
            self.bound(t.target)
        }
    }

    /// The target unit `unit` textures with and its object.
    pub fn unit_texture(&self, unit: usize) -> Option<(Target, &Arc<TextureObject>)> {
        let t = self.units[unit].target()?;
        Some((t, self.bound_in(unit, t)))
    }

    /// `glGenTextures`: the `n` lowest unused names.
    pub fn gen_names(&mut self, n: usize) -> Vec<u32> {
        let mut names = Vec::with_capacity(n.min(1 << 16));
        let mut next = 1u32;
        while names.len() < n {
            if !self.objects.contains_key(&next) && !self.reserved.contains(&next) {
                names.push(next);
                self.reserved.insert(next);
            }
            match next.checked_add(1) {
                Some(v) => next = v,
                None => break,
            }
        }
        names
    }

    /// `glBindTexture`: `GL_INVALID_OPERATION` for an object made for
    /// another target.
    pub fn bind(&mut self, target: Target, name: u32) -> GlResult {
        if name != 0 {
            let obj = self.objects.entry(name).or_default();
            match obj.target {
                Some(t) if t != target => return Err(GlError::InvalidOperation),
                Some(_) => {}
                None => Arc::make_mut(obj).target = Some(target),
            }
            self.reserved.remove(&name);
        }
        self.unit_mut().bound[target.index()] = name;
        Ok(())
    }

    /// `glDeleteTextures`: a bound texture reverts to the default one, in
    /// every unit.
    pub fn delete(&mut self, names: &[u32]) {
        for &n in names {
            if n == 0 {
                continue;
            }
            self.objects.remove(&n);
            self.reserved.remove(&n);
            for unit in &mut self.units {
                for b in unit.bound.iter_mut().filter(|b| **b == n) {
                    *b = 0;
                }
            }
        }
    }

    /// `glIsTexture`: a name bound at least once and not deleted.
    pub fn is_texture(&self, name: u32) -> bool {
        name != 0 && self.objects.contains_key(&name)
    }

    /// `glPrioritizeTextures` (names not in use are ignored).
    pub fn prioritize(&mut self, names: &[u32], priorities: &[f32]) {
        for (n, p) in names.iter().zip(priorities) {
            if let Some(o) = self.objects.get_mut(n) {
                Arc::make_mut(o).params.priority = p.clamp(0.0, 1.0);
            }
        }
    }

    /// `glTexEnv` for `GL_TEXTURE_ENV` and `GL_TEXTURE_FILTER_CONTROL`, of
    /// the active unit.
    pub fn set_env(&mut self, target: GLenum, pname: GLenum, v: &[f32]) -> GlResult {
        use crate::abi::glext::GL_TEXTURE_FILTER_CONTROL;
        let env = &mut self.units[self.active_unit].env;
        match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => {
                let m = v[0] as GLenum;
                check_enum(matches!(
                    m,
                    GL_MODULATE | GL_DECAL | GL_BLEND | GL_REPLACE | GL_ADD | GL_COMBINE
                ))?;
                env.mode = m;
            }
            (GL_TEXTURE_ENV, p) if combine::is_combine_param(p) => env.combine.set(p, v[0], MAX_UNITS as u32)?,
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => {
                env.color = Vec4::from_slice(&v[..4]).clamp(Vec4::ZERO, Vec4::ONE);
            }
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => {
                env.lod_bias = v[0].clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS);
            }
            (GL_TEXTURE_ENV | GL_TEXTURE_FILTER_CONTROL, _) => return Err(GlError::InvalidEnum),
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// `glGetTexEnv` of the active unit: the values and whether they are enums.
    pub fn get_env(&self, target: GLenum, pname: GLenum) -> GlResult<(Vec<f32>, bool)> {
        use crate::abi::glext::GL_TEXTURE_FILTER_CONTROL;
        let env = &self.unit().env;
        match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => Ok((vec![env.mode as f32], true)),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => Ok((env.color.to_array().to_vec(), false)),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Ok((vec![env.lod_bias], false)),
            (GL_TEXTURE_ENV, p) => match env.combine.get(p) {
                Some((v, is_enum)) => Ok((vec![v], is_enum)),
                None => Err(GlError::InvalidEnum),
            },
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// Values a `glTexEnv` pname takes.
pub fn env_param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_TEXTURE_ENV_COLOR => Some(4),
        GL_TEXTURE_ENV_MODE | GL_TEXTURE_LOD_BIAS => Some(1),
        p if combine::is_combine_param(p) => Some(1),
        _ => None,
    }
}

/// The number of mipmap levels a dimension of `size` texels has.
pub fn max_level_for(size: usize) -> usize {
    (usize::BITS - size.max(1).leading_zeros()) as usize - 1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(w: usize, h: usize) -> TexImage {
        TexImage::filled(w, h, 4, BaseFormat::Rgba, 0, [10, 20, 30, 40]).unwrap()
    }

    #[test]
    fn completeness_follows_the_filter_and_the_chain() {
        let mut t = TextureObject::default();
        t.set_level(0, Some(img(4, 2)));
        // The default min filter uses mipmaps: incomplete without them.
        assert!(t.complete_levels().is_none());
        t.params.min_filter = GL_LINEAR;
        assert_eq!(t.complete_levels().unwrap().len(), 1);
        t.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        t.set_level(1, Some(img(2, 1)));
        t.set_level(2, Some(img(1, 1)));
        assert_eq!(t.complete_levels().unwrap().len(), 3);
        t.params.max_level = 1;
        assert_eq!(t.complete_levels().unwrap().len(), 2);
        t.set_level(1, Some(img(3, 1)));
        assert!(t.complete_levels().is_none());
    }

    #[test]
    fn generated_mipmaps_average_blocks() {
        let mut t = TextureObject::default();
        let mut top = img(2, 2);
        top.texels = Arc::new(vec![[0; 4], [255; 4], [255; 4], [255; 4]]);
        t.set_level(0, Some(top));
        t.generate_mipmaps(0, 0).unwrap();
        let l1 = t.level(1).unwrap();
        assert_eq!((l1.width, l1.height), (1, 1));
        assert_eq!(l1.texels[0], [191; 4]);
    }

    #[test]
    fn names_and_params() {
        let mut s = TextureState::default();
        assert_eq!(s.gen_names(2), vec![1, 2]);
        assert!(!s.is_texture(1));
        s.bind(Target::D2, 1).unwrap();
        assert!(s.is_texture(1));
        assert_eq!(s.bind(Target::D3, 1), Err(GlError::InvalidOperation));
        assert_eq!(s.gen_names(1), vec![3]);
        s.delete(&[1]);
        assert_eq!(s.unit().bound[Target::D2.index()], 0);
        let mut p = Params::default();
        assert_eq!(
            p.set(GL_TEXTURE_MAG_FILTER, &[GL_NEAREST_MIPMAP_NEAREST as f32]),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(p.set(GL_TEXTURE_BASE_LEVEL, &[-1.0]), Err(GlError::InvalidValue));
        p.set(GL_TEXTURE_WRAP_S, &[GL_CLAMP_TO_EDGE as f32]).unwrap();
        assert_eq!(p.get(GL_TEXTURE_WRAP_S, true).unwrap().0, vec![GL_CLAMP_TO_EDGE as f32]);
        assert_eq!(max_level_for(MAX_TEXTURE_SIZE), MAX_LEVELS - 1);
    }
}
