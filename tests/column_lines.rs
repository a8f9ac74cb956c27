//! Line primitives held whole in the vertex batch (a `glBegin`/`glEnd`
//! each, as a wire frame draws its loops) go from the batch's columns to
//! the rasterizer when none of their vertices needs clipping: no vertex is
//! written out and nothing is assembled. They must write exactly what the
//! assembled segments write. Random scenes of runs of line primitives
//! (`GL_LINES` of odd and even counts, strips, loops of one vertex and
//! more) between state changes, with vertices outside the view volume at
//! times (clipped: assembled), near the buffer's edges (drawn at once),
//! w ≠ 1, one colour or several, flat and smooth, either provoking vertex,
//! lit (a directional light: one normal gives one colour) or not, with a
//! colour sum of a secondary colour, depth tests and masks, are drawn with
//! the batched front end and the scalar one; the colour and depth buffers
//! must be the same bytes, with 1 and 2 threads (each in a child process:
//! the thread count is read once).

mod scenes;

use scenes::Rng;
use softgl::abi::gl::*;
use softgl::abi::glext::{GL_COLOR_SUM, GL_FIRST_VERTEX_CONVENTION_EXT, GL_LAST_VERTEX_CONVENTION_EXT};
use softgl::abi::types::GLint;
use softgl::ffi::boundary::with_current;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor3f, glNormal3f, glVertex4f};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::lighting::{glLightModeli, glLightfv, glMaterialfv};
use softgl::ffi::gl::matrix::{glLoadIdentity, glMatrixMode, glOrtho};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::{glClearColor, glColorMask, glDepthFunc, glDepthMask, glDisable, glEnable, glShadeModel};
use softgl::ffi::glext::attribs::glSecondaryColor3f;
use softgl::ffi::glext::provoking_vertex::glProvokingVertexEXT;

/// Bands of 16 rows (4 KiB rows), five and a half of them.
const WIDTH: usize = 1024;
const HEIGHT: usize = 88;

/// Set in the child processes, to their thread count.
const CHILD: &str = "SOFTGL_COLUMN_LINES_CHILD";

/// A vertex near `near` (or anywhere), on pixel centres and edges at
/// times; now and then outside the view volume (beyond the buffer or the
/// far plane) or within two pixels of an edge.
fn random_vertex(r: &mut Rng, near: Option<(f32, f32)>) -> [f32; 3] {
    let (x, y) = match near {
        Some((x, y)) if r.chance(0.8) => (x + r.f(-12.0, 12.0), y + r.f(-12.0, 12.0)),
        _ => (r.f(3.0, WIDTH as f32 - 3.0), r.f(3.0, HEIGHT as f32 - 3.0)),
    };
    let snap = |v: f32, r: &mut Rng| match r.pick(4) {
        0 => v.floor() + 0.5,
        1 => v.floor(),
        _ => v,
    };
    let (mut x, mut y) = (
        snap(x, r).clamp(0.5, WIDTH as f32 - 0.5),
        snap(y, r).clamp(0.5, HEIGHT as f32 - 0.5),
    );
    let mut z = r.f(-0.9, 0.9);
    match r.pick(40) {
        0 => x = -5.0,
        1 => y = HEIGHT as f32 + 4.0,
        2 => z = 1.5,
        3 => y = r.f(0.0, 1.5),
        _ => {}
    }
    [x, y, z]
}

/// The state of a run of primitives: shading, provoking vertex, lighting,
/// colour sum, depth.
fn random_state(r: &mut Rng) -> bool {
    glShadeModel(if r.chance(0.4) { GL_FLAT } else { GL_SMOOTH });
    glProvokingVertexEXT(if r.chance(0.3) {
        GL_FIRST_VERTEX_CONVENTION_EXT
    } else {
        GL_LAST_VERTEX_CONVENTION_EXT
    });
    let lit = r.chance(0.3);
    if lit {
        glEnable(GL_LIGHTING);
    } else {
        glDisable(GL_LIGHTING);
    }
    if r.chance(0.2) {
        glEnable(GL_COLOR_SUM);
    } else {
        glDisable(GL_COLOR_SUM);
    }
    glLightModeli(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        if r.chance(0.3) {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        } as GLint,
    );
    glDepthFunc(if r.chance(0.5) { GL_LESS } else { GL_LEQUAL });
    glDepthMask(r.flag(0.7));
    if r.chance(0.15) {
        glDisable(GL_DEPTH_TEST);
    } else {
        glEnable(GL_DEPTH_TEST);
    }
    if r.chance(0.1) {
        glColorMask(r.flag(0.8), r.flag(0.8), r.flag(0.8), GL_TRUE);
    } else {
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    lit
}

/// A line primitive: one colour, normal and secondary colour (binned when
/// inside), or several.
fn random_primitive(r: &mut Rng) {
    let mode = [GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP][r.pick(3)];
    let count = if r.chance(0.1) { 1 + r.pick(2) } else { 2 + r.pick(7) };
    let one = r.chance(0.8);
    let (color, normal, secondary) = (r.color(), r.color(), r.color());
    glBegin(mode);
    let mut at = None;
    for _ in 0..count {
        let (c, n, s) = if one {
            (color, normal, secondary)
        } else {
            (r.color(), r.color(), r.color())
        };
        glColor3f(c[0], c[1], c[2]);
        glNormal3f(n[0] - 0.5, n[1] - 0.5, n[2] + 0.1);
        glSecondaryColor3f(s[0], s[1], s[2]);
        let [x, y, z] = random_vertex(r, at);
        at = Some((x, y));
        // The same place at w = 2 now and then (a 1/w of ½).
        let w = if r.chance(0.05) { 2.0 } else { 1.0 };
        glVertex4f(x * w, y * w, z * w, w);
    }
    glEnd();
}

/// Scene `seed` drawn with the batched front end (`scalar` false) or the
/// scalar one: the colour buffer, the depth buffer and the line primitives
/// drawn from the batch's columns.
fn render(seed: u64, scalar: bool) -> (Vec<u8>, Vec<u32>, u64) {
    let current = scenes::Current::sized(WIDTH, HEIGHT, 24);
    with_current("test", (), |os| os.gl.set_scalar_front_end(scalar));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH as f64, 0.0, HEIGHT as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    let direction = [0.3f32, 0.5, 0.8, 0.0];
    let white = [1.0f32, 1.0, 1.0, 1.0];
    let specular = [0.6f32, 0.5, 0.4, 1.0];
    // SAFETY: each array holds the four floats the names take.
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, direction.as_ptr());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white.as_ptr());
        glLightfv(GL_LIGHT0, GL_SPECULAR, white.as_ptr());
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular.as_ptr());
    }
    glEnable(GL_LIGHT0);
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    for _ in 0..12 {
        random_state(&mut r);
        // A run of primitives with nothing changed in between: they are
        // held in the batch together.
        for _ in 0..40 {
            random_primitive(&mut r);
        }
    }
    glFinish();
    let depth = scenes::read_depth(WIDTH, HEIGHT);
    assert_eq!(glGetError(), GL_NO_ERROR, "seed {seed}");
    let columns = with_current("test", 0, |os| os.gl.column_line_primitives());
    (current.pixels().to_vec(), depth, columns)
}

fn compare_scenes() {
    let mut columns_total = 0;
    for seed in 0..40 {
        let (pixels, depth, columns) = render(seed, false);
        let (scalar_pixels, scalar_depth, none) = render(seed, true);
        assert_eq!(none, 0, "seed {seed}: the scalar front end drew from columns");
        scenes::assert_same_buffers(seed, (&pixels, &depth), (&scalar_pixels, &scalar_depth));
        columns_total += columns;
    }
    // Most primitives are drawn from the columns (those with a vertex
    // outside, about one in eight, are assembled; so are those split
    // between two batches).
    assert!(
        columns_total > 10_000,
        "only {columns_total} primitives from the columns"
    );
}

#[test]
fn line_primitives_from_the_batch_write_what_assembled_ones_write() {
    if std::env::var_os(CHILD).is_some() {
        compare_scenes();
        return;
    }
    // Every flush on the threads, however small.
    scenes::run_in_children_with_1_and_2_threads(
        "line_primitives_from_the_batch_write_what_assembled_ones_write",
        CHILD,
        &[("SOFTGL_THREAD_WORK", "0")],
    );
}
