//! Rasterization (OpenGL 1.5 chapter 3): perspective division and the
//! viewport transform, polygon facing, culling and polygon mode, and the
//! point, line and triangle rasterizers.

pub mod line;
pub mod point;
pub mod triangle;

use glam::Vec4;

use super::Vertex;
use super::assemble::{FlatColors, Primitive};
use super::clip::{ClipVolume, clip_line, clip_triangle, point_visible};
use super::fragment::{DrawTargets, FragmentSetup, Shading, Span, Targets, pack_unit_color, select_span_fn};
use crate::framebuffer::Framebuffer;

/// A pixel rectangle, `x0..x1` × `y0..y1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    pub x0: usize,
    pub y0: usize,
    pub x1: usize,
    pub y1: usize,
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
#[derive(Clone, Copy, Debug, Default)]
pub struct WinVertex {
    pub x: f32,
    pub y: f32,
    /// Window depth in depth-buffer units (0 ..= 2^24 − 1).
    pub z: f32,
    pub inv_w: f32,
    pub color: Vec4,
    pub secondary: Vec4,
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
    pub oz: f32,
    pub sz: f32,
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
    pub cull: CullMode,
    pub front_is_ccw: bool,
    /// Front, back.
    pub polygon_mode: [PolygonMode; 2],
    pub flat: bool,
    pub two_side: bool,
    pub secondary: bool,
    pub point_size: u32,
    pub line_width: u32,
    pub fragment: FragmentSetup,
}

/// The colour buffers and depth buffer the fragment setup draws into.
fn targets<'a>(fb: &'a mut Framebuffer, which: DrawTargets) -> Targets<'a> {
    let double = fb.config.double_buffered;
    let Framebuffer {
        width,
        front,
        back,
        depth,
        ..
    } = fb;
    let (color, color2) = match which {
        DrawTargets::Back if double => (back, None),
        DrawTargets::FrontAndBack if double => (front, Some(back.as_mut_slice())),
        _ => (front, None),
    };
    Targets {
        width: *width,
        color,
        color2,
        depth,
    }
}

impl RasterSetup {
    pub fn to_window(&self, v: &Vertex, side: usize) -> WinVertex {
        let inv_w = 1.0 / v.clip.w;
        let m = &self.viewport;
        WinVertex {
            x: m.ox + m.sx * (v.clip.x * inv_w),
            y: m.oy + m.sy * (v.clip.y * inv_w),
            z: m.oz + m.sz * (v.clip.z * inv_w),
            inv_w,
            color: v.color[side],
            secondary: v.secondary[side],
        }
    }

    fn flat_color(&self, flat: &FlatColors, side: usize) -> u32 {
        let mut c = flat.color[side];
        if self.secondary {
            c += flat.secondary[side].truncate().extend(0.0);
        }
        pack_unit_color(c)
    }

    pub fn draw(&self, prim: &Primitive, fb: &mut Framebuffer) {
        match prim {
            Primitive::Point(v) => self.point(v, fb),
            Primitive::Line { v, flat } => {
                if let Some((a, b)) = clip_line(&v[0], &v[1]) {
                    let (wa, wb) = (self.to_window(&a, 0), self.to_window(&b, 0));
                    let flat = self.flat.then(|| self.flat_color(flat, 0));
                    self.line(&wa, &wb, flat, &self.buffer_rect, fb);
                }
            }
            Primitive::Triangle { v, flat, edges } => {
                let mut tri = *v;
                for (t, e) in tri.iter_mut().zip(edges) {
                    t.edge = *e;
                }
                self.triangle(&tri, flat, fb);
            }
            Primitive::Quad(q) => {
                for t in crate::pipeline::assemble::split_quad(q, crate::pipeline::assemble::QuadSplit::Fan) {
                    self.draw(&t, fb);
                }
            }
        }
    }

    fn point(&self, v: &Vertex, fb: &mut Framebuffer) {
        if !point_visible(v.clip) {
            return;
        }
        let w = self.to_window(v, 0);
        self.point_at(&w, &self.buffer_rect, fb);
    }

    fn point_at(&self, w: &WinVertex, clip: &Rect, fb: &mut Framebuffer) {
        let Some((x0, y0, x1, y1)) = point::clipped_square(w.x, w.y, self.point_size, clip) else {
            return;
        };
        let mut c = w.color;
        if self.secondary {
            c += w.secondary.truncate().extend(0.0);
        }
        let f = &self.fragment;
        let span_fn = select_span_fn(f, Shading::Flat, false);
        let mut t = targets(fb, f.targets);
        let mut s = Span {
            x0,
            x1,
            flat: pack_unit_color(c),
            ..Span::default()
        };
        s.z.start = w.z + 0.5;
        for y in y0..y1 {
            s.y = y;
            span_fn(&mut t, f, &s);
        }
    }

    fn line(&self, a: &WinVertex, b: &WinVertex, flat: Option<u32>, clip: &Rect, fb: &mut Framebuffer) {
        let f = &self.fragment;
        let shading = if flat.is_some() { Shading::Flat } else { Shading::Linear };
        let span_fn = select_span_fn(f, shading, self.secondary);
        let mut t = targets(fb, f.targets);
        line::draw(a, b, self.line_width, flat, self.secondary, clip, f, span_fn, &mut t);
    }

    fn triangle(&self, tri: &[Vertex; 3], flat: &FlatColors, fb: &mut Framebuffer) {
        let Some(poly) = clip_triangle(tri, &self.volume) else {
            return;
        };
        let verts = poly.vertices();
        let mut win = [WinVertex::default(); super::clip::MAX_CLIPPED];
        for (w, v) in win.iter_mut().zip(verts) {
            *w = self.to_window(v, 0);
        }
        let win = &mut win[..verts.len()];

        // Facing from the signed area of the clipped polygon (§3.5.1).
        let mut area = 0.0f64;
        for i in 0..win.len() {
            let (p, q) = (&win[i], &win[(i + 1) % win.len()]);
            area += f64::from(p.x) * f64::from(q.y) - f64::from(q.x) * f64::from(p.y);
        }
        if area == 0.0 || !area.is_finite() {
            return;
        }
        let front = (area > 0.0) == self.front_is_ccw;
        let culled = match self.cull {
            CullMode::None => false,
            CullMode::Front => front,
            CullMode::Back => !front,
            CullMode::Both => true,
        };
        if culled {
            return;
        }
        let side = usize::from(self.two_side && !front);
        if side == 1 {
            for (w, v) in win.iter_mut().zip(verts) {
                w.color = v.color[1];
                w.secondary = v.secondary[1];
            }
        }
        let flat_color = self.flat.then(|| self.flat_color(flat, side));

        match self.polygon_mode[usize::from(!front)] {
            PolygonMode::Fill => {
                let shading = match flat_color {
                    Some(_) => Shading::Flat,
                    None if win.iter().all(|w| w.inv_w == win[0].inv_w) => Shading::Linear,
                    None => Shading::Perspective,
                };
                let f = &self.fragment;
                let span_fn = select_span_fn(f, shading, self.secondary);
                let mut t = targets(fb, f.targets);
                for i in 1..win.len() - 1 {
                    triangle::fill(
                        [&win[0], &win[i], &win[i + 1]],
                        shading,
                        self.secondary,
                        flat_color.unwrap_or(0),
                        &self.viewport_rect,
                        f,
                        span_fn,
                        &mut t,
                    );
                }
            }
            PolygonMode::Line => {
                for i in 0..win.len() {
                    if verts[i].edge {
                        self.line(&win[i], &win[(i + 1) % win.len()], flat_color, &self.viewport_rect, fb);
                    }
                }
            }
            PolygonMode::Point => {
                for i in 0..win.len() {
                    if verts[i].edge {
                        let mut w = win[i];
                        if let Some(c) = flat_color {
                            let b = c.to_le_bytes();
                            w.color = Vec4::new(b[0] as f32, b[1] as f32, b[2] as f32, b[3] as f32) / 255.0;
                            w.secondary = Vec4::ZERO;
                        }
                        self.point_at(&w, &self.viewport_rect, fb);
                    }
                }
            }
        }
    }
}
