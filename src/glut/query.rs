//! What the program can ask GLUT: glutGet, glutDeviceGet,
//! glutGetModifiers, glutExtensionSupported, glutReportErrors.

use super::GlutResult;
use super::state::Glut;
use crate::abi::gl;
use crate::abi::glut as g;
use crate::client::api;

/// The screen a headless session pretends to have (as mesaref's Xvfb).
pub const SCREEN_WIDTH: i32 = 1280;

pub const SCREEN_HEIGHT: i32 = 1024;

/// Millimetres of that screen, at 96 dots per inch.
pub const SCREEN_WIDTH_MM: i32 = 339;

pub const SCREEN_HEIGHT_MM: i32 = 271;

/// The freeglut version whose API this is (3.4.0), as glutGet(GLUT_VERSION) encodes it.
pub const FREEGLUT_VERSION: i32 = 30400;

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

impl Glut {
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
}
