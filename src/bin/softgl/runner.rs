//! Builds a program against softgl and runs it on a chosen GL, collecting
//! the PNG frames it writes. Every subcommand that renders goes through here.
//!
//! The program writes into a private folder (SOFTGL_OUTPUT points there), so
//! that "no PNG was written" is never hidden by a stale file from an earlier
//! run; afterwards the PNGs are moved to where the user asked.

use std::ffi::OsString;
use std::fs::File;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use crate::compiler::{self, BuildRequest, Language};
use crate::error::{Failure, Result};
use crate::locate::Install;
use crate::tempdir::TempDir;

/// Mesa's libraries that `--gl mesa` preloads, and the Debian packages
/// that provide them.
pub const MESA_OSMESA: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
pub const MESA_GLU: &str = "/usr/lib/x86_64-linux-gnu/libGLU.so.1";
pub const MESA_OSMESA_PACKAGE: &str = "libosmesa6";
pub const MESA_GLU_PACKAGE: &str = "libglu1-mesa";

/// The GL a program's gl* and glu* calls go to. GLUT is always softgl's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gl {
    Softgl,
    /// Mesa's OSMesa + GLU, with the given gallium driver.
    Mesa(MesaDriver),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MesaDriver {
    Llvmpipe,
    Softpipe,
}

impl Gl {
    pub fn parse(name: &str) -> Option<Gl> {
        match name {
            "softgl" => Some(Gl::Softgl),
            "mesa" | "mesa-llvmpipe" => Some(Gl::Mesa(MesaDriver::Llvmpipe)),
            "mesa-softpipe" => Some(Gl::Mesa(MesaDriver::Softpipe)),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Gl::Softgl => "softgl",
            Gl::Mesa(MesaDriver::Llvmpipe) => "mesa",
            Gl::Mesa(MesaDriver::Softpipe) => "mesa-softpipe",
        }
    }

    /// Fails with the package to install when Mesa's libraries are missing.
    pub fn check_available(self) -> Result<()> {
        if let Gl::Mesa(_) = self {
            for (lib, package) in [(MESA_OSMESA, MESA_OSMESA_PACKAGE), (MESA_GLU, MESA_GLU_PACKAGE)] {
                if !Path::new(lib).exists() {
                    return Err(Failure::setup(format!(
                        "--gl {} needs Mesa's {lib}, which is missing: install the Debian package {package} (apt-get install {package})",
                        self.name()
                    )));
                }
            }
        }
        Ok(())
    }
}

/// softgl's rendering options, chosen per run by environment variables that
/// softgl reads when a context is created. Unset ones keep softgl's default
/// (`conformant`, `gouraud`, `blinn`: OpenGL's behaviour, as Mesa draws it).
/// Only softgl reads them: they change nothing when Mesa draws.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Modes {
    /// SOFTGL_QUALITY: fast, conformant or exact.
    pub quality: Option<&'static str>,
    /// SOFTGL_SHADING: gouraud (per vertex) or phong (per fragment).
    pub shading: Option<&'static str>,
    /// SOFTGL_SPECULAR: blinn (OpenGL's (n·h)^s) or phong ((v·r)^s).
    pub specular: Option<&'static str>,
}

/// One of the mode options: its flag, its variable and the values it takes
/// (the default first).
pub struct ModeOption {
    pub flag: &'static str,
    pub variable: &'static str,
    pub values: &'static [&'static str],
}

pub const QUALITY: ModeOption = ModeOption {
    flag: "--quality",
    variable: "SOFTGL_QUALITY",
    values: &["conformant", "fast", "exact"],
};
pub const SHADING: ModeOption = ModeOption {
    flag: "--shading",
    variable: "SOFTGL_SHADING",
    values: &["gouraud", "phong"],
};
pub const SPECULAR: ModeOption = ModeOption {
    flag: "--specular",
    variable: "SOFTGL_SPECULAR",
    values: &["blinn", "phong"],
};

impl ModeOption {
    /// The value as given, when it is one of the option's values.
    pub fn parse(&self, value: &str) -> Result<&'static str> {
        self.values.iter().copied().find(|v| *v == value).ok_or_else(|| {
            Failure::usage(format!(
                "bad {} `{value}`: use {}",
                self.flag,
                match self.values {
                    [a, b] => format!("{a} or {b}"),
                    [a, b, c] => format!("{a}, {b} or {c}"),
                    other => other.join(", "),
                }
            ))
        })
    }
}

impl Modes {
    /// Takes `--quality`, `--shading` or `--specular` off `args`;
    /// `Ok(false)` when `name` is none of them.
    pub fn take(&mut self, name: &str, args: &mut crate::args::Args) -> Result<bool> {
        let (option, slot) = match name {
            "--quality" => (&QUALITY, &mut self.quality),
            "--shading" => (&SHADING, &mut self.shading),
            "--specular" => (&SPECULAR, &mut self.specular),
            _ => return Ok(false),
        };
        *slot = Some(option.parse(&args.value(name)?)?);
        Ok(true)
    }

    /// The variables to set, for the options given.
    pub fn variables(&self) -> Vec<(&'static str, &'static str)> {
        [
            (&QUALITY, self.quality),
            (&SHADING, self.shading),
            (&SPECULAR, self.specular),
        ]
        .into_iter()
        .filter_map(|(o, v)| Some((o.variable, v?)))
        .collect()
    }

    /// `quality exact, shading phong`, or None when no option is given.
    pub fn describe(&self) -> Option<String> {
        let words: Vec<String> = [
            ("quality", self.quality),
            ("shading", self.shading),
            ("specular", self.specular),
        ]
        .into_iter()
        .filter_map(|(k, v)| Some(format!("{k} {}", v?)))
        .collect();
        (!words.is_empty()).then(|| words.join(", "))
    }

    /// Fails when options are given for a run that Mesa draws.
    pub fn check_for(&self, gl: Gl) -> Result<()> {
        match (gl, self.describe()) {
            (Gl::Mesa(_), Some(given)) => Err(Failure::usage(format!(
                "{given}: these choose how softgl draws, and with --gl {} Mesa draws; drop them, or compare both with softgl diff",
                gl.name()
            ))),
            _ => Ok(()),
        }
    }
}

/// A program ready to run: a binary built in a private folder, or one the
/// user already had.
pub struct Program {
    pub exe: PathBuf,
    /// The name PNGs are called after by default (`<stem>.png`).
    pub stem: String,
    /// Holds the build folder alive while the program is used (none for a
    /// program the user built).
    _build_dir: Option<TempDir>,
}

impl Program {
    /// Checks which GL libraries a program the user built loads: an error
    /// when it loads the system's even with softgl first on LD_LIBRARY_PATH
    /// (it could not run on softgl), a note when it would load them on its
    /// own although it asks for a run path (it was meant for a softgl that is
    /// not there). Programs softgl built are linked to softgl and skipped.
    fn check_loaded_libraries(&self, install: &Install, gl: Gl) -> Result<()> {
        if self._build_dir.is_some() || gl != Gl::Softgl {
            return Ok(());
        }
        let ours = prepend_path(install.libdir.as_os_str(), "LD_LIBRARY_PATH");
        let Some(with_softgl) = crate::loader::gl_libraries(&self.exe, Some(&ours)) else {
            return Ok(());
        };
        let foreign = crate::loader::not_softgl(&with_softgl, &install.libdir);
        if !foreign.is_empty() {
            return Err(Failure::setup(format!(
                "{} loads the system's {} even with softgl's libraries first on LD_LIBRARY_PATH (it was linked with a DT_RPATH or a full path to them), so it cannot run on softgl: link it with `softgl cc` (or -L<softgl libdir> -Wl,-rpath,<softgl libdir>, as the README shows)",
                self.stem,
                crate::loader::describe(&foreign)
            )));
        }
        let alone = crate::loader::gl_libraries(&self.exe, None).unwrap_or_default();
        let foreign = crate::loader::not_softgl(&alone, &install.libdir);
        if !foreign.is_empty() && has_run_path(&self.exe) {
            eprintln!(
                "softgl: note: run on its own, {} loads the system's {}, not softgl: its run path does not lead to softgl, so it would need a display (\"failed to open display\"). This run puts softgl first; to run it alone, build it with `softgl cc` or the README's absolute-path cc line",
                self.stem,
                crate::loader::describe(&foreign)
            );
        }
        Ok(())
    }
}

/// Whether the executable asks for a run path (DT_RUNPATH or DT_RPATH):
/// then it was linked for libraries in a particular folder.
fn has_run_path(exe: &Path) -> bool {
    Command::new("readelf")
        .arg("-d")
        .arg(exe)
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .output()
        .is_ok_and(|out| {
            let text = String::from_utf8_lossy(&out.stdout);
            text.contains("(RUNPATH)") || text.contains("(RPATH)")
        })
}

impl Program {
    /// An existing executable, run as it is.
    pub fn existing(path: &Path) -> Result<Program> {
        if !compiler::is_executable(path) {
            let why = if path.exists() {
                "is not an executable file"
            } else {
                "does not exist"
            };
            return Err(Failure::usage(format!(
                "{} {why}; give C sources (.c) or a program built with `softgl cc`",
                path.display()
            )));
        }
        // an absolute path, so that Command never searches PATH for it
        let exe = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        let stem = file_stem(path);
        Ok(Program {
            exe,
            stem,
            _build_dir: None,
        })
    }

    /// Compiles `sources` (C or C++) against softgl into a private folder.
    pub fn build(install: &Install, sources: &[PathBuf], options: &BuildOptions) -> Result<Program> {
        for s in sources {
            if !s.is_file() {
                return Err(Failure::usage(format!("no such source file: {}", s.display())));
            }
        }
        let stem = file_stem(&sources[0]);
        let mut dir = TempDir::new("build")
            .map_err(|e| Failure::setup(format!("cannot create a temporary folder: {e}; check TMPDIR")))?;
        let exe = dir.path().join(&stem);
        let built = compiler::build(
            install,
            &BuildRequest {
                sources,
                output: &exe,
                extra: &options.cflags,
                verbose: options.verbose,
            },
        )?;
        if let (Some(std), true) = (built.fallback_std, options.notes) {
            eprintln!("softgl: note: compiled with {std} (the compiler's default standard failed)");
        }
        if options.keep {
            dir.keep();
            eprintln!("softgl: note: keeping the build folder {}", dir.path().display());
        }
        Ok(Program {
            exe,
            stem,
            _build_dir: Some(dir),
        })
    }
}

#[derive(Clone, Debug, Default)]
pub struct BuildOptions {
    pub cflags: Vec<String>,
    pub keep: bool,
    pub verbose: bool,
    /// Print notes (e.g. the -std fallback) on stderr.
    pub notes: bool,
}

/// What to render, mapped onto the SOFTGL_* variables of the GLUT layer.
#[derive(Clone, Debug)]
pub struct RunOptions {
    pub gl: Gl,
    /// Where the PNG goes (`%d`/`%0Nd` and the `-NNNN` rule as SOFTGL_OUTPUT).
    pub output: PathBuf,
    pub frames: Option<String>,
    pub size: Option<String>,
    pub events: Option<String>,
    pub alpha: bool,
    pub timeout: Duration,
    pub args: Vec<OsString>,
    /// Send the program's stdout/stderr to a log (shown when it fails)
    /// instead of the terminal.
    pub capture_output: bool,
    /// Also asks GLUT for its details (SOFTGL_VERBOSE=1).
    pub verbose: bool,
    /// softgl's quality, shading and specular modes (set only when softgl
    /// draws).
    pub modes: Modes,
    /// The misuse report at exit (SOFTGL_DEBUG=1).
    pub check: bool,
    /// The folder the program runs in (default: the current one).
    pub cwd: Option<PathBuf>,
    /// SOFTGL_SHEET: a PNG contact sheet of the frames, written there.
    pub sheet: Option<PathBuf>,
    /// SOFTGL_ANIMATION: a .gif or .apng of every frame, written there
    /// beside the PNG frames.
    pub animation: Option<PathBuf>,
    /// Give the program the path of its image as its first argument (an
    /// OSMesa program that writes its own picture) instead of relying on
    /// GLUT's SOFTGL_OUTPUT alone.
    pub output_arg: bool,
}

pub const DEFAULT_TIMEOUT: Duration = Duration::from_secs(60);

impl RunOptions {
    pub fn new(output: PathBuf) -> RunOptions {
        RunOptions {
            gl: Gl::Softgl,
            output,
            frames: None,
            size: None,
            events: None,
            alpha: false,
            timeout: DEFAULT_TIMEOUT,
            args: Vec::new(),
            capture_output: false,
            verbose: false,
            modes: Modes::default(),
            check: false,
            cwd: None,
            sheet: None,
            animation: None,
            output_arg: false,
        }
    }
}

/// A run that drew: the PNGs it wrote, in name order, at their final place.
#[derive(Debug)]
pub struct Outcome {
    pub pngs: Vec<PathBuf>,
    /// What the program used that softgl does not implement (functions,
    /// enums, features), in the order first used.
    pub unimplemented: Vec<String>,
}

/// Where softgl's GLUT writes why it stopped the program with status 2 (a
/// malformed SOFTGL_* setting or event script).
const USAGE_ERROR_FILE: &str = "SOFTGL_USAGE_ERROR_FILE";

/// Parses the event script (`@FILE`: the file, from `cwd`) with GLUT's own
/// parser, so that a malformed one is a usage error before anything runs.
/// A file that cannot be read here is left to GLUT, which says why.
fn check_events(events: &str, cwd: Option<&Path>) -> Result<()> {
    let text = match events.trim().strip_prefix('@') {
        Some(file) => {
            let path = cwd.map_or_else(|| PathBuf::from(file), |d| d.join(file));
            match std::fs::read_to_string(&path) {
                Ok(text) => text,
                Err(_) => return Ok(()),
            }
        }
        None => events.to_string(),
    };
    softgl::glut::script::parse(&text)
        .map(|_| ())
        .map_err(|e| Failure::usage(format!("bad event script (--events): {e}")))
}

/// The variable through which softgl names the unimplemented features a
/// program used (see `gl::diagnostics`).
const UNIMPLEMENTED_FILE: &str = "SOFTGL_UNIMPLEMENTED_FILE";

/// One unimplemented feature as a reader should take it: an enum is not
/// called, a function is.
pub fn describe_unimplemented(name: &str) -> String {
    if name.starts_with("GL_") {
        format!("{name} (an enum)")
    } else if name.starts_with("gl") || name.starts_with("OSMesa") {
        format!("{name} (a function)")
    } else {
        name.to_string()
    }
}

/// `A (a function), B (an enum)`.
pub fn unimplemented_list(names: &[String]) -> String {
    names
        .iter()
        .map(|n| describe_unimplemented(n))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The note (without --strict) or the failure (with it) for a run that
/// used what softgl does not implement; `None` when it used nothing such.
pub fn unimplemented_verdict(
    name: &str,
    names: &[String],
    strict: bool,
) -> Option<std::result::Result<String, Failure>> {
    if names.is_empty() {
        return None;
    }
    let count = match names.len() {
        1 => "1 thing".to_string(),
        n => format!("{n} things"),
    };
    let list = unimplemented_list(names);
    Some(if strict {
        Err(Failure::new(
            crate::error::exit::UNIMPLEMENTED,
            format!(
                "{name} uses {count} softgl does not implement yet: {list}; the picture is not what a full OpenGL draws (--strict)"
            ),
        ))
    } else {
        Ok(format!(
            "{name} uses {count} softgl does not implement yet: {list}; softgl ignored them, so the picture may differ from a full OpenGL's (--strict makes this an error)"
        ))
    })
}

/// Runs `program` on `options.gl` and returns the PNGs it wrote, or a
/// failure saying why there are none (crash, exit status, timeout, no frame).
pub fn run(install: &Install, program: &Program, options: &RunOptions) -> Result<Outcome> {
    options.gl.check_available()?;
    if let Some(events) = &options.events {
        check_events(events, options.cwd.as_deref())?;
    }
    program.check_loaded_libraries(install, options.gl)?;
    let work = TempDir::new("run")
        .map_err(|e| Failure::setup(format!("cannot create a temporary folder: {e}; check TMPDIR")))?;
    let frames_dir = work.path().join("frames");
    std::fs::create_dir(&frames_dir)
        .map_err(|e| Failure::setup(format!("cannot create {}: {e}", frames_dir.display())))?;
    let file_name = options
        .output
        .file_name()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(format!("{}.png", program.stem)));

    let mut cmd = Command::new(&program.exe);
    crate::depth::mark_child(&mut cmd);
    if options.output_arg {
        cmd.arg(frames_dir.join(&file_name));
    }
    cmd.args(&options.args);
    if let Some(dir) = &options.cwd {
        cmd.current_dir(dir);
    }
    let env = environment(install, options.gl, &frames_dir.join(&file_name), options);
    cmd.envs(env.iter().map(|(k, v)| (k, v)));
    let unimplemented_path = work.path().join("unimplemented.txt");
    cmd.env(UNIMPLEMENTED_FILE, &unimplemented_path);
    let usage_error_path = work.path().join("usage-error.txt");
    cmd.env(USAGE_ERROR_FILE, &usage_error_path);
    let log_path = work.path().join("output.log");
    if options.capture_output {
        let log = File::create(&log_path)
            .map_err(|e| Failure::setup(format!("cannot create {}: {e}", log_path.display())))?;
        let log2 = log
            .try_clone()
            .map_err(|e| Failure::setup(format!("cannot open the log twice: {e}")))?;
        cmd.stdin(Stdio::null()).stdout(log).stderr(log2);
    }
    if options.verbose {
        for (k, v) in &env {
            eprintln!("softgl: {}={}", k, v.to_string_lossy());
        }
        eprintln!("softgl: {}", compiler::show_command(&cmd));
    }

    let name = program.stem.as_str();
    let mut child = cmd
        .spawn()
        .map_err(|e| Failure::program(format!("cannot start {}: {e}", program.exe.display())))?;
    let status = wait_with_timeout(&mut child, options.timeout)
        .map_err(|e| Failure::program(format!("lost track of {name}: {e}")))?;

    let log = || -> String {
        if options.capture_output {
            last_lines(&std::fs::read_to_string(&log_path).unwrap_or_default(), 20)
        } else {
            String::new()
        }
    };
    // frames written before a crash or a timeout are kept too
    let pngs = collect_pngs(&frames_dir, &options.output)?;
    let Some(status) = status else {
        return Err(with_log(
            Failure::program(format!(
                "{name} did not finish within {} s and was killed{}; it may loop forever (for one, in a display callback that never returns while scripted events are left) or wait for input: check its event script, or allow more with --timeout SECS",
                options.timeout.as_secs_f64(),
                wrote(pngs.len())
            )),
            log(),
        ));
    };
    // GLUT stopped the program over a bad setting or event script: a usage
    // error of ours, with GLUT's message as the last line
    if status.code() == Some(crate::error::exit::USAGE)
        && let Ok(message) = std::fs::read_to_string(&usage_error_path)
        && !message.trim().is_empty()
    {
        return Err(with_log(Failure::usage(message.trim().to_string()), log()));
    }
    if let Some(failure) = status_failure(name, status, pngs.len()) {
        return Err(with_log(failure, log()));
    }
    if pngs.is_empty() {
        let why = if options.output_arg {
            format!(
                "{name} exited normally but wrote no image: it must write its picture (PAM, PPM or PNG) to the path given as its first argument"
            )
        } else {
            format!(
                "{name} exited normally but wrote no PNG: it never drew a frame; check that it reaches glutMainLoop and that its display callback draws and flushes or swaps"
            )
        };
        return Err(with_log(Failure::program(why), log()));
    }
    let mut unimplemented: Vec<String> = Vec::new();
    for line in std::fs::read_to_string(&unimplemented_path).unwrap_or_default().lines() {
        if !line.is_empty() && !unimplemented.iter().any(|n| n == line) {
            unimplemented.push(line.to_string());
        }
    }
    Ok(Outcome { pngs, unimplemented })
}

/// The variables of the shared contract, the library path, and for Mesa the
/// preload of OSMesa + GLU and the gallium driver.
pub fn environment(install: &Install, gl: Gl, output: &Path, options: &RunOptions) -> Vec<(String, OsString)> {
    let mut env = vec![
        (
            "LD_LIBRARY_PATH".to_string(),
            prepend_path(install.libdir.as_os_str(), "LD_LIBRARY_PATH"),
        ),
        ("SOFTGL_OUTPUT".to_string(), output.as_os_str().to_owned()),
    ];
    let mut set = |k: &str, v: &Option<String>| {
        if let Some(v) = v {
            env.push((k.to_string(), OsString::from(v)));
        }
    };
    set("SOFTGL_FRAMES", &options.frames);
    set("SOFTGL_EVENTS", &options.events);
    set("SOFTGL_SIZE", &options.size);
    if options.alpha {
        env.push(("SOFTGL_ALPHA".to_string(), OsString::from("1")));
    }
    if options.verbose {
        env.push(("SOFTGL_VERBOSE".to_string(), OsString::from("1")));
    }
    if gl == Gl::Softgl {
        for (k, v) in options.modes.variables() {
            env.push((k.to_string(), OsString::from(v)));
        }
    }
    if options.check {
        env.push(("SOFTGL_DEBUG".to_string(), OsString::from("1")));
    }
    if let Some(sheet) = &options.sheet {
        env.push(("SOFTGL_SHEET".to_string(), sheet.as_os_str().to_owned()));
    }
    if let Some(animation) = &options.animation {
        env.push(("SOFTGL_ANIMATION".to_string(), animation.as_os_str().to_owned()));
    }
    if let Gl::Mesa(driver) = gl {
        let preload = format!("{MESA_OSMESA}:{MESA_GLU}");
        env.push(("LD_PRELOAD".to_string(), prepend_path(preload.as_ref(), "LD_PRELOAD")));
        let driver = match driver {
            MesaDriver::Llvmpipe => "llvmpipe",
            MesaDriver::Softpipe => "softpipe",
        };
        env.push(("GALLIUM_DRIVER".to_string(), OsString::from(driver)));
    }
    env
}

/// `first:$VAR`, or just `first` when VAR is unset or empty.
fn prepend_path(first: &std::ffi::OsStr, var: &str) -> OsString {
    let mut value = first.to_owned();
    if let Some(old) = std::env::var_os(var).filter(|v| !v.is_empty()) {
        value.push(":");
        value.push(old);
    }
    value
}

/// Polls the child until it ends or the time is up; on timeout it is
/// killed (by its own pid) and `None` returned.
fn wait_with_timeout(child: &mut std::process::Child, timeout: Duration) -> std::io::Result<Option<ExitStatus>> {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(Some(status));
        }
        if start.elapsed() >= timeout {
            let _ = child.kill();
            let _ = child.wait();
            return Ok(None);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The failure an exit status means, if any.
fn status_failure(name: &str, status: ExitStatus, pngs: usize) -> Option<Failure> {
    let wrote = wrote(pngs);
    if let Some(signal) = status.signal() {
        let core = if status.core_dumped() { ", core dumped" } else { "" };
        return Some(Failure::program(format!(
            "{name} crashed: killed by signal {signal} ({}{core}){wrote}; run it again with --keep and debug the kept binary (e.g. gdb)",
            signal_name(signal)
        )));
    }
    match status.code() {
        Some(0) | None => None,
        Some(127) => Some(Failure::program(format!(
            "{name} exited with status 127{wrote}: the loader could not find a library or symbol (see its message); a GL, GLU or GLUT function softgl does not provide yet?"
        ))),
        Some(code) => Some(Failure::program(format!(
            "{name} exited with status {code}{wrote}; see its output for why"
        ))),
    }
}

/// " (after writing N PNGs)", or nothing when none were written.
fn wrote(pngs: usize) -> String {
    match pngs {
        0 => String::new(),
        1 => " (after writing 1 PNG)".to_string(),
        n => format!(" (after writing {n} PNGs)"),
    }
}

/// Name and meaning of the signals a program dies of.
pub fn signal_name(signal: i32) -> String {
    let (name, what) = match signal {
        1 => ("SIGHUP", "hangup"),
        2 => ("SIGINT", "interrupted"),
        3 => ("SIGQUIT", "quit"),
        4 => ("SIGILL", "illegal instruction"),
        5 => ("SIGTRAP", "trace trap"),
        6 => ("SIGABRT", "aborted"),
        7 => ("SIGBUS", "bus error"),
        8 => ("SIGFPE", "arithmetic exception"),
        9 => ("SIGKILL", "killed"),
        11 => ("SIGSEGV", "segmentation fault"),
        13 => ("SIGPIPE", "broken pipe"),
        14 => ("SIGALRM", "alarm clock"),
        15 => ("SIGTERM", "terminated"),
        24 => ("SIGXCPU", "CPU time limit exceeded"),
        25 => ("SIGXFSZ", "file size limit exceeded"),
        31 => ("SIGSYS", "bad system call"),
        _ => return format!("signal {signal}"),
    };
    format!("{name}, {what}")
}

fn with_log(failure: Failure, log: String) -> Failure {
    if log.trim().is_empty() {
        failure
    } else {
        failure.with_detail(log)
    }
}

fn last_lines(text: &str, n: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines.len().saturating_sub(n);
    let mut out = String::new();
    for line in &lines[start..] {
        out.push_str("  | ");
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// Moves every PNG the program wrote into the folder of `output`.
fn collect_pngs(frames_dir: &Path, output: &Path) -> Result<Vec<PathBuf>> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(frames_dir)
        .map_err(|e| Failure::setup(format!("cannot read {}: {e}", frames_dir.display())))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.metadata().map(|m| m.len() > 0).unwrap_or(false))
        .collect();
    names.sort();
    if names.is_empty() {
        return Ok(names);
    }
    // an -o without folder means the current one; the listing then shows
    // plain file names, as the user wrote them
    let dest_dir = output.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = dest_dir {
        std::fs::create_dir_all(dir)
            .map_err(|e| Failure::setup(format!("cannot create the output folder {}: {e}", dir.display())))?;
    }
    let mut moved = Vec::new();
    for from in names {
        let name = from.file_name().expect("read_dir entries have names");
        let to = dest_dir.map_or_else(|| PathBuf::from(name), |d| d.join(name));
        move_file(&from, &to).map_err(|e| Failure::setup(format!("cannot write {}: {e}", to.display())))?;
        moved.push(to);
    }
    Ok(moved)
}

/// rename, or copy + remove across file systems.
fn move_file(from: &Path, to: &Path) -> std::io::Result<()> {
    if std::fs::rename(from, to).is_ok() {
        return Ok(());
    }
    std::fs::copy(from, to)?;
    std::fs::remove_file(from)
}

/// The file name without folders and extension.
pub fn file_stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "program".to_string())
}

/// True when every path names a source file the compiler understands.
pub fn are_sources(paths: &[PathBuf]) -> bool {
    paths.iter().all(|p| Language::of(p).is_some() || is_object(p))
}

/// Objects and archives may go to the compiler along with the sources.
pub fn is_object(path: &Path) -> bool {
    matches!(path.extension().and_then(|e| e.to_str()), Some("o" | "a" | "so"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gl_names_round_trip() {
        for name in ["softgl", "mesa", "mesa-softpipe"] {
            assert_eq!(Gl::parse(name).map(Gl::name), Some(name));
        }
        assert_eq!(Gl::parse("mesa-llvmpipe"), Some(Gl::Mesa(MesaDriver::Llvmpipe)));
        assert_eq!(Gl::parse("opengl"), None);
    }

    #[test]
    fn signals_have_names() {
        assert_eq!(signal_name(11), "SIGSEGV, segmentation fault");
        assert_eq!(signal_name(6), "SIGABRT, aborted");
        assert_eq!(signal_name(77), "signal 77");
    }

    #[test]
    fn mesa_environment_preloads_osmesa_first() {
        let install = Install {
            libdir: PathBuf::from("/x/lib"),
            include: None,
        };
        let mut options = RunOptions::new(PathBuf::from("o.png"));
        options.frames = Some("all".into());
        let gl = Gl::Mesa(MesaDriver::Softpipe);
        let env = environment(&install, gl, Path::new("/t/o.png"), &options);
        let get = |k: &str| {
            env.iter()
                .find(|(n, _)| n == k)
                .map(|(_, v)| v.to_string_lossy().into_owned())
        };
        assert!(
            get("LD_PRELOAD")
                .unwrap()
                .starts_with(&format!("{MESA_OSMESA}:{MESA_GLU}"))
        );
        assert_eq!(get("GALLIUM_DRIVER").as_deref(), Some("softpipe"));
        assert_eq!(get("SOFTGL_OUTPUT").as_deref(), Some("/t/o.png"));
        assert_eq!(get("SOFTGL_FRAMES").as_deref(), Some("all"));
        assert_eq!(get("SOFTGL_EVENTS"), None);
        assert!(get("LD_LIBRARY_PATH").unwrap().starts_with("/x/lib"));
        let env = environment(&install, Gl::Softgl, Path::new("/t/o.png"), &options);
        assert!(!env.iter().any(|(k, _)| k == "LD_PRELOAD" || k == "GALLIUM_DRIVER"));
    }

    #[test]
    fn modes_are_set_for_softgl_only() {
        let install = Install {
            libdir: PathBuf::from("/x/lib"),
            include: None,
        };
        let mut options = RunOptions::new(PathBuf::from("o.png"));
        options.modes = Modes {
            quality: Some("exact"),
            shading: None,
            specular: Some("phong"),
        };
        let names = |gl| {
            environment(&install, gl, Path::new("/t/o.png"), &options)
                .into_iter()
                .filter(|(k, _)| k.starts_with("SOFTGL_") && k != "SOFTGL_OUTPUT")
                .map(|(k, v)| format!("{k}={}", v.to_string_lossy()))
                .collect::<Vec<_>>()
        };
        assert_eq!(names(Gl::Softgl), vec!["SOFTGL_QUALITY=exact", "SOFTGL_SPECULAR=phong"]);
        assert!(names(Gl::Mesa(MesaDriver::Llvmpipe)).is_empty());
        assert_eq!(
            options.modes.describe().as_deref(),
            Some("quality exact, specular phong")
        );
        assert!(options.modes.check_for(Gl::Softgl).is_ok());
        assert_eq!(
            options
                .modes
                .check_for(Gl::Mesa(MesaDriver::Softpipe))
                .unwrap_err()
                .status,
            crate::error::exit::USAGE
        );
        assert!(Modes::default().check_for(Gl::Mesa(MesaDriver::Softpipe)).is_ok());
    }

    #[test]
    fn mode_values_are_checked() {
        assert_eq!(QUALITY.parse("fast").unwrap(), "fast");
        assert_eq!(SHADING.parse("phong").unwrap(), "phong");
        let e = QUALITY.parse("best").unwrap_err();
        assert_eq!(e.message, "bad --quality `best`: use conformant, fast or exact");
        assert_eq!(
            SPECULAR.parse("Blinn").unwrap_err().message,
            "bad --specular `Blinn`: use blinn or phong"
        );
    }
}
