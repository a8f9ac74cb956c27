//! The GLU entry points. GLU is a client of the GL: it calls it through
//! [`crate::client`], as a GLU library built on libGL does.

use core::ffi::c_char;
use std::ffi::CStr;

use super::boundary::{array, contained, write_array};
use crate::abi::gl::*;
use crate::abi::glu::GLU_INVALID_OPERATION;
use crate::abi::types::*;
use crate::client::{GlSink, gl};
use crate::glu::quadric::{self, Quadric, QuadricError, QuadricResult};
use crate::glu::{project, strings, viewing};

/// `typedef struct GLUquadric GLUquadric;` (opaque to C): the drawing
/// settings and the `GLU_ERROR` callback.
pub struct GLUquadric {
    settings: Quadric,
    error_callback: Option<QuadricErrorFn>,
}
/// The `GLU_ERROR` callback, `void (*)(GLenum)`.
type QuadricErrorFn = unsafe extern "C" fn(GLenum);
/// `typedef struct GLUtesselator GLUtesselator;` (opaque to C).
pub struct GLUtesselator {
    _private: (),
}
/// `typedef struct GLUnurbs GLUnurbs;` (opaque to C).
pub struct GLUnurbs {
    _private: (),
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

// ---- not implemented yet: tessellation, NURBS, mipmaps ----
//
// Programs link and run; each reports itself once on stderr. gluNew* return
// null, which every other GLU function accepts and ignores.

fn ignored(name: &'static str) {
    if super::boundary::report_on() {
        crate::gl::diagnostics::unimplemented(name);
    }
    static REPORTED: std::sync::Mutex<Vec<&'static str>> = std::sync::Mutex::new(Vec::new());
    let mut r = REPORTED.lock().unwrap_or_else(|p| p.into_inner());
    if !r.contains(&name) {
        r.push(name);
        eprintln!("softgl: {name} is not implemented yet; the call is ignored");
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginCurve(nurb: *mut GLUnurbs) {
    let _ = (nurb,);
    ignored("gluBeginCurve");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginPolygon(tess: *mut GLUtesselator) {
    let _ = (tess,);
    ignored("gluBeginPolygon");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginSurface(nurb: *mut GLUnurbs) {
    let _ = (nurb,);
    ignored("gluBeginSurface");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginTrim(nurb: *mut GLUnurbs) {
    let _ = (nurb,);
    ignored("gluBeginTrim");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBuild1DMipmapLevels(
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
    let _ = (target, internalFormat, width, format, type_, level, base, max, data);
    ignored("gluBuild1DMipmapLevels");
    GLU_INVALID_OPERATION as GLint
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBuild1DMipmaps(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) -> GLint {
    let _ = (target, internalFormat, width, format, type_, data);
    ignored("gluBuild1DMipmaps");
    GLU_INVALID_OPERATION as GLint
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBuild2DMipmapLevels(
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
    let _ = (
        target,
        internalFormat,
        width,
        height,
        format,
        type_,
        level,
        base,
        max,
        data,
    );
    ignored("gluBuild2DMipmapLevels");
    GLU_INVALID_OPERATION as GLint
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBuild2DMipmaps(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) -> GLint {
    let _ = (target, internalFormat, width, height, format, type_, data);
    ignored("gluBuild2DMipmaps");
    GLU_INVALID_OPERATION as GLint
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBuild3DMipmapLevels(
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
    let _ = (
        target,
        internalFormat,
        width,
        height,
        depth,
        format,
        type_,
        level,
        base,
        max,
        data,
    );
    ignored("gluBuild3DMipmapLevels");
    GLU_INVALID_OPERATION as GLint
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBuild3DMipmaps(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) -> GLint {
    let _ = (target, internalFormat, width, height, depth, format, type_, data);
    ignored("gluBuild3DMipmaps");
    GLU_INVALID_OPERATION as GLint
}

#[unsafe(no_mangle)]
pub extern "C" fn gluDeleteNurbsRenderer(nurb: *mut GLUnurbs) {
    let _ = (nurb,);
    ignored("gluDeleteNurbsRenderer");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluDeleteTess(tess: *mut GLUtesselator) {
    let _ = (tess,);
    ignored("gluDeleteTess");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndCurve(nurb: *mut GLUnurbs) {
    let _ = (nurb,);
    ignored("gluEndCurve");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndPolygon(tess: *mut GLUtesselator) {
    let _ = (tess,);
    ignored("gluEndPolygon");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndSurface(nurb: *mut GLUnurbs) {
    let _ = (nurb,);
    ignored("gluEndSurface");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndTrim(nurb: *mut GLUnurbs) {
    let _ = (nurb,);
    ignored("gluEndTrim");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluGetNurbsProperty(nurb: *mut GLUnurbs, property: GLenum, data: *mut GLfloat) {
    let _ = (nurb, property, data);
    ignored("gluGetNurbsProperty");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluGetTessProperty(tess: *mut GLUtesselator, which: GLenum, data: *mut GLdouble) {
    let _ = (tess, which, data);
    ignored("gluGetTessProperty");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluLoadSamplingMatrices(
    nurb: *mut GLUnurbs,
    model: *const GLfloat,
    perspective: *const GLfloat,
    view: *const GLint,
) {
    let _ = (nurb, model, perspective, view);
    ignored("gluLoadSamplingMatrices");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewNurbsRenderer() -> *mut GLUnurbs {
    ignored("gluNewNurbsRenderer");
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewTess() -> *mut GLUtesselator {
    ignored("gluNewTess");
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNextContour(tess: *mut GLUtesselator, type_: GLenum) {
    let _ = (tess, type_);
    ignored("gluNextContour");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallback(nurb: *mut GLUnurbs, which: GLenum, CallBackFunc: _GLUfuncptr) {
    let _ = (nurb, which, CallBackFunc);
    ignored("gluNurbsCallback");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallbackData(nurb: *mut GLUnurbs, userData: *mut GLvoid) {
    let _ = (nurb, userData);
    ignored("gluNurbsCallbackData");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallbackDataEXT(nurb: *mut GLUnurbs, userData: *mut GLvoid) {
    let _ = (nurb, userData);
    ignored("gluNurbsCallbackDataEXT");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCurve(
    nurb: *mut GLUnurbs,
    knotCount: GLint,
    knots: *mut GLfloat,
    stride: GLint,
    control: *mut GLfloat,
    order: GLint,
    type_: GLenum,
) {
    let _ = (nurb, knotCount, knots, stride, control, order, type_);
    ignored("gluNurbsCurve");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsProperty(nurb: *mut GLUnurbs, property: GLenum, value: GLfloat) {
    let _ = (nurb, property, value);
    ignored("gluNurbsProperty");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsSurface(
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
    let _ = (
        nurb, sKnotCount, sKnots, tKnotCount, tKnots, sStride, tStride, control, sOrder, tOrder, type_,
    );
    ignored("gluNurbsSurface");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluPwlCurve(nurb: *mut GLUnurbs, count: GLint, data: *mut GLfloat, stride: GLint, type_: GLenum) {
    let _ = (nurb, count, data, stride, type_);
    ignored("gluPwlCurve");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluScaleImage(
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
    let _ = (format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut);
    ignored("gluScaleImage");
    GLU_INVALID_OPERATION as GLint
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessBeginContour(tess: *mut GLUtesselator) {
    let _ = (tess,);
    ignored("gluTessBeginContour");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessBeginPolygon(tess: *mut GLUtesselator, data: *mut GLvoid) {
    let _ = (tess, data);
    ignored("gluTessBeginPolygon");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessCallback(tess: *mut GLUtesselator, which: GLenum, CallBackFunc: _GLUfuncptr) {
    let _ = (tess, which, CallBackFunc);
    ignored("gluTessCallback");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessEndContour(tess: *mut GLUtesselator) {
    let _ = (tess,);
    ignored("gluTessEndContour");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessEndPolygon(tess: *mut GLUtesselator) {
    let _ = (tess,);
    ignored("gluTessEndPolygon");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessNormal(tess: *mut GLUtesselator, valueX: GLdouble, valueY: GLdouble, valueZ: GLdouble) {
    let _ = (tess, valueX, valueY, valueZ);
    ignored("gluTessNormal");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessProperty(tess: *mut GLUtesselator, which: GLenum, data: GLdouble) {
    let _ = (tess, which, data);
    ignored("gluTessProperty");
}

#[unsafe(no_mangle)]
pub extern "C" fn gluTessVertex(tess: *mut GLUtesselator, location: *mut GLdouble, data: *mut GLvoid) {
    let _ = (tess, location, data);
    ignored("gluTessVertex");
}
