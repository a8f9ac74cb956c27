//! softgl's GL state and errors against Mesa's: every program in
//! `c_tests/state/` prints `name value` lines (glGet results, error codes,
//! GLU results); softgl must print exactly what Mesa's llvmpipe prints,
//! except for the names in [`ALLOWED_TO_DIFFER`], which need only be present.

mod support;

use std::path::Path;
use support::{Driver, Target};

/// Lines whose value is the implementation's own business, with the reason.
/// A line is matched by its name (the text before the first space).
const ALLOWED_TO_DIFFER: &[(&str, &str)] = &[
    (
        "GL_VERSION",
        "names the implementation; only its format is checked (GL_VERSION.format)",
    ),
    ("GL_VENDOR", "names the implementation"),
    ("GL_RENDERER", "names the implementation and driver"),
    (
        "GL_MAX_VIEWPORT_DIMS.i",
        "an implementation limit (Mesa 16384; the spec asks at least the window size)",
    ),
    ("GL_MAX_VIEWPORT_DIMS.f", "as GL_MAX_VIEWPORT_DIMS.i"),
    ("GL_MAX_VIEWPORT_DIMS.d", "as GL_MAX_VIEWPORT_DIMS.i"),
    (
        "GL_POINT_SIZE_RANGE.i",
        "an implementation limit: the largest point size (the spec asks for at least 1)",
    ),
    ("GL_POINT_SIZE_RANGE.f", "as GL_POINT_SIZE_RANGE.i"),
    ("GL_POINT_SIZE_RANGE.d", "as GL_POINT_SIZE_RANGE.i"),
    ("GL_ALIASED_POINT_SIZE_RANGE.i", "as GL_POINT_SIZE_RANGE.i"),
    ("GL_ALIASED_POINT_SIZE_RANGE.f", "as GL_POINT_SIZE_RANGE.i"),
    ("GL_ALIASED_POINT_SIZE_RANGE.d", "as GL_POINT_SIZE_RANGE.i"),
    (
        "GL_LINE_WIDTH_RANGE.i",
        "an implementation limit: the widest line (the spec asks for at least 1)",
    ),
    ("GL_LINE_WIDTH_RANGE.f", "as GL_LINE_WIDTH_RANGE.i"),
    ("GL_LINE_WIDTH_RANGE.d", "as GL_LINE_WIDTH_RANGE.i"),
    ("GL_ALIASED_LINE_WIDTH_RANGE.i", "as GL_LINE_WIDTH_RANGE.i"),
    ("GL_ALIASED_LINE_WIDTH_RANGE.f", "as GL_LINE_WIDTH_RANGE.i"),
    ("GL_ALIASED_LINE_WIDTH_RANGE.d", "as GL_LINE_WIDTH_RANGE.i"),
    // Mesa deviations from the OpenGL 1.5 specification, where softgl follows
    // the spec; tests/analytic.rs checks softgl's values against the spec.
    (
        "GL_MODELVIEW_MATRIX.i",
        "Mesa maps matrix entries to integers like colours (1.0 -> 2^31-1, overflowing beyond); the spec rounds them",
    ),
    ("GL_PROJECTION_MATRIX.i", "as GL_MODELVIEW_MATRIX.i"),
    ("GL_TEXTURE_MATRIX.i", "as GL_MODELVIEW_MATRIX.i"),
    ("GL_TRANSPOSE_MODELVIEW_MATRIX.i", "as GL_MODELVIEW_MATRIX.i"),
    ("GL_TRANSPOSE_TEXTURE_MATRIX.i", "as GL_MODELVIEW_MATRIX.i"),
    (
        "GL_CURRENT_COLOR.i",
        "Mesa's integer conversion overflows for values beyond [-1, 1]; softgl saturates",
    ),
    ("GL_CURRENT_NORMAL.i", "as GL_CURRENT_COLOR.i"),
    ("GL_LIGHT_MODEL_AMBIENT.i", "as GL_CURRENT_COLOR.i"),
    (
        "glReadPixels(bad",
        "an unknown format: the spec says GL_INVALID_ENUM, Mesa raises GL_INVALID_OPERATION",
    ),
    (
        "draw.swapped.zoom2",
        "Mesa's glDrawPixels(GL_DEPTH_STENCIL) takes the depth from the unswapped word under GL_UNPACK_SWAP_BYTES (the stencil from the swapped one); softgl swaps the whole GL_UNSIGNED_INT_24_8 word, as the spec's element swapping does",
    ),
    (
        "draw.transfer.depth",
        "Mesa's glDrawPixels(GL_DEPTH_STENCIL) skips pixel transfer; the spec applies depth scale and bias to its depths and index shift and offset to its stencil indices, as softgl does",
    ),
    ("draw.transfer.stencil", "as draw.transfer.depth"),
    (
        "glDrawBuffer(GL_BACK)",
        "a single-buffered context has no back buffer: GL_INVALID_OPERATION per the spec; Mesa accepts it",
    ),
    ("glReadBuffer(GL_BACK)", "as glDrawBuffer(GL_BACK)"),
    (
        "GL_ENABLE_BIT.GL_LIGHT0.enabled",
        "Mesa's glPopAttrib(GL_ENABLE_BIT) saves the GL_LIGHTi enables but does not restore them; the spec's enable group holds them",
    ),
    ("GL_ENABLE_BIT.GL_LIGHT1.enabled", "as GL_ENABLE_BIT.GL_LIGHT0.enabled"),
    ("GL_ENABLE_BIT.GL_LIGHT7.enabled", "as GL_ENABLE_BIT.GL_LIGHT0.enabled"),
    (
        "pending.current_enable.GL_CURRENT_COLOR",
        "Mesa applies a colour still pending from before glPopAttrib after it has restored the current values; the spec restores them",
    ),
    (
        "pending.current.unit2.texcoords",
        "as pending.current_enable.GL_CURRENT_COLOR, for a pending glMultiTexCoord and GL_CURRENT_BIT",
    ),
    (
        "GL_NUM_COMPRESSED_TEXTURE_FORMATS.i",
        "softgl has no compressed texture formats (GL 1.3 allows none); Mesa has 12",
    ),
    (
        "GL_NUM_COMPRESSED_TEXTURE_FORMATS.f",
        "as GL_NUM_COMPRESSED_TEXTURE_FORMATS.i",
    ),
    (
        "GL_NUM_COMPRESSED_TEXTURE_FORMATS.d",
        "as GL_NUM_COMPRESSED_TEXTURE_FORMATS.i",
    ),
    (
        "GL_NUM_COMPRESSED_TEXTURE_FORMATS.b",
        "as GL_NUM_COMPRESSED_TEXTURE_FORMATS.i",
    ),
    (
        "glActiveTexture(GL_TEXTURE8)",
        "softgl has GL_MAX_TEXTURE_UNITS (8) units, so GL_TEXTURE8 is GL_INVALID_ENUM (§2.7); Mesa accepts units up to its shader image units",
    ),
    ("glActiveTexture(GL_TEXTURE0+32)", "as glActiveTexture(GL_TEXTURE8)"),
    (
        "glMultiTexCoord2f(GL_TEXTURE0+32)",
        "not a texture unit name: softgl raises GL_INVALID_ENUM; Mesa takes the name's low three bits as a unit",
    ),
    (
        "pending.lighting.front.diffuse",
        "as pending.current_enable.GL_CURRENT_COLOR, for a pending glMaterial and GL_LIGHTING_BIT",
    ),
    (
        "color_index.getteximage",
        "glGetTexImage(GL_COLOR_INDEX): the spec's formats for it are colour and depth ones only (GL_INVALID_ENUM, softgl); Mesa raises nothing",
    ),
];

fn name_of(line: &str) -> &str {
    line.split(' ').next().unwrap_or("")
}

fn allowed(name: &str) -> bool {
    ALLOWED_TO_DIFFER.iter().any(|(n, _)| *n == name)
}

/// The differences between Mesa's and softgl's output that matter.
fn differences(mesa: &str, softgl: &str) -> Vec<String> {
    let m: Vec<&str> = mesa.lines().collect();
    let s: Vec<&str> = softgl.lines().collect();
    let mut out = Vec::new();
    if m.len() != s.len() {
        out.push(format!("Mesa printed {} lines, softgl {}", m.len(), s.len()));
    }
    for (i, (a, b)) in m.iter().zip(&s).enumerate() {
        if a == b {
            continue;
        }
        if name_of(a) == name_of(b) && allowed(name_of(a)) {
            continue;
        }
        out.push(format!("line {}: Mesa `{a}`, softgl `{b}`", i + 1));
    }
    out
}

fn run_program(source: &Path, target: Target) -> Result<String, String> {
    let run = support::build_and_run(source, target, &[]);
    if run.success() {
        Ok(run.stdout)
    } else {
        Err(format!("{} run failed: {}", target.name(), run.describe()))
    }
}

fn require_mesa() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
}

#[test]
fn allowlist_names_real_lines() {
    // Every allowed name must be printed by some program on Mesa; a stale
    // entry would hide nothing but mislead.
    require_mesa();
    let all: String = support::c_programs("state")
        .iter()
        .map(|p| run_program(p, Target::Mesa(Driver::Llvmpipe)).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    for (name, why) in ALLOWED_TO_DIFFER {
        assert!(
            all.lines().any(|l| name_of(l) == *name),
            "allowlisted {name} ({why}) is printed by no program"
        );
    }
}

#[test]
fn mesa_drivers_agree_except_known_lines() {
    // llvmpipe and softpipe share Mesa's state code; where they differ the
    // difference must be a known one (driver name, limits, sub-pixel bits).
    require_mesa();
    let known = [
        "GL_SUBPIXEL_BITS.i",
        "GL_SUBPIXEL_BITS.f",
        "GL_SUBPIXEL_BITS.d",
        // Depth read back as integers: llvmpipe converts from the 24-bit
        // value, softpipe through a float (docs/pixels.md).
        "read.depth.us",
        "read.depth.ui",
        "read.depth.i",
        "read.depth.scale.5.bias.25.ui",
        "read.depth.scale.5.bias.25.i",
        // Stencil values lines and points leave: softpipe tests them with
        // the last polygon's facing, llvmpipe (and the spec) as front faces
        // (c_tests/state/stencil_two_side.c).
        "lines_points",
        // Which pixels a line loop's closing segment covers: the drivers
        // rasterize lines differently (c_tests/state/provoking_vertex.c
        // reads the flat colours along them; softgl is compared with
        // llvmpipe's).
        "pixels.first.line_loop",
        "pixels.last.line_loop",
    ];
    let mut problems = Vec::new();
    for p in support::c_programs("state") {
        let a = run_program(&p, Target::Mesa(Driver::Llvmpipe)).unwrap_or_else(|e| panic!("{e}"));
        let b = run_program(&p, Target::Mesa(Driver::Softpipe)).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            a.lines().count() > 10,
            "{}: prints too little",
            support::program_name(&p)
        );
        for (x, y) in a.lines().zip(b.lines()) {
            if x != y && !allowed(name_of(x)) && !known.contains(&name_of(x)) {
                problems.push(format!("{}: `{x}` vs `{y}`", support::program_name(&p)));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn softgl_state_matches_mesa() {
    require_mesa();
    let mut failures = Vec::new();
    let mut summary = String::new();
    for p in support::c_programs("state") {
        let name = support::program_name(&p);
        let mesa = run_program(&p, Target::Mesa(Driver::Llvmpipe)).unwrap_or_else(|e| panic!("{e}"));
        let verdict = match run_program(&p, Target::Softgl) {
            Ok(softgl) => {
                let d = differences(&mesa, &softgl);
                if d.is_empty() {
                    "ok".to_string()
                } else {
                    let n = d.len();
                    failures.push(format!(
                        "{name}:\n  {}",
                        d.into_iter().take(40).collect::<Vec<_>>().join("\n  ")
                    ));
                    format!("FAIL ({n} differences)")
                }
            }
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                "FAIL (did not run)".to_string()
            }
        };
        summary.push_str(&format!("{name:<24} {:>4} lines  {verdict}\n", mesa.lines().count()));
    }
    println!("{summary}");
    assert!(failures.is_empty(), "{summary}\n{}", failures.join("\n"));
}

#[test]
fn differences_ignore_only_allowlisted_names() {
    let mesa = "GL_RENDERER llvmpipe\nGL_DEPTH_FUNC.i 513\n";
    assert!(differences(mesa, "GL_RENDERER softgl\nGL_DEPTH_FUNC.i 513\n").is_empty());
    assert_eq!(differences(mesa, "GL_RENDERER softgl\nGL_DEPTH_FUNC.i 515\n").len(), 1);
    // The allowlisted name itself must still be there.
    assert_eq!(differences(mesa, "OTHER x\nGL_DEPTH_FUNC.i 513\n").len(), 1);
    assert_eq!(differences(mesa, "GL_RENDERER softgl\n").len(), 1);
}
