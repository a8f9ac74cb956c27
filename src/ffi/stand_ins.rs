//! Stand-ins for the GL 1.0–2.1 functions softgl does not export, so that
//! `glXGetProcAddress` and its kin never hand a program a null pointer for a
//! GL name (Mesa hands out a function for every one). Calling one raises
//! `GL_INVALID_OPERATION` and reports, once, that the function is not
//! implemented. build.rs writes one per name of `src/gl/api/functions.txt`
//! that no `extern "C"` function of `src/ffi/` defines.
//!
//! They are reached only through `procs::lookup_proc`, never linked by name.

use crate::ffi::boundary::with_current;
use crate::gl::GlError;

include!(concat!(env!("OUT_DIR"), "/stand_ins.rs"));

// Each stand-in is declared `extern "C" fn() -> usize` whatever the real
// function's signature. That is sound on the SysV ABIs softgl targets
// (x86_64, and AArch64 alike): arguments travel in registers and in stack
// slots the caller allocates and frees, so a callee that reads none of them
// leaves the caller's frame as it expects; integer and pointer results are
// read from the register the stand-in zeroes (no GL 1.0-2.1 function returns
// a float or a struct).
#[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
compile_error!("the GL stand-ins assume a caller-cleans-up calling convention (x86_64 or AArch64 SysV)");

/// The body of every stand-in: `GL_INVALID_OPERATION`, and a one-time note
/// on stderr. Returns the 0 (or null) the caller reads as the result.
fn not_implemented(name: &'static str) -> usize {
    with_current(name, 0, |os| {
        os.gl.report_unimplemented(name);
        os.gl.record_error(GlError::InvalidOperation);
        0
    })
}

/// The stand-in for `name`, if `name` is a GL function softgl lacks.
pub fn lookup(name: &str) -> Option<usize> {
    use std::sync::OnceLock;
    static TABLE: OnceLock<Vec<(&'static str, usize)>> = OnceLock::new();
    let t = TABLE.get_or_init(|| {
        let mut t = stand_in_table();
        t.sort_unstable_by_key(|e| e.0);
        t
    });
    t.binary_search_by_key(&name, |e| e.0).ok().map(|i| t[i].1)
}

/// Whether softgl implements `name`: it exports it, and the export is not one
/// of the stand-ins of `src/ffi/gl/unimplemented.rs`.
pub fn implemented(name: &str) -> bool {
    super::procs::lookup(name).is_some() && !UNIMPLEMENTED_EXPORTS.contains(&name)
}
