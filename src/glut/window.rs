//! Windows: an OSMesa context drawing into a GLUT-owned RGBA buffer, plus
//! the geometry, visibility and callbacks GLUT keeps for it, and GLUT's
//! window entry points (create, destroy, select, title, reshape...).

use core::ffi::c_int;

use super::query::{SCREEN_HEIGHT, SCREEN_WIDTH};
use super::state::{Glut, no_window, too_large, too_large_message};
use super::{GlutError, GlutResult};
use crate::abi::glut as g;
use crate::client::callbacks::{Int2Cb, Int3Cb, Int4Cb, IntCb, KeyCb, VoidCb};
use crate::client::{Api, ContextHandle, api};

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
    pub display: Option<VoidCb>,
    pub reshape: Option<Int2Cb>,
    pub keyboard: Option<KeyCb>,
    pub keyboard_up: Option<KeyCb>,
    pub special: Option<Int3Cb>,
    pub special_up: Option<Int3Cb>,
    pub mouse: Option<Int4Cb>,
    pub motion: Option<Int2Cb>,
    pub passive_motion: Option<Int2Cb>,
    pub entry: Option<IntCb>,
    pub visibility: Option<IntCb>,
    pub window_status: Option<IntCb>,
    pub close: Option<VoidCb>,
    pub mouse_wheel: Option<Int4Cb>,
    pub position: Option<Int2Cb>,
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
    /// The buffer OSMesa draws into; empty when the context keeps the
    /// pixels itself (`own_buffer`).
    buffer: Box<[u8]>,
    /// softgl's OSMesa: the window's pixels are the context's front buffer,
    /// read in place, so no buffer of the window's own is filled and no
    /// flush copies the frame into one.
    own_buffer: bool,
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
            own_buffer: api.has_own_buffer(),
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
        if self.own_buffer {
            if !api.make_current_own(self.ctx, width, height) {
                return false;
            }
            self.width = width;
            self.height = height;
            return true;
        }
        // Start as the context's own new pixels, so that a first flush of
        // untouched pixels does not count as a changed (new) frame. Zeros
        // are a zeroed allocation, whose pages the system maps only when
        // they are first written.
        let pixels = width as usize * height as usize;
        let empty = self.empty_pixel();
        let mut buffer = if empty == [0; 4] {
            vec![0; pixels * 4].into_boxed_slice()
        } else {
            empty.repeat(pixels).into_boxed_slice()
        };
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
        if self.own_buffer {
            return api.make_current_own(self.ctx, self.width, self.height);
        }
        api.make_current(self.ctx, &mut self.buffer, self.width, self.height)
    }

    /// What every pixel of a new buffer holds.
    fn empty_pixel(&self) -> [u8; 4] {
        [0, 0, 0, if self.no_alpha { 255 } else { 0 }]
    }

    /// [`super::present::pixel_hash`] of the buffer as [`Self::resize`] left it, computed
    /// without reading it.
    pub fn new_buffer_hash(&self) -> u64 {
        super::present::filled_hash(self.width as usize * self.height as usize, self.empty_pixel())
    }

    /// Runs `f` on the window's pixels (RGBA, bottom row first): those the
    /// last flush presented, or with `own_buffer` everything drawn so far;
    /// `None` when they cannot be read now (a context of its own that is not
    /// current, or a GL call under way). GLUT reads them after its own
    /// glFinish, where the two are the same.
    pub fn with_pixels<R>(&self, api: &Api, f: impl FnOnce(&[u8]) -> R) -> Option<R> {
        if self.own_buffer {
            return api.with_own_pixels(self.ctx, f);
        }
        Some(f(&self.buffer))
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
    /// [`super::present::pixel_hash`] of the buffer when it last became a frame
    /// (or was cleared by a resize).
    pub last_frame_hash: u64,
}

impl Window {
    pub fn is_double(&self) -> bool {
        self.mode as c_int & g::GLUT_DOUBLE != 0
    }
}

// ---- GLUT's window operations -----------------------------------------------

/// Arguments of glutFullScreen / glutLeaveFullScreen / glutFullScreenToggle.
#[derive(Clone, Copy, Debug)]
pub enum FullScreen {
    Enter,
    Leave,
    Toggle,
}

impl Glut {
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
        let last_frame_hash = surface.new_buffer_hash();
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

    pub fn set_window_data(&mut self, data: usize) -> GlutResult<()> {
        self.window_mut("glutSetWindowData")?.user_data = data;
        Ok(())
    }

    pub fn window_data(&mut self) -> GlutResult<usize> {
        Ok(self.window_mut("glutGetWindowData")?.user_data)
    }
}
