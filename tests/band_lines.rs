//! Width-1 line segments of one colour drawn inside the buffer are binned
//! into the scene's bands and walked there, in drawing order with the
//! band's triangles; they must write exactly what drawing each segment at
//! once writes. Random scenes of segments (many across band boundaries,
//! steep and shallow, on pixel centres and edges), strips and loops, flat
//! and smooth colours, lines of several colours (drawn at once), and
//! triangles over the same pixels, with depth testing (`GL_LESS`,
//! `GL_LEQUAL`, with and without depth writes) and colour masks changed
//! between primitives, are drawn with the batched front end (which bins)
//! and the scalar one (which draws each segment at once); the colour and
//! depth buffers must be the same bytes, with 1 and 2 threads (each in a
//! child process: the thread count is read once).

mod scenes;

use scenes::Rng;
use softgl::abi::gl::*;
use softgl::ffi::boundary::with_current;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor3f, glVertex3f};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::matrix::{glLoadIdentity, glMatrixMode, glOrtho};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::{glClearColor, glColorMask, glDepthFunc, glDepthMask, glDisable, glEnable, glShadeModel};

/// 4 KiB rows: bands of 16 rows, five and a half of them.
const WIDTH: usize = 1024;
const HEIGHT: usize = 88;
const BAND: f32 = 16.0;

/// Set in the child processes, to their thread count.
const CHILD: &str = "SOFTGL_BAND_LINES_CHILD";

/// A y near a band boundary, or anywhere.
fn random_y(r: &mut Rng) -> f32 {
    if r.chance(0.6) {
        let boundary = (1 + r.pick(5)) as f32 * BAND;
        boundary + r.f(-3.0, 3.0)
    } else {
        r.f(2.5, HEIGHT as f32 - 2.5)
    }
}

/// A position in window coordinates (the projection is the window's):
/// on pixel centres and edges at times, within 2 pixels of the edges too.
fn random_point(r: &mut Rng, near: Option<(f32, f32)>) -> (f32, f32) {
    let (x, y) = match near {
        Some((x, y)) if r.chance(0.8) => {
            let reach = if r.chance(0.2) { 60.0 } else { 8.0 };
            (x + r.f(-reach, reach), y + r.f(-reach, reach))
        }
        _ => (r.f(1.0, WIDTH as f32 - 1.0), random_y(r)),
    };
    let snap = |v: f32, r: &mut Rng| match r.pick(4) {
        0 => v.floor() + 0.5,
        1 => v.floor(),
        _ => v,
    };
    let (x, y) = (snap(x, r), snap(y, r));
    (x.clamp(0.5, WIDTH as f32 - 0.5), y.clamp(0.5, HEIGHT as f32 - 0.5))
}

/// One primitive with random state: a triangle, or a line primitive whose
/// vertices share one colour (binned), are flat shaded (binned) or differ
/// (drawn at once).
fn random_primitive(r: &mut Rng) {
    match r.pick(10) {
        0 => glDepthFunc(if r.chance(0.5) { GL_LESS } else { GL_LEQUAL }),
        1 => glDepthMask(r.flag(0.7)),
        2 if r.chance(0.3) => glColorMask(r.flag(0.8), r.flag(0.8), r.flag(0.8), GL_TRUE),
        3 if r.chance(0.2) => glDisable(GL_DEPTH_TEST),
        4 => glEnable(GL_DEPTH_TEST),
        _ => {}
    }
    glShadeModel(if r.chance(0.3) { GL_FLAT } else { GL_SMOOTH });
    let z = |r: &mut Rng| r.f(-0.9, 0.9);
    if r.chance(0.2) {
        glBegin(GL_TRIANGLES);
        let c = random_point(r, None);
        for _ in 0..3 {
            glColor3f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
            let (x, y) = random_point(r, Some(c));
            glVertex3f(x, y, z(r));
        }
        glEnd();
        return;
    }
    let mode = [GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP][r.pick(3)];
    let one_color = r.chance(0.8);
    let color = [r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0)];
    glBegin(mode);
    let mut at = random_point(r, None);
    for _ in 0..2 + r.pick(5) {
        if one_color {
            glColor3f(color[0], color[1], color[2]);
        } else {
            glColor3f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
        }
        at = match r.pick(4) {
            // Vertical and horizontal ones, across boundaries.
            0 => (at.0, random_y(r)),
            1 => (random_point(r, Some(at)).0, at.1),
            _ => random_point(r, Some(at)),
        };
        glVertex3f(at.0, at.1, z(r));
    }
    glEnd();
}

/// Scene `seed` drawn with the batched front end (`scalar` false) or the
/// scalar one: the colour buffer, the depth buffer and the segments binned.
fn render(seed: u64, scalar: bool) -> (Vec<u8>, Vec<u32>, u64) {
    let current = scenes::Current::sized(WIDTH, HEIGHT, 24);
    with_current("test", (), |os| os.gl.set_scalar_front_end(scalar));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH as f64, 0.0, HEIGHT as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    for _ in 0..400 {
        random_primitive(&mut r);
    }
    glFinish();
    let depth = scenes::read_depth(WIDTH, HEIGHT);
    assert_eq!(glGetError(), GL_NO_ERROR, "seed {seed}");
    let binned = with_current("test", 0, |os| os.gl.binned_lines());
    (current.pixels().to_vec(), depth, binned)
}

fn compare_scenes() {
    let mut binned_total = 0;
    for seed in 0..60 {
        let (pixels, depth, binned) = render(seed, false);
        let (scalar_pixels, scalar_depth, none) = render(seed, true);
        assert_eq!(none, 0, "seed {seed}: the scalar front end binned segments");
        scenes::assert_same_buffers(seed, (&pixels, &depth), (&scalar_pixels, &scalar_depth));
        binned_total += binned;
    }
    // Most segments are binned (four in five primitives are lines, four
    // in five of those of one colour, some of the segments near an edge).
    assert!(binned_total > 20_000, "only {binned_total} segments binned");
}

#[test]
fn binned_lines_write_what_lines_drawn_at_once_write() {
    if std::env::var_os(CHILD).is_some() {
        compare_scenes();
        return;
    }
    // Every flush on the threads, however small.
    scenes::run_in_children_with_1_and_2_threads(
        "binned_lines_write_what_lines_drawn_at_once_write",
        CHILD,
        &[("SOFTGL_THREAD_WORK", "0")],
    );
}
