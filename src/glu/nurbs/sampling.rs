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

/// A patch's step sizes in s and t (SGI's `Patch::getstepsize`, the interior
/// rate); `points` are `s_order` rows of `t_order` points in sampling space.
pub fn patch_steps(s: &Sampling, points: &[HPoint], s_order: usize, t_order: usize, range: [f32; 2]) -> [f32; 2] {
    let fixed = |rate: f32, r: f32| if rate >= 1.0 { r / rate } else { r };
    match s.method {
        Method::DomainDistance => [
            fixed(s.s_steps * range[0], range[0]),
            fixed(s.t_steps * range[1], range[1]),
        ],
        _ => {
            let Some(p) = project(points) else {
                return [fixed(s.s_steps, range[0]), fixed(s.t_steps, range[1])];
            };
            let row = |i: usize| -> Vec<[f32; 3]> { (0..t_order).map(|j| p[i * t_order + j]).collect() };
            let column = |j: usize| -> Vec<[f32; 3]> { (0..s_order).map(|i| p[i * t_order + j]).collect() };
            let along_s = |partial| {
                (0..t_order)
                    .map(|j| partial_velocity(&column(j), partial, range[0]))
                    .fold(0.0f32, f32::max)
            };
            let along_t = |partial| {
                (0..s_order)
                    .map(|i| partial_velocity(&row(i), partial, range[1]))
                    .fold(0.0f32, f32::max)
            };
            let parametric = matches!(s.method, Method::ParametricError | Method::ObjectParametricError);
            let (ss, tt) = if parametric {
                parametric_steps(
                    s.parametric_tolerance,
                    along_s(2),
                    mixed_velocity(&p, s_order, t_order, range),
                    along_t(2),
                    range,
                )
            } else {
                let t1 = s.pixel_tolerance;
                let (ms, mt) = (along_s(1), along_t(1));
                let half = if ms != 0.0 && mt != 0.0 { 2.0 } else { 1.0 };
                (
                    if ms > 0.0 { t1 / (half * ms) } else { range[0] },
                    if mt > 0.0 { t1 / (half * mt) } else { range[1] },
                )
            };
            [ss.min(range[0]), tt.min(range[1])]
        }
    }
}

/// The largest magnitude of the mixed (s, t) derivative of a patch.
fn mixed_velocity(p: &[[f32; 3]], s_order: usize, t_order: usize, range: [f32; 2]) -> f32 {
    if s_order < 2 || t_order < 2 {
        return 0.0;
    }
    let at = |i: usize, j: usize| p[i * t_order + j];
    let mut max = 0.0f32;
    for i in 0..s_order - 1 {
        for j in 0..t_order - 1 {
            let d: [f32; 3] = std::array::from_fn(|k| {
                let ds0 = at(i + 1, j)[k] - at(i, j)[k];
                let ds1 = at(i + 1, j + 1)[k] - at(i, j + 1)[k];
                ds1 - ds0
            });
            max = max.max(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        }
    }
    let factor = (s_order - 1) as f32 / range[0] * ((t_order - 1) as f32 / range[1]);
    factor * max.sqrt()
}

/// SGI's parametric-error step sizes from the second derivatives `ss`,
/// `tt` and the mixed one `st`: the largest steps whose bilinear
/// interpolation stays within `t2` of the patch.
fn parametric_steps(t2: f32, ss: f32, st: f32, tt: f32, range: [f32; 2]) -> (f32, f32) {
    let (ss, st, tt) = (ss.abs(), st.abs(), tt.abs());
    if ss != 0.0 && tt != 0.0 {
        let ttq = ss.sqrt();
        let ssq = tt.sqrt();
        let ds = (4.0 * t2 * ttq / (ss * ttq + st * ssq)).sqrt();
        let dt = (4.0 * t2 * ssq / (tt * ssq + st * ttq)).sqrt();
        (ds, dt)
    } else if ss != 0.0 {
        let x = range[1] * st;
        ((((x * x + 8.0 * t2 * ss).sqrt()) - x) / ss, range[1])
    } else if tt != 0.0 {
        let x = range[0] * st;
        (range[0], (((x * x + 8.0 * t2 * tt).sqrt()) - x) / tt)
    } else if 4.0 * t2 > st * range[0] * range[1] {
        (range[0], range[1])
    } else {
        let area = 4.0 * t2 / st;
        ((area * range[0] / range[1]).sqrt(), (area * range[1] / range[0]).sqrt())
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
