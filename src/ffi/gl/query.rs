//! State queries: `glGet*v`, `glIsEnabled`, `glGetString`, `glGetError`.

use core::ffi::c_void;
use std::ptr;

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{query, write_array};
use crate::gl::{GlError, enable, get};

/// Runs a `glGet*v`: converts the value with `convert` and writes it.
fn get_values<T: Copy>(name: &'static str, pname: GLenum, params: *mut T, convert: impl FnOnce(&get::Value) -> Vec<T>) {
    query(name, (), |ctx| {
        let v = get::get(ctx, pname)?;
        let out = convert(&v);
        // SAFETY: the caller provides room for the values pname returns, as
        // the GL API requires; null is checked.
        if unsafe { write_array(params, &out) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

/// # Safety
/// `params` must be null or have room for every value `pname` returns (at most 16).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    get_values("glGetBooleanv", pname, params, |v| {
        v.as_bools().into_iter().map(GLboolean::from).collect()
    });
}

/// # Safety
/// `params` must be null or have room for every value `pname` returns (at most 16).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    get_values("glGetIntegerv", pname, params, get::Value::as_ints);
}

/// # Safety
/// `params` must be null or have room for every value `pname` returns (at most 16).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    get_values("glGetFloatv", pname, params, get::Value::as_floats);
}

/// # Safety
/// `params` must be null or have room for every value `pname` returns (at most 16).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    get_values("glGetDoublev", pname, params, |v| v.values().to_vec());
}

/// The vertex-array pointers (feedback and selection buffers read as null:
/// softgl has no feedback or selection mode).
///
/// # Safety
/// `params` must be null or have room for one pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    query("glGetPointerv", (), |ctx| {
        let a = &ctx.arrays;
        let p = match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.pointer,
            GL_NORMAL_ARRAY_POINTER => a.normal.pointer,
            GL_COLOR_ARRAY_POINTER => a.color.pointer,
            GL_INDEX_ARRAY_POINTER => a.index.pointer,
            GL_TEXTURE_COORD_ARRAY_POINTER => a.texcoord[a.client_unit].pointer,
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.pointer,
            GL_FEEDBACK_BUFFER_POINTER => ctx.render_mode.feedback.pointer,
            GL_SELECTION_BUFFER_POINTER => ctx.render_mode.select.pointer,
            crate::abi::glext::GL_SECONDARY_COLOR_ARRAY_POINTER => a.secondary_color.pointer,
            crate::abi::glext::GL_FOG_COORDINATE_ARRAY_POINTER => a.fog_coord.pointer,
            _ => return Err(GlError::InvalidEnum),
        };
        // SAFETY: one pointer is written; null is checked.
        if unsafe { write_array(params, &[p as *mut c_void]) } {
            Ok(())
        } else {
            Err(GlError::InvalidValue)
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    query("glIsEnabled", GL_FALSE, |ctx| {
        enable::is_enabled(ctx, cap).map(GLboolean::from)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetError() -> GLenum {
    query("glGetError", GL_NO_ERROR, |ctx| Ok(ctx.take_error()))
}

/// What `glGetString` reports.
pub const VENDOR: &std::ffi::CStr = c"softgl";

/// `GL_VERSION`: the version `gl::version` computes from what softgl
/// implements, and softgl's own; or, as a testing aid,
/// `SOFTGL_GL_VERSION_OVERRIDE` (see [`version_override`]).
pub fn version() -> &'static std::ffi::CStr {
    static S: std::sync::OnceLock<std::ffi::CString> = std::sync::OnceLock::new();
    S.get_or_init(|| {
        let env = std::env::var("SOFTGL_GL_VERSION_OVERRIDE").ok();
        let v = version_override(env.as_deref())
            .unwrap_or_else(|| crate::gl::version::version(crate::ffi::stand_ins::implemented));
        std::ffi::CString::new(format!("{v} softgl {}", env!("CARGO_PKG_VERSION"))).expect("no NUL")
    })
}

/// The version `SOFTGL_GL_VERSION_OVERRIDE` asks `GL_VERSION` to report
/// (like Mesa's `MESA_GL_VERSION_OVERRIDE`): `major.minor`, anything else
/// ignored. It changes only the string, never what softgl implements: a way
/// to run a test suite's version-gated tests before the version is complete.
pub fn version_override(value: Option<&str>) -> Option<&str> {
    let v = value?.trim();
    let (major, minor) = v.split_once('.')?;
    let digits = |s: &str| !s.is_empty() && s.len() <= 2 && s.bytes().all(|b| b.is_ascii_digit());
    (digits(major) && digits(minor)).then_some(v)
}

/// `GL_EXTENSIONS`: the names of `gl::version::EXTENSIONS`.
pub fn extensions() -> &'static std::ffi::CStr {
    static S: std::sync::OnceLock<std::ffi::CString> = std::sync::OnceLock::new();
    S.get_or_init(|| std::ffi::CString::new(crate::gl::version::EXTENSIONS.join(" ")).expect("no NUL"))
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    // The context's renderer string lives as long as the context.
    let s = query("glGetString", None, |ctx| {
        Ok(Some(match name {
            GL_VENDOR => VENDOR.as_ptr(),
            GL_RENDERER => ctx.renderer().as_ptr(),
            GL_VERSION => version().as_ptr(),
            GL_EXTENSIONS => extensions().as_ptr(),
            _ => return Err(GlError::InvalidEnum),
        }))
    });
    s.map_or(ptr::null(), |s| s.cast())
}

#[cfg(test)]
mod tests {
    use super::version_override;

    #[test]
    fn version_override_takes_only_major_dot_minor() {
        assert_eq!(version_override(Some("1.5")), Some("1.5"));
        assert_eq!(version_override(Some(" 2.1 ")), Some("2.1"));
        assert_eq!(version_override(None), None);
        for bad in ["", "1", "1.", ".5", "1.5x", "one.five", "1.5 softgl"] {
            assert_eq!(version_override(Some(bad)), None, "{bad:?}");
        }
    }
}
