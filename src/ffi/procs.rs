//! Entry points by name, for `glXGetProcAddress`, `OSMesaGetProcAddress` and
//! `glutGetProcAddress`.

use core::ffi::c_void;

/// The address of softgl's own exported function `name`, if it has one.
pub fn lookup(name: &str) -> Option<*const c_void> {
    let _ = name;
    None
}
