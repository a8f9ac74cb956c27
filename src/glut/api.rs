//! GLUT's view of the GL and OSMesa C APIs: a table of function pointers.
//!
//! GLUT is a client of the C API like any program. Every function is looked
//! up by name with `dlsym(RTLD_DEFAULT, name)`, so the first library in the
//! global symbol scope wins (Mesa's OSMesa when it is preloaded, softgl's own
//! exports otherwise), and then with [`crate::ffi::procs::lookup`] (softgl's
//! own functions when dlsym cannot see them, as inside a Rust test binary).
//!
//! This module and [`super::callbacks`] are the only places in the GLUT that
//! call through raw function pointers.

use core::ffi::{c_char, c_int, c_uint, c_void};
use std::ffi::CStr;
use std::sync::OnceLock;

use crate::abi::types::{GLbitfield, GLboolean, GLenum, GLfloat, GLint, GLsizei, GLubyte};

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

/// The address of the C function `name` in the global scope, or softgl's own.
pub fn symbol(name: &str) -> Option<*const c_void> {
    let cname = std::ffi::CString::new(name).ok()?;
    // SAFETY: dlsym with RTLD_DEFAULT only reads the NUL-terminated name.
    let p = unsafe { libc::dlsym(libc::RTLD_DEFAULT, cname.as_ptr()) };
    if !p.is_null() {
        return Some(p as *const c_void);
    }
    crate::ffi::procs::lookup(name).filter(|p| !p.is_null())
}

/// The base address of the loaded object that defines `p`.
fn object_of(p: *const c_void) -> Option<usize> {
    let mut info: libc::Dl_info = unsafe {
        // SAFETY: Dl_info is plain data; zeroed is a valid value.
        std::mem::zeroed()
    };
    // SAFETY: dladdr only reads the loader's tables and fills `info`.
    let found = unsafe { libc::dladdr(p, &mut info) };
    (found != 0).then_some(info.dli_fbase as usize)
}

/// `softglSwapBuffers`, but only if it belongs to the same library as the
/// OSMesa implementation in use (under a Mesa reference run, softgl's own
/// library is loaded too, yet its swap does not apply to Mesa's contexts).
fn native_swap() -> Option<*const c_void> {
    native("softglSwapBuffers")
}

/// softgl's own function `name`, when softgl's OSMesa is the one in use.
fn native(name: &str) -> Option<*const c_void> {
    let swap = symbol(name)?;
    let osmesa = symbol("OSMesaCreateContextAttribs").or_else(|| symbol("OSMesaCreateContextExt"))?;
    match (object_of(swap), object_of(osmesa)) {
        (Some(a), Some(b)) if a == b => Some(swap),
        // Outside a loaded object (a Rust test binary): both are softgl's.
        (None, None) => Some(swap),
        _ => None,
    }
}

/// GLUT's own GL calls are not the program's: the misuse report ignores them.
use crate::gl::diagnostics::quietly as quiet;

macro_rules! resolve {
    ($name:literal, $ty:ty) => {
        symbol($name).map(|p| {
            // SAFETY: `$name` is a standard GL/OSMesa (or softgl) entry point
            // whose C signature is exactly `$ty`; a data pointer from dlsym
            // is a valid function address on the platforms softgl supports.
            unsafe { std::mem::transmute::<*const c_void, $ty>(p) }
        })
    };
}

impl Api {
    fn resolve() -> Api {
        Api {
            create_context_attribs: resolve!("OSMesaCreateContextAttribs", CreateContextAttribsFn),
            create_context_ext: resolve!("OSMesaCreateContextExt", CreateContextExtFn),
            destroy_context: resolve!("OSMesaDestroyContext", DestroyContextFn),
            make_current: resolve!("OSMesaMakeCurrent", MakeCurrentFn),
            softgl_swap_buffers: native_swap().map(|p| {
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

    /// glFinish on GLUT's own behalf: softgl's GL reports every flush to
    /// GLUT (a single-buffered program drawing outside its display callback
    /// ends a frame by flushing), so GLUT's own is taken back out.
    pub fn finish(&self) {
        if let Some(f) = self.finish {
            let program_flushed = super::frames::take_flush();
            // SAFETY: no arguments.
            quiet(|| unsafe { f() });
            super::frames::take_flush();
            if program_flushed {
                super::frames::note_flush();
            }
        }
    }

    /// glFlush on GLUT's own behalf (see [`Api::finish`]).
    pub fn flush(&self) {
        if let Some(f) = self.flush {
            let program_flushed = super::frames::take_flush();
            // SAFETY: no arguments.
            quiet(|| unsafe { f() });
            super::frames::take_flush();
            if program_flushed {
                super::frames::note_flush();
            }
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

/// Registers `f` to run when the process exits (after the program's own
/// later-registered handlers, as atexit orders them).
pub fn register_at_exit(f: extern "C" fn()) -> bool {
    // SAFETY: `f` is a plain function of this library that takes nothing and
    // stays mapped until the process ends (libGL is not unloaded).
    unsafe { libc::atexit(f) == 0 }
}

// ---- drawing: the immediate-mode calls of GLU and GLUT geometry -------------

type BeginFn = unsafe extern "C" fn(GLenum);
type Float2Fn = unsafe extern "C" fn(GLfloat, GLfloat);
type Float3Fn = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat);
type Float4Fn = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat, GLfloat);
type GetFloatvFn = unsafe extern "C" fn(GLenum, *mut GLfloat);
type PixelStoreiFn = unsafe extern "C" fn(GLenum, GLint);
type BitmapFn = unsafe extern "C" fn(GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, *const GLubyte);
type BitfieldFn = unsafe extern "C" fn(GLbitfield);

/// The GL functions GLU quadrics and GLUT shapes and fonts draw with, looked
/// up like [`Api`]'s (so that over Mesa they are Mesa's).
pub struct Gl {
    begin: Option<BeginFn>,
    end: Option<VoidFn>,
    normal3f: Option<Float3Fn>,
    tex_coord2f: Option<Float2Fn>,
    tex_coord4f: Option<Float4Fn>,
    vertex2f: Option<Float2Fn>,
    vertex3f: Option<Float3Fn>,
    color4f: Option<Float4Fn>,
    translatef: Option<Float3Fn>,
    get_floatv: Option<GetFloatvFn>,
    pixel_storei: Option<PixelStoreiFn>,
    push_client_attrib: Option<BitfieldFn>,
    pop_client_attrib: Option<VoidFn>,
    bitmap: Option<BitmapFn>,
}

impl Gl {
    fn resolve() -> Gl {
        Gl {
            begin: resolve!("glBegin", BeginFn),
            end: resolve!("glEnd", VoidFn),
            normal3f: resolve!("glNormal3f", Float3Fn),
            tex_coord2f: resolve!("glTexCoord2f", Float2Fn),
            tex_coord4f: resolve!("glTexCoord4f", Float4Fn),
            vertex2f: resolve!("glVertex2f", Float2Fn),
            vertex3f: resolve!("glVertex3f", Float3Fn),
            color4f: resolve!("glColor4f", Float4Fn),
            translatef: resolve!("glTranslatef", Float3Fn),
            get_floatv: resolve!("glGetFloatv", GetFloatvFn),
            pixel_storei: resolve!("glPixelStorei", PixelStoreiFn),
            push_client_attrib: resolve!("glPushClientAttrib", BitfieldFn),
            pop_client_attrib: resolve!("glPopClientAttrib", VoidFn),
            bitmap: resolve!("glBitmap", BitmapFn),
        }
    }

    pub fn translate(&self, x: f32, y: f32, z: f32) {
        if let Some(f) = self.translatef {
            // SAFETY: plain float arguments.
            unsafe { f(x, y, z) }
        }
    }

    pub fn color(&self, c: [f32; 4]) {
        if let Some(f) = self.color4f {
            // SAFETY: plain float arguments.
            unsafe { f(c[0], c[1], c[2], c[3]) }
        }
    }

    /// `glGetFloatv` of a state with up to four values.
    pub fn get_float4(&self, pname: GLenum) -> Option<[f32; 4]> {
        let f = self.get_floatv?;
        // Room for the largest state a query writes (a matrix).
        let mut v = [0.0f32; 16];
        // SAFETY: 16 floats cover every glGet result.
        unsafe { f(pname, v.as_mut_ptr()) };
        Some([v[0], v[1], v[2], v[3]])
    }

    /// Sets the current normal and texture coordinates (restoring them).
    pub fn set_normal_and_tex(&self, n: [f32; 4], t: [f32; 4]) {
        if let Some(f) = self.normal3f {
            // SAFETY: plain float arguments.
            unsafe { f(n[0], n[1], n[2]) }
        }
        if let Some(f) = self.tex_coord4f {
            // SAFETY: plain float arguments.
            unsafe { f(t[0], t[1], t[2], t[3]) }
        }
    }

    pub fn pixel_store(&self, pname: GLenum, value: i32) {
        if let Some(f) = self.pixel_storei {
            // SAFETY: plain integer arguments.
            unsafe { f(pname, value) }
        }
    }

    /// `glPushClientAttrib`.
    pub fn push_client_attrib(&self, mask: GLbitfield) {
        if let Some(f) = self.push_client_attrib {
            // SAFETY: plain bitfield argument.
            unsafe { f(mask) }
        }
    }

    /// `glPopClientAttrib`.
    pub fn pop_client_attrib(&self) {
        if let Some(f) = self.pop_client_attrib {
            // SAFETY: no arguments.
            unsafe { f() }
        }
    }

    /// `glBitmap` of `width` × `height` bits, rows of ⌈width/8⌉ bytes with
    /// no padding (the caller has set `GL_UNPACK_ALIGNMENT` to 1 and the
    /// other unpack modes to their defaults). Nothing is drawn when `bits`
    /// is shorter than that.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(&self, width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bits: &[u8]) {
        let (w, h) = (width.max(0) as usize, height.max(0) as usize);
        let (w, h, ptr) = if bits.len() >= w.div_ceil(8) * h {
            (width, height, bits.as_ptr())
        } else {
            (0, 0, std::ptr::null())
        };
        if let Some(f) = self.bitmap {
            // SAFETY: `ptr` is null with an empty bitmap, or points to
            // h rows of ⌈w/8⌉ bytes, which is what the GL reads under the
            // unpack modes the caller set.
            unsafe { f(w, h, xorig, yorig, xmove, ymove, ptr) }
        }
    }
}

/// The drawing table, resolved on first use.
pub fn gl() -> &'static Gl {
    static GL: OnceLock<Gl> = OnceLock::new();
    GL.get_or_init(Gl::resolve)
}

/// Where GLU and GLUT geometry goes: the GL's immediate mode, or (in
/// tests) a recorder.
pub trait Immediate {
    fn begin(&mut self, mode: GLenum);
    fn end(&mut self);
    fn normal(&mut self, x: f32, y: f32, z: f32);
    fn tex_coord(&mut self, s: f32, t: f32);
    fn vertex(&mut self, x: f32, y: f32, z: f32);
    /// `glVertex2f` (stroke fonts send two coordinates).
    fn vertex2(&mut self, x: f32, y: f32);
}

/// [`Immediate`] calls into the GL through [`gl`].
pub struct GlSink;

impl Immediate for GlSink {
    fn begin(&mut self, mode: GLenum) {
        if let Some(f) = gl().begin {
            // SAFETY: plain enum argument.
            unsafe { f(mode) }
        }
    }
    fn end(&mut self) {
        if let Some(f) = gl().end {
            // SAFETY: no arguments.
            unsafe { f() }
        }
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        if let Some(f) = gl().normal3f {
            // SAFETY: plain float arguments.
            unsafe { f(x, y, z) }
        }
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        if let Some(f) = gl().tex_coord2f {
            // SAFETY: plain float arguments.
            unsafe { f(s, t) }
        }
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        if let Some(f) = gl().vertex3f {
            // SAFETY: plain float arguments.
            unsafe { f(x, y, z) }
        }
    }
    fn vertex2(&mut self, x: f32, y: f32) {
        if let Some(f) = gl().vertex2f {
            // SAFETY: plain float arguments.
            unsafe { f(x, y) }
        }
    }
}
