//! `softgl grade`: build and run a class's submissions on softgl, each
//! contained (`sandbox`), compare their frames with the reference
//! solution's, and write results.json, results.csv and an HTML report
//! (`results`, `report_html`). Shards of one grading are combined with
//! `--merge`.

pub mod report_html;
pub mod results;
pub mod sandbox;

use std::ffi::OsString;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Duration;

use softgl_harness::compare::{self, Options, RgbaImage};

use crate::args::{Arg, Args};
use crate::commands::diff::Tolerance;
use crate::commands::run::{check_frames, check_size};
use crate::compiler::{self, BuildRequest, Language};
use crate::error::{Failure, Result};
use crate::locate::Install;
use crate::runner::{self, Gl, RunOptions};
use crate::tempdir::TempDir;

use results::{Entry, Settings, Status};
use sandbox::{Limits, MIB, Sandbox};

pub const HELP: &str = "\
usage: softgl grade --reference SOLUTION.c [options] SUBMISSION ...
       softgl grade --merge DIR1 DIR2 ... --out DIR

Builds each submission unchanged against softgl (a .c file, or a folder of
sources), runs it headless with the same events as the reference solution,
and compares its frames with the reference's. Runs go in parallel, each in
its own temporary folder, with limits on CPU time, memory, file size and
processes (a pids cgroup where the machine has a writable one; as root the
program runs as nobody) and a wall-clock timeout.

Each submission gets one status: match, differs, compile-error, crash,
timeout or no-frame; `bad` is the share of pixels off by more than 2/255 and
`max` the largest difference (over all frames). Written to the --out folder:
results.json, results.csv, index.html (a self-contained report: a sortable
table, thumbnails beside the reference's, heat maps, logs), and the frames,
heat maps and logs under submissions/NAME/.

options:
  --reference FILE    the solution: a .c file or a folder of sources
  --out DIR           where the results go (default: grade-out)
  --events SCRIPT     the event script, for every program (as softgl run)
  --frames SPEC       the frames compared: last (default), first, all, 1,3-5
  --size WxH          force the window size
  --tolerance SPEC    when a submission matches (default 0.5%@2: at most
                      0.5% of the pixels off by more than 2/255); see
                      softgl diff --help
  --timeout SECS      wall-clock limit of each run (default 10)
  --cpu SECS          CPU-time limit of each run (default: the timeout + 1 s)
  --memory MIB        address-space limit of each run (default 2048)
  --file-size MIB     largest file a run may write (default 64)
  --processes N       processes (and threads) a run may have (default 64)
  --jobs N            runs at once (default: the number of cores)
  --shard I/N         grade only the I-th of N shares of the submissions
                      (by sorted name; I counts from 1)
  --merge DIR ...     combine the --out folders of shards into --out
  --sheet             also make a contact sheet of each run's frames (every
                      presented frame, small, in a grid) for the report
  --animation FORMAT  also write every presented frame of each run as one
                      animated file, gif or apng, shown in the report
  --cflags \"FLAGS\"    extra compiler words for every build
  -h, --help          this help

exit status: 0 every submission was graded (whatever its status), 2 bad
usage, 3 the reference did not compile, 1 the reference did not draw, 4
setup problem.
";

/// Everything the command line says.
struct Grading {
    reference: Option<PathBuf>,
    submissions: Vec<PathBuf>,
    out: PathBuf,
    settings: Settings,
    tolerance: Tolerance,
    timeout: Duration,
    limits: Limits,
    cpu_given: bool,
    jobs: usize,
    shard: Option<(usize, usize)>,
    merge: Vec<PathBuf>,
    cflags: Vec<String>,
}

pub fn main(mut args: Args) -> Result<i32> {
    let mut g = Grading {
        reference: None,
        submissions: Vec::new(),
        out: PathBuf::from("grade-out"),
        settings: Settings::default(),
        tolerance: Tolerance::parse(results::DEFAULT_TOLERANCE).expect("the default tolerance parses"),
        timeout: Duration::from_secs(10),
        limits: Limits::default(),
        cpu_given: false,
        jobs: std::thread::available_parallelism().map_or(1, |n| n.get()),
        shard: None,
        merge: Vec::new(),
        cflags: Vec::new(),
    };
    let mut merging = false;
    let mut sheet = false;
    while let Some(arg) = args.next_arg()? {
        match arg {
            Arg::Option(name) if name == "-h" || name == "--help" => {
                print!("{HELP}");
                return Ok(0);
            }
            Arg::Option(name) => {
                let value = if name == "--merge" || name == "--sheet" {
                    args.no_value(&name)?;
                    merging |= name == "--merge";
                    sheet |= name == "--sheet";
                    continue;
                } else {
                    args.value(&name)?
                };
                match name.as_str() {
                    "--reference" => g.reference = Some(PathBuf::from(value)),
                    "--out" | "-o" => g.out = PathBuf::from(value),
                    "--events" => g.settings.events = Some(value),
                    "--frames" => g.settings.frames = check_frames(&value)?,
                    "--size" => g.settings.size = Some(check_size(&value)?),
                    "--tolerance" => {
                        g.tolerance = Tolerance::parse(&value).map_err(Failure::usage)?;
                        g.settings.tolerance = value;
                    }
                    "--timeout" => g.timeout = Duration::from_secs_f64(positive(&name, &value)?),
                    "--cpu" => {
                        g.limits.cpu_seconds = positive(&name, &value)?.ceil() as u64;
                        g.cpu_given = true;
                    }
                    "--memory" => g.limits.memory = whole(&name, &value)?.saturating_mul(MIB),
                    "--file-size" => g.limits.file_size = whole(&name, &value)?.saturating_mul(MIB),
                    "--processes" => g.limits.processes = whole(&name, &value)?,
                    "--jobs" | "-j" => g.jobs = whole(&name, &value)? as usize,
                    "--shard" => g.shard = Some(parse_shard(&value)?),
                    "--animation" => g.settings.animation = Some(animation_format(&value)?),
                    "--cflags" => g.cflags.extend(crate::args::split_words(&value)?),
                    _ => {
                        return Err(Failure::usage(format!(
                            "unknown option {name} for softgl grade (see softgl grade --help)"
                        )));
                    }
                }
            }
            Arg::Positional(p) if merging => g.merge.push(PathBuf::from(p)),
            Arg::Positional(p) => g.submissions.push(PathBuf::from(p)),
            Arg::Rest => g.submissions.extend(args.rest().into_iter().map(PathBuf::from)),
        }
    }
    if merging {
        if g.merge.is_empty() {
            return Err(Failure::usage("--merge needs the output folders of the shards"));
        }
        return results::merge(&g.merge, &g.out);
    }
    g.settings.sheet = sheet;
    if !g.cpu_given {
        // A second past the wall clock: a single-threaded program uses no
        // more CPU time than wall time, so a loop always ends the same way
        // (a wall-clock timeout), however loaded the machine is.
        g.limits.cpu_seconds = g.timeout.as_secs_f64().ceil().max(1.0) as u64 + 1;
    }
    grade(g)
}

/// `gif` or `apng`, the extension of each run's animated file.
fn animation_format(value: &str) -> Result<String> {
    let lower = value.to_ascii_lowercase();
    match lower.as_str() {
        "gif" | "apng" => Ok(lower),
        _ => Err(Failure::usage(format!("bad --animation `{value}`: use gif or apng"))),
    }
}

fn positive(name: &str, value: &str) -> Result<f64> {
    value
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite() && *v > 0.0)
        .ok_or_else(|| Failure::usage(format!("bad {name} `{value}`: give a positive number")))
}

fn whole(name: &str, value: &str) -> Result<u64> {
    value
        .parse::<u64>()
        .ok()
        .filter(|v| *v > 0)
        .ok_or_else(|| Failure::usage(format!("bad {name} `{value}`: give a positive whole number")))
}

/// `I/N` with 1 ≤ I ≤ N.
fn parse_shard(value: &str) -> Result<(usize, usize)> {
    value
        .split_once('/')
        .and_then(|(i, n)| Some((i.parse().ok()?, n.parse().ok()?)))
        .filter(|&(i, n): &(usize, usize)| i >= 1 && i <= n)
        .ok_or_else(|| Failure::usage(format!("bad --shard `{value}`: use I/N with 1 <= I <= N, e.g. 2/8")))
}

/// The submissions of shard `i` of `n`: every n-th by sorted name.
fn shard_of<T>(sorted: Vec<T>, shard: Option<(usize, usize)>) -> Vec<T> {
    match shard {
        None => sorted,
        Some((i, n)) => sorted
            .into_iter()
            .enumerate()
            .filter(|(k, _)| k % n == i - 1)
            .map(|(_, s)| s)
            .collect(),
    }
}

/// A submission as named in the results, and the folder its files go in.
#[derive(Clone, Debug)]
struct Submission {
    path: PathBuf,
    name: String,
    folder: String,
}

fn submission(path: &Path) -> Submission {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string());
    let folder: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    Submission {
        path: path.to_path_buf(),
        name,
        folder,
    }
}

fn grade(g: Grading) -> Result<i32> {
    let Some(reference) = g.reference.clone() else {
        return Err(Failure::usage(
            "softgl grade needs --reference SOLUTION.c (see softgl grade --help)",
        ));
    };
    if g.submissions.is_empty() {
        return Err(Failure::usage("softgl grade needs submissions: .c files or folders"));
    }
    let mut subs: Vec<Submission> = g.submissions.iter().map(|p| submission(p)).collect();
    subs.sort_by(|a, b| a.name.cmp(&b.name));
    if let Some(w) = subs.windows(2).find(|w| w[0].folder == w[1].folder) {
        return Err(Failure::usage(format!(
            "two submissions are both called {} ({} and {}); give each a distinct file or folder name",
            w[0].name,
            w[0].path.display(),
            w[1].path.display()
        )));
    }
    let subs = shard_of(subs, g.shard);

    let install = Install::locate()?;
    let sandbox = Sandbox::new(g.limits)?;
    eprintln!("softgl: grade: {}", sandbox.describe());
    let work = TempDir::new("grade")
        .map_err(|e| Failure::setup(format!("cannot create a temporary folder: {e}; check TMPDIR")))?;
    std::fs::create_dir_all(g.out.join("submissions"))
        .map_err(|e| Failure::setup(format!("cannot create {}: {e}", g.out.display())))?;
    let ctx = Context {
        install: &install,
        sandbox: &sandbox,
        work: work.path(),
        out: &g.out,
        grading: &g,
    };

    // the reference first: without its frames there is nothing to compare with
    let reference_sub = Submission {
        path: reference.clone(),
        name: "reference".to_string(),
        folder: "reference".to_string(),
    };
    let reference_dir = g.out.join("reference");
    let _ = std::fs::remove_dir_all(&reference_dir);
    let built = ctx.build(&reference_sub, &reference_dir);
    let run = match built {
        Ok(exe) => ctx.execute(&reference_sub, &exe, &reference_dir),
        Err(log) => {
            return Err(Failure::new(
                crate::error::exit::COMPILE_FAILED,
                format!("the reference {} does not compile; fix it first", reference.display()),
            )
            .with_detail(log));
        }
    };
    if let Some(status) = run.status {
        return Err(Failure::program(format!(
            "the reference {} did not draw ({}: {}); see {}",
            reference.display(),
            status.name(),
            run.message,
            reference_dir.join("run.log").display()
        )));
    }
    let reference_frames: Vec<RgbaImage> = run
        .frames
        .iter()
        .map(|f| compare::read_image(&g.out.join(f)))
        .collect::<std::result::Result<_, _>>()
        .map_err(|e| Failure::program(format!("cannot read the reference's frame: {e}")))?;

    let progress = Progress::new(subs.len());
    let entries = softgl_harness::jobs::parallel_map(&subs, g.jobs, |s| {
        let entry = ctx.grade_one(s, &run.frames, &reference_frames);
        progress.done(&entry);
        entry
    });
    progress.finish();

    let settings = Settings {
        reference: reference.display().to_string(),
        shard: g.shard.map(|(i, n)| format!("{i}/{n}")),
        ..g.settings.clone()
    };
    let reference_files = results::ReferenceFiles {
        frames: run.frames.clone(),
        sheet: run.sheet.clone(),
        animation: run.animation.clone(),
    };
    results::write_all(&g.out, &settings, &reference_files, &entries)?;
    let counts = results::count_statuses(&entries);
    println!("{}: {counts}", g.out.join("index.html").display());
    Ok(0)
}

/// What every run needs.
struct Context<'a> {
    install: &'a Install,
    sandbox: &'a Sandbox,
    work: &'a Path,
    out: &'a Path,
    grading: &'a Grading,
}

/// How a run went, before comparing.
struct Run {
    /// `None` when it exited normally after drawing: the frames decide.
    status: Option<Status>,
    message: String,
    /// The frames, relative to the --out folder.
    frames: Vec<String>,
    /// The contact sheet (with --sheet), relative to the --out folder.
    sheet: Option<String>,
    /// The animated file (with --animation), relative to the --out folder.
    animation: Option<String>,
    processes_peak: Option<u64>,
}

impl Context<'_> {
    /// Builds a submission into its scratch folder; the compiler's output on
    /// failure. The build log is written either way.
    fn build(&self, sub: &Submission, out_dir: &Path) -> std::result::Result<PathBuf, String> {
        let _ = std::fs::create_dir_all(out_dir);
        let scratch = self.work.join(&sub.folder);
        let _ = std::fs::remove_dir_all(&scratch);
        if let Some(makefile) = makefile_of(&sub.path) {
            return self.make(sub, &makefile, &scratch, out_dir);
        }
        let log = out_dir.join("compile.log");
        let fail = |why: String| {
            let mut text = std::fs::read_to_string(&log).unwrap_or_default();
            text.push_str(&why);
            text.push('\n');
            let _ = std::fs::write(&log, &text);
            Err(text)
        };
        // the compiler runs contained too, on a copy the sandbox's user can
        // read and write: a source can make a compiler loop or eat memory
        let src = scratch.join("src");
        let copied = if sub.path.is_dir() {
            copy_folder(&sub.path, &src)
        } else {
            std::fs::create_dir_all(&src).and_then(|()| {
                let name = sub.path.file_name().unwrap_or_default();
                std::fs::copy(&sub.path, src.join(name)).map(drop)
            })
        };
        if let Err(e) = copied.and_then(|()| self.hand_over_all(&src)) {
            return fail(format!("cannot copy {}: {e}", sub.path.display()));
        }
        let sources = match sources_of(&src) {
            Ok(s) => s,
            Err(why) => return fail(why.replace(&src.display().to_string(), &sub.path.display().to_string())),
        };
        let exe = src.join("program");
        let mut args = vec![OsString::from("__build"), OsString::from("-o"), exe.clone().into()];
        args.extend(
            self.grading
                .cflags
                .iter()
                .map(|w| OsString::from(format!("--cflag={w}"))),
        );
        args.push(OsString::from("--"));
        // names relative to the folder, so that messages say `hw1.c:4:` only
        args.extend(sources.iter().filter_map(|s| s.file_name()).map(OsString::from));
        let helper = std::env::current_exe().map_err(|e| e.to_string())?;
        let ran = match self.sandbox.run(&helper, &args, &[], &src, &log, BUILD_TIMEOUT) {
            Ok(ran) => ran,
            Err(e) => return fail(format!("cannot start the compiler: {e}")),
        };
        match ran.status {
            Some(s) if s.success() && exe.is_file() => {
                let _ = std::fs::write(&log, "compiled\n");
                Ok(exe)
            }
            Some(s) => fail(format!("the build failed ({s})")),
            None => fail(format!("the build did not finish within {} s", BUILD_TIMEOUT.as_secs())),
        }
    }

    /// Hands a folder and its files to the sandbox's user.
    fn hand_over_all(&self, dir: &Path) -> std::io::Result<()> {
        self.sandbox.hand_over(dir)?;
        std::fs::read_dir(dir)?.try_for_each(|f| self.sandbox.hand_over(&f?.path()))
    }

    /// Builds a folder with a Makefile: `make CC="cc <softgl's flags>"` on a copy of
    /// it, contained like a run (a Makefile is the student's code too); the
    /// program is the executable it made (the one named like the folder,
    /// else the first by name).
    fn make(
        &self,
        sub: &Submission,
        makefile: &Path,
        scratch: &Path,
        out_dir: &Path,
    ) -> std::result::Result<PathBuf, String> {
        let log = out_dir.join("compile.log");
        let fail = |why: String| {
            let mut text = std::fs::read_to_string(&log).unwrap_or_default();
            text.push_str(&why);
            text.push('\n');
            let _ = std::fs::write(&log, &text);
            Err(text)
        };
        let src = scratch.join("src");
        // make runs as the sandbox's user, and writes here
        if let Err(e) = copy_folder(&sub.path, &src).and_then(|()| self.hand_over_all(&src)) {
            return fail(format!("cannot copy {}: {e}", sub.path.display()));
        }
        let Some(make) = compiler::find_program("make") else {
            return fail("the folder has a Makefile, but make is not installed (apt-get install make)".into());
        };
        let before = executables(&src);
        // what `softgl cc` would run, spelled out: make also exports CC to
        // the recipes' environment, where `softgl cc` would find itself
        let cc = match compiler::Compiler::find(Language::C) {
            Ok(c) => c,
            Err(f) => return fail(f.message),
        };
        let mut words = vec![cc.name()];
        words.extend(self.install.include_flags());
        words.extend(self.install.link_flags());
        let args = [
            OsString::from("-f"),
            makefile.file_name().unwrap_or_default().to_owned(),
            OsString::from(format!("CC={}", words.join(" "))),
        ];
        let ran = self
            .sandbox
            .run(&make, &args, &[], &src, &log, BUILD_TIMEOUT)
            .map_err(|e| format!("cannot start make: {e}"))?;
        match ran.status {
            Some(s) if s.success() => {}
            Some(s) => return fail(format!("make failed ({s})")),
            None => return fail(format!("make did not finish within {} s", BUILD_TIMEOUT.as_secs())),
        }
        let made: Vec<PathBuf> = executables(&src).into_iter().filter(|p| !before.contains(p)).collect();
        let named = made.iter().find(|p| p.file_name().is_some_and(|n| *n == *sub.folder));
        match named.or(made.first()) {
            Some(exe) => Ok(exe.clone()),
            None => fail("make succeeded but made no executable".into()),
        }
    }

    /// Runs a built program contained, in a folder of its own; the frames
    /// it wrote are moved to `out_dir`.
    fn execute(&self, sub: &Submission, exe: &Path, out_dir: &Path) -> Run {
        let fail = |status, message: String| Run {
            status: Some(status),
            message,
            frames: Vec::new(),
            sheet: None,
            animation: None,
            processes_peak: None,
        };
        let run_dir = self.work.join(&sub.folder).join("run");
        if let Err(e) = std::fs::create_dir_all(&run_dir).and_then(|()| self.sandbox.hand_over(&run_dir)) {
            return fail(Status::Crash, format!("cannot prepare {}: {e}", run_dir.display()));
        }
        let s = &self.grading.settings;
        let mut options = RunOptions::new(PathBuf::from("frame.png"));
        options.frames = Some(s.frames.clone());
        options.events = s.events.clone();
        options.size = s.size.clone();
        options.check = true;
        if s.sheet {
            options.sheet = Some(run_dir.join("sheet.png"));
        }
        let animation_name = s.animation.as_ref().map(|ext| format!("animation.{ext}"));
        if let Some(name) = &animation_name {
            options.animation = Some(run_dir.join(name));
        }
        let env = runner::environment(self.install, Gl::Softgl, &run_dir.join("frame.png"), &options);
        let log = out_dir.join("run.log");
        let ran = match self.sandbox.run(exe, &[], &env, &run_dir, &log, self.grading.timeout) {
            Ok(ran) => ran,
            Err(e) => return fail(Status::Crash, format!("cannot start the program: {e}")),
        };
        let mut frames = Vec::new();
        let mut names: Vec<PathBuf> = std::fs::read_dir(&run_dir)
            .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
            .unwrap_or_default();
        names.sort();
        for from in names {
            let is_frame = from.extension().is_some_and(|e| e == "png")
                && from
                    .file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with("frame"));
            let name = from.file_name().expect("read_dir entries have names");
            let to = out_dir.join(name);
            if is_frame && std::fs::copy(&from, &to).is_ok() {
                frames.push(relative(self.out, &to));
            }
        }
        let sheet = out_dir.join("sheet.png");
        let sheet =
            (s.sheet && std::fs::copy(run_dir.join("sheet.png"), &sheet).is_ok()).then(|| relative(self.out, &sheet));
        let animation = animation_name.and_then(|name| {
            let to = out_dir.join(&name);
            std::fs::copy(run_dir.join(&name), &to)
                .ok()
                .map(|_| relative(self.out, &to))
        });
        let (status, message) = match ran.status {
            None => (
                Some(Status::Timeout),
                format!("still running after {} s, killed", self.grading.timeout.as_secs_f64()),
            ),
            Some(st) => {
                use std::os::unix::process::ExitStatusExt;
                match (st.signal(), st.code()) {
                    // SIGXCPU, and the SIGKILL a second after it
                    (Some(24), _) => (Some(Status::Timeout), "used up its CPU time".to_string()),
                    (Some(sig), _) => (
                        Some(Status::Crash),
                        format!("killed by signal {sig} ({})", runner::signal_name(sig)),
                    ),
                    (None, Some(126)) if sandbox_refused(&log) => (
                        Some(Status::Crash),
                        "the sandbox could not start it (see run.log)".to_string(),
                    ),
                    (None, Some(0)) if frames.is_empty() => (
                        Some(Status::NoFrame),
                        "exited normally without presenting a frame".to_string(),
                    ),
                    (None, Some(0)) => (None, String::new()),
                    (None, code) => (
                        Some(Status::Crash),
                        format!("exited with status {}", code.unwrap_or(-1)),
                    ),
                }
            }
        };
        Run {
            status,
            message,
            frames,
            sheet,
            animation,
            processes_peak: ran.processes_peak,
        }
    }

    /// Builds, runs and compares one submission.
    fn grade_one(&self, sub: &Submission, reference_paths: &[String], reference: &[RgbaImage]) -> Entry {
        let out_dir = self.out.join("submissions").join(&sub.folder);
        let _ = std::fs::remove_dir_all(&out_dir);
        let mut entry = Entry::new(&sub.name, &relative(self.out, &out_dir));
        let exe = match self.build(sub, &out_dir) {
            Ok(exe) => exe,
            Err(log) => {
                entry.status = Status::CompileError;
                entry.message = first_error_line(&log);
                return entry;
            }
        };
        entry.run_log = Some(relative(self.out, &out_dir.join("run.log")));
        let run = self.execute(sub, &exe, &out_dir);
        let _ = std::fs::remove_dir_all(self.work.join(&sub.folder));
        entry.frames = run.frames;
        entry.sheet = run.sheet;
        entry.animation = run.animation;
        entry.processes_peak = run.processes_peak;
        entry.message = run.message;
        match run.status {
            Some(status) => entry.status = status,
            None => self.compare(&mut entry, &out_dir, reference_paths, reference),
        }
        entry
    }

    /// Compares the frames with the reference's: the worst frame decides.
    fn compare(&self, entry: &mut Entry, out_dir: &Path, reference_paths: &[String], reference: &[RgbaImage]) {
        let mut bad: f64 = 0.0;
        let mut max: u8 = 0;
        let mut problems: Vec<String> = Vec::new();
        if entry.frames.len() != reference_paths.len() {
            problems.push(format!(
                "{} frame(s) where the reference has {}",
                entry.frames.len(),
                reference_paths.len()
            ));
        }
        for (k, (path, want)) in entry.frames.iter().zip(reference).enumerate() {
            let got = match compare::read_image(&self.out.join(path)) {
                Ok(img) => img,
                Err(e) => {
                    problems.push(format!("frame {}: {e}", k + 1));
                    bad = 1.0;
                    max = 255;
                    continue;
                }
            };
            let options = Options::default();
            match (
                compare::compare(want, &got, options),
                compare::histogram(want, &got, options),
                compare::heat_map(want, &got, options),
            ) {
                (Ok(m), Ok(h), Ok(heat)) => {
                    bad = bad.max(m.share_over_2());
                    max = max.max(m.max_diff);
                    let broken = self.grading.tolerance.broken(&h);
                    if let Some(first) = broken.first() {
                        problems.push(format!("frame {}: {first}", k + 1));
                    }
                    let heat_path = out_dir.join(format!("heat-{:04}.png", k + 1));
                    if compare::write_png(&heat, &heat_path, false).is_ok() {
                        entry.heat_maps.push(relative(self.out, &heat_path));
                    }
                }
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => {
                    problems.push(format!("frame {}: {e}", k + 1));
                    bad = 1.0;
                    max = 255;
                }
            }
        }
        entry.bad = Some(bad);
        entry.max = Some(max);
        if problems.is_empty() {
            entry.status = Status::Match;
        } else {
            entry.status = Status::Differs;
            entry.message = problems.join("; ");
        }
    }
}

/// The sources of a submission: the file itself, or every C/C++ source of
/// the folder (sorted, not recursing).
fn sources_of(path: &Path) -> std::result::Result<Vec<PathBuf>, String> {
    if path.is_file() {
        return Ok(vec![path.to_path_buf()]);
    }
    if !path.is_dir() {
        return Err(format!("{} does not exist\n", path.display()));
    }
    let mut sources: Vec<PathBuf> = std::fs::read_dir(path)
        .map_err(|e| format!("cannot read {}: {e}\n", path.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && Language::of(p).is_some())
        .collect();
    sources.sort();
    if sources.is_empty() {
        return Err(format!("{} holds no C or C++ sources\n", path.display()));
    }
    Ok(sources)
}

/// How long building a submission (compiling, or its `make`) may take.
const BUILD_TIMEOUT: Duration = Duration::from_secs(120);

/// `softgl __build -o EXE [--cflag=WORD ...] -- SOURCES...`: how grade
/// compiles a submission inside the sandbox (the tool's usual build, with
/// its -std fallback). Internal; the exit status is 3 when it fails.
pub fn build_main(mut args: Args) -> Result<i32> {
    let mut output: Option<PathBuf> = None;
    let mut cflags: Vec<String> = Vec::new();
    let mut sources: Vec<PathBuf> = Vec::new();
    while let Some(arg) = args.next_arg()? {
        match arg {
            Arg::Option(name) if name == "-o" => output = Some(PathBuf::from(args.value(&name)?)),
            Arg::Option(name) if name == "--cflag" => cflags.push(args.value(&name)?),
            Arg::Option(name) => return Err(Failure::usage(format!("__build: unknown option {name}"))),
            Arg::Positional(p) => sources.push(PathBuf::from(p)),
            Arg::Rest => sources.extend(args.rest().into_iter().map(PathBuf::from)),
        }
    }
    let output = output.ok_or_else(|| Failure::usage("__build: -o is missing"))?;
    if sources.is_empty() {
        return Err(Failure::usage("__build: no sources"));
    }
    let install = Install::locate()?;
    compiler::build(
        &install,
        &BuildRequest {
            sources: &sources,
            output: &output,
            extra: &cflags,
            verbose: false,
        },
    )?;
    Ok(0)
}

/// The Makefile of a folder submission, if it has one.
fn makefile_of(path: &Path) -> Option<PathBuf> {
    if !path.is_dir() {
        return None;
    }
    ["GNUmakefile", "makefile", "Makefile"]
        .iter()
        .map(|n| path.join(n))
        .find(|p| p.is_file())
}

/// Copies the files of a folder (not its subfolders) into `to`.
fn copy_folder(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let path = entry?.path();
        if path.is_file() {
            std::fs::copy(&path, to.join(path.file_name().expect("files have names")))?;
        }
    }
    Ok(())
}

/// The executable files in a folder, sorted.
fn executables(dir: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    found.retain(|p| compiler::is_executable(p));
    found.sort();
    found
}

/// Whether the helper, not the program, wrote the log's last line.
fn sandbox_refused(log: &Path) -> bool {
    std::fs::read_to_string(log)
        .unwrap_or_default()
        .lines()
        .last()
        .is_some_and(|l| l.starts_with("softgl: sandbox:"))
}

/// The compiler's first `error:` line, else the log's last line.
fn first_error_line(log: &str) -> String {
    log.lines()
        .find(|l| l.contains("error:"))
        .or_else(|| log.lines().rev().find(|l| !l.trim().is_empty()))
        .unwrap_or("")
        .trim()
        .to_string()
}

/// `path` relative to `base`, with forward slashes (for the JSON and HTML).
fn relative(base: &Path, path: &Path) -> String {
    path.strip_prefix(base).unwrap_or(path).to_string_lossy().into_owned()
}

/// A bar on a terminal; plain lines otherwise (logs and CI keep every line,
/// and a bar's redrawing would fill them with control codes).
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    total: usize,
    done: std::sync::atomic::AtomicUsize,
}

impl Progress {
    fn new(total: usize) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = indicatif::ProgressBar::new(total as u64);
            if let Ok(style) =
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed_precise} eta {eta} {msg}")
            {
                bar.set_style(style);
            }
            bar
        });
        Progress {
            bar,
            total,
            done: std::sync::atomic::AtomicUsize::new(0),
        }
    }

    fn done(&self, entry: &Entry) {
        let n = self.done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        match &self.bar {
            Some(bar) => {
                bar.set_message(format!("{}: {}", entry.submission, entry.status.name()));
                bar.inc(1);
            }
            None => eprintln!(
                "softgl: grade: [{n}/{}] {}: {}",
                self.total,
                entry.submission,
                entry.status.name()
            ),
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_split_by_sorted_position() {
        let all: Vec<u32> = (0..10).collect();
        let parts: Vec<Vec<u32>> = (1..=3).map(|i| shard_of(all.clone(), Some((i, 3)))).collect();
        assert_eq!(parts[0], vec![0, 3, 6, 9]);
        assert_eq!(parts[1], vec![1, 4, 7]);
        assert_eq!(parts[2], vec![2, 5, 8]);
        assert_eq!(shard_of(all.clone(), None), all);
    }

    #[test]
    fn shard_specs() {
        assert_eq!(parse_shard("2/8").unwrap(), (2, 8));
        for bad in ["0/3", "4/3", "1", "a/b", "1/0"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn submission_folders_are_plain_names() {
        let s = submission(Path::new("class/Ann Lee's hw1.c"));
        assert_eq!(s.name, "Ann Lee's hw1.c");
        assert_eq!(s.folder, "Ann_Lee_s_hw1.c");
    }
}
