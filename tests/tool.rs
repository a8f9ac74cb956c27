//! Tests of the `softgl` tool: the cc wrapper, how programs are built and
//! run, the messages for each way a run can fail, and `softgl demo`.
//!
//! Most use small C fixtures that write the file SOFTGL_OUTPUT names
//! themselves, so they test the tool without needing softgl to draw; the
//! last renders the real examples.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const SOFTGL: &str = env!("CARGO_BIN_EXE_softgl");
const CRATE_ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// softgl's libdir as the tool finds it: next to the executable.
fn libdir() -> PathBuf {
    Path::new(SOFTGL).parent().unwrap().join("lib")
}

/// A scratch folder of one test, emptied first.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("softgl-tooltest-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn softgl(args: &[&str]) -> Command {
    let mut cmd = Command::new(SOFTGL);
    cmd.args(args);
    cmd.env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .env_remove("CC");
    cmd
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// The last line of stderr, where the tool's one-line error is.
fn last_error_line(out: &Output) -> String {
    text(&out.stderr).lines().last().unwrap_or("").to_string()
}

/// A C program that does not draw but writes what a GLUT program would:
/// the file SOFTGL_OUTPUT names, here holding the variables it was run
/// with and its arguments, one `NAME=value` per line.
const REPORTER: &str = r#"
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
static void show(FILE *f, const char *name)
{
    const char *v = getenv(name);
    fprintf(f, "%s=%s\n", name, v ? v : "(unset)");
}
int main(int argc, char **argv)
{
    int i;
    char cwd[4096];
    const char *out = getenv("SOFTGL_OUTPUT");
    FILE *f;
    if (!out) return 9;
    f = fopen(out, "w");
    if (!f) return 8;
    fprintf(f, "cwd=%s\n", getcwd(cwd, sizeof cwd) ? cwd : "?");
    show(f, "SOFTGL_FRAMES");
    show(f, "SOFTGL_SIZE");
    show(f, "SOFTGL_EVENTS");
    show(f, "SOFTGL_ALPHA");
    show(f, "LD_PRELOAD");
    show(f, "GALLIUM_DRIVER");
    show(f, "LD_LIBRARY_PATH");
    show(f, "SOFTGL_VERBOSE");
    show(f, "SOFTGL_QUALITY");
    show(f, "SOFTGL_SHADING");
    show(f, "SOFTGL_SPECULAR");
    for (i = 1; i < argc; i++)
        fprintf(f, "arg=%s\n", argv[i]);
    fclose(f);
    return 0;
}
"#;

fn report_value(report: &str, name: &str) -> String {
    let prefix = format!("{name}=");
    report
        .lines()
        .find_map(|l| l.strip_prefix(&prefix))
        .unwrap_or_else(|| panic!("{name} missing from the report:\n{report}"))
        .to_string()
}

#[test]
fn cc_wrapper_puts_softgl_paths_before_the_arguments() {
    let dir = scratch("cc-flags");
    // a stand-in compiler that records its arguments and fails with 7
    let log = dir.join("args.txt");
    let fake = write(
        &dir,
        "fakecc",
        &format!(
            "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done > '{}'\nexit 7\n",
            log.display()
        ),
    );
    std::fs::set_permissions(&fake, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();

    let include = dir.join("inc");
    let out = softgl(&["cc", "-o", "prog", "prog.c", "-lglut", "-lGL"])
        .env("CC", &fake)
        .env("SOFTGL_INCLUDE", &include)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(7), "the compiler's status is passed on");
    let args: Vec<String> = std::fs::read_to_string(&log)
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    let lib = libdir();
    assert_eq!(
        args,
        vec![
            format!("-I{}", include.display()),
            format!("-L{}", lib.display()),
            format!("-Wl,-rpath,{}", lib.display()),
            "-o".into(),
            "prog".into(),
            "prog.c".into(),
            "-lglut".into(),
            "-lGL".into(),
        ]
    );

    // another libdir; and without softgl headers (and no override) no -I at all
    let other = dir.join("otherlib");
    std::fs::create_dir(&other).unwrap();
    std::fs::write(other.join("libGL.so.1"), b"").unwrap();
    let out = softgl(&["cc", "-c", "x.c"])
        .env("CC", &fake)
        .env("SOFTGL_LIBDIR", &other)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(7));
    let args: Vec<String> = std::fs::read_to_string(&log)
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    let headers = Path::new(CRATE_ROOT).join("include");
    let mut expected = Vec::new();
    if headers.join("GL/gl.h").is_file() {
        expected.push(format!("-I{}", headers.display()));
    }
    expected.extend([
        format!("-L{}", other.display()),
        format!("-Wl,-rpath,{}", other.display()),
        "-c".into(),
        "x.c".into(),
    ]);
    assert_eq!(args, expected);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn cc_wrapper_builds_a_program_that_finds_softgl_by_its_run_path() {
    let dir = scratch("cc-real");
    let src = write(&dir, "hello.c", "int main(void) { return 0; }\n");
    let exe = dir.join("hello");
    let out = softgl(&["cc", "-o", exe.to_str().unwrap(), src.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let dynamic = Command::new("readelf")
        .args(["-d", exe.to_str().unwrap()])
        .output()
        .unwrap();
    let dynamic = text(&dynamic.stdout);
    let runpath = dynamic
        .lines()
        .find(|l| l.contains("(RUNPATH)") || l.contains("(RPATH)"))
        .unwrap_or_else(|| panic!("no run path in:\n{dynamic}"));
    assert!(runpath.contains(libdir().to_str().unwrap()), "{runpath}");
    assert!(Command::new(&exe).status().unwrap().success());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn compile_failure_shows_the_compiler_output() {
    let dir = scratch("compile-fail");
    let src = write(&dir, "broken.c", "int main(void) {\n    return 0 +;\n}\n");
    let out = softgl(&["run", src.to_str().unwrap()]).output().unwrap();
    assert_eq!(out.status.code(), Some(3));
    let err = text(&out.stderr);
    assert!(
        err.contains("broken.c:2"),
        "the compiler's own message is shown:\n{err}"
    );
    assert!(err.contains("error"), "{err}");
    let last = last_error_line(&out);
    assert!(
        last.starts_with("softgl: error: compiling ") && last.contains("broken.c failed"),
        "{last}"
    );
    assert!(!dir.join("broken.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn old_style_code_is_retried_with_gnu89() {
    let dir = scratch("gnu89");
    // a plain `inline` function: C99 and later emit no out-of-line copy (so
    // an unoptimised build fails to link), GNU C89 does
    let src = write(
        &dir,
        "old.c",
        "inline int twice(int x) { return 2 * x; }\nint main(void) { return twice(0); }\n",
    );
    // it does not draw: what matters is that it compiled and ran
    let out = softgl(&["run", src.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = text(&out.stderr);
    assert!(err.contains("softgl: note: compiled with -std=gnu89"), "{err}");
    assert!(
        last_error_line(&out).contains("old exited normally but wrote no PNG"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn missing_compiler_is_named() {
    let dir = scratch("no-cc");
    let src = write(&dir, "p.c", "int main(void) { return 0; }\n");
    let empty = dir.join("emptybin");
    std::fs::create_dir(&empty).unwrap();
    let out = softgl(&["run", src.to_str().unwrap()])
        .env("PATH", &empty)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(4));
    let last = last_error_line(&out);
    assert!(last.starts_with("softgl: error: no C compiler found"), "{last}");
    assert!(last.contains("gcc") && last.contains("set CC"), "{last}");

    let out = softgl(&["cc", "p.c"]).env("PATH", &empty).output().unwrap();
    assert_eq!(out.status.code(), Some(4));
    assert!(last_error_line(&out).contains("no C compiler found"));

    let out = softgl(&["run", src.to_str().unwrap()])
        .env("CC", "/no/such/cc")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(4));
    assert!(
        last_error_line(&out).contains("CC=/no/such/cc was not found"),
        "{}",
        last_error_line(&out)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn crash_names_the_signal() {
    let dir = scratch("crash");
    let segv = write(&dir, "segv.c", "int main(void) { *(volatile int *)0 = 1; return 0; }\n");
    let out = softgl(&["run", segv.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let last = last_error_line(&out);
    assert!(
        last.contains("segv crashed: killed by signal 11 (SIGSEGV, segmentation fault"),
        "{last}"
    );

    // frames written before the crash are kept, and counted in the message
    let late = write(
        &dir,
        "late.c",
        "#include <stdio.h>\n#include <stdlib.h>\nint main(void) {\n\
         FILE *f = fopen(getenv(\"SOFTGL_OUTPUT\"), \"w\"); fputs(\"frame\", f); fclose(f);\n\
         *(volatile int *)0 = 1; return 0; }\n",
    );
    let out = softgl(&["run", late.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let last = last_error_line(&out);
    assert!(
        last.contains("SIGSEGV") && last.contains(") (after writing 1 PNG); run it again with --keep"),
        "{last}"
    );
    assert_eq!(std::fs::read_to_string(dir.join("late.png")).unwrap(), "frame");

    let abrt = write(&dir, "abrt.c", "#include <stdlib.h>\nint main(void) { abort(); }\n");
    let out = softgl(&["run", abrt.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        last_error_line(&out).contains("signal 6 (SIGABRT"),
        "{}",
        last_error_line(&out)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn nonzero_exit_no_frame_and_timeout_are_told_apart() {
    let dir = scratch("exits");
    let three = write(&dir, "three.c", "int main(void) { return 3; }\n");
    let out = softgl(&["run", three.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        last_error_line(&out).contains("three exited with status 3"),
        "{}",
        last_error_line(&out)
    );

    let quiet = write(&dir, "quiet.c", "int main(void) { return 0; }\n");
    let out = softgl(&["run", quiet.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let last = last_error_line(&out);
    assert!(last.contains("quiet exited normally but wrote no PNG"), "{last}");

    let hang = write(
        &dir,
        "hang.c",
        "#include <unistd.h>\nint main(void) { for (;;) pause(); }\n",
    );
    let out = softgl(&["run", hang.to_str().unwrap(), "--timeout", "0.3"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let last = last_error_line(&out);
    assert!(
        last.contains("hang did not finish within 0.3 s and was killed"),
        "{last}"
    );
    assert!(last.contains("--timeout"), "{last}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn missing_libdir_says_to_build() {
    let dir = scratch("no-libdir");
    let out = softgl(&["run", "x.c"]).env("SOFTGL_LIBDIR", &dir).output().unwrap();
    assert_eq!(out.status.code(), Some(4));
    let last = last_error_line(&out);
    assert!(
        last.contains(&format!("{}/libGL.so.1 not found", dir.display())),
        "{last}"
    );
    assert!(last.contains("SOFTGL_LIBDIR"), "{last}");

    // a copy of the tool with no lib/ beside it
    let copy = dir.join("softgl");
    std::fs::copy(SOFTGL, &copy).unwrap();
    let out = Command::new(&copy)
        .args(["run", "x.c"])
        .env_remove("SOFTGL_LIBDIR")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(4));
    let last = last_error_line(&out);
    assert!(last.contains("softgl's libraries are missing"), "{last}");
    assert!(last.contains("run `cargo build`"), "{last}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn run_maps_its_options_onto_the_environment_and_collects_the_png() {
    let dir = scratch("contract");
    let src = write(&dir, "reporter.c", REPORTER);
    let target = dir.join("pictures").join("shot.png");
    let out = softgl(&[
        "run",
        src.to_str().unwrap(),
        "-o",
        target.to_str().unwrap(),
        "--frames",
        "1,3-4",
        "--size",
        "64x48",
        "--events",
        "key:x key:y",
        "--alpha",
        "--verbose",
        "--",
        "first arg",
        "-v",
    ])
    .env_remove("LD_PRELOAD")
    .output()
    .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(
        text(&out.stdout).trim(),
        target.display().to_string(),
        "the PNGs written are listed"
    );
    let report = std::fs::read_to_string(&target).unwrap();
    assert_eq!(report_value(&report, "SOFTGL_FRAMES"), "1,3-4");
    assert_eq!(report_value(&report, "SOFTGL_SIZE"), "64x48");
    assert_eq!(report_value(&report, "SOFTGL_EVENTS"), "key:x key:y");
    assert_eq!(report_value(&report, "SOFTGL_ALPHA"), "1");
    assert_eq!(report_value(&report, "SOFTGL_VERBOSE"), "1");
    assert_eq!(report_value(&report, "LD_PRELOAD"), "(unset)");
    assert_eq!(report_value(&report, "GALLIUM_DRIVER"), "(unset)");
    assert!(report_value(&report, "LD_LIBRARY_PATH").starts_with(libdir().to_str().unwrap()));
    let args: Vec<&str> = report.lines().filter_map(|l| l.strip_prefix("arg=")).collect();
    assert_eq!(args, vec!["first arg", "-v"]);

    // without options: nothing set, <name>.png in the current folder
    let out = softgl(&["run", src.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = std::fs::read_to_string(dir.join("reporter.png")).unwrap();
    for name in [
        "SOFTGL_FRAMES",
        "SOFTGL_SIZE",
        "SOFTGL_EVENTS",
        "SOFTGL_ALPHA",
        "SOFTGL_QUALITY",
        "SOFTGL_SHADING",
        "SOFTGL_SPECULAR",
    ] {
        assert_eq!(report_value(&report, name), "(unset)", "{name}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn quality_shading_and_specular_become_softgl_variables() {
    let dir = scratch("modes");
    let src = write(&dir, "reporter.c", REPORTER);
    let run = |extra: &[&str]| {
        let mut args = vec!["run", src.to_str().unwrap(), "-o", "r.png"];
        args.extend_from_slice(extra);
        let out = softgl(&args)
            .current_dir(&dir)
            .env_remove("SOFTGL_QUALITY")
            .env_remove("SOFTGL_SHADING")
            .env_remove("SOFTGL_SPECULAR")
            .output()
            .unwrap();
        assert!(out.status.success(), "{extra:?}: {}", text(&out.stderr));
        std::fs::read_to_string(dir.join("r.png")).unwrap()
    };
    let r = run(&["--quality", "exact", "--shading=phong", "--specular", "phong"]);
    assert_eq!(report_value(&r, "SOFTGL_QUALITY"), "exact");
    assert_eq!(report_value(&r, "SOFTGL_SHADING"), "phong");
    assert_eq!(report_value(&r, "SOFTGL_SPECULAR"), "phong");
    let r = run(&["--quality", "fast"]);
    assert_eq!(report_value(&r, "SOFTGL_QUALITY"), "fast");
    assert_eq!(report_value(&r, "SOFTGL_SHADING"), "(unset)");
    assert_eq!(report_value(&r, "SOFTGL_SPECULAR"), "(unset)");
    let r = run(&["--shading", "gouraud", "--specular", "blinn", "--quality", "conformant"]);
    assert_eq!(report_value(&r, "SOFTGL_QUALITY"), "conformant");
    assert_eq!(report_value(&r, "SOFTGL_SHADING"), "gouraud");
    assert_eq!(report_value(&r, "SOFTGL_SPECULAR"), "blinn");

    // demo passes them to every render, and says so in its count
    let examples = dir.join("examples");
    std::fs::create_dir(&examples).unwrap();
    write(
        &examples,
        "alpha.c",
        &format!("/* softgl-demo: --size 8x8 */\n{REPORTER}"),
    );
    let out_dir = dir.join("out");
    let out = softgl(&[
        "demo",
        "--examples",
        examples.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--shading",
        "phong",
    ])
    .env_remove("SOFTGL_QUALITY")
    .output()
    .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("rendered on softgl (shading phong), 1 PNGs"),
        "{}",
        text(&out.stdout)
    );
    let r = std::fs::read_to_string(out_dir.join("alpha.png")).unwrap();
    assert_eq!(report_value(&r, "SOFTGL_SHADING"), "phong");
    assert_eq!(report_value(&r, "SOFTGL_QUALITY"), "(unset)");
    let _ = std::fs::remove_dir_all(&dir);
}

/// An "OSMesa program" for `softgl diff --osmesa` that draws nothing: it
/// writes a 1x1 PAM to argv[1] whose red is 255 when SOFTGL_QUALITY is
/// `exact`, green 255 when SOFTGL_SHADING is `phong`, blue 255 when
/// SOFTGL_SPECULAR is `phong`.
const MODE_PICTURE: &str = r#"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static int is(const char *name, const char *value)
{
    const char *v = getenv(name);
    return v && !strcmp(v, value) ? 255 : 0;
}
int main(int argc, char **argv)
{
    FILE *f;
    if (argc < 2 || !(f = fopen(argv[1], "wb"))) return 9;
    fprintf(f, "P7\nWIDTH 1\nHEIGHT 1\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n");
    fputc(is("SOFTGL_QUALITY", "exact"), f);
    fputc(is("SOFTGL_SHADING", "phong"), f);
    fputc(is("SOFTGL_SPECULAR", "phong"), f);
    fputc(255, f);
    return fclose(f) ? 8 : 0;
}
"#;

#[test]
fn diff_gives_the_modes_to_the_softgl_run_only() {
    if !Path::new("/usr/lib/x86_64-linux-gnu/libOSMesa.so.8").exists() {
        panic!("Mesa's OSMesa is missing: apt-get install libosmesa6 libglu1-mesa");
    }
    let dir = scratch("diff-modes");
    let src = write(&dir, "modes.c", MODE_PICTURE);
    let out_dir = dir.join("out");
    let diff = |extra: &[&str]| {
        let mut args = vec!["diff", src.to_str().unwrap(), "--osmesa", "--json", "--out"];
        args.push(out_dir.to_str().unwrap());
        args.extend_from_slice(extra);
        softgl(&args)
            .env_remove("SOFTGL_QUALITY")
            .env_remove("SOFTGL_SHADING")
            .env_remove("SOFTGL_SPECULAR")
            .output()
            .unwrap()
    };
    let pixel = |name: &str| {
        softgl_harness::compare::read_image(&out_dir.join(name))
            .unwrap()
            .get_pixel(0, 0)
            .0
    };

    let out = diff(&["--quality", "exact", "--specular", "phong"]);
    let json = text(&out.stdout);
    assert!(out.status.success(), "{json}{}", text(&out.stderr));
    assert_eq!(pixel("softgl.png"), [255, 0, 255, 255], "softgl's run got both");
    assert_eq!(pixel("mesa.png"), [0, 0, 0, 255], "Mesa's run got neither");
    assert!(json.contains("\"max_diff\": 255"), "{json}");
    assert!(json.contains("\"quality\": \"exact\""), "{json}");
    assert!(json.contains("\"shading\": \"gouraud\""), "{json}");
    assert!(json.contains("\"specular\": \"phong\""), "{json}");

    // without them the two runs agree, and the text names no modes
    let out = diff(&[]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(pixel("softgl.png"), [0, 0, 0, 255]);
    assert!(text(&out.stdout).contains("\"max_diff\": 0"), "{}", text(&out.stdout));
    let mut args = vec![
        "diff",
        src.to_str().unwrap(),
        "--osmesa",
        "--out",
        out_dir.to_str().unwrap(),
    ];
    args.extend(["--shading", "phong"]);
    let out = softgl(&args).env_remove("SOFTGL_SHADING").output().unwrap();
    assert!(
        text(&out.stdout).starts_with("modes: softgl (shading phong) against Mesa llvmpipe, 1x1"),
        "{}",
        text(&out.stdout)
    );
    assert_eq!(pixel("softgl.png"), [0, 255, 0, 255]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_frame_file_is_moved_and_stale_files_do_not_count() {
    let dir = scratch("frames");
    // writes <output>-0001.png and -0002.png, as GLUT does for several frames
    let src = write(
        &dir,
        "two.c",
        r#"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
int main(void)
{
    char name[4096];
    const char *out = getenv("SOFTGL_OUTPUT");
    size_t n = strlen(out) - 4;
    int i;
    for (i = 1; i <= 2; i++) {
        FILE *f;
        sprintf(name, "%.*s-%04d.png", (int) n, out, i);
        f = fopen(name, "w");
        fprintf(f, "frame %d\n", i);
        fclose(f);
    }
    return 0;
}
"#,
    );
    let out = softgl(&["run", src.to_str().unwrap(), "-o", "out/", "--frames", "all"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout), "out/two-0001.png\nout/two-0002.png\n");
    assert_eq!(
        std::fs::read_to_string(dir.join("out/two-0002.png")).unwrap(),
        "frame 2\n"
    );

    // an old picture at the target does not hide a program that drew nothing
    std::fs::write(dir.join("quiet.png"), b"old").unwrap();
    let quiet = write(&dir, "quiet.c", "int main(void) { return 0; }\n");
    let out = softgl(&["run", quiet.to_str().unwrap()])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(last_error_line(&out).contains("wrote no PNG"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn existing_binary_runs_on_softgl_and_gl_mesa_preloads_osmesa() {
    let dir = scratch("binary");
    let src = write(&dir, "reporter.c", REPORTER);
    let exe = dir.join("reporter");
    let built = softgl(&["cc", "-o", exe.to_str().unwrap(), src.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(built.status.success(), "{}", text(&built.stderr));

    let out = softgl(&["run", "./reporter", "-o", "a.png"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = std::fs::read_to_string(dir.join("a.png")).unwrap();
    assert!(report_value(&report, "LD_LIBRARY_PATH").starts_with(libdir().to_str().unwrap()));

    let out = softgl(&["run", "./reporter", "-o", "m.png", "--gl", "mesa-softpipe"])
        .current_dir(&dir)
        .env_remove("LD_PRELOAD")
        .output()
        .unwrap();
    let osmesa = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
    if Path::new(osmesa).exists() {
        assert!(out.status.success(), "{}", text(&out.stderr));
        let report = std::fs::read_to_string(dir.join("m.png")).unwrap();
        assert_eq!(
            report_value(&report, "LD_PRELOAD"),
            format!("{osmesa}:/usr/lib/x86_64-linux-gnu/libGLU.so.1")
        );
        assert_eq!(report_value(&report, "GALLIUM_DRIVER"), "softpipe");
    } else {
        assert_eq!(out.status.code(), Some(4));
        assert!(last_error_line(&out).contains("install the Debian package libosmesa6"));
    }

    let out = softgl(&["run", "./nothing-here"]).current_dir(&dir).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(last_error_line(&out).contains("./nothing-here does not exist"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_options_are_usage_errors() {
    for (args, needle) in [
        (vec!["run", "x.c", "--size", "big"], "bad --size `big`"),
        (vec!["run", "x.c", "--frames", "0"], "bad --frames `0`"),
        (vec!["run", "x.c", "--gl", "vulkan"], "unknown --gl `vulkan`"),
        (
            vec!["run", "x.c", "--quality", "best"],
            "bad --quality `best`: use conformant, fast or exact",
        ),
        (
            vec!["run", "x.c", "--shading", "flat"],
            "bad --shading `flat`: use gouraud or phong",
        ),
        (
            vec!["run", "x.c", "--specular=cook"],
            "bad --specular `cook`: use blinn or phong",
        ),
        (vec!["run", "x.c", "--quality"], "--quality needs a value"),
        (
            vec!["run", "x.c", "--gl", "mesa", "--shading", "phong"],
            "shading phong: these choose how softgl draws, and with --gl mesa Mesa draws",
        ),
        (vec!["demo", "--quality", "slow"], "bad --quality `slow`"),
        (
            vec!["demo", "--gl", "mesa-softpipe", "--quality", "exact"],
            "with --gl mesa-softpipe Mesa draws",
        ),
        (vec!["diff", "x.c", "--specular", "ward"], "bad --specular `ward`"),
        (vec!["run", "x.c", "--bogus"], "unknown option --bogus"),
        (vec!["run"], "needs a C source"),
        (vec!["frobnicate"], "unknown command `frobnicate`"),
    ] {
        let out = softgl(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            last_error_line(&out).contains(needle),
            "{args:?}: {}",
            last_error_line(&out)
        );
    }
    let out = softgl(&["run", "--help"]).output().unwrap();
    assert!(out.status.success() && text(&out.stdout).contains("--frames SPEC"));
    for command in ["run", "diff", "demo"] {
        let out = softgl(&[command, "--help"]).output().unwrap();
        let help = text(&out.stdout);
        for flag in ["--quality MODE", "--shading MODE", "--specular MODE"] {
            assert!(help.contains(flag), "softgl {command} --help lacks {flag}:\n{help}");
        }
    }
    let out = softgl(&["help", "demo"]).output().unwrap();
    assert!(out.status.success() && text(&out.stdout).contains("softgl-demo moved:"));
}

#[test]
fn demo_lists_every_program_with_a_final_count() {
    let dir = scratch("demo");
    let examples = dir.join("examples");
    std::fs::create_dir(&examples).unwrap();
    write(
        &examples,
        "alpha.c",
        &format!("/* softgl-demo: --size 8x8\n * softgl-demo turned: --events \"key:t\" */\n{REPORTER}"),
    );
    write(&examples, "broken.c", "int main(void) { return 0 +; }\n");
    write(&examples, "quiet.c", "int main(void) { return 0; }\n");
    let out_dir = dir.join("out");
    let out = softgl(&[
        "demo",
        "--examples",
        examples.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ])
    .output()
    .unwrap();
    assert_eq!(out.status.code(), Some(1), "a failure makes demo fail");
    let stdout = text(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 4, "{stdout}");
    let o = out_dir.display();
    assert_eq!(lines[0], format!("ok    alpha   {o}/alpha.png {o}/alpha-turned.png"));
    assert!(lines[1].starts_with("FAIL  broken  compiling "), "{}", lines[1]);
    assert!(
        lines[2].starts_with("FAIL  quiet   quiet exited normally but wrote no PNG"),
        "{}",
        lines[2]
    );
    assert_eq!(
        lines[3],
        format!("softgl demo: 1 of 3 programs rendered on softgl (2 failed: broken, quiet), 2 PNGs in {o}")
    );
    // each frame got its own options
    let main = std::fs::read_to_string(out_dir.join("alpha.png")).unwrap();
    assert_eq!(report_value(&main, "SOFTGL_SIZE"), "8x8");
    assert_eq!(report_value(&main, "SOFTGL_EVENTS"), "(unset)");
    assert_eq!(
        Path::new(&report_value(&main, "cwd")),
        examples.canonicalize().unwrap(),
        "a demo program runs in its own folder"
    );
    let turned = std::fs::read_to_string(out_dir.join("alpha-turned.png")).unwrap();
    assert_eq!(report_value(&turned, "SOFTGL_EVENTS"), "key:t");
    assert_eq!(report_value(&turned, "SOFTGL_SIZE"), "(unset)");

    // picking one program by name
    let out = softgl(&[
        "demo",
        "--examples",
        examples.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "alpha",
    ])
    .output()
    .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout).lines().count(), 2);
    let out = softgl(&["demo", "--examples", examples.to_str().unwrap(), "nosuch"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(last_error_line(&out).contains("alpha, broken, quiet"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn examples_render_to_pngs_on_softgl() {
    let dir = scratch("examples");
    let sphere = Path::new(CRATE_ROOT).join("examples_c/sphere.c");
    let png = dir.join("sphere.png");
    let out = softgl(&["run", sphere.to_str().unwrap(), "-o", png.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let img = image::open(&png).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (500, 500));
    // background corner black; the middle of the smooth (right) sphere lit blue
    assert_eq!(img.get_pixel(5, 5).0, [0, 0, 0]);
    let [r, g, b] = img.get_pixel(412, 250).0;
    assert!(b > 100 && b > r && b > g, "right sphere centre {:?}", [r, g, b]);

    // the same program on Mesa's GL, through softgl's GLUT
    if Path::new("/usr/lib/x86_64-linux-gnu/libOSMesa.so.8").exists() {
        let mesa_png = dir.join("sphere-mesa.png");
        let out = softgl(&[
            "run",
            sphere.to_str().unwrap(),
            "--gl",
            "mesa",
            "-o",
            mesa_png.to_str().unwrap(),
        ])
        .output()
        .unwrap();
        assert!(out.status.success(), "{}", text(&out.stderr));
        let img = image::open(&mesa_png).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), (500, 500));
        assert_eq!(img.get_pixel(5, 5).0, [0, 0, 0]);
        let [r, g, b] = img.get_pixel(412, 250).0;
        assert!(b > 100 && b > r && b > g, "Mesa: right sphere centre {:?}", [r, g, b]);
    }

    // one program through demo (all of them would make the test slow):
    // its frames exist and the scripted ones differ from the first
    let out_dir = dir.join("demo");
    let out = softgl(&["demo", "--out", out_dir.to_str().unwrap(), "cube_view"])
        .output()
        .unwrap();
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", text(&out.stderr));
    assert!(stdout.starts_with("ok    cube_view  "), "{stdout}");
    let start = image::open(out_dir.join("cube_view.png")).unwrap().to_rgb8();
    assert_eq!(start.dimensions(), (500, 500));
    for frame in ["moved", "spin", "spin-z"] {
        let other = image::open(out_dir.join(format!("cube_view-{frame}.png")))
            .unwrap()
            .to_rgb8();
        assert_eq!(other.dimensions(), (500, 500));
        assert_ne!(start, other, "the {frame} frame looks like the first one");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn shading_phong_changes_only_the_smooth_sphere() {
    let dir = scratch("sphere-modes");
    let sphere = Path::new(CRATE_ROOT).join("examples_c/sphere.c");
    let render = |name: &str, extra: &[&str]| {
        let png = dir.join(format!("{name}.png"));
        let mut args = vec!["run", sphere.to_str().unwrap(), "-o", png.to_str().unwrap()];
        args.extend_from_slice(extra);
        let out = softgl(&args)
            .env_remove("SOFTGL_QUALITY")
            .env_remove("SOFTGL_SHADING")
            .env_remove("SOFTGL_SPECULAR")
            .output()
            .unwrap();
        assert!(out.status.success(), "{extra:?}: {}", text(&out.stderr));
        image::open(&png).unwrap().to_rgb8()
    };
    let default = render("default", &[]);
    // naming the defaults is the default
    let named = render(
        "named",
        &["--shading", "gouraud", "--specular", "blinn", "--quality", "conformant"],
    );
    assert!(default == named, "the default options changed the picture");
    let phong = render("phong", &["--shading", "phong"]);
    assert_eq!(phong.dimensions(), (500, 500));
    // the spheres are centred at x = 88 (wire frame, unlit), 250 (flat) and
    // 412 (smooth); per-pixel shading concerns only smooth lit polygons
    let column_diff = |x0: u32, x1: u32| {
        let (mut differing, mut max) = (0u32, 0u8);
        for y in 0..500 {
            for x in x0..x1 {
                let (a, b) = (default.get_pixel(x, y).0, phong.get_pixel(x, y).0);
                let d = (0..3).map(|k| a[k].abs_diff(b[k])).max().unwrap();
                differing += u32::from(d > 0);
                max = max.max(d);
            }
        }
        (differing, max)
    };
    assert_eq!(column_diff(0, 169), (0, 0), "the wire frame changed");
    assert_eq!(column_diff(169, 331), (0, 0), "the flat sphere changed");
    let (differing, max) = column_diff(331, 500);
    // depth 4: 256 facets per sphere; the highlight between vertices shows
    assert!(differing > 1000, "only {differing} pixels of the smooth sphere changed");
    assert!(max > 16, "the smooth sphere changed by at most {max}/255");
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- unimplemented features: run/diff/demo notes, --strict, --check -----------

/// A GLUT program that uses two things softgl does not implement (two
/// functions of the imaging subset) and makes one mistake of its own (a
/// glPopMatrix too many).
const USES_UNIMPLEMENTED: &str = r#"
#include <GL/glut.h>
static void display(void)
{
    glClearColor(0.0f, 0.5f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorTable(GL_COLOR_TABLE, GL_RGB, 2, GL_RGB, GL_UNSIGNED_BYTE, 0);
    glHistogram(GL_HISTOGRAM, 256, GL_RGB, GL_FALSE);
    glPopMatrix();
    glutSwapBuffers();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("uses");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#;

#[test]
fn unimplemented_features_are_named_and_strict_fails_on_them() {
    let dir = scratch("strict");
    let src = write(&dir, "uses.c", USES_UNIMPLEMENTED);
    let src = src.to_str().unwrap();

    // without --strict: the PNG and status 0, with a note naming each
    let out = softgl(&["run", src, "-o", "a.png"]).current_dir(&dir).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(
        err.contains(
            "uses 2 things softgl does not implement yet: glColorTable (a function), glHistogram (a function)"
        ),
        "{err}"
    );
    assert!(err.contains("--strict makes this an error"), "{err}");

    // --strict: status 6, the list as the error, the PNG kept
    std::fs::remove_file(dir.join("a.png")).unwrap();
    let out = softgl(&["run", src, "-o", "a.png", "--strict"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(6), "{}", text(&out.stderr));
    let last = last_error_line(&out);
    assert!(last.starts_with("softgl: error: uses uses 2 things"), "{last}");
    assert!(
        last.contains("glColorTable (a function), glHistogram (a function)"),
        "{last}"
    );
    assert!(dir.join("a.png").is_file());

    // demo --strict: that program fails, and the count says so
    let examples = dir.join("examples");
    std::fs::create_dir(&examples).unwrap();
    std::fs::copy(dir.join("uses.c"), examples.join("uses.c")).unwrap();
    let ex = examples.to_str().unwrap();
    let out = softgl(&["demo", "--examples", ex, "--out", "demo", "--strict"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("FAIL  uses"), "{}", text(&out.stdout));
    let out = softgl(&["demo", "--examples", ex, "--out", "demo"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn diff_shows_the_unimplemented_notices() {
    if !Path::new("/usr/lib/x86_64-linux-gnu/libOSMesa.so.8").exists() {
        eprintln!("notice: Mesa's OSMesa is missing; skipped");
        return;
    }
    let dir = scratch("diff-strict");
    let src = write(&dir, "uses.c", USES_UNIMPLEMENTED);
    let src = src.to_str().unwrap();
    let out = softgl(&["diff", src, "--out", "d"]).current_dir(&dir).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let report = text(&out.stdout);
    assert!(
        report.contains("  not implemented: glColorTable (a function)\n"),
        "{report}"
    );
    assert!(
        report.contains("  not implemented: glHistogram (a function)\n"),
        "{report}"
    );

    let out = softgl(&["diff", src, "--out", "d", "--json", "--strict"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(6), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("\"unimplemented\": [\"glColorTable\", \"glHistogram\"],"),
        "{}",
        text(&out.stdout)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check_separates_mistakes_from_what_softgl_lacks() {
    let dir = scratch("check-words");
    let src = write(&dir, "uses.c", USES_UNIMPLEMENTED);
    let out = softgl(&["run", src.to_str().unwrap(), "-o", "a.png", "--check"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    let flat = err.split_whitespace().collect::<Vec<_>>().join(" ");
    let mistakes = flat.find("Your program's mistakes").expect(&err);
    let lacks = flat.find("What softgl does not implement yet").expect(&err);
    let pop = flat
        .find("glPopMatrix found the modelview matrix stack empty")
        .expect(&err);
    let table = flat
        .find("glColorTable is a function softgl does not implement yet (1 call)")
        .expect(&err);
    let histogram = flat
        .find("glHistogram is a function softgl does not implement yet (1 call)")
        .expect(&err);
    assert!(
        mistakes < pop && pop < lacks && lacks < table && lacks < histogram,
        "{err}"
    );
    assert!(!flat.contains("glHistogram is an enum"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- a display callback that never returns ------------------------------------

/// Draws frame after frame inside its display callback: red, green, then blue.
const LOOPS_IN_DISPLAY: &str = r#"
#include <GL/glut.h>
static int n;
static void display(void)
{
    for (;;) {
        n++;
        glClearColor(n == 1, n == 2, n >= 3, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glutSwapBuffers();
    }
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(16, 16);
    glutCreateWindow("loop");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#;

fn first_pixel(path: &Path) -> [u8; 3] {
    let img = softgl_harness::compare::read_image(path).unwrap();
    let p = img.get_pixel(0, 0).0;
    [p[0], p[1], p[2]]
}

#[test]
fn a_program_looping_in_display_ends_once_its_frames_are_written() {
    let dir = scratch("display-loop");
    let src = write(&dir, "loop.c", LOOPS_IN_DISPLAY);
    let src = src.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["run", src, "--timeout", "30"];
        args.extend_from_slice(extra);
        softgl(&args).current_dir(&dir).output().unwrap()
    };
    // the last frame: the newest when the loop is seen (the second swap)
    let out = run(&["-o", "last.png"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(first_pixel(&dir.join("last.png")), [0, 255, 0]);
    let out = run(&["-o", "all/f.png", "--frames", "all"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout), "all/f-0001.png\nall/f-0002.png\n");
    // frames asked for by number: the program runs until the last is drawn
    let out = run(&["-o", "some/f.png", "--frames", "1,4"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout), "some/f-0001.png\nsome/f-0004.png\n");
    assert_eq!(first_pixel(&dir.join("some/f-0004.png")), [0, 0, 255]);

    // with events left it cannot end by itself: GLUT says why, then the timeout
    events_left_run_to_the_timeout(
        &dir,
        src,
        "it draws in a loop, so the 1 scripted event(s) left can never run",
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A program looping in its display callback, given an event it can never
/// reach: GLUT says `why` on stderr, then the run ends at its 1 s timeout.
fn events_left_run_to_the_timeout(dir: &Path, src: &str, why: &str) {
    let out = softgl(&["run", src, "--events", "key:x", "--timeout", "1"])
        .current_dir(dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains(why), "{err}");
    assert!(last_error_line(&out).contains("did not finish within 1 s"), "{err}");
}

/// A single-buffered program that draws in a loop inside its display
/// callback, ending each picture with glFlush (or glFinish) and never
/// returning: red, green, then blue from the tenth picture on.
const FLUSHES_IN_DISPLAY: &str = r#"
#include <GL/glut.h>
static void display(void)
{
    int n = 0;
    for (;;) {
        n++;
        glClearColor(n < 9, n == 9, n >= 10, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        if (n % 2)
            glFlush();
        else
            glFinish();
    }
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(16, 16);
    glutCreateWindow("loop");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#;

#[test]
fn a_single_buffered_program_flushing_in_a_display_loop_ends_too() {
    let dir = scratch("flush-loop");
    let src = write(&dir, "loop.c", FLUSHES_IN_DISPLAY);
    let src = src.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["run", src, "--timeout", "30"];
        args.extend_from_slice(extra);
        softgl(&args).current_dir(&dir).output().unwrap()
    };
    // The loop is seen at the eighth flush, which is the first frame.
    let out = run(&["-o", "last.png"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(first_pixel(&dir.join("last.png")), [255, 0, 0]);
    // Frames asked for by number: each flush after that is one.
    let out = run(&["-o", "some/f.png", "--frames", "2,3"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout), "some/f-0002.png\nsome/f-0003.png\n");
    assert_eq!(first_pixel(&dir.join("some/f-0002.png")), [0, 255, 0]);
    assert_eq!(first_pixel(&dir.join("some/f-0003.png")), [0, 0, 255]);

    // With events left it cannot end by itself: GLUT says why, then the timeout.
    events_left_run_to_the_timeout(&dir, src, "the display callback flushed 100 times without returning");
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- event scripts --------------------------------------------------------

/// A 40x30 window that draws once and counts clicks.
const CLICKS: &str = r#"
#include <GL/glut.h>
static void display(void) { glClear(GL_COLOR_BUFFER_BIT); glutSwapBuffers(); }
static void mouse(int b, int s, int x, int y) { (void)b; (void)s; (void)x; (void)y; }
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(40, 30);
    glutCreateWindow("clicks");
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
"#;

#[test]
fn malformed_scripts_and_clicks_outside_are_usage_errors() {
    let dir = scratch("scripts");
    let src = write(&dir, "clicks.c", CLICKS);
    let src = src.to_str().unwrap();
    let run = |events: &str| {
        softgl(&["run", src, "-o", "c.png", "--events", events])
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let out = run("click:left:39,29");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));

    let out = run("key:a clik:left");
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    let last = last_error_line(&out);
    assert!(last.contains("token 2 `clik:left`: unknown event `clik`"), "{last}");

    std::fs::write(dir.join("script.txt"), "key:a\nclick:left:10\n").unwrap();
    let out = run("@script.txt");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        last_error_line(&out).contains("token 2 `click:left:10`"),
        "{}",
        last_error_line(&out)
    );

    // found while running: GLUT stops, and its message is the tool's error
    for (events, place) in [
        ("click:left:40,10", "40,10"),
        ("wheel:up:5,-1", "5,-1"),
        ("down:left:0,30", "0,30"),
    ] {
        let out = run(events);
        assert_eq!(out.status.code(), Some(2), "{events}: {}", text(&out.stderr));
        let last = last_error_line(&out);
        assert!(
            last.contains(&format!("{place} is outside window 1, which is 40x30")),
            "{events}: {last}"
        );
        assert!(!last.contains("exited with status"), "{last}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- a program meant for softgl that loads the system's libraries ------------

#[test]
fn a_program_loading_the_system_gl_is_told() {
    let dir = scratch("system-gl");
    let src = write(&dir, "clicks.c", CLICKS);
    if !Path::new("/usr/lib/x86_64-linux-gnu/libglut.so").exists() {
        eprintln!("notice: freeglut3-dev is missing; skipped");
        return;
    }
    // linked by hand "for softgl" from a tree that is not there: on its own
    // it loads the system's libraries
    let meant = dir.join("meant");
    let status = Command::new("cc")
        .arg("-o")
        .arg(&meant)
        .arg(&src)
        .arg(format!("-L{}", libdir().display()))
        .arg("-Wl,-rpath,/nonexistent/softgl/target/release/lib")
        .args(["-lglut", "-lGL"])
        .status()
        .unwrap();
    assert!(status.success());
    let out = softgl(&["run", meant.to_str().unwrap(), "-o", "m.png"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(
        err.contains("run on its own, meant loads the system's libGL.so.1"),
        "{err}"
    );

    // linked with a DT_RPATH to the system folder: softgl cannot come first
    let pinned = dir.join("pinned");
    let status = Command::new("cc")
        .arg("-o")
        .arg(&pinned)
        .arg(&src)
        .arg("-Wl,--disable-new-dtags,-rpath,/usr/lib/x86_64-linux-gnu")
        .args(["-lglut", "-lGL"])
        .status()
        .unwrap();
    assert!(status.success());
    let out = softgl(&["run", pinned.to_str().unwrap(), "-o", "p.png"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(4), "{}", text(&out.stderr));
    let last = last_error_line(&out);
    assert!(last.contains("pinned loads the system's libglut.so.3"), "{last}");
    assert!(last.contains("softgl cc"), "{last}");
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- help and the docs ------------------------------------------------------

#[test]
fn help_has_pages_and_help_of_its_own() {
    let out = softgl(&["help", "--help"]).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(text(&out.stdout).starts_with("usage: softgl help [TOPIC]"));
    for topic in [
        "run",
        "cc",
        "demo",
        "diff",
        "report",
        "install",
        "events",
        "environment",
        "check",
        "exit",
    ] {
        let out = softgl(&["help", topic]).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{topic}");
        assert!(text(&out.stdout).len() > 200, "{topic}");
    }
    let out = softgl(&["install", "--help"]).output().unwrap();
    assert_eq!(
        text(&out.stdout),
        text(&softgl(&["help", "install"]).output().unwrap().stdout)
    );
    let out = softgl(&["help", "nonsense"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn the_docs_list_every_command_and_only_tools_the_project_has() {
    let tool_md = std::fs::read_to_string(Path::new(CRATE_ROOT).join("docs/tool.md")).unwrap();
    for command in ["run", "cc", "demo", "diff", "report", "install", "help"] {
        assert!(
            tool_md.contains(&format!("| `softgl {command}")),
            "docs/tool.md lacks softgl {command}"
        );
        assert!(
            tool_md.contains(&format!("## softgl {command}")),
            "docs/tool.md has no section on {command}"
        );
    }
    let examples_md = std::fs::read_to_string(Path::new(CRATE_ROOT).join("docs/examples.md")).unwrap();
    for word in examples_md.split(|c: char| c.is_whitespace() || "`()".contains(c)) {
        if let Some(tool) = word.strip_suffix("/run.sh").or_else(|| word.strip_suffix(".sh")) {
            panic!("docs/examples.md names a script the project lacks: {tool}");
        }
    }
    assert!(
        !examples_md.contains("mesaref"),
        "docs/examples.md names the mesaref tool"
    );
}

#[test]
fn docs_images_come_from_the_documented_command() {
    // docs/images/regenerate.sh renders them with `softgl demo --main-only`;
    // the same command reproduces the committed picture of an example
    let script = std::fs::read_to_string(Path::new(CRATE_ROOT).join("docs/images/regenerate.sh")).unwrap();
    assert!(script.contains("demo --main-only --out docs/images"), "{script}");
    let dir = scratch("docs-images");
    let out = softgl(&["demo", "--main-only", "--out", dir.to_str().unwrap(), "sphere"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, vec!["sphere.png"], "only the main render");
    let ours = softgl_harness::compare::read_image(&dir.join("sphere.png")).unwrap();
    let committed = softgl_harness::compare::read_image(&Path::new(CRATE_ROOT).join("docs/images/sphere.png")).unwrap();
    let m = softgl_harness::compare::compare(&committed, &ours, softgl_harness::compare::Options::default()).unwrap();
    assert!(
        m.over_16 == 0 && m.over_2 * 1000 <= m.pixels,
        "docs/images/sphere.png is stale ({} pixels off by > 2/255): run docs/images/regenerate.sh",
        m.over_2
    );
    let _ = std::fs::remove_dir_all(&dir);
}
