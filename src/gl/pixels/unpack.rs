//! Unpacking (OpenGL 1.5 §3.6.4): client memory to rows of values, up to
//! the "final expansion to RGBA" — colours as RGBA floats (integer types
//! normalised, floats as they are, nothing clamped yet: pixel transfer
//! comes next), depths as floats, colour and stencil indices as integers.

use super::client::ClientImage;
use super::format::{Component, Storage};
use crate::abi::gl::*;

impl ClientImage {
    /// Element `k` of the group at `at` as a number: normalised to [0, 1]
    /// (signed types by the spec's (2c + 1)/(2^b − 1)) when `normalize`,
    /// else the integer it holds.
    fn element(&self, data: &[u8], at: usize, normalize: bool) -> f64 {
        let n = self.element;
        let w = self.read_word(data, at, n);
        let v = match self.format.ty {
            GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT => {
                let max = if n == 4 {
                    4294967295.0
                } else {
                    f64::from((1u32 << (8 * n)) - 1)
                };
                if normalize { f64::from(w) / max } else { f64::from(w) }
            }
            GL_BYTE | GL_SHORT | GL_INT => {
                let c = match n {
                    1 => f64::from(w as u8 as i8),
                    2 => f64::from(w as u16 as i16),
                    _ => f64::from(w as i32),
                };
                let max = if n == 4 {
                    4294967295.0
                } else {
                    f64::from((1u32 << (8 * n)) - 1)
                };
                if normalize { (2.0 * c + 1.0) / max } else { c }
            }
            _ => f64::from(f32::from_bits(w)),
        };
        if v.is_nan() { 0.0 } else { v }
    }

    /// The raw component values of group (`col`, `row`), in the format's
    /// order; normalised as [`Self::element`] says.
    fn group(&self, data: &[u8], col: usize, row: usize, normalize: bool) -> [f64; 4] {
        let mut values = [0.0; 4];
        match self.format.storage {
            Storage::Packed(p) => {
                let word = self.read_word(data, self.at(col, row), p.bytes);
                let mut shift = 8 * p.bytes as u32;
                for (i, &w) in p.widths.iter().enumerate() {
                    shift -= w;
                    let max = (1u32 << w) - 1;
                    let field = f64::from((word >> shift) & max);
                    values[p.component_of_field(i)] = if normalize { field / f64::from(max) } else { field };
                }
            }
            Storage::Bitmap => {
                let (at, shift) = self.bit_at(col, row);
                values[0] = f64::from(data.get(at).map_or(0, |b| b >> shift & 1));
            }
            Storage::Elements { .. } => {
                let at = self.at(col, row);
                for (k, v) in values.iter_mut().enumerate().take(self.format.components.len()) {
                    *v = self.element(data, at + k * self.element, normalize);
                }
            }
        }
        values
    }

    /// Row `row` of a colour image as RGBA: luminance becomes R = G = B,
    /// missing colour components 0 and a missing alpha 1 (§3.6.4, the
    /// conversion to RGB and the final expansion to RGBA).
    pub fn unpack_colors(&self, data: &[u8], row: usize, out: &mut Vec<[f32; 4]>) {
        out.clear();
        for col in 0..self.width {
            let v = self.group(data, col, row, true);
            let mut rgba = [0.0, 0.0, 0.0, 1.0];
            for (k, c) in self.format.components.iter().enumerate() {
                let x = v[k] as f32;
                match c {
                    Component::L => rgba[..3].fill(x),
                    Component::R => rgba[0] = x,
                    Component::G => rgba[1] = x,
                    Component::B => rgba[2] = x,
                    Component::A => rgba[3] = x,
                    Component::Index | Component::Stencil | Component::Depth => rgba[0] = x,
                }
            }
            out.push(rgba);
        }
    }

    /// Row `row` of a depth image, normalised (unclamped for `GL_FLOAT`).
    pub fn unpack_depths(&self, data: &[u8], row: usize, out: &mut Vec<f32>) {
        out.clear();
        out.extend((0..self.width).map(|col| self.group(data, col, row, true)[0] as f32));
    }

    /// Row `row` of a `GL_DEPTH_STENCIL` image (`GL_UNSIGNED_INT_24_8`):
    /// each group's 24-bit depth, in depth-buffer units (exact), and its
    /// stencil index.
    pub fn unpack_depth_stencil(&self, data: &[u8], row: usize, depths: &mut Vec<u32>, stencil: &mut Vec<i64>) {
        depths.clear();
        stencil.clear();
        for col in 0..self.width {
            let word = self.read_word(data, self.at(col, row), 4);
            depths.push(word >> 8);
            stencil.push(i64::from(word & 0xff));
        }
    }

    /// Row `row` of a colour-index or stencil image: integers (floats
    /// truncated toward zero, as Mesa converts them).
    pub fn unpack_indices(&self, data: &[u8], row: usize, out: &mut Vec<i64>) {
        out.clear();
        out.extend((0..self.width).map(|col| {
            let v = self.group(data, col, row, false)[0];
            v.clamp(i64::MIN as f64, i64::MAX as f64) as i64
        }));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::pixels::PixelLayout;

    fn colors(format: u32, ty: u32, data: &[u8]) -> Vec<[f32; 4]> {
        let img = ClientImage::new(1, 1, format, ty, &PixelLayout::default()).unwrap();
        let mut out = Vec::new();
        img.unpack_colors(data, 0, &mut out);
        out
    }

    #[test]
    fn packed_and_bgra_and_luminance() {
        assert_eq!(
            colors(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &0xf800u16.to_ne_bytes()),
            vec![[1.0, 0.0, 0.0, 1.0]]
        );
        let px = 0x8011_2233u32.to_ne_bytes();
        let c = colors(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &px)[0];
        assert_eq!(c.map(|v| (v * 255.0).round() as u8), [0x11, 0x22, 0x33, 0x80]);
        assert_eq!(
            colors(GL_LUMINANCE, GL_UNSIGNED_BYTE, &[255]),
            vec![[1.0, 1.0, 1.0, 1.0]]
        );
        // Floats are not clamped before pixel transfer.
        let f: Vec<u8> = 2.0f32.to_ne_bytes().to_vec();
        assert_eq!(colors(GL_ALPHA, GL_FLOAT, &f), vec![[0.0, 0.0, 0.0, 2.0]]);
    }

    #[test]
    fn indices_are_integers_and_bitmaps_bits() {
        let img = ClientImage::new(3, 1, GL_COLOR_INDEX, GL_SHORT, &PixelLayout::default()).unwrap();
        let data: Vec<u8> = [-2i16, 7, 300].iter().flat_map(|v| v.to_ne_bytes()).collect();
        let mut out = Vec::new();
        img.unpack_indices(&data, 0, &mut out);
        assert_eq!(out, vec![-2, 7, 300]);
        let img = ClientImage::new(4, 1, GL_STENCIL_INDEX, GL_BITMAP, &PixelLayout::default()).unwrap();
        img.unpack_indices(&[0b1010_0000], 0, &mut out);
        assert_eq!(out, vec![1, 0, 1, 0]);
    }

    #[test]
    fn depth_stencil_words_split_and_swap() {
        use crate::gl::pixels::format::{GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8};
        let data: Vec<u8> = [0x4000_00bbu32, 0xffff_ff01]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let img = ClientImage::new(2, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &PixelLayout::default()).unwrap();
        let (mut d, mut s) = (Vec::new(), Vec::new());
        img.unpack_depth_stencil(&data, 0, &mut d, &mut s);
        assert_eq!((d, s.clone()), (vec![0x40_0000, 0xff_ffff], vec![0xbb, 1]));
        // Swapped bytes: the words read from the other end.
        let swapped = PixelLayout {
            swap_bytes: true,
            ..PixelLayout::default()
        };
        let img = ClientImage::new(2, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &swapped).unwrap();
        let data: Vec<u8> = [0x4000_00bbu32, 0xffff_ff01]
            .iter()
            .flat_map(|v| v.swap_bytes().to_ne_bytes())
            .collect();
        let mut d = Vec::new();
        img.unpack_depth_stencil(&data, 0, &mut d, &mut s);
        assert_eq!((d, s), (vec![0x40_0000, 0xff_ffff], vec![0xbb, 1]));
    }
}
