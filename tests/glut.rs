//! The headless GLUT, driven the way users drive it: small GLUT C programs
//! from c_tests/glut/ are compiled against softgl's libdir and run with
//! SOFTGL_* settings; the tests check what they print, their exit status and
//! the PNG frames they leave.
//!
//! Each program runs in up to two modes:
//! - `mesa`: Mesa's OSMesa and GLU preloaded, so gl* calls (the program's and
//!   GLUT's) go to Mesa while glut* calls go to softgl; always on when
//!   Mesa's libOSMesa is installed.
//! - `softgl`: everything is softgl; on once softgl exports
//!   OSMesaCreateContextExt (the GL core is there).

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

const MESA_OSMESA: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
const MESA_GLU: &str = "/usr/lib/x86_64-linux-gnu/libGLU.so.1";

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Mode {
    Mesa,
    Softgl,
}

impl Mode {
    fn name(self) -> &'static str {
        match self {
            Mode::Mesa => "mesa",
            Mode::Softgl => "softgl",
        }
    }
}

/// target/<profile>, from this test binary's place in target/<profile>/deps/.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    exe.parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>")
        .to_path_buf()
}

/// softgl's libdir: build.rs links every library name there to the library
/// `cargo test` builds.
fn libdir() -> PathBuf {
    let dir = profile_dir().join("lib");
    assert!(
        dir.join("libglut.so").exists(),
        "softgl's libdir {} is missing",
        dir.display()
    );
    dir
}

fn source_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("c_tests/glut")
}

/// The GLUT layer runs over Mesa's OSMesa (the reference) and softgl's own.
fn modes() -> Vec<Mode> {
    assert!(
        Path::new(MESA_OSMESA).exists() && Path::new(MESA_GLU).exists(),
        "Mesa's OSMesa and GLU are needed: apt-get install libosmesa6-dev libglu1-mesa-dev"
    );
    vec![Mode::Mesa, Mode::Softgl]
}

/// Compiles c_tests/glut/<name>.c for `mode` (once per test run).
fn build(name: &str, mode: Mode) -> PathBuf {
    static BUILT: Mutex<Option<HashMap<(String, Mode), PathBuf>>> = Mutex::new(None);
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    let map = built.get_or_insert_with(HashMap::new);
    if let Some(p) = map.get(&(name.to_owned(), mode)) {
        return p.clone();
    }
    let out_dir = profile_dir().join("glut-tests").join(mode.name());
    std::fs::create_dir_all(&out_dir).unwrap();
    let exe = out_dir.join(name);
    let lib = libdir();
    let mut cmd = Command::new("gcc");
    cmd.arg("-std=gnu99")
        .arg("-Wall")
        .arg("-I/usr/include")
        .arg(source_dir().join(format!("{name}.c")))
        .arg("-o")
        .arg(&exe)
        .arg(format!("-L{}", lib.display()))
        .args(["-lGL", "-lGLU", "-lglut"]);
    if mode == Mode::Mesa {
        // The gl*/glu* symbols the program uses come from Mesa at link time
        // too (softgl may not define them yet); at run time the preload wins.
        cmd.arg(MESA_OSMESA).arg(MESA_GLU);
    }
    cmd.arg("-lm");
    let out = cmd.output().expect("gcc runs");
    assert!(
        out.status.success(),
        "compiling {name}.c failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    map.insert((name.to_owned(), mode), exe.clone());
    exe
}

struct Run {
    status: Option<i32>,
    stdout: String,
    stderr: String,
}

impl Run {
    fn lines(&self) -> Vec<&str> {
        self.stdout.lines().collect()
    }

    fn assert_status(&self, want: i32, context: &str) {
        assert_eq!(
            self.status,
            Some(want),
            "{context}: exit status\nstdout:\n{}\nstderr:\n{}",
            self.stdout,
            self.stderr
        );
    }
}

/// A fresh, empty folder for one run's files.
fn work_dir(test: &str, mode: Mode) -> PathBuf {
    let dir = profile_dir()
        .join("glut-tests")
        .join("runs")
        .join(format!("{test}-{}", mode.name()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs a built program in `cwd` with the SOFTGL_* variables in `env`
/// (others unset), killing it if it takes more than 60 s.
fn run(exe: &Path, mode: Mode, cwd: &Path, args: &[&str], env: &[(&str, &str)]) -> Run {
    let mut cmd = Command::new(exe);
    cmd.args(args)
        .current_dir(cwd)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for var in [
        "SOFTGL_OUTPUT",
        "SOFTGL_FRAMES",
        "SOFTGL_EVENTS",
        "SOFTGL_SIZE",
        "SOFTGL_ALPHA",
        "SOFTGL_VERBOSE",
    ] {
        cmd.env_remove(var);
    }
    cmd.env("LD_LIBRARY_PATH", libdir());
    match mode {
        Mode::Mesa => {
            cmd.env("LD_PRELOAD", format!("{MESA_OSMESA}:{MESA_GLU}"))
                .env("GALLIUM_DRIVER", "llvmpipe");
        }
        Mode::Softgl => {
            cmd.env_remove("LD_PRELOAD");
        }
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    let mut child = cmd.spawn().expect("the program starts");
    let stdout = child.stdout.take().unwrap();
    let stderr = child.stderr.take().unwrap();
    let read = |mut r: Box<dyn std::io::Read + Send>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            let _ = r.read_to_string(&mut s);
            s
        })
    };
    let out_thread = read(Box::new(stdout));
    let err_thread = read(Box::new(stderr));
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{} {args:?} hung (killed after 60 s)", exe.display());
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Run {
        status: status.code(),
        stdout: out_thread.join().unwrap(),
        stderr: err_thread.join().unwrap(),
    }
}

/// Builds and runs c_tests/glut/<name>.c in every available mode.
fn each_mode(test: &str, program: &str, mut check: impl FnMut(Mode, &Path, &dyn Fn(&[&str], &[(&str, &str)]) -> Run)) {
    for mode in modes() {
        let exe = build(program, mode);
        let dir = work_dir(test, mode);
        let runner = |args: &[&str], env: &[(&str, &str)]| run(&exe, mode, &dir, args, env);
        check(mode, &dir, &runner);
    }
}

struct Png {
    width: u32,
    height: u32,
    channels: usize,
    data: Vec<u8>,
}

impl Png {
    fn open(path: &Path) -> Png {
        let img = image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let channels = img.color().channel_count() as usize;
        let (width, height) = (img.width(), img.height());
        Png {
            width,
            height,
            channels,
            data: img.into_bytes(),
        }
    }

    /// The pixel at column x of row y, rows counted from the top.
    fn pixel(&self, x: u32, y: u32) -> &[u8] {
        let i = (y as usize * self.width as usize + x as usize) * self.channels;
        &self.data[i..i + self.channels]
    }
}

fn png_names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png"))
        .collect();
    names.sort();
    names
}

// ---- callbacks and input ---------------------------------------------------

#[test]
fn callbacks_run_in_order_with_their_arguments() {
    each_mode("callbacks", "trace", |mode, _dir, run| {
        let script = "key:a mod:shift special:UP mod:none click:left:5,6 move:7,8 \
                      drag:left:0,0:10,10:2 wheel:up enter leave keys:r{F1} redisplay";
        let r = run(&[], &[("SOFTGL_EVENTS", script)]);
        r.assert_status(0, mode.name());
        let expected = [
            "window 1",
            "reshape 64 48 (window 64x48)",
            "status 1",
            "visibility 1",
            "display 1 t=0",
            "keyboard 97 0 0 mods=0",
            "keyboard_up 97 0 0",
            "special 101 0 0 mods=1",
            "special_up 101 0 0",
            "mouse 0 0 5 6 mods=0",
            "mouse 0 1 5 6 mods=0",
            "passive 7 8",
            "mouse 0 0 0 0 mods=0",
            "motion 5 5",
            "motion 10 10",
            "mouse 0 1 10 10 mods=0",
            "wheel 0 1 10 10",
            "entry 1",
            "entry 0",
            "keyboard 114 10 10 mods=0",
            "keyboard_up 114 10 10",
            "display 2 t=0",
            "special 1 10 10 mods=0",
            "special_up 1 10 10",
            "display 3 t=0",
            "close window=1",
        ];
        assert_eq!(r.lines(), expected, "{}: stderr:\n{}", mode.name(), r.stderr);
        assert!(!r.stdout.contains("not reached"));
    });
}

#[test]
fn modifiers_are_only_valid_in_input_callbacks() {
    each_mode("modifiers", "errors", |mode, _dir, run| {
        let r = run(&["modifiers"], &[]);
        r.assert_status(0, mode.name());
        assert_eq!(r.lines(), ["modifiers 0", "window 1"]);
        assert!(
            r.stderr.contains("glutGetModifiers() called outside an input callback"),
            "{}",
            r.stderr
        );
        assert!(
            r.stderr.contains("glutSetWindow(): window ID 42 not found!"),
            "{}",
            r.stderr
        );
    });
}

#[test]
fn menus_are_picked_by_script() {
    each_mode("menus", "menu", |mode, _dir, run| {
        let script = "menu:right:1/2 menu:right:Colours/Red move:3,4 menu:right:\"Change me\" \
                      menu:right:Renamed click:right click:left:1,2";
        let r = run(&[], &[("SOFTGL_EVENTS", script)]);
        r.assert_status(0, mode.name());
        let expected = [
            "menus 1 2 items 3",
            "status 1 0 0",
            "status 0 0 0",
            "menu 2 value 11 current 1 window 1",
            "status 1 0 0",
            "status 0 0 0",
            "menu 2 value 10 current 1 window 1",
            "status 1 3 4",
            "status 0 3 4",
            "menu 1 value 3 current 2 window 1",
            "items 2",
            "status 1 3 4",
            "status 0 3 4",
            "menu 1 value 30 current 2 window 1",
            // A click on the menu's button opens and closes it; the mouse callback never sees it.
            "status 1 3 4",
            "status 0 3 4",
            "mouse 0 0 1 2",
            "mouse 0 1 1 2",
        ];
        assert_eq!(r.lines(), expected, "{}: stderr:\n{}", mode.name(), r.stderr);

        let r = run(&[], &[("SOFTGL_EVENTS", "menu:right:Colours/Green")]);
        r.assert_status(2, "a missing menu entry");
        assert!(
            r.stderr.contains("token 1 `menu:right:Colours/Green`") && r.stderr.contains("no entry \"Green\""),
            "{}",
            r.stderr
        );
        let r = run(&[], &[("SOFTGL_EVENTS", "menu:left:1")]);
        r.assert_status(2, "no menu on the left button");
        assert!(r.stderr.contains("no menu attached to mouse button 0"), "{}", r.stderr);
    });
}

// ---- the virtual clock -----------------------------------------------------

#[test]
fn timers_fire_at_their_virtual_times() {
    each_mode("timers", "timers", |mode, _dir, run| {
        let r = run(&[], &[("SOFTGL_EVENTS", "wait:200 idle:3 wait:10")]);
        r.assert_status(0, mode.name());
        let expected = [
            "display 1 t=0",
            // wait:200: timers by due time, then registration order.
            "timer 4 t=0",
            "timer 2 t=50",
            "timer 2 t=80",
            "timer 1 t=100",
            "timer 3 t=100",
            "display 2 t=100",
            "timer 2 t=110",
            "timer 2 t=140",
            // idle:3: one idle call per 10 ms tick.
            "idle 1 t=200",
            "idle 2 t=210",
            "display 3 t=210",
            "idle 3 t=220",
            // the timer armed in idle 3 (5 ms) fires during that tick.
            "timer 9 t=225",
        ];
        assert_eq!(r.lines(), expected, "{}: stderr:\n{}", mode.name(), r.stderr);
    });
}

// ---- frames ----------------------------------------------------------------

const RED: [u8; 3] = [255, 0, 0];
const GREEN: [u8; 3] = [0, 255, 0];
const BLUE: [u8; 3] = [0, 0, 255];
const YELLOW: [u8; 3] = [255, 255, 0];
const WHITE: [u8; 3] = [255, 255, 255];

/// frames.c draws colour n (red, green, blue, yellow...) with a white
/// square in the bottom-left quarter.
fn assert_frame(png: &Png, background: [u8; 3], context: &str) {
    assert_eq!((png.width, png.height), (40, 30), "{context}: size");
    assert_eq!(png.pixel(39, 0)[..3], background, "{context}: top-right pixel");
    assert_eq!(
        png.pixel(0, 29)[..3],
        WHITE,
        "{context}: bottom-left pixel is the square"
    );
    assert_eq!(png.pixel(0, 0)[..3], background, "{context}: top-left pixel");
    assert_eq!(png.pixel(39, 29)[..3], background, "{context}: bottom-right pixel");
}

#[test]
fn every_frame_is_written_with_numbered_names() {
    each_mode("frames-all", "frames", |mode, dir, run| {
        for buffering in ["single", "double"] {
            let out = dir.join(buffering);
            std::fs::create_dir_all(&out).unwrap();
            let path = out.join("f.png");
            let r = run(
                &[buffering],
                &[
                    ("SOFTGL_OUTPUT", path.to_str().unwrap()),
                    ("SOFTGL_FRAMES", "all"),
                    ("SOFTGL_EVENTS", "redisplay key:x redisplay"),
                    ("SOFTGL_VERBOSE", "1"),
                ],
            );
            r.assert_status(0, buffering);
            assert_eq!(
                png_names(&out),
                ["f-0001.png", "f-0002.png", "f-0003.png", "f-0004.png"],
                "{buffering}"
            );
            for (i, colour) in [RED, GREEN, BLUE, YELLOW].into_iter().enumerate() {
                let png = Png::open(&out.join(format!("f-{:04}.png", i + 1)));
                assert_eq!(png.channels, 3, "RGB by default");
                assert_frame(&png, colour, &format!("{} {buffering} frame {}", mode.name(), i + 1));
            }
            let wrote: Vec<&str> = r.stderr.lines().filter(|l| l.starts_with("softgl: wrote")).collect();
            assert_eq!(wrote.len(), 4, "one line per file with SOFTGL_VERBOSE=1: {}", r.stderr);
            assert!(
                r.stdout.lines().all(|l| l.starts_with("reshape")),
                "stdout is the program's: {}",
                r.stdout
            );
        }
    });
}

#[test]
fn frame_lists_patterns_first_and_last() {
    each_mode("frames-select", "frames", |mode, dir, run| {
        let events = ("SOFTGL_EVENTS", "redisplay redisplay redisplay");
        // A list with a %03d pattern.
        let r = run(
            &["double"],
            &[("SOFTGL_OUTPUT", "shot%03d.png"), ("SOFTGL_FRAMES", "1,3-4"), events],
        );
        r.assert_status(0, "list");
        assert_eq!(png_names(dir), ["shot001.png", "shot003.png", "shot004.png"]);
        assert_frame(&Png::open(&dir.join("shot003.png")), BLUE, "frame 3");
        assert!(r.stderr.is_empty(), "quiet without SOFTGL_VERBOSE: {}", r.stderr);
        for n in png_names(dir) {
            std::fs::remove_file(dir.join(n)).unwrap();
        }
        // first, to a name without a pattern.
        let r = run(
            &["double"],
            &[("SOFTGL_OUTPUT", "one.png"), ("SOFTGL_FRAMES", "first"), events],
        );
        r.assert_status(0, "first");
        assert_eq!(png_names(dir), ["one.png"]);
        assert_frame(&Png::open(&dir.join("one.png")), RED, "first frame");
        std::fs::remove_file(dir.join("one.png")).unwrap();
        // last by default, named after the program in the current folder.
        let r = run(&["single"], &[events]);
        r.assert_status(0, "last");
        assert_eq!(png_names(dir), ["frames.png"]);
        assert_frame(
            &Png::open(&dir.join("frames.png")),
            YELLOW,
            &format!("{} last frame", mode.name()),
        );
        std::fs::remove_file(dir.join("frames.png")).unwrap();
        // Frames asked for that never come are reported.
        let r = run(&["double"], &[("SOFTGL_FRAMES", "9")]);
        r.assert_status(0, "missing frame");
        assert!(png_names(dir).is_empty());
        assert!(r.stderr.contains("asked for frame 9"), "{}", r.stderr);
    });
}

#[test]
fn alpha_is_kept_only_on_request() {
    each_mode("frames-alpha", "frames", |mode, dir, run| {
        // Frame 2 clears to green with alpha 0.5; the window has no
        // GLUT_ALPHA, so softgl's keeps alpha 1 (as freeglut + Mesa), while
        // Mesa's OSMESA_RGBA context stores the 0.5.
        let r = run(&["double"], &[("SOFTGL_ALPHA", "1"), ("SOFTGL_EVENTS", "redisplay")]);
        r.assert_status(0, "alpha");
        let png = Png::open(&dir.join("frames.png"));
        assert_eq!(png.channels, 4);
        let top_right = png.pixel(39, 0);
        assert_eq!(top_right[..3], GREEN);
        let alpha = if mode == Mode::Mesa { 127..=128 } else { 255..=255 };
        assert!(alpha.contains(&top_right[3]), "alpha {}", top_right[3]);
        assert_eq!(png.pixel(0, 29), [255, 255, 255, 255]);
    });
}

#[test]
fn what_counts_as_a_frame() {
    each_mode("frames-count", "frames", |mode, dir, run| {
        let verbose = ("SOFTGL_VERBOSE", "1");
        // A double-buffered display that never swaps presents nothing.
        let r = run(&["double", "noswap"], &[("SOFTGL_EVENTS", "redisplay"), verbose]);
        r.assert_status(0, "noswap");
        assert!(png_names(dir).is_empty());
        assert!(r.stderr.contains("presented no frame"), "{}", r.stderr);
        // exit() from a callback still writes the last frame (atexit).
        let r = run(&["single"], &[("SOFTGL_EVENTS", "redisplay key:q redisplay"), verbose]);
        r.assert_status(0, "exit from a callback");
        assert_eq!(png_names(dir), ["frames.png"], "{}", r.stderr);
        assert_frame(
            &Png::open(&dir.join("frames.png")),
            GREEN,
            &format!("{} frame before exit", mode.name()),
        );
        assert_eq!(r.stderr.matches("softgl: wrote").count(), 1, "{}", r.stderr);
    });
}

#[test]
fn single_buffered_drawing_outside_display_is_a_frame() {
    each_mode("paint", "paint", |mode, dir, run| {
        let script = "click:left:5,6 key:a click:left:30,20 wait:100";
        let r = run(&[], &[("SOFTGL_EVENTS", script), ("SOFTGL_FRAMES", "all")]);
        r.assert_status(0, mode.name());
        assert_eq!(r.lines(), ["key a 5 6"]);
        // display, two clicks, the timer; the key callback drew nothing.
        assert_eq!(
            png_names(dir),
            ["paint-0001.png", "paint-0002.png", "paint-0003.png", "paint-0004.png"]
        );
        let black = [0, 0, 0];
        let f: Vec<Png> = (1..=4)
            .map(|n| Png::open(&dir.join(format!("paint-{n:04}.png"))))
            .collect();
        assert_eq!(f[0].pixel(5, 6), black);
        assert_eq!(
            f[1].pixel(5, 6),
            RED,
            "{}: the click at 5,6 (from the top)",
            mode.name()
        );
        assert_eq!(f[1].pixel(30, 20), black);
        assert_eq!(f[2].pixel(30, 20), RED);
        assert_eq!(f[2].pixel(10, 29), black);
        assert_eq!(f[3].pixel(10, 29), BLUE, "the timer painted the bottom row");
        assert_eq!(f[3].pixel(5, 6), RED);
        // exit() inside the second display: its drawing is the last frame.
        for n in png_names(dir) {
            std::fs::remove_file(dir.join(n)).unwrap();
        }
        let r = run(&[], &[("SOFTGL_EVENTS", "click:left:5,6 redisplay click:left:1,1")]);
        r.assert_status(0, "exit in display");
        let last = Png::open(&dir.join("paint.png"));
        assert_eq!(last.pixel(0, 0), GREEN, "{}", mode.name());
        assert_eq!(last.pixel(5, 6), [0, 0, 0], "the display cleared the click");
    });
}

#[test]
fn drawing_between_the_programs_own_event_calls_is_a_frame() {
    each_mode("own-loop-draws", "own_loop_draws", |mode, dir, run| {
        let r = run(&[], &[("SOFTGL_EVENTS", "idle:10"), ("SOFTGL_FRAMES", "all")]);
        r.assert_status(0, mode.name());
        let names = png_names(dir);
        let colours: Vec<_> = names
            .iter()
            .map(|n| Png::open(&dir.join(n)).pixel(1, 1).to_vec())
            .collect();
        assert_eq!(
            colours,
            [[0, 0, 0].to_vec(), RED.to_vec(), BLUE.to_vec(), GREEN.to_vec()],
            "{}: {names:?}",
            mode.name()
        );
    });
}

#[test]
fn drawing_in_a_reshape_callback_is_a_frame() {
    each_mode("reshape-draws", "reshape_draws", |mode, dir, run| {
        let r = run(&[], &[("SOFTGL_EVENTS", "reshape:40x30"), ("SOFTGL_FRAMES", "all")]);
        r.assert_status(0, mode.name());
        let names = png_names(dir);
        assert_eq!(names.len(), 4, "{}: {names:?}", mode.name());
        let colours: Vec<_> = names
            .iter()
            .map(|n| Png::open(&dir.join(n)).pixel(1, 1).to_vec())
            .collect();
        assert_eq!(
            colours,
            [RED.to_vec(), BLUE.to_vec(), RED.to_vec(), BLUE.to_vec()],
            "{}",
            mode.name()
        );
    });
}

#[test]
fn reshape_gets_the_window_size_and_a_default_viewport() {
    each_mode("reshape", "frames", |mode, dir, run| {
        let r = run(
            &["double"],
            &[
                ("SOFTGL_EVENTS", "reshape:20x10 reshape:20x10"),
                ("SOFTGL_FRAMES", "all"),
            ],
        );
        r.assert_status(0, "reshape");
        // The same size twice is one change.
        assert_eq!(r.lines(), ["reshape 40 30", "reshape 20 10"]);
        let png = Png::open(&dir.join("frames-0002.png"));
        assert_eq!((png.width, png.height), (20, 10));
        for n in png_names(dir) {
            std::fs::remove_file(dir.join(n)).unwrap();
        }
        // Without a reshape callback, GLUT sets the viewport to the new size:
        // the square still covers the bottom-left quarter.
        let r = run(
            &["double", "noreshape"],
            &[("SOFTGL_EVENTS", "reshape:60x50"), ("SOFTGL_SIZE", "10x10")],
        );
        r.assert_status(0, "default reshape");
        let png = Png::open(&dir.join("frames.png"));
        assert_eq!((png.width, png.height), (60, 50), "{}", mode.name());
        assert_eq!(png.pixel(0, 49)[..3], WHITE);
        assert_eq!(png.pixel(29, 25)[..3], WHITE);
        assert_eq!(png.pixel(30, 25)[..3], GREEN);
        assert_eq!(png.pixel(29, 24)[..3], GREEN);
    });
}

// ---- how sessions end ------------------------------------------------------

#[test]
fn the_end_of_the_script_closes_the_window() {
    each_mode("loops", "loops", |mode, _dir, run| {
        let m = mode.name();
        // Default GLUT_ACTION_EXIT: close callback, then exit(0); atexit handlers run.
        let r = run(&[], &[("SOFTGL_EVENTS", "key:a")]);
        r.assert_status(0, m);
        assert_eq!(r.lines(), ["action 0", "display", "key a", "close 1", "atexit"]);

        let r = run(&["returns"], &[("SOFTGL_EVENTS", "key:a")]);
        r.assert_status(0, m);
        assert_eq!(
            r.lines(),
            ["action 1", "display", "key a", "close 1", "returned init=0", "atexit"]
        );

        // GLUT_ACTION_CONTINUE_EXECUTION: windows close one after another, then the loop returns.
        let r = run(&["continue"], &[]);
        r.assert_status(0, m);
        assert_eq!(
            r.lines(),
            [
                "action 2",
                "display",
                "display",
                "close 1",
                "close 2",
                "returned init=0",
                "atexit"
            ]
        );

        // glutLeaveMainLoop stops at once; the rest of the script is not run.
        let r = run(&["leave"], &[("SOFTGL_EVENTS", "key:l key:b")]);
        r.assert_status(0, m);
        assert_eq!(
            r.lines(),
            ["action 1", "display", "key l", "close 1", "returned init=0", "atexit"]
        );

        // As in freeglut, with GLUT_ACTION_EXIT leaving the loop exits the program.
        let r = run(&["leave-exit"], &[("SOFTGL_EVENTS", "key:l key:b")]);
        r.assert_status(0, m);
        assert_eq!(r.lines(), ["action 0", "display", "key l", "close 1", "atexit"]);
    });
}

#[test]
fn programs_with_their_own_event_loop_end() {
    each_mode("event-loops", "loops", |mode, _dir, run| {
        let r = run(&["event"], &[("SOFTGL_EVENTS", "key:a idle:2")]);
        r.assert_status(0, mode.name());
        assert_eq!(
            r.lines(),
            [
                "action 0",
                "display",
                "iteration 1",
                "key a",
                "iteration 2",
                "iteration 3",
                "iteration 4",
                "close 1",
                "atexit"
            ]
        );
        let r = run(&["event-flag"], &[("SOFTGL_EVENTS", "key:a")]);
        r.assert_status(0, mode.name());
        assert_eq!(
            r.lines(),
            [
                "action 1",
                "display",
                "iteration 1",
                "key a",
                "iteration 2",
                "close 1",
                "iteration 3",
                "loop done",
                "atexit"
            ]
        );
    });
}

// ---- windows ---------------------------------------------------------------

#[test]
fn windows_subwindows_and_their_geometry() {
    each_mode("windows", "windows", |mode, _dir, run| {
        let script = "window:2 key:d window:1 key:p key:s key:f key:g window:3 key:h key:w key:x";
        let r = run(&[], &[("SOFTGL_EVENTS", script)]);
        r.assert_status(0, mode.name());
        let expected = [
            "ids 1 2 3 current 3",
            "main: window 1 pos 0,0 size 30x20 parent 0 children 1 fullscreen 0",
            "reshape 1: 30 20",
            "status 1: 1",
            "reshape 2: 10 5",
            "status 2: 1",
            "reshape 3: 16 12",
            "status 3: 1",
            "display: window 1 pos 0,0 size 30x20 parent 0 children 1 fullscreen 0",
            "display: window 2 pos 2,3 size 10x5 parent 1 children 0 fullscreen 0",
            "display: window 3 pos 100,200 size 16x12 parent 0 children 0 fullscreen 0",
            "key d in window 2",
            "close 2",
            "destroyed sub, current 0",
            "key p in window 1",
            "position 1: 7 9",
            "key s in window 1",
            // glutReshapeWindow takes effect after the callback, like a window system's answer.
            "after glutReshapeWindow: window 1 pos 7,9 size 30x20 parent 0 children 0 fullscreen 0",
            "reshape 1: 50 40",
            "display: window 1 pos 7,9 size 50x40 parent 0 children 0 fullscreen 0",
            "key f in window 1",
            "position 1: 0 0",
            "reshape 1: 1280 1024",
            "display: window 1 pos 0,0 size 1280x1024 parent 0 children 0 fullscreen 1",
            "key g in window 1",
            "position 1: 7 9",
            "reshape 1: 50 40",
            "display: window 1 pos 7,9 size 50x40 parent 0 children 0 fullscreen 0",
            "key h in window 3",
            "status 3: 0",
            "key w in window 3",
            "status 3: 1",
            "display: window 3 pos 100,200 size 16x12 parent 0 children 0 fullscreen 0",
            "key x in window 3",
            "close 3",
            // The script ends: window 1 is the event window again, and closes.
            "close 1",
        ];
        assert_eq!(r.lines(), expected, "{}: stderr:\n{}", mode.name(), r.stderr);

        let r = run(&[], &[("SOFTGL_EVENTS", "window:9")]);
        r.assert_status(2, "no such window");
        assert!(r.stderr.contains("there is no window 9 (open: 1 2 3)"), "{}", r.stderr);
    });
}

#[test]
fn glut_init_takes_its_options_and_answers_queries() {
    each_mode("queries", "queries", |mode, _dir, run| {
        let args = [
            "-geometry",
            "64x32+5+6",
            "keep",
            "-iconic",
            "-direct",
            "-display",
            ":9",
            "-sync",
            "last",
        ];
        let r = run(&args, &[]);
        r.assert_status(0, mode.name());
        let mode_bits = 0x02 | 0x10 | 0x20; // GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL
        let expected = [
            "before init: state 0 time 0".to_string(),
            "argc 3: [prog] [keep] [last] end NULL".into(),
            format!("init 5 6 64 32 mode {mode_bits}"),
            "window 5,6 64x32".into(),
            // No GLUT_ALPHA: no alpha bits, except over Mesa's OSMESA_RGBA.
            if mode == Mode::Mesa {
                "buffer 32 rgb 8 8 8 alpha 8 depth 24 stencil 8 accum 0 double 1 rgba 1".into()
            } else {
                "buffer 24 rgb 8 8 8 alpha 0 depth 24 stencil 8 accum 0 double 1 rgba 1".into()
            },
            "screen 1280x1024 possible 1 version 30400 state 1 action 0".into(),
            "devices keyboard 1 mouse 1 buttons 3 tablet 0".into(),
            "ignore repeat 1".into(),
            "first extension 1".into(),
            "extensions: bogus 0 empty 0".into(),
            "proc glClear 1 glutInit 1 none 0".into(),
            "data 5".into(),
            "unknown -1".into(),
        ];
        assert_eq!(r.lines(), expected, "{}: stderr:\n{}", mode.name(), r.stderr);
        assert!(
            r.stderr.contains("glutGet(): missing enum handle 30583"),
            "{}",
            r.stderr
        );
    });
}

// ---- errors ----------------------------------------------------------------

#[test]
fn misuse_ends_the_program_like_freeglut() {
    each_mode("errors", "errors", |mode, _dir, run| {
        let cases = [
            (
                "noinit",
                "ERROR:  Function <glutCreateWindow> called without first calling 'glutInit'.",
            ),
            (
                "nowindow",
                "ERROR:  Function <glutPostRedisplay> called with no current window defined.",
            ),
            ("nowindows", "ERROR:  glutMainLoop called with no windows created."),
            ("nodisplay", "ERROR:  No display callback registered for window 1"),
            ("twice", "illegal glutInit() reinitialization attempt"),
            ("index", "no colour-index visual"),
        ];
        for (case, message) in cases {
            let r = run(&[case], &[]);
            r.assert_status(1, &format!("{} {case}", mode.name()));
            assert!(r.stderr.contains(message), "{case}: {}", r.stderr);
            assert!(!r.stdout.contains("not reached"), "{case}");
        }
        // With glutInitErrorFunc, the program's handler gets the message and the call returns.
        let r = run(&["errorfunc"], &[]);
        r.assert_status(0, "errorfunc");
        assert_eq!(
            r.lines(),
            [
                "handler: ERROR:  Function <glutCreateWindow> called without first calling 'glutInit'.",
                "window 0",
                "warning handler: glutSetWindow(): window ID 7 not found!",
                "handler: ERROR:  Function <glutPostRedisplay> called with no current window defined.",
                "still running",
            ]
        );
    });
}

#[test]
fn bad_settings_exit_with_status_2() {
    each_mode("bad-settings", "errors", |_mode, dir, run| {
        let cases = [
            (
                "SOFTGL_EVENTS",
                "key:a jump:3",
                "SOFTGL_EVENTS: token 2 `jump:3`: unknown event `jump`",
            ),
            (
                "SOFTGL_EVENTS",
                "click:left:1",
                "token 1 `click:left:1`: `1` is not a position X,Y",
            ),
            ("SOFTGL_FRAMES", "2-1", "SOFTGL_FRAMES: the range `2-1` is empty"),
            ("SOFTGL_SIZE", "big", "SOFTGL_SIZE: `big` is not WxH"),
        ];
        for (var, value, message) in cases {
            let r = run(&["script"], &[(var, value)]);
            r.assert_status(2, value);
            assert!(r.stderr.contains(message), "{value}: {}", r.stderr);
            assert!(r.stdout.is_empty(), "the program never ran: {}", r.stdout);
        }
        assert!(png_names(dir).is_empty());
    });
}

// ---- against real freeglut + Mesa -----------------------------------------

/// The mesaref tool, when it and Xvfb are there.
fn mesaref_tool() -> Option<PathBuf> {
    let tool = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/tools/mesaref/run.sh");
    let tool = if tool.exists() {
        tool
    } else {
        PathBuf::from("/work/shared/tools/mesaref/run.sh")
    };
    let xvfb = Command::new("sh").arg("-c").arg("command -v Xvfb").output();
    if !tool.exists() || !xvfb.is_ok_and(|o| o.status.success()) {
        eprintln!("notice: Xvfb or the mesaref tool is missing; the freeglut comparison is skipped");
        return None;
    }
    Some(tool)
}

/// Renders `program` with real freeglut + Mesa on Xvfb (mesaref), with extra
/// environment such as REF_KEYS; `None` (with a notice) if mesaref fails to run.
fn mesaref(tool: &Path, program: &str, args: &[&str], env: &[(&str, &str)]) -> Option<Png> {
    let dir = work_dir(&format!("mesaref-{program}"), Mode::Mesa);
    let reference = dir.join("reference.png");
    let out = Command::new("bash")
        .arg(tool)
        .arg(source_dir().join(format!("{program}.c")))
        .arg(&reference)
        .arg("--")
        .args(args)
        .env("REF_TIMEOUT", "20")
        .envs(env.iter().copied())
        .output()
        .expect("run.sh runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_ne!(
        out.status.code(),
        Some(2),
        "mesaref could not build {program}.c:\n{err}"
    );
    if !out.status.success() {
        eprintln!(
            "notice: mesaref failed (status {:?}), comparison skipped:\n{err}",
            out.status.code()
        );
        return None;
    }
    Some(Png::open(&reference))
}

#[test]
fn frames_match_freeglut_on_xvfb() {
    let Some(tool) = mesaref_tool() else { return };
    // The first presented frame of frames.c; and spin.c after two arrow keys
    // (mesaref feeds them after frame 1, then captures the next frame; here
    // each key posts a redisplay, and the last frame shows both).
    type Case<'a> = (
        &'a str,
        &'a [&'a str],
        &'a [(&'a str, &'a str)],
        &'a [(&'a str, &'a str)],
    );
    let cases: [Case; 2] = [
        ("frames", &["double"], &[], &[("SOFTGL_FRAMES", "first")]),
        (
            "spin",
            &[],
            &[("REF_KEYS", "{LEFT}{LEFT}")],
            &[("SOFTGL_EVENTS", "special:LEFT special:LEFT")],
        ),
    ];
    for (program, args, ref_env, our_env) in cases {
        let Some(expected) = mesaref(&tool, program, args, ref_env) else {
            return;
        };
        for mode in modes() {
            let exe = build(program, mode);
            let dir = work_dir(&format!("mesaref-ours-{program}"), mode);
            let r = run(&exe, mode, &dir, args, our_env);
            r.assert_status(0, mode.name());
            let ours = Png::open(&dir.join(format!("{program}.png")));
            assert_eq!(
                (ours.width, ours.height, ours.channels),
                (expected.width, expected.height, expected.channels)
            );
            // Over Mesa the GLUT layer must reproduce freeglut's frame exactly;
            // softgl's own rendering may differ from llvmpipe by rounding.
            let slack = if mode == Mode::Mesa { 0 } else { 2 };
            let differing = ours
                .data
                .chunks(3)
                .zip(expected.data.chunks(3))
                .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > slack))
                .count();
            assert_eq!(
                differing,
                0,
                "{program} in {} mode: {differing} pixels differ from freeglut + Mesa",
                mode.name()
            );
        }
    }
}

#[test]
fn destination_alpha_matches_freeglut_on_xvfb() {
    let Some(tool) = mesaref_tool() else { return };
    // dst_alpha.c encodes in its frame what blending with GL_DST_ALPHA,
    // glReadPixels and GL_ALPHA_BITS see, without and with GLUT_ALPHA.
    let mut references = Vec::new();
    for args in [&[][..], &["alpha"][..]] {
        let Some(expected) = mesaref(&tool, "dst_alpha", args, &[]) else {
            return;
        };
        for mode in modes() {
            // Mesa's OSMESA_RGBA context always has alpha, so over Mesa
            // only the GLUT_ALPHA window is comparable.
            if mode == Mode::Mesa && args.is_empty() {
                continue;
            }
            let exe = build("dst_alpha", mode);
            let dir = work_dir(&format!("dst-alpha-{}", args.len()), mode);
            let r = run(&exe, mode, &dir, args, &[("SOFTGL_FRAMES", "first")]);
            r.assert_status(0, mode.name());
            let ours = Png::open(&dir.join("dst_alpha.png"));
            assert_eq!((ours.width, ours.height), (expected.width, expected.height));
            for (x, y) in [(16, 32), (48, 16), (48, 48)] {
                let (a, b) = (&ours.pixel(x, y)[..3], &expected.pixel(x, y)[..3]);
                assert!(
                    a.iter().zip(b).all(|(p, q)| p.abs_diff(*q) <= 2),
                    "{args:?} in {} mode at ({x}, {y}): {a:?}, freeglut + Mesa {b:?}",
                    mode.name()
                );
            }
        }
        references.push(expected);
    }
    // The two windows must look different, or the comparison proves nothing.
    for (x, y) in [(16, 32), (48, 16), (48, 48)] {
        assert_ne!(references[0].pixel(x, y), references[1].pixel(x, y), "({x}, {y})");
    }
}
