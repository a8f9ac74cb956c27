//! Numerical stability at the extremes, measured.
//!
//! The programs in `c_tests/extremes/` print what they measure ("name
//! value..." lines); each test here runs one on softgl and on Mesa's
//! llvmpipe and holds softgl to the analytic expectation, and to Mesa where
//! Mesa is right. `cargo test --test extremes -- --nocapture` prints the
//! tables that docs/robustness.md summarises.
//!
//! The last part repeats, through the C ABI from Rust, the calls that broke
//! softgl when the fuzzer (fuzz/) first ran, so they stay fixed.

mod support;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::ptr;

use softgl::abi::gl::*;
use softgl::abi::osmesa::*;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::*;
use softgl::ffi::gl::framebuffer::*;
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::*;
use softgl::ffi::osmesa::*;
use support::{Driver, Target};

fn program(name: &str) -> PathBuf {
    support::c_tests_dir().join("extremes").join(format!("{name}.c"))
}

/// The program's output lines on `target`, split into words.
fn run_on(name: &str, target: Target, args: &[&str]) -> Vec<Vec<String>> {
    let exe = support::build(&program(name), target).unwrap_or_else(|e| panic!("{e}"));
    let args: Vec<PathBuf> = args.iter().map(PathBuf::from).collect();
    let args: Vec<&std::path::Path> = args.iter().map(PathBuf::as_path).collect();
    let out = support::run(&exe, target, &args, std::time::Duration::from_secs(60));
    assert!(out.success(), "{name} on {}: {}", target.name(), out.describe());
    out.stdout
        .lines()
        .map(|l| l.split_whitespace().map(str::to_string).collect())
        .collect()
}

fn mesa() -> Target {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    Target::Mesa(Driver::Llvmpipe)
}

/// Lines keyed by their first `key_words` words.
fn keyed(lines: &[Vec<String>], key_words: usize) -> BTreeMap<String, Vec<String>> {
    lines
        .iter()
        .filter(|l| l.len() > key_words)
        .map(|l| (l[..key_words].join(" "), l[key_words..].to_vec()))
        .collect()
}

fn num(s: &str) -> f64 {
    s.parse().unwrap_or_else(|_| panic!("a number: {s}"))
}

// ---- depth precision --------------------------------------------------------

/// One depth-buffer unit as a relative separation at eye distance `d`
/// (near = 1, far = `f`): window depth is (2^24 − 1)·(f/(f−1))·(1 − 1/d),
/// whose slope at d is (2^24 − 1)·f/((f − 1)·d²).
fn depth_unit(f: f64, d: f64) -> f64 {
    (f - 1.0) * d / (f * 16_777_215.0)
}

#[test]
fn depth_resolves_a_few_units_at_every_near_far_ratio() {
    let ours = run_on("depth_precision", Target::Softgl, &[]);
    let theirs = keyed(&run_on("depth_precision", mesa(), &[]), 3);
    let step = 10f64.sqrt() * 1.01;
    println!("ratio  distance  one unit   softgl: all / half   llvmpipe: all / half");
    for l in &ours {
        if l[0] == "ratio1_error" {
            assert_eq!(l[1], "0x0501", "near = far is GL_INVALID_VALUE");
            continue;
        }
        let (f, d, all, half) = (num(&l[1]), num(&l[2]), num(&l[3]), num(&l[4]));
        let unit = depth_unit(f, d);
        let m = &theirs[&l[..3].join(" ")];
        println!(
            "{f:>6.0e} {d:>8}  {unit:>9.2e}   {all:>8.1e} / {half:>8.1e}   {:>8.1e} / {:>8.1e}",
            num(&m[0]),
            num(&m[1])
        );
        // Every separation of 8 units resolves, and half of those of 4;
        // never better than the buffer can (a tenth of a unit).
        assert!(
            all > 0.0 && all <= 8.0 * unit,
            "ratio {f}, d {d}: all resolve only from {all}"
        );
        assert!(
            half <= 4.0 * unit && half >= 0.1 * unit,
            "ratio {f}, d {d}: half resolve at {half}"
        );
        // Within one step of the sweep of llvmpipe's.
        for (a, b) in [(all, num(&m[0])), (half, num(&m[1]))] {
            assert!(
                a <= b * step * step && a * step * step >= b,
                "ratio {f}, d {d}: {a} vs llvmpipe's {b}"
            );
        }
    }
}

// ---- coordinates from 1e-6 to 1e7 -------------------------------------------

#[test]
fn scaled_coordinates_give_the_same_picture_and_translations_lose_what_floats_lose() {
    let ours = run_on("coordinates", Target::Softgl, &[]);
    let theirs = keyed(&run_on("coordinates", mesa(), &[]), 2);
    println!("case       softgl  llvmpipe (pixels differing from the picture at scale 1)");
    for l in &ours {
        let (kind, amount, diff) = (&l[0], num(&l[1]), num(&l[2]));
        let m = num(&theirs[&l[..2].join(" ")][0]);
        println!("{kind} {amount:>8.0e} {diff:>6} {m:>6}");
        if kind == "scale" {
            // Scaling the object and the view together changes nothing.
            assert_eq!(diff, 0.0, "scale {amount}");
        } else {
            // A translation t leaves ulp(t) of precision for geometry of
            // size 1 (2^-23·t): invisible up to 1e3 on a 64-pixel view.
            if amount <= 1e3 {
                assert_eq!(diff, 0.0, "translate {amount}");
            }
            assert!(diff <= m + 8.0, "translate {amount}: softgl {diff}, llvmpipe {m}");
        }
    }
}

// ---- huge triangles and the guard band --------------------------------------

#[test]
fn huge_triangles_keep_their_edges_far_beyond_the_guard_band() {
    let ours = run_on("guard_band", Target::Softgl, &[]);
    let theirs = keyed(&run_on("guard_band", mesa(), &[]), 3);
    println!("line  H (viewport widths)  softgl  llvmpipe (pixels off the exact half-plane)");
    for l in &ours {
        let (h, diff) = (num(&l[2]), num(&l[3]));
        let m = num(&theirs[&l[..3].join(" ")][0]);
        println!("{}  {h:>8.0e}  {diff:>6} {m:>6}", l[1]);
        // From H = 10 the triangle covers the viewport. Beyond 1e4 its
        // vertices are outside the 2^19-pixel guard band and it is clipped;
        // the intersections, computed in f64, keep the edge where the f32
        // vertices put it up to H = 1e18 (vertices 3e19 pixels out): at most
        // a few pixel centres within rounding of the edge go the other way
        // (llvmpipe, clipping in f32, is off by dozens from 1e6 and
        // by thousands from 1e7).
        if (10.0..=1e18).contains(&h) {
            assert!(diff <= 4.0, "H = {h}: {diff} pixels off");
        }
    }
}

// ---- slivers and degenerate triangles ---------------------------------------

#[test]
fn slivers_lose_their_pixels_only_below_the_subpixel_grid() {
    let ours = run_on("slivers", Target::Softgl, &[]);
    let theirs = run_on("slivers", mesa(), &[]);
    assert_eq!(ours, theirs, "softgl and llvmpipe count the same fragments");
    for l in &ours {
        let n = num(&l[2]);
        match l[0].as_str() {
            // 50 pixel centres lie on the included bottom edge while the
            // sliver is at least one 1/256-pixel step high; below half a
            // step its top vertex snaps onto the edge and the area is 0.
            "sliver" => {
                let e = num(&l[1]);
                let expect = if e >= 1.0 / 256.0 { 50.0 } else { 0.0 };
                if !(1.0 / 512.0..1.0 / 256.0).contains(&e) {
                    assert_eq!(n, expect, "sliver of height {e}");
                }
            }
            "sliver_long" => assert_eq!(n, 64.0, "a 2e7-pixel sliver crosses the window on one row"),
            _ => assert_eq!(n, 0.0, "{} draws nothing", l[1]),
        }
    }
}

// ---- lighting at its edges --------------------------------------------------

/// The lighting equation (OpenGL 1.5 §2.14.1) for the set-up of
/// c_tests/extremes/lighting.c, in f32 with IEEE rules for ∞ and NaN, and
/// colour clamping that takes NaN to 1 (softgl's and llvmpipe's choice).
fn lit(
    normal: [f32; 3],
    light: [f32; 4],
    at: [f32; 3],
    shininess: f32,
    spot: Option<(f32, [f32; 3])>,
    kc: f32,
) -> [u8; 3] {
    let n = normal;
    let dot = |a: [f32; 3], b: [f32; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let norm = |a: [f32; 3]| {
        let l = dot(a, a).sqrt();
        [a[0] / l, a[1] / l, a[2] / l]
    };
    let (l, dist) = if light[3] == 0.0 {
        (norm([light[0], light[1], light[2]]), 0.0)
    } else {
        let v = [light[0] - at[0], light[1] - at[1], light[2] - at[2]];
        (norm(v), dot(v, v).sqrt())
    };
    let att = if light[3] == 0.0 { 1.0 } else { 1.0 / (kc + 0.0 * dist) };
    let spot_factor = match spot {
        None => 1.0,
        Some((cutoff, dir)) => {
            let s = dot([-l[0], -l[1], -l[2]], norm(dir));
            if s < cutoff.to_radians().cos() { 0.0 } else { 1.0 }
        }
    };
    let nl = dot(n, l);
    let h = norm([l[0], l[1], l[2] + 1.0]);
    let nh = dot(n, h).max(0.0);
    let f = if nl > 0.0 { 1.0 } else { 0.0 };
    let spec = if f > 0.0 { nh.powf(shininess) } else { 0.0 };
    let factor = att * spot_factor;
    // Emission (0, 0, 0.1); light ambient 0 × material ambient 0; diffuse
    // 1 × (0.5, 0, 0); specular 1 × (0, 0.8, 0).
    let terms = [0.0 + nl.max(0.0) * 0.5, 0.0 + f * spec * 0.8, 0.0f32];
    let c = [
        0.0 + factor * terms[0],
        0.0 + factor * terms[1],
        0.1 + factor * terms[2],
    ];
    c.map(|v| {
        let v = if v.is_nan() { 1.0 } else { v.clamp(0.0, 1.0) };
        (v * 255.0).round_ties_even() as u8
    })
}

#[test]
fn lighting_extremes_follow_the_equation() {
    let ours = keyed(&run_on("lighting", Target::Softgl, &[]), 2);
    let theirs = keyed(&run_on("lighting", mesa(), &[]), 2);
    let up = [0.0, 0.0, 1.0, 0.0];
    let sixty = [0.0, 60f32.to_radians().sin(), 60f32.to_radians().cos(), 0.0];
    let above = [0.0, 0.0, 1.0, 1.0];
    let below = [0.0, 0.0, -1.0, 1.0];
    let corner = [1.0, 1.0, 0.0];
    let down = [0.0, 0.0, -1.0];
    let cases: Vec<(&str, [u8; 3])> = vec![
        ("unit", lit([0.0, 0.0, 1.0], up, corner, 10.0, None, 1.0)),
        ("zero", lit([0.0; 3], up, corner, 10.0, None, 1.0)),
        // Normalising a zero vector leaves it zero (no NaN).
        ("zero_normalize", lit([0.0; 3], up, corner, 10.0, None, 1.0)),
        ("zero_rescale", lit([0.0; 3], up, corner, 10.0, None, 1.0)),
        ("half", lit([0.0, 0.0, 0.5], up, corner, 10.0, None, 1.0)),
        ("double", lit([0.0, 0.0, 2.0], up, corner, 10.0, None, 1.0)),
        ("half_normalize", lit([0.0, 0.0, 1.0], up, corner, 10.0, None, 1.0)),
        ("double_normalize", lit([0.0, 0.0, 1.0], up, corner, 10.0, None, 1.0)),
        // GL_RESCALE_NORMAL undoes the modelview's scale, not the normal's length.
        ("half_rescale", lit([0.0, 0.0, 0.5], up, corner, 10.0, None, 1.0)),
        // glScalef(2): normals shrink by the inverse transpose, 1/2.
        ("scaled", lit([0.0, 0.0, 0.5], up, corner, 10.0, None, 1.0)),
        ("scaled_normalize", lit([0.0, 0.0, 1.0], up, corner, 10.0, None, 1.0)),
        ("scaled_rescale", lit([0.0, 0.0, 1.0], up, corner, 10.0, None, 1.0)),
        // (n·h)^0 = 1 wherever n·l > 0.
        ("shininess0", lit([0.0, 0.0, 1.0], sixty, corner, 0.0, None, 1.0)),
        ("shininess128", lit([0.0, 0.0, 1.0], sixty, corner, 128.0, None, 1.0)),
        (
            "shininess0_behind",
            lit([0.0, 0.0, 1.0], [0.0, 0.0, -1.0, 0.0], corner, 0.0, None, 1.0),
        ),
        // Per-vertex lighting: the corners are 54.7° off the spot's axis.
        (
            "spot0_axis",
            lit([0.0, 0.0, 1.0], above, corner, 10.0, Some((0.0, down)), 1.0),
        ),
        (
            "spot90",
            lit([0.0, 0.0, 1.0], above, corner, 10.0, Some((90.0, down)), 1.0),
        ),
        ("spot180", lit([0.0, 0.0, 1.0], above, corner, 10.0, None, 1.0)),
        (
            "spot90_away",
            lit([0.0, 0.0, 1.0], above, corner, 10.0, Some((90.0, [0.0, 0.0, 1.0])), 1.0),
        ),
        // 1/0 = ∞: lit channels saturate; 0·∞ = NaN, clamped to 1.
        ("attenuation_zero", lit([0.0, 0.0, 1.0], above, corner, 10.0, None, 0.0)),
        (
            "attenuation_tiny",
            lit([0.0, 0.0, 1.0], above, corner, 10.0, None, 1e-30),
        ),
        (
            "attenuation_huge",
            lit([0.0, 0.0, 1.0], above, corner, 10.0, None, 1e30),
        ),
        (
            "attenuation_zero_behind",
            lit([0.0, 0.0, 1.0], below, corner, 10.0, None, 0.0),
        ),
    ];
    println!("case                      equation       softgl         llvmpipe");
    for (name, want) in cases {
        let key = format!("light {name}");
        let got: Vec<f64> = ours[&key].iter().map(|s| num(s)).collect();
        let m: Vec<f64> = theirs[&key].iter().map(|s| num(s)).collect();
        println!("{name:<24} {want:>3?}  {got:>3?}  {m:>3?}");
        for k in 0..3 {
            assert!(
                (got[k] - f64::from(want[k])).abs() <= 1.0,
                "{name}: softgl {got:?}, the equation {want:?}"
            );
            assert!((got[k] - m[k]).abs() <= 1.0, "{name}: softgl {got:?}, llvmpipe {m:?}");
        }
    }
}

// ---- GLU viewing at its edges -----------------------------------------------

#[test]
fn degenerate_views_make_the_matrices_sgi_glu_makes() {
    let ours = run_on("viewing", Target::Softgl, &[]);
    let theirs = run_on("viewing", mesa(), &[]);
    assert_eq!(ours, theirs, "softgl's GLU and GL against Mesa's GLU and llvmpipe");
    let k = keyed(&ours, 2);
    let m = |name: &str| -> Vec<f64> { k[&format!("matrix {name}")].iter().map(|s| num(s)).collect() };
    let drawn = |name: &str| num(&k[&format!("drawn {name}")][0]);
    for name in [
        "lookat_up_parallel",
        "lookat_up_antiparallel",
        "lookat_eye_is_centre",
        "lookat_up_zero",
    ] {
        // The side vector is zero: x collapses, nothing has area.
        let v = m(name);
        assert_eq!((v[0], v[4], v[8]), (0.0, 0.0, 0.0), "{name}");
        assert_eq!(drawn(name), 0.0, "{name}");
        assert!(v.iter().all(|x| x.is_finite()), "{name}: no NaN");
    }
    // cot(fovy/2): 1.14592e8 for 1e-6 degrees; 0 (6e-17) at 180.
    let tiny = m("perspective_fovy_1e-6")[0];
    assert!((tiny / (1.0 / (0.5e-6f64).to_radians().tan()) - 1.0).abs() < 1e-5);
    assert!(m("perspective_fovy_180")[0].abs() < 1e-16);
    assert_eq!(drawn("perspective_fovy_180"), 0.0);
    // zNear = 0 puts everything on the far plane: drawn without a depth
    // test, never with GL_LESS against the cleared 1.0.
    assert_eq!(m("perspective_znear_0")[14], 0.0);
    assert!(drawn("perspective_znear_0") > 0.0);
    assert_eq!(drawn("perspective_znear_0_depth"), 0.0);
    // Ignored input leaves the identity.
    for name in ["perspective_aspect_0", "perspective_near_is_far"] {
        assert_eq!(
            m(name),
            vec![1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.],
            "{name}"
        );
    }
    assert!(
        k.iter()
            .filter(|(key, _)| key.starts_with("error"))
            .all(|(_, v)| v[0] == "0x0000")
    );
}

// ---- NaN and infinity --------------------------------------------------------

#[test]
fn nan_and_infinity_stay_in_their_triangle() {
    for args in [&[][..], &["lit"][..]] {
        let ours = run_on("nan_inf", Target::Softgl, args);
        let theirs = run_on("nan_inf", mesa(), args);
        println!("{args:?}");
        for l in &ours {
            println!("  {}", l.join(" "));
            assert_eq!(
                l[3], "0",
                "{}: nothing drawn outside the poisoned triangle's cell",
                l[1]
            );
            assert_eq!(l[5], "0x0000", "{}: no GL error", l[1]);
            if l[1].starts_with("vertex") || l[1].starts_with("matrix") {
                assert_eq!(l[4], "0,0,0", "{}: a non-finite position drops the triangle", l[1]);
            }
        }
        assert_eq!(ours, theirs, "softgl draws what llvmpipe draws");
    }
}

// ---- at the eye ---------------------------------------------------------------

#[test]
fn triangles_at_and_behind_the_eye_clip_like_mesa() {
    let ours = keyed(&run_on("near_plane", Target::Softgl, &[]), 2);
    let theirs = keyed(&run_on("near_plane", mesa(), &[]), 2);
    for (key, v) in &ours {
        let m = &theirs[key];
        println!("{key}: softgl {v:?}, llvmpipe {m:?}");
        assert_eq!(v[2], "0x0000");
        let (a, b) = (num(&v[0]), num(&m[0]));
        if key.ends_with("floor_through_eye") {
            // Edge pixels of a triangle 1e6 units across may go either way.
            assert!((a - b).abs() <= 0.01 * 4096.0, "{key}: {a} vs {b}");
        } else {
            assert_eq!(v, m, "{key}");
        }
    }
    assert_eq!(ours["near all_behind"][0], "0");
}

// ---- GLUT window sizes --------------------------------------------------------

#[test]
fn huge_window_requests_are_refused_without_allocating() {
    let source = program("huge_window");
    let lib = support::softgl_libdir();
    let dir = support::output_dir("extremes");
    let exe = dir.join("huge_window");
    let mut cc = std::process::Command::new("cc");
    cc.args(["-w", "-o"])
        .arg(&exe)
        .arg(&source)
        .arg(format!("-I{}", support::crate_dir().join("include").display()))
        .arg(format!("-L{}", lib.display()))
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .args(["-lglut", "-lGL", "-lm"]);
    let built = support::run_with_timeout(cc, std::time::Duration::from_secs(120)).unwrap();
    assert!(built.success(), "{}", built.stderr);
    let mut cmd = std::process::Command::new(&exe);
    cmd.env("SOFTGL_OUTPUT", dir.join("huge_window.png"))
        .env("SOFTGL_EVENTS", "idle:5")
        .env_remove("SOFTGL_SIZE");
    let out = support::run_with_timeout(cmd, std::time::Duration::from_secs(60)).unwrap();
    assert!(out.success(), "{}", out.describe());
    let lines: Vec<&str> = out.stdout.lines().collect();
    assert_eq!(lines[..2], ["size 300 300", "size 300 300"], "the default size is kept");
    let peak: u64 = lines[2].strip_prefix("peak_mib ").unwrap().parse().unwrap();
    assert!(peak < 200, "peak resident size {peak} MiB");
    assert!(
        out.stderr
            .contains("glutInitWindowSize(100000, 100000): larger than the largest window")
    );
    assert!(out.stderr.contains("glutReshapeWindow(1073741824, 1073741824)"));
}

// ---- what the fuzzer found ---------------------------------------------------

/// A context current on this thread with a Rust-owned buffer.
struct Current {
    ctx: OSMesaContext,
    buffer: Vec<u8>,
}

impl Current {
    fn new(w: i32, h: i32, depth: i32) -> Current {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, 0, 0, ptr::null_mut());
        let mut buffer = vec![0u8; (w * h * 4) as usize];
        assert_eq!(
            OSMesaMakeCurrent(ctx, buffer.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h),
            GL_TRUE
        );
        Current { ctx, buffer }
    }

    fn lit_pixels(&self) -> usize {
        glFinish();
        self.buffer.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count()
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0);
        OSMesaDestroyContext(self.ctx);
    }
}

/// Counts panics inside softgl (the boundary contains them, but each is a
/// bug): the hook sees them before they are caught.
fn panics_during(f: impl FnOnce()) -> usize {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let old = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            COUNT.fetch_add(1, Ordering::SeqCst);
            old(info);
        }));
    });
    let before = COUNT.load(Ordering::SeqCst);
    f();
    COUNT.load(Ordering::SeqCst) - before
}

#[test]
fn clipped_vertices_of_huge_triangles_stay_in_the_guard_band() {
    // Clip coordinates of 1e30 made intersections miss their plane by 1e23
    // and overflowed the rasterizer's fixed point (the fuzzer's first find).
    let cur = Current::new(40, 40, 24);
    let n = panics_during(|| {
        for (a, b) in [(1e30f32, 1e-5f32), (3e38, 1.0), (-3e38, 1e-20), (1e20, 1e-19)] {
            glBegin(GL_TRIANGLES);
            glVertex4f(0.2, 0.1, 0.0, 1.0);
            glVertex4f(a, -a * 0.5, 0.0, b);
            glVertex4f(-0.3, a, 0.0, 1.0);
            glEnd();
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glBegin(GL_TRIANGLES);
            glVertex4f(0.2, 0.1, 0.0, 1.0);
            glVertex4f(a, a, 0.5, b);
            glVertex4f(-a, 0.4, 0.0, 1.0);
            glEnd();
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glBegin(GL_LINES);
            glVertex4f(-a, 0.3, 0.0, b);
            glVertex4f(a, -0.3, 0.0, 1.0);
            glEnd();
        }
    });
    assert_eq!(n, 0, "no panic inside softgl");
    assert!(cur.lit_pixels() > 0, "the parts inside the viewport were drawn");
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn a_scissor_box_beyond_the_window_clears_nothing() {
    // The box's origin past the buffer's end made glClear slice out of range.
    let cur = Current::new(16, 16, 24);
    let n = panics_during(|| {
        glClearColor(1.0, 1.0, 1.0, 1.0);
        glEnable(GL_SCISSOR_TEST);
        for (x, y) in [(20, 3), (3, 20), (16, 16), (i32::MAX, 0)] {
            glScissor(x, y, 5, 5);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glBegin(GL_TRIANGLES);
            glVertex2f(-1.0, -1.0);
            glVertex2f(1.0, -1.0);
            glVertex2f(0.0, 1.0);
            glEnd();
        }
    });
    assert_eq!(n, 0, "no panic inside softgl");
    assert_eq!(cur.lit_pixels(), 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn a_smaller_drawable_between_glbegin_and_glend_is_drawn_at_its_new_size() {
    // OSMesaMakeCurrent with a smaller buffer inside glBegin/glEnd left the
    // primitive drawing with the old size's rectangles (out of range).
    let mut cur = Current::new(32, 32, 24);
    let mut small = vec![0u8; 8 * 8 * 4];
    let n = panics_during(|| {
        glBegin(GL_TRIANGLES);
        glVertex2f(-1.0, -1.0);
        assert_eq!(
            OSMesaMakeCurrent(cur.ctx, small.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
            GL_TRUE
        );
        glVertex2f(1.0, -1.0);
        glVertex2f(1.0, 1.0);
        glEnd();
        glFinish();
    });
    assert_eq!(n, 0, "no panic inside softgl");
    assert!(small.chunks(4).any(|p| p[0] != 0), "drawn into the new buffer");
    // Back to the big buffer for the drop.
    assert_eq!(
        OSMesaMakeCurrent(cur.ctx, cur.buffer.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 32, 32),
        GL_TRUE
    );
}

#[test]
fn colours_are_clamped_before_they_are_interpolated() {
    // glColor3f(2, -1, ...) interpolated unclamped gave other colours than
    // the spec's (clamp, then interpolate) and llvmpipe's; ∞ gave NaN (black).
    let cur = Current::new(64, 64, 0);
    glBegin(GL_LINES);
    glColor3f(3.0, 0.0, 0.0);
    glVertex2f(-1.0, 0.01);
    glColor3f(0.0, 0.0, 0.0);
    glVertex2f(1.0, 0.01);
    glEnd();
    glFinish();
    let at = |x: usize, y: usize| {
        let i = (y * 64 + x) * 4;
        [cur.buffer[i], cur.buffer[i + 1], cur.buffer[i + 2]]
    };
    // Halfway along, the clamped 1 → 0 gives 0.5 (3 → 0 unclamped: 1.5 → 255).
    let mid = at(32, 32)[0];
    assert!((126..=129).contains(&mid), "{mid}");
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(f32::INFINITY, f32::NEG_INFINITY, f32::NAN);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(-1.0, 1.0);
    glEnd();
    glFinish();
    assert_eq!(at(16, 16), [255, 0, 255], "∞ → 1, −∞ → 0, NaN → 1 (as llvmpipe)");
}

// ---- the misuse report -------------------------------------------------------

/// Builds `c_tests/extremes/NAME.c` as a GLUT program against softgl.
/// Builds a GLUT program of c_tests/extremes once per test process (tests
/// running at once would otherwise overwrite an executable another runs).
fn build_glut(name: &str) -> PathBuf {
    static BUILT: std::sync::Mutex<BTreeMap<String, PathBuf>> = std::sync::Mutex::new(BTreeMap::new());
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(exe) = built.get(name) {
        return exe.clone();
    }
    let exe = compile_glut(name);
    built.insert(name.to_string(), exe.clone());
    exe
}

fn compile_glut(name: &str) -> PathBuf {
    let lib = support::softgl_libdir();
    let exe = support::output_dir("extremes").join(name);
    let mut cc = std::process::Command::new("cc");
    cc.args(["-w", "-o"])
        .arg(&exe)
        .arg(program(name))
        .arg(format!("-I{}", support::crate_dir().join("include").display()))
        .arg(format!("-L{}", lib.display()))
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .args(["-lglut", "-lGLU", "-lGL", "-lm"]);
    let built = support::run_with_timeout(cc, std::time::Duration::from_secs(120)).unwrap();
    assert!(built.success(), "{}", built.stderr);
    exe
}

fn run_sloppy(debug: Option<&str>) -> support::RunOutput {
    let exe = build_glut("sloppy");
    let mut cmd = std::process::Command::new(&exe);
    cmd.env("SOFTGL_OUTPUT", support::output_dir("extremes").join("sloppy.png"))
        .env("SOFTGL_EVENTS", "idle:2")
        .env_remove("SOFTGL_DEBUG");
    if let Some(v) = debug {
        cmd.env("SOFTGL_DEBUG", v);
    }
    let out = support::run_with_timeout(cmd, std::time::Duration::from_secs(60)).unwrap();
    assert!(out.success(), "{}", out.describe());
    out
}

/// What the report must say about sloppy.c, one phrase per mistake.
const SLOPPY_REPORT: &[&str] = &[
    "softgl --check: 10 things in this program are probably a mistake, and it uses 1 thing softgl does not implement yet:",
    "Your program's mistakes (with any OpenGL):",
    "What softgl does not implement yet (not mistakes of your program; a full OpenGL would draw them):",
    "glEnable was given a GL_ constant it does not accept (GL_INVALID_ENUM). It happened 3 times, first in frame 1",
    "glPopMatrix found the projection matrix stack empty (GL_STACK_UNDERFLOW): more glPopMatrix than glPushMatrix calls. It happened 3 times",
    "glTranslatef was called between glBegin and glEnd, where only glVertex, glColor, glNormal, glTexCoord, glMaterial and glEdgeFlag are allowed (GL_INVALID_OPERATION). It happened 3 times",
    "Frame 1 ended with the modelview matrix stack 2 deep; it should be back at 1: a glPushMatrix has no matching glPopMatrix. It kept growing, to 4 by frame 3",
    "A glBegin had no glEnd when frame 3 ended (once)",
    "GL_LIGHTING was on while drawing (7 shapes, first in frame 1) but no light was enabled",
    "normals had length 0.125 to 0.500 instead of 1 (21 vertices, first in frame 1): the modelview matrix scales them (glScale), and GL_NORMALIZE and GL_RESCALE_NORMAL are off",
    "GL_DEPTH_TEST was on while drawing (7 shapes, first in frame 1), but the window has no depth buffer",
    "glClearColor was called before any window or GL context existed (once): it did nothing",
    "glEnable was called before any window or GL context existed (once)",
    "glHistogram is a function softgl does not implement yet (3 calls); each call was ignored",
];

/// The report with its line breaks undone.
fn unwrapped(stderr: &str) -> String {
    stderr.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn the_misuse_report_names_each_mistake_of_a_sloppy_program() {
    let out = run_sloppy(Some("1"));
    let text = unwrapped(&out.stderr);
    for phrase in SLOPPY_REPORT {
        assert!(text.contains(phrase), "missing: {phrase}\nreport:\n{}", out.stderr);
    }
    // GLUT's own GL calls (its glFinish after the unended glBegin) are not
    // blamed on the program.
    assert!(!text.contains("glFinish"), "{}", out.stderr);
}

#[test]
fn the_misuse_report_is_off_by_default() {
    for debug in [None, Some("0"), Some("")] {
        let out = run_sloppy(debug);
        assert!(!out.stderr.contains("softgl --check"), "{debug:?}: {}", out.stderr);
    }
}

#[test]
fn a_careful_program_gets_a_clean_report() {
    // The lecture's cube: nothing to report.
    let lib = support::softgl_libdir();
    let exe = support::output_dir("extremes").join("cube_view");
    let mut cc = std::process::Command::new("cc");
    cc.args(["-w", "-o"])
        .arg(&exe)
        .arg(support::crate_dir().join("examples_c/cube_view.c"))
        .arg(format!("-I{}", support::crate_dir().join("include").display()))
        .arg(format!("-L{}", lib.display()))
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .args(["-lglut", "-lGLU", "-lGL", "-lm"]);
    assert!(
        support::run_with_timeout(cc, std::time::Duration::from_secs(120))
            .unwrap()
            .success()
    );
    let mut cmd = std::process::Command::new(&exe);
    cmd.env("SOFTGL_OUTPUT", support::output_dir("extremes").join("cube_view.png"))
        .env("SOFTGL_DEBUG", "1");
    let out = support::run_with_timeout(cmd, std::time::Duration::from_secs(60)).unwrap();
    assert!(out.success(), "{}", out.describe());
    assert!(
        out.stderr
            .contains("softgl --check: nothing in this program looks like a mistake."),
        "{}",
        out.stderr
    );
}

#[test]
fn softgl_run_check_prints_the_report() {
    let dir = support::output_dir("extremes").join("run-check");
    std::fs::create_dir_all(&dir).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_softgl"))
        .arg("run")
        .arg(program("sloppy"))
        .args(["--check", "--events", "idle:2", "-o"])
        .arg(dir.join("sloppy.png"))
        .env_remove("SOFTGL_DEBUG")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let text = unwrapped(&err);
    for phrase in SLOPPY_REPORT {
        assert!(text.contains(phrase), "missing: {phrase}\n{err}");
    }
}

#[test]
fn gl_calls_from_an_atexit_handler_work() {
    // The current-context slot used to be gone by then: the process aborted.
    let ours = run_on("atexit_gl", Target::Softgl, &[]);
    let theirs = run_on("atexit_gl", mesa(), &[]);
    assert_eq!(ours, theirs);
    assert_eq!(ours[1].join(" "), "at_exit pixel 0 255 0 error 0x0000");
}
