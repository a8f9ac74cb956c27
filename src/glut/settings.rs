//! What the program sets before and between windows: glutInit and the
//! glutInit* settings for the next window, and glutSetOption's options.

use super::config::Config;
use super::query::{SCREEN_HEIGHT, SCREEN_WIDTH};
use super::state::{Glut, too_large, too_large_message};
use super::window::ContextRequest;
use super::{GlutError, GlutResult, frames, init};
use crate::abi::glut as g;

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

impl Glut {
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
                animation: config.animation.clone(),
                alpha: config.alpha,
                verbose: config.verbose,
            },
            &self.program,
        );
        self.script = script.into();
        self.config = config;
        if !self.at_exit_registered {
            self.at_exit_registered = crate::client::register_at_exit(super::at_exit);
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
}
