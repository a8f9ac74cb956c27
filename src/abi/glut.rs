//! Constants of `GL/glut.h`.
