//! Bounds of the squared scale factor ρ² that the quads of a run of a
//! span compute, for spans along which q does not change (screen-parallel
//! and orthographic primitives, planes receding along the screen's y).
//!
//! There the exact ρ² of every quad is the same (or, on a receding plane,
//! changes little along the row), but each quad computes it in f32 from
//! its own coordinates, so the bits differ from quad to quad. This module
//! bounds every value a quad's computation can give, rounding by rounding,
//! over a run of quads: when both ends of the bound give the same levels
//! and weight (the level of detail and the level choice are monotonic in
//! ρ²), every quad of the run gives them, and the span can take them
//! once instead of computing λ for every chunk.
//!
//! The model is the chunk's arithmetic (`fragment::coords8`,
//! `quad_lambdas8`, `rho_squared8` without r): coordinate k at column i
//! and row offset d is `((start + step·i) + dy·d) / q`, each operation
//! rounded to f32 (to nearest: the bounds are refused under another
//! rounding mode or flushed subnormals), the differences across the quad
//! rounded, then `(d·size)²` summed and the larger of the two axes taken.
//! The bounds are worked in f64, each step rounded outwards.

use crate::pipeline::fragment::Lerp;

/// `2^-50`: an f64 result's relative rounding error (at most `2^-53`)
/// with room to spare, for rounding the bounds outwards.
const F64_SLACK: f64 = 1.0 / (1u64 << 50) as f64;

/// `x ≥ 0` made no smaller than the exact value it was rounded from.
fn up(x: f64) -> f64 {
    x * (1.0 + F64_SLACK)
}

/// `x ≥ 0` made no larger than the exact value it was rounded from (0 for
/// a negative `x`).
fn down(x: f64) -> f64 {
    (x * (1.0 - F64_SLACK)).max(0.0)
}

/// An upper bound of |fl(x) − x| when an f32 operation rounds an exact
/// result x with |x| ≤ `m` to nearest: half an ulp of `m`'s binade (2^−150
/// below the normal range); infinite for magnitudes near f32's overflow,
/// which the bounds then refuse.
fn half_ulp(m: f64) -> f64 {
    if m.is_nan() || m >= pow2(120) {
        return f64::INFINITY;
    }
    if m < f64::from(f32::MIN_POSITIVE) {
        return pow2(-150);
    }
    // m's binade: its f64 exponent, 24 binades down.
    f64::from_bits((m.to_bits() & (0x7ff << 52)) - (24 << 52))
}

/// `2^e` (e within f64's normal range).
const fn pow2(e: i64) -> f64 {
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// Whether f32 arithmetic rounds to nearest and keeps subnormals (the
/// environment the bounds assume; a program can change it).
fn rounds_to_nearest() -> bool {
    use std::hint::black_box;
    let one = black_box(1.0f32);
    // 1 + ¾ ulp rounds up to nearest (down toward 0 or −∞); 1 + ¼ ulp
    // rounds down to nearest (up toward +∞).
    let up = one + black_box(0.75 * f32::EPSILON) == 1.0 + f32::EPSILON;
    let down = one + black_box(0.25 * f32::EPSILON) == 1.0;
    // A subnormal result is kept (no flush to zero), and a subnormal
    // operand is not taken as zero.
    let tiny = black_box(f32::MIN_POSITIVE) * black_box(0.5) != 0.0;
    let operand = black_box(f32::from_bits(1)) * black_box(1.0e18f32) != 0.0;
    up && down && tiny && operand
}

/// An error bound computed in f64 made large enough to cover the f64
/// evaluation's own error too: that is at most about 2^−50 of the
/// magnitudes involved, and each error bound is at least 2^−25 of them.
fn widen(error: f64) -> f64 {
    error * (1.0 + 1.0 / 1024.0)
}

/// A closed interval.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Range {
    lo: f64,
    hi: f64,
}

impl Range {
    const ZERO: Range = Range { lo: 0.0, hi: 0.0 };

    /// The least and greatest magnitudes of the values in the range.
    fn magnitudes(self) -> (f64, f64) {
        let least = if self.lo > 0.0 {
            self.lo
        } else if self.hi < 0.0 {
            -self.hi
        } else {
            0.0
        };
        (least, self.lo.abs().max(self.hi.abs()))
    }
}

/// What the quads of a span compute ρ² from, for a span of constant q.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SpanRho {
    /// s and t over w along the span.
    coord: [Lerp; 2],
    /// Their offsets at the quad's upper and lower rows (`dy·d`, as the
    /// chunk splats them).
    off_upper: [f32; 2],
    off_lower: [f32; 2],
    /// q at the quad's upper and lower rows.
    q_upper: f32,
    q_lower: f32,
    /// The texture's width and height.
    size: [f32; 2],
    /// The computed squared lengths along x (the same bounds for every
    /// quad of the span: the exact differences are constant along it).
    x_length2: Range,
    /// The bound of the error of the differences along y, over the whole
    /// span; `None` where they are exactly 0 (the same inputs at both
    /// points).
    y_error: [Option<f64>; 2],
}

impl SpanRho {
    /// The model of a span of `len` pixels on row parity `odd_row` with s,
    /// t, q, r over w `l` and their row steps `dy`, for a texture of `size`
    /// texels; `None`
    /// unless q is the same nonzero number all along the span (at its
    /// own row and the rows the quads take), the coordinates are finite
    /// and the arithmetic rounds to nearest. r is not looked at: the
    /// caller makes sure λ leaves it out.
    pub(crate) fn new(l: &[Lerp; 4], dy: &[f32; 4], odd_row: bool, size: [f32; 2], len: usize) -> Option<SpanRho> {
        let row_in_quad = if odd_row { 1.0f32 } else { 0.0 };
        let (upper, lower) = (1.0 - row_in_quad, -row_in_quad);
        let q = l[2];
        // With a step of ±0, `start + step·i` is `start` at every column.
        if q.step != 0.0 || q.start == 0.0 || !q.start.is_finite() {
            return None;
        }
        // q as the chunk computes it at its own row, the row above and the
        // quad's two rows: neither 0 nor NaN (λ's path without r).
        let q_at = |d: f32| q.start + dy[2] * d;
        if [0.0, 1.0, upper, lower]
            .iter()
            .any(|&d| !(q_at(d).is_finite() && q_at(d) != 0.0))
        {
            return None;
        }
        let finite = |l: &Lerp, dy: f32| l.start.is_finite() && l.step.is_finite() && dy.is_finite();
        if !(finite(&l[0], dy[0]) && finite(&l[1], dy[1]) && size.iter().all(|n| n.is_finite())) {
            return None;
        }
        if !rounds_to_nearest() {
            return None;
        }
        let mut span = SpanRho {
            coord: [l[0], l[1]],
            off_upper: [dy[0] * upper, dy[1] * upper],
            off_lower: [dy[0] * lower, dy[1] * lower],
            q_upper: q_at(upper),
            q_lower: q_at(lower),
            size,
            x_length2: Range::ZERO,
            y_error: [None; 2],
        };
        // The quads' points lie in columns −1 to `len`.
        let columns = len.max(1) as f64;
        span.x_length2 = span.length2([0, 1].map(|k| span.x_difference(k, columns)));
        span.y_error = [0, 1].map(|k| span.y_error(k, columns));
        Some(span)
    }

    /// The error bound of coordinate `k` over q at a row of offset `off`
    /// and q `q`, at columns of magnitude up to `columns`: (the bound of
    /// |computed − exact|, the bound of the exact value's magnitude).
    fn coord_error(&self, k: usize, off: f32, q: f32, columns: f64) -> (f64, f64) {
        let l = self.coord[k];
        let (start, step, off, q) = (
            f64::from(l.start).abs(),
            f64::from(l.step).abs(),
            f64::from(off).abs(),
            f64::from(q).abs(),
        );
        // step·i, then start + it, then + the row's offset (exact when 0).
        let m1 = up(step * columns);
        let e1 = half_ulp(m1);
        let m2 = up(up(start + m1) + e1);
        let e2 = half_ulp(m2);
        let (m3, e3) = if off == 0.0 {
            (up(m2 + e2), 0.0)
        } else {
            let m = up(up(m2 + e2) + off);
            (m, half_ulp(m))
        };
        let a_error = up(up(e1 + e2) + e3);
        let a_max = up(m3 + e3);
        // Then over q.
        let s_max = up(a_max / q);
        (up(up(a_error / q) + half_ulp(s_max)), s_max)
    }

    /// The range of the computed differences of coordinate `k` along x
    /// (from a quad's upper left point to its upper right) at columns of
    /// magnitude up to `columns`.
    fn x_difference(&self, k: usize, columns: f64) -> Range {
        let step = self.coord[k].step;
        // The same inputs at both points (no step): the same value.
        if step == 0.0 {
            return Range::ZERO;
        }
        let (e_upper, _) = self.coord_error(k, self.off_upper[k], self.q_upper, columns);
        let exact = f64::from(step) / f64::from(self.q_upper);
        let spread = up(2.0 * e_upper);
        let error = widen(up(spread + half_ulp(up(exact.abs() + spread))));
        Range {
            lo: exact - error,
            hi: exact + error,
        }
    }

    /// The bound of the error of the computed differences of coordinate
    /// `k` along y (from a quad's upper left point to its lower left) at
    /// columns of magnitude up to `columns`; `None` where they are exactly
    /// 0.
    fn y_error(&self, k: usize, columns: f64) -> Option<f64> {
        if self.off_lower[k] == self.off_upper[k] && self.q_lower == self.q_upper {
            return None;
        }
        let (e_upper, m_upper) = self.coord_error(k, self.off_upper[k], self.q_upper, columns);
        let (e_lower, m_lower) = self.coord_error(k, self.off_lower[k], self.q_lower, columns);
        let spread = up(e_lower + e_upper);
        Some(widen(up(spread + half_ulp(up(up(m_lower + m_upper) + spread)))))
    }

    /// The range of the computed differences of coordinate `k` along y
    /// over the quads whose points lie in columns `first..=last`.
    fn y_difference(&self, k: usize, first: f64, last: f64) -> Range {
        let Some(error) = self.y_error[k] else {
            return Range::ZERO;
        };
        let l = self.coord[k];
        // Linear in the column: its extremes at the run's ends.
        let at = |i: f64| {
            let x = |off: f32| f64::from(l.start) + f64::from(l.step) * i + f64::from(off);
            x(self.off_lower[k]) / f64::from(self.q_lower) - x(self.off_upper[k]) / f64::from(self.q_upper)
        };
        let (a, b) = (at(first), at(last));
        Range {
            lo: a.min(b) - error,
            hi: a.max(b) + error,
        }
    }

    /// The range of the computed squared length in texels, `(ds·w)² +
    /// (dt·h)²`, of differences in `d`.
    fn length2(&self, d: [Range; 2]) -> Range {
        let mut lo = [0.0; 2];
        let mut hi = [0.0; 2];
        for k in 0..2 {
            let (least, most) = d[k].magnitudes();
            let size = f64::from(self.size[k]);
            // v = fl(d·size), then fl(v·v).
            let (v_lo, v_hi) = (down(least * size), up(most * size));
            let e = half_ulp(v_hi);
            let (v_lo, v_hi) = (down(v_lo - e), up(v_hi + e));
            let (sq_lo, sq_hi) = (down(v_lo * v_lo), up(v_hi * v_hi));
            let e = half_ulp(sq_hi);
            lo[k] = down(sq_lo - e);
            hi[k] = up(sq_hi + e);
        }
        let (sum_lo, sum_hi) = (down(lo[0] + lo[1]), up(hi[0] + hi[1]));
        let e = half_ulp(sum_hi);
        Range {
            lo: down(sum_lo - e),
            hi: up(sum_hi + e),
        }
    }

    /// Bounds (f32, lower then upper) of every ρ² the quads of the span
    /// with points in columns `first..=last` (relative to the span's
    /// start) compute; `None` when a value could overflow.
    pub(crate) fn rho2_bounds(&self, first: f64, last: f64) -> Option<[f32; 2]> {
        let x = self.x_length2;
        let y = self.length2([0, 1].map(|k| self.y_difference(k, first, last)));
        let (lo, hi) = (x.lo.max(y.lo), x.hi.max(y.hi));
        // NaN fails too (and f64's max would have hidden it).
        let finite = |r: Range| r.lo.is_finite() && r.hi.is_finite();
        if !(finite(x) && finite(y) && hi < pow2(100)) {
            return None;
        }
        // To f32 outwards.
        let (mut lo32, mut hi32) = (lo as f32, hi as f32);
        if f64::from(lo32) > lo {
            lo32 = lo32.next_down();
        }
        if f64::from(hi32) < hi {
            hi32 = hi32.next_up();
        }
        Some([lo32.max(0.0), hi32])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A reproducible sequence in [0, 1).
    fn unit_floats(mut seed: u32) -> impl FnMut() -> f32 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed >> 8) as f32 / (1u32 << 24) as f32
        }
    }

    /// ρ² of the quad with left column `left` as the chunk computes it
    /// (the scalar form of `fragment::quad_lambdas8` without r).
    fn quad_rho2(l: &[Lerp; 4], dy: &[f32; 4], odd_row: bool, size: [f32; 2], left: f32) -> f32 {
        let row_in_quad = if odd_row { 1.0f32 } else { 0.0 };
        let coords = |i: f32, d: f32| {
            let at = |k: usize| l[k].at(i) + dy[k] * d;
            let q = at(2);
            [at(0) / q, at(1) / q]
        };
        let p0 = coords(left, 1.0 - row_in_quad);
        let px = coords(left + 1.0, 1.0 - row_in_quad);
        let py = coords(left, -row_in_quad);
        let len2 = |a: [f32; 2]| {
            let v = [(a[0] - p0[0]) * size[0], (a[1] - p0[1]) * size[1]];
            v[0] * v[0] + v[1] * v[1]
        };
        len2(px).max(len2(py))
    }

    #[test]
    fn every_quads_rho2_lies_within_the_bounds() {
        let mut next = unit_floats(0x2545_f491);
        for case in 0..4000 {
            let n = 1 + (next() * 1919.0) as usize;
            let odd_row = case % 2 == 1;
            let scale = [0.01, 1.0, 40.0, 1000.0][case % 4];
            let q = 0.05 + next() * 2.0;
            let mut l = [Lerp::default(); 4];
            let mut dy = [0.0f32; 4];
            for k in 0..2 {
                l[k] = Lerp {
                    start: (next() - 0.5) * scale * q,
                    step: (next() - 0.5) * scale * q / n as f32,
                };
                dy[k] = (next() - 0.5) * scale * q / 500.0;
            }
            // Screen-parallel (t's step 0, s's row step 0) or a receding
            // plane (q changing between rows).
            match case % 3 {
                0 => {
                    l[1].step = 0.0;
                    dy[0] = 0.0;
                    dy[2] = 0.0;
                }
                1 => dy[2] = (next() - 0.5) * q / 200.0,
                _ => {}
            }
            l[2] = Lerp { start: q, step: 0.0 };
            let size = [256.0, [256.0, 64.0, 7.0][case % 3]];
            let Some(span) = SpanRho::new(&l, &dy, odd_row, size, n) else {
                continue;
            };
            let x0 = (next() * 3.0) as usize;
            let first = -((x0 & 1) as f64);
            let [lo, hi] = span.rho2_bounds(first, n as f64).expect("finite");
            for p in 0..n {
                let left = p as f32 - ((x0 + p) & 1) as f32;
                let rho2 = quad_rho2(&l, &dy, odd_row, size, left);
                assert!(
                    lo <= rho2 && rho2 <= hi,
                    "case {case} pixel {p}: {rho2} outside [{lo}, {hi}]"
                );
            }
            // Tight enough to be of use: within a few thousandths.
            if case % 3 == 0 {
                assert!(hi / lo.max(f32::MIN_POSITIVE) < 1.02, "case {case}: [{lo}, {hi}]");
            }
        }
    }

    #[test]
    fn q_that_changes_along_the_span_or_is_zero_has_no_bounds() {
        let l = |q: Lerp| {
            [
                Lerp { start: 0.5, step: 0.01 },
                Lerp { start: 0.25, step: 0.0 },
                q,
                Lerp::default(),
            ]
        };
        let dy = [0.0, 0.01, 0.0, 0.0];
        assert!(SpanRho::new(&l(Lerp { start: 1.0, step: 1e-3 }), &dy, false, [64.0; 2], 100).is_none());
        assert!(SpanRho::new(&l(Lerp { start: 0.0, step: 0.0 }), &dy, false, [64.0; 2], 100).is_none());
        // q through 0 one row away.
        let dy_q = [0.0, 0.01, -1.0, 0.0];
        assert!(SpanRho::new(&l(Lerp { start: 1.0, step: 0.0 }), &dy_q, false, [64.0; 2], 100).is_none());
        assert!(SpanRho::new(&l(Lerp { start: 1.0, step: -0.0 }), &dy, true, [64.0; 2], 100).is_some());
    }
}
