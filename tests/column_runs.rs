//! Runs of triangles drawn from the vertex batch's columns
//! (`RasterSetup::quick_run`): the state's look-ups made once a run, the
//! scene's room counted, the run's length found from the batch's bits.
//! More triangles than a scene holds, of a pixel or two each, overlapping,
//! both windings in every run, with a stencil state of its own for each
//! face (two fragment states alternating), some covering no pixel centre:
//! the picture and the stencil buffer against the scalar path's, and the
//! triangles drawn from the columns counted.
//!
//! One test in this file, so that its thread is the first to make a
//! context current and owns the fast slot (the fast path is taken).

mod scenes;

use scenes::{Rng, SIZE};
use softgl::abi::gl::*;
use softgl::abi::glext_ext::GL_STENCIL_TEST_TWO_SIDE_EXT;
use softgl::abi::osmesa::OSMESA_RGBA;
use softgl::ffi::boundary::with_current;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor3ub, glVertex2i};
use softgl::ffi::gl::framebuffer::{glClear, glFinish, glReadPixels};
use softgl::ffi::gl::matrix::{glLoadIdentity, glMatrixMode, glOrtho};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::{glClearColor, glDisable, glEnable};
use softgl::ffi::glext::stencil::{glStencilFuncSeparateATI, glStencilOpSeparateATI};
use softgl::ffi::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};

/// Triangles drawn: more than a scene holds (8192), so that one is handed
/// to be shaded in the middle of a run.
const TRIANGLES: usize = 20_000;
/// Vertices a `glBegin`/`glEnd`: whole batches of triangles (63
/// vertices), then a part of one, so that runs end at a primitive's end
/// too.
const PRIMITIVE: usize = 3 * 500;

/// The picture, the stencil buffer and how many triangles were drawn from
/// the columns.
fn render(scalar: bool) -> (Vec<u8>, Vec<u8>, u64) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buffer = vec![0u8; SIZE * SIZE * 4];
    let (w, h) = (SIZE as i32, SIZE as i32);
    assert_eq!(
        OSMesaMakeCurrent(ctx, buffer.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h),
        GL_TRUE
    );
    with_current("test", (), |os| os.gl.set_scalar_front_end(scalar));
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // Front faces draw always and count themselves in the stencil; back
    // faces draw only where no front face has yet.
    glEnable(GL_STENCIL_TEST);
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    glStencilFuncSeparateATI(GL_ALWAYS, GL_EQUAL, 0, 0xff);
    glStencilOpSeparateATI(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR);
    glStencilOpSeparateATI(GL_BACK, GL_KEEP, GL_KEEP, GL_KEEP);
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    let mut rng = Rng(7);
    glBegin(GL_TRIANGLES);
    for t in 0..TRIANGLES {
        if t > 0 && 3 * t % PRIMITIVE == 0 {
            glEnd();
            glBegin(GL_TRIANGLES);
        }
        // Corners within two pixels of a point: many cover one centre or
        // two, some none; either winding.
        let (x, y) = (rng.pick(SIZE) as i32, rng.pick(SIZE) as i32);
        for _ in 0..3 {
            glColor3ub(rng.next() as u8, rng.next() as u8, rng.next() as u8);
            glVertex2i(x + rng.pick(3) as i32, y + rng.pick(3) as i32);
        }
    }
    glEnd();
    glFinish();
    let mut stencil = vec![0u8; SIZE * SIZE];
    // SAFETY: the buffer holds SIZE × SIZE bytes, a stencil index each.
    unsafe {
        glReadPixels(
            0,
            0,
            w,
            h,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            stencil.as_mut_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_NO_ERROR);
    let columns = with_current("test", 0, |os| os.gl.column_triangles());
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    (buffer, stencil, columns)
}

#[test]
fn runs_of_column_triangles_give_the_bytes_of_the_scalar_path() {
    let (pixels, stencil, columns) = render(false);
    let (scalar_pixels, scalar_stencil, no_columns) = render(true);
    assert_eq!(no_columns, 0, "the scalar path drew from the columns");
    assert!(pixels == scalar_pixels, "the pictures differ");
    assert!(stencil == scalar_stencil, "the stencil buffers differ");
    // Both faces drew, and the fronts overlapped.
    assert!(stencil.iter().any(|&s| s > 1), "no pixel drawn twice by front faces");
    let background = pixels.chunks_exact(4).filter(|p| p[..3] == [26, 26, 26]).count();
    assert!(background < SIZE * SIZE / 4, "{background} pixels not drawn");
    // Every triangle but those of a batch's last few vertices (taken one
    // by one) from the columns.
    assert!(
        columns > (TRIANGLES * 9 / 10) as u64,
        "{columns} triangles drawn from the columns"
    );
}
