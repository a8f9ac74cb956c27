//! State queries: `glGetBooleanv`, `glGetIntegerv`, `glGetFloatv`,
//! `glGetDoublev` (OpenGL 1.5 §6.1), as a table from name to state plus the
//! spec's type conversions.

use glam::Mat4;

use super::attrib_stack::{MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH};
use super::context::Context;
use super::enable;
use super::error::{GlError, GlResult};
use super::lighting::MAX_LIGHTS;
use super::matrix::{MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH, MAX_TEXTURE_STACK_DEPTH, MatrixMode};
use super::polygon::{MAX_LINE_WIDTH, MAX_POINT_SIZE};
use super::raster_pos::GL_CURRENT_RASTER_SECONDARY_COLOR;
use super::stencil::{
    BACK, BACK_EXT, GL_ACTIVE_STENCIL_FACE_EXT, GL_STENCIL_BACK_FAIL, GL_STENCIL_BACK_FUNC,
    GL_STENCIL_BACK_PASS_DEPTH_FAIL, GL_STENCIL_BACK_PASS_DEPTH_PASS, GL_STENCIL_BACK_REF, GL_STENCIL_BACK_VALUE_MASK,
    GL_STENCIL_BACK_WRITEMASK,
};
use crate::abi::gl::*;
use crate::abi::glext::{
    GL_ARRAY_BUFFER_BINDING, GL_BLEND_DST_ALPHA, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA, GL_BLEND_SRC_RGB,
    GL_COLOR_ARRAY_BUFFER_BINDING, GL_CURRENT_SECONDARY_COLOR, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING,
    GL_ELEMENT_ARRAY_BUFFER_BINDING, GL_INDEX_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY_BUFFER_BINDING,
    GL_POINT_DISTANCE_ATTENUATION, GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_SIZE_MAX, GL_POINT_SIZE_MIN,
    GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_BUFFER_BINDING,
};
use crate::abi::glext::{
    GL_CURRENT_FOG_COORDINATE, GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING, GL_FOG_COORDINATE_ARRAY_STRIDE,
    GL_FOG_COORDINATE_ARRAY_TYPE, GL_FOG_COORDINATE_SOURCE, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING,
    GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_STRIDE, GL_SECONDARY_COLOR_ARRAY_TYPE,
};
use crate::abi::glext::{
    GL_FIRST_VERTEX_CONVENTION_EXT, GL_LAST_VERTEX_CONVENTION_EXT, GL_PROVOKING_VERTEX_EXT,
    GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION_EXT,
};
use crate::abi::types::GLenum;
use crate::framebuffer::{ACCUM_BITS, DEPTH_BITS, MAX_DIMENSION};
use crate::pipeline::snap::SUBPIXEL_BITS;

use crate::abi::glext::GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES;
/// `OES_read_format`'s queries (from OpenGL ES 1.0; core in ES 2.0 and GL 4.1).
use crate::abi::glext::GL_IMPLEMENTATION_COLOR_READ_TYPE_OES;

/// How a value converts to the other query types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Bool,
    Int,
    Enum,
    Float,
    /// A colour, depth or normal value: integer queries map [-1, 1] to the
    /// whole integer range.
    Normalized,
}

/// A queried value: up to 16 numbers of one kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Value {
    pub kind: Kind,
    pub len: usize,
    pub v: [f64; 16],
}

impl Value {
    fn of(kind: Kind, vals: &[f64]) -> Value {
        let mut v = [0.0; 16];
        v[..vals.len()].copy_from_slice(vals);
        Value {
            kind,
            len: vals.len(),
            v,
        }
    }
    fn bools(b: &[bool]) -> Value {
        Value::of(
            Kind::Bool,
            &b.iter().map(|&b| f64::from(u8::from(b))).collect::<Vec<_>>(),
        )
    }
    fn int(i: i64) -> Value {
        Value::of(Kind::Int, &[i as f64])
    }
    fn ints(i: &[i64]) -> Value {
        Value::of(Kind::Int, &i.iter().map(|&i| i as f64).collect::<Vec<_>>())
    }
    fn enums(e: &[GLenum]) -> Value {
        Value::of(Kind::Enum, &e.iter().map(|&e| f64::from(e)).collect::<Vec<_>>())
    }
    fn floats(f: &[f32]) -> Value {
        Value::of(Kind::Float, &f.iter().map(|&f| f64::from(f)).collect::<Vec<_>>())
    }
    fn norm(f: &[f32]) -> Value {
        Value::of(Kind::Normalized, &f.iter().map(|&f| f64::from(f)).collect::<Vec<_>>())
    }
    fn matrix(m: &Mat4) -> Value {
        Value::floats(&m.to_cols_array())
    }

    pub fn values(&self) -> &[f64] {
        &self.v[..self.len]
    }

    pub fn as_bools(&self) -> Vec<bool> {
        self.values().iter().map(|&x| x != 0.0).collect()
    }

    /// Integer conversion as Mesa does it: normalized values scale by
    /// 2^31 − 1, other floats round half away from zero.
    pub fn as_ints(&self) -> Vec<i32> {
        self.values()
            .iter()
            .map(|&x| match self.kind {
                Kind::Normalized => (x * 2147483647.0) as i32,
                Kind::Float => {
                    let r = if x >= 0.0 { x + 0.5 } else { x - 0.5 };
                    r.clamp(i32::MIN as f64, i32::MAX as f64) as i32
                }
                _ => x as i64 as i32,
            })
            .collect()
    }

    pub fn as_floats(&self) -> Vec<f32> {
        self.values().iter().map(|&x| x as f32).collect()
    }
}

/// The state named `pname`.
pub fn get(ctx: &Context, pname: GLenum) -> GlResult<Value> {
    let s = ctx.state();
    let fb = ctx.framebuffer();
    let cur = &ctx.current;
    let l = &s.lighting;
    let m = &s.matrices;
    let p = &s.polygon;
    let vp = &s.viewport;
    let b = |x: bool| Value::bools(&[x]);
    // The texture unit state queries read (§6.1.2) and the client one.
    let unit = s.texture.active_unit;
    let tc = &ctx.arrays.texcoord[ctx.arrays.client_unit];
    let mode_enum = match m.mode {
        MatrixMode::Modelview => GL_MODELVIEW,
        MatrixMode::Projection => GL_PROJECTION,
        MatrixMode::Texture => GL_TEXTURE,
    };
    Ok(match pname {
        // Current values.
        GL_CURRENT_COLOR => Value::norm(&cur.color.to_array()),
        GL_CURRENT_SECONDARY_COLOR => Value::norm(&cur.secondary_color.to_array()),
        GL_CURRENT_FOG_COORDINATE => Value::floats(&[cur.fog_coord]),
        GL_CURRENT_NORMAL => Value::norm(&cur.normal.to_array()),
        GL_CURRENT_TEXTURE_COORDS => Value::floats(&cur.texcoord[unit].to_array()),
        GL_CURRENT_INDEX => Value::floats(&[1.0]),
        GL_EDGE_FLAG => b(cur.edge_flag),
        GL_CURRENT_RASTER_POSITION => Value::floats(&ctx.raster.window.to_array()),
        GL_CURRENT_RASTER_POSITION_VALID => b(ctx.raster.valid),
        GL_CURRENT_RASTER_COLOR => Value::norm(&ctx.raster.color.to_array()),
        GL_CURRENT_RASTER_SECONDARY_COLOR => Value::norm(&ctx.raster.secondary.to_array()),
        GL_CURRENT_RASTER_DISTANCE => Value::floats(&[ctx.raster.distance]),
        GL_CURRENT_RASTER_TEXTURE_COORDS => Value::floats(&ctx.raster.texcoord[unit].to_array()),
        GL_CURRENT_RASTER_INDEX => Value::floats(&[1.0]),
        // Transformation.
        GL_MATRIX_MODE => Value::enums(&[mode_enum]),
        GL_MODELVIEW_MATRIX => Value::matrix(m.modelview.top()),
        GL_PROJECTION_MATRIX => Value::matrix(m.projection.top()),
        GL_TEXTURE_MATRIX => Value::matrix(m.stack(MatrixMode::Texture).top()),
        GL_TRANSPOSE_MODELVIEW_MATRIX => Value::matrix(&m.modelview.top().transpose()),
        GL_TRANSPOSE_PROJECTION_MATRIX => Value::matrix(&m.projection.top().transpose()),
        GL_TRANSPOSE_TEXTURE_MATRIX => Value::matrix(&m.stack(MatrixMode::Texture).top().transpose()),
        GL_MODELVIEW_STACK_DEPTH => Value::int(m.modelview.depth() as i64),
        GL_PROJECTION_STACK_DEPTH => Value::int(m.projection.depth() as i64),
        GL_TEXTURE_STACK_DEPTH => Value::int(m.stack(MatrixMode::Texture).depth() as i64),
        GL_MAX_MODELVIEW_STACK_DEPTH => Value::int(MAX_MODELVIEW_STACK_DEPTH as i64),
        GL_MAX_PROJECTION_STACK_DEPTH => Value::int(MAX_PROJECTION_STACK_DEPTH as i64),
        GL_MAX_TEXTURE_STACK_DEPTH => Value::int(MAX_TEXTURE_STACK_DEPTH as i64),
        GL_VIEWPORT => Value::ints(&[vp.x.into(), vp.y.into(), vp.width.into(), vp.height.into()]),
        GL_DEPTH_RANGE => Value::of(Kind::Normalized, &[vp.near, vp.far]),
        GL_MAX_VIEWPORT_DIMS => Value::ints(&[MAX_DIMENSION as i64, MAX_DIMENSION as i64]),
        // Lighting.
        GL_LIGHT_MODEL_AMBIENT => Value::norm(&l.model.ambient.to_array()),
        GL_LIGHT_MODEL_LOCAL_VIEWER => b(l.model.local_viewer),
        GL_LIGHT_MODEL_TWO_SIDE => b(l.model.two_side),
        GL_LIGHT_MODEL_COLOR_CONTROL => Value::enums(&[if l.model.separate_specular {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        }]),
        GL_SHADE_MODEL => Value::enums(&[if l.flat { GL_FLAT } else { GL_SMOOTH }]),
        GL_PROVOKING_VERTEX_EXT => Value::enums(&[if l.flat_first {
            GL_FIRST_VERTEX_CONVENTION_EXT
        } else {
            GL_LAST_VERTEX_CONVENTION_EXT
        }]),
        // Quads keep their last vertex, as in Mesa's llvmpipe and softpipe.
        GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION_EXT => b(false),
        GL_COLOR_MATERIAL_FACE => Value::enums(&[l.color_material.faces.to_gl()]),
        GL_COLOR_MATERIAL_PARAMETER => Value::enums(&[l.color_material.mode]),
        GL_MAX_LIGHTS => Value::int(MAX_LIGHTS as i64),
        // Rasterization.
        GL_POINT_SIZE => Value::floats(&[p.point_size]),
        GL_POINT_SIZE_RANGE | GL_ALIASED_POINT_SIZE_RANGE => Value::floats(&[1.0, MAX_POINT_SIZE]),
        GL_POINT_SIZE_GRANULARITY => Value::floats(&[0.1]),
        GL_POINT_SIZE_MIN => Value::floats(&[s.point.size_min]),
        GL_POINT_SIZE_MAX => Value::floats(&[s.point.size_max]),
        GL_POINT_FADE_THRESHOLD_SIZE => Value::floats(&[s.point.fade_threshold]),
        GL_POINT_DISTANCE_ATTENUATION => Value::floats(&s.point.attenuation),
        GL_LINE_WIDTH => Value::floats(&[p.line_width]),
        GL_LINE_WIDTH_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => Value::floats(&[1.0, MAX_LINE_WIDTH]),
        GL_LINE_WIDTH_GRANULARITY => Value::floats(&[1.0]),
        GL_LINE_STIPPLE_PATTERN => Value::int(p.line_stipple.pattern.into()),
        GL_LINE_STIPPLE_REPEAT => Value::int(p.line_stipple.factor.into()),
        GL_CULL_FACE_MODE => Value::enums(&[p.cull_face]),
        GL_FRONT_FACE => Value::enums(&[p.front_face]),
        GL_POLYGON_MODE => Value::enums(&p.mode),
        GL_POLYGON_OFFSET_FACTOR => Value::floats(&[p.offset.factor]),
        GL_POLYGON_OFFSET_UNITS => Value::floats(&[p.offset.units]),
        GL_SUBPIXEL_BITS => Value::int(SUBPIXEL_BITS.into()),
        // Framebuffer.
        GL_DEPTH_FUNC => Value::enums(&[s.depth.func]),
        GL_DEPTH_WRITEMASK => b(s.depth.write_mask),
        GL_DEPTH_CLEAR_VALUE => Value::of(Kind::Normalized, &[s.depth.clear]),
        GL_COLOR_CLEAR_VALUE => Value::norm(&s.color.clear.to_array()),
        GL_COLOR_WRITEMASK => Value::bools(&s.color.write_mask),
        GL_DRAW_BUFFER => Value::enums(&[s.color.draw_buffer]),
        GL_READ_BUFFER => Value::enums(&[s.color.read_buffer]),
        GL_SCISSOR_BOX => Value::ints(&[
            s.scissor.x.into(),
            s.scissor.y.into(),
            s.scissor.width.into(),
            s.scissor.height.into(),
        ]),
        // Per-fragment operations.
        GL_ALPHA_TEST_FUNC => Value::enums(&[s.alpha_test.func]),
        GL_ALPHA_TEST_REF => Value::norm(&[s.alpha_test.reference]),
        GL_BLEND_SRC | GL_BLEND_SRC_RGB => Value::enums(&[s.blend.src_rgb]),
        GL_BLEND_DST | GL_BLEND_DST_RGB => Value::enums(&[s.blend.dst_rgb]),
        GL_BLEND_SRC_ALPHA => Value::enums(&[s.blend.src_alpha]),
        GL_BLEND_DST_ALPHA => Value::enums(&[s.blend.dst_alpha]),
        GL_BLEND_EQUATION => Value::enums(&[s.blend.equation_rgb]),
        GL_BLEND_COLOR => Value::norm(&s.blend.color.to_array()),
        GL_FOG_MODE => Value::enums(&[s.fog.mode]),
        GL_FOG_DENSITY => Value::floats(&[s.fog.density]),
        GL_FOG_START => Value::floats(&[s.fog.start]),
        GL_FOG_END => Value::floats(&[s.fog.end]),
        GL_FOG_INDEX => Value::floats(&[0.0]),
        GL_FOG_COLOR => Value::norm(&s.fog.color.to_array()),
        GL_FOG_COORDINATE_SOURCE => Value::enums(&[s.fog.coord_source]),
        GL_STENCIL_CLEAR_VALUE => Value::int(s.stencil_clear.into()),
        // The active face's state (EXT_stencil_two_side), then the back
        // face's of ATI_separate_stencil.
        GL_STENCIL_FUNC => Value::enums(&[s.stencil.active().func]),
        GL_STENCIL_BACK_FUNC => Value::enums(&[s.stencil.faces[BACK].func]),
        // Clamped to the buffer's range, which is 0 without a buffer (Mesa).
        GL_STENCIL_REF | GL_STENCIL_BACK_REF => {
            let face = if pname == GL_STENCIL_REF {
                s.stencil.active()
            } else {
                &s.stencil.faces[BACK]
            };
            Value::int(if fb.config.stencil {
                face.clamped_reference().into()
            } else {
                0
            })
        }
        // The masks as given, as signed integers (as Mesa has them).
        GL_STENCIL_VALUE_MASK => Value::int((s.stencil.active().value_mask as i32).into()),
        GL_STENCIL_WRITEMASK => Value::int((s.stencil.active().write_mask as i32).into()),
        GL_STENCIL_BACK_VALUE_MASK => Value::int((s.stencil.faces[BACK].value_mask as i32).into()),
        GL_STENCIL_BACK_WRITEMASK => Value::int((s.stencil.faces[BACK].write_mask as i32).into()),
        GL_STENCIL_FAIL => Value::enums(&[s.stencil.active().ops[0]]),
        GL_STENCIL_PASS_DEPTH_FAIL => Value::enums(&[s.stencil.active().ops[1]]),
        GL_STENCIL_PASS_DEPTH_PASS => Value::enums(&[s.stencil.active().ops[2]]),
        GL_STENCIL_BACK_FAIL => Value::enums(&[s.stencil.faces[BACK].ops[0]]),
        GL_STENCIL_BACK_PASS_DEPTH_FAIL => Value::enums(&[s.stencil.faces[BACK].ops[1]]),
        GL_STENCIL_BACK_PASS_DEPTH_PASS => Value::enums(&[s.stencil.faces[BACK].ops[2]]),
        GL_ACTIVE_STENCIL_FACE_EXT => Value::enums(&[if s.stencil.active_face == BACK_EXT {
            GL_BACK
        } else {
            GL_FRONT
        }]),
        GL_LOGIC_OP_MODE => Value::enums(&[s.logic_op.mode]),
        GL_DOUBLEBUFFER => b(fb.config.double_buffered),
        GL_STEREO => b(false),
        GL_RGBA_MODE => b(true),
        GL_INDEX_MODE => b(false),
        GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS => Value::int(8),
        GL_ALPHA_BITS => Value::int(if fb.config.alpha { 8 } else { 0 }),
        GL_DEPTH_BITS => Value::int(if fb.config.depth { DEPTH_BITS.into() } else { 0 }),
        GL_STENCIL_BITS => Value::int(if fb.config.stencil { 8 } else { 0 }),
        // No multisample buffers (GL 1.3 §3.2.1).
        GL_SAMPLE_BUFFERS | GL_SAMPLES => Value::int(0),
        GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
            Value::int(if fb.config.accum { ACCUM_BITS.into() } else { 0 })
        }
        GL_ACCUM_CLEAR_VALUE => Value::norm(&s.accum.clear),
        GL_INDEX_BITS | GL_AUX_BUFFERS => Value::int(0),
        GL_RENDER_MODE => Value::enums(&[ctx.render_mode.mode.to_gl()]),
        GL_SELECTION_BUFFER_SIZE => Value::int(ctx.render_mode.select.size as i64),
        GL_FEEDBACK_BUFFER_SIZE => Value::int(ctx.render_mode.feedback.size as i64),
        GL_FEEDBACK_BUFFER_TYPE => Value::enums(&[ctx.render_mode.feedback.ty.gl]),
        // Pixel transfer and zoom (§3.6.3, §3.6.5).
        GL_MAP_COLOR => b(s.pixel_mode.map_color),
        GL_MAP_STENCIL => b(s.pixel_mode.map_stencil),
        GL_INDEX_SHIFT => Value::int(s.pixel_mode.index_shift.into()),
        GL_INDEX_OFFSET => Value::int(s.pixel_mode.index_offset.into()),
        GL_RED_SCALE => Value::floats(&[s.pixel_mode.scale[0]]),
        GL_GREEN_SCALE => Value::floats(&[s.pixel_mode.scale[1]]),
        GL_BLUE_SCALE => Value::floats(&[s.pixel_mode.scale[2]]),
        GL_ALPHA_SCALE => Value::floats(&[s.pixel_mode.scale[3]]),
        GL_RED_BIAS => Value::floats(&[s.pixel_mode.bias[0]]),
        GL_GREEN_BIAS => Value::floats(&[s.pixel_mode.bias[1]]),
        GL_BLUE_BIAS => Value::floats(&[s.pixel_mode.bias[2]]),
        GL_ALPHA_BIAS => Value::floats(&[s.pixel_mode.bias[3]]),
        GL_DEPTH_SCALE => Value::floats(&[s.pixel_mode.depth_scale]),
        GL_DEPTH_BIAS => Value::floats(&[s.pixel_mode.depth_bias]),
        GL_ZOOM_X => Value::floats(&[s.pixel_mode.zoom[0]]),
        GL_ZOOM_Y => Value::floats(&[s.pixel_mode.zoom[1]]),
        GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE => {
            Value::int(s.pixel_maps.get((pname - GL_PIXEL_MAP_I_TO_I_SIZE) as usize).len() as i64)
        }
        // Pixel storage.
        GL_PACK_SWAP_BYTES => b(s.pixel.pack.swap_bytes),
        GL_PACK_LSB_FIRST => b(s.pixel.pack.lsb_first),
        GL_PACK_ROW_LENGTH => Value::int(s.pixel.pack.row_length.into()),
        GL_PACK_SKIP_ROWS => Value::int(s.pixel.pack.skip_rows.into()),
        GL_PACK_SKIP_PIXELS => Value::int(s.pixel.pack.skip_pixels.into()),
        GL_PACK_ALIGNMENT => Value::int(s.pixel.pack.alignment.into()),
        GL_PACK_SKIP_IMAGES => Value::int(s.pixel.pack.skip_images.into()),
        GL_PACK_IMAGE_HEIGHT => Value::int(s.pixel.pack.image_height.into()),
        GL_UNPACK_SWAP_BYTES => b(s.pixel.unpack.swap_bytes),
        GL_UNPACK_LSB_FIRST => b(s.pixel.unpack.lsb_first),
        GL_UNPACK_ROW_LENGTH => Value::int(s.pixel.unpack.row_length.into()),
        GL_UNPACK_SKIP_ROWS => Value::int(s.pixel.unpack.skip_rows.into()),
        GL_UNPACK_SKIP_PIXELS => Value::int(s.pixel.unpack.skip_pixels.into()),
        GL_UNPACK_ALIGNMENT => Value::int(s.pixel.unpack.alignment.into()),
        GL_UNPACK_SKIP_IMAGES => Value::int(s.pixel.unpack.skip_images.into()),
        GL_UNPACK_IMAGE_HEIGHT => Value::int(s.pixel.unpack.image_height.into()),
        // Hints.
        GL_PERSPECTIVE_CORRECTION_HINT => Value::enums(&[s.hints.perspective_correction]),
        GL_POINT_SMOOTH_HINT => Value::enums(&[s.hints.point_smooth]),
        GL_LINE_SMOOTH_HINT => Value::enums(&[s.hints.line_smooth]),
        GL_POLYGON_SMOOTH_HINT => Value::enums(&[s.hints.polygon_smooth]),
        GL_FOG_HINT => Value::enums(&[s.hints.fog]),
        GL_TEXTURE_COMPRESSION_HINT => Value::enums(&[s.hints.texture_compression]),
        crate::abi::glext::GL_GENERATE_MIPMAP_HINT => Value::enums(&[s.hints.generate_mipmap]),
        GL_MAX_CLIP_PLANES => Value::int(super::clip_plane::MAX_CLIP_PLANES as i64),
        GL_MAX_TEXTURE_SIZE => Value::int(super::texture::MAX_TEXTURE_SIZE as i64),
        GL_TEXTURE_BINDING_1D => Value::int(s.texture.unit().bound[0].into()),
        GL_TEXTURE_BINDING_2D => Value::int(s.texture.unit().bound[1].into()),
        GL_TEXTURE_BINDING_3D => Value::int(s.texture.unit().bound[2].into()),
        GL_TEXTURE_BINDING_CUBE_MAP => Value::int(s.texture.unit().bound[3].into()),
        // Multitexture (§2.7, §3.8.16) and texture compression (§3.8.3:
        // softgl has no compressed formats).
        GL_ACTIVE_TEXTURE => Value::enums(&[GL_TEXTURE0 + unit as GLenum]),
        GL_CLIENT_ACTIVE_TEXTURE => Value::enums(&[GL_TEXTURE0 + ctx.arrays.client_unit as GLenum]),
        GL_MAX_TEXTURE_UNITS => Value::int(super::texture::MAX_UNITS as i64),
        GL_NUM_COMPRESSED_TEXTURE_FORMATS => Value::int(0),
        GL_COMPRESSED_TEXTURE_FORMATS => Value::ints(&[]),
        GL_SAMPLE_COVERAGE_VALUE => Value::floats(&[s.sample_coverage.value]),
        GL_SAMPLE_COVERAGE_INVERT => b(s.sample_coverage.invert),
        GL_MAX_3D_TEXTURE_SIZE => Value::int(super::texture::targets::MAX_3D_TEXTURE_SIZE as i64),
        GL_MAX_CUBE_MAP_TEXTURE_SIZE => Value::int(super::texture::MAX_TEXTURE_SIZE as i64),
        crate::abi::glext::GL_MAX_TEXTURE_LOD_BIAS => Value::floats(&[super::texture::MAX_LOD_BIAS]),
        // OES_read_format: the colour buffer's own layout, bytes R, G, B, A
        // (what llvmpipe reports for an RGBA or RGB buffer).
        GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES => Value::enums(&[GL_RGBA]),
        GL_IMPLEMENTATION_COLOR_READ_TYPE_OES => Value::enums(&[GL_UNSIGNED_BYTE]),
        // Implementation limits of features softgl does not have yet, with
        // the spec's minimums so programs that size arrays by them work.
        GL_MAX_ATTRIB_STACK_DEPTH => Value::int(MAX_ATTRIB_STACK_DEPTH as i64),
        GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => Value::int(MAX_CLIENT_ATTRIB_STACK_DEPTH as i64),
        GL_MAX_NAME_STACK_DEPTH => Value::int(super::select::MAX_NAME_STACK_DEPTH as i64),
        GL_MAX_LIST_NESTING => Value::int(super::lists::MAX_LIST_NESTING as i64),
        GL_LIST_BASE => Value::int(ctx.lists().base.into()),
        GL_LIST_INDEX => Value::int(ctx.lists().current().0.into()),
        GL_LIST_MODE => Value::enums(&[ctx.lists().current().1]),
        GL_MAX_EVAL_ORDER => Value::int(super::eval::MAX_EVAL_ORDER as i64),
        GL_MAP1_GRID_DOMAIN => Value::floats(&ctx.eval.grid1.domain[..2]),
        GL_MAP1_GRID_SEGMENTS => Value::int(ctx.eval.grid1.segments[0].into()),
        GL_MAP2_GRID_DOMAIN => Value::floats(&ctx.eval.grid2.domain),
        GL_MAP2_GRID_SEGMENTS => Value::ints(&ctx.eval.grid2.segments.map(i64::from)),
        GL_MAX_PIXEL_MAP_TABLE => Value::int(super::pixels::transfer::MAX_PIXEL_MAP_TABLE as i64),
        GL_ATTRIB_STACK_DEPTH => Value::int(ctx.attrib_stacks.server_depth() as i64),
        GL_CLIENT_ATTRIB_STACK_DEPTH => Value::int(ctx.attrib_stacks.client_depth() as i64),
        GL_NAME_STACK_DEPTH => Value::int(ctx.render_mode.select.names.len() as i64),
        // Vertex arrays.
        GL_VERTEX_ARRAY_SIZE => Value::int(ctx.arrays.vertex.size.into()),
        // Buffer objects (OpenGL 1.5 §2.9).
        GL_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.array_buffer.into()),
        GL_ELEMENT_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.element_buffer.into()),
        GL_VERTEX_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.vertex.buffer.into()),
        GL_NORMAL_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.normal.buffer.into()),
        GL_COLOR_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.color.buffer.into()),
        GL_INDEX_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.index.buffer.into()),
        GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => Value::int(tc.buffer.into()),
        GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.edge_flag.buffer.into()),
        GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.secondary_color.buffer.into()),
        GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING => Value::int(ctx.arrays.fog_coord.buffer.into()),
        GL_SECONDARY_COLOR_ARRAY_SIZE => Value::int(ctx.arrays.secondary_color.size.into()),
        GL_SECONDARY_COLOR_ARRAY_TYPE => Value::enums(&[ctx.arrays.secondary_color.ty]),
        GL_SECONDARY_COLOR_ARRAY_STRIDE => Value::int(ctx.arrays.secondary_color.stride.into()),
        GL_FOG_COORDINATE_ARRAY_TYPE => Value::enums(&[ctx.arrays.fog_coord.ty]),
        GL_FOG_COORDINATE_ARRAY_STRIDE => Value::int(ctx.arrays.fog_coord.stride.into()),
        GL_VERTEX_ARRAY_TYPE => Value::enums(&[ctx.arrays.vertex.ty]),
        GL_VERTEX_ARRAY_STRIDE => Value::int(ctx.arrays.vertex.stride.into()),
        GL_NORMAL_ARRAY_TYPE => Value::enums(&[ctx.arrays.normal.ty]),
        GL_NORMAL_ARRAY_STRIDE => Value::int(ctx.arrays.normal.stride.into()),
        GL_COLOR_ARRAY_SIZE => Value::int(ctx.arrays.color.size.into()),
        GL_COLOR_ARRAY_TYPE => Value::enums(&[ctx.arrays.color.ty]),
        GL_COLOR_ARRAY_STRIDE => Value::int(ctx.arrays.color.stride.into()),
        GL_TEXTURE_COORD_ARRAY_SIZE => Value::int(tc.size.into()),
        GL_TEXTURE_COORD_ARRAY_TYPE => Value::enums(&[tc.ty]),
        GL_TEXTURE_COORD_ARRAY_STRIDE => Value::int(tc.stride.into()),
        GL_EDGE_FLAG_ARRAY_STRIDE => Value::int(ctx.arrays.edge_flag.stride.into()),
        GL_INDEX_ARRAY_TYPE => Value::enums(&[ctx.arrays.index.ty]),
        GL_INDEX_ARRAY_STRIDE => Value::int(ctx.arrays.index.stride.into()),
        _ if enable::is_capability(pname) => b(enable::is_enabled(ctx, pname)?),
        _ => return Err(GlError::InvalidEnum),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_mesa() {
        let c = Value::norm(&[1.0, 0.5, 0.0, -1.0]);
        assert_eq!(c.as_ints(), vec![2147483647, 1073741823, 0, -2147483647]);
        let f = Value::floats(&[1.5, -1.5, 2.4]);
        assert_eq!(f.as_ints(), vec![2, -2, 2]);
        assert_eq!(Value::floats(&[0.0, 0.1]).as_bools(), vec![false, true]);
        assert_eq!(Value::enums(&[GL_LESS]).as_floats(), vec![GL_LESS as f32]);
    }
}
