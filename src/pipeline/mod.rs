//! The pipeline stages, in the order data flows through them:
//!
//! 1. [`transform`]: object → eye → clip coordinates, normals, and the
//!    lighting of [`light`] (per vertex, at `glVertex` time);
//! 2. [`assemble`]: vertices → points, lines and triangles, with the
//!    provoking vertex of each (at `glVertex` time, so memory stays bounded);
//! 3. [`clip`]: homogeneous clipping against the view volume and the user
//!    clip planes;
//! 4. [`sink`]: where clipped primitives go — the rasterizer, or selection
//!    and feedback while the render mode is not `GL_RENDER`;
//! 5. [`raster`]: perspective division, viewport mapping, facing and
//!    culling, and rasterization of points, lines and triangles into spans
//!    (bitmaps: [`bitmap`]; glDrawPixels/glCopyPixels images: [`pixel_rect`]);
//! 6. [`fragment`]: texturing ([`texture`]: sampling and the texture
//!    environment), fog, alpha test, depth test, blending ([`color_ops`]),
//!    masks and the write into the framebuffer;
//!    [`per_pixel`]: the fragment path of the `exact` quality mode and of
//!    per-pixel (Phong) shading, where attributes are evaluated per pixel.
//!
//! [`options`] holds the rendering options beyond fixed-function GL;
//! [`snap`] the sub-pixel grid that transform and rasterization share.
//!
//! Which work each stage does is chosen once per state change (the
//! `*Setup` values), not tested per vertex or per pixel.
#![forbid(unsafe_code)]

pub mod assemble;
pub mod bitmap;
pub mod clip;
pub mod color_ops;
pub mod combine;
pub mod fragment;
#[cfg(target_arch = "x86_64")]
pub mod fragment_avx2;
pub mod fragment_stages;
pub mod lanes;
pub mod light;
pub mod options;
pub mod per_pixel;
pub mod pixel_rect;
pub mod raster;
pub mod sink;
pub mod snap;
pub mod texgen;
pub mod texture;
pub mod transform;
pub mod varyings;
pub mod vertex_batch;

use glam::{Vec3, Vec4};

/// A vertex after transform and lighting: what assembly, clipping and
/// rasterization work with.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vertex {
    pub clip: Vec4,
    /// Primary colours of the front and back faces (equal unless two-sided
    /// lighting is on).
    pub color: [Vec4; 2],
    /// Secondary (separate specular) colours, zero unless that mode is on.
    pub secondary: [Vec4; 2],
    /// Texture coordinates per unit (those of the units texturing uses, and
    /// unit 0's, which feedback reports).
    pub texcoord: varyings::TexCoords,
    /// The edge flag: whether the polygon edge starting here is a boundary.
    pub edge: bool,
    /// Where the vertex lands in the window, worked out once per vertex (a
    /// vertex is shared by several triangles of a strip or fan).
    pub window: WindowPos,
    /// What per-pixel shading interpolates (zero unless it is on).
    pub eye: EyeAttribs,
    /// Homogeneous eye coordinates, what user clip planes test (zero unless
    /// a plane is enabled).
    pub eye_position: Vec4,
    /// The fog coordinate, |z| in eye space (zero unless fog is on).
    pub fog: f32,
    /// The derived point size of §3.3 (zero unless point attenuation is
    /// on: then every point has the state's size).
    pub point_size: f32,
}

/// A vertex's eye-space position and normal (as the lighting equation would
/// see it) and its unlit colour (for colour material), for per-pixel
/// shading.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EyeAttribs {
    pub position: Vec3,
    pub normal: Vec3,
    pub color: Vec4,
}

impl EyeAttribs {
    pub fn lerp(&self, o: &EyeAttribs, t: f32) -> EyeAttribs {
        EyeAttribs {
            position: self.position.lerp(o.position, t),
            normal: self.normal.lerp(o.normal, t),
            color: self.color.lerp(o.color, t),
        }
    }
}

/// A vertex's window position, valid when `inside` (the vertex needs no
/// clipping: inside the near and far planes and the guard band).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindowPos {
    pub x: f32,
    pub y: f32,
    /// Depth in depth-buffer units.
    pub z: f32,
    pub inv_w: f32,
    /// The position snapped to the rasterizer's 1/256-pixel grid.
    pub snap: [i32; 2],
    pub inside: bool,
}

impl Vertex {
    /// The vertex at `t` along the way from `self` to `other` (clip space).
    pub fn lerp(&self, other: &Vertex, t: f32) -> Vertex {
        Vertex {
            clip: self.clip.lerp(other.clip, t),
            color: [
                self.color[0].lerp(other.color[0], t),
                self.color[1].lerp(other.color[1], t),
            ],
            secondary: [
                self.secondary[0].lerp(other.secondary[0], t),
                self.secondary[1].lerp(other.secondary[1], t),
            ],
            texcoord: self.texcoord.lerp(&other.texcoord, t),
            edge: self.edge,
            // New vertices come from clipping, which maps them itself.
            window: WindowPos::default(),
            eye: self.eye.lerp(&other.eye, t),
            eye_position: self.eye_position.lerp(other.eye_position, t),
            fog: self.fog + (other.fog - self.fog) * t,
            point_size: self.point_size + (other.point_size - self.point_size) * t,
        }
    }
}
