//! Predicates on sweep-plane positions (s, t), in the exact arithmetic
//! SGI's tessellator uses, so that every decision comes out the same.

/// A point of the sweep plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct St {
    pub s: f64,
    pub t: f64,
}

pub fn vert_eq(u: St, v: St) -> bool {
    u.s == v.s && u.t == v.t
}

/// Lexicographic order: by s, then t (the sweep order).
pub fn vert_leq(u: St, v: St) -> bool {
    u.s < v.s || (u.s == v.s && u.t <= v.t)
}

fn swapped(p: St) -> St {
    St { s: p.t, t: p.s }
}

/// With u ≤ v ≤ w, the signed t-distance from the segment uw to v.
pub fn edge_eval(u: St, v: St, w: St) -> f64 {
    let gap_l = v.s - u.s;
    let gap_r = w.s - v.s;
    if gap_l + gap_r > 0.0 {
        if gap_l < gap_r {
            (v.t - u.t) + (u.t - w.t) * (gap_l / (gap_l + gap_r))
        } else {
            (v.t - w.t) + (w.t - u.t) * (gap_r / (gap_l + gap_r))
        }
    } else {
        0.0 // a vertical segment
    }
}

/// The sign of [`edge_eval`], computed more cheaply.
pub fn edge_sign(u: St, v: St, w: St) -> f64 {
    let gap_l = v.s - u.s;
    let gap_r = w.s - v.s;
    if gap_l + gap_r > 0.0 {
        (v.t - w.t) * gap_l + (v.t - u.t) * gap_r
    } else {
        0.0
    }
}

/// The distance in the L1 norm.
pub fn l1_dist(u: St, v: St) -> f64 {
    (u.s - v.s).abs() + (u.t - v.t).abs()
}

/// Interpolates between x and y by the (clamped) distances a and b.
fn interpolate(a: f64, x: f64, b: f64, y: f64) -> f64 {
    let a = if a < 0.0 { 0.0 } else { a };
    let b = if b < 0.0 { 0.0 } else { b };
    if a <= b {
        if b == 0.0 {
            (x + y) / 2.0
        } else {
            x + (y - x) * (a / (a + b))
        }
    } else {
        y + (x - y) * (b / (a + b))
    }
}

/// The s coordinate of the intersection of segments o1d1 and o2d2 (the t
/// coordinate is the same computation on swapped coordinates).
fn intersect_s(mut o1: St, mut d1: St, mut o2: St, mut d2: St) -> f64 {
    if !vert_leq(o1, d1) {
        std::mem::swap(&mut o1, &mut d1);
    }
    if !vert_leq(o2, d2) {
        std::mem::swap(&mut o2, &mut d2);
    }
    if !vert_leq(o1, o2) {
        std::mem::swap(&mut o1, &mut o2);
        std::mem::swap(&mut d1, &mut d2);
    }
    if !vert_leq(o2, d1) {
        // No overlap: the best guess is halfway.
        (o2.s + d1.s) / 2.0
    } else if vert_leq(d1, d2) {
        let (mut z1, mut z2) = (edge_eval(o1, o2, d1), edge_eval(o2, d1, d2));
        if z1 + z2 < 0.0 {
            z1 = -z1;
            z2 = -z2;
        }
        interpolate(z1, o2.s, z2, d1.s)
    } else {
        let (mut z1, mut z2) = (edge_sign(o1, o2, d1), -edge_sign(o1, d2, d1));
        if z1 + z2 < 0.0 {
            z1 = -z1;
            z2 = -z2;
        }
        interpolate(z1, o2.s, z2, d2.s)
    }
}

/// The intersection of segments o1d1 and o2d2, computed for s and t
/// separately so that it lies in both segments' bounding boxes.
pub fn edge_intersect(o1: St, d1: St, o2: St, d2: St) -> St {
    St {
        s: intersect_s(o1, d1, o2, d2),
        t: intersect_s(swapped(o1), swapped(d1), swapped(o2), swapped(d2)),
    }
}
