//! NURBS surfaces: Bezier patches, sampled on a grid per patch.
//!
//! Untrimmed surfaces are SGI's exactly: its domain-distance grid of quad
//! strips, or its sampled cells (`slicer.rs`). A trimmed cell with one
//! loop SGI does not cut is SGI's too (`monopoly.rs`, or the rectangle
//! case of `slicer.rs`). Other trimmed cells keep the grid cells inside
//! the trimming loops (sampled as SGI samples them, `trim.rs`) as quad
//! strips and hand the band between those cells and the loops to the GLU
//! tessellator (the shape is SGI's; its triangulation of them is not). `GLU_OUTLINE_PATCH` draws SGI's sampled
//! borders and trimming arcs.

use super::monopoly;
use super::sampling::{self, Matrix, Sampling};
use super::slicer;
use super::trim;
use super::{Kind, MAX_STEPS, Ranged, Sink, SurfaceMap, TrimPiece, breakpoint_intervals, bspline};
use crate::abi::gl::{GL_LINE_STRIP, GL_QUAD_STRIP, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES};
use crate::abi::glu::*;
use crate::abi::types::GLenum;
use crate::glu::tess::{self, Tessellator};

pub struct Settings<'a> {
    pub sampling: &'a Sampling,
    pub domain_rate: [f32; 2],
    pub display: GLenum,
    pub cull: Option<&'a Matrix>,
    /// In tessellator mode SGI hands the patches over last first.
    pub last_patch_first: bool,
}

/// One Bezier patch of a surface map.
#[derive(Clone, Debug)]
struct Patch {
    range: [[f32; 2]; 2],
    order: [usize; 2],
    dim: usize,
    rational: bool,
    /// s-major: `points[(i * t_order + j) * dim + c]`.
    points: Vec<f32>,
}

impl Ranged for bspline::Span {
    fn range(&self) -> [f32; 2] {
        [self.from, self.to]
    }
}

impl Patch {
    /// Every patch of a map, s outer.
    fn all(map: &SurfaceMap) -> Vec<Patch> {
        let dim = map.ty.dim;
        let [ns, nt] = [map.knots[0].len() - map.order[0], map.knots[1].len() - map.order[1]];
        let points: Vec<f64> = map.points.iter().map(|&p| f64::from(p)).collect();
        let s_spans = bspline::spans(&map.knots[0], map.order[0]);
        let t_spans = bspline::spans(&map.knots[1], map.order[1]);
        let mut out = Vec::new();
        for s in &s_spans {
            for t in &t_spans {
                // Along t for every s row (a row is then one point of
                // t_order × dim coordinates), then along s.
                let rows: Vec<f64> = (0..ns)
                    .flat_map(|i| {
                        let row = &points[i * nt * dim..(i + 1) * nt * dim];
                        bspline::bezier_points(&map.knots[1], map.order[1], row, dim, *t)
                    })
                    .collect();
                let wide = map.order[1] * dim;
                let patch = bspline::bezier_points(&map.knots[0], map.order[0], &rows, wide, *s);
                out.push(Patch {
                    range: [[s.from, s.to], [t.from, t.to]],
                    order: map.order,
                    dim,
                    rational: map.ty.rational,
                    points: patch.into_iter().map(|p| p as f32).collect(),
                });
            }
        }
        out
    }

    fn covers(&self, s: [f32; 2], t: [f32; 2]) -> bool {
        self.range[0][0] <= s[0] && s[1] <= self.range[0][1] && self.range[1][0] <= t[0] && t[1] <= self.range[1][1]
    }

    /// The value and its partial derivatives in u and v at (u, v).
    fn eval(&self, u: f32, v: f32, derivatives: bool) -> (Vec<f32>, Vec<f32>, Vec<f32>) {
        let [so, to] = self.order;
        let local = |x: f32, r: [f32; 2]| (x - r[0]) / (r[1] - r[0]);
        let (bu, du) = bspline::bernstein_with_derivative(so, local(u, self.range[0]));
        let (bv, dv) = bspline::bernstein_with_derivative(to, local(v, self.range[1]));
        let mut p = vec![0.0f32; self.dim];
        let mut pu = vec![0.0f32; self.dim];
        let mut pv = vec![0.0f32; self.dim];
        for c in 0..self.dim {
            for i in 0..so {
                let (mut row, mut row_dv) = (0.0f32, 0.0f32);
                for j in 0..to {
                    let x = self.points[(i * to + j) * self.dim + c];
                    row += bv[j] * x;
                    row_dv += dv[j] * x;
                }
                p[c] += bu[i] * row;
                if derivatives {
                    pu[c] += du[i] * row;
                    pv[c] += bu[i] * row_dv;
                }
            }
        }
        (p, pu, pv)
    }
}

/// The unit normal du × dv (left as is when zero).
fn normal(du: &[f32], dv: &[f32]) -> [f32; 3] {
    let n = [
        du[1] * dv[2] - du[2] * dv[1],
        du[2] * dv[0] - du[0] * dv[2],
        du[0] * dv[1] - du[1] * dv[0],
    ];
    let mag = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if mag > 0.0 { n.map(|x| x / mag) } else { n }
}

/// The derivatives of x/w, y/w, z/w from those of a homogeneous point.
fn first_partials(p: &[f32], d: &mut [f32]) {
    for c in 0..3 {
        d[c] = d[c] * p[3] - d[3] * p[c];
    }
}

const NEAR_ZERO: f32 = 0.000001;
const NUDGE: f32 = 0.001;

/// The maps of one patch interval, with what is to be sent.
struct PatchMaps<'a> {
    vertex: &'a Patch,
    normal: Option<&'a Patch>,
    color: Option<&'a Patch>,
    tex: Option<&'a Patch>,
    auto_normal: bool,
}

impl PatchMaps<'_> {
    /// Sends one surface point as SGI's evaluator does.
    fn emit(&self, sink: &mut dyn Sink, u: f32, v: f32) {
        if let Some(t) = self.tex {
            sink.tex_coord(&t.eval(u, v, false).0);
        }
        if let Some(c) = self.color {
            sink.color(&c.eval(u, v, false).0);
        }
        let vx = self.vertex;
        let (mut p, mut du, mut dv);
        if let Some(n) = self.normal {
            let n = n.eval(u, v, false).0;
            sink.normal([n[0], n[1], n[2]]);
            p = vx.eval(u, v, false).0;
        } else if self.auto_normal {
            (p, du, dv) = vx.eval(u, v, true);
            let rational = vx.dim == 4;
            if rational {
                first_partials(&p, &mut du);
                first_partials(&p, &mut dv);
            }
            let tiny = |d: &[f32]| d[..3].iter().all(|x| x.abs() <= NEAR_ZERO);
            // A degenerate edge: take the missing derivative a little
            // inside the patch (as SGI does).
            if tiny(&dv) {
                let [u1, u2] = vx.range[0];
                let nudged = if u - NUDGE * (u2 - u1) < u1 {
                    u + NUDGE * (u2 - u1)
                } else {
                    u - NUDGE * (u2 - u1)
                };
                dv = vx.eval(nudged, v, true).2;
                if rational {
                    first_partials(&p, &mut du);
                    first_partials(&p, &mut dv);
                }
            } else if tiny(&du) {
                let [v1, v2] = vx.range[1];
                let nudged = if v - NUDGE * (v2 - v1) < v1 {
                    v + NUDGE * (v2 - v1)
                } else {
                    v - NUDGE * (v2 - v1)
                };
                du = vx.eval(u, nudged, true).1;
                if rational {
                    first_partials(&p, &mut du);
                    first_partials(&p, &mut dv);
                }
            }
            sink.normal(normal(&du, &dv));
        } else {
            p = vx.eval(u, v, false).0;
        }
        if vx.dim == 4 {
            for c in 0..3 {
                p[c] /= p[3];
            }
        }
        sink.vertex(&[p[0], p[1], p[2], u, v]);
    }
}

/// A grid over one patch: `n[0]` steps from `u[0]` to `u[1]`, `n[1]` steps
/// from `v[0]` to `v[1]` (SGI gives v from the top down).
pub(super) struct Grid {
    pub u: [f32; 2],
    pub v: [f32; 2],
    pub n: [usize; 2],
}

impl Grid {
    fn at(from: f32, to: f32, n: usize, i: usize) -> f32 {
        if i == n {
            to
        } else {
            from + i as f32 * ((to - from) / n as f32)
        }
    }
    fn u(&self, i: usize) -> f32 {
        Grid::at(self.u[0], self.u[1], self.n[0], i)
    }
    fn v(&self, j: usize) -> f32 {
        Grid::at(self.v[0], self.v[1], self.n[1], j)
    }

    /// SGI's `inEvalMesh2`: quad strips along the longer direction's
    /// columns, walking the other direction from its last grid line.
    pub fn mesh(&self, sink: &mut dyn Sink, emit: &dyn Fn(&mut dyn Sink, f32, f32)) {
        let [nu, nv] = self.n;
        self.mesh_part(sink, emit, [0, nu], [0, nv]);
    }

    /// The cells `u[0]..u[1]` × `v[0]..v[1]` of the grid as SGI's
    /// evaluator meshes them (the grid's shape chooses the direction).
    pub fn mesh_part(&self, sink: &mut dyn Sink, emit: &dyn Fn(&mut dyn Sink, f32, f32), u: [usize; 2], v: [usize; 2]) {
        let [nu, nv] = self.n;
        if nu == 0 || nv == 0 {
            return;
        }
        let (u, v) = ([u[0].min(nu), u[1].min(nu)], [v[0].min(nv), v[1].min(nv)]);
        if nu >= nv {
            for i in u[0]..u[1] {
                let (u1, u2) = (self.u(i), self.u(i + 1));
                sink.begin(GL_QUAD_STRIP);
                for j in (v[0]..=v[1]).rev() {
                    let v = self.v(j);
                    emit(sink, u1, v);
                    emit(sink, u2, v);
                }
                sink.end();
            }
        } else {
            for i in v[0]..v[1] {
                let (v1, v2) = (self.v(i), self.v(i + 1));
                sink.begin(GL_QUAD_STRIP);
                for j in (u[0]..=u[1]).rev() {
                    let u = self.u(j);
                    emit(sink, u, v2);
                    emit(sink, u, v1);
                }
                sink.end();
            }
        }
    }
}

/// Draws a surface: every patch interval, s outer, t inner.
pub fn draw(sink: &mut dyn Sink, settings: &Settings, maps: &[SurfaceMap], trims: &[Vec<TrimPiece>]) {
    let patches: Vec<Vec<Patch>> = maps.iter().map(Patch::all).collect();
    let spans = |m: &SurfaceMap, p: usize| bspline::spans(&m.knots[p], m.order[p]);
    let s_lists: Vec<Vec<bspline::Span>> = maps.iter().map(|m| spans(m, 0)).collect();
    let t_lists: Vec<Vec<bspline::Span>> = maps.iter().map(|m| spans(m, 1)).collect();
    let s_intervals = breakpoint_intervals(&s_lists.iter().map(|l| l.as_slice()).collect::<Vec<_>>());
    let t_intervals = breakpoint_intervals(&t_lists.iter().map(|l| l.as_slice()).collect::<Vec<_>>());
    let find = |kind: Kind, s: [f32; 2], t: [f32; 2]| {
        maps.iter()
            .zip(&patches)
            .rev()
            .find(|(m, _)| m.ty.kind == kind)
            .and_then(|(_, list)| list.iter().find(|p| p.covers(s, t)))
    };
    let auto_normal = maps.iter().all(|m| m.ty.kind != Kind::Normal) && sink.wants_normals();
    let trim_arcs = if trims.is_empty() {
        trim::Loops::default()
    } else {
        let vertex_patches = maps
            .iter()
            .zip(&patches)
            .rev()
            .find(|(m, _)| m.ty.kind == Kind::Vertex)
            .map(|(_, p)| p.as_slice())
            .unwrap_or_default();
        let step = trim_step(settings, vertex_patches, &s_intervals, &t_intervals);
        trim::Loops::new(trims, step)
    };
    let loops = trim_arcs.polylines();
    let single_cell = s_intervals.len() == 1 && t_intervals.len() == 1;
    let outline = settings.display == GLU_OUTLINE_PATCH;
    let polygons = settings.display == GLU_OUTLINE_POLYGON;
    if polygons {
        sink.outline_polygons(true);
    }
    let mut intervals: Vec<([f32; 2], [f32; 2])> = s_intervals
        .iter()
        .flat_map(|&s| t_intervals.iter().map(move |&t| (s, t)))
        .collect();
    if settings.last_patch_first {
        intervals.reverse();
    }
    let t_orders = slicer::cell_orders(t_intervals.len());
    for (s, t) in intervals {
        {
            let Some(vertex) = find(Kind::Vertex, s, t) else {
                continue;
            };
            let pm = PatchMaps {
                vertex,
                normal: find(Kind::Normal, s, t),
                color: find(Kind::Color, s, t),
                tex: find(Kind::TexCoord, s, t),
                auto_normal,
            };
            if let Some(m) = settings.cull
                && patch_culled(m, vertex)
            {
                continue;
            }
            let n = steps(settings, vertex, s, t, loops.is_empty() && !outline);
            let grid = Grid {
                u: s,
                v: [t[1], t[0]],
                n,
            };
            if outline {
                let k = t_intervals.iter().position(|&x| x == t).unwrap_or(0);
                if loops.is_empty() {
                    let mut border = slicer::Border::new(t_orders[k]);
                    border.tessellate(s, t, &rates(settings, vertex, s, t));
                    line_strips(sink, &pm, &border.outline());
                } else if single_cell {
                    line_strips(sink, &pm, &trim_arcs.outline_strips());
                } else {
                    outline_loops(sink, &pm, &loops, s, t);
                }
            } else if loops.is_empty() && settings.sampling.method == sampling::Method::DomainDistance {
                grid.mesh(sink, &|sink, u, v| pm.emit(sink, u, v));
            } else if loops.is_empty() {
                let linear = [vertex.order[0] == 2, vertex.order[1] == 2];
                let spts = sampling::transform(&settings.sampling.matrix, &vertex.points, vertex.dim, vertex.rational);
                let emit = |sink: &mut dyn Sink, u: f32, v: f32| pm.emit(sink, u, v);
                let k = t_intervals.iter().position(|&x| x == t).unwrap_or(0);
                let border = slicer::Border::new(t_orders[k]);
                sampled_cell(
                    sink,
                    &emit,
                    settings,
                    spts,
                    vertex.order,
                    [s, t],
                    border,
                    linear,
                    MAX_SUBDIVISIONS,
                    0,
                );
            } else {
                // SGI's slicer grid over a region as wide as the patch.
                let step = rates(settings, vertex, s, t).step;
                let lines = |range: f32, step: f32, extra: f32| {
                    if step >= range {
                        1
                    } else {
                        (extra + (range / step).floor()).min(MAX_STEPS) as usize
                    }
                };
                let n = [lines(s[1] - s[0], step[0], 2.0), lines(t[1] - t[0], step[1], 1.0)];
                let linear = [vertex.order[0] == 2, vertex.order[1] == 2];
                let lines = trim_arcs.single_loop_lines();
                if !monotone_region(sink, &pm, (&loops, lines), [s, t], step, linear) {
                    let cut = with_cuts(&loops, &trim_arcs.irregular_s());
                    trimmed(sink, &pm, &cut, s, t, n);
                }
            }
        }
    }
    if polygons {
        sink.outline_polygons(false);
    }
}

/// Whether every control point of a patch is outside one clip plane.
fn patch_culled(m: &Matrix, p: &Patch) -> bool {
    let clip = sampling::transform(m, &p.points, p.dim, p.rational);
    (0..6).any(|plane| {
        clip.iter().all(|c| {
            let (x, w) = (c[plane / 2], c[3]);
            if plane % 2 == 0 { x < -w } else { x > w }
        })
    })
}

/// SGI's subdivision depth limit for sampling.
const MAX_SUBDIVISIONS: u32 = 6;

/// A patch's sampling rates over one cell (the vertex map's control points
/// carried into sampling space).
fn rates(settings: &Settings, vertex: &Patch, s: [f32; 2], t: [f32; 2]) -> sampling::PatchRates {
    let range = [s[1] - s[0], t[1] - t[0]];
    let spts = sampling::transform(&settings.sampling.matrix, &vertex.points, vertex.dim, vertex.rational);
    sampling::patch_rates(settings.sampling, &spts, vertex.order, range)
}

/// An untrimmed cell sampled as SGI's general path does (its
/// `samplingSplit`): the border sampled at the cell's side steps, then,
/// while a direction needs more steps than `GLU_U_STEP`/`GLU_V_STEP`
/// allow, the cell halved (up to `depth` times) and each half sampled
/// again; the last cells are sliced at their interior steps.
#[allow(clippy::too_many_arguments)]
fn sampled_cell(
    sink: &mut dyn Sink,
    emit: &dyn Fn(&mut dyn Sink, f32, f32),
    settings: &Settings,
    spts: Vec<sampling::HPoint>,
    order: [usize; 2],
    cell: [[f32; 2]; 2],
    mut border: slicer::Border,
    linear: [bool; 2],
    depth: u32,
    param: usize,
) {
    let [s, t] = cell;
    let range = [s[1] - s[0], t[1] - t[0]];
    let r = sampling::patch_rates(settings.sampling, &spts, order, range);
    border.tessellate(s, t, &r);
    // SGI's patch list ORs the s direction's need into both directions
    // (its `needsSamplingSubdivision`): a cell is halved only when s needs
    // it, then in t and s alternately.
    if r.subdivide[0] && depth > 0 {
        let param = 1 - param;
        let [lo, hi] = cell[param];
        let mid = (lo + hi) * 0.5;
        let (lower, upper) = split_patch(spts, order, param, (mid - lo) / range[param]);
        let mut cuts = Vec::new();
        let (lower_border, upper_border) = border.split(param, mid, &mut cuts);
        // SGI draws each cut edge as a (degenerate) triangle.
        for triangle in cuts {
            sink.begin(GL_TRIANGLE_FAN);
            for [u, v] in triangle {
                emit(sink, u, v);
            }
            sink.end();
        }
        let (mut lower_cell, mut upper_cell) = (cell, cell);
        lower_cell[param][1] = mid;
        upper_cell[param][0] = mid;
        sampled_cell(
            sink,
            emit,
            settings,
            lower,
            order,
            lower_cell,
            lower_border,
            linear,
            depth - 1,
            param,
        );
        sampled_cell(
            sink,
            emit,
            settings,
            upper,
            order,
            upper_cell,
            upper_border,
            linear,
            depth - 1,
            param,
        );
    } else {
        slicer::slice(sink, emit, &border, s, t, r.step, linear);
    }
}

/// Splits a patch's (sampling-space) control points at `d` (0..1) of
/// `param`'s range, as SGI's `Mapdesc::subdivide`: (lower, upper).
fn split_patch(
    mut points: Vec<sampling::HPoint>,
    order: [usize; 2],
    param: usize,
    d: f32,
) -> (Vec<sampling::HPoint>, Vec<sampling::HPoint>) {
    let [so, to] = order;
    let index = |line: usize, k: usize| if param == 0 { k * to + line } else { line * to + k };
    let (lines, along) = if param == 0 { (to, so) } else { (so, to) };
    let mut lower = points.clone();
    for line in 0..lines {
        let mut curve: Vec<sampling::HPoint> = (0..along).map(|k| points[index(line, k)]).collect();
        let low = sampling::subdivide(&mut curve, d);
        for k in 0..along {
            lower[index(line, k)] = low[k];
            points[index(line, k)] = curve[k];
        }
    }
    (lower, points)
}

/// The grid steps of one patch interval.
fn steps(settings: &Settings, vertex: &Patch, s: [f32; 2], t: [f32; 2], untrimmed_domain: bool) -> [usize; 2] {
    let range = [s[1] - s[0], t[1] - t[0]];
    if untrimmed_domain && settings.sampling.method == sampling::Method::DomainDistance {
        // SGI's untrimmed domain-distance path: truncated, at least 1.
        return std::array::from_fn(|k| {
            let n = (settings.domain_rate[k] * range[k]) as i32;
            n.clamp(1, MAX_STEPS as i32) as usize
        });
    }
    let step = rates(settings, vertex, s, t).step;
    std::array::from_fn(|k| {
        let n = if step[k] > 0.0 {
            (range[k] / step[k]).ceil()
        } else {
            MAX_STEPS
        };
        n.clamp(1.0, MAX_STEPS) as usize
    })
}

/// The step SGI samples trimming curves at (its `Quilt::findRates`): the
/// smallest over the patch cells of the interior step per unit of the
/// cell's extent (at most 1), starting from 0.4 of the whole range, the
/// smaller of the two directions.
fn trim_step(settings: &Settings, patches: &[Patch], s_cells: &[[f32; 2]], t_cells: &[[f32; 2]]) -> f32 {
    let whole = |c: &[[f32; 2]]| c.last().map_or(0.0, |l| l[1]) - c.first().map_or(0.0, |f| f[0]);
    let mut rate = [
        trim::PATCH_STEP_PER_RANGE * whole(s_cells),
        trim::PATCH_STEP_PER_RANGE * whole(t_cells),
    ];
    for &s in s_cells {
        for &t in t_cells {
            let Some(patch) = patches.iter().find(|p| p.covers(s, t)) else {
                continue;
            };
            let step = rates(settings, patch, s, t).step;
            let edge = [(s[1] - s[0]).abs().min(1.0), (t[1] - t[0]).abs().min(1.0)];
            for k in 0..2 {
                rate[k] = rate[k].min(step[k] / edge[k]);
            }
        }
    }
    rate[0].min(rate[1])
}

/// The winding number of the loops around a point.
fn winding(loops: &[Vec<[f32; 2]>], p: [f32; 2]) -> i32 {
    let mut w = 0;
    for l in loops {
        for (k, a) in l.iter().enumerate() {
            let b = l[(k + 1) % l.len()];
            let side = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
            if a[1] <= p[1] {
                if b[1] > p[1] && side > 0.0 {
                    w += 1;
                }
            } else if b[1] <= p[1] && side < 0.0 {
                w -= 1;
            }
        }
    }
    w
}

/// Clips a closed polygon to a rectangle (Sutherland–Hodgman): inside the
/// rectangle the winding numbers are kept.
fn clip_to_rect(polygon: &[[f32; 2]], lo: [f32; 2], hi: [f32; 2]) -> Vec<[f32; 2]> {
    let mut out = polygon.to_vec();
    for axis in 0..2 {
        for (bound, keep_below) in [(lo[axis], false), (hi[axis], true)] {
            let inside = |p: &[f32; 2]| if keep_below { p[axis] <= bound } else { p[axis] >= bound };
            let input = std::mem::take(&mut out);
            for (k, a) in input.iter().enumerate() {
                let b = input[(k + 1) % input.len()];
                let cut = |a: &[f32; 2], b: &[f32; 2]| {
                    let f = (bound - a[axis]) / (b[axis] - a[axis]);
                    let mut p = [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
                    p[axis] = bound;
                    p
                };
                match (inside(a), inside(&b)) {
                    (true, true) => out.push(b),
                    (true, false) => out.push(cut(a, &b)),
                    (false, true) => {
                        out.push(cut(a, &b));
                        out.push(b);
                    }
                    (false, false) => {}
                }
            }
        }
    }
    out
}

/// Triangles of the part of a cell inside the loops, from the tessellator
/// (positive winding, separate triangles).
#[derive(Default)]
struct CellTriangles {
    coords: Vec<[f32; 2]>,
    triangles: Vec<usize>,
    /// The primitive being received and its vertices.
    mode: GLenum,
    primitive: Vec<usize>,
}

impl tess::Callbacks for CellTriangles {
    fn begin(&mut self, mode: GLenum, _polygon: usize) {
        self.mode = mode;
        self.primitive.clear();
    }
    fn edge_flag(&mut self, _boundary: bool, _polygon: usize) {}
    fn vertex(&mut self, data: usize, _polygon: usize) {
        if data > 0 {
            self.primitive.push(data - 1);
        }
    }
    fn end(&mut self, _polygon: usize) {
        // Fans and strips (a convex contour comes back as one fan) as
        // separate triangles.
        let p = std::mem::take(&mut self.primitive);
        for k in 2..p.len() {
            let triangle = match self.mode {
                GL_TRIANGLE_FAN => [p[0], p[k - 1], p[k]],
                GL_TRIANGLE_STRIP if k % 2 == 1 => [p[k - 1], p[k - 2], p[k]],
                GL_TRIANGLE_STRIP => [p[k - 2], p[k - 1], p[k]],
                _ if k % 3 == 2 => [p[k - 2], p[k - 1], p[k]],
                _ => continue,
            };
            self.triangles.extend(triangle);
        }
    }
    fn error(&mut self, _code: GLenum, _polygon: usize) {}
    fn combine(&mut self, coords: [f64; 3], _data: [usize; 4], _weights: [f32; 4], _polygon: usize) -> usize {
        self.coords.push([coords[0] as f32, coords[1] as f32]);
        self.coords.len()
    }
    fn renders(&self) -> bool {
        true
    }
    fn flags_boundary(&self) -> bool {
        true
    }
}

/// The part of a patch `lo`..`hi` inside the loops and outside the given
/// clockwise outlines (which cancel what they enclose).
fn tessellate_band(loops: &[Vec<[f32; 2]>], lo: [f32; 2], hi: [f32; 2], holes: &[Vec<[f32; 2]>]) -> CellTriangles {
    let mut contours: Vec<Vec<[f32; 2]>> = loops.iter().map(|l| clip_to_rect(l, lo, hi)).collect();
    contours.extend_from_slice(holes);
    tessellate_contours(&contours)
}

/// The outlines of the union of the inside cells of an `nu` × `nv` grid,
/// clockwise, as grid corners: each cell's clockwise edges, those two
/// neighbours share cancelled, the rest followed round.
fn inside_outlines(nu: usize, nv: usize, inside: &dyn Fn(usize, usize) -> bool) -> Vec<Vec<(usize, usize)>> {
    use std::collections::BTreeMap;
    type Corner = (usize, usize);
    let mut edges: BTreeMap<Corner, Vec<Corner>> = BTreeMap::new();
    let mut add = |a: Corner, b: Corner| {
        // The neighbour's opposite edge cancels this one.
        if let Some(from_b) = edges.get_mut(&b)
            && let Some(k) = from_b.iter().position(|&x| x == a)
        {
            from_b.swap_remove(k);
            return;
        }
        edges.entry(a).or_default().push(b);
    };
    for i in 0..nu {
        for j in 0..nv {
            if inside(i, j) {
                let corners = [(i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)];
                for k in 0..4 {
                    add(corners[k], corners[(k + 1) % 4]);
                }
            }
        }
    }
    let mut out = Vec::new();
    while let Some((&start, _)) = edges.iter().find(|(_, to)| !to.is_empty()) {
        let mut outline = vec![start];
        let mut at = start;
        while let Some(next) = edges.get_mut(&at).and_then(Vec::pop) {
            if next == start {
                break;
            }
            outline.push(next);
            at = next;
        }
        out.push(outline);
    }
    out
}

fn tessellate_contours(contours: &[Vec<[f32; 2]>]) -> CellTriangles {
    let mut out = CellTriangles::default();
    let mut t = Tessellator::new();
    t.set_property(&mut out, GLU_TESS_WINDING_RULE, f64::from(GLU_TESS_WINDING_POSITIVE));
    t.set_normal([0.0, 0.0, 1.0]);
    t.begin_polygon(&mut out, 0);
    for clipped in contours {
        if clipped.len() < 3 {
            continue;
        }
        t.begin_contour(&mut out);
        for &p in clipped {
            out.coords.push(p);
            let data = out.coords.len();
            t.vertex(&mut out, [f64::from(p[0]), f64::from(p[1]), 0.0], data);
        }
        t.end_contour(&mut out);
    }
    t.end_polygon(&mut out);
    out
}

/// The loops with a vertex added wherever an edge crosses one of the
/// lines s = `cuts` (SGI cuts its trimmed regions there).
fn with_cuts(loops: &[Vec<[f32; 2]>], cuts: &[f32]) -> Vec<Vec<[f32; 2]>> {
    loops
        .iter()
        .map(|l| {
            let mut out = Vec::with_capacity(l.len());
            for (k, &a) in l.iter().enumerate() {
                let b = l[(k + 1) % l.len()];
                out.push(a);
                let mut crossing: Vec<f32> = cuts
                    .iter()
                    .copied()
                    .filter(|&c| a[0].min(b[0]) < c && c < a[0].max(b[0]))
                    .collect();
                if b[0] < a[0] {
                    crossing.reverse();
                }
                for c in crossing {
                    let f = (c - a[0]) / (b[0] - a[0]);
                    out.push([c, a[1] + f * (b[1] - a[1])]);
                }
            }
            out
        })
        .collect()
}

/// Whether the segment `a`-`b` touches the closed rectangle `lo`..`hi`
/// (Liang–Barsky).
fn segment_meets_rect(a: [f32; 2], b: [f32; 2], lo: [f32; 2], hi: [f32; 2]) -> bool {
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for axis in 0..2 {
        let d = b[axis] - a[axis];
        for (p, q) in [(-d, a[axis] - lo[axis]), (d, hi[axis] - a[axis])] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
    }
    t0 <= t1
}

/// A trimmed patch: inside cells as quad strips per column, cells the
/// loops cross as triangles.
fn trimmed(sink: &mut dyn Sink, maps: &PatchMaps, loops: &[Vec<[f32; 2]>], s: [f32; 2], t: [f32; 2], n: [usize; 2]) {
    let [nu, nv] = n;
    let u_at = |i: usize| Grid::at(s[0], s[1], nu, i);
    let v_at = |j: usize| Grid::at(t[0], t[1], nv, j);
    // Cells a loop edge's bounding box touches.
    let mut crossed = vec![false; nu * nv];
    let cell_of = |x: f32, from: f32, to: f32, n: usize| ((x - from) / (to - from) * n as f32).floor();
    for l in loops {
        for (k, a) in l.iter().enumerate() {
            let b = l[(k + 1) % l.len()];
            let iu = [
                cell_of(a[0].min(b[0]), s[0], s[1], nu),
                cell_of(a[0].max(b[0]), s[0], s[1], nu),
            ];
            let iv = [
                cell_of(a[1].min(b[1]), t[0], t[1], nv),
                cell_of(a[1].max(b[1]), t[0], t[1], nv),
            ];
            if iu[1] < 0.0 || iv[1] < 0.0 || iu[0] > nu as f32 || iv[0] > nv as f32 {
                continue;
            }
            let clamp = |x: f32, n: usize| x.clamp(0.0, (n - 1) as f32) as usize;
            for i in clamp(iu[0], nu)..=clamp(iu[1], nu) {
                for j in clamp(iv[0], nv)..=clamp(iv[1], nv) {
                    if segment_meets_rect(*a, b, [u_at(i), v_at(j)], [u_at(i + 1), v_at(j + 1)]) {
                        crossed[i * nv + j] = true;
                    }
                }
            }
        }
    }
    let inside = |i: usize, j: usize| {
        !crossed[i * nv + j] && winding(loops, [(u_at(i) + u_at(i + 1)) * 0.5, (v_at(j) + v_at(j + 1)) * 0.5]) > 0
    };
    for i in 0..nu {
        let mut j = 0;
        while j < nv {
            if !inside(i, j) {
                j += 1;
                continue;
            }
            let start = j;
            while j < nv && inside(i, j) {
                j += 1;
            }
            sink.begin(GL_QUAD_STRIP);
            for k in start..=j {
                maps.emit(sink, u_at(i), v_at(k));
                maps.emit(sink, u_at(i + 1), v_at(k));
            }
            sink.end();
        }
    }
    // The rest (the band between the inside cells and the trimming
    // loops) in one piece: the loops keep only their own vertices, as
    // SGI's triangulation joins the trimming arcs to the grid.
    let holes: Vec<Vec<[f32; 2]>> = inside_outlines(nu, nv, &inside)
        .into_iter()
        .map(|l| l.into_iter().map(|(i, j)| [u_at(i), v_at(j)]).collect())
        .collect();
    let band = tessellate_band(loops, [s[0], t[0]], [s[1], t[1]], &holes);
    if !band.triangles.is_empty() {
        sink.begin(GL_TRIANGLES);
        for &k in &band.triangles {
            let [u, v] = band.coords[k];
            maps.emit(sink, u, v);
        }
        sink.end();
    }
}

/// A trimmed cell whose only loop is counter-clockwise, strictly inside
/// the cell and without a clockwise turn at an extreme in u or v (a convex
/// loop, or one monotone both ways): SGI cuts nothing off it and its slicer
/// triangulates the loop over a grid spanning the loop's bounding box
/// (`Slicer::slice_new` → `sampleMonoPoly`), fans first, then the whole
/// cells. Returns false (nothing drawn) for any other cell.
fn monotone_region(
    sink: &mut dyn Sink,
    maps: &PatchMaps,
    (loops, lines): (&[Vec<[f32; 2]>], Option<monopoly::Polygon>),
    [s, t]: [[f32; 2]; 2],
    step: [f32; 2],
    linear: [bool; 2],
) -> bool {
    let [l] = loops else {
        return false;
    };
    let n = l.len();
    if n < 3 {
        return false;
    }
    let inside = l
        .iter()
        .all(|p| s[0] < p[0] && p[0] < s[1] && t[0] < p[1] && p[1] < t[1]);
    let turn = |a: [f32; 2], b: [f32; 2], c: [f32; 2]| (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    // SGI cuts a loop where it turns clockwise at an extreme in u or v
    // (`findIrregularS`/`findIrregularT`); a loop without such a vertex
    // goes to the slicer whole.
    let uncut = (0..n).all(|k| {
        let (a, b, c) = (l[(k + n - 1) % n], l[k], l[(k + 1) % n]);
        let extreme = |i: usize| (b[i] <= a[i] && b[i] <= c[i]) || (b[i] >= a[i] && b[i] >= c[i]);
        turn(a, b, c) >= 0.0 || !(extreme(0) || extreme(1))
    });
    let twice_area: f32 = (0..n).map(|k| turn([0.0, 0.0], l[k], l[(k + 1) % n])).sum();
    if !(inside && uncut && twice_area > 0.0) {
        return false;
    }
    let (mut lo, mut hi) = (l[0], l[0]);
    for p in l {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let (width, height) = (hi[0] - lo[0], hi[1] - lo[1]);
    let (du, dv) = (step[0].abs(), step[1].abs());
    if width == 0.0 || !(du > 0.0 && dv > 0.0) {
        return false;
    }
    // SGI's slicer counts (one more line in u, a strict test in u only).
    let nu = if du > width {
        2
    } else {
        3 + (width / du).min(MAX_STEPS) as usize
    };
    let nv = if dv >= height {
        2
    } else {
        2 + (height / dv).min(MAX_STEPS) as usize
    };
    if let Some(sides) = rectangle_sides(l, lo, hi) {
        // SGI's `is_rect` loop: its rectangle triangulation.
        let emit = |sink: &mut dyn Sink, u: f32, v: f32| maps.emit(sink, u, v);
        let border = slicer::Border::from_sides(sides);
        slicer::slice(sink, &emit, &border, [lo[0], hi[0]], [lo[1], hi[1]], step, linear);
        return true;
    }
    let grid = monopoly::Grid::new(nu, nv, [lo[0], hi[0]], [lo[1], hi[1]]);
    // SGI's directed lines: one per straight arc, one per segment else.
    let polygon = lines.unwrap_or_else(|| (0..n).map(|k| vec![l[k], l[(k + 1) % n]]).collect());
    let Some((fans, blocks)) = monopoly::sample(&polygon, &grid, linear) else {
        return false;
    };
    for fan in &fans.fans {
        sink.begin(GL_TRIANGLE_FAN);
        for p in fan {
            maps.emit(sink, p[0], p[1]);
        }
        sink.end();
    }
    // SGI's `evalRBArray`: v flipped so that the strips turn the right way.
    let mesh = Grid {
        u: [lo[0], hi[0]],
        v: [hi[1], lo[1]],
        n: [nu - 1, nv - 1],
    };
    let emit = |sink: &mut dyn Sink, u: f32, v: f32| maps.emit(sink, u, v);
    for b in &blocks {
        for (k, line) in (b.bottom + 1..=b.top).rev().enumerate() {
            let (Some(&l), Some(&r)) = (b.left.get(k + 1), b.right.get(k + 1)) else {
                continue;
            };
            let row = nv as isize - 1 - line;
            if l < 0 || r < l || row < 0 {
                continue;
            }
            mesh.mesh_part(sink, &emit, [l as usize, r as usize], [row as usize, row as usize + 1]);
        }
    }
    true
}

/// The sides of a loop that runs round its bounding box `lo`..`hi`
/// counter-clockwise, every edge along it: bottom, right, top, left, each
/// from corner to corner in loop order.
fn rectangle_sides(l: &[[f32; 2]], lo: [f32; 2], hi: [f32; 2]) -> Option<[Vec<[f32; 2]>; 4]> {
    let n = l.len();
    let start = l.iter().position(|&p| p == lo)?;
    let corners = [lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]];
    let mut sides: [Vec<[f32; 2]>; 4] = Default::default();
    let mut side = 0;
    sides[0].push(lo);
    for k in 1..=n {
        let p = l[(start + k) % n];
        // Each side stays on its line of the box.
        let on = match side {
            0 => p[1] == lo[1],
            1 => p[0] == hi[0],
            2 => p[1] == hi[1],
            _ => p[0] == lo[0],
        };
        if !on {
            return None;
        }
        sides[side].push(p);
        if side < 3 && p == corners[side + 1] {
            side += 1;
            sides[side].push(p);
        }
    }
    (side == 3 && sides.iter().all(|s| s.len() >= 2)).then_some(sides)
}

/// Points of the parameter plane as line strips.
fn line_strips(sink: &mut dyn Sink, maps: &PatchMaps, strips: &[Vec<[f32; 2]>]) {
    for strip in strips {
        sink.begin(GL_LINE_STRIP);
        for p in strip {
            maps.emit(sink, p[0], p[1]);
        }
        sink.end();
    }
}

/// The trimming loops inside one patch as line strips (`GLU_OUTLINE_PATCH`).
fn outline_loops(sink: &mut dyn Sink, maps: &PatchMaps, loops: &[Vec<[f32; 2]>], s: [f32; 2], t: [f32; 2]) {
    for l in loops {
        let clipped = clip_to_rect(l, [s[0], t[0]], [s[1], t[1]]);
        if clipped.len() < 2 {
            continue;
        }
        sink.begin(GL_LINE_STRIP);
        for p in clipped.iter().chain(clipped.first()) {
            maps.emit(sink, p[0], p[1]);
        }
        sink.end();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn winding_of_a_square_with_a_hole() {
        let outer = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let hole = vec![[0.3, 0.3], [0.3, 0.7], [0.7, 0.7], [0.7, 0.3]];
        let loops = vec![outer, hole];
        assert_eq!(winding(&loops, [0.1, 0.1]), 1);
        assert_eq!(winding(&loops, [0.5, 0.5]), 0);
        assert_eq!(winding(&loops, [1.5, 0.5]), 0);
    }

    #[test]
    fn clipping_keeps_the_part_inside() {
        let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let c = clip_to_rect(&square, [1.0, 1.0], [3.0, 3.0]);
        let area: f32 = (0..c.len())
            .map(|k| {
                let (a, b) = (c[k], c[(k + 1) % c.len()]);
                a[0] * b[1] - b[0] * a[1]
            })
            .sum::<f32>()
            / 2.0;
        assert!((area - 1.0).abs() < 1e-6, "{c:?}");
    }

    #[test]
    fn inside_cells_make_one_outline() {
        // An L of three cells: one outline of eight corners.
        let inside = |i: usize, j: usize| (i, j) != (1, 1);
        let outlines = inside_outlines(2, 2, &inside);
        assert_eq!(outlines.len(), 1, "{outlines:?}");
        assert_eq!(outlines[0].len(), 8, "{outlines:?}");
    }

    #[test]
    fn a_cell_half_inside_gives_half_its_area() {
        let triangle = vec![vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]];
        let cell = tessellate_band(&triangle, [0.0, 0.0], [1.0, 1.0], &[]);
        assert_eq!(cell.triangles.len() % 3, 0);
        let area: f32 = cell
            .triangles
            .chunks(3)
            .map(|t| {
                let [a, b, c] = [cell.coords[t[0]], cell.coords[t[1]], cell.coords[t[2]]];
                ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])).abs() / 2.0
            })
            .sum();
        assert!((area - 0.5).abs() < 1e-6, "{area}");
    }
}
