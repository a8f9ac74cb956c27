//! Trimming arcs in SGI's bins and the cuts its subdivider makes through
//! them (`Bin`, `Arc`, `Subdivider::split`): a bin is a stack of arcs
//! (the last added first), each arc a polyline linked to the arcs before
//! and after it in its loop. Cutting a bin along an iso-line `param` =
//! `value` sorts its arcs to the two sides, cuts the arcs that cross the
//! line (a degenerate triangle for each cut edge, when asked), and closes
//! each side's loops with new arcs along the line. The order of every step
//! is SGI's, since it decides which loop and which arc each region's
//! triangulation starts from.

use super::slicer::Uv;

/// SGI's error for arcs that do not cross a cut line the way its
/// classification expects (user error or undersampling).
pub const BAD_CROSSING: u32 = 28;
/// SGI's error for an odd number of arcs meeting a cut line.
pub const ODD_CROSSINGS: u32 = 29;
/// Not a NURBS error: the cuts made more points than softgl allows
/// ([`POINT_BUDGET`]); reported as `GLU_OUT_OF_MEMORY`.
pub const TOO_MANY_POINTS: u32 = 0;
/// The most points the arcs of one surface may hold (pathological loops
/// cut many times cannot grow without bound).
const POINT_BUDGET: usize = 1 << 24;

/// Which side of a patch a line arc made by a cut runs along (SGI samples
/// it later at that side's step when it was made as a Bezier line).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Side {
    Bottom,
    Right,
    Top,
    Left,
}

#[derive(Clone, Debug)]
struct Arc {
    pts: Vec<Uv>,
    prev: usize,
    next: usize,
    /// The next arc in the bin holding this one.
    link: Option<usize>,
    mark: bool,
    /// Whether the arc's tail (rather than its head) is on the last cut line.
    itail: bool,
    /// A two-point line still to be sampled along `Side`.
    bezier: Option<Side>,
}

/// A stack of arcs (SGI's `Bin`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Bin {
    head: Option<usize>,
}

impl Bin {
    pub fn is_empty(&self) -> bool {
        self.head.is_none()
    }
}

/// How new arcs along a cut line are made: as Bezier lines sampled later
/// (the breakpoint and subdivision cuts), or sampled now at the interior
/// steps (`[t step, s step]`, the monotone cuts).
#[derive(Clone, Copy, Debug)]
pub enum Joins {
    Bezier,
    Sampled([f32; 2]),
}

/// Every arc of a surface's trimming loops.
#[derive(Debug, Default)]
pub struct Arcs {
    arcs: Vec<Arc>,
    /// Whether cuts through arcs draw their degenerate triangles.
    pub show_degenerate: bool,
    /// The degenerate triangles of the last cuts, in order.
    pub triangles: Vec<[Uv; 3]>,
    /// The points the cuts have made so far.
    made: usize,
}

/// SGI's `steps_function`: at least one step, 1 + ⌊length / rate⌋.
fn steps(length: f32, rate: f32) -> usize {
    let n = 1.0 + (length / rate).trunc();
    if n.is_nan() {
        1
    } else {
        n.clamp(1.0, super::MAX_STEPS) as usize
    }
}

/// The values of a line from `lo` up to `hi` in `n` steps, accumulated from
/// `lo` in single precision, the last exact (SGI's `pwl_right`/`pwl_bottom`;
/// `pwl_left`/`pwl_top` give the same values in reverse).
fn accumulate(lo: f32, hi: f32, rate: f32) -> Vec<f32> {
    let n = steps(hi - lo, rate);
    let step = (hi - lo) / n as f32;
    let mut x = lo;
    let mut out = Vec::with_capacity(n + 1);
    for _ in 0..n {
        out.push(x);
        x += step;
    }
    out.push(hi);
    out
}

/// A sampled line along `side` at `fixed`, from `from` to `to`.
fn side_line(side: Side, fixed: f32, from: f32, to: f32, rate: f32) -> Vec<Uv> {
    let ascending = matches!(side, Side::Right | Side::Bottom);
    let mut values = if ascending {
        accumulate(from, to, rate)
    } else {
        accumulate(to, from, rate)
    };
    if !ascending {
        values.reverse();
    }
    let vertical = matches!(side, Side::Right | Side::Left);
    values
        .into_iter()
        .map(|x| if vertical { [fixed, x] } else { [x, fixed] })
        .collect()
}

/// SGI's `area`: twice the signed area of the triangle abc.
pub fn area(a: Uv, b: Uv, c: Uv) -> f32 {
    (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
}

/// SGI's `det3` orientation test: 1 counter-clockwise, 0 clockwise, -1
/// too close to call.
fn ccw(a: Uv, b: Uv, c: Uv) -> i32 {
    let d = a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]);
    if d.abs() < 0.0001 {
        -1
    } else if d < 0.0 {
        0
    } else {
        1
    }
}

/// SGI's `Subdivider::bbox` on one coordinate: where `c` lies against the
/// span from `a` to `b` (-1 on `a`'s side, 1 on `b`'s, 0 inside).
fn bbox(a: f32, b: f32, c: f32) -> i32 {
    if a < b {
        if c <= a {
            -1
        } else if b <= c {
            1
        } else {
            0
        }
    } else if a > b {
        if c >= a {
            1
        } else if b >= c {
            -1
        } else {
            0
        }
    } else if c > a {
        1
    } else if b > c {
        -1
    } else {
        0
    }
}

impl Arcs {
    /// The trimming loops (each a list of arcs in loop order) and the
    /// order the initial bin holds their arcs in (head first).
    pub fn new(loops: &[Vec<Vec<Uv>>], order: &[(usize, usize)]) -> (Arcs, Bin) {
        let mut arcs = Arcs::default();
        let mut first = Vec::new();
        for l in loops {
            let base = arcs.arcs.len();
            first.push(base);
            let n = l.len();
            for (k, pts) in l.iter().enumerate() {
                arcs.arcs.push(Arc {
                    pts: pts.clone(),
                    prev: base + (k + n - 1) % n,
                    next: base + (k + 1) % n,
                    link: None,
                    mark: false,
                    itail: false,
                    bezier: None,
                });
            }
        }
        let mut bin = Bin::default();
        for &(l, k) in order.iter().rev() {
            if let Some(&base) = first.get(l) {
                arcs.add(&mut bin, base + k);
            }
        }
        (arcs, bin)
    }

    fn add(&mut self, bin: &mut Bin, a: usize) {
        self.arcs[a].link = bin.head;
        bin.head = Some(a);
    }

    fn remove(&mut self, bin: &mut Bin) -> Option<usize> {
        let a = bin.head?;
        bin.head = self.arcs[a].link;
        Some(a)
    }

    /// The bin's arcs, head first (bounded by the arc count, so that a
    /// damaged list cannot loop).
    pub fn list(&self, bin: &Bin) -> Vec<usize> {
        let mut out = Vec::new();
        let mut at = bin.head;
        while let Some(a) = at {
            if out.len() > self.arcs.len() {
                break;
            }
            out.push(a);
            at = self.arcs[a].link;
        }
        out
    }

    fn tail(&self, a: usize) -> Uv {
        self.arcs[a].pts.first().copied().unwrap_or_default()
    }

    /// SGI's head of an arc: the tail of the next one.
    fn head(&self, a: usize) -> Uv {
        self.tail(self.arcs[a].next)
    }

    pub fn points(&self, a: usize) -> &[Uv] {
        &self.arcs[a].pts
    }

    #[cfg(test)]
    fn next(&self, a: usize) -> usize {
        self.arcs[a].next
    }

    /// SGI's `Bin::adopt`: each arc of the bin goes into the bin of the
    /// first arc after it in its loop that is not in this bin (right after
    /// that arc), or is dropped.
    pub fn adopt(&mut self, bin: &mut Bin) {
        for a in self.list(bin) {
            self.arcs[a].mark = true;
        }
        while let Some(orphan) = self.remove(bin) {
            let mut parent = self.arcs[orphan].next;
            let mut guard = 0;
            while parent != orphan && guard <= self.arcs.len() {
                if !self.arcs[parent].mark {
                    self.arcs[orphan].link = self.arcs[parent].link;
                    self.arcs[parent].link = Some(orphan);
                    self.arcs[orphan].mark = false;
                    break;
                }
                parent = self.arcs[parent].next;
                guard += 1;
            }
        }
    }

    /// The loops of a bin as SGI's `render` meets them: from the first
    /// arc of each loop the bin holds, each loop's arcs in loop order.
    pub fn loops(&mut self, bin: &Bin) -> Vec<Vec<usize>> {
        let list = self.list(bin);
        for &a in &list {
            self.arcs[a].mark = true;
        }
        let mut out = Vec::new();
        for &a in &list {
            if !self.arcs[a].mark {
                continue;
            }
            let mut l = Vec::new();
            let mut at = a;
            loop {
                self.arcs[at].mark = false;
                l.push(at);
                at = self.arcs[at].next;
                if at == a || l.len() > self.arcs.len() {
                    break;
                }
            }
            out.push(l);
        }
        out
    }

    /// The arcs as SGI's `outline` draws them (`GLU_OUTLINE_PATCH`): loop
    /// by loop in bin order, each loop walked backwards from the first of
    /// its arcs the bin holds.
    pub fn outline(&mut self, bin: &Bin) -> Vec<usize> {
        let list = self.list(bin);
        for &a in &list {
            self.arcs[a].mark = true;
        }
        let mut out = Vec::new();
        for &a in &list {
            if !self.arcs[a].mark {
                continue;
            }
            let mut at = a;
            loop {
                out.push(at);
                self.arcs[at].mark = false;
                at = self.arcs[at].prev;
                if at == a || out.len() > self.arcs.len() {
                    break;
                }
            }
        }
        out
    }

    /// Samples the bin's Bezier lines at the patch's side steps
    /// (`Subdivider::tessellate`; `side[0]`: s steps along the bottom and
    /// the top, `side[1]`: t steps along the left and the right).
    pub fn tessellate(&mut self, bin: &Bin, side: [[f32; 2]; 2]) {
        for a in self.list(bin) {
            let Some(s) = self.arcs[a].bezier.take() else {
                continue;
            };
            let (p, q) = (self.tail_own(a), self.last(a));
            self.arcs[a].pts = match s {
                Side::Left => side_line(s, p[0], p[1], q[1], side[1][0]),
                Side::Right => side_line(s, p[0], p[1], q[1], side[1][1]),
                Side::Top => side_line(s, p[1], p[0], q[0], side[0][1]),
                Side::Bottom => side_line(s, p[1], p[0], q[0], side[0][0]),
            };
        }
    }

    fn tail_own(&self, a: usize) -> Uv {
        self.tail(a)
    }

    fn last(&self, a: usize) -> Uv {
        self.arcs[a].pts.last().copied().unwrap_or_default()
    }

    /// SGI's `ccwTurn_sr`/`_sl`/`_tr`/`_tl`: whether the loop turns
    /// counter-clockwise from `j1` into `j2` where both meet the line of
    /// constant `p`, the arcs leaving it towards larger (`up`) or smaller
    /// values of `p`.
    fn ccw_turn(&self, j1: usize, j2: usize, p: usize, up: bool) -> Result<bool, u32> {
        let (a, b) = (&self.arcs[j1].pts, &self.arcs[j2].pts);
        if a.len() < 2 || b.len() < 2 {
            return Ok(false);
        }
        let q = 1 - p;
        // The comparisons' answers flip with the axis and the direction
        // (the orientation test's do not).
        let f = |x: bool| x ^ (p == 1) ^ !up;
        let (mut i1, mut i2) = (a.len() - 1, 0usize);
        let (last1, last2) = (0usize, b.len() - 1);
        let (mut v1, mut v2) = (a[i1], b[i2]);
        let (mut n1, mut n2) = (a[i1 - 1], b[i2 + 1]);
        if v1[p] == n1[p] && v2[p] == n2[p] {
            return Ok(false);
        }
        let wrong = if up {
            n2[p] < v2[p] || n1[p] < v1[p]
        } else {
            n2[p] > v2[p] || n1[p] > v1[p]
        };
        if wrong {
            return Err(BAD_CROSSING);
        }
        if v1[q] < v2[q] {
            return Ok(f(false));
        } else if v1[q] > v2[q] {
            return Ok(f(true));
        }
        // Walk along both arcs until they part.
        for _ in 0..a.len() + b.len() + 2 {
            let first_behind = if up { n1[p] < n2[p] } else { n1[p] > n2[p] };
            let second_behind = if up { n1[p] > n2[p] } else { n1[p] < n2[p] };
            let mut advance1 = false;
            let mut advance2 = false;
            if first_behind {
                let side = if up {
                    bbox(v2[q], n2[q], n1[q])
                } else {
                    bbox(n2[q], v2[q], n1[q])
                };
                match side {
                    -1 => return Ok(f(false)),
                    1 => return Ok(f(true)),
                    _ => match ccw(n1, v2, n2) {
                        -1 => advance1 = true,
                        s => return Ok(s == 1),
                    },
                }
            } else if second_behind {
                let side = if up {
                    bbox(v1[q], n1[q], n2[q])
                } else {
                    bbox(n1[q], v1[q], n2[q])
                };
                match side {
                    -1 => return Ok(f(true)),
                    1 => return Ok(f(false)),
                    _ => match ccw(n1, v1, n2) {
                        -1 => advance2 = true,
                        s => return Ok(s == 1),
                    },
                }
            } else if n1[q] < n2[q] {
                return Ok(f(false));
            } else if n1[q] > n2[q] {
                return Ok(f(true));
            } else {
                advance2 = true;
            }
            if advance1 {
                i1 -= 1;
                v1 = a[i1];
                if i1 == last1 {
                    return Ok(false);
                }
                n1 = a[i1 - 1];
            }
            if advance2 {
                i2 += 1;
                v2 = b[i2];
                if i2 == last2 {
                    return Ok(false);
                }
                n2 = b[i2 + 1];
            }
        }
        Ok(false)
    }

    /// SGI's `arc_split` (its current version): cuts an arc crossing the
    /// line into two at the line, the second linked after the first.
    fn arc_split(&mut self, a: usize, param: usize, value: f32, increasing: bool) {
        let pts = self.arcs[a].pts.clone();
        let n = pts.len();
        if n < 2 {
            return;
        }
        // Binary search for the crossing (SGI's `pwlarc_intersect`): `lo`
        // ends on the vertex below the line, `hi` above it.
        let (mut lo, mut hi) = if increasing { (0, n - 1) } else { (n - 1, 0) };
        let mut on_vertex = None;
        while lo.abs_diff(hi) > 1 {
            let mid = (lo + hi) / 2;
            if pts[mid][param] > value {
                hi = mid;
            } else if pts[mid][param] < value {
                lo = mid;
            } else {
                on_vertex = Some(mid);
                break;
            }
        }
        let (first, second) = if let Some(k) = on_vertex {
            (pts[..=k].to_vec(), pts[k..].to_vec())
        } else {
            let (i, j) = if increasing { (hi, lo) } else { (lo, hi) };
            let (l, r) = (pts[lo], pts[hi]);
            let mut new = [0.0; 2];
            new[param] = value;
            let o = 1 - param;
            new[o] = if l[o] != r[o] {
                let ratio = (value - l[param]) / (r[param] - l[param]);
                l[o] + ratio * (r[o] - l[o])
            } else {
                l[o]
            };
            if self.show_degenerate {
                self.triangles.push([pts[i], new, pts[j]]);
            }
            let mut first = pts[..=j].to_vec();
            first.push(new);
            let mut second = vec![new];
            second.extend_from_slice(&pts[i..]);
            (first, second)
        };
        self.made += first.len() + second.len();
        let b = self.arcs.len();
        let next = self.arcs[a].next;
        let mut arc = self.arcs[a].clone();
        arc.pts = second;
        arc.prev = a;
        arc.next = next;
        arc.link = None;
        self.arcs.push(arc);
        self.arcs[a].pts = first;
        self.arcs[next].prev = b;
        self.arcs[a].next = b;
    }

    /// SGI's `partition`: the bin's arcs to the left and right of the
    /// line, the ones ending on it sorted by their neighbours into the two
    /// sides or the intersections, the ones lying on it into `unknown`.
    fn partition(&mut self, bin: &mut Bin, param: usize, value: f32) -> Result<[Bin; 4], u32> {
        let (mut left, mut right, mut unknown) = (Bin::default(), Bin::default(), Bin::default());
        let (mut head_left, mut head_right, mut tail_left, mut tail_right) =
            (Bin::default(), Bin::default(), Bin::default(), Bin::default());
        while let Some(a) = self.remove(bin) {
            let td = self.tail(a)[param] - value;
            let hd = self.head(a)[param] - value;
            if td > 0.0 {
                if hd > 0.0 {
                    self.add(&mut right, a);
                } else if hd == 0.0 {
                    self.add(&mut tail_right, a);
                } else {
                    self.arc_split(a, param, value, false);
                    self.add(&mut tail_right, a);
                    let n = self.arcs[a].next;
                    self.add(&mut head_left, n);
                }
            } else if td == 0.0 {
                if hd > 0.0 {
                    self.add(&mut head_right, a);
                } else if hd == 0.0 {
                    self.add(&mut unknown, a);
                } else {
                    self.add(&mut head_left, a);
                }
            } else if hd > 0.0 {
                self.arc_split(a, param, value, true);
                self.add(&mut tail_left, a);
                let n = self.arcs[a].next;
                self.add(&mut head_right, n);
            } else if hd == 0.0 {
                self.add(&mut tail_left, a);
            } else {
                self.add(&mut left, a);
            }
        }
        let mut crossings = Bin::default();
        self.classify(&mut head_left, &mut crossings, &mut left, param, value, Class::HeadLeft)?;
        self.classify(&mut tail_left, &mut crossings, &mut left, param, value, Class::TailLeft)?;
        self.classify(
            &mut head_right,
            &mut crossings,
            &mut right,
            param,
            value,
            Class::HeadRight,
        )?;
        self.classify(
            &mut tail_right,
            &mut crossings,
            &mut right,
            param,
            value,
            Class::TailRight,
        )?;
        Ok([left, crossings, right, unknown])
    }

    /// SGI's `classify_headonleft_s` … `classify_tailonright_t`: an arc with
    /// one end on the line goes to `out` (its side) or `within` (the arcs
    /// the new line arcs will join), by how the loop turns there.
    fn classify(
        &mut self,
        bin: &mut Bin,
        within: &mut Bin,
        out: &mut Bin,
        param: usize,
        value: f32,
        class: Class,
    ) -> Result<(), u32> {
        let q = 1 - param;
        while let Some(j) = self.remove(bin) {
            let head_on_line = matches!(class, Class::TailLeft | Class::TailRight);
            self.arcs[j].itail = !head_on_line;
            // The neighbour across the line's end point.
            let other = if head_on_line {
                self.arcs[j].next
            } else {
                self.arcs[j].prev
            };
            let diff = if head_on_line {
                self.head(other)[param] - value
            } else {
                self.tail(other)[param] - value
            };
            let (first, second) = if head_on_line { (j, other) } else { (other, j) };
            let going_down = self.tail(other)[q] > self.head(other)[q];
            let inside = match class {
                Class::TailLeft => {
                    if diff > 0.0 {
                        true
                    } else if diff < 0.0 {
                        !self.ccw_turn(first, second, param, false)?
                    } else {
                        going_down ^ (param == 1)
                    }
                }
                Class::HeadLeft => {
                    if diff > 0.0 {
                        false
                    } else if diff < 0.0 {
                        !self.ccw_turn(first, second, param, false)?
                    } else {
                        going_down ^ (param == 1)
                    }
                }
                Class::TailRight => {
                    if diff > 0.0 {
                        !self.ccw_turn(first, second, param, true)?
                    } else if diff < 0.0 {
                        true
                    } else {
                        !going_down ^ (param == 1)
                    }
                }
                Class::HeadRight => {
                    if diff > 0.0 {
                        !self.ccw_turn(first, second, param, true)?
                    } else if diff < 0.0 {
                        false
                    } else {
                        !going_down ^ (param == 1)
                    }
                }
            };
            if inside {
                self.add(within, j);
            } else {
                self.add(out, j);
            }
        }
        Ok(())
    }

    /// SGI's `ArcSdirSorter`/`ArcTdirSorter` comparison of two arcs meeting
    /// the line: by the other coordinate where they meet it (increasing
    /// for an s line, decreasing for a t line), ties by how they turn.
    fn compare(&self, j1: usize, j2: usize, param: usize) -> Result<i32, u32> {
        let q = 1 - param;
        let at = |j: usize| {
            let a = &self.arcs[j];
            if a.itail { a.pts.first() } else { a.pts.last() }
                .copied()
                .unwrap_or_default()
        };
        let diff = at(j1)[q] - at(j2)[q];
        let sign = if param == 0 { 1 } else { -1 };
        if diff < 0.0 {
            return Ok(-sign);
        } else if diff > 0.0 {
            return Ok(sign);
        }
        let pick = |x: bool| if x { 1 } else { -1 };
        Ok(if self.arcs[j1].itail {
            if self.tail(j2)[param] < self.tail(j1)[param] {
                pick(self.ccw_turn(j2, j1, param, false)?)
            } else {
                -pick(self.ccw_turn(j2, j1, param, true)?)
            }
        } else if self.head(j2)[param] < self.head(j1)[param] {
            -pick(self.ccw_turn(j1, j2, param, false)?)
        } else {
            pick(self.ccw_turn(j1, j2, param, true)?)
        })
    }

    /// SGI's `link`: the new arcs `up` and `down` join the loops at `j1`
    /// and `j2`.
    fn link(&mut self, j1: usize, j2: usize, up: usize, down: usize) {
        let (p1, p2) = (self.arcs[j1].prev, self.arcs[j2].prev);
        self.arcs[up].next = j2;
        self.arcs[down].next = j1;
        self.arcs[up].prev = p1;
        self.arcs[down].prev = p2;
        self.arcs[j1].prev = down;
        self.arcs[j2].prev = up;
        self.arcs[p2].next = down;
        self.arcs[p1].next = up;
    }

    /// SGI's `simple_link`: `j1` and `j2` meet on the line; swap their
    /// predecessors.
    fn simple_link(&mut self, j1: usize, j2: usize) {
        let tmp = self.arcs[j2].prev;
        self.arcs[j2].prev = self.arcs[j1].prev;
        self.arcs[j1].prev = tmp;
        let (p2, p1) = (self.arcs[j2].prev, self.arcs[j1].prev);
        self.arcs[p2].next = j2;
        self.arcs[p1].next = j1;
    }

    fn new_arc(&mut self, pts: Vec<Uv>, bezier: Option<Side>) -> usize {
        self.made += pts.len();
        self.arcs.push(Arc {
            pts,
            prev: 0,
            next: 0,
            link: None,
            mark: false,
            itail: false,
            bezier,
        });
        self.arcs.len() - 1
    }

    /// SGI's `join_s`/`join_t`: a pair of opposite arcs along the line
    /// between the crossings `j1` and `j2`, one into each side's bin.
    fn join(&mut self, lower: &mut Bin, upper: &mut Bin, j1: usize, j2: usize, param: usize, joins: Joins) {
        let j1 = if self.arcs[j1].itail { j1 } else { self.arcs[j1].next };
        let j2 = if self.arcs[j2].itail { j2 } else { self.arcs[j2].next };
        let (a, b) = (self.tail(j1), self.tail(j2));
        let q = 1 - param;
        if a[q] == b[q] {
            self.simple_link(j1, j2);
            return;
        }
        // Along an s line: up (right side) from a to b and back down (left);
        // along a t line: leftwards (top side) from a to b and back (bottom).
        let (fwd, back) = if param == 0 {
            (Side::Right, Side::Left)
        } else {
            (Side::Top, Side::Bottom)
        };
        let make = |side: Side, from: f32, to: f32, fixed: f32| -> (Vec<Uv>, Option<Side>) {
            match joins {
                Joins::Bezier => {
                    let p = |x: f32| if param == 0 { [fixed, x] } else { [x, fixed] };
                    (vec![p(from), p(to)], Some(side))
                }
                Joins::Sampled(step) => (side_line(side, fixed, from, to, step[param]), None),
            }
        };
        let fixed = a[param];
        let (p, bz) = make(fwd, a[q], b[q], fixed);
        let up = self.new_arc(p, bz);
        let (p, bz) = make(back, b[q], a[q], fixed);
        let down = self.new_arc(p, bz);
        self.link(j1, j2, up, down);
        self.add(lower, up);
        self.add(upper, down);
    }

    /// SGI's `Subdivider::split`: the bin cut along `param` = `value` into
    /// the arcs below and above the line.
    pub fn split(&mut self, mut bin: Bin, param: usize, value: f32, joins: Joins) -> Result<(Bin, Bin), u32> {
        let [mut left, mut crossings, mut right, mut unknown] = self.partition(&mut bin, param, value)?;
        let mut list = Vec::new();
        while let Some(a) = self.remove(&mut crossings) {
            list.push(a);
        }
        if list.len() % 2 == 1 {
            return Err(ODD_CROSSINGS);
        }
        // An insertion sort: SGI's comparison is strict, so any sort gives
        // its order, and this one cannot fail on an inconsistent one.
        for k in 1..list.len() {
            let mut m = k;
            while m > 0 && self.compare(list[m - 1], list[m], param)? > 0 {
                list.swap(m - 1, m);
                m -= 1;
            }
        }
        for pair in list.chunks(2) {
            let (j1, j2) = (pair[0], pair[1]);
            // SGI's `check_s`/`check_t`: the pair must enter and leave.
            let enters = self.tail(j1)[param] < self.head(j1)[param];
            let leaves = self.tail(j2)[param] > self.head(j2)[param];
            if !enters || !leaves {
                return Err(BAD_CROSSING);
            }
        }
        for pair in list.chunks(2) {
            self.join(&mut left, &mut right, pair[0], pair[1], param, joins);
        }
        for &a in &list {
            if self.head(a)[param] <= value && self.tail(a)[param] <= value {
                self.add(&mut left, a);
            } else {
                self.add(&mut right, a);
            }
        }
        self.adopt(&mut unknown);
        if self.made > POINT_BUDGET {
            return Err(TOO_MANY_POINTS);
        }
        Ok((left, right))
    }

    /// SGI's `findIrregularS` (`param` 0) and `findIrregularT` (1): the
    /// values of `param` where the bin's loops turn clockwise at an
    /// extreme of the other coordinate, sorted, without repeats.
    pub fn irregular(&self, bin: &Bin, param: usize) -> Result<Vec<f32>, u32> {
        let mut out = Vec::new();
        for j in self.list(bin) {
            let prev = self.arcs[j].prev;
            let (mut a, b, mut c) = (self.tail(prev), self.tail(j), self.head(j));
            if param == 0 {
                if b[1] == a[1] && b[1] == c[1] {
                    continue;
                }
                if (b[1] <= a[1] && b[1] <= c[1]) || (b[1] >= a[1] && b[1] >= c[1]) {
                    // Two arcs alone make a loop: look at their inner points.
                    if a == c {
                        let (own, before) = (&self.arcs[j].pts, &self.arcs[prev].pts);
                        if own.len() > 2 {
                            c = own[own.len() - 2];
                        } else if before.len() > 2 {
                            a = before[before.len() - 2];
                        }
                    }
                    if area(a, b, c) < 0.0 {
                        out.push(b[0]);
                    }
                }
            } else {
                if b[0] == a[0] && b[0] == c[0] {
                    continue;
                }
                let low = b[0] <= a[0] && b[0] <= c[0];
                let high = b[0] >= a[0] && b[0] >= c[0];
                if !(low || high) || (a[1] != b[1] && b[1] != c[1]) {
                    continue;
                }
                if !self.ccw_turn(prev, j, 0, low)? {
                    out.push(b[1]);
                }
            }
        }
        out.sort_by(f32::total_cmp);
        out.dedup();
        Ok(out)
    }
}

#[derive(Clone, Copy)]
enum Class {
    HeadLeft,
    TailLeft,
    HeadRight,
    TailRight,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(lo: f32, hi: f32) -> Vec<Vec<Uv>> {
        vec![
            vec![[lo, lo], [hi, lo]],
            vec![[hi, lo], [hi, hi]],
            vec![[hi, hi], [lo, hi]],
            vec![[lo, hi], [lo, lo]],
        ]
    }

    #[test]
    fn a_cut_through_a_square_closes_both_halves() {
        let (mut arcs, bin) = Arcs::new(&[square(0.0, 1.0)], &[(0, 3), (0, 2), (0, 1), (0, 0)]);
        arcs.show_degenerate = true;
        let (left, right) = arcs.split(bin, 0, 0.25, Joins::Sampled([0.5, 0.5])).unwrap();
        assert_eq!(arcs.triangles.len(), 2);
        for (bin, range) in [(left, [0.0, 0.25]), (right, [0.25, 1.0])] {
            let loops = arcs.loops(&bin);
            assert_eq!(loops.len(), 1);
            for &a in &loops[0] {
                for p in arcs.points(a) {
                    assert!(range[0] <= p[0] && p[0] <= range[1], "{p:?} outside {range:?}");
                }
                // Each arc ends where the next starts.
                let n = arcs.next(a);
                assert_eq!(arcs.points(a).last(), arcs.points(n).first());
            }
        }
    }

    #[test]
    fn a_hole_turns_clockwise_at_its_extremes() {
        let hole: Vec<Vec<Uv>> = vec![
            vec![[0.3, 0.3], [0.3, 0.6]],
            vec![[0.3, 0.6], [0.6, 0.6]],
            vec![[0.6, 0.6], [0.6, 0.3]],
            vec![[0.6, 0.3], [0.3, 0.3]],
        ];
        let order = [(0, 0), (0, 1), (0, 2), (0, 3)];
        let (arcs, bin) = Arcs::new(&[hole], &order);
        assert_eq!(arcs.irregular(&bin, 0).unwrap(), vec![0.3, 0.6]);
        let (arcs, bin) = Arcs::new(&[square(0.0, 1.0)], &order);
        assert!(arcs.irregular(&bin, 0).unwrap().is_empty());
    }
}
