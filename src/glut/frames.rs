//! Frames: what the windows presented, numbered from 1 across all windows,
//! and the PNG files written for the selected ones (`SOFTGL_FRAMES`).
//!
//! Frames selected by number (`first`, `all`, lists) are written as they
//! are drawn; `last` is kept in memory and written when the session ends
//! (glutMainLoop returning, or the process exiting: an atexit handler covers
//! programs that call exit() from a callback).
//!
//! An output ending in `.gif` or `.apng` is one animated file of every
//! frame (or those `SOFTGL_FRAMES` lists), and `SOFTGL_SHEET` names a PNG
//! contact sheet of the frames; both are kept in memory, up to
//! [`KEEP_LIMIT`] bytes, and written when the session ends (`animation`).
//! `SOFTGL_ANIMATION` names a second animated file of every presented
//! frame, written beside the PNG frames (so that `softgl grade` can compare
//! the PNGs and still show the animation).

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use super::animation::{self, Format, Timed};
use super::config::{FrameSelection, frame_path};

/// The most pixel bytes kept for an animation or a contact sheet; frames
/// beyond it are left out (with a message), so that a program drawing
/// without end cannot use up the memory.
pub const KEEP_LIMIT: usize = 512 << 20;

/// A copy of a window's colour buffer, bottom row first (as OSMesa lays out
/// its buffer): RGBA bytes, or RGB when the frame only goes to a PNG without
/// alpha (converted as it is copied, so that the PNG writer passes its rows
/// on as they are).
pub struct Frame {
    pub number: u32,
    pub width: u32,
    pub height: u32,
    /// 4 (RGBA) or 3 (RGB).
    pub channels: usize,
    pub pixels: Vec<u8>,
}

struct Recorder {
    selection: FrameSelection,
    pattern: String,
    alpha: bool,
    verbose: bool,
    count: u32,
    last: Option<Frame>,
    last_written: Option<u32>,
    /// `Some` when the output is one animated file.
    animation: Option<Format>,
    /// Where the contact sheet goes (`SOFTGL_SHEET`).
    sheet: Option<String>,
    /// The animated file written beside the PNGs (`SOFTGL_ANIMATION`).
    side_animation: Option<(Format, String)>,
    /// The frames of the animation or the sheet, with their times.
    kept: Vec<Timed>,
    kept_bytes: usize,
    kept_full: bool,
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
    animation: None,
    sheet: None,
    side_animation: None,
    kept: Vec::new(),
    kept_bytes: 0,
    kept_full: false,
    abandoned: false,
    write_failed: false,
    reported: false,
});

/// Set by the GL when the program calls glFlush/glFinish (see [`note_flush`]).
static FLUSHED: AtomicBool = AtomicBool::new(false);

fn recorder() -> std::sync::MutexGuard<'static, Recorder> {
    RECORDER.lock().unwrap_or_else(|e| e.into_inner())
}

/// Where the frames go, as the environment says; read by glutInit.
pub struct Destination {
    pub selection: FrameSelection,
    pub output: Option<String>,
    pub sheet: Option<String>,
    /// `SOFTGL_ANIMATION`: checked to end in `.gif` or `.apng`.
    pub animation: Option<String>,
    pub alpha: bool,
    pub verbose: bool,
}

/// Sets where and which frames go; called by glutInit.
pub fn configure(d: Destination, program: &str) {
    let Destination {
        selection,
        output,
        sheet,
        animation,
        alpha,
        verbose,
    } = d;
    let mut r = recorder();
    r.pattern = output.unwrap_or_else(|| {
        let base = program.rsplit('/').next().filter(|b| !b.is_empty()).unwrap_or("softgl");
        format!("{base}.png")
    });
    r.animation = Format::of(&r.pattern);
    // an animation holds every frame unless a list or `first` says otherwise
    r.selection = match (r.animation, selection) {
        (Some(_), FrameSelection::Last) => FrameSelection::All,
        (_, s) => s,
    };
    r.sheet = sheet;
    r.side_animation = animation.and_then(|path| Some((Format::of(&path)?, path)));
    r.alpha = alpha;
    r.verbose = verbose;
}

/// The number of frames presented so far.
pub fn count() -> u32 {
    recorder().count
}

/// Records a presented frame (the window's whole buffer), presented at
/// `at_ms` on the virtual clock.
pub fn record(width: i32, height: i32, rgba: &[u8], at_ms: u64) {
    let mut r = recorder();
    if r.abandoned || width <= 0 || height <= 0 {
        return;
    }
    let len = width as usize * height as usize * 4;
    let Some(pixels) = rgba.get(..len) else {
        return;
    };
    r.count += 1;
    // The last frame's buffer is reused (only an animation or a sheet keeps
    // more than one frame, as copies), so a long run does not map fresh
    // memory for every frame.
    let mut copy = r.last.take().map(|last| last.pixels).unwrap_or_default();
    copy.clear();
    let keeps = r.animation.is_some() || r.sheet.is_some() || r.side_animation.is_some();
    let channels = if r.alpha || keeps { 4 } else { 3 };
    if channels == 4 {
        copy.extend_from_slice(pixels);
    } else {
        let n = len / 4 * 3;
        if copy.capacity() < n {
            // A zeroed block is not written (a fresh mapping reads as zeros).
            copy = vec![0; n];
        }
        copy.resize(n, 0);
        rgba_to_rgb(pixels, &mut copy);
    }
    let frame = Frame {
        number: r.count,
        width: width as u32,
        height: height as u32,
        channels,
        pixels: copy,
    };
    let selected = r.selection.selects(frame.number);
    if r.animation.is_some() {
        if selected {
            keep(&mut r, &frame, at_ms);
        }
        return;
    }
    if r.sheet.is_some() || r.side_animation.is_some() {
        keep(&mut r, &frame, at_ms);
    }
    if selected {
        let several = r.selection.several();
        write(&mut r, &frame, several);
    }
    r.last = Some(frame);
}

/// Keeps a copy of the frame for the animation or the sheet, within
/// [`KEEP_LIMIT`].
fn keep(r: &mut Recorder, frame: &Frame, at_ms: u64) {
    if r.kept_bytes + frame.pixels.len() > KEEP_LIMIT {
        if !r.kept_full {
            r.kept_full = true;
            eprintln!(
                "softgl: kept {} frames for the animation or contact sheet ({} MiB); frame {} and later are left out",
                r.kept.len(),
                KEEP_LIMIT >> 20,
                frame.number
            );
        }
        return;
    }
    r.kept_bytes += frame.pixels.len();
    r.kept.push(Timed {
        frame: Frame {
            number: frame.number,
            width: frame.width,
            height: frame.height,
            channels: frame.channels,
            pixels: frame.pixels.clone(),
        },
        at_ms,
    });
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
    write_kept(&mut r);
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

/// GLUT's own glFlush or glFinish is running (see [`own_flush`]).
static OWN_FLUSH: AtomicBool = AtomicBool::new(false);

/// Whether the flush now running is GLUT's own (GLUT may hold its state
/// lock then, so the flush must not look at GLUT state).
pub fn in_own_flush() -> bool {
    OWN_FLUSH.load(Ordering::Relaxed)
}

/// Runs GLUT's own glFlush or glFinish (`call`) so that it does not count as
/// the program's: softgl's GL reports every flush here.
pub fn own_flush(call: impl FnOnce()) {
    let program_flushed = take_flush();
    let nested = OWN_FLUSH.swap(true, Ordering::Relaxed);
    call();
    OWN_FLUSH.store(nested, Ordering::Relaxed);
    take_flush();
    if program_flushed {
        note_flush();
    }
}

/// Writes the animation and the contact sheet (once: the frames are
/// dropped after).
fn write_kept(r: &mut Recorder) {
    let kept = std::mem::take(&mut r.kept);
    if kept.is_empty() {
        return;
    }
    let animated = match (r.animation, &r.side_animation) {
        (Some(format), _) => Some((format, r.pattern.clone())),
        (None, side) => side.clone(),
    };
    if let Some((format, path)) = animated {
        match animation::write(format, &kept, r.alpha, &path) {
            Ok(()) if r.verbose => eprintln!("softgl: wrote {path} ({} frames)", kept.len()),
            Ok(()) => {}
            Err(e) => {
                r.write_failed = true;
                eprintln!("softgl: cannot write the animation {path}: {e}");
            }
        }
    }
    if let Some(path) = r.sheet.clone() {
        let frames: Vec<Frame> = kept.into_iter().map(|t| t.frame).collect();
        match animation::write_sheet(&frames, &path) {
            Ok(()) if r.verbose => eprintln!("softgl: wrote the contact sheet {path} ({} frames)", frames.len()),
            Ok(()) => {}
            Err(e) => {
                r.write_failed = true;
                eprintln!("softgl: cannot write the contact sheet {path}: {e}");
            }
        }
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

/// The frame as PNG bytes' source: rows top first, RGB or RGBA (alpha 255
/// for a frame kept as RGB).
pub fn top_down_pixels(frame: &Frame, alpha: bool) -> Vec<u8> {
    let w = frame.width as usize;
    let channels = if alpha { 4 } else { 3 };
    let mut out = Vec::with_capacity(w * frame.height as usize * channels);
    for row in frame.pixels.chunks_exact(w * frame.channels).rev() {
        match (frame.channels, channels) {
            (from, to) if from == to => out.extend_from_slice(row),
            (4, _) => {
                let start = out.len();
                out.resize(start + w * 3, 0);
                rgba_to_rgb(row, &mut out[start..]);
            }
            _ => out.extend(row.chunks_exact(3).flat_map(|px| [px[0], px[1], px[2], 255])),
        }
    }
    out
}

/// RGBA pixels to RGB, four pixels (16 bytes, two words) at a time into 12:
/// the frame of a PNG without alpha goes through here once (5 instructions
/// a pixel, against 6 for a copy of 3 bytes at a time).
pub fn rgba_to_rgb(rgba: &[u8], rgb: &mut [u8]) {
    let (from, from_rest) = rgba.as_chunks::<16>();
    let (to, to_rest) = rgb.as_chunks_mut::<12>();
    for (s, d) in from.iter().zip(to.iter_mut()) {
        // r0 g0 b0 a0 r1 g1 b1 a1 | r2 g2 b2 a2 r3 g3 b3 a3
        let q0 = u64::from_le_bytes([s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]]);
        let q1 = u64::from_le_bytes([s[8], s[9], s[10], s[11], s[12], s[13], s[14], s[15]]);
        // r0 g0 b0 r1 g1 b1 r2 g2 | b2 r3 g3 b3
        let lo = (q0 & 0xff_ffff | (q0 >> 8) & 0xffff_ff00_0000 | q1 << 48).to_le_bytes();
        let hi = (((q1 >> 16) & 0xff) as u32 | ((q1 >> 24) as u32 & 0xffff_ff00)).to_le_bytes();
        *d = [
            lo[0], lo[1], lo[2], lo[3], lo[4], lo[5], lo[6], lo[7], hi[0], hi[1], hi[2], hi[3],
        ];
    }
    for (s, d) in from_rest.chunks_exact(4).zip(to_rest.chunks_exact_mut(3)) {
        d.copy_from_slice(&s[..3]);
    }
}

/// Writes the frame as PNG, row by row from the top (no flipped copy of the
/// frame) with the png crate's fastest setting: fdeflate's fast compression
/// after the `Up` filter on every row. Writing the PNG is a good part of a
/// course program's time from start to PNG, and choosing a filter per row
/// (`Compression::Fast`'s adaptive filter) cost sphere.c 2.1 M of its 7.7 M
/// instructions of PNG; the file is about an eighth larger (68 178 bytes
/// instead of 59 979), the pixels the same.
fn encode_png(frame: &Frame, alpha: bool, path: &str) -> Result<(), String> {
    use std::io::Write;
    let err = |e: png::EncodingError| e.to_string();
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), frame.width, frame.height);
    encoder.set_color(if alpha {
        png::ColorType::Rgba
    } else {
        png::ColorType::Rgb
    });
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fastest);
    let mut writer = encoder.write_header().map_err(err)?;
    let mut stream = writer.stream_writer().map_err(err)?;
    let w = frame.width as usize;
    // One row at a time; RGBA rows of a PNG without alpha (a frame also
    // kept for an animation) are converted into a buffer of the row's size.
    let convert = !alpha && frame.channels == 4;
    let mut rgb = vec![0; if convert { w * 3 } else { 0 }];
    for row in frame.pixels.chunks_exact(w * frame.channels).rev() {
        let bytes = if convert {
            rgba_to_rgb(row, &mut rgb);
            &rgb[..]
        } else {
            row
        };
        stream.write_all(bytes).map_err(|e| e.to_string())?;
    }
    stream.finish().map_err(err)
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
            channels: 4,
            pixels: vec![255, 0, 0, 10, 0, 255, 0, 20],
        };
        assert_eq!(top_down_pixels(&frame, false), vec![0, 255, 0, 255, 0, 0]);
        assert_eq!(top_down_pixels(&frame, true), vec![0, 255, 0, 20, 255, 0, 0, 10]);
        let rgb = Frame {
            channels: 3,
            pixels: vec![255, 0, 0, 0, 255, 0],
            ..frame
        };
        assert_eq!(top_down_pixels(&rgb, false), vec![0, 255, 0, 255, 0, 0]);
        assert_eq!(top_down_pixels(&rgb, true), vec![0, 255, 0, 255, 255, 0, 0, 255]);
    }

    #[test]
    fn rgba_to_rgb_drops_every_fourth_byte() {
        for pixels in 0..11 {
            let rgba: Vec<u8> = (0..pixels * 4).map(|i| (i * 37 + 1) as u8).collect();
            let want: Vec<u8> = rgba.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
            let mut got = vec![0; pixels * 3];
            rgba_to_rgb(&rgba, &mut got);
            assert_eq!(got, want, "{pixels} pixels");
        }
    }
}
