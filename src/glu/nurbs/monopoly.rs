//! SGI's triangulation of one trimmed region (its `sampleMonoPoly`): the
//! region, a polygon monotone in v, gets a grid over its bounding box; the
//! grid points inside it are quad strips ("rectangle blocks"), and the band
//! between them and the polygon is cut into fans walking down the left and
//! right chains, then the top and bottom corners, exactly as SGI's
//! `sampleConnectedComp` does, in its order. Everything is computed in
//! single precision with SGI's comparisons, so the same vertices come out.
//!
//! Indices follow SGI's conventions (signed, "end + 1" meaning none), but
//! every access is bounds-checked: a degenerate polygon gives wrong
//! triangles, never a panic.

/// A point of the parameter plane.
pub type Uv = [f32; 2];

/// SGI's tolerance for a horizontal edge.
const ZERO: f64 = 0.00001;

/// Twice the signed area of the triangle `a`, `b`, `c` (SGI's `area`).
fn area(a: Uv, b: Uv, c: Uv) -> f32 {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    bx * cy - cx * by
}

/// SGI's `compV2InY`: by v, then by u.
fn cmp_y(a: Uv, b: Uv) -> i32 {
    if a[1] < b[1] || (a[1] == b[1] && a[0] < b[0]) {
        -1
    } else if a == b {
        0
    } else {
        1
    }
}

/// SGI's `compV2InX`: by u, then by v.
fn cmp_x(a: Uv, b: Uv) -> i32 {
    if a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]) {
        -1
    } else if a == b {
        0
    } else {
        1
    }
}

/// The vertex `i` of a chain (the origin when out of range).
fn at(chain: &[Uv], i: isize) -> Uv {
    usize::try_from(i)
        .ok()
        .and_then(|i| chain.get(i))
        .copied()
        .unwrap_or_default()
}

fn last(chain: &[Uv]) -> isize {
    chain.len() as isize - 1
}

/// The fans of a region in the order they are made (SGI's `primStream`).
#[derive(Default, Debug)]
pub struct Fans {
    pub fans: Vec<Vec<Uv>>,
    open: Vec<Uv>,
}

impl Fans {
    fn begin(&mut self) {
        self.open.clear();
    }
    fn insert(&mut self, p: Uv) {
        self.open.push(p);
    }
    fn end(&mut self) {
        if !self.open.is_empty() {
            self.fans.push(std::mem::take(&mut self.open));
        }
    }
    fn triangle(&mut self, a: Uv, b: Uv, c: Uv) {
        self.fans.push(vec![a, b, c]);
    }
}

/// A uniform grid over a region's bounding box (SGI's `gridWrap`).
#[derive(Debug)]
pub struct Grid {
    pub u: Vec<f32>,
    pub v: Vec<f32>,
}

impl Grid {
    pub fn new(nu: usize, nv: usize, u: [f32; 2], v: [f32; 2]) -> Grid {
        let line = |n: usize, [lo, hi]: [f32; 2]| {
            let d = (hi - lo) / (n as f32 - 1.0);
            let mut x = lo;
            let mut out = vec![lo];
            for _ in 1..n {
                x += d;
                out.push(x);
            }
            if let Some(end) = out.last_mut() {
                *end = hi;
            }
            out
        };
        Grid {
            u: line(nu, u),
            v: line(nv, v),
        }
    }
    fn u(&self, i: isize) -> f32 {
        usize::try_from(i)
            .ok()
            .and_then(|i| self.u.get(i))
            .copied()
            .unwrap_or_default()
    }
    fn v(&self, i: isize) -> f32 {
        usize::try_from(i)
            .ok()
            .and_then(|i| self.v.get(i))
            .copied()
            .unwrap_or_default()
    }
    fn u_range(&self) -> [f32; 2] {
        [self.u[0], self.u[self.u.len() - 1]]
    }
    fn v_range(&self) -> [f32; 2] {
        [self.v[0], self.v[self.v.len() - 1]]
    }

    /// SGI's `outputFanWithPoint`: `vert` fanned to the grid points
    /// `left..=right` of line `line`, turning counter-clockwise.
    fn fan_with_point(&self, line: isize, left: isize, right: isize, vert: Uv, out: &mut Fans) {
        if left >= right {
            return;
        }
        out.begin();
        out.insert(vert);
        let gv = self.v(line);
        if vert[1] > gv {
            for i in left..=right {
                out.insert([self.u(i), gv]);
            }
        } else {
            for i in (left..=right).rev() {
                out.insert([self.u(i), gv]);
            }
        }
        out.end();
    }
}

/// The grid points a region's left or right chain reaches on each grid
/// line from the top one down (SGI's `gridBoundaryChain`): the first grid
/// point inside on each line, and the innermost one the chain reaches
/// between that line and the one above.
struct GridChain<'a> {
    grid: &'a Grid,
    first_line: isize,
    lines: Vec<isize>,
    inner: Vec<isize>,
}

impl GridChain<'_> {
    fn n(&self) -> isize {
        self.lines.len() as isize
    }
    fn line(&self, i: isize) -> isize {
        usize::try_from(i)
            .ok()
            .and_then(|i| self.lines.get(i))
            .copied()
            .unwrap_or(0)
    }
    fn inner(&self, i: isize) -> isize {
        usize::try_from(i)
            .ok()
            .and_then(|i| self.inner.get(i))
            .copied()
            .unwrap_or(0)
    }
    fn vline(&self, i: isize) -> isize {
        self.first_line - i
    }
    fn v(&self, i: isize) -> f32 {
        self.grid.v(self.vline(i))
    }
    fn u(&self, i: isize) -> f32 {
        self.grid.u(self.line(i))
    }
    fn vertex(&self, i: isize) -> Uv {
        [self.u(i), self.v(i)]
    }
    /// The last grid line index in `i1..i2` not below `v` (binary search).
    fn look_for(&self, v: f32, mut i1: isize, mut i2: isize) -> isize {
        while i1 < i2 - 1 {
            let mid = (i1 + i2) / 2;
            if v > self.v(mid) {
                i2 = mid;
            } else {
                i1 = mid;
            }
        }
        i1
    }

    /// The fan where the left boundary steps between lines `i - 1` and `i`.
    fn left_end_fan(&self, i: isize, out: &mut Fans) {
        let (lo, hi) = (self.line(i), self.line(i - 1));
        if lo < hi {
            out.begin();
            out.insert(self.vertex(i - 1));
            for j in lo..=hi {
                out.insert([self.grid.u(j), self.v(i)]);
            }
            out.end();
        } else if lo > hi {
            out.begin();
            out.insert(self.vertex(i));
            for j in (hi..=lo).rev() {
                out.insert([self.grid.u(j), self.v(i - 1)]);
            }
            out.end();
        }
    }

    /// The fan where the right boundary steps between lines `i - 1` and `i`.
    fn right_end_fan(&self, i: isize, out: &mut Fans) {
        let (now, above) = (self.line(i), self.line(i - 1));
        if now > above {
            out.begin();
            out.insert(self.vertex(i - 1));
            for j in above..=now {
                out.insert([self.grid.u(j), self.v(i)]);
            }
            out.end();
        } else if now < above {
            out.begin();
            out.insert(self.vertex(i));
            for j in (now..=above).rev() {
                out.insert([self.grid.u(j), self.v(i - 1)]);
            }
            out.end();
        }
    }
}

/// A block of whole grid cells: from grid line `top` down to `bottom`,
/// the cells between the left and right inner indices of each band
/// (SGI's `rectBlock`).
#[derive(Debug, Clone)]
pub struct Block {
    pub top: isize,
    pub bottom: isize,
    pub left: Vec<isize>,
    pub right: Vec<isize>,
}

/// A closed polygon as SGI's directed lines: each line's points, the
/// first its head; line `k + 1` follows line `k`.
pub type Polygon = Vec<Vec<Uv>>;

fn next(p: &Polygon, k: usize) -> usize {
    (k + 1) % p.len()
}
fn prev(p: &Polygon, k: usize) -> usize {
    (k + p.len() - 1) % p.len()
}
fn head(p: &Polygon, k: usize) -> Uv {
    p[k].first().copied().unwrap_or_default()
}
fn tail(p: &Polygon, k: usize) -> Uv {
    p[k].last().copied().unwrap_or_default()
}

/// The lines whose heads are the highest and the lowest under `cmp`.
fn top_and_bottom(p: &Polygon, cmp: fn(Uv, Uv) -> i32) -> (usize, usize) {
    let (mut top, mut bot) = (0, 0);
    for k in 1..p.len() {
        if cmp(head(p, top), head(p, k)) < 0 {
            top = k;
        }
        if cmp(head(p, bot), head(p, k)) > 0 {
            bot = k;
        }
    }
    (top, bot)
}

/// The two chains between the top and bottom lines, without those two
/// vertices: following the lines (SGI's increasing / left chain) and
/// against them (decreasing / right chain).
fn chains(p: &Polygon, top: usize, bot: usize) -> (Vec<Uv>, Vec<Uv>) {
    let mut inc = Vec::new();
    let t = &p[top];
    if t.len() > 2 {
        inc.extend_from_slice(&t[1..t.len() - 1]);
    }
    let mut k = next(p, top);
    let mut guard = 0;
    while k != bot && guard < p.len() {
        let l = &p[k];
        inc.extend_from_slice(&l[..l.len().saturating_sub(1)]);
        k = next(p, k);
        guard += 1;
    }
    let mut dec = Vec::new();
    let mut k = prev(p, top);
    let mut guard = 0;
    while k != bot && guard < p.len() {
        let l = &p[k];
        dec.extend(l[..l.len().saturating_sub(1)].iter().rev());
        k = prev(p, k);
        guard += 1;
    }
    let b = &p[bot];
    if b.len() > 2 {
        dec.extend(b[1..b.len() - 1].iter().rev());
    }
    (inc, dec)
}

/// SGI's `reflexChain`: vertices are pushed as long as they stay reflex;
/// a convex turn emits the fan of the new vertex with the popped ones.
struct Reflex {
    queue: Vec<Uv>,
    increasing: bool,
}

impl Reflex {
    fn new(increasing: bool) -> Reflex {
        Reflex {
            queue: Vec::new(),
            increasing,
        }
    }
    fn push(&mut self, v: Uv, out: &mut Fans) {
        if self.queue.len() <= 1 {
            self.queue.push(v);
            return;
        }
        let j = self.queue.len() - 1;
        let mut i = j;
        while i >= 1 {
            let reflex = if self.increasing {
                area(self.queue[i - 1], self.queue[i], v) <= 0.0
            } else {
                area(v, self.queue[i], self.queue[i - 1]) <= 0.0
            };
            if reflex {
                break;
            }
            i -= 1;
        }
        if i < j {
            out.begin();
            out.insert(v);
            if self.increasing {
                for k in i..=j {
                    out.insert(self.queue[k]);
                }
            } else {
                for k in (i..=j).rev() {
                    out.insert(self.queue[k]);
                }
            }
            out.end();
        }
        self.queue.truncate(i + 1);
        self.queue.push(v);
    }
    fn fan(&self, v: Uv, out: &mut Fans) {
        out.begin();
        out.insert(v);
        if self.increasing {
            for &q in &self.queue {
                out.insert(q);
            }
        } else {
            for &q in self.queue.iter().rev() {
                out.insert(q);
            }
        }
        out.end();
    }
}

/// SGI's `monoTriangulationRecGen` (and, with `cmp`, `...RecFunGen`): a
/// monotone polygon from `top` to `bot` with its two chains' ranges.
#[allow(clippy::too_many_arguments)]
fn mono_rec_gen(
    mut top: Uv,
    bot: Uv,
    inc: &[Uv],
    mut ic: isize,
    ie: isize,
    dec: &[Uv],
    mut dc: isize,
    de: isize,
    cmp: fn(Uv, Uv) -> i32,
    out: &mut Fans,
) {
    loop {
        if ic > ie && dc > de {
            return;
        }
        if ic > ie || dc > de {
            let (chain, from, to, increasing) = if ic > ie {
                (dec, dc, de, false)
            } else {
                (inc, ic, ie, true)
            };
            let mut r = Reflex::new(increasing);
            r.push(top, out);
            for i in from..=to {
                r.push(at(chain, i), out);
            }
            r.push(bot, out);
            return;
        }
        if cmp(at(inc, ic), at(dec, dc)) <= 0 {
            let mut r = Reflex::new(false);
            r.push(top, out);
            let mut i = dc;
            while i <= de && cmp(at(inc, ic), at(dec, i)) <= 0 {
                r.push(at(dec, i), out);
                i += 1;
            }
            r.fan(at(inc, ic), out);
            top = at(dec, i - 1);
            dc = i;
        } else {
            let mut r = Reflex::new(true);
            r.push(top, out);
            let mut i = ic;
            while i <= ie && cmp(at(inc, i), at(dec, dc)) > 0 {
                r.push(at(inc, i), out);
                i += 1;
            }
            r.fan(at(dec, dc), out);
            top = at(inc, i - 1);
            ic = i;
        }
    }
}

/// SGI's `monoTriangulationRec`: the whole of both chains from the given
/// starts, in v.
fn mono_rec(top: Uv, bot: Uv, inc: &[Uv], ic: isize, dec: &[Uv], dc: isize, out: &mut Fans) {
    if ic > last(inc) && dc > last(dec) {
        return;
    }
    mono_rec_gen(top, bot, inc, ic, last(inc), dec, dc, last(dec), cmp_y, out);
}

/// SGI's `monoTriangulationFun`: a polygon monotone under `cmp`.
fn mono_fun(p: &Polygon, cmp: fn(Uv, Uv) -> i32, out: &mut Fans) {
    if p.is_empty() {
        return;
    }
    let (top, bot) = top_and_bottom(p, cmp);
    let (inc, dec) = chains(p, top, bot);
    if inc.is_empty() && dec.is_empty() {
        return;
    }
    mono_gen_fun(head(p, top), head(p, bot), &inc, &dec, cmp, out);
}

fn mono_gen_fun(top: Uv, bot: Uv, inc: &[Uv], dec: &[Uv], cmp: fn(Uv, Uv) -> i32, out: &mut Fans) {
    mono_rec_gen(top, bot, inc, 0, last(inc), dec, 0, last(dec), cmp, out);
}

/// Whether line `k`'s head is a cusp in u that turns reflex (SGI's
/// `cuspTypeX` == interior cusp).
fn interior_cusp_x(p: &Polygon, k: usize) -> bool {
    let t = head(p, k);
    let (pv, nx) = (head(p, prev(p, k)), head(p, next(p, k)));
    let cusp = (cmp_x(t, pv) != -1 && cmp_x(t, nx) != -1) || (cmp_x(t, pv) != 1 && cmp_x(t, nx) != 1);
    if !cusp {
        return false;
    }
    let (a, b, c) = (pv, t, tail(p, k));
    let (bx, by) = (10.0 * (b[0] - a[0]), 10.0 * (b[1] - a[1]));
    let (cx, cy) = (10.0 * (c[0] - a[0]), 10.0 * (c[1] - a[1]));
    f64::from(bx * cy - cx * by) < -1.0e-6
}

/// SGI's `monoTriangulationOpt`: a polygon that should be monotone in u,
/// triangulated as one when it has no interior cusp in u, cut in two along
/// a diagonal from its cusp when it has one; with more SGI gives up on u
/// and triangulates it in v.
fn mono_opt(p: &Polygon, out: &mut Fans) {
    if !mono_x(p, out) {
        mono_fun(p, cmp_y, out);
    }
}

/// The u-monotone triangulation of a polygon with at most one interior
/// cusp in u (SGI's `findInteriorCuspsX`, then `polygonConvert`,
/// `findDiagonal_singleCuspX` and `connectDiagonal_2slines`); false, with
/// nothing drawn, when it has more.
fn mono_x(p: &Polygon, out: &mut Fans) -> bool {
    let cusps: Vec<usize> = (0..p.len()).filter(|&k| interior_cusp_x(p, k)).collect();
    match cusps.as_slice() {
        [] => mono_fun(p, cmp_x, out),
        &[cusp] => match split_at_cusp(p, cusp) {
            Some((first, second)) => {
                mono_fun(&first, cmp_x, out);
                mono_fun(&second, cmp_x, out);
            }
            None => mono_fun(p, cmp_x, out),
        },
        _ => return false,
    }
    true
}

/// A polygon cut along the diagonal from its cusp (the head of line
/// `cusp`) to the first vertex after it lying beyond the cusp in u: the
/// part from the cusp to that vertex, then the rest, each starting with
/// its diagonal (SGI's order, which decides its ties).
fn split_at_cusp(p: &Polygon, cusp: usize) -> Option<(Polygon, Polygon)> {
    // Every segment its own line, from the cusp on.
    let mut segments: Vec<[Uv; 2]> = Vec::new();
    for k in 0..p.len() {
        let line = &p[(cusp + k) % p.len()];
        segments.extend(line.windows(2).map(|w| [w[0], w[1]]));
    }
    let first = segments.first()?;
    let apex = first[0];
    let minimal = cmp_x(apex, first[1]) == -1;
    let want = if minimal { 1 } else { -1 };
    let other = (1..segments.len()).find(|&k| cmp_x(apex, segments[k][0]) == want)?;
    let target = segments[other][0];
    let mut part1: Polygon = vec![vec![target, apex]];
    part1.extend(segments[..other].iter().map(|s| s.to_vec()));
    let mut part2: Polygon = vec![vec![apex, target]];
    part2.extend(segments[other..].iter().map(|s| s.to_vec()));
    Some((part1, part2))
}

/// A polygon of two-point lines through `points` (closed).
fn polygon_of(points: &[Uv]) -> Polygon {
    (0..points.len())
        .map(|k| vec![points[k], points[(k + 1) % points.len()]])
        .collect()
}

/// SGI's `monoTriangulationRecGenOpt`: the region as a polygon, then
/// [`mono_opt`].
#[allow(clippy::too_many_arguments)]
fn mono_rec_gen_opt(
    top: Uv,
    bot: Uv,
    inc: &[Uv],
    ic: isize,
    ie: isize,
    dec: &[Uv],
    dc: isize,
    de: isize,
    out: &mut Fans,
) {
    let mut ring = vec![top];
    for i in ic..=ie {
        ring.push(at(inc, i));
    }
    ring.push(bot);
    for i in (dc..=de).rev() {
        ring.push(at(dec, i));
    }
    let p = polygon_of(&ring);
    if !mono_x(&p, out) {
        // SGI partitions it into u-monotone pieces (`monoPolyPart`; not
        // done here).
        mono_fun(&p, cmp_y, out);
    }
}

/// SGI's `monoTriangulation2`: one chain range between two vertices.
fn mono2(top: Uv, bot: Uv, chain: &[Uv], small: isize, large: isize, increasing: bool, out: &mut Fans) {
    if small > large {
        return;
    }
    if small == large {
        if increasing {
            out.triangle(at(chain, small), bot, top);
        } else {
            out.triangle(at(chain, small), top, bot);
        }
        return;
    }
    if increasing && bot[1] == at(chain, large)[1] {
        out.triangle(bot, at(chain, large - 1), at(chain, large));
        mono2(top, bot, chain, small, large - 1, increasing, out);
        return;
    }
    if !increasing && top[1] == at(chain, small)[1] {
        out.triangle(top, at(chain, small + 1), at(chain, small));
        mono2(top, bot, chain, small + 1, large, increasing, out);
        return;
    }
    let mut r = Reflex::new(increasing);
    r.push(top, out);
    for i in small..=large {
        r.push(at(chain, i), out);
    }
    r.push(bot, out);
}

/// SGI's `triangulateXYMono`: the strip between an upper and a lower row
/// of points, both running in u.
fn xy_mono(upper: &[Uv], lower: &[Uv], out: &mut Fans) {
    let (nu, nl) = (upper.len(), lower.len());
    if nu == 0 || nl == 0 {
        return;
    }
    let (mut i, mut j, mut left_most) = if upper[0][0] <= lower[0][0] {
        (1, 0, upper[0])
    } else {
        (0, 1, lower[0])
    };
    loop {
        if i >= nu {
            if j + 1 < nl {
                out.begin();
                out.insert(left_most);
                for &p in &lower[j..] {
                    out.insert(p);
                }
                out.end();
            }
            return;
        }
        if j >= nl {
            if i + 1 < nu {
                out.begin();
                out.insert(left_most);
                for &p in upper[i..].iter().rev() {
                    out.insert(p);
                }
                out.end();
            }
            return;
        }
        if upper[i][0] <= lower[j][0] {
            out.begin();
            out.insert(lower[j]);
            let mut k = i;
            while k < nu && upper[k][0] <= lower[j][0] {
                k += 1;
            }
            k -= 1;
            for l in (i..=k).rev() {
                out.insert(upper[l]);
            }
            out.insert(left_most);
            out.end();
            i = k + 1;
            left_most = upper[k];
        } else {
            out.begin();
            out.insert(upper[i]);
            out.insert(left_most);
            let mut k = j;
            while k < nl && lower[k][0] < upper[i][0] {
                out.insert(lower[k]);
                k += 1;
            }
            out.end();
            j = k;
            left_most = lower[j - 1];
        }
    }
}

/// SGI's `stripOfFanLeft` / `stripOfFanRight`: the chain range
/// `small..=large` against the grid points `u_small..=u_large` of line
/// `vline`.
#[allow(clippy::too_many_arguments)]
fn strip_of_fan(
    chain: &[Uv],
    large: isize,
    small: isize,
    grid: &Grid,
    vline: isize,
    u_small: isize,
    u_large: isize,
    grid_up: bool,
    right: bool,
    out: &mut Fans,
) {
    let gv = grid.v(vline);
    let forward = grid_up != right;
    let trim: Vec<Uv> = if forward {
        (small..=large).map(|i| at(chain, i)).collect()
    } else {
        (small..=large).rev().map(|i| at(chain, i)).collect()
    };
    let points: Vec<Uv> = (u_small..=u_large).map(|i| [grid.u(i), gv]).collect();
    if grid_up {
        xy_mono(&points, &trim, out);
    } else {
        xy_mono(&trim, &points, out);
    }
}

/// SGI's `DBG_intersectChain`: whether segment `a`-`b` properly crosses
/// one of the chain's edges `start..end - 1` (SGI stops one edge early).
fn crosses_chain(chain: &[Uv], start: isize, end: isize, a: Uv, b: Uv) -> bool {
    (start..=end - 2).any(|i| {
        let (c, d) = (at(chain, i), at(chain, i + 1));
        area(c, d, a) * area(c, d, b) < 0.0 && area(a, b, c) * area(a, b, d) < 0.0
    })
}

/// Where a corner of a connected component is: on the left chain, at the
/// top (or bottom) vertex, or on the right chain, with its index.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Corner {
    Left(isize),
    End,
    Right(isize),
}

impl Corner {
    fn index(self) -> isize {
        match self {
            Corner::Left(i) | Corner::Right(i) => i,
            Corner::End => 0,
        }
    }
}

/// Chains of a region with their current ranges.
struct Chains<'a> {
    left: &'a [Uv],
    right: &'a [Uv],
}

impl Chains<'_> {
    /// SGI's `findIndexBelowGen`: the first index from the end side whose
    /// vertices down to `end` are all at or below `v`.
    fn below(chain: &[Uv], v: f32, start: isize, end: isize) -> isize {
        if start > end || at(chain, end)[1] > v {
            return end + 1;
        }
        let mut i = end - 1;
        while i >= start && at(chain, i)[1] <= v {
            i -= 1;
        }
        i + 1
    }
    /// SGI's `findIndexStrictBelowGen`.
    fn strict_below(chain: &[Uv], v: f32, start: isize, end: isize) -> isize {
        if start > end || at(chain, end)[1] >= v {
            return end + 1;
        }
        let mut i = end - 1;
        while i >= start && at(chain, i)[1] < v {
            i -= 1;
        }
        i + 1
    }
    /// SGI's `findIndexFirstAboveEqualGen`.
    fn first_above_equal(chain: &[Uv], v: f32, start: isize, end: isize) -> isize {
        if start > end || at(chain, start)[1] < v {
            return start - 1;
        }
        let mut i = start;
        while i <= end && at(chain, i)[1] > v {
            i += 1;
        }
        if i > end {
            end
        } else if at(chain, i)[1] == v {
            i
        } else {
            i - 1
        }
    }
    /// SGI's `findIndexAboveGen`.
    fn above(chain: &[Uv], v: f32, start: isize, end: isize) -> isize {
        if start > end || at(chain, start)[1] < v {
            return start - 1;
        }
        let mut i = start + 1;
        while i <= end && at(chain, i)[1] >= v {
            i += 1;
        }
        i - 1
    }
    /// SGI's `skipEqualityFromStart`.
    fn skip_equal(chain: &[Uv], v: f32, start: isize, end: isize) -> isize {
        if at(chain, start)[1] != v {
            return start;
        }
        let mut i = start + 1;
        while i <= end && at(chain, i)[1] == v {
            i += 1;
        }
        i - 1
    }
}

/// Whether every turn of the polygon is to the left (SGI's
/// `DBG_isConvex`).
fn is_convex(p: &Polygon) -> bool {
    (0..p.len()).all(|k| area(head(p, k), tail(p, k), tail(p, next(p, k))) >= 0.0)
}

/// Whether the polygon's lines run more along u than along v, counting
/// points (SGI's `DBG_is_U_direction`).
fn is_u_direction(p: &Polygon) -> bool {
    let (mut u, mut v) = (0, 0);
    for k in 0..p.len() {
        let (h, t) = (head(p, k), tail(p, k));
        if (h[0] - t[0]).abs() <= (h[1] - t[1]).abs() {
            v += p[k].len();
        } else {
            u += p[k].len();
        }
    }
    u > v
}

/// SGI's `triangulateConvexPoly`: a convex region one grid step wide,
/// as a strip between its lower and upper chains (or its left and right
/// ones), taken exactly as SGI collects them.
fn convex_poly(p: &Polygon, [ulinear, vlinear]: [bool; 2], out: &mut Fans) {
    let (top, bot) = top_and_bottom(p, cmp_y);
    let mut left = top;
    let mut guard = 0;
    while left != bot && tail(p, left)[0] < head(p, left)[0] && guard < p.len() {
        left = next(p, left);
        guard += 1;
    }
    let mut right = bot;
    let mut guard = 0;
    while right != top && tail(p, right)[0] > head(p, right)[0] && guard < p.len() {
        right = next(p, right);
        guard += 1;
    }
    let horizontal = if vlinear {
        true
    } else if ulinear {
        false
    } else {
        is_u_direction(p)
    };
    // (Both walks are bounded by the number of lines.)
    let walk = |from: usize, to: usize, step: fn(&Polygon, usize) -> usize| {
        let mut out = Vec::new();
        let mut k = from;
        for _ in 0..p.len() {
            if k == to {
                break;
            }
            out.push(k);
            k = step(p, k);
        }
        out
    };
    if horizontal {
        let lower: Vec<Uv> = walk(left, right, next)
            .into_iter()
            .flat_map(|k| p[k].iter().copied())
            .collect();
        let upper: Vec<Uv> = walk(prev(p, left), prev(p, right), prev)
            .into_iter()
            .flat_map(|k| p[k].iter().rev().copied())
            .collect();
        xy_mono(&upper, &lower, out);
    } else {
        let left_verts: Vec<Uv> = walk(top, bot, next)
            .into_iter()
            .flat_map(|k| p[k][1..].iter().copied())
            .collect();
        let right_verts: Vec<Uv> = walk(prev(p, top), prev(p, bot), prev)
            .into_iter()
            .flat_map(|k| p[k][1..].iter().rev().copied())
            .collect();
        xy_mono_tb(&left_verts, &right_verts, out);
    }
}

/// SGI's `triangulateXYMonoTB`: the strip between a left and a right
/// column of points, both running down (including SGI's repetition of
/// one vertex in its last fan).
fn xy_mono_tb(left: &[Uv], right: &[Uv], out: &mut Fans) {
    let (nl, nr) = (left.len(), right.len());
    if nl == 0 || nr == 0 {
        return;
    }
    let (mut i, mut j, mut top) = if left[0][1] >= right[0][1] {
        (1, 0, left[0])
    } else {
        (0, 1, right[0])
    };
    loop {
        if i >= nl {
            if j + 1 < nr {
                out.begin();
                out.insert(top);
                for _ in j..nr {
                    out.insert(right[j]);
                }
                out.end();
            }
            return;
        }
        if j >= nr {
            if i + 1 < nl {
                out.begin();
                out.insert(top);
                for &q in &left[i..] {
                    out.insert(q);
                }
                out.end();
            }
            return;
        }
        if left[i][1] >= right[j][1] {
            out.begin();
            out.insert(right[j]);
            out.insert(top);
            let mut k = i;
            while k < nl && left[k][1] >= right[j][1] {
                k += 1;
            }
            let k = k.saturating_sub(1).max(i);
            for &q in &left[i..=k] {
                out.insert(q);
            }
            out.end();
            i = k + 1;
            top = left[k];
        } else {
            out.begin();
            out.insert(left[i]);
            let mut k = j;
            while k < nr && right[k][1] > left[i][1] {
                k += 1;
            }
            let k = k.saturating_sub(1).max(j);
            for &q in right[j..=k].iter().rev() {
                out.insert(q);
            }
            out.insert(top);
            out.end();
            j = k + 1;
            top = right[k];
        }
    }
}

/// SGI's slicer on one loop that is not a rectangle (`Slicer::slice_new`
/// after its `is_rect` test): the narrow cases as one monotone polygon,
/// the rest by `sampleMonoPoly` over `grid`.
pub fn sample(poly: &Polygon, grid: &Grid, linear: [bool; 2]) -> Option<(Fans, Vec<Block>)> {
    if poly.len() < 3 || grid.u.len() < 2 || grid.v.len() < 2 {
        return None;
    }
    let (nu, nv) = (grid.u.len(), grid.v.len());
    let [ulinear, vlinear] = linear;
    let mut out = Fans::default();
    if ((nu <= 2 || nv <= 2) && ulinear) || (!ulinear && !vlinear && nu == 2 && nv > 2) {
        mono_fun(poly, cmp_y, &mut out);
        return Some((out, Vec::new()));
    }
    if nu == 2 || nv == 2 {
        if ulinear && nu == 2 {
            mono_fun(poly, cmp_y, &mut out);
            return Some((out, Vec::new()));
        }
        if is_convex(poly) && poly.len() >= 4 {
            convex_poly(poly, linear, &mut out);
            return Some((out, Vec::new()));
        }
        if (vlinear || is_u_direction(poly)) && mono_x(poly, &mut out) {
            return Some((out, Vec::new()));
        }
    }
    let (top, bot) = top_and_bottom(poly, cmp_y);
    let [vmin, vmax] = grid.v_range();
    let nv = grid.v.len() as isize;
    let index_of = |v: f32| ((v - vmin) / (vmax - vmin) * (nv - 1) as f32) as isize;
    let first = index_of(head(poly, top)[1]).clamp(0, nv - 1);
    let last_line = (index_of(head(poly, bot)[1]) + 1).clamp(0, nv);
    if first < last_line {
        return None;
    }
    let (left_lines, left_inner) = left_grid_indices(poly, top, first, last_line, grid);
    let (right_lines, right_inner) = right_grid_indices(poly, top, first, last_line, grid);
    let lgc = GridChain {
        grid,
        first_line: first,
        lines: left_lines,
        inner: left_inner,
    };
    let rgc = GridChain {
        grid,
        first_line: first,
        lines: right_lines,
        inner: right_inner,
    };
    let (left, right) = chains(poly, top, bot);
    let mut blocks = Vec::new();
    let mut sampler = Sampler {
        c: Chains {
            left: &left,
            right: &right,
        },
        lgc: &lgc,
        rgc: &rgc,
        out: &mut out,
        blocks: &mut blocks,
    };
    sampler.rec(head(poly, top), head(poly, bot), 0, 0, 0);
    Some((out, blocks))
}

/// SGI's `findLeftGridIndices`: for each grid line from `first` down to
/// `last`, the first grid point right of the left chain, and the inner
/// index past the chain's rightmost point since the line above.
fn left_grid_indices(p: &Polygon, top: usize, first: isize, last: isize, grid: &Grid) -> (Vec<isize>, Vec<isize>) {
    let n = grid.u.len() as isize;
    let [umin, umax] = grid.u_range();
    let mut lines = Vec::new();
    let mut inner = Vec::new();
    let mut line = top;
    let mut vtail = grid.v(first) + 1.0;
    let mut max_u = umin;
    let (mut horizontal, mut slope) = (false, 0.0f32);
    for i in (last..=first).rev() {
        let gv = grid.v(i);
        if vtail > gv {
            let mut guard = 0;
            loop {
                vtail = tail(p, line)[1];
                if vtail.partial_cmp(&gv) != Some(std::cmp::Ordering::Greater) || guard > p.len() {
                    break;
                }
                max_u = max_u.max(tail(p, line)[0]);
                line = next(p, line);
                guard += 1;
            }
            if (f64::from(head(p, line)[1] - vtail)).abs() < ZERO {
                horizontal = true;
            } else {
                horizontal = false;
                slope = (head(p, line)[0] - tail(p, line)[0]) / (head(p, line)[1] - vtail);
            }
        }
        let mut x = if horizontal {
            head(p, line)[0].max(tail(p, line)[0])
        } else {
            slope * (gv - vtail) + tail(p, line)[0]
        };
        max_u = max_u.max(x);
        if x < umin && f64::from(x) >= f64::from(umin) - ZERO {
            x = umin;
        }
        if x > umax && f64::from(x) <= f64::from(umax) + ZERO {
            x = umax;
        }
        let mut k = if x == umax {
            n - 1
        } else {
            (((x - umin) / (umax - umin)) * (n - 1) as f32) as isize + 1
        };
        if k >= n {
            k = n - 1;
        }
        lines.push(k);
        inner.push((((max_u - umin) / (umax - umin)) * (n - 1) as f32) as isize + 1);
        max_u = x;
    }
    (lines, inner)
}

/// SGI's `findRightGridIndices`, the mirror of [`left_grid_indices`].
fn right_grid_indices(p: &Polygon, top: usize, first: isize, last: isize, grid: &Grid) -> (Vec<isize>, Vec<isize>) {
    let n = grid.u.len() as isize;
    let [umin, umax] = grid.u_range();
    let mut lines = Vec::new();
    let mut inner = Vec::new();
    let mut line = prev(p, top);
    let mut vhead = tail(p, line)[1];
    let mut min_u = umax;
    let mut slope = 0.0f32;
    for i in (last..=first).rev() {
        let gv = grid.v(i);
        if vhead >= gv {
            let mut guard = 0;
            loop {
                vhead = head(p, line)[1];
                if vhead.partial_cmp(&gv) != Some(std::cmp::Ordering::Greater) || guard > p.len() {
                    break;
                }
                min_u = min_u.min(head(p, line)[0]);
                line = prev(p, line);
                guard += 1;
            }
            let mut guard = 0;
            while head(p, line)[1] == gv && guard <= p.len() {
                line = prev(p, line);
                guard += 1;
            }
            slope = (tail(p, line)[0] - head(p, line)[0]) / (tail(p, line)[1] - head(p, line)[1]);
        }
        let mut x = slope * (gv - head(p, line)[1]) + head(p, line)[0];
        if x < umin {
            x = umin;
        } else if x > umax {
            x = umax;
        }
        min_u = min_u.min(x);
        let index = |x: f32| ((((x - umin) / (umax - umin)) * (n - 1) as f32).ceil()) as isize - 1;
        lines.push(if x == umin { 0 } else { index(x) });
        inner.push(index(min_u));
        min_u = x;
    }
    (lines, inner)
}

struct Sampler<'a> {
    c: Chains<'a>,
    lgc: &'a GridChain<'a>,
    rgc: &'a GridChain<'a>,
    out: &'a mut Fans,
    blocks: &'a mut Vec<Block>,
}

impl Sampler<'_> {
    /// SGI's `sampleMonoPolyRec`: the connected components of grid lines
    /// from the top down, each with its corners, necks between them.
    fn rec(&mut self, mut top: Uv, bot: Uv, mut ls: isize, mut rs: isize, mut gstart: isize) {
        let (left, right) = (self.c.left, self.c.right);
        let n = self.lgc.n();
        loop {
            if top[1] <= bot[1] {
                return;
            }
            let mut i = gstart;
            while i < n && self.lgc.v(i) >= top[1] {
                i += 1;
            }
            let mut index1 = i;
            let mut skipped = 0;
            while index1 < n && self.lgc.line(index1) > self.rgc.line(index1) {
                skipped += 1;
                index1 += 1;
            }
            if index1 >= n {
                if skipped < 2 {
                    mono_rec_gen_opt(top, bot, left, ls, last(left), right, rs, last(right), self.out);
                } else {
                    mono_rec(top, bot, left, ls, right, rs, self.out);
                }
                return;
            }
            let mut index2 = index1 + 1;
            while index2 < n && self.lgc.inner(index2) <= self.rgc.inner(index2) {
                index2 += 1;
            }
            index2 -= 1;
            let mut bot_left = Chains::strict_below(left, self.lgc.v(index2), ls, last(left));
            let mut bot_right = Chains::strict_below(right, self.rgc.v(index2), rs, last(right));
            let (temp_bot, next_top, next_ls, next_rs);
            match self.neck(bot_left, bot_right, index2) {
                None => {
                    temp_bot = bot;
                    next_top = bot;
                    bot_left = last(left);
                    bot_right = last(right);
                    next_ls = 0;
                    next_rs = 0;
                }
                Some((nl, nr)) => {
                    if at(left, nl)[1] <= at(right, nr)[1] {
                        temp_bot = at(left, nl);
                        bot_left = nl - 1;
                        bot_right = nr;
                        next_top = at(right, nr);
                        next_ls = nl;
                        next_rs = nr + 1;
                    } else {
                        temp_bot = at(right, nr);
                        bot_left = nl;
                        bot_right = nr - 1;
                        next_top = at(left, nl);
                        next_ls = nl + 1;
                        next_rs = nr;
                    }
                }
            }
            let up = self.up_corners(top, ls, bot_left, rs, bot_right, index1);
            let down = self.down_corners(temp_bot, ls, bot_left, rs, bot_right, index2);
            self.component(
                top,
                temp_bot,
                [ls, bot_left],
                [rs, bot_right],
                [index1, index2],
                up,
                down,
            );
            top = next_top;
            ls = next_ls;
            rs = next_rs;
            gstart = index2 + 1;
        }
    }

    /// SGI's `findNeckF`.
    fn neck(&self, bot_left: isize, bot_right: isize, gstart: isize) -> Option<(isize, isize)> {
        let (left, right) = (self.c.left, self.c.right);
        if bot_left >= left.len() as isize || bot_right >= right.len() as isize {
            return None;
        }
        let v = at(left, bot_left)[1].min(at(right, bot_right)[1]);
        let n = self.lgc.n();
        let mut i = gstart;
        while i < n && !(self.lgc.v(i) <= v && self.lgc.line(i) <= self.rgc.line(i)) {
            i += 1;
        }
        if i == n {
            return None;
        }
        let gv = self.lgc.v(i);
        let left2 = (Chains::first_above_equal(left, gv, bot_left, last(left)) - 1).max(bot_left);
        let right2 = (Chains::first_above_equal(right, gv, bot_right, last(right)) - 1).max(bot_right);
        let mut neck_left = bot_left;
        for k in bot_left + 1..=left2 {
            if at(left, k)[0] > at(left, neck_left)[0] {
                neck_left = k;
            }
        }
        let mut neck_right = bot_right;
        for k in bot_right + 1..=right2 {
            if at(right, k)[0] < at(right, neck_right)[0] {
                neck_right = k;
            }
        }
        Some((neck_left, neck_right))
    }

    /// SGI's `findUpCorners`: where the component's top grid line
    /// (`index`) connects to the chains on the left and on the right.
    fn up_corners(&self, top: Uv, ls: isize, le: isize, rs: isize, re: isize, index: isize) -> (Corner, Corner) {
        let (left, right) = (self.c.left, self.c.right);
        let v = self.lgc.v(index);
        let left_point = [self.lgc.u(index), v];
        let right_point = [self.rgc.u(index), v];
        let i1 = Chains::first_above_equal(left, v, ls, le);
        let mut i2 = Chains::first_above_equal(right, v, rs, re);
        // (SGI compares with the left chain's start here.)
        if i2 >= ls {
            i2 = Chains::skip_equal(right, v, i2, re);
        }
        if i1 < ls && i2 < rs {
            return (Corner::End, Corner::End);
        }
        if i1 < ls {
            let mut min_i = i2;
            for k in (rs..i2).rev() {
                if at(right, k)[0] < at(right, min_i)[0] {
                    min_i = k;
                }
            }
            let l = if crosses_chain(right, rs, re, left_point, top) {
                Corner::Right(i2)
            } else if top[0] < at(right, min_i)[0] {
                Corner::End
            } else {
                Corner::Right(min_i)
            };
            return (l, Corner::Right(i2));
        }
        if i2 < rs {
            let mut max_i = i1;
            for k in (ls..i1).rev() {
                if at(left, k)[0] > at(left, max_i)[0] {
                    max_i = k;
                }
            }
            let r = if crosses_chain(left, ls, le, right_point, top) {
                Corner::Left(i1)
            } else if top[0] > at(left, max_i)[0] {
                Corner::End
            } else {
                Corner::Left(max_i)
            };
            return (Corner::Left(i1), r);
        }
        if at(left, i1)[1] <= at(right, i2)[1] {
            let mut max_i = i1;
            let mut k = i1 - 1;
            while k >= ls && at(left, k)[1] <= at(right, i2)[1] {
                if at(left, k)[0] > at(left, max_i)[0] {
                    max_i = k;
                }
                k -= 1;
            }
            let max_u = at(left, max_i)[0];
            let r = if crosses_chain(left, ls, le, right_point, at(right, i2)) {
                Corner::Left(i1)
            } else if max_u >= at(right, i2)[0] || max_u >= right_point[0] {
                Corner::Left(max_i)
            } else {
                Corner::Right(i2)
            };
            (Corner::Left(i1), r)
        } else {
            let mut min_i = i2;
            let mut k = i2 - 1;
            while k >= rs && at(right, k)[1] <= at(left, i1)[1] {
                if at(right, k)[0] < at(right, min_i)[0] {
                    min_i = k;
                }
                k -= 1;
            }
            let min_u = at(right, min_i)[0];
            let l = if crosses_chain(right, rs, re, left_point, at(left, i1)) {
                Corner::Right(i2)
            } else if min_u <= at(left, i1)[0] || min_u <= left_point[0] {
                Corner::Right(min_i)
            } else {
                Corner::Left(i1)
            };
            (l, Corner::Right(i2))
        }
    }

    /// SGI's `findDownCorners`, the mirror of [`Sampler::up_corners`].
    fn down_corners(&self, bot: Uv, ls: isize, le: isize, rs: isize, re: isize, index: isize) -> (Corner, Corner) {
        let (left, right) = (self.c.left, self.c.right);
        let v = self.lgc.v(index);
        let left_point = [self.lgc.u(index), v];
        let right_point = [self.rgc.u(index), v];
        let i1 = Chains::below(left, v, ls, le);
        let mut i2 = Chains::below(right, v, rs, re);
        if i2 <= re {
            i2 = Chains::skip_equal(right, v, i2, re);
        }
        if i1 > le && i2 > re {
            return (Corner::End, Corner::End);
        }
        if i1 > le {
            let mut min_i = i2;
            for k in i2 + 1..=re {
                if at(right, k)[0] < at(right, min_i)[0] {
                    min_i = k;
                }
            }
            let l = if crosses_chain(right, rs, re, left_point, bot) {
                Corner::Right(i2)
            } else if bot[0] < at(right, min_i)[0] {
                Corner::End
            } else {
                Corner::Right(min_i)
            };
            return (l, Corner::Right(i2));
        }
        if i2 > re {
            let mut t = i1;
            while t <= le && at(left, t)[1] >= v {
                t += 1;
            }
            if t > le {
                return (Corner::Left(i1), Corner::End);
            }
            let mut max_i = t;
            for k in t..=le {
                if at(left, k)[0] > at(left, max_i)[0] {
                    max_i = k;
                }
            }
            let r = if crosses_chain(left, ls, le, right_point, bot) {
                Corner::Left(i1)
            } else if bot[0] > at(left, max_i)[0] {
                Corner::End
            } else {
                Corner::Left(max_i)
            };
            return (Corner::Left(i1), r);
        }
        if at(left, i1)[1] >= at(right, i2)[1] {
            let mut max_i = i1;
            let mut k = i1 + 1;
            while k <= le && at(left, k)[1] >= at(right, i2)[1] {
                if at(left, k)[0] > at(left, max_i)[0] {
                    max_i = k;
                }
                k += 1;
            }
            let max_u = at(left, max_i)[0];
            let r = if crosses_chain(left, ls, le, right_point, at(right, i2)) {
                Corner::Left(i1)
            } else if max_u >= at(right, i2)[0] || max_u >= right_point[0] {
                Corner::Left(max_i)
            } else {
                Corner::Right(i2)
            };
            (Corner::Left(i1), r)
        } else {
            let mut min_i = i2;
            let mut k = i2 + 1;
            while k <= re && at(right, k)[1] >= at(left, i1)[1] {
                if at(right, k)[0] < at(right, min_i)[0] {
                    min_i = k;
                }
                k += 1;
            }
            let min_u = at(right, min_i)[0];
            let l = if crosses_chain(right, rs, re, left_point, at(left, i1)) {
                Corner::Right(i2)
            } else if min_u <= at(left, i1)[0] || min_u <= left_point[0] {
                Corner::Right(min_i)
            } else {
                Corner::Left(i1)
            };
            (l, Corner::Right(i2))
        }
    }

    /// SGI's `sampleConnectedComp`: left side, right side, top, bottom,
    /// then the block of whole cells.
    #[allow(clippy::too_many_arguments)]
    fn component(
        &mut self,
        top: Uv,
        bot: Uv,
        [ls, le]: [isize; 2],
        [rs, re]: [isize; 2],
        [g1, g2]: [isize; 2],
        (up_left, up_right): (Corner, Corner),
        (down_left, down_right): (Corner, Corner),
    ) {
        self.comp_left(top, bot, [ls, le], [rs, re], [g1, g2], up_left, down_left);
        self.comp_right(top, bot, [ls, le], [rs, re], [g1, g2], up_right, down_right);
        self.comp_top(top, ls, rs, g1, up_left, up_right);
        self.comp_bot(bot, le, re, g2, down_left, down_right);
        let (l, r) = (self.lgc, self.rgc);
        self.blocks.push(Block {
            top: l.vline(g1),
            bottom: l.vline(g2),
            left: (g1..=g2).map(|i| l.inner(i)).collect(),
            right: (g1..=g2).map(|i| r.inner(i)).collect(),
        });
    }

    #[allow(clippy::too_many_arguments)]
    fn comp_left(
        &mut self,
        top: Uv,
        bot: Uv,
        [ls, le]: [isize; 2],
        [rs, re]: [isize; 2],
        [g1, g2]: [isize; 2],
        up: Corner,
        down: Corner,
    ) {
        let (left, right, g) = (self.c.left, self.c.right, self.lgc);
        let mid1 = Chains::below(left, g.v(g1), ls, le);
        let mut mid2 = -1;
        let (mut gmid1, mut gmid2) = (0, 0);
        if mid1 <= le && g1 < g2 && at(left, mid1)[1] >= g.v(g2) {
            mid2 = Chains::above(left, g.v(g2), mid1, le);
            gmid1 = g.look_for(at(left, mid1)[1], g1, g2);
            gmid2 = 1 + g.look_for(at(left, mid2)[1], gmid1, g2);
        }
        let (corner_top, corner_left_start, corner_right_up_end) = match up {
            Corner::Left(i) => (at(left, i), i + 1, -1),
            Corner::End => (top, ls, -1),
            Corner::Right(i) => (top, ls, i),
        };
        let (corner_bot, corner_left_end, corner_right_down_start) = match down {
            Corner::Left(i) => (at(left, i), i - 1, re + 1),
            Corner::End => (bot, le, re + 1),
            Corner::Right(i) => (bot, le, i),
        };
        if mid2 >= 0 {
            self.left_trim_edge_region(
                corner_top,
                at(left, mid1),
                [corner_left_start, mid1 - 1],
                [g1, gmid1],
                [rs, corner_right_up_end],
                [0, -1],
            );
            self.left_trim_edge_region(
                at(left, mid2),
                corner_bot,
                [mid2 + 1, corner_left_end],
                [gmid2, g2],
                [0, -1],
                [corner_right_down_start, re],
            );
            self.left_strip(mid1, mid2, gmid1, gmid2);
        } else {
            self.left_trim_edge_region(
                corner_top,
                corner_bot,
                [corner_left_start, corner_left_end],
                [g1, g2],
                [rs, corner_right_up_end],
                [corner_right_down_start, re],
            );
        }
        let _ = right;
    }

    /// SGI's `sampleLeftSingleTrimEdgeRegionGen`.
    fn left_trim_edge_region(
        &mut self,
        top: Uv,
        bot: Uv,
        [ls, le]: [isize; 2],
        [gb, ge]: [isize; 2],
        [rub, rue]: [isize; 2],
        [rdb, rde]: [isize; 2],
    ) {
        let (left, right, g) = (self.c.left, self.c.right, self.lgc);
        let mut arr: Vec<Uv> = (rub..=rue).map(|i| at(right, i)).collect();
        arr.push(g.vertex(gb));
        for i in gb + 1..=ge {
            arr.push(g.vertex(i));
            g.left_end_fan(i, self.out);
        }
        arr.extend((rdb..=rde).map(|i| at(right, i)));
        mono_rec_gen(top, bot, left, ls, le, &arr, 0, last(&arr), cmp_y, self.out);
    }

    /// SGI's `sampleLeftStripRecF`.
    fn left_strip(&mut self, mut top_i: isize, bot_i: isize, mut gs: isize, ge: isize) {
        let (left, g) = (self.c.left, self.lgc);
        loop {
            if top_i > bot_i || gs >= ge {
                return;
            }
            let second = g.v(gs + 1);
            let mut i1 = top_i;
            while i1 <= bot_i && at(left, i1)[1] > second {
                i1 += 1;
            }
            if i1 > bot_i || at(left, i1)[1] < second {
                i1 -= 1;
            }
            self.left_one_grid_step(top_i, i1, gs);
            let before = (top_i, gs);
            if at(left, i1)[1] == second {
                top_i = i1;
                gs += 1;
            } else if i1 < bot_i {
                let (upper, lower) = (at(left, i1), at(left, i1 + 1));
                let mut i2 = gs + 1;
                while i2 <= ge && g.v(i2) >= lower[1] {
                    i2 += 1;
                }
                i2 -= 1;
                self.left_single_trim_edge(upper, lower, gs + 1, i2);
                top_i = i1 + 1;
                gs = i2;
            } else {
                return;
            }
            // (A polygon that is not simple could stall here.)
            if (top_i, gs) == before {
                return;
            }
        }
    }

    /// SGI's `sampleLeftSingleTrimEdgeRegion`.
    fn left_single_trim_edge(&mut self, upper: Uv, lower: Uv, b: isize, e: isize) {
        let g = self.lgc;
        let mut arr = vec![g.vertex(b)];
        for i in b + 1..=e {
            arr.push(g.vertex(i));
            g.left_end_fan(i, self.out);
        }
        mono2(upper, lower, &arr, 0, e - b, false, self.out);
    }

    /// SGI's `sampleLeftOneGridStep`: the left band between grid lines
    /// `gs` and `gs + 1`.
    fn left_one_grid_step(&mut self, b: isize, e: isize, gs: isize) {
        let (left, g) = (self.c.left, self.lgc);
        let (upper_v, lower_v) = (g.v(gs), g.v(gs + 1));
        let middle = (b..=e).any(|i| at(left, i)[1] < upper_v && at(left, i)[1] > lower_v);
        if !middle {
            g.left_end_fan(gs + 1, self.out);
            mono2(g.vertex(gs), g.vertex(gs + 1), left, b, e, true, self.out);
            return;
        }
        let grid = g.grid;
        let (inner, upper, lower) = (g.inner(gs + 1), g.line(gs), g.line(gs + 1));
        let mut ring = Vec::new();
        for i in (upper + 1..=inner).rev() {
            ring.push([grid.u(i), upper_v]);
        }
        ring.push([grid.u(upper), upper_v]);
        for i in b..=e {
            ring.push(at(left, i));
        }
        for i in lower..=inner {
            ring.push([grid.u(i), lower_v]);
        }
        mono_opt(&polygon_of(&ring), self.out);
    }

    #[allow(clippy::too_many_arguments)]
    fn comp_right(
        &mut self,
        top: Uv,
        bot: Uv,
        [ls, le]: [isize; 2],
        [rs, re]: [isize; 2],
        [g1, g2]: [isize; 2],
        up: Corner,
        down: Corner,
    ) {
        let (right, g) = (self.c.right, self.rgc);
        let mid1 = Chains::below(right, g.v(g1), rs, re);
        let mut mid2 = -1;
        let (mut gmid1, mut gmid2) = (0, 0);
        if mid1 <= re && g1 < g2 && at(right, mid1)[1] >= g.v(g2) {
            mid2 = Chains::above(right, g.v(g2), mid1, re);
            let t = at(right, mid1)[1];
            gmid1 = g1;
            if g.v(g1) != t {
                while gmid1 < g.n() && g.v(gmid1) > t {
                    gmid1 += 1;
                }
                gmid1 -= 1;
            }
            let t = at(right, mid2)[1];
            gmid2 = gmid1 + 1;
            while gmid2 <= g2 && g.v(gmid2) > t {
                gmid2 += 1;
            }
        }
        let (corner_top, corner_right_start, corner_left_up_end) = match up {
            Corner::Right(i) => (at(right, i), i + 1, -1),
            Corner::End => (top, rs, -1),
            Corner::Left(i) => (top, rs, i),
        };
        let (corner_bot, corner_right_end, corner_left_down_start) = match down {
            Corner::Right(i) => (at(right, i), i - 1, le + 1),
            Corner::End => (bot, re, le + 1),
            Corner::Left(i) => (bot, re, i),
        };
        if mid2 >= 0 {
            self.right_trim_edge_region(
                corner_top,
                at(right, mid1),
                [corner_right_start, mid1 - 1],
                [g1, gmid1],
                [ls, corner_left_up_end],
                [0, -1],
            );
            self.right_trim_edge_region(
                at(right, mid2),
                corner_bot,
                [mid2 + 1, corner_right_end],
                [gmid2, g2],
                [0, -1],
                [corner_left_down_start, le],
            );
            self.right_strip(mid1, mid2, gmid1, gmid2);
        } else {
            self.right_trim_edge_region(
                corner_top,
                corner_bot,
                [corner_right_start, corner_right_end],
                [g1, g2],
                [ls, corner_left_up_end],
                [corner_left_down_start, le],
            );
        }
    }

    /// SGI's `sampleRightSingleTrimEdgeRegionGen`.
    fn right_trim_edge_region(
        &mut self,
        top: Uv,
        bot: Uv,
        [rs, re]: [isize; 2],
        [gb, ge]: [isize; 2],
        [lub, lue]: [isize; 2],
        [ldb, lde]: [isize; 2],
    ) {
        let (left, right, g) = (self.c.left, self.c.right, self.rgc);
        let mut arr: Vec<Uv> = (lub..=lue).map(|i| at(left, i)).collect();
        arr.push(g.vertex(gb));
        for i in gb + 1..=ge {
            arr.push(g.vertex(i));
            g.right_end_fan(i, self.out);
        }
        arr.extend((ldb..=lde).map(|i| at(left, i)));
        mono_rec_gen(top, bot, &arr, 0, last(&arr), right, rs, re, cmp_y, self.out);
    }

    /// SGI's `sampleRightStripRecF`.
    fn right_strip(&mut self, mut top_i: isize, bot_i: isize, mut gs: isize, ge: isize) {
        let (right, g) = (self.c.right, self.rgc);
        loop {
            if top_i > bot_i || gs >= ge {
                return;
            }
            let second = g.v(gs + 1);
            let mut i1 = top_i;
            while i1 <= bot_i && at(right, i1)[1] >= second {
                i1 += 1;
            }
            i1 -= 1;
            self.right_one_grid_step(top_i, i1, gs);
            let before = (top_i, gs);
            if at(right, i1)[1] == second {
                top_i = i1;
                gs += 1;
            } else if i1 < bot_i {
                let (upper, lower) = (at(right, i1), at(right, i1 + 1));
                let mut i2 = gs + 1;
                while i2 <= ge && g.v(i2) > lower[1] {
                    i2 += 1;
                }
                i2 -= 1;
                self.right_single_trim_edge(upper, lower, gs + 1, i2);
                top_i = i1 + 1;
                gs = i2;
            } else {
                return;
            }
            if (top_i, gs) == before {
                return;
            }
        }
    }

    /// SGI's `sampleRightSingleTrimEdgeRegion`.
    fn right_single_trim_edge(&mut self, upper: Uv, lower: Uv, b: isize, e: isize) {
        let g = self.rgc;
        let mut arr = vec![g.vertex(b)];
        for i in b + 1..=e {
            arr.push(g.vertex(i));
            g.right_end_fan(i, self.out);
        }
        mono2(upper, lower, &arr, 0, e - b, true, self.out);
    }

    /// SGI's `sampleRightOneGridStep`.
    fn right_one_grid_step(&mut self, b: isize, e: isize, gs: isize) {
        let (right, g) = (self.c.right, self.rgc);
        let (upper_v, lower_v) = (g.v(gs), g.v(gs + 1));
        let middle = (b..=e).any(|i| at(right, i)[1] < upper_v && at(right, i)[1] > lower_v);
        if !middle {
            g.right_end_fan(gs + 1, self.out);
            mono2(g.vertex(gs), g.vertex(gs + 1), right, b, e, false, self.out);
            return;
        }
        let grid = g.grid;
        let (inner, upper, lower) = (g.inner(gs + 1), g.line(gs), g.line(gs + 1));
        let mut ring = Vec::new();
        for i in (inner + 1..=upper).rev() {
            ring.push([grid.u(i), upper_v]);
        }
        ring.push([grid.u(inner), upper_v]);
        for i in inner..lower {
            ring.push([grid.u(i), lower_v]);
        }
        ring.push([grid.u(lower), lower_v]);
        for i in (b..=e).rev() {
            ring.push(at(right, i));
        }
        mono_opt(&polygon_of(&ring), self.out);
    }

    /// SGI's `sampleCompTop`.
    fn comp_top(&mut self, top: Uv, ls: isize, rs: isize, g1: isize, up_left: Corner, up_right: Corner) {
        let (left, right, lg, rg) = (self.c.left, self.c.right, self.lgc, self.rgc);
        let grid = lg.grid;
        let (gv, lu, ru) = (lg.vline(g1), lg.line(g1), rg.line(g1));
        match (up_left, up_right) {
            (Corner::End, Corner::End) => grid.fan_with_point(gv, lu, ru, top, self.out),
            (Corner::End | Corner::Right(_), _) => {
                let (temp_top, start) = match up_left {
                    Corner::Right(i) => (at(right, i), i + 1),
                    _ => (top, rs),
                };
                self.top_right_with_grid_line(temp_top, start, up_right.index(), gv, lu, ru);
            }
            _ => self.comp_top_simple(top, ls, rs, g1, up_left, up_right),
        }
        let _ = left;
    }

    /// SGI's `sampleTopRightWithGridLine`.
    fn top_right_with_grid_line(&mut self, top: Uv, rs: isize, re: isize, gv: isize, lu: isize, ru: isize) {
        let (right, grid) = (self.c.right, self.lgc.grid);
        if re < rs {
            grid.fan_with_point(gv, lu, ru, top, self.out);
            return;
        }
        // findTopRightSegment
        let u = grid.u(ru);
        let mut large = re;
        while large >= rs && at(right, large)[0] > u {
            large -= 1;
        }
        let mut small = 0;
        if large >= rs {
            small = large;
            while small > rs && at(right, small - 1)[0] < at(right, small)[0] {
                small -= 1;
            }
        }
        if large < re {
            let temp_top = if large >= rs { at(right, large) } else { top };
            let temp_bot = [grid.u(ru), grid.v(gv)];
            mono_rec_gen_opt(temp_top, temp_bot, &[], 1, 0, right, large + 1, re, self.out);
        }
        if large >= rs {
            strip_of_fan(right, large, small, grid, gv, lu, ru, false, true, self.out);
            let temp_bot = [grid.u(lu), grid.v(gv)];
            mono2(top, temp_bot, right, rs, small, false, self.out);
        } else {
            grid.fan_with_point(gv, lu, ru, top, self.out);
        }
    }

    /// SGI's `sampleCompTopSimple`.
    fn comp_top_simple(&mut self, top: Uv, ls: isize, rs: isize, g1: isize, up_left: Corner, up_right: Corner) {
        let (left, right, lg, rg) = (self.c.left, self.c.right, self.lgc, self.rgc);
        let grid = lg.grid;
        let (gv, lu, ru) = (lg.vline(g1), lg.line(g1), rg.line(g1));
        let points: Vec<Uv> = (lu..=ru).rev().map(|i| [grid.u(i), grid.v(gv)]).collect();
        let right_start = match up_left {
            Corner::Right(i) => i + 1,
            _ => rs,
        };
        let right_end = match up_right {
            Corner::Right(i) => i,
            _ => rs - 1,
        };
        let mut actual_right: Vec<Uv> = (right_start..=right_end).map(|i| at(right, i)).collect();
        actual_right.extend_from_slice(&points);
        let left_end = match up_left {
            Corner::Left(i) => i,
            _ => ls - 1,
        };
        let left_start = match up_right {
            Corner::Left(i) => i + 1,
            _ => ls,
        };
        let actual_top = match (up_left, up_right) {
            (Corner::Left(_), Corner::Left(j)) => at(left, j),
            (Corner::Right(i), _) => at(right, i),
            _ => top,
        };
        let actual_bot = points.last().copied().unwrap_or_default();
        let n = last(&actual_right);
        if at(left, left_end)[1] == actual_bot[1] {
            self.top_simple_opt(
                gv,
                actual_top,
                at(left, left_end),
                [left_start, left_end - 1],
                &actual_right,
                [0, n],
            );
        } else {
            self.top_simple_opt(
                gv,
                actual_top,
                actual_bot,
                [left_start, left_end],
                &actual_right,
                [0, n - 1],
            );
        }
    }

    /// SGI's `sampleCompTopSimpleOpt`: splits the corner along the grid
    /// lines above where the two chains allow a diagonal.
    fn top_simple_opt(
        &mut self,
        mut gv: isize,
        top: Uv,
        mut bot: Uv,
        [ic, mut ie]: [isize; 2],
        dec: &[Uv],
        [dc, mut de]: [isize; 2],
    ) {
        let (inc, grid) = (self.c.left, self.lgc.grid);
        loop {
            let beyond = gv + 1 >= grid.v.len() as isize;
            if gv <= 0 || de < dc || ie < ic || beyond || grid.v(gv + 1) >= top[1] {
                mono_rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, self.out);
                return;
            }
            let current = grid.v(gv + 1);
            if !(at(inc, ie)[1] <= current && at(dec, de)[1] < current) {
                gv += 1;
                continue;
            }
            let mut i = ie;
            while i >= ic && at(inc, i)[1] <= current {
                i -= 1;
            }
            i += 1;
            let mut j = de;
            while j >= dc && at(dec, j)[1] < current {
                j -= 1;
            }
            j += 1;
            if at(inc, i)[1] <= at(dec, j)[1] {
                let mut k = j;
                while k <= de && at(dec, k)[1] >= at(inc, i)[1] {
                    k += 1;
                }
                let mut best = j;
                let mut min = (at(inc, i)[0] - at(dec, j)[0]).abs();
                for l in j + 1..k {
                    let d = (at(inc, i)[0] - at(dec, l)[0]).abs();
                    if d <= min {
                        min = d;
                        best = l;
                    }
                }
                mono_rec_gen_opt(at(dec, best), bot, inc, i, ie, dec, best + 1, de, self.out);
                bot = at(inc, i);
                ie = i - 1;
                de = best;
            } else {
                let mut k = i;
                while k <= ie && at(inc, k)[1] > at(dec, j)[1] {
                    k += 1;
                }
                let mut best = i;
                let mut min = (at(inc, i)[0] - at(dec, j)[0]).abs();
                for l in i + 1..k {
                    let d = (at(inc, l)[0] - at(dec, j)[0]).abs();
                    if d <= min {
                        min = d;
                        best = l;
                    }
                }
                mono_rec_gen_opt(at(inc, best), bot, inc, best + 1, ie, dec, j, de, self.out);
                bot = at(dec, j);
                ie = best;
                de = j - 1;
            }
            gv += 1;
        }
    }

    /// SGI's `sampleCompBot`.
    fn comp_bot(&mut self, bot: Uv, le: isize, re: isize, g2: isize, down_left: Corner, down_right: Corner) {
        let (left, right, lg, rg) = (self.c.left, self.c.right, self.lgc, self.rgc);
        let grid = lg.grid;
        let (gv, lu, ru) = (lg.vline(g2), lg.line(g2), rg.line(g2));
        match (down_left, down_right) {
            (Corner::End, Corner::End) => grid.fan_with_point(gv, lu, ru, bot, self.out),
            (Corner::End | Corner::Right(_), _) => {
                let (temp_bot, end) = match down_left {
                    Corner::Right(i) => (at(right, i), i - 1),
                    _ => (bot, re),
                };
                self.bot_right_with_grid_line(temp_bot, end, down_right.index(), gv, lu, ru);
            }
            (_, Corner::End | Corner::Left(_)) => {
                let (temp_bot, end) = match down_right {
                    Corner::Left(i) => (at(left, i), i - 1),
                    _ => (bot, le),
                };
                self.bot_left_with_grid_line(temp_bot, end, down_left.index(), gv, lu, ru);
            }
            _ => self.comp_bot_simple(bot, le, re, g2, down_left, down_right),
        }
    }

    /// SGI's `sampleBotRightWithGridLine`.
    fn bot_right_with_grid_line(&mut self, bot: Uv, re: isize, corner: isize, gv: isize, lu: isize, ru: isize) {
        let (right, grid) = (self.c.right, self.lgc.grid);
        if re < corner {
            grid.fan_with_point(gv, lu, ru, bot, self.out);
            return;
        }
        let u = grid.u(ru);
        let mut pass = corner;
        while pass <= re && at(right, pass)[0] > u {
            pass += 1;
        }
        let mut mono = 0;
        if pass <= re {
            mono = pass;
            while mono < re && at(right, mono + 1)[0] < at(right, mono)[0] {
                mono += 1;
            }
        }
        if pass > corner {
            let temp_bot = if pass <= re { at(right, pass) } else { bot };
            let temp_top = [grid.u(ru), grid.v(gv)];
            mono2(temp_top, temp_bot, right, corner, pass - 1, false, self.out);
        }
        if pass <= re {
            let mut optimize = bot[0] > grid.u(lu);
            if optimize {
                optimize = !(mono..=re).any(|i| at(right, i)[0] <= bot[0]);
            }
            let from = if optimize {
                let mut mid = lu;
                while mid <= ru && grid.u(mid) <= bot[0] {
                    mid += 1;
                }
                mid -= 1;
                grid.fan_with_point(gv, lu, mid, bot, self.out);
                mid
            } else {
                lu
            };
            strip_of_fan(right, mono, pass, grid, gv, from, ru, true, true, self.out);
            let temp_top = [grid.u(from), grid.v(gv)];
            mono2(temp_top, bot, right, mono, re, false, self.out);
        } else {
            grid.fan_with_point(gv, lu, ru, bot, self.out);
        }
    }

    /// SGI's `sampleBotLeftWithGridLine`.
    fn bot_left_with_grid_line(&mut self, bot: Uv, le: isize, corner: isize, gv: isize, lu: isize, ru: isize) {
        let (left, grid) = (self.c.left, self.lgc.grid);
        if le < corner {
            grid.fan_with_point(gv, lu, ru, bot, self.out);
            return;
        }
        let u = grid.u(lu);
        let mut pass = corner;
        while pass <= le && at(left, pass)[0] < u {
            pass += 1;
        }
        let mut mono = 0;
        if pass <= le {
            mono = pass;
            while mono < le && at(left, mono + 1)[0] > at(left, mono)[0] {
                mono += 1;
            }
        }
        if pass > corner {
            let temp_bot = if pass <= le { at(left, pass) } else { bot };
            let temp_top = [grid.u(lu), grid.v(gv)];
            mono2(temp_top, temp_bot, left, corner, pass - 1, true, self.out);
        }
        if pass <= le {
            strip_of_fan(left, mono, pass, grid, gv, lu, ru, true, false, self.out);
            let temp_top = [grid.u(ru), grid.v(gv)];
            mono2(temp_top, bot, left, mono, le, true, self.out);
        } else {
            grid.fan_with_point(gv, lu, ru, bot, self.out);
        }
    }

    /// SGI's `sampleCompBotSimple`.
    fn comp_bot_simple(&mut self, bot: Uv, le: isize, re: isize, g2: isize, down_left: Corner, down_right: Corner) {
        let (left, right, lg, rg) = (self.c.left, self.c.right, self.lgc, self.rgc);
        let grid = lg.grid;
        let (gv, lu, ru) = (lg.vline(g2), lg.line(g2), rg.line(g2));
        let points: Vec<Uv> = (lu..=ru).rev().map(|i| [grid.u(i), grid.v(gv)]).collect();
        let left_end = match down_right {
            Corner::Left(i) => i - 1,
            _ => le,
        };
        let left_start = match down_left {
            Corner::Left(i) => i,
            _ => le + 1,
        };
        let mut actual_left = points.clone();
        actual_left.extend((left_start..=left_end).map(|i| at(left, i)));
        let right_start = match down_right {
            Corner::Right(i) => i,
            _ => re + 1,
        };
        let right_end = match down_left {
            Corner::Right(i) => i - 1,
            _ => re,
        };
        let actual_bot = match (down_right, down_left) {
            (Corner::Right(_), Corner::Right(i)) => at(right, i),
            (Corner::Left(i), _) => at(left, i),
            _ => bot,
        };
        let actual_top = points.first().copied().unwrap_or_default();
        let n = last(&actual_left);
        if at(right, right_start)[1] == actual_top[1] {
            mono_rec_gen_opt(
                at(right, right_start),
                actual_bot,
                &actual_left,
                0,
                n,
                right,
                right_start + 1,
                right_end,
                self.out,
            );
        } else {
            mono_rec_gen_opt(
                actual_top,
                actual_bot,
                &actual_left,
                1,
                n,
                right,
                right_start,
                right_end,
                self.out,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_convex_chain_fans_from_its_new_vertex() {
        let mut out = Fans::default();
        let mut r = Reflex::new(true);
        for p in [[0.0, 1.0], [-0.5, 0.5], [0.0, 0.0]] {
            r.push(p, &mut out);
        }
        assert_eq!(out.fans, vec![vec![[0.0, 0.0], [0.0, 1.0], [-0.5, 0.5]]]);
    }

    #[test]
    fn a_diamond_has_whole_cells_and_fans_round_them() {
        let ring = [[0.5, 0.1], [0.9, 0.45], [0.55, 0.9], [0.15, 0.5]];
        let poly = polygon_of(&ring);
        let grid = Grid::new(7, 5, [0.15, 0.9], [0.1, 0.9]);
        let (fans, blocks) = sample(&poly, &grid, [false, false]).expect("a grid");
        assert_eq!(blocks.len(), 1);
        assert!(fans.fans.len() > 4, "{fans:?}");
    }

    /// Random star-shaped loops (monotone or not, some with repeated or
    /// collinear points) over random grids: every run ends, and every
    /// vertex drawn is a loop or grid point inside the loop's box.
    #[test]
    fn any_loop_ends_inside_its_box() {
        let mut seed = 12345u32;
        let mut rnd = move || {
            seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12345);
            (seed >> 8) as f32 / (1u32 << 24) as f32
        };
        for case in 0..400 {
            let n = 3 + (rnd() * 12.0) as usize;
            let mut angles: Vec<f32> = (0..n).map(|_| rnd() * std::f32::consts::TAU).collect();
            angles.sort_by(f32::total_cmp);
            let mut ring: Vec<Uv> = angles
                .iter()
                .map(|a| {
                    let r = 0.05 + 0.4 * rnd();
                    let p = [0.5 + r * a.cos(), 0.5 + r * a.sin()];
                    // Some points snapped to a coarse lattice: repeats,
                    // horizontal and vertical edges.
                    if case % 3 == 0 {
                        p.map(|x| (x * 8.0).round() / 8.0)
                    } else {
                        p
                    }
                })
                .collect();
            ring.dedup();
            if ring.len() < 3 {
                continue;
            }
            let (mut lo, mut hi) = (ring[0], ring[0]);
            for p in &ring {
                for k in 0..2 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            if lo[0] == hi[0] || lo[1] == hi[1] {
                continue;
            }
            let grid = Grid::new(
                2 + (rnd() * 30.0) as usize,
                2 + (rnd() * 30.0) as usize,
                [lo[0], hi[0]],
                [lo[1], hi[1]],
            );
            let linear = [case % 5 == 1, case % 7 == 2];
            let Some((fans, blocks)) = sample(&polygon_of(&ring), &grid, linear) else {
                continue;
            };
            for p in fans.fans.iter().flatten() {
                let inside = (0..2).all(|k| p[k] >= lo[k] - 1e-5 && p[k] <= hi[k] + 1e-5);
                assert!(inside, "case {case}: {p:?} outside {lo:?}..{hi:?}");
            }
            for b in &blocks {
                assert!(b.left.len() == b.right.len(), "case {case}");
            }
        }
    }
}
