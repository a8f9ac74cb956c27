//! `softgl-bench`: builds the benchmark programs of `bench/` once and runs
//! each on softgl, on Mesa's llvmpipe with one and with two threads, and on
//! Mesa's softpipe, then prints a table of milliseconds per frame (median,
//! min–max), the ratio to llvmpipe with one thread, and each run's peak
//! memory. `--write FILE` puts the tables into a Markdown file between
//! marker comments (docs/benchmarks.md), with the command and the machine.
//!
//!     cargo run --release --bin softgl-bench -- --write docs/benchmarks.md
//!
//! `--toggles` (toggles.rs) and `--trade` (trade.rs, with truth.rs and
//! plot.rs) are reports of their own, made from the same pieces.
//!
//! The programs are OSMesa programs linked against softgl's libOSMesa.so.8
//! (softgl's libdir, next to this executable); Mesa runs preload Mesa's
//! libOSMesa.so.8, which then provides every OSMesa and GL function. The
//! whole-process scene runs the unchanged GLUT program examples_c/sphere.c
//! end to end, with Mesa's OSMesa and GLU preloaded for Mesa (softgl's GLUT
//! either way). Runs are interleaved (every implementation once, then again)
//! so that other work on the machine spreads over all of them.

mod plot;
mod process;
mod toggles;
mod trade;
mod truth;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

const CRATE_ROOT: &str = env!("CARGO_MANIFEST_DIR");
const MESA_OSMESA: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
const MESA_GLU: &str = "/usr/lib/x86_64-linux-gnu/libGLU.so.1";
const BEGIN: &str = "<!-- softgl-bench results: begin (written by softgl-bench --write) -->";
const END: &str = "<!-- softgl-bench results: end -->";

const HELP: &str = "\
usage: softgl-bench [options]
       softgl-bench --toggles [options]   feature-toggle benchmarks (--toggles --help)
       softgl-bench --trade [options]     speed versus accuracy per mode (--trade --help)

Builds the benchmarks of bench/ and runs each on softgl (its default
threads, and SOFTGL_THREADS=1), Mesa llvmpipe with LP_NUM_THREADS=1 and =2,
and Mesa softpipe; prints ms per frame (median and
min-max over every frame but the first of every run), the ratio to llvmpipe
with one thread, the first frame, and the peak memory of the runs.

options:
  --repeat N        runs of every scene on every implementation (default 3)
  --frames N        frames per run for every frame-timed scene (default: each
                    scene's own count)
  --process-runs N  processes per repeat for the whole-process scene (default 10)
  --scenes LIST     comma-separated scenes (default all): lecture_sphere,
                    dense_sphere, fill_rate, textured_fill, gears,
                    gears_lists, tiny_triangles, calls, calls_lists,
                    process_sphere
  --impls LIST      comma-separated implementations (default all): softgl,
                    softgl-1, llvmpipe-1, llvmpipe-2, softpipe
  --write FILE      also write the tables into FILE (between its marker
                    comments; appended when it has none)
  --timeout SECS    time limit of one run (default 600)
  -h, --help        this help

Timing is for measuring, never for passing or failing: the exit status is 0
when every run worked, 1 when one failed, 2 for bad usage.
";

/// An implementation the programs run on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Impl {
    /// With its default threads (one per core).
    Softgl,
    Softgl1,
    Llvmpipe1,
    Llvmpipe2,
    Softpipe,
}

const IMPLS: [Impl; 5] = [
    Impl::Softgl,
    Impl::Softgl1,
    Impl::Llvmpipe1,
    Impl::Llvmpipe2,
    Impl::Softpipe,
];

impl Impl {
    fn name(self) -> &'static str {
        match self {
            Impl::Softgl => "softgl",
            Impl::Softgl1 => "softgl-1",
            Impl::Llvmpipe1 => "llvmpipe-1",
            Impl::Llvmpipe2 => "llvmpipe-2",
            Impl::Softpipe => "softpipe",
        }
    }

    fn title(self) -> &'static str {
        match self {
            Impl::Softgl => "softgl",
            Impl::Softgl1 => "softgl, 1 thread",
            Impl::Llvmpipe1 => "llvmpipe, 1 thread",
            Impl::Llvmpipe2 => "llvmpipe, 2 threads",
            Impl::Softpipe => "softpipe",
        }
    }

    fn is_softgl(self) -> bool {
        matches!(self, Impl::Softgl | Impl::Softgl1)
    }

    fn parse(name: &str) -> Option<Impl> {
        IMPLS.into_iter().find(|i| i.name() == name)
    }

    /// The environment that selects this implementation; `glu`: also
    /// preload Mesa's GLU (for the GLUT program).
    fn configure(self, cmd: &mut Command, glu: bool) {
        // softgl's modes: the default unless a caller sets them (--trade)
        cmd.env_remove("LD_PRELOAD")
            .env_remove("GALLIUM_DRIVER")
            .env_remove("LP_NUM_THREADS")
            .env_remove("LIBGL_ALWAYS_SOFTWARE")
            .env_remove("SOFTGL_QUALITY")
            .env_remove("SOFTGL_SHADING")
            .env_remove("SOFTGL_SPECULAR")
            .env_remove("SOFTGL_THREADS")
            .env_remove("SOFTGL_THREAD_WORK");
        let preload = if glu {
            format!("{MESA_OSMESA}:{MESA_GLU}")
        } else {
            MESA_OSMESA.to_string()
        };
        match self {
            Impl::Softgl => {}
            Impl::Softgl1 => {
                cmd.env("SOFTGL_THREADS", "1");
            }
            Impl::Llvmpipe1 | Impl::Llvmpipe2 => {
                cmd.env("LD_PRELOAD", preload)
                    .env("GALLIUM_DRIVER", "llvmpipe")
                    .env("LP_NUM_THREADS", if self == Impl::Llvmpipe1 { "1" } else { "2" });
            }
            Impl::Softpipe => {
                cmd.env("LD_PRELOAD", preload).env("GALLIUM_DRIVER", "softpipe");
            }
        }
    }
}

/// A benchmark scene.
struct Scene {
    name: &'static str,
    /// What the table says about it.
    about: &'static str,
    /// The program in bench/, or the GLUT program for the process scene.
    source: &'static str,
    /// Arguments always given (gears_lists: -l).
    args: &'static [&'static str],
    /// Whole-process timing of a GLUT program instead of frame timing.
    process: bool,
}

const SCENES: [Scene; 10] = [
    Scene {
        name: "lecture_sphere",
        about: "(a) the lecture's sphere: tetrahedron subdivided 5 times, wire/flat/smooth, 500×500",
        source: "bench/lecture_sphere.c",
        args: &[],
        process: false,
    },
    Scene {
        name: "dense_sphere",
        about: "(b) 262,144 smooth lit triangles, two lights, 1920×1080",
        source: "bench/dense_sphere.c",
        args: &[],
        process: false,
    },
    Scene {
        name: "fill_rate",
        about: "(c) 32 full-screen smooth quads, depth-tested, 1920×1080",
        source: "bench/fill_rate.c",
        args: &[],
        process: false,
    },
    Scene {
        name: "textured_fill",
        about: "(h) 12 full-screen layers of a mipmapped 256×256 texture, trilinear, modulated, 6 of them receding in perspective, depth-tested, 1920×1080",
        source: "bench/textured_fill.c",
        args: &[],
        process: false,
    },
    Scene {
        name: "gears",
        about: "(d) three lit spur gears from quad strips, immediate mode, 1024×1024",
        source: "bench/gears.c",
        args: &[],
        process: false,
    },
    Scene {
        name: "gears_lists",
        about: "(d′) the gears in display lists where glGenLists gives one",
        source: "bench/gears.c",
        args: &["-l"],
        process: false,
    },
    Scene {
        name: "tiny_triangles",
        about: "(e) one million tiny Gouraud triangles, 1024×1024",
        source: "bench/tiny_triangles.c",
        args: &[],
        process: false,
    },
    Scene {
        name: "calls",
        about: "(g) two million calls a frame: glColor3f + glVertex3f, points outside the view volume, immediate mode",
        source: "bench/calls.c",
        args: &[],
        process: false,
    },
    Scene {
        name: "calls_lists",
        about: "(g′) the same calls compiled into one display list, replayed by glCallList",
        source: "bench/calls.c",
        args: &["-l"],
        process: false,
    },
    Scene {
        name: "process_sphere",
        about: "(f) examples_c/sphere.c from start to PNG, whole process",
        source: "examples_c/sphere.c",
        args: &[],
        process: true,
    },
];

struct Options {
    repeat: usize,
    frames: Option<u32>,
    process_runs: usize,
    scenes: Vec<&'static Scene>,
    impls: Vec<Impl>,
    write: Option<PathBuf>,
    timeout: Duration,
}

fn fail(message: impl std::fmt::Display) -> ! {
    eprintln!("softgl-bench: error: {message}");
    std::process::exit(2);
}

fn parse_args(words: &[String]) -> Options {
    let mut o = Options {
        repeat: 3,
        frames: None,
        process_runs: 10,
        scenes: SCENES.iter().collect(),
        impls: IMPLS.to_vec(),
        write: None,
        timeout: Duration::from_secs(600),
    };
    let mut i = 0;
    let number = |v: &str, what: &str| -> u64 {
        v.parse::<u64>()
            .ok()
            .filter(|n| *n >= 1)
            .unwrap_or_else(|| fail(format!("{what} needs a positive number, not `{v}`")))
    };
    while i < words.len() {
        let w = words[i].as_str();
        if w == "-h" || w == "--help" {
            print!("{HELP}");
            std::process::exit(0);
        }
        let value = || {
            words
                .get(i + 1)
                .cloned()
                .unwrap_or_else(|| fail(format!("{w} needs a value")))
        };
        match w {
            "--repeat" => o.repeat = number(&value(), w) as usize,
            "--frames" => o.frames = Some(number(&value(), w) as u32),
            "--process-runs" => o.process_runs = number(&value(), w) as usize,
            "--timeout" => o.timeout = Duration::from_secs(number(&value(), w)),
            "--write" => o.write = Some(PathBuf::from(value())),
            "--scenes" => {
                o.scenes = value()
                    .split(',')
                    .map(|n| {
                        SCENES
                            .iter()
                            .find(|s| s.name == n)
                            .unwrap_or_else(|| fail(format!("no scene `{n}` (see --help)")))
                    })
                    .collect();
            }
            "--impls" => {
                o.impls = value()
                    .split(',')
                    .map(|n| Impl::parse(n).unwrap_or_else(|| fail(format!("no implementation `{n}` (see --help)"))))
                    .collect();
            }
            _ => fail(format!("unknown argument `{w}` (see --help)")),
        }
        i += 2;
    }
    o
}

/// softgl's libdir and include folder.
fn locate() -> (PathBuf, PathBuf) {
    let libdir = match std::env::var_os("SOFTGL_LIBDIR") {
        Some(d) if !d.is_empty() => PathBuf::from(d),
        _ => std::env::current_exe()
            .ok()
            .and_then(|e| e.parent().map(|p| p.join("lib")))
            .unwrap_or_else(|| fail("cannot find this executable; set SOFTGL_LIBDIR")),
    };
    if !libdir.join("libOSMesa.so.8").exists() {
        fail(format!(
            "softgl's libraries are missing ({} has no libOSMesa.so.8): build with `cargo build --release` first",
            libdir.display()
        ));
    }
    (libdir, Path::new(CRATE_ROOT).join("include"))
}

/// The libraries of a GLUT program, of an OSMesa benchmark, and of an
/// OSMesa program of the C corpus (which uses GLU too).
const GLUT_LIBS: &[&str] = &["-lglut", "-lGLU", "-lGL", "-lm"];
const OSMESA_LIBS: &[&str] = &["-lOSMesa", "-lGL", "-lm"];
const CORPUS_LIBS: &[&str] = &["-lOSMesa", "-lGLU", "-lGL", "-lm"];

/// Fails when Mesa runs are asked for and Mesa's OSMesa (and, with `glu`,
/// its GLU) is missing.
fn check_mesa(impls: &[Impl], glu: bool) {
    if impls.iter().any(|i| !i.is_softgl()) && !Path::new(MESA_OSMESA).exists() {
        fail(format!(
            "Mesa's {MESA_OSMESA} is missing: install the Debian package libosmesa6 (apt-get install libosmesa6)"
        ));
    }
    if glu && !Path::new(MESA_GLU).exists() {
        fail(format!(
            "Mesa's {MESA_GLU} is missing: install the Debian package libglu1-mesa (apt-get install libglu1-mesa)"
        ));
    }
}

/// Compiles one program with -O2 against softgl's headers and libraries.
fn build(source: &Path, exe: &Path, libdir: &Path, include: &Path, libs: &[&str]) -> Result<(), String> {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let mut cmd = Command::new(&cc);
    cmd.args(["-O2", "-w"])
        .arg(format!("-I{}", include.display()))
        .arg(format!("-I{}", source.parent().unwrap_or(Path::new(".")).display()))
        .arg("-o")
        .arg(exe)
        .arg(source)
        .arg(format!("-L{}", libdir.display()))
        .arg(format!("-Wl,-rpath,{}", libdir.display()));
    cmd.args(libs);
    let out = cmd.output().map_err(|e| format!("cannot run {cc}: {e}"))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "compiling {} failed:\n{}",
            source.display(),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

/// The measurements of one scene on one implementation.
#[derive(Default)]
struct Samples {
    /// Every frame but the first of each run (ms); process runs: wall ms.
    steady: Vec<f64>,
    /// CPU time of the same frames (every thread of the process; ms);
    /// process runs: user + system time.
    cpu: Vec<f64>,
    /// The first frame of each run (ms).
    first: Vec<f64>,
    /// Peak RSS of each run (KiB).
    rss: Vec<u64>,
    /// `# mode ...` as the program reported it (gears).
    mode: Option<String>,
    failure: Option<String>,
}

/// One timed frame: wall and CPU milliseconds.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FrameTime {
    wall: f64,
    cpu: f64,
}

/// `frame N WALL CPU` lines → the frames in order; `# mode ...`.
fn parse_frames(stdout: &str) -> (Vec<FrameTime>, Option<String>) {
    let mut frames = Vec::new();
    let mut mode = None;
    for line in stdout.lines() {
        let mut w = line.split_whitespace();
        match (w.next(), w.next(), w.next(), w.next()) {
            (Some("frame"), Some(_), Some(wall), Some(cpu)) => {
                if let (Ok(wall), Ok(cpu)) = (wall.parse(), cpu.parse()) {
                    frames.push(FrameTime { wall, cpu });
                }
            }
            (Some("#"), Some("mode"), _, _) => mode = Some(line.trim_start_matches("# mode").trim().to_string()),
            _ => {}
        }
    }
    (frames, mode)
}

/// One run of a frame-timed program.
struct TimedRun {
    /// CPU ms of every frame but the first (which warms caches and, for
    /// llvmpipe, compiles shaders).
    cpu: Vec<f64>,
    stdout: String,
}

/// Runs a frame-timed program to its end; a failure says why in a few words.
fn timed_run(cmd: Command, timeout: Duration) -> Result<TimedRun, String> {
    let m = process::run(cmd, timeout).map_err(|e| format!("cannot run: {e}"))?;
    if !m.success() {
        return Err(m.failure());
    }
    let (frames, _) = parse_frames(&m.stdout);
    if frames.is_empty() {
        return Err("printed no frame times".to_string());
    }
    let steady = if frames.len() > 1 { &frames[1..] } else { &frames[..] };
    Ok(TimedRun {
        cpu: steady.iter().map(|f| f.cpu).collect(),
        stdout: m.stdout,
    })
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        s[n / 2]
    } else {
        (s[n / 2 - 1] + s[n / 2]) / 2.0
    }
}

fn min_max(v: &[f64]) -> (f64, f64) {
    v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
        (lo.min(x), hi.max(x))
    })
}

/// ms with a sensible number of digits.
fn ms(x: f64) -> String {
    if !x.is_finite() {
        "–".to_string()
    } else if x >= 100.0 {
        format!("{x:.0}")
    } else if x >= 10.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.2}")
    }
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".to_string());
    let nproc = std::thread::available_parallelism().map_or(0, |n| n.get());
    let mem = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("MemTotal"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
        })
        .map(|kib| format!(", {:.0} GiB RAM", kib as f64 / 1048576.0))
        .unwrap_or_default();
    format!("{cpu}, nproc {nproc}{mem}")
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|t| t.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|| "?".to_string())
}

/// The softgl source tree's commit (with `+changes` when it has uncommitted
/// ones), when it is a git checkout.
fn softgl_version() -> String {
    let git = |args: &[&str]| {
        Command::new("git")
            .arg("-C")
            .arg(CRATE_ROOT)
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    match git(&["rev-parse", "--short", "HEAD"]) {
        Some(commit) => {
            let dirty = git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
            format!("commit {commit}{}", if dirty { "+changes" } else { "" })
        }
        None => format!("version {}", env!("CARGO_PKG_VERSION")),
    }
}

fn mesa_version() -> String {
    Command::new("dpkg-query")
        .args(["-W", "-f", "${Version}", "libosmesa6"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".to_string())
}

fn main() {
    let words: Vec<String> = std::env::args().skip(1).collect();
    match words.first().map(String::as_str) {
        Some("--trade") => trade::main(&words[1..]),
        Some("--toggles") => toggles::main(&words[1..]),
        _ => {}
    }
    let o = parse_args(&words);
    let (libdir, include) = locate();
    check_mesa(&o.impls, o.scenes.iter().any(|s| s.process));
    if cfg!(debug_assertions) {
        eprintln!(
            "softgl-bench: note: this is a debug build, and so is the softgl it measures; use `cargo run --release --bin softgl-bench` for numbers"
        );
    }
    let work = std::env::temp_dir().join(format!("softgl-bench-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", work.display())));

    // build every program once
    let mut exes: BTreeMap<&str, PathBuf> = BTreeMap::new();
    for scene in &o.scenes {
        if exes.contains_key(scene.source) {
            continue;
        }
        let source = Path::new(CRATE_ROOT).join(scene.source);
        let exe = work.join(source.file_stem().unwrap());
        let libs = if scene.process { GLUT_LIBS } else { OSMESA_LIBS };
        if let Err(e) = build(&source, &exe, &libdir, &include, libs) {
            let _ = std::fs::remove_dir_all(&work);
            eprintln!("{e}");
            fail("a benchmark did not compile");
        }
        exes.insert(scene.source, exe);
    }

    let progress = std::io::stderr().is_terminal();
    let load_before = load_average();
    // before the runs: --write may change the tree afterwards
    let version = softgl_version();
    let mut results: BTreeMap<(usize, Impl), Samples> = BTreeMap::new();
    for rep in 0..o.repeat {
        for (si, scene) in o.scenes.iter().enumerate() {
            for &imp in &o.impls {
                if progress {
                    eprint!(
                        "\rsoftgl-bench: run {}/{}: {:<16} on {:<11}",
                        rep + 1,
                        o.repeat,
                        scene.name,
                        imp.name()
                    );
                }
                let samples = results.entry((si, imp)).or_default();
                if samples.failure.is_some() {
                    continue;
                }
                let exe = &exes[scene.source];
                let runs = if scene.process { o.process_runs } else { 1 };
                for _ in 0..runs {
                    let mut cmd = Command::new(exe);
                    imp.configure(&mut cmd, scene.process);
                    if scene.process {
                        cmd.env("SOFTGL_OUTPUT", work.join("sphere.png"))
                            .env("SOFTGL_SIZE", "500x500")
                            .env_remove("SOFTGL_FRAMES")
                            .env_remove("SOFTGL_EVENTS")
                            .current_dir(&work);
                    } else {
                        cmd.args(scene.args);
                        if let Some(f) = o.frames {
                            cmd.arg("-f").arg(f.to_string());
                        }
                    }
                    let m = match process::run(cmd, o.timeout) {
                        Ok(m) => m,
                        Err(e) => {
                            samples.failure = Some(format!("cannot run: {e}"));
                            break;
                        }
                    };
                    if !m.success() {
                        samples.failure = Some(m.failure());
                        break;
                    }
                    samples.rss.push(m.max_rss_kib);
                    if scene.process {
                        if !work.join("sphere.png").is_file() {
                            samples.failure = Some("wrote no PNG".to_string());
                            break;
                        }
                        let _ = std::fs::remove_file(work.join("sphere.png"));
                        samples.steady.push(m.wall.as_secs_f64() * 1e3);
                        samples.cpu.push(m.cpu.as_secs_f64() * 1e3);
                    } else {
                        let (frames, mode) = parse_frames(&m.stdout);
                        if frames.is_empty() {
                            samples.failure = Some("printed no frame times".to_string());
                            break;
                        }
                        samples.first.push(frames[0].wall);
                        // the first frame warms caches (and llvmpipe compiles its shaders)
                        let steady = if frames.len() > 1 { &frames[1..] } else { &frames[..] };
                        samples.steady.extend(steady.iter().map(|f| f.wall));
                        samples.cpu.extend(steady.iter().map(|f| f.cpu));
                        samples.mode = mode;
                    }
                }
            }
        }
    }
    if progress {
        eprintln!();
    }
    let load_after = load_average();
    let _ = std::fs::remove_dir_all(&work);

    let command = std::iter::once("softgl-bench".to_string())
        .chain(words.iter().cloned())
        .collect::<Vec<_>>()
        .join(" ");
    let tables = tables(&o, &results);
    println!("{tables}");
    let failed = results.values().any(|s| s.failure.is_some());
    if let Some(path) = &o.write {
        let mut section = String::new();
        let _ = writeln!(section, "{BEGIN}\n");
        let _ = writeln!(
            section,
            "Command: `cargo run --release --bin softgl-bench --{}`\n",
            command.trim_start_matches("softgl-bench")
        );
        let _ = writeln!(
            section,
            "Machine: {}; softgl {version}; Mesa {} (Debian libosmesa6); load average {load_before} before, {load_after} after{}.\n",
            machine(),
            mesa_version(),
            if cfg!(debug_assertions) {
                "; **debug build**"
            } else {
                ""
            }
        );
        section.push_str(&tables);
        let _ = writeln!(section, "\n{END}");
        write_section(path, BEGIN, END, &section);
        eprintln!("softgl-bench: tables written to {}", path.display());
    }
    std::process::exit(if failed { 1 } else { 0 });
}

/// Puts `section` (which starts with `begin` and ends with `end`) in place
/// of the text between those markers in the file at `path`, or appends it
/// when the file has no such markers.
fn write_section(path: &Path, begin: &str, end: &str, section: &str) {
    let old = std::fs::read_to_string(path).unwrap_or_default();
    let new = match (old.find(begin), old.find(end)) {
        (Some(b), Some(e)) if b < e => format!("{}{}{}", &old[..b], section.trim_end(), &old[e + end.len()..]),
        _ => format!("{old}{}{section}", if old.is_empty() { "" } else { "\n" }),
    };
    std::fs::write(path, new).unwrap_or_else(|e| fail(format!("cannot write {}: {e}", path.display())));
}

/// The Markdown tables: ms per frame (wall and CPU), ratios, first frames,
/// memory.
fn tables(o: &Options, results: &BTreeMap<(usize, Impl), Samples>) -> String {
    let mut s = String::new();
    let header = |s: &mut String| {
        s.push_str("| scene |");
        for imp in &o.impls {
            let _ = write!(s, " {} |", imp.title());
        }
        s.push_str("\n|---|");
        for _ in &o.impls {
            s.push_str("---:|");
        }
        s.push('\n');
    };
    let ok = |si: usize, imp: Impl| results.get(&(si, imp)).filter(|x| x.failure.is_none());

    for scene in &o.scenes {
        let _ = writeln!(s, "- **{}**: {}", scene.name, scene.about);
    }

    // one table of median (min–max) per measure
    let range_table = |s: &mut String, intro: String, values: &dyn Fn(&Samples) -> &Vec<f64>| {
        let _ = writeln!(s, "\n{intro}\n");
        header(s);
        for (si, scene) in o.scenes.iter().enumerate() {
            let _ = write!(s, "| {} |", scene.name);
            for &imp in &o.impls {
                let cell = match results.get(&(si, imp)) {
                    Some(x) if x.failure.is_some() => format!("failed: {}", x.failure.as_deref().unwrap_or("")),
                    Some(x) if !values(x).is_empty() => {
                        let v = values(x);
                        let (lo, hi) = min_max(v);
                        let mode = match x.mode.as_deref() {
                            Some(m) if scene.args.contains(&"-l") => format!(" [{m}]"),
                            _ => String::new(),
                        };
                        format!("{} ({}–{}){mode}", ms(median(v)), ms(lo), ms(hi))
                    }
                    _ => "–".to_string(),
                };
                let _ = write!(s, " {} |", cell.replace('|', "\\|"));
            }
            s.push('\n');
        }
    };
    range_table(
        &mut s,
        format!(
            "**Wall time**, ms per frame: median (min–max) over every frame but the first of each of {} runs; for process_sphere, of each of {} processes from start to exit.",
            o.repeat,
            o.repeat * o.process_runs
        ),
        &|x: &Samples| &x.steady,
    );
    range_table(
        &mut s,
        "**CPU time**, ms per frame, of every thread of the process (CLOCK_PROCESS_CPUTIME_ID; for process_sphere, user + system time from wait4): less disturbed by other work on the machine than wall time; with 2 threads it is the sum of both.".to_string(),
        &|x: &Samples| &x.cpu,
    );

    if o.impls.contains(&Impl::Llvmpipe1) {
        let _ = writeln!(
            s,
            "\n**Ratio to llvmpipe with one thread**: of the median wall time / of the median CPU time (below 1: faster).\n"
        );
        header(&mut s);
        for (si, scene) in o.scenes.iter().enumerate() {
            let _ = write!(s, "| {} |", scene.name);
            let base = ok(si, Impl::Llvmpipe1).map(|b| (median(&b.steady), median(&b.cpu)));
            for &imp in &o.impls {
                let cell = match (ok(si, imp), base) {
                    (Some(x), Some((bw, bc))) if bw > 0.0 && bc > 0.0 => {
                        format!("{:.2}× / {:.2}×", median(&x.steady) / bw, median(&x.cpu) / bc)
                    }
                    _ => "–".to_string(),
                };
                let _ = write!(s, " {cell} |");
            }
            s.push('\n');
        }
    }

    if o.impls.contains(&Impl::Softgl) && o.impls.contains(&Impl::Llvmpipe2) {
        let _ = writeln!(
            s,
            "\n**softgl against llvmpipe with its default threads** (2, one per core), the measures of issue 12: the ratio of the median wall times and of the median CPU times, and of the peak memory (targets: wall at most 0.5×, process_sphere at most 0.15×, memory at most 0.5×); and **thread scaling**, softgl's median wall time with one thread over that with its default threads (above 1: the threads shorten the frame).\n"
        );
        let _ = writeln!(
            s,
            "| scene | wall | CPU | peak memory | thread scaling (1 thread / default) |\n|---|---:|---:|---:|---:|"
        );
        let peak = |x: &Samples| x.rss.iter().max().copied().unwrap_or(0) as f64;
        for (si, scene) in o.scenes.iter().enumerate() {
            let ratio = |a: f64, b: f64| {
                if a > 0.0 && b > 0.0 {
                    format!("{:.2}×", a / b)
                } else {
                    "–".to_string()
                }
            };
            let (mut wall, mut cpu, mut mem, mut scaling) =
                ("–".to_string(), "–".to_string(), "–".to_string(), "–".to_string());
            if let (Some(x), Some(l)) = (ok(si, Impl::Softgl), ok(si, Impl::Llvmpipe2)) {
                wall = ratio(median(&x.steady), median(&l.steady));
                cpu = ratio(median(&x.cpu), median(&l.cpu));
                mem = ratio(peak(x), peak(l));
            }
            if let (Some(x), Some(one)) = (ok(si, Impl::Softgl), ok(si, Impl::Softgl1)) {
                scaling = ratio(median(&one.steady), median(&x.steady));
            }
            let _ = writeln!(s, "| {} | {wall} | {cpu} | {mem} | {scaling} |", scene.name);
        }
    }

    let _ = writeln!(
        s,
        "\n**First frame** of a run, median wall ms (llvmpipe compiles its shaders for the state it meets; caches and pages are cold).\n"
    );
    header(&mut s);
    for (si, scene) in o.scenes.iter().enumerate().filter(|(_, sc)| !sc.process) {
        let _ = write!(s, "| {} |", scene.name);
        for &imp in &o.impls {
            let cell = match ok(si, imp) {
                Some(x) if !x.first.is_empty() => ms(median(&x.first)),
                _ => "–".to_string(),
            };
            let _ = write!(s, " {cell} |");
        }
        s.push('\n');
    }

    let _ = writeln!(
        s,
        "\n**Peak memory** of a run: the largest maximum resident set size, MiB.\n"
    );
    header(&mut s);
    for (si, scene) in o.scenes.iter().enumerate() {
        let _ = write!(s, "| {} |", scene.name);
        for &imp in &o.impls {
            let cell = match ok(si, imp) {
                Some(x) if !x.rss.is_empty() => {
                    format!("{:.1}", *x.rss.iter().max().unwrap_or(&0) as f64 / 1024.0)
                }
                _ => "–".to_string(),
            };
            let _ = write!(s, " {cell} |");
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_lines_and_mode_are_read() {
        let out = "# scene gears 1024x1024\n# renderer softgl\n# mode immediate (glGenLists returned 0)\nframe 1 20.5 19.0\nframe 2 3.25 6.5\nframe 3 1.0\nnoise\n";
        let (frames, mode) = parse_frames(out);
        assert_eq!(
            frames,
            vec![FrameTime { wall: 20.5, cpu: 19.0 }, FrameTime { wall: 3.25, cpu: 6.5 }]
        );
        assert_eq!(mode.as_deref(), Some("immediate (glGenLists returned 0)"));
    }

    #[test]
    fn medians_and_ranges() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        assert!(median(&[]).is_nan());
        assert_eq!(min_max(&[2.0, 5.0, 1.0]), (1.0, 5.0));
        assert_eq!(ms(123.4), "123");
        assert_eq!(ms(12.34), "12.3");
        assert_eq!(ms(1.234), "1.23");
    }
}
