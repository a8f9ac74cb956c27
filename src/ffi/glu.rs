//! The GLU entry points.
