//! Vertex transformation (OpenGL 1.5 §2.11): object coordinates to eye and
//! clip coordinates, normals by the inverse transpose of the modelview, and
//! the per-vertex lighting call.

use glam::{DMat3, DMat4, DVec3, Mat3, Mat4, Vec3, Vec4, Vec4Swizzles};

use super::light::{LightSetup, MaterialProducts};
use super::options::{LightingMode, Quality, RenderOptions};
use super::raster::ViewportMap;
use super::snap::snap_coordinate;
use super::texgen::TexGenSetup;
use super::varyings::{TexCoords, live_units};
use super::{EyeAttribs, Vertex, WindowPos};
use crate::gl::clip_plane::UserPlanes;
use crate::gl::lighting::Lighting;
use crate::gl::texture::MAX_UNITS;

/// How eye-space normals are scaled before lighting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NormalScaling {
    None,
    /// `GL_RESCALE_NORMAL` (without `GL_NORMALIZE`): multiply by this factor.
    Rescale(f32),
    /// `GL_NORMALIZE`.
    Normalize,
}

/// The per-vertex work for the current state.
#[derive(Clone, Debug)]
pub struct VertexSetup {
    pub mvp: Mat4,
    pub modelview: Mat4,
    /// Inverse transpose of the modelview's upper 3×3.
    pub normal_matrix: Mat3,
    pub normal_scaling: NormalScaling,
    /// `None` when lighting is off: vertices keep the current colour.
    pub lighting: Option<LightSetup>,
    /// Per-pixel shading is on: vertices also carry [`EyeAttribs`].
    pub per_pixel: bool,
    /// Fog is on: vertices carry their fog coordinate, |z| in eye space
    /// or, with `fog_from_coord`, the current `glFogCoord`.
    pub fog: bool,
    /// `GL_FOG_COORDINATE_SOURCE` is `GL_FOG_COORDINATE`. The vertex then
    /// carries |glFogCoord|: both Mesa drivers take the absolute value per
    /// vertex, before interpolation (the spec names the coordinate itself;
    /// the two differ only for negative coordinates).
    pub fog_from_coord: bool,
    /// Lighting is off and `GL_COLOR_SUM` is on: vertices carry the current
    /// secondary colour (§3.9).
    pub color_sum: bool,
    /// The `exact` mode's double-precision matrices.
    pub double: Option<DoubleMatrices>,
    /// The viewport transform and the guard band (as in `RasterSetup`), to
    /// map vertices that need no clipping to the window once.
    pub viewport: ViewportMap,
    pub guard: (f32, f32),
    /// The enabled user clip planes: when there are any, vertices carry
    /// their eye position and those outside a plane are marked for
    /// clipping.
    pub user_planes: UserPlanes,
    /// Per texture unit: how its coordinates are made.
    pub tex_units: [UnitCoords; MAX_UNITS],
    /// The units whose coordinates vertices carry ([`Vertex::texcoord`]):
    /// the textured ones, and unit 0.
    pub tex_mask: u8,
    /// Point size attenuation (`GL_POINT_DISTANCE_ATTENUATION`), when it
    /// is not the default constant 1: vertices carry their derived size.
    pub point: Option<PointAttenuation>,
}

/// How a texture unit's coordinates are made from the current ones.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UnitCoords {
    /// Texture coordinate generation, when the unit textures and a
    /// coordinate is generated.
    pub texgen: Option<TexGenSetup>,
    /// The unit's texture matrix, when it textures and the matrix is not
    /// the identity.
    pub matrix: Option<Mat4>,
}

/// The derived point size of §3.3: size · sqrt(1 / (a + b·d + c·d²)),
/// d the eye-space distance from the eye to the vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointAttenuation {
    /// `glPointSize`'s size.
    pub size: f32,
    /// (a, b, c).
    pub coefficients: [f32; 3],
}

impl PointAttenuation {
    /// The derived size at eye position `eye` (homogeneous). A factor
    /// that is not positive leaves the size as it is (as in Mesa, whose
    /// reciprocal square root of it would be meaningless).
    pub fn size_at(&self, eye: Vec4) -> f32 {
        let e = if eye.w != 0.0 && eye.w != 1.0 {
            eye.xyz() / eye.w
        } else {
            eye.xyz()
        };
        let d = e.length();
        let [a, b, c] = self.coefficients;
        let q = a + d * (b + d * c);
        if q > 0.0 && q.is_finite() {
            self.size * (1.0 / q).sqrt()
        } else {
            self.size
        }
    }
}

/// The transform in double precision.
#[derive(Clone, Debug)]
pub struct DoubleMatrices {
    pub mvp: DMat4,
    pub modelview: DMat4,
    pub normal_matrix: DMat3,
}

/// The attributes current when `glVertex` is called.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub secondary_color: Vec4,
    pub normal: Vec3,
    /// The texture coordinates of each unit (`glMultiTexCoord`).
    pub texcoord: [Vec4; MAX_UNITS],
    /// `glFogCoord` (GL 1.4).
    pub fog_coord: f32,
    pub edge_flag: bool,
}

impl Default for CurrentAttribs {
    fn default() -> Self {
        CurrentAttribs {
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            normal: Vec3::Z,
            texcoord: [Vec4::new(0.0, 0.0, 0.0, 1.0); MAX_UNITS],
            fog_coord: 0.0,
            edge_flag: true,
        }
    }
}

impl VertexSetup {
    pub fn new(
        modelview: &Mat4,
        projection: &Mat4,
        lighting: &Lighting,
        viewport: ViewportMap,
        guard: (f32, f32),
        user_planes: UserPlanes,
        options: &RenderOptions,
    ) -> VertexSetup {
        let mut setup = VertexSetup {
            mvp: Mat4::IDENTITY,
            modelview: Mat4::IDENTITY,
            normal_matrix: Mat3::IDENTITY,
            normal_scaling: NormalScaling::None,
            lighting: lighting.enabled.then(|| LightSetup::new(lighting, options)),
            per_pixel: lighting.enabled && options.shading == LightingMode::Phong,
            fog: false,
            fog_from_coord: false,
            color_sum: false,
            double: None,
            viewport,
            guard,
            user_planes,
            tex_units: [UnitCoords::default(); MAX_UNITS],
            tex_mask: 1,
            point: None,
        };
        setup.set_matrices(modelview, projection, lighting, options);
        setup
    }

    /// Recomputes what depends on the modelview and projection matrices
    /// (the lighting's set-up is in eye space and does not).
    pub fn set_matrices(&mut self, modelview: &Mat4, projection: &Mat4, lighting: &Lighting, options: &RenderOptions) {
        let upper = Mat3::from_mat4(*modelview);
        // A singular modelview has no inverse; keep normals as they are then.
        let inverse = if upper.determinant() != 0.0 {
            upper.inverse()
        } else {
            Mat3::IDENTITY
        };
        let normal_scaling = if lighting.normalize {
            NormalScaling::Normalize
        } else if lighting.rescale_normal {
            // The length of the inverse's third row (the spec's m31..m33).
            let row = inverse.row(2);
            let len = row.length();
            NormalScaling::Rescale(if len > 0.0 { 1.0 / len } else { 1.0 })
        } else {
            NormalScaling::None
        };
        let double = (options.quality == Quality::Exact).then(|| {
            let (mv, p) = (modelview.as_dmat4(), projection.as_dmat4());
            let upper = DMat3::from_mat4(mv);
            let inverse = if upper.determinant() != 0.0 {
                upper.inverse()
            } else {
                DMat3::IDENTITY
            };
            DoubleMatrices {
                mvp: p * mv,
                modelview: mv,
                normal_matrix: inverse.transpose(),
            }
        });
        self.mvp = *projection * *modelview;
        self.modelview = *modelview;
        self.normal_matrix = inverse.transpose();
        self.normal_scaling = normal_scaling;
        self.double = double;
    }

    /// The vertex's texture coordinates of each unit it carries into
    /// `out`: the current ones, or those generated from `object`
    /// (§2.11.4), through the unit's texture matrix.
    #[inline(always)]
    fn texcoords(&self, current: &CurrentAttribs, object: Vec4, out: &mut TexCoords) {
        out.mask = self.tex_mask;
        if self.tex_mask == 1 && self.tex_units[0] == UnitCoords::default() {
            // No unit textures: unit 0's coordinates as they are (for feedback).
            out.units[0] = current.texcoord[0];
            return;
        }
        for u in live_units(self.tex_mask) {
            out.units[u] = self.unit_texcoord(&self.tex_units[u], current.texcoord[u], current, object);
        }
    }

    /// One unit's coordinates made from `t` as `setup` says: generated
    /// coordinates put in, then the texture matrix.
    #[inline]
    pub fn unit_texcoord(&self, setup: &UnitCoords, t: Vec4, current: &CurrentAttribs, object: Vec4) -> Vec4 {
        let t = match &setup.texgen {
            Some(g) => {
                let eye = if g.needs_eye {
                    self.modelview * object
                } else {
                    Vec4::ZERO
                };
                let normal = if g.needs_normal {
                    self.eye_normal(current.normal)
                } else {
                    Vec3::ZERO
                };
                g.apply(t, object, eye, normal)
            }
            None => t,
        };
        match &setup.matrix {
            Some(m) => *m * t,
            None => t,
        }
    }

    /// The secondary colour of an unlit vertex: the current one under
    /// `GL_COLOR_SUM`, clamped (§2.14.6), else zero.
    #[inline]
    fn unlit_secondary(&self, current: &CurrentAttribs) -> Vec4 {
        if self.color_sum {
            super::light::clamp_unit(current.secondary_color)
        } else {
            Vec4::ZERO
        }
    }

    /// The normal as the lighting equation sees it: transformed, then
    /// rescaled or normalised as the state asks.
    #[inline]
    fn eye_normal(&self, normal: Vec3) -> Vec3 {
        let n = self.normal_matrix * normal;
        match self.normal_scaling {
            NormalScaling::None => n,
            NormalScaling::Rescale(f) => n * f,
            NormalScaling::Normalize => {
                let len2 = n.length_squared();
                if len2 > 0.0 { n / len2.sqrt() } else { n }
            }
        }
    }

    /// [`Self::process`] in double precision (the `exact` mode).
    fn process_f64(&self, d: &DoubleMatrices, object: Vec4, current: &CurrentAttribs, lighting: &Lighting) -> Vertex {
        let o = object.as_dvec4();
        let clip = (d.mvp * o).as_vec4();
        let mut eye_attribs = EyeAttribs::default();
        let (color, secondary) = match &self.lighting {
            None => (
                [super::light::clamp_unit(current.color); 2],
                [self.unlit_secondary(current); 2],
            ),
            Some(light) => {
                let e = d.modelview * o;
                let eye = if e.w != 0.0 && e.w != 1.0 {
                    e.xyz() / e.w
                } else {
                    e.xyz()
                };
                let n = d.normal_matrix * current.normal.as_dvec3();
                let n = match self.normal_scaling {
                    NormalScaling::None => n,
                    NormalScaling::Rescale(f) => n * f64::from(f),
                    NormalScaling::Normalize => {
                        let len2 = n.length_squared();
                        if len2 > 0.0 { n / len2.sqrt() } else { n }
                    }
                };
                if self.per_pixel {
                    eye_attribs = EyeAttribs {
                        position: eye.as_vec3(),
                        normal: n.as_vec3(),
                        color: current.color,
                    };
                }
                let lit = |side: usize, n: DVec3| {
                    let l = light.shade_f64(&lighting.effective_material(side), eye, n);
                    (
                        l.primary.as_vec3().extend(l.alpha as f32),
                        l.secondary.as_vec3().extend(0.0),
                    )
                };
                let front = lit(0, n);
                let back = if light.two_side { lit(1, -n) } else { front };
                ([front.0, back.0], [front.1, back.1])
            }
        };
        let eye_position = if self.user_planes.is_empty() {
            Vec4::ZERO
        } else {
            (d.modelview * o).as_vec4()
        };
        let mut texcoord = TexCoords::default();
        self.texcoords(current, object, &mut texcoord);
        Vertex {
            clip,
            color,
            secondary,
            texcoord,
            edge: current.edge_flag,
            window: self.window_clipped(clip, eye_position),
            eye: eye_attribs,
            eye_position,
            fog: if !self.fog {
                0.0
            } else if self.fog_from_coord {
                current.fog_coord.abs()
            } else {
                (d.modelview.row(2).dot(o) as f32).abs()
            },
            point_size: self.point.map_or(0.0, |p| p.size_at((d.modelview * o).as_vec4())),
        }
    }

    /// [`Self::window`], for a vertex outside a user clip plane too. Always
    /// inlined, as is [`Self::window`]: returned through the stack, the
    /// position was read back before its stores could forward (a third of
    /// `process_into`'s time in the lit scenes).
    #[inline(always)]
    fn window_clipped(&self, clip: Vec4, eye_position: Vec4) -> WindowPos {
        let mut w = self.window(clip);
        if !self.user_planes.is_empty() && !self.user_planes.contains(eye_position) {
            w.inside = false;
        }
        w
    }

    /// The window position of a vertex that needs no clipping.
    #[inline(always)]
    fn window(&self, clip: Vec4) -> WindowPos {
        let c = clip;
        // A finite w, and the band's bounds kept finite (guard · w can
        // overflow to ∞, which an infinite x would pass).
        let inside = c.w > 0.0
            && c.w < f32::INFINITY
            && c.z.abs() <= c.w
            && c.x.abs() <= (self.guard.0 * c.w).min(f32::MAX)
            && c.y.abs() <= (self.guard.1 * c.w).min(f32::MAX);
        if !inside {
            return WindowPos::default();
        }
        let (x, y, z, inv_w) = self.viewport.map(c);
        WindowPos {
            x,
            y,
            z,
            inv_w,
            snap: [snap_coordinate(x) as i32, snap_coordinate(y) as i32],
            inside,
        }
    }

    /// Transforms and lights one vertex.
    pub fn process(&self, object: Vec4, current: &CurrentAttribs, lighting: &Lighting) -> Vertex {
        let mut v = Vertex::default();
        self.process_into(object, current, lighting, None, &mut v);
        v
    }

    /// The material products [`Self::process_into`] can reuse between
    /// vertices (`None` when it makes none: unlit, or the `exact` mode).
    pub fn products(&self, lighting: &Lighting) -> Option<MaterialProducts> {
        match &self.lighting {
            Some(light) if self.double.is_none() => Some(MaterialProducts::new(light, lighting)),
            _ => None,
        }
    }

    /// [`Self::process`] into `out`, in place: a vertex is large, and
    /// returning one costs a copy of it. `products` are those of
    /// [`Self::products`] for the current materials, if the caller keeps
    /// them; else they are made for this vertex.
    pub fn process_into(
        &self,
        object: Vec4,
        current: &CurrentAttribs,
        lighting: &Lighting,
        products: Option<&MaterialProducts>,
        out: &mut Vertex,
    ) {
        if let Some(d) = &self.double {
            *out = self.process_f64(d, object, current, lighting);
            return;
        }
        let clip = self.mvp * object;
        let mut eye_attribs = EyeAttribs::default();
        let (color, secondary) = match &self.lighting {
            None => (
                [super::light::clamp_unit(current.color); 2],
                [self.unlit_secondary(current); 2],
            ),
            Some(light) => {
                let eye = if light.needs_eye_position {
                    let e = self.modelview * object;
                    if e.w != 0.0 && e.w != 1.0 {
                        e.xyz() / e.w
                    } else {
                        e.xyz()
                    }
                } else {
                    Vec3::ZERO
                };
                let n = self.eye_normal(current.normal);
                if self.per_pixel {
                    eye_attribs = EyeAttribs {
                        // Read only when the equation needs it.
                        position: eye,
                        normal: n,
                        color: current.color,
                    };
                }
                let made;
                let p = match products {
                    Some(p) => p,
                    None => {
                        made = MaterialProducts::new(light, lighting);
                        &made
                    }
                };
                let front = light.shade_products(&p.front, eye, n);
                let back = match &p.back {
                    Some(back) => light.shade_products(back, eye, -n),
                    None => front,
                };
                ([front.primary, back.primary], [front.secondary, back.secondary])
            }
        };
        // Only paid for while a plane is enabled.
        let eye_position = if self.user_planes.is_empty() {
            Vec4::ZERO
        } else {
            self.modelview * object
        };
        out.clip = clip;
        out.color = color;
        out.secondary = secondary;
        self.texcoords(current, object, &mut out.texcoord);
        out.edge = current.edge_flag;
        out.window = self.window_clipped(clip, eye_position);
        out.eye = eye_attribs;
        out.eye_position = eye_position;
        out.fog = if !self.fog {
            0.0
        } else if self.fog_from_coord {
            current.fog_coord.abs()
        } else {
            self.modelview.row(2).dot(object).abs()
        };
        out.point_size = self.point.map_or(0.0, |p| p.size_at(self.modelview * object));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_viewport() -> ViewportMap {
        ViewportMap {
            ox: 0.0,
            oy: 0.0,
            sx: 1.0,
            sy: 1.0,
            oz: 0.0,
            sz: 1.0,
        }
    }

    #[test]
    fn normals_use_inverse_transpose() {
        // Non-uniform scale: a normal (1,1,0)/√2 of the plane x + y = c
        // becomes proportional to (1/2, 1, 0) under scale (2, 1, 1).
        let mv = Mat4::from_scale(Vec3::new(2.0, 1.0, 1.0));
        let setup = VertexSetup::new(
            &mv,
            &Mat4::IDENTITY,
            &Lighting::default(),
            test_viewport(),
            (1.0, 1.0),
            UserPlanes::default(),
            &RenderOptions::default(),
        );
        let n = setup.normal_matrix * Vec3::new(1.0, 1.0, 0.0);
        assert!((n.x * 2.0 - n.y).abs() < 1e-6);
    }

    #[test]
    fn rescale_factor_undoes_uniform_scale() {
        let l = Lighting {
            rescale_normal: true,
            ..Lighting::default()
        };
        let setup = VertexSetup::new(
            &Mat4::from_scale(Vec3::splat(4.0)),
            &Mat4::IDENTITY,
            &l,
            test_viewport(),
            (1.0, 1.0),
            UserPlanes::default(),
            &RenderOptions::default(),
        );
        match setup.normal_scaling {
            NormalScaling::Rescale(f) => assert!((f - 4.0).abs() < 1e-5),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn unlit_vertex_keeps_current_colour() {
        let setup = VertexSetup::new(
            &Mat4::IDENTITY,
            &Mat4::IDENTITY,
            &Lighting::default(),
            test_viewport(),
            (1.0, 1.0),
            UserPlanes::default(),
            &RenderOptions::default(),
        );
        let cur = CurrentAttribs {
            color: Vec4::new(0.1, 0.2, 0.3, 0.4),
            ..Default::default()
        };
        let v = setup.process(Vec4::new(1.0, 2.0, 3.0, 1.0), &cur, &Lighting::default());
        assert_eq!(v.color, [cur.color; 2]);
        assert_eq!(v.clip, Vec4::new(1.0, 2.0, 3.0, 1.0));
    }

    #[test]
    fn infinite_coordinates_go_to_the_clipper() {
        // guard · w overflows to ∞ here; an infinite x must still count as
        // outside the band (found by the fuzzer: ∞ reached the edge maths).
        let setup = VertexSetup::new(
            &Mat4::IDENTITY,
            &Mat4::IDENTITY,
            &Lighting::default(),
            test_viewport(),
            (1e3, 1e3),
            UserPlanes::default(),
            &RenderOptions::default(),
        );
        let cur = CurrentAttribs::default();
        for object in [
            Vec4::new(f32::INFINITY, 0.0, 0.0, 1e38),
            Vec4::new(0.0, f32::NEG_INFINITY, 0.0, 1e38),
            Vec4::new(0.0, 0.0, f32::INFINITY, f32::INFINITY),
            Vec4::new(0.0, 0.0, 0.0, f32::INFINITY),
        ] {
            assert!(
                !setup.process(object, &cur, &Lighting::default()).window.inside,
                "{object}"
            );
        }
        assert!(
            setup
                .process(Vec4::new(1e38, 0.0, 0.0, 1e38), &cur, &Lighting::default())
                .window
                .inside
        );
    }
}
