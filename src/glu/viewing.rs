//! `gluLookAt`, `gluPerspective`, `gluOrtho2D`, `gluPickMatrix`: the
//! matrices they multiply onto the current matrix.

/// SGI GLU normalises in place and leaves a zero vector alone.
fn normalize(v: [f32; 3]) -> [f32; 3] {
    let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if r == 0.0 { v } else { [v[0] / r, v[1] / r, v[2] / r] }
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `gluLookAt`'s rotation (column-major, for glMultMatrixf), computed in
/// float as SGI GLU does; the caller then translates by −eye. Degenerate
/// input (eye = centre, up parallel to the view direction) gives zero rows,
/// not an error.
pub fn look_at_rotation(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> [f32; 16] {
    let forward = normalize([
        (center[0] - eye[0]) as f32,
        (center[1] - eye[1]) as f32,
        (center[2] - eye[2]) as f32,
    ]);
    let up = [up[0] as f32, up[1] as f32, up[2] as f32];
    let side = normalize(cross(forward, up));
    let up = cross(side, forward);
    // Rows: side, up, −forward.
    [
        side[0],
        up[0],
        -forward[0],
        0.0, //
        side[1],
        up[1],
        -forward[1],
        0.0, //
        side[2],
        up[2],
        -forward[2],
        0.0, //
        0.0,
        0.0,
        0.0,
        1.0,
    ]
}

/// `gluPerspective`'s matrix (column-major, double), or `None` for the
/// input SGI GLU silently ignores: zFar = zNear, sin(fovy/2) = 0, aspect = 0.
pub fn perspective(fovy: f64, aspect: f64, z_near: f64, z_far: f64) -> Option<[f64; 16]> {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let delta_z = z_far - z_near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cotangent = radians.cos() / sine;
    let mut m = [0.0; 16];
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * z_near * z_far / delta_z;
    Some(m)
}

/// `gluPickMatrix`'s translation and scale, or `None` for a non-positive
/// pick region (ignored).
pub fn pick(x: f64, y: f64, dx: f64, dy: f64, viewport: [i32; 4]) -> Option<([f32; 3], [f32; 3])> {
    if dx <= 0.0 || dy <= 0.0 {
        return None;
    }
    let v = viewport.map(f64::from);
    let t = [
        ((v[2] - 2.0 * (x - v[0])) / dx) as f32,
        ((v[3] - 2.0 * (y - v[1])) / dy) as f32,
        0.0,
    ];
    let s = [(v[2] / dx) as f32, (v[3] / dy) as f32, 1.0];
    Some((t, s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn look_at_down_negative_z_is_identity() {
        let m = look_at_rotation([0.0; 3], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]);
        let id: Vec<f32> = glam::Mat4::IDENTITY.to_cols_array().to_vec();
        assert_eq!(m.to_vec(), id);
    }

    #[test]
    fn degenerate_look_at_collapses_without_nan() {
        let m = look_at_rotation([1.0; 3], [1.0; 3], [0.0, 1.0, 0.0]);
        assert!(m.iter().all(|v| v.is_finite()));
        let m = look_at_rotation([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
        assert!(m.iter().all(|v| v.is_finite()));
        assert_eq!((m[0], m[4], m[8]), (0.0, 0.0, 0.0)); // side is zero
    }

    #[test]
    fn perspective_ignores_degenerate_input() {
        assert!(perspective(0.0, 1.0, 1.0, 10.0).is_none());
        assert!(perspective(60.0, 0.0, 1.0, 10.0).is_none());
        assert!(perspective(60.0, 1.0, 5.0, 5.0).is_none());
        let m = perspective(90.0, 2.0, 1.0, 3.0).unwrap();
        assert!((m[5] - 1.0).abs() < 1e-12 && (m[0] - 0.5).abs() < 1e-12);
        assert_eq!(m[14], -3.0);
    }
}
