#![allow(non_snake_case)] // C parameter names, as the headers spell them.

//! The C boundary, and nothing else: thin `extern "C"` functions that
//! convert arguments, check pointers and call into [`crate::gl`]. Every one
//! goes through [`boundary`], which contains panics and handles calls made
//! without a current context.

pub mod boundary;
pub mod cpu;
pub mod gl;
pub mod glext;
pub mod glu;
pub mod glu_nurbs;
pub mod glut;
pub mod glut_ucall;
pub mod glx;
pub mod osmesa;
pub mod pages;
pub mod pool;
pub mod procs;
pub mod stand_ins;
