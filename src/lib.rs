//! softgl: legacy OpenGL 1.x (GL, GLU, a headless GLUT and the OSMesa API)
//! over a software rasterizer, exported with the C names and types of the
//! real headers.
//!
//! The module map follows the data: a C call enters [`ffi`], changes state in
//! [`gl`] (or feeds a vertex to the primitive being assembled); the stages in
//! [`pipeline`] transform, light, clip and rasterize it into the
//! [`framebuffer`]. [`glu`] and [`glut`] are clients of the GL above it,
//! calling it through [`client`].
//!
//! `unsafe` code lives in [`ffi`] (the C boundary) and [`client`] (calls
//! through C function pointers) only; every other module forbids it.
//!
//! Image comparison and the job pool, which only the `softgl` tool, the
//! benchmarks and the tests use, are the `softgl-harness` crate (`harness/`).

pub mod abi;
pub mod client;
pub mod ffi;
pub mod framebuffer;
pub mod gl;
pub mod glu;
pub mod glut;
pub mod pipeline;
