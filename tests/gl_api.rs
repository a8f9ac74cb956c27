//! The GL API as loaders see it: every GL 1.0-2.1 name (and every other name
//! of a GL 1.x function) resolves through `glXGetProcAddress` to something
//! callable; what softgl lacks raises `GL_INVALID_OPERATION`; and
//! `GL_VERSION` / `GL_EXTENSIONS` promise only functions softgl implements.

use std::ffi::{CStr, CString, c_void};
use std::ptr;

use softgl::abi::gl::*;
use softgl::abi::osmesa::*;
use softgl::abi::types::*;
use softgl::ffi::gl::query::{glGetError, glGetString};
use softgl::ffi::glx::glXGetProcAddressARB;
use softgl::ffi::osmesa::*;
use softgl::ffi::{procs, stand_ins};
use softgl::gl::version;

fn proc_address(name: &str) -> Option<unsafe extern "C" fn()> {
    let c = CString::new(name).unwrap();
    // SAFETY: a NUL-terminated name.
    unsafe { glXGetProcAddressARB(c.as_ptr().cast()) }
}

/// Runs `f` with a current 8x8 RGBA context.
fn with_context(f: impl FnOnce()) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; 8 * 8 * 4];
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast::<c_void>(), GL_UNSIGNED_BYTE, 8, 8),
        GL_TRUE
    );
    f();
    OSMesaDestroyContext(ctx);
}

fn gl_string(name: GLenum) -> String {
    let p = glGetString(name);
    assert!(!p.is_null());
    // SAFETY: glGetString returns a static NUL-terminated string.
    unsafe { CStr::from_ptr(p.cast()) }.to_str().unwrap().to_string()
}

#[test]
fn every_gl_name_resolves() {
    let missing: Vec<_> = version::all_functions()
        .into_iter()
        .filter(|n| proc_address(n).is_none())
        .collect();
    assert!(missing.is_empty(), "no function for {missing:?}");
    assert!(proc_address("glNoSuchFunction").is_none());
}

#[test]
fn a_missing_function_raises_invalid_operation() {
    // glCreateShader (GL 2.0) and glUniform4f are not softgl functions.
    assert!(procs::lookup("glCreateShader").is_none());
    let create = proc_address("glCreateShader").unwrap();
    let uniform = proc_address("glUniform4f").unwrap();
    assert_ne!(create as usize, uniform as usize, "one stand-in per name, to name it");
    with_context(|| {
        // SAFETY: the stand-ins ignore their arguments; these are the real
        // signatures a program would cast to.
        let create: unsafe extern "C" fn(GLenum) -> GLuint = unsafe { std::mem::transmute(create) };
        let uniform: unsafe extern "C" fn(GLint, f32, f32, f32, f32) = unsafe { std::mem::transmute(uniform) };
        assert_eq!(unsafe { create(0x8B31) }, 0);
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        unsafe { uniform(1, 1.0, 2.0, 3.0, 4.0) };
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        assert_eq!(glGetError(), GL_NO_ERROR);
    });
    // With no current context, a stand-in does nothing at all.
    let create: unsafe extern "C" fn(GLenum) -> GLuint = unsafe { std::mem::transmute(create) };
    assert_eq!(unsafe { create(0x8B31) }, 0);
}

#[test]
fn the_version_promises_only_implemented_functions() {
    let mut reported = String::new();
    let mut extensions = String::new();
    with_context(|| {
        reported = gl_string(GL_VERSION);
        extensions = gl_string(GL_EXTENSIONS);
    });
    let number = reported.split(' ').next().unwrap().to_string();
    assert!(version::versions_up_to(&number).count() >= 2, "GL_VERSION `{reported}`");
    // Every function of every version up to GL_VERSION is softgl's own
    // export; from 1.2 on none of them is a stand-in. (1.0 and 1.1 are the
    // floor softgl reports, see gl::version.)
    for v in version::versions_up_to(&number) {
        for f in version::functions(v) {
            assert!(procs::lookup(f).is_some(), "GL {v}'s {f} is not a softgl export");
            if v > "1.1" {
                assert!(stand_ins::implemented(f), "GL {v}'s {f} is not implemented");
            }
        }
    }
    // The next version is not complete with the versions before it (else
    // it would be reported; its own functions alone may all be there).
    if let Some(next) = ["1.2", "1.3", "1.4", "1.5", "2.0", "2.1"]
        .iter()
        .find(|v| **v > number.as_str())
    {
        let missing = version::versions_up_to(next)
            .flat_map(version::functions)
            .any(|f| !stand_ins::implemented(f));
        assert!(missing, "GL {next} is complete but GL_VERSION says {number}");
    }
    let listed: Vec<&str> = extensions.split(' ').collect();
    assert_eq!(listed, version::EXTENSIONS);
    for ext in listed {
        for f in version::functions(ext) {
            assert!(stand_ins::implemented(f), "{ext}'s {f} is not implemented");
        }
    }
}

#[test]
fn enabling_a_client_array_with_gl_enable_works_and_is_reported() {
    use softgl::ffi::gl::query::glIsEnabled;
    use softgl::ffi::gl::state::{glDisable, glEnable};
    softgl::gl::diagnostics::set_enabled(true);
    with_context(|| {
        glEnable(GL_NORMAL_ARRAY);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(glIsEnabled(GL_NORMAL_ARRAY), GL_TRUE);
        glDisable(GL_NORMAL_ARRAY);
        assert_eq!(glIsEnabled(GL_NORMAL_ARRAY), GL_FALSE);
        glEnable(0x1234);
        assert_eq!(glGetError(), GL_INVALID_ENUM);
    });
    let report = softgl::gl::diagnostics::report().unwrap_or_default();
    assert!(
        report.contains("glEnable(GL_NORMAL_ARRAY) was called (once)")
            && report.contains("glEnableClientState(GL_NORMAL_ARRAY)")
            && report.contains("glDisable(GL_NORMAL_ARRAY)"),
        "{report}"
    );
}
