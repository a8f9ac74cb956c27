//! OSMesa's present (glFinish, glFlush) copies the front buffer into the
//! caller's buffer, converted to its format and type, in the row order
//! `OSMESA_Y_UP` asks for, rows `OSMESA_ROW_LENGTH` pixels apart; a large
//! picture is copied by several threads. Random frames (a random clear
//! colour and triangles), every format and type OSMesa takes, row lengths
//! of the width and longer, both row orders, sizes below and above the
//! size at which the copy is split: the buffer must hold exactly what this
//! test computes from glReadPixels, the bytes past each row's pixels must
//! be untouched, and nothing may be written before the next flush. A flush
//! that shades copies each band as it is done (one small triangle: the
//! other bands are copied all the same); one with nothing to shade copies
//! the whole picture. With 1 and 2 threads, each in a child process (the
//! thread count is read once).

mod scenes;

use std::ptr;

use scenes::Rng;
use softgl::abi::gl::*;
use softgl::abi::osmesa::*;
use softgl::abi::types::*;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor4f, glVertex3f};
use softgl::ffi::gl::framebuffer::{glClear, glFinish, glFlush, glReadPixels};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::glClearColor;
use softgl::ffi::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent, OSMesaPixelStore};

/// Set in the child processes, to their thread count.
const CHILD: &str = "SOFTGL_OSMESA_PRESENT_CHILD";

/// What the untouched bytes of the caller's buffer hold.
const SENTINEL: u8 = 0xa5;

/// Every format and type OSMesa renders into, with its bytes per pixel.
const FORMATS: [(GLenum, GLenum, usize); 9] = [
    (OSMESA_RGBA, GL_UNSIGNED_BYTE, 4),
    (OSMESA_BGRA, GL_UNSIGNED_BYTE, 4),
    (OSMESA_ARGB, GL_UNSIGNED_BYTE, 4),
    (OSMESA_RGB, GL_UNSIGNED_BYTE, 3),
    (OSMESA_BGR, GL_UNSIGNED_BYTE, 3),
    (OSMESA_RGBA, GL_FLOAT, 16),
    (OSMESA_BGRA, GL_FLOAT, 16),
    (OSMESA_ARGB, GL_FLOAT, 16),
    (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2),
];

/// Sizes: small (one thread copies), and large enough for the copy to be
/// split, into equal and unequal runs of rows.
const SIZES: [(usize, usize); 4] = [(37, 23), (640, 420), (700, 401), (1024, 300)];

fn random_triangles(r: &mut Rng, n: usize) {
    glBegin(GL_TRIANGLES);
    for _ in 0..n {
        glColor4f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
        for _ in 0..3 {
            glVertex3f(r.f(-1.2, 1.2), r.f(-1.2, 1.2), 0.0);
        }
    }
    glEnd();
}

/// The front buffer as glReadPixels gives it: RGBA bytes, bottom row first.
fn read_back(w: usize, h: usize) -> Vec<u8> {
    let mut rgba = vec![0u8; w * h * 4];
    // SAFETY: the buffer holds w × h RGBA pixels (rows of 4·w bytes, which
    // the default pack alignment of 4 keeps together).
    unsafe {
        glReadPixels(
            0,
            0,
            w as i32,
            h as i32,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            rgba.as_mut_ptr().cast(),
        );
    }
    rgba
}

/// One pixel in the caller's format and type, as OSMesa defines them.
fn pixel(format: GLenum, ty: GLenum, [r, g, b, a]: [u8; 4]) -> Vec<u8> {
    let order = match format {
        OSMESA_RGBA => vec![r, g, b, a],
        OSMESA_BGRA => vec![b, g, r, a],
        OSMESA_ARGB => vec![a, r, g, b],
        OSMESA_RGB => vec![r, g, b],
        OSMESA_BGR => vec![b, g, r],
        OSMESA_RGB_565 => {
            let v = u16::from(r >> 3) << 11 | u16::from(g >> 2) << 5 | u16::from(b >> 3);
            return v.to_ne_bytes().to_vec();
        }
        _ => unreachable!("not an OSMesa format"),
    };
    match ty {
        GL_FLOAT => order
            .iter()
            .flat_map(|&c| (f32::from(c) / 255.0).to_ne_bytes())
            .collect(),
        _ => order,
    }
}

/// The caller's buffer after a present of `rgba` (a w × h read-back), its
/// rows `stride` bytes apart, bottom row first when `y_up`.
fn expected(
    rgba: &[u8],
    (w, h): (usize, usize),
    (format, ty, bpp): (GLenum, GLenum, usize),
    stride: usize,
    y_up: bool,
) -> Vec<u8> {
    let mut out = vec![SENTINEL; stride * h];
    for y in 0..h {
        let row = if y_up { y } else { h - 1 - y };
        for x in 0..w {
            let i = (y * w + x) * 4;
            let px = pixel(format, ty, [rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]]);
            let at = row * stride + x * bpp;
            out[at..at + bpp].copy_from_slice(&px);
        }
    }
    out
}

/// Case `case`: a random frame presented by glFinish into a caller's buffer,
/// then a further triangle, presented only by the glFlush after it.
fn run_case(case: usize, r: &mut Rng) {
    let (format, ty, bpp) = FORMATS[case % FORMATS.len()];
    let (w, h) = SIZES[(case / FORMATS.len() + case) % SIZES.len()];
    let row_length = if r.pick(2) == 0 { 0 } else { w + r.pick(13) };
    let y_up = r.pick(2) == 0;
    let stride = row_length.max(w) * bpp;
    let what = format!("case {case}: format {format:#x} type {ty:#x} {w}×{h} row length {row_length} y_up {y_up}");

    let ctx = OSMesaCreateContextExt(format, 16, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null(), "{what}");
    // Room for whole floats whatever the format.
    let mut buffer = vec![0u32; (stride * h).div_ceil(4)];
    let bytes = |buffer: &[u32]| bytemuck::cast_slice::<u32, u8>(buffer)[..stride * h].to_vec();
    bytemuck::cast_slice_mut::<u32, u8>(&mut buffer).fill(SENTINEL);
    let made = OSMesaMakeCurrent(ctx, buffer.as_mut_ptr().cast(), ty, w as i32, h as i32);
    assert_eq!(made, GL_TRUE, "{what}");
    OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length as GLint);
    OSMesaPixelStore(OSMESA_Y_UP, GLint::from(y_up));

    glClearColor(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let n = 1 + r.pick(60);
    random_triangles(r, n);
    glFinish();
    let first = bytes(&buffer);
    let want = expected(&read_back(w, h), (w, h), (format, ty, bpp), stride, y_up);
    assert!(first == want, "{what}: the buffer after glFinish");

    // Drawing and reading back do not present; the next flush does.
    random_triangles(r, 3);
    let rgba = read_back(w, h);
    assert!(bytes(&buffer) == first, "{what}: written before the flush");
    glFlush();
    let want = expected(&rgba, (w, h), (format, ty, bpp), stride, y_up);
    assert!(bytes(&buffer) == want, "{what}: the buffer after glFlush");

    // A flush that shades one small triangle and no clear: the bands it
    // does not touch are copied too.
    glBegin(GL_TRIANGLES);
    glColor4f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
    let (x, y) = (r.f(-1.0, 0.9), r.f(-1.0, 0.9));
    for (dx, dy) in [(0.0, 0.0), (0.1, 0.0), (0.0, 0.1)] {
        glVertex3f(x + dx, y + dy, 0.0);
    }
    glEnd();
    glFinish();
    let want = expected(&read_back(w, h), (w, h), (format, ty, bpp), stride, y_up);
    assert!(
        bytes(&buffer) == want,
        "{what}: the buffer after a glFinish of one triangle"
    );
    assert_eq!(glGetError(), GL_NO_ERROR, "{what}");
    OSMesaDestroyContext(ctx);
}

#[test]
fn present_writes_the_callers_format_rows_and_order() {
    if std::env::var_os(CHILD).is_some() {
        let mut r = Rng(0x51ed_270b_27c3_4a1f);
        for case in 0..3 * FORMATS.len() * SIZES.len() / 2 {
            run_case(case, &mut r);
        }
        return;
    }
    scenes::run_in_children_with_1_and_2_threads("present_writes_the_callers_format_rows_and_order", CHILD, &[]);
}
