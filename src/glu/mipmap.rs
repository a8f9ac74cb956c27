//! GLU's image scaling and mipmap builders, with SGI GLU 1.3's arithmetic:
//! `gluScaleImage`, `gluBuild1DMipmaps`, `gluBuild2DMipmaps`,
//! `gluBuild1DMipmapLevels`, `gluBuild2DMipmapLevels` and
//! `gluBuild3DMipmapLevels`.
//!
//! SGI's GLU has two filters, and both are reproduced to the bit so that
//! the levels a program gets are the ones it gets from Mesa's libGLU:
//! - the **16-bit path** (`gluScaleImage`, the 1D builders, `GL_BITMAP`
//!   data): the image is widened to 16-bit components, box-filtered with
//!   coverage weights (wrapping around at the edges, rounded) and narrowed
//!   again; the 1D levels are uploaded as `GL_UNSIGNED_SHORT`;
//! - the **typed path** (the 2D builders): a non-power-of-two image is
//!   box-filtered in its own type (truncated, clamped at the edges), and
//!   each smaller level is the mean of 2×2 (or 2×1) texels of the one
//!   above, uploaded in the client's format and type; the 3D builder
//!   averages 2×2×2 blocks (fewer along dimensions that reached 1) in
//!   double precision (single for packed types), truncated.
//!
//! Sizes: `gluBuild*Mipmaps` rescale to the nearest power of two (SGI's
//! rounding: 3·2ⁿ⁻¹ and above goes up) that the GL's proxy texture accepts.

use crate::abi::gl::*;
use crate::abi::glu::{GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY};
use crate::abi::types::GLenum;

/// A GLU error code (`GLU_INVALID_VALUE`, ...), as the functions return it.
pub type GluResult<T = ()> = Result<T, GLenum>;

/// The largest scratch image the builders allocate (bytes): larger images
/// report `GLU_OUT_OF_MEMORY` instead of exhausting memory.
const MAX_SCRATCH: usize = 1 << 30;

/// Pixel storage modes, as GLU reads them from the GL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StoreModes {
    pub alignment: i32,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub lsb_first: bool,
    pub swap_bytes: bool,
    pub skip_images: i32,
    pub image_height: i32,
}

impl Default for StoreModes {
    fn default() -> Self {
        StoreModes {
            alignment: 4,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            lsb_first: false,
            swap_bytes: false,
            skip_images: 0,
            image_height: 0,
        }
    }
}

/// The GL calls the builders make.
pub trait TexSink {
    fn unpack_modes(&self) -> StoreModes;
    fn pack_modes(&self) -> StoreModes;
    fn set_unpack_modes(&self, m: &StoreModes);
    /// `glTexImage1D` when `size.1` is 0, else `glTexImage2D`, with the
    /// unpack modes set so that `data` is read tightly packed (empty
    /// `data`: a null pointer).
    #[allow(clippy::too_many_arguments)]
    fn tex_image(
        &self,
        target: GLenum,
        level: i32,
        internal: i32,
        size: (i32, i32),
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    );
    /// `glTexImage3D`, with the unpack modes set as for [`Self::tex_image`].
    #[allow(clippy::too_many_arguments)]
    fn tex_image_3d(
        &self,
        target: GLenum,
        level: i32,
        internal: i32,
        size: (i32, i32, i32),
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    );
    /// `GL_TEXTURE_WIDTH` of level 1 of the proxy target `proxy`.
    fn proxy_width(&self, proxy: GLenum) -> i32;
    fn max_texture_size(&self) -> i32;
}

/// An element type of client data.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Elem {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
}

impl Elem {
    fn size(self) -> usize {
        match self {
            Elem::U8 | Elem::I8 => 1,
            Elem::U16 | Elem::I16 => 2,
            _ => 4,
        }
    }
}

/// A packed pixel type: its word size, the widths of its fields in the
/// order of the format's components, and whether the first component sits
/// in the least significant bits (the `_REV` types).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Packed {
    bytes: usize,
    widths: [u32; 4],
    count: usize,
    rev: bool,
}

/// A client type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Type {
    Bitmap,
    Plain(Elem),
    Packed(Packed),
}

fn client_type(ty: GLenum) -> Option<Type> {
    let p = |bytes, w: &[u32], rev| {
        let mut widths = [0; 4];
        widths[..w.len()].copy_from_slice(w);
        Some(Type::Packed(Packed {
            bytes,
            widths,
            count: w.len(),
            rev,
        }))
    };
    match ty {
        GL_BITMAP => Some(Type::Bitmap),
        GL_UNSIGNED_BYTE => Some(Type::Plain(Elem::U8)),
        GL_BYTE => Some(Type::Plain(Elem::I8)),
        GL_UNSIGNED_SHORT => Some(Type::Plain(Elem::U16)),
        GL_SHORT => Some(Type::Plain(Elem::I16)),
        GL_UNSIGNED_INT => Some(Type::Plain(Elem::U32)),
        GL_INT => Some(Type::Plain(Elem::I32)),
        GL_FLOAT => Some(Type::Plain(Elem::F32)),
        GL_UNSIGNED_BYTE_3_3_2 => p(1, &[3, 3, 2], false),
        GL_UNSIGNED_BYTE_2_3_3_REV => p(1, &[3, 3, 2], true),
        GL_UNSIGNED_SHORT_5_6_5 => p(2, &[5, 6, 5], false),
        GL_UNSIGNED_SHORT_5_6_5_REV => p(2, &[5, 6, 5], true),
        GL_UNSIGNED_SHORT_4_4_4_4 => p(2, &[4, 4, 4, 4], false),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => p(2, &[4, 4, 4, 4], true),
        GL_UNSIGNED_SHORT_5_5_5_1 => p(2, &[5, 5, 5, 1], false),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => p(2, &[5, 5, 5, 1], true),
        GL_UNSIGNED_INT_8_8_8_8 => p(4, &[8, 8, 8, 8], false),
        GL_UNSIGNED_INT_8_8_8_8_REV => p(4, &[8, 8, 8, 8], true),
        GL_UNSIGNED_INT_10_10_10_2 => p(4, &[10, 10, 10, 2], false),
        GL_UNSIGNED_INT_2_10_10_10_REV => p(4, &[10, 10, 10, 2], true),
        _ => None,
    }
}

fn legal_format(format: GLenum) -> bool {
    matches!(
        format,
        GL_COLOR_INDEX
            | GL_STENCIL_INDEX
            | GL_DEPTH_COMPONENT
            | GL_RED
            | GL_GREEN
            | GL_BLUE
            | GL_ALPHA
            | GL_RGB
            | GL_RGBA
            | GL_LUMINANCE
            | GL_LUMINANCE_ALPHA
            | GL_BGR
            | GL_BGRA
    )
}

/// Components of a format (a packed type's count is its own).
fn format_components(format: GLenum) -> usize {
    match format {
        GL_RGB | GL_BGR => 3,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGBA | GL_BGRA => 4,
        _ => 1,
    }
}

fn is_index(format: GLenum) -> bool {
    matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX)
}

/// A packed type fits the formats with its number of components.
fn packed_fits(format: GLenum, ty: Type) -> bool {
    match ty {
        Type::Packed(p) if p.count == 3 => format == GL_RGB,
        Type::Packed(_) => matches!(format, GL_RGBA | GL_BGRA),
        _ => true,
    }
}

/// The argument checks every builder makes first.
fn check_args(format: GLenum, ty: GLenum) -> GluResult<Type> {
    let t = client_type(ty).filter(|_| legal_format(format) && format != GL_STENCIL_INDEX);
    let t = t.ok_or(GLU_INVALID_ENUM)?;
    if !packed_fits(format, t) {
        return Err(GLU_INVALID_OPERATION);
    }
    Ok(t)
}

/// SGI's `computeLog`: log2 of a power of two, -1 for anything else.
fn exact_log2(v: i32) -> i32 {
    if v > 0 && v & (v - 1) == 0 {
        v.trailing_zeros() as i32
    } else {
        -1
    }
}

/// SGI's "nearest" power of two: up from 3·2ⁿ⁻¹, down below it.
fn nearest_power(v: i32) -> i32 {
    let mut v = v.max(1) as u32;
    let mut i = 1i32;
    loop {
        if v == 1 {
            return i;
        }
        if v == 3 {
            return i.saturating_mul(4);
        }
        v >>= 1;
        i = i.saturating_mul(2);
    }
}

/// Where a client image's pixels are, from the storage modes.
#[derive(Clone, Copy, Debug)]
struct Layout {
    /// Components per pixel group (1 for packed types).
    components: usize,
    elem: usize,
    group: usize,
    /// Bytes from one row to the next.
    row: usize,
    /// Offset of the first pixel.
    start: usize,
    swap: bool,
}

fn layout(width: usize, format: GLenum, ty: Type, m: &StoreModes) -> Layout {
    let (components, elem) = match ty {
        Type::Packed(p) => (1, p.bytes),
        Type::Plain(e) => (format_components(format), e.size()),
        Type::Bitmap => (format_components(format), 1),
    };
    let group = components * elem;
    let per_line = if m.row_length > 0 { m.row_length as usize } else { width };
    let align = m.alignment.max(1) as usize;
    let mut row = if ty == Type::Bitmap {
        (per_line * components).div_ceil(8)
    } else {
        per_line * group
    };
    if row % align != 0 {
        row += align - row % align;
    }
    let skip_rows = m.skip_rows.max(0) as usize;
    let skip_pixels = m.skip_pixels.max(0) as usize;
    let start = if ty == Type::Bitmap {
        skip_rows * row + skip_pixels * components / 8
    } else {
        skip_rows * row + skip_pixels * group
    };
    Layout {
        components,
        elem,
        group,
        row,
        start,
        swap: m.swap_bytes && elem > 1,
    }
}

/// The bytes a client image of `width × height` occupies under `m` (what
/// the builders read, or `gluScaleImage` writes), or `None` when it is
/// too large to address.
pub fn image_extent(width: i32, height: i32, format: GLenum, ty: GLenum, m: &StoreModes) -> Option<usize> {
    let t = client_type(ty)?;
    if width <= 0 || height <= 0 {
        return Some(0);
    }
    let (w, h) = (width as u64, height as u64);
    let l = layout(width as usize, format, t, m);
    let last_row = if t == Type::Bitmap {
        let bits = (m.skip_pixels.max(0) as u64 * l.components as u64) % 8 + w * l.components as u64;
        bits.div_ceil(8)
    } else {
        w * l.group as u64
    };
    let total = l.start as u64 + (h - 1) * l.row as u64 + last_row;
    usize::try_from(total).ok().filter(|&n| n <= isize::MAX as usize)
}

/// The bytes a client volume of `width × height × depth` occupies under
/// the unpack modes `m` (image height and skipped images included).
pub fn volume_extent(size: (i32, i32, i32), format: GLenum, ty: GLenum, m: &StoreModes) -> Option<usize> {
    let (w, h, d) = size;
    if w <= 0 || h <= 0 || d <= 0 {
        return Some(0);
    }
    let per_image = i64::from(if m.image_height > 0 { m.image_height } else { h });
    // The volume read as one tall image: whole images before the last.
    let rows = (i64::from(m.skip_images.max(0)) + i64::from(d) - 1) * per_image + i64::from(h);
    image_extent(w, i32::try_from(rows).ok()?, format, ty, m)
}

/// A zeroed scratch buffer of `n` elements, or `GLU_OUT_OF_MEMORY`.
fn scratch<T: Clone + Default>(n: usize) -> GluResult<Vec<T>> {
    let bytes = n.checked_mul(std::mem::size_of::<T>()).ok_or(GLU_OUT_OF_MEMORY)?;
    if bytes > MAX_SCRATCH {
        return Err(GLU_OUT_OF_MEMORY);
    }
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GLU_OUT_OF_MEMORY)?;
    v.resize(n, T::default());
    Ok(v)
}

/// `n` bytes at `at`, byte-reversed when `swap`.
fn word(data: &[u8], at: usize, n: usize, swap: bool) -> u32 {
    let mut b = [0u8; 4];
    if let Some(src) = data.get(at..at + n) {
        b[..n].copy_from_slice(src);
    }
    if swap {
        b[..n].reverse();
    }
    match n {
        1 => u32::from(b[0]),
        2 => u32::from(u16::from_ne_bytes([b[0], b[1]])),
        _ => u32::from_ne_bytes(b),
    }
}

/// The value of one element, exactly.
fn element(data: &[u8], at: usize, e: Elem, swap: bool) -> f64 {
    let w = word(data, at, e.size(), swap);
    match e {
        Elem::U8 | Elem::U16 | Elem::U32 => f64::from(w),
        Elem::I8 => f64::from(w as u8 as i8),
        Elem::I16 => f64::from(w as u16 as i16),
        Elem::I32 => f64::from(w as i32),
        Elem::F32 => f64::from(f32::from_bits(w)),
    }
}

/// Writes `v` as element type `e` in native byte order (C's conversion:
/// truncated towards zero).
fn put_element(out: &mut [u8], at: usize, e: Elem, v: f64) {
    let n = e.size();
    let bytes: [u8; 4] = match e {
        Elem::U8 => [c_to_int(v) as u8, 0, 0, 0],
        Elem::I8 => [c_to_int(v) as i8 as u8, 0, 0, 0],
        Elem::U16 => {
            let h = (c_to_int(v) as u16).to_ne_bytes();
            [h[0], h[1], 0, 0]
        }
        Elem::I16 => {
            let h = (c_to_int(v) as i16).to_ne_bytes();
            [h[0], h[1], 0, 0]
        }
        Elem::U32 => (c_to_int(v) as u32).to_ne_bytes(),
        Elem::I32 => (c_to_int(v) as i32).to_ne_bytes(),
        Elem::F32 => (v as f32).to_ne_bytes(),
    };
    if let Some(dst) = out.get_mut(at..at + n) {
        dst.copy_from_slice(&bytes[..n]);
    }
}

/// A float converted to an integer type as x86-64 C code does it: truncated
/// through a 64-bit integer (the low bits kept).
fn c_to_int(v: f64) -> i64 {
    if v.is_nan() { i64::MIN } else { v as i64 }
}

impl Packed {
    /// Shift of component `k`'s field.
    fn shift(&self, k: usize) -> u32 {
        let w = &self.widths[..self.count];
        if self.rev {
            w[..k].iter().sum()
        } else {
            (8 * self.bytes as u32) - w[..=k].iter().sum::<u32>()
        }
    }

    fn max(&self, k: usize) -> u32 {
        (1u32 << self.widths[k]) - 1
    }

    /// The components in [0, 1] (SGI's `extract*`: field / (2ⁿ − 1)).
    fn extract(&self, data: &[u8], at: usize, swap: bool) -> [f32; 4] {
        let w = word(data, at, self.bytes, swap);
        let mut c = [0.0f32; 4];
        for (k, v) in c.iter_mut().enumerate().take(self.count) {
            let field = (w >> self.shift(k)) & self.max(k);
            *v = (f64::from(field as f32) / f64::from(self.max(k))) as f32;
        }
        c
    }

    /// Packs components in [0, 1] into a word (SGI's `shove*`: rounded).
    fn shove(&self, c: &[f32; 4]) -> u32 {
        // 2_3_3_REV multiplies in double precision, the others in float.
        let double = self.bytes == 1 && self.rev;
        let mut w = 0u32;
        for (k, &v) in c.iter().enumerate().take(self.count) {
            let scaled = if double {
                f64::from(v) * f64::from(self.max(k))
            } else {
                f64::from(v * self.max(k) as f32)
            };
            let field = c_to_int(scaled + 0.5) as u32;
            w |= (field << self.shift(k)) & (self.max(k) << self.shift(k));
        }
        w
    }

    fn put(&self, out: &mut [u8], at: usize, word: u32, swap: bool) {
        let mut b = match self.bytes {
            1 => vec![word as u8],
            2 => (word as u16).to_ne_bytes().to_vec(),
            _ => word.to_ne_bytes().to_vec(),
        };
        if swap {
            b.reverse();
        }
        if let Some(dst) = out.get_mut(at..at + b.len()) {
            dst.copy_from_slice(&b);
        }
    }
}

/// SGI's `fill_image`: the client image as 16-bit components (pixel by
/// pixel, `components` each), applying the unpack modes.
fn fill_image(
    m: &StoreModes,
    width: usize,
    height: usize,
    format: GLenum,
    ty: Type,
    data: &[u8],
) -> GluResult<Vec<u16>> {
    let l = layout(width, format, ty, m);
    let cmpts = format_components(format);
    let index = is_index(format);
    let mut out = scratch::<u16>(width * height * cmpts)?;
    let mut o = 0;
    for row in 0..height {
        let start = l.start + row * l.row;
        match ty {
            Type::Bitmap => {
                let mut bit = (m.skip_pixels.max(0) as usize * l.components) % 8;
                let mut at = start;
                for _ in 0..width * l.components {
                    let byte = data.get(at).copied().unwrap_or(0);
                    let mask = if m.lsb_first { 1 << bit } else { 1 << (7 - bit) };
                    out[o] = match (byte & mask != 0, index) {
                        (false, _) => 0,
                        (true, true) => 1,
                        (true, false) => 65535,
                    };
                    o += 1;
                    bit += 1;
                    if bit == 8 {
                        bit = 0;
                        at += 1;
                    }
                }
            }
            Type::Packed(p) => {
                for x in 0..width {
                    let c = p.extract(data, start + x * l.group, l.swap);
                    for v in c.iter().take(p.count) {
                        out[o] = (v * 65535.0) as u16;
                        o += 1;
                    }
                }
            }
            Type::Plain(e) => {
                for x in 0..width * l.components {
                    let v = element(data, start + x * l.elem, e, l.swap);
                    out[o] = widen(v, e, index);
                    o += 1;
                }
            }
        }
    }
    Ok(out)
}

/// One element widened to 16 bits (SGI's approximations: ×257 for bytes,
/// ×516 for signed bytes, ×2 for shorts, the top bits of 32-bit values),
/// wrapping as C's conversions to `GLushort` do.
fn widen(v: f64, e: Elem, index: bool) -> u16 {
    let i = v as i64;
    if index {
        return match e {
            Elem::F32 => (v as f32) as i64 as u16,
            _ => i as u16,
        };
    }
    match e {
        Elem::U8 => (i * 257) as u16,
        Elem::I8 => (i * 516) as u16,
        Elem::U16 => i as u16,
        Elem::I16 => (i * 2) as u16,
        Elem::U32 => (i >> 16) as u16,
        Elem::I32 => (i >> 15) as u16,
        Elem::F32 => (65535.0 * v as f32) as i64 as u16,
    }
}

/// SGI's `empty_image`: 16-bit components into the client's format and
/// type under the pack modes `m`.
fn empty_image(m: &StoreModes, width: usize, height: usize, format: GLenum, ty: Type, img: &[u16], out: &mut [u8]) {
    let l = layout(width, format, ty, m);
    let index = is_index(format);
    let mut i = 0;
    for row in 0..height {
        let start = l.start + row * l.row;
        match ty {
            Type::Bitmap => {
                let mut bit = (m.skip_pixels.max(0) as usize * l.components) % 8;
                let mut at = start;
                for _ in 0..width * l.components {
                    let v = img.get(i).copied().unwrap_or(0);
                    let set = if index { v & 1 != 0 } else { v > 32767 };
                    let mask = if m.lsb_first { 1u8 << bit } else { 1u8 << (7 - bit) };
                    if let Some(b) = out.get_mut(at) {
                        if set {
                            *b |= mask;
                        } else {
                            *b &= !mask;
                        }
                    }
                    i += 1;
                    bit += 1;
                    if bit == 8 {
                        bit = 0;
                        at += 1;
                    }
                }
            }
            Type::Packed(p) => {
                for x in 0..width {
                    let mut c = [0.0f32; 4];
                    for v in c.iter_mut().take(p.count) {
                        *v = (f64::from(img.get(i).copied().unwrap_or(0)) / 65535.0) as f32;
                        i += 1;
                    }
                    p.put(out, start + x * l.group, p.shove(&c), l.swap);
                }
            }
            Type::Plain(e) => {
                for x in 0..width * l.components {
                    let v = u32::from(img.get(i).copied().unwrap_or(0));
                    i += 1;
                    let at = start + x * l.elem;
                    let value = if index {
                        f64::from(v)
                    } else {
                        match e {
                            Elem::U8 => f64::from(v >> 8),
                            Elem::I8 => f64::from(v >> 9),
                            Elem::U16 => f64::from(v),
                            Elem::I16 => f64::from(v >> 1),
                            Elem::U32 => f64::from(v * 65537),
                            Elem::I32 => f64::from((v * 65537) / 2),
                            Elem::F32 => f64::from(v as f32 / 65535.0),
                        }
                    };
                    put_element(out, at, e, value);
                    if l.swap {
                        out[at..at + l.elem].reverse();
                    }
                }
            }
        }
    }
}

/// The input pixels under output pixel `i` of a box filter from `n_in` to
/// `n_out` pixels, as (index, coverage), with SGI's single-precision
/// edges and wrapping at the ends.
fn box_pieces(n_in: usize, n_out: usize, i: usize) -> Vec<(usize, f32)> {
    let conv = n_in as f32 / n_out as f32;
    let centre = (f64::from(conv) * (i as f64 + 0.5)) as f32;
    let (low, high) = if n_in > n_out {
        let half = conv / 2.0;
        (centre - half, centre + half)
    } else {
        ((f64::from(centre) - 0.5) as f32, (f64::from(centre) + 0.5) as f32)
    };
    let mut v = Vec::new();
    let mut pos = low;
    let mut whole = f64::from(pos).floor() as i64;
    while pos < high {
        let index = (whole + n_in as i64).rem_euclid(n_in as i64) as usize;
        let next = (whole + 1) as f32;
        let part = if high < next { high - pos } else { next - pos };
        v.push((index, part));
        whole += 1;
        pos = whole as f32;
    }
    v
}

/// SGI's `scaleInternal3D`: 16-bit components box-filtered from `size`
/// to `out` voxels (coverage-weighted, wrapping at the edges, rounded).
/// Unlike the 2D filter it has no special case for exact halvings.
fn scale_16_3d(c: usize, size: (usize, usize, usize), src: &[u16], out: (usize, usize, usize)) -> GluResult<Vec<u16>> {
    let (win, hin, din) = size;
    let (wout, hout, dout) = out;
    let mut dst = scratch::<u16>(volume_len(out, c)?)?;
    let xs: Vec<_> = (0..wout).map(|j| box_pieces(win, wout, j)).collect();
    let ys: Vec<_> = (0..hout).map(|i| box_pieces(hin, hout, i)).collect();
    let mut at = 0;
    for d in 0..dout {
        let zs = box_pieces(din, dout, d);
        for y_pieces in &ys {
            for x_pieces in &xs {
                let mut totals = [0.0f32; 4];
                let mut volume = 0.0f32;
                for &(zi, zp) in &zs {
                    for &(yi, yp) in y_pieces {
                        for &(xi, xp) in x_pieces {
                            let percent = xp * yp * zp;
                            volume += percent;
                            let from = (xi + yi * win + zi * win * hin) * c;
                            for (k, t) in totals.iter_mut().enumerate().take(c) {
                                *t += f32::from(src[from + k]) * percent;
                            }
                        }
                    }
                }
                for (k, t) in totals.iter().enumerate().take(c) {
                    let v = (f64::from(*t) + 0.5) / f64::from(volume);
                    dst[at + k] = c_to_int(v) as u16;
                }
                at += c;
            }
        }
    }
    Ok(dst)
}

/// `w × h × d × k`, or `GLU_OUT_OF_MEMORY` when it does not fit a `usize`.
fn volume_len(size: (usize, usize, usize), k: usize) -> GluResult<usize> {
    size.0
        .checked_mul(size.1)
        .and_then(|n| n.checked_mul(size.2))
        .and_then(|n| n.checked_mul(k))
        .ok_or(GLU_OUT_OF_MEMORY)
}

/// SGI's `gluScaleImage3D` as `gluBuild3DMipmaps` uses it: the client
/// volume (under the unpack modes `m`) read as 16-bit components, scaled
/// to `out`, and written back in its own type, tightly packed.
fn scale_volume(
    m: &StoreModes,
    format: GLenum,
    ty: Type,
    size: (usize, usize, usize),
    data: &[u8],
    out: (usize, usize, usize),
) -> GluResult<Vec<u8>> {
    let (w, h, _) = size;
    let c = format_components(format);
    let slice_len = volume_len((w, h, 1), c)?;
    let mut before = scratch::<u16>(volume_len(size, c)?)?;
    let l = layout(w, format, ty, m);
    let per_image = if m.image_height > 0 { m.image_height as usize } else { h };
    let image_bytes = per_image.saturating_mul(l.row);
    let first = (m.skip_images.max(0) as usize).saturating_mul(image_bytes);
    for (z, dst) in before.chunks_exact_mut(slice_len).enumerate() {
        let at = first.saturating_add(z.saturating_mul(image_bytes));
        let slice = data.get(at..).unwrap_or(&[]);
        dst.copy_from_slice(&fill_image(m, w, h, format, ty, slice)?);
    }
    let after = scale_16_3d(c, size, &before, out)?;
    let group = Pixels::new(format, ty).group();
    let mut bytes = scratch::<u8>(volume_len(out, group)?)?;
    let tight = StoreModes {
        alignment: 1,
        ..StoreModes::default()
    };
    // A tight volume is one image of height × depth rows.
    empty_image(&tight, out.0, out.1 * out.2, format, ty, &after, &mut bytes);
    Ok(bytes)
}

/// SGI's `scale_internal`: 16-bit components box-filtered from
/// `win × hin` to `wout × hout` (coverage-weighted, wrapping at the edges,
/// rounded); an exact halving is the rounded mean of 2×2 blocks.
fn scale_16(c: usize, win: usize, hin: usize, src: &[u16], wout: usize, hout: usize) -> GluResult<Vec<u16>> {
    let mut out = scratch::<u16>(wout * hout * c)?;
    if win == wout * 2 && hin == hout * 2 {
        for i in 0..hout {
            for j in 0..wout {
                for k in 0..c {
                    let at = |x: usize, y: usize| u32::from(src[(y * win + x) * c + k]);
                    let (x, y) = (2 * j, 2 * i);
                    let sum = at(x, y) + at(x + 1, y) + at(x, y + 1) + at(x + 1, y + 1);
                    out[(i * wout + j) * c + k] = ((sum + 2) / 4) as u16;
                }
            }
        }
        return Ok(out);
    }
    for i in 0..hout {
        let ys = box_pieces(hin, hout, i);
        for j in 0..wout {
            let xs = box_pieces(win, wout, j);
            let mut totals = [0.0f32; 4];
            let mut area = 0.0f32;
            for &(yi, yp) in &ys {
                for &(xi, xp) in &xs {
                    let percent = xp * yp;
                    area += percent;
                    let at = (xi + yi * win) * c;
                    for (k, t) in totals.iter_mut().enumerate().take(c) {
                        *t += f32::from(src[at + k]) * percent;
                    }
                }
            }
            for (k, t) in totals.iter().enumerate().take(c) {
                let v = (f64::from(*t) + 0.5) / f64::from(area);
                out[(i * wout + j) * c + k] = c_to_int(v) as u16;
            }
        }
    }
    Ok(out)
}

/// How the typed path reads and writes one pixel group of a client type.
#[derive(Clone, Copy, Debug)]
struct Pixels {
    ty: Type,
    /// Components read per group.
    n: usize,
    elem: usize,
}

impl Pixels {
    fn new(format: GLenum, ty: Type) -> Pixels {
        match ty {
            Type::Packed(p) => Pixels {
                ty,
                n: p.count,
                elem: p.bytes,
            },
            Type::Plain(e) => Pixels {
                ty,
                n: format_components(format),
                elem: e.size(),
            },
            Type::Bitmap => Pixels { ty, n: 0, elem: 1 },
        }
    }

    fn group(&self) -> usize {
        match self.ty {
            Type::Packed(p) => p.bytes,
            _ => self.n * self.elem,
        }
    }

    /// The group at `at` as floats: element values for plain types,
    /// [0, 1] components for packed ones.
    fn load(&self, data: &[u8], at: usize, swap: bool) -> [f32; 4] {
        match self.ty {
            Type::Packed(p) => p.extract(data, at, swap),
            Type::Plain(e) => {
                let mut v = [0.0f32; 4];
                for (k, c) in v.iter_mut().enumerate().take(self.n) {
                    *c = element(data, at + k * self.elem, e, swap) as f32;
                }
                v
            }
            Type::Bitmap => [0.0; 4],
        }
    }

    /// Stores the group at `at` in native byte order.
    fn store(&self, out: &mut [u8], at: usize, v: &[f32; 4]) {
        match self.ty {
            Type::Packed(p) => p.put(out, at, p.shove(v), false),
            Type::Plain(e) => {
                for (k, c) in v.iter().enumerate().take(self.n) {
                    put_element(out, at + k * self.elem, e, f64::from(*c));
                }
            }
            Type::Bitmap => {}
        }
    }
}

/// A client image in memory: its bytes, where its first pixel is, the
/// distance between rows, and whether its elements are byte-swapped.
#[derive(Clone, Copy)]
struct Source<'a> {
    data: &'a [u8],
    start: usize,
    row: usize,
    swap: bool,
}

/// SGI's `scale_internal_<type>` / `scaleInternalPackedPixel`: the image
/// box-filtered in its own type to `wout × hout`, truncated, tightly
/// packed. Exact halvings go to [`halve_typed`].
fn scale_typed(px: &Pixels, win: usize, hin: usize, src: Source, wout: usize, hout: usize) -> GluResult<Vec<u8>> {
    if win == wout * 2 && hin == hout * 2 {
        return halve_typed(px, win, hin, src);
    }
    let group = px.group();
    let mut out = scratch::<u8>(wout * hout * group)?;
    let convy = hin as f32 / hout as f32;
    let convx = win as f32 / wout as f32;
    let convy_int = convy.floor() as usize;
    let convy_float = convy - convy_int as f32;
    let convx_int = convx.floor() as usize;
    let convx_float = convx - convx_int as f32;
    let area = convx * convy;
    // The packed routine does not clamp its last row.
    let clamp_rows = !matches!(px.ty, Type::Packed(_));
    let load = |x: usize, y: usize| px.load(src.data, src.start + y * src.row + x * group, src.swap);
    let (mut lowy_int, mut lowy_float) = (0usize, 0.0f32);
    let (mut highy_int, mut highy_float) = (convy_int, convy_float);
    for i in 0..hout {
        if clamp_rows && highy_int >= hin {
            highy_int = hin - 1;
        }
        let (mut lowx_int, mut lowx_float) = (0usize, 0.0f32);
        let (mut highx_int, mut highx_float) = (convx_int, convx_float);
        for j in 0..wout {
            let mut totals = [0.0f32; 4];
            let mut add = |v: [f32; 4], w: f32| {
                for k in 0..px.n {
                    totals[k] += v[k] * w;
                }
            };
            if highy_int > lowy_int && highx_int > lowx_int {
                // First row, last row, then the first and last columns.
                let y_percent = 1.0 - lowy_float;
                add(load(lowx_int, lowy_int), y_percent * (1.0 - lowx_float));
                for l in lowx_int + 1..highx_int {
                    add(load(l, lowy_int), y_percent);
                }
                add(load(highx_int, lowy_int), y_percent * highx_float);
                let y_percent = highy_float;
                add(load(lowx_int, highy_int), y_percent * (1.0 - lowx_float));
                for l in lowx_int + 1..highx_int {
                    add(load(l, highy_int), y_percent);
                }
                add(load(highx_int, highy_int), y_percent * highx_float);
                for m in lowy_int + 1..highy_int {
                    let (left, right) = (load(lowx_int, m), load(highx_int, m));
                    for k in 0..px.n {
                        totals[k] += left[k] * (1.0 - lowx_float) + right[k] * highx_float;
                    }
                }
            } else if highy_int > lowy_int {
                let x_percent = highx_float - lowx_float;
                add(load(lowx_int, lowy_int), (1.0 - lowy_float) * x_percent);
                for m in lowy_int + 1..highy_int {
                    add(load(lowx_int, m), x_percent);
                }
                add(load(lowx_int, highy_int), x_percent * highy_float);
            } else if highx_int > lowx_int {
                let y_percent = highy_float - lowy_float;
                add(load(lowx_int, lowy_int), (1.0 - lowx_float) * y_percent);
                for l in lowx_int + 1..highx_int {
                    add(load(l, lowy_int), y_percent);
                }
                add(load(highx_int, lowy_int), y_percent * highx_float);
            } else {
                add(
                    load(lowx_int, lowy_int),
                    (highy_float - lowy_float) * (highx_float - lowx_float),
                );
            }
            // The pixels wholly inside the box.
            for m in lowy_int + 1..highy_int {
                for l in lowx_int + 1..highx_int {
                    let v = load(l, m);
                    for k in 0..px.n {
                        totals[k] += v[k];
                    }
                }
            }
            let mut v = [0.0f32; 4];
            for k in 0..px.n {
                v[k] = totals[k] / area;
            }
            px.store(&mut out, (i * wout + j) * group, &v);
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if highx_float > 1.0 {
                highx_float -= 1.0;
                highx_int += 1;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if highy_float > 1.0 {
            highy_float -= 1.0;
            highy_int += 1;
        }
    }
    Ok(out)
}

/// SGI's `halveImage_<type>` / `halve1Dimage_<type>`: the next mipmap
/// level, each texel the mean of a 2×2 block (2×1 for a single row or
/// column) in the type's own arithmetic, tightly packed.
fn halve_typed(px: &Pixels, w: usize, h: usize, src: Source) -> GluResult<Vec<u8>> {
    let group = px.group();
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut out = scratch::<u8>(nw * nh * group)?;
    // The source positions averaged for output texel (j, i).
    let one_d = w == 1 || h == 1;
    let block = |j: usize, i: usize| -> Vec<usize> {
        let at = |x: usize, y: usize| src.start + y * src.row + x * group;
        if !one_d {
            vec![
                at(2 * j, 2 * i),
                at(2 * j + 1, 2 * i),
                at(2 * j, 2 * i + 1),
                at(2 * j + 1, 2 * i + 1),
            ]
        } else if h == 1 {
            vec![at(2 * j, 0), at(2 * j + 1, 0)]
        } else {
            vec![at(0, 2 * i), at(0, 2 * i + 1)]
        }
    };
    for i in 0..nh {
        for j in 0..nw {
            let spots = block(j, i);
            let o = (i * nw + j) * group;
            match px.ty {
                Type::Packed(p) => {
                    let mut totals = [0.0f32; 4];
                    for &s in &spots {
                        let v = p.extract(src.data, s, src.swap);
                        for k in 0..p.count {
                            totals[k] += v[k];
                        }
                    }
                    for t in totals.iter_mut() {
                        *t /= spots.len() as f32;
                    }
                    p.put(&mut out, o, p.shove(&totals), false);
                }
                Type::Plain(e) => {
                    for k in 0..px.n {
                        let vals: Vec<f64> = spots
                            .iter()
                            .map(|&s| element(src.data, s + k * px.elem, e, src.swap))
                            .collect();
                        put_element(
                            &mut out,
                            o + k * px.elem,
                            e,
                            mean(e, &vals, src.data, &spots, k * px.elem, src.swap),
                        );
                    }
                }
                Type::Bitmap => {}
            }
        }
    }
    Ok(out)
}

/// The mean of 4 (or 2) elements as SGI's halving routines compute it.
fn mean(e: Elem, vals: &[f64], data: &[u8], spots: &[usize], offset: usize, swap: bool) -> f64 {
    let n = vals.len() as i64;
    match e {
        // Integer sums, rounded for four values and truncated for two.
        Elem::U8 | Elem::I8 | Elem::U16 | Elem::I16 => {
            let sum: i64 = vals.iter().map(|&v| v as i64).sum();
            let r = if n == 4 { (sum + 2) / 4 } else { sum / 2 };
            r as f64
        }
        Elem::U32 => {
            let sum: f64 = vals.iter().sum();
            if n == 4 { sum / 4.0 + 0.5 } else { sum / 2.0 }
        }
        Elem::I32 => {
            if n == 4 {
                let sum: f32 = vals.iter().map(|&v| v as f32).sum();
                f64::from(sum / 4.0) + 0.5
            } else {
                // SGI reads the two values of a single row or column as
                // unsigned integers.
                let a = word(data, spots[0] + offset, 4, swap) as f32;
                let b = word(data, spots[1] + offset, 4, swap) as f32;
                f64::from(a + b) / 2.0
            }
        }
        Elem::F32 => {
            if n == 4 {
                let sum: f32 = vals.iter().map(|&v| v as f32).sum();
                f64::from(sum / 4.0)
            } else {
                f64::from(vals[0] as f32 + vals[1] as f32) / 2.0
            }
        }
    }
}

/// `gluScaleImage`: `data_in` (`win × hin` of `type_in`, under the unpack
/// modes) scaled into `data_out` (`wout × hout` of `type_out`, under the
/// pack modes) through 16-bit components.
#[allow(clippy::too_many_arguments)]
pub fn scale_image(
    gl: &dyn TexSink,
    format: GLenum,
    size_in: (i32, i32),
    type_in: GLenum,
    data_in: &[u8],
    size_out: (i32, i32),
    type_out: GLenum,
    data_out: &mut [u8],
) -> GluResult {
    let (win, hin) = size_in;
    let (wout, hout) = size_out;
    if win == 0 || hin == 0 || wout == 0 || hout == 0 {
        return Ok(());
    }
    if win < 0 || hin < 0 || wout < 0 || hout < 0 {
        return Err(GLU_INVALID_VALUE);
    }
    let (Some(tin), Some(tout)) = (client_type(type_in), client_type(type_out)) else {
        return Err(GLU_INVALID_ENUM);
    };
    if !legal_format(format) {
        return Err(GLU_INVALID_ENUM);
    }
    if !packed_fits(format, tin) || !packed_fits(format, tout) {
        return Err(GLU_INVALID_OPERATION);
    }
    let c = format_components(format);
    let before = fill_image(&gl.unpack_modes(), win as usize, hin as usize, format, tin, data_in)?;
    let after = scale_16(c, win as usize, hin as usize, &before, wout as usize, hout as usize)?;
    empty_image(
        &gl.pack_modes(),
        wout as usize,
        hout as usize,
        format,
        tout,
        &after,
        data_out,
    );
    Ok(())
}

/// What a builder makes: the target, internal format, client format and
/// type, and the levels it may upload.
#[derive(Clone, Copy, Debug)]
pub struct Build {
    pub target: GLenum,
    pub internal: i32,
    pub format: GLenum,
    pub ty: GLenum,
    /// The level the first image is uploaded as.
    pub user_level: i32,
    /// Levels outside `base..=max` are computed but not uploaded.
    pub base: i32,
    pub max: i32,
}

impl Build {
    /// A `gluBuild*Mipmaps` call: every level from 0, all uploaded (the
    /// builder sets `max` once it knows the level count).
    pub fn all_levels(target: GLenum, internal: i32, format: GLenum, ty: GLenum) -> Build {
        Build {
            target,
            internal,
            format,
            ty,
            user_level: 0,
            base: 0,
            max: 0,
        }
    }

    fn wanted(&self, level: i32) -> bool {
        self.base <= level && level <= self.max
    }
}

/// Restores the caller's unpack modes however a builder ends.
struct Restore<'a> {
    gl: &'a dyn TexSink,
    modes: StoreModes,
}

impl Drop for Restore<'_> {
    fn drop(&mut self) {
        self.gl.set_unpack_modes(&self.modes);
    }
}

/// Tightly packed uploads.
fn tight(gl: &dyn TexSink) {
    gl.set_unpack_modes(&StoreModes {
        alignment: 1,
        ..StoreModes::default()
    });
}

/// SGI's `closestFit`: the largest power-of-two size near the image's that
/// the GL's proxy accepts (the maximum texture size when none does).
fn closest_fit(gl: &dyn TexSink, b: &Build, width: i32, height: i32) -> (i32, i32) {
    let (mut wp, mut hp) = (nearest_power(width), nearest_power(height));
    let fit = loop {
        let w1 = if wp > 1 { wp >> 1 } else { wp };
        let h1 = if hp > 1 { hp >> 1 } else { hp };
        let proxy = match b.target {
            GL_TEXTURE_2D | GL_PROXY_TEXTURE_2D => {
                gl.tex_image(GL_PROXY_TEXTURE_2D, 1, b.internal, (w1, h1), b.format, b.ty, &[]);
                GL_PROXY_TEXTURE_2D
            }
            GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => {
                gl.tex_image(GL_PROXY_TEXTURE_CUBE_MAP, 1, b.internal, (w1, h1), b.format, b.ty, &[]);
                GL_PROXY_TEXTURE_CUBE_MAP
            }
            _ => {
                gl.tex_image(GL_PROXY_TEXTURE_1D, 1, b.internal, (w1, 0), b.format, b.ty, &[]);
                GL_PROXY_TEXTURE_1D
            }
        };
        if gl.proxy_width(proxy) != 0 {
            break Some((wp, hp));
        }
        if wp == 1 && hp == 1 {
            break None;
        }
        (wp, hp) = (w1, h1);
    };
    fit.unwrap_or_else(|| {
        let max = gl.max_texture_size();
        (nearest_power(width).min(max), nearest_power(height).min(max))
    })
}

/// The 16-bit path of the 1D builders and of `GL_BITMAP` data: every level
/// from the 16-bit image, rescaled with [`scale_16`], uploaded as
/// `GL_UNSIGNED_SHORT`. `height` 0 makes 1D textures.
fn build_16(gl: &dyn TexSink, b: &Build, size: (i32, i32), fit: (i32, i32), data: &[u8]) -> GluResult {
    let one_d = size.1 == 0;
    let ty = client_type(b.ty).ok_or(GLU_INVALID_ENUM)?;
    let (w, h) = (size.0 as usize, size.1.max(1) as usize);
    let c = format_components(b.format);
    let mut image = fill_image(&gl.unpack_modes(), w, h, b.format, ty, data)?;
    let (mut cur_w, mut cur_h) = (w, h);
    let (mut new_w, mut new_h) = (fit.0.max(1) as usize, fit.1.max(1) as usize);
    let log_h = if one_d { -1 } else { exact_log2(new_h as i32) };
    let levels = exact_log2(new_w as i32).max(log_h) + b.user_level;
    let _restore = Restore {
        gl,
        modes: gl.unpack_modes(),
    };
    tight(gl);
    for level in b.user_level..=levels {
        if cur_w != new_w || cur_h != new_h {
            image = scale_16(c, cur_w, cur_h, &image, new_w, new_h)?;
            (cur_w, cur_h) = (new_w, new_h);
        }
        if b.wanted(level) {
            let bytes: Vec<u8> = image.iter().flat_map(|v| v.to_ne_bytes()).collect();
            let dims = (cur_w as i32, if one_d { 0 } else { cur_h as i32 });
            gl.tex_image(b.target, level, b.internal, dims, b.format, GL_UNSIGNED_SHORT, &bytes);
        }
        new_w = (new_w / 2).max(1);
        new_h = (new_h / 2).max(1);
    }
    Ok(())
}

/// `gluBuild1DMipmapLevels`.
pub fn build_1d_levels(gl: &dyn TexSink, b: &Build, width: i32, data: &[u8]) -> GluResult {
    check_args(b.format, b.ty)?;
    if width < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    check_levels(b, exact_log2(width))?;
    build_16(gl, b, (width, 0), (width, 1), data)
}

/// `gluBuild1DMipmaps`.
pub fn build_1d(gl: &dyn TexSink, b: &Build, width: i32, data: &[u8]) -> GluResult {
    check_args(b.format, b.ty)?;
    if width < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    let (w, _) = closest_fit(gl, b, width, 1);
    let all = Build {
        user_level: 0,
        base: 0,
        max: exact_log2(w),
        ..*b
    };
    build_16(gl, &all, (width, 0), (w, 1), data)
}

/// SGI's `isLegalLevels` for a `*MipmapLevels` call whose image has
/// `log` + 1 levels (`log` from [`exact_log2`] of its larger dimension).
fn check_levels(b: &Build, log: i32) -> GluResult {
    let total = log + b.user_level;
    let legal = b.base >= 0 && b.base >= b.user_level && b.max >= b.base && total >= b.max;
    if legal { Ok(()) } else { Err(GLU_INVALID_VALUE) }
}

/// `gluBuild2DMipmapLevels`.
pub fn build_2d_levels(gl: &dyn TexSink, b: &Build, size: (i32, i32), data: &[u8]) -> GluResult {
    let ty = check_args(b.format, b.ty)?;
    if size.0 < 1 || size.1 < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    check_levels(b, exact_log2(size.0).max(exact_log2(size.1)))?;
    if ty == Type::Bitmap {
        // SGI builds bitmaps as gluBuild2DMipmaps does, whatever the levels.
        return build_2d(gl, b, size, data);
    }
    build_2d_core(gl, b, size, size, data)
}

/// `gluBuild2DMipmaps`.
pub fn build_2d(gl: &dyn TexSink, b: &Build, size: (i32, i32), data: &[u8]) -> GluResult {
    let ty = check_args(b.format, b.ty)?;
    if size.0 < 1 || size.1 < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    let fit = closest_fit(gl, b, size.0, size.1);
    let levels = exact_log2(fit.0).max(exact_log2(fit.1));
    let all = Build {
        user_level: 0,
        base: 0,
        max: levels,
        ..*b
    };
    if ty == Type::Bitmap {
        return build_16(gl, &all, size, fit, data);
    }
    build_2d_core(gl, &all, size, fit, data)
}

/// SGI's `gluBuild2DMipmapLevelsCore`: the typed path.
fn build_2d_core(gl: &dyn TexSink, b: &Build, size: (i32, i32), fit: (i32, i32), data: &[u8]) -> GluResult {
    let ty = client_type(b.ty).ok_or(GLU_INVALID_ENUM)?;
    let px = Pixels::new(b.format, ty);
    let group = px.group();
    let modes = gl.unpack_modes();
    let l = layout(size.0 as usize, b.format, ty, &modes);
    let user = Source {
        data,
        start: l.start,
        row: l.row,
        swap: l.swap,
    };
    let (w, h) = (size.0 as usize, size.1 as usize);
    let (mut nw, mut nh) = (fit.0.max(1) as usize, fit.1.max(1) as usize);
    let levels = exact_log2(nw as i32).max(exact_log2(nh as i32)) + b.user_level;
    let _restore = Restore { gl, modes };
    tight(gl);
    let upload = |level: i32, w: usize, h: usize, bytes: &[u8]| {
        if b.wanted(level) {
            gl.tex_image(b.target, level, b.internal, (w as i32, h as i32), b.format, b.ty, bytes);
        }
    };
    let mut level = b.user_level;
    let mut image;
    if w == nw && h == nh {
        // The client's image is level `user_level` as it is.
        if b.wanted(level) {
            let mut copy = scratch::<u8>(w * h * group)?;
            for (row, dst) in copy.chunks_exact_mut(w * group).enumerate() {
                let from = user.start + row * user.row;
                if let Some(src) = data.get(from..from + w * group) {
                    dst.copy_from_slice(src);
                }
            }
            if user.swap {
                swap_elements(&mut copy, px.elem);
            }
            upload(level, w, h, &copy);
        }
        if levels == b.user_level {
            return Ok(());
        }
        image = halve_typed(&px, w, h, user)?;
        nw = (w / 2).max(1);
        nh = (h / 2).max(1);
        level += 1;
    } else {
        image = scale_typed(&px, w, h, user, nw, nh)?;
    }
    upload(level, nw, nh, &image);
    level += 1;
    while level <= levels {
        let src = Source {
            data: &image,
            start: 0,
            row: nw * group,
            swap: false,
        };
        let next = halve_typed(&px, nw, nh, src)?;
        nw = (nw / 2).max(1);
        nh = (nh / 2).max(1);
        image = next;
        upload(level, nw, nh, &image);
        level += 1;
    }
    Ok(())
}

/// A client volume in memory: a [`Source`] plus the distance between
/// images.
#[derive(Clone, Copy)]
struct Volume<'a> {
    data: &'a [u8],
    start: usize,
    row: usize,
    image: usize,
    swap: bool,
}

/// SGI's `halveImage3D` / `halveImagePackedPixel3D` (and their slice
/// forms): the next level of a `w × h × d` volume, `d` > 1, each texel the
/// mean of the 2×2×2 block above it (2×2 or 2 where the width or height is
/// already 1), summed in x, then y, then z order and truncated; tightly
/// packed. A single image (`d` = 1) is halved as the 2D builders do.
fn halve_3d(px: &Pixels, size: (usize, usize, usize), v: Volume) -> GluResult<Vec<u8>> {
    let (w, h, d) = size;
    if d == 1 {
        let src = Source {
            data: v.data,
            start: v.start,
            row: v.row,
            swap: v.swap,
        };
        return halve_typed(px, w, h, src);
    }
    let group = px.group();
    let (nw, nh, nd) = ((w / 2).max(1), (h / 2).max(1), d / 2);
    // The block's corners, in SGI's summation order.
    let (sx, sy) = (if w > 1 { 2 } else { 1 }, if h > 1 { 2 } else { 1 });
    let mut corners = Vec::with_capacity(8);
    for z in 0..2 {
        for y in 0..sy {
            for x in 0..sx {
                corners.push(z * v.image + y * v.row + x * group);
            }
        }
    }
    let n = corners.len();
    let mut out = scratch::<u8>(nw * nh * nd * group)?;
    let mut at = 0;
    for z in 0..nd {
        for y in 0..nh {
            for x in 0..nw {
                let base = v.start + 2 * z * v.image + sy * y * v.row + sx * x * group;
                match px.ty {
                    Type::Packed(p) => {
                        // Packed fields are averaged in single precision.
                        let mut totals = [0.0f32; 4];
                        for &c in &corners {
                            let one = p.extract(v.data, base + c, v.swap);
                            for (t, x) in totals.iter_mut().zip(one) {
                                *t += x;
                            }
                        }
                        for t in &mut totals {
                            *t /= n as f32;
                        }
                        p.put(&mut out, at, p.shove(&totals), false);
                    }
                    Type::Plain(e) => {
                        for k in 0..px.n {
                            let sum: f64 = corners
                                .iter()
                                .map(|&c| element(v.data, base + c + k * e.size(), e, v.swap))
                                .sum();
                            put_element(&mut out, at + k * e.size(), e, sum / n as f64);
                        }
                    }
                    Type::Bitmap => {}
                }
                at += group;
            }
        }
    }
    Ok(out)
}

/// `gluBuild3DMipmapLevels`.
pub fn build_3d_levels(gl: &dyn TexSink, b: &Build, size: (i32, i32, i32), data: &[u8]) -> GluResult {
    let ty = check_args(b.format, b.ty)?;
    if size.0 < 1 || size.1 < 1 || size.2 < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    if ty == Type::Bitmap {
        return Err(GLU_INVALID_ENUM);
    }
    let log = exact_log2(size.0).max(exact_log2(size.1)).max(exact_log2(size.2));
    check_levels(b, log)?;
    build_3d_core(gl, b, size, size, ty, data)
}

/// SGI's `closestFit3D`: the largest power-of-two size near the volume's
/// whose level 1 the GL's 3D proxy accepts (1×1×1 when none does).
fn closest_fit_3d(gl: &dyn TexSink, b: &Build, size: (i32, i32, i32)) -> (i32, i32, i32) {
    let half = |v: i32| if v > 1 { v >> 1 } else { v };
    let mut fit = (nearest_power(size.0), nearest_power(size.1), nearest_power(size.2));
    loop {
        let one = (half(fit.0), half(fit.1), half(fit.2));
        gl.tex_image_3d(GL_PROXY_TEXTURE_3D, 1, b.internal, one, b.format, b.ty, &[]);
        if gl.proxy_width(GL_PROXY_TEXTURE_3D) != 0 || fit == (1, 1, 1) {
            return fit;
        }
        fit = one;
    }
}

/// `gluBuild3DMipmaps`.
pub fn build_3d(gl: &dyn TexSink, b: &Build, size: (i32, i32, i32), data: &[u8]) -> GluResult {
    let ty = check_args(b.format, b.ty)?;
    if size.0 < 1 || size.1 < 1 || size.2 < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    if ty == Type::Bitmap {
        return Err(GLU_INVALID_ENUM);
    }
    let fit = closest_fit_3d(gl, b, size);
    let all = Build {
        user_level: 0,
        base: 0,
        max: exact_log2(fit.0).max(exact_log2(fit.1)).max(exact_log2(fit.2)),
        ..*b
    };
    build_3d_core(gl, &all, size, fit, ty, data)
}

/// SGI's `gluBuild3DMipmapLevelsCore`: level `user_level` is the client's
/// volume (box-filtered to `fit` when that is not its size), each further
/// one the halving of the one before, down to 1×1×1.
fn build_3d_core(
    gl: &dyn TexSink,
    b: &Build,
    size: (i32, i32, i32),
    fit: (i32, i32, i32),
    ty: Type,
    data: &[u8],
) -> GluResult {
    let px = Pixels::new(b.format, ty);
    let group = px.group();
    let modes = gl.unpack_modes();
    let l = layout(size.0 as usize, b.format, ty, &modes);
    let dims = |s: (i32, i32, i32)| (s.0.max(1) as usize, s.1.max(1) as usize, s.2.max(1) as usize);
    let scaled;
    let (user, (mut w, mut h, mut d)) = if size == fit {
        let h = size.1 as usize;
        let per_image = if modes.image_height > 0 {
            modes.image_height as usize
        } else {
            h
        };
        let user = Volume {
            data,
            start: l.start + modes.skip_images.max(0) as usize * per_image * l.row,
            row: l.row,
            image: per_image * l.row,
            swap: l.swap,
        };
        (user, dims(size))
    } else {
        let (fw, fh, fd) = dims(fit);
        scaled = scale_volume(&modes, b.format, ty, dims(size), data, (fw, fh, fd))?;
        let user = Volume {
            data: &scaled,
            start: 0,
            row: fw * group,
            image: fw * fh * group,
            swap: false,
        };
        (user, (fw, fh, fd))
    };
    let levels = exact_log2(fit.0).max(exact_log2(fit.1)).max(exact_log2(fit.2)) + b.user_level;
    let _restore = Restore { gl, modes };
    tight(gl);
    let upload = |level: i32, dims: (usize, usize, usize), bytes: &[u8]| {
        if b.wanted(level) {
            let dims = (dims.0 as i32, dims.1 as i32, dims.2 as i32);
            gl.tex_image_3d(b.target, level, b.internal, dims, b.format, b.ty, bytes);
        }
    };
    let mut level = b.user_level;
    if b.wanted(level) {
        // The client's volume, tightly packed in native byte order.
        let mut copy = scratch::<u8>(volume_len((w, h, d), group)?)?;
        for (i, dst) in copy.chunks_exact_mut(w * group).enumerate() {
            let from = user.start + (i / h) * user.image + (i % h) * user.row;
            if let Some(src) = user.data.get(from..from + w * group) {
                dst.copy_from_slice(src);
            }
        }
        if user.swap {
            swap_elements(&mut copy, px.elem);
        }
        upload(level, (w, h, d), &copy);
    }
    let mut image = Vec::new();
    while level < levels {
        let src = if level == b.user_level {
            user
        } else {
            Volume {
                data: &image,
                start: 0,
                row: w * group,
                image: w * h * group,
                swap: false,
            }
        };
        let next = halve_3d(&px, (w, h, d), src)?;
        (w, h, d) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
        image = next;
        level += 1;
        upload(level, (w, h, d), &image);
    }
    Ok(())
}

/// Reverses the bytes of each `elem`-byte element (the GL is then told
/// the data is in native order).
fn swap_elements(data: &mut [u8], elem: usize) {
    if elem > 1 {
        for e in data.chunks_exact_mut(elem) {
            e.reverse();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    /// An upload: level, width, height and the bytes.
    type Upload = (i32, i32, i32, Vec<u8>);

    /// Records uploads; the proxy accepts sizes up to `max`.
    struct Recorder {
        max: i32,
        proxy: RefCell<i32>,
        uploads: RefCell<Vec<Upload>>,
    }

    impl TexSink for Recorder {
        fn unpack_modes(&self) -> StoreModes {
            StoreModes::default()
        }
        fn pack_modes(&self) -> StoreModes {
            StoreModes::default()
        }
        fn set_unpack_modes(&self, _: &StoreModes) {}
        fn tex_image(&self, target: GLenum, level: i32, _: i32, size: (i32, i32), _: GLenum, _: GLenum, data: &[u8]) {
            if target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_1D {
                let fits = size.0 <= self.max >> level && size.1 <= self.max >> level;
                *self.proxy.borrow_mut() = if fits { size.0 } else { 0 };
            } else {
                self.uploads.borrow_mut().push((level, size.0, size.1, data.to_vec()));
            }
        }
        fn tex_image_3d(
            &self,
            _: GLenum,
            level: i32,
            _: i32,
            size: (i32, i32, i32),
            _: GLenum,
            _: GLenum,
            data: &[u8],
        ) {
            // Recorded with the images stacked as rows.
            self.uploads
                .borrow_mut()
                .push((level, size.0, size.1 * size.2, data.to_vec()));
        }
        fn proxy_width(&self, _: GLenum) -> i32 {
            *self.proxy.borrow()
        }
        fn max_texture_size(&self) -> i32 {
            self.max
        }
    }

    fn recorder(max: i32) -> Recorder {
        Recorder {
            max,
            proxy: RefCell::new(0),
            uploads: RefCell::new(Vec::new()),
        }
    }

    fn rgba_ubyte() -> Build {
        Build {
            target: GL_TEXTURE_2D,
            internal: GL_RGBA as i32,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            user_level: 0,
            base: 0,
            max: 0,
        }
    }

    #[test]
    fn nearest_power_rounds_up_from_three_halves() {
        let got: Vec<i32> = [1, 2, 3, 4, 5, 6, 7, 8, 11, 12, 100]
            .iter()
            .map(|&v| nearest_power(v))
            .collect();
        assert_eq!(got, vec![1, 2, 4, 4, 4, 8, 8, 8, 8, 16, 128]);
    }

    #[test]
    fn halving_rounds_the_mean_of_four_bytes() {
        let gl = recorder(1024);
        // 2×2 RGBA: one texel 255, three 0 → (255 + 2) / 4 = 64.
        let mut data = vec![0u8; 16];
        data[..4].copy_from_slice(&[255; 4]);
        build_2d(&gl, &rgba_ubyte(), (2, 2), &data).unwrap();
        let up = gl.uploads.borrow();
        assert_eq!(up.len(), 2);
        assert_eq!((up[1].0, up[1].1, up[1].2), (1, 1, 1));
        assert_eq!(up[1].3, vec![64; 4]);
    }

    #[test]
    fn sizes_follow_the_proxy_and_errors_are_sgi_s() {
        let gl = recorder(4);
        // 6 → 8 by rounding, but the proxy only takes 4.
        let data = vec![7u8; 6 * 6 * 4];
        build_2d(&gl, &rgba_ubyte(), (6, 6), &data).unwrap();
        let sizes: Vec<(i32, i32)> = gl.uploads.borrow().iter().map(|u| (u.1, u.2)).collect();
        assert_eq!(sizes, vec![(4, 4), (2, 2), (1, 1)]);
        // A constant image stays constant through the box filter.
        assert!(gl.uploads.borrow()[0].3.iter().all(|&b| b == 7));
        let bad = Build {
            ty: GL_UNSIGNED_SHORT_5_6_5,
            ..rgba_ubyte()
        };
        assert_eq!(build_2d(&gl, &bad, (2, 2), &data), Err(GLU_INVALID_OPERATION));
        let bad = Build {
            format: GL_STENCIL_INDEX,
            ..rgba_ubyte()
        };
        assert_eq!(build_2d(&gl, &bad, (2, 2), &data), Err(GLU_INVALID_ENUM));
        assert_eq!(build_2d(&gl, &rgba_ubyte(), (0, 2), &data), Err(GLU_INVALID_VALUE));
        // A level range is legal when the larger power-of-two dimension
        // has the levels (as SGI counts them), not otherwise.
        let levels = Build { max: 1, ..rgba_ubyte() };
        assert_eq!(build_2d_levels(&gl, &levels, (6, 4), &data), Ok(()));
        assert_eq!(build_2d_levels(&gl, &levels, (6, 5), &data), Err(GLU_INVALID_VALUE));
    }

    #[test]
    fn volumes_halve_by_truncated_means_of_blocks() {
        let gl = recorder(1024);
        let b = Build {
            target: GL_TEXTURE_3D,
            format: GL_LUMINANCE,
            max: 2,
            ..rgba_ubyte()
        };
        // 4×1×2 luminance: the height is already 1, so 2×1×2 blocks.
        let data = [0u8, 1, 10, 20, 2, 4, 30, 41];
        build_3d_levels(&gl, &b, (4, 1, 2), &data).unwrap();
        let up = gl.uploads.borrow();
        let got: Vec<(i32, i32, i32, Vec<u8>)> = up.iter().cloned().collect();
        // (0+1+2+4)/4 = 1.75 → 1, (10+20+30+41)/4 = 25.25 → 25; then the
        // 2×1×1 image halves as a row: (1 + 25) / 2 = 13.
        assert_eq!(got[1], (1, 2, 1, vec![1, 25]));
        assert_eq!(got[2], (2, 1, 1, vec![13]));
        assert_eq!(got.len(), 3);
        drop(up);
        let bitmap = Build { ty: GL_BITMAP, ..b };
        assert_eq!(build_3d_levels(&gl, &bitmap, (4, 1, 2), &data), Err(GLU_INVALID_ENUM));
        assert_eq!(build_3d_levels(&gl, &b, (4, 0, 2), &data), Err(GLU_INVALID_VALUE));
        let too_many = Build { max: 3, ..b };
        assert_eq!(
            build_3d_levels(&gl, &too_many, (4, 1, 2), &data),
            Err(GLU_INVALID_VALUE)
        );
    }

    #[test]
    fn packed_fields_round_trip() {
        let p = match client_type(GL_UNSIGNED_SHORT_5_6_5_REV) {
            Some(Type::Packed(p)) => p,
            _ => unreachable!(),
        };
        let c = [1.0, 0.0, 1.0, 0.0];
        let w = p.shove(&c);
        assert_eq!(w, 0xf81f);
        assert_eq!(p.extract(&(w as u16).to_ne_bytes(), 0, false), c);
    }

    #[test]
    fn huge_images_are_out_of_memory() {
        assert_eq!(scratch::<u16>(usize::MAX / 2).err(), Some(GLU_OUT_OF_MEMORY));
    }
}
