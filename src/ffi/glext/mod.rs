//! OpenGL 1.4 and 1.5 entry points, and the extension names of GL 1.x
//! functions, which Mesa's `gl.h` (1.3) does not declare. They are exported,
//! and declared in softgl's `glext.h` under `GL_GLEXT_PROTOTYPES` as in
//! Mesa's, so programs call them as they would with Mesa.

pub mod attribs;
pub mod blend;
pub mod buffer_objects;
pub mod fog_secondary;
pub mod multi_draw;
pub mod occlusion_query;
pub mod point_params;
pub mod provoking_vertex;
pub mod stencil;
pub mod texture3d;
pub mod transpose;
pub mod vertex_array;
pub mod window_pos;
