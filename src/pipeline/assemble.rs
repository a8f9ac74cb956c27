//! Primitive assembly (OpenGL 1.5 §2.6.1): the ten `glBegin` modes turned
//! into points, line segments and triangles as vertices arrive, each with
//! the colours of its provoking vertex (what flat shading uses, Table 2.9)
//! and, for triangles, which edges are polygon boundary edges (what
//! `glPolygonMode(GL_LINE)` draws).
//!
//! Polygons and quad-strip quads become fans from their first vertex, as
//! both Mesa drivers split them; independent quads are emitted whole, and
//! [`split_quad`] splits them once the caller knows which diagonal to use
//! (see `gl::context` for why that depends on the batch). Strips alternate
//! vertex order so every triangle keeps the winding of the first.
//! Primitives are emitted as soon as they are complete, so a long
//! `glBegin`/`glEnd` never accumulates vertices here.

use super::Vertex;
use crate::abi::gl::*;
use crate::abi::types::GLenum;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Mode {
    pub fn from_gl(mode: GLenum) -> Option<Mode> {
        Some(match mode {
            GL_POINTS => Mode::Points,
            GL_LINES => Mode::Lines,
            GL_LINE_LOOP => Mode::LineLoop,
            GL_LINE_STRIP => Mode::LineStrip,
            GL_TRIANGLES => Mode::Triangles,
            GL_TRIANGLE_STRIP => Mode::TriangleStrip,
            GL_TRIANGLE_FAN => Mode::TriangleFan,
            GL_QUADS => Mode::Quads,
            GL_QUAD_STRIP => Mode::QuadStrip,
            GL_POLYGON => Mode::Polygon,
            _ => return None,
        })
    }

    pub fn is_polygon(self) -> bool {
        !matches!(self, Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip)
    }
}

/// An assembled primitive, borrowing the assembler's vertices.
#[derive(Clone, Copy, Debug)]
pub enum Primitive<'a> {
    Point(&'a Vertex),
    Line {
        v: [&'a Vertex; 2],
        /// The provoking vertex (its colours are the flat colours).
        flat: &'a Vertex,
        /// An independent segment (`GL_LINES`): the stipple restarts.
        restart: bool,
    },
    /// `edges[i]` says whether the edge from `v[i]` to `v[(i+1)%3]` is a
    /// boundary edge of the original polygon.
    Triangle {
        v: [&'a Vertex; 3],
        flat: &'a Vertex,
        edges: [bool; 3],
    },
    /// An independent quad of `GL_QUADS`, not yet split.
    Quad([&'a Vertex; 4]),
    /// A quad of `GL_QUAD_STRIP`, (v2k, v2k+1, v2k+3, v2k+2), not yet
    /// split; its flat colour is v2k+3's and all its outer edges are
    /// boundary edges.
    StripQuad([&'a Vertex; 4]),
}

/// The two triangles the rasterizer draws for a quad of a strip: a fan
/// from v2k, flat colour from v2k+3.
pub fn split_strip_quad<'a>(q: &[&'a Vertex; 4]) -> [Primitive<'a>; 2] {
    let [q0, q1, q2, q3] = *q;
    [
        triangle([q0, q1, q2], q2, [true, true, false]),
        triangle([q0, q2, q3], q2, [false, true, true]),
    ]
}

/// How a quad (q0, q1, q2, q3) becomes two triangles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadSplit {
    /// (q0, q1, q2) + (q0, q2, q3): a fan from q0, like a polygon.
    Fan,
    /// (q0, q1, q3) + (q1, q2, q3): along the other diagonal.
    OtherDiagonal,
}

/// The two triangles of a quad; both take their flat colour from q3.
pub fn split_quad<'a>(q: &[&'a Vertex; 4], split: QuadSplit) -> [Primitive<'a>; 2] {
    let [q0, q1, q2, q3] = *q;
    match split {
        QuadSplit::Fan => [
            triangle([q0, q1, q2], q3, [q0.edge, q1.edge, false]),
            triangle([q0, q2, q3], q3, [false, q2.edge, q3.edge]),
        ],
        QuadSplit::OtherDiagonal => [
            triangle([q0, q1, q3], q3, [q0.edge, false, q3.edge]),
            triangle([q1, q2, q3], q3, [q1.edge, q2.edge, false]),
        ],
    }
}

fn triangle<'a>(v: [&'a Vertex; 3], flat: &'a Vertex, edges: [bool; 3]) -> Primitive<'a> {
    Primitive::Triangle { v, flat, edges }
}

/// Assembles the vertices of one `glBegin`/`glEnd` pair.
#[derive(Clone, Debug)]
pub struct Assembler {
    pub mode: Mode,
    /// Vertices received so far.
    count: usize,
    /// The first vertex of the loop, fan or polygon.
    first: Vertex,
    /// The last four vertices: vertex i is in `ring[i % 4]`.
    ring: [Vertex; 4],
    /// `GL_FIRST_VERTEX_CONVENTION_EXT`: lines and triangles take their
    /// flat colour from their first vertex (GL_EXT_provoking_vertex's
    /// table; quads and polygons keep theirs, quads as in Mesa).
    flat_first: bool,
    /// A polygon's newest fan triangle (first, i − 1, i) as i, and whether
    /// its first edge is a boundary edge, held back until we know whether
    /// its closing edge is the polygon's last edge.
    pending: Option<(usize, bool)>,
}

impl Assembler {
    pub fn new(mode: Mode, flat_first: bool) -> Self {
        Assembler {
            mode,
            flat_first,
            count: 0,
            first: Vertex::default(),
            ring: [Vertex::default(); 4],
            pending: None,
        }
    }

    /// Starts a new `glBegin`/`glEnd` in place: a small primitive no longer
    /// pays for making (and moving) a fresh assembler of five vertices. The
    /// vertices left in the ring are never read: every primitive reads only
    /// vertices of its own `glBegin`/`glEnd`, written before.
    pub fn restart(&mut self, mode: Mode, flat_first: bool) {
        self.mode = mode;
        self.flat_first = flat_first;
        self.count = 0;
        self.pending = None;
    }

    /// Counts `n` vertices of `GL_POINTS` that lie outside the view volume
    /// without assembling them: each point they would make is clipped away
    /// whole, so nothing is emitted, as [`Self::push_with`] followed by the
    /// clipper would do.
    pub fn skip_points(&mut self, n: usize) {
        debug_assert_eq!(self.mode, Mode::Points);
        self.count += n;
    }

    /// The next vertex starts a triangle of `GL_TRIANGLES` (none of the
    /// vertices received is waiting for the rest of its triangle).
    #[inline(always)]
    pub fn at_triangle_start(&self) -> bool {
        self.mode == Mode::Triangles && self.count.is_multiple_of(3)
    }

    /// Counts the three vertices of a triangle of `GL_TRIANGLES` that the
    /// caller drew itself from its processed vertices, at a triangle's
    /// start ([`Self::at_triangle_start`]). No later primitive reads them:
    /// a triangle reads only its own three vertices.
    #[inline(always)]
    pub fn skip_triangle(&mut self) {
        debug_assert!(self.at_triangle_start());
        self.count += 3;
    }

    pub fn vertex_count(&self) -> usize {
        self.count
    }

    /// Takes one vertex; calls `emit` for each primitive it completes.
    pub fn push(&mut self, v: Vertex, emit: &mut impl FnMut(Primitive<'_>)) {
        self.push_with(|slot| *slot = v, emit);
    }

    /// [`Self::push`] for a vertex `make` writes straight into its slot (a
    /// vertex is large; copying it twice was a tenth of the time of a
    /// vertex that is not rasterized).
    #[inline]
    pub fn push_with(&mut self, make: impl FnOnce(&mut Vertex), emit: &mut impl FnMut(Primitive<'_>)) {
        let i = self.count;
        self.count += 1;
        if self.mode == Mode::Triangles {
            // The commonest mode on its own: only the slots it reads are
            // looked up (all four were, for every vertex).
            make(&mut self.ring[i % 4]);
            if i % 3 == 2 {
                let ring = &self.ring;
                let (p1, p0, v) = (&ring[(i + 2) % 4], &ring[(i + 3) % 4], &ring[i % 4]);
                let flat = if self.flat_first { p1 } else { v };
                emit(triangle([p1, p0, v], flat, [p1.edge, p0.edge, v.edge]));
            }
            return;
        }
        // A loop's first vertex is kept in the ring while it lasts there (a
        // copy of a whole vertex was a tenth of a three-vertex loop's
        // assembly): it moves to `first` only when the fifth vertex takes
        // its slot.
        if i == 4 && self.mode == Mode::LineLoop {
            self.first = self.ring[0];
        }
        let slot = &mut self.ring[i % 4];
        make(slot);
        // Fans and polygons go back to their first vertex at every triangle.
        if i == 0 && matches!(self.mode, Mode::TriangleFan | Mode::Polygon) {
            self.first = *slot;
        }
        let ring = &self.ring;
        let at = |back: usize| &ring[(i + 4 - back) % 4]; // vertex i - back
        let (v, p0, p1, p2) = (at(0), at(1), at(2), at(3));
        let ff = self.flat_first;
        // The provoking vertex of a line (p0, v) and of a triangle whose
        // first vertex is p1.
        let (line_flat, tri_flat) = if ff { (p0, p1) } else { (v, v) };
        match self.mode {
            Mode::Points => emit(Primitive::Point(v)),
            Mode::Lines if i % 2 == 1 => emit(Primitive::Line {
                v: [p0, v],
                flat: line_flat,
                restart: true,
            }),
            Mode::LineStrip | Mode::LineLoop if i >= 1 => emit(Primitive::Line {
                v: [p0, v],
                flat: line_flat,
                restart: false,
            }),
            Mode::TriangleStrip if i >= 2 => {
                let order = if i.is_multiple_of(2) { [p1, p0, v] } else { [p0, p1, v] };
                emit(triangle(order, tri_flat, [true; 3]));
            }
            Mode::TriangleFan if i >= 2 => {
                // A fan's triangle i is (v1, vi+1, vi+2): first means vi+1.
                let flat = if ff { p0 } else { v };
                emit(triangle([&self.first, p0, v], flat, [true; 3]));
            }
            Mode::Quads if i % 4 == 3 => emit(Primitive::Quad([p2, p1, p0, v])),
            Mode::QuadStrip if i >= 3 && !i.is_multiple_of(2) => {
                // Quad (2k, 2k+1, 2k+3, 2k+2); flat colour from 2k+3.
                emit(Primitive::StripQuad([p2, p1, v, p0]));
            }
            Mode::Polygon if i >= 2 => {
                if let Some((_, first_edge)) = self.pending.take() {
                    // The previous fan triangle: (first, i − 2, i − 1).
                    emit(triangle(
                        [&self.first, p1, p0],
                        &self.first,
                        [first_edge, p1.edge, false],
                    ));
                }
                self.pending = Some((i, i == 2 && self.first.edge));
            }
            _ => {}
        }
    }

    /// `glEnd`: closes a line loop and emits a polygon's last triangle.
    /// Incomplete primitives are dropped.
    pub fn finish(&mut self, emit: &mut impl FnMut(Primitive<'_>)) {
        let n = self.count;
        let last = &self.ring[(n + 3) % 4];
        match self.mode {
            Mode::LineLoop if n >= 2 => {
                let first = if n <= 4 { &self.ring[0] } else { &self.first };
                emit(Primitive::Line {
                    v: [last, first],
                    flat: if self.flat_first { last } else { first },
                    restart: false,
                })
            }
            Mode::Polygon => {
                if let Some((_, first_edge)) = self.pending.take() {
                    let before = &self.ring[(n + 2) % 4];
                    emit(triangle(
                        [&self.first, before, last],
                        &self.first,
                        [first_edge, before.edge, last.edge],
                    ));
                }
            }
            _ => {}
        }
        self.count = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    /// A primitive read back by vertex index (each vertex's clip x is its
    /// index, its colour its index too, so flat colours name the vertex).
    #[derive(Debug, PartialEq)]
    enum Rec {
        Point(usize),
        Line([usize; 2], usize),
        Tri([usize; 3], usize, [bool; 3]),
    }

    fn id(v: &Vertex) -> usize {
        v.clip.x as usize
    }

    fn record(p: Primitive<'_>, out: &mut Vec<Rec>) {
        match p {
            Primitive::Point(v) => out.push(Rec::Point(id(v))),
            Primitive::Line { v, flat, .. } => out.push(Rec::Line(v.map(id), id(flat))),
            Primitive::Triangle { v, flat, edges } => out.push(Rec::Tri(v.map(id), id(flat), edges)),
            // Quads are checked split with the fan here.
            Primitive::Quad(q) => {
                for t in split_quad(&q, QuadSplit::Fan) {
                    record(t, out);
                }
            }
            Primitive::StripQuad(q) => {
                for t in split_strip_quad(&q) {
                    record(t, out);
                }
            }
        }
    }

    fn vertex(i: usize, edge: bool) -> Vertex {
        Vertex {
            clip: Vec4::new(i as f32, 0.0, 0.0, 1.0),
            color: [Vec4::splat(i as f32); 2],
            edge,
            ..Vertex::default()
        }
    }

    fn run(mode: Mode, n: usize, edge_off: &[usize]) -> Vec<Rec> {
        run_with(mode, n, edge_off, false)
    }

    fn run_with(mode: Mode, n: usize, edge_off: &[usize], flat_first: bool) -> Vec<Rec> {
        let mut asm = Assembler::new(mode, flat_first);
        let mut out = Vec::new();
        for i in 0..n {
            asm.push(vertex(i, !edge_off.contains(&i)), &mut |p| record(p, &mut out));
        }
        asm.finish(&mut |p| record(p, &mut out));
        out
    }

    fn tris(r: &[Rec]) -> Vec<([usize; 3], usize)> {
        r.iter()
            .map(|r| match r {
                Rec::Tri(v, f, _) => (*v, *f),
                other => panic!("not a triangle: {other:?}"),
            })
            .collect()
    }

    fn edges(r: &[Rec]) -> Vec<[bool; 3]> {
        r.iter()
            .map(|r| match r {
                Rec::Tri(_, _, e) => *e,
                other => panic!("not a triangle: {other:?}"),
            })
            .collect()
    }

    #[test]
    fn provoking_vertices_follow_table_2_9() {
        assert_eq!(
            tris(&run(Mode::Triangles, 7, &[])),
            vec![([0, 1, 2], 2), ([3, 4, 5], 5)]
        );
        assert_eq!(
            tris(&run(Mode::TriangleStrip, 5, &[])),
            vec![([0, 1, 2], 2), ([2, 1, 3], 3), ([2, 3, 4], 4)]
        );
        assert_eq!(tris(&run(Mode::TriangleFan, 5, &[]))[2], ([0, 3, 4], 4));
        assert_eq!(
            tris(&run(Mode::Quads, 8, &[])),
            vec![([0, 1, 2], 3), ([0, 2, 3], 3), ([4, 5, 6], 7), ([4, 6, 7], 7)]
        );
        assert_eq!(
            tris(&run(Mode::QuadStrip, 6, &[])),
            vec![([0, 1, 3], 3), ([0, 3, 2], 3), ([2, 3, 5], 5), ([2, 5, 4], 5)]
        );
        assert_eq!(
            tris(&run(Mode::Polygon, 5, &[])),
            vec![([0, 1, 2], 0), ([0, 2, 3], 0), ([0, 3, 4], 0)]
        );
        assert_eq!(run(Mode::Points, 2, &[]), vec![Rec::Point(0), Rec::Point(1)]);
    }

    #[test]
    fn first_vertex_convention_follows_the_extension_table() {
        let first = |mode, n| run_with(mode, n, &[], true);
        assert_eq!(tris(&first(Mode::Triangles, 6)), vec![([0, 1, 2], 0), ([3, 4, 5], 3)]);
        assert_eq!(
            tris(&first(Mode::TriangleStrip, 5)),
            vec![([0, 1, 2], 0), ([2, 1, 3], 1), ([2, 3, 4], 2)]
        );
        assert_eq!(
            tris(&first(Mode::TriangleFan, 5)),
            vec![([0, 1, 2], 1), ([0, 2, 3], 2), ([0, 3, 4], 3)]
        );
        assert_eq!(first(Mode::Lines, 4), vec![Rec::Line([0, 1], 0), Rec::Line([2, 3], 2)]);
        assert_eq!(
            first(Mode::LineLoop, 3),
            vec![Rec::Line([0, 1], 0), Rec::Line([1, 2], 1), Rec::Line([2, 0], 2)]
        );
        // Quads do not follow the convention (Mesa's answer); polygons
        // keep their first vertex.
        assert_eq!(tris(&first(Mode::Quads, 4)), tris(&run(Mode::Quads, 4, &[])));
        assert_eq!(tris(&first(Mode::QuadStrip, 6)), tris(&run(Mode::QuadStrip, 6, &[])));
        assert_eq!(tris(&first(Mode::Polygon, 5)), tris(&run(Mode::Polygon, 5, &[])));
    }

    #[test]
    fn lines_and_loops() {
        assert_eq!(
            run(Mode::Lines, 5, &[]),
            vec![Rec::Line([0, 1], 1), Rec::Line([2, 3], 3)]
        );
        assert_eq!(
            run(Mode::LineStrip, 3, &[]),
            vec![Rec::Line([0, 1], 1), Rec::Line([1, 2], 2)]
        );
        assert_eq!(
            run(Mode::LineLoop, 3, &[]),
            vec![Rec::Line([0, 1], 1), Rec::Line([1, 2], 2), Rec::Line([2, 0], 0)]
        );
        assert!(run(Mode::LineLoop, 1, &[]).is_empty());
    }

    #[test]
    fn loops_close_on_their_first_vertex_however_long() {
        // The first vertex is read from the ring up to four vertices and
        // from its copy after: both sides of the fifth vertex, either
        // provoking vertex.
        for n in 2..=10 {
            for flat_first in [false, true] {
                let mut expected: Vec<Rec> = (1..n)
                    .map(|i| Rec::Line([i - 1, i], if flat_first { i - 1 } else { i }))
                    .collect();
                expected.push(Rec::Line([n - 1, 0], if flat_first { n - 1 } else { 0 }));
                assert_eq!(run_with(Mode::LineLoop, n, &[], flat_first), expected, "{n} vertices");
            }
        }
        // A loop restarted in place after a longer one closes on its own
        // first vertex, not the longer one's copy.
        let mut asm = Assembler::new(Mode::LineLoop, false);
        let mut out = Vec::new();
        for i in 0..7 {
            asm.push(vertex(i, true), &mut |p| record(p, &mut out));
        }
        asm.finish(&mut |p| record(p, &mut out));
        out.clear();
        asm.restart(Mode::LineLoop, false);
        for i in 10..13 {
            asm.push(vertex(i, true), &mut |p| record(p, &mut out));
        }
        asm.finish(&mut |p| record(p, &mut out));
        assert_eq!(
            out,
            vec![
                Rec::Line([10, 11], 11),
                Rec::Line([11, 12], 12),
                Rec::Line([12, 10], 10)
            ]
        );
    }

    #[test]
    fn polygon_edges_mark_only_the_outline() {
        assert_eq!(
            edges(&run(Mode::Polygon, 5, &[])),
            vec![[true, true, false], [false, true, false], [false, true, true]]
        );
        // Edge flags switch off the edge that starts at the flagged vertex.
        assert_eq!(
            edges(&run(Mode::Quads, 4, &[1])),
            vec![[true, false, false], [false, true, true]]
        );
        assert_eq!(edges(&run(Mode::Polygon, 3, &[])), vec![[true, true, true]]);
    }

    #[test]
    fn quads_split_along_either_diagonal() {
        let q: [Vertex; 4] = std::array::from_fn(|i| vertex(i, i != 1));
        let mut out = Vec::new();
        for t in split_quad(&q.each_ref(), QuadSplit::OtherDiagonal) {
            record(t, &mut out);
        }
        assert_eq!(
            out,
            vec![
                Rec::Tri([0, 1, 3], 3, [true, false, true]),
                Rec::Tri([1, 2, 3], 3, [false, true, false])
            ]
        );
    }
}
