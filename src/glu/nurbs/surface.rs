//! NURBS surfaces: Bezier patches, sampled on a grid per patch.
//!
//! Untrimmed surfaces are SGI's exactly: its domain-distance grid of quad
//! strips, or its sampled cells (`slicer.rs`). Trimmed surfaces take SGI's
//! subdivider (`Subdivider` here, the bins of `bin.rs`): the trimming arcs
//! cut along the patch breakpoints, each cell's arcs along their irregular
//! s and t lines into regions, each region sliced on its own (the
//! rectangle case of `slicer.rs` or the monotone-polygon sampler of
//! `monopoly.rs`). `GLU_OUTLINE_PATCH` draws SGI's sampled borders and
//! trimming arcs.

use super::bin::{self, Bin, Joins};
use super::monopoly;
use super::sampling::{self, Matrix, Sampling};
use super::slicer;
use super::trim;
use super::{Kind, MAX_STEPS, Ranged, Sink, SurfaceMap, TrimPiece, breakpoint_intervals, bspline};
use crate::abi::gl::{GL_LINE_STRIP, GL_QUAD_STRIP, GL_TRIANGLE_FAN};
use crate::abi::glu::*;
use crate::abi::types::GLenum;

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
    if !loops.is_empty() {
        let (arc_loops, order) = trim_arcs.arc_loops();
        let (arcs, bin) = bin::Arcs::new(&arc_loops, &order);
        let points = |cells: &[[f32; 2]]| {
            let mut p: Vec<f32> = cells.iter().map(|c| c[0]).collect();
            p.extend(cells.last().map(|c| c[1]));
            p
        };
        let mut sub = Subdivider {
            settings,
            find: &find,
            auto_normal,
            outline,
            kept: Vec::new(),
            arcs,
            breaks: [points(&s_intervals), points(&t_intervals)],
        };
        let n = sub.breaks[0].len();
        let result = sub.split_in_s(sink, bin, 0, n);
        // SGI's tessellator mode keeps each cell's primitives and hands the
        // cells over last first.
        for cell in sub.kept.iter().rev() {
            for call in cell {
                call.replay(sink);
            }
        }
        match result {
            Err(bin::TOO_MANY_POINTS) => sink.error(GLU_OUT_OF_MEMORY),
            Err(e) => super::nurbs_error(sink, e),
            Ok(()) => {}
        }
        if polygons {
            sink.outline_polygons(false);
        }
        return;
    }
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
            let n = steps(settings, vertex, s, t, !outline);
            let grid = Grid {
                u: s,
                v: [t[1], t[0]],
                n,
            };
            if outline {
                let k = t_intervals.iter().position(|&x| x == t).unwrap_or(0);
                let mut border = slicer::Border::new(t_orders[k]);
                border.tessellate(s, t, &rates(settings, vertex, s, t));
                line_strips(sink, &pm, &border.outline());
            } else if settings.sampling.method == sampling::Method::DomainDistance {
                grid.mesh(sink, &|sink, u, v| pm.emit(sink, u, v));
            } else {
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

/// A patch lookup: the patch of a kind covering a cell.
type Find<'a> = dyn Fn(Kind, [f32; 2], [f32; 2]) -> Option<&'a Patch> + 'a;

/// SGI's subdivider on a filled trimmed surface: the bin of trimming arcs
/// cut along the patch breakpoints in s, then in t (`splitInS`,
/// `splitInT`: halving the breakpoint list each time, the parts outside
/// the domain given away), each patch cell halved while its sampling needs
/// it (`samplingSplit`), then cut along its irregular s values and each
/// slab along its irregular t values (`findIrregularS`/`monosplitInS`,
/// `findIrregularT`/`monosplitInT`); every loop of the resulting bins is
/// sliced on its own (`render`, `Slicer::slice_new`).
struct Subdivider<'a, 'f> {
    settings: &'a Settings<'a>,
    find: &'f Find<'a>,
    auto_normal: bool,
    /// `GLU_OUTLINE_PATCH`: each cell's arcs drawn instead of filled.
    outline: bool,
    /// In tessellator mode, each cell's primitives, to be sent last first.
    kept: Vec<Vec<Call>>,
    arcs: bin::Arcs,
    /// The breakpoints in s and t, the domain's ends included.
    breaks: [Vec<f32>; 2],
}

/// The patch cell being cut: its maps.
struct Cell<'p> {
    maps: PatchMaps<'p>,
}

impl<'a> Subdivider<'a, '_> {
    fn cut(
        &mut self,
        sink: &mut dyn Sink,
        maps: Option<&PatchMaps>,
        bin: Bin,
        param: usize,
        value: f32,
        joins: Joins,
    ) -> Result<(Bin, Bin), u32> {
        let out = self.arcs.split(bin, param, value, joins);
        // SGI draws each cut edge as a degenerate triangle.
        for triangle in std::mem::take(&mut self.arcs.triangles) {
            if let Some(m) = maps {
                sink.begin(GL_TRIANGLE_FAN);
                for [u, v] in triangle {
                    m.emit(sink, u, v);
                }
                sink.end();
            }
        }
        out
    }

    fn split_in_s(&mut self, sink: &mut dyn Sink, bin: Bin, start: usize, end: usize) -> Result<(), u32> {
        if bin.is_empty() {
            return Ok(());
        }
        if start != end {
            let i = start + (end - start) / 2;
            self.arcs.show_degenerate = false;
            let (left, right) = self.cut(sink, None, bin, 0, self.breaks[0][i], Joins::Bezier)?;
            self.split_in_s(sink, left, start, i)?;
            return self.split_in_s(sink, right, i + 1, end);
        }
        let mut bin = bin;
        if start == 0 || start == self.breaks[0].len() {
            self.arcs.adopt(&mut bin);
            return Ok(());
        }
        let n = self.breaks[1].len();
        self.split_in_t(sink, bin, start, 0, n)
    }

    fn split_in_t(
        &mut self,
        sink: &mut dyn Sink,
        bin: Bin,
        s_index: usize,
        start: usize,
        end: usize,
    ) -> Result<(), u32> {
        if bin.is_empty() {
            return Ok(());
        }
        if start != end {
            let i = start + (end - start) / 2;
            self.arcs.show_degenerate = false;
            let (left, right) = self.cut(sink, None, bin, 1, self.breaks[1][i], Joins::Bezier)?;
            self.split_in_t(sink, left, s_index, start, i)?;
            return self.split_in_t(sink, right, s_index, i + 1, end);
        }
        let mut bin = bin;
        if start == 0 || start == self.breaks[1].len() {
            self.arcs.adopt(&mut bin);
            return Ok(());
        }
        let s = [self.breaks[0][s_index - 1], self.breaks[0][s_index]];
        let t = [self.breaks[1][start - 1], self.breaks[1][start]];
        let find = self.find;
        let Some(vertex) = find(Kind::Vertex, s, t) else {
            self.arcs.adopt(&mut bin);
            return Ok(());
        };
        if let Some(m) = self.settings.cull
            && patch_culled(m, vertex)
        {
            self.arcs.adopt(&mut bin);
            return Ok(());
        }
        let cell = Cell {
            maps: PatchMaps {
                vertex,
                normal: find(Kind::Normal, s, t),
                color: find(Kind::Color, s, t),
                tex: find(Kind::TexCoord, s, t),
                auto_normal: self.auto_normal,
            },
        };
        let spts = sampling::transform(
            &self.settings.sampling.matrix,
            &vertex.points,
            vertex.dim,
            vertex.rational,
        );
        if self.settings.last_patch_first {
            let mut recorder = Recorder::default();
            let result = self.cell(&mut recorder, &cell, bin, spts, [s, t]);
            self.kept.push(recorder.calls);
            return result;
        }
        self.cell(sink, &cell, bin, spts, [s, t])
    }

    /// One patch cell's bin: outlined, or cut and sliced.
    fn cell(
        &mut self,
        sink: &mut dyn Sink,
        cell: &Cell,
        mut bin: Bin,
        spts: Vec<sampling::HPoint>,
        [s, t]: [[f32; 2]; 2],
    ) -> Result<(), u32> {
        let vertex = cell.maps.vertex;
        if self.outline {
            // SGI's outline: the cell's arcs (the cut lines along patch
            // boundaries included), sampled at the cell's side steps.
            let r = sampling::patch_rates(self.settings.sampling, &spts, vertex.order, [s[1] - s[0], t[1] - t[0]]);
            self.arcs.tessellate(&bin, r.side);
            for a in self.arcs.outline(&bin) {
                let pts = self.arcs.points(a);
                if pts.len() >= 2 {
                    sink.begin(GL_LINE_STRIP);
                    for p in pts.iter().rev() {
                        cell.maps.emit(sink, p[0], p[1]);
                    }
                    sink.end();
                }
            }
            self.arcs.adopt(&mut bin);
            return Ok(());
        }
        self.arcs.show_degenerate = true;
        self.sampling_split(sink, cell, bin, spts, [s, t], MAX_SUBDIVISIONS, 0)
    }

    /// SGI's `samplingSplit`: the cell's Bezier lines sampled at its side
    /// steps, the cell halved while s needs more steps than allowed.
    #[allow(clippy::too_many_arguments)]
    fn sampling_split(
        &mut self,
        sink: &mut dyn Sink,
        cell: &Cell,
        bin: Bin,
        spts: Vec<sampling::HPoint>,
        range: [[f32; 2]; 2],
        depth: u32,
        param: usize,
    ) -> Result<(), u32> {
        if bin.is_empty() {
            return Ok(());
        }
        let order = cell.maps.vertex.order;
        let size = [range[0][1] - range[0][0], range[1][1] - range[1][0]];
        let r = sampling::patch_rates(self.settings.sampling, &spts, order, size);
        self.arcs.tessellate(&bin, r.side);
        if r.subdivide[0] && depth > 0 {
            let param = 1 - param;
            let [lo, hi] = range[param];
            let mid = (lo + hi) * 0.5;
            let (lower, upper) = split_patch(spts, order, param, (mid - lo) / size[param]);
            let (left, right) = self.cut(sink, Some(&cell.maps), bin, param, mid, Joins::Bezier)?;
            let (mut lower_range, mut upper_range) = (range, range);
            lower_range[param][1] = mid;
            upper_range[param][0] = mid;
            self.sampling_split(sink, cell, left, lower, lower_range, depth - 1, param)?;
            return self.sampling_split(sink, cell, right, upper, upper_range, depth - 1, param);
        }
        let linear = [order[0] == 2, order[1] == 2];
        let steps = Steps { step: r.step, linear };
        let cuts = self.arcs.irregular(&bin, 0)?;
        self.mono_split(sink, cell, &steps, bin, 0, &cuts, 0, cuts.len())
    }

    /// SGI's `monosplitInS` (`param` 0) and `monosplitInT` (1): the bin cut
    /// along `cuts[start..end]` by halving, each slab in s then cut in t,
    /// each last bin rendered.
    #[allow(clippy::too_many_arguments)]
    fn mono_split(
        &mut self,
        sink: &mut dyn Sink,
        cell: &Cell,
        steps: &Steps,
        bin: Bin,
        param: usize,
        cuts: &[f32],
        start: usize,
        end: usize,
    ) -> Result<(), u32> {
        if bin.is_empty() {
            return Ok(());
        }
        if start != end {
            let i = start + (end - start) / 2;
            let joins = Joins::Sampled([steps.step[1], steps.step[0]]);
            let (left, right) = self.cut(sink, Some(&cell.maps), bin, param, cuts[i], joins)?;
            self.mono_split(sink, cell, steps, left, param, cuts, start, i)?;
            return self.mono_split(sink, cell, steps, right, param, cuts, i + 1, end);
        }
        if param == 0 {
            let t_cuts = self.arcs.irregular(&bin, 1)?;
            return self.mono_split(sink, cell, steps, bin, 1, &t_cuts, 0, t_cuts.len());
        }
        for l in self.arcs.loops(&bin) {
            let arcs: Vec<Vec<[f32; 2]>> = l.iter().map(|&a| self.arcs.points(a).to_vec()).collect();
            slice_loop(sink, &cell.maps, &arcs, steps.step, steps.linear);
        }
        Ok(())
    }
}

/// A cell's interior steps and which directions are linear.
struct Steps {
    step: [f32; 2],
    linear: [bool; 2],
}

/// SGI's `is_rect` slack.
const RECT_SLACK: f32 = 0.00001;

/// SGI's `Slicer::slice_new` on one loop (its arcs in loop order, from the
/// one the bin met first): the grid spans the arcs' tails; a loop of four
/// arcs alternating along u and v is a rectangle (`triangulateRect*`),
/// any other goes to the monotone-polygon sampler.
fn slice_loop(sink: &mut dyn Sink, maps: &PatchMaps, arcs: &[Vec<[f32; 2]>], step: [f32; 2], linear: [bool; 2]) {
    let tails: Vec<[f32; 2]> = arcs.iter().filter_map(|a| a.first().copied()).collect();
    let Some(&first) = tails.first() else {
        return;
    };
    let (mut lo, mut hi) = (first, first);
    for p in &tails {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    if hi[0] == lo[0] {
        return;
    }
    let (width, height) = (hi[0] - lo[0], hi[1] - lo[1]);
    let (du, dv) = (step[0].abs(), step[1].abs());
    if !(du > 0.0 && dv > 0.0) {
        return;
    }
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
    let n = arcs.len();
    let head = |k: usize| tails[(k + 1) % n];
    let along = |k: usize, axis: usize| (tails[k][axis] - head(k)[axis]).abs() <= RECT_SLACK;
    let is_rect = n == 4
        && ((along(0, 0) && along(1, 1) && along(3, 1) && along(2, 0))
            || (along(0, 1) && along(1, 0) && along(3, 0) && along(2, 1)));
    if is_rect {
        // SGI's `triangulateRect`: which arc is the top.
        let top = if tails[0][1] == head(0)[1] {
            if tails[0][1] > tails[2][1] { 0 } else { 2 }
        } else if tails[0][0] > tails[2][0] {
            1
        } else {
            3
        };
        let side = |k: usize| arcs[(top + k) % 4].clone();
        let border = slicer::Border::from_sides([side(2), side(3), side(0), side(1)]);
        let emit = |sink: &mut dyn Sink, u: f32, v: f32| maps.emit(sink, u, v);
        slicer::slice(sink, &emit, &border, [lo[0], hi[0]], [lo[1], hi[1]], step, linear);
        return;
    }
    // SGI's directed lines: one per straight arc, one per segment else.
    let mut polygon: monopoly::Polygon = Vec::new();
    for a in arcs {
        if a.len() < 2 {
            continue;
        }
        if a.len() == 2 || bin::area(a[0], a[1], a[a.len() - 1]) == 0.0 {
            polygon.push(a.clone());
        } else {
            polygon.extend(a.windows(2).map(|w| w.to_vec()));
        }
    }
    let grid = monopoly::Grid::new(nu, nv, [lo[0], hi[0]], [lo[1], hi[1]]);
    let Some((fans, blocks)) = monopoly::sample(&polygon, &grid, linear) else {
        return;
    };
    emit_sampled(sink, maps, &fans, &blocks, lo, hi, [nu, nv]);
}

/// The fans and whole-cell blocks of the monotone-polygon sampler, as SGI's
/// `evalStream` and `evalRBArray` send them.
fn emit_sampled(
    sink: &mut dyn Sink,
    maps: &PatchMaps,
    fans: &monopoly::Fans,
    blocks: &[monopoly::Block],
    lo: [f32; 2],
    hi: [f32; 2],
    [nu, nv]: [usize; 2],
) {
    for fan in &fans.fans {
        sink.begin(GL_TRIANGLE_FAN);
        for p in fan {
            maps.emit(sink, p[0], p[1]);
        }
        sink.end();
    }
    // v flipped so that the strips turn the right way.
    let mesh = Grid {
        u: [lo[0], hi[0]],
        v: [hi[1], lo[1]],
        n: [nu - 1, nv - 1],
    };
    let emit = |sink: &mut dyn Sink, u: f32, v: f32| maps.emit(sink, u, v);
    for b in blocks {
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
}

/// One primitive call kept for later.
enum Call {
    Begin(GLenum),
    End,
    Vertex(Vec<f32>),
    Normal([f32; 3]),
    Color(Vec<f32>),
    TexCoord(Vec<f32>),
}

impl Call {
    fn replay(&self, sink: &mut dyn Sink) {
        match self {
            Call::Begin(mode) => sink.begin(*mode),
            Call::End => sink.end(),
            Call::Vertex(v) => sink.vertex(v),
            Call::Normal(n) => sink.normal(*n),
            Call::Color(c) => sink.color(c),
            Call::TexCoord(t) => sink.tex_coord(t),
        }
    }
}

/// Keeps a patch cell's primitives.
#[derive(Default)]
struct Recorder {
    calls: Vec<Call>,
}

impl Recorder {
    fn push(&mut self, call: Call) {
        self.calls.push(call);
    }
}

impl Sink for Recorder {
    fn begin(&mut self, mode: GLenum) {
        self.push(Call::Begin(mode));
    }
    fn end(&mut self) {
        self.push(Call::End);
    }
    fn vertex(&mut self, v: &[f32]) {
        self.push(Call::Vertex(v.to_vec()));
    }
    fn normal(&mut self, n: [f32; 3]) {
        self.push(Call::Normal(n));
    }
    fn color(&mut self, c: &[f32]) {
        self.push(Call::Color(c.to_vec()));
    }
    fn tex_coord(&mut self, t: &[f32]) {
        self.push(Call::TexCoord(t.to_vec()));
    }
    fn error(&mut self, _code: GLenum) {}
    fn wants_normals(&mut self) -> bool {
        false
    }
    fn gl_matrices(&mut self) -> Option<([f32; 16], [f32; 16], [i32; 4])> {
        None
    }
}
