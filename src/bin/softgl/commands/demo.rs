//! `softgl demo`: render every program of examples_c/ as its metadata says.

use std::path::{Path, PathBuf};

use crate::args::{Arg, Args, split_words};
use crate::commands::run::RunFlags;
use crate::compiler::{Compiler, Language};
use crate::error::{Failure, Result, exit};
use crate::locate::{CRATE_ROOT, Install};
use crate::runner::{self, BuildOptions, Gl, Modes, Program};

pub const HELP: &str = "\
usage: softgl demo [--out DIR] [--gl NAME] [--examples DIR] [--quality MODE]
                   [--shading MODE] [--specular MODE] [NAME ...]

Builds and renders every C program in the examples folder (default: the
examples_c/ of the softgl source tree; each runs in that folder) into DIR
(default: demo-out/):
DIR/<name>.png, plus DIR/<name>-<frame>.png for each extra frame the
program's metadata asks for. Prints one line per program and a count; the
exit status is 1 when any program failed. NAMEs pick programs (cube_view or
cube_view.c).

Metadata lives in a comment line of the program:
  softgl-demo: --size 500x500                   how to render <name>.png
  softgl-demo moved: --events \"key:X key:y\"     one more render, <name>-moved.png
allowed there: --size, --frames, --events, --alpha, --timeout, -- program args.

options:
  --out DIR        where the PNGs go (created if needed)
  --gl NAME        softgl (default), mesa or mesa-softpipe
  --examples DIR   render the programs of another folder
  --quality MODE   softgl's quality: conformant (default), fast or exact
  --shading MODE   gouraud (default, per vertex) or phong (per fragment)
  --specular MODE  blinn (default, OpenGL's (n.h)^s) or phong ((v.r)^s)
                   (the three are softgl's own, see softgl run --help)
  --timeout SECS   default time limit per render (default 60)
  --main-only      only <name>.png of each program (no extra renders)
  --strict         a program that uses anything softgl does not implement
                   yet fails (its PNGs are kept)
  -v, --verbose    show compiler commands, environment and program output
  -h, --help       this help
";

/// One render of a program, from a `softgl-demo` line (or the default).
#[derive(Clone, Debug, Default)]
pub struct Render {
    /// `None` for the main picture `<name>.png`, else the `-<suffix>`.
    pub suffix: Option<String>,
    pub flags: RunFlags,
}

/// The renders a program's source asks for: its `softgl-demo:` line (or
/// defaults) first, then every `softgl-demo NAME:` line in order.
pub fn parse_metadata(source: &str) -> std::result::Result<Vec<Render>, String> {
    let mut main = None;
    let mut extra = Vec::new();
    for (number, line) in source.lines().enumerate() {
        let Some(at) = line.find("softgl-demo") else {
            continue;
        };
        let rest = &line[at + "softgl-demo".len()..];
        let Some((label, flags)) = rest.split_once(':') else {
            return Err(format!("line {}: `softgl-demo` without `:`", number + 1));
        };
        let label = label.trim();
        let flags = flags.trim().trim_end_matches("*/").trim();
        let render = parse_render(label, flags).map_err(|e| format!("line {}: {e}", number + 1))?;
        match render.suffix {
            None if main.is_some() => {
                return Err(format!("line {}: a second `softgl-demo:` line", number + 1));
            }
            None => main = Some(render),
            Some(ref s) if extra.iter().any(|r: &Render| r.suffix.as_deref() == Some(s)) => {
                return Err(format!("line {}: frame name `{s}` used twice", number + 1));
            }
            Some(_) => extra.push(render),
        }
    }
    let mut renders = vec![main.unwrap_or_default()];
    renders.extend(extra);
    Ok(renders)
}

fn parse_render(label: &str, flags: &str) -> std::result::Result<Render, String> {
    let suffix = if label.is_empty() {
        None
    } else if label.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') {
        Some(label.to_string())
    } else {
        return Err(format!("bad frame name `{label}` (letters, digits, - and _ only)"));
    };
    let words = split_words(flags).map_err(|e| e.message)?;
    let mut args = Args::new(words.into_iter().map(Into::into).collect());
    let mut run = RunFlags::default();
    while let Some(arg) = args.next_arg().map_err(|e| e.message)? {
        match arg {
            Arg::Option(name)
                if matches!(
                    name.as_str(),
                    "--size" | "--frames" | "--events" | "--alpha" | "--timeout"
                ) =>
            {
                run.take(&name, &mut args).map_err(|e| e.message)?;
            }
            Arg::Option(name) => return Err(format!("{name} is not allowed in softgl-demo lines")),
            Arg::Positional(p) => return Err(format!("unexpected `{}`", p.to_string_lossy())),
            Arg::Rest => run.program_args = args.rest(),
        }
    }
    Ok(Render { suffix, flags: run })
}

/// How much of a failure's detail (compiler output, program log) is shown.
const DETAIL_LINES: usize = 15;

struct DemoOptions {
    out: PathBuf,
    gl: Gl,
    examples: PathBuf,
    timeout: Option<std::time::Duration>,
    verbose: bool,
    modes: Modes,
    names: Vec<String>,
    /// A program that uses what softgl does not implement fails.
    strict: bool,
    /// Only `<name>.png` of each program, without the extra renders.
    main_only: bool,
}

pub fn main(mut args: Args) -> Result<i32> {
    let mut o = DemoOptions {
        out: PathBuf::from("demo-out"),
        gl: Gl::Softgl,
        examples: Path::new(CRATE_ROOT).join("examples_c"),
        timeout: None,
        verbose: false,
        modes: Modes::default(),
        names: Vec::new(),
        strict: false,
        main_only: false,
    };
    while let Some(arg) = args.next_arg()? {
        match arg {
            Arg::Option(name) => match name.as_str() {
                "-h" | "--help" => {
                    print!("{HELP}");
                    return Ok(0);
                }
                "--out" | "-o" => o.out = PathBuf::from(args.value(&name)?),
                "--examples" => o.examples = PathBuf::from(args.value(&name)?),
                "--strict" => {
                    args.no_value(&name)?;
                    o.strict = true;
                }
                "--main-only" => {
                    args.no_value(&name)?;
                    o.main_only = true;
                }
                "--quality" | "--shading" | "--specular" => {
                    o.modes.take(&name, &mut args)?;
                }
                "--gl" | "--timeout" | "-v" | "--verbose" => {
                    let mut flags = RunFlags::default();
                    flags.take(&name, &mut args)?;
                    o.gl = flags.gl.unwrap_or(o.gl);
                    o.timeout = flags.timeout.or(o.timeout);
                    o.verbose |= flags.verbose;
                }
                _ => {
                    return Err(Failure::usage(format!(
                        "unknown option {name} for softgl demo (see softgl demo --help)"
                    )));
                }
            },
            Arg::Positional(p) => o.names.push(p.to_string_lossy().trim_end_matches(".c").to_string()),
            Arg::Rest => return Err(Failure::usage("softgl demo takes no program arguments")),
        }
    }

    o.modes.check_for(o.gl)?;
    let programs = find_programs(&o.examples, &o.names)?;
    // problems that would fail every program are reported once, up front
    let install = Install::locate()?;
    Compiler::find(Language::C)?;
    o.gl.check_available()?;
    if let Some(note) = install.header_note() {
        eprintln!("softgl: note: {note}");
    }
    std::fs::create_dir_all(&o.out).map_err(|e| Failure::setup(format!("cannot create {}: {e}", o.out.display())))?;

    let width = programs.iter().map(|p| runner::file_stem(p).len()).max().unwrap_or(0);
    let mut failed = Vec::new();
    let mut png_count = 0;
    for source in &programs {
        let name = runner::file_stem(source);
        match render_program(&install, source, &o) {
            Ok(pngs) => {
                png_count += pngs.len();
                let list: Vec<String> = pngs.iter().map(|p| p.display().to_string()).collect();
                println!("ok    {name:width$}  {}", list.join(" "));
            }
            Err(failure) => {
                println!("FAIL  {name:width$}  {}", failure.message);
                if let Some(detail) = &failure.detail {
                    for line in detail.lines().take(DETAIL_LINES) {
                        eprintln!("      {line}");
                    }
                }
                failed.push(name);
            }
        }
    }
    let total = programs.len();
    let rendered = total - failed.len();
    let failures = if failed.is_empty() {
        String::new()
    } else {
        format!(" ({} failed: {})", failed.len(), failed.join(", "))
    };
    let modes = o.modes.describe().map(|m| format!(" ({m})")).unwrap_or_default();
    println!(
        "softgl demo: {rendered} of {total} programs rendered on {}{modes}{failures}, {png_count} PNGs in {}",
        o.gl.name(),
        o.out.display()
    );
    Ok(if failed.is_empty() { 0 } else { exit::PROGRAM_FAILED })
}

/// The .c files of `dir` in name order, or just the named ones.
fn find_programs(dir: &Path, names: &[String]) -> Result<Vec<PathBuf>> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        Failure::usage(format!(
            "cannot read the examples folder {}: {e}; pass --examples DIR",
            dir.display()
        ))
    })?;
    let mut all: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "c") && p.is_file())
        .collect();
    all.sort();
    if all.is_empty() {
        return Err(Failure::usage(format!("no C programs (*.c) in {}", dir.display())));
    }
    if names.is_empty() {
        return Ok(all);
    }
    let mut picked = Vec::new();
    for name in names {
        match all.iter().find(|p| runner::file_stem(p) == *name) {
            Some(p) => picked.push(p.clone()),
            None => {
                return Err(Failure::usage(format!(
                    "no program {name}.c in {}; the programs are: {}",
                    dir.display(),
                    all.iter().map(|p| runner::file_stem(p)).collect::<Vec<_>>().join(", ")
                )));
            }
        }
    }
    Ok(picked)
}

/// Builds one program and renders each of its metadata's frames.
fn render_program(install: &Install, source: &Path, o: &DemoOptions) -> Result<Vec<PathBuf>> {
    let text = std::fs::read_to_string(source)
        .map_err(|e| Failure::usage(format!("cannot read {}: {e}", source.display())))?;
    let renders = parse_metadata(&text)
        .map_err(|e| Failure::usage(format!("bad softgl-demo metadata in {}: {e}", source.display())))?;
    let build = BuildOptions {
        verbose: o.verbose,
        ..BuildOptions::default()
    };
    let program = Program::build(install, &[source.to_path_buf()], &build)?;
    let mut pngs = Vec::new();
    let mut unimplemented: Vec<String> = Vec::new();
    for render in renders {
        if o.main_only && render.suffix.is_some() {
            continue;
        }
        let file = match &render.suffix {
            None => format!("{}.png", program.stem),
            Some(s) => format!("{}-{s}.png", program.stem),
        };
        let mut flags = render.flags.clone();
        flags.gl = Some(o.gl);
        flags.modes = o.modes.clone();
        flags.verbose = o.verbose;
        if flags.timeout.is_none() {
            flags.timeout = o.timeout;
        }
        let mut options = flags.run_options(o.out.join(&file));
        options.capture_output = !o.verbose;
        // relative paths in a program (data files, `--events @script`) are
        // taken from its own folder
        options.cwd = source
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .map(Path::to_path_buf);
        let outcome = runner::run(install, &program, &options).map_err(|mut f| {
            if let Some(s) = &render.suffix {
                f.message = format!("[frame {s}] {}", f.message);
            }
            f
        })?;
        pngs.extend(outcome.pngs);
        for name in outcome.unimplemented {
            if !unimplemented.contains(&name) {
                unimplemented.push(name);
            }
        }
    }
    match runner::unimplemented_verdict(&program.stem, &unimplemented, o.strict) {
        Some(Ok(note)) => eprintln!("softgl: note: {note}"),
        Some(Err(failure)) => return Err(failure),
        None => {}
    }
    Ok(pngs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metadata_main_and_extra_frames() {
        let src =
            "/* x\n * softgl-demo: --size 500x500\n * softgl-demo moved: --size 10x10 --events \"key:X key:y\"\n */\n";
        let r = parse_metadata(src).unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!(r[0].suffix, None);
        assert_eq!(r[0].flags.size.as_deref(), Some("500x500"));
        assert_eq!(r[1].suffix.as_deref(), Some("moved"));
        assert_eq!(r[1].flags.events.as_deref(), Some("key:X key:y"));
        assert_eq!(r[1].flags.size.as_deref(), Some("10x10"));
    }

    #[test]
    fn metadata_defaults_and_single_line_comment() {
        let r = parse_metadata("int main() {}\n").unwrap();
        assert_eq!(r.len(), 1);
        assert!(r[0].suffix.is_none() && r[0].flags.size.is_none());
        let r = parse_metadata("/* softgl-demo: --frames all --alpha -- -n 3 */").unwrap();
        assert_eq!(r[0].flags.frames.as_deref(), Some("all"));
        assert!(r[0].flags.alpha);
        assert_eq!(r[0].flags.program_args, vec!["-n", "3"]);
    }

    #[test]
    fn metadata_errors_name_the_line() {
        let e = parse_metadata("\n// softgl-demo: --gl mesa\n").unwrap_err();
        assert!(e.starts_with("line 2:") && e.contains("--gl"), "{e}");
        assert!(parse_metadata("softgl-demo: --size big").is_err());
        assert!(parse_metadata("softgl-demo a b: --alpha").is_err());
        assert!(parse_metadata("softgl-demo x: \nsoftgl-demo x: ").is_err());
        assert!(parse_metadata("softgl-demo:\nsoftgl-demo:").is_err());
        assert!(parse_metadata("softgl-demo --size 5x5").is_err());
    }

    #[test]
    fn every_example_has_valid_metadata() {
        let dir = Path::new(CRATE_ROOT).join("examples_c");
        let programs = find_programs(&dir, &[]).unwrap();
        assert!(programs.len() >= 2);
        for p in programs {
            let text = std::fs::read_to_string(&p).unwrap();
            let renders = parse_metadata(&text).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            assert!(renders[0].flags.size.is_some(), "{} has no --size", p.display());
        }
    }
}
