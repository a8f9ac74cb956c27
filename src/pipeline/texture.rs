//! The texturing stage of the fragment pipeline (OpenGL 1.5 §3.8.8–3.8.13):
//! the level of detail from the derivatives of the texture coordinates,
//! wrapping, NEAREST/LINEAR filtering within and between mipmap levels,
//! and the texture environment that combines the texel with the fragment's
//! colour.
//!
//! A [`TextureStage`] is made once per state from a complete texture
//! object; the fragment stage calls [`TextureStage::apply`] per fragment.

use std::sync::{Arc, OnceLock};

use glam::Vec4;
use wide::{f32x8, i16x8, i32x8, u8x16, u16x8};

use super::combine::{CombineSetup, Inputs, UnitSlots};
use crate::abi::gl::*;
use crate::abi::glext::{GL_COMPARE_R_TO_TEXTURE, GL_MIRRORED_REPEAT};
use crate::abi::types::GLenum;
use crate::gl::texture::combine::Combine;
use crate::gl::texture::formats::decode_depth;
use crate::gl::texture::targets::cube_face;
use crate::gl::texture::{BaseFormat, Target, TexImage, TextureObject};

/// One mipmap level as sampling reads it.
#[derive(Clone, Debug)]
struct Level {
    size: [usize; 3],
    texels: Arc<Vec<[u8; 4]>>,
}

impl Level {
    fn bytes(&self) -> usize {
        self.texels.len() * 4
    }

    fn of(img: &TexImage) -> Level {
        Level {
            size: img.size(),
            texels: Arc::clone(&img.texels),
        }
    }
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
    /// The texture unit (0-based) whose stage this is.
    unit: usize,
    target: Target,
    /// The mipmap chain from the base level, per face (six for a cube map).
    faces: Vec<Vec<Level>>,
    /// The base format the environment sees (a depth texture's by its
    /// `GL_DEPTH_TEXTURE_MODE`).
    base: BaseFormat,
    min_filter: GLenum,
    mag_filter: GLenum,
    wrap: [GLenum; 3],
    /// The border colour × 255.
    border: [f32; 4],
    min_lod: f32,
    max_lod: f32,
    /// The object's and the unit's LOD bias together.
    bias: f32,
    /// A bias or a LOD clamp applies.
    adjusted: bool,
    /// Depth textures: the comparison function, when `GL_TEXTURE_COMPARE_MODE`
    /// is `GL_COMPARE_R_TO_TEXTURE`.
    compare: Option<GLenum>,
    /// A depth texture: its values are returned as this base format.
    depth: bool,
    env: Env,
    /// The environment colour × 255.
    env_color: [f32; 4],
    /// The combiner, with `Env::Combine`.
    combiner: Option<CombineSetup>,
    /// The eight-lane sampler, when the state is its common case.
    wide: Option<Wide2d>,
}

/// How the eight-lane sampler wraps a coordinate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum WideWrap {
    Repeat,
    /// `GL_REPEAT` where every level's dimension is a power of two: the
    /// two texel indices wrapped by a bit mask.
    RepeatPow2,
    ClampToEdge,
}

/// How the eight-lane sampler chooses mipmap levels when minifying.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum WideMip {
    /// `GL_LINEAR`: the base level only.
    Base,
    /// `GL_LINEAR_MIPMAP_NEAREST`.
    Nearest,
    /// `GL_LINEAR_MIPMAP_LINEAR`: two bilinear lookups blended.
    Linear,
}

/// The state the eight-lane sampler handles, chosen once per state: a 2D
/// colour texture, `GL_LINEAR` magnification with bilinear minification
/// (with or without mipmaps) or `GL_NEAREST` magnification with nearest
/// minification (with or without mipmaps), REPEAT or CLAMP_TO_EDGE on both
/// axes. In f32 it computes what [`TextureStage::sample`] does, operation
/// for operation, so its texels are bit-identical to the one-fragment path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Wide2d {
    wrap: [WideWrap; 2],
    mip: WideMip,
    /// NEAREST within each level (else LINEAR).
    nearest: bool,
    /// Filtering with 8-bit weights in 16-bit integers, as llvmpipe filters
    /// 8-bit textures (the default); else in f32.
    fixed: bool,
}

impl Wide2d {
    /// `pow2[k]`: every level's dimension `k` is a power of two.
    fn of(target: Target, depth: bool, min: GLenum, mag: GLenum, wrap: [GLenum; 2], pow2: [bool; 2]) -> Option<Wide2d> {
        if target != Target::D2 || depth {
            return None;
        }
        let (nearest, mip) = match (mag, min) {
            (GL_LINEAR, GL_LINEAR) => (false, WideMip::Base),
            (GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST) => (false, WideMip::Nearest),
            (GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR) => (false, WideMip::Linear),
            (GL_NEAREST, GL_NEAREST) => (true, WideMip::Base),
            (GL_NEAREST, GL_NEAREST_MIPMAP_NEAREST) => (true, WideMip::Nearest),
            (GL_NEAREST, GL_NEAREST_MIPMAP_LINEAR) => (true, WideMip::Linear),
            _ => return None,
        };
        let wrap_of = |w: GLenum, pow2: bool| match w {
            GL_REPEAT if pow2 => Some(WideWrap::RepeatPow2),
            GL_REPEAT => Some(WideWrap::Repeat),
            GL_CLAMP_TO_EDGE => Some(WideWrap::ClampToEdge),
            _ => None,
        };
        Some(Wide2d {
            wrap: [wrap_of(wrap[0], pow2[0])?, wrap_of(wrap[1], pow2[1])?],
            mip,
            nearest,
            fixed: true,
        })
    }
}

impl TextureStage {
    /// The bytes of texels this stage keeps alive (every level of every
    /// face), which a binned triangle's state holds until it is shaded.
    pub fn texel_bytes(&self) -> usize {
        self.faces.iter().flatten().map(Level::bytes).sum()
    }

    /// The stage for `object` bound to `target` under `env_mode`, or `None`
    /// when the texture is not complete (texturing is then as if disabled,
    /// §3.8.10).
    pub fn new(
        target: Target,
        object: &TextureObject,
        env_mode: GLenum,
        env_color: Vec4,
        unit_bias: f32,
    ) -> Option<TextureStage> {
        let chains = if target == Target::Cube {
            object.cube_chains()?
        } else {
            vec![object.complete_levels()?]
        };
        let p = &object.params;
        let first = chains[0][0];
        let faces: Vec<Vec<Level>> = chains
            .iter()
            .map(|c| c.iter().map(|i| Level::of(i)).collect())
            .collect();
        let levels_len = faces[0].len();
        let env = match env_mode {
            GL_REPLACE => Env::Replace,
            GL_DECAL => Env::Decal,
            GL_BLEND => Env::Blend,
            GL_ADD => Env::Add,
            _ => Env::Modulate,
        };
        let depth = first.base == BaseFormat::Depth;
        let base = if depth {
            match p.depth_mode {
                GL_INTENSITY => BaseFormat::Intensity,
                GL_ALPHA => BaseFormat::Alpha,
                _ => BaseFormat::Luminance,
            }
        } else {
            first.base
        };
        let pow2 = |k: usize| faces[0].iter().all(|l| l.size[k].is_power_of_two());
        let wide = Wide2d::of(
            target,
            depth,
            p.min_filter,
            p.mag_filter,
            [p.wrap_s, p.wrap_t],
            [pow2(0), pow2(1)],
        );
        Some(TextureStage {
            unit: 0,
            target,
            faces,
            base,
            min_filter: p.min_filter,
            mag_filter: p.mag_filter,
            wrap: [p.wrap_s, p.wrap_t, p.wrap_r],
            // The border colour takes the texture's base format (table
            // 3.15), as a texel does; a depth border is its red.
            border: if depth {
                p.border_color.to_array()
            } else {
                first.base.expand(p.border_color.to_array())
            }
            .map(|c| c * 255.0),
            min_lod: p.min_lod,
            max_lod: p.max_lod,
            bias: p.lod_bias + unit_bias,
            adjusted: p.lod_bias + unit_bias != 0.0 || p.min_lod > 0.0 || p.max_lod < (levels_len - 1) as f32,
            compare: (depth && p.compare_mode == GL_COMPARE_R_TO_TEXTURE).then_some(p.compare_func),
            depth,
            env,
            env_color: (env_color * 255.0).to_array(),
            combiner: None,
            wide,
        })
    }

    /// The stage with the `GL_COMBINE` environment `c` (in place of the
    /// mode given to [`Self::new`]); `units` says where the other textured
    /// units' texels are, for the crossbar's sources.
    pub fn with_combine(mut self, c: &Combine, units: &UnitSlots<'_>) -> TextureStage {
        self.env = Env::Combine;
        self.combiner = Some(CombineSetup::new(c, units));
        // The combiner's DOT3 and scales multiply a texel's last bit up to
        // eightfold; there f32 filtering stays nearer llvmpipe (measured
        // in docs/trade.md) than 8-bit weights, whose rounding a coordinate
        // a hair from llvmpipe's can tip.
        self.with_float_filtering()
    }

    /// The stage as texture unit `unit`'s.
    pub fn for_unit(mut self, unit: usize) -> TextureStage {
        self.unit = unit;
        self
    }

    /// The texture unit whose coordinates the stage samples at.
    pub fn unit(&self) -> usize {
        self.unit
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

    /// The coordinates the level of detail is measured in: a cube map's
    /// face coordinates (on the face of the major axis), else (s, t, r).
    pub fn lod_coords(&self, c: [f32; 3]) -> [f32; 3] {
        if self.target == Target::Cube {
            let (_, s, t) = cube_face(c[0], c[1], c[2]);
            [s, t, 0.0]
        } else {
            c
        }
    }

    /// The texel colour (× 255) at texture coordinates `c` = (s, t, r)
    /// with level of detail `lambda` (from [`Self::lambda`]).
    pub fn sample(&self, c: [f32; 3], lambda: f32) -> [f32; 4] {
        let (chain, c) = if self.target == Target::Cube {
            let (face, s, t) = cube_face(c[0], c[1], c[2]);
            (&self.faces[face], [s, t, c[2]])
        } else {
            (&self.faces[0], c)
        };
        let v = self.sample_chain(chain, c, lambda);
        if self.depth { self.depth_value(v[0]) } else { v }
    }

    /// A depth texture's value (or comparison result) × 255 as the texel
    /// `GL_DEPTH_TEXTURE_MODE` makes of it.
    fn depth_value(&self, d: f32) -> [f32; 4] {
        match self.base {
            BaseFormat::Intensity => [d; 4],
            BaseFormat::Alpha => [0.0, 0.0, 0.0, d],
            _ => [d, d, d, 255.0],
        }
    }

    fn sample_chain(&self, chain: &[Level], c: [f32; 3], lambda: f32) -> [f32; 4] {
        // λ ≤ 0 magnifies (c = 0, as Mesa's drivers choose it).
        if lambda.is_nan() || lambda <= 0.0 {
            return self.sample_level(&chain[0], self.mag_filter, c);
        }
        let last = chain.len() - 1;
        match self.min_filter {
            GL_NEAREST | GL_LINEAR => self.sample_level(&chain[0], self.min_filter, c),
            GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => {
                let filter = if self.min_filter == GL_NEAREST_MIPMAP_NEAREST {
                    GL_NEAREST
                } else {
                    GL_LINEAR
                };
                // The nearest level: λ rounded.
                let d = floor(lambda + 0.5).max(0.0) as usize;
                self.sample_level(&chain[d.min(last)], filter, c)
            }
            _ => {
                let filter = if self.min_filter == GL_NEAREST_MIPMAP_LINEAR {
                    GL_NEAREST
                } else {
                    GL_LINEAR
                };
                let d = floor(lambda);
                let lo = d as usize;
                if lo >= last {
                    return self.sample_level(&chain[last], filter, c);
                }
                let f = lambda - d;
                let a = self.sample_level(&chain[lo], filter, c);
                let b = self.sample_level(&chain[lo + 1], filter, c);
                std::array::from_fn(|k| a[k] + (b[k] - a[k]) * f)
            }
        }
    }

    /// The texel at `at` (`None` coordinates: the border), or for a depth
    /// comparison 255 where the reference `r` passes against it, else 0.
    fn texel(&self, level: &Level, at: [Option<usize>; 3], r: f32) -> [f32; 4] {
        let t = match at {
            [Some(i), Some(j), Some(k)] => {
                let t = level.texels[(k * level.size[1] + j) * level.size[0] + i];
                if self.depth {
                    [decode_depth(t) * 255.0; 4]
                } else {
                    t.map(f32::from)
                }
            }
            _ => self.border,
        };
        match self.compare {
            Some(func) => {
                let pass = compare(func, r.clamp(0.0, 1.0), t[0] / 255.0);
                [if pass { 255.0 } else { 0.0 }; 4]
            }
            None => t,
        }
    }

    fn sample_level(&self, level: &Level, filter: GLenum, c: [f32; 3]) -> [f32; 4] {
        let dims = self.target.dims();
        let r = c[2];
        if filter == GL_NEAREST {
            let mut at = [Some(0); 3];
            for k in 0..dims {
                at[k] = wrap_nearest(self.wrap[k], c[k], level.size[k]);
            }
            return self.texel(level, at, r);
        }
        let mut lo = [Some(0); 3];
        let mut hi = [Some(0); 3];
        let mut w = [0.0f32; 3];
        for k in 0..dims {
            (lo[k], hi[k], w[k]) = wrap_linear(self.wrap[k], c[k], level.size[k]);
        }
        let [a, b, g] = w;
        // The common case, a 2D colour texture with all four texels inside
        // (no border, no depth comparison): read them straight from the level.
        if dims == 2
            && !self.depth
            && self.compare.is_none()
            && let (Some(i0), Some(i1), Some(j0), Some(j1)) = (lo[0], hi[0], lo[1], hi[1])
        {
            let width = level.size[0];
            let at = |i: usize, j: usize| level.texels[j * width + i].map(f32::from);
            let (t00, t10, t01, t11) = (at(i0, j0), at(i1, j0), at(i0, j1), at(i1, j1));
            return std::array::from_fn(|k| {
                let lo = t00[k] + (t10[k] - t00[k]) * a;
                let hi = t01[k] + (t11[k] - t01[k]) * a;
                lo + (hi - lo) * b
            });
        }
        let bilinear = |z: Option<usize>| {
            let t00 = self.texel(level, [lo[0], lo[1], z], r);
            let t10 = self.texel(level, [hi[0], lo[1], z], r);
            let t01 = self.texel(level, [lo[0], hi[1], z], r);
            let t11 = self.texel(level, [hi[0], hi[1], z], r);
            std::array::from_fn::<f32, 4, _>(|k| {
                let lo = t00[k] + (t10[k] - t00[k]) * a;
                let hi = t01[k] + (t11[k] - t01[k]) * a;
                lo + (hi - lo) * b
            })
        };
        let near = bilinear(lo[2]);
        if dims < 3 {
            return near;
        }
        let far = bilinear(hi[2]);
        std::array::from_fn(|k| near[k] + (far[k] - near[k]) * g)
    }

    /// The texture environment (§3.8.13): the colour `cf` (× 255) from the
    /// previous unit (the primary colour for the first) combined with the
    /// texel `ct` (× 255). `GL_COMBINE` may also read the fragment's
    /// `primary` colour and every textured unit's texel (`texels`, by slot).
    pub fn combine(&self, cf: [f32; 4], ct: [f32; 4], primary: [f32; 4], texels: &[[f32; 4]]) -> [f32; 4] {
        use BaseFormat::*;
        let has_color = self.base != Alpha;
        let has_alpha = matches!(self.base, Alpha | LuminanceAlpha | Intensity | Rgba);
        let mul = |a: f32, b: f32| a * b / 255.0;
        let mut out = cf;
        match self.env {
            Env::Combine => {
                let unit = |c: [f32; 4]| c.map(|v| v / 255.0);
                let inputs = Inputs {
                    texture: unit(ct),
                    constant: unit(self.env_color),
                    primary: unit(primary),
                    previous: unit(cf),
                    texels,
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

impl TextureStage {
    /// Whether [`Self::sample8`] samples the eight lanes together (else it
    /// samples them one at a time).
    pub fn samples_by_8(&self) -> bool {
        self.wide.is_some()
    }

    /// The texels (× 255, one vector per channel) of eight fragments at
    /// coordinates `c` = (s, t, r) with levels of detail `lambda`: the same
    /// values as [`Self::sample`] per lane.
    pub fn sample8(&self, c: [f32x8; 3], lambda: &[f32; 8]) -> [f32x8; 4] {
        self.sample8_with(c, lambda, WIDE_TRILINEAR.get().copied())
    }

    /// [`Self::sample8`] with fixed-point trilinear filtering by `trilinear`
    /// (`None`: the baseline target's).
    pub fn sample8_with(&self, c: [f32x8; 3], lambda: &[f32; 8], trilinear: Option<TrilinearFn>) -> [f32x8; 4] {
        let Some(wide) = self.wide else {
            let [s, t, r] = c.map(|v| v.to_array());
            let mut out = [[0.0f32; 8]; 4];
            for k in 0..8 {
                let texel = self.sample([s[k], t[k], r[k]], lambda[k]);
                for (o, v) in out.iter_mut().zip(texel) {
                    o[k] = v;
                }
            }
            return out.map(f32x8::from);
        };
        if let Some(args) = self.trilinear_args(c, lambda) {
            return match trilinear {
                Some(kernel) => kernel(&args),
                None => args.baseline(),
            };
        }
        let chain = &self.faces[0];
        let (near, far, blend) = choose_levels8(wide.mip, chain.len() - 1, f32x8::from(*lambda));
        let (near, far, blend) = (level_indices(near), level_indices(far), blend.to_array());
        if wide.nearest {
            // Texels, no weights: f32 and fixed point are the same, and the
            // levels blend in f32 as `sample_chain` blends them.
            let a = nearest8(chain, &near, wide.wrap, c[0], c[1]);
            if near == far {
                return a;
            }
            let b = nearest8(chain, &far, wide.wrap, c[0], c[1]);
            let f = f32x8::from(blend);
            return std::array::from_fn(|k| a[k] + (b[k] - a[k]) * f);
        }
        let a = bilinear8(chain, &near, wide.wrap, c[0], c[1]);
        if near == far {
            return a;
        }
        let b = bilinear8(chain, &far, wide.wrap, c[0], c[1]);
        let f = f32x8::from(blend);
        std::array::from_fn(|k| a[k] + (b[k] - a[k]) * f)
    }

    /// Whether the AVX2 textured span takes the stage whole: the
    /// eight-lane sampler's fixed-point LINEAR filtering (with or without
    /// mipmaps) and the REPLACE or MODULATE environment.
    pub fn fixed_linear_by_8(&self) -> bool {
        matches!(self.wide, Some(w) if w.fixed && !w.nearest) && matches!(self.env, Env::Replace | Env::Modulate)
    }

    /// The stage with filtering in f32 (the one-fragment path's arithmetic)
    /// in place of 8-bit fixed point, for `--quality exact`.
    pub fn with_float_filtering(mut self) -> TextureStage {
        if let Some(w) = &mut self.wide {
            w.fixed = false;
        }
        self
    }

    /// [`Self::lambda`] for eight squared scale factors.
    pub fn lambda8(&self, rho2: f32x8) -> f32x8 {
        if self.adjusted || self.mip_linear() {
            let v = f32x8::splat(0.5) * fast_log2_8(rho2) + f32x8::splat(self.bias);
            // f32::clamp's order, which keeps NaN.
            let (lo, hi) = (f32x8::splat(self.min_lod), f32x8::splat(self.max_lod));
            let v = v.simd_lt(lo).bitselect(lo, v);
            v.simd_gt(hi).bitselect(hi, v)
        } else {
            f32x8::from(rho2.to_array().map(|r| self.lambda(r)))
        }
    }

    /// The environment of eight fragments at once, for REPLACE and MODULATE
    /// (the same arithmetic as [`Self::combine`]); `None` for the others.
    pub fn combine8(&self, cf: [f32x8; 4], ct: [f32x8; 4]) -> Option<[f32x8; 4]> {
        use BaseFormat::*;
        let has_color = self.base != Alpha;
        let has_alpha = matches!(self.base, Alpha | LuminanceAlpha | Intensity | Rgba);
        let mix = |k: usize| match self.env {
            Env::Replace => ct[k],
            _ => cf[k] * ct[k] / f32x8::splat(255.0),
        };
        if !matches!(self.env, Env::Replace | Env::Modulate) {
            return None;
        }
        Some(std::array::from_fn(|k| {
            if (k < 3 && has_color) || (k == 3 && has_alpha) {
                mix(k)
            } else {
                cf[k]
            }
        }))
    }
}

impl TextureStage {
    /// What [`Self::sample8_with`] hands a fixed-point trilinear kernel for
    /// coordinates `c` and levels of detail `lambda` (`None`: not a stage
    /// that filters so); the AVX2 tests hand the same to both kernels.
    pub fn trilinear_args(&self, c: [f32x8; 3], lambda: &[f32; 8]) -> Option<Trilinear<'_>> {
        let wide = self.wide.filter(|w| w.fixed && !w.nearest)?;
        let chain = &self.faces[0];
        let (near, far, blend) = choose_levels8(wide.mip, chain.len() - 1, f32x8::from(*lambda));
        Some(Trilinear {
            chain,
            near,
            far,
            blend,
            wrap: wide.wrap,
            s: c[0],
            t: c[1],
        })
    }
}

/// Each lane's two mipmap levels (at most `last`, the chain's last) and the
/// weight of the second (0 when one level is sampled), as `sample_chain`
/// chooses them for the level of detail `lambda`, in vectors: λ ≤ 0 or NaN
/// magnifies (the base level).
#[inline(always)]
fn choose_levels8(mip: WideMip, last: usize, lambda: f32x8) -> (i32x8, i32x8, f32x8) {
    let minified = lambda.simd_gt(f32x8::ZERO);
    let last_f = f32x8::splat(last as f32);
    let minified_i: i32x8 = bytemuck::cast(minified);
    let (near, far, blend) = match mip {
        WideMip::Base => return (i32x8::ZERO, i32x8::ZERO, f32x8::ZERO),
        WideMip::Nearest => {
            // floor(λ + 0.5) ≥ 0 here; the clamp in f32 first takes +∞ to
            // the last level, as the saturating `as usize` and `min` do.
            let d = floor8(lambda + f32x8::splat(0.5)).fast_min(last_f).fast_trunc_int();
            (d, d, f32x8::ZERO)
        }
        WideMip::Linear => {
            let d = floor8(lambda);
            let past = d.simd_ge(last_f);
            let past_i: i32x8 = bytemuck::cast(past);
            let lo = d.fast_min(last_f).fast_trunc_int();
            let last_i = i32x8::splat(last as i32);
            (
                past_i.select(last_i, lo),
                past_i.select(last_i, lo + i32x8::splat(1)),
                past.bitselect(f32x8::ZERO, lambda - d),
            )
        }
    };
    (
        minified_i.select(near, i32x8::ZERO),
        minified_i.select(far, i32x8::ZERO),
        minified.bitselect(blend, f32x8::ZERO),
    )
}

/// Level indices from [`choose_levels8`] (0 ≤ index ≤ the last level).
#[inline(always)]
fn level_indices(v: i32x8) -> [usize; 8] {
    v.to_array().map(|l| l as usize)
}

/// Bilinear filtering of eight lanes, each in its level `levels[k]` of
/// `chain`: what `sample_level` computes for a 2D colour texture whose
/// wrap modes keep all four texels inside.
fn bilinear8(chain: &[Level], levels: &[usize; 8], wrap: [WideWrap; 2], s: f32x8, t: f32x8) -> [f32x8; 4] {
    let width: [i32; 8] = std::array::from_fn(|k| chain[levels[k]].size[0] as i32);
    let height: [i32; 8] = std::array::from_fn(|k| chain[levels[k]].size[1] as i32);
    let (i0, i1, a) = wrap_linear8(wrap[0], s, i32x8::from(width));
    let (j0, j1, b) = wrap_linear8(wrap[1], t, i32x8::from(height));
    let [t00, t10, t01, t11] = quad_texels(chain, levels, &width, [i0, i1], [j0, j1]);
    let channel = |t: i32x8, k: usize| ((t >> (8 * k as i32)) & i32x8::splat(0xff)).round_float();
    std::array::from_fn(|k| {
        let (t00, t10, t01, t11) = (channel(t00, k), channel(t10, k), channel(t01, k), channel(t11, k));
        let lo = t00 + (t10 - t00) * a;
        let hi = t01 + (t11 - t01) * a;
        lo + (hi - lo) * b
    })
}

/// The four texels around each of eight lanes (columns `i`, rows `j` of
/// its level `levels[k]`, whose widths are `width`), as packed RGBA.
fn quad_texels(chain: &[Level], levels: &[usize; 8], width: &[i32; 8], i: [i32x8; 2], j: [i32x8; 2]) -> [i32x8; 4] {
    // Usually all eight lanes read one level.
    if levels.iter().all(|&l| l == levels[0]) {
        return level_texels(&chain[levels[0]], i, j);
    }
    let (i0, i1) = (i[0].to_array(), i[1].to_array());
    let rows = |j: i32x8| -> [i32; 8] {
        let j = j.to_array();
        std::array::from_fn(|k| j[k] * width[k])
    };
    let (row0, row1) = (rows(j[0]), rows(j[1]));
    let at = |row: [i32; 8], i: [i32; 8]| -> [i32; 8] { std::array::from_fn(|k| row[k] + i[k]) };
    gather4(
        |k| &chain[levels[k]].texels[..],
        [at(row0, i0), at(row0, i1), at(row1, i0), at(row1, i1)],
    )
}

/// The four texels around each of eight lanes in one level (columns `i`,
/// rows `j`), as packed RGBA.
#[inline(always)]
fn level_texels(level: &Level, i: [i32x8; 2], j: [i32x8; 2]) -> [i32x8; 4] {
    let texels = &level.texels[..];
    // Rows and widths are below 2^15 (`MAX_TEXTURE_SIZE`): each row's
    // offset is one 16 × 16-bit product.
    let width = i16x8::splat(level.size[0] as i16);
    let row = |j: i32x8| i16x8::from_i32x8_saturate(j).widening_mul(width);
    let (row0, row1) = (row(j[0]), row(j[1]));
    // Away from a REPEAT wrap and from a clamped edge, each lane's second
    // column follows its first in memory: a row's two texels are one
    // 8-byte read.
    if (i[1] - i[0]).simd_eq(i32x8::splat(1)).all() {
        return gather_pairs(texels, (row0 + i[0]).to_array(), (row1 + i[0]).to_array());
    }
    gather4(
        |_| texels,
        [row0 + i[0], row0 + i[1], row1 + i[0], row1 + i[1]].map(|v| v.to_array()),
    )
}

/// The bilinear texels of lanes whose two columns are adjacent: texels
/// `at0[k]` and the next (row 0), `at1[k]` and the next (row 1), as packed
/// RGBA in [`gather4`]'s order.
#[inline(always)]
fn gather_pairs(texels: &[[u8; 4]], at0: [i32; 8], at1: [i32; 8]) -> [i32x8; 4] {
    let [t00, t10] = pair_columns(texels, at0);
    let [t01, t11] = pair_columns(texels, at1);
    [t00, t10, t01, t11]
}

/// Texels `at[k]` and `at[k] + 1` of eight lanes, as two vectors (the
/// first texels, the second ones): two lanes' pairs read into a vector,
/// then the columns taken apart by shuffles rather than lane by lane.
#[inline(always)]
fn pair_columns(texels: &[[u8; 4]], at: [i32; 8]) -> [i32x8; 2] {
    let two =
        |m: usize| -> [i32; 4] { bytemuck::cast([texel_pair(texels, at[2 * m]), texel_pair(texels, at[2 * m + 1])]) };
    let v = [two(0), two(1), two(2), two(3)];
    [
        i32x8::from([v[0][0], v[0][2], v[1][0], v[1][2], v[2][0], v[2][2], v[3][0], v[3][2]]),
        i32x8::from([v[0][1], v[0][3], v[1][1], v[1][3], v[2][1], v[2][3], v[3][1], v[3][3]]),
    ]
}

/// Texels `at` and `at + 1` as one 8-byte read (the index is not
/// negative: as u32 it needs only the upper bound checked).
#[inline(always)]
fn texel_pair(texels: &[[u8; 4]], at: i32) -> u64 {
    let at = at as u32 as usize;
    let p = &texels[at..at + 2];
    u64::from(u32::from_le_bytes(p[0])) | u64::from(u32::from_le_bytes(p[1])) << 32
}

/// The texels at indices `at[n][k]` of `texels_of(k)` (for each lane `k`
/// the four bilinear texels: row 0's two columns, then row 1's), as packed
/// RGBA.
#[inline(always)]
fn gather4<'a>(texels_of: impl Fn(usize) -> &'a [[u8; 4]], at: [[i32; 8]; 4]) -> [i32x8; 4] {
    let mut t = [[0i32; 8]; 4];
    for k in 0..8 {
        let texels = texels_of(k);
        for n in 0..4 {
            t[n][k] = i32::from_le_bytes(texels[at[n][k] as u32 as usize]);
        }
    }
    t.map(i32x8::from)
}

/// The arguments of [`fixed_trilinear8`]: eight lanes' levels, the weight
/// of the second, the wrap modes and the coordinates.
pub struct Trilinear<'a> {
    chain: &'a [Level],
    near: i32x8,
    far: i32x8,
    blend: f32x8,
    wrap: [WideWrap; 2],
    s: f32x8,
    t: f32x8,
}

impl Trilinear<'_> {
    /// [`fixed_trilinear8`] on the baseline target.
    fn baseline(&self) -> [f32x8; 4] {
        fixed_trilinear8(self.chain, self.near, self.far, self.blend, self.wrap, self.s, self.t)
    }
}

/// A kernel computing what [`fixed_trilinear8`] computes (bit for bit),
/// compiled for a wider instruction set than the baseline target's.
pub type TrilinearFn = fn(&Trilinear<'_>) -> [f32x8; 4];

/// The kernel the FFI layer installs once it knows what the CPU has.
static WIDE_TRILINEAR: OnceLock<TrilinearFn> = OnceLock::new();

/// Makes the eight-lane sampler filter in fixed point with `kernel` for the
/// rest of the process (the first kernel installed stays).
pub fn install_wide_trilinear(kernel: TrilinearFn) {
    let _ = WIDE_TRILINEAR.get_or_init(|| kernel);
}

#[cfg(target_arch = "x86_64")]
pub mod avx2;
pub(crate) mod span_lod;

/// Trilinear (or bilinear, where `near == far`) filtering of eight lanes
/// in 8.8 fixed point, as llvmpipe filters 8-bit textures: coordinates
/// rounded to 1/256 of a texel, 8-bit weights, each lerp
/// `a + (w·(b − a) + 128) >> 8`, the two levels blended by the level of
/// detail's fraction truncated to 8 bits. The result is by channel (× 255),
/// whole numbers.
fn fixed_trilinear8(
    chain: &[Level],
    near: i32x8,
    far: i32x8,
    blend: f32x8,
    wrap: [WideWrap; 2],
    s: f32x8,
    t: f32x8,
) -> [f32x8; 4] {
    let mut texels = fixed_bilinear_levels8(chain, near, wrap, s, t);
    let w = (blend * f32x8::splat(256.0))
        .fast_trunc_int()
        .max(i32x8::splat(0))
        .min(i32x8::splat(255));
    // A weight of 0 keeps the first level's value as it is: the second
    // level is read only when some lane blends it in.
    if w.simd_ne(i32x8::ZERO).any() {
        let other = fixed_bilinear_levels8(chain, far, wrap, s, t);
        let w = spread_bytes(in_every_byte(w));
        for k in 0..4 {
            texels[k] = lerp_u8(texels[k], other[k], w[k]);
        }
    }
    // Back to one packed RGBA texel per lane, then by channel.
    let packed: [i32x8; 1] = bytemuck::cast([
        u8x16::narrow_i16x8(bytemuck::cast(texels[0]), bytemuck::cast(texels[1])),
        u8x16::narrow_i16x8(bytemuck::cast(texels[2]), bytemuck::cast(texels[3])),
    ]);
    std::array::from_fn(|k| ((packed[0] >> (8 * k as i32)) & i32x8::splat(0xff)).round_float())
}

/// `a + (w·(b − a) + 128) >> 8` on 8-bit values held in 16 bits, computed
/// as `(a·(256 − w) + b·w + 128) >> 8`, which stays within 16 bits.
#[inline(always)]
fn lerp_u8(a: u16x8, b: u16x8, w: u16x8) -> u16x8 {
    (a * (u16x8::splat(256) - w) + b * w + u16x8::splat(128)) >> 8_u16
}

/// A byte value (0..=255 in each lane) copied into all four bytes.
#[inline(always)]
fn in_every_byte(v: i32x8) -> i32x8 {
    let v = v | (v << 8_i32);
    v | (v << 16_i32)
}

/// Eight packed 4-byte values (a texel or a weight in each byte) as four
/// vectors of two lanes' bytes each, widened to 16 bits.
#[inline(always)]
fn spread_bytes(v: i32x8) -> [u16x8; 4] {
    let [lo, hi]: [u8x16; 2] = bytemuck::cast(v);
    [
        u16x8::from_u8x16_low(lo),
        u16x8::from_u8x16_high(lo),
        u16x8::from_u8x16_low(hi),
        u16x8::from_u8x16_high(hi),
    ]
}

/// Fixed-point bilinear filtering of eight lanes, each in its level
/// `levels[k]` of `chain`: two lanes' RGBA in each of the four vectors.
#[inline(always)]
fn fixed_bilinear_levels8(chain: &[Level], levels: i32x8, wrap: [WideWrap; 2], s: f32x8, t: f32x8) -> [u16x8; 4] {
    let first = levels.to_array()[0];
    // Usually all eight lanes read one level: its size and texels looked
    // up once.
    if levels.simd_eq(i32x8::splat(first)).all() {
        let level = &chain[first as usize];
        let size = level.size.map(|n| i32x8::splat(n as i32));
        let (i0, i1, a) = wrap_fixed8(wrap[0], s, size[0]);
        let (j0, j1, b) = wrap_fixed8(wrap[1], t, size[1]);
        fixed_filter(level_texels(level, [i0, i1], [j0, j1]), a, b)
    } else {
        fixed_bilinear8(chain, &level_indices(levels), wrap, s, t)
    }
}

/// [`fixed_bilinear_levels8`] where the lanes read different levels.
#[inline(never)]
fn fixed_bilinear8(chain: &[Level], levels: &[usize; 8], wrap: [WideWrap; 2], s: f32x8, t: f32x8) -> [u16x8; 4] {
    let width: [i32; 8] = std::array::from_fn(|k| chain[levels[k]].size[0] as i32);
    let height: [i32; 8] = std::array::from_fn(|k| chain[levels[k]].size[1] as i32);
    let (i0, i1, a) = wrap_fixed8(wrap[0], s, i32x8::from(width));
    let (j0, j1, b) = wrap_fixed8(wrap[1], t, i32x8::from(height));
    fixed_filter(quad_texels(chain, levels, &width, [i0, i1], [j0, j1]), a, b)
}

/// The 8-bit bilinear filter of four texels per lane (packed RGBA: row 0's
/// two columns, then row 1's) with the 8-bit weights `a` (between the
/// columns) and `b` (between the rows).
#[inline(always)]
fn fixed_filter(texels: [i32x8; 4], a: i32x8, b: i32x8) -> [u16x8; 4] {
    let [t00, t10, t01, t11] = texels.map(spread_bytes);
    // Each weight in all four bytes of its lane, so in all four channels.
    let a = spread_bytes(in_every_byte(a));
    let b = spread_bytes(in_every_byte(b));
    std::array::from_fn(|k| {
        let lo = lerp_u8(t00[k], t10[k], a[k]);
        let hi = lerp_u8(t01[k], t11[k], a[k]);
        lerp_u8(lo, hi, b[k])
    })
}

/// The two texel indices and the 8-bit weight of the second for
/// fixed-point LINEAR filtering: the coordinate in 1/256 texels, rounded,
/// less half a texel. NaN coordinates give some texel inside.
fn wrap_fixed8(mode: WideWrap, s: f32x8, size: i32x8) -> (i32x8, i32x8, i32x8) {
    let n256: f32x8 = (size << 8_i32).round_float();
    let u = match mode {
        WideWrap::Repeat | WideWrap::RepeatPow2 => s - floor8(s),
        WideWrap::ClampToEdge => {
            let lo = s.simd_lt(f32x8::ZERO).bitselect(f32x8::ZERO, s);
            lo.simd_gt(f32x8::ONE).bitselect(f32x8::ONE, lo)
        }
    };
    let x = (u * n256).fast_round_int() - i32x8::splat(128);
    let i: i32x8 = x >> 8_i32;
    let weight = x & i32x8::splat(0xff);
    let last = size - i32x8::splat(1);
    let inside = |i: i32x8| i.max(i32x8::splat(0)).min(last);
    let (i0, i1) = match mode {
        WideWrap::Repeat => {
            let i1 = i + i32x8::splat(1);
            let i0 = i.simd_lt(i32x8::splat(0)).select(i + size, i);
            let i1 = i1.simd_ge(size).select(i1 - size, i1);
            (inside(i0), inside(i1))
        }
        // The mask keeps any index inside, NaN's too.
        WideWrap::RepeatPow2 => (i & last, (i + i32x8::splat(1)) & last),
        WideWrap::ClampToEdge => (inside(i), inside(i + i32x8::splat(1))),
    };
    (i0, i1, weight)
}

/// [`wrap_linear`] for eight lanes of REPEAT or CLAMP_TO_EDGE, with each
/// lane's dimension `size`. The indices are kept inside even for NaN
/// coordinates (whose weights are NaN, as in the one-lane path).
fn wrap_linear8(mode: WideWrap, s: f32x8, size: i32x8) -> (i32x8, i32x8, f32x8) {
    let n = size.round_float();
    let u = match mode {
        WideWrap::Repeat | WideWrap::RepeatPow2 => (s - floor8(s)) * n,
        // The clamp keeps NaN, as `f32::clamp` does.
        WideWrap::ClampToEdge => {
            let lo = s.simd_lt(f32x8::ZERO).bitselect(f32x8::ZERO, s);
            lo.simd_gt(f32x8::ONE).bitselect(f32x8::ONE, lo) * n
        }
    } - f32x8::splat(0.5);
    let f = floor8(u);
    let i = f.fast_trunc_int();
    let last = size - i32x8::splat(1);
    let inside = |i: i32x8| i.max(i32x8::splat(0)).min(last);
    let (i0, i1) = match mode {
        // u is in [-0.5, n - 0.5], so i in [-1, n - 1]: one wrap at most.
        WideWrap::Repeat => {
            let i1 = i + i32x8::splat(1);
            let i0 = i.simd_lt(i32x8::splat(0)).select(i + size, i);
            let i1 = i1.simd_ge(size).select(i1 - size, i1);
            (inside(i0), inside(i1))
        }
        // The mask keeps any index inside, NaN's too.
        WideWrap::RepeatPow2 => (i & last, (i + i32x8::splat(1)) & last),
        WideWrap::ClampToEdge => (inside(i), inside(i + i32x8::splat(1))),
    };
    (i0, i1, u - f)
}

/// NEAREST filtering of eight lanes, each in its level `levels[k]` of
/// `chain`: the texels (× 255, by channel) `sample_level` reads.
fn nearest8(chain: &[Level], levels: &[usize; 8], wrap: [WideWrap; 2], s: f32x8, t: f32x8) -> [f32x8; 4] {
    let texels = if levels.iter().all(|&l| l == levels[0]) {
        // All eight lanes in one level: its size splat, the texel indices
        // in vectors (rows by 16-bit products, as in `level_texels`).
        let level = &chain[levels[0]];
        let size = level.size.map(|n| i32x8::splat(n as i32));
        let i = wrap_nearest8(wrap[0], s, size[0]);
        let j = wrap_nearest8(wrap[1], t, size[1]);
        let row = i16x8::from_i32x8_saturate(j).widening_mul(i16x8::splat(level.size[0] as i16));
        let at = (row + i).to_array();
        let texels = &level.texels[..];
        i32x8::from(at.map(|at| i32::from_le_bytes(texels[at as u32 as usize])))
    } else {
        let width: [i32; 8] = std::array::from_fn(|k| chain[levels[k]].size[0] as i32);
        let height: [i32; 8] = std::array::from_fn(|k| chain[levels[k]].size[1] as i32);
        let i = wrap_nearest8(wrap[0], s, i32x8::from(width)).to_array();
        let j = wrap_nearest8(wrap[1], t, i32x8::from(height)).to_array();
        i32x8::from(std::array::from_fn::<i32, 8, _>(|k| {
            let texels = &chain[levels[k]].texels[..];
            i32::from_le_bytes(texels[j[k] as usize * width[k] as usize + i[k] as usize])
        }))
    };
    std::array::from_fn(|k| ((texels >> (8 * k as i32)) & i32x8::splat(0xff)).round_float())
}

/// [`wrap_nearest`] for eight lanes of REPEAT or CLAMP_TO_EDGE. Clamped
/// to the dimension in f32 first (NaN kept), so that the conversion to
/// integers cannot overflow upwards; NaN and values far below zero
/// convert to `i32::MIN`, which the last clamp takes to 0, as `as i64`
/// takes NaN to 0.
fn wrap_nearest8(mode: WideWrap, s: f32x8, size: i32x8) -> i32x8 {
    let n = size.round_float();
    let u = match mode {
        WideWrap::Repeat | WideWrap::RepeatPow2 => (s - floor8(s)) * n,
        WideWrap::ClampToEdge => s * n,
    };
    let u = u.simd_gt(n).bitselect(n, u);
    let i = floor8(u).fast_trunc_int();
    i.max(i32x8::splat(0)).min(size - i32x8::splat(1))
}

/// [`floor`] on eight lanes.
#[inline(always)]
fn floor8(x: f32x8) -> f32x8 {
    let small = x.abs().simd_lt(f32x8::splat(8_388_608.0));
    let t = x.fast_trunc_int().round_float();
    let t = t - (t.simd_gt(x) & f32x8::ONE);
    small.bitselect(t, x)
}

/// The texel index for NEAREST filtering at coordinate `s` of a dimension
/// of `size` texels; `None` for the border.
fn wrap_nearest(mode: GLenum, s: f32, size: usize) -> Option<usize> {
    let n = size as f32;
    let last = size as i64 - 1;
    let index = |u: f32| (floor(u) as i64).clamp(i64::MIN / 2, i64::MAX / 2);
    match mode {
        GL_REPEAT => Some(index((s - floor(s)) * n).clamp(0, last) as usize),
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
        let f = floor(u);
        ((f as i64).clamp(i64::MIN / 2, i64::MAX / 2), u - f)
    };
    let in_range = |i: i64| (0..=last).contains(&i).then_some(i as usize);
    match mode {
        GL_REPEAT => {
            let (i, a) = split((s - floor(s)) * n);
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

/// `x.floor()`, without the library call `f32::floor` becomes on the
/// baseline x86-64 target (no SSE4.1 rounding instruction): values of 2^23
/// and more in magnitude are whole already, and NaN stays NaN.
#[inline]
fn floor(x: f32) -> f32 {
    if x.abs() < 8_388_608.0 {
        let t = x as i32 as f32;
        if t > x { t - 1.0 } else { t }
    } else {
        x
    }
}

/// MIRRORED_REPEAT's coordinate: the fraction, reversed on odd repeats.
fn mirror(s: f32) -> f32 {
    let f = floor(s);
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

/// [`fast_log2`] on eight lanes.
#[inline(always)]
fn fast_log2_8(x: f32x8) -> f32x8 {
    let bits: i32x8 = bytemuck::cast(x);
    let exponent: i32x8 = ((bits >> 23_i32) & i32x8::splat(0xff)) - i32x8::splat(127);
    let mantissa: f32x8 = bytemuck::cast((bits & i32x8::splat(0x007f_ffff)) | i32x8::splat(0x3f80_0000));
    let v = exponent.round_float() + (mantissa - f32x8::ONE);
    let v = x
        .simd_eq(f32x8::splat(f32::INFINITY))
        .bitselect(f32x8::splat(f32::INFINITY), v);
    // NaN and x <= 0: the positive test fails for both.
    x.simd_gt(f32x8::ZERO).bitselect(v, f32x8::splat(f32::NEG_INFINITY))
}

/// [`rho_squared`] on eight lanes, the same arithmetic lane by lane.
#[inline(always)]
pub fn rho_squared8(dx: [f32x8; 3], dy: [f32x8; 3], size: [f32; 3]) -> f32x8 {
    let len2 = |d: [f32x8; 3]| {
        let v: [f32x8; 3] = std::array::from_fn(|k| d[k] * f32x8::splat(size[k]));
        v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    };
    // `max` returns the other operand for a NaN one, as f32::max does.
    let r = len2(dx).max(len2(dy));
    r.is_finite().bitselect(r, f32x8::ZERO)
}

/// The squared scale factor ρ² from the derivatives of the normalized
/// texture coordinates along x (`dx`) and y (`dy`) (§3.8.8, the larger of
/// the two axes' lengths in texels), as llvmpipe computes it by default.
#[inline]
pub fn rho_squared(dx: [f32; 3], dy: [f32; 3], size: [f32; 3]) -> f32 {
    let len2 = |d: [f32; 3]| {
        let v = [d[0] * size[0], d[1] * size[1], d[2] * size[2]];
        v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    };
    let r = len2(dx).max(len2(dy));
    if r.is_finite() { r } else { 0.0 }
}

impl TextureStage {
    /// The base level's size, to scale coordinates into texels for λ
    /// (0 along the dimensions the target does not have).
    pub fn size(&self) -> [f32; 3] {
        let s = self.faces[0][0].size;
        let dims = self.target.dims();
        std::array::from_fn(|k| if k < dims { s[k] as f32 } else { 0.0 })
    }
}

/// The depth comparison `func` of reference `r` against the texture's
/// depth `d` (§3.8.14: the result is 1 where `r func d` holds).
fn compare(func: GLenum, r: f32, d: f32) -> bool {
    match func {
        GL_LEQUAL => r <= d,
        GL_GEQUAL => r >= d,
        GL_LESS => r < d,
        GL_GREATER => r > d,
        GL_EQUAL => r == d,
        GL_NOTEQUAL => r != d,
        GL_ALWAYS => true,
        _ => false,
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
        TextureStage::new(Target::D2, &o, GL_REPLACE, Vec4::ZERO, 0.0).unwrap()
    }

    #[test]
    fn linear_filtering_blends_neighbours_and_wraps() {
        let t = stage(2, 1, vec![[0; 4], [200; 4]], GL_LINEAR, GL_LINEAR, GL_REPEAT);
        // Halfway between the two texel centres.
        assert_eq!(t.sample([0.5, 0.5, 0.5], 0.0)[0], 100.0);
        // At s = 0 REPEAT blends the last texel with the first.
        assert_eq!(t.sample([0.0, 0.5, 0.5], 0.0)[0], 100.0);
        let e = stage(2, 1, vec![[0; 4], [200; 4]], GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
        assert_eq!(e.sample([0.0, 0.5, 0.5], 0.0)[0], 0.0);
        // CLAMP blends the edge texel with the border colour.
        let c = stage(2, 1, vec![[0; 4], [200; 4]], GL_LINEAR, GL_LINEAR, GL_CLAMP);
        assert_eq!(c.sample([1.0, 0.5, 0.5], 0.0), [100.0, 100.0, 227.5, 227.5]);
    }

    /// A 2D RGBA texture of `size`² texels with all its mipmaps, each texel
    /// pseudo-random, under the minification filter `min` (magnification
    /// NEAREST with the nearest ones, else LINEAR) and wrap modes.
    fn mipmapped(size: usize, min: GLenum, wrap: [GLenum; 2], exact: bool) -> TextureStage {
        mipmapped_rect([size, size], min, wrap, exact)
    }

    /// [`mipmapped`] with a base level of `size[0]` × `size[1]` texels.
    fn mipmapped_rect(size: [usize; 2], min: GLenum, wrap: [GLenum; 2], exact: bool) -> TextureStage {
        let mut o = TextureObject::default();
        let mut seed = 0x2545_f491_u32 ^ (size[0] * 31 + size[1]) as u32;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        };
        let (mut n, mut level) = (size, 0);
        loop {
            let mut img = TexImage::filled(n[0], n[1], 4, BaseFormat::Rgba, 0, [0; 4]).unwrap();
            img.texels = Arc::new((0..n[0] * n[1]).map(|_| next().to_le_bytes()).collect());
            o.set_level(level, Some(img));
            if n == [1, 1] {
                break;
            }
            level += 1;
            n = n.map(|n| (n / 2).max(1));
        }
        o.params.min_filter = min;
        o.params.mag_filter = if matches!(min, GL_NEAREST | GL_NEAREST_MIPMAP_NEAREST | GL_NEAREST_MIPMAP_LINEAR) {
            GL_NEAREST
        } else {
            GL_LINEAR
        };
        o.params.wrap_s = wrap[0];
        o.params.wrap_t = wrap[1];
        let t = TextureStage::new(Target::D2, &o, GL_MODULATE, Vec4::ZERO, 0.0).unwrap();
        assert!(t.samples_by_8());
        if exact { t.with_float_filtering() } else { t }
    }

    /// Coordinates over several repeats (and outside [0, 1]), levels of
    /// detail from magnification to past the last level, eight at a time.
    fn chunks() -> impl Iterator<Item = ([f32x8; 3], [f32; 8])> {
        (0..400).map(|i| {
            let f = |k: usize, m: f32| ((i * 8 + k) as f32 * m).sin() * 2.7 + 0.3;
            let c = [0.731, 0.377, 0.0].map(|m| f32x8::from(std::array::from_fn::<f32, 8, _>(|k| f(k, m))));
            let lambda = std::array::from_fn(|k| ((i + k / 2) as f32 * 0.173).sin() * 5.0 + 2.0);
            (c, lambda)
        })
    }

    #[test]
    fn eight_lanes_in_f32_are_the_one_fragment_path_bit_for_bit() {
        for min in [
            GL_LINEAR,
            GL_LINEAR_MIPMAP_NEAREST,
            GL_LINEAR_MIPMAP_LINEAR,
            GL_NEAREST,
            GL_NEAREST_MIPMAP_NEAREST,
            GL_NEAREST_MIPMAP_LINEAR,
        ] {
            for (size, wrap) in [
                (16, [GL_REPEAT, GL_REPEAT]),
                (16, [GL_CLAMP_TO_EDGE, GL_REPEAT]),
                (16, [GL_REPEAT, GL_CLAMP_TO_EDGE]),
                // Not a power of two: REPEAT without the mask.
                (12, [GL_REPEAT, GL_REPEAT]),
            ] {
                let t = mipmapped(size, min, wrap, true);
                let pow2 = t.wide.unwrap().wrap.contains(&WideWrap::RepeatPow2);
                assert_eq!(pow2, size == 16 && wrap.contains(&GL_REPEAT));
                // Each chunk with its lanes' levels of detail, and with the
                // first lane's for all (every lane in one level).
                for (c, lambda) in chunks().flat_map(|(c, l)| [(c, l), (c, [l[0]; 8])]) {
                    let got = t.sample8(c, &lambda).map(|v| v.to_array());
                    let [s, tt, r] = c.map(|v| v.to_array());
                    for k in 0..8 {
                        let want = t.sample([s[k], tt[k], r[k]], lambda[k]);
                        let got = [got[0][k], got[1][k], got[2][k], got[3][k]];
                        assert_eq!(
                            got.map(f32::to_bits),
                            want.map(f32::to_bits),
                            "{min:#x} {size} {wrap:?} {k}"
                        );
                    }
                }
            }
        }
    }

    /// The 8-bit filtering one lane at a time, as llvmpipe's 8-bit path
    /// computes it: the reference the eight-lane fixed-point sampler
    /// (level choice, wrap, texel reads, lerps) must match bit for bit.
    fn fixed_reference(t: &TextureStage, s: f32, tt: f32, lambda: f32) -> [f32; 4] {
        let chain = &t.faces[0];
        let last = chain.len() - 1;
        let (near, far, blend) = if lambda.is_nan() || lambda <= 0.0 {
            (0, 0, 0.0)
        } else {
            match t.min_filter {
                GL_LINEAR => (0, 0, 0.0),
                GL_LINEAR_MIPMAP_NEAREST => {
                    let d = (floor(lambda + 0.5) as usize).min(last);
                    (d, d, 0.0)
                }
                _ => {
                    let d = floor(lambda);
                    if d as usize >= last {
                        (last, last, 0.0)
                    } else {
                        (d as usize, d as usize + 1, lambda - d)
                    }
                }
            }
        };
        let lerp = |a: u32, b: u32, w: u32| (a * (256 - w) + b * w + 128) >> 8;
        let bilinear = |level: &Level| -> [u32; 4] {
            let axis = |k: usize, c: f32| {
                let n = level.size[k] as i32;
                let u = if t.wrap[k] == GL_REPEAT {
                    c - floor(c)
                } else {
                    c.clamp(0.0, 1.0)
                };
                let x = (u * (n * 256) as f32).round_ties_even() as i32 - 128;
                let i = x >> 8;
                let (i0, i1) = if t.wrap[k] == GL_REPEAT {
                    (i.rem_euclid(n), (i + 1).rem_euclid(n))
                } else {
                    (i.clamp(0, n - 1), (i + 1).clamp(0, n - 1))
                };
                (i0 as usize, i1 as usize, (x & 0xff) as u32)
            };
            let (i0, i1, a) = axis(0, s);
            let (j0, j1, b) = axis(1, tt);
            let at = |i: usize, j: usize| level.texels[j * level.size[0] + i].map(u32::from);
            let (t00, t10, t01, t11) = (at(i0, j0), at(i1, j0), at(i0, j1), at(i1, j1));
            std::array::from_fn(|c| lerp(lerp(t00[c], t10[c], a), lerp(t01[c], t11[c], a), b))
        };
        let a = bilinear(&chain[near]);
        let b = bilinear(&chain[far]);
        let w = ((blend * 256.0) as u32).min(255);
        std::array::from_fn(|c| lerp(a[c], b[c], w) as f32)
    }

    #[test]
    fn eight_lanes_in_fixed_point_are_the_one_lane_reference_bit_for_bit() {
        // Random coordinates far over several repeats, random levels of
        // detail (magnified, between levels, past the last), sizes that are
        // and are not powers of two, rectangles, both wrap modes; and every
        // lane at the texture's edges, where the two columns of a lane are
        // not adjacent in memory.
        let mut seed = 0x9e37_79b9_u32;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed as f32 / u32::MAX as f32
        };
        for min in [GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR] {
            for size in [[16, 16], [12, 12], [64, 4], [5, 7], [1, 1], [2, 32]] {
                for wrap in [
                    [GL_REPEAT, GL_REPEAT],
                    [GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE],
                    [GL_REPEAT, GL_CLAMP_TO_EDGE],
                    [GL_CLAMP_TO_EDGE, GL_REPEAT],
                ] {
                    let t = mipmapped_rect(size, min, wrap, false);
                    for round in 0..300 {
                        let edge = |n: usize, k: usize| {
                            // Near texel 0's and the last texel's centres and the wrap.
                            let n = n as f32;
                            [
                                0.0,
                                0.5 / n,
                                1.0 - 0.5 / n,
                                1.0,
                                -0.25 / n,
                                1.0 + 0.25 / n,
                                0.75 / n,
                                2.0,
                            ][k]
                        };
                        let (s, tt): ([f32; 8], [f32; 8]) = if round % 3 == 0 {
                            (
                                std::array::from_fn(|k| edge(size[0], k) + (next() - 0.5) * 0.01),
                                std::array::from_fn(|k| edge(size[1], 7 - k) + (next() - 0.5) * 0.01),
                            )
                        } else {
                            (
                                std::array::from_fn(|_| (next() - 0.5) * 9.0),
                                std::array::from_fn(|_| (next() - 0.5) * 9.0),
                            )
                        };
                        let lambda: [f32; 8] = if round % 2 == 0 {
                            [(next() - 0.3) * 12.0; 8]
                        } else {
                            std::array::from_fn(|_| (next() - 0.3) * 12.0)
                        };
                        let got = t.sample8([f32x8::from(s), f32x8::from(tt), f32x8::ZERO], &lambda);
                        let got = got.map(|v| v.to_array());
                        for k in 0..8 {
                            let want = fixed_reference(&t, s[k], tt[k], lambda[k]);
                            let got = [got[0][k], got[1][k], got[2][k], got[3][k]];
                            assert_eq!(
                                got, want,
                                "{min:#x} {size:?} {wrap:?} {round} lane {k}: {} {} {}",
                                s[k], tt[k], lambda[k]
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn power_of_two_repeat_by_mask_reads_the_texels_general_repeat_reads() {
        for exact in [false, true] {
            for min in [GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_LINEAR] {
                let masked = mipmapped(16, min, [GL_REPEAT, GL_REPEAT], exact);
                let mut general = masked.clone();
                let wide = general.wide.as_mut().unwrap();
                assert_eq!(wide.wrap, [WideWrap::RepeatPow2; 2]);
                wide.wrap = [WideWrap::Repeat; 2];
                for (c, lambda) in chunks() {
                    let a = masked.sample8(c, &lambda).map(|v| v.to_array().map(f32::to_bits));
                    let b = general.sample8(c, &lambda).map(|v| v.to_array().map(f32::to_bits));
                    assert_eq!(a, b, "{min:#x} exact {exact}");
                }
            }
        }
    }

    #[test]
    fn fixed_point_filtering_stays_within_a_step_of_f32() {
        // 8-bit weights and an 8-bit result per lerp: at most about one
        // unit from the f32 filter per lerp, three lerps deep.
        let mut worst = 0.0f32;
        for min in [GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR] {
            let fixed = mipmapped(16, min, [GL_REPEAT, GL_CLAMP_TO_EDGE], false);
            let float = mipmapped(16, min, [GL_REPEAT, GL_CLAMP_TO_EDGE], true);
            for (c, lambda) in chunks() {
                let a = fixed.sample8(c, &lambda);
                let b = float.sample8(c, &lambda);
                for k in 0..4 {
                    for (x, y) in a[k].to_array().into_iter().zip(b[k].to_array()) {
                        assert_eq!(x, x.round(), "whole numbers");
                        worst = worst.max((x - y).abs());
                    }
                }
            }
        }
        assert!(worst <= 4.0, "{worst}");
        assert!(worst >= 0.5, "the two filters do differ: {worst}");
    }

    #[test]
    fn fixed_point_lerp_rounds_like_the_wide_formula() {
        for a in 0..=255u16 {
            for b in (0..=255u16).step_by(3) {
                for w in (0..=255u16).step_by(5) {
                    let got = lerp_u8(u16x8::splat(a), u16x8::splat(b), u16x8::splat(w)).to_array()[0];
                    let want = i32::from(a) + ((i32::from(w) * (i32::from(b) - i32::from(a)) + 128) >> 8);
                    assert_eq!(i32::from(got), want, "{a} {b} {w}");
                }
            }
        }
        // Halfway between texel centres, and at a centre.
        let t = mipmapped(4, GL_LINEAR, [GL_REPEAT, GL_REPEAT], false);
        let texel = |i: usize, j: usize| t.faces[0][0].texels[j * 4 + i].map(f32::from);
        let at = |s: f32, tt: f32| t.sample8([f32x8::splat(s), f32x8::splat(tt), f32x8::ZERO], &[0.0; 8]);
        let centre = at(0.375, 0.625).map(|v| v.to_array()[0]);
        assert_eq!(centre, texel(1, 2));
        let half = at(0.5, 0.625).map(|v| v.to_array()[0]);
        for (k, h) in half.into_iter().enumerate() {
            let (x, y) = (texel(1, 2)[k], texel(2, 2)[k]);
            assert_eq!(h, x + ((y - x) * 128.0 / 256.0 + 0.5).floor(), "{k}");
        }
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
        assert_eq!(t(GL_REPEAT).sample([1.1, 0.5, 0.5], 0.0)[0], 0.0);
        assert_eq!(t(GL_MIRRORED_REPEAT).sample([1.1, 0.5, 0.5], 0.0)[0], 30.0);
        assert_eq!(t(GL_CLAMP_TO_EDGE).sample([-3.0, 0.5, 0.5], 0.0)[0], 0.0);
        assert_eq!(
            t(GL_CLAMP_TO_BORDER).sample([-0.1, 0.5, 0.5], 0.0),
            [0.0, 0.0, 255.0, 255.0]
        );
    }

    #[test]
    fn floor_is_f32_floor() {
        for x in [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            1.5,
            -1.5,
            2.75,
            -2.75,
            1e-30,
            -1e-30,
            8_388_607.5,
            -8_388_607.5,
            8_388_608.0,
            -8_388_609.0,
            3e9,
            -3e9,
            1e30,
            -1e30,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
        ] {
            assert_eq!(floor(x), x.floor(), "{x}");
        }
        assert!(floor(f32::NAN).is_nan());
    }

    #[test]
    fn rho_is_the_longer_axis_and_fast_log2_is_piecewise_linear() {
        assert_eq!(
            rho_squared([0.25, 0.0, 0.0], [0.0, 0.125, 0.0], [16.0, 16.0, 0.0]),
            16.0
        );
        assert_eq!(rho_squared([0.25, 0.5, 0.0], [0.0; 3], [8.0, 4.0, 0.0]), 8.0);
        assert_eq!(fast_log2(8.0), 3.0);
        assert_eq!(fast_log2(12.0), 3.5);
        assert_eq!(fast_log2(0.75), -0.5);
    }
}
