//! Shared helpers for tests that build and run the C programs in `c_tests/`
//! (and other C programs) against softgl or against Mesa.
//!
//! Use from a test file with `mod support;`.
//!
//! * [`Target::Softgl`] compiles with softgl's headers (`include/GL/*.h` of
//!   this crate once they exist, else the system headers) and links with
//!   `-L<libdir> -Wl,-rpath,<libdir>`, where libdir is `target/<profile>/lib`
//!   (the symlinks build.rs makes to `libsoftgl.so`).
//! * [`Target::Mesa`] compiles with the system headers and links the system
//!   `-lOSMesa -lGLU -lm`; programs run with `GALLIUM_DRIVER` set to the
//!   chosen [`Driver`].
//!
//! Builds are cached per (source, target) within one test process.

#![allow(dead_code)]

#[allow(unused_imports)] // not every test binary uses it
pub use softgl_harness::jobs::parallel_map;
use std::collections::HashMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

/// Mesa's Gallium software drivers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Driver {
    Llvmpipe,
    Softpipe,
}

impl Driver {
    pub fn name(self) -> &'static str {
        match self {
            Driver::Llvmpipe => "llvmpipe",
            Driver::Softpipe => "softpipe",
        }
    }
}

/// Which GL a program is built against and run with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    Softgl,
    Mesa(Driver),
}

impl Target {
    pub fn name(self) -> &'static str {
        match self {
            Target::Softgl => "softgl",
            Target::Mesa(d) => d.name(),
        }
    }

    /// The build a target uses: both Mesa drivers share one Mesa build.
    fn build_kind(self) -> &'static str {
        match self {
            Target::Softgl => "softgl",
            Target::Mesa(_) => "mesa",
        }
    }
}

/// The crate's root folder.
pub fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The C test corpus.
pub fn c_tests_dir() -> PathBuf {
    crate_dir().join("c_tests")
}

/// `target/<profile>/`, found from the running test binary
/// (`target/<profile>/deps/<test>-<hash>`).
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary knows its path");
    exe.parent()
        .and_then(Path::parent)
        .expect("test binaries live in target/<profile>/deps")
        .to_path_buf()
}

/// softgl's libdir: `target/<profile>/lib`, holding libGL.so etc., or
/// `$SOFTGL_LIBDIR` when set (to test another build of the libraries, or to
/// check the harness itself by pointing it at a folder of Mesa's).
pub fn softgl_libdir() -> PathBuf {
    match std::env::var_os("SOFTGL_LIBDIR") {
        Some(dir) => PathBuf::from(dir),
        None => profile_dir().join("lib"),
    }
}

/// Where tests put their outputs: `target/<name>/` (created).
pub fn output_dir(name: &str) -> PathBuf {
    let dir = profile_dir()
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(profile_dir)
        .join(name);
    std::fs::create_dir_all(&dir).expect("can create the output folder");
    dir
}

/// softgl's own headers when they exist (include/GL/gl.h), else none (the
/// system headers in /usr/include/GL are used).
pub fn softgl_include_dir() -> Option<PathBuf> {
    let inc = crate_dir().join("include");
    inc.join("GL").join("gl.h").is_file().then_some(inc)
}

const MESA_OSMESA: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";

/// Ok when Mesa's OSMesa and GLU (with headers) are installed, else an
/// explanation with the command that installs them.
pub fn mesa_available() -> Result<(), String> {
    let osmesa_lib = Path::new(MESA_OSMESA).exists() || Path::new("/usr/lib/x86_64-linux-gnu/libOSMesa.so").exists();
    let headers = Path::new("/usr/include/GL/osmesa.h").exists() && Path::new("/usr/include/GL/glu.h").exists();
    if osmesa_lib && headers {
        Ok(())
    } else {
        Err(
            "Mesa's OSMesa is missing: the reference images and state come from Mesa's \
             OSMesa (llvmpipe and softpipe). Install it with \
             `apt-get install libosmesa6-dev libglu1-mesa-dev`."
                .to_string(),
        )
    }
}

/// What running a program produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    pub status: Option<i32>,
    pub stdout: String,
    pub stderr: String,
    pub timed_out: bool,
    /// False when the program could not be built or started.
    pub started: bool,
}

impl RunOutput {
    pub fn success(&self) -> bool {
        !self.timed_out && self.status == Some(0)
    }

    /// A one-line account of a failed run.
    pub fn describe(&self) -> String {
        let how = if !self.started {
            "not run".to_string()
        } else if self.timed_out {
            "timed out".to_string()
        } else {
            match self.status {
                Some(c) => format!("exit status {c}"),
                None => "killed by a signal".to_string(),
            }
        };
        let err = self.stderr.trim();
        if err.is_empty() {
            how
        } else {
            format!("{how}: {}", last_lines(err, 6))
        }
    }
}

fn last_lines(s: &str, n: usize) -> String {
    let lines: Vec<&str> = s.lines().collect();
    lines[lines.len().saturating_sub(n)..].join(" | ")
}

/// Runs `cmd` with a timeout, capturing stdout and stderr.
pub fn run_with_timeout(mut cmd: Command, timeout: Duration) -> std::io::Result<RunOutput> {
    cmd.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut child = cmd.spawn()?;
    let mut out = child.stdout.take().expect("stdout is piped");
    let mut err = child.stderr.take().expect("stderr is piped");
    let out_thread = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = out.read_to_end(&mut v);
        v
    });
    let err_thread = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = err.read_to_end(&mut v);
        v
    });
    let start = Instant::now();
    let mut timed_out = false;
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break status;
        }
        if start.elapsed() > timeout {
            timed_out = true;
            let _ = child.kill();
            break child.wait()?;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let stdout = String::from_utf8_lossy(&out_thread.join().unwrap_or_default()).into_owned();
    let stderr = String::from_utf8_lossy(&err_thread.join().unwrap_or_default()).into_owned();
    Ok(RunOutput {
        status: status.code(),
        stdout,
        stderr,
        timed_out,
        started: true,
    })
}

/// The C compiler: `$CC` or `cc`.
fn compiler() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".to_string())
}

type BuildCache = Mutex<HashMap<(PathBuf, &'static str), Arc<OnceLock<Result<PathBuf, String>>>>>;

fn build_cache() -> &'static BuildCache {
    static CACHE: OnceLock<BuildCache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// Compiles one C file for `target` into `target/c-builds/<kind>/`, once per
/// test process. Returns the executable or the compiler's complaint.
pub fn build(source: &Path, target: Target) -> Result<PathBuf, String> {
    let key = (source.to_path_buf(), target.build_kind());
    // One cell per program: concurrent callers wait for the one build.
    let cell = build_cache().lock().unwrap().entry(key).or_default().clone();
    cell.get_or_init(|| compile(source, target, &[])).clone()
}

/// Builds `source` for `target` with `extra` compiler arguments (more
/// sources, macros, libraries) before softgl's or Mesa's libraries; not cached.
pub fn build_with(source: &Path, target: Target, extra: &[&str]) -> Result<PathBuf, String> {
    compile(source, target, extra)
}

fn compile(source: &Path, target: Target, extra: &[&str]) -> Result<PathBuf, String> {
    let stem = source
        .file_stem()
        .and_then(|s| s.to_str())
        .ok_or_else(|| format!("bad source name {}", source.display()))?;
    let folder = source
        .parent()
        .and_then(Path::file_name)
        .and_then(|s| s.to_str())
        .unwrap_or("c");
    let dir = output_dir("c-builds").join(target.build_kind()).join(folder);
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let exe = dir.join(stem);
    // Build beside the final name and rename, so that a program another
    // process is running is never overwritten in place.
    let tmp = dir.join(format!("{stem}.tmp-{}", std::process::id()));
    let mut cmd = Command::new(compiler());
    cmd.arg("-O1").arg("-w").arg("-o").arg(&tmp).arg(source).args(extra);
    match target {
        Target::Softgl => {
            if let Some(inc) = softgl_include_dir() {
                cmd.arg(format!("-I{}", inc.display()));
            }
            let lib = softgl_libdir();
            if !lib.join("libGL.so").exists() {
                return Err(format!(
                    "softgl's libdir {} has no libGL.so: run `cargo build` first (`cargo test` does not build the cdylib)",
                    lib.display()
                ));
            }
            cmd.arg(format!("-L{}", lib.display()))
                .arg(format!("-Wl,-rpath,{}", lib.display()))
                .args(["-lOSMesa", "-lGLU", "-lGL", "-lm"]);
        }
        Target::Mesa(_) => {
            mesa_available()?;
            cmd.args(["-lOSMesa", "-lGLU", "-lm"]);
        }
    }
    let out = run_with_timeout(cmd, Duration::from_secs(120))
        .map_err(|e| format!("cannot run the C compiler {}: {e}", compiler()))?;
    if out.success() {
        std::fs::rename(&tmp, &exe).map_err(|e| format!("cannot move {}: {e}", tmp.display()))?;
        Ok(exe)
    } else {
        let _ = std::fs::remove_file(&tmp);
        Err(format!(
            "compiling {} for {} failed ({}):\n{}",
            source.display(),
            target.name(),
            if out.timed_out { "timed out" } else { "errors" },
            out.stderr.trim()
        ))
    }
}

/// Runs a built program for `target` with `args`.
pub fn run(exe: &Path, target: Target, args: &[&Path], timeout: Duration) -> RunOutput {
    let mut cmd = Command::new(exe);
    cmd.args(args);
    // Keep the reference independent of the caller's environment.
    cmd.env_remove("LD_PRELOAD").env_remove("LIBGL_ALWAYS_SOFTWARE");
    match target {
        Target::Mesa(d) => {
            cmd.env("GALLIUM_DRIVER", d.name());
        }
        Target::Softgl => {
            // The default rendering options, whatever the caller's are.
            cmd.env_remove("GALLIUM_DRIVER")
                .env_remove("SOFTGL_QUALITY")
                .env_remove("SOFTGL_SHADING")
                .env_remove("SOFTGL_SPECULAR");
        }
    }
    run_with_timeout(cmd, timeout).unwrap_or_else(|e| RunOutput {
        status: None,
        stdout: String::new(),
        stderr: format!("cannot start {}: {e}", exe.display()),
        timed_out: false,
        started: false,
    })
}

/// Builds `source` for `target` and runs it with `args`; a build failure
/// becomes a failed run whose stderr holds the compiler output.
pub fn build_and_run(source: &Path, target: Target, args: &[&Path]) -> RunOutput {
    match build(source, target) {
        Ok(exe) => run(&exe, target, args, Duration::from_secs(60)),
        Err(e) => RunOutput {
            status: None,
            stdout: String::new(),
            stderr: e,
            timed_out: false,
            started: false,
        },
    }
}

/// The `.c` files of a folder of the corpus, sorted by name.
pub fn c_programs(folder: &str) -> Vec<PathBuf> {
    let dir = c_tests_dir().join(folder);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    v.sort();
    v
}

/// A program's name: its file stem.
pub fn program_name(path: &Path) -> String {
    path.file_stem().and_then(|s| s.to_str()).unwrap_or("?").to_string()
}

/// The output of a GLU trace program (`c_tests/<path>`) built for `target`:
/// the tessellator's and NURBS' callback traces compared with SGI's GLU.
pub fn glu_trace(path: &str, target: Target) -> String {
    let source = c_tests_dir().join(path);
    let run = build_and_run(&source, target, &[]);
    assert!(run.success(), "{} run failed: {}", target.name(), run.describe());
    run.stdout
}

/// The first line where two traces differ, with the case it belongs to (the
/// last line before it that is not indented).
pub fn first_trace_difference(expected: &str, actual: &str) -> Option<String> {
    let (mut e, mut a) = (expected.lines(), actual.lines());
    let mut title = "";
    for n in 1.. {
        match (e.next(), a.next()) {
            (None, None) => return None,
            (x, y) if x == y => {
                if let Some(l) = x.filter(|l| !l.starts_with(' ')) {
                    title = l;
                }
            }
            (x, y) => {
                return Some(format!(
                    "line {n} (in \"{title}\"): SGI GLU prints {:?}, softgl {:?}",
                    x.unwrap_or("<end>"),
                    y.unwrap_or("<end>")
                ));
            }
        }
    }
    unreachable!()
}
