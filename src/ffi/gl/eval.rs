//! The evaluator entry points (OpenGL 1.5 §5.1): `glMap1`/`glMap2`,
//! `glMapGrid`, `glEvalCoord`, `glEvalPoint`, `glEvalMesh`, `glGetMap`.
//! Control points are copied when the command is issued, so a display list
//! keeps the points it was compiled with; errors are raised when the
//! command executes.

use crate::abi::gl::*;
use crate::abi::types::*;
use crate::ffi::boundary::{array, command, command_anywhere, query, write_array};
use crate::gl::GlError;
use crate::gl::eval::{self, Axis, check_axis, components, gather};

/// A checked and copied map: target, orders, domain, points.
type NewMap = Result<(GLenum, [usize; 2], [f32; 4], Vec<f32>), GlError>;

/// Validates `glMap1`/`glMap2` as Mesa does and copies the points.
/// `read(i)` reads the i-th value of the program's array.
fn new_map(target: GLenum, u: Axis, v: Option<Axis>, points_null: bool, read: impl Fn(usize) -> f32) -> NewMap {
    check_axis(&u)?;
    if let Some(v) = &v {
        check_axis(v)?;
    }
    if points_null {
        return Err(GlError::InvalidValue);
    }
    let k = components(target);
    let two_d = (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&target);
    if k == 0 || two_d != v.is_some() {
        return Err(GlError::InvalidEnum);
    }
    if u.stride < k as i32 || v.as_ref().is_some_and(|v| v.stride < k as i32) {
        return Err(GlError::InvalidValue);
    }
    let order = [u.order as usize, v.as_ref().map_or(1, |v| v.order as usize)];
    let strides = [u.stride as usize, v.as_ref().map_or(0, |v| v.stride as usize)];
    let domain = match &v {
        Some(v) => [u.lo, u.hi, v.lo, v.hi],
        None => [u.lo, u.hi, 0.0, 1.0],
    };
    Ok((target, order, domain, gather(order, strides, k, read)))
}

fn set_map(name: &'static str, m: NewMap) {
    command(name, move |ctx| {
        let (target, order, domain, points) = m.clone()?;
        ctx.eval.set_map(target, order, domain, points)
    });
}

/// # Safety
/// `points` must be null or hold the map's `(order − 1)·stride + k` values.
unsafe fn map1<T: Copy + Into<f64>>(
    name: &'static str,
    target: GLenum,
    u1: f64,
    u2: f64,
    stride: GLint,
    order: GLint,
    points: *const T,
) {
    let u = Axis {
        lo: u1 as f32,
        hi: u2 as f32,
        stride,
        order,
    };
    // SAFETY: `new_map` reads only below (order − 1)·stride + k, after
    // checking the order and stride, and not at all for a null array.
    let m = new_map(target, u, None, points.is_null(), |i| unsafe {
        (*points.add(i)).into() as f32
    });
    set_map(name, m);
}

/// # Safety
/// `points` must be null or hold the map's values.
unsafe fn map2<T: Copy + Into<f64>>(
    name: &'static str,
    target: GLenum,
    u: (f64, f64, GLint, GLint),
    v: (f64, f64, GLint, GLint),
    points: *const T,
) {
    let axis = |(lo, hi, stride, order): (f64, f64, GLint, GLint)| Axis {
        lo: lo as f32,
        hi: hi as f32,
        stride,
        order,
    };
    // SAFETY: as in map1, for both dimensions.
    let m = new_map(target, axis(u), Some(axis(v)), points.is_null(), |i| unsafe {
        (*points.add(i)).into() as f32
    });
    set_map(name, m);
}

/// # Safety
/// `points` must be null or hold the map's values, as the GL requires.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    // SAFETY: per this function's contract.
    unsafe { map1("glMap1f", target, u1.into(), u2.into(), stride, order, points) }
}

/// # Safety
/// `points` must be null or hold the map's values, as the GL requires.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    // SAFETY: per this function's contract.
    unsafe { map1("glMap1d", target, u1, u2, stride, order, points) }
}

/// # Safety
/// `points` must be null or hold the map's values, as the GL requires.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    let (u, v) = (
        (u1.into(), u2.into(), ustride, uorder),
        (v1.into(), v2.into(), vstride, vorder),
    );
    // SAFETY: per this function's contract.
    unsafe { map2("glMap2f", target, u, v, points) }
}

/// # Safety
/// `points` must be null or hold the map's values, as the GL requires.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    // SAFETY: per this function's contract.
    unsafe {
        map2(
            "glMap2d",
            target,
            (u1, u2, ustride, uorder),
            (v1, v2, vstride, vorder),
            points,
        )
    }
}

/// `glGetMap*`: the values, converted by `convert`, written to `v`.
///
/// # Safety
/// `v` must be null or have room for every value of the query.
unsafe fn get_map<T: Copy>(name: &'static str, target: GLenum, q: GLenum, v: *mut T, convert: fn(f64) -> T) {
    if let Some(vals) = query(name, None, |ctx| ctx.eval.query(target, q).map(Some)) {
        let vals: Vec<T> = vals.into_iter().map(convert).collect();
        // SAFETY: per this function's contract; null is skipped.
        unsafe { write_array(v, &vals) };
    }
}

/// # Safety
/// `v` must be null or have room for the query's values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    // SAFETY: per this function's contract.
    unsafe { get_map("glGetMapfv", target, query, v, |x| x as f32) }
}

/// # Safety
/// `v` must be null or have room for the query's values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    // SAFETY: per this function's contract.
    unsafe { get_map("glGetMapdv", target, query, v, |x| x) }
}

/// # Safety
/// `v` must be null or have room for the query's values (rounded, as Mesa does).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    // SAFETY: per this function's contract.
    unsafe { get_map("glGetMapiv", target, query, v, |x| x.round() as GLint) }
}

fn coord1(name: &'static str, u: f32) {
    command_anywhere(name, move |ctx| {
        eval::eval_coord1(ctx, u);
        Ok(())
    });
}

fn coord2(name: &'static str, u: f32, v: f32) {
    command_anywhere(name, move |ctx| {
        eval::eval_coord2(ctx, u, v);
        Ok(())
    });
}

fn null_pointer(name: &'static str) {
    command_anywhere(name, |_| Err(GlError::InvalidValue));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    coord1("glEvalCoord1f", u);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    coord1("glEvalCoord1d", u as f32);
}

/// # Safety
/// `u` must be null or point to one value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: one value; null is checked.
    match unsafe { array::<GLfloat, 1>(u) } {
        Some([u]) => coord1("glEvalCoord1fv", u),
        None => null_pointer("glEvalCoord1fv"),
    }
}

/// # Safety
/// `u` must be null or point to one value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: one value; null is checked.
    match unsafe { array::<GLdouble, 1>(u) } {
        Some([u]) => coord1("glEvalCoord1dv", u as f32),
        None => null_pointer("glEvalCoord1dv"),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    coord2("glEvalCoord2f", u, v);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    coord2("glEvalCoord2d", u as f32, v as f32);
}

/// # Safety
/// `u` must be null or point to two values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    // SAFETY: two values; null is checked.
    match unsafe { array::<GLfloat, 2>(u) } {
        Some([u, v]) => coord2("glEvalCoord2fv", u, v),
        None => null_pointer("glEvalCoord2fv"),
    }
}

/// # Safety
/// `u` must be null or point to two values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    // SAFETY: two values; null is checked.
    match unsafe { array::<GLdouble, 2>(u) } {
        Some([u, v]) => coord2("glEvalCoord2dv", u as f32, v as f32),
        None => null_pointer("glEvalCoord2dv"),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    command("glMapGrid1f", move |ctx| eval::map_grid(ctx, un, [u1, u2], None));
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    glMapGrid1f(un, u1 as f32, u2 as f32);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) {
    command("glMapGrid2f", move |ctx| {
        eval::map_grid(ctx, un, [u1, u2], Some((vn, [v1, v2])))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) {
    glMapGrid2f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint1(i: GLint) {
    command_anywhere("glEvalPoint1", move |ctx| {
        eval::eval_point1(ctx, i);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    command_anywhere("glEvalPoint2", move |ctx| {
        eval::eval_point2(ctx, i, j);
        Ok(())
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    command("glEvalMesh1", move |ctx| eval::eval_mesh1(ctx, mode, i1, i2));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    command("glEvalMesh2", move |ctx| {
        eval::eval_mesh2(ctx, mode, [i1, i2], [j1, j2])
    });
}
