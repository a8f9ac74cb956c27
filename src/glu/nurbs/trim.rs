//! Trimming loops as SGI's NURBS library prepares them (its `decompose`):
//! each NURBS trimming curve cut into Bezier arcs and each arc sampled by
//! the arc tessellator at a rate from the surface's step sizes, the
//! piecewise-linear pieces taken as given, then every arc broken into
//! pieces monotone in u and v (`monotonize`). The arcs are kept in the
//! order SGI's bin holds them, which decides where an outline starts.

use super::{BezierCurve, MAX_STEPS, TrimPiece};

/// A point of the parameter plane.
pub type Uv = [f32; 2];

/// A loop as its arcs, each its points.
pub type ArcLoop = Vec<Vec<Uv>>;

/// SGI's `DEF_PATCH_STEPSIZE`: the coarsest trim step, per unit of range.
pub const PATCH_STEP_PER_RANGE: f32 = 0.4;

/// The trimming loops of a surface, broken into monotone arcs.
#[derive(Debug, Default)]
pub struct Loops {
    /// Every arc's points (ids index this).
    arcs: Vec<Vec<Uv>>,
    /// Each loop's arcs in loop order.
    loops: Vec<Vec<usize>>,
    /// Every arc, head first, as SGI's bin holds them.
    bin: Vec<usize>,
}

impl Loops {
    /// Tessellates and monotonizes the trims; `geo_step` is the step in
    /// the parameter plane SGI derives from the surface (`findRates`).
    pub fn new(trims: &[Vec<TrimPiece>], geo_step: f32) -> Loops {
        let mut out = Loops::default();
        for pieces in trims {
            let mut ids = Vec::new();
            for piece in pieces {
                match piece {
                    TrimPiece::Pwl(p) => {
                        ids.push(out.arcs.len());
                        out.arcs.push(p.clone());
                    }
                    TrimPiece::Nurbs(map) => {
                        for span in BezierCurve::all(map) {
                            ids.push(out.arcs.len());
                            out.arcs.push(tessellate_arc(&span, geo_step));
                        }
                    }
                }
            }
            // The bin is a stack: the last arc added comes first.
            for &id in &ids {
                out.bin.insert(0, id);
            }
            out.loops.push(ids);
        }
        out.monotonize();
        out
    }

    /// SGI's `monotonize` over the bin: each arc keeps its first monotone
    /// piece in place; the others are pushed on the bin as they are made;
    /// degenerate pieces are dropped.
    fn monotonize(&mut self) {
        let originals = std::mem::take(&mut self.bin);
        let mut pieces_of: Vec<Vec<usize>> = vec![Vec::new(); self.arcs.len()];
        let mut pushed = Vec::new();
        for &id in &originals {
            let mut pieces = monotone_pieces(&self.arcs[id]).into_iter();
            if let Some(first) = pieces.next() {
                self.arcs[id] = first;
                pieces_of[id].push(id);
            }
            for piece in pieces {
                let new = self.arcs.len();
                self.arcs.push(piece);
                pieces_of[id].push(new);
                pushed.push(new);
            }
        }
        self.bin = pushed
            .iter()
            .rev()
            .copied()
            .chain(originals.into_iter().filter(|&id| !pieces_of[id].is_empty()))
            .collect();
        for arcs in &mut self.loops {
            *arcs = arcs.iter().flat_map(|&id| pieces_of[id].iter().copied()).collect();
        }
    }

    /// The loops as lists of arcs (each its points), and the place (loop,
    /// arc) of every arc in the order SGI's bin holds them, head first.
    pub fn arc_loops(&self) -> (Vec<ArcLoop>, Vec<(usize, usize)>) {
        let loops = self
            .loops
            .iter()
            .map(|arcs| arcs.iter().map(|&id| self.arcs[id].clone()).collect())
            .collect();
        let mut place = vec![None; self.arcs.len()];
        for (l, arcs) in self.loops.iter().enumerate() {
            for (k, &id) in arcs.iter().enumerate() {
                place[id] = Some((l, k));
            }
        }
        let order = self.bin.iter().filter_map(|&id| place[id]).collect();
        (loops, order)
    }

    /// Each loop as one closed polyline (the last point not repeated).
    pub fn polylines(&self) -> Vec<Vec<Uv>> {
        self.loops
            .iter()
            .map(|arcs| {
                let mut points: Vec<Uv> = Vec::new();
                for &id in arcs {
                    points.extend_from_slice(&self.arcs[id]);
                }
                points.dedup();
                if points.len() > 1 && points.first() == points.last() {
                    points.pop();
                }
                points
            })
            .filter(|l| l.len() >= 3)
            .collect()
    }
}

/// The direction of a coordinate along a segment.
#[derive(Clone, Copy, PartialEq)]
enum Dir {
    None,
    Same,
    Down,
    Up,
}

fn direction(d: f32) -> Dir {
    if d == 0.0 {
        Dir::Same
    } else if d < 0.0 {
        Dir::Down
    } else {
        Dir::Up
    }
}

/// An arc cut where its direction in u or v changes (a segment that does
/// not move in u counts as a direction of its own), without the pieces
/// made only of repeated points.
fn monotone_pieces(points: &[Uv]) -> Vec<Vec<Uv>> {
    let mut out = Vec::new();
    if points.is_empty() {
        return out;
    }
    let (mut sdir, mut tdir) = (Dir::None, Dir::None);
    let mut degenerate = true;
    let mut first = 0;
    for k in 0..points.len() - 1 {
        let (s, t) = (
            direction(points[k + 1][0] - points[k][0]),
            direction(points[k + 1][1] - points[k][1]),
        );
        let moves = s != Dir::Same || t != Dir::Same;
        if s != sdir || t != tdir {
            (sdir, tdir) = (s, t);
            if !degenerate {
                out.push(points[first..=k].to_vec());
            }
            first = k;
            degenerate = !moves;
        }
    }
    if !degenerate {
        out.push(points[first..].to_vec());
    }
    out
}

/// SGI's `calcPartialVelocity` for the first derivative of a trim arc in
/// the parameter plane (its control points divided by w when rational).
fn arc_velocity(points: &[Uv]) -> f32 {
    let n = points.len();
    let max = points
        .windows(2)
        .map(|w| {
            let (du, dv) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
            du * du + dv * dv
        })
        .fold(0.0f32, f32::max);
    (n.saturating_sub(1)) as f32 * max.sqrt()
}

/// Power-basis coefficients of one coordinate of a Bezier arc, highest
/// power first (SGI's `trim_power_coeffs`: Bernstein matrix times points).
fn power_coefficients(coords: &[f32]) -> Vec<f32> {
    let n = coords.len();
    let degree = n - 1;
    let binomial = |a: usize, b: usize| -> f32 {
        let mut r = 1.0f64;
        for i in 0..b {
            r = r * (a - i) as f64 / (i + 1) as f64;
        }
        r as f32
    };
    (0..n)
        .map(|row| {
            let power = degree - row;
            let mut sum = 0.0f32;
            for (j, &c) in coords.iter().enumerate() {
                let m = if j <= power {
                    let sign = if (power - j).is_multiple_of(2) { 1.0 } else { -1.0 };
                    sign * binomial(degree, j) * binomial(degree - j, power - j)
                } else {
                    0.0
                };
                sum += m * c;
            }
            sum
        })
        .collect()
}

/// One Bezier trim arc sampled as SGI's arc tessellator does: a straight
/// arc (order 2) split into steps of `geo_step` (`tessellateLinear`), a
/// curved one into ⌊size / (geo_step / velocity)⌋ equal parameter steps,
/// size being the extent of its (homogeneous) control points
/// (`tessellateNonlinear`); the end points exact.
fn tessellate_arc(span: &BezierCurve, geo_step: f32) -> Vec<Uv> {
    let dim = span.dim;
    let order = span.points.len() / dim;
    let coord = |k: usize, c: usize| span.points[k * dim + c];
    let projected: Vec<Uv> = (0..order)
        .map(|k| {
            let w = if span.rational { coord(k, 2) } else { 1.0 };
            [coord(k, 0) / w, coord(k, 1) / w]
        })
        .collect();
    if order < 2 {
        return projected;
    }
    let max = arc_velocity(&projected);
    let arc_step = if max > 1.0 { 1.0 / max } else { 1.0 };
    let (first, last) = (projected[0], projected[order - 1]);
    if order == 2 {
        return linear_arc(first, last, geo_step);
    }
    let step = geo_step * arc_step;
    let extent = |c: usize| {
        let values = (0..order).map(|k| coord(k, c));
        let lo = values.clone().fold(f32::INFINITY, f32::min);
        let hi = values.fold(f32::NEG_INFINITY, f32::max);
        hi - lo
    };
    let size = extent(0).max(extent(1));
    // Bounded (SGI is not): a tiny tolerance must not exhaust memory.
    let steps = ((size / step) as i32).clamp(1, MAX_STEPS as i32) as usize;
    let dp = 1.0 / steps as f32;
    let coefficients: Vec<Vec<f32>> = (0..dim)
        .map(|c| power_coefficients(&(0..order).map(|k| coord(k, c)).collect::<Vec<_>>()))
        .collect();
    let mut out = Vec::with_capacity(steps + 1);
    out.push(first);
    for k in 1..steps {
        let p = dp * k as f32;
        let value = |c: usize| {
            let a = &coefficients[c];
            a[1..].iter().fold(a[0], |acc, &x| acc * p + x)
        };
        let w = if span.rational { value(2) } else { 1.0 };
        out.push([value(0) / w, value(1) / w]);
    }
    out.push(last);
    out
}

/// A straight trim arc in steps (SGI's `pwl`, `pwl_left` ... `pwl_top`):
/// along a side 1 + ⌊length / step⌋ steps, else the larger of the two
/// directions' counts; each point accumulated from the start, the last
/// exact (the left and top sides are filled from their far end).
fn linear_arc(a: Uv, b: Uv, step: f32) -> Vec<Uv> {
    let count = |d: f32| ((1.0 + (d.abs() / step)).floor().min(MAX_STEPS) as usize).max(1);
    let fill = |from: Uv, to: Uv, n: usize| {
        let d = [(to[0] - from[0]) / n as f32, (to[1] - from[1]) / n as f32];
        let mut p = from;
        let mut out = Vec::with_capacity(n + 1);
        for _ in 0..n {
            out.push(p);
            p = [p[0] + d[0], p[1] + d[1]];
        }
        out.push(to);
        out
    };
    if a[0] == b[0] || a[1] == b[1] {
        let axis = if a[0] == b[0] { 1 } else { 0 };
        let n = count(b[axis] - a[axis]);
        if a[axis] < b[axis] {
            fill(a, b, n)
        } else {
            // Filled from the far end, the start point exact.
            let mut v = fill(b, a, n);
            v.pop();
            v.push(a);
            v.reverse();
            v
        }
    } else {
        let n = count(b[0] - a[0]).max(count(b[1] - a[1]));
        fill(a, b, n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_breaks_into_its_four_sides() {
        let square = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
        let pieces = monotone_pieces(&square);
        assert_eq!(pieces.len(), 4);
        assert_eq!(pieces[3], vec![[0.0, 1.0], [0.0, 0.0]]);
    }

    #[test]
    fn repeated_points_are_dropped() {
        let pieces = monotone_pieces(&[[0.0, 0.0], [0.0, 0.0], [1.0, 1.0], [1.0, 1.0]]);
        assert_eq!(pieces, vec![vec![[0.0, 0.0], [1.0, 1.0]]]);
    }

    #[test]
    fn power_coefficients_of_a_cubic() {
        // 1, 0, 0, 0 is (1 - p)^3 = -p^3 + 3p^2 - 3p + 1.
        assert_eq!(power_coefficients(&[1.0, 0.0, 0.0, 0.0]), vec![-1.0, 3.0, -3.0, 1.0]);
    }

    #[test]
    fn the_bin_starts_at_the_last_arc_made() {
        let square = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
        let loops = Loops::new(&[vec![TrimPiece::Pwl(square)]], 0.1);
        let (arcs, order) = loops.arc_loops();
        assert_eq!(order, vec![(0, 3), (0, 2), (0, 1), (0, 0)]);
        assert_eq!(arcs[0][3], vec![[0.0, 1.0], [0.0, 0.0]]);
    }
}
