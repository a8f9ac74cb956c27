//! Packing (OpenGL 1.5 §4.3.2, "Final conversion" and "Placement in client
//! memory"): rows of colours (in [0, 1]), depths or indices into client
//! memory in any format and type.

use super::client::ClientImage;
use super::format::{Component, Storage};
use crate::abi::gl::*;
use crate::framebuffer::DEPTH_MAX;

/// Where the colours being packed came from, which decides how they widen
/// to fields of more than 8 bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorSource {
    /// 8-bit values (the colour buffer, texels) with no pixel transfer in
    /// between: a field of more bits repeats the byte's bits, and 8-bit
    /// fields take the byte itself, as Mesa packs them.
    Bytes,
    /// Computed values: every field is rounded from the value.
    Float,
}

/// A byte as a `bits`-bit field: rounded to nearest for fewer bits, the
/// bits repeated for more (so 255 stays all ones).
fn widen_byte(b: u8, bits: u32) -> u32 {
    let b = u32::from(b);
    if bits <= 8 {
        let max = (1u32 << bits) - 1;
        (b * max + 127) / 255
    } else {
        (b << (bits - 8)) | (b >> (16 - bits))
    }
}

impl ClientImage {
    /// Writes one element holding `unit` (a value in [0, 1]) at `at`, as
    /// the type's integer (2^b − 1 for unsigned, 2^(b−1) − 1 for signed
    /// types, rounded) or float.
    fn write_unit(&self, out: &mut [u8], at: usize, unit: f64) {
        let n = self.element;
        let word = match self.format.ty {
            GL_UNSIGNED_BYTE => (unit * 255.0).round() as u8 as u32,
            GL_BYTE => (unit * 127.0).round() as i8 as u8 as u32,
            GL_UNSIGNED_SHORT => (unit * 65535.0).round() as u16 as u32,
            GL_SHORT => (unit * 32767.0).round() as i16 as u16 as u32,
            GL_UNSIGNED_INT => (unit * 4294967295.0).round() as u32,
            GL_INT => (unit * 2147483647.0).round() as i32 as u32,
            _ => (unit as f32).to_bits(),
        };
        self.write_word(out, at, n, word);
    }

    /// Packs `rgba` (clamped to [0, 1]) into row `row` from column `first`
    /// on.
    pub fn pack_colors(&self, row: usize, first: usize, rgba: &[[f32; 4]], source: ColorSource, out: &mut [u8]) {
        let comps = self.format.components;
        for (col, c) in (first..self.width).zip(rgba) {
            let bytes = c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8);
            let unit = |i: usize| match source {
                ColorSource::Bytes => f64::from(bytes[i]) / 255.0,
                ColorSource::Float => f64::from(c[i].clamp(0.0, 1.0)),
            };
            let value = |comp: &Component| match comp {
                Component::R => unit(0),
                Component::G => unit(1),
                Component::B => unit(2),
                Component::L => (unit(0) + unit(1) + unit(2)).min(1.0),
                _ => unit(3),
            };
            let channel = |comp: &Component| match comp {
                Component::R => 0,
                Component::G => 1,
                Component::B => 2,
                _ => 3,
            };
            let at = self.at(col, row);
            match self.format.storage {
                Storage::Packed(p) => {
                    let mut word = 0u32;
                    let mut shift = 8 * p.bytes as u32;
                    for (i, &w) in p.widths.iter().enumerate() {
                        shift -= w;
                        let comp = &comps[p.component_of_field(i)];
                        let field = match source {
                            ColorSource::Bytes => widen_byte(bytes[channel(comp)], w),
                            ColorSource::Float => (value(comp) * f64::from((1u32 << w) - 1)).round() as u32,
                        };
                        word |= field << shift;
                    }
                    self.write_word(out, at, p.bytes, word);
                }
                Storage::Elements { .. } => {
                    for (k, comp) in comps.iter().enumerate() {
                        let o = at + k * self.element;
                        if self.format.ty == GL_UNSIGNED_BYTE && source == ColorSource::Bytes && *comp != Component::L {
                            if let Some(b) = out.get_mut(o) {
                                *b = bytes[channel(comp)];
                            }
                        } else {
                            self.write_unit(out, o, value(comp));
                        }
                    }
                }
                Storage::Bitmap => {}
            }
        }
    }

    /// Packs depths (in [0, 1]) into row `row` from column `first` on;
    /// `scaled`: the depths went through `GL_DEPTH_SCALE`/`BIAS` (in
    /// single precision) rather than straight from the buffer.
    ///
    /// Table 4.7 gives no rounding; softgl converts as llvmpipe does. The
    /// depth is taken as a single-precision float and truncated for
    /// `GL_UNSIGNED_BYTE`, and for the signed types with ((2^b − 1)·f − 1)/2;
    /// `GL_UNSIGNED_SHORT` takes the top 16 of the 24-bit depth's bits;
    /// `GL_UNSIGNED_INT` the 24 bits repeated from the buffer, f·(2^32 − 1)
    /// truncated after scale and bias; `GL_FLOAT` the value.
    pub fn pack_depths(&self, row: usize, first: usize, depths: &[f64], scaled: bool, out: &mut [u8]) {
        for (col, &d) in (first..self.width).zip(depths) {
            let d = d.clamp(0.0, 1.0);
            let f = d as f32;
            let at = self.at(col, row);
            let word = match self.format.ty {
                GL_UNSIGNED_BYTE => (f * 255.0) as u8 as u32,
                GL_BYTE => ((((255.0 * f) as i32) - 1) / 2) as u8 as u32,
                GL_UNSIGNED_SHORT => ((d * f64::from(DEPTH_MAX)).round() as u32) >> 8,
                GL_SHORT => ((((65535.0 * f) as i32) - 1) / 2) as u16 as u32,
                GL_UNSIGNED_INT if scaled => (f64::from(f) * 4294967295.0) as u32,
                GL_INT => (2147483647.0 * f64::from(f)) as i32 as u32,
                _ => {
                    self.write_unit(out, at, d);
                    continue;
                }
            };
            self.write_word(out, at, self.element, word);
        }
    }

    /// Packs `GL_DEPTH_STENCIL` groups (`GL_UNSIGNED_INT_24_8`) into row
    /// `row` from column `first` on: each 24-bit depth (depth-buffer
    /// units) over the low 8 bits of its stencil index.
    pub fn pack_depth_stencil(&self, row: usize, first: usize, depths: &[u32], stencil: &[i64], out: &mut [u8]) {
        for ((col, &d), &s) in (first..self.width).zip(depths).zip(stencil) {
            let word = (d.min(DEPTH_MAX) << 8) | (s & 0xff) as u32;
            self.write_word(out, self.at(col, row), 4, word);
        }
    }

    /// Packs colour or stencil indices into row `row` from column `first`
    /// on: integer types take the value masked as table 4.6 says (the bits
    /// of the type, less the sign bit for signed types), floats the value,
    /// `GL_BITMAP` its lowest bit.
    pub fn pack_indices(&self, row: usize, first: usize, indices: &[i64], out: &mut [u8]) {
        for (col, &v) in (first..self.width).zip(indices) {
            if self.format.storage == Storage::Bitmap {
                let (at, shift) = self.bit_at(col, row);
                if let Some(b) = out.get_mut(at) {
                    *b = (*b & !(1 << shift)) | (((v & 1) as u8) << shift);
                }
                continue;
            }
            let word = match self.format.ty {
                GL_FLOAT => (v as f32).to_bits(),
                GL_BYTE => (v & 0x7f) as u32,
                GL_SHORT => (v & 0x7fff) as u32,
                GL_INT => (v & 0x7fff_ffff) as u32,
                _ => v as u32,
            };
            self.write_word(out, self.at(col, row), self.element, word);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::pixels::PixelLayout;

    fn pack(format: u32, ty: u32, c: [f32; 4], source: ColorSource) -> Vec<u8> {
        let img = ClientImage::new(1, 1, format, ty, &PixelLayout::default()).unwrap();
        let mut out = vec![0u8; img.total];
        img.pack_colors(0, 0, &[c], source, &mut out);
        out
    }

    #[test]
    fn wide_fields_repeat_bytes_but_round_floats() {
        let c = [128.0 / 255.0, 0.0, 0.0, 1.0];
        let bytes = pack(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, c, ColorSource::Bytes);
        let word = u32::from_ne_bytes(bytes.try_into().unwrap());
        assert_eq!(word >> 22, (128 << 2) | (128 >> 6));
        let floats = pack(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, c, ColorSource::Float);
        let word = u32::from_ne_bytes(floats.try_into().unwrap());
        assert_eq!(word >> 22, (128.0f64 / 255.0 * 1023.0).round() as u32);
        assert_eq!(word & 3, 3);
    }

    #[test]
    fn luminance_is_the_clamped_sum_and_indices_keep_low_bits() {
        let l = pack(GL_LUMINANCE, GL_UNSIGNED_BYTE, [0.5, 0.5, 0.2, 1.0], ColorSource::Bytes);
        assert_eq!(l, vec![255]);
        let img = ClientImage::new(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &PixelLayout::default()).unwrap();
        let mut out = vec![0u8; img.total];
        img.pack_indices(0, 0, &[258, 7], &mut out);
        assert_eq!(out, vec![2, 7]);
        // Signed types drop the sign bit too (table 4.6).
        let img = ClientImage::new(2, 1, GL_STENCIL_INDEX, GL_BYTE, &PixelLayout::default()).unwrap();
        let mut out = vec![0u8; img.total];
        img.pack_indices(0, 0, &[200, -2], &mut out);
        assert_eq!(out, vec![72, 126]);
        let img = ClientImage::new(3, 1, GL_STENCIL_INDEX, GL_BITMAP, &PixelLayout::default()).unwrap();
        let mut out = vec![0xffu8; img.total];
        img.pack_indices(0, 0, &[1, 0, 1], &mut out);
        assert_eq!(out, vec![0b1011_1111]);
    }
}
