//! Buffer objects (OpenGL 1.5 §2.9): named stores of bytes the GL owns,
//! bound to `GL_ARRAY_BUFFER` (vertex arrays take offsets into it) or
//! `GL_ELEMENT_ARRAY_BUFFER` (`glDrawElements` takes an offset into it).
//! None of these commands is compiled into a display list.

use std::collections::BTreeMap;

use super::error::{GlError, GlResult, check_enum, check_value};
use crate::abi::glext::*;
use crate::abi::types::GLenum;

/// One buffer object.
#[derive(Debug)]
pub struct Buffer {
    pub data: Vec<u8>,
    pub usage: GLenum,
    /// The access it is mapped with (`glMapBuffer`), if mapped.
    pub mapped: Option<GLenum>,
    /// The mapped bytes and `glMapBufferRange`'s access bits (the whole
    /// store and read/write bits for `glMapBuffer`), while mapped.
    pub map_range: MapRange,
}

/// What `glMapBufferRange` (ARB_map_buffer_range) mapped.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MapRange {
    pub offset: usize,
    pub length: usize,
    /// `GL_BUFFER_ACCESS_FLAGS`: the `GL_MAP_*_BIT`s.
    pub flags: u32,
}

pub use crate::abi::glext::GL_MAP_FLUSH_EXPLICIT_BIT;
pub use crate::abi::glext::GL_MAP_INVALIDATE_BUFFER_BIT;
pub use crate::abi::glext::GL_MAP_INVALIDATE_RANGE_BIT;
/// ARB_map_buffer_range's access bits and queries.
pub use crate::abi::glext::GL_MAP_READ_BIT;
pub use crate::abi::glext::GL_MAP_UNSYNCHRONIZED_BIT;
pub use crate::abi::glext::GL_MAP_WRITE_BIT;
pub const GL_BUFFER_ACCESS_FLAGS: GLenum = 0x911F;
pub const GL_BUFFER_MAP_LENGTH: GLenum = 0x9120;
pub const GL_BUFFER_MAP_OFFSET: GLenum = 0x9121;

impl Default for Buffer {
    /// A new buffer: empty, `GL_STATIC_DRAW`, not mapped (OpenGL 1.5 Table 2.6).
    fn default() -> Buffer {
        Buffer {
            data: Vec::new(),
            usage: GL_STATIC_DRAW,
            mapped: None,
            map_range: MapRange::default(),
        }
    }
}

/// Every buffer object of a context, and the names handed out.
#[derive(Debug, Default)]
pub struct BufferObjects {
    objects: BTreeMap<u32, Buffer>,
    /// `glGenBuffers` hands out names from here on (above every name used).
    next_name: u32,
}

/// The two binding points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Array,
    ElementArray,
}

impl Target {
    pub fn from_gl(target: GLenum) -> GlResult<Target> {
        match target {
            GL_ARRAY_BUFFER => Ok(Target::Array),
            GL_ELEMENT_ARRAY_BUFFER => Ok(Target::ElementArray),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

fn is_usage(usage: GLenum) -> bool {
    matches!(
        usage,
        GL_STREAM_DRAW
            | GL_STREAM_READ
            | GL_STREAM_COPY
            | GL_STATIC_DRAW
            | GL_STATIC_READ
            | GL_STATIC_COPY
            | GL_DYNAMIC_DRAW
            | GL_DYNAMIC_READ
            | GL_DYNAMIC_COPY
    )
}

impl BufferObjects {
    /// `glGenBuffers`: `n` names no buffer has. None is stored: a name
    /// becomes a buffer when it is first bound (so a huge `n` costs nothing
    /// here beyond the program's own array).
    pub fn gen_names(&mut self, n: i32) -> GlResult<std::ops::Range<u32>> {
        check_value(n >= 0)?;
        let first = self
            .next_name
            .max(self.objects.keys().next_back().copied().unwrap_or(0))
            + 1;
        let end = first.checked_add(n as u32).ok_or(GlError::OutOfMemory)?;
        self.next_name = end - 1;
        Ok(first..end)
    }

    /// `glBindBuffer`'s effect on the store: binding a new name creates it.
    pub fn bind(&mut self, name: u32) {
        if name != 0 {
            self.objects.entry(name).or_default();
        }
    }

    /// `glDeleteBuffers` for one name (the caller resets bindings to it).
    pub fn delete(&mut self, name: u32) -> bool {
        name != 0 && self.objects.remove(&name).is_some()
    }

    pub fn is_buffer(&self, name: u32) -> bool {
        name != 0 && self.objects.contains_key(&name)
    }

    pub fn get(&self, name: u32) -> Option<&Buffer> {
        self.objects.get(&name)
    }

    /// The buffer bound as `name`, for a command that needs one bound
    /// (`GL_INVALID_OPERATION` when none is).
    pub fn bound_mut(&mut self, name: u32) -> GlResult<&mut Buffer> {
        self.objects.get_mut(&name).ok_or(GlError::InvalidOperation)
    }

    pub fn bound(&self, name: u32) -> GlResult<&Buffer> {
        self.objects.get(&name).ok_or(GlError::InvalidOperation)
    }
}

impl Buffer {
    /// `glBufferData`: a new store of `size` bytes, from `data` or zeroed.
    /// Replacing the store unmaps the buffer.
    pub fn set_data(&mut self, size: isize, data: Option<&[u8]>, usage: GLenum) -> GlResult {
        check_value(size >= 0)?;
        check_enum(is_usage(usage))?;
        let mut store = Vec::new();
        store
            .try_reserve_exact(size as usize)
            .map_err(|_| GlError::OutOfMemory)?;
        match data {
            Some(d) => store.extend_from_slice(d),
            None => store.resize(size as usize, 0),
        }
        self.data = store;
        self.usage = usage;
        self.mapped = None;
        self.map_range = MapRange::default();
        Ok(())
    }

    /// The byte range `offset..offset + size` for `glBufferSubData` and
    /// `glGetBufferSubData`: inside the store, and the buffer not mapped.
    pub fn range(&self, offset: isize, size: isize) -> GlResult<std::ops::Range<usize>> {
        check_value(offset >= 0 && size >= 0)?;
        let end = (offset as usize)
            .checked_add(size as usize)
            .ok_or(GlError::InvalidValue)?;
        check_value(end <= self.data.len())?;
        if self.mapped.is_some() {
            return Err(GlError::InvalidOperation);
        }
        Ok(offset as usize..end)
    }

    /// `glMapBuffer`: where the program may read or write the store.
    pub fn map(&mut self, access: GLenum) -> GlResult<*mut u8> {
        check_enum(matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE))?;
        if self.mapped.is_some() {
            return Err(GlError::InvalidOperation);
        }
        self.mapped = Some(access);
        let flags = match access {
            GL_READ_ONLY => GL_MAP_READ_BIT,
            GL_WRITE_ONLY => GL_MAP_WRITE_BIT,
            _ => GL_MAP_READ_BIT | GL_MAP_WRITE_BIT,
        };
        self.map_range = MapRange {
            offset: 0,
            length: self.data.len(),
            flags,
        };
        Ok(self.data.as_mut_ptr())
    }

    /// `glMapBufferRange` (ARB_map_buffer_range, OpenGL 3.0 §2.9.3):
    /// `length` bytes from `offset`. The store is the mapping, so the
    /// invalidate and unsynchronized bits change nothing softgl does (the
    /// old contents stay, as the spec allows).
    pub fn map_range(&mut self, offset: isize, length: isize, flags: u32) -> GlResult<*mut u8> {
        const ALL: u32 = GL_MAP_READ_BIT
            | GL_MAP_WRITE_BIT
            | GL_MAP_INVALIDATE_RANGE_BIT
            | GL_MAP_INVALIDATE_BUFFER_BIT
            | GL_MAP_FLUSH_EXPLICIT_BIT
            | GL_MAP_UNSYNCHRONIZED_BIT;
        check_value(offset >= 0 && length >= 0 && flags & !ALL == 0)?;
        let (offset, length) = (offset as usize, length as usize);
        check_value(offset.checked_add(length).is_some_and(|end| end <= self.data.len()))?;
        let read = flags & GL_MAP_READ_BIT != 0;
        let write = flags & GL_MAP_WRITE_BIT != 0;
        let not_with_read = GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT;
        let bad = length == 0
            || self.mapped.is_some()
            || !(read || write)
            || (read && flags & not_with_read != 0)
            || (flags & GL_MAP_FLUSH_EXPLICIT_BIT != 0 && !write);
        if bad {
            return Err(GlError::InvalidOperation);
        }
        self.mapped = Some(match (read, write) {
            (true, true) => GL_READ_WRITE,
            (true, false) => GL_READ_ONLY,
            _ => GL_WRITE_ONLY,
        });
        self.map_range = MapRange { offset, length, flags };
        Ok(self.data[offset..].as_mut_ptr())
    }

    /// `glFlushMappedBufferRange`: a range inside the mapping of a buffer
    /// mapped with `GL_MAP_FLUSH_EXPLICIT_BIT`. The program wrote the store
    /// itself, so there is nothing more to do.
    pub fn flush_range(&self, offset: isize, length: isize) -> GlResult {
        check_value(offset >= 0 && length >= 0)?;
        let explicit = self.mapped.is_some() && self.map_range.flags & GL_MAP_FLUSH_EXPLICIT_BIT != 0;
        if !explicit {
            return Err(GlError::InvalidOperation);
        }
        let end = (offset as usize).checked_add(length as usize);
        check_value(end.is_some_and(|e| e <= self.map_range.length))
    }

    /// `glUnmapBuffer` (`GL_INVALID_OPERATION` when not mapped).
    pub fn unmap(&mut self) -> GlResult<bool> {
        self.mapped.take().ok_or(GlError::InvalidOperation)?;
        self.map_range = MapRange::default();
        Ok(true)
    }

    /// `GL_BUFFER_MAP_POINTER`: null when not mapped.
    pub fn map_pointer(&self) -> usize {
        if self.mapped.is_some() {
            self.data.as_ptr() as usize + self.map_range.offset
        } else {
            0
        }
    }

    /// `glGetBufferParameteriv`.
    pub fn parameter(&self, pname: GLenum) -> GlResult<i32> {
        Ok(match pname {
            GL_BUFFER_SIZE => self.data.len().min(i32::MAX as usize) as i32,
            GL_BUFFER_USAGE => self.usage as i32,
            GL_BUFFER_ACCESS => self.mapped.unwrap_or(GL_READ_WRITE) as i32,
            GL_BUFFER_MAPPED => i32::from(self.mapped.is_some()),
            GL_BUFFER_ACCESS_FLAGS => self.map_range.flags as i32,
            GL_BUFFER_MAP_OFFSET => self.map_range.offset.min(i32::MAX as usize) as i32,
            GL_BUFFER_MAP_LENGTH => self.map_range.length.min(i32::MAX as usize) as i32,
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_data() {
        let mut b = BufferObjects::default();
        assert_eq!(b.gen_names(2).unwrap(), 1..3);
        assert_eq!(b.gen_names(-1), Err(GlError::InvalidValue));
        assert!(!b.is_buffer(1));
        b.bind(7);
        assert!(b.is_buffer(7));
        assert_eq!(b.gen_names(1).unwrap(), 8..9);
        let buf = b.bound_mut(7).unwrap();
        buf.set_data(4, Some(&[1, 2, 3, 4]), GL_STATIC_DRAW).unwrap();
        assert_eq!(buf.range(1, 3).unwrap(), 1..4);
        assert_eq!(buf.range(2, 3), Err(GlError::InvalidValue));
        assert_eq!(buf.set_data(4, None, GL_ZERO_USAGE), Err(GlError::InvalidEnum));
        buf.map(GL_READ_ONLY).unwrap();
        assert_eq!(buf.range(0, 1), Err(GlError::InvalidOperation));
        assert_eq!(buf.parameter(GL_BUFFER_MAPPED), Ok(1));
        assert_eq!(buf.unmap(), Ok(true));
        assert_eq!(buf.unmap(), Err(GlError::InvalidOperation));
        assert!(b.delete(7) && !b.is_buffer(7));
    }

    #[test]
    fn map_range_checks_its_bits_and_range() {
        let mut buf = Buffer::default();
        buf.set_data(8, Some(&[0, 1, 2, 3, 4, 5, 6, 7]), GL_STATIC_DRAW)
            .unwrap();
        let (r, w) = (GL_MAP_READ_BIT, GL_MAP_WRITE_BIT);
        assert_eq!(buf.map_range(-1, 2, r), Err(GlError::InvalidValue));
        assert_eq!(buf.map_range(4, 5, r), Err(GlError::InvalidValue));
        assert_eq!(buf.map_range(0, 2, 0x40), Err(GlError::InvalidValue));
        assert_eq!(buf.map_range(0, 0, r), Err(GlError::InvalidOperation));
        assert_eq!(buf.map_range(0, 2, 0), Err(GlError::InvalidOperation));
        assert_eq!(
            buf.map_range(0, 2, r | GL_MAP_UNSYNCHRONIZED_BIT),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            buf.map_range(0, 2, r | GL_MAP_FLUSH_EXPLICIT_BIT),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(buf.flush_range(0, 1), Err(GlError::InvalidOperation));
        let p = buf.map_range(3, 4, w | GL_MAP_FLUSH_EXPLICIT_BIT).unwrap();
        assert_eq!(p as usize, buf.data.as_ptr() as usize + 3);
        assert_eq!(buf.map_pointer(), p as usize);
        assert_eq!(buf.parameter(GL_BUFFER_MAP_OFFSET), Ok(3));
        assert_eq!(buf.parameter(GL_BUFFER_MAP_LENGTH), Ok(4));
        assert_eq!(buf.parameter(GL_BUFFER_ACCESS), Ok(GL_WRITE_ONLY as i32));
        assert_eq!(buf.flush_range(1, 3), Ok(()));
        assert_eq!(buf.flush_range(1, 4), Err(GlError::InvalidValue));
        assert_eq!(buf.map_range(0, 1, r), Err(GlError::InvalidOperation));
        assert_eq!(buf.unmap(), Ok(true));
        assert_eq!(buf.parameter(GL_BUFFER_ACCESS_FLAGS), Ok(0));
        buf.map(GL_READ_WRITE).unwrap();
        assert_eq!(buf.parameter(GL_BUFFER_ACCESS_FLAGS), Ok((r | w) as i32));
        assert_eq!(buf.parameter(GL_BUFFER_MAP_LENGTH), Ok(8));
    }

    const GL_ZERO_USAGE: GLenum = 0;
}
