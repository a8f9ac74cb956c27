//! Bitmap rasterization (OpenGL 1.5 §3.7): each set bit of a `glBitmap`
//! image is a fragment with the raster position's colour and depth, which
//! then goes through the same per-fragment operations as any other (scissor,
//! depth test, masks, draw buffers). Bitmaps are clipped to the window and
//! the scissor box, not to the viewport.
//!
//! Runs of set bits in a row become spans for the fragment stage.

use glam::Vec4;

use super::fragment::{Span, SpanInterpolation, select_span_fn};
use super::pixel_rect::raster_texcoords;
use super::raster::{RasterSetup, targets};
use super::varyings::MAX_UNITS;
use crate::framebuffer::Framebuffer;
use crate::gl::pixels::PixelLayout;

/// A bitmap image as `glBitmap` reads it from client memory under the
/// unpack modes.
#[derive(Clone, Copy, Debug)]
pub struct BitmapImage<'a> {
    pub width: usize,
    pub height: usize,
    pub layout: PixelLayout,
    pub data: &'a [u8],
}

/// Bytes from the start of the image data to the end of its last row.
pub fn byte_len(layout: &PixelLayout, width: usize, height: usize) -> usize {
    if width == 0 || height == 0 {
        return 0;
    }
    let stride = row_stride(layout, width);
    let skip_rows = layout.skip_rows.max(0) as usize;
    let last_bit = layout.skip_pixels.max(0) as usize + width - 1;
    stride * (skip_rows + height - 1) + last_bit / 8 + 1
}

/// Bytes from one row to the next: the row length (or width) in bits,
/// rounded up to whole bytes and then to the alignment.
fn row_stride(layout: &PixelLayout, width: usize) -> usize {
    let bits = if layout.row_length > 0 {
        layout.row_length as usize
    } else {
        width
    };
    let align = layout.alignment.max(1) as usize;
    bits.div_ceil(8).div_ceil(align) * align
}

impl BitmapImage<'_> {
    /// Bit `i` of row `j` (row 0 at the bottom).
    pub fn bit(&self, i: usize, j: usize) -> bool {
        let l = &self.layout;
        let column = l.skip_pixels.max(0) as usize + i;
        let index = row_stride(l, self.width) * (l.skip_rows.max(0) as usize + j) + column / 8;
        let Some(&byte) = self.data.get(index) else {
            return false;
        };
        let shift = if l.lsb_first { column % 8 } else { 7 - column % 8 };
        byte >> shift & 1 == 1
    }
}

/// Writes a `width` × `height` bitmap into `out` as `layout` (pack modes)
/// places it: `bit(i, j)` is column `i` of row `j`; other bits of `out` keep
/// their values.
pub fn pack_bits(
    layout: &PixelLayout,
    width: usize,
    height: usize,
    out: &mut [u8],
    bit: impl Fn(usize, usize) -> bool,
) {
    let stride = row_stride(layout, width);
    for j in 0..height {
        for i in 0..width {
            let column = layout.skip_pixels.max(0) as usize + i;
            let index = stride * (layout.skip_rows.max(0) as usize + j) + column / 8;
            let shift = if layout.lsb_first { column % 8 } else { 7 - column % 8 };
            if let Some(byte) = out.get_mut(index) {
                *byte = (*byte & !(1 << shift)) | u8::from(bit(i, j)) << shift;
            }
        }
    }
}

/// What every fragment of a bitmap carries.
#[derive(Clone, Copy, Debug)]
pub struct Fragment {
    /// Packed RGBA.
    pub color: u32,
    /// Window depth in depth-buffer units.
    pub depth: f32,
    /// The fog coordinate (the raster distance).
    pub fog: f32,
    /// The raster position's texture coordinates (s, t, r, q), per unit.
    pub tex: [Vec4; MAX_UNITS],
}

/// Draws `image` with its lower left corner at window pixel (`x0`, `y0`).
pub fn draw(setup: &RasterSetup, fb: &mut Framebuffer, x0: i64, y0: i64, image: &BitmapImage<'_>, frag: Fragment) {
    let f = &setup.fragment;
    let clip = setup.buffer_rect;
    let span_fn = select_span_fn(f, SpanInterpolation::Flat, false);
    let mut t = targets(fb, f.targets);
    let mut span = Span {
        flat: frag.color,
        ..Span::default()
    };
    span.z.start = frag.depth;
    span.q.start = 1.0;
    span.fog.start = frag.fog;
    raster_texcoords(&mut span, f, &frag.tex);
    for j in 0..image.height {
        let y = y0 + j as i64;
        if y < clip.y0 as i64 || y >= clip.y1 as i64 {
            continue;
        }
        span.y = y as usize;
        let mut i = 0;
        while i < image.width {
            if !image.bit(i, j) {
                i += 1;
                continue;
            }
            let start = i;
            while i < image.width && image.bit(i, j) {
                i += 1;
            }
            let xs = (x0 + start as i64).max(clip.x0 as i64);
            let xe = (x0 + i as i64).min(clip.x1 as i64);
            if xs < xe {
                span.x0 = xs as usize;
                span.x1 = xe as usize;
                span_fn(&mut t, f, &span);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(layout: PixelLayout, width: usize, height: usize, data: &[u8]) -> BitmapImage<'_> {
        BitmapImage {
            width,
            height,
            layout,
            data,
        }
    }

    #[test]
    fn rows_are_padded_to_the_alignment() {
        let tight = PixelLayout {
            alignment: 1,
            ..PixelLayout::default()
        };
        assert_eq!(byte_len(&tight, 10, 3), 6);
        assert_eq!(byte_len(&PixelLayout::default(), 10, 3), 4 * 2 + 2);
        let img = image(tight, 10, 2, &[0b1000_0000, 0b0100_0000, 0, 0b1000_0000]);
        assert!(img.bit(0, 0) && img.bit(9, 0) && !img.bit(8, 0));
        assert!(img.bit(8, 1) && !img.bit(0, 1));
    }

    #[test]
    fn skips_and_lsb_first() {
        let l = PixelLayout {
            alignment: 1,
            skip_pixels: 3,
            skip_rows: 1,
            lsb_first: true,
            ..PixelLayout::default()
        };
        // Row 1 of the data is the image's row 0; bit 3 counted from the LSB.
        let img = image(l, 2, 1, &[0xff, 0b0000_1000]);
        assert!(img.bit(0, 0) && !img.bit(1, 0));
        assert_eq!(byte_len(&l, 2, 1), 2);
    }
}
