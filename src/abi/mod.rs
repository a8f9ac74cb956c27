//! The C vocabulary: scalar types and enumerants, exactly as the system
//! headers spell them. cbindgen writes `include/GL/*.h` from these files and
//! from the `extern "C"` functions in [`crate::ffi`].
#![forbid(unsafe_code)]

pub mod gl;
pub mod glext;
pub mod glext_ext;
pub mod glext_types;
pub mod glu;
pub mod glut;
pub mod osmesa;
pub mod types;
