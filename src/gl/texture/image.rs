//! Texture images: internal formats (OpenGL 1.5 §3.8.1, tables 3.15–3.16)
//! and the unpacking of client pixel data into them (§3.6.4: storage
//! modes, formats and types, the GL 1.2 packed types).
//!
//! Every image is stored as RGBA bytes, already expanded the way a lookup
//! returns it (luminance as (L, L, L, 1), alpha as (0, 0, 0, A), ...); the
//! base format is kept beside it because the texture environment's
//! formulas depend on it.

use std::sync::Arc;

use crate::abi::gl::*;
use crate::abi::glext::{GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
use crate::abi::types::GLenum;
use crate::gl::error::{GlError, GlResult, check_value};
use crate::gl::pixels::{Extent, PixelLayout, extent};

/// The base internal formats (table 3.15).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    /// Depth components, looked up as luminance.
    Depth,
}

impl BaseFormat {
    /// The base format an `internalformat` argument names, `None` for a
    /// value that is not one (`GL_INVALID_VALUE`).
    pub fn of_internal(internal: i32) -> Option<BaseFormat> {
        use BaseFormat::*;
        let Ok(e) = GLenum::try_from(internal) else {
            return None;
        };
        Some(match e {
            1 => Luminance,
            2 => LuminanceAlpha,
            3 => Rgb,
            4 => Rgba,
            GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 => Alpha,
            GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_LUMINANCE12 | GL_LUMINANCE16 => Luminance,
            GL_LUMINANCE_ALPHA
            | GL_LUMINANCE4_ALPHA4
            | GL_LUMINANCE6_ALPHA2
            | GL_LUMINANCE8_ALPHA8
            | GL_LUMINANCE12_ALPHA4
            | GL_LUMINANCE12_ALPHA12
            | GL_LUMINANCE16_ALPHA16 => LuminanceAlpha,
            GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 => Intensity,
            GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 => Rgb,
            GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12 | GL_RGBA16 => Rgba,
            GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => Depth,
            _ => return None,
        })
    }

    /// Bits per component of the stored image (R, G, B, A, L, I, depth),
    /// as `glGetTexLevelParameter` reports them: 8 for colours (every
    /// image is stored with 8 bits), 24 for depth.
    pub fn sizes(self) -> [i32; 7] {
        use BaseFormat::*;
        match self {
            Alpha => [0, 0, 0, 8, 0, 0, 0],
            Luminance => [0, 0, 0, 0, 8, 0, 0],
            LuminanceAlpha => [0, 0, 0, 8, 8, 0, 0],
            Intensity => [0, 0, 0, 0, 0, 8, 0],
            Rgb => [8, 8, 8, 0, 0, 0, 0],
            Rgba => [8, 8, 8, 8, 0, 0, 0],
            Depth => [0, 0, 0, 0, 0, 0, 24],
        }
    }

    /// RGBA as a lookup returns it, from the source colour.
    pub fn expand(self, c: [f32; 4]) -> [f32; 4] {
        use BaseFormat::*;
        let [r, g, b, a] = c;
        match self {
            Alpha => [0.0, 0.0, 0.0, a],
            Luminance | Depth => [r, r, r, 1.0],
            LuminanceAlpha => [r, r, r, a],
            Intensity => [r, r, r, r],
            Rgb => [r, g, b, 1.0],
            Rgba => [r, g, b, a],
        }
    }
}

/// One mipmap level of a texture (its border stripped, as Mesa does).
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    pub width: usize,
    pub height: usize,
    /// Slices of a three-dimensional image (1 otherwise).
    pub depth: usize,
    /// The `internalformat` argument, as `GL_TEXTURE_INTERNAL_FORMAT` reports it.
    pub internal_format: i32,
    pub base: BaseFormat,
    /// The border width the image was specified with (0 or 1).
    pub border: i32,
    /// Row by row from the bottom (slice by slice), `width × height ×
    /// depth` RGBA texels.
    /// Shared with the setups that sample it; copied on write.
    pub texels: Arc<Vec<[u8; 4]>>,
}

impl TexImage {
    /// An image of `width × height` texels of one colour.
    pub fn filled(
        width: usize,
        height: usize,
        internal_format: i32,
        base: BaseFormat,
        border: i32,
        texel: [u8; 4],
    ) -> GlResult<TexImage> {
        let n = width.checked_mul(height).ok_or(GlError::OutOfMemory)?;
        let mut texels = Vec::new();
        texels.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
        texels.resize(n, texel);
        Ok(TexImage {
            width,
            height,
            depth: 1,
            internal_format,
            base,
            border,
            texels: Arc::new(texels),
        })
    }
}

/// The components of a client pixel format, in memory order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Channel {
    R,
    G,
    B,
    A,
    L,
    Depth,
}

fn channels(format: GLenum) -> GlResult<&'static [Channel]> {
    use Channel::*;
    Ok(match format {
        GL_RGBA => &[R, G, B, A],
        GL_BGRA => &[B, G, R, A],
        GL_RGB => &[R, G, B],
        GL_BGR => &[B, G, R],
        GL_RED => &[R],
        GL_GREEN => &[G],
        GL_BLUE => &[B],
        GL_ALPHA => &[A],
        GL_LUMINANCE => &[L],
        GL_LUMINANCE_ALPHA => &[L, A],
        GL_DEPTH_COMPONENT => &[Depth],
        _ => return Err(GlError::InvalidEnum),
    })
}

/// A packed type's bit fields, most significant first, in the order the
/// format's components take them (reversed for the `_REV` types).
struct Packed {
    bytes: usize,
    /// Field widths from the most significant bit down.
    widths: &'static [u32],
    rev: bool,
}

fn packed(ty: GLenum) -> Option<Packed> {
    let p = |bytes, widths, rev| Some(Packed { bytes, widths, rev });
    match ty {
        GL_UNSIGNED_BYTE_3_3_2 => p(1, &[3, 3, 2], false),
        GL_UNSIGNED_BYTE_2_3_3_REV => p(1, &[2, 3, 3], true),
        GL_UNSIGNED_SHORT_5_6_5 => p(2, &[5, 6, 5], false),
        GL_UNSIGNED_SHORT_5_6_5_REV => p(2, &[5, 6, 5], true),
        GL_UNSIGNED_SHORT_4_4_4_4 => p(2, &[4, 4, 4, 4], false),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => p(2, &[4, 4, 4, 4], true),
        GL_UNSIGNED_SHORT_5_5_5_1 => p(2, &[5, 5, 5, 1], false),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => p(2, &[1, 5, 5, 5], true),
        GL_UNSIGNED_INT_8_8_8_8 => p(4, &[8, 8, 8, 8], false),
        GL_UNSIGNED_INT_8_8_8_8_REV => p(4, &[8, 8, 8, 8], true),
        GL_UNSIGNED_INT_10_10_10_2 => p(4, &[10, 10, 10, 2], false),
        GL_UNSIGNED_INT_2_10_10_10_REV => p(4, &[2, 10, 10, 10], true),
        _ => None,
    }
}

/// The size in bytes of one element of a non-packed type.
fn element_size(ty: GLenum) -> GlResult<usize> {
    Ok(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return Err(GlError::InvalidEnum),
    })
}

/// A checked client image description: what unpacking reads.
#[derive(Clone, Copy, Debug)]
pub struct Transfer {
    pub format: GLenum,
    pub ty: GLenum,
    /// Bytes per pixel group.
    group: usize,
    /// Bytes per element (for byte swapping and alignment).
    element: usize,
    /// Where the first pixel starts and the distance between rows.
    offset: usize,
    stride: usize,
    /// Bytes a `width × height` transfer reads (0 for an empty one).
    pub total: usize,
    width: usize,
    height: usize,
    swap: bool,
}

/// Validates a format/type pair (`GL_INVALID_ENUM` for unknown values,
/// `GL_INVALID_OPERATION` for a packed type whose component count does
/// not match the format) and lays out a `width × height` transfer.
pub fn transfer(width: i32, height: i32, format: GLenum, ty: GLenum, modes: &PixelLayout) -> GlResult<Transfer> {
    check_value(width >= 0 && height >= 0)?;
    let comps = channels(format)?;
    let (group, element) = match packed(ty) {
        Some(p) => {
            let fits = match p.widths.len() {
                3 => matches!(format, GL_RGB | GL_BGR),
                _ => matches!(format, GL_RGBA | GL_BGRA),
            };
            if !fits {
                return Err(GlError::InvalidOperation);
            }
            (p.bytes, p.bytes)
        }
        None => {
            let e = element_size(ty)?;
            (e * comps.len(), e)
        }
    };
    let Extent { offset, stride, total } = extent(width, height, group, element, modes)?;
    Ok(Transfer {
        format,
        ty,
        group,
        element,
        offset,
        stride,
        total,
        width: width as usize,
        height: height as usize,
        swap: modes.swap_bytes,
    })
}

impl Transfer {
    /// Whether the client format carries depth rather than colour.
    pub fn is_depth(&self) -> bool {
        self.format == GL_DEPTH_COMPONENT
    }

    /// Reads element `k` of the pixel group at `at` as a value in [0, 1]
    /// (signed types by the spec's (2c + 1)/(2^b − 1), clamped).
    fn element(&self, data: &[u8], at: usize) -> f32 {
        let mut b = [0u8; 4];
        let n = self.element;
        b[..n].copy_from_slice(&data[at..at + n]);
        if self.swap {
            b[..n].reverse();
        }
        let v = match self.ty {
            GL_UNSIGNED_BYTE => f64::from(b[0]) / 255.0,
            GL_BYTE => (2.0 * f64::from(b[0] as i8) + 1.0) / 255.0,
            GL_UNSIGNED_SHORT => f64::from(u16::from_ne_bytes([b[0], b[1]])) / 65535.0,
            GL_SHORT => (2.0 * f64::from(i16::from_ne_bytes([b[0], b[1]])) + 1.0) / 65535.0,
            GL_UNSIGNED_INT => f64::from(u32::from_ne_bytes(b)) / 4294967295.0,
            GL_INT => (2.0 * f64::from(i32::from_ne_bytes(b)) + 1.0) / 4294967295.0,
            _ => f64::from(f32::from_ne_bytes(b)),
        };
        if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) as f32 }
    }

    /// The pixel at (`col`, `row`) of the client image as RGBA (missing
    /// colour components 0, alpha 1; depth in R).
    fn pixel(&self, data: &[u8], col: usize, row: usize) -> [f32; 4] {
        let at = self.offset + row * self.stride + col * self.group;
        let comps = channels(self.format).unwrap_or(&[]);
        let mut values = [0.0f32; 4];
        if let Some(p) = packed(self.ty) {
            let mut b = [0u8; 4];
            b[..p.bytes].copy_from_slice(&data[at..at + p.bytes]);
            if self.swap {
                b[..p.bytes].reverse();
            }
            let word = match p.bytes {
                1 => u32::from(b[0]),
                2 => u32::from(u16::from_ne_bytes([b[0], b[1]])),
                _ => u32::from_ne_bytes(b),
            };
            // Fields from the most significant down; the _REV types give
            // the first component the least significant field.
            let mut shift = 8 * p.bytes as u32;
            let mut fields = [0.0f32; 4];
            for (i, &w) in p.widths.iter().enumerate() {
                shift -= w;
                fields[i] = ((word >> shift) & ((1 << w) - 1)) as f32 / ((1u32 << w) - 1) as f32;
            }
            let n = p.widths.len();
            for k in 0..n {
                values[k] = if p.rev { fields[n - 1 - k] } else { fields[k] };
            }
        } else {
            for (k, v) in values.iter_mut().enumerate().take(comps.len()) {
                *v = self.element(data, at + k * self.element);
            }
        }
        let mut rgba = [0.0, 0.0, 0.0, 1.0];
        for (k, c) in comps.iter().enumerate() {
            match c {
                // Luminance becomes R = G = B (§3.6.4, conversion to RGB).
                Channel::L => rgba[..3].fill(values[k]),
                Channel::R | Channel::Depth => rgba[0] = values[k],
                Channel::G => rgba[1] = values[k],
                Channel::B => rgba[2] = values[k],
                Channel::A => rgba[3] = values[k],
            }
        }
        rgba
    }

    /// Unpacks the client image into texels of `base` format, `data`
    /// holding at least [`Self::total`] bytes. Writes the `width × height`
    /// block at (`x0`, `y0`) of `dest`.
    /// Texels outside `dest` (a stripped border) are dropped.
    pub fn unpack_into(&self, data: &[u8], base: BaseFormat, dest: &mut TexImage, x0: i64, y0: i64) {
        if data.len() < self.total {
            return;
        }
        let (width, height) = (dest.width as i64, dest.height as i64);
        let texels = Arc::make_mut(&mut dest.texels);
        for row in 0..self.height {
            for col in 0..self.width {
                let (x, y) = (x0 + col as i64, y0 + row as i64);
                if (0..width).contains(&x) && (0..height).contains(&y) {
                    let c = base.expand(self.pixel(data, col, row));
                    texels[(y * width + x) as usize] = c.map(unit_to_byte);
                }
            }
        }
    }
}

impl Transfer {
    /// Packs `image` (`glGetTexImage`) into `out`, which holds at least
    /// [`Self::total`] bytes of a transfer laid out for the image's size.
    pub fn pack_from(&self, image: &TexImage, out: &mut [u8]) {
        if out.len() < self.total {
            return;
        }
        let comps = channels(self.format).unwrap_or(&[]);
        for row in 0..self.height.min(image.height) {
            for col in 0..self.width.min(image.width) {
                let t = image.texels[row * image.width + col].map(|b| f32::from(b) / 255.0);
                let value = |c: &Channel| match c {
                    Channel::R | Channel::L | Channel::Depth => t[0],
                    Channel::G => t[1],
                    Channel::B => t[2],
                    Channel::A => t[3],
                };
                let at = self.offset + row * self.stride + col * self.group;
                if let Some(p) = packed(self.ty) {
                    let n = p.widths.len();
                    let mut word = 0u32;
                    let mut shift = 8 * p.bytes as u32;
                    for (i, &w) in p.widths.iter().enumerate() {
                        shift -= w;
                        let k = if p.rev { n - 1 - i } else { i };
                        let max = ((1u32 << w) - 1) as f32;
                        word |= ((value(&comps[k]) * max).round() as u32) << shift;
                    }
                    let mut b = word.to_ne_bytes();
                    let bytes: &mut [u8] = match p.bytes {
                        1 => {
                            b[0] = word as u8;
                            &mut b[..1]
                        }
                        2 => {
                            let h = (word as u16).to_ne_bytes();
                            b[..2].copy_from_slice(&h);
                            &mut b[..2]
                        }
                        _ => &mut b[..],
                    };
                    if self.swap {
                        bytes.reverse();
                    }
                    out[at..at + bytes.len()].copy_from_slice(bytes);
                    continue;
                }
                for (k, c) in comps.iter().enumerate() {
                    let v = f64::from(value(c));
                    let mut b: Vec<u8> = match self.ty {
                        GL_UNSIGNED_BYTE => vec![(v * 255.0).round() as u8],
                        GL_BYTE => vec![(v * 127.0).round() as i8 as u8],
                        GL_UNSIGNED_SHORT => ((v * 65535.0).round() as u16).to_ne_bytes().to_vec(),
                        GL_SHORT => ((v * 32767.0).round() as i16).to_ne_bytes().to_vec(),
                        GL_UNSIGNED_INT => ((v * 4294967295.0).round() as u32).to_ne_bytes().to_vec(),
                        GL_INT => ((v * 2147483647.0).round() as i32).to_ne_bytes().to_vec(),
                        _ => (v as f32).to_ne_bytes().to_vec(),
                    };
                    if self.swap {
                        b.reverse();
                    }
                    let o = at + k * self.element;
                    out[o..o + b.len()].copy_from_slice(&b);
                }
            }
        }
    }
}

/// A value in [0, 1] as a byte, rounded to nearest.
pub fn unit_to_byte(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unpack(w: i32, h: i32, format: GLenum, ty: GLenum, modes: &PixelLayout, data: &[u8]) -> Vec<[u8; 4]> {
        let t = transfer(w, h, format, ty, modes).unwrap();
        let mut img = TexImage::filled(w as usize, h as usize, 4, BaseFormat::Rgba, 0, [9; 4]).unwrap();
        t.unpack_into(data, BaseFormat::Rgba, &mut img, 0, 0);
        img.texels.to_vec()
    }

    #[test]
    fn rows_follow_alignment_and_skips() {
        let m = PixelLayout::default();
        // 1×2 RGB bytes, rows padded to 4.
        let data = [1, 2, 3, 0, 4, 5, 6, 0];
        assert_eq!(
            unpack(1, 2, GL_RGB, GL_UNSIGNED_BYTE, &m, &data),
            vec![[1, 2, 3, 255], [4, 5, 6, 255]]
        );
        let skip = PixelLayout {
            alignment: 1,
            row_length: 3,
            skip_pixels: 1,
            skip_rows: 1,
            ..m
        };
        let data: Vec<u8> = (0..12).collect();
        // Rows of 3 bytes of luminance: row 1, column 1 is byte 4.
        assert_eq!(
            unpack(1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &skip, &data),
            vec![[4, 4, 4, 255]]
        );
    }

    #[test]
    fn packed_types_and_bgra_and_swapping() {
        let m = PixelLayout::default();
        // 5_6_5: red in the top five bits.
        let px = 0xf800u16.to_ne_bytes();
        assert_eq!(
            unpack(1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &m, &px),
            vec![[255, 0, 0, 255]]
        );
        // 8_8_8_8_REV with BGRA: the byte order of a little-endian ARGB word.
        let px = 0x8011_2233u32.to_ne_bytes();
        assert_eq!(
            unpack(1, 1, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &m, &px),
            vec![[0x11, 0x22, 0x33, 0x80]]
        );
        let swapped = PixelLayout { swap_bytes: true, ..m };
        let px = 0x00ffu16.to_be_bytes().map(|b| b);
        let native = u16::from_ne_bytes(px);
        let expect = unit_to_byte(f32::from(native.swap_bytes()) / 65535.0);
        assert_eq!(
            unpack(1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT, &swapped, &px)[0][0],
            expect
        );
        assert_eq!(
            transfer(1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT_5_6_5, &m).err(),
            Some(GlError::InvalidOperation)
        );
        assert_eq!(transfer(1, 1, GL_RGB, GL_BITMAP, &m).err(), Some(GlError::InvalidEnum));
    }

    #[test]
    fn floats_clamp_and_signed_bytes_convert() {
        let m = PixelLayout::default();
        let data: Vec<u8> = [2.0f32, -1.0, 0.5, 0.25].iter().flat_map(|f| f.to_ne_bytes()).collect();
        assert_eq!(unpack(1, 1, GL_RGBA, GL_FLOAT, &m, &data), vec![[255, 0, 128, 64]]);
        assert_eq!(unpack(1, 1, GL_ALPHA, GL_BYTE, &m, &[127]), vec![[0, 0, 0, 255]]);
    }
}
