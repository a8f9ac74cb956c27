//! A batch of `GL_TRIANGLES` holds whole triangles (63 vertices) while the
//! entry points' fast path tests the batch's constant capacity (64): the
//! fast path leaves such a batch full, and the next vertex added another
//! way (the 64th `glVertex`, a display list's vertices, `glArrayElement`)
//! runs it first. Each triangle covers one pixel of its own: a vertex lost
//! or a triangle split shows in the picture and in the count of triangles
//! drawn from the batch's columns.
//!
//! One test in this file, so that its thread is the first to make a
//! context current and owns the fast slot (the fast path is taken).

mod scenes;

use scenes::{SIZE, current_context};
use softgl::abi::gl::*;
use softgl::ffi::boundary::with_current;
use softgl::ffi::gl::arrays::{glArrayElement, glColorPointer, glEnableClientState, glVertexPointer};
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor3ub, glVertex2i};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::lists::{glCallList, glEndList, glNewList};
use softgl::ffi::gl::matrix::{glLoadIdentity, glMatrixMode, glOrtho};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::{glClearColor, glDisable};
use softgl::ffi::osmesa::{OSMesaDestroyContext, OSMesaMakeCurrent};

/// Triangles drawn: immediate, from the list and by `glArrayElement`.
const TRIANGLES: usize = 150;
/// The list's triangles, called when the batch holds 63 vertices.
const LISTED: std::ops::Range<usize> = 21..31;
/// The triangles sent by `glArrayElement`, from a batch left full on.
const ELEMENTS: std::ops::Range<usize> = 63..75;

/// Triangle `t`'s corners and colour: a right triangle two pixels wide
/// over the centre of pixel (2(t mod 32), 2(t div 32)) alone.
fn triangle(t: usize) -> ([[i32; 2]; 3], [u8; 3]) {
    let (x, y) = (2 * (t % 32) as i32, 2 * (t / 32) as i32);
    let c = [(t * 7 % 256) as u8, (t * 13 % 256) as u8, (255 - t) as u8];
    ([[x, y], [x + 2, y], [x, y + 2]], c)
}

fn send(t: usize) {
    let (corners, c) = triangle(t);
    for [x, y] in corners {
        glColor3ub(c[0], c[1], c[2]);
        glVertex2i(x, y);
    }
}

/// The picture, and how many triangles were drawn from the columns.
fn render(scalar: bool) -> (Vec<u8>, u64) {
    let (ctx, buffer) = current_context();
    with_current("test", (), |os| os.gl.set_scalar_front_end(scalar));
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glNewList(1, GL_COMPILE);
    LISTED.for_each(send);
    glEndList();
    let (mut positions, mut colors): (Vec<i32>, Vec<u8>) = (Vec::new(), Vec::new());
    for t in ELEMENTS {
        let (corners, c) = triangle(t);
        positions.extend(corners.iter().flatten());
        colors.extend(std::iter::repeat_n(c, 3).flatten());
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_INT, 0, positions.as_ptr().cast());
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors.as_ptr().cast());
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    let mut t = 0;
    while t < TRIANGLES {
        if t == LISTED.start {
            glCallList(1);
            t = LISTED.end;
        } else if t == ELEMENTS.start {
            for i in 0..3 * ELEMENTS.len() {
                glArrayElement(i as i32);
            }
            t = ELEMENTS.end;
        } else {
            send(t);
            t += 1;
        }
    }
    glEnd();
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    let columns = with_current("test", 0, |os| os.gl.column_triangles());
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    (buffer, columns)
}

#[test]
fn batches_of_triangles_split_none_and_lose_no_vertex() {
    // Batches of 63 from the start: the list is called, and the array
    // elements begin, when the batch holds 63 vertices.
    assert_eq!(LISTED.start * 3, 63);
    assert_eq!((ELEMENTS.start - LISTED.end) * 3 % 63, 63 - LISTED.len() * 3);
    let (pixels, columns) = render(false);
    let (scalar_pixels, no_columns) = render(true);
    assert_eq!(no_columns, 0, "the scalar path drew from the columns");
    assert!(pixels == scalar_pixels, "the pictures differ");
    let lit = pixels.chunks_exact(4).filter(|p| p[..3] != [0, 0, 0]).count();
    assert_eq!(lit, TRIANGLES, "pixels drawn");
    for t in 0..TRIANGLES {
        let ([[x, y], ..], c) = triangle(t);
        let at = 4 * (y as usize * SIZE + x as usize);
        assert_eq!(pixels[at..at + 3], c, "triangle {t}'s pixel");
    }
    assert_eq!(columns, TRIANGLES as u64, "triangles drawn from the columns");
}
