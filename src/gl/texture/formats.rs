//! The precision of sized internal formats: the component sizes
//! `glGetTexLevelParameter` reports (those of the formats llvmpipe stores
//! each internal format in) and the quantisation of formats with fewer
//! than 8 bits a component, which changes what sampling returns.
//!
//! softgl stores every texel as RGBA bytes; a format with fewer bits is
//! rounded to them and expanded back by bit replication, as llvmpipe's
//! unpacking to 8 bits does. Formats with more than 8 bits are stored
//! with 8.

use std::sync::Arc;

use super::image::{BaseFormat, TexImage};
use crate::abi::gl::*;
use crate::abi::glext::{GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
use crate::abi::types::GLenum;

/// Bits of R, G, B, A, luminance, intensity and depth of `internal` (a
/// valid internal format of base format `base`), as llvmpipe reports them.
pub fn component_bits(internal: i32, base: BaseFormat) -> [i32; 7] {
    let e = GLenum::try_from(internal).unwrap_or(0);
    let rgba = |r, g, b, a| [r, g, b, a, 0, 0, 0];
    match e {
        GL_ALPHA12 | GL_ALPHA16 => [0, 0, 0, 16, 0, 0, 0],
        GL_LUMINANCE12 | GL_LUMINANCE16 => [0, 0, 0, 0, 16, 0, 0],
        GL_LUMINANCE4_ALPHA4 => [0, 0, 0, 4, 4, 0, 0],
        GL_LUMINANCE12_ALPHA4 | GL_LUMINANCE12_ALPHA12 | GL_LUMINANCE16_ALPHA16 => [0, 0, 0, 16, 16, 0, 0],
        GL_INTENSITY12 | GL_INTENSITY16 => [0, 0, 0, 0, 0, 16, 0],
        GL_R3_G3_B2 => rgba(3, 3, 2, 0),
        GL_RGB4 => rgba(4, 4, 4, 0),
        GL_RGB5 => rgba(5, 5, 5, 0),
        GL_RGB10 => rgba(10, 10, 10, 0),
        GL_RGB12 | GL_RGB16 => rgba(16, 16, 16, 0),
        GL_RGBA2 | GL_RGBA4 => rgba(4, 4, 4, 4),
        GL_RGB5_A1 => rgba(5, 5, 5, 1),
        GL_RGB10_A2 => rgba(10, 10, 10, 2),
        GL_RGBA12 | GL_RGBA16 => rgba(16, 16, 16, 16),
        GL_DEPTH_COMPONENT16 => [0, 0, 0, 0, 0, 0, 16],
        GL_DEPTH_COMPONENT32 => [0, 0, 0, 0, 0, 0, 32],
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 => [0, 0, 0, 0, 0, 0, 24],
        // Depth-stencil formats: 24 bits of depth (the stencil's 8 are
        // GL_TEXTURE_STENCIL_SIZE).
        super::image::GL_DEPTH24_STENCIL8 | crate::gl::pixels::format::GL_DEPTH_STENCIL => [0, 0, 0, 0, 0, 0, 24],
        // Every other format of a base is stored with 8 bits (ALPHA4,
        // LUMINANCE4, LUMINANCE6_ALPHA2, INTENSITY4 included).
        _ => match base {
            BaseFormat::Alpha => [0, 0, 0, 8, 0, 0, 0],
            BaseFormat::Luminance => [0, 0, 0, 0, 8, 0, 0],
            BaseFormat::LuminanceAlpha => [0, 0, 0, 8, 8, 0, 0],
            BaseFormat::Intensity => [0, 0, 0, 0, 0, 8, 0],
            BaseFormat::Rgb => rgba(8, 8, 8, 0),
            BaseFormat::Rgba => rgba(8, 8, 8, 8),
            BaseFormat::Depth => [0, 0, 0, 0, 0, 0, 24],
        },
    }
}

/// The bits each stored channel (R, G, B, A of the expanded texel) keeps,
/// when any keeps fewer than 8.
fn stored_bits(internal: i32, base: BaseFormat) -> Option<[u32; 4]> {
    let b = component_bits(internal, base).map(|v| v.clamp(0, 8) as u32);
    let bits = match base {
        BaseFormat::Rgb | BaseFormat::Rgba => [b[0], b[1], b[2], if base == BaseFormat::Rgba { b[3] } else { 8 }],
        BaseFormat::LuminanceAlpha => [b[4], b[4], b[4], b[3]],
        BaseFormat::Luminance => [b[4], b[4], b[4], 8],
        BaseFormat::Intensity => [b[5]; 4],
        BaseFormat::Alpha => [8, 8, 8, b[3]],
        BaseFormat::Depth => [8; 4],
    };
    bits.iter().any(|&n| n < 8).then_some(bits)
}

/// A byte rounded to `bits` and expanded back by repeating its bits.
fn requantize(v: u8, bits: u32) -> u8 {
    if bits >= 8 || bits == 0 {
        return v;
    }
    let max = (1u32 << bits) - 1;
    let q = (u32::from(v) * max + 127) / 255;
    // Bit replication: q's bits from the top, repeated until 8 are filled.
    let mut out = 0u32;
    let mut filled = 0;
    while filled < 8 {
        out = (out << bits) | q;
        filled += bits;
    }
    (out >> (filled - 8)) as u8
}

/// A depth texel: the depth as a 24-bit fraction in the first three bytes
/// (least significant first), 255 in the fourth. Depth textures keep 24
/// bits this way (the depth buffer's precision), not 8.
pub fn encode_depth(d: f64) -> [u8; 4] {
    let v = (d.clamp(0.0, 1.0) * f64::from(DEPTH_ONE)).round() as u32;
    let b = v.to_le_bytes();
    [b[0], b[1], b[2], 255]
}

/// A depth-stencil texel (EXT_packed_depth_stencil): the 24-bit depth in
/// depth-buffer units as [`encode_depth`] keeps it, the stencil index in
/// the fourth byte (which the sampler, reading depth, ignores).
pub fn encode_depth_stencil(depth_units: u32, stencil: u8) -> [u8; 4] {
    let b = depth_units.min(DEPTH_ONE).to_le_bytes();
    [b[0], b[1], b[2], stencil]
}

/// The depth (depth-buffer units) and stencil index of a texel made by
/// [`encode_depth_stencil`].
pub fn decode_depth_stencil(t: [u8; 4]) -> (u32, u8) {
    (u32::from_le_bytes([t[0], t[1], t[2], 0]), t[3])
}

/// The depth in [0, 1] of a texel made by [`encode_depth`].
pub fn decode_depth(t: [u8; 4]) -> f32 {
    (f64::from(u32::from_le_bytes([t[0], t[1], t[2], 0])) / f64::from(DEPTH_ONE)) as f32
}

/// A depth of 1 in a depth texel.
const DEPTH_ONE: u32 = (1 << 24) - 1;

/// Rounds the texels of `img` to the precision of its internal format.
pub fn quantize(img: &mut TexImage) {
    let Some(bits) = stored_bits(img.internal_format, img.base) else {
        return;
    };
    for t in Arc::make_mut(&mut img.texels).iter_mut() {
        for (c, &b) in t.iter_mut().zip(&bits) {
            *c = requantize(*c, b);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn few_bits_round_and_replicate() {
        assert_eq!(requantize(255, 4), 255);
        assert_eq!(requantize(0x80, 4), 0x88);
        assert_eq!(requantize(100, 4), 102);
        assert_eq!(requantize(100, 1), 0);
        assert_eq!(requantize(128, 1), 255);
        // 5 bits: q = 16 → 1000 0|100.
        assert_eq!(requantize(132, 5), 132);
        assert_eq!(requantize(200, 3), 182);
        for v in 0..=255u8 {
            for b in 1..8 {
                let q = requantize(v, b);
                assert_eq!(requantize(q, b), q, "{v} at {b} bits");
            }
        }
    }

    #[test]
    fn depth_texels_keep_24_bits() {
        for d in [0.0, 0.25, 0.3, 0.123456, 1.0] {
            assert!((f64::from(decode_depth(encode_depth(d))) - d).abs() < 1e-7, "{d}");
        }
        assert_eq!(encode_depth(2.0), [255, 255, 255, 255]);
    }

    #[test]
    fn sizes_are_llvmpipe_s() {
        assert_eq!(component_bits(GL_RGBA4 as i32, BaseFormat::Rgba)[..4], [4, 4, 4, 4]);
        assert_eq!(component_bits(GL_LUMINANCE4 as i32, BaseFormat::Luminance)[4], 8);
        assert_eq!(component_bits(GL_RGB10_A2 as i32, BaseFormat::Rgba)[3], 2);
        assert_eq!(stored_bits(GL_RGB10_A2 as i32, BaseFormat::Rgba), Some([8, 8, 8, 2]));
        assert_eq!(stored_bits(GL_RGBA8 as i32, BaseFormat::Rgba), None);
    }
}
