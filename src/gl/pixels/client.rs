//! A rectangle of pixel groups in client memory: its format and type and
//! where each group lies under the pixel storage modes (§3.6.1, §4.3.2).
//! [`super::unpack`] reads it, [`super::pack`] writes it.

use super::format::{ClientFormat, Storage};
use super::{Extent, PixelLayout, extent};
use crate::abi::types::GLenum;
use crate::gl::error::{GlError, GlResult};

/// A checked `width × height` client image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientImage {
    pub format: ClientFormat,
    pub width: usize,
    pub height: usize,
    /// Bytes per group (0 for `GL_BITMAP`) and per element.
    pub group: usize,
    pub element: usize,
    /// The first group's first byte and the distance between rows.
    pub offset: usize,
    pub stride: usize,
    /// Bytes a transfer touches (0 for an empty one).
    pub total: usize,
    pub swap_bytes: bool,
    pub lsb_first: bool,
    /// `GL_BITMAP`: the bit the first group of each row is at, from the
    /// row's first byte (the skipped pixels).
    pub first_bit: usize,
}

impl ClientImage {
    /// Lays out a `width × height` image (`GL_INVALID_VALUE` for a negative
    /// size, then the format and type errors of [`ClientFormat::new`]).
    pub fn new(width: i32, height: i32, format: GLenum, ty: GLenum, modes: &PixelLayout) -> GlResult<ClientImage> {
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        let format = ClientFormat::new(format, ty)?;
        Self::of(format, width, height, modes)
    }

    /// Lays out an image of an already checked format.
    pub fn of(format: ClientFormat, width: i32, height: i32, modes: &PixelLayout) -> GlResult<ClientImage> {
        let (group, element) = format.group_and_element();
        let (width, height) = (width.max(0) as usize, height.max(0) as usize);
        let mut image = ClientImage {
            format,
            width,
            height,
            group,
            element,
            offset: 0,
            stride: 0,
            total: 0,
            swap_bytes: modes.swap_bytes,
            lsb_first: modes.lsb_first,
            first_bit: 0,
        };
        if format.storage == Storage::Bitmap {
            bitmap_extent(&mut image, modes)?;
        } else {
            let Extent { offset, stride, total } = extent(width as i32, height as i32, group, element, modes)?;
            (image.offset, image.stride, image.total) = (offset, stride, total);
        }
        Ok(image)
    }

    /// Where the group at (`col`, `row`) starts.
    pub fn at(&self, col: usize, row: usize) -> usize {
        self.offset + row * self.stride + col * self.group
    }

    /// For `GL_BITMAP`: the byte and the bit (a shift from the least
    /// significant end) of group (`col`, `row`).
    pub fn bit_at(&self, col: usize, row: usize) -> (usize, u32) {
        let bit = self.first_bit + col;
        let shift = if self.lsb_first { bit % 8 } else { 7 - bit % 8 };
        (self.offset + row * self.stride + bit / 8, shift as u32)
    }

    /// Reads `n` bytes at `at` as one native-endian value (byte-swapped
    /// when the modes say so); 0 beyond the data.
    pub fn read_word(&self, data: &[u8], at: usize, n: usize) -> u32 {
        let mut b = [0u8; 4];
        if let Some(src) = data.get(at..at + n) {
            b[..n].copy_from_slice(src);
        }
        if self.swap_bytes {
            b[..n].reverse();
        }
        match n {
            1 => u32::from(b[0]),
            2 => u32::from(u16::from_ne_bytes([b[0], b[1]])),
            _ => u32::from_ne_bytes(b),
        }
    }

    /// Writes the low `n` bytes of `value` at `at` (native-endian,
    /// byte-swapped when the modes say so); nothing beyond `out`.
    pub fn write_word(&self, out: &mut [u8], at: usize, n: usize, value: u32) {
        let mut b = [0u8; 4];
        match n {
            1 => b[0] = value as u8,
            2 => b[..2].copy_from_slice(&(value as u16).to_ne_bytes()),
            _ => b = value.to_ne_bytes(),
        }
        if self.swap_bytes {
            b[..n].reverse();
        }
        if let Some(dst) = out.get_mut(at..at + n) {
            dst.copy_from_slice(&b[..n]);
        }
    }
}

/// `GL_BITMAP` rows: the row length in bits, rounded up to whole bytes and
/// then to the alignment; skipped pixels are bits.
fn bitmap_extent(image: &mut ClientImage, modes: &PixelLayout) -> GlResult {
    let bits = if modes.row_length > 0 {
        modes.row_length as u128
    } else {
        image.width as u128
    };
    let a = modes.alignment.max(1) as u128;
    let stride = bits.div_ceil(8).div_ceil(a) * a;
    let skip_bits = modes.skip_pixels.max(0) as u128;
    let offset = modes.skip_rows.max(0) as u128 * stride + skip_bits / 8;
    let total = if image.width == 0 || image.height == 0 {
        0
    } else {
        offset + (image.height as u128 - 1) * stride + ((skip_bits % 8) + image.width as u128).div_ceil(8)
    };
    let fits = |v: u128| usize::try_from(v).ok().filter(|&v| v <= isize::MAX as usize);
    let (Some(offset), Some(stride), Some(total)) = (fits(offset), fits(stride), fits(total)) else {
        return Err(GlError::InvalidValue);
    };
    (image.offset, image.stride, image.total) = (offset, stride, total);
    image.first_bit = (skip_bits % 8) as usize;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abi::gl::*;

    #[test]
    fn bitmap_rows_are_bits() {
        let m = PixelLayout {
            alignment: 1,
            skip_pixels: 11,
            ..PixelLayout::default()
        };
        let img = ClientImage::new(10, 2, GL_STENCIL_INDEX, GL_BITMAP, &m).unwrap();
        // 10 bits a row = 2 bytes; skip 11 bits = 1 byte and 3 bits.
        assert_eq!((img.stride, img.offset, img.first_bit), (2, 1, 3));
        assert_eq!(img.total, 1 + 2 + 2);
        assert_eq!(img.bit_at(5, 1), (1 + 2 + 1, 7));
    }
}
