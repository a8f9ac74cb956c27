//! Where assembled primitives go: assemble → clip → sink.
//!
//! [`send`] is the one path every primitive takes: it clips the primitive
//! (points by the view volume, lines and polygons against it and the user
//! clip planes), works out a polygon's facing, culling, two-sided colour and
//! polygon mode (§3.5.1, §3.5.4–3.5.5) and hands a [`Sink`] points, lines
//! and filled convex polygons in window coordinates. The sinks are the
//! rasterizer (`raster::Rasterizer`), and selection and feedback
//! (`gl::select`), which §5.3 asks to see primitives after clipping, facing
//! and polygon mode, as the rasterizer would get them.
//!
//! The two kinds of sink differ in the order they want things in
//! ([`Order`]): the rasterizer gets primitives as llvmpipe's rasterizer
//! does, feedback and selection as Mesa's feedback reports them.

use glam::Vec4;

use super::Vertex;
use super::assemble::{Primitive, QuadSplit, split_quad, split_strip_quad};
use super::clip::{ClipVolume, MAX_CLIPPED, clip_line, clip_triangle, point_vertex_visible, point_visible};
use super::raster::{PolygonMode, RasterSetup};

/// A vertex as selection and feedback report it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SinkVertex {
    /// Window x and y, depth in [0, 1] (the depth range applied) and the
    /// clip w.
    pub window: Vec4,
    /// The colour after lighting, of the face drawn.
    pub color: Vec4,
    /// Texture unit 0's coordinates.
    pub texcoord: Vec4,
}

/// How a sink wants primitives split, clipped and ordered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    /// The rasterizer's: clipping against the guard band (skipped for a
    /// triangle inside it), primitives in the order they came, quads split
    /// as `split_quad`'s fan and `split_strip_quad`, a clipped polygon as the
    /// fan from its first vertex, zero-area polygons dropped.
    Setup,
    /// Mesa's feedback's: clipping against the exact view volume, a
    /// triangle's provoking vertex last, quads along the (q0, q1, q3) +
    /// (q1, q2, q3) diagonal, a clipped polygon as the fan
    /// (p[i−1], p[i], p[0]), an unclipped triangle's outline from the edge
    /// into its first vertex.
    Draw,
}

/// The face of a polygon being drawn (or a line's shading).
#[derive(Clone, Copy, Debug)]
pub struct Face<'v> {
    /// 0: the front colours, 1: the back colours (two-sided lighting).
    pub side: usize,
    /// The provoking vertex, under flat shading.
    pub flat: Option<&'v Vertex>,
}

/// A consumer of clipped primitives in window coordinates.
pub trait Sink {
    /// The sink's vertex in window coordinates.
    type Win<'v>: Copy + Default;
    const ORDER: Order;
    /// `v` in window coordinates, with its front colours.
    fn window<'v>(&self, setup: &RasterSetup, v: &'v Vertex) -> Self::Win<'v>;
    /// [`Self::window`] for a vertex that needs no clipping, whose
    /// `v.window` the transform stage worked out (a sink may take it).
    #[inline(always)]
    fn window_unclipped<'v>(&self, setup: &RasterSetup, v: &'v Vertex) -> Self::Win<'v> {
        self.window(setup, v)
    }
    /// A triangle whose vertices need no clipping (each `window.inside`),
    /// drawn by the sink's own short way when the state allows one (the
    /// same result as the general path); false when it takes the general
    /// path.
    #[inline(always)]
    fn unclipped_triangle(&mut self, setup: &RasterSetup, v: [&Vertex; 3], flat: &Vertex) -> bool {
        let _ = (setup, v, flat);
        false
    }
    /// The window x and y of `w`.
    fn xy(w: &Self::Win<'_>) -> (f32, f32);
    /// Twice the signed window area of a polygon, positive when counter-
    /// clockwise; `None` when it is not drawn at all. `win` are the window
    /// vertices of `verts`; `unclipped_fill`: an unclipped triangle under
    /// `GL_FILL` for both faces (its `verts` need no clipping).
    #[inline]
    fn area(&mut self, win: &[Self::Win<'_>], verts: &[&Vertex], unclipped_fill: bool) -> Option<f64> {
        let _ = (verts, unclipped_fill);
        let area = signed_area(win, Self::xy);
        area.is_finite().then_some(area)
    }
    /// Gives `w` (the window vertex of `v`) the colours of `face`.
    fn shade<'v>(&self, w: &mut Self::Win<'v>, v: &'v Vertex, face: Face<'_>);
    /// Polygon offset for a polygon drawn in `mode` (the rasterizer's; it
    /// moves fragment depths, which feedback and selection never see).
    fn offset(&self, _setup: &RasterSetup, _mode: PolygonMode, _win: &mut [Self::Win<'_>]) {}
    /// The line stipple restarts at the next segment.
    fn restart_stipple(&mut self);
    /// A point: a `GL_POINTS` vertex (`outline` `None`) or a vertex of a
    /// polygon drawn as points.
    fn point(&mut self, setup: &RasterSetup, w: &Self::Win<'_>, v: &Vertex, outline: Option<Face<'_>>);
    /// A segment of a line primitive, or (`outline`) an edge of a polygon
    /// drawn as lines.
    fn line(&mut self, setup: &RasterSetup, a: &Self::Win<'_>, b: &Self::Win<'_>, face: Face<'_>, outline: bool);
    /// A filled convex polygon (a triangle unless clipped).
    fn fill(&mut self, setup: &RasterSetup, win: &[Self::Win<'_>], face: Face<'_>, clipped: bool);
}

/// Twice the signed area of a polygon (§3.5.1), in f64.
pub fn signed_area<W>(win: &[W], xy: impl Fn(&W) -> (f32, f32)) -> f64 {
    let mut area = 0.0f64;
    for i in 0..win.len() {
        let ((ax, ay), (bx, by)) = (xy(&win[i]), xy(&win[(i + 1) % win.len()]));
        area += f64::from(ax) * f64::from(by) - f64::from(bx) * f64::from(ay);
    }
    area
}

/// The window position of a clip-space point, depth in [0, 1].
pub fn window(setup: &RasterSetup, clip: Vec4) -> Vec4 {
    let vp = &setup.viewport;
    let inv_w = 1.0 / clip.w;
    Vec4::new(
        vp.ox + vp.sx * (clip.x * inv_w),
        vp.oy + vp.sy * (clip.y * inv_w),
        vp.oz + vp.sz * (clip.z * inv_w),
        clip.w,
    )
}

/// The triangles of a filled polygon of `n` vertices in `Order::Draw`:
/// an unclipped triangle as it came, a clipped polygon as the fan
/// (p[i−1], p[i], p[0]).
pub fn draw_order_fan(n: usize, clipped: bool) -> impl Iterator<Item = [usize; 3]> {
    (2..n).map(move |i| if clipped { [i - 1, i, 0] } else { [0, i - 1, i] })
}

/// Sends one assembled primitive through clipping, facing, culling and
/// polygon mode to the sink.
pub fn send<S: Sink>(prim: &Primitive<'_>, setup: &RasterSetup, sink: &mut S) {
    let draw_order = S::ORDER == Order::Draw;
    match prim {
        Primitive::Point(v) => {
            if point_vertex_visible(v, &setup.volume.user, setup.volume.depth_clamp) {
                let w = sink.window(setup, v);
                sink.point(setup, &w, v, None);
            }
        }
        Primitive::Line { v, flat, restart } => {
            if *restart {
                sink.restart_stipple();
            }
            let clipped;
            let (a, b) = if line_inside(v[0], v[1], setup) {
                (v[0], v[1])
            } else if let Some(c) = clip_line(v[0], v[1], &setup.volume.user, setup.volume.depth_clamp) {
                clipped = c;
                (&clipped.0, &clipped.1)
            } else {
                return;
            };
            let face = Face {
                side: 0,
                flat: setup.flat.then_some(*flat),
            };
            let (mut wa, mut wb) = (sink.window(setup, a), sink.window(setup, b));
            sink.shade(&mut wa, a, face);
            sink.shade(&mut wb, b, face);
            sink.line(setup, &wa, &wb, face, false);
        }
        Primitive::Triangle { v, flat, edges } => triangle(setup, *v, *edges, flat, true, sink),
        Primitive::Quad(q) => {
            let split = if draw_order {
                QuadSplit::OtherDiagonal
            } else {
                QuadSplit::Fan
            };
            for (i, t) in split_quad(q, split).iter().enumerate() {
                if let Primitive::Triangle { v, flat, edges } = t {
                    // Feedback restarts the stipple once per quad.
                    triangle(setup, *v, *edges, flat, i == 0 || !draw_order, sink);
                }
            }
        }
        Primitive::StripQuad(q) if draw_order => {
            // Mesa splits the quad (v2k, v2k+1, v2k+3, v2k+2) of a strip
            // into (v2k+2, v2k, v2k+3) + (v2k, v2k+1, v2k+3); a strip's
            // outer edges are all boundary edges.
            let [a, b, c, d] = *q;
            triangle(setup, [d, a, c], [true, false, true], c, true, sink);
            triangle(setup, [a, b, c], [true, true, false], c, false, sink);
        }
        Primitive::StripQuad(q) => {
            for t in split_strip_quad(q) {
                send(&t, setup, sink);
            }
        }
    }
}

/// Whether the segment (a, b) lies inside the view volume, with no user
/// clip plane and no depth clamping: then `clip_line` would give back both
/// vertices as they are (every plane distance is at least 0, and each
/// endpoint is already on the volume), and they are drawn without its two
/// copies of a vertex (most of a short line's front-end time).
#[inline]
pub(crate) fn line_inside(a: &Vertex, b: &Vertex, setup: &RasterSetup) -> bool {
    let volume = &setup.volume;
    !volume.depth_clamp && volume.user.is_empty() && point_visible(a.clip, false) && point_visible(b.clip, false)
}

/// A triangle, `edges[i]` the boundary flag of the edge from `v[i]`, its
/// provoking vertex `flat`; `outline_starts`: drawn as lines, its outline
/// restarts the stipple.
#[inline(always)]
fn triangle<S: Sink>(
    setup: &RasterSetup,
    v: [&Vertex; 3],
    edges: [bool; 3],
    flat: &Vertex,
    outline_starts: bool,
    sink: &mut S,
) {
    let (v, edges) = if S::ORDER == Order::Draw {
        provoking_order(v, edges, flat, setup.flat_first)
    } else {
        (v, edges)
    };
    if S::ORDER == Order::Setup && v.iter().all(|v| v.window.inside) {
        // Inside the near and far planes and the guard band (the transform
        // stage found out): no clipping.
        if sink.unclipped_triangle(setup, v, flat) {
            return;
        }
        let mut win = [
            sink.window_unclipped(setup, v[0]),
            sink.window_unclipped(setup, v[1]),
            sink.window_unclipped(setup, v[2]),
        ];
        let unclipped_fill = setup.polygon_mode == [PolygonMode::Fill; 2];
        let polygon = Polygon {
            verts: &v,
            edges: &edges,
            flat,
            clipped: false,
            unclipped_fill,
            outline_starts,
        };
        polygon.send(setup, &mut win, sink);
        return;
    }
    let exact;
    let volume = match S::ORDER {
        Order::Setup => &setup.volume,
        Order::Draw => {
            exact = ClipVolume::exact(setup.volume.user).with_depth_clamp(setup.volume.depth_clamp);
            &exact
        }
    };
    let mut owned = [*v[0], *v[1], *v[2]];
    for (o, e) in owned.iter_mut().zip(edges) {
        o.edge = e;
    }
    let Some(poly) = clip_triangle(&owned, volume) else {
        return;
    };
    let p = poly.vertices();
    let n = p.len();
    debug_assert!(n <= MAX_CLIPPED);
    let mut win = [S::Win::<'_>::default(); MAX_CLIPPED];
    let mut refs = [&p[0]; MAX_CLIPPED];
    let mut flags = [false; MAX_CLIPPED];
    for (i, q) in p.iter().enumerate() {
        win[i] = sink.window(setup, q);
        refs[i] = q;
        flags[i] = q.edge;
    }
    let polygon = Polygon {
        verts: &refs[..n],
        edges: &flags[..n],
        flat,
        clipped: poly.clipped,
        unclipped_fill: false,
        outline_starts: outline_starts || (S::ORDER == Order::Draw && poly.clipped),
    };
    polygon.send(setup, &mut win[..n], sink);
}

/// A triangle rotated (its winding kept) so that its provoking vertex
/// comes last, or first under the first-vertex convention: the order in
/// which Mesa's feedback and selection see it.
fn provoking_order<'v>(
    v: [&'v Vertex; 3],
    edges: [bool; 3],
    flat: &Vertex,
    flat_first: bool,
) -> ([&'v Vertex; 3], [bool; 3]) {
    let Some(k) = v.iter().position(|&x| std::ptr::eq(x, flat)) else {
        return (v, edges);
    };
    let target = if flat_first { 0 } else { 2 };
    let shift = (k + 3 - target) % 3;
    (
        std::array::from_fn(|j| v[(j + shift) % 3]),
        std::array::from_fn(|j| edges[(j + shift) % 3]),
    )
}

/// A convex polygon after clipping.
struct Polygon<'p> {
    verts: &'p [&'p Vertex],
    /// Which edges (from each vertex) are boundary edges.
    edges: &'p [bool],
    /// The provoking vertex.
    flat: &'p Vertex,
    /// Clipping cut the triangle it came from.
    clipped: bool,
    /// An unclipped triangle under `GL_FILL` for both faces.
    unclipped_fill: bool,
    /// Drawn as lines, its outline restarts the stipple.
    outline_starts: bool,
}

impl<'p> Polygon<'p> {
    /// Facing, culling, two-sided colour, polygon mode and offset, then
    /// the sink; `win` are the window vertices of `verts`.
    #[inline(always)]
    fn send<'v, S: Sink>(&self, setup: &RasterSetup, win: &mut [S::Win<'v>], sink: &mut S)
    where
        'p: 'v,
    {
        let Some(area) = sink.area(win, self.verts, self.unclipped_fill) else {
            return;
        };
        let Some(front) = setup.facing(area > 0.0) else {
            return;
        };
        let face = Face {
            side: usize::from(setup.two_side && !front),
            flat: setup.flat.then_some(self.flat),
        };
        for (w, v) in win.iter_mut().zip(self.verts) {
            sink.shade(w, v, face);
        }
        let mode = setup.polygon_mode[usize::from(!front)];
        sink.offset(setup, mode, win);
        let n = win.len();
        // Feedback reports an unclipped triangle as it came: its outline
        // from the edge into its first vertex.
        let as_it_came = S::ORDER == Order::Draw && !self.clipped;
        match mode {
            PolygonMode::Fill => sink.fill(setup, win, face, self.clipped),
            PolygonMode::Line => {
                if self.outline_starts {
                    sink.restart_stipple();
                }
                let first = if as_it_came { n - 1 } else { 0 };
                for i in (0..n).map(|k| (first + k) % n) {
                    if self.edges[i] {
                        sink.line(setup, &win[i], &win[(i + 1) % n], face, true);
                    }
                }
            }
            PolygonMode::Point if S::ORDER == Order::Draw && self.clipped => {
                // The fan's vertices in the order its triangles name them.
                for i in 2..n {
                    self.point(setup, win, i - 1, face, sink);
                    if i == n - 1 {
                        self.point(setup, win, i, face, sink);
                    }
                    if i == 2 {
                        self.point(setup, win, 0, face, sink);
                    }
                }
            }
            PolygonMode::Point => {
                for i in 0..n {
                    self.point(setup, win, i, face, sink);
                }
            }
        }
    }

    /// Vertex `i` drawn as a point, when it starts a boundary edge.
    fn point<S: Sink>(&self, setup: &RasterSetup, win: &[S::Win<'_>], i: usize, face: Face<'_>, sink: &mut S) {
        if self.edges[i] {
            sink.point(setup, &win[i], self.verts[i], Some(face));
        }
    }
}
