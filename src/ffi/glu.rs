//! The GLU entry points. GLU is a client of the GL: it calls it through
//! [`crate::client`], as a GLU library built on libGL does.

use core::ffi::c_char;
use std::ffi::CStr;

use super::boundary::{array, contained, write_array};
use crate::abi::gl::*;
use crate::abi::glu::GLU_OUT_OF_MEMORY;
use crate::abi::types::*;
use crate::client::texture::tex_gl;
use crate::client::{GlSink, gl};
use crate::glu::mipmap::{self, Build, TexSink};
use crate::glu::quadric::{self, Quadric, QuadricError, QuadricResult};
use crate::glu::tess::{self, Tessellator};
use crate::glu::{project, strings, viewing};

/// `typedef struct GLUquadric GLUquadric;` (opaque to C): the drawing
/// settings and the `GLU_ERROR` callback.
pub struct GLUquadric {
    settings: Quadric,
    error_callback: Option<QuadricErrorFn>,
}
/// The `GLU_ERROR` callback, `void (*)(GLenum)`.
type QuadricErrorFn = unsafe extern "C" fn(GLenum);
/// `typedef struct GLUnurbs GLUnurbs;` (opaque to C): the NURBS object
/// and the program's callbacks.
pub struct GLUnurbs {
    pub(super) nurbs: crate::glu::nurbs::Nurbs,
    pub(super) callbacks: super::glu_nurbs::NurbsCallbacks,
    pub(super) busy: bool,
}
pub type GLUquadricObj = GLUquadric;
pub type GLUtesselatorObj = GLUtesselator;
pub type GLUtriangulatorObj = GLUtesselator;
pub type GLUnurbsObj = GLUnurbs;
/// `typedef void (*_GLUfuncptr)(void);`
pub type _GLUfuncptr = Option<unsafe extern "C" fn()>;

#[unsafe(no_mangle)]
pub extern "C" fn gluLookAt(
    eyeX: GLdouble,
    eyeY: GLdouble,
    eyeZ: GLdouble,
    centerX: GLdouble,
    centerY: GLdouble,
    centerZ: GLdouble,
    upX: GLdouble,
    upY: GLdouble,
    upZ: GLdouble,
) {
    let m = contained("gluLookAt", None, || {
        Some(viewing::look_at_rotation(
            [eyeX, eyeY, eyeZ],
            [centerX, centerY, centerZ],
            [upX, upY, upZ],
        ))
    });
    if let Some(m) = m {
        gl().mult_matrix_f(&m);
        gl().translate_d(-eyeX, -eyeY, -eyeZ);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluPerspective(fovy: GLdouble, aspect: GLdouble, zNear: GLdouble, zFar: GLdouble) {
    if let Some(m) = contained("gluPerspective", None, || {
        viewing::perspective(fovy, aspect, zNear, zFar)
    }) {
        gl().mult_matrix_d(&m);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluOrtho2D(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
    gl().ortho(left, right, bottom, top, -1.0, 1.0);
}

/// # Safety
/// `viewport` must be null or point to 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluPickMatrix(x: GLdouble, y: GLdouble, delX: GLdouble, delY: GLdouble, viewport: *mut GLint) {
    // SAFETY: the viewport is four ints; null is checked.
    let Some(vp) = (unsafe { array::<GLint, 4>(viewport) }) else {
        return;
    };
    if let Some((t, s)) = contained("gluPickMatrix", None, || viewing::pick(x, y, delX, delY, vp)) {
        gl().translate(t[0], t[1], t[2]);
        gl().scale(s[0], s[1], s[2]);
    }
}

/// Reads the matrices and viewport of a project/unproject call.
///
/// # Safety
/// Each pointer must be null or point to 16, 16 and 4 values.
unsafe fn read_matrices(
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
) -> Option<([f64; 16], [f64; 16], [i32; 4])> {
    // SAFETY: per this function's contract.
    unsafe { Some((array(model)?, array(proj)?, array(view)?)) }
}

/// # Safety
/// `model` and `proj` must be null or point to 16 values, `view` to 4; each of `winX`, `winY`, `winZ` null or room for one.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluProject(
    objX: GLdouble,
    objY: GLdouble,
    objZ: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    winX: *mut GLdouble,
    winY: *mut GLdouble,
    winZ: *mut GLdouble,
) -> GLint {
    // SAFETY: gluProject reads 16 + 16 doubles and 4 ints; nulls are checked.
    let Some((m, p, v)) = (unsafe { read_matrices(model, proj, view) }) else {
        return GL_FALSE.into();
    };
    match contained("gluProject", None, || project::project([objX, objY, objZ], &m, &p, v)) {
        Some(w) => {
            // SAFETY: each output receives one double; nulls are skipped.
            unsafe {
                write_array(winX, &[w[0]]);
                write_array(winY, &[w[1]]);
                write_array(winZ, &[w[2]]);
            }
            GL_TRUE.into()
        }
        None => GL_FALSE.into(),
    }
}

/// # Safety
/// `model` and `proj` must be null or point to 16 values, `view` to 4; each of `objX`, `objY`, `objZ` null or room for one.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluUnProject(
    winX: GLdouble,
    winY: GLdouble,
    winZ: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    objX: *mut GLdouble,
    objY: *mut GLdouble,
    objZ: *mut GLdouble,
) -> GLint {
    // SAFETY: gluUnProject reads 16 + 16 doubles and 4 ints; nulls are checked.
    let Some((m, p, v)) = (unsafe { read_matrices(model, proj, view) }) else {
        return GL_FALSE.into();
    };
    match contained("gluUnProject", None, || {
        project::unproject([winX, winY, winZ], &m, &p, v)
    }) {
        Some(o) => {
            // SAFETY: each output receives one double; nulls are skipped.
            unsafe {
                write_array(objX, &[o[0]]);
                write_array(objY, &[o[1]]);
                write_array(objZ, &[o[2]]);
            }
            GL_TRUE.into()
        }
        None => GL_FALSE.into(),
    }
}

/// # Safety
/// `model` and `proj` must be null or point to 16 values, `view` to 4; each of `objX`, `objY`, `objZ`, `objW` null or room for one.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluUnProject4(
    winX: GLdouble,
    winY: GLdouble,
    winZ: GLdouble,
    clipW: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    nearVal: GLdouble,
    farVal: GLdouble,
    objX: *mut GLdouble,
    objY: *mut GLdouble,
    objZ: *mut GLdouble,
    objW: *mut GLdouble,
) -> GLint {
    // SAFETY: reads 16 + 16 doubles and 4 ints; nulls are checked.
    let Some((m, p, v)) = (unsafe { read_matrices(model, proj, view) }) else {
        return GL_FALSE.into();
    };
    let r = contained("gluUnProject4", None, || {
        project::unproject4([winX, winY, winZ, clipW], &m, &p, v, nearVal, farVal)
    });
    match r {
        Some(o) => {
            // SAFETY: each output receives one double; nulls are skipped.
            unsafe {
                write_array(objX, &[o[0]]);
                write_array(objY, &[o[1]]);
                write_array(objZ, &[o[2]]);
                write_array(objW, &[o[3]]);
            }
            GL_TRUE.into()
        }
        None => GL_FALSE.into(),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluErrorString(error: GLenum) -> *const GLubyte {
    strings::error_string(error).map_or(std::ptr::null(), |s| s.as_ptr().cast())
}

#[unsafe(no_mangle)]
pub extern "C" fn gluGetString(name: GLenum) -> *const GLubyte {
    use crate::abi::glu::{GLU_EXTENSIONS, GLU_VERSION};
    match name {
        GLU_VERSION => strings::VERSION.as_ptr().cast(),
        GLU_EXTENSIONS => strings::EXTENSIONS.as_ptr().cast(),
        _ => std::ptr::null(),
    }
}

/// # Safety
/// Each pointer must be null or point to a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluCheckExtension(extName: *const GLubyte, extString: *const GLubyte) -> GLboolean {
    if extName.is_null() || extString.is_null() {
        return GL_FALSE;
    }
    // SAFETY: both are NUL-terminated strings, as the GLU API requires.
    let (name, list) = unsafe {
        (
            CStr::from_ptr(extName.cast::<c_char>()),
            CStr::from_ptr(extString.cast::<c_char>()),
        )
    };
    let name = name.to_bytes();
    GLboolean::from(!name.is_empty() && list.to_bytes().split(|&b| b == b' ').any(|w| w == name))
}

// ---- quadrics --------------------------------------------------------------
//
// A GLUquadric is a Box owned by C between gluNewQuadric and
// gluDeleteQuadric. Live handles are registered, so that an unknown or
// deleted pointer is ignored instead of dereferenced, and the settings are
// only touched with the registry locked. The error callback runs after the
// lock is released (it may call GLU again).

static QUADRICS: std::sync::Mutex<Vec<usize>> = std::sync::Mutex::new(Vec::new());

fn quadric_registry() -> std::sync::MutexGuard<'static, Vec<usize>> {
    QUADRICS.lock().unwrap_or_else(|p| p.into_inner())
}

/// Runs `f` on a live quadric's fields; `None` for an unknown handle.
fn with_quadric<R>(q: *mut GLUquadric, f: impl FnOnce(&mut GLUquadric) -> R) -> Option<R> {
    let registry = quadric_registry();
    if q.is_null() || !registry.contains(&(q as usize)) {
        return None;
    }
    // SAFETY: registered handles come from Box::into_raw in gluNewQuadric
    // and leave the registry before gluDeleteQuadric frees them; the lock is
    // held, so no other GLU call uses the quadric meanwhile.
    let quad = unsafe { &mut *q };
    Some(f(quad))
}

/// Reports a quadric error through the callback the quadric had.
fn report_quadric_error(callback: Option<QuadricErrorFn>, error: QuadricError) {
    if let Some(f) = callback {
        // SAFETY: the program registered `f` as `void (*)(GLenum)` for
        // GLU_ERROR, the signature SGI's GLU calls it with.
        unsafe { f(error.code()) }
    }
}

/// Changes a quadric setting; an invalid value goes to its error callback.
fn set_quadric(name: &'static str, q: *mut GLUquadric, f: impl FnOnce(&mut Quadric) -> QuadricResult) {
    let outcome = contained(name, None, || {
        with_quadric(q, |quad| (f(&mut quad.settings), quad.error_callback))
    });
    if let Some((Err(e), callback)) = outcome {
        report_quadric_error(callback, e);
    }
}

/// Draws with a quadric's settings through the GL (looked up by name).
fn draw_quadric(name: &'static str, q: *mut GLUquadric, draw: impl FnOnce(&Quadric, &mut GlSink) -> QuadricResult) {
    let Some((settings, callback)) = with_quadric(q, |quad| (quad.settings, quad.error_callback)) else {
        return;
    };
    if let Err(e) = contained(name, Ok(()), || draw(&settings, &mut GlSink)) {
        report_quadric_error(callback, e);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewQuadric() -> *mut GLUquadric {
    contained("gluNewQuadric", std::ptr::null_mut(), || {
        let q = Box::into_raw(Box::new(GLUquadric {
            settings: Quadric::default(),
            error_callback: None,
        }));
        quadric_registry().push(q as usize);
        q
    })
}

/// # Safety
/// `quad` must not be used after this call (unknown handles are ignored).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluDeleteQuadric(quad: *mut GLUquadric) {
    let mut registry = quadric_registry();
    if let Some(i) = registry.iter().position(|&p| p == quad as usize) {
        registry.swap_remove(i);
        // SAFETY: the handle was registered, so it came from Box::into_raw in
        // gluNewQuadric; it is now unregistered, so it is freed only once.
        drop(unsafe { Box::from_raw(quad) });
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricCallback(quad: *mut GLUquadric, which: GLenum, CallBackFunc: _GLUfuncptr) {
    let outcome = contained("gluQuadricCallback", None, || {
        with_quadric(quad, |q| quadric_callback(q, which, CallBackFunc))
    });
    if let Some(Some(callback)) = outcome {
        report_quadric_error(callback, QuadricError::InvalidEnum);
    }
}

/// Sets the error callback, or returns the callback to report a bad `which`.
fn quadric_callback(q: &mut GLUquadric, which: GLenum, func: _GLUfuncptr) -> Option<Option<QuadricErrorFn>> {
    if which == crate::abi::glu::GLU_ERROR {
        q.error_callback = func.map(|f| {
            // SAFETY: for GLU_ERROR the program passes a
            // `void (*)(GLenum)` cast to _GLUfuncptr, as the GLU API
            // defines; function pointers share one representation.
            unsafe { std::mem::transmute::<unsafe extern "C" fn(), QuadricErrorFn>(f) }
        });
        None
    } else {
        Some(q.error_callback)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricDrawStyle(quad: *mut GLUquadric, draw: GLenum) {
    set_quadric("gluQuadricDrawStyle", quad, |q| q.set_draw_style(draw));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricNormals(quad: *mut GLUquadric, normal: GLenum) {
    set_quadric("gluQuadricNormals", quad, |q| q.set_normals(normal));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricOrientation(quad: *mut GLUquadric, orientation: GLenum) {
    set_quadric("gluQuadricOrientation", quad, |q| q.set_orientation(orientation));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricTexture(quad: *mut GLUquadric, texture: GLboolean) {
    set_quadric("gluQuadricTexture", quad, |q| {
        q.texture = texture != 0;
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluSphere(quad: *mut GLUquadric, radius: GLdouble, slices: GLint, stacks: GLint) {
    draw_quadric("gluSphere", quad, |q, gl| {
        quadric::sphere(q, gl, radius, slices, stacks)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluCylinder(
    quad: *mut GLUquadric,
    base: GLdouble,
    top: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    draw_quadric("gluCylinder", quad, |q, gl| {
        quadric::cylinder(q, gl, base, top, height, slices, stacks)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluDisk(quad: *mut GLUquadric, inner: GLdouble, outer: GLdouble, slices: GLint, loops: GLint) {
    draw_quadric("gluDisk", quad, |q, gl| {
        quadric::disk(q, gl, inner, outer, slices, loops)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluPartialDisk(
    quad: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
    start: GLdouble,
    sweep: GLdouble,
) {
    draw_quadric("gluPartialDisk", quad, |q, gl| {
        quadric::partial_disk(q, gl, inner, outer, slices, loops, start, sweep)
    });
}

// ---- mipmaps ----

/// # Safety
/// `data` must be null or hold the image as the unpack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild1DMipmapLevels(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const GLvoid,
) -> GLint {
    let b = Build {
        target,
        internal: internalFormat,
        format,
        ty: type_,
        user_level: level,
        base,
        max,
    };
    // SAFETY: the image is read as GLU reads it; null is an empty image.
    let image = unsafe { mipmap_source(width, 1, format, type_, data) };
    mipmap_result("gluBuild1DMipmapLevels", || {
        mipmap::build_1d_levels(tex_gl(), &b, width, image)
    })
}

/// # Safety
/// `data` must be null or hold the image as the unpack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild1DMipmaps(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) -> GLint {
    let b = Build::all_levels(target, internalFormat, format, type_);
    // SAFETY: the image is read as GLU reads it; null is an empty image.
    let image = unsafe { mipmap_source(width, 1, format, type_, data) };
    mipmap_result("gluBuild1DMipmaps", || mipmap::build_1d(tex_gl(), &b, width, image))
}

/// # Safety
/// `data` must be null or hold the image as the unpack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild2DMipmapLevels(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const GLvoid,
) -> GLint {
    let b = Build {
        target,
        internal: internalFormat,
        format,
        ty: type_,
        user_level: level,
        base,
        max,
    };
    // SAFETY: the image is read as GLU reads it; null is an empty image.
    let image = unsafe { mipmap_source(width, height, format, type_, data) };
    mipmap_result("gluBuild2DMipmapLevels", || {
        mipmap::build_2d_levels(tex_gl(), &b, (width, height), image)
    })
}

/// # Safety
/// `data` must be null or hold the image as the unpack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild2DMipmaps(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) -> GLint {
    let b = Build::all_levels(target, internalFormat, format, type_);
    // SAFETY: the image is read as GLU reads it; null is an empty image.
    let image = unsafe { mipmap_source(width, height, format, type_, data) };
    mipmap_result("gluBuild2DMipmaps", || {
        mipmap::build_2d(tex_gl(), &b, (width, height), image)
    })
}

/// # Safety
/// `data` must be null or hold the volume as the unpack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild3DMipmapLevels(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const GLvoid,
) -> GLint {
    let b = Build {
        target,
        internal: internalFormat,
        format,
        ty: type_,
        user_level: level,
        base,
        max,
    };
    let size = (width, height, depth);
    // SAFETY: the volume is read as GLU reads it; null is an empty volume.
    let image = unsafe { volume_source(size, format, type_, data) };
    mipmap_result("gluBuild3DMipmapLevels", || {
        mipmap::build_3d_levels(tex_gl(), &b, size, image)
    })
}

/// # Safety
/// `data` must be null or hold the volume as the unpack modes lay it out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild3DMipmaps(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) -> GLint {
    let b = Build::all_levels(target, internalFormat, format, type_);
    let size = (width, height, depth);
    // SAFETY: the volume is read as GLU reads it; null is an empty volume.
    let image = unsafe { volume_source(size, format, type_, data) };
    mipmap_result("gluBuild3DMipmaps", || mipmap::build_3d(tex_gl(), &b, size, image))
}

/// The client volume a 3D builder reads: its extent under the unpack
/// modes, or nothing for null data or a volume too large to address.
///
/// # Safety
/// `data` must be null or hold that many bytes.
unsafe fn volume_source<'a>(
    size: (GLsizei, GLsizei, GLsizei),
    format: GLenum,
    ty: GLenum,
    data: *const GLvoid,
) -> &'a [u8] {
    let len = mipmap::volume_extent(size, format, ty, &tex_gl().unpack_modes()).unwrap_or(0);
    if data.is_null() || len == 0 {
        &[]
    } else {
        // SAFETY: the caller guarantees the volume's bytes at `data`.
        unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) }
    }
}

/// # Safety
/// `dataIn` must be null or hold the input image as the unpack modes lay it
/// out, `dataOut` null or have room for the output under the pack modes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluScaleImage(
    format: GLenum,
    wIn: GLsizei,
    hIn: GLsizei,
    typeIn: GLenum,
    dataIn: *const GLvoid,
    wOut: GLsizei,
    hOut: GLsizei,
    typeOut: GLenum,
    dataOut: *mut GLvoid,
) -> GLint {
    // SAFETY: the input is read as GLU reads it; null is an empty image.
    let input = unsafe { mipmap_source(wIn, hIn, format, typeIn, dataIn) };
    let out_len = mipmap::image_extent(wOut, hOut, format, typeOut, &tex_gl().pack_modes()).unwrap_or(0);
    let output: &mut [u8] = if dataOut.is_null() || out_len == 0 {
        &mut []
    } else {
        // SAFETY: the caller provides room for the output image as the pack
        // modes lay it out, which is `out_len` bytes.
        unsafe { std::slice::from_raw_parts_mut(dataOut.cast::<u8>(), out_len) }
    };
    mipmap_result("gluScaleImage", || {
        mipmap::scale_image(
            tex_gl(),
            format,
            (wIn, hIn),
            typeIn,
            input,
            (wOut, hOut),
            typeOut,
            output,
        )
    })
}

/// The client image a builder reads: as many bytes as the unpack modes
/// make of a `width × height` image (none for a null pointer).
///
/// # Safety
/// `data` must be null or point to that many readable bytes.
unsafe fn mipmap_source<'a>(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    data: *const GLvoid,
) -> &'a [u8] {
    let len = mipmap::image_extent(width, height, format, ty, &tex_gl().unpack_modes()).unwrap_or(0);
    if data.is_null() || len == 0 {
        return &[];
    }
    // SAFETY: the caller guarantees `len` readable bytes at `data`.
    unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) }
}

/// A builder's result as GLU returns it: 0, or the GLU error code.
fn mipmap_result(name: &'static str, f: impl FnOnce() -> mipmap::GluResult) -> GLint {
    match contained(name, Err(GLU_OUT_OF_MEMORY), f) {
        Ok(()) => 0,
        Err(e) => e as GLint,
    }
}

// ---- the tessellator ---------------------------------------------------------
//
// Handles are registered as quadrics are. A tessellator is marked busy while
// one of its calls runs (the callbacks run then, and may call GLU): a call
// on a busy tessellator, from a callback, is ignored instead of aliasing it.

/// `typedef struct GLUtesselator GLUtesselator;` (opaque to C): the
/// tessellator and the program's callbacks.
pub struct GLUtesselator {
    tess: Tessellator,
    callbacks: TessCallbacks,
    busy: bool,
}

type BeginFn = unsafe extern "C" fn(GLenum);
type BeginDataFn = unsafe extern "C" fn(GLenum, *mut GLvoid);
type EdgeFlagFn = unsafe extern "C" fn(GLboolean);
type EdgeFlagDataFn = unsafe extern "C" fn(GLboolean, *mut GLvoid);
type VertexFn = unsafe extern "C" fn(*mut GLvoid);
type VertexDataFn = unsafe extern "C" fn(*mut GLvoid, *mut GLvoid);
type EndFn = unsafe extern "C" fn();
type EndDataFn = unsafe extern "C" fn(*mut GLvoid);
type ErrorFn = unsafe extern "C" fn(GLenum);
type ErrorDataFn = unsafe extern "C" fn(GLenum, *mut GLvoid);
type CombineFn = unsafe extern "C" fn(*mut GLdouble, *mut *mut GLvoid, *mut GLfloat, *mut *mut GLvoid);
type CombineDataFn = unsafe extern "C" fn(*mut GLdouble, *mut *mut GLvoid, *mut GLfloat, *mut *mut GLvoid, *mut GLvoid);

/// The callbacks a program registered; a `_DATA` form, when set, is the
/// one called (as in SGI's GLU).
#[derive(Default)]
struct TessCallbacks {
    begin: Option<BeginFn>,
    begin_data: Option<BeginDataFn>,
    edge_flag: Option<EdgeFlagFn>,
    edge_flag_data: Option<EdgeFlagDataFn>,
    vertex: Option<VertexFn>,
    vertex_data: Option<VertexDataFn>,
    end: Option<EndFn>,
    end_data: Option<EndDataFn>,
    error: Option<ErrorFn>,
    error_data: Option<ErrorDataFn>,
    combine: Option<CombineFn>,
    combine_data: Option<CombineDataFn>,
    /// Set by the last edge-flag registration (of either form).
    flag_boundary: bool,
}

fn as_ptr(p: usize) -> *mut GLvoid {
    p as *mut GLvoid
}

// Every callback call below: the pointer was registered by the program for
// this callback through gluTessCallback, with the signature GLU 1.3 defines
// for it; the data pointers are the program's own, passed back unchanged.
impl tess::Callbacks for TessCallbacks {
    fn begin(&mut self, mode: GLenum, polygon: usize) {
        if let Some(f) = self.begin_data {
            // SAFETY: see above.
            unsafe { f(mode, as_ptr(polygon)) }
        } else if let Some(f) = self.begin {
            // SAFETY: see above.
            unsafe { f(mode) }
        }
    }
    fn edge_flag(&mut self, boundary: bool, polygon: usize) {
        let flag = GLboolean::from(boundary);
        if let Some(f) = self.edge_flag_data {
            // SAFETY: see above.
            unsafe { f(flag, as_ptr(polygon)) }
        } else if let Some(f) = self.edge_flag {
            // SAFETY: see above.
            unsafe { f(flag) }
        }
    }
    fn vertex(&mut self, data: usize, polygon: usize) {
        if let Some(f) = self.vertex_data {
            // SAFETY: see above.
            unsafe { f(as_ptr(data), as_ptr(polygon)) }
        } else if let Some(f) = self.vertex {
            // SAFETY: see above.
            unsafe { f(as_ptr(data)) }
        }
    }
    fn end(&mut self, polygon: usize) {
        if let Some(f) = self.end_data {
            // SAFETY: see above.
            unsafe { f(as_ptr(polygon)) }
        } else if let Some(f) = self.end {
            // SAFETY: see above.
            unsafe { f() }
        }
    }
    fn error(&mut self, code: GLenum, polygon: usize) {
        if let Some(f) = self.error_data {
            // SAFETY: see above.
            unsafe { f(code, as_ptr(polygon)) }
        } else if let Some(f) = self.error {
            // SAFETY: see above.
            unsafe { f(code) }
        }
    }
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4], polygon: usize) -> usize {
        // Copies, so that the callback may write to them.
        let mut coords = coords;
        let mut data = data.map(as_ptr);
        let mut weights = weights;
        let mut out: *mut GLvoid = std::ptr::null_mut();
        let (c, d, w, o) = (
            coords.as_mut_ptr(),
            data.as_mut_ptr(),
            weights.as_mut_ptr(),
            &mut out as *mut _,
        );
        if let Some(f) = self.combine_data {
            // SAFETY: see above.
            unsafe { f(c, d, w, o, as_ptr(polygon)) }
        } else if let Some(f) = self.combine {
            // SAFETY: see above.
            unsafe { f(c, d, w, o) }
        }
        out as usize
    }
    fn renders(&self) -> bool {
        self.begin.is_some()
            || self.begin_data.is_some()
            || self.edge_flag.is_some()
            || self.edge_flag_data.is_some()
            || self.vertex.is_some()
            || self.vertex_data.is_some()
            || self.end.is_some()
            || self.end_data.is_some()
    }
    fn flags_boundary(&self) -> bool {
        self.flag_boundary
    }
}

/// Casts a registered `_GLUfuncptr` back to the callback's real type.
///
/// # Safety
/// `F` must be the function-pointer type the program's function has.
unsafe fn callback_as<F: Copy>(f: _GLUfuncptr) -> Option<F> {
    const { assert!(size_of::<F>() == size_of::<unsafe extern "C" fn()>()) };
    // SAFETY: function pointers share one representation; the caller
    // guarantees the type.
    f.map(|f| unsafe { std::mem::transmute_copy::<unsafe extern "C" fn(), F>(&f) })
}

impl TessCallbacks {
    /// Registers `f` for `which`; false for an unknown `which`.
    fn set(&mut self, which: GLenum, f: _GLUfuncptr) -> bool {
        use crate::abi::glu::*;
        // SAFETY: GLU 1.3 defines each callback's signature by `which`;
        // the program's pointer is cast back to it.
        unsafe {
            match which {
                GLU_TESS_BEGIN => self.begin = callback_as(f),
                GLU_TESS_BEGIN_DATA => self.begin_data = callback_as(f),
                GLU_TESS_EDGE_FLAG => {
                    self.edge_flag = callback_as(f);
                    self.flag_boundary = f.is_some();
                }
                GLU_TESS_EDGE_FLAG_DATA => {
                    self.edge_flag_data = callback_as(f);
                    self.flag_boundary = f.is_some();
                }
                GLU_TESS_VERTEX => self.vertex = callback_as(f),
                GLU_TESS_VERTEX_DATA => self.vertex_data = callback_as(f),
                GLU_TESS_END => self.end = callback_as(f),
                GLU_TESS_END_DATA => self.end_data = callback_as(f),
                GLU_TESS_ERROR => self.error = callback_as(f),
                GLU_TESS_ERROR_DATA => self.error_data = callback_as(f),
                GLU_TESS_COMBINE => self.combine = callback_as(f),
                GLU_TESS_COMBINE_DATA => self.combine_data = callback_as(f),
                _ => return false,
            }
        }
        true
    }
}

static TESSELLATORS: std::sync::Mutex<Vec<usize>> = std::sync::Mutex::new(Vec::new());

fn tess_registry() -> std::sync::MutexGuard<'static, Vec<usize>> {
    TESSELLATORS.lock().unwrap_or_else(|p| p.into_inner())
}

/// Runs `f` on a live, idle tessellator (marked busy meanwhile, with the
/// registry unlocked so that callbacks may use GLU); `None` otherwise. A
/// panic inside leaves the tessellator reset to dormant.
fn with_tess<R>(name: &'static str, t: *mut GLUtesselator, f: impl FnOnce(&mut GLUtesselator) -> R) -> Option<R> {
    {
        let registry = tess_registry();
        if t.is_null() || !registry.contains(&(t as usize)) {
            return None;
        }
        // SAFETY: a registered handle came from Box::into_raw in gluNewTess
        // and is freed only after leaving the registry; `busy` is read and
        // written with the registry locked.
        let busy = unsafe { &mut (*t).busy };
        if *busy {
            return None;
        }
        *busy = true;
    }
    // SAFETY: as above; the busy mark keeps every other call (and
    // gluDeleteTess) away from it until it is cleared.
    let tess = unsafe { &mut *t };
    let result = contained(name, None, || Some(f(tess)));
    if result.is_none() {
        tess.tess = Tessellator::new_with_settings_of(&tess.tess);
    }
    let _registry = tess_registry();
    tess.busy = false;
    result
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewTess() -> *mut GLUtesselator {
    contained("gluNewTess", std::ptr::null_mut(), || {
        let t = Box::into_raw(Box::new(GLUtesselator {
            tess: Tessellator::new(),
            callbacks: TessCallbacks::default(),
            busy: false,
        }));
        tess_registry().push(t as usize);
        t
    })
}

/// # Safety
/// `tess` must not be used after this call (unknown handles are ignored).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluDeleteTess(tess: *mut GLUtesselator) {
    // An unfinished polygon is reported and dropped first.
    with_tess("gluDeleteTess", tess, |t| t.tess.finish_for_delete(&mut t.callbacks));
    let mut registry = tess_registry();
    if let Some(i) = registry.iter().position(|&p| p == tess as usize) {
        // SAFETY: registered, so from Box::into_raw; not busy is checked
        // with the registry locked.
        if unsafe { (*tess).busy } {
            return;
        }
        registry.swap_remove(i);
        // SAFETY: unregistered now, so freed only once.
        drop(unsafe { Box::from_raw(tess) });
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessCallback(tess: *mut GLUtesselator, which: GLenum, CallBackFunc: _GLUfuncptr) {
    with_tess("gluTessCallback", tess, |t| {
        if !t.callbacks.set(which, CallBackFunc) {
            t.tess.report(&mut t.callbacks, crate::abi::glu::GLU_INVALID_ENUM);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessProperty(tess: *mut GLUtesselator, which: GLenum, data: GLdouble) {
    with_tess("gluTessProperty", tess, |t| {
        t.tess.set_property(&mut t.callbacks, which, data)
    });
}

/// # Safety
/// `data` must be null or point to room for one double.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluGetTessProperty(tess: *mut GLUtesselator, which: GLenum, data: *mut GLdouble) {
    if let Some(v) = with_tess("gluGetTessProperty", tess, |t| t.tess.property(&mut t.callbacks, which)) {
        // SAFETY: one double; null is skipped. An unknown property reads 0.
        unsafe { write_array(data, &[v.unwrap_or(0.0)]) };
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessNormal(tess: *mut GLUtesselator, valueX: GLdouble, valueY: GLdouble, valueZ: GLdouble) {
    with_tess("gluTessNormal", tess, |t| t.tess.set_normal([valueX, valueY, valueZ]));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessBeginPolygon(tess: *mut GLUtesselator, data: *mut GLvoid) {
    with_tess("gluTessBeginPolygon", tess, |t| {
        t.tess.begin_polygon(&mut t.callbacks, data as usize)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessBeginContour(tess: *mut GLUtesselator) {
    with_tess("gluTessBeginContour", tess, |t| t.tess.begin_contour(&mut t.callbacks));
}

/// # Safety
/// `location` must be null or point to three doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessVertex(tess: *mut GLUtesselator, location: *mut GLdouble, data: *mut GLvoid) {
    // SAFETY: three doubles; a null location is ignored.
    let Some(coords) = (unsafe { array::<GLdouble, 3>(location) }) else {
        return;
    };
    with_tess("gluTessVertex", tess, |t| {
        t.tess.vertex(&mut t.callbacks, coords, data as usize)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessEndContour(tess: *mut GLUtesselator) {
    with_tess("gluTessEndContour", tess, |t| t.tess.end_contour(&mut t.callbacks));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessEndPolygon(tess: *mut GLUtesselator) {
    with_tess("gluTessEndPolygon", tess, |t| t.tess.end_polygon(&mut t.callbacks));
}

/// The GLU 1.0 interface: a polygon with one contour begun.
#[unsafe(no_mangle)]
pub extern "C" fn gluBeginPolygon(tess: *mut GLUtesselator) {
    with_tess("gluBeginPolygon", tess, |t| {
        t.tess.begin_polygon(&mut t.callbacks, 0);
        t.tess.begin_contour(&mut t.callbacks);
    });
}

/// The GLU 1.0 interface: ends a contour and begins the next (the type,
/// GLU_EXTERIOR, GLU_INTERIOR and so on, is not needed by the winding rules).
#[unsafe(no_mangle)]
pub extern "C" fn gluNextContour(tess: *mut GLUtesselator, type_: GLenum) {
    let _ = type_;
    with_tess("gluNextContour", tess, |t| {
        t.tess.end_contour(&mut t.callbacks);
        t.tess.begin_contour(&mut t.callbacks);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndPolygon(tess: *mut GLUtesselator) {
    with_tess("gluEndPolygon", tess, |t| {
        t.tess.end_contour(&mut t.callbacks);
        t.tess.end_polygon(&mut t.callbacks);
    });
}

// ---- NURBS -------------------------------------------------------------------
//
// The objects, callbacks and client-memory reads are in glu_nurbs.rs; the
// curves and surfaces themselves in crate::glu::nurbs.

use super::glu_nurbs::{MAX_COUNT, read_floats, read_points, with_nurbs, with_sink};

#[unsafe(no_mangle)]
pub extern "C" fn gluNewNurbsRenderer() -> *mut GLUnurbs {
    contained("gluNewNurbsRenderer", std::ptr::null_mut(), super::glu_nurbs::new_nurbs)
}

#[unsafe(no_mangle)]
pub extern "C" fn gluDeleteNurbsRenderer(nurb: *mut GLUnurbs) {
    super::glu_nurbs::delete_nurbs(nurb);
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginCurve(nurb: *mut GLUnurbs) {
    with_sink("gluBeginCurve", nurb, |n, s| n.begin_curve(s));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndCurve(nurb: *mut GLUnurbs) {
    with_sink("gluEndCurve", nurb, |n, s| n.end_curve(s));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginSurface(nurb: *mut GLUnurbs) {
    with_sink("gluBeginSurface", nurb, |n, s| n.begin_surface(s));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndSurface(nurb: *mut GLUnurbs) {
    with_sink("gluEndSurface", nurb, |n, s| n.end_surface(s));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginTrim(nurb: *mut GLUnurbs) {
    with_sink("gluBeginTrim", nurb, |n, s| n.begin_trim(s));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndTrim(nurb: *mut GLUnurbs) {
    with_sink("gluEndTrim", nurb, |n, s| n.end_trim(s));
}

/// The knots of a curve or surface call; `Err` with the GLU error to
/// report for an unreadable or oversized vector.
///
/// # Safety
/// `knots` must be null or point to `count` floats.
unsafe fn knot_vector(knots: *const GLfloat, count: GLint) -> Result<Vec<f32>, GLenum> {
    let count = count.max(0) as usize;
    if count > MAX_COUNT {
        return Err(crate::abi::glu::GLU_OUT_OF_MEMORY);
    }
    if count == 0 {
        return Ok(Vec::new());
    }
    // SAFETY: per this function's contract.
    unsafe { read_floats(knots, count) }.ok_or(crate::abi::glu::GLU_NURBS_ERROR36)
}

/// # Safety
/// `knots` must point to `knotCount` floats and `control` to the control
/// points the knots and order imply, `stride` floats apart.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluNurbsCurve(
    nurb: *mut GLUnurbs,
    knotCount: GLint,
    knots: *mut GLfloat,
    stride: GLint,
    control: *mut GLfloat,
    order: GLint,
    type_: GLenum,
) {
    // SAFETY: the program passes knotCount knots.
    let knot_list = unsafe { knot_vector(knots, knotCount) };
    with_sink("gluNurbsCurve", nurb, |n, s| match knot_list {
        Err(code) => s.error(code),
        Ok(k) => n.nurbs_curve(s, &k, stride, order, type_, &mut |count, dim| {
            // SAFETY: the control points the knot vector implies.
            unsafe { read_points(control, [count, 1], [stride.max(0) as usize, 0], dim) }
        }),
    });
}

/// # Safety
/// The knot arrays must hold their counts of floats and `control` the
/// control points they imply, `sStride` and `tStride` floats apart.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluNurbsSurface(
    nurb: *mut GLUnurbs,
    sKnotCount: GLint,
    sKnots: *mut GLfloat,
    tKnotCount: GLint,
    tKnots: *mut GLfloat,
    sStride: GLint,
    tStride: GLint,
    control: *mut GLfloat,
    sOrder: GLint,
    tOrder: GLint,
    type_: GLenum,
) {
    // SAFETY: the program passes the counts of knots it names.
    let (s_list, t_list) = unsafe { (knot_vector(sKnots, sKnotCount), knot_vector(tKnots, tKnotCount)) };
    with_sink("gluNurbsSurface", nurb, |n, s| match (s_list, t_list) {
        (Err(code), _) | (_, Err(code)) => s.error(code),
        (Ok(sk), Ok(tk)) => n.nurbs_surface(
            s,
            &sk,
            &tk,
            [sStride, tStride],
            [sOrder, tOrder],
            type_,
            &mut |ns, nt, dim| {
                let strides = [sStride.max(0) as usize, tStride.max(0) as usize];
                // SAFETY: the control points the knot vectors imply.
                unsafe { read_points(control, [ns, nt], strides, dim) }
            },
        ),
    });
}

/// # Safety
/// `data` must point to `count` points, `stride` floats apart.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluPwlCurve(
    nurb: *mut GLUnurbs,
    count: GLint,
    data: *mut GLfloat,
    stride: GLint,
    type_: GLenum,
) {
    with_sink("gluPwlCurve", nurb, |n, s| {
        n.pwl_curve(s, count, stride, type_, &mut |count, dim| {
            // SAFETY: the program passes `count` points.
            unsafe { read_points(data, [count, 1], [stride.max(0) as usize, 0], dim) }
        })
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsProperty(nurb: *mut GLUnurbs, property: GLenum, value: GLfloat) {
    with_sink("gluNurbsProperty", nurb, |n, s| n.set_property(s, property, value));
}

/// # Safety
/// `data` must be null or point to room for one float.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluGetNurbsProperty(nurb: *mut GLUnurbs, property: GLenum, data: *mut GLfloat) {
    if let Some(Some(v)) = with_sink("gluGetNurbsProperty", nurb, |n, s| n.property(s, property)) {
        // SAFETY: one float; null is skipped.
        unsafe { write_array(data, &[v]) };
    }
}

/// # Safety
/// `model` and `perspective` must be null or point to 16 floats, `view` to 4 ints.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluLoadSamplingMatrices(
    nurb: *mut GLUnurbs,
    model: *const GLfloat,
    perspective: *const GLfloat,
    view: *const GLint,
) {
    // SAFETY: 16 + 16 floats and 4 ints; nulls are checked.
    let matrices = unsafe {
        (
            array::<GLfloat, 16>(model),
            array::<GLfloat, 16>(perspective),
            array::<GLint, 4>(view),
        )
    };
    if let (Some(m), Some(p), Some(v)) = matrices {
        with_nurbs("gluLoadSamplingMatrices", nurb, |n, _| {
            n.load_sampling_matrices(&m, &p, v)
        });
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallback(nurb: *mut GLUnurbs, which: GLenum, CallBackFunc: _GLUfuncptr) {
    with_nurbs("gluNurbsCallback", nurb, |_, c| {
        if !c.set(which, CallBackFunc) {
            c.report(crate::abi::glu::GLU_INVALID_ENUM);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallbackData(nurb: *mut GLUnurbs, userData: *mut GLvoid) {
    with_nurbs("gluNurbsCallbackData", nurb, |_, c| c.set_user_data(userData));
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallbackDataEXT(nurb: *mut GLUnurbs, userData: *mut GLvoid) {
    with_nurbs("gluNurbsCallbackDataEXT", nurb, |_, c| c.set_user_data(userData));
}
