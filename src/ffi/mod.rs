//! The C boundary, and nothing else: thin `extern "C"` functions that
//! convert arguments, check pointers and call into [`crate::gl`].

pub mod glut;
pub mod procs;
