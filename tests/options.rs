//! The rendering options beyond fixed-function GL (`SOFTGL_QUALITY`,
//! `SOFTGL_SHADING`, `SOFTGL_SPECULAR`), checked against the equations: each
//! program in `c_tests/options/` draws a scene whose exact answer is worked
//! out here, and is run with the options set in its environment. The
//! textured programs of the corpus are also drawn in the modes that take
//! triangles pixel by pixel and compared with llvmpipe.

mod support;

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use softgl_harness::compare::{self, Options, RgbaImage};
use support::{Driver, Target};

/// Runs c_tests/options/<program>.c on softgl with `env` and `args`.
fn output(program: &str, env: &[(&str, &str)], args: &[&str]) -> String {
    let src = support::c_tests_dir().join("options").join(format!("{program}.c"));
    let exe = support::build(&src, Target::Softgl).unwrap_or_else(|e| panic!("{e}"));
    let mut cmd = Command::new(exe);
    cmd.args(args);
    for name in ["SOFTGL_QUALITY", "SOFTGL_SHADING", "SOFTGL_SPECULAR"] {
        cmd.env_remove(name);
    }
    cmd.envs(env.iter().copied());
    let out = support::run_with_timeout(cmd, Duration::from_secs(60)).expect("runs");
    assert!(out.success(), "{program} {env:?}: {}", out.describe());
    out.stdout
}

/// The red channel of lit_plane, indexed [row][column] (row 0 at the bottom).
fn plane(env: &[(&str, &str)], material: &str) -> Vec<Vec<i32>> {
    output("lit_plane", env, &[material])
        .lines()
        .map(|l| l.split(' ').map(|v| v.parse().expect("a number")).collect())
        .collect()
}

/// The unit vector from pixel (px, py) of lit_plane to its light.
fn to_light(px: usize, py: usize) -> [f64; 3] {
    let (x, y) = ((px as f64 + 0.5) / 32.0 - 1.0, (py as f64 + 0.5) / 32.0 - 1.0);
    let len = (x * x + y * y + 1.0).sqrt();
    [-x / len, -y / len, 1.0 / len]
}

/// The largest difference from `want(px, py)` (in [0, 1]) over the image.
fn worst(image: &[Vec<i32>], want: impl Fn(usize, usize) -> f64) -> i32 {
    let mut worst = 0;
    for (py, row) in image.iter().enumerate() {
        for (px, &got) in row.iter().enumerate() {
            let w = (want(px, py).clamp(0.0, 1.0) * 255.0).round() as i32;
            worst = worst.max((got - w).abs());
        }
    }
    worst
}

fn diffuse_truth(px: usize, py: usize) -> f64 {
    to_light(px, py)[2]
}

#[test]
fn per_pixel_shading_evaluates_the_equation_at_every_pixel() {
    let gouraud = plane(&[], "diffuse");
    assert_eq!(gouraud.len(), 64);
    // Per vertex, the light is only seen from the corners: the middle of
    // the quad is far darker than n.l = 1 there.
    assert!(gouraud[32][32] < 170, "Gouraud centre {}", gouraud[32][32]);
    assert!(worst(&gouraud, diffuse_truth) > 60);
    for quality in ["conformant", "exact", "fast"] {
        let phong = plane(&[("SOFTGL_SHADING", "phong"), ("SOFTGL_QUALITY", quality)], "diffuse");
        assert!(worst(&phong, diffuse_truth) <= 1, "{quality}");
    }
}

#[test]
fn specular_models_follow_blinn_and_phong() {
    let per_pixel = [("SOFTGL_SHADING", "phong")];
    // Infinite viewer v = (0, 0, 1) = n: Blinn's n.h = sqrt((1 + n.l) / 2);
    // Phong's r.v = 2(n.l)(n.v) - l.v = n.l.
    let blinn = plane(&per_pixel, "specular");
    assert!(worst(&blinn, |x, y| ((1.0 + to_light(x, y)[2]) / 2.0).sqrt().powi(10)) <= 1);
    let phong = plane(&[per_pixel[0], ("SOFTGL_SPECULAR", "phong")], "specular");
    assert!(worst(&phong, |x, y| to_light(x, y)[2].powi(10)) <= 1);
    // The two differ visibly away from the highlight's centre.
    assert!(blinn[4][4] - phong[4][4] > 40, "{} {}", blinn[4][4], phong[4][4]);
}

#[test]
fn exact_mode_does_not_snap_edges() {
    let conformant = output("sliver_edge", &[], &[]);
    assert_eq!(conformant, "column9 51\ncolumn10 0\n");
    let exact = output("sliver_edge", &[("SOFTGL_QUALITY", "exact")], &[]);
    assert_eq!(exact, "column9 51\ncolumn10 58\n");
}

/// receding_quad's edge rows and its column of red values.
fn receding(env: &[(&str, &str)]) -> (f64, f64, Vec<i32>) {
    let out = output("receding_quad", env, &[]);
    let value = |name: &str| -> &str {
        out.lines()
            .find_map(|l| l.strip_prefix(name).and_then(|r| r.strip_prefix(' ')))
            .unwrap_or_else(|| panic!("no {name} in {out}"))
    };
    let near = value("near").parse().unwrap();
    let far = value("far").parse().unwrap();
    let column = (0..64).map(|y| value(&format!("row{y}")).parse().unwrap()).collect();
    (near, far, column)
}

#[test]
fn fast_mode_interpolates_colour_without_perspective() {
    let (near, far, fast) = receding(&[("SOFTGL_QUALITY", "fast")]);
    let (_, _, conformant) = receding(&[]);
    let rows = (near.ceil() as usize + 1)..(far.floor() as usize - 1);
    assert!(rows.len() > 10, "{near} {far}");
    let mut largest_gap = 0;
    for y in rows {
        let affine = ((y as f64 + 0.5 - near) / (far - near) * 255.0).round() as i32;
        assert!(
            (fast[y] - affine).abs() <= 1,
            "row {y}: fast {} affine {affine}",
            fast[y]
        );
        largest_gap = largest_gap.max(affine - conformant[y]);
    }
    // Perspective correction keeps the near half dark for longer.
    assert!(largest_gap > 40, "{largest_gap}");
}

/// Environment variables that set a mode.
type Mode = &'static [(&'static str, &'static str)];

/// The modes that send triangles through the per-pixel path.
const EXACT: Mode = &[("SOFTGL_QUALITY", "exact")];
const PER_PIXEL: Mode = &[("SOFTGL_SHADING", "phong")];
const EXACT_PER_PIXEL: Mode = &[("SOFTGL_QUALITY", "exact"), ("SOFTGL_SHADING", "phong")];

/// Textured programs of `c_tests/render/` in a per-pixel mode against
/// llvmpipe (RGBA): the largest share of pixels (percent) off by more than
/// 2/255 and the largest difference. Each bound is what
/// `softgl diff c_tests/render/PROG.c --osmesa --alpha --quality exact`
/// (or `--shading phong`) measured, plus 0.1% and 2/255. The large
/// differences are a few pixels the default mode has too (texture_cube,
/// texture_receding, multitexture_arrays_lists: edge pixels and texel
/// boundaries) or per-pixel lighting itself (texgen, multitexture_texgen:
/// the lit sphere). Untextured, as the per-pixel path drew them before, the
/// same programs were 22% to 92% off.
const TEXTURED: &[(&str, Mode, f64, u8)] = &[
    ("flat_secondary_texture", EXACT, 0.1, 2),
    ("multitexture_arrays_lists", EXACT, 0.2, 155),
    ("multitexture_combine", EXACT, 0.1, 3),
    ("multitexture_four_units", EXACT, 0.1, 4),
    ("multitexture_texgen", EXACT, 0.1, 3),
    ("multitexture_two_units", EXACT, 0.1, 3),
    ("secondary_color", EXACT, 0.1, 3),
    ("texgen", EXACT, 0.1, 3),
    ("texture_1d", EXACT, 0.1, 3),
    ("texture_3d", EXACT, 0.1, 3),
    ("texture_border", EXACT, 0.1, 3),
    ("texture_change_after_draw", EXACT, 0.1, 3),
    ("texture_combine", EXACT, 0.1, 3),
    ("texture_copy", EXACT, 0.1, 3),
    ("texture_cube", EXACT, 0.2, 197),
    ("texture_dot3_bump", EXACT, 0.2, 5),
    ("texture_env", EXACT, 0.1, 4),
    ("texture_formats", EXACT, 0.1, 3),
    ("texture_genmipmap", EXACT, 0.1, 4),
    ("texture_lod", EXACT, 0.1, 3),
    ("texture_receding", EXACT, 0.3, 217),
    ("texture_shadow", EXACT, 0.1, 3),
    ("texture_wrap", EXACT, 0.1, 3),
    // The lit textured programs, lit per pixel.
    ("texgen", PER_PIXEL, 2.6, 186),
    ("multitexture_texgen", PER_PIXEL, 0.4, 204),
    ("texgen", EXACT_PER_PIXEL, 2.5, 7),
    ("multitexture_texgen", EXACT_PER_PIXEL, 0.4, 12),
];

/// Renders a corpus program for `target`, with `env` set for softgl.
fn render(source: &Path, target: Target, env: &[(&str, &str)], out: &Path) -> Result<RgbaImage, String> {
    let exe = support::build(source, target)?;
    let _ = std::fs::remove_file(out);
    let run = match target {
        Target::Softgl => {
            let mut cmd = Command::new(&exe);
            cmd.arg(out);
            for name in ["SOFTGL_QUALITY", "SOFTGL_SHADING", "SOFTGL_SPECULAR"] {
                cmd.env_remove(name);
            }
            cmd.envs(env.iter().copied());
            support::run_with_timeout(cmd, Duration::from_secs(120)).map_err(|e| e.to_string())?
        }
        Target::Mesa(_) => support::run(&exe, target, &[out], Duration::from_secs(60)),
    };
    if !run.success() {
        return Err(format!("{}: {}", target.name(), run.describe()));
    }
    compare::read_image(out).map_err(|e| e.to_string())
}

#[test]
fn textured_programs_in_per_pixel_modes_match_llvmpipe() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let dir = support::output_dir("options");
    let failures = support::parallel_map(TEXTURED, 2, |&(program, env, percent, max)| {
        let source = support::c_tests_dir().join("render").join(format!("{program}.c"));
        let mode = env.iter().map(|(_, v)| *v).collect::<Vec<_>>().join("-");
        let mesa = render(
            &source,
            Target::Mesa(Driver::Llvmpipe),
            &[],
            &dir.join(format!("{program}.{mode}.llvmpipe.pam")),
        );
        let softgl = render(
            &source,
            Target::Softgl,
            env,
            &dir.join(format!("{program}.{mode}.softgl.pam")),
        );
        let m = match (mesa, softgl) {
            (Ok(r), Ok(s)) => compare::compare(&r, &s, Options::with_alpha()).map_err(|e| e.to_string()),
            (Err(e), _) | (_, Err(e)) => Err(e),
        };
        match m {
            Ok(m) if 100.0 * m.share_over_2() <= percent + 1e-9 && m.max_diff <= max => None,
            Ok(m) => Some(format!(
                "{program} {mode}: {:.3}% off by more than 2 (allowed {percent}%), largest {} (allowed {max})",
                100.0 * m.share_over_2(),
                m.max_diff
            )),
            Err(e) => Some(format!("{program} {mode}: {e}")),
        }
    });
    let failures: Vec<String> = failures.into_iter().flatten().collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
