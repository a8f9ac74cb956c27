//! The vertex-attribute entry points: every C variant of glVertex, glColor,
//! glNormal, glTexCoord, glMultiTexCoord, glIndex, glRect and glEdgeFlag.
//!
//! Integer colours and normals are mapped to [-1, 1] as the spec says
//! (c = (2i + 1)/(2^b − 1) for signed, u/(2^b − 1) for unsigned types);
//! integer positions and texture coordinates are converted directly.

use super::attrib::*;
use crate::abi::types::*;

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    vertex("glVertex2s", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    // SAFETY: glVertex2sv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    vertexv("glVertex2sv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    vertex("glVertex2i", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    // SAFETY: glVertex2iv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    vertexv("glVertex2iv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    vertex("glVertex2f", [x, y, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    // SAFETY: glVertex2fv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    vertexv("glVertex2fv", a.map(|a| [a[0], a[1], 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    vertex("glVertex2d", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    // SAFETY: glVertex2dv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    vertexv("glVertex2dv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    vertex("glVertex3s", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    // SAFETY: glVertex3sv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    vertexv("glVertex3sv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    vertex("glVertex3i", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    // SAFETY: glVertex3iv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    vertexv("glVertex3iv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    vertex("glVertex3f", [x, y, z, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    // SAFETY: glVertex3fv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    vertexv("glVertex3fv", a.map(|a| [a[0], a[1], a[2], 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    vertex("glVertex3d", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    // SAFETY: glVertex3dv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    vertexv("glVertex3dv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    vertex("glVertex4s", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    // SAFETY: glVertex4sv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 4>(v) };
    vertexv(
        "glVertex4sv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    vertex("glVertex4i", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    // SAFETY: glVertex4iv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 4>(v) };
    vertexv(
        "glVertex4iv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    vertex("glVertex4f", [x, y, z, w]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    // SAFETY: glVertex4fv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 4>(v) };
    vertexv("glVertex4fv", a.map(|a| [a[0], a[1], a[2], a[3]]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    vertex("glVertex4d", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    // SAFETY: glVertex4dv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 4>(v) };
    vertexv(
        "glVertex4dv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3b(x: GLbyte, y: GLbyte, z: GLbyte) {
    color("glColor3b", [snorm8(x), snorm8(y), snorm8(z), 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    // SAFETY: glColor3bv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLbyte, 3>(v) };
    colorv("glColor3bv", a.map(|a| [snorm8(a[0]), snorm8(a[1]), snorm8(a[2]), 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3s(x: GLshort, y: GLshort, z: GLshort) {
    color("glColor3s", [snorm16(x), snorm16(y), snorm16(z), 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    // SAFETY: glColor3sv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    colorv(
        "glColor3sv",
        a.map(|a| [snorm16(a[0]), snorm16(a[1]), snorm16(a[2]), 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3i(x: GLint, y: GLint, z: GLint) {
    color("glColor3i", [snorm32(x), snorm32(y), snorm32(z), 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    // SAFETY: glColor3iv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    colorv(
        "glColor3iv",
        a.map(|a| [snorm32(a[0]), snorm32(a[1]), snorm32(a[2]), 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    color("glColor3f", [x, y, z, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    // SAFETY: glColor3fv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    colorv("glColor3fv", a.map(|a| [a[0], a[1], a[2], 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    color("glColor3d", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    // SAFETY: glColor3dv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    colorv("glColor3dv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3ub(x: GLubyte, y: GLubyte, z: GLubyte) {
    color("glColor3ub", [unorm8(x), unorm8(y), unorm8(z), 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    // SAFETY: glColor3ubv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLubyte, 3>(v) };
    colorv(
        "glColor3ubv",
        a.map(|a| [unorm8(a[0]), unorm8(a[1]), unorm8(a[2]), 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3us(x: GLushort, y: GLushort, z: GLushort) {
    color("glColor3us", [unorm16(x), unorm16(y), unorm16(z), 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    // SAFETY: glColor3usv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLushort, 3>(v) };
    colorv(
        "glColor3usv",
        a.map(|a| [unorm16(a[0]), unorm16(a[1]), unorm16(a[2]), 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3ui(x: GLuint, y: GLuint, z: GLuint) {
    color("glColor3ui", [unorm32(x), unorm32(y), unorm32(z), 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    // SAFETY: glColor3uiv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLuint, 3>(v) };
    colorv(
        "glColor3uiv",
        a.map(|a| [unorm32(a[0]), unorm32(a[1]), unorm32(a[2]), 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4b(x: GLbyte, y: GLbyte, z: GLbyte, w: GLbyte) {
    color("glColor4b", [snorm8(x), snorm8(y), snorm8(z), snorm8(w)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    // SAFETY: glColor4bv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLbyte, 4>(v) };
    colorv(
        "glColor4bv",
        a.map(|a| [snorm8(a[0]), snorm8(a[1]), snorm8(a[2]), snorm8(a[3])]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    color("glColor4s", [snorm16(x), snorm16(y), snorm16(z), snorm16(w)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    // SAFETY: glColor4sv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 4>(v) };
    colorv(
        "glColor4sv",
        a.map(|a| [snorm16(a[0]), snorm16(a[1]), snorm16(a[2]), snorm16(a[3])]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    color("glColor4i", [snorm32(x), snorm32(y), snorm32(z), snorm32(w)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    // SAFETY: glColor4iv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 4>(v) };
    colorv(
        "glColor4iv",
        a.map(|a| [snorm32(a[0]), snorm32(a[1]), snorm32(a[2]), snorm32(a[3])]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    color("glColor4f", [x, y, z, w]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    // SAFETY: glColor4fv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 4>(v) };
    colorv("glColor4fv", a.map(|a| [a[0], a[1], a[2], a[3]]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    color("glColor4d", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    // SAFETY: glColor4dv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 4>(v) };
    colorv(
        "glColor4dv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4ub(x: GLubyte, y: GLubyte, z: GLubyte, w: GLubyte) {
    color("glColor4ub", [unorm8(x), unorm8(y), unorm8(z), unorm8(w)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    // SAFETY: glColor4ubv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLubyte, 4>(v) };
    colorv(
        "glColor4ubv",
        a.map(|a| [unorm8(a[0]), unorm8(a[1]), unorm8(a[2]), unorm8(a[3])]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4us(x: GLushort, y: GLushort, z: GLushort, w: GLushort) {
    color("glColor4us", [unorm16(x), unorm16(y), unorm16(z), unorm16(w)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    // SAFETY: glColor4usv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLushort, 4>(v) };
    colorv(
        "glColor4usv",
        a.map(|a| [unorm16(a[0]), unorm16(a[1]), unorm16(a[2]), unorm16(a[3])]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4ui(x: GLuint, y: GLuint, z: GLuint, w: GLuint) {
    color("glColor4ui", [unorm32(x), unorm32(y), unorm32(z), unorm32(w)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    // SAFETY: glColor4uiv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLuint, 4>(v) };
    colorv(
        "glColor4uiv",
        a.map(|a| [unorm32(a[0]), unorm32(a[1]), unorm32(a[2]), unorm32(a[3])]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3b(x: GLbyte, y: GLbyte, z: GLbyte) {
    normal("glNormal3b", [snorm8(x), snorm8(y), snorm8(z)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    // SAFETY: glNormal3bv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLbyte, 3>(v) };
    normalv("glNormal3bv", a.map(|a| [snorm8(a[0]), snorm8(a[1]), snorm8(a[2])]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3s(x: GLshort, y: GLshort, z: GLshort) {
    normal("glNormal3s", [snorm16(x), snorm16(y), snorm16(z)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    // SAFETY: glNormal3sv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    normalv("glNormal3sv", a.map(|a| [snorm16(a[0]), snorm16(a[1]), snorm16(a[2])]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3i(x: GLint, y: GLint, z: GLint) {
    normal("glNormal3i", [snorm32(x), snorm32(y), snorm32(z)]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    // SAFETY: glNormal3iv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    normalv("glNormal3iv", a.map(|a| [snorm32(a[0]), snorm32(a[1]), snorm32(a[2])]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    normal("glNormal3f", [x, y, z]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    // SAFETY: glNormal3fv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    normalv("glNormal3fv", a.map(|a| [a[0], a[1], a[2]]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    normal("glNormal3d", [x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    // SAFETY: glNormal3dv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    normalv("glNormal3dv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1s(x: GLshort) {
    texcoord("glTexCoord1s", [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1s(target: GLenum, x: GLshort) {
    texcoord_unit("glMultiTexCoord1s", target, [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1sARB(target: GLenum, x: GLshort) {
    texcoord_unit("glMultiTexCoord1sARB", target, [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1sv(v: *const GLshort) {
    // SAFETY: glTexCoord1sv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 1>(v) };
    texcoordv("glTexCoord1sv", a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord1sv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 1>(v) };
    texcoord_unitv("glMultiTexCoord1sv", target, a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord1svARB reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 1>(v) };
    texcoord_unitv("glMultiTexCoord1svARB", target, a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1i(x: GLint) {
    texcoord("glTexCoord1i", [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1i(target: GLenum, x: GLint) {
    texcoord_unit("glMultiTexCoord1i", target, [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1iARB(target: GLenum, x: GLint) {
    texcoord_unit("glMultiTexCoord1iARB", target, [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1iv(v: *const GLint) {
    // SAFETY: glTexCoord1iv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 1>(v) };
    texcoordv("glTexCoord1iv", a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord1iv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 1>(v) };
    texcoord_unitv("glMultiTexCoord1iv", target, a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord1ivARB reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 1>(v) };
    texcoord_unitv("glMultiTexCoord1ivARB", target, a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1f(x: GLfloat) {
    texcoord("glTexCoord1f", [x, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1f(target: GLenum, x: GLfloat) {
    texcoord_unit("glMultiTexCoord1f", target, [x, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1fARB(target: GLenum, x: GLfloat) {
    texcoord_unit("glMultiTexCoord1fARB", target, [x, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1fv(v: *const GLfloat) {
    // SAFETY: glTexCoord1fv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 1>(v) };
    texcoordv("glTexCoord1fv", a.map(|a| [a[0], 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord1fv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 1>(v) };
    texcoord_unitv("glMultiTexCoord1fv", target, a.map(|a| [a[0], 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord1fvARB reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 1>(v) };
    texcoord_unitv("glMultiTexCoord1fvARB", target, a.map(|a| [a[0], 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1d(x: GLdouble) {
    texcoord("glTexCoord1d", [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1d(target: GLenum, x: GLdouble) {
    texcoord_unit("glMultiTexCoord1d", target, [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1dARB(target: GLenum, x: GLdouble) {
    texcoord_unit("glMultiTexCoord1dARB", target, [x as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1dv(v: *const GLdouble) {
    // SAFETY: glTexCoord1dv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 1>(v) };
    texcoordv("glTexCoord1dv", a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord1dv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 1>(v) };
    texcoord_unitv("glMultiTexCoord1dv", target, a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord1dvARB reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 1>(v) };
    texcoord_unitv("glMultiTexCoord1dvARB", target, a.map(|a| [a[0] as f32, 0.0, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2s(x: GLshort, y: GLshort) {
    texcoord("glTexCoord2s", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2s(target: GLenum, x: GLshort, y: GLshort) {
    texcoord_unit("glMultiTexCoord2s", target, [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2sARB(target: GLenum, x: GLshort, y: GLshort) {
    texcoord_unit("glMultiTexCoord2sARB", target, [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2sv(v: *const GLshort) {
    // SAFETY: glTexCoord2sv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    texcoordv("glTexCoord2sv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord2sv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    texcoord_unitv(
        "glMultiTexCoord2sv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord2svARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 2>(v) };
    texcoord_unitv(
        "glMultiTexCoord2svARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2i(x: GLint, y: GLint) {
    texcoord("glTexCoord2i", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2i(target: GLenum, x: GLint, y: GLint) {
    texcoord_unit("glMultiTexCoord2i", target, [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2iARB(target: GLenum, x: GLint, y: GLint) {
    texcoord_unit("glMultiTexCoord2iARB", target, [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2iv(v: *const GLint) {
    // SAFETY: glTexCoord2iv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    texcoordv("glTexCoord2iv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord2iv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    texcoord_unitv(
        "glMultiTexCoord2iv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord2ivARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 2>(v) };
    texcoord_unitv(
        "glMultiTexCoord2ivARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2f(x: GLfloat, y: GLfloat) {
    texcoord("glTexCoord2f", [x, y, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2f(target: GLenum, x: GLfloat, y: GLfloat) {
    texcoord_unit("glMultiTexCoord2f", target, [x, y, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2fARB(target: GLenum, x: GLfloat, y: GLfloat) {
    texcoord_unit("glMultiTexCoord2fARB", target, [x, y, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2fv(v: *const GLfloat) {
    // SAFETY: glTexCoord2fv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    texcoordv("glTexCoord2fv", a.map(|a| [a[0], a[1], 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord2fv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    texcoord_unitv("glMultiTexCoord2fv", target, a.map(|a| [a[0], a[1], 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord2fvARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 2>(v) };
    texcoord_unitv("glMultiTexCoord2fvARB", target, a.map(|a| [a[0], a[1], 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2d(x: GLdouble, y: GLdouble) {
    texcoord("glTexCoord2d", [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2d(target: GLenum, x: GLdouble, y: GLdouble) {
    texcoord_unit("glMultiTexCoord2d", target, [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2dARB(target: GLenum, x: GLdouble, y: GLdouble) {
    texcoord_unit("glMultiTexCoord2dARB", target, [x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2dv(v: *const GLdouble) {
    // SAFETY: glTexCoord2dv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    texcoordv("glTexCoord2dv", a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord2dv reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    texcoord_unitv(
        "glMultiTexCoord2dv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord2dvARB reads 2 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 2>(v) };
    texcoord_unitv(
        "glMultiTexCoord2dvARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, 0.0, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3s(x: GLshort, y: GLshort, z: GLshort) {
    texcoord("glTexCoord3s", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3s(target: GLenum, x: GLshort, y: GLshort, z: GLshort) {
    texcoord_unit("glMultiTexCoord3s", target, [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3sARB(target: GLenum, x: GLshort, y: GLshort, z: GLshort) {
    texcoord_unit("glMultiTexCoord3sARB", target, [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3sv(v: *const GLshort) {
    // SAFETY: glTexCoord3sv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    texcoordv("glTexCoord3sv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord3sv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    texcoord_unitv(
        "glMultiTexCoord3sv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord3svARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 3>(v) };
    texcoord_unitv(
        "glMultiTexCoord3svARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3i(x: GLint, y: GLint, z: GLint) {
    texcoord("glTexCoord3i", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3i(target: GLenum, x: GLint, y: GLint, z: GLint) {
    texcoord_unit("glMultiTexCoord3i", target, [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3iARB(target: GLenum, x: GLint, y: GLint, z: GLint) {
    texcoord_unit("glMultiTexCoord3iARB", target, [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3iv(v: *const GLint) {
    // SAFETY: glTexCoord3iv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    texcoordv("glTexCoord3iv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord3iv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    texcoord_unitv(
        "glMultiTexCoord3iv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord3ivARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 3>(v) };
    texcoord_unitv(
        "glMultiTexCoord3ivARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    texcoord("glTexCoord3f", [x, y, z, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3f(target: GLenum, x: GLfloat, y: GLfloat, z: GLfloat) {
    texcoord_unit("glMultiTexCoord3f", target, [x, y, z, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3fARB(target: GLenum, x: GLfloat, y: GLfloat, z: GLfloat) {
    texcoord_unit("glMultiTexCoord3fARB", target, [x, y, z, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3fv(v: *const GLfloat) {
    // SAFETY: glTexCoord3fv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    texcoordv("glTexCoord3fv", a.map(|a| [a[0], a[1], a[2], 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord3fv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    texcoord_unitv("glMultiTexCoord3fv", target, a.map(|a| [a[0], a[1], a[2], 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord3fvARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 3>(v) };
    texcoord_unitv("glMultiTexCoord3fvARB", target, a.map(|a| [a[0], a[1], a[2], 1.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    texcoord("glTexCoord3d", [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3d(target: GLenum, x: GLdouble, y: GLdouble, z: GLdouble) {
    texcoord_unit("glMultiTexCoord3d", target, [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3dARB(target: GLenum, x: GLdouble, y: GLdouble, z: GLdouble) {
    texcoord_unit("glMultiTexCoord3dARB", target, [x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3dv(v: *const GLdouble) {
    // SAFETY: glTexCoord3dv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    texcoordv("glTexCoord3dv", a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord3dv reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    texcoord_unitv(
        "glMultiTexCoord3dv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord3dvARB reads 3 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 3>(v) };
    texcoord_unitv(
        "glMultiTexCoord3dvARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, 1.0]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    texcoord("glTexCoord4s", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4s(target: GLenum, x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    texcoord_unit("glMultiTexCoord4s", target, [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4sARB(target: GLenum, x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    texcoord_unit("glMultiTexCoord4sARB", target, [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4sv(v: *const GLshort) {
    // SAFETY: glTexCoord4sv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 4>(v) };
    texcoordv(
        "glTexCoord4sv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord4sv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 4>(v) };
    texcoord_unitv(
        "glMultiTexCoord4sv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: glMultiTexCoord4svARB reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 4>(v) };
    texcoord_unitv(
        "glMultiTexCoord4svARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    texcoord("glTexCoord4i", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4i(target: GLenum, x: GLint, y: GLint, z: GLint, w: GLint) {
    texcoord_unit("glMultiTexCoord4i", target, [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4iARB(target: GLenum, x: GLint, y: GLint, z: GLint, w: GLint) {
    texcoord_unit("glMultiTexCoord4iARB", target, [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4iv(v: *const GLint) {
    // SAFETY: glTexCoord4iv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 4>(v) };
    texcoordv(
        "glTexCoord4iv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord4iv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 4>(v) };
    texcoord_unitv(
        "glMultiTexCoord4iv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: glMultiTexCoord4ivARB reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 4>(v) };
    texcoord_unitv(
        "glMultiTexCoord4ivARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    texcoord("glTexCoord4f", [x, y, z, w]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4f(target: GLenum, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    texcoord_unit("glMultiTexCoord4f", target, [x, y, z, w]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4fARB(target: GLenum, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    texcoord_unit("glMultiTexCoord4fARB", target, [x, y, z, w]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4fv(v: *const GLfloat) {
    // SAFETY: glTexCoord4fv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 4>(v) };
    texcoordv("glTexCoord4fv", a.map(|a| [a[0], a[1], a[2], a[3]]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord4fv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 4>(v) };
    texcoord_unitv("glMultiTexCoord4fv", target, a.map(|a| [a[0], a[1], a[2], a[3]]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: glMultiTexCoord4fvARB reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 4>(v) };
    texcoord_unitv("glMultiTexCoord4fvARB", target, a.map(|a| [a[0], a[1], a[2], a[3]]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    texcoord("glTexCoord4d", [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4d(target: GLenum, x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    texcoord_unit("glMultiTexCoord4d", target, [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4dARB(target: GLenum, x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    texcoord_unit("glMultiTexCoord4dARB", target, [x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4dv(v: *const GLdouble) {
    // SAFETY: glTexCoord4dv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 4>(v) };
    texcoordv(
        "glTexCoord4dv",
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord4dv reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 4>(v) };
    texcoord_unitv(
        "glMultiTexCoord4dv",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: glMultiTexCoord4dvARB reads 4 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 4>(v) };
    texcoord_unitv(
        "glMultiTexCoord4dvARB",
        target,
        a.map(|a| [a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexs(x: GLshort) {
    index("glIndexs", [x as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexsv(v: *const GLshort) {
    // SAFETY: glIndexsv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLshort, 1>(v) };
    indexv("glIndexsv", a.map(|a| [a[0] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexi(x: GLint) {
    index("glIndexi", [x as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexiv(v: *const GLint) {
    // SAFETY: glIndexiv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLint, 1>(v) };
    indexv("glIndexiv", a.map(|a| [a[0] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexf(x: GLfloat) {
    index("glIndexf", [x]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexfv(v: *const GLfloat) {
    // SAFETY: glIndexfv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLfloat, 1>(v) };
    indexv("glIndexfv", a.map(|a| [a[0]]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexd(x: GLdouble) {
    index("glIndexd", [x as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexdv(v: *const GLdouble) {
    // SAFETY: glIndexdv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLdouble, 1>(v) };
    indexv("glIndexdv", a.map(|a| [a[0] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexub(x: GLubyte) {
    index("glIndexub", [x as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexubv(v: *const GLubyte) {
    // SAFETY: glIndexubv reads 1 values from v, as the C API requires; null is checked.
    let a = unsafe { array::<GLubyte, 1>(v) };
    indexv("glIndexubv", a.map(|a| [a[0] as f32]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
    rect("glRects", [x1 as f32, y1 as f32, x2 as f32, y2 as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
    // SAFETY: glRectsv reads two values from each pointer, as the C API requires; null is checked.
    let (a, b) = unsafe { (array::<GLshort, 2>(v1), array::<GLshort, 2>(v2)) };
    rectv(
        "glRectsv",
        a.zip(b)
            .map(|(a, b)| [a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
    rect("glRecti", [x1 as f32, y1 as f32, x2 as f32, y2 as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) {
    // SAFETY: glRectiv reads two values from each pointer, as the C API requires; null is checked.
    let (a, b) = unsafe { (array::<GLint, 2>(v1), array::<GLint, 2>(v2)) };
    rectv(
        "glRectiv",
        a.zip(b)
            .map(|(a, b)| [a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
    rect("glRectf", [x1 as f32, y1 as f32, x2 as f32, y2 as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
    // SAFETY: glRectfv reads two values from each pointer, as the C API requires; null is checked.
    let (a, b) = unsafe { (array::<GLfloat, 2>(v1), array::<GLfloat, 2>(v2)) };
    rectv(
        "glRectfv",
        a.zip(b)
            .map(|(a, b)| [a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32]),
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
    rect("glRectd", [x1 as f32, y1 as f32, x2 as f32, y2 as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
    // SAFETY: glRectdv reads two values from each pointer, as the C API requires; null is checked.
    let (a, b) = unsafe { (array::<GLdouble, 2>(v1), array::<GLdouble, 2>(v2)) };
    rectv(
        "glRectdv",
        a.zip(b)
            .map(|(a, b)| [a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32]),
    );
}
