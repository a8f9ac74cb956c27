//! The `softgl` command-line tool: build unchanged GLUT/GL 1.x C programs
//! against softgl, run them headless and collect their frames as PNGs.
//!
//! Each subcommand is a module in `commands/`; building and running a
//! program for a given GL is `runner`, shared by all of them.

mod args;
mod commands;
mod compiler;
mod depth;
mod error;
mod loader;
mod locate;
mod runner;
mod tempdir;

use std::ffi::OsString;

use args::Args;
use error::Failure;

pub const HELP: &str = "\
softgl: legacy OpenGL 1.x (GL, GLU, headless GLUT, OSMesa) in software

usage: softgl <command> [arguments]

commands:
  run PROG.c ... [options]   compile C sources against softgl, run them
                             headless and write PNG frames
  run ./binary [options]     run an existing program on softgl
  cc [compiler args]         the C compiler with softgl's headers and libraries
  demo [--out DIR]           render every program in examples_c/
  diff PROG.c ... [options]  render a program on softgl and on Mesa's OSMesa,
                             write both pictures and a heat map, print metrics
  report [--out FILE]        a Markdown table of softgl against Mesa over
                             c_tests/render and examples_c
  grade --reference SOL.c SUBMISSIONS...
                             build and run a class's programs contained,
                             compare them with the solution, write a report
  install --prefix DIR       copy softgl (tool, libraries, headers,
                             pkg-config files) into DIR
  help [TOPIC]               this help, a command's help, or a page: events,
                             environment, check, exit

`softgl <command> --help` shows a command's options. Environment:
  SOFTGL_LIBDIR    softgl's library folder (default: <dir of softgl>/lib,
                   or <dir of softgl>/../lib when installed)
  SOFTGL_INCLUDE   folder with GL/gl.h etc. (default: the installed
                   <prefix>/include, else <source tree>/include)
  CC, CXX          the compilers (default gcc then cc, g++ then c++)
";

fn main() {
    let mut words: Vec<OsString> = std::env::args_os().skip(1).collect();
    let status = match dispatch(&mut words) {
        Ok(status) => status,
        Err(failure) => {
            failure.report();
            failure.status
        }
    };
    std::process::exit(status);
}

fn dispatch(words: &mut Vec<OsString>) -> error::Result<i32> {
    depth::check()?;
    if words.is_empty() {
        eprint!("{HELP}");
        return Ok(error::exit::USAGE);
    }
    let command = words.remove(0).to_string_lossy().into_owned();
    let rest = Args::new(std::mem::take(words));
    match command.as_str() {
        "run" => commands::run::main(rest),
        "cc" => commands::cc::main(rest),
        "demo" => commands::demo::main(rest),
        "diff" => commands::diff::main(rest),
        "report" => commands::report::main(rest),
        "grade" => commands::grade::main(rest),
        // internal: how grade starts a contained program and compiles one
        "__sandbox" => commands::grade::sandbox::helper_main(rest),
        "__build" => commands::grade::build_main(rest),
        "install" => commands::install::main(rest),
        "help" => commands::help::main(rest),
        "-h" | "--help" => {
            print!("{HELP}");
            Ok(0)
        }
        "--version" | "-V" => {
            println!("softgl {}", env!("CARGO_PKG_VERSION"));
            Ok(0)
        }
        other => Err(unknown(other)),
    }
}

fn unknown(command: &str) -> Failure {
    Failure::usage(format!(
        "unknown command `{command}`; the commands are run, cc, demo, diff, report, grade, install and help (softgl --help)"
    ))
}
