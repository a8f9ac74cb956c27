//! Per-fragment operations (OpenGL 1.5 §4.1): the alpha test, the depth
//! test and depth write, blending, the colour mask, and the write into the
//! draw buffer(s).
//!
//! The rasterizer hands over spans (one row, a run of pixels, with the
//! start value and per-pixel step of each interpolant). The span function is
//! chosen once per primitive from the state ([`select_span_fn`]): it is
//! specialised at compile time for the shading and depth modes, so the
//! per-pixel loop has no state tests and no dynamic dispatch. States with a
//! stencil test, a logic op, a polygon stipple or an occlusion query take
//! the stage list of [`super::fragment_stages`] (the spec's order in one
//! place); the others a fused chunk with the same order, which never reads
//! the stencil plane.

use std::sync::{Arc, OnceLock};

use bytemuck::cast;
use wide::{f32x8, i32x8, u32x8};

use super::color_ops::ColorOps;
use super::fragment_stages::{self, StencilSetup};
use super::texture::TextureStage;
use super::varyings::MAX_UNITS;
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::DEPTH_MAX;
use crate::gl::occlusion::SampleCounter;

/// The depth test as the state configures it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthTest {
    /// One of the eight `GL_NEVER` … `GL_ALWAYS`.
    pub func: GLenum,
    pub write: bool,
    /// The window depths (depth-buffer units) a fragment's depth is
    /// clamped to before the test: the whole buffer, or under
    /// `GL_DEPTH_CLAMP` the depth range's [min(n, f), max(n, f)].
    pub range: [u32; 2],
}

impl DepthTest {
    /// No depth test: every fragment passes, nothing is written.
    pub(super) const NONE: DepthTest = DepthTest {
        func: GL_ALWAYS,
        write: false,
        range: [0, DEPTH_MAX],
    };
}

/// Which colour buffers are drawn into.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawTargets {
    None,
    Front,
    Back,
    FrontAndBack,
}

/// The texture stages a fragment setup shares, one per textured unit in
/// unit order (a unit's slot is its index here); setups compare equal when
/// they share the same ones.
#[derive(Clone, Debug)]
pub struct SharedTexture(pub Arc<[TextureStage]>);

impl PartialEq for SharedTexture {
    fn eq(&self, o: &SharedTexture) -> bool {
        Arc::ptr_eq(&self.0, &o.0)
    }
}

impl Eq for SharedTexture {}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FragmentSetup {
    /// `None` when the test is disabled or there is no depth buffer: then
    /// depth is neither read nor written.
    pub depth: Option<DepthTest>,
    /// Bits of the packed RGBA colour that may change (`glColorMask`).
    pub color_mask: u32,
    pub targets: DrawTargets,
    /// Fog, the alpha test and blending, `None` when all are off (then the
    /// span functions neither fog, test alpha nor read the colour buffer).
    pub ops: Option<ColorOps>,
    /// Texturing (before fog, §3.8.13), `None` when no unit textures.
    pub texture: Option<SharedTexture>,
    /// The stencil test, `None` when it is off or there is no stencil buffer.
    pub stencil: Option<StencilSetup>,
    /// The logic op (`GL_COLOR_LOGIC_OP`), which replaces blending.
    pub logic_op: Option<GLenum>,
    /// The polygon stipple's rows (bit `x mod 32` of row `y mod 32`), for
    /// filled polygons only.
    pub stipple: Option<Arc<[u32; 32]>>,
    /// The active occlusion query's count of fragments passing the tests.
    pub samples: Option<SampleCounter>,
}

impl FragmentSetup {
    /// No test, no operation: every fragment written to the front buffer
    /// (the tests' starting point).
    #[cfg(test)]
    pub(crate) fn plain() -> Self {
        FragmentSetup {
            depth: None,
            color_mask: !0,
            targets: DrawTargets::Front,
            ops: None,
            texture: None,
            stencil: None,
            logic_op: None,
            stipple: None,
            samples: None,
        }
    }

    /// Whether the state needs the stage list rather than the fused chunk.
    fn staged(&self) -> bool {
        self.stencil.is_some() || self.logic_op.is_some() || self.stipple.is_some() || self.samples.is_some()
    }
}

/// A value that changes linearly along a span: `start + step * i` at pixel
/// `x0 + i` (evaluated directly, so error does not build up along a row).
#[derive(Clone, Copy, Debug, Default)]
pub struct Lerp {
    pub start: f32,
    pub step: f32,
}

impl Lerp {
    #[inline(always)]
    pub fn at(&self, i: f32) -> f32 {
        self.start + self.step * i
    }
}

/// One row of fragments, `x0..x1` on row `y`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Span {
    pub y: usize,
    pub x0: usize,
    pub x1: usize,
    /// Window depth in depth-buffer units (rounded to the nearest integer).
    pub z: Lerp,
    /// 1/w, for perspective-correct colours.
    pub q: Lerp,
    /// RGBA × 255 (divided by w when perspective-correct).
    pub color: [Lerp; 4],
    /// Secondary RGB × 255, likewise.
    pub secondary: [Lerp; 3],
    /// The fog coordinate (times 1/w like the colours; divided by `q`
    /// whatever the shading), when fog is on.
    pub fog: Lerp,
    /// The packed colour of a flat-shaded primitive.
    pub flat: u32,
    /// Texture coordinates s, t, q and r, each over w, per textured unit
    /// (by slot: see [`SharedTexture`]) when texturing is on (divided by
    /// the q lerp per fragment), and their steps per row, for the level of
    /// detail.
    pub tex: [[Lerp; 4]; MAX_UNITS],
    pub tex_dy: [[f32; 4]; MAX_UNITS],
}

/// How a span's colour is produced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpanInterpolation {
    Flat,
    /// Affine interpolation (all vertices have the same w).
    Linear,
    /// Perspective-correct interpolation.
    Perspective,
}

/// The buffers a span writes into: whole rows `y0..` of the framebuffer
/// (a band of it, when bands are shaded in parallel).
pub struct Targets<'a> {
    pub width: usize,
    /// The framebuffer row the slices start at.
    pub y0: usize,
    pub color: &'a mut [u32],
    /// The second buffer of `GL_FRONT_AND_BACK`.
    pub color2: Option<&'a mut [u32]>,
    pub depth: &'a mut [f32],
    /// Empty when the drawable has no stencil buffer.
    pub stencil: &'a mut [u8],
}

pub type SpanFn = fn(&mut Targets<'_>, &FragmentSetup, &Span);

/// Converts a colour channel in [0, 255] units to a byte, rounding to
/// nearest (ties to even, as Mesa's float-to-unorm conversion does).
#[inline(always)]
pub fn to_byte(v: f32) -> u32 {
    // Adding 1.5·2^23 leaves the rounded integer in the low mantissa bits.
    const MAGIC: f32 = 12_582_912.0;
    let c = v.clamp(0.0, 255.0);
    ((c + MAGIC).to_bits() & 0x3ff).min(255)
}

/// Packs a colour with channels in [0, 1].
#[inline]
pub fn pack_unit_color(c: glam::Vec4) -> u32 {
    to_byte(c.x * 255.0) | to_byte(c.y * 255.0) << 8 | to_byte(c.z * 255.0) << 16 | to_byte(c.w * 255.0) << 24
}

pub(super) const SMOOTH: u8 = 1;
pub(super) const PERSPECTIVE: u8 = 2;
pub(super) const SECONDARY: u8 = 4;

pub(super) const DEPTH_OFF: u8 = 0;
pub(super) const DEPTH_LESS: u8 = 1;
pub(super) const DEPTH_LEQUAL: u8 = 2;
pub(super) const DEPTH_OTHER: u8 = 3;

/// Pixels shaded together: the loops over a chunk's lanes have no branches,
/// so the compiler turns them into vector code.
pub(super) const LANES: usize = 8;

/// A chunk's pixel offsets within it.
const OFFSETS: f32x8 = f32x8::new([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);

#[inline(always)]
fn lerp8(l: &Lerp, lane: f32x8) -> f32x8 {
    f32x8::splat(l.start) + f32x8::splat(l.step) * lane
}

/// Depths in [0, 2^24) rounded to the nearest integer (ties to even), kept
/// as floats: below 2^23 adding and subtracting 2^23 rounds; from 2^23 on
/// every f32 is already an integer.
#[inline(always)]
fn round_depth(z: f32x8) -> f32x8 {
    let two23 = f32x8::splat(8_388_608.0);
    z.simd_lt(two23).bitselect((z + two23) - two23, z)
}

/// Shades a chunk: the packed colours of its eight pixels.
#[inline(always)]
fn shade_chunk<const SHADE: u8>(s: &Span, lane: f32x8) -> u32x8 {
    if SHADE & SMOOTH == 0 {
        return u32x8::splat(s.flat);
    }
    let inv_q = if SHADE & PERSPECTIVE != 0 {
        f32x8::ONE / lerp8(&s.q, lane)
    } else {
        f32x8::ONE
    };
    let mut out = i32x8::ZERO;
    for c in 0..4 {
        let mut v = lerp8(&s.color[c], lane);
        if SHADE & SECONDARY != 0 && c < 3 {
            v += lerp8(&s.secondary[c], lane);
        }
        // Clamped first, so the conversion (to nearest, ties to even) is exact.
        let byte = (v * inv_q)
            .fast_max(f32x8::ZERO)
            .fast_min(f32x8::splat(255.0))
            .fast_round_int();
        out |= byte << (8 * c as i32);
    }
    cast(out)
}

/// Shades a chunk through the texture stage: the primary colour (without
/// rounding), the texture environment, then the secondary colour
/// (§3.9: added after texturing).
#[inline(never)]
fn textured_chunk<const SHADE: u8>(tex: &[TextureStage], s: &Span, lane: f32x8) -> u32x8 {
    let mut primary = [f32x8::ZERO; 4];
    let mut secondary = [f32x8::ZERO; 3];
    if SHADE & SMOOTH == 0 {
        let b = s.flat.to_le_bytes();
        for (p, b) in primary.iter_mut().zip(b) {
            *p = f32x8::splat(f32::from(b));
        }
    } else {
        let inv_q = if SHADE & PERSPECTIVE != 0 {
            f32x8::ONE / lerp8(&s.q, lane)
        } else {
            f32x8::ONE
        };
        for (p, l) in primary.iter_mut().zip(&s.color) {
            *p = lerp8(l, lane) * inv_q;
        }
        if SHADE & SECONDARY != 0 {
            for (p, l) in secondary.iter_mut().zip(&s.secondary) {
                *p = lerp8(l, lane) * inv_q;
            }
        }
    }
    // The fragment's colour clamped as the environment takes it (NaN kept,
    // as `f32::clamp` keeps it).
    let cf = primary.map(|v| clamp_keep_nan(v, 255.0));
    // One unit sampled eight lanes at a time, the common case: its texels,
    // and with REPLACE or MODULATE the environment too, by vectors.
    let mut one_unit = None;
    if let [stage] = tex
        && stage.samples_by_8()
    {
        let ct = sample_chunk8(stage, s, 0, lane);
        if let Some(c) = stage.combine8(cf, ct) {
            return pack8(c, &secondary);
        }
        one_unit = Some(per_lane(ct));
    }
    let lanes = lane.to_array();
    let secondary = secondary.map(|v| v.to_array());
    let cf = cf.map(|v| v.to_array());
    let pack = |c: [f32; 4], k: usize| {
        let mut packed = 0;
        for (ch, v) in c.iter().enumerate() {
            let v = if ch < 3 { v + secondary[ch][k] } else { *v };
            packed |= to_byte(v) << (8 * ch);
        }
        packed
    };
    let primary_at = |k: usize| [cf[0][k], cf[1][k], cf[2][k], cf[3][k]];
    let mut out = [0u32; LANES];
    if let [stage] = tex {
        // One unit: no per-unit texel table.
        let texels = one_unit.unwrap_or_else(|| {
            let mut texels = [[0.0f32; 4]; LANES];
            sample_chunk(stage, s, 0, lane, &lanes, |k, t| texels[k] = t);
            texels
        });
        for (k, o) in out.iter_mut().enumerate() {
            let cf = primary_at(k);
            *o = pack(stage.combine(cf, texels[k], cf, &texels[k..=k]), k);
        }
        return u32x8::from(out);
    }
    // Each unit's texels first (a combiner may read any unit's), then the
    // environments in unit order, each taking the previous one's colour.
    let mut texels = [[[0.0f32; 4]; MAX_UNITS]; LANES];
    for (slot, stage) in tex.iter().enumerate() {
        sample_chunk(stage, s, slot, lane, &lanes, |k, t| texels[k][slot] = t);
    }
    for (k, o) in out.iter_mut().enumerate() {
        let cf = primary_at(k);
        let texels = &texels[k][..tex.len()];
        let mut c = cf;
        for (stage, texel) in tex.iter().zip(texels) {
            c = stage.combine(c, *texel, cf, texels).map(|v| v.clamp(0.0, 255.0));
        }
        *o = pack(c, k);
    }
    u32x8::from(out)
}

/// Eight texels by channel as one RGBA texel per lane.
#[inline(always)]
fn per_lane(c: [f32x8; 4]) -> [[f32; 4]; LANES] {
    let c = c.map(|v| v.to_array());
    std::array::from_fn(|k| [c[0][k], c[1][k], c[2][k], c[3][k]])
}

/// `v` clamped to [0, `hi`], NaN staying NaN (as `f32::clamp`).
#[inline(always)]
fn clamp_keep_nan(v: f32x8, hi: f32) -> f32x8 {
    let v = v.simd_lt(f32x8::ZERO).bitselect(f32x8::ZERO, v);
    let hi = f32x8::splat(hi);
    v.simd_gt(hi).bitselect(hi, v)
}

/// Packs eight colours (× 255) with the secondary colour added, each
/// channel rounded as [`to_byte`] rounds it.
#[inline(always)]
fn pack8(c: [f32x8; 4], secondary: &[f32x8; 3]) -> u32x8 {
    let mut out = i32x8::ZERO;
    for (ch, v) in c.into_iter().enumerate() {
        let v = if ch < 3 { v + secondary[ch] } else { v };
        // NaN becomes 0 (maxps returns its second operand), as in to_byte.
        let byte = v.fast_max(f32x8::ZERO).fast_min(f32x8::splat(255.0)).fast_round_int();
        out |= byte << (8 * ch as i32);
    }
    cast(out)
}

/// The texels (× 255) of unit slot `slot` for the lanes of a chunk, each
/// given to `put` with its lane.
#[inline(always)]
fn sample_chunk(
    tex: &TextureStage,
    s: &Span,
    slot: usize,
    lane: f32x8,
    lanes: &[f32; LANES],
    mut put: impl FnMut(usize, [f32; 4]),
) {
    if tex.samples_by_8() {
        for (k, t) in per_lane(sample_chunk8(tex, s, slot, lane)).into_iter().enumerate() {
            put(k, t);
        }
        return;
    }
    let lambda = quad_lambdas(tex, s, slot, lanes);
    let (l, dy) = (&s.tex[slot], &s.tex_dy[slot]);
    for (k, &i) in lanes.iter().enumerate() {
        let at = |c: usize| l[c].at(i) + dy[c] * 0.0;
        let q = at(2);
        put(k, tex.sample([at(0) / q, at(1) / q, at(3) / q], lambda[k]));
    }
}

/// The texels (× 255, per channel) of unit slot `slot` for a chunk,
/// sampled eight lanes at a time.
#[inline(always)]
fn sample_chunk8(tex: &TextureStage, s: &Span, slot: usize, lane: f32x8) -> [f32x8; 4] {
    let (l, dy) = (&s.tex[slot], &s.tex_dy[slot]);
    // The same arithmetic as the one-lane coordinates of `quad_lambdas`.
    let at = |c: usize| lerp8(&l[c], lane) + f32x8::splat(dy[c] * 0.0);
    let q = at(2);
    let st = [at(0) / q, at(1) / q];
    let lambda = quad_lambdas8(tex, s, slot, lane, st, q).to_array();
    // The eight-lane sampler reads 2D textures only: r is not needed.
    tex.sample8([st[0], st[1], f32x8::ZERO], &lambda)
}

/// The texture coordinates (s, t, r) divided by q at lanes `dx` of a
/// span, `d` rows from its own.
#[inline(always)]
fn coords8(l: &[Lerp; 4], dy: &[f32; 4], dx: f32x8, d: f32) -> [f32x8; 3] {
    let at = |k: usize| lerp8(&l[k], dx) + f32x8::splat(dy[k] * d);
    let q = at(2);
    [at(0) / q, at(1) / q, at(3) / q]
}

/// Lanes (0, 0, 2, 2, 4, 4, 6, 6) of `v`.
#[inline(always)]
fn even_lanes(v: f32x8) -> f32x8 {
    let a = v.to_array();
    f32x8::from([a[0], a[0], a[2], a[2], a[4], a[4], a[6], a[6]])
}

/// Lanes (1, 1, 3, 3, 5, 5, 7, 7) of `v`.
#[inline(always)]
fn odd_lanes(v: f32x8) -> f32x8 {
    let a = v.to_array();
    f32x8::from([a[1], a[1], a[3], a[3], a[5], a[5], a[7], a[7]])
}

/// [`quad_lambdas`] for a 2D texture, eight lanes at a time: each lane
/// computes its quad's λ (both lanes of a quad the same value), with the
/// same arithmetic as the one-lane code. `st` and `q` are the chunk's own
/// coordinates (as `sample_chunk8` computes them).
#[inline(always)]
fn quad_lambdas8(tex: &TextureStage, s: &Span, slot: usize, lane: f32x8, st: [f32x8; 2], q: f32x8) -> f32x8 {
    if !tex.needs_lod() {
        return f32x8::ZERO;
    }
    let (l, dy) = (&s.tex[slot], &s.tex_dy[slot]);
    let coords = |dx: f32x8, d: f32| coords8(l, dy, dx, d);
    let row_in_quad = (s.y & 1) as f32;
    // The quad's left column, relative to the span's start.
    let odd = (f32x8::splat(s.x0 as f32) + lane).fast_trunc_int() & i32x8::splat(1);
    let left = lane - odd.round_float();
    let right = left + f32x8::ONE;
    let py = coords(left, -row_in_quad);
    // When the chunk's lanes pair into whole quads (it starts on an even
    // column), a quad's upper-left and upper-right points are lanes of one
    // row of the chunk: on an odd row its own coordinates (the same
    // arithmetic as `coords(_, 0.0)`), on an even row the row above,
    // computed once for all eight lanes instead of twice.
    let paired = left.simd_eq(even_lanes(lane)) & right.simd_eq(odd_lanes(lane));
    let (p0, px) = if paired.all() {
        let upper = if s.y & 1 == 1 {
            let r = (lerp8(&l[3], lane) + f32x8::splat(dy[3] * 0.0)) / q;
            [st[0], st[1], r]
        } else {
            coords(lane, 1.0)
        };
        (upper.map(even_lanes), upper.map(odd_lanes))
    } else {
        (coords(left, 1.0 - row_in_quad), coords(right, 1.0 - row_in_quad))
    };
    let d = |a: [f32x8; 3]| std::array::from_fn(|k| a[k] - p0[k]);
    tex.lambda8(super::texture::rho_squared8(d(px), d(py), tex.size()))
}

/// Each lane's level of detail: λ is shared by each 2×2 quad of pixels (as
/// llvmpipe computes it), from the differences of the coordinates across
/// the quad; 0 when the texture's filters do not need it.
#[inline(always)]
fn quad_lambdas(tex: &TextureStage, s: &Span, slot: usize, lanes: &[f32; LANES]) -> [f32; LANES] {
    let mut out = [0.0f32; LANES];
    if !tex.needs_lod() {
        return out;
    }
    let size = tex.size();
    let (l, dy) = (&s.tex[slot], &s.tex_dy[slot]);
    let coords = |dx: f32, d: f32| {
        let at = |k: usize| l[k].at(dx) + dy[k] * d;
        let q = at(2);
        [at(0) / q, at(1) / q, at(3) / q]
    };
    let row_in_quad = (s.y & 1) as f32;
    let mut quad_lod = (f32::NAN, 0.0f32);
    for (o, &i) in out.iter_mut().zip(lanes) {
        // The quad's left column, relative to the span's start.
        let left = i - ((s.x0 as f32 + i) as usize & 1) as f32;
        if quad_lod.0 != left {
            // Its upper row is llvmpipe's first (y runs down there).
            let p0 = tex.lod_coords(coords(left, 1.0 - row_in_quad));
            let px = tex.lod_coords(coords(left + 1.0, 1.0 - row_in_quad));
            let py = tex.lod_coords(coords(left, -row_in_quad));
            let d = |a: [f32; 3]| std::array::from_fn(|k| a[k] - p0[k]);
            let rho2 = super::texture::rho_squared(d(px), d(py), size);
            quad_lod = (left, tex.lambda(rho2));
        }
        *o = quad_lod.1;
    }
    out
}

/// The depth test of a chunk: the lanes that pass (all ones) among `valid`;
/// `depth` receives their new depths when the test writes depth.
#[inline(always)]
pub(super) fn depth_chunk<const DEPTH: u8, const ZWRITE: bool>(
    s: &Span,
    lane: f32x8,
    test: DepthTest,
    valid: u32x8,
    depth: &mut [f32; LANES],
) -> u32x8 {
    if DEPTH == DEPTH_OFF {
        return valid;
    }
    let z = round_depth(
        lerp8(&s.z, lane)
            .fast_max(f32x8::splat(test.range[0] as f32))
            .fast_min(f32x8::splat(test.range[1] as f32)),
    );
    let func = test.func;
    let stored = f32x8::from(*depth);
    let pass: f32x8 = match DEPTH {
        DEPTH_LESS => z.simd_lt(stored),
        DEPTH_LEQUAL => z.simd_le(stored),
        _ => match func {
            GL_NEVER => f32x8::ZERO,
            GL_LESS => z.simd_lt(stored),
            GL_EQUAL => z.simd_eq(stored),
            GL_LEQUAL => z.simd_le(stored),
            GL_GREATER => z.simd_gt(stored),
            GL_NOTEQUAL => z.simd_ne(stored),
            GL_GEQUAL => z.simd_ge(stored),
            _ => cast(u32x8::splat(!0)),
        },
    };
    let pass = cast::<f32x8, u32x8>(pass) & valid;
    if ZWRITE {
        *depth = cast::<f32x8, u32x8>(z).blend_bits(cast(stored), pass).to_depth();
    }
    pass
}

/// Bitwise select on u32 lanes.
trait BlendBits {
    fn blend_bits(self, other: u32x8, mask: u32x8) -> u32x8;
}

impl BlendBits for u32x8 {
    /// `self` where `mask` is set, `other` elsewhere.
    #[inline(always)]
    fn blend_bits(self, other: u32x8, mask: u32x8) -> u32x8 {
        (self & mask) | (other & !mask)
    }
}

trait ToDepth {
    fn to_depth(self) -> [f32; LANES];
}

impl ToDepth for u32x8 {
    #[inline(always)]
    fn to_depth(self) -> [f32; LANES] {
        cast::<u32x8, f32x8>(self).to_array()
    }
}

/// One chunk of [`LANES`] pixels starting `base` pixels into the span;
/// lanes whose `valid` mask is zero (past the end of the span) are left
/// alone. With `POST`, fog and the alpha test run before the depth test
/// (so a fragment the test discards writes no depth) and blending after it.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn chunk<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const POST: bool>(
    s: &Span,
    test: DepthTest,
    mask: u32,
    ops: Option<&ColorOps>,
    tex: Option<&[TextureStage]>,
    base: f32,
    valid: u32x8,
    color: &mut [u32; LANES],
    color2: Option<&mut [u32; LANES]>,
    depth: &mut [f32; LANES],
) {
    let lane = f32x8::splat(base) + OFFSETS;
    let shade = |s: &Span, lane: f32x8| shade_or_texture::<SHADE>(tex, s, lane);
    if POST && let Some(ops) = ops {
        let c = shade(s, lane);
        let (c, valid) = match ops.front {
            Some(front) => front(&ops.params, s, lane, c, valid),
            None => (c, valid),
        };
        let pass = depth_chunk::<DEPTH, ZWRITE>(s, lane, test, valid, depth);
        if mask == 0 || !pass.any() {
            return;
        }
        let write = pass & u32x8::splat(mask);
        let out = |dst: &mut [u32; LANES]| {
            let old = u32x8::from(*dst);
            let new = match ops.blend {
                Some(blend) => blend(&ops.params, c, old),
                None => c,
            };
            *dst = new.blend_bits(old, write).to_array();
        };
        out(color);
        if let Some(c2) = color2 {
            out(c2);
        }
        return;
    }
    let pass = depth_chunk::<DEPTH, ZWRITE>(s, lane, test, valid, depth);
    if DEPTH != DEPTH_OFF && !pass.any() {
        return;
    }
    if mask == 0 {
        return;
    }
    let c = shade(s, lane);
    let write = pass & u32x8::splat(mask);
    *color = c.blend_bits(u32x8::from(*color), write).to_array();
    if let Some(c2) = color2 {
        *c2 = c.blend_bits(u32x8::from(*c2), write).to_array();
    }
}

/// The colours of a chunk, textured or not.
#[inline(always)]
fn shade_or_texture<const SHADE: u8>(tex: Option<&[TextureStage]>, s: &Span, lane: f32x8) -> u32x8 {
    match tex {
        Some(t) => textured_chunk::<SHADE>(t, s, lane),
        None => shade_chunk::<SHADE>(s, lane),
    }
}

/// The lanes of the values [`FusedPixel::write`] takes for a fragment:
/// depth, 1/w, then the four colour channels (× 255, over w when
/// perspective-correct); the last two lanes are not read.
pub const PIXEL_Z: usize = 0;
pub const PIXEL_Q: usize = 1;
pub const PIXEL_COLOR: usize = 2;

/// [`span`]'s fused chunk one fragment at a time, for the states it covers
/// without post-shading operations or texture ([`Self::takes`]; the spans
/// of every instruction set give these states the same bytes): the same
/// IEEE operations in the same order on the fragment's values, so a
/// fragment given the values its span's chunk would compute for it is
/// written as that chunk writes it. For primitives of a pixel or two,
/// where a span's set-up is most of the cost.
#[derive(Clone, Copy, Debug)]
pub struct FusedPixel {
    depth: Option<DepthTest>,
    mask: u32,
    shading: SpanInterpolation,
    flat: u32,
}

impl FusedPixel {
    /// Whether a state is one this covers: no fog, alpha test, blending,
    /// stencil, logic op, stipple, occlusion query or texture.
    #[inline(always)]
    pub fn takes(f: &FragmentSetup) -> bool {
        f.ops.is_none() && f.texture.is_none() && !f.staged()
    }

    /// The fragments of a primitive of `shading` (without a secondary
    /// colour) whose flat colour is `flat`, under `f` (which [`Self::takes`]).
    #[inline(always)]
    pub fn new(f: &FragmentSetup, shading: SpanInterpolation, flat: u32) -> FusedPixel {
        debug_assert!(Self::takes(f));
        FusedPixel {
            depth: f.depth,
            mask: f.color_mask,
            shading,
            flat,
        }
    }

    /// Tests and writes the fragment at (`x`, `y`) whose values are `v`
    /// (lanes [`PIXEL_Z`], [`PIXEL_Q`], [`PIXEL_COLOR`]..): `depth_chunk`,
    /// then `shade_chunk` and the masked write of `chunk`.
    #[inline(always)]
    pub fn write(&self, t: &mut Targets<'_>, x: usize, y: usize, v: f32x8) {
        let at = (y - t.y0) * t.width + x;
        if let Some(test) = self.depth {
            let z = round_depth(
                v.fast_max(f32x8::splat(test.range[0] as f32))
                    .fast_min(f32x8::splat(test.range[1] as f32)),
            )
            .to_array()[PIXEL_Z];
            let stored = t.depth[at];
            // The chunk's compares: ordered but for `!=` (no depth here is
            // NaN: the clamp above sends NaN to the range's low end).
            let pass = match test.func {
                GL_NEVER => false,
                GL_LESS => z < stored,
                GL_EQUAL => z == stored,
                GL_LEQUAL => z <= stored,
                GL_GREATER => z > stored,
                GL_NOTEQUAL => z != stored,
                GL_GEQUAL => z >= stored,
                _ => true,
            };
            if !pass {
                return;
            }
            if test.write {
                t.depth[at] = z;
            }
        }
        if self.mask == 0 {
            return;
        }
        let color = if self.shading == SpanInterpolation::Flat {
            self.flat
        } else {
            let inv_q = if self.shading == SpanInterpolation::Perspective {
                1.0 / v.to_array()[PIXEL_Q]
            } else {
                1.0
            };
            let byte = (v * f32x8::splat(inv_q))
                .fast_max(f32x8::ZERO)
                .fast_min(f32x8::splat(255.0))
                .fast_round_int()
                .to_array();
            let c = |k: usize| (byte[PIXEL_COLOR + k] as u32) << (8 * k);
            c(0) | c(1) | c(2) | c(3)
        };
        let write = |dst: &mut u32| *dst = (color & self.mask) | (*dst & !self.mask);
        write(&mut t.color[at]);
        if let Some(c2) = t.color2.as_deref_mut() {
            write(&mut c2[at]);
        }
    }
}

/// A span through the stage list, a chunk at a time.
fn span_staged<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool>(t: &mut Targets<'_>, f: &FragmentSetup, s: &Span) {
    let tex = f.texture.as_ref().map(|t| &*t.0);
    let n = s.x1 - s.x0;
    for offset in (0..n).step_by(LANES) {
        let len = (n - offset).min(LANES);
        fragment_stages::run_chunk::<DEPTH, ZWRITE>(t, f, s, offset, len, |lane| {
            shade_or_texture::<SHADE>(tex, s, lane)
        });
    }
}

pub(super) fn span<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const POST: bool>(
    t: &mut Targets<'_>,
    f: &FragmentSetup,
    s: &Span,
) {
    let ops = f.ops.as_ref();
    let tex = f.texture.as_ref().map(|t| &*t.0);
    let mask = f.color_mask;
    let test = f.depth.unwrap_or(DepthTest::NONE);
    for_each_chunk::<DEPTH>(t, s, |x, valid, c, c2, d| {
        chunk::<SHADE, DEPTH, ZWRITE, POST>(s, test, mask, ops, tex, x, u32x8::from(valid), c, c2, d)
    });
}

/// Eight valid lanes, then eight not: `FIRST_LANES[LANES - n..][..LANES]`
/// is the valid mask of a chunk's first `n` lanes (one load, where the
/// mask built lane by lane took some thirty instructions a span).
const FIRST_LANES: [u32; 2 * LANES] = [!0, !0, !0, !0, !0, !0, !0, !0, 0, 0, 0, 0, 0, 0, 0, 0];

/// Runs `chunk(x, valid, colour, second colour, depth)` over a span's
/// fragments eight at a time: each whole chunk in place, the last, partial
/// one through full-size copies (element by element: short, so cheaper
/// than a memcpy call) whose lanes past the span are not valid. `x` is the
/// chunk's first fragment's offset in the span. The spans of every
/// instruction set share it.
#[inline(always)]
pub(super) fn for_each_chunk<const DEPTH: u8>(
    t: &mut Targets<'_>,
    s: &Span,
    mut chunk: impl FnMut(f32, [u32; LANES], &mut [u32; LANES], Option<&mut [u32; LANES]>, &mut [f32; LANES]),
) {
    let start = (s.y - t.y0) * t.width + s.x0;
    let n = s.x1 - s.x0;
    let fits = |len: usize| start + n.next_multiple_of(LANES) <= len;
    let in_place_tail = fits(t.color.len())
        && t.color2.as_deref().is_none_or(|c2| fits(c2.len()))
        && (DEPTH == DEPTH_OFF || fits(t.depth.len()));
    let color = &mut t.color[start..start + n];
    let mut color2 = t.color2.as_deref_mut().map(|c| &mut c[start..start + n]);
    let mut no_depth = [0.0f32; LANES];
    let depth: &mut [f32] = if DEPTH != DEPTH_OFF {
        &mut t.depth[start..start + n]
    } else {
        &mut []
    };
    let full = n / LANES;
    for ci in 0..full {
        let r = ci * LANES..(ci + 1) * LANES;
        let c: &mut [u32; LANES] = (&mut color[r.clone()]).try_into().expect("a whole chunk");
        let c2 = color2
            .as_deref_mut()
            .map(|c2| <&mut [u32; LANES]>::try_from(&mut c2[r.clone()]).expect("a whole chunk"));
        let d: &mut [f32; LANES] = if DEPTH != DEPTH_OFF {
            (&mut depth[r]).try_into().expect("a whole chunk")
        } else {
            &mut no_depth
        };
        chunk((ci * LANES) as f32, [!0; LANES], c, c2, d);
    }
    let rest = n - full * LANES;
    if rest == 0 {
        return;
    }
    let at = full * LANES;
    // When the planes go on for a whole chunk past the span (most spans:
    // all but those ending near the band's last pixels), the last chunk is
    // shaded in place too: a chunk leaves the colour and depth of lanes
    // that are not valid as they were, and no lane's result depends on
    // another's, so the bytes are those of the copies below.
    if in_place_tail {
        let tail = start + at..start + at + LANES;
        let valid: [u32; LANES] = FIRST_LANES[LANES - rest..][..LANES].try_into().expect("a whole chunk");
        let c: &mut [u32; LANES] = (&mut t.color[tail.clone()]).try_into().expect("a whole chunk");
        let c2 = t
            .color2
            .as_deref_mut()
            .map(|c2| <&mut [u32; LANES]>::try_from(&mut c2[tail.clone()]).expect("a whole chunk"));
        let d: &mut [f32; LANES] = if DEPTH != DEPTH_OFF {
            (&mut t.depth[tail]).try_into().expect("a whole chunk")
        } else {
            &mut no_depth
        };
        chunk(at as f32, valid, c, c2, d);
        return;
    }
    let mut valid = [0u32; LANES];
    let mut c = [0u32; LANES];
    let mut c2 = [0u32; LANES];
    let mut d = [0.0f32; LANES];
    for k in 0..rest {
        valid[k] = !0;
        c[k] = color[at + k];
        if DEPTH != DEPTH_OFF {
            d[k] = depth[at + k];
        }
    }
    if let Some(src) = color2.as_deref() {
        for (d, s) in c2[..rest].iter_mut().zip(&src[at..]) {
            *d = *s;
        }
    }
    let has2 = color2.is_some();
    chunk(at as f32, valid, &mut c, has2.then_some(&mut c2), &mut d);
    for k in 0..rest {
        color[at + k] = c[k];
        if DEPTH != DEPTH_OFF {
            depth[at + k] = d[k];
        }
    }
    if let Some(dst) = color2 {
        for (d, s) in dst[at..].iter_mut().zip(&c2[..rest]) {
            *d = *s;
        }
    }
}

/// Picks a span function compiled for a wider instruction set than the
/// baseline target's, for a shading (`SMOOTH` … flags), a depth mode
/// (`DEPTH_OFF` …, and whether depth is written) and whether one texture
/// unit of [`TextureStage::fixed_linear_by_8`] textures it; it covers the
/// states of the fused chunk without post-shading operations.
pub type WideSpanPicker = fn(shade: u8, depth: u8, write: bool, textured: bool) -> SpanFn;

/// The picker the FFI layer installs once it knows what the CPU has.
static WIDE_SPANS: OnceLock<WideSpanPicker> = OnceLock::new();

/// Makes [`select_span_fn`] take the states `picker` covers from it, for
/// the rest of the process (the first picker installed stays).
pub fn install_wide_spans(picker: WideSpanPicker) {
    let _ = WIDE_SPANS.get_or_init(|| picker);
}

/// The span function for a primitive's shading under the fragment state.
pub fn select_span_fn(f: &FragmentSetup, shading: SpanInterpolation, secondary: bool) -> SpanFn {
    select_span_fn_with(f, shading, secondary, WIDE_SPANS.get().copied())
}

/// [`select_span_fn`] with the wider span functions of `wide` (`None`: the
/// baseline target's only).
pub fn select_span_fn_with(
    f: &FragmentSetup,
    shading: SpanInterpolation,
    secondary: bool,
    wide: Option<WideSpanPicker>,
) -> SpanFn {
    let shade = match shading {
        SpanInterpolation::Flat => 0,
        SpanInterpolation::Linear => SMOOTH,
        SpanInterpolation::Perspective => SMOOTH | PERSPECTIVE,
    } | if secondary && shading != SpanInterpolation::Flat {
        SECONDARY
    } else {
        0
    };
    let (depth, write) = match f.depth {
        None => (DEPTH_OFF, false),
        Some(d) => (
            match d.func {
                GL_LESS => DEPTH_LESS,
                GL_LEQUAL => DEPTH_LEQUAL,
                _ => DEPTH_OTHER,
            },
            d.write,
        ),
    };
    macro_rules! by_depth {
        ($shade:expr, staged) => {
            match (depth, write) {
                (DEPTH_OFF, _) => span_staged::<{ $shade }, DEPTH_OFF, false>,
                (_, true) => span_staged::<{ $shade }, DEPTH_OTHER, true>,
                (_, false) => span_staged::<{ $shade }, DEPTH_OTHER, false>,
            }
        };
        ($shade:expr, $post:expr) => {
            match (depth, write) {
                (DEPTH_OFF, _) => span::<{ $shade }, DEPTH_OFF, false, $post>,
                (DEPTH_LESS, true) => span::<{ $shade }, DEPTH_LESS, true, $post>,
                (DEPTH_LESS, false) => span::<{ $shade }, DEPTH_LESS, false, $post>,
                (DEPTH_LEQUAL, true) => span::<{ $shade }, DEPTH_LEQUAL, true, $post>,
                (DEPTH_LEQUAL, false) => span::<{ $shade }, DEPTH_LEQUAL, false, $post>,
                (_, true) => span::<{ $shade }, DEPTH_OTHER, true, $post>,
                (_, false) => span::<{ $shade }, DEPTH_OTHER, false, $post>,
            }
        };
    }
    macro_rules! by_shade {
        ($post:tt) => {
            match shade {
                0 => by_depth!(0, $post),
                SMOOTH => by_depth!(SMOOTH, $post),
                x if x == SMOOTH | SECONDARY => by_depth!(SMOOTH | SECONDARY, $post),
                x if x == SMOOTH | PERSPECTIVE => by_depth!(SMOOTH | PERSPECTIVE, $post),
                _ => by_depth!(SMOOTH | PERSPECTIVE | SECONDARY, $post),
            }
        };
    }
    if let Some(pick) = wide
        && !f.staged()
        && f.ops.is_none()
    {
        match f.texture.as_ref().map(|t| &*t.0) {
            None => return pick(shade, depth, write, false),
            Some([stage]) if stage.fixed_linear_by_8() => return pick(shade, depth, write, true),
            Some(_) => {}
        }
    }
    if f.staged() {
        by_shade!(staged)
    } else if f.ops.is_some() {
        by_shade!(true)
    } else {
        by_shade!(false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_rounds_over_the_whole_range() {
        for z in [
            0.0f32,
            0.4,
            0.6,
            1.5,
            2.5,
            8_388_607.4,
            8_388_608.0,
            12_345_678.0,
            16_777_215.0,
        ] {
            assert_eq!(
                super::round_depth(f32x8::splat(z)).to_array()[0],
                z.round_ties_even(),
                "{z}"
            );
        }
    }

    #[test]
    fn to_byte_rounds_to_nearest_even_and_clamps() {
        assert_eq!(to_byte(0.0), 0);
        assert_eq!(to_byte(254.4), 254);
        assert_eq!(to_byte(254.6), 255);
        assert_eq!(to_byte(0.5), 0);
        assert_eq!(to_byte(1.5), 2);
        assert_eq!(to_byte(300.0), 255);
        assert_eq!(to_byte(-3.0), 0);
        assert_eq!(to_byte(f32::NAN), 0);
    }

    fn run(f: FragmentSetup, shading: SpanInterpolation, span_: Span, color: &mut [u32], depth: &mut [f32]) {
        let mut t = Targets {
            width: color.len(),
            y0: 0,
            color,
            color2: None,
            depth,
            stencil: &mut [],
        };
        select_span_fn(&f, shading, false)(&mut t, &f, &span_);
    }

    #[test]
    fn depth_less_keeps_nearer_fragments_and_writes_depth() {
        let f = FragmentSetup {
            depth: Some(DepthTest {
                func: GL_LESS,
                write: true,
                range: [0, DEPTH_MAX],
            }),
            color_mask: !0,
            ..FragmentSetup::plain()
        };
        let mut color = [0u32; 4];
        let mut depth = [100.0, 100.0, 0.0, 100.0];
        let s = Span {
            y: 0,
            x0: 0,
            x1: 4,
            z: Lerp { start: 50.4, step: 0.0 },
            flat: 7,
            ..Span::default()
        };
        run(f, SpanInterpolation::Flat, s, &mut color, &mut depth);
        assert_eq!(color, [7, 7, 0, 7]);
        assert_eq!(depth, [50.0, 50.0, 0.0, 50.0]);
    }

    #[test]
    fn clamped_depths_are_tested_and_written_within_the_range() {
        // GL_DEPTH_CLAMP with a depth range of [40, 60] units: depths
        // running from 0 to 120 along the span are tested as 40 … 60.
        let f = FragmentSetup {
            depth: Some(DepthTest {
                func: GL_LEQUAL,
                write: true,
                range: [40, 60],
            }),
            color_mask: !0,
            ..FragmentSetup::plain()
        };
        let mut color = [0u32; 4];
        let mut depth = [100.0, 100.0, 100.0, 59.0];
        let s = Span {
            y: 0,
            x0: 0,
            x1: 4,
            z: Lerp { start: 0.0, step: 40.0 },
            flat: 7,
            ..Span::default()
        };
        run(f, SpanInterpolation::Flat, s, &mut color, &mut depth);
        assert_eq!(depth, [40.0, 40.0, 60.0, 59.0]);
        assert_eq!(color, [7, 7, 7, 0]);
    }

    #[test]
    fn color_mask_and_no_depth_write() {
        let f = FragmentSetup {
            depth: Some(DepthTest {
                func: GL_ALWAYS,
                write: false,
                range: [0, DEPTH_MAX],
            }),
            color_mask: 0x0000_00ff,
            ..FragmentSetup::plain()
        };
        let mut color = [0x1122_3344u32];
        let mut depth = [9.0];
        let s = Span {
            y: 0,
            x0: 0,
            x1: 1,
            flat: 0xaabb_ccdd,
            ..Span::default()
        };
        run(f, SpanInterpolation::Flat, s, &mut color, &mut depth);
        assert_eq!(color, [0x1122_33dd]);
        assert_eq!(depth, [9.0]);
    }

    #[test]
    fn quad_lambdas8_for_a_texture_are_the_one_lane_values() {
        use crate::gl::texture::{BaseFormat, Target, TexImage, TextureObject};
        let mut o = TextureObject::default();
        let (mut n, mut level) = ([64, 32], 0);
        loop {
            o.set_level(level, TexImage::filled(n[0], n[1], 4, BaseFormat::Rgba, 0, [9; 4]).ok());
            if n == [1, 1] {
                break;
            }
            level += 1;
            n = n.map(|n: usize| (n / 2).max(1));
        }
        o.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        o.params.mag_filter = GL_LINEAR;
        let tex = TextureStage::new(Target::D2, &o, GL_MODULATE, glam::Vec4::ZERO, 0.0).unwrap();
        assert!(tex.samples_by_8());
        let mut seed = 0x1234_5678_u32;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed as f32 / u32::MAX as f32 - 0.5
        };
        for case in 0..4000 {
            let mut s = Span {
                y: case % 7,
                x0: (case / 7) % 5,
                x1: 64,
                ..Span::default()
            };
            for k in 0..4 {
                s.tex[0][k] = Lerp {
                    start: next() * 4.0,
                    step: next() * 0.05,
                };
                s.tex_dy[0][k] = next() * 0.05;
            }
            // q: positive, or (one case in four) crossing zero in the chunk,
            // where the coordinates and λ become infinite or NaN.
            if case % 4 != 0 {
                s.tex[0][2].start = 1.0 + next();
            } else {
                s.tex[0][2].start = next() * 0.1;
            }
            for base in [0.0f32, 8.0, 16.0] {
                let lane = f32x8::splat(base) + OFFSETS;
                let (l, dy) = (&s.tex[0], &s.tex_dy[0]);
                let at = |c: usize| lerp8(&l[c], lane) + f32x8::splat(dy[c] * 0.0);
                let q = at(2);
                let got = quad_lambdas8(&tex, &s, 0, lane, [at(0) / q, at(1) / q], q).to_array();
                let want = quad_lambdas(&tex, &s, 0, &lane.to_array());
                for k in 0..LANES {
                    let same = got[k].to_bits() == want[k].to_bits() || (got[k].is_nan() && want[k].is_nan());
                    assert!(same, "case {case} base {base} lane {k}: {} {}", got[k], want[k]);
                }
            }
        }
    }
}
