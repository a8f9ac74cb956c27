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

use glam::Vec4;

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

/// The colours of a primitive's provoking vertex.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlatColors {
    pub color: [Vec4; 2],
    pub secondary: [Vec4; 2],
}

impl From<&Vertex> for FlatColors {
    fn from(v: &Vertex) -> Self {
        FlatColors {
            color: v.color,
            secondary: v.secondary,
        }
    }
}

/// An assembled primitive.
#[derive(Clone, Copy, Debug)]
pub enum Primitive {
    Point(Vertex),
    Line {
        v: [Vertex; 2],
        flat: FlatColors,
    },
    /// `edges[i]` says whether the edge from `v[i]` to `v[(i+1)%3]` is a
    /// boundary edge of the original polygon.
    Triangle {
        v: [Vertex; 3],
        flat: FlatColors,
        edges: [bool; 3],
    },
    /// An independent quad of `GL_QUADS`, not yet split.
    Quad([Vertex; 4]),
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
pub fn split_quad(q: &[Vertex; 4], split: QuadSplit) -> [Primitive; 2] {
    let [q0, q1, q2, q3] = *q;
    match split {
        QuadSplit::Fan => [
            triangle([q0, q1, q2], &q3, [q0.edge, q1.edge, false]),
            triangle([q0, q2, q3], &q3, [false, q2.edge, q3.edge]),
        ],
        QuadSplit::OtherDiagonal => [
            triangle([q0, q1, q3], &q3, [q0.edge, false, q3.edge]),
            triangle([q1, q2, q3], &q3, [q1.edge, q2.edge, false]),
        ],
    }
}

fn triangle(v: [Vertex; 3], provoking: &Vertex, edges: [bool; 3]) -> Primitive {
    Primitive::Triangle {
        v,
        flat: provoking.into(),
        edges,
    }
}

/// Assembles the vertices of one `glBegin`/`glEnd` pair.
#[derive(Clone, Debug)]
pub struct Assembler {
    pub mode: Mode,
    /// Vertices received so far.
    count: usize,
    /// The first vertex of the loop, fan or polygon, or of the current quad.
    first: Vertex,
    /// The last three vertices, oldest first.
    prev: [Vertex; 3],
    /// A polygon's newest fan triangle and whether its first edge is a
    /// boundary edge, held back until we know whether its closing edge is
    /// the polygon's last edge.
    pending: Option<([Vertex; 3], bool)>,
}

impl Assembler {
    pub fn new(mode: Mode) -> Self {
        Assembler {
            mode,
            count: 0,
            first: Vertex::default(),
            prev: [Vertex::default(); 3],
            pending: None,
        }
    }

    pub fn vertex_count(&self) -> usize {
        self.count
    }

    /// Takes one vertex; calls `emit` for each primitive it completes.
    pub fn push(&mut self, v: Vertex, emit: &mut impl FnMut(Primitive)) {
        let i = self.count;
        let [p2, p1, p0] = self.prev; // p0 is the previous vertex
        match self.mode {
            Mode::Points => emit(Primitive::Point(v)),
            Mode::Lines if i % 2 == 1 => emit(Primitive::Line {
                v: [p0, v],
                flat: (&v).into(),
            }),
            Mode::LineStrip | Mode::LineLoop if i >= 1 => emit(Primitive::Line {
                v: [p0, v],
                flat: (&v).into(),
            }),
            Mode::Triangles if i % 3 == 2 => emit(triangle([p1, p0, v], &v, [p1.edge, p0.edge, v.edge])),
            Mode::TriangleStrip if i >= 2 => {
                let order = if i % 2 == 0 { [p1, p0, v] } else { [p0, p1, v] };
                emit(triangle(order, &v, [true; 3]));
            }
            Mode::TriangleFan if i >= 2 => emit(triangle([self.first, p0, v], &v, [true; 3])),
            Mode::Quads if i % 4 == 3 => emit(Primitive::Quad([p2, p1, p0, v])),
            Mode::QuadStrip if i >= 3 && i % 2 == 1 => {
                // Quad (2k, 2k+1, 2k+3, 2k+2) as a fan from 2k; flat colour from 2k+3.
                emit(triangle([p2, p1, v], &v, [true, true, false]));
                emit(triangle([p2, v, p0], &v, [false, true, true]));
            }
            Mode::Polygon if i >= 2 => {
                if let Some((t, first_edge)) = self.pending.take() {
                    emit(triangle(t, &t[0], [first_edge, t[1].edge, false]));
                }
                self.pending = Some(([self.first, p0, v], i == 2 && self.first.edge));
            }
            _ => {}
        }
        if i == 0 {
            self.first = v;
        }
        self.prev = [p1, p0, v];
        self.count += 1;
    }

    /// `glEnd`: closes a line loop and emits a polygon's last triangle.
    /// Incomplete primitives are dropped.
    pub fn finish(&mut self, emit: &mut impl FnMut(Primitive)) {
        match self.mode {
            Mode::LineLoop if self.count >= 2 => {
                emit(Primitive::Line {
                    v: [self.prev[2], self.first],
                    flat: (&self.first).into(),
                });
            }
            Mode::Polygon => {
                if let Some((t, first_edge)) = self.pending.take() {
                    emit(triangle(t, &t[0], [first_edge, t[1].edge, t[2].edge]));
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

    /// Vertices whose clip x is their index, so primitives can be read back.
    fn run(mode: Mode, n: usize, edge_off: &[usize]) -> Vec<Primitive> {
        let mut asm = Assembler::new(mode);
        let mut out = Vec::new();
        for i in 0..n {
            let v = Vertex {
                clip: Vec4::new(i as f32, 0.0, 0.0, 1.0),
                color: [Vec4::splat(i as f32); 2],
                edge: !edge_off.contains(&i),
                ..Vertex::default()
            };
            asm.push(v, &mut |p| out.push(p));
        }
        asm.finish(&mut |p| out.push(p));
        out
    }

    /// Splits quads (with the fan) so tests see triangles.
    fn triangles(p: Vec<Primitive>) -> Vec<Primitive> {
        p.into_iter()
            .flat_map(|p| match p {
                Primitive::Quad(q) => split_quad(&q, QuadSplit::Fan).to_vec(),
                other => vec![other],
            })
            .collect()
    }

    fn tri_ids(p: &Primitive) -> ([usize; 3], usize, [bool; 3]) {
        match p {
            Primitive::Triangle { v, flat, edges } => (v.map(|v| v.clip.x as usize), flat.color[0].x as usize, *edges),
            _ => panic!("not a triangle"),
        }
    }

    fn line_ids(p: &Primitive) -> ([usize; 2], usize) {
        match p {
            Primitive::Line { v, flat } => (v.map(|v| v.clip.x as usize), flat.color[0].x as usize),
            _ => panic!("not a line"),
        }
    }

    #[test]
    fn provoking_vertices_follow_table_2_9() {
        let t = run(Mode::Triangles, 7, &[]);
        assert_eq!(t.len(), 2);
        assert_eq!(tri_ids(&t[1]).0, [3, 4, 5]);
        assert_eq!(tri_ids(&t[1]).1, 5);

        let s = run(Mode::TriangleStrip, 5, &[]);
        let ids: Vec<_> = s.iter().map(tri_ids).map(|t| (t.0, t.1)).collect();
        assert_eq!(ids, vec![([0, 1, 2], 2), ([2, 1, 3], 3), ([2, 3, 4], 4)]);

        let f = run(Mode::TriangleFan, 5, &[]);
        assert_eq!(tri_ids(&f[2]).0, [0, 3, 4]);

        let q = triangles(run(Mode::Quads, 8, &[]));
        let ids: Vec<_> = q.iter().map(tri_ids).map(|t| (t.0, t.1)).collect();
        assert_eq!(
            ids,
            vec![([0, 1, 2], 3), ([0, 2, 3], 3), ([4, 5, 6], 7), ([4, 6, 7], 7)]
        );

        let qs = run(Mode::QuadStrip, 6, &[]);
        let ids: Vec<_> = qs.iter().map(tri_ids).map(|t| (t.0, t.1)).collect();
        assert_eq!(
            ids,
            vec![([0, 1, 3], 3), ([0, 3, 2], 3), ([2, 3, 5], 5), ([2, 5, 4], 5)]
        );

        let p = run(Mode::Polygon, 5, &[]);
        let ids: Vec<_> = p.iter().map(tri_ids).map(|t| (t.0, t.1)).collect();
        assert_eq!(ids, vec![([0, 1, 2], 0), ([0, 2, 3], 0), ([0, 3, 4], 0)]);
    }

    #[test]
    fn lines_and_loops() {
        let l = run(Mode::Lines, 5, &[]);
        assert_eq!(
            l.iter().map(line_ids).collect::<Vec<_>>(),
            vec![([0, 1], 1), ([2, 3], 3)]
        );
        let s = run(Mode::LineStrip, 3, &[]);
        assert_eq!(
            s.iter().map(line_ids).collect::<Vec<_>>(),
            vec![([0, 1], 1), ([1, 2], 2)]
        );
        let lp = run(Mode::LineLoop, 3, &[]);
        assert_eq!(
            lp.iter().map(line_ids).collect::<Vec<_>>(),
            vec![([0, 1], 1), ([1, 2], 2), ([2, 0], 0)]
        );
        assert!(run(Mode::LineLoop, 1, &[]).is_empty());
    }

    #[test]
    fn polygon_edges_mark_only_the_outline() {
        let p = run(Mode::Polygon, 5, &[]);
        let edges: Vec<_> = p.iter().map(|t| tri_ids(t).2).collect();
        assert_eq!(
            edges,
            vec![[true, true, false], [false, true, false], [false, true, true]]
        );
        // Edge flags switch off the edge that starts at the flagged vertex.
        let q = triangles(run(Mode::Quads, 4, &[1]));
        assert_eq!(tri_ids(&q[0]).2, [true, false, false]);
        assert_eq!(tri_ids(&q[1]).2, [false, true, true]);
        let Primitive::Quad(quad) = run(Mode::Quads, 4, &[1])[0] else {
            panic!("not a quad")
        };
        let other = split_quad(&quad, QuadSplit::OtherDiagonal);
        assert_eq!((tri_ids(&other[0]).0, tri_ids(&other[0]).1), ([0, 1, 3], 3));
        assert_eq!(
            (tri_ids(&other[1]).0, tri_ids(&other[1]).2),
            ([1, 2, 3], [false, true, false])
        );
        let t = run(Mode::Polygon, 3, &[]);
        assert_eq!(tri_ids(&t[0]).2, [true, true, true]);
    }
}
