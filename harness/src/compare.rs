//! Image comparison: per-pixel metrics between two renderings, and a heat map
//! that shows where they differ.
//!
//! Everything that compares images in softgl goes through here: the
//! `softgl diff` tool, the conformance tests against Mesa and the golden-image
//! tests. Images are [`image::RgbaImage`]s; [`read_image`] loads PNG and the
//! binary netpbm formats the C test programs write (PAM `P7` with RGBA or RGB
//! tuples, and PPM `P6`).
//!
//! Differences are measured per channel in 8-bit steps. By default only red,
//! green and blue are compared (a window shows no alpha); [`Options::alpha`]
//! includes the alpha channel.

use std::fmt;
use std::path::Path;

pub use image::RgbaImage;

/// Which channels take part in a comparison.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Compare the alpha channel too (default: red, green and blue only).
    pub alpha: bool,
}

impl Options {
    /// Red, green, blue and alpha.
    pub fn with_alpha() -> Options {
        Options { alpha: true }
    }

    fn channels(self) -> usize {
        if self.alpha { 4 } else { 3 }
    }
}

/// Why two images could not be compared.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CompareError {
    /// The images have different sizes (width, height of each).
    SizeMismatch { reference: (u32, u32), other: (u32, u32) },
}

impl fmt::Display for CompareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompareError::SizeMismatch { reference, other } => write!(
                f,
                "image sizes differ: reference is {}x{}, the other is {}x{}",
                reference.0, reference.1, other.0, other.1
            ),
        }
    }
}

impl std::error::Error for CompareError {}

/// How far one image is from another.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// Number of pixels compared (width × height).
    pub pixels: u64,
    /// Pixels where any compared channel differs at all.
    pub differing: u64,
    /// Pixels where some channel differs by more than 2/255.
    pub over_2: u64,
    /// Pixels where some channel differs by more than 16/255.
    pub over_16: u64,
    /// The largest difference of any channel of any pixel (0..=255).
    pub max_diff: u8,
    /// Mean absolute channel difference over all compared channels, in 1/255 steps.
    pub mean_abs_diff: f64,
    /// Peak signal-to-noise ratio in dB over the compared channels; infinite when equal.
    pub psnr: f64,
}

impl Metrics {
    fn share(&self, count: u64) -> f64 {
        if self.pixels == 0 {
            0.0
        } else {
            count as f64 / self.pixels as f64
        }
    }

    /// Share (0..=1) of pixels that differ at all.
    pub fn share_differing(&self) -> f64 {
        self.share(self.differing)
    }

    /// Share (0..=1) of pixels with a channel more than 2/255 off.
    pub fn share_over_2(&self) -> f64 {
        self.share(self.over_2)
    }

    /// Share (0..=1) of pixels with a channel more than 16/255 off.
    pub fn share_over_16(&self) -> f64 {
        self.share(self.over_16)
    }

    /// True when every compared channel of every pixel is equal.
    pub fn identical(&self) -> bool {
        self.differing == 0
    }
}

impl fmt::Display for Metrics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} px, differing {} ({:.3}%), >2: {} ({:.3}%), >16: {} ({:.3}%), max {}, mean {:.4}, PSNR {}",
            self.pixels,
            self.differing,
            100.0 * self.share_differing(),
            self.over_2,
            100.0 * self.share_over_2(),
            self.over_16,
            100.0 * self.share_over_16(),
            self.max_diff,
            self.mean_abs_diff,
            format_psnr(self.psnr)
        )
    }
}

/// PSNR as text: `inf` for identical images, else dB with two decimals.
pub fn format_psnr(psnr: f64) -> String {
    if psnr.is_infinite() {
        "inf".to_string()
    } else {
        format!("{psnr:.2}")
    }
}

fn check_sizes(reference: &RgbaImage, other: &RgbaImage) -> Result<(), CompareError> {
    if reference.dimensions() != other.dimensions() {
        return Err(CompareError::SizeMismatch {
            reference: reference.dimensions(),
            other: other.dimensions(),
        });
    }
    Ok(())
}

/// The largest compared-channel difference of one pixel.
fn pixel_diff(a: &image::Rgba<u8>, b: &image::Rgba<u8>, channels: usize) -> u8 {
    (0..channels).map(|c| a.0[c].abs_diff(b.0[c])).max().unwrap_or(0)
}

/// Compares `other` against `reference`.
pub fn compare(reference: &RgbaImage, other: &RgbaImage, options: Options) -> Result<Metrics, CompareError> {
    check_sizes(reference, other)?;
    let channels = options.channels();
    let mut m = Metrics {
        pixels: u64::from(reference.width()) * u64::from(reference.height()),
        differing: 0,
        over_2: 0,
        over_16: 0,
        max_diff: 0,
        mean_abs_diff: 0.0,
        psnr: f64::INFINITY,
    };
    let mut sum_abs: u64 = 0;
    let mut sum_sq: u64 = 0;
    for (a, b) in reference.pixels().zip(other.pixels()) {
        let mut worst = 0u8;
        for c in 0..channels {
            let d = a.0[c].abs_diff(b.0[c]);
            worst = worst.max(d);
            sum_abs += u64::from(d);
            sum_sq += u64::from(d) * u64::from(d);
        }
        if worst > 0 {
            m.differing += 1;
        }
        if worst > 2 {
            m.over_2 += 1;
        }
        if worst > 16 {
            m.over_16 += 1;
        }
        m.max_diff = m.max_diff.max(worst);
    }
    let samples = m.pixels * channels as u64;
    if samples > 0 {
        m.mean_abs_diff = sum_abs as f64 / samples as f64;
        if sum_sq > 0 {
            let mse = sum_sq as f64 / samples as f64;
            m.psnr = 10.0 * (255.0f64 * 255.0 / mse).log10();
        }
    }
    Ok(m)
}

/// How many pixels have each largest channel difference: `counts[d]` is the
/// number of pixels whose most different compared channel is `d` apart. It
/// answers "how many pixels are off by more than T" for any T, which is what
/// tolerances such as "at most 0.5% of pixels off by more than 2" ask.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Histogram {
    pub counts: [u64; 256],
}

impl Histogram {
    /// Pixels whose largest channel difference is more than `threshold`.
    pub fn over(&self, threshold: u8) -> u64 {
        self.counts[usize::from(threshold) + 1..].iter().sum()
    }

    /// All pixels counted.
    pub fn pixels(&self) -> u64 {
        self.counts.iter().sum()
    }
}

/// The [`Histogram`] of `other` against `reference`.
pub fn histogram(reference: &RgbaImage, other: &RgbaImage, options: Options) -> Result<Histogram, CompareError> {
    check_sizes(reference, other)?;
    let channels = options.channels();
    let mut counts = [0u64; 256];
    for (a, b) in reference.pixels().zip(other.pixels()) {
        counts[usize::from(pixel_diff(a, b, channels))] += 1;
    }
    Ok(Histogram { counts })
}

/// The heat-map colour for a pixel whose largest channel difference is `d`,
/// over a reference pixel of brightness `luma` (0..=255).
///
/// Equal pixels show the reference as a faint greyscale (at most 56/255), so
/// the picture stays recognisable. Differences of 1 or 2 are a flat mid grey,
/// 3..=16 run from blue to cyan, and larger ones from red (17) through orange
/// to yellow (255): anything warm is a real difference.
pub fn heat_colour(d: u8, luma: u8) -> [u8; 4] {
    match d {
        0 => {
            let g = (u16::from(luma) * 56 / 255) as u8;
            [g, g, g, 255]
        }
        1..=2 => [110, 110, 110, 255],
        3..=16 => {
            let t = u16::from(d - 3) * 255 / 13;
            [0, (60 + t * 195 / 255) as u8, 255, 255]
        }
        _ => {
            let t = u16::from(d - 17) * 255 / 238;
            [255, (t * 230 / 255) as u8, 0, 255]
        }
    }
}

fn luma(p: &image::Rgba<u8>) -> u8 {
    let [r, g, b, _] = p.0;
    ((u32::from(r) * 299 + u32::from(g) * 587 + u32::from(b) * 114) / 1000) as u8
}

/// A picture of where and how much `other` differs from `reference` (see
/// [`heat_colour`] for the colours).
pub fn heat_map(reference: &RgbaImage, other: &RgbaImage, options: Options) -> Result<RgbaImage, CompareError> {
    check_sizes(reference, other)?;
    let channels = options.channels();
    let mut out = RgbaImage::new(reference.width(), reference.height());
    for ((a, b), o) in reference.pixels().zip(other.pixels()).zip(out.pixels_mut()) {
        o.0 = heat_colour(pixel_diff(a, b, channels), luma(a));
    }
    Ok(out)
}

/// Why an image file could not be read.
#[derive(Debug)]
pub enum ReadError {
    Io(std::io::Error),
    /// The bytes are not an image in a format softgl reads, or are damaged.
    Format(String),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::Io(e) => write!(f, "{e}"),
            ReadError::Format(s) => write!(f, "{s}"),
        }
    }
}

impl std::error::Error for ReadError {}

impl From<std::io::Error> for ReadError {
    fn from(e: std::io::Error) -> ReadError {
        ReadError::Io(e)
    }
}

/// Reads a PNG, PAM (`P7`) or PPM (`P6`) file, recognised by its first bytes.
pub fn read_image(path: &Path) -> Result<RgbaImage, ReadError> {
    let bytes = std::fs::read(path)?;
    decode_image(&bytes).map_err(|e| match e {
        ReadError::Format(s) => ReadError::Format(format!("{}: {s}", path.display())),
        other => other,
    })
}

/// Decodes PNG, PAM (`P7`) or PPM (`P6`) bytes.
pub fn decode_image(bytes: &[u8]) -> Result<RgbaImage, ReadError> {
    if bytes.starts_with(b"\x89PNG") {
        let img = image::load_from_memory_with_format(bytes, image::ImageFormat::Png)
            .map_err(|e| ReadError::Format(format!("bad PNG: {e}")))?;
        Ok(img.to_rgba8())
    } else if bytes.starts_with(b"P7") || bytes.starts_with(b"P6") {
        decode_netpbm(bytes)
    } else {
        Err(ReadError::Format("not a PNG, PAM (P7) or PPM (P6) image".into()))
    }
}

/// Splits netpbm header text into tokens, skipping `#` comments, and returns
/// the tokens with the offset just past the last one.
struct HeaderReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> HeaderReader<'a> {
    fn skip_space_and_comments(&mut self) {
        while self.pos < self.bytes.len() {
            match self.bytes[self.pos] {
                b'#' => {
                    while self.pos < self.bytes.len() && self.bytes[self.pos] != b'\n' {
                        self.pos += 1;
                    }
                }
                c if c.is_ascii_whitespace() => self.pos += 1,
                _ => break,
            }
        }
    }

    fn token(&mut self) -> Option<&'a str> {
        self.skip_space_and_comments();
        let start = self.pos;
        while self.pos < self.bytes.len() && !self.bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        if start == self.pos {
            return None;
        }
        std::str::from_utf8(&self.bytes[start..self.pos]).ok()
    }

    fn number(&mut self, what: &str) -> Result<u32, ReadError> {
        let t = self
            .token()
            .ok_or_else(|| ReadError::Format(format!("missing {what}")))?;
        t.parse().map_err(|_| ReadError::Format(format!("bad {what} {t:?}")))
    }
}

fn decode_netpbm(bytes: &[u8]) -> Result<RgbaImage, ReadError> {
    let mut h = HeaderReader { bytes, pos: 2 };
    let (width, height, depth, maxval);
    if bytes.starts_with(b"P6") {
        width = h.number("width")?;
        height = h.number("height")?;
        maxval = h.number("maxval")?;
        depth = 3;
        // Exactly one whitespace byte separates the header from the pixels.
        h.pos += 1;
    } else {
        let (mut w, mut hh, mut d, mut m) = (None, None, None, None);
        loop {
            let key = h
                .token()
                .ok_or_else(|| ReadError::Format("PAM header has no ENDHDR".into()))?;
            match key {
                "WIDTH" => w = Some(h.number("WIDTH")?),
                "HEIGHT" => hh = Some(h.number("HEIGHT")?),
                "DEPTH" => d = Some(h.number("DEPTH")?),
                "MAXVAL" => m = Some(h.number("MAXVAL")?),
                "TUPLTYPE" => {
                    h.token();
                }
                "ENDHDR" => break,
                other => {
                    return Err(ReadError::Format(format!("unknown PAM header field {other:?}")));
                }
            }
        }
        // ENDHDR is followed by a single newline.
        h.pos += 1;
        let missing = |n: &str| ReadError::Format(format!("PAM header lacks {n}"));
        width = w.ok_or_else(|| missing("WIDTH"))?;
        height = hh.ok_or_else(|| missing("HEIGHT"))?;
        depth = d.ok_or_else(|| missing("DEPTH"))?;
        maxval = m.ok_or_else(|| missing("MAXVAL"))?;
    }
    if maxval != 255 {
        return Err(ReadError::Format(format!(
            "only 8-bit images are read (MAXVAL {maxval})"
        )));
    }
    if depth != 3 && depth != 4 {
        return Err(ReadError::Format(format!(
            "only RGB and RGBA images are read (DEPTH {depth})"
        )));
    }
    let need = width as usize * height as usize * depth as usize;
    let data = bytes.get(h.pos..h.pos + need).ok_or_else(|| {
        ReadError::Format(format!(
            "pixel data is short: {} bytes for {width}x{height}x{depth}",
            bytes.len().saturating_sub(h.pos)
        ))
    })?;
    let mut img = RgbaImage::new(width, height);
    for (px, src) in img.pixels_mut().zip(data.chunks_exact(depth as usize)) {
        px.0 = if depth == 4 {
            [src[0], src[1], src[2], src[3]]
        } else {
            [src[0], src[1], src[2], 255]
        };
    }
    Ok(img)
}

/// Encodes an image as a PAM (`P7`, RGB_ALPHA) file, the format the C test
/// programs write.
pub fn encode_pam(img: &RgbaImage) -> Vec<u8> {
    let mut out = format!(
        "P7\nWIDTH {}\nHEIGHT {}\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
        img.width(),
        img.height()
    )
    .into_bytes();
    out.extend_from_slice(img.as_raw());
    out
}

/// Writes an image as PNG (RGBA, or RGB when `alpha` is false).
pub fn write_png(img: &RgbaImage, path: &Path, alpha: bool) -> Result<(), image::ImageError> {
    if alpha {
        img.save_with_format(path, image::ImageFormat::Png)
    } else {
        image::DynamicImage::ImageRgba8(img.clone())
            .to_rgb8()
            .save_with_format(path, image::ImageFormat::Png)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solid(w: u32, h: u32, c: [u8; 4]) -> RgbaImage {
        RgbaImage::from_pixel(w, h, image::Rgba(c))
    }

    #[test]
    fn equal_images_have_no_difference_and_infinite_psnr() {
        let a = solid(4, 3, [10, 20, 30, 255]);
        let m = compare(&a, &a.clone(), Options::default()).unwrap();
        assert_eq!(m.pixels, 12);
        assert!(m.identical());
        assert_eq!(m.max_diff, 0);
        assert_eq!(m.mean_abs_diff, 0.0);
        assert!(m.psnr.is_infinite());
        assert_eq!(format_psnr(m.psnr), "inf");
    }

    #[test]
    fn counts_pixels_by_threshold() {
        let a = solid(4, 1, [100, 100, 100, 255]);
        let mut b = a.clone();
        b.put_pixel(0, 0, image::Rgba([101, 100, 100, 255])); // 1: differs only
        b.put_pixel(1, 0, image::Rgba([100, 103, 100, 255])); // 3: > 2
        b.put_pixel(2, 0, image::Rgba([100, 100, 117, 255])); // 17: > 16
        let m = compare(&a, &b, Options::default()).unwrap();
        assert_eq!(m.differing, 3);
        assert_eq!(m.over_2, 2);
        assert_eq!(m.over_16, 1);
        assert_eq!(m.max_diff, 17);
        assert!((m.share_over_2() - 0.5).abs() < 1e-12);
        assert!((m.mean_abs_diff - 21.0 / 12.0).abs() < 1e-12);
        // PSNR = 10 log10(255² / MSE), MSE = (1 + 9 + 289) / 12.
        let mse: f64 = 299.0 / 12.0;
        assert!((m.psnr - 10.0 * (65025.0 / mse).log10()).abs() < 1e-9);
    }

    #[test]
    fn a_threshold_difference_is_not_over_it() {
        let a = solid(1, 1, [0, 0, 0, 255]);
        let b = solid(1, 1, [2, 16, 0, 255]);
        let m = compare(&a, &b, Options::default()).unwrap();
        assert_eq!((m.differing, m.over_2, m.over_16), (1, 1, 0));
        let c = solid(1, 1, [2, 2, 0, 255]);
        let m = compare(&a, &c, Options::default()).unwrap();
        assert_eq!((m.differing, m.over_2), (1, 0));
    }

    #[test]
    fn alpha_is_ignored_unless_asked_for() {
        let a = solid(2, 2, [1, 2, 3, 255]);
        let b = solid(2, 2, [1, 2, 3, 0]);
        assert!(compare(&a, &b, Options::default()).unwrap().identical());
        let m = compare(&a, &b, Options::with_alpha()).unwrap();
        assert_eq!(m.differing, 4);
        assert_eq!(m.max_diff, 255);
    }

    #[test]
    fn size_mismatch_is_an_error() {
        let a = solid(2, 2, [0; 4]);
        let b = solid(2, 3, [0; 4]);
        let err = compare(&a, &b, Options::default()).unwrap_err();
        assert_eq!(
            err,
            CompareError::SizeMismatch {
                reference: (2, 2),
                other: (2, 3)
            }
        );
        assert!(err.to_string().contains("2x3"));
        assert!(heat_map(&a, &b, Options::default()).is_err());
    }

    #[test]
    fn heat_map_marks_equal_small_and_large_differences_apart() {
        let a = solid(4, 1, [255, 255, 255, 255]);
        let mut b = a.clone();
        b.put_pixel(1, 0, image::Rgba([254, 255, 255, 255]));
        b.put_pixel(2, 0, image::Rgba([245, 255, 255, 255]));
        b.put_pixel(3, 0, image::Rgba([0, 255, 255, 255]));
        let h = heat_map(&a, &b, Options::default()).unwrap();
        let equal = h.get_pixel(0, 0).0;
        let tiny = h.get_pixel(1, 0).0;
        let middle = h.get_pixel(2, 0).0;
        let large = h.get_pixel(3, 0).0;
        // Equal pixels are a faint grey of the reference, tiny ones grey,
        // middle ones blue-ish, large ones red/yellow.
        assert_eq!(equal[0], equal[1]);
        assert!(equal[0] > 0 && equal[0] < 64);
        assert_eq!(tiny[0], tiny[2]);
        assert!(tiny[0] > equal[0]);
        assert!(middle[2] == 255 && middle[0] == 0);
        assert_eq!(large, [255, 230, 0, 255]);
        assert_eq!(heat_colour(17, 0), [255, 0, 0, 255]);
        assert_eq!(heat_colour(0, 0), [0, 0, 0, 255]);
    }

    #[test]
    fn histogram_counts_pixels_by_largest_channel_difference() {
        let a = solid(4, 1, [100, 100, 100, 255]);
        let mut b = a.clone();
        b.put_pixel(0, 0, image::Rgba([101, 103, 100, 255])); // largest 3
        b.put_pixel(1, 0, image::Rgba([100, 100, 117, 255])); // 17
        b.put_pixel(2, 0, image::Rgba([100, 100, 100, 0])); // alpha only
        let h = histogram(&a, &b, Options::default()).unwrap();
        assert_eq!(h.pixels(), 4);
        assert_eq!((h.counts[0], h.counts[3], h.counts[17]), (2, 1, 1));
        assert_eq!(
            (h.over(0), h.over(2), h.over(3), h.over(16), h.over(17)),
            (2, 2, 1, 1, 0)
        );
        assert_eq!(h.over(255), 0);
        let m = compare(&a, &b, Options::default()).unwrap();
        assert_eq!((m.differing, m.over_2, m.over_16), (h.over(0), h.over(2), h.over(16)));
        let ha = histogram(&a, &b, Options::with_alpha()).unwrap();
        assert_eq!(ha.counts[255], 1);
        assert!(histogram(&a, &solid(1, 1, [0; 4]), Options::default()).is_err());
    }

    #[test]
    fn pam_round_trips() {
        let mut a = solid(3, 2, [9, 8, 7, 6]);
        a.put_pixel(2, 1, image::Rgba([1, 2, 3, 4]));
        let b = decode_image(&encode_pam(&a)).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn reads_rgb_pam_and_ppm_with_comments() {
        let mut pam = b"P7\n# made by hand\nWIDTH 2\nHEIGHT 1\nDEPTH 3\nMAXVAL 255\nTUPLTYPE RGB\nENDHDR\n".to_vec();
        pam.extend_from_slice(&[1, 2, 3, 4, 5, 6]);
        let img = decode_image(&pam).unwrap();
        assert_eq!(img.get_pixel(1, 0).0, [4, 5, 6, 255]);

        let mut ppm = b"P6\n# comment\n2 1\n255\n".to_vec();
        ppm.extend_from_slice(&[10, 20, 30, 40, 50, 60]);
        let img = decode_image(&ppm).unwrap();
        assert_eq!(img.dimensions(), (2, 1));
        assert_eq!(img.get_pixel(0, 0).0, [10, 20, 30, 255]);
    }

    #[test]
    fn damaged_files_are_errors_not_panics() {
        assert!(decode_image(b"GIF89a").is_err());
        assert!(decode_image(b"P6\n2 2\n255\n\x01\x02").is_err());
        assert!(decode_image(b"P7\nWIDTH 1\nHEIGHT 1\nDEPTH 4\nMAXVAL 65535\nENDHDR\n").is_err());
        assert!(decode_image(b"P7\nWIDTH 1\nHEIGHT 1\n").is_err());
        assert!(decode_image(b"\x89PNG\r\n\x1a\nxx").is_err());
    }

    #[test]
    fn png_round_trips() {
        let dir = std::env::temp_dir().join(format!("softgl-compare-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.png");
        let a = solid(5, 4, [200, 100, 50, 128]);
        write_png(&a, &path, true).unwrap();
        assert_eq!(read_image(&path).unwrap(), a);
        write_png(&a, &path, false).unwrap();
        assert_eq!(read_image(&path).unwrap().get_pixel(0, 0).0, [200, 100, 50, 255]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
