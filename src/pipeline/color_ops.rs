//! The alpha test (OpenGL 1.5 §4.1.4) and blending (§4.1.8), eight
//! fragments at a time, on packed RGBA8 colours.
//!
//! [`ColorOps::new`] picks, once per state change, the function that tests
//! alpha (one per comparison) and the function that blends (specialised for
//! the common `GL_SRC_ALPHA`, `GL_ONE_MINUS_SRC_ALPHA` and additive
//! `GL_ONE`, `GL_ONE` cases, and a general one that selects each factor
//! once per chunk of eight pixels). The span functions call them only when
//! [`super::fragment::FragmentSetup::ops`] is set, so a context without
//! alpha test or blending never reads its colour buffer.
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
use wide::{i32x8, u32x8};

use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// The state the functions read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorParams {
    /// The alpha test: its function and its reference value as a byte
    /// (compared with the fragment's alpha byte).
    pub alpha_test: Option<(GLenum, u32)>,
    pub blend: Option<BlendSetup>,
}

/// Blending: `(source factor, destination factor, equation)` for the RGB
/// channels and for alpha, and the constant colour, packed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendSetup {
    pub rgb: (GLenum, GLenum, GLenum),
    pub alpha: (GLenum, GLenum, GLenum),
    pub constant: u32,
}

/// The lanes of `valid` whose fragments pass the alpha test.
pub type AlphaFn = fn(&ColorParams, u32x8, u32x8) -> u32x8;
/// The blended colours of source and destination colours.
pub type BlendFn = fn(&ColorParams, u32x8, u32x8) -> u32x8;

/// The alpha test and blending as chosen for the state.
#[derive(Clone, Copy)]
pub struct ColorOps {
    pub params: ColorParams,
    pub alpha: Option<AlphaFn>,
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
        if params.alpha_test.is_none() && params.blend.is_none() {
            return None;
        }
        let alpha = params.alpha_test.map(|(func, _)| -> AlphaFn {
            match func {
                GL_NEVER => alpha_test::<GL_NEVER>,
                GL_LESS => alpha_test::<GL_LESS>,
                GL_EQUAL => alpha_test::<GL_EQUAL>,
                GL_LEQUAL => alpha_test::<GL_LEQUAL>,
                GL_GREATER => alpha_test::<GL_GREATER>,
                GL_NOTEQUAL => alpha_test::<GL_NOTEQUAL>,
                GL_GEQUAL => alpha_test::<GL_GEQUAL>,
                _ => alpha_test::<GL_ALWAYS>,
            }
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
        Some(ColorOps { params, alpha, blend })
    }
}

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

/// round(a·b / 255) for a, b in 0..=255, exactly.
#[inline(always)]
fn mul_un8(a: i32x8, b: i32x8) -> i32x8 {
    let t = a * b + i32x8::splat(128);
    (t + (t >> 8)) >> 8
}

#[inline(always)]
fn channels(c: u32x8) -> [i32x8; 4] {
    let c: i32x8 = cast(c);
    let m = i32x8::splat(0xff);
    [
        c & m,
        (c >> 8) & m,
        (c >> 16) & m,
        cast::<u32x8, i32x8>(cast::<i32x8, u32x8>(c) >> 24),
    ]
}

#[inline(always)]
fn pack(ch: [i32x8; 4]) -> u32x8 {
    cast(ch[0] | ch[1] << 8 | ch[2] << 16 | ch[3] << 24)
}

/// `GL_SRC_ALPHA`, `GL_ONE_MINUS_SRC_ALPHA`, `GL_FUNC_ADD`: the
/// transparency of course programs.
fn blend_over(_: &ColorParams, src: u32x8, dst: u32x8) -> u32x8 {
    let (s, d) = (channels(src), channels(dst));
    let a = s[3];
    let na = i32x8::splat(255) - a;
    let max = i32x8::splat(255);
    pack(std::array::from_fn(|c| (mul_un8(s[c], a) + mul_un8(d[c], na)).min(max)))
}

/// `GL_ONE`, `GL_ONE`, `GL_FUNC_ADD`.
fn blend_add(_: &ColorParams, src: u32x8, dst: u32x8) -> u32x8 {
    let (s, d) = (channels(src), channels(dst));
    let max = i32x8::splat(255);
    pack(std::array::from_fn(|c| (s[c] + d[c]).min(max)))
}

/// The factor `f` for channel `c` (3 is alpha).
#[inline(always)]
fn factor(f: GLenum, c: usize, s: &[i32x8; 4], d: &[i32x8; 4], k: &[i32x8; 4]) -> i32x8 {
    let one = i32x8::splat(255);
    match f {
        GL_ZERO => i32x8::ZERO,
        GL_ONE => one,
        GL_SRC_COLOR => s[c],
        GL_ONE_MINUS_SRC_COLOR => one - s[c],
        GL_DST_COLOR => d[c],
        GL_ONE_MINUS_DST_COLOR => one - d[c],
        GL_SRC_ALPHA => s[3],
        GL_ONE_MINUS_SRC_ALPHA => one - s[3],
        GL_DST_ALPHA => d[3],
        GL_ONE_MINUS_DST_ALPHA => one - d[3],
        GL_SRC_ALPHA_SATURATE if c < 3 => s[3].min(one - d[3]),
        GL_SRC_ALPHA_SATURATE => one,
        GL_CONSTANT_COLOR => k[c],
        GL_ONE_MINUS_CONSTANT_COLOR => one - k[c],
        GL_CONSTANT_ALPHA => k[3],
        _ => one - k[3],
    }
}

/// Any factors and equations: each factor is selected once per chunk.
fn blend_general(p: &ColorParams, src: u32x8, dst: u32x8) -> u32x8 {
    let Some(b) = p.blend else { return src };
    let (s, d) = (channels(src), channels(dst));
    let k = channels(u32x8::splat(b.constant));
    let max = i32x8::splat(255);
    pack(std::array::from_fn(|c| {
        let (sf, df, eq) = if c < 3 { b.rgb } else { b.alpha };
        match eq {
            GL_MIN => s[c].min(d[c]),
            GL_MAX => s[c].max(d[c]),
            _ => {
                let st = mul_un8(s[c], factor(sf, c, &s, &d, &k));
                let dt = mul_un8(d[c], factor(df, c, &s, &d, &k));
                match eq {
                    GL_FUNC_SUBTRACT => (st - dt).max(i32x8::ZERO),
                    GL_FUNC_REVERSE_SUBTRACT => (dt - st).max(i32x8::ZERO),
                    _ => (st + dt).min(max),
                }
            }
        }
    }))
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
        for a in 0..=255i32 {
            for b in 0..=255i32 {
                let want = ((a * b) as f64 / 255.0).round() as i32;
                let got = mul_un8(i32x8::splat(a), i32x8::splat(b)).to_array()[0];
                assert_eq!(got, want, "{a}·{b}");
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
            })
            .unwrap()
        };
        let c = u32x8::from([0x7f00_0000, 0x8000_0000, 0x8100_0000, 0, 0xff00_0000, 0x8000_0000, 0, 0]);
        let valid = u32x8::from([!0, !0, !0, !0, !0, !0, 0, 0]);
        let lanes = |func| {
            let o = ops(func);
            (o.alpha.unwrap())(&o.params, c, valid)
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
}
