//! GLU: viewing and projection helpers over the GL.
