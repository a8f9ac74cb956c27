//! Triangle rasterization (OpenGL 1.5 §3.5.1).
//!
//! A fragment is produced for each pixel whose centre (x+½, y+½) lies inside
//! the triangle. Vertices are snapped to 1/256 pixel and the edge functions
//! are evaluated exactly in integers, so a centre on an edge shared by two
//! triangles goes to exactly one of them: the one for which that edge is a
//! left edge, or a bottom edge (in window coordinates, y up). This is the
//! rule llvmpipe applies.
//!
//! [`TriangleSetup::new`] does the per-triangle work once (edges, the rows
//! and columns it may cover, the attribute planes); [`TriangleSetup::shade_rows`]
//! then finds each row's covered run of pixels directly from the three edge
//! functions (no per-pixel inside tests) and hands it to the fragment stage.
//! The two halves are separate so that triangles can be binned by rows
//! (see `scene`) and shaded band by band.

use super::{Rect, WinVertex};
use crate::pipeline::fragment::{FragmentSetup, Lerp, Shading, Span, SpanFn, Targets};

/// Sub-pixel precision: 8 bits, as llvmpipe.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

#[inline]
fn snap(v: f32) -> i64 {
    // Round to nearest, ties to even, as llvmpipe's snapping does.
    (f64::from(v) * ONE as f64).round_ties_even() as i64
}

/// An attribute plane: value = base + dx·(x − rx) + dy·(y − ry) at the
/// centre of pixel (x, y), relative to the setup's reference pixel.
#[derive(Clone, Copy, Debug, Default)]
struct Plane {
    base: f32,
    dx: f32,
    dy: f32,
}

/// The edge from `a` to `b` of a counter-clockwise triangle, in fixed point.
#[derive(Clone, Copy, Debug)]
struct Edge {
    dx: i32,
    dy: i32,
    ax: i32,
    ay: i32,
    /// 0 when a centre exactly on the edge is inside (left and bottom
    /// edges), 1 when it is outside.
    bias: i32,
}

impl Edge {
    fn new(a: (i64, i64), b: (i64, i64)) -> Edge {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        // Interior on the left of a→b. Left edge: going down; bottom edge:
        // horizontal, going right.
        let included = dy < 0 || (dy == 0 && dx > 0);
        // Positions are within the guard band (±2^19 pixels), so these fit.
        Edge {
            dx: dx as i32,
            dy: dy as i32,
            ax: a.0 as i32,
            ay: a.1 as i32,
            bias: if included { 0 } else { 1 },
        }
    }

    /// Narrows `[lo, hi]` (pixel columns) to the centres of row `py` inside
    /// this edge; returns false when none are.
    #[inline]
    fn clamp_row(&self, py: i64, lo: &mut i64, hi: &mut i64) -> bool {
        let (dx, dy, ax, ay) = (
            i64::from(self.dx),
            i64::from(self.dy),
            i64::from(self.ax),
            i64::from(self.ay),
        );
        // E(px) = dx·(cy − ay) − dy·(cx − ax), cx = px·ONE + HALF; need E ≥ bias.
        let cy = py * ONE + HALF;
        let c = dx * (cy - ay) - dy * (HALF - ax);
        let k = -dy * ONE; // E(px) = c + k·px
        let need = i64::from(self.bias) - c; // k·px ≥ need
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

/// A triangle ready to be shaded row by row.
#[derive(Clone, Debug)]
pub struct TriangleSetup {
    edges: [Edge; 3],
    /// Rows and columns whose centres can be inside, within the clip rect.
    pub rows: (i32, i32),
    cols: (i32, i32),
    /// The reference pixel of the planes.
    rx: i32,
    ry: i32,
    z: Plane,
    q: Plane,
    color: [Plane; 4],
    secondary: [Plane; 3],
    shading: Shading,
    has_secondary: bool,
    flat: u32,
    span_fn: SpanFn,
    /// The fragment state, by index into the scene's list.
    pub fragment: u32,
}

impl TriangleSetup {
    /// Sets a triangle up, or `None` when it covers no pixel centre.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        v: [&WinVertex; 3],
        shading: Shading,
        has_secondary: bool,
        flat: u32,
        clip: &Rect,
        span_fn: SpanFn,
        fragment: u32,
    ) -> Option<TriangleSetup> {
        let p: [(i64, i64); 3] = [0, 1, 2].map(|i| (snap(v[i].x), snap(v[i].y)));
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
        if area == 0 {
            return None;
        }
        let min_x = p[0].0.min(p[1].0).min(p[2].0);
        let max_x = p[0].0.max(p[1].0).max(p[2].0);
        let min_y = p[0].1.min(p[1].1).min(p[2].1);
        let max_y = p[0].1.max(p[1].1).max(p[2].1);
        // Pixels whose centres are inside the bounding box (an empty range
        // for a triangle between two centres), within the clip rect.
        let px_lo = (min_x - HALF + ONE - 1).div_euclid(ONE).max(clip.x0 as i64);
        let px_hi = (max_x - HALF).div_euclid(ONE).min(clip.x1 as i64 - 1);
        let py_lo = (min_y - HALF + ONE - 1).div_euclid(ONE).max(clip.y0 as i64);
        let py_hi = (max_y - HALF).div_euclid(ONE).min(clip.y1 as i64 - 1);
        if px_lo > px_hi || py_lo > py_hi {
            return None;
        }
        // Counter-clockwise order for the edge functions.
        let q = if area > 0 {
            [p[0], p[1], p[2]]
        } else {
            [p[0], p[2], p[1]]
        };
        let edges = [Edge::new(q[0], q[1]), Edge::new(q[1], q[2]), Edge::new(q[2], q[0])];

        // Attribute planes from the snapped positions, relative to the
        // reference pixel (so values stay small and exact in f32).
        let (rx, ry) = (px_lo, py_lo);
        let pos = p.map(|(x, y)| ((x - rx * ONE) as f64 / ONE as f64, (y - ry * ONE) as f64 / ONE as f64));
        let det = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1) - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
        let (e1x, e1y) = (pos[1].0 - pos[0].0, pos[1].1 - pos[0].1);
        let (e2x, e2y) = (pos[2].0 - pos[0].0, pos[2].1 - pos[0].1);
        let plane = |a: [f64; 3]| -> Plane {
            let dx = ((a[1] - a[0]) * e2y - (a[2] - a[0]) * e1y) / det;
            let dy = ((a[2] - a[0]) * e1x - (a[1] - a[0]) * e2x) / det;
            // Value at the reference pixel's centre.
            let base = a[0] + dx * (0.5 - pos[0].0) + dy * (0.5 - pos[0].1);
            Plane {
                base: base as f32,
                dx: dx as f32,
                dy: dy as f32,
            }
        };
        let z = plane(v.map(|w| f64::from(w.z)));
        let mut setup = TriangleSetup {
            edges,
            rows: (py_lo as i32, py_hi as i32),
            cols: (px_lo as i32, px_hi as i32),
            rx: rx as i32,
            ry: ry as i32,
            z,
            q: Plane::default(),
            color: [Plane::default(); 4],
            secondary: [Plane::default(); 3],
            shading,
            has_secondary,
            flat,
            span_fn,
            fragment,
        };
        if shading != Shading::Flat {
            let perspective = shading == Shading::Perspective;
            let weight = |w: &WinVertex| if perspective { f64::from(w.inv_w) } else { 1.0 };
            setup.q = plane(v.map(|w| weight(w)));
            for k in 0..4 {
                setup.color[k] = plane(v.map(|w| f64::from(w.color[k]) * 255.0 * weight(w)));
            }
            if has_secondary {
                for k in 0..3 {
                    setup.secondary[k] = plane(v.map(|w| f64::from(w.secondary[k]) * 255.0 * weight(w)));
                }
            }
        }
        Some(setup)
    }

    /// Shades rows `y0..y1` (clipped to the triangle's own rows).
    pub fn shade_rows(&self, y0: i32, y1: i32, targets: &mut Targets<'_>, fragment: &FragmentSetup) {
        let lerp = |pl: &Plane, x: i32, y: i32| Lerp {
            start: pl.base + pl.dx * (x - self.rx) as f32 + pl.dy * (y - self.ry) as f32,
            step: pl.dx,
        };
        for py in y0.max(self.rows.0)..y1.min(self.rows.1 + 1) {
            let (mut lo, mut hi) = (i64::from(self.cols.0), i64::from(self.cols.1));
            if !self.edges.iter().all(|e| e.clamp_row(i64::from(py), &mut lo, &mut hi)) {
                continue;
            }
            let (lo, hi) = (lo as i32, hi as i32);
            let mut s = Span {
                y: py as usize,
                x0: lo as usize,
                x1: hi as usize + 1,
                flat: self.flat,
                ..Span::default()
            };
            s.z = lerp(&self.z, lo, py);
            if self.shading != Shading::Flat {
                s.q = lerp(&self.q, lo, py);
                for k in 0..4 {
                    s.color[k] = lerp(&self.color[k], lo, py);
                }
                if self.has_secondary {
                    for k in 0..3 {
                        s.secondary[k] = lerp(&self.secondary[k], lo, py);
                    }
                }
            }
            (self.span_fn)(targets, fragment, &s);
        }
    }
}
