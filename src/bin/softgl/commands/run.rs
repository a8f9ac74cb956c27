//! `softgl run`: build C sources (or take a binary) and render them.

use std::ffi::OsString;
use std::path::PathBuf;
use std::time::Duration;

use crate::args::{Arg, Args};
use crate::error::{Failure, Result};
use crate::locate::Install;
use crate::runner::{self, BuildOptions, Gl, Modes, Program, RunOptions};

pub const HELP: &str = "\
usage: softgl run PROG.c [more.c ...] [options] [-- program args]
       softgl run ./binary [options] [-- program args]

Compiles the C (or C++) sources against softgl in a private temporary folder
and runs the program headless; glutMainLoop draws, runs the event script and
writes PNG frames. An existing binary is run as it is, with softgl's libdir
first on LD_LIBRARY_PATH (so one linked against the system libGL/libglut runs
on softgl too). The program runs in the current folder.

options:
  -o, --output PATH   PNG to write (default: <program name>.png here). `%d` or
                      `%04d` in the name is replaced by the frame number; with
                      several frames and no such pattern, -NNNN is inserted
                      before the extension. A folder (ending in /) gets
                      <program name>.png inside it. A name ending in .gif
                      or .apng is one animated file of every frame (or
                      those --frames lists), each shown for as long as the
                      virtual clock says (100 ms when it did not move)
  --frames SPEC       which frames to write: last (default), first, all, or a
                      list such as 1,3,5-7 (frames count from 1)
  --size WxH          force the initial window size
  --events SCRIPT     the scripted events glutMainLoop runs after the first
                      reshape and display (SOFTGL_EVENTS), e.g.
                      \"key:x special:UP click:left:10,20 idle:30\", or
                      @FILE to read them from a file
  --sheet PNG         also write a contact sheet: every frame, small, in a
                      grid (SOFTGL_SHEET)
  --alpha             write RGBA PNGs (default RGB)
  --gl NAME           softgl (default), mesa (Mesa's OSMesa with llvmpipe) or
                      mesa-softpipe; GLUT is softgl's either way
  --quality MODE      how softgl computes (SOFTGL_QUALITY): conformant (the
                      default: as Mesa draws, within the recorded tolerances),
                      fast (affine colours, quads as fans, approximate powers)
                      or exact (double precision, edges on a 2^-32 pixel
                      grid, colours interpolated in doubles, rounded once)
  --shading MODE      gouraud (the default: lighting per vertex, as OpenGL)
                      or phong (lighting per pixel from interpolated
                      eye-space normals and positions) (SOFTGL_SHADING)
  --specular MODE     blinn (the default: OpenGL's (n.h)^s) or phong (the
                      original (v.r)^s, r = 2(l.n)n - l) (SOFTGL_SPECULAR)
  --timeout SECS      kill the program after SECS seconds (default 60)
  --cflags \"FLAGS\"    extra compiler words, e.g. \"-DSLOW -O2 util.o\"
  --check             when the program ends, list its mistakes (GL errors,
                      unbalanced glPushMatrix, lighting without a light, ...)
                      and, apart, what it used that softgl does not
                      implement yet (SOFTGL_DEBUG=1; softgl help check)
  --strict            fail (status 6) when the program used anything softgl
                      does not implement yet, listing each; the PNGs are kept
  --keep              keep the temporary build folder and say where it is
  -v, --verbose       show the compiler command and the environment, and
                      ask GLUT for details (SOFTGL_VERBOSE=1)
  -h, --help          this help

exit status: 0 PNGs written, 1 the program failed (crashed, exited non-zero,
drew nothing, timed out), 2 bad usage (also a malformed event script), 3
compile failed, 4 setup problem (no compiler, softgl not built, Mesa
missing), 6 --strict and the program used what softgl does not implement.
";

/// The options `run` shares with the `softgl-demo:` lines of examples.
#[derive(Clone, Debug, Default)]
pub struct RunFlags {
    pub output: Option<PathBuf>,
    pub frames: Option<String>,
    pub size: Option<String>,
    pub events: Option<String>,
    pub alpha: bool,
    pub gl: Option<Gl>,
    /// --quality, --shading, --specular: for softgl only.
    pub modes: Modes,
    pub timeout: Option<Duration>,
    pub cflags: Vec<String>,
    pub keep: bool,
    pub verbose: bool,
    pub check: bool,
    /// A use of anything softgl does not implement fails the command.
    pub strict: bool,
    pub sheet: Option<PathBuf>,
    pub program_args: Vec<OsString>,
}

impl RunFlags {
    /// Takes one option off `args` when it is a run option; `Ok(false)`
    /// when `name` is not one.
    pub fn take(&mut self, name: &str, args: &mut Args) -> Result<bool> {
        match name {
            "-o" | "--output" => self.output = Some(PathBuf::from(args.value(name)?)),
            "--frames" => self.frames = Some(check_frames(&args.value(name)?)?),
            "--size" => self.size = Some(check_size(&args.value(name)?)?),
            "--events" => self.events = Some(args.value(name)?),
            "--alpha" => {
                args.no_value(name)?;
                self.alpha = true;
            }
            "--gl" => {
                let v = args.value(name)?;
                self.gl =
                    Some(Gl::parse(&v).ok_or_else(|| {
                        Failure::usage(format!("unknown --gl `{v}`: use softgl, mesa or mesa-softpipe"))
                    })?);
            }
            "--quality" | "--shading" | "--specular" => {
                self.modes.take(name, args)?;
            }
            "--timeout" => self.timeout = Some(check_timeout(&args.value(name)?)?),
            "--cflags" => self.cflags.extend(crate::args::split_words(&args.value(name)?)?),
            "--keep" => {
                args.no_value(name)?;
                self.keep = true;
            }
            "-v" | "--verbose" => {
                args.no_value(name)?;
                self.verbose = true;
            }
            "--check" => {
                args.no_value(name)?;
                self.check = true;
            }
            "--strict" => {
                args.no_value(name)?;
                self.strict = true;
            }
            "--sheet" => self.sheet = Some(PathBuf::from(args.value(name)?)),
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// The run options for a program whose PNG is `output`.
    pub fn run_options(&self, output: PathBuf) -> RunOptions {
        let mut o = RunOptions::new(output);
        o.gl = self.gl.unwrap_or(Gl::Softgl);
        o.frames = self.frames.clone();
        o.size = self.size.clone();
        o.events = self.events.clone();
        o.alpha = self.alpha;
        if let Some(t) = self.timeout {
            o.timeout = t;
        }
        o.args = self.program_args.clone();
        o.verbose = self.verbose;
        o.modes = self.modes.clone();
        o.check = self.check;
        o.sheet = self
            .sheet
            .as_ref()
            .map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone()));
        o
    }
}

pub fn main(mut args: Args) -> Result<i32> {
    let mut flags = RunFlags::default();
    let mut inputs: Vec<PathBuf> = Vec::new();
    while let Some(arg) = args.next_arg()? {
        match arg {
            Arg::Option(name) if name == "-h" || name == "--help" => {
                print!("{HELP}");
                return Ok(0);
            }
            Arg::Option(name) => {
                if !flags.take(&name, &mut args)? {
                    return Err(Failure::usage(format!(
                        "unknown option {name} for softgl run (see softgl run --help; program arguments go after --)"
                    )));
                }
            }
            Arg::Positional(p) => inputs.push(PathBuf::from(p)),
            Arg::Rest => flags.program_args = args.rest(),
        }
    }
    if inputs.is_empty() {
        return Err(Failure::usage(
            "softgl run needs a C source or a program (see softgl run --help)",
        ));
    }
    flags.modes.check_for(flags.gl.unwrap_or(Gl::Softgl))?;

    let install = Install::locate()?;
    let program = if runner::are_sources(&inputs) {
        if let Some(note) = install.header_note() {
            eprintln!("softgl: note: {note}");
        }
        let build = BuildOptions {
            cflags: flags.cflags.clone(),
            keep: flags.keep,
            verbose: flags.verbose,
            notes: true,
        };
        Program::build(&install, &inputs, &build)?
    } else if inputs.len() == 1 {
        Program::existing(&inputs[0])?
    } else {
        return Err(Failure::usage(format!(
            "{} is not a C source; run one binary at a time, and put the program's own arguments after --",
            inputs
                .iter()
                .find(|p| !runner::are_sources(std::slice::from_ref(p)))
                .unwrap()
                .display()
        )));
    };

    let output = output_path(flags.output.as_ref(), &program.stem);
    let outcome = runner::run(&install, &program, &flags.run_options(output))?;
    for png in &outcome.pngs {
        println!("{}", png.display());
    }
    match runner::unimplemented_verdict(&program.stem, &outcome.unimplemented, flags.strict) {
        Some(Ok(note)) => eprintln!("softgl: note: {note}"),
        Some(Err(failure)) => return Err(failure),
        None => {}
    }
    Ok(0)
}

/// `-o` as given, `<dir>/<stem>.png` when it names a folder, `<stem>.png`
/// without it.
pub fn output_path(output: Option<&PathBuf>, stem: &str) -> PathBuf {
    let default = format!("{stem}.png");
    match output {
        None => PathBuf::from(default),
        Some(p) if p.is_dir() || p.as_os_str().to_string_lossy().ends_with('/') => p.join(default),
        Some(p) => p.clone(),
    }
}

/// `last`, `first`, `all`, or `N`, `N-M` items joined by commas.
pub fn check_frames(spec: &str) -> Result<String> {
    let bad = || {
        Failure::usage(format!(
            "bad --frames `{spec}`: use last, first, all or a list like 1,3,5-7 (frames count from 1)"
        ))
    };
    if matches!(spec, "last" | "first" | "all") {
        return Ok(spec.to_string());
    }
    let number = |s: &str| s.parse::<u32>().ok().filter(|n| *n >= 1);
    for item in spec.split(',') {
        match item.split_once('-') {
            Some((a, b)) => match (number(a), number(b)) {
                (Some(a), Some(b)) if a <= b => {}
                _ => return Err(bad()),
            },
            None => {
                number(item).ok_or_else(bad)?;
            }
        }
    }
    Ok(spec.to_string())
}

/// `WxH` with both positive.
pub fn check_size(spec: &str) -> Result<String> {
    let ok = spec
        .split_once('x')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)))
        .is_some_and(|(w, h)| w > 0 && h > 0);
    if ok {
        Ok(spec.to_string())
    } else {
        Err(Failure::usage(format!("bad --size `{spec}`: use WxH, e.g. 500x500")))
    }
}

fn check_timeout(spec: &str) -> Result<Duration> {
    spec.parse::<f64>()
        .ok()
        .filter(|s| s.is_finite() && *s > 0.0)
        .map(Duration::from_secs_f64)
        .ok_or_else(|| Failure::usage(format!("bad --timeout `{spec}`: give seconds, e.g. 60")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_specs() {
        for good in ["last", "first", "all", "1", "1,3,5-7", "2-2"] {
            assert!(check_frames(good).is_ok(), "{good}");
        }
        for bad in ["", "0", "3-1", "1,,2", "x", "-3", "1-"] {
            assert!(check_frames(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn size_specs() {
        assert!(check_size("500x500").is_ok());
        for bad in ["500", "0x5", "5x", "ax5", "5X5"] {
            assert!(check_size(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn timeouts() {
        assert_eq!(check_timeout("1.5").unwrap(), Duration::from_millis(1500));
        assert!(check_timeout("0").is_err());
        assert!(check_timeout("-1").is_err());
        assert!(check_timeout("inf").is_err());
    }

    #[test]
    fn default_and_folder_outputs() {
        assert_eq!(output_path(None, "cube"), PathBuf::from("cube.png"));
        assert_eq!(
            output_path(Some(&PathBuf::from("out/")), "cube"),
            PathBuf::from("out/cube.png")
        );
        assert_eq!(
            output_path(Some(&PathBuf::from("a/b.png")), "cube"),
            PathBuf::from("a/b.png")
        );
    }
}
