//! Client pixel formats and types (OpenGL 1.5 §3.6.4, tables 3.5–3.8):
//! which components a pixel group holds, in which order, and how each is
//! stored. Shared by every pack and unpack.

use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::gl::error::{GlError, GlResult};

/// One component of a pixel group in client memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    R,
    G,
    B,
    A,
    /// Luminance: R = G = B on unpack; R + G + B, clamped, on pack.
    L,
    Index,
    Stencil,
    Depth,
}

/// What a format's groups are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Color,
    /// Colour indices (`GL_COLOR_INDEX`).
    Index,
    Stencil,
    Depth,
    /// Depth and stencil together (`GL_DEPTH_STENCIL`,
    /// EXT_packed_depth_stencil): 24 bits of depth over 8 of stencil.
    DepthStencil,
}

/// `GL_DEPTH_STENCIL_EXT` (EXT_packed_depth_stencil; `GL_DEPTH_STENCIL` in
/// OpenGL 3.0): a format, an internal format and a `glCopyPixels` type.
pub use crate::abi::glext::GL_DEPTH_STENCIL_EXT as GL_DEPTH_STENCIL;
/// `GL_UNSIGNED_INT_24_8_EXT`: depth in the top 24 bits, stencil below.
pub use crate::abi::glext::GL_UNSIGNED_INT_24_8_EXT as GL_UNSIGNED_INT_24_8;

/// The components of `format`, in memory order (`GL_INVALID_ENUM` for a
/// value that is no format).
pub fn components(format: GLenum) -> GlResult<(&'static [Component], Kind)> {
    use Component::*;
    Ok(match format {
        GL_RGBA => (&[R, G, B, A], Kind::Color),
        GL_BGRA => (&[B, G, R, A], Kind::Color),
        GL_RGB => (&[R, G, B], Kind::Color),
        GL_BGR => (&[B, G, R], Kind::Color),
        GL_RED => (&[R], Kind::Color),
        GL_GREEN => (&[G], Kind::Color),
        GL_BLUE => (&[B], Kind::Color),
        GL_ALPHA => (&[A], Kind::Color),
        GL_LUMINANCE => (&[L], Kind::Color),
        GL_LUMINANCE_ALPHA => (&[L, A], Kind::Color),
        GL_COLOR_INDEX => (&[Index], Kind::Index),
        GL_STENCIL_INDEX => (&[Stencil], Kind::Stencil),
        GL_DEPTH_COMPONENT => (&[Depth], Kind::Depth),
        GL_DEPTH_STENCIL => (&[Depth, Stencil], Kind::DepthStencil),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// A GL 1.2 packed type (table 3.8): one value of `bytes` bytes holding
/// every component of a group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    pub bytes: usize,
    /// Field widths from the most significant bit down.
    pub widths: &'static [u32],
    /// `_REV`: the format's first component takes the least significant
    /// field instead of the most significant one.
    pub rev: bool,
}

impl Packed {
    /// The component (index into the format's list) that field `i`
    /// (counted from the most significant) holds.
    pub fn component_of_field(&self, i: usize) -> usize {
        if self.rev { self.widths.len() - 1 - i } else { i }
    }
}

/// How a type stores a group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    /// One element per component: `GL_(UNSIGNED_)BYTE/SHORT/INT`, `GL_FLOAT`.
    Elements {
        size: usize,
    },
    Packed(Packed),
    /// One bit per group (`GL_BITMAP`, indices and stencil only).
    Bitmap,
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
        GL_UNSIGNED_INT_24_8 => p(4, &[24, 8], false),
        _ => None,
    }
}

/// How `ty` stores values (`GL_INVALID_ENUM` for a value that is no type).
pub fn storage(ty: GLenum) -> GlResult<Storage> {
    if let Some(p) = packed(ty) {
        return Ok(Storage::Packed(p));
    }
    Ok(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => Storage::Elements { size: 1 },
        GL_UNSIGNED_SHORT | GL_SHORT => Storage::Elements { size: 2 },
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => Storage::Elements { size: 4 },
        GL_BITMAP => Storage::Bitmap,
        _ => return Err(GlError::InvalidEnum),
    })
}

/// A checked format and type pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientFormat {
    pub format: GLenum,
    pub ty: GLenum,
    pub components: &'static [Component],
    pub kind: Kind,
    pub storage: Storage,
}

impl ClientFormat {
    /// Checks a pair as every pixel command does: `GL_INVALID_ENUM` for an
    /// unknown format or type and for `GL_BITMAP` with a format other than
    /// colour or stencil indices, `GL_INVALID_OPERATION` for a packed type
    /// whose field count does not match the format's components (Mesa
    /// allows three-field types with `GL_RGB` only, as table 3.8 lists).
    /// EXT_packed_depth_stencil: `GL_DEPTH_STENCIL` takes
    /// `GL_UNSIGNED_INT_24_8` only (`GL_INVALID_ENUM`), which no other
    /// format takes (`GL_INVALID_OPERATION`).
    pub fn new(format: GLenum, ty: GLenum) -> GlResult<ClientFormat> {
        let (components, kind) = components(format)?;
        let storage = storage(ty)?;
        if kind == Kind::DepthStencil && ty != GL_UNSIGNED_INT_24_8 {
            return Err(GlError::InvalidEnum);
        }
        match storage {
            Storage::Packed(p) => {
                let fits = match p.widths.len() {
                    2 => kind == Kind::DepthStencil,
                    3 => format == GL_RGB,
                    _ => matches!(format, GL_RGBA | GL_BGRA),
                };
                if !fits {
                    return Err(GlError::InvalidOperation);
                }
            }
            Storage::Bitmap if !matches!(kind, Kind::Index | Kind::Stencil) => return Err(GlError::InvalidEnum),
            _ => {}
        }
        Ok(ClientFormat {
            format,
            ty,
            components,
            kind,
            storage,
        })
    }

    /// Bytes per group and per element (the unit swapping and alignment
    /// work in); 0 and 1 for `GL_BITMAP`, whose groups are bits.
    pub fn group_and_element(&self) -> (usize, usize) {
        match self.storage {
            Storage::Elements { size } => (size * self.components.len(), size),
            Storage::Packed(p) => (p.bytes, p.bytes),
            Storage::Bitmap => (0, 1),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_are_checked_as_the_spec_says() {
        assert!(ClientFormat::new(GL_RGB, GL_UNSIGNED_SHORT_5_6_5).is_ok());
        assert_eq!(
            ClientFormat::new(GL_BGR, GL_UNSIGNED_SHORT_5_6_5).err(),
            Some(GlError::InvalidOperation)
        );
        assert_eq!(
            ClientFormat::new(GL_RGB, GL_UNSIGNED_INT_8_8_8_8).err(),
            Some(GlError::InvalidOperation)
        );
        assert_eq!(ClientFormat::new(GL_RGB, GL_BITMAP).err(), Some(GlError::InvalidEnum));
        assert!(ClientFormat::new(GL_STENCIL_INDEX, GL_BITMAP).is_ok());
        assert_eq!(ClientFormat::new(0x1234, GL_FLOAT).err(), Some(GlError::InvalidEnum));
        assert_eq!(ClientFormat::new(GL_RGBA, 0x1234).err(), Some(GlError::InvalidEnum));
        // Packed depth and stencil: one type with one format.
        assert!(ClientFormat::new(GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8).is_ok());
        assert_eq!(
            ClientFormat::new(GL_DEPTH_STENCIL, GL_UNSIGNED_INT).err(),
            Some(GlError::InvalidEnum)
        );
        assert_eq!(
            ClientFormat::new(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8).err(),
            Some(GlError::InvalidOperation)
        );
    }

    #[test]
    fn rev_types_give_the_first_component_the_low_field() {
        let Storage::Packed(p) = storage(GL_UNSIGNED_SHORT_1_5_5_5_REV).unwrap() else {
            panic!("packed")
        };
        // The most significant field (1 bit) is the fourth component, alpha.
        assert_eq!(p.component_of_field(0), 3);
        assert_eq!(p.widths[0], 1);
    }
}
