//! Frames: what the windows presented, numbered from 1 across all windows,
//! and the PNG files written for the selected ones (`SOFTGL_FRAMES`).
//!
//! Frames selected by number (`first`, `all`, lists) are written as they
//! are drawn; `last` is kept in memory and written when the session ends
//! (glutMainLoop returning, or the process exiting: an atexit handler covers
//! programs that call exit() from a callback).

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use super::config::{FrameSelection, frame_path};

/// A copy of a window's colour buffer: RGBA bytes, bottom row first (as
/// OSMesa lays out its buffer).
pub struct Frame {
    pub number: u32,
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

struct Recorder {
    selection: FrameSelection,
    pattern: String,
    alpha: bool,
    verbose: bool,
    count: u32,
    last: Option<Frame>,
    last_written: Option<u32>,
    /// The run is being abandoned (bad event script): write nothing more.
    abandoned: bool,
    write_failed: bool,
    reported: bool,
}

static RECORDER: Mutex<Recorder> = Mutex::new(Recorder {
    selection: FrameSelection::Last,
    pattern: String::new(),
    alpha: false,
    verbose: false,
    count: 0,
    last: None,
    last_written: None,
    abandoned: false,
    write_failed: false,
    reported: false,
});

/// Set by the GL when the program calls glFlush/glFinish (see [`note_flush`]).
static FLUSHED: AtomicBool = AtomicBool::new(false);

fn recorder() -> std::sync::MutexGuard<'static, Recorder> {
    RECORDER.lock().unwrap_or_else(|e| e.into_inner())
}

/// Sets where and which frames go; called by glutInit.
pub fn configure(selection: FrameSelection, output: Option<String>, program: &str, alpha: bool, verbose: bool) {
    let mut r = recorder();
    r.selection = selection;
    r.pattern = output.unwrap_or_else(|| {
        let base = program.rsplit('/').next().filter(|b| !b.is_empty()).unwrap_or("softgl");
        format!("{base}.png")
    });
    r.alpha = alpha;
    r.verbose = verbose;
}

/// The number of frames presented so far.
pub fn count() -> u32 {
    recorder().count
}

/// Records a presented frame (the window's whole buffer).
pub fn record(width: i32, height: i32, rgba: &[u8]) {
    let mut r = recorder();
    if r.abandoned || width <= 0 || height <= 0 {
        return;
    }
    let len = width as usize * height as usize * 4;
    let Some(pixels) = rgba.get(..len) else {
        return;
    };
    r.count += 1;
    let frame = Frame {
        number: r.count,
        width: width as u32,
        height: height as u32,
        rgba: pixels.to_vec(),
    };
    if r.selection.selects(frame.number) {
        let several = r.selection.several();
        write(&mut r, &frame, several);
    }
    r.last = Some(frame);
}

/// Writes what is still unwritten (`last`) and reports selected frames that
/// never came. Safe to call more than once.
pub fn finish() {
    // The atexit handler may run while a frame is being recorded on another
    // thread; never wait for the lock there.
    let mut r = match RECORDER.try_lock() {
        Ok(r) => r,
        Err(std::sync::TryLockError::Poisoned(e)) => e.into_inner(),
        Err(std::sync::TryLockError::WouldBlock) => return,
    };
    if r.abandoned || r.pattern.is_empty() {
        return;
    }
    if r.selection == FrameSelection::Last
        && let Some(last) = r.last.take()
    {
        if r.last_written != Some(last.number) {
            write(&mut r, &last, false);
            r.last_written = Some(last.number);
        }
        r.last = Some(last);
    }
    if !r.reported {
        r.reported = true;
        if r.count == 0 {
            eprintln!("softgl: the program presented no frame, so no PNG was written");
        } else if let Some(h) = r.selection.highest()
            && h > r.count
        {
            eprintln!(
                "softgl: SOFTGL_FRAMES asked for frame {h}, but the program presented only {} frame(s)",
                r.count
            );
        }
    }
}

/// Whether every frame the selection names has been presented (`last` and
/// `all`: any frame will do, since the program decides which is last).
pub fn all_wanted_presented() -> bool {
    let r = recorder();
    match r.selection.highest() {
        Some(h) => r.count >= h,
        None => r.count > 0,
    }
}

/// Whether writing a PNG failed (GLUT's own exit then uses status 1).
pub fn write_failed() -> bool {
    recorder().write_failed
}

/// Drops every frame not yet written (the run ends with an error).
pub fn abandon() {
    recorder().abandoned = true;
}

/// Called by the GL's glFlush/glFinish: a single-buffered program that draws
/// outside its display callback ends a frame by flushing.
pub fn note_flush() {
    FLUSHED.store(true, Ordering::Relaxed);
}

/// Whether the program flushed since the last call.
pub fn take_flush() -> bool {
    FLUSHED.swap(false, Ordering::Relaxed)
}

/// Runs GLUT's own glFlush or glFinish (`call`) so that it does not count as
/// the program's: softgl's GL reports every flush here.
pub fn own_flush(call: impl FnOnce()) {
    let program_flushed = take_flush();
    call();
    take_flush();
    if program_flushed {
        note_flush();
    }
}

fn write(r: &mut Recorder, frame: &Frame, several: bool) {
    let path = frame_path(&r.pattern, frame.number, several);
    match encode_png(frame, r.alpha, &path) {
        Ok(()) => {
            if r.verbose {
                eprintln!(
                    "softgl: wrote {path} (frame {}, {}x{})",
                    frame.number, frame.width, frame.height
                );
            }
        }
        Err(e) => {
            r.write_failed = true;
            eprintln!("softgl: cannot write frame {} to {path}: {e}", frame.number);
        }
    }
}

/// The frame as PNG bytes' source: rows top first, RGB or RGBA.
pub fn top_down_pixels(frame: &Frame, alpha: bool) -> Vec<u8> {
    let w = frame.width as usize;
    let channels = if alpha { 4 } else { 3 };
    let mut out = Vec::with_capacity(w * frame.height as usize * channels);
    for row in frame.rgba.chunks_exact(w * 4).rev() {
        if alpha {
            out.extend_from_slice(row);
        } else {
            for px in row.chunks_exact(4) {
                out.extend_from_slice(&px[..3]);
            }
        }
    }
    out
}

fn encode_png(frame: &Frame, alpha: bool, path: &str) -> Result<(), String> {
    use image::ImageEncoder;
    let pixels = top_down_pixels(frame, alpha);
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let encoder = image::codecs::png::PngEncoder::new(std::io::BufWriter::new(file));
    let color = if alpha {
        image::ExtendedColorType::Rgba8
    } else {
        image::ExtendedColorType::Rgb8
    };
    encoder
        .write_image(&pixels, frame.width, frame.height, color)
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_flipped_and_alpha_dropped() {
        // 1x2: bottom row red, top row green.
        let frame = Frame {
            number: 1,
            width: 1,
            height: 2,
            rgba: vec![255, 0, 0, 10, 0, 255, 0, 20],
        };
        assert_eq!(top_down_pixels(&frame, false), vec![0, 255, 0, 255, 0, 0]);
        assert_eq!(top_down_pixels(&frame, true), vec![0, 255, 0, 20, 255, 0, 0, 10]);
    }
}
