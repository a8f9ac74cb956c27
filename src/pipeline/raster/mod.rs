//! Rasterization (OpenGL 1.5 chapter 3): perspective division and the
//! viewport transform, polygon facing, culling and polygon mode, and the
//! point, line and triangle rasterizers.

pub mod line;
pub mod point;
pub mod scene;
pub mod smooth;
pub mod triangle;

use glam::Vec4;

use super::assemble::{Primitive, QuadSplit, split_quad, split_strip_quad};
use super::clip::{ClipVolume, clip_line, clip_triangle, point_vertex_visible};
use super::fragment::{
    DrawTargets, FragmentSetup, Lerp, Span, SpanInterpolation, Targets, pack_unit_color, select_span_fn,
};
use super::per_pixel::{self, ColorSource, PerPixelSetup};
use super::varyings::{MAX_UNITS, TexCoords};
use super::{EyeAttribs, Vertex};
use crate::framebuffer::{DEPTH_MAX, Framebuffer};
use scene::Scene;
use triangle::TriangleSetup;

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
    pub two_side: bool,
    pub secondary: bool,
    pub point_size: u32,
    /// Points take their vertex's derived size (point attenuation),
    /// clamped to these [min, max] bounds; `None`: all are `point_size`.
    pub point_clamp: Option<[f32; 2]>,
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
        flat_color: Option<u32>,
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
        let f = &self.fill_fragment;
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
        let mut c = flat.color[side];
        if self.secondary {
            c += flat.secondary[side].truncate().extend(0.0);
        }
        pack_unit_color(c)
    }

    /// Rasterizes a primitive: triangles are binned in `scene`; points and
    /// lines are drawn at once, after the scene is flushed.
    pub fn draw(&self, prim: &Primitive<'_>, fb: &mut Framebuffer, scene: &mut Scene) {
        match prim {
            Primitive::Point(v) => {
                scene.flush(fb);
                self.point(v, fb);
            }
            Primitive::Line { v, flat, restart } => {
                scene.flush(fb);
                if *restart {
                    scene.stipple_counter = 0;
                }
                if let Some((a, b)) = clip_line(v[0], v[1], &self.volume.user) {
                    let (wa, wb) = (self.to_window(&a, 0), self.to_window(&b, 0));
                    let flat = self.flat.then(|| self.flat_color(flat, 0));
                    self.line(&wa, &wb, flat, &self.buffer_rect, fb, &mut scene.stipple_counter);
                }
            }
            Primitive::Triangle { v, flat, edges } => self.triangle(v, *edges, flat, fb, scene),
            Primitive::Quad(q) => {
                for t in split_quad(q, QuadSplit::Fan) {
                    self.draw(&t, fb, scene);
                }
            }
            Primitive::StripQuad(q) => {
                for t in split_strip_quad(q) {
                    self.draw(&t, fb, scene);
                }
            }
        }
    }

    fn point(&self, v: &Vertex, fb: &mut Framebuffer) {
        if !point_vertex_visible(v, &self.volume.user) {
            return;
        }
        let w = self.to_window(v, 0);
        self.point_at(&w, self.point_size_of(v), &self.buffer_rect, fb);
    }

    /// The size a point at vertex `v` is rasterized at.
    fn point_size_of(&self, v: &Vertex) -> u32 {
        match self.point_clamp {
            Some([min, max]) => crate::gl::polygon::rasterized_point_size(v.point_size.max(min).min(max)),
            None => self.point_size,
        }
    }

    fn point_at(&self, w: &WinVertex, size: u32, clip: &Rect, fb: &mut Framebuffer) {
        let Some((x0, y0, x1, y1)) = point::clipped_square(w.x, w.y, size, clip) else {
            return;
        };
        let mut c = w.color;
        if self.secondary {
            c += w.secondary.truncate().extend(0.0);
        }
        let f = &self.fragment;
        let span_fn = select_span_fn(f, SpanInterpolation::Flat, false);
        let mut t = targets(fb, f.targets);
        let mut s = Span {
            x0,
            x1,
            flat: pack_unit_color(c),
            ..Span::default()
        };
        s.z.start = w.z;
        s.q.start = 1.0;
        s.fog.start = w.fog;
        // A point's fragments all take its texture coordinates.
        for (slot, stage) in f.texture.iter().flat_map(|t| t.0.iter()).enumerate() {
            s.tex[slot] = constant_tex(w.tex.units[stage.unit()]);
        }
        for y in y0..y1 {
            s.y = y;
            span_fn(&mut t, f, &s);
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
        if let Some(width) = self.line_smooth {
            // Coverage goes into each fragment's own colour.
            let span_fn = select_span_fn(f, SpanInterpolation::Flat, false);
            smooth::draw(a, b, width, flat, self.secondary, clip, f, span_fn, &mut t);
            return;
        }
        let span_fn = select_span_fn(f, shading, self.secondary);
        let stipple = self.line_stipple.map(|(pattern, factor)| line::Stipple {
            pattern,
            factor,
            counter: stipple_counter,
        });
        line::draw(
            a,
            b,
            self.line_width,
            flat,
            self.secondary,
            clip,
            f,
            span_fn,
            &mut t,
            stipple,
        );
    }

    /// Whether a triangle needs no clipping: all vertices inside the near
    /// and far planes and the guard band (the transform stage found out).
    fn inside_clip_volume(&self, tri: &[&Vertex; 3]) -> bool {
        tri.iter().all(|v| v.window.inside)
    }

    fn triangle(&self, tri: &[&Vertex; 3], edges: [bool; 3], flat: &Vertex, fb: &mut Framebuffer, scene: &mut Scene) {
        if self.polygon_mode == [PolygonMode::Fill; 2] && self.inside_clip_volume(tri) {
            self.filled_triangle(tri, flat, fb, scene);
            return;
        }
        if self.inside_clip_volume(tri) {
            let win = [
                self.to_window(tri[0], 0),
                self.to_window(tri[1], 0),
                self.to_window(tri[2], 0),
            ];
            self.polygon(&win, tri, &edges, flat, fb, scene);
            return;
        }
        let mut owned = [*tri[0], *tri[1], *tri[2]];
        for (v, e) in owned.iter_mut().zip(edges) {
            v.edge = e;
        }
        let Some(poly) = clip_triangle(&owned, &self.volume) else {
            return;
        };
        let verts = poly.vertices();
        let n = verts.len();
        let mut win = [WinVertex::default(); super::clip::MAX_CLIPPED];
        let mut refs = [&verts[0]; super::clip::MAX_CLIPPED];
        let mut flags = [false; super::clip::MAX_CLIPPED];
        for (i, v) in verts.iter().enumerate() {
            win[i] = self.to_window(v, 0);
            refs[i] = v;
            flags[i] = v.edge;
        }
        self.polygon(&win[..n], &refs[..n], &flags[..n], flat, fb, scene);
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

    /// The common case, a filled triangle needing no clipping: facing from
    /// the snapped positions, straight into the scene.
    fn filled_triangle(&self, tri: &[&Vertex; 3], flat: &Vertex, fb: &mut Framebuffer, scene: &mut Scene) {
        let mut win = [
            self.to_window(tri[0], 0),
            self.to_window(tri[1], 0),
            self.to_window(tri[2], 0),
        ];
        let p = [
            triangle::snap_position(&win[0]),
            triangle::snap_position(&win[1]),
            triangle::snap_position(&win[2]),
        ];
        let area = triangle::snapped_area(&p);
        if area == 0 {
            return;
        }
        let Some(front) = self.facing(area > 0) else {
            return;
        };
        let side = usize::from(self.two_side && !front);
        if side == 1 {
            for (w, v) in win.iter_mut().zip(tri) {
                w.color = v.color[1];
                w.secondary = v.secondary[1];
            }
        }
        if let Some(o) = self.offset.filter(|o| o.fill) {
            o.apply(&mut win);
        }
        let flat_color = self.flat.then(|| self.flat_color(flat, side));
        if self.per_pixel_triangle([&win[0], &win[1], &win[2]], side, flat_color, fb, scene) {
            return;
        }
        let shading = match flat_color {
            Some(_) => SpanInterpolation::Flat,
            None => self.smooth_shading(&win),
        };
        let f = &self.fill_fragment;
        let span_fn = select_span_fn(f, shading, self.secondary);
        let fragment = scene.fragment_index(f);
        let setup = TriangleSetup::new(
            [&win[0], &win[1], &win[2]],
            p,
            shading,
            self.secondary,
            flat_color.unwrap_or(0),
            &self.viewport_rect,
            span_fn,
            fragment,
            self.fog,
            f.texture.as_ref().map(|t| &*t.0),
            &mut scene.tex_planes,
        );
        if let Some(setup) = setup {
            scene.add(setup, fb);
        }
    }

    /// Facing, culling and polygon mode for a (clipped) convex polygon in
    /// window coordinates; `verts` carry its back colours, `edges` which of
    /// its edges are boundary edges.
    fn polygon(
        &self,
        win: &[WinVertex],
        verts: &[&Vertex],
        edges: &[bool],
        flat: &Vertex,
        fb: &mut Framebuffer,
        scene: &mut Scene,
    ) {
        // Facing from the signed area of the polygon (§3.5.1).
        let mut area = 0.0f64;
        for i in 0..win.len() {
            let (p, q) = (&win[i], &win[(i + 1) % win.len()]);
            area += f64::from(p.x) * f64::from(q.y) - f64::from(q.x) * f64::from(p.y);
        }
        if area == 0.0 || !area.is_finite() {
            return;
        }
        let Some(front) = self.facing(area > 0.0) else {
            return;
        };
        let side = usize::from(self.two_side && !front);
        let mut back = [WinVertex::default(); super::clip::MAX_CLIPPED];
        let win: &[WinVertex] = if side == 1 {
            for ((b, w), v) in back.iter_mut().zip(win).zip(verts) {
                *b = WinVertex {
                    color: v.color[1],
                    secondary: v.secondary[1],
                    ..*w
                };
            }
            &back[..win.len()]
        } else {
            win
        };
        let flat_color = self.flat.then(|| self.flat_color(flat, side));

        let mode = self.polygon_mode[usize::from(!front)];
        let mut shifted = [WinVertex::default(); super::clip::MAX_CLIPPED];
        let win: &[WinVertex] = match self.offset.filter(|o| o.applies(mode)) {
            Some(o) => {
                let s = &mut shifted[..win.len()];
                s.copy_from_slice(win);
                o.apply(s);
                s
            }
            None => win,
        };
        match mode {
            PolygonMode::Fill => {
                let shading = match flat_color {
                    Some(_) => SpanInterpolation::Flat,
                    None => self.smooth_shading(win),
                };
                let f = &self.fill_fragment;
                let span_fn = select_span_fn(f, shading, self.secondary);
                let fragment = scene.fragment_index(f);
                for i in 1..win.len() - 1 {
                    let tri = [&win[0], &win[i], &win[i + 1]];
                    if self.per_pixel_triangle(tri, side, flat_color, fb, scene) {
                        continue;
                    }
                    let setup = TriangleSetup::new(
                        tri,
                        tri.map(triangle::snap_position),
                        shading,
                        self.secondary,
                        flat_color.unwrap_or(0),
                        &self.viewport_rect,
                        span_fn,
                        fragment,
                        self.fog,
                        f.texture.as_ref().map(|t| &*t.0),
                        &mut scene.tex_planes,
                    );
                    if let Some(setup) = setup {
                        scene.add(setup, fb);
                    }
                }
            }
            PolygonMode::Line => {
                scene.flush(fb);
                // The stipple runs on around a polygon's outline.
                scene.stipple_counter = 0;
                for i in 0..win.len() {
                    if edges[i] {
                        self.line(
                            &win[i],
                            &win[(i + 1) % win.len()],
                            flat_color,
                            &self.viewport_rect,
                            fb,
                            &mut scene.stipple_counter,
                        );
                    }
                }
            }
            PolygonMode::Point => {
                scene.flush(fb);
                for i in 0..win.len() {
                    if edges[i] {
                        let mut w = win[i];
                        if let Some(c) = flat_color {
                            let b = c.to_le_bytes();
                            w.color = Vec4::new(b[0] as f32, b[1] as f32, b[2] as f32, b[3] as f32) / 255.0;
                            w.secondary = Vec4::ZERO;
                        }
                        self.point_at(&w, self.point_size_of(verts[i]), &self.viewport_rect, fb);
                    }
                }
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
