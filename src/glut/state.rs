//! Everything GLUT knows, and the entry points that only read or change it
//! (the ones that call the program back live in [`super::mainloop`]).

use std::collections::{BTreeMap, VecDeque};

use super::api::api;
use super::callbacks::{Int3Fn, IntFn, MessageFn, VoidFn};
use super::clock::Clock;
use super::config::Config;
use super::menu::{Entry, EntryKind, Menus};
use super::script::Step;
use super::window::{ContextRequest, Surface, Window, WindowCallbacks};
use super::{GlutError, GlutResult, frames, init};
use crate::abi::gl;
use crate::abi::glut as g;

/// The screen a headless session pretends to have (as mesaref's Xvfb).
pub const SCREEN_WIDTH: i32 = 1280;
pub const SCREEN_HEIGHT: i32 = 1024;
/// Millimetres of that screen, at 96 dots per inch.
pub const SCREEN_WIDTH_MM: i32 = 339;
pub const SCREEN_HEIGHT_MM: i32 = 271;
/// The freeglut version whose API this is (3.4.0), as glutGet(GLUT_VERSION) encodes it.
pub const FREEGLUT_VERSION: i32 = 30400;

/// glutInit* settings for the next window.
#[derive(Clone, Copy, Debug)]
pub struct InitSettings {
    pub position: (i32, i32),
    pub size: (i32, i32),
    pub mode: u32,
    pub context: ContextRequest,
    pub context_flags: i32,
}

impl Default for InitSettings {
    fn default() -> InitSettings {
        InitSettings {
            position: (-1, -1),
            size: (300, 300),
            // freeglut's default display mode.
            mode: (g::GLUT_RGBA | g::GLUT_SINGLE | g::GLUT_DEPTH) as u32,
            context: ContextRequest {
                major: 1,
                minor: 0,
                profile: 0,
            },
            context_flags: 0,
        }
    }
}

/// glutSetOption values.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    pub action_on_close: i32,
    pub rendering_context: i32,
    pub direct_rendering: i32,
    pub skip_stale_motion: i32,
    pub visualize_normals: i32,
    pub stroke_join_dots: i32,
    pub allow_negative_position: i32,
    pub aux: i32,
    pub samples: i32,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            action_on_close: g::GLUT_ACTION_EXIT,
            rendering_context: g::GLUT_CREATE_NEW_CONTEXT,
            direct_rendering: g::GLUT_TRY_DIRECT_CONTEXT,
            skip_stale_motion: 0,
            visualize_normals: 0,
            // freeglut 3.4 starts with join dots off (glutGet answers 0).
            stroke_join_dots: 0,
            allow_negative_position: 0,
            aux: 0,
            samples: 4,
        }
    }
}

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
}

#[derive(Default)]
pub struct Glut {
    pub initialized: bool,
    pub program: String,
    pub config: Config,
    pub init: InitSettings,
    pub options: Options,
    pub windows: BTreeMap<i32, Window>,
    last_window_id: i32,
    /// GLUT's current window; its context is the current GL context.
    pub current: Option<i32>,
    gl_current: Option<i32>,
    pub menus: Menus,
    pub idle: Option<VoidFn>,
    pub menu_status: Option<Int3Fn>,
    pub menu_state: Option<IntFn>,
    pub clock: Clock,
    pub script: VecDeque<Step>,
    pub session: Session,
    pub input: Input,
    pub warnings: Vec<String>,
    pub key_repeat: i32,
    pub ignore_key_repeat: bool,
    pub error_fn: Option<MessageFn>,
    pub warning_fn: Option<MessageFn>,
    /// Depth of display callbacks running (a single-buffered frame ends with the outermost).
    pub in_display: u32,
    pub gldebug: bool,
    pub iconic: bool,
    at_exit_registered: bool,
}

/// The largest window side: GL_MAX_VIEWPORT_DIMS of softgl and of Mesa.
pub const MAX_WINDOW_SIZE: i32 = crate::framebuffer::MAX_DIMENSION as i32;

/// A window size no GL can draw into (it would also take gigabytes).
pub fn too_large(w: i32, h: i32) -> bool {
    w > MAX_WINDOW_SIZE || h > MAX_WINDOW_SIZE
}

fn too_large_message(function: &str, w: i32, h: i32) -> String {
    format!("{function}({w}, {h}): larger than the largest window ({MAX_WINDOW_SIZE}x{MAX_WINDOW_SIZE}); ignored")
}

fn not_initialised(function: &str) -> GlutError {
    GlutError::new(format!(
        "ERROR:  Function <{function}> called without first calling 'glutInit'."
    ))
}

fn no_window(function: &str) -> GlutError {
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

    /// The current window for callback setters: none (or before glutInit) is
    /// an error before glutInit and silently ignored without a window.
    fn callbacks_mut(&mut self, function: &str) -> GlutResult<Option<&mut WindowCallbacks>> {
        self.require_init(function)?;
        let Some(id) = self.current else {
            return Ok(None);
        };
        Ok(self.windows.get_mut(&id).map(|w| &mut w.callbacks))
    }

    /// Changes a callback of the current window.
    pub fn set_callback(&mut self, function: &str, set: impl FnOnce(&mut WindowCallbacks)) -> GlutResult<()> {
        if let Some(cb) = self.callbacks_mut(function)? {
            set(cb);
        }
        Ok(())
    }

    /// Makes `id` GLUT's current window and its context the current GL context.
    pub fn set_current(&mut self, id: i32) -> bool {
        let Some(w) = self.windows.get_mut(&id) else {
            return false;
        };
        self.current = Some(id);
        if self.gl_current != Some(id) {
            if !w.surface.make_current(api()) {
                return false;
            }
            self.gl_current = Some(id);
        }
        true
    }

    // ---- initialisation -------------------------------------------------

    /// glutInit: returns the argv indices the program keeps.
    pub fn glut_init(&mut self, args: &[String]) -> GlutResult<Vec<usize>> {
        if self.initialized {
            return Err(GlutError::new("ERROR:  illegal glutInit() reinitialization attempt"));
        }
        let program = args
            .first()
            .cloned()
            .or_else(|| std::env::args().next())
            .unwrap_or_default();
        let options = init::parse_args(args).map_err(GlutError::new)?;
        let config = Config::from_env().map_err(GlutError::usage)?;
        let script =
            super::script::parse(&config.events).map_err(|e| GlutError::usage(format!("SOFTGL_EVENTS: {e}")))?;

        // Keep what glutInitWindow*/glutInitDisplayMode set before glutInit.
        let init = self.init;
        let (error_fn, warning_fn) = (self.error_fn, self.warning_fn);
        let registered = self.at_exit_registered;
        *self = Glut {
            init,
            error_fn,
            warning_fn,
            at_exit_registered: registered,
            ..Glut::default()
        };
        self.program = program;
        self.initialized = true;
        self.iconic = options.iconic;
        self.gldebug = options.gldebug;
        self.key_repeat = g::GLUT_KEY_REPEAT_ON;
        if let Some(direct) = options.direct {
            self.options.direct_rendering = if direct {
                g::GLUT_FORCE_DIRECT_CONTEXT
            } else {
                g::GLUT_FORCE_INDIRECT_CONTEXT
            };
        }
        if let Some(spec) = &options.geometry {
            match init::parse_geometry(spec, (SCREEN_WIDTH, SCREEN_HEIGHT)) {
                Some(geo) => {
                    if let Some(w) = geo.size.0 {
                        self.init.size.0 = w.max(1);
                    }
                    if let Some(h) = geo.size.1 {
                        self.init.size.1 = h.max(1);
                    }
                    if let Some(p) = geo.position {
                        self.init.position = p;
                    }
                }
                None => self.warn(format!("-geometry: `{spec}` is not a geometry like 640x480+0+0")),
            }
        }
        frames::configure(
            frames::Destination {
                selection: config.frames.clone(),
                output: config.output.clone(),
                sheet: config.sheet.clone(),
                alpha: config.alpha,
                verbose: config.verbose,
            },
            &self.program,
        );
        self.script = script.into();
        self.config = config;
        if !self.at_exit_registered {
            self.at_exit_registered = super::api::register_at_exit(super::at_exit);
        }
        Ok(options.kept)
    }

    pub fn init_window_position(&mut self, x: i32, y: i32) {
        self.init.position = (x, y);
    }

    pub fn init_window_size(&mut self, w: i32, h: i32) {
        // freeglut ignores sizes that are not positive.
        if w > 0 && h > 0 {
            if too_large(w, h) {
                self.warn(too_large_message("glutInitWindowSize", w, h));
                return;
            }
            self.init.size = (w, h);
        }
    }

    pub fn init_display_string(&mut self, text: &str) {
        let (mode, unknown) = init::parse_display_string(text);
        for word in unknown {
            self.warn(format!("WARNING - Display string token not recognized:  {word}"));
        }
        self.init.mode = mode;
    }

    // ---- windows --------------------------------------------------------

    fn position_for_new_window(&self) -> (i32, i32) {
        let (x, y) = self.init.position;
        if self.options.allow_negative_position != 0 {
            (x, y)
        } else {
            // An unset (-1,-1) position puts the window at the screen's corner.
            (x.max(0), y.max(0))
        }
    }

    fn open_window(
        &mut self,
        function: &str,
        title: &str,
        parent: Option<i32>,
        geometry: (i32, i32, i32, i32),
    ) -> GlutResult<i32> {
        let mode = self.init.mode;
        if mode as i32 & g::GLUT_INDEX != 0 {
            return Err(GlutError::new(format!(
                "ERROR:  Internal error <no colour-index visual: only RGBA (GLUT_RGBA) windows exist> in function {function}"
            )));
        }
        let (x, y, w, h) = geometry;
        let (w, h) = (w.max(1), h.max(1));
        let surface = Surface::create(api(), mode, w, h, self.init.context)
            .map_err(|e| GlutError::new(format!("ERROR:  {function}: {e}")))?;
        self.last_window_id += 1;
        let id = self.last_window_id;
        let shown = parent.is_some() || !self.iconic;
        let last_frame_hash = pixel_hash(surface.pixels());
        self.windows.insert(
            id,
            Window {
                id,
                parent,
                children: Vec::new(),
                title: title.to_owned(),
                icon_title: title.to_owned(),
                x,
                y,
                width: w,
                height: h,
                mode,
                surface,
                callbacks: WindowCallbacks::default(),
                mapped: false,
                shown,
                needs_redisplay: false,
                pending_size: None,
                pending_position: None,
                pending_shown: None,
                cursor: g::GLUT_CURSOR_INHERIT,
                user_data: 0,
                menus: [None; 3],
                fullscreen: false,
                saved_geometry: (x, y, w, h),
                closing: false,
                last_frame_hash,
            },
        );
        if let Some(p) = parent
            && let Some(pw) = self.windows.get_mut(&p)
        {
            pw.children.push(id);
        }
        // The new context is current (Surface::create made it so).
        self.gl_current = Some(id);
        self.current = Some(id);
        Ok(id)
    }

    pub fn create_window(&mut self, title: &str) -> GlutResult<i32> {
        self.require_init("glutCreateWindow")?;
        let (x, y) = self.position_for_new_window();
        let (w, h) = self.config.size.unwrap_or(self.init.size);
        self.open_window("glutCreateWindow", title, None, (x, y, w, h))
    }

    pub fn create_sub_window(&mut self, parent: i32, x: i32, y: i32, w: i32, h: i32) -> GlutResult<i32> {
        self.require_init("glutCreateSubWindow")?;
        let Some(p) = self.windows.get(&parent) else {
            self.warn(format!("glutCreateSubWindow(): parent window ID {parent} not found"));
            return Ok(0);
        };
        // Negative values count from the parent's right/bottom edge, as in freeglut.
        let (pw, ph) = (p.width, p.height);
        let x = if x < 0 { (pw + x).max(0) } else { x };
        let y = if y < 0 { (ph + y).max(0) } else { y };
        let w = if w < 0 { (pw - x + w).max(1) } else { w };
        let h = if h < 0 { (ph - y + h).max(1) } else { h };
        let title = p.title.clone();
        self.open_window("glutCreateSubWindow", &title, Some(parent), (x, y, w, h))
    }

    /// Removes a window whose close callback has run (children first is the
    /// caller's job).
    pub fn remove_window(&mut self, id: i32) {
        let Some(w) = self.windows.remove(&id) else {
            return;
        };
        if let Some(p) = w.parent
            && let Some(pw) = self.windows.get_mut(&p)
        {
            pw.children.retain(|&c| c != id);
        }
        if self.gl_current == Some(id) {
            api().release_current();
            self.gl_current = None;
        }
        if self.current == Some(id) {
            self.current = None;
        }
        w.surface.destroy(api());
    }

    pub fn set_window(&mut self, id: i32) -> GlutResult<()> {
        self.require_init("glutSetWindow")?;
        if !self.windows.contains_key(&id) {
            self.warn(format!("glutSetWindow(): window ID {id} not found!"));
            return Ok(());
        }
        if !self.set_current(id) {
            self.warn(format!(
                "glutSetWindow(): cannot make the context of window {id} current"
            ));
        }
        Ok(())
    }

    pub fn get_window(&self) -> GlutResult<i32> {
        // 0 before glutInit too, as in freeglut.
        Ok(self.current.filter(|id| self.windows.contains_key(id)).unwrap_or(0))
    }

    pub fn set_title(&mut self, function: &str, title: &str, icon: bool) -> GlutResult<()> {
        let w = self.window_mut(function)?;
        if w.parent.is_none() {
            if icon {
                w.icon_title = title.to_owned();
            } else {
                w.title = title.to_owned();
            }
        }
        Ok(())
    }

    pub fn reshape_window(&mut self, width: i32, height: i32) -> GlutResult<()> {
        self.window_mut("glutReshapeWindow")?;
        if too_large(width, height) {
            self.warn(too_large_message("glutReshapeWindow", width, height));
            return Ok(());
        }
        let w = self.window_mut("glutReshapeWindow")?;
        w.pending_size = Some((width.max(1), height.max(1)));
        w.fullscreen = false;
        Ok(())
    }

    pub fn position_window(&mut self, x: i32, y: i32) -> GlutResult<()> {
        let w = self.window_mut("glutPositionWindow")?;
        w.pending_position = Some((x, y));
        w.fullscreen = false;
        Ok(())
    }

    pub fn full_screen(&mut self, function: &str, mode: FullScreen) -> GlutResult<()> {
        let w = self.window_mut(function)?;
        if w.parent.is_some() {
            let id = w.id;
            self.warn(format!("{function} called on a subwindow (window {id}), ignoring"));
            return Ok(());
        }
        let enter = match mode {
            FullScreen::Enter => true,
            FullScreen::Leave => false,
            FullScreen::Toggle => !w.fullscreen,
        };
        if enter == w.fullscreen {
            return Ok(());
        }
        if enter {
            let (x, y) = w.pending_position.unwrap_or((w.x, w.y));
            let (width, height) = w.pending_size.unwrap_or((w.width, w.height));
            w.saved_geometry = (x, y, width, height);
            w.pending_position = Some((0, 0));
            w.pending_size = Some((SCREEN_WIDTH, SCREEN_HEIGHT));
        } else {
            let (x, y, width, height) = w.saved_geometry;
            w.pending_position = Some((x, y));
            w.pending_size = Some((width, height));
        }
        w.fullscreen = enter;
        Ok(())
    }

    pub fn show_window(&mut self, function: &str, shown: bool) -> GlutResult<()> {
        let w = self.window_mut(function)?;
        w.pending_shown = Some(shown);
        Ok(())
    }

    pub fn post_redisplay(&mut self, window: Option<i32>) -> GlutResult<()> {
        let function = if window.is_some() {
            "glutPostWindowRedisplay"
        } else {
            "glutPostRedisplay"
        };
        self.require_init(function)?;
        let id = match window {
            Some(id) => id,
            None => self.current.ok_or_else(|| no_window(function))?,
        };
        match self.windows.get_mut(&id) {
            Some(w) => w.needs_redisplay = true,
            // freeglut ignores an unknown window.
            None if window.is_some() => {}
            None => return Err(no_window(function)),
        }
        Ok(())
    }

    /// A frame: the whole buffer of window `id`, after glFinish.
    pub fn capture(&mut self, id: i32) {
        if !self.set_current(id) {
            return;
        }
        api().finish();
        api().end_frame();
        let w = self.windows.get_mut(&id).expect("set_current found it");
        let (width, height) = w.surface.size();
        frames::record(width, height, w.surface.pixels(), self.clock.now());
        w.last_frame_hash = pixel_hash(w.surface.pixels());
        // Flushes before this point belong to this frame.
        frames::take_flush();
    }

    /// glutSwapBuffers on the current window.
    pub fn swap_buffers(&mut self) -> GlutResult<()> {
        let w = self.window_mut("glutSwapBuffers")?;
        let (id, double, native) = (w.id, w.is_double(), w.surface.native_double);
        if !self.set_current(id) {
            return Ok(());
        }
        if !double {
            // Single-buffered: a flush, and a frame only outside display callbacks.
            api().flush();
            if self.in_display == 0 {
                self.capture(id);
            }
            return Ok(());
        }
        if native {
            api().finish();
            api().softgl_swap_buffers();
        }
        self.capture(id);
        Ok(())
    }

    /// Drawing outside display callbacks in a single-buffered window: a
    /// glFlush/glFinish the GL reported ([`frames::note_flush`]), or pixels
    /// that changed since the last frame, ends a frame. Called after input,
    /// timer, idle and menu callbacks, between glutMainLoopEvent calls and at
    /// exit (`with_gl` false: no GL calls then).
    pub fn capture_drawing_outside_display(&mut self, with_gl: bool) {
        if self.in_display > 0 {
            return;
        }
        let flushed = frames::take_flush();
        let Some(id) = self
            .current
            .filter(|id| self.windows.get(id).is_some_and(|w| !w.is_double()))
        else {
            return;
        };
        if with_gl {
            if !self.set_current(id) {
                return;
            }
            api().finish();
        }
        let w = self.windows.get_mut(&id).expect("checked above");
        let hash = pixel_hash(w.surface.pixels());
        if flushed || hash != w.last_frame_hash {
            let (width, height) = w.surface.size();
            frames::record(width, height, w.surface.pixels(), self.clock.now());
            w.last_frame_hash = hash;
            if with_gl {
                api().end_frame();
            }
        }
    }

    // ---- state queries --------------------------------------------------

    fn gl_integer(&mut self, pname: crate::abi::types::GLenum) -> Option<i32> {
        let id = self.current?;
        if !self.set_current(id) {
            return None;
        }
        api().get_integer(pname)
    }

    pub fn get(&mut self, what: i32) -> GlutResult<i32> {
        match what {
            g::GLUT_INIT_STATE => return Ok(self.initialized as i32),
            g::GLUT_ELAPSED_TIME => return Ok(self.clock.elapsed_ms()),
            _ => {}
        }
        self.require_init("glutGet")?;
        let init = self.init;
        let o = self.options;
        let value = match what {
            g::GLUT_SCREEN_WIDTH => SCREEN_WIDTH,
            g::GLUT_SCREEN_HEIGHT => SCREEN_HEIGHT,
            g::GLUT_SCREEN_WIDTH_MM => SCREEN_WIDTH_MM,
            g::GLUT_SCREEN_HEIGHT_MM => SCREEN_HEIGHT_MM,
            g::GLUT_INIT_WINDOW_X => init.position.0,
            g::GLUT_INIT_WINDOW_Y => init.position.1,
            g::GLUT_INIT_WINDOW_WIDTH => init.size.0,
            g::GLUT_INIT_WINDOW_HEIGHT => init.size.1,
            g::GLUT_INIT_DISPLAY_MODE => init.mode as i32,
            g::GLUT_INIT_MAJOR_VERSION => init.context.major,
            g::GLUT_INIT_MINOR_VERSION => init.context.minor,
            g::GLUT_INIT_FLAGS => init.context_flags,
            g::GLUT_INIT_PROFILE => init.context.profile,
            g::GLUT_DISPLAY_MODE_POSSIBLE => {
                let m = init.mode as i32;
                (m & (g::GLUT_INDEX | g::GLUT_STEREO | g::GLUT_LUMINANCE) == 0) as i32
            }
            g::GLUT_ACTION_ON_WINDOW_CLOSE => o.action_on_close,
            g::GLUT_VERSION => FREEGLUT_VERSION,
            g::GLUT_RENDERING_CONTEXT => o.rendering_context,
            g::GLUT_DIRECT_RENDERING => o.direct_rendering,
            g::GLUT_SKIP_STALE_MOTION_EVENTS => o.skip_stale_motion,
            g::GLUT_GEOMETRY_VISUALIZE_NORMALS => o.visualize_normals,
            g::GLUT_STROKE_FONT_DRAW_JOIN_DOTS => o.stroke_join_dots,
            g::GLUT_ALLOW_NEGATIVE_WINDOW_POSITION => o.allow_negative_position,
            g::GLUT_AUX => o.aux,
            g::GLUT_MULTISAMPLE => o.samples,
            g::GLUT_MENU_NUM_ITEMS => self.menus.current_mut().map_or(0, |m| m.entries.len() as i32),
            g::GLUT_WINDOW_BORDER_WIDTH | g::GLUT_WINDOW_HEADER_HEIGHT => 0,
            _ => return self.get_window_value(what),
        };
        Ok(value)
    }

    fn get_window_value(&mut self, what: i32) -> GlutResult<i32> {
        let Some(w) = self.current.and_then(|id| self.windows.get(&id)) else {
            // Window queries with no window answer 0, as in freeglut.
            return Ok(match what {
                g::GLUT_WINDOW_X..=g::GLUT_WINDOW_SRGB => 0,
                _ => {
                    self.warn(format!("glutGet(): missing enum handle {what}"));
                    -1
                }
            });
        };
        let mode = w.mode as i32;
        let value = match what {
            g::GLUT_WINDOW_X => w.x,
            g::GLUT_WINDOW_Y => w.y,
            g::GLUT_WINDOW_WIDTH => w.width,
            g::GLUT_WINDOW_HEIGHT => w.height,
            g::GLUT_WINDOW_DOUBLEBUFFER => (mode & g::GLUT_DOUBLE != 0) as i32,
            g::GLUT_WINDOW_RGBA => 1,
            g::GLUT_WINDOW_PARENT => w.parent.unwrap_or(0),
            g::GLUT_WINDOW_NUM_CHILDREN => w.children.len() as i32,
            g::GLUT_WINDOW_COLORMAP_SIZE => 0,
            g::GLUT_WINDOW_NUM_SAMPLES => 0,
            g::GLUT_WINDOW_STEREO => 0,
            g::GLUT_WINDOW_CURSOR => w.cursor,
            g::GLUT_WINDOW_FORMAT_ID => 1,
            g::GLUT_WINDOW_SRGB => 0,
            g::GLUT_FULL_SCREEN => w.fullscreen as i32,
            g::GLUT_WINDOW_BUFFER_SIZE => {
                let bits = [gl::GL_RED_BITS, gl::GL_GREEN_BITS, gl::GL_BLUE_BITS, gl::GL_ALPHA_BITS];
                let asked = 32;
                let mut sum = 0;
                for b in bits {
                    match self.gl_integer(b) {
                        Some(v) => sum += v,
                        None => return Ok(asked),
                    }
                }
                sum
            }
            _ => {
                let (pname, asked) = match what {
                    g::GLUT_WINDOW_STENCIL_SIZE => {
                        (gl::GL_STENCIL_BITS, if mode & g::GLUT_STENCIL != 0 { 8 } else { 0 })
                    }
                    g::GLUT_WINDOW_DEPTH_SIZE => (gl::GL_DEPTH_BITS, if mode & g::GLUT_DEPTH != 0 { 24 } else { 0 }),
                    g::GLUT_WINDOW_RED_SIZE => (gl::GL_RED_BITS, 8),
                    g::GLUT_WINDOW_GREEN_SIZE => (gl::GL_GREEN_BITS, 8),
                    g::GLUT_WINDOW_BLUE_SIZE => (gl::GL_BLUE_BITS, 8),
                    g::GLUT_WINDOW_ALPHA_SIZE => (gl::GL_ALPHA_BITS, 8),
                    g::GLUT_WINDOW_ACCUM_RED_SIZE => {
                        (gl::GL_ACCUM_RED_BITS, if mode & g::GLUT_ACCUM != 0 { 16 } else { 0 })
                    }
                    g::GLUT_WINDOW_ACCUM_GREEN_SIZE => {
                        (gl::GL_ACCUM_GREEN_BITS, if mode & g::GLUT_ACCUM != 0 { 16 } else { 0 })
                    }
                    g::GLUT_WINDOW_ACCUM_BLUE_SIZE => {
                        (gl::GL_ACCUM_BLUE_BITS, if mode & g::GLUT_ACCUM != 0 { 16 } else { 0 })
                    }
                    g::GLUT_WINDOW_ACCUM_ALPHA_SIZE => {
                        (gl::GL_ACCUM_ALPHA_BITS, if mode & g::GLUT_ACCUM != 0 { 16 } else { 0 })
                    }
                    _ => {
                        self.warn(format!("glutGet(): missing enum handle {what}"));
                        return Ok(-1);
                    }
                };
                self.gl_integer(pname).unwrap_or(asked)
            }
        };
        Ok(value)
    }

    pub fn device_get(&mut self, what: i32) -> GlutResult<i32> {
        self.require_init("glutDeviceGet")?;
        Ok(match what {
            g::GLUT_HAS_KEYBOARD | g::GLUT_HAS_MOUSE => 1,
            g::GLUT_NUM_MOUSE_BUTTONS => 3,
            g::GLUT_HAS_SPACEBALL
            | g::GLUT_HAS_DIAL_AND_BUTTON_BOX
            | g::GLUT_HAS_TABLET
            | g::GLUT_NUM_SPACEBALL_BUTTONS
            | g::GLUT_NUM_BUTTON_BOX_BUTTONS
            | g::GLUT_NUM_DIALS
            | g::GLUT_NUM_TABLET_BUTTONS
            | g::GLUT_HAS_JOYSTICK
            | g::GLUT_OWNS_JOYSTICK
            | g::GLUT_JOYSTICK_BUTTONS
            | g::GLUT_JOYSTICK_AXES
            | g::GLUT_JOYSTICK_POLL_RATE => 0,
            g::GLUT_DEVICE_IGNORE_KEY_REPEAT => self.ignore_key_repeat as i32,
            g::GLUT_DEVICE_KEY_REPEAT => self.key_repeat,
            _ => {
                self.warn(format!("glutDeviceGet(): missing enum handle {what}"));
                -1
            }
        })
    }

    pub fn get_modifiers(&mut self) -> GlutResult<i32> {
        self.require_init("glutGetModifiers")?;
        if !self.input.in_input_callback {
            self.warn("glutGetModifiers() called outside an input callback");
            return Ok(0);
        }
        Ok(self.input.modifiers)
    }

    pub fn set_option(&mut self, what: i32, value: i32) -> GlutResult<()> {
        self.require_init("glutSetOption")?;
        if matches!(what, g::GLUT_INIT_WINDOW_WIDTH | g::GLUT_INIT_WINDOW_HEIGHT) && too_large(value, value) {
            self.warn(too_large_message("glutSetOption", value, value));
            return Ok(());
        }
        let o = &mut self.options;
        match what {
            g::GLUT_INIT_WINDOW_X => self.init.position.0 = value,
            g::GLUT_INIT_WINDOW_Y => self.init.position.1 = value,
            g::GLUT_INIT_WINDOW_WIDTH => self.init.size.0 = value,
            g::GLUT_INIT_WINDOW_HEIGHT => self.init.size.1 = value,
            g::GLUT_INIT_DISPLAY_MODE => self.init.mode = value as u32,
            g::GLUT_ACTION_ON_WINDOW_CLOSE => o.action_on_close = value,
            g::GLUT_RENDERING_CONTEXT => {
                o.rendering_context = if value == g::GLUT_USE_CURRENT_CONTEXT {
                    g::GLUT_USE_CURRENT_CONTEXT
                } else {
                    g::GLUT_CREATE_NEW_CONTEXT
                }
            }
            g::GLUT_DIRECT_RENDERING => o.direct_rendering = value,
            g::GLUT_WINDOW_CURSOR => {
                if let Some(w) = self.current.and_then(|id| self.windows.get_mut(&id)) {
                    w.cursor = value;
                }
            }
            g::GLUT_AUX => o.aux = value,
            g::GLUT_MULTISAMPLE => o.samples = value,
            g::GLUT_SKIP_STALE_MOTION_EVENTS => o.skip_stale_motion = (value != 0) as i32,
            g::GLUT_GEOMETRY_VISUALIZE_NORMALS => o.visualize_normals = (value != 0) as i32,
            g::GLUT_STROKE_FONT_DRAW_JOIN_DOTS => o.stroke_join_dots = (value != 0) as i32,
            g::GLUT_ALLOW_NEGATIVE_WINDOW_POSITION => o.allow_negative_position = (value != 0) as i32,
            _ => self.warn(format!("glutSetOption(): missing enum handle {what}")),
        }
        Ok(())
    }

    pub fn set_cursor(&mut self, cursor: i32) -> GlutResult<()> {
        self.window_mut("glutSetCursor")?.cursor = cursor;
        Ok(())
    }

    pub fn warp_pointer(&mut self, x: i32, y: i32) -> GlutResult<()> {
        self.window_mut("glutWarpPointer")?;
        self.input.x = x;
        self.input.y = y;
        Ok(())
    }

    pub fn extension_supported(&mut self, name: &str) -> GlutResult<i32> {
        self.require_init("glutExtensionSupported")?;
        let Some(id) = self.current else { return Ok(0) };
        if name.is_empty() || name.contains(' ') || !self.set_current(id) {
            return Ok(0);
        }
        Ok(api().extensions().iter().any(|e| e == name) as i32)
    }

    /// glutReportErrors: every pending GL error as a warning.
    pub fn report_gl_errors(&mut self) -> GlutResult<()> {
        self.require_init("glutReportErrors")?;
        if let Some(id) = self.current {
            self.set_current(id);
        } else {
            return Ok(());
        }
        // A context reports a bounded number of distinct errors.
        for _ in 0..16 {
            let e = api().get_error();
            if e == gl::GL_NO_ERROR {
                break;
            }
            self.warn(format!("GL error: {}", gl_error_string(e)));
        }
        Ok(())
    }

    pub fn set_window_data(&mut self, data: usize) -> GlutResult<()> {
        self.window_mut("glutSetWindowData")?.user_data = data;
        Ok(())
    }

    pub fn window_data(&mut self) -> GlutResult<usize> {
        Ok(self.window_mut("glutGetWindowData")?.user_data)
    }

    // ---- menus ----------------------------------------------------------

    pub fn create_menu(&mut self, callback: Option<IntFn>) -> GlutResult<i32> {
        self.require_init("glutCreateMenu")?;
        Ok(self.menus.create(callback))
    }

    pub fn get_menu(&self) -> GlutResult<i32> {
        self.require_init("glutGetMenu")?;
        Ok(self.menus.current.unwrap_or(0))
    }

    pub fn set_menu(&mut self, id: i32) -> GlutResult<()> {
        self.require_init("glutSetMenu")?;
        if self.menus.exists(id) {
            self.menus.current = Some(id);
        } else {
            self.warn(format!("glutSetMenu(): menu ID {id} not found!"));
        }
        Ok(())
    }

    pub fn add_menu_entry(&mut self, function: &str, label: &str, kind: EntryKind) -> GlutResult<()> {
        self.require_init(function)?;
        if let EntryKind::SubMenu(sub) = kind
            && !self.menus.exists(sub)
        {
            self.warn(format!("{function}(): submenu ID {sub} not found!"));
            return Ok(());
        }
        if let Some(m) = self.menus.current_mut() {
            m.entries.push(Entry {
                label: label.to_owned(),
                kind,
            });
        }
        Ok(())
    }

    pub fn change_menu_item(&mut self, function: &str, item: i32, label: &str, kind: EntryKind) -> GlutResult<()> {
        self.require_init(function)?;
        if let EntryKind::SubMenu(sub) = kind
            && !self.menus.exists(sub)
        {
            self.warn(format!("{function}(): submenu ID {sub} not found!"));
            return Ok(());
        }
        if let Some(m) = self.menus.current_mut() {
            match usize::try_from(item)
                .ok()
                .and_then(|i| i.checked_sub(1))
                .and_then(|i| m.entries.get_mut(i))
            {
                Some(e) => {
                    *e = Entry {
                        label: label.to_owned(),
                        kind,
                    }
                }
                None => {
                    let n = m.entries.len();
                    self.warn(format!("{function}(): item {item} not found (the menu has {n} items)"));
                }
            }
        }
        Ok(())
    }

    pub fn remove_menu_item(&mut self, item: i32) -> GlutResult<()> {
        self.require_init("glutRemoveMenuItem")?;
        if let Some(m) = self.menus.current_mut() {
            match usize::try_from(item)
                .ok()
                .and_then(|i| i.checked_sub(1))
                .filter(|&i| i < m.entries.len())
            {
                Some(i) => {
                    m.entries.remove(i);
                }
                None => {
                    let n = m.entries.len();
                    self.warn(format!(
                        "glutRemoveMenuItem(): item {item} not found (the menu has {n} items)"
                    ));
                }
            }
        }
        Ok(())
    }

    pub fn attach_menu(&mut self, button: i32, attach: bool) -> GlutResult<()> {
        let function = if attach { "glutAttachMenu" } else { "glutDetachMenu" };
        self.require_init(function)?;
        let menu = self.menus.current;
        let Some(w) = self.current.and_then(|id| self.windows.get_mut(&id)) else {
            return Ok(());
        };
        let Some(slot) = usize::try_from(button).ok().and_then(|b| w.menus.get_mut(b)) else {
            return Ok(());
        };
        if attach {
            if menu.is_some() {
                *slot = menu;
            }
        } else {
            *slot = None;
        }
        Ok(())
    }

    /// glutDestroyMenu: returns the menu's destroy callback to run.
    pub fn destroy_menu(&mut self, id: i32) -> GlutResult<Option<VoidFn>> {
        self.require_init("glutDestroyMenu")?;
        let Some(menu) = self.menus.destroy(id) else {
            return Ok(None);
        };
        for w in self.windows.values_mut() {
            for slot in &mut w.menus {
                if *slot == Some(id) {
                    *slot = None;
                }
            }
        }
        Ok(menu.destroy_callback)
    }

    pub fn set_menu_data(&mut self, data: usize) -> GlutResult<()> {
        self.require_init("glutSetMenuData")?;
        if let Some(m) = self.menus.current_mut() {
            m.user_data = data;
        }
        Ok(())
    }

    pub fn menu_data(&mut self) -> GlutResult<usize> {
        self.require_init("glutGetMenuData")?;
        Ok(self.menus.current_mut().map_or(0, |m| m.user_data))
    }

    pub fn set_menu_destroy_func(&mut self, f: Option<VoidFn>) -> GlutResult<()> {
        self.require_init("glutMenuDestroyFunc")?;
        if let Some(m) = self.menus.current_mut() {
            m.destroy_callback = f;
        }
        Ok(())
    }

    // ---- timers and global callbacks -----------------------------------

    pub fn add_timer(&mut self, ms: u32, f: Option<IntFn>, value: i32) -> GlutResult<()> {
        self.require_init("glutTimerFunc")?;
        match f {
            Some(f) => self.clock.add_timer(ms, f, value),
            None => self.warn("Fatal error in program.  NULL timer callback not permitted"),
        }
        Ok(())
    }

    pub fn set_idle(&mut self, f: Option<VoidFn>) -> GlutResult<()> {
        self.require_init("glutIdleFunc")?;
        self.idle = f;
        Ok(())
    }

    pub fn set_menu_status(
        &mut self,
        status: Option<Int3Fn>,
        state: Option<IntFn>,
        which: MenuStatusKind,
    ) -> GlutResult<()> {
        match which {
            MenuStatusKind::Status => {
                self.require_init("glutMenuStatusFunc")?;
                self.menu_status = status;
            }
            MenuStatusKind::State => {
                self.require_init("glutMenuStateFunc")?;
                self.menu_state = state;
            }
        }
        Ok(())
    }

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

/// Which menu-use callback (the GLUT 3 status one, or the older state one).
#[derive(Clone, Copy, Debug)]
pub enum MenuStatusKind {
    Status,
    State,
}

/// Arguments of glutFullScreen / glutLeaveFullScreen / glutFullScreenToggle.
#[derive(Clone, Copy, Debug)]
pub enum FullScreen {
    Enter,
    Leave,
    Toggle,
}

/// A digest of a window's pixels, to notice drawing outside display callbacks.
pub fn pixel_hash(pixels: &[u8]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::hash::DefaultHasher::new();
    pixels.hash(&mut h);
    h.finish()
}

/// The message gluErrorString gives for a GL error.
pub fn gl_error_string(e: u32) -> String {
    match e {
        gl::GL_INVALID_ENUM => "invalid enumerant".into(),
        gl::GL_INVALID_VALUE => "invalid value".into(),
        gl::GL_INVALID_OPERATION => "invalid operation".into(),
        gl::GL_STACK_OVERFLOW => "stack overflow".into(),
        gl::GL_STACK_UNDERFLOW => "stack underflow".into(),
        gl::GL_OUT_OF_MEMORY => "out of memory".into(),
        0x0506 => "invalid framebuffer operation".into(),
        other => format!("unknown GL error 0x{other:04X}"),
    }
}
