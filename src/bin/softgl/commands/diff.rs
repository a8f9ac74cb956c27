//! `softgl diff`: render one program on softgl and on Mesa's OSMesa and
//! compare the pictures pixel by pixel.
//!
//! The program is built once, against softgl, and run twice: as it is, and
//! with Mesa's OSMesa and GLU preloaded (the convention `--gl mesa` uses), so
//! that only the GL and GLU differ between the two runs: the GLUT layer, the
//! event script, the frames chosen and the PNG writing are the same code.
//! `softgl report` renders its corpora through the functions here too.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use softgl_harness::compare::{self, Histogram, Metrics, Options, RgbaImage};

use crate::args::{Arg, Args};
use crate::commands::demo;
use crate::commands::run::RunFlags;
use crate::error::{Failure, Result};
use crate::locate::Install;
use crate::runner::{self, BuildOptions, Gl, MesaDriver, Modes, Program};
use crate::tempdir::TempDir;

pub const HELP: &str = "\
usage: softgl diff PROG.c [more.c ...] [options] [-- program args]
       softgl diff ./binary [options] [-- program args]

Builds the program once against softgl and runs it twice: on softgl, and on
Mesa's OSMesa + GLU (preloaded, as `softgl run --gl mesa` does), with the same
headless GLUT, window size, event script and frames. Writes, per frame,
softgl.png, mesa.png and diff.png (a heat map of where they differ) into DIR
and prints how far apart the pictures are: pixels compared; the share of
pixels differing at all, by more than 2/255 and by more than 16/255 in any
channel; the largest channel difference; the mean absolute difference; PSNR.

options:
  --driver NAME       Mesa's llvmpipe (default) or softpipe
  --out DIR           where the images go (default diff-out/<name>/); with
                      several frames they are softgl-NNNN.png etc.
  --tolerance SPEC    the exit status says whether SPEC held for every frame:
                      comma-separated limits, each P%@T (at most P percent of
                      the pixels off by more than T/255 in some channel) or
                      N@T (at most N pixels so), e.g. 0.5%@2 or 0.5%@2,0@64
  --json              print the metrics as JSON instead of text
  --frames SPEC       last (default), first, all, or a list such as 1,3,5-7
  --events SCRIPT     the GLUT event script (or @FILE), as for softgl run
  --size WxH          force the initial window size
  --render NAME       take size, events and frames from the program's
                      `softgl-demo NAME:` line (`main`: its `softgl-demo:` line)
  --osmesa            the program uses OSMesa, not GLUT: it is linked with
                      -lOSMesa and must write its picture (PAM, PPM or PNG) to
                      the path it gets as its first argument
  --alpha             compare (and write) alpha too; default red, green, blue
  --quality MODE      softgl's quality for the softgl run: conformant
                      (default), fast or exact (Mesa's run is unchanged)
  --shading MODE      gouraud (default) or phong (per-fragment lighting), for
                      the softgl run
  --specular MODE     blinn (default, OpenGL's) or phong ((v.r)^s), for the
                      softgl run
  --strict            exit with status 6 when the program used anything
                      softgl does not implement yet (listed either way)
  --timeout SECS      time limit of each run (default 60)
  --cflags \"FLAGS\"    extra compiler words
  --keep              keep the build folder
  -v, --verbose       show the commands and the program's output
  -h, --help          this help

exit status: 0 the pictures were compared and the tolerance (if any) held;
5 the tolerance did not hold, or the two runs drew frames of different sizes
or different frames; 6 --strict and the program used what softgl does not
implement; 1 a run failed (crashed, exited non-zero, drew nothing);
2 bad usage; 3 compile failed; 4 something is missing (a compiler, softgl's
libraries, Mesa's libosmesa6 or libglu1-mesa).
";

/// Exit status when the pictures differ beyond the tolerance, in size, or in
/// the frames drawn.
pub const DIFFERENT: i32 = 5;

/// One limit of a tolerance: at most `limit` pixels off by more than
/// `threshold` in some channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    pub allowed: Allowed,
    pub threshold: u8,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Allowed {
    /// A share of the pixels compared, in percent.
    Percent(f64),
    /// A number of pixels.
    Pixels(u64),
}

/// `P%@T` and `N@T` limits joined by commas; it holds when every limit does.
#[derive(Clone, Debug, PartialEq)]
pub struct Tolerance {
    pub limits: Vec<Limit>,
}

impl Tolerance {
    pub fn parse(spec: &str) -> std::result::Result<Tolerance, String> {
        let bad = |why: &str| {
            format!("bad tolerance `{spec}`: {why}; use P%@T or N@T joined by commas, e.g. 0.5%@2 or 0.5%@2,0@64")
        };
        let mut limits = Vec::new();
        for item in spec.split(',') {
            let item = item.trim();
            let (amount, threshold) = item.split_once('@').ok_or_else(|| bad(&format!("`{item}` has no @")))?;
            let threshold: u8 = threshold
                .parse()
                .ok()
                .filter(|t| *t < 255)
                .ok_or_else(|| bad(&format!("the threshold `{threshold}` is not a whole number 0..254")))?;
            let allowed = if let Some(p) = amount.strip_suffix('%') {
                let p: f64 = p
                    .parse()
                    .ok()
                    .filter(|p: &f64| p.is_finite() && (0.0..=100.0).contains(p))
                    .ok_or_else(|| bad(&format!("`{amount}` is not a percentage 0..100")))?;
                Allowed::Percent(p)
            } else {
                Allowed::Pixels(
                    amount
                        .parse()
                        .map_err(|_| bad(&format!("`{amount}` is neither a percentage nor a pixel count")))?,
                )
            };
            limits.push(Limit { allowed, threshold });
        }
        Ok(Tolerance { limits })
    }

    /// The limits that `histogram` breaks, each said in words; empty when
    /// the tolerance holds.
    pub fn broken(&self, histogram: &Histogram) -> Vec<String> {
        let pixels = histogram.pixels();
        let mut broken = Vec::new();
        for limit in &self.limits {
            let over = histogram.over(limit.threshold);
            let held = match limit.allowed {
                // compared as counts, so that 0.5% of 40000 allows exactly 200
                Allowed::Percent(p) => over as f64 <= p / 100.0 * pixels as f64 + 1e-9,
                Allowed::Pixels(n) => over <= n,
            };
            if !held {
                broken.push(format!(
                    "{over} pixels ({:.3}%) off by more than {}, allowed {}",
                    percent(over, pixels),
                    limit.threshold,
                    match limit.allowed {
                        Allowed::Percent(p) => format!("{p}%"),
                        Allowed::Pixels(n) => n.to_string(),
                    }
                ));
            }
        }
        broken
    }
}

impl std::fmt::Display for Tolerance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let items: Vec<String> = self
            .limits
            .iter()
            .map(|l| match l.allowed {
                Allowed::Percent(p) => format!("{p}%@{}", l.threshold),
                Allowed::Pixels(n) => format!("{n}@{}", l.threshold),
            })
            .collect();
        f.write_str(&items.join(","))
    }
}

fn percent(count: u64, total: u64) -> f64 {
    if total == 0 {
        0.0
    } else {
        100.0 * count as f64 / total as f64
    }
}

/// Fails with the Debian package to install when one of Mesa's libraries is
/// missing.
pub fn check_mesa(libraries: &[(&str, &str)]) -> Result<()> {
    for (lib, package) in libraries {
        if !Path::new(lib).exists() {
            return Err(Failure::setup(format!(
                "comparing with Mesa needs Mesa's {lib}, which is missing: install the Debian package {package} (apt-get install {package})"
            )));
        }
    }
    Ok(())
}

/// Mesa's OSMesa and GLU, as the preload convention names them.
pub fn mesa_libraries() -> [(&'static str, &'static str); 2] {
    [
        (runner::MESA_OSMESA, runner::MESA_OSMESA_PACKAGE),
        (runner::MESA_GLU, runner::MESA_GLU_PACKAGE),
    ]
}

pub fn driver_name(driver: MesaDriver) -> &'static str {
    match driver {
        MesaDriver::Llvmpipe => "llvmpipe",
        MesaDriver::Softpipe => "softpipe",
    }
}

/// How a program is rendered, the same for every GL.
#[derive(Clone, Debug, Default)]
pub struct Setup {
    /// Size, frames, events, alpha, timeout, program arguments, verbosity.
    pub flags: RunFlags,
    /// An OSMesa program given its image path as its first argument.
    pub osmesa: bool,
    /// The folder the program runs in (default: the current one).
    pub cwd: Option<PathBuf>,
}

/// One frame a run drew.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The frame number GLUT gave it (1 for an OSMesa program's picture).
    pub number: u32,
    pub image: RgbaImage,
}

/// Runs `program` on `gl` and reads back every frame it wrote, in order.
/// `work` is a private folder for the run's files.
pub fn render(install: &Install, program: &Program, gl: Gl, setup: &Setup, work: &Path) -> Result<Vec<Frame>> {
    render_noting(install, program, gl, setup, work).map(|(frames, _)| frames)
}

/// [`render`], and what the program used that softgl does not implement.
pub fn render_noting(
    install: &Install,
    program: &Program,
    gl: Gl,
    setup: &Setup,
    work: &Path,
) -> Result<(Vec<Frame>, Vec<String>)> {
    let dir = work.join(gl.name());
    std::fs::create_dir_all(&dir).map_err(|e| Failure::setup(format!("cannot create {}: {e}", dir.display())))?;
    // the frame number is always in the name, so frames pair up by number
    let file = if setup.osmesa { "image.pam" } else { "frame-%04d.png" };
    let mut flags = setup.flags.clone();
    flags.gl = Some(gl);
    let mut options = flags.run_options(dir.join(file));
    options.output_arg = setup.osmesa;
    options.capture_output = !setup.flags.verbose;
    options.cwd = setup.cwd.clone();
    let outcome = runner::run(install, program, &options).map_err(|mut f| {
        f.message = format!("on {}: {}", gl_label(gl), f.message);
        f
    })?;
    let mut frames = Vec::new();
    for path in outcome.pngs {
        let number = if setup.osmesa {
            1
        } else {
            frame_number(&path).ok_or_else(|| {
                Failure::program(format!(
                    "{} wrote {}, which is not a frame file; is SOFTGL_OUTPUT overridden?",
                    program.stem,
                    path.display()
                ))
            })?
        };
        let image = compare::read_image(&path)
            .map_err(|e| Failure::program(format!("cannot read the picture {} wrote: {e}", program.stem)))?;
        frames.push(Frame { number, image });
    }
    frames.sort_by_key(|f| f.number);
    if setup.osmesa && frames.len() > 1 {
        return Err(Failure::program(format!(
            "{} wrote {} files; an OSMesa program writes one picture, to the path of its first argument",
            program.stem,
            frames.len()
        )));
    }
    Ok((frames, outcome.unimplemented))
}

/// `frame-0012.png` → 12.
fn frame_number(path: &Path) -> Option<u32> {
    let stem = path.file_stem()?.to_str()?;
    stem.strip_prefix("frame-")?.parse().ok()
}

/// How a GL is named in messages.
pub fn gl_label(gl: Gl) -> String {
    match gl {
        Gl::Softgl => "softgl".to_string(),
        Gl::Mesa(d) => format!("Mesa {}", driver_name(d)),
    }
}

/// A frame both runs drew, compared.
pub struct Compared {
    pub number: u32,
    pub softgl: RgbaImage,
    pub mesa: RgbaImage,
    /// Mesa is the reference; an error when the sizes differ.
    pub result: std::result::Result<(Metrics, Histogram), compare::CompareError>,
}

/// The comparison of two runs: frames both drew, and the frames only one drew.
pub struct Comparison {
    pub frames: Vec<Compared>,
    pub only_softgl: Vec<u32>,
    pub only_mesa: Vec<u32>,
}

/// Pairs the frames of two runs by number and compares each pair.
pub fn compare_runs(softgl: Vec<Frame>, mesa: Vec<Frame>, options: Options) -> Comparison {
    let only_softgl: Vec<u32> = softgl
        .iter()
        .map(|f| f.number)
        .filter(|n| !mesa.iter().any(|m| m.number == *n))
        .collect();
    let only_mesa: Vec<u32> = mesa
        .iter()
        .map(|f| f.number)
        .filter(|n| !softgl.iter().any(|s| s.number == *n))
        .collect();
    let mut mesa = mesa;
    let mut frames = Vec::new();
    for s in softgl {
        let Some(at) = mesa.iter().position(|m| m.number == s.number) else {
            continue;
        };
        let m = mesa.swap_remove(at);
        let result = compare::compare(&m.image, &s.image, options)
            .and_then(|metrics| Ok((metrics, compare::histogram(&m.image, &s.image, options)?)));
        frames.push(Compared {
            number: s.number,
            softgl: s.image,
            mesa: m.image,
            result,
        });
    }
    Comparison {
        frames,
        only_softgl,
        only_mesa,
    }
}

struct DiffOptions {
    setup: Setup,
    driver: MesaDriver,
    out: Option<PathBuf>,
    tolerance: Option<Tolerance>,
    json: bool,
    render: Option<String>,
}

pub fn main(mut args: Args) -> Result<i32> {
    let mut o = DiffOptions {
        setup: Setup::default(),
        driver: MesaDriver::Llvmpipe,
        out: None,
        tolerance: None,
        json: false,
        render: None,
    };
    let mut inputs: Vec<PathBuf> = Vec::new();
    while let Some(arg) = args.next_arg()? {
        match arg {
            Arg::Option(name) => match name.as_str() {
                "-h" | "--help" => {
                    print!("{HELP}");
                    return Ok(0);
                }
                "--driver" => {
                    let v = args.value(&name)?;
                    o.driver = match v.as_str() {
                        "llvmpipe" => MesaDriver::Llvmpipe,
                        "softpipe" => MesaDriver::Softpipe,
                        _ => {
                            return Err(Failure::usage(format!(
                                "unknown --driver `{v}`: use llvmpipe or softpipe"
                            )));
                        }
                    };
                }
                "--out" => o.out = Some(PathBuf::from(args.value(&name)?)),
                "--tolerance" => {
                    o.tolerance = Some(Tolerance::parse(&args.value(&name)?).map_err(Failure::usage)?);
                }
                "--json" => {
                    args.no_value(&name)?;
                    o.json = true;
                }
                "--render" => o.render = Some(args.value(&name)?),
                "--osmesa" => {
                    args.no_value(&name)?;
                    o.setup.osmesa = true;
                }
                "-o" | "--output" | "--gl" => {
                    return Err(Failure::usage(format!(
                        "softgl diff has no {name}: the images go to --out DIR, the Mesa driver is chosen with --driver"
                    )));
                }
                _ => {
                    if !o.setup.flags.take(&name, &mut args)? {
                        return Err(Failure::usage(format!(
                            "unknown option {name} for softgl diff (see softgl diff --help; program arguments go after --)"
                        )));
                    }
                }
            },
            Arg::Positional(p) => inputs.push(PathBuf::from(p)),
            Arg::Rest => o.setup.flags.program_args = args.rest(),
        }
    }
    if inputs.is_empty() {
        return Err(Failure::usage(
            "softgl diff needs a C source or a program (see softgl diff --help)",
        ));
    }
    if let Some(name) = &o.render {
        apply_render(&mut o.setup.flags, &inputs[0], name)?;
    }

    let install = Install::locate()?;
    check_mesa(&mesa_libraries())?;
    let program = build_program(&install, &inputs, &o.setup)?;
    let name = match o.render.as_deref() {
        None | Some("main") => program.stem.clone(),
        Some(r) => format!("{}-{r}", program.stem),
    };
    let out = o.out.clone().unwrap_or_else(|| Path::new("diff-out").join(&name));

    let work = TempDir::new("diff")
        .map_err(|e| Failure::setup(format!("cannot create a temporary folder: {e}; check TMPDIR")))?;
    let (softgl_frames, unimplemented) = render_noting(&install, &program, Gl::Softgl, &o.setup, work.path())?;
    let mesa_frames = render(&install, &program, Gl::Mesa(o.driver), &o.setup, work.path())?;
    let options = if o.setup.flags.alpha {
        Options::with_alpha()
    } else {
        Options::default()
    };
    let comparison = compare_runs(softgl_frames, mesa_frames, options);
    let files = write_images(&out, &comparison, options)?;
    let verdict = Verdict::of(&comparison, o.tolerance.as_ref());
    let report = Report {
        name: &name,
        driver: o.driver,
        alpha: o.setup.flags.alpha,
        out: &out,
        comparison: &comparison,
        files: &files,
        tolerance: o.tolerance.as_ref(),
        verdict: &verdict,
        modes: &o.setup.flags.modes,
        unimplemented: &unimplemented,
    };
    if o.json {
        print!("{}", report.json());
    } else {
        print!("{}", report.text());
    }
    if let Some(Err(failure)) = runner::unimplemented_verdict(&name, &unimplemented, o.setup.flags.strict) {
        return Err(failure);
    }
    Ok(if verdict.different() { DIFFERENT } else { 0 })
}

/// Builds the sources (adding -lOSMesa for an OSMesa program), or takes the
/// binary as it is.
pub fn build_program(install: &Install, inputs: &[PathBuf], setup: &Setup) -> Result<Program> {
    if runner::are_sources(inputs) {
        if let Some(note) = install.header_note() {
            eprintln!("softgl: note: {note}");
        }
        let mut cflags = setup.flags.cflags.clone();
        if setup.osmesa {
            cflags.push("-lOSMesa".to_string());
        }
        let build = BuildOptions {
            cflags,
            keep: setup.flags.keep,
            verbose: setup.flags.verbose,
            notes: true,
        };
        Program::build(install, inputs, &build)
    } else if inputs.len() == 1 {
        Program::existing(&inputs[0])
    } else {
        Err(Failure::usage(
            "give C sources, or one binary; the program's own arguments go after --",
        ))
    }
}

/// Fills in the flags of a `softgl-demo` line that the command line did not
/// give.
fn apply_render(flags: &mut RunFlags, source: &Path, name: &str) -> Result<()> {
    let text = std::fs::read_to_string(source).map_err(|e| {
        Failure::usage(format!(
            "--render needs the C source: cannot read {}: {e}",
            source.display()
        ))
    })?;
    let renders = demo::parse_metadata(&text)
        .map_err(|e| Failure::usage(format!("bad softgl-demo metadata in {}: {e}", source.display())))?;
    let wanted = (name != "main").then_some(name);
    let Some(render) = renders.iter().find(|r| r.suffix.as_deref() == wanted) else {
        let names: Vec<&str> = renders.iter().map(|r| r.suffix.as_deref().unwrap_or("main")).collect();
        return Err(Failure::usage(format!(
            "{} has no `softgl-demo {name}:` line; its renders are: {}",
            source.display(),
            names.join(", ")
        )));
    };
    let r = &render.flags;
    let fill = |mine: &mut Option<String>, theirs: &Option<String>| {
        if mine.is_none() {
            mine.clone_from(theirs);
        }
    };
    fill(&mut flags.size, &r.size);
    fill(&mut flags.frames, &r.frames);
    fill(&mut flags.events, &r.events);
    flags.alpha |= r.alpha;
    if flags.timeout.is_none() {
        flags.timeout = r.timeout;
    }
    if flags.program_args.is_empty() {
        flags.program_args.clone_from(&r.program_args);
    }
    Ok(())
}

/// The three files written for one frame.
pub struct FrameFiles {
    pub softgl: PathBuf,
    pub mesa: PathBuf,
    /// None when the sizes differ (no heat map).
    pub diff: Option<PathBuf>,
}

/// `softgl.png` for a single frame, `softgl-0003.png` with several.
fn image_name(kind: &str, number: u32, several: bool) -> String {
    if several {
        format!("{kind}-{number:04}.png")
    } else {
        format!("{kind}.png")
    }
}

/// True for the names `write_images` writes, which it removes first so that
/// files of an earlier run with other frames do not linger.
fn is_our_image(name: &str) -> bool {
    ["softgl", "mesa", "diff"].iter().any(|kind| {
        name.strip_prefix(kind).is_some_and(|rest| {
            rest == ".png"
                || rest
                    .strip_prefix('-')
                    .and_then(|r| r.strip_suffix(".png"))
                    .is_some_and(|n| n.len() >= 4 && n.bytes().all(|b| b.is_ascii_digit()))
        })
    })
}

fn write_images(out: &Path, comparison: &Comparison, options: Options) -> Result<Vec<FrameFiles>> {
    std::fs::create_dir_all(out).map_err(|e| Failure::setup(format!("cannot create {}: {e}", out.display())))?;
    if let Ok(entries) = std::fs::read_dir(out) {
        for entry in entries.flatten() {
            if entry.file_name().to_str().is_some_and(is_our_image) {
                let _ = std::fs::remove_file(entry.path());
            }
        }
    }
    let several = comparison.frames.len() > 1;
    let save = |img: &RgbaImage, path: &Path| {
        compare::write_png(img, path, options.alpha)
            .map_err(|e| Failure::setup(format!("cannot write {}: {e}", path.display())))
    };
    let mut files = Vec::new();
    for f in &comparison.frames {
        let softgl = out.join(image_name("softgl", f.number, several));
        let mesa = out.join(image_name("mesa", f.number, several));
        save(&f.softgl, &softgl)?;
        save(&f.mesa, &mesa)?;
        let diff = match compare::heat_map(&f.mesa, &f.softgl, options) {
            Ok(h) => {
                let path = out.join(image_name("diff", f.number, several));
                // the heat map is opaque: always RGB
                compare::write_png(&h, &path, false)
                    .map_err(|e| Failure::setup(format!("cannot write {}: {e}", path.display())))?;
                Some(path)
            }
            Err(_) => None,
        };
        files.push(FrameFiles { softgl, mesa, diff });
    }
    Ok(files)
}

/// What the comparison concluded.
struct Verdict {
    /// Per compared frame: the limits it broke (empty: held).
    broken: Vec<Vec<String>>,
    /// Frames whose sizes differ.
    size_mismatch: bool,
    /// Frames only one run drew.
    unmatched: bool,
}

impl Verdict {
    fn of(c: &Comparison, tolerance: Option<&Tolerance>) -> Verdict {
        let broken = c
            .frames
            .iter()
            .map(|f| match (&f.result, tolerance) {
                (Ok((_, h)), Some(t)) => t.broken(h),
                _ => Vec::new(),
            })
            .collect();
        Verdict {
            broken,
            size_mismatch: c.frames.iter().any(|f| f.result.is_err()),
            unmatched: !c.only_softgl.is_empty() || !c.only_mesa.is_empty(),
        }
    }

    fn tolerance_held(&self) -> bool {
        self.broken.iter().all(Vec::is_empty)
    }

    fn different(&self) -> bool {
        self.size_mismatch || self.unmatched || !self.tolerance_held()
    }
}

struct Report<'a> {
    name: &'a str,
    driver: MesaDriver,
    alpha: bool,
    out: &'a Path,
    comparison: &'a Comparison,
    files: &'a [FrameFiles],
    tolerance: Option<&'a Tolerance>,
    verdict: &'a Verdict,
    /// softgl's quality, shading and specular options for its run.
    modes: &'a Modes,
    /// What the program used that softgl does not implement.
    unimplemented: &'a [String],
}

fn count_and_share(count: u64, total: u64) -> String {
    format!("{count} ({:.3}%)", percent(count, total))
}

fn list(numbers: &[u32]) -> String {
    numbers.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
}

impl Report<'_> {
    fn channels(&self) -> &'static str {
        if self.alpha { "RGBA" } else { "RGB" }
    }

    fn text(&self) -> String {
        let c = self.comparison;
        let mut s = String::new();
        let size = c
            .frames
            .first()
            .map(|f| format!(", {}x{}", f.mesa.width(), f.mesa.height()))
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "{}: softgl{} against Mesa {}{size}, {} compared, {} frame{}",
            self.name,
            self.modes.describe().map(|m| format!(" ({m})")).unwrap_or_default(),
            driver_name(self.driver),
            self.channels(),
            c.frames.len(),
            if c.frames.len() == 1 { "" } else { "s" }
        );
        if c.frames.len() == 1 {
            let f = &c.frames[0];
            match &f.result {
                Ok((m, _)) => {
                    let rows = [
                        ("pixels compared", m.pixels.to_string()),
                        ("differing at all", count_and_share(m.differing, m.pixels)),
                        ("off by more than 2/255", count_and_share(m.over_2, m.pixels)),
                        ("off by more than 16/255", count_and_share(m.over_16, m.pixels)),
                        ("largest difference", format!("{}/255", m.max_diff)),
                        ("mean absolute difference", format!("{:.4}/255", m.mean_abs_diff)),
                        ("PSNR", format!("{} dB", compare::format_psnr(m.psnr))),
                    ];
                    for (label, value) in rows {
                        let _ = writeln!(s, "  {label:<26}{value}");
                    }
                }
                Err(e) => {
                    let _ = writeln!(s, "  not compared: {e}");
                }
            }
        } else if !c.frames.is_empty() {
            let _ = writeln!(
                s,
                "  {:>5}  {:>8}  {:>17}  {:>17}  {:>17}  {:>3}  {:>7}  {:>6}",
                "frame", "pixels", "differing", ">2/255", ">16/255", "max", "mean", "PSNR"
            );
            for f in &c.frames {
                match &f.result {
                    Ok((m, _)) => {
                        let _ = writeln!(
                            s,
                            "  {:>5}  {:>8}  {:>17}  {:>17}  {:>17}  {:>3}  {:>7.4}  {:>6}",
                            f.number,
                            m.pixels,
                            count_and_share(m.differing, m.pixels),
                            count_and_share(m.over_2, m.pixels),
                            count_and_share(m.over_16, m.pixels),
                            m.max_diff,
                            m.mean_abs_diff,
                            compare::format_psnr(m.psnr)
                        );
                    }
                    Err(e) => {
                        let _ = writeln!(s, "  {:>5}  not compared: {e}", f.number);
                    }
                }
            }
        }
        if !c.only_softgl.is_empty() {
            let _ = writeln!(s, "  only softgl drew frame(s) {}", list(&c.only_softgl));
        }
        if !c.only_mesa.is_empty() {
            let _ = writeln!(s, "  only Mesa drew frame(s) {}", list(&c.only_mesa));
        }
        if let Some(files) = self.files.first() {
            let names = |f: &FrameFiles| {
                let mut v = vec![file_name(&f.softgl), file_name(&f.mesa)];
                if let Some(d) = &f.diff {
                    v.push(file_name(d));
                }
                v.join(", ")
            };
            let more = if self.files.len() > 1 {
                format!(" ... ({} frames)", self.files.len())
            } else {
                String::new()
            };
            let _ = writeln!(s, "  images in {}: {}{more}", self.out.display(), names(files));
        }
        if let Some(t) = self.tolerance {
            if self.verdict.tolerance_held() {
                let _ = writeln!(s, "tolerance {t}: held");
            } else {
                let _ = writeln!(s, "tolerance {t}: NOT held");
                for (f, broken) in c.frames.iter().zip(&self.verdict.broken) {
                    for b in broken {
                        let _ = writeln!(s, "  frame {}: {b}", f.number);
                    }
                }
            }
        }
        if self.verdict.size_mismatch || self.verdict.unmatched {
            let _ = writeln!(s, "the two runs drew different frames or sizes");
        }
        if !self.unimplemented.is_empty() {
            let _ = writeln!(
                s,
                "softgl does not implement yet, and ignored ({}); where the program uses them the pictures may differ",
                self.unimplemented.len()
            );
            for name in self.unimplemented {
                let _ = writeln!(s, "  not implemented: {}", runner::describe_unimplemented(name));
            }
        }
        s
    }

    fn json(&self) -> String {
        let c = self.comparison;
        let mut s = String::from("{\n");
        let _ = writeln!(s, "  \"program\": {},", json_str(self.name));
        let _ = writeln!(s, "  \"driver\": {},", json_str(driver_name(self.driver)));
        // softgl's run: the options given, else the defaults
        let m = self.modes;
        for (option, value) in [
            (&runner::QUALITY, m.quality),
            (&runner::SHADING, m.shading),
            (&runner::SPECULAR, m.specular),
        ] {
            let key = option.variable.trim_start_matches("SOFTGL_").to_lowercase();
            let _ = writeln!(s, "  \"{key}\": {},", json_str(value.unwrap_or(option.values[0])));
        }
        let _ = writeln!(s, "  \"channels\": {},", json_str(&self.channels().to_lowercase()));
        let _ = writeln!(s, "  \"out\": {},", json_str(&self.out.display().to_string()));
        s.push_str("  \"frames\": [");
        for (i, (f, files)) in c.frames.iter().zip(self.files).enumerate() {
            s.push_str(if i == 0 { "\n" } else { ",\n" });
            let mut fields = vec![
                ("frame", f.number.to_string()),
                ("width", f.mesa.width().to_string()),
                ("height", f.mesa.height().to_string()),
            ];
            match &f.result {
                Ok((m, _)) => fields.extend([
                    ("pixels", m.pixels.to_string()),
                    ("differing", m.differing.to_string()),
                    ("over_2", m.over_2.to_string()),
                    ("over_16", m.over_16.to_string()),
                    ("max_diff", m.max_diff.to_string()),
                    ("mean_abs_diff", format!("{:.6}", m.mean_abs_diff)),
                    (
                        "psnr",
                        if m.psnr.is_finite() {
                            format!("{:.4}", m.psnr)
                        } else {
                            "null".to_string()
                        },
                    ),
                ]),
                Err(e) => fields.push(("error", json_str(&e.to_string()))),
            }
            fields.push(("softgl", json_str(&files.softgl.display().to_string())));
            fields.push(("mesa", json_str(&files.mesa.display().to_string())));
            fields.push((
                "diff",
                files
                    .diff
                    .as_ref()
                    .map_or("null".to_string(), |d| json_str(&d.display().to_string())),
            ));
            if self.tolerance.is_some() {
                let broken = &self.verdict.broken[i];
                fields.push(("tolerance_held", (broken.is_empty() && f.result.is_ok()).to_string()));
            }
            let body: Vec<String> = fields.iter().map(|(k, v)| format!("\"{k}\": {v}")).collect();
            let _ = write!(s, "    {{{}}}", body.join(", "));
        }
        s.push_str(if c.frames.is_empty() { "],\n" } else { "\n  ],\n" });
        let nums = |v: &[u32]| format!("[{}]", list(v));
        let _ = writeln!(s, "  \"only_softgl\": {},", nums(&c.only_softgl));
        let _ = writeln!(s, "  \"only_mesa\": {},", nums(&c.only_mesa));
        let names: Vec<String> = self.unimplemented.iter().map(|n| json_str(n)).collect();
        let _ = writeln!(s, "  \"unimplemented\": [{}],", names.join(", "));
        let _ = writeln!(
            s,
            "  \"tolerance\": {},",
            self.tolerance.map_or("null".to_string(), |t| json_str(&t.to_string()))
        );
        let _ = writeln!(s, "  \"held\": {}", !self.verdict.different());
        s.push_str("}\n");
        s
    }
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// A JSON string literal.
pub fn json_str(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hist(pairs: &[(u8, u64)]) -> Histogram {
        let mut counts = [0u64; 256];
        for &(d, n) in pairs {
            counts[usize::from(d)] = n;
        }
        Histogram { counts }
    }

    #[test]
    fn tolerance_syntax() {
        let t = Tolerance::parse("0.5%@2").unwrap();
        assert_eq!(
            t.limits,
            vec![Limit {
                allowed: Allowed::Percent(0.5),
                threshold: 2
            }]
        );
        let t = Tolerance::parse("0.5%@2, 0@64").unwrap();
        assert_eq!(t.limits[1].allowed, Allowed::Pixels(0));
        assert_eq!(t.to_string(), "0.5%@2,0@64");
        for bad in [
            "", "0.5%", "@2", "x%@2", "0.5%@256", "0.5%@255", "101%@2", "-1@2", "1.5@2", "0.5%@-1", "1%@2,",
        ] {
            assert!(Tolerance::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn tolerance_limits_count_pixels_over_the_threshold() {
        // 1000 pixels: 990 equal, 5 off by 2, 4 off by 10, 1 off by 200
        let h = hist(&[(0, 990), (2, 5), (10, 4), (200, 1)]);
        assert!(Tolerance::parse("0.5%@2").unwrap().broken(&h).is_empty()); // 5 > 2, 0.5% = 5
        assert_eq!(Tolerance::parse("0.4%@2").unwrap().broken(&h).len(), 1);
        assert!(Tolerance::parse("1%@1").unwrap().broken(&h).is_empty()); // 10 over 1
        assert_eq!(Tolerance::parse("0.9%@1").unwrap().broken(&h).len(), 1);
        assert!(Tolerance::parse("1@10").unwrap().broken(&h).is_empty());
        assert!(Tolerance::parse("0@200").unwrap().broken(&h).is_empty());
        let broken = Tolerance::parse("0@199,0.1%@0").unwrap().broken(&h);
        assert_eq!(broken.len(), 2);
        assert!(
            broken[0].contains("1 pixels (0.100%) off by more than 199, allowed 0"),
            "{}",
            broken[0]
        );
        assert!(Tolerance::parse("0%@0").unwrap().broken(&hist(&[(0, 7)])).is_empty());
    }

    #[test]
    fn frame_files_are_numbered() {
        assert_eq!(frame_number(Path::new("/t/frame-0012.png")), Some(12));
        assert_eq!(frame_number(Path::new("frame.png")), None);
        assert_eq!(image_name("diff", 3, true), "diff-0003.png");
        assert_eq!(image_name("diff", 3, false), "diff.png");
        for ours in ["softgl.png", "mesa-0001.png", "diff-12345.png"] {
            assert!(is_our_image(ours), "{ours}");
        }
        for theirs in ["softgl.jpg", "mesa-1.png", "diff-abcd.png", "notes.png", "softgl-.png"] {
            assert!(!is_our_image(theirs), "{theirs}");
        }
    }

    #[test]
    fn frames_pair_up_by_number() {
        let img = |v: u8| RgbaImage::from_pixel(2, 2, image::Rgba([v, v, v, 255]));
        let f = |n, v| Frame {
            number: n,
            image: img(v),
        };
        let c = compare_runs(
            vec![f(1, 10), f(2, 20), f(4, 0)],
            vec![f(2, 23), f(1, 10), f(3, 0)],
            Options::default(),
        );
        assert_eq!(c.only_softgl, vec![4]);
        assert_eq!(c.only_mesa, vec![3]);
        let numbers: Vec<u32> = c.frames.iter().map(|f| f.number).collect();
        assert_eq!(numbers, vec![1, 2]);
        let (m, h) = c.frames[1].result.as_ref().unwrap();
        assert_eq!((m.max_diff, m.over_2, h.over(2)), (3, 4, 4));
        let v = Verdict::of(&c, None);
        assert!(v.unmatched && v.different());
    }

    #[test]
    fn missing_mesa_names_the_package() {
        let e = check_mesa(&[("/nonexistent/libOSMesa.so.8", "libosmesa6")]).unwrap_err();
        assert_eq!(e.status, crate::error::exit::SETUP);
        assert!(e.message.contains("/nonexistent/libOSMesa.so.8"), "{}", e.message);
        assert!(e.message.contains("apt-get install libosmesa6"), "{}", e.message);
        assert!(check_mesa(&[]).is_ok());
    }

    #[test]
    fn json_strings_are_escaped() {
        assert_eq!(json_str("a\"b\\c\nd\u{1}"), "\"a\\\"b\\\\c\\nd\\u0001\"");
    }
}
