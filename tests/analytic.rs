//! Cases where both Mesa drivers are wrong, checked against the OpenGL
//! equations instead (the expected values are worked out in each C file's
//! header comment).

mod support;

use support::Target;

fn output_of(program: &str) -> String {
    let src = support::c_tests_dir().join("analytic").join(format!("{program}.c"));
    let out = support::build_and_run(&src, Target::Softgl, &[]);
    assert!(out.success(), "{program}: {}", out.describe());
    out.stdout
}

#[test]
fn back_face_colour_material_set_inside_begin_end() {
    // 0.15 ambient (38) plus the tracked diffuse colour at n.l = 1.
    assert_eq!(output_of("color_material_back"), "pass0 255 38 38\npass1 38 38 255\n");
}
