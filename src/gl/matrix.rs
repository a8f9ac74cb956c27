//! Matrix state: the modelview, projection and texture stacks
//! (OpenGL 1.5 §2.11.2), and the commands that change them.
//!
//! Matrices are column-major `f32`, as Mesa keeps them; double-precision
//! arguments are converted to float first.

use glam::{Mat3, Mat4, Vec3, Vec4};

use super::error::{GlError, GlResult};

/// Stack depths, as Mesa has them.
pub const MAX_MODELVIEW_STACK_DEPTH: usize = 32;
pub const MAX_PROJECTION_STACK_DEPTH: usize = 32;
pub const MAX_TEXTURE_STACK_DEPTH: usize = 10;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixMode {
    Modelview,
    Projection,
    Texture,
}

#[derive(Clone, Debug)]
pub struct MatrixStack {
    /// Never empty: the last entry is the current matrix.
    entries: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        MatrixStack {
            entries: vec![Mat4::IDENTITY],
            max_depth,
        }
    }

    pub fn top(&self) -> &Mat4 {
        self.entries.last().expect("a matrix stack is never empty")
    }

    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.entries.last_mut().expect("a matrix stack is never empty")
    }

    pub fn depth(&self) -> usize {
        self.entries.len()
    }

    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    pub fn push(&mut self) -> GlResult {
        if self.entries.len() >= self.max_depth {
            return Err(GlError::StackOverflow);
        }
        let top = *self.top();
        self.entries.push(top);
        Ok(())
    }

    pub fn pop(&mut self) -> GlResult {
        if self.entries.len() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        self.entries.pop();
        Ok(())
    }
}

#[derive(Clone, Debug)]
pub struct MatrixState {
    pub mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    /// One texture matrix stack per texture unit.
    pub texture: [MatrixStack; crate::gl::texture::MAX_UNITS],
    /// The active texture unit (`glActiveTexture`), whose stack
    /// `GL_TEXTURE` mode selects; kept equal to the texture state's.
    pub texture_unit: usize,
}

impl Default for MatrixState {
    fn default() -> Self {
        MatrixState {
            mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_STACK_DEPTH),
            texture: std::array::from_fn(|_| MatrixStack::new(MAX_TEXTURE_STACK_DEPTH)),
            texture_unit: 0,
        }
    }
}

impl MatrixState {
    pub fn stack(&self, mode: MatrixMode) -> &MatrixStack {
        match mode {
            MatrixMode::Modelview => &self.modelview,
            MatrixMode::Projection => &self.projection,
            MatrixMode::Texture => &self.texture[self.texture_unit],
        }
    }

    /// The stack selected by `glMatrixMode`.
    pub fn current(&mut self) -> &mut MatrixStack {
        match self.mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture[self.texture_unit],
        }
    }

    /// Post-multiplies the current matrix: `C = C · m`.
    pub fn multiply(&mut self, m: &Mat4) {
        let top = self.current().top_mut();
        *top *= *m;
    }
}

/// The matrix of `glTranslate`.
pub fn translation(x: f32, y: f32, z: f32) -> Mat4 {
    Mat4::from_translation(Vec3::new(x, y, z))
}

/// The matrix of `glScale`.
pub fn scaling(x: f32, y: f32, z: f32) -> Mat4 {
    Mat4::from_scale(Vec3::new(x, y, z))
}

/// The matrix of `glRotate(angle, x, y, z)`: `angle` degrees about the axis,
/// counter-clockwise looking down the axis towards the origin. Like Mesa, an
/// axis of (almost) zero length leaves the matrix unchanged, and rotations
/// about a coordinate axis have exact zeros and ones.
pub fn rotation(angle_degrees: f32, x: f32, y: f32, z: f32) -> Mat4 {
    let radians = f64::from(angle_degrees).to_radians();
    let (s, c) = (radians.sin() as f32, radians.cos() as f32);
    let axis_only = |m: Mat3| Mat4::from_mat3(m);
    match (x == 0.0, y == 0.0, z == 0.0) {
        (false, true, true) => {
            let s = if x < 0.0 { -s } else { s };
            axis_only(Mat3::from_cols(Vec3::X, Vec3::new(0.0, c, s), Vec3::new(0.0, -s, c)))
        }
        (true, false, true) => {
            let s = if y < 0.0 { -s } else { s };
            axis_only(Mat3::from_cols(Vec3::new(c, 0.0, -s), Vec3::Y, Vec3::new(s, 0.0, c)))
        }
        (true, true, false) => {
            let s = if z < 0.0 { -s } else { s };
            axis_only(Mat3::from_cols(Vec3::new(c, s, 0.0), Vec3::new(-s, c, 0.0), Vec3::Z))
        }
        _ => {
            let mag = (x * x + y * y + z * z).sqrt();
            // NaN axes too give the identity.
            if mag.is_nan() || mag <= 1.0e-4 {
                return Mat4::IDENTITY;
            }
            let (x, y, z) = (x / mag, y / mag, z / mag);
            let one_c = 1.0 - c;
            axis_only(Mat3::from_cols(
                Vec3::new(x * x * one_c + c, y * x * one_c + z * s, x * z * one_c - y * s),
                Vec3::new(x * y * one_c - z * s, y * y * one_c + c, y * z * one_c + x * s),
                Vec3::new(x * z * one_c + y * s, y * z * one_c - x * s, z * z * one_c + c),
            ))
        }
    }
}

/// The matrix of `glOrtho`, or `InvalidValue` for an empty extent.
pub fn ortho(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> GlResult<Mat4> {
    if l == r || b == t || n == f {
        return Err(GlError::InvalidValue);
    }
    Ok(Mat4::from_cols(
        Vec4::new(2.0 / (r - l), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 2.0 / (t - b), 0.0, 0.0),
        Vec4::new(0.0, 0.0, -2.0 / (f - n), 0.0),
        Vec4::new(-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0),
    ))
}

/// The matrix of `glFrustum`, or `InvalidValue` as the spec lists.
pub fn frustum(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> GlResult<Mat4> {
    if n <= 0.0 || f <= 0.0 || n == f || l == r || b == t {
        return Err(GlError::InvalidValue);
    }
    Ok(Mat4::from_cols(
        Vec4::new(2.0 * n / (r - l), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 2.0 * n / (t - b), 0.0, 0.0),
        Vec4::new((r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0),
        Vec4::new(0.0, 0.0, -2.0 * f * n / (f - n), 0.0),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_pop_limits() {
        let mut s = MatrixStack::new(2);
        assert_eq!(s.pop(), Err(GlError::StackUnderflow));
        s.push().unwrap();
        assert_eq!(s.push(), Err(GlError::StackOverflow));
        assert_eq!(s.depth(), 2);
        s.pop().unwrap();
        assert_eq!(s.depth(), 1);
    }

    #[test]
    fn rotation_about_z_is_counter_clockwise_and_exact() {
        let m = rotation(90.0, 0.0, 0.0, 1.0);
        let p = m * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((p.x).abs() < 1e-6 && (p.y - 1.0).abs() < 1e-6);
        assert_eq!(m.z_axis, Vec4::new(0.0, 0.0, 1.0, 0.0));
    }

    #[test]
    fn general_rotation_matches_axis_rotation() {
        let a = rotation(37.0, 0.0, 2.0, 0.0);
        let b = rotation(37.0, 1e-30, 2.0, 0.0);
        assert!(a.abs_diff_eq(b, 1e-6));
    }

    #[test]
    fn zero_axis_rotation_is_identity() {
        assert_eq!(rotation(45.0, 0.0, 0.0, 0.0), Mat4::IDENTITY);
    }

    #[test]
    fn frustum_and_ortho_errors() {
        assert_eq!(frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0), Err(GlError::InvalidValue));
        assert_eq!(frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 1.0), Err(GlError::InvalidValue));
        assert_eq!(ortho(0.0, 0.0, -1.0, 1.0, -1.0, 1.0), Err(GlError::InvalidValue));
        assert!(ortho(-1.0, 1.0, -1.0, 1.0, 1.0, -1.0).is_ok());
    }

    #[test]
    fn frustum_maps_near_plane_to_minus_one() {
        let m = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        let p = m * Vec4::new(1.0, 1.0, -1.0, 1.0);
        let ndc = p / p.w;
        assert!((ndc.z + 1.0).abs() < 1e-6 && (ndc.x - 1.0).abs() < 1e-6);
    }
}
