//! The derived setups: what the pipeline stages do, computed from the GL
//! state and the drawable. [`Context`](super::Context) caches the result
//! until a state change drops it; a change of the current matrices alone
//! recomputes only the transform ([`with_new_matrices`]).

use std::sync::Arc;

use super::context::State;
use super::polygon::{rasterized_line_width, rasterized_point_size};
use super::stencil::StencilFace;
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::{DEPTH_MAX, Framebuffer};
use crate::pipeline::clip::ClipVolume;
use crate::pipeline::color_ops::{BlendSetup, ColorOps, ColorParams, FogSetup};
use crate::pipeline::combine::UnitSlots;
use crate::pipeline::fragment::{DepthTest, DrawTargets, FragmentSetup, SharedTexture, pack_unit_color, to_byte};
use crate::pipeline::fragment_stages::StencilSetup;
use crate::pipeline::light::LightSetup;
use crate::pipeline::options::{LightingMode, Quality, RenderOptions};
use crate::pipeline::per_pixel::{PerPixelSetup, PhongShader};
use crate::pipeline::raster::{CullMode, OffsetSetup, PolygonMode, RasterSetup, Rect, ViewportMap};
use crate::pipeline::texgen::TexGenSetup;
use crate::pipeline::texture::TextureStage;
use crate::pipeline::transform::VertexSetup;
use crate::pipeline::varyings::{MAX_UNITS, live_units};

/// Half-size of the clipping guard band, in pixels.
const GUARD_BAND_PIXELS: f32 = (1 << 19) as f32;

/// Setups derived from [`State`]: what the pipeline stages do.
#[derive(Debug)]
pub struct Derived {
    pub vertex: VertexSetup,
    pub raster: RasterSetup,
}

/// The setups for `state` drawing into `fb` with `options`.
pub fn derive(state: &State, fb: &Framebuffer, options: &RenderOptions) -> Derived {
    let s = state;

    let vp = &s.viewport;
    let (w, h) = (vp.width as f32, vp.height as f32);
    let viewport = ViewportMap {
        ox: vp.x as f32 + w / 2.0,
        oy: vp.y as f32 + h / 2.0,
        sx: w / 2.0,
        sy: h / 2.0,
        oz: ((vp.near + vp.far) / 2.0) as f32,
        sz: ((vp.far - vp.near) / 2.0) as f32,
    };
    let full = Rect {
        x0: 0,
        y0: 0,
        x1: fb.width,
        y1: fb.height,
    };
    let clamp_rect = |x: i32, y: i32, w: i32, h: i32| {
        let x0 = x.max(0) as usize;
        let y0 = y.max(0) as usize;
        let x1 = (i64::from(x) + i64::from(w)).clamp(0, i64::from(i32::MAX)) as usize;
        let y1 = (i64::from(y) + i64::from(h)).clamp(0, i64::from(i32::MAX)) as usize;
        Rect {
            x0,
            y0,
            x1: x1.max(x0),
            y1: y1.max(y0),
        }
    };
    let buffer_rect = if s.scissor.enabled {
        full.intersect(&clamp_rect(s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height))
    } else {
        full
    };
    let viewport_rect = buffer_rect.intersect(&clamp_rect(vp.x, vp.y, vp.width, vp.height));
    let guard = |o: f32, half: f32| ((GUARD_BAND_PIXELS - o.abs()) / half.max(0.5)).max(1.0);

    let p = &s.polygon;
    let mode = |m: GLenum| match m {
        GL_POINT => PolygonMode::Point,
        GL_LINE => PolygonMode::Line,
        _ => PolygonMode::Fill,
    };
    let double = fb.config.double_buffered;
    let targets = match s.color.draw_buffer {
        GL_NONE => DrawTargets::None,
        GL_BACK | GL_BACK_LEFT => DrawTargets::Back,
        GL_FRONT_AND_BACK => DrawTargets::FrontAndBack,
        GL_LEFT if double => DrawTargets::FrontAndBack,
        _ => DrawTargets::Front,
    };
    let texture = texture_stages(s, options.quality == Quality::Exact);
    let fragment = FragmentSetup {
        texture,
        depth: (s.depth.test && fb.config.depth).then_some(DepthTest {
            func: s.depth.func,
            write: s.depth.write_mask,
            range: depth_clamp_range(s),
        }),
        color_mask: if targets == DrawTargets::None {
            0
        } else {
            s.color.packed_mask() & fb.writable_color_bits()
        },
        targets,
        ops: ColorOps::new(ColorParams {
            alpha_test: s
                .alpha_test
                .enabled
                .then(|| (s.alpha_test.func, to_byte(s.alpha_test.reference * 255.0))),
            // The logic op replaces blending (§4.1.10).
            blend: (s.blend.enabled && !s.logic_op.enabled).then(|| {
                let b = &s.blend;
                BlendSetup {
                    rgb: (b.src_rgb, b.dst_rgb, b.equation_rgb),
                    alpha: (b.src_alpha, b.dst_alpha, b.equation_alpha),
                    constant: pack_unit_color(b.color),
                }
            }),
            fog: s.fog.enabled.then(|| {
                let f = &s.fog;
                FogSetup::new(f.mode, f.density, f.start, f.end, f.color.truncate().to_array())
            }),
        }),
        stencil: (s.stencil.enabled && fb.config.stencil).then(|| stencil_setup(s.stencil.front())),
        logic_op: s.logic_op.enabled.then_some(s.logic_op.mode),
        stipple: None,
        samples: s.occlusion.as_ref().map(|q| q.counter.clone()),
    };
    let fill_fragment = FragmentSetup {
        stipple: s.polygon_stipple.enabled.then(|| Arc::new(s.polygon_stipple.rows)),
        ..fragment.clone()
    };
    // Back-facing polygons take the back face's stencil state.
    let back_fill_fragment = FragmentSetup {
        stencil: fill_fragment.stencil.as_ref().map(|_| stencil_setup(s.stencil.back())),
        ..fill_fragment.clone()
    };
    let lit = s.lighting.enabled;
    let o = options;
    let phong = (lit && o.shading == LightingMode::Phong).then(|| {
        let cm = &s.lighting.color_material;
        let faces = cm.faces.indices();
        Arc::new(PhongShader {
            light: LightSetup::new(&s.lighting, o),
            material: s.lighting.material,
            color_material: cm
                .enabled
                .then(|| (cm.tracked(), [faces.contains(&0), faces.contains(&1)])),
            double: o.quality == Quality::Exact,
        })
    });
    let per_pixel = (o.quality == Quality::Exact || phong.is_some()).then(|| PerPixelSetup {
        subpixel_bits: if o.quality == Quality::Exact { 32 } else { 8 },
        flat_too: o.quality == Quality::Exact,
        phong,
    });
    let user_planes = s.clip_planes.active();
    let raster = RasterSetup {
        viewport,
        viewport_rect,
        buffer_rect,
        volume: ClipVolume::new(
            guard(viewport.ox, viewport.sx),
            guard(viewport.oy, viewport.sy),
            user_planes,
        )
        .with_depth_clamp(s.clip_planes.depth_clamp),
        guard: (guard(viewport.ox, viewport.sx), guard(viewport.oy, viewport.sy)),
        cull: if !p.cull_enabled {
            CullMode::None
        } else {
            match p.cull_face {
                GL_FRONT => CullMode::Front,
                GL_BACK => CullMode::Back,
                _ => CullMode::Both,
            }
        },
        front_is_ccw: p.front_face == GL_CCW,
        polygon_mode: [mode(p.mode[0]), mode(p.mode[1])],
        flat: s.lighting.flat,
        flat_first: s.lighting.flat_first,
        two_side: lit && s.lighting.model.two_side,
        // Lit, the secondary colour is the separate specular term; unlit,
        // the current secondary colour under GL_COLOR_SUM (§3.9).
        secondary: if lit {
            s.lighting.model.separate_specular
        } else {
            s.fog.color_sum
        },
        point_size: rasterized_point_size(s.point.clamped(p.point_size)),
        point_clamp: s
            .point
            .attenuation_setup(p.point_size)
            .map(|_| [s.point.size_min, s.point.size_max]),
        point_smooth: s
            .other_enables
            .contains(&GL_POINT_SMOOTH)
            .then(|| s.point.clamped(p.point_size).min(super::polygon::MAX_POINT_SIZE)),
        line_width: rasterized_line_width(p.line_width),
        line_smooth: s
            .other_enables
            .contains(&GL_LINE_SMOOTH)
            .then(|| p.line_width.min(super::polygon::MAX_LINE_WIDTH)),
        line_stipple: (p.line_stipple.enabled && p.line_stipple.pattern != 0xffff)
            .then_some((p.line_stipple.pattern, p.line_stipple.factor)),
        offset: (p.offset.fill || p.offset.line || p.offset.point).then_some(OffsetSetup {
            factor: p.offset.factor,
            // Measured on both Mesa drivers: one unit moves a polygon by
            // two steps of the 24-bit depth buffer.
            units: p.offset.units * 2.0,
            fill: p.offset.fill,
            line: p.offset.line,
            point: p.offset.point,
        }),
        fragment,
        fill_fragment,
        back_fill_fragment,
        perspective_color: o.quality != Quality::Fast,
        batch_quads: o.quality != Quality::Fast,
        per_pixel,
        fog: s.fog.enabled,
    };
    let mut vertex = VertexSetup::new(
        s.matrices.modelview.top(),
        s.matrices.projection.top(),
        &s.lighting,
        raster.viewport,
        raster.guard,
        user_planes,
        o,
    );
    vertex.fog = s.fog.enabled;
    vertex.point = s.point.attenuation_setup(p.point_size);
    vertex.fog_from_coord = s.fog.coord_source == crate::abi::glext::GL_FOG_COORDINATE;
    vertex.color_sum = !lit && s.fog.color_sum;
    // Unit 0's coordinates always travel (feedback reports them).
    let textured = textured_units(&raster);
    vertex.tex_mask = textured | 1;
    for u in live_units(textured) {
        vertex.tex_units[u].texgen = TexGenSetup::new(&s.texgen[u]);
    }
    set_texture_matrices(&mut vertex, s, textured);
    Derived { vertex, raster }
}

/// The texture stages of the units that texture (enabled, with a complete
/// texture), in unit order; `None` when none does.
/// With `exact`, they filter in f32 rather than in llvmpipe's 8-bit fixed
/// point.
fn texture_stages(s: &State, exact: bool) -> Option<SharedTexture> {
    let t = &s.texture;
    let stages: Vec<(usize, TextureStage)> = (0..MAX_UNITS)
        .filter_map(|u| {
            let (target, obj) = t.unit_texture(u)?;
            let env = &t.units[u].env;
            let stage = TextureStage::new(target, obj, env.mode, env.color, env.lod_bias)?;
            let stage = if exact { stage.with_float_filtering() } else { stage };
            Some((u, stage.for_unit(u)))
        })
        .collect();
    if stages.is_empty() {
        return None;
    }
    // Each textured unit's slot, for the crossbar's GL_TEXTUREn sources.
    let mut slots = [None; MAX_UNITS];
    for (slot, (u, _)) in stages.iter().enumerate() {
        slots[*u] = Some(slot);
    }
    let stages: Vec<TextureStage> = stages
        .into_iter()
        .map(|(u, stage)| match t.units[u].env.mode {
            GL_COMBINE => stage.with_combine(&t.units[u].env.combine, &UnitSlots { slots: &slots, own: u }),
            _ => stage,
        })
        .collect();
    Some(SharedTexture(stages.into()))
}

/// The texture matrices the vertex stage applies: those of the textured
/// units that are not the identity.
fn set_texture_matrices(vertex: &mut VertexSetup, s: &State, textured: u8) {
    for u in 0..MAX_UNITS {
        let m = *s.matrices.texture[u].top();
        vertex.tex_units[u].matrix = (textured & (1 << u) != 0 && m != glam::Mat4::IDENTITY).then_some(m);
    }
}

/// The units `setup` textures with.
fn textured_units(raster: &RasterSetup) -> u8 {
    raster
        .fragment
        .texture
        .as_ref()
        .map_or(0, |t| t.0.iter().fold(0, |m, st| m | 1 << st.unit()))
}

/// `old` brought up to date when only the current matrices of `state`
/// changed: the rasterization, fragment and lighting set-ups are kept.
pub fn with_new_matrices(old: &Derived, state: &State, options: &RenderOptions) -> Derived {
    let m = &state.matrices;
    let mut vertex = old.vertex.clone();
    vertex.set_matrices(m.modelview.top(), m.projection.top(), &state.lighting, options);
    set_texture_matrices(&mut vertex, state, textured_units(&old.raster));
    Derived {
        vertex,
        raster: old.raster.clone(),
    }
}

/// The stencil test of one face's state.
fn stencil_setup(st: &StencilFace) -> StencilSetup {
    StencilSetup {
        func: st.func,
        reference: st.clamped_reference() as u8,
        value_mask: st.value_mask as u8,
        write_mask: st.write_mask as u8,
        ops: st.ops,
    }
}

/// The window depths fragments are clamped to (depth-buffer units): the
/// whole buffer, or with `GL_DEPTH_CLAMP` the depth range's
/// [min(n, f), max(n, f)] (ARB_depth_clamp).
fn depth_clamp_range(s: &State) -> [u32; 2] {
    if !s.clip_planes.depth_clamp {
        return [0, DEPTH_MAX];
    }
    let (n, f) = (s.viewport.near, s.viewport.far);
    let units = |v: f64| (v.clamp(0.0, 1.0) * f64::from(DEPTH_MAX)).round() as u32;
    [units(n.min(f)), units(n.max(f))]
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::super::context::Context;
    use super::super::enable;
    use super::super::matrix::{MatrixMode, rotation};
    use crate::abi::gl::*;
    use crate::framebuffer::BufferConfig;
    use crate::pipeline::options::RenderOptions;

    fn context() -> Context {
        let mut ctx = Context::with_options(
            BufferConfig {
                depth: true,
                ..BufferConfig::default()
            },
            RenderOptions::default(),
        );
        ctx.resize_drawable(8, 8);
        ctx
    }

    #[test]
    fn commands_that_change_nothing_keep_the_setups() {
        let mut ctx = context();
        enable::set(&mut ctx, GL_LIGHTING, true).unwrap();
        let before = ctx.raster_setup();
        ctx.set_matrix_mode(MatrixMode::Projection);
        ctx.matrices_mut(|m| m.current().push()).unwrap();
        ctx.matrices_mut(|m| m.current().pop()).unwrap();
        ctx.set_matrix_mode(MatrixMode::Modelview);
        enable::set(&mut ctx, GL_LIGHTING, true).unwrap();
        ctx.update(|s| &mut s.depth, |d| d.set_func(GL_LESS)).unwrap();
        ctx.set_color(glam::Vec4::new(0.5, 0.25, 1.0, 1.0));
        ctx.set_normal(glam::Vec3::Y);
        assert!(Arc::ptr_eq(&before, &ctx.raster_setup()), "the setups were rebuilt");
        ctx.update(|s| &mut s.depth, |d| d.set_func(GL_LEQUAL)).unwrap();
        assert!(!Arc::ptr_eq(&before, &ctx.raster_setup()), "a real change must rebuild");
    }

    #[test]
    fn a_matrix_change_recomputes_the_transform_only() {
        let mut ctx = context();
        enable::set(&mut ctx, GL_LIGHTING, true).unwrap();
        let before = ctx.raster_setup();
        let r = rotation(30.0, 0.0, 0.0, 1.0);
        ctx.matrices_mut(|m| m.multiply(&r));
        let after = ctx.raster_setup();
        assert!(!Arc::ptr_eq(&before, &after));
        // The same as deriving everything afresh.
        let fresh = super::derive(ctx.state(), ctx.framebuffer(), ctx.options());
        assert_eq!(after.vertex.mvp, fresh.vertex.mvp);
        assert_eq!(after.vertex.normal_matrix, fresh.vertex.normal_matrix);
        assert_eq!(after.vertex.mvp, r);
        assert_eq!(after.raster.fragment, before.raster.fragment);
        // A pop back to the old matrix after a push and a change.
        ctx.matrices_mut(|m| m.current().push()).unwrap();
        ctx.matrices_mut(|m| m.multiply(&r));
        let rotated_twice = ctx.raster_setup();
        assert_eq!(rotated_twice.vertex.mvp, r * r);
        ctx.matrices_mut(|m| m.current().pop()).unwrap();
        assert_eq!(ctx.raster_setup().vertex.mvp, r);
    }

    /// Each setter through the C entry points: how many times the setups
    /// are derived again when it is followed by a primitive (0 when it sets
    /// what is already there or what no setup reads, 1 for a real change;
    /// a matrix change counts as one, as it recomputes the transform).
    #[test]
    fn setters_rebuild_only_when_they_change_what_the_setups_read() {
        use crate::abi::osmesa::OSMESA_RGBA;
        use crate::ffi::boundary::with_current;
        use crate::ffi::gl::attrib::{glBegin, glEnd};
        use crate::ffi::gl::attribs::{glColor3f, glVertex3f};
        use crate::ffi::gl::lighting::{glLightModelf, glLightf, glMaterialf};
        use crate::ffi::gl::matrix::{glMatrixMode, glPopMatrix, glPushMatrix, glTranslatef};
        use crate::ffi::gl::state::*;
        use crate::ffi::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};

        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, std::ptr::null_mut());
        let mut buffer = vec![0u8; 8 * 8 * 4];
        assert_eq!(
            OSMesaMakeCurrent(ctx, buffer.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
            GL_TRUE
        );
        let draw = || {
            glBegin(GL_POINTS);
            glVertex3f(0.0, 0.0, 0.0);
            glEnd();
        };
        let derivations = || with_current("test", 0, |os| os.gl.derivations());
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        draw();
        let cases: &[(&str, &dyn Fn(), u64)] = &[
            ("glHint", &|| glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST), 0),
            ("glPixelStorei", &|| glPixelStorei(GL_UNPACK_ALIGNMENT, 1), 0),
            ("glClearStencil", &|| glClearStencil(3), 0),
            ("glClearAccum", &|| glClearAccum(0.5, 0.5, 0.5, 0.5), 0),
            ("glReadBuffer", &|| glReadBuffer(GL_FRONT), 0),
            ("glColorMask, unchanged", &|| glColorMask(1, 1, 1, 1), 0),
            ("glColorMask", &|| glColorMask(1, 0, 1, 1), 1),
            ("glPointSize, unchanged", &|| glPointSize(1.0), 0),
            ("glPointSize", &|| glPointSize(3.0), 1),
            ("glLineWidth, unchanged", &|| glLineWidth(1.0), 0),
            ("glLineStipple, unchanged", &|| glLineStipple(1, 0xffff), 0),
            (
                "glPolygonMode, unchanged",
                &|| glPolygonMode(GL_FRONT_AND_BACK, GL_FILL),
                0,
            ),
            ("glPolygonMode", &|| glPolygonMode(GL_FRONT_AND_BACK, GL_LINE), 1),
            ("glPolygonOffset, unchanged", &|| glPolygonOffset(0.0, 0.0), 0),
            ("glDepthFunc, unchanged", &|| glDepthFunc(GL_LESS), 0),
            ("glEnable of an enabled capability", &|| glEnable(GL_DITHER), 0),
            ("glEnable(GL_LIGHTING), enabled", &|| glEnable(GL_LIGHTING), 0),
            ("glLightf, unchanged", &|| glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0), 0),
            ("glLightf", &|| glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0), 1),
            (
                "glLightModelf, unchanged",
                &|| glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0),
                0,
            ),
            ("glMaterialf", &|| glMaterialf(GL_FRONT, GL_SHININESS, 10.0), 0),
            ("glColor3f", &|| glColor3f(0.5, 0.25, 1.0), 0),
            ("glMatrixMode", &|| glMatrixMode(GL_PROJECTION), 0),
            (
                "glPushMatrix and glPopMatrix",
                &|| {
                    glPushMatrix();
                    glPopMatrix();
                },
                0,
            ),
            ("glTranslatef", &|| glTranslatef(1.0, 0.0, 0.0), 1),
        ];
        for (name, set, expected) in cases {
            let before = derivations();
            set();
            draw();
            assert_eq!(derivations() - before, *expected, "{name}");
        }
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(ctx);
    }
}
