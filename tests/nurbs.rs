//! GLU NURBS against SGI's: `c_tests/nurbs/trace.c` prints every
//! tessellator-mode callback (primitives, vertices, normals, colours,
//! texture coordinates, errors) for curves of several orders and knot
//! vectors under every sampling method and tolerance, and for untrimmed
//! surfaces under every sampling method (several tolerances, orders,
//! patches and views, rational or not, subdivided or not); built against
//! the system's GLU (SGI's sample implementation, as Mesa ships it) and
//! against softgl's, the two traces must be identical line for line. The
//! values are printed to three decimals (both evaluate in single
//! precision, in a different order).

mod support;

use support::{Driver, Target};

#[test]
fn trace_matches_sgi_glu() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let sgi = support::glu_trace("nurbs/trace.c", Target::Mesa(Driver::Llvmpipe));
    let softgl = support::glu_trace("nurbs/trace.c", Target::Softgl);
    // The reference exercises what the trace is meant to cover.
    for needed in [
        "  begin 3\n", // GL_LINE_STRIP
        "  begin 8\n", // GL_QUAD_STRIP
        "  begin 6\n", // GL_TRIANGLE_FAN (sampled surfaces)
        "method 100215 tolerance 50\n",
        "method 100209 tolerance 1\n",
        "subdivided patches\n",
        "    n ",
        "    c ",
        "    t ",
        "begin_data 8",
        "    vd ",
        "error 100251", // order
        "error 100252", // too few knots
        "error 100253", // empty knot range
        "error 100254", // decreasing knots
        "error 100255", // multiplicity
        "error 100256", // gluBeginCurve twice
        "error 100257", // gluEndCurve alone
        "error 100259", // an empty curve
        "error 100262", // gluEndSurface inside a trim
        "error 100263", // gluEndSurface alone
        "error 100265", // gluBeginTrim outside a surface
        "error 100266", // gluBeginTrim twice
        "error 100267", // gluEndTrim alone
        "error 100268", // an empty trim
        "error 100269", // gluPwlCurve outside a trim
        "error 100272", // a vertex map as a trim
        "error 100277", // gluBeginSurface twice
        "error 100283", // negative count
        "error 100284", // negative stride
        "error 100285", // unknown type
        "error 100286", // null control points
        "error 100900", // GLU_INVALID_ENUM
        "error 100901", // GLU_INVALID_VALUE
    ] {
        assert!(sgi.contains(needed), "the reference trace lacks {needed:?}");
    }
    if let Some(d) = support::first_trace_difference(&sgi, &softgl) {
        panic!("{d}");
    }
}

/// The filled cases of a trace (before its first outlined case), each as
/// its sampling section, its case title and its lines.
fn filled_cases(trace: &str) -> Vec<(String, String, Vec<&str>)> {
    let filled = &trace[..trace.find("outlined patches").expect("the trace has outlined cases")];
    let mut out: Vec<(String, String, Vec<&str>)> = Vec::new();
    let mut section = String::new();
    for line in filled.lines() {
        if !line.starts_with(' ') {
            section = line.to_string();
        } else if !line.starts_with("  ") {
            out.push((section.clone(), line.trim().to_string(), Vec::new()));
        } else if let Some(case) = out.last_mut() {
            case.2.push(line);
        }
    }
    out
}

/// The filled trimmed cases of `c_tests/nurbs/trimmed.c` softgl
/// triangulates as SGI does: a convex loop inside the patch (SGI's
/// `sampleMonoPoly` over the loop's own grid), under path length 20 and
/// 60 and domain distance. The cases with holes (SGI first cuts the
/// patch into monotone regions along its irregular s and t lines) are not
/// SGI's yet and are not compared.
#[test]
fn filled_convex_loops_match_sgi() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let sgi = support::glu_trace("nurbs/trimmed.c", Target::Mesa(Driver::Llvmpipe));
    let softgl = support::glu_trace("nurbs/trimmed.c", Target::Softgl);
    let (sgi, softgl) = (filled_cases(&sgi), filled_cases(&softgl));
    let exact = ["path length 20", "path length 60", "domain distance 6 by 4"];
    let mut compared = 0;
    for (section, title, lines) in &sgi {
        if title != "an outer loop inside the domain" || !exact.contains(&section.as_str()) {
            continue;
        }
        // The reference really draws fans and whole cells here.
        assert!(
            lines.contains(&"  begin 6") && lines.contains(&"  begin 8"),
            "{section}: {title}"
        );
        let ours = softgl
            .iter()
            .find(|(s, t, _)| s == section && t == title)
            .unwrap_or_else(|| panic!("softgl's trace lacks {section}: {title}"));
        if let Some(d) = support::first_trace_difference(&lines.join("\n"), &ours.2.join("\n")) {
            panic!("{section}: {title}: {d}");
        }
        compared += 1;
    }
    assert_eq!(compared, exact.len());
}

/// `c_tests/nurbs/convex.c`: one loop inside a bicubic patch that SGI
/// does not cut (a rectangle, a triangle, a hexagon, a pentagon with a
/// horizontal edge, a 200-gon, two non-convex loops monotone in u and v,
/// loops narrower than a step, straight NURBS sides) under path length
/// and domain distance at two rates each:
/// SGI's rectangle triangulation and its monotone-polygon triangulation
/// over the loop's own grid, line for line.
#[test]
fn convex_loops_match_sgi() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let sgi = support::glu_trace("nurbs/convex.c", Target::Mesa(Driver::Llvmpipe));
    let softgl = support::glu_trace("nurbs/convex.c", Target::Softgl);
    for needed in [
        " round\n",
        " rect\n",
        " dented\n",
        " straight NURBS sides\n",
        " flat triangle\n",
        "domain distance 13 by 17\n",
        "  begin 6\n",
        "  begin 8\n",
    ] {
        assert!(sgi.contains(needed), "the reference trace lacks {needed:?}");
    }
    if let Some(d) = support::first_trace_difference(&sgi, &softgl) {
        panic!("{d}");
    }
}

/// The part of a trace from its first outlined case on.
fn outlined_part(trace: &str) -> &str {
    let at = trace.find("outlined patches").expect("the trace has outlined cases");
    &trace[at..]
}

/// `c_tests/nurbs/trimmed.c` under `GLU_OUTLINE_PATCH`: trimmed patches
/// (holes bounded by piecewise-linear loops and by NURBS curves, rational
/// or not, an outer loop inside the domain, two holes) and untrimmed ones
/// of one to three patches, under three sampling methods; untrimmed ones
/// under `GLU_OUTLINE_POLYGON` (in tessellator mode SGI reports the filled
/// primitives); with
/// `GLU_CULLING` patches partly and wholly out of view (filled too), and a
/// flat patch with a wildly varying colour map (SGI's sampling looks at the
/// vertex map only): the sampled trimming arcs and patch borders, in SGI's
/// order, the culled patches and the steps must be SGI's.
#[test]
fn outlined_patches_match_sgi() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let sgi = support::glu_trace("nurbs/trimmed.c", Target::Mesa(Driver::Llvmpipe));
    let softgl = support::glu_trace("nurbs/trimmed.c", Target::Softgl);
    let (sgi, softgl) = (outlined_part(&sgi), outlined_part(&softgl));
    for needed in [
        "outlined patches, path length 20\n",
        "outlined patches, parametric error 0.2\n",
        "outlined patches, domain distance 6 by 4\n",
        " a hole bounded by a NURBS curve\n",
        " two holes\n",
        " three patches in s\n",
        "outlined polygons, domain distance 6 by 4\n",
        "culling, partly in view, filled\n",
        "colour map over a flat patch, filled and outlined\n",
        "    c ",
        "  begin 3\n", // GL_LINE_STRIP
    ] {
        assert!(sgi.contains(needed), "the reference trace lacks {needed:?}");
    }
    if let Some(d) = support::first_trace_difference(sgi, softgl) {
        panic!("{d}");
    }
}

#[test]
fn misuse_is_survived() {
    let source = support::c_tests_dir().join("nurbs/robust.c");
    let run = support::build_and_run(&source, Target::Softgl, &[]);
    assert!(run.success(), "softgl run failed: {}", run.describe());
    assert_eq!(
        run.stdout,
        "nulls ok -1\n\
         bad arguments: 2 errors, 0 vertices\n\
         tiny tolerance: bounded\n\
         tiny tolerance, trimming curves: bounded\n\
         re-entry: 6 vertices\n\
         tolerance unchanged: 1e-30\n\
         degenerate convex loops: 3 drawn, 0 vertices outside\n\
         done\n"
    );
}
