//! Vertex arrays (OpenGL 1.5 §2.8): the client-side array pointers and their
//! validation. Reading the arrays' memory is the C boundary's job
//! (`ffi::gl::arrays`); this module only keeps what the program declared.

use super::error::{GlError, GlResult, check_enum, check_value};
use super::texture::MAX_UNITS;
use crate::abi::gl::*;
use crate::abi::glext::{GL_FOG_COORDINATE_ARRAY, GL_SECONDARY_COLOR_ARRAY};
use crate::abi::types::GLenum;

/// One array: where it is and how its elements are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    pub enabled: bool,
    /// Components per element, or `GL_BGRA` (EXT_vertex_array_bgra: four
    /// unsigned bytes B, G, R, A; see [`Self::components`]).
    pub size: i32,
    pub ty: GLenum,
    /// Bytes from one element to the next as the program gave it (0: packed).
    pub stride: i32,
    /// The client address (kept as an integer: GL does not own the memory),
    /// or the offset into `buffer`.
    pub pointer: usize,
    /// The buffer object the array reads from (`GL_ARRAY_BUFFER`'s binding
    /// when the pointer was set; 0 for client memory).
    pub buffer: u32,
}

impl ArrayPointer {
    const fn new(size: i32, ty: GLenum) -> Self {
        ArrayPointer {
            enabled: false,
            size,
            ty,
            stride: 0,
            pointer: 0,
            buffer: 0,
        }
    }

    /// Bytes of one component.
    pub fn type_size(&self) -> usize {
        type_size(self.ty)
    }

    /// Components an element holds in memory.
    pub fn components(&self) -> usize {
        if self.is_bgra() { 4 } else { self.size as usize }
    }

    /// Whether the components are in B, G, R, A order.
    pub fn is_bgra(&self) -> bool {
        self.size == GL_BGRA as i32
    }

    /// The distance between elements in bytes.
    pub fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.components() * self.type_size()
        }
    }
}

pub fn type_size(ty: GLenum) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_DOUBLE => 8,
        _ => 4,
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientArrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    /// The texture coordinate array of each unit.
    pub texcoord: [ArrayPointer; MAX_UNITS],
    /// `GL_CLIENT_ACTIVE_TEXTURE`, as an index: the unit whose texture
    /// coordinate array `glTexCoordPointer` and the client state name.
    pub client_unit: usize,
    pub edge_flag: ArrayPointer,
    pub index: ArrayPointer,
    /// `glSecondaryColorPointer` (GL 1.4).
    pub secondary_color: ArrayPointer,
    /// `glFogCoordPointer` (GL 1.4).
    pub fog_coord: ArrayPointer,
    /// `GL_ARRAY_BUFFER_BINDING`: the buffer `gl*Pointer` binds arrays to.
    pub array_buffer: u32,
    /// `GL_ELEMENT_ARRAY_BUFFER_BINDING`: where `glDrawElements` reads indices.
    pub element_buffer: u32,
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::new(4, GL_FLOAT),
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::new(4, GL_FLOAT),
            texcoord: [ArrayPointer::new(4, GL_FLOAT); MAX_UNITS],
            client_unit: 0,
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
            index: ArrayPointer::new(1, GL_FLOAT),
            secondary_color: ArrayPointer::new(3, GL_FLOAT),
            fog_coord: ArrayPointer::new(1, GL_FLOAT),
            array_buffer: 0,
            element_buffer: 0,
        }
    }
}

/// Which array a `gl*Pointer` call sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Array {
    Vertex,
    Normal,
    Color,
    TexCoord,
    EdgeFlag,
    Index,
    SecondaryColor,
    FogCoord,
}

impl ClientArrays {
    pub fn get(&self, a: Array) -> &ArrayPointer {
        match a {
            Array::Vertex => &self.vertex,
            Array::Normal => &self.normal,
            Array::Color => &self.color,
            Array::TexCoord => &self.texcoord[self.client_unit],
            Array::EdgeFlag => &self.edge_flag,
            Array::Index => &self.index,
            Array::SecondaryColor => &self.secondary_color,
            Array::FogCoord => &self.fog_coord,
        }
    }

    fn get_mut(&mut self, a: Array) -> &mut ArrayPointer {
        match a {
            Array::Vertex => &mut self.vertex,
            Array::Normal => &mut self.normal,
            Array::Color => &mut self.color,
            Array::TexCoord => &mut self.texcoord[self.client_unit],
            Array::EdgeFlag => &mut self.edge_flag,
            Array::Index => &mut self.index,
            Array::SecondaryColor => &mut self.secondary_color,
            Array::FogCoord => &mut self.fog_coord,
        }
    }

    /// `gl*Pointer`: validates the size and type as §2.8's table does.
    pub fn set_pointer(&mut self, a: Array, size: i32, ty: GLenum, stride: i32, pointer: usize) -> GlResult {
        const COLOR_TYPES: &[GLenum] = &[
            GL_BYTE,
            GL_UNSIGNED_BYTE,
            GL_SHORT,
            GL_UNSIGNED_SHORT,
            GL_INT,
            GL_UNSIGNED_INT,
            GL_FLOAT,
            GL_DOUBLE,
        ];
        let (sizes, types): (&[i32], &[GLenum]) = match a {
            Array::Vertex => (&[2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            Array::Normal => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            Array::Color => (&[3, 4], COLOR_TYPES),
            Array::SecondaryColor => (&[3], COLOR_TYPES),
            Array::FogCoord => (&[1], &[GL_FLOAT, GL_DOUBLE]),
            Array::TexCoord => (&[1, 2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            Array::EdgeFlag => (&[1], &[GL_UNSIGNED_BYTE]),
            Array::Index => (&[1], &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        };
        let bgra = size == GL_BGRA as i32 && matches!(a, Array::Color | Array::SecondaryColor);
        check_value(bgra || sizes.contains(&size))?;
        check_enum(types.contains(&ty))?;
        // EXT_vertex_array_bgra: B, G, R, A bytes only.
        if bgra && ty != GL_UNSIGNED_BYTE {
            return Err(GlError::InvalidOperation);
        }
        check_value(stride >= 0)?;
        let buffer = self.array_buffer;
        let p = self.get_mut(a);
        (p.size, p.ty, p.stride, p.pointer, p.buffer) = (size, ty, stride, pointer, buffer);
        Ok(())
    }

    /// The array `glEnableClientState(cap)` names.
    pub fn array_of(cap: GLenum) -> GlResult<Array> {
        Ok(match cap {
            GL_VERTEX_ARRAY => Array::Vertex,
            GL_NORMAL_ARRAY => Array::Normal,
            GL_COLOR_ARRAY => Array::Color,
            GL_TEXTURE_COORD_ARRAY => Array::TexCoord,
            GL_EDGE_FLAG_ARRAY => Array::EdgeFlag,
            GL_INDEX_ARRAY => Array::Index,
            GL_SECONDARY_COLOR_ARRAY => Array::SecondaryColor,
            GL_FOG_COORDINATE_ARRAY => Array::FogCoord,
            _ => return Err(GlError::InvalidEnum),
        })
    }

    pub fn all_mut(&mut self) -> impl Iterator<Item = &mut ArrayPointer> {
        [
            &mut self.vertex,
            &mut self.normal,
            &mut self.color,
            &mut self.edge_flag,
            &mut self.index,
            &mut self.secondary_color,
            &mut self.fog_coord,
        ]
        .into_iter()
        .chain(self.texcoord.iter_mut())
    }

    /// A deleted buffer is unbound from everything that named it.
    pub fn unbind_buffer(&mut self, name: u32) {
        for b in [&mut self.array_buffer, &mut self.element_buffer] {
            if *b == name {
                *b = 0;
            }
        }
        for p in self.all_mut() {
            if p.buffer == name {
                p.buffer = 0;
            }
        }
    }

    pub fn set_enabled(&mut self, cap: GLenum, on: bool) -> GlResult {
        let a = Self::array_of(cap)?;
        self.get_mut(a).enabled = on;
        Ok(())
    }

    /// `glInterleavedArrays`: the arrays one of the 14 formats lays out,
    /// enabling those it has and disabling the rest (§2.8, Table 2.5).
    pub fn interleaved(&mut self, format: GLenum, stride: i32, pointer: usize) -> GlResult {
        check_value(stride >= 0)?;
        // (texcoord size, colour: (size, type), normal, vertex size)
        let (t, c, n, v): (i32, Option<(i32, GLenum)>, bool, i32) = match format {
            GL_V2F => (0, None, false, 2),
            GL_V3F => (0, None, false, 3),
            GL_C4UB_V2F => (0, Some((4, GL_UNSIGNED_BYTE)), false, 2),
            GL_C4UB_V3F => (0, Some((4, GL_UNSIGNED_BYTE)), false, 3),
            GL_C3F_V3F => (0, Some((3, GL_FLOAT)), false, 3),
            GL_N3F_V3F => (0, None, true, 3),
            GL_C4F_N3F_V3F => (0, Some((4, GL_FLOAT)), true, 3),
            GL_T2F_V3F => (2, None, false, 3),
            GL_T4F_V4F => (4, None, false, 4),
            GL_T2F_C4UB_V3F => (2, Some((4, GL_UNSIGNED_BYTE)), false, 3),
            GL_T2F_C3F_V3F => (2, Some((3, GL_FLOAT)), false, 3),
            GL_T2F_N3F_V3F => (2, None, true, 3),
            GL_T2F_C4F_N3F_V3F => (2, Some((4, GL_FLOAT)), true, 3),
            GL_T4F_C4F_N3F_V4F => (4, Some((4, GL_FLOAT)), true, 4),
            _ => return Err(GlError::InvalidEnum),
        };
        let f = 4usize;
        let color_bytes = |c: (i32, GLenum)| if c.1 == GL_UNSIGNED_BYTE { 4 } else { c.0 as usize * f };
        let pc = t as usize * f;
        let pn = pc + c.map_or(0, color_bytes);
        let pv = pn + if n { 3 * f } else { 0 };
        let packed = pv + v as usize * f;
        let stride = if stride == 0 { packed as i32 } else { stride };
        let buffer = self.array_buffer;
        let set = |p: &mut ArrayPointer, on: bool, size: i32, ty: GLenum, offset: usize| {
            p.enabled = on;
            if on {
                (p.size, p.ty, p.stride, p.pointer, p.buffer) = (size, ty, stride, pointer + offset, buffer);
            }
        };
        // The texture coordinates are the client active unit's (§2.8).
        set(&mut self.texcoord[self.client_unit], t > 0, t, GL_FLOAT, 0);
        let (cs, ct) = c.unwrap_or((4, GL_FLOAT));
        set(&mut self.color, c.is_some(), cs, ct, pc);
        set(&mut self.normal, n, 3, GL_FLOAT, pn);
        set(&mut self.vertex, true, v, GL_FLOAT, pv);
        self.edge_flag.enabled = false;
        self.index.enabled = false;
        // The secondary colour and fog coordinate arrays are left alone, as
        // Mesa leaves them (GL 1.4's list of the arrays it disables does
        // not name them).
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pointer_validation() {
        let mut a = ClientArrays::default();
        assert_eq!(
            a.set_pointer(Array::Vertex, 1, GL_FLOAT, 0, 8),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            a.set_pointer(Array::Vertex, 3, GL_UNSIGNED_BYTE, 0, 8),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            a.set_pointer(Array::Color, 4, GL_FLOAT, -4, 8),
            Err(GlError::InvalidValue)
        );
        a.set_pointer(Array::Vertex, 3, GL_FLOAT, 0, 8).unwrap();
        assert_eq!(a.vertex.step(), 12);
    }

    #[test]
    fn interleaved_layout() {
        let mut a = ClientArrays::default();
        a.interleaved(GL_T2F_C4UB_V3F, 0, 1000).unwrap();
        assert_eq!(
            (a.texcoord[0].pointer, a.color.pointer, a.vertex.pointer),
            (1000, 1008, 1012)
        );
        assert_eq!(a.vertex.stride, 24);
        assert!(!a.normal.enabled && a.color.enabled);
    }
}
