//! Evaluators (OpenGL 1.5 §5.1): one- and two-dimensional Bézier maps for
//! each vertex attribute, their grids, and evaluation. An evaluated point
//! goes down the same path as `glColor`/`glNormal`/`glTexCoord`/`glVertex`,
//! and leaves the current values as they were (as Mesa does).
//!
//! Maps are stored in single precision whatever the command's type, and
//! evaluated with Mesa's Horner scheme for Bernstein polynomials.

use super::context::Context;
use super::error::{GlError, GlResult};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use glam::{Vec3, Vec4};

/// The largest order of a map (Mesa's `MAX_EVAL_ORDER`).
pub const MAX_EVAL_ORDER: usize = 30;

/// The nine map targets in enum order (`GL_MAP1_COLOR_4` … `GL_MAP1_VERTEX_4`
/// and the same for `GL_MAP2_*`): components and default control point.
const TARGETS: [(usize, [f32; 4]); 9] = [
    (4, [1.0, 1.0, 1.0, 1.0]), // colour
    (1, [1.0, 0.0, 0.0, 0.0]), // index
    (3, [0.0, 0.0, 1.0, 0.0]), // normal
    (1, [0.0; 4]),             // texture coordinates 1-4
    (2, [0.0; 4]),
    (3, [0.0; 4]),
    (4, [0.0, 0.0, 0.0, 1.0]),
    (3, [0.0; 4]), // vertex 3
    (4, [0.0, 0.0, 0.0, 1.0]),
];
const COLOR: usize = 0;
const NORMAL: usize = 2;
const TEX1: usize = 3;
const VERTEX3: usize = 7;
const VERTEX4: usize = 8;

/// One map: orders, domain and control points (`(i·vorder + j)·k`).
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub order: [usize; 2],
    pub domain: [f32; 4],
    pub points: Vec<f32>,
}

impl Map {
    fn default_for(target: usize) -> Map {
        let (k, p) = TARGETS[target];
        Map {
            order: [1, 1],
            domain: [0.0, 1.0, 0.0, 1.0],
            points: p[..k].to_vec(),
        }
    }
}

/// `glMapGrid`: segments and domain per dimension.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub segments: [i32; 2],
    pub domain: [f32; 4],
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            segments: [1, 1],
            domain: [0.0, 1.0, 0.0, 1.0],
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct EvalState {
    maps1: Vec<Map>,
    maps2: Vec<Map>,
    pub grid1: Grid,
    pub grid2: Grid,
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            maps1: (0..9).map(Map::default_for).collect(),
            maps2: (0..9).map(Map::default_for).collect(),
            grid1: Grid::default(),
            grid2: Grid::default(),
        }
    }
}

/// The map index and dimension (1 or 2) of a `GL_MAP1_*`/`GL_MAP2_*` target.
fn target_index(target: GLenum) -> Option<(usize, usize)> {
    match target {
        GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 => Some(((target - GL_MAP1_COLOR_4) as usize, 1)),
        GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => Some(((target - GL_MAP2_COLOR_4) as usize, 2)),
        _ => None,
    }
}

/// The components a target's points have (0 for a bad target).
pub fn components(target: GLenum) -> usize {
    target_index(target).map_or(0, |(i, _)| TARGETS[i].0)
}

/// The validated arguments of one dimension of `glMap1`/`glMap2`.
pub struct Axis {
    pub lo: f32,
    pub hi: f32,
    pub stride: i32,
    pub order: i32,
}

/// Checks a dimension's domain and order as Mesa does (before the target).
pub fn check_axis(a: &Axis) -> GlResult {
    if a.lo == a.hi {
        return Err(GlError::InvalidValue);
    }
    if a.order < 1 || a.order as usize > MAX_EVAL_ORDER {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

impl EvalState {
    /// `glMap1`/`glMap2` with points already copied (`points[(i·vorder + j)·k]`).
    pub fn set_map(&mut self, target: GLenum, order: [usize; 2], domain: [f32; 4], points: Vec<f32>) -> GlResult {
        let (i, dim) = target_index(target).ok_or(GlError::InvalidEnum)?;
        let map = Map { order, domain, points };
        if dim == 1 {
            self.maps1[i] = map;
        } else {
            self.maps2[i] = map;
        }
        Ok(())
    }

    pub fn map(&self, target: GLenum) -> Option<&Map> {
        let (i, dim) = target_index(target)?;
        Some(if dim == 1 { &self.maps1[i] } else { &self.maps2[i] })
    }

    /// `glGetMap`: the coefficients, orders or domain of a map.
    pub fn query(&self, target: GLenum, query: GLenum) -> GlResult<Vec<f64>> {
        let (_, dim) = target_index(target).ok_or(GlError::InvalidEnum)?;
        let m = self.map(target).ok_or(GlError::InvalidEnum)?;
        Ok(match query {
            GL_COEFF => m.points.iter().map(|&p| f64::from(p)).collect(),
            GL_ORDER => m.order[..dim].iter().map(|&o| o as f64).collect(),
            GL_DOMAIN => m.domain[..2 * dim].iter().map(|&d| f64::from(d)).collect(),
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

/// Copies control points from a strided C array (read by `read(index)`).
pub fn gather(order: [usize; 2], strides: [usize; 2], k: usize, read: impl Fn(usize) -> f32) -> Vec<f32> {
    let mut out = Vec::with_capacity(order[0] * order[1] * k);
    for i in 0..order[0] {
        for j in 0..order[1] {
            for c in 0..k {
                out.push(read(i * strides[0] + j * strides[1] + c));
            }
        }
    }
    out
}

/// A Bézier curve of `order` points of `k` components (point i at
/// `cp[i·step..]`) at t in [0, 1], by Horner's rule in (1 − t).
fn bezier(cp: &[f32], step: usize, k: usize, order: usize, t: f32) -> [f32; 4] {
    let mut out = [0.0f32; 4];
    if order < 2 {
        out[..k].copy_from_slice(&cp[..k]);
        return out;
    }
    let s = 1.0 - t;
    let mut coeff = (order - 1) as f32;
    for c in 0..k {
        out[c] = s * cp[c] + coeff * t * cp[step + c];
    }
    let mut power = t * t;
    for i in 2..order {
        coeff *= (order - i) as f32;
        coeff *= 1.0 / i as f32;
        for c in 0..k {
            out[c] = s * out[c] + coeff * power * cp[i * step + c];
        }
        power *= t;
    }
    out
}

/// The map at normalized (u, v): the curves along the longer direction
/// first, then one curve across them.
fn surface(m: &Map, k: usize, u: f32, v: f32) -> [f32; 4] {
    let [uo, vo] = m.order;
    let row = vo * k;
    let mut across = Vec::with_capacity(uo.max(vo) * k);
    if vo > uo {
        // A curve in u for each j, then one in v.
        for j in 0..vo {
            across.extend_from_slice(&bezier(&m.points[j * k..], row, k, uo, u)[..k]);
        }
        bezier(&across, k, k, vo, v)
    } else {
        for i in 0..uo {
            across.extend_from_slice(&bezier(&m.points[i * row..], k, k, vo, v)[..k]);
        }
        bezier(&across, k, k, uo, u)
    }
}

/// The partial derivatives of a map (up to a positive factor) at (u, v),
/// from the Bézier patches of differences of neighbouring points.
fn derivatives(m: &Map, k: usize, u: f32, v: f32) -> ([f32; 4], [f32; 4]) {
    let [uo, vo] = m.order;
    let point = |i: usize, j: usize, c: usize| m.points[(i * vo + j) * k + c];
    let diff = |du: usize, dv: usize| -> [f32; 4] {
        let (no, nv) = (uo - du, vo - dv);
        if no == 0 || nv == 0 {
            return [0.0; 4];
        }
        let mut pts = Vec::with_capacity(no * nv * k);
        for i in 0..no {
            for j in 0..nv {
                for c in 0..k {
                    pts.push(point(i + du, j + dv, c) - point(i, j, c));
                }
            }
        }
        surface(
            &Map {
                order: [no, nv],
                domain: m.domain,
                points: pts,
            },
            k,
            u,
            v,
        )
    };
    (diff(1, 0), diff(0, 1))
}

fn unit(m: &Map, x: f32, axis: usize) -> f32 {
    (x - m.domain[2 * axis]) * (1.0 / (m.domain[2 * axis + 1] - m.domain[2 * axis]))
}

/// The texture map with the most components among the enabled ones.
fn texture_map(enabled: &dyn Fn(usize) -> bool) -> Option<usize> {
    (TEX1..TEX1 + 4).rev().find(|&i| enabled(i))
}

fn enabled(ctx: &Context, dim: usize, i: usize) -> bool {
    let base = if dim == 1 { GL_MAP1_COLOR_4 } else { GL_MAP2_COLOR_4 };
    ctx.state().other_enables.contains(&(base + i as GLenum))
}

/// Feeds one evaluated point: colour, normal and texture coordinates from
/// their maps, then the vertex; the current values are restored after.
fn emit(ctx: &mut Context, dim: usize, at: &dyn Fn(&Map, usize) -> [f32; 4], auto_normal: Option<Vec3>) {
    let vertex_map = if enabled(ctx, dim, VERTEX4) {
        VERTEX4
    } else if enabled(ctx, dim, VERTEX3) {
        VERTEX3
    } else {
        return; // no vertex map: nothing at all
    };
    let maps = if dim == 1 { &ctx.eval.maps1 } else { &ctx.eval.maps2 };
    let value = |i: usize| at(&maps[i], TARGETS[i].0);
    let color = enabled(ctx, dim, COLOR).then(|| value(COLOR));
    let normal = enabled(ctx, dim, NORMAL).then(|| value(NORMAL));
    let tex = texture_map(&|i| enabled(ctx, dim, i)).map(|i| (i, value(i)));
    let p = value(vertex_map);

    let saved = ctx.current;
    if let Some(c) = color {
        ctx.set_color(Vec4::from_array(c));
    }
    if let Some(n) = auto_normal.or(normal.map(|n| Vec3::new(n[0], n[1], n[2]))) {
        ctx.set_normal(n);
    }
    if let Some((i, t)) = tex {
        let k = TARGETS[i].0;
        let mut full = [0.0, 0.0, 0.0, 1.0];
        full[..k].copy_from_slice(&t[..k]);
        ctx.set_texcoord(Vec4::from_array(full));
    }
    let w = if vertex_map == VERTEX4 { p[3] } else { 1.0 };
    super::lists::run_vertex(ctx, [p[0], p[1], p[2], w]);
    ctx.current = saved;
}

/// `glEvalCoord1`.
pub fn eval_coord1(ctx: &mut Context, u: f32) {
    emit(ctx, 1, &|m, k| bezier(&m.points, k, k, m.order[0], unit(m, u, 0)), None);
}

/// `glEvalCoord2`, with `GL_AUTO_NORMAL` the normalized cross product of
/// the vertex map's partial derivatives.
pub fn eval_coord2(ctx: &mut Context, u: f32, v: f32) {
    let auto = ctx.state().other_enables.contains(&GL_AUTO_NORMAL);
    let vertex_map = if enabled(ctx, 2, VERTEX4) {
        Some(VERTEX4)
    } else if enabled(ctx, 2, VERTEX3) {
        Some(VERTEX3)
    } else {
        None
    };
    let normal = match vertex_map {
        Some(i) if auto => {
            let m = &ctx.eval.maps2[i];
            let k = TARGETS[i].0;
            let (uu, vv) = (unit(m, u, 0), unit(m, v, 1));
            let (mut du, mut dv) = derivatives(m, k, uu, vv);
            if k == 4 {
                // The derivative of (x, y, z)/w, times w².
                let p = surface(m, k, uu, vv);
                for d in [&mut du, &mut dv] {
                    let d3 = d[3];
                    for c in 0..3 {
                        d[c] = d[c] * p[3] - d3 * p[c];
                    }
                }
            }
            let n = Vec3::new(du[0], du[1], du[2]).cross(Vec3::new(dv[0], dv[1], dv[2]));
            let len = n.length();
            Some(if len != 0.0 { n / len } else { n })
        }
        _ => None,
    };
    emit(ctx, 2, &|m, k| surface(m, k, unit(m, u, 0), unit(m, v, 1)), normal);
}

/// `glMapGrid1`/`glMapGrid2` (`vn` 0 for the one-dimensional grid).
pub fn map_grid(ctx: &mut Context, un: i32, u: [f32; 2], vn: Option<(i32, [f32; 2])>) -> GlResult {
    if un < 1 || vn.is_some_and(|(n, _)| n < 1) {
        return Err(GlError::InvalidValue);
    }
    match vn {
        None => {
            ctx.eval.grid1 = Grid {
                segments: [un, 1],
                domain: [u[0], u[1], 0.0, 1.0],
            }
        }
        Some((vn, v)) => {
            ctx.eval.grid2 = Grid {
                segments: [un, vn],
                domain: [u[0], u[1], v[0], v[1]],
            }
        }
    }
    Ok(())
}

fn step(g: &Grid, axis: usize) -> f32 {
    (g.domain[2 * axis + 1] - g.domain[2 * axis]) / g.segments[axis] as f32
}

/// `glEvalPoint1`.
pub fn eval_point1(ctx: &mut Context, i: i32) {
    let g = ctx.eval.grid1;
    eval_coord1(ctx, i as f32 * step(&g, 0) + g.domain[0]);
}

/// `glEvalPoint2`.
pub fn eval_point2(ctx: &mut Context, i: i32, j: i32) {
    let g = ctx.eval.grid2;
    eval_coord2(
        ctx,
        i as f32 * step(&g, 0) + g.domain[0],
        j as f32 * step(&g, 1) + g.domain[2],
    );
}

/// The most grid points one `glEvalMesh` evaluates; a larger mesh raises
/// `GL_OUT_OF_MEMORY` instead of running for hours.
const MAX_MESH_POINTS: i64 = 1 << 22;

fn count(from: i32, to: i32) -> i64 {
    (i64::from(to) - i64::from(from) + 1).max(0)
}

/// Grid values from index `from` to `to`, the step accumulated in single
/// precision as Mesa does.
fn grid_values(start: f32, d: f32, from: i32, to: i32) -> Vec<f32> {
    let mut out = Vec::with_capacity(count(from, to) as usize);
    let mut x = start + from as f32 * d;
    for _ in from..=to {
        out.push(x);
        x += d;
    }
    out
}

/// `glEvalMesh1`: points or a line strip over the grid.
pub fn eval_mesh1(ctx: &mut Context, mode: GLenum, i1: i32, i2: i32) -> GlResult {
    let prim = match mode {
        GL_POINT => GL_POINTS,
        GL_LINE => GL_LINE_STRIP,
        _ => return Err(GlError::InvalidEnum),
    };
    if !enabled(ctx, 1, VERTEX3) && !enabled(ctx, 1, VERTEX4) {
        return Ok(());
    }
    if count(i1, i2) > MAX_MESH_POINTS {
        return Err(GlError::OutOfMemory);
    }
    let g = ctx.eval.grid1;
    let us = grid_values(g.domain[0], step(&g, 0), i1, i2);
    ctx.begin(prim)?;
    for u in us {
        eval_coord1(ctx, u);
    }
    ctx.end()
}

/// `glEvalMesh2`: points, lines along both directions, or triangle strips
/// (one per row, as Mesa draws them).
pub fn eval_mesh2(ctx: &mut Context, mode: GLenum, i: [i32; 2], j: [i32; 2]) -> GlResult {
    if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
        return Err(GlError::InvalidEnum);
    }
    if !enabled(ctx, 2, VERTEX3) && !enabled(ctx, 2, VERTEX4) {
        return Ok(());
    }
    if count(i[0], i[1]).saturating_mul(count(j[0], j[1])) > MAX_MESH_POINTS {
        return Err(GlError::OutOfMemory);
    }
    let g = ctx.eval.grid2;
    let (du, dv) = (step(&g, 0), step(&g, 1));
    let us = grid_values(g.domain[0], du, i[0], i[1]);
    let vs = grid_values(g.domain[2], dv, j[0], j[1]);
    match mode {
        GL_POINT => {
            ctx.begin(GL_POINTS)?;
            for &v in &vs {
                for &u in &us {
                    eval_coord2(ctx, u, v);
                }
            }
            ctx.end()?;
        }
        GL_LINE => {
            for &v in &vs {
                ctx.begin(GL_LINE_STRIP)?;
                for &u in &us {
                    eval_coord2(ctx, u, v);
                }
                ctx.end()?;
            }
            for &u in &us {
                ctx.begin(GL_LINE_STRIP)?;
                for &v in &vs {
                    eval_coord2(ctx, u, v);
                }
                ctx.end()?;
            }
        }
        _ => {
            for &v in vs.iter().take(vs.len().saturating_sub(1)) {
                ctx.begin(GL_TRIANGLE_STRIP)?;
                for &u in &us {
                    eval_coord2(ctx, u, v);
                    eval_coord2(ctx, u, v + dv);
                }
                ctx.end()?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Bernstein form written out: Σ C(n, i) tⁱ (1 − t)ⁿ⁻ⁱ Pᵢ.
    fn bernstein(points: &[f32], t: f64) -> f64 {
        let n = points.len() - 1;
        let mut c = 1.0;
        let mut sum = 0.0;
        for (i, &p) in points.iter().enumerate() {
            sum += c * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32) * f64::from(p);
            c = c * (n - i) as f64 / (i + 1) as f64;
        }
        sum
    }

    #[test]
    fn horner_evaluation_is_the_bernstein_polynomial() {
        let points = [0.5f32, -2.0, 3.0, 1.25, -0.75, 2.0];
        for order in 1..=points.len() {
            for step in 0..=10 {
                let t = step as f32 / 10.0;
                let got = bezier(&points, 1, 1, order, t)[0];
                let want = bernstein(&points[..order], f64::from(t));
                assert!(
                    (f64::from(got) - want).abs() < 1e-5,
                    "order {order} t {t}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn a_surface_is_a_curve_of_curves_in_either_order() {
        // A 2 × 3 patch of one component: P(i, j) = i + 10 j.
        let points: Vec<f32> = (0..2).flat_map(|i| (0..3).map(move |j| (i + 10 * j) as f32)).collect();
        let m = Map {
            order: [2, 3],
            domain: [0.0, 1.0, 0.0, 1.0],
            points,
        };
        // Bilinear in i and quadratic in j with equally spaced control
        // values: the patch is u + 20 v.
        for (u, v) in [(0.0, 0.0), (0.25, 0.5), (1.0, 0.75), (0.6, 1.0)] {
            let p = surface(&m, 1, u, v)[0];
            assert!((p - (u + 20.0 * v)).abs() < 1e-5, "({u}, {v}): {p}");
        }
        let (du, dv) = derivatives(&m, 1, 0.3, 0.3);
        assert!(du[0] > 0.0 && dv[0] > 0.0);
        // 3 × 2: evaluated along v first; the patch is 2u + 10v.
        let points: Vec<f32> = (0..3).flat_map(|i| (0..2).map(move |j| (i + 10 * j) as f32)).collect();
        let m = Map {
            order: [3, 2],
            domain: [0.0, 1.0, 0.0, 1.0],
            points,
        };
        for (u, v) in [(0.0, 0.0), (0.25, 0.5), (1.0, 0.75)] {
            let p = surface(&m, 1, u, v)[0];
            assert!((p - (2.0 * u + 10.0 * v)).abs() < 1e-5, "({u}, {v}): {p}");
        }
    }

    #[test]
    fn map_checks_follow_mesa() {
        let ok = Axis {
            lo: 0.0,
            hi: 1.0,
            stride: 3,
            order: 4,
        };
        assert_eq!(check_axis(&ok), Ok(()));
        assert_eq!(check_axis(&Axis { hi: 0.0, ..ok }), Err(GlError::InvalidValue));
        assert_eq!(check_axis(&Axis { order: 0, ..ok }), Err(GlError::InvalidValue));
        assert_eq!(check_axis(&Axis { order: 31, ..ok }), Err(GlError::InvalidValue));
        assert_eq!(components(GL_MAP2_TEXTURE_COORD_2), 2);
        assert_eq!(components(GL_MAP1_VERTEX_4), 4);
        assert_eq!(components(0x1234), 0);
        let mut s = EvalState::default();
        assert_eq!(s.query(GL_MAP2_NORMAL, GL_COEFF), Ok(vec![0.0, 0.0, 1.0]));
        assert_eq!(
            s.set_map(0x1234, [1, 1], [0.0, 1.0, 0.0, 1.0], vec![0.0]),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(s.query(GL_MAP1_INDEX, 0x1234), Err(GlError::InvalidEnum));
    }
}
