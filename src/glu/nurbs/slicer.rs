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
/// it, each side in loop (counter-clockwise) order.
pub struct Border {
    bottom: Vec<Uv>,
    right: Vec<Uv>,
    top: Vec<Uv>,
    left: Vec<Uv>,
}

/// SGI's step count for a side: at least 1, 1 + ⌊length / rate⌋.
fn side_steps(length: f32, rate: f32) -> usize {
    let n = 1.0 + (length / rate).floor();
    if n.is_nan() { 1 } else { n.clamp(1.0, MAX_STEPS) as usize }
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

impl Border {
    /// The sides of a cell sampled at `rates`' side steps.
    pub fn new(s: [f32; 2], t: [f32; 2], rates: &PatchRates) -> Border {
        let along_s = |rate: f32| accumulate(s[0], s[1], side_steps(s[1] - s[0], rate));
        let along_t = |rate: f32| accumulate(t[0], t[1], side_steps(t[1] - t[0], rate));
        // The top and left sides run backwards: SGI fills them from their
        // far end, the first point exact.
        let backwards = |mut v: Vec<f32>, first: f32| {
            v.pop();
            v.push(first);
            v.reverse();
            v
        };
        let bottom = along_s(rates.side[0][0]).into_iter().map(|u| [u, t[0]]).collect();
        let right = along_t(rates.side[1][1]).into_iter().map(|v| [s[1], v]).collect();
        let top = backwards(along_s(rates.side[0][1]), s[1]);
        let left = backwards(along_t(rates.side[1][0]), t[1]);
        Border {
            bottom,
            right,
            top: top.into_iter().map(|u| [u, t[1]]).collect(),
            left: left.into_iter().map(|v| [s[0], v]).collect(),
        }
    }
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
        } else if linear[0] {
            Major::LeftRight
        } else if border.top.len() + border.bottom.len() < border.left.len() + border.right.len() {
            Major::LeftRight
        } else {
            Major::TopBottom
        };
        let b = border;
        let mut out = Out { sink, emit };
        match mode {
            Major::TopBottom => rect_aux(&mut out, &b.top, &b.bottom, &b.left, &b.right),
            Major::LeftRight => rect_aux(&mut out, &b.left, &b.right, &b.bottom, &b.top),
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
        out.fan(std::iter::once(top[0]).chain(left.iter().copied()).chain(bot[1..bn - 1].iter().copied()));
        out.fan(std::iter::once(bot[bn - 2]).chain(right.iter().copied()));
        return;
    }
    if bn == 2 {
        out.fan(std::iter::once(bot[0]).chain(right.iter().copied()).chain(top[1..tn - 1].iter().copied()));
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
    out.fan(std::iter::once(bot[bn - 2]).chain(right[..=d].iter().copied()).chain([top[1]]));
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
    let mut top = us(&border.top);
    top.reverse();
    let mut left = vs(&border.left);
    left.reverse();
    let across_u = |a: f32, line: f32| [a, line];
    let across_v = |a: f32, line: f32| [line, a];
    strip(&mut out, &across_u, (&top, t[1]), (&u_val, v_last));
    strip(&mut out, &across_u, (&u_val, v_first), (&us(&border.bottom), t[0]));
    strip(&mut out, &across_v, (&left, s[0]), (&v_val, u_first));
    strip(&mut out, &across_v, (&v_val, u_last), (&vs(&border.right), s[1]));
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
            while k < nu && !(up[k] > low[j]) {
                k += 1;
            }
            k -= 1;
            let uppers = up[i..=k].iter().rev().map(|&x| at(x, up_line));
            out.fan(std::iter::once(at(low[j], low_line)).chain(uppers).chain([first]));
            i = k + 1;
            first = at(up[k], up_line);
        } else {
            let mut k = j;
            while k < nl && !(low[k] >= up[i]) {
                k += 1;
            }
            let lowers = low[j..k].iter().map(|&x| at(x, low_line));
            out.fan([at(up[i], up_line), first].into_iter().chain(lowers));
            j = k;
            first = at(low[j - 1], low_line);
        }
    }
}
