//! Where assembled primitives go after clipping: assemble → clip → sink.
//!
//! The rasterizer is one sink (its own clipping, facing, culling and
//! polygon mode are in [`super::raster`]); selection and feedback
//! (`gl::select`) are the others, fed by [`send`]: it clips a primitive
//! against the exact view volume and the user clip planes, works out
//! facing, culling, two-sided colour and polygon mode (§3.5.4–3.5.5,
//! before the sink sees a polygon, as §5.3 asks), and hands the sink points,
//! lines and triangles in window coordinates.
//!
//! Polygons reach the sink as triangles with their provoking vertex last,
//! split and ordered as Mesa's draw module splits them, so that feedback
//! buffers read like Mesa's: quads along the (q0, q1, q3) + (q1, q2, q3)
//! diagonal, polygons as fans, a clipped polygon as the fan
//! (p[i−1], p[i], p[0]).

use glam::Vec4;

use super::Vertex;
use super::assemble::{Primitive, QuadSplit, split_quad};
use super::clip::{ClipVolume, MAX_CLIPPED, clip_line, clip_triangle, point_vertex_visible};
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

/// A consumer of clipped primitives in window coordinates.
pub trait Sink {
    fn point(&mut self, v: &SinkVertex);
    /// A segment; `reset`: the line stipple restarts at it.
    fn line(&mut self, a: &SinkVertex, b: &SinkVertex, reset: bool);
    fn triangle(&mut self, v: [&SinkVertex; 3]);
}

/// Feeds primitives to a [`Sink`], keeping the line stipple's reset.
pub struct SinkFeeder<'s, S: Sink> {
    pub sink: &'s mut S,
    /// The next segment restarts the stipple (glBegin, `GL_LINES`, each
    /// polygon outline).
    pub reset: &'s mut bool,
}

impl<S: Sink> SinkFeeder<'_, S> {
    fn line(&mut self, a: &SinkVertex, b: &SinkVertex) {
        self.sink.line(a, b, std::mem::take(self.reset));
    }
}

/// The window position of a clip-space point, depth in [0, 1].
fn window(setup: &RasterSetup, clip: Vec4) -> Vec4 {
    let vp = &setup.viewport;
    let inv_w = 1.0 / clip.w;
    Vec4::new(
        vp.ox + vp.sx * (clip.x * inv_w),
        vp.oy + vp.sy * (clip.y * inv_w),
        vp.oz + vp.sz * (clip.z * inv_w),
        clip.w,
    )
}

fn sink_vertex(setup: &RasterSetup, v: &Vertex, side: usize, flat: Option<&Vertex>) -> SinkVertex {
    let color = flat.unwrap_or(v).color[side];
    SinkVertex {
        window: window(setup, v.clip),
        color: color.clamp(Vec4::ZERO, Vec4::ONE),
        // Feedback reports unit 0's coordinates.
        texcoord: v.texcoord.units[0],
    }
}

/// Sends one assembled primitive through clipping, facing, culling and
/// polygon mode to the sink.
pub fn send<S: Sink>(prim: &Primitive<'_>, setup: &RasterSetup, feeder: &mut SinkFeeder<'_, S>) {
    let flat_of = |v: &'_ Vertex| -> Option<Vertex> { setup.flat.then_some(*v) };
    match prim {
        Primitive::Point(v) => {
            if point_vertex_visible(v, &setup.volume.user) {
                feeder.sink.point(&sink_vertex(setup, v, 0, None));
            }
        }
        Primitive::Line { v, flat, restart } => {
            if *restart {
                *feeder.reset = true;
            }
            if let Some((a, b)) = clip_line(v[0], v[1], &setup.volume.user) {
                let flat = flat_of(flat);
                let (a, b) = (
                    sink_vertex(setup, &a, 0, flat.as_ref()),
                    sink_vertex(setup, &b, 0, flat.as_ref()),
                );
                feeder.line(&a, &b);
            }
        }
        Primitive::Triangle { v, flat, edges } => {
            // The provoking vertex last, as Mesa orders a polygon's fan.
            let (v, edges) = if std::ptr::eq(*flat, v[0]) {
                ([v[1], v[2], v[0]], [edges[1], edges[2], edges[0]])
            } else {
                (*v, *edges)
            };
            *feeder.reset = true;
            triangle(setup, v, edges, flat, feeder);
        }
        Primitive::Quad(q) => {
            *feeder.reset = true;
            for t in split_quad(q, QuadSplit::OtherDiagonal) {
                if let Primitive::Triangle { v, flat, edges } = t {
                    triangle(setup, v, edges, flat, feeder);
                }
            }
        }
        Primitive::StripQuad(q) => {
            // Mesa splits the quad (v2k, v2k+1, v2k+3, v2k+2) of a strip
            // into (v2k+2, v2k, v2k+3) + (v2k, v2k+1, v2k+3); a strip's
            // outer edges are all boundary edges.
            *feeder.reset = true;
            let [a, b, c, d] = *q;
            triangle(setup, [d, a, c], [true, false, true], c, feeder);
            triangle(setup, [a, b, c], [true, true, false], c, feeder);
        }
    }
}

/// A triangle whose provoking vertex is `v[2]` (`flat`), `edges[i]` the
/// boundary flag of the edge from `v[i]`.
fn triangle<S: Sink>(
    setup: &RasterSetup,
    v: [&Vertex; 3],
    edges: [bool; 3],
    flat: &Vertex,
    feeder: &mut SinkFeeder<'_, S>,
) {
    let mut owned = [*v[0], *v[1], *v[2]];
    for (o, e) in owned.iter_mut().zip(edges) {
        o.edge = e;
    }
    let volume = ClipVolume::exact(setup.volume.user);
    let Some(poly) = clip_triangle(&owned, &volume) else {
        return;
    };
    let p = poly.vertices();
    let win: Vec<Vec4> = p.iter().map(|q| window(setup, q.clip)).collect();
    // Facing from the window-space area of the clipped polygon (§3.5.1).
    let mut area = 0.0f64;
    for i in 0..win.len() {
        let (a, b) = (win[i], win[(i + 1) % win.len()]);
        area += f64::from(a.x) * f64::from(b.y) - f64::from(b.x) * f64::from(a.y);
    }
    if !area.is_finite() {
        return;
    }
    let Some(front) = setup.facing(area > 0.0) else {
        return;
    };
    let side = usize::from(setup.two_side && !front);
    let flat = setup.flat.then_some(flat);
    let sv: Vec<SinkVertex> = p.iter().map(|q| sink_vertex(setup, q, side, flat)).collect();
    let n = sv.len();
    debug_assert!(n <= MAX_CLIPPED);
    let mode = setup.polygon_mode[usize::from(!front)];
    if !poly.clipped {
        // The triangle as it came: edges in Mesa's order, the one into the
        // first vertex first.
        match mode {
            PolygonMode::Fill => feeder.sink.triangle([&sv[0], &sv[1], &sv[2]]),
            PolygonMode::Line => {
                for i in [2, 0, 1] {
                    if p[i].edge {
                        feeder.line(&sv[i], &sv[(i + 1) % 3]);
                    }
                }
            }
            PolygonMode::Point => {
                for i in 0..3 {
                    if p[i].edge {
                        feeder.sink.point(&sv[i]);
                    }
                }
            }
        }
        return;
    }
    // Mesa restarts the stipple at every clipped triangle's outline.
    *feeder.reset = true;
    match mode {
        PolygonMode::Fill => {
            for i in 2..n {
                feeder.sink.triangle([&sv[i - 1], &sv[i], &sv[0]]);
            }
        }
        PolygonMode::Line => {
            for i in 0..n {
                if p[i].edge {
                    feeder.line(&sv[i], &sv[(i + 1) % n]);
                }
            }
        }
        PolygonMode::Point => {
            // The fan's vertices in the order its triangles name them.
            for i in 2..n {
                if p[i - 1].edge {
                    feeder.sink.point(&sv[i - 1]);
                }
                if i == n - 1 && p[i].edge {
                    feeder.sink.point(&sv[i]);
                }
                if i == 2 && p[0].edge {
                    feeder.sink.point(&sv[0]);
                }
            }
        }
    }
}
