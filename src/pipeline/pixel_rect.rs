//! Rasterization of pixel rectangles (OpenGL 1.5 §3.6.4 "Final
//! conversion" and "Conversion to fragments"; §4.3.3): the groups of a
//! `glDrawPixels` or `glCopyPixels` image become fragments, zoomed by
//! `glPixelZoom`, which then go through the same per-fragment operations
//! as any other (texturing, fog, scissor, alpha and depth tests, blending,
//! masks, draw buffers) by way of the span functions.
//!
//! Which window pixels a group covers follows Mesa, which rounds the raster
//! position to the nearest integer (x_r, y_r) (ties to even, "to satisfy
//! conformance tests") and draws the image as a textured rectangle from
//! there to (x_r + z_x·width, y_r + z_y·height): a pixel is covered when
//! its centre is inside, and shows the group at ⌊(centre − x_r) / z_x⌋
//! (likewise for y), negative zooms included. A centre exactly on the
//! boundary between two groups (fractional zooms) shows the upper one, as
//! softpipe does (llvmpipe's interpolation goes either way there).

use glam::Vec4;

use super::fragment::{FragmentSetup, Span, SpanInterpolation, select_span_fn};
use super::raster::{RasterSetup, constant_tex, targets};
use super::varyings::MAX_UNITS;
use crate::framebuffer::Framebuffer;

/// Where a `width × height` image goes in the window.
#[derive(Clone, Copy, Debug)]
pub struct Placement {
    /// The raster position (window x, y).
    pub x: f32,
    pub y: f32,
    pub zoom: [f32; 2],
    pub width: usize,
    pub height: usize,
}

/// The window pixels `lo..hi` (within `clip`) of one axis that a placement
/// covers, and for each the image column or row it shows.
fn axis(origin: f32, zoom: f32, len: usize, clip: (usize, usize)) -> Vec<(usize, usize)> {
    let extent = zoom * len as f32;
    let (lo, hi) = if extent < 0.0 {
        (origin + extent, origin)
    } else {
        (origin, origin + extent)
    };
    if len == 0 || !lo.is_finite() || !hi.is_finite() || zoom == 0.0 {
        return Vec::new();
    }
    // One pixel of margin each side; the exact test is the source index.
    let first = ((lo - 1.0).floor().max(clip.0 as f32)) as usize;
    let end = ((hi + 1.0).ceil().min(clip.1 as f32)).max(first as f32) as usize;
    (first..end)
        .filter_map(|p| {
            let i = ((p as f32 + 0.5 - origin) / zoom).floor();
            (i >= 0.0 && i < len as f32).then_some((p, i as usize))
        })
        .collect()
}

/// What each fragment carries besides its colour or depth.
#[derive(Clone, Copy, Debug)]
pub struct Fragment {
    /// The raster position's depth, in depth-buffer units (colour images).
    pub depth: f32,
    /// Packed RGBA: the raster colour (depth images).
    pub color: u32,
    /// The fog coordinate (the raster distance).
    pub fog: f32,
    /// The raster position's texture coordinates (s, t, r, q), per unit.
    pub tex: [Vec4; MAX_UNITS],
}

/// Gives each textured unit of `f` its own raster texture coordinates
/// (`tex`, per unit), constant over the fragments of `span` (§3.6.4, §3.7:
/// a pixel rectangle's and a bitmap's fragments take the raster position's
/// associated data).
pub(crate) fn raster_texcoords(span: &mut Span, f: &FragmentSetup, tex: &[Vec4; MAX_UNITS]) {
    for (slot, stage) in f.texture.iter().flat_map(|t| t.0.iter()).enumerate() {
        span.tex[slot] = constant_tex(tex[stage.unit()]);
    }
}

/// One image row's values, filled by the caller of [`draw`].
#[derive(Default)]
pub struct RowValues {
    /// Packed RGBA colours, drawn at the raster depth.
    pub colors: Vec<u32>,
    /// Depths in depth-buffer units, drawn in the raster colour.
    pub depths: Vec<f32>,
}

/// Which window pixels each image column and row covers.
pub struct Coverage {
    pub columns: Vec<(usize, usize)>,
    pub rows: Vec<(usize, usize)>,
}

/// The pixels `place` covers inside the setup's window-and-scissor box.
pub fn coverage(setup: &RasterSetup, place: &Placement) -> Coverage {
    let clip = setup.buffer_rect;
    Coverage {
        columns: axis(place.x, place.zoom[0], place.width, (clip.x0, clip.x1)),
        rows: axis(place.y, place.zoom[1], place.height, (clip.y0, clip.y1)),
    }
}

/// Draws a colour image, or with `depths` a depth image: `row(j, values)`
/// fills image row `j` (asked once per run of window rows showing it).
pub fn draw(
    setup: &RasterSetup,
    fb: &mut Framebuffer,
    cover: &Coverage,
    frag: Fragment,
    depths: bool,
    mut row: impl FnMut(usize, &mut RowValues),
) {
    let f = &setup.fragment;
    let span_fn = select_span_fn(f, SpanInterpolation::Flat, false);
    let mut t = targets(fb, f.targets);
    let mut span = Span::default();
    span.q.start = 1.0;
    span.fog.start = frag.fog;
    raster_texcoords(&mut span, f, &frag.tex);
    let mut values = RowValues::default();
    let mut current = None;
    for &(y, j) in &cover.rows {
        if current != Some(j) {
            row(j, &mut values);
            current = Some(j);
        }
        span.y = y;
        let value = |i: usize| {
            if depths {
                (frag.color, values.depths.get(i).copied().unwrap_or(0.0))
            } else {
                (values.colors.get(i).copied().unwrap_or(0), frag.depth)
            }
        };
        // Runs of window pixels with one value become one flat span.
        let mut k = 0;
        while k < cover.columns.len() {
            let (x, i) = cover.columns[k];
            let v = value(i);
            let mut end = k + 1;
            while end < cover.columns.len() {
                let (nx, ni) = cover.columns[end];
                if nx != cover.columns[end - 1].0 + 1 || value(ni) != v {
                    break;
                }
                end += 1;
            }
            span.x0 = x;
            span.x1 = cover.columns[end - 1].0 + 1;
            (span.flat, span.z.start) = v;
            span_fn(&mut t, f, &span);
            k = end;
        }
    }
}

/// Writes a stencil image: `row(j, values)` fills image row `j`. Stencil
/// values go straight to the stencil buffer (within the window and the
/// scissor box), changing only the bits of the stencil write mask.
pub fn draw_stencil(fb: &mut Framebuffer, cover: &Coverage, write_mask: u8, mut row: impl FnMut(usize, &mut Vec<u8>)) {
    let width = fb.width;
    let mut values = Vec::new();
    let mut current = None;
    for &(y, j) in &cover.rows {
        if current != Some(j) {
            row(j, &mut values);
            current = Some(j);
        }
        for &(x, i) in &cover.columns {
            if let (Some(dst), Some(&v)) = (fb.stencil.get_mut(y * width + x), values.get(i)) {
                *dst = (*dst & !write_mask) | (v & write_mask);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoom_covers_pixel_centres() {
        // Unit zoom at an integer position: one pixel per group.
        assert_eq!(axis(2.0, 1.0, 3, (0, 100)), vec![(2, 0), (3, 1), (4, 2)]);
        // Zoom 2.5 from 0: centres 0.5, 1.5 show group 0, 2.5 (on the
        // boundary) … 4.5 group 1.
        let z = axis(0.0, 2.5, 2, (0, 100));
        assert_eq!(z, vec![(0, 0), (1, 0), (2, 1), (3, 1), (4, 1)]);
        // Negative zoom runs from the raster position down.
        assert_eq!(axis(10.0, -1.0, 3, (0, 100)), vec![(7, 2), (8, 1), (9, 0)]);
        // Half zoom: every other group (centres on boundaries).
        assert_eq!(axis(0.0, 0.5, 4, (0, 100)), vec![(0, 1), (1, 3)]);
        // Clipped, and nothing for zoom 0.
        assert_eq!(axis(-1.0, 1.0, 3, (0, 100)), vec![(0, 1), (1, 2)]);
        assert!(axis(0.0, 0.0, 3, (0, 100)).is_empty());
    }
}
