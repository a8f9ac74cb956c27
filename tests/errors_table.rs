//! The spec's error semantics at every entry point, driven through the C ABI
//! from Rust.
//!
//! Each row of [`cases`] is one erroneous call: the code it must raise, and
//! the promise that a command that errors has no other effect. The harness
//! gives every row a fresh context, runs its set-up, snapshots all state
//! softgl can report (every `glGet` value, every light and material
//! parameter, the colour, depth and stencil buffers, OSMesa's own state),
//! makes the call (between `glBegin` and `glEnd` for the rows that test the
//! calls illegal there), and checks the code, that the first error sticks
//! until `glGetError` reads it, and that the snapshot did not change.
//!
//! The rows are written once, as Rust calls that are also valid C (helpers
//! such as `fv(&[1.0, 2.0])` exist in both languages), so the same table is
//! compiled into a C program and run on Mesa's OSMesa: Mesa must raise the
//! same code, except where a row records that Mesa departs from the
//! specification (with the reason), or that the call would crash Mesa
//! (null pointers, which softgl turns into `GL_INVALID_VALUE`).
//!
//! Two more sweeps cover every function in softgl's `gl.h`, implemented or
//! not, with a generated C program: each one called between `glBegin` and
//! `glEnd` (legal ones must raise nothing, all others
//! `GL_INVALID_OPERATION`), and each one called with no current context
//! (must not crash, write nothing). Finally, a source audit checks that every
//! exported function enters softgl through the panic-containing boundary.

mod support;

use std::cell::UnsafeCell;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::ptr;

use softgl::abi::gl::*;
use softgl::abi::glext::{
    GL_POINT_DISTANCE_ATTENUATION, GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_SIZE_MAX, GL_POINT_SIZE_MIN,
};
use softgl::abi::osmesa::*;
use softgl::abi::types::*;
use softgl::ffi::gl::attrib::{glBegin, glEdgeFlagv, glEnd};
use softgl::ffi::gl::attribs::*;
use softgl::ffi::gl::fragment_ops::*;
use softgl::ffi::gl::framebuffer::*;
use softgl::ffi::gl::lighting::*;
use softgl::ffi::gl::matrix::*;
use softgl::ffi::gl::pixels::*;
use softgl::ffi::gl::query::*;
use softgl::ffi::gl::state::*;
use softgl::ffi::gl::stencil::*;
use softgl::ffi::gl::texture::*;
use softgl::ffi::gl::texture_targets::*;
use softgl::ffi::glext::point_params::*;
use softgl::ffi::glu::*;
use softgl::ffi::osmesa::*;
use support::{Driver, Target};

// ---- helpers that exist under the same name in the generated C program ----

/// A constant array argument: C `(const GLfloat[]){...}`.
fn fv(a: &'static [f32]) -> *const f32 {
    a.as_ptr()
}
fn iv(a: &'static [i32]) -> *const i32 {
    a.as_ptr()
}
/// A mutable one (gluPickMatrix's viewport is `GLint *`); never written.
fn ivm(a: &'static [i32]) -> *mut i32 {
    a.as_ptr().cast_mut()
}
fn dv(a: &'static [f64]) -> *const f64 {
    a.as_ptr()
}
fn null<T>() -> *const T {
    ptr::null()
}
fn null_mut<T>() -> *mut T {
    ptr::null_mut()
}
const NAN_F: f32 = f32::NAN;
const INF_F: f32 = f32::INFINITY;
const INT_MAX: i32 = i32::MAX;

/// Scratch output buffers (per thread: tests run in parallel).
struct Scratch {
    f: UnsafeCell<[f32; 64]>,
    i: UnsafeCell<[i32; 64]>,
    d: UnsafeCell<[f64; 64]>,
    b: UnsafeCell<[u8; 64]>,
    p: UnsafeCell<[*mut GLvoid; 4]>,
    px: UnsafeCell<[u8; 16 * 16 * 16]>,
}

thread_local! {
    static SCRATCH: Scratch = const {
        Scratch {
            f: UnsafeCell::new([0.0; 64]),
            i: UnsafeCell::new([0; 64]),
            d: UnsafeCell::new([0.0; 64]),
            b: UnsafeCell::new([0; 64]),
            p: UnsafeCell::new([ptr::null_mut(); 4]),
            px: UnsafeCell::new([0; 16 * 16 * 16]),
        }
    };
}

fn out_f() -> *mut f32 {
    SCRATCH.with(|s| s.f.get().cast())
}
fn out_i() -> *mut i32 {
    SCRATCH.with(|s| s.i.get().cast())
}
fn out_d() -> *mut f64 {
    SCRATCH.with(|s| s.d.get().cast())
}
fn out_b() -> *mut u8 {
    SCRATCH.with(|s| s.b.get().cast())
}
fn out_p() -> *mut *mut GLvoid {
    SCRATCH.with(|s| s.p.get().cast())
}
fn out_px() -> *mut GLvoid {
    SCRATCH.with(|s| s.px.get().cast())
}
/// The same buffer as bytes (a polygon stipple's 128 fit).
fn out_ub() -> *mut u8 {
    SCRATCH.with(|s| s.px.get().cast())
}

/// Fills every scratch buffer with one byte value.
fn fill_scratch(byte: u8) {
    SCRATCH.with(|s| {
        // SAFETY: the buffers belong to this thread and no reference to them
        // is alive; each is plain old data of the size written.
        unsafe {
            ptr::write_bytes(s.f.get().cast::<u8>(), byte, 64 * 4);
            ptr::write_bytes(s.i.get().cast::<u8>(), byte, 64 * 4);
            ptr::write_bytes(s.d.get().cast::<u8>(), byte, 64 * 8);
            ptr::write_bytes(s.b.get().cast::<u8>(), byte, 64);
            ptr::write_bytes(s.p.get().cast::<u8>(), byte, 4 * 8);
            ptr::write_bytes(s.px.get().cast::<u8>(), byte, 16 * 16 * 16);
        }
    });
}

/// Whether every scratch byte still has the value `fill_scratch` gave it.
fn scratch_is(byte: u8) -> bool {
    SCRATCH.with(|s| {
        let all = |p: *const u8, n: usize| {
            // SAFETY: as in fill_scratch; read-only.
            unsafe { std::slice::from_raw_parts(p, n) }.iter().all(|&b| b == byte)
        };
        all(s.f.get().cast(), 64 * 4)
            && all(s.i.get().cast(), 64 * 4)
            && all(s.d.get().cast(), 64 * 8)
            && all(s.b.get().cast(), 64)
            && all(s.p.get().cast(), 4 * 8)
            && all(s.px.get().cast(), 16 * 16 * 16)
    })
}

/// `n` glPushMatrix calls on the current stack.
fn push_n(n: i32) {
    for _ in 0..n {
        glPushMatrix();
    }
}

/// A small lit, depth-tested triangle, so the buffers are not blank.
fn draw_something() {
    glClearColor(0.2, 0.3, 0.4, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.5, 0.0);
    glVertex3f(-0.8, -0.8, 0.3);
    glVertex3f(0.8, -0.6, -0.2);
    glVertex3f(0.0, 0.9, 0.0);
    glEnd();
}

/// The C definitions of the helpers above.
const C_PRELUDE: &str = r#"
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#define fv(...) ((const GLfloat[]){__VA_ARGS__})
#define iv(...) ((const GLint[]){__VA_ARGS__})
#define ivm(...) ((GLint[]){__VA_ARGS__})
#define dv(...) ((const GLdouble[]){__VA_ARGS__})
#define null() NULL
#define null_mut() NULL
#define NAN_F ((float)NAN)
#define INF_F ((float)INFINITY)
/* GL 1.4 functions as a program loads them (some of Mesa's directly linked
 * extension names do nothing). */
#define PROC(type, name) ((type)OSMesaGetProcAddress(#name))
#define glPointParameterf(p, v) PROC(void (*)(GLenum, GLfloat), glPointParameterf)(p, v)
#define glPointParameterfARB(p, v) PROC(void (*)(GLenum, GLfloat), glPointParameterfARB)(p, v)
#define glPointParameteri(p, v) PROC(void (*)(GLenum, GLint), glPointParameteri)(p, v)
#define glPointParameterfv(p, v) PROC(void (*)(GLenum, const GLfloat *), glPointParameterfv)(p, v)
#define glPointParameterfvEXT(p, v) PROC(void (*)(GLenum, const GLfloat *), glPointParameterfvEXT)(p, v)
#define glPointParameteriv(p, v) PROC(void (*)(GLenum, const GLint *), glPointParameteriv)(p, v)
static GLfloat scratch_f[64];
static GLint scratch_i[64];
static GLdouble scratch_d[64];
static GLboolean scratch_b[64];
static GLvoid *scratch_p[4];
static GLubyte scratch_px[16 * 16 * 16];
#define out_f() scratch_f
#define out_i() scratch_i
#define out_d() scratch_d
#define out_b() scratch_b
#define out_p() scratch_p
#define out_px() ((GLvoid *)scratch_px)
#define out_ub() scratch_px
static void push_n(int n) { for (int i = 0; i < n; i++) glPushMatrix(); }
static void draw_something(void)
{
    glClearColor(0.2, 0.3, 0.4, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.5, 0.0);
    glVertex3f(-0.8, -0.8, 0.3);
    glVertex3f(0.8, -0.6, -0.2);
    glVertex3f(0.0, 0.9, 0.0);
    glEnd();
}
static GLubyte buffer[16 * 16 * 4];
static OSMesaContext ctx;
static void begin_case(int depth, int stencil)
{
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        printf("no context\n");
        return;
    }
}
static void end_case(void)
{
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
}
"#;

/// Rust call text as C: `fv(&[1.0, 2.0])` becomes `fv(1.0, 2.0)`.
fn as_c(rust: &str) -> String {
    rust.chars().filter(|c| !matches!(c, '&' | '[' | ']')).collect()
}

// ---- the table --------------------------------------------------------------

#[derive(Clone, Copy, Debug)]
enum Flag {
    /// The call is made between glBegin(GL_POINTS) and glEnd.
    Inside,
    /// A double-buffered context (Mesa's OSMesa has none: not compared).
    Double,
    /// No depth buffer.
    NoDepth,
    /// No stencil buffer.
    NoStencil,
    /// Not run on Mesa, for the reason given (null pointers crash it).
    SoftglOnly(&'static str),
    /// Mesa raises this code instead (departing from the specification, or
    /// choosing otherwise where it is silent), for the reason given.
    MesaGives(GLenum, &'static str),
}

struct Case {
    line: u32,
    setup: Vec<(&'static str, fn())>,
    call: (&'static str, fn()),
    expect: GLenum,
    flags: Vec<Flag>,
}

impl Case {
    fn has(&self, f: impl Fn(&Flag) -> bool) -> bool {
        self.flags.iter().any(f)
    }
    fn inside(&self) -> bool {
        self.has(|f| matches!(f, Flag::Inside))
    }
    fn double(&self) -> bool {
        self.has(|f| matches!(f, Flag::Double))
    }
    fn depth(&self) -> bool {
        !self.has(|f| matches!(f, Flag::NoDepth))
    }
    fn stencil(&self) -> bool {
        !self.has(|f| matches!(f, Flag::NoStencil))
    }
    fn on_mesa(&self) -> bool {
        !self.double() && !self.has(|f| matches!(f, Flag::SoftglOnly(_)))
    }
    fn mesa_expect(&self) -> GLenum {
        self.flags
            .iter()
            .find_map(|f| match f {
                Flag::MesaGives(code, _) => Some(*code),
                _ => None,
            })
            .unwrap_or(self.expect)
    }
    fn describe(&self) -> String {
        let setup: Vec<&str> = self.setup.iter().map(|s| s.0).collect();
        let inside = if self.inside() { " (inside glBegin/glEnd)" } else { "" };
        format!("line {}: [{}] {}{inside}", self.line, setup.join("; "), self.call.0)
    }
}

/// `case!(EXPECTED, [set-up calls], call, flags...)`.
macro_rules! case {
    ($expect:expr, [$($setup:expr),* $(,)?], $call:expr $(, $flag:expr)* $(,)?) => {
        Case {
            line: line!(),
            setup: vec![$((
                stringify!($setup),
                (|| {
                    #[allow(unused_unsafe)]
                    // SAFETY: the arguments are the test's own valid arrays
                    // or null, which softgl checks.
                    unsafe { $setup; }
                }) as fn(),
            )),*],
            call: (
                stringify!($call),
                (|| {
                    #[allow(unused_unsafe)]
                    // SAFETY: as above.
                    unsafe { $call; }
                }) as fn(),
            ),
            expect: $expect,
            flags: vec![$($flag),*],
        }
    };
}

/// Calls that are illegal between glBegin and glEnd, with valid arguments:
/// each must raise GL_INVALID_OPERATION there and change nothing.
macro_rules! inside {
    ($($call:expr),* $(,)?) => {
        vec![$(case!(GL_INVALID_OPERATION, [draw_something()], $call, Flag::Inside)),*]
    };
}

/// `glFoo*v(NULL)`: GL_INVALID_VALUE in softgl (Mesa dereferences it).
macro_rules! null_arrays {
    ($($call:expr),* $(,)?) => {
        vec![$(case!(GL_INVALID_VALUE, [], $call, Flag::SoftglOnly(NULL_CRASHES_MESA))),*]
    };
}

const NULL_CRASHES_MESA: &str =
    "a null array: Mesa reads or writes through it (a crash); softgl raises GL_INVALID_VALUE";
const MESA_IGNORES_NULL: &str =
    "a null array: Mesa returns without an error (softgl raises GL_INVALID_VALUE, as for every null array)";
const MESA_SCALAR_FORMS: &str =
    "glLightf/glMaterialf with a vector parameter: the spec says GL_INVALID_ENUM; Mesa accepts the first component";
const MESA_SCALAR_POINT_PARAMETER: &str = "glPointParameterf(GL_POINT_DISTANCE_ATTENUATION): the spec names only the three sizes for the scalar forms, softgl raises GL_INVALID_ENUM; Mesa sets the coefficients to (param, 0, 0)";
const MESA_MASKS_UNITS: &str = "a name that is no texture unit: the spec lists no error, softgl raises GL_INVALID_ENUM as glActiveTexture does; Mesa masks the unit number with & 7";
const MESA_NAN: &str = "NaN: the spec's range checks (size <= 0, outside [0, 128], ...) do not say what NaN is; Mesa's comparisons let it through and store NaN, softgl refuses it with the range's GL_INVALID_VALUE";
const MESA_DUAL_SOURCE: &str = "GL_SRC1_ALPHA is a factor of dual-source blending (GL 3.3), no GL 1.x factor: softgl raises GL_INVALID_ENUM; Mesa accepts it (ARB_blend_func_extended)";
const MESA_FOG_SCALAR_COLOR: &str =
    "glFogf/glFogi with GL_FOG_COLOR: the spec says GL_INVALID_ENUM; Mesa takes the value as the red component";
const MESA_OSMESA_STORE: &str = "Mesa 22's gallium OSMesa prints a message and raises no GL error; softgl raises what the original OSMesa did (GL_INVALID_ENUM, GL_INVALID_VALUE)";
const MESA_NO_BACK_CHECK: &str =
    "a single-buffered context has no back buffer: the spec says GL_INVALID_OPERATION; Mesa accepts it";

fn cases() -> Vec<Case> {
    use Flag::*;
    let mut v = vec![
        // ---- glBegin / glEnd ----
        case!(GL_INVALID_ENUM, [], glBegin(0x0010)),
        case!(GL_INVALID_ENUM, [], glBegin(0x1234)),
        case!(GL_INVALID_ENUM, [], glBegin(0xFFFFFFFF)),
        case!(GL_INVALID_OPERATION, [draw_something()], glEnd()),
        case!(GL_INVALID_OPERATION, [draw_something()], glBegin(GL_TRIANGLES), Inside),
        case!(GL_INVALID_OPERATION, [draw_something()], glBegin(0x1234), Inside),
        // ---- glMultiTexCoord: units outside the implementation's range ----
        case!(
            GL_INVALID_ENUM,
            [],
            glMultiTexCoord2f(GL_TEXTURE0 - 1, 0.5, 0.5),
            MesaGives(GL_NO_ERROR, MESA_MASKS_UNITS)
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glMultiTexCoord4fv(0x1234, fv(&[1.0, 2.0, 3.0, 4.0])),
            MesaGives(GL_NO_ERROR, MESA_MASKS_UNITS)
        ),
        // ---- matrices ----
        case!(GL_INVALID_ENUM, [], glMatrixMode(GL_COLOR)),
        case!(GL_INVALID_ENUM, [], glMatrixMode(0x1234)),
        case!(GL_STACK_OVERFLOW, [push_n(31)], glPushMatrix()),
        case!(
            GL_STACK_OVERFLOW,
            [glMatrixMode(GL_PROJECTION), push_n(31)],
            glPushMatrix()
        ),
        case!(GL_STACK_OVERFLOW, [glMatrixMode(GL_TEXTURE), push_n(9)], glPushMatrix()),
        case!(GL_STACK_UNDERFLOW, [glTranslatef(1.0, 2.0, 3.0)], glPopMatrix()),
        case!(GL_STACK_UNDERFLOW, [glMatrixMode(GL_PROJECTION)], glPopMatrix()),
        case!(GL_STACK_UNDERFLOW, [glMatrixMode(GL_TEXTURE)], glPopMatrix()),
        case!(
            GL_STACK_UNDERFLOW,
            [push_n(3), glPopMatrix(), glPopMatrix(), glPopMatrix()],
            glPopMatrix()
        ),
        case!(GL_INVALID_VALUE, [], glOrtho(1.0, 1.0, -1.0, 1.0, -1.0, 1.0)),
        case!(GL_INVALID_VALUE, [], glOrtho(-1.0, 1.0, 2.0, 2.0, -1.0, 1.0)),
        case!(GL_INVALID_VALUE, [], glOrtho(-1.0, 1.0, -1.0, 1.0, 3.0, 3.0)),
        case!(GL_INVALID_VALUE, [], glFrustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0)),
        case!(GL_INVALID_VALUE, [], glFrustum(-1.0, 1.0, -1.0, 1.0, -1.0, 10.0)),
        case!(GL_INVALID_VALUE, [], glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 0.0)),
        case!(GL_INVALID_VALUE, [], glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, -5.0)),
        case!(GL_INVALID_VALUE, [], glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 2.0)),
        case!(GL_INVALID_VALUE, [], glFrustum(1.0, 1.0, -1.0, 1.0, 1.0, 10.0)),
        case!(GL_INVALID_VALUE, [], glFrustum(-1.0, 1.0, 1.0, 1.0, 1.0, 10.0)),
        case!(GL_INVALID_VALUE, [], gluOrtho2D(0.0, 0.0, -1.0, 1.0)),
        case!(GL_INVALID_VALUE, [], gluOrtho2D(-1.0, 1.0, 5.0, 5.0)),
        // ---- enables ----
        case!(GL_INVALID_ENUM, [], glEnable(0x1234)),
        case!(GL_INVALID_ENUM, [], glEnable(GL_LIGHT0 + 8)),
        case!(GL_INVALID_ENUM, [], glDisable(0x1234)),
        case!(GL_INVALID_ENUM, [], glEnable(GL_FRONT)),
        case!(GL_INVALID_ENUM, [], glEnable(GL_CLIP_PLANE0 + 8)),
        case!(GL_INVALID_ENUM, [], glIsEnabled(GL_CLIP_PLANE0 + 8)),
        // ---- user clip planes ----
        case!(
            GL_INVALID_ENUM,
            [],
            glClipPlane(GL_CLIP_PLANE0 + 8, dv(&[1.0, 0.0, 0.0, 0.0]))
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glClipPlane(GL_CLIP_PLANE0 - 1, dv(&[1.0, 0.0, 0.0, 0.0]))
        ),
        case!(GL_INVALID_ENUM, [], glClipPlane(0x1234, dv(&[1.0, 0.0, 0.0, 0.0]))),
        case!(GL_INVALID_ENUM, [], glGetClipPlane(GL_CLIP_PLANE0 + 8, out_d())),
        case!(GL_INVALID_ENUM, [], glGetClipPlane(GL_LIGHT0, out_d())),
        // ---- viewport, scissor, depth ----
        case!(GL_INVALID_VALUE, [], glViewport(0, 0, -1, 10)),
        case!(GL_INVALID_VALUE, [], glViewport(0, 0, 10, -1)),
        case!(GL_INVALID_VALUE, [], glViewport(3, 4, -2147483647, -5)),
        case!(GL_INVALID_VALUE, [], glScissor(0, 0, -1, 10)),
        case!(GL_INVALID_VALUE, [], glScissor(0, 0, 10, -1)),
        case!(GL_INVALID_ENUM, [], glDepthFunc(GL_NEVER - 1)),
        case!(GL_INVALID_ENUM, [], glDepthFunc(GL_ALWAYS + 1)),
        // ---- alpha test, blending, fog ----
        case!(GL_INVALID_ENUM, [], glAlphaFunc(0x1234, 0.5)),
        case!(GL_INVALID_ENUM, [], glAlphaFunc(GL_NEVER - 1, 0.5)),
        case!(GL_INVALID_ENUM, [], glBlendFunc(GL_SRC_ALPHA, 0x1234)),
        case!(GL_INVALID_ENUM, [], glBlendFunc(GL_LESS, GL_ONE)),
        case!(
            GL_INVALID_ENUM,
            [],
            glBlendFunc(0x8589, GL_ONE),
            MesaGives(GL_NO_ERROR, MESA_DUAL_SOURCE)
        ),
        case!(GL_INVALID_ENUM, [], glBlendEquation(0x0104)),
        case!(GL_INVALID_ENUM, [], glBlendEquation(GL_LOGIC_OP)),
        case!(GL_INVALID_VALUE, [], glFogf(GL_FOG_DENSITY, -1.0)),
        case!(GL_INVALID_VALUE, [], glFogi(GL_FOG_DENSITY, -2)),
        case!(GL_INVALID_VALUE, [], glFogfv(GL_FOG_DENSITY, fv(&[-0.5]))),
        case!(GL_INVALID_VALUE, [], glFogiv(GL_FOG_DENSITY, iv(&[-1]))),
        case!(
            GL_INVALID_VALUE,
            [],
            glFogf(GL_FOG_DENSITY, NAN_F),
            MesaGives(GL_NO_ERROR, MESA_NAN)
        ),
        // ---- stencil, logic op ----
        case!(GL_INVALID_ENUM, [], glStencilFunc(GL_NEVER - 1, 0, 0xff)),
        case!(GL_INVALID_ENUM, [], glStencilFunc(GL_KEEP, 1, 0xff)),
        case!(GL_INVALID_ENUM, [], glStencilOp(GL_KEEP, GL_KEEP, GL_LESS)),
        case!(GL_INVALID_ENUM, [], glStencilOp(0x1234, GL_KEEP, GL_KEEP)),
        case!(GL_INVALID_ENUM, [], glStencilOp(GL_KEEP, GL_ALWAYS, GL_KEEP)),
        case!(GL_INVALID_ENUM, [], glLogicOp(GL_SET + 1)),
        case!(GL_INVALID_ENUM, [], glLogicOp(GL_CLEAR - 1)),
        case!(GL_INVALID_ENUM, [], glFogi(GL_FOG_MODE, 0x0201)),
        case!(GL_INVALID_ENUM, [], glFogf(GL_FOG_MODE, 0.0)),
        case!(GL_INVALID_ENUM, [], glFogfv(GL_FOG_MODE, fv(&[100.0]))),
        case!(GL_INVALID_ENUM, [], glFogiv(GL_FOG_MODE, iv(&[0x1234]))),
        case!(GL_INVALID_ENUM, [], glFogf(0x1234, 1.0)),
        case!(GL_INVALID_ENUM, [], glFogiv(0x1234, iv(&[1]))),
        case!(
            GL_INVALID_ENUM,
            [],
            glFogf(GL_FOG_COLOR, 1.0),
            MesaGives(GL_NO_ERROR, MESA_FOG_SCALAR_COLOR)
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glFogi(GL_FOG_COLOR, 1),
            MesaGives(GL_NO_ERROR, MESA_FOG_SCALAR_COLOR)
        ),
        // ---- textures ----
        case!(GL_INVALID_ENUM, [], glBindTexture(0x1234, 1)),
        case!(GL_INVALID_VALUE, [], glGenTextures(-1, null_mut())),
        case!(GL_INVALID_VALUE, [], glDeleteTextures(-1, null())),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, 0x2703)
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, 0x2601)
        ),
        case!(GL_INVALID_ENUM, [], glTexParameterf(GL_TEXTURE_2D, 0x1234, 1.0)),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexParameteri(0x1234, GL_TEXTURE_MIN_FILTER, 0x2601)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage2D(GL_TEXTURE_2D, -1, 0x1908, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage2D(GL_TEXTURE_2D, 0, 0x1908, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage2D(GL_TEXTURE_2D, 0, 5, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexImage2D(GL_TEXTURE_2D, 0, 0x1908, 1, 1, 0, GL_RGBA, 0x1234, null())
        ),
        case!(
            GL_INVALID_OPERATION,
            [],
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                0x1908,
                1,
                1,
                0,
                GL_RGBA,
                GL_UNSIGNED_SHORT_5_6_5,
                null()
            )
        ),
        case!(
            GL_INVALID_OPERATION,
            [],
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0x2601)
        ),
        case!(GL_INVALID_ENUM, [], glTexEnvf(GL_TEXTURE_ENV, 0x1234, 1.0)),
        case!(GL_INVALID_ENUM, [], glBindTexture(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 1)),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexImage1D(GL_TEXTURE_2D, 0, 0x1908, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage1D(GL_TEXTURE_1D, 0, 0x1908, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage3D(GL_TEXTURE_3D, 0, 0x1908, 1, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage3D(GL_TEXTURE_3D, 12, 0x1908, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage3D(
                GL_TEXTURE_3D,
                0,
                0x1908,
                4096,
                1,
                1,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                null()
            )
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glTexImage2D(
                GL_TEXTURE_CUBE_MAP_POSITIVE_X,
                0,
                0x1908,
                2,
                1,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                null()
            )
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexImage2D(
                GL_TEXTURE_CUBE_MAP,
                0,
                0x1908,
                1,
                1,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                null()
            )
        ),
        case!(
            GL_INVALID_OPERATION,
            [],
            glTexSubImage1D(GL_TEXTURE_1D, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_OPERATION,
            [],
            glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, null())
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 1, 1, 0)
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 1, 1, 0)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 1, 1, 2)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, -1, 0)
        ),
        case!(GL_INVALID_ENUM, [], glCopyTexSubImage1D(GL_TEXTURE_2D, 0, 0, 0, 0, 1)),
        case!(
            GL_INVALID_OPERATION,
            [],
            glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1)
        ),
        case!(
            GL_INVALID_OPERATION,
            [],
            glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1)
        ),
        case!(GL_INVALID_ENUM, [], glTexParameteri(GL_TEXTURE_3D, 0x884C, 0x0203)),
        case!(
            GL_INVALID_ENUM,
            [],
            glTexParameteri(GL_TEXTURE_CUBE_MAP, 0x884B, 0x1907)
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, null_mut())
        ),
        // ---- clear ----
        case!(GL_INVALID_VALUE, [draw_something()], glClear(0x0001)),
        case!(
            GL_INVALID_VALUE,
            [draw_something()],
            glClear(GL_COLOR_BUFFER_BIT | 0x80000000)
        ),
        case!(GL_INVALID_VALUE, [draw_something()], glClear(0xFFFFFFFF)),
        // ---- accumulation (these contexts have no accumulation buffer) ----
        case!(GL_INVALID_OPERATION, [draw_something()], glAccum(GL_RETURN, 1.0)),
        case!(GL_INVALID_OPERATION, [draw_something()], glAccum(GL_LOAD, 1.0)),
        case!(GL_INVALID_ENUM, [draw_something()], glAccum(0x1234, 1.0)),
        case!(GL_INVALID_ENUM, [], glAccum(GL_ACCUM_BUFFER_BIT, 1.0)),
        case!(GL_INVALID_OPERATION, [], glAccum(GL_ADD, 0.5), Inside),
        // ---- draw and read buffers ----
        case!(GL_INVALID_ENUM, [], glDrawBuffer(0x1234)),
        case!(GL_INVALID_ENUM, [], glDrawBuffer(GL_TEXTURE_2D)),
        case!(
            GL_INVALID_OPERATION,
            [],
            glDrawBuffer(GL_BACK),
            MesaGives(GL_NO_ERROR, MESA_NO_BACK_CHECK)
        ),
        case!(
            GL_INVALID_OPERATION,
            [],
            glDrawBuffer(GL_BACK_LEFT),
            MesaGives(GL_NO_ERROR, MESA_NO_BACK_CHECK)
        ),
        case!(GL_INVALID_OPERATION, [], glDrawBuffer(GL_RIGHT)),
        case!(GL_INVALID_OPERATION, [], glDrawBuffer(GL_FRONT_RIGHT)),
        case!(GL_INVALID_OPERATION, [], glDrawBuffer(GL_AUX0), Double),
        case!(GL_INVALID_OPERATION, [], glDrawBuffer(GL_BACK_RIGHT), Double),
        case!(GL_INVALID_ENUM, [], glReadBuffer(0x1234)),
        case!(
            GL_INVALID_ENUM,
            [],
            glReadBuffer(GL_NONE),
            MesaGives(
                GL_NO_ERROR,
                "GL 1.5 does not accept GL_NONE for glReadBuffer; Mesa's 4.5 context does"
            )
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glReadBuffer(GL_FRONT_AND_BACK),
            MesaGives(
                GL_NO_ERROR,
                "GL 1.5 does not accept GL_FRONT_AND_BACK for glReadBuffer; Mesa does"
            )
        ),
        case!(
            GL_INVALID_OPERATION,
            [],
            glReadBuffer(GL_BACK),
            MesaGives(GL_NO_ERROR, MESA_NO_BACK_CHECK)
        ),
        case!(GL_INVALID_OPERATION, [], glReadBuffer(GL_AUX1)),
        case!(GL_INVALID_OPERATION, [], glReadBuffer(GL_RIGHT)),
        // ---- rasterization state ----
        case!(GL_INVALID_ENUM, [], glShadeModel(0x1234)),
        case!(GL_INVALID_ENUM, [], glShadeModel(GL_FILL)),
        case!(GL_INVALID_ENUM, [], glFrontFace(0x1234)),
        case!(GL_INVALID_ENUM, [], glFrontFace(GL_FRONT)),
        case!(GL_INVALID_ENUM, [], glCullFace(GL_CCW)),
        case!(GL_INVALID_ENUM, [], glCullFace(0x1234)),
        case!(GL_INVALID_ENUM, [], glPolygonMode(GL_FRONT, 0x1234)),
        case!(GL_INVALID_ENUM, [], glPolygonMode(0x1234, GL_LINE)),
        case!(GL_INVALID_ENUM, [], glPolygonMode(GL_CCW, GL_POINT)),
        case!(GL_INVALID_VALUE, [], glPointSize(0.0)),
        case!(GL_INVALID_VALUE, [], glPointSize(-1.0)),
        case!(
            GL_INVALID_VALUE,
            [],
            glPointSize(NAN_F),
            MesaGives(GL_NO_ERROR, MESA_NAN)
        ),
        case!(GL_INVALID_VALUE, [], glPointSize(-INF_F)),
        case!(GL_INVALID_VALUE, [], glPointParameterf(GL_POINT_SIZE_MIN, -1.0)),
        case!(GL_INVALID_VALUE, [], glPointParameterfARB(GL_POINT_SIZE_MAX, -0.5)),
        case!(GL_INVALID_VALUE, [], glPointParameteri(GL_POINT_SIZE_MIN, -3)),
        case!(
            GL_INVALID_VALUE,
            [],
            glPointParameterfv(GL_POINT_FADE_THRESHOLD_SIZE, fv(&[-2.0]))
        ),
        case!(GL_INVALID_VALUE, [], glPointParameteriv(GL_POINT_SIZE_MAX, iv(&[-1]))),
        case!(GL_INVALID_ENUM, [], glPointParameterf(GL_POINT_SIZE, 1.0)),
        case!(GL_INVALID_ENUM, [], glPointParameterfvEXT(0x1234, fv(&[1.0, 0.0, 0.0]))),
        case!(GL_INVALID_ENUM, [], glPointParameteriv(GL_LINE_WIDTH, iv(&[1]))),
        case!(
            GL_INVALID_ENUM,
            [],
            glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2.0),
            MesaGives(GL_NO_ERROR, MESA_SCALAR_POINT_PARAMETER)
        ),
        case!(GL_INVALID_VALUE, [], glLineWidth(0.0)),
        case!(GL_INVALID_VALUE, [], glLineWidth(-3.0)),
        case!(
            GL_INVALID_VALUE,
            [],
            glLineWidth(NAN_F),
            MesaGives(GL_NO_ERROR, MESA_NAN)
        ),
        // ---- hints and pixel storage ----
        case!(GL_INVALID_ENUM, [], glHint(0x1234, GL_NICEST)),
        case!(GL_INVALID_ENUM, [], glHint(GL_PERSPECTIVE_CORRECTION_HINT, 0x1234)),
        case!(GL_INVALID_ENUM, [], glHint(GL_FOG_HINT, GL_FRONT)),
        case!(GL_INVALID_ENUM, [], glPixelStorei(0x1234, 1)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_PACK_ALIGNMENT, 3)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_UNPACK_ALIGNMENT, 0)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_PACK_ALIGNMENT, 16)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_PACK_ROW_LENGTH, -1)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_PACK_SKIP_ROWS, -1)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_PACK_SKIP_PIXELS, -1)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_UNPACK_ROW_LENGTH, -1)),
        case!(GL_INVALID_VALUE, [], glPixelStorei(GL_UNPACK_SKIP_ROWS, -7)),
        case!(GL_INVALID_ENUM, [], glPixelStoref(0x1234, 1.0)),
        case!(GL_INVALID_VALUE, [], glPixelStoref(GL_PACK_ALIGNMENT, 3.0)),
        case!(GL_INVALID_VALUE, [], glPixelStoref(GL_PACK_ROW_LENGTH, -1.0)),
        // ---- lights ----
        case!(GL_INVALID_ENUM, [], glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0)),
        case!(GL_INVALID_ENUM, [], glLightf(GL_LIGHT0 - 1, GL_SPOT_EXPONENT, 1.0)),
        case!(GL_INVALID_ENUM, [], glLightf(GL_LIGHT0, 0x1234, 1.0)),
        case!(
            GL_INVALID_ENUM,
            [],
            glLightf(GL_LIGHT0, GL_AMBIENT, 1.0),
            MesaGives(GL_NO_ERROR, MESA_SCALAR_FORMS)
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glLightf(GL_LIGHT1, GL_POSITION, 1.0),
            MesaGives(GL_NO_ERROR, MESA_SCALAR_FORMS)
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glLighti(GL_LIGHT2, GL_SPOT_DIRECTION, 1),
            MesaGives(GL_NO_ERROR, MESA_SCALAR_FORMS)
        ),
        case!(GL_INVALID_VALUE, [], glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0)),
        case!(GL_INVALID_VALUE, [], glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5)),
        case!(
            GL_INVALID_VALUE,
            [],
            glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, NAN_F),
            MesaGives(GL_NO_ERROR, MESA_NAN)
        ),
        case!(GL_INVALID_VALUE, [], glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.5)),
        case!(GL_INVALID_VALUE, [], glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0)),
        case!(GL_INVALID_VALUE, [], glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 179.0)),
        case!(
            GL_INVALID_VALUE,
            [],
            glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, NAN_F),
            MesaGives(GL_NO_ERROR, MESA_NAN)
        ),
        case!(GL_INVALID_VALUE, [], glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 181)),
        case!(GL_INVALID_VALUE, [], glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.5)),
        case!(GL_INVALID_VALUE, [], glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0)),
        case!(
            GL_INVALID_VALUE,
            [],
            glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -1e-6)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, NAN_F),
            MesaGives(GL_NO_ERROR, MESA_NAN)
        ),
        case!(GL_INVALID_VALUE, [], glLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, fv(&[100.0]))),
        case!(GL_INVALID_VALUE, [], glLightiv(GL_LIGHT3, GL_SPOT_EXPONENT, iv(&[200]))),
        case!(
            GL_INVALID_ENUM,
            [],
            glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, fv(&[1.0, 1.0, 1.0, 1.0]))
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glLightfv(GL_LIGHT0, 0x1234, fv(&[1.0, 1.0, 1.0, 1.0]))
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glLightiv(GL_LIGHT0, GL_SHININESS, iv(&[1, 1, 1, 1]))
        ),
        case!(GL_INVALID_ENUM, [], glLightModelf(0x1234, 1.0)),
        case!(
            GL_INVALID_ENUM,
            [],
            glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1.0),
            MesaGives(
                GL_NO_ERROR,
                "glLightModelf with the vector GL_LIGHT_MODEL_AMBIENT: the spec says GL_INVALID_ENUM; Mesa accepts it"
            )
        ),
        case!(GL_INVALID_ENUM, [], glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, 0x1234)),
        case!(GL_INVALID_ENUM, [], glLightModelfv(0x1234, fv(&[1.0, 1.0, 1.0, 1.0]))),
        case!(
            GL_INVALID_ENUM,
            [],
            glLightModeliv(GL_LIGHT_MODEL_COLOR_CONTROL, iv(&[0x0404]))
        ),
        // ---- materials ----
        case!(GL_INVALID_ENUM, [], glMaterialf(0x1234, GL_SHININESS, 10.0)),
        case!(GL_INVALID_ENUM, [], glMaterialf(GL_FRONT, 0x1234, 10.0)),
        case!(
            GL_INVALID_ENUM,
            [],
            glMaterialf(GL_FRONT, GL_DIFFUSE, 1.0),
            MesaGives(GL_NO_ERROR, MESA_SCALAR_FORMS)
        ),
        case!(GL_INVALID_VALUE, [], glMaterialf(GL_FRONT, GL_SHININESS, -1.0)),
        case!(
            GL_INVALID_VALUE,
            [],
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128.5)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glMaterialf(GL_BACK, GL_SHININESS, NAN_F),
            MesaGives(GL_NO_ERROR, MESA_NAN)
        ),
        case!(GL_INVALID_VALUE, [], glMateriali(GL_BACK, GL_SHININESS, 129)),
        case!(GL_INVALID_VALUE, [], glMaterialfv(GL_FRONT, GL_SHININESS, fv(&[200.0]))),
        case!(GL_INVALID_VALUE, [], glMaterialiv(GL_FRONT, GL_SHININESS, iv(&[-3]))),
        case!(
            GL_INVALID_ENUM,
            [],
            glMaterialfv(GL_FRONT, GL_POSITION, fv(&[1.0, 1.0, 1.0, 1.0]))
        ),
        case!(
            GL_INVALID_ENUM,
            [],
            glMaterialfv(GL_CCW, GL_AMBIENT, fv(&[1.0, 1.0, 1.0, 1.0]))
        ),
        case!(GL_INVALID_ENUM, [], glMaterialiv(GL_FRONT, 0x1234, iv(&[1, 1, 1, 1]))),
        case!(GL_INVALID_ENUM, [], glColorMaterial(0x1234, GL_DIFFUSE)),
        case!(GL_INVALID_ENUM, [], glColorMaterial(GL_FRONT, GL_SHININESS)),
        case!(GL_INVALID_ENUM, [], glColorMaterial(GL_FRONT, 0x1234)),
        // Errors inside glBegin/glEnd from a call that is legal there.
        case!(GL_INVALID_VALUE, [], glMaterialf(GL_FRONT, GL_SHININESS, 300.0), Inside),
        case!(
            GL_INVALID_ENUM,
            [],
            glMaterialfv(GL_FRONT, 0x1234, fv(&[1.0, 1.0, 1.0, 1.0])),
            Inside
        ),
        // ---- light and material queries ----
        case!(GL_INVALID_ENUM, [], glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, out_f())),
        case!(GL_INVALID_ENUM, [], glGetLightfv(GL_LIGHT0, 0x1234, out_f())),
        case!(GL_INVALID_ENUM, [], glGetLightiv(GL_LIGHT0, GL_SHININESS, out_i())),
        case!(
            GL_INVALID_ENUM,
            [],
            glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, out_f())
        ),
        case!(GL_INVALID_ENUM, [], glGetMaterialfv(GL_FRONT, GL_POSITION, out_f())),
        case!(GL_INVALID_ENUM, [], glGetMaterialiv(0x1234, GL_SHININESS, out_i())),
        // ---- state queries ----
        case!(GL_INVALID_ENUM, [], glGetBooleanv(0x1234, out_b())),
        case!(GL_INVALID_ENUM, [], glGetIntegerv(0x1234, out_i())),
        case!(GL_INVALID_ENUM, [], glGetFloatv(0x1234, out_f())),
        case!(GL_INVALID_ENUM, [], glGetDoublev(0x1234, out_d())),
        case!(GL_INVALID_ENUM, [], glGetIntegerv(1, out_i())),
        case!(GL_INVALID_ENUM, [], glGetPointerv(0x1234, out_p())),
        case!(GL_INVALID_ENUM, [], glIsEnabled(0x1234)),
        case!(GL_INVALID_ENUM, [], glIsEnabled(GL_LIGHT0 + 8)),
        case!(GL_INVALID_ENUM, [], glGetString(0x1234)),
        case!(GL_INVALID_ENUM, [], glGetString(GL_EXTENSIONS + 1)),
        case!(GL_INVALID_OPERATION, [draw_something()], glGetError(), Inside),
        // ---- reading pixels ----
        case!(
            GL_INVALID_VALUE,
            [draw_something()],
            glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out_px())
        ),
        case!(
            GL_INVALID_VALUE,
            [draw_something()],
            glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, out_px())
        ),
        case!(
            GL_INVALID_ENUM,
            [draw_something()],
            glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, out_px())
        ),
        case!(
            GL_INVALID_ENUM,
            [draw_something()],
            glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, out_px())
        ),
        case!(
            GL_INVALID_ENUM,
            [draw_something()],
            glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, out_px())
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, out_px()),
            NoDepth
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out_px()),
            NoStencil
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out_px())
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, out_px())
        ),
        // ---- drawing and copying pixels, pixel transfer ----
        case!(
            GL_INVALID_VALUE,
            [draw_something()],
            glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out_px())
        ),
        case!(
            GL_INVALID_ENUM,
            [draw_something()],
            glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, out_px())
        ),
        case!(
            GL_INVALID_ENUM,
            [draw_something()],
            glDrawPixels(1, 1, GL_RGBA, 0x1234, out_px())
        ),
        case!(
            GL_INVALID_ENUM,
            [draw_something()],
            glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, out_px())
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, out_px())
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glDrawPixels(1, 1, GL_BGR, GL_UNSIGNED_BYTE_3_3_2, out_px())
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, out_px()),
            NoDepth
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out_px()),
            NoStencil
        ),
        case!(
            GL_INVALID_VALUE,
            [draw_something()],
            glCopyPixels(0, 0, -1, 1, GL_COLOR)
        ),
        case!(GL_INVALID_ENUM, [draw_something()], glCopyPixels(0, 0, 1, 1, GL_RGBA)),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            glCopyPixels(0, 0, 1, 1, GL_DEPTH),
            NoDepth
        ),
        case!(GL_INVALID_ENUM, [], glPixelTransferf(0x1234, 1.0)),
        case!(GL_INVALID_ENUM, [], glPixelTransferi(GL_ZOOM_X, 1)),
        case!(GL_INVALID_ENUM, [], glPixelMapfv(0x1234, 1, fv(&[0.5]))),
        case!(GL_INVALID_VALUE, [], glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, fv(&[0.5]))),
        case!(
            GL_INVALID_VALUE,
            [],
            glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, fv(&[0.5, 0.5, 0.5]))
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, fv(&[0.5, 0.5, 0.5]))
        ),
        case!(GL_INVALID_ENUM, [], glGetPixelMapfv(0x1234, out_f())),
        case!(
            GL_INVALID_VALUE,
            [draw_something()],
            glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, null_mut()),
            MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [draw_something()],
            glReadPixels(0, 0, INT_MAX, INT_MAX, GL_RGBA, GL_FLOAT, out_px()),
            SoftglOnly(
                "a layout larger than the address space: Mesa writes where its rows would be, far outside any buffer"
            )
        ),
        case!(
            GL_INVALID_VALUE,
            [
                draw_something(),
                glPixelStorei(GL_PACK_ROW_LENGTH, INT_MAX),
                glPixelStorei(GL_PACK_SKIP_ROWS, INT_MAX)
            ],
            glReadPixels(0, 0, 2, 2, GL_RGBA, GL_FLOAT, out_px()),
            SoftglOnly(
                "a layout larger than the address space: Mesa writes where its rows would be, far outside any buffer"
            )
        ),
        // ---- flush ----
        case!(GL_INVALID_OPERATION, [draw_something()], glFlush(), Inside),
        case!(GL_INVALID_OPERATION, [draw_something()], glFinish(), Inside),
        // ---- GLU calls that reach the GL ----
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0),
            Inside
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            gluPerspective(60.0, 1.0, 1.0, 10.0),
            Inside
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            gluOrtho2D(0.0, 1.0, 0.0, 1.0),
            Inside
        ),
        case!(
            GL_INVALID_OPERATION,
            [draw_something()],
            gluPickMatrix(8.0, 8.0, 2.0, 2.0, ivm(&[0, 0, 16, 16])),
            Inside
        ),
        // ---- OSMesa ----
        case!(
            GL_INVALID_ENUM,
            [],
            OSMesaPixelStore(0x1234, 1),
            MesaGives(GL_NO_ERROR, MESA_OSMESA_STORE)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            OSMesaPixelStore(OSMESA_ROW_LENGTH, -1),
            MesaGives(GL_NO_ERROR, MESA_OSMESA_STORE)
        ),
    ];

    // Every implemented command that is illegal between glBegin and glEnd.
    v.extend(inside![
        glEnable(GL_LIGHTING),
        glDisable(GL_DEPTH_TEST),
        glEnable(0x1234),
        glIsEnabled(GL_LIGHTING),
        glMatrixMode(GL_PROJECTION),
        glLoadIdentity(),
        glLoadMatrixf(fv(&[
            2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glLoadMatrixd(dv(&[
            2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glLoadTransposeMatrixf(fv(&[
            1.0, 0.0, 0.0, 3.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glLoadTransposeMatrixd(dv(&[
            1.0, 0.0, 0.0, 3.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glMultMatrixf(fv(&[
            2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glMultMatrixd(dv(&[
            2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glMultTransposeMatrixf(fv(&[
            1.0, 0.0, 0.0, 3.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glMultTransposeMatrixd(dv(&[
            1.0, 0.0, 0.0, 3.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ])),
        glPushMatrix(),
        glPopMatrix(),
        glTranslatef(1.0, 2.0, 3.0),
        glTranslated(1.0, 2.0, 3.0),
        glRotatef(30.0, 0.0, 0.0, 1.0),
        glRotated(30.0, 1.0, 1.0, 0.0),
        glScalef(2.0, 2.0, 2.0),
        glScaled(2.0, 3.0, 4.0),
        glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0),
        glViewport(1, 2, 3, 4),
        glDepthRange(0.25, 0.75),
        glScissor(1, 2, 3, 4),
        glDepthFunc(GL_GREATER),
        glDepthMask(GL_FALSE),
        glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE),
        glAlphaFunc(GL_GREATER, 0.5),
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA),
        glBlendEquation(GL_FUNC_SUBTRACT),
        glBlendColor(0.5, 0.5, 0.5, 0.5),
        glFogf(GL_FOG_DENSITY, 0.5),
        glFogi(GL_FOG_MODE, 0x2601),
        glFogfv(GL_FOG_COLOR, fv(&[0.5, 0.5, 0.5, 1.0])),
        glFogiv(GL_FOG_START, iv(&[2])),
        glClearColor(1.0, 1.0, 1.0, 1.0),
        glClearDepth(0.5),
        glClearStencil(3),
        glStencilFunc(GL_GEQUAL, 3, 0x0f),
        glStencilOp(GL_INCR, GL_DECR, GL_INVERT),
        glStencilMask(0x3c),
        glLogicOp(GL_XOR),
        glPolygonStipple(out_ub()),
        glGetPolygonStipple(out_ub()),
        glClearIndex(2.0),
        glClearAccum(0.5, 0.5, 0.5, 0.5),
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT),
        glClear(GL_ACCUM_BUFFER_BIT),
        glDrawBuffer(GL_FRONT_AND_BACK),
        glReadBuffer(GL_FRONT),
        glShadeModel(GL_FLAT),
        glFrontFace(GL_CW),
        glCullFace(GL_FRONT),
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE),
        glPointSize(4.0),
        glLineWidth(3.0),
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST),
        glPixelStorei(GL_PACK_ALIGNMENT, 1),
        glPixelStoref(GL_UNPACK_ALIGNMENT, 2.0),
        glRectf(-0.5, -0.5, 0.5, 0.5),
        glRecti(0, 0, 1, 1),
        glRects(0, 0, 1, 1),
        glRectd(0.0, 0.0, 1.0, 1.0),
        glRectdv(dv(&[-0.5, -0.5]), dv(&[0.5, 0.5])),
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0),
        glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 30),
        glLightfv(GL_LIGHT0, GL_DIFFUSE, fv(&[0.5, 0.5, 0.5, 1.0])),
        glLightiv(GL_LIGHT0, GL_POSITION, iv(&[1, 2, 3, 0])),
        glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0),
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, fv(&[1.0, 0.0, 0.0, 1.0])),
        glLightModeliv(GL_LIGHT_MODEL_COLOR_CONTROL, iv(&[0x81FA])),
        glColorMaterial(GL_FRONT, GL_EMISSION),
        glGetLightfv(GL_LIGHT0, GL_AMBIENT, out_f()),
        glGetLightiv(GL_LIGHT0, GL_AMBIENT, out_i()),
        glGetMaterialfv(GL_FRONT, GL_AMBIENT, out_f()),
        glGetMaterialiv(GL_FRONT, GL_AMBIENT, out_i()),
        glClipPlane(GL_CLIP_PLANE1, dv(&[0.0, 1.0, 0.0, 0.5])),
        glGetClipPlane(GL_CLIP_PLANE1, out_d()),
        glPolygonOffset(1.0, 1.0),
        glGetBooleanv(GL_LIGHTING, out_b()),
        glGetIntegerv(GL_VIEWPORT, out_i()),
        glGetFloatv(GL_MODELVIEW_MATRIX, out_f()),
        glGetDoublev(GL_PROJECTION_MATRIX, out_d()),
        glGetPointerv(GL_VERTEX_ARRAY_POINTER, out_p()),
        glGetString(GL_VERSION),
        glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, out_px()),
    ]);

    // Null arrays.
    v.extend(null_arrays![
        glPointParameterfv(GL_POINT_SIZE_MIN, null()),
        glVertex2sv(null()),
        glVertex2iv(null()),
        glVertex2fv(null()),
        glVertex2dv(null()),
        glVertex3sv(null()),
        glVertex3iv(null()),
        glVertex3fv(null()),
        glVertex3dv(null()),
        glVertex4sv(null()),
        glVertex4iv(null()),
        glVertex4fv(null()),
        glVertex4dv(null()),
        glColor3bv(null()),
        glColor3ubv(null()),
        glColor3sv(null()),
        glColor3usv(null()),
        glColor3iv(null()),
        glColor3uiv(null()),
        glColor3fv(null()),
        glColor3dv(null()),
        glColor4bv(null()),
        glColor4ubv(null()),
        glColor4sv(null()),
        glColor4usv(null()),
        glColor4iv(null()),
        glColor4uiv(null()),
        glColor4fv(null()),
        glColor4dv(null()),
        glNormal3bv(null()),
        glNormal3sv(null()),
        glNormal3iv(null()),
        glNormal3fv(null()),
        glNormal3dv(null()),
        glTexCoord1sv(null()),
        glTexCoord1iv(null()),
        glTexCoord1fv(null()),
        glTexCoord1dv(null()),
        glTexCoord2sv(null()),
        glTexCoord2iv(null()),
        glTexCoord2fv(null()),
        glTexCoord2dv(null()),
        glTexCoord3sv(null()),
        glTexCoord3iv(null()),
        glTexCoord3fv(null()),
        glTexCoord3dv(null()),
        glTexCoord4sv(null()),
        glTexCoord4iv(null()),
        glTexCoord4fv(null()),
        glTexCoord4dv(null()),
        glMultiTexCoord1sv(GL_TEXTURE0, null()),
        glMultiTexCoord1iv(GL_TEXTURE0, null()),
        glMultiTexCoord1fv(GL_TEXTURE0, null()),
        glMultiTexCoord1dv(GL_TEXTURE0, null()),
        glMultiTexCoord2sv(GL_TEXTURE0, null()),
        glMultiTexCoord2iv(GL_TEXTURE0, null()),
        glMultiTexCoord2fv(GL_TEXTURE0, null()),
        glMultiTexCoord2dv(GL_TEXTURE0, null()),
        glMultiTexCoord3sv(GL_TEXTURE0, null()),
        glMultiTexCoord3iv(GL_TEXTURE0, null()),
        glMultiTexCoord3fv(GL_TEXTURE0, null()),
        glMultiTexCoord3dv(GL_TEXTURE0, null()),
        glMultiTexCoord4sv(GL_TEXTURE0, null()),
        glMultiTexCoord4iv(GL_TEXTURE0, null()),
        glMultiTexCoord4fv(GL_TEXTURE0, null()),
        glMultiTexCoord4dv(GL_TEXTURE0, null()),
        glMultiTexCoord1svARB(GL_TEXTURE0, null()),
        glMultiTexCoord1ivARB(GL_TEXTURE0, null()),
        glMultiTexCoord1fvARB(GL_TEXTURE0, null()),
        glMultiTexCoord1dvARB(GL_TEXTURE0, null()),
        glMultiTexCoord2svARB(GL_TEXTURE0, null()),
        glMultiTexCoord2ivARB(GL_TEXTURE0, null()),
        glMultiTexCoord2fvARB(GL_TEXTURE0, null()),
        glMultiTexCoord2dvARB(GL_TEXTURE0, null()),
        glMultiTexCoord3svARB(GL_TEXTURE0, null()),
        glMultiTexCoord3ivARB(GL_TEXTURE0, null()),
        glMultiTexCoord3fvARB(GL_TEXTURE0, null()),
        glMultiTexCoord3dvARB(GL_TEXTURE0, null()),
        glMultiTexCoord4svARB(GL_TEXTURE0, null()),
        glMultiTexCoord4ivARB(GL_TEXTURE0, null()),
        glMultiTexCoord4fvARB(GL_TEXTURE0, null()),
        glMultiTexCoord4dvARB(GL_TEXTURE0, null()),
        glIndexsv(null()),
        glIndexiv(null()),
        glIndexfv(null()),
        glIndexdv(null()),
        glIndexubv(null()),
        glEdgeFlagv(null()),
        glRectsv(null(), null()),
        glRectiv(null(), iv(&[1, 1])),
        glRectfv(fv(&[0.0, 0.0]), null()),
        glRectdv(null(), null()),
        glLightfv(GL_LIGHT0, GL_AMBIENT, null()),
        glLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, null()),
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, null()),
        glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, null()),
        glFogfv(GL_FOG_COLOR, null()),
        glFogiv(GL_FOG_DENSITY, null()),
        glMaterialfv(GL_FRONT, GL_DIFFUSE, null()),
        glMaterialiv(GL_FRONT, GL_SHININESS, null()),
        glGetLightfv(GL_LIGHT0, GL_AMBIENT, null_mut()),
        glGetLightiv(GL_LIGHT0, GL_AMBIENT, null_mut()),
        glGetMaterialfv(GL_FRONT, GL_AMBIENT, null_mut()),
        glGetMaterialiv(GL_FRONT, GL_AMBIENT, null_mut()),
        glClipPlane(GL_CLIP_PLANE0, null()),
        glGetClipPlane(GL_CLIP_PLANE0, null_mut()),
        glGetBooleanv(GL_LIGHTING, null_mut()),
        glGetIntegerv(GL_VIEWPORT, null_mut()),
        glGetFloatv(GL_MODELVIEW_MATRIX, null_mut()),
        glGetDoublev(GL_PROJECTION_MATRIX, null_mut()),
    ]);
    // Null arrays Mesa ignores without an error.
    v.extend(vec![
        case!(
            GL_INVALID_VALUE,
            [],
            glLoadMatrixf(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glLoadMatrixd(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glLoadTransposeMatrixf(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glLoadTransposeMatrixd(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glMultMatrixf(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glMultMatrixd(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glMultTransposeMatrixf(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glMultTransposeMatrixd(null()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
        case!(
            GL_INVALID_VALUE,
            [],
            glGetPointerv(GL_VERTEX_ARRAY_POINTER, null_mut()),
            Flag::MesaGives(GL_NO_ERROR, MESA_IGNORES_NULL)
        ),
    ]);
    // A null array between glBegin and glEnd: the vertex is dropped.
    v.push(case!(
        GL_INVALID_VALUE,
        [draw_something()],
        glVertex3fv(null()),
        Inside,
        SoftglOnly(NULL_CRASHES_MESA)
    ));
    v.push(case!(
        GL_INVALID_VALUE,
        [draw_something()],
        glColor4ubv(null()),
        Inside,
        SoftglOnly(NULL_CRASHES_MESA)
    ));
    v
}

// ---- contexts and state snapshots ------------------------------------------

const SIZE: usize = 16;

/// A context current on this thread, drawing into a Rust-owned buffer.
struct Current {
    ctx: OSMesaContext,
    buffer: Box<[u8]>,
}

impl Current {
    fn new(depth: bool, stencil: bool, double: bool) -> Current {
        let depth_bits = if depth { 24 } else { 0 };
        let stencil_bits = if stencil { 8 } else { 0 };
        let ctx = if double {
            let attribs = [
                OSMESA_FORMAT,
                OSMESA_RGBA as i32,
                OSMESA_DEPTH_BITS,
                depth_bits,
                OSMESA_STENCIL_BITS,
                stencil_bits,
                SOFTGL_OSMESA_DOUBLE_BUFFER,
                1,
                0,
            ];
            // SAFETY: a 0-terminated attribute list.
            unsafe { OSMesaCreateContextAttribs(attribs.as_ptr(), ptr::null_mut()) }
        } else {
            OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, stencil_bits, 0, ptr::null_mut())
        };
        assert!(!ctx.is_null(), "a context");
        let mut buffer = vec![0u8; SIZE * SIZE * 4].into_boxed_slice();
        let ok = OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            SIZE as i32,
            SIZE as i32,
        );
        assert_eq!(ok, GL_TRUE, "made current");
        Current { ctx, buffer }
    }

    fn pixels(&self) -> Vec<u8> {
        self.buffer.to_vec()
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0);
        OSMesaDestroyContext(self.ctx);
    }
}

/// Every GL enumerant softgl's `abi::gl` defines (the names glGet may know).
fn all_enums() -> Vec<(String, GLenum)> {
    let text = std::fs::read_to_string(support::crate_dir().join("src/abi/gl.rs")).expect("src/abi/gl.rs");
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for line in text.lines() {
        let Some(rest) = line.trim().strip_prefix("pub const ") else {
            continue;
        };
        let Some((name, rest)) = rest.split_once(": GLenum = ") else {
            continue;
        };
        let value = rest.trim_end_matches(';');
        let v = if let Some(hex) = value.strip_prefix("0x") {
            u32::from_str_radix(hex, 16)
        } else {
            value.parse()
        };
        if let Ok(v) = v
            && seen.insert(v)
        {
            out.push((name.to_string(), v));
        }
    }
    assert!(out.len() > 300, "parsed the enumerants");
    out
}

/// All state softgl reports, as bit patterns (so NaN equals NaN).
#[derive(PartialEq, Eq, Debug)]
struct Snapshot {
    gets: BTreeMap<String, Result<Vec<u64>, GLenum>>,
    lights: Vec<Vec<u32>>,
    materials: Vec<Vec<u32>>,
    clip_planes: Vec<Vec<u64>>,
    osmesa: Vec<i32>,
    caller_buffer: Vec<u8>,
    front: Vec<u32>,
    back: Vec<u32>,
    depth: Vec<u32>,
    stencil: Vec<u8>,
}

/// What glGetDoublev's output holds where the query wrote nothing.
const UNWRITTEN: u64 = 0x7ff8_dead_beef_0001;

fn snapshot(cur: &Current, enums: &[(String, GLenum)]) -> Snapshot {
    let mut gets = BTreeMap::new();
    for (name, e) in enums {
        let mut out = [f64::from_bits(UNWRITTEN); 32];
        // SAFETY: room for the largest query (16 values) and more.
        unsafe { glGetDoublev(*e, out.as_mut_ptr()) };
        let err = glGetError();
        let v = if err == GL_NO_ERROR {
            Ok(out
                .iter()
                .map(|d| d.to_bits())
                .take_while(|&b| b != UNWRITTEN)
                .collect())
        } else {
            Err(err)
        };
        gets.insert(name.clone(), v);
    }
    let light_params = [
        GL_AMBIENT,
        GL_DIFFUSE,
        GL_SPECULAR,
        GL_POSITION,
        GL_SPOT_DIRECTION,
        GL_SPOT_EXPONENT,
        GL_SPOT_CUTOFF,
        GL_CONSTANT_ATTENUATION,
        GL_LINEAR_ATTENUATION,
        GL_QUADRATIC_ATTENUATION,
    ];
    let mut lights = Vec::new();
    for l in 0..8 {
        for p in light_params {
            let mut out = [f32::from_bits(0x7fc0_beef); 8];
            glGetLightfv(GL_LIGHT0 + l, p, out.as_mut_ptr());
            lights.push(out.iter().map(|f| f.to_bits()).collect());
        }
    }
    let mut materials = Vec::new();
    for face in [GL_FRONT, GL_BACK] {
        for p in [
            GL_AMBIENT,
            GL_DIFFUSE,
            GL_SPECULAR,
            GL_EMISSION,
            GL_SHININESS,
            GL_COLOR_INDEXES,
        ] {
            let mut out = [f32::from_bits(0x7fc0_beef); 8];
            glGetMaterialfv(face, p, out.as_mut_ptr());
            materials.push(out.iter().map(|f| f.to_bits()).collect());
        }
    }
    let mut clip_planes = Vec::new();
    for i in 0..8 {
        let mut out = [f64::from_bits(UNWRITTEN); 4];
        glGetClipPlane(GL_CLIP_PLANE0 + i, out.as_mut_ptr());
        clip_planes.push(out.iter().map(|d| d.to_bits()).collect());
    }
    let mut osmesa = Vec::new();
    for p in [
        OSMESA_WIDTH,
        OSMESA_HEIGHT,
        OSMESA_FORMAT,
        OSMESA_TYPE,
        OSMESA_ROW_LENGTH,
        OSMESA_Y_UP,
    ] {
        let mut v = -12345;
        // SAFETY: one GLint.
        unsafe { OSMesaGetIntegerv(p, &mut v) };
        osmesa.push(v);
    }
    assert_eq!(glGetError(), GL_NO_ERROR, "the snapshot's own errors were read");
    glFinish();
    let p = OSMesaGetCurrentContext();
    assert!(!p.is_null());
    // SAFETY: the handle is this thread's current context, alive while
    // `cur` is; only its framebuffer is read, and no softgl call is running.
    let fb = unsafe { &*p }.gl.framebuffer();
    Snapshot {
        gets,
        lights,
        materials,
        clip_planes,
        osmesa,
        caller_buffer: cur.pixels(),
        front: fb.front.clone(),
        back: fb.back.clone(),
        depth: fb.depth.iter().map(|d| d.to_bits()).collect(),
        stencil: fb.stencil.clone(),
    }
}

/// What differs between two snapshots, for the failure message.
fn diff(a: &Snapshot, b: &Snapshot) -> Vec<String> {
    let mut out = Vec::new();
    for (k, va) in &a.gets {
        let vb = &b.gets[k];
        if vb != va {
            let show = |v: &Result<Vec<u64>, GLenum>| match v {
                Ok(bits) => format!("{:?}", bits.iter().map(|&b| f64::from_bits(b)).collect::<Vec<_>>()),
                Err(e) => format!("error 0x{e:04x}"),
            };
            out.push(format!("{k}: {} -> {}", show(va), show(vb)));
        }
    }
    if a.lights != b.lights {
        out.push("light parameters".into());
    }
    if a.materials != b.materials {
        out.push("material parameters".into());
    }
    if a.osmesa != b.osmesa {
        out.push(format!("OSMesa state {:?} -> {:?}", a.osmesa, b.osmesa));
    }
    for (name, same) in [
        ("the caller's buffer", a.caller_buffer == b.caller_buffer),
        ("the front buffer", a.front == b.front),
        ("the back buffer", a.back == b.back),
        ("the depth buffer", a.depth == b.depth),
        ("the stencil buffer", a.stencil == b.stencil),
    ] {
        if !same {
            out.push(format!("{name} changed"));
        }
    }
    out
}

/// Runs one case in softgl; returns a failure description.
fn run_case(case: &Case, enums: &[(String, GLenum)]) -> Option<String> {
    let cur = Current::new(case.depth(), case.stencil(), case.double());
    for (_, f) in &case.setup {
        f();
    }
    let setup_err = glGetError();
    if setup_err != GL_NO_ERROR {
        return Some(format!("the set-up raised 0x{setup_err:04x}"));
    }
    let before = snapshot(&cur, enums);
    if case.inside() {
        glBegin(GL_POINTS);
    }
    (case.call.1)();
    if case.inside() {
        glEnd();
    }
    // A second error must not replace the first.
    glEnable(0xBAD);
    let got = glGetError();
    let expect_after_sticky = if case.expect == GL_NO_ERROR {
        GL_INVALID_ENUM
    } else {
        case.expect
    };
    if got != expect_after_sticky {
        return Some(format!("raised 0x{got:04x}, expected 0x{:04x}", case.expect));
    }
    let again = glGetError();
    if again != GL_NO_ERROR {
        return Some(format!(
            "a second glGetError returned 0x{again:04x}: the error was not cleared"
        ));
    }
    if case.expect != GL_NO_ERROR {
        let after = snapshot(&cur, enums);
        let d = diff(&before, &after);
        if !d.is_empty() {
            return Some(format!("the failed command changed state: {}", d.join("; ")));
        }
    }
    None
}

#[test]
fn every_error_case_raises_its_code_and_changes_nothing() {
    let enums = all_enums();
    let cases = cases();
    let mut failures = Vec::new();
    for case in &cases {
        if let Some(f) = run_case(case, &enums) {
            failures.push(format!("{}: {f}", case.describe()));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

#[test]
fn without_a_current_context_every_case_is_a_no_op() {
    OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0);
    for case in cases() {
        fill_scratch(0xA5);
        for (_, f) in &case.setup {
            f();
        }
        (case.call.1)();
        assert!(scratch_is(0xA5), "{}: wrote output without a context", case.describe());
        assert_eq!(glGetError(), GL_NO_ERROR, "{}", case.describe());
        assert!(glGetString(GL_VERSION).is_null());
    }
}

/// Every implemented entry point (outside the stand-ins) appears in the
/// table, or is listed here with why it has no error case of its own.
const NO_ERROR_CASES: &[(&str, &str)] = &[
    (
        "glVertex",
        "no error: legal anywhere (outside glBegin/glEnd it is ignored)",
    ),
    ("glColor", "no error: legal anywhere"),
    ("glNormal", "no error: legal anywhere"),
    ("glTexCoord", "no error: legal anywhere"),
    ("glIndex", "no error: legal anywhere"),
    ("glEdgeFlag", "no error: legal anywhere"),
    ("glMultiTexCoord", "legal anywhere; a bad unit is in the table"),
    (
        "glLineStipple",
        "no error of its own: every factor is clamped to [1, 256], every pattern legal",
    ),
];

#[test]
fn the_table_covers_every_implemented_entry_point() {
    let mut implemented = BTreeSet::new();
    for file in [
        "attrib.rs",
        "attribs.rs",
        "fragment_ops.rs",
        "framebuffer.rs",
        "lighting.rs",
        "matrix.rs",
        "query.rs",
        "state.rs",
        "stencil.rs",
    ] {
        let text = std::fs::read_to_string(support::crate_dir().join("src/ffi/gl").join(file)).unwrap();
        implemented.extend(exported_names(&text));
    }
    for name in [
        "gluLookAt",
        "gluPerspective",
        "gluOrtho2D",
        "gluPickMatrix",
        "OSMesaPixelStore",
    ] {
        implemented.insert(name.to_string());
    }
    let mut called = BTreeSet::new();
    for c in cases() {
        let name = c.call.0.split('(').next().unwrap().trim().to_string();
        called.insert(name);
    }
    let missing: Vec<&String> = implemented
        .iter()
        .filter(|n| !called.contains(*n))
        .filter(|n| {
            !NO_ERROR_CASES
                .iter()
                .any(|(prefix, _)| n.starts_with(prefix) && !n.ends_with('v'))
        })
        .collect();
    assert!(missing.is_empty(), "entry points without an error case: {missing:?}");
}

/// The names of the `extern "C"` functions defined in a Rust source file.
fn exported_names(text: &str) -> Vec<String> {
    text.split("extern \"C\" fn ")
        .skip(1)
        .filter_map(|rest| rest.split('(').next())
        .map(|n| n.trim().to_string())
        .collect()
}

// ---- the same table on Mesa -------------------------------------------------

fn c_program_for(cases: &[Case]) -> String {
    let mut c = String::from(C_PRELUDE);
    c.push_str("int main(void)\n{\n");
    for (i, case) in cases.iter().enumerate() {
        if !case.on_mesa() {
            continue;
        }
        let depth = if case.depth() { 24 } else { 0 };
        let stencil = if case.stencil() { 8 } else { 0 };
        c.push_str(&format!(
            "    /* line {} */\n    begin_case({depth}, {stencil});\n",
            case.line
        ));
        for (text, _) in &case.setup {
            c.push_str(&format!("    {};\n", as_c(text)));
        }
        c.push_str(&format!(
            "    if (glGetError() != GL_NO_ERROR) printf(\"{i} setup-error\\n\");\n"
        ));
        if case.inside() {
            c.push_str("    glBegin(GL_POINTS);\n");
        }
        c.push_str(&format!("    {};\n", as_c(case.call.0)));
        if case.inside() {
            c.push_str("    glEnd();\n");
        }
        c.push_str(&format!(
            "    printf(\"{i} 0x%04x\\n\", glGetError());\n    end_case();\n"
        ));
    }
    c.push_str("    return 0;\n}\n");
    c
}

/// Runs a generated C program on `target`; returns its stdout.
fn run_generated(name: &str, source: &str, target: Target) -> Result<String, String> {
    let dir = support::output_dir("errors_table");
    let path = dir.join(format!("{name}.c"));
    std::fs::write(&path, source).map_err(|e| e.to_string())?;
    let out = support::build_and_run(&path, target, &[]);
    if out.success() {
        Ok(out.stdout)
    } else {
        Err(format!("{name} on {}: {}", target.name(), out.describe()))
    }
}

fn parse_codes(out: &str) -> BTreeMap<usize, String> {
    out.lines()
        .filter_map(|l| {
            let (i, code) = l.split_once(' ')?;
            Some((i.parse().ok()?, code.to_string()))
        })
        .collect()
}

#[test]
fn mesa_raises_the_same_codes_except_where_it_departs_from_the_spec() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let cases = cases();
    // The rows where softgl and Mesa part, with the reason (printed with
    // --nocapture; docs/robustness.md lists them).
    for case in &cases {
        for f in &case.flags {
            let note = match f {
                Flag::SoftglOnly(why) => format!("not run on Mesa: {why}"),
                Flag::MesaGives(code, why) => format!("Mesa gives 0x{code:04x}: {why}"),
                _ => continue,
            };
            assert!(note.len() > 30, "a reason is given");
            println!("{}\n    {note}", case.describe());
        }
    }
    println!(
        "{} cases, {} of them run on Mesa",
        cases.len(),
        cases.iter().filter(|c| c.on_mesa()).count()
    );
    let source = c_program_for(&cases);
    let mut failures = Vec::new();
    for target in [Target::Mesa(Driver::Llvmpipe), Target::Softgl] {
        let out = run_generated("table", &source, target).unwrap_or_else(|e| panic!("{e}"));
        let codes = parse_codes(&out);
        for (i, case) in cases.iter().enumerate() {
            if !case.on_mesa() {
                continue;
            }
            let want = match target {
                Target::Softgl => case.expect,
                Target::Mesa(_) => case.mesa_expect(),
            };
            let want = format!("0x{want:04x}");
            match codes.get(&i) {
                Some(got) if *got == want => {}
                got => failures.push(format!(
                    "{} on {}: got {got:?}, expected {want}",
                    case.describe(),
                    target.name()
                )),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// ---- every function of gl.h, implemented or not ---------------------------

/// A C prototype: name and whether each parameter is a pointer.
struct Prototype {
    name: String,
    pointer_params: Vec<bool>,
}

/// The function prototypes of a generated header.
fn prototypes(header: &Path) -> Vec<Prototype> {
    let text = std::fs::read_to_string(header).unwrap_or_else(|e| panic!("{}: {e}", header.display()));
    let code: String = text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim_start().starts_with("/*"))
        .collect::<Vec<_>>()
        .join(" ");
    let mut out = Vec::new();
    for stmt in code.split(';') {
        let stmt = stmt.split_whitespace().collect::<Vec<_>>().join(" ");
        if stmt.contains("typedef") || stmt.contains('{') {
            continue;
        }
        let Some((head, params)) = stmt.split_once('(') else {
            continue;
        };
        let Some(name) = head.split([' ', '*']).next_back() else {
            continue;
        };
        if !name.starts_with("gl") {
            continue;
        }
        let params = params.trim_end_matches(')').trim();
        let pointer_params = if params == "void" || params.is_empty() {
            Vec::new()
        } else {
            params.split(',').map(|p| p.contains('*')).collect()
        };
        out.push(Prototype {
            name: name.to_string(),
            pointer_params,
        });
    }
    out
}

/// Whether the spec allows `name` between glBegin and glEnd (§2.6.3).
fn legal_inside(name: &str) -> bool {
    // A base name followed by a size digit or a type suffix, so that
    // glColorMask, glVertexPointer or glIndexMask do not count.
    let variant = |base: &str, next: &[char]| {
        name.strip_prefix(base)
            .and_then(|rest| rest.chars().next())
            .is_some_and(|c| next.contains(&c))
    };
    let sizes = ['1', '2', '3', '4'];
    [
        "glVertex",
        "glColor",
        "glNormal",
        "glTexCoord",
        "glMultiTexCoord",
        "glEvalCoord",
        "glEvalPoint",
    ]
    .iter()
    .any(|b| variant(b, &sizes))
        || variant("glIndex", &['s', 'i', 'f', 'd', 'u'])
        || variant("glMaterial", &['f', 'i'])
        || matches!(
            name,
            "glEdgeFlag" | "glEdgeFlagv" | "glArrayElement" | "glCallList" | "glCallLists"
        )
}

/// A call of `p` with harmless arguments: zero, or the zeroed scratch area
/// for pointers; the commands legal inside glBegin/glEnd get valid enums.
fn harmless_call(p: &Prototype) -> String {
    let mut args: Vec<String> = p
        .pointer_params
        .iter()
        .map(|&ptr| {
            if ptr {
                "(void *)scratch".to_string()
            } else {
                "0".to_string()
            }
        })
        .collect();
    if p.name.starts_with("glMaterial") {
        args[0] = "GL_FRONT".into();
        args[1] = "GL_AMBIENT".into();
        if !p.name.ends_with('v') {
            args[1] = "GL_SHININESS".into();
        }
    }
    if p.name.starts_with("glMultiTexCoord") {
        args[0] = "GL_TEXTURE0".into();
    }
    match p.name.as_str() {
        "glCallList" => args[0] = "1".into(),
        "glCallLists" => args[1] = "GL_UNSIGNED_BYTE".into(),
        _ => {}
    }
    format!("{}({})", p.name, args.join(", "))
}

const SWEEP_PRELUDE: &str = r#"
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>
static double scratch_storage[8192];
static unsigned char *scratch = (unsigned char *)scratch_storage;
static GLubyte buffer[16 * 16 * 4];
static int scratch_clean(void)
{
    for (size_t i = 0; i < sizeof scratch_storage; i++)
        if (scratch[i]) return 0;
    return 1;
}
"#;

/// The generated program: every function between glBegin and glEnd with
/// the code it leaves, then every function with no current context.
fn sweep_program(protos: &[Prototype]) -> String {
    let mut c = String::from(SWEEP_PRELUDE);
    c.push_str(
        "int main(void)\n{\n    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);\n    \
         if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) return 1;\n",
    );
    for p in protos {
        if matches!(p.name.as_str(), "glBegin" | "glEnd") {
            continue;
        }
        c.push_str(&format!(
            "    glBegin(GL_POINTS);\n    {};\n    glEnd();\n    printf(\"inside {} 0x%04x\\n\", glGetError());\n    \
             memset(scratch, 0, sizeof scratch_storage);\n",
            harmless_call(p),
            p.name
        ));
    }
    c.push_str("    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);\n");
    for p in protos {
        c.push_str(&format!(
            "    {};\n    printf(\"nocontext {} %s\\n\", scratch_clean() ? \"clean\" : \"wrote\");\n",
            harmless_call(p),
            p.name
        ));
    }
    c.push_str("    OSMesaDestroyContext(ctx);\n    return 0;\n}\n");
    c
}

#[test]
fn every_gl_function_obeys_the_begin_end_rule_and_needs_a_context() {
    let protos = prototypes(&support::crate_dir().join("include/GL/gl.h"));
    assert!(protos.len() > 400, "parsed {} prototypes", protos.len());
    let source = sweep_program(&protos);
    let mut targets = vec![Target::Softgl];
    if support::mesa_available().is_ok() {
        targets.push(Target::Mesa(Driver::Llvmpipe));
    }
    let mut failures = Vec::new();
    for target in targets {
        let out = run_generated("sweep", &source, target).unwrap_or_else(|e| panic!("{e}"));
        let lines: BTreeMap<(String, String), String> = out
            .lines()
            .filter_map(|l| {
                let mut w = l.split(' ');
                Some(((w.next()?.to_string(), w.next()?.to_string()), w.next()?.to_string()))
            })
            .collect();
        for p in &protos {
            let inside = lines.get(&("inside".to_string(), p.name.clone()));
            let want = if legal_inside(&p.name) { "0x0000" } else { "0x0502" };
            if !matches!(p.name.as_str(), "glBegin" | "glEnd") && inside.map(String::as_str) != Some(want) {
                failures.push(format!(
                    "{} between glBegin and glEnd on {}: {inside:?}, expected {want}",
                    p.name,
                    target.name()
                ));
            }
            let nocontext = lines.get(&("nocontext".to_string(), p.name.clone()));
            if nocontext.map(String::as_str) != Some("clean") {
                failures.push(format!(
                    "{} without a context on {}: {nocontext:?}",
                    p.name,
                    target.name()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// ---- what the calls return, and the sticky error ---------------------------

#[test]
fn failed_queries_return_neutral_values() {
    let _cur = Current::new(true, true, false);
    assert_eq!(glIsEnabled(0x1234), GL_FALSE);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert!(glGetString(0x1234).is_null());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBegin(GL_TRIANGLES);
    // glGetError itself is illegal here: it returns 0 and raises the error.
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(glGetString(GL_VERSION).is_null());
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(!glGetString(GL_VERSION).is_null());
}

#[test]
fn the_first_error_sticks_and_later_commands_still_work() {
    let _cur = Current::new(true, true, false);
    glPointSize(-1.0); // GL_INVALID_VALUE
    glEnable(0x1234); // GL_INVALID_ENUM, not recorded
    glPopMatrix(); // GL_STACK_UNDERFLOW, not recorded
    glLineWidth(3.0); // valid: still executed
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut w = 0.0f32;
    // SAFETY: one float.
    unsafe { glGetFloatv(GL_LINE_WIDTH, &mut w) };
    assert_eq!(w, 3.0);
    let mut size = 0.0f32;
    // SAFETY: one float.
    unsafe { glGetFloatv(GL_POINT_SIZE, &mut size) };
    assert_eq!(size, 1.0, "the failed glPointSize changed nothing");
}

#[test]
fn osmesa_refuses_bad_handles_sizes_and_buffers() {
    let mut buf = vec![0u8; 64 * 64 * 4];
    let p = buf.as_mut_ptr().cast();
    assert!(OSMesaCreateContextExt(0x1234, 16, 0, 0, ptr::null_mut()).is_null());
    let unknown = [0x1234, 1, 0];
    // SAFETY: a 0-terminated attribute list.
    assert!(unsafe { OSMesaCreateContextAttribs(unknown.as_ptr(), ptr::null_mut()) }.is_null());
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null());
    // A size beyond GL_MAX_VIEWPORT_DIMS is refused before anything is allocated.
    for (w, h) in [
        (16385, 1),
        (1, 16385),
        (i32::MAX, i32::MAX),
        (0, 10),
        (-5, 10),
        (10, i32::MIN),
    ] {
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, w, h), GL_FALSE, "{w}x{h}");
    }
    assert_eq!(
        OSMesaMakeCurrent(ctx, ptr::null_mut(), GL_UNSIGNED_BYTE, 8, 8),
        GL_FALSE
    );
    assert_eq!(OSMesaMakeCurrent(ctx, p, GL_FLOAT + 7, 8, 8), GL_FALSE);
    let bogus = 0x1000 as OSMesaContext;
    assert_eq!(OSMesaMakeCurrent(bogus, p, GL_UNSIGNED_BYTE, 8, 8), GL_FALSE);
    OSMesaDestroyContext(bogus);
    assert!(OSMesaGetCurrentContext().is_null(), "nothing was made current");
    assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 64, 64), GL_TRUE);
    let mut w = 0;
    // SAFETY: one GLint.
    unsafe { OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mut w) };
    assert_eq!(w, 16384);
    OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
    OSMesaDestroyContext(ctx); // a second destroy is ignored
    OSMesaDestroyContext(ptr::null_mut());
    // SAFETY: null out-parameters are skipped.
    let got = unsafe { OSMesaGetDepthBuffer(ctx, ptr::null_mut(), ptr::null_mut(), ptr::null_mut(), ptr::null_mut()) };
    assert_eq!(got, GL_FALSE);
}

#[test]
fn glu_rejects_what_sgi_glu_rejects_without_touching_the_matrix() {
    let _cur = Current::new(true, true, false);
    let identity: Vec<f64> = (0..16).map(|i| if i % 5 == 0 { 1.0 } else { 0.0 }).collect();
    let matrix = || {
        let mut m = [0.0f64; 16];
        // SAFETY: 16 doubles.
        unsafe { glGetDoublev(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
        m.to_vec()
    };
    gluPerspective(0.0, 1.0, 1.0, 10.0);
    gluPerspective(60.0, 0.0, 1.0, 10.0);
    gluPerspective(60.0, 1.0, 5.0, 5.0);
    // SAFETY: a null viewport is checked.
    unsafe { gluPickMatrix(1.0, 1.0, 2.0, 2.0, ptr::null_mut()) };
    let vp = [0, 0, 16, 16];
    // SAFETY: four ints.
    unsafe { gluPickMatrix(1.0, 1.0, 0.0, 2.0, vp.as_ptr().cast_mut()) };
    assert_eq!(matrix(), identity);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let (m, p) = (identity.clone(), identity.clone());
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    // SAFETY: null matrices are checked; outputs are three doubles.
    unsafe {
        assert_eq!(
            gluProject(
                1.0,
                2.0,
                3.0,
                ptr::null(),
                p.as_ptr(),
                vp.as_ptr(),
                &mut x,
                &mut y,
                &mut z
            ),
            GL_FALSE as GLint
        );
        let singular = [0.0f64; 16];
        assert_eq!(
            gluUnProject(
                1.0,
                2.0,
                0.5,
                singular.as_ptr(),
                p.as_ptr(),
                vp.as_ptr(),
                &mut x,
                &mut y,
                &mut z
            ),
            GL_FALSE as GLint
        );
        // w = 0 after the projection.
        let zero_w = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ];
        assert_eq!(
            gluProject(
                1.0,
                2.0,
                3.0,
                m.as_ptr(),
                zero_w.as_ptr(),
                vp.as_ptr(),
                &mut x,
                &mut y,
                &mut z
            ),
            GL_FALSE as GLint
        );
        assert!(gluErrorString(0x1234).is_null());
        assert!(gluGetString(0x1234).is_null());
        assert_eq!(gluCheckExtension(ptr::null(), c"GLU_EXT_x".as_ptr().cast()), GL_FALSE);
    }
    assert_eq!((x, y, z), (0.0, 0.0, 0.0), "failed projections write nothing");
}

// ---- every export enters through the boundary -------------------------------

/// The boundary's entry helpers: each contains panics (catch_unwind) and
/// handles a missing context.
const BOUNDARY: &[&str] = &[
    "command(",
    "command_anywhere(",
    "query(",
    "with_current(",
    "contained(",
    "catch_unwind(",
];

/// Each function defined in `text`: its name and body.
fn functions(text: &str) -> Vec<(String, bool, String)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find("fn ") {
        let before = &rest[..at];
        let exported = before.ends_with("extern \"C\" ");
        let after = &rest[at + 3..];
        let name: String = after.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        // `fn(...)` in a type has no name and no body.
        if name.is_empty() {
            rest = after;
            continue;
        }
        let Some(open) = after.find('{') else { break };
        let mut depth = 0;
        let mut end = open;
        for (i, c) in after[open..].char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + i;
                        break;
                    }
                }
                _ => {}
            }
        }
        out.push((name, exported, after[open..=end].to_string()));
        rest = &after[end..];
    }
    out
}

/// A body that calls nothing that could panic: `let _ = (...);` and a
/// constant, a null pointer or nothing.
fn trivial(body: &str) -> bool {
    let inner = body.trim_start_matches('{').trim_end_matches('}');
    inner
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("let _ = ") && !l.starts_with("//"))
        .all(|l| {
            matches!(
                l,
                "ptr::null_mut()"
                    | "ptr::null()"
                    | "std::ptr::null()"
                    | "std::ptr::null_mut()"
                    | "0"
                    | "GL_FALSE"
                    | "None"
            ) || l.parse::<i64>().is_ok()
        })
}

/// Exports that do not enter the boundary, and why they cannot panic.
const NEEDS_NO_BOUNDARY: &[(&str, &str)] = &[
    (
        "OSMesaGetCurrentContext",
        "reads a thread-local Cell that has no destructor (readable even while the process exits)",
    ),
    ("gluGetString", "a match returning static strings"),
    ("gluErrorString", "a table lookup returning static strings"),
    (
        "gluCheckExtension",
        "null checks, CStr reads of NUL-terminated strings and byte comparisons",
    ),
    ("glXQueryExtensionsString", "returns a static string"),
    ("glXGetClientString", "returns a static string"),
    ("glXChooseFBConfig", "writes 0 through a checked pointer"),
    ("glXGetFBConfigs", "calls glXChooseFBConfig"),
];

#[test]
fn every_export_enters_through_the_panic_containing_boundary() {
    let mut files = Vec::new();
    let mut dirs = vec![support::crate_dir().join("src")];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") && !p.to_string_lossy().contains("/bin/") {
                files.push(p);
            }
        }
    }
    let mut all = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (name, exported, body) in functions(&text) {
            all.push((name, exported, body, f.clone()));
        }
    }
    // Functions that (transitively) enter the boundary.
    let mut safe: BTreeSet<String> = BTreeSet::new();
    loop {
        let before = safe.len();
        for (name, _, body, _) in &all {
            let calls_boundary = BOUNDARY.iter().any(|b| body.contains(b));
            let calls_safe = safe.iter().any(|s| body.contains(&format!("{s}(")));
            if calls_boundary || calls_safe {
                safe.insert(name.clone());
            }
        }
        if safe.len() == before {
            break;
        }
    }
    let exports: Vec<_> = all.iter().filter(|(_, exported, _, _)| *exported).collect();
    let found: BTreeSet<&str> = exports.iter().map(|e| e.0.as_str()).collect();
    let table: Vec<&str> = softgl::ffi::procs::names().collect();
    assert!(table.len() > 600);
    let missed: Vec<&&str> = table.iter().filter(|n| !found.contains(**n)).collect();
    assert!(missed.is_empty(), "exports the audit did not find: {missed:?}");
    let unguarded: Vec<String> = exports
        .iter()
        .filter(|(name, _, body, _)| !safe.contains(name) && !trivial(body))
        .filter(|(name, _, _, _)| !NEEDS_NO_BOUNDARY.iter().any(|(n, _)| n == name))
        .map(|(name, _, _, f)| format!("{name} ({})", f.display()))
        .collect();
    assert!(
        unguarded.is_empty(),
        "exports that bypass the boundary:\n{}",
        unguarded.join("\n")
    );
}

// ---- GLUT before glutInit and before a window, against freeglut -------------

/// The glut* prototypes of softgl's glut.h: name and C argument texts.
fn glut_calls() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(support::crate_dir().join("include/GL/glut.h")).unwrap();
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        let Some(open) = line.find('(') else { continue };
        let head = &line[..open];
        let Some(name) = head.split([' ', '*']).next_back() else {
            continue;
        };
        if !name.starts_with("glut") || line.starts_with('#') || !line.ends_with(");") {
            continue;
        }
        // Parameters split at top-level commas (callbacks have their own).
        let params = &line[open + 1..line.len() - 2];
        let mut args = Vec::new();
        let (mut depth, mut start) = (0, 0);
        let mut pieces = Vec::new();
        for (i, c) in params.char_indices() {
            match c {
                '(' => depth += 1,
                ')' => depth -= 1,
                ',' if depth == 0 => {
                    pieces.push(&params[start..i]);
                    start = i + 1;
                }
                _ => {}
            }
        }
        pieces.push(&params[start..]);
        for p in pieces.iter().map(|p| p.trim()) {
            args.push(if p == "void" || p.is_empty() {
                continue;
            } else if p.contains("(*") {
                "(void *)callback".to_string()
            } else if p.starts_with("const char") {
                "\"wobbly\"".to_string()
            } else if p.contains('*') {
                "NULL".to_string()
            } else {
                "1".to_string()
            });
        }
        if name == "glutInit" {
            continue;
        }
        out.push((name.to_string(), format!("{name}({})", args.join(", "))));
    }
    out
}

/// `prog PHASE N`: calls the Nth function before glutInit (phase 0) or
/// after glutInit with no window (phase 1), then reports that it returned.
fn glut_sweep_program(calls: &[(String, String)]) -> String {
    let mut c = String::from(
        "#include <GL/freeglut.h>\n#include <stdio.h>\n#include <stdlib.h>\n\
         static void callback(void) {}\n\
         int main(int argc, char **argv)\n{\n    int phase = atoi(argv[1]), n = atoi(argv[2]);\n    \
         if (phase == 1) glutInit(&argc, argv);\n    switch (n) {\n",
    );
    for (i, (_, call)) in calls.iter().enumerate() {
        c.push_str(&format!("    case {i}: {call}; break;\n"));
    }
    c.push_str("    }\n    printf(\"returned\\n\");\n    return 0;\n}\n");
    c
}

/// A private Xvfb for freeglut, stopped on drop.
struct Xvfb {
    child: std::process::Child,
    display: String,
}

impl Xvfb {
    fn start() -> Option<Xvfb> {
        for n in 0..20 {
            let number = 40 + (std::process::id() as usize + n * 7) % 500;
            if Path::new(&format!("/tmp/.X11-unix/X{number}")).exists() {
                continue;
            }
            let child = std::process::Command::new("Xvfb")
                .arg(format!(":{number}"))
                .args(["-screen", "0", "640x480x24", "-nolisten", "tcp"])
                .stdout(std::process::Stdio::null())
                .stderr(std::process::Stdio::null())
                .spawn()
                .ok()?;
            let mut x = Xvfb {
                child,
                display: format!(":{number}"),
            };
            for _ in 0..200 {
                if Path::new(&format!("/tmp/.X11-unix/X{number}")).exists() {
                    return Some(x);
                }
                if x.child.try_wait().ok().flatten().is_some() {
                    break;
                }
                std::thread::sleep(std::time::Duration::from_millis(25));
            }
        }
        None
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// What a run showed: exit status, stdout and the first stderr line, with
/// the implementation's name and the program path made neutral.
fn glut_outcome(exe: &Path, phase: usize, n: usize, display: Option<&str>) -> String {
    let mut cmd = std::process::Command::new(exe);
    cmd.arg(phase.to_string()).arg(n.to_string());
    cmd.env_remove("LD_PRELOAD");
    cmd.env(
        "SOFTGL_OUTPUT",
        support::output_dir("errors_table").join("glut-sweep.png"),
    );
    match display {
        Some(d) => cmd.env("DISPLAY", d),
        None => cmd.env_remove("DISPLAY"),
    };
    let out = support::run_with_timeout(cmd, std::time::Duration::from_secs(20)).expect("runs");
    let exe_text = exe.display().to_string();
    // "softgl (PROG): ", "freeglut (PROG): ", "freeglut  " and "softgl: "
    // all introduce the same message.
    // softgl's own notice that no frame was written is not GLUT's business.
    let first = out
        .stderr
        .lines()
        .find(|l| !l.contains("presented no frame"))
        .unwrap_or("")
        .replace(&exe_text, "PROG");
    let err = ["softgl", "freeglut"]
        .iter()
        .find_map(|name| first.strip_prefix(name))
        .map_or(first.as_str(), |rest| {
            let rest = rest.trim_start();
            let rest = rest.strip_prefix("(PROG)").unwrap_or(rest);
            rest.trim_start_matches(':').trim_start()
        })
        .to_string();
    let status = if out.timed_out {
        "timed out".to_string()
    } else {
        format!("{:?}", out.status)
    };
    format!("status {status}, stdout {:?}, stderr {err:?}", out.stdout.trim())
}

fn compile_glut(source: &Path, exe: &Path, softgl: bool) -> Result<(), String> {
    let mut cmd = std::process::Command::new("cc");
    cmd.args(["-w", "-o"]).arg(exe).arg(source);
    if softgl {
        let lib = support::softgl_libdir();
        cmd.arg(format!("-I{}", support::crate_dir().join("include").display()))
            .arg(format!("-L{}", lib.display()))
            .arg(format!("-Wl,-rpath,{}", lib.display()));
    }
    cmd.args(["-lglut", "-lGLU", "-lGL", "-lm"]);
    let out = support::run_with_timeout(cmd, std::time::Duration::from_secs(120)).map_err(|e| e.to_string())?;
    if out.success() { Ok(()) } else { Err(out.stderr) }
}

#[test]
fn glut_calls_before_glut_init_or_a_window_do_what_freeglut_does() {
    let calls = glut_calls();
    assert!(calls.len() > 70, "parsed {} glut functions", calls.len());
    let dir = support::output_dir("errors_table");
    let source = dir.join("glut_sweep.c");
    std::fs::write(&source, glut_sweep_program(&calls)).unwrap();
    let ours = dir.join("glut_sweep.softgl");
    compile_glut(&source, &ours, true).unwrap_or_else(|e| panic!("softgl build: {e}"));
    let freeglut = dir.join("glut_sweep.freeglut");
    if !Path::new("/usr/include/GL/freeglut.h").exists() || compile_glut(&source, &freeglut, false).is_err() {
        eprintln!("notice: freeglut is not installed; the comparison is skipped");
        return;
    }
    let Some(x) = Xvfb::start() else {
        eprintln!("notice: Xvfb could not start; the comparison is skipped");
        return;
    };
    let jobs: Vec<(usize, usize)> = (0..2).flat_map(|p| (0..calls.len()).map(move |n| (p, n))).collect();
    let results = support::parallel_map(&jobs, 2, |&(phase, n)| {
        let a = glut_outcome(&ours, phase, n, None);
        let mut b = glut_outcome(&freeglut, phase, n, Some(&x.display));
        for _ in 0..3 {
            // The X server can refuse a connection while others are closing.
            if !b.contains("failed to open display") {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(200));
            b = glut_outcome(&freeglut, phase, n, Some(&x.display));
        }
        (phase, n, a, b)
    });
    let mut failures = Vec::new();
    for (phase, n, a, b) in results {
        if a != b
            && !GLUT_DIFFERENCES
                .iter()
                .any(|(name, p, _)| *name == calls[n].0 && *p == phase)
        {
            let when = if phase == 0 {
                "before glutInit"
            } else {
                "with no window"
            };
            failures.push(format!("{} {when}:\n  softgl:   {a}\n  freeglut: {b}", calls[n].1));
        }
    }
    assert!(
        failures.is_empty(),
        "{} differences:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Where softgl's GLUT deliberately differs from freeglut (name, phase, why).
const GLUT_DIFFERENCES: &[(&str, usize, &str)] = &[
    (
        "glutSetColor",
        1,
        "no current window: freeglut dereferences it and crashes; softgl ignores the call",
    ),
    ("glutGetColor", 1, "as glutSetColor (softgl returns -1)"),
    ("glutJoystickFunc", 1, "as glutSetColor"),
    (
        "glutGetModeValues",
        1,
        "a NULL size: freeglut writes through it and crashes; softgl returns NULL",
    ),
    (
        "glutCopyColormap",
        1,
        "freeglut warns that it is not implemented on X11; softgl's warning does not name X11",
    ),
    (
        "glutEnterGameMode",
        1,
        "freeglut cannot change Xvfb's screen mode and refuses; softgl's headless screen takes any size and opens the game-mode window",
    ),
    (
        "glutSolidSierpinskiSponge",
        1,
        "a NULL offset: freeglut dereferences it and crashes; softgl takes it as the origin",
    ),
    ("glutWireSierpinskiSponge", 1, "as glutSolidSierpinskiSponge"),
    (
        "glutLeaveFullScreen",
        0,
        "freeglut's message names glutFullScreen (its copy of the check); softgl names the function called",
    ),
    ("glutLeaveFullScreen", 1, "as before glutInit"),
    (
        "glutCreateSubWindow",
        1,
        "an unknown parent: both return 0; softgl also warns, freeglut is silent",
    ),
    ("glutSetMenu", 1, "an unknown menu: both ignore it; softgl also warns"),
    (
        "glutAddSubMenu",
        1,
        "an unknown submenu: both ignore it; softgl also warns",
    ),
    (
        "glutChangeToSubMenu",
        1,
        "an unknown submenu: both ignore it; softgl also warns",
    ),
    (
        "glutSetMenuData",
        1,
        "no current menu: freeglut dereferences it and crashes; softgl ignores the call",
    ),
    (
        "glutGetMenuData",
        1,
        "no current menu: freeglut dereferences it and crashes; softgl returns NULL",
    ),
];

/// Values placed right before an inaccessible page: reading past them is a
/// segmentation fault (a test for over-reads without AddressSanitizer).
struct EndOfPage {
    base: *mut libc::c_void,
}

const PAGE: usize = 4096;

impl EndOfPage {
    fn new() -> EndOfPage {
        // SAFETY: a private anonymous mapping of two pages, the second made
        // inaccessible; it is unmapped on drop.
        unsafe {
            let base = libc::mmap(
                ptr::null_mut(),
                2 * PAGE,
                libc::PROT_READ | libc::PROT_WRITE,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
                -1,
                0,
            );
            assert_ne!(base, libc::MAP_FAILED);
            assert_eq!(
                libc::mprotect(base.cast::<u8>().add(PAGE).cast(), PAGE, libc::PROT_NONE),
                0
            );
            EndOfPage { base }
        }
    }

    /// `values` copied so that the last one ends the accessible page.
    fn place<T: Copy>(&self, values: &[T]) -> *const T {
        let bytes = std::mem::size_of_val(values);
        // SAFETY: the copy ends exactly at the end of the first page.
        unsafe {
            let p = self.base.cast::<u8>().add(PAGE - bytes).cast::<T>();
            ptr::copy_nonoverlapping(values.as_ptr(), p, values.len());
            p
        }
    }
}

impl Drop for EndOfPage {
    fn drop(&mut self) {
        // SAFETY: the mapping made in `new`.
        unsafe { libc::munmap(self.base, 2 * PAGE) };
    }
}

#[test]
fn the_attribute_list_is_read_no_further_than_its_terminating_zero() {
    // Reading the list in pairs read one int past its 0 (found by the
    // fuzzer under AddressSanitizer).
    let guard = EndOfPage::new();
    for list in [&[OSMESA_FORMAT, OSMESA_RGBA as i32, 0][..], &[0][..]] {
        // SAFETY: a 0-terminated list.
        let ctx = unsafe { OSMesaCreateContextAttribs(guard.place(list), ptr::null_mut()) };
        assert!(!ctx.is_null());
        OSMesaDestroyContext(ctx);
    }
}

#[test]
fn arrays_are_read_only_as_far_as_their_name_says() {
    // glMaterialfv with a name it does not know read four values.
    let _cur = Current::new(true, true, false);
    let guard = EndOfPage::new();
    // SAFETY: one value, which is all these calls may read.
    unsafe {
        glMaterialfv(GL_FRONT, 0x1234, guard.place(&[1.0f32]));
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glMaterialiv(GL_FRONT, 0x1234, guard.place(&[1i32]));
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glMaterialfv(GL_FRONT, GL_SHININESS, guard.place(&[5.0f32]));
        glLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, guard.place(&[45.0f32]));
        glLightfv(GL_LIGHT0, 0x1234, guard.place(&[45.0f32]));
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE, guard.place(&[1.0f32]));
        glLightModelfv(0x1234, guard.place(&[1.0f32]));
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glLightiv(GL_LIGHT0, GL_SPOT_DIRECTION, guard.place(&[0i32, 0, -1]));
        glMaterialfv(GL_BACK, GL_COLOR_INDEXES, guard.place(&[1.0f32, 2.0, 3.0]));
        glClipPlane(GL_CLIP_PLANE0, guard.place(&[1.0f64, 0.0, 0.0, 0.5]));
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}
