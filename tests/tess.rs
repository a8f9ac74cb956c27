//! The GLU tessellator against SGI's: `c_tests/tess/trace.c` prints every
//! callback (primitives, vertices, edge flags, combined vertices with their
//! weights, errors) for a set of polygons; built against the system's GLU
//! (SGI's sample implementation, as Mesa ships it) and against softgl's,
//! the two traces must be identical line for line.

mod support;

use support::{Driver, Target};

#[test]
fn trace_matches_sgi_glu() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let sgi = support::glu_trace("tess/trace.c", Target::Mesa(Driver::Llvmpipe));
    let softgl = support::glu_trace("tess/trace.c", Target::Softgl);
    // The reference exercises what the trace is meant to cover.
    for needed in [
        "begin TRIANGLE_FAN",
        "begin TRIANGLE_STRIP",
        "begin TRIANGLES",
        "begin LINE_LOOP",
        "edge 0",
        "edge 1",
        "edge_data 1",
        "begin_data",
        "vd ",
        "combine c",
        "combine_data:",
        "error 100151", // GLU_TESS_MISSING_BEGIN_POLYGON
        "error 100152", // GLU_TESS_MISSING_BEGIN_CONTOUR
        "error 100153", // GLU_TESS_MISSING_END_POLYGON
        "error 100154", // GLU_TESS_MISSING_END_CONTOUR
        "error 100155", // GLU_TESS_COORD_TOO_LARGE
        "error 100156", // GLU_TESS_NEED_COMBINE_CALLBACK
        "error 100900", // GLU_INVALID_ENUM
        "error 100901", // GLU_INVALID_VALUE
        "error_data 100900",
    ] {
        assert!(sgi.contains(needed), "the reference trace lacks {needed:?}");
    }
    if let Some(d) = support::first_trace_difference(&sgi, &softgl) {
        panic!("{d}");
    }
}

#[test]
fn first_difference_finds_the_line() {
    assert_eq!(support::first_trace_difference("a\n  x\n", "a\n  x\n"), None);
    let d = support::first_trace_difference("a\n  x\nb\n  y\n", "a\n  x\nb\n  z\n").unwrap();
    assert!(
        d.contains("line 4") && d.contains("\"b\"") && d.contains("\"  z\""),
        "{d}"
    );
    assert!(
        support::first_trace_difference("a\n", "a\nb\n")
            .unwrap()
            .contains("<end>")
    );
}

#[test]
fn misuse_is_survived() {
    let source = support::c_tests_dir().join("tess/robust.c");
    let run = support::build_and_run(&source, Target::Softgl, &[]);
    assert!(run.success(), "softgl run failed: {}", run.describe());
    assert_eq!(
        run.stdout,
        "nulls ok\n\
         nan and infinity: errors reported\n\
         random 300: drawn\n\
         random 1000 without combined vertices: errors reported\n\
         re-entry: 8 vertices\n\
         done\n"
    );
}
