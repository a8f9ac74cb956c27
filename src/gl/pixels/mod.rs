//! Pixel rectangles: the storage modes (OpenGL 1.5 §3.6.1), the one path
//! between client memory and rows of colours, depths and indices that
//! every pixel command takes ([`format`], [`client`], [`unpack`], [`pack`]),
//! pixel transfer ([`transfer`]), `glReadPixels` (§4.3.2, here) and
//! `glDrawPixels`/`glCopyPixels` ([`rect`]).

pub mod client;
pub mod format;
pub mod pack;
pub mod rect;
pub mod transfer;
pub mod unpack;

use super::error::{GlError, GlResult, check_value};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::{ColorBuffer, DEPTH_MAX, Framebuffer};
pub use client::ClientImage;
use format::Kind;
use pack::ColorSource;
use transfer::TransferOps;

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

/// Checks a `glReadPixels` call against the framebuffer: the client image
/// it writes. `GL_INVALID_OPERATION` for colour indices (an RGBA context)
/// and for depth or stencil the framebuffer lacks (`GL_DEPTH_STENCIL`
/// needs both).
pub fn check_read(
    fb: &Framebuffer,
    width: i32,
    height: i32,
    format: GLenum,
    ty: GLenum,
    modes: &PixelLayout,
) -> GlResult<ClientImage> {
    check_value(width >= 0 && height >= 0)?;
    let image = ClientImage::new(width, height, format, ty, modes)?;
    match image.format.kind {
        Kind::Index => Err(GlError::InvalidOperation),
        Kind::Depth if !fb.config.depth => Err(GlError::InvalidOperation),
        Kind::Stencil if !fb.config.stencil => Err(GlError::InvalidOperation),
        Kind::DepthStencil if !(fb.config.depth && fb.config.stencil) => Err(GlError::InvalidOperation),
        _ => Ok(image),
    }
}

/// The rows and columns of a `len`-long run starting at `origin` that lie
/// inside `0..limit`, as offsets into the run.
pub fn inside(origin: i32, len: usize, limit: usize) -> std::ops::Range<usize> {
    let len = len as i64;
    let first = (-i64::from(origin)).clamp(0, len);
    let end = (limit as i64 - i64::from(origin)).clamp(first, len);
    first as usize..end as usize
}

/// Rows of colours, depths or indices (one filled at a time).
#[derive(Default)]
pub struct Rows {
    pub colors: Vec<[f32; 4]>,
    pub depths: Vec<f32>,
    pub indices: Vec<i64>,
}

/// Reads `cols` (offsets from column `x0`, inside the framebuffer) of
/// framebuffer row `y` as `kind`, through the pixel-transfer operations
/// `ops` (None: none apply).
#[allow(clippy::too_many_arguments)]
pub fn read_row(
    fb: &Framebuffer,
    buffer: ColorBuffer,
    kind: Kind,
    x0: i32,
    y: usize,
    cols: std::ops::Range<usize>,
    ops: Option<&TransferOps>,
    rows: &mut Rows,
) {
    let start = y * fb.width + x0.max(0) as usize;
    let idx = |c: usize| start + c;
    match kind {
        Kind::Color | Kind::Index => {
            let color = fb.color(buffer);
            rows.colors.clear();
            rows.colors.extend(cols.map(|c| {
                let b = color.get(idx(c)).copied().unwrap_or(0).to_le_bytes();
                b.map(|v| f32::from(v) / 255.0)
            }));
            if let Some(ops) = ops {
                ops.colors(&mut rows.colors);
            }
        }
        Kind::Depth => {
            rows.depths.clear();
            rows.depths
                .extend(cols.map(|c| fb.depth.get(idx(c)).map_or(0.0, |&d| d / DEPTH_MAX as f32)));
            if let Some(ops) = ops {
                ops.depths(&mut rows.depths);
            }
        }
        Kind::Stencil | Kind::DepthStencil => {
            rows.indices.clear();
            rows.indices
                .extend(cols.map(|c| i64::from(fb.stencil.get(idx(c)).copied().unwrap_or(0))));
            if let Some(ops) = ops {
                ops.stencil(&mut rows.indices);
            }
        }
    }
}

/// One framebuffer row's depths (`cols` from column `x0`) as 24-bit
/// depth-buffer units, through depth scale and bias when they change
/// anything (`GL_DEPTH_STENCIL` reads and draws).
pub(crate) fn depth_units(
    fb: &Framebuffer,
    x0: i32,
    y: usize,
    cols: std::ops::Range<usize>,
    ops: &TransferOps,
    out: &mut Vec<u32>,
) {
    let start = y * fb.width + x0.max(0) as usize;
    let raw = cols.map(|c| fb.depth.get(start + c).copied().unwrap_or(0.0));
    out.clear();
    if ops.depth_unchanged() {
        out.extend(raw.map(|d| d as u32));
    } else {
        out.extend(raw.map(|d| scaled_depth_units(d / DEPTH_MAX as f32, ops)));
    }
}

/// A depth in [0, 1] through depth scale and bias (clamped), in
/// depth-buffer units, truncated as Mesa packs a 24-bit depth.
pub(crate) fn scaled_depth_units(d: f32, ops: &TransferOps) -> u32 {
    let mut v = [d];
    ops.depths(&mut v);
    (f64::from(v[0]) * f64::from(DEPTH_MAX)) as u32
}

/// `glReadPixels` into `out` (at least `image.total` bytes), the pixel
/// transfer `ops` applied. Pixels outside the framebuffer leave `out`
/// untouched.
#[allow(clippy::too_many_arguments)]
pub fn read(
    fb: &Framebuffer,
    buffer: ColorBuffer,
    x: i32,
    y: i32,
    image: &ClientImage,
    ops: &TransferOps,
    out: &mut [u8],
) {
    // Only the rows and columns inside the framebuffer are visited, so a
    // huge rectangle costs no more than the framebuffer.
    let cols = inside(x, image.width, fb.width);
    let kind = image.format.kind;
    // With no transfer, colours are packed from the buffer's bytes
    // exactly; depth keeps its 24 bits (in f64) either way.
    let color_ops = (!ops.colors_unchanged()).then_some(ops);
    let source = if color_ops.is_some() {
        ColorSource::Float
    } else {
        ColorSource::Bytes
    };
    let mut rows = Rows::default();
    let mut depths = Vec::new();
    let mut units = Vec::new();
    for row in inside(y, image.height, fb.height) {
        let fy = (i64::from(y) + row as i64) as usize;
        let first = cols.start;
        let x0 = x + first as i32;
        let range = 0..cols.len();
        match kind {
            Kind::Depth => {
                let start = fy * fb.width + x0 as usize;
                depths.clear();
                let m = &ops.mode;
                let scaled = m.depth_scale != 1.0 || m.depth_bias != 0.0;
                depths.extend(range.map(|c| {
                    let d = f64::from(fb.depth.get(start + c).copied().unwrap_or(0.0)) / f64::from(DEPTH_MAX);
                    if scaled {
                        f64::from(d as f32 * m.depth_scale + m.depth_bias)
                    } else {
                        d
                    }
                }));
                image.pack_depths(row, first, &depths, scaled, out);
            }
            Kind::Stencil => {
                read_row(fb, buffer, kind, x0, fy, range, Some(ops), &mut rows);
                image.pack_indices(row, first, &rows.indices, out);
            }
            Kind::DepthStencil => {
                // Depth as a depth read, stencil as a stencil read, packed
                // together (EXT_packed_depth_stencil).
                depth_units(fb, x0, fy, range.clone(), ops, &mut units);
                read_row(fb, buffer, Kind::Stencil, x0, fy, range, Some(ops), &mut rows);
                image.pack_depth_stencil(row, first, &units, &rows.indices, out);
            }
            _ => {
                read_row(fb, buffer, kind, x0, fy, range, color_ops, &mut rows);
                image.pack_colors(row, first, &rows.colors, source, out);
            }
        }
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_stride_follows_alignment() {
        let m = PixelLayout::default();
        let l = ClientImage::new(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &m).unwrap();
        assert_eq!((l.stride, l.total), (12, 12 + 9));
        let m1 = PixelLayout { alignment: 1, ..m };
        assert_eq!(ClientImage::new(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &m1).unwrap().stride, 9);
        let skip = PixelLayout {
            skip_rows: 1,
            skip_pixels: 2,
            row_length: 5,
            ..m
        };
        let l = ClientImage::new(1, 1, GL_RGBA, GL_FLOAT, &skip).unwrap();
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
