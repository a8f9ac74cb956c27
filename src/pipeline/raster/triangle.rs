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
//! (see `scene`) and shaded band by band; a [`PendingTriangle`] is binned
//! with only its [`Bounds`], and set up by the thread that shades it.

use std::ops::{Add, Mul, Sub};

use bytemuck::cast;
use wide::{f32x4, f32x8, i16x8, u8x16};

use super::{Rect, WinVertex};
use crate::pipeline::fragment::{
    FragmentSetup, FusedPixel, Lerp, PIXEL_COLOR, PIXEL_Q, PIXEL_Z, Span, SpanFn, SpanInterpolation, Targets,
};
use crate::pipeline::snap::{SUBPIXEL_BITS, snap_coordinate};
use crate::pipeline::texture::TextureStage;

const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// A vertex's snapped window position.
#[inline]
pub fn snap_position(w: &WinVertex) -> (i64, i64) {
    (snap_coordinate(w.x), snap_coordinate(w.y))
}

/// Twice the signed area of a snapped triangle, in (1/256 pixel)²:
/// positive when counter-clockwise.
#[inline]
pub fn snapped_area(p: &[(i64, i64); 3]) -> i64 {
    (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1)
}

/// An attribute plane: value = base + dx·(x − rx) + dy·(y − ry) at the
/// centre of pixel (x, y), relative to the setup's reference pixel.
#[derive(Clone, Copy, Debug, Default)]
pub struct Plane {
    base: f32,
    dx: f32,
    dy: f32,
}

/// The inline planes side by side, a lane each: depth ([`Z`]), 1/w ([`Q`])
/// and the four colour channels (from [`COLOR`]; the last two lanes are
/// unused). The set-up and each row work on all of them at once, with the
/// same IEEE operations in the same order for every lane as [`Plane`]'s
/// one at a time, so each value is the one a plane of its own would hold.
#[derive(Clone, Copy, Debug, Default)]
struct InlinePlanes {
    base: [f32; 8],
    dx: [f32; 8],
    dy: [f32; 8],
}

// The lanes a fragment's values take in `FusedPixel::write`.
const Z: usize = PIXEL_Z;
const Q: usize = PIXEL_Q;
const COLOR: usize = PIXEL_COLOR;

/// The largest bounding box [`TriangleSetup::shade_small`] takes, in
/// columns and rows: a triangle of about a pixel has one or two of each.
const SMALL_COLS: i32 = 2;
const SMALL_ROWS: i32 = 4;

/// What a triangle's planes are made from: its snapped positions relative
/// to the reference pixel (so values stay small and exact in f32), and the
/// reciprocal of its exact snapped area, which scales every plane.
#[derive(Clone, Copy)]
struct PlaneFrame {
    e1: (f32, f32),
    e2: (f32, f32),
    inv_det: f32,
    /// The reference pixel's centre relative to the first vertex.
    c: (f32, f32),
}

impl PlaneFrame {
    #[inline(always)]
    fn new(p: &[(i64, i64); 3], area: i64, rx: i64, ry: i64) -> PlaneFrame {
        let inv_one = 1.0 / ONE as f32;
        let rel = |c: (i64, i64)| ((c.0 - rx * ONE) as f32 * inv_one, (c.1 - ry * ONE) as f32 * inv_one);
        let (p0, p1, p2) = (rel(p[0]), rel(p[1]), rel(p[2]));
        PlaneFrame {
            e1: (p1.0 - p0.0, p1.1 - p0.1),
            e2: (p2.0 - p0.0, p2.1 - p0.1),
            inv_det: (ONE * ONE) as f32 / area as f32,
            c: (0.5 - p0.0, 0.5 - p0.1),
        }
    }

    /// The plane through values `a0`, `a1`, `a2` at the vertices.
    #[inline(always)]
    fn plane(&self, a0: f32, a1: f32, a2: f32) -> Plane {
        let ((e1x, e1y), (e2x, e2y), (cx, cy)) = (self.e1, self.e2, self.c);
        let (d1, d2) = (a1 - a0, a2 - a0);
        let dx = (d1 * e2y - d2 * e1y) * self.inv_det;
        let dy = (d2 * e1x - d1 * e2x) * self.inv_det;
        // The value at the reference pixel's centre.
        Plane {
            base: a0 + dx * cx + dy * cy,
            dx,
            dy,
        }
    }

    /// [`Self::plane`] of eight values at once, a lane each: (base, dx, dy).
    #[inline(always)]
    fn planes(&self, a0: f32x8, a1: f32x8, a2: f32x8) -> (f32x8, f32x8, f32x8) {
        self.planes_of(a0, a1, a2, f32x8::splat)
    }

    /// [`Self::planes`] of four values (the colour channels alone).
    #[inline(always)]
    fn planes4(&self, a0: f32x4, a1: f32x4, a2: f32x4) -> (f32x4, f32x4, f32x4) {
        self.planes_of(a0, a1, a2, f32x4::splat)
    }

    /// [`Self::plane`] of a vector of values, `splat` making a vector of
    /// one: every lane through the one-plane arithmetic, in its order.
    #[inline(always)]
    fn planes_of<V>(&self, a0: V, a1: V, a2: V, splat: impl Fn(f32) -> V) -> (V, V, V)
    where
        V: Copy + Add<Output = V> + Sub<Output = V> + Mul<Output = V>,
    {
        let ((e1x, e1y), (e2x, e2y), (cx, cy)) = (self.e1, self.e2, self.c);
        let (d1, d2) = (a1 - a0, a2 - a0);
        let inv_det = splat(self.inv_det);
        let dx = (d1 * splat(e2y) - d2 * splat(e1y)) * inv_det;
        let dy = (d2 * splat(e1x) - d1 * splat(e2x)) * inv_det;
        (a0 + dx * splat(cx) + dy * splat(cy), dx, dy)
    }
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

    /// Whether the centre at fixed-point (`cx`, `cy`) is inside this edge:
    /// the test [`Self::clamp_row`] and [`Self::clamp_row_narrow`] solve
    /// for a row's columns, the same integers and tie rule.
    #[cfg(test)]
    fn holds(&self, cx: i64, cy: i64) -> bool {
        let (dx, dy) = (i64::from(self.dx), i64::from(self.dy));
        dx * (cy - i64::from(self.ay)) - dy * (cx - i64::from(self.ax)) >= i64::from(self.bias)
    }

    /// The edge function at the centre at fixed-point (`cx`, `cy`) less
    /// the bias: the centre is inside when it is not negative (the
    /// integers of [`Self::holds`]).
    #[inline(always)]
    fn less_bias(&self, cx: i64, cy: i64) -> i64 {
        let (dx, dy) = (i64::from(self.dx), i64::from(self.dy));
        dx * (cy - i64::from(self.ay)) - dy * (cx - i64::from(self.ax)) - i64::from(self.bias)
    }

    /// [`Self::clamp_row`] for a narrow column range: steps along the row
    /// instead of dividing.
    #[inline]
    fn clamp_row_narrow(&self, py: i64, lo: &mut i64, hi: &mut i64) -> bool {
        let (dx, dy, ax, ay) = (
            i64::from(self.dx),
            i64::from(self.dy),
            i64::from(self.ax),
            i64::from(self.ay),
        );
        let cy = py * ONE + HALF;
        let k = -dy * ONE;
        let bias = i64::from(self.bias);
        if k > 0 {
            // Inside from some column on: move `lo` up to it.
            let mut e = dx * (cy - ay) - dy * (*lo * ONE + HALF - ax);
            while e < bias && *lo <= *hi {
                e += k;
                *lo += 1;
            }
        } else if k < 0 {
            // Inside up to some column: move `hi` down to it.
            let mut e = dx * (cy - ay) - dy * (*hi * ONE + HALF - ax);
            while e < bias && *lo <= *hi {
                e -= k;
                *hi -= 1;
            }
        } else if dx * (cy - ay) < bias {
            return false;
        }
        lo <= hi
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

/// The edges of a triangle at snapped positions `p` of twice signed area
/// `area`, in counter-clockwise order for the edge functions.
#[inline(always)]
fn ccw_edges(p: &[(i64, i64); 3], area: i64) -> [Edge; 3] {
    let q = if area > 0 {
        [p[0], p[1], p[2]]
    } else {
        [p[0], p[2], p[1]]
    };
    [Edge::new(q[0], q[1]), Edge::new(q[1], q[2]), Edge::new(q[2], q[0])]
}

/// The covered runs of a small triangle's rows (see
/// [`TriangleSetup::shade_small`]): for each row `rows.0 + k` of
/// `rows.0..rows.1`, its first and last covered columns (first > last:
/// none).
#[derive(Clone, Copy)]
struct SmallRuns {
    rows: (i32, i32),
    runs: [(i32, i32); SMALL_ROWS as usize],
}

impl SmallRuns {
    /// The runs of rows `rows.0..rows.1` (within the bounding box, at most
    /// [`SMALL_ROWS`]) over columns `cols` (inclusive, at most
    /// [`SMALL_COLS`]) whose first centre's edge functions are `edges`:
    /// each centre tested against the three edges, the integers and tie
    /// rule of the row walk ([`Edge::holds`]), so a row's covered pixels
    /// are the run the walk finds (the triangle is convex). `None` when no
    /// centre is covered.
    #[inline(always)]
    fn of(edges: &EdgeSteps, rows: (i32, i32), cols: (i32, i32)) -> Option<SmallRuns> {
        let mut out = SmallRuns {
            rows,
            runs: [(1, 0); SMALL_ROWS as usize],
        };
        debug_assert!(rows.1 - rows.0 <= SMALL_ROWS && cols.1 - cols.0 < SMALL_COLS);
        let EdgeSteps { mut at, right, up } = *edges;
        let two = cols.1 > cols.0;
        // A centre is inside when none of the three is negative: when
        // their bitwise or is not.
        let inside = |e: [i64; 3]| (e[0] | e[1] | e[2]) >= 0;
        let mut any = false;
        let n = (rows.1 - rows.0).max(0) as usize;
        for run in &mut out.runs[..n] {
            let first = inside(at);
            let second = two && inside([0, 1, 2].map(|k| at[k] + right[k]));
            *run = match (first, second) {
                (true, true) => (cols.0, cols.1),
                (true, false) => (cols.0, cols.0),
                (false, true) => (cols.1, cols.1),
                (false, false) => (1, 0),
            };
            any |= first | second;
            // The next row's (past the last row a centre outside the box,
            // whose values are not read: wrapping, not overflow).
            at = [0, 1, 2].map(|k| at[k].wrapping_add(up[k]));
        }
        any.then_some(out)
    }
}

/// A triangle's three edge functions less their biases ([`Edge::less_bias`])
/// at the centre of a pixel, and what a step a column right (−dy, in
/// pixels) and a row up (dx) adds to each: from centre to centre by
/// additions, the same integers as each made anew.
#[derive(Clone, Copy)]
struct EdgeSteps {
    at: [i64; 3],
    right: [i64; 3],
    up: [i64; 3],
}

impl EdgeSteps {
    /// Of `edges`, at the centre of pixel (`col`, `row`).
    #[inline(always)]
    fn of_edges(edges: &[Edge; 3], col: i32, row: i32) -> EdgeSteps {
        let (cx, cy) = (i64::from(col) * ONE + HALF, i64::from(row) * ONE + HALF);
        EdgeSteps {
            at: edges.map(|e| e.less_bias(cx, cy)),
            right: edges.map(|e| -i64::from(e.dy) * ONE),
            up: edges.map(|e| i64::from(e.dx) * ONE),
        }
    }

    /// [`Self::of_edges`] of `ccw_edges(p, area)`, from the positions
    /// without branches: the edges taken in `p`'s order, each turned round
    /// when `area` is negative (clockwise), which is what `ccw_edges`'
    /// reordering gives (the same three edges, each run the other way: its
    /// function negated, the tie rule of that direction; a function's
    /// integers do not depend on which end it is taken from).
    #[inline(always)]
    fn of_positions(p: &[(i64, i64); 3], area: i64, col: i32, row: i32) -> EdgeSteps {
        let (cx, cy) = (i64::from(col) * ONE + HALF, i64::from(row) * ONE + HALF);
        // 0 when counter-clockwise, −1 when not: `turn(x)` is x or −x.
        let m = area >> 63;
        let turn = |x: i64| (x ^ m) - m;
        let mut out = EdgeSteps {
            at: [0; 3],
            right: [0; 3],
            up: [0; 3],
        };
        for k in 0..3 {
            let (a, b) = (p[k], p[(k + 1) % 3]);
            let (dx, dy) = (turn(b.0 - a.0), turn(b.1 - a.1));
            // `Edge::new`'s tie rule for the edge as it is run.
            let included = (dy < 0) | ((dy == 0) & (dx > 0));
            out.at[k] = dx * (cy - a.1) - dy * (cx - a.0) - i64::from(!included);
            out.right[k] = -dy * ONE;
            out.up[k] = dx * ONE;
        }
        out
    }
}

/// A triangle ready to be shaded row by row.
///
/// The planes most triangles use (depth, 1/w, colour) are inline; the rest
/// (secondary colour, fog, texture coordinates) go to the scene's side list
/// of planes (`side`), so that a triangle stays small plain data (no drop,
/// no allocation) whatever the state: it is written once when binned and
/// read once per band it touches.
#[derive(Clone, Debug)]
pub struct TriangleSetup {
    edges: [Edge; 3],
    /// Rows and columns whose centres can be inside, within the clip rect.
    pub rows: (i32, i32),
    cols: (i32, i32),
    /// The reference pixel of the planes.
    rx: i32,
    ry: i32,
    /// Depth, 1/w and colour (1/w and colour all zero when flat; 1/w the
    /// constant 1 when linear).
    planes: InlinePlanes,
    /// Where this triangle's planes start in the side list: the secondary
    /// colour's three (with `has_secondary`), then the 1/w plane and the fog
    /// coordinate's (with `fog`), then s/w, t/w, q/w and r/w per textured
    /// unit, by slot (`tex_units` of them).
    side: u32,
    tex_units: u8,
    fog: bool,
    has_secondary: bool,
    /// How its colour is interpolated (for [`Self::shade_small`]; the
    /// span function was chosen for it).
    shading: SpanInterpolation,
    flat: u32,
    span_fn: SpanFn,
    /// The fragment state, by index into the scene's list.
    pub fragment: u32,
}

/// What binning needs of a triangle before its set-up: twice its snapped
/// area and the pixels whose centres its bounding box may hold, within the
/// clip rect.
#[derive(Clone, Copy, Debug)]
pub struct Bounds {
    area: i64,
    /// Rows and columns, inclusive.
    pub rows: (i32, i32),
    cols: (i32, i32),
}

impl Bounds {
    /// The bounds of a triangle at snapped positions `p`, or `None` when it
    /// covers no pixel centre (zero area, or between two centres).
    #[inline(always)]
    pub fn of(p: &[(i64, i64); 3], clip: &Rect) -> Option<Bounds> {
        let area = snapped_area(p);
        if area == 0 {
            return None;
        }
        let min_x = p[0].0.min(p[1].0).min(p[2].0);
        let max_x = p[0].0.max(p[1].0).max(p[2].0);
        let min_y = p[0].1.min(p[1].1).min(p[2].1);
        let max_y = p[0].1.max(p[1].1).max(p[2].1);
        // Pixels whose centres are inside the bounding box (an empty range
        // for a triangle between two centres), within the clip rect.
        // (Shifts are floor divisions by ONE.)
        let px_lo = ((min_x - HALF + ONE - 1) >> SUBPIXEL_BITS).max(clip.x0 as i64);
        let px_hi = ((max_x - HALF) >> SUBPIXEL_BITS).min(clip.x1 as i64 - 1);
        let py_lo = ((min_y - HALF + ONE - 1) >> SUBPIXEL_BITS).max(clip.y0 as i64);
        let py_hi = ((max_y - HALF) >> SUBPIXEL_BITS).min(clip.y1 as i64 - 1);
        if px_lo > px_hi || py_lo > py_hi {
            return None;
        }
        // Within the clip rect (a framebuffer's), so these fit.
        Some(Bounds {
            area,
            rows: (py_lo as i32, py_hi as i32),
            cols: (px_lo as i32, px_hi as i32),
        })
    }

    /// [`Self::of`] for snapped positions in 32 bits (as the transform
    /// stage keeps them, within ±2^30) whose twice signed area is `area`
    /// ([`snapped_area`] of them): the same bounds, the corners' extremes
    /// and their pixels found in 32-bit integers (which hold them: within
    /// ±2^30, a centre's offsets of under a pixel do not overflow).
    #[inline(always)]
    pub fn of_snapped(p: &[[i32; 2]; 3], area: i64, clip: &Rect) -> Option<Bounds> {
        debug_assert!(p.iter().flatten().all(|c| c.unsigned_abs() <= 1 << 30));
        if area == 0 {
            return None;
        }
        let [[x0, y0], [x1, y1], [x2, y2]] = *p;
        let (half, one) = (HALF as i32, ONE as i32);
        let (min_x, max_x) = (x0.min(x1).min(x2), x0.max(x1).max(x2));
        let (min_y, max_y) = (y0.min(y1).min(y2), y0.max(y1).max(y2));
        // The clip rect is a framebuffer's (at most `MAX_DIMENSION` a side).
        let px_lo = ((min_x - half + one - 1) >> SUBPIXEL_BITS).max(clip.x0 as i32);
        let px_hi = ((max_x - half) >> SUBPIXEL_BITS).min(clip.x1 as i32 - 1);
        let py_lo = ((min_y - half + one - 1) >> SUBPIXEL_BITS).max(clip.y0 as i32);
        let py_hi = ((max_y - half) >> SUBPIXEL_BITS).min(clip.y1 as i32 - 1);
        if px_lo > px_hi || py_lo > py_hi {
            return None;
        }
        Some(Bounds {
            area,
            rows: (py_lo, py_hi),
            cols: (px_lo, px_hi),
        })
    }

    /// The pixels of the bounding box within the clip rect: a bound on the
    /// triangle's fragments, by which the scene weighs its work.
    pub fn pixels(&self) -> u64 {
        let rows = (self.rows.1 - self.rows.0 + 1) as u64;
        let cols = (self.cols.1 - self.cols.0 + 1) as u64;
        rows * cols
    }
}

/// A triangle binned before its set-up, to be set up by the thread that
/// shades it ([`Self::setup`]): what [`TriangleSetup::new`] reads of a
/// triangle without a secondary colour, fog or textures (no side planes),
/// the values exactly as they were, so that the set-up is the same
/// arithmetic on the same numbers wherever it runs. Its [`Bounds`] are
/// kept without the area (the set-up works it out again from `p`) and
/// with the columns in 16 bits, so that the record is 128 bytes (binning
/// writes a million a frame; larger, each was copied into the scene by a
/// call of `memcpy`).
#[derive(Clone, Copy, Debug)]
pub struct PendingTriangle {
    /// Snapped positions (within ±2^30, see `snap_coordinate`).
    p: [[i32; 2]; 3],
    /// The bounds' rows, inclusive.
    pub rows: (i32, i32),
    /// The bounds' columns, inclusive (see [`Self::fits`]).
    cols: [u16; 2],
    z: [f32; 3],
    inv_w: [f32; 3],
    color: [[f32; 4]; 3],
    shading: SpanInterpolation,
    flat: u32,
    span_fn: SpanFn,
    /// The fragment state, by index into the scene's list.
    pub fragment: u32,
}

impl PendingTriangle {
    /// Whether a triangle of these bounds can be binned pending: its
    /// columns fit in 16 bits (always, within a framebuffer of at most
    /// `MAX_DIMENSION` columns; bounds are within the clip rect, so not
    /// negative).
    #[inline(always)]
    pub fn fits(bounds: &Bounds) -> bool {
        bounds.cols.0 >= 0 && bounds.cols.1 <= i32::from(u16::MAX)
    }

    /// The pixels of its bounding box ([`Bounds::pixels`]).
    #[inline(always)]
    pub fn pixels(&self) -> u64 {
        let rows = (self.rows.1 - self.rows.0 + 1) as u64;
        let cols = u64::from(self.cols[1] - self.cols[0]) + 1;
        rows * cols
    }

    /// The bounds it was binned with.
    #[inline]
    fn bounds(&self) -> Bounds {
        let p = self.p.map(|[x, y]| (i64::from(x), i64::from(y)));
        Bounds {
            area: snapped_area(&p),
            rows: self.rows,
            cols: (i32::from(self.cols[0]), i32::from(self.cols[1])),
        }
    }

    /// A triangle at snapped positions `p` within `bounds` (from
    /// [`Bounds::of`], which [`Self::fits`]), to be set up as
    /// `TriangleSetup::new` would with no secondary colour, no fog and no
    /// textures.
    #[inline(always)]
    pub fn new(
        v: [&WinVertex; 3],
        p: [(i64, i64); 3],
        bounds: Bounds,
        shading: SpanInterpolation,
        flat: u32,
        span_fn: SpanFn,
        fragment: u32,
    ) -> PendingTriangle {
        Self::of_parts(
            p.map(|(x, y)| [x as i32, y as i32]),
            v.map(|w| w.z),
            v.map(|w| w.inv_w),
            v.map(|w| w.color.to_array()),
            bounds,
            shading,
            flat,
            span_fn,
            fragment,
        )
    }

    /// [`Self::new`] from the parts its window vertices would carry: the
    /// snapped positions `snap`, depths `z`, `inv_w` and the colours of the
    /// face drawn.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn of_parts(
        snap: [[i32; 2]; 3],
        z: [f32; 3],
        inv_w: [f32; 3],
        color: [[f32; 4]; 3],
        bounds: Bounds,
        shading: SpanInterpolation,
        flat: u32,
        span_fn: SpanFn,
        fragment: u32,
    ) -> PendingTriangle {
        debug_assert!(Self::fits(&bounds));
        PendingTriangle {
            p: snap,
            rows: bounds.rows,
            cols: [bounds.cols.0 as u16, bounds.cols.1 as u16],
            z,
            inv_w,
            color,
            shading,
            flat,
            span_fn,
            fragment,
        }
    }

    /// Whether [`Self::shade_small`] may shade it: a bounding box of at
    /// most [`SMALL_COLS`] × [`SMALL_ROWS`] pixels.
    #[inline(always)]
    pub fn is_small(&self) -> bool {
        i32::from(self.cols[1] - self.cols[0]) < SMALL_COLS && self.rows.1 - self.rows.0 < SMALL_ROWS
    }

    /// [`TriangleSetup::shade_small`] of its set-up ([`Self::setup`]) in
    /// rows `y0..y1`, the set-up's planes made only when a centre there is
    /// covered (the edges first: a tiny triangle often covers none), and
    /// kept where they are made.
    /// Without a depth test and perspective, only the colour planes are
    /// made ([`Self::write_color_runs`]).
    #[inline(never)]
    pub fn shade_small(&self, y0: i32, y1: i32, targets: &mut Targets<'_>, fragment: &FragmentSetup) {
        debug_assert!(self.is_small() && FusedPixel::takes(fragment));
        let p = self.p.map(|[x, y]| (i64::from(x), i64::from(y)));
        let rows = (y0.max(self.rows.0), y1.min(self.rows.1 + 1));
        let cols = (i32::from(self.cols[0]), i32::from(self.cols[1]));
        let area = snapped_area(&p);
        let edges = EdgeSteps::of_positions(&p, area, cols.0, rows.0);
        let Some(runs) = SmallRuns::of(&edges, rows, cols) else {
            return;
        };
        if fragment.depth.is_none() && self.shading != SpanInterpolation::Perspective {
            self.write_color_runs(&p, area, &runs, targets, fragment.color_mask);
        } else {
            self.setup().write_runs(&runs, targets, fragment);
        }
    }

    /// The pixels of `runs` (found from its edges; `p` are its positions,
    /// `area` twice its signed area) under a state without a depth test,
    /// flat or linear, whose colour mask is `mask`: what
    /// [`TriangleSetup::write_runs`] writes, without the planes it does not
    /// read. Linear, the four colour planes are made as the set-up's eight
    /// lanes make them (the same operations on each lane, four lanes instead
    /// of eight: no depth, no 1/w), and each pixel's colour is
    /// [`FusedPixel::write`]'s from their values (times 1/w = 1, clamped to
    /// [0, 255], rounded); flat, the triangle's flat colour.
    #[inline(always)]
    fn write_color_runs(&self, p: &[(i64, i64); 3], area: i64, runs: &SmallRuns, t: &mut Targets<'_>, mask: u32) {
        debug_assert!(self.shading != SpanInterpolation::Perspective);
        if mask == 0 {
            return;
        }
        let mut write = |px: i32, py: i32, color: u32| {
            let at = (py as usize - t.y0) * t.width + px as usize;
            let put = |dst: &mut u32| *dst = (color & mask) | (*dst & !mask);
            put(&mut t.color[at]);
            if let Some(c2) = t.color2.as_deref_mut() {
                put(&mut c2[at]);
            }
        };
        let covered = (runs.rows.0..runs.rows.1)
            .zip(runs.runs)
            .filter(|&(_, (lo, hi))| lo <= hi);
        if self.shading == SpanInterpolation::Flat {
            for (py, (lo, hi)) in covered {
                for px in lo..=hi {
                    write(px, py, self.flat);
                }
            }
            return;
        }
        // `plain_in_frame`'s planes: the reference pixel is the bounds'
        // first, the colours scaled by 255 · q with q = 1.
        let (rx, ry) = (i32::from(self.cols[0]), self.rows.0);
        let frame = PlaneFrame::new(p, area, i64::from(rx), i64::from(ry));
        let scale = f32x4::splat(255.0 * 1.0);
        let lanes = |i: usize| f32x4::from(self.color[i]) * scale;
        let (base, dx, dy) = frame.planes4(lanes(0), lanes(1), lanes(2));
        let at = |d: i32| f32x4::splat(d as f32);
        for (py, (lo, hi)) in covered {
            // The row's span starts at `lo` (see `rows_in`).
            let start = base + dx * at(lo - rx) + dy * at(py - ry);
            for px in lo..=hi {
                let v = start + dx * at(px - lo);
                let byte = (v * f32x4::ONE)
                    .fast_max(f32x4::ZERO)
                    .fast_min(f32x4::splat(255.0))
                    .fast_round_int();
                // Channel k to byte k: packs that saturate nothing (the
                // values are in [0, 255]).
                let word = i16x8::from_i32x8_saturate(cast([byte, byte]));
                write(px, py, cast::<u8x16, [u32; 4]>(u8x16::narrow_i16x8(word, word))[0]);
            }
        }
    }

    /// The set-up `TriangleSetup::new` gives this triangle.
    #[inline(always)]
    pub fn setup(&self) -> TriangleSetup {
        let p = self.p.map(|[x, y]| (i64::from(x), i64::from(y)));
        TriangleSetup::plain(
            self.z,
            self.inv_w,
            self.color,
            p,
            self.bounds(),
            self.shading,
            self.flat,
            self.span_fn,
            self.fragment,
        )
    }
}

impl TriangleSetup {
    /// Sets a triangle up, or `None` when it covers no pixel centre. `p` are
    /// the vertices' snapped positions ([`snap_position`]); planes beyond
    /// the inline ones are appended to `side`.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn new(
        v: [&WinVertex; 3],
        p: [(i64, i64); 3],
        shading: SpanInterpolation,
        has_secondary: bool,
        flat: u32,
        clip: &Rect,
        span_fn: SpanFn,
        fragment: u32,
        fog: bool,
        textures: Option<&[TextureStage]>,
        side: &mut Vec<Plane>,
    ) -> Option<TriangleSetup> {
        let bounds = Bounds::of(&p, clip)?;
        Some(Self::within(
            v,
            p,
            bounds,
            shading,
            has_secondary,
            flat,
            span_fn,
            fragment,
            fog,
            textures,
            side,
        ))
    }

    /// [`Self::new`] for a triangle whose bounds are known.
    #[allow(clippy::too_many_arguments)]
    fn within(
        v: [&WinVertex; 3],
        p: [(i64, i64); 3],
        bounds: Bounds,
        shading: SpanInterpolation,
        has_secondary: bool,
        flat: u32,
        span_fn: SpanFn,
        fragment: u32,
        fog: bool,
        textures: Option<&[TextureStage]>,
        side: &mut Vec<Plane>,
    ) -> TriangleSetup {
        let (mut tri, frame) = Self::plain_in_frame(
            v.map(|w| w.z),
            v.map(|w| w.inv_w),
            v.map(|w| w.color.to_array()),
            p,
            bounds,
            shading,
            flat,
            span_fn,
            fragment,
        );
        let plane = |a0: f32, a1: f32, a2: f32| frame.plane(a0, a1, a2);
        let (w0, w1, w2) = (v[0], v[1], v[2]);
        tri.side = side.len() as u32;
        let smooth = shading != SpanInterpolation::Flat;
        if smooth && has_secondary {
            let (q0, q1, q2) = if shading == SpanInterpolation::Perspective {
                (w0.inv_w, w1.inv_w, w2.inv_w)
            } else {
                (1.0, 1.0, 1.0)
            };
            let (s0, s1, s2) = (255.0 * q0, 255.0 * q1, 255.0 * q2);
            side.extend((0..3).map(|k| plane(w0.secondary[k] * s0, w1.secondary[k] * s1, w2.secondary[k] * s2)));
        }
        if fog {
            // Perspective-correct whatever the shading (a flat triangle's
            // colour needs no q, its fog coordinate does).
            let (q0, q1, q2) = if shading == SpanInterpolation::Linear {
                (1.0, 1.0, 1.0)
            } else {
                (w0.inv_w, w1.inv_w, w2.inv_w)
            };
            side.extend([plane(q0, q1, q2), plane(w0.fog * q0, w1.fog * q1, w2.fog * q2)]);
        }
        if let Some(stages) = textures {
            // Always perspective-correct (§3.8: coordinates over w).
            let (q0, q1, q2) = (w0.inv_w, w1.inv_w, w2.inv_w);
            for stage in stages {
                let u = stage.unit();
                let (t0, t1, t2) = (w0.tex.units[u], w1.tex.units[u], w2.tex.units[u]);
                let at = |k: usize| plane(t0[k] * q0, t1[k] * q1, t2[k] * q2);
                side.extend([at(0), at(1), at(3), at(2)]);
            }
            tri.tex_units = stages.len() as u8;
        }
        tri.fog = fog;
        tri.has_secondary = has_secondary && smooth;
        tri
    }

    /// The set-up of a triangle without side planes (no secondary colour,
    /// fog or textures) from its vertices' depths `z`, `inv_w` and colours:
    /// what [`Self::within`] gives it, made where it is needed (a band's
    /// [`PendingTriangle::setup`] inlines it: no window vertices, no call).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn plain(
        z: [f32; 3],
        inv_w: [f32; 3],
        color: [[f32; 4]; 3],
        p: [(i64, i64); 3],
        bounds: Bounds,
        shading: SpanInterpolation,
        flat: u32,
        span_fn: SpanFn,
        fragment: u32,
    ) -> TriangleSetup {
        Self::plain_in_frame(z, inv_w, color, p, bounds, shading, flat, span_fn, fragment).0
    }

    /// [`Self::plain`], with the frame its planes were made in (for the
    /// side planes of [`Self::within`]).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn plain_in_frame(
        z: [f32; 3],
        inv_w: [f32; 3],
        color: [[f32; 4]; 3],
        p: [(i64, i64); 3],
        bounds: Bounds,
        shading: SpanInterpolation,
        flat: u32,
        span_fn: SpanFn,
        fragment: u32,
    ) -> (TriangleSetup, PlaneFrame) {
        let Bounds { area, rows, cols } = bounds;
        let (rx, ry) = (i64::from(cols.0), i64::from(rows.0));
        let edges = ccw_edges(&p, area);
        let frame = PlaneFrame::new(&p, area, rx, ry);
        // Flat: only depth is interpolated (the other planes stay zero).
        let q = if shading == SpanInterpolation::Perspective {
            inv_w
        } else {
            [1.0; 3]
        };
        let smooth = shading != SpanInterpolation::Flat;
        let lanes = |i: usize| -> f32x8 {
            if !smooth {
                return f32x8::from([z[i], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
            }
            let (s, c) = (255.0 * q[i], color[i]);
            f32x8::from([z[i], q[i], c[0] * s, c[1] * s, c[2] * s, c[3] * s, 0.0, 0.0])
        };
        let (base, dx, dy) = frame.planes(lanes(0), lanes(1), lanes(2));
        let mut planes = InlinePlanes {
            base: base.to_array(),
            dx: dx.to_array(),
            dy: dy.to_array(),
        };
        if !smooth {
            // Zero planes, whatever the signs of the products of zero.
            for k in Q..8 {
                (planes.base[k], planes.dx[k], planes.dy[k]) = (0.0, 0.0, 0.0);
            }
        } else if shading == SpanInterpolation::Linear {
            // Equal 1/w at the vertices is the constant 1 (what the plane
            // of three ones is), without the arithmetic's signs of zero.
            (planes.base[Q], planes.dx[Q], planes.dy[Q]) = (1.0, 0.0, 0.0);
        }
        let tri = TriangleSetup {
            edges,
            rows,
            cols,
            rx: rx as i32,
            ry: ry as i32,
            planes,
            side: 0,
            tex_units: 0,
            fog: false,
            has_secondary: false,
            shading,
            flat,
            span_fn,
            fragment,
        };
        (tri, frame)
    }

    /// The pixels of its bounding box within the clip rect: a bound on its
    /// fragments, by which the scene weighs its work.
    pub fn bounding_pixels(&self) -> u64 {
        let rows = (self.rows.1 - self.rows.0 + 1) as u64;
        let cols = (self.cols.1 - self.cols.0 + 1) as u64;
        rows * cols
    }

    /// Whether it has planes in the scene's side list (secondary colour,
    /// fog or texture coordinates).
    #[inline]
    fn has_side_planes(&self) -> bool {
        self.has_secondary || self.fog || self.tex_units != 0
    }

    /// Whether [`Self::shade_small`] may shade it: no side planes, and a
    /// bounding box of at most [`SMALL_COLS`] × [`SMALL_ROWS`] pixels.
    #[inline(always)]
    pub fn is_small(&self) -> bool {
        !self.has_side_planes() && self.cols.1 - self.cols.0 < SMALL_COLS && self.rows.1 - self.rows.0 < SMALL_ROWS
    }

    /// [`Self::shade_rows`] of a small triangle ([`Self::is_small`]) under
    /// a state [`FusedPixel::takes`], pixel by pixel, with the bytes of its
    /// span function: the covered centres found by testing each
    /// ([`SmallRuns`]), then each covered pixel's values as its span's
    /// chunk computes them (the row's start at its first covered pixel,
    /// then start + step · offset), written by [`FusedPixel::write`].
    /// Without the span, its set-up and the row walk, a pixel or two cost
    /// a fraction of a span call.
    pub fn shade_small(&self, y0: i32, y1: i32, targets: &mut Targets<'_>, fragment: &FragmentSetup) {
        debug_assert!(self.is_small() && FusedPixel::takes(fragment));
        let rows = (y0.max(self.rows.0), y1.min(self.rows.1 + 1));
        let edges = EdgeSteps::of_edges(&self.edges, self.cols.0, rows.0);
        if let Some(runs) = SmallRuns::of(&edges, rows, self.cols) {
            self.write_runs(&runs, targets, fragment);
        }
    }

    /// The pixels of `runs` (found from this triangle's edges), written.
    #[inline(always)]
    fn write_runs(&self, runs: &SmallRuns, targets: &mut Targets<'_>, fragment: &FragmentSetup) {
        let pixel = FusedPixel::new(fragment, self.shading, self.flat);
        let (base, dx, dy) = (
            f32x8::from(self.planes.base),
            f32x8::from(self.planes.dx),
            f32x8::from(self.planes.dy),
        );
        let at = |d: i32| f32x8::splat(d as f32);
        for (py, &(lo, hi)) in (runs.rows.0..runs.rows.1).zip(&runs.runs) {
            if lo > hi {
                continue;
            }
            // The row's span starts at `lo` (see `rows_in`).
            let start = base + dx * at(lo - self.rx) + dy * at(py - self.ry);
            for px in lo..=hi {
                pixel.write(targets, px as usize, py as usize, start + dx * at(px - lo));
            }
        }
    }

    /// Shades rows `y0..y1` (clipped to the triangle's own rows).
    /// `side` is the scene's side list of planes.
    pub fn shade_rows(&self, y0: i32, y1: i32, targets: &mut Targets<'_>, fragment: &FragmentSetup, side: &[Plane]) {
        // One span for every row (it is large): each row sets what it uses.
        let mut s = Span::default();
        self.shade_rows_in(&mut s, y0, y1, targets, fragment, side);
    }

    /// [`Self::shade_rows`] through `plain`, a span kept by the caller from
    /// triangle to triangle (a band's), which holds the default value in
    /// every field but those a triangle without side planes sets for each
    /// row (row, columns, depth, 1/w, colour) and `flat`: such a triangle
    /// shades through it, leaving it so, and saves making a cleared span
    /// (a large one) for each. A triangle with side planes makes its own.
    #[inline]
    pub fn shade_rows_reusing(
        &self,
        plain: &mut Span,
        y0: i32,
        y1: i32,
        targets: &mut Targets<'_>,
        fragment: &FragmentSetup,
        side: &[Plane],
    ) {
        if self.has_side_planes() {
            self.shade_rows(y0, y1, targets, fragment, side);
        } else {
            self.shade_rows_in(plain, y0, y1, targets, fragment, side);
        }
    }

    /// [`Self::shade_rows`] through span `s`, which holds default values
    /// in the fields this triangle does not set for each row.
    fn shade_rows_in(
        &self,
        s: &mut Span,
        y0: i32,
        y1: i32,
        targets: &mut Targets<'_>,
        fragment: &FragmentSetup,
        side: &[Plane],
    ) {
        // Narrow triangles step along their few columns; wide ones divide.
        // Each way is a loop of its own, so that a small triangle (a row
        // or two) does not pay for what the other way prepares.
        if self.cols.1 - self.cols.0 < 8 {
            self.rows_in::<true>(s, y0, y1, targets, fragment, side);
        } else {
            self.rows_in::<false>(s, y0, y1, targets, fragment, side);
        }
    }

    /// [`Self::shade_rows_in`], finding each row's columns by stepping
    /// (`NARROW`) or by dividing.
    #[inline(never)]
    fn rows_in<const NARROW: bool>(
        &self,
        s: &mut Span,
        y0: i32,
        y1: i32,
        targets: &mut Targets<'_>,
        fragment: &FragmentSetup,
        side: &[Plane],
    ) {
        let lerp = |pl: &Plane, x: i32, y: i32| Lerp {
            start: pl.base + pl.dx * (x - self.rx) as f32 + pl.dy * (y - self.ry) as f32,
            step: pl.dx,
        };
        // This triangle's side planes, in the order `new` appends them.
        let mut rest = &side[self.side as usize..];
        let mut take = |n: usize| {
            let (mine, after) = rest.split_at(n);
            rest = after;
            mine
        };
        let secondary = take(if self.has_secondary { 3 } else { 0 });
        let fog = take(if self.fog { 2 } else { 0 });
        let tex = take(4 * usize::from(self.tex_units));
        let (base, dx, dy) = (
            f32x8::from(self.planes.base),
            f32x8::from(self.planes.dx),
            f32x8::from(self.planes.dy),
        );
        s.flat = self.flat;
        for py in y0.max(self.rows.0)..y1.min(self.rows.1 + 1) {
            let (mut lo, mut hi) = (i64::from(self.cols.0), i64::from(self.cols.1));
            let inside = if NARROW {
                self.edges
                    .iter()
                    .all(|e| e.clamp_row_narrow(i64::from(py), &mut lo, &mut hi))
            } else {
                self.edges.iter().all(|e| e.clamp_row(i64::from(py), &mut lo, &mut hi))
            };
            if !inside {
                continue;
            }
            let (lo, hi) = (lo as i32, hi as i32);
            (s.y, s.x0, s.x1) = (py as usize, lo as usize, hi as usize + 1);
            // `lerp` of every inline plane at once. A flat triangle's zero
            // planes give zero (+0: the offsets are not negative), the
            // default its span holds.
            let at = |d: i32| f32x8::splat(d as f32);
            let start = (base + dx * at(lo - self.rx) + dy * at(py - self.ry)).to_array();
            let step = self.planes.dx;
            s.z = Lerp {
                start: start[Z],
                step: step[Z],
            };
            s.q = Lerp {
                start: start[Q],
                step: step[Q],
            };
            for k in 0..4 {
                s.color[k] = Lerp {
                    start: start[COLOR + k],
                    step: step[COLOR + k],
                };
            }
            for (l, plane) in s.secondary.iter_mut().zip(secondary) {
                *l = lerp(plane, lo, py);
            }
            if let [q, f] = fog {
                s.q = lerp(q, lo, py);
                s.fog = lerp(f, lo, py);
            }
            for (slot, t) in tex.chunks_exact(4).enumerate() {
                for (k, plane) in t.iter().enumerate() {
                    s.tex[slot][k] = lerp(plane, lo, py);
                    s.tex_dy[slot][k] = plane.dy;
                }
            }
            (self.span_fn)(targets, fragment, s);
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn snapping_saturates_far_beyond_the_guard_band() {
        let limit = 1i64 << 30;
        assert_eq!(snap_coordinate(f32::INFINITY), limit);
        assert_eq!(snap_coordinate(f32::NEG_INFINITY), -limit);
        assert_eq!(snap_coordinate(f32::NAN), 0);
        assert_eq!(snap_coordinate(1.5e6), 384_000_000);
        assert_eq!(snap_coordinate(0.5 / 256.0), 0);
        assert_eq!(snap_coordinate(1.5 / 256.0), 2);
        let far = [(0, 0), (limit, 0), (-limit, limit)];
        assert!(snapped_area(&far) > 0);
    }

    use super::*;
    use crate::abi::gl::*;
    use glam::Vec4;

    /// A small deterministic generator (no test dependency needed).
    fn next(seed: &mut u64) -> i64 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((*seed >> 33) % 4096) as i64 - 2048
    }

    #[test]
    fn stepping_and_dividing_find_the_same_columns() {
        let mut seed = 7;
        for _ in 0..20_000 {
            let a = (next(&mut seed), next(&mut seed));
            let b = (next(&mut seed), next(&mut seed));
            let e = Edge::new(a, b);
            let py = next(&mut seed) / 256;
            let lo0 = next(&mut seed) / 256;
            let hi0 = lo0 + (next(&mut seed).rem_euclid(8));
            let (mut l1, mut h1, mut l2, mut h2) = (lo0, hi0, lo0, hi0);
            let r1 = e.clamp_row(py, &mut l1, &mut h1);
            let r2 = e.clamp_row_narrow(py, &mut l2, &mut h2);
            assert_eq!(r1, r2, "{a:?} {b:?} row {py} cols {lo0}..={hi0}");
            if r1 {
                assert_eq!((l1, h1), (l2, h2), "{a:?} {b:?} row {py} cols {lo0}..={hi0}");
            }
        }
    }

    #[test]
    fn a_pending_triangle_is_small() {
        // Larger, binning copied each into the scene by a call of memcpy.
        assert!(std::mem::size_of::<PendingTriangle>() <= 128);
        let clip = Rect {
            x0: 0,
            y0: 0,
            x1: 70_000,
            y1: 4,
        };
        let wide = |x: i64| Bounds::of(&[(x, 0), (x + 512, 0), (x, 512)], &clip);
        assert!(wide(0).is_some_and(|b| PendingTriangle::fits(&b)));
        assert!(wide(66_000 * 256).is_some_and(|b| !PendingTriangle::fits(&b)));
    }

    #[test]
    fn a_pending_triangle_sets_up_as_at_once() {
        let f = FragmentSetup::plain();
        let clip = Rect {
            x0: 3,
            y0: 2,
            x1: 13,
            y1: 11,
        };
        let mut seed = 11;
        let unit = |seed: &mut u64| (next(seed) + 2048) as f32 / 4096.0;
        let mut set_up = 0;
        for k in 0..3000 {
            let shading = [
                SpanInterpolation::Flat,
                SpanInterpolation::Linear,
                SpanInterpolation::Perspective,
            ][k % 3];
            let span_fn = crate::pipeline::fragment::select_span_fn(&f, shading, false);
            // Small triangles over the clip rect's edges, some of no area.
            let w: [WinVertex; 3] = std::array::from_fn(|_| WinVertex {
                x: 8.0 + next(&mut seed) as f32 / 256.0,
                y: 6.0 + next(&mut seed) as f32 / 256.0,
                z: unit(&mut seed) * 16_777_215.0,
                inv_w: 0.25 + unit(&mut seed),
                color: Vec4::new(unit(&mut seed), unit(&mut seed), unit(&mut seed), unit(&mut seed)),
                ..WinVertex::default()
            });
            let v = [&w[0], &w[1], &w[2]];
            let p = v.map(snap_position);
            let flat = k as u32 * 77;
            let at_once = TriangleSetup::new(
                v,
                p,
                shading,
                false,
                flat,
                &clip,
                span_fn,
                5,
                false,
                None,
                &mut Vec::new(),
            );
            let pending = Bounds::of(&p, &clip).map(|b| PendingTriangle::new(v, p, b, shading, flat, span_fn, 5));
            assert_eq!(at_once.is_some(), pending.is_some(), "{p:?}");
            if let (Some(a), Some(b)) = (at_once, pending) {
                // Debug shows each f32 exactly (the shortest form that reads back).
                assert_eq!(format!("{a:?}"), format!("{:?}", b.setup()), "{p:?}");
                set_up += 1;
            }
        }
        assert!(set_up > 1000, "{set_up} of the triangles cover pixels");
    }

    /// Random small triangles around (8, 6) with random depths, 1/w and
    /// colours (some of no area).
    fn random_vertices(seed: &mut u64) -> [WinVertex<'static>; 3] {
        let unit = |seed: &mut u64| (next(seed) + 2048) as f32 / 4096.0;
        std::array::from_fn(|_| WinVertex {
            x: 8.0 + next(seed) as f32 / 256.0,
            y: 6.0 + next(seed) as f32 / 256.0,
            z: unit(seed) * 16_777_215.0,
            inv_w: 0.25 + unit(seed),
            color: Vec4::new(unit(seed), unit(seed), unit(seed), unit(seed)),
            ..WinVertex::default()
        })
    }

    const SHADINGS: [SpanInterpolation; 3] = [
        SpanInterpolation::Flat,
        SpanInterpolation::Linear,
        SpanInterpolation::Perspective,
    ];

    #[test]
    fn inline_planes_are_the_planes_one_at_a_time() {
        // The eight-lane set-up against `PlaneFrame::plane` per attribute
        // (the arithmetic of a plane of its own), bit for bit.
        let clip = Rect {
            x0: 3,
            y0: 2,
            x1: 13,
            y1: 11,
        };
        let f = FragmentSetup::plain();
        let mut seed = 5;
        let mut checked = 0;
        for k in 0..3000 {
            let shading = SHADINGS[k % 3];
            let w = random_vertices(&mut seed);
            let p = [&w[0], &w[1], &w[2]].map(snap_position);
            let Some(bounds) = Bounds::of(&p, &clip) else {
                continue;
            };
            let span_fn = crate::pipeline::fragment::select_span_fn(&f, shading, false);
            let (tri, frame) = TriangleSetup::plain_in_frame(
                w.each_ref().map(|v| v.z),
                w.each_ref().map(|v| v.inv_w),
                w.each_ref().map(|v| v.color.to_array()),
                p,
                bounds,
                shading,
                0,
                span_fn,
                0,
            );
            let q = w.each_ref().map(|v| {
                if shading == SpanInterpolation::Perspective {
                    v.inv_w
                } else {
                    1.0
                }
            });
            let one = |a: [f32; 3]| frame.plane(a[0], a[1], a[2]);
            let zero = Plane::default();
            let expected: [Plane; 6] = match shading {
                SpanInterpolation::Flat => [one(w.each_ref().map(|v| v.z)), zero, zero, zero, zero, zero],
                _ => {
                    let channel = |c: usize| one([0, 1, 2].map(|i| w[i].color[c] * (255.0 * q[i])));
                    let q_plane = if shading == SpanInterpolation::Linear {
                        Plane {
                            base: 1.0,
                            dx: 0.0,
                            dy: 0.0,
                        }
                    } else {
                        one(q)
                    };
                    [
                        one(w.each_ref().map(|v| v.z)),
                        q_plane,
                        channel(0),
                        channel(1),
                        channel(2),
                        channel(3),
                    ]
                }
            };
            for (lane, e) in expected.iter().enumerate() {
                let got = [tri.planes.base[lane], tri.planes.dx[lane], tri.planes.dy[lane]];
                let want = [e.base, e.dx, e.dy];
                assert_eq!(
                    got.map(f32::to_bits),
                    want.map(f32::to_bits),
                    "lane {lane}, {shading:?}, {p:?}"
                );
            }
            checked += 1;
        }
        assert!(checked > 1000, "{checked} of the triangles cover pixels");
    }

    thread_local! {
        /// The spans [`record_span`] was called with, as Debug text.
        static SPANS: std::cell::RefCell<Vec<String>> = const { std::cell::RefCell::new(Vec::new()) };
    }

    fn record_span(_: &mut Targets<'_>, _: &FragmentSetup, s: &Span) {
        SPANS.with(|spans| spans.borrow_mut().push(format!("{s:?}")));
    }

    #[test]
    fn a_reused_span_is_the_span_made_for_each_triangle() {
        // Flat, linear and perspective triangles, some with side planes
        // (secondary colour, fog), one after another through one span:
        // each row's span is the one a fresh span gives.
        let clip = Rect {
            x0: 0,
            y0: 0,
            x1: 16,
            y1: 16,
        };
        let f = FragmentSetup::plain();
        let mut seed = 9;
        let mut side = Vec::new();
        let mut tris = Vec::new();
        for k in 0..600 {
            let mut w = random_vertices(&mut seed);
            for v in &mut w {
                v.secondary = Vec4::new(v.color.z, v.color.x, v.color.y, 0.0);
                v.fog = v.color.w;
            }
            let (secondary, fog) = (k % 7 == 3, k % 11 == 5);
            let p = [&w[0], &w[1], &w[2]].map(snap_position);
            let flat = 0x0102_0304u32.wrapping_mul(k as u32);
            let tri = TriangleSetup::new(
                [&w[0], &w[1], &w[2]],
                p,
                SHADINGS[k % 3],
                secondary,
                flat,
                &clip,
                record_span,
                0,
                fog,
                None,
                &mut side,
            );
            tris.extend(tri);
        }
        assert!(tris.iter().any(|t| t.has_side_planes()) && tris.iter().any(|t| !t.has_side_planes()));
        let (mut color, mut depth) = (vec![0u32; 256], vec![0.0f32; 256]);
        let mut run = |reuse: bool| {
            SPANS.with(|spans| spans.borrow_mut().clear());
            let mut plain = Span::default();
            for tri in &tris {
                let mut t = Targets {
                    width: 16,
                    y0: 0,
                    color: &mut color,
                    color2: None,
                    depth: &mut depth,
                    stencil: &mut [],
                };
                if reuse {
                    tri.shade_rows_reusing(&mut plain, 0, 16, &mut t, &f, &side);
                } else {
                    tri.shade_rows(0, 16, &mut t, &f, &side);
                }
            }
            SPANS.with(|spans| spans.take())
        };
        let fresh = run(false);
        assert!(fresh.len() > 1000, "{} spans", fresh.len());
        assert_eq!(fresh, run(true));
    }

    /// A small mesh of tiny triangles (cells of about a pixel, corners
    /// jittered to any 1/256 position, two triangles a cell sharing their
    /// edges, either winding), then loose tiny triangles anywhere over
    /// the clip rect's edges, with random depths, 1/w and colours.
    fn tiny_triangles(seed: &mut u64) -> Vec<[WinVertex<'static>; 3]> {
        let unit = |seed: &mut u64| (next(seed) + 2048) as f32 / 4096.0;
        // Half the corners exactly where they were put (so edges of the
        // grids below run through pixel centres: the tie rule decides).
        let jitter = |seed: &mut u64| {
            if next(seed) & 1 == 0 {
                0.0
            } else {
                next(seed) as f32 / 8192.0
            }
        };
        let corner = |x: f32, y: f32, seed: &mut u64| WinVertex {
            x: x + jitter(seed),
            y: y + jitter(seed),
            z: unit(seed) * 16_777_215.0,
            inv_w: 0.25 + unit(seed),
            color: Vec4::new(unit(seed), unit(seed), unit(seed), unit(seed)),
            ..WinVertex::default()
        };
        // Cells of a pixel or half a pixel with corners on pixel centres,
        // tiny_triangles' cells, or any size about a pixel.
        let (cw, ch, at) = match next(seed) & 3 {
            0 => (1.0, 1.0, 0.5),
            1 => (0.5, 1.0, 1.5),
            2 => (1.024, 2.048, 1.0),
            _ => (0.75 + unit(seed), 0.75 + 1.5 * unit(seed), 1.0),
        };
        let grid: Vec<Vec<WinVertex>> = (0..12)
            .map(|j| {
                (0..14)
                    .map(|i| corner(at + cw * i as f32, at + ch * j as f32, seed))
                    .collect()
            })
            .collect();
        let mut tris = Vec::new();
        for j in 0..11 {
            for i in 0..13 {
                let (a, b, c, d) = (grid[j][i], grid[j][i + 1], grid[j + 1][i + 1], grid[j + 1][i]);
                let flip = next(seed) & 1 == 0;
                for t in [[a, b, c], [a, c, d]] {
                    tris.push(if flip { [t[0], t[2], t[1]] } else { t });
                }
            }
        }
        for _ in 0..300 {
            let (x, y) = (16.0 * unit(seed), 14.0 * unit(seed));
            let size = [0.5, 1.5, 3.0][(next(seed) & 3) as usize % 3];
            let mut v = || {
                let mut w = corner(x, y, seed);
                (w.x, w.y) = (x + size * unit(seed), y + size * unit(seed));
                w
            };
            tris.push([v(), v(), v()]);
        }
        tris
    }

    #[test]
    fn small_triangles_give_the_bytes_of_their_spans() {
        // Tiny triangles drawn in turn by the span path, by
        // `TriangleSetup::shade_small` and by `PendingTriangle::shade_small`
        // (those they take), in two bands, under flat, linear and
        // perspective shading and states with and without a depth test
        // (each function, writing or not, a clamped range), colour masks
        // and a second colour buffer: the same colour and depth bytes.
        let (width, height) = (16usize, 14usize);
        let clip = Rect {
            x0: 2,
            y0: 1,
            x1: 15,
            y1: 13,
        };
        let funcs = [
            GL_LESS,
            GL_LEQUAL,
            GL_GREATER,
            GL_GEQUAL,
            GL_EQUAL,
            GL_NOTEQUAL,
            GL_ALWAYS,
            GL_NEVER,
        ];
        let mut seed = 23;
        let (mut small, mut drawn, mut failed) = (0, 0, Vec::new());
        for round in 0..48 {
            let shading = SHADINGS[round % 3];
            let mut f = FragmentSetup::plain();
            f.depth = match round / 3 % 4 {
                0 => None,
                k => Some(crate::pipeline::fragment::DepthTest {
                    func: funcs[(round / 12 + k) % funcs.len()],
                    write: k != 2,
                    range: if k == 3 {
                        [3_000_000, 12_000_000]
                    } else {
                        [0, 16_777_215]
                    },
                }),
            };
            f.color_mask = [!0, 0x00ff_00ff, 0][round % 5 / 2];
            let two = round % 4 == 1;
            let span_fn = crate::pipeline::fragment::select_span_fn(&f, shading, false);
            let tris = tiny_triangles(&mut seed);
            let first_depth: Vec<f32> = (0..width * height)
                .map(|i| {
                    if i % 3 == 0 {
                        6_000_000.0
                    } else {
                        (next(&mut seed) + 2048) as f32 * 4096.0
                    }
                })
                .collect();
            let first_color: Vec<u32> = (0..width * height)
                .map(|i| 0x9e37_79b9u32.wrapping_mul(i as u32))
                .collect();
            // 0: spans; 1: `TriangleSetup::shade_small`; 2: a pending
            // triangle's `shade_small`.
            let draw = |way: u8, small: &mut usize| {
                let (mut color, mut color2, mut depth) =
                    (first_color.clone(), first_color.clone(), first_depth.clone());
                for (k, w) in tris.iter().enumerate() {
                    let v = [&w[0], &w[1], &w[2]];
                    let flat = 0x0102_0304u32.wrapping_mul(k as u32 + 1);
                    let Some(tri) = TriangleSetup::new(
                        v,
                        v.map(snap_position),
                        shading,
                        false,
                        flat,
                        &clip,
                        span_fn,
                        0,
                        false,
                        None,
                        &mut Vec::new(),
                    ) else {
                        continue;
                    };
                    let bounds = Bounds::of(&v.map(snap_position), &clip).expect("covers centres");
                    let pending = PendingTriangle::new(v, v.map(snap_position), bounds, shading, flat, span_fn, 0);
                    // Two bands, rows 0..6 and 6..14.
                    for (y0, y1) in [(0, 6), (6, height)] {
                        let r = y0 * width..y1 * width;
                        let mut t = Targets {
                            width,
                            y0,
                            color: &mut color[r.clone()],
                            color2: two.then_some(&mut color2[r.clone()]),
                            depth: &mut depth[r],
                            stencil: &mut [],
                        };
                        let (y0, y1) = (y0 as i32, y1 as i32);
                        if way == 1 && tri.is_small() {
                            *small += 1;
                            tri.shade_small(y0, y1, &mut t, &f);
                        } else if way == 2 && pending.is_small() {
                            *small += 1;
                            pending.shade_small(y0, y1, &mut t, &f);
                        } else {
                            tri.shade_rows(y0, y1, &mut t, &f, &[]);
                        }
                    }
                }
                (color, color2, depth.iter().map(|d| d.to_bits()).collect::<Vec<_>>())
            };
            let spans = draw(0, &mut 0);
            if spans != draw(1, &mut small) || spans != draw(2, &mut small) {
                failed.push(round);
            }
            drawn += (0..width * height)
                .filter(|&i| spans.0[i] != first_color[i] || spans.2[i] != first_depth[i].to_bits())
                .count();
        }
        assert!(failed.is_empty(), "rounds {failed:?} differ");
        assert!(small > 10_000, "{small} small triangles a band");
        assert!(drawn > 3000, "{drawn} pixels drawn");
    }

    #[test]
    fn small_runs_are_the_centres_inside_every_edge() {
        // Triangles of a pixel or a few, and large ones (a small box then
        // being a corner of one clipped), either winding, half of them with
        // corners on pixel centres (the tie rule decides): for boxes of up
        // to 2 × 4 pixels over them, the runs found from the positions and
        // from the edges hold exactly the centres `Edge::holds` puts inside
        // all three edges.
        let mut seed = 77;
        let (mut centres, mut inside) = (0, 0);
        for round in 0..20_000 {
            let size = [1, 3, 8, 1 << 12][round % 4];
            let exact = round % 2 == 0;
            let corner = |seed: &mut u64| {
                let at = |seed: &mut u64| {
                    let c = 32 * ONE + next(seed) * size * ONE / 2048;
                    if exact { (c >> SUBPIXEL_BITS) * ONE + HALF } else { c }
                };
                (at(seed), at(seed))
            };
            let p = [corner(&mut seed), corner(&mut seed), corner(&mut seed)];
            let area = snapped_area(&p);
            if area == 0 {
                continue;
            }
            let edges = ccw_edges(&p, area);
            let cols = |seed: &mut u64| {
                let c0 = 28 + (next(seed) + 2048) as i32 % 8;
                (c0, c0 + (next(seed) & 1) as i32)
            };
            let cols = cols(&mut seed);
            let r0 = 28 + (next(&mut seed) + 2048) as i32 % 8;
            let rows = (r0, r0 + (next(&mut seed) + 2048) as i32 % 5);
            let ways = [
                SmallRuns::of(&EdgeSteps::of_positions(&p, area, cols.0, rows.0), rows, cols),
                SmallRuns::of(&EdgeSteps::of_edges(&edges, cols.0, rows.0), rows, cols),
            ];
            let mut want = [(1, 0); SMALL_ROWS as usize];
            for (py, run) in (rows.0..rows.1).zip(&mut want) {
                for px in cols.0..=cols.1 {
                    let (cx, cy) = (i64::from(px) * ONE + HALF, i64::from(py) * ONE + HALF);
                    centres += 1;
                    if edges.iter().all(|e| e.holds(cx, cy)) {
                        inside += 1;
                        *run = (if run.0 > run.1 { px } else { run.0 }, px);
                    }
                }
            }
            let want_any = want.iter().any(|r| r.0 <= r.1);
            for (way, runs) in ways.into_iter().enumerate() {
                match runs {
                    Some(runs) => assert!(
                        want_any && runs.runs == want,
                        "round {round}, way {way}: {:?} against {want:?}",
                        runs.runs
                    ),
                    None => assert!(!want_any, "round {round}, way {way}: none against {want:?}"),
                }
            }
        }
        assert!(
            inside > 5_000 && centres - inside > 5_000,
            "{inside} of {centres} centres inside"
        );
    }

    #[test]
    fn shared_edge_pixels_go_to_one_triangle() {
        // Two triangles sharing the diagonal of a square, edges through
        // pixel centres: every centre inside the square is covered once.
        let w = |x: f32, y: f32| WinVertex {
            x,
            y,
            ..WinVertex::default()
        };
        let (a, b, c, d) = (w(1.5, 1.5), w(5.5, 1.5), w(5.5, 5.5), w(1.5, 5.5));
        let mut hits = [[0u8; 8]; 8];
        for tri in [[&a, &b, &c], [&a, &c, &d]] {
            let p = tri.map(snap_position);
            let clip = Rect {
                x0: 0,
                y0: 0,
                x1: 8,
                y1: 8,
            };
            let setup = TriangleSetup::new(
                tri,
                p,
                SpanInterpolation::Flat,
                false,
                0,
                &clip,
                crate::pipeline::fragment::select_span_fn(&FragmentSetup::plain(), SpanInterpolation::Flat, false),
                0,
                false,
                None,
                &mut Vec::new(),
            )
            .expect("covers pixels");
            for py in setup.rows.0..=setup.rows.1 {
                let (mut lo, mut hi) = (i64::from(setup.cols.0), i64::from(setup.cols.1));
                if setup.edges.iter().all(|e| e.clamp_row(i64::from(py), &mut lo, &mut hi)) {
                    for px in lo..=hi {
                        hits[py as usize][px as usize] += 1;
                    }
                }
            }
        }
        // Columns and rows 1..=4: left and bottom edges are in, right and top out.
        for (y, row) in hits.iter().enumerate() {
            for (x, &h) in row.iter().enumerate() {
                let inside = (1..=4).contains(&x) && (1..=4).contains(&y);
                assert_eq!(h, u8::from(inside), "pixel {x},{y}");
            }
        }
    }
}
