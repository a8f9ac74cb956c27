//! How finely a Bezier span is sampled: SGI's step sizes for each sampling
//! method, computed as SGI's library computes them (single precision, on
//! the control points carried into sampling space by the sampling matrix).

/// A 4×4 matrix as SGI's library stores one: `m[row][column]`, applied to
/// row vectors (`p · m`), so `m[3]` is the translation.
pub type Matrix = [[f32; 4]; 4];

pub const IDENTITY: Matrix = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// The sampling methods of `GLU_SAMPLING_METHOD`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    PathLength,
    ParametricError,
    DomainDistance,
    ObjectPathLength,
    ObjectParametricError,
}

/// The sampling settings of a NURBS object.
#[derive(Clone, Copy, Debug)]
pub struct Sampling {
    pub method: Method,
    /// `GLU_SAMPLING_TOLERANCE` (pixels).
    pub pixel_tolerance: f32,
    /// `GLU_PARAMETRIC_TOLERANCE`.
    pub parametric_tolerance: f32,
    /// `GLU_U_STEP`, `GLU_V_STEP` (never negative).
    pub s_steps: f32,
    pub t_steps: f32,
    /// Object coordinates to (x, y in pixels, 0, w).
    pub matrix: Matrix,
}

/// `model · projection` scaled so that x and y are in pixels (z dropped),
/// as SGI's `loadSamplingMatrix` builds it; `model` and `proj` are
/// column-major as GL returns them, which is `m[row][column]` for row vectors.
pub fn sampling_matrix(model: &[f32; 16], proj: &[f32; 16], viewport: [i32; 4]) -> Matrix {
    let v = view_projection(model, proj);
    let (xsize, ysize) = (0.5 * viewport[2] as f32, 0.5 * viewport[3] as f32);
    std::array::from_fn(|r| [v[r][0] * xsize, v[r][1] * ysize, 0.0, v[r][3]])
}

/// `model · projection` for row vectors (the culling matrix).
pub fn view_projection(model: &[f32; 16], proj: &[f32; 16]) -> Matrix {
    std::array::from_fn(|r| std::array::from_fn(|c| (0..4).map(|k| model[r * 4 + k] * proj[k * 4 + c]).sum()))
}

/// A homogeneous point in sampling (or culling) space.
pub type HPoint = [f32; 4];

/// Carries control points (`dim` coordinates each, the last one w when
/// `rational`) through `m`.
pub fn transform(m: &Matrix, points: &[f32], dim: usize, rational: bool) -> Vec<HPoint> {
    points
        .chunks_exact(dim)
        .map(|p| {
            let (coords, w) = if rational {
                (&p[..dim - 1], p[dim - 1])
            } else {
                (p, 1.0)
            };
            std::array::from_fn(|c| {
                let mut sum = 0.0f32;
                for (k, x) in coords.iter().enumerate() {
                    sum += x * m[k][c];
                }
                sum + w * m[3][c]
            })
        })
        .collect()
}

/// Divides by w; `None` when the points' w differ in sign (they cross
/// infinity, so derivatives are undefined).
fn project(points: &[HPoint]) -> Option<Vec<[f32; 3]>> {
    let sign = |w: f32| (w > 0.0) as i32 - (w < 0.0) as i32;
    let s = sign(points.first()?[3]);
    points
        .iter()
        .map(|p| (sign(p[3]) == s).then(|| [p[0] / p[3], p[1] / p[3], p[2] / p[3]]))
        .collect()
}

/// The largest magnitude of the `partial`-th derivative of a Bezier span
/// over a parameter range (from its control points' differences).
fn partial_velocity(points: &[[f32; 3]], partial: usize, range: f32) -> f32 {
    let n = points.len();
    let mut d = points.to_vec();
    for t in 0..partial {
        for j in 0..n.saturating_sub(t + 1) {
            let next = d[j + 1];
            for (x, y) in d[j].iter_mut().zip(next) {
                *x = y - *x;
            }
        }
    }
    let mut factor = 1.0f32;
    let inverse = 1.0 / range;
    for t in (n.saturating_sub(partial)..n).rev() {
        factor *= t as f32 * inverse;
    }
    let max = d[..n.saturating_sub(partial)]
        .iter()
        .map(|p| p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
        .fold(0.0f32, f32::max);
    factor * max.sqrt()
}

/// A curve span's step size and the smallest step its `u` step count
/// allows (SGI's `Curve::getstepsize`); `points` are in sampling space.
pub fn curve_step(s: &Sampling, points: &[HPoint], range: f32) -> (f32, f32) {
    let fixed = |max: f32| {
        let step = if max >= 1.0 { range / max } else { range };
        (step, step)
    };
    match s.method {
        Method::DomainDistance => fixed(s.s_steps * range),
        Method::PathLength | Method::ParametricError => {
            let Some(p) = project(points) else {
                return fixed(s.s_steps);
            };
            let t = s.pixel_tolerance;
            let min = if s.s_steps > 0.0 { range / s.s_steps } else { 0.0 };
            let step = if s.method == Method::ParametricError {
                let d = partial_velocity(&p, 2, range);
                if d > 0.0 { (8.0 * t / d).sqrt() } else { range }
            } else {
                let d = partial_velocity(&p, 1, range);
                if d > 0.0 { t / d } else { range }
            };
            (step, min)
        }
        // SGI's curves sample the object-space methods at the u step rate.
        Method::ObjectPathLength | Method::ObjectParametricError => fixed(s.s_steps),
    }
}

/// Splits a span's homogeneous control points at `v` (0..1) by de
/// Casteljau: `points` becomes the upper part, the lower part is returned.
pub fn subdivide(points: &mut [HPoint], v: f32) -> Vec<HPoint> {
    let mv = 1.0 - v;
    let n = points.len();
    let mut lower = Vec::with_capacity(n);
    for level in 0..n {
        lower.push(points[0]);
        for i in 0..n - 1 - level {
            let next = points[i + 1];
            for (x, y) in points[i].iter_mut().zip(next) {
                *x = *x * mv + y * v;
            }
        }
    }
    lower
}

/// How SGI samples one patch (`Patch::getstepsize`): the interior step in
/// s and t, the steps along the four sides, and whether a direction needs
/// more steps than `GLU_U_STEP`/`GLU_V_STEP` allow (then SGI halves it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatchRates {
    pub step: [f32; 2],
    /// `side[0]`: s steps along t = t0 and t = t1; `side[1]`: t steps along
    /// s = s0 and s = s1.
    pub side: [[f32; 2]; 2],
    pub subdivide: [bool; 2],
}

/// The partial derivative (`partial` = s order, t order) control points of
/// a patch: their largest magnitude, and the largest along the first and
/// last line across `side` (0: the t = t0, t1 columns, 1: the s = s0, s1
/// rows), scaled to the parameter ranges as SGI's `calcPartialVelocity`.
fn surface_velocity(
    p: &[[f32; 3]],
    order: [usize; 2],
    partial: [usize; 2],
    range: [f32; 2],
    side: usize,
) -> (f32, [f32; 2]) {
    let [rows, cols] = order;
    let mut d = p.to_vec();
    let at = |i: usize, j: usize| i * cols + j;
    for level in 0..partial[0] {
        for i in 0..rows - 1 - level {
            for j in 0..cols {
                let next = d[at(i + 1, j)];
                for (x, y) in d[at(i, j)].iter_mut().zip(next) {
                    *x = y - *x;
                }
            }
        }
    }
    let live_rows = rows - partial[0];
    for level in 0..partial[1] {
        for j in 0..cols - 1 - level {
            for i in 0..live_rows {
                let next = d[at(i, j + 1)];
                for (x, y) in d[at(i, j)].iter_mut().zip(next) {
                    *x = y - *x;
                }
            }
        }
    }
    let live_cols = cols - partial[1];
    let mag = |i: usize, j: usize| {
        let v = d[at(i, j)];
        v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    };
    let mut max = 0.0f32;
    for i in 0..live_rows {
        for j in 0..live_cols {
            max = max.max(mag(i, j));
        }
    }
    let mut fac = 1.0f32;
    for (k, &n) in order.iter().enumerate() {
        let inverse = 1.0 / range[k];
        for t in (n - partial[k]..n).rev() {
            fac *= t as f32 * inverse;
        }
    }
    let mut dist = [0.0f32; 2];
    if side == 0 {
        for i in 0..live_rows {
            dist[0] = dist[0].max(mag(i, 0));
            dist[1] = dist[1].max(mag(i, live_cols - 1));
        }
    } else {
        for j in 0..live_cols {
            dist[0] = dist[0].max(mag(0, j));
            dist[1] = dist[1].max(mag(live_rows - 1, j));
        }
    }
    (fac * max.sqrt(), dist.map(|x| fac * x.sqrt()))
}

/// A patch's sampling (SGI's `Patch::getstepsize`); `points` are
/// `order[0]` rows of `order[1]` points in sampling space, `range` the
/// patch's parameter extents.
pub fn patch_rates(s: &Sampling, points: &[HPoint], order: [usize; 2], range: [f32; 2]) -> PatchRates {
    let single = |r: f32| (r.abs(), [r.abs(); 2]);
    let fixed = |rate: f32, r: f32| {
        let step = (if rate >= 1.0 { r / rate } else { r }).abs();
        (step, [step; 2])
    };
    let finish = |(s0, side0): (f32, [f32; 2]), (s1, side1): (f32, [f32; 2]), min: [f32; 2]| PatchRates {
        step: [s0, s1],
        side: [side0, side1],
        subdivide: [s0 < min[0], s1 < min[1]],
    };
    if s.method == Method::DomainDistance {
        let (a, b) = (
            fixed(s.s_steps * range[0], range[0]),
            fixed(s.t_steps * range[1], range[1]),
        );
        return finish(a, b, [a.0, b.0]);
    }
    let Some(p) = project(points) else {
        let (a, b) = (fixed(s.s_steps, range[0]), fixed(s.t_steps, range[1]));
        return finish(a, b, [a.0, b.0]);
    };
    let min = [
        if s.s_steps > 0.0 { range[0] / s.s_steps } else { 0.0 },
        if s.t_steps > 0.0 { range[1] / s.t_steps } else { 0.0 },
    ];
    let [r0, r1] = range;
    if matches!(s.method, Method::ParametricError | Method::ObjectParametricError) {
        let t2 = s.parametric_tolerance;
        let (ss, ssv) = surface_velocity(&p, order, [2, 0], range, 0);
        let (st, _) = surface_velocity(&p, order, [1, 1], range, 2);
        let (tt, ttv) = surface_velocity(&p, order, [0, 2], range, 1);
        let (ss, st, tt) = (ss.abs(), st.abs(), tt.abs());
        // The side steps whose chord error stays within t2 (C's double
        // arithmetic where SGI writes double constants).
        let sides = |v: [f32; 2], r: f32| {
            let cutoff = (2.0 * f64::from(t2) / (f64::from(r) * f64::from(r))) as f32;
            v.map(|x| {
                if x > cutoff {
                    ((2.0 * f64::from(t2) / f64::from(x)) as f32).sqrt()
                } else {
                    r
                }
            })
        };
        let quadratic = |x: f32, d: f32| {
            let x = f64::from(x);
            (((x * x + 8.0 * f64::from(t2) * f64::from(d)) as f32).sqrt() - x as f32) / d
        };
        if ss != 0.0 && tt != 0.0 {
            let ttq = ss.sqrt();
            let ssq = tt.sqrt();
            let ds = (4.0 * t2 * ttq / (ss * ttq + st * ssq)).sqrt();
            let dt = (4.0 * t2 * ssq / (tt * ssq + st * ttq)).sqrt();
            finish((ds.min(r0), sides(ssv, r0)), (dt.min(r1), sides(ttv, r1)), min)
        } else if ss != 0.0 {
            let ds = quadratic(r1 * st, ss);
            finish((ds.min(r0), sides(ssv, r0)), single(r1), min)
        } else if tt != 0.0 {
            let dt = quadratic(r0 * st, tt);
            finish(single(r0), (dt.min(r1), sides(ttv, r1)), min)
        } else if 4.0 * f64::from(t2) > f64::from(st) * f64::from(r0) * f64::from(r1) {
            finish(single(r0), single(r1), min)
        } else {
            let area = (4.0 * f64::from(t2) / f64::from(st)) as f32;
            let ds = (area * r0 / r1).sqrt();
            let dt = (area * r1 / r0).sqrt();
            finish((ds.min(r0), [r0; 2]), (dt.min(r1), [r1; 2]), min)
        }
    } else {
        let t1 = s.pixel_tolerance;
        let (ms, msv) = surface_velocity(&p, order, [1, 0], range, 0);
        let (mt, mtv) = surface_velocity(&p, order, [0, 1], range, 1);
        let sides = |v: [f32; 2], r: f32| v.map(|x| if x * r > t1 { t1 / x } else { r });
        match (ms != 0.0, mt != 0.0) {
            (true, true) => {
                let ds = (f64::from(t1) / (2.0 * f64::from(ms))) as f32;
                let dt = (f64::from(t1) / (2.0 * f64::from(mt))) as f32;
                finish((ds.min(r0), sides(msv, r0)), (dt.min(r1), sides(mtv, r1)), min)
            }
            (true, false) => {
                let ds = if t1 < ms * r0 { t1 / ms } else { r0 };
                finish((ds, sides(msv, r0)), single(r1), min)
            }
            (false, true) => {
                let dt = if t1 < mt * r1 { t1 / mt } else { r1 };
                finish(single(r0), (dt, sides(mtv, r1)), min)
            }
            (false, false) => finish(single(r0), single(r1), min),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(tolerance: f32) -> Sampling {
        Sampling {
            method: Method::PathLength,
            pixel_tolerance: tolerance,
            parametric_tolerance: 0.5,
            s_steps: 100.0,
            t_steps: 100.0,
            matrix: IDENTITY,
        }
    }

    #[test]
    fn a_straight_cubic_steps_by_its_speed() {
        // Control points 0, 1, 2, 3 on x: speed 3 over the unit range.
        let pts: Vec<HPoint> = (0..4).map(|i| [i as f32, 0.0, 0.0, 1.0]).collect();
        let (step, min) = curve_step(&path(1.5), &pts, 1.0);
        assert!((step - 0.5).abs() < 1e-6, "{step}");
        assert!((min - 0.01).abs() < 1e-6);
    }

    #[test]
    fn domain_distance_counts_steps_per_unit() {
        let mut s = path(50.0);
        s.method = Method::DomainDistance;
        s.s_steps = 4.0;
        let pts = [[0.0, 0.0, 0.0, 1.0]; 4];
        assert_eq!(curve_step(&s, &pts, 2.0), (0.25, 0.25));
    }

    #[test]
    fn subdivision_halves_a_line() {
        let mut pts: Vec<HPoint> = (0..3).map(|i| [i as f32 * 2.0, 0.0, 0.0, 1.0]).collect();
        let lower = subdivide(&mut pts, 0.5);
        assert_eq!(lower.iter().map(|p| p[0]).collect::<Vec<_>>(), vec![0.0, 1.0, 2.0]);
        assert_eq!(pts.iter().map(|p| p[0]).collect::<Vec<_>>(), vec![2.0, 3.0, 4.0]);
    }
}
