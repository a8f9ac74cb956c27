//! The GL entry points, grouped as the spec groups the commands.

pub mod arrays;
pub mod attrib;
pub mod attrib_stack;
pub mod attribs;
pub mod eval;
pub mod fragment_ops;
pub mod framebuffer;
pub mod lighting;
pub mod lists;
pub mod matrix;
pub mod multisample;
pub mod pixels;
pub mod query;
pub mod raster_pos;
pub mod select;
pub mod state;
pub mod stencil;
pub mod texgen;
pub mod texture;
pub mod texture_targets;
pub mod texture_units;
pub mod unimplemented;
