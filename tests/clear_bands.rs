//! A `glClear` made before anything is drawn is done by the bands as they
//! shade; it must write exactly what a clear done at once writes. Random
//! sequences of clears (scissor on and off, colour and depth masks, colour,
//! depth or both, clear values), triangles (a full scene's worth at times,
//! so that a clear is recorded while a batch is shaded beside the program),
//! read-backs and clears after drawing are run twice: as they are, and
//! with `GL_STENCIL_BUFFER_BIT` added to every clear on a context without
//! a stencil buffer (a clear of no buffer, which takes the immediate way).
//! Every read-back and the final picture must be the same bytes, with 1
//! and 2 threads (each in a child process: the thread count is read once).

mod scenes;

use scenes::Rng;
use softgl::abi::gl::*;
use softgl::abi::types::*;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor3f, glVertex3f};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::{
    glClearColor, glClearDepth, glColorMask, glDepthFunc, glDepthMask, glDisable, glEnable, glScissor,
};

/// Wide enough for bands of 32 rows, tall enough for several of them (the
/// last one short).
const WIDTH: usize = 512;
const HEIGHT: usize = 200;

/// Triangles in a full scene (`scene::MAX_TRIANGLES`).
const FULL_SCENE: usize = 8192;

/// Set in the child processes, to their thread count.
const CHILD: &str = "SOFTGL_CLEAR_BANDS_CHILD";

fn random_triangle(r: &mut Rng) {
    glColor3f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
    for _ in 0..3 {
        glVertex3f(r.f(-1.2, 1.2), r.f(-1.2, 1.2), r.f(-1.0, 1.0));
    }
}

/// A clear with random state: scissor, masks, values, buffers.
fn random_clear(r: &mut Rng, extra: GLbitfield) {
    if r.chance(0.5) {
        glEnable(GL_SCISSOR_TEST);
        // Boxes partly or wholly outside the buffer too.
        let (x, y) = (r.pick(WIDTH + 40) as i32 - 20, r.pick(HEIGHT + 40) as i32 - 20);
        glScissor(x, y, r.pick(WIDTH) as i32, r.pick(HEIGHT) as i32);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    match r.pick(3) {
        0 => glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE),
        1 => glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE),
        _ => glColorMask(r.flag(0.5), r.flag(0.5), r.flag(0.5), r.flag(0.5)),
    }
    glDepthMask(r.flag(0.8));
    glClearColor(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
    glClearDepth(f64::from(r.f(0.0, 1.0)));
    let mask = [
        GL_COLOR_BUFFER_BIT,
        GL_DEPTH_BUFFER_BIT,
        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
        0,
    ][r.pick(4)];
    glClear(mask | extra);
}

/// The colour and depth planes, as glReadPixels gives them.
fn read_back() -> Vec<u8> {
    glDisable(GL_SCISSOR_TEST);
    let mut color: Vec<u8> = scenes::read_pixels(WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, 4);
    color.extend(scenes::read_depth(WIDTH, HEIGHT).iter().flat_map(|d| d.to_le_bytes()));
    color
}

/// Runs sequence `seed` on a new context; `immediate` adds the stencil bit
/// to every clear. Returns every read-back and the presented picture.
fn run(seed: u64, immediate: bool) -> Vec<Vec<u8>> {
    let extra = if immediate { GL_STENCIL_BUFFER_BIT } else { 0 };
    let current = scenes::Current::sized(WIDTH, HEIGHT, 24);
    let mut r = Rng(seed);
    let mut reads = Vec::new();
    for _ in 0..40 {
        match r.pick(10) {
            0..=3 => random_clear(&mut r, extra),
            4..=6 => {
                if r.chance(0.6) {
                    glEnable(GL_DEPTH_TEST);
                    glDepthFunc([GL_LESS, GL_ALWAYS, GL_GREATER][r.pick(3)]);
                } else {
                    glDisable(GL_DEPTH_TEST);
                }
                glColorMask(r.flag(0.8), r.flag(0.8), r.flag(0.8), GL_TRUE);
                glDepthMask(r.flag(0.8));
                glDisable(GL_SCISSOR_TEST);
                glBegin(GL_TRIANGLES);
                for _ in 0..1 + r.pick(20) {
                    random_triangle(&mut r);
                }
                glEnd();
            }
            7 => {
                // A full scene, handed over as its last triangle is binned:
                // a clear right after it is recorded while it is shaded.
                glDisable(GL_DEPTH_TEST);
                glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
                glBegin(GL_TRIANGLES);
                for i in 0..FULL_SCENE {
                    let x = (i % 64) as f32 / 32.0 - 1.0;
                    let y = (i / 64) as f32 / 64.0 - 1.0;
                    glColor3f(r.f(0.0, 1.0), 0.5, (i % 7) as f32 / 7.0);
                    glVertex3f(x, y, 0.0);
                    glVertex3f(x + 0.05, y, 0.5);
                    glVertex3f(x, y + 0.05, -0.5);
                }
                glEnd();
                random_clear(&mut r, extra);
            }
            _ => reads.push(read_back()),
        }
    }
    glFinish();
    reads.push(read_back());
    assert_eq!(glGetError(), GL_NO_ERROR);
    reads.push(current.pixels().to_vec());
    reads
}

/// The comparison, in a child process with its thread count.
fn compare_sequences() {
    for seed in 1..=24u64 {
        let banded = run(seed * 0x9e37_79b9, false);
        let immediate = run(seed * 0x9e37_79b9, true);
        assert_eq!(banded.len(), immediate.len());
        for (i, (a, b)) in banded.iter().zip(&immediate).enumerate() {
            assert!(
                a == b,
                "sequence {seed}: read-back {i} differs from the immediate clears'"
            );
        }
    }
}

#[test]
fn clears_in_the_bands_write_what_immediate_clears_write() {
    if std::env::var_os(CHILD).is_some() {
        compare_sequences();
        return;
    }
    // Every flush on the threads, however small.
    scenes::run_in_children_with_1_and_2_threads(
        "clears_in_the_bands_write_what_immediate_clears_write",
        CHILD,
        &[("SOFTGL_THREAD_WORK", "0")],
    );
}
