//! Point rasterization (OpenGL 1.5 §3.3): square points, and smooth
//! points as Mesa draws them.
//!
//! A point of integer size s covers an s×s square of pixels: for odd s it is
//! centred on the pixel containing (x_w, y_w); for even s on the pixel
//! corner nearest to it. Positions are first snapped to the rasterizer's
//! 1/256-pixel grid, as for lines and triangles (so 59.999 lands in pixel 60,
//! as in Mesa).

use super::Rect;

/// Snaps a window coordinate to the rasterizer's 1/256-pixel grid.
fn snap(v: f32) -> f32 {
    ((f64::from(v) * 256.0).round_ties_even() / 256.0) as f32
}

/// The square of pixels (x0, y0, x1, y1), exclusive ends, of a point.
pub fn square(x: f32, y: f32, size: u32) -> (i64, i64, i64, i64) {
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

/// A smooth point (`GL_POINT_SMOOTH`) as both Mesa drivers draw it (the
/// draw module's AA-point stage): a square of half-size `radius` around the
/// window position, rasterized as a polygon (centres inside it, a centre on
/// its left or bottom edge included), whose fragments carry (s, t), running
/// from −1 to 1 across it. A fragment with d = s² + t² > 1 is discarded; the
/// others have their alpha multiplied by a factor from d and
/// k = (1 − 1/radius)²: (1 − d)/(1 − k) where d ≤ k, else 1. That factor
/// is at least 1 (Mesa's stage selects the two cases the other way round
/// from its own comment, which would fade the rim), so alpha is raised near
/// the centre and kept in the rim; the colour buffer then clamps it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmoothPoint {
    x: f32,
    y: f32,
    radius: f32,
    k: f32,
    /// The square's corners on the 1/256-pixel grid: x0, y0, x1, y1.
    square: [f32; 4],
}

impl SmoothPoint {
    /// The point at (x, y) with this radius (Mesa's: 1 for sizes up to 2,
    /// else half the size; half the derived size under attenuation).
    pub fn new(x: f32, y: f32, radius: f32) -> Option<SmoothPoint> {
        if !(x.is_finite() && y.is_finite() && radius > 0.0 && radius.is_finite()) {
            return None;
        }
        let inv = 1.0 / radius;
        Some(SmoothPoint {
            x,
            y,
            radius,
            k: 1.0 - 2.0 * inv + inv * inv,
            square: [snap(x - radius), snap(y - radius), snap(x + radius), snap(y + radius)],
        })
    }

    /// The radius of a point of (clamped, unrounded) size `size` without
    /// attenuation.
    pub fn radius_of_size(size: f32) -> f32 {
        if size <= 2.0 { 1.0 } else { 0.5 * size }
    }

    /// The pixels that may be covered, within `clip`: x0, y0, x1, y1
    /// (exclusive ends).
    pub fn bounds(&self, clip: &Rect) -> Option<(usize, usize, usize, usize)> {
        let [sx0, sy0, sx1, sy1] = self.square;
        // Pixel p is inside when sx0 <= p + 0.5 < sx1.
        let first = |lo: f32, c: usize| ((lo - 0.5).ceil().max(c as f32)) as i64;
        let end = |hi: f32, c: usize| ((hi - 0.5).ceil().min(c as f32)) as i64;
        let (x0, x1) = (first(sx0, clip.x0), end(sx1, clip.x1));
        let (y0, y1) = (first(sy0, clip.y0), end(sy1, clip.y1));
        (x0 < x1 && y0 < y1).then_some((x0 as usize, y0 as usize, x1 as usize, y1 as usize))
    }

    /// The alpha factor of pixel (px, py) inside the bounds, or `None` if
    /// its fragment is discarded.
    pub fn alpha_factor(&self, px: usize, py: usize) -> Option<f32> {
        let s = (px as f32 + 0.5 - self.x) / self.radius;
        let t = (py as f32 + 0.5 - self.y) / self.radius;
        let d = s * s + t * t;
        if d > 1.0 {
            return None;
        }
        Some(if self.k >= d { (1.0 - d) / (1.0 - self.k) } else { 1.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CLIP: Rect = Rect {
        x0: 0,
        y0: 0,
        x1: 64,
        y1: 64,
    };

    /// The pixels of a smooth point, with their alpha factors.
    fn pixels(p: &SmoothPoint) -> Vec<(usize, usize, f32)> {
        let (x0, y0, x1, y1) = p.bounds(&CLIP).unwrap();
        let mut v = Vec::new();
        for y in y0..y1 {
            for x in x0..x1 {
                if let Some(a) = p.alpha_factor(x, y) {
                    v.push((x, y, a));
                }
            }
        }
        v
    }

    #[test]
    fn small_smooth_points_are_discs_of_radius_one_with_no_alpha_change() {
        let p = SmoothPoint::new(16.3, 16.1, SmoothPoint::radius_of_size(1.0)).unwrap();
        let px = pixels(&p);
        // Centres within 1 of (16.3, 16.1): (15, 15), (16, 15), (15, 16), (16, 16).
        let at: Vec<(usize, usize)> = px.iter().map(|&(x, y, _)| (x, y)).collect();
        assert_eq!(at, vec![(15, 15), (16, 15), (15, 16), (16, 16)]);
        assert!(px.iter().all(|&(_, _, a)| a == 1.0));
    }

    #[test]
    fn large_smooth_points_raise_alpha_near_the_centre() {
        // Size 10 at a pixel centre: k = 0.64; 3 pixels out, d = 0.36 and the
        // factor is 0.64 / 0.36; 4 out, d = k and the factor is 1.
        let p = SmoothPoint::new(12.5, 12.5, SmoothPoint::radius_of_size(10.0)).unwrap();
        let f = |x, y| p.alpha_factor(x, y).unwrap();
        assert!((f(15, 12) - 0.64 / 0.36).abs() < 1e-5);
        assert!((f(16, 12) - 1.0).abs() < 1e-5);
        assert_eq!(f(12, 17), 1.0);
        // The left and bottom edges are inside, the right and top ones not.
        assert_eq!(p.alpha_factor(7, 12), Some(1.0));
        assert_eq!(p.bounds(&CLIP), Some((7, 7, 17, 17)));
    }

    #[test]
    fn sizes() {
        assert_eq!(square(3.7, 2.2, 1), (3, 2, 4, 3));
        assert_eq!(square(3.7, 2.2, 3), (2, 1, 5, 4));
        // Even: centred on the nearest corner (4, 2).
        assert_eq!(square(3.7, 2.2, 2), (3, 1, 5, 3));
    }
}
