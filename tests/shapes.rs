//! GLU quadrics, GLUT shapes and GLUT fonts against the real libraries, and
//! the raster position and glBitmap against Mesa.
//!
//! Two kinds of check:
//! - **Geometry**: the C programs in `c_tests/shapes/` include `trace.h`,
//!   which records every vertex (with its normal and texture coordinates),
//!   primitive, bitmap and translation sent to the GL. softgl's GLU must
//!   send exactly what Mesa's libGLU (SGI's code) sends, and softgl's GLUT
//!   exactly what freeglut sends (freeglut runs on Xvfb, through
//!   /work/shared/tools/mesaref; without Xvfb those checks are skipped with
//!   a notice).
//! - **Pictures**: scenes drawn by softgl (GL and GLU/GLUT) are held to the
//!   conformance tolerance against Mesa's llvmpipe with Mesa's GLU or with
//!   freeglut (at most 0.5% of the pixels more than 2/255 off); drawn by
//!   softgl's GLU or GLUT over Mesa's GL they must be Mesa's picture exactly.
//!
//! Every comparison prints its numbers (`cargo test --test shapes -- --nocapture`).

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use softgl_harness::compare::{self, Metrics, Options};

const MESA_OSMESA: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
const MESA_GLU: &str = "/usr/lib/x86_64-linux-gnu/libGLU.so.1";
/// The conformance corpus's bound: share of pixels more than 2/255 off.
const MAX_OVER_2: f64 = 0.005;

fn source(name: &str) -> PathBuf {
    support::c_tests_dir().join("shapes").join(name)
}

fn out_dir(name: &str) -> PathBuf {
    support::output_dir("shapes-tests").join(name)
}

/// What a program is built against.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Build {
    /// softgl's headers and libraries.
    Softgl,
    /// The system's Mesa (OSMesa, GLU) and freeglut.
    System,
}

/// Compiles a program of c_tests/shapes/ (with the GL recorder's exports
/// and libdl when `traced`).
fn cc(name: &str, build: Build, glut: bool, traced: bool) -> PathBuf {
    let stem = Path::new(name).file_stem().unwrap().to_str().unwrap().to_owned();
    let dir = out_dir(match build {
        Build::Softgl => "bin-softgl",
        Build::System => "bin-system",
    });
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join(&stem);
    let mut cmd = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()));
    cmd.args(["-O1", "-w", "-o"]).arg(&exe).arg(source(name));
    if traced {
        cmd.arg("-rdynamic");
    }
    match build {
        Build::Softgl => {
            let lib = support::softgl_libdir();
            assert!(
                lib.join("libGL.so").exists(),
                "softgl's libdir {} is missing: run `cargo build`",
                lib.display()
            );
            if let Some(inc) = support::softgl_include_dir() {
                cmd.arg(format!("-I{}", inc.display()));
            }
            cmd.arg(format!("-L{}", lib.display()))
                .arg(format!("-Wl,-rpath,{}", lib.display()));
        }
        Build::System => {
            support::mesa_available().unwrap_or_else(|e| panic!("{e}"));
        }
    }
    if glut {
        cmd.arg("-lglut");
    }
    cmd.args(["-lOSMesa", "-lGLU", "-lGL", "-lm", "-ldl"]);
    let out = support::run_with_timeout(cmd, Duration::from_secs(120)).expect("the C compiler runs");
    assert!(out.success(), "compiling {name} for {build:?} failed:\n{}", out.stderr);
    exe
}

/// How a built program runs.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Gl {
    /// Everything softgl.
    Softgl,
    /// Mesa's OSMesa (llvmpipe) for gl*, and Mesa's GLU too when `mesa_glu`.
    Mesa { mesa_glu: bool },
}

fn run(exe: &Path, gl: Gl, args: &[&str], env: &[(&str, &str)]) -> support::RunOutput {
    let mut cmd = Command::new(exe);
    cmd.args(args).env_remove("LD_PRELOAD").envs(env.iter().copied());
    match gl {
        Gl::Softgl => {
            cmd.env_remove("GALLIUM_DRIVER");
        }
        Gl::Mesa { mesa_glu } => {
            let preload = if mesa_glu {
                format!("{MESA_OSMESA}:{MESA_GLU}")
            } else {
                MESA_OSMESA.to_owned()
            };
            cmd.env("LD_PRELOAD", preload).env("GALLIUM_DRIVER", "llvmpipe");
        }
    }
    let r = support::run_with_timeout(cmd, Duration::from_secs(120)).expect("the program starts");
    assert!(r.success(), "{} ({gl:?}) failed: {}", exe.display(), r.describe());
    r
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// Asserts two GL call records are equal, naming the first difference and
/// the section it is in.
fn assert_same_record(expected: &str, actual: &str, what: &str) {
    let (e, a): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    let vertices = e.iter().filter(|l| l.starts_with("v ")).count();
    let sections = e.iter().filter(|l| l.starts_with("== ")).count();
    eprintln!(
        "{what}: {} lines, {sections} sections, {vertices} vertices; identical: {}",
        e.len(),
        e == a
    );
    if let Some(i) = (0..e.len().max(a.len())).find(|&i| e.get(i) != a.get(i)) {
        let section = e[..i.min(e.len())]
            .iter()
            .rev()
            .find(|l| l.starts_with("== "))
            .unwrap_or(&"");
        panic!(
            "{what}: the records differ at line {} (in {section}):\n  expected: {}\n  softgl:   {}",
            i + 1,
            e.get(i).unwrap_or(&"<end>"),
            a.get(i).unwrap_or(&"<end>")
        );
    }
    assert!(vertices > 0, "{what}: the record is empty");
}

fn metrics(reference: &Path, other: &Path) -> Metrics {
    let r = compare::read_image(reference).unwrap_or_else(|e| panic!("{}: {e}", reference.display()));
    let o = compare::read_image(other).unwrap_or_else(|e| panic!("{}: {e}", other.display()));
    compare::compare(&r, &o, Options::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn assert_within_tolerance(reference: &Path, other: &Path, what: &str) {
    let m = metrics(reference, other);
    eprintln!("{what}: {m}");
    assert!(
        m.share_over_2() <= MAX_OVER_2,
        "{what}: {:.3}% of the pixels are more than 2/255 off (at most {:.1}% allowed): {m}",
        100.0 * m.share_over_2(),
        100.0 * MAX_OVER_2
    );
}

fn assert_identical(reference: &Path, other: &Path, what: &str) {
    let m = metrics(reference, other);
    eprintln!("{what}: {m}");
    assert!(m.identical(), "{what}: the pictures differ: {m}");
}

// ---- GLU quadrics --------------------------------------------------------------

#[test]
fn quadric_geometry_is_sgi_glus() {
    let dir = out_dir("quadrics-trace");
    std::fs::create_dir_all(&dir).unwrap();
    let (ours, theirs) = (dir.join("softgl.trace"), dir.join("mesa-glu.trace"));
    let exe = cc("quadrics_trace.c", Build::Softgl, false, true);
    run(&exe, Gl::Softgl, &[ours.to_str().unwrap()], &[]);
    let exe = cc("quadrics_trace.c", Build::System, false, true);
    run(&exe, Gl::Mesa { mesa_glu: true }, &[theirs.to_str().unwrap()], &[]);
    let (expected, actual) = (read(&theirs), read(&ours));
    // The degenerate calls report errors to the callback, in the same places.
    assert!(expected.contains("note error 100901") && expected.contains("note error 100900"));
    assert!(expected.contains("note other error 100901"));
    assert_same_record(&expected, &actual, "GLU quadrics (softgl GLU vs Mesa's libGLU)");
}

#[test]
fn quadric_pictures_match_mesa_glu() {
    let dir = out_dir("quadrics-scene");
    std::fs::create_dir_all(&dir).unwrap();
    let pic = |n: &str| dir.join(n);
    let softgl_exe = cc("quadrics_scene.c", Build::Softgl, false, false);
    let mesa_exe = cc("quadrics_scene.c", Build::System, false, false);
    run(
        &mesa_exe,
        Gl::Mesa { mesa_glu: true },
        &[pic("mesa.pam").to_str().unwrap()],
        &[],
    );
    run(&softgl_exe, Gl::Softgl, &[pic("softgl.pam").to_str().unwrap()], &[]);
    run(
        &softgl_exe,
        Gl::Mesa { mesa_glu: false },
        &[pic("softgl-glu-mesa-gl.pam").to_str().unwrap()],
        &[],
    );
    assert_identical(
        &pic("mesa.pam"),
        &pic("softgl-glu-mesa-gl.pam"),
        "quadrics: softgl's GLU over Mesa's GL vs Mesa's GLU",
    );
    assert_within_tolerance(
        &pic("mesa.pam"),
        &pic("softgl.pam"),
        "quadrics: softgl vs Mesa llvmpipe",
    );
}

// ---- the raster position and glBitmap ---------------------------------------------

#[test]
fn raster_position_and_bitmaps_match_mesa() {
    let dir = out_dir("raster-bitmap");
    std::fs::create_dir_all(&dir).unwrap();
    let pic = |n: &str| dir.join(n);
    let softgl_exe = cc("raster_bitmap.c", Build::Softgl, false, false);
    let mesa_exe = cc("raster_bitmap.c", Build::System, false, false);
    let mesa = run(
        &mesa_exe,
        Gl::Mesa { mesa_glu: true },
        &[pic("mesa.pam").to_str().unwrap()],
        &[],
    );
    let ours = run(&softgl_exe, Gl::Softgl, &[pic("softgl.pam").to_str().unwrap()], &[]);
    // Every GL_CURRENT_RASTER_* value and error, as llvmpipe answers them.
    let (e, a): (Vec<&str>, Vec<&str>) = (mesa.stdout.lines().collect(), ours.stdout.lines().collect());
    eprintln!("raster state: {} lines; identical: {}", e.len(), e == a);
    for (i, (x, y)) in e.iter().zip(&a).enumerate() {
        assert_eq!(x, y, "raster state line {}: Mesa vs softgl", i + 1);
    }
    assert_eq!(e.len(), a.len());
    assert!(e.iter().any(|l| l == &"GL_CURRENT_RASTER_POSITION_VALID.i 0"));
    assert_identical(&pic("mesa.pam"), &pic("softgl.pam"), "bitmaps: softgl vs Mesa llvmpipe");
    // The result does not depend on when the GL is flushed (in Mesa it does:
    // its bitmap cache draws the last bitmap with later state).
    run(
        &softgl_exe,
        Gl::Softgl,
        &[pic("softgl-no-flush.pam").to_str().unwrap()],
        &[("RASTER_NO_FLUSH", "1")],
    );
    assert_identical(
        &pic("softgl.pam"),
        &pic("softgl-no-flush.pam"),
        "bitmaps: without a flush",
    );
}

// ---- fonts -----------------------------------------------------------------------

#[test]
fn font_data_is_freeglut_s() {
    let exe = cc("dump_fonts.c", Build::System, true, false);
    for (what, file) in [("bitmap", "bitmap_fonts.txt"), ("stroke", "stroke_fonts.txt")] {
        let out = run(&exe, Gl::Softgl, &[what], &[]);
        let committed = read(&support::crate_dir().join("src/glut/font_data").join(file));
        let glyphs = committed.lines().filter(|l| l.starts_with("c ")).count();
        eprintln!(
            "{file}: {glyphs} glyphs; same as libglut's: {}",
            out.stdout == committed
        );
        assert!(
            out.stdout == committed,
            "src/glut/font_data/{file} is not libglut's {what} font data"
        );
    }
}

// ---- against freeglut on Xvfb ------------------------------------------------------

/// The mesaref tool, when it and Xvfb are there (else a notice).
fn mesaref_tool() -> Option<PathBuf> {
    let tool = support::crate_dir().join("../../shared/tools/mesaref/run.sh");
    let tool = if tool.exists() {
        tool
    } else {
        PathBuf::from("/work/shared/tools/mesaref/run.sh")
    };
    let xvfb = Command::new("sh").arg("-c").arg("command -v Xvfb").output();
    if !tool.exists() || !xvfb.is_ok_and(|o| o.status.success()) {
        eprintln!("notice: Xvfb or the mesaref tool is missing; the comparison with freeglut is skipped");
        return None;
    }
    Some(tool)
}

/// Runs a c_tests/shapes program with freeglut + Mesa on Xvfb. `Err` when
/// mesaref could not run it (a notice, not a failure, except for a build
/// error).
fn mesaref(tool: &Path, name: &str, png: &Path, env: &[(&str, &str)]) -> Result<String, String> {
    let out = Command::new("bash")
        .arg(tool)
        .arg(source(name))
        .arg(png)
        .env("REF_TIMEOUT", "60")
        .env("REF_CFLAGS", "-rdynamic")
        .env("REF_LDLIBS", "-ldl")
        .envs(env.iter().copied())
        .output()
        .expect("run.sh runs");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_ne!(out.status.code(), Some(2), "mesaref could not build {name}:\n{err}");
    Ok(err)
}

/// Records a traced GLUT program's calls with freeglut (on Xvfb) and with
/// softgl's GLUT, and compares the records.
fn compare_glut_records(name: &str, what: &str) {
    let Some(tool) = mesaref_tool() else { return };
    let dir = out_dir(&format!("{name}-trace"));
    std::fs::create_dir_all(&dir).unwrap();
    let (ours, theirs) = (dir.join("softgl.trace"), dir.join("freeglut.trace"));
    let _ = std::fs::remove_file(&theirs);
    let log = mesaref(
        &tool,
        &format!("{name}.c"),
        &dir.join("unused.png"),
        &[("TRACE_OUT", theirs.to_str().unwrap())],
    )
    .unwrap();
    // The program records during its first display and exits (status 0).
    if !log.contains("prog_exit=0") || !theirs.exists() {
        eprintln!("notice: freeglut did not run {name}.c; comparison skipped:\n{log}");
        return;
    }
    let exe = cc(&format!("{name}.c"), Build::Softgl, true, true);
    run(&exe, Gl::Softgl, &[], &[("TRACE_OUT", ours.to_str().unwrap())]);
    assert_same_record(&read(&theirs), &read(&ours), what);
}

#[test]
fn glut_shape_geometry_is_freeglut_s() {
    compare_glut_records("glut_shapes_trace", "GLUT shapes (softgl GLUT vs freeglut)");
}

#[test]
fn glut_font_calls_are_freeglut_s() {
    compare_glut_records("glut_fonts_trace", "GLUT fonts (softgl GLUT vs freeglut)");
}

/// A GLUT program's first frame: with freeglut + Mesa (mesaref), with
/// softgl's GLUT over Mesa's GL, and with softgl; the first must equal the
/// second and be within tolerance of the third.
fn compare_glut_pictures(name: &str) -> Option<PathBuf> {
    let tool = mesaref_tool()?;
    let dir = out_dir(&format!("{name}-pictures"));
    std::fs::create_dir_all(&dir).unwrap();
    let freeglut = dir.join("freeglut.png");
    let _ = std::fs::remove_file(&freeglut);
    let log = mesaref(&tool, &format!("{name}.c"), &freeglut, &[]).unwrap();
    if !freeglut.exists() {
        eprintln!("notice: mesaref could not render {name}.c; comparison skipped:\n{log}");
        return None;
    }
    let exe = cc(&format!("{name}.c"), Build::Softgl, true, false);
    let over_mesa = dir.join("softgl-glut-mesa-gl.png");
    run(
        &exe,
        Gl::Mesa { mesa_glu: true },
        &[],
        &[("SOFTGL_OUTPUT", over_mesa.to_str().unwrap())],
    );
    let ours = dir.join("softgl.png");
    run(&exe, Gl::Softgl, &[], &[("SOFTGL_OUTPUT", ours.to_str().unwrap())]);
    assert_identical(
        &freeglut,
        &over_mesa,
        &format!("{name}: softgl's GLUT over Mesa vs freeglut"),
    );
    assert_within_tolerance(&freeglut, &ours, &format!("{name}: softgl vs freeglut + llvmpipe"));
    Some(freeglut)
}

#[test]
fn glut_shape_pictures_match_freeglut() {
    compare_glut_pictures("glut_shapes");
}

#[test]
fn glut_text_matches_freeglut_and_prebuilt_binaries_run() {
    let Some(freeglut) = compare_glut_pictures("glut_text") else {
        return;
    };
    // Built against the system's freeglut, Mesa and headers, run on softgl
    // through the loader: the font handles are the program's copies of
    // freeglut's symbols.
    let exe = cc("glut_text.c", Build::System, true, false);
    let dir = out_dir("glut_text-pictures");
    let prebuilt = dir.join("prebuilt-on-softgl.png");
    run(
        &exe,
        Gl::Softgl,
        &[],
        &[
            ("LD_LIBRARY_PATH", support::softgl_libdir().to_str().unwrap()),
            ("SOFTGL_OUTPUT", prebuilt.to_str().unwrap()),
        ],
    );
    assert_identical(
        &dir.join("softgl.png"),
        &prebuilt,
        "glut_text: prebuilt binary on softgl",
    );
    assert_within_tolerance(&freeglut, &prebuilt, "glut_text: prebuilt binary vs freeglut");
}
