//! GL state, one file per state group (as Mesa's `main/` has it), and the
//! commands that change it. [`context::Context`] holds it all.
#![forbid(unsafe_code)]

pub mod accum;
pub mod arrays;
pub mod attrib_stack;
pub mod buffer_objects;
pub mod buffers;
pub mod clip_plane;
pub mod context;
pub mod derive;
pub mod diagnostics;
pub mod enable;
pub mod error;
pub mod eval;
pub mod fragment_ops;
pub mod get;
pub mod lighting;
pub mod lists;
pub mod matrix;
pub mod multisample;
pub mod occlusion;
pub mod pixels;
pub mod point;
pub mod polygon;
pub mod raster_pos;
pub mod select;
pub mod stencil;
pub mod texgen;
pub mod texture;
pub mod version;

pub use context::Context;
pub use error::{GlError, GlResult};
