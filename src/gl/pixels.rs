//! Pixel storage modes and `glReadPixels` (OpenGL 1.5 §4.3.2, §3.6.1).

use super::error::{GlError, GlResult, check_value};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::{ColorBuffer, DEPTH_MAX, Framebuffer};

/// One direction's pixel storage modes (`GL_PACK_*` or `GL_UNPACK_*`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelLayout {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub alignment: i32,
    pub image_height: i32,
    pub skip_images: i32,
}

impl Default for PixelLayout {
    fn default() -> Self {
        PixelLayout {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            alignment: 4,
            image_height: 0,
            skip_images: 0,
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelStore {
    pub pack: PixelLayout,
    pub unpack: PixelLayout,
}

impl PixelStore {
    /// `glPixelStorei`.
    pub fn set(&mut self, pname: GLenum, value: i32) -> GlResult {
        let (layout, base) = match pname {
            GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT | GL_PACK_SKIP_IMAGES | GL_PACK_IMAGE_HEIGHT => {
                (&mut self.pack, GL_PACK_SWAP_BYTES)
            }
            GL_UNPACK_SWAP_BYTES..=GL_UNPACK_ALIGNMENT | GL_UNPACK_SKIP_IMAGES | GL_UNPACK_IMAGE_HEIGHT => {
                (&mut self.unpack, GL_UNPACK_SWAP_BYTES)
            }
            _ => return Err(GlError::InvalidEnum),
        };
        let slot = if matches!(pname, GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES) {
            &mut layout.skip_images
        } else if matches!(pname, GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT) {
            &mut layout.image_height
        } else {
            match pname - base {
                0 => {
                    layout.swap_bytes = value != 0;
                    return Ok(());
                }
                1 => {
                    layout.lsb_first = value != 0;
                    return Ok(());
                }
                2 => &mut layout.row_length,
                3 => &mut layout.skip_rows,
                4 => &mut layout.skip_pixels,
                _ => {
                    check_value(matches!(value, 1 | 2 | 4 | 8))?;
                    layout.alignment = value;
                    return Ok(());
                }
            }
        };
        check_value(value >= 0)?;
        *slot = value;
        Ok(())
    }
}

/// What a pixel transfer reads or writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    Color,
    Depth,
    Stencil,
}

/// The components of one pixel group in client memory, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Component {
    R,
    G,
    B,
    A,
    /// R + G + B, clamped.
    L,
    Depth,
    Stencil,
}

fn components(format: GLenum) -> GlResult<(&'static [Component], Source)> {
    use Component::*;
    Ok(match format {
        GL_RGBA => (&[R, G, B, A], Source::Color),
        GL_BGRA => (&[B, G, R, A], Source::Color),
        GL_RGB => (&[R, G, B], Source::Color),
        GL_BGR => (&[B, G, R], Source::Color),
        GL_RED => (&[R], Source::Color),
        GL_GREEN => (&[G], Source::Color),
        GL_BLUE => (&[B], Source::Color),
        GL_ALPHA => (&[A], Source::Color),
        GL_LUMINANCE => (&[L], Source::Color),
        GL_LUMINANCE_ALPHA => (&[L, A], Source::Color),
        GL_DEPTH_COMPONENT => (&[Depth], Source::Depth),
        GL_STENCIL_INDEX => (&[Stencil], Source::Stencil),
        GL_COLOR_INDEX => return Err(GlError::InvalidOperation), // no colour-index mode
        _ => return Err(GlError::InvalidEnum),
    })
}

/// A GL 1.2 packed pixel type (OpenGL 1.5 §3.6.4, Table 3.8): one value of
/// `bytes` bytes per pixel holding every component, the first component of
/// the format in the highest `bits[0]` bits (or, for a `_REV` type, the
/// lowest).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Packed {
    bytes: usize,
    bits: [u32; 4],
    rev: bool,
    /// Whether the type packs three components (`GL_RGB` only) or four.
    three: bool,
}

fn packed(ty: GLenum) -> Option<Packed> {
    let p = |bytes, bits, rev, three| {
        Some(Packed {
            bytes,
            bits,
            rev,
            three,
        })
    };
    match ty {
        GL_UNSIGNED_BYTE_3_3_2 => p(1, [3, 3, 2, 0], false, true),
        GL_UNSIGNED_BYTE_2_3_3_REV => p(1, [3, 3, 2, 0], true, true),
        GL_UNSIGNED_SHORT_5_6_5 => p(2, [5, 6, 5, 0], false, true),
        GL_UNSIGNED_SHORT_5_6_5_REV => p(2, [5, 6, 5, 0], true, true),
        GL_UNSIGNED_SHORT_4_4_4_4 => p(2, [4, 4, 4, 4], false, false),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => p(2, [4, 4, 4, 4], true, false),
        GL_UNSIGNED_SHORT_5_5_5_1 => p(2, [5, 5, 5, 1], false, false),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => p(2, [5, 5, 5, 1], true, false),
        GL_UNSIGNED_INT_8_8_8_8 => p(4, [8, 8, 8, 8], false, false),
        GL_UNSIGNED_INT_8_8_8_8_REV => p(4, [8, 8, 8, 8], true, false),
        GL_UNSIGNED_INT_10_10_10_2 => p(4, [10, 10, 10, 2], false, false),
        GL_UNSIGNED_INT_2_10_10_10_REV => p(4, [10, 10, 10, 2], true, false),
        _ => None,
    }
}

/// A packed type needs a format with as many components
/// (`GL_INVALID_OPERATION` otherwise).
fn check_packed(format: GLenum, ty: GLenum) -> GlResult {
    if let Some(p) = packed(ty) {
        let ok = if p.three {
            format == GL_RGB
        } else {
            matches!(format, GL_RGBA | GL_BGRA)
        };
        if !ok {
            return Err(GlError::InvalidOperation);
        }
    }
    Ok(())
}

/// An 8-bit colour channel as a `bits`-bit one, as Mesa converts it:
/// rounded to nearest for fewer bits, the bits repeated for more (so 255
/// stays all ones).
fn convert_channel(byte: u8, bits: u32) -> u32 {
    let b = u32::from(byte);
    if bits <= 8 {
        let max = (1u32 << bits) - 1;
        (b * max + 127) / 255
    } else {
        (b << (bits - 8)) | (b >> (16 - bits))
    }
}

/// Packs the pixel's 8-bit components (in the format's order).
fn pack(p: &Packed, channels: &[u8]) -> u32 {
    let n = channels.len();
    let mut value = 0u32;
    let mut shift = 0;
    for k in 0..n {
        // Non-_REV types put the first component highest: fill from the last.
        let i = if p.rev { k } else { n - 1 - k };
        let bits = p.bits[i];
        value |= convert_channel(channels[i], bits) << shift;
        shift += bits;
    }
    value
}

fn type_size(ty: GLenum) -> GlResult<usize> {
    if let Some(p) = packed(ty) {
        return Ok(p.bytes);
    }
    Ok(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        GL_BITMAP => return Err(GlError::InvalidEnum),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// Where each row of a w×h transfer starts in client memory.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    pub offset: usize,
    pub stride: usize,
    pub group: usize,
    pub size: usize,
    /// Bytes the transfer touches (0 for an empty one).
    pub total: usize,
}

/// Where a `width` x `height` image of `group`-byte pixels made of
/// `element`-byte values lies in client memory, per the storage modes: the
/// first byte, the row stride, and the bytes touched (0 for an empty image).
/// Shared by every pack and unpack (glReadPixels, glTexImage, ...).
#[derive(Clone, Copy, Debug)]
pub struct Extent {
    pub offset: usize,
    pub stride: usize,
    pub total: usize,
}

/// The [`Extent`] of an image; `GL_INVALID_VALUE` when it could not fit in
/// the address space.
pub fn extent(width: i32, height: i32, group: usize, element: usize, modes: &PixelLayout) -> GlResult<Extent> {
    let row_pixels = if modes.row_length > 0 {
        modes.row_length as u128
    } else {
        width.max(0) as u128
    };
    let a = modes.alignment.max(1) as u128;
    // In u128, so that no size a program can ask for overflows; a layout
    // larger than the address space cannot describe the program's memory.
    let row_bytes = group as u128 * row_pixels;
    let stride = if element as u128 >= a {
        row_bytes
    } else {
        row_bytes.div_ceil(a) * a
    };
    let offset = modes.skip_rows.max(0) as u128 * stride + modes.skip_pixels.max(0) as u128 * group as u128;
    let total = if width <= 0 || height <= 0 {
        0
    } else {
        offset + (height as u128 - 1) * stride + width as u128 * group as u128
    };
    let fits = |v: u128| usize::try_from(v).ok().filter(|&v| v <= isize::MAX as usize);
    let (Some(offset), Some(stride), Some(total)) = (fits(offset), fits(stride), fits(total)) else {
        return Err(GlError::InvalidValue);
    };
    Ok(Extent { offset, stride, total })
}

/// The memory layout of a transfer, per the storage modes.
pub fn layout(width: i32, height: i32, format: GLenum, ty: GLenum, modes: &PixelLayout) -> GlResult<Layout> {
    check_value(width >= 0 && height >= 0)?;
    let (comps, _) = components(format)?;
    let size = type_size(ty)?;
    check_packed(format, ty)?;
    // A packed type's one value is the whole group.
    let group = if packed(ty).is_some() { size } else { comps.len() * size };
    let Extent { offset, stride, total } = extent(width, height, group, size, modes)?;
    Ok(Layout {
        offset,
        stride,
        group,
        size,
        total,
    })
}

/// Checks a `glReadPixels` call against the framebuffer: returns the layout.
pub fn check_read(
    fb: &Framebuffer,
    width: i32,
    height: i32,
    format: GLenum,
    ty: GLenum,
    modes: &PixelLayout,
) -> GlResult<Layout> {
    let l = layout(width, height, format, ty, modes)?;
    let (_, source) = components(format)?;
    match source {
        Source::Depth if !fb.config.depth => Err(GlError::InvalidOperation),
        Source::Stencil if !fb.config.stencil => Err(GlError::InvalidOperation),
        _ => Ok(l),
    }
}

fn store(out: &mut [u8], at: usize, ty: GLenum, unit: f64, raw: Option<u32>, swap: bool) {
    // `unit` is the value in [0, 1] (colours, depth); `raw` an integer
    // value (stencil) that integer types store as is.
    let bytes: Vec<u8> = match ty {
        GL_UNSIGNED_BYTE => vec![raw.map_or((unit * 255.0).round() as u8, |r| r as u8)],
        GL_BYTE => vec![raw.map_or((unit * 127.0).round() as i8, |r| r as i8) as u8],
        GL_UNSIGNED_SHORT => raw
            .map_or((unit * 65535.0).round() as u16, |r| r as u16)
            .to_ne_bytes()
            .to_vec(),
        GL_SHORT => raw
            .map_or((unit * 32767.0).round() as i16, |r| r as i16)
            .to_ne_bytes()
            .to_vec(),
        GL_UNSIGNED_INT => raw
            .map_or((unit * 4294967295.0).round() as u32, |r| r)
            .to_ne_bytes()
            .to_vec(),
        GL_INT => raw
            .map_or((unit * 2147483647.0).round() as i32, |r| r as i32)
            .to_ne_bytes()
            .to_vec(),
        _ => (raw.map_or(unit as f32, |r| r as f32)).to_ne_bytes().to_vec(),
    };
    let n = bytes.len();
    if at + n <= out.len() {
        out[at..at + n].copy_from_slice(&bytes);
        if swap {
            out[at..at + n].reverse();
        }
    }
}

/// `glReadPixels` into `out` (at least `layout.total` bytes). Pixels outside
/// the framebuffer leave `out` untouched.
#[allow(clippy::too_many_arguments)]
pub fn read(
    fb: &Framebuffer,
    buffer: ColorBuffer,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    format: GLenum,
    ty: GLenum,
    modes: &PixelLayout,
    out: &mut [u8],
) -> GlResult {
    let l = check_read(fb, width, height, format, ty, modes)?;
    let (comps, _) = components(format)?;
    let color = fb.color(buffer);
    // Only the rows and columns inside the framebuffer are visited, so a
    // huge rectangle costs no more than the framebuffer.
    let inside = |origin: i32, len: i32, limit: usize| {
        let first = (-i64::from(origin)).clamp(0, i64::from(len));
        let end = (limit as i64 - i64::from(origin)).clamp(first, i64::from(len));
        first as i32..end as i32
    };
    for row in inside(y, height, fb.height) {
        let fy = y as i64 + row as i64;
        for col in inside(x, width, fb.width) {
            let fx = x as i64 + col as i64;
            let idx = fy as usize * fb.width + fx as usize;
            let base = l.offset + row as usize * l.stride + col as usize * l.group;
            let rgba = color.get(idx).copied().unwrap_or(0).to_le_bytes();
            if let Some(p) = packed(ty) {
                let channels: Vec<u8> = comps
                    .iter()
                    .map(|c| match c {
                        Component::R => rgba[0],
                        Component::G => rgba[1],
                        Component::B => rgba[2],
                        _ => rgba[3],
                    })
                    .collect();
                let v = pack(&p, &channels).to_ne_bytes();
                let bytes = if cfg!(target_endian = "little") {
                    &v[..p.bytes]
                } else {
                    &v[4 - p.bytes..]
                };
                if base + p.bytes <= out.len() {
                    out[base..base + p.bytes].copy_from_slice(bytes);
                    if modes.swap_bytes {
                        out[base..base + p.bytes].reverse();
                    }
                }
                continue;
            }
            for (k, c) in comps.iter().enumerate() {
                let at = base + k * l.size;
                let channel = |i: usize| f64::from(rgba[i]) / 255.0;
                let (unit, raw) = match c {
                    Component::R => (channel(0), None),
                    Component::G => (channel(1), None),
                    Component::B => (channel(2), None),
                    Component::A => (channel(3), None),
                    Component::L => ((channel(0) + channel(1) + channel(2)).min(1.0), None),
                    Component::Depth => (f64::from(fb.depth[idx]) / f64::from(DEPTH_MAX), None),
                    Component::Stencil => (0.0, Some(u32::from(fb.stencil[idx]))),
                };
                // Exact byte values for the common case.
                if ty == GL_UNSIGNED_BYTE && raw.is_none() && !matches!(c, Component::L | Component::Depth) {
                    let i = match c {
                        Component::R => 0,
                        Component::G => 1,
                        Component::B => 2,
                        _ => 3,
                    };
                    if at < out.len() {
                        out[at] = rgba[i];
                    }
                } else {
                    store(out, at, ty, unit, raw, modes.swap_bytes);
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_stride_follows_alignment() {
        let m = PixelLayout::default();
        let l = layout(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &m).unwrap();
        assert_eq!((l.stride, l.total), (12, 12 + 9));
        let m1 = PixelLayout { alignment: 1, ..m };
        assert_eq!(layout(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &m1).unwrap().stride, 9);
        let skip = PixelLayout {
            skip_rows: 1,
            skip_pixels: 2,
            row_length: 5,
            ..m
        };
        let l = layout(1, 1, GL_RGBA, GL_FLOAT, &skip).unwrap();
        assert_eq!(l.offset, 5 * 16 + 2 * 16);
    }

    #[test]
    fn store_modes_validate() {
        let mut p = PixelStore::default();
        assert_eq!(p.set(GL_PACK_ALIGNMENT, 3), Err(GlError::InvalidValue));
        assert_eq!(p.set(GL_PACK_ROW_LENGTH, -1), Err(GlError::InvalidValue));
        assert_eq!(p.set(GL_TEXTURE_2D, 1), Err(GlError::InvalidEnum));
        p.set(GL_UNPACK_ALIGNMENT, 1).unwrap();
        assert_eq!(p.unpack.alignment, 1);
    }
}
