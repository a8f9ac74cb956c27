//! The headless GLUT: windows are OSMesa contexts, the main loop runs a scripted session.
