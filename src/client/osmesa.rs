//! GLUT's view of the OSMesa C API, and of the GL queries it makes: a
//! table of function pointers, resolved once.

use core::ffi::{c_char, c_int, c_uint, c_void};
use std::ffi::CStr;
use std::sync::OnceLock;

use super::{native, resolve};
use crate::abi::types::{GLboolean, GLenum, GLint, GLsizei, GLubyte};

/// An OSMesa context handle, kept as an address so GLUT state can be shared
/// between threads (the handle is only ever passed back to OSMesa).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContextHandle(usize);

impl ContextHandle {
    fn as_ptr(self) -> *mut c_void {
        self.0 as *mut c_void
    }
}

type CreateContextAttribsFn = unsafe extern "C" fn(*const c_int, *mut c_void) -> *mut c_void;
type CreateContextExtFn = unsafe extern "C" fn(GLenum, GLint, GLint, GLint, *mut c_void) -> *mut c_void;
type DestroyContextFn = unsafe extern "C" fn(*mut c_void);
type MakeCurrentFn = unsafe extern "C" fn(*mut c_void, *mut c_void, GLenum, GLsizei, GLsizei) -> GLboolean;
type MakeCurrentOwnFn = unsafe extern "C" fn(*mut c_void, GLsizei, GLsizei) -> GLboolean;
type VoidFn = unsafe extern "C" fn();
type ViewportFn = unsafe extern "C" fn(GLint, GLint, GLsizei, GLsizei);
type GetStringFn = unsafe extern "C" fn(GLenum) -> *const GLubyte;
type GetErrorFn = unsafe extern "C" fn() -> GLenum;
type GetIntegervFn = unsafe extern "C" fn(GLenum, *mut GLint);
type GetStringiFn = unsafe extern "C" fn(GLenum, c_uint) -> *const GLubyte;

/// The functions GLUT calls, each `None` when no library provides it.
pub struct Api {
    create_context_attribs: Option<CreateContextAttribsFn>,
    create_context_ext: Option<CreateContextExtFn>,
    destroy_context: Option<DestroyContextFn>,
    make_current: Option<MakeCurrentFn>,
    /// softgl's MakeCurrent without a buffer: the window's pixels are the
    /// context's front buffer (see [`Api::with_own_pixels`]).
    softgl_make_current_own: Option<MakeCurrentOwnFn>,
    softgl_swap_buffers: Option<VoidFn>,
    softgl_end_frame: Option<VoidFn>,
    viewport: Option<ViewportFn>,
    finish: Option<VoidFn>,
    flush: Option<VoidFn>,
    get_string: Option<GetStringFn>,
    get_stringi: Option<GetStringiFn>,
    get_error: Option<GetErrorFn>,
    get_integerv: Option<GetIntegervFn>,
}

/// GLUT's own GL calls are not the program's: the misuse report ignores them.
use crate::gl::diagnostics::quietly as quiet;

impl Api {
    fn resolve() -> Api {
        Api {
            create_context_attribs: resolve!("OSMesaCreateContextAttribs", CreateContextAttribsFn),
            create_context_ext: resolve!("OSMesaCreateContextExt", CreateContextExtFn),
            destroy_context: resolve!("OSMesaDestroyContext", DestroyContextFn),
            make_current: resolve!("OSMesaMakeCurrent", MakeCurrentFn),
            // The front buffer's bytes are RGBA on a little-endian machine only.
            softgl_make_current_own: native("softglMakeCurrentOwnBuffer")
                .filter(|_| cfg!(target_endian = "little"))
                .map(|p| {
                    // SAFETY: softglMakeCurrentOwnBuffer is
                    // `GLboolean (OSMesaContext, GLsizei, GLsizei)`.
                    unsafe { std::mem::transmute::<*const c_void, MakeCurrentOwnFn>(p) }
                }),
            softgl_swap_buffers: native("softglSwapBuffers").map(|p| {
                // SAFETY: softglSwapBuffers is `void (void)`.
                unsafe { std::mem::transmute::<*const c_void, VoidFn>(p) }
            }),
            softgl_end_frame: native("softglEndFrame").map(|p| {
                // SAFETY: softglEndFrame is `void (void)`.
                unsafe { std::mem::transmute::<*const c_void, VoidFn>(p) }
            }),
            viewport: resolve!("glViewport", ViewportFn),
            finish: resolve!("glFinish", VoidFn),
            flush: resolve!("glFlush", VoidFn),
            get_string: resolve!("glGetString", GetStringFn),
            get_stringi: resolve!("glGetStringi", GetStringiFn),
            get_error: resolve!("glGetError", GetErrorFn),
            get_integerv: resolve!("glGetIntegerv", GetIntegervFn),
        }
    }

    /// Whether an OSMesa implementation was found at all.
    pub fn has_osmesa(&self) -> bool {
        (self.create_context_attribs.is_some() || self.create_context_ext.is_some()) && self.make_current.is_some()
    }

    pub fn has_create_attribs(&self) -> bool {
        self.create_context_attribs.is_some()
    }

    pub fn has_native_swap(&self) -> bool {
        self.softgl_swap_buffers.is_some()
    }

    /// `OSMesaCreateContextAttribs(attribs, NULL)`; `attribs` must end with 0.
    pub fn create_context_attribs(&self, attribs: &[c_int]) -> Option<ContextHandle> {
        let f = self.create_context_attribs?;
        if attribs.last() != Some(&0) {
            return None;
        }
        // SAFETY: the list is 0-terminated and outlives the call; a null
        // share list is allowed.
        let ctx = unsafe { f(attribs.as_ptr(), std::ptr::null_mut()) };
        (!ctx.is_null()).then_some(ContextHandle(ctx as usize))
    }

    /// `OSMesaCreateContextExt(format, depth, stencil, accum, NULL)`.
    pub fn create_context_ext(&self, format: GLenum, depth: i32, stencil: i32, accum: i32) -> Option<ContextHandle> {
        let f = self.create_context_ext?;
        // SAFETY: plain integer arguments and a null share list.
        let ctx = unsafe { f(format, depth, stencil, accum, std::ptr::null_mut()) };
        (!ctx.is_null()).then_some(ContextHandle(ctx as usize))
    }

    pub fn destroy_context(&self, ctx: ContextHandle) {
        if let Some(f) = self.destroy_context {
            // SAFETY: `ctx` came from OSMesaCreateContext* and is destroyed once.
            unsafe { f(ctx.as_ptr()) }
        }
    }

    /// `OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, w, h)`: binds the
    /// RGBA buffer. The caller keeps `buffer` alive (and unmoved) for as long
    /// as the context may draw into it.
    pub fn make_current(&self, ctx: ContextHandle, buffer: &mut [u8], width: i32, height: i32) -> bool {
        let Some(f) = self.make_current else {
            return false;
        };
        if width <= 0 || height <= 0 || buffer.len() < width as usize * height as usize * 4 {
            return false;
        }
        // SAFETY: the buffer holds width*height RGBA ubyte pixels, as the
        // GL_UNSIGNED_BYTE type and OSMESA_RGBA format need.
        let ok = unsafe {
            f(
                ctx.as_ptr(),
                buffer.as_mut_ptr() as *mut c_void,
                crate::abi::gl::GL_UNSIGNED_BYTE,
                width,
                height,
            )
        };
        ok != 0
    }

    /// Whether contexts keep the window's pixels themselves (softgl's
    /// OSMesa): [`Self::make_current_own`] and [`Self::with_own_pixels`].
    pub fn has_own_buffer(&self) -> bool {
        self.softgl_make_current_own.is_some()
    }

    /// `softglMakeCurrentOwnBuffer(ctx, w, h)`: current on a drawable of
    /// that size whose pixels stay in the context.
    pub fn make_current_own(&self, ctx: ContextHandle, width: i32, height: i32) -> bool {
        let Some(f) = self.softgl_make_current_own else {
            return false;
        };
        // SAFETY: a context handle from OSMesaCreateContext* and two sizes;
        // no memory of the caller's is handed over.
        unsafe { f(ctx.as_ptr(), width, height) != 0 }
    }

    /// Runs `f` on the pixels of `ctx` made current with
    /// [`Self::make_current_own`] (RGBA, bottom row first), in place; `None`
    /// unless `ctx` is softgl's and current.
    pub fn with_own_pixels<R>(&self, ctx: ContextHandle, f: impl FnOnce(&[u8]) -> R) -> Option<R> {
        if !self.has_own_buffer() {
            return None;
        }
        // The handle is one of softgl's own contexts: `native` found this
        // library's OSMesa. It is checked against the current one there.
        quiet(|| crate::ffi::osmesa::with_front_pixels(ctx.as_ptr().cast(), |pixels, _, _| f(pixels)))
    }

    /// Unbinds the current context (`OSMesaMakeCurrent(NULL, NULL, 0, 0, 0)`).
    pub fn release_current(&self) {
        if let Some(f) = self.make_current {
            // SAFETY: Mesa and softgl accept a null context to release the
            // current one; no buffer is read.
            unsafe {
                f(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            }
        }
    }

    /// Tells softgl's GL that a frame has ended (its misuse report checks
    /// per frame); absent under Mesa.
    pub fn end_frame(&self) {
        if let Some(f) = self.softgl_end_frame {
            // SAFETY: takes no arguments; acts on the current context.
            quiet(|| unsafe { f() })
        }
    }

    /// softgl's back-to-front copy for its double-buffered contexts.
    pub fn softgl_swap_buffers(&self) {
        if let Some(f) = self.softgl_swap_buffers {
            // SAFETY: takes no arguments; acts on the current context.
            quiet(|| unsafe { f() })
        }
    }

    pub fn viewport(&self, x: i32, y: i32, w: i32, h: i32) {
        if let Some(f) = self.viewport {
            // SAFETY: plain integer arguments.
            quiet(|| unsafe { f(x, y, w, h) })
        }
    }

    /// glFinish on GLUT's own behalf.
    pub fn finish(&self) {
        if let Some(f) = self.finish {
            // SAFETY: no arguments.
            quiet(|| unsafe { f() });
        }
    }

    /// glFlush on GLUT's own behalf.
    pub fn flush(&self) {
        if let Some(f) = self.flush {
            // SAFETY: no arguments.
            quiet(|| unsafe { f() });
        }
    }

    /// `glGetError()`, or GL_NO_ERROR when there is no GL.
    pub fn get_error(&self) -> GLenum {
        match self.get_error {
            // SAFETY: no arguments.
            Some(f) => quiet(|| unsafe { f() }),
            None => 0,
        }
    }

    /// `glGetIntegerv` for a single-valued state, `None` when there is no GL.
    pub fn get_integer(&self, pname: GLenum) -> Option<i32> {
        let f = self.get_integerv?;
        // Room for the largest GL state a single query writes (a matrix).
        let mut values = [0 as GLint; 16];
        // SAFETY: 16 integers cover every glGet result.
        quiet(|| unsafe { f(pname, values.as_mut_ptr()) });
        Some(values[0])
    }

    /// `glGetString(name)` as Rust text.
    pub fn get_string(&self, name: GLenum) -> Option<String> {
        let f = self.get_string?;
        // SAFETY: glGetString returns null or a static NUL-terminated string.
        let p = quiet(|| unsafe { f(name) });
        if p.is_null() {
            return None;
        }
        // SAFETY: non-null and NUL-terminated, as above.
        Some(
            unsafe { CStr::from_ptr(p as *const c_char) }
                .to_string_lossy()
                .into_owned(),
        )
    }

    /// The extension names of the current context (GL_EXTENSIONS, or
    /// glGetStringi for contexts that have no such string).
    pub fn extensions(&self) -> Vec<String> {
        if let Some(all) = self.get_string(crate::abi::gl::GL_EXTENSIONS) {
            return all.split_ascii_whitespace().map(str::to_owned).collect();
        }
        const GL_NUM_EXTENSIONS: GLenum = 0x821D;
        let (Some(f), Some(n)) = (self.get_stringi, self.get_integer(GL_NUM_EXTENSIONS)) else {
            return Vec::new();
        };
        (0..n.max(0) as c_uint)
            .filter_map(|i| {
                // SAFETY: i < GL_NUM_EXTENSIONS; the result is null or static.
                let p = quiet(|| unsafe { f(crate::abi::gl::GL_EXTENSIONS, i) });
                // SAFETY: non-null results are NUL-terminated.
                (!p.is_null()).then(|| {
                    unsafe { CStr::from_ptr(p as *const c_char) }
                        .to_string_lossy()
                        .into_owned()
                })
            })
            .collect()
    }
}

/// The table, resolved on first use (after the loader has mapped every
/// library, preloaded ones included).
pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(Api::resolve)
}
