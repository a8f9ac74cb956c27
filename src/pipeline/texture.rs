//! The texturing stage of the fragment pipeline (OpenGL 1.5 §3.8.8–3.8.13):
//! the level of detail from the derivatives of the texture coordinates,
//! wrapping, NEAREST/LINEAR filtering within and between mipmap levels,
//! and the texture environment that combines the texel with the fragment's
//! colour.
//!
//! A [`TextureStage`] is made once per state from a complete texture
//! object; the fragment stage calls [`TextureStage::apply`] per fragment.

use std::sync::Arc;

use glam::Vec4;

use super::combine::{CombineSetup, Inputs};
use crate::abi::gl::*;
use crate::abi::glext::GL_MIRRORED_REPEAT;
use crate::abi::types::GLenum;
use crate::gl::texture::combine::Combine;
use crate::gl::texture::{BaseFormat, TextureObject};

/// One mipmap level as sampling reads it.
#[derive(Clone, Debug)]
struct Level {
    width: usize,
    height: usize,
    texels: Arc<Vec<[u8; 4]>>,
}

/// How the texel and fragment colours combine (table 3.22), with the
/// texel already expanded to RGBA by its base format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Env {
    Replace,
    Modulate,
    Decal,
    Blend,
    Add,
    /// `GL_COMBINE`, by the stage's `combine`.
    Combine,
}

/// Everything sampling and the environment need, for the current state.
#[derive(Clone, Debug)]
pub struct TextureStage {
    levels: Vec<Level>,
    base: BaseFormat,
    min_filter: GLenum,
    mag_filter: GLenum,
    wrap: [GLenum; 2],
    /// The border colour × 255.
    border: [f32; 4],
    min_lod: f32,
    max_lod: f32,
    /// The object's and the unit's LOD bias together.
    bias: f32,
    /// A bias or a LOD clamp applies.
    adjusted: bool,
    env: Env,
    /// The environment colour × 255.
    env_color: [f32; 4],
    /// The combiner, with `Env::Combine`.
    combiner: Option<CombineSetup>,
}

impl TextureStage {
    /// The stage for `object` under `env_mode`, or `None` when the texture
    /// is not complete (texturing is then as if disabled, §3.8.10).
    pub fn new(object: &TextureObject, env_mode: GLenum, env_color: Vec4, unit_bias: f32) -> Option<TextureStage> {
        let chain = object.complete_levels()?;
        let p = &object.params;
        let levels = chain
            .iter()
            .map(|img| Level {
                width: img.width,
                height: img.height,
                texels: Arc::clone(&img.texels),
            })
            .collect::<Vec<_>>();
        let levels_len = levels.len();
        let env = match env_mode {
            GL_REPLACE => Env::Replace,
            GL_DECAL => Env::Decal,
            GL_BLEND => Env::Blend,
            GL_ADD => Env::Add,
            _ => Env::Modulate,
        };
        Some(TextureStage {
            base: chain[0].base,
            levels,
            min_filter: p.min_filter,
            mag_filter: p.mag_filter,
            wrap: [p.wrap_s, p.wrap_t],
            border: (p.border_color * 255.0).to_array(),
            min_lod: p.min_lod,
            max_lod: p.max_lod,
            bias: p.lod_bias + unit_bias,
            adjusted: p.lod_bias + unit_bias != 0.0 || p.min_lod > 0.0 || p.max_lod < (levels_len - 1) as f32,
            env,
            env_color: (env_color * 255.0).to_array(),
            combiner: None,
        })
    }

    /// The stage with the `GL_COMBINE` environment `c` (in place of the
    /// mode given to [`Self::new`]).
    pub fn with_combine(mut self, c: &Combine) -> TextureStage {
        self.env = Env::Combine;
        self.combiner = Some(CombineSetup::new(c));
        self
    }

    /// Whether sampling ever needs the level of detail (a texture whose
    /// minification and magnification filters are the same single-level
    /// filter does not).
    pub fn needs_lod(&self) -> bool {
        self.min_filter != self.mag_filter
    }

    /// The level of detail for the squared scale factor `rho2`: λ = log2 ρ,
    /// plus the biases, clamped to the LOD range. With a linear mipmap
    /// filter or any adjustment llvmpipe takes log2 by [`fast_log2`], and so
    /// does softgl (the blend between levels follows it).
    pub fn lambda(&self, rho2: f32) -> f32 {
        if self.adjusted || self.mip_linear() {
            (0.5 * fast_log2(rho2) + self.bias).clamp(self.min_lod, self.max_lod)
        } else {
            0.5 * rho2.log2()
        }
    }

    fn mip_linear(&self) -> bool {
        matches!(self.min_filter, GL_NEAREST_MIPMAP_LINEAR | GL_LINEAR_MIPMAP_LINEAR)
    }

    /// The texel colour (× 255) at texture coordinates (`s`, `t`) with
    /// level of detail `lambda` (from [`Self::lambda`]).
    pub fn sample(&self, s: f32, t: f32, lambda: f32) -> [f32; 4] {
        // λ ≤ 0 magnifies (c = 0, as Mesa's drivers choose it).
        if lambda.is_nan() || lambda <= 0.0 {
            return self.sample_level(0, self.mag_filter, s, t);
        }
        let last = self.levels.len() - 1;
        match self.min_filter {
            GL_NEAREST | GL_LINEAR => self.sample_level(0, self.min_filter, s, t),
            GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => {
                let filter = if self.min_filter == GL_NEAREST_MIPMAP_NEAREST {
                    GL_NEAREST
                } else {
                    GL_LINEAR
                };
                // The nearest level: λ rounded.
                let d = (lambda + 0.5).floor().max(0.0) as usize;
                self.sample_level(d.min(last), filter, s, t)
            }
            _ => {
                let filter = if self.min_filter == GL_NEAREST_MIPMAP_LINEAR {
                    GL_NEAREST
                } else {
                    GL_LINEAR
                };
                let d = lambda.floor();
                let lo = d as usize;
                if lo >= last {
                    return self.sample_level(last, filter, s, t);
                }
                let f = lambda - d;
                let a = self.sample_level(lo, filter, s, t);
                let b = self.sample_level(lo + 1, filter, s, t);
                std::array::from_fn(|k| a[k] + (b[k] - a[k]) * f)
            }
        }
    }

    fn texel(&self, level: &Level, i: Option<usize>, j: Option<usize>) -> [f32; 4] {
        match (i, j) {
            (Some(i), Some(j)) => level.texels[j * level.width + i].map(f32::from),
            _ => self.border,
        }
    }

    fn sample_level(&self, index: usize, filter: GLenum, s: f32, t: f32) -> [f32; 4] {
        let level = &self.levels[index];
        let (w, h) = (level.width, level.height);
        if filter == GL_NEAREST {
            let i = wrap_nearest(self.wrap[0], s, w);
            let j = wrap_nearest(self.wrap[1], t, h);
            return self.texel(level, i, j);
        }
        let (i0, i1, a) = wrap_linear(self.wrap[0], s, w);
        let (j0, j1, b) = wrap_linear(self.wrap[1], t, h);
        let t00 = self.texel(level, i0, j0);
        let t10 = self.texel(level, i1, j0);
        let t01 = self.texel(level, i0, j1);
        let t11 = self.texel(level, i1, j1);
        std::array::from_fn(|k| {
            let lo = t00[k] + (t10[k] - t00[k]) * a;
            let hi = t01[k] + (t11[k] - t01[k]) * a;
            lo + (hi - lo) * b
        })
    }

    /// The texture environment: the fragment colour `cf` (× 255) combined
    /// with the texel `ct` (× 255).
    pub fn combine(&self, cf: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
        use BaseFormat::*;
        let has_color = self.base != Alpha;
        let has_alpha = matches!(self.base, Alpha | LuminanceAlpha | Intensity | Rgba);
        let mul = |a: f32, b: f32| a * b / 255.0;
        let mut out = cf;
        match self.env {
            Env::Combine => {
                let unit = |c: [f32; 4]| c.map(|v| v / 255.0);
                let previous = unit(cf);
                let inputs = Inputs {
                    texture: unit(ct),
                    constant: unit(self.env_color),
                    // One unit: the previous stage's colour is the primary one.
                    primary: previous,
                    previous,
                };
                if let Some(c) = &self.combiner {
                    out = c.apply(&inputs).map(|v| v * 255.0);
                }
            }
            Env::Replace => {
                if has_color {
                    out[..3].copy_from_slice(&ct[..3]);
                }
                if has_alpha {
                    out[3] = ct[3];
                }
            }
            Env::Modulate => {
                if has_color {
                    for k in 0..3 {
                        out[k] = mul(cf[k], ct[k]);
                    }
                }
                if has_alpha {
                    out[3] = mul(cf[3], ct[3]);
                }
            }
            Env::Decal => match self.base {
                Rgb => out[..3].copy_from_slice(&ct[..3]),
                Rgba => {
                    for k in 0..3 {
                        out[k] = cf[k] + mul(ct[k] - cf[k], ct[3]);
                    }
                }
                _ => {}
            },
            Env::Blend => {
                if has_color {
                    for k in 0..3 {
                        out[k] = cf[k] + mul(self.env_color[k] - cf[k], ct[k]);
                    }
                }
                if self.base == Intensity {
                    out[3] = cf[3] + mul(self.env_color[3] - cf[3], ct[3]);
                } else if has_alpha {
                    out[3] = mul(cf[3], ct[3]);
                }
            }
            Env::Add => {
                if has_color {
                    for k in 0..3 {
                        out[k] = cf[k] + ct[k];
                    }
                }
                if self.base == Intensity {
                    out[3] = cf[3] + ct[3];
                } else if has_alpha {
                    out[3] = mul(cf[3], ct[3]);
                }
            }
        }
        out
    }
}

/// The texel index for NEAREST filtering at coordinate `s` of a dimension
/// of `size` texels; `None` for the border.
fn wrap_nearest(mode: GLenum, s: f32, size: usize) -> Option<usize> {
    let n = size as f32;
    let last = size as i64 - 1;
    let index = |u: f32| (u.floor() as i64).clamp(i64::MIN / 2, i64::MAX / 2);
    match mode {
        GL_REPEAT => Some(index((s - s.floor()) * n).clamp(0, last) as usize),
        GL_MIRRORED_REPEAT => Some(index(mirror(s) * n).clamp(0, last) as usize),
        GL_CLAMP_TO_BORDER => {
            let i = index(s * n);
            (0..=last).contains(&i).then_some(i as usize)
        }
        // CLAMP and CLAMP_TO_EDGE pick the same texel for NEAREST.
        _ => Some(index(s * n).clamp(0, last) as usize),
    }
}

/// The two texel indices and the weight of the second for LINEAR
/// filtering at `s`; `None` indices are the border.
fn wrap_linear(mode: GLenum, s: f32, size: usize) -> (Option<usize>, Option<usize>, f32) {
    let n = size as f32;
    let last = size as i64 - 1;
    let split = |u: f32| {
        let u = u - 0.5;
        let f = u.floor();
        ((f as i64).clamp(i64::MIN / 2, i64::MAX / 2), u - f)
    };
    let in_range = |i: i64| (0..=last).contains(&i).then_some(i as usize);
    match mode {
        GL_REPEAT => {
            let (i, a) = split((s - s.floor()) * n);
            let m = size as i64;
            (Some(i.rem_euclid(m) as usize), Some((i + 1).rem_euclid(m) as usize), a)
        }
        GL_CLAMP_TO_EDGE | GL_MIRRORED_REPEAT => {
            let u = if mode == GL_MIRRORED_REPEAT { mirror(s) } else { s };
            let (i, a) = split(u.clamp(0.0, 1.0) * n);
            (
                Some(i.clamp(0, last) as usize),
                Some((i + 1).clamp(0, last) as usize),
                a,
            )
        }
        // CLAMP: the coordinate clamped to [0, 1], texels past the edge
        // from the border (so the edge blends with the border colour).
        GL_CLAMP => {
            let (i, a) = split(s.clamp(0.0, 1.0) * n);
            (in_range(i), in_range(i + 1), a)
        }
        _ => {
            let (i, a) = split(s.clamp(-1.0, 2.0) * n);
            (in_range(i), in_range(i + 1), a)
        }
    }
}

/// MIRRORED_REPEAT's coordinate: the fraction, reversed on odd repeats.
fn mirror(s: f32) -> f32 {
    let f = s.floor();
    let frac = s - f;
    if (f as i64).rem_euclid(2) == 0 {
        frac
    } else {
        1.0 - frac
    }
}

/// log2 approximated piecewise linearly between powers of two (exact at
/// them): llvmpipe's `fast_log2`, which its level of detail uses.
#[inline]
fn fast_log2(x: f32) -> f32 {
    if x.is_nan() || x <= 0.0 {
        return f32::NEG_INFINITY;
    }
    if x.is_infinite() {
        return f32::INFINITY;
    }
    let bits = x.to_bits();
    let exponent = ((bits >> 23) & 0xff) as i32 - 127;
    let mantissa = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    exponent as f32 + (mantissa - 1.0)
}

/// The squared scale factor ρ² from the derivatives of the normalized
/// texture coordinates along x and y (§3.8.8, the larger of the two axes'
/// lengths in texels), as llvmpipe computes it by default.
#[inline]
pub fn rho_squared(dsdx: f32, dtdx: f32, dsdy: f32, dtdy: f32, size: (f32, f32)) -> f32 {
    let (sx, tx, sy, ty) = (dsdx * size.0, dtdx * size.1, dsdy * size.0, dtdy * size.1);
    let r = (sx * sx + tx * tx).max(sy * sy + ty * ty);
    if r.is_finite() { r } else { 0.0 }
}

impl TextureStage {
    /// The base level's size, to scale coordinates into texels for λ.
    pub fn size(&self) -> (f32, f32) {
        (self.levels[0].width as f32, self.levels[0].height as f32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::texture::{TexImage, TextureObject};

    fn stage(w: usize, h: usize, texels: Vec<[u8; 4]>, min: GLenum, mag: GLenum, wrap: GLenum) -> TextureStage {
        let mut o = TextureObject::default();
        let mut img = TexImage::filled(w, h, 4, BaseFormat::Rgba, 0, [0; 4]).unwrap();
        img.texels = Arc::new(texels);
        o.set_level(0, Some(img));
        o.params.min_filter = min;
        o.params.mag_filter = mag;
        o.params.wrap_s = wrap;
        o.params.wrap_t = wrap;
        o.params.border_color = Vec4::new(0.0, 0.0, 1.0, 1.0);
        TextureStage::new(&o, GL_REPLACE, Vec4::ZERO, 0.0).unwrap()
    }

    #[test]
    fn linear_filtering_blends_neighbours_and_wraps() {
        let t = stage(2, 1, vec![[0; 4], [200; 4]], GL_LINEAR, GL_LINEAR, GL_REPEAT);
        // Halfway between the two texel centres.
        assert_eq!(t.sample(0.5, 0.5, 0.0)[0], 100.0);
        // At s = 0 REPEAT blends the last texel with the first.
        assert_eq!(t.sample(0.0, 0.5, 0.0)[0], 100.0);
        let e = stage(2, 1, vec![[0; 4], [200; 4]], GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
        assert_eq!(e.sample(0.0, 0.5, 0.0)[0], 0.0);
        // CLAMP blends the edge texel with the border colour.
        let c = stage(2, 1, vec![[0; 4], [200; 4]], GL_LINEAR, GL_LINEAR, GL_CLAMP);
        assert_eq!(c.sample(1.0, 0.5, 0.0), [100.0, 100.0, 227.5, 227.5]);
    }

    #[test]
    fn nearest_wrap_modes() {
        let t = |wrap| {
            stage(
                4,
                1,
                (0..4).map(|i| [i * 10; 4]).collect(),
                GL_NEAREST,
                GL_NEAREST,
                wrap,
            )
        };
        assert_eq!(t(GL_REPEAT).sample(1.1, 0.5, 0.0)[0], 0.0);
        assert_eq!(t(GL_MIRRORED_REPEAT).sample(1.1, 0.5, 0.0)[0], 30.0);
        assert_eq!(t(GL_CLAMP_TO_EDGE).sample(-3.0, 0.5, 0.0)[0], 0.0);
        assert_eq!(t(GL_CLAMP_TO_BORDER).sample(-0.1, 0.5, 0.0), [0.0, 0.0, 255.0, 255.0]);
    }

    #[test]
    fn rho_is_the_longer_axis_and_fast_log2_is_piecewise_linear() {
        assert_eq!(rho_squared(0.25, 0.0, 0.0, 0.125, (16.0, 16.0)), 16.0);
        assert_eq!(rho_squared(0.25, 0.5, 0.0, 0.0, (8.0, 4.0)), 8.0);
        assert_eq!(fast_log2(8.0), 3.0);
        assert_eq!(fast_log2(12.0), 3.5);
        assert_eq!(fast_log2(0.75), -0.5);
    }
}
