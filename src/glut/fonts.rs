//! GLUT's fonts: the seven bitmap fonts (drawn with `glBitmap` at the
//! raster position) and the two stroke fonts (line strips in model space),
//! with freeglut's glyphs, advance widths and origins.
//!
//! The glyph data in `font_data/` is freeglut's, written out from the
//! library by `c_tests/shapes/dump_fonts.c` (tests/shapes.rs checks that the
//! files still match the installed libglut). Bitmap glyphs are rows of bits,
//! bottom row first, most significant bit leftmost; stroke glyphs are line
//! strips in units where the font is about 152 high (capitals 100).
//!
//! A font is named by a handle, the address of one of the exported data
//! symbols (`glutBitmapHelvetica18`...) as `GLUT_BITMAP_HELVETICA_18` & co.
//! give it (see [`crate::ffi::glut`]).

use std::sync::OnceLock;

use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::client::{GlSink, Immediate, gl};

/// One bitmap glyph: its width (also its advance) and `height` rows of
/// ⌈width/8⌉ bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Glyph {
    pub width: u8,
    pub bits: Vec<u8>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct BitmapFont {
    pub name: String,
    pub height: i32,
    pub xorig: f32,
    pub yorig: f32,
    /// Glyphs by character code (256 of them).
    pub glyphs: Vec<Option<Glyph>>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct StrokeGlyph {
    /// The advance: how far the next character starts.
    pub right: f32,
    pub strips: Vec<Vec<[f32; 2]>>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct StrokeFont {
    pub name: String,
    pub height: f32,
    /// Glyphs by character code (128; missing ones draw nothing).
    pub glyphs: Vec<Option<StrokeGlyph>>,
}

/// Which font a handle names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FontId {
    Bitmap(usize),
    Stroke(usize),
}

/// The bitmap fonts, in the order of the data file.
pub const BITMAP_NAMES: [&str; 7] = [
    "8_BY_13",
    "9_BY_15",
    "TIMES_ROMAN_10",
    "TIMES_ROMAN_24",
    "HELVETICA_10",
    "HELVETICA_12",
    "HELVETICA_18",
];
pub const STROKE_NAMES: [&str; 2] = ["ROMAN", "MONO_ROMAN"];

const BITMAP_DATA: &str = include_str!("font_data/bitmap_fonts.txt");
const STROKE_DATA: &str = include_str!("font_data/stroke_fonts.txt");

fn number<T: std::str::FromStr>(word: Option<&str>) -> T {
    word.and_then(|w| w.parse().ok())
        .expect("the font data files are well formed (tests/shapes.rs checks them)")
}

fn hex_bytes(text: &str) -> Vec<u8> {
    (0..text.len() / 2)
        .map(|i| u8::from_str_radix(&text[2 * i..2 * i + 2], 16).expect("hex glyph data"))
        .collect()
}

/// Parses the bitmap font file (format in c_tests/shapes/dump_fonts.c).
pub fn parse_bitmap_fonts(text: &str) -> Vec<BitmapFont> {
    let mut fonts: Vec<BitmapFont> = Vec::new();
    for line in text.lines() {
        let mut w = line.split_ascii_whitespace();
        match w.next() {
            Some("bitmap") => {
                let name = w.next().unwrap_or_default().to_owned();
                let quantity: usize = number(w.next());
                fonts.push(BitmapFont {
                    name,
                    height: number(w.next()),
                    xorig: number(w.next()),
                    yorig: number(w.next()),
                    glyphs: vec![None; quantity],
                });
            }
            Some("c") => {
                let (Some(font), code) = (fonts.last_mut(), number::<usize>(w.next())) else {
                    continue;
                };
                let width = w.next().unwrap_or("none");
                if width != "none" && code < font.glyphs.len() {
                    font.glyphs[code] = Some(Glyph {
                        width: number(Some(width)),
                        bits: hex_bytes(w.next().unwrap_or("")),
                    });
                }
            }
            _ => {}
        }
    }
    fonts
}

/// Parses the stroke font file.
pub fn parse_stroke_fonts(text: &str) -> Vec<StrokeFont> {
    let mut fonts: Vec<StrokeFont> = Vec::new();
    for line in text.lines() {
        let mut w = line.split_ascii_whitespace();
        match w.next() {
            Some("stroke") => {
                let name = w.next().unwrap_or_default().to_owned();
                let quantity: usize = number(w.next());
                fonts.push(StrokeFont {
                    name,
                    height: number(w.next()),
                    glyphs: vec![None; quantity],
                });
            }
            Some("c") => {
                let (Some(font), code) = (fonts.last_mut(), number::<usize>(w.next())) else {
                    continue;
                };
                let right = w.next().unwrap_or("none");
                if right == "none" || code >= font.glyphs.len() {
                    continue;
                }
                let count: usize = number(w.next());
                let mut strips = vec![Vec::new()];
                for word in w {
                    if word == "|" {
                        strips.push(Vec::new());
                    } else if let Some((x, y)) = word.split_once(',') {
                        strips
                            .last_mut()
                            .expect("one strip at least")
                            .push([number(Some(x)), number(Some(y))]);
                    }
                }
                strips.truncate(count);
                font.glyphs[code] = Some(StrokeGlyph {
                    right: number(Some(right)),
                    strips,
                });
            }
            _ => {}
        }
    }
    fonts
}

pub fn bitmap_fonts() -> &'static [BitmapFont] {
    static FONTS: OnceLock<Vec<BitmapFont>> = OnceLock::new();
    FONTS.get_or_init(|| parse_bitmap_fonts(BITMAP_DATA))
}

pub fn stroke_fonts() -> &'static [StrokeFont] {
    static FONTS: OnceLock<Vec<StrokeFont>> = OnceLock::new();
    FONTS.get_or_init(|| parse_stroke_fonts(STROKE_DATA))
}

// ---- bitmap fonts --------------------------------------------------------------

/// The unpack modes glBitmap reads, which bitmap text sets to tightly packed
/// bytes inside a client attribute push (as freeglut does).
const UNPACK_MODES: [(GLenum, i32); 6] = [
    (GL_UNPACK_SWAP_BYTES, 0),
    (GL_UNPACK_LSB_FIRST, 0),
    (GL_UNPACK_ROW_LENGTH, 0),
    (GL_UNPACK_SKIP_ROWS, 0),
    (GL_UNPACK_SKIP_PIXELS, 0),
    (GL_UNPACK_ALIGNMENT, 1),
];

/// Runs `f` with the unpack modes set for glyph data, restoring them after.
fn with_glyph_unpacking(f: impl FnOnce()) {
    let g = gl();
    g.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT);
    for &(p, v) in &UNPACK_MODES {
        g.pixel_store(p, v);
    }
    f();
    g.pop_client_attrib();
}

fn draw_glyph(font: &BitmapFont, glyph: &Glyph) {
    gl().bitmap(
        i32::from(glyph.width),
        font.height,
        font.xorig,
        font.yorig,
        f32::from(glyph.width),
        0.0,
        &glyph.bits,
    );
}

/// `glutBitmapCharacter`: draws one glyph at the raster position and moves
/// it on by the glyph's width. Codes outside 1..=255 draw nothing.
pub fn bitmap_character(font: &BitmapFont, character: i32) {
    if !(1..256).contains(&character) {
        return;
    }
    if let Some(glyph) = &font.glyphs[character as usize] {
        with_glyph_unpacking(|| draw_glyph(font, glyph));
    }
}

/// `glutBitmapString`: draws the glyphs one after the other; a newline
/// moves the raster position back to where the line started and one font
/// height down.
pub fn bitmap_string(font: &BitmapFont, text: &[u8]) {
    if text.is_empty() {
        return;
    }
    with_glyph_unpacking(|| {
        let mut x = 0.0f32;
        for &c in text {
            if c == b'\n' {
                gl().bitmap(0, 0, 0.0, 0.0, -x, -(font.height as f32), &[]);
                x = 0.0;
            } else if let Some(glyph) = &font.glyphs[usize::from(c)] {
                draw_glyph(font, glyph);
                x += f32::from(glyph.width);
            }
        }
    });
}

/// `glutBitmapWidth`: a glyph's advance (0 for codes outside 1..=255).
pub fn bitmap_width(font: &BitmapFont, character: i32) -> i32 {
    if !(1..256).contains(&character) {
        return 0;
    }
    font.glyphs[character as usize]
        .as_ref()
        .map_or(0, |g| i32::from(g.width))
}

/// `glutBitmapLength`: the width of the longest line of `text`.
pub fn bitmap_length(font: &BitmapFont, text: &[u8]) -> i32 {
    text.split(|&c| c == b'\n')
        .map(|line| {
            line.iter()
                .map(|&c| font.glyphs[usize::from(c)].as_ref().map_or(0, |g| i32::from(g.width)))
                .sum::<i32>()
        })
        .max()
        .unwrap_or(0)
}

// ---- stroke fonts ----------------------------------------------------------------

fn draw_strokes(glyph: &StrokeGlyph, join_dots: bool) {
    let mut out = GlSink;
    for strip in &glyph.strips {
        out.begin(GL_LINE_STRIP);
        for p in strip {
            out.vertex2(p[0], p[1]);
        }
        out.end();
        if join_dots {
            out.begin(GL_POINTS);
            for p in strip {
                out.vertex2(p[0], p[1]);
            }
            out.end();
        }
    }
}

fn stroke_glyph(font: &StrokeFont, character: i32) -> Option<&StrokeGlyph> {
    usize::try_from(character)
        .ok()
        .and_then(|c| font.glyphs.get(c))
        .and_then(Option::as_ref)
}

/// `glutStrokeCharacter`: the glyph's strips (and, with
/// `GLUT_STROKE_FONT_DRAW_JOIN_DOTS`, a point at each vertex), then a
/// translation by its advance.
pub fn stroke_character(font: &StrokeFont, character: i32, join_dots: bool) {
    if let Some(glyph) = stroke_glyph(font, character) {
        draw_strokes(glyph, join_dots);
        gl().translate(glyph.right, 0.0, 0.0);
    }
}

/// `glutStrokeString`: the glyphs one after the other (without join dots);
/// a newline translates back to the line's start and one font height down.
pub fn stroke_string(font: &StrokeFont, text: &[u8]) {
    let mut length = 0.0f32;
    for &c in text {
        if usize::from(c) >= font.glyphs.len() {
            continue;
        }
        if c == b'\n' {
            gl().translate(-length, -font.height, 0.0);
            length = 0.0;
        } else if let Some(glyph) = &font.glyphs[usize::from(c)] {
            draw_strokes(glyph, false);
            length += glyph.right;
            gl().translate(glyph.right, 0.0, 0.0);
        }
    }
}

/// `glutStrokeWidthf`: a glyph's advance (0 when there is none).
pub fn stroke_width(font: &StrokeFont, character: i32) -> f32 {
    stroke_glyph(font, character).map_or(0.0, |g| g.right)
}

/// `glutStrokeLengthf`: the advance of the longest line of `text`.
pub fn stroke_length(font: &StrokeFont, text: &[u8]) -> f32 {
    let (mut longest, mut line) = (0.0f32, 0.0f32);
    for &c in text {
        if usize::from(c) >= font.glyphs.len() {
            continue;
        }
        if c == b'\n' {
            longest = longest.max(line);
            line = 0.0;
        } else if let Some(g) = &font.glyphs[usize::from(c)] {
            line += g.right;
        }
    }
    if longest < line { line } else { longest }
}

/// freeglut's rounding of float widths to int: `(int)(w + 0.5f)`.
pub fn round_width(w: f32) -> i32 {
    (w + 0.5) as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_data_has_every_font() {
        let b = bitmap_fonts();
        assert_eq!(b.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(), BITMAP_NAMES);
        for f in b {
            assert_eq!(f.glyphs.len(), 256);
            for g in f.glyphs.iter().flatten() {
                assert_eq!(g.bits.len(), f.height as usize * usize::from(g.width).div_ceil(8));
            }
        }
        let s = stroke_fonts();
        assert_eq!(s.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(), STROKE_NAMES);
        assert!(s.iter().all(|f| f.glyphs.len() == 128));
    }

    #[test]
    fn widths_and_lengths() {
        let helvetica = &bitmap_fonts()[6];
        assert_eq!(helvetica.height, 23);
        let a = bitmap_width(helvetica, i32::from(b'A'));
        let b = bitmap_width(helvetica, i32::from(b'B'));
        assert!(a > 0 && b > 0);
        assert_eq!(bitmap_length(helvetica, b"AB\nA"), a + b);
        assert_eq!(bitmap_width(helvetica, 0), 0);
        assert_eq!(bitmap_width(helvetica, 256), 0);
        let mono = &stroke_fonts()[1];
        let w = stroke_width(mono, i32::from(b'M'));
        assert!((w - 104.762).abs() < 1e-3, "{w}");
        assert_eq!(stroke_length(mono, b"MM\nM"), w + w);
        assert_eq!(round_width(w), 105);
        assert_eq!(stroke_width(mono, 200), 0.0);
    }
}
