//! `softgl diff` and `softgl report`: softgl against Mesa's OSMesa on the
//! same unchanged program.
//!
//! * the lecture's sphere is diffed: three images are written, the printed
//!   metrics are those of the written images, the heat map is the one
//!   `compare::heat_map` makes of them, and the tolerance holds;
//! * a program that draws something more when glGetString(GL_RENDERER) names
//!   softgl differs exactly there: the heat map is warm on that square only
//!   and the exit status says the tolerance did not hold;
//! * an OSMesa program (c_tests/render) is diffed through its argv[1] image;
//! * every render of every program in examples_c/ is held to the tolerances
//!   of examples_c/tolerances.txt against llvmpipe and against softpipe;
//! * `softgl report` on a few programs writes its table and pictures.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use softgl_harness::compare::{self, Options};

const SOFTGL: &str = env!("CARGO_BIN_EXE_softgl");

fn require_mesa() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
}

fn tool(args: &[&str]) -> Command {
    let mut cmd = Command::new(SOFTGL);
    cmd.args(args)
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .env_remove("SOFTGL_OUTPUT")
        .env_remove("SOFTGL_FRAMES")
        .env_remove("SOFTGL_EVENTS")
        .env_remove("SOFTGL_SIZE")
        .env_remove("LD_PRELOAD");
    cmd
}

fn run(mut cmd: Command) -> Output {
    cmd.output().expect("softgl runs")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A fresh output folder `target/diff-tests/<name>`.
fn scratch(name: &str) -> PathBuf {
    let dir = support::output_dir("diff-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The number after `"key": ` (the first one: the first frame's).
fn json_number(json: &str, key: &str) -> f64 {
    let pat = format!("\"{key}\": ");
    let at = json.find(&pat).unwrap_or_else(|| panic!("no {key} in {json}")) + pat.len();
    let rest = &json[at..];
    let end = rest.find([',', '}', '\n']).unwrap_or(rest.len());
    rest[..end]
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("{key} is not a number in {json}"))
}

fn json_has(json: &str, key: &str, value: &str) -> bool {
    json.contains(&format!("\"{key}\": {value}"))
}

#[test]
fn sphere_diff_writes_the_three_images_and_their_metrics() {
    require_mesa();
    let out = scratch("sphere");
    let sphere = support::crate_dir().join("examples_c/sphere.c");
    let o = run(tool(&[
        "diff",
        sphere.to_str().unwrap(),
        "--size",
        "500x500",
        "--out",
        out.to_str().unwrap(),
        "--tolerance",
        "0.5%@2",
        "--json",
    ]));
    let json = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{json}\n{}", text(&o.stderr));
    assert!(json_has(&json, "held", "true"), "{json}");
    assert!(json_has(&json, "tolerance_held", "true"), "{json}");

    let read = |name: &str| compare::read_image(&out.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let (softgl, mesa, diff) = (read("softgl.png"), read("mesa.png"), read("diff.png"));
    for img in [&softgl, &mesa, &diff] {
        assert_eq!(img.dimensions(), (500, 500));
    }
    // both drew the sphere: a good part of the picture is not background
    for img in [&softgl, &mesa] {
        let lit = img.pixels().filter(|p| p.0[2] > 40).count();
        assert!(lit > 30_000, "only {lit} blue pixels");
    }
    // the printed numbers are those of the written images
    let m = compare::compare(&mesa, &softgl, Options::default()).unwrap();
    assert_eq!(json_number(&json, "pixels"), 250_000.0);
    assert_eq!(json_number(&json, "differing"), m.differing as f64);
    assert_eq!(json_number(&json, "over_2"), m.over_2 as f64);
    assert_eq!(json_number(&json, "over_16"), m.over_16 as f64);
    assert_eq!(json_number(&json, "max_diff"), f64::from(m.max_diff));
    assert!((json_number(&json, "mean_abs_diff") - m.mean_abs_diff).abs() < 1e-5);
    assert!(m.share_over_2() <= 0.005, "{m}");
    // ... and the heat map is theirs
    assert_eq!(diff, compare::heat_map(&mesa, &softgl, Options::default()).unwrap());

    // the readable form says the same
    let o = run(tool(&[
        "diff",
        sphere.to_str().unwrap(),
        "--size",
        "500x500",
        "--out",
        out.to_str().unwrap(),
        "--tolerance",
        "0.5%@2",
    ]));
    let t = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{t}");
    for line in [
        "pixels compared           250000".to_string(),
        format!("off by more than 2/255    {} (", m.over_2),
        format!("largest difference        {}/255", m.max_diff),
        format!("PSNR                      {} dB", compare::format_psnr(m.psnr)),
        "tolerance 0.5%@2: held".to_string(),
    ] {
        assert!(t.contains(&line), "missing `{line}` in\n{t}");
    }
}

/// Draws a white rectangle everywhere, and a red 16x16 square at (40, 40)
/// (GL coordinates, y up) only when the renderer is softgl.
const RENDERER_DEPENDENT: &str = r#"
#include <string.h>
#include <GL/glut.h>
static void display(void)
{
    const char *r = (const char *)glGetString(GL_RENDERER);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRecti(4, 4, 28, 60);
    if (r && strstr(r, "softgl")) {
        glColor3f(1, 0, 0);
        glRecti(40, 40, 56, 56);
    }
    glFlush();
}
static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("renderer");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
"#;

#[test]
fn a_renderer_dependent_program_differs_where_it_draws_differently() {
    require_mesa();
    let dir = scratch("renderer");
    let source = dir.join("renderer.c");
    std::fs::write(&source, RENDERER_DEPENDENT).unwrap();
    let out = dir.join("out");
    let diff = |driver: &str, tolerance: Option<&str>| {
        let mut args = vec![
            "diff",
            source.to_str().unwrap(),
            "--driver",
            driver,
            "--out",
            out.to_str().unwrap(),
            "--json",
        ];
        if let Some(t) = tolerance {
            args.extend(["--tolerance", t]);
        }
        run(tool(&args))
    };
    for driver in ["llvmpipe", "softpipe"] {
        let o = diff(driver, Some("0.5%@2"));
        let json = text(&o.stdout);
        assert_eq!(o.status.code(), Some(5), "{driver}: {json}\n{}", text(&o.stderr));
        assert!(json_has(&json, "held", "false"), "{json}");
        assert!(json_has(&json, "tolerance_held", "false"), "{json}");
        // exactly the square differs, fully
        assert_eq!(json_number(&json, "pixels"), 4096.0);
        assert_eq!(json_number(&json, "over_16"), 256.0, "{json}");
        assert_eq!(json_number(&json, "differing"), 256.0, "{json}");
        assert_eq!(json_number(&json, "max_diff"), 255.0);

        let heat = compare::read_image(&out.join("diff.png")).unwrap();
        for (x, y, p) in heat.enumerate_pixels() {
            // PNG rows run top down: GL's y 40..56 is rows 8..24
            let in_square = (40..56).contains(&x) && (8..24).contains(&y);
            let warm = p.0[0] == 255 && p.0[2] == 0;
            assert_eq!(warm, in_square, "{driver}: heat map at ({x}, {y}) is {:?}", p.0);
        }
        let softgl = compare::read_image(&out.join("softgl.png")).unwrap();
        let mesa = compare::read_image(&out.join("mesa.png")).unwrap();
        assert_eq!(softgl.get_pixel(48, 16).0, [255, 0, 0, 255]);
        assert_eq!(mesa.get_pixel(48, 16).0, [0, 0, 0, 255]);
        assert_eq!(softgl.get_pixel(10, 30).0, mesa.get_pixel(10, 30).0);
    }
    // a tolerance that allows the square holds; without one only the report is made
    assert_eq!(diff("llvmpipe", Some("6.25%@254")).status.code(), Some(0));
    assert_eq!(diff("llvmpipe", Some("256@16")).status.code(), Some(0));
    assert_eq!(diff("llvmpipe", Some("255@16")).status.code(), Some(5));
    let o = diff("llvmpipe", None);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stdout));
    assert!(json_has(&text(&o.stdout), "tolerance", "null"));
    // the text says what broke
    let o = run(tool(&[
        "diff",
        source.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--tolerance",
        "0.5%@2",
    ]));
    let t = text(&o.stdout);
    assert!(t.contains("tolerance 0.5%@2: NOT held"), "{t}");
    assert!(
        t.contains("256 pixels (6.250%) off by more than 2, allowed 0.5%"),
        "{t}"
    );
}

#[test]
fn every_frame_of_a_script_is_compared() {
    require_mesa();
    let out = scratch("frames");
    let sphere = support::crate_dir().join("examples_c/sphere.c");
    let o = run(tool(&[
        "diff",
        sphere.to_str().unwrap(),
        "--size",
        "200x200",
        "--events",
        "key:- key:-",
        "--frames",
        "all",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]));
    let json = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{json}\n{}", text(&o.stderr));
    assert!(
        json_has(&json, "only_softgl", "[]") && json_has(&json, "only_mesa", "[]"),
        "{json}"
    );
    assert_eq!(json.matches("\"frame\": ").count(), 3, "{json}");
    for n in 1..=3 {
        for kind in ["softgl", "mesa", "diff"] {
            let f = out.join(format!("{kind}-{n:04}.png"));
            assert!(f.is_file(), "{} missing", f.display());
        }
    }
    // the frames differ from each other: the events were run on both
    let a = compare::read_image(&out.join("mesa-0001.png")).unwrap();
    let b = compare::read_image(&out.join("mesa-0003.png")).unwrap();
    assert!(!compare::compare(&a, &b, Options::default()).unwrap().identical());
    assert!(!out.join("softgl.png").exists());
}

#[test]
fn an_osmesa_program_is_diffed_through_its_image_argument() {
    require_mesa();
    let out = scratch("osmesa");
    let quads = support::c_tests_dir().join("render/prim_quads.c");
    let o = run(tool(&[
        "diff",
        quads.to_str().unwrap(),
        "--osmesa",
        "--alpha",
        "--out",
        out.to_str().unwrap(),
        "--tolerance",
        "0.5%@2",
        "--json",
    ]));
    let json = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{json}\n{}", text(&o.stderr));
    assert!(json_has(&json, "channels", "\"rgba\""), "{json}");
    assert_eq!(json_number(&json, "pixels"), 128.0 * 128.0);
    let softgl = compare::read_image(&out.join("softgl.png")).unwrap();
    let mesa = compare::read_image(&out.join("mesa.png")).unwrap();
    assert_eq!(softgl.dimensions(), (128, 128));
    let m = compare::compare(&mesa, &softgl, Options::with_alpha()).unwrap();
    assert_eq!(json_number(&json, "over_2"), m.over_2 as f64);

    // without --osmesa the program gets no image path and fails
    let o = run(tool(&["diff", quads.to_str().unwrap(), "--out", out.to_str().unwrap()]));
    assert_ne!(o.status.code(), Some(0));
}

#[test]
fn bad_diff_command_lines_are_usage_errors() {
    for args in [
        vec!["diff"],
        vec!["diff", "x.c", "--driver", "swrast"],
        vec!["diff", "x.c", "--tolerance", "half"],
        vec!["diff", "x.c", "--tolerance", "1%@300"],
        vec!["diff", "x.c", "--gl", "mesa"],
        vec!["diff", "x.c", "-o", "a.png"],
        vec!["report", "--only", "no_such_program"],
        vec!["report", "stray"],
    ] {
        let o = run(tool(&args));
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o.stderr));
        assert!(text(&o.stderr).contains("softgl: error: "), "{args:?}");
    }
    let o = run(tool(&[
        "diff",
        support::crate_dir().join("examples_c/sphere.c").to_str().unwrap(),
        "--render",
        "nope",
    ]));
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("its renders are: main, coarse"),
        "{}",
        text(&o.stderr)
    );
    let o = run(tool(&["help", "diff"]));
    assert!(text(&o.stdout).contains("--tolerance SPEC"));
}

/// The renders of an example: `main` and each `softgl-demo NAME:` line.
fn renders_of(source: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(source).unwrap();
    let mut renders = vec!["main".to_string()];
    for line in text.lines() {
        if let Some(rest) = line.split("softgl-demo").nth(1)
            && let Some((label, _)) = rest.split_once(':')
            && !label.trim().is_empty()
        {
            renders.push(label.trim().to_string());
        }
    }
    renders
}

/// examples_c/tolerances.txt: `render llvmpipe-SPEC softpipe-SPEC`.
fn example_tolerances() -> Vec<(String, [String; 2])> {
    let path = support::crate_dir().join("examples_c/tolerances.txt");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap().trim();
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(f.len(), 3, "tolerances.txt:{}: expected 3 fields", i + 1);
        rows.push((f[0].to_string(), [f[1].to_string(), f[2].to_string()]));
    }
    rows
}

#[test]
fn examples_match_mesa_within_their_recorded_tolerances() {
    require_mesa();
    let dir = support::crate_dir().join("examples_c");
    let table = example_tolerances();
    let mut jobs = Vec::new();
    let mut expected = Vec::new();
    let mut programs: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    programs.sort();
    for source in &programs {
        let stem = support::program_name(source);
        for render in renders_of(source) {
            let name = if render == "main" {
                stem.clone()
            } else {
                format!("{stem}-{render}")
            };
            let Some((_, specs)) = table.iter().find(|(n, _)| *n == name) else {
                panic!("examples_c/tolerances.txt has no row for {name}");
            };
            for (driver, spec) in ["llvmpipe", "softpipe"].iter().zip(specs) {
                if spec != "-" {
                    jobs.push((source.clone(), render.clone(), name.clone(), *driver, spec.clone()));
                }
            }
            expected.push(name);
        }
    }
    for (name, _) in &table {
        assert!(expected.contains(name), "examples_c/tolerances.txt: no render {name}");
    }
    let out = support::output_dir("diff-corpus");
    let failures: Vec<String> = support::parallel_map(&jobs, 2, |(source, render, name, driver, spec)| {
        let folder = out.join(format!("{name}-{driver}"));
        let mut cmd = tool(&[
            "diff",
            source.to_str().unwrap(),
            "--render",
            render,
            "--driver",
            driver,
            "--tolerance",
            spec,
            "--out",
            folder.to_str().unwrap(),
        ]);
        cmd.current_dir(source.parent().unwrap());
        let o = run(cmd);
        match o.status.code() {
            Some(0) => None,
            _ => Some(format!(
                "{name} vs {driver} (tolerance {spec}):\n{}{}",
                text(&o.stdout),
                text(&o.stderr)
            )),
        }
    })
    .into_iter()
    .flatten()
    .collect();
    assert!(
        failures.is_empty(),
        "{} of {} diffs failed (images in {}):\n{}",
        failures.len(),
        jobs.len(),
        out.display(),
        failures.join("\n")
    );
}

#[test]
fn report_writes_a_table_and_side_by_side_pictures() {
    require_mesa();
    let dir = scratch("report");
    let file = dir.join("report.md");
    let o = run(tool(&[
        "report",
        "--only",
        "prim_quads,sphere-coarse",
        "--side-by-side",
        "prim_quads,sphere-coarse",
        "--out",
        file.to_str().unwrap(),
    ]));
    assert_eq!(o.status.code(), Some(0), "{}{}", text(&o.stdout), text(&o.stderr));
    let md = std::fs::read_to_string(&file).unwrap();
    let row = |name: &str| -> Vec<String> {
        let line = md
            .lines()
            .find(|l| l.starts_with(&format!("| {name} | ")))
            .unwrap_or_else(|| panic!("no row {name} in\n{md}"));
        line.split(" | ")
            .map(|c| c.trim_matches(['|', ' ']).to_string())
            .collect()
    };
    // the c_tests program: the feature from docs/conformance.md, numbers in every column
    let quads = row("prim_quads");
    assert!(quads[1].starts_with("GL_QUADS"), "{quads:?}");
    assert_eq!(quads.len(), 11, "{quads:?}");
    for c in [2, 5, 8] {
        assert!(quads[c].ends_with('%'), "column {c} of {quads:?}");
    }
    // llvmpipe and softpipe split quads differently (docs/conformance.md):
    // more than half of this picture differs between them
    let drivers_apart: f64 = quads[8].trim_end_matches('%').parse().unwrap();
    assert!(drivers_apart > 50.0, "{quads:?}");

    // the example's row agrees with softgl diff on the same render
    let sphere = row("sphere-coarse");
    assert!(sphere[1].contains("after `key:- key:-`"), "{sphere:?}");
    let source = support::crate_dir().join("examples_c/sphere.c");
    let o = run(tool(&[
        "diff",
        source.to_str().unwrap(),
        "--render",
        "coarse",
        "--out",
        dir.join("coarse").to_str().unwrap(),
        "--json",
    ]));
    let json = text(&o.stdout);
    let share = 100.0 * json_number(&json, "over_2") / json_number(&json, "pixels");
    assert_eq!(sphere[2], format!("{share:.3}%"));
    assert_eq!(sphere[3], format!("{}", json_number(&json, "max_diff")));

    for (name, size) in [
        ("prim_quads", (3 * 256 + 12, 256)),
        ("sphere-coarse", (3 * 500 + 12, 500)),
    ] {
        let path = dir.join("images").join(format!("diff-{name}.png"));
        let img = compare::read_image(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(img.dimensions(), size, "{name}");
        assert!(md.contains(&format!("![{name}](images/diff-{name}.png)")), "{md}");
    }
}
