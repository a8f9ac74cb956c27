//! When a window's buffer becomes a frame: glutSwapBuffers, the end of a
//! single-buffered display, and drawing outside display callbacks.

use super::state::Glut;
use super::{GlutResult, frames};
use crate::client::api;

impl Glut {
    /// A frame: the whole buffer of window `id`, after glFinish.
    pub fn capture(&mut self, id: i32) {
        if !self.set_current(id) {
            return;
        }
        frames::own_flush(|| api().finish());
        api().end_frame();
        let w = self.windows.get_mut(&id).expect("set_current found it");
        let (width, height) = w.surface.size();
        frames::record(width, height, w.surface.pixels(), self.clock.now());
        w.last_frame_hash = pixel_hash(w.surface.pixels());
        // Flushes before this point belong to this frame.
        frames::take_flush();
    }

    /// glutSwapBuffers on the current window.
    pub fn swap_buffers(&mut self) -> GlutResult<()> {
        let w = self.window_mut("glutSwapBuffers")?;
        let (id, double, native) = (w.id, w.is_double(), w.surface.native_double);
        if !self.set_current(id) {
            return Ok(());
        }
        if !double {
            // Single-buffered: a flush, and a frame only outside display callbacks.
            frames::own_flush(|| api().flush());
            if self.in_display == 0 {
                self.capture(id);
            }
            return Ok(());
        }
        if native {
            frames::own_flush(|| api().finish());
            api().softgl_swap_buffers();
        }
        self.capture(id);
        Ok(())
    }

    /// Drawing outside display callbacks in a single-buffered window: a
    /// glFlush/glFinish the GL reported ([`frames::note_flush`]), or pixels
    /// that changed since the last frame, ends a frame. Called after input,
    /// timer, idle and menu callbacks, between glutMainLoopEvent calls and at
    /// exit (`with_gl` false: no GL calls then).
    pub fn capture_drawing_outside_display(&mut self, with_gl: bool) {
        if self.in_display > 0 {
            return;
        }
        let flushed = frames::take_flush();
        let Some(id) = self
            .current
            .filter(|id| self.windows.get(id).is_some_and(|w| !w.is_double()))
        else {
            return;
        };
        if with_gl {
            if !self.set_current(id) {
                return;
            }
            frames::own_flush(|| api().finish());
        }
        let w = self.windows.get_mut(&id).expect("checked above");
        let hash = pixel_hash(w.surface.pixels());
        if flushed || hash != w.last_frame_hash {
            let (width, height) = w.surface.size();
            frames::record(width, height, w.surface.pixels(), self.clock.now());
            w.last_frame_hash = hash;
            if with_gl {
                api().end_frame();
            }
        }
    }
}

/// A digest of a window's pixels, to notice drawing outside display callbacks.
/// A multiply–rotate hash of 8-byte words in four independent lanes (a
/// window is hashed at creation and at every present, so SipHash's cost
/// showed in the start-up time, and one serial lane still did): each step
/// is a bijection of its lane for a fixed word, and the lanes are folded
/// the same way, so a frame that differs from the last in any one word
/// always has another digest.
pub fn pixel_hash(pixels: &[u8]) -> u64 {
    const K: u64 = 0x517c_c1b7_2722_0a95;
    let step = |h: u64, word: u64| (h.rotate_left(5) ^ word).wrapping_mul(K);
    let word = |b: &[u8]| u64::from_le_bytes(b.try_into().expect("8 bytes"));
    let blocks = pixels.chunks_exact(32);
    let tail = blocks.remainder();
    let mut lanes = [pixels.len() as u64, 1, 2, 3];
    for block in blocks {
        for (lane, w) in lanes.iter_mut().zip(block.chunks_exact(8)) {
            *lane = step(*lane, word(w));
        }
    }
    let mut h = lanes.into_iter().fold(0, step);
    for &b in tail {
        h = step(h, u64::from(b));
    }
    h
}

#[cfg(test)]
mod tests {
    use super::pixel_hash;

    #[test]
    fn any_changed_pixel_changes_the_digest() {
        let base: Vec<u8> = (0..4 * 37 + 3).map(|i| (i * 7) as u8).collect();
        let h = pixel_hash(&base);
        for i in 0..base.len() {
            let mut changed = base.clone();
            changed[i] ^= 1;
            assert_ne!(pixel_hash(&changed), h, "byte {i}");
        }
        assert_ne!(pixel_hash(&base[..base.len() - 4]), h);
    }
}
