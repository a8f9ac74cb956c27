//! GL state, one file per state group (as Mesa's `main/` has it), and the
//! commands that change it. [`context::Context`] holds it all.

pub mod accum;
pub mod arrays;
pub mod attrib_stack;
pub mod buffers;
pub mod clip_plane;
pub mod context;
pub mod diagnostics;
pub mod enable;
pub mod error;
pub mod fragment_ops;
pub mod get;
pub mod lighting;
pub mod lists;
pub mod matrix;
pub mod pixels;
pub mod polygon;
pub mod raster_pos;

pub use context::Context;
pub use error::{GlError, GlResult};
