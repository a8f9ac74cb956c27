//! Homogeneous clipping (OpenGL 1.5 §2.12).
//!
//! Triangles are clipped exactly against the near and far planes and
//! against w > 0, and against a guard band in x and y far outside the
//! viewport: inside the band the rasterizer's scissor to the viewport gives
//! exactly the fragments full clipping would, with no new vertices (so no
//! rounding differences along the viewport edges). Lines are clipped
//! against the full view volume; points are kept or dropped whole.
//!
//! With `GL_DEPTH_CLAMP` (ARB_depth_clamp) the near and far planes do not
//! clip (the fragments' depths are clamped to the depth range instead);
//! w > 0 and the other planes still do.
//!
//! The enabled user clip planes come after the view volume's, in the same
//! clipper: their distances are taken on the vertices' eye coordinates
//! (which the transform stage computes only while a plane is enabled), and
//! new vertices interpolate every attribute, eye coordinates included, as
//! for the view volume's planes.
//!
//! New vertices are always computed from the inside vertex towards the
//! outside one, so two triangles sharing an edge get the same point.

use glam::Vec4;

use super::Vertex;
use crate::gl::clip_plane::{MAX_CLIP_PLANES, UserPlanes};

/// Smallest w kept: geometry at or behind the eye plane is cut away.
const W_MIN: f32 = 1.0e-20;

/// Under `GL_DEPTH_CLAMP` the w plane sits at this fraction of a
/// primitive's largest w instead of at [`W_MIN`]: with no near plane,
/// vertices clipped at w ≈ 0 would make 1/w (and every perspective-corrected
/// attribute) too large for f32 interpolation across the primitive. What it
/// cuts away is geometry within that fraction of the eye plane, which the
/// view volume shows only where it passes as close to the eye.
const CLAMP_W_FRACTION: f32 = 1.0e-3;

/// The smallest w kept of a primitive whose vertices have clip `w`s `ws`.
fn w_floor(depth_clamp: bool, ws: impl Iterator<Item = f32>) -> f32 {
    if depth_clamp {
        (ws.fold(0.0f32, f32::max) * CLAMP_W_FRACTION).max(W_MIN)
    } else {
        W_MIN
    }
}

/// The most vertices a clipped triangle can have (3 + one per plane).
pub const MAX_CLIPPED: usize = 3 + 7 + MAX_CLIP_PLANES;

/// A clip plane: a point p is inside when `dot(coef, p) - offset >= 0`.
#[derive(Clone, Copy, Debug)]
struct Plane {
    coef: Vec4,
    offset: f32,
}

impl Plane {
    const fn new(x: f32, y: f32, z: f32, w: f32) -> Plane {
        Plane {
            coef: Vec4::new(x, y, z, w),
            offset: 0.0,
        }
    }

    #[inline]
    fn distance(&self, p: Vec4) -> f32 {
        self.coef.dot(p) - self.offset
    }

    /// Whether this is the near or the far plane (the only ones that
    /// weigh z), which `GL_DEPTH_CLAMP` turns off.
    fn is_depth(&self) -> bool {
        self.coef.z != 0.0
    }

    /// The distance in f64 (each product of two f32 values is exact).
    fn distance_f64(&self, p: Vec4) -> f64 {
        let c = self.coef;
        f64::from(c.x) * f64::from(p.x)
            + f64::from(c.y) * f64::from(p.y)
            + f64::from(c.z) * f64::from(p.z)
            + f64::from(c.w) * f64::from(p.w)
            - f64::from(self.offset)
    }
}

/// The planes a triangle is clipped against.
#[derive(Clone, Copy, Debug)]
pub struct ClipVolume {
    planes: [Plane; 7],
    /// The enabled user clip planes, in eye coordinates.
    pub user: UserPlanes,
    /// `GL_DEPTH_CLAMP`: the near and far planes do not clip.
    pub depth_clamp: bool,
}

/// A user clip plane's distance, on a vertex's eye coordinates.
#[inline]
fn user_distance(plane: Vec4, v: &Vertex) -> f32 {
    plane.dot(v.eye_position)
}

fn user_distance_f64(plane: Vec4, v: &Vertex) -> f64 {
    let (c, p) = (plane.as_dvec4(), v.eye_position.as_dvec4());
    c.dot(p)
}

impl ClipVolume {
    /// `guard_x`, `guard_y`: the band's half-size in NDC units (≥ 1).
    pub fn new(guard_x: f32, guard_y: f32, user: UserPlanes) -> ClipVolume {
        ClipVolume {
            user,
            depth_clamp: false,
            planes: [
                Plane {
                    coef: Vec4::W,
                    offset: W_MIN,
                },
                Plane::new(0.0, 0.0, 1.0, 1.0),  // near: z ≥ -w
                Plane::new(0.0, 0.0, -1.0, 1.0), // far: z ≤ w
                Plane::new(1.0, 0.0, 0.0, guard_x),
                Plane::new(-1.0, 0.0, 0.0, guard_x),
                Plane::new(0.0, 1.0, 0.0, guard_y),
                Plane::new(0.0, -1.0, 0.0, guard_y),
            ],
        }
    }

    /// The exact view volume with no guard band, its planes in Mesa's
    /// order (right, left, top, bottom, near, far; w > 0 last, which only
    /// matters at w = 0): what selection and feedback see, where the order
    /// decides at which vertex a clipped polygon starts.
    pub fn exact(user: UserPlanes) -> ClipVolume {
        ClipVolume {
            user,
            depth_clamp: false,
            planes: [
                Plane::new(-1.0, 0.0, 0.0, 1.0),
                Plane::new(1.0, 0.0, 0.0, 1.0),
                Plane::new(0.0, -1.0, 0.0, 1.0),
                Plane::new(0.0, 1.0, 0.0, 1.0),
                Plane::new(0.0, 0.0, 1.0, 1.0),
                Plane::new(0.0, 0.0, -1.0, 1.0),
                Plane {
                    coef: Vec4::W,
                    offset: W_MIN,
                },
            ],
        }
    }

    /// The volume with `GL_DEPTH_CLAMP` set to `on`.
    pub fn with_depth_clamp(self, on: bool) -> ClipVolume {
        ClipVolume {
            depth_clamp: on,
            ..self
        }
    }

    /// The planes that clip: all but near and far under depth clamping,
    /// the w plane at `w_min`.
    fn clipping_planes(&self, w_min: f32) -> impl Iterator<Item = (usize, Plane)> {
        let clamp = self.depth_clamp;
        self.planes
            .iter()
            .enumerate()
            .filter(move |(_, p)| !(clamp && p.is_depth()))
            .map(move |(k, p)| {
                let is_w = p.coef == Vec4::W;
                (k, if is_w { Plane { offset: w_min, ..*p } } else { *p })
            })
    }

    /// The guard band's half-size in NDC units, x and y.
    fn guard(&self) -> (f32, f32) {
        let x = self.planes.iter().find(|p| p.coef.x != 0.0).map_or(1.0, |p| p.coef.w);
        let y = self.planes.iter().find(|p| p.coef.y != 0.0).map_or(1.0, |p| p.coef.w);
        (x, y)
    }
}

/// Puts a clipped vertex that rounding left outside the volume back on its
/// boundary: with huge clip coordinates an intersection computed in f32
/// can miss its plane by far more than the guard band (coordinates of
/// 1e30 err by 1e23), and the rasterizer's fixed point must not see that.
/// `None` when interpolation overflowed to a non-finite position.
/// `depth_clamp`: z is not bounded by the near and far planes (the
/// fragments' depths are clamped later).
fn onto_volume(p: Vec4, gx: f32, gy: f32, depth_clamp: bool) -> Option<Vec4> {
    if !p.is_finite() {
        return None;
    }
    let w = p.w.max(W_MIN);
    let (bx, by) = (gx * w, gy * w);
    let z = if depth_clamp { p.z } else { p.z.clamp(-w, w) };
    Some(Vec4::new(p.x.clamp(-bx, bx), p.y.clamp(-by, by), z, w))
}

/// A clipped polygon: `v[..len]`, where `v[i].edge` says whether the edge
/// from `v[i]` to the next vertex is a boundary edge (edges made by the
/// clip planes are not).
pub struct ClippedPolygon {
    pub v: [Vertex; MAX_CLIPPED],
    pub len: usize,
    /// Some plane cut the triangle (otherwise `v` is the triangle itself).
    pub clipped: bool,
}

impl ClippedPolygon {
    pub fn vertices(&self) -> &[Vertex] {
        &self.v[..self.len]
    }
}

/// Clips a triangle whose `v[i].edge` are its boundary-edge flags. Returns
/// `None` when nothing is left.
pub fn clip_triangle(tri: &[Vertex; 3], volume: &ClipVolume) -> Option<ClippedPolygon> {
    if tri.iter().any(|v| !v.clip.is_finite()) {
        return None; // NaN or infinite positions: drop, never guess.
    }
    let w_min = w_floor(volume.depth_clamp, tri.iter().map(|v| v.clip.w));
    let mut out_mask = 0u16;
    for (k, plane) in volume.clipping_planes(w_min) {
        let outside = tri.iter().filter(|v| plane.distance(v.clip) < 0.0).count();
        if outside == 3 {
            return None;
        }
        if outside > 0 {
            out_mask |= 1 << k;
        }
    }
    for (k, plane) in volume.user.iter().enumerate() {
        let outside = tri.iter().filter(|v| user_distance(*plane, v) < 0.0).count();
        if outside == 3 {
            return None;
        }
        if outside > 0 {
            out_mask |= 1 << (7 + k);
        }
    }
    let mut poly = ClippedPolygon {
        v: [Vertex::default(); MAX_CLIPPED],
        len: 3,
        clipped: out_mask != 0,
    };
    poly.v[..3].copy_from_slice(tri);
    if out_mask == 0 {
        return Some(poly);
    }
    let mut scratch = [Vertex::default(); MAX_CLIPPED];
    for (k, plane) in volume.clipping_planes(w_min) {
        if out_mask & (1 << k) == 0 {
            continue;
        }
        let n = clip_against(
            &poly.v[..poly.len],
            |v| plane.distance(v.clip),
            |a, b| crossing(plane.distance_f64(a.clip), plane.distance_f64(b.clip)),
            false,
            &mut scratch,
        );
        if n < 3 {
            return None;
        }
        poly.v[..n].copy_from_slice(&scratch[..n]);
        poly.len = n;
    }
    for (k, &plane) in volume.user.iter().enumerate() {
        if out_mask & (1 << (7 + k)) == 0 {
            continue;
        }
        let n = clip_against(
            &poly.v[..poly.len],
            |v| user_distance(plane, v),
            |a, b| crossing(user_distance_f64(plane, a), user_distance_f64(plane, b)),
            true,
            &mut scratch,
        );
        if n < 3 {
            return None;
        }
        poly.v[..n].copy_from_slice(&scratch[..n]);
        poly.len = n;
    }
    let (gx, gy) = volume.guard();
    for v in &mut poly.v[..poly.len] {
        v.clip = onto_volume(v.clip, gx, gy, volume.depth_clamp)?;
    }
    Some(poly)
}

/// Where along the segment from the inside vertex (distance `d_in`) to the
/// outside one (`d_out`) the plane is crossed; the distances are computed
/// in f64, where products of f32 values are exact.
fn crossing(d_in: f64, d_out: f64) -> f64 {
    d_in / (d_in - d_out)
}

fn lerp_f64(a: Vec4, b: Vec4, t: f64) -> Vec4 {
    let l = |a: f32, b: f32| (f64::from(a) + (f64::from(b) - f64::from(a)) * t) as f32;
    Vec4::new(l(a.x, b.x), l(a.y, b.y), l(a.z, b.z), l(a.w, b.w))
}

/// One Sutherland–Hodgman step against the plane whose signed distance is
/// `distance` (inside where ≥ 0); `crossing_at(inside, outside)` is where
/// an edge crosses it, in f64. `boundary_on_plane`: whether the new edge
/// along the plane is a boundary edge (drawn in polygon mode `GL_LINE`):
/// yes for a user clip plane, no for the view volume's, as both Mesa
/// drivers (and other vendors' drivers) do. Returns the vertex count
/// written to `out`.
fn clip_against(
    input: &[Vertex],
    distance: impl Fn(&Vertex) -> f32,
    crossing_at: impl Fn(&Vertex, &Vertex) -> f64,
    boundary_on_plane: bool,
    out: &mut [Vertex; MAX_CLIPPED],
) -> usize {
    let mut n = 0;
    let mut push = |v: Vertex| {
        if n < MAX_CLIPPED {
            out[n] = v;
            n += 1;
        }
    };
    for i in 0..input.len() {
        let a = &input[i];
        let b = &input[(i + 1) % input.len()];
        let (da, db) = (distance(a), distance(b));
        let (a_in, b_in) = (da >= 0.0, db >= 0.0);
        if a_in {
            push(*a);
        }
        if a_in != b_in {
            // From the inside vertex towards the outside one.
            let (inside, outside, d_in, d_out) = if a_in { (a, b, da, db) } else { (b, a, db, da) };
            let t = d_in / (d_in - d_out);
            let mut v = inside.lerp(outside, t);
            // The position in double: far-away vertices (1e6 viewports out)
            // put the intersection in f32 pixels off its edge. The eye
            // position too, which later user planes test.
            let t64 = crossing_at(inside, outside);
            v.clip = lerp_f64(inside.clip, outside.clip, t64);
            v.eye_position = lerp_f64(inside.eye_position, outside.eye_position, t64);
            // Leaving: the new edge runs along the plane. Entering: the
            // rest of the edge a→b keeps a's flag.
            v.edge = if a_in { boundary_on_plane } else { a.edge };
            push(v);
        }
    }
    n
}

/// Clips a segment against the view volume (without its near and far
/// planes under `depth_clamp`) and the user clip planes; `None` when
/// nothing is left.
pub fn clip_line(a: &Vertex, b: &Vertex, user: &UserPlanes, depth_clamp: bool) -> Option<(Vertex, Vertex)> {
    if !a.clip.is_finite() || !b.clip.is_finite() {
        return None;
    }
    let planes = [
        Plane {
            coef: Vec4::W,
            offset: w_floor(depth_clamp, [a.clip.w, b.clip.w].into_iter()),
        },
        Plane::new(0.0, 0.0, 1.0, 1.0),
        Plane::new(0.0, 0.0, -1.0, 1.0),
        Plane::new(1.0, 0.0, 0.0, 1.0),
        Plane::new(-1.0, 0.0, 0.0, 1.0),
        Plane::new(0.0, 1.0, 0.0, 1.0),
        Plane::new(0.0, -1.0, 0.0, 1.0),
    ];
    // In f64, as for triangles: far-away endpoints must not move the part
    // of the segment that is drawn.
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for plane in planes.iter().filter(|p| !(depth_clamp && p.is_depth())) {
        let (da, db) = (plane.distance_f64(a.clip), plane.distance_f64(b.clip));
        match (da >= 0.0, db >= 0.0) {
            (true, true) => {}
            (false, false) => return None,
            (true, false) => t1 = t1.min(da / (da - db)),
            (false, true) => t0 = t0.max(da / (da - db)),
        }
        if t0 > t1 {
            return None;
        }
    }
    for &plane in user.iter() {
        let (da, db) = (user_distance_f64(plane, a), user_distance_f64(plane, b));
        match (da >= 0.0, db >= 0.0) {
            (true, true) => {}
            (false, false) => return None,
            (true, false) => t1 = t1.min(da / (da - db)),
            (false, true) => t0 = t0.max(da / (da - db)),
        }
        if t0 > t1 {
            return None;
        }
    }
    let at = |t: f64| {
        let mut v = a.lerp(b, t as f32);
        v.clip = lerp_f64(a.clip, b.clip, t);
        v.eye_position = lerp_f64(a.eye_position, b.eye_position, t);
        v
    };
    let mut na = if t0 > 0.0 { at(t0) } else { *a };
    let mut nb = if t1 < 1.0 { at(t1) } else { *b };
    na.clip = onto_volume(na.clip, 1.0, 1.0, depth_clamp)?;
    nb.clip = onto_volume(nb.clip, 1.0, 1.0, depth_clamp)?;
    Some((na, nb))
}

/// Whether a point is inside the view volume (points are never split);
/// `depth_clamp`: whatever its z.
pub fn point_visible(p: Vec4, depth_clamp: bool) -> bool {
    p.is_finite() && p.w > W_MIN && p.x.abs() <= p.w && p.y.abs() <= p.w && (depth_clamp || p.z.abs() <= p.w)
}

/// Whether a point vertex is inside the view volume and every user clip
/// plane.
pub fn point_vertex_visible(v: &Vertex, user: &UserPlanes, depth_clamp: bool) -> bool {
    point_visible(v.clip, depth_clamp) && user.contains(v.eye_position)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> Vertex {
        Vertex {
            clip: Vec4::new(x, y, z, w),
            edge: true,
            ..Vertex::default()
        }
    }

    #[test]
    fn inside_triangle_is_untouched() {
        let t = [v(0.0, 0.0, 0.0, 1.0), v(1.0, 0.0, 0.0, 1.0), v(0.0, 1.0, 0.0, 1.0)];
        let p = clip_triangle(&t, &ClipVolume::new(8.0, 8.0, UserPlanes::default())).unwrap();
        assert_eq!(p.len, 3);
    }

    #[test]
    fn near_plane_cut_makes_a_quad_with_an_undrawn_edge() {
        // One vertex behind the near plane (z < -w).
        let t = [v(0.0, 0.0, 0.0, 1.0), v(1.0, 0.0, 0.0, 1.0), v(0.0, 1.0, -3.0, 1.0)];
        let p = clip_triangle(&t, &ClipVolume::new(8.0, 8.0, UserPlanes::default())).unwrap();
        assert_eq!(p.len, 4);
        for q in p.vertices() {
            assert!(q.clip.z >= -q.clip.w - 1e-6);
        }
        assert_eq!(p.vertices().iter().filter(|q| !q.edge).count(), 1);
    }

    #[test]
    fn behind_the_eye_is_dropped_and_nan_too() {
        let t = [v(0.0, 0.0, 0.0, -1.0), v(1.0, 0.0, 0.0, -1.0), v(0.0, 1.0, 0.0, -2.0)];
        assert!(clip_triangle(&t, &ClipVolume::new(8.0, 8.0, UserPlanes::default())).is_none());
        let n = [v(f32::NAN, 0.0, 0.0, 1.0), v(1.0, 0.0, 0.0, 1.0), v(0.0, 1.0, 0.0, 1.0)];
        assert!(clip_triangle(&n, &ClipVolume::new(8.0, 8.0, UserPlanes::default())).is_none());
    }

    /// A vertex whose eye position is its clip position (an identity
    /// projection), coloured by its x.
    fn ve(x: f32, y: f32) -> Vertex {
        let p = Vec4::new(x, y, 0.0, 1.0);
        Vertex {
            clip: p,
            eye_position: p,
            color: [Vec4::splat(x); 2],
            edge: true,
            ..Vertex::default()
        }
    }

    fn planes(eqs: &[Vec4]) -> UserPlanes {
        let mut u = UserPlanes::default();
        for e in eqs {
            u.planes[u.len] = *e;
            u.len += 1;
        }
        u
    }

    #[test]
    fn user_planes_cut_triangles_lines_and_points_in_eye_space() {
        // x >= 0.25 in eye space.
        let user = planes(&[Vec4::new(1.0, 0.0, 0.0, -0.25)]);
        let volume = ClipVolume::new(8.0, 8.0, user);
        let t = [ve(-0.5, -0.5), ve(0.5, -0.5), ve(0.5, 0.5)];
        let p = clip_triangle(&t, &volume).unwrap();
        assert_eq!(p.len, 4);
        for q in p.vertices() {
            assert!(q.eye_position.x >= 0.25 - 1e-6);
            // Attributes interpolated with the position: colour = x.
            assert!((q.color[0].x - q.clip.x).abs() < 1e-6, "{q:?}");
        }
        // The new edge runs along a user plane: it is a boundary too.
        assert!(p.vertices().iter().all(|q| q.edge));
        // Wholly outside: nothing; without planes: untouched.
        let out = [ve(-0.5, -0.5), ve(0.0, -0.5), ve(0.0, 0.5)];
        assert!(clip_triangle(&out, &volume).is_none());
        let none = ClipVolume::new(8.0, 8.0, UserPlanes::default());
        assert_eq!(clip_triangle(&out, &none).unwrap().len, 3);

        let (a, b) = clip_line(&ve(-1.0, 0.0), &ve(0.75, 0.0), &user, false).unwrap();
        assert!((a.clip.x - 0.25).abs() < 1e-6 && (a.color[0].x - 0.25).abs() < 1e-6);
        assert_eq!(b.clip.x, 0.75);
        assert!(clip_line(&ve(-1.0, 0.0), &ve(0.2, 0.0), &user, false).is_none());

        assert!(point_vertex_visible(&ve(0.3, 0.0), &user, false));
        assert!(!point_vertex_visible(&ve(0.2, 0.0), &user, false));
    }

    #[test]
    fn line_is_cut_to_the_volume() {
        let (a, b) = clip_line(
            &v(-3.0, 0.0, 0.0, 1.0),
            &v(0.5, 0.0, 0.0, 1.0),
            &UserPlanes::default(),
            false,
        )
        .unwrap();
        assert!((a.clip.x + 1.0).abs() < 1e-6);
        assert_eq!(b.clip.x, 0.5);
        assert!(
            clip_line(
                &v(2.0, 0.0, 0.0, 1.0),
                &v(3.0, 0.0, 0.0, 1.0),
                &UserPlanes::default(),
                false
            )
            .is_none()
        );
    }

    #[test]
    fn depth_clamp_keeps_what_near_and_far_cut_but_not_what_is_behind_the_eye() {
        // One vertex in front of the near plane (z < -w), w > 0 everywhere.
        let t = [v(0.0, 0.0, 0.0, 1.0), v(1.0, 0.0, 0.0, 1.0), v(0.0, 1.0, -3.0, 1.0)];
        let clamped = ClipVolume::new(8.0, 8.0, UserPlanes::default()).with_depth_clamp(true);
        let p = clip_triangle(&t, &clamped).unwrap();
        assert_eq!(p.len, 3);
        assert!(!p.clipped);
        // w crossing zero is still cut, and z is then left unclamped.
        let behind = [v(0.0, 0.0, -3.0, 1.0), v(0.5, 0.0, -3.0, 1.0), v(0.0, 0.5, 3.0, -1.0)];
        let p = clip_triangle(&behind, &clamped).unwrap();
        assert!(p.vertices().iter().all(|q| q.clip.w > 0.0));
        assert!(p.vertices().iter().any(|q| q.clip.z < -q.clip.w));
        // Lines and points too.
        let (a, b) = clip_line(
            &v(0.0, 0.0, -5.0, 1.0),
            &v(0.0, 0.0, 5.0, 1.0),
            &UserPlanes::default(),
            true,
        )
        .unwrap();
        assert_eq!((a.clip.z, b.clip.z), (-5.0, 5.0));
        assert!(point_visible(Vec4::new(0.0, 0.0, 9.0, 1.0), true));
        assert!(!point_visible(Vec4::new(0.0, 0.0, 9.0, 1.0), false));
        assert!(!point_visible(Vec4::new(0.0, 0.0, 0.0, -1.0), true));
    }
}
