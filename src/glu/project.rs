//! `gluProject`, `gluUnProject`, `gluUnProject4` (double precision, as in
//! SGI GLU).

type Mat = [f64; 16];

/// out = m · v, column-major.
fn transform(m: &Mat, v: [f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| (0..4).map(|k| m[k * 4 + i] * v[k]).sum())
}

/// a · b, column-major.
fn multiply(a: &Mat, b: &Mat) -> Mat {
    std::array::from_fn(|idx| {
        let (col, row) = (idx / 4, idx % 4);
        (0..4).map(|k| a[k * 4 + row] * b[col * 4 + k]).sum()
    })
}

/// The inverse by cofactors; `None` when the determinant is zero.
pub fn invert(m: &Mat) -> Option<Mat> {
    let mut inv = [0.0f64; 16];
    inv[0] =
        m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11]
            - m[13] * m[7] * m[10];
    inv[4] =
        -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11]
            + m[12] * m[7] * m[10];
    inv[8] =
        m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11]
            - m[12] * m[7] * m[9];
    inv[12] =
        -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10]
            + m[12] * m[6] * m[9];
    inv[1] =
        -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11]
            + m[13] * m[3] * m[10];
    inv[5] =
        m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11]
            - m[12] * m[3] * m[10];
    inv[9] =
        -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11]
            + m[12] * m[3] * m[9];
    inv[13] =
        m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10]
            - m[12] * m[2] * m[9];
    inv[2] =
        m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7]
            - m[13] * m[3] * m[6];
    inv[6] =
        -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7]
            + m[12] * m[3] * m[6];
    inv[10] =
        m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7]
            - m[12] * m[3] * m[5];
    inv[14] =
        -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6]
            + m[12] * m[2] * m[5];
    inv[3] =
        -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7]
            + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7]
        - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7]
        + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6]
        - m[8] * m[2] * m[5];
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if det == 0.0 {
        return None;
    }
    Some(inv.map(|v| v / det))
}

/// `gluProject`: object → window coordinates; `None` when w is zero.
pub fn project(obj: [f64; 3], model: &Mat, proj: &Mat, viewport: [i32; 4]) -> Option<[f64; 3]> {
    let eye = transform(model, [obj[0], obj[1], obj[2], 1.0]);
    let clip = transform(proj, eye);
    if clip[3] == 0.0 {
        return None;
    }
    let ndc = [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
    let v = viewport.map(f64::from);
    Some([
        (ndc[0] * 0.5 + 0.5) * v[2] + v[0],
        (ndc[1] * 0.5 + 0.5) * v[3] + v[1],
        ndc[2] * 0.5 + 0.5,
    ])
}

/// `gluUnProject4`: window (x, y, z, w) → object (x, y, z, w); `None` for a
/// singular matrix or w = 0. `gluUnProject` is this with clip w = 1 and
/// depth range [0, 1], divided through.
pub fn unproject4(win: [f64; 4], model: &Mat, proj: &Mat, viewport: [i32; 4], near: f64, far: f64) -> Option<[f64; 4]> {
    let inverse = invert(&multiply(proj, model))?;
    let v = viewport.map(f64::from);
    let ndc = [
        (win[0] - v[0]) / v[2] * 2.0 - 1.0,
        (win[1] - v[1]) / v[3] * 2.0 - 1.0,
        (win[2] - near) / (far - near) * 2.0 - 1.0,
        win[3],
    ];
    let out = transform(&inverse, ndc);
    if out[3] == 0.0 { None } else { Some(out) }
}

pub fn unproject(win: [f64; 3], model: &Mat, proj: &Mat, viewport: [i32; 4]) -> Option<[f64; 3]> {
    let o = unproject4([win[0], win[1], win[2], 1.0], model, proj, viewport, 0.0, 1.0)?;
    Some([o[0] / o[3], o[1] / o[3], o[2] / o[3]])
}

#[cfg(test)]
mod tests {
    use super::*;

    const ID: Mat = [
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];

    #[test]
    fn project_and_unproject_round_trip() {
        let proj = crate::glu::viewing::perspective(60.0, 1.5, 1.0, 100.0).unwrap();
        let mut model = ID;
        model[14] = -5.0;
        let vp = [10, 20, 300, 200];
        let w = project([0.3, -0.7, 1.1], &model, &proj, vp).unwrap();
        let o = unproject(w, &model, &proj, vp).unwrap();
        for (a, b) in o.iter().zip([0.3, -0.7, 1.1]) {
            assert!((a - b).abs() < 1e-9, "{o:?}");
        }
    }

    #[test]
    fn singular_matrix_fails() {
        assert!(invert(&[0.0; 16]).is_none());
        assert!(unproject([1.0, 1.0, 0.5], &[0.0; 16], &ID, [0, 0, 10, 10]).is_none());
    }
}
