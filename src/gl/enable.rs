//! `glEnable`, `glDisable` and `glIsEnabled` (OpenGL 1.5 §2.13, §6.1.1).

use super::clip_plane::{GL_CLIP_PLANE_LAST, GL_DEPTH_CLAMP};
use super::context::{Context, State};
use super::error::{GlError, GlResult};
use super::stencil::GL_STENCIL_TEST_TWO_SIDE_EXT;
use crate::abi::gl::*;
use crate::abi::glext::{GL_COLOR_SUM, GL_FOG_COORDINATE_ARRAY, GL_SECONDARY_COLOR_ARRAY};
use crate::abi::types::GLenum;

/// Capabilities that exist in GL 1.x but that softgl does not implement yet:
/// enabling one is remembered (and reported once), and drawing ignores it.
const NOT_IMPLEMENTED: &[(GLenum, &str)] = &[];

/// Capabilities kept in the set of other enables: dithering (softgl's
/// 8-bit colour needs none); `GL_POINT_SMOOTH` and `GL_LINE_SMOOTH`, which
/// the rasterizer reads from it; `GL_POLYGON_SMOOTH`, which both Mesa drivers ignore (so does
/// softgl: docs/antialiasing.md); the index logic op (there is no
/// colour-index visual); the multisample capabilities, which
/// without sample buffers (softgl has none) change nothing (§3.2.1); and the
/// evaluator maps and `GL_AUTO_NORMAL`, which the evaluators read from it.
const SILENT: &[GLenum] = &[
    GL_DITHER,
    GL_INDEX_LOGIC_OP,
    GL_POINT_SMOOTH,
    GL_LINE_SMOOTH,
    GL_POLYGON_SMOOTH,
    GL_MULTISAMPLE,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
    GL_AUTO_NORMAL,
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
];

/// Client-side capabilities: for `glIsEnabled`; `glEnable` switches them as
/// `glEnableClientState` does (see [`set`]).
const CLIENT_STATE: &[GLenum] = &[
    GL_VERTEX_ARRAY,
    GL_NORMAL_ARRAY,
    GL_COLOR_ARRAY,
    GL_INDEX_ARRAY,
    GL_TEXTURE_COORD_ARRAY,
    GL_EDGE_FLAG_ARRAY,
    GL_SECONDARY_COLOR_ARRAY,
    GL_FOG_COORDINATE_ARRAY,
];

/// The boolean a server capability lives in, if softgl implements it.
fn flag(s: &mut State, cap: GLenum) -> Option<&mut bool> {
    Some(match cap {
        GL_LIGHTING => &mut s.lighting.enabled,
        GL_LIGHT0..=GL_LIGHT7 => &mut s.lighting.lights[(cap - GL_LIGHT0) as usize].enabled,
        GL_NORMALIZE => &mut s.lighting.normalize,
        GL_RESCALE_NORMAL => &mut s.lighting.rescale_normal,
        GL_COLOR_MATERIAL => &mut s.lighting.color_material.enabled,
        GL_DEPTH_TEST => &mut s.depth.test,
        GL_CULL_FACE => &mut s.polygon.cull_enabled,
        GL_SCISSOR_TEST => &mut s.scissor.enabled,
        GL_LINE_STIPPLE => &mut s.polygon.line_stipple.enabled,
        GL_POLYGON_OFFSET_FILL => &mut s.polygon.offset.fill,
        GL_POLYGON_OFFSET_LINE => &mut s.polygon.offset.line,
        GL_POLYGON_OFFSET_POINT => &mut s.polygon.offset.point,
        GL_CLIP_PLANE0..=GL_CLIP_PLANE_LAST => &mut s.clip_planes.enabled[(cap - GL_CLIP_PLANE0) as usize],
        GL_DEPTH_CLAMP => &mut s.clip_planes.depth_clamp,
        GL_ALPHA_TEST => &mut s.alpha_test.enabled,
        GL_BLEND => &mut s.blend.enabled,
        GL_FOG => &mut s.fog.enabled,
        GL_COLOR_SUM => &mut s.fog.color_sum,
        GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q => {
            &mut s.texgen[s.texture.active_unit].coords[(cap - GL_TEXTURE_GEN_S) as usize].enabled
        }
        GL_STENCIL_TEST => &mut s.stencil.enabled,
        GL_STENCIL_TEST_TWO_SIDE_EXT => &mut s.stencil.two_side,
        GL_COLOR_LOGIC_OP => &mut s.logic_op.enabled,
        GL_POLYGON_STIPPLE => &mut s.polygon_stipple.enabled,
        GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP => {
            let t = super::texture::Target::of(cap)?;
            &mut s.texture.unit_mut().enabled[t.index()]
        }
        _ => return None,
    })
}

/// `glEnable` / `glDisable`.
pub fn set(ctx: &mut Context, cap: GLenum, on: bool) -> GlResult {
    // Setting a capability to what it is changes nothing derived.
    let known = ctx.change_state(|s| match flag(s, cap) {
        Some(f) => {
            let changed = *f != on;
            *f = on;
            (true, changed)
        }
        None => (false, false),
    });
    if known {
        if cap == GL_COLOR_MATERIAL && on {
            // Enabling colour material applies the current colour at once.
            let c = ctx.current.color;
            ctx.set_color(c);
        }
        return Ok(());
    }
    if SILENT.contains(&cap) {
        set_other(ctx, cap, on);
        return Ok(());
    }
    if CLIENT_STATE.contains(&cap) {
        // The spec makes this GL_INVALID_ENUM, but Mesa and the vendor
        // drivers take it as glEnableClientState, and programs rely on it;
        // --check lists it as a mistake.
        if super::diagnostics::enabled() {
            super::diagnostics::client_array_enable(cap, on);
        }
        return ctx.arrays.set_enabled(cap, on);
    }
    let Some(&(_, name)) = NOT_IMPLEMENTED.iter().find(|(c, _)| *c == cap) else {
        return Err(GlError::InvalidEnum);
    };
    if on {
        ctx.report_unimplemented(name);
    }
    set_other(ctx, cap, on);
    Ok(())
}

fn set_other(ctx: &mut Context, cap: GLenum, on: bool) {
    ctx.change_state(|s| {
        let set = &mut s.other_enables;
        let changed = if on { set.insert(cap) } else { set.remove(&cap) };
        ((), changed)
    });
}

/// `glIsEnabled`.
pub fn is_enabled(ctx: &Context, cap: GLenum) -> GlResult<bool> {
    let s = ctx.state();
    Ok(match cap {
        GL_LIGHTING => s.lighting.enabled,
        GL_LIGHT0..=GL_LIGHT7 => s.lighting.lights[(cap - GL_LIGHT0) as usize].enabled,
        GL_NORMALIZE => s.lighting.normalize,
        GL_RESCALE_NORMAL => s.lighting.rescale_normal,
        GL_COLOR_MATERIAL => s.lighting.color_material.enabled,
        GL_DEPTH_TEST => s.depth.test,
        GL_CULL_FACE => s.polygon.cull_enabled,
        GL_SCISSOR_TEST => s.scissor.enabled,
        GL_LINE_STIPPLE => s.polygon.line_stipple.enabled,
        GL_POLYGON_OFFSET_FILL => s.polygon.offset.fill,
        GL_POLYGON_OFFSET_LINE => s.polygon.offset.line,
        GL_POLYGON_OFFSET_POINT => s.polygon.offset.point,
        GL_CLIP_PLANE0..=GL_CLIP_PLANE_LAST => s.clip_planes.enabled[(cap - GL_CLIP_PLANE0) as usize],
        GL_DEPTH_CLAMP => s.clip_planes.depth_clamp,
        GL_ALPHA_TEST => s.alpha_test.enabled,
        GL_BLEND => s.blend.enabled,
        GL_FOG => s.fog.enabled,
        GL_COLOR_SUM => s.fog.color_sum,
        GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q => {
            s.texgen[s.texture.active_unit].coords[(cap - GL_TEXTURE_GEN_S) as usize].enabled
        }
        GL_STENCIL_TEST => s.stencil.enabled,
        GL_STENCIL_TEST_TWO_SIDE_EXT => s.stencil.two_side,
        GL_COLOR_LOGIC_OP => s.logic_op.enabled,
        GL_POLYGON_STIPPLE => s.polygon_stipple.enabled,
        GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP => {
            super::texture::Target::of(cap).is_some_and(|t| s.texture.unit().enabled[t.index()])
        }
        _ if SILENT.contains(&cap) || NOT_IMPLEMENTED.iter().any(|(c, _)| *c == cap) => s.other_enables.contains(&cap),
        _ if CLIENT_STATE.contains(&cap) => {
            let a = super::arrays::ClientArrays::array_of(cap)?;
            ctx.arrays.get(a).enabled
        }
        _ => return Err(GlError::InvalidEnum),
    })
}

/// Whether `cap` is a capability `glIsEnabled` knows (for `glGet`).
pub fn is_capability(cap: GLenum) -> bool {
    matches!(
        cap,
        GL_LIGHTING | GL_LIGHT0
            ..=GL_LIGHT7
                | GL_NORMALIZE
                | GL_RESCALE_NORMAL
                | GL_COLOR_MATERIAL
                | GL_DEPTH_TEST
                | GL_CULL_FACE
                | GL_SCISSOR_TEST
                | GL_LINE_STIPPLE
                | GL_POLYGON_OFFSET_FILL
                | GL_POLYGON_OFFSET_LINE
                | GL_POLYGON_OFFSET_POINT
                | GL_CLIP_PLANE0
                ..=GL_CLIP_PLANE_LAST
                | GL_DEPTH_CLAMP
                | GL_ALPHA_TEST
                | GL_BLEND
                | GL_FOG
                | GL_COLOR_SUM
                | GL_TEXTURE_GEN_S
                ..=GL_TEXTURE_GEN_Q
                | GL_STENCIL_TEST
                | GL_STENCIL_TEST_TWO_SIDE_EXT
                | GL_COLOR_LOGIC_OP
                | GL_POLYGON_STIPPLE
                | GL_TEXTURE_1D
                | GL_TEXTURE_2D
                | GL_TEXTURE_3D
                | GL_TEXTURE_CUBE_MAP
    ) || SILENT.contains(&cap)
        || NOT_IMPLEMENTED.iter().any(|(c, _)| *c == cap)
        || CLIENT_STATE.contains(&cap)
}
