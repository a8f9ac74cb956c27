//! Fog (OpenGL 1.5 §3.10), the alpha test (§4.1.4) and blending (§4.1.8),
//! eight fragments at a time, on packed RGBA8 colours.
//!
//! [`ColorOps::new`] picks, once per state change, the function that fogs
//! and tests alpha (one per fog mode and comparison) and the function that
//! blends (specialised for
//! the common `GL_SRC_ALPHA`, `GL_ONE_MINUS_SRC_ALPHA` and additive
//! `GL_ONE`, `GL_ONE` cases, and a general one that selects each factor
//! once per chunk of eight pixels). The span functions call them only when
//! [`super::fragment::FragmentSetup::ops`] is set, so a context without
//! fog, alpha test or blending never reads its colour buffer, and vertices
//! carry a fog coordinate only when fog is on.
//!
//! Fog. The fog coordinate is the absolute eye-space z of each vertex
//! (Mesa's default, `GL_EYE_PLANE_ABSOLUTE_NV`), interpolated
//! perspective-correct; the factor is computed per fragment from it,
//! clamped to [0, 1], and mixes the RGB of the (already byte) fragment
//! colour with the fog colour, rounded to nearest.
//!
//! Rounding. The fragment colour is first converted to bytes (§2.14.9),
//! then each product of a colour and a factor, both bytes, is rounded to
//! the nearest byte — round(a·b/255), exactly — and the two products are
//! added (or subtracted) with saturation. This is what Mesa's llvmpipe
//! does in its 8-bit blend path, and measured over all 256 destination
//! values and the factor pairs of `c_tests/render/blend_factors.c` softgl
//! agrees with it exactly. softpipe blends in floating point from the
//! unconverted fragment colour and rounds once; it differs from both by at
//! most 2/255 (see docs/fragment.md).

use std::fmt;

use bytemuck::cast;
use wide::{f32x8, i32x8, u8x16, u8x32, u16x8, u32x8};

use super::fragment::{Lerp, Span};

use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// The state the functions read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorParams {
    /// The alpha test: its function and its reference value as a byte
    /// (compared with the fragment's alpha byte).
    pub alpha_test: Option<(GLenum, u32)>,
    pub blend: Option<BlendSetup>,
    pub fog: Option<FogSetup>,
}

/// Fog: the mode and its parameters, as `f32` bit patterns (so that
/// setups compare exactly).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FogSetup {
    pub mode: GLenum,
    /// `GL_LINEAR`: end and 1 / (end − start) (1 when they are equal, as
    /// Mesa has it); `GL_EXP`, `GL_EXP2`: the density, then unused.
    pub a: u32,
    pub b: u32,
    /// The fog colour's RGB × 255.
    pub color: [u32; 3],
}

impl FogSetup {
    pub fn new(mode: GLenum, density: f32, start: f32, end: f32, color: [f32; 3]) -> FogSetup {
        let (a, b) = match mode {
            GL_LINEAR => (end, if end == start { 1.0 } else { 1.0 / (end - start) }),
            _ => (density, 0.0),
        };
        FogSetup {
            mode,
            a: a.to_bits(),
            b: b.to_bits(),
            color: color.map(|c| (c * 255.0).to_bits()),
        }
    }
}

/// Blending: `(source factor, destination factor, equation)` for the RGB
/// channels and for alpha, and the constant colour, packed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendSetup {
    pub rgb: (GLenum, GLenum, GLenum),
    pub alpha: (GLenum, GLenum, GLenum),
    pub constant: u32,
}

/// Fog and the alpha test of a chunk: from the span, the chunk's pixel
/// offsets, its colours and its valid lanes, the fogged colours and the
/// lanes that pass the alpha test.
pub type FrontFn = fn(&ColorParams, &Span, f32x8, u32x8, u32x8) -> (u32x8, u32x8);
/// The blended colours of source and destination colours.
pub type BlendFn = fn(&ColorParams, u32x8, u32x8) -> u32x8;

/// The alpha test and blending as chosen for the state.
#[derive(Clone, Copy)]
pub struct ColorOps {
    pub params: ColorParams,
    pub front: Option<FrontFn>,
    pub blend: Option<BlendFn>,
}

// The functions are a function of the parameters, so the parameters say
// whether two setups are the same.
impl PartialEq for ColorOps {
    fn eq(&self, other: &Self) -> bool {
        self.params == other.params
    }
}

impl Eq for ColorOps {}

impl fmt::Debug for ColorOps {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.params.fmt(f)
    }
}

impl ColorOps {
    /// The operations for `params`, `None` when there are none.
    pub fn new(params: ColorParams) -> Option<ColorOps> {
        if params.alpha_test.is_none() && params.blend.is_none() && params.fog.is_none() {
            return None;
        }
        let fog = params.fog.map_or(FOG_OFF, |f| match f.mode {
            GL_LINEAR => FOG_LINEAR,
            GL_EXP => FOG_EXP,
            _ => FOG_EXP2,
        });
        macro_rules! by_func {
            ($fog:expr) => {
                match params.alpha_test.map(|(func, _)| func) {
                    None => front::<$fog, NO_TEST> as FrontFn,
                    Some(GL_NEVER) => front::<$fog, GL_NEVER>,
                    Some(GL_LESS) => front::<$fog, GL_LESS>,
                    Some(GL_EQUAL) => front::<$fog, GL_EQUAL>,
                    Some(GL_LEQUAL) => front::<$fog, GL_LEQUAL>,
                    Some(GL_GREATER) => front::<$fog, GL_GREATER>,
                    Some(GL_NOTEQUAL) => front::<$fog, GL_NOTEQUAL>,
                    Some(GL_GEQUAL) => front::<$fog, GL_GEQUAL>,
                    Some(_) => front::<$fog, GL_ALWAYS>,
                }
            };
        }
        let front = (params.alpha_test.is_some() || params.fog.is_some()).then(|| match fog {
            FOG_OFF => by_func!(FOG_OFF),
            FOG_LINEAR => by_func!(FOG_LINEAR),
            FOG_EXP => by_func!(FOG_EXP),
            _ => by_func!(FOG_EXP2),
        });
        let blend = params.blend.map(|b| -> BlendFn {
            let over = (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD);
            let add = (GL_ONE, GL_ONE, GL_FUNC_ADD);
            if b.rgb == over && b.alpha == over {
                blend_over
            } else if b.rgb == add && b.alpha == add {
                blend_add
            } else {
                blend_general
            }
        });
        Some(ColorOps { params, front, blend })
    }
}

const FOG_OFF: u8 = 0;
const FOG_LINEAR: u8 = 1;
const FOG_EXP: u8 = 2;
const FOG_EXP2: u8 = 3;
/// No alpha test (no GL function has this value).
const NO_TEST: GLenum = 0;

/// Fog, then the alpha test.
fn front<const FOG: u8, const F: GLenum>(
    p: &ColorParams,
    s: &Span,
    lane: f32x8,
    c: u32x8,
    valid: u32x8,
) -> (u32x8, u32x8) {
    let c = if FOG != FOG_OFF { fog::<FOG>(p, s, lane, c) } else { c };
    if F == NO_TEST {
        return (c, valid);
    }
    (c, alpha_test::<F>(p, c, valid))
}

#[inline(always)]
fn fog<const FOG: u8>(p: &ColorParams, s: &Span, lane: f32x8, c: u32x8) -> u32x8 {
    let Some(fog) = p.fog else { return c };
    let at = |l: &Lerp| f32x8::splat(l.start) + f32x8::splat(l.step) * lane;
    let z = at(&s.fog) / at(&s.q);
    let (a, b) = (f32x8::splat(f32::from_bits(fog.a)), f32x8::splat(f32::from_bits(fog.b)));
    let f = match FOG {
        FOG_LINEAR => (a - z) * b,
        FOG_EXP => (-(a * z)).exp(),
        _ => {
            let d = a * z;
            (-(d * d)).exp()
        }
    };
    // A NaN factor (from an infinite coordinate) becomes 0: all fog colour.
    let f = f.fast_max(f32x8::ZERO).fast_min(f32x8::ONE);
    let nf = f32x8::ONE - f;
    let ch: i32x8 = cast(c);
    let mut out = ch & i32x8::splat(0xff00_0000u32 as i32);
    for (k, &fc) in fog.color.iter().enumerate() {
        let v: f32x8 = ((ch >> (8 * k as i32)) & i32x8::splat(0xff)).round_float();
        let mixed = (f * v + nf * f32x8::splat(f32::from_bits(fc)))
            .fast_max(f32x8::ZERO)
            .fast_min(f32x8::splat(255.0))
            .fast_round_int();
        out |= mixed << (8 * k as i32);
    }
    cast(out)
}

#[inline(always)]
fn alpha_test<const F: GLenum>(p: &ColorParams, c: u32x8, valid: u32x8) -> u32x8 {
    let a: i32x8 = cast(c >> 24);
    let r = i32x8::splat(p.alpha_test.map_or(0, |(_, r)| r) as i32);
    let pass: i32x8 = match F {
        GL_NEVER => i32x8::ZERO,
        GL_LESS => a.simd_lt(r),
        GL_EQUAL => a.simd_eq(r),
        GL_LEQUAL => a.simd_le(r),
        GL_GREATER => a.simd_gt(r),
        GL_NOTEQUAL => !a.simd_eq(r),
        GL_GEQUAL => a.simd_ge(r),
        _ => i32x8::splat(-1),
    };
    cast::<i32x8, u32x8>(pass) & valid
}

/// round(a·b / 255) for a, b in 0..=255, exactly, on 16-bit lanes (no
/// intermediate value exceeds 65407).
#[inline(always)]
fn mul_un8(a: u16x8, b: u16x8) -> u16x8 {
    let t = a * b + u16x8::splat(128);
    (t + (t >> 8)) >> 8
}

/// round(x·y / 255) for every byte of two vectors of packed RGBA8 colours.
#[inline(always)]
fn mul_bytes(x: u32x8, y: u32x8) -> u32x8 {
    let x: [u8x16; 2] = cast(x);
    let y: [u8x16; 2] = cast(y);
    let m = |a: u8x16, b: u8x16| -> u8x16 {
        let lo = mul_un8(u16x8::from_u8x16_low(a), u16x8::from_u8x16_low(b));
        let hi = mul_un8(u16x8::from_u8x16_high(a), u16x8::from_u8x16_high(b));
        u8x16::narrow_i16x8(cast(lo), cast(hi))
    };
    cast([m(x[0], y[0]), m(x[1], y[1])])
}

#[inline(always)]
fn bytes(c: u32x8) -> u8x32 {
    cast(c)
}

#[inline(always)]
fn packed(b: u8x32) -> u32x8 {
    cast(b)
}

/// Each colour's alpha in all four of its bytes.
#[inline(always)]
fn alpha_everywhere(c: u32x8) -> u32x8 {
    let a = c >> 24;
    a | a << 8 | a << 16 | a << 24
}

/// `GL_SRC_ALPHA`, `GL_ONE_MINUS_SRC_ALPHA`, `GL_FUNC_ADD`: the
/// transparency of course programs.
fn blend_over(_: &ColorParams, src: u32x8, dst: u32x8) -> u32x8 {
    let a = alpha_everywhere(src);
    packed(bytes(mul_bytes(src, a)).saturating_add(bytes(mul_bytes(dst, !a))))
}

/// `GL_ONE`, `GL_ONE`, `GL_FUNC_ADD`.
fn blend_add(_: &ColorParams, src: u32x8, dst: u32x8) -> u32x8 {
    packed(bytes(src).saturating_add(bytes(dst)))
}

/// The factor `f` for every channel, as packed bytes (1 − x is the byte's
/// complement); for `GL_SRC_ALPHA_SATURATE` alpha's factor is 1.
#[inline(always)]
fn factor(f: GLenum, s: u32x8, d: u32x8, k: u32x8) -> u32x8 {
    match f {
        GL_ZERO => u32x8::ZERO,
        GL_ONE => u32x8::splat(!0),
        GL_SRC_COLOR => s,
        GL_ONE_MINUS_SRC_COLOR => !s,
        GL_DST_COLOR => d,
        GL_ONE_MINUS_DST_COLOR => !d,
        GL_SRC_ALPHA => alpha_everywhere(s),
        GL_ONE_MINUS_SRC_ALPHA => !alpha_everywhere(s),
        GL_DST_ALPHA => alpha_everywhere(d),
        GL_ONE_MINUS_DST_ALPHA => !alpha_everywhere(d),
        GL_SRC_ALPHA_SATURATE => {
            let m = bytes(alpha_everywhere(s)).min(bytes(!alpha_everywhere(d)));
            packed(m) | u32x8::splat(0xff00_0000)
        }
        GL_CONSTANT_COLOR => k,
        GL_ONE_MINUS_CONSTANT_COLOR => !k,
        GL_CONSTANT_ALPHA => alpha_everywhere(k),
        _ => !alpha_everywhere(k),
    }
}

/// One equation on every channel.
#[inline(always)]
fn equation(eq: GLenum, s: u32x8, sf: u32x8, d: u32x8, df: u32x8) -> u32x8 {
    match eq {
        GL_MIN => packed(bytes(s).min(bytes(d))),
        GL_MAX => packed(bytes(s).max(bytes(d))),
        _ => {
            let (st, dt) = (bytes(mul_bytes(s, sf)), bytes(mul_bytes(d, df)));
            packed(match eq {
                GL_FUNC_SUBTRACT => st.saturating_sub(dt),
                GL_FUNC_REVERSE_SUBTRACT => dt.saturating_sub(st),
                _ => st.saturating_add(dt),
            })
        }
    }
}

/// Any factors and equations: each factor is selected once per chunk.
fn blend_general(p: &ColorParams, src: u32x8, dst: u32x8) -> u32x8 {
    let Some(b) = p.blend else { return src };
    let k = u32x8::splat(b.constant);
    let rgb = equation(
        b.rgb.2,
        src,
        factor(b.rgb.0, src, dst, k),
        dst,
        factor(b.rgb.1, src, dst, k),
    );
    if b.alpha == b.rgb {
        return rgb;
    }
    let alpha = equation(
        b.alpha.2,
        src,
        factor(b.alpha.0, src, dst, k),
        dst,
        factor(b.alpha.1, src, dst, k),
    );
    let a = u32x8::splat(0xff00_0000);
    (rgb & !a) | (alpha & a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(ops: &ColorOps, src: u32, dst: u32) -> u32 {
        (ops.blend.unwrap())(&ops.params, u32x8::splat(src), u32x8::splat(dst)).to_array()[0]
    }

    fn blend(rgb: (GLenum, GLenum, GLenum)) -> ColorOps {
        ColorOps::new(ColorParams {
            alpha_test: None,
            fog: None,
            blend: Some(BlendSetup {
                rgb,
                alpha: rgb,
                constant: 0x8040_2010,
            }),
        })
        .unwrap()
    }

    #[test]
    fn products_round_to_nearest_exactly() {
        for a in 0..=255u32 {
            for b in 0..=255u32 {
                let want = ((a * b) as f64 / 255.0).round() as u32;
                // Each byte of the vectors, with different neighbours.
                let x = u32x8::splat(a | (255 - a) << 8 | b << 16 | a << 24);
                let y = u32x8::splat(b | b << 8 | a << 16 | 7 << 24);
                let got = mul_bytes(x, y).to_array()[3];
                assert_eq!(got & 0xff, want, "{a}·{b}");
                assert_eq!(got >> 16 & 0xff, want, "{b}·{a}");
                let other = ((((255 - a) * b) as f64) / 255.0).round() as u32;
                assert_eq!(got >> 8 & 0xff, other, "{}·{b}", 255 - a);
                assert_eq!(got >> 24, ((a * 7) as f64 / 255.0).round() as u32);
            }
        }
    }

    #[test]
    fn the_special_cases_equal_the_general_function() {
        for rgb in [
            (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD),
            (GL_ONE, GL_ONE, GL_FUNC_ADD),
        ] {
            let ops = blend(rgb);
            for (s, d) in [
                (0x4cb2_b2b2u32, 0x1700_ff00u32),
                (0xffff_ffff, 0x8080_8080),
                (0x0102_0304, 0xfefd_fcfb),
            ] {
                let general = blend_general(&ops.params, u32x8::splat(s), u32x8::splat(d)).to_array()[0];
                assert_eq!(one(&ops, s, d), general, "{rgb:?} {s:x} {d:x}");
            }
        }
    }

    #[test]
    fn equations_and_factors() {
        // Source 0.7 with alpha 0.3 (bytes 178, 76) over opaque black:
        // 178·76/255 = 53.05, alpha 76·76/255 + 255·179/255 = 22.65 + 179.
        assert_eq!(
            one(
                &blend((GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD)),
                0x4cb2_b2b2,
                0xff00_0000
            ),
            0xca35_3535
        );
        assert_eq!(
            one(&blend((GL_ONE, GL_ONE, GL_FUNC_SUBTRACT)), 0x1010_1010, 0x2000_0020),
            0x0010_1000
        );
        assert_eq!(
            one(
                &blend((GL_ONE, GL_ONE, GL_FUNC_REVERSE_SUBTRACT)),
                0x1010_1010,
                0x2000_0020
            ),
            0x1000_0010
        );
        assert_eq!(
            one(&blend((GL_ZERO, GL_ZERO, GL_MIN)), 0x10ff_10ff, 0x2000_2000),
            0x1000_1000
        );
        assert_eq!(
            one(&blend((GL_ZERO, GL_ZERO, GL_MAX)), 0x10ff_10ff, 0x2000_2000),
            0x20ff_20ff
        );
        // The constant colour's channels are 0x10, 0x20, 0x40, 0x80.
        assert_eq!(
            one(&blend((GL_CONSTANT_COLOR, GL_ZERO, GL_FUNC_ADD)), 0xffff_ffff, 0),
            0x8040_2010
        );
        // Saturate: min(As, 1 − Ad) on RGB, 1 on alpha.
        assert_eq!(
            one(
                &blend((GL_SRC_ALPHA_SATURATE, GL_ZERO, GL_FUNC_ADD)),
                0x80ff_ffff,
                0xc000_0000
            ),
            0x803f_3f3f
        );
    }

    #[test]
    fn alpha_test_compares_bytes() {
        let ops = |func| {
            ColorOps::new(ColorParams {
                alpha_test: Some((func, 0x80)),
                blend: None,
                fog: None,
            })
            .unwrap()
        };
        let c = u32x8::from([0x7f00_0000, 0x8000_0000, 0x8100_0000, 0, 0xff00_0000, 0x8000_0000, 0, 0]);
        let valid = u32x8::from([!0, !0, !0, !0, !0, !0, 0, 0]);
        let lanes = |func| {
            let o = ops(func);
            let s = Span::default();
            (o.front.unwrap())(&o.params, &s, f32x8::ZERO, c, valid)
                .1
                .to_array()
                .map(|x| u8::from(x != 0))
        };
        assert_eq!(lanes(GL_LESS), [1, 0, 0, 1, 0, 0, 0, 0]);
        assert_eq!(lanes(GL_EQUAL), [0, 1, 0, 0, 0, 1, 0, 0]);
        assert_eq!(lanes(GL_GEQUAL), [0, 1, 1, 0, 1, 1, 0, 0]);
        assert_eq!(lanes(GL_NOTEQUAL), [1, 0, 1, 1, 1, 0, 0, 0]);
        assert_eq!(lanes(GL_NEVER), [0; 8]);
        assert_eq!(lanes(GL_ALWAYS), [1, 1, 1, 1, 1, 1, 0, 0]);
    }

    #[test]
    fn fog_mixes_rgb_by_the_factor_of_each_mode() {
        // Fog colour (1, 0.5, 0); fragments of colour (200, 100, 0, 7) at
        // eye depths 0, 5, 10, 20 (q = 1).
        let fogged = |mode, density| {
            let o = ColorOps::new(ColorParams {
                alpha_test: None,
                blend: None,
                fog: Some(FogSetup::new(mode, density, 0.0, 10.0, [1.0, 0.5, 0.0])),
            })
            .unwrap();
            let s = Span {
                q: Lerp { start: 1.0, step: 0.0 },
                fog: Lerp { start: 0.0, step: 5.0 },
                ..Span::default()
            };
            let lane = f32x8::from([0.0, 1.0, 2.0, 4.0, 0.0, 0.0, 0.0, 0.0]);
            let (c, valid) = (o.front.unwrap())(&o.params, &s, lane, u32x8::splat(0x0700_64c8), u32x8::splat(!0));
            assert_eq!(valid.to_array(), [!0; 8]);
            c.to_array()
        };
        let rgb = |r: u32, g: u32, b: u32| 0x0700_0000 | b << 16 | g << 8 | r;
        // Linear: f = (10 − z) / 10, clamped.
        let l = fogged(GL_LINEAR, 1.0);
        assert_eq!(
            &l[..4],
            &[rgb(200, 100, 0), rgb(228, 114, 0), rgb(255, 128, 0), rgb(255, 128, 0)]
        );
        // Exp: f = e^(−0.1·z): at z = 5, 0.6065·200 + 0.3935·255 = 221.65.
        let e = fogged(GL_EXP, 0.1);
        assert_eq!(e[0], rgb(200, 100, 0));
        assert_eq!(e[1], rgb(222, 111, 0));
        // Exp2: f = e^(−(0.1·z)²): at z = 10, 0.3679·200 + 0.6321·255 = 234.8.
        let e2 = fogged(GL_EXP2, 0.1);
        assert_eq!(e2[2], rgb(235, 117, 0));
    }
}
