//! Triangle rasterization (OpenGL 1.5 §3.5.1).
//!
//! A fragment is produced for each pixel whose centre (x+½, y+½) lies inside
//! the triangle. Vertices are snapped to 1/256 pixel and the edge functions
//! are evaluated exactly in integers, so a centre on an edge shared by two
//! triangles goes to exactly one of them: the one for which that edge is a
//! left edge, or a bottom edge (in window coordinates, y up). This is the
//! rule llvmpipe applies.
//!
//! Each row's covered run of pixels is found directly from the three edge
//! functions (no per-pixel inside tests) and handed to the fragment stage
//! with its interpolants.

use super::{Rect, WinVertex};
use crate::pipeline::fragment::FragmentSetup;
use crate::pipeline::fragment::{Lerp, Shading, Span, SpanFn, Targets};

/// Sub-pixel precision: 8 bits, as llvmpipe.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

#[inline]
fn snap(v: f32) -> i64 {
    // Round to nearest, ties to even, as llvmpipe's snapping does.
    (f64::from(v) * ONE as f64).round_ties_even() as i64
}

/// An attribute plane: value(x, y) = base + dx·(x − rx) + dy·(y − ry) at
/// pixel centres, relative to the reference pixel (rx, ry).
#[derive(Clone, Copy, Debug, Default)]
struct Plane {
    base: f64,
    dx: f64,
    dy: f64,
}

/// The edge from `a` to `b` of a counter-clockwise triangle, in fixed point.
struct Edge {
    dx: i64,
    dy: i64,
    ax: i64,
    ay: i64,
    /// 0 when a centre exactly on the edge is inside (left and bottom
    /// edges), 1 when it is outside.
    bias: i64,
}

impl Edge {
    fn new(a: (i64, i64), b: (i64, i64)) -> Edge {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        // Interior on the left of a→b. Left edge: going down; bottom edge:
        // horizontal, going right.
        let included = dy < 0 || (dy == 0 && dx > 0);
        Edge {
            dx,
            dy,
            ax: a.0,
            ay: a.1,
            bias: if included { 0 } else { 1 },
        }
    }

    /// Narrows `[lo, hi]` (pixel columns) to the centres of row `py` inside
    /// this edge; returns false when none are.
    #[inline]
    fn clamp_row(&self, py: i64, lo: &mut i64, hi: &mut i64) -> bool {
        // E(px) = dx·(cy − ay) − dy·(cx − ax), cx = px·ONE + HALF; need E ≥ bias.
        let cy = py * ONE + HALF;
        let c = self.dx * (cy - self.ay) - self.dy * (HALF - self.ax);
        let k = -self.dy * ONE; // E(px) = c + k·px
        let need = self.bias - c; // k·px ≥ need
        if k > 0 {
            *lo = (*lo).max(need.div_euclid(k) + i64::from(need.rem_euclid(k) != 0));
        } else if k < 0 {
            // px ≤ need / k, with k < 0: px ≤ floor((−need)/(−k)).
            *hi = (*hi).min((-need).div_euclid(-k));
        } else if need > 0 {
            return false;
        }
        lo <= hi
    }
}

/// Rasterizes one triangle into the spans `span_fn` shades.
pub fn fill(
    v: [&WinVertex; 3],
    shading: Shading,
    secondary: bool,
    flat: u32,
    clip: &Rect,
    frag: &FragmentSetup,
    span_fn: SpanFn,
    targets: &mut Targets<'_>,
) {
    let p: [(i64, i64); 3] = [0, 1, 2].map(|i| (snap(v[i].x), snap(v[i].y)));
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area == 0 {
        return;
    }
    // Counter-clockwise order for the edge functions.
    let order = if area > 0 { [0, 1, 2] } else { [0, 2, 1] };
    let q = order.map(|i| p[i]);
    let edges = [Edge::new(q[0], q[1]), Edge::new(q[1], q[2]), Edge::new(q[2], q[0])];

    // Rows and columns whose centres can be inside, within the clip rect.
    let min_x = p.iter().map(|c| c.0).min().unwrap_or(0);
    let max_x = p.iter().map(|c| c.0).max().unwrap_or(0);
    let min_y = p.iter().map(|c| c.1).min().unwrap_or(0);
    let max_y = p.iter().map(|c| c.1).max().unwrap_or(0);
    let px_lo = ((min_x - HALF).div_euclid(ONE)).max(clip.x0 as i64);
    let px_hi = ((max_x - HALF).div_euclid(ONE)).min(clip.x1 as i64 - 1);
    let py_lo = ((min_y - HALF).div_euclid(ONE)).max(clip.y0 as i64);
    let py_hi = ((max_y - HALF).div_euclid(ONE)).min(clip.y1 as i64 - 1);
    if px_lo > px_hi || py_lo > py_hi {
        return;
    }

    // Attribute planes from the snapped positions.
    let (rx, ry) = (px_lo, py_lo);
    let pos = p.map(|(x, y)| (x as f64 / ONE as f64, y as f64 / ONE as f64));
    let det = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1) - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
    let plane = |a: [f64; 3]| -> Plane {
        let dx = ((a[1] - a[0]) * (pos[2].1 - pos[0].1) - (a[2] - a[0]) * (pos[1].1 - pos[0].1)) / det;
        let dy = ((a[2] - a[0]) * (pos[1].0 - pos[0].0) - (a[1] - a[0]) * (pos[2].0 - pos[0].0)) / det;
        // Value at the reference pixel's centre.
        let base = a[0] + dx * (rx as f64 + 0.5 - pos[0].0) + dy * (ry as f64 + 0.5 - pos[0].1);
        Plane { base, dx, dy }
    };
    let z = plane(v.map(|w| f64::from(w.z)));
    let perspective = shading == Shading::Perspective;
    let weight = |w: &WinVertex| if perspective { f64::from(w.inv_w) } else { 1.0 };
    let q_plane = plane(v.map(|w| weight(w)));
    let mut color = [Plane::default(); 4];
    let mut spec = [Plane::default(); 3];
    if shading != Shading::Flat {
        for k in 0..4 {
            color[k] = plane(v.map(|w| f64::from(w.color[k]) * 255.0 * weight(w)));
        }
        if secondary {
            for k in 0..3 {
                spec[k] = plane(v.map(|w| f64::from(w.secondary[k]) * 255.0 * weight(w)));
            }
        }
    }

    let lerp_at = |pl: &Plane, x0: i64, y: i64| Lerp {
        start: (pl.base + pl.dx * (x0 - rx) as f64 + pl.dy * (y - ry) as f64) as f32,
        step: pl.dx as f32,
    };
    for py in py_lo..=py_hi {
        let (mut lo, mut hi) = (px_lo, px_hi);
        if !edges.iter().all(|e| e.clamp_row(py, &mut lo, &mut hi)) {
            continue;
        }
        let mut s = Span {
            y: py as usize,
            x0: lo as usize,
            x1: hi as usize + 1,
            z: lerp_at(&z, lo, py),
            flat,
            ..Span::default()
        };
        s.z.start += 0.5;
        if shading != Shading::Flat {
            s.q = lerp_at(&q_plane, lo, py);
            for k in 0..4 {
                s.color[k] = lerp_at(&color[k], lo, py);
            }
            if secondary {
                for k in 0..3 {
                    s.secondary[k] = lerp_at(&spec[k], lo, py);
                }
            }
        }
        span_fn(targets, frag, &s);
    }
}
