//! GLU: viewing and projection helpers over the GL (SGI GLU 1.3's
//! behaviour, including its handling of degenerate input).
//!
//! The matrix functions compute a matrix here and hand it to the GL through
//! its C entry points ([`crate::client`]), as a GLU library built on libGL does.
#![forbid(unsafe_code)]

pub mod mipmap;
pub mod nurbs;
pub mod project;
pub mod quadric;
pub mod strings;
pub mod tess;
pub mod viewing;
