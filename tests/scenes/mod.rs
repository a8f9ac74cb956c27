//! What the random-scene tests (`front_end.rs`, `list_blocks.rs`) share: a
//! small deterministic generator, the ten primitive modes and a small
//! texture.

#![allow(dead_code)]

use softgl::abi::gl::*;
use softgl::abi::types::*;
use softgl::ffi::gl::state::glEnable;
use softgl::ffi::gl::texture::{glTexImage2D, glTexParameteri};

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
