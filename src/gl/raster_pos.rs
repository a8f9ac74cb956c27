//! The current raster position (OpenGL 1.5 §2.13; `glWindowPos` of 1.4)
//! and `glBitmap` (§3.7), which draws at it and moves it on.
//!
//! `glRasterPos` treats its argument like a vertex: modelview and
//! projection, the clip test of a point (outside the view volume or an
//! enabled user clip plane the raster position becomes invalid, and then
//! bitmaps draw nothing and do not move it), the viewport. Its colour is the
//! current colour, or the lit colour of the front face when lighting is on;
//! its texture coordinates go through the texture matrix; its distance is
//! the eye-space distance. An invalid
//! raster position keeps its other values, as in Mesa. `glWindowPos` sets
//! window coordinates directly (z clamped to [0, 1], then mapped to the depth
//! range) with the current colour and texture coordinates, and is always
//! valid.

use super::texture::MAX_UNITS;
use crate::pipeline::texgen::TexGenSetup;
use crate::pipeline::transform::UnitCoords;
use glam::{Vec3, Vec4, Vec4Swizzles};

use super::context::Context;
use super::error::{GlError, GlResult};
use super::select::{RenderMode, raster_rectangle_outside_render};
use crate::abi::gl::GL_BITMAP_TOKEN;
use crate::abi::types::GLenum;
use crate::framebuffer::DEPTH_MAX;
use crate::pipeline::bitmap::{self, BitmapImage};
use crate::pipeline::clip::point_vertex_visible;

/// The raster position's secondary colour (OpenGL 2.1's name; Mesa answers
/// it in every version).
pub const GL_CURRENT_RASTER_SECONDARY_COLOR: GLenum = 0x845F;

/// The state `GL_CURRENT_RASTER_*` reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window x, y, z (z in [0, 1]) and the clip w.
    pub window: Vec4,
    pub valid: bool,
    pub color: Vec4,
    pub secondary: Vec4,
    pub distance: f32,
    /// Per texture unit (`GL_CURRENT_RASTER_TEXTURE_COORDS` reads the
    /// active unit's).
    pub texcoord: [Vec4; MAX_UNITS],
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            window: Vec4::new(0.0, 0.0, 0.0, 1.0),
            valid: true,
            color: Vec4::ONE,
            secondary: Vec4::new(0.0, 0.0, 0.0, 1.0),
            distance: 0.0,
            texcoord: [Vec4::new(0.0, 0.0, 0.0, 1.0); MAX_UNITS],
        }
    }
}

fn clamp_color(c: Vec4) -> Vec4 {
    c.clamp(Vec4::ZERO, Vec4::ONE)
}

/// `glRasterPos{234}{sifd}{v}`.
pub fn raster_pos(ctx: &mut Context, object: Vec4) {
    // Transformed and lit as a vertex would be under the current state.
    let derived = ctx.raster_setup();
    let s = ctx.state();
    let m = &s.matrices;
    let v = derived.vertex.process(object, &ctx.current, &s.lighting);
    // GL_DEPTH_CLAMP: the near and far planes do not make it invalid.
    if !point_vertex_visible(&v, &derived.vertex.user_planes, s.clip_planes.depth_clamp) {
        ctx.raster.valid = false;
        return;
    }
    // Window coordinates as the viewport maps a vertex.
    let vp = &s.viewport;
    let inv_w = 1.0 / v.clip.w;
    let (sx, sy) = (vp.width as f32 / 2.0, vp.height as f32 / 2.0);
    let (ox, oy) = (vp.x as f32 + sx, vp.y as f32 + sy);
    let sz = ((vp.far - vp.near) / 2.0) as f32;
    let oz = ((vp.far + vp.near) / 2.0) as f32;
    let eye = *m.modelview.top() * object;
    let lit = s.lighting.enabled;
    let raster = RasterPos {
        window: Vec4::new(
            ox + sx * (v.clip.x * inv_w),
            oy + sy * (v.clip.y * inv_w),
            // Under GL_DEPTH_CLAMP a position beyond near or far keeps its
            // depth as it is (as Mesa); the fragments of what is drawn
            // there are clamped.
            oz + sz * (v.clip.z * inv_w),
            v.clip.w,
        ),
        valid: true,
        color: clamp_color(v.color[0]),
        secondary: if lit {
            clamp_color(v.secondary[0])
        } else {
            clamp_color(ctx.current.secondary_color)
        },
        // §2.13: the current fog coordinate when it is the fog source
        // (as it is, sign included, as in Mesa), else the eye distance.
        distance: if s.fog.coord_source == crate::abi::glext::GL_FOG_COORDINATE {
            ctx.current.fog_coord
        } else {
            eye.xyz().length()
        },
        // Each unit's current coordinates, generated ones put in, through
        // its texture matrix (whether or not the unit textures, as Mesa).
        texcoord: std::array::from_fn(|u| {
            let unit = UnitCoords {
                texgen: TexGenSetup::new(&s.texgen[u]),
                matrix: Some(*m.texture[u].top()),
            };
            derived
                .vertex
                .unit_texcoord(&unit, ctx.current.texcoord[u], &ctx.current, object)
        }),
    };
    ctx.raster = raster;
    if ctx.render_mode.mode == RenderMode::Select {
        // A valid raster position is a hit (§5.2).
        ctx.render_mode.select.hit(raster.window.z);
    }
}

/// `glWindowPos{23}{sifd}{v}`.
pub fn window_pos(ctx: &mut Context, x: f32, y: f32, z: f32) {
    window_pos4(ctx, [x, y, z, 1.0]);
}

/// `glWindowPos4{sifd}{v}MESA`: as `glWindowPos3`, with the raster
/// position's w given (Mesa stores it as it is).
pub fn window_pos4(ctx: &mut Context, [x, y, z, w]: [f32; 4]) {
    let vp = &ctx.state().viewport;
    let z = f64::from(z.clamp(0.0, 1.0));
    ctx.raster = RasterPos {
        window: Vec4::new(x, y, (vp.near + z * (vp.far - vp.near)) as f32, w),
        valid: true,
        color: clamp_color(ctx.current.color),
        secondary: clamp_color(ctx.current.secondary_color),
        distance: 0.0,
        texcoord: ctx.current.texcoord,
    };
}

/// Mesa places a bitmap at ⌊x_r − x_o + 10⁻⁴⌋ rather than the spec's
/// ⌊x_r − x_o⌋, so that a raster position computed a little below an integer
/// (9.99999 for 10) lands where the program meant it; softgl does the same
/// so text sits where Mesa puts it.
pub const BITMAP_EPSILON: f32 = 1.0e-4;

/// `glBitmap`: draws the set bits as fragments of the raster colour and
/// depth at the raster position less the origin, then moves the raster
/// position by (`xmove`, `ymove`). Nothing happens while it is invalid.
#[allow(clippy::too_many_arguments)]
pub fn bitmap(
    ctx: &mut Context,
    width: i32,
    height: i32,
    xorig: f32,
    yorig: f32,
    xmove: f32,
    ymove: f32,
    image: Option<BitmapImage<'_>>,
) -> GlResult {
    if width < 0 || height < 0 {
        return Err(GlError::InvalidValue);
    }
    if !ctx.raster.valid {
        return Ok(());
    }
    let r = ctx.raster;
    if raster_rectangle_outside_render(ctx, GL_BITMAP_TOKEN) {
        // Selection and feedback: a hit or a token, no fragments.
        ctx.raster.window += Vec3::new(xmove, ymove, 0.0).extend(0.0);
        return Ok(());
    }
    if let Some(image) = image.filter(|_| width > 0 && height > 0) {
        let x = (r.window.x + BITMAP_EPSILON - xorig).floor();
        let y = (r.window.y + BITMAP_EPSILON - yorig).floor();
        if x.is_finite() && y.is_finite() {
            ctx.flush_batch();
            let derived = ctx.raster_setup();
            let raster = &derived.raster;
            let mut color = r.color;
            if raster.secondary {
                color += r.secondary.truncate().extend(0.0);
            }
            let fragment = bitmap::Fragment {
                color: crate::pipeline::fragment::pack_unit_color(color),
                depth: r.window.z * DEPTH_MAX as f32,
                fog: r.distance,
                tex: r.texcoord,
            };
            bitmap::draw(raster, ctx.framebuffer_mut(), x as i64, y as i64, &image, fragment);
        }
    }
    ctx.raster.window += Vec3::new(xmove, ymove, 0.0).extend(0.0);
    Ok(())
}
