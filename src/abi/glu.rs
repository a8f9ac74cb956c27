//! Constants of `GL/glu.h`.
