//! GLU NURBS curves and surfaces, as SGI's NURBS library (the one Mesa's
//! GLU ships) draws them.
//!
//! A NURBS object collects a curve's or a surface's maps (vertex, normal,
//! colour, texture coordinates) between begin and end, with the surface's
//! trimming loops; at the end it validates them with SGI's error numbers,
//! cuts each map into Bezier spans ([`bspline`]), chooses a step count for
//! every span by the sampling method ([`sampling`]) and sends the sampled
//! primitives to a [`Sink`]: the GL (renderer mode) or the program's
//! callbacks (tessellator mode). Surfaces are drawn by [`surface`].

mod bin;
pub mod bspline;
mod monopoly;
pub mod sampling;
mod slicer;
mod surface;
mod trim;

use crate::abi::gl::*;
use crate::abi::glu::*;
use crate::abi::types::GLenum;
use sampling::{HPoint, IDENTITY, Matrix, Method, Sampling};

/// Where the sampled primitives go.
pub trait Sink {
    fn begin(&mut self, mode: GLenum);
    fn end(&mut self);
    /// What SGI passes the vertex callback: x, y, z for a curve (x, y, z, w
    /// for a rational one), x, y, z, u, v for a surface.
    fn vertex(&mut self, v: &[f32]);
    fn normal(&mut self, n: [f32; 3]);
    fn color(&mut self, c: &[f32]);
    fn tex_coord(&mut self, t: &[f32]);
    /// A GLU error code for the `GLU_NURBS_ERROR` callback.
    fn error(&mut self, code: GLenum);
    /// Whether surface normals are computed when there is no normal map
    /// (a normal callback is set; in renderer mode, `GL_AUTO_NORMAL` is on).
    fn wants_normals(&mut self) -> bool;
    /// The GL's modelview and projection matrices and viewport.
    fn gl_matrices(&mut self) -> Option<([f32; 16], [f32; 16], [i32; 4])>;
    /// Surfaces drawn as outlines (`GLU_OUTLINE_POLYGON`) begin and end.
    fn outline_polygons(&mut self, _on: bool) {}
}

/// What a map describes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Vertex,
    Normal,
    Color,
    Index,
    TexCoord,
    Trim,
}

/// A map type: its kind, coordinates per control point, and whether the
/// last coordinate is w.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MapType {
    pub kind: Kind,
    pub dim: usize,
    pub rational: bool,
}

/// The map types of `gluNurbsCurve` (`surface` false) and `gluNurbsSurface`.
pub fn map_type(ty: GLenum, surface: bool) -> Option<MapType> {
    let t = |kind, dim, rational| Some(MapType { kind, dim, rational });
    let base = if surface { GL_MAP2_COLOR_4 } else { GL_MAP1_COLOR_4 };
    match ty.wrapping_sub(base) {
        0 => return t(Kind::Color, 4, false),
        1 => return t(Kind::Index, 1, false),
        2 => return t(Kind::Normal, 3, false),
        3 => return t(Kind::TexCoord, 1, false),
        4 => return t(Kind::TexCoord, 2, false),
        5 => return t(Kind::TexCoord, 3, false),
        6 => return t(Kind::TexCoord, 4, true),
        7 => return t(Kind::Vertex, 3, false),
        8 => return t(Kind::Vertex, 4, true),
        _ => {}
    }
    match ty {
        GLU_MAP1_TRIM_2 if !surface => t(Kind::Trim, 2, false),
        GLU_MAP1_TRIM_3 if !surface => t(Kind::Trim, 3, true),
        _ => None,
    }
}

/// One `gluNurbsCurve`: knots, order and control points.
#[derive(Clone, Debug)]
pub struct CurveMap {
    pub ty: MapType,
    pub knots: Vec<f32>,
    pub order: usize,
    pub points: Vec<f32>,
}

/// One `gluNurbsSurface`: control points s-major (`points[(i * nt + j) * dim]`).
#[derive(Clone, Debug)]
pub struct SurfaceMap {
    pub ty: MapType,
    pub knots: [Vec<f32>; 2],
    pub order: [usize; 2],
    pub points: Vec<f32>,
}

/// A curve being described: NURBS maps or piecewise-linear trim data.
#[derive(Default)]
struct CurveBuild {
    nurbs: Vec<CurveMap>,
    /// Piecewise-linear trims: points (u, v) or (u, v, w).
    pwl: Vec<(Vec<f32>, usize)>,
}

/// A trim loop's pieces, in order.
#[derive(Clone, Debug)]
pub enum TrimPiece {
    Pwl(Vec<[f32; 2]>),
    Nurbs(CurveMap),
}

/// The NURBS object of `gluNewNurbsRenderer`.
pub struct Nurbs {
    pub sampling: Sampling,
    /// `GLU_U_STEP`/`GLU_V_STEP` as given (SGI's untrimmed domain-distance
    /// path uses them unclamped).
    domain_rate: [f32; 2],
    display: GLenum,
    culling: bool,
    auto_load: bool,
    tessellator: bool,
    cull_matrix: Matrix,
    /// 0 outside, 1 inside a begin/end, 2 begun implicitly (SGI's states).
    in_curve: u8,
    in_surface: u8,
    in_trim: bool,
    data_valid: bool,
    curve: CurveBuild,
    surfaces: Vec<SurfaceMap>,
    trims: Vec<Vec<TrimPiece>>,
}

/// SGI's subdivision depth limit.
const MAX_SUBDIVISIONS: u32 = 6;
/// Step counts are capped (a huge tolerance ratio must not run away).
pub(crate) const MAX_STEPS: f32 = 4096.0;

impl Default for Nurbs {
    fn default() -> Self {
        Nurbs {
            sampling: Sampling {
                method: Method::PathLength,
                pixel_tolerance: 50.0,
                parametric_tolerance: 0.5,
                s_steps: 100.0,
                t_steps: 100.0,
                matrix: IDENTITY,
            },
            domain_rate: [100.0, 100.0],
            display: GLU_FILL,
            culling: false,
            auto_load: true,
            tessellator: false,
            cull_matrix: IDENTITY,
            in_curve: 0,
            in_surface: 0,
            in_trim: false,
            data_valid: true,
            curve: CurveBuild::default(),
            surfaces: Vec::new(),
            trims: Vec::new(),
        }
    }
}

/// Reports GLU NURBS error `n` (1 to 37).
fn nurbs_error(sink: &mut dyn Sink, n: u32) {
    sink.error(GLU_NURBS_ERROR1 - 1 + n);
}

impl Nurbs {
    pub fn is_tessellator(&self) -> bool {
        self.tessellator
    }

    /// `gluNurbsProperty`.
    pub fn set_property(&mut self, sink: &mut dyn Sink, property: GLenum, value: f32) {
        match property {
            GLU_AUTO_LOAD_MATRIX => self.auto_load = value != 0.0,
            GLU_CULLING => self.culling = value != 0.0,
            GLU_SAMPLING_METHOD => {
                let method = match value {
                    v if v == GLU_PATH_LENGTH as f32 => Method::PathLength,
                    v if v == GLU_PARAMETRIC_ERROR as f32 => Method::ParametricError,
                    v if v == GLU_DOMAIN_DISTANCE as f32 => Method::DomainDistance,
                    v if v == GLU_OBJECT_PARAMETRIC_ERROR as f32 => Method::ObjectParametricError,
                    v if v == GLU_OBJECT_PATH_LENGTH as f32 => Method::ObjectPathLength,
                    _ => return sink.error(GLU_INVALID_VALUE),
                };
                if matches!(method, Method::ObjectParametricError | Method::ObjectPathLength) {
                    // Object space: view independent.
                    self.auto_load = false;
                    self.sampling.matrix = IDENTITY;
                }
                self.sampling.method = method;
            }
            GLU_SAMPLING_TOLERANCE => self.sampling.pixel_tolerance = value,
            GLU_PARAMETRIC_TOLERANCE => self.sampling.parametric_tolerance = value,
            GLU_DISPLAY_MODE => match value {
                v if v == GLU_FILL as f32 => self.display = GLU_FILL,
                v if v == GLU_OUTLINE_POLYGON as f32 => self.display = GLU_OUTLINE_POLYGON,
                v if v == GLU_OUTLINE_PATCH as f32 => self.display = GLU_OUTLINE_PATCH,
                _ => sink.error(GLU_INVALID_VALUE),
            },
            GLU_U_STEP => {
                self.sampling.s_steps = value.max(0.0);
                self.domain_rate[0] = value;
            }
            GLU_V_STEP => {
                self.sampling.t_steps = value.max(0.0);
                self.domain_rate[1] = value;
            }
            GLU_NURBS_MODE => match value {
                v if v == GLU_NURBS_RENDERER as f32 => self.tessellator = false,
                v if v == GLU_NURBS_TESSELLATOR as f32 => self.tessellator = true,
                _ => sink.error(GLU_INVALID_ENUM),
            },
            _ => sink.error(GLU_INVALID_ENUM),
        }
    }

    /// `gluGetNurbsProperty`; `None` (and the error) for an unknown one.
    pub fn property(&self, sink: &mut dyn Sink, property: GLenum) -> Option<f32> {
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        Some(match property {
            GLU_AUTO_LOAD_MATRIX => flag(self.auto_load),
            GLU_CULLING => flag(self.culling),
            GLU_SAMPLING_METHOD => {
                let m = match self.sampling.method {
                    Method::PathLength => GLU_PATH_LENGTH,
                    Method::ParametricError => GLU_PARAMETRIC_ERROR,
                    Method::DomainDistance => GLU_DOMAIN_DISTANCE,
                    Method::ObjectPathLength => GLU_OBJECT_PATH_LENGTH,
                    Method::ObjectParametricError => GLU_OBJECT_PARAMETRIC_ERROR,
                };
                m as f32
            }
            GLU_SAMPLING_TOLERANCE => self.sampling.pixel_tolerance,
            GLU_PARAMETRIC_TOLERANCE => self.sampling.parametric_tolerance,
            GLU_U_STEP => self.sampling.s_steps,
            GLU_V_STEP => self.sampling.t_steps,
            GLU_DISPLAY_MODE => self.display as f32,
            GLU_NURBS_MODE => {
                if self.tessellator {
                    GLU_NURBS_TESSELLATOR as f32
                } else {
                    GLU_NURBS_RENDERER as f32
                }
            }
            _ => {
                sink.error(GLU_INVALID_ENUM);
                return None;
            }
        })
    }

    /// `gluLoadSamplingMatrices` (column-major GL matrices).
    pub fn load_sampling_matrices(&mut self, model: &[f32; 16], proj: &[f32; 16], viewport: [i32; 4]) {
        self.cull_matrix = sampling::view_projection(model, proj);
        self.sampling.matrix = sampling::sampling_matrix(model, proj, viewport);
    }

    /// The start of a curve or surface: the GL's matrices when auto-loading.
    fn begin_render(&mut self, sink: &mut dyn Sink) {
        if self.auto_load
            && let Some((model, proj, viewport)) = sink.gl_matrices()
        {
            self.load_sampling_matrices(&model, &proj, viewport);
        }
    }

    pub fn begin_curve(&mut self, sink: &mut dyn Sink) {
        if self.in_curve != 0 {
            nurbs_error(sink, 6);
            self.end_curve(sink);
        }
        self.in_curve = 1;
        self.curve = CurveBuild::default();
        if !self.in_trim {
            self.begin_render(sink);
            self.data_valid = true;
        }
    }

    pub fn end_curve(&mut self, sink: &mut dyn Sink) {
        if self.in_curve == 0 {
            return nurbs_error(sink, 7);
        }
        self.in_curve = 0;
        let curve = std::mem::take(&mut self.curve);
        if self.in_trim {
            let Some(trim) = self.trims.last_mut() else { return };
            for (points, dim) in curve.pwl {
                let uv = points.chunks_exact(dim).map(|p| {
                    let w = if dim == 3 { p[2] } else { 1.0 };
                    [p[0] / w, p[1] / w]
                });
                trim.push(TrimPiece::Pwl(uv.collect()));
            }
            for map in curve.nurbs {
                if map.ty.kind != Kind::Trim {
                    nurbs_error(sink, 14);
                    self.data_valid = false;
                    continue;
                }
                trim.push(TrimPiece::Nurbs(map));
            }
            return;
        }
        if !self.data_valid {
            return;
        }
        if curve.nurbs.is_empty() {
            // SGI's library draws no piecewise-linear (or empty) curve.
            return nurbs_error(sink, 9);
        }
        self.draw_curve(sink, &curve.nurbs);
    }

    /// `gluNurbsCurve`; `read` gives the `count` control points of `dim`
    /// coordinates once the arguments are valid (`None`: a null pointer).
    pub fn nurbs_curve(
        &mut self,
        sink: &mut dyn Sink,
        knots: &[f32],
        stride: i32,
        order: i32,
        ty: GLenum,
        read: &mut dyn FnMut(usize, usize) -> Option<Vec<f32>>,
    ) {
        let Some(map_ty) = map_type(ty, false) else {
            return nurbs_error(sink, 35);
        };
        if stride < 0 {
            return nurbs_error(sink, 34);
        }
        if let Err(n) = bspline::validate(knots, order) {
            return nurbs_error(sink, n);
        }
        let order = order as usize;
        let Some(points) = read(knots.len() - order, map_ty.dim) else {
            self.data_valid = false;
            return nurbs_error(sink, 36);
        };
        if self.in_curve == 0 {
            self.begin_curve(sink);
            self.in_curve = 2;
        }
        if !self.curve.pwl.is_empty() {
            self.data_valid = false;
            return nurbs_error(sink, 24);
        }
        self.curve.nurbs.push(CurveMap {
            ty: map_ty,
            knots: knots.to_vec(),
            order,
            points,
        });
        if self.in_curve == 2 {
            self.end_curve(sink);
        }
    }

    /// `gluPwlCurve`; `read` gives `count` points of `dim` coordinates.
    pub fn pwl_curve(
        &mut self,
        sink: &mut dyn Sink,
        count: i32,
        stride: i32,
        ty: GLenum,
        read: &mut dyn FnMut(usize, usize) -> Option<Vec<f32>>,
    ) {
        let Some(map_ty) = map_type(ty, false) else {
            return nurbs_error(sink, 35);
        };
        if map_ty.kind != Kind::Trim {
            self.data_valid = false;
            return nurbs_error(sink, 22);
        }
        if count < 0 {
            self.data_valid = false;
            return nurbs_error(sink, 33);
        }
        if stride < 0 {
            self.data_valid = false;
            return nurbs_error(sink, 34);
        }
        if !self.in_trim {
            return nurbs_error(sink, 19);
        }
        let Some(points) = read(count as usize, map_ty.dim) else {
            self.data_valid = false;
            return nurbs_error(sink, 36);
        };
        if self.in_curve == 0 {
            self.begin_curve(sink);
            self.in_curve = 2;
        }
        if !self.curve.nurbs.is_empty() {
            self.data_valid = false;
            return nurbs_error(sink, 21);
        }
        self.curve.pwl.push((points, map_ty.dim));
        if self.in_curve == 2 {
            self.end_curve(sink);
        }
    }

    pub fn begin_surface(&mut self, sink: &mut dyn Sink) {
        if self.in_surface != 0 {
            nurbs_error(sink, 27);
            self.end_surface(sink);
        }
        self.in_surface = 1;
        self.begin_render(sink);
        self.data_valid = true;
        self.surfaces.clear();
        self.trims.clear();
    }

    pub fn end_surface(&mut self, sink: &mut dyn Sink) {
        if self.in_trim {
            nurbs_error(sink, 12);
            self.end_trim(sink);
        }
        if self.in_surface == 0 {
            return nurbs_error(sink, 13);
        }
        self.in_surface = 0;
        let surfaces = std::mem::take(&mut self.surfaces);
        let trims = std::mem::take(&mut self.trims);
        if self.data_valid {
            self.draw_surface(sink, &surfaces, &trims);
        }
    }

    pub fn begin_trim(&mut self, sink: &mut dyn Sink) {
        if self.in_surface == 0 {
            nurbs_error(sink, 15);
            self.begin_surface(sink);
            self.in_surface = 2;
        }
        if self.in_trim {
            nurbs_error(sink, 16);
            self.end_trim(sink);
        }
        self.in_trim = true;
        self.trims.push(Vec::new());
    }

    pub fn end_trim(&mut self, sink: &mut dyn Sink) {
        if !self.in_trim {
            return nurbs_error(sink, 17);
        }
        self.in_trim = false;
        if self.trims.last().is_none_or(|t| t.is_empty()) {
            nurbs_error(sink, 18);
            self.data_valid = false;
        }
    }

    /// `gluNurbsSurface`; `read` gives `s_count × t_count` control points.
    #[allow(clippy::too_many_arguments)]
    pub fn nurbs_surface(
        &mut self,
        sink: &mut dyn Sink,
        s_knots: &[f32],
        t_knots: &[f32],
        strides: [i32; 2],
        orders: [i32; 2],
        ty: GLenum,
        read: &mut dyn FnMut(usize, usize, usize) -> Option<Vec<f32>>,
    ) {
        let Some(map_ty) = map_type(ty, true) else {
            return nurbs_error(sink, 35);
        };
        if strides[0] < 0 || strides[1] < 0 {
            return nurbs_error(sink, 34);
        }
        for (knots, order) in [(s_knots, orders[0]), (t_knots, orders[1])] {
            if let Err(n) = bspline::validate(knots, order) {
                return nurbs_error(sink, n);
            }
        }
        let order = [orders[0] as usize, orders[1] as usize];
        let Some(points) = read(s_knots.len() - order[0], t_knots.len() - order[1], map_ty.dim) else {
            self.data_valid = false;
            return nurbs_error(sink, 36);
        };
        if self.in_surface == 0 {
            self.begin_surface(sink);
            self.in_surface = 2;
        }
        self.surfaces.push(SurfaceMap {
            ty: map_ty,
            knots: [s_knots.to_vec(), t_knots.to_vec()],
            order,
            points,
        });
        if self.in_surface == 2 {
            self.end_surface(sink);
        }
    }

    /// Whether culling is on and every control point is outside one plane
    /// of the view volume.
    fn culled(&self, points: &[f32], ty: MapType) -> bool {
        if !self.culling {
            return false;
        }
        let clip = sampling::transform(&self.cull_matrix, points, ty.dim, ty.rational);
        (0..6).any(|plane| {
            clip.iter().all(|p| {
                let (x, w) = (p[plane / 2], p[3]);
                if plane % 2 == 0 { x < -w } else { x > w }
            })
        })
    }

    /// Samples and draws a curve: a line strip per Bezier span (or per
    /// piece of a span SGI's sampling subdivides).
    fn draw_curve(&self, sink: &mut dyn Sink, maps: &[CurveMap]) {
        let vertex_index = maps.iter().position(|m| m.ty.kind == Kind::Vertex);
        if let Some(v) = vertex_index
            && self.culled(&maps[v].points, maps[v].ty)
        {
            return;
        }
        let spans: Vec<Vec<BezierCurve>> = maps.iter().map(BezierCurve::all).collect();
        let lists: Vec<&[BezierCurve]> = spans.iter().map(|v| v.as_slice()).collect();
        for [from, to] in breakpoint_intervals(&lists) {
            let mut pieces = Vec::new();
            match vertex_index.and_then(|v| containing(&spans[v], from, to)) {
                Some(v) => {
                    let spts = sampling::transform(&self.sampling.matrix, &v.points, v.dim, v.rational);
                    let spts = restrict(spts, [v.from, v.to], [from, to]);
                    self.split_curve(spts, from, to, MAX_SUBDIVISIONS, &mut pieces);
                }
                // Maps other than the vertex map are not sampled: one step
                // the span long, so SGI's count is 1 + 1.
                None => pieces.push((from, to, 2)),
            }
            let eval: Vec<&BezierCurve> = spans.iter().filter_map(|s| containing(s, from, to)).collect();
            for (u0, u1, n) in pieces {
                emit_curve_piece(sink, &eval, maps, u0, u1, n);
            }
        }
    }

    /// SGI's `samplingSplit` for curves: halves a span until its step size
    /// respects the u step limit, and returns (from, to, steps) pieces.
    fn split_curve(&self, mut spts: Vec<HPoint>, from: f32, to: f32, depth: u32, out: &mut Vec<(f32, f32, usize)>) {
        let range = to - from;
        let (mut step, min) = sampling::curve_step(&self.sampling, &spts, range);
        // SGI clamps by a factor of 0 (no clamping factor is set).
        let needs = step < min;
        if needs {
            step = 0.0;
        }
        let step = step.min(range);
        if needs && depth > 0 {
            let mid = (from + to) * 0.5;
            let lower = sampling::subdivide(&mut spts, (mid - from) / range);
            self.split_curve(lower, from, mid, depth - 1, out);
            self.split_curve(spts, mid, to, depth - 1, out);
        } else {
            let n = if step > 0.0 {
                1.0 + (range / step).floor()
            } else {
                MAX_STEPS
            };
            out.push((from, to, n.min(MAX_STEPS) as usize));
        }
    }

    fn draw_surface(&self, sink: &mut dyn Sink, maps: &[SurfaceMap], trims: &[Vec<TrimPiece>]) {
        let Some(vertex) = maps.iter().find(|m| m.ty.kind == Kind::Vertex) else {
            if !maps.is_empty() {
                nurbs_error(sink, 8);
            }
            return;
        };
        if self.culled(&vertex.points, vertex.ty) {
            return;
        }
        let settings = surface::Settings {
            sampling: &self.sampling,
            domain_rate: self.domain_rate,
            display: self.display,
            cull: self.culling.then_some(&self.cull_matrix),
            last_patch_first: self.tessellator,
        };
        surface::draw(sink, &settings, maps, trims);
    }
}

/// One Bezier span of a curve map, in single precision.
#[derive(Clone, Debug)]
pub struct BezierCurve {
    pub from: f32,
    pub to: f32,
    pub dim: usize,
    pub rational: bool,
    pub points: Vec<f32>,
}

impl BezierCurve {
    /// Every span of a map.
    pub fn all(map: &CurveMap) -> Vec<BezierCurve> {
        let points: Vec<f64> = map.points.iter().map(|&p| f64::from(p)).collect();
        bspline::spans(&map.knots, map.order)
            .into_iter()
            .map(|s| BezierCurve {
                from: s.from,
                to: s.to,
                dim: map.ty.dim,
                rational: map.ty.rational,
                points: bspline::bezier_points(&map.knots, map.order, &points, map.ty.dim, s)
                    .into_iter()
                    .map(|p| p as f32)
                    .collect(),
            })
            .collect()
    }

    /// The map's value at `u` (its coordinates as stored).
    pub fn eval(&self, u: f32) -> Vec<f32> {
        let order = self.points.len() / self.dim;
        let basis = bspline::bernstein(order, (u - self.from) / (self.to - self.from));
        (0..self.dim)
            .map(|c| {
                let mut sum = 0.0f32;
                for (k, b) in basis.iter().enumerate() {
                    sum += b * self.points[k * self.dim + c];
                }
                sum
            })
            .collect()
    }
}

/// Anything with a parameter range.
pub trait Ranged {
    fn range(&self) -> [f32; 2];
}

impl Ranged for BezierCurve {
    fn range(&self) -> [f32; 2] {
        [self.from, self.to]
    }
}

/// The span of `list` that covers `[from, to]`.
pub fn containing<T: Ranged>(list: &[T], from: f32, to: f32) -> Option<&T> {
    list.iter().find(|s| {
        let [a, b] = s.range();
        a <= from && to <= b
    })
}

/// The intervals between the breakpoints of every map, over the range
/// they all cover.
pub fn breakpoint_intervals<T: Ranged>(lists: &[&[T]]) -> Vec<[f32; 2]> {
    let lo = lists
        .iter()
        .filter_map(|l| l.first())
        .map(|s| s.range()[0])
        .fold(f32::MIN, f32::max);
    let hi = lists
        .iter()
        .filter_map(|l| l.last())
        .map(|s| s.range()[1])
        .fold(f32::MAX, f32::min);
    let mut points: Vec<f32> = lists
        .iter()
        .flat_map(|l| l.iter().flat_map(|s| s.range()))
        .filter(|&p| p >= lo && p <= hi)
        .collect();
    points.sort_by(f32::total_cmp);
    points.dedup();
    points.windows(2).map(|w| [w[0], w[1]]).collect()
}

/// A span's control points cut down from `span` to `part` (when other
/// maps' knots split it).
fn restrict(mut points: Vec<HPoint>, span: [f32; 2], part: [f32; 2]) -> Vec<HPoint> {
    if span[0] != part[0] {
        sampling::subdivide(&mut points, (part[0] - span[0]) / (span[1] - span[0]));
    }
    if span[1] != part[1] {
        points = sampling::subdivide(&mut points, (part[1] - part[0]) / (span[1] - part[0]));
    }
    points
}

/// One line strip of `steps` segments over `[u0, u1]`: at each point the
/// texture coordinates, colour, normal and vertex, in SGI's order.
fn emit_curve_piece(sink: &mut dyn Sink, spans: &[&BezierCurve], maps: &[CurveMap], u0: f32, u1: f32, steps: usize) {
    if steps == 0 {
        return;
    }
    let find = |kind: Kind| {
        maps.iter()
            .zip(spans)
            .rev()
            .find(|(m, _)| m.ty.kind == kind)
            .map(|(_, s)| *s)
    };
    let (tex, color, normal, vertex) = (
        find(Kind::TexCoord),
        find(Kind::Color),
        find(Kind::Normal),
        find(Kind::Vertex),
    );
    let du = (u1 - u0) / steps as f32;
    sink.begin(GL_LINE_STRIP);
    for i in 0..=steps {
        let u = if i == steps { u1 } else { u0 + i as f32 * du };
        if let Some(s) = tex {
            sink.tex_coord(&s.eval(u));
        }
        if let Some(s) = color {
            sink.color(&s.eval(u));
        }
        if let Some(s) = normal {
            let n = s.eval(u);
            sink.normal([n[0], n[1], n[2]]);
        }
        if let Some(s) = vertex {
            sink.vertex(&s.eval(u));
        }
    }
    sink.end();
}
