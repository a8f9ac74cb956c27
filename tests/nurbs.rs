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

/// The filled part of a trace (before its first outlined case).
fn filled_part(trace: &str) -> &str {
    &trace[..trace.find("outlined patches").expect("the trace has outlined cases")]
}

/// The filled trimmed cases of `c_tests/nurbs/trimmed.c`: a
/// piecewise-linear hole, a hole bounded by a rational NURBS circle, a
/// cubic NURBS arch closed by a line, an outer loop inside the domain and
/// two holes, under path length 20 and 60 and domain distance, and under
/// path length with step limits low enough that SGI halves the cells
/// first (the halving cuts' degenerate triangles included). SGI cuts
/// the patch along the irregular s and t of the loops into regions, joins
/// the pieces with arcs along the cut lines (a degenerate triangle for each
/// cut edge) and slices every region on its own: the same primitives and
/// vertices, in SGI's order, line for line.
#[test]
fn filled_trimmed_surfaces_match_sgi() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let sgi = support::glu_trace("nurbs/trimmed.c", Target::Mesa(Driver::Llvmpipe));
    let softgl = support::glu_trace("nurbs/trimmed.c", Target::Softgl);
    let (sgi, softgl) = (filled_part(&sgi), filled_part(&softgl));
    for needed in [
        "path length 20\n",
        "path length 60\n",
        "domain distance 6 by 4\n",
        "subdivided trimmed patches, path length 20, steps at most 4 by 3\n",
        " a piecewise-linear hole\n",
        " a hole bounded by a NURBS curve\n",
        " a NURBS arch and a line\n",
        " an outer loop inside the domain\n",
        " two holes\n",
        "  begin 6\n", // GL_TRIANGLE_FAN: fans and degenerate cut triangles
        "  begin 8\n", // GL_QUAD_STRIP: whole grid cells
    ] {
        assert!(sgi.contains(needed), "the reference trace lacks {needed:?}");
    }
    // The reference is long enough to cover every case's regions.
    assert!(sgi.lines().count() > 30_000, "{}", sgi.lines().count());
    if let Some(d) = support::first_trace_difference(sgi, softgl) {
        panic!("{d}");
    }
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
/// vertex map only), and a trimmed surface of three by two patches (holes
/// across the breakpoints) filled and outlined: the sampled trimming arcs,
/// the cut lines along the patch boundaries and patch borders, in SGI's
/// order, the culled patches, the steps and the regions must be SGI's.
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
        "several patches, trimmed, path length 20, filled\n",
        "several patches, trimmed, domain distance 6 by 4, outlined\n",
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
         bad loops: survived, bounded\n\
         done\n"
    );
}
