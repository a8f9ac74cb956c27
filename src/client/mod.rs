//! The C API seen from its clients: how GLU and GLUT call the GL and OSMesa,
//! and how GLUT calls the program's callbacks.
//!
//! GLU and GLUT are clients of the C API like any program. Every GL and
//! OSMesa function they use is looked up by name with
//! `dlsym(RTLD_DEFAULT, name)`, so the first library in the global symbol
//! scope wins (Mesa's when it is preloaded, softgl's own exports otherwise),
//! and then with [`crate::ffi::procs::lookup`] (softgl's own functions when
//! dlsym cannot see them, as inside a Rust test binary).
//!
//! Outside [`crate::ffi`] this is the only module with `unsafe` code: the
//! lookups, the calls through the function pointers found, and the calls of
//! the program's callbacks. Everything it offers is safe to call.
//!
//! - [`osmesa`]: contexts, buffers and the GL queries GLUT makes ([`api`]).
//! - [`gl`]: the drawing and matrix calls of GLU and GLUT geometry ([`gl()`]),
//!   and the [`Immediate`] sink they draw into.
//! - [`callbacks`]: the program's callbacks, their C types and their calls.

use core::ffi::c_void;

pub mod callbacks;
pub mod gl;
pub mod osmesa;
pub mod texture;

pub use gl::{GlSink, Immediate, gl};
pub use osmesa::{Api, ContextHandle, api};

/// The address of the C function `name` in the global scope, or softgl's own.
pub fn symbol(name: &str) -> Option<*const c_void> {
    let cname = std::ffi::CString::new(name).ok()?;
    // SAFETY: dlsym with RTLD_DEFAULT only reads the NUL-terminated name.
    let p = unsafe { libc::dlsym(libc::RTLD_DEFAULT, cname.as_ptr()) };
    if !p.is_null() {
        return Some(p as *const c_void);
    }
    crate::ffi::procs::lookup(name).filter(|p| !p.is_null())
}

/// The base address of the loaded object that defines `p`.
fn object_of(p: *const c_void) -> Option<usize> {
    // SAFETY: Dl_info is plain data; zeroed is a valid value.
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    // SAFETY: dladdr only reads the loader's tables and fills `info`.
    let found = unsafe { libc::dladdr(p, &mut info) };
    (found != 0).then_some(info.dli_fbase as usize)
}

/// softgl's own function `name`, when softgl's OSMesa is the one in use
/// (under a Mesa reference run softgl's library is loaded too, yet its
/// functions do not apply to Mesa's contexts).
fn native(name: &str) -> Option<*const c_void> {
    let own = symbol(name)?;
    let osmesa = symbol("OSMesaCreateContextAttribs").or_else(|| symbol("OSMesaCreateContextExt"))?;
    match (object_of(own), object_of(osmesa)) {
        (Some(a), Some(b)) if a == b => Some(own),
        // Outside a loaded object (a Rust test binary): both are softgl's.
        (None, None) => Some(own),
        _ => None,
    }
}

/// Registers `f` to run when the process exits (after the program's own
/// later-registered handlers, as atexit orders them).
pub fn register_at_exit(f: extern "C" fn()) -> bool {
    // SAFETY: `f` is a plain function of this library that takes nothing and
    // stays mapped until the process ends (libGL is not unloaded).
    unsafe { libc::atexit(f) == 0 }
}

/// Looks up `$name` as a function of type `$ty`.
macro_rules! resolve {
    ($name:literal, $ty:ty) => {
        $crate::client::symbol($name).map(|p| {
            // SAFETY: `$name` is a standard GL/OSMesa (or softgl) entry point
            // whose C signature is exactly `$ty`; a data pointer from dlsym
            // is a valid function address on the platforms softgl supports.
            unsafe { std::mem::transmute::<*const c_void, $ty>(p) }
        })
    };
}
use resolve;
