//! The C side of GLU NURBS objects: the handle registry, the program's
//! callbacks, reading control points from client memory, and the two
//! sinks (the GL in renderer mode, the callbacks in tessellator mode).
//!
//! Handles are registered as tessellators are: a NURBS object is marked
//! busy while one of its calls runs (callbacks run then and may call GLU);
//! a call on a busy object is ignored instead of aliasing it.

use super::boundary::contained;
use crate::abi::gl::*;
use crate::abi::glu::*;
use crate::abi::types::*;
use crate::client::{GlSink, Immediate, gl};
use crate::glu::nurbs::{Nurbs, Sink};

use super::glu::{_GLUfuncptr, GLUnurbs};

type BeginFn = unsafe extern "C" fn(GLenum);
type BeginDataFn = unsafe extern "C" fn(GLenum, *mut GLvoid);
type FloatsFn = unsafe extern "C" fn(*mut GLfloat);
type FloatsDataFn = unsafe extern "C" fn(*mut GLfloat, *mut GLvoid);
type EndFn = unsafe extern "C" fn();
type EndDataFn = unsafe extern "C" fn(*mut GLvoid);
type ErrorFn = unsafe extern "C" fn(GLenum);

/// The callbacks a program registered; a `_DATA` form, when set, is the
/// one called (as in SGI's GLU).
#[derive(Default)]
pub(super) struct NurbsCallbacks {
    begin: Option<BeginFn>,
    begin_data: Option<BeginDataFn>,
    vertex: Option<FloatsFn>,
    vertex_data: Option<FloatsDataFn>,
    normal: Option<FloatsFn>,
    normal_data: Option<FloatsDataFn>,
    color: Option<FloatsFn>,
    color_data: Option<FloatsDataFn>,
    tex_coord: Option<FloatsFn>,
    tex_coord_data: Option<FloatsDataFn>,
    end: Option<EndFn>,
    end_data: Option<EndDataFn>,
    error: Option<ErrorFn>,
    user_data: usize,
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

impl NurbsCallbacks {
    /// Registers `f` for `which`; false for an unknown `which`.
    pub(super) fn set(&mut self, which: GLenum, f: _GLUfuncptr) -> bool {
        // SAFETY: GLU 1.3 defines each callback's signature by `which`;
        // the program's pointer is cast back to it.
        unsafe {
            match which {
                GLU_NURBS_BEGIN => self.begin = callback_as(f),
                GLU_NURBS_BEGIN_DATA => self.begin_data = callback_as(f),
                GLU_NURBS_VERTEX => self.vertex = callback_as(f),
                GLU_NURBS_VERTEX_DATA => self.vertex_data = callback_as(f),
                GLU_NURBS_NORMAL => self.normal = callback_as(f),
                GLU_NURBS_NORMAL_DATA => self.normal_data = callback_as(f),
                GLU_NURBS_COLOR => self.color = callback_as(f),
                GLU_NURBS_COLOR_DATA => self.color_data = callback_as(f),
                GLU_NURBS_TEXTURE_COORD => self.tex_coord = callback_as(f),
                GLU_NURBS_TEXTURE_COORD_DATA => self.tex_coord_data = callback_as(f),
                GLU_NURBS_END => self.end = callback_as(f),
                GLU_NURBS_END_DATA => self.end_data = callback_as(f),
                GLU_NURBS_ERROR => self.error = callback_as(f),
                _ => return false,
            }
        }
        true
    }

    pub(super) fn set_user_data(&mut self, data: *mut GLvoid) {
        self.user_data = data as usize;
    }

    pub(super) fn report(&self, code: GLenum) {
        if let Some(f) = self.error {
            // SAFETY: registered for GLU_NURBS_ERROR as `void (*)(GLenum)`.
            unsafe { f(code) }
        }
    }

    fn floats(&self, plain: Option<FloatsFn>, data: Option<FloatsDataFn>, values: &[f32]) {
        // A copy the callback may write to; SGI passes up to 5 floats.
        let mut copy = [0.0f32; 5];
        let n = values.len().min(5);
        copy[..n].copy_from_slice(&values[..n]);
        if let Some(f) = data {
            // SAFETY: registered with this signature; the array outlives the call.
            unsafe { f(copy.as_mut_ptr(), self.user_data as *mut GLvoid) }
        } else if let Some(f) = plain {
            // SAFETY: as above.
            unsafe { f(copy.as_mut_ptr()) }
        }
    }
}

/// Where a NURBS object's primitives go during one call.
struct CallSink<'a> {
    callbacks: &'a NurbsCallbacks,
    tessellator: bool,
}

impl Sink for CallSink<'_> {
    fn begin(&mut self, mode: GLenum) {
        let c = self.callbacks;
        if !self.tessellator {
            return GlSink.begin(mode);
        }
        if let Some(f) = c.begin_data {
            // SAFETY: registered for GLU_NURBS_BEGIN_DATA with this signature.
            unsafe { f(mode, c.user_data as *mut GLvoid) }
        } else if let Some(f) = c.begin {
            // SAFETY: registered for GLU_NURBS_BEGIN with this signature.
            unsafe { f(mode) }
        }
    }
    fn end(&mut self) {
        let c = self.callbacks;
        if !self.tessellator {
            return GlSink.end();
        }
        if let Some(f) = c.end_data {
            // SAFETY: registered for GLU_NURBS_END_DATA with this signature.
            unsafe { f(c.user_data as *mut GLvoid) }
        } else if let Some(f) = c.end {
            // SAFETY: registered for GLU_NURBS_END with this signature.
            unsafe { f() }
        }
    }
    fn vertex(&mut self, v: &[f32]) {
        if self.tessellator {
            return self
                .callbacks
                .floats(self.callbacks.vertex, self.callbacks.vertex_data, v);
        }
        if v.len() == 4 {
            gl().vertex4([v[0], v[1], v[2], v[3]]);
        } else {
            GlSink.vertex(v[0], v[1], v[2]);
        }
    }
    fn normal(&mut self, n: [f32; 3]) {
        if self.tessellator {
            return self
                .callbacks
                .floats(self.callbacks.normal, self.callbacks.normal_data, &n);
        }
        GlSink.normal(n[0], n[1], n[2]);
    }
    fn color(&mut self, c: &[f32]) {
        if self.tessellator {
            return self
                .callbacks
                .floats(self.callbacks.color, self.callbacks.color_data, c);
        }
        gl().color([c[0], c[1], c[2], c[3]]);
    }
    fn tex_coord(&mut self, t: &[f32]) {
        if self.tessellator {
            return self
                .callbacks
                .floats(self.callbacks.tex_coord, self.callbacks.tex_coord_data, t);
        }
        let at = |i: usize, default: f32| t.get(i).copied().unwrap_or(default);
        gl().tex_coord4([at(0, 0.0), at(1, 0.0), at(2, 0.0), at(3, 1.0)]);
    }
    fn error(&mut self, code: GLenum) {
        self.callbacks.report(code);
    }
    fn wants_normals(&mut self) -> bool {
        if self.tessellator {
            self.callbacks.normal.is_some() || self.callbacks.normal_data.is_some()
        } else {
            gl().get_float4(GL_AUTO_NORMAL).is_some_and(|v| v[0] != 0.0)
        }
    }
    fn gl_matrices(&mut self) -> Option<([f32; 16], [f32; 16], [i32; 4])> {
        Some((
            gl().get_matrix(GL_MODELVIEW_MATRIX)?,
            gl().get_matrix(GL_PROJECTION_MATRIX)?,
            gl().get_integer4(GL_VIEWPORT)?,
        ))
    }
    fn outline_polygons(&mut self, on: bool) {
        if self.tessellator {
            return;
        }
        if on {
            gl().push_attrib(GL_POLYGON_BIT);
            gl().polygon_mode(GL_FRONT_AND_BACK, GL_LINE);
        } else {
            gl().pop_attrib();
        }
    }
}

static NURBS: std::sync::Mutex<Vec<usize>> = std::sync::Mutex::new(Vec::new());

fn registry() -> std::sync::MutexGuard<'static, Vec<usize>> {
    NURBS.lock().unwrap_or_else(|p| p.into_inner())
}

pub(super) fn new_nurbs() -> *mut GLUnurbs {
    let n = Box::into_raw(Box::new(GLUnurbs {
        nurbs: Nurbs::default(),
        callbacks: NurbsCallbacks::default(),
        busy: false,
    }));
    registry().push(n as usize);
    n
}

/// Frees a registered, idle NURBS object (unknown handles are ignored).
pub(super) fn delete_nurbs(n: *mut GLUnurbs) {
    let mut r = registry();
    if let Some(i) = r.iter().position(|&p| p == n as usize) {
        // SAFETY: registered, so from Box::into_raw in new_nurbs; `busy`
        // is read with the registry locked.
        if unsafe { (*n).busy } {
            return;
        }
        r.swap_remove(i);
        // SAFETY: unregistered now, so freed only once.
        drop(unsafe { Box::from_raw(n) });
    }
}

/// Runs `f` on a live, idle NURBS object (busy meanwhile, the registry
/// unlocked so that callbacks may use GLU); a panic inside leaves the
/// object's state reset.
pub(super) fn with_nurbs<R>(
    name: &'static str,
    n: *mut GLUnurbs,
    f: impl FnOnce(&mut Nurbs, &mut NurbsCallbacks) -> R,
) -> Option<R> {
    {
        let r = registry();
        if n.is_null() || !r.contains(&(n as usize)) {
            return None;
        }
        // SAFETY: a registered handle came from Box::into_raw and is freed
        // only after leaving the registry; `busy` is touched with it locked.
        let busy = unsafe { &mut (*n).busy };
        if *busy {
            return None;
        }
        *busy = true;
    }
    // SAFETY: as above; the busy mark keeps every other call away.
    let obj = unsafe { &mut *n };
    let result = contained(name, None, || Some(f(&mut obj.nurbs, &mut obj.callbacks)));
    if result.is_none() {
        obj.nurbs = Nurbs::default();
    }
    let _r = registry();
    obj.busy = false;
    result
}

/// Runs a drawing or state call with the sink its mode needs.
pub(super) fn with_sink<R>(
    name: &'static str,
    n: *mut GLUnurbs,
    f: impl FnOnce(&mut Nurbs, &mut dyn Sink) -> R,
) -> Option<R> {
    with_nurbs(name, n, |nurbs, callbacks| {
        let mut sink = CallSink {
            callbacks,
            tessellator: nurbs.is_tessellator(),
        };
        f(nurbs, &mut sink)
    })
}

/// The most knots or control points one call may pass (larger counts are
/// refused as out of memory instead of being allocated).
pub(super) const MAX_COUNT: usize = 1 << 20;

/// Reads `count` floats from client memory; `None` for a null pointer.
///
/// # Safety
/// `p` must be null or point to `count` floats.
pub(super) unsafe fn read_floats(p: *const GLfloat, count: usize) -> Option<Vec<f32>> {
    if p.is_null() {
        return None;
    }
    // SAFETY: per this function's contract.
    Some(unsafe { std::slice::from_raw_parts(p, count) }.to_vec())
}

/// Reads a grid of control points: `counts[0]` × `counts[1]` points of `dim`
/// floats, `strides` floats apart.
///
/// # Safety
/// `p` must be null or point to the whole strided grid.
pub(super) unsafe fn read_points(
    p: *const GLfloat,
    counts: [usize; 2],
    strides: [usize; 2],
    dim: usize,
) -> Option<Vec<f32>> {
    if p.is_null() || counts[0].saturating_mul(counts[1]).saturating_mul(dim) > MAX_COUNT {
        return None;
    }
    let mut out = Vec::with_capacity(counts[0] * counts[1] * dim);
    for i in 0..counts[0] {
        for j in 0..counts[1] {
            for c in 0..dim {
                let offset = i * strides[0] + j * strides[1] + c;
                // SAFETY: inside the grid the caller vouches for.
                out.push(unsafe { *p.add(offset) });
            }
        }
    }
    Some(out)
}
