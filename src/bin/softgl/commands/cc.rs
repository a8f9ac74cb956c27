//! `softgl cc`: the C compiler with softgl's headers and libraries first.

use std::os::unix::process::ExitStatusExt;

use crate::args::Args;
use crate::compiler::{Compiler, Language};
use crate::error::{Failure, Result};
use crate::locate::Install;

pub const HELP: &str = "\
usage: softgl cc [compiler arguments ...]

Runs the C compiler ($CC, else gcc, else cc) with all the arguments given,
adding in front of them:
  -I<softgl include dir>          so <GL/gl.h>, <GL/glu.h>, <GL/glut.h> are
                                  softgl's (left out while softgl's headers
                                  are not there: the system's are used)
  -L<softgl libdir>               so -lGL -lGLU -lglut link softgl
  -Wl,-rpath,<softgl libdir>      so the program finds softgl when it runs
Nothing else is added or changed: no libraries, no warning or -std flags.
Write the libraries as usual, e.g.
  softgl cc -o cube cube.c -lglut -lGLU -lGL -lm
The exit status is the compiler's. `softgl cc --help` shows this help; to
pass --help to the compiler itself, use `softgl cc -- --help`.
";

pub fn main(mut args: Args) -> Result<i32> {
    let mut args = args.rest();
    match args.first().and_then(|a| a.to_str()) {
        Some("-h" | "--help") => {
            print!("{HELP}");
            return Ok(0);
        }
        Some("--") => {
            args.remove(0);
        }
        _ => {}
    }
    let install = Install::locate()?;
    let compiler = Compiler::find(Language::C)?;
    let mut cmd = compiler.command();
    cmd.args(install.include_flags());
    cmd.args(install.link_flags());
    cmd.args(&args);
    let status = cmd
        .status()
        .map_err(|e| Failure::setup(format!("cannot start the compiler {}: {e}; check $CC", compiler.name())))?;
    Ok(status.code().unwrap_or_else(|| 128 + status.signal().unwrap_or(0)))
}
