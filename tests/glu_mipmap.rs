//! GLU's image scaling and mipmap builders against SGI's:
//! `c_tests/glu/mipmap.c` prints the bytes `gluScaleImage` writes and the
//! levels `gluBuild1DMipmaps`, `gluBuild2DMipmaps`, `gluBuild3DMipmaps` and
//! the `*MipmapLevels` forms (1D, 2D and 3D) upload (read back from the
//! texture), for many sizes, formats, types and pixel-store modes, and the
//! error codes of bad arguments.
//! Built against the system's GLU (SGI's sample implementation, as Mesa
//! ships it) over Mesa and against softgl, the two listings must be
//! identical byte for byte.

mod support;

use support::{Driver, Target};

fn listing(target: Target) -> String {
    let source = support::c_tests_dir().join("glu/mipmap.c");
    let run = support::build_and_run(&source, target, &[]);
    assert!(run.success(), "{} run failed: {}", target.name(), run.describe());
    run.stdout
}

#[test]
fn builders_match_sgi_glu() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let sgi = listing(Target::Mesa(Driver::Llvmpipe));
    let softgl = listing(Target::Softgl);
    // The reference covers what the listing is meant to: scaling every way,
    // levels of each builder, and the errors.
    for needed in [
        "scale 1908 1401->1401 4x4->2x2: 0 ",
        "scale 1907 1406->1406",
        "scale 1908 8033->8367",
        "build2d 1908 1401 13x7: 0",
        "  level 3 1x1 ",
        "build2dlevels 1908 1401 4x4 0 2 1: 100901",
        "build1d 1908 1401 13: 0",
        "build3dlevels 1908 1401 2x8x4 0 0 3: 0",
        "  level 3 1x1x1 ",
        "build3dlevels 1908 8033 4x4x2 0 0 2: 0",
        "build3dlevels errors 100901 100900 100900 100904 100901 100901",
        "build3d 1908 1401 5x3x6: 0",
        "build3d 1908 1401 3x3x3: 0",
        "build3d 1908 1406 6x2x5: 0",
        "build3d 1908 1401 3x2x4: 0",
        "  level 3 1x1x1 ",
        "build3d errors 100901 100901 100900 100900 100904",
        "scale errors 100901 0 100900 100904 100904",
        "build2d errors 100901 100900 100900 100900 100904",
        "unpack alignment restored 4",
        "gl error 0",
    ] {
        assert!(sgi.contains(needed), "the reference listing lacks {needed:?}");
    }
    let (mut s, mut o) = (sgi.lines(), softgl.lines());
    for n in 1.. {
        match (s.next(), o.next()) {
            (None, None) => break,
            (a, b) if a == b => {}
            (a, b) => panic!(
                "line {n}: SGI GLU prints {:?}, softgl {:?}",
                a.unwrap_or("<end>"),
                b.unwrap_or("<end>")
            ),
        }
    }
}
