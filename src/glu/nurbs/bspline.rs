//! B-spline knot vectors, their conversion into Bezier spans, and Bezier
//! evaluation (single precision, as SGI's NURBS library computes).

/// The highest spline order SGI's library accepts.
pub const MAX_ORDER: usize = 24;

/// Knots closer than this count as one (SGI's tolerance).
const KNOT_TOLERANCE: f32 = 1.0e-5;

/// Checks a knot vector as SGI's `Knotvector::validate` does; the error is
/// the number of the GLU NURBS error (1 to 5).
pub fn validate(knots: &[f32], order: i32) -> Result<(), u32> {
    if order < 1 || order as usize > MAX_ORDER {
        return Err(1);
    }
    let order = order as usize;
    if knots.len() < 2 * order {
        return Err(2);
    }
    let last = knots.len() - 1;
    // Signed, as SGI compares: a reversed range is empty too.
    if knots[last - (order - 1)] - knots[order - 1] < KNOT_TOLERANCE {
        return Err(3);
    }
    if knots.windows(2).any(|w| w[0] > w[1]) {
        return Err(4);
    }
    let mut multiplicity = 1;
    for k in (1..=last).rev() {
        if knots[k] - knots[k - 1] < KNOT_TOLERANCE {
            multiplicity += 1;
            continue;
        }
        if multiplicity > order {
            return Err(5);
        }
        multiplicity = 1;
    }
    if multiplicity > order {
        return Err(5);
    }
    Ok(())
}

/// One Bezier piece of a B-spline in one parameter: its parameter range and
/// the index of the knot interval it covers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    pub from: f32,
    pub to: f32,
    /// `knots[interval] <= u < knots[interval + 1]`.
    interval: usize,
}

/// The non-empty knot intervals of the valid parameter range
/// `[knots[order-1], knots[n]]`, where n is the number of control points.
pub fn spans(knots: &[f32], order: usize) -> Vec<Span> {
    let n = knots.len() - order;
    (order - 1..n)
        .filter(|&i| knots[i + 1] - knots[i] >= KNOT_TOLERANCE)
        .map(|i| Span {
            from: knots[i],
            to: knots[i + 1],
            interval: i,
        })
        .collect()
}

/// The Bezier control points of one span of a spline in one parameter:
/// `points` has `n` control points of `dim` coordinates each; the result has
/// `order` points. Each Bezier point is a blossom of the spline evaluated by
/// de Boor's algorithm.
pub fn bezier_points(knots: &[f32], order: usize, points: &[f64], dim: usize, span: Span) -> Vec<f64> {
    let degree = order - 1;
    let j = span.interval;
    let (a, b) = (f64::from(span.from), f64::from(span.to));
    let mut out = Vec::with_capacity(order * dim);
    for i in 0..order {
        // Blossom arguments: a repeated degree-i times, b repeated i times.
        let args: Vec<f64> = (0..degree).map(|r| if r < degree - i { a } else { b }).collect();
        let mut d: Vec<f64> = points[(j - degree) * dim..(j + 1) * dim].to_vec();
        for r in 1..=degree {
            for k in (r..=degree).rev() {
                let lo = f64::from(knots[j - degree + k]);
                let hi = f64::from(knots[j + 1 + k - r]);
                let alpha = if hi > lo { (args[r - 1] - lo) / (hi - lo) } else { 0.0 };
                for c in 0..dim {
                    d[k * dim + c] = (1.0 - alpha) * d[(k - 1) * dim + c] + alpha * d[k * dim + c];
                }
            }
        }
        out.extend_from_slice(&d[degree * dim..(degree + 1) * dim]);
    }
    out
}

/// The Bernstein basis of `order` at `t` (by the usual recurrence).
pub fn bernstein(order: usize, t: f32) -> Vec<f32> {
    let mut c = vec![0.0f32; order];
    c[0] = 1.0;
    let s = 1.0 - t;
    for i in 1..order {
        let mut previous = 0.0f32;
        for item in c.iter_mut().take(i + 1) {
            let current = *item;
            *item = s * current + t * previous;
            previous = current;
        }
    }
    c
}

/// The Bernstein basis of `order` at `t` and its derivative in `t`.
pub fn bernstein_with_derivative(order: usize, t: f32) -> (Vec<f32>, Vec<f32>) {
    if order == 1 {
        return (vec![1.0], vec![0.0]);
    }
    let lower = bernstein(order - 1, t);
    let degree = (order - 1) as f32;
    let derivative = (0..order)
        .map(|k| {
            let left = if k > 0 { lower[k - 1] } else { 0.0 };
            let right = if k < order - 1 { lower[k] } else { 0.0 };
            degree * (left - right)
        })
        .collect();
    (bernstein(order, t), derivative)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knot_errors_are_sgis() {
        assert_eq!(validate(&[0.0, 0.0, 1.0, 1.0], 2), Ok(()));
        assert_eq!(validate(&[0.0, 1.0], 0), Err(1));
        assert_eq!(validate(&[0.0, 0.0, 1.0], 2), Err(2));
        assert_eq!(validate(&[0.0, 0.0, 0.0, 0.0], 2), Err(3));
        assert_eq!(validate(&[0.0, 0.0, 1.0, 0.5, 2.0, 2.0], 2), Err(4));
        assert_eq!(validate(&[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 2), Err(5));
    }

    #[test]
    fn a_uniform_quadratic_becomes_midpoint_beziers() {
        // Uniform quadratic B-spline: the Bezier end points are the
        // midpoints of the control polygon's legs.
        let knots = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let points = [0.0, 2.0, 4.0];
        let s = spans(&knots, 3);
        assert_eq!(s.len(), 1);
        assert_eq!(bezier_points(&knots, 3, &points, 1, s[0]), vec![1.0, 2.0, 3.0]);
    }

    #[test]
    fn bernstein_sums_to_one() {
        let (b, d) = bernstein_with_derivative(4, 0.3);
        assert!((b.iter().sum::<f32>() - 1.0).abs() < 1e-6);
        assert!(d.iter().sum::<f32>().abs() < 1e-5);
        assert!((b[0] - 0.343).abs() < 1e-6);
    }
}
