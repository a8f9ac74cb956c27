//! Random sequences of GL, GLU and OSMesa calls through softgl's C ABI,
//! decoded from bytes, with invariants checked after every call:
//!
//! * no panic anywhere inside softgl (even one the boundary contains is a
//!   bug: a panic hook records it);
//! * nothing written outside the buffers softgl was given (guard bytes
//!   around the OSMesa colour buffer and every output array);
//! * drawing changes the colour and depth buffers only inside the viewport
//!   (widened by half the point size or line width), and inside the scissor
//!   box when the scissor test is on; `glClear` only inside the scissor box;
//! * every depth value stays in the 24-bit range;
//! * `glGetError` returns one of the seven codes.
//!
//! Hangs and memory growth are caught by the runner (libFuzzer's
//! `-timeout` and `-rss_limit_mb`, or the `drive` binary's clock and
//! maximum resident size).
//!
//! [`run`] is shared by the libFuzzer target (`fuzz_targets/api_sequence.rs`)
//! and the deterministic driver (`src/bin/drive.rs`).

#![allow(clippy::missing_safety_doc)]

use std::panic;
use std::ptr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, Once};

use softgl::abi::gl::*;
use softgl::abi::glu::*;
use softgl::abi::osmesa::*;
use softgl::abi::types::*;
use softgl::ffi::gl::attrib::{glBegin, glEdgeFlag, glEdgeFlagv, glEnd};
use softgl::ffi::gl::attribs::*;
use softgl::ffi::gl::fragment_ops::*;
use softgl::ffi::gl::framebuffer::*;
use softgl::ffi::gl::lighting::*;
use softgl::ffi::gl::lists::*;
use softgl::ffi::gl::matrix::*;
use softgl::ffi::gl::query::*;
use softgl::ffi::gl::raster_pos::*;
use softgl::ffi::gl::attrib_stack::*;
use softgl::ffi::gl::state::*;
use softgl::ffi::gl::unimplemented::*;
use softgl::ffi::glu::*;
use softgl::ffi::osmesa::*;
use softgl::framebuffer::DEPTH_FAR;

// ---- decoding ---------------------------------------------------------------

/// Reads the input; once it is used up every read gives zeros.
pub struct Input<'a> {
    data: &'a [u8],
    pos: usize,
}

const SPECIAL_F: &[f32] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    90.0,
    128.0,
    180.0,
    1e-6,
    1e-30,
    1e7,
    1e30,
    f32::MAX,
    f32::MIN,
    f32::MIN_POSITIVE,
    1.0e-45,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    16384.0,
    -16384.0,
    65536.0,
    0.999_999_9,
];

const SPECIAL_I: &[i32] = &[
    0,
    1,
    -1,
    2,
    3,
    4,
    8,
    16,
    31,
    32,
    33,
    255,
    16384,
    16385,
    65536,
    -65536,
    i32::MAX,
    i32::MIN,
    i32::MAX - 1,
    1 << 20,
];

/// The enumerants worth trying (plus, often, an arbitrary number).
const ENUMS: &[GLenum] = &[
    GL_POINTS,
    GL_LINES,
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_TRIANGLES,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLE_FAN,
    GL_QUADS,
    GL_QUAD_STRIP,
    GL_POLYGON,
    GL_LIGHTING,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT7,
    GL_LIGHT0 + 8,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_COLOR_MATERIAL,
    GL_DEPTH_TEST,
    GL_CULL_FACE,
    GL_SCISSOR_TEST,
    GL_DITHER,
    GL_BLEND,
    GL_TEXTURE_2D,
    GL_FOG,
    GL_STENCIL_TEST,
    GL_ALPHA_TEST,
    GL_VERTEX_ARRAY,
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_POSITION,
    GL_SPOT_DIRECTION,
    GL_SPOT_EXPONENT,
    GL_SPOT_CUTOFF,
    GL_CONSTANT_ATTENUATION,
    GL_LINEAR_ATTENUATION,
    GL_QUADRATIC_ATTENUATION,
    GL_EMISSION,
    GL_SHININESS,
    GL_AMBIENT_AND_DIFFUSE,
    GL_COLOR_INDEXES,
    GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_COLOR_CONTROL,
    GL_SINGLE_COLOR,
    GL_SEPARATE_SPECULAR_COLOR,
    GL_FRONT,
    GL_BACK,
    GL_FRONT_AND_BACK,
    GL_FRONT_LEFT,
    GL_BACK_LEFT,
    GL_LEFT,
    GL_RIGHT,
    GL_AUX0,
    GL_NONE,
    GL_CW,
    GL_CCW,
    GL_POINT,
    GL_LINE,
    GL_FILL,
    GL_FLAT,
    GL_SMOOTH,
    GL_MODELVIEW,
    GL_PROJECTION,
    GL_TEXTURE,
    GL_NEVER,
    GL_LESS,
    GL_EQUAL,
    GL_LEQUAL,
    GL_GREATER,
    GL_NOTEQUAL,
    GL_GEQUAL,
    GL_ALWAYS,
    GL_PERSPECTIVE_CORRECTION_HINT,
    GL_POINT_SMOOTH_HINT,
    GL_FOG_HINT,
    GL_FASTEST,
    GL_NICEST,
    GL_DONT_CARE,
    GL_PACK_ALIGNMENT,
    GL_PACK_ROW_LENGTH,
    GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS,
    GL_PACK_SWAP_BYTES,
    GL_PACK_LSB_FIRST,
    GL_UNPACK_ALIGNMENT,
    GL_UNPACK_ROW_LENGTH,
    GL_RGBA,
    GL_RGB,
    GL_BGRA,
    GL_BGR,
    GL_RED,
    GL_ALPHA,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_DEPTH_COMPONENT,
    GL_STENCIL_INDEX,
    GL_COLOR_INDEX,
    GL_UNSIGNED_BYTE,
    GL_BYTE,
    GL_UNSIGNED_SHORT,
    GL_SHORT,
    GL_UNSIGNED_INT,
    GL_INT,
    GL_FLOAT,
    GL_BITMAP,
    GL_VIEWPORT,
    GL_MODELVIEW_MATRIX,
    GL_PROJECTION_MATRIX,
    GL_TEXTURE_MATRIX,
    GL_CURRENT_COLOR,
    GL_CURRENT_NORMAL,
    GL_DEPTH_RANGE,
    GL_SCISSOR_BOX,
    GL_MAX_VIEWPORT_DIMS,
    GL_MODELVIEW_STACK_DEPTH,
    GL_POINT_SIZE,
    GL_LINE_WIDTH,
    GL_COLOR_CLEAR_VALUE,
    GL_DRAW_BUFFER,
    GL_TEXTURE0,
    GL_TEXTURE1,
    GL_VENDOR,
    GL_VERSION,
    GL_EXTENSIONS,
    GL_VERTEX_ARRAY_POINTER,
    GL_COMPILE,
    GL_COMPILE_AND_EXECUTE,
    GL_RENDER,
    GL_SELECT,
    GL_FEEDBACK,
    GLU_INVALID_ENUM,
    GLU_VERSION,
    GLU_EXTENSIONS,
];

impl<'a> Input<'a> {
    pub fn new(data: &'a [u8]) -> Input<'a> {
        Input { data, pos: 0 }
    }

    pub fn is_empty(&self) -> bool {
        self.pos >= self.data.len()
    }

    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()])
    }

    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.byte() as usize % xs.len()]
    }

    fn e(&mut self) -> GLenum {
        if self.byte() < 230 {
            self.pick(ENUMS)
        } else {
            self.u32()
        }
    }

    fn f(&mut self) -> f32 {
        match self.byte() % 5 {
            0 => self.pick(SPECIAL_F),
            1 => f32::from(self.byte() as i8) / 16.0,
            2 => f32::from(u16::from_le_bytes([self.byte(), self.byte()])) / 65535.0 * 4.0 - 2.0,
            3 => f32::from(self.byte() as i8) * 8.0,
            _ => f32::from_bits(self.u32()),
        }
    }

    /// A coordinate: mostly inside the default view volume, so that
    /// shapes are drawn; sometimes anything.
    fn c(&mut self) -> f32 {
        if self.byte() < 200 {
            f32::from(u16::from_le_bytes([self.byte(), self.byte()])) / 65535.0 * 3.0 - 1.5
        } else {
            self.f()
        }
    }

    fn d(&mut self) -> f64 {
        if self.byte() < 16 {
            f64::from_bits(u64::from(self.u32()) << 32 | u64::from(self.u32()))
        } else {
            f64::from(self.f())
        }
    }

    fn i(&mut self) -> i32 {
        match self.byte() % 3 {
            0 => self.pick(SPECIAL_I),
            1 => i32::from(self.byte() as i8),
            _ => self.u32() as i32,
        }
    }

    /// Mostly small positive sizes.
    fn size(&mut self) -> i32 {
        match self.byte() % 8 {
            0 => self.i(),
            _ => i32::from(self.byte() % 40),
        }
    }

    fn b(&mut self) -> GLboolean {
        self.byte() % 3
    }

    fn fv<const N: usize>(&mut self) -> [f32; N] {
        std::array::from_fn(|_| self.f())
    }

    fn dv<const N: usize>(&mut self) -> [f64; N] {
        std::array::from_fn(|_| self.d())
    }

    fn iv<const N: usize>(&mut self) -> [i32; N] {
        std::array::from_fn(|_| self.i())
    }

    /// A null pointer now and then.
    fn null(&mut self) -> bool {
        self.byte() < 8
    }
}

// ---- guarded memory -----------------------------------------------------------

const GUARD: usize = 64;
const CANARY: u8 = 0xCD;

/// A byte buffer with guard bytes before and after the part handed out.
struct Guarded {
    bytes: Vec<u8>,
    len: usize,
}

impl Guarded {
    fn new(len: usize) -> Guarded {
        Guarded {
            bytes: vec![CANARY; len + 2 * GUARD],
            len,
        }
    }

    fn ptr<T>(&mut self) -> *mut T {
        self.bytes[GUARD..].as_mut_ptr().cast()
    }

    fn inner(&self) -> &[u8] {
        &self.bytes[GUARD..GUARD + self.len]
    }

    fn guards_intact(&self) -> bool {
        self.bytes[..GUARD].iter().all(|&b| b == CANARY) && self.bytes[GUARD + self.len..].iter().all(|&b| b == CANARY)
    }

    fn refill(&mut self) {
        self.bytes.fill(CANARY);
    }
}

// ---- arrays at the end of a page ----------------------------------------------

const PAGE: usize = 4096;

/// Two-page mappings whose second page is inaccessible: an array placed at
/// the end of the first makes any read past it a segmentation fault (a
/// crash libFuzzer reports), on the stable toolchain without a sanitizer.
struct EndOfPage {
    maps: Vec<*mut u8>,
    next: usize,
}

impl EndOfPage {
    fn new(count: usize) -> EndOfPage {
        let maps = (0..count)
            .map(|_| {
                // SAFETY: a private anonymous mapping of two pages, the
                // second made inaccessible; unmapped on drop.
                unsafe {
                    let base = libc::mmap(
                        ptr::null_mut(),
                        2 * PAGE,
                        libc::PROT_READ | libc::PROT_WRITE,
                        libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
                        -1,
                        0,
                    );
                    assert_ne!(base, libc::MAP_FAILED, "mmap");
                    let base = base.cast::<u8>();
                    assert_eq!(libc::mprotect(base.add(PAGE).cast(), PAGE, libc::PROT_NONE), 0);
                    base
                }
            })
            .collect();
        EndOfPage { maps, next: 0 }
    }

    /// Copies `values` to the end of the next mapping (round robin, so the
    /// arrays of one call never share one).
    fn place<T: Copy>(&mut self, values: &[T]) -> *const T {
        let base = self.maps[self.next % self.maps.len()];
        self.next += 1;
        let bytes = std::mem::size_of_val(values);
        assert!(bytes <= PAGE);
        // SAFETY: the copy ends exactly at the end of the accessible page.
        unsafe {
            let p = base.add(PAGE - bytes).cast::<T>();
            ptr::copy_nonoverlapping(values.as_ptr(), p, values.len());
            p
        }
    }
}

impl Drop for EndOfPage {
    fn drop(&mut self) {
        for &m in &self.maps {
            // SAFETY: the mappings made in `new`.
            unsafe { libc::munmap(m.cast(), 2 * PAGE) };
        }
    }
}

// ---- panics -------------------------------------------------------------------

static PANICS: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// Records every panic, also those softgl's boundary catches.
pub fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            let msg = format!("{info}");
            PANICS.lock().unwrap_or_else(|e| e.into_inner()).push(msg);
            if std::env::var_os("FUZZ_PANIC_BACKTRACE").is_some() {
                previous(info);
            }
        }));
    });
}

fn take_panics() -> Vec<String> {
    std::mem::take(&mut *PANICS.lock().unwrap_or_else(|e| e.into_inner()))
}

// ---- the session --------------------------------------------------------------

/// The largest drawable the sequences use (the checks look at every pixel).
const MAX_SIDE: i32 = 40;
/// OSMESA_ROW_LENGTH is kept at most this, so a buffer of this width fits.
const MAX_ROW: i32 = 48;
/// Output arrays: up to 16 values of up to 8 bytes.
const OUT_BYTES: usize = 16 * 8;
/// glReadPixels output: the largest layout the kept pack modes allow.
const READ_BYTES: usize = 96 * 1024;

struct Surface {
    ctx: OSMesaContext,
    buffer: Guarded,
    width: i32,
    height: i32,
}

struct Session {
    surfaces: Vec<Surface>,
    /// Where array arguments go.
    pages: EndOfPage,
    /// A size OSMesaMakeCurrent should have refused.
    accepted_huge: Option<(i32, i32)>,
    /// A code glGetError should never return.
    bad_error: Option<GLenum>,
    out: Guarded,
    read: Guarded,
}

/// A view of the current context's buffers, to compare before and after.
#[derive(Clone)]
struct Frame {
    width: usize,
    height: usize,
    front: Vec<u32>,
    back: Vec<u32>,
    depth: Vec<u32>,
}

/// The pixels a drawing command may change: x0..x1, y0..y1.
#[derive(Clone, Copy, Debug)]
struct Region {
    x0: i64,
    y0: i64,
    x1: i64,
    y1: i64,
}

impl Region {
    fn contains(&self, x: usize, y: usize) -> bool {
        let (x, y) = (x as i64, y as i64);
        x >= self.x0 && x < self.x1 && y >= self.y0 && y < self.y1
    }
    fn intersect(self, o: Region) -> Region {
        Region {
            x0: self.x0.max(o.x0),
            y0: self.y0.max(o.y0),
            x1: self.x1.min(o.x1),
            y1: self.y1.min(o.y1),
        }
    }
}

fn current() -> Option<&'static mut osmesa_context> {
    let p = OSMesaGetCurrentContext();
    // SAFETY: a non-null handle is the calling thread's live current
    // context; the fuzzer reads it only between softgl calls.
    (!p.is_null()).then(|| unsafe { &mut *p })
}

fn in_begin_end() -> bool {
    current().is_some_and(|c| c.gl.in_begin_end())
}

fn frame() -> Option<Frame> {
    let c = current()?;
    // Through the C ABI, so that batched quads are drawn inside softgl's
    // boundary (glFinish presents; it changes no state).
    glFinish();
    let fb = c.gl.framebuffer();
    Some(Frame {
        width: fb.width,
        height: fb.height,
        front: fb.front.clone(),
        back: fb.back.clone(),
        // Bit patterns: a NaN depth must compare unequal to nothing.
        depth: fb.depth.iter().map(|d| d.to_bits()).collect(),
    })
}

fn get_ints(pname: GLenum) -> [i32; 4] {
    let mut v = [0; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    [v[0], v[1], v[2], v[3]]
}

fn get_float(pname: GLenum) -> f32 {
    let mut v = [0.0; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v[0]
}

/// Where drawing may land, from the state (read outside glBegin/glEnd;
/// leaves any pending error alone).
fn drawing_region() -> Region {
    let vp = get_ints(GL_VIEWPORT).map(i64::from);
    let widest = get_float(GL_POINT_SIZE).max(get_float(GL_LINE_WIDTH));
    let widest = if widest.is_finite() { widest.min(1024.0) } else { 1024.0 };
    let grow = (widest / 2.0).ceil() as i64 + 1;
    let r = Region {
        x0: vp[0] - grow,
        y0: vp[1] - grow,
        x1: vp[0] + vp[2] + grow,
        y1: vp[1] + vp[3] + grow,
    };
    r.intersect(scissor_region())
}

fn scissor_region() -> Region {
    if glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE {
        let s = get_ints(GL_SCISSOR_BOX).map(i64::from);
        Region {
            x0: s[0],
            y0: s[1],
            x1: s[0] + s[2],
            y1: s[1] + s[3],
        }
    } else {
        Region {
            x0: i64::MIN / 4,
            y0: i64::MIN / 4,
            x1: i64::MAX / 4,
            y1: i64::MAX / 4,
        }
    }
}

/// How many calls were checked, and how many of them changed pixels.
pub static CHECKED: AtomicU64 = AtomicU64::new(0);
pub static DREW: AtomicU64 = AtomicU64::new(0);

fn compare(before: &Frame, after: &Frame, allowed: Region, what: &str) -> Result<(), String> {
    if before.width != after.width || before.height != after.height {
        return Ok(()); // a resize: a new drawable
    }
    CHECKED.fetch_add(1, Ordering::Relaxed);
    if before.front != after.front || before.back != after.back || before.depth != after.depth {
        DREW.fetch_add(1, Ordering::Relaxed);
    }
    for (name, a, b) in [
        ("front", &before.front, &after.front),
        ("back", &before.back, &after.back),
        ("depth", &before.depth, &after.depth),
    ] {
        if a.len() != b.len() {
            return Err(format!("{what}: the {name} buffer changed size"));
        }
        for (i, (x, y)) in a.iter().zip(b.iter()).enumerate() {
            if x != y {
                let (px, py) = (i % after.width, i / after.width);
                if !allowed.contains(px, py) {
                    return Err(format!(
                        "{what}: the {name} buffer changed at ({px}, {py}), outside {allowed:?}"
                    ));
                }
            }
        }
    }
    Ok(())
}

impl Session {
    fn new() -> Session {
        Session {
            surfaces: Vec::new(),
            pages: EndOfPage::new(4),
            accepted_huge: None,
            bad_error: None,
            out: Guarded::new(OUT_BYTES),
            read: Guarded::new(READ_BYTES),
        }
    }

    fn create(&mut self, inp: &mut Input) {
        if self.surfaces.len() >= 3 {
            return;
        }
        let format = inp.pick(&[
            OSMESA_RGBA,
            OSMESA_RGBA,
            OSMESA_BGRA,
            OSMESA_ARGB,
            OSMESA_RGB,
            OSMESA_BGR,
            OSMESA_RGB_565,
        ]);
        let ctx = match inp.byte() % 4 {
            0 => OSMesaCreateContext(format, ptr::null_mut()),
            1 => OSMesaCreateContextExt(format, inp.i(), inp.i(), inp.i(), ptr::null_mut()),
            _ => {
                let attribs = [
                    OSMESA_FORMAT,
                    format as i32,
                    OSMESA_DEPTH_BITS,
                    inp.pick(&[0, 16, 24, 32]),
                    OSMESA_STENCIL_BITS,
                    inp.pick(&[0, 8]),
                    SOFTGL_OSMESA_DOUBLE_BUFFER,
                    i32::from(inp.byte() % 2),
                    0,
                ];
                // SAFETY: a 0-terminated attribute list, ending at an
                // inaccessible page.
                unsafe { OSMesaCreateContextAttribs(self.pages.place(&attribs), ptr::null_mut()) }
            }
        };
        if !ctx.is_null() {
            self.surfaces.push(Surface {
                ctx,
                buffer: Guarded::new(0),
                width: 0,
                height: 0,
            });
            self.make_current(inp, self.surfaces.len() - 1);
        }
    }

    fn make_current(&mut self, inp: &mut Input, i: usize) {
        let Some(s) = self.surfaces.get_mut(i) else { return };
        let huge = inp.byte() < 10;
        let (w, h) = if huge {
            (
                inp.pick(&[16385, i32::MAX, 1 << 20, 0, -1]),
                inp.pick(&[1, 16385, i32::MAX, -5]),
            )
        } else {
            (1 + inp.size().rem_euclid(MAX_SIDE), 1 + inp.size().rem_euclid(MAX_SIDE))
        };
        let ty = inp.pick(&[
            GL_UNSIGNED_BYTE,
            GL_UNSIGNED_BYTE,
            GL_UNSIGNED_BYTE,
            GL_FLOAT,
            GL_UNSIGNED_SHORT_5_6_5,
            GL_INT,
        ]);
        // Room for the widest row length and the largest pixels, so any
        // size softgl accepts fits; a refused size gets the old buffer.
        let mut buffer = if huge {
            None
        } else {
            Some(Guarded::new(MAX_ROW as usize * h as usize * 16))
        };
        let p = match buffer.as_mut() {
            Some(b) => b.ptr::<u8>(),
            None => s.buffer.ptr::<u8>(),
        };
        let ok = OSMesaMakeCurrent(s.ctx, p.cast(), ty, w, h);
        if let Some(b) = buffer
            && ok == GL_TRUE
        {
            s.buffer = b;
            s.width = w;
            s.height = h;
        }
        if huge && ok == GL_TRUE {
            self.accepted_huge = Some((w, h));
        }
    }

    fn destroy(&mut self, i: usize) {
        if i < self.surfaces.len() {
            let s = self.surfaces.remove(i);
            if OSMesaGetCurrentContext() == s.ctx {
                OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0);
            }
            OSMesaDestroyContext(s.ctx);
            // The buffer is dropped after the context that drew into it.
        }
    }

    fn check_guards(&self, what: &str) -> Result<(), String> {
        if let Some((w, h)) = self.accepted_huge {
            return Err(format!("{what}: OSMesaMakeCurrent accepted {w}x{h}"));
        }
        if let Some(e) = self.bad_error {
            return Err(format!("{what}: glGetError returned 0x{e:x}"));
        }
        if !self.out.guards_intact() {
            return Err(format!("{what}: wrote past an output array"));
        }
        if !self.read.guards_intact() {
            return Err(format!("{what}: glReadPixels wrote outside its buffer"));
        }
        for s in &self.surfaces {
            if !s.buffer.guards_intact() {
                return Err(format!("{what}: wrote outside the OSMesa buffer"));
            }
        }
        Ok(())
    }

    /// The pack modes keep glReadPixels inside READ_BYTES, or the call gets
    /// a null pointer (which softgl must refuse).
    fn read_pixels(&mut self, inp: &mut Input) {
        let (x, y) = (inp.i() % 64, inp.i() % 64);
        let (w, h) = (inp.size(), inp.size());
        let (format, ty) = (inp.e(), inp.e());
        let fits = (0..=64).contains(&w)
            && (0..=64).contains(&h)
            && get_ints(GL_PACK_ROW_LENGTH)[0] <= 64
            && get_ints(GL_PACK_SKIP_ROWS)[0] <= 8
            && get_ints(GL_PACK_SKIP_PIXELS)[0] <= 8;
        // Inside glBegin/glEnd the queries above failed; clear nothing.
        self.read.refill();
        let p = if fits && !inp.null() {
            self.read.ptr::<GLvoid>()
        } else {
            ptr::null_mut()
        };
        // SAFETY: with these pack modes the largest layout (72 rows of
        // 64 × 16 bytes, aligned) fits in READ_BYTES; otherwise null.
        unsafe { glReadPixels(x, y, w, h, format, ty, p) };
        let _ = self.read.inner();
    }

    /// One call, chosen and given arguments by the input.
    #[allow(clippy::too_many_lines)]
    fn step(&mut self, inp: &mut Input) -> &'static str {
        self.out.refill();
        let out_f: *mut f32 = self.out.ptr();
        let out_i: *mut i32 = self.out.ptr();
        let out_d: *mut f64 = self.out.ptr();
        let out_b: *mut u8 = self.out.ptr();
        let op = inp.byte();
        // Arrays: at the end of a page, or null.
        macro_rules! arr {
            ($a:expr) => {{
                let a = $a;
                if inp.null() { ptr::null() } else { self.pages.place(&a) }
            }};
        }
        // SAFETY (for every call below): the arrays end at an inaccessible
        // page and stay there until the next call (four mappings in turn,
        // at most three arrays per call), or are null, which softgl checks;
        // outputs point into guarded buffers of 16 values.
        let name = unsafe {
            match op {
                0 => {
                    self.create(inp);
                    "OSMesaCreateContext"
                }
                1 => {
                    let i = inp.byte() as usize % 4;
                    self.make_current(inp, i);
                    "OSMesaMakeCurrent"
                }
                2 => {
                    let i = inp.byte() as usize % 4;
                    self.destroy(i);
                    "OSMesaDestroyContext"
                }
                3 => {
                    OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0);
                    "OSMesaMakeCurrent(NULL)"
                }
                4 => {
                    let pname = inp.pick(&[OSMESA_ROW_LENGTH, OSMESA_Y_UP, 0x1234]);
                    let v = inp.i();
                    let v = if pname == OSMESA_ROW_LENGTH && v > MAX_ROW {
                        -v
                    } else {
                        v
                    };
                    OSMesaPixelStore(pname, v);
                    "OSMesaPixelStore"
                }
                5 => {
                    OSMesaGetIntegerv(inp.i() % 0x40 + 0x20, if inp.null() { ptr::null_mut() } else { out_i });
                    "OSMesaGetIntegerv"
                }
                6 => {
                    let (mut w, mut h, mut b) = (0, 0, 0);
                    let mut p = ptr::null_mut();
                    OSMesaGetDepthBuffer(OSMesaGetCurrentContext(), &mut w, &mut h, &mut b, &mut p);
                    "OSMesaGetDepthBuffer"
                }
                7 => {
                    softglSwapBuffers();
                    "softglSwapBuffers"
                }
                8..=11 => {
                    glBegin(inp.e());
                    "glBegin"
                }
                12..=15 => {
                    glEnd();
                    "glEnd"
                }
                16..=27 => {
                    glVertex3f(inp.f(), inp.f(), inp.f());
                    "glVertex3f"
                }
                28..=31 => {
                    glVertex2f(inp.f(), inp.f());
                    "glVertex2f"
                }
                32 => {
                    glVertex4f(inp.f(), inp.f(), inp.f(), inp.f());
                    "glVertex4f"
                }
                33 => {
                    glVertex3fv(arr!(inp.fv::<3>()));
                    "glVertex3fv"
                }
                34 => {
                    glVertex2i(inp.i(), inp.i());
                    "glVertex2i"
                }
                35 => {
                    glVertex4dv(arr!(inp.dv::<4>()));
                    "glVertex4dv"
                }
                36 => {
                    glVertex3s(inp.i() as i16, inp.i() as i16, inp.i() as i16);
                    "glVertex3s"
                }
                37..=39 => {
                    glColor3f(inp.f(), inp.f(), inp.f());
                    "glColor3f"
                }
                40 => {
                    glColor4fv(arr!(inp.fv::<4>()));
                    "glColor4fv"
                }
                41 => {
                    glColor4ub(inp.byte(), inp.byte(), inp.byte(), inp.byte());
                    "glColor4ub"
                }
                42 => {
                    glColor3iv(arr!(inp.iv::<3>()));
                    "glColor3iv"
                }
                43..=45 => {
                    glNormal3f(inp.f(), inp.f(), inp.f());
                    "glNormal3f"
                }
                46 => {
                    glNormal3bv(arr!([inp.byte() as i8, inp.byte() as i8, inp.byte() as i8]));
                    "glNormal3bv"
                }
                47 => {
                    glTexCoord2f(inp.f(), inp.f());
                    "glTexCoord2f"
                }
                48 => {
                    glMultiTexCoord4f(inp.e(), inp.f(), inp.f(), inp.f(), inp.f());
                    "glMultiTexCoord4f"
                }
                49 => {
                    glEdgeFlag(inp.b());
                    "glEdgeFlag"
                }
                50 => {
                    glEdgeFlagv(arr!([inp.b()]));
                    "glEdgeFlagv"
                }
                51 => {
                    glIndexf(inp.f());
                    "glIndexf"
                }
                52 | 53 => {
                    glRectf(inp.f(), inp.f(), inp.f(), inp.f());
                    "glRectf"
                }
                54 => {
                    glRectiv(arr!(inp.iv::<2>()), arr!(inp.iv::<2>()));
                    "glRectiv"
                }
                55..=57 => {
                    glEnable(inp.e());
                    "glEnable"
                }
                58 => {
                    glDisable(inp.e());
                    "glDisable"
                }
                59 | 60 => {
                    glViewport(inp.i(), inp.i(), inp.size(), inp.size());
                    "glViewport"
                }
                61 => {
                    glDepthRange(inp.d(), inp.d());
                    "glDepthRange"
                }
                62 | 63 => {
                    glScissor(inp.i() % 64, inp.i() % 64, inp.size(), inp.size());
                    "glScissor"
                }
                64 => {
                    glDepthFunc(inp.e());
                    "glDepthFunc"
                }
                65 => {
                    glDepthMask(inp.b());
                    "glDepthMask"
                }
                66 => {
                    glColorMask(inp.b(), inp.b(), inp.b(), inp.b());
                    "glColorMask"
                }
                67 => {
                    glClearColor(inp.f(), inp.f(), inp.f(), inp.f());
                    "glClearColor"
                }
                68 => {
                    glClearDepth(inp.d());
                    "glClearDepth"
                }
                69..=71 => {
                    let bits = [
                        GL_COLOR_BUFFER_BIT,
                        GL_DEPTH_BUFFER_BIT,
                        GL_STENCIL_BUFFER_BIT,
                        GL_ACCUM_BUFFER_BIT,
                    ];
                    let mut mask = 0;
                    let m = inp.byte();
                    for (k, b) in bits.iter().enumerate() {
                        if m & (1 << k) != 0 {
                            mask |= b;
                        }
                    }
                    if m & 0x80 != 0 {
                        mask |= inp.u32();
                    }
                    glClear(mask);
                    "glClear"
                }
                72 => {
                    glDrawBuffer(inp.e());
                    "glDrawBuffer"
                }
                73 => {
                    glReadBuffer(inp.e());
                    "glReadBuffer"
                }
                74 => {
                    glShadeModel(inp.e());
                    "glShadeModel"
                }
                75 => {
                    glFrontFace(inp.e());
                    "glFrontFace"
                }
                76 => {
                    glCullFace(inp.e());
                    "glCullFace"
                }
                77 => {
                    glPolygonMode(inp.e(), inp.e());
                    "glPolygonMode"
                }
                78 => {
                    glPointSize(inp.f());
                    "glPointSize"
                }
                79 => {
                    glLineWidth(inp.f());
                    "glLineWidth"
                }
                80 => {
                    glHint(inp.e(), inp.e());
                    "glHint"
                }
                81 => {
                    glPixelStorei(inp.e(), inp.i());
                    "glPixelStorei"
                }
                82 => {
                    glPixelStoref(inp.e(), inp.f());
                    "glPixelStoref"
                }
                83 => {
                    self.read_pixels(inp);
                    "glReadPixels"
                }
                84 => {
                    glFlush();
                    "glFlush"
                }
                85 => {
                    glFinish();
                    "glFinish"
                }
                86..=88 => {
                    glMatrixMode(inp.e());
                    "glMatrixMode"
                }
                89 => {
                    glLoadIdentity();
                    "glLoadIdentity"
                }
                90 => {
                    glLoadMatrixf(arr!(inp.fv::<16>()));
                    "glLoadMatrixf"
                }
                91 => {
                    glMultMatrixd(arr!(inp.dv::<16>()));
                    "glMultMatrixd"
                }
                92 => {
                    glLoadTransposeMatrixf(arr!(inp.fv::<16>()));
                    "glLoadTransposeMatrixf"
                }
                93 | 94 => {
                    glPushMatrix();
                    "glPushMatrix"
                }
                95 | 96 => {
                    glPopMatrix();
                    "glPopMatrix"
                }
                97..=99 => {
                    glTranslatef(inp.f(), inp.f(), inp.f());
                    "glTranslatef"
                }
                100..=102 => {
                    glRotatef(inp.f(), inp.f(), inp.f(), inp.f());
                    "glRotatef"
                }
                103 | 104 => {
                    glScalef(inp.f(), inp.f(), inp.f());
                    "glScalef"
                }
                105 => {
                    glOrtho(inp.d(), inp.d(), inp.d(), inp.d(), inp.d(), inp.d());
                    "glOrtho"
                }
                106 => {
                    glFrustum(inp.d(), inp.d(), inp.d(), inp.d(), inp.d(), inp.d());
                    "glFrustum"
                }
                107..=109 => {
                    glLightf(inp.e(), inp.e(), inp.f());
                    "glLightf"
                }
                110..=112 => {
                    glLightfv(inp.e(), inp.e(), arr!(inp.fv::<4>()));
                    "glLightfv"
                }
                113 => {
                    glLightiv(inp.e(), inp.e(), arr!(inp.iv::<4>()));
                    "glLightiv"
                }
                114 => {
                    glLightModelfv(inp.e(), arr!(inp.fv::<4>()));
                    "glLightModelfv"
                }
                115 => {
                    glLightModeli(inp.e(), inp.i());
                    "glLightModeli"
                }
                116 | 117 => {
                    glMaterialfv(inp.e(), inp.e(), arr!(inp.fv::<4>()));
                    "glMaterialfv"
                }
                118 => {
                    glMaterialf(inp.e(), inp.e(), inp.f());
                    "glMaterialf"
                }
                119 => {
                    glMaterialiv(inp.e(), inp.e(), arr!(inp.iv::<4>()));
                    "glMaterialiv"
                }
                120 => {
                    glColorMaterial(inp.e(), inp.e());
                    "glColorMaterial"
                }
                121 => {
                    glGetLightfv(inp.e(), inp.e(), if inp.null() { ptr::null_mut() } else { out_f });
                    "glGetLightfv"
                }
                122 => {
                    glGetMaterialiv(inp.e(), inp.e(), if inp.null() { ptr::null_mut() } else { out_i });
                    "glGetMaterialiv"
                }
                123 => {
                    glGetBooleanv(inp.e(), if inp.null() { ptr::null_mut() } else { out_b });
                    "glGetBooleanv"
                }
                124 => {
                    glGetIntegerv(inp.e(), if inp.null() { ptr::null_mut() } else { out_i });
                    "glGetIntegerv"
                }
                125 => {
                    glGetFloatv(inp.e(), if inp.null() { ptr::null_mut() } else { out_f });
                    "glGetFloatv"
                }
                126 => {
                    glGetDoublev(inp.e(), if inp.null() { ptr::null_mut() } else { out_d });
                    "glGetDoublev"
                }
                127 => {
                    glIsEnabled(inp.e());
                    "glIsEnabled"
                }
                128 => {
                    glGetString(inp.e());
                    "glGetString"
                }
                129..=131 => {
                    let e = glGetError();
                    if !matches!(
                        e,
                        GL_NO_ERROR
                            | GL_INVALID_ENUM
                            | GL_INVALID_VALUE
                            | GL_INVALID_OPERATION
                            | GL_STACK_OVERFLOW
                            | GL_STACK_UNDERFLOW
                            | GL_OUT_OF_MEMORY
                    ) {
                        self.bad_error = Some(e);
                    }
                    "glGetError"
                }
                132 => {
                    glGetPointerv(inp.e(), if inp.null() { ptr::null_mut() } else { self.out.ptr() });
                    "glGetPointerv"
                }
                133 | 134 => {
                    gluLookAt(
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        inp.d(),
                    );
                    "gluLookAt"
                }
                135 | 136 => {
                    gluPerspective(inp.d(), inp.d(), inp.d(), inp.d());
                    "gluPerspective"
                }
                137 => {
                    gluOrtho2D(inp.d(), inp.d(), inp.d(), inp.d());
                    "gluOrtho2D"
                }
                138 => {
                    let vp = arr!(inp.iv::<4>());
                    gluPickMatrix(inp.d(), inp.d(), inp.d(), inp.d(), vp.cast_mut());
                    "gluPickMatrix"
                }
                139 => {
                    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
                    gluProject(
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        arr!(inp.dv::<16>()),
                        arr!(inp.dv::<16>()),
                        arr!(inp.iv::<4>()),
                        &mut x,
                        &mut y,
                        &mut z,
                    );
                    "gluProject"
                }
                140 => {
                    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
                    gluUnProject(
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        arr!(inp.dv::<16>()),
                        arr!(inp.dv::<16>()),
                        arr!(inp.iv::<4>()),
                        &mut x,
                        &mut y,
                        &mut z,
                    );
                    "gluUnProject"
                }
                141 => {
                    let (mut x, mut y, mut z, mut w) = (0.0, 0.0, 0.0, 0.0);
                    gluUnProject4(
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        inp.d(),
                        arr!(inp.dv::<16>()),
                        arr!(inp.dv::<16>()),
                        arr!(inp.iv::<4>()),
                        inp.d(),
                        inp.d(),
                        &mut x,
                        &mut y,
                        &mut z,
                        &mut w,
                    );
                    "gluUnProject4"
                }
                142 => {
                    gluErrorString(inp.e());
                    "gluErrorString"
                }
                // Stand-ins.
                143 => {
                    glBlendFunc(inp.e(), inp.e());
                    "glBlendFunc"
                }
                144 => {
                    glCallList(inp.u32());
                    "glCallList"
                }
                145 => {
                    glNewList(inp.u32(), inp.e());
                    "glNewList"
                }
                146 => {
                    glEndList();
                    "glEndList"
                }
                147 => {
                    glRenderMode(inp.e());
                    "glRenderMode"
                }
                148 => {
                    glRasterPos2f(inp.f(), inp.f());
                    "glRasterPos2f"
                }
                149 => {
                    glFogf(inp.e(), inp.f());
                    "glFogf"
                }
                150 => {
                    glPushAttrib(inp.u32());
                    "glPushAttrib"
                }
                151 => {
                    glClearAccum(inp.f(), inp.f(), inp.f(), inp.f());
                    "glClearAccum"
                }
                152 => {
                    glClearStencil(inp.i());
                    "glClearStencil"
                }
                153 => {
                    glLightModelf(inp.e(), inp.f());
                    "glLightModelf"
                }
                154 => {
                    glMultTransposeMatrixd(arr!(inp.dv::<16>()));
                    "glMultTransposeMatrixd"
                }
                155 => {
                    glRotated(inp.d(), inp.d(), inp.d(), inp.d());
                    "glRotated"
                }
                156 => {
                    glColor3ub(inp.byte(), inp.byte(), inp.byte());
                    "glColor3ub"
                }
                157 => {
                    glTexCoord4fv(arr!(inp.fv::<4>()));
                    "glTexCoord4fv"
                }
                // Common shapes: a whole primitive from one op, so that
                // sequences draw often.
                158..=199 => {
                    let mode = inp.pick(&[
                        GL_POINTS,
                        GL_LINES,
                        GL_LINE_LOOP,
                        GL_LINE_STRIP,
                        GL_TRIANGLES,
                        GL_TRIANGLE_STRIP,
                        GL_TRIANGLE_FAN,
                        GL_QUADS,
                        GL_QUAD_STRIP,
                        GL_POLYGON,
                    ]);
                    let n = inp.byte() % 9;
                    glBegin(mode);
                    for _ in 0..n {
                        if inp.byte() < 64 {
                            glNormal3f(inp.f(), inp.f(), inp.f());
                        }
                        if inp.byte() < 64 {
                            glColor4f(inp.f(), inp.f(), inp.f(), inp.f());
                        }
                        glVertex4f(inp.c(), inp.c(), inp.c(), if inp.byte() < 200 { 1.0 } else { inp.c() });
                    }
                    glEnd();
                    "glBegin..glEnd"
                }
                // Sensible state, so that drawing is not always degenerate.
                200..=215 => {
                    match inp.byte() % 8 {
                        0 => {
                            glMatrixMode(GL_PROJECTION);
                            glLoadIdentity();
                            gluPerspective(f64::from(inp.byte()), 1.0, f64::from(inp.f()), f64::from(inp.f()));
                            glMatrixMode(GL_MODELVIEW);
                        }
                        1 => {
                            glLoadIdentity();
                            gluLookAt(0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
                        }
                        2 => {
                            glEnable(GL_LIGHTING);
                            glEnable(GL_LIGHT0);
                        }
                        3 => glEnable(GL_DEPTH_TEST),
                        4 => {
                            glEnable(GL_SCISSOR_TEST);
                            glScissor(
                                i32::from(inp.byte() % 40),
                                i32::from(inp.byte() % 40),
                                inp.size(),
                                inp.size(),
                            );
                        }
                        5 => glViewport(
                            i32::from(inp.byte() % 40) - 8,
                            i32::from(inp.byte() % 40) - 8,
                            inp.size(),
                            inp.size(),
                        ),
                        6 => glPolygonMode(GL_FRONT_AND_BACK, inp.pick(&[GL_POINT, GL_LINE, GL_FILL])),
                        _ => glLoadIdentity(),
                    }
                    "setup"
                }
                _ => {
                    glVertex3f(inp.f(), inp.f(), inp.f());
                    "glVertex3f"
                }
            }
        };
        name
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        while !self.surfaces.is_empty() {
            self.destroy(0);
        }
        OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0);
    }
}

fn trace() -> bool {
    static TRACE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("FUZZ_TRACE").is_some())
}

/// Most calls in one input (a sequence never runs away).
pub const MAX_CALLS: usize = 400;

/// Runs the sequence `data` encodes; an `Err` says which invariant broke
/// after which call.
pub fn run(data: &[u8]) -> Result<usize, String> {
    install_panic_hook();
    take_panics();
    let mut inp = Input::new(data);
    let mut s = Session::new();
    // Most sequences start with a context, so that they draw.
    if inp.byte() < 220 {
        s.create(&mut inp);
    }
    let mut calls = 0;
    // The state before the last call made outside glBegin/glEnd.
    let mut before: Option<(OSMesaContext, Frame, Region, Region)> = None;
    while !inp.is_empty() && calls < MAX_CALLS {
        if !in_begin_end() {
            before = frame().map(|f| (OSMesaGetCurrentContext(), f, drawing_region(), scissor_region()));
        }
        let what = s.step(&mut inp);
        calls += 1;
        if trace() {
            let vp = if in_begin_end() { [0; 4] } else { get_ints(GL_VIEWPORT) };
            eprintln!("call {calls}: {what} (viewport {vp:?}, inside {})", in_begin_end());
        }
        let panics = take_panics();
        if !panics.is_empty() {
            return Err(format!("call {calls} ({what}) panicked: {}", panics.join(" | ")));
        }
        s.check_guards(what).map_err(|e| format!("call {calls}: {e}"))?;
        // A swap copies everything and a new drawable has new contents,
        // also when they happen between glBegin and glEnd.
        if matches!(
            what,
            "softglSwapBuffers" | "OSMesaMakeCurrent" | "OSMesaCreateContext" | "OSMesaDestroyContext"
        ) {
            before = None;
        }
        if in_begin_end() {
            continue;
        }
        if let (Some((ctx, old, region, scissor)), Some(new)) = (&before, frame()) {
            if *ctx != OSMesaGetCurrentContext() {
                continue;
            }
            // Depth is stored as a whole number of 24-bit steps in an f32.
            let bad = |&&bits: &&u32| {
                let d = f32::from_bits(bits);
                !(0.0..=DEPTH_FAR).contains(&d) || d.fract() != 0.0
            };
            if let Some(&d) = new.depth.iter().find(bad) {
                let d = f32::from_bits(d);
                return Err(format!("call {calls} ({what}): depth value {d} not a 24-bit step"));
            }
            let allowed = match what {
                // A clear ignores the viewport; a swap copies everything.
                "glClear" | "setup" => *scissor,
                _ => *region,
            };
            compare(old, &new, allowed, what).map_err(|e| format!("call {calls}: {e}"))?;
        }
    }
    drop(s);
    let panics = take_panics();
    if !panics.is_empty() {
        return Err(format!("cleanup panicked: {}", panics.join(" | ")));
    }
    Ok(calls)
}
