//! The GLUT entry points.
