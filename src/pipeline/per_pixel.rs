//! Triangles evaluated pixel by pixel: the fragment path of the `exact`
//! quality mode and of per-pixel (Phong) shading (see [`super::options`]).
//!
//! The default path (`raster::triangle` and `fragment`) interpolates
//! attributes with single-precision planes, eight pixels at a time. Here
//! each covered pixel centre gets its barycentric coordinates from the edge
//! functions themselves, in double precision, and the attributes follow
//! from them (perspective-correct: a/w and 1/w interpolated, then divided).
//! Coverage obeys the same left/bottom rule as the default path, evaluated
//! exactly in integers on a grid of 2^-`subpixel_bits` pixel: 8 bits gives
//! exactly the default path's pixels; the `exact` mode uses 32 bits, where
//! snapping moves no vertex visibly (an f32 window coordinate above 2^-8 is
//! represented exactly).
//!
//! Per-pixel shading evaluates the lighting equation of [`super::light`]
//! (the one place it lives) at every pixel, from the interpolated eye-space
//! position and normal; the normal's direction is renormalised and its
//! length interpolated from the vertex normals' lengths, so unit vertex
//! normals give unit pixel normals and a program's unnormalised normals
//! light as they would per vertex. Under colour material the interpolated
//! unlit colour stands for the tracked material properties.
//!
//! Textured triangles texture here as in the default path (`Texturing`):
//! each unit's coordinates over w from the same weights,
//! divided by q per pixel, λ per 2×2 quad, the environments in unit order
//! from the primary colour (the lit colour under per-pixel shading), then
//! the secondary colour, then fog.

use std::sync::Arc;

use glam::{DVec3, DVec4, Vec3, Vec4};

use super::fragment::{FragmentSetup, Lerp, Span, Targets, to_byte};
use super::fragment_stages;
use super::light::LightSetup;
use super::raster::{Rect, WinVertex};
use super::snap::snap_coordinate;
use super::texture::{TextureStage, rho_squared};
use super::varyings::MAX_UNITS;
use crate::framebuffer::DEPTH_FAR;
use crate::gl::lighting::{Material, set_props};

/// The lighting a per-pixel shaded triangle needs.
#[derive(Clone, Debug)]
pub struct PhongShader {
    pub light: LightSetup,
    /// Front and back materials when the triangle is drawn.
    pub material: [Material; 2],
    /// Colour material: the tracked properties and which faces track.
    pub color_material: Option<(u8, [bool; 2])>,
    /// Light in double precision (the `exact` mode).
    pub double: bool,
}

/// What the per-pixel path does for the current state.
#[derive(Clone, Debug)]
pub struct PerPixelSetup {
    pub subpixel_bits: u32,
    /// Flat-shaded triangles too (the `exact` mode), or only smooth ones
    /// (per-pixel shading alone).
    pub flat_too: bool,
    pub phong: Option<Arc<PhongShader>>,
}

impl PerPixelSetup {
    /// Whether a triangle with this shading takes the per-pixel path.
    pub fn applies(&self, flat: bool) -> bool {
        if flat {
            self.flat_too
        } else {
            self.flat_too || self.phong.is_some()
        }
    }
}

/// A flat-shaded primitive's colours.
#[derive(Clone, Copy, Debug)]
pub struct FlatColor {
    /// The packed colour sum, for untextured fragments.
    pub sum: u32,
    /// The primary colour's bytes and the secondary colour × 255
    /// (unrounded; zero without a colour sum), for the texture
    /// environment: the secondary colour is added after it (§3.9).
    pub primary: [f32; 4],
    pub secondary: [f32; 3],
}

/// How a triangle's pixels get their colour.
pub enum ColorSource<'a> {
    /// The provoking vertex's colours.
    Flat(FlatColor),
    /// The vertices' colours, interpolated.
    Smooth,
    /// The lighting equation per pixel, for the face `side` (0 front, 1 back).
    Phong(&'a PhongShader, usize),
}

#[inline]
fn snap(v: f32, bits: u32) -> i128 {
    if bits == 8 {
        // Exactly the default path's snapping.
        i128::from(snap_coordinate(v))
    } else {
        (f64::from(v) * 2f64.powi(bits as i32)).round_ties_even() as i128
    }
}

/// Rounds to the nearest integer, ties to even, for |x| < 2^51 (adding
/// 1.5·2^52 leaves no fraction bits; no libm call).
#[inline(always)]
fn round_even(x: f64) -> f64 {
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    (x + MAGIC) - MAGIC
}

/// Converts a colour channel in [0, 1] to a byte: the double is clamped,
/// scaled and rounded to nearest once (ties to even).
#[inline]
fn byte_of(c: f64) -> u32 {
    round_even(c.clamp(0.0, 1.0) * 255.0) as u32
}

fn pack_f64(c: [f64; 4]) -> u32 {
    byte_of(c[0]) | byte_of(c[1]) << 8 | byte_of(c[2]) << 16 | byte_of(c[3]) << 24
}

/// Rasterizes one filled triangle pixel by pixel into `targets`.
#[allow(clippy::too_many_arguments)]
pub fn draw_triangle(
    setup: &PerPixelSetup,
    v: [&WinVertex; 3],
    color_source: ColorSource<'_>,
    secondary: bool,
    perspective: bool,
    clip: &Rect,
    frag: &FragmentSetup,
    targets: &mut Targets<'_>,
) {
    let bits = setup.subpixel_bits;
    let one: i128 = 1 << bits;
    let half = one / 2;
    let p = v.map(|w| (snap(w.x, bits), snap(w.y, bits)));
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area == 0 {
        return;
    }
    // Counter-clockwise order; `order[k]` is the vertex opposite edge k+1.
    let order = if area > 0 { [0, 1, 2] } else { [0, 2, 1] };
    let q = order.map(|i| p[i]);
    let area = area.abs();
    let floor_div = |a: i128| a.div_euclid(one);
    let min_x = q.iter().map(|c| c.0).min().unwrap_or(0);
    let max_x = q.iter().map(|c| c.0).max().unwrap_or(0);
    let min_y = q.iter().map(|c| c.1).min().unwrap_or(0);
    let max_y = q.iter().map(|c| c.1).max().unwrap_or(0);
    let px_lo = floor_div(min_x - half + one - 1).max(clip.x0 as i128);
    let px_hi = floor_div(max_x - half).min(clip.x1 as i128 - 1);
    let py_lo = floor_div(min_y - half + one - 1).max(clip.y0 as i128);
    let py_hi = floor_div(max_y - half).min(clip.y1 as i128 - 1);
    if px_lo > px_hi || py_lo > py_hi {
        return;
    }

    // Edge k runs from q[k] to q[k+1]; its function at a centre is twice
    // the area of the triangle the centre makes with it, which is the
    // barycentric weight of the vertex opposite, q[k+2].
    let edges: [Edge; 3] = std::array::from_fn(|k| {
        let (a, b) = (q[k], q[(k + 1) % 3]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let included = dy < 0 || (dy == 0 && dx > 0);
        Edge {
            dx,
            dy,
            ax: a.0,
            ay: a.1,
            bias: if included { 0 } else { 1 },
        }
    });
    let weights = Weights {
        edges: &edges,
        one,
        half,
        inv_area: 1.0 / area as f64,
    };
    let opposite = [order[2], order[0], order[1]];
    let w = opposite.map(|i| v[i]);
    let inv_w = w.map(|x| if perspective { f64::from(x.inv_w) } else { 1.0 });
    let texturing = frag.texture.as_ref().map(|t| Texturing::new(&t.0, w));

    let lens = w.map(|x| f64::from(x.eye.normal.length()));
    // Colours (with the secondary colour added) and the unlit colours, as
    // doubles; textured triangles add the secondary colour after texturing.
    let smooth = w.map(|x| {
        let c = x.color.as_dvec4();
        if secondary && texturing.is_none() {
            c + x.secondary.truncate().as_dvec3().extend(0.0)
        } else {
            c
        }
    });
    let smooth_secondary = w.map(|x| if secondary { x.secondary.as_dvec4() } else { DVec4::ZERO });
    let base = w.map(|x| x.eye.color.as_dvec4());
    let mut lods = LodCache::new(px_lo, px_hi);
    for py in py_lo..=py_hi {
        let cy = py * one + half;
        // The row's covered columns, exactly: edge k is E(px) = c_k + k_k·px
        // and needs E ≥ bias.
        let (mut lo, mut hi) = (px_lo, px_hi);
        let mut start = [0i128; 3];
        for (k, edge) in edges.iter().enumerate() {
            let c = edge.dx * (cy - edge.ay) - edge.dy * (half - edge.ax);
            let slope = -edge.dy * one;
            let need = edge.bias - c;
            if slope > 0 {
                lo = lo.max(need.div_euclid(slope) + i128::from(need.rem_euclid(slope) != 0));
            } else if slope < 0 {
                hi = hi.min((-need).div_euclid(-slope));
            } else if need > 0 {
                lo = hi + 1;
            }
            start[k] = c;
        }
        if lo > hi {
            continue;
        }
        // Barycentric weights at the first centre, exactly, then stepped
        // (in double precision: the drift over a row is ~1e-13).
        let mut l: [f64; 3] = std::array::from_fn(|k| (start[k] + (-edges[k].dy * one) * lo) as f64 * weights.inv_area);
        let step = weights.dx();
        for px in lo..=hi {
            {
                let z = round_even(
                    (l[0] * f64::from(w[0].z) + l[1] * f64::from(w[1].z) + l[2] * f64::from(w[2].z))
                        .clamp(0.0, f64::from(DEPTH_FAR)),
                ) as f32;
                let shade = || {
                    // Perspective-correct weights.
                    let pw = [l[0] * inv_w[0], l[1] * inv_w[1], l[2] * inv_w[2]];
                    let norm = 1.0 / (pw[0] + pw[1] + pw[2]);
                    let pw = pw.map(|x| x * norm);
                    let lerp = |a: &[DVec4; 3]| a[0] * pw[0] + a[1] * pw[1] + a[2] * pw[2];
                    let Some(tex) = &texturing else {
                        return match &color_source {
                            ColorSource::Flat(c) => c.sum,
                            ColorSource::Smooth => pack_f64(lerp(&smooth).to_array()),
                            ColorSource::Phong(shader, side) => {
                                let (pos, n) = phong_inputs(w, &lens, pw, *side);
                                shader.shade(*side, pos, n, lerp(&base).to_array())
                            }
                        };
                    };
                    // The primary and secondary colours × 255, unrounded,
                    // for the texture environment.
                    let (primary, secondary) = match &color_source {
                        ColorSource::Flat(c) => (c.primary, c.secondary),
                        ColorSource::Smooth => {
                            let (c, s) = (lerp(&smooth) * 255.0, lerp(&smooth_secondary) * 255.0);
                            (c.as_vec4().to_array(), s.truncate().as_vec3().to_array())
                        }
                        ColorSource::Phong(shader, side) => {
                            let (pos, n) = phong_inputs(w, &lens, pw, *side);
                            shader.lit(*side, pos, n, lerp(&base).to_array())
                        }
                    };
                    tex.color(&weights, &mut lods, px, py, l, primary, secondary)
                };
                // The fog coordinate, perspective-correct.
                let pw = [l[0] * inv_w[0], l[1] * inv_w[1], l[2] * inv_w[2]];
                let norm = 1.0 / (pw[0] + pw[1] + pw[2]);
                let fog =
                    (pw[0] * f64::from(w[0].fog) + pw[1] * f64::from(w[1].fog) + pw[2] * f64::from(w[2].fog)) * norm;
                let s = Span {
                    y: py as usize,
                    x0: px as usize,
                    x1: px as usize + 1,
                    z: Lerp { start: z, step: 0.0 },
                    fog: Lerp {
                        start: fog as f32,
                        step: 0.0,
                    },
                    q: Lerp { start: 1.0, step: 0.0 },
                    ..Span::default()
                };
                fragment_stages::run_one(targets, frag, &s, shade);
            }
            for k in 0..3 {
                l[k] += step[k];
            }
        }
    }
}

/// The eye-space position and normal at a pixel with perspective-correct
/// weights `pw`, the normal facing `side`.
fn phong_inputs(w: [&WinVertex; 3], lens: &[f64; 3], pw: [f64; 3], side: usize) -> (DVec3, DVec3) {
    let pos = lerp3(w.map(|x| x.eye.position), pw);
    let n = lerp3(w.map(|x| x.eye.normal), pw);
    let len = lens[0] * pw[0] + lens[1] * pw[1] + lens[2] * pw[2];
    let n = n.normalize_or_zero() * len;
    (pos, if side == 1 { -n } else { n })
}

/// An edge of the triangle from (ax, ay), counter-clockwise, on the grid of
/// `subpixel_bits`.
struct Edge {
    dx: i128,
    dy: i128,
    ax: i128,
    ay: i128,
    bias: i128,
}

/// The barycentric weights as functions of the pixel: weight k belongs to
/// the vertex opposite edge k.
struct Weights<'e> {
    edges: &'e [Edge; 3],
    one: i128,
    half: i128,
    inv_area: f64,
}

impl Weights<'_> {
    /// The weights at the centre of pixel (`px`, `py`), from the exact edge
    /// functions (outside the triangle too: a quad's other pixels).
    fn at(&self, px: i128, py: i128) -> [f64; 3] {
        let (cx, cy) = (px * self.one + self.half, py * self.one + self.half);
        self.edges
            .each_ref()
            .map(|e| (e.dx * (cy - e.ay) - e.dy * (cx - e.ax)) as f64 * self.inv_area)
    }

    /// Their change from one pixel to the next along x.
    fn dx(&self) -> [f64; 3] {
        self.edges.each_ref().map(|e| (-e.dy * self.one) as f64 * self.inv_area)
    }
}

/// The texturing of one triangle: each textured unit's coordinates at the
/// vertices, in the order of the weights.
struct Texturing<'a> {
    stages: &'a [TextureStage],
    /// Per unit slot, (s, t, r, q) over w at each vertex: linear in the
    /// barycentric weights, so (s/q, t/q, r/q) is perspective-correct.
    over_w: [[DVec4; 3]; MAX_UNITS],
}

impl<'a> Texturing<'a> {
    fn new(stages: &'a [TextureStage], w: [&WinVertex; 3]) -> Texturing<'a> {
        let mut over_w = [[DVec4::ZERO; 3]; MAX_UNITS];
        for (slot, stage) in stages.iter().enumerate().take(MAX_UNITS) {
            // Always perspective-correct (§3.8: coordinates over w).
            over_w[slot] = w.map(|x| x.tex.units[stage.unit()].as_dvec4() * f64::from(x.inv_w));
        }
        Texturing { stages, over_w }
    }

    /// Unit `slot`'s (s, t, r, q)/w at weights `l`.
    fn homogeneous(&self, slot: usize, l: [f64; 3]) -> DVec4 {
        let a = &self.over_w[slot];
        a[0] * l[0] + a[1] * l[1] + a[2] * l[2]
    }

    /// The packed colour of the pixel (`px`, `py`) with weights `l`: each
    /// unit's texel, the environments in unit order from the primary
    /// colour, then the secondary colour added (§3.9), as the default path
    /// ([`super::fragment`]) does.
    #[allow(clippy::too_many_arguments)]
    fn color(
        &self,
        weights: &Weights<'_>,
        lods: &mut LodCache,
        px: i128,
        py: i128,
        l: [f64; 3],
        primary: [f32; 4],
        secondary: [f32; 3],
    ) -> u32 {
        let mut texels = [[0.0f32; 4]; MAX_UNITS];
        let n = self.stages.len().min(MAX_UNITS);
        for (slot, stage) in self.stages[..n].iter().enumerate() {
            let h = self.homogeneous(slot, l);
            let c = [h.x / h.w, h.y / h.w, h.z / h.w];
            let lambda = if stage.needs_lod() {
                lods.get(slot, px, py, || self.lambda(stage, slot, weights, px, py))
            } else {
                0.0
            };
            texels[slot] = stage.sample(c.map(|v| v as f32), lambda);
        }
        let texels = &texels[..n];
        let cf = primary.map(|v| v.clamp(0.0, 255.0));
        let mut c = cf;
        for (stage, texel) in self.stages.iter().zip(texels) {
            c = stage.combine(c, *texel, cf, texels).map(|v| v.clamp(0.0, 255.0));
        }
        let mut packed = 0;
        for (ch, v) in c.iter().enumerate() {
            let v = if ch < 3 { v + secondary[ch] } else { *v };
            packed |= to_byte(v) << (8 * ch);
        }
        packed
    }

    /// Unit `slot`'s level of detail at pixel (`px`, `py`): one λ per 2×2
    /// quad, from the differences of the coordinates from its upper left
    /// pixel to the right and down, as the default path (and llvmpipe)
    /// takes it. (The analytic derivatives of the projective mapping at
    /// the pixel are further from llvmpipe on minified textures: see
    /// docs/textures.md.)
    fn lambda(&self, stage: &TextureStage, slot: usize, weights: &Weights<'_>, px: i128, py: i128) -> f32 {
        let at = |x: i128, y: i128| {
            let h = self.homogeneous(slot, weights.at(x, y));
            stage.lod_coords([h.x / h.w, h.y / h.w, h.z / h.w].map(|v| v as f32))
        };
        let diff = |a: [f32; 3], b: [f32; 3]| std::array::from_fn(|k| a[k] - b[k]);
        // The quad's upper row is the odd one (llvmpipe's first: y runs
        // down there).
        let (left, upper) = (px & !1, py | 1);
        let p0 = at(left, upper);
        let (dx, dy) = (diff(at(left + 1, upper), p0), diff(at(left, upper - 1), p0));
        stage.lambda(rho_squared(dx, dy, stage.size()))
    }
}

/// Each unit's λ of the 2×2 quads of one quad row (pixel rows 2k, 2k+1)
/// of a triangle, computed at the quad's first covered pixel and taken by
/// its others: λ is a function of the quad alone.
struct LodCache {
    /// The quad row held (`py >> 1`).
    row: Option<i128>,
    /// The first quad column (`px_lo >> 1`).
    col0: i128,
    /// Per quad column, per unit slot: λ, or NaN while not computed.
    lambdas: Vec<[f32; MAX_UNITS]>,
}

impl LodCache {
    fn new(px_lo: i128, px_hi: i128) -> LodCache {
        let (col0, col1) = (px_lo >> 1, px_hi >> 1);
        LodCache {
            row: None,
            col0,
            lambdas: vec![[f32::NAN; MAX_UNITS]; (col1 - col0 + 1).max(0) as usize],
        }
    }

    /// Unit `slot`'s λ at pixel (`px`, `py`), from `compute` the first time
    /// its quad asks. Rows come in order, so a new quad row starts afresh.
    fn get(&mut self, slot: usize, px: i128, py: i128, compute: impl FnOnce() -> f32) -> f32 {
        if self.row != Some(py >> 1) {
            self.row = Some(py >> 1);
            self.lambdas.fill([f32::NAN; MAX_UNITS]);
        }
        let Some(quad) = usize::try_from((px >> 1) - self.col0)
            .ok()
            .and_then(|i| self.lambdas.get_mut(i))
        else {
            return compute();
        };
        if quad[slot].is_nan() {
            quad[slot] = compute();
        }
        quad[slot]
    }
}

fn lerp3(a: [Vec3; 3], w: [f64; 3]) -> DVec3 {
    a[0].as_dvec3() * w[0] + a[1].as_dvec3() * w[1] + a[2].as_dvec3() * w[2]
}

impl PhongShader {
    /// The material of face `side`, with colour material's properties from
    /// the unlit colour `base`.
    fn material(&self, side: usize, base: [f64; 4]) -> Material {
        let mut m = self.material[side];
        if let Some((bits, faces)) = self.color_material
            && faces[side]
        {
            let c = Vec4::new(base[0] as f32, base[1] as f32, base[2] as f32, base[3] as f32);
            set_props(&mut m, bits, c);
        }
        m
    }

    /// The packed colour of one pixel: `n` already faces the side lit.
    fn shade(&self, side: usize, eye: DVec3, n: DVec3, base: [f64; 4]) -> u32 {
        let m = self.material(side, base);
        if self.double {
            let lit = self.light.shade_f64(&m, eye, n);
            let c = lit.primary + lit.secondary;
            pack_f64([c.x, c.y, c.z, lit.alpha])
        } else {
            let lit = self.light.shade(&m, eye.as_vec3(), n.as_vec3());
            let c = lit.primary + lit.secondary;
            let c = c.min(Vec4::ONE) * 255.0;
            to_byte(c.x) | to_byte(c.y) << 8 | to_byte(c.z) << 16 | to_byte(lit.primary.w * 255.0) << 24
        }
    }

    /// The lit primary colour (RGBA) and separate specular colour (RGB) of
    /// one pixel, × 255 and unrounded, for the texture environment.
    fn lit(&self, side: usize, eye: DVec3, n: DVec3, base: [f64; 4]) -> ([f32; 4], [f32; 3]) {
        let m = self.material(side, base);
        if self.double {
            let lit = self.light.shade_f64(&m, eye, n);
            let p = (lit.primary.extend(lit.alpha) * 255.0).as_vec4();
            (p.to_array(), (lit.secondary * 255.0).as_vec3().to_array())
        } else {
            let lit = self.light.shade(&m, eye.as_vec3(), n.as_vec3());
            (
                (lit.primary * 255.0).to_array(),
                (lit.secondary.truncate() * 255.0).to_array(),
            )
        }
    }
}
