//! The OSMesa API: contexts that render into a caller's buffer.
//!
//! softgl renders into its own framebuffer and copies the front buffer into
//! the caller's memory at the points where Mesa's gallium OSMesa does
//! (glFlush, glFinish, a buffer swap, switching contexts), converting to the
//! requested format and row order.

use core::ffi::{c_char, c_int, c_void};
use std::ffi::CStr;
use std::ptr;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::boundary::{self, HandleError, array, contained, with_current, write_array};
use super::procs;
use crate::abi::gl::*;
use crate::abi::osmesa::*;
use crate::abi::types::*;
use crate::framebuffer::{BufferConfig, MAX_DIMENSION};
use crate::gl::Context;

/// The caller's colour buffer.
#[derive(Clone, Copy, Debug)]
struct Binding {
    /// The buffer's address (kept as an integer so contexts are `Send`); 0
    /// when the context was made current without one
    /// ([`softglMakeCurrentOwnBuffer`]): its front buffer is the picture.
    addr: usize,
    ty: GLenum,
    width: usize,
    height: usize,
}

/// What an `OSMesaContext` handle points to (opaque to C).
#[allow(non_camel_case_types)]
pub struct osmesa_context {
    pub gl: Context,
    format: GLenum,
    binding: Option<Binding>,
    /// `OSMESA_ROW_LENGTH` in pixels (0: the buffer width).
    row_length: usize,
    /// The depth buffer as 32-bit integers, for OSMesaGetDepthBuffer.
    depth_export: Vec<u32>,
    y_up: bool,
}

/// The C handle type.
pub type OSMesaContext = *mut osmesa_context;
/// `typedef void (*OSMESAproc)();`
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

fn bytes_per_pixel(format: GLenum, ty: GLenum) -> Option<usize> {
    match (format, ty) {
        (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB, GL_UNSIGNED_BYTE) => Some(4),
        (OSMESA_RGB | OSMESA_BGR, GL_UNSIGNED_BYTE) => Some(3),
        (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB, GL_FLOAT) => Some(16),
        (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5) => Some(2),
        _ => None,
    }
}

/// Pixels a thread copies at least when [`osmesa_context::present`] splits
/// the copy: below about this many a thread costs more than it saves.
const PRESENT_PIXELS_PER_THREAD: usize = 1 << 17;

/// Where and how the caller's buffer receives the picture.
#[derive(Clone, Copy, Debug)]
struct Dest {
    addr: usize,
    format: GLenum,
    ty: GLenum,
    bpp: usize,
    /// Bytes from one row of the buffer to the next.
    stride: usize,
    /// The buffer's rows.
    height: usize,
    y_up: bool,
}

impl osmesa_context {
    /// Copies the front buffer into the caller's buffer. When the flush
    /// shades bands, each band's rows are copied by the thread that shaded
    /// it as soon as it is done (they are still in cache); otherwise a
    /// large picture is copied by up to as many threads as flushes use (the
    /// pool's), in runs of whole rows. Every byte written is the one a
    /// single copy after the flush writes.
    pub fn present(&mut self) {
        let Some((dest, w, h)) = self.destination() else {
            self.gl.flush_batch();
            return;
        };
        let fb_width = self.gl.framebuffer().width;
        let band = |first: usize, front: &[u32]| {
            let last = (first + front.len() / fb_width.max(1)).min(h);
            copy_rows(dest, front, first, fb_width, w, first..last);
        };
        if self.gl.flush_batch_presenting(&band) {
            return;
        }
        let (front, fb_width) = (&self.gl.framebuffer().front[..], fb_width);
        let parts = crate::pipeline::raster::scene::configured_threads()
            .min((w * h) / PRESENT_PIXELS_PER_THREAD)
            .clamp(1, h.max(1));
        if parts <= 1 {
            copy_rows(dest, front, 0, fb_width, w, 0..h);
            return;
        }
        // Runs of whole rows, taken in turn by the threads that take part.
        let per = h.div_ceil(parts);
        let taken = AtomicUsize::new(0);
        let copy = || {
            loop {
                let first = taken.fetch_add(1, Ordering::Relaxed) * per;
                if first >= h {
                    return;
                }
                copy_rows(dest, front, 0, fb_width, w, first..(first + per).min(h));
            }
        };
        crate::pipeline::raster::pool::run(parts - 1, &copy);
    }

    /// Where the picture goes, and its width and height there: `None`
    /// without a caller's buffer (or with a format and type it refused).
    fn destination(&self) -> Option<(Dest, usize, usize)> {
        let b = self.binding.filter(|b| b.addr != 0)?;
        let bpp = bytes_per_pixel(self.format, b.ty)?;
        let fb = self.gl.framebuffer();
        let (w, h) = (b.width.min(fb.width), b.height.min(fb.height));
        let dest = Dest {
            addr: b.addr,
            format: self.format,
            ty: b.ty,
            bpp,
            stride: self.row_length.max(b.width) * bpp,
            height: b.height,
            y_up: self.y_up,
        };
        Some((dest, w, h))
    }
}

/// Copies rows `rows` of the front buffer (`fb_width` wide, bottom row
/// first), their first `w` pixels, into the caller's buffer, converted to
/// its format and type; `front` holds the rows from row `first_row` on.
fn copy_rows(dest: Dest, front: &[u32], first_row: usize, fb_width: usize, w: usize, rows: std::ops::Range<usize>) {
    // RGBA bytes are the buffer's own layout (a colour's little-endian
    // bytes are R, G, B, A): rows are copied as they are.
    let same_layout = dest.format == OSMESA_RGBA && dest.ty == GL_UNSIGNED_BYTE && cfg!(target_endian = "little");
    let mut row = if same_layout {
        Vec::new()
    } else {
        vec![0u8; w * dest.bpp]
    };
    for y in rows {
        let at = (y - first_row) * fb_width;
        let src = &front[at..at + w];
        let dest_row = if dest.y_up { y } else { dest.height - 1 - y };
        let bytes: &[u8] = if same_layout {
            bytemuck::cast_slice(src)
        } else {
            convert_row(src, dest.format, dest.bpp, dest.ty, &mut row);
            &row
        };
        // SAFETY: OSMesaMakeCurrent's contract: the buffer holds `height`
        // rows of `stride` bytes (row length ≥ width); dest_row < height
        // (y < the framebuffer's height ≤ the buffer's) and the row written
        // is w·bpp ≤ stride bytes. Threads copying at once write disjoint
        // rows (runs of rows, or bands), and nothing else writes the buffer
        // meanwhile (the call that presents holds the context until they
        // are done: the flush returns after its bands).
        unsafe {
            ptr::copy_nonoverlapping(
                bytes.as_ptr(),
                (dest.addr as *mut u8).add(dest_row * dest.stride),
                bytes.len(),
            );
        }
    }
}

/// One row of colours in the caller's format and type.
fn convert_row(src: &[u32], format: GLenum, bpp: usize, ty: GLenum, row: &mut [u8]) {
    for (x, &px) in src.iter().enumerate() {
        let [r, g, bl, a] = px.to_le_bytes();
        let out = &mut row[x * bpp..(x + 1) * bpp];
        match (format, ty) {
            (OSMESA_RGBA, GL_UNSIGNED_BYTE) => out.copy_from_slice(&[r, g, bl, a]),
            (OSMESA_BGRA, GL_UNSIGNED_BYTE) => out.copy_from_slice(&[bl, g, r, a]),
            (OSMESA_ARGB, GL_UNSIGNED_BYTE) => out.copy_from_slice(&[a, r, g, bl]),
            (OSMESA_RGB, _) => out.copy_from_slice(&[r, g, bl]),
            (OSMESA_BGR, _) => out.copy_from_slice(&[bl, g, r]),
            (OSMESA_RGB_565, _) => {
                let v = (u16::from(r) >> 3) << 11 | (u16::from(g) >> 2) << 5 | u16::from(bl) >> 3;
                out.copy_from_slice(&v.to_ne_bytes());
            }
            (format, _) => {
                let c = [r, g, bl, a].map(|c| f32::from(c) / 255.0);
                let ordered = match format {
                    OSMESA_BGRA => [c[2], c[1], c[0], c[3]],
                    OSMESA_ARGB => [c[3], c[0], c[1], c[2]],
                    _ => c,
                };
                for (k, v) in ordered.iter().enumerate() {
                    out[k * 4..k * 4 + 4].copy_from_slice(&v.to_ne_bytes());
                }
            }
        }
    }
}

/// What `OSMesaCreateContext*` asked for besides the format (any positive
/// bit count gets softgl's one size of that buffer).
#[derive(Clone, Copy)]
struct Request {
    depth_bits: c_int,
    stencil_bits: c_int,
    accum_bits: c_int,
    double_buffered: bool,
    no_alpha: bool,
}

impl Request {
    fn new(depth_bits: c_int, stencil_bits: c_int, accum_bits: c_int) -> Self {
        Request {
            depth_bits,
            stencil_bits,
            accum_bits,
            double_buffered: false,
            no_alpha: false,
        }
    }
}

fn create(format: GLenum, r: Request) -> OSMesaContext {
    if !matches!(
        format,
        OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB | OSMESA_BGR | OSMESA_RGB_565
    ) {
        return ptr::null_mut();
    }
    let config = BufferConfig {
        alpha: !r.no_alpha,
        double_buffered: r.double_buffered,
        depth: r.depth_bits > 0,
        stencil: r.stencil_bits > 0,
        accum: r.accum_bits > 0,
    };
    crate::ffi::cpu::install();
    crate::ffi::pool::enter();
    let ctx = Box::new(osmesa_context {
        gl: Context::new(config),
        format,
        binding: None,
        row_length: 0,
        depth_export: Vec::new(),
        y_up: true,
    });
    let p = Box::into_raw(ctx);
    boundary::register(p);
    if boundary::report_on() {
        crate::gl::diagnostics::context_created();
    }
    p
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    let _ = sharelist;
    contained("OSMesaCreateContext", ptr::null_mut(), || {
        // No accumulation buffer, as Mesa's OSMesaCreateContext.
        create(format, Request::new(16, 8, 0))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depthBits: GLint,
    stencilBits: GLint,
    accumBits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let _ = sharelist;
    contained("OSMesaCreateContextExt", ptr::null_mut(), || {
        create(format, Request::new(depthBits, stencilBits, accumBits))
    })
}

/// # Safety
/// `attribList` must be null or point to a list of pairs ended by 0.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribList: *const c_int,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let _ = sharelist;
    contained("OSMesaCreateContextAttribs", ptr::null_mut(), || {
        // Mesa's defaults: RGBA, no depth, stencil or accumulation buffer.
        let (mut format, mut request) = (OSMESA_RGBA, Request::new(0, 0, 0));
        let mut p = attribList;
        // Attribute lists are short; a bounded walk cannot run away.
        for _ in 0..64 {
            // SAFETY: the list is (name, value) pairs ending with a single 0
            // name, as the OSMesa API requires (so the value is read only
            // after a non-zero name); a null list means no attributes.
            let [name] = if p.is_null() {
                [0]
            } else {
                unsafe { array::<c_int, 1>(p) }.unwrap_or([0])
            };
            if name == 0 {
                return create(format, request);
            }
            // SAFETY: a non-zero name is followed by its value.
            let [value] = unsafe { array::<c_int, 1>(p.add(1)) }.unwrap_or([0]);
            match name {
                OSMESA_FORMAT => format = value as GLenum,
                OSMESA_DEPTH_BITS => request.depth_bits = value,
                OSMESA_STENCIL_BITS => request.stencil_bits = value,
                OSMESA_ACCUM_BITS => request.accum_bits = value,
                OSMESA_CONTEXT_MAJOR_VERSION | OSMESA_CONTEXT_MINOR_VERSION => {}
                OSMESA_PROFILE if value == OSMESA_COMPAT_PROFILE => {}
                SOFTGL_OSMESA_DOUBLE_BUFFER => request.double_buffered = value != 0,
                SOFTGL_OSMESA_NO_ALPHA => request.no_alpha = value != 0,
                _ => return ptr::null_mut(),
            }
            // SAFETY: the list continues until its 0 name.
            p = unsafe { p.add(2) };
        }
        ptr::null_mut()
    })
}

// Safe for any handle: only one found in the registry is freed.
#[expect(
    clippy::not_unsafe_ptr_arg_deref,
    reason = "the handle is checked against the registry first"
)]
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    contained("OSMesaDestroyContext", (), || {
        match boundary::unregister(ctx) {
            Ok(()) => {
                // SAFETY: registered handles come from Box::into_raw in `create`,
                // and unregistering guarantees this is the only release.
                drop(unsafe { Box::from_raw(ctx) });
                crate::ffi::pool::leave();
            }
            Err(HandleError::CurrentElsewhere) => {
                eprintln!("softgl: OSMesaDestroyContext: the context is current in another thread; not destroyed");
            }
            Err(HandleError::Unknown) => {}
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    contained("OSMesaMakeCurrent", GL_FALSE, || {
        make_current(ctx, Some(buffer as usize), type_, width, height)
    })
}

/// softgl only: makes `ctx` current on a `width`×`height` drawable without
/// a caller's buffer: its front buffer is the picture, which softgl's GLUT
/// reads in place ([`with_front_pixels`]) instead of having every flush
/// copy it into a buffer of its own.
#[unsafe(no_mangle)]
pub extern "C" fn softglMakeCurrentOwnBuffer(ctx: OSMesaContext, width: GLsizei, height: GLsizei) -> GLboolean {
    contained("softglMakeCurrentOwnBuffer", GL_FALSE, || {
        if ctx.is_null() {
            return GL_FALSE;
        }
        make_current(ctx, None, GL_UNSIGNED_BYTE, width, height)
    })
}

/// OSMesaMakeCurrent with the buffer's address (`None`: no buffer, the
/// front buffer is the picture); `ctx` null releases the current context.
fn make_current(
    ctx: OSMesaContext,
    buffer: Option<usize>,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    // Leaving the old context: bring its caller's buffer up to date.
    with_current("OSMesaMakeCurrent", (), |old| old.present());
    if ctx.is_null() {
        let _ = boundary::set_current(ptr::null_mut());
        return GL_TRUE;
    }
    if !boundary::is_registered(ctx) || buffer == Some(0) {
        return GL_FALSE;
    }
    let max = MAX_DIMENSION as GLsizei;
    if width < 1 || height < 1 || width > max || height > max {
        return GL_FALSE;
    }
    let previous = boundary::current_handle();
    if boundary::set_current(ctx).is_err() {
        return GL_FALSE;
    }
    let made = with_current("OSMesaMakeCurrent", GL_FALSE, |os| {
        if bytes_per_pixel(os.format, type_).is_none() {
            return GL_FALSE;
        }
        os.binding = Some(Binding {
            addr: buffer.unwrap_or(0),
            ty: type_,
            width: width as usize,
            height: height as usize,
        });
        os.gl.resize_drawable(width as usize, height as usize);
        GL_TRUE
    });
    if made == GL_FALSE {
        // A refused call leaves the previous context current, as in Mesa.
        let _ = boundary::set_current(previous);
    }
    made
}

/// Runs `f` on the front buffer of `ctx` (RGBA bytes, bottom row first,
/// width × height pixels) when `ctx` is the calling thread's current
/// context, after the drawing so far has reached it. `None` when it is not
/// current, or when called from inside a GL call.
pub fn with_front_pixels<R>(ctx: OSMesaContext, f: impl FnOnce(&[u8], usize, usize) -> R) -> Option<R> {
    if ctx.is_null() || boundary::current_handle() != ctx {
        return None;
    }
    with_current("softglFrontPixels", None, |os| {
        os.gl.flush_batch();
        let fb = os.gl.framebuffer();
        // A colour's little-endian bytes are R, G, B, A: the buffer's own
        // bytes are the RGBA picture.
        let bytes: &[u8] = bytemuck::cast_slice(&fb.front);
        Some(f(bytes, fb.width, fb.height))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    boundary::current_handle()
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    with_current("OSMesaPixelStore", (), |os| match pname {
        OSMESA_ROW_LENGTH if value >= 0 => os.row_length = value as usize,
        OSMESA_ROW_LENGTH => os.gl.record_error(crate::gl::GlError::InvalidValue),
        OSMESA_Y_UP => os.y_up = value != 0,
        _ => os.gl.record_error(crate::gl::GlError::InvalidEnum),
    })
}

/// # Safety
/// `value` must be null or have room for one `GLint`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    let v = with_current("OSMesaGetIntegerv", None, |os| {
        let b = os.binding;
        Some(match pname {
            OSMESA_WIDTH => b.map_or(0, |b| b.width as GLint),
            OSMESA_HEIGHT => b.map_or(0, |b| b.height as GLint),
            OSMESA_FORMAT => os.format as GLint,
            OSMESA_TYPE => b.map_or(0, |b| b.ty as GLint),
            OSMESA_ROW_LENGTH => os.row_length as GLint,
            OSMESA_Y_UP => GLint::from(os.y_up),
            OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_DIMENSION as GLint,
            _ => return None,
        })
    });
    if let Some(v) = v {
        // SAFETY: OSMesaGetIntegerv writes one GLint to `value`; null is checked.
        unsafe { write_array(value, &[v]) };
    }
}

/// # Safety
/// Each out-parameter must be null or have room for one value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytesPerValue: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let found = contained("OSMesaGetDepthBuffer", None, || {
        if !boundary::is_registered(c) {
            return None;
        }
        // SAFETY: registered handles are live contexts; this call only reads
        // their depth buffer's address and size.
        let os = unsafe { &mut *c };
        os.gl.flush_batch();
        // softgl keeps depth as integers in f32s; programs read GLuint values
        // (0 ..= 2^24 − 1), so they get a copy, current as of this call.
        let fb = os.gl.framebuffer();
        if !fb.config.depth || fb.depth.is_empty() {
            return None;
        }
        let (w, h) = (fb.width, fb.height);
        os.depth_export = fb.depth.iter().map(|&d| d as u32).collect();
        Some((w, h, os.depth_export.as_mut_ptr().cast::<c_void>()))
    });
    let (w, h, p) = found.unwrap_or((0, 0, ptr::null_mut()));
    // SAFETY: each out-parameter receives one value; nulls are skipped.
    unsafe {
        write_array(width, &[w as GLint]);
        write_array(height, &[h as GLint]);
        write_array(bytesPerValue, &[if p.is_null() { 0 } else { 4 }]);
        write_array(buffer, &[p]);
    }
    GLboolean::from(!p.is_null())
}

/// # Safety
/// Each out-parameter must be null or have room for one value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let found = contained("OSMesaGetColorBuffer", None, || {
        if !boundary::is_registered(c) {
            return None;
        }
        // SAFETY: registered handles are live contexts; only metadata is read
        // and the front buffer copied into the caller's buffer.
        let os = unsafe { &mut *c };
        os.present();
        os.binding
            .map(|b| (b.width, b.height, os.format, b.addr as *mut c_void))
    });
    let (w, h, f, p) = found.unwrap_or((0, 0, 0, ptr::null_mut()));
    // SAFETY: each out-parameter receives one value; nulls are skipped.
    unsafe {
        write_array(width, &[w as GLint]);
        write_array(height, &[h as GLint]);
        write_array(format, &[f as GLint]);
        write_array(buffer, &[p]);
    }
    GLboolean::from(!p.is_null())
}

/// # Safety
/// `funcName` must be null or point to a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // SAFETY: the caller passes a NUL-terminated function name.
    let name = unsafe { CStr::from_ptr(funcName) };
    contained("OSMesaGetProcAddress", None, || procs::lookup_proc(name))
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    let _ = enable;
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPostprocess(osmesa: OSMesaContext, filter: *const c_char, enable_value: GLuint) {
    let _ = (osmesa, filter, enable_value);
}

/// softgl only: copies the current context's back buffer to its front
/// buffer (the caller's buffer), as a window system's swap would.
#[unsafe(no_mangle)]
pub extern "C" fn softglSwapBuffers() {
    with_current("softglSwapBuffers", (), |os| {
        os.gl.flush_batch();
        os.gl.framebuffer_mut().swap();
        os.present();
    })
}

/// softgl only: GLUT says a frame has ended (a buffer swap, or the end of a
/// single-buffered display), for the misuse report's per-frame checks.
#[unsafe(no_mangle)]
pub extern "C" fn softglEndFrame() {
    if boundary::report_on() {
        with_current("softglEndFrame", (), |os| crate::gl::diagnostics::frame_ended(&os.gl));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::gl::framebuffer::glClear;
    use crate::ffi::gl::state::glClearColor;

    #[test]
    fn a_context_without_a_buffer_shows_its_front_buffer_in_place() {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, ptr::null_mut());
        assert!(!ctx.is_null());
        assert_eq!(softglMakeCurrentOwnBuffer(ptr::null_mut(), 3, 2), GL_FALSE);
        assert_eq!(softglMakeCurrentOwnBuffer(ctx, 0, 2), GL_FALSE, "sizes are checked");
        assert_eq!(softglMakeCurrentOwnBuffer(ctx, 3, 2), GL_TRUE);
        glClearColor(1.0, 0.0, 0.5, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        let seen = with_front_pixels(ctx, |pixels, w, h| (pixels.to_vec(), w, h));
        assert_eq!(seen, Some(([255, 0, 128, 255].repeat(6), 3, 2)));
        // There is no caller's buffer to give back, and flushes copy nothing.
        crate::ffi::gl::framebuffer::glFlush();
        let mut p: *mut c_void = ptr::without_provenance_mut(1);
        // SAFETY: each out-parameter is a live local or null.
        let found = unsafe { OSMesaGetColorBuffer(ctx, ptr::null_mut(), ptr::null_mut(), ptr::null_mut(), &mut p) };
        assert_eq!((found, p), (GL_FALSE, ptr::null_mut()));
        // A buffer is still needed by the standard call.
        assert_eq!(
            OSMesaMakeCurrent(ctx, ptr::null_mut(), GL_UNSIGNED_BYTE, 3, 2),
            GL_FALSE
        );
        // Not current: nothing to read.
        assert_eq!(OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0), GL_TRUE);
        assert_eq!(with_front_pixels(ctx, |pixels, _, _| pixels.len()), None);
        OSMesaDestroyContext(ctx);
    }
}
