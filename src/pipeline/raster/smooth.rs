//! Antialiased lines (`GL_LINE_SMOOTH`, OpenGL 1.5 §3.4.4), as both Mesa
//! drivers draw them.
//!
//! A segment becomes a rectangle around it: half-width 1 for widths up to
//! 1, else w/2 + ½, and half a pixel longer at each end. The rectangle is
//! rasterized like a polygon (pixel centres inside it, a centre on an edge
//! belonging to a left or bottom edge), and each fragment's alpha is
//! multiplied by its coverage: a box filter one pixel wide across each
//! edge, (clamp(h_w − |d_⊥|) · clamp(h_l − |d_∥|)) with d the centre's
//! offsets from the segment's midpoint. Attributes run from the first
//! vertex's values at one end of the rectangle to the second's at the other
//! (the endpoints keep their values when the rectangle extends them), so a
//! fragment's colour, depth, fog and texture coordinates are the endpoints'
//! interpolated at (d_∥ + h_l) / 2h_l.
//!
//! Each segment is drawn whole (the joints of a strip overlap, as in Mesa).
//! A stippled segment is cut first, as Mesa's draw module cuts it: one
//! pattern bit per pixel of its Euclidean length, each run of set bits
//! drawn as a smooth segment of its own (so each step fades over a pixel).

use glam::Vec4;

use super::line::Stipple;
use super::{Rect, WinVertex};
use crate::pipeline::fragment::{FragmentSetup, Span, SpanFn, Targets, pack_unit_color};

/// The rectangle of a smooth segment, in window coordinates around its
/// midpoint.
struct Rectangle {
    mid: (f32, f32),
    /// The unit direction (cos, sin) from the first vertex to the second.
    dir: (f32, f32),
    half_width: f32,
    half_length: f32,
}

impl Rectangle {
    fn new(a: &WinVertex, b: &WinVertex, width: f32) -> Option<Rectangle> {
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let length = (dx * dx + dy * dy).sqrt();
        if !(length > 0.0 && length.is_finite()) {
            return None;
        }
        Some(Rectangle {
            mid: ((a.x + b.x) * 0.5, (a.y + b.y) * 0.5),
            dir: (dx / length, dy / length),
            half_width: if width <= 1.0 { 1.0 } else { width * 0.5 + 0.5 },
            half_length: length * 0.5 + 0.5,
        })
    }

    /// The centre of pixel (x, y) along and across the segment, from the
    /// midpoint.
    fn offsets(&self, x: usize, y: usize) -> (f32, f32) {
        let (px, py) = (x as f32 + 0.5 - self.mid.0, y as f32 + 0.5 - self.mid.1);
        let (c, s) = self.dir;
        (px * c + py * s, py * c - px * s)
    }

    /// Whether the centre of pixel (x, y) is inside, by the fill rule.
    fn covers(&self, x: usize, y: usize) -> bool {
        let (along, across) = self.offsets(x, y);
        let (c, s) = self.dir;
        // Each edge: the distance inside it, and its inward normal.
        let edges = [
            (across + self.half_width, (-s, c)),
            (self.half_width - across, (s, -c)),
            (along + self.half_length, (c, s)),
            (self.half_length - along, (-c, -s)),
        ];
        edges
            .iter()
            .all(|&(inside, n)| inside > 0.0 || (inside == 0.0 && (n.0 > 0.0 || (n.0 == 0.0 && n.1 > 0.0))))
    }

    /// The fragment's coverage, in [0, 1].
    fn coverage(&self, along: f32, across: f32) -> f32 {
        let w = (self.half_width - across.abs()).clamp(0.0, 1.0);
        let l = (self.half_length - along.abs()).clamp(0.0, 1.0);
        w * l
    }

    /// The pixel rows and, per row, the columns the rectangle can cover
    /// (one more each side than its corners reach: the fill rule decides).
    fn bounds(&self, clip: &Rect) -> Option<(usize, usize, f32, f32)> {
        let (c, s) = self.dir;
        let (hl, hw) = (self.half_length, self.half_width);
        let ex = (hl * c).abs() + (hw * s).abs();
        let ey = (hl * s).abs() + (hw * c).abs();
        let y0 = ((self.mid.1 - ey).floor() - 1.0).max(clip.y0 as f32);
        let y1 = ((self.mid.1 + ey).ceil() + 1.0).min(clip.y1 as f32);
        let x0 = ((self.mid.0 - ex).floor() - 1.0).max(clip.x0 as f32);
        let x1 = ((self.mid.0 + ex).ceil() + 1.0).min(clip.x1 as f32);
        (y0 < y1 && x0 < x1).then_some((y0 as usize, y1 as usize, x0, x1))
    }

    /// The columns of row `y` that may be inside (from where the centre
    /// line y + ½ crosses the four edges), within [x0, x1).
    fn row(&self, y: usize, x0: f32, x1: f32) -> (usize, usize) {
        let (c, s) = self.dir;
        let py = y as f32 + 0.5 - self.mid.1;
        let (mut lo, mut hi) = (x0, x1);
        // along = px·c + py·s ∈ [−hl, hl]; across = py·c − px·s ∈ [−hw, hw].
        for (k, base, half) in [(c, py * s, self.half_length), (-s, py * c, self.half_width)] {
            if k.abs() < 1e-6 {
                if base.abs() > half + 1.0 {
                    return (0, 0);
                }
                continue;
            }
            let (a, b) = ((-half - base) / k, (half - base) / k);
            let (a, b) = if a < b { (a, b) } else { (b, a) };
            lo = lo.max((a + self.mid.0 - 0.5).floor() - 1.0);
            hi = hi.min((b + self.mid.0 - 0.5).ceil() + 2.0);
        }
        if lo < hi { (lo as usize, hi as usize) } else { (0, 0) }
    }
}

/// Draws the antialiased segment a→b of `width`, within `clip`. `flat` is
/// the packed colour of a flat-shaded line; `secondary` adds the secondary
/// colour to smooth colours.
#[allow(clippy::too_many_arguments)]
pub fn draw(
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    flat: Option<u32>,
    secondary: bool,
    clip: &Rect,
    f: &FragmentSetup,
    span_fn: SpanFn,
    t: &mut Targets<'_>,
    stipple: Option<Stipple<'_>>,
) {
    match stipple {
        None => draw_part(a, b, (0.0, 1.0), width, flat, secondary, clip, f, span_fn, t),
        Some(st) => {
            for range in stipple_runs(a, b, st) {
                draw_part(a, b, range, width, flat, secondary, clip, f, span_fn, t);
            }
        }
    }
}

/// The parts of a→b (as ranges of its parameter) that the stipple draws:
/// bit `counter + i` of the pattern for the i-th pixel of its length
/// (Euclidean, rounded up, as Mesa measures smooth lines); the counter then
/// moves on by that many pixels.
fn stipple_runs(a: &WinVertex, b: &WinVertex, st: Stipple<'_>) -> Vec<(f32, f32)> {
    let length = (b.x - a.x).hypot(b.y - a.y);
    let mut runs = Vec::new();
    if !(length > 0.0 && length.is_finite()) {
        return runs;
    }
    let steps = length.ceil() as u32;
    let on = |i: u32| {
        let bit = (st.counter.wrapping_add(i) / st.factor) % 16;
        st.pattern >> bit & 1 != 0
    };
    let mut start = None;
    for i in 0..steps {
        match (on(i), start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                runs.push((s as f32 / length, i as f32 / length));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        runs.push((s as f32 / length, 1.0));
    }
    *st.counter = st.counter.wrapping_add(steps);
    runs
}

/// Draws the part `range` (t0, t1) of a→b: a smooth segment from a's and
/// b's values interpolated at t0 to those at t1.
#[allow(clippy::too_many_arguments)]
fn draw_part(
    a: &WinVertex,
    b: &WinVertex,
    (t0, t1): (f32, f32),
    width: f32,
    flat: Option<u32>,
    secondary: bool,
    clip: &Rect,
    f: &FragmentSetup,
    span_fn: SpanFn,
    t: &mut Targets<'_>,
) {
    let at = |p: f32, q: f32, k: f32| p + (q - p) * k;
    let ends = |k: f32| WinVertex {
        x: at(a.x, b.x, k),
        y: at(a.y, b.y, k),
        ..WinVertex::default()
    };
    let Some(r) = Rectangle::new(&ends(t0), &ends(t1), width) else {
        return;
    };
    let Some((y0, y1, bx0, bx1)) = r.bounds(clip) else {
        return;
    };
    let color = |w: &WinVertex| {
        let mut c = w.color;
        if secondary {
            c += w.secondary.truncate().extend(0.0);
        }
        c
    };
    let (ca, cb) = match flat {
        Some(p) => {
            let unpack = |p: u32| {
                let b = p.to_le_bytes();
                Vec4::new(b[0] as f32, b[1] as f32, b[2] as f32, b[3] as f32) / 255.0
            };
            (unpack(p), unpack(p))
        }
        None => (color(a), color(b)),
    };
    let mut s = Span::default();
    for y in y0..y1 {
        let (x0, x1) = r.row(y, bx0, bx1);
        for x in x0..x1 {
            if !r.covers(x, y) {
                continue;
            }
            let (along, across) = r.offsets(x, y);
            let k = t0 + (t1 - t0) * ((along + r.half_length) / (2.0 * r.half_length)).clamp(0.0, 1.0);
            let mut c = ca.lerp(cb, k);
            c.w *= r.coverage(along, across);
            s.y = y;
            s.x0 = x;
            s.x1 = x + 1;
            s.flat = pack_unit_color(c);
            s.z.start = a.z + (b.z - a.z) * k;
            s.q.start = 1.0;
            s.fog.start = a.fog + (b.fog - a.fog) * k;
            for (slot, stage) in f.texture.iter().flat_map(|t| t.0.iter()).enumerate() {
                let u = stage.unit();
                s.tex[slot] = super::constant_tex(a.tex.units[u].lerp(b.tex.units[u], k));
            }
            span_fn(t, f, &s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32) -> WinVertex<'static> {
        WinVertex {
            x,
            y,
            ..WinVertex::default()
        }
    }

    #[test]
    fn a_horizontal_line_of_width_5_covers_five_rows_and_a_bottom_edge() {
        let r = Rectangle::new(&v(6.5, 20.5), &v(26.5, 20.5), 5.0).unwrap();
        // Half-width 3: rows 18..=22 fully, the centre row y = 17 lies on the
        // bottom edge (included, with no coverage), y = 23 on the top one.
        assert!(r.covers(10, 17) && !r.covers(10, 23));
        let (along, across) = r.offsets(10, 17);
        assert_eq!(r.coverage(along, across), 0.0);
        let (along, across) = r.offsets(10, 20);
        assert_eq!(r.coverage(along, across), 1.0);
        // The ends: half a pixel past each endpoint, half covered there.
        let (along, across) = r.offsets(6, 20);
        assert_eq!(r.coverage(along, across), 0.5);
        assert!(!r.covers(27, 20) && !r.covers(5, 20));
    }

    #[test]
    fn rows_hold_every_covered_pixel() {
        let r = Rectangle::new(&v(4.2, 4.3), &v(27.7, 12.1), 3.0).unwrap();
        let clip = Rect {
            x0: 0,
            y0: 0,
            x1: 32,
            y1: 32,
        };
        let (y0, y1, x0, x1) = r.bounds(&clip).unwrap();
        for y in 0..32 {
            let (a, b) = if (y0..y1).contains(&y) {
                r.row(y, x0, x1)
            } else {
                (0, 0)
            };
            for x in 0..32 {
                if r.covers(x, y) {
                    assert!((a..b).contains(&x), "({x}, {y}) outside {a}..{b}");
                }
            }
        }
    }
}
