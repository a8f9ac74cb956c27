//! Windows: an OSMesa context drawing into a GLUT-owned RGBA buffer, plus
//! the geometry, visibility and callbacks GLUT keeps for it.

use core::ffi::c_int;

use super::api::{Api, ContextHandle};
use super::callbacks::{Int2Fn, Int3Fn, Int4Fn, IntFn, KeyFn, VoidFn};
use crate::abi::glut as g;

// osmesa.h values (GLUT is a client of the OSMesa C API).
const OSMESA_RGBA: c_int = 0x1908;
const OSMESA_FORMAT: c_int = 0x22;
const OSMESA_DEPTH_BITS: c_int = 0x30;
const OSMESA_STENCIL_BITS: c_int = 0x31;
const OSMESA_ACCUM_BITS: c_int = 0x32;
const OSMESA_PROFILE: c_int = 0x33;
const OSMESA_CORE_PROFILE: c_int = 0x34;
const OSMESA_COMPAT_PROFILE: c_int = 0x35;
const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;
/// softgl's private attribute: the context gets its own back buffer.
const SOFTGL_OSMESA_DOUBLE_BUFFER: c_int = 0x5347;
/// softgl's private attribute: the colour buffer has no alpha.
const SOFTGL_OSMESA_NO_ALPHA: c_int = 0x5348;

/// The per-window callbacks (glutDisplayFunc ... glutCloseFunc).
#[derive(Clone, Copy, Default, Debug)]
pub struct WindowCallbacks {
    pub display: Option<VoidFn>,
    pub reshape: Option<Int2Fn>,
    pub keyboard: Option<KeyFn>,
    pub keyboard_up: Option<KeyFn>,
    pub special: Option<Int3Fn>,
    pub special_up: Option<Int3Fn>,
    pub mouse: Option<Int4Fn>,
    pub motion: Option<Int2Fn>,
    pub passive_motion: Option<Int2Fn>,
    pub entry: Option<IntFn>,
    pub visibility: Option<IntFn>,
    pub window_status: Option<IntFn>,
    pub close: Option<VoidFn>,
    pub mouse_wheel: Option<Int4Fn>,
    pub position: Option<Int2Fn>,
}

/// What the program asked of the context (glutInitContext*).
#[derive(Clone, Copy, Debug, Default)]
pub struct ContextRequest {
    pub major: i32,
    pub minor: i32,
    pub profile: i32,
}

/// The rendering surface: a context and the buffer it draws into (the
/// front buffer when the context is natively double-buffered).
pub struct Surface {
    ctx: ContextHandle,
    buffer: Box<[u8]>,
    width: i32,
    height: i32,
    /// softgl gave the context its own back buffer; glutSwapBuffers copies it.
    pub native_double: bool,
    /// The context has no alpha: its pixels always have alpha 255.
    no_alpha: bool,
}

impl Surface {
    /// Creates the context for `mode` (GLUT_DOUBLE, GLUT_DEPTH, ...), trying
    /// the most specific request first.
    pub fn create(api: &Api, mode: u32, width: i32, height: i32, request: ContextRequest) -> Result<Surface, String> {
        if !api.has_osmesa() {
            return Err(
                "no OSMesa implementation found (OSMesaCreateContextAttribs/OSMesaCreateContextExt \
                        and OSMesaMakeCurrent): glutCreateWindow needs softgl's OSMesa, or Mesa's libOSMesa \
                        preloaded"
                    .into(),
            );
        }
        let mode = mode as c_int;
        let depth = if mode & g::GLUT_DEPTH != 0 { 24 } else { 0 };
        let stencil = if mode & g::GLUT_STENCIL != 0 { 8 } else { 0 };
        let accum = if mode & g::GLUT_ACCUM != 0 { 16 } else { 0 };
        let want_double = mode & g::GLUT_DOUBLE != 0;
        // A window without GLUT_ALPHA has no destination alpha (as an X visual
        // without alpha). Only softgl's OSMesa (the one with a native swap)
        // knows the attribute; Mesa's OSMESA_RGBA context keeps its alpha.
        let no_alpha = mode & g::GLUT_ALPHA == 0 && api.has_native_swap();

        let mut found = None;
        if api.has_create_attribs() {
            let profile = if request.profile == g::GLUT_CORE_PROFILE {
                OSMESA_CORE_PROFILE
            } else {
                OSMESA_COMPAT_PROFILE
            };
            // (native double buffer, with the requested version) in order of preference.
            let mut tries = Vec::new();
            let versioned = request.major > 1 || request.profile == g::GLUT_CORE_PROFILE;
            for &double in if want_double && api.has_native_swap() {
                &[true, false][..]
            } else {
                &[false][..]
            } {
                if versioned {
                    tries.push((double, true));
                }
                tries.push((double, false));
            }
            for (double, versioned) in tries {
                let mut attribs = vec![
                    OSMESA_FORMAT,
                    OSMESA_RGBA,
                    OSMESA_DEPTH_BITS,
                    depth,
                    OSMESA_STENCIL_BITS,
                    stencil,
                    OSMESA_ACCUM_BITS,
                    accum,
                    OSMESA_PROFILE,
                    if versioned { profile } else { OSMESA_COMPAT_PROFILE },
                ];
                if versioned && request.major > 0 {
                    attribs.extend([
                        OSMESA_CONTEXT_MAJOR_VERSION,
                        request.major,
                        OSMESA_CONTEXT_MINOR_VERSION,
                        request.minor,
                    ]);
                }
                if double {
                    attribs.extend([SOFTGL_OSMESA_DOUBLE_BUFFER, 1]);
                }
                if no_alpha {
                    attribs.extend([SOFTGL_OSMESA_NO_ALPHA, 1]);
                }
                attribs.push(0);
                if let Some(ctx) = api.create_context_attribs(&attribs) {
                    found = Some((ctx, double));
                    break;
                }
            }
        }
        if found.is_none() {
            found = api
                .create_context_ext(OSMESA_RGBA as u32, depth, stencil, accum)
                .map(|ctx| (ctx, false));
        }
        let Some((ctx, native_double)) = found else {
            return Err(format!(
                "OSMesa could not create a context (RGBA, depth {depth}, stencil {stencil}, accum {accum})"
            ));
        };
        let mut surface = Surface {
            ctx,
            buffer: Box::default(),
            width: 0,
            height: 0,
            native_double,
            no_alpha,
        };
        if !surface.resize(api, width, height) {
            api.destroy_context(ctx);
            return Err(format!("OSMesaMakeCurrent failed for a {width}x{height} window"));
        }
        Ok(surface)
    }

    /// A new buffer of the new size, made current (OSMesa resizes the
    /// context's own buffers on the next MakeCurrent).
    pub fn resize(&mut self, api: &Api, width: i32, height: i32) -> bool {
        let width = width.max(1);
        let height = height.max(1);
        if super::state::too_large(width, height) {
            // Refused before the buffer is allocated.
            return false;
        }
        // Start as the context's own new pixels, so that a first flush of
        // untouched pixels does not count as a changed (new) frame.
        let empty = [0, 0, 0, if self.no_alpha { 255 } else { 0 }];
        let mut buffer = empty.repeat(width as usize * height as usize).into_boxed_slice();
        if !api.make_current(self.ctx, &mut buffer, width, height) {
            return false;
        }
        // The old buffer is dropped only now that the context no longer uses it.
        self.buffer = buffer;
        self.width = width;
        self.height = height;
        true
    }

    pub fn make_current(&mut self, api: &Api) -> bool {
        api.make_current(self.ctx, &mut self.buffer, self.width, self.height)
    }

    /// The buffer OSMesa draws into (bottom row first).
    pub fn pixels(&self) -> &[u8] {
        &self.buffer
    }

    pub fn size(&self) -> (i32, i32) {
        (self.width, self.height)
    }

    pub fn destroy(self, api: &Api) {
        api.destroy_context(self.ctx);
        // `buffer` is dropped after the context that drew into it.
    }
}

/// One GLUT window (top-level or subwindow).
pub struct Window {
    pub id: i32,
    pub parent: Option<i32>,
    pub children: Vec<i32>,
    pub title: String,
    pub icon_title: String,
    /// Position (relative to the parent for subwindows) and size.
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub mode: u32,
    pub surface: Surface,
    pub callbacks: WindowCallbacks,
    /// The initial reshape and display have been done.
    pub mapped: bool,
    /// Shown (not hidden or iconified).
    pub shown: bool,
    pub needs_redisplay: bool,
    /// Changes that take effect when the main loop next processes window work.
    pub pending_size: Option<(i32, i32)>,
    pub pending_position: Option<(i32, i32)>,
    pub pending_shown: Option<bool>,
    pub cursor: i32,
    /// glutSetWindowData, kept as an address.
    pub user_data: usize,
    /// Menus attached to buttons 0..=2.
    pub menus: [Option<i32>; 3],
    pub fullscreen: bool,
    /// Geometry to return to from full screen.
    pub saved_geometry: (i32, i32, i32, i32),
    /// The close callback has been called (destruction in progress).
    pub closing: bool,
    /// [`super::state::pixel_hash`] of the buffer when it last became a frame
    /// (or was cleared by a resize).
    pub last_frame_hash: u64,
}

impl Window {
    pub fn is_double(&self) -> bool {
        self.mode as c_int & g::GLUT_DOUBLE != 0
    }
}
