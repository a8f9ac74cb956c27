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

#[test]
fn enabling_colour_material_tracks_the_current_colour_at_once() {
    assert_eq!(
        output_of("color_material_enable"),
        "enabled diffuse 1.000 begin 255 arrays 255\ncoloured diffuse 0.250 begin 64 arrays 64\n"
    );
}

#[test]
fn pop_attrib_restores_the_clip_plane_clipping_uses() {
    assert_eq!(
        output_of("clip_plane_pop"),
        "mask 1000 lit 255 valid 1 plane 1\nmask 3000 lit 255 valid 1 plane 1\nmask ffffffff lit 255 valid 1 plane 1\n"
    );
}

#[test]
fn pixel_rectangles_and_bitmaps_take_each_units_raster_texcoords() {
    assert_eq!(
        output_of("raster_texcoords"),
        "pixels 60 100 130\npixels_unit1_alone 0 0 120\npixels_q2 60 20 90\n\
         bitmap_texture_matrix 60 100 100\nbitmap_current_changed 140 60 80\n"
    );
}

/// softgl's output of the state programs, as (name, value) lines.
fn state_lines() -> Vec<(String, String)> {
    support::c_programs("state")
        .iter()
        .flat_map(|src| {
            let out = support::build_and_run(src, Target::Softgl, &[]);
            assert!(out.success(), "{}: {}", src.display(), out.describe());
            out.stdout
                .lines()
                .filter_map(|l| l.split_once(' ').map(|(n, v)| (n.to_string(), v.to_string())))
                .collect::<Vec<_>>()
        })
        .collect()
}

fn numbers(v: &str) -> Vec<f64> {
    v.split_whitespace().map(|x| x.parse().unwrap_or(f64::NAN)).collect()
}

/// §6.1.2: integer queries round floating-point state to the nearest
/// integer, except colours, normals and depth values, which map [-1, 1] to
/// the whole integer range (Mesa treats matrices like colours, and
/// overflows for values beyond [-1, 1]).
#[test]
fn integer_queries_convert_as_the_spec_says() {
    let lines = state_lines();
    let mut checked = 0;
    for (i, (name, value)) in lines.iter().enumerate() {
        let Some(base) = name.strip_suffix(".i") else { continue };
        // The float query of the same state is printed right after it.
        let Some((_, fvalue)) = lines.get(i + 1).filter(|(n, _)| n == &format!("{base}.f")) else {
            continue;
        };
        let (ints, floats) = (numbers(value), numbers(fvalue));
        let normalized = [
            "GL_CURRENT_COLOR",
            "GL_CURRENT_NORMAL",
            "GL_LIGHT_MODEL_AMBIENT",
            "GL_COLOR_CLEAR_VALUE",
        ]
        .contains(&base);
        let matrix = base.ends_with("_MATRIX");
        if !(normalized || matrix) {
            continue;
        }
        for (k, (&iv, &fv)) in ints.iter().zip(&floats).enumerate() {
            let expected = if normalized {
                (fv * 2147483647.0).clamp(-2147483648.0, 2147483647.0).trunc()
            } else {
                fv.round()
            };
            // Floats are printed with 6 significant digits: allow for that.
            let slack = if normalized { 2147483647.0 * 5e-6 } else { 0.0 };
            assert!(
                (iv - expected).abs() <= slack,
                "{base}[{k}]: integer {iv}, float {fv}, expected {expected}"
            );
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} values checked");
}

#[test]
fn errors_where_mesa_strays_from_the_spec() {
    let lines = state_lines();
    for (name, expected) in [
        ("glDrawBuffer(GL_BACK)", "GL_INVALID_OPERATION"),
        ("glReadBuffer(GL_BACK)", "GL_INVALID_OPERATION"),
    ] {
        let got: Vec<&str> = lines
            .iter()
            .filter(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
            .collect();
        assert_eq!(got, vec![expected], "{name}");
    }
    let bad_format = lines
        .iter()
        .find(|(n, v)| n == "glReadPixels(bad" && v.starts_with("format)"));
    assert_eq!(bad_format.map(|(_, v)| v.as_str()), Some("format) GL_INVALID_ENUM"));
}

/// §6.1.14: glPopAttrib restores every group in the mask, including state
/// changed just before it (which Mesa can leave pending and apply after the
/// restore), and GL_ENABLE_BIT restores the GL_LIGHTi enables (which Mesa's
/// does not). The expected values are in c_tests/state/attrib_stack.c.
#[test]
fn pop_attrib_restores_where_mesa_does_not() {
    let src = support::c_tests_dir().join("state").join("attrib_stack.c");
    let out = support::build_and_run(&src, Target::Softgl, &[]);
    assert!(out.success(), "attrib_stack: {}", out.describe());
    let value = |name: &str| -> String {
        let prefix = format!("{name} ");
        let found: Vec<&str> = out.stdout.lines().filter_map(|l| l.strip_prefix(&prefix)).collect();
        assert_eq!(found.len(), 1, "{name} printed {} times", found.len());
        found[0].to_string()
    };
    assert_eq!(
        value("pending.current_enable.GL_CURRENT_COLOR"),
        "0.3000 0.3000 0.9000 1.0000"
    );
    assert_eq!(value("pending.lighting.front.diffuse"), "0.2000 0.4000 0.6000 1.0000");
    // GL_ENABLE_BIT must leave each light as GL_ALL_ATTRIB_BITS does (there
    // Mesa restores them through GL_LIGHTING_BIT), which is not the state
    // before the pop (what an empty mask leaves).
    for light in ["GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT7"] {
        let enable_bit = value(&format!("GL_ENABLE_BIT.{light}.enabled"));
        assert_eq!(
            enable_bit,
            value(&format!("GL_ALL_ATTRIB_BITS.{light}.enabled")),
            "{light}"
        );
        assert_ne!(enable_bit, value(&format!("none.{light}.enabled")), "{light}");
    }
}
