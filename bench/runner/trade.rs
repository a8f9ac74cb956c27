//! `softgl-bench --trade`: speed versus accuracy, measured. For every
//! combination of softgl's modes — quality fast, conformant or exact;
//! Gouraud or Phong (per-fragment) shading; Blinn's or Phong's specular
//! term — it measures
//!
//! * the CPU time per frame of the benchmark scenes and of the lit sphere
//!   (`bench/lit_sphere.c`) at a few subdivision depths;
//! * how far each picture is from Mesa's llvmpipe and softpipe (the share of
//!   pixels off by more than 2/255, the largest difference, PSNR);
//! * how far the lit sphere is from the exact picture of a true sphere
//!   (`truth.rs`), over the pixels both cover;
//! * how far the C corpus (`c_tests/render`) is from Mesa, and how many of
//!   its programs stay within their recorded tolerances;
//! * the feature-toggle benchmarks (`toggles.rs`);
//!
//! and writes a Markdown report with a plot (SVG) of time against error.
//!
//!     cargo run --release --bin softgl-bench -- --trade --write docs/trade.md

use softgl_harness::jobs::parallel_map;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use softgl_harness::compare::{self, Metrics, Options, RgbaImage};

use crate::plot::{Plot, Series};
use crate::truth::{self, Specular};
use crate::{CORPUS_LIBS, CRATE_ROOT, Impl, OSMESA_LIBS, SCENES, build, fail, locate, median, ms, timed_run, toggles};

pub const BEGIN: &str = "<!-- softgl-bench trade: begin (written by softgl-bench --trade --write) -->";
pub const END: &str = "<!-- softgl-bench trade: end -->";

const HELP: &str = "\
usage: softgl-bench --trade [options]

Speed versus accuracy: runs the benchmark scenes and the lit sphere
(bench/lit_sphere.c, at several subdivision depths) on softgl in every
combination of its modes (SOFTGL_QUALITY fast/conformant/exact,
SOFTGL_SHADING gouraud/phong, SOFTGL_SPECULAR blinn/phong; the shading and
specular options only on scenes that use lighting) and on Mesa llvmpipe (one
thread) and softpipe, and reports per mode the CPU ms per frame, the error
against Mesa, the error of the lit sphere against the exact picture of a true
sphere, the C corpus (c_tests/render) against Mesa and its tolerances, and the
feature-toggle benchmarks. Writes Markdown and an SVG plot of time against
error.

options:
  --repeat N      timed runs of every scene in every mode (default 3; softpipe
                  runs once)
  --frames N      frames per run (default 5; the first is not timed)
  --modes LIST    comma-separated modes, each QUALITY or QUALITY/SHADING/SPECULAR
                  (e.g. exact or fast/phong/blinn; default: all 12)
  --scenes LIST   comma-separated scenes (default all): lecture_sphere,
                  dense_sphere, fill_rate, textured_fill, gears,
                  tiny_triangles, lit_sphere
  --levels LIST   subdivision depths of the lit sphere (default 2,4,7)
  --no-corpus     leave out the C corpus
  --no-toggles    leave out the feature-toggle benchmarks
  --jobs N        corpus programs run at a time (default 2)
  --write FILE    write the report into FILE, between its trade marker
                  comments (appended when it has none)
  --plot FILE     the SVG plot (default: images/trade.svg beside the --write
                  file; without --write, no plot unless given)
  --timeout SECS  time limit of one run (default 600)
  -h, --help      this help

Timing is for measuring, never for passing or failing: the exit status is 0
when every run worked, 1 when one failed, 2 for bad usage.
";

const QUALITIES: [&str; 3] = ["fast", "conformant", "exact"];
const SHADINGS: [&str; 2] = ["gouraud", "phong"];
const SPECULARS: [&str; 2] = ["blinn", "phong"];

/// One combination of softgl's modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Mode {
    pub quality: &'static str,
    pub shading: &'static str,
    pub specular: &'static str,
}

impl Mode {
    /// softgl's default: OpenGL as Mesa draws it.
    pub const DEFAULT: Mode = Mode {
        quality: "conformant",
        shading: "gouraud",
        specular: "blinn",
    };

    /// All twelve, OpenGL's shading first.
    pub fn all() -> Vec<Mode> {
        let mut v = Vec::new();
        for shading in SHADINGS {
            for specular in SPECULARS {
                for quality in QUALITIES {
                    v.push(Mode {
                        quality,
                        shading,
                        specular,
                    });
                }
            }
        }
        v
    }

    /// `exact` (Gouraud, Blinn) or `exact/phong/blinn`.
    pub fn parse(text: &str) -> Option<Mode> {
        let pick = |list: &[&'static str], w: &str| list.iter().copied().find(|v| *v == w);
        let words: Vec<&str> = text.split('/').collect();
        match words[..] {
            [q] => Some(Mode {
                quality: pick(&QUALITIES, q)?,
                ..Mode::DEFAULT
            }),
            [q, sh, sp] => Some(Mode {
                quality: pick(&QUALITIES, q)?,
                shading: pick(&SHADINGS, sh)?,
                specular: pick(&SPECULARS, sp)?,
            }),
            _ => None,
        }
    }

    pub fn label(self) -> String {
        format!("{}/{}/{}", self.quality, self.shading, self.specular)
    }

    /// Gouraud shading with Blinn's term: OpenGL's lighting, what Mesa draws.
    pub fn opengl(self) -> bool {
        self.shading == "gouraud" && self.specular == "blinn"
    }

    /// The analytic picture this mode aims at.
    pub fn truth(self) -> Specular {
        if self.specular == "phong" {
            Specular::Phong
        } else {
            Specular::Blinn
        }
    }

    /// What softgl's GL_RENDERER says in this mode (its options in
    /// parentheses, none for the default): the check that the run really
    /// drew in it.
    fn renderer_words(self) -> Vec<&'static str> {
        let mut words = Vec::new();
        if self.quality != "conformant" {
            words.push(self.quality);
        }
        if self.shading == "phong" {
            words.push("per-pixel shading");
        }
        if self.specular == "phong" {
            words.push("Phong specular");
        }
        words
    }

    /// Fails when the `# renderer` line of a run does not name this mode.
    fn check_renderer(self, stdout: &str) -> Result<(), String> {
        let renderer = stdout.lines().find_map(|l| l.strip_prefix("# renderer ")).unwrap_or("");
        let words = self.renderer_words();
        let named = if words.is_empty() {
            !renderer.contains('(')
        } else {
            words.iter().all(|w| renderer.contains(w))
        };
        if named {
            Ok(())
        } else {
            Err(format!("drew as `{renderer}`, not in mode {}", self.label()))
        }
    }

    fn configure(self, cmd: &mut Command) {
        cmd.env("SOFTGL_QUALITY", self.quality)
            .env("SOFTGL_SHADING", self.shading)
            .env("SOFTGL_SPECULAR", self.specular);
    }
}

/// Who draws a picture: softgl in one of its modes, or a Mesa driver.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Subject {
    Softgl(Mode),
    Mesa(Impl),
}

impl Subject {
    fn label(self) -> String {
        match self {
            Subject::Softgl(m) => m.label(),
            Subject::Mesa(i) => i.title().to_string(),
        }
    }

    fn configure(self, cmd: &mut Command, glu: bool) {
        match self {
            Subject::Softgl(m) => {
                Impl::Softgl.configure(cmd, glu);
                m.configure(cmd);
            }
            Subject::Mesa(i) => i.configure(cmd, glu),
        }
    }
}

const MESA: [Impl; 2] = [Impl::Llvmpipe1, Impl::Softpipe];

struct TradeOptions {
    repeat: usize,
    frames: u32,
    modes: Vec<Mode>,
    scenes: Option<Vec<String>>,
    levels: Vec<u32>,
    corpus: bool,
    toggles: bool,
    jobs: usize,
    write: Option<PathBuf>,
    plot: Option<PathBuf>,
    timeout: Duration,
}

fn parse_args(words: &[String]) -> TradeOptions {
    let mut o = TradeOptions {
        repeat: 3,
        frames: 5,
        modes: Mode::all(),
        scenes: None,
        levels: vec![2, 4, 7],
        corpus: true,
        toggles: true,
        jobs: 2,
        write: None,
        plot: None,
        timeout: Duration::from_secs(600),
    };
    let mut i = 0;
    while i < words.len() {
        let w = words[i].as_str();
        match w {
            "-h" | "--help" => {
                print!("{HELP}");
                std::process::exit(0);
            }
            "--no-corpus" => {
                o.corpus = false;
                i += 1;
                continue;
            }
            "--no-toggles" => {
                o.toggles = false;
                i += 1;
                continue;
            }
            _ => {}
        }
        let value = words
            .get(i + 1)
            .cloned()
            .unwrap_or_else(|| fail(format!("{w} needs a value (see --trade --help)")));
        let number = |min: u64| {
            value
                .parse::<u64>()
                .ok()
                .filter(|n| *n >= min)
                .unwrap_or_else(|| fail(format!("{w} needs a number from {min}, not `{value}`")))
        };
        match w {
            "--repeat" => o.repeat = number(1) as usize,
            "--frames" => o.frames = number(1) as u32,
            "--jobs" => o.jobs = number(1) as usize,
            "--timeout" => o.timeout = Duration::from_secs(number(1)),
            "--write" => o.write = Some(PathBuf::from(&value)),
            "--plot" => o.plot = Some(PathBuf::from(&value)),
            "--modes" => {
                o.modes = Vec::new();
                for m in value.split(',') {
                    let mode = Mode::parse(m.trim()).unwrap_or_else(|| {
                        fail(format!(
                            "no mode `{m}`: give QUALITY or QUALITY/SHADING/SPECULAR, e.g. exact or fast/phong/blinn"
                        ))
                    });
                    if !o.modes.contains(&mode) {
                        o.modes.push(mode);
                    }
                }
            }
            "--scenes" => o.scenes = Some(value.split(',').map(|s| s.trim().to_string()).collect()),
            "--levels" => {
                o.levels = value
                    .split(',')
                    .map(|l| {
                        l.trim()
                            .parse::<u32>()
                            .ok()
                            .filter(|d| *d <= 9)
                            .unwrap_or_else(|| fail(format!("--levels: `{l}` is not a depth from 0 to 9")))
                    })
                    .collect();
            }
            _ => fail(format!("unknown argument `{w}` for --trade (see --trade --help)")),
        }
        i += 2;
    }
    if !o.modes.contains(&Mode::DEFAULT) {
        // the ratios and the plot are relative to softgl's default
        o.modes.insert(0, Mode::DEFAULT);
    }
    if o.plot.is_none() {
        o.plot = o.write.as_ref().map(|w| {
            w.parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(Path::new("."))
                .join("images")
                .join("trade.svg")
        });
    }
    o
}

/// A scene of the report.
struct TradeScene {
    name: String,
    about: String,
    source: &'static str,
    args: Vec<String>,
    /// It enables lighting: the shading and specular options apply.
    lit: bool,
    /// The lit sphere's subdivision depth (it has an analytic truth).
    level: Option<u32>,
}

fn trade_scenes(o: &TradeOptions) -> Vec<TradeScene> {
    let mut v = Vec::new();
    // (calls draws nothing: no picture to compare.)
    for s in SCENES
        .iter()
        .filter(|s| !s.process && s.args.is_empty() && s.name != "calls")
    {
        let text = std::fs::read_to_string(Path::new(CRATE_ROOT).join(s.source)).unwrap_or_default();
        v.push(TradeScene {
            name: s.name.to_string(),
            about: s.about.to_string(),
            source: s.source,
            args: Vec::new(),
            lit: text.contains("glEnable(GL_LIGHTING)"),
            level: None,
        });
    }
    for &d in &o.levels {
        v.push(TradeScene {
            name: format!("lit_sphere-d{d}"),
            about: format!(
                "the lit sphere subdivided {d} times ({} triangles), two lights, 512×512",
                4u64 << (2 * d)
            ),
            source: "bench/lit_sphere.c",
            args: vec!["-d".to_string(), d.to_string()],
            lit: true,
            level: Some(d),
        });
    }
    if let Some(names) = &o.scenes {
        for n in names {
            if !v
                .iter()
                .any(|s| &s.name == n || (n == "lit_sphere" && s.level.is_some()))
            {
                fail(format!("no scene `{n}` for --trade (see --trade --help)"));
            }
        }
        v.retain(|s| {
            names
                .iter()
                .any(|n| *n == s.name || (n == "lit_sphere" && s.level.is_some()))
        });
    }
    v
}

/// The subjects a scene is drawn by: every mode where it applies, and Mesa.
fn subjects(scene: &TradeScene, modes: &[Mode]) -> Vec<Subject> {
    modes
        .iter()
        .filter(|m| scene.lit || m.opengl())
        .map(|m| Subject::Softgl(*m))
        .chain(MESA.iter().map(|i| Subject::Mesa(*i)))
        .collect()
}

/// What the runs of one scene by one subject gave.
#[derive(Default)]
struct Cell {
    cpu: Vec<f64>,
    image: Option<RgbaImage>,
    stdout: String,
    failure: Option<String>,
}

impl Cell {
    fn time(&self) -> Option<f64> {
        (self.failure.is_none() && !self.cpu.is_empty()).then(|| median(&self.cpu))
    }
}

type Cells = BTreeMap<(usize, Subject), Cell>;

fn run_scenes(scenes: &[TradeScene], exes: &BTreeMap<&str, PathBuf>, o: &TradeOptions, work: &Path) -> Cells {
    let progress = std::io::stderr().is_terminal();
    let mut cells = Cells::new();
    for rep in 0..o.repeat {
        for (si, scene) in scenes.iter().enumerate() {
            for subject in subjects(scene, &o.modes) {
                // softpipe is 5 to 20 times slower: one run, for its picture
                if subject == Subject::Mesa(Impl::Softpipe) && rep > 0 {
                    continue;
                }
                let cell = cells.entry((si, subject)).or_default();
                if cell.failure.is_some() {
                    continue;
                }
                if progress {
                    eprint!(
                        "\rsoftgl-bench: trade {}/{}: {:<16} {:<28}",
                        rep + 1,
                        o.repeat,
                        scene.name,
                        subject.label()
                    );
                }
                let mut cmd = Command::new(&exes[scene.source]);
                subject.configure(&mut cmd, false);
                cmd.args(&scene.args).arg("-f").arg(o.frames.to_string());
                let image = work.join("picture.pam");
                if rep == 0 {
                    let _ = std::fs::remove_file(&image);
                    cmd.arg("-o").arg(&image);
                }
                match timed_run(cmd, o.timeout) {
                    Ok(run) => {
                        if let Subject::Softgl(m) = subject
                            && let Err(e) = m.check_renderer(&run.stdout)
                        {
                            cell.failure = Some(e);
                            continue;
                        }
                        cell.cpu.extend(run.cpu);
                        if rep == 0 {
                            match compare::read_image(&image) {
                                Ok(img) => cell.image = Some(img),
                                Err(e) => cell.failure = Some(format!("no picture: {e}")),
                            }
                            cell.stdout = run.stdout;
                        }
                    }
                    Err(e) => cell.failure = Some(e),
                }
            }
        }
    }
    if progress {
        eprintln!();
    }
    cells
}

/// Pixels off by more than 2/255, pooled over several comparisons, with the
/// largest difference and the PSNR of all their pixels together.
#[derive(Clone, Copy, Debug, Default)]
struct Pooled {
    pixels: u64,
    over_2: u64,
    max: u8,
    /// Σ mean squared difference × pixels.
    sq: f64,
    count: usize,
}

impl Pooled {
    fn add(&mut self, m: &Metrics) {
        self.pixels += m.pixels;
        self.over_2 += m.over_2;
        self.max = self.max.max(m.max_diff);
        let mse = if m.psnr.is_finite() {
            255.0 * 255.0 / 10f64.powf(m.psnr / 10.0)
        } else {
            0.0
        };
        self.sq += mse * m.pixels as f64;
        self.count += 1;
    }

    fn share(&self) -> String {
        if self.pixels == 0 {
            "–".to_string()
        } else {
            format!("{:.3}%", 100.0 * self.over_2 as f64 / self.pixels as f64)
        }
    }

    fn psnr(&self) -> f64 {
        if self.pixels == 0 {
            f64::NAN
        } else if self.sq == 0.0 {
            f64::INFINITY
        } else {
            10.0 * (255.0 * 255.0 / (self.sq / self.pixels as f64)).log10()
        }
    }
}

fn psnr_text(p: f64) -> String {
    if p.is_nan() {
        "–".to_string()
    } else {
        compare::format_psnr(p)
    }
}

/// The comparisons with Mesa and with the truth, made from the cells.
struct Errors {
    /// (scene, subject, Mesa driver) → metrics (softgl's modes, and softpipe
    /// against llvmpipe).
    mesa: BTreeMap<(usize, Subject, Impl), Metrics>,
    /// (scene, subject) → error against the analytic sphere.
    truth: BTreeMap<(usize, Subject), truth::Error>,
    /// Why a truth could not be made for a scene.
    truth_failures: BTreeMap<usize, String>,
}

fn errors(scenes: &[TradeScene], cells: &Cells, modes: &[Mode]) -> Errors {
    let mut e = Errors {
        mesa: BTreeMap::new(),
        truth: BTreeMap::new(),
        truth_failures: BTreeMap::new(),
    };
    let image = |si: usize, s: Subject| cells.get(&(si, s)).filter(|c| c.failure.is_none())?.image.as_ref();
    for (si, scene) in scenes.iter().enumerate() {
        let all = subjects(scene, modes);
        for &subject in &all {
            let Some(img) = image(si, subject) else { continue };
            for driver in MESA {
                if subject == Subject::Mesa(driver) {
                    continue;
                }
                if subject == Subject::Mesa(Impl::Llvmpipe1) {
                    continue; // softpipe against llvmpipe is kept once
                }
                if let Some(reference) = image(si, Subject::Mesa(driver))
                    && let Ok(m) = compare::compare(reference, img, Options::default())
                {
                    e.mesa.insert((si, subject, driver), m);
                }
            }
        }
        if scene.level.is_none() {
            continue;
        }
        let Some(params) = all
            .iter()
            .filter_map(|s| cells.get(&(si, *s)))
            .find(|c| c.failure.is_none() && c.stdout.contains("# param "))
        else {
            e.truth_failures.insert(si, "no run printed the scene".to_string());
            continue;
        };
        let parsed = match truth::parse_scene(&params.stdout) {
            Ok(p) => p,
            Err(why) => {
                e.truth_failures.insert(si, why);
                continue;
            }
        };
        let mut truths: BTreeMap<bool, truth::Truth> = BTreeMap::new();
        for &subject in &all {
            let Some(img) = image(si, subject) else { continue };
            let specular = match subject {
                Subject::Softgl(m) => m.truth(),
                Subject::Mesa(_) => Specular::Blinn,
            };
            let t = truths
                .entry(specular == Specular::Phong)
                .or_insert_with(|| truth::render(&parsed, specular));
            match truth::compare(t, img.width(), img.height(), img.as_raw()) {
                Ok(err) => {
                    e.truth.insert((si, subject), err);
                }
                Err(why) => {
                    e.truth_failures.insert(si, why);
                }
            }
        }
    }
    e
}

/// Allowed share (percent) of pixels off by more than 2/255 and largest
/// difference, against llvmpipe and against softpipe (`None`: not compared).
type Allowance = [Option<(f64, u8)>; 2];

/// Reads `c_tests/tolerances.txt`: `program llvm% llvm-max soft% soft-max`.
fn tolerances(text: &str) -> BTreeMap<String, Allowance> {
    let mut map = BTreeMap::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 5 {
            continue;
        }
        let one = |pct: &str, max: &str| Some((pct.parse::<f64>().ok()?, max.parse::<u8>().ok()?));
        map.insert(f[0].to_string(), [one(f[1], f[2]), one(f[3], f[4])]);
    }
    map
}

fn within(m: &Metrics, allowance: Option<(f64, u8)>) -> Option<bool> {
    let (pct, max) = allowance?;
    Some(100.0 * m.share_over_2() <= pct + 1e-9 && m.max_diff <= max)
}

/// The C corpus rendered in every mode and on Mesa.
struct Corpus {
    programs: Vec<String>,
    allowances: BTreeMap<String, Allowance>,
    /// (program, mode) → against llvmpipe and against softpipe (RGBA).
    results: BTreeMap<(usize, Mode), Result<[Metrics; 2], String>>,
}

fn run_corpus(o: &TradeOptions, libdir: &Path, include: &Path, work: &Path) -> Corpus {
    let dir = Path::new(CRATE_ROOT).join("c_tests").join("render");
    let mut sources: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| fail(format!("cannot read {}: {e}", dir.display())))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    sources.sort();
    let programs: Vec<String> = sources
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    let allowances = tolerances(
        &std::fs::read_to_string(Path::new(CRATE_ROOT).join("c_tests").join("tolerances.txt")).unwrap_or_default(),
    );
    let corpus_dir = work.join("corpus");
    std::fs::create_dir_all(&corpus_dir)
        .unwrap_or_else(|e| fail(format!("cannot create {}: {e}", corpus_dir.display())));
    let progress = std::io::stderr().is_terminal();
    let built: Vec<Result<PathBuf, String>> = parallel_map(&sources, o.jobs, |source| {
        let exe = corpus_dir.join(source.file_stem().unwrap());
        build(source, &exe, libdir, include, CORPUS_LIBS).map(|()| exe)
    });
    // one job per picture: each program on Mesa's two drivers and in each mode
    let mut jobs: Vec<(usize, Subject)> = Vec::new();
    for pi in 0..programs.len() {
        for d in MESA {
            jobs.push((pi, Subject::Mesa(d)));
        }
        for m in &o.modes {
            jobs.push((pi, Subject::Softgl(*m)));
        }
    }
    let done = AtomicUsize::new(0);
    let pictures: Vec<Result<RgbaImage, String>> = parallel_map(&jobs, o.jobs, |&(pi, subject)| {
        let exe = built[pi]
            .as_ref()
            .map_err(|e| e.lines().next().unwrap_or("").to_string())?;
        let n = done.fetch_add(1, Ordering::Relaxed);
        if progress {
            eprint!("\rsoftgl-bench: corpus {}/{}   ", n + 1, jobs.len());
        }
        let out = corpus_dir.join(format!("{}-{n}.pam", programs[pi]));
        let mut cmd = Command::new(exe);
        subject.configure(&mut cmd, true);
        cmd.arg(&out);
        let m = crate::process::run(cmd, o.timeout.min(Duration::from_secs(120))).map_err(|e| e.to_string())?;
        if !m.success() {
            return Err(format!("{}: {}", subject.label(), m.failure()));
        }
        let img = compare::read_image(&out).map_err(|e| format!("{}: no picture: {e}", subject.label()));
        let _ = std::fs::remove_file(&out);
        img
    });
    if progress {
        eprintln!();
    }
    let picture = |pi: usize, s: Subject| {
        jobs.iter()
            .position(|j| *j == (pi, s))
            .map(|at| &pictures[at])
            .expect("every picture was a job")
    };
    let mut results = BTreeMap::new();
    for pi in 0..programs.len() {
        for m in &o.modes {
            let r = (|| {
                let mine = picture(pi, Subject::Softgl(*m)).as_ref().map_err(Clone::clone)?;
                let mut out = Vec::new();
                for d in MESA {
                    let reference = picture(pi, Subject::Mesa(d)).as_ref().map_err(Clone::clone)?;
                    out.push(compare::compare(reference, mine, Options::with_alpha()).map_err(|e| e.to_string())?);
                }
                Ok([out[0], out[1]])
            })();
            results.insert((pi, *m), r);
        }
    }
    Corpus {
        programs,
        allowances,
        results,
    }
}

/// Per mode, what the corpus gives.
#[derive(Default)]
struct CorpusSummary {
    compared: usize,
    /// Within the recorded tolerance, of those with one: per driver.
    within: [usize; 2],
    with_allowance: [usize; 2],
    pooled: [Pooled; 2],
    /// Programs outside their tolerance against llvmpipe.
    outside: Vec<String>,
    failed: Vec<String>,
}

fn corpus_summary(c: &Corpus, mode: Mode) -> CorpusSummary {
    let mut s = CorpusSummary::default();
    for (pi, name) in c.programs.iter().enumerate() {
        match c.results.get(&(pi, mode)) {
            Some(Ok(metrics)) => {
                s.compared += 1;
                for d in 0..2 {
                    s.pooled[d].add(&metrics[d]);
                    let allowance = c.allowances.get(name).and_then(|a| a[d]);
                    if let Some(ok) = within(&metrics[d], allowance) {
                        s.with_allowance[d] += 1;
                        if ok {
                            s.within[d] += 1;
                        } else if d == 0 {
                            s.outside.push(name.clone());
                        }
                    }
                }
            }
            Some(Err(_)) | None => s.failed.push(name.clone()),
        }
    }
    s
}

/// Geometric mean of the ratios of `subject`'s CPU time to softgl's
/// default over the scenes where both ran; and how many those were.
fn time_ratio(scenes: &[TradeScene], cells: &Cells, subject: Subject) -> Option<(f64, usize)> {
    let mut logs = Vec::new();
    for si in 0..scenes.len() {
        let t = cells.get(&(si, subject)).and_then(Cell::time);
        let base = cells.get(&(si, Subject::Softgl(Mode::DEFAULT))).and_then(Cell::time);
        if let (Some(t), Some(b)) = (t, base)
            && t > 0.0
            && b > 0.0
        {
            logs.push((t / b).ln());
        }
    }
    (!logs.is_empty()).then(|| ((logs.iter().sum::<f64>() / logs.len() as f64).exp(), logs.len()))
}

/// Every subject that appears in the report, softgl's modes first.
fn all_subjects(modes: &[Mode]) -> Vec<Subject> {
    modes
        .iter()
        .map(|m| Subject::Softgl(*m))
        .chain(MESA.iter().map(|i| Subject::Mesa(*i)))
        .collect()
}

fn subject_cell(subject: Subject) -> String {
    match subject {
        Subject::Softgl(m) if m == Mode::DEFAULT => format!("**{}** (default)", m.label()),
        Subject::Softgl(m) => m.label(),
        Subject::Mesa(i) => format!("Mesa {}", i.title()),
    }
}

struct Report<'a> {
    o: &'a TradeOptions,
    scenes: &'a [TradeScene],
    cells: &'a Cells,
    errors: &'a Errors,
    corpus: Option<&'a Corpus>,
    toggles: Option<&'a toggles::Toggles>,
}

impl Report<'_> {
    fn truth_scenes(&self) -> Vec<usize> {
        (0..self.scenes.len())
            .filter(|&i| self.scenes[i].level.is_some())
            .collect()
    }

    fn markdown(&self, plot: Option<&str>) -> String {
        let mut s = String::new();
        let o = self.o;
        let subjects = all_subjects(&o.modes);
        let truth_scenes = self.truth_scenes();

        let _ = writeln!(s, "Scenes:\n");
        for scene in self.scenes {
            let lit = if scene.lit {
                ""
            } else {
                " (no lighting: quality modes only)"
            };
            let _ = writeln!(s, "- **{}**: {}{lit}", scene.name, scene.about);
        }

        // the summary
        let finest = truth_scenes.last().copied();
        let _ = writeln!(s, "\n### Summary\n");
        let _ = writeln!(
            s,
            "CPU time: median ms per frame{}, and the geometric mean over the scenes of the ratio to softgl's default. Error against the true sphere: mean absolute difference over red, green and blue of the pixels both pictures cover, in 1/255. Against Mesa: share of pixels off by more than 2/255, the median over the scenes (on fill_rate the two Mesa drivers themselves are 98% apart: they split its four-coloured quads along different diagonals); corpus: programs of c_tests/render within their recorded tolerances.\n",
            finest.map_or(String::new(), |f| format!(" of {}", self.scenes[f].name))
        );
        s.push_str("| mode |");
        if let Some(f) = finest {
            let _ = write!(s, " CPU ms, {} |", self.scenes[f].name);
        }
        s.push_str(" CPU time vs default |");
        for &ti in &truth_scenes {
            let _ = write!(s, " vs true sphere, {} |", self.scenes[ti].name);
        }
        s.push_str(" scenes vs llvmpipe >2/255 (median) | scenes vs softpipe >2/255 (median) |");
        if self.corpus.is_some() {
            s.push_str(" corpus within tolerance (llvmpipe / softpipe) |");
        }
        s.push_str("\n|---|");
        let columns = usize::from(finest.is_some()) + 1 + truth_scenes.len() + 2 + usize::from(self.corpus.is_some());
        for _ in 0..columns {
            s.push_str("---:|");
        }
        s.push('\n');
        for &subject in &subjects {
            let _ = write!(s, "| {} |", subject_cell(subject));
            if let Some(f) = finest {
                let t = self.cells.get(&(f, subject)).and_then(Cell::time);
                let _ = write!(s, " {} |", t.map_or("–".to_string(), ms));
            }
            let ratio = time_ratio(self.scenes, self.cells, subject);
            let _ = write!(
                s,
                " {} |",
                ratio.map_or("–".to_string(), |(r, n)| format!("{r:.2}× ({n})"))
            );
            for &ti in &truth_scenes {
                let e = self.errors.truth.get(&(ti, subject));
                let _ = write!(s, " {} |", e.map_or("–".to_string(), |e| format!("{:.3}", e.mean_abs)));
            }
            for driver in MESA {
                let shares: Vec<f64> = (0..self.scenes.len())
                    .filter_map(|si| self.errors.mesa.get(&(si, subject, driver)))
                    .map(|m| 100.0 * m.share_over_2())
                    .collect();
                let cell = if subject == Subject::Mesa(driver) {
                    "(reference)".to_string()
                } else if shares.is_empty() {
                    "–".to_string()
                } else {
                    format!("{:.3}%", median(&shares))
                };
                let _ = write!(s, " {cell} |");
            }
            if let Some(c) = self.corpus {
                match subject {
                    Subject::Softgl(m) => {
                        let cs = corpus_summary(c, m);
                        let _ = write!(s, " {} / {} of {} |", cs.within[0], cs.within[1], cs.with_allowance[0]);
                    }
                    Subject::Mesa(_) => s.push_str(" – |"),
                }
            }
            s.push('\n');
        }
        if let Some(svg) = plot {
            let _ = writeln!(s, "\n![CPU time against the error of the lit sphere]({svg})");
        }

        // time per scene
        let _ = writeln!(
            s,
            "\n### CPU time per scene\n\nms per frame: the median over every frame but the first of each of {} runs of {} frames (softpipe: one run). Rows without a value: the shading and specular options do not apply to scenes without lighting.\n",
            o.repeat, o.frames
        );
        s.push_str("| mode |");
        for scene in self.scenes {
            let _ = write!(s, " {} |", scene.name);
        }
        s.push_str("\n|---|");
        for _ in self.scenes {
            s.push_str("---:|");
        }
        s.push('\n');
        for &subject in &subjects {
            let _ = write!(s, "| {} |", subject_cell(subject));
            for si in 0..self.scenes.len() {
                let cell = match self.cells.get(&(si, subject)) {
                    Some(c) if c.failure.is_some() => format!("failed: {}", c.failure.as_deref().unwrap_or("")),
                    Some(c) => c.time().map_or("–".to_string(), ms),
                    None => "–".to_string(),
                };
                let _ = write!(s, " {} |", cell.replace('|', "\\|"));
            }
            s.push('\n');
        }

        // the analytic sphere
        if !truth_scenes.is_empty() {
            let _ = writeln!(
                s,
                "\n### Against the true sphere\n\nThe lit sphere against the exact picture of a true sphere under the same lights, computed per pixel centre in double precision (softgl-bench's `truth.rs`, independent of softgl's pipeline): Blinn's specular term for the `blinn` modes and for Mesa, Phong's (v·r)^s for the `phong` ones. Compared: the pixels both pictures cover; the facets lie inside the true sphere, so a ring of silhouette pixels is covered by the true sphere only and left out (counts below). Per cell: mean absolute difference / largest difference (1/255) / PSNR (dB).\n"
            );
            s.push_str("| mode |");
            for &ti in &truth_scenes {
                let _ = write!(s, " {} |", self.scenes[ti].name);
            }
            s.push_str("\n|---|");
            for _ in &truth_scenes {
                s.push_str("---:|");
            }
            s.push('\n');
            for &subject in &subjects {
                let _ = write!(s, "| {} |", subject_cell(subject));
                for &ti in &truth_scenes {
                    let cell = self.errors.truth.get(&(ti, subject)).map_or("–".to_string(), |e| {
                        format!("{:.3} / {} / {}", e.mean_abs, e.max, psnr_text(e.psnr))
                    });
                    let _ = write!(s, " {cell} |");
                }
                s.push('\n');
            }
            s.push('\n');
            for &ti in &truth_scenes {
                if let Some(why) = self.errors.truth_failures.get(&ti) {
                    let _ = writeln!(s, "- {}: no comparison: {why}", self.scenes[ti].name);
                    continue;
                }
                let counts: Vec<&truth::Error> = subjects
                    .iter()
                    .filter_map(|subject| self.errors.truth.get(&(ti, *subject)))
                    .collect();
                let Some(default) = self
                    .errors
                    .truth
                    .get(&(ti, Subject::Softgl(Mode::DEFAULT)))
                    .or(counts.first().copied())
                else {
                    continue;
                };
                let range = |f: fn(&truth::Error) -> u64| {
                    let (lo, hi) = counts
                        .iter()
                        .map(|e| f(e))
                        .fold((u64::MAX, 0), |(a, b), v| (a.min(v), b.max(v)));
                    if lo == hi {
                        lo.to_string()
                    } else {
                        format!("{lo}–{hi}")
                    }
                };
                let _ = writeln!(
                    s,
                    "- {}: {} pixels compared (softgl's default); left out: {} covered by the true sphere only, {} by the picture only ({} and {} over all rows)",
                    self.scenes[ti].name,
                    default.compared,
                    default.truth_only,
                    default.render_only,
                    range(|e| e.truth_only),
                    range(|e| e.render_only)
                );
            }
        }

        // Mesa, per scene
        for driver in MESA {
            let _ = writeln!(
                s,
                "\n### Against Mesa {} on the scenes\n\nThe last frame of each scene, red, green and blue: share of pixels off by more than 2/255 / largest difference / PSNR (dB).\n",
                driver.title()
            );
            s.push_str("| mode |");
            for scene in self.scenes {
                let _ = write!(s, " {} |", scene.name);
            }
            s.push_str("\n|---|");
            for _ in self.scenes {
                s.push_str("---:|");
            }
            s.push('\n');
            for &subject in &subjects {
                if subject == Subject::Mesa(driver) || subject == Subject::Mesa(Impl::Llvmpipe1) {
                    continue;
                }
                let _ = write!(s, "| {} |", subject_cell(subject));
                for si in 0..self.scenes.len() {
                    let cell = self
                        .errors
                        .mesa
                        .get(&(si, subject, driver))
                        .map_or("–".to_string(), |m| {
                            format!(
                                "{:.3}% / {} / {}",
                                100.0 * m.share_over_2(),
                                m.max_diff,
                                compare::format_psnr(m.psnr)
                            )
                        });
                    let _ = write!(s, " {cell} |");
                }
                s.push('\n');
            }
        }

        // the corpus
        if let Some(c) = self.corpus {
            let _ = writeln!(
                s,
                "\n### The C corpus against Mesa\n\nThe {} programs of c_tests/render, RGBA, each against llvmpipe and softpipe: how many stay within their tolerance of c_tests/tolerances.txt (what `cargo test --test conformance` holds the default to), and pooled over all their pixels the share off by more than 2/255, the largest difference and the PSNR.\n",
                c.programs.len()
            );
            s.push_str("| mode | within tolerance, llvmpipe | >2/255 | max | PSNR | within tolerance, softpipe | >2/255 | max | PSNR | outside their tolerance against llvmpipe |\n");
            s.push_str("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
            for m in &o.modes {
                let cs = corpus_summary(c, *m);
                let _ = write!(s, "| {} |", subject_cell(Subject::Softgl(*m)));
                for d in 0..2 {
                    let p = &cs.pooled[d];
                    let _ = write!(
                        s,
                        " {} of {} | {} | {} | {} |",
                        cs.within[d],
                        cs.with_allowance[d],
                        p.share(),
                        p.max,
                        psnr_text(p.psnr())
                    );
                }
                let mut notes = cs.outside.join(", ");
                if !cs.failed.is_empty() {
                    let _ = write!(
                        notes,
                        "{}failed: {}",
                        if notes.is_empty() { "" } else { "; " },
                        cs.failed.join(", ")
                    );
                }
                let _ = writeln!(s, " {} |", if notes.is_empty() { "–".to_string() } else { notes });
            }
        }

        if let Some(t) = self.toggles {
            let _ = writeln!(s, "\n### Feature toggles (softgl's default mode)\n");
            s.push_str(&toggles::table(t));
        }
        s
    }

    /// Time against error on the lit sphere at one depth: a point per mode
    /// and for Mesa's drivers.
    fn plot(&self, at: usize) -> String {
        let scene = &self.scenes[at];
        let mut groups: Vec<Series> = vec![
            Series {
                name: "softgl, OpenGL's lighting (Gouraud, Blinn)".to_string(),
                colour: "#1f77b4",
                points: Vec::new(),
            },
            Series {
                name: "softgl, per-fragment (Phong) shading".to_string(),
                colour: "#ff7f0e",
                points: Vec::new(),
            },
            Series {
                name: "softgl, Phong's specular (v·r)^s, against its own truth".to_string(),
                colour: "#2ca02c",
                points: Vec::new(),
            },
            Series {
                name: "softgl, per-fragment shading with Phong's specular".to_string(),
                colour: "#9467bd",
                points: Vec::new(),
            },
            Series {
                name: "Mesa".to_string(),
                colour: "#b0b0b0",
                points: Vec::new(),
            },
        ];
        for subject in all_subjects(&self.o.modes) {
            let (Some(t), Some(e)) = (
                self.cells.get(&(at, subject)).and_then(Cell::time),
                self.errors.truth.get(&(at, subject)),
            ) else {
                continue;
            };
            let (group, label) = match subject {
                Subject::Softgl(m) => (
                    usize::from(m.shading == "phong") + 2 * usize::from(m.specular == "phong"),
                    m.quality.to_string(),
                ),
                Subject::Mesa(i) => (4, i.name().trim_end_matches("-1").to_string()),
            };
            groups[group].points.push((label, t, e.mean_abs));
        }
        groups.retain(|g| !g.points.is_empty());
        let times: Vec<f64> = groups.iter().flat_map(|g| g.points.iter().map(|p| p.1)).collect();
        let (lo, hi) = times
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &t| (a.min(t), b.max(t)));
        let title = format!("Speed versus accuracy: {}", scene.name);
        Plot {
            title: &title,
            x_label: "CPU ms per frame (median)",
            y_label: "mean abs. error vs the true sphere (1/255)",
            log_x: lo > 0.0 && hi / lo > 4.0,
            series: groups,
        }
        .svg()
    }
}

pub fn main(words: &[String]) -> ! {
    let o = parse_args(words);
    let (libdir, include) = locate();
    crate::check_mesa(&MESA, o.corpus);
    if cfg!(debug_assertions) {
        eprintln!(
            "softgl-bench: note: this is a debug build, and so is the softgl it measures; use `cargo run --release --bin softgl-bench` for numbers"
        );
    }
    let scenes = trade_scenes(&o);
    let work = std::env::temp_dir().join(format!("softgl-bench-trade-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", work.display())));
    let mut exes: BTreeMap<&str, PathBuf> = BTreeMap::new();
    for scene in &scenes {
        if exes.contains_key(scene.source) {
            continue;
        }
        let source = Path::new(CRATE_ROOT).join(scene.source);
        let exe = work.join(source.file_stem().unwrap());
        if let Err(e) = build(&source, &exe, &libdir, &include, OSMESA_LIBS) {
            let _ = std::fs::remove_dir_all(&work);
            eprintln!("{e}");
            fail("a scene did not compile");
        }
        exes.insert(scene.source, exe);
    }

    let version = crate::softgl_version();
    let load_before = crate::load_average();
    let cells = run_scenes(&scenes, &exes, &o, &work);
    let errors = errors(&scenes, &cells, &o.modes);
    let corpus = o.corpus.then(|| run_corpus(&o, &libdir, &include, &work));
    let toggles = o.toggles.then(|| {
        let exe = toggles::build_scene(&work, &libdir, &include);
        toggles::measure(&exe, &[Impl::Softgl, Impl::Llvmpipe1], o.repeat, o.frames, o.timeout)
    });
    let load_after = crate::load_average();
    let _ = std::fs::remove_dir_all(&work);

    let report = Report {
        o: &o,
        scenes: &scenes,
        cells: &cells,
        errors: &errors,
        corpus: corpus.as_ref(),
        toggles: toggles.as_ref(),
    };
    // the plot shows the middle depth: coarse enough for the facets to show
    let truth_scenes = report.truth_scenes();
    let plot_scene = truth_scenes.get(truth_scenes.len().saturating_sub(1) / 2).copied();
    let plot_link = match (&o.plot, plot_scene) {
        (Some(path), Some(at)) => {
            if let Some(dir) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", dir.display())));
            }
            std::fs::write(path, report.plot(at))
                .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", path.display())));
            eprintln!("softgl-bench: plot written to {}", path.display());
            Some(relative_link(path, o.write.as_deref()))
        }
        _ => None,
    };
    let body = report.markdown(plot_link.as_deref());
    println!("{body}");
    if let Some(path) = &o.write {
        let command = std::iter::once("--trade".to_string())
            .chain(words.iter().cloned())
            .collect::<Vec<_>>()
            .join(" ");
        let section = format!(
            "{BEGIN}\n\nCommand: `cargo run --release --bin softgl-bench -- {command}`\n\nMachine: {}; softgl {version}; Mesa {} (Debian libosmesa6); load average {load_before} before, {load_after} after{}.\n\n{body}\n{END}\n",
            crate::machine(),
            crate::mesa_version(),
            if cfg!(debug_assertions) {
                "; **debug build**"
            } else {
                ""
            }
        );
        crate::write_section(path, BEGIN, END, &section);
        eprintln!("softgl-bench: report written to {}", path.display());
    }
    let failed = cells.values().any(|c| c.failure.is_some())
        || !errors.truth_failures.is_empty()
        || corpus.as_ref().is_some_and(|c| c.results.values().any(|r| r.is_err()))
        || toggles.as_ref().is_some_and(|t| !t.failures.is_empty());
    std::process::exit(if failed { 1 } else { 0 });
}

/// `path` as a link from the Markdown file `from` (or as given without one).
fn relative_link(path: &Path, from: Option<&Path>) -> String {
    let Some(from) = from else {
        return path.display().to_string();
    };
    let abs = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let base = abs(from
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new(".")));
    let path = abs(path);
    let common = path
        .components()
        .zip(base.components())
        .take_while(|(a, b)| a == b)
        .count();
    let mut rel = PathBuf::new();
    for _ in base.components().skip(common) {
        rel.push("..");
    }
    for c in path.components().skip(common) {
        rel.push(c);
    }
    rel.display().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modes_parse_and_count() {
        let all = Mode::all();
        assert_eq!(all.len(), 12);
        assert_eq!(all[..3].iter().filter(|m| m.opengl()).count(), 3);
        assert!(all.contains(&Mode::DEFAULT));
        assert_eq!(Mode::parse("exact").unwrap().label(), "exact/gouraud/blinn");
        assert_eq!(
            Mode::parse("fast/phong/phong"),
            Some(Mode {
                quality: "fast",
                shading: "phong",
                specular: "phong"
            })
        );
        for bad in ["", "best", "fast/phong", "fast/flat/blinn", "exact/phong/cook"] {
            assert_eq!(Mode::parse(bad), None, "{bad}");
        }
        assert_eq!(
            Mode::parse("conformant/gouraud/phong").unwrap().truth(),
            Specular::Phong
        );
    }

    #[test]
    fn tolerance_rows_are_read() {
        let t = tolerances("# header\narrays  0.5 255 0.8 255\nx 0.5 3 - - # no softpipe\nshort 1 2\n");
        assert_eq!(t["arrays"], [Some((0.5, 255)), Some((0.8, 255))]);
        assert_eq!(t["x"], [Some((0.5, 3)), None]);
        assert!(!t.contains_key("short"));
        let m = Metrics {
            pixels: 1000,
            differing: 10,
            over_2: 5,
            over_16: 0,
            max_diff: 3,
            mean_abs_diff: 0.1,
            psnr: 50.0,
        };
        assert_eq!(within(&m, Some((0.5, 3))), Some(true));
        assert_eq!(within(&m, Some((0.4, 3))), Some(false));
        assert_eq!(within(&m, Some((0.5, 2))), Some(false));
        assert_eq!(within(&m, None), None);
    }

    #[test]
    fn pooled_metrics_weigh_by_pixels() {
        let m = |pixels, over_2, psnr| Metrics {
            pixels,
            differing: over_2,
            over_2,
            over_16: 0,
            max_diff: 9,
            mean_abs_diff: 0.0,
            psnr,
        };
        let mut p = Pooled::default();
        p.add(&m(100, 10, f64::INFINITY));
        assert!(p.psnr().is_infinite());
        p.add(&m(300, 0, 20.0));
        assert_eq!(p.share(), "2.500%");
        // mse 650.25 on 300 of 400 pixels
        let expected = 10.0 * (255.0f64 * 255.0 / (650.25 * 300.0 / 400.0)).log10();
        assert!((p.psnr() - expected).abs() < 1e-9, "{}", p.psnr());
        assert!(Pooled::default().psnr().is_nan());
    }

    #[test]
    fn plot_links_are_relative_to_the_report() {
        assert_eq!(
            relative_link(Path::new("docs/images/trade.svg"), Some(Path::new("docs/trade.md"))),
            "images/trade.svg"
        );
        assert_eq!(relative_link(Path::new("x.svg"), None), "x.svg");
    }
}
