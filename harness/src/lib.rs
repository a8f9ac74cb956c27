//! softgl's harness: what the `softgl` tool, the benchmark runner and the
//! tests share, kept out of the library programs link (libGL.so and the
//! other names of `libsoftgl.so`).
//!
//! - [`compare`]: per-pixel metrics between two renderings, and heat maps.
//! - [`jobs`]: running independent jobs on a few threads.
#![forbid(unsafe_code)]

pub mod compare;
pub mod jobs;
