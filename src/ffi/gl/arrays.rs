//! Vertex-array entry points (OpenGL 1.5 §2.8). The arrays live in the
//! program's memory; this is where softgl reads them, element by element,
//! only at the indices a draw call uses.

use glam::{Vec3, Vec4};

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{command, command_anywhere, command_immediate, with_current};
use crate::gl::arrays::{Array, ArrayPointer};
use crate::gl::texture::MAX_UNITS;
use crate::gl::{Context, GlError, GlResult};
use crate::pipeline::assemble::Mode;

/// The attributes of one array element, converted as the matching
/// immediate-mode command would convert them.
#[derive(Clone, Copy, Debug, Default)]
struct Element {
    vertex: Option<[f32; 4]>,
    normal: Option<[f32; 3]>,
    color: Option<[f32; 4]>,
    /// Per texture unit.
    texcoord: [Option<[f32; 4]>; MAX_UNITS],
    secondary_color: Option<[f32; 4]>,
    fog_coord: Option<f32>,
    edge: Option<bool>,
}

/// How integer components become floats.
#[derive(Clone, Copy)]
enum Scale {
    /// Positions and texture coordinates: the value itself.
    Direct,
    /// Colours and normals: mapped to [-1, 1] or [0, 1] by type.
    Normalized,
}

/// An enabled array as a draw reads it: `array.pointer` is an address,
/// and reads stop at `end` (the end of a buffer object's store; `usize::MAX`
/// for client memory, whose extent only the program knows).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Source {
    array: ArrayPointer,
    end: usize,
}

/// The arrays of a draw, with buffer objects' offsets made addresses.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sources {
    vertex: Source,
    normal: Source,
    color: Source,
    texcoord: [Source; MAX_UNITS],
    /// The units whose texture coordinate array is enabled (bit per unit).
    texcoord_units: u32,
    edge_flag: Source,
    secondary_color: Source,
    fog_coord: Source,
}

/// The arrays `ctx` draws from now. An array in a buffer object reads its
/// store, which must not be mapped (`GL_INVALID_OPERATION`, OpenGL 1.5
/// §2.9.3). The addresses stay valid while the draw runs: drawing never
/// changes a buffer object.
pub(crate) fn sources(ctx: &Context) -> GlResult<Sources> {
    let resolve = |a: &ArrayPointer| -> GlResult<Source> {
        if !a.enabled || a.buffer == 0 {
            return Ok(Source {
                array: *a,
                end: usize::MAX,
            });
        }
        let b = ctx.buffers.bound(a.buffer)?;
        if b.mapped.is_some() {
            return Err(GlError::InvalidOperation);
        }
        let base = b.data.as_ptr() as usize;
        let mut array = *a;
        array.pointer = base.saturating_add(a.pointer);
        Ok(Source {
            array,
            end: base + b.data.len(),
        })
    };
    let a = &ctx.arrays;
    let mut texcoord = [resolve(&a.texcoord[0])?; MAX_UNITS];
    for (t, array) in texcoord.iter_mut().zip(&a.texcoord).skip(1) {
        *t = resolve(array)?;
    }
    Ok(Sources {
        vertex: resolve(&a.vertex)?,
        normal: resolve(&a.normal)?,
        color: resolve(&a.color)?,
        texcoord,
        texcoord_units: a
            .texcoord
            .iter()
            .enumerate()
            .filter(|(_, t)| t.enabled && t.pointer != 0)
            .fold(0, |m, (u, _)| m | 1 << u),
        edge_flag: resolve(&a.edge_flag)?,
        secondary_color: resolve(&a.secondary_color)?,
        fog_coord: resolve(&a.fog_coord)?,
    })
}

/// Reads component `k` of element `i` of `s` (0 past the end of a buffer
/// object's store).
///
/// # Safety
/// Client memory at `s.array.pointer` must hold at least `i + 1` elements
/// of the array's layout, as the program promised when it set the pointer
/// and enabled the array; a buffer object's store must be alive.
unsafe fn component(s: &Source, i: usize, k: usize, scale: Scale) -> f32 {
    let a = &s.array;
    let addr = i
        .checked_mul(a.step())
        .and_then(|o| o.checked_add(k * a.type_size()))
        .and_then(|o| o.checked_add(a.pointer));
    let Some(addr) = addr.filter(|at| at.checked_add(a.type_size()).is_some_and(|e| e <= s.end)) else {
        return 0.0;
    };
    let at = addr as *const u8;
    // SAFETY: per this function's contract, and inside the store for a
    // buffer object (checked above); unaligned reads are allowed.
    unsafe {
        match (a.ty, scale) {
            (GL_FLOAT, _) => at.cast::<f32>().read_unaligned(),
            (GL_DOUBLE, _) => at.cast::<f64>().read_unaligned() as f32,
            (GL_BYTE, Scale::Direct) => f32::from(at.cast::<i8>().read_unaligned()),
            (GL_UNSIGNED_BYTE, Scale::Direct) => f32::from(at.read_unaligned()),
            (GL_SHORT, Scale::Direct) => f32::from(at.cast::<i16>().read_unaligned()),
            (GL_UNSIGNED_SHORT, Scale::Direct) => f32::from(at.cast::<u16>().read_unaligned()),
            (GL_INT, Scale::Direct) => at.cast::<i32>().read_unaligned() as f32,
            (GL_UNSIGNED_INT, Scale::Direct) => at.cast::<u32>().read_unaligned() as f32,
            (GL_BYTE, Scale::Normalized) => super::attrib::snorm8(at.cast::<i8>().read_unaligned()),
            (GL_UNSIGNED_BYTE, Scale::Normalized) => super::attrib::unorm8(at.read_unaligned()),
            (GL_SHORT, Scale::Normalized) => super::attrib::snorm16(at.cast::<i16>().read_unaligned()),
            (GL_UNSIGNED_SHORT, Scale::Normalized) => super::attrib::unorm16(at.cast::<u16>().read_unaligned()),
            (GL_INT, Scale::Normalized) => super::attrib::snorm32(at.cast::<i32>().read_unaligned()),
            (_, Scale::Normalized) => super::attrib::unorm32(at.cast::<u32>().read_unaligned()),
            _ => 0.0,
        }
    }
}

/// Element `i` of the enabled arrays.
///
/// # Safety
/// Every enabled array must hold element `i` (see [`component`]).
unsafe fn fetch(arrays: &Sources, i: usize) -> Element {
    let read4 = |a: &Source, scale: Scale, fill: [f32; 4]| -> [f32; 4] {
        let mut v = fill;
        if a.array.is_bgra() {
            // SAFETY: as below.
            let [b, g, r, alpha] = std::array::from_fn(|k| unsafe { component(a, i, k, scale) });
            return [r, g, b, alpha];
        }
        for (k, c) in v.iter_mut().enumerate().take(a.array.size as usize) {
            // SAFETY: the caller guarantees element i of this enabled array.
            *c = unsafe { component(a, i, k, scale) };
        }
        v
    };
    let on = |a: &Source| a.array.enabled && a.array.pointer != 0;
    let a = arrays;
    Element {
        vertex: on(&a.vertex).then(|| read4(&a.vertex, Scale::Direct, [0.0, 0.0, 0.0, 1.0])),
        normal: on(&a.normal).then(|| {
            let n = read4(&a.normal, Scale::Normalized, [0.0; 4]);
            [n[0], n[1], n[2]]
        }),
        color: on(&a.color).then(|| read4(&a.color, Scale::Normalized, [0.0, 0.0, 0.0, 1.0])),
        texcoord: std::array::from_fn(|u| {
            (a.texcoord_units & 1 << u != 0).then(|| read4(&a.texcoord[u], Scale::Direct, [0.0, 0.0, 0.0, 1.0]))
        }),
        secondary_color: on(&a.secondary_color)
            .then(|| read4(&a.secondary_color, Scale::Normalized, [0.0, 0.0, 0.0, 1.0])),
        fog_coord: on(&a.fog_coord).then(|| read4(&a.fog_coord, Scale::Direct, [0.0; 4])[0]),
        // SAFETY: as above; edge flags are one GLboolean each.
        edge: on(&a.edge_flag).then(|| unsafe { component(&a.edge_flag, i, 0, Scale::Direct) } != 0.0),
    }
}

/// What `glArrayElement` does with an element: the attributes, then the
/// vertex (which ends it).
fn apply(ctx: &mut Context, e: &Element) {
    apply_attributes(ctx, e);
    if let Some(v) = e.vertex {
        ctx.vertex(Vec4::from_array(v));
    }
}

/// The attributes of an element, without its vertex.
fn apply_attributes(ctx: &mut Context, e: &Element) {
    if let Some(f) = e.edge {
        ctx.set_edge_flag(f);
    }
    for (u, t) in e.texcoord.iter().enumerate() {
        if let Some(t) = t {
            ctx.set_unit_texcoord(u, Vec4::from_array(*t));
        }
    }
    if let Some(c) = e.secondary_color {
        ctx.set_secondary_color(Vec4::from_array(c));
    }
    if let Some(f) = e.fog_coord {
        ctx.set_fog_coord(f);
    }
    if let Some(c) = e.color {
        ctx.set_color(Vec4::from_array(c));
    }
    if let Some(n) = e.normal {
        ctx.set_normal(Vec3::from_array(n));
    }
}

/// Draws `indices` of the enabled arrays as one `glBegin(mode)`/`glEnd`.
/// While a display list is compiling, the elements are read now and the
/// list keeps them; otherwise they are read as they are drawn.
/// Runs the draw `f` and puts back the current values and materials it
/// changed: after glDrawArrays / glDrawElements the values of the enabled
/// arrays are indeterminate (OpenGL 1.5 §2.8), and Mesa leaves them (and
/// the materials GL_COLOR_MATERIAL tracks) as they were before the draw,
/// from a display list too. (glArrayElement does set them, as glColor.)
fn keeping_current(ctx: &mut Context, f: impl FnOnce(&mut Context) -> GlResult) -> GlResult {
    ctx.write_pending_color();
    let (current, material) = (ctx.current, ctx.state().lighting.material);
    let result = f(ctx);
    ctx.current = current;
    // The colour the draw gave the tracked properties, written so that
    // the materials can be compared and put back.
    ctx.write_pending_color();
    // Only a tracked colour changes the materials; restoring them is a
    // state change (which ends a batch of quads), so only then.
    if ctx.state().lighting.material != material {
        ctx.state_mut().lighting.material = material;
    }
    result
}

pub(crate) fn draw(name: &'static str, mode: GLenum, indices: Result<Vec<usize>, GlError>) {
    let compiling = with_current(name, false, |os| os.gl.lists().compiling().is_some());
    if compiling {
        let elements: Result<Vec<Element>, GlError> = indices.and_then(|idx| {
            with_current(name, Ok(Vec::new()), |os| {
                // Buffer objects are read now too: the list keeps the values.
                let src = sources(&os.gl)?;
                // SAFETY: drawing these indices is the program's promise that
                // the enabled arrays hold them (the GL API contract).
                Ok(idx.iter().map(|&i| unsafe { fetch(&src, i) }).collect())
            })
        });
        command(name, move |ctx| {
            let elements = elements.as_ref().map_err(|e| *e)?;
            Mode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
            keeping_current(ctx, |ctx| {
                ctx.begin(mode)?;
                for e in elements {
                    apply(ctx, e);
                }
                ctx.end()
            })
        });
    } else {
        command_immediate(name, |ctx| {
            let indices = indices?;
            Mode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
            let arrays = sources(ctx)?;
            // Indices that repeat (glDrawElements of a mesh) reuse the
            // vertices already processed; consecutive ones (glDrawArrays)
            // cannot.
            let shared = indices.windows(2).any(|w| w[1] != w[0].wrapping_add(1));
            keeping_current(ctx, |ctx| {
                ctx.begin(mode)?;
                for i in indices {
                    // SAFETY: as above; `ctx.begin` and the vertices change no
                    // buffer object, so their stores stay where `sources` found them.
                    let e = unsafe { fetch(&arrays, i) };
                    match e.vertex {
                        Some(v) if shared => {
                            apply_attributes(ctx, &e);
                            ctx.element_vertex(Vec4::from_array(v), i);
                        }
                        _ => apply(ctx, &e),
                    }
                }
                ctx.end()
            })
        });
    }
}

pub(crate) fn check_mode(mode: GLenum) -> GlResult {
    Mode::from_gl(mode).map(|_| ()).ok_or(GlError::InvalidEnum)
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    let indices = check_mode(mode).and_then(|()| {
        if first < 0 || count < 0 {
            return Err(GlError::InvalidValue);
        }
        Ok((first as usize..first as usize + count as usize).collect())
    });
    draw("glDrawArrays", mode, indices);
}

/// The indices of a `glDrawElements`: from the buffer bound to
/// `GL_ELEMENT_ARRAY_BUFFER` (`indices` is an offset into it), else from the
/// program's memory.
pub(crate) fn read_indices(
    name: &'static str,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) -> Result<Vec<usize>, GlError> {
    if count < 0 {
        return Err(GlError::InvalidValue);
    }
    let size = match type_ {
        GL_UNSIGNED_BYTE => 1,
        GL_UNSIGNED_SHORT => 2,
        GL_UNSIGNED_INT => 4,
        _ => return Err(GlError::InvalidEnum),
    };
    if count == 0 {
        return Ok(Vec::new());
    }
    let from_buffer = with_current(name, None, |os| {
        let b = os.gl.arrays.element_buffer;
        (b != 0).then(|| -> GlResult<Vec<usize>> {
            let buf = os.gl.buffers.bound(b)?;
            if buf.mapped.is_some() {
                return Err(GlError::InvalidOperation);
            }
            // Indices past the end of the store: the program's mistake.
            let range = (indices as usize)
                .checked_add(count as usize * size)
                .filter(|end| *end <= buf.data.len())
                .map(|end| indices as usize..end)
                .ok_or(GlError::InvalidOperation)?;
            Ok(decode_indices(&buf.data[range], size))
        })
    });
    if let Some(r) = from_buffer {
        return r;
    }
    if indices.is_null() {
        return Err(GlError::InvalidValue);
    }
    // SAFETY: glDrawElements reads `count` indices of `type_` from
    // `indices`, as the C API requires; null is checked above.
    let bytes = unsafe { std::slice::from_raw_parts(indices.cast::<u8>(), count as usize * size) };
    Ok(decode_indices(bytes, size))
}

/// Indices of `size` bytes each, in the machine's byte order.
fn decode_indices(bytes: &[u8], size: usize) -> Vec<usize> {
    match size {
        1 => bytes.iter().map(|&b| usize::from(b)).collect(),
        2 => bytes
            .chunks_exact(2)
            .map(|c| usize::from(u16::from_ne_bytes([c[0], c[1]])))
            .collect(),
        _ => bytes
            .chunks_exact(4)
            .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]) as usize)
            .collect(),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const GLvoid) {
    let idx = check_mode(mode).and_then(|()| read_indices("glDrawElements", count, type_, indices));
    draw("glDrawElements", mode, idx);
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    let idx = check_mode(mode).and_then(|()| {
        if end < start {
            return Err(GlError::InvalidValue);
        }
        read_indices("glDrawRangeElements", count, type_, indices)
    });
    draw("glDrawRangeElements", mode, idx);
}

#[unsafe(no_mangle)]
pub extern "C" fn glArrayElement(i: GLint) {
    // Read now (the element may be compiled into a list).
    let e = with_current("glArrayElement", None, |os| {
        let src = sources(&os.gl).ok()?;
        // SAFETY: naming element i is the program's promise that the enabled
        // arrays hold it (the GL API contract).
        (i >= 0).then(|| unsafe { fetch(&src, i as usize) })
    });
    command_anywhere("glArrayElement", move |ctx| {
        if let Some(e) = &e {
            apply(ctx, e);
        }
        Ok(())
    });
}

pub(crate) fn pointer(
    name: &'static str,
    array: Array,
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    ptr: *const GLvoid,
) {
    command_immediate(name, |ctx| {
        ctx.arrays.set_pointer(array, size, type_, stride, ptr as usize)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer("glVertexPointer", Array::Vertex, size, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer("glNormalPointer", Array::Normal, 3, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer("glColorPointer", Array::Color, size, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer("glTexCoordPointer", Array::TexCoord, size, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const GLvoid) {
    pointer("glEdgeFlagPointer", Array::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, ptr);
}

/// Colour-index arrays are accepted (softgl has no colour-index mode).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer("glIndexPointer", Array::Index, 1, type_, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    command_immediate("glEnableClientState", |ctx| ctx.arrays.set_enabled(cap, true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    command_immediate("glDisableClientState", |ctx| ctx.arrays.set_enabled(cap, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    command_immediate("glInterleavedArrays", |ctx| {
        ctx.arrays.interleaved(format, stride, pointer as usize)
    });
}
