//! Rasterization (OpenGL 1.5 chapter 3): perspective division and the
//! viewport transform, polygon facing, culling and polygon mode, and the
//! point, line and triangle rasterizers.

pub mod line;
pub mod point;
pub mod pool;
pub mod scene;
pub mod smooth;
pub mod triangle;

use glam::Vec4;

use super::assemble::{Mode, Primitive};
use super::clip::ClipVolume;
use super::fragment::{
    DrawTargets, FragmentSetup, Lerp, Span, SpanFn, SpanInterpolation, Targets, pack_unit_color, select_span_fn,
};
use super::per_pixel::{self, ColorSource, FlatColor, PerPixelSetup};
use super::sink::{self, Face, Order, Sink};
use super::transform::VertexSetup;
use super::varyings::{MAX_UNITS, TexCoords};
use super::vertex_batch::VertexBatch;
use super::{EyeAttribs, Vertex};
use crate::framebuffer::{DEPTH_MAX, Framebuffer};
use scene::Scene;
use triangle::{Bounds, PendingTriangle, TriangleSetup};

/// A pixel rectangle, `x0..x1` × `y0..y1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    pub x0: usize,
    pub y0: usize,
    pub x1: usize,
    pub y1: usize,
}

impl ViewportMap {
    /// Perspective division and the viewport transform: window x, y, depth
    /// (in depth-buffer units) and 1/w.
    #[inline]
    pub fn map(&self, clip: Vec4) -> (f32, f32, f32, f32) {
        let inv_w = 1.0 / clip.w;
        // Depth in the depth range's [0, 1] first, rounded to f32 as Mesa
        // does, then scaled: a depth that rounds to the far plane is then
        // exactly DEPTH_MAX and fails GL_LESS against a cleared 1.0 (scaling
        // first leaves it half a unit short, which rounds down).
        let z01 = self.oz + self.sz * (clip.z * inv_w);
        (
            self.ox + self.sx * (clip.x * inv_w),
            self.oy + self.sy * (clip.y * inv_w),
            z01 * DEPTH_MAX as f32,
            inv_w,
        )
    }
}

impl Rect {
    #[inline]
    pub fn contains(&self, x: i64, y: i64) -> bool {
        x >= self.x0 as i64 && x < self.x1 as i64 && y >= self.y0 as i64 && y < self.y1 as i64
    }

    pub fn intersect(&self, o: &Rect) -> Rect {
        // An empty result stays within both (a scissor box beyond the
        // window must not give an origin past the buffer's end).
        let x1 = self.x1.min(o.x1);
        let y1 = self.y1.min(o.y1);
        Rect {
            x0: self.x0.max(o.x0).min(x1),
            y0: self.y0.max(o.y0).min(y1),
            x1,
            y1,
        }
    }
}

/// A vertex in window coordinates, with the colours of the face drawn.
#[derive(Clone, Copy, Debug)]
pub struct WinVertex<'v> {
    pub x: f32,
    pub y: f32,
    /// Window depth in depth-buffer units (0 ..= 2^24 − 1).
    pub z: f32,
    pub inv_w: f32,
    pub color: Vec4,
    pub secondary: Vec4,
    pub eye: EyeAttribs,
    /// The fog coordinate (zero unless fog is on).
    pub fog: f32,
    /// Texture coordinates (s, t, r, q) per unit: the vertex's own (a
    /// reference, so a window vertex stays small to copy).
    pub tex: &'v TexCoords,
}

/// The coordinates of a window vertex made without a vertex (none live).
static NO_TEXCOORDS: TexCoords = TexCoords {
    units: [Vec4::ZERO; MAX_UNITS],
    mask: 0,
};

impl Default for WinVertex<'_> {
    fn default() -> Self {
        WinVertex {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            inv_w: 0.0,
            color: Vec4::ZERO,
            secondary: Vec4::ZERO,
            eye: EyeAttribs::default(),
            fog: 0.0,
            tex: &NO_TEXCOORDS,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonMode {
    Point,
    Line,
    Fill,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullMode {
    None,
    Front,
    Back,
    Both,
}

/// The viewport and depth-range transform (§2.11.1), with depth in
/// depth-buffer units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewportMap {
    pub ox: f32,
    pub oy: f32,
    pub sx: f32,
    pub sy: f32,
    /// Depth: centre and half-size of the depth range, in [0, 1].
    pub oz: f32,
    pub sz: f32,
}

/// Polygon offset (OpenGL 1.5 §3.5.5) for the polygon modes it is enabled
/// for: `factor · max(|∂z/∂x|, |∂z/∂y|) + units` added to the window depth
/// of every vertex of a polygon, the result clamped to the depth range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OffsetSetup {
    pub factor: f32,
    /// `units` times the minimum resolvable depth difference, in
    /// depth-buffer units (Mesa's is 2 units of the 24-bit buffer).
    pub units: f32,
    /// Enabled for polygons drawn filled, as lines, as points.
    pub fill: bool,
    pub line: bool,
    pub point: bool,
}

impl OffsetSetup {
    fn applies(&self, mode: PolygonMode) -> bool {
        match mode {
            PolygonMode::Fill => self.fill,
            PolygonMode::Line => self.line,
            PolygonMode::Point => self.point,
        }
    }

    /// The offset of a planar polygon with these window vertices: its
    /// depth slopes come from its plane (Newell's method, in f64).
    fn offset(&self, win: &[WinVertex]) -> f32 {
        let (mut a, mut b, mut c) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..win.len() {
            let (p, q) = (&win[i], &win[(i + 1) % win.len()]);
            let (px, py, pz) = (f64::from(p.x), f64::from(p.y), f64::from(p.z));
            let (qx, qy, qz) = (f64::from(q.x), f64::from(q.y), f64::from(q.z));
            a += (py - qy) * (pz + qz);
            b += (pz - qz) * (px + qx);
            c += (px - qx) * (py + qy);
        }
        let slope = if c != 0.0 {
            (a / c).abs().max((b / c).abs())
        } else {
            0.0
        };
        let o = f64::from(self.factor) * slope + f64::from(self.units);
        if o.is_finite() { o as f32 } else { 0.0 }
    }

    /// Moves the polygon's vertices by its offset.
    fn apply(&self, win: &mut [WinVertex]) {
        let o = self.offset(win);
        for w in win {
            w.z = (w.z + o).clamp(0.0, DEPTH_MAX as f32);
        }
    }
}

/// The rasterization work for the current state.
#[derive(Clone, Debug)]
pub struct RasterSetup {
    pub viewport: ViewportMap,
    /// Triangles: the viewport within the framebuffer.
    pub viewport_rect: Rect,
    /// Points and lines: the framebuffer.
    pub buffer_rect: Rect,
    pub volume: ClipVolume,
    /// The guard band's half-size in NDC units, x and y (see `clip`).
    pub guard: (f32, f32),
    pub cull: CullMode,
    pub front_is_ccw: bool,
    /// Front, back.
    pub polygon_mode: [PolygonMode; 2],
    pub flat: bool,
    /// The provoking vertex convention is the first vertex.
    pub flat_first: bool,
    pub two_side: bool,
    pub secondary: bool,
    pub point_size: u32,
    /// Points take their vertex's derived size (point attenuation),
    /// clamped to these [min, max] bounds; `None`: all are `point_size`.
    pub point_clamp: Option<[f32; 2]>,
    /// `GL_POINT_SMOOTH`: points are drawn smooth, at this size (clamped,
    /// unrounded) unless attenuation gives each its own.
    pub point_smooth: Option<f32>,
    pub line_width: u32,
    /// `GL_LINE_SMOOTH`: lines are antialiased, with this width.
    pub line_smooth: Option<f32>,
    /// The line stipple (pattern, repeat count) when enabled.
    pub line_stipple: Option<(u16, u32)>,
    /// Polygon offset, when enabled for some polygon mode.
    pub offset: Option<OffsetSetup>,
    pub fragment: FragmentSetup,
    /// The fragment setup of filled polygons: `fragment` with the polygon
    /// stipple (which applies to them alone).
    pub fill_fragment: FragmentSetup,
    /// `fill_fragment` for back-facing polygons (their stencil state).
    pub back_fill_fragment: FragmentSetup,
    /// Smooth colours perspective-correct (off in the `fast` mode).
    pub perspective_color: bool,
    /// Quads are held back in batches so that they split as llvmpipe
    /// splits them (off in the `fast` mode: always a fan from the first).
    pub batch_quads: bool,
    /// Triangles evaluated pixel by pixel (the `exact` mode, per-pixel
    /// shading); `None` normally.
    pub per_pixel: Option<PerPixelSetup>,
    /// Fog is on: triangles set up the fog coordinate's plane.
    pub fog: bool,
}

/// Texture coordinates (s, t, r, q) as a span's constant (s, t, q, r)
/// lerps: a point's, or one fragment's of a smooth line.
pub(crate) fn constant_tex(t: Vec4) -> [Lerp; 4] {
    [t.x, t.y, t.w, t.z].map(|start| Lerp { start, step: 0.0 })
}

/// The colour buffers and depth buffer the fragment setup draws into.
pub(crate) fn targets<'a>(fb: &'a mut Framebuffer, which: DrawTargets) -> Targets<'a> {
    let double = fb.config.double_buffered;
    let Framebuffer {
        width,
        front,
        back,
        depth,
        stencil,
        ..
    } = fb;
    let (color, color2) = match which {
        DrawTargets::Back if double => (back, None),
        DrawTargets::FrontAndBack if double => (front, Some(back.as_mut_slice())),
        _ => (front, None),
    };
    Targets {
        width: *width,
        y0: 0,
        color,
        color2,
        depth,
        stencil,
    }
}

impl RasterSetup {
    pub fn to_window<'v>(&self, v: &'v Vertex, side: usize) -> WinVertex<'v> {
        let (x, y, z, inv_w) = self.viewport.map(v.clip);
        WinVertex {
            x,
            y,
            z,
            inv_w,
            ..Self::window_attributes(v, side)
        }
    }

    /// A window vertex with the attributes of `v` of face `side`, and no
    /// position.
    #[inline(always)]
    fn window_attributes(v: &Vertex, side: usize) -> WinVertex<'_> {
        WinVertex {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            inv_w: 0.0,
            color: v.color[side],
            secondary: v.secondary[side],
            eye: v.eye,
            fog: v.fog,
            tex: &v.texcoord,
        }
    }

    /// How a smooth triangle with these vertices interpolates colour.
    fn smooth_shading(&self, win: &[WinVertex]) -> SpanInterpolation {
        if !self.perspective_color || win.iter().all(|w| w.inv_w == win[0].inv_w) {
            SpanInterpolation::Linear
        } else {
            SpanInterpolation::Perspective
        }
    }

    /// Draws a filled triangle through the per-pixel path, if the state
    /// sends it there; returns whether it did.
    fn per_pixel_triangle(
        &self,
        tri: [&WinVertex; 3],
        side: usize,
        flat_color: Option<FlatColor>,
        f: &FragmentSetup,
        fb: &mut Framebuffer,
        scene: &mut Scene,
    ) -> bool {
        let Some(pp) = &self.per_pixel else { return false };
        if !pp.applies(flat_color.is_some()) {
            return false;
        }
        scene.flush(fb);
        let color_source = match (flat_color, &pp.phong) {
            (Some(c), _) => ColorSource::Flat(c),
            (None, Some(shader)) => ColorSource::Phong(shader, side),
            (None, None) => ColorSource::Smooth,
        };
        let mut t = targets(fb, f.targets);
        per_pixel::draw_triangle(
            pp,
            tri,
            color_source,
            self.secondary,
            self.perspective_color,
            &self.viewport_rect,
            f,
            &mut t,
        );
        true
    }

    /// The flat colour of a primitive whose provoking vertex is `flat`.
    fn flat_color(&self, flat: &Vertex, side: usize) -> u32 {
        self.flat_color_of(flat.color[side], flat.secondary[side])
    }

    /// [`Self::flat_color`] of a provoking vertex of these colours.
    #[inline(always)]
    fn flat_color_of(&self, mut c: Vec4, secondary: Vec4) -> u32 {
        if self.secondary {
            c += secondary.truncate().extend(0.0);
        }
        pack_unit_color(c)
    }

    /// The colours of a flat triangle whose provoking vertex is `flat`:
    /// the sum for untextured fragments, the primary and secondary colours
    /// apart for textured ones. Without a colour sum the primary colour is
    /// the packed one a flat span carries; with one, the spans interpolate
    /// it unrounded (as llvmpipe does), and the per-pixel path takes the same.
    fn flat_colors(&self, flat: &Vertex, side: usize) -> FlatColor {
        let (primary, secondary) = if self.secondary {
            let c = flat.color[side].clamp(Vec4::ZERO, Vec4::ONE) * 255.0;
            (c.to_array(), (flat.secondary[side].truncate() * 255.0).to_array())
        } else {
            (pack_unit_color(flat.color[side]).to_le_bytes().map(f32::from), [0.0; 3])
        };
        FlatColor {
            sum: self.flat_color(flat, side),
            primary,
            secondary,
        }
    }

    /// Rasterizes a primitive through clipping, facing, culling and
    /// polygon mode (`sink::send`): triangles are binned in `scene`; points
    /// and lines are drawn at once, after the scene is flushed.
    pub fn draw(&self, prim: &Primitive<'_>, fb: &mut Framebuffer, scene: &mut Scene) {
        self.draw_with(prim, fb, scene, &mut FillCache::default());
    }

    /// [`Self::draw`] for one of many primitives drawn with this setup:
    /// `cache` keeps what their fills share (made for this setup alone).
    #[inline(always)]
    pub fn draw_with(&self, prim: &Primitive<'_>, fb: &mut Framebuffer, scene: &mut Scene, cache: &mut FillCache) {
        let mut r = Rasterizer {
            fb,
            scene,
            snapped: None,
            counter_clockwise: false,
            cache,
        };
        if let Primitive::Line { v, flat, restart } = prim
            && r.unclipped_line(self, *v, flat, *restart)
        {
            return;
        }
        sink::send(prim, self, &mut r);
    }

    /// The fragment writes of an unclipped line segment in the common state
    /// (width 1, no stipple or smoothing, a plain fragment state), which
    /// `Rasterizer::unclipped_segment` draws; `None` for any other state,
    /// and for the scalar front end's test hook (see [`FillCache::new`]).
    #[inline(always)]
    fn plain_line(&self, cache: &FillCache) -> Option<line::Plot> {
        if self.line_width > 1 || self.line_stipple.is_some() || self.line_smooth.is_some() {
            return None;
        }
        line::Plot::new(&self.fragment).filter(|_| cache.quick_allowed())
    }

    /// What [`Self::column_lines`] draws with: the state of
    /// [`Self::plain_line`], with no user clip plane and no depth clamping
    /// (so that an end inside the view volume needs no clipping); worked
    /// out once per batch (out of line: it is not on a vertex's path).
    #[inline(never)]
    pub fn column_line_state(&self, cache: &FillCache) -> Option<line::Plot> {
        if self.volume.depth_clamp || !self.volume.user.is_empty() {
            return None;
        }
        self.plain_line(cache)
    }

    /// The segments of the line primitive of `mode` whose vertices are
    /// `first..=last` of `batch` (in lane order, processed by `vertex`),
    /// from their ends in the batch's columns, in the order and with the
    /// provoking vertices the assembler gives, drawn as [`Self::draw_with`]
    /// draws each (`plot`: from [`Self::column_line_state`]); false, with
    /// nothing drawn, when a vertex needs clipping (the caller assembles
    /// the primitive then). Out of line: inlined, it changed how the
    /// triangles' path of `run_vertex_batch` was inlined.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub fn column_lines(
        &self,
        batch: &VertexBatch,
        vertex: &VertexSetup,
        (first, last): (usize, usize),
        mode: Mode,
        plot: line::Plot,
        fb: &mut Framebuffer,
        scene: &mut Scene,
        cache: &mut FillCache,
    ) -> bool {
        let lines = matches!(mode, Mode::Lines | Mode::LineStrip | Mode::LineLoop);
        if !lines || !(first..=last).all(|i| batch.line_end_inside(i)) {
            return false;
        }
        let mut r = Rasterizer {
            fb,
            scene,
            snapped: None,
            counter_clockwise: false,
            cache,
        };
        let mut segment = |a: usize, b: usize, provoking: usize, restart: bool| {
            if restart {
                r.restart_stipple();
            }
            let ((ea, sa), (eb, sb)) = (batch.line_end(vertex, a), batch.line_end(vertex, b));
            let flat = self.flat.then(|| {
                let p = if provoking == a { ea } else { eb };
                self.flat_color_of(p.color, p.secondary)
            });
            r.unclipped_segment(self, [ea, eb], [sa, sb], flat, plot);
        };
        // The provoking vertex of a segment (a, b): b, or a under the first
        // vertex convention (as `Assembler::push_with` and `finish` pick).
        let ff = self.flat_first;
        match mode {
            Mode::Lines => {
                // Each segment restarts the stipple.
                for a in (first..last).step_by(2) {
                    segment(a, a + 1, if ff { a } else { a + 1 }, true);
                }
            }
            Mode::LineStrip | Mode::LineLoop => {
                for a in first..last {
                    segment(a, a + 1, if ff { a } else { a + 1 }, false);
                }
                if mode == Mode::LineLoop && last > first {
                    segment(last, first, if ff { last } else { first }, false);
                }
            }
            _ => {}
        }
        true
    }

    /// Whether an unclipped triangle's fill may take the short way
    /// ([`Rasterizer::quick_fill`]): filled both ways, binned before its
    /// set-up (no secondary colour, fog or textures), no polygon offset for
    /// fills, no per-pixel path.
    fn quick_fill(&self) -> bool {
        self.polygon_mode == [PolygonMode::Fill; 2]
            && self.offset.is_none_or(|o| !o.fill)
            && self.per_pixel.is_none()
            && !self.secondary
            && !self.fog
            && self.fill_fragment.texture.is_none()
            && self.back_fill_fragment.texture.is_none()
    }

    /// The size a point at vertex `v` is rasterized at.
    fn point_size_of(&self, v: &Vertex) -> u32 {
        match self.point_clamp {
            Some([min, max]) => crate::gl::polygon::rasterized_point_size(v.point_size.max(min).min(max)),
            None => self.point_size,
        }
    }

    /// The radius of a smooth point at vertex `v` (see [`point::SmoothPoint`]).
    fn smooth_point_radius(&self, v: &Vertex, size: f32) -> f32 {
        match self.point_clamp {
            // Mesa's stage takes half the derived size as it is.
            Some([min, max]) => 0.5 * v.point_size.max(min).min(max),
            None => point::SmoothPoint::radius_of_size(size),
        }
    }

    /// Draws the point of vertex `v` at window position `w`.
    fn point_at(&self, w: &WinVertex, v: &Vertex, clip: &Rect, fb: &mut Framebuffer) {
        if let Some(size) = self.point_smooth {
            self.smooth_point_at(w, self.smooth_point_radius(v, size), clip, fb);
            return;
        }
        let size = self.point_size_of(v);
        let Some((x0, y0, x1, y1)) = point::clipped_square(w.x, w.y, size, clip) else {
            return;
        };
        let f = &self.fragment;
        let (c, mut s) = self.point_span(w);
        (s.x0, s.x1, s.flat) = (x0, x1, pack_unit_color(c));
        // Textured, the secondary colour is added after texturing (§3.9):
        // the span carries both colours, constant, instead of their sum.
        let apart = self.secondary && f.texture.is_some();
        if apart {
            let primary = w.color.clamp(Vec4::ZERO, Vec4::ONE) * 255.0;
            s.color = primary.to_array().map(|start| Lerp { start, step: 0.0 });
            s.secondary = (w.secondary.truncate() * 255.0)
                .to_array()
                .map(|start| Lerp { start, step: 0.0 });
        }
        let shading = if apart {
            SpanInterpolation::Linear
        } else {
            SpanInterpolation::Flat
        };
        let span_fn = select_span_fn(f, shading, apart);
        let mut t = targets(fb, f.targets);
        for y in y0..y1 {
            s.y = y;
            span_fn(&mut t, f, &s);
        }
    }

    /// A point's colour sum and the span its fragments share: its depth,
    /// fog and each textured unit's coordinates, constant over the point.
    fn point_span(&self, w: &WinVertex) -> (Vec4, Span) {
        let mut c = w.color;
        if self.secondary {
            c += w.secondary.truncate().extend(0.0);
        }
        let mut s = Span::default();
        s.z.start = w.z;
        s.q.start = 1.0;
        s.fog.start = w.fog;
        for (slot, stage) in self.fragment.texture.iter().flat_map(|t| t.0.iter()).enumerate() {
            s.tex[slot] = constant_tex(w.tex.units[stage.unit()]);
        }
        (c, s)
    }

    /// A smooth point: each fragment's alpha takes the point's factor (the
    /// colour sum first, as Mesa applies the factor to the shader's result).
    fn smooth_point_at(&self, w: &WinVertex, radius: f32, clip: &Rect, fb: &mut Framebuffer) {
        let Some(p) = point::SmoothPoint::new(w.x, w.y, radius) else {
            return;
        };
        let Some((x0, y0, x1, y1)) = p.bounds(clip) else {
            return;
        };
        let f = &self.fragment;
        let span_fn = select_span_fn(f, SpanInterpolation::Flat, false);
        let mut t = targets(fb, f.targets);
        let (c, mut s) = self.point_span(w);
        for y in y0..y1 {
            s.y = y;
            for x in x0..x1 {
                let Some(factor) = p.alpha_factor(x, y) else { continue };
                s.x0 = x;
                s.x1 = x + 1;
                s.flat = pack_unit_color(c.truncate().extend(c.w * factor));
                span_fn(&mut t, f, &s);
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn line(
        &self,
        a: &WinVertex,
        b: &WinVertex,
        flat: Option<u32>,
        clip: &Rect,
        fb: &mut Framebuffer,
        stipple_counter: &mut u32,
    ) {
        let f = &self.fragment;
        let shading = if flat.is_some() {
            SpanInterpolation::Flat
        } else {
            SpanInterpolation::Linear
        };
        let mut t = targets(fb, f.targets);
        let stipple = self.line_stipple.map(|(pattern, factor)| line::Stipple {
            pattern,
            factor,
            counter: stipple_counter,
        });
        if let Some(width) = self.line_smooth {
            // Coverage goes into each fragment's own colour.
            let span_fn = select_span_fn(f, SpanInterpolation::Flat, false);
            smooth::draw(a, b, width, flat, self.secondary, clip, f, span_fn, &mut t, stipple);
            return;
        }
        line::draw(
            a,
            b,
            self.line_width,
            flat,
            self.secondary,
            clip,
            f,
            || select_span_fn(f, shading, self.secondary),
            &mut t,
            stipple,
        );
    }

    /// Facing and culling (§3.5.1): whether a polygon whose window-space
    /// winding is `counter_clockwise` is front-facing, or `None` when it is
    /// culled.
    pub(crate) fn facing(&self, counter_clockwise: bool) -> Option<bool> {
        let front = counter_clockwise == self.front_is_ccw;
        let culled = match self.cull {
            CullMode::None => false,
            CullMode::Front => front,
            CullMode::Back => !front,
            CullMode::Both => true,
        };
        (!culled).then_some(front)
    }
}

/// What the fills of primitives drawn with one [`RasterSetup`] share,
/// worked out for the first: whether they take the short way, and the
/// fragment state's index in the scene for each face (a triangle compared
/// its whole fragment state with the last binned one).
#[derive(Clone, Copy, Debug, Default)]
pub struct FillCache {
    quick: Option<bool>,
    /// Front and back fills: the scene's fragment serial and the index.
    fragments: [Option<(u64, u32)>; 2],
    /// Front and back fills: the span function chosen for each shading (by
    /// [`SpanInterpolation`]'s order), a function of the fill's fragment
    /// state and the shading alone (no secondary colour on the short way),
    /// so kept whatever the scene's index of that state.
    spans: [[Option<SpanFn>; 3]; 2],
    /// What facing gives a winding (by `counter_clockwise`), worked out
    /// for the first fill.
    faces: Option<[Option<bool>; 2]>,
}

impl FillCache {
    /// A cache whose fills take the short way when the state allows
    /// (`quick`), or always the general path (a test hook: both give the
    /// same bytes).
    pub fn new(quick: bool) -> FillCache {
        FillCache {
            quick: (!quick).then_some(false),
            ..FillCache::default()
        }
    }

    /// Whether fills may take the short way ([`Self::new`]).
    pub fn quick_allowed(&self) -> bool {
        self.quick != Some(false)
    }

    /// Whether the fills of `setup` (the setup this cache belongs to) take
    /// the short way, worked out for the first.
    #[inline(always)]
    pub fn quick(&mut self, setup: &RasterSetup) -> bool {
        *self.quick.get_or_insert_with(|| setup.quick_fill())
    }

    /// [`RasterSetup::facing`] of the setup this cache belongs to.
    #[inline(always)]
    fn facing(&mut self, setup: &RasterSetup, counter_clockwise: bool) -> Option<bool> {
        let faces = self
            .faces
            .get_or_insert_with(|| [setup.facing(false), setup.facing(true)]);
        faces[usize::from(counter_clockwise)]
    }

    /// [`Scene::span_fn`] for the short way's fill of face `back` (fragment
    /// state `f`, of index `fragment`), without a secondary colour.
    #[inline(always)]
    fn span_fn(
        &mut self,
        scene: &mut Scene,
        back: bool,
        fragment: u32,
        f: &FragmentSetup,
        shading: SpanInterpolation,
    ) -> SpanFn {
        match self.spans[usize::from(back)][shading as usize] {
            Some(span_fn) => span_fn,
            None => self.choose_span_fn(scene, back, fragment, f, shading),
        }
    }

    /// [`Self::span_fn`] the first time (`get_or_insert_with` was called
    /// out of line for every triangle, its closure stored for it).
    #[cold]
    #[inline(never)]
    fn choose_span_fn(
        &mut self,
        scene: &mut Scene,
        back: bool,
        fragment: u32,
        f: &FragmentSetup,
        shading: SpanInterpolation,
    ) -> SpanFn {
        let span_fn = scene.span_fn(fragment, f, shading, false);
        self.spans[usize::from(back)][shading as usize] = Some(span_fn);
        span_fn
    }

    /// [`Scene::fragment_index`] of `f`, the fill fragment state of face
    /// `back` of the setup this cache belongs to.
    #[inline(always)]
    fn fragment_index(&mut self, scene: &mut Scene, back: bool, f: &FragmentSetup) -> u32 {
        let slot = &mut self.fragments[usize::from(back)];
        if let Some((serial, i)) = *slot
            && scene.is_last_fragment(serial, i)
        {
            return i;
        }
        let i = scene.fragment_index(f);
        *slot = Some((scene.fragment_serial(), i));
        i
    }
}

/// The rasterizer as the sink of clipped primitives.
pub struct Rasterizer<'a> {
    pub fb: &'a mut Framebuffer,
    pub scene: &'a mut Scene,
    /// Shared by the primitives drawn with this setup.
    cache: &'a mut FillCache,
    /// The snapped positions an unclipped filled triangle's facing came
    /// from, for its setup.
    snapped: Option<[(i64, i64); 3]>,
    /// The winding of the polygon the last facing came from, which picks
    /// its fill's fragment setup.
    counter_clockwise: bool,
}

impl Rasterizer<'_> {
    /// A segment of a line primitive (`restart`: of `GL_LINES`) whose ends
    /// need no clipping (inside the view volume, no user clip plane or
    /// depth clamping, each `window.inside`) in the common state (width 1,
    /// no stipple or smoothing, a plain fragment state, [`line::Plot`]),
    /// walked from the positions the transform stage mapped and snapped,
    /// without making window vertices, as `sink::send` and [`Sink::line`]
    /// would draw it (clipped by the framebuffer, the front colours, the
    /// flat colour of `flat`); false, with nothing done, when it must take
    /// that way. Not for the scalar front end's test hook (see
    /// [`FillCache::new`]).
    #[inline(always)]
    fn unclipped_line(&mut self, setup: &RasterSetup, [a, b]: [&Vertex; 2], flat: &Vertex, restart: bool) -> bool {
        if !(a.window.inside && b.window.inside && sink::line_inside(a, b, setup)) {
            return false;
        }
        let Some(plot) = setup.plain_line(self.cache) else {
            return false;
        };
        if restart {
            self.restart_stipple();
        }
        let end = |v: &Vertex| {
            let p = &v.window;
            debug_assert_eq!(setup.viewport.map(v.clip), (p.x, p.y, p.z, p.inv_w));
            line::End {
                x: p.x,
                y: p.y,
                z: p.z,
                inv_w: p.inv_w,
                color: v.color[0],
                secondary: v.secondary[0],
            }
        };
        let flat = setup.flat.then(|| setup.flat_color(flat, 0));
        self.unclipped_segment(setup, [end(a), end(b)], [a.window.snap, b.window.snap], flat, plot);
        true
    }

    /// The segment between the unclipped ends `a` and `b` (snapped to
    /// `snap`) of [`Self::unclipped_line`], of flat colour `flat` when
    /// flat shaded, in the state `plot` ([`RasterSetup::plain_line`]):
    /// binned when of one colour inside the clip, else drawn at once.
    #[inline(always)]
    fn unclipped_segment(
        &mut self,
        setup: &RasterSetup,
        [a, b]: [line::End; 2],
        snap: [[i32; 2]; 2],
        flat: Option<u32>,
        plot: line::Plot,
    ) {
        // A line of one colour inside the clip is binned: the bands walk it
        // in order with their triangles, and nothing is flushed.
        let clip = &setup.buffer_rect;
        let which = setup.fragment.targets;
        if let Some(band_line) = line::band_line(&a, &b, snap, flat, setup.secondary, clip, plot, which) {
            self.scene.push_line(self.fb, band_line);
            return;
        }
        // As `line`: flushed only when there is something to shade first.
        if !self.scene.is_empty() {
            self.scene.flush(self.fb);
        }
        let mut t = targets(self.fb, which);
        line::unclipped(&a, &b, snap, flat, setup.secondary, &setup.buffer_rect, plot, &mut t);
    }

    /// [`Sink::unclipped_triangle`] when the state allows it: the triangle
    /// is binned to be set up where it is shaded, with what
    /// `Polygon::send` and [`Sink::fill`] would work out for it (facing
    /// from the snapped area, culling, the face's colours, the flat colour,
    /// the shading, the fragment state and span function), without making
    /// its window vertices. The bounds come right after the facing (a
    /// culled triangle needs none), while the snapped positions are at
    /// hand, before the state look-ups: a triangle between pixel centres
    /// draws nothing whatever its state (the fragment state the general
    /// path would then enter in the scene is never read).
    /// False (before binning anything) for a triangle too wide to bin
    /// pending, which then takes the general path.
    #[inline(always)]
    fn quick_fill(&mut self, setup: &RasterSetup, corners: &impl Corners) -> bool {
        let snap = corners.snap();
        let wide = |[x, y]: [i32; 2]| (i64::from(x), i64::from(y));
        let p = [wide(snap[0]), wide(snap[1]), wide(snap[2])];
        let area = triangle::snapped_area(&p);
        if area == 0 {
            return true;
        }
        let Some(front) = self.cache.facing(setup, area > 0) else {
            return true;
        };
        let Some(bounds) = Bounds::of_snapped(&snap, area, &setup.viewport_rect) else {
            return true;
        };
        if !PendingTriangle::fits(&bounds) {
            return false;
        }
        let QuickFace {
            side,
            f,
            flat_color,
            z,
            inv_w,
            shading,
        } = setup.quick_face(corners, front);
        let fragment = self.cache.fragment_index(self.scene, !front, f);
        let span_fn = self.cache.span_fn(self.scene, !front, fragment, f, shading);
        let flat = flat_color.unwrap_or(0);
        // Made here, not in the closure: the closure was called out of line,
        // its dozen captured references stored for it and read back.
        let color = corners.colors(side);
        let tri = PendingTriangle::of_parts(snap, z, inv_w, color, bounds, shading, flat, span_fn, fragment);
        self.scene.push_pending(self.fb, move || tri);
        true
    }
}

/// What the short way of an unclipped fill ([`Rasterizer::quick_fill`])
/// reads of a triangle's three corners: their vertices, or the columns of
/// the vertex batch that processed them (which then need not be written
/// out as vertices).
pub trait Corners {
    /// The snapped window positions (`WindowPos::snap`).
    fn snap(&self) -> [[i32; 2]; 3];
    /// The window depths and 1/w.
    fn depth(&self) -> ([f32; 3], [f32; 3]);
    /// The primary colours of face `side` (0: front, 1: back).
    fn colors(&self, side: usize) -> [[f32; 4]; 3];
    /// The provoking vertex's primary colour of face `side`.
    fn flat_color(&self, side: usize) -> Vec4;
}

/// A triangle's vertices and its provoking vertex.
struct VertexCorners<'v> {
    v: [&'v Vertex; 3],
    flat: &'v Vertex,
}

impl Corners for VertexCorners<'_> {
    #[inline(always)]
    fn snap(&self) -> [[i32; 2]; 3] {
        self.v.map(|v| v.window.snap)
    }

    #[inline(always)]
    fn depth(&self) -> ([f32; 3], [f32; 3]) {
        (self.v.map(|v| v.window.z), self.v.map(|v| v.window.inv_w))
    }

    #[inline(always)]
    fn colors(&self, side: usize) -> [[f32; 4]; 3] {
        self.v.map(|v| v.color[side].to_array())
    }

    #[inline(always)]
    fn flat_color(&self, side: usize) -> Vec4 {
        self.flat.color[side]
    }
}

impl RasterSetup {
    /// An unclipped triangle (all three corners inside, no user clip
    /// plane) drawn the short way when the state allows, as
    /// [`Self::draw_with`] draws a `Primitive::Triangle` of vertices with
    /// those values; false, with nothing drawn, when it must take the
    /// general path.
    #[inline(always)]
    pub fn quick_triangle(
        &self,
        corners: &impl Corners,
        fb: &mut Framebuffer,
        scene: &mut Scene,
        cache: &mut FillCache,
    ) -> bool {
        let mut r = Rasterizer {
            fb,
            scene,
            snapped: None,
            counter_clockwise: false,
            cache,
        };
        r.cache.quick(self) && r.quick_fill(self, corners)
    }
}

/// See [`RasterSetup::quick_face`].
struct QuickFace<'s> {
    side: usize,
    f: &'s FragmentSetup,
    flat_color: Option<u32>,
    z: [f32; 3],
    inv_w: [f32; 3],
    shading: SpanInterpolation,
}

/// What drawing a run of triangles the short way
/// ([`RasterSetup::quick_run`]) keeps from one to the next: the facing of
/// either winding, and the fragment state's index of each face, looked up
/// for its first triangle. The index names that state in the scene's list
/// for the whole run (the list only grows until the scene is handed to be
/// shaded, which ends the run), though the other face's state may have
/// been entered after it: [`FillCache::fragment_index`] would then enter
/// the state again, equal, under a new index.
struct FillRun {
    faces: [Option<bool>; 2],
    /// Front and back fills: the index looked up ([`NO_INDEX`]: none
    /// yet).
    fragments: [u32; 2],
    /// Pending triangles the scene takes before it is full, from the
    /// first binned (0: not yet known).
    room: usize,
}

impl FillRun {
    /// [`FillCache::fragment_index`] of face `back`'s fill state `f`.
    #[inline(always)]
    fn fragment_index(&mut self, cache: &mut FillCache, scene: &mut Scene, back: bool, f: &FragmentSetup) -> u32 {
        match self.fragments[usize::from(back)] {
            NO_INDEX => self.look_up(cache, scene, back, f),
            i => i,
        }
    }

    /// [`Self::fragment_index`] for a face's first triangle of the run.
    #[cold]
    #[inline(never)]
    fn look_up(&mut self, cache: &mut FillCache, scene: &mut Scene, back: bool, f: &FragmentSetup) -> u32 {
        let i = cache.fragment_index(scene, back, f);
        self.fragments[usize::from(back)] = i;
        i
    }
}

/// [`FillRun`]'s mark of an index not looked up (a scene never holds this
/// many fragment states).
const NO_INDEX: u32 = u32::MAX;

/// What [`Rasterizer::quick_fill`] did with a triangle.
enum QuickFill {
    /// Binned (true), or nothing to draw (false).
    Drawn(bool),
    /// Too wide to bin pending: the general path must take it.
    Refused,
}

impl RasterSetup {
    /// [`Self::quick_triangle`] of `n` triangles in a row, the j-th's
    /// corners `corners(j)`: the same triangles binned with the same
    /// records, the state's tests and look-ups made once a run (the
    /// scene's fill test too, from its room). Stops at the first the short
    /// way refuses, or after the one that filled the scene (handed to be
    /// shaded, which starts a new list of fragment states: the next run
    /// looks them up again). Returns how many it drew.
    #[inline(always)]
    pub fn quick_run<C: Corners>(
        &self,
        n: usize,
        corners: impl Fn(usize) -> C,
        fb: &mut Framebuffer,
        scene: &mut Scene,
        cache: &mut FillCache,
    ) -> usize {
        if n == 0 || !cache.quick(self) {
            return 0;
        }
        if n == 1 {
            // A run of one (a program drawing a triangle a `glBegin`) pays
            // for no run's set-up.
            let mut r = Rasterizer {
                fb,
                scene,
                snapped: None,
                counter_clockwise: false,
                cache,
            };
            return usize::from(r.quick_fill(self, &corners(0)));
        }
        let mut run = FillRun {
            faces: [self.facing(false), self.facing(true)],
            fragments: [NO_INDEX; 2],
            room: 0,
        };
        let clip = self.viewport_rect;
        for j in 0..n {
            match self.quick_fill_in_run(&corners(j), &clip, fb, scene, cache, &mut run) {
                QuickFill::Refused => return j,
                QuickFill::Drawn(false) => {}
                QuickFill::Drawn(true) => {
                    run.room -= 1;
                    if run.room == 0 {
                        scene.submit_full(fb);
                        return j + 1;
                    }
                }
            }
        }
        n
    }

    /// What a triangle binned the short way shades its face `front`
    /// with ([`Rasterizer::quick_fill`], [`Self::quick_run`]): the face's
    /// colour side and fill state, the flat colour (no secondary colour
    /// there: the provoking vertex's primary colour, packed), the depths
    /// and 1/w, and the interpolation.
    #[inline(always)]
    fn quick_face(&self, corners: &impl Corners, front: bool) -> QuickFace<'_> {
        let side = usize::from(self.two_side && !front);
        let f = if front {
            &self.fill_fragment
        } else {
            &self.back_fill_fragment
        };
        let flat_color = self.flat.then(|| pack_unit_color(corners.flat_color(side)));
        let (z, inv_w) = corners.depth();
        let shading = match flat_color {
            Some(_) => SpanInterpolation::Flat,
            None if !self.perspective_color || inv_w.iter().all(|&w| w == inv_w[0]) => SpanInterpolation::Linear,
            None => SpanInterpolation::Perspective,
        };
        QuickFace {
            side,
            f,
            flat_color,
            z,
            inv_w,
            shading,
        }
    }

    /// [`Rasterizer::quick_fill`] of a triangle of a run: the same steps
    /// and record, the facing and the fragment state's index from `run`,
    /// the bounds within `clip` (the viewport rect); the record is binned
    /// but the scene not tested for being full ([`Self::quick_run`] counts
    /// its room, found here for the run's first, in `fb`).
    #[inline(always)]
    fn quick_fill_in_run(
        &self,
        corners: &impl Corners,
        clip: &Rect,
        fb: &Framebuffer,
        scene: &mut Scene,
        cache: &mut FillCache,
        run: &mut FillRun,
    ) -> QuickFill {
        let snap = corners.snap();
        let wide = |[x, y]: [i32; 2]| (i64::from(x), i64::from(y));
        let p = [wide(snap[0]), wide(snap[1]), wide(snap[2])];
        let area = triangle::snapped_area(&p);
        if area == 0 {
            return QuickFill::Drawn(false);
        }
        let Some(front) = run.faces[usize::from(area > 0)] else {
            return QuickFill::Drawn(false);
        };
        let Some(bounds) = Bounds::of_snapped(&snap, area, clip) else {
            return QuickFill::Drawn(false);
        };
        if !PendingTriangle::fits(&bounds) {
            return QuickFill::Refused;
        }
        let QuickFace {
            side,
            f,
            flat_color,
            z,
            inv_w,
            shading,
        } = self.quick_face(corners, front);
        let fragment = run.fragment_index(cache, scene, !front, f);
        let span_fn = cache.span_fn(scene, !front, fragment, f, shading);
        let color = corners.colors(side);
        let flat = flat_color.unwrap_or(0);
        if run.room == 0 {
            run.room = scene.pending_room(fb);
        }
        scene.bin_pending(PendingTriangle::of_parts(
            snap, z, inv_w, color, bounds, shading, flat, span_fn, fragment,
        ));
        QuickFill::Drawn(true)
    }
}

impl Sink for Rasterizer<'_> {
    type Win<'v> = WinVertex<'v>;
    const ORDER: Order = Order::Setup;

    #[inline(always)]
    fn unclipped_triangle(&mut self, setup: &RasterSetup, v: [&Vertex; 3], flat: &Vertex) -> bool {
        self.cache.quick(setup) && self.quick_fill(setup, &VertexCorners { v, flat })
    }

    #[inline(always)]
    fn window<'v>(&self, setup: &RasterSetup, v: &'v Vertex) -> WinVertex<'v> {
        setup.to_window(v, 0)
    }

    /// The position the transform stage mapped the vertex to, with the
    /// same arithmetic as [`RasterSetup::to_window`].
    #[inline(always)]
    fn window_unclipped<'v>(&self, setup: &RasterSetup, v: &'v Vertex) -> WinVertex<'v> {
        let p = &v.window;
        debug_assert!(p.inside);
        debug_assert_eq!(setup.viewport.map(v.clip), (p.x, p.y, p.z, p.inv_w));
        WinVertex {
            x: p.x,
            y: p.y,
            z: p.z,
            inv_w: p.inv_w,
            ..RasterSetup::window_attributes(v, 0)
        }
    }

    #[inline(always)]
    fn xy(w: &WinVertex) -> (f32, f32) {
        (w.x, w.y)
    }

    /// An unclipped filled triangle faces as its snapped positions do (as
    /// llvmpipe sets it up: the transform stage snapped them); others by
    /// their window area. Zero-area polygons draw nothing.
    #[inline(always)]
    fn area(&mut self, win: &[WinVertex], verts: &[&Vertex], unclipped_fill: bool) -> Option<f64> {
        self.snapped = unclipped_fill.then(|| {
            std::array::from_fn(|i| {
                let [x, y] = verts[i].window.snap;
                debug_assert_eq!((i64::from(x), i64::from(y)), triangle::snap_position(&win[i]));
                (i64::from(x), i64::from(y))
            })
        });
        let area = match &self.snapped {
            Some(p) => triangle::snapped_area(p) as f64,
            None => sink::signed_area(win, Self::xy),
        };
        self.counter_clockwise = area > 0.0;
        (area != 0.0 && area.is_finite()).then_some(area)
    }

    #[inline(always)]
    fn shade(&self, w: &mut WinVertex, v: &Vertex, face: Face<'_>) {
        if face.side == 1 {
            w.color = v.color[1];
            w.secondary = v.secondary[1];
        }
    }

    #[inline(always)]
    fn offset(&self, setup: &RasterSetup, mode: PolygonMode, win: &mut [WinVertex]) {
        if let Some(o) = setup.offset.filter(|o| o.applies(mode)) {
            o.apply(win);
        }
    }

    fn restart_stipple(&mut self) {
        self.scene.stipple_counter = 0;
    }

    /// `GL_POINTS` are clipped by the framebuffer, a polygon's points by the
    /// viewport.
    fn point(&mut self, setup: &RasterSetup, w: &WinVertex, v: &Vertex, outline: Option<Face<'_>>) {
        // Drawn at once, after what is binned. With nothing binned, recorded
        // or in flight, a flush would only start the fragment states' list
        // again; kept as it is, it stays consistent with its serial.
        if !self.scene.is_empty() {
            self.scene.flush(self.fb);
        }
        let Some(face) = outline else {
            setup.point_at(w, v, &setup.buffer_rect, self.fb);
            return;
        };
        let mut w = *w;
        if let Some(flat) = face.flat {
            let b = setup.flat_color(flat, face.side).to_le_bytes();
            w.color = Vec4::new(b[0] as f32, b[1] as f32, b[2] as f32, b[3] as f32) / 255.0;
            w.secondary = Vec4::ZERO;
        }
        setup.point_at(&w, v, &setup.viewport_rect, self.fb);
    }

    /// Line primitives are clipped by the framebuffer, a polygon's edges by
    /// the viewport.
    fn line(&mut self, setup: &RasterSetup, a: &WinVertex, b: &WinVertex, face: Face<'_>, outline: bool) {
        // As a point: flushed only when there is something to shade first.
        if !self.scene.is_empty() {
            self.scene.flush(self.fb);
        }
        let clip = if outline {
            &setup.viewport_rect
        } else {
            &setup.buffer_rect
        };
        // A textured flat line adds its secondary colour after texturing
        // (§3.9): both colours constant along it, as a textured flat
        // polygon's spans carry them.
        if let Some(v) = face.flat
            && setup.secondary
            && setup.fragment.texture.is_some()
            && setup.line_smooth.is_none()
        {
            let c = setup.flat_colors(v, face.side);
            let color = Vec4::from_array(c.primary) / 255.0;
            let secondary = Vec4::from_array([c.secondary[0], c.secondary[1], c.secondary[2], 0.0]) / 255.0;
            let (a, b) = (
                WinVertex { color, secondary, ..*a },
                WinVertex { color, secondary, ..*b },
            );
            setup.line(&a, &b, None, clip, self.fb, &mut self.scene.stipple_counter);
            return;
        }
        let flat = face.flat.map(|f| setup.flat_color(f, face.side));
        setup.line(a, b, flat, clip, self.fb, &mut self.scene.stipple_counter);
    }

    /// The polygon as a fan from its first vertex, each triangle binned in
    /// the scene (or drawn by the per-pixel path).
    #[inline(always)]
    fn fill(&mut self, setup: &RasterSetup, win: &[WinVertex], face: Face<'_>, _clipped: bool) {
        let snapped = self.snapped.take();
        let side = face.side;
        // Back faces have their own stencil state (points and lines, also
        // of polygons, are tested as front faces).
        let front = self.counter_clockwise == setup.front_is_ccw;
        let f = if front {
            &setup.fill_fragment
        } else {
            &setup.back_fill_fragment
        };
        let flat_colors = face.flat.map(|v| setup.flat_colors(v, side));
        let mut flat_color = flat_colors.map(|c| c.sum);
        // A textured flat polygon adds its secondary colour after texturing
        // (§3.9): its spans interpolate the constant primary and secondary
        // colours as a smooth polygon's do (a flat span has one colour).
        let constant: Vec<WinVertex>;
        let mut spans_win = win;
        if let (Some(c), true) = (flat_colors, setup.secondary && f.texture.is_some()) {
            let color = Vec4::from_array(c.primary) / 255.0;
            let secondary = Vec4::from_array([c.secondary[0], c.secondary[1], c.secondary[2], 0.0]) / 255.0;
            constant = win.iter().map(|w| WinVertex { color, secondary, ..*w }).collect();
            spans_win = &constant;
            flat_color = None;
        }
        let shading = match flat_color {
            Some(_) => SpanInterpolation::Flat,
            None => setup.smooth_shading(spans_win),
        };
        // Without side planes (secondary colour, fog, textures) a triangle
        // is binned as it is and set up where it is shaded.
        let deferred = !setup.secondary && !setup.fog && f.texture.is_none();
        let per_pixel = setup
            .per_pixel
            .as_ref()
            .is_some_and(|pp| pp.applies(flat_colors.is_some()));
        let mut fragment = None;
        for i in 1..win.len() - 1 {
            let tri = [&win[0], &win[i], &win[i + 1]];
            if per_pixel && setup.per_pixel_triangle(tri, side, flat_colors, f, self.fb, self.scene) {
                continue;
            }
            let tri = [&spans_win[0], &spans_win[i], &spans_win[i + 1]];
            let (fragment, span_fn) = *fragment.get_or_insert_with(|| {
                let i = self.cache.fragment_index(self.scene, !front, f);
                (i, self.scene.span_fn(i, f, shading, setup.secondary))
            });
            let p = snapped.unwrap_or_else(|| tri.map(triangle::snap_position));
            if deferred {
                // Only the bounds here: the thread that shades it sets it up.
                match Bounds::of(&p, &setup.viewport_rect) {
                    Some(bounds) if PendingTriangle::fits(&bounds) => {
                        let flat = flat_color.unwrap_or(0);
                        self.scene.push_pending(self.fb, || {
                            PendingTriangle::new(tri, p, bounds, shading, flat, span_fn, fragment)
                        });
                        continue;
                    }
                    Some(_) => {}
                    None => continue,
                }
            }
            let tri_setup = TriangleSetup::new(
                tri,
                p,
                shading,
                setup.secondary,
                flat_color.unwrap_or(0),
                &setup.viewport_rect,
                span_fn,
                fragment,
                setup.fog,
                f.texture.as_ref().map(|t| &*t.0),
                self.scene.side_planes_mut(),
            );
            if let Some(t) = tri_setup {
                self.scene.push(t, self.fb);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(x: f32, y: f32, z: f32) -> WinVertex<'static> {
        WinVertex {
            x,
            y,
            z,
            ..WinVertex::default()
        }
    }

    #[test]
    fn polygon_offset_is_factor_times_the_steeper_slope_plus_units() {
        let o = OffsetSetup {
            factor: 2.0,
            units: 6.0,
            fill: true,
            line: false,
            point: false,
        };
        // Flat: units only.
        assert_eq!(o.offset(&[w(0.0, 0.0, 5.0), w(4.0, 0.0, 5.0), w(0.0, 4.0, 5.0)]), 6.0);
        // z = 3x - y: the steeper slope is 3, either winding.
        let tri = [w(0.0, 0.0, 0.0), w(4.0, 0.0, 12.0), w(0.0, 4.0, -4.0)];
        assert!((o.offset(&tri) - 12.0).abs() < 1e-4);
        let rev = [tri[2], tri[1], tri[0]];
        assert!((o.offset(&rev) - 12.0).abs() < 1e-4);
        // The result stays inside the depth buffer's range.
        let mut near = [w(0.0, 0.0, 1.0), w(4.0, 0.0, 1.0), w(0.0, 4.0, 1.0)];
        OffsetSetup { units: -100.0, ..o }.apply(&mut near);
        assert!(near.iter().all(|v| v.z == 0.0));
        assert!(o.applies(PolygonMode::Fill) && !o.applies(PolygonMode::Line));
    }
}
