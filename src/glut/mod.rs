//! The headless GLUT: freeglut's API over OSMesa contexts, with a
//! deterministic main loop driven by an event script instead of a window
//! system.
//!
//! GLUT calls the GL, OSMesa and the program's callbacks through
//! [`crate::client`], the one place outside the C boundary with `unsafe`.
//!
//! - [`state`]: everything GLUT knows ([`Glut`]: windows, menus, options,
//!   input, the session); the entry points that only read or change it are
//!   `impl Glut` blocks in the module of their job:
//! - [`settings`]: glutInit, the glutInit* settings and glutSetOption;
//! - [`window`], [`menu`]: windows (context + buffer) and menus;
//! - [`clock`]: the virtual clock, timers and the idle callback;
//! - [`present`]: when a window's buffer becomes a frame (swaps, flushes);
//! - [`query`]: glutGet, glutDeviceGet and the other questions.
//! - [`mainloop`]: glutMainLoop / glutMainLoopEvent: runs the script.
//! - [`script`]: the event script; [`init`]: glutInit's parsers.
//! - [`frames`], [`config`]: presented frames, PNG output, environment.
//!
//! Locking: all state sits behind one mutex, which is never held while a
//! program callback runs (callbacks call GLUT again).
#![forbid(unsafe_code)]

pub mod animation;
pub mod clock;
pub mod config;
pub mod fonts;
pub mod frames;
pub mod init;
pub mod mainloop;
pub mod menu;
pub mod present;
pub mod query;
pub mod script;
pub mod settings;
pub mod shapes;
pub mod state;
pub mod teapot;
pub mod window;

use std::sync::{LazyLock, Mutex, MutexGuard};

pub use frames::note_flush;
pub use state::Glut;

/// A GLUT error that ends the program (freeglut's fgError), or a bad
/// environment/script (status 2).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GlutError {
    pub message: String,
    /// The exit status: 1 like freeglut's errors, 2 for a bad SOFTGL_* setting.
    pub status: i32,
}

impl GlutError {
    pub fn new(message: impl Into<String>) -> GlutError {
        GlutError {
            message: message.into(),
            status: 1,
        }
    }

    pub fn usage(message: impl Into<String>) -> GlutError {
        GlutError {
            message: message.into(),
            status: 2,
        }
    }
}

pub type GlutResult<T> = Result<T, GlutError>;

static STATE: LazyLock<Mutex<Glut>> = LazyLock::new(|| Mutex::new(Glut::default()));

fn lock() -> MutexGuard<'static, Glut> {
    STATE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Runs `f` on the GLUT state, then reports the warnings it raised (after
/// unlocking, since a glutInitWarningFunc handler is program code).
pub fn with<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    let (result, warnings, handler, program) = {
        let mut g = lock();
        let result = f(&mut g);
        (result, std::mem::take(&mut g.warnings), g.warning_fn, g.program.clone())
    };
    for w in warnings {
        if let Some(h) = handler
            && crate::client::callbacks::call_message_fn(h, &w)
        {
            continue;
        }
        eprintln!("{}{w}", prefix(&program));
    }
    result
}

/// `softgl (program): `, the start of every GLUT message.
fn prefix(program: &str) -> String {
    if program.is_empty() {
        "softgl: ".to_owned()
    } else {
        format!("softgl ({program}): ")
    }
}

/// Reports an error the way freeglut's fgError does: the program's
/// glutInitErrorFunc handler if it set one (the failing call then returns),
/// else a message on stderr and exit(1). Settings errors exit with status 2.
pub fn report_error(e: GlutError) {
    let (handler, program) = {
        let g = lock();
        (g.error_fn, g.program.clone())
    };
    if e.status == 2 {
        frames::abandon();
        eprintln!("softgl: {}", e.message);
        // the softgl tool reports it as its own usage error
        if let Some(path) = std::env::var_os("SOFTGL_USAGE_ERROR_FILE").filter(|p| !p.is_empty()) {
            let _ = std::fs::write(path, &e.message);
        }
        std::process::exit(2);
    }
    if let Some(h) = handler
        && crate::client::callbacks::call_message_fn(h, &e.message)
    {
        return;
    }
    frames::abandon();
    eprintln!("{}{}", prefix(&program), e.message);
    std::process::exit(e.status);
}

/// The process is exiting (atexit): write the frames not yet written.
pub extern "C" fn at_exit() {
    let _ = std::panic::catch_unwind(|| {
        if let Ok(mut g) = STATE.try_lock() {
            // exit() inside a single-buffered display callback: what it drew
            // so far is on screen, so the display counts as ended.
            g.in_display = 0;
            g.capture_drawing_outside_display(false);
        }
        frames::finish();
    });
}
