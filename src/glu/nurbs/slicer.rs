//! An untrimmed patch as SGI's NURBS library triangulates it when it does
//! not take its domain-distance shortcut: the patch border is sampled at
//! the side step sizes (SGI's arc tessellator), the interior on a grid at
//! the interior step sizes, and the slicer's rectangle case joins the two
//! with triangle fans (`triangulateRectGen`, or `triangulateRect` when the
//! interior has no grid lines).

use super::sampling::PatchRates;
use super::{MAX_STEPS, Sink};
use crate::abi::gl::{GL_QUAD_STRIP, GL_TRIANGLE_FAN};

/// A point of the parameter plane.
pub type Uv = [f32; 2];

/// The border of a patch cell `[s0, s1] × [t0, t1]` as SGI's loop holds
/// it: bottom, right, top and left sides, each in loop (counter-clockwise)
/// order; `None` for a side not yet sampled (a cell's own border, or the
/// line a subdivision cut along).
#[derive(Clone, Debug, Default)]
pub struct Border {
    sides: [Option<Vec<Uv>>; 4],
    /// The sides in the order SGI's bin holds them (head first).
    order: [usize; 4],
}

/// A side cut in two (`None` for a side the cut does not cross).
type Halves = (Option<Vec<Uv>>, Option<Vec<Uv>>);

const BOTTOM: usize = 0;
const RIGHT: usize = 1;
const TOP: usize = 2;
const LEFT: usize = 3;

/// SGI's step count for a side: at least 1, 1 + ⌊length / rate⌋.
fn side_steps(length: f32, rate: f32) -> usize {
    let n = 1.0 + (length / rate).floor();
    if n.is_nan() {
        1
    } else {
        n.clamp(1.0, MAX_STEPS) as usize
    }
}

/// `n` steps from `from` to `to`, accumulated in single precision as SGI's
/// arc tessellator does, the last point exact.
fn accumulate(from: f32, to: f32, n: usize) -> Vec<f32> {
    let step = (to - from) / n as f32;
    let mut x = from;
    let mut out = Vec::with_capacity(n + 1);
    for _ in 0..n {
        out.push(x);
        x += step;
    }
    out.push(to);
    out
}

/// Cuts a side (monotone in `axis`) where it crosses `value`, as SGI's
/// `arc_split`: at a vertex both parts share it, else both get a new
/// vertex on the line and the cut edge becomes a degenerate triangle
/// (returned; SGI draws it once a cell has been drawn).
fn cut(points: &[Uv], axis: usize, value: f32) -> (Vec<Uv>, Vec<Uv>, Option<[Uv; 3]>) {
    let Some(k) = (0..points.len().saturating_sub(1)).find(|&k| {
        let (a, b) = (points[k][axis], points[k + 1][axis]);
        (a - value) * (b - value) <= 0.0 && a != value
    }) else {
        return (
            points.to_vec(),
            points.last().map(|p| vec![*p]).unwrap_or_default(),
            None,
        );
    };
    let (l, r) = (points[k], points[k + 1]);
    if r[axis] == value {
        return (points[..=k + 1].to_vec(), points[k + 1..].to_vec(), None);
    }
    let mut new = [0.0; 2];
    new[axis] = value;
    let other = 1 - axis;
    // SGI interpolates from the vertex on the lower side of the line.
    let (lo, hi) = if l[axis] < r[axis] { (l, r) } else { (r, l) };
    new[other] = if lo[other] != hi[other] {
        let ratio = (value - lo[axis]) / (hi[axis] - lo[axis]);
        lo[other] + ratio * (hi[other] - lo[other])
    } else {
        lo[other]
    };
    let mut first = points[..=k].to_vec();
    first.push(new);
    let mut second = vec![new];
    second.extend_from_slice(&points[k + 1..]);
    (first, second, Some([r, new, l]))
}

impl Border {
    /// A cell's border before sampling, its sides in the order SGI's bin
    /// holds them after the breakpoint splits ([`cell_orders`]).
    pub fn new(order: [usize; 4]) -> Border {
        Border {
            sides: Default::default(),
            order,
        }
    }

    /// A rectangular trimming loop's four sides (bottom, right, top,
    /// left, each in loop order), already sampled.
    pub fn from_sides(sides: [Vec<Uv>; 4]) -> Border {
        Border {
            sides: sides.map(Some),
            order: [BOTTOM, RIGHT, TOP, LEFT],
        }
    }

    /// Samples the sides not sampled yet at `rates`' side steps (SGI's
    /// `pwl_bottom`, `pwl_right`, `pwl_top`, `pwl_left`).
    pub fn tessellate(&mut self, s: [f32; 2], t: [f32; 2], rates: &PatchRates) {
        let along = |r: [f32; 2], rate: f32| accumulate(r[0], r[1], side_steps(r[1] - r[0], rate));
        // The top and left sides run backwards: SGI fills them from their
        // far end, the first point exact.
        let backwards = |mut v: Vec<f32>, first: f32| {
            v.pop();
            v.push(first);
            v.reverse();
            v
        };
        let [bottom, right, top, left] = &mut self.sides;
        bottom.get_or_insert_with(|| along(s, rates.side[0][0]).into_iter().map(|u| [u, t[0]]).collect());
        right.get_or_insert_with(|| along(t, rates.side[1][1]).into_iter().map(|v| [s[1], v]).collect());
        top.get_or_insert_with(|| {
            let u = backwards(along(s, rates.side[0][1]), s[1]);
            u.into_iter().map(|u| [u, t[1]]).collect()
        });
        left.get_or_insert_with(|| {
            let v = backwards(along(t, rates.side[1][0]), t[1]);
            v.into_iter().map(|v| [s[0], v]).collect()
        });
    }

    /// Splits the (sampled) border along `param` = `mid` into the lower
    /// and the upper cell's, the cut line not yet sampled; the degenerate
    /// triangles of the cut edges are appended to `cuts` in the order SGI
    /// meets the sides (its bin order).
    pub fn split(self, param: usize, mid: f32, cuts: &mut Vec<[Uv; 3]>) -> (Border, Border) {
        let mut halves: [Halves; 4] = Default::default();
        let crossing = if param == 0 { [BOTTOM, TOP] } else { [RIGHT, LEFT] };
        let mut sides = self.sides;
        for &k in &self.order {
            if crossing.contains(&k) {
                let (a, b, triangle) = cut(&sides[k].take().unwrap_or_default(), param, mid);
                cuts.extend(triangle);
                halves[k] = (Some(a), Some(b));
            }
        }
        let [bottom, right, top, left] = sides;
        // SGI's bins after a split: each child's sides, first met first.
        let (lower, upper) = if param == 0 {
            let [(bottom_lo, bottom_hi), _, (top_hi, top_lo), _] = halves;
            (
                Border {
                    sides: [bottom_lo, None, top_lo, left],
                    order: [BOTTOM, RIGHT, TOP, LEFT],
                },
                Border {
                    sides: [bottom_hi, right, top_hi, None],
                    order: [TOP, LEFT, BOTTOM, RIGHT],
                },
            )
        } else {
            let [_, (right_lo, right_hi), _, (left_hi, left_lo)] = halves;
            (
                Border {
                    sides: [bottom, right_lo, None, left_lo],
                    order: [RIGHT, TOP, LEFT, BOTTOM],
                },
                Border {
                    sides: [None, right_hi, top, left_hi],
                    order: [LEFT, BOTTOM, RIGHT, TOP],
                },
            )
        };
        (lower, upper)
    }

    /// The sides as SGI's `outline` draws them (`GLU_OUTLINE_PATCH`): from
    /// the side the bin holds first, backwards round the loop, each side
    /// from its last point to its first.
    pub fn outline(&self) -> Vec<Vec<Uv>> {
        let head = self.order[0];
        (0..4)
            .map(|n| self.side((head + 4 - n) % 4).iter().rev().copied().collect())
            .collect()
    }

    fn side(&self, k: usize) -> &[Uv] {
        self.sides[k].as_deref().unwrap_or_default()
    }
}

/// The order of a cell's sides in SGI's bin after it cut the surface
/// along its t breakpoints (`splitInT`: halving the breakpoint list, the
/// last cut decides), for each of the `cells` cells in t.
pub fn cell_orders(cells: usize) -> Vec<[usize; 4]> {
    fn walk(start: usize, end: usize, region: [usize; 2], order: [usize; 4], out: &mut Vec<[usize; 4]>) {
        if start == end {
            if start > 0 && start <= out.len() {
                out[start - 1] = order;
            }
            return;
        }
        let i = start + (end - start) / 2;
        let [lo, hi] = region;
        if i == hi {
            // Cut along the top: everything stays below.
            walk(start, i, region, [RIGHT, LEFT, TOP, BOTTOM], out);
        } else if i == lo {
            walk(i + 1, end, region, [LEFT, RIGHT, BOTTOM, TOP], out);
        } else {
            walk(start, i, [lo, i], [RIGHT, TOP, LEFT, BOTTOM], out);
            walk(i + 1, end, [i, hi], [LEFT, BOTTOM, RIGHT, TOP], out);
        }
    }
    let mut out = vec![[BOTTOM, RIGHT, TOP, LEFT]; cells];
    walk(0, cells + 1, [0, cells], [BOTTOM, RIGHT, TOP, LEFT], &mut out);
    out
}

/// Slices one untrimmed patch cell (SGI's `Slicer::slice_new` on a
/// rectangle): `emit` sends the surface point at (u, v).
pub fn slice(
    sink: &mut dyn Sink,
    emit: &dyn Fn(&mut dyn Sink, f32, f32),
    border: &Border,
    s: [f32; 2],
    t: [f32; 2],
    step: [f32; 2],
    linear: [bool; 2],
) {
    let (width, height) = (s[1] - s[0], t[1] - t[0]);
    let lines = |size: f32, step: f32, extra: f32, coarse: bool| {
        if coarse {
            2
        } else {
            (extra + (size / step).floor()).min(MAX_STEPS) as usize
        }
    };
    let (du, dv) = (step[0].abs(), step[1].abs());
    // SGI's asymmetry: one more u line, and a strict test in u only.
    let u_lines = lines(width, du, 3.0, du > width);
    let v_lines = lines(height, dv, 2.0, dv >= height);
    if u_lines <= 2 || v_lines <= 2 {
        let mode = if linear[1] {
            Major::TopBottom
        } else if linear[0]
            || border.side(TOP).len() + border.side(BOTTOM).len() < border.side(LEFT).len() + border.side(RIGHT).len()
        {
            Major::LeftRight
        } else {
            Major::TopBottom
        };
        let [bottom, right, top, left] = [BOTTOM, RIGHT, TOP, LEFT].map(|k| border.side(k));
        if [bottom, right, top, left].iter().any(|side| side.len() < 2) {
            return;
        }
        let mut out = Out { sink, emit };
        match mode {
            Major::TopBottom => rect_aux(&mut out, top, bottom, left, right),
            Major::LeftRight => rect_aux(&mut out, left, right, bottom, top),
        }
    } else {
        rect_gen(sink, emit, border, s, t, [u_lines - 2, v_lines - 2]);
    }
}

enum Major {
    TopBottom,
    LeftRight,
}

/// The primitives' destination.
struct Out<'a, 'b> {
    sink: &'a mut dyn Sink,
    emit: &'b dyn Fn(&mut dyn Sink, f32, f32),
}

impl Out<'_, '_> {
    fn fan(&mut self, points: impl IntoIterator<Item = Uv>) {
        self.sink.begin(GL_TRIANGLE_FAN);
        for [u, v] in points {
            (self.emit)(&mut *self.sink, u, v);
        }
        self.sink.end();
    }
}

/// SGI's `triangulateRectAux`: a cell without interior grid lines, as fans
/// from the corners and a quad strip between `top` and `bot` (which run in
/// opposite directions, as do `left` and `right`).
fn rect_aux(out: &mut Out, top: &[Uv], bot: &[Uv], left: &[Uv], right: &[Uv]) {
    let (tn, bn, ln, rn) = (top.len(), bot.len(), left.len(), right.len());
    if tn == 2 {
        out.fan(
            std::iter::once(top[0])
                .chain(left.iter().copied())
                .chain(bot[1..bn - 1].iter().copied()),
        );
        out.fan(std::iter::once(bot[bn - 2]).chain(right.iter().copied()));
        return;
    }
    if bn == 2 {
        out.fan(
            std::iter::once(bot[0])
                .chain(right.iter().copied())
                .chain(top[1..tn - 1].iter().copied()),
        );
        out.fan(std::iter::once(top[tn - 2]).chain(left.iter().copied()));
        return;
    }
    let d = ln / 2;
    out.fan(std::iter::once(top[tn - 2]).chain(left[..=d].iter().copied()));
    out.fan([bot[1], top[tn - 2]].into_iter().chain(left[d..].iter().copied()));
    let d = rn / 2;
    if d + 1 < rn {
        out.fan(std::iter::once(top[1]).chain(right[d..].iter().copied()));
    }
    out.fan(
        std::iter::once(bot[bn - 2])
            .chain(right[..=d].iter().copied())
            .chain([top[1]]),
    );
    let (mut top_left, mut top_right, mut bot_left) = (tn - 2, 1, 1);
    if tn < bn {
        let delta = bn - tn;
        let u = delta / 2;
        bot_left = 1 + u;
        let bot_right = bn - 2 - (delta - u);
        if bot_left > 1 {
            out.fan(std::iter::once(top[tn - 2]).chain(bot[1..=bot_left].iter().copied()));
        }
        if bot_right < bn - 2 {
            out.fan(std::iter::once(top[1]).chain(bot[bot_right..=bn - 2].iter().copied()));
        }
    } else if tn > bn {
        let delta = tn - bn;
        let u = delta / 2;
        top_left = tn - 2 - u;
        top_right = 1 + delta - u;
        if top_left < tn - 2 {
            out.fan(std::iter::once(bot[1]).chain(top[top_left..=tn - 2].iter().copied()));
        }
        if top_right > 1 {
            out.fan(std::iter::once(bot[bn - 2]).chain(top[1..=top_right].iter().copied()));
        }
    }
    if top_left <= top_right {
        return;
    }
    out.sink.begin(GL_QUAD_STRIP);
    for (k, i) in (top_right..=top_left).rev().enumerate() {
        for [u, v] in [top[i], bot[bot_left + k]] {
            (out.emit)(&mut *out.sink, u, v);
        }
    }
    out.sink.end();
}

/// SGI's `triangulateRectGen`: `n` interior grid lines in u and v, each
/// side joined to the outermost of them by `strip`, then the interior
/// grid as quad strips.
fn rect_gen(
    sink: &mut dyn Sink,
    emit: &dyn Fn(&mut dyn Sink, f32, f32),
    border: &Border,
    s: [f32; 2],
    t: [f32; 2],
    n: [usize; 2],
) {
    let inner = |from: f32, to: f32, n: usize| {
        let step = (to - from) / (n as f32 + 1.0);
        let mut x = from + step;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            out.push(x);
            x += step;
        }
        out
    };
    let u_val = inner(s[0], s[1], n[0]);
    let v_val = inner(t[0], t[1], n[1]);
    let (u_first, u_last) = (u_val[0], u_val[n[0] - 1]);
    let (v_first, v_last) = (v_val[0], v_val[n[1] - 1]);
    let mut out = Out { sink, emit };
    let us = |side: &[Uv]| side.iter().map(|p| p[0]).collect::<Vec<_>>();
    let vs = |side: &[Uv]| side.iter().map(|p| p[1]).collect::<Vec<_>>();
    let mut top = us(border.side(TOP));
    top.reverse();
    let mut left = vs(border.side(LEFT));
    left.reverse();
    let across_u = |a: f32, line: f32| [a, line];
    let across_v = |a: f32, line: f32| [line, a];
    strip(&mut out, &across_u, (&top, t[1]), (&u_val, v_last));
    strip(&mut out, &across_u, (&u_val, v_first), (&us(border.side(BOTTOM)), t[0]));
    strip(&mut out, &across_v, (&left, s[0]), (&v_val, u_first));
    strip(&mut out, &across_v, (&v_val, u_last), (&vs(border.side(RIGHT)), s[1]));
    if n[0] > 1 && n[1] > 1 {
        let grid = super::surface::Grid {
            u: [u_first, u_last],
            v: [v_last, v_first],
            n: [n[0] - 1, n[1] - 1],
        };
        grid.mesh(out.sink, emit);
    }
}

/// SGI's `evalUStrip`/`evalVStrip`: triangle fans between two parallel
/// lines of points (`upper`, then `lower`, each its values along the line
/// and the line's position; `at` makes the parameter point), scanning in
/// increasing order.
fn strip(out: &mut Out, at: &dyn Fn(f32, f32) -> Uv, upper: (&[f32], f32), lower: (&[f32], f32)) {
    let ((up, up_line), (low, low_line)) = (upper, lower);
    let (nu, nl) = (up.len(), low.len());
    if nu == 0 || nl == 0 {
        return;
    }
    let (mut i, mut j, mut first) = if up[0] <= low[0] {
        (1, 0, at(up[0], up_line))
    } else {
        (0, 1, at(low[0], low_line))
    };
    loop {
        if i >= nu {
            if j + 1 < nl {
                out.fan(std::iter::once(first).chain(low[j..].iter().map(|&x| at(x, low_line))));
            }
            return;
        }
        if j >= nl {
            if i + 1 < nu {
                out.fan(std::iter::once(first).chain(up[i..].iter().rev().map(|&x| at(x, up_line))));
            }
            return;
        }
        if up[i] <= low[j] {
            let mut k = i;
            // (Negated as SGI writes it, so that a NaN still advances.)
            while k < nu && up[k].partial_cmp(&low[j]) != Some(std::cmp::Ordering::Greater) {
                k += 1;
            }
            k -= 1;
            let uppers = up[i..=k].iter().rev().map(|&x| at(x, up_line));
            out.fan(std::iter::once(at(low[j], low_line)).chain(uppers).chain([first]));
            i = k + 1;
            first = at(up[k], up_line);
        } else {
            let mut k = j;
            while k < nl
                && !matches!(
                    low[k].partial_cmp(&up[i]),
                    Some(std::cmp::Ordering::Greater | std::cmp::Ordering::Equal)
                )
            {
                k += 1;
            }
            let lowers = low[j..k].iter().map(|&x| at(x, low_line));
            out.fan([at(up[i], up_line), first].into_iter().chain(lowers));
            j = k;
            first = at(low[j - 1], low_line);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_cell_is_met_left_right_bottom_top() {
        // Cut along its top (all below), then its bottom (all above).
        assert_eq!(cell_orders(1), vec![[LEFT, RIGHT, BOTTOM, TOP]]);
        // Three cells: the middle one is the upper part of an interior cut.
        let orders = cell_orders(3);
        assert_eq!(orders.len(), 3);
        assert_eq!(orders[1], [LEFT, BOTTOM, RIGHT, TOP]);
    }

    #[test]
    fn sides_get_one_more_point_than_whole_steps() {
        let rates = PatchRates {
            step: [0.5, 0.5],
            side: [[0.3, 1.0], [0.5, 2.0]],
            subdivide: [false, false],
        };
        let mut b = Border::new([BOTTOM, RIGHT, TOP, LEFT]);
        b.tessellate([0.0, 1.0], [0.0, 1.0], &rates);
        // 1 + ⌊1 / 0.3⌋ = 4 segments along the bottom, 1 + ⌊1 / 1⌋ = 2 on top.
        assert_eq!(b.side(BOTTOM).len(), 5);
        assert_eq!(b.side(TOP).len(), 3);
        assert_eq!(b.side(TOP)[0], [1.0, 1.0]);
        assert_eq!(b.side(LEFT).first(), Some(&[0.0, 1.0]));
        assert_eq!(b.side(LEFT).last(), Some(&[0.0, 0.0]));
    }

    #[test]
    fn a_cut_between_vertices_adds_one_and_a_degenerate_triangle() {
        let side = [[0.0, 0.0], [0.4, 0.0], [1.0, 0.0]];
        let (a, b, triangle) = cut(&side, 0, 0.5);
        assert_eq!(a, vec![[0.0, 0.0], [0.4, 0.0], [0.5, 0.0]]);
        assert_eq!(b, vec![[0.5, 0.0], [1.0, 0.0]]);
        assert_eq!(triangle, Some([[1.0, 0.0], [0.5, 0.0], [0.4, 0.0]]));
        // On a vertex both parts share it and nothing is drawn.
        let (a, b, triangle) = cut(&side, 0, 0.4);
        assert_eq!((a.len(), b.len(), triangle), (2, 2, None));
    }
}
