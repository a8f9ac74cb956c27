//! Constants of `GL/osmesa.h`.
