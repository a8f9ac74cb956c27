//! Display-list entry points (OpenGL 1.5 §5.4).

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{command_anywhere, command_immediate, query};
use crate::gl::GlError;

#[unsafe(no_mangle)]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    command_immediate("glNewList", |ctx| ctx.lists_mut().new_list(list, mode));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEndList() {
    command_immediate("glEndList", |ctx| ctx.lists_mut().end_list());
}

#[unsafe(no_mangle)]
pub extern "C" fn glCallList(list: GLuint) {
    command_anywhere("glCallList", move |ctx| {
        ctx.call_list(list);
        Ok(())
    });
}

/// The list names `glCallLists` reads, by type (before the list base).
fn list_names(n: GLsizei, type_: GLenum, lists: *const GLvoid) -> Result<Vec<u32>, GlError> {
    if n < 0 {
        return Err(GlError::InvalidValue);
    }
    let size = match type_ {
        GL_BYTE | GL_UNSIGNED_BYTE | GL_2_BYTES | GL_3_BYTES | GL_4_BYTES => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
        _ => return Err(GlError::InvalidEnum),
    };
    let per_name = match type_ {
        GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_4_BYTES => 4,
        _ => 1,
    };
    if n == 0 {
        return Ok(Vec::new());
    }
    if lists.is_null() {
        return Err(GlError::InvalidValue);
    }
    let bytes = n as usize * size * per_name;
    // SAFETY: glCallLists reads n names of the given type from `lists`, as
    // the C API requires; null is checked above.
    let data = unsafe { std::slice::from_raw_parts(lists.cast::<u8>(), bytes) };
    Ok((0..n as usize)
        .map(|i| match type_ {
            GL_BYTE => data[i] as i8 as i32 as u32,
            GL_UNSIGNED_BYTE => u32::from(data[i]),
            GL_SHORT => i16::from_ne_bytes([data[2 * i], data[2 * i + 1]]) as i32 as u32,
            GL_UNSIGNED_SHORT => u32::from(u16::from_ne_bytes([data[2 * i], data[2 * i + 1]])),
            GL_INT | GL_UNSIGNED_INT => u32::from_ne_bytes(data[4 * i..4 * i + 4].try_into().expect("4 bytes")),
            GL_FLOAT => f32::from_ne_bytes(data[4 * i..4 * i + 4].try_into().expect("4 bytes")) as i64 as u32,
            // GL_n_BYTES: big-endian byte groups.
            _ => data[i * per_name..(i + 1) * per_name]
                .iter()
                .fold(0u32, |a, &b| (a << 8) | u32::from(b)),
        })
        .collect())
}

#[unsafe(no_mangle)]
pub extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    // The names are read now (client memory); the base is added when the
    // lists run, as the spec says.
    let names = list_names(n, type_, lists);
    command_anywhere("glCallLists", move |ctx| {
        let names = names.clone()?;
        let base = ctx.lists().base;
        for name in names {
            ctx.call_list(base.wrapping_add(name));
        }
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glListBase(base: GLuint) {
    crate::ffi::boundary::command("glListBase", move |ctx| {
        ctx.lists_mut().base = base;
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    query("glGenLists", 0, |ctx| ctx.lists_mut().gen_lists(range))
}

#[unsafe(no_mangle)]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    command_immediate("glDeleteLists", |ctx| ctx.lists_mut().delete_lists(list, range));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    query("glIsList", GL_FALSE, |ctx| {
        Ok(GLboolean::from(ctx.lists().is_list(list)))
    })
}
