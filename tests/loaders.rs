//! Real GL loaders on softgl: a GLEW program (Debian's libglew-dev) and a
//! glad program (the GL 1.5 compatibility loader in `c_tests/loaders/glad/`)
//! load softgl's functions through `glXGetProcAddressARB`, agree with
//! `GL_VERSION` and `GL_EXTENSIONS` on what softgl has, and draw with a
//! vertex buffer object, blend equations, a separate blend function and a
//! multi-draw (`c_tests/loaders/scene.h`) as Mesa draws the same program.
//!
//! On Mesa the programs are built with `-DREFERENCE_OSMESA`: Mesa's OSMesa
//! has no GLX, so they load with `OSMesaGetProcAddress` there.

mod support;

use std::path::{Path, PathBuf};
use std::time::Duration;

use softgl_harness::compare::{self, Options};
use support::{Driver, Target};

fn loaders_dir() -> PathBuf {
    support::c_tests_dir().join("loaders")
}

/// Builds and runs `program` for `target`: its stdout and image.
fn run(program: &str, target: Target, extra: &[&str]) -> (String, compare::RgbaImage) {
    let source = loaders_dir().join(program);
    let mut args: Vec<&str> = extra.to_vec();
    if matches!(target, Target::Mesa(_)) {
        args.push("-DREFERENCE_OSMESA");
    }
    let exe = support::build_with(&source, target, &args).unwrap_or_else(|e| panic!("{e}"));
    let out_dir = support::output_dir("loaders");
    std::fs::create_dir_all(&out_dir).unwrap();
    let image = out_dir.join(format!("{program}.{}.pam", target.name()));
    let _ = std::fs::remove_file(&image);
    let r = support::run(&exe, target, &[&image], Duration::from_secs(60));
    assert!(r.success(), "{program} on {}: {}", target.name(), r.describe());
    let img = compare::read_image(&image).unwrap_or_else(|e| panic!("{program} on {}: {e}", target.name()));
    (r.stdout, img)
}

/// The `flag NAME LOADER REPORTED` lines: every one must agree, and the
/// extensions the scene draws with must be there.
fn check_flags(program: &str, stdout: &str) {
    let flags: Vec<(&str, &str, &str)> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("flag "))
        .map(|l| {
            let f: Vec<&str> = l.split(' ').collect();
            (f[0], f[1], f[2])
        })
        .collect();
    assert!(flags.len() >= 10, "{program} printed too few flags:\n{stdout}");
    for (name, loader, reported) in &flags {
        assert_eq!(
            loader, reported,
            "{program}: the loader says {name} is {loader}, softgl {reported}"
        );
    }
    for needed in [
        "GL_ARB_vertex_buffer_object",
        "GL_EXT_blend_minmax",
        "GL_EXT_blend_func_separate",
        "GL_EXT_blend_color",
        "GL_EXT_multi_draw_arrays",
    ] {
        assert!(
            flags.iter().any(|f| f.0 == needed && f.1 == "1"),
            "{program}: {needed} not loaded"
        );
    }
}

fn check(program: &str, extra: &[&str]) {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let (stdout, softgl) = run(program, Target::Softgl, extra);
    check_flags(program, &stdout);
    for d in [Driver::Llvmpipe, Driver::Softpipe] {
        let (mesa_out, mesa) = run(program, Target::Mesa(d), extra);
        check_flags(program, &mesa_out);
        let m = compare::compare(&softgl, &mesa, Options::with_alpha()).unwrap();
        // Both drivers draw this scene to within 1/255 of each other.
        assert!(
            m.share_over_2() <= 0.005 && m.max_diff <= 3,
            "{program} differs from Mesa {}: {:.2}% of pixels off by more than 2/255, largest {}",
            d.name(),
            100.0 * m.share_over_2(),
            m.max_diff
        );
    }
    assert!(!uniform(&softgl), "{program} drew nothing");
}

fn uniform(img: &compare::RgbaImage) -> bool {
    let first = img.get_pixel(0, 0);
    img.pixels().all(|p| p == first)
}

fn glad_source() -> String {
    path_arg(&loaders_dir().join("glad/glad.c"))
}

fn path_arg(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

#[test]
fn glew_loads_softgl_and_draws_like_mesa() {
    check("glew_vbo.c", &["-lGLEW"]);
}

#[test]
fn glad_loads_softgl_and_draws_like_mesa() {
    let glad = glad_source();
    check("glad_vbo.c", &[glad.as_str(), "-ldl"]);
}
