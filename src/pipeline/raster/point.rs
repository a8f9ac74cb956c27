//! Point rasterization (OpenGL 1.5 §3.3), non-antialiased.
//!
//! A point of integer size s covers an s×s square of pixels: for odd s it is
//! centred on the pixel containing (x_w, y_w); for even s on the pixel
//! corner nearest to it. Positions are first snapped to the rasterizer's
//! 1/256-pixel grid, as for lines and triangles (so 59.999 lands in pixel 60,
//! as in Mesa).

use super::Rect;

/// The square of pixels (x0, y0, x1, y1), exclusive ends, of a point.
pub fn square(x: f32, y: f32, size: u32) -> (i64, i64, i64, i64) {
    let snap = |v: f32| ((f64::from(v) * 256.0).round_ties_even() / 256.0) as f32;
    let (x, y) = (snap(x), snap(y));
    let s = i64::from(size.max(1));
    let (x0, y0) = if s % 2 == 1 {
        (x.floor() as i64 - (s - 1) / 2, y.floor() as i64 - (s - 1) / 2)
    } else {
        ((x + 0.5).floor() as i64 - s / 2, (y + 0.5).floor() as i64 - s / 2)
    };
    (x0, y0, x0 + s, y0 + s)
}

/// The square clipped to `clip`, or `None` when nothing is left.
pub fn clipped_square(x: f32, y: f32, size: u32, clip: &Rect) -> Option<(usize, usize, usize, usize)> {
    if !x.is_finite() || !y.is_finite() {
        return None;
    }
    let (x0, y0, x1, y1) = square(x, y, size);
    let x0 = x0.max(clip.x0 as i64);
    let y0 = y0.max(clip.y0 as i64);
    let x1 = x1.min(clip.x1 as i64);
    let y1 = y1.min(clip.y1 as i64);
    (x0 < x1 && y0 < y1).then_some((x0 as usize, y0 as usize, x1 as usize, y1 as usize))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes() {
        assert_eq!(square(3.7, 2.2, 1), (3, 2, 4, 3));
        assert_eq!(square(3.7, 2.2, 3), (2, 1, 5, 4));
        // Even: centred on the nearest corner (4, 2).
        assert_eq!(square(3.7, 2.2, 2), (3, 1, 5, 3));
    }
}
