//! The buffer-object types of `GL/glext.h`: sizes and offsets as wide as a
//! pointer, as in Mesa's glext.h. (tests/headers.rs writes their C typedefs
//! itself, where both parts of glext.h can see them.)

pub type GLsizeiptr = isize;
pub type GLintptr = isize;
/// ARB_vertex_buffer_object's names of the same types.
pub type GLsizeiptrARB = isize;
pub type GLintptrARB = isize;
