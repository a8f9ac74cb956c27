//! GLU quadrics: spheres, cylinders (and cones), disks and partial disks,
//! tessellated exactly as SGI's GLU (Mesa's libGLU) does it — the same
//! primitives, vertices, normals and texture coordinates in the same order,
//! computed with the same mix of float and double arithmetic, so that the
//! pictures agree with Mesa's GLU pixel for pixel.
//!
//! The geometry goes to an [`Immediate`] sink: the GL's `glBegin`/`glNormal3f`/
//! `glTexCoord2f`/`glVertex3f` (looked up by name, so that GLU is a client of
//! whichever GL is loaded), or a recorder in tests.
//!
//! Conventions of SGI's code kept here:
//! - `slices` (and a sphere's `stacks`) are capped at 239;
//! - a slice's angle is measured from +y towards +x: a vertex at angle a is
//!   (r·sin a, r·cos a); sphere stacks go from +z (j = 0) to −z;
//! - angles, radii and heights are rounded to float where SGI stores them in
//!   float variables; products of a float with a double argument are done in
//!   double and rounded once.
//!
//! Where SGI reads values it never computed (flat normals with the point or
//! silhouette styles, and a sphere's south-pole normal when stacks > slices),
//! softgl uses the smooth normals (and 0 for the pole's x and y): those
//! values are undefined in SGI's library, so no picture can depend on them.

use crate::abi::gl::*;
use crate::abi::glu::*;
use crate::abi::types::GLenum;
use crate::client::Immediate;

/// SGI's cache size: at most 239 slices (and sphere stacks).
const CACHE_SIZE: i32 = 240;
const PI: f64 = std::f64::consts::PI;

/// A quadric's drawing settings (`GLUquadric` without its callback).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadric {
    pub normals: GLenum,
    pub texture: bool,
    pub orientation: GLenum,
    pub draw_style: GLenum,
}

impl Default for Quadric {
    fn default() -> Quadric {
        Quadric {
            normals: GLU_SMOOTH,
            texture: false,
            orientation: GLU_OUTSIDE,
            draw_style: GLU_FILL,
        }
    }
}

/// The errors a quadric reports through its `GLU_ERROR` callback.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadricError {
    InvalidEnum,
    InvalidValue,
}

impl QuadricError {
    pub fn code(self) -> GLenum {
        match self {
            QuadricError::InvalidEnum => GLU_INVALID_ENUM,
            QuadricError::InvalidValue => GLU_INVALID_VALUE,
        }
    }
}

pub type QuadricResult = Result<(), QuadricError>;

impl Quadric {
    /// `gluQuadricNormals`: `GLU_SMOOTH`, `GLU_FLAT` or `GLU_NONE`.
    pub fn set_normals(&mut self, normals: GLenum) -> QuadricResult {
        if !matches!(normals, GLU_SMOOTH | GLU_FLAT | GLU_NONE) {
            return Err(QuadricError::InvalidEnum);
        }
        self.normals = normals;
        Ok(())
    }

    /// `gluQuadricOrientation`: `GLU_OUTSIDE` or `GLU_INSIDE`.
    pub fn set_orientation(&mut self, orientation: GLenum) -> QuadricResult {
        if !matches!(orientation, GLU_OUTSIDE | GLU_INSIDE) {
            return Err(QuadricError::InvalidEnum);
        }
        self.orientation = orientation;
        Ok(())
    }

    /// `gluQuadricDrawStyle`: `GLU_FILL`, `GLU_LINE`, `GLU_SILHOUETTE` or `GLU_POINT`.
    pub fn set_draw_style(&mut self, style: GLenum) -> QuadricResult {
        if !matches!(style, GLU_FILL | GLU_LINE | GLU_SILHOUETTE | GLU_POINT) {
            return Err(QuadricError::InvalidEnum);
        }
        self.draw_style = style;
        Ok(())
    }

    fn outside(&self) -> bool {
        self.orientation == GLU_OUTSIDE
    }

    fn has_normals(&self) -> bool {
        self.normals != GLU_NONE
    }
}

/// `sin` of a float angle, in double (as SGI's `SIN(angle)` is).
fn sin(a: f32) -> f64 {
    f64::from(a).sin()
}

fn cos(a: f32) -> f64 {
    f64::from(a).cos()
}

/// `(float) j / n`: an index as a share of a count, in float.
fn share(j: i32, n: i32) -> f32 {
    j as f32 / n as f32
}

/// The texture coordinate `1 - (float) i / n`.
fn tex_from_end(i: i32, n: i32) -> f32 {
    1.0 - share(i, n)
}

/// `gluCylinder`: a cone frustum along +z from radius `base` at z = 0 to
/// `top` at z = `height`.
pub fn cylinder(
    q: &Quadric,
    out: &mut impl Immediate,
    base: f64,
    top: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) -> QuadricResult {
    let slices = slices.min(CACHE_SIZE - 1);
    if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
        return Err(QuadricError::InvalidValue);
    }
    let delta_radius = (base - top) as f32;
    let length = (f64::from(delta_radius * delta_radius) + height * height).sqrt() as f32;
    if length == 0.0 {
        return Err(QuadricError::InvalidValue);
    }
    let z_normal = delta_radius / length;
    let xy_ratio = (height / f64::from(length)) as f32;
    let sign = if q.outside() { 1.0 } else { -1.0 };

    // Vertex directions, normals at the vertices, and normals of the faces
    // (half a slice earther), each with the first repeated at the end.
    let n = slices as usize;
    let mut sin_v = vec![0.0f32; n + 1];
    let mut cos_v = vec![0.0f32; n + 1];
    let mut sin_n = vec![0.0f32; n + 1];
    let mut cos_n = vec![0.0f32; n + 1];
    let mut sin_f = vec![0.0f32; n + 1];
    let mut cos_f = vec![0.0f32; n + 1];
    let ratio = f64::from(sign * xy_ratio);
    for i in 0..n {
        let angle = (2.0 * PI * i as f64 / f64::from(slices)) as f32;
        sin_n[i] = (ratio * sin(angle)) as f32;
        cos_n[i] = (ratio * cos(angle)) as f32;
        sin_v[i] = sin(angle) as f32;
        cos_v[i] = cos(angle) as f32;
        let angle = (2.0 * PI * (i as f64 - 0.5) / f64::from(slices)) as f32;
        sin_f[i] = (ratio * sin(angle)) as f32;
        cos_f[i] = (ratio * cos(angle)) as f32;
    }
    for v in [&mut sin_v, &mut cos_v, &mut sin_n, &mut cos_n, &mut sin_f, &mut cos_f] {
        v[n] = v[0];
    }

    let z_at = |j: i32| (f64::from(j) * height / f64::from(stacks)) as f32;
    let radius_at = |j: i32| (base - f64::from(delta_radius * share(j, stacks))) as f32;
    // The normal of a vertex on slice i, for strips along the slices.
    let normal = |out: &mut dyn FnMut(f32, f32, f32), i: usize| match q.normals {
        GLU_FLAT => out(sin_f[i], cos_f[i], z_normal),
        GLU_SMOOTH => out(sin_n[i], cos_n[i], z_normal),
        _ => {}
    };

    match q.draw_style {
        GLU_FILL => {
            for j in 0..stacks {
                let (z_low, z_high) = (z_at(j), z_at(j + 1));
                let (r_low, r_high) = (radius_at(j), radius_at(j + 1));
                out.begin(GL_QUAD_STRIP);
                for i in 0..=n {
                    normal(&mut |x, y, z| out.normal(x, y, z), i);
                    let s = tex_from_end(i as i32, slices);
                    let low = |out: &mut dyn Immediate| {
                        if q.texture {
                            out.tex_coord(s, share(j, stacks));
                        }
                        out.vertex(r_low * sin_v[i], r_low * cos_v[i], z_low);
                    };
                    let high = |out: &mut dyn Immediate| {
                        if q.texture {
                            out.tex_coord(s, share(j + 1, stacks));
                        }
                        out.vertex(r_high * sin_v[i], r_high * cos_v[i], z_high);
                    };
                    if q.outside() {
                        low(out);
                        high(out);
                    } else {
                        high(out);
                        low(out);
                    }
                }
                out.end();
            }
        }
        GLU_POINT => {
            out.begin(GL_POINTS);
            for i in 0..n {
                if q.has_normals() {
                    out.normal(sin_n[i], cos_n[i], z_normal);
                }
                for j in 0..=stacks {
                    let (z, r) = (z_at(j), radius_at(j));
                    if q.texture {
                        out.tex_coord(tex_from_end(i as i32, slices), share(j, stacks));
                    }
                    out.vertex(r * sin_v[i], r * cos_v[i], z);
                }
            }
            out.end();
        }
        GLU_LINE | GLU_SILHOUETTE => {
            // Rings: every stack boundary for lines, the two ends for the
            // silhouette; then the lines along the slices.
            let rings: Vec<i32> = if q.draw_style == GLU_LINE {
                (1..stacks).chain([0, stacks]).collect()
            } else {
                vec![0, stacks]
            };
            for j in rings {
                let (z, r) = (z_at(j), radius_at(j));
                out.begin(GL_LINE_STRIP);
                for i in 0..=n {
                    normal(&mut |x, y, z| out.normal(x, y, z), i);
                    if q.texture {
                        out.tex_coord(tex_from_end(i as i32, slices), share(j, stacks));
                    }
                    out.vertex(r * sin_v[i], r * cos_v[i], z);
                }
                out.end();
            }
            for i in 0..n {
                if q.has_normals() {
                    out.normal(sin_n[i], cos_n[i], 0.0);
                }
                out.begin(GL_LINE_STRIP);
                for j in 0..=stacks {
                    let (z, r) = (z_at(j), radius_at(j));
                    if q.texture {
                        out.tex_coord(tex_from_end(i as i32, slices), share(j, stacks));
                    }
                    out.vertex(r * sin_v[i], r * cos_v[i], z);
                }
                out.end();
            }
        }
        _ => {}
    }
    Ok(())
}

/// `gluDisk`: a full disk (annulus) in the z = 0 plane.
pub fn disk(q: &Quadric, out: &mut impl Immediate, inner: f64, outer: f64, slices: i32, loops: i32) -> QuadricResult {
    partial_disk(q, out, inner, outer, slices, loops, 0.0, 360.0)
}

/// `gluPartialDisk`: the part of an annulus from `start` degrees (from +y,
/// clockwise seen from +z) sweeping `sweep` degrees.
#[allow(clippy::too_many_arguments)]
pub fn partial_disk(
    q: &Quadric,
    out: &mut impl Immediate,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
    start: f64,
    sweep: f64,
) -> QuadricResult {
    let slices = slices.min(CACHE_SIZE - 1);
    if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
        return Err(QuadricError::InvalidValue);
    }
    // SGI's clamping, including a sweep below -360 becoming a full +360.
    let (mut start, mut sweep) = (start, sweep);
    // (Written as SGI compares, so that a NaN sweep is left alone.)
    #[allow(clippy::manual_range_contains)]
    if sweep < -360.0 || sweep > 360.0 {
        sweep = 360.0;
    }
    if sweep < 0.0 {
        start += sweep;
        sweep = -sweep;
    }
    let full = sweep == 360.0;
    let radial_lines = if full { slices } else { slices + 1 };
    let delta_radius = (outer - inner) as f32;

    let n = slices as usize;
    let mut sin_v = vec![0.0f32; n + 1];
    let mut cos_v = vec![0.0f32; n + 1];
    let angle_offset = (start / 180.0 * PI) as f32;
    for i in 0..=n {
        let angle = (f64::from(angle_offset) + ((PI * sweep) / 180.0) * i as f64 / f64::from(slices)) as f32;
        sin_v[i] = sin(angle) as f32;
        cos_v[i] = cos(angle) as f32;
    }
    if full {
        sin_v[n] = sin_v[0];
        cos_v[n] = cos_v[0];
    }

    if q.has_normals() {
        out.normal(0.0, 0.0, if q.outside() { 1.0 } else { -1.0 });
    }
    let radius_at = |j: i32| (outer - f64::from(delta_radius * share(j, loops))) as f32;
    let tex_scale = |r: f32| ((f64::from(r) / outer) / 2.0) as f32;
    // A point at radius r (with texture scale t) on slice i.
    let point = |out: &mut dyn Immediate, r: f32, t: f32, i: usize| {
        if q.texture {
            out.tex_coord(
                (f64::from(t * sin_v[i]) + 0.5) as f32,
                (f64::from(t * cos_v[i]) + 0.5) as f32,
            );
        }
        out.vertex(r * sin_v[i], r * cos_v[i], 0.0);
    };

    match q.draw_style {
        GLU_FILL => {
            let strips = if inner == 0.0 {
                // The innermost loop is a fan around the centre.
                out.begin(GL_TRIANGLE_FAN);
                if q.texture {
                    out.tex_coord(0.5, 0.5);
                }
                out.vertex(0.0, 0.0, 0.0);
                let r = radius_at(loops - 1);
                let t = tex_scale(r);
                if q.outside() {
                    for i in (0..=n).rev() {
                        point(out, r, t, i);
                    }
                } else {
                    for i in 0..=n {
                        point(out, r, t, i);
                    }
                }
                out.end();
                loops - 1
            } else {
                loops
            };
            for j in 0..strips {
                let (r_low, r_high) = (radius_at(j), radius_at(j + 1));
                let (t_low, t_high) = (tex_scale(r_low), tex_scale(r_high));
                out.begin(GL_QUAD_STRIP);
                for i in 0..=n {
                    if q.outside() {
                        point(out, r_low, t_low, i);
                        point(out, r_high, t_high, i);
                    } else {
                        point(out, r_high, t_high, i);
                        point(out, r_low, t_low, i);
                    }
                }
                out.end();
            }
        }
        GLU_POINT => {
            out.begin(GL_POINTS);
            for i in 0..radial_lines as usize {
                for j in 0..=loops {
                    let r = radius_at(j);
                    point(out, r, tex_scale(r), i);
                }
            }
            out.end();
        }
        GLU_LINE => {
            if inner == outer {
                // A circle (or arc) of radius `inner`.
                out.begin(GL_LINE_STRIP);
                for i in 0..=n {
                    if q.texture {
                        out.tex_coord(
                            (f64::from(sin_v[i] / 2.0) + 0.5) as f32,
                            (f64::from(cos_v[i] / 2.0) + 0.5) as f32,
                        );
                    }
                    out.vertex(
                        (inner * f64::from(sin_v[i])) as f32,
                        (inner * f64::from(cos_v[i])) as f32,
                        0.0,
                    );
                }
                out.end();
                return Ok(());
            }
            for j in 0..=loops {
                let r = radius_at(j);
                let t = tex_scale(r);
                out.begin(GL_LINE_STRIP);
                for i in 0..=n {
                    point(out, r, t, i);
                }
                out.end();
            }
            for i in 0..radial_lines as usize {
                out.begin(GL_LINE_STRIP);
                for j in 0..=loops {
                    let r = radius_at(j);
                    point(out, r, tex_scale(r), i);
                }
                out.end();
            }
        }
        GLU_SILHOUETTE => {
            if sweep < 360.0 {
                for i in [0, n] {
                    out.begin(GL_LINE_STRIP);
                    for j in 0..=loops {
                        let r = radius_at(j);
                        point(out, r, tex_scale(r), i);
                    }
                    out.end();
                }
            }
            for j in [0, loops] {
                let r = radius_at(j);
                let t = tex_scale(r);
                out.begin(GL_LINE_STRIP);
                for i in 0..=n {
                    point(out, r, t, i);
                }
                out.end();
                if inner == outer {
                    break;
                }
            }
        }
        _ => {}
    }
    Ok(())
}

/// `gluSphere`: a sphere around the origin, its stacks from +z to −z.
pub fn sphere(q: &Quadric, out: &mut impl Immediate, radius: f64, slices: i32, stacks: i32) -> QuadricResult {
    let slices = slices.min(CACHE_SIZE - 1);
    let stacks = stacks.min(CACHE_SIZE - 1);
    if slices < 2 || stacks < 1 || radius < 0.0 {
        return Err(QuadricError::InvalidValue);
    }
    let (n, m) = (slices as usize, stacks as usize);
    let sign = if q.outside() { 1.0 } else { -1.0 };

    // Around the axis ("a"): vertex directions and face-normal directions
    // (half a slice earlier). Along it ("b"): the vertices' sin·radius and
    // cos·radius, the vertex normals and the face normals (half a stack
    // earlier), signed by the orientation.
    let mut sin_a = vec![0.0f32; n + 1];
    let mut cos_a = vec![0.0f32; n + 1];
    let mut sin_fa = vec![0.0f32; n + 1];
    let mut cos_fa = vec![0.0f32; n + 1];
    for i in 0..n {
        let angle = (2.0 * PI * i as f64 / f64::from(slices)) as f32;
        sin_a[i] = sin(angle) as f32;
        cos_a[i] = cos(angle) as f32;
        let angle = (2.0 * PI * (i as f64 - 0.5) / f64::from(slices)) as f32;
        sin_fa[i] = sin(angle) as f32;
        cos_fa[i] = cos(angle) as f32;
    }
    for v in [&mut sin_a, &mut cos_a, &mut sin_fa, &mut cos_fa] {
        v[n] = v[0];
    }
    let mut sin_b = vec![0.0f32; m + 1];
    let mut cos_b = vec![0.0f32; m + 1];
    let mut sin_nb = vec![0.0f32; m + 1];
    let mut cos_nb = vec![0.0f32; m + 1];
    let mut sin_fb = vec![0.0f32; m + 1];
    let mut cos_fb = vec![0.0f32; m + 1];
    for j in 0..=m {
        let angle = (PI * j as f64 / f64::from(stacks)) as f32;
        sin_nb[j] = (sign * sin(angle)) as f32;
        cos_nb[j] = (sign * cos(angle)) as f32;
        sin_b[j] = (radius * sin(angle)) as f32;
        cos_b[j] = (radius * cos(angle)) as f32;
        let angle = (PI * (j as f64 - 0.5) / f64::from(stacks)) as f32;
        sin_fb[j] = (sign * sin(angle)) as f32;
        cos_fb[j] = (sign * cos(angle)) as f32;
    }
    // The poles are points.
    sin_b[0] = 0.0;
    sin_b[m] = 0.0;

    let tex_i = |i: usize| tex_from_end(i as i32, slices);
    let tex_j = |j: usize| tex_from_end(j as i32, stacks);
    let ring_point = |out: &mut dyn Immediate, i: usize, j: usize| {
        out.vertex(sin_b[j] * sin_a[i], sin_b[j] * cos_a[i], cos_b[j]);
    };

    match q.draw_style {
        GLU_FILL => {
            let (first, last) = if q.texture {
                (0, m)
            } else {
                // The caps are fans (texture coordinates would need a
                // different apex per triangle). Their rings' normals point
                // along the stack next to the pole; a smooth cap's pole
                // gets slice 0's (the south pole reads index `stacks` of
                // the slice table, only defined up to `slices`: softgl uses
                // 0 beyond).
                let smooth = q.normals == GLU_SMOOTH;
                let (s3, c3) = match q.normals {
                    GLU_FLAT => (sin_fb[1], cos_fb[1]),
                    GLU_SMOOTH => (sin_nb[1], cos_nb[1]),
                    _ => (0.0, 0.0),
                };
                let pole = smooth.then(|| [sin_a[0] * sin_nb[0], cos_a[0] * sin_nb[0], cos_nb[0]]);
                let cap = Cap {
                    north: true,
                    ring_sin: sin_b[1],
                    ring_z: cos_b[1],
                    normal_sin: s3,
                    normal_cos: c3,
                    pole,
                };
                sphere_cap(q, out, radius, &sin_a, &cos_a, &sin_fa, &cos_fa, &cap);
                let (s3, c3) = match q.normals {
                    GLU_FLAT => (sin_fb[m], cos_fb[m]),
                    GLU_SMOOTH => (sin_nb[m - 1], cos_nb[m - 1]),
                    _ => (0.0, 0.0),
                };
                let slice = |t: &[f32]| if m <= n { t[m] } else { 0.0 };
                let pole = smooth.then(|| [slice(&sin_a) * sin_nb[m], slice(&cos_a) * sin_nb[m], cos_nb[m]]);
                let cap = Cap {
                    north: false,
                    ring_sin: sin_b[m - 1],
                    ring_z: cos_b[m - 1],
                    normal_sin: s3,
                    normal_cos: c3,
                    pole,
                };
                sphere_cap(q, out, radius, &sin_a, &cos_a, &sin_fa, &cos_fa, &cap);
                (1, m.saturating_sub(1))
            };
            for j in first..last {
                let (z_low, z_high) = (cos_b[j], cos_b[j + 1]);
                let (s_low, s_high) = (sin_b[j], sin_b[j + 1]);
                // Normals of the first and second vertex of each pair.
                let (n1, n2) = if q.outside() { (j + 1, j) } else { (j, j + 1) };
                out.begin(GL_QUAD_STRIP);
                for i in 0..=n {
                    if q.normals == GLU_SMOOTH {
                        out.normal(sin_a[i] * sin_nb[n1], cos_a[i] * sin_nb[n1], cos_nb[n1]);
                    }
                    if q.outside() {
                        if q.texture {
                            out.tex_coord(tex_i(i), tex_j(j + 1));
                        }
                        out.vertex(s_high * sin_a[i], s_high * cos_a[i], z_high);
                    } else {
                        if q.texture {
                            out.tex_coord(tex_i(i), tex_j(j));
                        }
                        out.vertex(s_low * sin_a[i], s_low * cos_a[i], z_low);
                    }
                    match q.normals {
                        GLU_SMOOTH => out.normal(sin_a[i] * sin_nb[n2], cos_a[i] * sin_nb[n2], cos_nb[n2]),
                        GLU_FLAT => out.normal(sin_fa[i] * sin_fb[j + 1], cos_fa[i] * sin_fb[j + 1], cos_fb[j + 1]),
                        _ => {}
                    }
                    if q.outside() {
                        if q.texture {
                            out.tex_coord(tex_i(i), tex_j(j));
                        }
                        out.vertex(s_low * sin_a[i], s_low * cos_a[i], z_low);
                    } else {
                        if q.texture {
                            out.tex_coord(tex_i(i), tex_j(j + 1));
                        }
                        out.vertex(s_high * sin_a[i], s_high * cos_a[i], z_high);
                    }
                }
                out.end();
            }
        }
        GLU_POINT => {
            out.begin(GL_POINTS);
            for j in 0..=m {
                for i in 0..n {
                    if q.has_normals() {
                        out.normal(sin_a[i] * sin_nb[j], cos_a[i] * sin_nb[j], cos_nb[j]);
                    }
                    if q.texture {
                        out.tex_coord(tex_i(i), tex_j(j));
                    }
                    ring_point(out, i, j);
                }
            }
            out.end();
        }
        GLU_LINE | GLU_SILHOUETTE => {
            // Circles of latitude, then meridians (the silhouette style
            // draws the same lines for a sphere).
            for j in 1..m {
                out.begin(GL_LINE_STRIP);
                for i in 0..=n {
                    match q.normals {
                        GLU_FLAT => out.normal(sin_fa[i] * sin_nb[j], cos_fa[i] * sin_nb[j], cos_nb[j]),
                        GLU_SMOOTH => out.normal(sin_a[i] * sin_nb[j], cos_a[i] * sin_nb[j], cos_nb[j]),
                        _ => {}
                    }
                    if q.texture {
                        out.tex_coord(tex_i(i), tex_j(j));
                    }
                    ring_point(out, i, j);
                }
                out.end();
            }
            for i in 0..n {
                out.begin(GL_LINE_STRIP);
                for j in 0..=m {
                    match q.normals {
                        GLU_FLAT => out.normal(sin_a[i] * sin_fb[j], cos_a[i] * sin_fb[j], cos_fb[j]),
                        GLU_SMOOTH => out.normal(sin_a[i] * sin_nb[j], cos_a[i] * sin_nb[j], cos_nb[j]),
                        _ => {}
                    }
                    if q.texture {
                        out.tex_coord(tex_i(i), tex_j(j));
                    }
                    out.vertex(sin_a[i] * sin_b[j], cos_a[i] * sin_b[j], cos_b[j]);
                }
                out.end();
            }
        }
        _ => {}
    }
    Ok(())
}

/// A polar cap of an untextured filled sphere: a fan from the pole over
/// the ring next to it.
struct Cap {
    north: bool,
    /// The ring's sin·radius and z.
    ring_sin: f32,
    ring_z: f32,
    /// The elevation (sin, cos) of the ring's normals.
    normal_sin: f32,
    normal_cos: f32,
    /// The pole's normal (smooth normals only).
    pole: Option<[f32; 3]>,
}

#[allow(clippy::too_many_arguments)]
fn sphere_cap(
    q: &Quadric,
    out: &mut impl Immediate,
    radius: f64,
    sin_a: &[f32],
    cos_a: &[f32],
    sin_fa: &[f32],
    cos_fa: &[f32],
    cap: &Cap,
) {
    let n = sin_a.len() - 1;
    if let Some([x, y, z]) = cap.pole {
        out.normal(x, y, z);
    }
    out.begin(GL_TRIANGLE_FAN);
    out.vertex(0.0, 0.0, if cap.north { radius as f32 } else { -radius as f32 });
    // Counter-clockwise seen from the side the normals face: the north cap
    // runs backwards through the slices, the south cap forwards (swapped
    // for the inside).
    let backwards = cap.north == q.outside();
    let (s, c) = (cap.normal_sin, cap.normal_cos);
    let mut ring_vertex = |i: usize| {
        match q.normals {
            GLU_SMOOTH => out.normal(sin_a[i] * s, cos_a[i] * s, c),
            // Flat: each triangle's normal comes with its second ring vertex.
            GLU_FLAT if backwards && i != n => out.normal(sin_fa[i + 1] * s, cos_fa[i + 1] * s, c),
            GLU_FLAT if backwards => {}
            GLU_FLAT => out.normal(sin_fa[i] * s, cos_fa[i] * s, c),
            _ => {}
        }
        out.vertex(cap.ring_sin * sin_a[i], cap.ring_sin * cos_a[i], cap.ring_z);
    };
    if backwards {
        (0..=n).rev().for_each(&mut ring_vertex);
    } else {
        (0..=n).for_each(&mut ring_vertex);
    }
    out.end();
}
