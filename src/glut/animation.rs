//! Animated output: the selected frames in one GIF or APNG file, each shown
//! for as long as the virtual clock says it was on screen; and the contact
//! sheet, a grid of small copies of the frames in one PNG.

use image::{ImageEncoder, RgbaImage};

use super::frames::{Frame, top_down_pixels};

/// How long a frame is shown when the clock did not move before the next
/// one (frames drawn for key presses at one instant) and for the last one.
pub const DEFAULT_MS: u32 = 100;

/// The animated formats, chosen by the output's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Gif,
    Apng,
}

impl Format {
    pub fn of(path: &str) -> Option<Format> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".gif") {
            Some(Format::Gif)
        } else if lower.ends_with(".apng") {
            Some(Format::Apng)
        } else {
            None
        }
    }
}

/// A frame and the virtual time (ms since glutInit) it was presented at.
pub struct Timed {
    pub frame: Frame,
    pub at_ms: u64,
}

/// How long each frame is shown: until the next one, or [`DEFAULT_MS`]
/// when that is no time at all.
pub fn durations(times: &[u64]) -> Vec<u32> {
    (0..times.len())
        .map(|i| match times.get(i + 1) {
            Some(&next) if next > times[i] => u32::try_from(next - times[i]).unwrap_or(u32::MAX),
            _ => DEFAULT_MS,
        })
        .collect()
}

/// The frame as a top-down RGBA canvas of `width`×`height`: frames of
/// another size (the window was reshaped) are cropped or padded with black.
fn canvas(frame: &Frame, width: u32, height: u32) -> RgbaImage {
    let pixels = top_down_pixels(frame, true);
    let own = RgbaImage::from_raw(frame.width, frame.height, pixels).expect("the size matches the pixels");
    if (frame.width, frame.height) == (width, height) {
        return own;
    }
    let mut out = RgbaImage::from_pixel(width, height, image::Rgba([0, 0, 0, 255]));
    image::imageops::replace(&mut out, &own, 0, 0);
    out
}

/// Writes `frames` as one animated file, looping forever.
pub fn write(format: Format, frames: &[Timed], alpha: bool, path: &str) -> Result<(), String> {
    let first = frames.first().ok_or("no frame to write")?;
    let (width, height) = (first.frame.width, first.frame.height);
    let times: Vec<u64> = frames.iter().map(|t| t.at_ms).collect();
    let delays = durations(&times);
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let out = std::io::BufWriter::new(file);
    match format {
        Format::Gif => {
            let mut encoder = image::codecs::gif::GifEncoder::new(out);
            encoder
                .set_repeat(image::codecs::gif::Repeat::Infinite)
                .map_err(|e| e.to_string())?;
            for (t, ms) in frames.iter().zip(delays) {
                let mut img = canvas(&t.frame, width, height);
                // GIF has no partial transparency: frames are opaque
                for p in img.pixels_mut() {
                    p.0[3] = 255;
                }
                let delay = image::Delay::from_numer_denom_ms(ms, 1);
                encoder
                    .encode_frame(image::Frame::from_parts(img, 0, 0, delay))
                    .map_err(|e| e.to_string())?;
            }
            Ok(())
        }
        Format::Apng => {
            let mut encoder = png::Encoder::new(out, width, height);
            encoder.set_color(if alpha {
                png::ColorType::Rgba
            } else {
                png::ColorType::Rgb
            });
            encoder.set_depth(png::BitDepth::Eight);
            let count = u32::try_from(frames.len()).map_err(|_| "too many frames")?;
            encoder.set_animated(count, 0).map_err(|e| e.to_string())?;
            let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
            for (t, ms) in frames.iter().zip(delays) {
                let img = canvas(&t.frame, width, height);
                let data: Vec<u8> = if alpha {
                    img.into_raw()
                } else {
                    img.pixels().flat_map(|p| [p.0[0], p.0[1], p.0[2]]).collect()
                };
                // the delay is a fraction of a second with 16-bit parts
                let (num, den) = match u16::try_from(ms) {
                    Ok(ms) => (ms, 1000),
                    Err(_) => (u16::try_from(ms / 1000).unwrap_or(u16::MAX), 1),
                };
                writer.set_frame_delay(num, den).map_err(|e| e.to_string())?;
                writer.write_image_data(&data).map_err(|e| e.to_string())?;
            }
            writer.finish().map_err(|e| e.to_string())
        }
    }
}

/// Thumbnails on the contact sheet are at most this wide and high.
pub const SHEET_CELL: u32 = 160;
const SHEET_GAP: u32 = 4;

/// Writes a PNG with every frame, shrunk to fit a [`SHEET_CELL`] square, in
/// rows of up to ⌈√n⌉, in the order drawn, on a grey ground.
pub fn write_sheet(frames: &[Frame], path: &str) -> Result<(), String> {
    let n = frames.len() as u32;
    if n == 0 {
        return Err("no frame to show".into());
    }
    let thumbs: Vec<RgbaImage> = frames
        .iter()
        .map(|frame| {
            let img = canvas(frame, frame.width, frame.height);
            let scale = (f64::from(SHEET_CELL) / f64::from(frame.width.max(frame.height))).min(1.0);
            let w = ((f64::from(frame.width) * scale).round() as u32).max(1);
            let h = ((f64::from(frame.height) * scale).round() as u32).max(1);
            if (w, h) == (frame.width, frame.height) {
                img
            } else {
                image::imageops::thumbnail(&img, w, h)
            }
        })
        .collect();
    // cells as large as the largest thumbnail
    let cell_w = thumbs.iter().map(RgbaImage::width).max().unwrap_or(1);
    let cell_h = thumbs.iter().map(RgbaImage::height).max().unwrap_or(1);
    let columns = (1..=n).find(|c| c * c >= n).unwrap_or(n);
    let rows = n.div_ceil(columns);
    let mut sheet = RgbaImage::from_pixel(
        columns * cell_w + (columns + 1) * SHEET_GAP,
        rows * cell_h + (rows + 1) * SHEET_GAP,
        image::Rgba([96, 96, 96, 255]),
    );
    for (i, small) in thumbs.iter().enumerate() {
        let (col, row) = (i as u32 % columns, i as u32 / columns);
        let x = SHEET_GAP + col * (cell_w + SHEET_GAP);
        let y = SHEET_GAP + row * (cell_h + SHEET_GAP);
        image::imageops::replace(&mut sheet, small, i64::from(x), i64::from(y));
    }
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    image::codecs::png::PngEncoder::new(std::io::BufWriter::new(file))
        .write_image(
            sheet.as_raw(),
            sheet.width(),
            sheet.height(),
            image::ExtendedColorType::Rgba8,
        )
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_last_until_the_next() {
        assert_eq!(durations(&[0, 40, 40, 100]), vec![40, DEFAULT_MS, 60, DEFAULT_MS]);
        assert_eq!(durations(&[]), Vec::<u32>::new());
    }

    #[test]
    fn formats_by_extension() {
        assert_eq!(Format::of("out/a.GIF"), Some(Format::Gif));
        assert_eq!(Format::of("a.apng"), Some(Format::Apng));
        assert_eq!(Format::of("a.png"), None);
    }
}
