//! When a window's buffer becomes a frame: glutSwapBuffers, the end of a
//! single-buffered display, and drawing outside display callbacks.

use std::sync::atomic::{AtomicBool, Ordering};

use super::state::Glut;
use super::{GlutResult, frames};
use crate::client::api;

/// Whether the program's own code may have run since the current window was
/// last hashed: a callback, or the program between GLUT's main-loop calls.
/// Without it, the pixels cannot have changed, and checking for drawing
/// outside display callbacks (a glFinish and a digest of the whole buffer)
/// is skipped.
static PROGRAM_RAN: AtomicBool = AtomicBool::new(true);

/// The program's code runs (or ran) outside GLUT: see [`PROGRAM_RAN`].
pub fn note_program_code() {
    PROGRAM_RAN.store(true, Ordering::Relaxed);
}

/// The current window was just captured after the last program code ran.
pub fn forget_program_code() {
    PROGRAM_RAN.store(false, Ordering::Relaxed);
}

impl Glut {
    /// A frame: the whole buffer of window `id`, after glFinish.
    pub fn capture(&mut self, id: i32) {
        if !self.set_current(id) {
            return;
        }
        frames::own_flush(|| api().finish());
        api().end_frame();
        let at_ms = self.clock.now();
        let w = self.windows.get_mut(&id).expect("set_current found it");
        let (width, height) = w.surface.size();
        let hash = w.surface.with_pixels(api(), |pixels| {
            frames::record(width, height, pixels, at_ms);
            pixel_hash(pixels)
        });
        if let Some(hash) = hash {
            w.last_frame_hash = hash;
        }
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
        // A glFlush/glFinish is the program's code too (take_flush below).
        if !PROGRAM_RAN.swap(false, Ordering::Relaxed) {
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
        let at_ms = self.clock.now();
        let w = self.windows.get_mut(&id).expect("checked above");
        let (width, height) = w.surface.size();
        let last = w.last_frame_hash;
        let recorded = w.surface.with_pixels(api(), |pixels| {
            let hash = pixel_hash(pixels);
            let changed = flushed || hash != last;
            if changed {
                frames::record(width, height, pixels, at_ms);
            }
            changed.then_some(hash)
        });
        if let Some(hash) = recorded.flatten() {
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
    let word = |b: &[u8]| u64::from_le_bytes(b.try_into().expect("8 bytes"));
    let blocks = pixels.chunks_exact(32);
    let tail = blocks.remainder();
    let mut lanes = [pixels.len() as u64, 1, 2, 3];
    for block in blocks {
        for (lane, w) in lanes.iter_mut().zip(block.chunks_exact(8)) {
            *lane = hash_step(*lane, word(w));
        }
    }
    hash_finish(lanes, tail)
}

/// [`pixel_hash`] of `pixels` pixels that are all `rgba`, without the
/// buffer: a new window's digest, before anything has touched its pages.
pub fn filled_hash(pixels: usize, rgba: [u8; 4]) -> u64 {
    let pixel = u64::from(u32::from_le_bytes(rgba));
    let word = pixel | pixel << 32;
    let mut lanes = [(pixels * 4) as u64, 1, 2, 3];
    // 8 pixels a block; what is left over is whole pixels.
    for _ in 0..pixels / 8 {
        for lane in &mut lanes {
            *lane = hash_step(*lane, word);
        }
    }
    hash_finish(lanes, &rgba.repeat(pixels % 8))
}

#[inline(always)]
fn hash_step(h: u64, word: u64) -> u64 {
    const K: u64 = 0x517c_c1b7_2722_0a95;
    (h.rotate_left(5) ^ word).wrapping_mul(K)
}

/// The lanes folded, then the bytes after the last whole block.
fn hash_finish(lanes: [u64; 4], tail: &[u8]) -> u64 {
    let mut h = lanes.into_iter().fold(0, hash_step);
    for &b in tail {
        h = hash_step(h, u64::from(b));
    }
    h
}

#[cfg(test)]
mod tests {
    use super::{filled_hash, pixel_hash};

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

    #[test]
    fn a_filled_buffer_hashes_as_its_pixels_do() {
        for rgba in [[0, 0, 0, 255], [0; 4], [1, 2, 3, 4]] {
            for pixels in [0, 1, 7, 8, 9, 250_000] {
                let buffer = rgba.repeat(pixels);
                assert_eq!(filled_hash(pixels, rgba), pixel_hash(&buffer), "{pixels} of {rgba:?}");
            }
        }
    }
}
