//! What the per-vertex entry points record, whichever way they run: the
//! thread that owns the boundary's fast slot takes their fast path (the
//! attribute stored, the vertex stored into the open batch); another
//! thread, and the misuse report, take the full path. The same program is
//! run each way, its pixels, current attributes and errors compared with
//! each other and with what the GL says they are. One test in a process
//! of its own, so that its thread is the first to make a context current
//! (and so owns the fast slot).

mod scenes;

use std::ffi::c_void;

use scenes::Current;
use softgl::abi::gl::*;
use softgl::abi::types::*;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::*;
use softgl::ffi::gl::framebuffer::{glClear, glFinish, glReadPixels};
use softgl::ffi::gl::lighting::glLightModelfv;
use softgl::ffi::gl::lists::{glCallList, glEndList, glGenLists, glNewList};
use softgl::ffi::gl::matrix::{glLoadIdentity, glMatrixMode, glOrtho};
use softgl::ffi::gl::query::{glGetError, glGetFloatv};
use softgl::ffi::gl::state::{glClearColor, glDisable, glEnable};

const SIZE: usize = 32;

/// What a run shows: its pictures, current attributes and errors, in
/// order.
#[derive(Debug, Default, PartialEq)]
struct Record {
    pictures: Vec<Vec<u8>>,
    values: Vec<(&'static str, Vec<f32>)>,
    errors: Vec<(&'static str, GLenum)>,
}

impl Record {
    fn picture(&mut self) -> Vec<u8> {
        glFinish();
        let mut p = vec![0u8; SIZE * SIZE * 4];
        // SAFETY: room for SIZE × SIZE RGBA bytes.
        unsafe {
            glReadPixels(
                0,
                0,
                SIZE as i32,
                SIZE as i32,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                p.as_mut_ptr().cast::<c_void>(),
            )
        };
        self.pictures.push(p.clone());
        p
    }

    fn value(&mut self, what: &'static str, name: GLenum) -> Vec<f32> {
        let mut v = vec![-7.0f32; 4];
        // SAFETY: room for the 4 values of the current attributes asked for.
        unsafe { glGetFloatv(name, v.as_mut_ptr()) };
        let v = if name == GL_CURRENT_NORMAL { v[..3].to_vec() } else { v };
        self.values.push((what, v.clone()));
        v
    }

    fn error(&mut self, what: &'static str) -> GLenum {
        let e = glGetError();
        self.errors.push((what, e));
        e
    }
}

/// The colour of point `p` (one byte per channel, exact in 8 bits).
fn point_color(p: usize) -> [u8; 3] {
    [(p * 37 % 256) as u8, (p * 11 % 256) as u8, (255 - p % 256) as u8]
}

/// Point `p` at the centre of its own pixel, with its colour, through one
/// of several entry points (a different pair for each).
fn point(p: usize) {
    let [r, g, b] = point_color(p);
    let (x, y) = ((p % SIZE) as f32 + 0.5, (p / SIZE) as f32 + 0.5);
    let f = |c: u8| f32::from(c) / 255.0;
    match p % 4 {
        0 => {
            glColor3ub(r, g, b);
            glVertex2f(x, y);
        }
        1 => {
            glColor3f(f(r), f(g), f(b));
            glVertex3f(x, y, 0.0);
        }
        2 => {
            glColor4f(f(r), f(g), f(b), 1.0);
            let v = [x, y, 0.25];
            // SAFETY: three floats.
            unsafe { glVertex3fv(v.as_ptr()) };
        }
        _ => {
            let c = [r, g, b];
            // SAFETY: three bytes.
            unsafe { glColor3ubv(c.as_ptr()) };
            glVertex4f(2.0 * x, 2.0 * y, 0.0, 2.0);
        }
    }
}

/// Points `from..from + n`, each primitive of its own size (so that
/// batches fill, and the vertex that fills one, at every place).
fn points(from: usize, n: usize) {
    glBegin(GL_POINTS);
    for p in from..from + n {
        point(p);
    }
    glEnd();
}

/// Which of the points `drawn` the picture shows, and that it shows nothing
/// else.
fn check_points(picture: &[u8], drawn: &[usize], how: &str) {
    for p in 0..SIZE * SIZE {
        let px = &picture[p * 4..p * 4 + 3];
        let want = if drawn.contains(&p) { point_color(p) } else { [0; 3] };
        assert_eq!(px, want, "{how}: pixel {p}");
    }
}

/// The program: immediate-mode points of many batch sizes, attributes set
/// between vertices, after `glEnd` and outside any primitive, vertices
/// outside `glBegin`/`glEnd`, errors between `glBegin` and `glEnd`, and
/// display lists compiled (with and without execution) and called.
fn run() -> Record {
    let mut r = Record::default();
    let ortho = || {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
    };
    ortho();
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);

    // Primitives of sizes around the batch's capacity (64) and the scalar
    // threshold (4).
    let mut drawn = Vec::new();
    let mut from = 0;
    for n in [1, 3, 4, 5, 62, 63, 64, 65, 127, 128, 129] {
        points(from, n);
        drawn.extend(from..from + n);
        from += n;
    }
    let all = r.picture();
    check_points(&all, &drawn, "immediate points");
    assert_eq!(r.error("points"), GL_NO_ERROR);

    // The last colour of a primitive stays current after its glEnd, and a
    // colour set after glEnd becomes current.
    let [cr, cg, cb] = point_color(from - 1);
    let f = |c: u8| f32::from(c) / 255.0;
    assert_eq!(
        r.value("colour after glEnd", GL_CURRENT_COLOR),
        [f(cr), f(cg), f(cb), 1.0]
    );
    glColor4f(0.25, 0.5, 0.75, 0.125);
    assert_eq!(r.value("glColor4f outside", GL_CURRENT_COLOR), [0.25, 0.5, 0.75, 0.125]);
    glNormal3f(0.5, -0.25, 2.0);
    assert_eq!(r.value("glNormal3f outside", GL_CURRENT_NORMAL), [0.5, -0.25, 2.0]);
    glTexCoord2f(0.75, -1.5);
    assert_eq!(
        r.value("glTexCoord2f outside", GL_CURRENT_TEXTURE_COORDS),
        [0.75, -1.5, 0.0, 1.0]
    );

    // A vertex outside glBegin/glEnd draws nothing and is no error.
    glClear(GL_COLOR_BUFFER_BIT);
    point(5);
    glVertex2i(3, 3);
    check_points(&r.picture(), &[], "vertices outside glBegin");
    assert_eq!(r.error("vertex outside"), GL_NO_ERROR);

    // Attributes set between vertices, normals and coordinates included,
    // read back inside the primitive's state once it ends.
    glBegin(GL_POINTS);
    point(40);
    glNormal3f(0.0, 1.0, 0.0);
    glTexCoord2f(0.5, 0.25);
    point(41);
    glEnd();
    assert_eq!(r.value("normal inside", GL_CURRENT_NORMAL), [0.0, 1.0, 0.0]);
    assert_eq!(
        r.value("texcoord inside", GL_CURRENT_TEXTURE_COORDS),
        [0.5, 0.25, 0.0, 1.0]
    );
    check_points(&r.picture(), &[40, 41], "two points");

    // An error between glBegin and glEnd is recorded; the vertices around
    // it are drawn.
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    point(100);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    point(101);
    glEnd();
    assert_eq!(r.error("glClearColor inside"), GL_INVALID_OPERATION);
    check_points(&r.picture(), &[100, 101], "an error inside glBegin");

    // GL_COMPILE records without executing: nothing drawn, the current
    // colour kept; the list draws when called.
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(0.25, 0.5, 0.75, 0.125);
    let lists = glGenLists(2);
    assert_ne!(lists, 0);
    glNewList(lists, GL_COMPILE);
    points(200, 70);
    glEndList();
    check_points(&r.picture(), &[], "a list compiled");
    assert_eq!(
        r.value("colour after GL_COMPILE", GL_CURRENT_COLOR),
        [0.25, 0.5, 0.75, 0.125]
    );
    glCallList(lists);
    let listed: Vec<usize> = (200..270).collect();
    check_points(&r.picture(), &listed, "a list called");

    // GL_COMPILE_AND_EXECUTE draws as it records, and again when called.
    glClear(GL_COLOR_BUFFER_BIT);
    glNewList(lists + 1, GL_COMPILE_AND_EXECUTE);
    points(300, 66);
    glEndList();
    let executed: Vec<usize> = (300..366).collect();
    check_points(&r.picture(), &executed, "GL_COMPILE_AND_EXECUTE");
    let [cr, cg, cb] = point_color(365);
    assert_eq!(
        r.value("colour after GL_COMPILE_AND_EXECUTE", GL_CURRENT_COLOR),
        [f(cr), f(cg), f(cb), 1.0]
    );
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(lists + 1);
    check_points(&r.picture(), &executed, "GL_COMPILE_AND_EXECUTE called");
    assert_eq!(r.error("lists"), GL_NO_ERROR);

    // Lit points, their normals set between vertices (the batch keeps the
    // normal column): compared between the runs.
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let ambient = [0.2f32, 0.2, 0.2, 1.0];
    // SAFETY: four floats.
    unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient.as_ptr()) };
    glBegin(GL_POINTS);
    for p in 0..150 {
        let a = p as f32 * 0.05;
        glNormal3f(a.cos(), a.sin(), 0.5);
        let (x, y) = ((p % SIZE) as f32 + 0.5, (p / SIZE) as f32 + 0.5);
        glVertex2f(x, y);
    }
    glEnd();
    let lit = r.picture();
    assert!(lit.chunks(4).filter(|px| px[..3] != [0, 0, 0]).count() >= 150);
    glDisable(GL_LIGHTING);
    assert_eq!(r.error("lit"), GL_NO_ERROR);
    r
}

#[test]
fn every_path_of_the_per_vertex_calls_records_the_same() {
    // This thread is the first to make a context current: the fast path.
    let fast = {
        let _c = Current::new(SIZE, 16);
        run()
    };
    // Another thread, while this one keeps a context current (so the
    // fast slot stays this thread's): the full path, through thread-local
    // storage.
    let _held = Current::new(SIZE, 16);
    let other = std::thread::spawn(|| {
        let _c = Current::new(SIZE, 16);
        run()
    })
    .join()
    .unwrap();
    assert_eq!(fast, other, "the fast path and the thread-local path");
    // The misuse report on: the full path on this thread too.
    softgl::gl::diagnostics::set_enabled(true);
    let reported = {
        let _c = Current::new(SIZE, 16);
        run()
    };
    softgl::gl::diagnostics::set_enabled(false);
    assert_eq!(fast, reported, "the fast path and the report's path");
}
