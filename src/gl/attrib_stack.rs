//! The attribute stacks (OpenGL 1.5 §6.1.14): `glPushAttrib`/`glPopAttrib`
//! save and restore groups of server state, `glPushClientAttrib`/
//! `glPopClientAttrib` groups of client state.
//!
//! Which state belongs to which group is the "attribute" column of the
//! spec's state tables: [`CAPABILITY_GROUPS`] for the capabilities (every
//! one is also in `GL_ENABLE_BIT`), [`SavedServer`] and [`SavedClient`] for
//! the rest, one field per group. The matrix stacks belong to no group
//! (`GL_TRANSFORM_BIT` holds the matrix mode and the clip plane equations).
//! Groups of features softgl does not implement (polygon stipple,
//! multisampling) save only the capabilities softgl records for them.
//!
//! A pop restores the current values first, then the capabilities, then the
//! rest, as Mesa does: re-enabling `GL_COLOR_MATERIAL` applies the restored
//! current colour to the materials (as `glEnable` does), and a restored
//! `GL_LIGHTING_BIT` then puts the saved materials back over it. Restoring
//! the current colour alone does not touch the materials.

use super::arrays::ClientArrays;
use super::buffers::{Hints, Viewport};
use super::clip_plane::MAX_CLIP_PLANES;
use super::context::Context;
use super::enable;
use super::error::{GlError, GlResult};
use super::fragment_ops::{AlphaTest, BlendState, FogState};
use super::lighting::{Faces, Light, LightModel, MAX_LIGHTS, Material};
use super::matrix::MatrixMode;
use super::pixels::PixelStore;
use super::pixels::transfer::PixelMode;
use super::raster_pos::RasterPos;
use super::stencil::{GL_STENCIL_TEST_TWO_SIDE_EXT, StencilState};
use super::texture::{MAX_UNITS, Params, Target, TexEnv};
use crate::abi::gl::*;
use crate::abi::glext::GL_COLOR_SUM;
use crate::abi::types::{GLbitfield, GLenum};
use crate::pipeline::transform::CurrentAttribs;
use glam::Vec4;

/// `GL_MAX_ATTRIB_STACK_DEPTH` (Mesa's value).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;
/// `GL_MAX_CLIENT_ATTRIB_STACK_DEPTH` (Mesa's value).
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// Every capability softgl records, with the group it belongs to besides
/// `GL_ENABLE_BIT`.
pub const CAPABILITY_GROUPS: &[(GLenum, GLbitfield)] = &[
    (GL_ALPHA_TEST, GL_COLOR_BUFFER_BIT),
    (GL_BLEND, GL_COLOR_BUFFER_BIT),
    (GL_DITHER, GL_COLOR_BUFFER_BIT),
    (GL_INDEX_LOGIC_OP, GL_COLOR_BUFFER_BIT),
    (GL_COLOR_LOGIC_OP, GL_COLOR_BUFFER_BIT),
    (GL_POINT_SMOOTH, GL_POINT_BIT),
    (GL_LINE_SMOOTH, GL_LINE_BIT),
    (GL_LINE_STIPPLE, GL_LINE_BIT),
    (GL_CULL_FACE, GL_POLYGON_BIT),
    (GL_POLYGON_SMOOTH, GL_POLYGON_BIT),
    (GL_POLYGON_STIPPLE, GL_POLYGON_BIT),
    (GL_POLYGON_OFFSET_FILL, GL_POLYGON_BIT),
    (GL_POLYGON_OFFSET_LINE, GL_POLYGON_BIT),
    (GL_POLYGON_OFFSET_POINT, GL_POLYGON_BIT),
    (GL_LIGHTING, GL_LIGHTING_BIT),
    (GL_LIGHT0, GL_LIGHTING_BIT),
    (GL_LIGHT1, GL_LIGHTING_BIT),
    (GL_LIGHT2, GL_LIGHTING_BIT),
    (GL_LIGHT3, GL_LIGHTING_BIT),
    (GL_LIGHT4, GL_LIGHTING_BIT),
    (GL_LIGHT5, GL_LIGHTING_BIT),
    (GL_LIGHT6, GL_LIGHTING_BIT),
    (GL_LIGHT7, GL_LIGHTING_BIT),
    (GL_COLOR_MATERIAL, GL_LIGHTING_BIT),
    (GL_DEPTH_TEST, GL_DEPTH_BUFFER_BIT),
    (GL_STENCIL_TEST, GL_STENCIL_BUFFER_BIT),
    (GL_STENCIL_TEST_TWO_SIDE_EXT, GL_STENCIL_BUFFER_BIT),
    (GL_NORMALIZE, GL_TRANSFORM_BIT),
    (GL_RESCALE_NORMAL, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE0, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE1, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE2, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE3, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE4, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE5, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE0 + 6, GL_TRANSFORM_BIT),
    (GL_CLIP_PLANE0 + 7, GL_TRANSFORM_BIT),
    (crate::gl::clip_plane::GL_DEPTH_CLAMP, GL_TRANSFORM_BIT),
    (GL_SCISSOR_TEST, GL_SCISSOR_BIT),
    (GL_FOG, GL_FOG_BIT),
    (GL_COLOR_SUM, GL_FOG_BIT),
    (GL_TEXTURE_1D, GL_TEXTURE_BIT),
    (GL_TEXTURE_2D, GL_TEXTURE_BIT),
    (GL_TEXTURE_3D, GL_TEXTURE_BIT),
    (GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BIT),
    (GL_TEXTURE_GEN_S, GL_TEXTURE_BIT),
    (GL_TEXTURE_GEN_T, GL_TEXTURE_BIT),
    (GL_TEXTURE_GEN_R, GL_TEXTURE_BIT),
    (GL_TEXTURE_GEN_Q, GL_TEXTURE_BIT),
    (GL_AUTO_NORMAL, GL_EVAL_BIT),
    (GL_MAP1_COLOR_4, GL_EVAL_BIT),
    (GL_MAP1_INDEX, GL_EVAL_BIT),
    (GL_MAP1_NORMAL, GL_EVAL_BIT),
    (GL_MAP1_TEXTURE_COORD_1, GL_EVAL_BIT),
    (GL_MAP1_TEXTURE_COORD_2, GL_EVAL_BIT),
    (GL_MAP1_TEXTURE_COORD_3, GL_EVAL_BIT),
    (GL_MAP1_TEXTURE_COORD_4, GL_EVAL_BIT),
    (GL_MAP1_VERTEX_3, GL_EVAL_BIT),
    (GL_MAP1_VERTEX_4, GL_EVAL_BIT),
    (GL_MAP2_COLOR_4, GL_EVAL_BIT),
    (GL_MAP2_INDEX, GL_EVAL_BIT),
    (GL_MAP2_NORMAL, GL_EVAL_BIT),
    (GL_MAP2_TEXTURE_COORD_1, GL_EVAL_BIT),
    (GL_MAP2_TEXTURE_COORD_2, GL_EVAL_BIT),
    (GL_MAP2_TEXTURE_COORD_3, GL_EVAL_BIT),
    (GL_MAP2_TEXTURE_COORD_4, GL_EVAL_BIT),
    (GL_MAP2_VERTEX_3, GL_EVAL_BIT),
    (GL_MAP2_VERTEX_4, GL_EVAL_BIT),
    (GL_MULTISAMPLE, GL_MULTISAMPLE_BIT),
    (GL_SAMPLE_ALPHA_TO_COVERAGE, GL_MULTISAMPLE_BIT),
    (GL_SAMPLE_ALPHA_TO_ONE, GL_MULTISAMPLE_BIT),
    (GL_SAMPLE_COVERAGE, GL_MULTISAMPLE_BIT),
];

/// `GL_LIGHTING_BIT` besides its capabilities.
#[derive(Clone, Debug)]
struct LightingGroup {
    /// Every parameter of every light (their enables are capabilities).
    lights: [Light; MAX_LIGHTS],
    model: LightModel,
    /// Front and back.
    materials: [Material; 2],
    color_material_faces: Faces,
    color_material_mode: GLenum,
    /// `GL_SHADE_MODEL` is `GL_FLAT`.
    flat: bool,
}

/// `GL_POLYGON_BIT` besides its capabilities: front face, cull face mode,
/// polygon modes, and the polygon offset factor and units.
type PolygonGroup = (GLenum, GLenum, [GLenum; 2], (f32, f32));

/// `GL_COLOR_BUFFER_BIT`: clear colour, write mask, draw buffer, alpha
/// test and blending.
type ColorGroup = ([f32; 4], [bool; 4], GLenum, AlphaTest, BlendState);

/// What one `glPushAttrib` saved: each group of its mask (`None` for the
/// others).
#[derive(Clone, Debug, Default)]
struct SavedServer {
    /// The capabilities of every group in the mask (all of them with
    /// `GL_ENABLE_BIT`), with their values.
    capabilities: Vec<(GLenum, bool)>,
    /// `GL_CURRENT_BIT`: the current colour, secondary colour, normal,
    /// texture coordinates and edge flag; the raster position with its
    /// validity, colour, secondary colour, distance and texture coordinates.
    current: Option<(CurrentAttribs, RasterPos)>,
    /// `GL_POINT_BIT`: the point size and the point parameters.
    point_size: Option<(f32, crate::gl::point::PointParams)>,
    /// `GL_LINE_BIT`: the line width and the stipple's repeat count and
    /// pattern.
    line: Option<(f32, u32, u16)>,
    /// `GL_POLYGON_BIT`: front face, cull face mode, polygon modes, the
    /// polygon offset factor and units.
    polygon: Option<PolygonGroup>,
    /// `GL_LIGHTING_BIT`.
    lighting: Option<Box<LightingGroup>>,
    /// `GL_DEPTH_BUFFER_BIT`: depth function, write mask, clear value.
    depth: Option<(GLenum, bool, f64)>,
    /// `GL_STENCIL_BUFFER_BIT`: the stencil clear value.
    stencil_clear: Option<i32>,
    /// `GL_STENCIL_BUFFER_BIT`: the test's function, reference, masks and
    /// operations of each face and the active face (`enabled` and
    /// `two_side` are capabilities).
    stencil: Option<StencilState>,
    /// `GL_COLOR_BUFFER_BIT`: the logic op.
    logic_op: Option<GLenum>,
    /// `GL_POLYGON_STIPPLE_BIT`: the pattern.
    polygon_stipple: Option<[u32; 32]>,
    /// `GL_ACCUM_BUFFER_BIT`: the accumulation clear value.
    accum_clear: Option<[f32; 4]>,
    /// `GL_VIEWPORT_BIT`: the viewport and the depth range.
    viewport: Option<Viewport>,
    /// `GL_TRANSFORM_BIT`: the matrix mode and the clip plane equations
    /// (in eye coordinates, as stored).
    transform: Option<(MatrixMode, [Vec4; MAX_CLIP_PLANES])>,
    /// `GL_COLOR_BUFFER_BIT`: clear colour, colour write mask, draw buffer;
    /// the alpha test's function and reference, the blend factors,
    /// equations and colour (their `enabled` flags are capabilities).
    color: Option<ColorGroup>,
    /// `GL_FOG_BIT`: the fog parameters (`enabled` is a capability).
    fog: Option<FogState>,
    /// `GL_HINT_BIT`: every hint.
    hints: Option<Hints>,
    /// `GL_LIST_BIT`: the list base.
    list_base: Option<u32>,
    /// `GL_SCISSOR_BIT`: the scissor box.
    scissor: Option<[i32; 4]>,
    /// `GL_PIXEL_MODE_BIT`: the read buffer, and pixel transfer and zoom.
    read_buffer: Option<GLenum>,
    pixel_mode: Option<PixelMode>,
    /// `GL_MULTISAMPLE_BIT`: the sample coverage value and invert flag.
    sample_coverage: Option<crate::gl::multisample::SampleCoverage>,
    /// `GL_EVAL_BIT`: the two evaluator grids (the map enables are
    /// capabilities; the maps themselves are not saved).
    eval_grids: Option<(super::eval::Grid, super::eval::Grid)>,
    /// `GL_TEXTURE_BIT`: the active unit, and per unit the bindings, the
    /// texture environment and the bound objects' parameters.
    texture: Option<(usize, Box<[UnitTextures; MAX_UNITS]>)>,
    /// `GL_TEXTURE_BIT`: each unit's texture coordinate generation modes
    /// and planes.
    texgen: Option<Box<[super::texgen::TexGen; MAX_UNITS]>>,
    /// `GL_ENABLE_BIT` or `GL_TEXTURE_BIT`: each unit's texture target and
    /// texgen enables (per-unit capabilities, which `capabilities` leaves
    /// out).
    unit_enables: Option<[UnitEnables; MAX_UNITS]>,
}

/// A unit's bindings, environment and its bound objects' parameters.
type UnitTextures = ([u32; 4], TexEnv, [Params; 4]);

/// A unit's target enables and texgen S/T/R/Q enables.
type UnitEnables = ([bool; 4], [bool; 4]);

/// The capabilities that exist once per texture unit.
fn per_unit_capability(cap: GLenum) -> bool {
    matches!(
        cap,
        GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP | GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q
    )
}

/// What one `glPushClientAttrib` saved.
#[derive(Clone, Copy, Debug)]
struct SavedClient {
    /// `GL_CLIENT_PIXEL_STORE_BIT`: the pack and unpack modes.
    pixel_store: Option<PixelStore>,
    /// `GL_CLIENT_VERTEX_ARRAY_BIT`: every array's pointer, layout and
    /// enable.
    arrays: Option<ClientArrays>,
}

/// The two stacks of a context.
#[derive(Default)]
pub struct AttribStacks {
    server: Vec<SavedServer>,
    client: Vec<SavedClient>,
}

impl AttribStacks {
    /// `GL_ATTRIB_STACK_DEPTH`.
    pub fn server_depth(&self) -> usize {
        self.server.len()
    }

    /// `GL_CLIENT_ATTRIB_STACK_DEPTH`.
    pub fn client_depth(&self) -> usize {
        self.client.len()
    }
}

/// `value` when `mask` has `bit`.
fn group<T>(mask: GLbitfield, bit: GLbitfield, value: impl FnOnce() -> T) -> Option<T> {
    (mask & bit != 0).then(value)
}

/// `glPushAttrib`.
pub fn push_attrib(ctx: &mut Context, mask: GLbitfield) -> GlResult {
    if ctx.attrib_stacks.server.len() >= MAX_ATTRIB_STACK_DEPTH {
        return Err(GlError::StackOverflow);
    }
    let mut capabilities = Vec::new();
    for &(cap, bit) in CAPABILITY_GROUPS {
        if mask & (bit | GL_ENABLE_BIT) != 0 && !per_unit_capability(cap) {
            capabilities.push((cap, enable::is_enabled(ctx, cap)?));
        }
    }
    // The materials as a glColor under colour material left them.
    ctx.write_pending_color();
    let s = ctx.state();
    let l = &s.lighting;
    let saved = SavedServer {
        capabilities,
        current: group(mask, GL_CURRENT_BIT, || (ctx.current, ctx.raster)),
        point_size: group(mask, GL_POINT_BIT, || (s.polygon.point_size, s.point)),
        line: group(mask, GL_LINE_BIT, || {
            let st = &s.polygon.line_stipple;
            (s.polygon.line_width, st.factor, st.pattern)
        }),
        polygon: group(mask, GL_POLYGON_BIT, || {
            let o = &s.polygon.offset;
            (
                s.polygon.front_face,
                s.polygon.cull_face,
                s.polygon.mode,
                (o.factor, o.units),
            )
        }),
        lighting: group(mask, GL_LIGHTING_BIT, || {
            Box::new(LightingGroup {
                lights: l.lights.clone(),
                model: l.model.clone(),
                materials: l.material,
                color_material_faces: l.color_material.faces,
                color_material_mode: l.color_material.mode,
                flat: l.flat,
            })
        }),
        depth: group(mask, GL_DEPTH_BUFFER_BIT, || {
            (s.depth.func, s.depth.write_mask, s.depth.clear)
        }),
        stencil_clear: group(mask, GL_STENCIL_BUFFER_BIT, || s.stencil_clear),
        stencil: group(mask, GL_STENCIL_BUFFER_BIT, || s.stencil),
        logic_op: group(mask, GL_COLOR_BUFFER_BIT, || s.logic_op.mode),
        polygon_stipple: group(mask, GL_POLYGON_STIPPLE_BIT, || s.polygon_stipple.rows),
        accum_clear: group(mask, GL_ACCUM_BUFFER_BIT, || s.accum.clear),
        viewport: group(mask, GL_VIEWPORT_BIT, || s.viewport),
        transform: group(mask, GL_TRANSFORM_BIT, || (s.matrices.mode, s.clip_planes.eye)),
        color: group(mask, GL_COLOR_BUFFER_BIT, || {
            (
                s.color.clear.to_array(),
                s.color.write_mask,
                s.color.draw_buffer,
                s.alpha_test,
                s.blend,
            )
        }),
        fog: group(mask, GL_FOG_BIT, || s.fog),
        hints: group(mask, GL_HINT_BIT, || s.hints.clone()),
        list_base: group(mask, GL_LIST_BIT, || ctx.lists().base),
        scissor: group(mask, GL_SCISSOR_BIT, || {
            let b = &s.scissor;
            [b.x, b.y, b.width, b.height]
        }),
        read_buffer: group(mask, GL_PIXEL_MODE_BIT, || s.color.read_buffer),
        pixel_mode: group(mask, GL_PIXEL_MODE_BIT, || s.pixel_mode),
        sample_coverage: group(mask, GL_MULTISAMPLE_BIT, || s.sample_coverage),
        eval_grids: group(mask, GL_EVAL_BIT, || (ctx.eval.grid1, ctx.eval.grid2)),
        texgen: group(mask, GL_TEXTURE_BIT, || Box::new(s.texgen)),
        texture: group(mask, GL_TEXTURE_BIT, || {
            let t = &s.texture;
            let units = std::array::from_fn(|u| {
                let params = Target::ALL.map(|target| t.bound_in(u, target).params);
                (t.units[u].bound, t.units[u].env, params)
            });
            (t.active_unit, Box::new(units))
        }),
        unit_enables: group(mask, GL_ENABLE_BIT | GL_TEXTURE_BIT, || {
            std::array::from_fn(|u| (s.texture.units[u].enabled, s.texgen[u].coords.map(|c| c.enabled)))
        }),
    };
    ctx.attrib_stacks.server.push(saved);
    Ok(())
}

/// `glPopAttrib`.
pub fn pop_attrib(ctx: &mut Context) -> GlResult {
    // Held-back quads end their batch under the state they were given with.
    ctx.end_quad_batch();
    let saved = ctx.attrib_stacks.server.pop().ok_or(GlError::StackUnderflow)?;

    if let Some((current, raster)) = saved.current {
        ctx.current = current;
        ctx.raster = raster;
    }
    // As glEnable and glDisable would (enabling colour material applies the
    // current colour).
    for (cap, on) in saved.capabilities {
        if enable::is_enabled(ctx, cap)? != on {
            enable::set(ctx, cap, on)?;
        }
    }
    if let Some(base) = saved.list_base {
        ctx.lists_mut().base = base;
    }

    let s = ctx.state_mut();
    if let Some((size, params)) = saved.point_size {
        s.polygon.point_size = size;
        s.point = params;
    }
    if let Some((width, factor, pattern)) = saved.line {
        s.polygon.line_width = width;
        s.polygon.line_stipple.factor = factor;
        s.polygon.line_stipple.pattern = pattern;
    }
    if let Some((front_face, cull_face, mode, (factor, units))) = saved.polygon {
        (s.polygon.front_face, s.polygon.cull_face, s.polygon.mode) = (front_face, cull_face, mode);
        (s.polygon.offset.factor, s.polygon.offset.units) = (factor, units);
    }
    if let Some(g) = saved.lighting {
        let l = &mut s.lighting;
        l.lights = g.lights;
        l.model = g.model;
        l.material = g.materials;
        l.color_material.faces = g.color_material_faces;
        l.color_material.mode = g.color_material_mode;
        l.flat = g.flat;
    }
    if let Some((active, units)) = saved.texture {
        // A texture deleted since the push is not brought back.
        let t = &mut s.texture;
        for (u, (bound, env, params)) in units.iter().enumerate() {
            t.active_unit = u;
            for target in Target::ALL {
                let name = bound[target.index()];
                let name = if name == 0 || t.is_texture(name) { name } else { 0 };
                // The name was bound to this target before, so this succeeds.
                let _ = t.bind(target, name);
                if t.bound(target).params != params[target.index()] {
                    t.bound_mut(target).params = params[target.index()];
                }
            }
            t.units[u].env = *env;
        }
        t.active_unit = active;
        s.matrices.texture_unit = active;
    }
    if let Some(enables) = saved.unit_enables {
        for (u, (targets, generated)) in enables.into_iter().enumerate() {
            s.texture.units[u].enabled = targets;
            for (c, on) in s.texgen[u].coords.iter_mut().zip(generated) {
                c.enabled = on;
            }
        }
    }
    if let Some((func, write_mask, clear)) = saved.depth {
        (s.depth.func, s.depth.write_mask, s.depth.clear) = (func, write_mask, clear);
    }
    if let Some(clear) = saved.stencil_clear {
        s.stencil_clear = clear;
    }
    if let Some(stencil) = saved.stencil {
        s.stencil = StencilState {
            enabled: s.stencil.enabled,
            two_side: s.stencil.two_side,
            ..stencil
        };
    }
    if let Some(mode) = saved.logic_op {
        s.logic_op.mode = mode;
    }
    if let Some(rows) = saved.polygon_stipple {
        s.polygon_stipple.rows = rows;
    }
    if let Some(clear) = saved.accum_clear {
        s.accum.clear = clear;
    }
    if let Some(viewport) = saved.viewport {
        s.viewport = viewport;
    }
    if let Some((mode, planes)) = saved.transform {
        s.matrices.mode = mode;
        s.clip_planes.eye = planes;
    }
    if let Some((clear, write_mask, draw_buffer, alpha_test, blend)) = saved.color {
        s.color.clear = clear.into();
        s.color.write_mask = write_mask;
        s.color.draw_buffer = draw_buffer;
        s.alpha_test = AlphaTest {
            enabled: s.alpha_test.enabled,
            ..alpha_test
        };
        s.blend = BlendState {
            enabled: s.blend.enabled,
            ..blend
        };
    }
    if let Some(mut texgen) = saved.texgen {
        // The enables were restored with the other per-unit ones.
        for (g, now) in texgen.iter_mut().zip(&s.texgen) {
            for (c, now) in g.coords.iter_mut().zip(now.coords) {
                c.enabled = now.enabled;
            }
        }
        s.texgen = *texgen;
    }
    if let Some(fog) = saved.fog {
        s.fog = FogState {
            enabled: s.fog.enabled,
            color_sum: s.fog.color_sum,
            ..fog
        };
    }
    if let Some(hints) = saved.hints {
        s.hints = hints;
    }
    if let Some([x, y, width, height]) = saved.scissor {
        let b = &mut s.scissor;
        (b.x, b.y, b.width, b.height) = (x, y, width, height);
    }
    if let Some(read_buffer) = saved.read_buffer {
        s.color.read_buffer = read_buffer;
    }
    if let Some(pixel_mode) = saved.pixel_mode {
        s.pixel_mode = pixel_mode;
    }
    if let Some(coverage) = saved.sample_coverage {
        s.sample_coverage = coverage;
    }
    if let Some((grid1, grid2)) = saved.eval_grids {
        (ctx.eval.grid1, ctx.eval.grid2) = (grid1, grid2);
    }
    Ok(())
}

/// `glPushClientAttrib`.
pub fn push_client_attrib(ctx: &mut Context, mask: GLbitfield) -> GlResult {
    if ctx.attrib_stacks.client.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
        return Err(GlError::StackOverflow);
    }
    let saved = SavedClient {
        pixel_store: group(mask, GL_CLIENT_PIXEL_STORE_BIT, || ctx.state().pixel),
        arrays: group(mask, GL_CLIENT_VERTEX_ARRAY_BIT, || ctx.arrays),
    };
    ctx.attrib_stacks.client.push(saved);
    Ok(())
}

/// `glPopClientAttrib`.
pub fn pop_client_attrib(ctx: &mut Context) -> GlResult {
    ctx.end_quad_batch();
    let saved = ctx.attrib_stacks.client.pop().ok_or(GlError::StackUnderflow)?;
    if let Some(pixel_store) = saved.pixel_store {
        ctx.state_mut().pixel = pixel_store;
    }
    if let Some(arrays) = saved.arrays {
        ctx.arrays = arrays;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::BufferConfig;

    fn context() -> Context {
        let mut ctx = Context::new(BufferConfig {
            alpha: true,
            double_buffered: false,
            depth: true,
            stencil: false,
            accum: true,
        });
        ctx.resize_drawable(8, 8);
        ctx
    }

    #[test]
    fn every_capability_has_a_group() {
        // Every server capability glIsEnabled knows is saved by GL_ENABLE_BIT.
        let client = [
            GL_VERTEX_ARRAY,
            GL_NORMAL_ARRAY,
            GL_COLOR_ARRAY,
            GL_INDEX_ARRAY,
            GL_TEXTURE_COORD_ARRAY,
            GL_EDGE_FLAG_ARRAY,
            crate::abi::glext::GL_SECONDARY_COLOR_ARRAY,
            crate::abi::glext::GL_FOG_COORDINATE_ARRAY,
        ];
        for cap in 0..0x10000 {
            if enable::is_capability(cap) && !client.contains(&cap) {
                assert!(
                    CAPABILITY_GROUPS.iter().any(|(c, _)| *c == cap),
                    "capability {cap:#x} is in no attribute group"
                );
            }
        }
        let mut ctx = context();
        for &(cap, _) in CAPABILITY_GROUPS {
            assert_eq!(enable::set(&mut ctx, cap, true), Ok(()), "{cap:#x}");
            assert_eq!(enable::is_enabled(&ctx, cap), Ok(true), "{cap:#x}");
        }
    }

    #[test]
    fn stacks_overflow_and_underflow() {
        let mut ctx = context();
        assert_eq!(pop_attrib(&mut ctx), Err(GlError::StackUnderflow));
        for _ in 0..MAX_ATTRIB_STACK_DEPTH {
            push_attrib(&mut ctx, GL_ALL_ATTRIB_BITS).unwrap();
        }
        assert_eq!(push_attrib(&mut ctx, 0), Err(GlError::StackOverflow));
        assert_eq!(ctx.attrib_stacks.server_depth(), MAX_ATTRIB_STACK_DEPTH);
        assert_eq!(pop_client_attrib(&mut ctx), Err(GlError::StackUnderflow));
        for _ in 0..MAX_CLIENT_ATTRIB_STACK_DEPTH {
            push_client_attrib(&mut ctx, GL_CLIENT_ALL_ATTRIB_BITS).unwrap();
        }
        assert_eq!(push_client_attrib(&mut ctx, 0), Err(GlError::StackOverflow));
    }

    #[test]
    fn a_group_restores_its_state_only() {
        let mut ctx = context();
        ctx.state_mut().polygon.line_width = 2.0;
        ctx.state_mut().polygon.point_size = 3.0;
        enable::set(&mut ctx, GL_LINE_STIPPLE, true).unwrap();
        push_attrib(&mut ctx, GL_LINE_BIT).unwrap();
        ctx.state_mut().polygon.line_width = 5.0;
        ctx.state_mut().polygon.point_size = 6.0;
        enable::set(&mut ctx, GL_LINE_STIPPLE, false).unwrap();
        pop_attrib(&mut ctx).unwrap();
        assert_eq!(ctx.state().polygon.line_width, 2.0);
        assert_eq!(enable::is_enabled(&ctx, GL_LINE_STIPPLE), Ok(true));
        assert_eq!(ctx.state().polygon.point_size, 6.0);
    }

    #[test]
    fn fog_bit_restores_the_coordinate_source_and_colour_sum() {
        // Both are in the fog group of the spec's state tables (§6.2);
        // GL_COLOR_SUM is a capability of GL_ENABLE_BIT too.
        use crate::abi::glext::{GL_FOG_COORDINATE, GL_FRAGMENT_DEPTH};
        let mut ctx = context();
        ctx.state_mut().fog.coord_source = GL_FOG_COORDINATE;
        enable::set(&mut ctx, GL_COLOR_SUM, true).unwrap();
        push_attrib(&mut ctx, GL_FOG_BIT).unwrap();
        ctx.state_mut().fog.coord_source = GL_FRAGMENT_DEPTH;
        enable::set(&mut ctx, GL_COLOR_SUM, false).unwrap();
        pop_attrib(&mut ctx).unwrap();
        assert_eq!(ctx.state().fog.coord_source, GL_FOG_COORDINATE);
        assert!(ctx.state().fog.color_sum);
        push_attrib(&mut ctx, GL_ENABLE_BIT).unwrap();
        ctx.state_mut().fog.coord_source = GL_FRAGMENT_DEPTH;
        enable::set(&mut ctx, GL_COLOR_SUM, false).unwrap();
        pop_attrib(&mut ctx).unwrap();
        assert_eq!(ctx.state().fog.coord_source, GL_FRAGMENT_DEPTH);
        assert!(ctx.state().fog.color_sum);
    }

    #[test]
    fn lighting_restores_materials_over_colour_material() {
        // Colour material re-enabled by the pop tracks the current colour;
        // with GL_LIGHTING_BIT the saved materials then win.
        for (mask, expect_saved) in [(GL_ENABLE_BIT, false), (GL_ENABLE_BIT | GL_LIGHTING_BIT, true)] {
            let mut ctx = context();
            let saved = Vec4::new(0.5, 0.5, 0.5, 1.0);
            ctx.set_color(saved);
            enable::set(&mut ctx, GL_COLOR_MATERIAL, true).unwrap();
            push_attrib(&mut ctx, mask).unwrap();
            enable::set(&mut ctx, GL_COLOR_MATERIAL, false).unwrap();
            ctx.materials_mut().material[0].diffuse = Vec4::ONE;
            let later = Vec4::new(0.1, 0.2, 0.3, 1.0);
            ctx.set_color(later);
            pop_attrib(&mut ctx).unwrap();
            assert!(ctx.state().lighting.color_material.enabled);
            let diffuse = ctx.state().lighting.material[0].diffuse;
            assert_eq!(diffuse, if expect_saved { saved } else { later }, "mask {mask:#x}");
        }
    }

    #[test]
    fn current_restores_the_colour_without_tracking_it() {
        let mut ctx = context();
        let first = Vec4::new(0.3, 0.3, 0.9, 1.0);
        ctx.set_color(first);
        push_attrib(&mut ctx, GL_CURRENT_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
        enable::set(&mut ctx, GL_COLOR_MATERIAL, true).unwrap();
        ctx.state_mut().depth.func = GL_GREATER;
        let second = Vec4::new(0.1, 0.1, 0.1, 1.0);
        ctx.set_color(second);
        pop_attrib(&mut ctx).unwrap();
        assert_eq!(ctx.current.color, first);
        assert_eq!(ctx.state().depth.func, GL_LESS);
        // Colour material is not in these groups: it stays on, and the
        // material keeps the colour it tracked.
        assert!(ctx.state().lighting.color_material.enabled);
        assert_eq!(ctx.state().lighting.material[0].diffuse, second);
    }

    #[test]
    fn client_groups() {
        let mut ctx = context();
        ctx.state_mut().pixel.unpack.alignment = 1;
        ctx.arrays.vertex.stride = 12;
        push_client_attrib(&mut ctx, GL_CLIENT_PIXEL_STORE_BIT).unwrap();
        ctx.state_mut().pixel.unpack.alignment = 8;
        ctx.arrays.vertex.stride = 16;
        pop_client_attrib(&mut ctx).unwrap();
        assert_eq!(ctx.state().pixel.unpack.alignment, 1);
        assert_eq!(ctx.arrays.vertex.stride, 16);
        push_client_attrib(&mut ctx, GL_CLIENT_VERTEX_ARRAY_BIT).unwrap();
        ctx.arrays.vertex.stride = 20;
        ctx.state_mut().pixel.unpack.alignment = 2;
        pop_client_attrib(&mut ctx).unwrap();
        assert_eq!(ctx.arrays.vertex.stride, 16);
        assert_eq!(ctx.state().pixel.unpack.alignment, 2);
    }
}
