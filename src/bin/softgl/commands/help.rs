//! `softgl help [TOPIC]`: the commands' help and a few pages on what they
//! share (the event script, the environment, exit statuses).

use crate::args::Args;
use crate::commands;
use crate::error::{Failure, Result};

pub const HELP: &str = "\
usage: softgl help [TOPIC]

Shows the overview (no TOPIC), a command's help (run, cc, demo, diff,
report, grade, install, help), or one of these pages:
  events        the event script of --events / SOFTGL_EVENTS
  environment   the variables softgl and its GLUT read
  check         --check and --strict: mistakes and unimplemented features
  exit          the exit statuses of every command
`softgl COMMAND --help` is the same as `softgl help COMMAND`.
";

const EVENTS: &str = "\
The event script (softgl run/diff --events SCRIPT, or SOFTGL_EVENTS; @FILE
reads it from a file) is what the headless user does once glutMainLoop has
shown the windows: whitespace-separated tokens, `#` starts a comment.

  key:x  keydown:x  keyup:x      a key (ESC ENTER TAB SPACE BS DEL #65 0x41)
  keys:w{UP}{ESC}                several keys, {NAME} for special ones
  special:F1  specialdown:UP     a special key (F1-F12 LEFT UP RIGHT DOWN
                                 PAGE_UP PAGE_DOWN HOME END INSERT)
  mod:shift+ctrl  mod:none       modifiers for the following input
  click:left:120,40              press and release at a window position
  down:left:10,10  up:left       press, release
  move:30,40                     the pointer moves (motion or passive)
  drag:left:100,100:200,120:10   press, 10 moves, release
  wheel:up  wheel:down:5,5       a wheel notch
  reshape:640x480  show  hide  enter  leave
  idle:100  wait:2s              idle ticks (10 ms each), virtual time
  redisplay                      glutPostRedisplay
  menu:right:Colours/Red         pick a menu entry
  window:2                       later events go to window 2
  close                          the user closes the window

Positions are window pixels, y from the top, and must lie inside the
window. The end of the script is the user closing the window. A malformed
script is a usage error (exit status 2) with the parser's message. The full
description is docs/glut.md.
";

const ENVIRONMENT: &str = "\
Read by softgl's GLUT (glutInit); the tool's flags set them:
  SOFTGL_OUTPUT   PNG path (-o); %d/%04d become the frame number
  SOFTGL_FRAMES   last (default), first, all, or 1,3,5-7 (--frames)
  SOFTGL_EVENTS   the event script, or @file (--events; softgl help events)
  SOFTGL_SIZE     WxH, the window size (--size)
  SOFTGL_ALPHA    1: RGBA PNGs (--alpha)
  SOFTGL_VERBOSE  1: a line per PNG written (-v)
Read by the GL when a context is created:
  SOFTGL_QUALITY  conformant (default), fast, exact (--quality)
  SOFTGL_SHADING  gouraud (default), phong (--shading)
  SOFTGL_SPECULAR blinn (default), phong (--specular)
  SOFTGL_DEBUG    1: the misuse report at exit (--check)
  SOFTGL_THREADS  threads that shade triangles (default: one per core;
                  1: none started); the pictures are the same for any
  SOFTGL_THREAD_WORK  least work (pixels) a flush needs to use them
                  (default 65536; 0: always)
  SOFTGL_SIMD     baseline: SSE2 kernels only (default: AVX2 ones where
                  the CPU has AVX2); the pictures are the same
Read by the tool:
  SOFTGL_LIBDIR   softgl's libraries (default: <dir of softgl>/lib, or
                  <dir of softgl>/../lib when installed)
  SOFTGL_INCLUDE  the folder with GL/gl.h (default: the installed
                  <prefix>/include, else <source tree>/include)
  CC, CXX         the compilers (default gcc then cc, g++ then c++); a CC
                  that is softgl itself is skipped, and a softgl started by
                  softgl (SOFTGL_TOOL_DEPTH) ignores CC
  TMPDIR          where private build and output folders go
";

const CHECK: &str = "\
--check (run, diff; SOFTGL_DEBUG=1) prints, when the program exits, two
lists on stderr:
  your program's mistakes: GL errors with the function that raised them and
    how often, unbalanced glPushMatrix/glPopMatrix, a glBegin without glEnd,
    lighting without a light, non-unit normals, a depth test without a
    depth buffer, GL calls before a window existed;
  what softgl does not implement yet: each function, glEnable capability
    (an enum such as GL_TEXTURE_2D) or feature the program used that softgl
    ignores, so the picture may differ from a full OpenGL's.
--strict (run, diff, demo) makes any use of an unimplemented feature fail:
run and diff list each one and exit with status 6, even when the pictures
were written (they are kept); demo counts the program as failed. Without
--strict, run, diff and demo still name them.
";

const EXIT: &str = "\
exit statuses of softgl:
  0  done: PNGs written (run, demo), pictures compared and any tolerance
     held (diff), installed (install)
  1  the program failed: crashed, exited non-zero, drew nothing, timed out
     (demo: some program failed)
  2  bad usage: a bad option, or a malformed event script
  3  the sources did not compile or link
  4  something is missing: a compiler, softgl's libraries, Mesa; or softgl
     was started by softgl too deep (SOFTGL_TOOL_DEPTH)
  5  diff: the tolerance did not hold, or the runs drew different frames
  6  run/diff --strict: the program used something softgl does not
     implement (demo --strict counts such a program as failed: 1)
softgl cc exits with the compiler's status.
";

/// `softgl help [TOPIC]`.
pub fn main(mut args: Args) -> Result<i32> {
    let topic = args.rest().first().map(|w| w.to_string_lossy().into_owned());
    let page = match topic.as_deref() {
        None => crate::HELP,
        Some("-h" | "--help" | "help") => HELP,
        Some("run") => commands::run::HELP,
        Some("cc") => commands::cc::HELP,
        Some("demo") => commands::demo::HELP,
        Some("diff") => commands::diff::HELP,
        Some("report") => commands::report::HELP,
        Some("grade") => commands::grade::HELP,
        Some("install") => commands::install::HELP,
        Some("events") => EVENTS,
        Some("environment" | "env") => ENVIRONMENT,
        Some("check" | "strict") => CHECK,
        Some("exit" | "status") => EXIT,
        Some(other) => {
            return Err(Failure::usage(format!(
                "no help on `{other}`; the topics are run, cc, demo, diff, report, grade, install, help, events, environment, check and exit"
            )));
        }
    };
    print!("{page}");
    Ok(0)
}
