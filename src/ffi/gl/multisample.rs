//! `glSampleCoverage` (OpenGL 1.5 §4.1.3).

use crate::abi::types::*;
use crate::ffi::boundary::command;

#[unsafe(no_mangle)]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    command("glSampleCoverage", move |ctx| {
        let now = ctx.state().sample_coverage;
        let mut next = now;
        next.set(value, invert != 0);
        if next != now {
            // No derived setup reads it (there are no sample buffers).
            ctx.state_mut().sample_coverage = next;
        }
        Ok(())
    });
}
