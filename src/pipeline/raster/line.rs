//! Line segment rasterization (OpenGL 1.5 §3.4): the diamond-exit rule.
//!
//! Segment P_a→P_b produces the fragment of each pixel whose diamond
//! |x − x_c| + |y − y_c| < ½ it intersects, except the diamond containing
//! P_b (so the segments of a strip meet without a gap or a double hit).
//! Endpoint ties are resolved as the spec does, by moving both endpoints by
//! −(ε, ε²). The tests are exact: positions are snapped to 1/256 pixel and
//! the perturbation is applied in a finer integer grid, in i128.
//!
//! Wide lines (width w > 1), as the spec's non-antialiased wide lines: each
//! column (x-major) or row (y-major) the unit-width segment covers gets w
//! fragments, starting where the segment moved by −(w−1)/2 along the minor
//! axis crosses it. (Taking the columns from the unmoved segment keeps the
//! ends where both Mesa drivers put them.)

use glam::{BVec4A, Vec4};

use super::{Rect, WinVertex};
use crate::abi::gl::{GL_LEQUAL, GL_LESS};
use crate::framebuffer::{DEPTH_FAR, DEPTH_MAX};
use crate::pipeline::fragment::{DrawTargets, FragmentSetup, Lerp, Span, SpanFn, Targets};

/// Fixed-point position units per pixel (8 sub-pixel bits).
const ONE: i128 = 256;
/// The finer grid for the perturbation: one fixed-point unit = 2^32 steps.
const FINE: i128 = 1 << 32;
/// ε in fine steps (ε² is then one step).
const EPS: i128 = 1 << 16;
/// Half a pixel, in fine steps: the diamond's radius.
const RADIUS: i128 = ONE / 2 * FINE;

/// A rational bound t = num/den with den > 0.
#[derive(Clone, Copy)]
struct Ratio {
    num: i128,
    den: i128,
}

impl Ratio {
    fn less(self, other: Ratio) -> bool {
        self.num * other.den < other.num * self.den
    }
}

struct Segment {
    a: (i128, i128),
    d: (i128, i128),
    b: (i128, i128),
}

impl Segment {
    fn new(ax: f32, ay: f32, bx: f32, by: f32) -> Segment {
        let fine = |v: f32| (f64::from(v) * ONE as f64).round_ties_even() as i128 * FINE;
        let a = (fine(ax) - EPS, fine(ay) - 1);
        let b = (fine(bx) - EPS, fine(by) - 1);
        Segment {
            a,
            b,
            d: (b.0 - a.0, b.1 - a.1),
        }
    }

    fn contains_end(&self, c: (i128, i128)) -> bool {
        (self.b.0 - c.0).abs() + (self.b.1 - c.1).abs() < RADIUS
    }

    /// Whether the segment meets the open diamond centred at `c`.
    fn meets(&self, c: (i128, i128)) -> bool {
        // t ∈ [0, 1] with s1·(x(t) − cx) + s2·(y(t) − cy) < RADIUS for all signs.
        let mut lo: Option<Ratio> = None;
        let mut hi: Option<Ratio> = None;
        for (s1, s2) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let f0 = s1 * (self.a.0 - c.0) + s2 * (self.a.1 - c.1);
            let f1 = s1 * self.d.0 + s2 * self.d.1;
            let g = RADIUS - f0; // need t·f1 < g
            if f1 == 0 {
                if g <= 0 {
                    return false;
                }
            } else if f1 > 0 {
                let r = Ratio { num: g, den: f1 };
                if hi.is_none_or(|h| r.less(h)) {
                    hi = Some(r);
                }
            } else {
                let r = Ratio { num: -g, den: -f1 };
                if lo.is_none_or(|l| l.less(r)) {
                    lo = Some(r);
                }
            }
        }
        let zero = Ratio { num: 0, den: 1 };
        let one = Ratio { num: 1, den: 1 };
        lo.is_none_or(|l| l.less(one))
            && hi.is_none_or(|h| zero.less(h))
            && match (lo, hi) {
                (Some(l), Some(h)) => l.less(h),
                _ => true,
            }
    }
}

/// Calls `emit(x, y)` for every fragment of the unit-width segment a→b
/// whose major-axis coordinate is within `limit` (inclusive), in the order
/// of that coordinate.
pub fn diamond_exit(a: (f32, f32), b: (f32, f32), limit: Option<(i64, i64)>, emit: impl FnMut(i64, i64)) {
    diamond_exit_snapped(a, b, None, limit, emit);
}

/// [`diamond_exit`], given the ends already snapped (`units`: a_x, a_y,
/// b_x, b_y in 1/256 pixel, as [`Walk::new`] snaps them) when the caller
/// knows them and they are in the incremental walk's range
/// ([`in_incremental_range`]).
#[inline(always)]
fn diamond_exit_snapped(
    a: (f32, f32),
    b: (f32, f32),
    units: Option<[i64; 4]>,
    limit: Option<(i64, i64)>,
    mut emit: impl FnMut(i64, i64),
) {
    // One call of `emit` for both walks, so that it is inlined.
    let mut listed = Vec::new().into_iter();
    let mut incremental = match units {
        Some(u) => Some(Walk::from_units(u, limit)),
        None => Walk::new(a, b, limit),
    };
    if incremental.is_none() {
        let mut v = Vec::new();
        walk(a, b, limit, true, |x, y| v.push((x, y)));
        listed = v.into_iter();
    }
    let pixels = std::iter::from_fn(|| match &mut incremental {
        Some(w) => w.next(),
        None => listed.next(),
    });
    for (x, y) in pixels {
        emit(x, y);
    }
}

/// Snapped coordinates (1/256 pixel) below this size (2^21 pixels, beyond
/// the guard band) take the incremental walk: every product it forms then
/// fits in i64.
const INCREMENTAL_UNITS: f64 = (1u64 << 29) as f64;

/// Whether the window coordinate `v` is within the incremental walk's
/// range: |256·v| < 2^29 (exact in f32: a power of two), the test
/// [`Walk::new`] makes. False for NaN and ±∞.
#[inline(always)]
fn in_incremental_range(v: f32) -> bool {
    v.abs() < (1u32 << 21) as f32
}

/// The pixel whose open diamond holds the snapped end (x, y) (1/256 pixel)
/// moved by −(ε, ε²), if one does. It can only be the pixel whose square
/// holds the moved end. On the diamond's boundary (L1 distance exactly ½)
/// the move takes the end inside only when it lies right of the centre:
/// moving left by ε brings it closer, and ε² down cannot outweigh ε.
#[inline(always)]
fn end_pixel(x: i64, y: i64) -> Option<(i64, i64)> {
    // floor((v − ε) / 256) for an integer v.
    let (px, py) = ((x - 1) >> 8, (y - 1) >> 8);
    let (ox, oy) = (x - (px * 256 + 128), y - (py * 256 + 128));
    let l1 = ox.abs() + oy.abs();
    (l1 < 128 || l1 == 128 && ox > 0).then_some((px, py))
}

/// The diamond-exit rule walked along the major axis in integers, with the
/// same −(ε, ε²) perturbation as the exact test (ε = 2^−16 of the 1/256
/// grid, ε² = 2^−32 of it), so it decides every pixel as that test does.
///
/// With |slope| ≤ 1 the L1 distance from a centre to a point of the segment
/// falls until the major coordinate reaches the centre's and rises after,
/// so at most one pixel of a column is met:
/// * in a column whose centre line the segment crosses, the one whose
///   diamond holds the crossing (none when it is on a pixel boundary);
/// * in the other columns, the one whose diamond holds the nearer end (the
///   first end's pixel; the second end's is never drawn).
///
/// The crossing, n(c) = a_n − p_n + d_n/d_m · (c − a_m + p_m) for the
/// column centre c, is stepped as the quotient q and remainder r of
/// M = a_n·d_m + d_n·(c − a_m) by 256·d_m (Bresenham's), the perturbation
/// P = d_n·p_m − d_m·p_n (in 2^−32 units) entering only the decision.
///
/// Its state: the next column and the last, the crossing's quotient and
/// remainder at the next crossed column.
struct Walk {
    x_major: bool,
    k: i64,
    end: i64,
    /// The crossed columns within the limit.
    first: i64,
    last: i64,
    q: i64,
    r: i64,
    q_step: i64,
    r_step: i64,
    span: i64,
    /// The perturbation P, and whether it is below a fine unit.
    p: i64,
    small: bool,
    /// The first end's pixel when its column is not crossed.
    first_alone: Option<(i64, i64)>,
    last_end: Option<(i64, i64)>,
}

impl Walk {
    /// `None`, for ends beyond its range (or not finite), which the
    /// diamond-by-diamond walk takes.
    #[inline(always)]
    fn new(a: (f32, f32), b: (f32, f32), limit: Option<(i64, i64)>) -> Option<Walk> {
        let scaled = [a.0, a.1, b.0, b.1].map(|v| f64::from(v) * ONE as f64);
        // (NaN fails the test too.)
        if !scaled.iter().all(|v| v.abs() < INCREMENTAL_UNITS) {
            return None;
        }
        // To nearest, ties to even, as the exact test snaps: adding and
        // taking away 1.5·2^52 rounds a value this small to an integer.
        const ROUND: f64 = 6_755_399_441_055_744.0;
        Some(Walk::from_units(scaled.map(|v| ((v + ROUND) - ROUND) as i64), limit))
    }

    /// The walk of the segment whose ends snapped to `[ax, ay, bx, by]`
    /// (1/256 pixel), each of magnitude below 2^29.
    #[inline(always)]
    fn from_units([ax, ay, bx, by]: [i64; 4], limit: Option<(i64, i64)>) -> Walk {
        debug_assert!([ax, ay, bx, by].iter().all(|u| u.abs() <= 1 << 29));
        let x_major = (bx - ax).abs() >= (by - ay).abs();
        let (first_end, last_end) = (end_pixel(ax, ay), end_pixel(bx, by));
        // Major and minor axes: coordinates, and the perturbation in fine
        // steps (2^−32 of a 1/256 unit).
        let (am, an, bm, bn, pm, pn) = if x_major {
            (ax, ay, bx, by, EPS as i64, 1)
        } else {
            (ay, ax, by, bx, 1, EPS as i64)
        };
        let major_of = |p: (i64, i64)| if x_major { p.0 } else { p.1 };
        let (lo, hi) = limit.unwrap_or((i64::MIN, i64::MAX));
        // The same line with d_m > 0.
        let (dm, dn) = if bm >= am {
            (bm - am, bn - an)
        } else {
            (am - bm, an - bn)
        };
        let (m_lo, m_hi) = (am.min(bm), am.max(bm));
        // The columns crossed: centre 256k + 128 within [m_lo − p_m,
        // m_hi − p_m) (0 < p_m < 2^32 below a unit) is 256k + 128 ∈
        // [m_lo, m_hi).
        let (k0, k1) = ((m_lo + 127) >> 8, (m_hi - 129) >> 8);
        // The first end's pixel, unless its column is crossed (the crossing
        // finds it there) or it is also the last end's.
        let first_alone = first_end.filter(|&p| {
            let m = major_of(p);
            (m < k0 || m > k1) && lo <= m && m <= hi && Some(p) != last_end
        });
        let (first, last) = (k0.max(lo), k1.min(hi));
        // The columns walked: the crossed ones within the limit and the
        // first end's beside them.
        let (k, end) = match first_alone {
            Some(p) => (first.min(major_of(p)), last.max(major_of(p))),
            None => (first, last),
        };
        let span = 256 * dm;
        let (mut q, mut r) = (0, 0);
        if first <= last {
            let m = an * dm + dn * (first * 256 + 128 - am);
            (q, r) = (m.div_euclid(span), m.rem_euclid(span));
        }
        // M's change per column, 256·d_n with |d_n| ≤ d_m: a quotient of
        // −1, 0 or 1 (only for d_n = d_m) and a remainder.
        let q_step = if dn == dm { 1 } else { i64::from(dn < 0).wrapping_neg() };
        let r_step = 256 * dn - q_step * span;
        // |d| < 2^30 and p_m, p_n ≤ 2^16: within i64.
        let p = dn * pm - dm * pn;
        Walk {
            x_major,
            k,
            end,
            first,
            last,
            q,
            r,
            q_step,
            r_step,
            span,
            p,
            // |P| below one fine unit's 2^32 steps moves the crossing only
            // when it is exactly on a row boundary (r = 0).
            small: i128::from(p).abs() < FINE,
            first_alone,
            last_end,
        }
    }

    /// The next fragment, in the order of the major coordinate.
    #[inline(always)]
    fn next(&mut self) -> Option<(i64, i64)> {
        while self.k <= self.end {
            let k = self.k;
            self.k += 1;
            let pixel = if k < self.first || k > self.last {
                self.first_alone
                    .filter(|&p| (if self.x_major { p.0 } else { p.1 }) == k)
            } else {
                let row = if self.small && self.r != 0 {
                    Some(self.q)
                } else {
                    crossing_row(self.q, self.r, i128::from(self.p), self.span)
                };
                self.q += self.q_step;
                self.r += self.r_step;
                if self.r >= self.span {
                    self.r -= self.span;
                    self.q += 1;
                }
                row.map(|row| if self.x_major { (k, row) } else { (row, k) })
                    .filter(|&p| Some(p) != self.last_end)
            };
            if pixel.is_some() {
                return pixel;
            }
        }
        None
    }
}

/// The incremental walk alone (for the tests): false, having emitted
/// nothing, where it does not apply.
#[cfg(test)]
fn incremental(a: (f32, f32), b: (f32, f32), limit: Option<(i64, i64)>, emit: &mut impl FnMut(i64, i64)) -> bool {
    let Some(mut w) = Walk::new(a, b, limit) else {
        return false;
    };
    while let Some((x, y)) = w.next() {
        emit(x, y);
    }
    true
}

/// The row whose diamond holds the perturbed crossing F·M + P, M = q·span +
/// r (0 ≤ r < span), F = 2^32, in units of F·span; `None` when it falls on
/// a row boundary. |P| < F·span, so it moves the crossing by at most a row.
#[inline(never)]
fn crossing_row(q: i64, r: i64, p: i128, span: i64) -> Option<i64> {
    let v = i128::from(r) * FINE + p;
    let d = i128::from(span) * FINE;
    if v == 0 || v == d {
        None
    } else if v < 0 {
        Some(q - 1)
    } else if v < d {
        Some(q)
    } else {
        Some(q + 1)
    }
}

/// Pixels whose diamond test is decided in f64: the L1 distance from a
/// centre to the segment is more than this far from ½ (the −(ε, ε²)
/// perturbation moves it by about 6·10⁻⁸ pixel; f64 errors at 2^20 pixels
/// are below 10⁻⁹). Closer ones, such as the exact ties of pixel-aligned
/// lines, take the exact test.
const CLEAR_MARGIN: f64 = 1e-5;

/// The L1 distance from `c` to the segment a→b: the function is convex and
/// piecewise linear along the segment, falling until the major coordinate
/// crosses the centre's and rising after it (the major axis's change
/// outweighs the minor's), so its minimum is there, or at the nearer end.
#[inline(always)]
fn l1_distance(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let d = (b.0 - a.0, b.1 - a.1);
    let (dm, cm, am) = if d.0.abs() >= d.1.abs() {
        (d.0, c.0, a.0)
    } else {
        (d.1, c.1, a.1)
    };
    let t = if dm != 0.0 {
        ((cm - am) / dm).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a.0 + d.0 * t - c.0).abs() + (a.1 + d.1 * t - c.1).abs()
}

/// `v.floor()`, without the library call the baseline x86-64 target makes
/// for it (it has no rounding instruction).
#[inline(always)]
fn floor_f64(v: f64) -> f64 {
    const EXACT: f64 = (1u64 << 52) as f64;
    // At and above 2^52 every value is an integer (and ±∞, NaN, ±0 are
    // their own floor).
    if v.is_nan() || v.abs() >= EXACT || v == 0.0 {
        return v;
    }
    let t = v as i64 as f64;
    if t > v { t - 1.0 } else { t }
}

/// `v.floor() as i64` (saturating, NaN to 0), without a library call.
#[inline(always)]
fn floor_i64(v: f64) -> i64 {
    let i = v as i64;
    if (i as f64) > v { i.saturating_sub(1) } else { i }
}

/// `v.round_ties_even()`, without a library call: adding and taking away
/// 2^52 rounds to an integer in the default rounding mode (to nearest, ties
/// to even); the sign is kept for a result of zero.
#[inline(always)]
fn round_ties_even_f64(v: f64) -> f64 {
    const EXACT: f64 = (1u64 << 52) as f64;
    if v.is_nan() || v.abs() >= EXACT {
        return v;
    }
    let m = EXACT.copysign(v);
    ((v + m) - m).copysign(v)
}

/// Coordinates of at most this size (in 1/256 pixel) have exact differences
/// in f64, so the major axis can be chosen there without the exact segment.
const EXACT_UNITS: f64 = (1u64 << 50) as f64;

/// [`diamond_exit`], deciding clear cases in f64 when `fast`, and every
/// case exactly otherwise (what the tests compare it with).
fn walk(a: (f32, f32), b: (f32, f32), limit: Option<(i64, i64)>, fast: bool, mut emit: impl FnMut(i64, i64)) {
    // The exact segment (i128 arithmetic) is made only when a test is too
    // close to call in f64: most short lines never need it.
    let exact_segment = std::cell::OnceCell::new();
    let seg = || exact_segment.get_or_init(|| Segment::new(a.0, a.1, b.0, b.1));
    // The snapped endpoints, as the exact test sees them (unperturbed), in
    // 1/256 pixel and in pixels.
    let units = |v: f32| round_ties_even_f64(f64::from(v) * ONE as f64);
    let (ua, ub) = ((units(a.0), units(a.1)), (units(b.0), units(b.1)));
    let (af, bf) = (
        (ua.0 / ONE as f64, ua.1 / ONE as f64),
        (ub.0 / ONE as f64, ub.1 / ONE as f64),
    );
    let decide = |distance: f64, exact: &dyn Fn() -> bool| {
        if fast && distance < 0.5 - CLEAR_MARGIN {
            true
        } else if fast && distance > 0.5 + CLEAR_MARGIN {
            false
        } else {
            exact()
        }
    };
    // The perturbation moves both ends alike, so the exact segment's
    // direction is the difference of the snapped ends.
    let x_major = walks_x_major(a, b);
    let centre = |px: i64, py: i64| {
        (
            (i128::from(px) * ONE + ONE / 2) * FINE,
            (i128::from(py) * ONE + ONE / 2) * FINE,
        )
    };
    // Walk the major axis; at each step the candidates are the pixels near
    // the segment on the minor axis.
    let (ma, mb, na, nb) = if x_major {
        (a.0, b.0, a.1, b.1)
    } else {
        (a.1, b.1, a.0, b.0)
    };
    let (m_lo, m_hi) = (ma.min(mb), ma.max(mb));
    if !m_lo.is_finite() || !m_hi.is_finite() || !na.is_finite() || !nb.is_finite() {
        return;
    }
    // Columns whose diamond (open, one pixel wide along the major axis) can
    // reach the segment; the exact walk also tries one more on each side.
    let reach = if fast { 1e-3 } else { 1.0 };
    let mut first = floor_i64(f64::from(m_lo - reach));
    let mut last = floor_i64(f64::from(m_hi + reach));
    if let Some((lo, hi)) = limit {
        first = first.max(lo);
        last = last.min(hi);
    }
    // Interior columns (the segment spans the whole diamond along the major
    // axis) in f64: with |slope| ≤ 1 the segment meets the diamond of the
    // pixel whose centre is within ½ of where it crosses the column's centre
    // line, so one evaluation finds the fragment unless that crossing is
    // near a pixel boundary (a tie the perturbation breaks).
    let (maf, mbf, naf, nbf) = if x_major {
        (af.0, bf.0, af.1, bf.1)
    } else {
        (af.1, bf.1, af.0, bf.0)
    };
    let (mlo_f, mhi_f) = (maf.min(mbf), maf.max(mbf));
    let slope_f = if mbf != maf { (nbf - naf) / (mbf - maf) } else { 0.0 };
    for major in first..=last {
        let m0 = major as f64;
        // Where the line through the segment crosses the column's centre
        // line: with |slope| ≤ 1 the L1 distance from a centre of this
        // column to the line is its distance to this point along the minor
        // axis, a lower bound of its distance to the segment.
        let crossing = naf + slope_f * (m0 + 0.5 - maf);
        if fast && mlo_f < m0 - CLEAR_MARGIN && mhi_f > m0 + 1.0 + CLEAR_MARGIN {
            let floor = floor_f64(crossing);
            if crossing - floor > CLEAR_MARGIN && floor + 1.0 - crossing > CLEAR_MARGIN {
                let minor = floor as i64;
                if x_major {
                    emit(major, minor);
                } else {
                    emit(minor, major);
                }
                continue;
            }
        }
        let mc = major as f32 + 0.5;
        let t = if mb != ma { (mc - ma) / (mb - ma) } else { 0.0 };
        let minor_at = na + (nb - na) * t.clamp(0.0, 1.0);
        let guess = floor_i64(f64::from(minor_at));
        for minor in guess - 1..=guess + 1 {
            // Clearly outside the diamond: the full test would say so in
            // f64 (twice the margin covers both evaluations' rounding).
            if fast && (crossing - (minor as f64 + 0.5)).abs() > 0.5 + 2.0 * CLEAR_MARGIN {
                continue;
            }
            let (px, py) = if x_major { (major, minor) } else { (minor, major) };
            let cf = (px as f64 + 0.5, py as f64 + 0.5);
            if decide(l1_distance(af, bf, cf), &|| seg().meets(centre(px, py)))
                && !decide((bf.0 - cf.0).abs() + (bf.1 - cf.1).abs(), &|| {
                    seg().contains_end(centre(px, py))
                })
            {
                emit(px, py);
            }
        }
    }
}

/// Whether the walks take x as the major axis of the segment a→b: from its
/// snapped ends (unperturbed: the perturbation moves both ends alike), as
/// the exact test sees it. Ends whose |dx| and |dy| nearly agree can decide
/// otherwise than the unsnapped ends. ([`Walk::new`] decides the same from
/// its integer ends.)
fn walks_x_major(a: (f32, f32), b: (f32, f32)) -> bool {
    let units = |v: f32| round_ties_even_f64(f64::from(v) * ONE as f64);
    let (ua, ub) = ((units(a.0), units(a.1)), (units(b.0), units(b.1)));
    if [ua.0, ua.1, ub.0, ub.1].iter().all(|u| u.abs() < EXACT_UNITS) {
        (ub.0 - ua.0).abs() >= (ub.1 - ua.1).abs()
    } else {
        let d = Segment::new(a.0, a.1, b.0, b.1).d;
        d.0.abs() >= d.1.abs()
    }
}

/// The limit of the walk's major coordinate that keeps every fragment in
/// `clip`, `extra` beyond it either way: on the axis the walk takes, which
/// is not always the one the unsnapped ends give.
fn clip_limit(a: (f32, f32), b: (f32, f32), clip: &Rect, extra: i64) -> (i64, i64) {
    if walks_x_major(a, b) {
        (clip.x0 as i64 - extra, clip.x1 as i64 + extra)
    } else {
        (clip.y0 as i64 - extra, clip.y1 as i64 + extra)
    }
}

/// Line stippling (§3.4.2): the fragment columns of a segment are counted
/// from its starting vertex; column s is drawn when bit (s / factor) mod 16
/// of the pattern is set.
pub struct Stipple<'a> {
    pub pattern: u16,
    pub factor: u32,
    pub counter: &'a mut u32,
}

/// Rasterizes a segment of `width` pixels with smooth or flat colour.
/// `span_fn` gives the span function, when the segment needs one (the
/// common state writes fragments without it).
#[allow(clippy::too_many_arguments)]
pub fn draw(
    a: &WinVertex,
    b: &WinVertex,
    width: u32,
    flat: Option<u32>,
    secondary: bool,
    clip: &Rect,
    frag: &FragmentSetup,
    span_fn: impl FnOnce() -> SpanFn,
    targets: &mut Targets<'_>,
    stipple: Option<Stipple<'_>>,
) {
    if width <= 1
        && stipple.is_none()
        && let Some(plot) = Plot::new(frag)
    {
        aliased(&End::of(a), &End::of(b), None, flat, secondary, clip, plot, targets);
        return;
    }
    general(a, b, width, flat, secondary, clip, frag, span_fn(), targets, stipple);
}

/// Any segment, each fragment a one-pixel span through `span_fn`.
#[allow(clippy::too_many_arguments)]
fn general(
    a: &WinVertex,
    b: &WinVertex,
    width: u32,
    flat: Option<u32>,
    secondary: bool,
    clip: &Rect,
    frag: &FragmentSetup,
    span_fn: SpanFn,
    targets: &mut Targets<'_>,
    stipple: Option<Stipple<'_>>,
) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let x_major = dx.abs() >= dy.abs();
    let w = width.max(1) as i64;
    let shift = (w - 1) as f32 / 2.0;
    let limit = clip_limit((a.x, a.y), (b.x, b.y), clip, w);
    // The lowest (x-major) or leftmost (y-major) fragment of a wide line's
    // column: where the segment moved by −(w−1)/2 crosses the pixel's centre
    // line, ties broken by the spec's −(ε, ε²) perturbation.
    let (ma, mb, na, nb) = if x_major {
        (a.x, b.x, a.y, b.y)
    } else {
        (a.y, b.y, a.x, b.x)
    };
    let slope = if mb != ma { (nb - na) / (mb - ma) } else { 0.0 };
    let lowest = |major: i64, minor: i64| -> i64 {
        if w == 1 {
            return minor;
        }
        let m = ((major as f32 + 0.5 - ma) / if mb != ma { mb - ma } else { 1.0 }).clamp(0.0, 1.0);
        let at = na + (nb - na) * m - shift;
        let f = at.floor();
        let up = if x_major { slope > 0.0 } else { false };
        (if at == f && !up { f - 1.0 } else { f }) as i64
    };
    let mut column = |px: i64, py: i64| {
        // The fragment's parameter along the segment (spec eq. 3.1).
        let t = if len2 > 0.0 {
            (((px as f32 + 0.5 - a.x) * dx + (py as f32 + 0.5 - a.y) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let low = if x_major { lowest(px, py) } else { lowest(py, px) };
        let mut s = Span {
            flat: flat.unwrap_or(0),
            ..Span::default()
        };
        s.z = Lerp {
            start: a.z + (b.z - a.z) * t,
            step: 0.0,
        };
        if flat.is_none() {
            // Perspective-correct colour: interpolate c/w and 1/w.
            let q = a.inv_w + (b.inv_w - a.inv_w) * t;
            let at = |ca: f32, cb: f32| {
                let v = (ca * 255.0 * a.inv_w + (cb * 255.0 * b.inv_w - ca * 255.0 * a.inv_w) * t) / q;
                Lerp { start: v, step: 0.0 }
            };
            for k in 0..4 {
                s.color[k] = at(a.color[k], b.color[k]);
            }
            if secondary {
                for k in 0..3 {
                    s.secondary[k] = at(a.secondary[k], b.secondary[k]);
                }
            }
        }
        // Colours and the fog coordinate are divided by q = 1: they are
        // interpolated here already.
        s.q = Lerp { start: 1.0, step: 0.0 };
        let q = a.inv_w + (b.inv_w - a.inv_w) * t;
        s.fog.start = (a.fog * a.inv_w + (b.fog * b.inv_w - a.fog * a.inv_w) * t) / q;
        // Per textured unit: s/w, t/w, q/w at the fragment, and their
        // change per pixel in x and y (for the level of detail).
        for (slot, stage) in frag.texture.iter().flat_map(|t| t.0.iter()).enumerate() {
            let (ua, ub) = (a.tex.units[stage.unit()], b.tex.units[stage.unit()]);
            let (dtdx, dtdy) = if len2 > 0.0 { (dx / len2, dy / len2) } else { (0.0, 0.0) };
            for (k, c) in [0, 1, 3, 2].into_iter().enumerate() {
                let (ta, tb) = (ua[c] * a.inv_w, ub[c] * b.inv_w);
                s.tex[slot][k] = Lerp {
                    start: ta + (tb - ta) * t,
                    step: (tb - ta) * dtdx,
                };
                s.tex_dy[slot][k] = (tb - ta) * dtdy;
            }
        }
        for k in 0..w {
            let (x, y) = if x_major { (px, low + k) } else { (low + k, py) };
            if clip.contains(x, y) {
                s.y = y as usize;
                s.x0 = x as usize;
                s.x1 = x as usize + 1;
                span_fn(targets, frag, &s);
            }
        }
    };
    match stipple {
        None => diamond_exit((a.x, a.y), (b.x, b.y), Some(limit), column),
        Some(st) => {
            // Columns in the order they are produced, from the start.
            let mut columns = Vec::new();
            diamond_exit((a.x, a.y), (b.x, b.y), Some(limit), |px, py| columns.push((px, py)));
            // (In the order of the walk's major axis, which is not always
            // the unsnapped ends'.)
            let backwards = if walks_x_major((a.x, a.y), (b.x, b.y)) {
                b.x < a.x
            } else {
                b.y < a.y
            };
            if backwards {
                columns.reverse();
            }
            for (px, py) in columns {
                let bit = (*st.counter / st.factor) % 16;
                if st.pattern >> bit & 1 != 0 {
                    column(px, py);
                }
                *st.counter = st.counter.wrapping_add(1);
            }
        }
    }
}

/// How a fragment of an aliased line is written in the common state (no
/// texture, fog, alpha test, blending, stencil, logic op or query; one
/// colour buffer; depth test off, `GL_LESS` or `GL_LEQUAL`): chosen once per
/// line, so each fragment is a scalar test and store instead of a span call.
#[derive(Clone, Copy)]
pub struct Plot {
    /// The depth function, `None` when depth is neither read nor written.
    depth: Option<(bool, bool)>, // (less-or-equal, write)
    mask: u32,
}

impl Plot {
    /// `None` when `frag` is not the common state. (Its targets are then
    /// one colour buffer: only `FrontAndBack` gives a second.)
    #[inline(always)]
    pub fn new(frag: &FragmentSetup) -> Option<Plot> {
        let simple = frag.texture.is_none()
            && frag.ops.is_none()
            && frag.stencil.is_none()
            && frag.logic_op.is_none()
            && frag.stipple.is_none()
            && frag.samples.is_none()
            && frag.targets != DrawTargets::FrontAndBack;
        if !simple {
            return None;
        }
        let depth = match frag.depth {
            None => None,
            // GL_DEPTH_CLAMP narrows the range: the span functions clamp.
            Some(d) if d.range != [0, DEPTH_MAX] => return None,
            Some(d) if d.func == GL_LESS => Some((false, d.write)),
            Some(d) if d.func == GL_LEQUAL => Some((true, d.write)),
            Some(_) => return None,
        };
        Some(Plot {
            depth,
            mask: frag.color_mask,
        })
    }

    /// One fragment, as the span functions would write it: depth clamped to
    /// the buffer's range and rounded, tested and written, then the colour
    /// under the mask.
    #[inline(always)]
    fn put(self, t: &mut Targets<'_>, x: usize, y: usize, z: f32, color: impl FnOnce() -> u32) {
        debug_assert!(t.color2.is_none());
        let i = (y - t.y0) * t.width + x;
        if let Some((or_equal, write)) = self.depth {
            // The span functions' max/min: NaN becomes 0.
            let z = if z > 0.0 { z } else { 0.0 };
            let z = if z < DEPTH_FAR { z } else { DEPTH_FAR };
            const TWO23: f32 = 8_388_608.0;
            let z = if z < TWO23 { (z + TWO23) - TWO23 } else { z };
            let stored = t.depth[i];
            if !(z < stored || or_equal && z <= stored) {
                return;
            }
            if write {
                t.depth[i] = z;
            }
        }
        let c = color();
        let old = t.color[i];
        t.color[i] = (c & self.mask) | (old & !self.mask);
    }
}

/// A colour channel in [0, 255] units to a byte as the span functions
/// convert it: clamped (NaN to 0), rounded to nearest, ties to even.
#[inline(always)]
fn channel_byte(v: f32) -> u32 {
    let v = if v > 0.0 { v } else { 0.0 };
    let v = if v < 255.0 { v } else { 255.0 };
    // To nearest, ties to even, as `round_ties_even` (a library call on
    // the baseline target): exact for 0 ≤ v < 2^23.
    const TWO23: f32 = 8_388_608.0;
    ((v + TWO23) - TWO23) as u32
}

/// What the aliased walk reads of a segment's end: its window position,
/// depth (in depth-buffer units) and 1/w, and the colours of the face drawn.
#[derive(Clone, Copy, Debug)]
pub struct End {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub inv_w: f32,
    pub color: Vec4,
    pub secondary: Vec4,
}

impl End {
    #[inline(always)]
    fn of(w: &WinVertex) -> End {
        End {
            x: w.x,
            y: w.y,
            z: w.z,
            inv_w: w.inv_w,
            color: w.color,
            secondary: w.secondary,
        }
    }
}

/// A width-1, unstippled segment in the common state (`plot`) between two
/// vertices that needed no clipping: the fragments [`draw`] gives for their
/// window vertices, the walk starting from the ends as the transform stage
/// snapped them (`snap`, 1/256 pixel: what the walk would compute again;
/// each vertex of a strip or loop is snapped once).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn unclipped(
    a: &End,
    b: &End,
    snap: [[i32; 2]; 2],
    flat: Option<u32>,
    secondary: bool,
    clip: &Rect,
    plot: Plot,
    targets: &mut Targets<'_>,
) {
    // Within the incremental walk's range the snapped ends are the walk's
    // own (the transform stage rounds 256·v, exact in f32, to nearest, ties
    // to even, as the walk does); beyond it the walk decides for itself.
    let in_range = [a.x, a.y, b.x, b.y].into_iter().all(in_incremental_range);
    let units = in_range.then(|| {
        let [[ax, ay], [bx, by]] = snap;
        [ax, ay, bx, by].map(i64::from)
    });
    aliased(a, b, units, flat, secondary, clip, plot, targets);
}

/// A width-1, unstippled, non-smooth segment in the common state: the
/// per-line constants computed once, each fragment evaluated from its
/// parameter t exactly as the general path does (so the bytes are the same).
/// `units`: the ends snapped, when the caller has them (see
/// [`diamond_exit_snapped`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn aliased(
    a: &End,
    b: &End,
    units: Option<[i64; 4]>,
    flat: Option<u32>,
    secondary: bool,
    clip: &Rect,
    plot: Plot,
    targets: &mut Targets<'_>,
) {
    let len2 = {
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        dx * dx + dy * dy
    };
    let quick = if flat.is_none() {
        unchanging_color(a, b, secondary, len2)
    } else {
        None
    };
    // Most lines need no test of each fragment against the clip rectangle.
    let inside = within((a.x, a.y), (b.x, b.y), clip);
    // The commonest line (a wire frame's): one colour, every fragment
    // inside, the ends snapped already.
    if let (Some(color), Some(units), true) = (flat.or(quick), units, inside) {
        one_color_inside(a, b, units, color, plot, targets);
        return;
    }
    any_aliased(a, b, units, flat, quick, secondary, inside, clip, plot, targets);
}

/// [`aliased`] for any line: `quick` is its unchanging colour, `inside`
/// whether every fragment is inside `clip`.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn any_aliased(
    a: &End,
    b: &End,
    units: Option<[i64; 4]>,
    flat: Option<u32>,
    quick: Option<u32>,
    secondary: bool,
    inside: bool,
    clip: &Rect,
    plot: Plot,
    targets: &mut Targets<'_>,
) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let (za, dz) = (a.z, b.z - a.z);
    let (qa, dq) = (a.inv_w, b.inv_w - a.inv_w);
    // c·255/w at a, and its change to b, per channel (secondary in 4..7),
    // for a smooth line (the vectors read as arrays: indexing a `Vec4` is
    // a branch per channel).
    let mut ca = [0.0f32; 7];
    let mut cd = [0.0f32; 7];
    if flat.is_none() && quick.is_none() {
        let (color_a, color_b) = (a.color.to_array(), b.color.to_array());
        let (secondary_a, secondary_b) = (a.secondary.to_array(), b.secondary.to_array());
        for k in 0..4 {
            ca[k] = color_a[k] * 255.0 * a.inv_w;
            cd[k] = color_b[k] * 255.0 * b.inv_w - ca[k];
        }
        for k in 0..3 {
            ca[4 + k] = secondary_a[k] * 255.0 * a.inv_w;
            cd[4 + k] = secondary_b[k] * 255.0 * b.inv_w - ca[4 + k];
        }
    }
    // The colour at parameter t ∈ [0, 1].
    let smooth_color = |t: f32| {
        let q = qa + dq * t;
        let mut out = 0;
        for k in 0..4 {
            let mut v = (ca[k] + cd[k] * t) / q;
            if secondary && k < 3 {
                v += (ca[4 + k] + cd[4 + k] * t) / q;
            }
            out |= channel_byte(v) << (8 * k);
        }
        out
    };
    // One colour at both ends and one 1/w (a wire frame without lighting,
    // an orthographic view): every fragment computes the same bytes as at
    // t = 0 (a zero change times a finite t adds a zero), so once per line.
    // (`quick` finds it when both ends are the same, without the changes.)
    let constant = flat.or(quick).or_else(|| {
        let unchanging = qa > 0.0 && dq == 0.0 && len2.is_finite() && cd.iter().all(|&d| d == 0.0);
        unchanging.then(|| smooth_color(0.0))
    });
    // The clip test is a test of a flag for a line inside: one walk, so
    // that `emit` is inlined.
    let emit = |px: i64, py: i64| {
        if !inside && !clip.contains(px, py) {
            return;
        }
        let t = parameter(a, (dx, dy), len2, px, py);
        let z = za + dz * t;
        let color = || match constant {
            Some(c) => c,
            None => smooth_color(t),
        };
        plot.put(targets, px as usize, py as usize, z, color);
    };
    // A line within the rectangle needs no limit: its fragments are all
    // inside.
    let limit = (!inside).then(|| clip_limit((a.x, a.y), (b.x, b.y), clip, 1));
    diamond_exit_snapped((a.x, a.y), (b.x, b.y), units, limit, emit);
}

/// The fragment's parameter t along the segment from `a` (spec eq. 3.1),
/// `d` = b − a, `len2` = |d|².
#[inline(always)]
fn parameter(a: &End, (dx, dy): (f32, f32), len2: f32, px: i64, py: i64) -> f32 {
    parameter_from((a.x, a.y), (dx, dy), len2, px, py)
}

/// [`parameter`] from the start's position alone.
#[inline(always)]
fn parameter_from((ax, ay): (f32, f32), (dx, dy): (f32, f32), len2: f32, px: i64, py: i64) -> f32 {
    if len2 > 0.0 {
        (((px as f32 + 0.5 - ax) * dx + (py as f32 + 0.5 - ay) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// [`aliased`] for a line of one colour whose fragments are all inside the
/// clip rectangle, its ends snapped (`units`): the same walk, parameters
/// and depths, with no clip test, no colour to work out and no other walk
/// to fall back on (a loop whose state stays in registers).
#[inline(never)]
fn one_color_inside(a: &End, b: &End, units: [i64; 4], color: u32, plot: Plot, targets: &mut Targets<'_>) {
    let line = BandLine {
        units: units.map(|u| u as i32),
        a: [a.x, a.y, a.z],
        b: [b.x, b.y, b.z],
        color,
        plot,
        targets: DrawTargets::None,
    };
    line.walk(None, targets);
}

/// A width-1, unstippled segment of one colour whose fragments are all
/// inside the clip rectangle, its ends snapped (what [`one_color_inside`]
/// draws), kept to be walked later by each band of rows it touches
/// (`Scene::push_line`): the band's part of the walk, in drawing order with
/// the band's triangles, writes there exactly what the whole walk writes.
#[derive(Clone, Copy)]
pub struct BandLine {
    /// The ends as the walk snaps them (1/256 pixel; |u| < 2^29).
    units: [i32; 4],
    /// The ends' window x, y and depth (depth-buffer units).
    a: [f32; 3],
    b: [f32; 3],
    color: u32,
    plot: Plot,
    /// The colour buffer drawn (as the fragment state names it).
    pub targets: DrawTargets,
}

impl BandLine {
    /// The first and last rows that may hold a fragment (see
    /// [`Walk::from_units`]): a y-major walk's crossed rows and the first
    /// end's; for an x-major one, those of the snapped ends moved by −ε
    /// (a crossing lies between them).
    #[inline(always)]
    pub fn rows(&self) -> (i32, i32) {
        let [ax, ay, bx, by] = self.units;
        let (lo, hi) = (ay.min(by), ay.max(by));
        if (bx - ax).abs() >= (by - ay).abs() {
            return ((lo - 1) >> 8, hi >> 8);
        }
        let first_end = (ay - 1) >> 8;
        (((lo + 127) >> 8).min(first_end), ((hi - 129) >> 8).max(first_end))
    }

    /// The pixels along its longer axis, its share of a flush's work.
    #[inline(always)]
    pub fn pixels(&self) -> u64 {
        let [ax, ay, bx, by] = self.units.map(i64::from);
        ((bx - ax).abs().max((by - ay).abs()) >> 8) as u64 + 1
    }

    /// The fragments of rows `rows.0..rows.1` (the band of `targets`,
    /// whose slices start at row `targets.y0`). Inlined into the band
    /// loop, which then makes no targets for it in memory.
    #[inline(always)]
    pub fn shade(&self, rows: (usize, usize), targets: &mut Targets<'_>) {
        self.walk(Some(rows), targets);
    }

    /// The walk's fragments (of rows `rows.0..rows.1` only, if given), as
    /// [`one_color_inside`] writes them: the same walk, parameter, depth
    /// and [`Plot::put`].
    #[inline(always)]
    fn walk(&self, rows: Option<(usize, usize)>, targets: &mut Targets<'_>) {
        let (a, b) = (self.a, self.b);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let (za, dz) = (a[2], b[2] - a[2]);
        let units = self.units.map(i64::from);
        let [ax, ay, bx, by] = units;
        // A y-major walk steps row by row: its limit keeps it to these rows
        // (the same fragments there). An x-major one is filtered by row.
        let y_major = (bx - ax).abs() < (by - ay).abs();
        let limit = rows
            .filter(|_| y_major)
            .map(|(first, end)| (first as i64, end as i64 - 1));
        let mut walk = Walk::from_units(units, limit);
        while let Some((px, py)) = walk.next() {
            let (x, y) = (px as usize, py as usize);
            if rows.is_some_and(|(first, end)| y < first || y >= end) {
                continue;
            }
            let t = parameter_from((a[0], a[1]), (dx, dy), len2, px, py);
            let color = self.color;
            self.plot.put(targets, x, y, za + dz * t, || color);
        }
    }
}

/// The [`BandLine`] of a segment [`unclipped`] would draw with one colour,
/// all its fragments inside `clip` (the commonest line: a wire frame's);
/// `None` for any other, which `unclipped` draws at once.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn band_line(
    a: &End,
    b: &End,
    snap: [[i32; 2]; 2],
    flat: Option<u32>,
    secondary: bool,
    clip: &Rect,
    plot: Plot,
    targets: DrawTargets,
) -> Option<BandLine> {
    // As `unclipped` and `aliased` decide.
    if ![a.x, a.y, b.x, b.y].into_iter().all(in_incremental_range) || !within((a.x, a.y), (b.x, b.y), clip) {
        return None;
    }
    let color = match flat {
        Some(c) => c,
        None => {
            let len2 = {
                let (dx, dy) = (b.x - a.x, b.y - a.y);
                dx * dx + dy * dy
            };
            unchanging_color(a, b, secondary, len2)?
        }
    };
    let [[ax, ay], [bx, by]] = snap;
    Some(BandLine {
        units: [ax, ay, bx, by],
        a: [a.x, a.y, a.z],
        b: [b.x, b.y, b.z],
        color,
        plot,
        targets,
    })
}

/// The one colour of a smooth line whose ends have the same colours and
/// the same 1/w, if each c·255/w is finite: what [`aliased`] finds from
/// the ends' changes (all zero, since c·255/w is the same at both) and its
/// colour at t = 0, (c·255/w + 0) / (1/w + 0) per channel, which differs
/// from c·255/w / (1/w) at most in the sign of a zero (a byte 0 either
/// way). `None` sends the line the longer way.
#[inline(always)]
fn unchanging_color(a: &End, b: &End, secondary: bool, len2: f32) -> Option<u32> {
    let q = a.inv_w;
    if !(q > 0.0 && q == b.inv_w && a.color == b.color && a.secondary == b.secondary && len2.is_finite()) {
        return None;
    }
    // c·255/w per channel, as the longer way computes it; it requires the
    // secondary colour's changes to be zero too, used or not.
    let primary = a.color * 255.0 * q;
    let added = a.secondary * 255.0 * q;
    // (The fourth secondary channel's is not required finite.)
    let added_finite = added.is_finite_mask() | BVec4A::new(false, false, false, true);
    if !(primary.is_finite() && added_finite.all()) {
        return None;
    }
    let mut v = primary / q;
    if secondary {
        // The fourth channel adds nothing (+0 turns a −0 into a 0: the
        // byte is 0 either way).
        v += Vec4::select(BVec4A::new(true, true, true, false), added / q, Vec4::ZERO);
    }
    Some(channel_bytes(v))
}

/// [`channel_byte`] of each channel, packed (channel k in byte k), in
/// vector operations: `max` and `min` with the operands in this order give
/// the comparisons' results (NaN to 0), and at v + 2^23 (v ≤ 255) the low
/// byte of the float's bits is v rounded to nearest, ties to even.
#[inline(always)]
fn channel_bytes(v: Vec4) -> u32 {
    const TWO23: f32 = 8_388_608.0;
    let v = v.max(Vec4::ZERO).min(Vec4::splat(255.0)) + Vec4::splat(TWO23);
    let [r, g, b, a] = v.to_array().map(|c| c.to_bits() & 0xff);
    r | g << 8 | b << 16 | a << 24
}

/// Whether every fragment of the segment a→b is inside `clip`: each is
/// within a pixel of the segment (its open diamond meets it, after the ends
/// are snapped to 1/256 and moved by −(ε, ε²)), so ends two pixels inside
/// every edge keep them in. False for ends not finite.
#[inline(always)]
fn within(a: (f32, f32), b: (f32, f32), clip: &Rect) -> bool {
    // (Through i64, converted without the unsigned fix-up: the same value
    // for a rectangle of a buffer, at most MAX_DIMENSION wide.)
    let f = |v: usize| v as i64 as f32;
    let (x0, x1) = (f(clip.x0) + 2.0, f(clip.x1) - 2.0);
    let (y0, y1) = (f(clip.y0) + 2.0, f(clip.y1) - 2.0);
    let inside = |p: (f32, f32)| x0 <= p.0 && p.0 < x1 && y0 <= p.1 && p.1 < y1;
    inside(a) && inside(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Floats in [0, 1) from a linear congruential sequence started at
    /// `seed` (the tests' reproducible input).
    fn unit_floats(mut seed: u64) -> impl FnMut() -> f32 {
        move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 33) as f32 / (1u64 << 31) as f32
        }
    }

    /// A window vertex at (`x`, `y`) with depth 0, 1/w 1 and black colours.
    fn plain_vertex(x: f32, y: f32, tex: &crate::pipeline::varyings::TexCoords) -> WinVertex<'_> {
        WinVertex {
            x,
            y,
            z: 0.0,
            inv_w: 1.0,
            color: Default::default(),
            secondary: Default::default(),
            eye: Default::default(),
            fog: 0.0,
            tex,
        }
    }

    /// The snapped position the transform stage gives an unclipped
    /// vertex (`WindowPos::snap`).
    fn transform_snap(w: &WinVertex) -> [i32; 2] {
        use crate::pipeline::snap::snap_coordinate;
        [snap_coordinate(w.x) as i32, snap_coordinate(w.y) as i32]
    }

    /// A width-1 segment drawn by `draw`, by `general` and (in the common
    /// state) by `unclipped` from the ends' snapped positions, into `w`×`h`
    /// planes that start with the same colour and depths: the three
    /// pictures.
    #[allow(clippy::too_many_arguments)]
    fn drawn_three_ways(
        a: &WinVertex,
        b: &WinVertex,
        flat: Option<u32>,
        secondary: bool,
        clip: &Rect,
        frag: &FragmentSetup,
        span_fn: SpanFn,
        (w, h): (usize, usize),
    ) -> [(Vec<u32>, Vec<f32>); 3] {
        [0, 1, 2].map(|way| {
            let mut color = vec![0x1234_5678u32; w * h];
            let mut depth: Vec<f32> = (0..w * h).map(|i| (i * 7919 % 16_777_216) as f32).collect();
            let mut t = Targets {
                width: w,
                y0: 0,
                color: &mut color,
                color2: None,
                depth: &mut depth,
                stencil: &mut [],
            };
            match (way, Plot::new(frag)) {
                (1, _) => general(a, b, 1, flat, secondary, clip, frag, span_fn, &mut t, None),
                (2, Some(plot)) => {
                    let snap = [transform_snap(a), transform_snap(b)];
                    unclipped(&End::of(a), &End::of(b), snap, flat, secondary, clip, plot, &mut t);
                }
                _ => draw(a, b, 1, flat, secondary, clip, frag, || span_fn, &mut t, None),
            }
            (color, depth)
        })
    }

    fn pixels(a: (f32, f32), b: (f32, f32)) -> Vec<(i64, i64)> {
        let mut v = Vec::new();
        diamond_exit(a, b, None, |x, y| v.push((x, y)));
        v.sort();
        v
    }

    #[test]
    fn the_rounding_helpers_give_what_the_library_gives() {
        let mut seed = 99u64;
        let mut values = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            2.5,
            -2.5,
            0.49999999999999994,
            -0.49999999999999994,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            4503599627370495.5,
            -4503599627370495.5,
            4503599627370496.0,
            9.3e18,
            -9.3e18,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for _ in 0..20000 {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let scale = [1.0, 256.0, 1e6, 1e15, 1e20][(seed >> 60) as usize % 5];
            let v = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * scale;
            values.extend([v, (v * 2.0).round() / 2.0, v.round()]);
        }
        for v in values {
            assert_eq!(floor_f64(v).to_bits(), v.floor().to_bits(), "floor {v:e}");
            assert_eq!(floor_i64(v), v.floor() as i64, "floor as i64 {v:e}");
            assert_eq!(
                round_ties_even_f64(v).to_bits(),
                v.round_ties_even().to_bits(),
                "round {v:e}"
            );
            let c = v as f32;
            let clamped = if c > 0.0 { c.min(255.0) } else { 0.0 };
            assert_eq!(channel_byte(c), clamped.round_ties_even() as u32, "byte {c:e}");
            assert_eq!(channel_byte(c / 1e3), channel_byte_std(c / 1e3), "byte {c:e}");
        }
    }

    fn channel_byte_std(v: f32) -> u32 {
        let v = if v > 0.0 { v } else { 0.0 };
        let v = if v < 255.0 { v } else { 255.0 };
        v.round_ties_even() as u32
    }

    #[test]
    fn the_f64_shortcut_decides_as_the_exact_test() {
        // Pixel-aligned, half-pixel, diagonal, 1/256-snapped and arbitrary
        // segments: the same fragments with and without the shortcut.
        let mut next = unit_floats(12345);
        let mut cases = Vec::new();
        for i in 0..4000 {
            let q = match i % 4 {
                0 => 1.0,
                1 => 2.0,
                2 => 256.0,
                _ => 1e6,
            };
            let mut v = || (next() * 40.0 * q).round() / q;
            cases.push(((v(), v()), (v(), v())));
        }
        for (a, b) in cases {
            let mut fast = Vec::new();
            let mut exact = Vec::new();
            walk(a, b, None, true, |x, y| fast.push((x, y)));
            walk(a, b, None, false, |x, y| exact.push((x, y)));
            assert_eq!(fast, exact, "{a:?} -> {b:?}");
        }
    }

    /// A segment's ends and the limit of its major coordinate.
    type Case = ((f32, f32), (f32, f32), Option<(i64, i64)>);

    /// Random segments of the kinds a wire frame and the corpus draw, and
    /// of the ties the perturbation breaks: ends snapped to 1/256 pixel, on
    /// pixel centres, on diamond corners and pixel corners; horizontal,
    /// vertical, exact diagonals, zero length; short and window-crossing;
    /// some far outside (up to 2^20 pixels, with a limit, as the rasterizer
    /// passes one).
    fn random_segments(count: usize) -> Vec<Case> {
        let mut seed = 2024u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 33) as u32
        };
        // A coordinate of the given kind from two random numbers.
        let coordinate = |kind: u32, v: u32, half: u32, range: f64, offset: f64| {
            let v = ((f64::from(v) / (1u64 << 31) as f64 * range + offset) * 256.0).round() / 256.0;
            match kind {
                0 => v,
                1 => v.floor() + 0.5,
                2 => v.floor(),
                _ => v.floor() + [0.0, 0.5][half as usize % 2],
            }
        };
        let short = |n: u32| f64::from(n % 2049) / 256.0 - 4.0;
        // Ties of long lines: the crossing exactly on a row boundary with a
        // perturbation of a fine unit or more either way, and with none
        // (d_n·ε = d_m·ε²: 256 pixels across, 1/256 up).
        let mut out = vec![
            ((0.5, 0.0), (1024.5, 512.0), None),
            ((0.5, 512.0), (1024.5, 0.0), None),
            ((0.0, 0.5), (512.0, 1024.5), Some((0, 40))),
            ((512.0, 0.5), (0.0, 1024.5), Some((0, 40))),
            ((3.5, 7.0), (259.5, 7.0 + 1.0 / 256.0), None),
            ((259.5, 7.0 + 1.0 / 256.0), (3.5, 7.0), None),
            ((3.5, 7.0), (259.5, 7.0 - 1.0 / 256.0), None),
        ];
        for i in out.len()..count {
            let (range, offset) = match i % 10 {
                8 => (2_000_000.0, -1_000_000.0),
                9 => (20_000.0, -10_000.0),
                _ => (96.0, -16.0),
            };
            let kind = next() % 4;
            let a = (
                coordinate(kind, next(), next(), range, offset),
                coordinate(kind, next(), next(), range, offset),
            );
            let b = match next() % 8 {
                0 => (a.0 + short(next()), a.1), // horizontal
                1 => (a.0, a.1 + short(next())), // vertical
                2 => {
                    // An exact diagonal, either way.
                    let t = short(next());
                    (a.0 + t, a.1 + if next() % 2 == 0 { t } else { -t })
                }
                3 => a,
                4 | 5 => (a.0 + short(next()), a.1 + short(next())),
                _ => {
                    let kind = if next() % 2 == 0 { kind } else { next() % 4 };
                    (
                        coordinate(kind, next(), next(), range, offset),
                        coordinate(kind, next(), next(), range, offset),
                    )
                }
            };
            let limit = match next() % 3 {
                0 if range < 1000.0 => None,
                1 => {
                    let lo = i64::from(next() % 80) - 10;
                    Some((lo, lo + i64::from(next() % 60)))
                }
                _ => Some((-1, 65)),
            };
            out.push(((a.0 as f32, a.1 as f32), (b.0 as f32, b.1 as f32), limit));
        }
        out
    }

    #[test]
    fn the_incremental_walk_gives_the_exact_tests_pixels() {
        let (mut segments, mut fragments) = (0, 0);
        for (a, b, limit) in random_segments(24_000) {
            let mut new = Vec::new();
            let mut exact = Vec::new();
            let mut fast = Vec::new();
            assert!(incremental(a, b, limit, &mut |x, y| new.push((x, y))));
            // The limit's axis is the incremental walk's.
            let w = Walk::new(a, b, limit).map(|w| w.x_major);
            assert_eq!(w, Some(walks_x_major(a, b)), "{a:?} -> {b:?}");
            walk(a, b, limit, false, |x, y| exact.push((x, y)));
            walk(a, b, limit, true, |x, y| fast.push((x, y)));
            assert_eq!(new, exact, "{a:?} -> {b:?} within {limit:?}");
            assert_eq!(new, fast, "{a:?} -> {b:?} within {limit:?}");
            segments += usize::from(!new.is_empty());
            fragments += new.len();
        }
        // Most segments draw something, and the long ones many fragments.
        assert!(
            segments > 11_000 && fragments > 200_000,
            "{segments} segments, {fragments} fragments"
        );
    }

    #[test]
    fn the_crossing_row_is_the_exact_floor() {
        // floor((F·M + P) / (F·span)), none on a row boundary, for
        // remainders near 0 and near the span and perturbations of either
        // size; and below one fine unit only a zero remainder can move.
        let mut seed = 31u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 24) as i64
        };
        for _ in 0..20_000 {
            let dm = 1 + next() % (1 << 30);
            let span = 256 * dm;
            let r = match next() % 4 {
                0 => next() % 8,
                1 => span - 1 - next() % 8,
                _ => next() % span,
            };
            let dn = next() % (2 * dm + 1) - dm;
            let p = match next() % 3 {
                0 => i128::from(dn) * EPS - i128::from(dm),
                1 => i128::from(dn) - i128::from(dm) * EPS,
                _ => i128::from(next() % 5 - 2),
            };
            let q = next() % 1000 - 500;
            let v = FINE * (i128::from(q) * i128::from(span) + i128::from(r)) + p;
            let d = FINE * i128::from(span);
            let exact = (v.rem_euclid(d) != 0).then(|| v.div_euclid(d) as i64);
            assert_eq!(crossing_row(q, r, p, span), exact, "q {q} r {r} p {p} span {span}");
            if p.abs() < FINE && r != 0 {
                assert_eq!(exact, Some(q));
            }
        }
    }

    #[test]
    fn ends_beyond_the_incremental_range_take_the_diamond_walk() {
        assert!(!incremental((3e6, 0.5), (3e6 + 10.0, 2.5), None, &mut |_, _| {}));
        assert!(!incremental((f32::NAN, 0.5), (4.0, 2.5), None, &mut |_, _| {}));
        assert!(!incremental((f32::INFINITY, 0.5), (4.0, 2.5), None, &mut |_, _| {}));
        let mut p = Vec::new();
        diamond_exit((-3e6, 0.5), (3e6, 0.5), Some((0, 3)), |x, y| p.push((x, y)));
        assert_eq!(p, vec![(0, 0), (1, 0), (2, 0), (3, 0)]);
    }

    #[test]
    fn aliased_lines_write_what_the_span_path_writes() {
        use crate::pipeline::fragment::{DepthTest, SpanInterpolation, select_span_fn};
        use crate::pipeline::varyings::TexCoords;
        use glam::Vec4;
        let mut next = unit_floats(777);
        let tex = TexCoords::default();
        let (w, h) = (40usize, 30usize);
        let mut drawn = 0;
        let clip = Rect {
            x0: 2,
            y0: 3,
            x1: w - 4,
            y1: h - 2,
        };
        for case in 0..600 {
            let depth = match case % 3 {
                0 => None,
                1 => Some(DepthTest {
                    func: GL_LESS,
                    write: true,
                    range: [0, DEPTH_MAX],
                }),
                _ => Some(DepthTest {
                    func: GL_LEQUAL,
                    write: case % 2 == 0,
                    range: [0, DEPTH_MAX],
                }),
            };
            let frag = FragmentSetup {
                depth,
                color_mask: if case % 5 == 0 { 0x00ff_00ff } else { !0 },
                ..FragmentSetup::plain()
            };
            let mut vertex = || WinVertex {
                x: next() * 50.0 - 5.0,
                y: next() * 40.0 - 5.0,
                z: next() * 16_777_215.0,
                inv_w: 0.2 + next(),
                color: Vec4::new(next(), next(), next(), next()),
                secondary: Vec4::new(next(), next(), next(), 0.0),
                eye: Default::default(),
                fog: 0.0,
                tex: &tex,
            };
            let (a, mut b) = (vertex(), vertex());
            if case % 6 == 1 {
                // One colour and one 1/w along the line (a wire frame).
                (b.color, b.secondary, b.inv_w) = (a.color, a.secondary, a.inv_w);
            }
            let flat = (case % 4 == 0).then_some(0x8040_20ff);
            let secondary = case % 7 == 0;
            let shading = if flat.is_some() {
                SpanInterpolation::Flat
            } else {
                SpanInterpolation::Linear
            };
            let span_fn = select_span_fn(&frag, shading, secondary);
            let out = drawn_three_ways(&a, &b, flat, secondary, &clip, &frag, span_fn, (w, h));
            assert!(out[0] == out[1] && out[0] == out[2], "case {case}");
            drawn += usize::from(out[0].0.iter().any(|&c| c != 0x1234_5678));
        }
        // Many segments reach the clip rectangle and pass the depth test.
        assert!(drawn > 250, "{drawn} of 600 segments drew");
    }

    #[test]
    fn segments_within_the_clip_have_every_fragment_inside_it() {
        // `within`'s two pixels of margin against the walk itself: random
        // segments near the clip rectangle's edges, ends snapped, on
        // centres and on diamond corners.
        let clip = Rect {
            x0: 3,
            y0: 5,
            x1: 37,
            y1: 29,
        };
        let (mut inside, mut near) = (0, 0);
        for (a, b, _) in random_segments(30_000) {
            // Into a 50×40 window around the rectangle.
            let fold = |v: f32, n: f32| v.rem_euclid(n) - 5.0;
            let (a, b) = ((fold(a.0, 50.0), fold(a.1, 40.0)), (fold(b.0, 50.0), fold(b.1, 40.0)));
            if !within(a, b, &clip) {
                continue;
            }
            inside += 1;
            diamond_exit(a, b, None, |x, y| {
                assert!(clip.contains(x, y), "{a:?} -> {b:?}: ({x}, {y})");
                // A pixel from the edge: as close as the margin lets one.
                let edge = x == 4 || y == 6 || x == 34 || y == 26;
                near += usize::from(edge);
            });
        }
        // Many segments take the unclipped writes, some a pixel from an edge.
        assert!(inside > 5_000 && near > 100, "{inside} within, {near} on an edge");
        assert!(!within((f32::NAN, 10.0), (10.0, 10.0), &clip));
        assert!(!within((10.0, 10.0), (10.0, f32::INFINITY), &clip));
        assert!(!within((4.9, 10.0), (10.0, 10.0), &clip));
        assert!(within((5.0, 7.0), (34.9, 26.9), &clip));
    }

    #[test]
    fn unclipped_segments_walk_from_the_transform_stages_snap() {
        // The incremental walk's random segments (ends on the 1/256 grid,
        // centres and corners, short and window-crossing, far out) and
        // ends at and beyond its range, where the snapped positions are
        // not used: `unclipped` from the snapped ends writes what `draw`
        // writes, depth test on.
        use crate::pipeline::fragment::{DepthTest, SpanInterpolation, select_span_fn};
        use crate::pipeline::varyings::TexCoords;
        let tex = TexCoords::default();
        let (w, h) = (70usize, 60usize);
        let clip = Rect {
            x0: 0,
            y0: 0,
            x1: w,
            y1: h,
        };
        let frag = FragmentSetup {
            depth: Some(DepthTest {
                func: GL_LESS,
                write: true,
                range: [0, DEPTH_MAX],
            }),
            ..FragmentSetup::plain()
        };
        let plot = Plot::new(&frag).expect("the common state");
        let span_fn = select_span_fn(&frag, SpanInterpolation::Linear, false);
        let edge = (1u32 << 21) as f32;
        let mut segments: Vec<_> = random_segments(6000).into_iter().map(|(a, b, _)| (a, b)).collect();
        segments.extend([
            ((-3e6, 30.5), (3e6, 31.5)),
            ((20.25, -3e6), (21.75, 3e6)),
            ((edge, 10.0), (-5.0, 20.0)),
            ((-5.0, 20.0), (edge - 0.5, 10.0)),
            ((30.0, 40.0), (30.0, -edge)),
        ]);
        let (mut drawn, mut beyond) = (0, 0);
        for (i, (a, b)) in segments.into_iter().enumerate() {
            let vertex = |(x, y): (f32, f32), z: f32| WinVertex {
                x,
                y,
                z,
                inv_w: 1.0,
                color: Vec4::new(0.9, 0.9, 0.9, 1.0),
                secondary: Vec4::ZERO,
                eye: Default::default(),
                fog: 0.0,
                tex: &tex,
            };
            let (va, vb) = (vertex(a, (i * 7919 % 16_000_000) as f32), vertex(b, 1000.0));
            beyond += usize::from(![a.0, a.1, b.0, b.1].into_iter().all(in_incremental_range));
            let [by_draw, by_snap] = [false, true].map(|quick| {
                let mut color = vec![0u32; w * h];
                let mut depth: Vec<f32> = (0..w * h).map(|k| (k * 104_729 % 16_777_216) as f32).collect();
                let mut t = Targets {
                    width: w,
                    y0: 0,
                    color: &mut color,
                    color2: None,
                    depth: &mut depth,
                    stencil: &mut [],
                };
                if quick {
                    let snap = [transform_snap(&va), transform_snap(&vb)];
                    unclipped(&End::of(&va), &End::of(&vb), snap, None, false, &clip, plot, &mut t);
                } else {
                    draw(&va, &vb, 1, None, false, &clip, &frag, || span_fn, &mut t, None);
                }
                (color, depth)
            });
            assert!(by_draw == by_snap, "{a:?} -> {b:?}");
            drawn += usize::from(by_draw.0.iter().any(|&c| c != 0));
        }
        assert!(drawn > 2000 && beyond >= 4, "{drawn} drew, {beyond} beyond the range");
    }

    #[test]
    fn wire_frame_lines_write_what_the_span_path_writes() {
        // One colour and one 1/w along each line (the unchanging colour),
        // inside the clip rectangle or crossing it, against the span path:
        // with and without the secondary colour, signed zeros, colours
        // whose c·255/w is not finite, 1/w not positive, and now and then
        // ends that differ in one channel.
        use crate::pipeline::fragment::{DepthTest, SpanInterpolation, select_span_fn};
        use crate::pipeline::varyings::TexCoords;
        use glam::Vec4;
        let mut next = unit_floats(4242);
        let tex = TexCoords::default();
        let (w, h) = (48usize, 36usize);
        let clip = Rect {
            x0: 1,
            y0: 2,
            x1: w - 3,
            y1: h - 1,
        };
        let (mut drawn, mut unclipped) = (0, 0);
        for case in 0..1500 {
            let frag = FragmentSetup {
                depth: (case % 4 != 0).then_some(DepthTest {
                    func: if case % 3 == 0 { GL_LEQUAL } else { GL_LESS },
                    write: case % 5 != 1,
                    range: [0, DEPTH_MAX],
                }),
                color_mask: if case % 9 == 0 { 0xff00_ffff } else { !0 },
                ..FragmentSetup::plain()
            };
            let mut channel = |k: usize| match (case / 7 + k) % 11 {
                0 => 0.0,
                1 => -0.0,
                2 => 1.0,
                3 => 1e38,
                4 => -3.0,
                _ => next() * 1.2 - 0.1,
            };
            let color = Vec4::new(channel(0), channel(1), channel(2), channel(3));
            let added = Vec4::new(channel(4), channel(5), channel(6), channel(7));
            let inv_w = match case % 13 {
                0 => 0.0,
                1 => -1.0,
                2 => 1e-30,
                _ => 0.25 + next() * 2.0,
            };
            let range = if case % 2 == 0 { 40.0 } else { 56.0 };
            let mut vertex = || WinVertex {
                x: next() * range - (range - 44.0) / 2.0,
                y: next() * range * 0.75 - (range * 0.75 - 32.0) / 2.0,
                z: next() * 16_777_215.0,
                inv_w,
                color,
                secondary: added,
                eye: Default::default(),
                fog: 0.0,
                tex: &tex,
            };
            let (a, mut b) = (vertex(), vertex());
            match case % 17 {
                0 => b.color.y = -b.color.y,
                1 => b.secondary.z += 0.25,
                2 => b.secondary.w = 0.5,
                3 => b.inv_w *= 1.5,
                _ => {}
            }
            let secondary = case % 3 == 1;
            let span_fn = select_span_fn(&frag, SpanInterpolation::Linear, secondary);
            let out = drawn_three_ways(&a, &b, None, secondary, &clip, &frag, span_fn, (w, h));
            assert!(out[0] == out[1] && out[0] == out[2], "case {case}");
            drawn += usize::from(out[0].0.iter().any(|&c| c != 0x1234_5678));
            unclipped += usize::from(within((a.x, a.y), (b.x, b.y), &clip));
        }
        assert!(drawn > 700 && unclipped > 400, "{drawn} drew, {unclipped} unclipped");
    }

    #[test]
    fn nearly_diagonal_lines_keep_their_fragments_in_narrow_clips() {
        // Ends off the 1/256 grid whose |dx| and |dy| nearly agree, so that
        // snapping can change the major axis, crossing clip rectangles
        // taller than wide and wider than tall: the drawn fragments are the
        // walk's without a limit, clipped afterwards.
        use crate::pipeline::fragment::{SpanInterpolation, select_span_fn};
        use crate::pipeline::varyings::TexCoords;
        let mut next = unit_floats(99);
        let tex = TexCoords::default();
        let n = 64usize;
        let clips = [
            Rect {
                x0: 3,
                y0: 2,
                x1: 13,
                y1: 58,
            },
            Rect {
                x0: 2,
                y0: 3,
                x1: 58,
                y1: 13,
            },
        ];
        let frag = FragmentSetup::plain();
        let span_fn = select_span_fn(&frag, SpanInterpolation::Flat, false);
        let (mut flipped, mut drawn) = (0, 0);
        for case in 0..4000 {
            let clip = &clips[case % 2];
            let vertex = |x: f32, y: f32| plain_vertex(x, y, &tex);
            let a = (next() * 84.0 - 10.0, next() * 84.0 - 10.0);
            let t = 4.0 + next() * 56.0;
            let (sx, sy) = (
                if next() < 0.5 { 1.0 } else { -1.0 },
                if next() < 0.5 { 1.0 } else { -1.0 },
            );
            let b = (
                a.0 + sx * (t + (next() - 0.5) / 128.0),
                a.1 + sy * (t + (next() - 0.5) / 128.0),
            );
            let (va, vb) = (vertex(a.0, a.1), vertex(b.0, b.1));
            let mut expected = vec![0u32; n * n];
            diamond_exit(a, b, None, |x, y| {
                if clip.contains(x, y) {
                    expected[y as usize * n + x as usize] = 0xff;
                }
            });
            for fast in [true, false] {
                let mut color = vec![0u32; n * n];
                let mut t = Targets {
                    width: n,
                    y0: 0,
                    color: &mut color,
                    color2: None,
                    depth: &mut [],
                    stencil: &mut [],
                };
                if fast {
                    draw(&va, &vb, 1, Some(0xff), false, clip, &frag, || span_fn, &mut t, None);
                } else {
                    general(&va, &vb, 1, Some(0xff), false, clip, &frag, span_fn, &mut t, None);
                }
                assert!(color == expected, "{a:?} -> {b:?} in {clip:?}, fast: {fast}");
            }
            let snapped = |v: f32| (v * 256.0).round_ties_even();
            let unsnapped_x = (b.0 - a.0).abs() >= (b.1 - a.1).abs();
            let snapped_x = (snapped(b.0) - snapped(a.0)).abs() >= (snapped(b.1) - snapped(a.1)).abs();
            let any = expected.iter().any(|&c| c != 0);
            flipped += usize::from(unsnapped_x != snapped_x && any);
            drawn += usize::from(any);
        }
        // Many lines reach the clip rectangle, a hundred after a flip of axis.
        assert!(drawn > 800 && flipped > 100, "{drawn} drew, {flipped} flipped");
    }

    #[test]
    fn stipple_counts_from_the_first_vertex_whatever_the_walks_axis() {
        // Nearly diagonal lines, some whose axis snapping flips, drawn from
        // either end with the pattern 0x00ff: the fragments drawn are the
        // first 8 of each 16 counted from a (ordered by distance from a).
        use crate::pipeline::fragment::{SpanInterpolation, select_span_fn};
        use crate::pipeline::varyings::TexCoords;
        let mut next = unit_floats(5);
        let tex = TexCoords::default();
        let n = 64usize;
        let clip = Rect {
            x0: 0,
            y0: 0,
            x1: n,
            y1: n,
        };
        let frag = FragmentSetup::plain();
        let span_fn = select_span_fn(&frag, SpanInterpolation::Flat, false);
        let u = 1.0 / 256.0;
        let mut ends = vec![
            // |dx| above |dy| unsnapped, below it snapped; and the reverse.
            (
                (1.0 + 10.0 / 16.0 * u, 50.0 + 9.0 / 16.0 * u),
                (47.0 + 13.0 / 16.0 * u, 4.0 + 7.0 / 16.0 * u),
            ),
            (
                (1.0 + 7.0 / 16.0 * u, 50.0 + 13.0 / 16.0 * u),
                (47.0 + 9.0 / 16.0 * u, 4.0 + 10.0 / 16.0 * u),
            ),
            (
                (1.0 + 10.0 / 16.0 * u, 4.0 + 7.0 / 16.0 * u),
                (47.0 + 13.0 / 16.0 * u, 50.0 + 9.0 / 16.0 * u),
            ),
        ];
        for _ in 0..400 {
            let a = (4.0 + next() * 20.0, 4.0 + next() * 56.0);
            let t = 4.0 + next() * 34.0;
            let sy = if next() < 0.5 { 1.0 } else { -1.0 };
            let b = (
                a.0 + t + (next() - 0.5) / 128.0,
                a.1 + sy * (t + (next() - 0.5) / 128.0),
            );
            ends.push((a, b));
        }
        let mut flipped = 0;
        for (a, b) in ends.iter().flat_map(|&(a, b)| [(a, b), (b, a)]) {
            // (Within the buffer.)
            if ![a.0, a.1, b.0, b.1].iter().all(|v| (1.0..n as f32 - 1.0).contains(v)) {
                continue;
            }
            let vertex = |x: f32, y: f32| plain_vertex(x, y, &tex);
            let mut fragments = Vec::new();
            diamond_exit(a, b, None, |x, y| fragments.push((x, y)));
            let distance = |&(x, y): &(i64, i64)| (x as f32 + 0.5 - a.0).powi(2) + (y as f32 + 0.5 - a.1).powi(2);
            fragments.sort_by(|p, q| distance(p).total_cmp(&distance(q)));
            let mut expected = vec![0u32; n * n];
            for (i, &(x, y)) in fragments.iter().enumerate() {
                if i % 16 < 8 {
                    expected[y as usize * n + x as usize] = 0xff;
                }
            }
            let mut color = vec![0u32; n * n];
            let mut counter = 0;
            let mut t = Targets {
                width: n,
                y0: 0,
                color: &mut color,
                color2: None,
                depth: &mut [],
                stencil: &mut [],
            };
            let stipple = Stipple {
                pattern: 0x00ff,
                factor: 1,
                counter: &mut counter,
            };
            let (va, vb) = (vertex(a.0, a.1), vertex(b.0, b.1));
            draw(
                &va,
                &vb,
                1,
                Some(0xff),
                false,
                &clip,
                &frag,
                || span_fn,
                &mut t,
                Some(stipple),
            );
            assert!(color == expected, "{a:?} -> {b:?}");
            assert_eq!(counter as usize, fragments.len());
            let unsnapped_x = (b.0 - a.0).abs() >= (b.1 - a.1).abs();
            flipped += usize::from(unsnapped_x != walks_x_major(a, b));
        }
        assert!(flipped > 10, "{flipped} flipped");
    }

    #[test]
    fn horizontal_line_is_half_open() {
        // From the centre of pixel 1 to the centre of pixel 4: 1, 2, 3.
        assert_eq!(pixels((1.5, 0.5), (4.5, 0.5)), vec![(1, 0), (2, 0), (3, 0)]);
        // Reversed: 4, 3, 2.
        assert_eq!(pixels((4.5, 0.5), (1.5, 0.5)), vec![(2, 0), (3, 0), (4, 0)]);
    }

    #[test]
    fn strip_joints_are_hit_once() {
        let mut all = pixels((0.5, 0.5), (5.3, 2.2));
        all.extend(pixels((5.3, 2.2), (9.7, 0.9)));
        let n = all.len();
        all.sort();
        all.dedup();
        assert_eq!(all.len(), n);
    }

    #[test]
    fn diagonal_has_one_pixel_per_column() {
        let p = pixels((0.0, 0.0), (8.0, 8.0));
        assert_eq!(p.len(), 8);
        for (i, (x, y)) in p.iter().enumerate() {
            assert_eq!((*x, *y), (i as i64, i as i64));
        }
    }

    #[test]
    fn segment_inside_one_diamond_draws_nothing() {
        assert!(pixels((2.4, 2.5), (2.6, 2.5)).is_empty());
    }
}
