//! What the random-scene tests (`front_end.rs`, `list_blocks.rs`,
//! `clear_bands.rs`, `osmesa_present.rs`) share: a
//! context on a small buffer, a small deterministic generator, the ten
//! primitive modes, a random view and a small texture.

#![allow(dead_code)]

use std::process::Command;
use std::ptr;

use softgl::abi::gl::*;
use softgl::abi::osmesa::*;
use softgl::abi::types::*;
use softgl::ffi::gl::framebuffer::glReadPixels;
use softgl::ffi::gl::matrix::{glFrustum, glLoadIdentity, glMatrixMode, glRotatef, glTranslatef};
use softgl::ffi::gl::state::glEnable;
use softgl::ffi::gl::texture::{glTexImage2D, glTexParameteri};
use softgl::ffi::osmesa::{OSMesaContext, OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};

/// The side of the scenes' square buffer.
pub const SIZE: usize = 64;

/// A new RGBA context with a depth buffer, current on a SIZE×SIZE buffer
/// (returned with it: it must outlive the drawing).
pub fn current_context() -> (OSMesaContext, Vec<u8>) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buffer = vec![0u8; SIZE * SIZE * 4];
    assert_eq!(
        OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            SIZE as i32,
            SIZE as i32
        ),
        GL_TRUE
    );
    (ctx, buffer)
}

/// A small deterministic generator (xorshift64*): the same scenes on every run.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 32) as u32
    }
    pub fn f(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * (self.next() as f32 / u32::MAX as f32)
    }
    pub fn chance(&mut self, p: f32) -> bool {
        self.f(0.0, 1.0) < p
    }
    pub fn pick(&mut self, n: usize) -> usize {
        self.next() as usize % n
    }
    pub fn flag(&mut self, p: f32) -> GLboolean {
        if self.chance(p) { GL_TRUE } else { GL_FALSE }
    }
    pub fn color(&mut self) -> [f32; 4] {
        [self.f(0.0, 1.0), self.f(0.0, 1.0), self.f(0.0, 1.0), self.f(0.0, 1.0)]
    }
}

/// Every `glBegin` mode.
pub const MODES: [GLenum; 10] = [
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
];

/// Depth testing on, and a random view from `r`: a frustum or none, the
/// model pushed back or not and turned about a random axis.
pub fn random_view(r: &mut Rng) {
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if r.chance(0.7) {
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, if r.chance(0.7) { -3.0 } else { 0.0 });
    glRotatef(r.f(-180.0, 180.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0), 1.0);
}

/// Loads a 4 × 4 RGBA texture of two colours into `GL_TEXTURE_2D`, filtered
/// by nearest texel, and enables texturing.
pub fn enable_small_texture() {
    let texels: Vec<u8> = (0..16)
        .flat_map(|i| if i % 3 == 0 { [255u8; 4] } else { [40, 90, 200, 255] })
        .collect();
    // SAFETY: 4 × 4 RGBA bytes.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as GLint,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        );
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as GLint);
    glEnable(GL_TEXTURE_2D);
}

/// Runs test `name` of this test binary again in a child process with
/// `SOFTGL_THREADS` 1 and then 2 (the thread count is read once per
/// process), `child` set in its environment (the test then does its work
/// instead of spawning) and `env` besides; each child must pass, and must
/// have run the test rather than nothing.
pub fn run_in_children_with_1_and_2_threads(name: &str, child: &str, env: &[(&str, &str)]) {
    let exe = std::env::current_exe().expect("the test binary");
    for threads in [1, 2] {
        let out = Command::new(&exe)
            .args(["--exact", name, "--nocapture"])
            .env(child, threads.to_string())
            .env("SOFTGL_THREADS", threads.to_string())
            .envs(env.iter().copied())
            .output()
            .expect("the test binary runs");
        assert!(
            out.status.success(),
            "with {threads} threads:\n{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(String::from_utf8_lossy(&out.stdout).contains("1 passed"));
    }
}

/// A context with its own `size`×`size` (or `width`×`height`) RGBA buffer
/// and a depth buffer of `depth` bits, made current on the calling thread;
/// released and destroyed when dropped.
pub struct Current {
    ctx: OSMesaContext,
    buffer: Box<[u8]>,
}

impl Current {
    pub fn new(size: usize, depth: GLint) -> Current {
        Current::sized(size, size, depth)
    }

    pub fn sized(width: usize, height: usize, depth: GLint) -> Current {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, 0, 0, ptr::null_mut());
        assert!(!ctx.is_null());
        let mut buffer = vec![0u8; width * height * 4].into_boxed_slice();
        let ok = OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            width as i32,
            height as i32,
        );
        assert_eq!(ok, GL_TRUE);
        Current { ctx, buffer }
    }

    pub fn ctx(&self) -> OSMesaContext {
        self.ctx
    }

    /// The colour buffer's bytes (read after `glFinish`).
    pub fn pixels(&self) -> &[u8] {
        &self.buffer
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(self.ctx);
    }
}

/// The current buffer's `width`×`height` pixels of `format` and `kind`
/// as glReadPixels gives them: `per_pixel` values of `T` each (four `u8`
/// for `GL_RGBA` in `GL_UNSIGNED_BYTE`, one `u32` for depth in
/// `GL_UNSIGNED_INT`).
pub fn read_pixels<T: Copy + Default>(
    width: usize,
    height: usize,
    format: GLenum,
    kind: GLenum,
    per_pixel: usize,
) -> Vec<T> {
    let mut out = vec![T::default(); width * height * per_pixel];
    // SAFETY: `out` holds width × height pixels of `per_pixel` values of
    // `T`, the size the caller's format and type name.
    unsafe {
        glReadPixels(0, 0, width as i32, height as i32, format, kind, out.as_mut_ptr().cast());
    }
    out
}

/// The current buffer's depth values, as glReadPixels gives them in
/// `GL_UNSIGNED_INT`.
pub fn read_depth(width: usize, height: usize) -> Vec<u32> {
    read_pixels(width, height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 1)
}

/// Asserts that scene `seed` drew something (not every pixel the first
/// one's colour) and that its colour and depth buffers `a` equal those of
/// the same scene drawn the other way, `b`.
pub fn assert_same_buffers(seed: u64, a: (&[u8], &[u32]), b: (&[u8], &[u32])) {
    let pixels = a.0;
    assert!(
        pixels.chunks(4).any(|p| p[..3] != pixels[..3]),
        "seed {seed}: nothing drawn"
    );
    assert!(a.0 == b.0, "seed {seed}: the colour buffers differ");
    assert!(a.1 == b.1, "seed {seed}: the depth buffers differ");
}
