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
use crate::gl::pixels::ClientImage;
use crate::gl::pixels::PixelLayout;
use crate::gl::pixels::format::{Component, GL_DEPTH_STENCIL, Kind, components};
use crate::gl::pixels::pack::ColorSource;
use crate::gl::pixels::transfer::TransferOps;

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
            // The generic compressed formats (GL 1.3 §3.8.1) name their
            // base format; softgl has no compressed formats and stores them
            // uncompressed, which the spec allows.
            GL_COMPRESSED_ALPHA => Alpha,
            GL_COMPRESSED_LUMINANCE => Luminance,
            GL_COMPRESSED_LUMINANCE_ALPHA => LuminanceAlpha,
            GL_COMPRESSED_INTENSITY => Intensity,
            GL_COMPRESSED_RGB => Rgb,
            GL_COMPRESSED_RGBA => Rgba,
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
            // Depth-stencil images are depth textures to the sampler; the
            // internal format says they hold stencil too ([`has_stencil`]).
            GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => Depth,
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

    /// [`Self::expand`] of a colour given as bytes (exact: the expansion
    /// only copies components and sets 0 or 1).
    pub fn expand_bytes(self, c: [u8; 4]) -> [u8; 4] {
        use BaseFormat::*;
        let [r, g, b, a] = c;
        match self {
            Alpha => [0, 0, 0, a],
            Luminance | Depth => [r, r, r, 255],
            LuminanceAlpha => [r, r, r, a],
            Intensity => [r, r, r, r],
            Rgb => [r, g, b, 255],
            Rgba => [r, g, b, a],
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

/// `GL_DEPTH24_STENCIL8_EXT` (EXT_packed_depth_stencil).
pub use crate::abi::glext::GL_DEPTH24_STENCIL8_EXT as GL_DEPTH24_STENCIL8;

/// Whether the internal format `internal` is a depth-stencil one
/// (EXT_packed_depth_stencil): depth texels that keep a stencil index.
pub fn has_stencil(internal: i32) -> bool {
    GLenum::try_from(internal).is_ok_and(|e| matches!(e, GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8))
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

/// A checked client image for a texture command: the shared client image
/// of [`crate::gl::pixels`], restricted to colour and depth formats.
#[derive(Clone, Copy, Debug)]
pub struct Transfer {
    pub format: GLenum,
    pub ty: GLenum,
    /// Bytes a `width × height` transfer reads (0 for an empty one).
    pub total: usize,
    image: ClientImage,
}

/// Validates a format/type pair (`GL_INVALID_ENUM` for unknown values and
/// for stencil indices alone, `GL_INVALID_OPERATION` for a packed type whose
/// component count does not match the format) and lays out a
/// `width × height` transfer. Colour indices are accepted (texture images
/// take them through the I_TO_* maps, §3.8.1); `glGetTexImage` refuses them.
pub fn transfer(width: i32, height: i32, format: GLenum, ty: GLenum, modes: &PixelLayout) -> GlResult<Transfer> {
    check_value(width >= 0 && height >= 0)?;
    let (_, kind) = components(format)?;
    if !matches!(kind, Kind::Color | Kind::Depth | Kind::DepthStencil | Kind::Index) {
        return Err(GlError::InvalidEnum);
    }
    let image = ClientImage::new(width, height, format, ty, modes)?;
    Ok(Transfer {
        format,
        ty,
        total: image.total,
        image,
    })
}

impl Transfer {
    /// Whether the client format carries depth rather than colour.
    pub fn is_depth(&self) -> bool {
        self.format == GL_DEPTH_COMPONENT
    }

    /// Whether the client format is `GL_DEPTH_STENCIL`.
    pub fn is_depth_stencil(&self) -> bool {
        self.format == GL_DEPTH_STENCIL
    }

    /// Whether this client image may be unpacked into an image of base
    /// format `base` (`GL_INVALID_OPERATION` otherwise): depth or
    /// depth-stencil data into depth and depth-stencil images, colour into
    /// colour ones (OpenGL 3.0 §3.8.1, as Mesa checks it). Depth data
    /// leaves a depth-stencil image's stencil as it was; the stencil of
    /// depth-stencil data is dropped by a depth image.
    pub fn unpacks_into(&self, base: BaseFormat) -> bool {
        (self.is_depth() || self.is_depth_stencil()) == (base == BaseFormat::Depth)
    }

    /// Whether `glGetTexImage` may return an image of internal format
    /// `internal` (base `base`) in this format: depth from any depth
    /// image, depth and stencil from depth-stencil ones only, colour from
    /// colour images.
    pub fn packs_from(&self, base: BaseFormat, internal: i32) -> bool {
        if self.is_depth_stencil() {
            has_stencil(internal)
        } else {
            self.is_depth() == (base == BaseFormat::Depth)
        }
    }

    /// Whether the client format holds colour indices.
    pub fn is_index(&self) -> bool {
        self.format == GL_COLOR_INDEX
    }

    /// Whether unpacking needs no arithmetic: `GL_RGBA` bytes into a
    /// colour image, with no pixel-transfer operation changing colours.
    fn is_plain_rgba8(&self, ops: Option<&TransferOps>, base: BaseFormat) -> bool {
        self.format == GL_RGBA
            && self.ty == GL_UNSIGNED_BYTE
            && base != BaseFormat::Depth
            && ops.is_none_or(TransferOps::colors_unchanged)
    }

    /// `glGetTexImage` returns colours or depths, not colour indices
    /// (§6.1.4: `GL_INVALID_ENUM`).
    pub fn check_pack(&self) -> GlResult {
        if self.format == GL_COLOR_INDEX {
            return Err(GlError::InvalidEnum);
        }
        Ok(())
    }

    /// Unpacks the client image into texels of `base` format, `data`
    /// holding at least [`Self::total`] bytes. Writes the `width × height`
    /// block at (`x0`, `y0`) of `dest`.
    /// Texels outside `dest` (a stripped border) are dropped.
    pub fn unpack_into(&self, data: &[u8], base: BaseFormat, dest: &mut TexImage, x0: i64, y0: i64) {
        self.unpack_with(None, data, base, dest, x0, y0);
    }

    /// [`Self::unpack_into`] through the pixel-transfer operations `ops`
    /// (§3.8.1: texture images are unpacked as glDrawPixels unpacks).
    pub fn unpack_with(
        &self,
        ops: Option<&TransferOps>,
        data: &[u8],
        base: BaseFormat,
        dest: &mut TexImage,
        x0: i64,
        y0: i64,
    ) {
        if data.len() < self.total {
            return;
        }
        let (width, height) = (dest.width as i64, dest.height as i64);
        let stencil = has_stencil(dest.internal_format);
        let texels = Arc::make_mut(&mut dest.texels);
        if self.is_plain_rgba8(ops, base) {
            // The bytes are the texels, rearranged for the base format
            // without a round trip through floats (what makes streaming
            // large textures about as fast as a copy).
            for row in 0..self.image.height {
                let y = y0 + row as i64;
                let (first, last) = (x0.max(0), (x0 + self.image.width as i64).min(width));
                if !(0..height).contains(&y) || first >= last {
                    continue;
                }
                let from = self.image.at((first - x0) as usize, row);
                let n = (last - first) as usize;
                let (Some(src), Some(dst)) = (
                    data.get(from..from + 4 * n),
                    texels.get_mut((y * width + first) as usize..(y * width + first) as usize + n),
                ) else {
                    continue;
                };
                for (t, s) in dst.iter_mut().zip(src.chunks_exact(4)) {
                    *t = base.expand_bytes([s[0], s[1], s[2], s[3]]);
                }
            }
            return;
        }
        let mut colors = Vec::new();
        let mut depths = Vec::new();
        let mut indices = Vec::new();
        let mut units = Vec::new();
        for row in 0..self.image.height {
            let y = y0 + row as i64;
            if !(0..height).contains(&y) {
                continue;
            }
            if self.format == GL_COLOR_INDEX {
                // Indices become RGBA through the I_TO_* maps (§3.6.5).
                self.image.unpack_indices(data, row, &mut indices);
                let defaults;
                let ops = match ops {
                    Some(ops) => ops,
                    None => {
                        defaults = TransferOps {
                            mode: Default::default(),
                            maps: Default::default(),
                        };
                        &defaults
                    }
                };
                ops.index_colors(&indices, &mut colors);
            } else if self.is_depth_stencil() {
                // Depth as a depth image unpacks (scale and bias), the
                // stencil index as glDrawPixels takes it (shift, offset,
                // GL_MAP_STENCIL); both kept in the texel.
                self.image.unpack_depth_stencil(data, row, &mut units, &mut indices);
                if let Some(ops) = ops {
                    if !ops.depth_unchanged() {
                        for d in &mut units {
                            *d = crate::gl::pixels::scaled_depth_units(*d as f32 / DEPTH_UNITS, ops);
                        }
                    }
                    ops.stencil(&mut indices);
                }
                for (col, (&d, &s)) in units.iter().zip(&indices).enumerate() {
                    let x = x0 + col as i64;
                    if (0..width).contains(&x) {
                        // A depth image keeps 255 where the stencil would go.
                        let s = if stencil { s as u8 } else { 255 };
                        texels[(y * width + x) as usize] = super::formats::encode_depth_stencil(d, s);
                    }
                }
                continue;
            } else if self.is_depth() {
                self.image.unpack_depths(data, row, &mut depths);
                match ops {
                    Some(ops) => ops.depths(&mut depths),
                    None => depths.iter_mut().for_each(|d| *d = d.clamp(0.0, 1.0)),
                }
                if base == BaseFormat::Depth {
                    // Depth texels keep 24 bits (see `formats::encode_depth`),
                    // a depth-stencil texel its stencil.
                    for (col, &d) in depths.iter().enumerate() {
                        let x = x0 + col as i64;
                        if (0..width).contains(&x) {
                            let t = &mut texels[(y * width + x) as usize];
                            let kept = t[3];
                            *t = super::formats::encode_depth(f64::from(d));
                            if stencil {
                                t[3] = kept;
                            }
                        }
                    }
                    continue;
                }
                colors.clear();
                colors.extend(depths.iter().map(|&d| [d, 0.0, 0.0, 1.0]));
            } else if self.is_index() {
                // Shift, offset and the I_TO_* maps, as glDrawPixels does
                // (without transfer operations, the default maps).
                self.image.unpack_indices(data, row, &mut indices);
                let default_ops;
                let ops = match ops {
                    Some(ops) => ops,
                    None => {
                        default_ops = TransferOps {
                            mode: Default::default(),
                            maps: Default::default(),
                        };
                        &default_ops
                    }
                };
                ops.index_colors(&indices, &mut colors);
            } else {
                self.image.unpack_colors(data, row, &mut colors);
                match ops {
                    Some(ops) => ops.colors(&mut colors),
                    None => colors.iter_mut().for_each(|c| *c = c.map(|v| v.clamp(0.0, 1.0))),
                }
            }
            for (col, c) in colors.iter().enumerate() {
                let x = x0 + col as i64;
                if (0..width).contains(&x) {
                    texels[(y * width + x) as usize] = base.expand(*c).map(unit_to_byte);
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
        // glGetTexImage's luminance is red alone (table 6.1 takes L from R,
        // for every base format), unlike glReadPixels' R + G + B.
        let rebase = self.image.format.components.contains(&Component::L);
        let mut row_colors = Vec::new();
        let mut depths = Vec::new();
        for row in 0..self.image.height.min(image.height) {
            let texels = &image.texels[row * image.width..][..self.image.width.min(image.width)];
            if self.is_depth_stencil() {
                let (d, s): (Vec<u32>, Vec<i64>) = texels
                    .iter()
                    .map(|t| {
                        let (d, s) = super::formats::decode_depth_stencil(*t);
                        (d, i64::from(s))
                    })
                    .unzip();
                self.image.pack_depth_stencil(row, 0, &d, &s, out);
                continue;
            }
            if self.is_depth() {
                depths.clear();
                depths.extend(texels.iter().map(|t| f64::from(super::formats::decode_depth(*t))));
                self.image.pack_depths(row, 0, &depths, false, out);
                continue;
            }
            row_colors.clear();
            row_colors.extend(texels.iter().map(|t| {
                let mut c = t.map(|b| f32::from(b) / 255.0);
                if rebase {
                    (c[1], c[2]) = (0.0, 0.0);
                }
                c
            }));
            self.image.pack_colors(row, 0, &row_colors, ColorSource::Bytes, out);
        }
    }
}

/// A depth of 1 in depth-buffer units, as a float.
const DEPTH_UNITS: f32 = crate::framebuffer::DEPTH_MAX as f32;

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
    fn rgba_bytes_unpack_as_the_float_path_does() {
        // RGBA bytes take the copying path; the same bytes as unsigned
        // shorts (each byte b as b·257) take the float path: both must give
        // the same texels for every base format.
        let bytes: Vec<u8> = (0..64u32).map(|i| (i * 37 % 256) as u8).collect();
        let shorts: Vec<u8> = bytes.iter().flat_map(|&b| (u16::from(b) * 257).to_ne_bytes()).collect();
        let m = PixelLayout {
            alignment: 1,
            ..PixelLayout::default()
        };
        for base in [
            BaseFormat::Alpha,
            BaseFormat::Luminance,
            BaseFormat::LuminanceAlpha,
            BaseFormat::Intensity,
            BaseFormat::Rgb,
            BaseFormat::Rgba,
        ] {
            let run = |ty, data: &[u8]| {
                let t = transfer(4, 4, GL_RGBA, ty, &m).unwrap();
                let mut img = TexImage::filled(4, 4, 4, base, 0, [9; 4]).unwrap();
                t.unpack_into(data, base, &mut img, 0, 0);
                img.texels.to_vec()
            };
            assert_eq!(
                run(GL_UNSIGNED_BYTE, &bytes),
                run(GL_UNSIGNED_SHORT, &shorts),
                "{base:?}"
            );
        }
    }

    #[test]
    fn color_index_images_go_through_the_index_maps() {
        // Indices 0 and 1 (GL_BITMAP bits, most significant first) through
        // the default maps (one entry, 0) and through 2-entry maps.
        let t = transfer(2, 1, GL_COLOR_INDEX, GL_BITMAP, &PixelLayout::default()).unwrap();
        let mut img = TexImage::filled(2, 1, 4, BaseFormat::Rgba, 0, [9; 4]).unwrap();
        t.unpack_into(&[0b0100_0000], BaseFormat::Rgba, &mut img, 0, 0);
        assert_eq!(img.texels.to_vec(), vec![[0, 0, 0, 0]; 2]);
        let mut maps = Arc::new(crate::gl::pixels::transfer::PixelMaps::default());
        for (map, v) in [(GL_PIXEL_MAP_I_TO_R, [0.0, 1.0]), (GL_PIXEL_MAP_I_TO_A, [1.0, 0.5])] {
            crate::gl::pixels::transfer::set_map(&mut maps, map, &v).unwrap();
        }
        let ops = TransferOps {
            mode: Default::default(),
            maps,
        };
        t.unpack_with(Some(&ops), &[0b0100_0000], BaseFormat::Rgba, &mut img, 0, 0);
        assert_eq!(img.texels.to_vec(), vec![[0, 0, 0, 255], [255, 0, 0, 128]]);
        assert_eq!(t.check_pack(), Err(GlError::InvalidEnum));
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
