//! `softgl install --prefix DIR`: the layout, links that survive a copy of the
//! tree, a course program built from another folder with pkg-config, and the
//! installed tool finding its own libraries without any variable.

use std::path::{Path, PathBuf};
use std::process::Command;

const SOFTGL: &str = env!("CARGO_BIN_EXE_softgl");
const CRATE_ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("softgl-installtest-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A command with none of softgl's variables, so that only the layout counts.
fn clean(program: impl AsRef<std::ffi::OsStr>) -> Command {
    let mut cmd = Command::new(program);
    for var in [
        "SOFTGL_LIBDIR",
        "SOFTGL_INCLUDE",
        "SOFTGL_TOOL_DEPTH",
        "LD_LIBRARY_PATH",
        "CC",
    ] {
        cmd.env_remove(var);
    }
    cmd
}

const NAMES: [&str; 9] = [
    "libGL.so",
    "libGL.so.1",
    "libGLU.so",
    "libGLU.so.1",
    "libglut.so",
    "libglut.so.3",
    "libglut.so.3.12",
    "libOSMesa.so",
    "libOSMesa.so.8",
];

fn install(prefix: &Path) {
    let out = clean(SOFTGL)
        .args(["install", "--prefix"])
        .arg(prefix)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}{}", text(&out.stdout), text(&out.stderr));
}

#[test]
fn install_lays_out_a_prefix_with_relative_links() {
    let dir = scratch("layout");
    let prefix = dir.join("prefix");
    install(&prefix);
    assert!(prefix.join("bin/softgl").is_file());
    assert!(prefix.join("lib/libsoftgl.so").is_file());
    for name in NAMES {
        let link = prefix.join("lib").join(name);
        let target = std::fs::read_link(&link).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(target, PathBuf::from("libsoftgl.so"), "{name} is a relative link");
    }
    for header in [
        "gl.h",
        "glext.h",
        "glu.h",
        "glut.h",
        "freeglut.h",
        "freeglut_std.h",
        "freeglut_ext.h",
        "osmesa.h",
    ] {
        let ours = std::fs::read(Path::new(CRATE_ROOT).join("include/GL").join(header)).unwrap();
        assert_eq!(
            std::fs::read(prefix.join("include/GL").join(header)).unwrap(),
            ours,
            "{header}"
        );
    }
    for (pc, lib) in [
        ("gl", "-lGL"),
        ("glu", "-lGLU"),
        ("glut", "-lglut"),
        ("osmesa", "-lOSMesa"),
    ] {
        let text = std::fs::read_to_string(prefix.join(format!("lib/pkgconfig/{pc}.pc"))).unwrap();
        assert!(
            text.contains(&format!("-Wl,-rpath,${{libdir}} {lib}")),
            "{pc}.pc:\n{text}"
        );
    }

    // a copy of the tree keeps its links, which lead into the copy
    let copy = dir.join("copy");
    assert!(
        Command::new("cp")
            .arg("-a")
            .arg(&prefix)
            .arg(&copy)
            .status()
            .unwrap()
            .success()
    );
    std::fs::remove_dir_all(&prefix).unwrap();
    for name in NAMES {
        let resolved = std::fs::canonicalize(copy.join("lib").join(name)).unwrap();
        assert_eq!(resolved, std::fs::canonicalize(copy.join("lib/libsoftgl.so")).unwrap());
    }
    // installing again over a tree is fine
    install(&copy);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_course_program_builds_with_pkg_config_from_another_folder() {
    let dir = scratch("pkgconfig");
    let prefix = dir.join("prefix");
    install(&prefix);
    let work = dir.join("elsewhere");
    std::fs::create_dir(&work).unwrap();
    std::fs::copy(Path::new(CRATE_ROOT).join("examples_c/sphere.c"), work.join("sphere.c")).unwrap();

    let flags = clean("pkg-config")
        .args(["--cflags", "--libs", "glut", "glu", "gl"])
        .env("PKG_CONFIG_PATH", prefix.join("lib/pkgconfig"))
        .output()
        .expect("pkg-config is installed (apt-get install pkg-config)");
    assert!(flags.status.success(), "{}", text(&flags.stderr));
    let flags = text(&flags.stdout);
    assert!(flags.contains(&format!("-I{}/include", prefix.display())), "{flags}");
    let out = clean("cc")
        .current_dir(&work)
        .args(["-w", "-o", "sphere", "sphere.c"])
        .args(flags.split_whitespace())
        .arg("-lm")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));

    // it loads softgl from the prefix by its run path, and draws
    let out = clean(work.join("sphere")).current_dir(&work).output().unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let png = softgl_harness::compare::read_image(&work.join("sphere.png")).unwrap();
    assert!(
        png.pixels().any(|p| p.0[0] != png.get_pixel(0, 0).0[0]),
        "the sphere was drawn"
    );
    let ldd = Command::new("/lib64/ld-linux-x86-64.so.2")
        .arg("--list")
        .arg(work.join("sphere"))
        .output()
        .unwrap();
    let ldd = text(&ldd.stdout);
    let gl = ldd
        .lines()
        .find(|l| l.contains("libGL.so.1"))
        .unwrap_or_else(|| panic!("{ldd}"));
    assert!(gl.contains(&format!("{}/lib/libGL.so.1", prefix.display())), "{gl}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_installed_tool_finds_its_libraries_and_headers_by_itself() {
    let dir = scratch("tool");
    let prefix = dir.join("prefix");
    install(&prefix);
    let work = dir.join("elsewhere");
    std::fs::create_dir(&work).unwrap();
    std::fs::copy(
        Path::new(CRATE_ROOT).join("examples_c/cube_view.c"),
        work.join("cube_view.c"),
    )
    .unwrap();
    let out = clean(prefix.join("bin/softgl"))
        .current_dir(&work)
        .args(["run", "cube_view.c", "-v", "--size", "64x64"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    let lib = prefix.join("lib");
    assert!(err.contains(&format!("-I{}/include", prefix.display())), "{err}");
    assert!(err.contains(&format!("-Wl,-rpath,{}", lib.display())), "{err}");
    assert!(work.join("cube_view.png").is_file());
    let out = clean(prefix.join("bin/softgl"))
        .args(["help", "install"])
        .output()
        .unwrap();
    assert!(text(&out.stdout).contains("--prefix DIR"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn install_needs_a_prefix() {
    let out = clean(SOFTGL).arg("install").output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("softgl install needs --prefix DIR"));
}
