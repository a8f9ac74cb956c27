//! A bound on softgl running itself.
//!
//! Every process softgl starts (a compiler, a program) gets
//! `SOFTGL_TOOL_DEPTH` one higher than softgl's own. A softgl started that
//! way (`make CC="softgl cc"`, `CC="ccache softgl cc"`, a program that calls
//! softgl) knows it is nested: it ignores $CC (see `Compiler::find`), and past
//! [`MAX_DEPTH`] it refuses to do anything, so that no chain of softgl
//! processes can grow without bound.

use std::process::Command;

use crate::error::{Failure, Result};

pub const VARIABLE: &str = "SOFTGL_TOOL_DEPTH";

/// The deepest nesting allowed: softgl → ccache → softgl cc → gcc needs 1.
pub const MAX_DEPTH: u32 = 4;

/// How many softgl processes started this one (0: a user did).
pub fn current() -> u32 {
    std::env::var(VARIABLE)
        .ok()
        .and_then(|v| v.trim().parse().ok())
        // anything unreadable counts as deep: it came from somewhere odd
        .unwrap_or_else(|| {
            if std::env::var_os(VARIABLE).is_some() {
                MAX_DEPTH
            } else {
                0
            }
        })
}

/// Fails when softgl is nested too deep.
pub fn check() -> Result<()> {
    let depth = current();
    if depth >= MAX_DEPTH {
        return Err(Failure::setup(format!(
            "softgl was started by softgl {depth} levels deep ({VARIABLE}={depth}) and stops here: \
             is $CC, or the program being run, softgl itself? Set CC to a real compiler (gcc)"
        )));
    }
    Ok(())
}

/// Marks a process softgl starts as nested one level deeper.
pub fn mark_child(cmd: &mut Command) {
    cmd.env(VARIABLE, (current().saturating_add(1)).to_string());
}
