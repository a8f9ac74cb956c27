//! Everything GLUT knows ([`Glut`]) and what every entry point needs (the
//! checks for glutInit and a current window). The entry points that only
//! read or change the state are in the modules of their jobs (see
//! [`super`]); the ones that call the program back live in
//! [`super::mainloop`].

use std::collections::{BTreeMap, VecDeque};

use super::clock::Clock;
use super::config::Config;
use super::menu::Menus;
use super::script::Step;
use super::settings::{InitSettings, Options};
use super::window::Window;
use super::{GlutError, GlutResult};
use crate::client::callbacks::{Int3Cb, IntCb, MessageCb, VoidCb};

/// The scripted user's pointer and keys.
#[derive(Clone, Copy, Debug, Default)]
pub struct Input {
    pub x: i32,
    pub y: i32,
    /// Bit n: button n is held.
    pub buttons: u32,
    pub modifiers: i32,
    /// Inside a keyboard/special/mouse/wheel callback (glutGetModifiers is valid).
    pub in_input_callback: bool,
}

/// Where the scripted session is.
#[derive(Clone, Copy, Debug, Default)]
pub struct Session {
    /// glutMainLoop is running.
    pub running: bool,
    /// glutLeaveMainLoop was called (or a close asked the loop to return).
    pub stop: bool,
    /// The window events go to (`window:N`), when set.
    pub event_window: Option<i32>,
    /// Idle ticks left of the current `idle:N` event.
    pub idle_left: u32,
    /// The script has ended (its final close happened).
    pub ended: bool,
    /// glutMainLoopEvent calls since the end with no window left.
    pub calls_after_end: u32,
    /// Buffer swaps in the display callback running now.
    pub display_swaps: u32,
    /// The program's glFlush/glFinish calls in the single-buffered display
    /// callback running now.
    pub display_flushes: u32,
    /// The display callback was seen looping with events left (said once).
    pub loop_reported: bool,
}

/// Game mode: what glutGameModeString asked for (unset parts are -1 to
/// glutGameModeGet, as in freeglut) and the window while it is on.
#[derive(Clone, Copy, Debug, Default)]
pub struct GameMode {
    pub size: Option<(i32, i32)>,
    pub depth: Option<i32>,
    pub rate: Option<i32>,
    pub window: Option<i32>,
}

impl GameMode {
    /// Reads `[WxH][:BITS][@HZ]`; `None` when it is none of that.
    pub fn parse(spec: &str) -> Option<GameMode> {
        let spec = spec.trim();
        let (rest, rate) = match spec.split_once('@') {
            Some((r, hz)) => (r, Some(hz.trim().parse().ok()?)),
            None => (spec, None),
        };
        let (size, depth) = match rest.split_once(':') {
            Some((s, bits)) => (s, Some(bits.trim().parse().ok()?)),
            None => (rest, None),
        };
        let size = match size.trim() {
            "" => None,
            s => Some(super::config::parse_size(s)?),
        };
        if size.is_none() && depth.is_none() && rate.is_none() {
            return None;
        }
        Some(GameMode {
            size,
            depth,
            rate,
            window: None,
        })
    }
}

#[derive(Default)]
pub struct Glut {
    pub initialized: bool,
    pub program: String,
    pub config: Config,
    pub init: InitSettings,
    pub options: Options,
    pub windows: BTreeMap<i32, Window>,
    pub(super) last_window_id: i32,
    /// GLUT's current window; its context is the current GL context.
    pub current: Option<i32>,
    /// glutGameModeString's request and glutEnterGameMode's window.
    pub game_mode: GameMode,
    pub(super) gl_current: Option<i32>,
    pub menus: Menus,
    pub idle: Option<VoidCb>,
    pub menu_status: Option<Int3Cb>,
    pub menu_state: Option<IntCb>,
    pub clock: Clock,
    pub script: VecDeque<Step>,
    pub session: Session,
    pub input: Input,
    pub warnings: Vec<String>,
    pub key_repeat: i32,
    pub ignore_key_repeat: bool,
    pub error_fn: Option<MessageCb>,
    pub warning_fn: Option<MessageCb>,
    /// Depth of display callbacks running (a single-buffered frame ends with the outermost).
    pub in_display: u32,
    pub gldebug: bool,
    pub iconic: bool,
    pub(super) at_exit_registered: bool,
}

/// The largest window side: GL_MAX_VIEWPORT_DIMS of softgl and of Mesa.
pub const MAX_WINDOW_SIZE: i32 = crate::framebuffer::MAX_DIMENSION as i32;

/// A window size no GL can draw into (it would also take gigabytes).
pub fn too_large(w: i32, h: i32) -> bool {
    w > MAX_WINDOW_SIZE || h > MAX_WINDOW_SIZE
}

pub(super) fn too_large_message(function: &str, w: i32, h: i32) -> String {
    format!("{function}({w}, {h}): larger than the largest window ({MAX_WINDOW_SIZE}x{MAX_WINDOW_SIZE}); ignored")
}

pub(super) fn not_initialised(function: &str) -> GlutError {
    GlutError::new(format!(
        "ERROR:  Function <{function}> called without first calling 'glutInit'."
    ))
}

pub(super) fn no_window(function: &str) -> GlutError {
    GlutError::new(format!(
        "ERROR:  Function <{function}> called with no current window defined."
    ))
}

impl Glut {
    pub fn warn(&mut self, message: impl Into<String>) {
        self.warnings.push(message.into());
    }

    pub fn require_init(&self, function: &str) -> GlutResult<()> {
        if self.initialized {
            Ok(())
        } else {
            Err(not_initialised(function))
        }
    }

    /// The current window, for functions that need one (freeglut's
    /// FREEGLUT_EXIT_IF_NO_WINDOW).
    pub fn window_mut(&mut self, function: &str) -> GlutResult<&mut Window> {
        self.require_init(function)?;
        let id = self.current.ok_or_else(|| no_window(function))?;
        self.windows.get_mut(&id).ok_or_else(|| no_window(function))
    }

    // ---- initialisation -------------------------------------------------

    // ---- windows --------------------------------------------------------

    // ---- state queries --------------------------------------------------

    // ---- menus ----------------------------------------------------------

    // ---- timers and global callbacks -----------------------------------

    pub fn leave_main_loop(&mut self) -> GlutResult<()> {
        self.require_init("glutLeaveMainLoop")?;
        if self.session.running {
            self.session.stop = true;
        }
        Ok(())
    }

    /// Forgets the session after its windows are destroyed (freeglut's
    /// deinitialisation); glutInit may start a new one.
    pub fn deinitialize(&mut self) {
        let ids: Vec<i32> = self.windows.keys().copied().collect();
        for id in ids {
            self.remove_window(id);
        }
        let program = std::mem::take(&mut self.program);
        let registered = self.at_exit_registered;
        *self = Glut {
            program,
            at_exit_registered: registered,
            ..Glut::default()
        };
    }

    /// The window scripted events go to: the one `window:N` chose, else the
    /// first top-level window still open.
    pub fn event_window(&self) -> Option<i32> {
        if let Some(id) = self.session.event_window
            && self.windows.contains_key(&id)
        {
            return Some(id);
        }
        self.windows
            .values()
            .find(|w| w.parent.is_none())
            .or_else(|| self.windows.values().next())
            .map(|w| w.id)
    }
}
