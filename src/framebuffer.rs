//! Colour and depth storage of one drawable: front and (optionally) back
//! RGBA8 colour buffers, a 24-bit depth buffer, an 8-bit stencil buffer and
//! an accumulation buffer of four signed 16-bit components (each of the last
//! three allocated only when asked for).
//!
//! Rows are stored bottom-up (row 0 is window y = 0), as GL addresses them.
//! A colour is a `u32` whose little-endian bytes are R, G, B, A. A depth is
//! an integer in 0 ..= 2^24 − 1 held in an `f32` (exactly: f32 has 24 bits of
//! mantissa), so the depth test compares without converting.
#![forbid(unsafe_code)]

/// The largest width or height softgl allocates (also `GL_MAX_VIEWPORT_DIMS`).
pub const MAX_DIMENSION: usize = 16384;
/// Depth buffer values are 24-bit unsigned integers.
pub const DEPTH_BITS: u32 = 24;
pub const DEPTH_MAX: u32 = (1 << DEPTH_BITS) - 1;
/// [`DEPTH_MAX`] as stored.
pub const DEPTH_FAR: f32 = DEPTH_MAX as f32;
/// Bits per accumulation-buffer component (signed: −1 ..= 1 is
/// −[`ACCUM_ONE`] ..= [`ACCUM_ONE`]).
pub const ACCUM_BITS: u32 = 16;
/// The stored value of 1.0 in the accumulation buffer.
pub const ACCUM_ONE: f32 = 32767.0;

/// What a context was asked to have, besides the front RGB colour buffer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BufferConfig {
    /// Without alpha, colour buffers hold alpha 255 (1.0) and never change
    /// it: the context masks alpha writes off.
    pub alpha: bool,
    pub double_buffered: bool,
    pub depth: bool,
    pub stencil: bool,
    /// An accumulation buffer ([`ACCUM_BITS`] per component).
    pub accum: bool,
}

/// Which colour buffer a read or draw addresses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorBuffer {
    Front,
    Back,
}

#[derive(Debug)]
pub struct Framebuffer {
    pub width: usize,
    pub height: usize,
    pub config: BufferConfig,
    pub front: Vec<u32>,
    pub back: Vec<u32>,
    pub depth: Vec<f32>,
    pub stencil: Vec<u8>,
    /// RGBA, each component a signed fraction of [`ACCUM_ONE`].
    pub accum: Vec<[i16; 4]>,
}

/// The planes triangles are shaded into, taken out of a [`Framebuffer`]
/// while a batch of binned triangles is shaded on another thread (see
/// `pipeline::raster::scene`), and put back when it is done. A plane the
/// framebuffer does not have is empty.
#[derive(Debug, Default)]
pub struct Planes {
    pub front: Vec<u32>,
    pub back: Vec<u32>,
    pub depth: Vec<f32>,
    pub stencil: Vec<u8>,
}

/// Packs a colour with components already in 0..=255.
#[inline]
pub fn pack_rgba(r: u8, g: u8, b: u8, a: u8) -> u32 {
    u32::from_le_bytes([r, g, b, a])
}

impl Framebuffer {
    /// An empty (0×0) framebuffer with the given buffers; [`Self::resize`]
    /// gives it storage.
    pub fn new(config: BufferConfig) -> Self {
        Framebuffer {
            width: 0,
            height: 0,
            config,
            front: Vec::new(),
            back: Vec::new(),
            depth: Vec::new(),
            stencil: Vec::new(),
            accum: Vec::new(),
        }
    }

    /// Resizes every buffer; contents are kept where they overlap (rows from
    /// the bottom), new pixels are zero and depth is cleared to the far value.
    pub fn resize(&mut self, width: usize, height: usize) {
        if width == self.width && height == self.height {
            return;
        }
        let (old_w, old_h) = (self.width, self.height);
        fn keep<T: Copy>(
            old: &[T],
            fill: T,
            (old_w, old_h): (usize, usize),
            (width, height): (usize, usize),
        ) -> Vec<T> {
            let mut new = vec![fill; width * height];
            for y in 0..old_h.min(height) {
                let n = old_w.min(width);
                new[y * width..y * width + n].copy_from_slice(&old[y * old_w..y * old_w + n]);
            }
            new
        }
        let (was, now) = ((old_w, old_h), (width, height));
        let fill = self.empty_color();
        self.front = keep(&self.front, fill, was, now);
        if self.config.double_buffered {
            self.back = keep(&self.back, fill, was, now);
        }
        if self.config.depth {
            self.depth = keep(&self.depth, DEPTH_FAR, was, now);
        }
        if self.config.stencil {
            self.stencil = keep(&self.stencil, 0, was, now);
        }
        if self.config.accum {
            self.accum = keep(&self.accum, [0; 4], was, now);
        }
        self.width = width;
        self.height = height;
    }

    pub fn color(&self, which: ColorBuffer) -> &[u32] {
        match which {
            ColorBuffer::Back if self.config.double_buffered => &self.back,
            _ => &self.front,
        }
    }

    pub fn color_mut(&mut self, which: ColorBuffer) -> &mut [u32] {
        match which {
            ColorBuffer::Back if self.config.double_buffered => &mut self.back,
            _ => &mut self.front,
        }
    }

    /// Copies the back buffer to the front (a swap that keeps the back).
    pub fn swap(&mut self) {
        if self.config.double_buffered {
            self.front.copy_from_slice(&self.back);
        }
    }

    pub fn has_depth(&self) -> bool {
        self.config.depth
    }

    /// Writes stencil values from window (`x`, `y`) rightwards through the
    /// stencil write mask (for pixel rectangles, `glDrawPixels` of
    /// `GL_STENCIL_INDEX`); what lies outside the buffer is dropped. Does
    /// nothing without a stencil buffer.
    pub fn write_stencil(&mut self, x: i64, y: i64, values: &[u8], write_mask: u8) {
        if !self.config.stencil || y < 0 || y >= self.height as i64 {
            return;
        }
        let row = y as usize * self.width;
        for (i, &v) in values.iter().enumerate() {
            let px = x + i as i64;
            if (0..self.width as i64).contains(&px) {
                let s = &mut self.stencil[row + px as usize];
                *s = (*s & !write_mask) | (v & write_mask);
            }
        }
    }

    /// Takes the colour, depth and stencil planes out (no copy), leaving
    /// them empty; the size and configuration stay. [`Self::attach_planes`]
    /// puts them back.
    pub fn detach_planes(&mut self) -> Planes {
        Planes {
            front: std::mem::take(&mut self.front),
            back: std::mem::take(&mut self.back),
            depth: std::mem::take(&mut self.depth),
            stencil: std::mem::take(&mut self.stencil),
        }
    }

    /// Puts back planes taken by [`Self::detach_planes`] (the size has not
    /// changed in between).
    pub fn attach_planes(&mut self, planes: Planes) {
        debug_assert!(self.front.is_empty(), "planes attached twice");
        let Planes {
            front,
            back,
            depth,
            stencil,
        } = planes;
        (self.front, self.back, self.depth, self.stencil) = (front, back, depth, stencil);
    }

    /// A new pixel: zero, with alpha 1.0 when the buffer has no alpha.
    fn empty_color(&self) -> u32 {
        if self.config.alpha { 0 } else { pack_rgba(0, 0, 0, 255) }
    }

    /// The colour bits a write may change (alpha only if there is alpha).
    pub fn writable_color_bits(&self) -> u32 {
        if self.config.alpha { !0 } else { 0x00ff_ffff }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resize_keeps_overlap_and_clears_new_depth_to_far() {
        let mut fb = Framebuffer::new(BufferConfig {
            alpha: true,
            double_buffered: false,
            depth: true,
            stencil: false,
            accum: false,
        });
        fb.resize(2, 2);
        fb.front.copy_from_slice(&[1, 2, 3, 4]);
        fb.depth.fill(7.0);
        fb.resize(3, 1);
        assert_eq!(fb.front, vec![1, 2, 0]);
        assert_eq!(fb.depth, vec![7.0, 7.0, DEPTH_FAR]);
        assert!(fb.accum.is_empty(), "no accumulation plane unless asked for");
    }

    #[test]
    fn accumulation_plane_only_when_requested_and_kept_on_resize() {
        let mut fb = Framebuffer::new(BufferConfig {
            accum: true,
            ..BufferConfig::default()
        });
        fb.resize(2, 1);
        fb.accum[1] = [1, -2, 3, -4];
        fb.resize(2, 2);
        assert_eq!(fb.accum, vec![[0; 4], [1, -2, 3, -4], [0; 4], [0; 4]]);
    }

    #[test]
    fn stencil_writes_are_masked_and_clipped() {
        let mut fb = Framebuffer::new(BufferConfig {
            stencil: true,
            ..BufferConfig::default()
        });
        fb.resize(3, 2);
        fb.stencil.fill(0xf0);
        fb.write_stencil(-1, 1, &[1, 2, 3, 4, 5], 0x0f);
        assert_eq!(fb.stencil, vec![0xf0, 0xf0, 0xf0, 0xf2, 0xf3, 0xf4]);
        fb.write_stencil(0, 2, &[9], 0xff);
        assert_eq!(fb.stencil[..3], [0xf0; 3]);
    }

    #[test]
    fn planes_detach_and_attach_without_copying() {
        let mut fb = Framebuffer::new(BufferConfig {
            depth: true,
            ..BufferConfig::default()
        });
        fb.resize(2, 1);
        fb.front[1] = 7;
        let at = fb.front.as_ptr();
        let planes = fb.detach_planes();
        assert!(fb.front.is_empty() && fb.depth.is_empty());
        assert_eq!((fb.width, fb.height), (2, 1), "the size stays while detached");
        fb.attach_planes(planes);
        assert_eq!(fb.front.as_ptr(), at);
        assert_eq!((fb.front[1], fb.depth.len()), (7, 2));
    }

    #[test]
    fn single_buffered_back_is_front() {
        let mut fb = Framebuffer::new(BufferConfig::default());
        fb.resize(1, 1);
        fb.color_mut(ColorBuffer::Back)[0] = 9;
        assert_eq!(fb.color(ColorBuffer::Front)[0], 9);
    }

    #[test]
    fn without_alpha_new_pixels_have_alpha_one() {
        let mut fb = Framebuffer::new(BufferConfig::default());
        fb.resize(1, 1);
        assert_eq!(fb.front, vec![pack_rgba(0, 0, 0, 255)]);
        assert_eq!(fb.writable_color_bits() & pack_rgba(0, 0, 0, 255), 0);
    }
}
