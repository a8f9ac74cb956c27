//! Per-fragment operations (OpenGL 1.5 §4.1): the depth test and depth
//! write, the colour mask, and the write into the draw buffer(s).
//!
//! The rasterizer hands over spans (one row, a run of pixels, with the
//! start value and per-pixel step of each interpolant). The span function is
//! chosen once per primitive from the state ([`select_span_fn`]): it is
//! specialised at compile time for the shading and depth modes, so the
//! per-pixel loop has no state tests and no dynamic dispatch.

use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::DEPTH_MAX;

/// The depth test as the state configures it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthTest {
    /// One of the eight `GL_NEVER` … `GL_ALWAYS`.
    pub func: GLenum,
    pub write: bool,
}

/// Which colour buffers are drawn into.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawTargets {
    None,
    Front,
    Back,
    FrontAndBack,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FragmentSetup {
    /// `None` when the test is disabled or there is no depth buffer: then
    /// depth is neither read nor written.
    pub depth: Option<DepthTest>,
    /// Bits of the packed RGBA colour that may change (`glColorMask`).
    pub color_mask: u32,
    pub targets: DrawTargets,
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
    /// Window depth in depth-buffer units, plus ½ (so truncation rounds).
    pub z: Lerp,
    /// 1/w, for perspective-correct colours.
    pub q: Lerp,
    /// RGBA × 255 (divided by w when perspective-correct).
    pub color: [Lerp; 4],
    /// Secondary RGB × 255, likewise.
    pub secondary: [Lerp; 3],
    /// The packed colour of a flat-shaded primitive.
    pub flat: u32,
}

/// How a span's colour is produced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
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
    pub depth: &'a mut [u32],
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

#[inline(always)]
fn depth_passes(func: GLenum, z: i32, stored: i32) -> bool {
    match func {
        GL_NEVER => false,
        GL_LESS => z < stored,
        GL_EQUAL => z == stored,
        GL_LEQUAL => z <= stored,
        GL_GREATER => z > stored,
        GL_NOTEQUAL => z != stored,
        GL_GEQUAL => z >= stored,
        _ => true, // GL_ALWAYS
    }
}

const SMOOTH: u8 = 1;
const PERSPECTIVE: u8 = 2;
const SECONDARY: u8 = 4;

const DEPTH_OFF: u8 = 0;
const DEPTH_LESS: u8 = 1;
const DEPTH_LEQUAL: u8 = 2;
const DEPTH_OTHER: u8 = 3;

/// Pixels shaded together: the loops over a chunk's lanes have no branches,
/// so the compiler turns them into vector code.
const LANES: usize = 8;

/// Shades lanes `0..LANES` of the chunk starting `i0` pixels into the span.
#[inline(always)]
fn shade_chunk<const SHADE: u8>(s: &Span, i0: f32) -> [u32; LANES] {
    if SHADE & SMOOTH == 0 {
        return [s.flat; LANES];
    }
    let lane: [f32; LANES] = std::array::from_fn(|k| i0 + k as f32);
    let inv_q: [f32; LANES] = std::array::from_fn(|k| {
        if SHADE & PERSPECTIVE != 0 {
            1.0 / s.q.at(lane[k])
        } else {
            1.0
        }
    });
    let mut out = [0u32; LANES];
    for c in 0..4 {
        let l = s.color[c];
        for k in 0..LANES {
            let mut v = l.at(lane[k]) * inv_q[k];
            if SHADE & SECONDARY != 0 && c < 3 {
                v += s.secondary[c].at(lane[k]) * inv_q[k];
            }
            out[k] |= to_byte(v) << (8 * c);
        }
    }
    out
}

/// The depth test of a chunk: which lanes pass, with their depth values
/// written back when the test writes depth.
#[inline(always)]
fn depth_chunk<const DEPTH: u8, const ZWRITE: bool>(
    s: &Span,
    i0: f32,
    func: GLenum,
    depth: &mut [u32; LANES],
) -> [bool; LANES] {
    if DEPTH == DEPTH_OFF {
        return [true; LANES];
    }
    let zmax = DEPTH_MAX as f32;
    let mut pass = [false; LANES];
    for k in 0..LANES {
        // Depth values are below 2^24, so signed comparisons are exact.
        let z = s.z.at(i0 + k as f32).clamp(0.0, zmax) as i32;
        let stored = depth[k] as i32;
        pass[k] = match DEPTH {
            DEPTH_LESS => z < stored,
            DEPTH_LEQUAL => z <= stored,
            _ => depth_passes(func, z, stored),
        };
        if ZWRITE {
            depth[k] = if pass[k] { z as u32 } else { depth[k] };
        }
    }
    pass
}

fn span<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool>(t: &mut Targets<'_>, f: &FragmentSetup, s: &Span) {
    let start = (s.y - t.y0) * t.width + s.x0;
    let n = s.x1 - s.x0;
    let mask = f.color_mask;
    let func = f.depth.map_or(GL_ALWAYS, |d| d.func);
    let color = &mut t.color[start..start + n];
    let mut color2 = t.color2.as_deref_mut().map(|c| &mut c[start..start + n]);
    let depth: &mut [u32] = if DEPTH != DEPTH_OFF {
        &mut t.depth[start..start + n]
    } else {
        &mut []
    };
    let mut i = 0;
    while i < n {
        let m = (n - i).min(LANES);
        let i0 = i as f32;
        let mut z = [0u32; LANES];
        if DEPTH != DEPTH_OFF {
            z[..m].copy_from_slice(&depth[i..i + m]);
        }
        let pass = depth_chunk::<DEPTH, ZWRITE>(s, i0, func, &mut z);
        if DEPTH != DEPTH_OFF {
            if ZWRITE {
                depth[i..i + m].copy_from_slice(&z[..m]);
            }
            if !pass[..m].iter().any(|&p| p) {
                i += LANES;
                continue;
            }
        }
        if mask != 0 {
            let c = shade_chunk::<SHADE>(s, i0);
            for k in 0..m {
                let dst = &mut color[i + k];
                let v = (*dst & !mask) | (c[k] & mask);
                *dst = if pass[k] { v } else { *dst };
            }
            if let Some(c2) = color2.as_deref_mut() {
                for k in 0..m {
                    let dst = &mut c2[i + k];
                    let v = (*dst & !mask) | (c[k] & mask);
                    *dst = if pass[k] { v } else { *dst };
                }
            }
        }
        i += LANES;
    }
}

/// The span function for a primitive's shading under the fragment state.
pub fn select_span_fn(f: &FragmentSetup, shading: Shading, secondary: bool) -> SpanFn {
    let shade = match shading {
        Shading::Flat => 0,
        Shading::Linear => SMOOTH,
        Shading::Perspective => SMOOTH | PERSPECTIVE,
    } | if secondary && shading != Shading::Flat {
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
        ($shade:expr) => {
            match (depth, write) {
                (DEPTH_OFF, _) => span::<{ $shade }, DEPTH_OFF, false>,
                (DEPTH_LESS, true) => span::<{ $shade }, DEPTH_LESS, true>,
                (DEPTH_LESS, false) => span::<{ $shade }, DEPTH_LESS, false>,
                (DEPTH_LEQUAL, true) => span::<{ $shade }, DEPTH_LEQUAL, true>,
                (DEPTH_LEQUAL, false) => span::<{ $shade }, DEPTH_LEQUAL, false>,
                (_, true) => span::<{ $shade }, DEPTH_OTHER, true>,
                (_, false) => span::<{ $shade }, DEPTH_OTHER, false>,
            }
        };
    }
    match shade {
        0 => by_depth!(0),
        SMOOTH => by_depth!(SMOOTH),
        x if x == SMOOTH | SECONDARY => by_depth!(SMOOTH | SECONDARY),
        x if x == SMOOTH | PERSPECTIVE => by_depth!(SMOOTH | PERSPECTIVE),
        _ => by_depth!(SMOOTH | PERSPECTIVE | SECONDARY),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    fn run(f: FragmentSetup, shading: Shading, span_: Span, color: &mut [u32], depth: &mut [u32]) {
        let mut t = Targets {
            width: color.len(),
            y0: 0,
            color,
            color2: None,
            depth,
        };
        select_span_fn(&f, shading, false)(&mut t, &f, &span_);
    }

    #[test]
    fn depth_less_keeps_nearer_fragments_and_writes_depth() {
        let f = FragmentSetup {
            depth: Some(DepthTest {
                func: GL_LESS,
                write: true,
            }),
            color_mask: !0,
            targets: DrawTargets::Front,
        };
        let mut color = [0u32; 4];
        let mut depth = [100, 100, 0, 100];
        let s = Span {
            y: 0,
            x0: 0,
            x1: 4,
            z: Lerp { start: 50.5, step: 0.0 },
            flat: 7,
            ..Span::default()
        };
        run(f, Shading::Flat, s, &mut color, &mut depth);
        assert_eq!(color, [7, 7, 0, 7]);
        assert_eq!(depth, [50, 50, 0, 50]);
    }

    #[test]
    fn color_mask_and_no_depth_write() {
        let f = FragmentSetup {
            depth: Some(DepthTest {
                func: GL_ALWAYS,
                write: false,
            }),
            color_mask: 0x0000_00ff,
            targets: DrawTargets::Front,
        };
        let mut color = [0x1122_3344u32];
        let mut depth = [9];
        let s = Span {
            y: 0,
            x0: 0,
            x1: 1,
            flat: 0xaabb_ccdd,
            ..Span::default()
        };
        run(f, Shading::Flat, s, &mut color, &mut depth);
        assert_eq!(color, [0x1122_33dd]);
        assert_eq!(depth, [9]);
    }
}
